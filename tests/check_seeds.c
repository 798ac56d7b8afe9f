/* couette: statistics over runs from independent seeds (src/seeds.c), on
 * profiles whose mean, standard error, z scores and asymmetry are known
 * by hand.  Every comparison is to round-off of a few additions. */
#include <config.h>
#include <check.h>
#include "check_main.h"
#include <math.h>
#include "seeds.h"

static double d0[2] = { 1, 3 }, d1[2] = { 2, 3 }, d2[2] = { 3, 3 };
static double u[2] = { 0, 0 }, t[2] = { 1, 1 };

static seeds_run
run_of (double *density, double cpu_per_time)
{
  seeds_run r = { 2, density, u, t, NULL, NULL, NULL, cpu_per_time, 0 };
  return r;
}

START_TEST (mean_and_error)
{
  seeds_run runs[3] = { run_of (d0, 1), run_of (d1, 2), run_of (d2, 3) };
  seeds_summary s;
  couette_status st;
  couette_status_clear (&st);
  ck_assert_int_eq (seeds_summarize (runs, 3, 40, &s, &st), 0);
  ck_assert_uint_eq (s.stripes, 2);
  ck_assert_uint_eq (s.runs, 3);
  /* stripe 0: 1, 2, 3: mean 2, s = 1, se = 1 / sqrt 3 */
  ck_assert_double_eq_tol (s.mean[0][0], 2, 1e-15);
  ck_assert_double_eq_tol (s.se[0][0], 1 / sqrt (3), 1e-15);
  /* stripe 1: no scatter */
  ck_assert_double_eq_tol (s.mean[0][1], 3, 1e-15);
  ck_assert_double_eq (s.se[0][1], 0);
  ck_assert_double_eq_tol (s.cpu_per_time, 2, 1e-15);
  /* mean density (2, 3) at y = -10, +10 of Ly = 40: A = (10 / 5) / 20 */
  ck_assert_double_eq_tol (s.asym, 0.1, 1e-15);
  /* against itself: z = 0 where the error is finite and nonzero (one
   * stripe of density counts) */
  size_t used = 0;
  double sum2 = 0;
  ck_assert_double_eq (seeds_error_in_se (&s, &s, 0, &used, &sum2), 0);
  ck_assert_uint_eq (used, 1);
  ck_assert_double_eq (sum2, 0);
  seeds_summary_free (&s);
}
END_TEST

START_TEST (one_run_has_no_error)
{
  seeds_run runs[1] = { run_of (d0, 1) };
  seeds_summary s;
  couette_status st;
  couette_status_clear (&st);
  ck_assert_int_eq (seeds_summarize (runs, 1, 40, &s, &st), 0);
  ck_assert (isnan (s.mean[0][0]) && isnan (s.se[0][0]));
  ck_assert (isnan (seeds_error_in_se (&s, &s, 0, NULL, NULL)));
  seeds_summary_free (&s);
}
END_TEST

START_TEST (asymmetry_signs)
{
  double top[4] = { 0, 0, 0, 1 }, even[4] = { 1, 1, 1, 1 };
  /* all mass in the top stripe of 4 in Ly = 8: y = 3, A = 3 / 4 */
  ck_assert_double_eq_tol (seeds_asymmetry (top, 4, 8), 0.75, 1e-15);
  ck_assert_double_eq_tol (seeds_asymmetry (even, 4, 8), 0, 1e-15);
}
END_TEST

static Suite *
seeds_suite (void)
{
  Suite *s = suite_create ("seeds");
  TCase *tc = tcase_create ("statistics");
  tcase_add_test (tc, mean_and_error);
  tcase_add_test (tc, one_run_has_no_error);
  tcase_add_test (tc, asymmetry_signs);
  suite_add_tcase (s, tc);
  return s;
}

int
main (void)
{
  return check_run (seeds_suite ());
}
