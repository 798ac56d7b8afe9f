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
  h5out *out;              /* the output, open from the start: streams go there */
  int checkpointed;        /* a checkpoint names the partial output */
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
  couette_store *root = h5_results_create (out, "/", status);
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

/* the fields, and where the run's own begin */
enum { CHECKPOINT_FIELDS = 9, CHECKPOINT_RUN = 4 };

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

/* The checkpoint's fields, and where the partial output (with the
 * snapshots and time series streamed so far) lives. */
static int
write_checkpoint_group (run *r, h5out *out, couette_status *status)
{
  checkpoint_fields c;
  checkpoint_fields_of (r, &c);
  couette_field stream = { "stream", FIELD_TEXT, (void *) h5out_partial (r->out), 0, 0 };
  couette_store *store = h5_store_create (out, "/checkpoint", status);
  int rc = store ? store->put (store->ctx, c.f, CHECKPOINT_FIELDS, status) : status->code;
  if (!rc)
    rc = store->put (store->ctx, &stream, 1, status);
  h5_store_close (store);
  return rc;
}

/* The run lengths, seed and engine (the checkpoint's fields from time
 * on), as group PATH of OUT: what stored_scene reads with the scene text. */

static int
write_run_group (run *r, h5out *out, const char *path, couette_status *status)
{
  checkpoint_fields c;
  checkpoint_fields_of (r, &c);
  couette_store *store = h5_store_create (out, path, status);
  int rc = store ? store->put (store->ctx, c.f + CHECKPOINT_RUN,
                               CHECKPOINT_FIELDS - CHECKPOINT_RUN, status)
                 : status->code;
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
  /* what the checkpoint counts of the streams is on the disk first */
  h5out *out = h5out_flush (r->out, status) ? NULL
               : create (r, r->checkpoint_path, status);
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
  r->checkpointed = 1;
  return 0;
}

/* The output: the one open since the start (a run's), or a new one (an
 * ensemble's). */
