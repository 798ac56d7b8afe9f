/* couette jr --continue: steady branches by pseudo-arclength continuation
 * (kinetic/branch.h), as a table, `name = value` lines and /continuation. */
#include <config.h>
#include "cli/jr_modes.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include "io/h5group.h"
#include "kinetic/branch.h"

static const char *const kind_names[] = { "regular", "bifurcation", "fold",
                                          "end", "unresolved" };

/* the columns of /continuation, one row per point */
enum { COL_PARAMETER, COL_EN, COL_BRANCH, COL_KIND, COL_ASYM, COL_RE,
       COL_IM, COL_PARITY, COL_NORMAL, COL_TC, COL_NUMAX, N_COLS };
static const char *const col_names[N_COLS] = {
  "parameter", "e_n", "branch", "kind", "asymmetry", "least_re", "least_im",
  "parity", "normal_stress", "T_center", "nu_max"
};

typedef struct
{
  size_t n, cap;
  double *rows;           /* n x N_COLS */
  int table;
  int failed;
} collected;

static int
collect (const branch_point *pt, const steady_problem *p,
         const steady_state *s, void *data)
{
  collected *c = data;
  double *r;
  (void) p;
  (void) s;
  if (c->n == c->cap)
    {
      size_t cap = c->cap ? 2 * c->cap : 256;
      double *grown = realloc (c->rows, cap * N_COLS * sizeof *grown);
      if (!grown)
        {
          c->failed = 1;
          return COUETTE_ENOMEM;
        }
      c->rows = grown;
      c->cap = cap;
    }
  r = c->rows + c->n++ * N_COLS;
  r[COL_PARAMETER] = pt->parameter;
  r[COL_EN] = pt->e_n;
  r[COL_BRANCH] = pt->branch;
  r[COL_KIND] = pt->kind;
  r[COL_ASYM] = pt->asymmetry;
  r[COL_RE] = pt->has_spectrum ? creal (pt->least) : NAN;
  r[COL_IM] = pt->has_spectrum ? cimag (pt->least) : NAN;
  r[COL_PARITY] = pt->has_spectrum ? pt->parity : NAN;
  r[COL_NORMAL] = pt->normal_stress;
  r[COL_TC] = pt->T_center;
  r[COL_NUMAX] = pt->nu_max;
  if (c->table)
    {
      printf ("%.12g %d %.10g %.10g %.10g %s %s %.10g\n", pt->e_n,
              pt->branch, pt->asymmetry, r[COL_RE], r[COL_IM],
              pt->has_spectrum ? global_parity_name (pt->parity) : "-",
              kind_names[pt->kind], pt->parameter);
      fflush (stdout);
    }
  return 0;
}

int
jr_continue (const jr_params *par, const branch_options *o, size_t points,
             int print, int table, const char *output,
             const h5_provenance *prov, couette_status *status)
{
  steady_problem p;
  collected c = { 0, 0, NULL, table, 0 };
  double *cols = NULL;
  size_t i, k, branches = 0, missing = 0;
  int rc;

  steady_problem_from_jr (par, par->law ? par->law : &constitutive_dense, &p);
  if (table)
    printf ("# e_n branch asymmetry least_re least_im parity kind "
            "parameter\n");
  rc = branch_continue (&p, points, o, collect, &c, status);
  if (c.failed)
    rc = couette_fail (status, COUETTE_ENOMEM, "jr: out of memory");
  if (rc)
    goto done;
  for (i = 0; i < c.n; i++)
    {
      const double *r = c.rows + i * N_COLS;
      if (r[COL_BRANCH] + 1 > branches)
        branches = (size_t) r[COL_BRANCH] + 1;
      missing += o->spectrum && isnan (r[COL_RE])
                 && r[COL_KIND] != BRANCH_POINT_BIFURCATION;
    }
  if (print)
    {
      printf ("constitutive = %s\n", p.model.law->name);
      printf ("points = %zu\n", c.n);
      printf ("branches = %zu\n", branches);
      if (o->spectrum)
        printf ("points_without_spectrum = %zu\n", missing);
      for (i = 0; i < c.n; i++)
        {
          const double *r = c.rows + i * N_COLS;
          int kind = (int) r[COL_KIND];
          if (kind != BRANCH_POINT_REGULAR)
            printf ("%s = %.12g branch=%d asymmetry=%.6g\n", kind_names[kind],
                    r[COL_PARAMETER], (int) r[COL_BRANCH], r[COL_ASYM]);
        }
    }
  if (output)
    {
      h5_column h5c[N_COLS];
      h5_scalar sc[3];
      sc[0] = h5_text ("constitutive", p.model.law->name);
      sc[1] = h5_number ("branches", (double) branches);
      sc[2] = h5_number ("chebyshev_points", (double) points);
      if (!(cols = malloc ((c.n ? c.n : 1) * N_COLS * sizeof *cols)))
        {
          rc = couette_fail (status, COUETTE_ENOMEM, "jr: out of memory");
          goto done;
        }
      for (k = 0; k < N_COLS; k++)
        {
          for (i = 0; i < c.n; i++)
            cols[k * c.n + i] = c.rows[i * N_COLS + k];
          h5c[k].name = col_names[k];
          h5c[k].data = cols + k * c.n;
          h5c[k].rows = c.n;
          h5c[k].cols = 1;
        }
      rc = h5_write_group_file (output, prov, "/continuation", h5c, N_COLS,
                                sc, 3, status);
    }
done:
  free (cols);
  free (c.rows);
  return rc;
}
