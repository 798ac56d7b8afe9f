/* couette: global linear stability of the channel (src/kinetic/global.c):
 * convergence of the least stable eigenvalue between N and 2N points, the
 * two-grid filter's verdicts, parity and conjugate symmetry at k_x = 0, the
 * analytic shear modes of a uniform elastic gas between walls at rest
 * (Robin conditions from the JR tangential condition), and the approach
 * of the short-wave global rate to the local analysis.
 * COUETTE_TEST_VERBOSE=1 prints the measured numbers. */
#include <config.h>
#include <check.h>
#include "check_main.h"
#include "kinetic_testlib.h"
#include <float.h>
#include <math.h>
#include <stdio.h>
#include <string.h>
#include <gsl/gsl_errno.h>
#include <gsl/gsl_roots.h>

#include "kinetic/eigen.h"
#include "kinetic/global.h"
#include "kinetic/jr.h"
#include "kinetic/stability.h"
#include "kinetic/steady.h"
#include "status.h"

#define VERBOSE (getenv ("COUETTE_TEST_VERBOSE") != NULL)


/* the steady state of P on N points and its spectrum at KX */
typedef struct
{
  steady_workspace *sw;
  steady_state *s;
  global_workspace *gw;
  global_spectrum sp;
} channel;

static void
channel_solve (channel *c, const steady_problem *p, size_t n, double kx)
{
  couette_status st;
  c->sw = steady_alloc (n, &st);
  c->s = steady_state_alloc (n, &st);
  c->gw = global_alloc (n, &st);
  ck_assert (c->sw && c->s && c->gw);
  ck_assert_msg (steady_find (c->sw, p, c->s, &st) == 0, "%s", st.msg);
  ck_assert_msg (global_solve (c->gw, p, c->s, kx, 0, &c->sp, &st) == 0,
                 "%s", st.msg);
  ck_assert_uint_eq (c->sp.points, n);
}

static void
channel_free (channel *c)
{
  global_spectrum_free (&c->sp);
  global_free (c->gw);
  steady_free (c->sw);
  steady_state_free (c->s);
}

static const double kx_paper[] = { 0.0, 2 * M_PI / 40 };

START_TEST (least_stable_converges)
{
  /* The paper's cell, dense row, e_n = 0.9.  The least stable eigenvalue
     at N = 33 and N = 65 agrees to 1e-8 relative (the demand).
     Measured: k_x = 0: 6.1585580936e-05 vs 6.1585580939e-05 (3.5e-11);
     k_x = 2 pi / 40: 7.2973662070e-02 -+ 4.2698553e-03 i vs
     7.2973662122e-02 (1.1e-9).  Every reported mode passed the two-grid
     filter, so its convergence is <= GLOBAL_MATCH; the discarded modes
     are counted.  The least stable at k_x = 0 is odd (a band at one
     wall) with lambda = 6.1585581e-05 (to 1e-8, the same figure). */
  double kx = kx_paper[_i];
  steady_problem p = paper_problem (&constitutive_dense, 0.9, PAPER_WIDTH);
  channel a, b;
  double complex la, lb;
  size_t i;
  channel_solve (&a, &p, 33, kx);
  channel_solve (&b, &p, 65, kx);
  ck_assert_uint_gt (a.sp.count, 3);
  ck_assert_uint_gt (b.sp.count, 3);
  ck_assert_uint_gt (a.sp.infinite + a.sp.spurious, 0);
  la = a.sp.modes[0].eigenvalue;
  lb = b.sp.modes[0].eigenvalue;
  if (VERBOSE)
    printf ("kx = %g: %.10e %+.10e i vs %.10e %+.10e i (%.3g); counts %zu "
            "%zu\n", kx, creal (la), cimag (la), creal (lb), cimag (lb),
            cabs (la - lb) / cabs (lb), a.sp.count, b.sp.count);
  ck_assert_double_le (cabs (la - lb), 1e-8 * cabs (lb));
  for (i = 0; i < a.sp.count; i++)
    {
      ck_assert_double_le (a.sp.modes[i].convergence, GLOBAL_MATCH);
      /* sorted by ascending real part; real parts within GLOBAL_TIE of
         each other are a tie (a conjugate pair), ordered by imaginary part */
      if (i)
        ck_assert_double_le (creal (a.sp.modes[i - 1].eigenvalue),
                             creal (a.sp.modes[i].eigenvalue)
                               + GLOBAL_TIE * cabs (a.sp.modes[i].eigenvalue));
    }
  for (i = 0; i < b.sp.count; i++)
    ck_assert_double_le (b.sp.modes[i].convergence, GLOBAL_MATCH);
  if (kx == 0)
    {
      ck_assert_int_eq (a.sp.modes[0].parity, GLOBAL_ODD);
      ck_assert_int_eq (b.sp.modes[0].parity, GLOBAL_ODD);
      ck_assert_double_le (fabs (creal (lb) / 6.1585581e-05 - 1), 1e-8);
      /* real: the pencil is real at k_x = 0, so the imaginary part is the
         QZ's round-off, of the size of eps times the rates of the
         operator (rate_scale = 6e-4 here), not of |lambda| = 6e-5:
         measured 9e-17; asserted 1e-12 of the rate scale */
      ck_assert_double_le (fabs (cimag (lb)), 1e-12 * b.sp.rate_scale);
      /* stable: the paper's cell at 0.9 has no unstable k_x = 0 mode */
      ck_assert_double_gt (creal (lb), 0);
    }
  channel_free (&a);
  channel_free (&b);
}
END_TEST

