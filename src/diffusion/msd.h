/* couette: mean square displacement of a series through the FFT.
 *
 * MSD[m] = 1/(n-m) sum_{k=0}^{n-1-m} (x[k+m] - x[k])^2,  m = 0 .. n-1,
 * every sample a time origin.  The algorithm of Kneller et al. and
 * Calandrini et al. (nMOLDYN): MSD(m) = S1(m) - 2 S2(m), with S1 the
 * mean of x[k]^2 + x[k+m]^2 over the pairs (a recursion over m) and S2 the
 * autocorrelation (corr.h), O(n log n) instead of O(n^2).
 *
 * S1 - 2 S2 cancels: with x ~ X and displacements ~ d the relative error
 * is ~ eps (X/d)^2.  A drifting coordinate (x along the flow) is therefore
 * first detrended, x'[k] = x[k] - x[0] - a k with a the end-to-end slope,
 * and the MSD restored exactly from
 * MSD(m) = MSD'(m) + 2 a m <x'[k+m] - x'[k]> + (a m)^2.
 * For a trajectory in d dimensions add the MSDs of its coordinates.  */
#ifndef COUETTE_DIFFUSION_MSD_H
#define COUETTE_DIFFUSION_MSD_H

#include <stddef.h>
#include "status.h"

typedef struct msd_plan msd_plan;

/* A plan for series of length N >= 1; NULL with STATUS on failure. */
msd_plan *msd_plan_alloc (size_t n, couette_status *status);
/* MSD (length n) of the series X (length n). */
void msd_execute (msd_plan *plan, const double *x, double *msd);
void msd_plan_free (msd_plan *plan);

/* MEAN[m] = 1/(n-m) sum_{k=0}^{n-1-m} (x[k+m] - x[k]): the mean
 * displacement at lag m, from prefix sums in O(n). */
void msd_displacement (size_t n, const double *x, double *mean);

#endif
