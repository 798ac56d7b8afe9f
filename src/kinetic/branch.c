/* couette: pseudo-arclength continuation of steady branches (branch.h). */
#include <config.h>
#include "kinetic/branch.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>
#include <lapacke.h>

#define BRANCH_STEP_MIN 1e-6
#define BRANCH_NEWTON_MAX 12
/* the corrector has converged when a Newton step moves nothing by more
   than this, in relative units */
#define BRANCH_TOL 1e-10
/* or when every residual is this small relative to the terms of its row:
   round-off, whatever the differentiation matrices amplify (steady.c) */
#define BRANCH_RTOL 1e-12
/* the step of the central difference dF/dmu, relative to max(1, |mu|):
   its truncation error h^2 ~ 1e-12 is below the corrector's tolerance */
#define BRANCH_FD 1e-6
/* bisection of a sign change of det J: to this fraction of the step */
#define BRANCH_BISECT 1e-12
/* the largest bifurcations handled on one branch */
#define BRANCH_MAX_EVENTS 16
/* an asymmetric branch has rejoined the symmetric one below this |A| */
#define BRANCH_SYMMETRIC 1e-9

typedef struct
{
  steady_problem p;
  branch_options o;
  size_t n, m, M;        /* points, unknowns 3n+1, with the parameter */
  steady_workspace *sw, *fine;   /* N and N + N/2 points */
  global_workspace *gw;
  steady_state *s, *fine_s;
  double *jac, *fmu, *f, *fp, *fm, *a, *af, *rhs, *sol, *r, *c, *ferr,
         *berr, *w, *z, *zp, *t, *zb, *tb, *null;
  lapack_int *ipiv;
  branch_callback cb;
  void *data;
} cont;

void
branch_options_default (branch_options *o)
{
  o->parameter = BRANCH_EN;
  o->from = 0.9999;
  o->to = 0.5;
  o->step = 0.02;
  o->step_max = 0.2;
  o->max_points = 400;
  o->spectrum = 1;
  o->follow = 1;
}

/* ---- the parameter ---- */

static double
mu_of (branch_parameter k, double value, double sigma)
{
  switch (k)
    {
    case BRANCH_EN:
      return -log1p (-value);
    case BRANCH_AREA:
      return value;
    default:
      return log (value / sigma);
    }
}

static void
set_mu (cont *c, double mu)
{
  switch (c->o.parameter)
    {
    case BRANCH_EN:
      hydro_model_set_e_n (&c->p.model, -expm1 (-mu));
      break;
    case BRANCH_AREA:
      c->p.area_fraction = mu;
      break;
    default:
      c->p.width = c->p.model.sigma * exp (mu);
    }
}

static double
natural (const cont *c)
{
  switch (c->o.parameter)
    {
    case BRANCH_EN:
      return c->p.model.e_n;
    case BRANCH_AREA:
      return c->p.area_fraction;
    default:
      return c->p.width / c->p.model.sigma;
    }
}

/* ---- the state as a vector (nu, u, T, P, mu) ---- */

static void
to_state (cont *c, const double *z)
{
  size_t n = c->n;
  memcpy (c->s->nu, z, n * sizeof *z);
  memcpy (c->s->u, z + n, n * sizeof *z);
  memcpy (c->s->T, z + 2 * n, n * sizeof *z);
  c->s->normal_stress = z[3 * n];
  set_mu (c, z[c->m]);
}

static void
from_state (const cont *c, const steady_state *s, double mu, double *z)
{
  size_t n = c->n;
  memcpy (z, s->nu, n * sizeof *z);
  memcpy (z + n, s->u, n * sizeof *z);
  memcpy (z + 2 * n, s->T, n * sizeof *z);
  z[3 * n] = s->normal_stress;
  z[c->m] = mu;
}

/* relative units: nu as it is, u / U, T / T, P / P, as a root mean
   square over the state, and mu; the two count alike */
static void
weights (cont *c, const double *z)
{
  size_t n = c->n, j;
  double rms = 1.0 / sqrt ((double) c->m);
  for (j = 0; j < n; j++)
    {
      c->w[j] = rms;
      c->w[n + j] = rms / c->p.wall_u;
      c->w[2 * n + j] = rms / z[2 * n + j];
    }
  c->w[3 * n] = rms / z[3 * n];
  c->w[c->m] = 1.0;
}

