/* edmd: collision-time predictions.
 *
 * Pair of disks separated by (dx, dy) = r_j - r_i with relative velocity
 * (dvx, dvy) = v_j - v_i: the earliest t >= 0 with |dr + dv t| = sigma.
 * The root is taken in the form c / (-b + sqrt(b^2 - v^2 c)), which keeps
 * its precision for grazing and near-touching pairs.  Overlaps from
 * round-off are handled here: an approaching overlapping pair collides at
 * once (t = 0); a receding one, touching or overlapping, never.  */
#ifndef COUETTE_EDMD_PREDICT_H
#define COUETTE_EDMD_PREDICT_H

#include <math.h>

static inline double
edmd_predict_pair (double dx, double dy, double dvx, double dvy, double sigma2)
{
  double b = dx * dvx + dy * dvy;
  if (b >= 0)
    return INFINITY;
  double c = dx * dx + dy * dy - sigma2;
  if (c <= 0)
    return 0;
  double v2 = dvx * dvx + dvy * dvy;
  double disc = b * b - v2 * c;
  if (disc <= 0)
    return INFINITY;
  return c / (sqrt (disc) - b);
}

#endif
