/* couette bench (edmd): placeholder until its module lands (its author replaces this file). */
#include <config.h>
#include "cli/commands.h"
#include <stdio.h>

int
bench_edmd (int argc, char **argv)
{
  cli_error ("bench", "edmd benchmark: not built in this version yet");
  return 2;
}

