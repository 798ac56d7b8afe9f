/* couette info: print a file's scalar results as `name = value` lines. */
#include <config.h>
#include "cli/commands.h"
#include "io/h5.h"
#include "status.h"

#include <getopt.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

/* Groups whose scalars are a command's results print under their plain
 * names; the scalars of any other group are prefixed by its path
 * ("scene.e_n"), so that parameters are never mistaken for results. */
static const char *const result_groups[] = { "/", "/results", "/jr",
                                             "/stability", "/fits" };

typedef struct
{
  const char *prefix;
  int provenance;
} attr_walk;

static void
print_number_attr (hid_t attr, const char *name, const char *prefix)
{
  hid_t space = H5Aget_space (attr);
  hid_t type = H5Aget_type (attr);
  H5T_class_t cls = H5Tget_class (type);

  if (H5Sget_simple_extent_npoints (space) == 1)
    {
      if (cls == H5T_INTEGER)
        {
          long long v;
          if (H5Aread (attr, H5T_NATIVE_LLONG, &v) >= 0)
            printf ("%s%s = %lld\n", prefix, name, v);
        }
      else if (cls == H5T_FLOAT)
        {
          double v;
          if (H5Aread (attr, H5T_NATIVE_DOUBLE, &v) >= 0)
            printf ("%s%s = %.17g\n", prefix, name, v);
        }
    }
  H5Tclose (type);
  H5Sclose (space);
}

static void
print_string_attr (hid_t attr, const char *name, const char *prefix)
{
  hid_t type = H5Aget_type (attr);

  if (H5Tget_class (type) == H5T_STRING && H5Tis_variable_str (type) <= 0)
    {
      size_t size = H5Tget_size (type);
      char *s = calloc (size + 1, 1);
      hid_t mem = H5Tcopy (H5T_C_S1);
      H5Tset_size (mem, size);
      if (s && H5Aread (attr, mem, s) >= 0 && !strchr (s, '\n'))
        printf ("%s%s = %s\n", prefix, name, s);
      H5Tclose (mem);
      free (s);
    }
  H5Tclose (type);
}

static herr_t
visit_attr (hid_t loc, const char *name, const H5A_info_t *info, void *data)
{
  const attr_walk *walk = data;
  hid_t attr = H5Aopen (loc, name, H5P_DEFAULT);

  if (attr < 0)
    return 0;
  if (walk->provenance)
    print_string_attr (attr, name, walk->prefix);
  else
    print_number_attr (attr, name, walk->prefix);
  H5Aclose (attr);
  return 0;
}

static herr_t
visit_group (hid_t obj, const char *name, const H5O_info_t *info, void *data)
{
  const int *provenance = data;
  char path[1024], prefix[1024];
  size_t i;
  attr_walk walk;

  if (info->type != H5O_TYPE_GROUP)
    return 0;
  snprintf (path, sizeof path, "%s%s", strcmp (name, ".") ? "/" : "", name);
  if (!strcmp (name, "."))
    strcpy (path, "/");
  /* Snapshots and checkpoint states carry no scalar results. */
  if (!strncmp (path, "/snapshots", 10) || !strncmp (path, "/checkpoint", 11))
    return 0;
  if (*provenance && strcmp (path, "/"))
    return 0;
  prefix[0] = '\0';
  for (i = 0; i < sizeof result_groups / sizeof result_groups[0]; i++)
    if (!strcmp (path, result_groups[i]))
      break;
  if (i == sizeof result_groups / sizeof result_groups[0])
    {
      char *p;
      snprintf (prefix, sizeof prefix, "%s.", path + 1);
      for (p = prefix; *p; p++)
        if (*p == '/')
          *p = '.';
    }
  walk.prefix = prefix;
  walk.provenance = *provenance;
  H5Aiterate_by_name (obj, name, H5_INDEX_NAME, H5_ITER_INC, NULL, visit_attr,
                      &walk, H5P_DEFAULT);
  return 0;
}

static void
info_usage (FILE *out)
{
  fprintf (out,
           "Usage: couette info [OPTION]... FILE\n"
           "Print the scalar results of a couette HDF5 file, one\n"
           "`name = value` line each, for scripts to read.\n"
           "\n"
           "Results of a run (/results), of `jr` (/jr), `stability` and\n"
           "`diffusion` print under their plain names; parameters and other\n"
           "groups under their path, e.g. `scene.e_n = 0.8`.\n"
           "\n"
           "  -p, --provenance  print the provenance instead: package version,\n"
           "                    command line, creation time, seed\n"
           "  -h, --help        display this help and exit\n"
           "\n"
           "Exit status: 0 on success, 2 if FILE is not a couette file.\n");
}

int
cmd_info (int argc, char **argv)
{
  static const struct option longopts[] = {
    { "provenance", no_argument, NULL, 'p' },
    { "help", no_argument, NULL, 'h' },
    { NULL, 0, NULL, 0 }
  };
  couette_status status;
  int provenance = 0, c;
  hid_t file;

  optind = 1;
  while ((c = getopt_long (argc, argv, "ph", longopts, NULL)) != -1)
    switch (c)
      {
      case 'p':
        provenance = 1;
        break;
      case 'h':
        info_usage (stdout);
        return 0;
      default:
        return cli_usage_error ("info");
      }
  if (argc - optind != 1)
    {
      cli_error ("info", "expected one FILE");
      return cli_usage_error ("info");
    }
  couette_status_clear (&status);
  file = h5in_open (argv[optind], &status);
  if (file < 0)
    {
      cli_error ("info", "%s", status.msg);
      return couette_exit_code (status.code);
    }
  if (H5Ovisit2 (file, H5_INDEX_NAME, H5_ITER_INC, visit_group, &provenance,
                 H5O_INFO_BASIC) < 0)
    {
      h5in_close (file);
      cli_error ("info", "%s: cannot walk the file (damaged?)", argv[optind]);
      return 2;
    }
  h5in_close (file);
  return 0;
}
