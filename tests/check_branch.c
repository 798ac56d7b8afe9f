/* couette: continuation of steady branches (src/kinetic/branch.c).  The
 * Enskog gas of the paper's cell has one branch point on its symmetric
 * branch, where a stable banded branch leaves it (a supercritical
 * pitchfork); the dense gas has none above its cold end; every point of a
 * branch is a steady state; bad ranges are refused. */
#include <config.h>
#include <check.h>
#include "check_main.h"
#include "kinetic_testlib.h"
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "kinetic/branch.h"
#include "kinetic/global_scan.h"
#include "status.h"

#define MAX_POINTS 1024

typedef struct
{
  size_t n;
  branch_point pt[MAX_POINTS];
  double worst_residual;   /* the largest |F| of the states reported */
} record;


/* keeps the points; measures each state's residual on its own grid */
static int
keep (const branch_point *pt, const steady_problem *p, const steady_state *s,
      void *data)
{
  record *r = data;
  couette_status st;
  steady_workspace *w = steady_alloc (s->n, &st);
  double *f = malloc ((3 * s->n + 1) * sizeof *f);
  size_t i;
  ck_assert (w && f);
  ck_assert_int_eq (steady_residual (w, p, s, f, &st), 0);
  for (i = 0; i < 3 * s->n + 1; i++)
    r->worst_residual = fmax (r->worst_residual, fabs (f[i]));
  free (f);
  steady_free (w);
  if (r->n < MAX_POINTS)
    r->pt[r->n++] = *pt;
  return 0;
}

static record *
run (const constitutive_type *law, double from, double to, int spectrum)
{
  record *r = calloc (1, sizeof *r);
  steady_problem p = paper_problem (law, from, PAPER_WIDTH);
  branch_options o;
  couette_status st;
  branch_options_default (&o);
  o.from = from;
  o.to = to;
  o.spectrum = spectrum;
  ck_assert_ptr_nonnull (r);
  ck_assert_msg (branch_continue (&p, 33, &o, keep, r, &st) == 0, "%s",
                 st.msg);
  return r;
}

static size_t
count_kind (const record *r, int branch, branch_point_kind kind)
{
  size_t i, k = 0;
  for (i = 0; i < r->n; i++)
    k += r->pt[i].branch == branch && r->pt[i].kind == kind;
  return k;
}

START_TEST (enskog_pitchfork)
{
  /* One branch point on the symmetric branch between e_n = 0.99 and 0.9,
     at the e_n where the global analysis' least stable k_x = 0 mode
     changes sign (global_critical_en): two independent computations, the
     determinant of the steady Jacobian located by bisection to 1e-12 of a
     step, and the eigenvalue of the dynamics bisected to 1e-8 in
     log(1 - e_n) with the neutral filter limiting it near the crossing
     (global_scan.h): measured 0.9501259659 and 0.9501259627; asserted
     1e-7 of (1 - e_n) = 5e-9. */
  record *r = run (&constitutive_enskog, 0.99, 0.9, 0);
  steady_problem p = paper_problem (&constitutive_enskog, 0.9,
                                    PAPER_WIDTH);
  global_mode mode;
  couette_status st;
  double e_branch = NAN, e_global, e_scanned;
  size_t i;
  int found;
  ck_assert_uint_eq (count_kind (r, 0, BRANCH_POINT_BIFURCATION), 1);
  ck_assert_uint_eq (count_kind (r, 0, BRANCH_POINT_UNRESOLVED), 0);
  for (i = 0; i < r->n; i++)
    if (r->pt[i].kind == BRANCH_POINT_BIFURCATION)
      e_branch = r->pt[i].e_n;
  ck_assert_msg (global_critical_en (&p, 33, 0.0, 0.9, 0.99, &e_global,
                                     &found, &e_scanned, &mode, &st) == 0,
                 "%s", st.msg);
  ck_assert_int_eq (found, 1);
  ck_assert_int_eq (mode.parity, GLOBAL_ODD);
  ck_assert_double_le (fabs (e_branch - e_global), 1e-7 * (1 - e_global));
  /* every reported state solves the equations: the corrector stops at
     1e-10 relative steps, so |F| (rows scaled to O(1)) is below about
     1e-9 (measured 1e-12); asserted 1e-8 */
  ck_assert_double_le (r->worst_residual, 1e-8);
  free (r);
}
END_TEST

