/* couette: statistics over runs of one scene from independent seeds --
 * the honest errors of mean profiles, and how far one engine's mean
 * profiles lie from another's.  (The speed-against-error report of
 * `couette bench --speed-error` prints them.) */
#ifndef COUETTE_SEEDS_H
#define COUETTE_SEEDS_H

#include <stddef.h>
#include "status.h"

/* Steady profiles of one run (stripes across the channel), its cost. */
typedef struct
{
  size_t stripes;
  double *density, *u_x, *temp;            /* temp = (T_x + T_y) / 2 */
  double *density_err, *u_x_err, *temp_err;
  double cpu_per_time;                     /* CPU seconds per time unit */
  double cpu;
} seeds_run;

void seeds_run_free (seeds_run *r);

/* Mean and standard error over K independent runs, stripe by stripe:
 * se = s / sqrt(K) with s the sample standard deviation over the runs
 * (stripes where fewer than 2 runs have a finite value get NaN).  This
 * is the honest error of a mean profile: it contains the slow drift of
 * the dense band, which block averages within one run miss. */
typedef struct
{
  size_t stripes, runs;
  double *mean[3], *se[3];     /* density, u_x, T */
  double cpu_per_time;         /* mean over the runs */
  double ly;                   /* the channel width */
  double asym;                 /* A of the mean density profile */
} seeds_summary;

/* The summary of runs RUNS[0..K-1] of a channel of width LY; release
 * with seeds_summary_free. */
int seeds_summarize (const seeds_run *runs, size_t k, double ly, seeds_summary *e,
                     couette_status *status);
void seeds_summary_free (seeds_summary *e);

/* A = <y> / (Ly/2) of the density profile DENSITY[0..STRIPES-1]. */
double seeds_asymmetry (const double *density, size_t stripes, double ly);

/* The rms over the stripes of the z score of field F (0 density, 1 u_x,
 * 2 T) of A against B (see seeds.c); *USED and *SUM2, when given, add
 * the stripes counted and their z^2. */
double seeds_error_in_se (const seeds_summary *a, const seeds_summary *b, int f,
                          size_t *used, double *sum2);

#endif
