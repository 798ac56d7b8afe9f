/* Run lists (src/run_list.h) read from a file: one run a line, comments
 * and blank lines skipped, the common assignments before each line's,
 * the scene the same text as `couette simulate --set` makes, the names
 * given and made, the index's words; and the refusals, each naming the
 * list's file and line and what is allowed. */
#include <config.h>
#include <check.h>
#include "check_main.h"
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>
#include "run_list.h"
#include "scene.h"
#include "scene_override.h"

static const char cell[] =
  "[box]\nLx = 40\nLy = 40\n[particles]\nN = 240\n"
  "[collisions]\ne_n = 0.8\ne_t = -0.3\nmu = 0.2\n[walls]\nU = 5\n[run]\ntime = 10\n";

static char dir[64], scene_path[128], list_path[128];

static void
write_file (const char *path, const char *text)
{
  FILE *f = fopen (path, "w");
  ck_assert_msg (f != NULL, "%s", path);
  fputs (text, f);
  ck_assert_int_eq (fclose (f), 0);
}

static void
setup (void)
{
  snprintf (dir, sizeof dir, "/tmp/check_run_list.XXXXXX");
  ck_assert_ptr_nonnull (mkdtemp (dir));
  snprintf (scene_path, sizeof scene_path, "%s/cell.ini", dir);
  snprintf (list_path, sizeof list_path, "%s/runs.txt", dir);
  write_file (scene_path, cell);
}

static void
teardown (void)
{
  unlink (scene_path);
  unlink (list_path);
  rmdir (dir);
}

/* The list of TEXT, where %s stands for the scene's path (up to 4 times). */
static run_list *
read_list (const char *text, const char *const *sets, size_t n_sets, couette_status *st)
{
  char buf[2048];
  snprintf (buf, sizeof buf, text, scene_path, scene_path, scene_path, scene_path);
  write_file (list_path, buf);
  couette_status_clear (st);
  return run_list_read (list_path, sets, n_sets, st);
}

START_TEST (test_lines_names_and_scenes)
{
  static const char text[] =
    "# a comment line\n"
    "%s collisions.e_n=0.9 init.seed=2 -o first   # a comment after the run\n"
    "\n"
    "   \t\n"
    "%s init.seed=3\n"
    "%s -o plain\n";
  const char *sets[] = { "run.time=5", "init.seed=7" };
  couette_status st;
  run_list *l = read_list (text, sets, 2, &st);
  ck_assert_msg (l != NULL, "%s", st.msg);
  ck_assert_uint_eq (run_list_runs (l), 3);
  ck_assert_uint_eq (run_list_columns (l), 2);
  ck_assert_str_eq (run_list_column (l, 0), "scene");
  ck_assert_str_eq (run_list_column (l, 1), "set");
  ck_assert_str_eq (run_list_name (l, 0), "first");
  ck_assert_str_eq (run_list_name (l, 1), "cell,seed=3");   /* made: no -o */
  ck_assert_str_eq (run_list_name (l, 2), "plain");
  ck_assert_str_eq (run_list_word (l, 0, 0), scene_path);
  ck_assert_str_eq (run_list_word (l, 0, 1), "collisions.e_n=0.9 init.seed=2");
  ck_assert_str_eq (run_list_word (l, 2, 1), "");

  /* run 0: the scene `couette simulate --set` makes, the common
   * assignments first and the line's after them (its seed wins) */
  couette_scene *want = scene_load (scene_path, &st);
  const char *all[] = { "run.time=5", "init.seed=7", "collisions.e_n=0.9", "init.seed=2" };
  ck_assert_int_eq (scene_override_apply_all (want, all, 4, &st), 0);
  couette_scene *got = run_list_scene (l, 0, &st);
  ck_assert_msg (got != NULL, "%s", st.msg);
  ck_assert_str_eq (got->text, want->text);
  ck_assert_double_eq (got->gas.e_n, 0.9);
  ck_assert_double_eq (got->time, 5);
  ck_assert_uint_eq (got->seed, 2);
  scene_free (got);
  got = run_list_scene (l, 2, &st);
  ck_assert_uint_eq (got->seed, 7);          /* the common seed alone */
  ck_assert_double_eq (got->gas.e_n, 0.8);   /* the file's */
  scene_free (got);
  scene_free (want);
  run_list_free (l);
}
END_TEST

/* TEXT refused with COUETTE_EINVAL (or CODE) and a message holding
 * "runs.txt:LINE: " (LINE > 0) and WANT. */
