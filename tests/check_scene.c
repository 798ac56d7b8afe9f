/* Scene files: defaults, derived quantities, and every kind of bad input
 * giving "FILE:LINE: section.key: ..." with the right line. */
#include <config.h>
#include <check.h>
#include "check_main.h"
#include <math.h>
#include <stdlib.h>
#include <string.h>
#include "scene.h"
#include "scene_testlib.h"

static const char good[] =
  "[box]\nLx = 40\nLy = 40\n"
  "[particles]\nN = 240\n"
  "[collisions]\ne_n = 0.8\ne_t = -0.3\nmu = 0.2\n"
  "[walls]\nU = 5\n"
  "[run]\ntime = 10\n";

/* Parse TEXT expecting failure; return the message. */
static const char *
parse_error (const char *text)
{
  static couette_status st;
  couette_scene *s;
  couette_status_clear (&st);
  s = scene_parse (text, "t.ini", &st);
  ck_assert_ptr_null (s);
  ck_assert_int_eq (st.code, COUETTE_EINVAL);
  return st.msg;
}

/* Parse TEXT expecting failure with a message that contains PART. */
static void
parse_error_has (const char *text, const char *part)
{
  const char *m = parse_error (text);
  ck_assert_msg (strstr (m, part) != NULL, "'%s' does not contain '%s'", m, part);
}

START_TEST (test_good_scene_defaults)
{
  couette_scene *s = test_scene (good);
  ck_assert_uint_eq (s->n, 240);
  ck_assert_double_eq (s->radius, 1.0);
  /* touching wall disks by default: spacing = sigma */
  ck_assert_double_eq (s->wall_spacing, 2.0);
  ck_assert_uint_eq (scene_wall_disks (s), 20);
  ck_assert_int_eq (s->has_backstop, 0);
  /* wall contact defaults to the gas values */
  ck_assert_double_eq (s->wall.e_n, 0.8);
  ck_assert_double_eq (s->wall.e_t, -0.3);
  ck_assert_double_eq (s->wall.mu, 0.2);
  /* the paper's quoted 0.49 for N = 240 (see scene.h) */
  ck_assert_double_eq_tol (s->area_fraction, 240 * M_PI / (40 * 38.5), 1e-14);
  ck_assert_double_eq (scene_wall_speed (s, 0), -5.0);
  ck_assert_double_eq (scene_wall_speed (s, 1), 5.0);
  ck_assert_str_eq (s->text, good);
  scene_free (s);
}
END_TEST

START_TEST (test_area_fraction_sets_n)
{
  couette_scene *s = test_scene ("[box]\nLx = 20\nLy = 20\n"
                                 "[particles]\narea_fraction = 0.426\n"
                                 "[collisions]\ne_n = 0.8\n[walls]\nU = 5\n"
                                 "[run]\ntime = 1\n");
  /* the paper's N = 50 in 20 x 20 */
  ck_assert_uint_eq (s->n, 50);
  scene_free (s);
}
END_TEST

START_TEST (test_frame_lower_at_rest)
{
  couette_scene *s = test_scene ("[box]\nLx = 40\nLy = 40\n[particles]\nN = 10\n"
                                 "[collisions]\ne_n = 0.9\n[walls]\nU = 5\n"
                                 "frame = lower_at_rest\n[run]\ntime = 1\n");
  ck_assert_double_eq (scene_wall_speed (s, 0), 0.0);
  ck_assert_double_eq (scene_wall_speed (s, 1), 10.0);
  scene_free (s);
}
END_TEST

START_TEST (test_unknown_section)
{
  const char *m = parse_error ("[box]\nLx = 40\n[walz]\nU = 5\n");
  ck_assert_str_eq (m, "t.ini:3: [walz]: unknown section [walz]; allowed: "
                    "[box], [particles], [collisions], [walls], [init], "
                    "[run], [observe]");
}
END_TEST

START_TEST (test_unknown_key)
{
  parse_error_has ("[box]\nLx = 40\nLz = 3\n",
                   "t.ini:3: box.Lz: unknown key; [box] "
                   "allows: Lx, Ly, periodic");
}
END_TEST

START_TEST (test_missing_required)
{
  /* no run.time: reported at the end of the file */
  const char *m = parse_error ("[box]\nLx = 40\nLy = 40\n[particles]\nN = 10\n"
                               "[collisions]\ne_n = 0.9\n[walls]\nU = 5\n");
  ck_assert_str_eq (m, "t.ini:9: run.time: missing; required: a number > 0");
  parse_error_has ("[box]\nLx = 40\nLy = 40\n[collisions]\ne_n = 0.9\n"
                   "[walls]\nU = 5\n[run]\ntime = 1\n",
                   "particles.N: missing");
}
END_TEST

START_TEST (test_wrong_type)
{
  const char *m = parse_error ("[box]\nLx = forty\n");
  ck_assert_str_eq (m, "t.ini:2: box.Lx: 'forty' is not a number; allowed: "
                    "a number > 0");
  parse_error_has ("[particles]\nN = 2.5\n",
                   "t.ini:2: particles.N: '2.5' is not an "
                   "integer");
  parse_error_has ("[observe]\nmsd = maybe\n",
                   "observe.msd: 'maybe' is not a yes/no");
  parse_error_has ("[walls]\nframe = sideways\n",
                   "allowed: one of symmetric | lower_at_rest");
}
END_TEST

