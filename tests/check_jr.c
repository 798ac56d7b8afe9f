/* couette: the Jenkins-Richman steady state (src/kinetic/jr.c) against the
 * equations it must satisfy -- the lambda equation, the bulk energy balance,
 * constant normal and shear stress, the particle number -- and its limits:
 * e_n -> 1 (lambda -> 0), dilute and dense gases, flat walls.  */
#include <config.h>
#include <check.h>
#include "check_main.h"
#include <float.h>
#include <math.h>
#include <string.h>
#include <gsl/gsl_integration.h>

#include "kinetic/jr.h"
#include "status.h"

/* The paper's cell: sigma = 2 (r = 1), L = Ly - 1.5 r = 38.5, touching wall
 * disks (theta = pi/6), U = 5. */
static jr_params
paper (double e_n, double nu)
{
  jr_params p = { 2.0, 1.0, 38.5, M_PI / 6, e_n, nu, 5.0, NULL, 1.0, 0.0, 0.4,
                  WALL_CONTACT_PAPER };
  return p;
}

static jr_workspace *
ws (void)
{
  couette_status st;
  jr_workspace *w = jr_alloc (32, &st);
  ck_assert_ptr_nonnull (w);
  return w;
}

static const double en_list[] = { 0.8, 0.9, 0.95, 0.997, 0.999, 0.999999 };
#define N_EN (sizeof en_list / sizeof en_list[0])

/* The paper's cell at e_n = en_list[I] and mean nu = 0.486, solved into
 * *P and *S; the workspace is the caller's to free. */
static jr_workspace *
paper_solved (size_t i, jr_params *p, jr_solution *s)
{
  couette_status st;
  jr_workspace *w = ws ();
  *p = paper (en_list[i], 0.486);
  ck_assert_int_eq (jr_solve (w, p, s, &st), 0);
  return w;
}

START_TEST (lambda_equation)
{
  /* (lambda/2) tanh(lambda/2) = (1-e) L K / (2 sqrt2 sigma): a root found
     to 4 eps relative; the residual is then a few eps of the right side. */
  jr_params p;
  jr_solution s;
  jr_workspace *w = paper_solved (_i, &p, &s);
  double rhs, lhs;
  rhs = (1 - p.e_n) * p.width * jr_geometry_factor (p.theta)
        / (2 * M_SQRT2 * p.sigma);
  lhs = 0.5 * s.lambda * tanh (0.5 * s.lambda);
  ck_assert_double_le (fabs (lhs - rhs), 1e-14 * rhs);
  jr_free (w);
}
END_TEST

START_TEST (bulk_balance)
{
  /* (S/N)^2 = (2 (1-e) - (lambda sigma/L)^2) / pi makes w'' = (lambda/L)^2 w
     an exact bulk solution: closed-form arithmetic, so 1e-13. */
  jr_params p;
  jr_solution s;
  jr_workspace *w = paper_solved (_i, &p, &s);
  double lhs, rhs;
  lhs = M_PI * s.s_over_n * s.s_over_n;
  rhs = 2 * (1 - p.e_n) - pow (s.lambda * p.sigma / p.width, 2);
  ck_assert_double_le (fabs (lhs - rhs), 1e-13 * rhs);
  jr_free (w);
}
END_TEST

START_TEST (stresses_constant)
{
  /* N = 2 rho nu g0 T and S = (kappa/2) du/dy at several y equal the
     solution's N and S; nu(y) comes from a root solve to 4 eps, so 1e-13. */
  jr_params p;
  jr_solution s;
  jr_workspace *w = paper_solved (_i, &p, &s);
  couette_status st;
  const double ys[] = { 0, 3.3, -10, 19.25, -19.25 };
  size_t i;
  for (i = 0; i < 5; i++)
    {
      jr_fields f;
      double G, n, kappa;
      ck_assert_int_eq (jr_fields_at (w, &s, ys[i], &f, &st), 0);
      G = f.nu * jr_g0 (f.nu);
      n = 2 * f.rho * G * f.T;
      kappa = 2 * f.rho * p.sigma * G * sqrt (f.T) / sqrt (M_PI);
      ck_assert_double_le (fabs (n - s.normal_stress), 1e-13 * n);
      ck_assert_double_le (fabs (0.5 * kappa * f.du - s.shear_stress),
                           1e-13 * s.shear_stress);
      ck_assert_double_le (fabs (f.rho - 4 * p.mass * f.nu
                                 / (M_PI * p.sigma * p.sigma)), 1e-15 * f.rho);
    }
  jr_free (w);
}
END_TEST

