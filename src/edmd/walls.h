/* edmd: the bumpy walls -- rows of fixed disks of the gas radius with
 * centres on y = -Ly/2 (wall 0) and y = +Ly/2 (wall 1), spacing d, moving
 * with their wall's x-velocity -- and the optional flat backstop at the
 * same lines.
 *
 * Wall disks are not grid particles: disk k of wall w sits at
 *   x = phase[w] + k d + u[w] t   (mod Lx),  y = -+Ly/2,
 * with t the engine time since the last rebasing.  In the wall's frame
 * the disks form a static row, so the wall disks a gas disk can reach
 * before time t + h lie in a known index range; the search runs over that
 * range only, and a "horizon" event asks for a new search when h is
 * shorter than the gas disk's stay in its cell.  */
#ifndef COUETTE_EDMD_WALLS_H
#define COUETTE_EDMD_WALLS_H

#include <stddef.h>

typedef struct
{
  int present;              /* 0 for a fully periodic box */
  size_t disks;             /* per wall */
  double spacing;           /* d */
  double lx;
  double y[2];              /* centre lines: -Ly/2, +Ly/2 */
  double u[2];              /* x-velocities */
  double phase[2];          /* x of disk 0 at engine time 0, in [0, Lx) */
  int backstop;
  double backstop_y[2];     /* centre height of a disk touching the
                               backstop: -Ly/2 + r and Ly/2 - r */
  double reach;             /* relative x-travel searched per prediction */
} edmd_walls;

/* The earliest contact, within the next H, of a disk at (X, Y) with
 * velocity (VX, VY) at engine time T with the disks of wall W; returns
 * the time from T (+inf if none) and the disk's index in *K.  SIGMA2 is
 * the squared contact distance. */
double edmd_walls_predict (const edmd_walls *walls, int w, double t,
                           double x, double y, double vx, double vy,
                           double h, double sigma2, int *k);

/* Centre of disk K of wall W at engine time T, unwrapped to within half a
 * box of X (so the contact normal is the short one). */
void edmd_walls_disk (const edmd_walls *walls, int w, int k, double t,
                      double x, double *xk, double *yk);

/* Shift the phases to a new time origin T (rebasing). */
void edmd_walls_rebase (edmd_walls *walls, double t);

#endif
