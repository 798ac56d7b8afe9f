/* Tests of the soft-sphere engine (src/dem): the contact law against the
 * restitution it was built for, conservation, the energy balance, the
 * integrator's order, walls, the neighbour list and checkpoints. */
#include <config.h>
#include <check.h>
#include "check_main.h"
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>
#include <gsl/gsl_fit.h>
#include <hdf5.h>

#include "dem/state.h"
#include "engine.h"
#include "io/h5.h"
#include "io/state.h"
#include "scene_testlib.h"

/* A scene from the text of its sections after [box] Lx = Ly = 40. */
static couette_scene *
make_scene (const char *box, const char *rest)
{
  char text[4096];
  snprintf (text, sizeof text, "[box]\nLx = 40\nLy = 40\n%s\n%s\n", box, rest);
  return test_scene (text);
}

static dem_engine *
make_sim (const couette_scene *scene)
{
  couette_status status;
  dem_engine *sim = dem_alloc (scene, &status);
  ck_assert_msg (sim != NULL, "dem_alloc: %s", status.msg);
  return sim;
}

static void
set_state (dem_engine *sim, const double *x, const double *y, const double *vx,
           const double *vy, const double *omega)
{
  couette_status status;
  int rc = dem_set_state (sim, x, y, vx, vy, omega, 0.0, &status);
  ck_assert_msg (rc == 0, "dem_set_state: %s", status.msg);
}

/* Run until no contact has been open for a few contact durations. */
static void
run_past_contact (dem_engine *sim, double approach)
{
  double t_end = approach + 3 * dem_pair_law (sim)->t_contact
    + 3 * dem_wall_law (sim)->t_contact;
  while (dem_time (sim) < t_end)
    dem_step (sim, 1);
}

/* ---- disk-disk collisions ---- */

/* Two disks on the x axis, touching after a gap closes, with relative
 * normal speed G_N and contact-point tangential speed G_T (from equal
 * spins); PHASE in [0, 1) shifts the first touch by that fraction of a
 * time step.  Returns the post-collision g_n', g_t' (sign of the rule: g_n > 0
 * approaching) and the energy change. */
typedef struct { double g_n, g_t, lost, dissipated, p[2], l; } pp_result;

static pp_result
pp_collision (const char *collisions, double g_n, double g_t, double phase)
{
  char rest[2048];
  couette_scene *scene;
  dem_engine *sim;
  double gap, x[2] = { 19, 21 }, y[2] = { 0, 0 };
  double vx[2] = { 0.5 * g_n, -0.5 * g_n }, vy[2] = { 0, 0 };
  double omega[2] = { 0.5 * g_t, 0.5 * g_t };   /* r = 1 */
  double e0, gx, gy;
  pp_result out;
  size_t i;

  snprintf (rest, sizeof rest, "[particles]\nN = 2\n%s\n[run]\ntime = 1\n"
            "stiffness = 1e7\n", collisions);
  scene = make_scene ("periodic = xy", rest);
  sim = make_sim (scene);
  gap = 0.01 + phase * g_n * dem_dt (sim);
  x[1] += gap;
  set_state (sim, x, y, vx, vy, omega);
  e0 = dem_kinetic_energy (sim);
  run_past_contact (sim, gap / g_n);
  /* Measured along the normal at impact, n = (1, 0), as the hard-disk
   * rule is (the line of centres turns a little after the contact). */
  gx = sim->vx[0] - sim->vx[1];
  gy = sim->vy[0] - sim->vy[1];
  out.g_n = gx;
  out.g_t = gy + (sim->omega ? sim->omega[0] + sim->omega[1] : 0);
  out.lost = e0 - dem_kinetic_energy (sim);
  out.dissipated = dem_tally (sim)->dissipated;
  out.p[0] = out.p[1] = out.l = 0;
  for (i = 0; i < 2; i++)
    {
      out.p[0] += sim->vx[i];
      out.p[1] += sim->vy[i];
      out.l += sim->x[i] * sim->vy[i] - sim->y[i] * sim->vx[i]
        + (sim->omega ? sim->inertia * sim->omega[i] : 0);
    }
  ck_assert_uint_eq (dem_tally (sim)->collisions, 1);
  dem_free (sim);
  scene_free (scene);
  return out;
}

