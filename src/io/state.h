/* couette io: a store (field.h) over an HDF5 group -- how a state's
 * fields become attributes and datasets, and back.
 *
 * Two kinds: a state's store (h5_store_create) keeps scalars as
 * attributes, the bookkeeping that only --resume, `couette merge` and
 * init.placement = restart read back (/state, /checkpoint, /observe,
 * /run, /part, /members, and the parameters in /scene); a results store
 * (h5_results_create) writes them as 0-D datasets (io/h5.h
 * h5_write_scalar), which the layout tables give units and descriptions.
 * Both read either form.  */
#ifndef COUETTE_IO_STATE_H
#define COUETTE_IO_STATE_H

#include "field.h"
#include "io/file.h"

/* A store over group GROUP of OUT (made if need be), or of the couette
 * file PATH (for reading); NULL on failure.  h5_store_close releases it
 * (NULL is fine). */
couette_store *h5_store_create (h5out *out, const char *group, couette_status *status);
couette_store *h5_results_create (h5out *out, const char *group, couette_status *status);
couette_store *h5_store_open (const char *path, const char *group, couette_status *status);
void h5_store_close (couette_store *store);

#endif