START_TEST (parity_and_conjugates)
{
  /* k_x = 0: the pencil commutes with y -> -y, u -> -u, so every mode is
     odd or even, never mixed; it is real, so complex eigenvalues come in
     conjugate pairs.  A pair's partner is found within GLOBAL_MATCH of
     the scale (the filter's own resolution, far above zggev's round-off);
     real eigenvalues carry an imaginary round-off part (measured up to
     2e-11 |lambda|, enskog's least stable), so "complex" means
     |Im| > 1e-9 |lambda|.  Both rows: 28 of dense's 49 modes and 18 of
     enskog's 33 are in pairs. */
  const constitutive_type *law = constitutive_types[_i];
  steady_problem p = paper_problem (law, 0.9, PAPER_WIDTH);
  channel a;
  size_t i, j, pairs = 0;
  channel_solve (&a, &p, 33, 0.0);
  for (i = 0; i < a.sp.count; i++)
    {
      double complex l = a.sp.modes[i].eigenvalue;
      double scale = fmax (cabs (l), a.sp.rate_scale);
      ck_assert_msg (a.sp.modes[i].parity == GLOBAL_ODD
                     || a.sp.modes[i].parity == GLOBAL_EVEN,
                     "%s mode %zu (%g%+gi) mixed", law->name, i, creal (l),
                     cimag (l));
      if (fabs (cimag (l)) > 1e-9 * cabs (l))
        {
          int found = 0;
          for (j = 0; j < a.sp.count; j++)
            if (j != i && cabs (a.sp.modes[j].eigenvalue - conj (l))
                          <= GLOBAL_MATCH * scale)
              {
                found = 1;
                /* the partner has the same parity */
                ck_assert_int_eq (a.sp.modes[j].parity,
                                  a.sp.modes[i].parity);
              }
          ck_assert_msg (found, "%s: no conjugate of %g%+gi", law->name,
                         creal (l), cimag (l));
          pairs++;
        }
    }
  if (VERBOSE)
    printf ("%s: %zu modes, %zu in pairs; least stable %g (%d)\n", law->name,
            a.sp.count, pairs, creal (a.sp.modes[0].eigenvalue),
            a.sp.modes[0].parity);
  ck_assert_uint_gt (pairs, 0);
  ck_assert_uint_eq (pairs % 2, 0);
  channel_free (&a);
}
END_TEST

