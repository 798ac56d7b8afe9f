/* couette: the mean of values that must all be finite, the first step of
 * blocking and tau_int; a NaN or infinity is named by its index. */
#ifndef COUETTE_STATS_MEAN_H
#define COUETTE_STATS_MEAN_H

#include <math.h>
#include <stddef.h>
#include "status.h"

/* The mean of X[0..N-1] into *MEAN, summed in order; COUETTE_EINVAL,
 * naming WHO and the first value that is not finite, otherwise. */
static inline int
stats_mean_finite (const char *who, const double *x, size_t n, double *mean,
                   couette_status *status)
{
  double sum = 0.0;
  for (size_t i = 0; i < n; i++)
    {
      if (!isfinite (x[i]))
        return couette_fail (status, COUETTE_EINVAL,
                             "%s: value %zu is %g: allowed a finite number",
                             who, i, x[i]);
      sum += x[i];
    }
  *mean = sum / (double) n;
  return COUETTE_OK;
}

#endif
