/* couette: the decay rate of an ensemble mean, with its error from the
 * scatter of the runs.
 *
 * Y holds RUNS x BINS values, row-major: run r's mean of the quantity
 * over time bin b (NaN where the run has none, e.g. after it stopped).
 * A bin's ensemble mean m_b and standard error e_b come from the runs
 * that have a value there (at least two).  The fit is ln m_b = c - rate
 * t_b over the bins with t_b >= TMIN and m_b > 3 e_b (so that ln m is
 * near linear in the noise), weighted by (m_b / e_b)^2 (stats_fit_loglinear).
 *
 * Two errors of the rate: rate_fit_err from those weights (scaled by the
 * Birge factor), which treats the bins as independent although the bins
 * of one run share its history; and rate_err, the jackknife over the
 * runs (stats_jackknife: each run left out in turn, same bins, same
 * weights), which does not.  A fitted bin keeps a positive mean with any
 * one of its c runs left out: that mean is <= 0 only if the run left out
 * has x >= c m, and then e >= m / sqrt(2), against m > 3 e.  */
#ifndef COUETTE_STATS_DECAY_H
#define COUETTE_STATS_DECAY_H

#include <stddef.h>
#include "status.h"

typedef struct
{
  double rate, rate_err, rate_fit_err, rate_unbiased;
  double first, first_err, last, last_err;   /* m, e of the first and last fitted bin */
  double t_first, t_last;
  size_t bins;     /* fitted */
  size_t runs;
} stats_decay_result;

/* RUNS >= 2.  COUETTE_ENUMERIC when fewer than 3 bins qualify
 * (result->bins says how many). */
int stats_decay (const double *y, size_t runs, size_t bins, const double *t,
                 double tmin, stats_decay_result *result,
                 couette_status *status);

#endif
