/* couette stats: the statistics behind the reproduction scripts' verdicts
 * (src/stats/), printed as `name = value` lines.
 *
 * Modes: a time series of each run FILE over a window (blocking error,
 * tau_int; with several files also the ensemble of their means); the
 * decay rate of the ensemble mean (--decay); a scalar over the runs
 * (--scalar); numbers from a text file (--mean); the hinge fit of a text
 * table (--hinge); binomial bounds (--binomial); Student's t (--student);
 * Welch's test of two seed means (--welch); two estimates in their
 * errors (--compare); the asymmetry over seeds (--seeds); the onset of a
 * lasting departure from zero (--onset). */
#include <config.h>
#include "cli/commands.h"
#include "cli/stats_lifetime.h"
#include "io/read.h"
#include "stats/binomial.h"
#include "stats/blocking.h"
#include "stats/channel.h"
#include "stats/compare.h"
#include "stats/decay.h"
#include "stats/hinge.h"
#include "stats/plateau.h"
#include "stats/onset.h"
#include "stats/seeds.h"
#include "stats/tau.h"
#include "stats/welch.h"
#include "status.h"

#include <errno.h>
#include <gsl/gsl_cdf.h>
#include <gsl/gsl_statistics_double.h>
#include <getopt.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

static const char *const SUB = "stats";

/* A band has formed when the block means of A stay ONSET_LEVEL block
 * errors from zero for ONSET_HOLD blocks (correlation times) in a row. */
enum { ONSET_HOLD = 10 };
static const double ONSET_LEVEL = 3.0;

static void
stats_usage (FILE *out)
{
  fprintf (out,
           "Usage: couette stats [OPTION]... FILE...\n"
           "Statistics of the runs FILE... (couette HDF5 files), one\n"
           "`name = value` line each.\n"
           "\n"
           "Time series (the default): the DATASET of each FILE over the rows\n"
           "with FROM <= TIME <= TO: its mean, the error of the mean from a\n"
           "blocking analysis (err_converged = 0: the series is too short for\n"
           "its correlation time and err is a lower bound), its integrated\n"
           "autocorrelation time tau_int (in units of TIME) and the error\n"
           "err_tau = sqrt(2 tau_int var / rows) it implies.  With several\n"
           "files each run's lines carry its number, `mean[0] = ...`, and\n"
           "runs, mean, err and sd are those of the run means.\n"
           "\n"
           "  -d, --dataset=PATH  the series (default /timeseries/asymmetry)\n"
           "  -t, --time=PATH     its time axis (default /timeseries/t)\n"
           "      --from=T        first time of the window (default: start)\n"
           "      --to=T          last time of the window (default: end); a run\n"
           "                      that stops before T - 1 row does not count\n"
           "  -s, --sign=LIST     multiply each file's series by its sign in\n"
           "                      the comma-separated LIST of +1 and -1\n"
           "      --plateau       (one FILE) also what the series does on the\n"
           "                      window: tau_rise (from the start), switches,\n"
           "                      h_noise, reversed, t_plateau (see the manual)\n"
           "\n"
           "Other modes:\n"
           "      --decay=BIN     the decay rate of the ensemble mean of the\n"
           "                      (signed) series: each run averaged over time\n"
           "                      bins of width BIN, the bins from FROM on whose\n"
           "                      mean is above 3 errors fitted by ln m = c -\n"
           "                      rate t; rate_err from the jackknife over the\n"
           "                      runs, rate_fit_err from the fit's weights\n"
           "      --lifetime FILE... (first) decay to zero, y = a\n"
           "                      exp(-rate t), against decay to a plateau, y =\n"
           "                      c + a exp(-rate t), fitted to the `t y err`\n"
           "                      lines of the text FILE: each model's chi2 and\n"
           "                      p, the F-test p_f, the plateau's intervals;\n"
           "                      three or more FILEs (runs): their mean, with\n"
           "                      jackknife errors over the runs\n"
           "      --onset=BLOCK   per run, when the (signed) series departs\n"
           "                      from zero for good: its means over blocks of\n"
           "                      BLOCK (about a correlation time), the first\n"
           "                      of %d blocks in a row above %g block errors,\n"
           "                      all of one sign (onset = its start time, inf\n"
           "                      when none; side = the sign; level = the\n"
           "                      mean of those blocks; sigma = the block\n"
           "                      error, from differences of consecutive\n"
           "                      blocks); formed and upper count the runs\n"
           "      --scalar=PATH   the scalar PATH (e.g. /results/asymmetry) of\n"
           "                      each FILE: runs, mean, err (the scatter of the\n"
           "                      runs over sqrt(runs)), sd\n"
           "      --mean          the numbers of the text FILE (one a line,\n"
           "                      `-`: standard input): n, mean, err, sd, min,\n"
           "                      max, sum\n"
           "      --weighted      the `w x` lines of the text FILE: n, weight\n"
           "                      (sum of w), the weighted mean and var, the\n"
           "                      weighted variance about it\n"
           "      --channel=HALF,U  the run FILE's profiles and stress summed up\n"
           "                      for a channel of half width HALF and wall\n"
           "                      speed U: T_center, T_rot_over_T,\n"
           "                      shear_rate_center, slip, P_yy_wall, S_over_N,\n"
           "                      P_yy_bulk, P_xy_lower, P_xy_upper, nu_center\n"
           "      --hinge=SIDE    the two-segment fit of the text FILE of `x y\n"
           "                      err` lines: SIDE below (a plateau above the\n"
           "                      knee, a rise below it) or above (the mirror);\n"
           "                      knee, its 68 %% interval knee_lo..knee_hi\n"
           "      --step=H        the knee grid of --hinge (default 0.001)\n"
           "      --binomial=K/N  Clopper-Pearson one-sided bounds lower and\n"
           "                      upper at confidence 1 - ALPHA; with --p, the\n"
           "                      probability cdf of K or fewer successes\n"
           "      --alpha=A       (default 0.05)\n"
           "      --p=P\n"
           "      --student=NU    Student's t with NU > 0 degrees of freedom: the\n"
           "                      two-sided quantile at level ALPHA (P(|T| >\n"
           "                      quantile) = ALPHA); with --t=X, p = P(|T| > |X|)\n"
           "      --seeds         the asymmetry over seeds from the text FILE of\n"
           "                      `SIGN key=value...` lines (reproduce/lib.sh\n"
           "                      asym_stats, with SIGN = sign(v_d) first)\n"
           "      --welch=X,EX,NX,Y,EY,NY  Welch's test of X +- EX (error from the\n"
           "                      scatter of NX seeds) against Y +- EY (NY seeds):\n"
           "                      diff, err, t, dof (Welch-Satterthwaite); at\n"
           "                      test_dof, the whole number below it, the\n"
           "                      two-sided p, the quantile at level ALPHA and\n"
           "                      agree = 1 when |t| <= quantile\n"
           "      --compare=X,EX,Y,EY  X +- EX against Y +- EY (independent;\n"
           "                      an error 0: a value known exactly): diff, err,\n"
           "                      z = diff / err, rel = 2 diff / (X + Y), rel_err,\n"
           "                      q and side = 1, -1 or 0 as z > q, z < -q or\n"
           "                      neither (nan when both errors are 0)\n"
           "      --q=Q           the threshold of --compare (default 2), or\n"
           "      --dof=NU        Student's two-sided quantile at level ALPHA\n"
           "                      with NU degrees of freedom as the threshold\n"
           "\n"
           "  -h, --help          display this help and exit\n"
           "\n"
           "Examples:\n"
           "  couette stats --from=200 --to=2000 run-s1.h5 run-s2.h5\n"
           "  couette stats --decay=300 --from=200 --sign=1,-1 run-s1.h5 "
           "run-s2.h5\n"
           "  couette stats --binomial=47/47\n"
           "  couette stats --welch=0.10,0.01,4,0.15,0.005,8 --alpha=0.01\n"
           "  couette stats --compare=0.62,0.05,0.50,0 --q=3\n"
           "\n"
           "An estimate the data cannot give prints as nan, with a `note`, and\n"
           "is no failure.\n", ONSET_HOLD, ONSET_LEVEL);
}

