/* couette: does a relaxing series decay to zero or to a plateau?  Two
 * nested models fitted to binned values y_i +- e_i at times t_i:
 *
 *   zero     y = a exp(-rate (t - t_0))          (a, rate)
 *   plateau  y = c + a exp(-rate (t - t_0))      (c, a, rate)
 *
 * t_0 the first time, rate >= 0 (a free in sign: the plateau model also
 * describes a rise to c).  Both are weighted least squares (weights
 * 1/e_i^2).  For a fixed rate each model is linear in its amplitudes,
 * solved exactly; the rate is found on a log grid from 0.01 / span to
 * 10 / (the least spacing of the t_i), refined by golden sections
 * between the neighbours of the best grid point, and the zero model's
 * slowest grid rate stands for a constant.
 *
 * The comparison: the F-test of the nested pair, F = (chi2_zero -
 * chi2_plateau) / (chi2_plateau / dof_plateau) against F(1,
 * dof_plateau) (p_f: the probability of an F this large if the zero
 * model holds), and each model's goodness of fit (p: the probability of
 * a chi^2 this large with its dof).  The plateau's intervals come from
 * its profile chi^2 (the least chi^2 with c held fixed, over a and the
 * rate): c_lo .. c_hi where it is within Delta of its least, Delta = 1
 * (68 %) and 3.84 (95 %), each times the Birge factor max(1, chi2_plateau
 * / dof_plateau) when the plateau model does not describe the scatter;
 * an end the profile does not reach within 100 widths of the linear
 * error of c is infinite.  The plateau is resolved when its exponential
 * has fallen below exp(-3) = 5 % by the last time (rate span >= 3);
 * otherwise c is an extrapolation of a slow drift (a straight line is
 * the limit of a slow exponential, with any c) and says nothing.  */
#ifndef COUETTE_STATS_LIFETIME_H
#define COUETTE_STATS_LIFETIME_H

#include <stddef.h>
#include "status.h"

typedef struct
{
  double amp, rate, chi2, p;          /* the zero model */
  size_t dof;
} stats_lifetime_zero;

typedef struct
{
  double c, c_lo, c_hi, c_lo95, c_hi95;
  double amp, rate, chi2, p;          /* the plateau model */
  size_t dof;
  int resolved;                       /* rate span >= 3 */
} stats_lifetime_plateau;

typedef struct
{
  stats_lifetime_zero zero;
  stats_lifetime_plateau plateau;
  double delta_chi2;   /* chi2 of zero less chi2 of plateau, >= 0 */
  double f, p_f;       /* the F-test */
  double birge;        /* max(1, chi2_plateau / dof_plateau) */
  size_t points;
} stats_lifetime_result;

/* N >= 4 points with t strictly increasing, y finite, e > 0 and finite.
 * COUETTE_EINVAL otherwise (naming the point). */
int stats_lifetime (const double *t, const double *y, const double *e,
                    size_t n, stats_lifetime_result *result,
                    couette_status *status);

/* Several runs: Y holds RUNS x N values (run r's value at t_i in
 * y[r N + i]).  The mean over the runs at each t_i, with the error from
 * their scatter, is fitted as above (FIT); the bins of one run share its
 * history, which the chi^2 of FIT does not know, so the errors that
 * count are the jackknife over the runs (each left out in turn, the
 * means, errors and fits made again): of the plateau c, of both rates,
 * and of Delta chi^2.  */
typedef struct
{
  stats_lifetime_result fit;
  double c_err, zero_rate_err, plateau_rate_err, delta_chi2_err;
  size_t runs;
} stats_lifetime_runs_result;

/* RUNS >= 3, N >= 4, as stats_lifetime; COUETTE_EINVAL otherwise (a
 * time with no scatter between the runs included). */
int stats_lifetime_runs (const double *t, const double *y, size_t runs,
                         size_t n, stats_lifetime_runs_result *result,
                         couette_status *status);

#endif
