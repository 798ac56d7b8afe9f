/* couette: what happened at each wall during the measurement.
 *
 * Per wall (index 0 lower, 1 upper), differences of the engine's tally
 * over the measured time (summed over ensemble members):
 *   collisions   disk-wall-disk collisions
 *   sequences    a disk hitting two different wall disks of the same wall
 *                with no other collision in between (Sec. V)
 *   backstop     collisions with the flat backstop wall
 *   work         work done by the wall on the gas
 *   impulse      momentum given to the gas, (x, y) per wall
 * and the measured time as attribute time.  */
#ifndef COUETTE_OBSERVE_WALLS_H
#define COUETTE_OBSERVE_WALLS_H

#include "field.h"
#include "status.h"
#include "frame.h"
#include "tally.h"

typedef struct observe_walls observe_walls;

observe_walls *observe_walls_alloc (couette_status *status);
void observe_walls_sample (observe_walls *w, double t, const couette_tally *tally);
/* The next sample opens a new measurement. */
void observe_walls_restart (observe_walls *w);
int observe_walls_write (const observe_walls *w, const couette_store *store, couette_status *status);
void observe_walls_free (observe_walls *w);

#endif
