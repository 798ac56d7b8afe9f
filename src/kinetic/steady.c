/* couette: the steady state of the discretised channel (see steady.h). */
#include <config.h>
#include "kinetic/steady.h"

#include <float.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>
#include <lapacke.h>
#include "kinetic/wall.h"

#define STEADY_MAX_ITER 60
#define STEADY_STEP 1e-60     /* complex step (hydro.c) */
/* Newton has converged when a step moves no unknown by more than this
   relative amount: the next step would be its square, below round-off */
#define STEADY_XTOL 1e-11
/* or when every residual is this small relative to the sizes of the terms
   of its row (relative_residual): round-off, whatever the amplification
   of the differentiation matrices (as N^4) does to the residual itself */
#define STEADY_RTOL 1e-12

struct steady_workspace
{
  size_t n, m;             /* points, unknowns 3 n + 1 */
  cheb_grid *grid;
  double *jac, *af, *f, *dx, *x, *xt, *rscale, *cscale, *ferr, *berr;
  lapack_int *ipiv;
  /* row scales of the residual, frozen for one solve */
  double p0, t0;
};

void
steady_free (steady_workspace *w)
{
  if (!w)
    return;
  cheb_free (w->grid);
  free (w->jac);
  free (w->af);
  free (w->f);
  free (w->dx);
  free (w->x);
  free (w->xt);
  free (w->rscale);
  free (w->cscale);
  free (w->ferr);
  free (w->berr);
  free (w->ipiv);
  free (w);
}

steady_workspace *
steady_alloc (size_t points, couette_status *status)
{
  steady_workspace *w;
  size_t m = 3 * points + 1;
  if (points < 5 || points > 1025)
    {
      couette_fail (status, COUETTE_EINVAL,
                    "steady: points = %zu: allowed 5..1025", points);
      return NULL;
    }
  w = calloc (1, sizeof *w);
  if (w)
    {
      w->n = points;
      w->m = m;
      w->jac = malloc (m * m * sizeof (double));
      w->af = malloc (m * m * sizeof (double));
      w->f = malloc (m * sizeof (double));
      w->dx = malloc (m * sizeof (double));
      w->x = malloc (m * sizeof (double));
      w->xt = malloc (m * sizeof (double));
      w->rscale = malloc (m * sizeof (double));
      w->cscale = malloc (m * sizeof (double));
      w->ferr = malloc (sizeof (double));
      w->berr = malloc (sizeof (double));
      w->ipiv = malloc (m * sizeof (lapack_int));
    }
  if (!w || !w->jac || !w->af || !w->f || !w->dx || !w->x || !w->xt
      || !w->rscale || !w->cscale || !w->ferr || !w->berr || !w->ipiv)
    {
      steady_free (w);
      couette_fail (status, COUETTE_ENOMEM, "steady: out of memory");
      return NULL;
    }
  return w;
}

const cheb_grid *
steady_grid (const steady_workspace *w)
{
  return w->grid;
}

void
steady_state_free (steady_state *s)
{
  if (!s)
    return;
  free (s->y);
  free (s->nu);
  free (s->u);
  free (s->T);
  free (s);
}

steady_state *
steady_state_alloc (size_t points, couette_status *status)
{
  steady_state *s = calloc (1, sizeof *s);
  if (s)
    {
      s->n = points;
      s->y = calloc (points, sizeof (double));
      s->nu = calloc (points, sizeof (double));
      s->u = calloc (points, sizeof (double));
      s->T = calloc (points, sizeof (double));
    }
  if (!s || !s->y || !s->nu || !s->u || !s->T)
    {
      steady_state_free (s);
      couette_fail (status, COUETTE_ENOMEM, "steady: out of memory");
      return NULL;
    }
  return s;
}

void
steady_state_copy (steady_state *dst, const steady_state *src)
{
  size_t n = src->n;
  double *y = dst->y, *nu = dst->nu, *u = dst->u, *T = dst->T;
  memcpy (y, src->y, n * sizeof *y);
  memcpy (nu, src->nu, n * sizeof *nu);
  memcpy (u, src->u, n * sizeof *u);
  memcpy (T, src->T, n * sizeof *T);
  *dst = *src;
  dst->y = y;
  dst->nu = nu;
  dst->u = u;
  dst->T = T;
}

