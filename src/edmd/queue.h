/* edmd: the event calendar -- one pending event per disk.
 *
 * Two levels: the disks' event times lie in blocks of EDMD_QUEUE_BLOCK
 * consecutive disks, each block remembers its earliest disk, and a
 * complete binary tournament tree over the blocks holds in every node the
 * time and the disk of the earliest event below it, so the root names the
 * next event.  Changing a disk's time touches its block (two cache lines)
 * and, only when the block's earliest event changes, one path of the
 * tree: each level reads one sibling and writes one node.  The tree is
 * EDMD_QUEUE_BLOCK times smaller than a tree over the disks, so for large
 * N it stays in cache.
 * What the event is, the disk's own record says (edmd_motion, state.h). */
#ifndef COUETTE_EDMD_QUEUE_H
#define COUETTE_EDMD_QUEUE_H

#include <math.h>
#include <stddef.h>
#include <stdint.h>
#ifdef __SSE2__
#include <emmintrin.h>
#endif

typedef struct
{
  double t;
  int32_t disk;
  int32_t unused;
} edmd_node;

#define EDMD_QUEUE_BLOCK_LOG 4
#define EDMD_QUEUE_BLOCK (1 << EDMD_QUEUE_BLOCK_LOG)

typedef struct
{
  size_t n, blocks, leaves;  /* leaves: power of two >= blocks */
  int depth;                 /* log2 (leaves) */
  double *time;              /* blocks * EDMD_QUEUE_BLOCK; padding +inf */
  int32_t *block_min;        /* earliest disk of each block */
  edmd_node *tree;           /* 2 * leaves nodes, node 1 is the root */
} edmd_queue;

int edmd_queue_init (edmd_queue *q, size_t n);
void edmd_queue_release (edmd_queue *q);

/* Rebuild the blocks' minima and the tree from the disks' times. */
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

/* The disk whose event most likely follows the next one: the earliest of
 * the siblings of the next event's path through the tree's top
 * EDMD_QUEUE_LOOKAHEAD levels.  It is the true runner-up unless that
 * lies deeper in its subtree (about 1 in 2^EDMD_QUEUE_LOOKAHEAD); the
 * event loop uses it only to prefetch.  -1 when those levels hold no
 * other event. */
#define EDMD_QUEUE_LOOKAHEAD 4
static inline int32_t
edmd_queue_runner_up (const edmd_queue *q)
{
  const edmd_node *tree = q->tree;
  size_t leaf = q->leaves + ((size_t) tree[1].disk >> EDMD_QUEUE_BLOCK_LOG);
  int top = q->depth < EDMD_QUEUE_LOOKAHEAD ? q->depth : EDMD_QUEUE_LOOKAHEAD;
  double t = INFINITY;
  int32_t r = -1;
  for (int l = 1; l <= top; l++)
    {
      const edmd_node *sibling = &tree[(leaf >> (q->depth - l)) ^ 1];
      int take = sibling->t < t;
      t = take ? sibling->t : t;
      r = take ? sibling->disk : r;
    }
  return r;
}

/* Enter block B's earliest event (disk D at time T) and restore the tree
 * above it: each node becomes the earlier of the value just made below
 * it and its untouched sibling. */
static inline void
edmd_queue_tree_set (edmd_queue *q, size_t b, double t, int32_t d)
{
  edmd_node *tree = q->tree;
  size_t node = q->leaves + b;
  double best_t = t;
  int32_t best_disk = d;
  tree[node].t = t;
  tree[node].disk = d;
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

/* The earliest disk of block B (the first of equal times).  With SSE2
 * (every x86-64) the minimum is found two times at a time, then its
 * place; elsewhere by a plain loop with the same result. */
static inline int32_t
edmd_queue_scan (const edmd_queue *q, size_t b)
{
  const double *time = q->time + (b << EDMD_QUEUE_BLOCK_LOG);
#ifdef __SSE2__
  __m128d lo = _mm_load_pd (time), hi = _mm_load_pd (time + 2);
  for (int k = 4; k < EDMD_QUEUE_BLOCK; k += 4)
    {
      lo = _mm_min_pd (lo, _mm_load_pd (time + k));
      hi = _mm_min_pd (hi, _mm_load_pd (time + k + 2));
    }
  lo = _mm_min_pd (lo, hi);
  __m128d m = _mm_min_pd (lo, _mm_unpackhi_pd (lo, lo));
  m = _mm_unpacklo_pd (m, m);
  for (int k = 0; k < EDMD_QUEUE_BLOCK; k += 2)
    {
      int eq = _mm_movemask_pd (_mm_cmpeq_pd (_mm_load_pd (time + k), m));
      if (eq)
        return (int32_t) ((b << EDMD_QUEUE_BLOCK_LOG) + k + (eq & 1 ? 0 : 1));
    }
#endif
  int k_min = 0;
  double t_min = time[0];
  for (int k = 1; k < EDMD_QUEUE_BLOCK; k++)
    if (time[k] < t_min)
      {
        t_min = time[k];
        k_min = k;
      }
  return (int32_t) ((b << EDMD_QUEUE_BLOCK_LOG) + k_min);
}

/* Set disk I's event time to T. */
static inline void
edmd_queue_set (edmd_queue *q, size_t i, double t)
{
  size_t b = i >> EDMD_QUEUE_BLOCK_LOG;
  int32_t m = q->block_min[b];
  double old = q->time[i];
  q->time[i] = t;
  if ((size_t) m == i)
    {
      if (t > old)
        m = edmd_queue_scan (q, b);
    }
  else if (t < q->time[m])
    m = (int32_t) i;
  else
    return;              /* the block's earliest event is unchanged */
  q->block_min[b] = m;
  edmd_queue_tree_set (q, b, q->time[m], m);
}

#endif