static double
wnorm (const cont *c, const double *v)
{
  double s = 0;
  size_t i;
  for (i = 0; i < c->M; i++)
    s += c->w[i] * c->w[i] * v[i] * v[i];
  return sqrt (s);
}

static int
admissible (const cont *c, const double *z)
{
  size_t n = c->n, j;
  for (j = 0; j < n; j++)
    if (!(z[j] > 0 && z[j] < JR_CLOSE_PACKING) || !(z[2 * n + j] > 0)
        || !isfinite (z[n + j]))
      return 0;
  return z[3 * n] > 0 && isfinite (z[c->m]);
}

static int
residual (cont *c, const double *z, double *f, couette_status *status)
{
  to_state (c, z);
  return steady_residual (c->sw, &c->p, c->s, f, status);
}

/* dF/dZ into jac and dF/dmu into fmu, at z */
static int
jacobian (cont *c, const double *z, couette_status *status)
{
  double h = BRANCH_FD * fmax (1.0, fabs (z[c->m]));
  size_t i;
  int rc;
  memcpy (c->zb, z, c->M * sizeof *z);
  c->zb[c->m] = z[c->m] + h;
  if ((rc = residual (c, c->zb, c->fp, status)))
    return rc;
  c->zb[c->m] = z[c->m] - h;
  if ((rc = residual (c, c->zb, c->fm, status)))
    return rc;
  for (i = 0; i < c->m; i++)
    c->fmu[i] = (c->fp[i] - c->fm[i]) / (2 * h);
  to_state (c, z);
  return steady_jacobian (c->sw, &c->p, c->s, c->jac, status);
}

/* solve [J fmu; ROW] x = [TOP; LAST] (row-major, equilibrated) */
static int
bordered (cont *c, const double *row, const double *top, double last,
          double *x, couette_status *status)
{
  size_t m = c->m, M = c->M, i;
  lapack_int info;
  char equed = 'N';
  double rcond, rpivot;
  for (i = 0; i < m; i++)
    {
      memcpy (c->a + i * M, c->jac + i * m, m * sizeof (double));
      c->a[i * M + m] = c->fmu[i];
      c->rhs[i] = top ? top[i] : 0.0;
    }
  memcpy (c->a + m * M, row, M * sizeof (double));
  c->rhs[m] = last;
  info = LAPACKE_dgesvx (LAPACK_ROW_MAJOR, 'E', 'N', (lapack_int) M, 1, c->a,
                         (lapack_int) M, c->af, (lapack_int) M, c->ipiv,
                         &equed, c->r, c->c, c->rhs, 1, x, 1, &rcond, c->ferr,
                         c->berr, &rpivot);
  if (info != 0 && info != (lapack_int) M + 1)
    return couette_fail (status, COUETTE_ENUMERIC,
                         "branch: the bordered matrix is singular "
                         "(dgesvx info = %d)", (int) info);
  return 0;
}

/* the tangent at z, oriented along PREV (or along +mu when PREV is NULL
   and DIR > 0), normalised in relative units */
static int
tangent (cont *c, const double *z, const double *prev, double dir,
         double *t, couette_status *status)
{
  size_t i;
  double norm, dot = 0;
  int rc;
  weights (c, z);
  for (i = 0; i < c->M; i++)
    c->zp[i] = prev ? c->w[i] * c->w[i] * prev[i] : (i == c->m ? 1.0 : 0.0);
  if ((rc = jacobian (c, z, status))
      || (rc = bordered (c, c->zp, NULL, 1.0, t, status)))
    return rc;
  norm = wnorm (c, t);
  for (i = 0; i < c->M; i++)
    {
      t[i] /= norm;
      dot += (prev ? c->w[i] * c->w[i] * prev[i] : (i == c->m ? dir : 0.0))
             * t[i];
    }
  if (dot < 0)
    for (i = 0; i < c->M; i++)
      t[i] = -t[i];
  return 0;
}

