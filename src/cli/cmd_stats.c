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
 * lasting departure from zero (--onset); a channel's summary (--channel);
 * the runs' profiles against a theory's, stripe by stripe (--profiles,
 * cli/stats_profiles.c).
 *
 * This file: the help, the options and the dispatch to the modes
 * (stats_modes.h). */
#include <config.h>
#include "cli/commands.h"
#include "cli/stats_modes.h"
#include "cli/stats_profiles.h"
#include "cli/stats_lifetime.h"
#include "stats/hinge.h"

#include <errno.h>
#include <getopt.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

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
           "      --profiles=THEORY  the runs FILE... (one scene, independent\n"
           "                      seeds) against the steady state THEORY (couette\n"
           "                      jr --steady -o), stripe by stripe: for each of\n"
           "                      nu, u_x, T, T_rot, P_xy, P_yy the runs' mean and\n"
           "                      error per stripe beside the theory at the\n"
           "                      stripe centre, z = (theory - mean) / err and\n"
           "                      rel = theory / mean - 1; printed per profile:\n"
           "                      compared (stripes), max_abs_z at worst_y,\n"
           "                      beyond (|z| > Q), rms_z, max_abs_rel,\n"
           "                      bulk_max_abs_z (|y| <= L/4)\n"
           "      --table=FILE    (--profiles) every stripe's numbers to FILE\n"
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
           "      --q=Q           the threshold of --compare and --profiles\n"
           "                      (default 2), or\n"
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
           "is no failure.\n", STATS_ONSET_HOLD, STATS_ONSET_LEVEL);
}


/* The option that selects each mode, for the messages that name it. */
static const char *const mode_option[] = {
  [MODE_SERIES] = "dataset", [MODE_DECAY] = "decay", [MODE_SCALAR] = "scalar",
  [MODE_MEAN] = "mean", [MODE_HINGE] = "hinge", [MODE_BINOMIAL] = "binomial",
  [MODE_STUDENT] = "student", [MODE_WELCH] = "welch", [MODE_SEEDS] = "seeds",
  [MODE_COMPARE] = "compare", [MODE_WEIGHTED] = "weighted", [MODE_ONSET] = "onset",
  [MODE_CHANNEL] = "channel", [MODE_PROFILES] = "profiles" };

/* TEXT as a finite number into *OUT; else a message naming --OPT. */
static int
parse_double (const char *opt, const char *text, double *out)
{
  char *end;
  errno = 0;
  double v = strtod (text, &end);
  if (errno || end == text || *end || !isfinite (v))
    {
      cli_error (STATS_SUB, "--%s=%s: allowed a finite number", opt, text);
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
  cli_error (STATS_SUB, "--%s=%s: allowed %s > 0", opt, text, what);
  return 0;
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
          cli_error (STATS_SUB, "--sign=%s: allowed %d comma-separated +1 or -1, "
                     "one per FILE", list, nfiles);
          return 0;
        }
      signs[i] = (double) v;
      p = end + 1;
    }
  if (p[-1] != '\0')
    {
      cli_error (STATS_SUB, "--sign=%s: more signs than the %d FILEs", list, nfiles);
      return 0;
    }
  return 1;
}

/* Mean, standard error, standard deviation, range and sum of V[0..N-1]. */
void
cmd_stats_print_ensemble (const double *v, size_t n, const char *count_name)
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
          cli_error (STATS_SUB, "--%s=%s: allowed %s (%d finite numbers)", opt, text,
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
        cli_error (STATS_SUB, "--welch=%s: seed count %g: allowed a whole number >= 2",
                   text, w[i]);
        return 0;
      }
  return 1;
}

