/* couette: a group from a table (see h5group.h). */
#include <config.h>
#include "io/h5group.h"
#include "io/h5.h"

int
h5_write_group (h5out *out, const char *path, const h5_column *columns,
                size_t n_columns, const h5_scalar *scalars, size_t n_scalars,
                couette_status *status)
{
  hid_t g = h5out_group (out, path, status);
  size_t i;
  int rc = 0;
  if (g < 0)
    return status->code;
  for (i = 0; i < n_columns && !rc; i++)
    rc = columns[i].cols > 1
           ? h5_write_matrix (g, columns[i].name, columns[i].data,
                              columns[i].rows, columns[i].cols, status)
           : h5_write_vector (g, columns[i].name, columns[i].data,
                              columns[i].rows, status);
  for (i = 0; i < n_scalars && !rc; i++)
    rc = scalars[i].text
           ? h5_write_attr_string (g, scalars[i].name, scalars[i].text, status)
           : h5_write_scalar (g, scalars[i].name, scalars[i].value, status);
  H5Gclose (g);
  return rc;
}

int
h5_write_group_file (const char *file, const h5_provenance *prov,
                     const char *path, const h5_column *columns,
                     size_t n_columns, const h5_scalar *scalars,
                     size_t n_scalars, couette_status *status)
{
  h5out *out = h5out_create (file, prov, status);
  int rc;
  if (!out)
    return status->code;
  if ((rc = h5_write_group (out, path, columns, n_columns, scalars, n_scalars,
                            status)))
    {
      h5out_abort (out);
      return rc;
    }
  return h5out_commit (out, status);
}
