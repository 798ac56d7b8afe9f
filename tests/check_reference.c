/* Reference values that can tell: the event-driven engine against
 * predictions accurate beyond its statistical error.
 *
 * Equation of state of the elastic hard-disk fluid: Z = p A / (N T)
 * from the impulses against Luding's
 *   Z = (1 + nu^2/8) / (1 - nu)^2 - nu^4 / (64 (1 - nu)^4)
 * (S. Luding, Phys. Rev. E 63, 042201 (2001): Henderson's g(sigma) less
 * nu^3 / (128 (1 - nu)^4)), which reproduces the virial series of
 * Clisby and McCoy (J. Stat. Phys. 122, 15 (2006)) through B_4 and lies
 * within 0.05 % of its sum to B_10 with a geometric tail at nu = 0.5
 * (4.109 against 4.107), where Henderson's formula gives 4.125, 0.4 %
 * high.  The error of Z comes from a blocking analysis of its values
 * over unit time intervals (src/stats/blocking.h).
 *
 * The ratio R = T_rot / T_tr of a dilute gas of rough disks with the
 * paper's coefficients (e_t = -0.3, mu = 0.2: collisions slide), against
 * a prediction that accounts for sliding: a Monte Carlo average of the
 * package's own collision rule (edmd_collide_rough) over colliding pairs
 * under molecular chaos.
 *
 * Prediction: pairs with Maxwellian velocities at T_tr = 1 and spins at
 * T_rot = R, a uniform contact normal, each weighted by its collision
 * rate g_n (g_n > 0); per collision the mean changes dE_tr and dE_rot of
 * the two disks' translational and rotational energy.  The ratio is
 * steady where both energies change at the same relative rate,
 * dE_rot / (R/2) = dE_tr / 1 (a disk has E_tr = T_tr, E_rot = T_rot / 2).
 * The same random numbers serve every R (the spins scale with sqrt R),
 * so the balance is a smooth function of R and bisection finds its root.
 * Its statistical error comes from 10 independent batches.
 *
 * The prediction is checked first where it has a closed form: always
 * sticking (mu large, e_t = -0.8), the root of the balance derived in
 * doc/simulate.texi (tests/check_edmd_physics.c, rotational_ratio).  */
#include <config.h>
#include <check.h>
#include "check_main.h"
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <gsl/gsl_randist.h>
#include <gsl/gsl_rng.h>
#include <gsl/gsl_statistics_double.h>
#include "init.h"
#include "edmd/collide.h"
#include "edmd_testlib.h"
#include "stats/blocking.h"

enum { BATCHES = 10, PAIRS = 40000 };

/* One batch of colliding pairs: standard normal velocities and spins
 * (scaled at use) and normal angles. */
typedef struct
{
  double v[PAIRS][4], z[PAIRS][2], angle[PAIRS];
} pair_sample;

static void
sample_pairs (pair_sample *p, gsl_rng *rng)
{
  for (int k = 0; k < PAIRS; k++)
    {
      for (int c = 0; c < 4; c++)
        p->v[k][c] = gsl_ran_gaussian (rng, 1.0);
      p->z[k][0] = gsl_ran_gaussian (rng, 1.0);
      p->z[k][1] = gsl_ran_gaussian (rng, 1.0);
      p->angle[k] = 2.0 * M_PI * gsl_rng_uniform (rng);
    }
}

/* dE_rot / (R/2) - dE_tr, rate-weighted over the sample (m = 1, I = q r^2,
 * T_tr = 1); *SLIDING: the rate-weighted fraction of sliding collisions. */
static double
balance (const pair_sample *p, const edmd_contact *c, double R,
         double *sliding)
{
  double inertia = c->q * c->radius * c->radius, s = sqrt (R / inertia);
  double de_tr = 0.0, de_rot = 0.0, w = 0.0, slid = 0.0;
  for (int k = 0; k < PAIRS; k++)
    {
      double nx = cos (p->angle[k]), ny = sin (p->angle[k]);
      double vxi = p->v[k][0], vyi = p->v[k][1], vxj = p->v[k][2], vyj = p->v[k][3];
      double gn = (vxi - vxj) * nx + (vyi - vyj) * ny;
      if (gn <= 0.0)
        continue;
      double wi = s * p->z[k][0], wj = s * p->z[k][1];
      double tr0 = vxi * vxi + vyi * vyi + vxj * vxj + vyj * vyj;
      double rot0 = wi * wi + wj * wj;
      edmd_impulse imp;
      edmd_collide_rough (c, nx, ny, &vxi, &vyi, &wi, &vxj, &vyj, &wj, &imp);
      de_tr += gn * 0.5 * (vxi * vxi + vyi * vyi + vxj * vxj + vyj * vyj - tr0);
      de_rot += gn * 0.5 * inertia * (wi * wi + wj * wj - rot0);
      slid += gn * imp.sliding;
      w += gn;
    }
  *sliding = slid / w;
  return (de_rot / (0.5 * R) - de_tr) / w;
}

