/* The event-driven engine on its own: conservation laws over many
 * collisions, and the hard cases (dense inelastic flow, a crystal at a
 * wall, grazing collisions, disks between wall disks, overlaps, collapse,
 * long runs with time rebasing).
 *
 * Reference for the conservation laws: the collision rule conserves
 * momentum and (for e_n = 1 with e_t = +-1) energy exactly, and between
 * collisions the motion is free (src/edmd/collide.h); so
 * over a run the only errors are round-off, ~1e-16 per collision, which
 * grows like a random walk: after 1e6 collisions about 1e-13 relative. */
#include <config.h>
#include <check.h>
#include "check_main.h"
#include <math.h>
#include <stdlib.h>
#include <string.h>
#include "init.h"
#include "edmd_testlib.h"

/* Relative round-off allowed for quantities conserved exactly, after up
 * to ~1e6 collisions (see above), with a factor 100 of margin. */
#define CONSERVED 1e-11

/* Run an elastic smooth fluid to T_END: energy and momentum conserved to
 * round-off, nothing dissipated, no overlap, the cell lists intact. */
static void
run_elastic (edmd_engine *sim, double t_end)
{
  double e0 = edmd_kinetic_energy (sim), p0[2], p1[2];
  momentum (sim, p0);
  advance_ok (sim, t_end);
  momentum (sim, p1);
  ck_assert_double_eq_tol (edmd_kinetic_energy (sim), e0, CONSERVED * e0);
  double pscale = sqrt (2 * e0 * sim->mass * sim->s.n);
  ck_assert_double_eq_tol (p1[0], p0[0], CONSERVED * pscale);
  ck_assert_double_eq_tol (p1[1], p0[1], CONSERVED * pscale);
  ck_assert_double_lt (edmd_max_overlap (sim, NULL), 1e-9);
  ck_assert_double_eq (sim->tally.dissipated, 0);
  cells_consistent (sim, 1e-9);
}

START_TEST (elastic_smooth_periodic)
{
  couette_scene *sc = test_scene ("[box]\nLx = 30\nLy = 30\nperiodic = xy\n"
                                  "[particles]\narea_fraction = 0.4\nradius = 0.5\n"
                                  "[collisions]\nmodel = smooth\ne_n = 1\n"
                                  "[run]\ntime = 1\nrebase_every = 7\n");
  edmd_engine *sim = test_engine (sc, 1);
  run_elastic (sim, 200);
  ck_assert_uint_gt (sim->tally.collisions, 150000);
  edmd_free (sim);
  scene_free (sc);
}
END_TEST

/* A rebase interval that binary floating point cannot hold exactly: the
 * instants k 0.7 divided by 0.7 round below k (k = 3, 6, 12, ...), where
 * the next rebase instant must still lie ahead of the last one (it once
 * came out equal to it, and the run never got past t = 2.1). */
START_TEST (rebase_interval_not_exact_in_binary)
{
  couette_scene *sc = test_scene ("[box]\nLx = 20\nLy = 20\nperiodic = xy\n"
                                  "[particles]\nN = 40\nradius = 0.5\n"
                                  "[collisions]\nmodel = smooth\ne_n = 1\n"
                                  "[run]\ntime = 1\nrebase_every = 0.7\n");
  edmd_engine *sim = test_engine (sc, 2);
  advance_ok (sim, 20.0);
  ck_assert_double_eq (sim->clock, 20.0);
  edmd_free (sim);
  scene_free (sc);
}
END_TEST

/* The smallest periodic boxes: 3 cells a side, where a disk and its
 * image can both lie in the cells around another (the engine then
 * predicts afresh after every crossing, cells.narrow), and 5 cells, the
 * smallest where it carries its candidate collision across a crossing.
 * Both must stay exact: a missed collision would leave an overlap, a
 * wrong image a jump in energy or momentum. */
START_TEST (narrow_periodic_boxes)
{
  const char *boxes[] = { "Lx = 3.5\nLy = 5.2\n", "Lx = 5.5\nLy = 5.5\n" };
  const int disks[] = { 6, 10 };
  for (int b = 0; b < 2; b++)
    {
      char text[512];
      snprintf (text, sizeof text, "[box]\n%speriodic = xy\n[particles]\n"
                "N = %d\nradius = 0.5\n[collisions]\nmodel = smooth\n"
                "e_n = 1\n[run]\ntime = 1\n", boxes[b], disks[b]);
      couette_scene *sc = test_scene (text);
      edmd_engine *sim = test_engine (sc, 3);
      ck_assert_int_eq (sim->cells.narrow, b == 0);
      run_elastic (sim, 2000);
      ck_assert_uint_gt (sim->tally.collisions, 10000);
      edmd_free (sim);
      scene_free (sc);
    }
}
END_TEST

