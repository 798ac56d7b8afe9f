/* couette: the local stability matrix.  The complex-step linearisation of
 * the hydrodynamic right-hand side (src/kinetic/hydro.c) against the
 * appendix matrix as corrected (doc/errata.md), element by element; the
 * base state as an exact bulk steady state; the eigenvalue order; limits
 * k -> 0 and large k. */
#include <config.h>
#include <check.h>
#include "check_main.h"
#include <float.h>
#include <math.h>

#include "kinetic/eigen.h"
#include "kinetic/scan.h"
#include "kinetic/stability.h"
#include "status.h"

static scan_base
base_at (double e_n, double y)
{
  jr_params p = { 2.0, 1.0, 38.5, M_PI / 6, e_n, 0.486, 5.0, NULL, 1.0, 0.0, 0.4,
                  WALL_CONTACT_PAPER };
  couette_status st;
  jr_workspace *w = jr_alloc (32, &st);
  scan_base b;
  ck_assert_ptr_nonnull (w);
  ck_assert_int_eq (scan_base_init (w, &p, y, &b, &st), 0);
  jr_free (w);
  return b;
}

static const double en_list[] = { 0.9, 0.95, 0.997, 0.999 };
static const double y_list[] = { 0.0, 5.0, -12.0, 17.3 };
/* wave vectors (inverse length): oblique, the system's 2 pi/L along x,
   pure k_y, large */
static const double k_list[][2] = { { 0.3, -0.7 }, { 0.16319961836830094, 0 },
                                    { 0, 1.1 }, { 2.5, 2.5 }, { 1e-4, 3e-4 } };

START_TEST (base_is_steady)
{
  /* The JR bulk profile solves the bulk equations exactly: dq/dt at the
     frozen base vanishes to round-off of its largest terms (the
     dissipation gamma/rho ~ 8 (1-e) G T^1.5 / (sigma sqrt pi)). */
  scan_base b = base_at (en_list[_i / 4], y_list[_i % 4]);
  double complex r[STABILITY_N];
  double G = b.base.nu * jr_g0 (b.base.nu),
         scale = 8 * (1 - b.model.e_n) * G * pow (b.base.T, 1.5)
                 / (b.model.sigma * sqrt (M_PI));
  int j;
  stability_base_rhs (&b.model, &b.base, r);
  for (j = 0; j < STABILITY_N; j++)
    ck_assert_double_le (cabs (r[j]), 1e-13 * scale);
}
END_TEST

START_TEST (appendix_agrees)
{
  /* Element by element to 1e-10 relative, at y = 0 and off centre.  One
     exception, justified: at y = 0, A41 is a sum of terms that cancel
     exactly on the base state (the density derivative of the energy
     balance), so both sides are round-off there; it is compared to 1e-10
     of its largest term, the dissipation derivative. */
  int ie = _i / 4, iy = _i % 4;
  scan_base b = base_at (en_list[ie], y_list[iy]);
  size_t ik, e;
  for (ik = 0; ik < sizeof k_list / sizeof k_list[0]; ik++)
    {
      double complex num[16], app[16];
      double G = b.base.nu * jr_g0 (b.base.nu),
             dG = creal (hydro_dG (b.base.nu)),
             term41 = 8 * (1 - b.model.e_n) / (b.model.sigma * sqrt (M_PI))
                      * pow (b.base.T, 1.5)
                      * (G / b.base.rho + dG * hydro_nu_per_rho (&b.model));
      stability_matrix (&b.model, &b.base, k_list[ik][0], k_list[ik][1], num);
      stability_matrix_appendix (&b.model, &b.base, k_list[ik][0],
                                 k_list[ik][1], app);
      for (e = 0; e < 16; e++)
        {
          double ref = cabs (num[e]);
          if (e == 12)
            ref = fmax (ref, term41);
          ck_assert_msg (cabs (num[e] - app[e]) <= 1e-10 * ref
                         || (num[e] == 0 && app[e] == 0),
                         "A%zu%zu at e_n = %g, y = %g, k = (%g, %g): "
                         "numerical %.15g%+.15gi, appendix %.15g%+.15gi",
                         e / 4 + 1, e % 4 + 1, en_list[ie], y_list[iy],
                         k_list[ik][0], k_list[ik][1], creal (num[e]),
                         cimag (num[e]), creal (app[e]), cimag (app[e]));
        }
    }
}
END_TEST

