/* couette stability: placeholder until its module lands (its author replaces this file). */
#include <config.h>
#include "cli/commands.h"
#include <stdio.h>

int
cmd_stability (int argc, char **argv)
{
  cli_error ("stability", "not built in this version yet");
  return 2;
}
