/* couette: the fits of src/diffusion/fits.c recover known parameters
 * from noisy synthetic data, and their standard errors are honest.
 *
 * Noise comes from gsl_rng_mt19937 with fixed seeds, so every run sees
 * the same data; "within 3 standard errors" is then a deterministic
 * statement about those data (it would fail for about 3 seeds in 1000).
 * The calibration tests fit 400 independent data sets and check that the
 * pulls (fit - true) / error have a standard deviation near 1: with 400
 * sets that standard deviation is itself uncertain by 1/sqrt(800) = 0.035,
 * so the window 0.85 .. 1.15 is about 4 of those either side; a missing
 * chi^2/dof scaling or a wrong propagation is off by far more.  */
#include <config.h>
#include <check.h>
#include "check_main.h"
#include <math.h>
#include <stdlib.h>
#include <gsl/gsl_randist.h>
#include <gsl/gsl_rng.h>

#include "status.h"
#include "diffusion/fits.h"

enum { NPOINTS = 60, NSETS = 400 };

/* msd = 2 D t^b, each point with relative noise REL (err = REL f). */
static void
power_data (gsl_rng *rng, double D, double b, double rel, double *t,
            double *y, double *err)
{
  for (int i = 0; i < NPOINTS; i++)
    {
      t[i] = 10.0 + 5.0 * i;
      double f = 2.0 * D * pow (t[i], b);
      err[i] = rel * f;
      y[i] = f + gsl_ran_gaussian (rng, err[i]);
    }
}

/* c = A exp(-t/tau) + noise of constant size SIGMA. */
static void
exp_data (gsl_rng *rng, double A, double tau, double sigma, double *t, double *y)
{
  for (int i = 0; i < NPOINTS; i++)
    {
      t[i] = 0.5 * i;
      y[i] = A * exp (-t[i] / tau) + gsl_ran_gaussian (rng, sigma);
    }
}

static gsl_rng *
seeded (unsigned long seed)
{
  gsl_rng *rng = gsl_rng_alloc (gsl_rng_mt19937);
  gsl_rng_set (rng, seed);
  return rng;
}

