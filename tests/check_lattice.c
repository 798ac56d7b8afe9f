/* init.placement = lattice (src/init_lattice.h): dense periodic and walled
 * scenes start without overlaps at area fractions 0.6 and 0.8, where
 * random placement gives up; at 0.6 the relaxation melts the lattice, at
 * 0.8 (above hard-disk melting, about 0.72) it stays a solid. */
#include <config.h>
#include <check.h>
#include "check_main.h"
#include <gsl/gsl_rng.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include "engine.h"
#include "init.h"
#include "scene_testlib.h"

/* The paper's 40 x 40 cell at area fraction PHI: walled or fully
 * periodic, elastic so that the gas keeps its temperature. */
static couette_scene *
lattice_scene (double phi, int walls)
{
  char text[512];
  snprintf (text, sizeof text,
            "[box]\nLx = 40\nLy = 40\nperiodic = %s\n"
            "[particles]\narea_fraction = %g\n"
            "[collisions]\ne_n = 1\n%s"
            "[init]\nplacement = lattice\nseed = 3\n[run]\ntime = 1\n",
            walls ? "x" : "xy", phi, walls ? "[walls]\nU = 1\n" : "");
  return test_scene (text);
}

static couette_initial *
placed (const couette_scene *s)
{
  couette_status st;
  couette_status_clear (&st);
  gsl_rng *rng = gsl_rng_alloc (gsl_rng_mt19937);
  gsl_rng_set (rng, s->seed);
  couette_initial *in = init_alloc (s, rng, &st);
  gsl_rng_free (rng);
  ck_assert_msg (in != NULL, "phi %g: %s", s->area_fraction, st.msg);
  return in;
}

static double
wrapped (double d, double l)
{
  return d - l * nearbyint (d / l);
}

/* No two disks (nor a disk and a wall disk) closer than a diameter. */
static void
assert_apart (const couette_scene *s, const couette_initial *in)
{
  const double sigma = 2 * s->radius;
  const int walls = s->periodic == SCENE_PERIODIC_X;
  ck_assert_uint_eq (in->n, s->n);
  for (size_t i = 0; i < in->n; i++)
    {
      ck_assert (in->x[i] >= 0 && in->x[i] < s->lx);
      if (walls)
        ck_assert_msg (fabs (in->y[i]) <= 0.5 * s->ly - sigma,
                       "disk %zu at y = %g touches a wall disk", i, in->y[i]);
      for (size_t j = 0; j < i; j++)
        {
          double dx = wrapped (in->x[i] - in->x[j], s->lx);
          double dy = in->y[i] - in->y[j];
          if (!walls)
            dy = wrapped (dy, s->ly);
          ck_assert_msg (hypot (dx, dy) > sigma, "phi %g: disks %zu and %zu "
                         "%g apart", s->area_fraction, i, j, hypot (dx, dy));
        }
    }
}

START_TEST (test_dense_scenes_start)
{
  static const double phi[] = { 0.6, 0.8 };
  for (int walls = 0; walls <= 1; walls++)
    for (size_t k = 0; k < 2; k++)
      {
        couette_scene *s = lattice_scene (phi[k], walls);
        couette_initial *in = placed (s);
        assert_apart (s, in);
        init_free (in);
        scene_free (s);
      }
}
END_TEST

START_TEST (test_too_dense_names_the_limit)
{
  /* 0.9 is below close packing (0.9069) but no lattice of whole rows and
   * columns of this cell holds it */
  couette_scene *s = lattice_scene (0.9, 1);
  couette_status st;
  couette_status_clear (&st);
  gsl_rng *rng = gsl_rng_alloc (gsl_rng_mt19937);
  couette_initial *in = init_alloc (s, rng, &st);
  gsl_rng_free (rng);
  ck_assert_ptr_null (in);
  ck_assert_int_eq (st.code, COUETTE_EINVAL);
  ck_assert_msg (strstr (st.msg, "init.placement = lattice: ")
                 && strstr (st.msg, "allowed: particles.N <= "), "%s", st.msg);
  /* the limit it names does fit */
  size_t most = strtoul (strstr (st.msg, "N <= ") + 5, NULL, 10);
  ck_assert_uint_lt (most, s->n);
  char text[512];
  snprintf (text, sizeof text, "[box]\nLx = 40\nLy = 40\n[particles]\nN = %zu\n"
            "[collisions]\ne_n = 1\n[walls]\nU = 1\n"
            "[init]\nplacement = lattice\n[run]\ntime = 1\n", most);
  couette_scene *fits = test_scene (text);
  couette_initial *ok = placed (fits);
  assert_apart (fits, ok);
  init_free (ok);
  scene_free (fits);
  scene_free (s);
}
END_TEST

/* Mean square displacement of the disks from where the lattice put them,
 * after time T of the event-driven engine, in a fully periodic box. */
static double
msd_after (double phi, double t)
{
  couette_scene *s = lattice_scene (phi, 0);
  couette_initial *in = placed (s);
  couette_status st;
  couette_status_clear (&st);
  couette_engine *e = engine_alloc_at (s, in, &st);
  ck_assert_msg (e != NULL, "%s", st.msg);
  ck_assert_msg (engine_step (e, t, &st) == 0, "%s", st.msg);
  couette_frame f;
  engine_frame (e, &f);
  double sum = 0;
  for (size_t i = 0; i < f.n; i++)
    {
      double dx = f.x[i] + f.image_x[i] * f.lx - in->x[i];
      double dy = f.y[i] + f.image_y[i] * f.ly - in->y[i];
      sum += dx * dx + dy * dy;
    }
  engine_free (e);
  init_free (in);
  scene_free (s);
  return sum / (double) f.n;
}

START_TEST (test_melts_below_freezing)
{
  /* A solid keeps each disk near its site: its mean square displacement
   * stays at the Lindemann value, a few per cent of the squared spacing
   * (about 2.2^2 here).  A liquid's grows as 4 D t.  Threshold: one
   * squared diameter, 4. */
  double liquid = msd_after (0.6, 50), solid = msd_after (0.8, 50);
  ck_assert_msg (liquid > 4, "phi 0.6: msd %g after t = 50: not melted", liquid);
  ck_assert_msg (solid < 4, "phi 0.8: msd %g after t = 50: melted", solid);
}
END_TEST

static Suite *
lattice_suite (void)
{
  Suite *s = suite_create ("lattice");
  TCase *tc = tcase_create ("core");
  tcase_set_timeout (tc, 60);
  tcase_add_test (tc, test_dense_scenes_start);
  tcase_add_test (tc, test_too_dense_names_the_limit);
  tcase_add_test (tc, test_melts_below_freezing);
  suite_add_tcase (s, tc);
  return s;
}

int
main (void)
{
  return check_run (lattice_suite ());
}
