/* couette: what happened at each wall during the measurement.
 *
 * Per wall (index 0 lower, 1 upper), differences of the engine's tally
 * over the measured time (summed over ensemble members):
 *   collisions   disk-wall-disk collisions
 *   sequences    a disk hitting two different wall disks of the same wall
 *                with no other collision in between (Sec. V)
 *   backstop     collisions with the flat backstop wall
 *   work         work done by the wall on the gas
 *   impulse      momentum given to the gas, (x, y) per wall
 * and the measured time as attribute time.  */
#include <config.h>
#include "observe/type.h"

#include <stdlib.h>
#include "observe/checkpoint.h"

/* The tallied quantities, as doubles. */
enum { Q_TIME, Q_COLL, Q_SEQ = Q_COLL + 2, Q_BACK = Q_SEQ + 2,
       Q_WORK = Q_BACK + 2, Q_IMP = Q_WORK + 2, Q_N = Q_IMP + 4 };

typedef struct
{
  double have;        /* a baseline exists in this measurement */
  double base[Q_N];   /* at the measurement's first sample */
  double last[Q_N];   /* at its latest sample */
  double done[Q_N];   /* totals of the finished measurements */
} observe_walls;

static void
read_tally (double t, const couette_tally *tally, double *q)
{
  q[Q_TIME] = t;
  for (int k = 0; k < 2; k++)
    {
      q[Q_COLL + k] = (double) tally->wall_collisions[k];
      q[Q_SEQ + k] = (double) tally->wall_sequences[k];
      q[Q_BACK + k] = (double) tally->backstop_collisions[k];
      q[Q_WORK + k] = tally->wall_work[k];
      q[Q_IMP + 2 * k] = tally->wall_impulse[k][0];
      q[Q_IMP + 2 * k + 1] = tally->wall_impulse[k][1];
    }
}

static int
row_sample (void *o, const couette_frame *frame, const couette_tally *tally, size_t sample,
            couette_status *status)
{
  observe_walls *w = o;
  if (!w->have)
    {
      read_tally (frame->t, tally, w->base);
      w->have = 1.0;
    }
  read_tally (frame->t, tally, w->last);
  return 0;
}

static int
row_restart (void *o, couette_status *status)
{
  observe_walls *w = o;
  if (w->have)
    for (int q = 0; q < Q_N; q++)
      w->done[q] += w->last[q] - w->base[q];
  w->have = 0.0;
  return 0;
}

static int
row_write (void *o, h5out *out, const couette_store *store, couette_status *status)
{
  const observe_walls *w = o;
  double q[Q_N];
  for (int k = 0; k < Q_N; k++)
    q[k] = w->done[k] + (w->have ? w->last[k] - w->base[k] : 0.0);
  int rc = store_vector (store, "collisions", q + Q_COLL, 2, status);
  if (!rc)
    rc = store_vector (store, "sequences", q + Q_SEQ, 2, status);
  if (!rc)
    rc = store_vector (store, "backstop", q + Q_BACK, 2, status);
  if (!rc)
    rc = store_vector (store, "work", q + Q_WORK, 2, status);
  if (!rc)
    rc = store_matrix (store, "impulse", q + Q_IMP, 2, 2, status);
  if (!rc)
    rc = store_scalar (store, "time", q[Q_TIME], status);
  return rc;
}

static int
row_save (const void *o, const couette_store *store, couette_status *status)
{
  const observe_walls *w = o;
  double all[1 + 3 * Q_N];
  all[0] = w->have;
  for (int k = 0; k < Q_N; k++)
    {
      all[1 + k] = w->base[k];
      all[1 + Q_N + k] = w->last[k];
      all[1 + 2 * Q_N + k] = w->done[k];
    }
  return observe_checkpoint_put (store, "walls_tally", all, 1 + 3 * Q_N, status);
}

static int
row_load (void *o, const couette_store *store, couette_status *status)
{
  observe_walls *w = o;
  double all[1 + 3 * Q_N];
  int rc = observe_checkpoint_get (store, "walls_tally", all, 1 + 3 * Q_N, status);
  if (rc)
    return rc;
  w->have = all[0];
  for (int k = 0; k < Q_N; k++)
    {
      w->base[k] = all[1 + k];
      w->last[k] = all[1 + Q_N + k];
      w->done[k] = all[1 + 2 * Q_N + k];
    }
  return 0;
}

/* ---- merging ensemble members (see observe/type.h) ---- */

static int
row_merge (void *to, const void *from, couette_status *status)
{
  observe_walls *dst = to;
  const observe_walls *src = from;
  if (dst->have || src->have)
    return couette_fail (status, COUETTE_EINTERNAL,
                         "walls: merging in the middle of a measurement");
  for (int q = 0; q < Q_N; q++)
    dst->done[q] += src->done[q];
  return 0;
}

/* ---- the row (observe/type.h) ---- */

static int
row_alloc (const observe_setup *setup, void **o, couette_status *status)
{
  *o = NULL;
  if (setup->scene->wall_sequences && !(*o = couette_calloc (1, sizeof (observe_walls), "walls", status)))
    return status ? status->code : COUETTE_ENOMEM;
  return 0;
}

const observe_type observe_walls_type = {
  "walls", OBSERVE_SAMPLE, row_alloc, row_sample, row_restart, row_write,
  NULL, row_save, row_load, row_merge, free, NULL, NULL
};
