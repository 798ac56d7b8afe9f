/* couette: the ensemble protocol of Sec. IV (see ensemble.h). */
#include <config.h>
#include "ensemble.h"

#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>
#include <gsl/gsl_rng.h>
#include "clock.h"
#include "cpus.h"
#include "measure.h"
#include "memstore.h"
#include "pool.h"
#include "io/state.h"
#include "tally.h"

int
ensemble_wanted (const couette_scene *scene)
{
  return scene->ensemble > 1 && (scene->msd || scene->vacf);
}

/* ---- per-member seeds ---------------------------------------------- */

static uint64_t
splitmix64 (uint64_t x)
{
  x += 0x9E3779B97F4A7C15ULL;
  x = (x ^ (x >> 30)) * 0xBF58476D1CE4E5B9ULL;
  x = (x ^ (x >> 27)) * 0x94D049BB133111EBULL;
  return x ^ (x >> 31);
}

static unsigned long
member_seed (uint64_t seed, size_t member)
{
  return (unsigned long) splitmix64 (seed ^ splitmix64 ((uint64_t) member + 1));
}

/* ---- the shared state of a run ---------------------------------------- */

typedef struct
{
  const couette_scene *scene;
  couette_engine *engine;
  const ensemble_options *options;
  ensemble_result *res;
  memstore *base;           /* the base state */
  size_t n;
  double *y, *vx, *vy;      /* the base state (scene numbering) */
  double width;             /* of the T(y) stripes */
} ens;

static double
now (const ens *e)
{
  return engine_time (e->engine);
}

static size_t
stripe_of (const ens *e, double y)
{
  double s = floor ((y + e->scene->ly / 2.0) / e->width);
  if (s < 0.0)
    return 0;
  if (s >= (double) e->res->stripes)
    return e->res->stripes - 1;
  return (size_t) s;
}

/* What one process did (a worker's share, or all members). */
typedef struct
{
  size_t members;
  double cpu_s, cpu_measure, collisions_all;
  couette_tally measure;
  int collapsed;
  double collapse_time;
  char collapse_message[COUETTE_STATUS_MSG_MAX];
} share;

static void
record_collapse (const ens *e, share *sh, const couette_status *status)
{
  sh->collapsed = 1;
  sh->collapse_time = now (e);
  snprintf (sh->collapse_message, sizeof sh->collapse_message, "%s", status->msg);
}

static int
advance (ens *e, double t, share *sh, couette_status *status)
{
  int rc = engine_step (e->engine, t, status);
  if (rc == COUETTE_ECOLLAPSE)
    record_collapse (e, sh, status);
  return rc;
}

/* Step 2: T(y) over observe.ensemble_profile_time. */
static int
measure_temperature (ens *e, share *sh, couette_status *status)
{
  const couette_scene *s = e->scene;
  ensemble_result *r = e->res;
  long ns = lround (s->ly / s->stripe_width_obs);
  r->stripes = ns < 1 ? 1 : (size_t) ns;
  e->width = s->ly / (double) r->stripes;
  r->y = malloc (r->stripes * sizeof *r->y);
  r->T = malloc (r->stripes * sizeof *r->T);
  double *sum = calloc (5 * (r->stripes + 1), sizeof *sum);
  if (!r->y || !r->T || !sum)
    {
      free (sum);
      return couette_fail (status, COUETTE_ENOMEM, "ensemble: out of memory");
    }
  double t0 = now (e), dt = s->sample_every;
  size_t count = (size_t) floor (s->ensemble_profile_time / dt + 1e-9) + 1;
  double mass = 1.0;
  for (size_t k = 0; k < count; k++)
    {
      double t = t0 + (double) k * dt;
      int rc = t > now (e) ? advance (e, t, sh, status) : 0;
      if (rc)
        {
          free (sum);
          return rc;
        }
      couette_frame f;
      engine_frame (e->engine, &f);
      mass = f.mass;
      for (size_t i = 0; i < f.n; i++)
        {
          /* stripe i's sums, and (last row) all disks' */
          double *rows[2] = { sum + 5 * stripe_of (e, f.y[i]), sum + 5 * r->stripes };
          for (int q = 0; q < 2; q++)
            {
              rows[q][0] += 1.0;
              rows[q][1] += f.vx[i];
              rows[q][2] += f.vx[i] * f.vx[i];
              rows[q][3] += f.vy[i];
              rows[q][4] += f.vy[i] * f.vy[i];
            }
        }
    }
  for (size_t i = 0; i <= r->stripes; i++)
    {
      const double *q = sum + 5 * i;
      double T = NAN;
      if (q[0] > 0)
        {
          double ux = q[1] / q[0], uy = q[3] / q[0];
          T = mass * ((q[2] / q[0] - ux * ux) + (q[4] / q[0] - uy * uy)) / 2.0;
        }
      if (i < r->stripes)
        {
          r->y[i] = -s->ly / 2.0 + ((double) i + 0.5) * e->width;
          r->T[i] = T;
        }
      else                  /* empty stripes: the mean over all disks */
        for (size_t j = 0; j < r->stripes; j++)
          if (!isfinite (r->T[j]))
            r->T[j] = T;
    }
  free (sum);
  return 0;
}

