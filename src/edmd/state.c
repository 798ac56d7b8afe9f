/* edmd: particle arrays. */
#include <stdlib.h>
#include <string.h>
#include <math.h>
#include "edmd/state.h"
#include "edmd/hot.h"

_Static_assert (sizeof (edmd_motion) == 64, "a disk's record fills one cache line");

int
edmd_state_init (edmd_state *s, size_t n, int rough)
{
  memset (s, 0, sizeof *s);
  s->n = n;
  size_t m = n ? n : 1;
  s->m = edmd_alloc_hot (m * sizeof (edmd_motion));
  s->h = malloc (m * sizeof (edmd_history));
  s->w = rough ? calloc (m, sizeof (double)) : NULL;
  s->image_x = calloc (m, sizeof (int32_t));
  s->image_y = calloc (m, sizeof (int32_t));
  s->id = malloc (m * sizeof (int32_t));
  if (!s->m || !s->h || (rough && !s->w) || !s->image_x || !s->image_y
      || !s->id)
    {
      edmd_state_release (s);
      return -1;
    }
  for (size_t i = 0; i < n; i++)
    {
      memset (&s->m[i], 0, sizeof s->m[i]);
      s->m[i].next = -1;
      s->m[i].best.partner = EDMD_EV_NONE;
      s->m[i].cross = EDMD_NO_CROSS;
      s->h[i].last_collision = -INFINITY;
      s->h[i].short_intervals = 0;
      s->h[i].last_wall_disk = -1;
      s->id[i] = (int32_t) i;
    }
  return 0;
}

void
edmd_state_release (edmd_state *s)
{
  free (s->m);
  free (s->h);
  free (s->w);
  free (s->image_x);
  free (s->image_y);
  free (s->id);
  memset (s, 0, sizeof *s);
}

void
edmd_permute (void *array, size_t size, const size_t *order, size_t n,
              void *scratch)
{
  char *a = array, *to = scratch;
  for (size_t k = 0; k < n; k++)
    memcpy (to + k * size, a + order[k] * size, size);
  memcpy (a, to, n * size);
}

#define PERMUTE(a) edmd_permute ((a), sizeof *(a), order, s->n, scratch)

int
edmd_state_permute (edmd_state *s, const size_t *order)
{
  void *scratch = malloc ((s->n ? s->n : 1) * sizeof (edmd_motion));
  if (!scratch)
    return -1;
  PERMUTE (s->m);
  PERMUTE (s->h);
  if (s->w)
    PERMUTE (s->w);
  PERMUTE (s->image_x);
  PERMUTE (s->image_y);
  PERMUTE (s->id);
  free (scratch);
  return 0;
}
