/* couette: the program.  `couette SUBCOMMAND [OPTION]... [ARG]...` */
#include <config.h>
#include "cli/commands.h"
#include "io/h5.h"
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
  { "stats", cmd_stats, "statistics of runs: errors, correlation times, fits" },
  { "bench", cmd_bench, "benchmarks: speed against error" },
  { "merge", cmd_merge, "combine the parts of an ensemble run (job arrays)" },
  { "sweep", cmd_sweep, "simulate over the product of scene key values" },
};
#define N_SUBCOMMANDS (sizeof subcommands / sizeof subcommands[0])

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
           "\nOptions:\n"
           "  -h, --help     display this help and exit\n"
           "  -V, --version  output version information and exit\n"
           "\n'couette SUBCOMMAND --help' describes each subcommand.\n"
           "Exit status: 0 on success, 1 on a run-time failure, 2 on bad "
           "input\n(options, scene files, foreign files), 3 when inelastic "
           "collapse stopped\na simulation.\n"
           "\nReport bugs to: %s\n", PACKAGE_BUGREPORT);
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
      return subcommands[i].run (argc - 1, argv + 1);
  fprintf (stderr, "couette: unknown subcommand '%s'\n"
           "Try 'couette --help' for the list of subcommands.\n", argv[1]);
  return 2;
}
