/* couette stats: what its options, its dispatch (cmd_stats.c) and its
 * modes share.  The modes, one file a kind of input:
 *   stats_runs.c     the run FILEs (HDF5): series, onset, decay, scalar,
 *                    channel
 *   stats_tables.c   a text table: mean, weighted, hinge, seeds
 *   stats_numbers.c  numbers given as options: binomial, student, welch,
 *                    compare
 *   stats_profiles.c the run FILEs' profiles against a theory's
 * Each mode prints `name = value` lines and returns the exit status: 0,
 * 1 (out of memory, a failure of its own) or 2 (bad input, named). */
#ifndef COUETTE_CLI_STATS_MODES_H
#define COUETTE_CLI_STATS_MODES_H

#include <stddef.h>
#include "stats/hinge.h"

#define STATS_SUB "stats"

/* A band has formed when the block means of A stay STATS_ONSET_LEVEL
 * block errors from zero for STATS_ONSET_HOLD blocks (correlation times)
 * in a row. */
enum { STATS_ONSET_HOLD = 10 };
#define STATS_ONSET_LEVEL 3.0

/* The mode the options select (the series of the run FILEs without
 * one). */
typedef enum
{ MODE_SERIES, MODE_DECAY, MODE_SCALAR, MODE_MEAN, MODE_HINGE, MODE_BINOMIAL,
  MODE_STUDENT, MODE_WELCH, MODE_SEEDS, MODE_COMPARE, MODE_WEIGHTED, MODE_ONSET,
  MODE_CHANNEL, MODE_PROFILES }
stats_mode;

/* All the options of couette stats, as parsed. */
typedef struct
{
  stats_mode mode;
  const char *dataset, *time, *scalar, *signs;
  double from, to, bin, step, alpha, p, t;
  int have_p, have_t;
  double dof;
  stats_hinge_side side;
  unsigned k, n;
  double welch[6];   /* x, ex, nx, y, ey, ny */
  double compare[4]; /* x, ex, y, ey */
  double q, compare_dof;
  int have_compare_dof, plateau;
  double block;      /* --onset's block length */
  double channel[2]; /* --channel's L/2 and U */
  const char *theory, *table; /* --profiles, --table */
} stats_options;

/* Mean, standard error, standard deviation, range and sum of V[0..N-1],
 * the count as COUNT_NAME. */
void cmd_stats_print_ensemble (const double *v, size_t n, const char *count_name);

/* The run FILEs' series, each times its sign in SIGNS. */
int cmd_stats_series (int nfiles, char **files, const stats_options *o,
                      const double *signs);
int cmd_stats_onset (int nfiles, char **files, const stats_options *o,
                     const double *signs);
int cmd_stats_decay (int nfiles, char **files, const stats_options *o,
                     const double *signs);
/* The run FILEs' scalar o->scalar. */
int cmd_stats_scalar (int nfiles, char **files, const stats_options *o);
/* The run FILE's profiles and stress. */
int cmd_stats_channel (const char *path, const stats_options *o);

/* The text table PATH (`-`: standard input): the numbers of a column
 * (--mean), the `w x` rows (--weighted) or the `x y err` rows (--hinge)
 * as o->mode says; the `SIGN key=value...` lines of the seeds. */
int cmd_stats_table (const char *path, const stats_options *o);
/* Rows of COLS finite numbers from the text file PATH (`-`: standard
 * input) into *DATA (malloc'd, row after row), *ROWS of them; blank lines
 * and `#` comments skipped.  0, or the exit status (a bad number is named
 * by PATH:LINE and column). */
int cmd_stats_read_table (const char *path, int cols, double **data,
                          size_t *rows);
int cmd_stats_seeds (const char *path);

/* The numbers of the options. */
int cmd_stats_binomial (const stats_options *o);
int cmd_stats_student (const stats_options *o);
int cmd_stats_welch (const stats_options *o);
int cmd_stats_compare (const stats_options *o);

#endif
