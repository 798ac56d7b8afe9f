/* couette: the symmetric Jenkins-Richman steady state (see jr.h). */
#include <config.h>
#include "kinetic/jr.h"

#include <float.h>
#include <math.h>
#include <stdlib.h>
#include <gsl/gsl_errno.h>
#include <gsl/gsl_integration.h>
#include <gsl/gsl_math.h>
#include <gsl/gsl_roots.h>

#define JR_MAX_ITER 200
/* cosh(x)^2 stays finite for x <= 300 */
#define JR_MAX_HALF_LAMBDA 300.0

struct jr_workspace
{
  size_t quad_points;
  gsl_integration_glfixed_table *quad;
  gsl_root_fsolver *root;       /* for nu from the normal stress */
  gsl_root_fsolver *outer;      /* for lambda and for C */
};

jr_workspace *
jr_alloc (size_t quad_points, couette_status *status)
{
  jr_workspace *w;
  if (quad_points < 2)
    {
      couette_fail (status, COUETTE_EINVAL,
                    "jr: quadrature points = %zu: allowed >= 2", quad_points);
      return NULL;
    }
  w = calloc (1, sizeof *w);
  if (!w)
    {
      couette_fail (status, COUETTE_ENOMEM, "jr: out of memory");
      return NULL;
    }
  w->quad_points = quad_points;
  w->quad = gsl_integration_glfixed_table_alloc (quad_points);
  w->root = gsl_root_fsolver_alloc (gsl_root_fsolver_brent);
  w->outer = gsl_root_fsolver_alloc (gsl_root_fsolver_brent);
  if (!w->quad || !w->root || !w->outer)
    {
      jr_free (w);
      couette_fail (status, COUETTE_ENOMEM, "jr: out of memory");
      return NULL;
    }
  return w;
}

void
jr_free (jr_workspace *w)
{
  if (!w)
    return;
  if (w->quad)
    gsl_integration_glfixed_table_free (w->quad);
  if (w->root)
    gsl_root_fsolver_free (w->root);
  if (w->outer)
    gsl_root_fsolver_free (w->outer);
  free (w);
}

double
jr_g0 (double nu)
{
  return (16.0 - 7.0 * nu) / (16.0 * (1.0 - nu) * (1.0 - nu));
}

/* d g0 / d nu */
static double
jr_dg0 (double nu)
{
  return (25.0 - 7.0 * nu) / (16.0 * gsl_pow_3 (1.0 - nu));
}

double
jr_wall_bracket (double theta)
{
  /* theta/sin - cos = (2 theta - sin 2 theta) / (2 sin theta); the
     numerator cancels for small theta, so use its series there. */
  double x = 2.0 * theta, num;
  if (x < 0.5)
    {
      double x2 = x * x, term = x * x2 / 6.0;
      int k;
      num = 0.0;
      for (k = 1; k < 12; k++)
        {
          num += term;
          term *= -x2 / ((2.0 * k + 2.0) * (2.0 * k + 3.0));
        }
    }
  else
    num = x - sin (x);
  return num / (2.0 * sin (theta));
}

double
jr_geometry_factor (double theta)
{
  double s = sin (theta);
  return (1.0 - (4.0 * M_SQRT2 / 3.0) * s * s) / jr_wall_bracket (theta)
         - theta / s;
}

int
jr_params_check (const jr_params *p, couette_status *status)
{
  if (!(p->sigma > 0) || !isfinite (p->sigma))
    return couette_fail (status, COUETTE_EINVAL,
                         "jr: sigma = %g: allowed > 0", p->sigma);
  if (!(p->mass > 0) || !isfinite (p->mass))
    return couette_fail (status, COUETTE_EINVAL,
                         "jr: mass = %g: allowed > 0", p->mass);
  if (!(p->width > 2 * p->sigma) || !isfinite (p->width))
    return couette_fail (status, COUETTE_EINVAL,
                         "jr: width L = %g: allowed > 2 sigma = %g "
                         "(the theory is an expansion in sigma/L)",
                         p->width, 2 * p->sigma);
  if (!(p->theta > 0 && p->theta < M_PI_2))
    return couette_fail (status, COUETTE_EINVAL,
                         "jr: theta = %g: allowed (0, pi/2); sin theta = "
                         "d / (2 sigma) needs a wall spacing 0 < d < 2 sigma",
                         p->theta);
  if (p->e_n == 1.0)
    return couette_fail (status, COUETTE_EINVAL,
                         "jr: e_n = 1: an elastic gas has no steady state "
                         "(T grows as 1/(1 - e_n)); allowed (0, 1)");
  if (!(p->e_n > 0 && p->e_n < 1))
    return couette_fail (status, COUETTE_EINVAL,
                         "jr: e_n = %g: allowed (0, 1)", p->e_n);
  if (!(p->area_fraction > 0 && p->area_fraction < JR_CLOSE_PACKING))
    return couette_fail (status, COUETTE_EINVAL,
                         "jr: area_fraction = %g: allowed (0, %.4f)",
                         p->area_fraction, JR_CLOSE_PACKING);
  if (!(p->wall_u > 0) || !isfinite (p->wall_u))
    return couette_fail (status, COUETTE_EINVAL,
                         "jr: U = %g: allowed > 0 (U = 0 is a gas at rest "
                         "at T = 0)", p->wall_u);
  if (!(jr_geometry_factor (p->theta) > 0))
    return couette_fail (status, COUETTE_EINVAL,
                         "jr: theta = %g: the wall factor K(theta) = %g <= 0, "
                         "so lambda^2 < 0: no cosh-shaped state (allowed "
                         "theta up to about 0.93)",
                         p->theta, jr_geometry_factor (p->theta));
  return 0;
}

