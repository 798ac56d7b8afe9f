/* couette: the statistics module (src/stats/) against known answers.
 *
 * Random data come from gsl_rng_mt19937 with fixed seeds, so every run
 * sees the same numbers and each assertion is a deterministic statement
 * about those data.  "Within 3 errors" of a single estimate would fail
 * for about 3 seeds in 1000.  The calibration tests repeat an estimate
 * over R = 400 independent replicas and look at the pulls (estimate -
 * truth) / error: for honest errors their mean is 0 within its own error
 * sd / sqrt(R) and their standard deviation 1 within sd / sqrt(2 (R - 1));
 * both are asserted to 3 of those errors.
 *
 * AR(1) series: x_t = phi x_{t-1} + sqrt(1 - phi^2) eps_t, eps standard
 * normal, started from the stationary law: variance 1, autocorrelation
 * phi^t, tau_int = (1 + phi) / (2 (1 - phi)) in the convention of
 * stats/tau.h (tau_int = 1/2 + sum_{t >= 1} rho(t)).  */
#include <config.h>
#include <check.h>
#include "check_main.h"
#include <math.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>
#include <gsl/gsl_randist.h>
#include <gsl/gsl_rng.h>
#include <gsl/gsl_statistics_double.h>

#include "status.h"
#include "stats/binomial.h"
#include "stats/blocking.h"
#include "stats/decay.h"
#include "stats/fit.h"
#include "stats/hinge.h"
#include "stats/jackknife.h"
#include "stats/seeds.h"
#include "stats/tau.h"
#include "stats/welch.h"

enum { REPLICAS = 400 };

static gsl_rng *
seeded (unsigned long seed)
{
  gsl_rng *rng = gsl_rng_alloc (gsl_rng_mt19937);
  gsl_rng_set (rng, seed);
  return rng;
}

static double *
ar1 (size_t n, double phi, unsigned long seed)
{
  gsl_rng *rng = seeded (seed);
  double *x = malloc (n * sizeof *x), s = sqrt (1.0 - phi * phi);
  x[0] = gsl_ran_gaussian (rng, 1.0);
  for (size_t t = 1; t < n; t++)
    x[t] = phi * x[t - 1] + s * gsl_ran_gaussian (rng, 1.0);
  gsl_rng_free (rng);
  return x;
}

/* The variance of the mean of B consecutive values of a unit-variance
 * AR(1) series, times B: 2 tau_int less the finite-B correction. */
static double
ar1_block_var (double phi, double B)
{
  return (1.0 + phi) / (1.0 - phi)
    - 2.0 * phi * (1.0 - pow (phi, B)) / (B * (1.0 - phi) * (1.0 - phi));
}

/* Mean and standard deviation of the pulls, asserted as in the header. */
static void
assert_pulls (const double *pull, size_t r, const char *what)
{
  double m = gsl_stats_mean (pull, 1, r), sd = gsl_stats_sd (pull, 1, r);
  double em = sd / sqrt ((double) r), esd = sd / sqrt (2.0 * (double) (r - 1));
  ck_assert_msg (fabs (m) <= 3.0 * em, "%s: pull mean %g +- %g", what, m, em);
  ck_assert_msg (fabs (sd - 1.0) <= 3.0 * esd, "%s: pull sd %g +- %g", what,
                 sd, esd);
}

/* ---- blocking ---------------------------------------------------------- */

START_TEST (blocking_ar1_plateau)
{
  const size_t n = 1 << 17;
  const double phi = 0.9;
  double *x = ar1 (n, phi, 11);
  couette_status st;
  stats_blocking_workspace *w = stats_blocking_alloc (n, &st);
  stats_blocking_result r;
  ck_assert_ptr_nonnull (w);
  ck_assert_int_eq (stats_blocking (x, n, w, &r, &st), 0);
  double truth = sqrt (ar1_block_var (phi, (double) n) / (double) n);
  ck_assert_msg (r.converged, "no plateau in %zu values, tau_int 9.5", n);
  /* the plateau is where blocks are much longer than tau_int = 9.5 */
  ck_assert_msg ((1 << r.level) >= 100, "plateau at blocks of %d", 1 << r.level);
  /* at that level the estimate is unbiased for the block variance ... */
  double expect = sqrt (ar1_block_var (phi, (double) (1 << r.level))
                        / (double) n);
  ck_assert_msg (fabs (r.err - expect) <= 3.0 * r.err_err,
                 "err %g +- %g, expected %g at level %zu", r.err, r.err_err,
                 expect, r.level);
  /* ... which is the true error up to the finite-block bias, asserted
   * below 5 % (a plateau taken too early shows as more) */
  ck_assert_msg (fabs (expect / truth - 1.0) < 0.05, "bias %g", expect / truth);
  ck_assert_msg (fabs (r.mean) <= 3.0 * truth, "mean %g, error %g", r.mean,
                 truth);
  /* the levels below the plateau underestimate: the first is the naive
   * error 1/sqrt(n), sqrt(2 tau_int) = 4.4 times too small */
  ck_assert_msg (w->err[0] < 0.3 * truth, "level 0 err %g", w->err[0]);
  stats_blocking_free (w);
  free (x);
}
END_TEST

