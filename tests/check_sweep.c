/* Sweeps over scene keys (src/sweep.h): the product of the values in
 * order (first key slowest), integer ranges, the runs' names and scenes,
 * the slices of a job array, and the refusals -- a bad key or value with
 * the scene file's message, a key twice, a bad range, two runs of one
 * name -- that leave the sweep as it was. */
#include <config.h>
#include <check.h>
#include "check_main.h"
#include <stdlib.h>
#include <string.h>
#include "scene.h"
#include "scene_testlib.h"
#include "sweep.h"

static const char cell[] =
  "[box]\nLx = 40\nLy = 40\n[particles]\nN = 240\n"
  "[collisions]\ne_n = 0.8\ne_t = -0.3\nmu = 0.2\n[walls]\nU = 5\n[run]\ntime = 10\n";

static sweep *
sweep_of (const char *const *vary, size_t n)
{
  couette_status st;
  couette_status_clear (&st);
  couette_scene *base = test_scene (cell);
  sweep *s = sweep_alloc (base, &st);
  scene_free (base);
  ck_assert_msg (s != NULL, "%s", st.msg);
  for (size_t k = 0; k < n; k++)
    ck_assert_msg (sweep_add (s, vary[k], &st) == 0, "%s: %s", vary[k], st.msg);
  return s;
}

START_TEST (test_product_in_order)
{
  const char *vary[] = { "collisions.e_n=0.7,0.9", "init.seed=3..5" };
  sweep *s = sweep_of (vary, 2);
  ck_assert_uint_eq (sweep_runs (s), 6);
  ck_assert_uint_eq (sweep_keys (s), 2);
  ck_assert_str_eq (sweep_key (s, 1), "init.seed");
  static const char *const names[] = { "e_n=0.7,seed=3", "e_n=0.7,seed=4", "e_n=0.7,seed=5",
                                       "e_n=0.9,seed=3", "e_n=0.9,seed=4", "e_n=0.9,seed=5" };
  for (size_t i = 0; i < 6; i++)
    ck_assert_str_eq (sweep_name (s, i), names[i]);
  ck_assert_str_eq (sweep_value (s, 4, 0), "0.9");
  ck_assert_str_eq (sweep_value (s, 4, 1), "4");
  couette_status st;
  couette_status_clear (&st);
  couette_scene *r = sweep_scene (s, 4, &st);
  ck_assert_msg (r != NULL, "%s", st.msg);
  ck_assert_double_eq (r->gas.e_n, 0.9);
  ck_assert_uint_eq (r->seed, 4);
  ck_assert_double_eq (r->lx, 40);    /* the rest as in the base scene */
  ck_assert_ptr_nonnull (strstr (r->text, "e_n = 0.9"));
  scene_free (r);
  sweep_free (s);
}
END_TEST

START_TEST (test_same_short_names_keep_sections)
{
  const char *vary[] = { "collisions.e_n=0.7", "walls.e_n=0.5,1" };
  sweep *s = sweep_of (vary, 2);
  ck_assert_str_eq (sweep_name (s, 1), "collisions.e_n=0.7,walls.e_n=1");
  sweep_free (s);
}
END_TEST

START_TEST (test_slices_cover_each_run_once)
{
  for (size_t tasks = 1; tasks <= 4; tasks++)
    for (size_t i = 0; i < 10; i++)
      {
        int in = 0;
        for (size_t t = 0; t < tasks; t++)
          in += sweep_in_slice (i, t, tasks);
        ck_assert_int_eq (in, 1);
      }
  ck_assert (sweep_in_slice (5, 1, 4) && !sweep_in_slice (5, 0, 4));
}
END_TEST

/* VARY refused with a message holding WANT; the sweep keeps its runs. */
static void
refused (const char *vary, const char *want)
{
  const char *ok[] = { "init.seed=1,2" };
  sweep *s = sweep_of (ok, 1);
  couette_status st;
  couette_status_clear (&st);
  ck_assert_int_eq (sweep_add (s, vary, &st), COUETTE_EINVAL);
  ck_assert_msg (strstr (st.msg, want) != NULL, "%s: message '%s' lacks '%s'", vary,
                 st.msg, want);
  ck_assert_uint_eq (sweep_runs (s), 2);
  ck_assert_str_eq (sweep_name (s, 1), "seed=2");
  sweep_free (s);
}

START_TEST (test_refusals)
{
  refused ("collisions.e_n=0.7,2", "collisions.e_n: 2 is out of range");
  refused ("collisions.nonsense=1", "nonsense");
  refused ("init.seed=3", "init.seed is varied twice");
  refused ("run.time=5..2", "allowed an integer range A..B");
  refused ("run.time=1..x", "allowed an integer range A..B");
  refused ("e_n=0.7", "allowed section.key=VALUES");
  refused ("collisions.e_n=", "no values");
  refused ("init.placement=random,random", "would both be named");
}
END_TEST

static Suite *
sweep_suite (void)
{
  Suite *s = suite_create ("sweep");
  TCase *tc = tcase_create ("sweep");
  tcase_add_test (tc, test_product_in_order);
  tcase_add_test (tc, test_same_short_names_keep_sections);
  tcase_add_test (tc, test_slices_cover_each_run_once);
  tcase_add_test (tc, test_refusals);
  suite_add_tcase (s, tc);
  return s;
}

int
main (void)
{
  return check_run (sweep_suite ());
}