/* ------------------------------------------- elastic gas between walls */

struct robin
{
  double H;   /* h L / 2 */
  int odd;
};

/* even: z sin z - H cos z = 0 (k tan(kL/2) = h), odd: z cos z + H sin z = 0
   (k cot(kL/2) = -h), z = k L / 2: written without the poles of tan */
static double
robin_f (double z, void *par)
{
  const struct robin *r = par;
  return r->odd ? z * cos (z) + r->H * sin (z) : z * sin (z) - r->H * cos (z);
}

static double
robin_root (double H, int odd, int m)
{
  /* even roots lie in (m pi, m pi + pi/2), odd ones in
     (m pi + pi/2, (m + 1) pi), for H > 0: the signs at the ends differ */
  struct robin r = { H, odd };
  gsl_function f = { robin_f, &r };
  gsl_root_fsolver *s = gsl_root_fsolver_alloc (gsl_root_fsolver_brent);
  double lo = m * M_PI + (odd ? M_PI / 2 : 0), hi = lo + M_PI / 2, z = 0;
  int it;
  ck_assert_int_eq (gsl_root_fsolver_set (s, &f, lo, hi), GSL_SUCCESS);
  for (it = 0; it < 200; it++)
    {
      gsl_root_fsolver_iterate (s);
      z = gsl_root_fsolver_root (s);
      lo = gsl_root_fsolver_x_lower (s);
      hi = gsl_root_fsolver_x_upper (s);
      if (gsl_root_test_interval (lo, hi, 0, 4 * DBL_EPSILON) == GSL_SUCCESS)
        break;
    }
  gsl_root_fsolver_free (s);
  return z;
}