static void
refused (const char *text, int line, const char *want, int code)
{
  couette_status st;
  ck_assert_ptr_null (read_list (text, NULL, 0, &st));
  ck_assert_int_eq (st.code, code);
  char where[160];
  if (line > 0)
    snprintf (where, sizeof where, "%s:%d: ", list_path, line);
  else
    snprintf (where, sizeof where, "%s: ", list_path);
  ck_assert_msg (strstr (st.msg, where) != NULL, "'%s' lacks '%s'", st.msg, where);
  ck_assert_msg (strstr (st.msg, want) != NULL, "'%s' lacks '%s'", st.msg, want);
}

START_TEST (test_refusals)
{
  refused ("%s -o a\n# fine\n%s seed=3\n", 3, "seed=3: not an assignment; allowed: section.key=value", COUETTE_EINVAL);
  refused ("%s collisions.e_n=2\n", 1, "collisions.e_n: 2 is out of range", COUETTE_EINVAL);
  refused ("%s collisions.nonsense=1\n", 1, "nonsense", COUETTE_EINVAL);
  refused ("%s oops\n", 1, "oops: allowed SECTION.KEY=VALUE or -o NAME", COUETTE_EINVAL);
  refused ("%s -o a -o b\n", 1, "-o given twice", COUETTE_EINVAL);
  refused ("%s -o\n", 1, "-o without a NAME", COUETTE_EINVAL);
  refused ("%s -o a/b\n", 1, "-o a/b: allowed a name of letters", COUETTE_EINVAL);
  refused ("%s -o .hidden\n", 1, "not starting with a dot", COUETTE_EINVAL);
  refused ("%s -o a\n\n%s -o a\n", 3, "a: already the name of the run of", COUETTE_EINVAL);
  refused ("%s init.seed=1\n%s init.seed=1\n", 2, "cell,seed=1: already the name",
           COUETTE_EINVAL);
  refused ("/nonexistent/scene.ini -o a\n", 1, "/nonexistent/scene.ini", COUETTE_ENOINPUT);
  refused ("# only a comment\n\n", 0, "no runs; allowed one run a line", COUETTE_EINVAL);

  couette_status st;
  couette_status_clear (&st);
  ck_assert_ptr_null (run_list_read ("/nonexistent/runs.txt", NULL, 0, &st));
  ck_assert_int_eq (st.code, COUETTE_ENOINPUT);
  ck_assert_ptr_nonnull (strstr (st.msg, "/nonexistent/runs.txt"));
}
END_TEST

/* The duplicate's message names the other line: the first run's. */
START_TEST (test_duplicate_names_the_first)
{
  couette_status st;
  ck_assert_ptr_null (read_list ("%s -o x\n%s -o y\n%s -o x\n", NULL, 0, &st));
  char first[160];
  snprintf (first, sizeof first, "the run of %s:1;", list_path);
  ck_assert_msg (strstr (st.msg, first) != NULL, "'%s' lacks '%s'", st.msg, first);
}
END_TEST

/* A list made run by run (as from a product): a name twice is refused by
 * the runs' numbers. */
START_TEST (test_add_by_hand)
{
  couette_status st;
  couette_status_clear (&st);
  const char *columns[] = { "collisions.e_n" };
  run_list *l = run_list_alloc (1, columns, &st);
  couette_scene *s = scene_parse (cell, "cell.ini", &st);
  const char *w1[] = { "0.8" };
  ck_assert_int_eq (run_list_add (l, "e_n=0.8", s, w1, NULL, &st), 0);
  ck_assert_int_eq (run_list_add (l, "e_n=0.8", s, w1, NULL, &st), COUETTE_EINVAL);
  ck_assert_ptr_nonnull (strstr (st.msg, "e_n=0.8: already the name of run 1;"));
  ck_assert_uint_eq (run_list_runs (l), 1);
  ck_assert_str_eq (run_list_word (l, 0, 0), "0.8");
  couette_scene *back = run_list_scene (l, 0, &st);
  ck_assert_str_eq (back->text, s->text);
  scene_free (back);
  scene_free (s);
  run_list_free (l);
}
END_TEST

static Suite *
run_list_suite (void)
{
  Suite *s = suite_create ("run_list");
  TCase *tc = tcase_create ("run_list");
  tcase_add_checked_fixture (tc, setup, teardown);
  tcase_add_test (tc, test_lines_names_and_scenes);
  tcase_add_test (tc, test_refusals);
  tcase_add_test (tc, test_duplicate_names_the_first);
  tcase_add_test (tc, test_add_by_hand);
  suite_add_tcase (s, tc);
  return s;
}

int
main (void)
{
  return check_run (run_list_suite ());
}
