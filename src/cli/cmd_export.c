/* couette export: print datasets of a couette file as whitespace-separated
 * columns, the form gnuplot reads.  Every figure script reads the
 * package's own output through this and nothing else. */
#include <config.h>
#include "cli/commands.h"
#include "io/read.h"
#include "status.h"

#include <getopt.h>
#include <stdio.h>
#include <stdlib.h>

static void
export_usage (FILE *out)
{
  fprintf (out,
           "Usage: couette export [OPTION]... FILE DATASET...\n"
           "Print the DATASETs of a couette HDF5 file side by side as\n"
           "whitespace-separated columns, one row per line.  A vector gives one\n"
           "column, a matrix one column per matrix column.  All datasets must\n"
           "have the same number of rows.\n"
           "\n"
           "  -H, --header  start with a `# name ...` line naming the columns\n"
           "  -r, --row=K   of each (matrix) DATASET only row K, as a column: one\n"
           "                snapshot of /snapshots/x, say (K from 0)\n"
           "  -h, --help    display this help and exit\n"
           "\n"
           "Example: couette export run.h5 /profiles/y /profiles/T_x "
           "/profiles/T_x_err\n"
           "         couette export --row=3 run.h5 /snapshots/x /snapshots/y\n");
}

int
cmd_export (int argc, char **argv)
{
  static const struct option longopts[] = {
    { "header", no_argument, NULL, 'H' },
    { "row", required_argument, NULL, 'r' },
    { "help", no_argument, NULL, 'h' },
    { NULL, 0, NULL, 0 }
  };
  couette_status status;
  int header = 0, c, n, i, rc = 0, row = -1;
  double **data;
  size_t *rows, *cols, r, k;
  h5file *file;

  optind = 1;
  while ((c = getopt_long (argc, argv, "Hhr:", longopts, NULL)) != -1)
    switch (c)
      {
      case 'H':
        header = 1;
        break;
      case 'r':
        if (!cli_parse_int ("export", "row", optarg, 0, 2147483647L, &row))
          return 2;
        break;
      case 'h':
        export_usage (stdout);
        return 0;
      default:
        return cli_usage_error ("export");
      }
  if (argc - optind < 2)
    {
      cli_error ("export", "expected FILE and at least one DATASET");
      return cli_usage_error ("export");
    }
  couette_status_clear (&status);
  file = h5file_open (argv[optind], &status);
  if (!file)
    {
      cli_error ("export", "%s", status.msg);
      return couette_exit_code (status.code);
    }
  n = argc - optind - 1;
  data = calloc ((size_t) n, sizeof *data);
  rows = calloc ((size_t) n, sizeof *rows);
  cols = calloc ((size_t) n, sizeof *cols);
  if (!data || !rows || !cols)
    {
      cli_error ("export", "out of memory");
      rc = 1;
      goto done;
    }
  for (i = 0; i < n; i++)
    {
      const char *name = argv[optind + 1 + i];
      cols[i] = 1;
      if (row >= 0 ? h5file_read_row (file, name, (size_t) row, &data[i], &rows[i], &status)
          : h5file_read (file, name, &data[i], &rows[i], &cols[i], &status))
        {
          cli_error ("export", "%s: %s", argv[optind], status.msg);
          rc = couette_exit_code (status.code);
          goto done;
        }
      if (rows[i] != rows[0])
        {
          cli_error ("export", "%s: %s has %zu rows, %s has %zu", argv[optind],
                     name, rows[i], argv[optind + 1], rows[0]);
          rc = 2;
          goto done;
        }
    }
  if (header)
    {
      printf ("#");
      for (i = 0; i < n; i++)
        for (k = 0; k < cols[i]; k++)
          {
            if (cols[i] > 1)
              printf (" %s[%zu]", argv[optind + 1 + i], k);
            else
              printf (" %s", argv[optind + 1 + i]);
          }
      printf ("\n");
    }
  for (r = 0; r < rows[0]; r++)
    {
      const char *sep = "";
      for (i = 0; i < n; i++)
        for (k = 0; k < cols[i]; k++)
          {
            printf ("%s%.17g", sep, data[i][r * cols[i] + k]);
            sep = " ";
          }
      printf ("\n");
    }
  if (fflush (stdout) != 0)
    {
      cli_error ("export", "write error");
      rc = 1;
    }

done:
  if (data)
    for (i = 0; i < n; i++)
      free (data[i]);
  free (data);
  free (rows);
  free (cols);
  h5file_close (file);
  return rc;
}
