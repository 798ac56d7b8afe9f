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
  q->leaves = 1;
  while (q->leaves < n)
    q->leaves *= 2;
  if (q->leaves < 2)
    q->leaves = 2;
  q->time = malloc ((n + 1) * sizeof (double));
  q->tree = malloc (2 * q->leaves * sizeof (int32_t));
  q->event = calloc (n ? n : 1, sizeof (edmd_event));
  if (!q->time || !q->tree || !q->event)
    {
      edmd_queue_release (q);
      return -1;
    }
  for (size_t i = 0; i <= n; i++)
    q->time[i] = INFINITY;
  for (size_t i = 0; i < n; i++)
    q->event[i].partner = EDMD_EV_NONE;
  edmd_queue_build (q);
  return 0;
}

void
edmd_queue_release (edmd_queue *q)
{
  free (q->time);
  free (q->tree);
  free (q->event);
  memset (q, 0, sizeof *q);
}

void
edmd_queue_build (edmd_queue *q)
{
  for (size_t k = 0; k < q->leaves; k++)
    q->tree[q->leaves + k] = (int32_t) (k < q->n ? k : q->n);
  for (size_t node = q->leaves - 1; node >= 1; node--)
    {
      int32_t a = q->tree[2 * node], b = q->tree[2 * node + 1];
      q->tree[node] = q->time[b] < q->time[a] ? b : a;
    }
}
