/* couette: Clopper-Pearson bounds (see binomial.h). */
#include <config.h>
#include "stats/binomial.h"

#include <math.h>
#include <gsl/gsl_cdf.h>

/* The one-sided bound at confidence 1 - ALPHA: the ALPHA quantile of
 * Beta(k, n - k + 1) below, the 1 - ALPHA quantile of Beta(k + 1, n - k)
 * above; 0 and 1 where no success or no failure leaves room. */
static int
bound (const char *who, unsigned k, unsigned n, double alpha, int upper,
       double *p, couette_status *status)
{
  if (n < 1 || k > n)
    return couette_fail (status, COUETTE_EINVAL,
                         "%s: %u of %u: allowed 0 <= K <= N, N >= 1", who, k,
                         n);
  if (!(alpha > 0.0 && alpha < 0.5))
    return couette_fail (status, COUETTE_EINVAL,
                         "%s: alpha = %g: allowed 0 < alpha < 1/2", who,
                         alpha);
  if (upper)
    *p = k == n ? 1.0 : gsl_cdf_beta_Pinv (1.0 - alpha, k + 1.0, n - k);
  else
    *p = k == 0 ? 0.0 : gsl_cdf_beta_Pinv (alpha, k, n - k + 1.0);
  return COUETTE_OK;
}

int
stats_binomial_lower (unsigned k, unsigned n, double alpha, double *p,
                      couette_status *status)
{
  return bound ("stats_binomial_lower", k, n, alpha, 0, p, status);
}

int
stats_binomial_upper (unsigned k, unsigned n, double alpha, double *p,
                      couette_status *status)
{
  return bound ("stats_binomial_upper", k, n, alpha, 1, p, status);
}

int
stats_binomial_cdf (unsigned k, unsigned n, double p, double *cdf,
                    couette_status *status)
{
  if (n < 1 || k > n || !(p >= 0.0 && p <= 1.0))
    return couette_fail (status, COUETTE_EINVAL,
                         "stats_binomial_cdf: %u of %u at p = %g: allowed "
                         "0 <= K <= N, N >= 1, 0 <= p <= 1", k, n, p);
  *cdf = gsl_cdf_binomial_P (k, p, n);
  return COUETTE_OK;
}
