/* couette: jackknife over independent runs (see jackknife.h). */
#include <config.h>
#include "stats/jackknife.h"

#include <math.h>

int
stats_jackknife (size_t n, stats_estimator estimate, void *data,
                 stats_jackknife_result *result, couette_status *status)
{
  if (n < 2)
    return couette_fail (status, COUETTE_EINVAL,
                         "stats_jackknife: %zu runs: allowed >= 2", n);
  int rc = estimate (STATS_JACKKNIFE_ALL, data, &result->value, status);
  if (rc)
    return rc;
  /* Welford's running mean and sum of squares of the leave-one-out
   * values */
  double mean = 0.0, m2 = 0.0;
  for (size_t i = 0; i < n; i++)
    {
      double v;
      rc = estimate (i, data, &v, status);
      if (rc)
        {
          couette_context (status, "leaving out run %zu: ", i);
          return rc;
        }
      double d = v - mean;
      mean += d / (double) (i + 1);
      m2 += d * (v - mean);
    }
  result->err = sqrt ((double) (n - 1) / (double) n * m2);
  result->unbiased = (double) n * result->value - (double) (n - 1) * mean;
  return COUETTE_OK;
}
