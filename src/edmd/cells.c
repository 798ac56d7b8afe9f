/* edmd: cell grid. */
#include <math.h>
#include <stdlib.h>
#include <string.h>
#include "edmd/cells.h"
#include "edmd/hot.h"

int
edmd_cells_init (edmd_cells *c, double lx, double ly, int periodic_y,
                 double min_size)
{
  memset (c, 0, sizeof *c);
  c->ncx = (int) fmin (floor (lx / min_size), EDMD_CELLS_MAX);
  c->ncy = (int) fmin (floor (ly / min_size), EDMD_CELLS_MAX);
  if (c->ncx < 3 || c->ncy < (periodic_y ? 3 : 1))
    return -1;
  c->periodic_y = periodic_y;
  c->narrow = c->ncx < 5 || (periodic_y && c->ncy < 5);
  c->lx = lx;
  c->ly = ly;
  c->width = lx / c->ncx;
  c->height = ly / c->ncy;
  c->inv_width = 1 / c->width;
  c->inv_height = 1 / c->height;
  c->y0 = -0.5 * ly;
  size_t tiles_x = (size_t) (c->ncx + EDMD_TILE - 1) / EDMD_TILE;
  size_t tiles_y = (size_t) (c->ncy + EDMD_TILE - 1) / EDMD_TILE;
  c->slots = tiles_x * tiles_y * EDMD_TILE * EDMD_TILE;
  c->head = edmd_alloc_hot (c->slots * sizeof (int32_t));
  c->slot_x = malloc ((size_t) c->ncx * sizeof (uint32_t));
  c->slot_y = malloc ((size_t) c->ncy * sizeof (uint32_t));
  if (!c->head || !c->slot_x || !c->slot_y)
    {
      edmd_cells_release (c);
      return -2;
    }
  const size_t tile = EDMD_TILE * EDMD_TILE;
  for (int cx = 0; cx < c->ncx; cx++)
    c->slot_x[cx] = (uint32_t) ((size_t) (cx / EDMD_TILE) * tile
                                + (size_t) (cx % EDMD_TILE));
  for (int cy = 0; cy < c->ncy; cy++)
    c->slot_y[cy] = (uint32_t) ((size_t) (cy / EDMD_TILE) * tiles_x * tile
                                + (size_t) (cy % EDMD_TILE) * EDMD_TILE);
  edmd_cells_clear (c);
  return 0;
}

void
edmd_cells_release (edmd_cells *c)
{
  free (c->head);
  free (c->slot_x);
  free (c->slot_y);
  memset (c, 0, sizeof *c);
}

void
edmd_cells_clear (edmd_cells *c)
{
  for (size_t k = 0; k < c->slots; k++)
    c->head[k] = -1;
}

void
edmd_cells_locate (const edmd_cells *c, double x, double y, int32_t *cx,
                   int32_t *cy)
{
  int a = (int) floor (x * c->inv_width);
  int b = (int) floor ((y - c->y0) * c->inv_height);
  *cx = a < 0 ? 0 : a >= c->ncx ? c->ncx - 1 : a;
  *cy = b < 0 ? 0 : b >= c->ncy ? c->ncy - 1 : b;
}
