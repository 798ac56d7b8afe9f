/* couette: the simulation driver (see simulate.h). */
#include <config.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <gsl/gsl_rng.h>
#include "simulate.h"
#include "engine.h"
#include "ensemble.h"
#include "measure.h"
#include "io/state.h"
#include "field.h"
#include "observe/observe.h"
#include "clock.h"

typedef struct
{
  couette_scene *scene;
  const simulate_options *options;
  int argc;
  char **argv;
  gsl_rng *rng;
  couette_engine *engine;
  couette_observers *obs;
  int measuring;           /* 0: relaxing, 1: measuring */
  double cpu_measure;      /* CPU seconds spent measuring so far */
  int collapsed;
  char collapse_message[COUETTE_STATUS_MSG_MAX];
  double collapse_time;
  char *checkpoint_path;
  ensemble_result *ensemble; /* the ensemble protocol ran (ensemble.h) */
} run;

static double
now (const run *r)
{
  return engine_time (r->engine);
}

/* ---- output -------------------------------------------------------- */

/* The run's scalar results, on the root group (`couette info` prints
 * them). */
static int
write_results (const run *r, h5out *out, couette_status *status)
{
  const couette_tally *t = engine_tally (r->engine);
  double length = r->ensemble ? r->ensemble->measured_time
                              : now (r) - r->scene->relax;
  double per = length > 0 ? 1 / length : NAN;
  double work = t->wall_work[0] + t->wall_work[1];
  const struct { const char *name; double value; } v[] = {
    { "t_end", now (r) },
    { "measured_time", length > 0 ? length : 0 },
    { "events", (double) t->events },
    { "collisions", (double) t->collisions },
    { "wall_collisions_lower", (double) t->wall_collisions[0] },
    { "wall_collisions_upper", (double) t->wall_collisions[1] },
    { "backstop_collisions", (double) (t->backstop_collisions[0]
                                       + t->backstop_collisions[1]) },
    { "overlaps_fixed", (double) t->overlaps_fixed },
    { "tc_elastic", (double) t->tc_elastic },
    { "cpu_s", r->cpu_measure },
    { "collisions_per_s", r->cpu_measure > 0 ? t->collisions / r->cpu_measure : 0 },
    { "dissipated", t->dissipated },
    { "wall_work", work },
    { "power_in", work * per },
    { "power_dissipated", t->dissipated * per },
    { "collapsed", r->collapsed },
    { "collapse_time", r->collapse_time },
  };
  couette_store *root = h5_store_create (out, "/", status);
  if (!root)
    return status->code;
  /* With a time series the observers give the two powers, with their
   * errors, under the same names in /results: write them once. */
  int powers_from_series = r->scene->timeseries > 0, rc = 0;
  for (size_t k = 0; k < sizeof v / sizeof v[0] && !rc; k++)
    {
      if ((powers_from_series && !strncmp (v[k].name, "power_", 6))
          || (!r->collapsed && !strcmp (v[k].name, "collapse_time")))
        continue;
      rc = store_scalar (root, v[k].name, v[k].value, status);
    }
  couette_field message = { "collapse_message", FIELD_TEXT,
                            (void *) r->collapse_message, 0, 0 };
  if (!rc && r->collapsed)
    rc = root->put (root->ctx, &message, 1, status);
  h5_store_close (root);
  return rc;
}

/* Where the run stands: the RNG's type and state bytes and the phase,
 * and the run lengths and options that override the scene text
 * (--engine, --seed).  RNG_TYPE and ENGINE are saved, not loaded. */
typedef struct
{
  double measuring, cpu_measure, time, relax, checkpoint_every;
  uint64_t seed;
  char rng_type[64], engine[16];
  couette_field f[9];
} checkpoint_fields;