START_TEST (complex_step_matches_differences)
{
  /* The complex-step machinery against plain central differences of the
     real right-hand side, column by column: Re A = -J d_re,
     Im A = -J d_im.  Central differences with a step of 1e-5 of each
     field's size carry O(h^2) truncation and O(eps/h) round-off, ~1e-9
     relative; 1e-6 of the column's size is a safe bound. */
  scan_base b = base_at (0.95, 7.0);
  const double kx = 0.3, ky = -0.2;
  double complex a[16], fp[4], fm[4];
  hydro_jet base, jet;
  int col, row, part;
  stability_matrix (&b.model, &b.base, kx, ky, a);
  stability_base_jet (&b.base, &base);
  for (col = 0; col < 4; col++)
    {
      double size = fmax (cabs (base.q[col]), 1.0), h = 1e-5 * size,
             colmax = 0;
      for (row = 0; row < 4; row++)
        colmax = fmax (colmax, cabs (a[row * 4 + col]));
      for (part = 0; part < 2; part++)
        {
          int sgn;
          for (sgn = -1; sgn <= 1; sgn += 2)
            {
              jet = base;
              if (part == 0)
                {
                  jet.q[col] += sgn * h;
                  jet.qxx[col] += sgn * h * (-kx * kx);
                  jet.qxy[col] += sgn * h * (-kx * ky);
                  jet.qyy[col] += sgn * h * (-ky * ky);
                }
              else
                {
                  jet.qx[col] += sgn * h * kx;
                  jet.qy[col] += sgn * h * ky;
                }
              hydro_rhs (&b.model, &jet, sgn > 0 ? fp : fm);
            }
          for (row = 0; row < 4; row++)
            {
              double fd = -creal (fp[row] - fm[row]) / (2 * h),
                     cs = part == 0 ? creal (a[row * 4 + col])
                                    : cimag (a[row * 4 + col]);
              ck_assert_msg (fabs (fd - cs) <= 1e-6 * colmax,
                             "A%d%d part %d: differences %.12g, complex "
                             "step %.12g", row + 1, col + 1, part, fd, cs);
            }
        }
    }
}
END_TEST

START_TEST (uncorrected_appendix_differs)
{
  /* The corrections matter: A24 as printed (d2u/dy2 in its bracket) and
     A21 as printed are off by far more than round-off away from the
     centre. */
  scan_base b = base_at (0.9, 12.0);
  double complex num[16];
  double c = b.model.sigma / sqrt (M_PI), T = b.base.T, sT = sqrt (T),
         G = b.base.nu * jr_g0 (b.base.nu),
         phi_y = creal (hydro_dG (b.base.nu)) * b.base.dnu, ky = 0.4,
         kx = 0.2;
  double complex bracket = phi_y + G * (b.base.drho / b.base.rho
                                        - b.base.dT / (2 * T) + I * ky),
                 printed = 2 * G * I * kx - c * G * b.base.d2u / (2 * sT)
                           - c * b.base.d2u / (2 * sT) * bracket;
  double complex a21_printed, a21_fixed, app[16];
  double dG = creal (hydro_dG (b.base.nu)), vt = hydro_nu_per_rho (&b.model);
  stability_matrix (&b.model, &b.base, kx, ky, num);
  ck_assert_double_gt (cabs (num[7] - printed), 1e-3 * cabs (num[7]));
  /* A21's first term as printed, 2 T phi i k_x with phi = d(nu g0)/d nu,
     lacks vartheta: swapping it into the corrected matrix breaks the
     agreement by far more than round-off */
  stability_matrix_appendix (&b.model, &b.base, kx, ky, app);
  a21_fixed = 2 * T * dG * vt * I * kx;
  a21_printed = 2 * T * dG * I * kx;
  ck_assert_double_le (cabs (num[4] - app[4]), 1e-10 * cabs (num[4]));
  ck_assert_double_gt (cabs (num[4] - (app[4] - a21_fixed + a21_printed)),
                       1e-3 * cabs (num[4]));
}
END_TEST

START_TEST (eigen_order_and_trace)
{
  /* Sorted by real part; the sum is the trace (zgeev is backward stable:
     1e-12 of the matrix norm). */
  scan_base b = base_at (0.95, 3.0);
  double complex a[16], ev[4], tr = 0, sum = 0;
  double norm = 0;
  couette_status st;
  int i;
  stability_matrix (&b.model, &b.base, 0.2, 0.3, a);
  ck_assert_int_eq (eigen_values (4, a, ev, &st), 0);
  for (i = 0; i < 4; i++)
    {
      tr += a[5 * i];
      sum += ev[i];
      if (i)
        ck_assert_double_le (creal (ev[i - 1]), creal (ev[i]) + 1e-12);
    }
  for (i = 0; i < 16; i++)
    norm = fmax (norm, cabs (a[i]));
  ck_assert_double_le (cabs (tr - sum), 1e-12 * norm);
}
END_TEST

START_TEST (eigen_known)
{
  /* A triangular matrix: its diagonal, in the documented order. */
  double complex a[9] = { 2, 5, 7, 0, -1 + 1 * I, 3, 0, 0, -1 - 1 * I },
                 ev[3];
  couette_status st;
  ck_assert_int_eq (eigen_values (3, a, ev, &st), 0);
  ck_assert_double_le (cabs (ev[0] - (-1 - 1 * I)), 1e-14);
  ck_assert_double_le (cabs (ev[1] - (-1 + 1 * I)), 1e-14);
  ck_assert_double_le (cabs (ev[2] - 2), 1e-14);
  a[0] = NAN;
  ck_assert_int_eq (eigen_values (3, a, ev, &st), COUETTE_ENUMERIC);
}
END_TEST

