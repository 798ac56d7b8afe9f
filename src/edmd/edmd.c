/* edmd: the event loop. */
#include <math.h>
#include <stdlib.h>
#include <string.h>
#include "edmd/edmd.h"
#include "edmd/predict.h"

/* Overlaps deeper than this (squared contact distance, relative) are not
 * round-off of the contact computation itself (~1e-16) and are counted
 * in tally.overlaps_fixed when an approaching pair is resolved. */
#define OVERLAP_COUNTED 1e-10

/* ---- prediction ---------------------------------------------------- */

/* The best event found so far in a prediction. */
typedef struct
{
  double t;
  int32_t partner;
  uint32_t aux;
} best_event;

/* What to add to a displacement D along a periodic side of length L,
 * |D| < L, to make it the nearest image's: -L, 0 or L. */
static inline double
image_shift (double d, double l)
{
  return d > 0.5 * l ? -l : d < -0.5 * l ? l : 0;
}

/* Time from T until disk J collides with a disk at (-OX, -OY) moving with
 * (VXI, VYI) at time T. */
static inline double
pair_time (const edmd_motion *j, double t, double ox, double oy, double vxi,
           double vyi, double sigma2)
{
  double dtj = t - j->t;
  double dvx = j->vx - vxi, dvy = j->vy - vyi;
  double dx = j->x + j->vx * dtj + ox;
  double dy = j->y + j->vy * dtj + oy;
  return edmd_predict_pair (dx, dy, dvx, dvy, sigma2);
}

/* Test disk I (at the present, with velocity VXI, VYI) against the disks
 * of one cell list starting at J; (OX, OY) is the shift that turns their
 * positions into displacements from I. */
static inline __attribute__ ((always_inline)) void
scan_list (const edmd_engine *sim, size_t i, int32_t j, double ox, double oy,
           double vxi, double vyi, best_event *best)
{
  const edmd_motion *m = sim->s.m;
  const double t = sim->t, sigma2 = sim->sigma2;
  for (; j >= 0; j = m[j].next)
    {
      if ((size_t) j == i)
        continue;
      double tj = pair_time (&m[j], t, ox, oy, vxi, vyi, sigma2);
      if (tj < best->t)
        {
          best->t = tj;
          best->partner = j;
          best->aux = m[j].stamp;
        }
    }
}

/* The same for cell (CX, CY) given by its indices, which may lie one cell
 * beyond the grid in a periodic direction (its disks are then shifted by
 * one box length). */
static inline __attribute__ ((always_inline)) void
scan_cell (const edmd_engine *sim, size_t i, int cx, int cy, double xi,
           double yi, double vxi, double vyi, best_event *best)
{
  const edmd_cells *c = &sim->cells;
  double ox = -xi, oy = -yi;
  if (cy < 0 || cy >= c->ncy)
    {
      if (!c->periodic_y)
        return;
      oy += cy < 0 ? -c->ly : c->ly;
      cy += cy < 0 ? c->ncy : -c->ncy;
    }
  if (cx < 0)
    {
      cx += c->ncx;
      ox -= c->lx;
    }
  else if (cx >= c->ncx)
    {
      cx -= c->ncx;
      ox += c->lx;
    }
  scan_list (sim, i, c->head[edmd_cells_slot (c, cx, cy)], ox, oy, vxi, vyi,
             best);
}

/* Wall disks within the search horizon (at most T_CROSS ahead), and the
 * backstop, for a disk in the first or last row. */
static void
scan_walls (const edmd_engine *sim, int cy, double t_cross, double xi, double yi,
            double vxi, double vyi, best_event *best)
{
  const edmd_walls *wl = &sim->walls;
  for (int w = 0; w < 2; w++)
    {
      if ((w == 0 && cy != 0) || (w == 1 && cy != sim->cells.ncy - 1))
        continue;
      double rel = fabs (vxi - wl->u[w]);
      double h = t_cross;
      int horizon = 0;
      if (rel * h > wl->reach)
        {
          h = wl->reach / rel;
          horizon = 1;
        }
      int k;
      double tw = edmd_walls_predict (wl, w, sim->t, xi, yi, vxi, vyi, h,
                                      sim->sigma2, &k);
      if (tw < best->t)
        {
          best->t = tw;
          best->partner = EDMD_EV_WALL_DISK;
          best->aux = (uint32_t) (w * (int) wl->disks + k);
        }
      else if (horizon && h < best->t)
        {
          best->t = h;
          best->partner = EDMD_EV_HORIZON;
          best->aux = 0;
        }
      if (wl->backstop)
        {
          double vy_out = w ? vyi : -vyi;
          if (vy_out > 0)
            {
              double gap = w ? wl->backstop_y[1] - yi : yi - wl->backstop_y[0];
              double tb = gap > 0 ? gap / vy_out : 0;
              if (tb < best->t)
                {
                  best->t = tb;
                  best->partner = EDMD_EV_BACKSTOP;
                  best->aux = (uint32_t) w;
                }
            }
        }
    }
}