int
jr_params_from_scene (const couette_scene *sc, jr_params *p,
                      couette_status *status)
{
  double sigma = 2.0 * sc->radius, s;
  if (sc->periodic != SCENE_PERIODIC_X)
    return couette_fail (status, COUETTE_EINVAL,
                         "jr: scene %s has no walls (box.periodic = xy)",
                         sc->path ? sc->path : "(default)");
  s = sc->wall_spacing / (2.0 * sigma);
  if (!(s > 0 && s < 1))
    return couette_fail (status, COUETTE_EINVAL,
                         "jr: walls.spacing = %g: the JR wall needs "
                         "0 < d < 2 sigma = %g (sin theta = d / (2 sigma))",
                         sc->wall_spacing, 2 * sigma);
  p->sigma = sigma;
  p->mass = sc->mass;
  p->width = sc->ly - 1.5 * sc->radius;
  p->theta = asin (s);
  p->e_n = sc->gas.e_n;
  p->area_fraction = sc->area_fraction;
  p->wall_u = sc->wall_u;
  p->law = NULL;
  p->e_t = sc->model == SCENE_MODEL_WALTON ? sc->gas.e_t : 1.0;
  p->mu = sc->model == SCENE_MODEL_WALTON ? sc->gas.mu : 0.0;
  p->q = sc->inertia_q;
  return 0;
}

/* tanh(x)/x, its series near 0 so that x -> 0 is exact */
static double
tanhc (double x)
{
  if (fabs (x) < 1e-4)
    {
      double x2 = x * x;
      return 1.0 - x2 / 3.0 + 2.0 * x2 * x2 / 15.0;
    }
  return tanh (x) / x;
}

/* x / sinh(x) */
static double
xcsch (double x)
{
  if (fabs (x) < 1e-4)
    {
      double x2 = x * x;
      return 1.0 - x2 / 6.0 + 7.0 * x2 * x2 / 360.0;
    }
  return x / sinh (x);
}

/* Root in [lo, hi] of a bracketing function with Brent; tolerance relative
 * to the root (4 eps) so that small roots keep their digits. */
static int
brent (gsl_root_fsolver *s, gsl_function *f, double lo, double hi,
       double *root, const char *what, couette_status *status)
{
  int it, rc = GSL_CONTINUE;
  if (gsl_root_fsolver_set (s, f, lo, hi) != GSL_SUCCESS)
    return couette_fail (status, COUETTE_ENUMERIC,
                         "jr: %s: no bracket in [%g, %g]", what, lo, hi);
  for (it = 0; it < JR_MAX_ITER && rc == GSL_CONTINUE; it++)
    {
      if (gsl_root_fsolver_iterate (s) != GSL_SUCCESS)
        return couette_fail (status, COUETTE_ENUMERIC,
                             "jr: %s: root finder failed", what);
      rc = gsl_root_test_interval (gsl_root_fsolver_x_lower (s),
                                   gsl_root_fsolver_x_upper (s), 0,
                                   4 * DBL_EPSILON);
    }
  if (rc != GSL_SUCCESS)
    return couette_fail (status, COUETTE_ENUMERIC,
                         "jr: %s: no convergence in %d iterations", what,
                         JR_MAX_ITER);
  *root = gsl_root_fsolver_root (s);
  return 0;
}

static double
nu2g0_minus (double nu, void *c)
{
  return nu * nu * jr_g0 (nu) - *(double *) c;
}

