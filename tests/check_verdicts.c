/* couette: the comparisons behind the reproduction scripts' verdicts
 * (stats/compare.h), what a series does on its plateau (stats/plateau.h),
 * a channel's summary (stats/channel.h) and a profile against a theory
 * stripe by stripe (stats/profile.h), against answers worked by hand and, for the errors, against the scatter of many replicas.
 *
 * Replicas come from gsl_rng_mt19937 with fixed seeds, so each assertion
 * is a deterministic statement about those numbers.  For R replicas of an
 * honest error the pulls have mean 0 within sd / sqrt(R) and standard
 * deviation 1 within sd / sqrt(2 (R - 1)); both are asserted to 3 of
 * those errors (a false alarm about 3 times in 1000).  */
#include <config.h>
#include <check.h>
#include "check_main.h"
#include <math.h>
#include <stdlib.h>
#include <gsl/gsl_randist.h>
#include <gsl/gsl_rng.h>
#include <gsl/gsl_statistics_double.h>

#include "status.h"
#include "stats/channel.h"
#include "stats/compare.h"
#include "stats/plateau.h"
#include "stats/profile.h"

enum { REPLICAS = 400 };

/* the arithmetic of compare.h is exact to rounding */
static const double EXACT = 1e-12;

START_TEST (compare_by_hand)
{
  couette_status st;
  stats_compare_result r;
  /* 3 +- 0.3 against 1 +- 0.4: d = 2, s = 0.5, z = 4, rel = 1,
   * rel_err = 4 sqrt(1 * 0.09 + 9 * 0.16) / 16 */
  ck_assert_int_eq (stats_compare (3.0, 0.3, 1.0, 0.4, &r, &st), COUETTE_OK);
  ck_assert_double_eq_tol (r.diff, 2.0, EXACT);
  ck_assert_double_eq_tol (r.err, 0.5, EXACT);
  ck_assert_double_eq_tol (r.z, 4.0, EXACT);
  ck_assert_double_eq_tol (r.rel, 1.0, EXACT);
  ck_assert_double_eq_tol (r.rel_err, 4.0 * sqrt (0.09 + 1.44) / 16.0, EXACT);
  /* a theory without error: only the measurement's error counts */
  ck_assert_int_eq (stats_compare (1.0, 0.5, 3.0, 0.0, &r, &st), COUETTE_OK);
  ck_assert_double_eq_tol (r.z, -4.0, EXACT);
  ck_assert_int_eq (stats_side (2.5, 2.0), 1);
  ck_assert_int_eq (stats_side (-2.5, 2.0), -1);
  ck_assert_int_eq (stats_side (1.9, 2.0), 0);
  ck_assert_int_eq (stats_side (NAN, 2.0), 0);
}
END_TEST

START_TEST (compare_rejects_what_cannot_be_compared)
{
  couette_status st;
  stats_compare_result r;
  const double bad[] = { NAN, -NAN, INFINITY, -INFINITY };
  for (size_t i = 0; i < sizeof bad / sizeof *bad; i++)
    {
      ck_assert_int_eq (stats_compare (bad[i], 1, 0, 1, &r, &st), COUETTE_EINVAL);
      ck_assert_int_eq (stats_compare (0, bad[i], 0, 1, &r, &st), COUETTE_EINVAL);
      ck_assert_int_eq (stats_compare (0, 1, bad[i], 1, &r, &st), COUETTE_EINVAL);
      ck_assert_int_eq (stats_compare (0, 1, 0, bad[i], &r, &st), COUETTE_EINVAL);
    }
  ck_assert_int_eq (stats_compare (0, -1, 0, 1, &r, &st), COUETTE_EINVAL);
  /* no error at all: no z, and never "within errors" */
  ck_assert_int_eq (stats_compare (1, 0, 1, 0, &r, &st), COUETTE_ENUMERIC);
  ck_assert (isnan (r.z));
}
END_TEST

/* Two Gaussian estimates of one value: z is a standard normal, and the
 * relative difference's propagated error is its scatter (linear
 * propagation is exact to O(e^2) = 1e-4 relative at errors of 1 %). */