/* The normal restitution of the linear spring-dashpot is exp(-eta t_c)
 * exactly in continuous time; velocity Verlet at t_c/50 changes it by
 * 4e-4 (measured), so 1% is a wide margin that still catches a wrong
 * damping constant (a reduced mass off by 2 gives 10%). */
START_TEST (test_pp_normal_restitution)
{
  static const double e_n[] = { 0.8, 0.9 };
  static const double speed[] = { 0.5, 4 };
  size_t a, b;
  for (a = 0; a < 2; a++)
    for (b = 0; b < 2; b++)
      {
        char c[256];
        pp_result r;
        snprintf (c, sizeof c, "[collisions]\nmodel = smooth\ne_n = %g", e_n[a]);
        r = pp_collision (c, speed[b], 0, 0);
        ck_assert_msg (fabs (-r.g_n / speed[b] - e_n[a]) < 0.01 * e_n[a],
                       "e_n = %g at speed %g: measured %.5f", e_n[a], speed[b],
                       -r.g_n / speed[b]);
      }
}
END_TEST

/* Phases of the first touch within a step that the sticking tests
 * average over.  The dashpot force jumps to gamma_t g_t at the touch
 * (and from it at the release), which a fixed step resolves only to
 * within a step: one collision's e_t scatters by up to +-2.5% at
 * dt = t_c / 50 with the phase of the touch (measured), while the mean
 * over phases -- what a gas sees -- keeps the tuned value. */
#define PHASES 8

/* A sticking collision: the Coulomb limit is never reached (mu = 1000).
 * The tuning of k_t and gamma_t gives e_t exactly for a contact whose
 * normal does not turn; the normal turns by ~ g_t t_c / (2 r), which
 * mixes g_n into g_t: 0.2% at k_n = 1e7 (measured; 2% at k_n = 1e5).
 * So 1% on the mean over phases. */
START_TEST (test_pp_sticking)
{
  static const double e_t[] = { -0.3, -0.6, 0.5 };
  size_t a;
  for (a = 0; a < 3; a++)
    {
      char c[256];
      double g_n = 2, g_t = 0.4, mean_t = 0, mean_n = 0;
      int k;
      snprintf (c, sizeof c, "[collisions]\ne_n = 0.8\ne_t = %g\nmu = 1000", e_t[a]);
      for (k = 0; k < PHASES; k++)
        {
          pp_result r = pp_collision (c, g_n, g_t, (double) k / PHASES);
          mean_t += r.g_t / g_t / PHASES;
          mean_n += -r.g_n / g_n / PHASES;
        }
      ck_assert_msg (fabs (mean_t - e_t[a]) < 0.01 * fabs (e_t[a]),
                     "e_t = %g: measured %.5f", e_t[a], mean_t);
      ck_assert_msg (fabs (mean_n - 0.8) < 0.008, "e_n: %g", mean_n);
    }
}
END_TEST

/* A sliding collision (g_t / g_n = 5, far above Walton's threshold 0.97):
 * Walton's rule gives g_t' = g_t - mu (1 + e_n) g_n (1 + q) / q.  The
 * Coulomb limit acts on |F_n|, whose integral exceeds the normal impulse
 * by the attractive dashpot tail at the end of the contact: +0.55% at
 * e_n = 0.8 (measured), less at 0.9; so 1%. */
START_TEST (test_pp_sliding)
{
  static const double e_n[] = { 0.8, 0.9 };
  size_t a;
  for (a = 0; a < 2; a++)
    {
      char c[256];
      pp_result r;
      double g_n = 2, g_t = 10, q = 0.4;
      double expected = -0.2 * (1 + e_n[a]) * g_n * (1 + q) / q;
      snprintf (c, sizeof c, "[collisions]\ne_n = %g\ne_t = -0.3\nmu = 0.2", e_n[a]);
      r = pp_collision (c, g_n, g_t, 0);
      ck_assert_msg (fabs ((r.g_t - g_t) / expected - 1) < 0.01,
                     "e_n = %g: change of g_t %.5f, Walton %.5f", e_n[a],
                     r.g_t - g_t, expected);
    }
}
END_TEST

