/* couette info: print a file's scalar results as `name = value` lines. */
#include <config.h>
#include "cli/commands.h"
#include "io/read.h"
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

/* Print one scalar: results under their plain names, others under their
 * group's path.  Snapshots and checkpoint states carry no scalar results;
 * provenance lives on the root only. */
static void
print_scalar (void *ctx, const char *group, const char *name, const char *text)
{
  const int *provenance = ctx;
  size_t i;
  if (!strncmp (group, "/snapshots", 10) || !strncmp (group, "/checkpoint", 11)
      || strchr (text, '\n') || (*provenance && strcmp (group, "/")))
    return;
  for (i = 0; i < sizeof result_groups / sizeof result_groups[0]; i++)
    if (!strcmp (group, result_groups[i]))
      {
        printf ("%s = %s\n", name, text);
        return;
      }
  for (const char *p = group + 1; *p; p++)
    putchar (*p == '/' ? '.' : *p);
  printf (".%s = %s\n", name, text);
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
           "  -h, --help        display this help and exit\n");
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
  h5file *file;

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
  file = h5file_open (argv[optind], &status);
  if (!file)
    {
      cli_error ("info", "%s", status.msg);
      return couette_exit_code (status.code);
    }
  int rc = h5file_scalars (file, provenance, print_scalar, &provenance, &status);
  h5file_close (file);
  if (rc)
    {
      cli_error ("info", "%s", status.msg);
      return 2;
    }
  return 0;
}