/* Newton on F = 0 with t.W^2.(z - zp) = 0, from zp; the result in z */
static int
corrector (cont *c, const double *zp, const double *t, double *z,
           couette_status *status)
{
  size_t i, j, M = c->M;
  int it;
  double *row = c->zb + M;   /* second half of the scratch */
  memcpy (z, zp, M * sizeof *z);
  weights (c, zp);
  for (i = 0; i < M; i++)
    row[i] = c->w[i] * c->w[i] * t[i];
  for (it = 0; it < BRANCH_NEWTON_MAX; it++)
    {
      double g = 0, step = 0, rel = 0;
      int rc;
      if (!admissible (c, z))
        return couette_fail (status, COUETTE_ENUMERIC,
                             "branch: the corrector left the physical "
                             "states");
      if ((rc = jacobian (c, z, status))
          || (rc = residual (c, z, c->f, status)))
        return rc;
      for (i = 0; i < M; i++)
        g += row[i] * (z[i] - zp[i]);
      for (i = 0; i < c->m; i++)
        {
          double size = 0;
          for (j = 0; j < c->m; j++)
            size += fabs (c->jac[i * c->m + j] * z[j]);
          if (size > 0)
            rel = fmax (rel, fabs (c->f[i]) / size);
          c->f[i] = -c->f[i];
        }
      if (it > 0 && rel < BRANCH_RTOL && fabs (g) < BRANCH_TOL
          && admissible (c, z))
        return 0;
      if ((rc = bordered (c, row, c->f, -g, c->sol, status)))
        return rc;
      for (i = 0; i < M; i++)
        {
          z[i] += c->sol[i];
          step = fmax (step, fabs (c->sol[i]) * c->w[i]
                             * (i < c->m ? sqrt ((double) c->m) : 1.0));
        }
      if (step < BRANCH_TOL && admissible (c, z))
        return 0;
    }
  return couette_fail (status, COUETTE_ENUMERIC,
                       "branch: the corrector did not converge in %d "
                       "iterations", BRANCH_NEWTON_MAX);
}

static int
det_sign (cont *c)
{
  size_t m = c->m, i;
  int sign = 1;
  lapack_int info;
  memcpy (c->af, c->jac, m * m * sizeof (double));
  info = LAPACKE_dgetrf (LAPACK_ROW_MAJOR, (lapack_int) m, (lapack_int) m,
                         c->af, (lapack_int) m, c->ipiv);
  if (info < 0)
    return 0;
  for (i = 0; i < m; i++)
    {
      if (c->ipiv[i] != (lapack_int) (i + 1))
        sign = -sign;
      if (c->af[i * m + i] < 0)
        sign = -sign;
      else if (c->af[i * m + i] == 0)
        return 0;
    }
  return sign;
}

/* The sign of det(dF/dZ) of the state Z solved afresh on the check grid
   (from Z interpolated): 0 where it cannot be solved there */
static int
fine_det_sign (cont *c, const double *z, couette_status *status)
{
  steady_state *f = c->fine_s;
  const cheb_grid *g = steady_grid (c->sw), *gf;
  size_t nf = f->n, mf = 3 * nf + 1, j, i;
  double *jac = malloc (mf * mf * sizeof *jac);
  lapack_int *piv = malloc (mf * sizeof *piv), info;
  int sign = 0;
  to_state (c, z);
  if (!jac || !piv)
    goto done;
  if (!(gf = steady_grid_for (c->fine, &c->p, status)))
    goto done;
  for (j = 0; j < nf; j++)
    {
      f->nu[j] = cheb_interpolate (g, z, gf->y[j]);
      f->u[j] = cheb_interpolate (g, z + c->n, gf->y[j]);
      f->T[j] = cheb_interpolate (g, z + 2 * c->n, gf->y[j]);
    }
  f->normal_stress = z[3 * c->n];
  if (steady_solve (c->fine, &c->p, f, status)
      || steady_jacobian (c->fine, &c->p, f, jac, status))
    goto done;
  info = LAPACKE_dgetrf (LAPACK_ROW_MAJOR, (lapack_int) mf, (lapack_int) mf,
                         jac, (lapack_int) mf, piv);
  if (info < 0)
    goto done;
  sign = 1;
  for (i = 0; i < mf; i++)
    {
      if (piv[i] != (lapack_int) (i + 1))
        sign = -sign;
      if (jac[i * mf + i] < 0)
        sign = -sign;
      else if (jac[i * mf + i] == 0)
        sign = 0;
    }
done:
  couette_status_clear (status);
  free (jac);
  free (piv);
  return sign;
}

