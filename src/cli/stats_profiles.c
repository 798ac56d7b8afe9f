/* couette stats --profiles (see stats_profiles.h).
 *
 * The profiles, each the runs' value per stripe beside the theory's at
 * the stripe centre (the interpolant through its Chebyshev points, exact
 * for the theory's own representation; NAN outside |y| <= L/2):
 *   nu     /profiles/area_fraction       against /steady/nu
 *   u_x    /profiles/u_x                 against /steady/u
 *   T      (/profiles/T_x + T_y) / 2     against /steady/T
 *   T_rot  /profiles/T_rot (rough disks) against T_rot_over_T T, for the
 *          rough row only (the others carry no spins)
 *   P_xy   /stress/P_xy                  against -shear_stress
 *   P_yy   /stress/P_yy                  against normal_stress
 * (the steady state's stresses are constant across the channel). */
#include <config.h>
#include "cli/stats_profiles.h"
#include "cli/commands.h"
#include "io/read.h"
#include "kinetic/cheb.h"
#include "stats/profile.h"
#include "status.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

static const char *const SUB = "stats";

enum { NU, UX, TT, TROT, PXY, PYY, PROFILES };
static const char *const profile_name[PROFILES] = {
  "nu", "u_x", "T", "T_rot", "P_xy", "P_yy" };

/* The theory's Chebyshev points must be those of a grid of its width to
 * round-off of the collocation (1e-12 of L). */
static const double GRID_TOL = 1e-12;

typedef struct
{
  size_t points;
  double width, normal_stress, shear_stress, rot_ratio;
  int rough;
  double *y, *nu, *u, *T;
} theory_state;

static int
fail (const couette_status *st)
{
  cli_error (SUB, "%s", st->msg);
  return st->code == COUETTE_ENOMEM ? 1 : 2;
}

static void
find_rough (void *ctx, const char *group, const char *name, const char *text)
{
  if (!strcmp (group, "/steady") && !strcmp (name, "constitutive"))
    *(int *) ctx = !strcmp (text, "rough");
}

static int
read_theory (const char *path, theory_state *t)
{
  static const char *const names[] = {
    "/steady/y", "/steady/nu", "/steady/u", "/steady/T" };
  double **cols[] = { &t->y, &t->nu, &t->u, &t->T };
  couette_status st;
  couette_status_clear (&st);
  h5file *f = h5file_open (path, &st);
  int rc = f ? 0 : fail (&st);
  for (int k = 0; k < 4 && !rc; k++)
    {
      size_t rows, c;
      if (h5file_read (f, names[k], cols[k], &rows, &c, &st))
        {
          couette_context (&st, "%s: ", path);
          rc = fail (&st);
        }
      else if (k && rows != t->points)
        {
          cli_error (SUB, "%s: %s has %zu rows, /steady/y %zu", path, names[k],
                     rows, t->points);
          rc = 2;
        }
      else
        t->points = rows;
    }
  if (!rc && (h5file_scalar (f, "/steady", "width", &t->width, &st)
              || h5file_scalar (f, "/steady", "normal_stress", &t->normal_stress, &st)
              || h5file_scalar (f, "/steady", "shear_stress", &t->shear_stress, &st)
              || h5file_scalar (f, "/steady", "T_rot_over_T", &t->rot_ratio, &st)
              || h5file_scalars (f, 1, find_rough, &t->rough, &st)))
    {
      couette_context (&st, "%s: ", path);
      rc = fail (&st);
    }
  h5file_close (f);
  return rc;
}

/* The theory at each of the S stripe centres Y, per profile, into
 * TH[p * S + i]. */
static int
theory_at (const char *path, const theory_state *t, const double *y, size_t S,
           double *th)
{
  couette_status st;
  couette_status_clear (&st);
  cheb_grid *g = cheb_alloc (t->points, t->width, &st);
  if (!g)
    return fail (&st);
  for (size_t j = 0; j < t->points; j++)
    if (!(fabs (g->y[j] - t->y[j]) <= GRID_TOL * t->width))
      {
        cli_error (SUB, "%s: /steady/y[%zu] = %.17g, not the Chebyshev point "
                   "%.17g of width %g", path, j, t->y[j], g->y[j], t->width);
        cheb_free (g);
        return 2;
      }
  for (size_t i = 0; i < S; i++)
    {
      int inside = fabs (y[i]) <= t->width / 2;
      double T = inside ? cheb_interpolate (g, t->T, y[i]) : NAN;
      th[NU * S + i] = inside ? cheb_interpolate (g, t->nu, y[i]) : NAN;
      th[UX * S + i] = inside ? cheb_interpolate (g, t->u, y[i]) : NAN;
      th[TT * S + i] = T;
      th[TROT * S + i] = t->rough ? t->rot_ratio * T : NAN;
      th[PXY * S + i] = inside ? -t->shear_stress : NAN;
      th[PYY * S + i] = inside ? t->normal_stress : NAN;
    }
  cheb_free (g);
  return 0;
}

/* Run K's profiles into MD[p][k * S + i]; the first run sets S and Y
 * (malloc'd), the others must have the same stripes.  HAS_ROT: every run
 * so far has /profiles/T_rot. */
