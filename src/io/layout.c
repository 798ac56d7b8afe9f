/* couette io: the layout tables applied to a file (see layout.h). */
#include <config.h>
#include "io/layout.h"
#include "io/h5.h"

#include <fnmatch.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <hdf5_hl.h>

static const char *const error_suffixes[] = { "_err_converged", "_err_tau", "_err" };

static const h5_layout_group *
find_group (const char *group)
{
  size_t n;
  const h5_layout_group *g = h5_layout_groups (&n);
  for (size_t k = 0; k < n; k++)
    if (!fnmatch (g[k].group, group, FNM_PATHNAME))
      return &g[k];
  return NULL;
}

static const h5_layout_row *
find_row (const h5_layout_row *rows, size_t n, const char *name, size_t len)
{
  for (size_t k = 0; k < n; k++)
    if (strlen (rows[k].name) == len && !strncmp (rows[k].name, name, len))
      return &rows[k];
  return NULL;
}

/* NAME among the N ROWS of group G, or an error column of one. */
static const h5_layout_row *
find (const h5_layout_group *g, const h5_layout_row *rows, size_t n, const char *name,
      const char **suffix)
{
  const h5_layout_row *row = g ? find_row (rows, n, name, strlen (name)) : NULL;
  *suffix = "";
  if (row || !g || !g->has_errors)
    return row;
  size_t len = strlen (name);
  for (size_t k = 0; k < sizeof error_suffixes / sizeof *error_suffixes; k++)
    {
      size_t ls = strlen (error_suffixes[k]);
      if (len > ls && !strcmp (name + len - ls, error_suffixes[k])
          && (row = find_row (rows, n, name, len - ls)))
        {
          *suffix = error_suffixes[k];
          return row;
        }
    }
  return NULL;
}

const h5_layout_row *
h5_layout_find (const char *group, const char *name, const char **suffix)
{
  const h5_layout_group *g = find_group (group);
  return find (g, g ? g->rows : NULL, g ? g->n_rows : 0, name, suffix);
}

const h5_layout_row *
h5_layout_find_scalar (const char *group, const char *name, const char **suffix)
{
  const h5_layout_group *g = find_group (group);
  return find (g, g ? g->scalars : NULL, g ? g->n_scalars : 0, name, suffix);
}

/* What an error column holds, given the row of its value. */
static void
describe (const h5_layout_row *row, const char *suffix, char *units, size_t nu,
          char *text, size_t nt)
{
  if (!strcmp (suffix, "_err"))
    {
      snprintf (units, nu, "%s", row->units);
      snprintf (text, nt, "standard error (blocking) of: %s", row->description);
    }
  else if (*suffix)
    {
      snprintf (units, nu, "1");
      snprintf (text, nt, strcmp (suffix, "_err_tau")
                ? "1 if the blocking analysis of the error of %s converged, else 0"
                : "integrated correlation time of %s, in samples", row->name);
    }
  else
    {
      snprintf (units, nu, "%s", row->units);
      snprintf (text, nt, "%s", row->description);
    }
}

/* Attach SCALE of the same group to dimension DIM of SET, making SCALE a
 * dimension scale first, where its length equals that dimension's. */
static void
attach_scale (hid_t group, hid_t set, const char *scale, int dim)
{
  if (H5Lexists (group, scale, H5P_DEFAULT) <= 0)
    return;
  hid_t sc = H5Dopen2 (group, scale, H5P_DEFAULT);
  hid_t ss = H5Dget_space (sc), ds = H5Dget_space (set);
  hsize_t sdims[H5S_MAX_RANK], dims[H5S_MAX_RANK];
  int srank = H5Sget_simple_extent_dims (ss, sdims, NULL);
  int rank = H5Sget_simple_extent_dims (ds, dims, NULL);
  if (srank == 1 && dim < rank && sdims[0] == dims[dim])
    {
      if (H5DSis_scale (sc) <= 0)
        H5DSset_scale (sc, scale);
      if (H5DSis_attached (set, sc, (unsigned) dim) <= 0)
        H5DSattach_scale (set, sc, (unsigned) dim);
    }
  H5Sclose (ds);
  H5Sclose (ss);
  H5Dclose (sc);
}

static int
apply_one (hid_t file, const char *path, couette_status *status)
{
  const char *slash = strrchr (path, '/');
  char group[1024], units[256], text[1024];
  const char *suffix;
  snprintf (group, sizeof group, "%.*s", (int) (slash - path), path);
  hid_t g = H5Gopen2 (file, *group ? group : "/", H5P_DEFAULT);
  hid_t set = g < 0 ? -1 : H5Dopen2 (g, slash + 1, H5P_DEFAULT);
  if (set < 0)
    {
      if (g >= 0)
        H5Gclose (g);
      return couette_fail (status, COUETTE_EIO, "cannot open %s", path);
    }
  const h5_layout_row *row
    = (h5_is_scalar_set (set) ? h5_layout_find_scalar : h5_layout_find)
        (*group ? group : "/", slash + 1, &suffix);
  int rc = 0;
  if (row)
    {
      describe (row, suffix, units, sizeof units, text, sizeof text);
      rc = h5_write_attr_string (set, "units", units, status)
           || h5_write_attr_string (set, "description", text, status);
    }
  for (int d = 0; d < 2 && row && !rc; d++)
    if (row->scale[d] && strcmp (row->scale[d], slash + 1))
      attach_scale (g, set, row->scale[d], d);
  H5Dclose (set);
  H5Gclose (g);
  return rc ? status->code : 0;
}

