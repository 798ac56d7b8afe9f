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

typedef struct walls walls;

walls *walls_alloc (couette_status *status);
void walls_sample (walls *w, double t, const couette_tally *tally);
/* The next sample opens a new measurement. */
void walls_restart (walls *w);
int walls_write (const walls *w, const couette_store *store, couette_status *status);
int walls_save (const walls *w, const couette_store *store, couette_status *status);
int walls_load (walls *w, const couette_store *store, couette_status *status);
void walls_free (walls *w);

#endif
