/* couette dem: the simulation object -- parameters, memory, state. */
#include <config.h>
#include "dem/state.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

int
dem_params_resolve (const couette_scene *scene, dem_params *params,
                    couette_status *status)
{
  double r = scene->radius, m = scene->mass, e_n = scene->gas.e_n;
  double t_wall, t_max;

  if (!(e_n > 0))
    return couette_fail (status, COUETTE_EINVAL,
                         "collisions.e_n = %g: the soft-sphere engine needs "
                         "0 < e_n <= 1", e_n);
  params->max_overlap = scene->dem_max_overlap > 0 ? scene->dem_max_overlap
                                                   : DEM_DEFAULT_MAX_OVERLAP;
  params->v_impact = 2 * sqrt (scene->temperature);
  if (scene->periodic == SCENE_PERIODIC_X)
    params->v_impact = fmax (params->v_impact,
                             fabs (scene_wall_speed (scene, 1)
                                   - scene_wall_speed (scene, 0)));
  if (scene->dem_stiffness > 0)
    params->k_n = scene->dem_stiffness;
  else if (params->v_impact > 0)
    {
      double overlap = params->max_overlap * r;
      params->k_n = m * params->v_impact * params->v_impact / (overlap * overlap);
    }
  else
    return couette_fail (status, COUETTE_EINVAL,
                         "run.stiffness = 0 (default) needs an impact speed from "
                         "walls.U or init.temperature, and both are 0; give "
                         "run.stiffness > 0");
  params->t_contact = dem_contact_time (params->k_n, 0.5 * m, e_n);
  if (scene->periodic == SCENE_PERIODIC_X && scene->wall.e_n > 0)
    {
      /* The disk-wall contact has twice the reduced mass and lasts longer. */
      t_wall = dem_contact_time (params->k_n, m, scene->wall.e_n);
      params->t_contact = fmin (params->t_contact, t_wall);
    }
  t_max = params->t_contact / DEM_MIN_STEPS_PER_CONTACT;
  params->dt = scene->dem_dt > 0 ? scene->dem_dt
                                 : params->t_contact / DEM_STEPS_PER_CONTACT;
  if (!(params->dt <= t_max))
    return couette_fail (status, COUETTE_EINVAL,
                         "run.dt = %g: too large for the contact duration "
                         "t_c = %g (run.stiffness k_n = %g); allowed "
                         "0 < run.dt <= t_c/%d = %g",
                         params->dt, params->t_contact, params->k_n,
                         DEM_MIN_STEPS_PER_CONTACT, t_max);
  return 0;
}

static void *
zalloc (size_t count, size_t size, int *failed)
{
  void *p = calloc (count ? count : 1, size);
  if (!p)
    *failed = 1;
  return p;
}