/* The event of disk I is the earlier of its best collision (kept as the
 * disk's candidate, so that a crossing need not search the cells it knew)
 * and its next cell crossing.  Returns the event's time. */
static inline double
settle (edmd_engine *sim, size_t i, const best_event *cand, double t_cross, int dir)
{
  edmd_motion *m = &sim->s.m[i];
  m->best.partner = cand->partner;
  m->best.aux = cand->aux;
  if (t_cross <= cand->t)
    {
      m->cross = (int8_t) dir;
      return sim->t + t_cross;
    }
  m->cross = EDMD_NO_CROSS;
  return sim->t + cand->t;
}

/* Predict disk I's next event from the present, searching all nine cells
 * around it.  I must stand at the present.  Returns the event's time. */
static double
predict_full (edmd_engine *sim, size_t i)
{
  const edmd_state *s = &sim->s;
  const edmd_cells *c = &sim->cells;
  const double xi = s->m[i].x, yi = s->m[i].y, vxi = s->m[i].vx, vyi = s->m[i].vy;
  const int cx = s->m[i].cx, cy = s->m[i].cy;
  int dir;
  double t_cross = edmd_cells_crossing (c, cx, cy, xi, yi, vxi, vyi, &dir);
  best_event best = { INFINITY, EDMD_EV_NONE, 0 };
  if (cx > 0 && cx < c->ncx - 1 && cy > 0 && cy < c->ncy - 1)
    {
      /* inside the grid: no images */
      const uint32_t *col = &c->slot_x[cx - 1], *row = &c->slot_y[cy - 1];
      for (int r = 0; r < 3; r++)
        for (int k = 0; k < 3; k++)
          scan_list (sim, i, c->head[(size_t) row[r] + col[k]], -xi, -yi, vxi, vyi,
                     &best);
    }
  else
    for (int dcy = -1; dcy <= 1; dcy++)
      for (int dcx = -1; dcx <= 1; dcx++)
        scan_cell (sim, i, cx + dcx, cy + dcy, xi, yi, vxi, vyi, &best);
  if (sim->walls.present && (cy == 0 || cy == c->ncy - 1))
    scan_walls (sim, cy, t_cross, xi, yi, vxi, vyi, &best);
  return settle (sim, i, &best, t_cross, dir);
}

static inline void
predict (edmd_engine *sim, size_t i)
{
  edmd_queue_set (&sim->q, i, predict_full (sim, i));
}

/* After disk I crossed into a new cell in direction DIR: its candidate
 * still holds the best collision with the disks it knew, if that partner
 * has not changed course since, and every disk of those cells that did
 * change course has predicted against I itself.  So only the three cells
 * that have just come into reach are searched (and the walls, whose
 * search horizon was the crossing).  The candidate's time is computed
 * again from the partner's record, which the stamp check reads anyway:
 * cheaper than a second cache line per disk to keep it. */
static void
predict_after_cross (edmd_engine *sim, size_t i, int dir)
{
  const edmd_state *s = &sim->s;
  const edmd_cells *c = &sim->cells;
  const edmd_event cand = s->m[i].best;
  int32_t p = cand.partner;
  int valid = p == EDMD_EV_NONE || (p >= 0 && s->m[p].stamp == cand.aux);
  if (!valid || c->narrow)
    {
      predict (sim, i);
      return;
    }
  const double xi = s->m[i].x, yi = s->m[i].y, vxi = s->m[i].vx, vyi = s->m[i].vy;
  const int cx = s->m[i].cx, cy = s->m[i].cy;
  int next_dir;
  double t_cross = edmd_cells_crossing (c, cx, cy, xi, yi, vxi, vyi, &next_dir);
  best_event best = { INFINITY, p, cand.aux };
  if (p >= 0)
    {
      /* the partner's nearest image: it lies in the cells around I, and
       * both lie within one box length of each other */
      double dtp = sim->t - s->m[p].t, ox = -xi, oy = -yi;
      double dx = s->m[p].x + s->m[p].vx * dtp - xi;
      double dy = s->m[p].y + s->m[p].vy * dtp - yi;
      ox += image_shift (dx, sim->lx);
      if (c->periodic_y)
        oy += image_shift (dy, sim->ly);
      best.t = pair_time (&s->m[p], sim->t, ox, oy, vxi, vyi, sim->sigma2);
    }
  switch (dir)
    {
    case EDMD_CROSS_RIGHT:
      for (int d = -1; d <= 1; d++)
        scan_cell (sim, i, cx + 1, cy + d, xi, yi, vxi, vyi, &best);
      break;
    case EDMD_CROSS_LEFT:
      for (int d = -1; d <= 1; d++)
        scan_cell (sim, i, cx - 1, cy + d, xi, yi, vxi, vyi, &best);
      break;
    case EDMD_CROSS_UP:
      for (int d = -1; d <= 1; d++)
        scan_cell (sim, i, cx + d, cy + 1, xi, yi, vxi, vyi, &best);
      break;
    default:
      for (int d = -1; d <= 1; d++)
        scan_cell (sim, i, cx + d, cy - 1, xi, yi, vxi, vyi, &best);
      break;
    }
  if (sim->walls.present && (cy == 0 || cy == c->ncy - 1))
    scan_walls (sim, cy, t_cross, xi, yi, vxi, vyi, &best);
  edmd_queue_set (&sim->q, i, settle (sim, i, &best, t_cross, next_dir));
}

