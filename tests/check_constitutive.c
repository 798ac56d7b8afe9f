/* couette: the constitutive rows (src/kinetic/constitutive.c) against their
 * textbook forms -- Gass's Enskog coefficients of elastic hard disks at
 * e_n = 1, whose collisional parts are the dense row -- and their analytic
 * partial derivatives against complex-step derivatives; the lookup of a row
 * by name.  */
#include <config.h>
#include <check.h>
#include "check_main.h"
#include <float.h>
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "kinetic/constitutive.h"
#include "status.h"

#define SIGMA 2.0
#define MASS 1.0

static double
g0 (double nu)
{
  return (16 - 7 * nu) / (16 * (1 - nu) * (1 - nu));
}

/* relative difference, for comparing a coefficient with its reference */
static double
rel (double complex a, double complex b)
{
  return cabs (a - b) / cabs (b);
}

static const double nu_list[] = { 0.01, 0.1, 0.3, 0.486, 0.7, 0.85 };
#define N_NU (sizeof nu_list / sizeof nu_list[0])
static const double T_list[] = { 0.01, 1.0, 37.0 };
#define N_T (sizeof T_list / sizeof T_list[0])

START_TEST (enskog_elastic_is_gass)
{
  /* At e_n = 1 the Garzo-Dufty row reduces to Gass's hard-disk values:
     p = rho T (1 + 2 nu g0), eta / eta0 = 1/g0 + 2 nu + (1 + 8/pi) nu^2 g0,
     lambda / lambda0 = 1/g0 + 3 nu + (9/4 + 4/pi) nu^2 g0, lambda0 = 4 eta0,
     zeta = (16/pi) nu^2 g0 eta0, gamma = 0.  The row evaluates a different
     but algebraically equal rational expression (products of [1 + a G]
     over nu_eta); both sides are sums of positive terms, so they agree to
     a few eps; asserted 1e-14 (45 eps). */
  double nu = nu_list[_i];
  size_t it;
  for (it = 0; it < N_T; it++)
    {
      double T = T_list[it], vartheta = M_PI * SIGMA * SIGMA / (4 * MASS),
             rho = nu / vartheta, g = g0 (nu),
             eta0 = MASS / (2 * SIGMA) * sqrt (T / M_PI);
      constitutive_coeffs c;
      constitutive_enskog.coeffs (&(constitutive_gas) { SIGMA, MASS, 1.0, NULL }, nu, T, &c);
      ck_assert_double_le (rel (c.pressure.v, rho * T * (1 + 2 * nu * g)),
                           1e-14);
      ck_assert_double_le (rel (c.shear_viscosity.v,
                                eta0 * (1 / g + 2 * nu
                                        + (1 + 8 / M_PI) * nu * nu * g)),
                           1e-14);
      ck_assert_double_le (rel (c.conductivity.v,
                                4 * eta0 * (1 / g + 3 * nu
                                            + (2.25 + 4 / M_PI) * nu * nu
                                              * g)),
                           1e-14);
      ck_assert_double_le (rel (c.bulk_viscosity.v,
                                16 / M_PI * nu * nu * g * eta0), 1e-14);
      /* the dissipation is (1 - e_n^2) times the rest: exactly zero */
      ck_assert (c.dissipation.v == 0 && c.dissipation.v_nu == 0
                 && c.dissipation.v_T == 0);
    }
}
END_TEST

START_TEST (dense_is_collisional_part)
{
  /* The header's claim: the collisional parts of Gass's coefficients (the
     terms of highest order in nu at fixed G, i.e. what survives when the
     kinetic transfer is dropped) are the dense row:
       eta_coll = (8/pi) nu^2 g0 eta0, lambda_coll = 4 (4/pi) nu^2 g0 eta0,
       zeta = (16/pi) nu^2 g0 eta0, p_coll = 2 rho G T,
     and the dense row's dissipation 8 (1 - e_n) rho G T^1.5 / (sigma
     sqrt pi) is the first-order part of the enskog row's
     4 (1 - e_n^2) rho G T^1.5 / (sigma sqrt pi): the ratio is exactly
     (1 + e_n) / 2.  Closed forms evaluated two ways, compared where no
     term cancels (p_dense + rho T against p_enskog: subtracting rho T
     loses 1 / (2 G) ~ 50 at nu = 0.01, measured 1.7e-14): 1e-14. */
  double nu = nu_list[_i];
  size_t it;
  for (it = 0; it < N_T; it++)
    {
      double T = T_list[it], vartheta = M_PI * SIGMA * SIGMA / (4 * MASS),
             rho = nu / vartheta, g = g0 (nu),
             eta0 = MASS / (2 * SIGMA) * sqrt (T / M_PI), e = 0.9;
      constitutive_coeffs d, k;
      constitutive_dense.coeffs (&(constitutive_gas) { SIGMA, MASS, 1.0, NULL }, nu, T, &d);
      constitutive_enskog.coeffs (&(constitutive_gas) { SIGMA, MASS, 1.0, NULL }, nu, T, &k);
      ck_assert_double_le (rel (d.pressure.v, 2 * rho * nu * g * T), 1e-14);
      ck_assert_double_le (rel (d.pressure.v + rho * T, k.pressure.v),
                           1e-14);
      ck_assert_double_le (rel (d.shear_viscosity.v,
                                8 / M_PI * nu * nu * g * eta0), 1e-14);
      ck_assert_double_le (rel (d.conductivity.v,
                                4 * (4 / M_PI) * nu * nu * g * eta0), 1e-14);
      ck_assert_double_le (rel (d.bulk_viscosity.v, k.bulk_viscosity.v),
                           1e-14);
      ck_assert (d.dissipation.v == 0);
      constitutive_dense.coeffs (&(constitutive_gas) { SIGMA, MASS, e, NULL }, nu, T, &d);
      constitutive_enskog.coeffs (&(constitutive_gas) { SIGMA, MASS, e, NULL }, nu, T, &k);
      ck_assert_double_le (rel (k.dissipation.v,
                                d.dissipation.v * (1 + e) / 2), 1e-14);
    }
}
END_TEST