/* the point at z: its numbers, the spectrum, the callback */
static int
report (cont *c, const double *z, int branch, branch_point_kind kind,
        int sign, couette_status *status)
{
  branch_point pt;
  global_spectrum sp;
  const cheb_grid *g;
  double mass = 0, moment = 0;
  size_t j;
  int rc;
  to_state (c, z);
  g = steady_grid (c->sw);
  for (j = 0; j < c->n; j++)
    {
      mass += g->weights[j] * z[j];
      moment += g->weights[j] * z[j] * g->y[j];
      c->s->y[j] = g->y[j];
    }
  memset (&pt, 0, sizeof pt);
  c->s->asymmetry = moment / mass / (0.5 * c->p.width);
  pt.branch = branch;
  pt.kind = kind;
  pt.parameter = natural (c);
  pt.e_n = c->p.model.e_n;
  pt.area_fraction = c->p.area_fraction;
  pt.width = c->p.width;
  pt.asymmetry = c->s->asymmetry;
  pt.normal_stress = z[3 * c->n];
  pt.T_center = cheb_interpolate (g, z + 2 * c->n, 0.0);
  pt.T_wall = z[2 * c->n];
  for (j = 0; j < c->n; j++)
    pt.nu_max = fmax (pt.nu_max, z[j]);
  pt.det_sign = sign;
  /* at a branch point the Jacobian is singular, so the check grid's
     Newton cannot converge there; the eigenvalue crossing is zero */
  if (c->o.spectrum && kind != BRANCH_POINT_BIFURCATION)
    {
      /* a state the check grid cannot resolve has no spectrum, which the
         point says; the continuation goes on */
      rc = global_solve (c->gw, &c->p, c->s, 0.0, 0, &sp, status);
      if (rc && rc != COUETTE_ENUMERIC)
        return rc;
      pt.has_spectrum = !rc && sp.count > 0 && !sp.spurious_less_stable;
      pt.least = pt.has_spectrum ? sp.modes[0].eigenvalue : NAN;
      pt.parity = pt.has_spectrum ? sp.modes[0].parity : GLOBAL_MIXED;
      global_spectrum_free (&sp);
      couette_status_clear (status);
    }
  return c->cb ? c->cb (&pt, &c->p, c->s, c->data) : 0;
}

static int
in_range (const cont *c, double mu)
{
  double a = mu_of (c->o.parameter, c->o.from, c->p.model.sigma),
         b = mu_of (c->o.parameter, c->o.to, c->p.model.sigma);
  return mu >= fmin (a, b) - 1e-14 && mu <= fmax (a, b) + 1e-14;
}

/* the state made exactly symmetric: nu, T even, u odd in y (y_{N-j} =
   -y_j on the grid) */
static void
symmetrise (const cont *c, double *z)
{
  size_t n = c->n, j;
  for (j = 0; j < n / 2; j++)
    {
      size_t k = n - 1 - j;
      double nu = 0.5 * (z[j] + z[k]), u = 0.5 * (z[n + j] - z[n + k]),
             T = 0.5 * (z[2 * n + j] + z[2 * n + k]);
      z[j] = z[k] = nu;
      z[n + j] = u;
      z[n + k] = -u;
      z[2 * n + j] = z[2 * n + k] = T;
    }
  if (n % 2)
    z[n + n / 2] = 0;
}

/* The sign change of det J on the symmetric branch between Z0 (sign S0)
   and Z1: bisection in the parameter, each state corrected at fixed mu
   from the symmetric interpolation of the bracket, so that it cannot fall
   onto the branch that crosses there; the branch point into ZSTAR */