/* ---- collisions ---------------------------------------------------- */

static int
collapse (edmd_engine *sim, size_t i, double interval, const char *what,
          couette_status *status)
{
  edmd_state *s = &sim->s;
  return couette_fail (status, COUETTE_ECOLLAPSE,
                       "inelastic collapse at t = %.17g: disk %d at "
                       "(%.6g, %.6g) collided again (%s) after %.3g: %d "
                       "intervals in a row below collisions.collapse_dt = %.3g",
                       edmd_time (sim), (int) s->id[i], s->m[i].x, s->m[i].y,
                       what, interval, EDMD_COLLAPSE_RUN, sim->collapse_dt);
}

/* Interval since disk I's last collision. */
static inline double
since_last (const edmd_engine *sim, size_t i)
{
  return sim->t - sim->s.h[i].last_collision;
}

/* Book disk I's collision after an interval DT since its last one.
 * Inelastic collapse shows as a run of ever shorter intervals; a single
 * short one is also what a simultaneous collision in a symmetric or
 * touching arrangement gives, so only EDMD_COLLAPSE_RUN short intervals
 * in a row count.  Returns 1 at collapse. */
static inline int
book_interval (edmd_engine *sim, size_t i, double dt)
{
  edmd_history *h = &sim->s.h[i];
  int32_t *run = &h->short_intervals;
  h->last_collision = sim->t;
  if (dt >= sim->collapse_dt)
    {
      *run = 0;
      return 0;
    }
  return ++*run >= EDMD_COLLAPSE_RUN;
}

static int
collide_pair (edmd_engine *sim, size_t i, size_t j, couette_status *status)
{
  edmd_state *s = &sim->s;
  const double t = sim->t;
  edmd_state_move (s, i, t);
  edmd_state_move (s, j, t);
  double dx = s->m[j].x - s->m[i].x, dy = s->m[j].y - s->m[i].y;
  dx += image_shift (dx, sim->lx);
  if (sim->cells.periodic_y)
    dy += image_shift (dy, sim->ly);
  double d2 = dx * dx + dy * dy;
  if (d2 < sim->sigma2 * (1 - OVERLAP_COUNTED))
    sim->tally.overlaps_fixed++;
  double inv = 1 / sqrt (d2);
  double nx = dx * inv, ny = dy * inv;
  double di = INFINITY, dj = INFINITY;
  if (sim->history)
    {
      di = since_last (sim, i);
      dj = since_last (sim, j);
    }
  const edmd_contact *c = &sim->gas;
  if (sim->tc > 0 && (di < sim->tc || dj < sim->tc))
    {
      c = &sim->gas_elastic;
      sim->tally.tc_elastic++;
    }
  double vxi = s->m[i].vx, vyi = s->m[i].vy;
  edmd_impulse imp;
  if (sim->rough && c != &sim->gas_elastic)
    edmd_collide_rough (c, nx, ny, &s->m[i].vx, &s->m[i].vy, &s->w[i],
                        &s->m[j].vx, &s->m[j].vy, &s->w[j], &imp);
  else
    edmd_collide_smooth (c, nx, ny, &s->m[i].vx, &s->m[i].vy, &s->m[j].vx,
                         &s->m[j].vy, &imp);
  couette_tally *ty = &sim->tally;
  ty->collisions++;
  ty->dissipated += sim->mass * imp.loss;
  if (sim->count_virial)
    {
      double jx = sim->mass * (s->m[i].vx - vxi), jy = sim->mass * (s->m[i].vy - vyi);
      ty->virial[0] += -dx * jx;
      ty->virial[1] += -dx * jy;
      ty->virial[2] += -dy * jx;
      ty->virial[3] += -dy * jy;
    }
  if (sim->transfer.transfer)
    sim->transfer.transfer (sim->transfer.ctx, s->m[i].y + dy, s->m[i].y,
                            sim->mass * (s->m[i].vx - vxi),
                            sim->mass * (s->m[i].vy - vyi));
  s->m[i].stamp++;
  s->m[j].stamp++;
  predict (sim, i);
  predict (sim, j);
  if (!sim->history)
    return 0;
  s->h[i].last_wall_disk = -1;
  s->h[j].last_wall_disk = -1;
  if (book_interval (sim, i, di))
    return collapse (sim, i, di, "with a disk", status);
  if (book_interval (sim, j, dj))
    return collapse (sim, j, dj, "with a disk", status);
  return 0;
}

