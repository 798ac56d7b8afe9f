/* couette: the integrated autocorrelation time of a series with Sokal's
 * automatic window (A. Sokal, "Monte Carlo methods in statistical
 * mechanics", Cargese lectures 1996, Sec. 3; Madras and Sokal, J. Stat.
 * Phys. 50, 109 (1988)).
 *
 * Convention: tau_int = 1/2 + sum_{t >= 1} rho(t), with rho the
 * normalised autocorrelation, in rows (sampling intervals); the variance
 * of the mean of n rows is then 2 tau_int var(x) / n, and an AR(1) series
 * x_t = phi x_{t-1} + noise has tau_int = (1 + phi) / (2 (1 - phi)).
 *
 * The sum runs to the window W, the least W with W >= STATS_TAU_C
 * tau_int(W): its bias sum_{t > W} rho(t) is then of order
 * exp(-STATS_TAU_C) for an exponential decay while its noise stays small.
 * The error is Madras and Sokal's tau_int sqrt(2 (2 W + 1) / n), exact
 * for W >> tau_int and conservative at this window: on AR(1) series it
 * overstates the scatter of tau_int by about a quarter
 * (tests/check_stats.c, tau_errors_calibrated).  A
 * window that would pass n / STATS_TAU_MAX_FRACTION rows is not found:
 * converged = 0, and tau_int is the sum to that many rows, a lower bound
 * when the correlation is positive.  */
#ifndef COUETTE_STATS_TAU_H
#define COUETTE_STATS_TAU_H

#include <stddef.h>
#include "status.h"

#define STATS_TAU_C 6.0
#define STATS_TAU_MAX_FRACTION 10

typedef struct
{
  double tau;      /* tau_int in rows */
  double tau_err;
  size_t window;   /* W */
  int converged;   /* 1: the window was found */
} stats_tau_result;

/* tau_int of X[0..N-1] (N >= 2 * STATS_TAU_MAX_FRACTION, all finite, not
 * all equal). */
int stats_tau (const double *x, size_t n, stats_tau_result *result,
               couette_status *status);

#endif
