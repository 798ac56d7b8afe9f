/* couette: the FFT autocorrelation and MSD (src/diffusion/corr.c, msd.c)
 * against their direct O(n^2) sums, and the MSD of trajectories whose MSD
 * is known: ballistic (v^2 t^2) and diffusive (2 D t).  Random data come
 * from gsl_rng_mt19937 with fixed seeds, so every run sees the same
 * numbers.  */
#include <config.h>
#include <check.h>
#include "check_main.h"
#include <math.h>
#include <stdlib.h>
#include <gsl/gsl_randist.h>
#include <gsl/gsl_rng.h>

#include "status.h"
#include "diffusion/corr.h"
#include "diffusion/msd.h"

static double *
random_series (size_t n, unsigned long seed, double offset, double drift)
{
  gsl_rng *rng = gsl_rng_alloc (gsl_rng_mt19937);
  gsl_rng_set (rng, seed);
  double *x = malloc (n * sizeof *x), walk = 0.0;
  for (size_t k = 0; k < n; k++)
    {
      walk += gsl_ran_gaussian (rng, 1.0);
      x[k] = offset + drift * (double) k + walk;
    }
  gsl_rng_free (rng);
  return x;
}

static double
direct_corr_sum (const double *x, size_t n, size_t m)
{
  double s = 0.0;
  for (size_t k = 0; k + m < n; k++)
    s += x[k] * x[k + m];
  return s;
}

static double
direct_msd (const double *x, size_t n, size_t m)
{
  double s = 0.0;
  for (size_t k = 0; k + m < n; k++)
    s += (x[k + m] - x[k]) * (x[k + m] - x[k]);
  return s / (double) (n - m);
}

/* The FFT sum agrees with the direct one to 1e-12 of sum x^2 at every
 * lag: the round-off of a length-N FFT is ~ eps sqrt(log N) of the
 * signal's energy, some 1e-15 here, so 1e-12 leaves a wide margin while
 * catching any indexing or normalisation slip (which would be O(1)). */
static void
check_corr_against_direct (size_t n, unsigned long seed)
{
  couette_status st;
  double *x = random_series (n, seed, 0.0, 0.0);
  double *sum = malloc (n * sizeof *sum), *acf = malloc (n * sizeof *acf);
  corr_plan *p = corr_plan_alloc (n, &st);
  ck_assert_ptr_nonnull (p);
  ck_assert_uint_eq (corr_plan_length (p), n);
  corr_execute_sum (p, x, sum);
  corr_execute (p, x, acf);
  double energy = direct_corr_sum (x, n, 0);
  for (size_t m = 0; m < n; m++)
    {
      double want = direct_corr_sum (x, n, m);
      ck_assert_msg (fabs (sum[m] - want) <= 1e-12 * energy,
                     "n %zu lag %zu: fft %.17g direct %.17g", n, m, sum[m], want);
      ck_assert_double_eq_tol (acf[m] * (double) (n - m), sum[m], 1e-12 * energy);
    }
  corr_plan_free (p);
  free (x);
  free (sum);
  free (acf);
}

START_TEST (corr_matches_direct_sum)
{
  check_corr_against_direct (1, 1);
  check_corr_against_direct (7, 2);     /* padded length 14 -> 15 */
  check_corr_against_direct (1000, 3);
  check_corr_against_direct (1031, 4);  /* prime length */
}
END_TEST

/* A plan is reused: the second series gives what a fresh plan gives,
 * bit for bit (FFTW_ESTIMATE plans are deterministic). */
START_TEST (corr_plan_reuse_is_exact)
{
  size_t n = 300;
  double *a = random_series (n, 5, 0.0, 0.0), *b = random_series (n, 6, 0.0, 0.0);
  double *r1 = malloc (n * sizeof *r1), *r2 = malloc (n * sizeof *r2);
  corr_plan *p = corr_plan_alloc (n, NULL);
  corr_execute (p, a, r1);
  corr_execute (p, b, r1);
  corr_plan *q = corr_plan_alloc (n, NULL);
  corr_execute (q, b, r2);
  for (size_t m = 0; m < n; m++)
    ck_assert (r1[m] == r2[m]);
  corr_plan_free (p);
  corr_plan_free (q);
  free (a); free (b); free (r1); free (r2);
}
END_TEST

START_TEST (corr_rejects_empty)
{
  couette_status st;
  couette_status_clear (&st);
  ck_assert_ptr_null (corr_plan_alloc (0, &st));
  ck_assert_int_eq (st.code, COUETTE_EINVAL);
  corr_plan_free (NULL);
  msd_plan_free (NULL);
}
END_TEST

/* A random walk on a large offset with a strong drift (like x along the
 * flow): the FFT MSD equals the direct sum to 1e-11 relative.  Without the
 * detrending of msd.c the cancellation in S1 - 2 S2 costs
 * eps (x/dx)^2 ~ 1e-16 * (2e4)^2 ~ 1e-8 here, so this bound checks that
 * the detrending works; with it the residual walk is ~ sqrt(n) and the
 * error ~ 1e-14. */