/* Disk I against an immovable obstacle of wall W with unit normal (nx, ny)
 * from the disk to the obstacle; CODE names the wall disk for the sequence
 * counts (-1: the backstop). */
static int
collide_obstacle (edmd_engine *sim, size_t i, int w, double nx, double ny,
                  int32_t code, couette_status *status)
{
  edmd_state *s = &sim->s;
  double di = sim->history ? since_last (sim, i) : INFINITY;
  const edmd_contact *c = &sim->wall;
  if (sim->tc > 0 && di < sim->tc)
    {
      c = &sim->wall_elastic;
      sim->tally.tc_elastic++;
    }
  double u = sim->walls.u[w];
  double vxi = s->m[i].vx, vyi = s->m[i].vy;
  edmd_impulse imp;
  edmd_collide_wall (c, nx, ny, u, 0, &s->m[i].vx, &s->m[i].vy,
                     (sim->rough && c != &sim->wall_elastic) ? &s->w[i] : NULL,
                     &imp);
  couette_tally *ty = &sim->tally;
  double jx = sim->mass * (s->m[i].vx - vxi), jy = sim->mass * (s->m[i].vy - vyi);
  if (code >= 0)
    {
      ty->wall_collisions[w]++;
      if (sim->count_sequences)
        {
          int32_t last = s->h[i].last_wall_disk;
          if (last >= 0 && last != code
              && last / (int32_t) sim->walls.disks == w)
            ty->wall_sequences[w]++;
        }
    }
  else
    ty->backstop_collisions[w]++;
  ty->dissipated += sim->mass * imp.loss;
  /* The wall's work is its impulse times its velocity (the wall disk has
   * no spin and a constant velocity). */
  ty->wall_work[w] += jx * u;
  ty->wall_impulse[w][0] += jx;
  ty->wall_impulse[w][1] += jy;
  if (sim->transfer.transfer)
    sim->transfer.transfer (sim->transfer.ctx, sim->walls.y[w], s->m[i].y, jx, jy);
  s->m[i].stamp++;
  predict (sim, i);
  if (!sim->history)
    return 0;
  s->h[i].last_wall_disk = code;
  if (book_interval (sim, i, di))
    return collapse (sim, i, di, code >= 0 ? "with a wall disk" : "with the backstop",
                     status);
  return 0;
}

static int
collide_wall_disk (edmd_engine *sim, size_t i, uint32_t aux, couette_status *status)
{
  edmd_state *s = &sim->s;
  int w = (int) (aux / sim->walls.disks), k = (int) (aux % sim->walls.disks);
  edmd_state_move (s, i, sim->t);
  double xk, yk;
  edmd_walls_disk (&sim->walls, w, k, sim->t, s->m[i].x, &xk, &yk);
  double dx = xk - s->m[i].x, dy = yk - s->m[i].y;
  double d2 = dx * dx + dy * dy;
  if (d2 < sim->sigma2 * (1 - OVERLAP_COUNTED))
    sim->tally.overlaps_fixed++;
  double inv = 1 / sqrt (d2);
  return collide_obstacle (sim, i, w, dx * inv, dy * inv, (int32_t) aux, status);
}

static int
collide_backstop (edmd_engine *sim, size_t i, int w, couette_status *status)
{
  edmd_state_move (&sim->s, i, sim->t);
  return collide_obstacle (sim, i, w, 0, w ? 1 : -1, -1, status);
}

/* ---- cell crossings ------------------------------------------------ */

static void
cross (edmd_engine *sim, size_t i, int dir)
{
  edmd_state *s = &sim->s;
  edmd_cells *c = &sim->cells;
  edmd_state_move (s, i, sim->t);
  int cx = s->m[i].cx, cy = s->m[i].cy;
  switch (dir)
    {
    case EDMD_CROSS_RIGHT:
      if (++cx == c->ncx)
        {
          cx = 0;
          s->m[i].x -= c->lx;
          s->image_x[i]++;
        }
      break;
    case EDMD_CROSS_LEFT:
      if (--cx < 0)
        {
          cx = c->ncx - 1;
          s->m[i].x += c->lx;
          s->image_x[i]--;
        }
      break;
    case EDMD_CROSS_UP:
      if (++cy == c->ncy)
        {
          cy = 0;
          s->m[i].y -= c->ly;
          s->image_y[i]++;
        }
      break;
    default:
      if (--cy < 0)
        {
          cy = c->ncy - 1;
          s->m[i].y += c->ly;
          s->image_y[i]--;
        }
      break;
    }
  edmd_cells_remove (c, s->m, (int32_t) i);
  edmd_cells_insert (c, s->m, (int32_t) i, cx, cy);
  predict_after_cross (sim, i, dir);
}