/* Step 3a: the base state, in memory. */
static int
save_base (ens *e, couette_status *status)
{
  if (!(e->base = memstore_alloc (status)))
    return status->code;
  couette_store store = memstore_store (e->base);
  int rc = engine_save (e->engine, &store, status);
  if (rc)
    return couette_context (status, "ensemble: saving the base state: ");
  double **copies[3] = { &e->y, &e->vx, &e->vy };
  const char *names[3] = { "y", "vx", "vy" };
  for (int k = 0; k < 3; k++)
    {
      size_t n = 0;
      const double *kept = memstore_doubles (e->base, names[k], &n);
      if (!kept || n != e->n)
        return couette_fail (status, COUETTE_EFORMAT,
                             "ensemble: the base state has no %s of %zu values",
                             names[k], e->n);
      if (!(*copies[k] = malloc ((n ? n : 1) * sizeof (double))))
        return couette_fail (status, COUETTE_ENOMEM, "ensemble: out of memory");
      memcpy (*copies[k], kept, n * sizeof (double));
    }
  return 0;
}

/* Load the base state into the engine, with velocities perturbed for
 * member M (or, M = SIZE_MAX, as they were). */
static int
load_member (ens *e, size_t m, couette_status *status)
{
  size_t n;
  double *vx = memstore_doubles (e->base, "vx", &n);
  double *vy = memstore_doubles (e->base, "vy", &n);
  memcpy (vx, e->vx, e->n * sizeof *vx);
  memcpy (vy, e->vy, e->n * sizeof *vy);
  if (m != SIZE_MAX)
    {
      gsl_rng *rng = gsl_rng_alloc (gsl_rng_mt19937);
      if (!rng)
        return couette_fail (status, COUETTE_ENOMEM, "ensemble: out of memory");
      gsl_rng_set (rng, member_seed (e->scene->seed, m));
      double mass = e->scene->mass;
      for (size_t i = 0; i < e->n; i++)
        {
          double T = e->res->T[stripe_of (e, e->y[i])];
          double a = T > 0 ? sqrt (T / mass) : 0.0;
          vx[i] = e->vx[i] + a * (2.0 * gsl_rng_uniform (rng) - 1.0);
          vy[i] = e->vy[i] + a * (2.0 * gsl_rng_uniform (rng) - 1.0);
        }
      gsl_rng_free (rng);
    }
  couette_store store = memstore_store (e->base);
  int rc = engine_load (e->engine, &store, status);
  if (rc)
    return couette_context (status, "ensemble: loading member %zu: ", m);
  engine_tally_reset (e->engine);
  return 0;
}

