/* couette dem: the cell grid used to build the Verlet list.
 *
 * Cells are at least 2 r + skin wide, so every pair within the list range
 * lies in the same or in adjacent cells.  Binning needs wrapped positions
 * (0 <= x < Lx, -Ly/2 <= y < Ly/2). */
#include <config.h>
#include "dem/state.h"

#include <math.h>

int
dem_cells_bin (dem_engine *sim)
{
  size_t i, c;

  /* With fewer than three cells across a periodic direction the
   * neighbouring cells would repeat; the caller pairs all disks. */
  if (sim->ncx < 3 || (!sim->walls && sim->ncy < 3))
    return 0;
  for (c = 0; c < sim->ncx * sim->ncy; c++)
    sim->cell_head[c] = -1;
  for (i = 0; i < sim->n; i++)
    {
      long cx = (long) (sim->x[i] / sim->cell_w);
      long cy = (long) ((sim->y[i] + 0.5 * sim->ly) / sim->cell_h);
      /* Disks pressed into a wall may sit just outside the grid. */
      if (cx < 0) cx = 0;
      if (cx >= (long) sim->ncx) cx = (long) sim->ncx - 1;
      if (cy < 0) cy = 0;
      if (cy >= (long) sim->ncy) cy = (long) sim->ncy - 1;
      c = (size_t) cy * sim->ncx + (size_t) cx;
      sim->cell_next[i] = sim->cell_head[c];
      sim->cell_head[c] = (int32_t) i;
    }
  return 1;
}
