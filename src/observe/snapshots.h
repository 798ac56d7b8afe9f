/* couette: snapshots of the whole state (Fig. 1 of the paper).
 *
 * observe.snapshots = S evenly spaced snapshots of a measurement of length
 * T, at t0 + k T / S, k = 0 .. S-1, written as groups /snapshots/NNNNNN
 * (NNNNNN = k, six digits) holding x, y, vx, vy, omega (with spins) and
 * the time as attribute t.  x is folded into the box (0 <= x < Lx).  */
#ifndef COUETTE_OBSERVE_SNAPSHOTS_H
#define COUETTE_OBSERVE_SNAPSHOTS_H

#include <stddef.h>
#include "field.h"
#include "status.h"
#include "io/state.h"
#include "frame.h"

typedef struct observe_snapshots observe_snapshots;

/* Room for COUNT snapshots of N disks. */
observe_snapshots *observe_snapshots_alloc (size_t count, size_t n, couette_status *status);
int observe_snapshots_take (observe_snapshots *s, const couette_frame *frame, couette_status *status);
size_t observe_snapshots_taken (const observe_snapshots *s);
/* /snapshots/NNNNNN groups in OUT. */
int observe_snapshots_write (const observe_snapshots *s, h5out *out, couette_status *status);
void observe_snapshots_free (observe_snapshots *s);

#endif