START_TEST (enskog_banded_branch)
{
  /* The branch that leaves the branch point exists below it (e_n <
     e_c: supercritical), its asymmetry grows as e_n falls, it is stable
     (the least stable global eigenvalue at k_x = 0 is positive, away from
     the branch point where it starts at 0), and the symmetric branch below
     e_c is unstable (negative) -- an exchange of stability.  The branch
     ends where its band reaches close packing (nu_max = 0.9069, measured
     at e_n = 0.8815). */
  record *r = run (&constitutive_enskog, 0.99, 0.85, 1);
  double e_c = NAN, last_a = 0;
  size_t i, on_branch = 0;
  for (i = 0; i < r->n; i++)
    if (r->pt[i].branch == 0 && r->pt[i].kind == BRANCH_POINT_BIFURCATION)
      e_c = r->pt[i].e_n;
  ck_assert (isfinite (e_c));
  for (i = 0; i < r->n; i++)
    {
      const branch_point *pt = r->pt + i;
      if (pt->kind != BRANCH_POINT_REGULAR || !pt->has_spectrum)
        continue;
      if (pt->branch == 1)
        {
          ck_assert_double_le (pt->e_n, e_c + 1e-9);
          /* |A| grows down the branch: the steps are ordered */
          ck_assert_double_ge (fabs (pt->asymmetry), last_a - 1e-12);
          last_a = fabs (pt->asymmetry);
          /* stable where the band is developed: |A| > 0.02 keeps the
             eigenvalue that crosses at e_c (which grows like A^2) well
             above round-off */
          if (last_a > 0.02)
            ck_assert_double_gt (creal (pt->least), 0);
          on_branch++;
        }
      else if (pt->branch == 0 && pt->e_n < e_c - 1e-3)
        ck_assert_double_lt (creal (pt->least), 0);
      else if (pt->branch == 0 && pt->e_n > e_c + 1e-3)
        ck_assert_double_gt (creal (pt->least), 0);
    }
  ck_assert_uint_ge (on_branch, 5);
  ck_assert_double_gt (last_a, 0.3);
  ck_assert_uint_eq (count_kind (r, 1, BRANCH_POINT_END), 1);
  for (i = 0; i < r->n; i++)
    if (r->pt[i].branch == 1 && r->pt[i].kind == BRANCH_POINT_END)
      ck_assert_double_gt (r->pt[i].nu_max, 0.9);
  free (r);
}
END_TEST

START_TEST (dense_no_bifurcation)
{
  /* The paper's relations: no steady bifurcation on the symmetric branch
     from e_n = 0.9999 down to 0.7 (the Hopf point of the odd mode at
     0.7565 is not one: a complex pair crosses, det J keeps its sign), and
     the branch stays symmetric (|A| at round-off, measured 1e-12). */
  record *r = run (&constitutive_dense, 0.9999, 0.7, 0);
  size_t i;
  ck_assert_uint_ge (r->n, 10);
  ck_assert_uint_eq (count_kind (r, 0, BRANCH_POINT_BIFURCATION), 0);
  ck_assert_uint_eq (count_kind (r, 0, BRANCH_POINT_FOLD), 0);
  for (i = 0; i < r->n; i++)
    {
      ck_assert_int_eq (r->pt[i].branch, 0);
      ck_assert_double_le (fabs (r->pt[i].asymmetry), 1e-9);
      ck_assert_int_eq (r->pt[i].det_sign, r->pt[0].det_sign);
    }
  /* it reaches the end of the range: the last e_n is within one step
     (at most 0.2 in -log(1 - e_n)) of 0.7 */
  ck_assert_double_le (-log1p (-r->pt[r->n - 1].e_n), -log1p (-0.7) + 0.2);
  free (r);
}
END_TEST

START_TEST (cold_end_unresolved)
{
  /* Below e_n = 0.6 the dense state's centre is cold and dense (nu -> 0.88,
     T ~ 1e-4): on 33 points, followed from 0.9999, det J changes sign
     twice (measured at 0.582 and 0.540), but not on the check grid of 49
     points, and 65 points show no sign change at all: the points are
     flagged unresolved and no branch is followed from them.  (Whether the
     33-point artefact shows depends on where the steps fall; this path
     shows it.) */
  record *r = run (&constitutive_dense, 0.9999, 0.5, 0);
  size_t i;
  ck_assert_uint_ge (count_kind (r, 0, BRANCH_POINT_UNRESOLVED), 1);
  ck_assert_uint_eq (count_kind (r, 0, BRANCH_POINT_BIFURCATION), 0);
  for (i = 0; i < r->n; i++)
    ck_assert_int_eq (r->pt[i].branch, 0);
  free (r);
}
END_TEST

/* branch_continue refuses O with COUETTE_EINVAL, naming NAMES where given. */
static void
assert_refused (const steady_problem *p, const branch_options *o,
                const char *names)
{
  couette_status st;
  ck_assert_int_eq (branch_continue (p, 33, o, NULL, NULL, &st),
                    COUETTE_EINVAL);
  if (names)
    ck_assert_ptr_nonnull (strstr (st.msg, names));
}

START_TEST (bad_options)
{
  steady_problem p = paper_problem (&constitutive_dense, 0.9, PAPER_WIDTH);
  branch_options o;
  branch_options_default (&o);
  o.to = o.from;
  assert_refused (&p, &o, "e_n");
  branch_options_default (&o);
  o.to = 1.2;
  assert_refused (&p, &o, NULL);
  branch_options_default (&o);
  o.parameter = BRANCH_AREA;
  o.from = 0.3;
  o.to = 0.95;
  assert_refused (&p, &o, "area fraction");
  branch_options_default (&o);
  o.step = 0;
  assert_refused (&p, &o, NULL);
}
END_TEST

int
main (void)
{
  Suite *s = suite_create ("branch");
  TCase *tc = tcase_create ("continuation");
  tcase_set_timeout (tc, 120);
  tcase_add_test (tc, enskog_pitchfork);
  tcase_add_test (tc, enskog_banded_branch);
  tcase_add_test (tc, dense_no_bifurcation);
  tcase_add_test (tc, cold_end_unresolved);
  tcase_add_test (tc, bad_options);
  suite_add_tcase (s, tc);
  return check_run (s);
}
