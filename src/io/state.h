/* couette io: a store (field.h) over an HDF5 group -- how a state's
 * fields become attributes and datasets, and back.  */
#ifndef COUETTE_IO_STATE_H
#define COUETTE_IO_STATE_H

#include "field.h"
#include "io/file.h"

/* A store over group GROUP of OUT (made if need be), or of the couette
 * file PATH (for reading); NULL on failure.  h5_store_close releases it
 * (NULL is fine). */
couette_store *h5_store_create (h5out *out, const char *group, couette_status *status);
couette_store *h5_store_open (const char *path, const char *group, couette_status *status);
void h5_store_close (couette_store *store);

#endif