START_TEST (compare_errors_calibrated)
{
  gsl_rng *rng = gsl_rng_alloc (gsl_rng_mt19937);
  gsl_rng_set (rng, 17);
  double *z = malloc (REPLICAS * sizeof *z), *pr = malloc (REPLICAS * sizeof *pr);
  const double x0 = 10.0, ex = 0.1, ey = 0.05;
  for (size_t k = 0; k < REPLICAS; k++)
    {
      double x = x0 + gsl_ran_gaussian (rng, ex);
      double y = x0 + gsl_ran_gaussian (rng, ey);
      couette_status st;
      stats_compare_result r;
      ck_assert_int_eq (stats_compare (x, ex, y, ey, &r, &st), COUETTE_OK);
      z[k] = r.z;
      pr[k] = r.rel / r.rel_err;
    }
  for (int pass = 0; pass < 2; pass++)
    {
      double *p = pass ? pr : z;
      double m = gsl_stats_mean (p, 1, REPLICAS), sd = gsl_stats_sd (p, 1, REPLICAS);
      double em = sd / sqrt ((double) REPLICAS);
      double esd = sd / sqrt (2.0 * (REPLICAS - 1));
      ck_assert_msg (fabs (m) <= 3.0 * em, "pull mean %g +- %g", m, em);
      ck_assert_msg (fabs (sd - 1.0) <= 3.0 * esd, "pull sd %g +- %g", sd, esd);
    }
  free (z);
  free (pr);
  gsl_rng_free (rng);
}
END_TEST

/* A series 0 up to row 99, then a three-state plateau: rows 100..499 at
 * +1, 500..899 at -1, 900..1299 at +1. */
enum { ROWS = 1300, STEP = 100 };

static void
three_states (double *t, double *a)
{
  for (size_t i = 0; i < ROWS; i++)
    {
      t[i] = (double) i;
      a[i] = i < STEP ? 0.0 : (i >= 500 && i < 900) ? -1.0 : 1.0;
    }
}

START_TEST (plateau_by_hand)
{
  double t[ROWS], a[ROWS];
  three_states (t, a);
  /* the plateau from row 100: 800 rows at +1 and 400 at -1, mean 1/3,
   * variance about it (800 (2/3)^2 + 400 (4/3)^2) / 1200 = 8/9 */
  const double mean = 1.0 / 3.0, var = 8.0 / 9.0, tau = 1.0;
  couette_status st;
  stats_plateau_result p;
  ck_assert_int_eq (stats_plateau (t, a, ROWS, STEP, mean, 0.01, tau, &p, &st),
                    COUETTE_OK);
  /* the running mean over +-10 rows is 0 at row 0 and (i - 89) / 21
   * from row 90; it first reaches (1 - 1/e) / 3 = 0.2107 at row 94 */
  ck_assert_double_eq_tol (p.tau_rise, 94.0, EXACT);
  /* states: W = max(20, 10 tau) = 20 rows, h = 1/6: +1, -1, +1 */
  ck_assert_uint_eq (p.switches, 2);
  ck_assert_double_eq_tol (p.reversed, 400.0 / 1200.0, EXACT);
  ck_assert_double_eq_tol (p.t_plateau, 1199.0, EXACT);
  ck_assert_double_eq_tol (p.h_noise, (1.0 / 6.0) / sqrt (var * 2.0 * tau / 20.0),
                           EXACT);
  /* a plateau within 3 errors of 0 has no rise time */
  ck_assert_int_eq (stats_plateau (t, a, ROWS, STEP, mean, 0.2, tau, &p, &st),
                    COUETTE_OK);
  ck_assert (isnan (p.tau_rise));
}
END_TEST

/* The first row counts: a series that starts at 1 and stays there has
 * risen at once (an awk version stored row 0 under the key "" and read
 * it as 0, a rise of 10 rows). */