START_TEST (test_out_of_range)
{
  const char *m = parse_error ("[box]\nLx = 40\n[collisions]\ne_n = 1.2\n");
  ck_assert_str_eq (m, "t.ini:4: collisions.e_n: 1.2 is out of range; "
                    "allowed: a number in [0, 1]");
  parse_error_has ("[collisions]\ne_n = -0.1\n",
                   "collisions.e_n: -0.1 is out of range");
  parse_error_has ("[walls]\ne_t = 1.5\n", "walls.e_t: 1.5 is out of range");
}
END_TEST

START_TEST (test_n_does_not_fit)
{
  parse_error_has ("[box]\nLx = 40\nLy = 40\n[particles]\n"
                   "N = 500\n[collisions]\ne_n = 0.9\n"
                   "[walls]\nU = 5\n[run]\ntime = 1\n",
                   "t.ini:5: particles.N: 500 disks of "
                   "radius 1 do not fit");
}
END_TEST

START_TEST (test_lx_not_multiple_of_spacing)
{
  const char *m = parse_error ("[box]\nLx = 41\nLy = 40\n[particles]\nN = 10\n"
                               "[collisions]\ne_n = 0.9\n[walls]\nU = 5\n"
                               "[run]\ntime = 1\n");
  /* spacing defaulted: the message points at the [walls] header */
  ck_assert_ptr_nonnull (strstr (m, "t.ini:8: walls.spacing: 2 does not divide "
                                    "box.Lx = 41"));
}
END_TEST

START_TEST (test_spacing_lets_disk_escape)
{
  parse_error_has ("[box]\nLx = 40\nLy = 40\n[particles]\nN = 10\n"
                   "[collisions]\ne_n = 0.9\n[walls]\nU = 5\n"
                   "spacing = 4\nbackstop = no\n[run]\ntime = 1\n",
                   "t.ini:10: walls.spacing: 4 lets a disk "
                   "of diameter 2 pass");
}
END_TEST

START_TEST (test_wide_spacing_gets_backstop)
{
  couette_scene *s = test_scene ("[box]\nLx = 40\nLy = 40\n[particles]\n"
                                 "N = 10\n[collisions]\ne_n = 0.9\n"
                                 "[walls]\nU = 5\nspacing = 4\n"
                                 "[run]\ntime = 1\n");
  ck_assert_int_eq (s->has_backstop, 1);
  scene_free (s);
}
END_TEST

START_TEST (test_conflicts)
{
  parse_error_has ("[box]\nLx = 40\nLy = 40\nperiodic = xy\n"
                   "[particles]\nN = 10\n[collisions]\ne_n = 0.9\n"
                   "[walls]\nU = 5\n[run]\ntime = 1\n",
                   "t.ini:10: walls.U: not used in a fully "
                   "periodic box");
  parse_error_has ("[box]\nLx = 40\nLy = 40\n[particles]\nN = 10\n"
                   "[collisions]\nmodel = smooth\ne_n = 0.9\ne_t = 0.5\n"
                   "[walls]\nU = 5\n[run]\ntime = 1\n",
                   "t.ini:9: collisions.e_t: not used by "
                   "collisions.model = smooth");
  parse_error_has ("[box]\nLx = 40\nLx = 40\n",
                   "t.ini:3: box.Lx: given twice (first at "
                   "line 2)");
}
END_TEST

START_TEST (test_syntax_error)
{
  parse_error_has ("[box]\nLx 40\n", "t.ini:2: syntax error");
}
END_TEST

START_TEST (test_load_missing_file)
{
  couette_status st;
  couette_scene *s = scene_load ("/nonexistent/scene.ini", &st);
  ck_assert_ptr_null (s);
  ck_assert_int_eq (st.code, COUETTE_ENOINPUT);
  ck_assert_ptr_nonnull (strstr (st.msg, "/nonexistent/scene.ini"));
}
END_TEST

START_TEST (test_default_scene)
{
  couette_status st;
  couette_scene *s = scene_default (&st);
  ck_assert_ptr_nonnull (s);
  ck_assert_uint_eq (s->n, 240);
  ck_assert_int_eq (scene_validate (s, &st), 0);
  scene_free (s);
}
END_TEST

static Suite *
scene_suite (void)
{
  Suite *s = suite_create ("scene");
  TCase *tc = tcase_create ("parse");
  tcase_add_test (tc, test_good_scene_defaults);
  tcase_add_test (tc, test_area_fraction_sets_n);
  tcase_add_test (tc, test_frame_lower_at_rest);
  tcase_add_test (tc, test_unknown_section);
  tcase_add_test (tc, test_unknown_key);
  tcase_add_test (tc, test_missing_required);
  tcase_add_test (tc, test_wrong_type);
  tcase_add_test (tc, test_out_of_range);
  tcase_add_test (tc, test_n_does_not_fit);
  tcase_add_test (tc, test_lx_not_multiple_of_spacing);
  tcase_add_test (tc, test_spacing_lets_disk_escape);
  tcase_add_test (tc, test_wide_spacing_gets_backstop);
  tcase_add_test (tc, test_conflicts);
  tcase_add_test (tc, test_syntax_error);
  tcase_add_test (tc, test_load_missing_file);
  tcase_add_test (tc, test_default_scene);
  suite_add_tcase (s, tc);
  return s;
}

int
main (void)
{
  return check_run (scene_suite ());
}
