/* couette bench: the benchmarks.  Each prints one line per case,
 * `bench CASE key=value ...`, so that speed is always reported beside the
 * error it buys. */
#include <config.h>
#include "cli/commands.h"

#include <stdio.h>
#include <string.h>

static void
bench_usage (FILE *out)
{
  fprintf (out,
           "Usage: couette bench [--kinetic | --dem | --speed-error | --ensemble] [OPTION]...\n"
           "Run the benchmarks and print one line per case:\n"
           "  bench CASE key=value ...\n"
           "\n"
           "With no selector: the cost of a cache miss on this machine, then the\n"
           "event-driven engine (elastic periodic fluids at area fractions 0.3\n"
           "and 0.5 with N = 1e3, 1e4, 1e5, and the paper's cell), in collisions\n"
           "per CPU second.\n"
           "\n"
           "  --kinetic      convergence of the Jenkins-Richman density iteration\n"
           "                 and quadrature (error against grid points against time)\n"
           "  --dem          the soft-sphere engine on the paper's cell, in\n"
           "                 particle-steps per CPU second\n"
           "  --speed-error  soft-sphere engine over stiffness and time step against\n"
           "                 the event-driven reference: cost against profile error\n"
           "  --ensemble     one ensemble run over 1 and 2 worker processes and MPI\n"
           "                 ranks: wall and CPU seconds, parallel efficiency\n"
           "  -h, --help     display this help and exit\n"
           "\n"
           "Options after the selector go to that benchmark; see its --help,\n"
           "e.g. 'couette bench --kinetic --help'.\n");
}

int
cmd_bench (int argc, char **argv)
{
  if (argc >= 2 && (!strcmp (argv[1], "--help") || !strcmp (argv[1], "-h")))
    {
      bench_usage (stdout);
      return 0;
    }
  if (argc < 2)
    return bench_edmd (argc, argv);
  /* the selector's arguments follow "couette bench", which getopt's
   * messages then start with */
  char *selector = argv[1];
  argv[1] = argv[0];
  if (!strcmp (selector, "--kinetic"))
    return bench_kinetic (argc - 1, argv + 1);
  if (!strcmp (selector, "--dem"))
    return bench_dem (argc - 1, argv + 1);
  if (!strcmp (selector, "--ensemble"))
    return bench_ensemble (argc - 1, argv + 1);
  if (!strcmp (selector, "--speed-error"))
    return bench_speed_error (argc - 1, argv + 1);
  argv[1] = selector;
  return bench_edmd (argc, argv);
}