START_TEST (blocking_white_noise)
{
  /* uncorrelated values: the plateau is (nearly) at once, and the error
   * is 1/sqrt(n) */
  const size_t n = 10000;
  double *x = ar1 (n, 0.0, 12);
  stats_blocking_workspace *w = stats_blocking_alloc (n, NULL);
  stats_blocking_result r;
  ck_assert_int_eq (stats_blocking (x, n, w, &r, NULL), 0);
  ck_assert (r.converged);
  ck_assert_msg (fabs (r.err - 1.0 / sqrt ((double) n)) <= 3.0 * r.err_err,
                 "err %g +- %g", r.err, r.err_err);
  stats_blocking_free (w);
  free (x);
}
END_TEST

START_TEST (blocking_errors_calibrated)
{
  /* pulls of the mean over REPLICAS AR(1) series, phi = 0.9 (tau_int =
   * 9.5) of 2^14 rows: the plateau (blocks of 256, 64 of them) leaves a
   * bias of 2 % in the error and a Student-t width sqrt(63/61) = 1.016,
   * both inside the 3 sd window of 0.1 */
  const size_t n = 1 << 14;
  stats_blocking_workspace *w = stats_blocking_alloc (n, NULL);
  double pull[REPLICAS];
  for (int k = 0; k < REPLICAS; k++)
    {
      double *x = ar1 (n, 0.9, 1000 + k);
      stats_blocking_result r;
      ck_assert_int_eq (stats_blocking (x, n, w, &r, NULL), 0);
      ck_assert (r.converged);
      pull[k] = r.mean / r.err;
      free (x);
    }
  assert_pulls (pull, REPLICAS, "blocking mean");
  stats_blocking_free (w);
}
END_TEST

START_TEST (blocking_too_short)
{
  /* tau_int = 99.5 rows in 1000 rows: no level with 8 blocks of
   * independent values exists */
  const size_t n = 1000;
  const double phi = 0.99;
  double *x = ar1 (n, phi, 13);
  stats_blocking_workspace *w = stats_blocking_alloc (n, NULL);
  stats_blocking_result r;
  ck_assert_int_eq (stats_blocking (x, n, w, &r, NULL), 0);
  ck_assert_msg (!r.converged, "plateau claimed at level %zu", r.level);
  ck_assert_uint_ge (r.blocks, STATS_BLOCKING_MIN_BLOCKS);
  /* the error it gives is a lower bound */
  ck_assert (r.err < sqrt (ar1_block_var (phi, (double) n) / (double) n));
  stats_blocking_free (w);
  free (x);
}
END_TEST

START_TEST (blocking_rejects_bad_input)
{
  double x[4] = { 1, 2, NAN, 4 };
  couette_status st;
  stats_blocking_workspace *w = stats_blocking_alloc (4, &st);
  stats_blocking_result r;
  ck_assert_int_eq (stats_blocking (x, 4, w, &r, &st), COUETTE_EINVAL);
  ck_assert_ptr_nonnull (strstr (st.msg, "value 2"));
  ck_assert_int_eq (stats_blocking (x, 5, w, &r, &st), COUETTE_EINVAL);
  ck_assert_ptr_null (stats_blocking_alloc (1, &st));
  stats_blocking_free (w);
}
END_TEST

/* ---- tau_int ------------------------------------------------------------ */

START_TEST (tau_ar1)
{
  const size_t n = 1 << 17;
  const double phis[] = { 0.0, 0.5, 0.9 };
  for (int j = 0; j < 3; j++)
    {
      double phi = phis[j], truth = (1.0 + phi) / (2.0 * (1.0 - phi));
      double *x = ar1 (n, phi, 21 + j);
      stats_tau_result r;
      couette_status st;
      ck_assert_int_eq (stats_tau (x, n, &r, &st), 0);
      ck_assert (r.converged);
      ck_assert_msg (fabs (r.tau - truth) <= 3.0 * r.tau_err,
                     "phi %g: tau %g +- %g, true %g (window %zu)", phi, r.tau,
                     r.tau_err, truth, r.window);
      ck_assert_uint_ge (r.window, (size_t) (STATS_TAU_C * r.tau));
      free (x);
    }
}
END_TEST

