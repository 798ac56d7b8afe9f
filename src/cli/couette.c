/* couette: the program.  `couette SUBCOMMAND [OPTION]... [ARG]...` */
#include <config.h>
#include "cli/commands.h"
#include "io/file.h"
#include "status.h"

#include <stdio.h>
#include <string.h>

typedef struct
{
  const char *name;
  int (*run) (int argc, char **argv);
  const char *summary;
} subcommand;

static const subcommand subcommands[] = {
  { "simulate", cmd_simulate,
    "run a scene with the event-driven or soft-sphere engine" },
  { "jr", cmd_jr, "Jenkins-Richman symmetric steady state" },
  { "stability", cmd_stability,
    "local linear stability of the Jenkins-Richman state" },
  { "diffusion", cmd_diffusion,
    "self-diffusion from mean square displacement and VACF" },
  { "export", cmd_export, "print datasets of a file as text columns" },
  { "info", cmd_info, "print a file's scalar results" },
  { "ls", cmd_ls, "list a file's groups and datasets with shapes and units" },
  { "stats", cmd_stats, "statistics of runs: errors, correlation times, fits" },
  { "bench", cmd_bench, "benchmarks: speed against error" },
  { "merge", cmd_merge, "combine the parts of an ensemble run (job arrays)" },
  { "sweep", cmd_sweep, "simulate over the product of scene key values" },
};
#define N_SUBCOMMANDS (sizeof subcommands / sizeof subcommands[0])

/* Every subcommand's --help ends with this, and the program's. */
static const char common_help[] =
  "\nEvery subcommand also takes:\n"
  "  -V, --version  output version information and exit\n"
  "\n"
  "Exit status (the same for every subcommand):\n"
  "  0  success\n"
  "  1  a run-time failure: an output file that cannot be written, a\n"
  "     numerical method that does not converge, out of memory\n"
  "  2  bad input: a bad option or argument, a missing or unreadable input\n"
  "     file, a bad scene, a file that is not a couette file or lacks what\n"
  "     the command reads\n"
  "  3  inelastic collapse stopped a simulation (its file is still written)\n"
  "  130, 143  SIGINT or SIGTERM stopped a run at a checkpoint (128 + the\n"
  "     signal; --resume goes on from it)\n";

typedef enum { ASKS_NOTHING, ASKS_HELP, ASKS_VERSION } common_request;

/* --version anywhere among a subcommand's options (before "--") is
 * answered here for every subcommand, and --help gets the common end. */
static common_request
common_option (int argc, char **argv)
{
  common_request asked = ASKS_NOTHING;
  for (int i = 1; i < argc && strcmp (argv[i], "--"); i++)
    if (!strcmp (argv[i], "--version") || !strcmp (argv[i], "-V"))
      return ASKS_VERSION;
    else if (!strcmp (argv[i], "--help") || !strcmp (argv[i], "-h"))
      asked = ASKS_HELP;
  return asked;
}

static void
usage (FILE *out)
{
  size_t i;
  fprintf (out,
           "Usage: couette SUBCOMMAND [OPTION]... [ARG]...\n"
           "Simulate and analyse a granular gas sheared between two bumpy "
           "walls\n(Sasvari, Kertesz and Wolf, Phys. Rev. E 62, 3817 (2000)).\n"
           "\nSubcommands:\n");
  for (i = 0; i < N_SUBCOMMANDS; i++)
    fprintf (out, "  %-10s  %s\n", subcommands[i].name, subcommands[i].summary);
  fprintf (out,
           "\n'couette SUBCOMMAND --help' describes each subcommand.\n"
           "\nOptions:\n"
           "  -h, --help     display this help and exit\n"
           "%s"
           "\nReport bugs to: %s\n", common_help, PACKAGE_BUGREPORT);
}

int
main (int argc, char **argv)
{
  size_t i;

  couette_gsl_quiet ();
  h5_quiet ();
  if (argc < 2)
    {
      usage (stderr);
      return 2;
    }
  if (!strcmp (argv[1], "--help") || !strcmp (argv[1], "-h"))
    {
      usage (stdout);
      return 0;
    }
  if (!strcmp (argv[1], "--version") || !strcmp (argv[1], "-V"))
    {
      cli_version ();
      return 0;
    }
  for (i = 0; i < N_SUBCOMMANDS; i++)
    if (!strcmp (argv[1], subcommands[i].name))
      {
        common_request asked = common_option (argc - 1, argv + 1);
        if (asked == ASKS_VERSION)
          {
            cli_version ();
            return 0;
          }
        /* getopt's messages start with argv[0]: "couette NAME: ..." */
        char program[64];
        snprintf (program, sizeof program, "couette %s", subcommands[i].name);
        argv[1] = program;
        int rc = subcommands[i].run (argc - 1, argv + 1);
        if (asked == ASKS_HELP && rc == 0)
          printf ("%s", common_help);
        return rc;
      }
  fprintf (stderr, "couette: unknown subcommand '%s'\n"
           "Try 'couette --help' for the list of subcommands.\n", argv[1]);
  return 2;
}
