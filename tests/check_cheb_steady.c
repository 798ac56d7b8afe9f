/* couette: the Chebyshev grid (src/kinetic/cheb.c) -- differentiation,
 * quadrature, symmetry, interpolation -- and the exact steady state of the
 * discretised channel (src/kinetic/steady.c): Newton's convergence, spectral
 * convergence in the number of points, the symmetries and conservation laws
 * of the state, the Jacobian against finite differences, the distance from
 * the analytic JR state, continuation to hard cases, and bad input.
 * COUETTE_TEST_VERBOSE=1 prints the measured numbers behind the
 * tolerances. */
#include <config.h>
#include <check.h>
#include "check_main.h"
#include "kinetic_testlib.h"
#include <float.h>
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "kinetic/cheb.h"
#include "kinetic/constitutive.h"
#include "kinetic/steady.h"
#include "status.h"

#define VERBOSE (getenv ("COUETTE_TEST_VERBOSE") != NULL)

/* ---------------------------------------------------------------- cheb */


/* f = sum_k c_k x^k, x = 2 y / L, degree DEG, and its derivatives in y */
static void
poly (int deg, double y, double *f, double *f1, double *f2)
{
  double x = 2 * y / PAPER_WIDTH, s = 0, s1 = 0, s2 = 0;
  int k;
  for (k = deg; k >= 0; k--)
    {
      double c = 1.0 / (1 + k);   /* c_k = 1/(k+1) */
      s2 = s2 * x + 2 * s1;
      s1 = s1 * x + s;
      s = s * x + c;
    }
  *f = s;
  *f1 = s1 * 2 / PAPER_WIDTH;
  *f2 = s2 * 4 / (PAPER_WIDTH * PAPER_WIDTH);
}

static const size_t cheb_points[] = { 3, 9, 17, 33, 65 };
#define N_CP (sizeof cheb_points / sizeof cheb_points[0])

START_TEST (cheb_polynomials)
{
  /* d1, d2 are exact for degree <= N: what is left is round-off times the
     size of the matrices, |d1| ~ N^2 / (L/2), |d2| ~ N^4 / (L/2)^2.  With
     |f|, |f'| (L/2), |f''| (L/2)^2 all <= N^2, the errors scaled by
     (L/2) resp. (L/2)^2 measured at most 5.3e-16 N^2 resp. 1.2e-16 N^4
     (N = 2..64); asserted 1e-14 N^2 and 2e-15 N^4 (20x margin). */
  couette_status st;
  size_t n = cheb_points[_i], N = n - 1, j, k;
  cheb_grid *g = cheb_alloc (n, PAPER_WIDTH, &st);
  double *f, e1 = 0, e2 = 0, h = PAPER_WIDTH / 2;
  ck_assert_ptr_nonnull (g);
  ck_assert_uint_eq (g->n, n);
  f = malloc (n * sizeof *f);
  for (j = 0; j < n; j++)
    {
      double a, b;
      poly ((int) N, g->y[j], &f[j], &a, &b);
    }
  for (j = 0; j < n; j++)
    {
      double d1 = 0, d2 = 0, a, b, c;
      for (k = 0; k < n; k++)
        {
          d1 += g->d1[j * n + k] * f[k];
          d2 += g->d2[j * n + k] * f[k];
        }
      poly ((int) N, g->y[j], &a, &b, &c);
      e1 = fmax (e1, fabs (d1 - b) * h);
      e2 = fmax (e2, fabs (d2 - c) * h * h);
    }
  if (VERBOSE)
    printf ("cheb N = %zu: d1 err/N^2 %.3g, d2 err/N^4 %.3g\n", N,
            e1 / (N * N), e2 / ((double) N * N * N * N));
  ck_assert_double_le (e1, 1e-14 * N * N);
  ck_assert_double_le (e2, 2e-15 * (double) N * N * N * N);
  free (f);
  cheb_free (g);
}
END_TEST

