/* couette: global analysis along e_n (see global_scan.h). */
#include <config.h>
#include "kinetic/global_scan.h"

#include <math.h>

/* the bisection's end, in log(1 - e_n): near the crossing the mode's
   |lambda| falls below the neutral filter of global.h (1e-7 of the rate
   scale), which limits the location to about that */
#define GLOBAL_SCAN_TOL 1e-8

int
global_least_stable (const steady_problem *p, size_t points, double kx,
                     global_mode *mode, couette_status *status)
{
  steady_workspace *sw = steady_alloc (points, status);
  steady_state *s = steady_state_alloc (points, status);
  global_workspace *gw = global_alloc (points, status);
  global_spectrum sp = { 0 };
  int rc = !sw || !s || !gw ? status->code : 0;
  if (!rc && !(rc = steady_find (sw, p, s, status))
      && !(rc = global_solve (gw, p, s, kx, 0, &sp, status)))
    {
      if (sp.count && !sp.spurious_less_stable)
        *mode = sp.modes[0];
      else
        rc = couette_fail (status, COUETTE_ENUMERIC,
                           "global: e_n = %g, kx = %g: the least stable mode "
                           "is not resolved on %zu points (%zu converged, "
                           "%zu unconverged ones less stable)", p->model.e_n,
                           kx, points, sp.count, sp.spurious_less_stable);
    }
  global_spectrum_free (&sp);
  global_free (gw);
  steady_state_free (s);
  steady_free (sw);
  return rc;
}

/* Re lambda at log(1 - e_n) = q */
static int
re_at (const steady_problem *p0, size_t points, double kx, double q,
       double *re, global_mode *mode, couette_status *status)
{
  steady_problem p = *p0;
  int rc;
  hydro_model_set_e_n (&p.model, -expm1 (q));
  if ((rc = global_least_stable (&p, points, kx, mode, status)))
    return rc;
  *re = creal (mode->eigenvalue);
  return 0;
}

int
global_critical_en (const steady_problem *p, size_t points, double kx,
                    double e_lo, double e_hi, double *e_c, int *found,
                    double *e_scanned, global_mode *mode,
                    couette_status *status)
{
  const double q_hi = log1p (-e_hi), q_lo = log1p (-e_lo);
  double qa = q_hi, qb, fa, fb, q, f = 0;
  global_mode ma, mb, mq;
  int i, rc;
  *found = 0;
  if (!(e_lo > 0 && e_lo < e_hi && e_hi < 1))
    return couette_fail (status, COUETTE_EINVAL,
                         "global: e_n range [%g, %g]: allowed 0 < lo < hi "
                         "< 1", e_lo, e_hi);
  if ((rc = re_at (p, points, kx, qa, &fa, &ma, status)))
    return rc;
  *e_scanned = e_hi;
  /* scan down from e_hi for the first sign change */
  for (i = 1; i <= GLOBAL_SCAN_STEPS; i++)
    {
      q = q_hi + (q_lo - q_hi) * i / GLOBAL_SCAN_STEPS;
      if ((rc = re_at (p, points, kx, q, &fb, &mb, status)))
        {
          if (rc != COUETTE_ENUMERIC)
            return rc;
          couette_status_clear (status);
          *mode = ma;
          return 0;
        }
      *e_scanned = -expm1 (q);
      if ((fa > 0) != (fb > 0))
        break;
      qa = q;
      fa = fb;
      ma = mb;
    }
  if (i > GLOBAL_SCAN_STEPS)
    {
      *mode = ma;
      return 0;
    }
  qb = q;
  *mode = mb;      /* a scan point past the crossing, clear of it */
  while (qb - qa > GLOBAL_SCAN_TOL)
    {
      q = 0.5 * (qa + qb);
      /* at a steady bifurcation the Jacobian is singular and the check
         grid's Newton may fail right next to it: the bracket is then as
         good as the states allow */
      if ((rc = re_at (p, points, kx, q, &f, &mq, status)))
        {
          if (rc != COUETTE_ENUMERIC)
            return rc;
          couette_status_clear (status);
          break;
        }
      if ((f > 0) == (fa > 0))
        qa = q;
      else
        qb = q;
    }
  *found = 1;
  *e_c = -expm1 (0.5 * (qa + qb));
  return 0;
}