START_TEST (elastic_shear_modes)
{
  /* A uniform elastic gas (e_n = 1, nu = 0.3, T = 1) between walls at rest
     (U = 0) is an exact steady state: no dissipation in the bulk
     (gamma ~ 1 - e_n) or at the walls (D ~ 1 - e_n).  At k_x = 0 the x
     velocity decouples (the energy terms in u_x are quadratic):
       rho s du = d/dy (eta d du/dy) = eta du''.
     Upper wall (N_Y = -1, wall at rest, v_x = -du): wall.h's tangential
     condition M_x - P_xy N_Y = M_x + P_xy = 0 with P_xy = -eta du' gives
       c [-du br + (2/3) sin^2(theta) sigma du'] - eta du' = 0,
       du' = -h du,  h = c br / (eta - (2/3) sin^2(theta) sigma c),
     c = (1/2) rho chi (1 + e_n) sqrt(T) sqrt(2/pi), chi = 2 nu g0,
     br = theta / sin theta - cos theta; the lower wall is its mirror
     image (du' = +h du at -L/2).  Even modes cos(k y): k tan(k L/2) = h;
     odd sin(k y): k cot(k L/2) = -h; lambda = -s = (eta / rho) k^2.
     The raw spectrum (no filter) at 33 points must hold the lowest three
     of each parity: the modes are smooth (k L / 2 < 3 pi), so the
     collocation error is round-off amplified by d2 and by the
     ill-conditioned pencil: measured at most 7.9e-13 relative (dense
     kL/2 = 1.42 .. 8.68, enskog 0.94 .. 8.02); asserted 1e-8 (the
     issue's figure), both rows. */
  const constitutive_type *law = constitutive_types[_i];
  size_t n = 33, j, count, m;
  couette_status st;
  steady_problem p;
  steady_state *s = steady_state_alloc (n, &st);
  global_workspace *gw = global_alloc (n, &st);
  cheb_grid *g = cheb_alloc (n, PAPER_WIDTH, &st);
  double complex *ev = malloc (4 * n * sizeof *ev);
  constitutive_coeffs cc;
  double nu = 0.3, T = 1, rho, eta, chi, c, br, h, worst = 0;
  jr_params par = { 2.0, 1.0, PAPER_WIDTH, M_PI / 6, 0.9, nu, 0.0, 0, 1.0, 0.0, 0.4,
                    WALL_CONTACT_PAPER };
  ck_assert (s && gw && g && ev);
  steady_problem_from_jr (&par, law, &p);
  p.model.e_n = 1.0;          /* steady_problem_check rejects it: by hand */
  p.wall_u = 0;
  rho = nu / hydro_nu_per_rho (&p.model);
  law->coeffs (&(constitutive_gas) { p.model.sigma, p.model.mass, 1.0, NULL }, nu, T, &cc);
  eta = creal (cc.shear_viscosity.v);
  for (j = 0; j < n; j++)
    {
      s->y[j] = g->y[j];
      s->nu[j] = nu;
      s->u[j] = 0;
      s->T[j] = T;
    }
  s->normal_stress = creal (cc.pressure.v);
  s->shear_stress = 0;
  ck_assert_int_eq (global_raw (gw, &p, s, 0.0, ev, &count, &st), 0);
  ck_assert_uint_gt (count, 3 * n);
  chi = 2 * nu * jr_g0 (nu);
  c = 0.5 * rho * chi * 2 * sqrt (T) * sqrt (2 / M_PI);
  br = jr_wall_bracket (p.theta);
  h = c * br / (eta - (2.0 / 3) * pow (sin (p.theta), 2) * p.model.sigma * c);
  ck_assert_double_gt (h, 0);
  for (m = 0; m < 6; m++)
    {
      double z = robin_root (0.5 * h * PAPER_WIDTH, (int) (m % 2),
                             (int) (m / 2)),
             k = 2 * z / PAPER_WIDTH, lam = eta / rho * k * k, best = INFINITY;
      for (j = 0; j < count; j++)
        best = fmin (best, cabs (ev[j] - lam) / lam);
      worst = fmax (worst, best);
      if (VERBOSE)
        printf ("%s %s m = %zu: kL/2 = %.6f lambda %.10e, nearest %.2e\n",
                law->name, m % 2 ? "odd" : "even", m / 2, z, lam, best);
      ck_assert_msg (best <= 1e-8, "%s: lambda = %.10g not in the spectrum "
                     "(nearest %.3g relative)", law->name, lam, best);
    }
  free (ev);
  cheb_free (g);
  global_free (gw);
  steady_state_free (s);
}
END_TEST

/* ------------------------------------------------------ short waves */