/* ---- rebuilding ---------------------------------------------------- */

void
edmd_sync (edmd_engine *sim)
{
  for (size_t i = 0; i < sim->s.n; i++)
    edmd_state_move (&sim->s, i, sim->t);
}

/* Put disks into the cells of their positions, in memory order. */
static void
fill_cells (edmd_engine *sim)
{
  edmd_cells *c = &sim->cells;
  edmd_cells_clear (c);
  for (size_t i = sim->s.n; i-- > 0;)
    {
      int32_t cx, cy;
      edmd_cells_locate (c, sim->s.m[i].x, sim->s.m[i].y, &cx, &cy);
      edmd_cells_insert (c, sim->s.m, (int32_t) i, cx, cy);
    }
}

/* The disks in cell order, read off the cell lists; NULL when out of
 * memory (sorting only speeds things up, so it is then skipped). */
static size_t *
cell_order (const edmd_engine *sim)
{
  size_t n = sim->s.n, k = 0;
  size_t slots = sim->cells.slots;
  size_t *order = malloc ((n ? n : 1) * sizeof (size_t));
  if (!order)
    return NULL;
  for (size_t slot = 0; slot < slots; slot++)
    for (int32_t j = sim->cells.head[slot]; j >= 0; j = sim->s.m[j].next)
      order[k++] = (size_t) j;
  if (k != n)
    {
      free (order);
      return NULL;
    }
  return order;
}

static void
sort_by_cell (edmd_engine *sim)
{
  size_t *order = cell_order (sim);
  if (order)
    edmd_state_permute (&sim->s, order);
  free (order);
}

/* Renumber the disks in cell order between two events, leaving their
 * motion and their pending events as they are: every array indexed by
 * disk is permuted, partners are renamed, the cell lists and the calendar
 * are rebuilt from the permuted cells and times.  Much cheaper than a
 * rebuild, which predicts every event anew. */
static void
resort (edmd_engine *sim)
{
  size_t n = sim->s.n;
  edmd_cells *c = &sim->cells;
  sim->next_sort = sim->events_total + (uint64_t) EDMD_SORT_EVENTS * (n + 1);
  size_t *order = cell_order (sim);
  size_t *rename = malloc ((n ? n : 1) * sizeof (size_t));
  void *scratch = malloc ((n ? n : 1) * sizeof (double));
  if (!order || !rename || !scratch || edmd_state_permute (&sim->s, order))
    {
      free (order);
      free (rename);
      free (scratch);
      return;
    }
  for (size_t k = 0; k < n; k++)
    rename[order[k]] = k;
  edmd_permute (sim->q.time, sizeof (double), order, n, scratch);
  for (size_t k = 0; k < n; k++)
    {
      edmd_event *best = &sim->s.m[k].best;
      if (best->partner >= 0)
        best->partner = (int32_t) rename[best->partner];
    }
  edmd_cells_clear (c);
  for (size_t i = n; i-- > 0;)
    edmd_cells_insert (c, sim->s.m, (int32_t) i, sim->s.m[i].cx,
                       sim->s.m[i].cy);
  edmd_queue_build (&sim->q);
  free (order);
  free (rename);
  free (scratch);
}

/* Wrap disk I into 0 <= x < Lx (and -Ly/2 <= y < Ly/2 in a periodic box),
 * counting images.  Exact comparisons make it idempotent, so a state
 * saved after wrapping is wrapped again to itself. */
static void
wrap (edmd_engine *sim, size_t i)
{
  edmd_state *s = &sim->s;
  while (s->m[i].x >= sim->lx)
    {
      s->m[i].x -= sim->lx;
      s->image_x[i]++;
    }
  while (s->m[i].x < 0)
    {
      s->m[i].x += sim->lx;
      s->image_x[i]--;
    }
  if (!sim->cells.periodic_y)
    return;
  while (s->m[i].y >= 0.5 * sim->ly)
    {
      s->m[i].y -= sim->ly;
      s->image_y[i]++;
    }
  while (s->m[i].y < -0.5 * sim->ly)
    {
      s->m[i].y += sim->ly;
      s->image_y[i]--;
    }
}

/* Put the disks in the scene's numbering, so that what follows depends
 * on the state alone and not on the order a run happened to hold. */
static void
canonical_order (edmd_engine *sim)
{
  size_t n = sim->s.n;
  size_t *order = malloc ((n ? n : 1) * sizeof (size_t));
  if (!order)
    return;
  for (size_t i = 0; i < n; i++)
    order[sim->s.id[i]] = i;
  edmd_state_permute (&sim->s, order);
  free (order);
}