START_TEST (mirror_wave)
{
  /* A(-k) = conj(A(k)) for a real base state: the real parts of the
     eigenvalues of k and -k agree (round-off of the eigensolver). */
  scan_base b = base_at (0.997, -4.0);
  double complex e1[4], e2[4];
  couette_status st;
  int i;
  ck_assert_int_eq (scan_eigenvalues (&b, 0.3, 0.2, e1, &st), 0);
  ck_assert_int_eq (scan_eigenvalues (&b, -0.3, -0.2, e2, &st), 0);
  for (i = 0; i < 4; i++)
    ck_assert_double_le (fabs (creal (e1[i]) - creal (e2[i])),
                         1e-12 * cabs (e1[3]));
}
END_TEST

START_TEST (scales_with_wall_speed)
{
  /* T ~ U^2, du/dy ~ U: every rate scales with U, so doubling U doubles
     every eigenvalue (1e-11: a JR solve and an eigensolve on each side). */
  jr_params p = { 2.0, 1.0, 38.5, M_PI / 6, 0.95, 0.486, 5.0, NULL, 1.0, 0.0, 0.4,
                  WALL_CONTACT_PAPER };
  couette_status st;
  jr_workspace *w = jr_alloc (32, &st);
  scan_base b1, b2;
  double complex e1[4], e2[4];
  int i;
  ck_assert_int_eq (scan_base_init (w, &p, 2.0, &b1, &st), 0);
  p.wall_u = 10.0;
  ck_assert_int_eq (scan_base_init (w, &p, 2.0, &b2, &st), 0);
  ck_assert_int_eq (scan_eigenvalues (&b1, 0.1, 0.2, e1, &st), 0);
  ck_assert_int_eq (scan_eigenvalues (&b2, 0.1, 0.2, e2, &st), 0);
  for (i = 0; i < 4; i++)
    ck_assert_double_le (cabs (e2[i] - 2 * e1[i]), 1e-11 * cabs (e2[3]));
  jr_free (w);
}
END_TEST

START_TEST (small_and_large_k)
{
  /* k -> 0 at y = 0: the matrix tends to one with eigenvalues 0, 0, 0 and
     A44 = 8 (1-e) c G sqrt(T) / sigma^2 (the temperature relaxes); they
     stay finite and ordered.  Large k (a wavelength of a tenth of a
     diameter): viscous and conductive damping, every real part > 0. */
  scan_base b = base_at (0.95, 0.0);
  double complex ev[4];
  couette_status st;
  double G = b.base.nu * jr_g0 (b.base.nu), s = b.model.sigma,
         a44 = 8 * (1 - b.model.e_n) * s / sqrt (M_PI) * G
               * sqrt (b.base.T) / (s * s);
  int i;
  ck_assert_int_eq (scan_eigenvalues (&b, 1e-12, 1e-12, ev, &st), 0);
  for (i = 0; i < 3; i++)
    ck_assert_double_le (cabs (ev[i]), 1e-6 * a44);
  ck_assert_double_le (fabs (creal (ev[3]) - a44), 1e-6 * a44);
  ck_assert_int_eq (scan_eigenvalues (&b, 20 * M_PI / s, 20 * M_PI / s, ev,
                                      &st), 0);
  for (i = 0; i < 4; i++)
    ck_assert (isfinite (creal (ev[i])) && creal (ev[i]) > 0);
}
END_TEST

START_TEST (upper_zero_is_zero)
{
  /* At the upper zero the least stable real part vanishes (Brent to 1e-13
     in k; the slope there is O(1), so 1e-10 of the eigenvalue scale), and
     just above it the state is stable. */
  scan_base b = base_at (en_list[_i], 0.0);
  couette_status st;
  double k0, a = M_PI / 4;
  double complex ev[4], ev_hi[4];
  ck_assert_int_eq (scan_upper_zero (&b, a, &k0, &st), 0);
  ck_assert_double_gt (k0, 0);
  ck_assert_int_eq (scan_eigenvalues (&b, k0 * cos (a), k0 * sin (a), ev,
                                      &st), 0);
  ck_assert_int_eq (scan_eigenvalues (&b, 1.01 * k0 * cos (a),
                                      1.01 * k0 * sin (a), ev_hi, &st), 0);
  ck_assert_double_le (fabs (creal (ev[0])), 1e-10 * cabs (ev[3]));
  ck_assert_double_gt (creal (ev_hi[0]), 0);
}
END_TEST

int
main (void)
{
  Suite *su = suite_create ("stability");
  TCase *tc = tcase_create ("stability");
  tcase_add_loop_test (tc, base_is_steady, 0, 16);
  tcase_add_loop_test (tc, appendix_agrees, 0, 16);
  tcase_add_test (tc, complex_step_matches_differences);
  tcase_add_test (tc, uncorrected_appendix_differs);
  tcase_add_test (tc, eigen_order_and_trace);
  tcase_add_test (tc, eigen_known);
  tcase_add_test (tc, mirror_wave);
  tcase_add_test (tc, scales_with_wall_speed);
  tcase_add_test (tc, small_and_large_k);
  tcase_add_loop_test (tc, upper_zero_is_zero, 0, 4);
  suite_add_tcase (su, tc);
  return check_run (su);
}