dem_engine *
dem_alloc (const couette_scene *scene, couette_status *status)
{
  dem_engine *sim;
  double r = scene->radius, m = scene->mass, q = scene->inertia_q;
  double reach;
  size_t n = scene->n;
  int failed = 0, rough = scene->model != SCENE_MODEL_SMOOTH;

  sim = couette_calloc (1, sizeof *sim, "dem", status);
  if (!sim)
    return NULL;
  if (dem_params_resolve (scene, &sim->params, status))
    goto fail;
  sim->n = n;
  sim->lx = scene->lx;
  sim->ly = scene->ly;
  sim->radius = r;
  sim->mass = m;
  sim->inertia = q * m * r * r;
  sim->walls = scene->periodic == SCENE_PERIODIC_X;
  sim->rough = rough;
  sim->backstop = sim->walls && scene->has_backstop;
  sim->want_virial = scene->pressure;
  sim->want_sequences = sim->walls && scene->wall_sequences;
  sim->dt = sim->params.dt;
  if (dem_law_make (&sim->pp, sim->params.k_n, 0.5 * m, m * q / (2 * (1 + q)),
                    &scene->gas, rough, "collisions", status))
    goto fail;
  if (sim->walls
      && dem_law_make (&sim->pw, sim->params.k_n, m, m * q / (1 + q),
                       &scene->wall, rough, "walls", status))
    goto fail;

  /* The skin trades list length against builds; a fifth of the radius
   * keeps about three list partners per disk in the paper's cell while a
   * build is needed only every few hundred steps there. */
  sim->skin = 0.2 * r;
  reach = 2 * r + sim->skin;
  sim->range2 = reach * reach;
  if (sim->lx < 2 * reach || (!sim->walls && sim->ly < 2 * reach))
    {
      couette_fail (status, COUETTE_EINVAL,
                    "box.Lx = %g, box.Ly = %g: the soft-sphere engine needs "
                    "periodic sides of at least 2 (2 r + skin) = %g",
                    sim->lx, sim->ly, 2 * reach);
      goto fail;
    }
  sim->ncx = (size_t) floor (sim->lx / reach);
  sim->ncy = (size_t) floor (sim->ly / reach);
  if (sim->ncy < 1)
    sim->ncy = 1;
  sim->cell_w = sim->lx / (double) sim->ncx;
  sim->cell_h = sim->ly / (double) sim->ncy;

  sim->x = zalloc (n, sizeof (double), &failed);
  sim->y = zalloc (n, sizeof (double), &failed);
  sim->vx = zalloc (n, sizeof (double), &failed);
  sim->vy = zalloc (n, sizeof (double), &failed);
  sim->ax = zalloc (n, sizeof (double), &failed);
  sim->ay = zalloc (n, sizeof (double), &failed);
  sim->vpx = zalloc (n, sizeof (double), &failed);
  sim->vpy = zalloc (n, sizeof (double), &failed);
  sim->x_ref = zalloc (n, sizeof (double), &failed);
  sim->y_ref = zalloc (n, sizeof (double), &failed);
  sim->frame_x = zalloc (n, sizeof (double), &failed);
  sim->frame_y = zalloc (n, sizeof (double), &failed);
  sim->frame_image_x = zalloc (n, sizeof (int32_t), &failed);
  sim->frame_image_y = zalloc (n, sizeof (int32_t), &failed);
  sim->image_x = zalloc (n, sizeof (int32_t), &failed);
  sim->image_y = zalloc (n, sizeof (int32_t), &failed);
  if (rough)
    {
      sim->omega = zalloc (n, sizeof (double), &failed);
      sim->alpha = zalloc (n, sizeof (double), &failed);
      sim->wp = zalloc (n, sizeof (double), &failed);
    }
  sim->cell_head = zalloc (sim->ncx * sim->ncy, sizeof (int32_t), &failed);
  sim->cell_next = zalloc (n, sizeof (int32_t), &failed);
  sim->carry_start = zalloc (n + 1, sizeof (int32_t), &failed);
  /* A disk has at most ((reach + r) / r)^2 list partners (area bound). */
  sim->cap_pairs = n * (size_t) ceil (0.5 * pow ((reach + r) / r, 2)) + 16;
  sim->pairs = zalloc (sim->cap_pairs, sizeof (dem_pair), &failed);
  sim->cap_carry = 2 * n + 16;
  sim->carry = zalloc (sim->cap_carry, sizeof (dem_pair), &failed);
  if (sim->walls)
    {
      size_t s, count = scene_wall_disks (scene);
      sim->wall_speed[0] = scene_wall_speed (scene, 0);
      sim->wall_speed[1] = scene_wall_speed (scene, 1);
      sim->wall_d = scene->wall_spacing;
      sim->wall_count = (int32_t) count;
      /* Wall disks within 2 r of a point along x. */
      sim->slots = (int32_t) floor (4 * r / sim->wall_d) + 2;
      sim->near_wall = zalloc (n, sizeof (int32_t), &failed);
      sim->slot_disk = zalloc (n * (size_t) sim->slots, sizeof (int32_t), &failed);
      sim->slot_xi = zalloc (n * (size_t) sim->slots, sizeof (double), &failed);
      sim->back_touch = zalloc (n, sizeof (int32_t), &failed);
      sim->last_wall = zalloc (n, sizeof (int32_t), &failed);
      sim->back_xi = zalloc (n, sizeof (double), &failed);
      if (!failed)
        {
          for (s = 0; s < n * (size_t) sim->slots; s++)
            sim->slot_disk[s] = DEM_NO_WALL_DISK;
          for (s = 0; s < n; s++)
            sim->last_wall[s] = DEM_NO_WALL_DISK;
        }
    }
  if (failed)
    {
      couette_fail (status, COUETTE_ENOMEM, "dem: no memory for %zu disks", n);
      goto fail;
    }
  sim->frame = (couette_frame) {
    .n = n, .lx = sim->lx, .ly = sim->ly, .x = sim->frame_x, .y = sim->frame_y,
    .vx = sim->vx, .vy = sim->vy, .omega = sim->rough ? sim->omega : NULL,
    .image_x = sim->frame_image_x, .image_y = sim->walls ? NULL : sim->frame_image_y,
    .mass = sim->mass, .inertia = sim->inertia, .radius = sim->radius };
  return sim;

fail:
  dem_free (sim);
  return NULL;
}