void
steady_problem_from_jr (const jr_params *par, const constitutive_type *law,
                        steady_problem *p)
{
  p->model.sigma = par->sigma;
  p->model.mass = par->mass;
  p->model.e_n = par->e_n;
  p->model.law = law;
  p->model.contact = par->contact;
  hydro_model_roughness (&p->model, par->e_t, par->mu, par->q);
  p->width = par->width;
  p->theta = par->theta;
  p->wall_u = par->wall_u;
  p->area_fraction = par->area_fraction;
}

int
steady_problem_check (const steady_problem *p, couette_status *status)
{
  jr_params par = { p->model.sigma, p->model.mass, p->width, p->theta,
                    p->model.e_n, p->area_fraction, p->wall_u, NULL,
                    p->model.rough.e_t, p->model.rough.mu, p->model.rough.q,
                    p->model.contact };
  if (!p->model.law)
    return couette_fail (status, COUETTE_EINVAL,
                         "steady: no constitutive relations: allowed %s",
                         constitutive_names ());
  return jr_params_check (&par, status);
}

/* the grid for P's width, made anew when the width changes */
static int
grid_for (steady_workspace *w, const steady_problem *p,
          couette_status *status)
{
  if (w->grid && w->grid->width == p->width)
    return 0;
  cheb_free (w->grid);
  w->grid = cheb_alloc (w->n, p->width, status);
  return w->grid ? 0 : status->code;
}

const cheb_grid *
steady_grid_for (steady_workspace *w, const steady_problem *p,
                 couette_status *status)
{
  return grid_for (w, p, status) ? NULL : w->grid;
}

static void
pack (const steady_state *s, double *x)
{
  size_t n = s->n;
  memcpy (x, s->nu, n * sizeof *x);
  memcpy (x + n, s->u, n * sizeof *x);
  memcpy (x + 2 * n, s->T, n * sizeof *x);
  x[3 * n] = s->normal_stress;
}

static void
unpack (const double *x, steady_state *s)
{
  size_t n = s->n;
  memcpy (s->nu, x, n * sizeof *x);
  memcpy (s->u, x + n, n * sizeof *x);
  memcpy (s->T, x + 2 * n, n * sizeof *x);
  s->normal_stress = x[3 * n];
}

static double
dot_row (const double *row, const double *v, size_t n)
{
  double s = 0;
  size_t j;
  for (j = 0; j < n; j++)
    s += row[j] * v[j];
  return s;
}

/* The jet at point j of the state x (u_y = 0, no x-dependence) */
static void
jet_at (const steady_workspace *w, const steady_problem *p, const double *x,
        size_t j, hydro_jet *jet)
{
  size_t n = w->n;
  const double *d1 = w->grid->d1 + j * n, *d2 = w->grid->d2 + j * n;
  double rho_per_nu = 1.0 / hydro_nu_per_rho (&p->model);
  memset (jet, 0, sizeof *jet);
  jet->q[HYDRO_RHO] = rho_per_nu * x[j];
  jet->q[HYDRO_UX] = x[n + j];
  jet->q[HYDRO_T] = x[2 * n + j];
  jet->qy[HYDRO_RHO] = rho_per_nu * dot_row (d1, x, n);
  jet->qy[HYDRO_UX] = dot_row (d1, x + n, n);
  jet->qy[HYDRO_T] = dot_row (d1, x + 2 * n, n);
  jet->qyy[HYDRO_RHO] = rho_per_nu * dot_row (d2, x, n);
  jet->qyy[HYDRO_UX] = dot_row (d2, x + n, n);
  jet->qyy[HYDRO_T] = dot_row (d2, x + 2 * n, n);
}

static void
wall_of (const steady_problem *p, size_t j, size_t n, wall_side *side)
{
  side->theta = p->theta;
  side->wall_u = j == 0 ? p->wall_u : -p->wall_u;
  side->n_y = j == 0 ? -1.0 : 1.0;
}

