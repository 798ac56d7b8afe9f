/* couette: single fields into a store (see field.h). */
#include <config.h>
#include <stdint.h>
#include "field.h"

int
store_scalar (const couette_store *store, const char *name, double value,
              couette_status *status)
{
  couette_field f = { name, FIELD_SCALAR, &value, 1, 0 };
  return store->put (store->ctx, &f, 1, status);
}

int
store_int (const couette_store *store, const char *name, long long value,
           couette_status *status)
{
  uint64_t v = (uint64_t) value;
  couette_field f = { name, FIELD_COUNT, &v, 1, 0 };
  return store->put (store->ctx, &f, 1, status);
}

int
store_vector (const couette_store *store, const char *name, const double *data,
              size_t n, couette_status *status)
{
  couette_field f = { name, FIELD_DOUBLE, (void *) data, n, 0 };
  return store->put (store->ctx, &f, 1, status);
}

int
store_matrix (const couette_store *store, const char *name, const double *data,
              size_t rows, size_t cols, couette_status *status)
{
  couette_field f = { name, FIELD_DOUBLE, (void *) data, rows * cols, cols };
  return store->put (store->ctx, &f, 1, status);
}