START_TEST (cheb_spectral)
{
  /* exp(x) and cosh(3 x), x = 2 y / L: Chebyshev coefficients fall like
     I_k(a) ~ (a/2)^k / k!, so 33 points resolve both to round-off; the
     error then is round-off times |d1| ~ N^2: measured 1.7e-12 (d1, scaled
     by L/2) and 3.8e-10 (d2, scaled by (L/2)^2 ~ N^4 eps |f''|);
     asserted 1e-11 and 1e-8.       cosh(3x).  9 points: truncation, 1.5^8 / 8! ~ 6e-4 -- measured 2.6e-3
     for d1 -- so the error must fall by more than 1e6 from 9 to 33 points
     (spectral, not algebraic, convergence: algebraic would give 4^p). */
  couette_status st;
  size_t sizes[] = { 9, 33 }, is, j, k;
  double err[2][2];
  for (is = 0; is < 2; is++)
    {
      size_t n = sizes[is];
      cheb_grid *g = cheb_alloc (n, PAPER_WIDTH, &st);
      double *f = malloc (n * sizeof *f), h = PAPER_WIDTH / 2, e1 = 0, e2 = 0;
      ck_assert_ptr_nonnull (g);
      for (j = 0; j < n; j++)
        f[j] = cosh (3 * g->y[j] / h) + exp (g->y[j] / h);
      for (j = 0; j < n; j++)
        {
          double d1 = 0, d2 = 0, x = g->y[j] / h;
          for (k = 0; k < n; k++)
            {
              d1 += g->d1[j * n + k] * f[k];
              d2 += g->d2[j * n + k] * f[k];
            }
          e1 = fmax (e1, fabs (d1 * h - 3 * sinh (3 * x) - exp (x)));
          e2 = fmax (e2, fabs (d2 * h * h - 9 * cosh (3 * x) - exp (x)));
        }
      err[is][0] = e1;
      err[is][1] = e2;
      if (VERBOSE)
        printf ("cheb spectral n = %zu: d1 %.3g d2 %.3g\n", n, e1, e2);
      free (f);
      cheb_free (g);
    }
  ck_assert_double_le (err[1][0], 1e-11);
  ck_assert_double_le (err[1][1], 1e-8);
  ck_assert_double_ge (err[0][0], 1e6 * err[1][0]);
}
END_TEST

START_TEST (cheb_quadrature)
{
  /* Clenshaw-Curtis integrates degree <= N exactly (odd degrees to zero by
     symmetry); int_{-L/2}^{L/2} x^k dy = L / (k + 1) for even k.  Weights
     are positive sums of O(1/N) terms: a few eps of L (measured 1.9e-16),
     asserted 1e-14 L.  The weights are positive and symmetric,
     w_{N-j} = w_j, to round-off (4 eps L). */
  couette_status st;
  size_t n = cheb_points[_i], N = n - 1, j;
  int k;
  cheb_grid *g = cheb_alloc (n, PAPER_WIDTH, &st);
  double worst = 0;
  ck_assert_ptr_nonnull (g);
  for (k = 0; k <= (int) N; k++)
    {
      double s = 0, exact = k % 2 ? 0 : PAPER_WIDTH / (k + 1);
      for (j = 0; j < n; j++)
        s += g->weights[j] * pow (2 * g->y[j] / PAPER_WIDTH, k);
      worst = fmax (worst, fabs (s - exact) / PAPER_WIDTH);
    }
  /* beyond degree N the rule is not exact: with 3 points it is Simpson's,
     which gives 2/3 for int x^4 instead of 2/5 (for more points CC is
     nearly as good as Gauss on x^k, so only the 3-point case shows it) */
  if (n == 3)
    {
      double s = 0;
      int kk = N % 2 ? (int) N + 1 : (int) N + 2;
      for (j = 0; j < n; j++)
        s += g->weights[j] * pow (2 * g->y[j] / PAPER_WIDTH, kk);
      ck_assert_double_ge (fabs (s - PAPER_WIDTH / (kk + 1)) / PAPER_WIDTH, 1e-6);
    }
  for (j = 0; j < n; j++)
    {
      ck_assert_double_gt (g->weights[j], 0);
      ck_assert_double_le (fabs (g->weights[j] - g->weights[N - j]),
                           4 * DBL_EPSILON * PAPER_WIDTH);
    }
  if (VERBOSE)
    printf ("cc n = %zu: %.3g\n", n, worst);
  ck_assert_double_le (worst, 1e-14);
  cheb_free (g);
}
END_TEST

