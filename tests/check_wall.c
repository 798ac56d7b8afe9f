/* couette: the bumpy wall's momentum and energy supply (src/kinetic/wall.c)
 * against a Monte Carlo of the package's own wall collision
 * (edmd_collide_wall) -- the invariant of the wall conditions' closed
 * forms, and the measurement behind doc/errata.md, Jenkins-Richman 13.
 *
 * The upper wall: wall disks of the gas's diameter sigma, centres on
 * y = Ly/2 at spacing d = 2 sigma sin(theta) (touching: theta = pi/6),
 * infinite mass, moving with (U, 0).  A gas disk touches one at the
 * contact normal k = (sin phi, cos phi) (from the gas centre to the wall
 * disk's), |phi| <= theta (beyond, a neighbour is in the way).  The gas is
 * a Maxwellian of temperature T and mean velocity (U - v, 0), v the slip,
 * with number density n_c at contact.  Per unit length of wall and unit
 * time, collisions at (phi, c) come at the rate
 *   n_c (sigma / d) f(c) g_k dphi dc,   g_k = (c - U e_x).k > 0,
 * each giving the gas the impulse the rule gives (Delta p = m (c' - c))
 * and dissipating its loss.  The Monte Carlo draws phi uniform on
 * [-theta, theta] and c from f, and averages n_c (sigma / d) 2 theta
 * g_k^+ (Delta p, loss).  Its integrals by hand, to first order in v:
 *   M_x = (1/2) m n_c (1 + e_n) sqrt(2 T / pi) v (theta / sin theta - cos theta)
 *   M_y = -(1/2) m n_c (1 + e_n) T                (onto the gas, downwards)
 *   D   = (1/2) m n_c (1 - e_n^2) sqrt(2 / pi) T^1.5 theta / sin theta
 * wall.c writes m n_c = rho chi, chi = 2 nu g0(nu) at the wall, and
 * (1 - e_n) for (1 - e_n^2) / 2 in D (equal to first order in 1 - e_n).
 *
 * What the test establishes: at the contact density rho chi / m that wall.c
 * assumes, its M_x and D are the average of the package's rule (the factor
 * 1/2 before rho chi (1 + e_n), the bracket theta / sin theta - cos theta,
 * theta / sin theta in D); and the wall's normal push M_y at that density
 * is (1 + e_n) / 2 rho chi T, the collisional part of the pressure only.
 * Exact normal momentum balance (the wall is all that holds the gas up)
 * makes |M_y| = P_yy: for the enskog row, whose P_yy has the kinetic part
 * rho T as well, the closed form's contact density is too small by
 * P_yy / |M_y| (1.36 - 1.55 for nu = 0.48 - 0.40).
 *
 * WALL_CONTACT_BALANCE (wall_contact.h) takes that contact density from
 * the row's pressure; the closed forms at it are again the rule averaged.
 *
 * Random numbers: gsl_rng_mt19937, seeds 13, 14, 41, 42.  Each average's error is its
 * sample standard deviation over sqrt(samples); the assertions allow 4 of
 * them (a false alarm about once in 16000 per assertion).  */
#include <config.h>
#include <check.h>
#include "check_main.h"
#include <math.h>
#include <gsl/gsl_randist.h>
#include <gsl/gsl_rng.h>
#include "edmd/collide.h"
#include "kinetic/constitutive.h"
#include "kinetic/hydro.h"
#include "kinetic/wall.h"

enum { SAMPLES = 4000000 };
static const double PULLS = 4.0;

typedef struct
{
  double mx, mx_err, my, my_err, d, d_err;
} wall_supply;

/* The Monte Carlo average of the wall's supply per unit length and time
 * for the gas (mass 1, radius SIGMA / 2) at contact density NC. */
static wall_supply
monte_carlo (double e_n, double sigma, double theta, double U, double v,
             double T, double nc, unsigned long seed)
{
  edmd_contact c;
  edmd_contact_init (&c, e_n, 1.0, 0.0, 0.4, 0.5 * sigma, 0);
  gsl_rng *rng = gsl_rng_alloc (gsl_rng_mt19937);
  gsl_rng_set (rng, seed);
  double s[3] = { 0 }, s2[3] = { 0 }, sT = sqrt (T);
  double scale = nc * sigma / (2.0 * sigma * sin (theta)) * 2.0 * theta;
  for (long k = 0; k < SAMPLES; k++)
    {
      double phi = theta * (2.0 * gsl_rng_uniform (rng) - 1.0);
      double kx = sin (phi), ky = cos (phi);
      double vx = U - v + sT * gsl_ran_ugaussian (rng), vy = sT * gsl_ran_ugaussian (rng);
      double gk = (vx - U) * kx + vy * ky, x[3] = { 0, 0, 0 };
      if (gk > 0)
        {
          double vx0 = vx, vy0 = vy;
          edmd_impulse imp;
          edmd_collide_wall (&c, kx, ky, U, 0.0, &vx, &vy, NULL, &imp);
          x[0] = gk * (vx - vx0);
          x[1] = gk * (vy - vy0);
          x[2] = gk * imp.loss;
        }
      for (int q = 0; q < 3; q++)
        {
          s[q] += x[q];
          s2[q] += x[q] * x[q];
        }
    }
  gsl_rng_free (rng);
  double m[3], e[3];
  for (int q = 0; q < 3; q++)
    {
      m[q] = s[q] / SAMPLES;
      e[q] = sqrt ((s2[q] / SAMPLES - m[q] * m[q]) / SAMPLES);
    }
  return (wall_supply) { scale * m[0], scale * e[0], scale * m[1], scale * e[1],
                         scale * m[2], scale * e[2] };
}