enum
{ OPT_FROM = 256, OPT_TO, OPT_DECAY, OPT_SCALAR, OPT_MEAN, OPT_HINGE, OPT_STEP,
  OPT_BINOMIAL, OPT_ALPHA, OPT_P, OPT_STUDENT, OPT_T, OPT_WELCH,
  OPT_SEEDS, OPT_COMPARE, OPT_Q, OPT_DOF, OPT_PLATEAU, OPT_WEIGHTED, OPT_ONSET,
  OPT_CHANNEL, OPT_PROFILES, OPT_TABLE };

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
    { "profiles", required_argument, NULL, OPT_PROFILES },
    { "table", required_argument, NULL, OPT_TABLE },
    { "help", no_argument, NULL, 'h' },
    { NULL, 0, NULL, 0 }
  };
  stats_options o = { MODE_SERIES, "/timeseries/asymmetry", "/timeseries/t",
                      NULL, NULL, -INFINITY, INFINITY, 0.0, 0.001, 0.05, 0.0,
                      0.0, 0, 0, 0.0, STATS_HINGE_BELOW, 0, 0, { 0 }, { 0 },
                      2.0, 0.0, 0, 0, 0.0, { 0 }, NULL, NULL };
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
          return cli_usage_error (STATS_SUB);
        break;
      case OPT_TO:
        if (!parse_double ("to", optarg, &o.to))
          return cli_usage_error (STATS_SUB);
        break;
      case OPT_DECAY:
        o.mode = MODE_DECAY;
        if (!parse_positive ("decay", optarg, "a bin width", &o.bin))
          return cli_usage_error (STATS_SUB);
        break;
      case OPT_ONSET:
        o.mode = MODE_ONSET;
        if (!parse_positive ("onset", optarg, "a block length", &o.block))
          return cli_usage_error (STATS_SUB);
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
            cli_error (STATS_SUB, "--hinge=%s: allowed below or above", optarg);
            return cli_usage_error (STATS_SUB);
          }
        break;
      case OPT_STEP:
        if (!parse_double ("step", optarg, &o.step))
          return cli_usage_error (STATS_SUB);
        break;
      case OPT_BINOMIAL:
        o.mode = MODE_BINOMIAL;
        if (sscanf (optarg, "%u%c%u", &o.k, &slash, &o.n) != 3 || slash != '/')
          {
            cli_error (STATS_SUB, "--binomial=%s: allowed K/N, whole numbers", optarg);
            return cli_usage_error (STATS_SUB);
          }
        break;
      case OPT_ALPHA:
        if (!parse_double ("alpha", optarg, &o.alpha))
          return cli_usage_error (STATS_SUB);
        break;
      case OPT_P:
        if (!parse_double ("p", optarg, &o.p))
          return cli_usage_error (STATS_SUB);
        o.have_p = 1;
        break;
      case OPT_STUDENT:
        o.mode = MODE_STUDENT;
        if (!parse_double ("student", optarg, &o.dof))
          return cli_usage_error (STATS_SUB);
        break;
      case OPT_T:
        if (!parse_double ("t", optarg, &o.t))
          return cli_usage_error (STATS_SUB);
        o.have_t = 1;
        break;
      case OPT_WELCH:
        o.mode = MODE_WELCH;
        if (!parse_welch (optarg, o.welch))
          return cli_usage_error (STATS_SUB);
        break;
      case OPT_COMPARE:
        o.mode = MODE_COMPARE;
        if (!parse_numbers ("compare", "X,EX,Y,EY", optarg, 4, o.compare))
          return cli_usage_error (STATS_SUB);
        break;
      case OPT_Q:
        if (!parse_positive ("q", optarg, "a threshold", &o.q))
          return cli_usage_error (STATS_SUB);
        break;
      case OPT_DOF:
        if (!parse_double ("dof", optarg, &o.compare_dof))
          return cli_usage_error (STATS_SUB);
        o.have_compare_dof = 1;
        break;
      case OPT_CHANNEL:
        o.mode = MODE_CHANNEL;
        if (!parse_numbers ("channel", "HALF_WIDTH,U", optarg, 2, o.channel))
          return cli_usage_error (STATS_SUB);
        break;
      case OPT_PROFILES:
        o.mode = MODE_PROFILES;
        o.theory = optarg;
        break;
      case OPT_TABLE:
        o.table = optarg;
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
        return cli_usage_error (STATS_SUB);
      }
  int nfiles = argc - optind;
  char **files = argv + optind;
  if (o.mode == MODE_BINOMIAL || o.mode == MODE_STUDENT || o.mode == MODE_WELCH
      || o.mode == MODE_COMPARE)
    {
      if (nfiles)
        {
          cli_error (STATS_SUB, "--%s takes no FILE (got %s)", mode_option[o.mode],
                     files[0]);
          return cli_usage_error (STATS_SUB);
        }
      return o.mode == MODE_BINOMIAL ? cmd_stats_binomial (&o)
        : o.mode == MODE_STUDENT ? cmd_stats_student (&o)
        : o.mode == MODE_WELCH ? cmd_stats_welch (&o) : cmd_stats_compare (&o);
    }
  if (o.plateau && (o.mode != MODE_SERIES || nfiles != 1))
    {
      cli_error (STATS_SUB, "--plateau: allowed with one FILE's series only");
      return cli_usage_error (STATS_SUB);
    }
  if (o.table && o.mode != MODE_PROFILES)
    {
      cli_error (STATS_SUB, "--table=%s: allowed with --profiles only", o.table);
      return cli_usage_error (STATS_SUB);
    }
  if (nfiles < 1)
    {
      cli_error (STATS_SUB, "expected at least one FILE");
      return cli_usage_error (STATS_SUB);
    }
  if ((o.mode == MODE_MEAN || o.mode == MODE_HINGE || o.mode == MODE_SEEDS
       || o.mode == MODE_WEIGHTED || o.mode == MODE_CHANNEL) && nfiles != 1)
    {
      cli_error (STATS_SUB, "--%s takes one FILE (got %d)", mode_option[o.mode],
                 nfiles);
      return cli_usage_error (STATS_SUB);
    }
  if (o.from > o.to)
    {
      cli_error (STATS_SUB, "--from=%g --to=%g: allowed FROM <= TO", o.from, o.to);
      return cli_usage_error (STATS_SUB);
    }
  int rc;
  if (o.mode == MODE_MEAN || o.mode == MODE_WEIGHTED || o.mode == MODE_HINGE)
    rc = cmd_stats_table (files[0], &o);
  else if (o.mode == MODE_CHANNEL)
    rc = cmd_stats_channel (files[0], &o);
  else if (o.mode == MODE_PROFILES)
    rc = stats_profiles (o.theory, nfiles, files, o.q, o.table);
  else if (o.mode == MODE_SEEDS)
    rc = cmd_stats_seeds (files[0]);
  else if (o.mode == MODE_SCALAR)
    rc = cmd_stats_scalar (nfiles, files, &o);
  else
    {
      double *signs = malloc ((size_t) nfiles * sizeof *signs);
      if (!signs)
        {
          cli_error (STATS_SUB, "out of memory");
          return 1;
        }
      if (!parse_signs (o.signs, nfiles, signs))
        rc = cli_usage_error (STATS_SUB);
      else if (o.mode == MODE_DECAY)
        rc = cmd_stats_decay (nfiles, files, &o, signs);
      else if (o.mode == MODE_ONSET)
        rc = cmd_stats_onset (nfiles, files, &o, signs);
      else
        rc = cmd_stats_series (nfiles, files, &o, signs);
      free (signs);
    }
  if (!rc && fflush (stdout) != 0)
    {
      cli_error (STATS_SUB, "write error");
      rc = 1;
    }
  return rc;
}
