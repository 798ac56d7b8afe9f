/* couette: signals and progress on the command line (see run_control.h). */
#include <config.h>
#include <string.h>
#include <unistd.h>
#include "cli/commands.h"
#include "cli/run_control.h"

static volatile sig_atomic_t caught;

static void
on_signal (int sig)
{
  caught = sig;
}

volatile sig_atomic_t *
run_control_catch (void)
{
  struct sigaction sa;
  memset (&sa, 0, sizeof sa);
  sa.sa_handler = on_signal;
  sa.sa_flags = SA_RESETHAND | SA_RESTART;
  sigemptyset (&sa.sa_mask);
  sigaction (SIGTERM, &sa, NULL);
  sigaction (SIGINT, &sa, NULL);
  return &caught;
}

int
run_control_signal (void)
{
  return caught;
}

int
run_control_progress (const char *sub, const char *when, progress_mode *mode)
{
  static const struct { const char *word; progress_mode mode; } words[] = {
    { "none", PROGRESS_NONE }, { "lines", PROGRESS_LINES },
    { "terminal", PROGRESS_TERMINAL },
  };
  if (!strcmp (when, "auto"))
    {
      *mode = isatty (STDERR_FILENO) ? PROGRESS_TERMINAL : PROGRESS_NONE;
      return 1;
    }
  for (size_t k = 0; k < sizeof words / sizeof *words; k++)
    if (!strcmp (when, words[k].word))
      {
        *mode = words[k].mode;
        return 1;
      }
  cli_error (sub, "--progress=%s: allowed auto, lines, terminal or none", when);
  return 0;
}
