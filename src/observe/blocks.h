/* couette: standard errors of time averages from block sums, by the
 * blocking analysis of stats/blocking.h.
 *
 * Successive samples of a simulation are correlated, so the naive
 * sigma/sqrt(n) underestimates the error.  An observable keeps its sums
 * per fine block: BLOCKS_MAX blocks of equal length (one sample each when
 * fewer samples are expected), so that its memory does not grow with the
 * run.  Each fine block gives an estimate, and stats_blocking finds the
 * error of the mean from the series of those estimates: it pairs
 * neighbouring blocks until the error levels off, and says whether it
 * did (converged) before fewer than STATS_BLOCKING_MIN_BLOCKS blocks
 * were left.
 *
 * The correlation time reported beside an error is tau = (err /
 * err_0)^2 / 2 fine blocks, err_0 the naive error of the fine-block
 * estimates, times the samples per fine block: tau_int in samples
 * (stats/tau.h's convention, 1/2 for independent samples) when a fine
 * block is one sample; with longer fine blocks, correlation inside a
 * block is already averaged, and a tau near half a block says the
 * correlation is shorter than a fine block.
 *
 * The rule of stats/blocking.h finds a plateau among n blocks with its 8
 * left while tau < n/64 blocks: BLOCKS_MAX = 1024 fine blocks resolve
 * correlation times up to 16 fine blocks, 1.6 % of the run, the same
 * bound the analysis of every sample would have.  */
#ifndef COUETTE_OBSERVE_BLOCKS_H
#define COUETTE_OBSERVE_BLOCKS_H

#include <stddef.h>
#include "status.h"

enum { BLOCKS_MAX = 1024 };

typedef struct
{
  size_t n_blocks;    /* <= BLOCKS_MAX (fewer if fewer samples) */
  size_t block_len;   /* samples per block */
} observe_block_layout;

/* The error of a mean with its correlation time. */
typedef struct
{
  double err;         /* NAN with fewer than 2 finite block estimates */
  double tau;         /* in samples; NAN with err */
  int converged;      /* 1: the blocking analysis found its plateau */
} observe_error;

/* Layout for EXPECTED samples (>= 1). */
observe_block_layout observe_blocks_layout (size_t expected);
/* Block of sample number SAMPLE (samples past the expected number fall
 * into the last block). */
size_t observe_blocks_of (const observe_block_layout *layout, size_t sample);
/* The error of the mean of the N block estimates VALUES[i*STRIDE] (in
 * the order of their samples, each a block of BLOCK_LEN samples) by
 * stats_blocking.  Non-finite estimates, e.g. of a stripe empty in a
 * block, are left out and their neighbours closed up.  */
int observe_blocks_error (const double *values, size_t n, size_t stride,
                          size_t block_len, observe_error *error,
                          couette_status *status);

#endif