/* Perfectly rough elastic disks (e_t = -1, never sliding): translational
 * plus rotational energy conserved, and energy flows into the spins. */
START_TEST (elastic_rough_periodic)
{
  couette_scene *sc = test_scene ("[box]\nLx = 30\nLy = 30\nperiodic = xy\n"
                                  "[particles]\narea_fraction = 0.3\nradius = 0.5\n"
                                  "inertia_q = 0.5\n"
                                  "[collisions]\ne_n = 1\ne_t = -1\nmu = 1e9\n"
                                  "[run]\ntime = 1\n");
  edmd_engine *sim = test_engine (sc, 2);
  double e0 = edmd_kinetic_energy (sim), p0[2], p1[2];
  momentum (sim, p0);
  advance_ok (sim, 200);
  momentum (sim, p1);
  double rot = 0;
  for (size_t i = 0; i < sim->s.n; i++)
    rot += 0.5 * sim->inertia * sim->s.w[i] * sim->s.w[i];
  ck_assert_uint_gt (sim->tally.collisions, 60000);
  ck_assert_double_eq_tol (edmd_kinetic_energy (sim), e0, CONSERVED * e0);
  ck_assert_double_gt (rot, 0.1 * e0);
  double pscale = sqrt (2 * e0 * sim->mass * sim->s.n);
  ck_assert_double_eq_tol (p1[0], p0[0], CONSERVED * pscale);
  edmd_free (sim);
  scene_free (sc);
}
END_TEST

/* Inelastic rough disks: the energy lost equals the tally's dissipation,
 * collision by collision summed (both exact but for round-off). */
START_TEST (inelastic_energy_bookkeeping)
{
  couette_scene *sc = test_scene ("[box]\nLx = 30\nLy = 30\nperiodic = xy\n"
                                  "[particles]\narea_fraction = 0.3\nradius = 0.5\n"
                                  "[collisions]\ne_n = 0.9\ne_t = -0.3\nmu = 0.2\n"
                                  "[run]\ntime = 1\n");
  edmd_engine *sim = test_engine (sc, 3);
  double e0 = edmd_kinetic_energy (sim);
  advance_ok (sim, 20);
  double e1 = edmd_kinetic_energy (sim);
  ck_assert_double_lt (e1, 0.5 * e0);
  ck_assert_double_eq_tol (e0 - e1, sim->tally.dissipated, CONSERVED * e0);
  edmd_free (sim);
  scene_free (sc);
}
END_TEST

/* The sheared cell at high density and e_n = 0.6: no overlap beyond
 * 1e-9 sigma, nobody outside the channel, and the energy balance closes
 * exactly: E(T) - E(0) = wall work - dissipation.  (At this density the
 * flow may end in inelastic collapse, which must be clean.) */
START_TEST (dense_inelastic_couette)
{
  couette_scene *sc = test_scene ("[box]\nLx = 40\nLy = 40\n"
                                  "[particles]\nN = 250\n"
                                  "[collisions]\ne_n = 0.6\ne_t = -0.3\nmu = 0.2\n"
                                  "[walls]\nU = 5\n[run]\ntime = 1\nrebase_every = 10\n");
  edmd_engine *sim = test_engine (sc, 4);
  double e0 = edmd_kinetic_energy (sim);
  couette_status st;
  couette_status_clear (&st);
  int rc = edmd_advance (sim, 400, &st);
  ck_assert_msg (rc == 0 || rc == COUETTE_ECOLLAPSE, "%s", st.msg);
  ck_assert_uint_gt (sim->tally.collisions, 100000);
  size_t outside;
  ck_assert_double_lt (edmd_max_overlap (sim, &outside), 1e-9);
  ck_assert_uint_eq (outside, 0);
  cells_consistent (sim, 1e-9);
  double work = sim->tally.wall_work[0] + sim->tally.wall_work[1];
  double e1 = edmd_kinetic_energy (sim);
  ck_assert_double_eq_tol (e1 - e0, work - sim->tally.dissipated,
                           CONSERVED * work);
  /* momentum in y changes only by the walls' impulses */
  double p[2];
  momentum (sim, p);
  ck_assert_double_eq_tol (p[1], sim->tally.wall_impulse[0][1]
                                 + sim->tally.wall_impulse[1][1],
                           CONSERVED * fabs (sim->tally.wall_impulse[0][1]));
  edmd_free (sim);
  scene_free (sc);
}
END_TEST

