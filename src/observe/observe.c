/* couette: the observers of a run (see observe.h).  Each observable lives
 * in its own file; this one only schedules them and writes the groups. */
#include <config.h>
#include "observe/observe.h"

#include <math.h>
#include <stdlib.h>
#include "observe/blocks.h"
#include "observe/checkpoint.h"
#include "observe/pressure.h"
#include "observe/profiles.h"
#include "observe/schedule.h"
#include "observe/snapshots.h"
#include "observe/timeseries.h"
#include "observe/transport.h"
#include "observe/walls.h"

struct couette_observers
{
  int started;            /* the current measurement has its first sample */
  size_t samples;         /* samples taken in all measurements (block index) */
  schedule sample;        /* profiles, pressure, walls, transport */
  schedule series;        /* time series */
  schedule snaps;         /* snapshots (first ensemble member only) */
  profiles *profiles;
  timeseries *timeseries;
  snapshots *snapshots;
  pressure *pressure;
  walls *walls;
  transport *transport;
};

couette_observers *
observe_alloc (const couette_scene *scene, double t_measure, couette_status *status)
{
  couette_observers *obs = calloc (1, sizeof *obs);
  if (!obs)
    {
      couette_fail (status, COUETTE_ENOMEM, "observe: out of memory");
      return NULL;
    }
  int sampled = scene->profiles || scene->pressure || scene->wall_sequences
                || scene->msd || scene->vacf;
  if (sampled && !(scene->sample_every > 0.0))
    {
      couette_fail (status, COUETTE_EINVAL,
                    "observe.sample_every = %g: allowed > 0", scene->sample_every);
      goto fail;
    }
  size_t per_member = sampled ? schedule_count_in (t_measure, scene->sample_every) : 0;
  size_t members = scene->ensemble > 0 ? (size_t) scene->ensemble : 1;
  block_layout layout = blocks_layout (per_member * members);
  schedule_init (&obs->sample, sampled ? scene->sample_every : 1.0, per_member);

  size_t rows = scene->timeseries > 0.0 ? schedule_count_in (t_measure, scene->timeseries) : 0;
  schedule_init (&obs->series, scene->timeseries > 0.0 ? scene->timeseries : 1.0, rows);
  schedule_init (&obs->snaps, scene->snapshots ? t_measure / (double) scene->snapshots : 1.0,
                 scene->snapshots);

  if (scene->profiles
      && !(obs->profiles = profiles_alloc (scene->lx, scene->ly, scene->stripe_width_obs,
                                           layout, status)))
    goto fail;
  if (rows && !(obs->timeseries = timeseries_alloc (scene->ly, rows * members, status)))
    goto fail;
  if (scene->snapshots && !(obs->snapshots = snapshots_alloc (scene->snapshots, scene->n, status)))
    goto fail;
  if (scene->pressure
      && !(obs->pressure = pressure_alloc (scene_free_area (scene),
                                           scene->periodic == SCENE_PERIODIC_XY,
                                           layout, status)))
    goto fail;
  if (scene->wall_sequences && !(obs->walls = walls_alloc (status)))
    goto fail;
  if (scene->msd || scene->vacf)
    {
      transport_config c = {
        .n = scene->n, .lx = scene->lx, .ly = scene->ly,
        .dt = scene->sample_every, .samples = per_member,
        .lags = schedule_count_in (scene->corr_time, scene->sample_every),
        .msd = scene->msd, .vacf = scene->vacf,
        .stripe_width = scene->transport_stripe,
      };
      if (!(obs->transport = transport_alloc (&c, status)))
        goto fail;
    }
  return obs;

fail:
  observe_free (obs);
  return NULL;
}

static void
start (couette_observers *obs, double t0)
{
  schedule_start (&obs->sample, t0);
  schedule_start (&obs->series, t0);
  if (obs->snaps.next == 0)
    schedule_start (&obs->snaps, t0);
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
  int rc = 0;
  if (!obs->started)
    start (obs, f->t);
  if (schedule_due (&obs->sample, f->t))
    {
      if (obs->profiles)
        profiles_sample (obs->profiles, f, obs->samples);
      if (obs->pressure)
        pressure_sample (obs->pressure, f, tally, obs->samples);
      if (obs->walls)
        walls_sample (obs->walls, f->t, tally);
      if (obs->transport && (rc = transport_sample (obs->transport, f, status)))
        return rc;
      obs->samples++;
      schedule_take (&obs->sample, f->t);
    }
  if (schedule_due (&obs->series, f->t))
    {
      if ((rc = timeseries_sample (obs->timeseries, f, tally, status)))
        return rc;
      schedule_take (&obs->series, f->t);
    }
  if (schedule_due (&obs->snaps, f->t))
    {
      if ((rc = snapshots_take (obs->snapshots, f, status)))
        return rc;
      schedule_take (&obs->snaps, f->t);
    }
  return 0;
}

double
observe_next_time (const couette_observers *obs)
{
  if (!obs->started)
    return -INFINITY;
  double t = schedule_next (&obs->sample);
  t = fmin (t, schedule_next (&obs->series));
  return fmin (t, schedule_next (&obs->snaps));
}

int
observe_next_member (couette_observers *obs, couette_status *status)
{
  int rc = obs->transport ? transport_restart (obs->transport, status) : 0;
  if (obs->timeseries)
    timeseries_restart (obs->timeseries);
  if (obs->pressure)
    pressure_restart (obs->pressure);
  if (obs->walls)
    walls_restart (obs->walls);
  obs->snaps.next = obs->snaps.count;   /* snapshots: first member only */
  obs->started = 0;
  return rc;
}

