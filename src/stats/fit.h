/* couette: weighted straight-line fits (GSL gsl_fit_wlinear).
 *
 * stats_fit_linear: y = c0 + c1 x, each point weighted by 1/err^2; the
 *   covariance is that of the weights as they are (the errors are taken
 *   as known).  birge = max(1, sqrt(chi2 / dof)) is the factor by which
 *   the scatter says they are too small; a caller that does not trust its
 *   errors multiplies the parameter errors by it.
 * stats_fit_loglinear: ln y = c0 + c1 x, the fit of an exponential
 *   y = exp(c0) exp(c1 x); the error of ln y is err / y (first order, so
 *   the points should have y well above err: the bias of ln y is then
 *   -(err / y)^2 / 2).  Every y must be > 0.  */
#ifndef COUETTE_STATS_FIT_H
#define COUETTE_STATS_FIT_H

#include <stddef.h>
#include "status.h"

typedef struct
{
  double c0, c1;
  double cov00, cov01, cov11;
  double chi2;
  size_t dof;      /* n - 2 */
  double birge;
} stats_fit_result;

/* N >= 3 points, every err > 0, all finite. */
int stats_fit_linear (const double *x, const double *y, const double *err,
                      size_t n, stats_fit_result *result,
                      couette_status *status);
int stats_fit_loglinear (const double *x, const double *y, const double *err,
                         size_t n, stats_fit_result *result,
                         couette_status *status);

#endif