START_TEST (short_wave_local)
{
  /* The least stable global rate against the local analysis (ky = 0, the
     base state of steady_fields_at frozen at y, minimised over 401 points
     of y), enskog row, e_n = 0.9.  Measured (N points of the global
     spectrum):
       k_x            0.25    0.5     1       2       4
       N              33      33      33/65   65      97
       global Re      0.3022  0.7724  1.3595  1.1969  1.1556
       local min      0.0984  0.3853  0.8679  0.9661  0.9795
       ratio          3.07    2.00    1.57    1.24    1.18
     (k_x = 1: 33 and 65 points agree to 3e-7; k_x = 2: 33 points keep no
     mode at all, 65 agree with 97 to 3e-9.)  The global rate stays above
     the local minimum and the ratio falls toward 1 as k_x grows -- the
     WKB picture, approached slowly: the local minimum sits at y = 0
     (u = 0), while the global mode travels (Im lambda / k_x = 2.7 at
     k_x = 4), so it pays for the y variation of the local Doppler shift
     k_x u(y).  Asserted at k_x = 0.5, 1, 2: ratio > 1, decreasing, and
     below 1.35 at k_x = 2 (measured 1.239).  The dense row does not show
     this at these k_x (ratio 3.4, 2.9, 1.6 at 0.5, 1, 2 on 97 points;
     at k_x = 2 its 65-point spectrum misses the least stable mode and
     reports 3.71 instead of 1.38): not asserted. */
  const double kx[] = { 0.5, 1.0, 2.0 };
  const size_t pts[] = { 33, 33, 65 };
  double ratio[3];
  steady_problem p = paper_problem (&constitutive_enskog, 0.9, PAPER_WIDTH);
  couette_status st;
  size_t ik;
  int i;
  for (ik = 0; ik < 3; ik++)
    {
      channel a;
      double best = INFINITY;
      channel_solve (&a, &p, pts[ik], kx[ik]);
      ck_assert_uint_gt (a.sp.count, 0);
      for (i = 0; i <= 400; i++)
        {
          double y = -0.5 * PAPER_WIDTH + PAPER_WIDTH * i / 400.0;
          jr_fields f;
          double complex mat[16], ev[4];
          ck_assert_int_eq (steady_fields_at (a.sw, &p, a.s, y, &f, &st), 0);
          stability_matrix (&p.model, &f, kx[ik], 0.0, mat);
          ck_assert_int_eq (eigen_values (4, mat, ev, &st), 0);
          best = fmin (best, creal (ev[0]));
        }
      ratio[ik] = creal (a.sp.modes[0].eigenvalue) / best;
      if (VERBOSE)
        printf ("kx = %g (%zu points): global %.6e %+.6e i, local min "
                "%.6e, ratio %.4f\n", kx[ik], pts[ik],
                creal (a.sp.modes[0].eigenvalue),
                cimag (a.sp.modes[0].eigenvalue), best, ratio[ik]);
      ck_assert_double_gt (best, 0);
      ck_assert_double_gt (ratio[ik], 1);
      if (ik)
        ck_assert_double_lt (ratio[ik], ratio[ik - 1]);
      channel_free (&a);
    }
  ck_assert_double_lt (ratio[2], 1.35);
}
END_TEST

START_TEST (bad_input)
{
  couette_status st;
  steady_problem p = paper_problem (&constitutive_dense, 0.9, PAPER_WIDTH);
  channel a;
  steady_state *s = steady_state_alloc (17, &st);
  global_spectrum sp;
  double complex ev[4 * 33];
  size_t count;
  couette_status_clear (&st);
  ck_assert_ptr_null (global_alloc (8, &st));
  ck_assert_int_eq (st.code, COUETTE_EINVAL);
  ck_assert_ptr_nonnull (strstr (st.msg, "points = 8"));
  ck_assert_ptr_null (global_alloc (684, &st));
  ck_assert_int_eq (st.code, COUETTE_EINVAL);
  channel_solve (&a, &p, 33, 0.0);
  ck_assert_int_eq (global_solve (a.gw, &p, s, 0.0, 0, &sp, &st),
                    COUETTE_EINVAL);
  ck_assert_ptr_nonnull (strstr (st.msg, "17"));
  ck_assert_int_eq (global_raw (a.gw, &p, s, 0.0, ev, &count, &st),
                    COUETTE_EINVAL);
  ck_assert_int_eq (global_solve (a.gw, &p, a.s, NAN, 0, &sp, &st),
                    COUETTE_EINVAL);
  ck_assert_ptr_nonnull (strstr (st.msg, "kx"));
  global_spectrum_free (&sp);
  steady_state_free (s);
  channel_free (&a);
}
END_TEST

int
main (void)
{
  Suite *su = suite_create ("global");
  TCase *tc = tcase_create ("global");
  tcase_set_timeout (tc, 60);
  tcase_add_loop_test (tc, least_stable_converges, 0, 2);
  tcase_add_loop_test (tc, parity_and_conjugates, 0, 2);
  tcase_add_loop_test (tc, elastic_shear_modes, 0, 2);
  tcase_add_test (tc, short_wave_local);
  tcase_add_test (tc, bad_input);
  suite_add_tcase (su, tc);
  return check_run (su);
}
