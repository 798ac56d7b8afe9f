/* couette: the observers of a run (see observe.h).  Each observable is
 * one row (observe/type.h) in its own file; this one keeps the table of
 * rows and does what is the same for all: the schedules, the groups, the
 * ensemble bookkeeping. */
#include <config.h>
#include "observe/observe.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include "observe/blocks.h"
#include "observe/checkpoint.h"
#include "observe/schedule.h"
#include "observe/type.h"

static const observe_type *const types[] = {
  &observe_profiles_type, &observe_timeseries_type, &observe_snapshots_type,
  &observe_pressure_type, &observe_walls_type, &observe_transport_type,
  &observe_stress_type,
};
#define N_TYPES (sizeof types / sizeof types[0])

struct couette_observers
{
  int started;            /* the current measurement has its first sample */
  size_t samples;         /* samples taken in all measurements (block index) */
  observe_schedule clock[3];  /* by observe_clock: sample, series, snapshots */
  void *part[N_TYPES];    /* by types[]; NULL where the scene asks for none */
};

couette_observers *
observe_alloc (const couette_scene *scene, double t_measure, couette_status *status)
{
  couette_observers *obs = couette_calloc (1, sizeof *obs, "observe", status);
  if (!obs)
    return NULL;
  int sampled = scene->profiles || scene->pressure || scene->stress || scene->wall_sequences
                || scene->msd || scene->vacf;
  if (sampled && !(scene->sample_every > 0.0))
    {
      couette_fail (status, COUETTE_EINVAL,
                    "observe.sample_every = %g: allowed > 0", scene->sample_every);
      goto fail;
    }
  observe_setup setup = { scene, t_measure, 0, 0, 0, { 0 } };
  setup.per_member = sampled ? observe_schedule_count_in (t_measure, scene->sample_every) : 0;
  setup.members = scene->ensemble > 0 ? (size_t) scene->ensemble : 1;
  setup.layout = observe_blocks_layout (setup.per_member * setup.members);
  setup.rows = scene->timeseries > 0.0 ? observe_schedule_count_in (t_measure, scene->timeseries) : 0;
  observe_schedule_init (&obs->clock[OBSERVE_SAMPLE], sampled ? scene->sample_every : 1.0,
                         setup.per_member);
  observe_schedule_init (&obs->clock[OBSERVE_SERIES],
                         scene->timeseries > 0.0 ? scene->timeseries : 1.0, setup.rows);
  observe_schedule_init (&obs->clock[OBSERVE_SNAPSHOT],
                         scene->snapshots ? t_measure / (double) scene->snapshots : 1.0,
                         scene->snapshots);
  for (size_t k = 0; k < N_TYPES; k++)
    if (types[k]->alloc (&setup, &obs->part[k], status))
      goto fail;
  return obs;

fail:
  observe_free (obs);
  return NULL;
}

static void
start (couette_observers *obs, double t0)
{
  observe_schedule_start (&obs->clock[OBSERVE_SAMPLE], t0);
  observe_schedule_start (&obs->clock[OBSERVE_SERIES], t0);
  if (obs->clock[OBSERVE_SNAPSHOT].next == 0)
    observe_schedule_start (&obs->clock[OBSERVE_SNAPSHOT], t0);
  obs->started = 1;
}

void
observe_start (couette_observers *obs, double t0)
{
  if (!obs->started)
    start (obs, t0);
}

int
observe_sample (couette_observers *obs, const couette_frame *f,
                const couette_tally *tally, couette_status *status)
{
  if (!obs->started)
    start (obs, f->t);
  for (int c = OBSERVE_SAMPLE; c <= OBSERVE_SNAPSHOT; c++)
    {
      if (!observe_schedule_due (&obs->clock[c], f->t))
        continue;
      for (size_t k = 0; k < N_TYPES; k++)
        {
          int rc;
          if (obs->part[k] && types[k]->clock == (observe_clock) c
              && (rc = types[k]->sample (obs->part[k], f, tally, obs->samples, status)))
            return rc;
        }
      if (c == OBSERVE_SAMPLE)
        obs->samples++;
      observe_schedule_take (&obs->clock[c], f->t);
    }
  return 0;
}

couette_transfer_hook
observe_transfer (couette_observers *obs)
{
  couette_transfer_hook hook = { NULL, NULL };
  for (size_t k = 0; k < N_TYPES && !hook.transfer; k++)
    if (obs->part[k] && types[k]->transfer)
      types[k]->transfer (obs->part[k], &hook);
  return hook;
}

double
observe_next_time (const couette_observers *obs)
{
  if (!obs->started)
    return -INFINITY;
  double t = observe_schedule_next (&obs->clock[OBSERVE_SAMPLE]);
  t = fmin (t, observe_schedule_next (&obs->clock[OBSERVE_SERIES]));
  return fmin (t, observe_schedule_next (&obs->clock[OBSERVE_SNAPSHOT]));
}