static void
checkpoint_fields_of (run *r, checkpoint_fields *c)
{
  const couette_scene *s = r->scene;
  *c = (checkpoint_fields) { .measuring = r->measuring, .cpu_measure = r->cpu_measure,
                             .time = s->time, .relax = s->relax,
                             .checkpoint_every = s->checkpoint_every, .seed = s->seed };
  snprintf (c->rng_type, sizeof c->rng_type, "%s", gsl_rng_name (r->rng));
  snprintf (c->engine, sizeof c->engine, "%s", engine_name (s->engine));
  const couette_field f[] = {
    { "rng_type", FIELD_TEXT, c->rng_type, sizeof c->rng_type, 0 },
    { "rng_state", FIELD_BYTES, gsl_rng_state (r->rng), gsl_rng_size (r->rng), 0 },
    { "measuring", FIELD_SCALAR, &c->measuring, 1, 0 },
    { "cpu_measure", FIELD_SCALAR, &c->cpu_measure, 1, 0 },
    { "time", FIELD_SCALAR, &c->time, 1, 0 },
    { "relax", FIELD_SCALAR, &c->relax, 1, 0 },
    { "checkpoint_every", FIELD_SCALAR, &c->checkpoint_every, 1, 0 },
    { "seed", FIELD_COUNT, &c->seed, 1, 0 },
    { "engine", FIELD_TEXT, c->engine, sizeof c->engine, 0 },
  };
  memcpy (c->f, f, sizeof f);
}

/* The scene's keys (scene_fields) as attributes of /scene. */
static int
write_scene (run *r, h5out *out, couette_status *status)
{
  scene_field_table t;
  scene_fields (r->scene, &t);
  couette_store *store = h5_store_create (out, "/scene", status);
  int rc = store ? store->put (store->ctx, t.f, t.n, status) : status->code;
  h5_store_close (store);
  return rc;
}

/* The engine's state into group PATH of OUT. */
static int
write_state (run *r, h5out *out, const char *path, couette_status *status)
{
  couette_store *store = h5_store_create (out, path, status);
  int rc = store ? engine_save (r->engine, store, status) : status->code;
  h5_store_close (store);
  return rc;
}

/* The observers' sums, for continuing. */
static int
write_observers (run *r, h5out *out, couette_status *status)
{
  couette_store *store = h5_store_create (out, "/observe", status);
  int rc = store ? observe_save (r->obs, store, status) : status->code;
  h5_store_close (store);
  return rc;
}

static int
write_checkpoint_group (run *r, h5out *out, couette_status *status)
{
  checkpoint_fields c;
  checkpoint_fields_of (r, &c);
  couette_store *store = h5_store_create (out, "/checkpoint", status);
  int rc = store ? store->put (store->ctx, c.f, 9, status) : status->code;
  h5_store_close (store);
  return rc;
}

static h5out *
create (const run *r, const char *path, couette_status *status)
{
  h5_provenance prov = { r->argc, r->argv, r->scene->seed, r->scene->text,
                         r->scene->path };
  return h5out_create (path, &prov, status);
}

static int
write_checkpoint (run *r, couette_status *status)
{
  h5out *out = create (r, r->checkpoint_path, status);
  if (!out)
    return status->code;
  if (write_state (r, out, "/state", status)
      || write_checkpoint_group (r, out, status)
      || write_observers (r, out, status)
      || h5out_commit (out, status))
    {
      h5out_abort (out);
      return couette_context (status, "checkpoint %s: ", r->checkpoint_path);
    }
  return 0;
}

static int
write_output (run *r, couette_status *status)
{
  h5out *out = create (r, r->options->output, status);
  if (!out)
    return status->code;
  if (write_scene (r, out, status)
      || write_state (r, out, "/state", status)
      || write_results (r, out, status)
      || (r->ensemble && ensemble_write (r->ensemble, r->scene, out, status))
      || observe_write (r->obs, out, status)
      || h5out_commit (out, status))
    {
      h5out_abort (out);
      return couette_context (status, "%s: ", r->options->output);
    }
  return 0;
}

/* ---- resuming ------------------------------------------------------ */

/* Text attribute NAME of STORE; malloc'd, NULL on failure. */
static char *
read_text (const couette_store *store, const char *name, couette_status *status)
{
  long size = store->count (store->ctx, name, status);
  char *text = size > 0 ? malloc ((size_t) size) : NULL;
  couette_field f = { name, FIELD_TEXT, text, (size_t) size, 0 };
  if (text && store->get (store->ctx, &f, 1, status))
    {
      free (text);
      return NULL;
    }
  return text;
}

