/* edmd: the event calendar -- one pending event per disk in a complete
 * binary tournament tree.
 *
 * Leaf i holds disk i's event time; every inner node holds the time and
 * the disk of the earliest event below it, so the root names the next
 * event.  Changing one disk's event walks its path to the root: log2(N)
 * steps, each reading one sibling (time and disk side by side).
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
  double t;
  int32_t disk;
  int32_t unused;
} edmd_node;

typedef struct
{
  size_t n, leaves;        /* leaves: power of two >= n */
  edmd_node *tree;         /* 2 * leaves nodes, node 1 is the root */
  edmd_event *event;       /* n entries: the pending event of each disk */
} edmd_queue;

int edmd_queue_init (edmd_queue *q, size_t n);
void edmd_queue_release (edmd_queue *q);

/* Rebuild every inner node from the leaves. */
void edmd_queue_build (edmd_queue *q);

static inline size_t
edmd_queue_next (const edmd_queue *q)
{
  return (size_t) q->tree[1].disk;
}

static inline double
edmd_queue_next_time (const edmd_queue *q)
{
  return q->tree[1].t;
}

/* Set disk I's event time to T and restore the tree above it.  Walking
 * up, each node becomes the earlier of the value just made below it and
 * its untouched sibling, so each level reads one node and writes one. */
static inline void
edmd_queue_set (edmd_queue *q, size_t i, double t)
{
  edmd_node *tree = q->tree;
  size_t node = q->leaves + i;
  double best_t = t;
  int32_t best_disk = tree[node].disk;
  tree[node].t = t;
  while (node > 1)
    {
      const edmd_node *sibling = &tree[node ^ 1];
      double st = sibling->t;
      int32_t sd = sibling->disk;
      int take = st < best_t;
      best_disk = take ? sd : best_disk;
      best_t = take ? st : best_t;
      node >>= 1;
      tree[node].t = best_t;
      tree[node].disk = best_disk;
    }
}

#endif
