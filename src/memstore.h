/* couette: a store (field.h) that keeps copies of the fields in memory --
 * a state to go back to, such as the base state of the ensemble members,
 * without a file.  */
#ifndef COUETTE_MEMSTORE_H
#define COUETTE_MEMSTORE_H

#include "field.h"

typedef struct memstore memstore;

memstore *memstore_alloc (couette_status *status);
void memstore_free (memstore *m);
/* The store interface over M. */
couette_store memstore_store (memstore *m);
/* The values kept under NAME, a FIELD_DOUBLE field (changing them changes
 * what the next get gives), and their number in *N; NULL if none. */
double *memstore_doubles (memstore *m, const char *name, size_t *n);

#endif