static int
read_run (const char *path, int k, size_t *S, double **y, double *md[PROFILES],
          int nruns, int *has_rot)
{
  static const char *const names[] = {
    "/profiles/y", "/profiles/area_fraction", "/profiles/u_x",
    "/profiles/T_x", "/profiles/T_y", "/profiles/T_rot", "/stress/P_xy",
    "/stress/P_yy" };
  enum { Y, AF, UXC, TX, TY, ROT, SXY, SYY, NAMES };
  double *d[NAMES] = { NULL };
  couette_status st;
  couette_status_clear (&st);
  h5file *f = h5file_open (path, &st);
  int rc = f ? 0 : fail (&st);
  if (!rc && !h5file_has (f, names[ROT]))
    *has_rot = 0;
  for (int c = 0; c < NAMES && !rc; c++)
    {
      size_t rows, cols;
      if (c == ROT && !*has_rot)
        continue;
      if (h5file_read (f, names[c], &d[c], &rows, &cols, &st))
        {
          couette_context (&st, "%s: ", path);
          rc = fail (&st);
        }
      else if (c == Y && !k)
        *S = rows;
      else if (rows != *S)
        {
          cli_error (SUB, "%s: %s has %zu stripes, the first run %zu", path,
                     names[c], rows, *S);
          rc = 2;
        }
    }
  if (!rc && !k)
    {
      *y = d[Y];
      d[Y] = NULL;
      for (int p = 0; p < PROFILES && !rc; p++)
        if (!(md[p] = malloc ((size_t) nruns * *S * sizeof **md)))
          {
            cli_error (SUB, "out of memory");
            rc = 1;
          }
    }
  else if (!rc)
    for (size_t i = 0; i < *S && !rc; i++)
      if (d[Y][i] != (*y)[i])
        {
          cli_error (SUB, "%s: stripe %zu at y = %g, in the first run at %g",
                     path, i, d[Y][i], (*y)[i]);
          rc = 2;
        }
  for (size_t i = 0; i < *S && !rc; i++)
    {
      size_t at = (size_t) k * *S + i;
      md[NU][at] = d[AF][i];
      md[UX][at] = d[UXC][i];
      md[TT][at] = 0.5 * (d[TX][i] + d[TY][i]);
      md[TROT][at] = *has_rot ? d[ROT][i] : 0.0;
      md[PXY][at] = d[SXY][i];
      md[PYY][at] = d[SYY][i];
    }
  for (int c = 0; c < NAMES; c++)
    free (d[c]);
  h5file_close (f);
  return rc;
}

static int
write_table (const char *path, const double *y, size_t S,
             stats_stripe *const res[PROFILES])
{
  FILE *out = fopen (path, "w");
  if (!out)
    {
      cli_error (SUB, "--table=%s: cannot write", path);
      return 2;
    }
  fprintf (out, "# y");
  for (int p = 0; p < PROFILES; p++)
    fprintf (out, " %s %s_err %s_theory %s_z %s_rel", profile_name[p],
             profile_name[p], profile_name[p], profile_name[p], profile_name[p]);
  fprintf (out, "\n");
  for (size_t i = 0; i < S; i++)
    {
      fprintf (out, "%.10g", y[i]);
      for (int p = 0; p < PROFILES; p++)
        {
          const stats_stripe *s = res[p] + i;
          fprintf (out, " %.10g %.10g %.10g %.10g %.10g", s->mean, s->err,
                   s->theory, s->z, s->rel);
        }
      fprintf (out, "\n");
    }
  if (fclose (out))
    {
      cli_error (SUB, "--table=%s: write error", path);
      return 2;
    }
  return 0;
}

int
stats_profiles (const char *theory, int nruns, char **runs, double q,
                const char *table)
{
  theory_state t = { 0 };
  double *md[PROFILES] = { NULL }, *y = NULL, *th = NULL;
  stats_stripe *res[PROFILES] = { NULL };
  size_t S = 0;
  int has_rot = 1, rc;
  if (nruns < 2)
    {
      cli_error (SUB, "--profiles: allowed 2 or more run FILEs (got %d): the "
                 "errors come from their scatter", nruns);
      return cli_usage_error (SUB);
    }
  rc = read_theory (theory, &t);
  for (int k = 0; k < nruns && !rc; k++)
    rc = read_run (runs[k], k, &S, &y, md, nruns, &has_rot);
  if (!rc && !(th = malloc (PROFILES * S * sizeof *th)))
    rc = 1;
  for (int p = 0; p < PROFILES && !rc; p++)
    if (!(res[p] = malloc (S * sizeof *res[p])))
      rc = 1;
  if (rc == 1)
    cli_error (SUB, "out of memory");
  if (!rc)
    rc = theory_at (theory, &t, y, S, th);
  if (!rc)
    printf ("runs = %d\nstripes = %zu\nwidth = %.10g\nq = %g\n", nruns, S,
            t.width, q);
  for (int p = 0; p < PROFILES && !rc; p++)
    {
      couette_status st;
      stats_profile_summary sum;
      couette_status_clear (&st);
      if (p == TROT && !has_rot)
        for (size_t i = 0; i < S; i++)
          th[p * S + i] = NAN;       /* smooth disks: no T_rot measured */
      if (stats_profile (y, md[p], S, (size_t) nruns, th + p * S, q,
                         t.width / 4, res[p], &sum, &st))
        {
          rc = fail (&st);
          break;
        }
      const char *n = profile_name[p];
      printf ("%s_compared = %zu\n%s_max_abs_z = %.6g\n%s_worst_y = %.6g\n"
              "%s_beyond = %zu\n%s_rms_z = %.6g\n%s_max_abs_rel = %.6g\n"
              "%s_bulk_max_abs_z = %.6g\n", n, sum.compared, n, sum.max_abs_z,
              n, sum.compared ? y[sum.worst] : NAN, n, sum.beyond, n, sum.rms_z,
              n, sum.max_abs_rel, n, sum.bulk_max_abs_z);
    }
  if (!rc && table)
    rc = write_table (table, y, S, res);
  for (int p = 0; p < PROFILES; p++)
    {
      free (md[p]);
      free (res[p]);
    }
  free (th);
  free (y);
  free (t.y);
  free (t.nu);
  free (t.u);
  free (t.T);
  return rc;
}
