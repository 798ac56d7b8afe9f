/* couette: a tally as a flat vector (see tally.h). */
#include <config.h>
#include "tally.h"

#include <string.h>

void
tally_pack (const couette_tally *t, double v[TALLY_PACKED])
{
  double *p = v;
  *p++ = (double) t->events;
  *p++ = (double) t->collisions;
  for (int w = 0; w < 2; w++)
    {
      *p++ = (double) t->wall_collisions[w];
      *p++ = (double) t->backstop_collisions[w];
      *p++ = (double) t->wall_sequences[w];
      *p++ = t->wall_work[w];
      *p++ = t->wall_impulse[w][0];
      *p++ = t->wall_impulse[w][1];
    }
  *p++ = (double) t->overlaps_fixed;
  *p++ = t->dissipated;
  for (int k = 0; k < 4; k++)
    *p++ = t->virial[k];
  *p++ = (double) t->tc_elastic;
}

void
tally_unpack (couette_tally *t, const double v[TALLY_PACKED])
{
  const double *p = v;
  t->events = (uint64_t) *p++;
  t->collisions = (uint64_t) *p++;
  for (int w = 0; w < 2; w++)
    {
      t->wall_collisions[w] = (uint64_t) *p++;
      t->backstop_collisions[w] = (uint64_t) *p++;
      t->wall_sequences[w] = (uint64_t) *p++;
      t->wall_work[w] = *p++;
      t->wall_impulse[w][0] = *p++;
      t->wall_impulse[w][1] = *p++;
    }
  t->overlaps_fixed = (uint64_t) *p++;
  t->dissipated = *p++;
  for (int k = 0; k < 4; k++)
    t->virial[k] = *p++;
  t->tc_elastic = (uint64_t) *p++;
}

void
tally_add (couette_tally *dst, const couette_tally *src)
{
  double a[TALLY_PACKED], b[TALLY_PACKED];
  tally_pack (dst, a);
  tally_pack (src, b);
  for (int k = 0; k < TALLY_PACKED; k++)
    a[k] += b[k];
  tally_unpack (dst, a);
}

void
tally_reset (couette_tally *t)
{
  memset (t, 0, sizeof *t);
}
