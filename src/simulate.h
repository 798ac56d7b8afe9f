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
 * options->resume continues from it bit for bit.  A run asked to stop
 * (options->stop) writes the checkpoint at the engine's next safe instant
 * and no output; resumed, it ends exactly as a run never stopped.  */
#ifndef COUETTE_SIMULATE_H
#define COUETTE_SIMULATE_H

#include <signal.h>
#include "progress.h"
#include "scene.h"
#include "status.h"

typedef struct
{
  const char *output;      /* output file (required) */
  const char *checkpoint;  /* checkpoint file; NULL: OUTPUT.ckpt */
  const char *resume;      /* continue from this checkpoint; NULL: start */
  progress_mode progress;  /* progress reports on stderr */
  double progress_every;   /* seconds between PROGRESS_LINES reports */
  int jobs;                /* worker processes of a transport ensemble
                              (ensemble.h); <= 0: the CPUs this process
                              may use (cpus.h) */
  /* Set (by a signal handler) to ask the run to stop: it goes on to the
   * engine's next safe instant (engine_safe_time), writes its checkpoint
   * there and returns COUETTE_EINTERRUPTED.  NULL: never asked. */
  volatile sig_atomic_t *stop;
  /* An ensemble scene's members FIRST .. END-1 only, into a part as the
   * output (ensemble.h) for simulate_merge; END = 0: the whole run. */
  size_t members_first, members_end;
} simulate_options;

/* Run SCENE (which simulate_run may adjust from a checkpoint when resuming).
 * ARGC, ARGV: the command line, for the provenance.  Returns 0,
 * COUETTE_ECOLLAPSE (output written), COUETTE_EINTERRUPTED (asked to
 * stop: checkpoint written, no output) or another code (no output). */
int simulate_run (couette_scene *scene, int argc, char **argv,
                  const simulate_options *options, couette_status *status);

/* The output of an ensemble run from its parts PART[0 .. N-1] (written by
 * simulate_run with members_end), equal to the whole run's to the last bit
 * but for the CPU times.  Returns as simulate_run. */
int simulate_merge (const char *const *part, size_t n, int argc, char **argv,
                    const char *output, couette_status *status);

/* Whether the couette file PATH (an output or checkpoint) was made from
 * the scene SCENE_TEXT: 1 yes, 0 another scene, -1 not a couette file
 * (STATUS says why). */
int simulate_holds (const char *path, const char *scene_text, couette_status *status);

/* The scene stored in a checkpoint (or any couette file), with the run
 * lengths and seed the checkpointed run used.  NULL on failure. */
couette_scene *simulate_checkpoint_scene (const char *path, couette_status *status);

#endif
