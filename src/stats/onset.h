/* couette: the onset of a lasting departure of a time series from zero
 * (the time a band forms: |A| above 3 block errors for 10 correlation
 * times).
 *
 * The series X (N rows) is averaged over consecutive blocks of BLOCK
 * rows, BLOCK about one correlation time, so that the block means m_j
 * are nearly independent.  The error of a block mean is estimated from
 * the differences of consecutive ones, sigma^2 = sum (m_{j+1} - m_j)^2
 * / (2 (blocks - 1)): a drift slow against a block, the onset itself,
 * hardly enters it, whereas the scatter of the m_j about their mean
 * would count the departure as noise.  The onset is the first block j
 * from which HOLD blocks in a row have |m_k| > LEVEL sigma, all of one
 * sign; its side is that sign.  */
#ifndef COUETTE_STATS_ONSET_H
#define COUETTE_STATS_ONSET_H

#include <stddef.h>
#include "status.h"

typedef struct
{
  int found;        /* 1: a lasting departure was seen */
  size_t block;     /* its first block (valid when found) */
  int side;         /* its sign, +1 or -1 (valid when found) */
  double level;     /* the mean of its HOLD blocks: the departure's size */
  double sigma;     /* the error of a block mean */
  size_t blocks;    /* the blocks of the series */
} stats_onset_result;

/* BLOCK >= 1, HOLD >= 1, LEVEL > 0, at least HOLD + 1 blocks; the values
 * finite.  COUETTE_EINVAL otherwise. */
int stats_onset (const double *x, size_t n, size_t block, size_t hold,
                 double level, stats_onset_result *result,
                 couette_status *status);

#endif