/* A crystal at the lower wall, moving with it, under a falling gas: no
 * overlaps, nobody escapes, and the run stops cleanly with inelastic
 * collapse (disks pressed into the wall's bumps bounce to rest, as a ball
 * on a floor does: infinitely many collisions in finite time) -- it never
 * hangs.  With the TC model the same run goes on to the end. */
START_TEST (crystal_at_wall)
{
  for (int use_tc = 0; use_tc < 2; use_tc++)
    {
#define CRYSTAL(collisions)                                                    \
  "[box]\nLx = 20\nLy = 20\n[particles]\nN = 60\n"                              \
  "[collisions]\ne_n = 0.6\ne_t = -0.3\nmu = 0.2\n" collisions                  \
  "[walls]\nU = 1\n[run]\ntime = 1\n"
      couette_scene *sc = test_scene (use_tc ? CRYSTAL ("tc = 1e-4\ncollapse = tc\n")
                                             : CRYSTAL (""));
#undef CRYSTAL
      size_t n = sc->n, k = 0;
      double x[60], y[60], vx[60], vy[60];
      /* three rows of a triangular crystal, 9 disks a row (lattice
       * constant 20/9 = 1.11 sigma), the first just clear of the wall
       * disks (their tops at y = -8), all moving with the lower wall */
      double a = 20.0 / 9, h = sqrt (3) / 2 * a;
      gsl_rng *rng = gsl_rng_alloc (gsl_rng_mt19937);
      for (int row = 0; row < 3; row++)
        for (int c = 0; c < 9; c++, k++)
          {
            x[k] = (c + 0.5 * (row % 2)) * a;
            y[k] = -10 + 2 + 1 + 1e-3 + row * h;
            vx[k] = -1 + 1e-3 * (gsl_rng_uniform (rng) - 0.5);
            vy[k] = 1e-3 * (gsl_rng_uniform (rng) - 0.5);
          }
      /* a gas above, on a loose lattice, falling on the crystal */
      for (; k < n; k++)
        {
          size_t m = k - 27;
          x[k] = (double) (m % 9) * a + 0.5;
          y[k] = -1 + (double) (m / 9) * 3;
          vx[k] = 2 * (gsl_rng_uniform (rng) - 0.5);
          vy[k] = -2 - gsl_rng_uniform (rng);
        }
      couette_status st;
      couette_status_clear (&st);
      edmd_engine *sim = edmd_alloc (sc, x, y, vx, vy, NULL, 0, &st);
      ck_assert_msg (sim != NULL, "%s", st.msg);
      size_t outside;
      ck_assert_double_lt (edmd_max_overlap (sim, &outside), 1e-9);
      int rc = edmd_advance (sim, 200, &st);
      if (use_tc)
        {
          ck_assert_msg (rc == 0, "%s", st.msg);
          ck_assert_uint_gt (sim->tally.wall_collisions[0], 200);
        }
      else
        {
          ck_assert_int_eq (rc, COUETTE_ECOLLAPSE);
          ck_assert (strstr (st.msg, "inelastic collapse") != NULL);
          ck_assert_uint_gt (sim->tally.wall_collisions[0], 10);
        }
      ck_assert_double_lt (edmd_max_overlap (sim, &outside), 1e-9);
      ck_assert_uint_eq (outside, 0);
      gsl_rng_free (rng);
      edmd_free (sim);
      scene_free (sc);
    }
}
END_TEST

/* Wall sequences (a disk hitting two different wall disks of one wall
 * with no other collision between) are counted only when asked for, on
 * both walls of the sheared cell, and are fewer than the wall collisions
 * they are made of. */