static void
wall_fields_of (const hydro_jet *jet, wall_fields *f)
{
  f->rho = jet->q[HYDRO_RHO];
  f->ux = jet->q[HYDRO_UX];
  f->T = jet->q[HYDRO_T];
  f->ux_y = jet->qy[HYDRO_UX];
  f->uy_x = 0;
  f->T_y = jet->qy[HYDRO_T];
}

/* Row scales of the momentum and energy balances: T0 / L and
   T0^1.5 / L, the sizes of dq/dt for a gas of temperature T0 */
static double
scale_ux (const steady_workspace *w, const steady_problem *p)
{
  return p->width / w->t0;
}

static double
scale_t (const steady_workspace *w, const steady_problem *p)
{
  return p->width / (w->t0 * sqrt (w->t0));
}

static void
residual_of (steady_workspace *w, const steady_problem *p, const double *x,
             double *f)
{
  size_t n = w->n, j;
  double mean = 0;
  for (j = 0; j < n; j++)
    {
      hydro_jet jet;
      constitutive_coeffs c;
      double complex r[HYDRO_NFIELDS];
      jet_at (w, p, x, j, &jet);
      hydro_coeffs (&p->model, jet.q[HYDRO_RHO], jet.q[HYDRO_T], &c);
      f[j] = (creal (c.pressure.v) - x[3 * n]) / w->p0;
      if (j == 0 || j == n - 1)
        {
          wall_side side;
          wall_fields wf;
          double complex wr[2];
          wall_of (p, j, n, &side);
          wall_fields_of (&jet, &wf);
          wall_residuals (&p->model, &side, &wf, wr);
          f[n + j] = creal (wr[0]);
          f[2 * n + j] = creal (wr[1]);
        }
      else
        {
          hydro_rhs (&p->model, &jet, r);
          f[n + j] = creal (r[HYDRO_UX]) * scale_ux (w, p);
          f[2 * n + j] = creal (r[HYDRO_T]) * scale_t (w, p);
        }
      mean += w->grid->weights[j] * x[j];
    }
  f[3 * n] = mean / p->width - p->area_fraction;
}

/* d/dx of row ROW from the partials of its point's jet: a partial in q
   of field col-block B at point j, in q_y (times d1) and in q_yy (times
   d2); d rho / d nu = 1 / vartheta */
static void
add_partials (steady_workspace *w, const steady_problem *p, size_t row,
              size_t j, int block, double dq, double dqy, double dqyy)
{
  size_t n = w->n, i, m = w->m;
  double *jr = w->jac + row * m + (size_t) block * n,
         chain = block == 0 ? 1.0 / hydro_nu_per_rho (&p->model) : 1.0;
  const double *d1 = w->grid->d1 + j * n, *d2 = w->grid->d2 + j * n;
  jr[j] += chain * dq;
  if (dqy != 0 || dqyy != 0)
    for (i = 0; i < n; i++)
      jr[i] += chain * (dqy * d1[i] + dqyy * d2[i]);
}

static const int field_of_block[3] = { HYDRO_RHO, HYDRO_UX, HYDRO_T };

