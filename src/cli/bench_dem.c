/* couette bench (dem): placeholder until its module lands (its author replaces this file). */
#include <config.h>
#include "cli/commands.h"
#include <stdio.h>

int
bench_dem (int argc, char **argv)
{
  cli_error ("bench", "dem benchmark: not built in this version yet");
  return 2;
}

int
bench_dem_speed_error (int argc, char **argv)
{
  cli_error ("bench", "--speed-error: not built in this version yet");
  return 2;
}