START_TEST (wall_sequences)
{
  for (int asked = 0; asked < 2; asked++)
    {
#define CELL(observe)                                                          \
  "[box]\nLx = 40\nLy = 40\n[particles]\nN = 240\n[collisions]\ne_n = 0.9\n"     \
  "e_t = -0.3\nmu = 0.2\n[walls]\nU = 5\n[run]\ntime = 1\n" observe
      couette_scene *sc = test_scene (asked ? CELL ("[observe]\nwall_sequences = yes\n")
                                            : CELL (""));
#undef CELL
      edmd_engine *sim = test_engine (sc, 7);
      advance_ok (sim, 300);
      for (int w = 0; w < 2; w++)
        {
          /* 1041 +- 27 per wall over 48 seeds (couette simulate on
           * this scene): 800 is 9 standard deviations below, so the
           * check fails only if wall collisions go missing. */
          ck_assert_uint_gt (sim->tally.wall_collisions[w], 800);
          if (asked)
            {
              ck_assert_uint_gt (sim->tally.wall_sequences[w], 10);
              ck_assert_uint_lt (sim->tally.wall_sequences[w],
                                 sim->tally.wall_collisions[w]);
            }
          else
            ck_assert_uint_eq (sim->tally.wall_sequences[w], 0);
        }
      edmd_free (sim);
      scene_free (sc);
    }
}
END_TEST

static edmd_engine *
two_disks (couette_scene *sc, double b, double *vx1)
{
  /* disk 0 at rest at (10, 0); disk 1 comes from x = 2 along y = b */
  double x[2] = { 10, 2 }, y[2] = { 0, b }, vx[2] = { 0, 1 }, vy[2] = { 0, 0 };
  couette_status st;
  couette_status_clear (&st);
  edmd_engine *sim = edmd_alloc (sc, x, y, vx, vy, NULL, 0, &st);
  ck_assert_msg (sim != NULL, "%s", st.msg);
  advance_ok (sim, 20);
  *vx1 = sim->s.m[sim->s.id[0] == 1 ? 0 : 1].vx;
  return sim;
}

/* Grazing collisions: impact parameter a hair below sigma collides (and
 * barely deflects), a hair above does not; no overlap either way. */
START_TEST (grazing)
{
  couette_scene *sc = test_scene ("[box]\nLx = 30\nLy = 30\nperiodic = xy\n"
                                  "[particles]\nN = 2\nradius = 1\n"
                                  "[collisions]\nmodel = smooth\ne_n = 1\n"
                                  "[run]\ntime = 1\n");
  double v;
  edmd_engine *sim = two_disks (sc, 2 * (1 - 1e-10), &v);
  ck_assert_uint_eq (sim->tally.collisions, 1);
  ck_assert_double_lt (fabs (v - 1), 1e-8);
  ck_assert_double_lt (edmd_max_overlap (sim, NULL), 1e-9);
  edmd_free (sim);
  sim = two_disks (sc, 2 * (1 + 1e-10), &v);
  ck_assert_uint_eq (sim->tally.collisions, 0);
  ck_assert_double_eq (v, 1);
  edmd_free (sim);
  sim = two_disks (sc, 0, &v);        /* head on: velocities exchange */
  ck_assert_uint_eq (sim->tally.collisions, 1);
  ck_assert_double_eq_tol (v, 0, 1e-15);
  edmd_free (sim);
  scene_free (sc);
}
END_TEST

/* A disk sitting in the gap between two touching wall disks, moving with
 * the wall, hammered from above: it stays in the channel.  With wide
 * spacing (d = 2.5 sigma) the backstop holds a disk that falls into a gap. */
START_TEST (between_wall_disks)
{
  const char *scenes[2] = {
    "[box]\nLx = 20\nLy = 20\n[particles]\nN = 2\n"
    "[collisions]\ne_n = 0.8\ne_t = -0.3\nmu = 0.2\n[walls]\nU = 1\n[run]\ntime = 1\n",
    "[box]\nLx = 20\nLy = 20\n[particles]\nN = 2\n"
    "[collisions]\ne_n = 0.8\ne_t = -0.3\nmu = 0.2\n[walls]\nU = 1\nspacing = 5\n"
    "[run]\ntime = 1\n" };
  for (int k = 0; k < 2; k++)
    {
      couette_scene *sc = test_scene (scenes[k]);
      ck_assert_int_eq (sc->has_backstop, k == 1);
      double d = sc->wall_spacing, sigma = 2;
      /* disk 0 in the gap at x = d/2 touching both wall disks (or the
       * backstop); disk 1 above it, falling. */
      double y0 = k ? -10 + 1 : -10 + sqrt (sigma * sigma - d * d / 4);
      double x[2] = { d / 2, d / 2 }, y[2] = { y0 * (1 - 1e-12), y0 + 5 };
      double vx[2] = { -1, -1 }, vy[2] = { 0, -3 };
      couette_status st;
      couette_status_clear (&st);
      edmd_engine *sim = edmd_alloc (sc, x, y, vx, vy, NULL, 0, &st);
      ck_assert_msg (sim != NULL, "%s", st.msg);
      int rc = edmd_advance (sim, 100, &st);
      ck_assert_msg (rc == 0 || rc == COUETTE_ECOLLAPSE, "%s", st.msg);
      size_t outside;
      ck_assert_double_lt (edmd_max_overlap (sim, &outside), 1e-9);
      ck_assert_uint_eq (outside, 0);
      ck_assert_uint_gt (sim->tally.collisions, 0);
      if (k)
        ck_assert_uint_gt (sim->tally.backstop_collisions[0], 0);
      else
        ck_assert_uint_gt (sim->tally.wall_collisions[0], 0);
      edmd_free (sim);
      scene_free (sc);
    }
}
END_TEST

