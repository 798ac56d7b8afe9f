/* Per-collision invariants of the collision rules (src/edmd/collide.c).
 *
 * References: Walton's rough-sphere rule as written for disks in
 * src/edmd/collide.h; the paper's printed rule (Sec. II,
 * eqs. 1-8) is checked against it in paper_rule_slips.  Every tolerance
 * is round-off: a few ulps of the largest term, scaled by the speeds. */
#include <check.h>
#include "check_main.h"
#include <math.h>
#include <stdlib.h>
#include <gsl/gsl_rng.h>
#include "edmd/collide.h"

/* Relative round-off allowed: the largest term is O(v^2) with v ~ 10 and
 * each result comes from ~10 flops, so 1e-12 of the scale is ample while
 * a wrong factor (1/7 vs 1/6, a missing r) shows up at O(1). */
#define ROUNDOFF 1e-12

typedef struct
{
  double x[2], y[2], vx[2], vy[2], w[2];
} pair_state;

static double
uniform (gsl_rng *rng, double a, double b)
{
  return a + (b - a) * gsl_rng_uniform (rng);
}

/* A random approaching pair in contact; returns the unit normal i -> j. */
static void
random_pair (gsl_rng *rng, double r, pair_state *s, double *nx, double *ny)
{
  double phi = uniform (rng, 0, 2 * M_PI);
  *nx = cos (phi);
  *ny = sin (phi);
  s->x[0] = uniform (rng, -10, 10);
  s->y[0] = uniform (rng, -10, 10);
  s->x[1] = s->x[0] + 2 * r * *nx;
  s->y[1] = s->y[0] + 2 * r * *ny;
  for (;;)
    {
      for (int k = 0; k < 2; k++)
        {
          s->vx[k] = uniform (rng, -5, 5);
          s->vy[k] = uniform (rng, -5, 5);
          s->w[k] = uniform (rng, -3, 3);
        }
      if ((s->vx[0] - s->vx[1]) * *nx + (s->vy[0] - s->vy[1]) * *ny > 0.1)
        return;
    }
}

static void
contact_velocity (const pair_state *s, double r, double nx, double ny,
                  double *gn, double *gt)
{
  double tx = -ny, ty = nx;
  double dvx = s->vx[0] - s->vx[1], dvy = s->vy[0] - s->vy[1];
  *gn = dvx * nx + dvy * ny;
  *gt = dvx * tx + dvy * ty + r * (s->w[0] + s->w[1]);
}

/* The coefficients of a random collision and the moment of inertia of
 * its disks, of mass 1. */
typedef struct
{
  double e_n, e_t, mu, q, r, inertia;
} coefficients;

/* Draw K (e_n in [0, 1), e_t in [-1, 1), mu in [0, 1), q in [0.1, 1), the
 * radius in [0.3, 3), in that order) and make C their contact (PAIR as
 * for edmd_contact_init). */
static void
random_contact (gsl_rng *rng, int pair, edmd_contact *c, coefficients *k)
{
  k->e_n = uniform (rng, 0, 1);
  k->e_t = uniform (rng, -1, 1);
  k->mu = uniform (rng, 0, 1);
  k->q = uniform (rng, 0.1, 1);
  k->r = uniform (rng, 0.3, 3);
  k->inertia = k->q * k->r * k->r;
  edmd_contact_init (c, k->e_n, k->e_t, k->mu, k->q, k->r, pair);
}

/* One collision of contact C, drawn with K, checked; returns whether it
 * slid. */
typedef int collision_check (gsl_rng *rng, const edmd_contact *c,
                             const coefficients *k);

/* CHECK over 20000 random contacts (PAIR as for edmd_contact_init); both
 * sticking and sliding must be exercised, each more than 1000 times. */
static void
over_random_contacts (gsl_rng *rng, int pair, collision_check *check)
{
  int n_slide = 0, n = 20000;
  for (int trial = 0; trial < n; trial++)
    {
      coefficients k;
      edmd_contact c;
      random_contact (rng, pair, &c, &k);
      n_slide += check (rng, &c, &k);
    }
  ck_assert_int_gt (n - n_slide, 1000);
  ck_assert_int_gt (n_slide, 1000);
}

