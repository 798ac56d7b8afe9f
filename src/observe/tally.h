/* couette: a tally (observe/frame.h) as a flat vector of doubles, the form
 * checkpoints, saved states and ensemble workers store it in.  Counts are
 * exact in a double up to 2^53. */
#ifndef COUETTE_OBSERVE_TALLY_H
#define COUETTE_OBSERVE_TALLY_H

#include "observe/frame.h"

/* events, collisions; per wall: collisions, backstop collisions,
 * sequences, work, impulse x, y; overlaps fixed; dissipated; virial[4] */
#define TALLY_PACKED 20

void tally_pack (const couette_tally *t, double v[TALLY_PACKED]);
void tally_unpack (couette_tally *t, const double v[TALLY_PACKED]);
/* DST += SRC, field by field. */
void tally_add (couette_tally *dst, const couette_tally *src);

#endif