/* analytic partials against complex steps: v(x + i h) = v + i h v' + O(h^2)
   with no subtraction, so Im v(x + i h) / h is v' to round-off for
   h = 1e-30 x (h^2 terms are 1e-60 relative).  The analytic partials are
   products of a handful of factors: a few eps.  Measured worst 5.2e-16
   relative (to the largest of |v_nu| nu, |v_T| T, |v| so that a partial
   that nearly vanishes is compared on the scale it is built from);
   asserted 1e-13. */
static void
check_partials (const constitutive_value *a, const constitutive_value *pn,
                const constitutive_value *pt, double nu, double T, double hn,
                double ht, const char *what, double *worst)
{
  double scale = fmax (cabs (a->v), fmax (cabs (a->v_nu) * nu,
                                         cabs (a->v_T) * T)),
         dn = cimag (pn->v) / hn, dt = cimag (pt->v) / ht,
         en = fabs (dn - creal (a->v_nu)) * nu / scale,
         et = fabs (dt - creal (a->v_T)) * T / scale;
  if (scale == 0)
    return;
  *worst = fmax (*worst, fmax (en, et));
  ck_assert_msg (en <= 1e-13 && et <= 1e-13,
                 "%s at nu = %g, T = %g: v_nu %.17g vs %.17g, v_T %.17g vs "
                 "%.17g", what, nu, T, creal (a->v_nu), dn, creal (a->v_T),
                 dt);
  /* on the real axis the partials are real */
  ck_assert (cimag (a->v_nu) == 0 && cimag (a->v_T) == 0);
}

START_TEST (partials_complex_step)
{
  const constitutive_type *law = constitutive_types[_i];
  const double en[] = { 1.0, 0.99, 0.9, 0.7, 0.3 };
  double worst = 0;
  size_t ie, in, it;
  for (ie = 0; ie < 5; ie++)
    for (in = 0; in < N_NU; in++)
      for (it = 0; it < N_T; it++)
        {
          double nu = nu_list[in], T = T_list[it], hn = 1e-30 * nu,
                 ht = 1e-30 * T;
          constitutive_coeffs a, pn, pt;
          /* the paper's rough disks, for the rows that read them */
          rough_averages r;
          ck_assert_int_eq (rough_average (en[ie], -0.3, 0.2, 0.4, &r), 0);
          constitutive_gas gas = { SIGMA, MASS, en[ie], &r };
          law->coeffs (&gas, nu, T, &a);
          law->coeffs (&gas, nu + I * hn, T, &pn);
          law->coeffs (&gas, nu, T + I * ht, &pt);
          check_partials (&a.pressure, &pn.pressure, &pt.pressure, nu, T,
                          hn, ht, "pressure", &worst);
          check_partials (&a.shear_viscosity, &pn.shear_viscosity,
                          &pt.shear_viscosity, nu, T, hn, ht, "eta", &worst);
          check_partials (&a.bulk_viscosity, &pn.bulk_viscosity,
                          &pt.bulk_viscosity, nu, T, hn, ht, "zeta", &worst);
          check_partials (&a.conductivity, &pn.conductivity, &pt.conductivity,
                          nu, T, hn, ht, "lambda", &worst);
          check_partials (&a.dissipation, &pn.dissipation, &pt.dissipation,
                          nu, T, hn, ht, "gamma", &worst);
        }
  if (getenv ("COUETTE_TEST_VERBOSE"))
    printf ("%s: worst partial %.3g\n", law->name, worst);
}
END_TEST

