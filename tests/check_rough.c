/* couette: the Maxwellian averages of the rough-disk collision rule
 * (src/kinetic/rough.c) against their closed forms where these exist --
 * every collision sticks (mu -> infinity), no tangential impulse (e_t = 1)
 * -- and against a Monte Carlo of the package's own rule
 * (edmd_collide_rough) over colliding pairs at the ratio R they predict:
 * there the spins must neither gain nor lose energy on average, the
 * energy lost and the fraction of sliding collisions must be theirs.
 * Random numbers: gsl_rng_mt19937, seed 11.  */
#include <config.h>
#include <check.h>
#include "check_main.h"
#include <math.h>
#include <gsl/gsl_randist.h>
#include <gsl/gsl_rng.h>
#include "edmd/collide.h"
#include "kinetic/rough.h"

START_TEST (sticking_and_smooth_limits)
{
  const double e_t[] = { -1.0, -0.3, 0.5 };
  for (int k = 0; k < 3; k++)
    {
      rough_averages r;
      ck_assert_int_eq (rough_average (0.9, e_t[k], 1e12, 0.4, &r), 0);
      /* bisection to round-off and quadrature to 1e-12 */
      ck_assert_double_eq_tol (r.ratio, rough_sticking_ratio (e_t[k], 0.4), 1e-10);
      ck_assert_double_eq_tol (r.stick, 1.0, 1e-10);
      double kk = 0.4 * (1 - e_t[k]) / (2 * 1.4);
      ck_assert_double_eq_tol (r.eta_t, kk, 1e-10);
      /* always sticking: A = -k a, B = k^2 a with a = 1 + R/q */
      double a = 1 + r.ratio / 0.4;
      ck_assert_double_eq_tol (r.loss, 1 - 0.81 + 2 * (kk * a - kk * kk * a * (1 + 1 / 0.4)),
                               1e-10);
    }
  /* perfectly rough disks share their energy equally */
  ck_assert_double_eq_tol (rough_sticking_ratio (-1.0, 0.4), 1.0, 1e-15);
  rough_averages s;
  ck_assert_int_eq (rough_average (0.9, 1.0, 0.2, 0.4, &s), 0);
  ck_assert_double_eq (s.ratio, 0.0);
  ck_assert_double_eq (s.eta_t, 0.0);
  ck_assert_double_eq (s.loss, 1 - 0.81);
  ck_assert_int_eq (rough_average (0.9, -1.5, 0.2, 0.4, &s), -1);
  ck_assert_int_eq (rough_average (0.9, -0.3, -1, 0.4, &s), -1);
  ck_assert_int_eq (rough_average (0.9, -0.3, 0.2, 0, &s), -1);
}
END_TEST

/* Pairs with unit translational temperature (m = r = 1) and spins at
 * T_rot = R, each weighted by its collision rate g_n > 0; per collision
 * the rotational energy change, the energy lost in units of the normal
 * motion's (m g_n^2 / 4 averaged over the same weights) and whether it
 * slid.  Each mean to within 4 of its standard errors over 20 batches. */
START_TEST (monte_carlo_of_the_collision_rule)
{
  static const double cases[][4] = {   /* e_n, e_t, mu, q */
    { 0.99, -0.3, 0.2, 0.4 }, { 0.9, -0.3, 0.2, 0.4 }, { 0.95, 0.2, 0.05, 0.5 },
  };
  enum { BATCHES = 20, PAIRS = 20000 };
  gsl_rng *rng = gsl_rng_alloc (gsl_rng_mt19937);
  gsl_rng_set (rng, 11);
  for (size_t c = 0; c < sizeof cases / sizeof cases[0]; c++)
    {
      double e_n = cases[c][0], e_t = cases[c][1], mu = cases[c][2], q = cases[c][3];
      rough_averages r;
      ck_assert_int_eq (rough_average (e_n, e_t, mu, q, &r), 0);
      edmd_contact rule;
      edmd_contact_init (&rule, e_n, e_t, mu, q, 1.0, 1);
      double gain[BATCHES], loss[BATCHES], slid[BATCHES];
      for (int b = 0; b < BATCHES; b++)
        {
          double w = 0, wg2 = 0, rot = 0, lost = 0, n_slid = 0;
          for (int k = 0; k < PAIRS; k++)
            {
              double vxi = gsl_ran_gaussian (rng, 1), vyi = gsl_ran_gaussian (rng, 1);
              double vxj = gsl_ran_gaussian (rng, 1), vyj = gsl_ran_gaussian (rng, 1);
              double s = sqrt (r.ratio / q);   /* I = q: <omega^2> = R / q */
              double wi = gsl_ran_gaussian (rng, s), wj = gsl_ran_gaussian (rng, s);
              double phi = 2 * M_PI * gsl_rng_uniform (rng), nx = cos (phi), ny = sin (phi);
              double gn = (vxi - vxj) * nx + (vyi - vyj) * ny;
              if (gn <= 0)
                continue;
              double before = q * (wi * wi + wj * wj) / 2;
              edmd_impulse imp;
              edmd_collide_rough (&rule, nx, ny, &vxi, &vyi, &wi, &vxj, &vyj, &wj, &imp);
              w += gn;
              wg2 += gn * gn * gn;
              rot += gn * (q * (wi * wi + wj * wj) / 2 - before);
              lost += gn * imp.loss;
              n_slid += gn * imp.sliding;
            }
          gain[b] = rot / w;
          loss[b] = lost / (wg2 / 4);
          slid[b] = n_slid / w;
        }
      double *series[3] = { gain, loss, slid };
      double want[3] = { 0.0, r.loss, 1 - r.stick };
      const char *what[3] = { "spin energy gain", "loss", "sliding fraction" };
      for (int s = 0; s < 3; s++)
        {
          double m = 0, v = 0;
          for (int b = 0; b < BATCHES; b++)
            m += series[s][b] / BATCHES;
          for (int b = 0; b < BATCHES; b++)
            v += (series[s][b] - m) * (series[s][b] - m) / (BATCHES - 1);
          double err = sqrt (v / BATCHES);
          ck_assert_msg (fabs (m - want[s]) < 4 * err,
                         "case %zu: %s %g +- %g, predicted %g", c, what[s], m, err,
                         want[s]);
        }
    }
  gsl_rng_free (rng);
}
END_TEST

int
main (void)
{
  Suite *su = suite_create ("rough");
  TCase *tc = tcase_create ("rough");
  tcase_set_timeout (tc, 30);
  tcase_add_test (tc, sticking_and_smooth_limits);
  tcase_add_test (tc, monte_carlo_of_the_collision_rule);
  suite_add_tcase (su, tc);
  return check_run (su);
}
