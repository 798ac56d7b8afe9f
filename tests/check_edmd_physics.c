/* The event-driven engine against the statistical physics of hard disks.
 *
 *  - equation of state of the elastic fluid: Henderson's formula
 *    Z = (1 + phi^2/8) / (1 - phi)^2 (D. Henderson, Mol. Phys. 30, 971
 *    (1975)), which agrees with simulation to better than 1% up to
 *    phi = 0.5 (Luding, Phys. Rev. E 63, 042201 (2001), Fig. 1);
 *  - the exact virial relation, pressure from impulses:
 *      P A = N T + (1 / 2 tau) sum_coll r_ij . J_ij
 *          = N T + (m sigma / 4 tau) sum_coll (1 + e_n) g_n,
 *    against pressure from the collision rate omega per disk, which in
 *    equilibrium (Maxwellian velocities, Enskog's contact value) gives
 *      Z - 1 = (sigma omega / 4) sqrt (pi m / T)
 *    (both are (pi/2) n sigma^2 g(sigma) with omega = 2 n sigma g(sigma)
 *    sqrt (pi T / m));
 *  - homogeneous cooling (Haff's law): dT/dt = -zeta T with
 *      zeta = (1 - e_n^2) omega / 2 * (1 + 3 a2 / 16),
 *    a2 = 16 (1-e)(1-2e^2) / (57 - 25 e + 30 e^2 (1-e)) in 2D (van Noije
 *    and Ernst, Granular Matter 1, 57 (1998)), so T^(-1/2) grows linearly;
 *  - rough disks with constant e_t: the ratio of rotational to
 *    translational temperature tends to the root of the balance of
 *    Huthmann and Zippelius (Phys. Rev. E 56, R6275 (1997); Luding et al.,
 *    Phys. Rev. E 58, 3416 (1998)), derived for disks in doc/simulate.texi;
 *  - the sheared steady state: power injected by the walls equals the
 *    power dissipated, within its error bar. */
#include <config.h>
#include <check.h>
#include "check_main.h"
#include <math.h>
#include <string.h>
#include <stdlib.h>
#include "init.h"
#include "edmd_testlib.h"

/* Elastic fluids at three area fractions: Z from the impulses against
 * Henderson, and against Z from the collision rate. */
START_TEST (equation_of_state)
{
  const double phis[] = { 0.2, 0.35, 0.5 };
  for (int k = 0; k < 3; k++)
    {
      double phi = phis[k];
      size_t n = 500;
      couette_scene *sc = test_scene (fluid_scene (phi, n, "model = smooth\ne_n = 1"));
      edmd_engine *sim = test_engine (sc, 10 + k);
      advance_ok (sim, 10);                      /* equilibrate */
      tally_reset (&sim->tally);
      double t0 = edmd_time (sim), tau = 200;
      advance_ok (sim, t0 + tau);
      double T = temperature (sim), area = sc->lx * sc->ly;
      double z_virial = 1 + (sim->tally.virial[0] + sim->tally.virial[3])
                            / (2 * tau * n * T);
      double omega = 2.0 * sim->tally.collisions / (n * tau);
      double z_rate = 1 + 0.25 * 2 * sc->radius * omega * sqrt (M_PI * sim->mass / T);
      double z_henderson = (1 + phi * phi / 8) / ((1 - phi) * (1 - phi));
      /* Statistics: ~1e5-1e6 collisions give Z - 1 to ~0.3%; N = 500
       * adds O(1/N) finite-size shifts of the same order.  Henderson's
       * formula itself is good to 1% at phi <= 0.5. */
      double tol_rel = 0.015;
      ck_assert_msg (fabs (z_virial - z_henderson) < tol_rel * z_henderson,
                     "phi %g: Z (virial) %g, Henderson %g", phi, z_virial, z_henderson);
      /* the two measurements of the same run share no assumption but
       * equilibrium: 1% for the statistics of <g_n> over the collisions */
      ck_assert_msg (fabs (z_rate - z_virial) < 0.01 * (z_virial - 1),
                     "phi %g: Z (rate) %g, Z (virial) %g", phi, z_rate, z_virial);
      /* and the impulse sum is (m sigma / 4) sum (1 + e_n) g_n >= 0 */
      ck_assert_double_gt (sim->tally.virial[0] + sim->tally.virial[3], 0);
      (void) area;
      edmd_free (sim);
      scene_free (sc);
    }
}
END_TEST