static double
energy (const pair_state *s, double m, double inertia)
{
  double e = 0;
  for (int k = 0; k < 2; k++)
    e += 0.5 * m * (s->vx[k] * s->vx[k] + s->vy[k] * s->vy[k])
         + 0.5 * inertia * s->w[k] * s->w[k];
  return e;
}

static void
momentum (const pair_state *s, double m, double inertia, double p[3])
{
  p[0] = m * (s->vx[0] + s->vx[1]);
  p[1] = m * (s->vy[0] + s->vy[1]);
  p[2] = 0;
  for (int k = 0; k < 2; k++)
    p[2] += m * (s->x[k] * s->vy[k] - s->y[k] * s->vx[k]) + inertia * s->w[k];
}

/* Many random rough collisions with random coefficients and q: momentum,
 * angular momentum, g_n' = -e_n g_n, g_t' = e_t g_t when sticking, the
 * Coulomb bound when sliding, and the reported loss equal to the change
 * of kinetic energy. */
static int
rough_pair_check (gsl_rng *rng, const edmd_contact *c, const coefficients *k)
{
  double m = 1, r = k->r, inertia = k->inertia;
  pair_state s, s0;
  double nx, ny, gn, gt, gn1, gt1, p0[3], p1[3];
  random_pair (rng, r, &s, &nx, &ny);
  s0 = s;
  contact_velocity (&s, r, nx, ny, &gn, &gt);
  edmd_impulse imp;
  edmd_collide_rough (c, nx, ny, &s.vx[0], &s.vy[0], &s.w[0],
                      &s.vx[1], &s.vy[1], &s.w[1], &imp);
  contact_velocity (&s, r, nx, ny, &gn1, &gt1);
  momentum (&s0, m, inertia, p0);
  momentum (&s, m, inertia, p1);
  double vscale = 10, lscale = 20 * vscale;
  ck_assert_double_eq_tol (p1[0], p0[0], ROUNDOFF * vscale);
  ck_assert_double_eq_tol (p1[1], p0[1], ROUNDOFF * vscale);
  ck_assert_double_eq_tol (p1[2], p0[2], ROUNDOFF * lscale);
  ck_assert_double_eq_tol (gn1, -k->e_n * gn, ROUNDOFF * vscale);
  if (imp.sliding)
    {
      ck_assert_double_eq_tol (fabs (imp.j_t), k->mu * imp.j_n, ROUNDOFF * vscale);
      /* Sliding removes less tangential velocity than sticking
       * would, and friction opposes the slip. */
      ck_assert (fabs (gt1 - gt) < (1 - k->e_t) * fabs (gt));
      ck_assert ((gt1 - gt) * gt < 0);
    }
  else
    {
      ck_assert_double_eq_tol (gt1, k->e_t * gt, ROUNDOFF * vscale);
      ck_assert (fabs (imp.j_t) <= k->mu * imp.j_n * (1 + 1e-12));
    }
  double loss = energy (&s0, m, inertia) - energy (&s, m, inertia);
  ck_assert_double_eq_tol (imp.loss * m, loss, ROUNDOFF * vscale * vscale);
  ck_assert (imp.loss >= -ROUNDOFF * vscale * vscale);
  /* The analytic loss of the normal part alone, (m/4)(1-e_n^2) g_n^2,
   * plus the tangential part with the reduced tangential mass
   * m q / (2 (1+q)). */
  double mt = m * k->q / (2 * (1 + k->q));
  double expected = 0.25 * m * (1 - k->e_n * k->e_n) * gn * gn
                    + 0.5 * mt * (gt * gt - gt1 * gt1);
  ck_assert_double_eq_tol (imp.loss * m, expected, ROUNDOFF * vscale * vscale);
  return imp.sliding;
}

