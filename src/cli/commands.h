/* couette: the subcommands of the program.  Each takes the argument vector
 * with argv[0] = "couette NAME" and returns the exit status; --version and
 * the end of --help (the exit statuses) are the program's (couette.c). */
#ifndef COUETTE_CLI_COMMANDS_H
#define COUETTE_CLI_COMMANDS_H

int cmd_simulate (int argc, char **argv);
int cmd_jr (int argc, char **argv);
int cmd_stability (int argc, char **argv);
int cmd_diffusion (int argc, char **argv);
int cmd_export (int argc, char **argv);
int cmd_info (int argc, char **argv);
int cmd_ls (int argc, char **argv);
int cmd_stats (int argc, char **argv);
int cmd_bench (int argc, char **argv);
int cmd_merge (int argc, char **argv);
int cmd_sweep (int argc, char **argv);

/* Benchmarks, each printing `bench CASE key=value ...` lines. */
int bench_edmd (int argc, char **argv);
/* The cost of a dependent random load over 1 to 64 MiB; QUICK: fewer
 * loads. */
int bench_memory (int quick);
int bench_kinetic (int argc, char **argv);
int bench_dem (int argc, char **argv);
int bench_speed_error (int argc, char **argv);
int bench_ensemble (int argc, char **argv);

/* Shared by the subcommands: print "couette SUB: message" on stderr. */
void cli_error (const char *sub, const char *fmt, ...)
  __attribute__ ((format (printf, 2, 3)));
/* The usual --version text. */
void cli_version (void);
/* Parse TEXT, the value of option OPT of subcommand SUB, as a whole number
 * in LO..HI into *OUT; on anything else print "--OPT=TEXT: allowed an
 * integer LO..HI" and return 0. */
int cli_parse_int (const char *sub, const char *opt, const char *text,
                   long lo, long hi, int *out);
/* Print "Try 'couette SUB --help'." on stderr and return 2. */
int cli_usage_error (const char *sub);
/* When ARGV holds an operand at OPTIND, say so and return 2; else 0. */
int cli_no_operands (const char *sub, int optind, int argc, char **argv);

/* The end of the option table of a command that computes results:
 * --output=FILE, --print, --table, --help (struct option rows,
 * <getopt.h>; couette.c answers --version for every subcommand). */
#define CLI_RESULT_OPTIONS \
  { "output", required_argument, NULL, 'o' }, \
  { "print", no_argument, NULL, 'p' }, \
  { "table", no_argument, NULL, 't' }, \
  { "help", no_argument, NULL, 'h' }, \
  { NULL, 0, NULL, 0 }

/* Results as `name = value` lines (string results unquoted). */
#include "io/h5group.h"
void cli_print_scalars (const h5_scalar *s, size_t n);

#endif