/* Momentum is conserved to round-off (pair forces are equal and
 * opposite), angular momentum too (the contact point halves the centre
 * distance); the energy lost equals the dissipation booked in the tally
 * up to the integrator's error, 0.2% at t_c/50 (measured). */
START_TEST (test_pp_conservation)
{
  pp_result r = pp_collision ("[collisions]\ne_n = 0.8\ne_t = -0.3\nmu = 0.2",
                              2, 1.5, 0);
  /* Before: p = (0, 0); L = sum (x vy - y vx) + I omega = I * 1.5. */
  ck_assert_msg (fabs (r.p[0]) < 1e-12 && fabs (r.p[1]) < 1e-12,
                 "momentum (%g, %g)", r.p[0], r.p[1]);
  ck_assert_msg (fabs (r.l - 0.4 * 1.5) < 1e-10, "angular momentum %.15g", r.l);
  ck_assert_msg (r.lost > 0 && fabs (r.dissipated / r.lost - 1) < 0.01,
                 "energy lost %g, dissipated %g", r.lost, r.dissipated);
}
END_TEST

/* ---- disk-wall collisions ---- */

/* One disk above wall disk 10 of the lower wall (x = 20 at t = 0),
 * falling with speed G_N, with spin OMEGA; walls at +-U; PHASE as for
 * pp_collision. */
static pp_result
wall_collision (const char *walls, double g_n, double omega0, double u,
                double phase)
{
  char rest[2048];
  couette_scene *scene;
  dem_engine *sim;
  double gap;
  double x[1] = { 20 }, y[1] = { -20 + 2 }, vx[1] = { 0 }, vy[1] = { -g_n };
  double omega[1] = { omega0 };
  double e0;
  pp_result out;

  snprintf (rest, sizeof rest, "[particles]\nN = 1\n[collisions]\ne_n = 0.8\n"
            "e_t = -0.3\nmu = 0.2\n[walls]\nspacing = 2\nU = %g\n%s\n"
            "[run]\ntime = 1\nstiffness = 1e7\n", u, walls);
  scene = make_scene ("periodic = x", rest);
  sim = make_sim (scene);
  gap = 0.01 + phase * g_n * dem_dt (sim);
  y[0] += gap;
  set_state (sim, x, y, vx, vy, omega);
  e0 = dem_kinetic_energy (sim);
  run_past_contact (sim, gap / g_n);
  /* Along the normal at impact, n = (0, -1), t = (1, 0). */
  out.g_n = -sim->vy[0];
  out.g_t = sim->vx[0] + u + (sim->omega ? sim->omega[0] : 0);
  out.lost = e0 - dem_kinetic_energy (sim);
  out.dissipated = dem_tally (sim)->dissipated;
  out.l = dem_tally (sim)->wall_work[TALLY_LOWER];
  out.p[0] = dem_tally (sim)->wall_impulse[TALLY_LOWER][0];
  out.p[1] = dem_tally (sim)->wall_impulse[TALLY_LOWER][1];
  ck_assert_uint_eq (dem_tally (sim)->wall_collisions[TALLY_LOWER], 1);
  ck_assert_uint_eq (dem_tally (sim)->wall_collisions[TALLY_UPPER], 0);
  ck_assert_uint_eq (dem_tally (sim)->collisions, 0);
  dem_free (sim);
  scene_free (scene);
  return out;
}

/* The wall's own e_n (0.9, the gas has 0.8) with the reduced mass m; a
 * wrong reduced mass (m/2) would give 0.81.  Tolerances as for pairs. */
START_TEST (test_wall_normal_restitution)
{
  pp_result r = wall_collision ("e_n = 0.9\nmu = 0", 3, 0, 0, 0);
  ck_assert_msg (fabs (-r.g_n / 3 - 0.9) < 0.009, "wall e_n: %.5f", -r.g_n / 3);
  /* The wall at rest does no work; it gives the disk the momentum
   * (1 + e_n) m g_n upwards. */
  ck_assert_msg (fabs (r.l) < 1e-12, "work of a wall at rest %g", r.l);
  ck_assert_msg (fabs (r.p[1] / (3 * (1 - r.g_n / 3)) - 1) < 1e-3,
                 "wall impulse %g", r.p[1]);
}
END_TEST

