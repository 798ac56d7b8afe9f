/* edmd: tournament tree of per-disk event times. */
#include <math.h>
#include <stdlib.h>
#include <string.h>
#include "edmd/queue.h"

int
edmd_queue_init (edmd_queue *q, size_t n)
{
  memset (q, 0, sizeof *q);
  q->n = n;
  q->leaves = 2;
  while (q->leaves < n)
    q->leaves *= 2;
  /* aligned so that the two children of a node share a cache line */
  q->tree = aligned_alloc (64, 2 * q->leaves * sizeof (edmd_node));
  q->event = calloc (n ? n : 1, sizeof (edmd_event));
  if (!q->tree || !q->event)
    {
      edmd_queue_release (q);
      return -1;
    }
  for (size_t k = 0; k < q->leaves; k++)
    {
      q->tree[q->leaves + k].t = INFINITY;
      q->tree[q->leaves + k].disk = (int32_t) (k < n ? k : 0);
      q->tree[q->leaves + k].unused = 0;
    }
  for (size_t i = 0; i < n; i++)
    q->event[i].partner = EDMD_EV_NONE;
  edmd_queue_build (q);
  return 0;
}

void
edmd_queue_release (edmd_queue *q)
{
  free (q->tree);
  free (q->event);
  memset (q, 0, sizeof *q);
}

void
edmd_queue_build (edmd_queue *q)
{
  for (size_t node = q->leaves - 1; node >= 1; node--)
    {
      const edmd_node *a = &q->tree[2 * node], *b = a + 1;
      q->tree[node] = b->t < a->t ? *b : *a;
    }
}
