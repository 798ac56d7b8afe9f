/* couette: standard errors of time averages from block means.
 *
 * Successive samples of a simulation are correlated, so the naive
 * sigma/sqrt(n) underestimates the error.  The samples of a measurement
 * are split into BLOCKS_COUNT blocks of equal length (from the number of
 * samples expected); each block gives its own estimate, and the error of
 * the whole-run estimate is the spread of the block estimates divided by
 * sqrt(number of blocks).  This is right when a block is long compared
 * with the correlation time: with 32 blocks of a run 2000 time units long
 * a block lasts 60, several times the decay times of Sec. IV.  */
#ifndef COUETTE_OBSERVE_BLOCKS_H
#define COUETTE_OBSERVE_BLOCKS_H

#include <stddef.h>

enum { BLOCKS_COUNT = 32 };

typedef struct
{
  size_t n_blocks;    /* <= BLOCKS_COUNT (fewer if fewer samples) */
  size_t block_len;   /* samples per block */
} observe_block_layout;

/* Layout for EXPECTED samples (>= 1). */
observe_block_layout observe_blocks_layout (size_t expected);
/* Block of sample number SAMPLE (samples past the expected number fall
 * into the last block). */
size_t observe_blocks_of (const observe_block_layout *layout, size_t sample);
/* Standard error of the mean from N block estimates VALUES[i*STRIDE]
 * that are finite (non-finite ones, e.g. a stripe empty in a block, are
 * left out): sd / sqrt(n).  NAN with fewer than 2 blocks. */
double observe_blocks_error (const double *values, size_t n, size_t stride);

#endif