/* The same averages by quadrature, exactly in v: for g_k ~ N(a, T),
 * a = -v sin(phi), E[g_k^2; g_k > 0] = (a^2 + T) Phi + a sqrt(T) phi_N and
 * E[g_k^3; g_k > 0] = (a^3 + 3 a T) Phi + (a^2 + 2 T) sqrt(T) phi_N (Phi,
 * phi_N the standard normal's distribution and density at a / sqrt(T));
 * the impulse is -(1 + e_n) g_k k, the loss (1 - e_n^2) g_k^2 / 2.
 * Simpson's rule on 2000 intervals: exact to 1e-12 relative. */
static wall_supply
quadrature (double e_n, double sigma, double theta, double v, double T, double nc)
{
  enum { N = 2000 };
  double sx = 0, sy = 0, sd = 0, h = 2 * theta / N, sT = sqrt (T);
  for (int i = 0; i <= N; i++)
    {
      double phi = -theta + i * h, w = (i == 0 || i == N) ? 1 : (i % 2 ? 4 : 2);
      double a = -v * sin (phi), z = a / sT;
      double P = 0.5 * erfc (-z / M_SQRT2), f = exp (-0.5 * z * z) / sqrt (2 * M_PI);
      double g2 = (a * a + T) * P + a * sT * f;
      double g3 = (a * a * a + 3 * a * T) * P + (a * a + 2 * T) * sT * f;
      sx += w * -(1 + e_n) * g2 * sin (phi);
      sy += w * -(1 + e_n) * g2 * cos (phi);
      sd += w * 0.5 * (1 - e_n * e_n) * g3;
    }
  double scale = nc * sigma / (2.0 * sigma * sin (theta)) * h / 3;
  return (wall_supply) { scale * sx, 0, scale * sy, 0, scale * sd, 0 };
}

/* wall.c's M_x and D at the upper wall for a uniform gas (no gradients:
 * then P_xy = Q_y = 0 and its residuals are M_x / (rho T) and
 * (M_x v - D) / (rho T^1.5)). */
static void
closed_form (const hydro_model *m, double theta, double U, double v,
             double rho, double T, double *mx, double *d)
{
  wall_side w = { theta, U, -1.0 };
  wall_fields f = { rho, U - v, T, 0, 0, 0 };
  double complex r[2];
  wall_residuals (m, &w, &f, r);
  *mx = creal (r[0]) * rho * T;
  *d = *mx * v - creal (r[1]) * rho * T * sqrt (T);
}

/* The paper's cell near its upper wall (smooth disks, e_n = 0.99, sigma
 * = 2, touching wall disks): nu = 0.45, T = 6, slip 0.8 (measured
 * there: 0.80 - 0.86); and a smaller slip, where the first-order forms
 * hold more closely.  The Monte Carlo of the rule must be the integral
 * (quadrature) within its errors; the closed forms must be the
 * integral's first order: M_x within a bound on its relative
 * third-order term, (v^2 / T) / 8 (0.08 % at v = 0.2, 1.3 % at 0.8), D
 * within (1 - e_n) / 2 (wall.c's 1 - e_n for (1 - e_n^2) / 2) plus a
 * bound on its second-order term, v^2 / T.  */
START_TEST (closed_form_is_the_rule_averaged)
{
  const double sigma = 2.0, theta = M_PI / 6, U = 5.0, T = 6.0, e_n = 0.99;
  const double slips[2] = { 0.8, 0.2 };
  hydro_model m = { .sigma = sigma, .mass = 1.0, .e_n = e_n, .law = &constitutive_enskog };
  hydro_model_roughness (&m, 1.0, 0.0, 0.4);
  double nu = 0.45, rho = nu / hydro_nu_per_rho (&m);
  double chi = 2.0 * creal (hydro_G (nu)), nc = rho * chi;   /* mass 1 */
  for (int k = 0; k < 2; k++)
    {
      double v = slips[k], mx, d;
      closed_form (&m, theta, U, v, rho, T, &mx, &d);
      wall_supply mc = monte_carlo (e_n, sigma, theta, U, v, T, nc, 13 + k);
      wall_supply ex = quadrature (e_n, sigma, theta, v, T, nc);
      ck_assert_double_le (fabs (mc.mx - ex.mx), PULLS * mc.mx_err);
      ck_assert_double_le (fabs (mc.my - ex.my), PULLS * mc.my_err);
      ck_assert_double_le (fabs (mc.d - ex.d), PULLS * mc.d_err);
      ck_assert_double_le (fabs (mx / ex.mx - 1), v * v / T / 8);
      ck_assert_double_le (fabs (d / ex.d - 1), 0.5 * (1 - e_n) + v * v / T);
      /* at the first order M_y is -(1 + e_n) / 2 rho chi T: its second
       * order, (v^2 / T) <sin^2 cos> / <cos>, is below v^2 / (4 T) */
      ck_assert_double_le (fabs (ex.my / (-0.5 * nc * (1 + e_n) * T) - 1), v * v / T / 4);
    }
}
END_TEST

