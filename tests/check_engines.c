/* couette: every engine of the engine table (engine.h) against the same
 * contract, as GSL's tests loop over the solver types:
 *   - the frame contract: N disks in the box, the scene's mass and radius,
 *     spins exactly for rough disks, no y images between walls, the
 *     frame's time the engine's time, which stands at the time asked for
 *     (a time-step engine at most one step past it);
 *   - conservation: an elastic smooth gas in a periodic box keeps its
 *     momentum and kinetic energy;
 *   - the power balance: in the paper's sheared cell the kinetic energy
 *     gained equals the walls' work minus the dissipation in the tally;
 *   - exact resume: saved, stepped on, loaded and stepped again, an
 *     engine repeats its state and tally bit for bit.
 * Where the engines differ in how exact a law holds, the row of
 * tolerances below says why. */
#include <config.h>
#include <check.h>
#include "check_main.h"
#include <math.h>
#include <string.h>
#include <gsl/gsl_rng.h>
#include "engine.h"
#include "memstore.h"
#include "scene_testlib.h"

/* Per engine: how exactly its laws hold (the numbers measured on these
 * scenes in brackets). */
typedef struct
{
  const char *name;
  /* kinetic energy of the elastic gas, relative: edmd collides
   * instantaneously, so only round-off of ~1e4 collisions moves it
   * (1e-14); dem holds energy in the springs of the contacts open at
   * either end and velocity Verlet errs by O(dt^2) (3e-5) */
  double energy;
  /* power balance, relative to the walls' work: edmd books each
   * collision's exact loss (1e-15); dem misses the springs' energy open
   * at the start (1.1e-2 of the work here) and books the dashpot losses
   * and the wall work once per step (0.8e-2) */
  double balance;
  /* how far past the time asked for the engine may stop: edmd stops on
   * it; dem at the first step at or past it, dt = t_c / 50 ~ 1e-4 here */
  double overshoot;
} tolerance;

static const tolerance tolerances[] = {
  { "edmd", 1e-10, 1e-9, 0 },
  { "dem", 1e-3, 5e-2, 1e-3 },
};

static const char gas_ini[] =
  "[box]\nLx = 20\nLy = 20\nperiodic = xy\n"
  "[particles]\nN = 60\n"
  "[collisions]\nmodel = smooth\ne_n = 1\n"
  "[init]\ntemperature = 1\nseed = 3\n"
  "[run]\ntime = 1\n";

static const char cell_ini[] =
  "[box]\nLx = 40\nLy = 40\n[particles]\nN = 240\n"
  "[collisions]\ne_n = 0.8\ne_t = -0.3\nmu = 0.2\n"
  "[walls]\nU = 5\n[init]\nseed = 1\n[run]\ntime = 1\n";

static const tolerance *
tolerance_of (const char *name)
{
  for (size_t k = 0; k < sizeof tolerances / sizeof *tolerances; k++)
    if (!strcmp (tolerances[k].name, name))
      return &tolerances[k];
  ck_abort_msg ("engine %s has no row of tolerances", name);
  return NULL;
}

/* The engine of row K on the scene TEXT. */
static couette_engine *
engine_of (int k, const char *text, couette_scene **scene)
{
  couette_status st;
  couette_status_clear (&st);
  *scene = test_scene (text);
  (*scene)->engine = (scene_engine) k;
  gsl_rng *rng = gsl_rng_alloc (gsl_rng_mt19937);
  gsl_rng_set (rng, (*scene)->seed);
  couette_engine *e = engine_alloc (*scene, rng, &st);
  gsl_rng_free (rng);
  ck_assert_msg (e != NULL, "%s: %s", couette_engine_types[k]->name, st.msg);
  ck_assert_ptr_eq (e->type, couette_engine_types[k]);
  return e;
}

/* CHECK on every engine of the table, each on scene TEXT. */
typedef void (*engine_check) (couette_engine *e, const couette_scene *s);

/* CHECK on every row of the engine table; the number of rows checked */
static int
for_each_engine (const char *text, engine_check check)
{
  int k;
  for (k = 0; couette_engine_types[k]; k++)
    {
      couette_scene *s;
      couette_engine *e = engine_of (k, text, &s);
      check (e, s);
      engine_free (e);
      scene_free (s);
    }
  return k;
}

/* both engines, edmd and dem, are in the table and were checked */
#define ENGINES 2

static void
step (couette_engine *e, double t)
{
  couette_status st;
  couette_status_clear (&st);
  ck_assert_msg (engine_step (e, t, &st) == 0, "%s: %s", e->type->name, st.msg);
  double overshoot = engine_time (e) - t;
  /* a time-step engine may stop round-off short of a step boundary */
  ck_assert_msg (overshoot >= -1e-12 && overshoot <= tolerance_of (e->type->name)->overshoot,
                 "%s: asked for t = %g, stands at %.17g", e->type->name, t, engine_time (e));
}