START_TEST (msd_matches_direct_sum)
{
  size_t n = 800;
  double *x = random_series (n, 7, 1.0e4, 5.0);
  double *msd = malloc (n * sizeof *msd), *mean = malloc (n * sizeof *mean);
  msd_plan *p = msd_plan_alloc (n, NULL);
  ck_assert_ptr_nonnull (p);
  msd_execute (p, x, msd);
  msd_displacement (n, x, mean);
  ck_assert (msd[0] == 0.0);
  for (size_t m = 1; m < n; m++)
    {
      double want = direct_msd (x, n, m);
      ck_assert_msg (fabs (msd[m] - want) <= 1e-11 * want,
                     "lag %zu: fft %.17g direct %.17g", m, msd[m], want);
      double d = 0.0;
      for (size_t k = 0; k + m < n; k++)
        d += x[k + m] - x[k];
      d /= (double) (n - m);
      /* running sums of n terms of size X = |x - x[0]| <= 5e3 lose
       * ~ n eps X ~ 1e-9 (the bound is ~ 400 times that), divided by the
       * n - m pairs of the lag */
      ck_assert_double_eq_tol (mean[m], d, 1e-13 * 5e3 * (double) n / (double) (n - m));
    }
  msd_plan_free (p);
  free (x); free (msd); free (mean);
}
END_TEST

/* x = x0 + v t: MSD(t) = v^2 t^2 exactly (to round-off). */
START_TEST (msd_ballistic)
{
  size_t n = 513;
  double dt = 0.5, v = 3.25, x0 = -17.0;
  double *x = malloc (n * sizeof *x), *msd = malloc (n * sizeof *msd);
  for (size_t k = 0; k < n; k++)
    x[k] = x0 + v * dt * (double) k;
  msd_plan *p = msd_plan_alloc (n, NULL);
  msd_execute (p, x, msd);
  for (size_t m = 0; m < n; m++)
    {
      double t = dt * (double) m;
      ck_assert_double_eq_tol (msd[m], v * v * t * t, 1e-12 * (1.0 + v * v * t * t));
    }
  msd_plan_free (p);
  free (x); free (msd);
}
END_TEST

/* Independent random walks with step variance 2 D dt: the mean over the
 * walkers of each walker's MSD is 2 D t.  The walkers are independent, so
 * the spread of their MSDs gives an honest standard error; the bound is
 * 4 of them (a false alarm about once in 10^4 per lag, and fixed seeds
 * make the outcome reproducible). */
START_TEST (msd_diffusive)
{
  size_t n = 1024, walkers = 400;
  double dt = 0.1, D = 0.7;
  size_t lags[] = { 1, 16, 256 };
  double sum[3] = { 0 }, sum2[3] = { 0 };
  double *x = malloc (n * sizeof *x), *msd = malloc (n * sizeof *msd);
  gsl_rng *rng = gsl_rng_alloc (gsl_rng_mt19937);
  gsl_rng_set (rng, 11);
  msd_plan *p = msd_plan_alloc (n, NULL);
  for (size_t w = 0; w < walkers; w++)
    {
      x[0] = 0.0;
      for (size_t k = 1; k < n; k++)
        x[k] = x[k - 1] + gsl_ran_gaussian (rng, sqrt (2.0 * D * dt));
      msd_execute (p, x, msd);
      for (int i = 0; i < 3; i++)
        {
          sum[i] += msd[lags[i]];
          sum2[i] += msd[lags[i]] * msd[lags[i]];
        }
    }
  for (int i = 0; i < 3; i++)
    {
      double mean = sum[i] / (double) walkers;
      double var = (sum2[i] / (double) walkers - mean * mean) * walkers / (walkers - 1.0);
      double se = sqrt (var / (double) walkers);
      double want = 2.0 * D * dt * (double) lags[i];
      ck_assert_msg (fabs (mean - want) <= 4.0 * se,
                     "lag %zu: msd %g +- %g, want %g", lags[i], mean, se, want);
    }
  msd_plan_free (p);
  gsl_rng_free (rng);
  free (x); free (msd);
}
END_TEST

int
main (void)
{
  Suite *s = suite_create ("corr");
  TCase *tc = tcase_create ("corr");
  tcase_add_test (tc, corr_matches_direct_sum);
  tcase_add_test (tc, corr_plan_reuse_is_exact);
  tcase_add_test (tc, corr_rejects_empty);
  tcase_add_test (tc, msd_matches_direct_sum);
  tcase_add_test (tc, msd_ballistic);
  tcase_add_test (tc, msd_diffusive);
  suite_add_tcase (s, tc);
  return check_run (s);
}
