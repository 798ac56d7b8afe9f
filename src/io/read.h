/* couette io: reading a couette file by path, naming no HDF5 type -- for
 * the commands that read files (info, export, diffusion) and the
 * benchmarks.  */
#ifndef COUETTE_IO_READ_H
#define COUETTE_IO_READ_H

#include <stddef.h>
#include "status.h"

typedef struct h5file h5file;

/* Open PATH, refusing files that are not couette files; NULL with a
 * message naming the file.  h5file_close accepts NULL. */
h5file *h5file_open (const char *path, couette_status *status);
void h5file_close (h5file *file);
/* 1 if object PATH (e.g. "/transport/t") exists. */
int h5file_has (h5file *file, const char *path);
/* A 1-D or 2-D double dataset; *DATA is malloc'd, *ROWS x *COLS (COLS = 1
 * for a vector). */
int h5file_read (h5file *file, const char *path, double **data, size_t *rows,
                 size_t *cols, couette_status *status);

/* The scalar result NAME of GROUP ("/" or "/a/b"): its 0-D dataset, or
 * its attribute (format 2 files; io/h5.h h5_write_scalar). */
int h5file_scalar (h5file *file, const char *group, const char *name,
                   double *value, couette_status *status);

/* Row ROW of a 2-D double dataset (a snapshot of /snapshots/x, say),
 * read alone: *DATA malloc'd, *N values. */
int h5file_read_row (h5file *file, const char *path, size_t row, double **data,
                     size_t *n, couette_status *status);

/* Each scalar of each group -- its 0-D datasets and number attributes
 * together, so that a format 2 file lists as a format 3 one -- groups and
 * names in name order: VISIT (CTX, GROUP, NAME, TEXT), GROUP "/" or
 * "/a/b", numbers as text (%lld for integers, %.17g for doubles);
 * STRINGS = 1: the string attributes instead of the numbers. */
typedef void (*h5file_visit) (void *ctx, const char *group, const char *name,
                              const char *text);
int h5file_scalars (h5file *file, int strings, h5file_visit visit, void *ctx,
                    couette_status *status);

/* One object of a file, as `couette ls` shows it. */
typedef struct
{
  const char *path;    /* "/" or "/a/b" */
  int is_group;
  int rank;            /* datasets: the number of dimensions (up to 8
                          given); 0 for a scalar */
  unsigned long long dims[8];
  const char *units;   /* datasets: the units attribute, NULL if none */
} h5file_entry;
typedef void (*h5file_list_visit) (void *ctx, const h5file_entry *entry);
/* Every group and dataset, in name order (a group before its members). */
int h5file_list (h5file *file, h5file_list_visit visit, void *ctx,
                 couette_status *status);

#endif