/* Sticking against a wall disk: once driven by spin (wall at rest), once
 * by the wall's motion (U = 0.4 under a disk at rest); mean over phases
 * as for pairs. */
START_TEST (test_wall_sticking)
{
  double spin = 0, moving = 0;
  int k;
  for (k = 0; k < PHASES; k++)
    {
      pp_result a = wall_collision ("mu = 1000", 2, 0.4, 0, (double) k / PHASES);
      pp_result b = wall_collision ("mu = 1000", 2, 0, 0.4, (double) k / PHASES);
      spin += a.g_t / 0.4 / PHASES;
      moving += b.g_t / 0.4 / PHASES;
      /* The moving wall works on the disk: energy lost + wall work =
       * dissipated, to the integrator's error. */
      ck_assert_msg (fabs (b.lost + b.l - b.dissipated) < 0.01 * b.dissipated,
                     "lost %g + work %g != dissipated %g", b.lost, b.l,
                     b.dissipated);
    }
  ck_assert_msg (fabs (spin + 0.3) < 0.003, "spin: e_t %.5f", spin);
  ck_assert_msg (fabs (moving + 0.3) < 0.003, "moving wall: e_t %.5f", moving);
}
END_TEST

/* Sliding on a wall disk: g_t' = g_t - mu (1 + e_n) g_n (1 + q) / q (the
 * tangential reduced mass m q / (1 + q), the normal one m). */
START_TEST (test_wall_sliding)
{
  pp_result r = wall_collision ("", 2, 10, 0, 0);
  double expected = -0.2 * 1.8 * 2 * 1.4 / 0.4;
  ck_assert_msg (fabs ((r.g_t - 10) / expected - 1) < 0.01,
                 "change of g_t %.5f, Walton %.5f", r.g_t - 10, expected);
}
END_TEST

/* With wall disks 2 sigma apart a disk falling midway between two of them
 * meets the flat backstop on their centre line (at its centre height
 * -Ly/2 + r it is still sqrt(5) r from both wall disks), and bounces with
 * the wall's e_n. */
START_TEST (test_backstop)
{
  couette_scene *scene = make_scene ("periodic = x",
                                     "[particles]\nN = 1\n[collisions]\ne_n = 0.8\n"
                                     "[walls]\nspacing = 4\nU = 0\ne_n = 0.9\n"
                                     "[run]\ntime = 1\nstiffness = 1e7\n");
  dem_engine *sim;
  double x[1] = { 2 }, y[1] = { -19 + 0.01 }, vx[1] = { 0 }, vy[1] = { -2 };
  ck_assert (scene->has_backstop);
  sim = make_sim (scene);
  set_state (sim, x, y, vx, vy, NULL);
  run_past_contact (sim, 0.01 / 2);
  ck_assert_uint_eq (dem_tally (sim)->backstop_collisions[TALLY_LOWER], 1);
  ck_assert_uint_eq (dem_tally (sim)->wall_collisions[TALLY_LOWER], 0);
  ck_assert_msg (fabs (sim->vy[0] / 2 - 0.9) < 0.009, "backstop e_n %.5f", sim->vy[0] / 2);
  dem_free (sim);
  scene_free (scene);
}
END_TEST

/* ---- the integrator ---- */

/* Largest energy error (kinetic + stored) during elastic collisions at
 * DT = t_c / STEPS_PER_CONTACT, averaged over impact phases. */
