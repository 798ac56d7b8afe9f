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

int
stats_lifetime_command (int argc, char **argv)
{
  if (argc != 3)
    {
      cli_error (SUB, "--lifetime: allowed exactly one FILE of `t y err` "
                 "lines (`-`: standard input)");
      return 2;
    }
  const char *path = argv[2];
  FILE *in = strcmp (path, "-") ? fopen (path, "r") : stdin;
  if (!in)
    {
      cli_error (SUB, "--lifetime %s: %s", path, strerror (errno));
      return 2;
    }
  double *t, *y, *e;
  size_t n = 0;
  int rc = read_points (in, path, &t, &y, &e, &n);
  if (in != stdin)
    fclose (in);
  stats_lifetime_result r;
  couette_status st;
  couette_status_clear (&st);
  if (!rc && stats_lifetime (t, y, e, n, &r, &st))
    {
      cli_error (SUB, "--lifetime %s: %s", path, st.msg);
      rc = 2;
    }
  if (!rc)
    printf ("points = %zu\n"
            "zero_amp = %.6g\nzero_rate = %.6g\nzero_chi2 = %.6g\n"
            "zero_dof = %zu\nzero_p = %.4g\n"
            "plateau = %.6g\nplateau_lo = %.6g\nplateau_hi = %.6g\n"
            "plateau_lo95 = %.6g\nplateau_hi95 = %.6g\n"
            "plateau_amp = %.6g\nplateau_rate = %.6g\nplateau_chi2 = %.6g\n"
            "plateau_dof = %zu\nplateau_p = %.4g\nplateau_resolved = %d\n"
            "delta_chi2 = %.6g\nf = %.6g\np_f = %.4g\nbirge = %.4g\n",
            r.points, r.zero.amp, r.zero.rate, r.zero.chi2, r.zero.dof,
            r.zero.p, r.plateau.c, r.plateau.c_lo, r.plateau.c_hi,
            r.plateau.c_lo95, r.plateau.c_hi95, r.plateau.amp,
            r.plateau.rate, r.plateau.chi2, r.plateau.dof, r.plateau.p,
            r.plateau.resolved,
            r.delta_chi2, r.f, r.p_f, r.birge);
  free (t);
  free (y);
  free (e);
  return rc;
}
