/* couette stats: the modes that read run files (HDF5, through io/):
 * a series over a window (blocking error, tau_int, --plateau), its onset
 * (--onset) and the decay of the ensemble mean (--decay), a scalar over
 * the runs (--scalar) and the channel summary (--channel). */
#include <config.h>
#include "cli/stats_modes.h"

#include "cli/commands.h"
#include "io/read.h"
#include "stats/blocking.h"
#include "stats/channel.h"
#include "stats/decay.h"
#include "stats/onset.h"
#include "stats/plateau.h"
#include "stats/tau.h"
#include "status.h"

#include <gsl/gsl_statistics_double.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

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
  cli_error (STATS_SUB, "%s", status->msg);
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
      cli_error (STATS_SUB, "%s: %s (%zu x %zu) and %s (%zu x %zu): allowed two "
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
            cli_error (STATS_SUB, "%s: %s row %zu (t = %g) is %g: allowed a finite "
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
      cli_error (STATS_SUB, "%s: %s", file, st.msg);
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

int
cmd_stats_series (int nfiles, char **files, const stats_options *o,
            const double *signs)
{
  int several = nfiles > 1, rc = 0;
  double *means = malloc ((size_t) nfiles * sizeof *means);
  size_t used = 0;
  if (!means)
    {
      cli_error (STATS_SUB, "out of memory");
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
              cli_error (STATS_SUB, "%s: %s", files[k], st.msg);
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
    cmd_stats_print_ensemble (means, used, "runs");
  free (means);
  return rc;
}

int
cmd_stats_onset (int nfiles, char **files, const stats_options *o,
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
      if (rows < 1 || stats_onset (s.x, s.n, rows, STATS_ONSET_HOLD, STATS_ONSET_LEVEL,
                                   &r, &st))
        {
          cli_error (STATS_SUB, "%s: --onset=%g with rows %g apart: %s", files[k],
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

int
cmd_stats_decay (int nfiles, char **files, const stats_options *o,
           const double *signs)
{
  series *s = calloc ((size_t) nfiles, sizeof *s);
  double *y = NULL, *tc = NULL, *sum = NULL, *cnt = NULL;
  int rc = 0;
  if (!s)
    {
      cli_error (STATS_SUB, "out of memory");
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
      cli_error (STATS_SUB, "out of memory");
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
      cli_error (STATS_SUB, "%s", st.msg);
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

int
cmd_stats_scalar (int nfiles, char **files, const stats_options *o)
{
  const char *slash = strrchr (o->scalar, '/');
  if (!slash || slash[1] == '\0')
    {
      cli_error (STATS_SUB, "--scalar=%s: allowed GROUP/NAME, e.g. "
                 "/results/asymmetry", o->scalar);
      return 2;
    }
  char *group = strndup (o->scalar, (size_t) (slash - o->scalar));
  double *v = malloc ((size_t) nfiles * sizeof *v);
  int rc = 0;
  if (!group || !v)
    {
      cli_error (STATS_SUB, "out of memory");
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
          cli_error (STATS_SUB, "%s: %s = %g: allowed a finite number", files[k],
                     o->scalar, v[k]);
          rc = 2;
        }
      h5file_close (file);
      if (!rc && nfiles > 1)
        printf ("value[%d] = %.10g\n", k, v[k]);
    }
  if (!rc)
    cmd_stats_print_ensemble (v, (size_t) nfiles, "runs");
  free (group);
  free (v);
  return rc;
}

/* --channel: the summary of the run FILE's stripe profiles and stress
 * (stats/channel.h); T_rot where the file has it. */
int
cmd_stats_channel (const char *path, const stats_options *o)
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
          cli_error (STATS_SUB, "%s: %s has %zu rows, expected %zu", path, names[k],
                     rows[k], k >= WALLS && k < ROT ? (size_t) 2 : rows[0]);
          rc = 2;
        }
    }
  stats_channel_result r;
  if (!rc && stats_channel (d[0], d[1], d[2], d[3], d[ROT], d[4], d[5], rows[0], d[6],
                            d[7], o->channel[0], o->channel[1], &r, &st))
    {
      cli_error (STATS_SUB, "%s: %s", path, st.msg);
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