void
edmd_rebuild (edmd_engine *sim)
{
  edmd_state *s = &sim->s;
  double now = sim->t;
  edmd_sync (sim);
  for (size_t i = 0; i < s->n; i++)
    {
      wrap (sim, i);
      s->m[i].t = 0;
      s->h[i].last_collision -= now;
    }
  sim->origin = sim->clock;
  sim->t = 0;
  edmd_walls_rebase (&sim->walls, now);
  canonical_order (sim);
  fill_cells (sim);
  sort_by_cell (sim);
  fill_cells (sim);
  for (size_t i = 0; i < s->n; i++)
    sim->q.time[i] = predict_full (sim, i);
  edmd_queue_build (&sim->q);
  /* the next multiple of rebase_every after now: k rebase_every / rebase_every
   * may round below k (3 * 0.7 / 0.7 = 2.9999999999999996), and the next
   * rebase would then be this one again */
  double k = floor (sim->origin / sim->rebase_every) + 1;
  while (k * sim->rebase_every <= sim->origin)
    k++;
  sim->next_rebase = k * sim->rebase_every;
  sim->next_sort = sim->events_total + (uint64_t) EDMD_SORT_EVENTS * (s->n + 1);
}

/* ---- prefetching --------------------------------------------------- */

/* With N = 1e5 the disks no longer fit in the caches, and consecutive
 * events lie far apart, so the records an event touches are mostly cache
 * misses.  While disk I's event is handled, the record and the calendar
 * block of the disk whose event most likely comes next are fetched, so
 * that the next turn finds them at hand.  Only a hint -- it changes no
 * result.  Measured at N = 1e5, phi = 0.3: 10-15% more collisions per
 * second than without.  With fewer than EDMD_PREFETCH_MIN disks the
 * records fit in a 1 MiB second-level cache, and the prefetch would only
 * cost time (3% at N = 1e4, 5% on the paper's cell).
 *
 * The helpers are forced inline: GCC 12 takes a function whose only
 * effects are prefetches for one without effects, and drops the call. */
#define PREFETCH_INLINE __attribute__ ((always_inline))

static inline PREFETCH_INLINE void
prefetch_ahead (const edmd_engine *sim)
{
  int32_t r = edmd_queue_runner_up (&sim->q);
  if ((size_t) r >= sim->s.n)
    return;
  const double *block = &sim->q.time[r & ~(EDMD_QUEUE_BLOCK - 1)];
  __builtin_prefetch (&sim->s.m[r]);
  __builtin_prefetch (block);
  __builtin_prefetch (block + EDMD_QUEUE_BLOCK / 2);
}

/* ---- the loop ------------------------------------------------------ */

int
edmd_advance (edmd_engine *sim, double t_end, couette_status *status)
{
  edmd_queue *q = &sim->q;
  if (t_end <= sim->clock)
    return 0;
  for (;;)
    {
      double end = t_end - sim->origin;
      double rebase_at = sim->next_rebase - sim->origin;
      if (sim->events_total >= sim->next_sort)
        resort (sim);
      size_t i = edmd_queue_next (q);
      double te = edmd_queue_next_time (q);
      if (te > end || te > rebase_at)
        {
          if (t_end <= sim->next_rebase)
            {
              if (end > sim->t)
                sim->t = end;
              sim->clock = t_end;
              return 0;
            }
          sim->t = rebase_at;
          sim->clock = sim->next_rebase;
          edmd_rebuild (sim);
          continue;
        }
      sim->t = te;
      sim->clock = sim->origin + te;
      if (sim->prefetch)
        prefetch_ahead (sim);
      sim->tally.events++;
      sim->events_total++;
      const edmd_motion *m = &sim->s.m[i];
      edmd_event ev = m->best;
      int rc = 0;
      if (m->cross != EDMD_NO_CROSS)
        cross (sim, i, m->cross);
      else if (ev.partner >= 0)
        {
          if (sim->s.m[ev.partner].stamp == ev.aux)
            rc = collide_pair (sim, i, (size_t) ev.partner, status);
          else
            {
              edmd_state_move (&sim->s, i, te);
              predict (sim, i);
            }
        }
      else
        switch (ev.partner)
          {
          case EDMD_EV_WALL_DISK:
            rc = collide_wall_disk (sim, i, ev.aux, status);
            break;
          case EDMD_EV_BACKSTOP:
            rc = collide_backstop (sim, i, (int) ev.aux, status);
            break;
          default:   /* horizon */
            edmd_state_move (&sim->s, i, te);
            predict (sim, i);
            break;
          }
      if (rc)
        return rc;
    }
}

/* ---- setting up ---------------------------------------------------- */

/* Whether a contact loses energy: inelastic, or rough with a tangential
 * impulse (e_t = 1 gives none). */
