/* couette io: a store (field.h) over an HDF5 group -- how a state's
 * fields become attributes and datasets, and back.  */
#ifndef COUETTE_IO_STATE_H
#define COUETTE_IO_STATE_H

#include <hdf5.h>
#include "field.h"

/* A store that keeps fields in the open group *GROUP. */
couette_store h5_store (hid_t *group);

#endif
