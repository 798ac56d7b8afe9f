/* Make the couette file FILE (format 3) a format 2 file in place, as the
 * package wrote it before scalar results became 0-D datasets: each 0-D
 * dataset becomes an attribute of its group with the same type and
 * value, and format_version becomes 2.  tests/format2.sh reads the
 * result with every reader. */
#include <config.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <hdf5.h>

typedef struct
{
  char **paths;
  size_t n, size;
} list;

static herr_t
collect (hid_t obj, const char *name, const H5O_info_t *info, void *data)
{
  list *l = data;
  if (info->type != H5O_TYPE_DATASET)
    return 0;
  hid_t set = H5Dopen2 (obj, name, H5P_DEFAULT);
  hid_t space = H5Dget_space (set);
  int scalar = H5Sget_simple_extent_type (space) == H5S_SCALAR;
  H5Sclose (space);
  H5Dclose (set);
  if (!scalar)
    return 0;
  if (l->n == l->size)
    {
      l->size = l->size ? 2 * l->size : 64;
      if (!(l->paths = realloc (l->paths, l->size * sizeof *l->paths)))
        return -1;
    }
  return (l->paths[l->n++] = strdup (name)) ? 0 : -1;
}

/* Dataset PATH (relative to the root) as an attribute of its group. */
static int
to_attribute (hid_t file, const char *path)
{
  const char *slash = strrchr (path, '/');
  char group[1024];
  snprintf (group, sizeof group, "%.*s", slash ? (int) (slash - path) : 0, path);
  const char *name = slash ? slash + 1 : path;
  hid_t g = H5Gopen2 (file, *group ? group : "/", H5P_DEFAULT);
  hid_t set = H5Dopen2 (g, name, H5P_DEFAULT);
  hid_t type = H5Dget_type (set);
  int integer = H5Tget_class (type) == H5T_INTEGER;
  hid_t mem = integer ? H5T_NATIVE_LLONG : H5T_NATIVE_DOUBLE;
  long long i;
  double d;
  void *v = integer ? (void *) &i : (void *) &d;
  int bad = H5Dread (set, mem, H5S_ALL, H5S_ALL, H5P_DEFAULT, v) < 0;
  H5Tclose (type);
  H5Dclose (set);
  bad = bad || H5Ldelete (g, name, H5P_DEFAULT) < 0;
  hid_t space = H5Screate (H5S_SCALAR);
  hid_t attr = bad ? -1 : H5Acreate2 (g, name, mem, space, H5P_DEFAULT, H5P_DEFAULT);
  bad = attr < 0 || H5Awrite (attr, mem, v) < 0;
  if (attr >= 0)
    H5Aclose (attr);
  H5Sclose (space);
  H5Gclose (g);
  return bad;
}

int
main (int argc, char **argv)
{
  if (argc != 2)
    {
      fprintf (stderr, "usage: make_format2_h5 FILE\n");
      return 2;
    }
  hid_t file = H5Fopen (argv[1], H5F_ACC_RDWR, H5P_DEFAULT);
  list l = { NULL, 0, 0 };
  int bad = file < 0
            || H5Ovisit2 (file, H5_INDEX_NAME, H5_ITER_INC, collect, &l, H5O_INFO_BASIC) < 0;
  for (size_t k = 0; k < l.n; k++)
    {
      bad = bad || to_attribute (file, l.paths[k]);
      free (l.paths[k]);
    }
  free (l.paths);
  long long version = 2;
  hid_t attr = bad ? -1 : H5Aopen (file, "format_version", H5P_DEFAULT);
  bad = bad || attr < 0 || H5Awrite (attr, H5T_NATIVE_LLONG, &version) < 0;
  if (attr >= 0)
    H5Aclose (attr);
  if (file >= 0 && H5Fclose (file) < 0)
    bad = 1;
  if (bad)
    fprintf (stderr, "make_format2_h5: %s: cannot rewrite it\n", argv[1]);
  return bad;
}