static int
contact_dissipates (const scene_contact *c, int rough)
{
  return c->e_n < 1 || (rough && c->e_t != 1);
}

edmd_engine *
edmd_alloc (const couette_scene *scene, const double *x, const double *y,
            const double *vx, const double *vy, const double *w, double t0,
            couette_status *status)
{
  size_t n = scene->n;
  edmd_engine *sim = calloc (1, sizeof *sim);
  if (!sim)
    {
      couette_fail (status, COUETTE_ENOMEM, "edmd: out of memory");
      return NULL;
    }
  sim->rough = scene->model == SCENE_MODEL_WALTON;
  sim->lx = scene->lx;
  sim->ly = scene->ly;
  sim->radius = scene->radius;
  sim->sigma = 2 * scene->radius;
  sim->sigma2 = sim->sigma * sim->sigma;
  sim->mass = scene->mass;
  sim->inertia = scene->inertia_q * scene->mass * scene->radius * scene->radius;
  sim->collapse_dt = scene->collapse_dt;
  sim->tc = scene->tc;
  sim->rebase_every = scene->rebase_every > 0 ? scene->rebase_every : INFINITY;
  sim->count_sequences = scene->wall_sequences;
  sim->count_virial = scene->pressure;
  sim->prefetch = n >= EDMD_PREFETCH_MIN;
  sim->history = sim->tc > 0 || sim->count_sequences
                 || contact_dissipates (&scene->gas, sim->rough)
                 || (scene->periodic != SCENE_PERIODIC_XY
                     && contact_dissipates (&scene->wall, sim->rough));
  double q = scene->inertia_q > 0 ? scene->inertia_q : 0.5;
  edmd_contact_init (&sim->gas, scene->gas.e_n, scene->gas.e_t, scene->gas.mu,
                     q, scene->radius, 1);
  edmd_contact_init (&sim->wall, scene->wall.e_n, scene->wall.e_t,
                     scene->wall.mu, q, scene->radius, 0);
  edmd_contact_init (&sim->gas_elastic, 1, 1, 0, q, scene->radius, 1);
  edmd_contact_init (&sim->wall_elastic, 1, 1, 0, q, scene->radius, 0);

  int periodic_y = scene->periodic == SCENE_PERIODIC_XY;
  edmd_walls *wl = &sim->walls;
  wl->present = !periodic_y;
  if (wl->present)
    {
      wl->disks = scene_wall_disks (scene);
      wl->spacing = scene->lx / (double) wl->disks;
      wl->lx = scene->lx;
      wl->y[0] = -0.5 * scene->ly;
      wl->y[1] = 0.5 * scene->ly;
      wl->u[0] = scene_wall_speed (scene, 0);
      wl->u[1] = scene_wall_speed (scene, 1);
      /* The wall disks of both walls start at x = 0, d, 2d, ... */
      wl->phase[0] = wl->phase[1] = 0;
      wl->backstop = scene->has_backstop;
      wl->backstop_y[0] = -0.5 * scene->ly + scene->radius;
      wl->backstop_y[1] = 0.5 * scene->ly - scene->radius;
      /* Search a few wall disks ahead per prediction: long enough that
       * horizon events stay rare, short enough that each search is cheap. */
      wl->reach = 2 * wl->spacing + 2 * sim->sigma;
    }
  if (edmd_state_init (&sim->s, n, sim->rough) || edmd_queue_init (&sim->q, n))
    {
      edmd_free (sim);
      couette_fail (status, COUETTE_ENOMEM, "edmd: out of memory for %zu disks", n);
      return NULL;
    }
  int rc = edmd_cells_init (&sim->cells, scene->lx, scene->ly, periodic_y,
                            sim->sigma);
  if (rc)
    {
      edmd_free (sim);
      if (rc == -2)
        couette_fail (status, COUETTE_ENOMEM, "edmd: out of memory for the cells");
      else
        couette_fail (status, COUETTE_EINVAL,
                      "box %g x %g too small for the cell grid: each periodic "
                      "side must hold at least 3 disk diameters (%g)",
                      scene->lx, scene->ly, 3 * sim->sigma);
      return NULL;
    }
  size_t m = n ? n : 1;
  sim->fx = malloc (m * sizeof (double));
  sim->fy = malloc (m * sizeof (double));
  sim->fvx = malloc (m * sizeof (double));
  sim->fvy = malloc (m * sizeof (double));
  sim->fw = sim->rough ? malloc (m * sizeof (double)) : NULL;
  sim->fix = malloc (m * sizeof (int32_t));
  sim->fiy = malloc (m * sizeof (int32_t));
  if (!sim->fx || !sim->fy || !sim->fvx || !sim->fvy || (sim->rough && !sim->fw)
      || !sim->fix || !sim->fiy)
    {
      edmd_free (sim);
      couette_fail (status, COUETTE_ENOMEM, "edmd: out of memory for %zu disks", n);
      return NULL;
    }
  sim->frame = (couette_frame) {
    .n = n, .lx = sim->lx, .ly = sim->ly, .x = sim->fx, .y = sim->fy, .vx = sim->fvx,
    .vy = sim->fvy, .omega = sim->rough ? sim->fw : NULL, .image_x = sim->fix,
    .image_y = periodic_y ? sim->fiy : NULL, .mass = sim->mass, .inertia = sim->inertia,
    .radius = sim->radius };
  for (size_t i = 0; i < n; i++)
    {
      sim->s.m[i].x = x[i];
      sim->s.m[i].y = y[i];
      sim->s.m[i].vx = vx[i];
      sim->s.m[i].vy = vy[i];
      if (sim->rough)
        sim->s.w[i] = w ? w[i] : 0;
    }
  sim->origin = sim->clock = t0;
  sim->t = 0;
  edmd_rebuild (sim);
  return sim;
}

