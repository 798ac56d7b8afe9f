/* couette stats --lifetime (see stats_lifetime.h). */
#include <config.h>
#include "cli/stats_lifetime.h"
#include "cli/commands.h"
#include "stats/lifetime.h"
#include "status.h"

#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

static const char *const SUB = "stats";

/* The `t y err` lines of IN into T, Y, E (malloc'd), *N of them; blank
 * lines and `#` comments skipped.  0, or the exit status. */
static int
read_points (FILE *in, const char *path, double **t, double **y, double **e,
             size_t *n)
{
  size_t cap = 0, m = 0, line = 0;
  char buf[4096];
  *t = *y = *e = NULL;
  while (fgets (buf, sizeof buf, in))
    {
      line++;
      char *p = buf;
      while (*p == ' ' || *p == '\t')
        p++;
      if (*p == '#' || *p == '\n' || *p == '\0')
        continue;
      if (m == cap)
        {
          cap = cap ? 2 * cap : 64;
          double *nt = realloc (*t, cap * sizeof *nt);
          if (nt)
            *t = nt;
          double *ny = realloc (*y, cap * sizeof *ny);
          if (ny)
            *y = ny;
          double *ne = realloc (*e, cap * sizeof *ne);
          if (ne)
            *e = ne;
          if (!nt || !ny || !ne)
            {
              cli_error (SUB, "--lifetime: out of memory");
              return 1;
            }
        }
      double v[3];
      for (int c = 0; c < 3; c++)
        {
          char *end;
          v[c] = strtod (p, &end);
          if (end == p || !isfinite (v[c]))
            {
              cli_error (SUB, "--lifetime %s:%zu: column %d: allowed a finite "
                         "number (the columns: t y err)", path, line, c + 1);
              return 2;
            }
          p = end;
        }
      (*t)[m] = v[0];
      (*y)[m] = v[1];
      (*e)[m] = v[2];
      m++;
    }
  if (ferror (in))
    {
      cli_error (SUB, "--lifetime %s: %s", path, strerror (errno));
      return 2;
    }
  *n = m;
  return 0;
}

/* The points of the text file PATH (`-`: standard input). */
static int
read_file (const char *path, double **t, double **y, double **e, size_t *n)
{
  FILE *in = strcmp (path, "-") ? fopen (path, "r") : stdin;
  if (!in)
    {
      cli_error (SUB, "--lifetime %s: %s", path, strerror (errno));
      return 2;
    }
  int rc = read_points (in, path, t, y, e, n);
  if (in != stdin)
    fclose (in);
  return rc;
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
      cli_error (SUB, "--lifetime: allowed one FILE of `t y err` lines "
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
              cli_error (SUB, "--lifetime: out of memory");
              rc = 1;
            }
        }
      else if (!rc)
        for (size_t i = 0; i < n && !rc; i++)
          if (nk != n || tk[i] != t[i])
            {
              cli_error (SUB, "--lifetime %s: its times differ from those of "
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
          cli_error (SUB, "--lifetime %s: %s", argv[2], st.msg);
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
          cli_error (SUB, "--lifetime: %s", st.msg);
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
