/* couette: one HDF5 group from a table of columns and scalars, so that a
 * command writes its results without naming HDF5 types.  The kinetic
 * commands (jr, stability) write their groups this way. */
#ifndef COUETTE_IO_H5GROUP_H
#define COUETTE_IO_H5GROUP_H

#include <stddef.h>
#include "io/file.h"
#include "status.h"

/* A dataset: ROWS values (COLS = 0 or 1) or a ROWS x COLS row-major
 * matrix. */
typedef struct
{
  const char *name;
  const double *data;
  size_t rows, cols;
} h5_column;

/* A scalar result (a double attribute), or a string attribute when TEXT
 * is not NULL. */
typedef struct
{
  const char *name;
  double value;
  const char *text;
} h5_scalar;

static inline h5_scalar
h5_number (const char *name, double value)
{
  h5_scalar s = { name, value, NULL };
  return s;
}

static inline h5_scalar
h5_text (const char *name, const char *text)
{
  h5_scalar s = { name, 0.0, text };
  return s;
}

/* Write group PATH of OUT with its datasets and attributes. */
int h5_write_group (h5out *out, const char *path, const h5_column *columns,
                    size_t n_columns, const h5_scalar *scalars,
                    size_t n_scalars, couette_status *status);

/* Create FILE with provenance PROV, write one group, and commit it (or
 * leave no file on failure). */
int h5_write_group_file (const char *file, const h5_provenance *prov,
                         const char *path, const h5_column *columns,
                         size_t n_columns, const h5_scalar *scalars,
                         size_t n_scalars, couette_status *status);

#endif
