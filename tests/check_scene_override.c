/* One key of a scene set from outside its file (src/scene_override.h):
 * replaced in place, added in its section, validated like the file, and
 * a failed assignment leaves the scene as it was. */
#include <config.h>
#include <check.h>
#include "check_main.h"
#include <string.h>
#include "scene.h"
#include "scene_override.h"
#include "scene_testlib.h"

static const char cell[] =
  "[box]\nLx = 40\nLy = 40\n"
  "[particles]\nN = 240\n"
  "[collisions]\ne_n = 0.8 ; inline comment\ne_t = -0.3\nmu = 0.2\n"
  "[walls]\nU = 5\n"
  "[run]\ntime = 10";   /* no final newline: an added key starts a line */

/* Apply ASSIGNMENT expecting failure; return the message, and check that
 * the scene kept its text. */
static const char *
override_error (couette_scene *s, const char *assignment)
{
  static couette_status st;
  char *before = strdup (s->text);
  couette_status_clear (&st);
  ck_assert_int_eq (scene_override_apply (s, assignment, &st), COUETTE_EINVAL);
  ck_assert_str_eq (s->text, before);
  free (before);
  return st.msg;
}

/* The same, and the message contains PART. */
static void
override_error_has (couette_scene *s, const char *assignment, const char *part)
{
  const char *m = override_error (s, assignment);
  ck_assert_msg (strstr (m, part) != NULL, "'%s' does not contain '%s'", m, part);
}

static void
override_ok (couette_scene *s, const char *assignment)
{
  couette_status st;
  couette_status_clear (&st);
  ck_assert_msg (scene_override_apply (s, assignment, &st) == 0, "%s: %s",
                 assignment, st.msg);
}

START_TEST (test_replace_in_place)
{
  couette_scene *s = test_scene (cell);
  override_ok (s, "collisions.e_n=0.9");
  ck_assert_double_eq (s->gas.e_n, 0.9);
  /* walls.e_n defaults to the gas value, so it follows the new one */
  ck_assert_double_eq (s->wall.e_n, 0.9);
  /* the key's own line, so the other lines keep their numbers */
  ck_assert_ptr_nonnull (strstr (s->text, "[collisions]\ne_n = 0.9\ne_t"));
  ck_assert_ptr_null (strstr (s->text, "0.8"));
  override_ok (s, " particles . N = 100 ");
  ck_assert_uint_eq (s->n, 100);
  scene_free (s);
}
END_TEST

START_TEST (test_add_missing_key)
{
  couette_scene *s = test_scene (cell);
  override_ok (s, "init.seed=7");
  override_ok (s, "walls.e_n=0.5");
  ck_assert_uint_eq (s->seed, 7);
  ck_assert_double_eq (s->wall.e_n, 0.5);
  ck_assert_double_eq (s->gas.e_n, 0.8);
  ck_assert_ptr_nonnull (strstr (s->text, "time = 10\n[init]\nseed = 7\n"
                                          "[walls]\ne_n = 0.5\n"));
  /* a key given once by the file and once by an assignment is one key */
  override_ok (s, "init.seed=8");
  ck_assert_uint_eq (s->seed, 8);
  ck_assert_ptr_null (strstr (s->text, "seed = 7"));
  scene_free (s);
}
END_TEST

START_TEST (test_errors_name_the_assignment)
{
  couette_scene *s = test_scene (cell);
  override_error_has (s, "collisions.e_n=2", "collisions.e_n=2: (test scene):7: "
                      "collisions.e_n: 2 is out of range; allowed: a number "
                      "in [0, 1]");
  override_error_has (s, "box.Lx=wide", "box.Lx=wide: (test scene):2: box.Lx: "
                      "'wide' is not a number");
  override_error_has (s, "box.depth=3", "box.depth=3: (test scene):15: "
                      "box.depth: unknown key; [box] allows: Lx, Ly, periodic");
  override_error_has (s, "colisions.e_n=0.5", "unknown section [colisions]");
  /* cross-key rules too: the file gives N, so not area_fraction */
  override_error_has (s, "particles.area_fraction=0.3",
                      "given together with particles.area_fraction");
  override_error_has (s, "e_n=0.5", "e_n=0.5: not an assignment; allowed: "
                      "section.key=value");
  override_error_has (s, "collisions.e_n", "not an assignment");
  override_error_has (s, ".e_n=1", "not an assignment");
  override_error_has (s, "collisions.e_n=", "the value is empty");
  override_error_has (s, "collisions.e_n=0.5\n[box]", "spans lines");
  /* the failures left the scene whole */
  ck_assert_double_eq (s->gas.e_n, 0.8);
  ck_assert_uint_eq (s->n, 240);
  scene_free (s);
}
END_TEST