void
edmd_free (edmd_engine *sim)
{
  if (!sim)
    return;
  edmd_state_release (&sim->s);
  edmd_cells_release (&sim->cells);
  edmd_queue_release (&sim->q);
  free (sim->fx);
  free (sim->fy);
  free (sim->fvx);
  free (sim->fvy);
  free (sim->fw);
  free (sim->fix);
  free (sim->fiy);
  free (sim);
}

void
edmd_frame (edmd_engine *sim, couette_frame *f)
{
  edmd_state *s = &sim->s;
  edmd_sync (sim);
  for (size_t i = 0; i < s->n; i++)
    {
      size_t k = (size_t) s->id[i];
      /* wrap into the box the frame promises; images count the wraps */
      double x = s->m[i].x, y = s->m[i].y;
      int32_t ix = s->image_x[i], iy = s->image_y[i];
      while (x >= sim->lx)
        x -= sim->lx, ix++;
      while (x < 0)
        x += sim->lx, ix--;
      if (sim->cells.periodic_y)
        {
          while (y >= 0.5 * sim->ly)
            y -= sim->ly, iy++;
          while (y < -0.5 * sim->ly)
            y += sim->ly, iy--;
        }
      sim->fx[k] = x;
      sim->fy[k] = y;
      sim->fvx[k] = s->m[i].vx;
      sim->fvy[k] = s->m[i].vy;
      if (sim->rough)
        sim->fw[k] = s->w[i];
      sim->fix[k] = ix;
      sim->fiy[k] = iy;
    }
  sim->frame.t = edmd_time (sim);
  *f = sim->frame;
}

double
edmd_kinetic_energy (edmd_engine *sim)
{
  edmd_state *s = &sim->s;
  double e = 0;
  for (size_t i = 0; i < s->n; i++)
    {
      e += 0.5 * sim->mass * (s->m[i].vx * s->m[i].vx + s->m[i].vy * s->m[i].vy);
      if (sim->rough)
        e += 0.5 * sim->inertia * s->w[i] * s->w[i];
    }
  return e;
}

double
edmd_max_overlap (edmd_engine *sim, size_t *outside)
{
  edmd_state *s = &sim->s;
  edmd_cells *c = &sim->cells;
  edmd_sync (sim);
  double worst = 0;
  size_t out = 0;
  for (size_t i = 0; i < s->n; i++)
    {
      for (size_t j = i + 1; j < s->n; j++)
        {
          double dx = s->m[j].x - s->m[i].x, dy = s->m[j].y - s->m[i].y;
          dx -= sim->lx * nearbyint (dx / sim->lx);
          if (c->periodic_y)
            dy -= sim->ly * nearbyint (dy / sim->ly);
          double ov = sim->sigma - sqrt (dx * dx + dy * dy);
          if (ov > worst)
            worst = ov;
        }
      if (sim->walls.present)
        {
          const edmd_walls *wl = &sim->walls;
          if (fabs (s->m[i].y) >= 0.5 * sim->ly)
            out++;
          for (int w = 0; w < 2; w++)
            for (size_t k = 0; k < wl->disks; k++)
              {
                double xk, yk;
                edmd_walls_disk (wl, w, (int) k, sim->t, s->m[i].x, &xk, &yk);
                double dx = xk - s->m[i].x, dy = yk - s->m[i].y;
                double ov = sim->sigma - sqrt (dx * dx + dy * dy);
                if (ov > worst)
                  worst = ov;
              }
          if (wl->backstop)
            {
              double ov = s->m[i].y - wl->backstop_y[1];
              if (ov > worst)
                worst = ov;
              ov = wl->backstop_y[0] - s->m[i].y;
              if (ov > worst)
                worst = ov;
            }
        }
    }
  if (outside)
    *outside = out;
  return worst / sim->sigma;
}
