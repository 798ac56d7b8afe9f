/* Initial conditions (src/init.c, specified in src/init.h) and the wall
 * frames: random placement without overlap and with the asked mean
 * velocity and temperature; the paper's lattice stripe; restart from a
 * /state group; walls at +-U or at 0 and 2U. */
#include <config.h>
#include <check.h>
#include "check_main.h"
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>
#include <hdf5.h>
#include "init.h"
#include "io/h5.h"
#include "edmd_testlib.h"

typedef struct
{
  double *x, *y, *vx, *vy, *w;
} disks;

static disks
place (const couette_scene *sc, unsigned long seed, int *rc, couette_status *st)
{
  size_t n = sc->n;
  disks d;
  double *buf = calloc (5 * n, sizeof (double));
  d.x = buf, d.y = buf + n, d.vx = buf + 2 * n, d.vy = buf + 3 * n, d.w = buf + 4 * n;
  gsl_rng *rng = gsl_rng_alloc (gsl_rng_mt19937);
  gsl_rng_set (rng, seed);
  couette_status_clear (st);
  *rc = init_place (sc, rng, d.x, d.y, d.vx, d.vy, d.w, st);
  gsl_rng_free (rng);
  return d;
}

/* place, expecting success. */
static disks
place_ok (const couette_scene *sc, unsigned long seed)
{
  int rc;
  couette_status st;
  disks d = place (sc, seed, &rc, &st);
  ck_assert_msg (rc == 0, "%s", st.msg);
  return d;
}

/* The closest approach of two disks, over sigma (periodic in x). */
static double
closest (const couette_scene *sc, const disks *d)
{
  double best = INFINITY;
  for (size_t i = 0; i < sc->n; i++)
    for (size_t j = i + 1; j < sc->n; j++)
      {
        double dx = d->x[j] - d->x[i], dy = d->y[j] - d->y[i];
        dx -= sc->lx * nearbyint (dx / sc->lx);
        if (sc->periodic == SCENE_PERIODIC_XY)
          dy -= sc->ly * nearbyint (dy / sc->ly);
        best = fmin (best, sqrt (dx * dx + dy * dy) / (2 * sc->radius));
      }
  return best;
}

/* Random placement in the sheared cell: no overlap (with each other or
 * the wall disks), inside the channel, mean x-velocity U_mean + v_d and
 * the asked temperature exactly (the sample is shifted and scaled). */
START_TEST (random_placement)
{
  couette_scene *sc = test_scene ("[box]\nLx = 40\nLy = 40\n[particles]\nN = 240\n"
                                  "[collisions]\ne_n = 0.8\n[walls]\nU = 5\nframe = lower_at_rest\n"
                                  "[init]\nv_d = 0.7\ntemperature = 2.5\n[run]\ntime = 1\n");
  disks d = place_ok (sc, 5);
  ck_assert_double_ge (closest (sc, &d), 1);
  double mx = 0, my = 0, var = 0;
  for (size_t i = 0; i < sc->n; i++)
    {
      ck_assert_double_lt (fabs (d.y[i]), 20 - 1);
      ck_assert_double_ge (d.x[i], 0);
      ck_assert_double_lt (d.x[i], 40);
      mx += d.vx[i] / sc->n;
      my += d.vy[i] / sc->n;
      ck_assert_double_eq (d.w[i], 0);
    }
  for (size_t i = 0; i < sc->n; i++)
    var += ((d.vx[i] - mx) * (d.vx[i] - mx) + (d.vy[i] - my) * (d.vy[i] - my))
           / (2.0 * sc->n);
  /* lower_at_rest: walls at 0 and 2U, mean wall speed U = 5 */
  ck_assert_double_eq_tol (mx, 5 + 0.7, 1e-12);
  ck_assert_double_eq_tol (my, 0, 1e-12);
  ck_assert_double_eq_tol (var, 2.5, 1e-12);
  /* no gas disk overlaps a wall disk (at x = k d, y = +-Ly/2) */
  for (size_t i = 0; i < sc->n; i++)
    for (int k = 0; k <= 20; k++)
      for (int s = -1; s <= 1; s += 2)
        {
          double dx = k * 2.0 - d.x[i], dy = s * 20.0 - d.y[i];
          ck_assert_double_ge (dx * dx + dy * dy, 4);
        }
  /* the engine puts the walls where the frame says */
  couette_status st;
  couette_status_clear (&st);
  edmd_engine *sim = edmd_alloc (sc, d.x, d.y, d.vx, d.vy, d.w, 0, &st);
  ck_assert_double_eq (sim->walls.u[0], 0);
  ck_assert_double_eq (sim->walls.u[1], 10);
  edmd_free (sim);
  free (d.x);
  scene_free (sc);
}
END_TEST

/* Too dense for random placement: a clear error, not a hang. */
START_TEST (random_placement_gives_up)
{
  couette_scene *sc = test_scene ("[box]\nLx = 20\nLy = 20\nperiodic = xy\n"
                                  "[particles]\narea_fraction = 0.7\nradius = 0.5\n[collisions]\ne_n = 1\n"
                                  "[run]\ntime = 1\n");
  int rc;
  couette_status st;
  disks d = place (sc, 1, &rc, &st);
  ck_assert_int_eq (rc, COUETTE_EINVAL);
  ck_assert (strstr (st.msg, "too dense for random placement") != NULL);
  free (d.x);
  scene_free (sc);
}
END_TEST

/* The paper's stripe: a square lattice in |y| < stripe_width/2 moving
 * with the mean wall speed, the lowest and highest disks shot at the
 * walls with mirror-image velocities; momentum N U_mean exactly; and
 * Galilei-symmetric: disk N-1-i is disk i reflected through the origin
 * (x modulo Lx), although 240 disks fill only part of the 18 x 14 sites. */