static double
elastic_error (const char *collisions, double steps_per_contact)
{
  char rest[2048];
  couette_scene *scene;
  couette_status status;
  dem_params params;
  double sum = 0;
  int phase, phases = 8;

  snprintf (rest, sizeof rest, "[particles]\nN = 2\n%s\n[run]\ntime = 1\n"
            "stiffness = 1e5\n", collisions);
  scene = make_scene ("periodic = xy", rest);
  ck_assert (dem_params_resolve (scene, &params, &status) == 0);
  scene->dem_dt = params.t_contact / steps_per_contact;
  for (phase = 0; phase < phases; phase++)
    {
      /* Gaps that put the first touch at different points of a step. */
      double gap = 0.001 * (1 + (double) phase / phases);
      double x[2] = { 19, 19 + sqrt (pow (2 + gap, 2) - 0.09) }, y[2] = { 0, 0.3 };
      double vx[2] = { 0.5, -0.5 }, vy[2] = { 0, 0 }, omega[2] = { 0.3, -0.1 };
      dem_engine *sim = make_sim (scene);
      double e0, worst = 0;
      set_state (sim, x, y, vx, vy, omega);
      e0 = dem_kinetic_energy (sim);
      while (dem_time (sim) < 1.1 * gap + 2 * params.t_contact)
        {
          double e;
          dem_step (sim, 1);
          e = fabs (dem_kinetic_energy (sim) + dem_stored_energy (sim) - e0);
          worst = fmax (worst, e);
        }
      sum += worst / e0;
      dem_free (sim);
    }
  scene_free (scene);
  return sum / phases;
}

/* Velocity Verlet is second order: the energy error during a contact
 * falls as dt^2.  Fitted over dt = t_c/20 .. t_c/320, the slope is 2.0
 * (smooth) and 1.9-2.0 (rough, measured); the band 1.7 .. 2.3 rejects a
 * first-order scheme (slope 1) and a lagging dashpot velocity. */
START_TEST (test_convergence_order)
{
  static const char *laws[] = {
    "[collisions]\nmodel = smooth\ne_n = 1",
    "[collisions]\ne_n = 1\ne_t = -1\nmu = 1000",
  };
  size_t a;
  for (a = 0; a < 2; a++)
    {
      double log_dt[5], log_err[5], c0, c1, cov00, cov01, cov11, sumsq;
      int k;
      for (k = 0; k < 5; k++)
        {
          double steps = 20 * pow (2, k);
          log_dt[k] = log (1 / steps);
          log_err[k] = log (elastic_error (laws[a], steps));
        }
      gsl_fit_linear (log_dt, 1, log_err, 1, 5, &c0, &c1, &cov00, &cov01, &cov11,
                      &sumsq);
      ck_assert_msg (c1 > 1.7 && c1 < 2.3, "%s: energy error ~ dt^%.3f",
                     laws[a], c1);
    }
}
END_TEST

/* A time step too long for the contact is refused, naming run.dt. */
START_TEST (test_dt_too_large)
{
  couette_scene *scene = make_scene ("periodic = x",
                                     "[particles]\nN = 10\n[collisions]\ne_n = 0.8\n"
                                     "[walls]\nU = 5\n[run]\ntime = 1\ndt = 0.01\n");
  couette_status status;
  dem_engine *sim = dem_alloc (scene, &status);
  ck_assert_ptr_null (sim);
  ck_assert_int_eq (status.code, COUETTE_EINVAL);
  ck_assert_msg (strstr (status.msg, "run.dt") != NULL, "message: %s", status.msg);
  scene_free (scene);
}
END_TEST

/* The default stiffness meets the overlap bound: an undamped head-on
 * impact on a wall disk at 2U overlaps by max_overlap r. */
START_TEST (test_default_stiffness)
{
  couette_scene *scene = make_scene ("periodic = x",
                                     "[particles]\nN = 10\n[collisions]\ne_n = 0.8\n"
                                     "[walls]\nU = 5\n[run]\ntime = 1\n"
                                     "max_overlap = 0.02\n[init]\ntemperature = 1\n");
  couette_status status;
  dem_params p;
  ck_assert (dem_params_resolve (scene, &p, &status) == 0);
  /* m v^2 / k = overlap^2 */
  ck_assert_double_eq_tol (sqrt (1 * 10 * 10 / p.k_n), 0.02, 1e-12);
  ck_assert_double_eq_tol (p.dt, p.t_contact / 50, 1e-15);
  scene_free (scene);
}
END_TEST

/* ---- many disks ---- */