typedef enum
{ MODE_SERIES, MODE_DECAY, MODE_SCALAR, MODE_MEAN, MODE_HINGE, MODE_BINOMIAL,
  MODE_STUDENT, MODE_WELCH, MODE_SEEDS, MODE_COMPARE, MODE_WEIGHTED, MODE_ONSET,
  MODE_CHANNEL }
stats_mode;

/* The option that selects each mode, for the messages that name it. */
static const char *const mode_option[] = {
  [MODE_SERIES] = "dataset", [MODE_DECAY] = "decay", [MODE_SCALAR] = "scalar",
  [MODE_MEAN] = "mean", [MODE_HINGE] = "hinge", [MODE_BINOMIAL] = "binomial",
  [MODE_STUDENT] = "student", [MODE_WELCH] = "welch", [MODE_SEEDS] = "seeds",
  [MODE_COMPARE] = "compare", [MODE_WEIGHTED] = "weighted", [MODE_ONSET] = "onset",
  [MODE_CHANNEL] = "channel" };

typedef struct
{
  stats_mode mode;
  const char *dataset, *time, *scalar, *signs;
  double from, to, bin, step, alpha, p, t;
  int have_p, have_t;
  double dof;
  stats_hinge_side side;
  unsigned k, n;
  double welch[6];   /* x, ex, nx, y, ey, ny */
  double compare[4]; /* x, ex, y, ey */
  double q, compare_dof;
  int have_compare_dof, plateau;
  double block;      /* --onset's block length */
  double channel[2]; /* --channel's L/2 and U */
} stats_options;

/* TEXT as a finite number into *OUT; else a message naming --OPT. */
static int
parse_double (const char *opt, const char *text, double *out)
{
  char *end;
  errno = 0;
  double v = strtod (text, &end);
  if (errno || end == text || *end || !isfinite (v))
    {
      cli_error (SUB, "--%s=%s: allowed a finite number", opt, text);
      return 0;
    }
  *out = v;
  return 1;
}

/* TEXT as a number > 0 (WHAT names it) into *OUT; else a message. */
static int
parse_positive (const char *opt, const char *text, const char *what,
                double *out)
{
  if (!parse_double (opt, text, out))
    return 0;
  if (*out > 0.0)
    return 1;
  cli_error (SUB, "--%s=%s: allowed %s > 0", opt, text, what);
  return 0;
}

/* One run's series over the window, times its sign. */
typedef struct
{
  double *t, *x;
  size_t n;
  int reached;   /* the run covers the window's end */
} series;

/* Print the cause and return the exit status for a status from reading
 * an input: a missing or unreadable input is a usage error (2). */
static int
input_error (const couette_status *status)
{
  cli_error (SUB, "%s", status->msg);
  return status->code == COUETTE_ENOMEM ? 1 : 2;
}

static int
read_series (const char *path, const stats_options *o, double sign,
             series *s)
{
  couette_status st;
  double *t = NULL, *x = NULL;
  size_t rt, ct, rx, cx;
  int rc = 0;

  couette_status_clear (&st);
  memset (s, 0, sizeof *s);
  h5file *file = h5file_open (path, &st);
  if (!file)
    return input_error (&st);
  if (h5file_read (file, o->time, &t, &rt, &ct, &st)
      || h5file_read (file, o->dataset, &x, &rx, &cx, &st))
    {
      couette_context (&st, "%s: ", path);
      rc = input_error (&st);
      goto done;
    }
  if (ct != 1 || cx != 1 || rt != rx)
    {
      cli_error (SUB, "%s: %s (%zu x %zu) and %s (%zu x %zu): allowed two "
                 "vectors of one length", path, o->time, rt, ct, o->dataset,
                 rx, cx);
      rc = 2;
      goto done;
    }
  size_t m = 0;
  for (size_t i = 0; i < rt; i++)
    if (t[i] >= o->from && t[i] <= o->to)
      {
        if (!isfinite (x[i]))
          {
            cli_error (SUB, "%s: %s row %zu (t = %g) is %g: allowed a finite "
                       "number", path, o->dataset, i, t[i], x[i]);
            rc = 2;
            goto done;
          }
        t[m] = t[i];
        x[m] = sign * x[i];
        m++;
      }
  s->reached = isinf (o->to) || (rt > 0 && t[rt - 1] >= o->to - 1.0);
  s->t = t;
  s->x = x;
  s->n = m;
  t = x = NULL;
done:
  free (t);
  free (x);
  h5file_close (file);
  return rc;
}

/* Parse --sign's LIST into SIGNS[0..NFILES-1] (all +1 without it). */
static int
parse_signs (const char *list, int nfiles, double *signs)
{
  for (int i = 0; i < nfiles; i++)
    signs[i] = 1.0;
  if (!list)
    return 1;
  const char *p = list;
  for (int i = 0; i < nfiles; i++)
    {
      char *end;
      long v = strtol (p, &end, 10);
      if (end == p || (v != 1 && v != -1) || (*end != ',' && *end != '\0')
          || (*end == '\0' && i != nfiles - 1))
        {
          cli_error (SUB, "--sign=%s: allowed %d comma-separated +1 or -1, "
                     "one per FILE", list, nfiles);
          return 0;
        }
      signs[i] = (double) v;
      p = end + 1;
    }
  if (p[-1] != '\0')
    {
      cli_error (SUB, "--sign=%s: more signs than the %d FILEs", list, nfiles);
      return 0;
    }
  return 1;
}

