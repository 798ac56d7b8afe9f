/* couette: saving an observer's accumulated sums in a checkpoint group.
 *
 * Every observer keeps its state as doubles (counts below 2^53 are exact
 * in a double), written as one vector dataset per array, so a resumed run
 * continues from the same bits.  */
#ifndef COUETTE_OBSERVE_CHECKPOINT_H
#define COUETTE_OBSERVE_CHECKPOINT_H

#include <stddef.h>
#include "field.h"
#include "status.h"

int observe_checkpoint_put (const couette_store *store, const char *name, const double *data,
                    size_t n, couette_status *status);
/* Read exactly N values (a different length is a checkpoint of another
 * scene: COUETTE_EFORMAT). */
int observe_checkpoint_get (const couette_store *store, const char *name, double *data, size_t n,
                    couette_status *status);
/* Read a vector of any length; *DATA is malloc'd. */
int observe_checkpoint_get_alloc (const couette_store *store, const char *name, double **data,
                          size_t *n, couette_status *status);

#endif
