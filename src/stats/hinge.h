/* couette: the two-segment ("hinge") fit and a profile-likelihood
 * interval for its knee.
 *
 * Model (side STATS_HINGE_BELOW): y = a + s max(0, k - x), a plateau a
 * above the knee k and a straight line of slope -s below it (s > 0: y
 * rises as x falls below k).  Side STATS_HINGE_ABOVE: y = a - s max(0,
 * x - k), a plateau below k and a fall of slope -s above it.  Points are
 * weighted by 1/err^2.
 *
 * For each knee k on the grid min(x) + j STEP up to max(x) that leaves at
 * least two points strictly on each side, the model is linear in (a, s)
 * and gsl_fit_wlinear gives its chi^2(k); the knee is the grid point of
 * least chi^2, and its interval the grid points with chi^2(k) <=
 * chi^2_min + scale, scale = max(1, chi^2_min / dof), dof = n - 3 (the
 * 68 % profile-likelihood interval of one parameter, widened by the
 * Birge factor when the scatter says the errors are too small).  The
 * errors of a and s are those at the best knee, times sqrt(scale).  */
#ifndef COUETTE_STATS_HINGE_H
#define COUETTE_STATS_HINGE_H

#include <stddef.h>
#include "status.h"

typedef enum { STATS_HINGE_BELOW, STATS_HINGE_ABOVE } stats_hinge_side;

typedef struct
{
  size_t nmax;
  double *arg;   /* max(0, k - x) or -max(0, x - k) of each point */
  double *w;     /* 1/err^2 */
} stats_hinge_workspace;

typedef struct
{
  double knee, knee_lo, knee_hi;  /* best grid knee and its interval */
  int bounded;     /* 1: the interval ends inside the grid on both sides */
  double plateau, plateau_err;
  double slope, slope_err;        /* s */
  double chi2;
  size_t dof;
} stats_hinge_result;

stats_hinge_workspace *stats_hinge_alloc (size_t nmax, couette_status *status);
void stats_hinge_free (stats_hinge_workspace *w);
/* N >= 5 points (two each side and one more for the knee), err > 0, all
 * finite, STEP > 0.  COUETTE_ENUMERIC when no grid knee has two points
 * on each side. */
int stats_hinge (const double *x, const double *y, const double *err,
                 size_t n, stats_hinge_side side, double step,
                 stats_hinge_workspace *w, stats_hinge_result *result,
                 couette_status *status);

#endif
