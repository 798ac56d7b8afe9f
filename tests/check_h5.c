/* HDF5 helpers: round trip, provenance, atomic replacement of a target by
 * a complete file only, and refusal of foreign or damaged files. */
#include <config.h>
#include <check.h>
#include <signal.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/wait.h>
#include <unistd.h>
#include "io/h5.h"

static char dir[] = "/tmp/check_h5.XXXXXX";

static void
path_in_dir (char *buf, size_t size, const char *name)
{
  snprintf (buf, size, "%s/%s", dir, name);
}

static int
write_file (const char *target, double marker)
{
  couette_status st;
  char *argv[] = { "couette", "test", NULL };
  h5_provenance prov = { 2, argv, 42, "[box]\nLx = 1\n", "s.ini" };
  h5out *out = h5out_create (target, &prov, &st);
  hid_t g;
  double v[3] = { 1.5, -2.0, marker };
  double m[6] = { 1, 2, 3, 4, 5, 6 };

  if (!out)
    return 1;
  g = h5out_group (out, "/results", &st);
  if (g < 0 || h5_write_scalar (g, "marker", marker, &st)
      || h5_write_vector (g, "v", v, 3, &st)
      || h5_write_matrix (g, "m", m, 2, 3, &st))
    return 1;
  H5Gclose (g);
  return h5out_commit (out, &st);
}

/* Count files in DIR whose names start with PREFIX. */
static int
count_with_prefix (const char *prefix)
{
  char cmd[512];
  FILE *p;
  int n = 0;
  snprintf (cmd, sizeof cmd, "ls -1 %s | grep -c '^%s' || true", dir, prefix);
  p = popen (cmd, "r");
  if (p)
    {
      if (fscanf (p, "%d", &n) != 1)
        n = -1;
      pclose (p);
    }
  return n;
}

START_TEST (test_round_trip)
{
  char path[256];
  couette_status st;
  hid_t f;
  double marker, *data;
  size_t rows, cols;
  char *s;

  path_in_dir (path, sizeof path, "round.h5");
  ck_assert_int_eq (write_file (path, 7.25), 0);
  f = h5in_open (path, &st);
  ck_assert_int_ge (f, 0);
  ck_assert_int_eq (h5_read_scalar (f, "/results", "marker", &marker, &st), 0);
  ck_assert_double_eq (marker, 7.25);
  /* the same through the group itself ("." names the location) */
  {
    hid_t g = H5Gopen2 (f, "/results", H5P_DEFAULT);
    marker = 0;
    ck_assert_int_eq (h5_read_scalar (g, ".", "marker", &marker, &st), 0);
    ck_assert_double_eq (marker, 7.25);
    H5Gclose (g);
  }
  ck_assert_int_eq (h5_read_dataset (f, "/results/v", &data, &rows, &cols, &st), 0);
  ck_assert_uint_eq (rows, 3);
  ck_assert_uint_eq (cols, 1);
  ck_assert_double_eq (data[1], -2.0);
  free (data);
  ck_assert_int_eq (h5_read_dataset (f, "/results/m", &data, &rows, &cols, &st), 0);
  ck_assert_uint_eq (rows, 2);
  ck_assert_uint_eq (cols, 3);
  ck_assert_double_eq (data[5], 6.0);
  free (data);
  ck_assert_int_eq (h5_read_attr_string (f, "/", "command_line", &s, &st), 0);
  ck_assert_str_eq (s, "couette test");
  free (s);
  ck_assert_int_eq (h5_read_attr_string (f, "/", "scene_text", &s, &st), 0);
  ck_assert_str_eq (s, "[box]\nLx = 1\n");
  free (s);
  ck_assert_int_eq (h5_read_attr_string (f, "/", "couette_version", &s, &st), 0);
  ck_assert_str_eq (s, PACKAGE_VERSION);
  free (s);
  ck_assert_int_ne (h5_read_dataset (f, "/results/nothing", &data, &rows,
                                     &cols, &st), 0);
  ck_assert_ptr_nonnull (strstr (st.msg, "no dataset /results/nothing"));
  h5in_close (f);
  /* no temporary left behind */
  ck_assert_int_eq (count_with_prefix ("round.h5.tmp"), 0);
}
END_TEST

