/* couette: two estimates set side by side, in their errors.
 *
 * For X +- EX and Y +- EY, independent and Gaussian: the difference
 * d = X - Y, its error s = sqrt(EX^2 + EY^2), z = d / s, and the relative
 * difference r = 2 (X - Y) / (X + Y) with its linearly propagated error
 *   e_r = 4 sqrt(Y^2 EX^2 + X^2 EY^2) / (X + Y)^2.
 * An error 0 stands for a value known exactly (a theory, a fit evaluated
 * without its error).  The verdict of a comparison at threshold q is its
 * side: +1 when z > q, -1 when z < -q, 0 in between.  */
#ifndef COUETTE_STATS_COMPARE_H
#define COUETTE_STATS_COMPARE_H

#include "status.h"

typedef struct
{
  double diff;      /* X - Y */
  double err;       /* sqrt(EX^2 + EY^2) */
  double z;         /* diff / err */
  double rel;       /* 2 (X - Y) / (X + Y); nan when X + Y = 0 */
  double rel_err;
} stats_compare_result;

/* X, EX, Y, EY finite, EX, EY >= 0 (COUETTE_EINVAL otherwise); both
 * errors 0: COUETTE_ENUMERIC, z undefined (a difference without an error
 * is never "within errors"). */
int stats_compare (double x, double ex, double y, double ey,
                   stats_compare_result *result, couette_status *status);
/* +1, -1 or 0: Z beyond Q > 0 above, below, or within; 0 for a nan Z
 * too, so a caller that reads 0 as "agrees" must test isfinite (Z)
 * first. */
int stats_side (double z, double q);

#endif