START_TEST (cheb_symmetry)
{
  /* y_{N-j} = -y_j exactly (the package relies on it to map point j to
     N - j under the reflection); the ends are the walls exactly */
  couette_status st;
  size_t n = cheb_points[_i], N = n - 1, j;
  cheb_grid *g = cheb_alloc (n, PAPER_WIDTH, &st);
  ck_assert_ptr_nonnull (g);
  ck_assert_double_eq (g->width, PAPER_WIDTH);
  ck_assert_double_eq (g->y[0], PAPER_WIDTH / 2);
  ck_assert_double_eq (g->y[N], -PAPER_WIDTH / 2);
  for (j = 0; j < n; j++)
    {
      ck_assert_double_eq (g->y[N - j], -g->y[j]);
      if (j)
        ck_assert_double_lt (g->y[j], g->y[j - 1]);
    }
  if (N % 2 == 0)
    ck_assert_double_eq (g->y[N / 2], 0.0);
  cheb_free (g);
}
END_TEST

START_TEST (cheb_interpolation)
{
  /* at a node: the node's value exactly (the barycentric formula's special
     case); between nodes: a degree-N polynomial to round-off (the Lebesgue
     constant of Chebyshev points is ~ (2/pi) log N: measured 2e-15,
     asserted 1e-13), exp(x) on 17 points to its truncation 1/(2^16 17!)
     ~ 4e-20, i.e. round-off (asserted 1e-13). */
  couette_status st;
  size_t n = 17, N = n - 1, j;
  cheb_grid *g = cheb_alloc (n, PAPER_WIDTH, &st);
  double f[17], e[17], worst = 0;
  const double ys[] = { 0.1234, -3.3, 19.2499, -19.24, 7.0, 0.0, 19.25,
                        -19.25 };
  ck_assert_ptr_nonnull (g);
  for (j = 0; j < n; j++)
    {
      double a, b;
      poly ((int) N, g->y[j], &f[j], &a, &b);
      e[j] = exp (2 * g->y[j] / PAPER_WIDTH);
    }
  for (j = 0; j < n; j++)
    ck_assert_double_eq (cheb_interpolate (g, f, g->y[j]), f[j]);
  for (j = 0; j < sizeof ys / sizeof ys[0]; j++)
    {
      double a, b, c;
      poly ((int) N, ys[j], &a, &b, &c);
      worst = fmax (worst, fabs (cheb_interpolate (g, f, ys[j]) - a));
      ck_assert_double_le (fabs (cheb_interpolate (g, e, ys[j])
                                 - exp (2 * ys[j] / PAPER_WIDTH)), 1e-13);
    }
  if (VERBOSE)
    printf ("interp: %.3g\n", worst);
  ck_assert_double_le (worst, 1e-13);
  cheb_free (g);
}
END_TEST

START_TEST (cheb_bad_input)
{
  couette_status st;
  couette_status_clear (&st);
  ck_assert_ptr_null (cheb_alloc (2, PAPER_WIDTH, &st));
  ck_assert_int_eq (st.code, COUETTE_EINVAL);
  ck_assert_ptr_nonnull (strstr (st.msg, "points = 2"));
  couette_status_clear (&st);
  ck_assert_ptr_null (cheb_alloc (9, -1.0, &st));
  ck_assert_int_eq (st.code, COUETTE_EINVAL);
  ck_assert_ptr_nonnull (strstr (st.msg, "width = -1"));
  couette_status_clear (&st);
  ck_assert_ptr_null (cheb_alloc (9, NAN, &st));
  ck_assert_int_eq (st.code, COUETTE_EINVAL);
}
END_TEST

/* -------------------------------------------------------------- steady */


/* a solver and its state on N points */
typedef struct
{
  steady_workspace *w;
  steady_state *s;
} solver;

static solver
solver_new (size_t n)
{
  couette_status st;
  solver r;
  r.w = steady_alloc (n, &st);
  r.s = steady_state_alloc (n, &st);
  ck_assert_ptr_nonnull (r.w);
  ck_assert_ptr_nonnull (r.s);
  return r;
}

static void
solver_free (solver *r)
{
  steady_free (r->w);
  steady_state_free (r->s);
}

static int
newton (solver *r, const steady_problem *p, couette_status *st)
{
  int rc = steady_guess_jr (r->w, p, r->s, st);
  return rc ? rc : steady_solve (r->w, p, r->s, st);
}

static const double en_newton[] = { 0.99, 0.95, 0.9 };
static const size_t pts_newton[] = { 17, 33, 65 };

