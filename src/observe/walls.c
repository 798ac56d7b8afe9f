/* couette: per-wall tallies over the measurement (see walls.h). */
#include <config.h>
#include "observe/walls.h"

#include <stdlib.h>
#include "observe/checkpoint.h"

/* The tallied quantities, as doubles. */
enum { Q_TIME, Q_COLL, Q_SEQ = Q_COLL + 2, Q_BACK = Q_SEQ + 2,
       Q_WORK = Q_BACK + 2, Q_IMP = Q_WORK + 2, Q_N = Q_IMP + 4 };

struct walls
{
  double have;        /* a baseline exists in this measurement */
  double base[Q_N];   /* at the measurement's first sample */
  double last[Q_N];   /* at its latest sample */
  double done[Q_N];   /* totals of the finished measurements */
};

walls *
walls_alloc (couette_status *status)
{
  walls *w = calloc (1, sizeof *w);
  if (!w)
    couette_fail (status, COUETTE_ENOMEM, "walls: out of memory");
  return w;
}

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

void
walls_sample (walls *w, double t, const couette_tally *tally)
{
  if (!w->have)
    {
      read_tally (t, tally, w->base);
      w->have = 1.0;
    }
  read_tally (t, tally, w->last);
}

void
walls_restart (walls *w)
{
  if (!w->have)
    return;
  for (int q = 0; q < Q_N; q++)
    w->done[q] += w->last[q] - w->base[q];
  w->have = 0.0;
}

int
walls_write (const walls *w, const couette_store *store, couette_status *status)
{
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

int
walls_save (const walls *w, const couette_store *store, couette_status *status)
{
  double all[1 + 3 * Q_N];
  all[0] = w->have;
  for (int k = 0; k < Q_N; k++)
    {
      all[1 + k] = w->base[k];
      all[1 + Q_N + k] = w->last[k];
      all[1 + 2 * Q_N + k] = w->done[k];
    }
  return checkpoint_put (store, "walls_tally", all, 1 + 3 * Q_N, status);
}

int
walls_load (walls *w, const couette_store *store, couette_status *status)
{
  double all[1 + 3 * Q_N];
  int rc = checkpoint_get (store, "walls_tally", all, 1 + 3 * Q_N, status);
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

void
walls_free (walls *w)
{
  free (w);
}

/* ---- merging ensemble members (added by the ensemble author for
 * observe_merge; see observe/merge.h).  Nothing above is changed. ---- */
#include "observe/merge.h"

int
walls_merge (walls *dst, const walls *src, couette_status *status)
{
  if (dst->have || src->have)
    return couette_fail (status, COUETTE_EINTERNAL,
                         "walls: merging in the middle of a measurement");
  for (int q = 0; q < Q_N; q++)
    dst->done[q] += src->done[q];
  return 0;
}