/* The name of a run's line: NAME, or NAME[K] when there are several. */
static void
print_run (const char *name, int k, int several, const char *fmt, double v)
{
  if (several)
    printf ("%s[%d] = ", name, k);
  else
    printf ("%s = ", name);
  printf (fmt, v);
  printf ("\n");
}

/* Mean, standard error, standard deviation, range and sum of V[0..N-1]. */
static void
print_ensemble (const double *v, size_t n, const char *count_name)
{
  double s = 0.0, ss = 0.0, lo = INFINITY, hi = -INFINITY;
  for (size_t i = 0; i < n; i++)
    {
      s += v[i];
      lo = fmin (lo, v[i]);
      hi = fmax (hi, v[i]);
    }
  double m = n > 0 ? s / (double) n : NAN;
  for (size_t i = 0; i < n; i++)
    ss += (v[i] - m) * (v[i] - m);
  double sd = n > 1 ? sqrt (ss / (double) (n - 1)) : NAN;
  printf ("%s = %zu\nmean = %.10g\nerr = %.6g\nsd = %.6g\nmin = %.10g\n"
          "max = %.10g\nsum = %.10g\n", count_name, n, m,
          n > 1 ? sd / sqrt ((double) n) : NAN, sd, n > 0 ? lo : NAN,
          n > 0 ? hi : NAN, s);
}

/* What FILE's series does on the window, after its mean MEAN +- ERR and
 * tau_int TAU (time units): the series from its start to --to, the
 * plateau from --from on (stats/plateau.h). */
static int
print_plateau (const char *file, const stats_options *o, double sign,
               double mean, double err, double tau)
{
  if (!isfinite (tau))
    {
      printf ("tau_rise = nan\nswitches = nan\nh_noise = nan\nreversed = nan\n"
              "t_plateau = nan\n");
      return 0;
    }
  stats_options whole = *o;
  whole.from = -INFINITY;
  series s;
  int rc = read_series (file, &whole, sign, &s);
  if (rc)
    return rc;
  size_t i0 = 0;
  while (i0 < s.n && s.t[i0] < o->from)
    i0++;
  couette_status st;
  stats_plateau_result p;
  couette_status_clear (&st);
  if (stats_plateau (s.t, s.x, s.n, i0, mean, err, tau, &p, &st))
    {
      cli_error (SUB, "%s: %s", file, st.msg);
      rc = couette_exit_code (st.code);
    }
  else
    printf ("tau_rise = %.6g\nswitches = %zu\nh_noise = %.4g\n"
            "reversed = %.4f\nt_plateau = %.6g\n", p.tau_rise, p.switches,
            p.h_noise, p.reversed, p.t_plateau);
  free (s.t);
  free (s.x);
  return rc;
}

static int
run_series (int nfiles, char **files, const stats_options *o,
            const double *signs)
{
  int several = nfiles > 1, rc = 0;
  double *means = malloc ((size_t) nfiles * sizeof *means);
  size_t used = 0;
  if (!means)
    {
      cli_error (SUB, "out of memory");
      return 1;
    }
  for (int k = 0; k < nfiles && !rc; k++)
    {
      series s;
      rc = read_series (files[k], o, signs[k], &s);
      if (rc)
        break;
      print_run ("rows", k, several, "%.0f", (double) s.n);
      print_run ("window_reached", k, several, "%.0f", s.reached);
      if (!s.reached || s.n < 2)
        {
          if (!several)
            printf ("mean = nan\nerr = nan\nnote = %s\n",
                    s.reached ? "fewer than 2 rows in the window"
                    : "the run stops before the window ends");
        }
      else
        {
          couette_status st;
          stats_blocking_workspace *w = stats_blocking_alloc (s.n, &st);
          stats_blocking_result b;
          if (!w || stats_blocking (s.x, s.n, w, &b, &st))
            {
              cli_error (SUB, "%s: %s", files[k], st.msg);
              rc = 1;
            }
          else
            {
              double dt = s.t[1] - s.t[0];
              stats_tau_result tr;
              int have_tau = s.n >= 2 * STATS_TAU_MAX_FRACTION
                && !stats_tau (s.x, s.n, &tr, NULL);
              print_run ("mean", k, several, "%.10g", b.mean);
              print_run ("err", k, several, "%.6g", b.err);
              print_run ("err_err", k, several, "%.3g", b.err_err);
              print_run ("err_converged", k, several, "%.0f", b.converged);
              print_run ("block", k, several, "%.6g", ldexp (dt, (int) b.level));
              print_run ("blocks", k, several, "%.0f", (double) b.blocks);
              print_run ("tau_int", k, several, "%.6g", have_tau ? tr.tau * dt : NAN);
              print_run ("tau_int_err", k, several, "%.3g",
                         have_tau ? tr.tau_err * dt : NAN);
              print_run ("tau_converged", k, several, "%.0f",
                         have_tau ? tr.converged : 0);
              /* the error of the mean from tau_int: sqrt(2 tau var / n) */
              print_run ("err_tau", k, several, "%.6g",
                         have_tau ? sqrt (2.0 * tr.tau
                                          * gsl_stats_variance (s.x, 1, s.n)
                                          / (double) s.n) : NAN);
              means[used++] = b.mean;
              if (o->plateau)
                rc = print_plateau (files[k], o, signs[k], b.mean, b.err,
                                    have_tau ? tr.tau * dt : NAN);
            }
          stats_blocking_free (w);
        }
      free (s.t);
      free (s.x);
    }
  if (!rc && several)
    print_ensemble (means, used, "runs");
  free (means);
  return rc;
}

static int
run_onset (int nfiles, char **files, const stats_options *o,
           const double *signs)
{
  int several = nfiles > 1, formed = 0, upper = 0, rc = 0;
  for (int k = 0; k < nfiles && !rc; k++)
    {
      series s;
      rc = read_series (files[k], o, signs[k], &s);
      if (rc)
        break;
      double dt = s.n >= 2 ? s.t[1] - s.t[0] : 0;
      size_t rows = dt > 0 ? (size_t) floor (o->block / dt + 0.5) : 0;
      couette_status st;
      stats_onset_result r;
      couette_status_clear (&st);
      if (rows < 1 || stats_onset (s.x, s.n, rows, ONSET_HOLD, ONSET_LEVEL,
                                   &r, &st))
        {
          cli_error (SUB, "%s: --onset=%g with rows %g apart: %s", files[k],
                     o->block, dt, rows < 1 ? "allowed a block of at least "
                     "one row" : st.msg);
          rc = rows < 1 || st.code == COUETTE_EINVAL ? 2 : 1;
        }
      else
        {
          print_run ("onset", k, several, "%.6g",
                     r.found ? s.t[r.block * rows] : INFINITY);
          print_run ("side", k, several, "%.0f", r.found ? r.side : 0);
          print_run ("level", k, several, "%.4g", r.found ? r.level : NAN);
          print_run ("sigma", k, several, "%.4g", r.sigma);
          print_run ("blocks", k, several, "%.0f", (double) r.blocks);
          formed += r.found;
          upper += r.found && r.side > 0;
        }
      free (s.t);
      free (s.x);
    }
  if (!rc)
    printf ("runs = %d\nformed = %d\nupper = %d\n", nfiles, formed, upper);
  return rc;
}

