/* couette io: reading couette files (see read.h). */
#include <config.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <hdf5.h>
#include "io/read.h"
#include "io/h5.h"

struct h5file
{
  hid_t id;
  char *path;
};

h5file *
h5file_open (const char *path, couette_status *status)
{
  h5file *f = malloc (sizeof *f);
  if (!f || !(f->path = strdup (path)))
    {
      free (f);
      couette_fail (status, COUETTE_ENOMEM, "%s: out of memory", path);
      return NULL;
    }
  if ((f->id = h5in_open (path, status)) < 0)
    {
      free (f->path);
      free (f);
      return NULL;
    }
  return f;
}

void
h5file_close (h5file *f)
{
  if (!f)
    return;
  h5in_close (f->id);
  free (f->path);
  free (f);
}

int
h5file_has (h5file *f, const char *path)
{
  return h5_has (f->id, path);
}

int
h5file_read (h5file *f, const char *path, double **data, size_t *rows,
             size_t *cols, couette_status *status)
{
  return h5_read_dataset (f->id, path, data, rows, cols, status);
}

int
h5file_scalar (h5file *f, const char *group, const char *name, double *value,
               couette_status *status)
{
  return h5_read_scalar (f->id, group, name, value, status);
}

int
h5file_read_row (h5file *f, const char *path, size_t row, double **data, size_t *n,
                 couette_status *status)
{
  *data = NULL;
  if (!h5_has (f->id, path))
    return couette_fail (status, COUETTE_EINVAL, "no dataset %s", path);
  hid_t set = H5Dopen2 (f->id, path, H5P_DEFAULT);
  hid_t space = set < 0 ? -1 : H5Dget_space (set);
  hsize_t dims[2];
  int rank = space < 0 ? -1 : H5Sget_simple_extent_ndims (space);
  int rc = 0;
  if (rank != 2)
    rc = couette_fail (status, COUETTE_EINVAL, "%s is not a matrix: no rows to pick", path);
  else if (H5Sget_simple_extent_dims (space, dims, NULL), row >= dims[0])
    rc = couette_fail (status, COUETTE_EINVAL, "%s: row %zu: allowed 0..%llu", path, row,
                       (unsigned long long) dims[0] - 1);
  else if (!(*data = malloc ((dims[1] ? dims[1] : 1) * sizeof **data)))
    rc = couette_fail (status, COUETTE_ENOMEM, "out of memory");
  else
    {
      hsize_t start[2] = { row, 0 }, count[2] = { 1, dims[1] };
      hid_t mem = H5Screate_simple (1, count + 1, NULL);
      if (H5Sselect_hyperslab (space, H5S_SELECT_SET, start, NULL, count, NULL) < 0
          || (dims[1] && H5Dread (set, H5T_NATIVE_DOUBLE, mem, space, H5P_DEFAULT, *data) < 0))
        rc = couette_fail (status, COUETTE_EFORMAT, "%s: row %zu cannot be read as numbers",
                           path, row);
      H5Sclose (mem);
      *n = dims[1];
    }
  if (rc)
    {
      free (*data);
      *data = NULL;
    }
  if (space >= 0)
    H5Sclose (space);
  if (set >= 0)
    H5Dclose (set);
  return rc;
}

/* A number (a 0-D dataset's or an attribute's) as text: %lld for
 * integers, %.17g for doubles; 0 if it holds none. */
static int
number_text (hid_t obj, int is_set, char *text, size_t size)
{
  hid_t space = is_set ? H5Dget_space (obj) : H5Aget_space (obj);
  hid_t type = is_set ? H5Dget_type (obj) : H5Aget_type (obj);
  H5T_class_t cls = H5Tget_class (type);
  int ok = 0;
  if (H5Sget_simple_extent_npoints (space) == 1)
    {
      long long i;
      double d;
      hid_t mem = cls == H5T_INTEGER ? H5T_NATIVE_LLONG : H5T_NATIVE_DOUBLE;
      void *v = cls == H5T_INTEGER ? (void *) &i : (void *) &d;
      herr_t err = cls != H5T_INTEGER && cls != H5T_FLOAT ? -1
                   : is_set ? H5Dread (obj, mem, H5S_ALL, H5S_ALL, H5P_DEFAULT, v)
                   : H5Aread (obj, mem, v);
      if (err >= 0)
        ok = (cls == H5T_INTEGER ? snprintf (text, size, "%lld", i)
                                 : snprintf (text, size, "%.17g", d)) > 0;
    }
  H5Tclose (type);
  H5Sclose (space);
  return ok;
}

/* One scalar of a group: its name and its text. */
typedef struct
{
  char *name, *text;
} named_text;

typedef struct
{
  int strings;
  named_text *v;
  size_t n, size;
  int failed;
} scalar_list;

static void
add_scalar (scalar_list *l, const char *name, const char *text)
{
  if (l->n == l->size)
    {
      size_t size = l->size ? 2 * l->size : 32;
      named_text *v = realloc (l->v, size * sizeof *v);
      if (!v)
        {
          l->failed = 1;
          return;
        }
      l->v = v;
      l->size = size;
    }
  if (!(l->v[l->n].name = strdup (name)) || !(l->v[l->n].text = strdup (text)))
    {
      free (l->v[l->n].name);
      l->failed = 1;
      return;
    }
  l->n++;
}