int
observe_next_member (couette_observers *obs, couette_status *status)
{
  for (size_t k = 0; k < N_TYPES; k++)
    {
      int rc;
      if (obs->part[k] && types[k]->restart
          && (rc = types[k]->restart (obs->part[k], status)))
        return rc;
    }
  /* snapshots: first member only */
  obs->clock[OBSERVE_SNAPSHOT].next = obs->clock[OBSERVE_SNAPSHOT].count;
  obs->started = 0;
  return 0;
}

int
observe_first_member (couette_observers *obs, size_t first, couette_status *status)
{
  if (obs->started || obs->samples)
    return couette_fail (status, COUETTE_EINTERNAL,
                         "observe_first_member: the observers have sampled already");
  /* the samples of member m are numbered m * (samples per member) + k in
   * a sequential run; the block of a profile or pressure sample follows
   * from its number */
  obs->samples = first * obs->clock[OBSERVE_SAMPLE].count;
  if (first > 0)
    obs->clock[OBSERVE_SNAPSHOT].next = obs->clock[OBSERVE_SNAPSHOT].count;
  return 0;
}

int
observe_merge (couette_observers *dst, couette_observers *src,
               couette_status *status)
{
  if (dst->started || src->started)
    return couette_fail (status, COUETTE_EINTERNAL,
                         "observe_merge: a member is still being measured "
                         "(call observe_next_member first)");
  int same = dst->clock[OBSERVE_SAMPLE].count == src->clock[OBSERVE_SAMPLE].count;
  for (size_t k = 0; k < N_TYPES; k++)
    same &= !dst->part[k] == !src->part[k];
  if (!same)
    return couette_fail (status, COUETTE_EINVAL,
                         "observe_merge: observers of different scenes");
  for (size_t k = 0; k < N_TYPES; k++)
    {
      int rc;
      if (dst->part[k] && (rc = types[k]->merge (dst->part[k], src->part[k], status)))
        return rc;
    }
  /* sample numbers run on across the members (observe_first_member), so
   * the merged count is the highest number reached */
  if (src->samples > dst->samples)
    dst->samples = src->samples;
  return 0;
}

int
observe_stream (couette_observers *obs, h5out *out, couette_status *status)
{
  int rc = 0;
  for (size_t k = 0; k < N_TYPES && !rc; k++)
    if (obs->part[k] && types[k]->stream)
      rc = types[k]->stream (obs->part[k], out, status);
  return rc;
}

int
observe_write (couette_observers *obs, h5out *out, couette_status *status)
{
  int rc = 0;
  for (size_t k = 0; k < N_TYPES && !rc; k++)
    {
      if (!obs->part[k])
        continue;
      char path[64];
      snprintf (path, sizeof path, "/%s", types[k]->name);
      couette_store *group = h5_results_create (out, path, status);
      rc = group ? types[k]->write (obs->part[k], out, group, status)
                 : status ? status->code : COUETTE_EIO;
      h5_store_close (group);
    }
  if (rc)
    return rc;
  couette_store *results = h5_results_create (out, "/results", status);
  if (!results)
    return status ? status->code : COUETTE_EIO;
  rc = store_scalar (results, "samples", (double) obs->samples, status);
  for (size_t k = 0; k < N_TYPES && !rc; k++)
    if (obs->part[k] && types[k]->results)
      rc = types[k]->results (obs->part[k], results, status);
  h5_store_close (results);
  return rc;
}

/* started, samples, then (t0, next) of each schedule */
enum { M_STARTED, M_SAMPLES, M_SCHEDULES, M_N = M_SCHEDULES + 6 };

int
observe_save (const couette_observers *obs, const couette_store *store,
              couette_status *status)
{
  double meta[M_N] = { obs->started, (double) obs->samples };
  for (int k = 0; k < 3; k++)
    {
      meta[M_SCHEDULES + 2 * k] = obs->clock[k].t0;
      meta[M_SCHEDULES + 2 * k + 1] = (double) obs->clock[k].next;
    }
  int rc = observe_checkpoint_put (store, "observe_meta", meta, M_N, status);
  for (size_t k = 0; k < N_TYPES && !rc; k++)
    if (obs->part[k])
      rc = types[k]->save (obs->part[k], store, status);
  return rc;
}

int
observe_load (couette_observers *obs, const couette_store *store,
              couette_status *status)
{
  double meta[M_N];
  int rc = observe_checkpoint_get (store, "observe_meta", meta, M_N, status);
  if (rc)
    return rc;
  obs->started = (int) meta[M_STARTED];
  obs->samples = (size_t) meta[M_SAMPLES];
  for (int k = 0; k < 3; k++)
    {
      obs->clock[k].t0 = meta[M_SCHEDULES + 2 * k];
      obs->clock[k].next = (size_t) meta[M_SCHEDULES + 2 * k + 1];
    }
  for (size_t k = 0; k < N_TYPES && !rc; k++)
    if (obs->part[k])
      rc = types[k]->load (obs->part[k], store, status);
  return rc;
}

void
observe_free (couette_observers *obs)
{
  if (!obs)
    return;
  for (size_t k = 0; k < N_TYPES; k++)
    if (obs->part[k])
      types[k]->free (obs->part[k]);
  free (obs);
}
