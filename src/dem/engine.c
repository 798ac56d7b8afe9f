/* couette dem: the soft-sphere engine's row of the engine types
 * (engine.h).
 *
 * Its step goes on until the engine time reaches the requested time, so it
 * may pass it by less than one time step.  save writes the state
 * as every engine does (x, y wrapped into the box, vx, vy, omega,
 * image_x, image_y) and, for continuing, everything
 * the next step depends on -- including the neighbour list in its order,
 * since the order of the force sums decides the round-off -- so that
 * load continues bit for bit. */
#include <config.h>
#include "engine.h"
#include "dem/state.h"
#include "tally.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

static void *
engine_alloc_state (const couette_scene *scene, const couette_initial *initial,
                    couette_status *status)
{
  dem_engine *sim = dem_alloc (scene, status);
  if (sim && dem_set_state (sim, initial->x, initial->y, initial->vx, initial->vy,
                            initial->omega, initial->t0, status))
    {
      dem_free (sim);
      return NULL;
    }
  return sim;
}

static int
engine_step_state (void *state, double t_end, couette_status *status)
{
  dem_engine *sim = state;
  double ahead = (t_end - dem_time (sim)) / sim->dt;
  if (ahead > 0)
    dem_step (sim, (uint64_t) ceil (ahead - 1e-9));
  if (sim->failed)
    return couette_fail (status, sim->failed,
                         "dem: no memory to grow the neighbour list at t = %g",
                         dem_time (sim));
  return 0;
}

static void
engine_frame_state (void *state, couette_frame *frame)
{
  dem_frame (state, frame);
}

static couette_tally *
engine_tally_state (void *state)
{
  return dem_tally (state);
}

static couette_transfer_hook *
engine_transfer_state (void *state)
{
  return &((dem_engine *) state)->transfer;
}

static double
engine_time_state (const void *state)
{
  return dem_time (state);
}

/* The /state fields over SIM's own arrays; SCRATCH holds the scalars
 * that are not kept as they are. */
typedef struct
{
  double dt, time, tally[TALLY_PACKED];
  couette_field f[32];
  size_t n_fields;
} state_fields;

static void
fields_of (dem_engine *sim, state_fields *sf)
{
  size_t n = sim->n, slots = n * (size_t) sim->slots;
  const couette_field common[] = {
    { "engine", FIELD_TEXT, (void *) "dem", 0, 0 },
    { "t0", FIELD_SCALAR, &sim->t0, 1, 0 },
    { "steps", FIELD_COUNT, &sim->steps, 1, 0 },
    { "dt", FIELD_SCALAR, &sf->dt, 1, 0 },
    { "time", FIELD_SCALAR, &sf->time, 1, 0 },
    /* as every engine gives them; loading reads them into the frame
     * buffers, which the next frame overwrites */
    { "x", FIELD_DOUBLE, sim->frame_x, n, 0 },
    { "y", FIELD_DOUBLE, sim->frame_y, n, 0 },
    { "image_x", FIELD_INT32, sim->frame_image_x, n, 0 },
    { "image_y", FIELD_INT32, sim->frame_image_y, n, 0 },
    /* what the next step depends on */
    { "list_x", FIELD_DOUBLE, sim->x, n, 0 },
    { "list_y", FIELD_DOUBLE, sim->y, n, 0 },
    { "list_image_x", FIELD_INT32, sim->image_x, n, 0 },
    { "list_image_y", FIELD_INT32, sim->image_y, n, 0 },
    { "vx", FIELD_DOUBLE, sim->vx, n, 0 },
    { "vy", FIELD_DOUBLE, sim->vy, n, 0 },
    { "ax", FIELD_DOUBLE, sim->ax, n, 0 },
    { "ay", FIELD_DOUBLE, sim->ay, n, 0 },
    { "x_ref", FIELD_DOUBLE, sim->x_ref, n, 0 },
    { "y_ref", FIELD_DOUBLE, sim->y_ref, n, 0 },
    { "tally", FIELD_DOUBLE, sf->tally, TALLY_PACKED, 0 },
  };
  const couette_field rough[] = {
    { "omega", FIELD_DOUBLE, sim->omega, n, 0 },
    { "alpha", FIELD_DOUBLE, sim->alpha, n, 0 },
  };
  const couette_field walls[] = {
    { "slot_disk", FIELD_INT32, sim->slot_disk, slots, 0 },
    { "slot_xi", FIELD_DOUBLE, sim->slot_xi, slots, 0 },
    { "back_touch", FIELD_INT32, sim->back_touch, n, 0 },
    { "back_xi", FIELD_DOUBLE, sim->back_xi, n, 0 },
    { "last_wall", FIELD_INT32, sim->last_wall, n, 0 },
  };
  size_t k = 0;
  memcpy (sf->f + k, common, sizeof common);
  k += sizeof common / sizeof *common;
  if (sim->rough)
    {
      memcpy (sf->f + k, rough, sizeof rough);
      k += sizeof rough / sizeof *rough;
    }
  if (sim->walls)
    {
      memcpy (sf->f + k, walls, sizeof walls);
      k += sizeof walls / sizeof *walls;
    }
  sf->n_fields = k;
}