/* Step 3b: members FIRST .. END-1 into OBS. */
static int
run_members (ens *e, couette_observers *obs, size_t first, size_t end, share *sh,
             couette_status *status)
{
  const couette_scene *s = e->scene;
  double cpu0 = clock_cpu_seconds ();
  int rc = 0;
  /* the first worker speaks for all */
  progress p;
  progress_start (&p, first == 0 ? e->options->progress : PROGRESS_NONE,
                  e->options->progress_every, stderr, "couette simulate (ensemble)", 0);
  for (size_t m = first; m < end && !rc; m++)
    {
      if (e->options->stop && *e->options->stop)
        {
          rc = couette_fail (status, COUETTE_EINTERRUPTED, "stopped before member %zu: "
                             "an ensemble run writes no checkpoint", m);
          break;
        }
      if ((rc = load_member (e, m, status)))
        break;
      couette_tally *tally = engine_tally (e->engine);
      if ((rc = advance (e, now (e) + s->ensemble_relax, sh, status)))
        {
          sh->collisions_all += (double) tally->collisions;
          break;
        }
      sh->collisions_all += (double) tally->collisions;
      engine_tally_reset (e->engine);
      double c0 = clock_cpu_seconds (), end_t = now (e) + s->time;
      if ((rc = measure_until (s, e->engine, obs, end_t, end_t, status))
          == COUETTE_ECOLLAPSE)
        record_collapse (e, sh, status);
      sh->cpu_measure += clock_cpu_seconds () - c0;
      sh->collisions_all += (double) tally->collisions;
      tally_add (&sh->measure, tally);
      int rc2 = observe_next_member (obs, status);
      if (!rc)
        {
          rc = rc2;
          if (!rc)
            sh->members++;
        }
      progress_update (&p, (double) (m + 1 - first) / (double) (end - first),
                       (double) tally->collisions);
    }
  progress_end (&p);
  sh->cpu_s += clock_cpu_seconds () - cpu0;
  return rc;
}

/* ---- workers -------------------------------------------------------- */

static char *
worker_path (const ens *e, int k)
{
  const char *prefix = e->options->scratch ? e->options->scratch : "couette";
  size_t len = strlen (prefix) + 32;
  char *p = malloc (len);
  if (p)
    snprintf (p, len, "%s.ensemble.%d", prefix, k);
  return p;
}

/* A share as fields; MESSAGE and COLLAPSE_MESSAGE are text buffers. */
typedef struct
{
  double rc, members, cpu_s, cpu_measure, collisions_all, collapsed, collapse_time;
  double tally[TALLY_PACKED];
  char message[COUETTE_STATUS_MSG_MAX], collapse_message[COUETTE_STATUS_MSG_MAX];
  couette_field f[10];
} share_fields;

static void
share_fields_of (share_fields *w)
{
  const couette_field f[] = {
    { "rc", FIELD_SCALAR, &w->rc, 1, 0 },
    { "members", FIELD_SCALAR, &w->members, 1, 0 },
    { "cpu_s", FIELD_SCALAR, &w->cpu_s, 1, 0 },
    { "cpu_measure", FIELD_SCALAR, &w->cpu_measure, 1, 0 },
    { "collisions_all", FIELD_SCALAR, &w->collisions_all, 1, 0 },
    { "collapsed", FIELD_SCALAR, &w->collapsed, 1, 0 },
    { "collapse_time", FIELD_SCALAR, &w->collapse_time, 1, 0 },
    { "tally", FIELD_DOUBLE, w->tally, TALLY_PACKED, 0 },
    { "message", FIELD_TEXT, w->message, sizeof w->message, 0 },
    { "collapse_message", FIELD_TEXT, w->collapse_message, sizeof w->collapse_message, 0 },
  };
  memcpy (w->f, f, sizeof f);
}

/* In the worker: its share and observers into its file. */
static int
worker_write (const ens *e, const char *path, couette_observers *obs,
              const share *sh, int rc, const couette_status *run_status)
{
  couette_status st;
  couette_status_clear (&st);
  char *argv[] = { "couette-ensemble-worker", NULL };
  h5_provenance prov = { 1, argv, e->scene->seed, NULL, NULL };
  h5out *out = h5out_create (path, &prov, &st);
  if (!out)
    return 1;
  share_fields w;
  share_fields_of (&w);
  w.rc = rc;
  w.members = (double) sh->members;
  w.cpu_s = sh->cpu_s;
  w.cpu_measure = sh->cpu_measure;
  w.collisions_all = sh->collisions_all;
  w.collapsed = sh->collapsed;
  w.collapse_time = sh->collapse_time;
  tally_pack (&sh->measure, w.tally);
  snprintf (w.message, sizeof w.message, "%s", rc ? run_status->msg : "");
  snprintf (w.collapse_message, sizeof w.collapse_message, "%s", sh->collapse_message);
  couette_store *root = h5_store_create (out, "/", &st);
  couette_store *g = root ? h5_store_create (out, "/observe", &st) : NULL;
  int bad = !g || root->put (root->ctx, w.f, 10, &st) || observe_save (obs, g, &st);
  h5_store_close (g);
  h5_store_close (root);
  if (bad || h5out_commit (out, &st))
    {
      if (bad)
        h5out_abort (out);
      return 1;
    }
  return 0;
}