START_TEST (plateau_counts_the_first_row)
{
  double t[ROWS], a[ROWS];
  for (size_t i = 0; i < ROWS; i++)
    {
      t[i] = 2.0 * (double) i;
      a[i] = 1.0;
    }
  couette_status st;
  stats_plateau_result p;
  ck_assert_int_eq (stats_plateau (t, a, ROWS, 0, 1.0, 0.01, 1.0, &p, &st),
                    COUETTE_OK);
  ck_assert_double_eq_tol (p.tau_rise, 0.0, EXACT);
  ck_assert_uint_eq (p.switches, 0);
  ck_assert_double_eq_tol (p.reversed, 0.0, EXACT);
  ck_assert_double_eq_tol (p.t_plateau, 2.0 * (ROWS - 1), EXACT);
}
END_TEST

START_TEST (plateau_rejects_bad_input)
{
  double t[ROWS], a[ROWS];
  three_states (t, a);
  couette_status st;
  stats_plateau_result p;
  ck_assert_int_eq (stats_plateau (t, a, 1, 0, 0.3, 0.01, 1, &p, &st), COUETTE_EINVAL);
  ck_assert_int_eq (stats_plateau (t, a, ROWS, ROWS, 0.3, 0.01, 1, &p, &st), COUETTE_EINVAL);
  ck_assert_int_eq (stats_plateau (t, a, ROWS, 0, NAN, 0.01, 1, &p, &st), COUETTE_EINVAL);
  ck_assert_int_eq (stats_plateau (t, a, ROWS, 0, 0.3, -1, 1, &p, &st), COUETTE_EINVAL);
  ck_assert_int_eq (stats_plateau (t, a, ROWS, 0, 0.3, 0.01, NAN, &p, &st), COUETTE_EINVAL);
  a[700] = NAN;
  ck_assert_int_eq (stats_plateau (t, a, ROWS, 0, 0.3, 0.01, 1, &p, &st), COUETTE_EINVAL);
  three_states (t, a);
  t[1] = t[0];
  ck_assert_int_eq (stats_plateau (t, a, ROWS, 0, 0.3, 0.01, 1, &p, &st), COUETTE_EINVAL);
}
END_TEST

/* A linear shear u = 0.2 y in 10 stripes of width 2 (centres -9 .. 9),
 * walls at L/2 = 10 moving at +-U = 2.5: the centre's shear rate is 0.2,
 * the gas reaches +-2 at the walls, slip 0.5; the centre |y| < 1.5 holds
 * the stripes at -1 and 1, the bulk |y| < 5 those at -3 .. 3. */
START_TEST (channel_by_hand)
{
  enum { N = 10 };
  double y[N], u[N], tx[N], ty[N], rot[N], nu[N], pyy[N];
  for (int i = 0; i < N; i++)
    {
      y[i] = -9.0 + 2.0 * i;
      u[i] = 0.2 * y[i];
      tx[i] = 1.0 + fabs (y[i]);      /* T = 1 + |y| + 0.5 */
      ty[i] = 2.0 + fabs (y[i]);
      rot[i] = 0.25 * (1.5 + fabs (y[i]));
      nu[i] = 0.5 - 0.01 * fabs (y[i]);
      pyy[i] = 3.0 + 0.1 * y[i];
    }
  const double wxy[2] = { -0.3, -0.32 }, wyy[2] = { 3.9, 4.1 };
  couette_status st;
  stats_channel_result r;
  ck_assert_int_eq (stats_channel (y, u, tx, ty, rot, nu, pyy, N, wxy, wyy, 10.0,
                                   2.5, &r, &st), COUETTE_OK);
  ck_assert_double_eq_tol (r.T_center, 2.5, EXACT);
  ck_assert_double_eq_tol (r.T_rot_over_T, 0.25, EXACT);
  ck_assert_double_eq_tol (r.nu_center, 0.49, EXACT);
  ck_assert_double_eq_tol (r.shear_rate_center, 0.2, EXACT);
  ck_assert_double_eq_tol (r.slip, 0.5, EXACT);
  ck_assert_double_eq_tol (r.P_yy_bulk, 3.0, EXACT);
  ck_assert_double_eq_tol (r.P_yy_wall, 4.0, EXACT);
  ck_assert_double_eq_tol (r.S_over_N, 0.31 / 4.0, EXACT);
  ck_assert_double_eq_tol (r.P_xy_lower, -0.3, EXACT);
  ck_assert_double_eq_tol (r.P_xy_upper, -0.32, EXACT);
  /* smooth disks: no rotational temperature */
  ck_assert_int_eq (stats_channel (y, u, tx, ty, NULL, nu, pyy, N, wxy, wyy, 10.0,
                                   2.5, &r, &st), COUETTE_OK);
  ck_assert (isnan (r.T_rot_over_T));
  /* refused: a non-number, stripes out of order, no centre stripe */
  u[3] = NAN;
  ck_assert_int_eq (stats_channel (y, u, tx, ty, NULL, nu, pyy, N, wxy, wyy, 10.0,
                                   2.5, &r, &st), COUETTE_EINVAL);
  u[3] = 0.2 * y[3];
  ck_assert_int_eq (stats_channel (y + 1, u, tx, ty, NULL, nu, pyy, 2, wxy, wyy, 10.0,
                                   2.5, &r, &st), COUETTE_EINVAL);
  y[4] = y[6];
  ck_assert_int_eq (stats_channel (y, u, tx, ty, NULL, nu, pyy, N, wxy, wyy, 10.0,
                                   2.5, &r, &st), COUETTE_EINVAL);
}
END_TEST