START_TEST (stripe_placement)
{
  couette_scene *sc = test_scene ("[box]\nLx = 40\nLy = 40\n[particles]\nN = 240\n"
                                  "[collisions]\ne_n = 0.8\n[walls]\nU = 5\n[init]\nplacement = stripe\n"
                                  "stripe_width = 30\n[run]\ntime = 1\n");
  disks d = place_ok (sc, 1);
  ck_assert_double_gt (closest (sc, &d), 1);
  double px = 0, py = 0;
  size_t moving = 0;
  for (size_t i = 0; i < sc->n; i++)
    {
      ck_assert_double_lt (fabs (d.y[i]), 15);
      px += d.vx[i];
      py += d.vy[i];
      moving += d.vy[i] != 0;
    }
  ck_assert_uint_eq (moving, 2);
  ck_assert_double_eq_tol (px, 0, 1e-12);   /* symmetric frame: U_mean = 0 */
  ck_assert_double_eq_tol (py, 0, 1e-12);
  ck_assert_double_eq (d.vx[0], -5);
  ck_assert_double_eq (d.vy[0], -5);
  ck_assert_double_eq (d.vx[sc->n - 1], 5);
  ck_assert_double_eq (d.vy[sc->n - 1], 5);
  for (size_t i = 0; i < sc->n; i++)
    {
      size_t j = sc->n - 1 - i;
      /* the lattice sites are computed, not reflected: a few ulps of 40 */
      ck_assert_double_eq_tol (remainder (d.x[i] + d.x[j], sc->lx), 0, 1e-13);
      ck_assert_double_eq_tol (d.y[i] + d.y[j], 0, 1e-13);
      ck_assert_double_eq (d.vx[i], -d.vx[j]);
      ck_assert_double_eq (d.vy[i], -d.vy[j]);
    }
  free (d.x);
  scene_free (sc);
}
END_TEST

/* A scene of N disks restarted from PATH, with the [init] lines EXTRA. */
static couette_scene *
restart_scene (const char *path, int n, const char *extra)
{
  char text[512];
  snprintf (text, sizeof text, "[box]\nLx = 40\nLy = 40\n[particles]\nN = %d\n"
            "[collisions]\ne_n = 0.8\n[walls]\nU = 5\n[init]\nplacement = restart\n"
            "restart_file = %s\n%s[run]\ntime = 1\n", n, path, extra);
  return test_scene (text);
}

/* Restart: the disks come back from a /state group as written; with
 * init.v_d every v_x shifted by it, nothing else changed. */
START_TEST (restart_placement)
{
  char path[] = "/tmp/couette-restart-XXXXXX.h5";
  int fd = mkstemps (path, 3);
  ck_assert_int_ge (fd, 0);
  close (fd);
  couette_scene *sc = test_scene ("[box]\nLx = 40\nLy = 40\n[particles]\nN = 240\n"
                                  "[collisions]\ne_n = 0.8\n[walls]\nU = 5\n[run]\ntime = 1\n");
  disks d = place_ok (sc, 9);
  couette_status st;
  for (size_t i = 0; i < sc->n; i++)
    d.w[i] = 0.01 * i;
  h5_provenance prov = { 0, NULL, 9, NULL, NULL };
  h5out *out = h5out_create (path, &prov, &st);
  ck_assert_msg (out != NULL, "%s", st.msg);
  hid_t g = h5out_group (out, "/state", &st);
  ck_assert (g >= 0);
  ck_assert_int_eq (h5_write_vector (g, "x", d.x, sc->n, &st)
                    | h5_write_vector (g, "y", d.y, sc->n, &st)
                    | h5_write_vector (g, "vx", d.vx, sc->n, &st)
                    | h5_write_vector (g, "vy", d.vy, sc->n, &st)
                    | h5_write_vector (g, "omega", d.w, sc->n, &st), 0);
  H5Gclose (g);
  ck_assert_int_eq (h5out_commit (out, &st), 0);
  couette_scene *again = restart_scene (path, 240, "");
  disks e = place_ok (again, 1);
  for (size_t i = 0; i < sc->n; i++)
    {
      ck_assert_double_eq (e.x[i], d.x[i]);
      ck_assert_double_eq (e.vy[i], d.vy[i]);
      ck_assert_double_eq (e.w[i], d.w[i]);
      ck_assert_double_eq (e.vx[i], d.vx[i]);
    }
  couette_scene *shifted = restart_scene (path, 240, "v_d = 0.25\n");
  disks h = place_ok (shifted, 1);
  for (size_t i = 0; i < sc->n; i++)
    {
      ck_assert_double_eq (h.x[i], d.x[i]);
      ck_assert_double_eq (h.vx[i], d.vx[i] + 0.25);
      ck_assert_double_eq (h.vy[i], d.vy[i]);
    }
  free (h.x);
  scene_free (shifted);
  /* the wrong number of disks is refused with the counts */
  couette_scene *wrong = restart_scene (path, 100, "");
  int rc;
  disks f = place (wrong, 1, &rc, &st);
  ck_assert_int_ne (rc, 0);
  ck_assert (strstr (st.msg, "240") != NULL);
  unlink (path);
  free (d.x);
  free (e.x);
  free (f.x);
  scene_free (sc);
  scene_free (again);
  scene_free (wrong);
}
END_TEST

int
main (void)
{
  Suite *s = suite_create ("edmd_init");
  TCase *tc = tcase_create ("init");
  tcase_add_test (tc, random_placement);
  tcase_add_test (tc, random_placement_gives_up);
  tcase_add_test (tc, stripe_placement);
  tcase_add_test (tc, restart_placement);
  suite_add_tcase (s, tc);
  return check_run (s);
}