static int
run_decay (int nfiles, char **files, const stats_options *o,
           const double *signs)
{
  series *s = calloc ((size_t) nfiles, sizeof *s);
  double *y = NULL, *tc = NULL, *sum = NULL, *cnt = NULL;
  int rc = 0;
  if (!s)
    {
      cli_error (SUB, "out of memory");
      return 1;
    }
  double tmax = 0.0;
  for (int k = 0; k < nfiles && !rc; k++)
    {
      rc = read_series (files[k], o, signs[k], &s[k]);
      if (!rc && s[k].n > 0)
        tmax = fmax (tmax, s[k].t[s[k].n - 1]);
    }
  if (rc)
    goto done;
  /* bins [b BIN, (b + 1) BIN) from t = 0, as far as the longest run */
  size_t bins = (size_t) floor (tmax / o->bin) + 1;
  y = malloc ((size_t) nfiles * bins * sizeof *y);
  tc = malloc (bins * sizeof *tc);
  sum = malloc (bins * sizeof *sum);
  cnt = malloc (bins * sizeof *cnt);
  if (!y || !tc || !sum || !cnt)
    {
      cli_error (SUB, "out of memory");
      rc = 1;
      goto done;
    }
  for (size_t b = 0; b < bins; b++)
    tc[b] = ((double) b + 0.5) * o->bin;
  for (int k = 0; k < nfiles; k++)
    {
      memset (sum, 0, bins * sizeof *sum);
      memset (cnt, 0, bins * sizeof *cnt);
      for (size_t i = 0; i < s[k].n; i++)
        {
          size_t b = (size_t) floor (s[k].t[i] / o->bin);
          sum[b] += s[k].x[i];
          cnt[b] += 1.0;
        }
      for (size_t b = 0; b < bins; b++)
        y[(size_t) k * bins + b] = cnt[b] > 0 ? sum[b] / cnt[b] : NAN;
    }
  couette_status st;
  stats_decay_result d;
  couette_status_clear (&st);
  int fit = nfiles >= 2
    ? stats_decay (y, (size_t) nfiles, bins, tc, o->from, &d, &st)
    : couette_fail (&st, COUETTE_EINVAL, "--decay: %d run: allowed >= 2",
                    nfiles);
  printf ("runs = %d\n", nfiles);
  if (fit == COUETTE_OK)
    {
      printf ("bins = %zu\nrate = %.6g\nrate_err = %.4g\nrate_fit_err = %.4g\n"
              "rate_unbiased = %.6g\n", d.bins, d.rate, d.rate_err,
              d.rate_fit_err, d.rate_unbiased);
      /* a lifetime where the rate is 2 errors above 0, and the 95 %
       * (one-sided, Gaussian) lower bound 1/(rate + 2 err) */
      if (d.rate > 2.0 * d.rate_err)
        printf ("tau_d = %.4g\n", 1.0 / d.rate);
      else
        printf ("tau_d = inf\n");
      double hi = d.rate + 2.0 * d.rate_err, hf = d.rate + 2.0 * d.rate_fit_err;
      printf ("tau_lo95 = %.4g\n", hi > 0 ? 1.0 / hi : INFINITY);
      printf ("tau_fit_lo95 = %.4g\n", hf > 0 ? 1.0 / hf : INFINITY);
      printf ("first = %.6g\nfirst_err = %.3g\nt_first = %g\n"
              "last = %.6g\nlast_err = %.3g\nt_last = %g\n", d.first,
              d.first_err, d.t_first, d.last, d.last_err, d.t_last);
    }
  else if (fit == COUETTE_ENUMERIC || fit == COUETTE_EINVAL)
    printf ("bins = %zu\nrate = nan\nrate_err = nan\nrate_fit_err = nan\n"
            "tau_d = nan\ntau_lo95 = nan\nnote = %s\n",
            fit == COUETTE_ENUMERIC ? d.bins : 0, st.msg);
  else
    {
      cli_error (SUB, "%s", st.msg);
      rc = 1;
    }
done:
  for (int k = 0; k < nfiles; k++)
    {
      free (s[k].t);
      free (s[k].x);
    }
  free (s);
  free (y);
  free (tc);
  free (sum);
  free (cnt);
  return rc;
}

static int
run_scalar (int nfiles, char **files, const stats_options *o)
{
  const char *slash = strrchr (o->scalar, '/');
  if (!slash || slash[1] == '\0')
    {
      cli_error (SUB, "--scalar=%s: allowed GROUP/NAME, e.g. "
                 "/results/asymmetry", o->scalar);
      return 2;
    }
  char *group = strndup (o->scalar, (size_t) (slash - o->scalar));
  double *v = malloc ((size_t) nfiles * sizeof *v);
  int rc = 0;
  if (!group || !v)
    {
      cli_error (SUB, "out of memory");
      rc = 1;
    }
  for (int k = 0; k < nfiles && !rc; k++)
    {
      couette_status st;
      couette_status_clear (&st);
      h5file *file = h5file_open (files[k], &st);
      if (!file
          || h5file_scalar (file, group[0] ? group : "/", slash + 1, &v[k],
                            &st))
        {
          if (file)
            couette_context (&st, "%s: ", files[k]);
          rc = input_error (&st);
        }
      else if (!isfinite (v[k]))
        {
          cli_error (SUB, "%s: %s = %g: allowed a finite number", files[k],
                     o->scalar, v[k]);
          rc = 2;
        }
      h5file_close (file);
      if (!rc && nfiles > 1)
        printf ("value[%d] = %.10g\n", k, v[k]);
    }
  if (!rc)
    print_ensemble (v, (size_t) nfiles, "runs");
  free (group);
  free (v);
  return rc;
}

/* The end of reading the text file PATH from IN with status RC so far (1:
 * out of memory): a read error counts, IN is closed; the status. */