/* Open group PATH of OUT as a store, run WRITE on it and close it. */
#define WRITE_GROUP(out, path, call)                               \
  do {                                                             \
    couette_store *g_ = h5_store_create ((out), (path), status);   \
    if (!g_)                                                       \
      return status ? status->code : COUETTE_EIO;                  \
    rc = (call);                                                   \
    h5_store_close (g_);                                           \
    if (rc)                                                        \
      return rc;                                                   \
  } while (0)

int
observe_write (couette_observers *obs, h5out *out, couette_status *status)
{
  int rc = 0;
  if (obs->profiles)
    WRITE_GROUP (out, "/profiles", profiles_write (obs->profiles, g_, status));
  if (obs->timeseries)
    WRITE_GROUP (out, "/timeseries", timeseries_write (obs->timeseries, g_, status));
  if (obs->snapshots && (rc = snapshots_write (obs->snapshots, out, status)))
    return rc;
  if (obs->pressure)
    WRITE_GROUP (out, "/pressure", pressure_write (obs->pressure, g_, status));
  if (obs->walls)
    WRITE_GROUP (out, "/walls", walls_write (obs->walls, g_, status));
  if (obs->transport)
    WRITE_GROUP (out, "/transport", transport_write (obs->transport, g_, status));

  couette_store *results = h5_store_create (out, "/results", status);
  if (!results)
    return status ? status->code : COUETTE_EIO;
  rc = store_scalar (results, "samples", (double) obs->samples, status);
  if (!rc && obs->profiles)
    rc = profiles_results (obs->profiles, results, status);
  if (!rc && obs->timeseries)
    rc = timeseries_results (obs->timeseries, results, status);
  if (!rc && obs->pressure)
    rc = pressure_results (obs->pressure, results, status);
  h5_store_close (results);
  return rc;
}

/* started, samples, then (t0, next) of each schedule */
enum { M_STARTED, M_SAMPLES, M_SCHEDULES, M_N = M_SCHEDULES + 6 };

int
observe_save (const couette_observers *obs, const couette_store *store,
              couette_status *status)
{
  const schedule *s[3] = { &obs->sample, &obs->series, &obs->snaps };
  double meta[M_N] = { obs->started, (double) obs->samples };
  for (int k = 0; k < 3; k++)
    {
      meta[M_SCHEDULES + 2 * k] = s[k]->t0;
      meta[M_SCHEDULES + 2 * k + 1] = (double) s[k]->next;
    }
  int rc = checkpoint_put (store, "observe_meta", meta, M_N, status);
  if (!rc && obs->profiles)
    rc = profiles_save (obs->profiles, store, status);
  if (!rc && obs->timeseries)
    rc = timeseries_save (obs->timeseries, store, status);
  if (!rc && obs->snapshots)
    rc = snapshots_save (obs->snapshots, store, status);
  if (!rc && obs->pressure)
    rc = pressure_save (obs->pressure, store, status);
  if (!rc && obs->walls)
    rc = walls_save (obs->walls, store, status);
  if (!rc && obs->transport)
    rc = transport_save (obs->transport, store, status);
  return rc;
}

int
observe_load (couette_observers *obs, const couette_store *store,
              couette_status *status)
{
  schedule *s[3] = { &obs->sample, &obs->series, &obs->snaps };
  double meta[M_N];
  int rc = checkpoint_get (store, "observe_meta", meta, M_N, status);
  if (rc)
    return rc;
  obs->started = (int) meta[M_STARTED];
  obs->samples = (size_t) meta[M_SAMPLES];
  for (int k = 0; k < 3; k++)
    {
      s[k]->t0 = meta[M_SCHEDULES + 2 * k];
      s[k]->next = (size_t) meta[M_SCHEDULES + 2 * k + 1];
    }
  if (!rc && obs->profiles)
    rc = profiles_load (obs->profiles, store, status);
  if (!rc && obs->timeseries)
    rc = timeseries_load (obs->timeseries, store, status);
  if (!rc && obs->snapshots)
    rc = snapshots_load (obs->snapshots, store, status);
  if (!rc && obs->pressure)
    rc = pressure_load (obs->pressure, store, status);
  if (!rc && obs->walls)
    rc = walls_load (obs->walls, store, status);
  if (!rc && obs->transport)
    rc = transport_load (obs->transport, store, status);
  return rc;
}

void
observe_free (couette_observers *obs)
{
  if (!obs)
    return;
  profiles_free (obs->profiles);
  timeseries_free (obs->timeseries);
  snapshots_free (obs->snapshots);
  pressure_free (obs->pressure);
  walls_free (obs->walls);
  transport_free (obs->transport);
  free (obs);
}

/* ---- merging ensemble members (added by the ensemble author for
 * observe_merge in observe/merge.c; see observe/merge.h).  Nothing above
 * is changed. ---- */
#include "observe/merge.h"

void
observe_get_parts (couette_observers *obs, observe_parts *p)
{
  p->started = &obs->started;
  p->samples = &obs->samples;
  p->sample = &obs->sample;
  p->series = &obs->series;
  p->snaps = &obs->snaps;
  p->profiles = obs->profiles;
  p->timeseries = obs->timeseries;
  p->snapshots = obs->snapshots;
  p->pressure = obs->pressure;
  p->walls = obs->walls;
  p->transport = obs->transport;
}