couette_scene *
simulate_checkpoint_scene (const char *path, couette_status *status)
{
  couette_store *root = h5_store_open (path, "/", status);
  couette_store *ck = root ? h5_store_open (path, "/checkpoint", status) : NULL;
  char *text = NULL, *scene_path = NULL, engine[16];
  couette_scene *scene = NULL;
  double time, relax, every;
  uint64_t seed;
  const couette_field f[] = {
    { "time", FIELD_SCALAR, &time, 1, 0 },
    { "relax", FIELD_SCALAR, &relax, 1, 0 },
    { "checkpoint_every", FIELD_SCALAR, &every, 1, 0 },
    { "seed", FIELD_COUNT, &seed, 1, 0 },
    { "engine", FIELD_TEXT, engine, sizeof engine, 0 },
  };
  if (!ck || !(text = read_text (root, "scene_text", status))
      || ck->get (ck->ctx, f, sizeof f / sizeof *f, status))
    {
      couette_context (status, "%s is not a couette checkpoint: ", path);
      goto done;
    }
  scene_path = read_text (root, "scene_path", NULL);
  scene = scene_parse (text, scene_path ? scene_path : path, status);
  if (!scene)
    {
      couette_context (status, "the scene stored in %s: ", path);
      goto done;
    }
  scene->time = time;
  scene->relax = relax;
  scene->checkpoint_every = every;
  scene->seed = seed;
  if (!engine_find (engine, &scene->engine))
    {
      couette_fail (status, COUETTE_EFORMAT, "%s: engine %s: unknown", path, engine);
      scene_free (scene);
      scene = NULL;
    }
done:
  free (text);
  free (scene_path);
  h5_store_close (ck);
  h5_store_close (root);
  return scene;
}

static int
load_checkpoint (run *r, couette_status *status)
{
  const char *path = r->options->resume;
  couette_store *ck = h5_store_open (path, "/checkpoint", status);
  couette_store *state = ck ? h5_store_open (path, "/state", status) : NULL;
  couette_store *observers = state ? h5_store_open (path, "/observe", status) : NULL;
  checkpoint_fields c;
  checkpoint_fields_of (r, &c);
  int rc = !observers;
  if (rc)
    goto done;
  /* the type first: another RNG's state has another size */
  if ((rc = ck->get (ck->ctx, c.f, 1, status)))
    goto done;
  if (strcmp (c.rng_type, gsl_rng_name (r->rng)) != 0)
    {
      rc = couette_fail (status, COUETTE_EFORMAT, "RNG %s, expected %s", c.rng_type,
                         gsl_rng_name (r->rng));
      goto done;
    }
  if ((rc = ck->get (ck->ctx, c.f + 1, 3, status))
      || (rc = engine_load (r->engine, state, status)))
    goto done;
  rc = observe_load (r->obs, observers, status);
  r->measuring = c.measuring != 0;
  r->cpu_measure = c.cpu_measure;
done:
  h5_store_close (observers);
  h5_store_close (state);
  h5_store_close (ck);
  if (rc)
    return couette_context (status, "resuming from %s: ", path);
  return 0;
}

/* ---- the run ------------------------------------------------------- */

static void
progress (const run *r, double *last_wall)
{
  double w = clock_wall_seconds ();
  if (!r->options->progress || w - *last_wall < 0.5)
    return;
  *last_wall = w;
  const couette_tally *t = engine_tally (r->engine);
  fprintf (stderr, "\rcouette simulate: %s t = %.6g of %.6g, %llu collisions   ",
           r->measuring ? "measuring" : "relaxing", now (r),
           r->scene->relax + r->scene->time, (unsigned long long) t->collisions);
}

/* Advance through relaxation and measurement, sampling, checkpointing.
 * At each instant the order is fixed -- start of measurement, sample,
 * checkpoint -- so a resumed run finds everything of that instant done. */
