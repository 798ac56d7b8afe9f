/* edmd: the event-driven engine for rough inelastic hard disks.
 *
 * The event loop takes the earliest event from the calendar, checks that
 * it is not stale, moves the disks it concerns to its time, applies the
 * collision rule or the cell change, and predicts their next events.
 * Other jobs, each at a fixed instant so that a resumed run repeats them
 * exactly:
 *   - time rebasing every run.rebase_every: all disks are moved to the
 *     present, which becomes engine time 0, so event times never carry the
 *     round-off of a long run;
 *   - cell-order sorting every EDMD_SORT_EVENTS * N events, to keep
 *     neighbours in space neighbours in memory (a renumbering that
 *     leaves motion and events as they are);
 *   - collapse detection at every collision (EDMD_COLLAPSE_RUN intervals
 *     in a row below collisions.collapse_dt) and the TC model
 *     (collisions.tc: a disk that collided less than tc ago collides
 *     elastically and without friction).
 * Rebasing ends in edmd_rebuild: all disks moved to the present, cells
 * recomputed, every event predicted anew.  Checkpoints do the same, in the
 * saving run and in the resumed one, so both follow the same arithmetic.  */
#ifndef COUETTE_EDMD_EDMD_H
#define COUETTE_EDMD_EDMD_H

#include <stdint.h>
#include "scene.h"
#include "status.h"
#include "frame.h"
#include "tally.h"
#include "transfer.h"
#include "edmd/state.h"
#include "edmd/cells.h"
#include "edmd/queue.h"
#include "edmd/walls.h"
#include "edmd/collide.h"

/* Collisions of one disk in a row, each closer to the last than
 * collisions.collapse_dt, that count as inelastic collapse. */
#define EDMD_COLLAPSE_RUN 16

/* Fewest disks for which the event loop prefetches (see edmd.c): their
 * records then exceed a 1 MiB cache. */
#define EDMD_PREFETCH_MIN 16384

/* Sorting interval, in events per disk. */
#define EDMD_SORT_EVENTS 32

typedef struct
{
  edmd_state s;
  edmd_cells cells;
  edmd_queue q;
  edmd_walls walls;
  edmd_contact gas, wall;           /* the scene's contacts */
  edmd_contact gas_elastic, wall_elastic; /* TC model: smooth elastic */
  int rough;
  double lx, ly, radius, sigma, sigma2, mass, inertia;
  double t;               /* engine time, since the last rebasing */
  double origin;          /* simulated time of engine time 0 */
  double clock;           /* simulated time now: exactly the time asked
                             for when a run stops, so that the driver's
                             stops are hit exactly */
  double rebase_every;
  double next_rebase;     /* simulated time */
  uint64_t events_total;  /* since the run's start (sorting schedule) */
  uint64_t next_sort;
  double collapse_dt, tc;
  int count_sequences, count_virial;
  int prefetch;           /* N >= EDMD_PREFETCH_MIN */
  int history;            /* keep edmd_history up to date: for collapse
                             detection, which only a dissipative contact
                             needs, the TC model and the sequence counts;
                             an elastic fluid needs none of it */
  couette_tally tally;
  couette_transfer_hook transfer;   /* set by the measuring loop */
  /* frame buffers, in the scene's numbering */
  double *fx, *fy, *fvx, *fvy, *fw;
  int32_t *fix, *fiy;
  couette_frame frame;    /* points at them, set at alloc; edmd_frame
                             fills them and its time */
} edmd_engine;

/* An engine for SCENE with the disks at X, Y, velocities VX, VY and spins
 * W (NULL: zero, or a smooth scene) at simulated time T0.  NULL on failure
 * with STATUS filled. */
edmd_engine *edmd_alloc (const couette_scene *scene, const double *x,
                      const double *y, const double *vx, const double *vy,
                      const double *w, double t0, couette_status *status);
void edmd_free (edmd_engine *sim);

/* Run to simulated time T_END.  0, or COUETTE_ECOLLAPSE with the place and
 * time in STATUS (the engine then stands at the collapse). */
int edmd_advance (edmd_engine *sim, double t_end, couette_status *status);

/* Simulated time now. */
static inline double
edmd_time (const edmd_engine *sim)
{
  return sim->clock;
}

/* Move every disk to the present (positions then exact at edmd_time). */
void edmd_sync (edmd_engine *sim);

/* Sync, make the present engine time 0, sort the disks into cell order,
 * recompute cells and predict every event anew. */
void edmd_rebuild (edmd_engine *sim);

/* Describe the state at the present, in the scene's numbering. */
void edmd_frame (edmd_engine *sim, couette_frame *frame);

/* Largest overlap between any two disks (or a disk and a wall disk or the
 * backstop), in units of sigma, and the number of disks outside the
 * channel; for tests. */
double edmd_max_overlap (edmd_engine *sim, size_t *outside);

/* Total kinetic energy (translation and rotation), at the present. */
double edmd_kinetic_energy (edmd_engine *sim);

#endif