/* The contacts (pairs, N_PAIRS x 6) and the disks near a wall: fields
 * whose length the state does not fix. */
static void
lists_of (dem_engine *sim, double *pairs, couette_field f[2], size_t *n_fields)
{
  f[0] = (couette_field) { "pairs", FIELD_DOUBLE, pairs, 6 * sim->n_pairs, 6 };
  f[1] = (couette_field) { "near_wall", FIELD_INT32, sim->near_wall, sim->n_near, 0 };
  *n_fields = sim->walls ? 2 : 1;
}

static int
engine_save_state (void *state, const couette_store *store, couette_status *status)
{
  dem_engine *sim = state;
  state_fields sf;
  couette_field lists[2];
  size_t n_lists;
  dem_wrap_copies (sim);
  fields_of (sim, &sf);
  sf.dt = sim->dt;
  sf.time = dem_time (sim);
  tally_pack (&sim->tally, sf.tally);
  double *pairs = malloc ((sim->n_pairs ? sim->n_pairs : 1) * 6 * sizeof *pairs);
  if (!pairs)
    return couette_fail (status, COUETTE_ENOMEM, "dem: no memory to save the contacts");
  for (size_t p = 0; p < sim->n_pairs; p++)
    {
      const dem_pair *pair = &sim->pairs[p];
      double *row = pairs + 6 * p;
      row[0] = pair->i;
      row[1] = pair->j;
      row[2] = pair->touching;
      row[3] = pair->sx;
      row[4] = pair->sy;
      row[5] = pair->xi;
    }
  lists_of (sim, pairs, lists, &n_lists);
  int rc = store->put (store->ctx, sf.f, sf.n_fields, status)
           || store->put (store->ctx, lists, n_lists, status);
  free (pairs);
  return rc ? status->code : 0;
}

static int
engine_load_state (void *state, const couette_store *store, couette_status *status)
{
  dem_engine *sim = state;
  size_t n = sim->n;
  state_fields sf;
  couette_field lists[2];
  size_t n_lists;
  fields_of (sim, &sf);
  if (store->get (store->ctx, sf.f, sf.n_fields, status))
    return couette_context (status, "dem state: ");
  if (sf.dt != sim->dt)
    return couette_fail (status, COUETTE_EINVAL,
                         "dem state: saved with run.dt = %.17g, the scene now gives "
                         "%.17g; continue with the same scene", sf.dt, sim->dt);
  tally_unpack (&sim->tally, sf.tally);
  long values = store->count (store->ctx, "pairs", status);
  long near = sim->walls ? store->count (store->ctx, "near_wall", status) : 0;
  if (values < 0 || near < 0)
    return couette_context (status, "dem state: ");
  if (values % 6)
    return couette_fail (status, COUETTE_EFORMAT, "dem state: pairs is not N x 6");
  if ((size_t) near > n)
    return couette_fail (status, COUETTE_EFORMAT, "dem state: near_wall too long");
  size_t n_pairs = (size_t) values / 6;
  double *pairs = malloc ((n_pairs ? n_pairs : 1) * 6 * sizeof *pairs);
  if (!pairs)
    return couette_fail (status, COUETTE_ENOMEM, "dem state: no memory for the contacts");
  if (n_pairs > sim->cap_pairs)
    {
      dem_pair *grown = realloc (sim->pairs, n_pairs * sizeof *grown);
      if (!grown)
        {
          free (pairs);
          return couette_fail (status, COUETTE_ENOMEM, "dem state: no memory for the contacts");
        }
      sim->pairs = grown;
      sim->cap_pairs = n_pairs;
    }
  sim->n_pairs = n_pairs;
  sim->n_near = (size_t) near;
  lists_of (sim, pairs, lists, &n_lists);
  if (store->get (store->ctx, lists, n_lists, status))
    {
      free (pairs);
      return couette_context (status, "dem state: ");
    }
  for (size_t p = 0; p < n_pairs; p++)
    {
      const double *row = pairs + 6 * p;
      dem_pair *pair = &sim->pairs[p];
      pair->i = (int32_t) row[0];
      pair->j = (int32_t) row[1];
      pair->touching = (int32_t) row[2];
      pair->sx = row[3];
      pair->sy = row[4];
      pair->xi = row[5];
      if (pair->i < 0 || pair->j < 0 || (size_t) pair->i >= n || (size_t) pair->j >= n)
        {
          free (pairs);
          return couette_fail (status, COUETTE_EFORMAT,
                               "dem state: pair %zu names a disk out of range", p);
        }
    }
  free (pairs);
  sim->need_rebuild = 0;
  sim->failed = 0;
  return 0;
}

/* Saving reads the state and changes nothing: every step is safe. */
static double
engine_safe_state (const void *state)
{
  return engine_time_state (state);
}

static void
engine_free_state (void *state)
{
  dem_free (state);
}

const couette_engine_type couette_engine_dem = {
  "dem", engine_alloc_state, engine_step_state, engine_frame_state,
  engine_tally_state, engine_time_state, engine_save_state, engine_load_state,
  engine_safe_state, engine_free_state, engine_transfer_state
};
