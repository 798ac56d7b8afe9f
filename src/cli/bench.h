/* couette bench: what the soft-sphere benchmark and the speed-against-
 * error report share -- the paper's cell as they run it, and their option
 * parsing. */
#ifndef COUETTE_CLI_BENCH_H
#define COUETTE_CLI_BENCH_H

#include <stdint.h>
#include "scene.h"
#include "status.h"

/* v_d of the benchmarks' cell, as in reproduce/fig01: the dense band
 * forms at the upper wall in every run. */
#define BENCH_CELL_V_D 2.5

/* The paper's cell (Sec. II): N = 240, Lx = Ly = 40, r = 1, U = 5,
 * e_t = -0.3, mu = 0.2, with E_N, the collision MODEL, the engine and its
 * stiffness and time step (0 = default).  Runs RELAX, then measures TIME.
 * V_D sends the dense band to the upper wall (V_D < 0: the lower), so
 * that runs of both engines break the symmetry the same way. */
couette_scene *bench_paper_cell (double e_n, const char *model, const char *engine,
                                 double stiffness, double dt, double v_d, double relax,
                                 double time, uint64_t seed, couette_status *status);

/* "--KEY VALUE" at ARGV[*K] into *VALUE: 1 (and *K past it), 0 if
 * ARGV[*K] is not KEY, -1 (with a message) on a bad value. */
int bench_option_value (int argc, char **argv, int *k, const char *key, double *value);

#endif