START_TEST (steady_newton)
{
  /* Newton from the JR guess converges (quadratically: a handful of
     iterations) to a residual at round-off.  residual_max is relative to
     the sizes of the terms of each row, so round-off reads as eps times
     the amplification of d2 (~N^2 in these relative units): measured up
     at most 2.4e-16 (17..65 points, both rows); asserted 1e-14. */
  const constitutive_type *law = constitutive_types[_i / 9];
  double e = en_newton[(_i / 3) % 3];
  size_t n = pts_newton[_i % 3];
  steady_problem p = paper_problem (law, e, PAPER_WIDTH);
  solver r = solver_new (n);
  couette_status st;
  int rc = newton (&r, &p, &st);
  ck_assert_msg (rc == 0, "%s e_n = %g n = %zu: %s", law->name, e, n,
                 st.msg);
  if (VERBOSE)
    printf ("newton %s e = %g n = %zu: resid %.3g it %d rcond %.3g\n",
            law->name, e, n, r.s->residual_max, r.s->iterations,
            r.s->rcond);
  ck_assert_double_le (r.s->residual_max, 1e-14);
  ck_assert_int_le (r.s->iterations, 20);
  ck_assert_int_ge (r.s->iterations, 1);
  ck_assert_double_gt (r.s->rcond, 0);
  solver_free (&r);
}
END_TEST

START_TEST (steady_spectral_convergence)
{
  /* 33 and 65 points: the fields are analytic (cosh-like, lambda ~ 3 at
     e_n = 0.9), their Chebyshev coefficients fall below 1e-12 by degree 32,
     so the two states agree to the solver's round-off amplified by the
     interpolation: measured T(0) and nu(L/2) within 7.3e-12 relative
     (enskog, e_n = 0.9); asserted 1e-9 (the figure).  (17 points
     against 65: 1e-13 at e_n = 0.99 up to 3e-6 at 0.9.)  steady_find, so
     that enskog at 0.9 is reached: direct Newton from the rescaled JR guess
     does not get there (its T(0) = 0.291 against 0.1648), marching from
     e_n = 0.99 does. */
  const constitutive_type *law = constitutive_types[_i / 3];
  double e = en_newton[_i % 3], d[3][2];
  size_t pts[] = { 17, 33, 65 }, i;
  steady_problem p = paper_problem (law, e, PAPER_WIDTH);
  couette_status st;
  for (i = 0; i < 3; i++)
    {
      solver r = solver_new (pts[i]);
      ck_assert_msg (steady_find (r.w, &p, r.s, &st) == 0, "%s", st.msg);
      d[i][0] = r.s->T[(pts[i] - 1) / 2];   /* the centre */
      d[i][1] = r.s->nu[0];                 /* the upper wall */
      solver_free (&r);
    }
  if (VERBOSE)
    printf ("spectral %s e = %g: T0 %.3g %.3g nuw %.3g %.3g\n", law->name, e,
            fabs (d[1][0] / d[2][0] - 1), fabs (d[0][0] / d[2][0] - 1),
            fabs (d[1][1] / d[2][1] - 1), fabs (d[0][1] / d[2][1] - 1));
  ck_assert_double_le (fabs (d[1][0] / d[2][0] - 1), 1e-9);
  ck_assert_double_le (fabs (d[1][1] / d[2][1] - 1), 1e-9);
}
END_TEST

