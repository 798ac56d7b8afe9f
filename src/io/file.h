/* couette io: files written atomically, with provenance -- the part of
 * the HDF5 layer that names no HDF5 type.
 *
 * A file is written under a temporary name beside its target and renamed
 * over the target only when it is complete (h5out_commit), so an
 * interrupted command leaves either the old file or a complete new one.
 * Every file carries provenance attributes on its root group: package
 * version, command line, creation time, seed and the scene text.  Its
 * groups are written through stores (io/state.h) and streams that grow
 * as a run goes (io/stream.h); io/h5.h has the lower-level writers on
 * HDF5 ids.  A run's output stays open under its temporary name for the
 * whole run; its checkpoints name that file (h5out_partial) so that a
 * resumed run goes on writing it (h5out_resume).  */
#ifndef COUETTE_IO_FILE_H
#define COUETTE_IO_FILE_H

#include <stddef.h>
#include <stdint.h>
#include "status.h"

typedef struct h5out h5out;

/* The version of the file layout (root attribute format_version), raised
 * when a path, a shape or a dataset's meaning changes: 3 stores scalar
 * results as 0-D datasets with units and descriptions; 2 has units,
 * descriptions, dimension scales, UTF-8 strings and a 2 x 2 pressure
 * tensor, its scalar results attributes; files without the attribute are
 * version 1. */
#define COUETTE_FORMAT_VERSION 3

/* Provenance recorded on the root of every file. */
typedef struct
{
  int argc;
  char **argv;             /* command line */
  uint64_t seed;           /* RNG seed, 0 if none */
  const char *scene_text;  /* may be NULL */
  const char *scene_path;  /* may be NULL */
} h5_provenance;

/* Create TARGET.tmp.XXXXXX beside TARGET and write provenance. */
h5out *h5out_create (const char *target, const h5_provenance *prov,
                     couette_status *status);
/* The existing couette file TARGET, to add groups to: a copy beside it
 * (with its mode) that h5out_commit renames over it.  A format 2 file is
 * brought to the present format first (its scalar results made 0-D
 * datasets), so that the amended file is of one format. */
h5out *h5out_amend (const char *target, couette_status *status);
/* The partial file PARTIAL (h5out_partial of an interrupted run, which a
 * checkpoint names) opened again, to go on writing it and commit it over
 * TARGET. */
h5out *h5out_resume (const char *target, const char *partial,
                     couette_status *status);
/* The temporary file's name. */
const char *h5out_partial (const h5out *out);
/* Everything written so far onto the disk (before a checkpoint that counts
 * it). */
int h5out_flush (h5out *out, couette_status *status);
/* Close, leaving the temporary file for a --resume (a checkpoint names
 * it).  Accepts NULL. */
void h5out_keep (h5out *out);
/* Remove group or dataset PATH if it is there (to write it anew). */
int h5out_remove (h5out *out, const char *path, couette_status *status);
/* Close the file and rename it over the target. */
int h5out_commit (h5out *out, couette_status *status);
/* Close and delete the temporary file (an error path). Accepts NULL. */
void h5out_abort (h5out *out);

/* Silence HDF5's own error-stack printing (we report through status). */
void h5_quiet (void);

#endif