/* The steady R of one batch by bisection on [0.001, 10]: the balance is
 * positive below the root (the spins gain) and negative above it. */
static double
steady_ratio (const pair_sample *p, const edmd_contact *c, double *sliding)
{
  double lo = 1e-3, hi = 10.0;
  for (int it = 0; it < 50; it++)
    {
      double mid = 0.5 * (lo + hi);
      if (balance (p, c, mid, sliding) > 0.0)
        lo = mid;
      else
        hi = mid;
    }
  return 0.5 * (lo + hi);
}

/* Mean and standard error of the Monte Carlo ratio over BATCHES, and the
 * mean sliding fraction at it. */
static void
predicted_ratio (double e_n, double e_t, double mu, double q, double *R,
                 double *R_err, double *sliding)
{
  edmd_contact c;
  edmd_contact_init (&c, e_n, e_t, mu, q, 0.5, 1);
  pair_sample *p = malloc (sizeof *p);
  gsl_rng *rng = gsl_rng_alloc (gsl_rng_mt19937);
  gsl_rng_set (rng, 77);
  double r[BATCHES], f[BATCHES];
  for (int b = 0; b < BATCHES; b++)
    {
      sample_pairs (p, rng);
      r[b] = steady_ratio (p, &c, &f[b]);
    }
  *R = gsl_stats_mean (r, 1, BATCHES);
  *R_err = gsl_stats_sd (r, 1, BATCHES) / sqrt (BATCHES);
  *sliding = gsl_stats_mean (f, 1, BATCHES);
  gsl_rng_free (rng);
  free (p);
}

/* The closed form for collisions that always stick (doc/simulate.texi). */
static double
sticking_ratio (double e, double et, double q)
{
  double h = q * (1 - et) / (2 * (1 + q));
  double a = 2 * h * h / q;
  double b = -(1 - e * e) - 2 * h * (1 - h) + 4 * h / q * (1 - h / q);
  double c = -4 * h * h / q;
  return (-b + sqrt (b * b - 4 * a * c)) / (2 * a);
}

START_TEST (monte_carlo_matches_closed_form_when_sticking)
{
  double e = 0.98, et = -0.8, q = 0.5;
  double theory = sticking_ratio (e, et, q);
  double R, R_err, sliding;
  predicted_ratio (e, et, 1e9, q, &R, &R_err, &sliding);
  ck_assert_double_eq (sliding, 0.0);
  /* both are exact under molecular chaos: the Monte Carlo's own error */
  ck_assert_msg (fabs (R - theory) <= 3.0 * R_err,
                 "Monte Carlo R = %g +- %g, closed form %g", R, R_err, theory);
  ck_assert_double_lt (R_err, 0.01 * R);
}
END_TEST

static double
luding_z (double nu)
{
  double w = 1.0 - nu;
  return (1.0 + nu * nu / 8.0) / (w * w) - pow (nu, 4) / (64.0 * pow (w, 4));
}

