/* couette: initial conditions shared by both engines ([init] of a scene).
 *
 * random:  disks placed uniformly at random without overlap (with each
 *          other, with the wall disks and the backstop), velocities uniform
 *          in a square with variance `temperature` per component and mean
 *          x-velocity U_mean + v_d, where U_mean is the mean of the two wall
 *          speeds; spins zero.
 * stripe:  the paper's test: disks on a square lattice in a stripe about
 *          y = 0 moving with the mean wall speed, two of them shot at the
 *          two walls with velocities Galilei-symmetric to the wall motion.
 * lattice: disks on a triangular lattice (init_lattice.h), velocities as
 *          for random; the relaxation melts it.
 * restart: positions, velocities and spins from the /state group of an
 *          earlier run (init.restart_file).  */
#ifndef COUETTE_INIT_H
#define COUETTE_INIT_H

#include <gsl/gsl_rng.h>
#include "scene.h"
#include "status.h"

/* The disks at the start, in the scene's numbering. */
typedef struct
{
  size_t n;
  const double *x, *y;      /* 0 <= x < Lx, -Ly/2 < y < Ly/2 */
  const double *vx, *vy;
  const double *omega;      /* NULL: zero spins (or smooth disks) */
  double t0;                /* simulated time of the start */
} couette_initial;

/* The initial condition SCENE asks for, drawn with RNG, at time 0 (OMEGA
 * NULL for smooth disks); NULL on failure.  Release with init_free. */
couette_initial *init_alloc (const couette_scene *scene, gsl_rng *rng,
                             couette_status *status);
void init_free (couette_initial *initial);

/* Arrays hold scene->n values; OMEGA may be NULL (smooth disks).
 * Returns COUETTE_EINVAL when the disks do not fit (random placement gives
 * up after a bounded number of tries and says so). */
int init_place (const couette_scene *scene, gsl_rng *rng,
                double *x, double *y, double *vx, double *vy, double *omega,
                couette_status *status);

#endif