/* The rough row is the enskog row where the tangential impulse is zero
 * (e_t = 1, or mu = 0; the same bits), and for the paper's rough disks
 * differs from it only where it says: the same pressure, conductivity
 * and bulk viscosity; the dissipation in the ratio of the energy losses
 * loss / (1 - e_n^2); the shear viscosity by the tangential
 * transfer's (4 / pi) eta_t nu G eta0 sqrt T.  Round-off: 1e-13. */
START_TEST (rough_row_against_enskog)
{
  double nu = nu_list[_i], T = 2.5, e = 0.95, eta0 = MASS / (2 * SIGMA * sqrt (M_PI));
  constitutive_coeffs k, r;
  rough_averages none, paper;
  ck_assert_int_eq (rough_average (e, 1.0, 0.2, 0.4, &none), 0);
  ck_assert_int_eq (rough_average (e, -0.3, 0.2, 0.4, &paper), 0);
  constitutive_enskog.coeffs (&(constitutive_gas) { SIGMA, MASS, e, NULL }, nu, T, &k);
  constitutive_rough.coeffs (&(constitutive_gas) { SIGMA, MASS, e, &none }, nu, T, &r);
  ck_assert (memcmp (&k, &r, sizeof k) == 0);
  constitutive_rough.coeffs (&(constitutive_gas) { SIGMA, MASS, e, &paper }, nu, T, &r);
  ck_assert_double_le (rel (r.pressure.v, k.pressure.v), 1e-13);
  ck_assert_double_le (rel (r.conductivity.v, k.conductivity.v), 1e-13);
  ck_assert_double_le (rel (r.bulk_viscosity.v, k.bulk_viscosity.v), 1e-13);
  double loss = paper.loss / (1 - e * e);
  ck_assert (loss > 2);         /* the tangential impulses' share is large */
  ck_assert_double_le (rel (r.dissipation.v, loss * k.dissipation.v), 1e-13);
  double added = eta0 * 4 / M_PI * paper.eta_t * nu * nu * g0 (nu) * sqrt (T);
  ck_assert_double_le (rel (r.shear_viscosity.v, k.shear_viscosity.v + added), 1e-13);
  /* averages at another e_n are recomputed, not used stale */
  constitutive_coeffs again;
  rough_averages at;
  ck_assert_int_eq (rough_average (0.7, -0.3, 0.2, 0.4, &at), 0);
  constitutive_rough.coeffs (&(constitutive_gas) { SIGMA, MASS, e, &at }, nu, T, &again);
  ck_assert (memcmp (&r, &again, sizeof r) == 0);
}
END_TEST

START_TEST (find_and_names)
{
  couette_status st;
  const char *names = constitutive_names ();
  char expect[256] = "";
  size_t i;
  for (i = 0; constitutive_types[i]; i++)
    {
      couette_status_clear (&st);
      ck_assert_ptr_eq (constitutive_find (constitutive_types[i]->name, &st),
                        constitutive_types[i]);
      ck_assert_int_eq (st.code, 0);
      ck_assert (constitutive_types[i]->summary
                 && *constitutive_types[i]->summary);
      if (i)
        strcat (expect, ", ");
      strcat (expect, constitutive_types[i]->name);
    }
  ck_assert_uint_eq (i, 3);
  ck_assert_ptr_eq (constitutive_types[0], &constitutive_dense);
  ck_assert_ptr_eq (constitutive_find ("dense", &st), &constitutive_dense);
  ck_assert_ptr_eq (constitutive_find ("enskog", &st), &constitutive_enskog);
  ck_assert_ptr_eq (constitutive_find ("rough", &st), &constitutive_rough);
  /* every row, in table order */
  ck_assert_str_eq (names, expect);
  couette_status_clear (&st);
  ck_assert_ptr_null (constitutive_find ("Enskog", &st));
  ck_assert_int_eq (st.code, COUETTE_EINVAL);
  ck_assert_ptr_nonnull (strstr (st.msg, "'Enskog'"));
  ck_assert_ptr_nonnull (strstr (st.msg, names));
  ck_assert_ptr_null (constitutive_find ("", &st));
  ck_assert_int_eq (st.code, COUETTE_EINVAL);
}
END_TEST

int
main (void)
{
  Suite *su = suite_create ("constitutive");
  TCase *tc = tcase_create ("constitutive");
  tcase_add_loop_test (tc, enskog_elastic_is_gass, 0, N_NU);
  tcase_add_loop_test (tc, dense_is_collisional_part, 0, N_NU);
  tcase_add_loop_test (tc, partials_complex_step, 0, 3);
  tcase_add_loop_test (tc, rough_row_against_enskog, 0, N_NU);
  tcase_add_test (tc, find_and_names);
  suite_add_tcase (su, tc);
  return check_run (su);
}