START_TEST (tau_errors_calibrated)
{
  /* pulls of tau_int over REPLICAS AR(1) series, phi = 0.8 (tau_int =
   * 4.5) of 5000 rows: the window bias phi^(W+1)/(1-phi) ~ 0.01 is a
   * tenth of the error 0.3, so the mean is 0.  Madras and Sokal's error
   * is conservative at W ~ 6 tau_int (see stats/tau.h): the width is
   * asserted at most 1 (+ 3 sd) and at least 2/3 (an error that overstates
   * by more than 1.5 would be of little use) */
  const double phi = 0.8, truth = (1.0 + phi) / (2.0 * (1.0 - phi));
  double pull[REPLICAS];
  for (int k = 0; k < REPLICAS; k++)
    {
      double *x = ar1 (5000, phi, 5000 + k);
      stats_tau_result r;
      ck_assert_int_eq (stats_tau (x, 5000, &r, NULL), 0);
      pull[k] = (r.tau - truth) / r.tau_err;
      free (x);
    }
  double m = gsl_stats_mean (pull, 1, REPLICAS);
  double sd = gsl_stats_sd (pull, 1, REPLICAS);
  ck_assert_msg (fabs (m) <= 3.0 * sd / sqrt (REPLICAS), "pull mean %g", m);
  ck_assert_msg (sd >= 2.0 / 3.0
                 && sd <= 1.0 + 3.0 * sd / sqrt (2.0 * (REPLICAS - 1)),
                 "pull sd %g", sd);
}
END_TEST

START_TEST (tau_too_short)
{
  /* tau_int = 999.5 rows in 2000 rows: the window would pass 200 rows */
  double *x = ar1 (2000, 0.999, 31);
  stats_tau_result r;
  ck_assert_int_eq (stats_tau (x, 2000, &r, NULL), 0);
  ck_assert (!r.converged);
  ck_assert_uint_eq (r.window, 2000 / STATS_TAU_MAX_FRACTION);
  double flat[40] = { 0 };
  couette_status st;
  ck_assert_int_eq (stats_tau (flat, 40, &r, &st), COUETTE_EINVAL);
  ck_assert_int_eq (stats_tau (flat, 10, &r, &st), COUETTE_EINVAL);
  free (x);
}
END_TEST

START_TEST (blocking_agrees_with_tau)
{
  /* the two estimates of one error: err^2 = 2 tau_int var / n; each is
   * uncertain by a few per cent (err_err/err = 2 %, tau_err/tau = 3 % at
   * n = 2^17), so 15 % is 3 combined errors of the ratio */
  const size_t n = 1 << 17;
  double *x = ar1 (n, 0.7, 41);
  stats_blocking_workspace *w = stats_blocking_alloc (n, NULL);
  stats_blocking_result b;
  stats_tau_result t;
  ck_assert_int_eq (stats_blocking (x, n, w, &b, NULL), 0);
  ck_assert_int_eq (stats_tau (x, n, &t, NULL), 0);
  double v = gsl_stats_variance (x, 1, n);
  double ratio = b.err * b.err / (2.0 * t.tau * v / (double) n);
  ck_assert_msg (fabs (ratio - 1.0) < 0.15, "ratio %g", ratio);
  stats_blocking_free (w);
  free (x);
}
END_TEST

/* ---- fits --------------------------------------------------------------- */

enum { NPOINTS = 20 };

START_TEST (fit_linear_calibrated)
{
  gsl_rng *rng = seeded (51);
  double x[NPOINTS], y[NPOINTS], e[NPOINTS], p0[REPLICAS], p1[REPLICAS];
  for (int k = 0; k < REPLICAS; k++)
    {
      for (int i = 0; i < NPOINTS; i++)
        {
          x[i] = i;
          e[i] = 0.1 + 0.05 * i;
          y[i] = 1.0 + 0.5 * x[i] + gsl_ran_gaussian (rng, e[i]);
        }
      stats_fit_result r;
      ck_assert_int_eq (stats_fit_linear (x, y, e, NPOINTS, &r, NULL), 0);
      ck_assert_uint_eq (r.dof, NPOINTS - 2);
      p0[k] = (r.c0 - 1.0) / sqrt (r.cov00);
      p1[k] = (r.c1 - 0.5) / sqrt (r.cov11);
    }
  assert_pulls (p0, REPLICAS, "intercept");
  assert_pulls (p1, REPLICAS, "slope");
  gsl_rng_free (rng);
}
END_TEST

START_TEST (fit_loglinear_decay_calibrated)
{
  /* y = 2 exp(-0.3 t) with 5 % noise: the log bias -(0.05)^2/2 is the
   * same at every point and goes into the intercept, not the rate */
  gsl_rng *rng = seeded (52);
  double t[NPOINTS], y[NPOINTS], e[NPOINTS], pull[REPLICAS];
  for (int k = 0; k < REPLICAS; k++)
    {
      for (int i = 0; i < NPOINTS; i++)
        {
          t[i] = 0.5 * i;
          double m = 2.0 * exp (-0.3 * t[i]);
          e[i] = 0.05 * m;
          y[i] = m + gsl_ran_gaussian (rng, e[i]);
        }
      stats_fit_result r;
      ck_assert_int_eq (stats_fit_loglinear (t, y, e, NPOINTS, &r, NULL), 0);
      pull[k] = (-r.c1 - 0.3) / sqrt (r.cov11);
    }
  assert_pulls (pull, REPLICAS, "decay rate");
  gsl_rng_free (rng);
}
END_TEST