/* Keys valid only together: placement = restart needs its restart_file,
 * and a restart_file is refused without it, so neither can come first one
 * assignment at a time; all at once, in either order, they are one valid
 * scene, and a failure among them leaves the scene as it was. */
START_TEST (test_assignments_together)
{
  const char *pair[2][2] = {
    { "init.placement=restart", "init.restart_file=base.h5" },
    { "init.restart_file=base.h5", "init.placement=restart" },
  };
  for (int k = 0; k < 2; k++)
    {
      couette_scene *s = test_scene (cell);
      couette_status st;
      couette_status_clear (&st);
      ck_assert_int_eq (scene_override_apply (s, pair[k][0], &st), COUETTE_EINVAL);
      couette_scene *t = test_scene (cell);
      ck_assert_int_eq (scene_override_apply_all (t, pair[k], 2, &st), 0);
      ck_assert_int_eq (t->placement, SCENE_PLACE_RESTART);
      scene_free (s);
      scene_free (t);
    }
  couette_scene *s = test_scene (cell);
  char *before = strdup (s->text);
  const char *bad[] = { "collisions.e_n=0.5", "collisions.e_n=2" };
  couette_status st;
  ck_assert_int_eq (scene_override_apply_all (s, bad, 2, &st), COUETTE_EINVAL);
  ck_assert_str_eq (s->text, before);
  free (before);
  scene_free (s);
}
END_TEST

/* A value may be as long as a file name in a deep folder; a line longer
 * than libinih reads is refused with its line named, not cut in two. */
START_TEST (test_long_values)
{
  char path[160], assignment[200], overlong[400];
  memset (path, 'd', sizeof path - 1);
  path[0] = '/';
  path[sizeof path - 1] = '\0';
  snprintf (assignment, sizeof assignment, "init.restart_file=%s", path);
  const char *pair[] = { "init.placement=restart", assignment };
  couette_status st;
  couette_status_clear (&st);
  couette_scene *s = test_scene (cell);
  ck_assert_msg (scene_override_apply_all (s, pair, 2, &st) == 0, "%s", st.msg);
  ck_assert_str_eq (s->restart_file, path);
  scene_free (s);

  memset (path, 'd', sizeof path - 1);
  snprintf (overlong, sizeof overlong, "init.restart_file=/%s%s", path, path);
  pair[1] = overlong;
  s = test_scene (cell);
  ck_assert_int_eq (scene_override_apply_all (s, pair, 2, &st), COUETTE_EINVAL);
  ck_assert_msg (strstr (st.msg, ":17: the line is longer than") != NULL, "%s", st.msg);
  scene_free (s);
}
END_TEST

START_TEST (test_same_as_written_file)
{
  /* an assignment gives the scene the file with that value would give */
  couette_scene *s = test_scene (cell);
  couette_scene *f = test_scene ("[box]\nLx = 40\nLy = 40\nperiodic = x\n"
                                 "[particles]\nN = 240\n"
                                 "[collisions]\ne_n = 0.8\ne_t = -0.3\n"
                                 "mu = 0.4\n[walls]\nU = 5\n"
                                 "[run]\ntime = 10\n");
  scene_field_table a, b;
  override_ok (s, "collisions.mu=0.4");
  override_ok (s, "box.periodic=x");
  scene_fields (s, &a);
  scene_fields (f, &b);
  ck_assert_uint_eq (a.n, b.n);
  for (size_t i = 0; i < a.n; i++)
    {
      ck_assert_str_eq (a.name[i], b.name[i]);
      if (a.f[i].type == FIELD_SCALAR)
        ck_assert_msg (a.value[i] == b.value[i], "%s: %g != %g", a.name[i],
                       a.value[i], b.value[i]);
    }
  ck_assert_double_eq (s->wall.mu, 0.4);
  scene_free (s);
  scene_free (f);
}
END_TEST

static Suite *
scene_override_suite (void)
{
  Suite *s = suite_create ("scene_override");
  TCase *tc = tcase_create ("core");
  tcase_add_test (tc, test_replace_in_place);
  tcase_add_test (tc, test_add_missing_key);
  tcase_add_test (tc, test_errors_name_the_assignment);
  tcase_add_test (tc, test_same_as_written_file);
  tcase_add_test (tc, test_assignments_together);
  tcase_add_test (tc, test_long_values);
  suite_add_tcase (s, tc);
  return s;
}

int
main (void)
{
  return check_run (scene_override_suite ());
}