int
jr_nu_from_pressure (jr_workspace *w, double c, double *nu,
                     couette_status *status)
{
  gsl_function f = { nu2g0_minus, &c };
  double hi = 0.5, x;
  int rc;
  if (!(c > 0) || !isfinite (c))
    return couette_fail (status, COUETTE_ENUMERIC,
                         "jr: nu^2 g0 = %g: no density", c);
  while (nu2g0_minus (hi, &c) < 0)
    hi = 1.0 - 0.5 * (1.0 - hi);   /* g0 diverges at nu = 1 */
  rc = brent (w->root, &f, 0.0, hi, &x, "nu from the normal stress", status);
  if (rc)
    return rc;
  /* one Newton step polishes the last bits */
  x -= nu2g0_minus (x, &c) / (2 * x * jr_g0 (x) + x * x * jr_dg0 (x));
  *nu = x;
  return 0;
}

/* mean of nu over the channel for nu G(nu) = C / cosh^2(x eta), eta in
 * [0, 1] the distance from the centre in units of L/2 */
typedef struct
{
  jr_workspace *w;
  double x, c;
  int failed;
  couette_status *status;
} mean_ctx;

static double
nu_at_eta (double eta, void *p)
{
  mean_ctx *m = p;
  double ch = cosh (m->x * eta), nu = 0;
  if (!m->failed && jr_nu_from_pressure (m->w, m->c / (ch * ch), &nu,
                                         m->status))
    m->failed = 1;
  return nu;
}

static double
mean_nu (mean_ctx *m, double c)
{
  gsl_function f = { nu_at_eta, m };
  m->c = c;
  return gsl_integration_glfixed (&f, 0.0, 1.0, m->w->quad);
}

typedef struct
{
  mean_ctx *m;
  double target;
} mean_root;

static double
mean_minus_target (double logc, void *p)
{
  mean_root *r = p;
  return mean_nu (r->m, exp (logc)) - r->target;
}

/* lambda / (2 sqrt(1-e)) = xs solves xs^2 tanhc(sqrt(q) xs) = R1 */
typedef struct
{
  double sq, r1;
} lambda_ctx;

static double
lambda_eq (double xs, void *p)
{
  lambda_ctx *l = p;
  return xs * xs * tanhc (l->sq * xs) - l->r1;
}

/* lambda, scaled by sqrt(1 - e_n) so that e_n -> 1 loses no digits, and
 * S/N from the exact bulk balance */
static int
solve_lambda (jr_workspace *w, const jr_params *par, jr_solution *sol,
              couette_status *status)
{
  double q = 1.0 - par->e_n, k = jr_geometry_factor (par->theta), xs, e2,
         hi;
  lambda_ctx lc = { sqrt (q), par->width * k / (2.0 * M_SQRT2 * par->sigma) };
  gsl_function f = { lambda_eq, &lc };
  int rc;

  hi = sqrt (lc.r1) + 1.0;
  while (lambda_eq (hi, &lc) < 0)
    hi *= 2;
  if ((rc = brent (w->outer, &f, 0.0, hi, &xs, "lambda", status)))
    return rc;
  sol->lambda_scaled = 2.0 * xs;
  sol->lambda = 2.0 * lc.sq * xs;
  if (0.5 * sol->lambda > JR_MAX_HALF_LAMBDA)
    return couette_fail (status, COUETTE_ENUMERIC,
                         "jr: lambda = %g: the wall layers are thinner than "
                         "1/%g of L and cosh(lambda/2) overflows; allowed "
                         "lambda <= %g (reduce L/sigma or 1 - e_n)",
                         sol->lambda, sol->lambda, 2 * JR_MAX_HALF_LAMBDA);
  e2 = gsl_pow_2 (2.0 * xs * par->sigma / par->width);
  if (!(2.0 - e2 > 0))
    return couette_fail (status, COUETTE_ENUMERIC,
                         "jr: lambda sigma / L = %g exceeds "
                         "sqrt(2 (1 - e_n)) = %g: the leading-order "
                         "lambda equation leaves no shear stress (the wall "
                         "factor K(theta = %g) = %g needs K < sqrt2 L/sigma "
                         "= %g near e_n = 1, and (1 - e_n) K^2 < 4 for "
                         "large lambda)",
                         sol->lambda * par->sigma / par->width, sqrt (2 * q),
                         par->theta, k, M_SQRT2 * par->width / par->sigma);
  sol->s_over_n = lc.sq * sqrt ((2.0 - e2) / M_PI);
  return 0;
}