START_TEST (fit_rejects_bad_input)
{
  double x[3] = { 0, 1, 2 }, y[3] = { 1, -1, 1 }, e[3] = { 1, 1, 1 };
  stats_fit_result r;
  couette_status st;
  ck_assert_int_eq (stats_fit_loglinear (x, y, e, 3, &r, &st), COUETTE_EINVAL);
  ck_assert_ptr_nonnull (strstr (st.msg, "point 1"));
  e[2] = 0;
  ck_assert_int_eq (stats_fit_linear (x, y, e, 3, &r, &st), COUETTE_EINVAL);
  ck_assert_int_eq (stats_fit_linear (x, y, e, 2, &r, &st), COUETTE_EINVAL);
}
END_TEST

/* ---- jackknife ---------------------------------------------------------- */

typedef struct
{
  size_t runs;
  const double *y;
} sample;

/* The mean of the values but the one numbered OMIT. */
static int
mean_of (size_t omit, void *data, double *value, couette_status *status)
{
  const sample *e = data;
  double s = 0.0;
  size_t c = 0;
  (void) status;
  for (size_t r = 0; r < e->runs; r++)
    if (r != omit)
      {
        s += e->y[r];
        c++;
      }
  *value = s / (double) c;
  return 0;
}

/* Fails when run 3 is left out, as an estimator with too few runs would. */
static int
fails_without_3 (size_t omit, void *data, double *value,
                 couette_status *status)
{
  if (omit == 3)
    return couette_fail (status, COUETTE_ENUMERIC, "no estimate");
  return mean_of (omit, data, value, status);
}

START_TEST (jackknife_of_a_mean)
{
  /* for the mean the jackknife error is exactly s / sqrt(n) and the
   * bias correction does nothing (to rounding, 1e-12 relative) */
  double y[7] = { 3, 1, 4, 1, 5, 9, 2 };
  sample e = { 7, y };
  stats_jackknife_result r;
  ck_assert_int_eq (stats_jackknife (7, mean_of, &e, &r, NULL), 0);
  double se = gsl_stats_sd (y, 1, 7) / sqrt (7.0);
  ck_assert_double_eq_tol (r.err, se, 1e-12 * se);
  ck_assert_double_eq_tol (r.unbiased, r.value, 1e-12 * r.value);
  ck_assert_double_eq_tol (r.value, 25.0 / 7.0, 1e-12);
  couette_status st;
  ck_assert_int_eq (stats_jackknife (7, fails_without_3, &e, &r, &st),
                    COUETTE_ENUMERIC);
  ck_assert_str_eq (st.msg, "leaving out run 3: no estimate");
  ck_assert_int_eq (stats_jackknife (1, mean_of, &e, &r, &st), COUETTE_EINVAL);
}
END_TEST

START_TEST (decay_rate_calibrated)
{
  /* RUNS runs of A_r exp(-0.2 t) + noise (A_r = 1 +- 0.2 from run to
   * run, noise 0.02 per bin), the rate of their mean from stats_decay;
   * its jackknife error over the runs is honest.  The noise stays below
   * the mean by 15 times at the last bin, so the log bias is < 0.3 % of
   * the rate's error.  */
  enum { RUNS = 20, PTS = 12 };
  gsl_rng *rng = seeded (61);
  double t[PTS], y[RUNS * PTS], pull[REPLICAS], pull_fit[REPLICAS];
  for (int i = 0; i < PTS; i++)
    t[i] = i;
  for (int k = 0; k < REPLICAS; k++)
    {
      for (int r = 0; r < RUNS; r++)
        {
          double A = 1.0 + gsl_ran_gaussian (rng, 0.2);
          for (int i = 0; i < PTS; i++)
            y[r * PTS + i] = A * exp (-0.2 * t[i]) + gsl_ran_gaussian (rng, 0.02);
        }
      stats_decay_result d;
      ck_assert_int_eq (stats_decay (y, RUNS, PTS, t, 0.0, &d, NULL), 0);
      ck_assert_uint_eq (d.bins, PTS);
      pull[k] = (d.rate - 0.2) / d.rate_err;
      pull_fit[k] = (d.rate - 0.2) / d.rate_fit_err;
    }
  assert_pulls (pull, REPLICAS, "jackknife rate");
  /* the fit's own error counts the amplitude scatter, common to all bins
   * of a run, as independent noise in each bin and overstates the error
   * of the rate by far (pull width well below 1/2) */
  ck_assert_double_lt (gsl_stats_sd (pull_fit, 1, REPLICAS), 0.5);
  gsl_rng_free (rng);
}
END_TEST