static int
write_output (run *r, couette_status *status)
{
  h5out *out = r->out ? r->out : create (r, r->options->output, status);
  r->out = NULL;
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

/* The scene of the checkpoint or part PATH: its text with the run
 * lengths, seed and engine of group GROUP (checkpoint_fields). */
static couette_scene *
stored_scene (const char *path, const char *group, const char *what,
              couette_status *status)
{
  couette_store *root = h5_store_open (path, "/", status);
  couette_store *ck = root ? h5_store_open (path, group, status) : NULL;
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
      couette_context (status, "%s is not a couette %s: ", path, what);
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

int
simulate_holds (const char *path, const char *scene_text, couette_status *status)
{
  couette_store *root = h5_store_open (path, "/", status);
  char *text = root ? read_text (root, "scene_text", status) : NULL;
  int same = text && !strcmp (text, scene_text);
  free (text);
  h5_store_close (root);
  if (!root || !text)
    return -1;
  return same;
}

couette_scene *
simulate_checkpoint_scene (const char *path, couette_status *status)
{
  return stored_scene (path, "/checkpoint", "checkpoint", status);
}

/* The output of a run, opened before it: the partial one a resumed run's
 * checkpoint names, or a new one; its streams start there. */
static int
open_output (run *r, couette_status *status)
{
  char *partial = NULL;
  if (r->options->resume)
    {
      couette_store *ck = h5_store_open (r->options->resume, "/checkpoint", status);
      partial = ck ? read_text (ck, "stream", status) : NULL;
      h5_store_close (ck);
      if (!partial)
        return couette_context (status, "resuming from %s: ", r->options->resume);
    }
  r->out = partial ? h5out_resume (r->options->output, partial, status)
                   : create (r, r->options->output, status);
  free (partial);
  if (r->out && observe_stream (r->obs, r->out, status))
    return couette_context (status, "%s: ", r->options->output);
  return r->out ? 0 : status->code;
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

/* The loop comes back often, so that a stop asked for and the progress
 * reports are seen soon, yet never where that would change the
 * arithmetic.  While measuring it comes back at each sample instant,
 * where the engine stops anyway (a stop just short of one would take the
 * sample early: measure.h's tolerance).  While relaxing, with no samples,
 * the stretch is cut into spans of about a tenth of a second: the engines
 * move no disk when they stop, and step on their own grid. */
typedef struct
{
  double span;             /* simulated time of the next cut */
  double wall;             /* wall clock at its start */
} cutter;

static double
cut (cutter *c, double t, double stop)
{
  c->wall = clock_wall_seconds ();
  return fmin (stop, t + c->span);
}

static void
cut_adapt (cutter *c)
{
  double w = clock_wall_seconds () - c->wall;
  if (w < 0.05)
    c->span *= 2;
  else if (w > 0.2)
    c->span /= 2;
}

/* Advance through relaxation and measurement, sampling, checkpointing.
 * At each instant the order is fixed -- start of measurement, sample,
 * checkpoint -- so a resumed run finds everything of that instant done.
 * Asked to stop, the run goes on to the engine's next safe instant and
 * checkpoints there (a checkpoint elsewhere would change the arithmetic
 * of the rest of the run). */
static int
loop (run *r, couette_status *status)
{
  const couette_scene *s = r->scene;
  const double end = s->relax + s->time, every = s->checkpoint_every;
  volatile sig_atomic_t *asked = r->options->stop;
  double stop_at = INFINITY;   /* the safe instant, once asked to stop */
  cutter c = { end / 1000, 0 };
  progress p;
  progress_start (&p, r->options->progress, r->options->progress_every, stderr,
                  "couette simulate", end > 0 ? now (r) / end : 1);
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
      if ((checkpoint_due || t >= stop_at) && t < end
          && (rc = write_checkpoint (r, status)))
        return rc;
      checkpoint_due = 0;
      if (t >= stop_at && t < end)
        {
          progress_end (&p);
          return couette_fail (status, COUETTE_EINTERRUPTED,
                               "stopped at t = %.17g: checkpoint %s written; continue "
                               "with --resume=%s", t, r->checkpoint_path,
                               r->checkpoint_path);
        }
      if (r->measuring && t >= end)
        break;
      if (asked && *asked && stop_at == INFINITY)
        stop_at = engine_safe_time (r->engine);
      double next_ck = every > 0 ? every * (floor (t / every) + 1) : INFINITY;
      double stop = fmin (fmin (r->measuring ? end : s->relax, next_ck), stop_at);
      stop = r->measuring ? fmin (stop, observe_next_time (r->obs)) : cut (&c, t, stop);
      const couette_tally *tally = engine_tally (r->engine);
      double collisions0 = (double) tally->collisions;
      double cpu_mark = clock_cpu_seconds ();
      if (r->measuring)
        {
          rc = measure_until (s, r->engine, r->obs, stop, end, status);
          r->cpu_measure += clock_cpu_seconds () - cpu_mark;
        }
      else
        {
          rc = engine_step (r->engine, stop, status);
          cut_adapt (&c);
        }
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
      progress_update (&p, now (r) / end, (double) tally->collisions - collisions0);
    }
  progress_end (&p);
  return r->collapsed ? COUETTE_ECOLLAPSE : 0;
}

/* The output of a run that ended with RC; RC, or the writing's failure. */
static int
output (run *r, int rc, couette_status *status)
{
  if (rc != 0 && rc != COUETTE_ECOLLAPSE)
    return rc;
  couette_status write_status;
  couette_status_clear (&write_status);
  if (write_output (r, &write_status))
    {
      *status = write_status;
      return write_status.code;
    }
  return rc;
}

/* The output of an ensemble run (or merge) ENS that ended with RC. */
static int
ensemble_output (run *r, ensemble_result *ens, int rc, couette_status *status)
{
  r->ensemble = ens;
  r->measuring = 1;
  r->cpu_measure = ens->cpu_measure;
  r->collapsed = ens->collapsed;
  r->collapse_time = ens->collapse_time;
  snprintf (r->collapse_message, sizeof r->collapse_message, "%s", ens->collapse_message);
  return output (r, rc, status);
}

/* R set up to run SCENE: its checkpoint path, RNG, engine (at the initial
 * condition) and observers; 0 or a failure (release with run_close). */
static int
run_open (run *r, couette_scene *scene, int argc, char **argv,
          const simulate_options *options, couette_status *status)
{
  memset (r, 0, sizeof *r);
  r->scene = scene;
  r->options = options;
  r->argc = argc;
  r->argv = argv;
  if (options->checkpoint)
    r->checkpoint_path = strdup (options->checkpoint);
  else
    {
      size_t len = strlen (options->output) + 8;
      r->checkpoint_path = malloc (len);
      if (r->checkpoint_path)
        snprintf (r->checkpoint_path, len, "%s.ckpt", options->output);
    }
  r->rng = gsl_rng_alloc (gsl_rng_mt19937);
  if (!r->rng || !r->checkpoint_path)
    return couette_fail (status, COUETTE_ENOMEM, "out of memory");
  gsl_rng_set (r->rng, (unsigned long) scene->seed);
  if (!(r->engine = engine_alloc (scene, r->rng, status))
      || !(r->obs = observe_alloc (scene, scene->time, status)))
    return status->code;
  return 0;
}

static void
run_close (run *r)
{
  if (r->checkpointed)
    h5out_keep (r->out);
  else
    h5out_abort (r->out);
  ensemble_result_free (r->ensemble);
  observe_free (r->obs);
  engine_free (r->engine);
  gsl_rng_free (r->rng);
  free (r->checkpoint_path);
}

int
simulate_run (couette_scene *scene, int argc, char **argv,
              const simulate_options *options, couette_status *status)
{
  run r;
  int rc = run_open (&r, scene, argc, argv, options, status);
  if (rc)
    goto done;
  if (options->resume && (rc = load_checkpoint (&r, status)))
    goto done;
  ensemble_result ens;
  memset (&ens, 0, sizeof ens);
  h5out *part = NULL;
  if (options->members_end && !ensemble_wanted (scene))
    {
      rc = couette_fail (status, COUETTE_EINVAL, "--members: %s runs no ensemble "
                         "(observe.ensemble > 1 with msd or vacf)", scene->path);
      goto done;
    }
  if (ensemble_wanted (scene))
    {
      if (options->resume)
        {
          rc = couette_fail (status, COUETTE_EINVAL, "--resume: an ensemble run "
                             "(observe.ensemble > 1) writes no checkpoints");
          goto done;
        }
      /* the members of a range: a part for couette merge (ensemble.h) */
      if (options->members_end
          && (!(part = create (&r, options->output, status))
              || write_run_group (&r, part, "/run", status)))
        {
          h5out_abort (part);
          rc = couette_context (status, "%s: ", options->output);
          goto done;
        }
      /* the paper's ensemble of perturbed members (ensemble.h) */
      ensemble_options eo = { options->jobs, options->output, options->progress,
                              options->progress_every, options->stop,
                              options->members_first, options->members_end, part };
      rc = ensemble_run (scene, r.engine, r.obs, &eo, &ens, status);
      r.ensemble = &ens;
      if (part)
        {
          if (rc && rc != COUETTE_ECOLLAPSE)
            h5out_abort (part);
          else if (h5out_commit (part, status))
            rc = status->code;
          goto done;
        }
      rc = ensemble_output (&r, &ens, rc, status);
    }
  else if (!(rc = open_output (&r, status)))
    rc = output (&r, loop (&r, status), status);
done:
  run_close (&r);
  return rc;
}

int
simulate_merge (const char *const *part, size_t n, int argc, char **argv,
                const char *output, couette_status *status)
{
  couette_scene *scene = stored_scene (part[0], "/run", "part of an ensemble run", status);
  if (!scene)
    return status->code;
  int rc = 0;
  for (size_t k = 1; k < n && !rc; k++)
    {
      couette_scene *other = stored_scene (part[k], "/run", "part of an ensemble run",
                                           status);
      if (!other)
        rc = status->code;
      else if (strcmp (other->text, scene->text) || other->time != scene->time
               || other->relax != scene->relax || other->seed != scene->seed
               || other->engine != scene->engine)
        rc = couette_fail (status, COUETTE_EINVAL, "%s: another scene, run length, "
                           "seed or engine than %s: not parts of one run", part[k],
                           part[0]);
      scene_free (other);
    }
  simulate_options options = { .output = output };
  run r;
  memset (&r, 0, sizeof r);
  ensemble_result ens;
  memset (&ens, 0, sizeof ens);
  if (!rc && !(rc = run_open (&r, scene, argc, argv, &options, status)))
    {
      rc = ensemble_merge (scene, r.engine, r.obs, part, n, &ens, status);
      r.ensemble = &ens;
      rc = ensemble_output (&r, &ens, rc, status);
    }
  r.ensemble = &ens;
  run_close (&r);
  scene_free (scene);
  return rc;
}