START_TEST (rough_pair_invariants)
{
  gsl_rng *rng = gsl_rng_alloc (gsl_rng_mt19937);
  over_random_contacts (rng, 1, rough_pair_check);
  gsl_rng_free (rng);
}
END_TEST

/* The sliding threshold is phi_0 = (1+q) mu (1+e_n) / (q (1-e_t)):
 * just below it the contact sticks, just above it slides, for a uniform
 * disk (q = 1/2, phi_0 = 3 mu (1+e_n)/(1-e_t)) and Walton's sphere
 * (q = 2/5, the paper's 7/2). */
START_TEST (sliding_threshold)
{
  const double qs[] = { 0.5, 0.4, 0.25 };
  for (int k = 0; k < 3; k++)
    {
      double q = qs[k], e_n = 0.8, e_t = -0.3, mu = 0.2, r = 1;
      double phi0 = (1 + q) * mu * (1 + e_n) / (q * (1 - e_t));
      edmd_contact c;
      edmd_contact_init (&c, e_n, e_t, mu, q, r, 1);
      for (int side = -1; side <= 1; side += 2)
        {
          double ratio = phi0 * (1 + side * 1e-6);
          /* n = x: g_n = vx_i - vx_j = 1, g_t = vy_i - vy_j = ratio. */
          double vxi = 1, vyi = ratio, wi = 0, vxj = 0, vyj = 0, wj = 0;
          edmd_impulse imp;
          edmd_collide_rough (&c, 1, 0, &vxi, &vyi, &wi, &vxj, &vyj, &wj, &imp);
          ck_assert_int_eq (imp.sliding, side > 0);
        }
    }
}
END_TEST

/* Elastic limits conserve energy to round-off: smooth (e_t = 1) and
 * perfectly rough (e_t = -1, never sliding), and the smooth rule. */
START_TEST (elastic_limits)
{
  gsl_rng *rng = gsl_rng_alloc (gsl_rng_mt19937);
  for (int trial = 0; trial < 2000; trial++)
    {
      double e_t = (trial & 1) ? 1.0 : -1.0, r = 1, q = 0.5;
      edmd_contact c;
      edmd_contact_init (&c, 1, e_t, 1e9, q, r, 1);
      pair_state s, s0;
      double nx, ny;
      random_pair (rng, r, &s, &nx, &ny);
      s0 = s;
      edmd_impulse imp;
      edmd_collide_rough (&c, nx, ny, &s.vx[0], &s.vy[0], &s.w[0],
                          &s.vx[1], &s.vy[1], &s.w[1], &imp);
      ck_assert_double_eq_tol (energy (&s, 1, q), energy (&s0, 1, q), ROUNDOFF * 100);
      ck_assert_double_eq_tol (imp.loss, 0, ROUNDOFF * 100);
      /* Smooth rule, spins untouched. */
      s = s0;
      edmd_collide_smooth (&c, nx, ny, &s.vx[0], &s.vy[0], &s.vx[1], &s.vy[1], &imp);
      ck_assert_double_eq_tol (energy (&s, 1, q), energy (&s0, 1, q), ROUNDOFF * 100);
      ck_assert_double_eq (s.w[0], s0.w[0]);
    }
  gsl_rng_free (rng);
}
END_TEST

/* Smooth inelastic pair: momentum, g_n' = -e_n g_n, tangential relative
 * velocity unchanged, loss (m/4)(1-e_n^2) g_n^2. */