/* Three runs in four stripes at y = -3, -1, 1, 3, run r's value
 * 1 + i + (r - 1) delta_i (r = 0, 1, 2): mean 1 + i and error
 * delta_i sqrt(2/2) / sqrt(3) = delta_i / sqrt(3).  The theory is the
 * mean plus 3, 1, 0.5 errors and nothing (NAN) in the last stripe: z = 3,
 * 1, 0.5; |z| > 2 once; the bulk |y| <= 1.5 holds the stripes at -1 and
 * 1.  */
START_TEST (profile_by_hand)
{
  enum { S = 4, R = 3 };
  const double y[S] = { -3, -1, 1, 3 }, delta[S] = { 0.3, 0.6, 0.9, 1.2 },
    zs[S] = { 3, 1, 0.5, NAN };
  double md[R * S], th[S];
  for (int i = 0; i < S; i++)
    {
      for (int r = 0; r < R; r++)
        md[r * S + i] = 1.0 + i + (r - 1) * delta[i];
      th[i] = 1.0 + i + zs[i] * delta[i] / sqrt (3.0);
    }
  stats_stripe out[S];
  stats_profile_summary sum;
  couette_status st;
  ck_assert_int_eq (stats_profile (y, md, S, R, th, 2.0, 1.5, out, &sum, &st),
                    COUETTE_OK);
  for (int i = 0; i < S; i++)
    {
      ck_assert_double_eq_tol (out[i].mean, 1.0 + i, EXACT);
      ck_assert_double_eq_tol (out[i].err, delta[i] / sqrt (3.0), EXACT);
    }
  ck_assert_double_eq_tol (out[0].z, 3.0, EXACT);
  ck_assert_double_eq_tol (out[1].z, 1.0, EXACT);
  ck_assert_double_eq_tol (out[0].rel, 0.9 / sqrt (3.0), EXACT);   /* 3 err / 1 */
  ck_assert (isnan (out[3].z) && isnan (out[3].rel));
  ck_assert_uint_eq (sum.compared, 3);
  ck_assert_uint_eq (sum.beyond, 1);
  ck_assert_uint_eq (sum.worst, 0);
  ck_assert_double_eq_tol (sum.max_abs_z, 3.0, EXACT);
  ck_assert_double_eq_tol (sum.bulk_max_abs_z, 1.0, EXACT);
  ck_assert_double_eq_tol (sum.rms_z, sqrt ((9.0 + 1.0 + 0.25) / 3.0), EXACT);
  ck_assert_double_eq_tol (sum.max_abs_rel, 0.9 / sqrt (3.0), EXACT);
  /* a theory below the data counts as far as one above it */
  th[2] = 3.0 - 2.5 * delta[2] / sqrt (3.0);
  ck_assert_int_eq (stats_profile (y, md, S, R, th, 2.0, 1.5, out, &sum, &st),
                    COUETTE_OK);
  ck_assert_uint_eq (sum.beyond, 2);
  ck_assert_double_eq_tol (sum.bulk_max_abs_z, 2.5, EXACT);
  /* no theory anywhere: nothing compared, no failure */
  for (int i = 0; i < S; i++)
    th[i] = NAN;
  ck_assert_int_eq (stats_profile (y, md, S, R, th, 2.0, 1.5, out, &sum, &st),
                    COUETTE_OK);
  ck_assert_uint_eq (sum.compared, 0);
  ck_assert (isnan (sum.max_abs_z) && isnan (sum.rms_z));
  /* refused: one run, a non-number, stripes out of order */
  ck_assert_int_eq (stats_profile (y, md, S, 1, th, 2.0, 1.5, out, &sum, &st),
                    COUETTE_EINVAL);
  md[5] = NAN;
  ck_assert_int_eq (stats_profile (y, md, S, R, th, 2.0, 1.5, out, &sum, &st),
                    COUETTE_EINVAL);
  md[5] = 2.0;
  const double swapped[S] = { -3, 1, -1, 3 };
  ck_assert_int_eq (stats_profile (swapped, md, S, R, th, 2.0, 1.5, out, &sum,
                                   &st), COUETTE_EINVAL);
}
END_TEST