static herr_t
visit_attr (hid_t loc, const char *name, const H5A_info_t *info, void *data)
{
  scalar_list *l = data;
  hid_t attr = H5Aopen (loc, name, H5P_DEFAULT);
  if (attr < 0)
    return 0;
  if (l->strings)
    {
      char *s = h5_attr_text (attr);
      if (s)
        add_scalar (l, name, s);
      free (s);
    }
  else
    {
      char text[64];
      if (number_text (attr, 0, text, sizeof text))
        add_scalar (l, name, text);
    }
  H5Aclose (attr);
  return 0;
}

/* The 0-D datasets of group G: its scalar results (format 3). */
static void
add_scalar_sets (scalar_list *l, hid_t g)
{
  H5G_info_t gi;
  char name[256], text[64];
  if (H5Gget_info (g, &gi) < 0)
    return;
  for (hsize_t k = 0; k < gi.nlinks; k++)
    {
      if (H5Lget_name_by_idx (g, ".", H5_INDEX_NAME, H5_ITER_INC, k, name, sizeof name,
                              H5P_DEFAULT) < 0)
        continue;
      hid_t o = H5Oopen (g, name, H5P_DEFAULT);
      if (h5_is_scalar_set (o) && number_text (o, 1, text, sizeof text))
        add_scalar (l, name, text);
      if (o >= 0)
        H5Oclose (o);
    }
}

static int
by_name (const void *a, const void *b)
{
  return strcmp (((const named_text *) a)->name, ((const named_text *) b)->name);
}

typedef struct
{
  int strings;
  h5file_visit visit;
  void *ctx;
  int failed;
} walk;

/* Group NAME's scalars, attributes and 0-D datasets together, in name
 * order: a format 2 file (attributes) prints as a format 3 one. */
static herr_t
visit_group (hid_t obj, const char *name, const H5O_info_t *info, void *data)
{
  walk *w = data;
  char path[1024];
  if (info->type != H5O_TYPE_GROUP)
    return 0;
  if (!strcmp (name, "."))
    strcpy (path, "/");
  else
    snprintf (path, sizeof path, "/%s", name);
  scalar_list l = { w->strings, NULL, 0, 0, 0 };
  H5Aiterate_by_name (obj, name, H5_INDEX_NAME, H5_ITER_INC, NULL, visit_attr, &l,
                      H5P_DEFAULT);
  hid_t g = w->strings ? H5I_INVALID_HID : H5Gopen2 (obj, name, H5P_DEFAULT);
  if (g >= 0)
    {
      add_scalar_sets (&l, g);
      H5Gclose (g);
    }
  qsort (l.v, l.n, sizeof *l.v, by_name);
  for (size_t k = 0; k < l.n; k++)
    {
      w->visit (w->ctx, path, l.v[k].name, l.v[k].text);
      free (l.v[k].name);
      free (l.v[k].text);
    }
  free (l.v);
  w->failed |= l.failed;
  return 0;
}

int
h5file_scalars (h5file *f, int strings, h5file_visit visit, void *ctx,
                couette_status *status)
{
  walk w = { strings, visit, ctx, 0 };
  if (H5Ovisit2 (f->id, H5_INDEX_NAME, H5_ITER_INC, visit_group, &w,
                 H5O_INFO_BASIC) < 0)
    return couette_fail (status, COUETTE_EFORMAT, "%s: cannot walk the file (damaged?)",
                         f->path);
  if (w.failed)
    return couette_fail (status, COUETTE_ENOMEM, "%s: out of memory listing the scalars",
                         f->path);
  return 0;
}

typedef struct
{
  h5file_list_visit visit;
  void *ctx;
} lister;

static herr_t
list_object (hid_t obj, const char *name, const H5O_info_t *info, void *data)
{
  const lister *l = data;
  char path[1024];
  h5file_entry e = { path, info->type == H5O_TYPE_GROUP, 0, { 0 }, NULL };
  char *units = NULL;
  if (info->type != H5O_TYPE_GROUP && info->type != H5O_TYPE_DATASET)
    return 0;
  snprintf (path, sizeof path, "/%s", strcmp (name, ".") ? name : "");
  if (!e.is_group)
    {
      hid_t set = H5Dopen2 (obj, name, H5P_DEFAULT);
      hid_t space = set < 0 ? -1 : H5Dget_space (set);
      hsize_t dims[H5S_MAX_RANK];
      int rank = space < 0 ? -1 : H5Sget_simple_extent_dims (space, dims, NULL);
      for (int k = 0; k < rank && k < 8; k++)
        e.dims[k] = dims[k];
      e.rank = rank < 0 ? 0 : rank > 8 ? 8 : rank;
      if (set >= 0 && H5Aexists (set, "units") > 0)
        {
          hid_t attr = H5Aopen (set, "units", H5P_DEFAULT);
          units = attr < 0 ? NULL : h5_attr_text (attr);
          if (attr >= 0)
            H5Aclose (attr);
        }
      e.units = units;
      if (space >= 0)
        H5Sclose (space);
      if (set >= 0)
        H5Dclose (set);
    }
  l->visit (l->ctx, &e);
  free (units);
  return 0;
}

int
h5file_list (h5file *f, h5file_list_visit visit, void *ctx, couette_status *status)
{
  lister l = { visit, ctx };
  if (H5Ovisit2 (f->id, H5_INDEX_NAME, H5_ITER_INC, list_object, &l,
                 H5O_INFO_BASIC) < 0)
    return couette_fail (status, COUETTE_EFORMAT, "%s: cannot walk the file (damaged?)",
                         f->path);
  return 0;
}
