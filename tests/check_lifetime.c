/* Decay to zero against decay to a plateau (stats_lifetime): exact
 * answers on noiseless data, the F-test's level and the plateau
 * interval's coverage over noisy replicas, and refusals of unusable
 * input.  Random data from gsl_rng_mt19937 with fixed seeds. */
#include <config.h>
#include <check.h>
#include "check_main.h"
#include <math.h>
#include <string.h>
#include <gsl/gsl_randist.h>
#include <gsl/gsl_rng.h>

#include "status.h"
#include "stats/lifetime.h"

/* 20 bins over t = 1e4 .. 3.9e5 (bins of 2e4, as the lifetime runs),
 * errors 0.003 (a bin's error there) */
enum { POINTS = 20, REPLICAS = 200 };

static void
series (double c, double a, double rate, double noise, gsl_rng *rng,
        double *t, double *y, double *e)
{
  for (int i = 0; i < POINTS; i++)
    {
      t[i] = 1e4 + 2e4 * i;
      e[i] = 0.003;
      y[i] = c + a * exp (-rate * (t[i] - t[0]))
        + (rng ? gsl_ran_gaussian (rng, noise) : 0.0);
    }
}

START_TEST (decay_to_zero_exact)
{
  double t[POINTS], y[POINTS], e[POINTS];
  series (0.0, 0.15, 1e-5, 0, NULL, t, y, e);
  stats_lifetime_result r;
  ck_assert_int_eq (stats_lifetime (t, y, e, POINTS, &r, NULL), 0);
  /* the golden sections end within 1e-9 of the rate in ln r: chi^2 of
   * order (0.15 * 1e-9 * 4 / 0.003)^2 */
  ck_assert_double_le (r.zero.chi2, 1e-10);
  ck_assert_double_eq_tol (r.zero.rate, 1e-5, 1e-11);
  ck_assert_double_eq_tol (r.zero.amp, 0.15, 1e-8);
  ck_assert_double_eq_tol (r.plateau.c, 0.0, 1e-7);
  ck_assert_double_le (r.delta_chi2, 1e-10);
  ck_assert_uint_eq (r.zero.dof, POINTS - 2);
  ck_assert_uint_eq (r.plateau.dof, POINTS - 3);
  ck_assert_double_le (r.plateau.c_lo, 0.0);
  ck_assert_double_ge (r.plateau.c_hi, 0.0);
  ck_assert_double_le (r.plateau.c_lo95, r.plateau.c_lo);
  ck_assert_double_ge (r.plateau.c_hi95, r.plateau.c_hi);
}
END_TEST

START_TEST (decay_to_plateau_exact)
{
  double t[POINTS], y[POINTS], e[POINTS];
  series (0.05, 0.10, 2e-5, 0, NULL, t, y, e);
  stats_lifetime_result r;
  ck_assert_int_eq (stats_lifetime (t, y, e, POINTS, &r, NULL), 0);
  ck_assert_double_eq_tol (r.plateau.c, 0.05, 1e-7);
  ck_assert_double_eq_tol (r.plateau.rate, 2e-5, 1e-10);
  ck_assert_double_le (r.plateau.chi2, 1e-8);
  ck_assert_int_eq (r.plateau.resolved, 1);
  /* a plateau of 0.05 against errors 0.003: the zero model misses by
   * many errors, the F-test rejects it outright */
  ck_assert_double_ge (r.zero.chi2, 100.0);
  ck_assert_double_le (r.p_f, 1e-10);
  ck_assert_double_le (r.zero.p, 1e-10);
  /* a rise to the plateau (a < 0) is found as well */
  series (0.27, -0.13, 5e-5, 0, NULL, t, y, e);
  ck_assert_int_eq (stats_lifetime (t, y, e, POINTS, &r, NULL), 0);
  ck_assert_double_eq_tol (r.plateau.c, 0.27, 1e-7);
  ck_assert_double_eq_tol (r.plateau.amp, -0.13, 1e-6);
  ck_assert_int_eq (r.plateau.resolved, 1);
  /* a straight rise is no plateau: the slow exponential that fits it
   * leaves c undetermined */
  for (int i = 0; i < POINTS; i++)
    y[i] = 0.13 + 1e-7 * t[i];
  ck_assert_int_eq (stats_lifetime (t, y, e, POINTS, &r, NULL), 0);
  ck_assert_int_eq (r.plateau.resolved, 0);
}
END_TEST

START_TEST (f_test_holds_its_level)
{
  /* REPLICAS noisy decays to zero: the F-test rejects at p_f < 0.05 in
   * a fraction near 0.05 (binomial sd sqrt(0.05 * 0.95 / 200) = 0.015:
   * 0.05 +- 0.046 is 3 sd; the boundary c = 0 of no decay at all makes
   * the test if anything conservative), and the 68 % interval of c holds
   * 0 in a fraction near 0.68 (sd 0.033: +- 0.10 is 3 sd) */
  gsl_rng *rng = gsl_rng_alloc (gsl_rng_mt19937);
  gsl_rng_set (rng, 17);
  double t[POINTS], y[POINTS], e[POINTS];
  int rejected = 0, covered = 0;
  for (int k = 0; k < REPLICAS; k++)
    {
      series (0.0, 0.15, 1e-5, 0.003, rng, t, y, e);
      stats_lifetime_result r;
      ck_assert_int_eq (stats_lifetime (t, y, e, POINTS, &r, NULL), 0);
      rejected += r.p_f < 0.05;
      covered += r.plateau.c_lo <= 0.0 && 0.0 <= r.plateau.c_hi;
    }
  double fr = rejected / (double) REPLICAS, fc = covered / (double) REPLICAS;
  ck_assert_msg (fabs (fr - 0.05) <= 0.046, "rejected %g", fr);
  ck_assert_msg (fabs (fc - 0.68) <= 0.10, "covered %g", fc);
  gsl_rng_free (rng);
}
END_TEST