/* slip and amplitude: v = a w_wall (tangential condition), w_wall =
 * b (U - v) (bulk profile) */
static void
solve_slip (const jr_params *par, jr_solution *sol)
{
  double s = sin (par->theta), sn = sol->s_over_n, x = 0.5 * sol->lambda,
         a, b, up;
  a = sn * (1.0 - (4.0 * M_SQRT2 / 3.0) * s * s)
      / (M_SQRT2 / M_SQRTPI * jr_wall_bracket (par->theta));
  /* b = sigma x coth(x) / (sqrt(pi) (S/N) L), x coth x = 1 / tanhc(x) */
  b = par->sigma / (M_SQRTPI * sn * par->width * tanhc (x));
  sol->slip = a * b * par->wall_u / (1.0 + a * b);
  up = par->wall_u - sol->slip;
  /* A = sigma U' (x / sinh x) / (sqrt(pi) (S/N) L) */
  sol->amplitude = par->sigma * up * xcsch (x) / (M_SQRTPI * sn * par->width);
}

/* the density: C in nu G = C / cosh^2 such that the mean is the target */
static int
solve_density (jr_workspace *w, const jr_params *par, jr_solution *sol,
               couette_status *status)
{
  double x = 0.5 * sol->lambda, c0, c1, c;
  mean_ctx mc = { w, x, 0, 0, status };
  mean_root mr = { &mc, par->area_fraction };
  gsl_function f = { mean_minus_target, &mr };
  int rc;

  c0 = gsl_pow_2 (par->area_fraction) * jr_g0 (par->area_fraction);
  c1 = c0 * gsl_pow_2 (cosh (x));
  sol->iterations = 0;
  if (c1 - c0 <= 4 * DBL_EPSILON * c0)
    c = c0;                       /* x -> 0: uniform density */
  else
    {
      int it;
      if (gsl_root_fsolver_set (w->outer, &f, log (c0), log (c1))
          != GSL_SUCCESS)
        return couette_fail (status, COUETTE_ENUMERIC,
                             "jr: normal stress: no bracket");
      rc = GSL_CONTINUE;
      for (it = 0; it < JR_MAX_ITER && rc == GSL_CONTINUE; it++)
        {
          gsl_root_fsolver_iterate (w->outer);
          /* C to 1e-14 relative, or the mean to round-off */
          rc = gsl_root_test_interval (gsl_root_fsolver_x_lower (w->outer),
                                       gsl_root_fsolver_x_upper (w->outer),
                                       1e-14, 0);
          if (rc == GSL_CONTINUE
              && fabs (mean_minus_target (gsl_root_fsolver_root (w->outer),
                                          &mr))
                 <= 2 * DBL_EPSILON * par->area_fraction)
            rc = GSL_SUCCESS;
        }
      if (mc.failed)
        return status->code;
      if (rc != GSL_SUCCESS)
        return couette_fail (status, COUETTE_ENUMERIC,
                             "jr: normal stress: no convergence");
      sol->iterations = it;
      c = exp (gsl_root_fsolver_root (w->outer));
    }
  sol->nu_g_scale = c;
  sol->mean_nu = mean_nu (&mc, c);
  if (mc.failed)
    return status->code;
  if ((rc = jr_nu_from_pressure (w, c, &sol->nu_center, status))
      || (rc = jr_nu_from_pressure (w, c / gsl_pow_2 (cosh (x)),
                                    &sol->nu_wall, status)))
    return rc;
  if (sol->nu_center >= JR_CLOSE_PACKING)
    return couette_fail (status, COUETTE_EINVAL,
                         "jr: area_fraction = %g: the centre of the JR "
                         "profile would hold nu = %g, beyond close packing "
                         "%.4f", par->area_fraction, sol->nu_center,
                         JR_CLOSE_PACKING);
  /* N = 2 rho G T = (8 m / (pi sigma^2)) C A^2 */
  sol->normal_stress = 8.0 * par->mass * c * gsl_pow_2 (sol->amplitude)
                       / (M_PI * par->sigma * par->sigma);
  sol->shear_stress = sol->s_over_n * sol->normal_stress;
  return 0;
}

/* residuals of the printed wall conditions (with the errata) at the upper
 * wall, n = (0, -1) pointing into the gas, chi = 2 nu g0 at the wall */
