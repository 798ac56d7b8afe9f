/* edmd: the event-driven engine's row of the engine types (engine.h),
 * and its /state group.
 *
 * /state holds, in the scene's numbering: t (attribute), x, y, vx, vy,
 * omega (rough disks), image_x, image_y; and for an exact continuation
 * the engine's own bookkeeping: last_collision, last_wall_disk, the wall
 * phases, the event count and the tally.  Saving first rebuilds the
 * engine (edmd_rebuild), and loading rebuilds it from the saved numbers,
 * so the saving run and the resumed one go on with identical arithmetic. */
#include <config.h>
#include <stdlib.h>
#include <string.h>
#include "engine.h"
#include "edmd/edmd.h"
#include "io/h5.h"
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
  return &((edmd_sim *) state)->tally;
}

static double
engine_time_state (const void *state)
{
  return edmd_time (state);
}

static int
engine_save_state (void *state, hid_t group, couette_status *status)
{
  edmd_sim *sim = state;
  size_t n = sim->s.n;
  edmd_rebuild (sim);
  /* After the rebuild the disks stand in the scene's numbering within
   * each cell, sorted by cell; write them in the scene's numbering. */
  double *d = malloc ((n ? n : 1) * 6 * sizeof (double));
  int64_t *iv = malloc ((n ? n : 1) * 4 * sizeof (int64_t));
  if (!d || !iv)
    {
      free (d);
      free (iv);
      return couette_fail (status, COUETTE_ENOMEM, "saving the state: out of memory");
    }
  double *x = d, *y = d + n, *vx = d + 2 * n, *vy = d + 3 * n, *w = d + 4 * n,
         *last = d + 5 * n;
  int64_t *ix = iv, *iy = iv + n, *lw = iv + 2 * n, *sr = iv + 3 * n;
  for (size_t i = 0; i < n; i++)
    {
      size_t k = (size_t) sim->s.id[i];
      x[k] = sim->s.m[i].x;
      y[k] = sim->s.m[i].y;
      vx[k] = sim->s.m[i].vx;
      vy[k] = sim->s.m[i].vy;
      w[k] = sim->rough ? sim->s.w[i] : 0;
      last[k] = sim->s.h[i].last_collision;
      ix[k] = sim->s.image_x[i];
      iy[k] = sim->s.image_y[i];
      lw[k] = sim->s.h[i].last_wall_disk;
      sr[k] = sim->s.h[i].short_intervals;
    }
  double tally[TALLY_PACKED];
  tally_pack (&sim->tally, tally);
  int rc = h5_write_attr_double (group, "t", edmd_time (sim), status)
           || h5_write_attr_string (group, "engine", "edmd", status)
           || h5_write_vector (group, "x", x, n, status)
           || h5_write_vector (group, "y", y, n, status)
           || h5_write_vector (group, "vx", vx, n, status)
           || h5_write_vector (group, "vy", vy, n, status)
           || (sim->rough && h5_write_vector (group, "omega", w, n, status))
           || h5_write_ivector (group, "image_x", ix, n, status)
           || h5_write_ivector (group, "image_y", iy, n, status)
           || h5_write_vector (group, "last_collision", last, n, status)
           || h5_write_ivector (group, "last_wall_disk", lw, n, status)
           || h5_write_ivector (group, "short_intervals", sr, n, status)
           || h5_write_vector (group, "wall_phase", sim->walls.phase, 2, status)
           || h5_write_attr_double (group, "events_total",
                                    (double) sim->events_total, status)
           || h5_write_vector (group, "tally", tally, TALLY_PACKED, status);
  free (d);
  free (iv);
  return rc ? status->code : 0;
}

/* A double attribute of GROUP itself. */
static int
read_attr (hid_t group, const char *name, double *value, couette_status *status)
{
  return h5_read_attr_double (group, ".", name, value, status);
}


static int
engine_load_state (void *state, hid_t group, couette_status *status)
{
  edmd_sim *sim = state;
  size_t n = sim->s.n;
  double *d = malloc ((n ? n : 1) * 10 * sizeof (double));
  if (!d)
    return couette_fail (status, COUETTE_ENOMEM, "loading the state: out of memory");
  double *x = d, *y = d + n, *vx = d + 2 * n, *vy = d + 3 * n, *w = d + 4 * n,
         *last = d + 5 * n, *ix = d + 6 * n, *iy = d + 7 * n, *lw = d + 8 * n,
         *sr = d + 9 * n;
  double tally[TALLY_PACKED], phase[2], t, events;
  int rc = read_attr (group, "t", &t, status)
           || read_attr (group, "events_total", &events, status)
           || h5_read_exact (group, "x", n, x, status)
           || h5_read_exact (group, "y", n, y, status)
           || h5_read_exact (group, "vx", n, vx, status)
           || h5_read_exact (group, "vy", n, vy, status)
           || (sim->rough && h5_read_exact (group, "omega", n, w, status))
           || h5_read_exact (group, "image_x", n, ix, status)
           || h5_read_exact (group, "image_y", n, iy, status)
           || h5_read_exact (group, "last_collision", n, last, status)
           || h5_read_exact (group, "last_wall_disk", n, lw, status)
           || h5_read_exact (group, "short_intervals", n, sr, status)
           || h5_read_exact (group, "wall_phase", 2, phase, status)
           || h5_read_exact (group, "tally", TALLY_PACKED, tally, status);
  if (rc)
    {
      free (d);
      return couette_context (status, "loading the edmd state: ");
    }
  edmd_state *s = &sim->s;
  for (size_t i = 0; i < n; i++)
    {
      s->id[i] = (int32_t) i;
      s->m[i].x = x[i];
      s->m[i].y = y[i];
      s->m[i].vx = vx[i];
      s->m[i].vy = vy[i];
      if (sim->rough)
        s->w[i] = w[i];
      s->m[i].t = 0;
      s->h[i].last_collision = last[i];
      s->image_x[i] = (int32_t) ix[i];
      s->image_y[i] = (int32_t) iy[i];
      s->h[i].last_wall_disk = (int32_t) lw[i];
      s->h[i].short_intervals = (int32_t) sr[i];
    }
  free (d);
  sim->walls.phase[0] = phase[0];
  sim->walls.phase[1] = phase[1];
  sim->origin = sim->clock = t;
  sim->t = 0;
  sim->events_total = (uint64_t) events;
  tally_unpack (&sim->tally, tally);
  edmd_rebuild (sim);
  return 0;
}

static void
engine_free_state (void *state)
{
  edmd_free (state);
}

const couette_engine_type couette_engine_edmd = {
  "edmd", engine_alloc_state, engine_step_state, engine_frame_state,
  engine_tally_state, engine_time_state, engine_save_state, engine_load_state,
  engine_free_state
};
