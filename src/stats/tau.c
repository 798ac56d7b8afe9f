/* couette: integrated autocorrelation time (see tau.h). */
#include <config.h>
#include "stats/tau.h"

#include <math.h>
#include "stats/mean.h"

int
stats_tau (const double *x, size_t n, stats_tau_result *result,
           couette_status *status)
{
  if (n < 2 * STATS_TAU_MAX_FRACTION)
    return couette_fail (status, COUETTE_EINVAL,
                         "stats_tau: %zu values: allowed >= %d", n,
                         2 * STATS_TAU_MAX_FRACTION);
  double mu = 0.0;
  int rc = stats_mean_finite ("stats_tau", x, n, &mu, status);
  if (rc)
    return rc;
  double c0 = 0.0;
  for (size_t i = 0; i < n; i++)
    c0 += (x[i] - mu) * (x[i] - mu);
  if (!(c0 > 0.0))
    return couette_fail (status, COUETTE_EINVAL,
                         "stats_tau: all %zu values equal %g: no "
                         "correlation time", n, x[0]);

  size_t wmax = n / STATS_TAU_MAX_FRACTION;
  double tau = 0.5;
  result->converged = 0;
  size_t w;
  for (w = 1; w <= wmax; w++)
    {
      double c = 0.0;
      for (size_t i = 0; i + w < n; i++)
        c += (x[i] - mu) * (x[i + w] - mu);
      /* normalised with the lag-0 denominator n (the standard estimator:
       * its covariance matrix is positive definite) */
      tau += c / c0;
      if ((double) w >= STATS_TAU_C * tau)
        {
          result->converged = 1;
          break;
        }
    }
  if (w > wmax)
    w = wmax;
  result->tau = tau;
  result->window = w;
  result->tau_err = tau * sqrt (2.0 * (2.0 * (double) w + 1.0) / (double) n);
  return COUETTE_OK;
}
