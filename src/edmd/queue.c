/* edmd: the two-level event calendar. */
#include <math.h>
#include <stdlib.h>
#include <string.h>
#include "edmd/hot.h"
#include "edmd/queue.h"

int
edmd_queue_init (edmd_queue *q, size_t n)
{
  memset (q, 0, sizeof *q);
  q->n = n;
  q->blocks = (n + EDMD_QUEUE_BLOCK - 1) / EDMD_QUEUE_BLOCK;
  if (q->blocks < 1)
    q->blocks = 1;
  q->leaves = 2;
  q->depth = 1;
  while (q->leaves < q->blocks)
    {
      q->leaves *= 2;
      q->depth++;
    }
  size_t slots = q->blocks * EDMD_QUEUE_BLOCK;
  /* aligned so that a block's times fill whole cache lines */
  q->time = edmd_alloc_hot (slots * sizeof (double));
  q->block_min = malloc (q->blocks * sizeof (int32_t));
  q->tree = edmd_alloc_hot (2 * q->leaves * sizeof (edmd_node));
  if (!q->time || !q->block_min || !q->tree)
    {
      edmd_queue_release (q);
      return -1;
    }
  for (size_t k = 0; k < slots; k++)
    q->time[k] = INFINITY;
  edmd_queue_build (q);
  return 0;
}

void
edmd_queue_release (edmd_queue *q)
{
  free (q->time);
  free (q->block_min);
  free (q->tree);
  memset (q, 0, sizeof *q);
}

void
edmd_queue_build (edmd_queue *q)
{
  for (size_t k = 0; k < q->leaves; k++)
    {
      edmd_node *leaf = &q->tree[q->leaves + k];
      if (k < q->blocks)
        {
          int32_t m = edmd_queue_scan (q, k);
          q->block_min[k] = m;
          leaf->t = q->time[m];
          leaf->disk = m;
        }
      else
        {
          leaf->t = INFINITY;
          leaf->disk = 0;
        }
      leaf->unused = 0;
    }
  for (size_t node = q->leaves - 1; node >= 1; node--)
    {
      const edmd_node *a = &q->tree[2 * node], *b = a + 1;
      q->tree[node] = b->t < a->t ? *b : *a;
    }
}