int
dem_set_state (dem_engine *sim, const double *x, const double *y,
               const double *vx, const double *vy, const double *omega,
               double t0, couette_status *status)
{
  size_t i, s;
  int rc;

  for (i = 0; i < sim->n; i++)
    if (!(x[i] >= 0 && x[i] < sim->lx && y[i] >= -0.5 * sim->ly
          && y[i] < 0.5 * sim->ly))
      return couette_fail (status, COUETTE_EINVAL,
                           "dem: disk %zu at (%g, %g) lies outside the box "
                           "[0, %g) x [-%g, %g)", i, x[i], y[i], sim->lx,
                           0.5 * sim->ly, 0.5 * sim->ly);
  memcpy (sim->x, x, sim->n * sizeof *x);
  memcpy (sim->y, y, sim->n * sizeof *y);
  memcpy (sim->vx, vx, sim->n * sizeof *vx);
  memcpy (sim->vy, vy, sim->n * sizeof *vy);
  memset (sim->image_x, 0, sim->n * sizeof *sim->image_x);
  memset (sim->image_y, 0, sim->n * sizeof *sim->image_y);
  if (sim->rough)
    {
      if (omega)
        memcpy (sim->omega, omega, sim->n * sizeof *omega);
      else
        memset (sim->omega, 0, sim->n * sizeof *sim->omega);
    }
  sim->t0 = t0;
  sim->steps = 0;
  sim->n_pairs = 0;
  if (sim->walls)
    {
      for (s = 0; s < sim->n * (size_t) sim->slots; s++)
        {
          sim->slot_disk[s] = DEM_NO_WALL_DISK;
          sim->slot_xi[s] = 0;
        }
      memset (sim->back_touch, 0, sim->n * sizeof *sim->back_touch);
      memset (sim->back_xi, 0, sim->n * sizeof *sim->back_xi);
      for (i = 0; i < sim->n; i++)
        sim->last_wall[i] = DEM_NO_WALL_DISK;
    }
  tally_reset (&sim->tally);
  if ((rc = dem_contacts_rebuild (sim)))
    return couette_fail (status, rc, "dem: no memory for the neighbour list");
  /* Forces at the start, for the first half kick.  Contacts open now are
   * counted as collisions, as they would be had they formed a step later. */
  memset (sim->ax, 0, sim->n * sizeof *sim->ax);
  memset (sim->ay, 0, sim->n * sizeof *sim->ay);
  memcpy (sim->vpx, sim->vx, sim->n * sizeof *sim->vx);
  memcpy (sim->vpy, sim->vy, sim->n * sizeof *sim->vy);
  if (sim->rough)
    {
      memset (sim->alpha, 0, sim->n * sizeof *sim->alpha);
      memcpy (sim->wp, sim->omega, sim->n * sizeof *sim->omega);
    }
  {
    /* No spring advance at the start: the mid-step slip is zero. */
    double save_dt = sim->dt;
    sim->dt = 0;
    dem_forces (sim);
    sim->dt = save_dt;
  }
  for (i = 0; i < sim->n; i++)
    {
      sim->ax[i] /= sim->mass;
      sim->ay[i] /= sim->mass;
      if (sim->rough)
        sim->alpha[i] /= sim->inertia;
    }
  sim->failed = 0;
  return 0;
}

double
dem_time (const dem_engine *sim)
{
  return sim->t0 + (double) sim->steps * sim->dt;
}

double
dem_dt (const dem_engine *sim)
{
  return sim->dt;
}

const dem_law *
dem_pair_law (const dem_engine *sim)
{
  return &sim->pp;
}

const dem_law *
dem_wall_law (const dem_engine *sim)
{
  return &sim->pw;
}

uint64_t
dem_rebuilds (const dem_engine *sim)
{
  return sim->rebuilds;
}

double
dem_kinetic_energy (const dem_engine *sim)
{
  double e = 0;
  size_t i;
  for (i = 0; i < sim->n; i++)
    {
      e += 0.5 * sim->mass * (sim->vx[i] * sim->vx[i] + sim->vy[i] * sim->vy[i]);
      if (sim->rough)
        e += 0.5 * sim->inertia * sim->omega[i] * sim->omega[i];
    }
  return e;
}