START_TEST (steady_symmetry_and_conservation)
{
  /* The solution is symmetric under y -> -y, u -> -u: nu and T even, u odd,
     to round-off of the Newton solution (Newton does not impose it; the JR
     guess has it and the equations preserve it): measured 5.9e-13 of the
     field's scale (the Newton solution carries round-off times the
     Jacobian's condition, rcond ~ 1e-7); asserted 1e-11.  asymmetry:
     measured 2.4e-14, asserted 1e-12.  The mean of nu (Clenshaw-Curtis
     on the same grid, as the mass row) is the area fraction to the mass
     row's residual (round-off): asserted 1e-13.  The shear stress
     eta du/dy, with du/dy = d1 u, is constant to round-off amplified by
     d1 (~N^2 / (L/2) times |u| <= U) and by the solution's own error:
     measured 1.6e-13 (dense), 3.2e-11 (enskog); asserted 1e-9.
     p(nu, T) = P_yy pointwise: the solved equation, to 1e-12. */
  const constitutive_type *law = constitutive_types[_i];
  size_t n = 33, N = n - 1, j, k;
  steady_problem p = paper_problem (law, 0.9, PAPER_WIDTH);
  solver r = solver_new (n);
  couette_status st;
  const cheb_grid *g;
  double mean = 0, sym = 0, smin = INFINITY, smax = -INFINITY;
  double rho_per_nu;
  ck_assert_msg (steady_find (r.w, &p, r.s, &st) == 0, "%s", st.msg);
  g = steady_grid (r.w);
  ck_assert_ptr_nonnull (g);
  rho_per_nu = 4 * p.model.mass / (M_PI * p.model.sigma * p.model.sigma);
  ck_assert_double_le (fabs (r.s->asymmetry), 1e-12);
  for (j = 0; j < n; j++)
    {
      double du = 0;
      constitutive_coeffs c;
      ck_assert_double_eq (r.s->y[j], g->y[j]);
      sym = fmax (sym, fabs (r.s->nu[j] - r.s->nu[N - j]) / p.area_fraction);
      sym = fmax (sym, fabs (r.s->T[j] - r.s->T[N - j]) / r.s->T[0]);
      sym = fmax (sym, fabs (r.s->u[j] + r.s->u[N - j]) / p.wall_u);
      mean += g->weights[j] * r.s->nu[j];
      for (k = 0; k < n; k++)
        du += g->d1[j * n + k] * r.s->u[k];
      law->coeffs (&(constitutive_gas) { p.model.sigma, p.model.mass, p.model.e_n,
                                         &p.model.rough },
                   r.s->nu[j], r.s->T[j], &c);
      smin = fmin (smin, creal (c.shear_viscosity.v) * du);
      smax = fmax (smax, creal (c.shear_viscosity.v) * du);
      /* p(nu, T) = P_yy at every point */
      ck_assert_double_le (fabs (creal (c.pressure.v) / r.s->normal_stress
                                 - 1), 1e-12);
    }
  (void) rho_per_nu;
  mean /= p.width;
  if (VERBOSE)
    printf ("sym %s: sym %.3g mean %.3g shear %.3g asym %.3g\n", law->name,
            sym, mean - p.area_fraction, (smax - smin) / smax,
            r.s->asymmetry);
  ck_assert_double_le (sym, 1e-11);
  ck_assert_double_le (fabs (mean - p.area_fraction), 1e-13);
  ck_assert_double_gt (smin, 0);
  ck_assert_double_le ((smax - smin) / smax, 1e-9);
  ck_assert_double_le (fabs (r.s->shear_stress / smax - 1), 1e-9);
  /* u increases from the lower to the upper wall, below the wall speed
     (there is slip) */
  ck_assert_double_gt (r.s->u[0], 0);
  ck_assert_double_lt (r.s->u[0], p.wall_u);
  solver_free (&r);
}
END_TEST

START_TEST (steady_jacobian_fd)
{
  /* steady_jacobian against central differences of steady_residual, at the
     JR guess (not a solution, so every term of the Jacobian is exercised).
     Step h_j = 1e-5 |x_j|: truncation h^2 |f'''| ~ 1e-10 relative, round-off
     eps |f| / h ~ 1e-11 relative; compared with the row's scale max_j
     |J_ij x_j|: measured 4.2e-10, asserted 1e-7.  The P_yy column is compared
     at the solution: the residual's scaling depends on P_yy itself
     (set_scales), which the analytic column leaves out by design; at the
     solution the residual vanishes and so does that term. */
  const constitutive_type *law = constitutive_types[_i];
  size_t n = 17, m = 3 * n + 1, i, j, pass;
  steady_problem p = paper_problem (law, 0.9, PAPER_WIDTH);
  solver r = solver_new (n);
  couette_status st;
  double *jac = malloc (m * m * sizeof *jac), *fp = malloc (m * sizeof *fp),
         *fm = malloc (m * sizeof *fm), *x = malloc (m * sizeof *x),
         *rowscale = malloc (m * sizeof *rowscale), worst = 0;
  steady_state *t = steady_state_alloc (n, &st);
  for (pass = 0; pass < 2; pass++)
    {
      ck_assert_int_eq (steady_guess_jr (r.w, &p, r.s, &st), 0);
      if (pass == 1)
        ck_assert_msg (steady_find (r.w, &p, r.s, &st) == 0, "%s", st.msg);
      ck_assert_int_eq (steady_jacobian (r.w, &p, r.s, jac, &st), 0);
      memcpy (x, r.s->nu, n * sizeof *x);
      memcpy (x + n, r.s->u, n * sizeof *x);
      memcpy (x + 2 * n, r.s->T, n * sizeof *x);
      x[3 * n] = r.s->normal_stress;
      for (i = 0; i < m; i++)
        {
          rowscale[i] = 0;
          for (j = 0; j < m; j++)
            rowscale[i] = fmax (rowscale[i], fabs (jac[i * m + j] * x[j]));
        }
      for (j = pass ? 3 * n : 0; j < (pass ? m : 3 * n); j++)
        {
          double h = 1e-5 * (fabs (x[j]) > 0 ? fabs (x[j]) : 1e-3);
          double *slot;
          steady_state_copy (t, r.s);
          slot = j < n ? &t->nu[j] : j < 2 * n ? &t->u[j - n]
                 : j < 3 * n ? &t->T[j - 2 * n] : &t->normal_stress;
          *slot += h;
          ck_assert_int_eq (steady_residual (r.w, &p, t, fp, &st), 0);
          *slot -= 2 * h;
          ck_assert_int_eq (steady_residual (r.w, &p, t, fm, &st), 0);
          for (i = 0; i < m; i++)
            {
              double fd = (fp[i] - fm[i]) / (2 * h),
                     e = fabs (fd - jac[i * m + j]) * fabs (x[j] ? x[j] : 1e-3)
                         / (rowscale[i] > 0 ? rowscale[i] : 1);
              worst = fmax (worst, e);
              ck_assert_msg (e <= 1e-7, "pass %zu row %zu col %zu: fd %.10g "
                             "jac %.10g", pass, i, j, fd, jac[i * m + j]);
            }
        }
    }
  if (VERBOSE)
    printf ("jacobian %s: %.3g\n", law->name, worst);
  free (jac);
  free (fp);
  free (fm);
  free (x);
  free (rowscale);
  steady_state_free (t);
  solver_free (&r);
}
END_TEST