/* An engine with the disks of SIM (at its present) and another scene. */
static edmd_engine *
continue_with (edmd_engine *sim, const couette_scene *scene)
{
  couette_frame f;
  edmd_frame (sim, &f);
  couette_status st;
  couette_status_clear (&st);
  edmd_engine *next = edmd_alloc (scene, f.x, f.y, f.vx, f.vy, f.omega, 0, &st);
  ck_assert_msg (next != NULL, "%s", st.msg);
  return next;
}

/* Haff's law: with the collision rate omega measured along the way,
 *   d(T^-1/2)/dt = zeta / (2 T^1/2)
 *                = (1 - e^2) (omega / T^1/2) (1 + 3 a2/16) / (1 - a2/16) / 4,
 * since the Sonine correction changes zeta by (1 + 3 a2/16) and omega by
 * (1 - a2/16) (van Noije and Ernst 1998); and omega / T^1/2 against
 * Enskog's 2 n sigma g(sigma) sqrt(pi/m) (1 - a2/16), Henderson's
 * g(sigma) = (1 - 7 phi / 16) / (1 - phi)^2.  At phi = 0.1 the cooling
 * state stays homogeneous and uncorrelated while T falls fourfold; at
 * phi = 0.25 velocity correlations already slow the cooling by ~2%. */
START_TEST (haff_law)
{
  double e = 0.9, phi = 0.1;
  size_t n = 4000;
  couette_scene *elastic = test_scene (fluid_scene (phi, n, "model = smooth\ne_n = 1"));
  couette_scene *inelastic = test_scene (fluid_scene (phi, n, "model = smooth\ne_n = 0.9"));
  edmd_engine *eq = test_engine (elastic, 21);
  advance_ok (eq, 40);                /* ~20 collisions a disk: Maxwellian */
  edmd_engine *sim = continue_with (eq, inelastic);
  edmd_free (eq);
  advance_ok (sim, 2);                /* ~1 collision a disk: cooling state */
  double t0 = edmd_time (sim), T0 = temperature (sim);
  uint64_t c0 = sim->tally.collisions;
  double t = t0, T = T0, dt = 0.5;
  double sum_rate = 0, sum_w = 0;
  while (T > 0.25 * T0)
    {
      uint64_t before = sim->tally.collisions;
      double Tb = T;
      advance_ok (sim, t + dt);
      t += dt;
      T = temperature (sim);
      /* omega / T^1/2 over this step, at its mean temperature */
      double omega = 2.0 * (sim->tally.collisions - before) / (n * dt);
      sum_rate += omega / sqrt (0.5 * (T + Tb)) * dt;
      sum_w += dt;
    }
  double slope = (1 / sqrt (T) - 1 / sqrt (T0)) / (t - t0);
  double rate = sum_rate / sum_w;     /* omega / T^1/2 */
  double a2 = 16 * (1 - e) * (1 - 2 * e * e) / (57 - 25 * e + 30 * e * e * (1 - e));
  double predicted = 0.25 * (1 - e * e) * rate * (1 + 3 * a2 / 16) / (1 - a2 / 16);
  /* statistics: ~2e4 collisions, 0.7%; besides, the cooling state's
   * velocity correlations (which the theory leaves out) lower the slope
   * by a further 1-2% (seen over seeds): 3% in all */
  ck_assert_msg (fabs (slope - predicted) < 0.03 * predicted,
                 "Haff slope %g, predicted from the collision rate %g", slope, predicted);
  double nd = n / (elastic->lx * elastic->ly), sigma = 2 * elastic->radius;
  double g = (1 - 7 * phi / 16) / ((1 - phi) * (1 - phi));
  double enskog = 2 * nd * sigma * g * sqrt (M_PI / sim->mass) * (1 - a2 / 16);
  /* Enskog's rate with Henderson's g(sigma): good to ~2% at phi = 0.1 */
  ck_assert_msg (fabs (rate - enskog) < 0.03 * enskog,
                 "collision rate / T^1/2 = %g, Enskog %g", rate, enskog);
  ck_assert_uint_gt (sim->tally.collisions - c0, 15000);
  edmd_free (sim);
  scene_free (elastic);
  scene_free (inelastic);
}
END_TEST

/* The steady ratio R = T_rot / T_tr of rough disks with constant e_t
 * (mu large, always sticking): the root of
 *   (4 h / q) [h - (1 - h/q) R] = R [-(1 - e^2) - 2 h (1 - h) + 2 h^2 R / q]
 * with h = q (1 - e_t) / (2 (1 + q)) (derived in doc/simulate.texi from
 * the collision rule with molecular chaos).  Near the elastic, perfectly
 * rough limit (e_n = 0.98, e_t = -0.8) molecular chaos holds well; at
 * e_n = 0.9, e_t = -0.5 the simulated ratio sits ~5% below the theory.
 * The ratio relaxes slowly in a dilute gas, so two runs start on either
 * side of the theory's ratio and both must end near it. */