double
dem_stored_energy (const dem_engine *sim)
{
  double e = 0, r = sim->radius;
  size_t p, i;
  int32_t s;

  for (p = 0; p < sim->n_pairs; p++)
    {
      const dem_pair *pair = &sim->pairs[p];
      double dx = sim->x[pair->i] - sim->x[pair->j] + pair->sx;
      double dy = sim->y[pair->i] - sim->y[pair->j] + pair->sy;
      double overlap = 2 * r - sqrt (dx * dx + dy * dy);
      if (overlap > 0)
        e += dem_spring_energy (sim->pp.k_n, overlap);
      e += dem_spring_energy (sim->pp.k_t, pair->xi);
    }
  if (!sim->walls)
    return e;
  for (i = 0; i < sim->n; i++)
    {
      double t = dem_time (sim);
      int upper = sim->y[i] > 0;
      double cy = upper ? 0.5 * sim->ly : -0.5 * sim->ly;
      double phase = fmod (sim->wall_speed[upper] * t, sim->wall_d);
      long k, first;
      if (phase < 0)
        phase += sim->wall_d;
      first = (long) ceil ((sim->x[i] - 2 * r - phase) / sim->wall_d);
      for (k = first; phase + (double) k * sim->wall_d < sim->x[i] + 2 * r; k++)
        {
          double dx = sim->x[i] - (phase + (double) k * sim->wall_d);
          double dy = sim->y[i] - cy;
          double overlap = 2 * r - sqrt (dx * dx + dy * dy);
          if (overlap > 0)
            e += dem_spring_energy (sim->pw.k_n, overlap);
        }
      for (s = 0; s < sim->slots; s++)
        e += dem_spring_energy (sim->pw.k_t, sim->slot_xi[i * (size_t) sim->slots + s]);
      if (sim->backstop)
        {
          double overlap = r - (0.5 * sim->ly - fabs (sim->y[i]));
          if (overlap > 0)
            e += dem_spring_energy (sim->pw.k_n, overlap);
          e += dem_spring_energy (sim->pw.k_t, sim->back_xi[i]);
        }
    }
  return e;
}

void
dem_wrap_copies (dem_engine *sim)
{
  size_t i;
  /* Positions are wrapped only at list builds, so a disk may be up to
   * skin/2 outside the box; wrap the copies and count the image. */
  for (i = 0; i < sim->n; i++)
    {
      double x = sim->x[i], y = sim->y[i];
      int32_t ix = sim->image_x[i], iy = sim->image_y[i];
      if (x < 0)
        x += sim->lx, ix--;
      else if (x >= sim->lx)
        x -= sim->lx, ix++;
      if (!sim->walls)
        {
          if (y < -0.5 * sim->ly)
            y += sim->ly, iy--;
          else if (y >= 0.5 * sim->ly)
            y -= sim->ly, iy++;
        }
      sim->frame_x[i] = x;
      sim->frame_y[i] = y;
      sim->frame_image_x[i] = ix;
      sim->frame_image_y[i] = iy;
    }
}

void
dem_frame (dem_engine *sim, couette_frame *frame)
{
  dem_wrap_copies (sim);
  sim->frame.t = dem_time (sim);
  *frame = sim->frame;
}

couette_tally *
dem_tally (dem_engine *sim)
{
  return &sim->tally;
}

void
dem_free (dem_engine *sim)
{
  if (!sim)
    return;
  free (sim->x);
  free (sim->y);
  free (sim->vx);
  free (sim->vy);
  free (sim->omega);
  free (sim->ax);
  free (sim->ay);
  free (sim->alpha);
  free (sim->vpx);
  free (sim->vpy);
  free (sim->wp);
  free (sim->x_ref);
  free (sim->y_ref);
  free (sim->image_x);
  free (sim->image_y);
  free (sim->pairs);
  free (sim->cell_head);
  free (sim->cell_next);
  free (sim->carry_start);
  free (sim->carry);
  free (sim->near_wall);
  free (sim->slot_disk);
  free (sim->slot_xi);
  free (sim->back_touch);
  free (sim->last_wall);
  free (sim->back_xi);
  free (sim->frame_x);
  free (sim->frame_y);
  free (sim->frame_image_x);
  free (sim->frame_image_y);
  free (sim);
}