/* In the parent: a worker's file merged into OBS and SH. */
static int
worker_merge (const ens *e, const char *path, couette_observers *obs, share *sh,
              couette_status *status)
{
  couette_store *root = h5_store_open (path, "/", status);
  couette_store *g = root ? h5_store_open (path, "/observe", status) : NULL;
  couette_observers *tmp = NULL;
  share_fields w;
  share_fields_of (&w);
  int err = !g || root->get (root->ctx, w.f, 10, status);
  if (!err && w.rc != 0 && w.rc != COUETTE_ECOLLAPSE)
    err = couette_fail (status, (int) w.rc, "%s", w.message);
  if (!err)
    {
      tmp = observe_alloc (e->scene, e->scene->time, status);
      err = !tmp || observe_load (tmp, g, status) || observe_merge (obs, tmp, status);
      if (err && !status->code)
        couette_fail (status, COUETTE_EFORMAT, "%s: no observers", path);
    }
  if (!err)
    {
      couette_tally t;
      tally_unpack (&t, w.tally);
      tally_add (&sh->measure, &t);
      sh->members += (size_t) w.members;
      sh->cpu_s += w.cpu_s;
      sh->cpu_measure += w.cpu_measure;
      sh->collisions_all += w.collisions_all;
      if (w.collapsed && !sh->collapsed)
        {
          sh->collapsed = 1;
          sh->collapse_time = w.collapse_time;
          snprintf (sh->collapse_message, sizeof sh->collapse_message, "%s",
                    w.collapse_message);
        }
    }
  observe_free (tmp);
  h5_store_close (g);
  h5_store_close (root);
  if (err)
    return couette_context (status, "ensemble worker: ");
  return 0;
}

/* The workers of run_parallel: worker K runs its range of members. */
typedef struct
{
  ens *e;
  int jobs;
  char **path;
  couette_observers *obs;
  share *sh;
} workers;

static int
worker_task (void *ctx, size_t k, int fd)
{
  const workers *w = ctx;
  size_t M = (size_t) w->e->scene->ensemble;
  size_t first = M * k / (size_t) w->jobs, end = M * (k + 1) / (size_t) w->jobs;
  /* its own copy of the engine, fresh observers */
  couette_status st;
  couette_status_clear (&st);
  share mine;
  memset (&mine, 0, sizeof mine);
  couette_observers *wobs = observe_alloc (w->e->scene, w->e->scene->time, &st);
  int rc = wobs ? observe_first_member (wobs, first, &st) : st.code;
  if (!rc)
    rc = run_members (w->e, wobs, first, end, &mine, &st);
  int bad = wobs ? worker_write (w->e, w->path[k], wobs, &mine, rc, &st) : 1;
  char done = 1;
  return bad || pool_write (fd, &done, 1);
}

static int
worker_collect (void *ctx, size_t k, int fd, couette_status *status)
{
  const workers *w = ctx;
  char done;
  if (pool_read (fd, &done, 1))
    return couette_fail (status, COUETTE_EINTERNAL, "ensemble: worker %zu wrote no result", k);
  return worker_merge (w->e, w->path[k], w->obs, w->sh, status);
}

static int
run_parallel (ens *e, couette_observers *obs, int jobs, share *sh,
              couette_status *status)
{
  char **path = calloc ((size_t) jobs, sizeof *path);
  int rc = 0;
  if (!path)
    return couette_fail (status, COUETTE_ENOMEM, "ensemble: out of memory");
  for (int k = 0; k < jobs && !rc; k++)
    if (!(path[k] = worker_path (e, k)))
      rc = couette_fail (status, COUETTE_ENOMEM, "ensemble: out of memory");
    else
      unlink (path[k]);
  workers w = { e, jobs, path, obs, sh };
  /* all at once; merged in member order */
  if (!rc)
    rc = pool_run ((size_t) jobs, jobs, worker_task, worker_collect, &w, status);
  if (rc && rc != COUETTE_ECOLLAPSE)
    couette_context (status, "ensemble: ");
  for (int k = 0; k < jobs; k++)
    if (path[k])
      {
        unlink (path[k]);
        free (path[k]);
      }
  free (path);
  return rc;
}

