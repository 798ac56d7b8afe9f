/* couette: a channel's run summed up from its profiles (see channel.h). */
#include <config.h>
#include <math.h>
#include "stats/channel.h"

/* Half the width of the centre the summary averages over. */
static const double CENTRE = 1.5;
/* Where the centre's shear rate is taken: the stripes nearest +-3. */
static const double SHEAR_AT = 3.0;

/* The stripe whose centre is nearest AT (the first of equals). */
static size_t
nearest (const double *y, size_t n, double at)
{
  size_t best = 0;
  for (size_t i = 1; i < n; i++)
    if (fabs (y[i] - at) < fabs (y[best] - at))
      best = i;
  return best;
}

int
stats_channel (const double *y, const double *u, const double *T_x,
               const double *T_y, const double *T_rot, const double *nu,
               const double *P_yy, size_t n, const double wall_P_xy[2],
               const double wall_P_yy[2], double h, double U,
               stats_channel_result *r, couette_status *status)
{
  if (n < 2 || !(h > 0) || !isfinite (h) || !isfinite (U))
    return couette_fail (status, COUETTE_EINVAL,
                         "channel: %zu stripes, L/2 = %g, U = %g: allowed at least "
                         "2 stripes, L/2 > 0 and a finite U", n, h, U);
  for (size_t i = 0; i < n; i++)
    if (!isfinite (y[i]) || !isfinite (u[i]) || !isfinite (T_x[i])
        || !isfinite (T_y[i]) || !isfinite (nu[i]) || !isfinite (P_yy[i])
        || (T_rot && !isfinite (T_rot[i])) || (i && !(y[i] > y[i - 1])))
      return couette_fail (status, COUETTE_EINVAL, "channel: stripe %zu (y = %g): "
                           "allowed finite values and increasing y", i, y[i]);
  double tc = 0, rc = 0, nc = 0, pb = 0;
  size_t k = 0, kb = 0;
  for (size_t i = 0; i < n; i++)
    {
      if (fabs (y[i]) < CENTRE)
        {
          tc += 0.5 * (T_x[i] + T_y[i]);
          rc += T_rot ? T_rot[i] : 0.0;
          nc += nu[i];
          k++;
        }
      if (fabs (y[i]) < h / 2)
        {
          pb += P_yy[i];
          kb++;
        }
    }
  if (!k || !kb)
    return couette_fail (status, COUETTE_EINVAL, "channel: no stripe within "
                         "|y| < %g or |y| < L/4 = %g", CENTRE, h / 2);
  size_t a = nearest (y, n, SHEAR_AT), b = nearest (y, n, -SHEAR_AT);
  double up = u[n - 1] + (u[n - 1] - u[n - 2]) / (y[n - 1] - y[n - 2]) * (h - y[n - 1]);
  double lo = u[0] + (u[0] - u[1]) / (y[0] - y[1]) * (-h - y[0]);
  r->T_center = tc / (double) k;
  r->T_rot_over_T = T_rot ? rc / tc : NAN;
  r->nu_center = nc / (double) k;
  r->shear_rate_center = a != b ? (u[a] - u[b]) / (y[a] - y[b]) : NAN;
  r->slip = ((U - up) + (lo + U)) / 2;
  r->P_yy_wall = (wall_P_yy[0] + wall_P_yy[1]) / 2;
  r->S_over_N = -(wall_P_xy[0] + wall_P_xy[1]) / 2 / r->P_yy_wall;
  r->P_yy_bulk = pb / (double) kb;
  r->P_xy_lower = wall_P_xy[0];
  r->P_xy_upper = wall_P_xy[1];
  return COUETTE_OK;
}