START_TEST (decay_needs_resolved_bins)
{
  /* two runs whose mean is within 3 errors of 0 after the first bins:
   * fewer than 3 bins qualify */
  double t[5] = { 0, 1, 2, 3, 4 };
  double y[10] = { 1.0, 0.5, 0.1, -0.2, 0.3,
                   1.1, 0.6, -0.1, 0.2, -0.3 };
  stats_decay_result d;
  couette_status st;
  ck_assert_int_eq (stats_decay (y, 2, 5, t, 0.0, &d, &st), COUETTE_ENUMERIC);
  ck_assert_uint_eq (d.bins, 2);
  ck_assert_int_eq (stats_decay (y, 1, 5, t, 0.0, &d, &st), COUETTE_EINVAL);
}
END_TEST

/* ---- hinge -------------------------------------------------------------- */

START_TEST (hinge_exact_knee)
{
  /* noiseless: y = 2 + 5 max(0, 0.82 - x) on x = 0.70, 0.72, ..., 0.98;
   * the grid (step 0.001) holds 0.82 and chi^2 = 0 there */
  double x[15], y[15], e[15];
  for (int i = 0; i < 15; i++)
    {
      x[i] = 0.70 + 0.02 * i;
      y[i] = 2.0 + 5.0 * fmax (0.0, 0.82 - x[i]);
      e[i] = 0.01;
    }
  stats_hinge_workspace *w = stats_hinge_alloc (15, NULL);
  stats_hinge_result r;
  ck_assert_int_eq (stats_hinge (x, y, e, 15, STATS_HINGE_BELOW, 0.001, w, &r,
                                 NULL), 0);
  ck_assert_double_eq_tol (r.knee, 0.82, 1e-9);
  ck_assert_double_eq_tol (r.slope, 5.0, 1e-9);
  ck_assert_double_eq_tol (r.plateau, 2.0, 1e-9);
  ck_assert (r.bounded);
  ck_assert_double_le (r.knee_lo, 0.82);
  ck_assert_double_ge (r.knee_hi, 0.82);
  /* the mirror model on mirrored data */
  for (int i = 0; i < 15; i++)
    y[i] = 2.0 - 5.0 * fmax (0.0, x[i] - 0.86);
  ck_assert_int_eq (stats_hinge (x, y, e, 15, STATS_HINGE_ABOVE, 0.001, w, &r,
                                 NULL), 0);
  ck_assert_double_eq_tol (r.knee, 0.86, 1e-9);
  ck_assert_double_eq_tol (r.slope, 5.0, 1e-9);
  stats_hinge_free (w);
}
END_TEST

START_TEST (hinge_interval_covers)
{
  /* REPLICAS noisy hinges: the 68 % profile interval (widened by half a
   * grid step each side for the grid) holds the true knee in a fraction
   * near 0.68; binomial sd sqrt(0.68 * 0.32 / 400) = 0.023, so 0.68 +-
   * 0.07 is 3 sd (a Birge factor ignored or a chi^2 + 4 interval is far
   * outside) */
  gsl_rng *rng = seeded (71);
  double x[15], y[15], e[15];
  int covered = 0;
  stats_hinge_workspace *w = stats_hinge_alloc (15, NULL);
  for (int k = 0; k < REPLICAS; k++)
    {
      for (int i = 0; i < 15; i++)
        {
          x[i] = 0.70 + 0.02 * i;
          e[i] = 0.05;
          y[i] = 2.0 + 5.0 * fmax (0.0, 0.815 - x[i])
            + gsl_ran_gaussian (rng, e[i]);
        }
      stats_hinge_result r;
      ck_assert_int_eq (stats_hinge (x, y, e, 15, STATS_HINGE_BELOW, 0.001, w,
                                     &r, NULL), 0);
      covered += r.knee_lo - 0.0005 <= 0.815 && 0.815 <= r.knee_hi + 0.0005;
    }
  double f = covered / (double) REPLICAS;
  ck_assert_msg (fabs (f - 0.68) <= 0.07, "coverage %g", f);
  stats_hinge_free (w);
  gsl_rng_free (rng);
}
END_TEST

START_TEST (hinge_rejects_bad_input)
{
  double x[5] = { 0, 1, 2, 3, 4 }, y[5] = { 0 }, e[5] = { 1, 1, 1, 1, 1 };
  stats_hinge_workspace *w = stats_hinge_alloc (5, NULL);
  stats_hinge_result r;
  couette_status st;
  ck_assert_int_eq (stats_hinge (x, y, e, 4, STATS_HINGE_BELOW, 0.1, w, &r,
                                 &st), COUETTE_EINVAL);
  ck_assert_int_eq (stats_hinge (x, y, e, 5, STATS_HINGE_BELOW, 0.0, w, &r,
                                 &st), COUETTE_EINVAL);
  e[3] = NAN;
  ck_assert_int_eq (stats_hinge (x, y, e, 5, STATS_HINGE_BELOW, 0.1, w, &r,
                                 &st), COUETTE_EINVAL);
  ck_assert_ptr_nonnull (strstr (st.msg, "point 3"));
  stats_hinge_free (w);
}
END_TEST

/* ---- binomial ----------------------------------------------------------- */