static double
nu_of_y (double y, void *params)
{
  void **pp = params;
  couette_status st;
  jr_fields f;
  jr_fields_at (pp[0], pp[1], y, &f, &st);
  return f.nu;
}

START_TEST (particle_number)
{
  /* The mean of nu over the width is the target: checked with an
     independent adaptive quadrature (QAG, 1e-12 requested) over the whole
     channel, so the tolerance is 1e-11. */
  jr_params p;
  jr_solution s;
  jr_workspace *w = paper_solved (_i, &p, &s);
  gsl_integration_workspace *q = gsl_integration_workspace_alloc (200);
  void *pp[2];
  gsl_function f = { nu_of_y, pp };
  double integral, err;
  pp[0] = w;
  pp[1] = &s;
  ck_assert_int_eq (gsl_integration_qag (&f, -0.5 * p.width, 0.5 * p.width,
                                         0, 1e-12, 200, GSL_INTEG_GAUSS41, q,
                                         &integral, &err), 0);
  ck_assert_double_le (fabs (integral / p.width - 0.486), 1e-11);
  ck_assert_double_le (fabs (s.mean_nu - 0.486), 4 * DBL_EPSILON);
  gsl_integration_workspace_free (q);
  jr_free (w);
}
END_TEST

START_TEST (wall_conditions)
{
  /* Slip from the leading-order tangential condition, exactly:
     S/N (1 - (4 sqrt2/3) sin^2) = sqrt(2/pi) (theta/sin - cos) v / w_wall;
     the normal condition with chi = 2 nu g0 is off by -(1 - e_n)/2 exactly;
     u(L/2) = U - v. */
  jr_params p;
  jr_solution s;
  jr_workspace *w = paper_solved (_i, &p, &s);
  couette_status st;
  jr_fields f;
  double sn = sin (p.theta), lhs, rhs;
  ck_assert_int_eq (jr_fields_at (w, &s, 0.5 * p.width, &f, &st), 0);
  lhs = s.s_over_n * (1 - 4 * M_SQRT2 / 3 * sn * sn);
  rhs = sqrt (2 / M_PI) * jr_wall_bracket (p.theta) * s.slip / sqrt (f.T);
  ck_assert_double_le (fabs (lhs - rhs), 1e-13 * rhs);
  ck_assert_double_le (fabs (f.u - (p.wall_u - s.slip)), 1e-13 * p.wall_u);
  ck_assert_double_le (fabs (s.resid_normal + 0.5 * (1 - p.e_n)), 1e-14);
  ck_assert_double_le (fabs (s.resid_tangential + 0.5 * (1 - p.e_n)), 1e-13);
  jr_free (w);
}
END_TEST

START_TEST (energy_residual_order)
{
  /* Near e_n = 1 lambda is small and the energy condition fails only at
     O(sigma/L): doubling L halves the residual.  Measured ratios are
     0.488, 0.502, 0.518 for L/sigma = 19 .. 154 at e_n = 0.999; 0.45 .. 0.55
     allows that drift and fails for O(1) (ratio 1) or O(eps^2) (0.25). */
  jr_workspace *w = ws ();
  couette_status st;
  double L, prev = 0;
  for (L = 38.5; L <= 308; L *= 2)
    {
      jr_params p = paper (0.999, 0.486);
      jr_solution s;
      p.width = L;
      ck_assert_int_eq (jr_solve (w, &p, &s, &st), 0);
      ck_assert_double_lt (s.resid_energy, 0);
      if (prev != 0)
        {
          ck_assert_double_ge (s.resid_energy / prev, 0.45);
          ck_assert_double_le (s.resid_energy / prev, 0.55);
        }
      prev = s.resid_energy;
    }
  jr_free (w);
}
END_TEST

