/* couette: weighted straight-line fits (see fit.h). */
#include <config.h>
#include "stats/fit.h"

#include <math.h>
#include <stdlib.h>
#include <gsl/gsl_fit.h>

static int
check_points (const char *who, const double *x, const double *y,
              const double *err, size_t n, int positive,
              couette_status *status)
{
  if (n < 3)
    return couette_fail (status, COUETTE_EINVAL,
                         "%s: %zu points: allowed >= 3", who, n);
  for (size_t i = 0; i < n; i++)
    {
      if (!isfinite (x[i]) || !isfinite (y[i]) || !isfinite (err[i]))
        return couette_fail (status, COUETTE_EINVAL,
                             "%s: point %zu (%g, %g +- %g): allowed finite "
                             "numbers", who, i, x[i], y[i], err[i]);
      if (!(err[i] > 0.0))
        return couette_fail (status, COUETTE_EINVAL,
                             "%s: point %zu: error %g: allowed > 0", who, i,
                             err[i]);
      if (positive && !(y[i] > 0.0))
        return couette_fail (status, COUETTE_EINVAL,
                             "%s: point %zu: y = %g: allowed > 0 (a "
                             "logarithm)", who, i, y[i]);
    }
  return COUETTE_OK;
}

/* The fit of Y against X with weights W (1/err^2). */
static int
wfit (const char *who, const double *x, const double *y, const double *w,
      size_t n, stats_fit_result *r, couette_status *status)
{
  if (gsl_fit_wlinear (x, 1, w, 1, y, 1, n, &r->c0, &r->c1, &r->cov00,
                       &r->cov01, &r->cov11, &r->chi2))
    return couette_fail (status, COUETTE_ENUMERIC,
                         "%s: gsl_fit_wlinear failed (all x equal?)", who);
  r->dof = n - 2;
  r->birge = r->chi2 > (double) r->dof ? sqrt (r->chi2 / (double) r->dof) : 1.0;
  if (!isfinite (r->c1) || !isfinite (r->cov11))
    return couette_fail (status, COUETTE_ENUMERIC,
                         "%s: slope %g, variance %g: the x values do not "
                         "determine a slope", who, r->c1, r->cov11);
  return COUETTE_OK;
}

int
stats_fit_linear (const double *x, const double *y, const double *err,
                  size_t n, stats_fit_result *result, couette_status *status)
{
  const char *who = "stats_fit_linear";
  int rc = check_points (who, x, y, err, n, 0, status);
  if (rc)
    return rc;
  double *w = malloc (n * sizeof *w);
  if (!w)
    return couette_fail (status, COUETTE_ENOMEM, "%s: %zu points", who, n);
  for (size_t i = 0; i < n; i++)
    w[i] = 1.0 / (err[i] * err[i]);
  rc = wfit (who, x, y, w, n, result, status);
  free (w);
  return rc;
}

int
stats_fit_loglinear (const double *x, const double *y, const double *err,
                     size_t n, stats_fit_result *result,
                     couette_status *status)
{
  const char *who = "stats_fit_loglinear";
  int rc = check_points (who, x, y, err, n, 1, status);
  if (rc)
    return rc;
  double *w = malloc (2 * n * sizeof *w);
  if (!w)
    return couette_fail (status, COUETTE_ENOMEM, "%s: %zu points", who, n);
  double *ly = w + n;
  for (size_t i = 0; i < n; i++)
    {
      ly[i] = log (y[i]);
      w[i] = (y[i] / err[i]) * (y[i] / err[i]);
    }
  rc = wfit (who, x, ly, w, n, result, status);
  free (w);
  return rc;
}