START_TEST (binomial_tabulated)
{
  /* two-sided 95 % Clopper-Pearson intervals as tabulated (e.g. Conover,
   * Practical Nonparametric Statistics, Table A4), to the 4 digits given */
  static const struct { unsigned k, n; double lo, hi; } tab[] = {
    { 0, 10, 0.0, 0.3085 },
    { 1, 10, 0.0025, 0.4450 },
    { 5, 10, 0.1871, 0.8129 },
    { 10, 10, 0.6915, 1.0 },
    { 10, 20, 0.2720, 0.7280 },
  };
  for (size_t i = 0; i < sizeof tab / sizeof tab[0]; i++)
    {
      double lo, hi;
      ck_assert_int_eq (stats_binomial_lower (tab[i].k, tab[i].n, 0.025, &lo,
                                              NULL), 0);
      ck_assert_int_eq (stats_binomial_upper (tab[i].k, tab[i].n, 0.025, &hi,
                                              NULL), 0);
      ck_assert_msg (fabs (lo - tab[i].lo) <= 5e-5 && fabs (hi - tab[i].hi)
                     <= 5e-5, "%u of %u: [%.5f, %.5f]", tab[i].k, tab[i].n,
                     lo, hi);
    }
}
END_TEST

START_TEST (binomial_defining_property)
{
  /* the bounds solve the tail equations they are defined by (the
   * binomial sums of GSL against its inverse beta, to 1e-9), and the
   * closed forms alpha^(1/n) for K = N and 1 - alpha^(1/n) for K = 0 */
  for (unsigned n = 1; n <= 40; n += 3)
    for (unsigned k = 0; k <= n; k++)
      {
        double lo, hi, c;
        ck_assert_int_eq (stats_binomial_lower (k, n, 0.05, &lo, NULL), 0);
        ck_assert_int_eq (stats_binomial_upper (k, n, 0.05, &hi, NULL), 0);
        if (k > 0)
          {
            /* P(X >= k | lo) = 1 - P(X <= k - 1 | lo) */
            ck_assert_int_eq (stats_binomial_cdf (k - 1, n, lo, &c, NULL), 0);
            ck_assert_double_eq_tol (1.0 - c, 0.05, 1e-9);
          }
        if (k < n)
          {
            ck_assert_int_eq (stats_binomial_cdf (k, n, hi, &c, NULL), 0);
            ck_assert_double_eq_tol (c, 0.05, 1e-9);
          }
        if (k == n)
          ck_assert_double_eq_tol (lo, pow (0.05, 1.0 / n), 1e-9);
        if (k == 0)
          ck_assert_double_eq_tol (hi, 1.0 - pow (0.05, 1.0 / n), 1e-9);
      }
  couette_status st;
  double p;
  ck_assert_int_eq (stats_binomial_lower (5, 4, 0.05, &p, &st), COUETTE_EINVAL);
  ck_assert_int_eq (stats_binomial_upper (1, 4, 0.7, &p, &st), COUETTE_EINVAL);
  ck_assert_int_eq (stats_binomial_cdf (1, 4, NAN, &p, &st), COUETTE_EINVAL);
}
END_TEST

/* --- seeds ---------------------------------------------------------- */

/* Three runs and one without a finite A, by hand: |A| = 0.1, 0.2, 0.3
 * (mean 0.2, sd 0.1, error 0.1/sqrt(3)); A sign(v_d) = 0.1, -0.2, 0.3;
 * decided: |A| > 3 A_err for the first two (A_err 0.01, 0.05) but not
 * the third (0.2); of those the first follows (A > 0, v_d > 0), the
 * second does not (A < 0, v_d > 0).  chi2 = (100 + 16 + 2.25) / 3;
 * t^2 moments of nu = 7: 7/5 and 2 49 6 / (25 3) = 7.84.  Round-off of
 * a few operations: 1e-12. */