static int
close_input (FILE *in, const char *path, int rc)
{
  if (!rc && ferror (in))
    {
      cli_error (SUB, "%s: read error", path);
      rc = 2;
    }
  if (in != stdin)
    fclose (in);
  if (rc == 1)
    cli_error (SUB, "out of memory");
  return rc;
}

/* Rows of COLS finite numbers from the text file PATH (`-`: stdin) into
 * *DATA (malloc'd), *ROWS of them; blank lines and `#` comments skipped. */
static int
read_table (const char *path, int cols, double **data, size_t *rows)
{
  FILE *in = strcmp (path, "-") ? fopen (path, "r") : stdin;
  if (!in)
    {
      cli_error (SUB, "%s: %s", path, strerror (errno));
      return 2;
    }
  size_t cap = 64, n = 0, line = 0;
  double *d = malloc (cap * (size_t) cols * sizeof *d);
  char buf[4096];
  int rc = d ? 0 : 1;
  while (!rc && fgets (buf, sizeof buf, in))
    {
      line++;
      char *p = buf;
      while (*p == ' ' || *p == '\t')
        p++;
      if (*p == '#' || *p == '\n' || *p == '\0')
        continue;
      if (n == cap)
        {
          double *g = realloc (d, 2 * cap * (size_t) cols * sizeof *d);
          if (!g)
            {
              rc = 1;
              break;
            }
          d = g;
          cap *= 2;
        }
      for (int c = 0; c < cols; c++)
        {
          char *end;
          double v = strtod (p, &end);
          if (end == p || !isfinite (v))
            {
              cli_error (SUB, "%s:%zu: column %d: allowed a finite number",
                         path, line, c + 1);
              rc = 2;
              break;
            }
          d[n * (size_t) cols + (size_t) c] = v;
          p = end;
        }
      n++;
    }
  if ((rc = close_input (in, path, rc)))
    {
      free (d);
      return rc;
    }
  *data = d;
  *rows = n;
  return 0;
}

/* The value of KEY in the KEY=VALUE words of LINE; NAN without one. */
static double
word_value (const char *line, const char *key)
{
  size_t len = strlen (key);
  for (const char *p = line; *p;)
    {
      while (*p == ' ' || *p == '\t')
        p++;
      if (!strncmp (p, key, len) && p[len] == '=')
        return strtod (p + len + 1, NULL);
      while (*p && *p != ' ' && *p != '\t')
        p++;
    }
  return NAN;
}

/* The runs of the text file PATH (`-`: stdin), one `SIGN key=value...`
 * line each, into *RUNS (malloc'd), *N of them. */
static int
read_seeds (const char *path, stats_seed_run **runs, size_t *n)
{
  FILE *in = strcmp (path, "-") ? fopen (path, "r") : stdin;
  if (!in)
    {
      cli_error (SUB, "%s: %s", path, strerror (errno));
      return 2;
    }
  size_t cap = 16, line = 0;
  stats_seed_run *r = malloc (cap * sizeof *r);
  char buf[8192];
  int rc = r ? 0 : 1;
  *n = 0;
  while (!rc && fgets (buf, sizeof buf, in))
    {
      line++;
      char *end;
      double sign = strtod (buf, &end);
      if (end == buf && strspn (buf, " \t\n") == strlen (buf))
        continue;
      if (end == buf || (sign != 1.0 && sign != -1.0))
        {
          cli_error (SUB, "%s:%zu: allowed a line `SIGN key=value...`, SIGN 1 or -1",
                     path, line);
          rc = 2;
          break;
        }
      if (*n == cap)
        {
          stats_seed_run *g = realloc (r, 2 * cap * sizeof *r);
          if (!g)
            {
              rc = 1;
              break;
            }
          r = g;
          cap *= 2;
        }
      stats_seed_run *u = r + (*n)++;
      u->sign_vd = sign;
      u->a = word_value (end, "A");
      u->a_err = word_value (end, "A_err");
      u->a_converged = word_value (end, "A_conv") == 1.0;
      u->blocks = word_value (end, "blocks");
      u->tau_rise = word_value (end, "tau_rise");
      u->tau_c = word_value (end, "tau_c");
      u->h_noise = word_value (end, "h_noise");
      u->switches = word_value (end, "switches");
      u->t_plateau = word_value (end, "t_plateau");
      u->reversed = word_value (end, "reversed");
      u->dn = word_value (end, "dn");
    }
  if ((rc = close_input (in, path, rc)))
    {
      free (r);
      return rc;
    }
  *runs = r;
  return 0;
}

static int
run_seeds (const char *path)
{
  stats_seed_run *runs;
  size_t n;
  int rc = read_seeds (path, &runs, &n);
  if (rc)
    return rc;
  couette_status st;
  stats_seeds_result e;
  if (stats_seeds (runs, n, &e, &st))
    {
      cli_error (SUB, "%s: %s", path, st.msg);
      free (runs);
      return couette_exit_code (st.code);
    }
  free (runs);
  printf ("runs = %zu\n", e.runs);
  if (!e.runs)
    return 0;
  printf ("absA = %.6g\nabsA_err = %.6g\nalA = %.6g\nalA_err = %.6g\n"
          "decided = %zu\nunconverged = %zu\nfollowed = %zu\nfollow = %.6g\n"
          "follow_err = %.6g\nfollow_lo95 = %.6g\nchi2 = %.6g\nchi2_ref = %.6g\n"
          "chi2_sd = %.6g\ntau_rise = %.6g\ntau_rise_err = %.6g\ntau_c = %.6g\n"
          "resolved = %zu\nswitches = %g\nt_obs = %g\nreversed = %.6g\n"
          "dn = %.6g\ndn_err = %.6g\n",
          e.abs_a, e.abs_a_err, e.al_a, e.al_a_err, e.decided, e.unconverged,
          e.followed, e.follow, e.follow_err, e.follow_lo95, e.chi2, e.chi2_ref,
          e.chi2_sd, e.tau_rise, e.tau_rise_err, e.tau_c, e.resolved, e.switches,
          e.t_obs, e.reversed, e.dn, e.dn_err);
  return 0;
}

static int
run_mean (const char *path)
{
  double *v;
  size_t n;
  int rc = read_table (path, 1, &v, &n);
  if (rc)
    return rc;
  print_ensemble (v, n, "n");
  free (v);
  return 0;
}

/* The `w x` lines of PATH: the weighted mean of x and its weighted
 * variance about it, sum w (x - mean)^2 / sum w (the variance of the
 * distribution the weights describe, as of a profile's stripes). */
