/* edmd: the event-driven engine's row of the engine types (engine.h),
 * and its /state group.
 *
 * /state holds, in the scene's numbering: t (a scalar), x, y, vx, vy,
 * omega (rough disks), image_x, image_y; and for an exact continuation
 * the engine's own bookkeeping: last_collision, last_wall_disk, the wall
 * phases, the event count and the tally (one field table, state_fields,
 * for saving and loading).  Saving first rebuilds the
 * engine (edmd_rebuild), and loading rebuilds it from the saved numbers,
 * so the saving run and the resumed one go on with identical arithmetic. */
#include <config.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>
#include "engine.h"
#include "edmd/edmd.h"
#include "tally.h"

static void *
engine_alloc_state (const couette_scene *scene, const couette_initial *initial,
                    couette_status *status)
{
  return edmd_alloc (scene, initial->x, initial->y, initial->vx, initial->vy,
                     initial->omega, initial->t0, status);
}

static int
engine_step_state (void *state, double t_end, couette_status *status)
{
  return edmd_advance (state, t_end, status);
}

static void
engine_frame_state (void *state, couette_frame *frame)
{
  edmd_frame (state, frame);
}

static couette_tally *
engine_tally_state (void *state)
{
  return &((edmd_engine *) state)->tally;
}

static couette_transfer_hook *
engine_transfer_state (void *state)
{
  return &((edmd_engine *) state)->transfer;
}

static double
engine_time_state (const void *state)
{
  return edmd_time (state);
}

/* The /state fields, in the scene's numbering, over buffers for N disks. */
typedef struct
{
  double t, events, tally[TALLY_PACKED];
  double *x, *y, *vx, *vy, *w, *last;
  int32_t *ix, *iy, *lw, *sr;
  couette_field f[16];
  size_t n_fields;
} state_fields;

static int
fields_alloc (edmd_engine *sim, state_fields *sf, couette_status *status)
{
  size_t n = sim->s.n, m = n ? n : 1;
  double *d = malloc (6 * m * sizeof (double));
  int32_t *iv = malloc (4 * m * sizeof (int32_t));
  if (!d || !iv)
    {
      free (d);
      free (iv);
      return couette_fail (status, COUETTE_ENOMEM, "edmd state: out of memory");
    }
  sf->x = d, sf->y = d + m, sf->vx = d + 2 * m, sf->vy = d + 3 * m, sf->w = d + 4 * m;
  sf->last = d + 5 * m;
  sf->ix = iv, sf->iy = iv + m, sf->lw = iv + 2 * m, sf->sr = iv + 3 * m;
  const couette_field f[] = {
    { "engine", FIELD_TEXT, (void *) "edmd", 0, 0 },
    { "t", FIELD_SCALAR, &sf->t, 1, 0 },
    { "events_total", FIELD_SCALAR, &sf->events, 1, 0 },
    { "x", FIELD_DOUBLE, sf->x, n, 0 },
    { "y", FIELD_DOUBLE, sf->y, n, 0 },
    { "vx", FIELD_DOUBLE, sf->vx, n, 0 },
    { "vy", FIELD_DOUBLE, sf->vy, n, 0 },
    { "image_x", FIELD_INT32, sf->ix, n, 0 },
    { "image_y", FIELD_INT32, sf->iy, n, 0 },
    { "last_collision", FIELD_DOUBLE, sf->last, n, 0 },
    { "last_wall_disk", FIELD_INT32, sf->lw, n, 0 },
    { "short_intervals", FIELD_INT32, sf->sr, n, 0 },
    { "wall_phase", FIELD_DOUBLE, sim->walls.phase, 2, 0 },
    { "tally", FIELD_DOUBLE, sf->tally, TALLY_PACKED, 0 },
    { "omega", FIELD_DOUBLE, sf->w, n, 0 },     /* rough disks only: last */
  };
  sf->n_fields = sizeof f / sizeof f[0] - !sim->rough;
  memcpy (sf->f, f, sizeof f);
  return 0;
}

static void
fields_free (state_fields *sf)
{
  free (sf->x);
  free (sf->ix);
}

static int
engine_save_state (void *state, const couette_store *store, couette_status *status)
{
  edmd_engine *sim = state;
  state_fields sf;
  if (fields_alloc (sim, &sf, status))
    return status->code;
  edmd_rebuild (sim);
  /* After the rebuild the disks stand in the scene's numbering within
   * each cell, sorted by cell; write them in the scene's numbering. */
  for (size_t i = 0; i < sim->s.n; i++)
    {
      size_t k = (size_t) sim->s.id[i];
      sf.x[k] = sim->s.m[i].x;
      sf.y[k] = sim->s.m[i].y;
      sf.vx[k] = sim->s.m[i].vx;
      sf.vy[k] = sim->s.m[i].vy;
      sf.w[k] = sim->rough ? sim->s.w[i] : 0;
      sf.last[k] = sim->s.h[i].last_collision;
      sf.ix[k] = sim->s.image_x[i];
      sf.iy[k] = sim->s.image_y[i];
      sf.lw[k] = sim->s.h[i].last_wall_disk;
      sf.sr[k] = sim->s.h[i].short_intervals;
    }
  sf.t = edmd_time (sim);
  sf.events = (double) sim->events_total;
  tally_pack (&sim->tally, sf.tally);
  int rc = store->put (store->ctx, sf.f, sf.n_fields, status);
  fields_free (&sf);
  return rc;
}

static int
engine_load_state (void *state, const couette_store *store, couette_status *status)
{
  edmd_engine *sim = state;
  state_fields sf;
  if (fields_alloc (sim, &sf, status))
    return status->code;
  if (store->get (store->ctx, sf.f, sf.n_fields, status))
    {
      fields_free (&sf);
      return couette_context (status, "loading the edmd state: ");
    }
  edmd_state *s = &sim->s;
  for (size_t i = 0; i < s->n; i++)
    {
      s->id[i] = (int32_t) i;
      s->m[i].x = sf.x[i];
      s->m[i].y = sf.y[i];
      s->m[i].vx = sf.vx[i];
      s->m[i].vy = sf.vy[i];
      if (sim->rough)
        s->w[i] = sf.w[i];
      s->m[i].t = 0;
      s->h[i].last_collision = sf.last[i];
      s->image_x[i] = sf.ix[i];
      s->image_y[i] = sf.iy[i];
      s->h[i].last_wall_disk = sf.lw[i];
      s->h[i].short_intervals = sf.sr[i];
    }
  fields_free (&sf);
  sim->origin = sim->clock = sf.t;
  sim->t = 0;
  sim->events_total = (uint64_t) sf.events;
  tally_unpack (&sim->tally, sf.tally);
  edmd_rebuild (sim);
  return 0;
}

/* Saving rebuilds the engine, as it rebuilds itself at each rebase
 * instant: there the two coincide.  Without rebasing no instant is safe
 * and the present one is the best there is. */
static double
engine_safe_state (const void *state)
{
  const edmd_engine *sim = state;
  double t = edmd_time (sim);
  return isfinite (sim->next_rebase) && sim->next_rebase >= t ? sim->next_rebase : t;
}

static void
engine_free_state (void *state)
{
  edmd_free (state);
}

const couette_engine_type couette_engine_edmd = {
  "edmd", engine_alloc_state, engine_step_state, engine_frame_state,
  engine_tally_state, engine_time_state, engine_save_state, engine_load_state,
  engine_safe_state, engine_free_state, engine_transfer_state
};