START_TEST (rotational_ratio)
{
  double e = 0.98, et = -0.8, q = 0.5;
  double h = q * (1 - et) / (2 * (1 + q));
  /* a R^2 + b R + c = 0 */
  double a = 2 * h * h / q;
  double b = -(1 - e * e) - 2 * h * (1 - h) + 4 * h / q * (1 - h / q);
  double c = -4 * h * h / q;
  double ratio = (-b + sqrt (b * b - 4 * a * c)) / (2 * a);
  for (int side = 0; side < 2; side++)
    {
      couette_scene *sc = test_scene (fluid_scene (0.05, 10000,
                                      "e_n = 0.98\ne_t = -0.8\nmu = 1e9\n"));
      sc->inertia_q = q;
      edmd_engine *sim = test_engine (sc, 31 + side);
      gsl_rng *rng = gsl_rng_alloc (gsl_rng_mt19937);
      double t_tr = temperature (sim), start = side ? 1.2 * ratio : 0.8 * ratio;
      double measured = spin_ratio_from (sim, rng, start);
      gsl_rng_free (rng);
      ck_assert_double_lt (temperature (sim), 0.7 * t_tr);
      /* the statistics of 1e4 disks: ~1% on the mean of 20 correlated
       * samples; molecular chaos: ~1-2% here; what is left of the start */
      ck_assert_msg (fabs (measured - ratio) < 0.04 * ratio,
                     "start %g: T_rot / T_tr = %g, theory %g", start, measured, ratio);
      ck_assert_uint_gt (sim->tally.collisions, 30000);
      edmd_free (sim);
      scene_free (sc);
    }
}
END_TEST

/* The sheared cell in its steady state: wall power in = power dissipated
 * within the error bar of ten blocks; and exactly, E(t1) - E(t0) equals
 * the difference of work and dissipation. */
START_TEST (power_balance)
{
  couette_scene *sc = test_scene ("[box]\nLx = 40\nLy = 40\n[particles]\nN = 240\n"
                                  "[collisions]\ne_n = 0.9\ne_t = -0.3\nmu = 0.2\n"
                                  "[walls]\nU = 5\n[run]\ntime = 1\n");
  edmd_engine *sim = test_engine (sc, 41);
  advance_ok (sim, 300);                      /* to the steady state */
  const int blocks = 10;
  double len = 100, in[10], out[10], mean_in = 0, mean_out = 0;
  double e0 = edmd_kinetic_energy (sim);
  double w0 = sim->tally.wall_work[0] + sim->tally.wall_work[1];
  double d0 = sim->tally.dissipated;
  for (int b = 0; b < blocks; b++)
    {
      double w = sim->tally.wall_work[0] + sim->tally.wall_work[1];
      double d = sim->tally.dissipated;
      advance_ok (sim, edmd_time (sim) + len);
      in[b] = (sim->tally.wall_work[0] + sim->tally.wall_work[1] - w) / len;
      out[b] = (sim->tally.dissipated - d) / len;
      mean_in += in[b] / blocks;
      mean_out += out[b] / blocks;
    }
  double var = 0;
  for (int b = 0; b < blocks; b++)
    {
      double dev = (in[b] - out[b]) - (mean_in - mean_out);
      var += dev * dev / (blocks - 1);
    }
  double err = sqrt (var / blocks);
  ck_assert_double_gt (mean_in, 0);
  /* 3 standard errors: fails by chance with probability ~0.3% */
  ck_assert_msg (fabs (mean_in - mean_out) < 3 * err + 1e-12,
                 "power in %g, dissipated %g, error %g", mean_in, mean_out, err);
  ck_assert_msg (fabs (mean_in - mean_out) < 0.05 * mean_in,
                 "power in %g, dissipated %g", mean_in, mean_out);
  double e1 = edmd_kinetic_energy (sim);
  double w1 = sim->tally.wall_work[0] + sim->tally.wall_work[1];
  ck_assert_double_eq_tol (e1 - e0, (w1 - w0) - (sim->tally.dissipated - d0),
                           1e-9 * (w1 - w0));
  edmd_free (sim);
  scene_free (sc);
}
END_TEST

int
main (void)
{
  Suite *s = suite_create ("edmd_physics");
  TCase *tc = tcase_create ("physics");
  tcase_set_timeout (tc, 60);
  tcase_add_test (tc, equation_of_state);
  tcase_add_test (tc, haff_law);
  tcase_add_test (tc, rotational_ratio);
  tcase_add_test (tc, power_balance);
  suite_add_tcase (s, tc);
  return check_run (s);
}
