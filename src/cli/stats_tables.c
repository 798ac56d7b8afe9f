/* couette stats: the modes that read a text table (a FILE or standard
 * input): the numbers' summary (--mean), the weighted mean (--weighted),
 * the hinge fit (--hinge) and the asymmetry over seeds (--seeds). */
#include <config.h>
#include "cli/stats_modes.h"

#include "cli/commands.h"
#include "stats/hinge.h"
#include "stats/seeds.h"
#include "status.h"

#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

/* The end of reading the text file PATH from IN with status RC so far (1:
 * out of memory): a read error counts, IN is closed; the status. */
static int
close_input (FILE *in, const char *path, int rc)
{
  if (!rc && ferror (in))
    {
      cli_error (STATS_SUB, "%s: read error", path);
      rc = 2;
    }
  if (in != stdin)
    fclose (in);
  if (rc == 1)
    cli_error (STATS_SUB, "out of memory");
  return rc;
}

int
cmd_stats_read_table (const char *path, int cols, double **data, size_t *rows)
{
  FILE *in = strcmp (path, "-") ? fopen (path, "r") : stdin;
  if (!in)
    {
      cli_error (STATS_SUB, "%s: %s", path, strerror (errno));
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
              cli_error (STATS_SUB, "%s:%zu: column %d: allowed a finite number",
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
      cli_error (STATS_SUB, "%s: %s", path, strerror (errno));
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
          cli_error (STATS_SUB, "%s:%zu: allowed a line `SIGN key=value...`, SIGN 1 or -1",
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

int
cmd_stats_seeds (const char *path)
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
      cli_error (STATS_SUB, "%s: %s", path, st.msg);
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

/* The `w x` rows D[0..N-1] of PATH: the weighted mean of x and its
 * weighted variance about it, sum w (x - mean)^2 / sum w (the variance of
 * the distribution the weights describe, as of a profile's stripes). */
static int
weighted (const char *path, const double *d, size_t n)
{
  double w = 0.0, wx = 0.0, wv = 0.0;
  for (size_t i = 0; i < n; i++)
    if (d[2 * i] < 0.0)
      {
        cli_error (STATS_SUB, "%s: weight %g on row %zu: allowed weights >= 0", path,
                   d[2 * i], i + 1);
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
  return 0;
}

/* The hinge fit of the `x y err` rows D[0..N-1] of PATH. */
static int
hinge (const char *path, const double *d, size_t n, const stats_options *o)
{
  int rc;
  double *x = malloc (3 * (n + 1) * sizeof *x);
  couette_status st;
  stats_hinge_workspace *w = stats_hinge_alloc (n + 1, &st);
  if (!x || !w)
    {
      cli_error (STATS_SUB, "out of memory");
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
      cli_error (STATS_SUB, "%s: %s", path, st.msg);
      rc = couette_exit_code (rc);
    }
done:
  stats_hinge_free (w);
  free (x);
  return rc;
}

int
cmd_stats_table (const char *path, const stats_options *o)
{
  int cols = o->mode == MODE_MEAN ? 1 : o->mode == MODE_WEIGHTED ? 2 : 3;
  double *d;
  size_t n;
  int rc = cmd_stats_read_table (path, cols, &d, &n);
  if (rc)
    return rc;
  if (o->mode == MODE_MEAN)
    cmd_stats_print_ensemble (d, n, "n");
  else if (o->mode == MODE_WEIGHTED)
    rc = weighted (path, d, n);
  else
    rc = hinge (path, d, n, o);
  free (d);
  return rc;
}
