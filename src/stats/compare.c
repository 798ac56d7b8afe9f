/* couette: two estimates side by side (see compare.h). */
#include <config.h>
#include <math.h>
#include "stats/compare.h"

int
stats_compare (double x, double ex, double y, double ey,
               stats_compare_result *r, couette_status *status)
{
  if (!isfinite (x) || !isfinite (ex) || !isfinite (y) || !isfinite (ey)
      || ex < 0.0 || ey < 0.0)
    return couette_fail (status, COUETTE_EINVAL,
                         "compare: %g +- %g against %g +- %g: allowed finite "
                         "values and errors >= 0", x, ex, y, ey);
  r->diff = x - y;
  r->err = hypot (ex, ey);
  double sum = x + y;
  r->rel = sum != 0.0 ? 2.0 * r->diff / sum : NAN;
  r->rel_err = sum != 0.0 ? 4.0 * hypot (y * ex, x * ey) / (sum * sum) : NAN;
  if (r->err == 0.0)
    {
      r->z = NAN;
      return couette_fail (status, COUETTE_ENUMERIC,
                           "compare: both errors are 0: no difference in "
                           "errors");
    }
  r->z = r->diff / r->err;
  return COUETTE_OK;
}

int
stats_side (double z, double q)
{
  return z > q ? 1 : z < -q ? -1 : 0;
}
