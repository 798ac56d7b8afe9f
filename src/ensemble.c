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
  size_t first;             /* the first member of the run (its progress) */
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

/* What becomes of a member's observers once it is measured: merged into
 * the run's (in member order), or kept in a part file. */
typedef int (*member_sink) (void *ctx, size_t m, couette_observers *member,
                            const couette_tally *tally, couette_status *status);

/* Step 3b: members FIRST .. END-1, each measured by fresh observers and
 * handed to SINK.  Every way of running the members adds each member's
 * sums to the total one member at a time in member order, so the result
 * has the same bits however the members were spread. */
static int
run_members (ens *e, size_t first, size_t end, share *sh, member_sink sink, void *ctx,
             couette_status *status)
{
  const couette_scene *s = e->scene;
  double cpu0 = clock_cpu_seconds ();
  int rc = 0;
  /* the first worker speaks for all */
  progress p;
  progress_start (&p, first == e->first ? e->options->progress : PROGRESS_NONE,
                  e->options->progress_every, stderr, "couette simulate (ensemble)", 0);
  for (size_t m = first; m < end && !rc; m++)
    {
      if (e->options->stop && *e->options->stop)
        {
          rc = couette_fail (status, COUETTE_EINTERRUPTED, "stopped before member %zu: "
                             "an ensemble run writes no checkpoint", m);
          break;
        }
      couette_observers *obs = observe_alloc (s, s->time, status);
      if (!obs || (rc = observe_first_member (obs, m, status))
          || (rc = load_member (e, m, status)))
        {
          rc = obs ? rc : status->code;
          observe_free (obs);
          break;
        }
      couette_tally *tally = engine_tally (e->engine);
      if ((rc = advance (e, now (e) + s->ensemble_relax, sh, status)))
        {
          sh->collisions_all += (double) tally->collisions;
          observe_free (obs);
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
      /* a collapsed member's samples are kept, as the members' before it */
      int rc2 = observe_next_member (obs, status);
      if (!rc2)
        rc2 = sink (ctx, m, obs, tally, status);
      observe_free (obs);
      if (rc2)
        rc = rc2;
      else if (!rc)
        sh->members++;
      progress_update (&p, (double) (m + 1 - first) / (double) (end - first),
                       (double) tally->collisions);
    }
  progress_end (&p);
  sh->cpu_s += clock_cpu_seconds () - cpu0;
  return rc;
}

static int
merge_member (void *ctx, size_t m, couette_observers *member, const couette_tally *tally,
              couette_status *status)
{
  (void) m, (void) tally;
  return observe_merge (ctx, member, status);
}

/* ---- parts: the members of a range, in a file ------------------------ */

/* A part's bookkeeping as fields of its /part group: what its process did
 * (a share), its range of members, the ensemble's size and the cost of
 * the relaxation and T(y) pass before the members (0 in a worker's part:
 * its parent had it); MESSAGE and COLLAPSE_MESSAGE are text buffers. */
typedef struct
{
  double rc, members, cpu_s, cpu_measure, collisions_all, collapsed, collapse_time;
  double first, end, ensemble, kept, base_cpu_s, base_collisions;
  double tally[TALLY_PACKED];
  char message[COUETTE_STATUS_MSG_MAX], collapse_message[COUETTE_STATUS_MSG_MAX];
  couette_field f[16];
} part_fields;

enum { PART_FIELDS = 16 };

static void
part_fields_of (part_fields *w)
{
  const couette_field f[PART_FIELDS] = {
    { "rc", FIELD_SCALAR, &w->rc, 1, 0 },
    { "members", FIELD_SCALAR, &w->members, 1, 0 },
    { "cpu_s", FIELD_SCALAR, &w->cpu_s, 1, 0 },
    { "cpu_measure", FIELD_SCALAR, &w->cpu_measure, 1, 0 },
    { "collisions_all", FIELD_SCALAR, &w->collisions_all, 1, 0 },
    { "collapsed", FIELD_SCALAR, &w->collapsed, 1, 0 },
    { "collapse_time", FIELD_SCALAR, &w->collapse_time, 1, 0 },
    { "first", FIELD_SCALAR, &w->first, 1, 0 },
    { "end", FIELD_SCALAR, &w->end, 1, 0 },
    { "ensemble", FIELD_SCALAR, &w->ensemble, 1, 0 },
    { "kept", FIELD_SCALAR, &w->kept, 1, 0 },
    { "base_cpu_s", FIELD_SCALAR, &w->base_cpu_s, 1, 0 },
    { "base_collisions", FIELD_SCALAR, &w->base_collisions, 1, 0 },
    { "tally", FIELD_DOUBLE, w->tally, TALLY_PACKED, 0 },
    { "message", FIELD_TEXT, w->message, sizeof w->message, 0 },
    { "collapse_message", FIELD_TEXT, w->collapse_message, sizeof w->collapse_message, 0 },
  };
  memcpy (w->f, f, sizeof f);
}

/* A part being written: the file and how many members it keeps. */
typedef struct
{
  h5out *out;
  size_t kept;
} part_writer;

/* A member's observers and tallies, as group /members/M. */
static int
keep_member (void *ctx, size_t m, couette_observers *member, const couette_tally *tally,
             couette_status *status)
{
  part_writer *pw = ctx;
  char path[48];
  snprintf (path, sizeof path, "/members/%zu", m);
  double packed[TALLY_PACKED];
  tally_pack (tally, packed);
  couette_store *g = h5_store_create (pw->out, path, status);
  int rc = g ? observe_save (member, g, status)
               || store_vector (g, "tally", packed, TALLY_PACKED, status) : status->code;
  h5_store_close (g);
  if (!rc)
    pw->kept++;
  return rc;
}

/* The members FIRST .. END-1 into the part file OUT, after the base
 * phase BASE (NULL: run by another process). */
static int
part_write (ens *e, h5out *out, size_t first, size_t end, const share *base,
            couette_status *status)
{
  share sh;
  memset (&sh, 0, sizeof sh);
  part_writer pw = { out, 0 };
  couette_status run_status;
  couette_status_clear (&run_status);
  int rc = run_members (e, first, end, &sh, keep_member, &pw, &run_status);
  part_fields w;
  part_fields_of (&w);
  w.rc = rc;
  w.members = (double) sh.members;
  w.cpu_s = sh.cpu_s;
  w.cpu_measure = sh.cpu_measure;
  w.collisions_all = sh.collisions_all;
  w.collapsed = sh.collapsed;
  w.collapse_time = sh.collapse_time;
  w.first = (double) first;
  w.end = (double) end;
  w.ensemble = e->scene->ensemble;
  w.kept = (double) pw.kept;
  w.base_cpu_s = base ? base->cpu_s : 0;
  w.base_collisions = base ? base->collisions_all : 0;
  tally_pack (&sh.measure, w.tally);
  snprintf (w.message, sizeof w.message, "%s", rc ? run_status.msg : "");
  snprintf (w.collapse_message, sizeof w.collapse_message, "%s", sh.collapse_message);
  couette_store *g = h5_store_create (out, "/part", status);
  int bad = !g || g->put (g->ctx, w.f, PART_FIELDS, status);
  h5_store_close (g);
  if (bad)
    return status->code;
  if (rc && rc != COUETTE_ECOLLAPSE)
    {
      *status = run_status;
      return rc;
    }
  return 0;
}

/* The base state and T(y) into the part OUT, for couette merge. */
static int
part_write_base (ens *e, h5out *out, couette_status *status)
{
  couette_store *st = h5_store_create (out, "/state", status);
  couette_store *g = st ? h5_store_create (out, "/ensemble", status) : NULL;
  int rc = !g || load_member (e, SIZE_MAX, status) || engine_save (e->engine, st, status)
           || store_vector (g, "y", e->res->y, e->res->stripes, status)
           || store_vector (g, "T", e->res->T, e->res->stripes, status);
  h5_store_close (g);
  h5_store_close (st);
  return rc ? status->code : 0;
}

/* A part's /part fields; 0 or a failure naming PATH. */
static int
part_read (const char *path, part_fields *w, couette_status *status)
{
  part_fields_of (w);
  couette_store *g = h5_store_open (path, "/part", status);
  int rc = !g || g->get (g->ctx, w->f, PART_FIELDS, status);
  h5_store_close (g);
  if (rc)
    return couette_context (status, "%s is not a part of an ensemble run: ", path);
  return 0;
}

/* The part PATH (its fields W) merged into OBS and SH, member by member:
 * observers and tallies. */
static int
part_merge (const couette_scene *scene, const char *path, const part_fields *w,
            couette_observers *obs, share *sh, couette_status *status)
{
  double packed[TALLY_PACKED];
  couette_field f = { "tally", FIELD_DOUBLE, packed, TALLY_PACKED, 0 };
  if (w->rc != 0 && w->rc != COUETTE_ECOLLAPSE)
    return couette_fail (status, (int) w->rc, "%s: %s", path, w->message);
  int rc = 0;
  size_t first = (size_t) w->first;
  for (size_t m = first; m < first + (size_t) w->kept && !rc; m++)
    {
      char group[48];
      snprintf (group, sizeof group, "/members/%zu", m);
      couette_store *g = h5_store_open (path, group, status);
      couette_observers *tmp = g ? observe_alloc (scene, scene->time, status) : NULL;
      rc = !tmp || observe_load (tmp, g, status) || observe_merge (obs, tmp, status)
           || g->get (g->ctx, &f, 1, status);
      if (!rc)
        {
          couette_tally t;
          tally_unpack (&t, packed);
          tally_add (&sh->measure, &t);
        }
      else
        couette_context (status, "%s: member %zu: ", path, m);
      observe_free (tmp);
      h5_store_close (g);
    }
  if (rc)
    return status->code ? status->code : COUETTE_EFORMAT;
  sh->members += (size_t) w->members;
  sh->cpu_s += w->cpu_s;
  sh->cpu_measure += w->cpu_measure;
  sh->collisions_all += w->collisions_all;
  if (w->collapsed && !sh->collapsed)
    {
      sh->collapsed = 1;
      sh->collapse_time = w->collapse_time;
      snprintf (sh->collapse_message, sizeof sh->collapse_message, "%s",
                w->collapse_message);
    }
  return 0;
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

/* The workers of run_parallel: worker K runs its range of members into
 * its part file. */
typedef struct
{
  ens *e;
  size_t first, end;
  int jobs;
  char **path;
  couette_observers *obs;
  share *sh;
} workers;

static size_t
range_start (size_t first, size_t end, size_t k, size_t parts)
{
  return first + (end - first) * k / parts;
}

static int
worker_task (void *ctx, size_t k, int fd)
{
  const workers *w = ctx;
  size_t jobs = (size_t) w->jobs;
  couette_status st;
  couette_status_clear (&st);
  char *argv[] = { "couette-ensemble-worker", NULL };
  h5_provenance prov = { 1, argv, w->e->scene->seed, NULL, NULL };
  h5out *out = h5out_create (w->path[k], &prov, &st);
  if (!out)
    return 1;
  /* a failed run is reported through the part; only a part not written
   * fails the worker */
  part_write (w->e, out, range_start (w->first, w->end, k, jobs),
              range_start (w->first, w->end, k + 1, jobs), NULL, &st);
  if (h5out_commit (out, &st))
    return 1;
  char done = 1;
  return pool_write (fd, &done, 1);
}

static int
worker_collect (void *ctx, size_t k, int fd, couette_status *status)
{
  const workers *w = ctx;
  char done;
  part_fields pf;
  if (pool_read (fd, &done, 1))
    return couette_fail (status, COUETTE_EINTERNAL, "ensemble: worker %zu wrote no result", k);
  if (part_read (w->path[k], &pf, status))
    return status->code;
  return part_merge (w->e->scene, w->path[k], &pf, w->obs, w->sh, status);
}

static int
run_parallel (ens *e, couette_observers *obs, size_t first, size_t end, int jobs,
              share *sh, couette_status *status)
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
  workers w = { e, first, end, jobs, path, obs, sh };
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

static void
result_of (ensemble_result *res, const share *sh, const couette_scene *scene)
{
  res->members = sh->members;
  res->cpu_s = sh->cpu_s;
  res->cpu_measure = sh->cpu_measure;
  res->collisions_all = sh->collisions_all;
  res->measure = sh->measure;
  res->measured_time = (double) sh->members * scene->time;
  res->collapsed = sh->collapsed;
  res->collapse_time = sh->collapse_time;
  memcpy (res->collapse_message, sh->collapse_message, sizeof res->collapse_message);
}

/* The members were measured (RC): the collapse, if any, into STATUS, and
 * the engine back in the base state with their tallies. */
static int
members_done (ens *e, const share *sh, int rc, couette_status *status)
{
  if (rc && rc != COUETTE_ECOLLAPSE)
    return rc;
  if (sh->collapsed && !rc)
    rc = COUETTE_ECOLLAPSE;
  if (rc == COUETTE_ECOLLAPSE)
    snprintf (status->msg, sizeof status->msg, "%s", sh->collapse_message);
  couette_status st;
  couette_status_clear (&st);
  if (load_member (e, SIZE_MAX, &st))
    {
      *status = st;
      return st.code;
    }
  *engine_tally (e->engine) = sh->measure;
  return rc;
}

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
  size_t first = options->end ? options->first : 0, end = options->end ? options->end : M;
  if (first >= end || end > M)
    return couette_fail (status, COUETTE_EINVAL, "ensemble: members %zu..%zu: allowed "
                         "a range within 0..%zu (observe.ensemble = %zu)", first,
                         end - 1, M - 1, M);
  e.first = first;
  int jobs = options->jobs > 0 ? options->jobs : cpus_available ();
  if (options->part || jobs < 1)
    jobs = 1;
  if ((size_t) jobs > end - first)
    jobs = (int) (end - first);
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
  if (options->part)
    rc = part_write (&e, options->part, first, end, &sh, status)
         || part_write_base (&e, options->part, status) ? status->code : 0;
  else if (jobs == 1)
    rc = members_done (&e, &sh, run_members (&e, first, end, &sh, merge_member, obs,
                                             status), status);
  else
    rc = members_done (&e, &sh, run_parallel (&e, obs, first, end, jobs, &sh, status),
                       status);
  goto done;

collapsed_early:
  if (rc == COUETTE_ECOLLAPSE)
    snprintf (status->msg, sizeof status->msg, "%s", sh.collapse_message);
done:
  if (rc && rc != COUETTE_ECOLLAPSE && status && status->code == 0)
    status->code = rc;
  result_of (res, &sh, scene);
  memstore_free (e.base);
  free (e.y);
  free (e.vx);
  free (e.vy);
  return rc;
}

/* The parts PATH[0..N-1] in member order into ORDER; 0, or a failure
 * when they are not one ensemble's members, each once. */
static int
parts_order (const couette_scene *scene, const char *const *path, size_t n,
             part_fields *w, size_t *order, couette_status *status)
{
  for (size_t k = 0; k < n; k++)
    {
      if (part_read (path[k], &w[k], status))
        return status->code;
      if (w[k].ensemble != scene->ensemble)
        return couette_fail (status, COUETTE_EINVAL, "%s: a part of an ensemble of %g "
                             "members, %s of %d", path[k], w[k].ensemble, path[0],
                             scene->ensemble);
      order[k] = k;
    }
  for (size_t i = 1; i < n; i++)   /* insertion sort by first member */
    for (size_t j = i; j > 0 && w[order[j]].first < w[order[j - 1]].first; j--)
      {
        size_t t = order[j];
        order[j] = order[j - 1];
        order[j - 1] = t;
      }
  double next = 0;
  for (size_t i = 0; i < n; i++)
    {
      const part_fields *p = &w[order[i]];
      if (p->first != next)
        return couette_fail (status, COUETTE_EINVAL, "%s: members %g..%g, expected the "
                             "part that starts at member %g (each member once)",
                             path[order[i]], p->first, p->end - 1, next);
      next = p->end;
    }
  if (next != scene->ensemble)
    return couette_fail (status, COUETTE_EINVAL, "the parts hold members 0..%g of "
                         "observe.ensemble = %d: members %g..%d missing", next - 1,
                         scene->ensemble, next, scene->ensemble - 1);
  return 0;
}

/* Vector NAME of group GROUP of PATH, malloc'd, its length in *N. */
static double *
read_vector (const char *path, const char *group, const char *name, size_t *n,
             couette_status *status)
{
  couette_store *g = h5_store_open (path, group, status);
  long len = g ? g->count (g->ctx, name, status) : -1;
  double *v = len > 0 ? malloc ((size_t) len * sizeof *v) : NULL;
  couette_field f = { name, FIELD_DOUBLE, v, (size_t) (len > 0 ? len : 0), 0 };
  if (!v || g->get (g->ctx, &f, 1, status))
    {
      if (!status->code)
        couette_fail (status, COUETTE_EFORMAT, "%s: no %s/%s", path, group, name);
      free (v);
      v = NULL;
    }
  h5_store_close (g);
  *n = v ? (size_t) len : 0;
  return v;
}

int
ensemble_merge (const couette_scene *scene, couette_engine *engine,
                couette_observers *obs, const char *const *path, size_t n,
                ensemble_result *res, couette_status *status)
{
  memset (res, 0, sizeof *res);
  part_fields *w = calloc (n ? n : 1, sizeof *w);
  size_t *order = calloc (n ? n : 1, sizeof *order);
  share sh;
  memset (&sh, 0, sizeof sh);
  int rc = !w || !order ? couette_fail (status, COUETTE_ENOMEM, "merge: out of memory")
                        : parts_order (scene, path, n, w, order, status);
  /* the base state and T(y): every part's the same, bit for bit */
  for (size_t k = 0; k < n && !rc; k++)
    {
      size_t ny, nT;
      double *y = read_vector (path[k], "/ensemble", "y", &ny, status);
      double *T = y ? read_vector (path[k], "/ensemble", "T", &nT, status) : NULL;
      if (!T)
        rc = status->code;
      else if (k == 0)
        {
          res->y = y, res->T = T, res->stripes = ny;
          continue;
        }
      else if (ny != res->stripes || nT != ny
               || memcmp (y, res->y, ny * sizeof *y) || memcmp (T, res->T, ny * sizeof *T))
        rc = couette_fail (status, COUETTE_EINVAL, "%s: another base state than %s's "
                           "(T(y) differs): not parts of one run", path[k], path[0]);
      free (y);
      free (T);
    }
  couette_store *base = rc ? NULL : h5_store_open (path[0], "/state", status);
  if (!rc && (!base || engine_load (engine, base, status)))
    rc = couette_context (status, "%s: the base state: ", path[0]);
  h5_store_close (base);
  /* the base phase: counted once, run by every part */
  if (!rc)
    sh.collisions_all = w[order[0]].base_collisions;
  for (size_t i = 0; i < n && !rc; i++)
    {
      sh.cpu_s += w[order[i]].base_cpu_s;
      rc = part_merge (scene, path[order[i]], &w[order[i]], obs, &sh, status);
    }
  if (!rc)
    {
      *engine_tally (engine) = sh.measure;
      if (sh.collapsed)
        {
          rc = COUETTE_ECOLLAPSE;
          snprintf (status->msg, sizeof status->msg, "%s", sh.collapse_message);
        }
    }
  res->jobs = (int) n;
  result_of (res, &sh, scene);
  free (w);
  free (order);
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
  couette_store *root = h5_results_create (out, "/", status);
  couette_store *g = root ? h5_results_create (out, "/ensemble", status) : NULL;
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
