/* couette: the jackknife error of a quantity derived from independent
 * runs (a decay rate of their mean, a ratio of means, a knee).
 *
 * ESTIMATE computes the quantity from all N runs but the one numbered
 * OMIT (OMIT = STATS_JACKKNIFE_ALL: from all of them).  With theta the
 * estimate from all runs and theta_i those leaving out run i, the
 * jackknife error is sqrt((N - 1) / N sum_i (theta_i - mean theta_i)^2)
 * and the bias-corrected estimate N theta - (N - 1) mean theta_i (Efron
 * and Tibshirani, An Introduction to the Bootstrap, ch. 11).  An
 * estimator that fails for one subset fails the whole, with its status. */
#ifndef COUETTE_STATS_JACKKNIFE_H
#define COUETTE_STATS_JACKKNIFE_H

#include <stddef.h>
#include <stdint.h>
#include "status.h"

#define STATS_JACKKNIFE_ALL SIZE_MAX

typedef int (*stats_estimator) (size_t omit, void *data, double *value,
                                couette_status *status);

typedef struct
{
  double value;      /* from all runs */
  double err;
  double unbiased;   /* bias-corrected */
} stats_jackknife_result;

/* N >= 2 runs. */
int stats_jackknife (size_t n, stats_estimator estimate, void *data,
                     stats_jackknife_result *result, couette_status *status);

#endif