static void
jacobian_of (steady_workspace *w, const steady_problem *p, const double *x)
{
  size_t n = w->n, m = w->m, j;
  memset (w->jac, 0, m * m * sizeof (double));
  for (j = 0; j < n; j++)
    {
      hydro_jet jet;
      constitutive_coeffs c;
      int b;
      jet_at (w, p, x, j, &jet);
      hydro_coeffs (&p->model, jet.q[HYDRO_RHO], jet.q[HYDRO_T], &c);
      w->jac[j * m + j] = creal (c.pressure.v_nu) / w->p0;
      w->jac[j * m + 2 * n + j] = creal (c.pressure.v_T) / w->p0;
      w->jac[j * m + 3 * n] = -1.0 / w->p0;
      if (j == 0 || j == n - 1)
        {
          /* complex steps in rho, u_x, T, du_x/dy, dT/dy */
          wall_side side;
          wall_fields base, wf;
          double complex wr[2];
          int k;
          wall_of (p, j, n, &side);
          wall_fields_of (&jet, &base);
          for (k = 0; k < 5; k++)
            {
              double complex *slot[5] = { &wf.rho, &wf.ux, &wf.T, &wf.ux_y,
                                          &wf.T_y };
              double d[2];
              int e;
              wf = base;
              *slot[k] += I * STEADY_STEP;
              wall_residuals (&p->model, &side, &wf, wr);
              for (e = 0; e < 2; e++)
                {
                  size_t row = (size_t) (e + 1) * n + j;
                  d[e] = cimag (wr[e]) / STEADY_STEP;
                  if (k < 3)
                    add_partials (w, p, row, j, k, d[e], 0, 0);
                  else
                    add_partials (w, p, row, j, k == 3 ? 1 : 2, 0,
                                  d[e], 0);
                }
            }
        }
      else
        {
          double lin[HYDRO_NSLOTS][HYDRO_NFIELDS][HYDRO_NFIELDS];
          hydro_linearise (&p->model, &jet, lin);
          for (b = 0; b < 3; b++)
            {
              int fld = field_of_block[b];
              add_partials (w, p, n + j, j, b,
                            lin[HYDRO_SLOT_Q][HYDRO_UX][fld]
                              * scale_ux (w, p),
                            lin[HYDRO_SLOT_QY][HYDRO_UX][fld]
                              * scale_ux (w, p),
                            lin[HYDRO_SLOT_QYY][HYDRO_UX][fld]
                              * scale_ux (w, p));
              add_partials (w, p, 2 * n + j, j, b,
                            lin[HYDRO_SLOT_Q][HYDRO_T][fld] * scale_t (w, p),
                            lin[HYDRO_SLOT_QY][HYDRO_T][fld] * scale_t (w, p),
                            lin[HYDRO_SLOT_QYY][HYDRO_T][fld]
                              * scale_t (w, p));
            }
        }
      w->jac[3 * n * m + j] = w->grid->weights[j] / p->width;
    }
}

static void
set_scales (steady_workspace *w, const steady_problem *p, const double *x)
{
  double rho = p->area_fraction / hydro_nu_per_rho (&p->model);
  w->p0 = x[3 * w->n];
  w->t0 = w->p0 / rho;
}

/* The largest residual relative to the sizes of the terms of its row,
   sum_j |J_ij x_j| (so that round-off reads as about 1e-16 times the
   amplification of the differentiation matrices) */
static double
relative_residual (const steady_workspace *w)
{
  size_t i, j, m = w->m;
  double worst = 0;
  for (i = 0; i < m; i++)
    {
      double size = 0;
      for (j = 0; j < m; j++)
        size += fabs (w->jac[i * m + j] * w->x[j]);
      if (i == 3 * w->n)
        size = fmax (size, 1.0);  /* the mass row: nu is O(1) */
      if (size > 0)
        worst = fmax (worst, fabs (w->f[i]) / size);
    }
  return worst;
}

static void
summarise (steady_workspace *w, const steady_problem *p, steady_state *s)
{
  size_t n = w->n, j;
  double mass = 0, moment = 0;
  hydro_jet jet;
  constitutive_coeffs c;
  for (j = 0; j < n; j++)
    {
      s->y[j] = w->grid->y[j];
      mass += w->grid->weights[j] * s->nu[j];
      moment += w->grid->weights[j] * s->nu[j] * s->y[j];
    }
  s->asymmetry = moment / mass / (0.5 * p->width);
  /* -P_xy = eta du/dy is constant across the channel: its mean */
  s->shear_stress = 0;
  for (j = 0; j < n; j++)
    {
      jet_at (w, p, w->x, j, &jet);
      hydro_coeffs (&p->model, jet.q[HYDRO_RHO], jet.q[HYDRO_T], &c);
      s->shear_stress += w->grid->weights[j] * creal (c.shear_viscosity.v)
                         * creal (jet.qy[HYDRO_UX]);
    }
  s->shear_stress /= p->width;
}

