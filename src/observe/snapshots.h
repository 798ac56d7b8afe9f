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

typedef struct snapshots snapshots;

/* Room for COUNT snapshots of N disks. */
snapshots *snapshots_alloc (size_t count, size_t n, couette_status *status);
int snapshots_take (snapshots *s, const couette_frame *frame, couette_status *status);
size_t snapshots_taken (const snapshots *s);
/* /snapshots/NNNNNN groups in OUT. */
int snapshots_write (const snapshots *s, h5out *out, couette_status *status);
int snapshots_save (const snapshots *s, const couette_store *store, couette_status *status);
int snapshots_load (snapshots *s, const couette_store *store, couette_status *status);
void snapshots_free (snapshots *s);

#endif
