/* Helpers shared by the edmd tests: scenes from text, engines from
 * explicit disks. */
#ifndef COUETTE_TESTS_EDMD_TESTLIB_H
#define COUETTE_TESTS_EDMD_TESTLIB_H

#include <check.h>
#include <gsl/gsl_rng.h>
#include "scene.h"
#include "status.h"
#include "edmd/edmd.h"

static inline couette_scene *
test_scene (const char *text)
{
  couette_status st;
  couette_status_clear (&st);
  couette_scene *s = scene_parse (text, "(test scene)", &st);
  ck_assert_msg (s != NULL, "scene: %s", st.msg);
  return s;
}

/* An engine with the scene's own initial conditions ([init]). */
static inline edmd_sim *
test_engine (const couette_scene *scene, unsigned long seed)
{
  couette_status st;
  couette_status_clear (&st);
  size_t n = scene->n;
  double *buf = malloc (5 * n * sizeof (double));
  gsl_rng *rng = gsl_rng_alloc (gsl_rng_mt19937);
  gsl_rng_set (rng, seed);
  int rc = init_place (scene, rng, buf, buf + n, buf + 2 * n, buf + 3 * n,
                       buf + 4 * n, &st);
  ck_assert_msg (rc == 0, "init: %s", st.msg);
  edmd_sim *sim = edmd_alloc (scene, buf, buf + n, buf + 2 * n, buf + 3 * n,
                              buf + 4 * n, 0, &st);
  ck_assert_msg (sim != NULL, "edmd: %s", st.msg);
  free (buf);
  gsl_rng_free (rng);
  return sim;
}

static inline void
momentum (edmd_sim *sim, double p[2])
{
  p[0] = p[1] = 0;
  for (size_t i = 0; i < sim->s.n; i++)
    {
      p[0] += sim->mass * sim->s.m[i].vx;
      p[1] += sim->mass * sim->s.m[i].vy;
    }
}

static inline int
advance_ok (edmd_sim *sim, double t)
{
  couette_status st;
  couette_status_clear (&st);
  int rc = edmd_advance (sim, t, &st);
  ck_assert_msg (rc == 0, "advance: %s", st.msg);
  return rc;
}

#endif