static int
admissible (const double *x, size_t n)
{
  size_t j;
  for (j = 0; j < n; j++)
    if (!(x[j] > 0 && x[j] < JR_CLOSE_PACKING) || !(x[2 * n + j] > 0)
        || !isfinite (x[n + j]))
      return 0;
  return isfinite (x[3 * n]) && x[3 * n] > 0;
}

static double
norm_inf (const double *v, size_t m)
{
  double r = 0;
  size_t i;
  for (i = 0; i < m; i++)
    r = fmax (r, fabs (v[i]));
  return r;
}

/* the largest |dx_i| relative to its unknown (u relative to U) */
static double
relative_step (const steady_workspace *w, const steady_problem *p)
{
  double step = 0;
  size_t i;
  for (i = 0; i < w->m; i++)
    {
      double scale = fmax (fabs (w->x[i]), i >= w->n && i < 2 * w->n
                                             ? p->wall_u : 0.0);
      step = fmax (step, fabs (w->dx[i]) / scale);
    }
  return step;
}

/* one linear solve J dx = -f with equilibration; rcond out */
static int
newton_step (steady_workspace *w, double *rcond, couette_status *status)
{
  lapack_int m = (lapack_int) w->m, info;
  char equed = 'N';
  double rpivot;   /* the reciprocal pivot growth factor */
  size_t i;
  for (i = 0; i < w->m; i++)
    w->f[i] = -w->f[i];
  info = LAPACKE_dgesvx (LAPACK_ROW_MAJOR, 'E', 'N', m, 1, w->jac, m, w->af,
                         m, w->ipiv, &equed, w->rscale, w->cscale, w->f, 1,
                         w->dx, 1, rcond, w->ferr, w->berr, &rpivot);
  for (i = 0; i < w->m; i++)
    w->f[i] = -w->f[i];
  if (info != 0 && info != m + 1)
    return couette_fail (status, COUETTE_ENUMERIC,
                         "steady: the Newton matrix is singular "
                         "(dgesvx info = %d)", (int) info);
  return 0;
}

int
steady_residual (steady_workspace *w, const steady_problem *p,
                 const steady_state *s, double *f, couette_status *status)
{
  int rc;
  if ((rc = grid_for (w, p, status)))
    return rc;
  pack (s, w->x);
  set_scales (w, p, w->x);
  residual_of (w, p, w->x, f);
  return 0;
}

int
steady_jacobian (steady_workspace *w, const steady_problem *p,
                 const steady_state *s, double *jac, couette_status *status)
{
  int rc;
  if ((rc = grid_for (w, p, status)))
    return rc;
  pack (s, w->x);
  set_scales (w, p, w->x);
  jacobian_of (w, p, w->x);
  memcpy (jac, w->jac, w->m * w->m * sizeof (double));
  return 0;
}

