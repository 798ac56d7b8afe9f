/* couette io: datasets that grow by rows as a run goes -- snapshots and
 * time series appended to the open output file instead of held in memory.
 *
 * A stream is a set of datasets of one group, each [ROWS] or [ROWS, WIDTH]
 * doubles, chunked by rows, shuffled and deflated, extendible in ROWS;
 * every append adds one row to each.  Opening a stream whose datasets
 * exist (a resumed run's partial file) cuts them to the rows the
 * checkpoint counted, so rows written after it are dropped.  */
#ifndef COUETTE_IO_STREAM_H
#define COUETTE_IO_STREAM_H

#include <stddef.h>
#include "io/file.h"
#include "status.h"

typedef struct h5stream h5stream;

/* Datasets NAMES[0..N-1] of GROUP (made if need be) in OUT: dataset k has
 * WIDTHS[k] columns (0: a vector); existing ones are cut to KEPT rows.
 * CHUNK_ROWS rows make a chunk. */
h5stream *h5stream_open (h5out *out, const char *group, const char *const *names,
                         const size_t *widths, size_t n, size_t kept,
                         size_t chunk_rows, couette_status *status);
/* Append ROWS rows: VALUES[k] holds ROWS x WIDTHS[k] doubles (row-major). */
int h5stream_append (h5stream *s, const double *const *values, size_t rows,
                     couette_status *status);
/* Column K (a vector dataset) into OUT, which holds h5stream_rows doubles. */
int h5stream_read (h5stream *s, size_t k, double *out, couette_status *status);
size_t h5stream_rows (const h5stream *s);
/* Accepts NULL. */
void h5stream_close (h5stream *s);

#endif
