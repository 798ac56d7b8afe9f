/* couette: the error of the mean of a correlated series by blocking
 * (Flyvbjerg and Petersen, J. Chem. Phys. 91, 461 (1989)).
 *
 * Level 0 is the series itself; level k+1 averages the pairs of level k
 * (an odd last value is dropped), so a level-k value is the mean of a
 * block of 2^k rows.  At level k, with n_k values of sample variance s_k^2
 * (denominator n_k - 1), the error of the mean is err_k = s_k / sqrt(n_k),
 * itself uncertain by err_k / sqrt(2 (n_k - 1)).  err_k grows with k while
 * the blocks are shorter than the correlation time and levels off once
 * they are independent.
 *
 * The plateau is chosen by the rule of Lee, Needs and co. (Phys. Rev. E
 * 83, 066706 (2011)), which balances the bias of short blocks against
 * the noise of few blocks: the first level k whose block length B = 2^k
 * satisfies B^3 > 2 n (err_k / err_0)^4 (with (err_k / err_0)^2 the
 * level's estimate of 2 tau_int).  The bias of err at that level is then
 * of order tau_int / B, below its noise 1 / sqrt(2 n_k).  The plateau
 * counts only if it has at least STATS_BLOCKING_MIN_BLOCKS blocks; when
 * it has not, the series is too short for its correlation time:
 * converged = 0, and err is that of the deepest level with
 * STATS_BLOCKING_MIN_BLOCKS blocks, a lower bound when the correlation is
 * positive. */
#ifndef COUETTE_STATS_BLOCKING_H
#define COUETTE_STATS_BLOCKING_H

#include <stddef.h>
#include "status.h"

/* An error from fewer blocks is uncertain by more than
 * 1/sqrt(2 * 7) = 27 %, and (mean / err)^2 of a zero-mean series, a
 * Student t^2 with blocks - 1 degrees of freedom, would have no finite
 * variance below 5 blocks. */
#define STATS_BLOCKING_MIN_BLOCKS 8

typedef struct
{
  size_t nmax;     /* longest series it takes */
  size_t levels;   /* levels of the last analysis (n_k >= 2) */
  size_t *blocks;  /* n_k */
  double *err;     /* err_k */
  double *err_err; /* uncertainty of err_k */
  double *work;    /* the current level's values */
} stats_blocking_workspace;

typedef struct
{
  double mean;     /* of the whole series */
  double err;      /* error of the mean at the plateau */
  double err_err;  /* its uncertainty */
  size_t level;    /* the plateau level (block length 2^level rows) */
  size_t blocks;   /* blocks at that level */
  int converged;   /* 1: a plateau with enough blocks was found */
} stats_blocking_result;

stats_blocking_workspace *stats_blocking_alloc (size_t nmax,
                                                couette_status *status);
void stats_blocking_free (stats_blocking_workspace *w);
/* The analysis of X[0..N-1] (2 <= N <= w->nmax, all finite). */
int stats_blocking (const double *x, size_t n, stats_blocking_workspace *w,
                    stats_blocking_result *result, couette_status *status);

#endif
