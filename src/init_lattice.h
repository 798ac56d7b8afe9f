/* couette: init.placement = lattice -- the disks on a triangular lattice
 * (rows of equal spacing, every other row shifted by half a spacing),
 * which reaches any area fraction the box can hold below close packing,
 * where random placement gives up near 0.5.  The velocities are random
 * (init.c) and the scene's relaxation (run.relax) melts the lattice. */
#ifndef COUETTE_INIT_LATTICE_H
#define COUETTE_INIT_LATTICE_H

#include <gsl/gsl_rng.h>
#include "scene.h"
#include "status.h"

/* Of the lattices with columns that tile Lx and rows that fill the space
 * between the walls (or tile Ly in a fully periodic box), the one whose
 * nearest distance is largest; when it has more sites than disks, the
 * empty sites are drawn with RNG.  X and Y hold scene->n values.  Returns
 * COUETTE_EINVAL, naming the largest N that fits, when no lattice keeps
 * the disks apart. */
int init_lattice_place (const couette_scene *scene, gsl_rng *rng,
                        double *x, double *y, couette_status *status);

#endif
