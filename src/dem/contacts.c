/* couette dem: the Verlet list and the contact histories it carries.
 *
 * The list holds every pair closer than 2 r + skin at its build; it stays
 * valid until some disk has moved skin/2 from where it was then.  A
 * build wraps the positions into the box (so the image shifts stored with
 * the pairs stay fixed between builds) and copies the tangential springs
 * of touching pairs into the new list. */
#include <config.h>
#include "dem/state.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

/* Copy touching pairs into SIM->carry, grouped by their first disk. */
static int
collect_touching (dem_engine *sim)
{
  size_t p, i, touching = 0;
  int32_t *start = sim->carry_start;

  memset (start, 0, (sim->n + 1) * sizeof *start);
  for (p = 0; p < sim->n_pairs; p++)
    if (sim->pairs[p].touching)
      {
        start[sim->pairs[p].i + 1]++;
        touching++;
      }
  if (touching > sim->cap_carry)
    {
      dem_pair *grown = realloc (sim->carry, 2 * touching * sizeof *grown);
      if (!grown)
        return COUETTE_ENOMEM;
      sim->carry = grown;
      sim->cap_carry = 2 * touching;
    }
  for (i = 0; i < sim->n; i++)
    start[i + 1] += start[i];
  /* Fill, using start[i] as a cursor, then shift the offsets back. */
  for (p = 0; p < sim->n_pairs; p++)
    if (sim->pairs[p].touching)
      sim->carry[start[sim->pairs[p].i]++] = sim->pairs[p];
  for (i = sim->n; i > 0; i--)
    start[i] = start[i - 1];
  start[0] = 0;
  return 0;
}

static void
wrap_positions (dem_engine *sim)
{
  size_t i;
  for (i = 0; i < sim->n; i++)
    {
      double fx = floor (sim->x[i] / sim->lx);
      if (fx != 0)
        {
          sim->x[i] -= fx * sim->lx;
          if (sim->x[i] >= sim->lx)   /* -tiny wrapped to exactly lx */
            sim->x[i] -= sim->lx;
          sim->image_x[i] += (int32_t) fx;
        }
      if (!sim->walls)
        {
          double fy = floor (sim->y[i] / sim->ly + 0.5);
          if (fy != 0)
            {
              sim->y[i] -= fy * sim->ly;
              if (sim->y[i] >= 0.5 * sim->ly)
                sim->y[i] -= sim->ly;
              sim->image_y[i] += (int32_t) fy;
            }
        }
      sim->x_ref[i] = sim->x[i];
      sim->y_ref[i] = sim->y[i];
    }
}

static int
add_pair (dem_engine *sim, int32_t i, int32_t j)
{
  double dx, dy, sx = 0, sy = 0;
  dem_pair *pair;
  int32_t c;

  if (i > j)
    {
      int32_t swap = i;
      i = j;
      j = swap;
    }
  dx = sim->x[i] - sim->x[j];
  dy = sim->y[i] - sim->y[j];
  sx = -sim->lx * rint (dx / sim->lx);
  if (!sim->walls)
    sy = -sim->ly * rint (dy / sim->ly);
  dx += sx;
  dy += sy;
  if (dx * dx + dy * dy >= sim->range2)
    return 0;
  if (sim->n_pairs == sim->cap_pairs)
    {
      dem_pair *grown = realloc (sim->pairs, 2 * sim->cap_pairs * sizeof *grown);
      if (!grown)
        return COUETTE_ENOMEM;
      sim->pairs = grown;
      sim->cap_pairs *= 2;
    }
  pair = &sim->pairs[sim->n_pairs++];
  pair->i = i;
  pair->j = j;
  pair->sx = sx;
  pair->sy = sy;
  pair->touching = 0;
  pair->xi = 0;
  for (c = sim->carry_start[i]; c < sim->carry_start[i + 1]; c++)
    if (sim->carry[c].j == j)
      {
        pair->touching = 1;
        pair->xi = sim->carry[c].xi;
        break;
      }
  return 0;
}

static int
pair_by_cells (dem_engine *sim)
{
  /* Half the neighbourhood: the cell itself and four of its eight
   * neighbours, so each pair of cells is visited once. */
  static const int offset[4][2] = { { 1, 0 }, { -1, 1 }, { 0, 1 }, { 1, 1 } };
  long ncx = (long) sim->ncx, ncy = (long) sim->ncy, cx, cy;
  int k, rc;

  for (cy = 0; cy < ncy; cy++)
    for (cx = 0; cx < ncx; cx++)
      {
        int32_t i, j;
        int32_t head = sim->cell_head[cy * ncx + cx];
        for (i = head; i >= 0; i = sim->cell_next[i])
          for (j = sim->cell_next[i]; j >= 0; j = sim->cell_next[j])
            if ((rc = add_pair (sim, i, j)))
              return rc;
        for (k = 0; k < 4; k++)
          {
            long ox = (cx + offset[k][0] + ncx) % ncx;
            long oy = cy + offset[k][1];
            if (oy >= ncy)
              {
                if (sim->walls)
                  continue;
                oy -= ncy;
              }
            for (i = head; i >= 0; i = sim->cell_next[i])
              for (j = sim->cell_head[oy * ncx + ox]; j >= 0; j = sim->cell_next[j])
                if ((rc = add_pair (sim, i, j)))
                  return rc;
          }
      }
  return 0;
}

static int
pair_all (dem_engine *sim)
{
  int32_t i, j, n = (int32_t) sim->n;
  int rc;
  for (i = 0; i < n; i++)
    for (j = i + 1; j < n; j++)
      if ((rc = add_pair (sim, i, j)))
        return rc;
  return 0;
}

/* Disks close enough to a wall line to touch a wall disk or the backstop
 * before the next build; the others lose any wall contact they had. */
static void
find_near_wall (dem_engine *sim)
{
  double reach = 2 * sim->radius + sim->skin;
  size_t i;
  int32_t s;

  sim->n_near = 0;
  for (i = 0; i < sim->n; i++)
    {
      if (0.5 * sim->ly - fabs (sim->y[i]) < reach)
        {
          sim->near_wall[sim->n_near++] = (int32_t) i;
          continue;
        }
      for (s = 0; s < sim->slots; s++)
        {
          size_t at = i * (size_t) sim->slots + (size_t) s;
          if (sim->slot_disk[at] != DEM_NO_WALL_DISK)
            {
              sim->tally.dissipated += dem_spring_energy (sim->pw.k_t, sim->slot_xi[at]);
              sim->slot_disk[at] = DEM_NO_WALL_DISK;
              sim->slot_xi[at] = 0;
            }
        }
      if (sim->back_touch[i])
        {
          sim->tally.dissipated += dem_spring_energy (sim->pw.k_t, sim->back_xi[i]);
          sim->back_touch[i] = 0;
          sim->back_xi[i] = 0;
        }
    }
}

int
dem_contacts_rebuild (dem_engine *sim)
{
  int rc;

  if ((rc = collect_touching (sim)))
    return rc;
  wrap_positions (sim);
  sim->n_pairs = 0;
  rc = dem_cells_bin (sim) ? pair_by_cells (sim) : pair_all (sim);
  if (rc)
    return rc;
  if (sim->walls)
    find_near_wall (sim);
  sim->rebuilds++;
  sim->need_rebuild = 0;
  return 0;
}