START_TEST (smooth_pair)
{
  gsl_rng *rng = gsl_rng_alloc (gsl_rng_mt19937);
  for (int trial = 0; trial < 5000; trial++)
    {
      double e_n = uniform (rng, 0, 1), r = 1;
      edmd_contact c;
      edmd_contact_init (&c, e_n, 1, 0, 0.5, r, 1);
      pair_state s, s0;
      double nx, ny, gn, gt, gn1, gt1;
      random_pair (rng, r, &s, &nx, &ny);
      s.w[0] = s.w[1] = 0;
      s0 = s;
      contact_velocity (&s, r, nx, ny, &gn, &gt);
      edmd_impulse imp;
      edmd_collide_smooth (&c, nx, ny, &s.vx[0], &s.vy[0], &s.vx[1], &s.vy[1], &imp);
      contact_velocity (&s, r, nx, ny, &gn1, &gt1);
      ck_assert_double_eq_tol (s.vx[0] + s.vx[1], s0.vx[0] + s0.vx[1], ROUNDOFF * 10);
      ck_assert_double_eq_tol (s.vy[0] + s.vy[1], s0.vy[0] + s0.vy[1], ROUNDOFF * 10);
      ck_assert_double_eq_tol (gn1, -e_n * gn, ROUNDOFF * 10);
      ck_assert_double_eq_tol (gt1, gt, ROUNDOFF * 10);
      ck_assert_double_eq_tol (imp.loss, 0.25 * (1 - e_n * e_n) * gn * gn, ROUNDOFF * 100);
      ck_assert_double_eq_tol (energy (&s0, 1, 0) - energy (&s, 1, 0), imp.loss, ROUNDOFF * 100);
    }
  gsl_rng_free (rng);
}
END_TEST

/* Wall disk (infinite mass, no spin, moving at u): in the wall's frame
 * g_n' = -e_n g_n, g_t' = e_t g_t when sticking, the disk's angular
 * momentum about the contact point is conserved (the impulse acts there),
 * and the loss equals the drop of kinetic energy in the wall's frame. */
static int
wall_disk_check (gsl_rng *rng, const edmd_contact *c, const coefficients *k)
{
  double m = 1, r = k->r, inertia = k->inertia;
  double ux = uniform (rng, -5, 5);
  pair_state s;
  double nx, ny;
  random_pair (rng, r, &s, &nx, &ny);
  /* j is the wall disk: make the relative velocity approach. */
  double vx = s.vx[0], vy = s.vy[0], w = s.w[0];
  double gn = (vx - ux) * nx + vy * ny;
  if (gn <= 0.1)
    {
      vx += (0.2 - gn) * nx;
      vy += (0.2 - gn) * ny;
      gn = (vx - ux) * nx + vy * ny;
    }
  double tx = -ny, ty = nx;
  double gt = (vx - ux) * tx + vy * ty + r * w;
  double e0 = 0.5 * m * ((vx - ux) * (vx - ux) + vy * vy) + 0.5 * inertia * w * w;
  /* angular momentum about the contact point c = r_i + r n (wall frame) */
  double l0 = m * (-r * nx * vy + r * ny * (vx - ux)) + inertia * w;
  edmd_impulse imp;
  edmd_collide_wall (c, nx, ny, ux, 0, &vx, &vy, &w, &imp);
  double gn1 = (vx - ux) * nx + vy * ny;
  double gt1 = (vx - ux) * tx + vy * ty + r * w;
  double e1 = 0.5 * m * ((vx - ux) * (vx - ux) + vy * vy) + 0.5 * inertia * w * w;
  double l1 = m * (-r * nx * vy + r * ny * (vx - ux)) + inertia * w;
  ck_assert_double_eq_tol (gn1, -k->e_n * gn, ROUNDOFF * 10);
  ck_assert_double_eq_tol (l1, l0, ROUNDOFF * 100);
  ck_assert_double_eq_tol (imp.loss * m, e0 - e1, ROUNDOFF * 100);
  if (imp.sliding)
    ck_assert_double_eq_tol (fabs (imp.j_t), k->mu * imp.j_n, ROUNDOFF * 10);
  else
    ck_assert_double_eq_tol (gt1, k->e_t * gt, ROUNDOFF * 10);
  return imp.sliding;
}