/* Names gathered before anything is written, so that no object or
 * attribute changes while HDF5 walks them. */
typedef struct
{
  char **paths;
  size_t n, size;
  H5O_type_t type;   /* the objects collect gathers */
} path_list;

static int
add_path (path_list *l, const char *prefix, const char *name)
{
  if (l->n == l->size)
    {
      size_t size = l->size ? 2 * l->size : 64;
      char **p = realloc (l->paths, size * sizeof *p);
      if (!p)
        return -1;
      l->paths = p;
      l->size = size;
    }
  size_t len = strlen (prefix) + strlen (name) + 1;
  if (!(l->paths[l->n] = malloc (len)))
    return -1;
  snprintf (l->paths[l->n++], len, "%s%s", prefix, name);
  return 0;
}

static void
free_paths (path_list *l)
{
  for (size_t k = 0; k < l->n; k++)
    free (l->paths[k]);
  free (l->paths);
}

static herr_t
collect (hid_t obj, const char *name, const H5O_info_t *info, void *data)
{
  path_list *l = data;
  if (info->type != l->type)
    return 0;
  return add_path (l, "/", strcmp (name, ".") ? name : "");
}

/* EACH on every object of TYPE in FILE, listed first (EACH may change
 * the file, which an open visit must not see); the first failure. */
static int
for_each_object (hid_t file, H5O_type_t type,
                 int (*each) (hid_t, const char *, couette_status *),
                 couette_status *status)
{
  path_list l = { NULL, 0, 0, type };
  int rc = H5Ovisit2 (file, H5_INDEX_NAME, H5_ITER_INC, collect, &l, H5O_INFO_BASIC) < 0
           ? couette_fail (status, COUETTE_ENOMEM, "out of memory listing the file") : 0;
  for (size_t k = 0; k < l.n && !rc; k++)
    rc = each (file, l.paths[k], status);
  free_paths (&l);
  return rc;
}

int
h5_layout_apply (hid_t file, couette_status *status)
{
  return for_each_object (file, H5O_TYPE_DATASET, apply_one, status);
}

static herr_t
collect_attr (hid_t loc, const char *name, const H5A_info_t *info, void *data)
{
  return add_path (data, "", name);
}

/* Each attribute of group PATH that its table lists as a scalar result,
 * made its 0-D dataset (integers stay integers). */
static int
upgrade_group (hid_t file, const char *path, couette_status *status)
{
  const char *suffix;
  path_list names = { NULL, 0, 0, H5O_TYPE_UNKNOWN };
  hid_t g = H5Gopen2 (file, path, H5P_DEFAULT);
  int rc = g < 0 ? couette_fail (status, COUETTE_EFORMAT, "cannot open group %s", path)
           : H5Aiterate2 (g, H5_INDEX_NAME, H5_ITER_INC, NULL, collect_attr, &names) < 0
           ? couette_fail (status, COUETTE_ENOMEM, "out of memory listing %s", path) : 0;
  for (size_t k = 0; k < names.n && !rc; k++)
    {
      const char *name = names.paths[k];
      if (!h5_layout_find_scalar (path, name, &suffix) || H5Lexists (g, name, H5P_DEFAULT) > 0)
        continue;
      hid_t attr = H5Aopen (g, name, H5P_DEFAULT);
      hid_t type = attr < 0 ? -1 : H5Aget_type (attr);
      int integer = type >= 0 && H5Tget_class (type) == H5T_INTEGER;
      long long i = 0;
      double d = 0;
      herr_t err = attr < 0 ? -1
                   : integer ? H5Aread (attr, H5T_NATIVE_LLONG, &i)
                   : H5Aread (attr, H5T_NATIVE_DOUBLE, &d);
      if (type >= 0)
        H5Tclose (type);
      if (attr >= 0)
        H5Aclose (attr);
      rc = err < 0 ? couette_fail (status, COUETTE_EFORMAT, "%s: attribute %s is not a number",
                                   path, name)
           : H5Adelete (g, name) < 0
           ? couette_fail (status, COUETTE_EIO, "%s: cannot remove attribute %s", path, name)
           : integer ? h5_write_scalar_int (g, name, i, status)
           : h5_write_scalar (g, name, d, status);
    }
  free_paths (&names);
  if (g >= 0)
    H5Gclose (g);
  return rc;
}

int
h5_layout_upgrade (hid_t file, couette_status *status)
{
  long long version = 0;
  hid_t attr = H5Aexists (file, "format_version") > 0
               ? H5Aopen (file, "format_version", H5P_DEFAULT) : H5I_INVALID_HID;
  herr_t err = attr < 0 ? -1 : H5Aread (attr, H5T_NATIVE_LLONG, &version);
  if (attr >= 0)
    H5Aclose (attr);
  if (err < 0 || version != 2)
    return 0;
  int rc = for_each_object (file, H5O_TYPE_GROUP, upgrade_group, status);
  return rc ? rc : h5_write_attr_int (file, "format_version", COUETTE_FORMAT_VERSION, status);
}
