/* couette: Welch's test (see welch.h). */
#include <config.h>
#include "stats/welch.h"

#include <gsl/gsl_cdf.h>
#include <math.h>

int
stats_welch (double x, double ex, size_t nx, double y, double ey, size_t ny,
             stats_welch_result *r, couette_status *status)
{
  if (!isfinite (x) || !isfinite (y) || !isfinite (ex) || !isfinite (ey))
    return couette_fail (status, COUETTE_EINVAL,
                         "stats_welch: %g +- %g against %g +- %g: allowed "
                         "finite numbers", x, ex, y, ey);
  if (nx < 2 || ny < 2)
    return couette_fail (status, COUETTE_EINVAL,
                         "stats_welch: %zu and %zu seeds: allowed >= 2 each",
                         nx, ny);
  if (ex < 0.0 || ey < 0.0 || (ex == 0.0 && ey == 0.0))
    return couette_fail (status, COUETTE_EINVAL,
                         "stats_welch: errors %g and %g: allowed >= 0, not "
                         "both 0", ex, ey);
  double a2 = ex * ex, b2 = ey * ey, s2 = a2 + b2;
  r->diff = x - y;
  r->err = sqrt (s2);
  r->t = r->diff / r->err;
  r->dof = s2 * s2 / (a2 * a2 / (double) (nx - 1) + b2 * b2 / (double) (ny - 1));
  r->p = 2.0 * gsl_cdf_tdist_Q (fabs (r->t), r->dof);
  return COUETTE_OK;
}

int
stats_student_quantile (double dof, double alpha, double *q,
                        couette_status *status)
{
  if (!(dof > 0.0) || !isfinite (dof))
    return couette_fail (status, COUETTE_EINVAL,
                         "stats_student_quantile: dof = %g: allowed > 0", dof);
  if (!(alpha > 0.0 && alpha < 1.0))
    return couette_fail (status, COUETTE_EINVAL,
                         "stats_student_quantile: alpha = %g: allowed 0 < "
                         "alpha < 1", alpha);
  *q = gsl_cdf_tdist_Qinv (alpha / 2.0, dof);
  return COUETTE_OK;
}
