/* couette: snapshots of the whole state (Fig. 1 of the paper).
 *
 * observe.snapshots = S evenly spaced snapshots of a measurement of length
 * T, at t0 + k T / S, k = 0 .. S-1, written into the group /snapshots as
 * datasets t [S] and x, y, vx, vy, omega (with spins) [S, N], chunked by
 * snapshot and compressed.  x is folded into the box (0 <= x < Lx).
 * A run streams them into its output as they are taken (memory does not
 * grow with S, and checkpoints count them without copying them); an
 * ensemble's worker holds its member's in memory to hand them on.  */
#ifndef COUETTE_OBSERVE_SNAPSHOTS_H
#define COUETTE_OBSERVE_SNAPSHOTS_H

#include <stddef.h>
#include "field.h"
#include "status.h"
#include "io/state.h"
#include "frame.h"
#include "io/file.h"

typedef struct observe_snapshots observe_snapshots;

/* COUNT snapshots of N disks; ROUGH: with spins. */
observe_snapshots *observe_snapshots_alloc (size_t count, size_t n, int rough,
                                            couette_status *status);
/* From now on append each snapshot to /snapshots of OUT (those held in
 * memory first); datasets there already (a resumed run's partial output)
 * are cut to the snapshots taken. */
int observe_snapshots_stream (observe_snapshots *s, h5out *out, couette_status *status);
int observe_snapshots_take (observe_snapshots *s, const couette_frame *frame, couette_status *status);
size_t observe_snapshots_taken (const observe_snapshots *s);
/* The datasets in OUT complete (written now if held in memory) and
 * closed. */
int observe_snapshots_write (observe_snapshots *s, h5out *out, couette_status *status);
void observe_snapshots_free (observe_snapshots *s);

#endif