START_TEST (steady_jr_limit)
{
  /* At e_n = 0.9999 the dense row's exact state differs from the analytic
     JR state (leading order in sigma / L) by O((sigma / L)^2): doubling L
     divides the relative difference of T at the centre by about 4
     (measured 7.06e-3, 1.77e-3, 4.14e-4: ratios 3.99, 4.27); asserted
     within [3, 5].  Same number of points for each width: the profile
     at e_n = 0.9999 is nearly linear and 33 points resolve it to
     round-off whatever L. */
  const double widths[] = { 38.5, 77, 154 };
  double diff[3];
  size_t i, n = 33, mid = 16;
  couette_status st;
  for (i = 0; i < 3; i++)
    {
      steady_problem p = paper_problem (&constitutive_dense, 0.9999,
                                        widths[i]);
      solver r = solver_new (n);
      double tjr;
      ck_assert_int_eq (steady_guess_jr (r.w, &p, r.s, &st), 0);
      tjr = r.s->T[mid];
      ck_assert_int_eq (steady_find (r.w, &p, r.s, &st), 0);
      diff[i] = fabs (r.s->T[mid] / tjr - 1);
      solver_free (&r);
    }
  if (VERBOSE)
    printf ("jr limit: %.4g %.4g %.4g\n", diff[0], diff[1], diff[2]);
  ck_assert_double_le (diff[0], 2e-2);
  for (i = 0; i < 2; i++)
    {
      ck_assert_double_ge (diff[i] / diff[i + 1], 3);
      ck_assert_double_le (diff[i] / diff[i + 1], 5);
    }
}
END_TEST

START_TEST (steady_find_hard)
{
  /* enskog at e_n = 0.8: direct Newton from the JR guess fails, steady_find
     marches there; the result is a converged state (residual at round-off,
     as in steady_newton: measured 1.3e-16, asserted 1e-14).  Then
     e_n = 0.9999 (measured T(L/2)/T(0) = 1.00086) and a dense centre
     (dense row, e_n = 0.7: measured nu(0) = 0.7866). */
  couette_status st;
  solver r = solver_new (33);
  steady_problem p = paper_problem (&constitutive_enskog, 0.8, PAPER_WIDTH);
  int direct = newton (&r, &p, &st);
  if (VERBOSE)
    printf ("enskog 0.8 direct: %d %s\n", direct, direct ? st.msg : "");
  ck_assert_int_ne (direct, 0);
  ck_assert_int_eq (steady_find (r.w, &p, r.s, &st), 0);
  ck_assert_double_le (r.s->residual_max, 1e-14);
  ck_assert_double_le (fabs (r.s->asymmetry), 1e-12);
  if (VERBOSE)
    printf ("enskog 0.8: resid %.3g T0 %.6g\n", r.s->residual_max,
            r.s->T[16]);
  /* nearly uniform shear */
  p = paper_problem (&constitutive_enskog, 0.9999, PAPER_WIDTH);
  ck_assert_int_eq (steady_find (r.w, &p, r.s, &st), 0);
  ck_assert_double_le (r.s->residual_max, 1e-14);
  /* T nearly uniform: w = A cosh(lambda y / L), lambda ~ 0.1 */
  ck_assert_double_le (r.s->T[0] / r.s->T[16] - 1, 0.05);
  if (VERBOSE)
    printf ("enskog 0.9999: resid %.3g Tw/T0 %.6g\n", r.s->residual_max,
            r.s->T[0] / r.s->T[16]);
  /* a dense centre: the dense row at e_n = 0.7 */
  p = paper_problem (&constitutive_dense, 0.7, PAPER_WIDTH);
  ck_assert_int_eq (steady_find (r.w, &p, r.s, &st), 0);
  ck_assert_double_le (r.s->residual_max, 1e-14);
  if (VERBOSE)
    printf ("dense 0.7: resid %.3g nu0 %.6g\n", r.s->residual_max,
            r.s->nu[16]);
  ck_assert_double_ge (r.s->nu[16], 0.75);
  ck_assert_double_le (r.s->nu[16], 0.83);
  ck_assert_double_lt (r.s->nu[16], JR_CLOSE_PACKING);
  solver_free (&r);
}
END_TEST

