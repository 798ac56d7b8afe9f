/* couette merge: the output of an ensemble run from its parts (the
 * members of `couette simulate --members`, one job array task each). */
#include <config.h>
#include "cli/commands.h"
#include "simulate.h"
#include "status.h"
#include "io/h5.h"

#include <getopt.h>
#include <stdio.h>

static void
merge_usage (FILE *out)
{
  fprintf (out,
    "Usage: couette merge PART... -o FILE\n"
    "Combine the parts of an ensemble run -- the files of `couette simulate\n"
    "SCENE --members=A:B`, which together hold every member once, given in\n"
    "any order -- into the file `couette simulate SCENE` writes: the same\n"
    "results to the last bit, whatever the parts (the CPU times are the sums\n"
    "of the parts').  The parts must come from one scene, run length, seed and\n"
    "engine.\n"
    "\n"
    "  -o, --output=FILE   HDF5 file to write (required; written under a\n"
    "                      temporary name and renamed when complete)\n"
    "  -h, --help          display this help and exit\n"
    "  -V, --version       output version information and exit\n"
    "\n"
    "Exit status: 0 on success, 2 on bad input (parts that are not one run's,\n"
    "a member missing or twice), 3 when inelastic collapse stopped a member\n"
    "(the file is written, with the collapse recorded), 1 otherwise.\n");
}

int
cmd_merge (int argc, char **argv)
{
  static const struct option longopts[] = {
    { "output", required_argument, NULL, 'o' },
    { "help", no_argument, NULL, 'h' },
    { "version", no_argument, NULL, 'V' },
    { NULL, 0, NULL, 0 }
  };
  const char *output = NULL;
  int c;
  couette_gsl_quiet ();
  h5_quiet ();
  optind = 1;
  while ((c = getopt_long (argc, argv, "o:hV", longopts, NULL)) != -1)
    switch (c)
      {
      case 'o':
        output = optarg;
        break;
      case 'h':
        merge_usage (stdout);
        return 0;
      case 'V':
        cli_version ();
        return 0;
      default:
        return cli_usage_error ("merge");
      }
  if (!output || optind >= argc)
    {
      cli_error ("merge", output ? "no PART given" : "no output file: give -o FILE");
      return cli_usage_error ("merge");
    }
  couette_status status;
  couette_status_clear (&status);
  int rc = simulate_merge ((const char *const *) argv + optind, (size_t) (argc - optind),
                           argc, argv, output, &status);
  if (rc)
    cli_error ("merge", "%s", status.msg);
  return rc ? couette_exit_code (rc) : 0;
}
