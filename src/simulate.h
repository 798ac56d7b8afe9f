/* couette: the simulation driver behind `couette simulate`.
 *
 * A run: initial conditions, relaxation for run.relax (tallies reset at
 * its end), measurement for run.time with the observers sampling at
 * observe_next_time, checkpoints every run.checkpoint_every of simulated
 * time, then one output file written atomically:
 *   root attributes: provenance (h5.h) and the run's scalar results --
 *     collisions, events, cpu_s, collisions_per_s, wall and backstop
 *     collisions, overlaps_fixed, tc_elastic, dissipated, wall_work, power_in,
 *     power_dissipated (tally totals over the measurement divided by its
 *     length), collapsed (0 or 1), and on collapse collapse_time and
 *     collapse_message;
 *   /scene: the scene's keys as attributes (scene_fields);
 *   /state: the engine's final state (positions, velocities, spins, ...);
 *   whatever the observers write (/profiles, /timeseries, /results, ...).
 * Inelastic collapse ends the run early: the file is still written, with
 * the collapse recorded, and simulate_run returns COUETTE_ECOLLAPSE.
 *
 * A checkpoint (OUTPUT.ckpt unless named) holds the scene text, /state,
 * the RNG state, the observers' sums and the phase; simulate_run with
 * options->resume continues from it bit for bit.  */
#ifndef COUETTE_SIMULATE_H
#define COUETTE_SIMULATE_H

#include "scene.h"
#include "status.h"

typedef struct
{
  const char *output;      /* output file (required) */
  const char *checkpoint;  /* checkpoint file; NULL: OUTPUT.ckpt */
  const char *resume;      /* continue from this checkpoint; NULL: start */
  int progress;            /* print progress on stderr */
  int jobs;                /* worker processes of a transport ensemble
                              (ensemble.h); <= 0: the online CPUs */
} simulate_options;

/* Run SCENE (which simulate_run may adjust from a checkpoint when resuming).
 * ARGC, ARGV: the command line, for the provenance.  Returns 0,
 * COUETTE_ECOLLAPSE (output written) or another code (no output). */
int simulate_run (couette_scene *scene, int argc, char **argv,
                  const simulate_options *options, couette_status *status);

/* The scene stored in a checkpoint (or any couette file), with the run
 * lengths and seed the checkpointed run used.  NULL on failure. */
couette_scene *simulate_checkpoint_scene (const char *path, couette_status *status);

#endif
