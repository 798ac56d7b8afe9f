/* couette: profiles across the channel (Fig. 3 of the paper).
 *
 * The channel -Ly/2 < y < Ly/2 is cut into n = round(Ly / w) stripes of
 * equal width Ly/n (w = observe.stripe_width; stripe 0 at the lower
 * wall).  A disk belongs to the stripe holding its centre.  Over all
 * samples, per stripe:
 *   density        number density: disks / (samples Lx width)
 *   area_fraction  density pi r^2
 *   u_x            <v_x> over the disks in the stripe
 *   T_x, T_y       m <(v_x - u_x)^2>, m <(v_y - u_y)^2>: the granular
 *                  temperature per direction (energy units, k_B = 1)
 *   T_rot          I <(omega - <omega>)^2> (only with spins)
 * Each with FIELD_err, the error by the blocking analysis of the
 * fine-block estimates, FIELD_err_tau, its correlation time in samples,
 * and FIELD_err_converged, 1 or 0 (blocks.h).
 * Result: granular_temperature, the mean of (T_x + T_y)/2 over the disks
 * (each stripe weighted by its disks), the temperature relative to the
 * local flow u_x(y), with its _err, _err_tau and _err_converged.  */
#ifndef COUETTE_OBSERVE_PROFILES_H
#define COUETTE_OBSERVE_PROFILES_H

#include <stddef.h>
#include "status.h"
#include "observe/blocks.h"

typedef struct observe_profiles observe_profiles;

observe_profiles *observe_profiles_alloc (double lx, double ly, double width,
                          observe_block_layout layout, couette_status *status);
size_t observe_profiles_stripes (const observe_profiles *p);
/* The rest through observe_profiles_type (observe/type.h): sample
 * (SAMPLE counts the samples of the whole measurement from 0), write
 * (the datasets y, density, area_fraction, u_x, T_x, T_y, T_rot and
 * their *_err, *_err_tau, *_err_converged into GROUP), results (the
 * result above as attributes of RESULTS), save, load, merge, free. */

#endif