int
steady_solve (steady_workspace *w, const steady_problem *p, steady_state *s,
              couette_status *status)
{
  size_t m = w->m, i;
  double fnorm, rcond = 0;
  int it, rc, converged = 0;

  if (s->n != w->n)
    return couette_fail (status, COUETTE_EINVAL,
                         "steady: state of %zu points for a workspace of %zu",
                         s->n, w->n);
  if ((rc = steady_problem_check (p, status)) || (rc = grid_for (w, p, status)))
    return rc;
  pack (s, w->x);
  if (!admissible (w->x, w->n))
    return couette_fail (status, COUETTE_EINVAL,
                         "steady: the starting state has nu outside (0, %.4f) "
                         "or T <= 0", JR_CLOSE_PACKING);
  set_scales (w, p, w->x);
  residual_of (w, p, w->x, w->f);
  fnorm = norm_inf (w->f, m);
  for (it = 1; it <= STEADY_MAX_ITER && !converged; it++)
    {
      double alpha = 1.0, step, fnew = 0;
      jacobian_of (w, p, w->x);
      /* the start may already be the solution (a converged state moved to
         another grid, or the last point of a continuation); the solve
         still runs for rcond (it equilibrates the Jacobian in place, so
         the residual is measured first) */
      converged = relative_residual (w) < STEADY_RTOL;
      if ((rc = newton_step (w, &rcond, status)))
        return rc;
      if (converged)
        break;
      step = relative_step (w, p);
      for (;;)
        {
          for (i = 0; i < m; i++)
            w->xt[i] = w->x[i] + alpha * w->dx[i];
          if (admissible (w->xt, w->n))
            {
              residual_of (w, p, w->xt, w->f);
              fnew = norm_inf (w->f, m);
              if (fnew <= (1.0 - 0.25 * alpha) * fnorm)
                break;
            }
          alpha *= 0.5;
          if (alpha < 1.0 / 4096)
            return couette_fail (status, COUETTE_ENUMERIC,
                                 "steady: Newton step %d found no decrease of "
                                 "the residual %g (e_n = %g: try a state "
                                 "closer to the solution, or continuation)",
                                 it, fnorm, p->model.e_n);
        }
      memcpy (w->x, w->xt, m * sizeof *w->x);
      fnorm = fnew;
      converged = alpha == 1.0 && step < STEADY_XTOL;
    }
  if (!converged)
    return couette_fail (status, COUETTE_ENUMERIC,
                         "steady: Newton did not converge in %d iterations "
                         "(residual %g)", STEADY_MAX_ITER, fnorm);
  unpack (w->x, s);
  jacobian_of (w, p, w->x);
  residual_of (w, p, w->x, w->f);
  s->residual_max = relative_residual (w);
  s->rcond = rcond;
  s->iterations = it - 1;
  summarise (w, p, s);
  return 0;
}

/* T of P's relations over T of the dense ones in a uniform shear flow at
   the mean density: viscous heating eta (du/dy)^2 balances the
   dissipation gamma, and eta ~ sqrt(T), gamma ~ T^1.5, so T ~ eta/gamma */
static double
temperature_ratio (const steady_problem *p)
{
  constitutive_coeffs law, dense;
  hydro_model m = p->model;
  double complex rho = p->area_fraction / hydro_nu_per_rho (&m);
  hydro_coeffs (&m, rho, 1.0, &law);
  m.law = &constitutive_dense;
  hydro_coeffs (&m, rho, 1.0, &dense);
  return creal (law.shear_viscosity.v / law.dissipation.v
                / (dense.shear_viscosity.v / dense.dissipation.v));
}

int
steady_guess_jr (steady_workspace *w, const steady_problem *p,
                 steady_state *s, couette_status *status)
{
  /* the analytic state (dense, the paper's walls) as the guess */
  jr_params par = { p->model.sigma, p->model.mass, p->width, p->theta,
                    p->model.e_n, p->area_fraction, p->wall_u, NULL,
                    p->model.rough.e_t, p->model.rough.mu, p->model.rough.q,
                    WALL_CONTACT_PAPER };
  jr_workspace *jw;
  jr_solution sol;
  size_t j;
  int rc;

  if ((rc = steady_problem_check (p, status)) || (rc = grid_for (w, p, status)))
    return rc;
  if (!(jw = jr_alloc (32, status)))
    return status->code;
  rc = jr_solve (jw, &par, &sol, status);
  for (j = 0; j < w->n && !rc; j++)
    {
      jr_fields f;
      double y = w->grid->y[j];
      if (!(rc = jr_fields_at (jw, &sol, y, &f, status)))
        {
          s->y[j] = y;
          s->nu[j] = f.nu;
          s->u[j] = f.u;
          s->T[j] = f.T;
        }
    }
  jr_free (jw);
  if (rc)
    return rc;
  {
    double ratio = temperature_ratio (p);
    constitutive_coeffs c;
    size_t mid = w->n / 2;
    for (j = 0; j < w->n; j++)
      s->T[j] *= ratio;
    hydro_coeffs (&p->model, s->nu[mid] / hydro_nu_per_rho (&p->model),
                  s->T[mid], &c);
    s->normal_stress = creal (c.pressure.v);
  }
  s->iterations = 0;
  s->residual_max = NAN;
  s->rcond = NAN;
  s->asymmetry = 0;
  s->shear_stress = sol.shear_stress;
  return 0;
}

