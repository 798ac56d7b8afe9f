/* couette io: the file layout -- every dataset the commands write, with
 * its units, description and the datasets it is plotted against (HDF5
 * dimension scales), and every scalar result (a 0-D dataset) with its
 * units and description, one table per writer (io/layout_tables.c).
 *
 * h5out_commit writes each dataset's `units` and `description`
 * attributes and attaches its dimension scales from these tables, so a
 * file read with h5py or h5dump explains itself; the manual's file-layout
 * section is checked against the same tables (tests/file-layout.sh).
 * Units are products of the scene's units (manual, Conventions): L
 * length, M mass, T time; "1" a pure number or a count.  */
#ifndef COUETTE_IO_LAYOUT_H
#define COUETTE_IO_LAYOUT_H

#include <stddef.h>

typedef struct
{
  const char *name;         /* dataset name in its group */
  const char *units;
  const char *description;
  /* the scale of dimension 0 and 1: a dataset of the same group (NULL:
   * none); attached where its length equals that dimension's */
  const char *scale[2];
} h5_layout_row;

typedef struct
{
  const char *group;        /* "/profiles"; a glob (fnmatch) for numbered groups */
  const char *writer;       /* the command and option that write it */
  const h5_layout_row *rows;
  size_t n_rows;
  /* 1: each row NAME (dataset or scalar) also stands for NAME_err,
   * NAME_err_tau and NAME_err_converged (Error bars in the manual) */
  int has_errors;
  const h5_layout_row *scalars;   /* the scalar results (no scales) */
  size_t n_scalars;
} h5_layout_group;

/* Every group's table. */
const h5_layout_group *h5_layout_groups (size_t *n);

/* The row for dataset NAME of GROUP; for an error column the row of its
 * value, with *SUFFIX its suffix ("_err", ...; "" for the value itself).
 * NULL when no table documents it. */
const h5_layout_row *h5_layout_find (const char *group, const char *name,
                                     const char **suffix);
/* The same for scalar result NAME of GROUP. */
const h5_layout_row *h5_layout_find_scalar (const char *group, const char *name,
                                            const char **suffix);

#endif
