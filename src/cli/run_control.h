/* couette: what the commands that run simulations share on the command
 * line -- stopping on SIGTERM and SIGINT, and the progress option.
 *
 * A batch system ends a job with SIGTERM (Slurm, then SIGKILL after its
 * KillWait); Ctrl-C sends SIGINT.  The first of either only sets a flag:
 * the run checkpoints at its next safe instant and the command exits
 * with 128 + the signal's number (143, 130), as a shell reports a
 * process that signal ended.  A second one ends the process at once.  */
#ifndef COUETTE_CLI_RUN_CONTROL_H
#define COUETTE_CLI_RUN_CONTROL_H

#include <signal.h>
#include "progress.h"

/* Catch SIGTERM and SIGINT; the flag they set (simulate_options.stop). */
volatile sig_atomic_t *run_control_catch (void);
/* The signal caught, 0 if none. */
int run_control_signal (void);

/* Parse --progress=WHEN for subcommand SUB (none, lines, terminal, auto:
 * terminal when stderr is one, else none) into *MODE; 0 (message
 * printed) on anything else. */
int run_control_progress (const char *sub, const char *when, progress_mode *mode);

#endif