static int
run_weighted (const char *path)
{
  double *d;
  size_t n;
  int rc = read_table (path, 2, &d, &n);
  if (rc)
    return rc;
  double w = 0.0, wx = 0.0, wv = 0.0;
  for (size_t i = 0; i < n; i++)
    if (d[2 * i] < 0.0)
      {
        cli_error (SUB, "%s: weight %g on row %zu: allowed weights >= 0", path,
                   d[2 * i], i + 1);
        free (d);
        return 2;
      }
    else
      {
        w += d[2 * i];
        wx += d[2 * i] * d[2 * i + 1];
      }
  double m = w > 0.0 ? wx / w : NAN;
  for (size_t i = 0; i < n; i++)
    wv += d[2 * i] * (d[2 * i + 1] - m) * (d[2 * i + 1] - m);
  printf ("n = %zu\nweight = %.10g\nmean = %.10g\nvar = %.10g\n", n, w, m,
          w > 0.0 ? wv / w : NAN);
  free (d);
  return 0;
}

/* --channel: the summary of the run FILE's stripe profiles and stress
 * (stats/channel.h); T_rot where the file has it. */
static int
run_channel (const char *path, const stats_options *o)
{
  static const char *const names[] = {
    "/profiles/y", "/profiles/u_x", "/profiles/T_x", "/profiles/T_y",
    "/profiles/area_fraction", "/stress/P_yy", "/stress/wall_P_xy",
    "/stress/wall_P_yy", "/profiles/T_rot" };
  enum { NAMES = sizeof names / sizeof *names, WALLS = 6, ROT = 8 };
  couette_status st;
  couette_status_clear (&st);
  h5file *file = h5file_open (path, &st);
  if (!file)
    return input_error (&st);
  double *d[NAMES] = { NULL };
  size_t rows[NAMES] = { 0 }, cols;
  int rc = 0;
  for (int k = 0; k < NAMES && !rc; k++)
    {
      if (k == ROT && !h5file_has (file, names[k]))
        break;
      if (h5file_read (file, names[k], &d[k], &rows[k], &cols, &st))
        {
          couette_context (&st, "%s: ", path);
          rc = input_error (&st);
        }
      else if (rows[k] != (k >= WALLS && k < ROT ? 2 : rows[0]))
        {
          cli_error (SUB, "%s: %s has %zu rows, expected %zu", path, names[k],
                     rows[k], k >= WALLS && k < ROT ? (size_t) 2 : rows[0]);
          rc = 2;
        }
    }
  stats_channel_result r;
  if (!rc && stats_channel (d[0], d[1], d[2], d[3], d[ROT], d[4], d[5], rows[0], d[6],
                            d[7], o->channel[0], o->channel[1], &r, &st))
    {
      cli_error (SUB, "%s: %s", path, st.msg);
      rc = 2;
    }
  if (!rc)
    printf ("T_center = %.10g\nT_rot_over_T = %.10g\nshear_rate_center = %.10g\n"
            "slip = %.10g\nP_yy_wall = %.10g\nS_over_N = %.10g\nP_yy_bulk = %.10g\n"
            "P_xy_lower = %.10g\nP_xy_upper = %.10g\nnu_center = %.10g\n",
            r.T_center, r.T_rot_over_T, r.shear_rate_center, r.slip, r.P_yy_wall,
            r.S_over_N, r.P_yy_bulk, r.P_xy_lower, r.P_xy_upper, r.nu_center);
  for (int k = 0; k < NAMES; k++)
    free (d[k]);
  h5file_close (file);
  return rc;
}

static int
run_hinge (const char *path, const stats_options *o)
{
  double *d;
  size_t n;
  int rc = read_table (path, 3, &d, &n);
  if (rc)
    return rc;
  double *x = malloc (3 * (n + 1) * sizeof *x);
  couette_status st;
  stats_hinge_workspace *w = stats_hinge_alloc (n + 1, &st);
  if (!x || !w)
    {
      cli_error (SUB, "out of memory");
      rc = 1;
      goto done;
    }
  double *y = x + n + 1, *e = y + n + 1;
  for (size_t i = 0; i < n; i++)
    {
      x[i] = d[3 * i];
      y[i] = d[3 * i + 1];
      e[i] = d[3 * i + 2];
    }
  stats_hinge_result h;
  couette_status_clear (&st);
  rc = stats_hinge (x, y, e, n, o->side, o->step, w, &h, &st);
  printf ("points = %zu\n", n);
  if (rc == COUETTE_OK)
    printf ("knee = %.6g\nknee_err = %.4g\nknee_lo = %.6g\nknee_hi = %.6g\n"
            "knee_bounded = %d\nslope = %.6g\nslope_err = %.4g\n"
            "plateau = %.6g\nplateau_err = %.4g\nchi2 = %.4g\ndof = %zu\n",
            h.knee, (h.knee_hi - h.knee_lo) / 2.0, h.knee_lo, h.knee_hi,
            h.bounded, h.slope, h.slope_err, h.plateau, h.plateau_err, h.chi2,
            h.dof);
  else if (rc == COUETTE_ENUMERIC)
    {
      printf ("knee = nan\nknee_err = nan\nslope = nan\nslope_err = nan\n"
              "note = %s\n", st.msg);
      rc = 0;
    }
  else
    {
      cli_error (SUB, "%s: %s", path, st.msg);
      rc = couette_exit_code (rc);
    }
done:
  stats_hinge_free (w);
  free (x);
  free (d);
  return rc;
}

static int
run_binomial (const stats_options *o)
{
  couette_status st;
  double lo, hi, cdf;
  if (stats_binomial_lower (o->k, o->n, o->alpha, &lo, &st)
      || stats_binomial_upper (o->k, o->n, o->alpha, &hi, &st)
      || (o->have_p && stats_binomial_cdf (o->k, o->n, o->p, &cdf, &st)))
    {
      cli_error (SUB, "--binomial=%u/%u: %s", o->k, o->n, st.msg);
      return 2;
    }
  printf ("k = %u\nn = %u\nfraction = %.6g\nlower = %.6g\nupper = %.6g\n",
          o->k, o->n, (double) o->k / o->n, lo, hi);
  if (o->have_p)
    printf ("cdf = %.6g\n", cdf);
  return 0;
}

/* Student's t with o->dof degrees of freedom (any > 0: Welch's are not
 * whole): the two-sided quantile at level alpha and, with --t, the
 * two-sided tail probability of t. */
static int
run_student (const stats_options *o)
{
  couette_status st;
  double q;
  if (stats_student_quantile (o->dof, o->alpha, &q, &st))
    {
      cli_error (SUB, "--student=%g --alpha=%g: %s", o->dof, o->alpha, st.msg);
      return 2;
    }
  printf ("dof = %g\nalpha = %g\nquantile = %.6g\n", o->dof, o->alpha, q);
  if (o->have_t)
    printf ("p = %.6g\n", 2.0 * gsl_cdf_tdist_Q (fabs (o->t), o->dof));
  return 0;
}

