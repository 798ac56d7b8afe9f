/* couette: eigenvalue scans on a JR state (see scan.h). */
#include <config.h>
#include "kinetic/scan.h"

#include <float.h>
#include <math.h>
#include <gsl/gsl_errno.h>
#include <gsl/gsl_min.h>
#include <gsl/gsl_roots.h>
#include "kinetic/eigen.h"

#define SCAN_MAX_ITER 200

int
scan_base_init (jr_workspace *w, const jr_params *par, double y,
                scan_base *b, couette_status *status)
{
  jr_solution sol;
  int rc;
  b->par = *par;
  stability_model (par, &b->model);
  if (b->model.law == &constitutive_dense && par->contact == WALL_CONTACT_PAPER)
    {
      if ((rc = jr_solve (w, par, &sol, status)))
        return rc;
      return jr_fields_at (w, &sol, y, &b->base, status);
    }
  {
    steady_problem p;
    steady_workspace *sw = steady_alloc (SCAN_STEADY_POINTS, status);
    steady_state *s = steady_state_alloc (SCAN_STEADY_POINTS, status);
    steady_problem_from_jr (par, b->model.law, &p);
    rc = !sw || !s ? COUETTE_ENOMEM : steady_find (sw, &p, s, status);
    if (!rc)
      rc = steady_fields_at (sw, &p, s, y, &b->base, status);
    steady_state_free (s);
    steady_free (sw);
    return rc;
  }
}

int
scan_eigenvalues (const scan_base *b, double kx, double ky,
                  double complex ev[STABILITY_N], couette_status *status)
{
  double complex a[STABILITY_N * STABILITY_N];
  stability_matrix (&b->model, &b->base, kx, ky, a);
  return eigen_values (STABILITY_N, a, ev, status);
}

/* The least stable eigenvalue of the base B for the GSL callbacks: along
 * the direction (c, s) as a function of |k|, or at |k| = kabs as a function
 * of the angle.  A failed eigen solve sets FAILED (STATUS says why) and
 * gives NaN. */
typedef struct
{
  const scan_base *b;
  double c, s, kabs;
  int failed;
  couette_status *status;
} least_ctx;

static double
least_stable_at (least_ctx *x, double kx, double ky)
{
  double complex ev[STABILITY_N];
  if (scan_eigenvalues (x->b, kx, ky, ev, x->status))
    {
      x->failed = 1;
      return GSL_NAN;
    }
  return creal (ev[0]);
}

static double
least_stable (double k, void *p)
{
  least_ctx *d = p;
  return least_stable_at (d, k * d->c, k * d->s);
}

static double
least_stable_at_angle (double alpha, void *p)
{
  least_ctx *a = p;
  return least_stable_at (a, a->kabs * cos (alpha), a->kabs * sin (alpha));
}

/* Brent to full precision on a bracket of F */
static int
root (gsl_function *f, double lo, double hi, double *x, const char *what,
      couette_status *status)
{
  gsl_root_fsolver *s = gsl_root_fsolver_alloc (gsl_root_fsolver_brent);
  int it, rc = GSL_CONTINUE;
  if (!s)
    return couette_fail (status, COUETTE_ENOMEM, "scan: out of memory");
  if (gsl_root_fsolver_set (s, f, lo, hi) != GSL_SUCCESS)
    {
      gsl_root_fsolver_free (s);
      return couette_fail (status, COUETTE_ENUMERIC,
                           "scan: %s: no sign change in [%g, %g]", what, lo,
                           hi);
    }
  for (it = 0; it < SCAN_MAX_ITER && rc == GSL_CONTINUE; it++)
    {
      if (gsl_root_fsolver_iterate (s) != GSL_SUCCESS)
        break;
      rc = gsl_root_test_interval (gsl_root_fsolver_x_lower (s),
                                   gsl_root_fsolver_x_upper (s), 0,
                                   1e-13);
    }
  *x = gsl_root_fsolver_root (s);
  gsl_root_fsolver_free (s);
  if (rc != GSL_SUCCESS)
    return couette_fail (status, COUETTE_ENUMERIC,
                         "scan: %s: no convergence", what);
  return 0;
}

int
scan_upper_zero (const scan_base *b, double alpha, double *k0,
                 couette_status *status)
{
  const jr_params *p = &b->par;
  double klo = SCAN_KMIN_PI * M_PI / p->width, khi = M_PI / p->sigma,
         ratio = pow (khi / klo, 1.0 / (SCAN_GRID - 1)), k, kprev, f;
  least_ctx d = { .b = b, .c = cos (alpha), .s = sin (alpha),
                  .status = status };
  gsl_function fn = { least_stable, &d };
  int i;

  kprev = khi;
  f = least_stable (khi, &d);
  if (d.failed)
    return status->code;
  if (f < 0)
    return couette_fail (status, COUETTE_ENUMERIC,
                         "scan: unstable up to |k| = pi/sigma = %g: no upper "
                         "zero in the hydrodynamic range", khi);
  for (i = SCAN_GRID - 2; i >= 0; i--)
    {
      k = klo * pow (ratio, i);
      f = least_stable (k, &d);
      if (d.failed)
        return status->code;
      if (f < 0)
        return root (&fn, k, kprev, k0, "upper zero", status);
      kprev = k;
    }
  *k0 = 0;
  return 0;
}

