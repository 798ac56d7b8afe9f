/* couette: HDF5 helpers on HDF5 ids, for io/ and the commands that write
 * their own groups (files themselves: io/file.h).
 *
 * Reading: h5in_open refuses files that are not HDF5 or carry no couette
 * provenance, with a message naming the file, instead of crashing.  */
#ifndef COUETTE_IO_H5_H
#define COUETTE_IO_H5_H

#include <stddef.h>
#include <stdint.h>
#include <hdf5.h>
#include "status.h"
#include "field.h"
#include "io/file.h"

/* Root group id, for writing. */
hid_t h5out_root (h5out *out);
/* Create (or open) a group by path, e.g. "/profiles"; parents made too.
 * The caller closes it with H5Gclose. Negative on failure. */
hid_t h5out_group (h5out *out, const char *path, couette_status *status);

/* Writers on any location (group or file id).  All return 0 or a status. */
int h5_write_attr_double (hid_t loc, const char *name, double value,
                          couette_status *status);
int h5_write_attr_int (hid_t loc, const char *name, long long value,
                       couette_status *status);
int h5_write_attr_string (hid_t loc, const char *name, const char *value,
                          couette_status *status);
/* A 1-D double dataset of length N. */
int h5_write_vector (hid_t loc, const char *name, const double *data,
                     size_t n, couette_status *status);
/* A 2-D double dataset, ROWS x COLS, row-major. */
int h5_write_matrix (hid_t loc, const char *name, const double *data,
                     size_t rows, size_t cols, couette_status *status);
/* A 1-D int64 dataset. */
int h5_write_ivector (hid_t loc, const char *name, const int64_t *data,
                      size_t n, couette_status *status);
/* A scalar result NAME of group LOC (what `couette info` prints): a 0-D
 * dataset, as H5MD and netCDF-4 store a fixed value, so that it carries
 * units and a description like any dataset.  Where LOC already has a
 * dataset NAME (a point scan's kx, /global's convergence: its first row),
 * HDF5's one name per group leaves the scalar a double attribute of LOC,
 * whose units are that dataset's.  Format 2 files held every scalar as an
 * attribute. */
int h5_write_scalar (hid_t loc, const char *name, double value,
                     couette_status *status);
/* An integer scalar result (an error's _err_converged flag). */
int h5_write_scalar_int (hid_t loc, const char *name, long long value,
                         couette_status *status);

/* Units, descriptions and dimension scales from the layout tables
 * (io/layout.h) on every dataset of FILE they document; h5out_commit
 * calls it. */
int h5_layout_apply (hid_t file, couette_status *status);
/* A format 2 FILE (scalar results as attributes) brought to the present
 * version before it is amended: each attribute that the layout tables
 * list as a scalar becomes its 0-D dataset, and format_version is
 * raised; files of other versions are left as they are. */
int h5_layout_upgrade (hid_t file, couette_status *status);

/* Reading. */
hid_t h5in_open (const char *path, couette_status *status);
void h5in_close (hid_t file);
/* Read a 1-D or 2-D double dataset; *DATA is malloc'd, *ROWS x *COLS
 * (COLS = 1 for a vector). */
int h5_read_dataset (hid_t file, const char *path, double **data,
                     size_t *rows, size_t *cols, couette_status *status);
/* Read a dataset that must hold exactly N doubles into OUT (the caller's
 * buffer); any other size is a COUETTE_EFORMAT error naming both sizes. */
int h5_read_exact (hid_t loc, const char *path, size_t n, double *out,
                   couette_status *status);
int h5_read_attr_double (hid_t loc, const char *obj, const char *name,
                         double *value, couette_status *status);
/* Scalar result NAME of group OBJ: its 0-D dataset, or its attribute (a
 * format 2 file, or a name that a dataset of OBJ takes). */
int h5_read_scalar (hid_t loc, const char *obj, const char *name,
                    double *value, couette_status *status);
/* 1 if object ID is a 0-D (scalar) dataset. */
int h5_is_scalar_set (hid_t id);
/* *VALUE is malloc'd. */
int h5_read_attr_string (hid_t loc, const char *obj, const char *name,
                         char **value, couette_status *status);
int h5_has (hid_t file, const char *path);
/* A string attribute's text (variable or fixed length), malloc'd; NULL
 * if ATTR holds no string. */
char *h5_attr_text (hid_t attr);

/* A store (field.h) that keeps fields in the open group *GROUP
 * (io/state.c). */
couette_store h5_store (hid_t *group);


#endif