static int
locate (cont *c, const double *z0, const double *z1, int s0, double *zstar,
        couette_status *status)
{
  double *lo = malloc (c->M * sizeof *lo), *hi = malloc (c->M * sizeof *hi),
         *row = calloc (c->M, sizeof *row), *zp = malloc (c->M * sizeof *zp);
  double width = fabs (z1[c->m] - z0[c->m]);
  size_t i;
  int rc = 0;
  if (!lo || !hi || !row || !zp)
    {
      rc = couette_fail (status, COUETTE_ENOMEM, "branch: out of memory");
      goto done;
    }
  memcpy (lo, z0, c->M * sizeof *lo);
  memcpy (hi, z1, c->M * sizeof *hi);
  row[c->m] = 1.0;     /* the corrector's condition: mu fixed */
  while (fabs (hi[c->m] - lo[c->m]) > BRANCH_BISECT * width)
    {
      for (i = 0; i < c->M; i++)
        zp[i] = 0.5 * (lo[i] + hi[i]);
      symmetrise (c, zp);
      if (corrector (c, zp, row, zstar, status))
        break;        /* next to the branch point: the bracket is the answer */
      if ((rc = jacobian (c, zstar, status)))
        goto done;
      if (det_sign (c) == s0)
        memcpy (lo, zstar, c->M * sizeof *lo);
      else
        memcpy (hi, zstar, c->M * sizeof *hi);
    }
  for (i = 0; i < c->M; i++)
    zstar[i] = 0.5 * (lo[i] + hi[i]);
  symmetrise (c, zstar);
  couette_status_clear (status);
done:
  free (lo);
  free (hi);
  free (row);
  free (zp);
  return rc;
}

/* the null vector of J at zstar (smallest singular value) into c->null,
   as a tangent (nu, u, T, P; mu = 0), oriented toward A > 0 */
static int
null_vector (cont *c, const double *zstar, couette_status *status)
{
  size_t m = c->m, j;
  double *s = malloc (m * sizeof *s), *vt = malloc (m * m * sizeof *vt),
         *sup = malloc (m * sizeof *sup), moment = 0, norm;
  const cheb_grid *g;
  lapack_int info;
  int rc = 0;
  if (!s || !vt || !sup)
    rc = couette_fail (status, COUETTE_ENOMEM, "branch: out of memory");
  else if (!(rc = jacobian (c, zstar, status)))
    {
      memcpy (c->af, c->jac, m * m * sizeof (double));
      info = LAPACKE_dgesvd (LAPACK_ROW_MAJOR, 'N', 'A', (lapack_int) m,
                             (lapack_int) m, c->af, (lapack_int) m, s, NULL,
                             1, vt, (lapack_int) m, sup);
      if (info != 0)
        rc = couette_fail (status, COUETTE_ENUMERIC,
                           "branch: dgesvd failed (info = %d)", (int) info);
    }
  if (!rc)
    {
      g = steady_grid (c->sw);
      for (j = 0; j < m; j++)
        c->null[j] = vt[(m - 1) * m + j];
      c->null[m] = 0;
      for (j = 0; j < c->n; j++)
        moment += g->weights[j] * c->null[j] * g->y[j];
      weights (c, zstar);
      norm = wnorm (c, c->null) * (moment < 0 ? -1 : 1);
      for (j = 0; j <= m; j++)
        c->null[j] /= norm;
    }
  free (s);
  free (vt);
  free (sup);
  return rc;
}

/* follow one branch from z along t; bifurcations into BIF (their states,
   M each) when BIF is not NULL */
