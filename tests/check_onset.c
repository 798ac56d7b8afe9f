/* The onset of a lasting departure from zero (stats_onset): none in
 * white noise, the step's block where a step of 6 block errors begins,
 * its sign as the side, and refusals of unusable input.  Random data
 * from gsl_rng_mt19937 with fixed seeds. */
#include <config.h>
#include <check.h>
#include "check_main.h"
#include <math.h>
#include <stdlib.h>
#include <gsl/gsl_randist.h>
#include <gsl/gsl_rng.h>

#include "status.h"
#include "stats/onset.h"

enum { ROWS = 20000, BLOCK = 10, HOLD = 10, STEP_ROW = 10000 };

/* ROWS of unit white noise plus STEP from row STEP_ROW on. */
static double *
noise_with_step (unsigned long seed, double step)
{
  gsl_rng *rng = gsl_rng_alloc (gsl_rng_mt19937);
  gsl_rng_set (rng, seed);
  double *x = malloc (ROWS * sizeof *x);
  for (size_t i = 0; i < ROWS; i++)
    x[i] = gsl_ran_gaussian (rng, 1.0) + (i >= STEP_ROW ? step : 0);
  gsl_rng_free (rng);
  return x;
}

START_TEST (no_onset_in_noise)
{
  double *x = noise_with_step (5, 0);
  stats_onset_result r;
  ck_assert_int_eq (stats_onset (x, ROWS, BLOCK, HOLD, 3, &r, NULL), 0);
  ck_assert_int_eq (r.found, 0);
  ck_assert_uint_eq (r.blocks, ROWS / BLOCK);
  /* a block mean of 10 unit deviates has error 1/sqrt(10); from 1999
   * differences the estimate's relative error is about 1.4 %: 5 of them */
  ck_assert_double_eq_tol (r.sigma, 1 / sqrt (BLOCK), 0.07 / sqrt (BLOCK));
  free (x);
}
END_TEST

START_TEST (onset_at_the_step)
{
  for (int sign = -1; sign <= 1; sign += 2)
    {
      /* 2 = 6.3 block errors: a block after the step falls below 3
       * errors with probability 5e-4, so the first 10 hold but for a
       * chance of 0.5 %, which would move the onset by a block or two */
      double *x = noise_with_step (7, 2.0 * sign);
      stats_onset_result r;
      ck_assert_int_eq (stats_onset (x, ROWS, BLOCK, HOLD, 3, &r, NULL), 0);
      ck_assert_int_eq (r.found, 1);
      ck_assert_int_eq (r.side, sign);
      /* the mean of 10 blocks of 10 rows after the step: 2 +- 0.1; 4 of those */
      ck_assert_double_eq_tol (r.level, 2.0 * sign, 0.4);
      ck_assert_uint_ge (r.block, STEP_ROW / BLOCK);
      ck_assert_uint_le (r.block, STEP_ROW / BLOCK + 2);
      /* the step enters the difference estimate once: a 1 % larger sigma */
      ck_assert_double_eq_tol (r.sigma, 1 / sqrt (BLOCK), 0.08 / sqrt (BLOCK));
      free (x);
    }
}
END_TEST

START_TEST (onset_rejects_bad_input)
{
  double x[30] = { 0 };
  stats_onset_result r;
  couette_status st;
  ck_assert_int_eq (stats_onset (x, 30, 0, 2, 3, &r, &st), COUETTE_EINVAL);
  ck_assert_int_eq (stats_onset (x, 30, 10, 3, 3, &r, &st), COUETTE_EINVAL);
  ck_assert_int_eq (stats_onset (x, 30, 10, 2, 0, &r, &st), COUETTE_EINVAL);
  x[4] = NAN;
  ck_assert_int_eq (stats_onset (x, 30, 10, 2, 3, &r, &st), COUETTE_EINVAL);
}
END_TEST

int
main (void)
{
  Suite *s = suite_create ("onset");
  TCase *tc = tcase_create ("onset");
  tcase_add_test (tc, no_onset_in_noise);
  tcase_add_test (tc, onset_at_the_step);
  tcase_add_test (tc, onset_rejects_bad_input);
  suite_add_tcase (s, tc);
  return check_run (s);
}