static void
wall_residuals (const jr_params *par, jr_solution *sol)
{
  double x = 0.5 * sol->lambda, s = sin (par->theta), amp = sol->amplitude,
         v = sol->slip, nu_w = sol->nu_wall, rho_w, g_w, t_w, chi, mp, du_w,
         kappa_w, dt_w, mx, d_energy;
  rho_w = 4.0 * par->mass * nu_w / (M_PI * par->sigma * par->sigma);
  g_w = nu_w * jr_g0 (nu_w);
  t_w = gsl_pow_2 (amp * cosh (x));
  chi = 2.0 * g_w;
  mp = 0.5 * rho_w * chi * (1.0 + par->e_n) * t_w;
  du_w = (par->wall_u - v) * 2.0 / (par->width * tanhc (x));  /* U' (2x/L) coth x */
  kappa_w = 2.0 * rho_w * par->sigma * g_w * sqrt (t_w) / M_SQRTPI;
  dt_w = 2.0 * amp * amp * cosh (x) * sinh (x) * 2.0 * x / par->width;
  mx = mp * sqrt (2.0 / M_PI) * (v / sqrt (t_w) * jr_wall_bracket (par->theta)
                                  + par->sigma / sqrt (t_w)
                                    * (2.0 / 3.0) * s * s * du_w);
  d_energy = sqrt (2.0 / M_PI) * rho_w * chi * (1.0 - par->e_n)
             * pow (t_w, 1.5) * par->theta / s;
  sol->resid_normal = (mp - sol->normal_stress) / sol->normal_stress;
  sol->resid_tangential = (mx - 0.5 * kappa_w * du_w) / (0.5 * kappa_w * du_w);
  sol->resid_energy = (mx * v - d_energy - kappa_w * dt_w) / (mx * v);
}

int
jr_solve (jr_workspace *w, const jr_params *par, jr_solution *sol,
          couette_status *status)
{
  int rc;
  if ((rc = jr_params_check (par, status)))
    return rc;
  if (par->law && par->law != &constitutive_dense)
    return couette_fail (status, COUETTE_EINVAL,
                         "jr: the analytic JR state exists for the dense "
                         "relations only (constitutive = %s): use the steady "
                         "state of the discretised equations (--steady)",
                         par->law->name);
  if (par->contact != WALL_CONTACT_PAPER)
    return couette_fail (status, COUETTE_EINVAL,
                         "jr: the analytic JR state exists for the paper's "
                         "wall contact only (wall-contact = %s): use the "
                         "steady state of the discretised equations (--steady)",
                         wall_contact_name (par->contact));
  sol->par = *par;
  if ((rc = solve_lambda (w, par, sol, status)))
    return rc;
  solve_slip (par, sol);
  if ((rc = solve_density (w, par, sol, status)))
    return rc;
  wall_residuals (par, sol);
  return 0;
}

int
jr_fields_at (jr_workspace *w, const jr_solution *sol, double y,
              jr_fields *f, couette_status *status)
{
  const jr_params *p = &sol->par;
  double kl = sol->lambda / p->width, x = 0.5 * sol->lambda, X = kl * y,
         up = p->wall_u - sol->slip, ww, dw, ch = cosh (X), dh, rfac;
  int rc;

  if (!(fabs (y) <= 0.5 * p->width * (1 + 4 * DBL_EPSILON)))
    return couette_fail (status, COUETTE_EINVAL,
                         "jr: y = %g: allowed |y| <= L/2 = %g", y,
                         0.5 * p->width);
  f->y = y;
  ww = sol->amplitude * ch;
  dw = sol->amplitude * kl * sinh (X);
  f->T = ww * ww;
  f->dT = 2 * ww * dw;
  f->d2T = 2 * (dw * dw + kl * kl * ww * ww);
  /* u = U' sinh(X) / sinh(x); U'/sinh(x) = U' (x/sinh x) / x */
  f->u = up * sinh (X) / sinh (x);
  f->du = up * (2.0 / p->width) * xcsch (x) * ch;
  f->d2u = up * (2.0 / p->width) * xcsch (x) * kl * sinh (X);
  if ((rc = jr_nu_from_pressure (w, sol->nu_g_scale / (ch * ch), &f->nu,
                                 status)))
    return rc;
  /* d(nu^2 g0)/dy = -2 C kl sinh X / cosh^3 X */
  dh = -2.0 * sol->nu_g_scale * kl * sinh (X) / (ch * ch * ch);
  f->dnu = dh / (2 * f->nu * jr_g0 (f->nu)
                 + f->nu * f->nu * jr_dg0 (f->nu));
  rfac = 4.0 * p->mass / (M_PI * p->sigma * p->sigma);
  f->rho = rfac * f->nu;
  f->drho = rfac * f->dnu;
  return 0;
}
