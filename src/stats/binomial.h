/* couette: exact (Clopper-Pearson) confidence bounds on a binomial
 * probability from K successes in N trials, and the binomial tail.
 *
 * stats_binomial_lower: the p with P(X >= K | p) = ALPHA, the one-sided
 *   1 - ALPHA lower bound: the ALPHA quantile of Beta(K, N - K + 1)
 *   (0 when K = 0).
 * stats_binomial_upper: the p with P(X <= K | p) = ALPHA: the 1 - ALPHA
 *   quantile of Beta(K + 1, N - K) (1 when K = N).
 * A two-sided 1 - 2 ALPHA interval is [lower, upper].  */
#ifndef COUETTE_STATS_BINOMIAL_H
#define COUETTE_STATS_BINOMIAL_H

#include "status.h"

/* 0 <= K <= N, N >= 1, 0 < ALPHA < 1/2. */
int stats_binomial_lower (unsigned k, unsigned n, double alpha, double *p,
                          couette_status *status);
int stats_binomial_upper (unsigned k, unsigned n, double alpha, double *p,
                          couette_status *status);
/* P(X <= K) for X ~ Binomial(N, P), 0 <= P <= 1. */
int stats_binomial_cdf (unsigned k, unsigned n, double p, double *cdf,
                        couette_status *status);

#endif