START_TEST (seeds_by_hand)
{
  stats_seed_run r[4];
  for (int i = 0; i < 4; i++)
    r[i] = (stats_seed_run) { 1.0, NAN, NAN, 1, 8.0, NAN, 10.0, 5.0, 1.0, 100.0, 0.0, 0.0 };
  r[0].a = 0.1; r[0].a_err = 0.01; r[0].dn = 4.0; r[0].tau_rise = 50.0;
  r[1].a = -0.2; r[1].a_err = 0.05; r[1].dn = -6.0; r[1].a_converged = 0;
  r[2].a = -0.3; r[2].a_err = 0.2; r[2].sign_vd = -1.0; r[2].dn = -8.0; r[2].tau_rise = 70.0;
  stats_seeds_result e;
  ck_assert_int_eq (stats_seeds (r, 4, &e, NULL), 0);
  ck_assert_uint_eq (e.runs, 3);
  ck_assert (fabs (e.abs_a - 0.2) < 1e-12);
  ck_assert (fabs (e.abs_a_err - 0.1 / sqrt (3.0)) < 1e-12);
  ck_assert (fabs (e.al_a - 0.2 / 3.0) < 1e-12);
  ck_assert_uint_eq (e.decided, 2);
  ck_assert_uint_eq (e.followed, 1);
  ck_assert_uint_eq (e.unconverged, 1);
  ck_assert (fabs (e.follow - 0.5) < 1e-12 && fabs (e.follow_err - 0.5 / sqrt (2.0)) < 1e-12);
  ck_assert (e.follow_lo95 > 0.0 && e.follow_lo95 < 0.5);
  ck_assert (fabs (e.chi2 - (100.0 + 16.0 + 2.25) / 3.0) < 1e-12);
  ck_assert (fabs (e.chi2_ref - 1.4) < 1e-12);
  ck_assert (fabs (e.chi2_sd - sqrt (3.0 * 7.84) / 3.0) < 1e-12);
  ck_assert (fabs (e.dn - 6.0) < 1e-12 && fabs (e.dn_err - 2.0 / sqrt (3.0)) < 1e-12);
  ck_assert (fabs (e.tau_rise - 60.0) < 1e-12);
  ck_assert (fabs (e.tau_rise_err - 10.0) < 1e-12);
  ck_assert_uint_eq (e.resolved, 2);
  ck_assert (e.t_obs == 200.0 && e.switches == 2.0);
  /* none left: no means */
  ck_assert_int_eq (stats_seeds (r + 3, 1, &e, NULL), 0);
  ck_assert_uint_eq (e.runs, 0);
  ck_assert (isnan (e.abs_a) && isnan (e.chi2));
}
END_TEST

/* The t^2 moments are those of t^2 itself: 200000 draws of z^2 /
 * (chi^2_7 / 7) have mean 1.4 to sqrt(7.84 / 200000) = 0.0063; bound
 * 0.03 (4.8 of those; the fourth moment of t_7 is finite, so the mean
 * of t^2 is near Gaussian at this size). */
START_TEST (t2_moments_are_student)
{
  gsl_rng *g = gsl_rng_alloc (gsl_rng_mt19937);
  gsl_rng_set (g, 81);
  double mean, var, sum = 0.0;
  size_t n = 200000;
  ck_assert_int_eq (stats_t2_moments (7.0, &mean, &var, NULL), 0);
  for (size_t i = 0; i < n; i++)
    {
      double t = gsl_ran_tdist (g, 7.0);
      sum += t * t;
    }
  ck_assert_msg (fabs (sum / (double) n - mean) < 0.03, "mean t^2 %g, want %g",
                 sum / (double) n, mean);
  couette_status st;
  ck_assert_int_eq (stats_t2_moments (4.0, &mean, &var, &st), COUETTE_EINVAL);
  ck_assert (strstr (st.msg, "nu = 4") != NULL);
  gsl_rng_free (g);
}
END_TEST

/* --- Welch ---------------------------------------------------------- */

/* Cases the formula reduces to: equal errors from equal seed counts n
 * give the pooled 2 (n - 1); a reference without scatter (error 0) gives
 * the n - 1 of the other mean; and a swap changes only the sign of t.
 * Round-off of a few operations: 1e-12 relative. */
START_TEST (welch_limits)
{
  stats_welch_result r, q;
  ck_assert_int_eq (stats_welch (1.0, 0.2, 5, 0.5, 0.2, 5, &r, NULL), 0);
  ck_assert (fabs (r.dof - 8.0) < 1e-12 * 8.0);
  ck_assert (fabs (r.t - 0.5 / sqrt (0.08)) < 1e-12 * r.t);
  ck_assert_int_eq (stats_welch (1.0, 0.2, 4, 0.5, 0.0, 9, &r, NULL), 0);
  ck_assert (fabs (r.dof - 3.0) < 1e-12 * 3.0);
  ck_assert (fabs (r.t - 2.5) < 1e-12 * 2.5);
  ck_assert_int_eq (stats_welch (0.5, 0.0, 9, 1.0, 0.2, 4, &q, NULL), 0);
  ck_assert (q.t == -r.t && q.dof == r.dof && q.p == r.p);
  /* between min(n) - 1 and n_x + n_y - 2 */
  ck_assert_int_eq (stats_welch (0.10, 0.01, 4, 0.15, 0.005, 8, &r, NULL), 0);
  ck_assert (r.dof > 3.0 && r.dof < 10.0);
  /* t = 2.5 with 3 dof: P(|T| > 2.5) = 0.0877 (tables of Student's t
   * give 0.0877 to their four places) */
  ck_assert_int_eq (stats_welch (1.0, 0.2, 4, 0.5, 0.0, 9, &r, NULL), 0);
  ck_assert_msg (fabs (r.p - 0.0877) < 1e-4, "p %g", r.p);
}
END_TEST

