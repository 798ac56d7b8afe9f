/* couette simulate under mpirun (see simulate_ranks.c). */
#ifndef COUETTE_CLI_SIMULATE_RANKS_H
#define COUETTE_CLI_SIMULATE_RANKS_H

#include "scene.h"
#include "simulate.h"

/* Run SCENE's ensemble over the ranks into OPTIONS->output; the status
 * code of the job (the same on every rank). */
int simulate_over_ranks (couette_scene *scene, int argc, char **argv,
                         const simulate_options *options);

#endif