static int
loop (run *r, couette_status *status)
{
  const couette_scene *s = r->scene;
  const double end = s->relax + s->time, every = s->checkpoint_every;
  double last_wall = clock_wall_seconds ();
  int checkpoint_due = 0, rc;
  for (;;)
    {
      double t = now (r);
      if (!r->measuring && t >= s->relax)
        {
          /* relaxation over: the tallies count the measurement only */
          engine_tally_reset (r->engine);
          r->measuring = 1;
          observe_start (r->obs, s->relax);
        }
      if (r->measuring && (rc = measure_until (s, r->engine, r->obs, t, end, status)))
        return rc;
      if (checkpoint_due && t < end && (rc = write_checkpoint (r, status)))
        return rc;
      checkpoint_due = 0;
      if (r->measuring && t >= end)
        break;
      double next_ck = every > 0 ? every * (floor (t / every) + 1) : INFINITY;
      double stop = fmin (r->measuring ? end : s->relax, next_ck);
      /* progress reports cut the stretch further; that changes no
       * arithmetic (the engine moves no disk when it stops) */
      if (r->options->progress && stop - t > end / 200)
        stop = t + end / 200;
      double cpu_mark = clock_cpu_seconds ();
      if (r->measuring)
        {
          rc = measure_until (s, r->engine, r->obs, stop, end, status);
          r->cpu_measure += clock_cpu_seconds () - cpu_mark;
        }
      else
        rc = engine_step (r->engine, stop, status);
      if (rc == COUETTE_ECOLLAPSE)
        {
          r->collapsed = 1;
          r->collapse_time = now (r);
          snprintf (r->collapse_message, sizeof r->collapse_message, "%s",
                    status->msg);
          break;
        }
      if (rc)
        return rc;
      /* the event-driven engine stops exactly at next_ck, the soft-sphere
       * engine at the first step at or past it */
      checkpoint_due = now (r) >= next_ck;
      progress (r, &last_wall);
    }
  if (r->options->progress)
    fputc ('\n', stderr);
  return r->collapsed ? COUETTE_ECOLLAPSE : 0;
}

int
simulate_run (couette_scene *scene, int argc, char **argv,
              const simulate_options *options, couette_status *status)
{
  run r;
  memset (&r, 0, sizeof r);
  r.scene = scene;
  r.options = options;
  r.argc = argc;
  r.argv = argv;
  int rc = 0;
  if (options->checkpoint)
    r.checkpoint_path = strdup (options->checkpoint);
  else
    {
      size_t len = strlen (options->output) + 8;
      r.checkpoint_path = malloc (len);
      if (r.checkpoint_path)
        snprintf (r.checkpoint_path, len, "%s.ckpt", options->output);
    }
  r.rng = gsl_rng_alloc (gsl_rng_mt19937);
  if (!r.rng || !r.checkpoint_path)
    {
      rc = couette_fail (status, COUETTE_ENOMEM, "out of memory");
      goto done;
    }
  gsl_rng_set (r.rng, (unsigned long) scene->seed);
  r.engine = engine_alloc (scene, r.rng, status);
  if (!r.engine)
    {
      rc = status->code;
      goto done;
    }
  r.obs = observe_alloc (scene, scene->time, status);
  if (!r.obs)
    {
      rc = status->code;
      goto done;
    }
  if (options->resume && (rc = load_checkpoint (&r, status)))
    goto done;
  ensemble_result ens;
  memset (&ens, 0, sizeof ens);
  if (ensemble_wanted (scene))
    {
      /* the paper's ensemble of perturbed members (ensemble.h) */
      ensemble_options eo = { options->jobs, options->output, options->progress };
      if (options->resume)
        {
          rc = couette_fail (status, COUETTE_EINVAL, "--resume: an ensemble run "
                             "(observe.ensemble > 1) writes no checkpoints");
          goto done;
        }
      rc = ensemble_run (scene, r.engine, r.obs, &eo, &ens, status);
      r.ensemble = &ens;
      r.measuring = 1;
      r.cpu_measure = ens.cpu_measure;
      r.collapsed = ens.collapsed;
      r.collapse_time = ens.collapse_time;
      snprintf (r.collapse_message, sizeof r.collapse_message, "%s",
                ens.collapse_message);
    }
  else
    rc = loop (&r, status);
  if (rc == 0 || rc == COUETTE_ECOLLAPSE)
    {
      couette_status write_status;
      couette_status_clear (&write_status);
      if (write_output (&r, &write_status))
        {
          *status = write_status;
          rc = write_status.code;
        }
    }
done:
  ensemble_result_free (r.ensemble);
  observe_free (r.obs);
  engine_free (r.engine);
  gsl_rng_free (r.rng);
  free (r.checkpoint_path);
  return rc;
}