/* Round-off overlaps: an approaching overlapping pair collides at once
 * (and is counted), a receding one is left alone. */
START_TEST (overlap_resolution)
{
  couette_scene *sc = test_scene ("[box]\nLx = 30\nLy = 30\nperiodic = xy\n"
                                  "[particles]\nN = 2\nradius = 1\n"
                                  "[collisions]\nmodel = smooth\ne_n = 1\n"
                                  "[run]\ntime = 1\n");
  for (int approaching = 0; approaching < 2; approaching++)
    {
      double s = approaching ? 1 : -1;
      double x[2] = { 10, 12 - 1e-6 }, y[2] = { 0, 0 };
      double vx[2] = { s, -s }, vy[2] = { 0, 0 };
      couette_status st;
      couette_status_clear (&st);
      edmd_engine *sim = edmd_alloc (sc, x, y, vx, vy, NULL, 0, &st);
      advance_ok (sim, 1);
      ck_assert_uint_eq (sim->tally.collisions, (unsigned) approaching);
      ck_assert_uint_eq (sim->tally.overlaps_fixed, (unsigned) approaching);
      /* either way they now recede */
      double dv = sim->s.m[1].vx - sim->s.m[0].vx;
      ck_assert_double_gt (dv * (sim->s.id[1] == 1 ? 1 : -1), 0);
      edmd_free (sim);
    }
  scene_free (sc);
}
END_TEST

static const char *collapse_scene =
  "[box]\nLx = 30\nLy = 30\nperiodic = xy\n[particles]\nN = 3\nradius = 1\n"
  "[collisions]\nmodel = smooth\ne_n = 0.05\ncollapse_dt = 1e-9\ntc = %g\n"
  "[run]\ntime = 1\n";

/* Three disks on a line with e_n = 0.05 < 7 - 4 sqrt(3) collapse in
 * finite time (McNamara & Young 1992): the engine stops with the place
 * and time; with the TC model (tc > 0) it runs on. */
START_TEST (collapse_and_tc)
{
  for (int tc = 0; tc < 2; tc++)
    {
      char text[512];
      snprintf (text, sizeof text, collapse_scene, tc ? 1e-3 : 0.0);
      couette_scene *sc = test_scene (text);
      double x[3] = { 10, 14, 18 }, y[3] = { 0, 0, 0 };
      double vx[3] = { 1, 0, -1 }, vy[3] = { 0, 0, 0 };
      couette_status st;
      couette_status_clear (&st);
      edmd_engine *sim = edmd_alloc (sc, x, y, vx, vy, NULL, 0, &st);
      int rc = edmd_advance (sim, 50, &st);
      if (tc)
        {
          ck_assert_msg (rc == 0, "%s", st.msg);
          ck_assert_double_eq (edmd_time (sim), 50);
          ck_assert_uint_gt (sim->tally.tc_elastic, 0);
        }
      else
        {
          ck_assert_uint_eq (sim->tally.tc_elastic, 0);
          ck_assert_int_eq (rc, COUETTE_ECOLLAPSE);
          ck_assert (strstr (st.msg, "inelastic collapse at t = ") != NULL);
          ck_assert_double_lt (edmd_time (sim), 50);
        }
      ck_assert_double_lt (edmd_max_overlap (sim, NULL), 1e-9);
      edmd_free (sim);
      scene_free (sc);
    }
}
END_TEST