START_TEST (elastic_limit)
{
  /* e_n -> 1: x = lambda/2 solves x tanh x = R, R = (1-e) R1, whose series
     is x = sqrt(R) (1 + R/6 - 11 R^2/360); at R ~ 1e-9 the R^2 term is
     below round-off, so lambda must match to 1e-15 relative.  The scaled
     quantities (lambda/sqrt(1-e), T (1-e)) tend to finite limits. */
  jr_workspace *w = ws ();
  couette_status st;
  const double qs[] = { 1e-10, 1e-12, 1e-14 };
  double r1 = 38.5 * jr_geometry_factor (M_PI / 6) / (2 * M_SQRT2 * 2.0),
         tq_prev = 0;
  size_t i;
  for (i = 0; i < 3; i++)
    {
      jr_params p = paper (1 - qs[i], 0.486);
      jr_solution s;
      double q = 1 - p.e_n, r = q * r1,
             x = sqrt (r) * (1 + r / 6 - 11 * r * r / 360), tq;
      ck_assert_int_eq (jr_solve (w, &p, &s, &st), 0);
      ck_assert_double_le (fabs (0.5 * s.lambda - x), 2e-15 * x);
      ck_assert_double_le (fabs (s.lambda_scaled - 2 * sqrt (r1)),
                           1e-9 * s.lambda_scaled);
      tq = s.amplitude * s.amplitude * q;
      ck_assert (isfinite (tq) && tq > 0);
      if (tq_prev > 0)   /* T (1 - e) converges like 1 + O(1 - e) */
        ck_assert_double_le (fabs (tq / tq_prev - 1), 1e-8);
      tq_prev = tq;
    }
  jr_free (w);
}
END_TEST

START_TEST (invalid_inputs)
{
  /* Each bad input is refused with EINVAL and a message, not a NaN. */
  jr_workspace *w = ws ();
  couette_status st;
  jr_solution s;
  jr_params p;
  p = paper (1.0, 0.486);
  ck_assert_int_eq (jr_solve (w, &p, &s, &st), COUETTE_EINVAL);
  ck_assert_ptr_nonnull (strstr (st.msg, "elastic"));
  p = paper (0.9, 0.0);
  ck_assert_int_eq (jr_solve (w, &p, &s, &st), COUETTE_EINVAL);
  p = paper (0.9, 0.95);
  ck_assert_int_eq (jr_solve (w, &p, &s, &st), COUETTE_EINVAL);
  p = paper (0.9, 0.486);
  p.theta = 0;
  ck_assert_int_eq (jr_solve (w, &p, &s, &st), COUETTE_EINVAL);
  p.theta = 1.2;      /* K(theta) < 0 */
  ck_assert_int_eq (jr_solve (w, &p, &s, &st), COUETTE_EINVAL);
  p = paper (0.9, 0.486);
  p.wall_u = 0;
  ck_assert_int_eq (jr_solve (w, &p, &s, &st), COUETTE_EINVAL);
  /* a huge L/sigma: lambda ~ 660, cosh(lambda/2)^2 would overflow */
  p = paper (0.99, 0.1);
  p.width = 1e5;
  ck_assert_int_eq (jr_solve (w, &p, &s, &st), COUETTE_ENUMERIC);
  ck_assert_ptr_nonnull (strstr (st.msg, "overflows"));
  jr_free (w);
}
END_TEST

START_TEST (density_extremes)
{
  /* Dilute: nu ~ 1e-6 stays finite and holds the mean to round-off.
     Dense: at e_n = 0.999 the profile is nearly flat and 0.88 is allowed;
     at e_n = 0.9 the same mean would put nu > 0.9069 at the centre: a clear
     error, not a density beyond close packing. */
  jr_workspace *w = ws ();
  couette_status st;
  jr_solution s;
  jr_params p = paper (0.9, 1e-6);
  ck_assert_int_eq (jr_solve (w, &p, &s, &st), 0);
  ck_assert_double_le (fabs (s.mean_nu - 1e-6), 1e-6 * 8 * DBL_EPSILON);
  ck_assert_double_gt (s.nu_center, s.nu_wall);
  p = paper (0.999, 0.88);
  ck_assert_int_eq (jr_solve (w, &p, &s, &st), 0);
  ck_assert_double_lt (s.nu_center, JR_CLOSE_PACKING);
  ck_assert_double_le (fabs (s.mean_nu - 0.88), 8 * DBL_EPSILON);
  p = paper (0.9, 0.88);
  ck_assert_int_eq (jr_solve (w, &p, &s, &st), COUETTE_EINVAL);
  ck_assert_ptr_nonnull (strstr (st.msg, "close packing"));
  jr_free (w);
}
END_TEST