int
scan_most_unstable_angle (const scan_base *b, double kabs, double *alpha,
                          double *re_min, couette_status *status)
{
  least_ctx a = { .b = b, .kabs = kabs, .status = status };
  gsl_function fn = { least_stable_at_angle, &a };
  gsl_min_fminimizer *m;
  const int grid = 72;
  double best = GSL_POSINF, at = 0, f, lo, hi;
  int i, it, rc = GSL_CONTINUE;

  /* grid first: the minimiser needs a bracket around the minimum */
  for (i = 0; i < grid; i++)
    {
      double t = M_PI * i / grid;
      f = least_stable_at_angle (t, &a);
      if (a.failed)
        return status->code;
      if (f < best)
        {
          best = f;
          at = t;
        }
    }
  lo = at - M_PI / grid;
  hi = at + M_PI / grid;
  if (!(least_stable_at_angle (lo, &a) > best
        && least_stable_at_angle (hi, &a) > best))
    {
      *alpha = at;   /* flat to round-off: the grid point is the answer */
      *re_min = best;
      return a.failed ? status->code : 0;
    }
  if (!(m = gsl_min_fminimizer_alloc (gsl_min_fminimizer_brent)))
    return couette_fail (status, COUETTE_ENOMEM, "scan: out of memory");
  gsl_min_fminimizer_set (m, &fn, at, lo, hi);
  for (it = 0; it < SCAN_MAX_ITER && rc == GSL_CONTINUE; it++)
    {
      if (gsl_min_fminimizer_iterate (m) != GSL_SUCCESS)
        break;
      rc = gsl_min_test_interval (gsl_min_fminimizer_x_lower (m),
                                  gsl_min_fminimizer_x_upper (m), 1e-7, 0);
    }
  *alpha = gsl_min_fminimizer_x_minimum (m);
  *re_min = gsl_min_fminimizer_f_minimum (m);
  gsl_min_fminimizer_free (m);
  if (a.failed)
    return status->code;
  if (rc != GSL_SUCCESS)
    return couette_fail (status, COUETTE_ENUMERIC,
                         "scan: most unstable angle: no convergence");
  return 0;
}

typedef struct
{
  jr_workspace *w;
  jr_params par;
  double y, alpha, k_target;
  int failed;
  couette_status *status;
} crit_ctx;

/* upper zero minus target as a function of log(1 - e_n) */
static double
zero_minus_target (double logq, void *p)
{
  crit_ctx *c = p;
  scan_base b;
  double k0;
  c->par.e_n = 1.0 - exp (logq);
  if (scan_base_init (c->w, &c->par, c->y, &b, c->status)
      || scan_upper_zero (&b, c->alpha, &k0, c->status))
    {
      c->failed = 1;
      return GSL_NAN;
    }
  return k0 - c->k_target;
}

int
scan_critical_en (jr_workspace *w, const jr_params *par, double y,
                  double alpha, double k_target, double e_lo, double e_hi,
                  double *e_c, couette_status *status)
{
  crit_ctx c = { w, *par, y, alpha, k_target, 0, status };
  gsl_function fn = { zero_minus_target, &c };
  double lo = log (1.0 - e_hi), hi = log (1.0 - e_lo), flo, fhi, x;
  int rc;

  if (!(e_lo > 0 && e_lo < e_hi && e_hi < 1))
    return couette_fail (status, COUETTE_EINVAL,
                         "scan: e_n range [%g, %g]: allowed 0 < lo < hi < 1",
                         e_lo, e_hi);
  flo = zero_minus_target (lo, &c);
  fhi = zero_minus_target (hi, &c);
  if (c.failed)
    return status->code;
  if (flo * fhi > 0)
    return couette_fail (status, COUETTE_ENUMERIC,
                         "scan: the upper zero is %g at e_n = %g and %g at "
                         "e_n = %g: it does not cross |k| = %g in between",
                         flo + k_target, e_hi, fhi + k_target, e_lo,
                         k_target);
  rc = root (&fn, lo, hi, &x, "critical e_n", status);
  if (c.failed)
    return status->code;
  if (rc)
    return rc;
  *e_c = 1.0 - exp (x);
  return 0;
}
