/* couette: observer state in checkpoints (see checkpoint.h). */
#include <config.h>
#include "observe/checkpoint.h"

#include <stdlib.h>
#include <string.h>
#include "io/h5.h"

int
checkpoint_put (hid_t group, const char *name, const double *data, size_t n,
                couette_status *status)
{
  return h5_write_vector (group, name, data, n, status);
}

int
checkpoint_get_alloc (hid_t group, const char *name, double **data, size_t *n,
                      couette_status *status)
{
  size_t rows, cols;
  int rc = h5_read_dataset (group, name, data, &rows, &cols, status);
  if (rc)
    return couette_context (status, "checkpoint of the observers: ");
  *n = rows * cols;
  return 0;
}

int
checkpoint_get (hid_t group, const char *name, double *data, size_t n,
                couette_status *status)
{
  double *buf;
  size_t got = 0;
  int rc = checkpoint_get_alloc (group, name, &buf, &got, status);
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