START_TEST (equation_of_state)
{
  const double phis[] = { 0.35, 0.5 };
  const size_t n = 2000;
  enum { INTERVALS = 500 };
  for (int k = 0; k < 2; k++)
    {
      double phi = phis[k];
      couette_scene *sc = test_scene (fluid_scene (phi, n, "model = smooth\ne_n = 1"));
      edmd_engine *sim = test_engine (sc, 71 + k);
      advance_ok (sim, 20);                       /* equilibrate */
      double T = temperature (sim), z[INTERVALS];
      for (int i = 0; i < INTERVALS; i++)
        {
          double v0 = sim->tally.virial[0] + sim->tally.virial[3];
          advance_ok (sim, 21 + i);
          double v1 = sim->tally.virial[0] + sim->tally.virial[3];
          z[i] = 1.0 + (v1 - v0) / (2.0 * n * T);
        }
      stats_blocking_workspace *w = stats_blocking_alloc (INTERVALS, NULL);
      stats_blocking_result b;
      ck_assert_int_eq (stats_blocking (z, INTERVALS, w, &b, NULL), 0);
      ck_assert (b.converged);
      double ref = luding_z (phi);
      double henderson = (1 + phi * phi / 8) / ((1 - phi) * (1 - phi));
      /* the tolerance: 3 measured errors, and 1/N relative for the
       * O(1/N) shift of Z in a periodic box of N disks */
      double tol = 3.0 * b.err + ref / (double) n;
      ck_assert_msg (fabs (b.mean - ref) <= tol,
                     "phi %g: Z = %g +- %g, Luding %g (Henderson %g)", phi,
                     b.mean, b.err, ref, henderson);
      /* at 0.5 the test tells: Henderson's formula lies outside it
       * (measured: Z = 4.1091 +- 0.0020, Luding 4.1094, Henderson 4.125) */
      if (phi == 0.5)
        ck_assert_msg (fabs (henderson - b.mean) > tol,
                       "Henderson %g, Luding %g: not told apart at +- %g",
                       henderson, ref, tol);
      stats_blocking_free (w);
      edmd_free (sim);
      scene_free (sc);
    }
}
END_TEST

START_TEST (sliding_ratio_as_predicted)
{
  /* e_n = 0.98 keeps the gas near molecular chaos while T_tr falls
   * slowly; the paper's e_t = -0.3, mu = 0.2 */
  const double e = 0.98, et = -0.3, mu = 0.2, q = 0.5, phi = 0.05;
  double R, R_err, sliding;
  predicted_ratio (e, et, mu, q, &R, &R_err, &sliding);
  /* these coefficients make a good share of the collisions slide: the
   * prediction is not the sticking one */
  ck_assert_msg (sliding > 0.1 && sliding < 0.9, "sliding fraction %g", sliding);
  /* and sliding matters: the sticking closed form at these coefficients
   * (0.53) is far above the prediction (0.35), beyond any tolerance below */
  ck_assert_double_lt (R, 0.8 * sticking_ratio (e, et, q));
  char collisions[128];
  snprintf (collisions, sizeof collisions, "e_n = %g\ne_t = %g\nmu = %g", e, et, mu);
  for (int start_side = 0; start_side < 2; start_side++)
    {
      couette_scene *sc = test_scene (fluid_scene (phi, 10000, collisions));
      sc->inertia_q = q;
      edmd_engine *sim = test_engine (sc, 51 + start_side);
      gsl_rng *rng = gsl_rng_alloc (gsl_rng_mt19937);
      gsl_rng_set (rng, 61 + start_side);
      double start = start_side ? 1.2 * R : 0.8 * R;
      double measured = spin_ratio_from (sim, rng, start);
      gsl_rng_free (rng);
      /* the statistics of 1e4 disks, ~1.5 % on the mean of 20
       * correlated samples (the two starts end 1.5 % apart); molecular
       * chaos, which the prediction assumes: sliding contacts correlate
       * spin and velocity, and the runs sit 3-6 % below it (as the
       * sticking test of check_edmd_physics.c sees ~5 % at e_n = 0.9):
       * 6 %, and the Monte Carlo's own error */
      ck_assert_msg (fabs (measured - R) < 0.06 * R + 3.0 * R_err,
                     "start %g: T_rot / T_tr = %g, predicted %g +- %g "
                     "(sliding %g)", start, measured, R, R_err, sliding);
      ck_assert_uint_gt (sim->tally.collisions, 30000);
      edmd_free (sim);
      scene_free (sc);
    }
}
END_TEST

static Suite *
reference_suite (void)
{
  Suite *s = suite_create ("reference");
  TCase *tc = tcase_create ("reference");
  tcase_set_timeout (tc, 120);
  tcase_add_test (tc, equation_of_state);
  tcase_add_test (tc, monte_carlo_matches_closed_form_when_sticking);
  tcase_add_test (tc, sliding_ratio_as_predicted);
  suite_add_tcase (s, tc);
  return s;
}

int
main (void)
{
  return check_run (reference_suite ());
}