static int
follow (cont *c, double *z, double *t, int branch, double *bif,
        size_t *n_bif, couette_status *status)
{
  double ds = c->o.step;
  double *znew = malloc (c->M * sizeof *znew),
         *tnew = malloc (c->M * sizeof *tnew);
  size_t points = 0, i;
  int rc = 0, sign;

  if (!znew || !tnew)
    {
      free (znew);
      free (tnew);
      return couette_fail (status, COUETTE_ENOMEM, "branch: out of memory");
    }
  if (n_bif)
    *n_bif = 0;
  if ((rc = jacobian (c, z, status)))
    goto done;
  sign = det_sign (c);
  if ((rc = report (c, z, branch, BRANCH_POINT_REGULAR, sign, status)))
    goto done;
  while (points++ < c->o.max_points)
    {
      int s1;
      for (i = 0; i < c->M; i++)
        c->zp[i] = z[i] + ds * t[i];
      memcpy (tnew, c->zp, c->M * sizeof *tnew);
      if (corrector (c, tnew, t, znew, status))
        {
          if ((ds *= 0.5) >= BRANCH_STEP_MIN)
            continue;
          rc = report (c, z, branch, BRANCH_POINT_END, sign, status);
          goto done;
        }
      if (!in_range (c, znew[c->m]))
        break;
      if ((rc = tangent (c, znew, t, 0, tnew, status)))
        goto done;
      s1 = det_sign (c);
      if (s1 != sign && s1 != 0 && sign != 0)
        {
          int fold = (tnew[c->m] > 0) != (t[c->m] > 0),
              fine_a = fine_det_sign (c, z, status),
              fine_b = fine_det_sign (c, znew, status);
          if (!(fine_a != fine_b && fine_a && fine_b))
            {
              if ((rc = report (c, znew, branch, BRANCH_POINT_UNRESOLVED, s1,
                                status)))
                goto done;
            }
          else if (!fold && bif && *n_bif < BRANCH_MAX_EVENTS)
            {
              double *zs = bif + *n_bif * c->M;
              if ((rc = locate (c, z, znew, sign, zs, status))
                  || (rc = jacobian (c, zs, status))
                  || (rc = report (c, zs, branch, BRANCH_POINT_BIFURCATION,
                                   0, status)))
                goto done;
              (*n_bif)++;
            }
          else if ((rc = report (c, znew, branch, fold
                                   ? BRANCH_POINT_FOLD
                                   : BRANCH_POINT_BIFURCATION, s1, status)))
            goto done;
        }
      memcpy (z, znew, c->M * sizeof *z);
      memcpy (t, tnew, c->M * sizeof *t);
      sign = s1;
      if ((rc = report (c, z, branch, BRANCH_POINT_REGULAR, sign, status)))
        goto done;
      if (branch > 0 && fabs (c->s->asymmetry) < BRANCH_SYMMETRIC)
        break;            /* back on the symmetric branch */
      ds = fmin (1.5 * ds, c->o.step_max);
    }
  couette_status_clear (status);
  rc = 0;
done:
  free (znew);
  free (tnew);
  return rc;
}

static void
cont_free (cont *c)
{
  steady_free (c->fine);
  steady_state_free (c->fine_s);
  steady_free (c->sw);
  global_free (c->gw);
  steady_state_free (c->s);
  free (c->jac);
  free (c->fmu);
  free (c->f);
  free (c->fp);
  free (c->fm);
  free (c->a);
  free (c->af);
  free (c->rhs);
  free (c->sol);
  free (c->r);
  free (c->c);
  free (c->ferr);
  free (c->berr);
  free (c->w);
  free (c->z);
  free (c->zp);
  free (c->t);
  free (c->zb);
  free (c->tb);
  free (c->null);
  free (c->ipiv);
}

static int
cont_init (cont *c, const steady_problem *p, size_t points,
           const branch_options *o, couette_status *status)
{
  size_t m = 3 * points + 1, M = m + 1;
  memset (c, 0, sizeof *c);
  c->p = *p;
  c->o = *o;
  c->n = points;
  c->m = m;
  c->M = M;
  if (!(c->sw = steady_alloc (points, status))
      || !(c->s = steady_state_alloc (points, status))
      || !(c->fine = steady_alloc (2 * points - 1, status))
      || !(c->fine_s = steady_state_alloc (2 * points - 1, status))
      || (o->spectrum && !(c->gw = global_alloc (points, status))))
    return status->code;
  c->jac = malloc (m * m * sizeof (double));
  c->fmu = malloc (m * sizeof (double));
  c->f = malloc (M * sizeof (double));
  c->fp = malloc (m * sizeof (double));
  c->fm = malloc (m * sizeof (double));
  c->a = malloc (M * M * sizeof (double));
  c->af = malloc (M * M * sizeof (double));
  c->rhs = malloc (M * sizeof (double));
  c->sol = malloc (M * sizeof (double));
  c->r = malloc (M * sizeof (double));
  c->c = malloc (M * sizeof (double));
  c->ferr = malloc (sizeof (double));
  c->berr = malloc (sizeof (double));
  c->w = malloc (M * sizeof (double));
  c->z = malloc (M * sizeof (double));
  c->zp = malloc (M * sizeof (double));
  c->t = malloc (M * sizeof (double));
  c->zb = malloc (2 * M * sizeof (double));
  c->tb = malloc (M * sizeof (double));
  c->null = malloc (M * sizeof (double));
  c->ipiv = malloc (M * sizeof (lapack_int));
  if (!c->jac || !c->fmu || !c->f || !c->fp || !c->fm || !c->a || !c->af
      || !c->rhs || !c->sol || !c->r || !c->c || !c->ferr || !c->berr
      || !c->w || !c->z || !c->zp || !c->t || !c->zb || !c->tb || !c->null
      || !c->ipiv)
    return couette_fail (status, COUETTE_ENOMEM, "branch: out of memory");
  return 0;
}