/* N disks on a lattice in the paper's cell, random velocities. */
static dem_engine *
paper_cell (const char *collisions, int pressure)
{
  char rest[2048];
  couette_scene *scene;
  dem_engine *sim;
  double x[240], y[240], vx[240], vy[240];
  int k;

  snprintf (rest, sizeof rest, "[particles]\nN = 240\n%s\n[walls]\nU = 5\n"
            "[observe]\npressure = %s\nwall_sequences = %s\n"
            "[run]\ntime = 1\nmax_overlap = 0.05\n",
            collisions, pressure ? "yes" : "no", pressure ? "yes" : "no");
  scene = make_scene ("periodic = x", rest);
  sim = make_sim (scene);
  scene_free (scene);
  srand (3);
  for (k = 0; k < 240; k++)
    {
      x[k] = 1 + 2.5 * (k % 16);
      y[k] = -17 + 2.3 * (k / 16);
      vx[k] = 10.0 * rand () / RAND_MAX - 5;
      vy[k] = 10.0 * rand () / RAND_MAX - 5;
    }
  set_state (sim, x, y, vx, vy, NULL);
  return sim;
}

/* Touching pairs by brute force against the list's record. */
static size_t
touching_brute (const dem_engine *sim)
{
  size_t i, j, count = 0;
  for (i = 0; i < sim->n; i++)
    for (j = i + 1; j < sim->n; j++)
      {
        double dx = sim->x[i] - sim->x[j], dy = sim->y[i] - sim->y[j];
        dx -= sim->lx * rint (dx / sim->lx);
        count += dx * dx + dy * dy < 4 * sim->radius * sim->radius;
      }
  return count;
}

/* In the sheared cell: no disk leaves the channel, the list finds every
 * contact, wall sequences are counted when asked, and the energy balance
 * closes: E(t) - E(0) = wall work -
 * dissipated, up to the integrator's error (well under 1% of the energy
 * that passed through). */
START_TEST (test_sheared_cell)
{
  static const char *laws[] = {
    "[collisions]\ne_n = 0.8\ne_t = -0.3\nmu = 0.2",
    "[collisions]\nmodel = smooth\ne_n = 0.8",
  };
  size_t a;
  for (a = 0; a < 2; a++)
    {
      dem_engine *sim = paper_cell (laws[a], 1);
      double e0 = dem_kinetic_energy (sim) + dem_stored_energy (sim);
      couette_tally *t = dem_tally (sim);
      int block;
      for (block = 0; block < 20; block++)
        {
          size_t i, listed = 0, p;
          dem_step (sim, 500);
          for (i = 0; i < sim->n; i++)
            ck_assert_msg (fabs (sim->y[i]) < 20 - 1.5, "disk %zu at y = %g", i, sim->y[i]);
          for (p = 0; p < sim->n_pairs; p++)
            listed += sim->pairs[p].touching;
          ck_assert_uint_eq (listed, touching_brute (sim));
        }
      {
        double e1 = dem_kinetic_energy (sim) + dem_stored_energy (sim);
        double work = t->wall_work[0] + t->wall_work[1];
        double through = fabs (work) + t->dissipated;
        ck_assert_msg (fabs (e1 - e0 - (work - t->dissipated)) < 0.01 * through,
                       "%s: dE = %g, work %g, dissipated %g", laws[a], e1 - e0,
                       work, t->dissipated);
        ck_assert (t->collisions > 100 && t->wall_collisions[0] > 10
                   && t->wall_collisions[1] > 10);
        ck_assert (t->virial[0] > 0 && t->virial[3] > 0);
        /* Sequences are a subset of the wall collisions, and do occur
         * (disks in the band roll over the wall disks). */
        ck_assert (t->wall_sequences[0] + t->wall_sequences[1] > 0);
        ck_assert (t->wall_sequences[0] < t->wall_collisions[0]
                   && t->wall_sequences[1] < t->wall_collisions[1]);
        ck_assert_uint_eq (t->events, 10000);
      }
      ck_assert (dem_rebuilds (sim) > 1);
      dem_free (sim);
    }
}
END_TEST

/* A frame holds wrapped positions with image counts that unwrap them
 * continuously, and spins only for rough disks. */
