/* edmd: the event calendar -- one pending event per disk in a complete
 * binary tournament tree.
 *
 * Leaf i holds disk i's event time; every inner node holds the disk with
 * the earliest time below it, so the root names the next event.  Changing
 * one disk's event walks one path to the root: log2(N) comparisons, with
 * no branches that depend on the data beyond the comparisons themselves.
 * An event names its partner and the partner's stamp at prediction time;
 * it is stale, and skipped, when the partner's stamp has changed since.  */
#ifndef COUETTE_EDMD_QUEUE_H
#define COUETTE_EDMD_QUEUE_H

#include <stddef.h>
#include <stdint.h>

/* Kinds of event, stored in edmd_event.partner when negative. */
enum
{
  EDMD_EV_NONE = -1,      /* nothing predicted (time = +inf) */
  EDMD_EV_CROSS = -2,     /* cell crossing; aux = direction 0..3 */
  EDMD_EV_WALL_DISK = -3, /* aux = wall * disks_per_wall + k */
  EDMD_EV_BACKSTOP = -4,  /* aux = wall (0 lower, 1 upper) */
  EDMD_EV_HORIZON = -5    /* wall-disk search horizon reached: predict again */
};

/* Compact: 8 bytes.  PARTNER >= 0 is a disk, AUX its stamp then. */
typedef struct
{
  int32_t partner;
  uint32_t aux;
} edmd_event;

typedef struct
{
  size_t n, leaves;        /* leaves: power of two >= n */
  double *time;            /* n + 1 entries; time[n] = +inf pads the tree */
  int32_t *tree;           /* 2 * leaves entries, node 1 is the root */
  edmd_event *event;       /* n entries */
} edmd_queue;

int edmd_queue_init (edmd_queue *q, size_t n);
void edmd_queue_release (edmd_queue *q);

/* Rebuild every inner node from the leaf times. */
void edmd_queue_build (edmd_queue *q);

static inline size_t
edmd_queue_next (const edmd_queue *q)
{
  return (size_t) q->tree[1];
}

/* Set disk I's event time to T and restore the tree above it. */
static inline void
edmd_queue_set (edmd_queue *q, size_t i, double t)
{
  const double *time = q->time;
  int32_t *tree = q->tree;
  size_t node = (q->leaves + i) >> 1;
  q->time[i] = t;
  while (node)
    {
      int32_t a = tree[2 * node], b = tree[2 * node + 1];
      tree[node] = time[b] < time[a] ? b : a;
      node >>= 1;
    }
}

#endif