/* Welch's test of o->welch at level o->alpha.  The test takes the whole
 * number of degrees of freedom below Welch's (test_dof), the
 * conservative rounding of the tables: the level is then at most
 * alpha. */
static int
run_welch (const stats_options *o)
{
  const double *w = o->welch;
  couette_status st;
  stats_welch_result r;
  double q;
  if (stats_welch (w[0], w[1], (size_t) w[2], w[3], w[4], (size_t) w[5], &r, &st))
    {
      cli_error (SUB, "--welch: %s", st.msg);
      return 2;
    }
  double dof = floor (r.dof);
  if (stats_student_quantile (dof, o->alpha, &q, &st))
    {
      cli_error (SUB, "--welch --alpha=%g: %s", o->alpha, st.msg);
      return 2;
    }
  double p = 2.0 * gsl_cdf_tdist_Q (fabs (r.t), dof);
  printf ("diff = %.17g\nerr = %.17g\nt = %.6g\ndof = %.6g\ntest_dof = %g\n"
          "p = %.6g\nalpha = %g\nquantile = %.6g\nagree = %d\n", r.diff, r.err,
          r.t, r.dof, dof, p, o->alpha, q, fabs (r.t) <= q);
  return 0;
}

/* TEXT as N comma-separated finite numbers into W; else a message naming
 * --OPT and its FORM. */
static int
parse_numbers (const char *opt, const char *form, const char *text, int n,
               double *w)
{
  char *end;
  const char *at = text;
  for (int i = 0; i < n; i++)
    {
      errno = 0;
      w[i] = strtod (at, &end);
      if (end == at || errno || !isfinite (w[i])
          || *end != (i < n - 1 ? ',' : '\0'))
        {
          cli_error (SUB, "--%s=%s: allowed %s (%d finite numbers)", opt, text,
                     form, n);
          return 0;
        }
      at = end + 1;
    }
  return 1;
}

/* TEXT as X,EX,NX,Y,EY,NY into W, the seed counts whole numbers >= 2. */
static int
parse_welch (const char *text, double *w)
{
  if (!parse_numbers ("welch", "X,EX,NX,Y,EY,NY", text, 6, w))
    return 0;
  for (int i = 2; i < 6; i += 3)
    if (!(w[i] >= 2.0 && w[i] <= 1e9) || w[i] != floor (w[i]))
      {
        cli_error (SUB, "--welch=%s: seed count %g: allowed a whole number >= 2",
                   text, w[i]);
        return 0;
      }
  return 1;
}

/* --compare at the threshold --q, or Student's quantile with --dof. */
static int
run_compare (const stats_options *o)
{
  const double *c = o->compare;
  couette_status st;
  stats_compare_result r;
  double q = o->q;
  couette_status_clear (&st);
  if (o->have_compare_dof
      && stats_student_quantile (o->compare_dof, o->alpha, &q, &st))
    {
      cli_error (SUB, "--compare --dof=%g --alpha=%g: %s", o->compare_dof,
                 o->alpha, st.msg);
      return 2;
    }
  int rc = stats_compare (c[0], c[1], c[2], c[3], &r, &st);
  if (rc == COUETTE_EINVAL)
    {
      cli_error (SUB, "--compare: %s", st.msg);
      return 2;
    }
  printf ("diff = %.10g\nerr = %.6g\nz = %.4g\nrel = %.6g\nrel_err = %.4g\n"
          "q = %.6g\n", r.diff, r.err, r.z, r.rel, r.rel_err, q);
  if (rc == COUETTE_OK)
    printf ("side = %d\n", stats_side (r.z, q));
  else
    printf ("side = nan\nnote = %s\n", st.msg);
  return 0;
}

enum
{ OPT_FROM = 256, OPT_TO, OPT_DECAY, OPT_SCALAR, OPT_MEAN, OPT_HINGE, OPT_STEP,
  OPT_BINOMIAL, OPT_ALPHA, OPT_P, OPT_STUDENT, OPT_T, OPT_WELCH,
  OPT_SEEDS, OPT_COMPARE, OPT_Q, OPT_DOF, OPT_PLATEAU, OPT_WEIGHTED, OPT_ONSET,
  OPT_CHANNEL };