/* The test holds its level: 20000 pairs of means of 3 and 6 Gaussian
 * seeds with the same expectation and standard deviations 1 and 3 (the
 * case where a pooled test would not).  The fraction with p < 0.05 is
 * 0.05 to the binomial 0.0015 and Welch's approximation, which errs by
 * less than 0.005 at these sizes (Best and Rayner, Comput. Stat. Data
 * Anal. 5, 253 (1987)): bound 0.012. */
START_TEST (welch_holds_its_level)
{
  gsl_rng *g = gsl_rng_alloc (gsl_rng_mt19937);
  gsl_rng_set (g, 71);
  size_t trials = 20000, alarms = 0;
  for (size_t k = 0; k < trials; k++)
    {
      double a[3], b[6];
      for (int i = 0; i < 3; i++)
        a[i] = gsl_ran_gaussian (g, 1.0);
      for (int i = 0; i < 6; i++)
        b[i] = gsl_ran_gaussian (g, 3.0);
      double ea = gsl_stats_sd (a, 1, 3) / sqrt (3.0);
      double eb = gsl_stats_sd (b, 1, 6) / sqrt (6.0);
      stats_welch_result r;
      ck_assert_int_eq (stats_welch (gsl_stats_mean (a, 1, 3), ea, 3,
                                     gsl_stats_mean (b, 1, 6), eb, 6, &r, NULL), 0);
      alarms += r.p < 0.05;
    }
  double f = (double) alarms / (double) trials;
  ck_assert_msg (fabs (f - 0.05) < 0.012, "false alarms %g", f);
  gsl_rng_free (g);
}
END_TEST

/* P(|T| > 1) = 1/2 for one degree of freedom (the Cauchy distribution);
 * 1.959964 for many (the normal 2.5 % point, to its six places). */
START_TEST (student_quantile_known)
{
  double q;
  ck_assert_int_eq (stats_student_quantile (1.0, 0.5, &q, NULL), 0);
  ck_assert (fabs (q - 1.0) < 1e-10);
  ck_assert_int_eq (stats_student_quantile (1e7, 0.05, &q, NULL), 0);
  ck_assert (fabs (q - 1.959964) < 1e-6);
}
END_TEST

START_TEST (welch_rejects_bad_input)
{
  stats_welch_result r;
  couette_status st;
  double q;
  ck_assert_int_eq (stats_welch (1.0, 0.1, 1, 0.0, 0.1, 5, &r, &st), COUETTE_EINVAL);
  ck_assert (strstr (st.msg, "seeds") != NULL);
  ck_assert_int_eq (stats_welch (1.0, 0.0, 3, 0.0, 0.0, 5, &r, &st), COUETTE_EINVAL);
  ck_assert_int_eq (stats_welch (NAN, 0.1, 3, 0.0, 0.1, 5, &r, &st), COUETTE_EINVAL);
  ck_assert_int_eq (stats_welch (1.0, -0.1, 3, 0.0, 0.1, 5, &r, &st), COUETTE_EINVAL);
  ck_assert_int_eq (stats_student_quantile (0.0, 0.05, &q, &st), COUETTE_EINVAL);
  ck_assert_int_eq (stats_student_quantile (3.0, 1.0, &q, &st), COUETTE_EINVAL);
}
END_TEST

static Suite *
stats_suite (void)
{
  Suite *s = suite_create ("stats");
  TCase *tc = tcase_create ("stats");
  tcase_set_timeout (tc, 60);
  tcase_add_test (tc, blocking_ar1_plateau);
  tcase_add_test (tc, blocking_white_noise);
  tcase_add_test (tc, blocking_errors_calibrated);
  tcase_add_test (tc, blocking_too_short);
  tcase_add_test (tc, blocking_rejects_bad_input);
  tcase_add_test (tc, tau_ar1);
  tcase_add_test (tc, tau_errors_calibrated);
  tcase_add_test (tc, tau_too_short);
  tcase_add_test (tc, blocking_agrees_with_tau);
  tcase_add_test (tc, fit_linear_calibrated);
  tcase_add_test (tc, fit_loglinear_decay_calibrated);
  tcase_add_test (tc, fit_rejects_bad_input);
  tcase_add_test (tc, jackknife_of_a_mean);
  tcase_add_test (tc, decay_rate_calibrated);
  tcase_add_test (tc, decay_needs_resolved_bins);
  tcase_add_test (tc, hinge_exact_knee);
  tcase_add_test (tc, hinge_interval_covers);
  tcase_add_test (tc, hinge_rejects_bad_input);
  tcase_add_test (tc, binomial_tabulated);
  tcase_add_test (tc, binomial_defining_property);
  tcase_add_test (tc, seeds_by_hand);
  tcase_add_test (tc, t2_moments_are_student);
  tcase_add_test (tc, welch_limits);
  tcase_add_test (tc, welch_holds_its_level);
  tcase_add_test (tc, student_quantile_known);
  tcase_add_test (tc, welch_rejects_bad_input);
  suite_add_tcase (s, tc);
  return s;
}

int
main (void)
{
  return check_run (stats_suite ());
}