static int
check_options (const branch_options *o, couette_status *status)
{
  static const char *names[] = { "e_n", "area fraction", "L/sigma" };
  double lo = fmin (o->from, o->to), hi = fmax (o->from, o->to);
  int ok;
  switch (o->parameter)
    {
    case BRANCH_EN:
      ok = lo > 0 && hi < 1;
      break;
    case BRANCH_AREA:
      ok = lo > 0 && hi < JR_CLOSE_PACKING;
      break;
    default:
      ok = lo > 2;
    }
  if (!ok || !(o->from != o->to) || !isfinite (lo) || !isfinite (hi))
    return couette_fail (status, COUETTE_EINVAL,
                         "branch: %s from %g to %g: allowed two different "
                         "values in %s", names[o->parameter], o->from, o->to,
                         o->parameter == BRANCH_EN ? "(0, 1)"
                         : o->parameter == BRANCH_AREA ? "(0, 0.9069)"
                         : "(2, inf)");
  if (!(o->step > 0 && o->step_max >= o->step) || o->max_points < 1)
    return couette_fail (status, COUETTE_EINVAL,
                         "branch: step %g, largest step %g, %zu points: "
                         "allowed 0 < step <= largest, points >= 1",
                         o->step, o->step_max, o->max_points);
  return 0;
}

int
branch_continue (const steady_problem *p, size_t points,
                 const branch_options *o, branch_callback callback,
                 void *data, couette_status *status)
{
  cont c;
  double *bif = NULL, mu0, dir;
  size_t n_bif = 0, k;
  int rc;

  if ((rc = check_options (o, status)))
    return rc;
  if ((rc = cont_init (&c, p, points, o, status)))
    goto done;
  c.cb = callback;
  c.data = data;
  mu0 = mu_of (o->parameter, o->from, p->model.sigma);
  dir = mu_of (o->parameter, o->to, p->model.sigma) > mu0 ? 1.0 : -1.0;
  set_mu (&c, mu0);
  if ((rc = steady_find (c.sw, &c.p, c.s, status)))
    goto done;
  from_state (&c, c.s, mu0, c.z);
  if (!(bif = malloc (BRANCH_MAX_EVENTS * c.M * sizeof *bif)))
    {
      rc = couette_fail (status, COUETTE_ENOMEM, "branch: out of memory");
      goto done;
    }
  if ((rc = tangent (&c, c.z, NULL, dir, c.t, status))
      || (rc = follow (&c, c.z, c.t, 0, o->follow ? bif : NULL, &n_bif,
                       status)))
    goto done;
  for (k = 0; k < n_bif; k++)
    {
      double *zs = bif + k * c.M, *z = c.z, *t = c.t;
      size_t i;
      if ((rc = null_vector (&c, zs, status)))
        goto done;
      /* off the branch point along the null vector, then continued */
      for (i = 0; i < c.M; i++)
        {
          t[i] = c.null[i];
          c.zp[i] = zs[i] + c.o.step * t[i];
        }
      if (corrector (&c, c.zp, t, z, status))
        continue;        /* no branch leaves along it: reported as is */
      if ((rc = tangent (&c, z, t, 0, c.tb, status)))
        goto done;
      memcpy (t, c.tb, c.M * sizeof *t);
      if ((rc = follow (&c, z, t, (int) k + 1, NULL, NULL, status)))
        goto done;
    }
  rc = 0;
done:
  free (bif);
  cont_free (&c);
  return rc;
}