START_TEST (nu_inversion)
{
  /* nu^2 g0(nu) = c inverted to round-off from nu = 1e-8 to 0.99. */
  jr_workspace *w = ws ();
  couette_status st;
  const double nus[] = { 1e-8, 0.01, 0.3, 0.7, 0.9, 0.99 };
  size_t i;
  for (i = 0; i < 6; i++)
    {
      double nu;
      ck_assert_int_eq (jr_nu_from_pressure (w, nus[i] * nus[i]
                                             * jr_g0 (nus[i]), &nu, &st), 0);
      ck_assert_double_le (fabs (nu - nus[i]), 4 * DBL_EPSILON * nus[i]);
    }
  jr_free (w);
}
END_TEST

START_TEST (flat_wall)
{
  /* theta -> 0: theta/sin - cos = 2 theta^2/3 - theta^4/45 + ...; the
     series branch agrees with long double arithmetic on both sides of the
     switch (theta = 0.25).  A nearly flat wall at
     e_n = 0.9 gives lambda sigma/L beyond the theory: a clear error. */
  jr_workspace *w = ws ();
  couette_status st;
  jr_solution s;
  jr_params p;
  const double th[] = { 1e-6, 1e-3, 0.1, 0.2499, 0.2501 };
  size_t i;
  for (i = 0; i < 5; i++)
    {
      /* long double loses log10(1/theta^2) of its 19 digits to the
         cancellation: fine from theta = 1e-3 (13 left); below, the
         Taylor polynomial is exact to theta^6 ~ 1e-36 */
      long double t = th[i],
                  ref = t < 1e-4 ? 2 * t * t / 3 - t * t * t * t / 45
                                 : t / sinl (t) - cosl (t);
      ck_assert_double_le (fabs (jr_wall_bracket (th[i]) - (double) ref),
                           (th[i] < 0.01 ? 1e-12 : 1e-14) * (double) ref);
    }
  /* the leading-order state needs (lambda sigma/L)^2 < 2 (1 - e): for
     small lambda K(theta) < sqrt2 L/sigma, K(0.05) = 600 asks for
     L/sigma > 424 */
  p = paper (0.999999, 0.486);
  p.theta = 0.05;
  p.width = 1000;
  ck_assert_int_eq (jr_solve (w, &p, &s, &st), 0);
  ck_assert (isfinite (s.lambda) && s.slip > 0 && s.slip < p.wall_u);
  p = paper (0.9, 0.486);
  p.theta = 1e-3;
  ck_assert_int_eq (jr_solve (w, &p, &s, &st), COUETTE_ENUMERIC);
  jr_free (w);
}
END_TEST

int
main (void)
{
  Suite *su = suite_create ("jr");
  TCase *tc = tcase_create ("jr");
  tcase_add_loop_test (tc, lambda_equation, 0, N_EN);
  tcase_add_loop_test (tc, bulk_balance, 0, N_EN);
  tcase_add_loop_test (tc, stresses_constant, 0, N_EN);
  tcase_add_loop_test (tc, particle_number, 0, N_EN);
  tcase_add_loop_test (tc, wall_conditions, 0, N_EN);
  tcase_add_test (tc, energy_residual_order);
  tcase_add_test (tc, elastic_limit);
  tcase_add_test (tc, invalid_inputs);
  tcase_add_test (tc, density_extremes);
  tcase_add_test (tc, nu_inversion);
  tcase_add_test (tc, flat_wall);
  suite_add_tcase (su, tc);
  return check_run (su);
}
