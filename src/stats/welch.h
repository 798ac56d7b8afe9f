/* couette: Welch's test of two means whose errors come from the scatter
 * of NX and NY independent seeds.
 *
 * With d = x - y and s = sqrt(ex^2 + ey^2), t = d / s is close to
 * Student's t with the Welch-Satterthwaite degrees of freedom
 *   dof = s^4 / (ex^4 / (NX - 1) + ey^4 / (NY - 1))
 * (B. L. Welch, Biometrika 34, 28 (1947)), not a whole number, between
 * min(NX, NY) - 1 and NX + NY - 2.  p is the two-sided tail P(|T| > |t|)
 * of that distribution (gsl_cdf_tdist_Q, which takes any dof > 0).
 * An error EX = 0 stands for a known value (a reference without
 * scatter): its term drops out of dof.  */
#ifndef COUETTE_STATS_WELCH_H
#define COUETTE_STATS_WELCH_H

#include <stddef.h>
#include "status.h"

typedef struct
{
  double diff;     /* x - y */
  double err;      /* s */
  double t;        /* diff / err */
  double dof;
  double p;        /* two-sided */
} stats_welch_result;

/* NX, NY >= 2; EX, EY >= 0, not both 0; all finite. */
int stats_welch (double x, double ex, size_t nx, double y, double ey,
                 size_t ny, stats_welch_result *result,
                 couette_status *status);
/* The two-sided quantile q of Student's t with DOF > 0 degrees of
 * freedom at level 0 < ALPHA < 1: P(|T| > q) = ALPHA. */
int stats_student_quantile (double dof, double alpha, double *q,
                            couette_status *status);

#endif
