/* couette: the observables of a run, each computed only when the scene
 * asks for it ([observe]).
 *
 * The driver calls observe_sample at every sampling instant of the
 * measurement phase (every observe.sample_every) with a frame and the
 * engine's tally, and observe_write once at the end.  Each observable is
 * one row of operations (observe/type.h); the groups each one writes are
 * described in the manual's chapter on observables.  */
#ifndef COUETTE_OBSERVE_H
#define COUETTE_OBSERVE_H

#include "scene.h"
#include "status.h"
#include "io/state.h"
#include "field.h"
#include "frame.h"
#include "tally.h"
#include "transfer.h"

typedef struct couette_observers couette_observers;

/* T_MEASURE is the length of the measurement phase (for sizing buffers). */
couette_observers *observe_alloc (const couette_scene *scene, double t_measure,
                                  couette_status *status);
/* Anchor the sampling schedules of the measurement at T0 (its nominal
 * start).  Without it the first observe_sample anchors them at its own
 * time; an engine that stops only at whole time steps (dem) would then
 * shift every sample by the overshoot and miss the last one. */
void observe_start (couette_observers *obs, double t0);
/* Called at each sample; FRAME->t is the simulated time. */
int observe_sample (couette_observers *obs, const couette_frame *frame,
                    const couette_tally *tally, couette_status *status);
/* Time of the next wanted sample (the driver advances the engine to it);
 * +infinity when nothing more is wanted.
 * The first observe_sample call of a measurement
 * fixes its start t0; every schedule counts from there (samples at
 * t0 + k sample_every up to t0 + T_MEASURE, time-series rows likewise,
 * snapshots at t0 + k T_MEASURE / snapshots).  Before that first sample
 * this returns -infinity: "sample now, at the start of measurement". */
double observe_next_time (const couette_observers *obs);
/* The hook an engine calls with its collisions' momentum transfers for the
 * observer that needs them (observe.stress); transfer NULL: none does. */
couette_transfer_hook observe_transfer (couette_observers *obs);
/* End one member of a transport ensemble
 * (observe.ensemble > 1) before the next member's measurement: its
 * trajectories are folded into the MSD/VACF averages (no time origin
 * spans two members), no power or pressure interval spans the gap, and
 * the next observe_sample starts the next member's schedules.  Profiles,
 * pressure and wall tallies keep accumulating over members; snapshots are
 * of the first member only.  A single run need not call it. */
int observe_next_member (couette_observers *obs, couette_status *status);
/* Parallel ensembles: observers that ran
 * members FIRST, FIRST+1, ... of an ensemble (in a worker process, say)
 * are told so before their first sample with observe_first_member, so
 * that their samples fall into the blocks (of the block errors) that a
 * sequential run would put them in, and only member 0 takes snapshots.
 * observe_merge then adds SRC's accumulated sums to DST's (same scene,
 * both between members: after observe_next_member); merging the workers
 * in the order of their members into fresh observers gives what one
 * process running all members in turn gives, to round-off (the sums are
 * added in another order).  Details per observable: observe/type.h. */
int observe_first_member (couette_observers *obs, size_t first,
                          couette_status *status);
int observe_merge (couette_observers *dst, couette_observers *src,
                   couette_status *status);
/* From now on snapshots and time series are appended to OUT as they are
 * taken, not held in memory (call after observe_load when resuming: what
 * OUT holds beyond the checkpoint is dropped); observe_write completes
 * them. */
int observe_stream (couette_observers *obs, h5out *out, couette_status *status);
/* Write every group that was asked for (/profiles, /timeseries,
 * /snapshots, /pressure, /walls, /transport) and the run's scalar results
 * (on /results as attributes) into OUT. */
int observe_write (couette_observers *obs, h5out *out, couette_status *status);
/* Save and restore the accumulated sums (checkpoints). */
int observe_save (const couette_observers *obs, const couette_store *store,
                  couette_status *status);
int observe_load (couette_observers *obs, const couette_store *store,
                  couette_status *status);
void observe_free (couette_observers *obs);

#endif
