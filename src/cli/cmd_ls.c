/* couette ls: the groups, datasets and scalars of a couette file, with
 * their shapes and units -- what is in a file, without HDF5's tools. */
#include <config.h>
#include "cli/commands.h"
#include "io/read.h"
#include "status.h"

#include <getopt.h>
#include <stdio.h>

static void
ls_usage (FILE *out)
{
  fprintf (out,
           "Usage: couette ls [OPTION]... FILE\n"
           "List the groups, datasets and scalar results of a couette HDF5\n"
           "file, one a line: a group as `PATH/`, a dataset as\n"
           "`PATH  [ROWS x COLS]  UNITS`, a scalar as `PATH  []  UNITS`\n"
           "(units in the scene's units: L length, M mass, T time).\n"
           "\n"
           "  -h, --help     display this help and exit\n");
}

static void
print_entry (void *ctx, const h5file_entry *e)
{
  if (e->is_group)
    {
      printf ("%s%s\n", e->path, e->path[1] ? "/" : "");
      return;
    }
  printf ("%-40s [", e->path);
  for (int k = 0; k < e->rank; k++)
    printf ("%s%llu", k ? " x " : "", e->dims[k]);
  printf ("]%s%s\n", e->units ? "  " : "", e->units ? e->units : "");
}

int
cmd_ls (int argc, char **argv)
{
  static const struct option longopts[] = {
    { "help", no_argument, NULL, 'h' },
    { NULL, 0, NULL, 0 }
  };
  couette_status status;
  int c;

  optind = 1;
  while ((c = getopt_long (argc, argv, "h", longopts, NULL)) != -1)
    switch (c)
      {
      case 'h':
        ls_usage (stdout);
        return 0;
      default:
        return cli_usage_error ("ls");
      }
  if (argc - optind != 1)
    {
      cli_error ("ls", "expected one FILE");
      return cli_usage_error ("ls");
    }
  couette_status_clear (&status);
  h5file *file = h5file_open (argv[optind], &status);
  int rc = file ? h5file_list (file, print_entry, NULL, &status) : status.code;
  h5file_close (file);
  if (rc)
    {
      /* a missing, unreadable or damaged FILE is bad input */
      cli_error ("ls", "%s", status.msg);
      return 2;
    }
  return 0;
}