/* ---- the protocol ---------------------------------------------------- */

int
ensemble_run (const couette_scene *scene, couette_engine *engine,
              couette_observers *obs, const ensemble_options *options,
              ensemble_result *res, couette_status *status)
{
  memset (res, 0, sizeof *res);
  ens e;
  memset (&e, 0, sizeof e);
  e.scene = scene;
  e.engine = engine;
  e.options = options;
  e.res = res;
  e.n = scene->n;
  share sh;
  memset (&sh, 0, sizeof sh);
  double cpu0 = clock_cpu_seconds ();
  int rc;

  size_t M = (size_t) (scene->ensemble > 1 ? scene->ensemble : 1);
  int jobs = options->jobs > 0 ? options->jobs : cpus_available ();
  if (jobs < 1)
    jobs = 1;
  if ((size_t) jobs > M)
    jobs = (int) M;
  res->jobs = jobs;

  /* 1. relaxation, 2. T(y) */
  if ((rc = advance (&e, scene->relax, &sh, status)))
    goto collapsed_early;
  if ((rc = measure_temperature (&e, &sh, status)))
    goto collapsed_early;
  sh.collisions_all += (double) engine_tally (engine)->collisions;
  if ((rc = save_base (&e, status)))
    goto done;
  sh.cpu_s += clock_cpu_seconds () - cpu0;

  /* 3. the members */
  if (jobs == 1)
    rc = run_members (&e, obs, 0, M, &sh, status);
  else
    rc = run_parallel (&e, obs, jobs, &sh, status);
  if (rc && rc != COUETTE_ECOLLAPSE)
    goto done;
  if (sh.collapsed && !rc)
    rc = COUETTE_ECOLLAPSE;
  if (rc == COUETTE_ECOLLAPSE)
    snprintf (status->msg, sizeof status->msg, "%s", sh.collapse_message);

  /* the engine back in the base state, with the members' tallies */
  couette_status st;
  couette_status_clear (&st);
  if (load_member (&e, SIZE_MAX, &st))
    {
      *status = st;
      rc = st.code;
      goto done;
    }
  *engine_tally (engine) = sh.measure;
  goto done;

collapsed_early:
  if (rc == COUETTE_ECOLLAPSE)
    snprintf (status->msg, sizeof status->msg, "%s", sh.collapse_message);
done:
  if (rc && rc != COUETTE_ECOLLAPSE && status && status->code == 0)
    status->code = rc;
  res->members = sh.members;
  res->cpu_s = sh.cpu_s;
  res->cpu_measure = sh.cpu_measure;
  res->collisions_all = sh.collisions_all;
  res->measure = sh.measure;
  res->measured_time = (double) sh.members * scene->time;
  res->collapsed = sh.collapsed;
  res->collapse_time = sh.collapse_time;
  memcpy (res->collapse_message, sh.collapse_message, sizeof res->collapse_message);
  memstore_free (e.base);
  free (e.y);
  free (e.vx);
  free (e.vy);
  return rc;
}

int
ensemble_write (const ensemble_result *r, const couette_scene *scene, h5out *out,
                couette_status *status)
{
  const struct { const char *name; double value; } v[] = {
    { "ensemble_members", (double) r->members },
    { "ensemble_jobs", r->jobs },
    { "ensemble_cpu_s", r->cpu_s },
    { "ensemble_collisions", r->collisions_all },
    { "ensemble_measured_time", r->measured_time },
    { "ensemble_relax", scene->ensemble_relax },
    { "ensemble_profile_time", scene->ensemble_profile_time },
  };
  couette_store *root = h5_store_create (out, "/", status);
  couette_store *g = root ? h5_store_create (out, "/ensemble", status) : NULL;
  int rc = !g;
  for (size_t k = 0; k < sizeof v / sizeof *v && !rc; k++)
    rc = store_scalar (root, v[k].name, v[k].value, status);
  if (!rc && r->stripes)
    rc = store_vector (g, "y", r->y, r->stripes, status)
         || store_vector (g, "T", r->T, r->stripes, status);
  h5_store_close (g);
  h5_store_close (root);
  return rc ? status->code : 0;
}

void
ensemble_result_free (ensemble_result *r)
{
  if (!r)
    return;
  free (r->y);
  free (r->T);
  r->y = r->T = NULL;
  r->stripes = 0;
}