START_TEST (test_frame)
{
  dem_engine *sim = paper_cell ("[collisions]\nmodel = smooth\ne_n = 0.9", 0);
  couette_frame f;
  double unwrapped[240];
  size_t i;
  int k;
  dem_frame (sim, &f);
  for (i = 0; i < f.n; i++)
    unwrapped[i] = f.x[i] + f.image_x[i] * f.lx;
  for (k = 0; k < 300; k++)
    {
      dem_step (sim, 10);
      dem_frame (sim, &f);
      /* 10 steps move a disk by less than 0.1 (speeds < 20, dt ~ 4e-4). */
      for (i = 0; i < f.n; i++)
        {
          double now = f.x[i] + f.image_x[i] * f.lx;
          ck_assert_msg (fabs (now - unwrapped[i]) < 0.1, "disk %zu jumped by %g",
                         i, now - unwrapped[i]);
          unwrapped[i] = now;
        }
    }
  ck_assert_ptr_null (f.omega);
  ck_assert_ptr_null (f.image_y);
  ck_assert_uint_eq (f.n, 240);
  ck_assert_double_eq_tol (f.t, 3000 * dem_dt (sim), 1e-12);
  for (i = 0; i < f.n; i++)
    {
      ck_assert (f.x[i] >= 0 && f.x[i] < 40);
      ck_assert (f.y[i] > -20 && f.y[i] < 20);
    }
  dem_free (sim);
}
END_TEST

/* Save, run on, load, run on again: the same state bit for bit. */
START_TEST (test_checkpoint)
{
  dem_engine *sim = paper_cell ("[collisions]\ne_n = 0.8\ne_t = -0.3\nmu = 0.2", 0);
  couette_status status;
  const couette_engine_type *engine = &couette_engine_dem;
  char path[] = "/tmp/check_dem_XXXXXX";
  int fd = mkstemp (path);
  double x_first[240], w_first[240], t_first, t_stop;
  hid_t file, group;

  ck_assert (fd >= 0);
  close (fd);
  h5_quiet ();
    ck_assert (engine->step (sim, 0.3, &status) == 0);
  file = H5Fcreate (path, H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT);
  group = H5Gcreate2 (file, "state", H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
  couette_store store = h5_store (&group);
  ck_assert_msg (engine->save (sim, &store, &status) == 0,
                 "save: %s", status.msg);
  t_stop = engine->time (sim);
  ck_assert (engine->step (sim, 0.6, &status) == 0);
  memcpy (x_first, sim->x, sizeof x_first);
  memcpy (w_first, sim->omega, sizeof w_first);
  t_first = engine->time (sim);
  ck_assert_msg (engine->load (sim, &store, &status) == 0,
                 "load: %s", status.msg);
  ck_assert_double_eq (engine->time (sim), t_stop);
  ck_assert (engine->step (sim, 0.6, &status) == 0);
  ck_assert_double_eq (engine->time (sim), t_first);
  ck_assert (memcmp (x_first, sim->x, sizeof x_first) == 0);
  ck_assert (memcmp (w_first, sim->omega, sizeof w_first) == 0);
  H5Gclose (group);
  H5Fclose (file);
  unlink (path);
  engine->free (sim);
}
END_TEST

static Suite *
dem_suite (void)
{
  Suite *s = suite_create ("dem");
  TCase *law = tcase_create ("law");
  TCase *walls = tcase_create ("walls");
  TCase *integrator = tcase_create ("integrator");
  TCase *cell = tcase_create ("cell");

  tcase_add_test (law, test_pp_normal_restitution);
  tcase_add_test (law, test_pp_sticking);
  tcase_add_test (law, test_pp_sliding);
  tcase_add_test (law, test_pp_conservation);
  tcase_add_test (walls, test_wall_normal_restitution);
  tcase_add_test (walls, test_wall_sticking);
  tcase_add_test (walls, test_wall_sliding);
  tcase_add_test (walls, test_backstop);
  tcase_add_test (integrator, test_convergence_order);
  tcase_add_test (integrator, test_dt_too_large);
  tcase_add_test (integrator, test_default_stiffness);
  tcase_add_test (cell, test_sheared_cell);
  tcase_add_test (cell, test_frame);
  tcase_add_test (cell, test_checkpoint);
  tcase_set_timeout (cell, 60);
  suite_add_tcase (s, law);
  suite_add_tcase (s, walls);
  suite_add_tcase (s, integrator);
  suite_add_tcase (s, cell);
  return s;
}

int
main (void)
{
  return check_run (dem_suite ());
}