int
steady_fields_at (steady_workspace *w, const steady_problem *p,
                  const steady_state *s, double y, jr_fields *f,
                  couette_status *status)
{
  size_t n = w->n, j;
  double *buf;
  const cheb_grid *g;
  int rc;
  if ((rc = grid_for (w, p, status)))
    return rc;
  g = w->grid;
  if (!(fabs (y) <= 0.5 * p->width * (1 + 4 * DBL_EPSILON)))
    return couette_fail (status, COUETTE_EINVAL,
                         "steady: y = %g: allowed |y| <= L/2 = %g", y,
                         0.5 * p->width);
  if (!(buf = malloc (5 * n * sizeof *buf)))
    return couette_fail (status, COUETTE_ENOMEM, "steady: out of memory");
  for (j = 0; j < n; j++)
    {
      buf[j] = dot_row (g->d1 + j * n, s->nu, n);
      buf[n + j] = dot_row (g->d1 + j * n, s->u, n);
      buf[2 * n + j] = dot_row (g->d2 + j * n, s->u, n);
      buf[3 * n + j] = dot_row (g->d1 + j * n, s->T, n);
      buf[4 * n + j] = dot_row (g->d2 + j * n, s->T, n);
    }
  f->y = y;
  f->nu = cheb_interpolate (g, s->nu, y);
  f->dnu = cheb_interpolate (g, buf, y);
  f->u = cheb_interpolate (g, s->u, y);
  f->du = cheb_interpolate (g, buf + n, y);
  f->d2u = cheb_interpolate (g, buf + 2 * n, y);
  f->T = cheb_interpolate (g, s->T, y);
  f->dT = cheb_interpolate (g, buf + 3 * n, y);
  f->d2T = cheb_interpolate (g, buf + 4 * n, y);
  f->rho = f->nu / hydro_nu_per_rho (&p->model);
  f->drho = f->dnu / hydro_nu_per_rho (&p->model);
  free (buf);
  return 0;
}

/* the e_n from which steady_find marches */
#define STEADY_E_START 0.99
#define STEADY_MIN_STEP 1e-4   /* in log(1 - e_n) */

int
steady_find (steady_workspace *w, const steady_problem *p, steady_state *s,
             couette_status *status)
{
  steady_problem q = *p;
  steady_state *last;
  double target = log1p (-p->model.e_n), at, step;
  int rc;

  if ((rc = steady_problem_check (p, status)))
    return rc;
  if (!steady_guess_jr (w, p, s, status) && !steady_solve (w, p, s, status))
    return 0;
  if (!(last = steady_state_alloc (s->n, status)))
    return status->code;
  hydro_model_set_e_n (&q.model, STEADY_E_START);
  if ((rc = steady_guess_jr (w, &q, last, status))
      || (rc = steady_solve (w, &q, last, status)))
    {
      steady_state_free (last);
      return couette_fail (status, COUETTE_ENUMERIC,
                           "steady: no steady state at e_n = %g: Newton "
                           "fails from the JR state, and at e_n = %g too",
                           p->model.e_n, STEADY_E_START);
    }
  at = log1p (-STEADY_E_START);
  step = 0.25 * (target - at);
  while (at != target)
    {
      double next = fabs (target - at) <= fabs (step) ? target : at + step;
      steady_state_copy (s, last);
      hydro_model_set_e_n (&q.model, -expm1 (next));
      if (steady_solve (w, &q, s, status) == 0)
        {
          steady_state_copy (last, s);
          at = next;
          step *= 1.5;
        }
      else if (fabs (step *= 0.5) < STEADY_MIN_STEP)
        {
          steady_state_free (last);
          couette_context (status, "steady: no steady state at e_n = %g: "
                           "the symmetric branch, followed from e_n = %g, "
                           "ends near e_n = %.6g: ", p->model.e_n,
                           STEADY_E_START, -expm1 (at));
          return COUETTE_ENUMERIC;
        }
    }
  steady_state_copy (s, last);
  steady_state_free (last);
  couette_status_clear (status);
  return 0;
}
