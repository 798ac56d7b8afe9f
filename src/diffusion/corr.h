/* couette: autocorrelation of a real series through the FFT.
 *
 * ACF[m] = 1/(n-m) sum_{k=0}^{n-1-m} x[k] x[k+m],  m = 0 .. n-1:
 * every pair of samples m apart is one time origin, and each lag is
 * normalised by its own number of pairs.  The series is zero-padded to at
 * least 2n (so the circular correlation of the FFT equals the linear one)
 * and the Wiener-Khinchin theorem gives the sum as the inverse transform
 * of |X|^2.  Plans are made once (FFTW_ESTIMATE, so that the same input
 * gives the same bits run after run) and reused for every series of
 * length n.  */
#ifndef COUETTE_DIFFUSION_CORR_H
#define COUETTE_DIFFUSION_CORR_H

#include <stddef.h>
#include "status.h"

typedef struct corr_plan corr_plan;

/* A plan for series of length N >= 1; NULL with STATUS on failure. */
corr_plan *corr_plan_alloc (size_t n, couette_status *status);
size_t corr_plan_length (const corr_plan *plan);
/* ACF (length n) = the normalised autocorrelation of X (length n). */
void corr_execute (corr_plan *plan, const double *x, double *acf);
/* SUM (length n) = sum_{k=0}^{n-1-m} x[k] x[k+m], without normalisation
 * (for accumulating over series of different lengths). */
void corr_execute_sum (corr_plan *plan, const double *x, double *sum);
void corr_plan_free (corr_plan *plan);

#endif
