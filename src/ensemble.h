/* couette: the paper's ensemble protocol for the transport observables
 * (Sec. IV), run by `couette simulate` when a scene asks for MSD or VACF
 * with observe.ensemble = M > 1.
 *
 *   1. relax: the engine runs from its initial conditions to run.relax;
 *   2. T(y): a pass of observe.ensemble_profile_time (sampled every
 *      observe.sample_every) measures the granular temperature in stripes
 *      of observe.stripe_width across the channel,
 *        T_i = m (var v_x + var v_y) / 2   over the disks in stripe i,
 *      each variance about the stripe's own mean (the local flow); a
 *      stripe no disk visited takes the mean over all disks.  The state
 *      at the end of this pass is the base state of every member;
 *   3. members m = 0 .. M-1: from the base state (saved once with
 *      engine_save, loaded with engine_load), every velocity
 *      component of every disk is perturbed by an independent uniform
 *      variate on [-sqrt(T(y)/m), +sqrt(T(y)/m)], y the disk's position
 *      (the paper's "uniformly distributed velocity, the support being
 *      2 sqrt(T(y))"; its variance is T/3m per component; spins are not
 *      perturbed); the member relaxes for observe.ensemble_relax, then is
 *      measured for run.time by the observers, and observe_next_member
 *      ends it.  Member m draws its perturbation from an RNG
 *      (gsl_rng_mt19937) seeded with a hash of (init.seed, m), so the
 *      result does not depend on how members are spread over processes.
 *
 * Each member is measured by fresh observers (observe_first_member), and
 * the members' sums are added to the run's one member at a time, in
 * member order (observe_merge), wherever they were measured: so the
 * result has the same bits however the members were spread -- over JOBS
 * worker processes (fork), MPI ranks, or the parts of a job array
 * (tests/check_ensemble.c, tests/members.sh).
 *
 * A part holds the members FIRST .. END-1: each member's observers
 * (/members/M), the base state (/state), T(y) (/ensemble/y, T) and what
 * its process did (/part: the range, costs, tallies, collapse, and the
 * failure if any).  The JOBS worker processes each write one to a
 * temporary file SCRATCH.ensemble.K, which the parent merges and deletes;
 * `couette simulate --members` writes one as its output and `couette
 * merge` (ensemble_merge) combines them.  With JOBS = 1 the members run
 * in turn in this process.
 *
 * Inelastic collapse in a member stops that worker; the members measured
 * before it are kept, the run reports the collapse (COUETTE_ECOLLAPSE) and
 * the output is still written.  Checkpoints are not written in this mode
 * (a run of many short members restarts cheaply).  */
#ifndef COUETTE_ENSEMBLE_H
#define COUETTE_ENSEMBLE_H

#include <signal.h>
#include <stddef.h>
#include "engine.h"
#include "progress.h"
#include "scene.h"
#include "status.h"
#include "io/file.h"
#include "observe/observe.h"

typedef struct
{
  int jobs;               /* worker processes; <= 0: the CPUs this process
                             may use (cpus.h) */
  const char *scratch;    /* prefix of the workers' temporary files */
  progress_mode progress; /* member progress on stderr (progress.h) */
  double progress_every;  /* seconds between PROGRESS_LINES reports */
  /* set to ask the run to stop: each worker stops after its member and
   * the run returns COUETTE_EINTERRUPTED (no checkpoint); NULL: never */
  volatile sig_atomic_t *stop;
  size_t first, end;      /* members FIRST .. END-1 only; END = 0: all */
  h5out *part;            /* non-NULL: the members (in this process) into
                             this part instead of OBS */
} ensemble_options;

typedef struct
{
  size_t members;         /* members measured to the end */
  int jobs;               /* worker processes used */
  double cpu_s;           /* CPU seconds of everything: relaxation, T(y)
                             pass, every member's relaxation and
                             measurement, in all processes */
  double cpu_measure;     /* CPU seconds of the members' measurements */
  double collisions_all;  /* disk-disk collisions of every phase */
  couette_tally measure;  /* the members' measurement tallies, summed */
  double measured_time;   /* members x run.time */
  int collapsed;
  double collapse_time;
  char collapse_message[COUETTE_STATUS_MSG_MAX];
  size_t stripes;         /* the T(y) profile used for the perturbations */
  double *y, *T;          /* [stripes]: centres and temperatures */
} ensemble_result;

/* 1 if SCENE asks for the protocol (ensemble > 1 and msd or vacf). */
int ensemble_wanted (const couette_scene *scene);

/* Run the protocol on ENGINE (fresh from engine_alloc, at time 0) into
 * OBS (fresh from observe_alloc (scene, scene->time, ...)).  Fills RESULT
 * (release with ensemble_result_free).  The engine is left in the base
 * state, with RESULT->measure as its tally.  Returns 0,
 * COUETTE_ECOLLAPSE (RESULT and OBS hold the members before it) or
 * another code.  */
int ensemble_run (const couette_scene *scene, couette_engine *engine,
                  couette_observers *obs, const ensemble_options *options,
                  ensemble_result *result, couette_status *status);

/* The parts PATH[0 .. N-1] (in any order; together every member once)
 * into ENGINE (fresh from engine_alloc: left in the base state, with the
 * members' tallies) and OBS (fresh), as ensemble_run would have made
 * them.  Fills RESULT.  Returns 0, COUETTE_ECOLLAPSE or another code
 * (naming the part). */
int ensemble_merge (const couette_scene *scene, couette_engine *engine,
                    couette_observers *obs, const char *const *path, size_t n,
                    ensemble_result *result, couette_status *status);

/* RESULT's scalars as root attributes of OUT (ensemble_members,
 * ensemble_jobs, ensemble_cpu_s, ensemble_collisions,
 * ensemble_measured_time, ensemble_relax, ensemble_profile_time) and the
 * T(y) profile as datasets /ensemble/y and /ensemble/T. */
int ensemble_write (const ensemble_result *result, const couette_scene *scene,
                    h5out *out, couette_status *status);

void ensemble_result_free (ensemble_result *result);

#endif