#define ASSERT_WITHIN_3(est, err, truth) \
  ck_assert_msg (fabs ((est) - (truth)) <= 3.0 * (err), \
                 "%s = %g +- %g, true %g", #est, (est), (err), (truth))

START_TEST (power_law_subdiffusive_weighted)
{
  double t[NPOINTS], y[NPOINTS], err[NPOINTS];
  gsl_rng *rng = seeded (1);
  power_data (rng, 0.8, 0.7, 0.02, t, y, err);
  fit_power_result r;
  couette_status st;
  ck_assert_int_eq (fit_power (t, y, err, NPOINTS, &r, &st), 0);
  ck_assert_int_eq (r.diffusive, 0);
  ASSERT_WITHIN_3 (r.D, r.D_err, 0.8);
  ASSERT_WITHIN_3 (r.b, r.b_err, 0.7);
  ck_assert_uint_eq (r.dof, NPOINTS - 2);
  gsl_rng_free (rng);
}
END_TEST

/* b = 1 data: the free fit lands within 0.02 of 1 and D is refitted
 * linearly; the refit's D is still unbiased. */
START_TEST (power_law_diffusive_refit)
{
  double t[NPOINTS], y[NPOINTS], err[NPOINTS];
  gsl_rng *rng = seeded (2);
  power_data (rng, 1.3, 1.0, 0.01, t, y, err);
  fit_power_result r;
  ck_assert_int_eq (fit_power (t, y, NULL, NPOINTS, &r, NULL), 0);
  ck_assert_int_eq (r.diffusive, 1);
  ck_assert (fabs (r.b - 1.0) <= FIT_DIFFUSIVE_TOL);
  ASSERT_WITHIN_3 (r.D, r.D_err, 1.3);
  ck_assert_uint_eq (r.dof, NPOINTS - 1);
  gsl_rng_free (rng);
}
END_TEST

START_TEST (exp_recovers_A_tau_D)
{
  double t[NPOINTS], y[NPOINTS];
  gsl_rng *rng = seeded (3);
  exp_data (rng, 2.0, 5.0, 0.01, t, y);
  fit_exp_result r;
  ck_assert_int_eq (fit_exp (t, y, NULL, NPOINTS, &r, NULL), 0);
  ASSERT_WITHIN_3 (r.A, r.A_err, 2.0);
  ASSERT_WITHIN_3 (r.tau, r.tau_err, 5.0);
  ASSERT_WITHIN_3 (r.D, r.D_err, 10.0);
  ck_assert (r.D == r.A * r.tau);
  gsl_rng_free (rng);
}
END_TEST

static double
pull_spread (const double *pull, int n)
{
  double s = 0.0, s2 = 0.0;
  for (int i = 0; i < n; i++)
    {
      s += pull[i];
      s2 += pull[i] * pull[i];
    }
  double mean = s / n;
  return sqrt ((s2 / n - mean * mean) * n / (n - 1.0));
}

/* One data set drawn from RNG and fitted: the pulls (estimate - truth) /
 * error of the fit's two parameters. */
typedef void pulls_fn (gsl_rng *rng, double pull[2]);

/* NSETS pulls of each of the two parameters NAMES, from data sets drawn
 * with SEED, spread as a unit normal's (the window: see the top). */
static void
assert_calibrated (pulls_fn *one_set, unsigned long seed,
                   const char *const names[2])
{
  double pull[2][NSETS];
  gsl_rng *rng = seeded (seed);
  for (int k = 0; k < NSETS; k++)
    {
      double p[2];
      one_set (rng, p);
      pull[0][k] = p[0];
      pull[1][k] = p[1];
    }
  for (int j = 0; j < 2; j++)
    {
      double spread = pull_spread (pull[j], NSETS);
      ck_assert_msg (spread > 0.85 && spread < 1.15, "pull spread of %s %g",
                     names[j], spread);
    }
  gsl_rng_free (rng);
}

/* constant absolute noise, so equal weights are the right ones */
static void
power_pulls (gsl_rng *rng, double pull[2])
{
  double t[NPOINTS], y[NPOINTS], err[NPOINTS];
  power_data (rng, 0.5, 0.6, 0.0, t, y, err);
  for (int i = 0; i < NPOINTS; i++)
    y[i] += gsl_ran_gaussian (rng, 0.2);
  fit_power_result r;
  ck_assert_int_eq (fit_power (t, y, NULL, NPOINTS, &r, NULL), 0);
  pull[0] = (r.D - 0.5) / r.D_err;
  pull[1] = (r.b - 0.6) / r.b_err;
}

static void
exp_pulls (gsl_rng *rng, double pull[2])
{
  double t[NPOINTS], y[NPOINTS];
  exp_data (rng, 1.5, 4.0, 0.05, t, y);
  fit_exp_result r;
  ck_assert_int_eq (fit_exp (t, y, NULL, NPOINTS, &r, NULL), 0);
  pull[0] = (r.D - 6.0) / r.D_err;
  pull[1] = (r.tau - 4.0) / r.tau_err;
}

/* Unweighted fits: the chi^2/dof scaling must make the errors match the
 * scatter of the estimates. */
START_TEST (power_law_errors_calibrated)
{
  assert_calibrated (power_pulls, 4, (const char *const[]) { "D", "b" });
}
END_TEST

/* The propagated error of D = A tau (with the A-tau covariance) matches
 * the scatter of D; dropping the covariance term would not. */
START_TEST (exp_errors_calibrated)
{
  assert_calibrated (exp_pulls, 5, (const char *const[]) { "D", "tau" });
}
END_TEST

START_TEST (fits_reject_bad_input)
{
  double t[3] = { 0.0, 1.0, 2.0 }, y[3] = { 0.0, 2.0, 4.0 }, bad[3] = { 1.0, 0.0, 1.0 };
  fit_power_result p;
  fit_exp_result e;
  couette_status st;
  /* t = 0 is skipped: two points left for two parameters */
  ck_assert_int_eq (fit_power (t, y, NULL, 3, &p, &st), COUETTE_EINVAL);
  ck_assert_int_eq (fit_exp (t, y, NULL, 2, &e, &st), COUETTE_EINVAL);
  ck_assert_int_eq (fit_exp (t, y, bad, 3, &e, &st), COUETTE_EINVAL);
}
END_TEST

int
main (void)
{
  Suite *s = suite_create ("fits");
  TCase *tc = tcase_create ("fits");
  tcase_add_test (tc, power_law_subdiffusive_weighted);
  tcase_add_test (tc, power_law_diffusive_refit);
  tcase_add_test (tc, exp_recovers_A_tau_D);
  tcase_add_test (tc, power_law_errors_calibrated);
  tcase_add_test (tc, exp_errors_calibrated);
  tcase_add_test (tc, fits_reject_bad_input);
  suite_add_tcase (s, tc);
  return check_run (s);
}
