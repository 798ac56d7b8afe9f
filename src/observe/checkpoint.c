/* couette: observer state in checkpoints (see checkpoint.h). */
#include <config.h>
#include "observe/checkpoint.h"

#include <stdlib.h>
#include <string.h>

int
observe_checkpoint_put (const couette_store *store, const char *name, const double *data, size_t n,
                couette_status *status)
{
  return store_vector (store, name, data, n, status);
}

int
observe_checkpoint_get_alloc (const couette_store *store, const char *name, double **data, size_t *n,
                      couette_status *status)
{
  long count = store->count (store->ctx, name, status);
  if (count < 0)
    return couette_context (status, "checkpoint of the observers: ");
  *n = (size_t) count;
  if (!(*data = malloc ((*n ? *n : 1) * sizeof **data)))
    return couette_fail (status, COUETTE_ENOMEM, "checkpoint of the observers: "
                         "no memory for %s", name);
  couette_field f = { name, FIELD_DOUBLE, *data, *n, 0 };
  if (store->get (store->ctx, &f, 1, status))
    {
      free (*data);
      *data = NULL;
      return couette_context (status, "checkpoint of the observers: ");
    }
  return 0;
}

int
observe_checkpoint_get (const couette_store *store, const char *name, double *data, size_t n,
                couette_status *status)
{
  double *buf;
  size_t got = 0;
  int rc = observe_checkpoint_get_alloc (store, name, &buf, &got, status);
  if (rc)
    return rc;
  if (got != n)
    {
      free (buf);
      return couette_fail (status, COUETTE_EFORMAT,
                           "checkpoint of the observers: %s has %zu values, "
                           "this scene needs %zu (a checkpoint of another scene?)",
                           name, got, n);
    }
  memcpy (data, buf, n * sizeof *data);
  free (buf);
  return 0;
}
