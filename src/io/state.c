/* couette io: fields in an HDF5 group (see state.h).  Vectors and
 * matrices are datasets, 32-bit integers stored as 64-bit ones; scalars
 * and counts are double and integer attributes in a state's store, 0-D
 * datasets in a results store; either form is read back. */
#include <config.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <hdf5.h>
#include "io/state.h"
#include "io/h5.h"

static int
put_ints (hid_t group, const couette_field *f, couette_status *status)
{
  const int32_t *v = f->pointer;
  int64_t *wide = malloc ((f->count ? f->count : 1) * sizeof *wide);
  if (!wide)
    return couette_fail (status, COUETTE_ENOMEM, "state: no memory to save %s", f->name);
  for (size_t i = 0; i < f->count; i++)
    wide[i] = v[i];
  int rc = h5_write_ivector (group, f->name, wide, f->count, status);
  free (wide);
  return rc;
}

static int
put_bytes (hid_t group, const couette_field *f, couette_status *status)
{
  hsize_t size = f->count;
  hid_t space = H5Screate_simple (1, &size, NULL);
  hid_t set = space < 0 ? -1 : H5Dcreate2 (group, f->name, H5T_NATIVE_UINT8, space,
                                           H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
  herr_t err = set < 0 ? -1 : H5Dwrite (set, H5T_NATIVE_UINT8, H5S_ALL, H5S_ALL,
                                        H5P_DEFAULT, f->pointer);
  if (set >= 0)
    H5Dclose (set);
  if (space >= 0)
    H5Sclose (space);
  if (err < 0)
    return couette_fail (status, COUETTE_EIO, "state: cannot write %s", f->name);
  return 0;
}

static int
put_fields (hid_t group, int results, const couette_field *fields, size_t n,
            couette_status *status)
{
  for (size_t k = 0; k < n; k++)
    {
      const couette_field *f = &fields[k];
      int rc = 0;
      switch (f->type)
        {
        case FIELD_SCALAR:
          rc = (results ? h5_write_scalar : h5_write_attr_double)
                 (group, f->name, *(const double *) f->pointer, status);
          break;
        case FIELD_COUNT:
          rc = (results ? h5_write_scalar_int : h5_write_attr_int)
                 (group, f->name, (long long) *(const uint64_t *) f->pointer, status);
          break;
        case FIELD_TEXT:
          rc = h5_write_attr_string (group, f->name, f->pointer, status);
          break;
        case FIELD_DOUBLE:
          rc = f->cols ? h5_write_matrix (group, f->name, f->pointer,
                                          f->count / f->cols, f->cols, status)
                       : h5_write_vector (group, f->name, f->pointer, f->count, status);
          break;
        case FIELD_INT32:
          rc = put_ints (group, f, status);
          break;
        case FIELD_BYTES:
          rc = put_bytes (group, f, status);
          break;
        }
      if (rc)
        return status->code;
    }
  return 0;
}

static int
store_put (void *ctx, const couette_field *fields, size_t n, couette_status *status)
{
  return put_fields (*(hid_t *) ctx, 0, fields, n, status);
}

static int
results_put (void *ctx, const couette_field *fields, size_t n, couette_status *status)
{
  return put_fields (*(hid_t *) ctx, 1, fields, n, status);
}

/* Values of dataset NAME, or the bytes (with the NUL) of text
 * attribute NAME. */
static long
store_count (void *ctx, const char *name, couette_status *status)
{
  hid_t group = *(hid_t *) ctx;
  if (H5Aexists (group, name) > 0)
    {
      char *text = NULL;
      if (h5_read_attr_string (group, ".", name, &text, status))
        return -1;
      long size = (long) strlen (text) + 1;
      free (text);
      return size;
    }
  hid_t set = H5Lexists (group, name, H5P_DEFAULT) > 0
              ? H5Dopen2 (group, name, H5P_DEFAULT) : -1;
  if (set < 0)
    {
      couette_fail (status, COUETTE_EFORMAT, "state: no dataset %s", name);
      return -1;
    }
  hid_t space = H5Dget_space (set);
  hssize_t have = H5Sget_simple_extent_npoints (space);
  H5Sclose (space);
  H5Dclose (set);
  return (long) have;
}

/* Dataset F->name, which must hold F->count values, into F->pointer. */
static int
get_dataset (hid_t group, const couette_field *f, hid_t type, couette_status *status)
{
  if (H5Aexists (group, f->name) > 0)
    return couette_fail (status, COUETTE_EFORMAT, "state: %s is not a dataset", f->name);
  long have = store_count (&group, f->name, status);
  if (have < 0)
    return status->code;
  if ((size_t) have != f->count)
    return couette_fail (status, COUETTE_EFORMAT, "state: %s holds %ld values, expected %zu",
                         f->name, have, f->count);
  if (!f->count)
    return 0;
  hid_t set = H5Dopen2 (group, f->name, H5P_DEFAULT);
  herr_t err = H5Dread (set, type, H5S_ALL, H5S_ALL, H5P_DEFAULT, f->pointer);
  H5Dclose (set);
  if (err < 0)
    return couette_fail (status, COUETTE_EFORMAT, "state: cannot read %s", f->name);
  return 0;
}

static int
get_text (hid_t group, const couette_field *f, couette_status *status)
{
  char *text = NULL;
  if (!f->count)
    return 0;
  if (h5_read_attr_string (group, ".", f->name, &text, status))
    return status->code;
  snprintf (f->pointer, f->count, "%s", text);
  free (text);
  return 0;
}

static int
store_get (void *ctx, const couette_field *fields, size_t n, couette_status *status)
{
  hid_t group = *(hid_t *) ctx;
  for (size_t k = 0; k < n; k++)
    {
      const couette_field *f = &fields[k];
      double v;
      int rc = 0;
      switch (f->type)
        {
        case FIELD_SCALAR:
          rc = h5_read_scalar (group, ".", f->name, f->pointer, status);
          break;
        case FIELD_COUNT:
          /* exact: counts stay below 2^53 */
          if (!(rc = h5_read_scalar (group, ".", f->name, &v, status)))
            *(uint64_t *) f->pointer = (uint64_t) v;
          break;
        case FIELD_TEXT:
          rc = get_text (group, f, status);
          break;
        case FIELD_DOUBLE:
          rc = get_dataset (group, f, H5T_NATIVE_DOUBLE, status);
          break;
        case FIELD_INT32:
          rc = get_dataset (group, f, H5T_NATIVE_INT32, status);
          break;
        case FIELD_BYTES:
          rc = get_dataset (group, f, H5T_NATIVE_UINT8, status);
          break;
        }
      if (rc)
        return status->code;
    }
  return 0;
}

couette_store
h5_store (hid_t *group)
{
  couette_store store = { group, store_put, store_get, store_count };
  return store;
}

static couette_store
results_store (hid_t *group)
{
  couette_store store = { group, results_put, store_get, store_count };
  return store;
}

/* A store with its own group (and file, when it opened one). */
typedef struct
{
  couette_store store;
  hid_t file, group;
} owned_store;

static couette_store *
owned (hid_t file, hid_t group, int results, const char *name, couette_status *status)
{
  owned_store *o = malloc (sizeof *o);
  if (!o)
    {
      couette_fail (status, COUETTE_ENOMEM, "state: out of memory for %s", name);
      if (group >= 0)
        H5Gclose (group);
      if (file >= 0)
        h5in_close (file);
      return NULL;
    }
  o->file = file;
  o->group = group;
  o->store = results ? results_store (&o->group) : h5_store (&o->group);
  return &o->store;
}

static couette_store *
create (h5out *out, const char *group, int results, couette_status *status)
{
  hid_t g = strcmp (group, "/") ? h5out_group (out, group, status)
                                : H5Gopen2 (h5out_root (out), "/", H5P_DEFAULT);
  if (g < 0)
    couette_fail (status, COUETTE_EIO, "cannot open group %s", group);
  return g < 0 ? NULL : owned (-1, g, results, group, status);
}

couette_store *
h5_store_create (h5out *out, const char *group, couette_status *status)
{
  return create (out, group, 0, status);
}

couette_store *
h5_results_create (h5out *out, const char *group, couette_status *status)
{
  return create (out, group, 1, status);
}

couette_store *
h5_store_open (const char *path, const char *group, couette_status *status)
{
  hid_t file = h5in_open (path, status);
  if (file < 0)
    return NULL;
  hid_t g = H5Gopen2 (file, group, H5P_DEFAULT);
  if (g < 0)
    {
      h5in_close (file);
      couette_fail (status, COUETTE_EFORMAT, "%s: no %s group", path, group);
      return NULL;
    }
  return owned (file, g, 0, group, status);
}

void
h5_store_close (couette_store *store)
{
  if (!store)
    return;
  owned_store *o = (owned_store *) store;
  H5Gclose (o->group);
  if (o->file >= 0)
    h5in_close (o->file);
  free (o);
}
