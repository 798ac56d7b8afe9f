/* couette io: datasets that grow by rows as a run goes -- snapshots and
 * time series appended to the open output file instead of held in memory.
 *
 * A stream is a set of datasets of one group, each [ROWS] or [ROWS, WIDTH]
 * doubles, chunked by CHUNK rows, shuffled and deflated, extendible in
 * ROWS; every append adds one row to each.  Rows are gathered into whole
 * chunks and each chunk is written once, when it is full (or at
 * h5stream_finish), so nothing on the disk is ever rewritten: a checkpoint
 * counts the rows written and keeps the pending ones (fewer than a chunk)
 * itself.  Opening a stream whose datasets exist (a resumed run's partial
 * file) cuts them to the rows the checkpoint counted.  */
#ifndef COUETTE_IO_STREAM_H
#define COUETTE_IO_STREAM_H

#include <stddef.h>
#include "io/file.h"
#include "status.h"

typedef struct h5stream h5stream;

/* Datasets NAMES[0..N-1] of GROUP (made if need be) in OUT: dataset k has
 * WIDTHS[k] columns (0: a vector); existing ones are cut to WRITTEN rows.
 * CHUNK rows make a chunk. */
h5stream *h5stream_open (h5out *out, const char *group, const char *const *names,
                         const size_t *widths, size_t n, size_t written,
                         size_t chunk, couette_status *status);
/* Append one row: VALUES[k] holds WIDTHS[k] doubles (one for a vector). */
int h5stream_append (h5stream *s, const double *const *values, couette_status *status);
/* The pending rows (not yet written) into the file. */
int h5stream_finish (h5stream *s, couette_status *status);
/* All rows; rows in the file; the pending rows of dataset K (row-major,
 * h5stream_rows - h5stream_written of them). */
size_t h5stream_rows (const h5stream *s);
size_t h5stream_written (const h5stream *s);
const double *h5stream_pending (const h5stream *s, size_t k);
/* Every row of dataset K, a vector, into OUT (h5stream_rows doubles). */
int h5stream_read (h5stream *s, size_t k, double *out, couette_status *status);
/* Accepts NULL. */
void h5stream_close (h5stream *s);

#endif