START_TEST (plateau_interval_covers)
{
  /* noisy decays to c = 0.05: the 68 % interval holds 0.05 in a fraction
   * near 0.68 and the 95 % one near 0.95 (sd 0.015: +- 0.046 is 3 sd) */
  gsl_rng *rng = gsl_rng_alloc (gsl_rng_mt19937);
  gsl_rng_set (rng, 29);
  double t[POINTS], y[POINTS], e[POINTS];
  int c68 = 0, c95 = 0;
  for (int k = 0; k < REPLICAS; k++)
    {
      series (0.05, 0.10, 2e-5, 0.003, rng, t, y, e);
      stats_lifetime_result r;
      ck_assert_int_eq (stats_lifetime (t, y, e, POINTS, &r, NULL), 0);
      c68 += r.plateau.c_lo <= 0.05 && 0.05 <= r.plateau.c_hi;
      c95 += r.plateau.c_lo95 <= 0.05 && 0.05 <= r.plateau.c_hi95;
    }
  double f68 = c68 / (double) REPLICAS, f95 = c95 / (double) REPLICAS;
  ck_assert_msg (fabs (f68 - 0.68) <= 0.10, "68 %% interval covered %g", f68);
  ck_assert_msg (fabs (f95 - 0.95) <= 0.046, "95 %% interval covered %g", f95);
  gsl_rng_free (rng);
}
END_TEST

START_TEST (runs_jackknife_covers)
{
  /* RUNS_N runs, each a decay to c = 0.05 plus an offset of its own
   * (sd 0.01, the same at every time: the bins of a run share its
   * history) and white noise 0.003.  The seed mean's bin errors see the
   * offsets, but the chi^2 takes the bins as independent; the jackknife
   * over the runs does not.  |c - 0.05| <= c_err in a fraction near 0.68
   * (binomial sd 0.047 for 100 sets: +- 0.14 is 3 sd). */
  enum { RUNS_N = 8, SETS = 100 };
  gsl_rng *rng = gsl_rng_alloc (gsl_rng_mt19937);
  gsl_rng_set (rng, 41);
  double t[POINTS], y[RUNS_N * POINTS], e[POINTS];
  int covered = 0;
  for (int k = 0; k < SETS; k++)
    {
      for (int r = 0; r < RUNS_N; r++)
        {
          double offset = gsl_ran_gaussian (rng, 0.01);
          series (0.05 + offset, 0.10, 2e-5, 0.003, rng, t, y + r * POINTS, e);
        }
      stats_lifetime_runs_result res;
      ck_assert_int_eq (stats_lifetime_runs (t, y, RUNS_N, POINTS, &res, NULL), 0);
      ck_assert_uint_eq (res.runs, RUNS_N);
      covered += fabs (res.fit.plateau.c - 0.05) <= res.c_err;
    }
  double f = covered / (double) SETS;
  ck_assert_msg (fabs (f - 0.68) <= 0.14, "covered %g", f);
  /* two runs have no scatter to speak of */
  couette_status st;
  stats_lifetime_runs_result res;
  ck_assert_int_eq (stats_lifetime_runs (t, y, 2, POINTS, &res, &st), COUETTE_EINVAL);
  gsl_rng_free (rng);
}
END_TEST

START_TEST (lifetime_rejects_bad_input)
{
  double t[POINTS], y[POINTS], e[POINTS];
  series (0.0, 0.15, 1e-5, 0, NULL, t, y, e);
  stats_lifetime_result r;
  couette_status st;
  ck_assert_int_eq (stats_lifetime (t, y, e, 3, &r, &st), COUETTE_EINVAL);
  e[4] = 0.0;
  ck_assert_int_eq (stats_lifetime (t, y, e, POINTS, &r, &st), COUETTE_EINVAL);
  ck_assert_ptr_nonnull (strstr (st.msg, "point 4"));
  e[4] = 0.003;
  t[6] = t[5];
  ck_assert_int_eq (stats_lifetime (t, y, e, POINTS, &r, &st), COUETTE_EINVAL);
  ck_assert_ptr_nonnull (strstr (st.msg, "point 6"));
  t[6] = 1e4 + 2e4 * 6;
  y[2] = NAN;
  ck_assert_int_eq (stats_lifetime (t, y, e, POINTS, &r, &st), COUETTE_EINVAL);
}
END_TEST

int
main (void)
{
  Suite *s = suite_create ("lifetime");
  TCase *tc = tcase_create ("fits");
  tcase_set_timeout (tc, 120);
  tcase_add_test (tc, decay_to_zero_exact);
  tcase_add_test (tc, decay_to_plateau_exact);
  tcase_add_test (tc, f_test_holds_its_level);
  tcase_add_test (tc, plateau_interval_covers);
  tcase_add_test (tc, runs_jackknife_covers);
  tcase_add_test (tc, lifetime_rejects_bad_input);
  suite_add_tcase (s, tc);
  return check_run (s);
}
