/* couette stats --lifetime (see stats_lifetime.h). */
#include <config.h>
#include "cli/stats_lifetime.h"
#include "cli/commands.h"
#include "cli/stats_modes.h"
#include "stats/lifetime.h"
#include "status.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

/* The `t y err` lines of the text file PATH (`-`: standard input) into
 * T, Y, E (malloc'd), *N of them; 0, or the exit status. */
static int
read_file (const char *path, double **t, double **y, double **e, size_t *n)
{
  double *rows;
  int rc = cmd_stats_read_table (path, 3, &rows, n);
  if (rc)
    return rc;
  size_t m = *n ? *n : 1;
  *t = malloc (m * sizeof **t);
  *y = malloc (m * sizeof **y);
  *e = malloc (m * sizeof **e);
  if (!*t || !*y || !*e)
    {
      free (*t), free (*y), free (*e), free (rows);
      *t = *y = *e = NULL;
      cli_error (STATS_SUB, "--lifetime: out of memory");
      return 1;
    }
  for (size_t i = 0; i < *n; i++)
    {
      (*t)[i] = rows[3 * i];
      (*y)[i] = rows[3 * i + 1];
      (*e)[i] = rows[3 * i + 2];
    }
  free (rows);
  return 0;
}

static void
print_fit (const stats_lifetime_result *r)
{
  printf ("points = %zu\n"
          "zero_amp = %.6g\nzero_rate = %.6g\nzero_chi2 = %.6g\n"
          "zero_dof = %zu\nzero_p = %.4g\n"
          "plateau = %.6g\nplateau_lo = %.6g\nplateau_hi = %.6g\n"
          "plateau_lo95 = %.6g\nplateau_hi95 = %.6g\n"
          "plateau_amp = %.6g\nplateau_rate = %.6g\nplateau_chi2 = %.6g\n"
          "plateau_dof = %zu\nplateau_p = %.4g\nplateau_resolved = %d\n"
          "delta_chi2 = %.6g\nf = %.6g\np_f = %.4g\nbirge = %.4g\n",
          r->points, r->zero.amp, r->zero.rate, r->zero.chi2, r->zero.dof,
          r->zero.p, r->plateau.c, r->plateau.c_lo, r->plateau.c_hi,
          r->plateau.c_lo95, r->plateau.c_hi95, r->plateau.amp,
          r->plateau.rate, r->plateau.chi2, r->plateau.dof, r->plateau.p,
          r->plateau.resolved, r->delta_chi2, r->f, r->p_f, r->birge);
}

int
stats_lifetime_command (int argc, char **argv)
{
  if (argc < 3)
    {
      cli_error (STATS_SUB, "--lifetime: allowed one FILE of `t y err` lines "
                 "(`-`: standard input), or three or more, one per run");
      return 2;
    }
  size_t runs = (size_t) argc - 2, n = 0;
  double *t = NULL, *y = NULL, *e = NULL, *all = NULL;
  int rc = 0;
  for (size_t k = 0; k < runs && !rc; k++)
    {
      double *tk = NULL, *yk = NULL, *ek = NULL;
      size_t nk = 0;
      rc = read_file (argv[2 + k], &tk, &yk, &ek, &nk);
      if (!rc && k == 0)
        {
          n = nk;
          all = malloc (runs * (n ? n : 1) * sizeof *all);
          if (!all)
            {
              cli_error (STATS_SUB, "--lifetime: out of memory");
              rc = 1;
            }
        }
      else if (!rc)
        for (size_t i = 0; i < n && !rc; i++)
          if (nk != n || tk[i] != t[i])
            {
              cli_error (STATS_SUB, "--lifetime %s: its times differ from those of "
                         "%s: allowed the same times in every FILE",
                         argv[2 + k], argv[2]);
              rc = 2;
            }
      if (!rc)
        memcpy (all + k * n, yk, n * sizeof *all);
      if (k == 0)
        {
          t = tk;
          y = yk;
          e = ek;
        }
      else
        {
          free (tk);
          free (yk);
          free (ek);
        }
    }
  couette_status st;
  couette_status_clear (&st);
  if (!rc && runs == 1)
    {
      stats_lifetime_result r;
      if (stats_lifetime (t, y, e, n, &r, &st))
        {
          cli_error (STATS_SUB, "--lifetime %s: %s", argv[2], st.msg);
          rc = 2;
        }
      else
        print_fit (&r);
    }
  else if (!rc)
    {
      stats_lifetime_runs_result r;
      if (stats_lifetime_runs (t, all, runs, n, &r, &st))
        {
          cli_error (STATS_SUB, "--lifetime: %s", st.msg);
          rc = st.code == COUETTE_ENOMEM ? 1 : 2;
        }
      else
        {
          printf ("runs = %zu\n", r.runs);
          print_fit (&r.fit);
          printf ("plateau_jack_err = %.4g\nzero_rate_jack_err = %.4g\n"
                  "plateau_rate_jack_err = %.4g\ndelta_chi2_jack_err = %.4g\n",
                  r.c_err, r.zero_rate_err, r.plateau_rate_err,
                  r.delta_chi2_err);
        }
    }
  free (t);
  free (y);
  free (e);
  free (all);
  return rc;
}
