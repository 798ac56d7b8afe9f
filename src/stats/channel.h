/* couette: a sheared channel's run summed up from its stripe profiles,
 * as the theories state their steady states (reproduce/theory-md).
 *
 * The N stripes have centres Y (increasing, the channel's centre at 0),
 * mean velocity U_X, temperatures T_X and T_Y (T = (T_X + T_Y) / 2), the
 * rotational temperature T_ROT (NULL for smooth disks), area fraction NU
 * and normal stress P_YY; the walls' stresses on the gas are WALL_P_XY
 * and WALL_P_YY (lower, upper).  With L/2 = HALF_WIDTH and wall speed U:
 *   T_center, nu_center   means over the stripes with |y| < 1.5 (sigma
 *                         3/4 each side: the centre of the paper's cell)
 *   T_rot_over_T          sum of T_rot over sum of T there (nan: smooth)
 *   shear_rate_center     (u(y_a) - u(y_b)) / (y_a - y_b), y_a and y_b the
 *                         stripe centres nearest +3 and -3
 *   slip                  the mean over both walls of U minus the speed of
 *                         the gas at y = +-L/2, extrapolated linearly
 *                         from the two outermost stripes
 *   P_yy_wall, S_over_N   the walls' mean normal stress and -P_xy / P_yy
 *   P_yy_bulk             the mean stripe P_yy over |y| < L/4
 *   P_xy_lower, _upper    each wall's shear stress.  */
#ifndef COUETTE_STATS_CHANNEL_H
#define COUETTE_STATS_CHANNEL_H

#include <stddef.h>
#include "status.h"

typedef struct
{
  double T_center, T_rot_over_T, shear_rate_center, slip, P_yy_wall, S_over_N,
    P_yy_bulk, P_xy_lower, P_xy_upper, nu_center;
} stats_channel_result;

/* N >= 2 stripes, some within the centre and the bulk, all finite;
 * COUETTE_EINVAL otherwise. */
int stats_channel (const double *y, const double *u_x, const double *T_x,
                   const double *T_y, const double *T_rot, const double *nu,
                   const double *P_yy, size_t n, const double wall_P_xy[2],
                   const double wall_P_yy[2], double half_width, double U,
                   stats_channel_result *result, couette_status *status);

#endif