static double
kinetic (const couette_frame *f)
{
  double k = 0;
  for (size_t i = 0; i < f->n; i++)
    k += 0.5 * f->mass * (f->vx[i] * f->vx[i] + f->vy[i] * f->vy[i])
         + (f->omega ? 0.5 * f->inertia * f->omega[i] * f->omega[i] : 0);
  return k;
}

static void
momentum (const couette_frame *f, double p[2])
{
  p[0] = p[1] = 0;
  for (size_t i = 0; i < f->n; i++)
    p[0] += f->mass * f->vx[i], p[1] += f->mass * f->vy[i];
}

static void
frame_contract (couette_engine *e, const couette_scene *s)
{
  couette_frame f;
  engine_frame (e, &f);
  ck_assert_uint_eq (f.n, s->n);
  ck_assert_double_eq (f.t, engine_time (e));
  ck_assert_double_eq (f.mass, s->mass);
  ck_assert_double_eq (f.radius, s->radius);
  ck_assert_double_eq (f.lx, s->lx);
  ck_assert_double_eq (f.ly, s->ly);
  ck_assert_msg (!f.omega == (s->model == SCENE_MODEL_SMOOTH), "%s: spins", e->type->name);
  ck_assert_msg (!f.image_y == (s->periodic == SCENE_PERIODIC_X), "%s: y images",
                 e->type->name);
  for (size_t i = 0; i < f.n; i++)
    {
      ck_assert_msg (f.x[i] >= 0 && f.x[i] < f.lx, "%s: x[%zu] = %g", e->type->name, i, f.x[i]);
      ck_assert_msg (f.y[i] > -0.5 * f.ly && f.y[i] < 0.5 * f.ly, "%s: y[%zu] = %g",
                     e->type->name, i, f.y[i]);
    }
}

static void
check_frames (couette_engine *e, const couette_scene *s)
{
  frame_contract (e, s);
  step (e, 0.37);
  frame_contract (e, s);
  step (e, 1.5);
  frame_contract (e, s);
}

START_TEST (frame_and_time)
{
  ck_assert_int_eq (for_each_engine (gas_ini, check_frames), ENGINES);
  ck_assert_int_eq (for_each_engine (cell_ini, check_frames), ENGINES);
}
END_TEST

static void
check_conservation (couette_engine *e, const couette_scene *s)
{
  couette_frame f;
  engine_frame (e, &f);
  double p0[2], p[2], k0 = kinetic (&f);
  momentum (&f, p0);
  step (e, 20);
  ck_assert_uint_gt (engine_tally (e)->collisions, 1000);
  engine_frame (e, &f);
  momentum (&f, p);
  /* pairwise equal and opposite impulses or forces: round-off only,
   * on a total momentum of order sqrt (N) m sqrt (T) */
  ck_assert_msg (fabs (p[0] - p0[0]) < 1e-9 && fabs (p[1] - p0[1]) < 1e-9,
                 "%s: momentum (%g, %g) -> (%g, %g)", e->type->name, p0[0], p0[1],
                 p[0], p[1]);
  double rel = fabs (kinetic (&f) - k0) / k0;
  ck_assert_msg (rel < tolerance_of (e->type->name)->energy,
                 "%s: kinetic energy %.17g -> %.17g (%g)", e->type->name, k0,
                 kinetic (&f), rel);
}

START_TEST (elastic_gas_conserves)
{
  ck_assert_int_eq (for_each_engine (gas_ini, check_conservation), ENGINES);
}
END_TEST

static void
check_power_balance (couette_engine *e, const couette_scene *s)
{
  step (e, 5);
  engine_tally_reset (e);
  couette_frame f;
  engine_frame (e, &f);
  double k0 = kinetic (&f);
  step (e, 15);
  engine_frame (e, &f);
  const couette_tally *t = engine_tally (e);
  double work = t->wall_work[0] + t->wall_work[1];
  ck_assert_double_gt (work, 0);
  ck_assert_double_gt (t->dissipated, 0);
  double miss = fabs ((kinetic (&f) - k0) - (work - t->dissipated)) / work;
  ck_assert_msg (miss < tolerance_of (e->type->name)->balance,
                 "%s: dK = %.17g, work - dissipated = %.17g (%g)", e->type->name,
                 kinetic (&f) - k0, work - t->dissipated, miss);
}

START_TEST (sheared_cell_power_balance)
{
  ck_assert_int_eq (for_each_engine (cell_ini, check_power_balance),
                    ENGINES);
}
END_TEST

