/* couette: the stripes across the channel that the profiles and the local
 * stress share: n = round(Ly / w), at least 1, of equal width Ly / n,
 * stripe 0 at the lower wall; a centre outside -Ly/2 .. Ly/2 counts in
 * the nearest end stripe. */
#ifndef COUETTE_OBSERVE_STRIPES_H
#define COUETTE_OBSERVE_STRIPES_H

#include <math.h>
#include <stddef.h>

typedef struct
{
  double ly, width;
  size_t n;
} observe_stripes;

static inline observe_stripes
observe_stripes_of (double ly, double width)
{
  long n = lround (ly / width);
  observe_stripes s = { ly, 0.0, n < 1 ? 1 : (size_t) n };
  s.width = ly / (double) s.n;
  return s;
}

static inline size_t
observe_stripe_at (const observe_stripes *s, double y)
{
  double k = floor ((y + s->ly / 2.0) / s->width);
  if (k < 0.0)
    return 0;
  if (k >= (double) s->n)
    return s->n - 1;
  return (size_t) k;
}

#endif
