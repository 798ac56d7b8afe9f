/* edmd: the cell grid and cell-crossing events.
 *
 * The box is cut into NCX x NCY cells no smaller than a disk diameter, so
 * a disk can only touch disks in its own and the eight neighbouring cells.
 * Each cell holds a list of its disks, linked through the disks' own
 * records (edmd_motion.next, state.h).  A disk leaves its
 * cell through a crossing event; its cell index is then updated by one
 * step (not recomputed from the position), so round-off can never put a
 * disk in a cell it has not reached.  With walls the grid spans
 * -Ly/2 <= y <= Ly/2 and the first and last rows are the only ones whose
 * disks can reach a wall disk or the backstop.  */
#ifndef COUETTE_EDMD_CELLS_H
#define COUETTE_EDMD_CELLS_H

#include <stddef.h>
#include <stdint.h>
#include "edmd/state.h"

typedef struct
{
  int ncx, ncy;
  int periodic_y;
  int narrow;                /* a periodic side of fewer than 5 cells: the
                                nearest image of a disk in the cells
                                around another is then not always the
                                one those cells hold */
  double lx, ly;
  double width, height;      /* cell size */
  double inv_width, inv_height;
  double y0;                 /* lower edge of the grid: -Ly/2 */
  size_t slots;              /* heads, with the padding of the last tiles */
  uint32_t *slot_x, *slot_y; /* parts of a head's place (edmd_cells_slot) */
  int32_t *head;             /* first disk of each cell, -1 if empty */
} edmd_cells;

/* The heads lie in tiles of EDMD_TILE x EDMD_TILE cells, a tile to a
 * cache line, row by row of tiles.  The nine cells around a disk then
 * span 2.25 cache lines on average, against 3.4 when the heads lie row by
 * row, and sorting the disks in the heads' order puts the disks of one
 * tile next to each other in memory. */
#define EDMD_TILE 4

/* Where the head of cell (CX, CY) lies: the sum of a part from the
 * column and a part from the row, each looked up in a small table. */
static inline size_t
edmd_cells_slot (const edmd_cells *c, int cx, int cy)
{
  return (size_t) c->slot_y[cy] + c->slot_x[cx];
}

/* Directions of a crossing. */
enum { EDMD_CROSS_LEFT, EDMD_CROSS_RIGHT, EDMD_CROSS_DOWN, EDMD_CROSS_UP };

/* A grid over LX x LY with cells at least MIN_SIZE wide and high (and at
 * most EDMD_CELLS_MAX a side).  Returns 0, or -1 when the box
 * holds fewer than 3 cells in a periodic direction (the neighbour lists
 * would repeat a cell), -2 when out of memory. */
#define EDMD_CELLS_MAX 32767
int edmd_cells_init (edmd_cells *c, double lx, double ly, int periodic_y,
                     double min_size);
void edmd_cells_release (edmd_cells *c);

/* The cell containing (x, y), clamped into the grid. */
void edmd_cells_locate (const edmd_cells *c, double x, double y,
                        int32_t *cx, int32_t *cy);

void edmd_cells_clear (edmd_cells *c);

static inline void
edmd_cells_insert (edmd_cells *c, edmd_motion *m, int32_t i, int32_t cx,
                   int32_t cy)
{
  int32_t *head = &c->head[edmd_cells_slot (c, cx, cy)];
  m[i].cx = (int16_t) cx;
  m[i].cy = (int16_t) cy;
  m[i].next = *head;
  *head = i;
}

/* Take disk I out of its cell's list.  The lists are singly linked: a
 * cell holds a handful of disks at most, and the walk from the head
 * costs less than keeping a back link in every disk's record up to
 * date, which touches a neighbour's record at every insertion. */
static inline void
edmd_cells_remove (edmd_cells *c, edmd_motion *m, int32_t i)
{
  int32_t *link = &c->head[edmd_cells_slot (c, m[i].cx, m[i].cy)];
  while (*link != i && *link >= 0)
    link = &m[*link].next;
  if (*link == i)
    *link = m[i].next;
}

/* Time until a disk at (X, Y) with velocity (VX, VY) leaves cell (CX, CY),
 * and the direction.  A disk found outside its cell by round-off leaves at
 * once.  Walls: no crossing through the outer edges of the first and last
 * rows. */
static inline double
edmd_cells_crossing (const edmd_cells *c, int cx, int cy, double x, double y,
                     double vx, double vy, int *dir)
{
  double tx = __builtin_inf (), ty = __builtin_inf ();
  int dx = 0, dy = 0;
  if (vx > 0)
    {
      tx = ((cx + 1) * c->width - x) / vx;
      dx = EDMD_CROSS_RIGHT;
    }
  else if (vx < 0)
    {
      tx = (cx * c->width - x) / vx;
      dx = EDMD_CROSS_LEFT;
    }
  if (vy > 0 && (c->periodic_y || cy < c->ncy - 1))
    {
      ty = (c->y0 + (cy + 1) * c->height - y) / vy;
      dy = EDMD_CROSS_UP;
    }
  else if (vy < 0 && (c->periodic_y || cy > 0))
    {
      ty = (c->y0 + cy * c->height - y) / vy;
      dy = EDMD_CROSS_DOWN;
    }
  double t = tx;
  *dir = dx;
  if (ty < tx)
    {
      t = ty;
      *dir = dy;
    }
  return t > 0 ? t : 0;
}

#endif
