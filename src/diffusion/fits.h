/* couette: the two fits of Sec. IV that give a diffusion coefficient.
 *
 * fit_power: MSD(t) = 2 D t^b by nonlinear least squares (GSL
 *   gsl_multifit_nlinear, trust region with Levenberg-Marquardt steps);
 *   when |b - 1| <= FIT_DIFFUSIVE_TOL the motion is taken as diffusive and
 *   D is refitted with b = 1, a linear fit through the origin (gsl_fit_mul).
 * fit_exp: c(t) = A exp(-t/tau), and D = A tau (the integral of the
 *   fitted exponential), its error propagated with the A-tau covariance.
 *
 * ERR (may be NULL) holds one standard error per point; with it the
 * points are weighted by 1/err^2 and the parameter errors come from the
 * covariance as they are.  Without it the points have equal weight and the
 * covariance is scaled by chi^2/dof (the scatter estimates the error).
 * Points with t <= 0 (power law) are skipped, since t^b is not defined
 * there for every b.  */
#ifndef COUETTE_DIFFUSION_FITS_H
#define COUETTE_DIFFUSION_FITS_H

#include <stddef.h>
#include "status.h"

/* The paper's "b near 1 up to errors (+-0.02)". */
#define FIT_DIFFUSIVE_TOL 0.02

typedef struct
{
  double D, D_err;
  double b, b_err;     /* of the free fit, even when D was refitted */
  int diffusive;       /* 1: D is from the refit with b = 1 */
  double chi2;         /* of the fit that gave D */
  size_t dof;
} fit_power_result;

typedef struct
{
  double A, A_err;
  double tau, tau_err;
  double cov_A_tau;
  double D, D_err;     /* A tau */
  double chi2;
  size_t dof;
} fit_exp_result;

int fit_power (const double *t, const double *msd, const double *err,
               size_t n, fit_power_result *result, couette_status *status);
int fit_exp (const double *t, const double *c, const double *err,
             size_t n, fit_exp_result *result, couette_status *status);

#endif