/* A writer killed mid-write must leave the old target intact. */
START_TEST (test_interrupted_write_keeps_old_file)
{
  char path[256];
  couette_status st;
  pid_t pid;
  int wstatus, pipefd[2];
  char c;
  hid_t f;
  double marker;

  path_in_dir (path, sizeof path, "keep.h5");
  ck_assert_int_eq (write_file (path, 1.0), 0);
  ck_assert_int_eq (pipe (pipefd), 0);
  pid = fork ();
  ck_assert_int_ge (pid, 0);
  if (pid == 0)
    {
      h5out *out = h5out_create (path, NULL, &st);
      hid_t g = h5out_group (out, "/results", &st);
      h5_write_scalar (g, "marker", 2.0, &st);
      H5Fflush (h5out_root (out), H5F_SCOPE_GLOBAL);
      /* tell the parent we are mid-write, then wait to be killed */
      if (write (pipefd[1], "x", 1) != 1)
        _exit (3);
      pause ();
      _exit (0);
    }
  ck_assert_int_eq (read (pipefd[0], &c, 1), 1);
  kill (pid, SIGKILL);
  waitpid (pid, &wstatus, 0);
  ck_assert (WIFSIGNALED (wstatus));
  f = h5in_open (path, &st);
  ck_assert_int_ge (f, 0);
  ck_assert_int_eq (h5_read_scalar (f, "/results", "marker", &marker, &st), 0);
  ck_assert_double_eq (marker, 1.0);
  h5in_close (f);
  /* A completed write then replaces it. */
  ck_assert_int_eq (write_file (path, 3.0), 0);
  f = h5in_open (path, &st);
  ck_assert_int_eq (h5_read_scalar (f, "/results", "marker", &marker, &st), 0);
  ck_assert_double_eq (marker, 3.0);
  h5in_close (f);
}
END_TEST

START_TEST (test_abort_removes_temporary)
{
  char path[256];
  couette_status st;
  h5out *out;

  path_in_dir (path, sizeof path, "aborted.h5");
  out = h5out_create (path, NULL, &st);
  ck_assert_ptr_nonnull (out);
  ck_assert_int_eq (count_with_prefix ("aborted.h5.tmp"), 1);
  h5out_abort (out);
  ck_assert_int_eq (count_with_prefix ("aborted.h5"), 0);
}
END_TEST

START_TEST (test_foreign_and_damaged_files)
{
  char path[256];
  couette_status st;
  FILE *fp;
  hid_t f;

  path_in_dir (path, sizeof path, "text.h5");
  fp = fopen (path, "w");
  fputs ("not hdf5 at all\n", fp);
  fclose (fp);
  ck_assert_int_lt (h5in_open (path, &st), 0);
  ck_assert_int_eq (st.code, COUETTE_EFORMAT);
  ck_assert_ptr_nonnull (strstr (st.msg, "not an HDF5 file"));

  /* a valid HDF5 file that is not ours */
  path_in_dir (path, sizeof path, "foreign.h5");
  f = H5Fcreate (path, H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT);
  H5Fclose (f);
  ck_assert_int_lt (h5in_open (path, &st), 0);
  ck_assert_int_eq (st.code, COUETTE_EFORMAT);
  ck_assert_ptr_nonnull (strstr (st.msg, "not one written by couette"));

  /* one of ours, truncated */
  path_in_dir (path, sizeof path, "cut.h5");
  ck_assert_int_eq (write_file (path, 1.0), 0);
  ck_assert_int_eq (truncate (path, 600), 0);
  ck_assert_int_lt (h5in_open (path, &st), 0);
  ck_assert_int_eq (st.code, COUETTE_EFORMAT);

  ck_assert_int_lt (h5in_open ("/nonexistent.h5", &st), 0);
  ck_assert_int_eq (st.code, COUETTE_ENOINPUT);
}
END_TEST

START_TEST (test_unwritable_target)
{
  couette_status st;
  h5out *out = h5out_create ("/nonexistent-dir/run.h5", NULL, &st);
  ck_assert_ptr_null (out);
  ck_assert_int_eq (st.code, COUETTE_EIO);
  ck_assert_ptr_nonnull (strstr (st.msg, "/nonexistent-dir/run.h5"));
}
END_TEST

int
main (void)
{
  Suite *s = suite_create ("h5");
  TCase *tc = tcase_create ("io");
  SRunner *sr;
  int failed;
  char cmd[128];

  h5_quiet ();
  if (!mkdtemp (dir))
    return EXIT_FAILURE;
  tcase_add_test (tc, test_round_trip);
  tcase_add_test (tc, test_interrupted_write_keeps_old_file);
  tcase_add_test (tc, test_abort_removes_temporary);
  tcase_add_test (tc, test_foreign_and_damaged_files);
  tcase_add_test (tc, test_unwritable_target);
  suite_add_tcase (s, tc);
  sr = srunner_create (s);
  srunner_run_all (sr, CK_ENV);
  failed = srunner_ntests_failed (sr);
  srunner_free (sr);
  snprintf (cmd, sizeof cmd, "rm -rf %s", dir);
  if (system (cmd) != 0)
    failed++;
  return failed ? EXIT_FAILURE : EXIT_SUCCESS;
}