START_TEST (wall_disk_rule)
{
  gsl_rng *rng = gsl_rng_alloc (gsl_rng_mt19937);
  over_random_contacts (rng, 0, wall_disk_check);
  /* Elastic wall collisions, smooth and perfectly rough, conserve the
   * energy in the wall's frame. */
  for (int trial = 0; trial < 2000; trial++)
    {
      double e_t = (trial & 1) ? 1.0 : -1.0, q = 0.5, r = 1, ux = 5;
      edmd_contact c;
      edmd_contact_init (&c, 1, e_t, 1e9, q, r, 0);
      double phi = uniform (rng, 0, 2 * M_PI), nx = cos (phi), ny = sin (phi);
      double vx = ux + 2 * nx + uniform (rng, -1, 1) * ny;
      double vy = 2 * ny - uniform (rng, -1, 1) * nx, w = uniform (rng, -2, 2);
      double e0 = (vx - ux) * (vx - ux) + vy * vy + q * w * w;
      edmd_impulse imp;
      edmd_collide_wall (&c, nx, ny, ux, 0, &vx, &vy, &w, &imp);
      double e1 = (vx - ux) * (vx - ux) + vy * vy + q * w * w;
      ck_assert_double_eq_tol (e1, e0, ROUNDOFF * 100);
    }
  gsl_rng_free (rng);
}
END_TEST

/* The paper's printed rule (eqs. 1-8: j gets "+ j_t/m r_t", omega_j'
 * built from omega_i, v_t with "omega_j + omega_j") breaks momentum
 * conservation; the corrected rule agrees with its update of disk i for
 * q = 2/5, r = m = 1 whenever the spins are equal (where the v_t slip is
 * invisible).  See doc/errata.md, "Collision rule". */
START_TEST (paper_rule_slips)
{
  double e_n = 0.8, e_t = -0.3, mu = 0.2, r = 1;
  double nx = 0.6, ny = 0.8, tx = -ny, ty = nx;
  double vxi = 1.5, vyi = 0.3, wi = 0.4, vxj = -0.5, vyj = 0.2, wj = 0.4;
  /* The printed rule, literally (sticking branch, j_t = (e_t-1)/7 v_t). */
  double gn = (vxi - vxj) * nx + (vyi - vyj) * ny;
  double vt = (vxi - vxj) * tx + (vyi - vyj) * ty + r * (wj + wj);
  double jt = (e_t - 1) / 7 * vt;
  ck_assert (fabs (vt / gn) <= 3.5 * mu * (1 + e_n) / (1 - e_t));
  double pvxi = vxi - (1 + e_n) / 2 * gn * nx + jt * tx;
  double pvyi = vyi - (1 + e_n) / 2 * gn * ny + jt * ty;
  double pvxj = vxj + (1 + e_n) / 2 * gn * nx + jt * tx;
  double pvyj = vyj + (1 + e_n) / 2 * gn * ny + jt * ty;
  /* momentum of the printed rule is off by 2 j_t t */
  ck_assert (fabs (pvxi + pvxj - vxi - vxj) > 1e-3);
  ck_assert (fabs (pvyi + pvyj - vyi - vyj) > 1e-3);
  /* the corrected rule with Walton's q = 2/5 gives the same disk i */
  edmd_contact c;
  edmd_contact_init (&c, e_n, e_t, mu, 0.4, r, 1);
  edmd_impulse imp;
  edmd_collide_rough (&c, nx, ny, &vxi, &vyi, &wi, &vxj, &vyj, &wj, &imp);
  ck_assert_int_eq (imp.sliding, 0);
  ck_assert_double_eq_tol (vxi, pvxi, ROUNDOFF);
  ck_assert_double_eq_tol (vyi, pvyi, ROUNDOFF);
  ck_assert_double_eq_tol (vxi + vxj, 1.5 - 0.5, ROUNDOFF);
}
END_TEST

int
main (void)
{
  Suite *s = suite_create ("collide");
  TCase *tc = tcase_create ("rules");
  tcase_add_test (tc, rough_pair_invariants);
  tcase_add_test (tc, sliding_threshold);
  tcase_add_test (tc, elastic_limits);
  tcase_add_test (tc, smooth_pair);
  tcase_add_test (tc, wall_disk_rule);
  tcase_add_test (tc, paper_rule_slips);
  suite_add_tcase (s, tc);
  return check_run (s);
}
