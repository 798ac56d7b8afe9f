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
#include "dem/sim.h"
#include "io/h5.h"
#include "tally.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

static void *
engine_alloc_state (const couette_scene *scene, const couette_initial *initial,
                    couette_status *status)
{
  dem_sim *sim = dem_alloc (scene, status);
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
  dem_sim *sim = state;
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

static double
engine_time_state (const void *state)
{
  return dem_time (state);
}

static int
write_ints (hid_t group, const char *name, const int32_t *data, size_t n,
            couette_status *status)
{
  int64_t *wide = malloc ((n ? n : 1) * sizeof *wide);
  size_t i;
  int rc;
  if (!wide)
    return couette_fail (status, COUETTE_ENOMEM, "dem: no memory to save %s", name);
  for (i = 0; i < n; i++)
    wide[i] = data[i];
  rc = h5_write_ivector (group, name, wide, n, status);
  free (wide);
  return rc;
}

static int
engine_save_state (void *state, hid_t group, couette_status *status)
{
  dem_sim *sim = state;
  size_t n = sim->n, p;
  double tally[TALLY_PACKED];
  double *pairs;
  int rc = 0;

  dem_wrap_copies (sim);
  if ((rc = h5_write_attr_string (group, "engine", "dem", status))
      || (rc = h5_write_attr_double (group, "t0", sim->t0, status))
      || (rc = h5_write_attr_int (group, "steps", (long long) sim->steps, status))
      || (rc = h5_write_attr_double (group, "dt", sim->dt, status))
      || (rc = h5_write_attr_double (group, "time", dem_time (sim), status))
      || (rc = h5_write_vector (group, "x", sim->frame_x, n, status))
      || (rc = h5_write_vector (group, "y", sim->frame_y, n, status))
      || (rc = write_ints (group, "image_x", sim->frame_image_x, n, status))
      || (rc = write_ints (group, "image_y", sim->frame_image_y, n, status))
      || (rc = h5_write_vector (group, "list_x", sim->x, n, status))
      || (rc = h5_write_vector (group, "list_y", sim->y, n, status))
      || (rc = write_ints (group, "list_image_x", sim->image_x, n, status))
      || (rc = write_ints (group, "list_image_y", sim->image_y, n, status))
      || (rc = h5_write_vector (group, "vx", sim->vx, n, status))
      || (rc = h5_write_vector (group, "vy", sim->vy, n, status))
      || (rc = h5_write_vector (group, "ax", sim->ax, n, status))
      || (rc = h5_write_vector (group, "ay", sim->ay, n, status))
      || (rc = h5_write_vector (group, "x_ref", sim->x_ref, n, status))
      || (rc = h5_write_vector (group, "y_ref", sim->y_ref, n, status)))
    return rc;
  if (sim->rough
      && ((rc = h5_write_vector (group, "omega", sim->omega, n, status))
          || (rc = h5_write_vector (group, "alpha", sim->alpha, n, status))))
    return rc;
  tally_pack (&sim->tally, tally);
  if ((rc = h5_write_vector (group, "tally", tally, TALLY_PACKED, status)))
    return rc;
  pairs = malloc ((sim->n_pairs ? sim->n_pairs : 1) * 6 * sizeof *pairs);
  if (!pairs)
    return couette_fail (status, COUETTE_ENOMEM, "dem: no memory to save the contacts");
  for (p = 0; p < sim->n_pairs; p++)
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
  rc = h5_write_matrix (group, "pairs", pairs, sim->n_pairs, 6, status);
  free (pairs);
  if (rc || !sim->walls)
    return rc;
  if ((rc = write_ints (group, "near_wall", sim->near_wall, sim->n_near, status))
      || (rc = write_ints (group, "slot_disk", sim->slot_disk,
                           n * (size_t) sim->slots, status))
      || (rc = h5_write_vector (group, "slot_xi", sim->slot_xi,
                                n * (size_t) sim->slots, status))
      || (rc = write_ints (group, "back_touch", sim->back_touch, n, status))
      || (rc = h5_write_vector (group, "back_xi", sim->back_xi, n, status))
      || (rc = write_ints (group, "last_wall", sim->last_wall, n, status)))
    return rc;
  return 0;
}

/* Read the COUNT values of dataset NAME of GROUP as TYPE into OUT. */
static int
read_exact (hid_t group, const char *name, hid_t type, void *out, size_t count,
            couette_status *status)
{
  hid_t set = H5Dopen2 (group, name, H5P_DEFAULT);
  hid_t space;
  hssize_t have;
  herr_t err = 0;

  if (set < 0)
    return couette_fail (status, COUETTE_EFORMAT, "dem state: no dataset %s", name);
  space = H5Dget_space (set);
  have = H5Sget_simple_extent_npoints (space);
  H5Sclose (space);
  if (have < 0 || (size_t) have != count)
    {
      H5Dclose (set);
      return couette_fail (status, COUETTE_EFORMAT,
                           "dem state: %s holds %lld values, expected %zu",
                           name, (long long) have, count);
    }
  if (count)
    err = H5Dread (set, type, H5S_ALL, H5S_ALL, H5P_DEFAULT, out);
  H5Dclose (set);
  if (err < 0)
    return couette_fail (status, COUETTE_EFORMAT, "dem state: cannot read %s", name);
  return 0;
}

static int
read_doubles (hid_t group, const char *name, double *out, size_t count,
              couette_status *status)
{
  return read_exact (group, name, H5T_NATIVE_DOUBLE, out, count, status);
}

static int
read_attr (hid_t group, const char *name, hid_t type, void *out,
           couette_status *status)
{
  hid_t attr;
  herr_t err;
  if (H5Aexists (group, name) <= 0)
    return couette_fail (status, COUETTE_EFORMAT, "dem state: no attribute %s", name);
  attr = H5Aopen (group, name, H5P_DEFAULT);
  if (attr < 0)
    return couette_fail (status, COUETTE_EFORMAT, "dem state: cannot open %s", name);
  err = H5Aread (attr, type, out);
  H5Aclose (attr);
  if (err < 0)
    return couette_fail (status, COUETTE_EFORMAT, "dem state: cannot read %s", name);
  return 0;
}

static int
read_ints (hid_t group, const char *name, int32_t *out, size_t count,
           couette_status *status)
{
  return read_exact (group, name, H5T_NATIVE_INT32, out, count, status);
}

static int
engine_load_state (void *state, hid_t group, couette_status *status)
{
  dem_sim *sim = state;
  size_t n = sim->n, p, n_pairs;
  double tally[TALLY_PACKED], *pairs;
  double dt;
  unsigned long long steps;
  hid_t set, space;
  hsize_t dims[2] = { 0, 0 };
  int rc;

  if ((rc = read_attr (group, "dt", H5T_NATIVE_DOUBLE, &dt, status))
      || (rc = read_attr (group, "t0", H5T_NATIVE_DOUBLE, &sim->t0, status))
      || (rc = read_attr (group, "steps", H5T_NATIVE_ULLONG, &steps, status)))
    return rc;
  if (dt != sim->dt)
    return couette_fail (status, COUETTE_EINVAL,
                         "dem state: saved with run.dt = %.17g, the scene now gives "
                         "%.17g; continue with the same scene", dt, sim->dt);
  sim->steps = (uint64_t) steps;
  if ((rc = read_doubles (group, "list_x", sim->x, n, status))
      || (rc = read_doubles (group, "list_y", sim->y, n, status))
      || (rc = read_doubles (group, "vx", sim->vx, n, status))
      || (rc = read_doubles (group, "vy", sim->vy, n, status))
      || (rc = read_doubles (group, "ax", sim->ax, n, status))
      || (rc = read_doubles (group, "ay", sim->ay, n, status))
      || (rc = read_doubles (group, "x_ref", sim->x_ref, n, status))
      || (rc = read_doubles (group, "y_ref", sim->y_ref, n, status))
      || (rc = read_ints (group, "list_image_x", sim->image_x, n, status))
      || (rc = read_ints (group, "list_image_y", sim->image_y, n, status))
      || (rc = read_doubles (group, "tally", tally, TALLY_PACKED, status)))
    return rc;
  if (sim->rough
      && ((rc = read_doubles (group, "omega", sim->omega, n, status))
          || (rc = read_doubles (group, "alpha", sim->alpha, n, status))))
    return rc;
  tally_unpack (&sim->tally, tally);
  set = H5Dopen2 (group, "pairs", H5P_DEFAULT);
  if (set < 0)
    return couette_fail (status, COUETTE_EFORMAT, "dem state: no dataset pairs");
  space = H5Dget_space (set);
  if (H5Sget_simple_extent_ndims (space) == 2)
    H5Sget_simple_extent_dims (space, dims, NULL);
  H5Sclose (space);
  H5Dclose (set);
  if (dims[1] != 6 && dims[0] != 0)
    return couette_fail (status, COUETTE_EFORMAT, "dem state: pairs is not N x 6");
  n_pairs = (size_t) dims[0];
  pairs = malloc ((n_pairs ? n_pairs : 1) * 6 * sizeof *pairs);
  if (!pairs)
    return couette_fail (status, COUETTE_ENOMEM, "dem state: no memory for the contacts");
  if ((rc = read_doubles (group, "pairs", pairs, 6 * n_pairs, status)))
    {
      free (pairs);
      return rc;
    }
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
  for (p = 0; p < n_pairs; p++)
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
  sim->n_pairs = n_pairs;
  free (pairs);
  if (sim->walls)
    {
      set = H5Dopen2 (group, "near_wall", H5P_DEFAULT);
      if (set < 0)
        return couette_fail (status, COUETTE_EFORMAT, "dem state: no dataset near_wall");
      space = H5Dget_space (set);
      sim->n_near = (size_t) H5Sget_simple_extent_npoints (space);
      H5Sclose (space);
      H5Dclose (set);
      if (sim->n_near > n)
        return couette_fail (status, COUETTE_EFORMAT, "dem state: near_wall too long");
      if ((rc = read_ints (group, "near_wall", sim->near_wall, sim->n_near, status))
          || (rc = read_ints (group, "slot_disk", sim->slot_disk,
                              n * (size_t) sim->slots, status))
          || (rc = read_doubles (group, "slot_xi", sim->slot_xi,
                                 n * (size_t) sim->slots, status))
          || (rc = read_ints (group, "back_touch", sim->back_touch, n, status))
          || (rc = read_doubles (group, "back_xi", sim->back_xi, n, status))
          || (rc = read_ints (group, "last_wall", sim->last_wall, n, status)))
        return rc;
    }
  sim->need_rebuild = 0;
  sim->failed = 0;
  return 0;
}

static void
engine_free_state (void *state)
{
  dem_free (state);
}

const couette_engine_type couette_engine_dem = {
  "dem", engine_alloc_state, engine_step_state, engine_frame_state,
  engine_tally_state, engine_time_state, engine_save_state, engine_load_state,
  engine_free_state
};