int
cmd_stats (int argc, char **argv)
{
  /* --lifetime FILE: its own command (src/cli/stats_lifetime.c) */
  if (argc >= 2 && strcmp (argv[1], "--lifetime") == 0)
    return stats_lifetime_command (argc, argv);
  static const struct option longopts[] = {
    { "dataset", required_argument, NULL, 'd' },
    { "time", required_argument, NULL, 't' },
    { "sign", required_argument, NULL, 's' },
    { "from", required_argument, NULL, OPT_FROM },
    { "to", required_argument, NULL, OPT_TO },
    { "decay", required_argument, NULL, OPT_DECAY },
    { "onset", required_argument, NULL, OPT_ONSET },
    { "scalar", required_argument, NULL, OPT_SCALAR },
    { "mean", no_argument, NULL, OPT_MEAN },
    { "seeds", no_argument, NULL, OPT_SEEDS },
    { "hinge", required_argument, NULL, OPT_HINGE },
    { "step", required_argument, NULL, OPT_STEP },
    { "binomial", required_argument, NULL, OPT_BINOMIAL },
    { "alpha", required_argument, NULL, OPT_ALPHA },
    { "p", required_argument, NULL, OPT_P },
    { "student", required_argument, NULL, OPT_STUDENT },
    { "t", required_argument, NULL, OPT_T },
    { "welch", required_argument, NULL, OPT_WELCH },
    { "compare", required_argument, NULL, OPT_COMPARE },
    { "q", required_argument, NULL, OPT_Q },
    { "dof", required_argument, NULL, OPT_DOF },
    { "plateau", no_argument, NULL, OPT_PLATEAU },
    { "weighted", no_argument, NULL, OPT_WEIGHTED },
    { "channel", required_argument, NULL, OPT_CHANNEL },
    { "help", no_argument, NULL, 'h' },
    { NULL, 0, NULL, 0 }
  };
  stats_options o = { MODE_SERIES, "/timeseries/asymmetry", "/timeseries/t",
                      NULL, NULL, -INFINITY, INFINITY, 0.0, 0.001, 0.05, 0.0,
                      0.0, 0, 0, 0.0, STATS_HINGE_BELOW, 0, 0, { 0 }, { 0 },
                      2.0, 0.0, 0, 0, 0.0, { 0 } };
  int c;
  char slash;

  optind = 1;
  while ((c = getopt_long (argc, argv, "d:t:s:h", longopts, NULL)) != -1)
    switch (c)
      {
      case 'd':
        o.dataset = optarg;
        break;
      case 't':
        o.time = optarg;
        break;
      case 's':
        o.signs = optarg;
        break;
      case OPT_FROM:
        if (!parse_double ("from", optarg, &o.from))
          return cli_usage_error (SUB);
        break;
      case OPT_TO:
        if (!parse_double ("to", optarg, &o.to))
          return cli_usage_error (SUB);
        break;
      case OPT_DECAY:
        o.mode = MODE_DECAY;
        if (!parse_positive ("decay", optarg, "a bin width", &o.bin))
          return cli_usage_error (SUB);
        break;
      case OPT_ONSET:
        o.mode = MODE_ONSET;
        if (!parse_positive ("onset", optarg, "a block length", &o.block))
          return cli_usage_error (SUB);
        break;
      case OPT_SCALAR:
        o.mode = MODE_SCALAR;
        o.scalar = optarg;
        break;
      case OPT_MEAN:
        o.mode = MODE_MEAN;
        break;
      case OPT_SEEDS:
        o.mode = MODE_SEEDS;
        break;
      case OPT_HINGE:
        o.mode = MODE_HINGE;
        if (!strcmp (optarg, "below"))
          o.side = STATS_HINGE_BELOW;
        else if (!strcmp (optarg, "above"))
          o.side = STATS_HINGE_ABOVE;
        else
          {
            cli_error (SUB, "--hinge=%s: allowed below or above", optarg);
            return cli_usage_error (SUB);
          }
        break;
      case OPT_STEP:
        if (!parse_double ("step", optarg, &o.step))
          return cli_usage_error (SUB);
        break;
      case OPT_BINOMIAL:
        o.mode = MODE_BINOMIAL;
        if (sscanf (optarg, "%u%c%u", &o.k, &slash, &o.n) != 3 || slash != '/')
          {
            cli_error (SUB, "--binomial=%s: allowed K/N, whole numbers", optarg);
            return cli_usage_error (SUB);
          }
        break;
      case OPT_ALPHA:
        if (!parse_double ("alpha", optarg, &o.alpha))
          return cli_usage_error (SUB);
        break;
      case OPT_P:
        if (!parse_double ("p", optarg, &o.p))
          return cli_usage_error (SUB);
        o.have_p = 1;
        break;
      case OPT_STUDENT:
        o.mode = MODE_STUDENT;
        if (!parse_double ("student", optarg, &o.dof))
          return cli_usage_error (SUB);
        break;
      case OPT_T:
        if (!parse_double ("t", optarg, &o.t))
          return cli_usage_error (SUB);
        o.have_t = 1;
        break;
      case OPT_WELCH:
        o.mode = MODE_WELCH;
        if (!parse_welch (optarg, o.welch))
          return cli_usage_error (SUB);
        break;
      case OPT_COMPARE:
        o.mode = MODE_COMPARE;
        if (!parse_numbers ("compare", "X,EX,Y,EY", optarg, 4, o.compare))
          return cli_usage_error (SUB);
        break;
      case OPT_Q:
        if (!parse_positive ("q", optarg, "a threshold", &o.q))
          return cli_usage_error (SUB);
        break;
      case OPT_DOF:
        if (!parse_double ("dof", optarg, &o.compare_dof))
          return cli_usage_error (SUB);
        o.have_compare_dof = 1;
        break;
      case OPT_CHANNEL:
        o.mode = MODE_CHANNEL;
        if (!parse_numbers ("channel", "HALF_WIDTH,U", optarg, 2, o.channel))
          return cli_usage_error (SUB);
        break;
      case OPT_WEIGHTED:
        o.mode = MODE_WEIGHTED;
        break;
      case OPT_PLATEAU:
        o.plateau = 1;
        break;
      case 'h':
        stats_usage (stdout);
        return 0;
      default:
        return cli_usage_error (SUB);
      }
  int nfiles = argc - optind;
  char **files = argv + optind;
  if (o.mode == MODE_BINOMIAL || o.mode == MODE_STUDENT || o.mode == MODE_WELCH
      || o.mode == MODE_COMPARE)
    {
      if (nfiles)
        {
          cli_error (SUB, "--%s takes no FILE (got %s)", mode_option[o.mode],
                     files[0]);
          return cli_usage_error (SUB);
        }
      return o.mode == MODE_BINOMIAL ? run_binomial (&o)
        : o.mode == MODE_STUDENT ? run_student (&o)
        : o.mode == MODE_WELCH ? run_welch (&o) : run_compare (&o);
    }
  if (o.plateau && (o.mode != MODE_SERIES || nfiles != 1))
    {
      cli_error (SUB, "--plateau: allowed with one FILE's series only");
      return cli_usage_error (SUB);
    }
  if (nfiles < 1)
    {
      cli_error (SUB, "expected at least one FILE");
      return cli_usage_error (SUB);
    }
  if ((o.mode == MODE_MEAN || o.mode == MODE_HINGE || o.mode == MODE_SEEDS
       || o.mode == MODE_WEIGHTED || o.mode == MODE_CHANNEL) && nfiles != 1)
    {
      cli_error (SUB, "--%s takes one FILE (got %d)", mode_option[o.mode],
                 nfiles);
      return cli_usage_error (SUB);
    }
  if (o.from > o.to)
    {
      cli_error (SUB, "--from=%g --to=%g: allowed FROM <= TO", o.from, o.to);
      return cli_usage_error (SUB);
    }
  int rc;
  if (o.mode == MODE_MEAN)
    rc = run_mean (files[0]);
  else if (o.mode == MODE_WEIGHTED)
    rc = run_weighted (files[0]);
  else if (o.mode == MODE_CHANNEL)
    rc = run_channel (files[0], &o);
  else if (o.mode == MODE_SEEDS)
    rc = run_seeds (files[0]);
  else if (o.mode == MODE_HINGE)
    rc = run_hinge (files[0], &o);
  else if (o.mode == MODE_SCALAR)
    rc = run_scalar (nfiles, files, &o);
  else
    {
      double *signs = malloc ((size_t) nfiles * sizeof *signs);
      if (!signs)
        {
          cli_error (SUB, "out of memory");
          return 1;
        }
      if (!parse_signs (o.signs, nfiles, signs))
        rc = cli_usage_error (SUB);
      else if (o.mode == MODE_DECAY)
        rc = run_decay (nfiles, files, &o, signs);
      else if (o.mode == MODE_ONSET)
        rc = run_onset (nfiles, files, &o, signs);
      else
        rc = run_series (nfiles, files, &o, signs);
      free (signs);
    }
  if (!rc && fflush (stdout) != 0)
    {
      cli_error (SUB, "write error");
      rc = 1;
    }
  return rc;
}