/* The seed error of a stripe is honest: for R = 5 runs of Gaussian noise
 * about a known profile, the z of the exact theory over many replicas
 * are Student's t with 4 dof, whose fraction beyond 2 is 0.1161 (the
 * Gaussian's would be 0.0455); asserted to 3 binomial errors over
 * REPLICAS x S stripes. */
START_TEST (profile_z_is_student)
{
  enum { S = 10, R = 5 };
  double y[S], md[R * S], th[S];
  for (int i = 0; i < S; i++)
    {
      y[i] = -9.0 + 2.0 * i;
      th[i] = 0.5 + 0.01 * y[i] * y[i];
    }
  gsl_rng *rng = gsl_rng_alloc (gsl_rng_mt19937);
  gsl_rng_set (rng, 15);
  size_t beyond = 0, n = 0;
  for (int k = 0; k < REPLICAS; k++)
    {
      for (int r = 0; r < R; r++)
        for (int i = 0; i < S; i++)
          md[r * S + i] = th[i] + gsl_ran_gaussian (rng, 0.02 * (1 + i));
      stats_stripe out[S];
      stats_profile_summary sum;
      couette_status st;
      ck_assert_int_eq (stats_profile (y, md, S, R, th, 2.0, 100.0, out, &sum,
                                       &st), COUETTE_OK);
      beyond += sum.beyond;
      n += sum.compared;
    }
  gsl_rng_free (rng);
  const double p = 0.116117;       /* P(|t_4| > 2) */
  double f = (double) beyond / (double) n;
  ck_assert_double_le (fabs (f - p), 3.0 * sqrt (p * (1 - p) / (double) n));
}
END_TEST

static Suite *
verdicts_suite (void)
{
  Suite *s = suite_create ("verdicts");
  TCase *tc = tcase_create ("core");
  tcase_add_test (tc, compare_by_hand);
  tcase_add_test (tc, compare_rejects_what_cannot_be_compared);
  tcase_add_test (tc, compare_errors_calibrated);
  tcase_add_test (tc, plateau_by_hand);
  tcase_add_test (tc, plateau_counts_the_first_row);
  tcase_add_test (tc, plateau_rejects_bad_input);
  tcase_add_test (tc, channel_by_hand);
  tcase_add_test (tc, profile_by_hand);
  tcase_add_test (tc, profile_z_is_student);
  suite_add_tcase (s, tc);
  return s;
}

int
main (void)
{
  return check_run (verdicts_suite ());
}
