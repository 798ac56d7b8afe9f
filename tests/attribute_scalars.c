/* Print each number attribute of the couette file FILE that should have
 * been a scalar result's 0-D dataset (io/h5.h h5_write_scalar), one
 * `GROUP NAME` a line, nothing when there is none.  Not counted: the
 * provenance numbers of the root (format_version, seed), the bookkeeping
 * groups that keep attributes (io/state.h: /scene, /state, /checkpoint,
 * /observe, /part, /members, /run), and an attribute whose name a dataset
 * of its group takes.  tests/file-layout.sh runs it on every command's
 * file. */
#include <config.h>
#include <stdio.h>
#include <string.h>
#include <hdf5.h>

static const char *const bookkeeping[] = { "/scene", "/state", "/checkpoint", "/observe",
                                           "/part", "/members", "/run" };

static int
is_bookkeeping (const char *group)
{
  for (size_t k = 0; k < sizeof bookkeeping / sizeof *bookkeeping; k++)
    {
      size_t n = strlen (bookkeeping[k]);
      if (!strncmp (group, bookkeeping[k], n) && (group[n] == '\0' || group[n] == '/'))
        return 1;
    }
  return 0;
}

typedef struct
{
  const char *group;
  hid_t id;
  int found;
} walk;

static herr_t
visit_attr (hid_t loc, const char *name, const H5A_info_t *info, void *data)
{
  walk *w = data;
  hid_t attr = H5Aopen (loc, name, H5P_DEFAULT);
  hid_t type = H5Aget_type (attr);
  H5T_class_t cls = H5Tget_class (type);
  H5Tclose (type);
  H5Aclose (attr);
  if ((cls != H5T_INTEGER && cls != H5T_FLOAT) || H5Lexists (w->id, name, H5P_DEFAULT) > 0
      || (!strcmp (w->group, "/")
          && (!strcmp (name, "format_version") || !strcmp (name, "seed"))))
    return 0;
  printf ("%s %s\n", w->group, name);
  w->found = 1;
  return 0;
}

static herr_t
visit_group (hid_t obj, const char *name, const H5O_info_t *info, void *data)
{
  char path[1024];
  if (info->type != H5O_TYPE_GROUP)
    return 0;
  snprintf (path, sizeof path, "/%s", strcmp (name, ".") ? name : "");
  if (is_bookkeeping (path))
    return 0;
  walk w = { path, H5Gopen2 (obj, name, H5P_DEFAULT), 0 };
  H5Aiterate2 (w.id, H5_INDEX_NAME, H5_ITER_INC, NULL, visit_attr, &w);
  H5Gclose (w.id);
  return 0;
}

int
main (int argc, char **argv)
{
  if (argc != 2)
    {
      fprintf (stderr, "usage: attribute_scalars FILE\n");
      return 2;
    }
  hid_t file = H5Fopen (argv[1], H5F_ACC_RDONLY, H5P_DEFAULT);
  if (file < 0 || H5Ovisit2 (file, H5_INDEX_NAME, H5_ITER_INC, visit_group, NULL,
                             H5O_INFO_BASIC) < 0)
    {
      fprintf (stderr, "attribute_scalars: %s: cannot read it\n", argv[1]);
      return 2;
    }
  H5Fclose (file);
  return 0;
}
