/* couette: a profile stripe by stripe against a theory (see profile.h). */
#include <config.h>
#include <math.h>
#include "stats/profile.h"

int
stats_profile (const double *y, const double *md, size_t S, size_t R,
               const double *theory, double q, double bulk,
               stats_stripe *out, stats_profile_summary *sum,
               couette_status *status)
{
  if (S < 1 || R < 2 || !(q > 0) || !isfinite (q) || !(bulk >= 0))
    return couette_fail (status, COUETTE_EINVAL,
                         "profile: %zu stripes, %zu runs, q = %g, bulk = %g: "
                         "allowed at least 1 stripe, 2 runs, q > 0 and "
                         "bulk >= 0", S, R, q, bulk);
  for (size_t i = 0; i < S; i++)
    {
      if (!isfinite (y[i]) || (i && !(y[i] > y[i - 1])))
        return couette_fail (status, COUETTE_EINVAL, "profile: stripe %zu "
                             "(y = %g): allowed finite, increasing y", i, y[i]);
      for (size_t r = 0; r < R; r++)
        if (!isfinite (md[r * S + i]))
          return couette_fail (status, COUETTE_EINVAL, "profile: run %zu, "
                               "stripe %zu (y = %g): %g, allowed a finite "
                               "value", r, i, y[i], md[r * S + i]);
    }
  double z2 = 0;
  sum->compared = sum->beyond = sum->worst = 0;
  sum->max_abs_z = sum->max_abs_rel = sum->bulk_max_abs_z = NAN;
  for (size_t i = 0; i < S; i++)
    {
      double m = 0, v = 0;
      for (size_t r = 0; r < R; r++)
        m += md[r * S + i];
      m /= (double) R;
      for (size_t r = 0; r < R; r++)
        v += (md[r * S + i] - m) * (md[r * S + i] - m);
      stats_stripe *s = out + i;
      s->mean = m;
      s->err = sqrt (v / (double) (R - 1) / (double) R);
      s->theory = theory[i];
      s->z = s->err > 0 ? (theory[i] - m) / s->err : NAN;
      s->rel = m != 0 ? theory[i] / m - 1 : NAN;
      if (!isfinite (s->z))
        continue;
      double az = fabs (s->z);
      if (!sum->compared || az > sum->max_abs_z)
        {
          sum->max_abs_z = az;
          sum->worst = i;
        }
      if (fabs (y[i]) <= bulk && !(az <= sum->bulk_max_abs_z))
        sum->bulk_max_abs_z = az;
      if (isfinite (s->rel) && !(fabs (s->rel) <= sum->max_abs_rel))
        sum->max_abs_rel = fabs (s->rel);
      sum->beyond += az > q;
      z2 += s->z * s->z;
      sum->compared++;
    }
  sum->rms_z = sum->compared ? sqrt (z2 / (double) sum->compared) : NAN;
  return COUETTE_OK;
}
