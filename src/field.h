/* couette: a state as a table of fields, and the store that keeps one.
 *
 * An engine publishes what an exact continuation needs as rows
 * {name, type, pointer, count} and hands them to a couette_store; the
 * store decides where they go (io/state.h: an HDF5 group; ensemble.c: a
 * copy in memory).  So no engine knows the file format, and io/ knows no
 * engine.  */
#ifndef COUETTE_FIELD_H
#define COUETTE_FIELD_H

#include <stddef.h>
#include "status.h"

typedef enum
{
  FIELD_SCALAR,   /* one double (an HDF5 attribute) */
  FIELD_COUNT,    /* one uint64_t (an HDF5 integer attribute) */
  FIELD_TEXT,     /* a NUL-terminated string; COUNT: the buffer's size
                     when loading (a longer one is cut), 0: saved only */
  FIELD_DOUBLE,   /* COUNT doubles */
  FIELD_INT32,    /* COUNT int32_t (stored as 64-bit integers) */
  FIELD_BYTES     /* COUNT raw bytes (an RNG's state) */
} field_type;

typedef struct
{
  const char *name;
  field_type type;
  void *pointer;
  size_t count;   /* values; ROWS x COLS for a matrix */
  size_t cols;    /* 0: a vector */
} couette_field;

typedef struct
{
  void *ctx;
  /* Keep the N fields. */
  int (*put) (void *ctx, const couette_field *fields, size_t n,
              couette_status *status);
  /* Fill the N fields' buffers; each must hold exactly COUNT values. */
  int (*get) (void *ctx, const couette_field *fields, size_t n,
              couette_status *status);
  /* The number of values kept under NAME (for fields whose length the
   * state does not fix; for text, its bytes with the NUL), or -1 with
   * STATUS filled. */
  long (*count) (void *ctx, const char *name, couette_status *status);
} couette_store;

/* One field into STORE: a scalar, a count, a vector of N doubles, a
 * ROWS x COLS matrix (row-major). */
int store_scalar (const couette_store *store, const char *name, double value,
                  couette_status *status);
int store_int (const couette_store *store, const char *name, long long value,
               couette_status *status);
int store_vector (const couette_store *store, const char *name,
                  const double *data, size_t n, couette_status *status);
int store_matrix (const couette_store *store, const char *name,
                  const double *data, size_t rows, size_t cols,
                  couette_status *status);

#endif