/* The TC rule itself: A hits B at t = 0.5 (inelastic, e_n = 1/2, so B
 * leaves at 3/4), B hits C a DELAY later.  Within tc of B's collision with
 * A the second collision is elastic: only the first one's loss (1 - e^2)
 * g^2 / 4 = 3/16 is dissipated; after tc it loses its own, 3/16 (3/4)^2. */
START_TEST (tc_rule)
{
  const double tc = 0.01, e = 0.5, first = (1 - e * e) / 4;
  const double second = first * (1 + e) / 2 * (1 + e) / 2;
  for (int late = 0; late < 2; late++)
    {
      char text[512];
      snprintf (text, sizeof text, collapse_scene, tc);
      couette_scene *sc = test_scene (text);
      sc->gas.e_n = e;
      double delay = late ? 2 * tc : 0.5 * tc;
      double x[3] = { 10, 12.5, 14.5 + 0.75 * delay }, y[3] = { 0, 0, 0 };
      double vx[3] = { 1, 0, 0 }, vy[3] = { 0, 0, 0 };
      couette_status st;
      couette_status_clear (&st);
      edmd_engine *sim = edmd_alloc (sc, x, y, vx, vy, NULL, 0, &st);
      ck_assert_msg (sim != NULL, "%s", st.msg);
      /* before A, left at 1/4, can reach the slower B again */
      ck_assert_int_eq (edmd_advance (sim, 0.5 + 1.1 * delay, &st), 0);
      ck_assert_uint_eq (sim->tally.collisions, 2);
      ck_assert_uint_eq (sim->tally.tc_elastic, late ? 0 : 1);
      /* the impulse form of the loss is exact to a few ulps */
      ck_assert_double_eq_tol (sim->tally.dissipated,
                               late ? first + second : first, 1e-14);
      edmd_free (sim);
      scene_free (sc);
    }
}
END_TEST

/* A long run of a lone disk crossing cells and the periodic boundaries
 * 1e5 times, with rebasing every 10: its unwrapped position stays on the
 * exact straight line to round-off of the rebasing itself. */
START_TEST (rebasing_long_run)
{
  couette_scene *sc = test_scene ("[box]\nLx = 12\nLy = 12\nperiodic = xy\n"
                                  "[particles]\nN = 1\nradius = 1\n"
                                  "[collisions]\nmodel = smooth\ne_n = 1\n"
                                  "[run]\ntime = 1\nrebase_every = 10\n");
  double x[1] = { 1.25 }, y[1] = { -3.5 }, vx[1] = { 3.0 / 7 }, vy[1] = { sqrt (2) };
  couette_status st;
  couette_status_clear (&st);
  edmd_engine *sim = edmd_alloc (sc, x, y, vx, vy, NULL, 0, &st);
  double t = 1e5;
  advance_ok (sim, t);
  couette_frame f;
  edmd_frame (sim, &f);
  ck_assert_double_eq (f.t, t);
  double ux = f.x[0] + f.image_x[0] * 12.0, uy = f.y[0] + f.image_y[0] * 12.0;
  /* each of the 1e4 rebasings adds at most an ulp of |x| ~ 12: 1e4 * 2e-15 */
  ck_assert_double_eq_tol (ux, 1.25 + vx[0] * t, 1e-10);
  ck_assert_double_eq_tol (uy, -3.5 + vy[0] * t, 1e-10);
  ck_assert_uint_gt (sim->tally.events, 10000);
  edmd_free (sim);
  scene_free (sc);
}
END_TEST

int
main (void)
{
  Suite *s = suite_create ("edmd");
  TCase *tc = tcase_create ("engine");
  tcase_set_timeout (tc, 60);
  tcase_add_test (tc, elastic_smooth_periodic);
  tcase_add_test (tc, narrow_periodic_boxes);
  tcase_add_test (tc, rebase_interval_not_exact_in_binary);
  tcase_add_test (tc, elastic_rough_periodic);
  tcase_add_test (tc, inelastic_energy_bookkeeping);
  tcase_add_test (tc, dense_inelastic_couette);
  tcase_add_test (tc, crystal_at_wall);
  tcase_add_test (tc, wall_sequences);
  tcase_add_test (tc, grazing);
  tcase_add_test (tc, between_wall_disks);
  tcase_add_test (tc, overlap_resolution);
  tcase_add_test (tc, collapse_and_tc);
  tcase_add_test (tc, tc_rule);
  tcase_add_test (tc, rebasing_long_run);
  suite_add_tcase (s, tc);
  return check_run (s);
}