START_TEST (steady_many_points)
{
  /* 256 points at e_n = 0.9 (the dense row, which Newton solves directly
     from the JR guess at 17..65 points): no loss of accuracy -- T at the
     centre (interpolated: N = 255 is odd) and nu at the wall agree with 65
     points to 1e-9 relative, and the residual is round-off amplified by
     d2 (asserted 1e-15 N^2 = 6.6e-11, as in steady_newton).  Newton stops
     on the residual relative to its rows' terms: the plain residual's
     round-off floor grows as the amplification of d2 (2.6e-9 here) and
     would stop no absolute test. */
  couette_status st;
  solver a = solver_new (256), b = solver_new (65);
  steady_problem p = paper_problem (&constitutive_dense, 0.9, PAPER_WIDTH);
  double ta, tb;
  ck_assert_msg (steady_find (b.w, &p, b.s, &st) == 0, "%s", st.msg);
  ck_assert_msg (steady_find (a.w, &p, a.s, &st) == 0, "%s", st.msg);
  ta = cheb_interpolate (steady_grid (a.w), a.s->T, 0.0);
  tb = b.s->T[32];
  if (VERBOSE)
    printf ("256: resid %.3g dT %.3g dnu %.3g\n", a.s->residual_max,
            fabs (ta / tb - 1), fabs (a.s->nu[0] / b.s->nu[0] - 1));
  ck_assert_double_le (a.s->residual_max, 1e-15 * 256 * 256);
  ck_assert_double_le (fabs (ta / tb - 1), 1e-9);
  ck_assert_double_le (fabs (a.s->nu[0] / b.s->nu[0] - 1), 1e-9);
  solver_free (&a);
  solver_free (&b);
}
END_TEST

START_TEST (steady_cold_centre)
{
  /* e_n = 0.5, the paper's relations, area fraction 0.2: a cold dense
     centre (T there 5e4 times below the wall's, nu 0.60 against 0.006 at
     the walls).  With the dense relations every coefficient is
     proportional to rho G, so T(y) does not depend on the amount of gas.
     The profile's layers need about 100 points: 97 and 129 agree in T at
     the centre to 1e-11 and in nu to 1e-12 (measured; asserted 1e-9), at
     the wall in T to 1.4e-6 (asserted 1e-5: the wall value carries the
     steep layer's error); 65 points reach a different state (T(0) =
     4e-4), so the test does not go below 97.  residual_max stays at
     round-off (measured 1.6e-14; asserted 1e-12). */
  solver a = solver_new (97), b = solver_new (129);
  steady_problem p = paper_problem (&constitutive_dense, 0.5, PAPER_WIDTH);
  couette_status st;
  double ta, tb;
  p.area_fraction = 0.2;
  ck_assert_msg (steady_find (a.w, &p, a.s, &st) == 0, "%s", st.msg);
  ck_assert_msg (steady_find (b.w, &p, b.s, &st) == 0, "%s", st.msg);
  ta = a.s->T[48];
  tb = b.s->T[64];
  if (VERBOSE)
    printf ("cold: T0 %.12g %.12g nu0 %.12g %.12g Tw %.12g %.12g\n", ta, tb,
            a.s->nu[48], b.s->nu[64], a.s->T[0], b.s->T[0]);
  ck_assert_double_lt (ta, 1e-4 * a.s->T[0]);
  ck_assert_double_le (fabs (ta / tb - 1), 1e-9);
  ck_assert_double_le (fabs (a.s->nu[48] / b.s->nu[64] - 1), 1e-9);
  ck_assert_double_le (fabs (a.s->T[0] / b.s->T[0] - 1), 1e-5);
  ck_assert_double_le (a.s->residual_max, 1e-12);
  ck_assert_double_le (b.s->residual_max, 1e-12);
  solver_free (&a);
  solver_free (&b);
}
END_TEST

