/* couette: the diffusion coefficient of Sec. IV from a measured MSD and
 * VACF, each fitted over a window of lag times.
 *
 *   from the MSD:  r^2(t) = 2 D t^b on [from, to] (default: the second half
 *                  of the measured lags, the "long times" of the paper);
 *                  D refitted with b = 1 when |b - 1| <= 0.02 (fits.h)
 *                  and, as a check that needs no power law, D_slope: half
 *                  the slope of a straight line a + 2 D t on the same window
 *                  (an MSD that is diffusive but offset, 2 D (t - t_c),
 *                  gives b > 1 on a window not far beyond t_c)
 *   from the VACF: c(t) = A exp(-t/tau) on [from, to] (default: all
 *                  lags), D = A tau
 * With per-lag errors (from the spread between ensemble members) the
 * points are weighted by 1/err^2; without, they are equally weighted and
 * the parameter errors scaled by chi^2/dof.  Either way the points of an
 * MSD or VACF are correlated with each other, which the fit ignores, so
 * its errors understate the true uncertainty; the spread of D over
 * independent runs is the honest one.  */
#ifndef COUETTE_DIFFUSION_DIFFUSION_H
#define COUETTE_DIFFUSION_DIFFUSION_H

#include <stddef.h>
#include "status.h"
#include "diffusion/fits.h"

/* A window of lag times; NAN ends take the defaults above. */
typedef struct
{
  double from, to;
} diffusion_window;

typedef struct
{
  int have_msd, have_vacf;
  int msd_weighted, vacf_weighted;
  diffusion_window msd_window, vacf_window;   /* as used */
  size_t msd_points, vacf_points;
  fit_power_result msd;
  double D_slope, D_slope_err;
  fit_exp_result vacf;
} diffusion_estimate;

/* T (length N, increasing) with MSD and/or VACF (either may be NULL),
 * and their errors MSD_ERR, VACF_ERR (NULL: none). */
int diffusion_fit (const double *t, size_t n, const double *msd,
                   const double *msd_err, const double *vacf,
                   const double *vacf_err, diffusion_window msd_window,
                   diffusion_window vacf_window, diffusion_estimate *out,
                   couette_status *status);

#endif
