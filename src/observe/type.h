/* couette: one observable as one row of operations, as the engines are
 * rows of couette_engine_type.  observe.c keeps a table of the rows and
 * does everything that is the same for all of them (schedules, groups,
 * the ensemble bookkeeping); an observable is one file that defines its
 * row.
 *
 * Merging (ensemble members run in other processes): each row's merge
 * adds SRC's accumulated sums to DST's, both between members and built
 * from the same scene.  Per observable:
 *   profiles, pressure,  fine-block sums added (the samples of member m
 *   stress               carry the same sample numbers, hence blocks, in
 *                        any worker: observe_first_member), so the merged
 *                        errors are those of one process's run
 *   walls                finished-measurement totals added
 *   timeseries           SRC's rows appended after DST's (merge workers in
 *                        the order of their members)
 *   snapshots            of the first member only: SRC's taken if DST has
 *                        none
 *   transport            sums per lag, spread sums and member count added */
#ifndef COUETTE_OBSERVE_TYPE_H
#define COUETTE_OBSERVE_TYPE_H

#include <stddef.h>
#include "scene.h"
#include "status.h"
#include "frame.h"
#include "tally.h"
#include "transfer.h"
#include "field.h"
#include "io/state.h"
#include "observe/blocks.h"

/* What every observable is sized from. */
typedef struct
{
  const couette_scene *scene;
  double t_measure;             /* length of one measurement */
  size_t per_member;            /* samples per measurement */
  size_t members;               /* measurements (ensemble members) */
  size_t rows;                  /* time-series rows per measurement */
  observe_block_layout layout;  /* blocks of the sample numbers */
} observe_setup;

/* Which schedule calls an observable's sample. */
typedef enum { OBSERVE_SAMPLE, OBSERVE_SERIES, OBSERVE_SNAPSHOT } observe_clock;

typedef struct
{
  const char *name;         /* its group in the output: /NAME */
  observe_clock clock;
  /* *O = NULL: the scene does not ask for it */
  int (*alloc) (const observe_setup *setup, void **o, couette_status *status);
  /* SAMPLE: the number of the sample (its block) */
  int (*sample) (void *o, const couette_frame *frame, const couette_tally *tally,
                 size_t sample, couette_status *status);
  /* End of one ensemble member; NULL: nothing to do */
  int (*restart) (void *o, couette_status *status);
  /* Into GROUP (/NAME of OUT); OUT for groups of its own */
  int (*write) (void *o, h5out *out, const couette_store *group, couette_status *status);
  /* Scalars into /results; NULL: none */
  int (*results) (const void *o, const couette_store *results, couette_status *status);
  /* The accumulated sums, for checkpoints and ensemble workers */
  int (*save) (const void *o, const couette_store *store, couette_status *status);
  int (*load) (void *o, const couette_store *store, couette_status *status);
  int (*merge) (void *dst, const void *src, couette_status *status);
  void (*free) (void *o);
  /* Append to OUT as the run goes instead of holding in memory (a run,
   * not an ensemble's worker); NULL: written at the end only */
  int (*stream) (void *o, h5out *out, couette_status *status);
  /* Fill HOOK to see every collision's momentum transfer (transfer.h);
   * NULL: the row does not need them */
  void (*transfer) (void *o, couette_transfer_hook *hook);
} observe_type;

extern const observe_type observe_profiles_type, observe_timeseries_type,
  observe_snapshots_type, observe_pressure_type, observe_walls_type,
  observe_transport_type, observe_stress_type;

#endif
