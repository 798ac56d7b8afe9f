/* Helpers shared by the edmd tests: engines from scenes, their
 * invariants, temperatures. */
#ifndef COUETTE_TESTS_EDMD_TESTLIB_H
#define COUETTE_TESTS_EDMD_TESTLIB_H

#include <check.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <gsl/gsl_rng.h>
#include "scene.h"
#include "status.h"
#include "edmd/edmd.h"
#include "engine.h"
#include "scene_testlib.h"

/* The text of a periodic square box of N disks of radius 1/2 at area
 * fraction PHI, with the [collisions] keys COLLISIONS and the pressure
 * tensor observed (a static buffer, overwritten by the next call). */
static inline char *
fluid_scene (double phi, size_t n, const char *collisions)
{
  static char text[1024];
  double side = sqrt (n * M_PI * 0.25 / phi);
  snprintf (text, sizeof text,
            "[box]\nLx = %.17g\nLy = %.17g\nperiodic = xy\n"
            "[particles]\nN = %zu\nradius = 0.5\n"
            "[collisions]\n%s\n[observe]\npressure = yes\n[run]\ntime = 1\n",
            side, side, n, collisions);
  return text;
}

/* An engine with the scene's own initial conditions ([init]). */
static inline edmd_engine *
test_engine (const couette_scene *scene, unsigned long seed)
{
  couette_status st;
  couette_status_clear (&st);
  gsl_rng *rng = gsl_rng_alloc (gsl_rng_mt19937);
  gsl_rng_set (rng, seed);
  couette_initial *initial = init_alloc (scene, rng, &st);
  ck_assert_msg (initial != NULL, "init: %s", st.msg);
  edmd_engine *sim = couette_engine_edmd.alloc (scene, initial, &st);
  ck_assert_msg (sim != NULL, "edmd: %s", st.msg);
  init_free (initial);
  gsl_rng_free (rng);
  return sim;
}

static inline void
momentum (edmd_engine *sim, double p[2])
{
  p[0] = p[1] = 0;
  for (size_t i = 0; i < sim->s.n; i++)
    {
      p[0] += sim->mass * sim->s.m[i].vx;
      p[1] += sim->mass * sim->s.m[i].vy;
    }
}

static inline int
advance_ok (edmd_engine *sim, double t)
{
  couette_status st;
  couette_status_clear (&st);
  int rc = edmd_advance (sim, t, &st);
  ck_assert_msg (rc == 0, "advance: %s", st.msg);
  return rc;
}

/* The translational temperature (two degrees of freedom). */
static inline double
temperature (edmd_engine *sim)
{
  double e = 0;
  for (size_t i = 0; i < sim->s.n; i++)
    e += sim->s.m[i].vx * sim->s.m[i].vx + sim->s.m[i].vy * sim->s.m[i].vy;
  return 0.5 * sim->mass * e / sim->s.n;
}

/* The rotational temperature (one degree of freedom). */
static inline double
rot_temperature (edmd_engine *sim)
{
  double e = 0;
  for (size_t i = 0; i < sim->s.n; i++)
    e += sim->s.w[i] * sim->s.w[i];
  return sim->inertia * e / sim->s.n;
}

/* Start the spins of SIM at START times the translational temperature
 * (uniform spins drawn from RNG), run to t = 80 and return the mean of
 * T_rot / T_tr over the 20 samples at t = 42, 44, ..., 80. */
static inline double
spin_ratio_from (edmd_engine *sim, gsl_rng *rng, double start)
{
  double t_tr = temperature (sim);
  for (size_t i = 0; i < sim->s.n; i++)
    sim->s.w[i] = sqrt (3 * start * t_tr / sim->inertia)
                  * (2 * gsl_rng_uniform (rng) - 1);
  double sum = 0;
  int samples = 0;
  for (int k = 1; k <= 40; k++)
    {
      advance_ok (sim, 2 * k);
      if (k > 20)
        {
          sum += rot_temperature (sim) / temperature (sim);
          samples++;
        }
    }
  return sum / samples;
}

/* The cell lists hold every disk exactly once, each in the list of the
 * cell its record names, and each disk lies in that cell (moved to the
 * present; TOL allows for round-off at a crossing). */
static inline void
cells_consistent (edmd_engine *sim, double tol)
{
  const edmd_cells *c = &sim->cells;
  size_t n = sim->s.n, found = 0;
  char *seen = calloc (n ? n : 1, 1);
  edmd_sync (sim);
  for (int cy = 0; cy < c->ncy; cy++)
    for (int cx = 0; cx < c->ncx; cx++)
      for (int32_t j = c->head[edmd_cells_slot (c, cx, cy)]; j >= 0;
           j = sim->s.m[j].next)
        {
          const edmd_motion *m = &sim->s.m[j];
          ck_assert_int_lt (j, (int32_t) n);
          ck_assert_msg (!seen[j], "disk %d in two lists", (int) j);
          seen[j] = 1;
          found++;
          ck_assert_int_eq (m->cx, cx);
          ck_assert_int_eq (m->cy, cy);
          ck_assert_double_ge (m->x, cx * c->width - tol);
          ck_assert_double_le (m->x, (cx + 1) * c->width + tol);
          /* the first and last rows of a channel reach to its walls */
          if (c->periodic_y || (cy > 0 && cy < c->ncy - 1))
            {
              ck_assert_double_ge (m->y, c->y0 + cy * c->height - tol);
              ck_assert_double_le (m->y, c->y0 + (cy + 1) * c->height + tol);
            }
        }
  ck_assert_uint_eq (found, n);
  free (seen);
}

#endif