/* Positions, velocities, spins and the packed tally of E now. */
static double *
snapshot (couette_engine *e, size_t *n)
{
  couette_frame f;
  engine_frame (e, &f);
  *n = 5 * f.n + TALLY_PACKED + 1;
  double *v = calloc (*n, sizeof *v);
  for (size_t i = 0; i < f.n; i++)
    {
      v[5 * i] = f.x[i] + (double) f.image_x[i] * f.lx;
      v[5 * i + 1] = f.y[i];
      v[5 * i + 2] = f.vx[i];
      v[5 * i + 3] = f.vy[i];
      v[5 * i + 4] = f.omega ? f.omega[i] : 0;
    }
  tally_pack (engine_tally (e), v + 5 * f.n);
  v[*n - 1] = f.t;
  return v;
}

static void
check_resume (couette_engine *e, const couette_scene *s)
{
  couette_status st;
  couette_status_clear (&st);
  step (e, 2.3);
  memstore *m = memstore_alloc (&st);
  couette_store store = memstore_store (m);
  ck_assert_msg (engine_save (e, &store, &st) == 0, "%s: %s", e->type->name, st.msg);
  step (e, 4.1);
  size_t n1, n2;
  double *first = snapshot (e, &n1);
  ck_assert_msg (engine_load (e, &store, &st) == 0, "%s: %s", e->type->name, st.msg);
  ck_assert_double_lt (engine_time (e), 2.4);
  step (e, 4.1);
  double *again = snapshot (e, &n2);
  ck_assert_uint_eq (n1, n2);
  ck_assert_msg (memcmp (first, again, n1 * sizeof *first) == 0,
                 "%s: the resumed run differs", e->type->name);
  free (first);
  free (again);
  memstore_free (m);
}

/* The cell with rebase instants every 0.5 (edmd), so that one falls in
 * the stretch checked below. */
static const char rebasing_cell_ini[] =
  "[box]\nLx = 40\nLy = 40\n[particles]\nN = 240\n"
  "[collisions]\ne_n = 0.8\ne_t = -0.3\nmu = 0.2\n"
  "[walls]\nU = 5\n[init]\nseed = 1\n[run]\ntime = 1\nrebase_every = 0.5\n";

/* Saved and loaded at its safe instant, an engine goes on exactly as a
 * copy that was never saved. */
static void
check_safe (couette_engine *e, const couette_scene *s)
{
  couette_status st;
  couette_status_clear (&st);
  gsl_rng *rng = gsl_rng_alloc (gsl_rng_mt19937);
  gsl_rng_set (rng, s->seed);
  couette_engine *never = engine_alloc (s, rng, &st);
  gsl_rng_free (rng);
  ck_assert_msg (never != NULL, "%s: %s", e->type->name, st.msg);
  step (never, 4.1);
  size_t n1, n2;
  double *first = snapshot (never, &n1);
  step (e, 2.3);
  double safe = engine_safe_time (e);
  ck_assert_msg (safe >= engine_time (e) && safe < 4.1, "%s: safe instant %.17g at t = %.17g",
                 e->type->name, safe, engine_time (e));
  step (e, safe);
  memstore *m = memstore_alloc (&st);
  couette_store store = memstore_store (m);
  ck_assert_msg (engine_save (e, &store, &st) == 0, "%s: %s", e->type->name, st.msg);
  ck_assert_msg (engine_load (e, &store, &st) == 0, "%s: %s", e->type->name, st.msg);
  step (e, 4.1);
  double *again = snapshot (e, &n2);
  ck_assert_uint_eq (n1, n2);
  ck_assert_msg (memcmp (first, again, n1 * sizeof *first) == 0,
                 "%s: saved at its safe instant %.17g, the run differs", e->type->name, safe);
  free (first);
  free (again);
  memstore_free (m);
  engine_free (never);
}

START_TEST (safe_instant)
{
  ck_assert_int_eq (for_each_engine (rebasing_cell_ini, check_safe), ENGINES);
}
END_TEST

START_TEST (exact_resume)
{
  ck_assert_int_eq (for_each_engine (cell_ini, check_resume), ENGINES);
}
END_TEST

static Suite *
engines_suite (void)
{
  Suite *s = suite_create ("engines");
  TCase *tc = tcase_create ("conformance");
  tcase_set_timeout (tc, 120);
  tcase_add_test (tc, frame_and_time);
  tcase_add_test (tc, elastic_gas_conserves);
  tcase_add_test (tc, sheared_cell_power_balance);
  tcase_add_test (tc, exact_resume);
  tcase_add_test (tc, safe_instant);
  suite_add_tcase (s, tc);
  return s;
}

int
main (void)
{
  return check_run (engines_suite ());
}
