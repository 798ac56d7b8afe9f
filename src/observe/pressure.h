/* couette: pressure tensor, temperature and collision rate.
 *
 * P_ab = (1/A) < sum_i m c_ia c_ib >  +  (1/(A t)) sum_coll r_ij,a J_ij,b
 * (a, b = x, y): the kinetic part from the sampled frames, with c = v - V
 * the velocity relative to the system's mean velocity V at that instant,
 * and the collisional part from the engine's virial tally (r_ij = r_i -
 * r_j, J_ij the impulse on i) over the measured time t.  A is the area the
 * area fraction refers to (scene.h).  In the Couette cell c still holds
 * the shear flow u_x(y), so P_xx includes the streaming stress; P_yy (the
 * normal stress on the walls) does not.
 *   pressure        p = (P_xx + P_yy) / 2
 *   temperature     T = < sum_i m |c_i|^2 > / (2 N)   (per direction; in
 *                   the Couette cell it holds the shear flow too, see
 *                   profiles.h for the temperature about the local flow)
 *   collision_rate  2 (disk-disk collisions) / (N t): collisions per disk
 *                   per unit time
 *   Z               p A / (N T), the compressibility factor (periodic
 *                   boxes, where T is the granular temperature)
 * Each as NAME with NAME_err, the error by the blocking analysis of the
 * fine-block estimates, NAME_err_tau its correlation time in samples and
 * NAME_err_converged (blocks.h).  */
#ifndef COUETTE_OBSERVE_PRESSURE_H
#define COUETTE_OBSERVE_PRESSURE_H

#include "status.h"
#include "observe/blocks.h"

typedef struct observe_pressure observe_pressure;

/* AREA as above; WANT_Z: also report Z. */
observe_pressure *observe_pressure_alloc (double area, int want_z, observe_block_layout layout,
                          couette_status *status);
/* The rest through observe_pressure_type (observe/type.h): sample,
 * restart (the next sample opens a new measurement: no interval across
 * the gap), write (datasets tensor, tensor_err, tensor_err_tau,
 * tensor_err_converged, kinetic, collisional, each a 2 x 2 matrix P_ab,
 * row a, column b: x, y, into GROUP), results, save, load, merge, free. */

#endif