START_TEST (steady_bad_input)
{
  couette_status st;
  solver r = solver_new (9);
  steady_problem p = paper_problem (&constitutive_dense, 0.9, PAPER_WIDTH);
  steady_state *s5 = steady_state_alloc (17, &st);
  couette_status_clear (&st);
  ck_assert_ptr_null (steady_alloc (4, &st));
  ck_assert_int_eq (st.code, COUETTE_EINVAL);
  ck_assert_ptr_nonnull (strstr (st.msg, "points = 4"));
  couette_status_clear (&st);
  ck_assert_ptr_null (steady_alloc (1026, &st));
  ck_assert_int_eq (st.code, COUETTE_EINVAL);
  ck_assert_ptr_nonnull (strstr (st.msg, "1026"));
  /* e_n out of range, elastic included (no steady state: no dissipation) */
  p.model.e_n = 1.0;
  couette_status_clear (&st);
  ck_assert_int_eq (steady_find (r.w, &p, r.s, &st), COUETTE_EINVAL);
  ck_assert_ptr_nonnull (strstr (st.msg, "e_n"));
  p.model.e_n = -0.1;
  ck_assert_int_eq (steady_solve (r.w, &p, r.s, &st), COUETTE_EINVAL);
  ck_assert_ptr_nonnull (strstr (st.msg, "e_n"));
  p.model.e_n = 0.9;
  p.model.law = NULL;
  ck_assert_int_eq (steady_problem_check (&p, &st), COUETTE_EINVAL);
  ck_assert_ptr_nonnull (strstr (st.msg, "dense, enskog"));
  p.model.law = &constitutive_dense;
  /* a state of the wrong size */
  ck_assert_int_eq (steady_solve (r.w, &p, s5, &st), COUETTE_EINVAL);
  ck_assert_ptr_nonnull (strstr (st.msg, "17"));
  /* y outside the channel */
  ck_assert_int_eq (newton (&r, &p, &st), 0);
  {
    jr_fields f;
    ck_assert_int_eq (steady_fields_at (r.w, &p, r.s, 19.3, &f, &st),
                      COUETTE_EINVAL);
    ck_assert_ptr_nonnull (strstr (st.msg, "19.3"));
    ck_assert_int_eq (steady_fields_at (r.w, &p, r.s, 19.25, &f, &st), 0);
    ck_assert_double_le (fabs (f.nu - r.s->nu[0]), 1e-15);
  }
  steady_state_free (s5);
  solver_free (&r);
}
END_TEST

int
main (void)
{
  Suite *su = suite_create ("cheb_steady");
  TCase *tc = tcase_create ("cheb");
  TCase *ts = tcase_create ("steady");
  tcase_add_loop_test (tc, cheb_polynomials, 0, N_CP);
  tcase_add_test (tc, cheb_spectral);
  tcase_add_loop_test (tc, cheb_quadrature, 0, N_CP);
  tcase_add_loop_test (tc, cheb_symmetry, 0, N_CP);
  tcase_add_test (tc, cheb_interpolation);
  tcase_add_test (tc, cheb_bad_input);
  suite_add_tcase (su, tc);
  tcase_set_timeout (ts, 60);
  tcase_add_loop_test (ts, steady_newton, 0, 15);
  tcase_add_loop_test (ts, steady_spectral_convergence, 0, 6);
  tcase_add_loop_test (ts, steady_symmetry_and_conservation, 0, 2);
  tcase_add_loop_test (ts, steady_jacobian_fd, 0, 2);
  tcase_add_test (ts, steady_jr_limit);
  tcase_add_test (ts, steady_find_hard);
  tcase_add_test (ts, steady_many_points);
  tcase_add_test (ts, steady_cold_centre);
  tcase_add_test (ts, steady_bad_input);
  suite_add_tcase (su, ts);
  return check_run (su);
}