/* The normal push at the closed form's contact density against the
 * rows' pressure at the same state: the dense row's pressure is the
 * collisional part, 2 rho nu g0 T, within (1 - e_n) / 2 of |M_y|; the
 * enskog row's, rho T (1 + (1 + e_n) nu g0), exceeds |M_y| by its
 * kinetic part: normal momentum balance then needs a contact density
 * P_yy / |M_y| times wall.c's. */
START_TEST (contact_density_and_the_pressure)
{
  const double sigma = 2.0, theta = M_PI / 6, T = 6.0, e_n = 0.99, nu = 0.45;
  hydro_model m = { .sigma = sigma, .mass = 1.0, .e_n = e_n, .law = &constitutive_enskog };
  hydro_model_roughness (&m, 1.0, 0.0, 0.4);
  double rho = nu / hydro_nu_per_rho (&m), G = creal (hydro_G (nu));
  double nc = rho * 2.0 * G;
  /* no slip: the push is the first order's exactly */
  wall_supply ex = quadrature (e_n, sigma, theta, 0.0, T, nc);
  constitutive_coeffs ce, cd;
  hydro_coeffs (&m, rho, T, &ce);
  m.law = &constitutive_dense;
  hydro_coeffs (&m, rho, T, &cd);
  double pe = creal (ce.pressure.v), pd = creal (cd.pressure.v);
  /* dense: 2 rho nu g0 T against (1 + e_n) rho nu g0 T (quadrature: 1e-12) */
  ck_assert_double_eq_tol (-ex.my / pd, (1 + e_n) / 2, 1e-10);
  /* enskog: the contact density must be P_yy / |M_y| times wall.c's */
  double need = pe / -ex.my, kinetic = (1 + (1 + e_n) * G) / ((1 + e_n) * G);
  ck_assert_double_eq_tol (need, kinetic, 1e-10);
  ck_assert_double_gt (need, 1.4);   /* 1.42 at nu = 0.45 */
}
END_TEST

/* WALL_CONTACT_BALANCE: the closed forms at the contact density
 * 2 p / ((1 + e_n) T) of the row's pressure p.  The Monte Carlo at that
 * density must be wall.c's M_x and D (first order, as above), and its
 * normal push the pressure: normal momentum balance holds by
 * construction, for both rows. */
START_TEST (balance_pushes_with_the_pressure)
{
  const double sigma = 2.0, theta = M_PI / 6, U = 5.0, T = 6.0, e_n = 0.99,
    nu = 0.45, v = 0.8;
  const constitutive_type *laws[2] = { &constitutive_enskog, &constitutive_dense };
  for (int k = 0; k < 2; k++)
    {
      hydro_model m = { .sigma = sigma, .mass = 1.0, .e_n = e_n, .law = laws[k],
                        .contact = WALL_CONTACT_BALANCE };
      hydro_model_roughness (&m, 1.0, 0.0, 0.4);
      double rho = nu / hydro_nu_per_rho (&m), mx, d;
      constitutive_coeffs c;
      hydro_coeffs (&m, rho, T, &c);
      double p = creal (c.pressure.v), nc = 2 * p / ((1 + e_n) * T);
      closed_form (&m, theta, U, v, rho, T, &mx, &d);
      wall_supply mc = monte_carlo (e_n, sigma, theta, U, v, T, nc, 41 + k);
      wall_supply ex = quadrature (e_n, sigma, theta, v, T, nc);
      ck_assert_double_le (fabs (mc.mx - ex.mx), PULLS * mc.mx_err);
      ck_assert_double_le (fabs (mx / ex.mx - 1), v * v / T / 8);
      ck_assert_double_le (fabs (d / ex.d - 1), 0.5 * (1 - e_n) + v * v / T);
      wall_supply still = quadrature (e_n, sigma, theta, 0.0, T, nc);
      ck_assert_double_eq_tol (-still.my / p, 1.0, 1e-10);
    }
}
END_TEST

static Suite *
wall_suite (void)
{
  Suite *s = suite_create ("wall");
  TCase *tc = tcase_create ("core");
  tcase_set_timeout (tc, 120);
  tcase_add_test (tc, closed_form_is_the_rule_averaged);
  tcase_add_test (tc, contact_density_and_the_pressure);
  tcase_add_test (tc, balance_pushes_with_the_pressure);
  suite_add_tcase (s, tc);
  return s;
}

int
main (void)
{
  return check_run (wall_suite ());
}
