/* couette dem: the simulation's inside, shared by the dem sources (and
 * the dem tests).  Not part of the library's face. */
#ifndef COUETTE_DEM_STATE_H
#define COUETTE_DEM_STATE_H

#include <stddef.h>
#include <stdint.h>
#include "dem/dem.h"
#include "transfer.h"

/* A pair within the list range and its contact history.  SX, SY are the
 * periodic image shifts added to x_i - x_j; they stay fixed between list
 * builds because positions are wrapped only at a build. */
typedef struct
{
  int32_t i, j;          /* i < j */
  int32_t touching;      /* in contact at the last step */
  double sx, sy;
  double xi;             /* tangential spring displacement */
} dem_pair;

/* Contacts of one disk with wall disks: slots of (wall disk id, xi). */
#define DEM_NO_WALL_DISK (-1)

struct dem_engine
{
  size_t n;
  double lx, ly, radius, mass, inertia;
  int walls;              /* periodic = x: walls at y = +-Ly/2 */
  int rough;              /* spins and tangential forces */
  int backstop;
  int want_virial;
  int want_sequences;     /* count wall-disk sequences (observe.wall_sequences) */
  couette_transfer_hook transfer;   /* set by the measuring loop */
  dem_law pp, pw;         /* disk-disk, disk-wall (wall disks and backstop) */
  dem_params params;
  double dt;
  double t0;
  uint64_t steps;         /* steps since t0 */

  /* State, structure of arrays.  Between steps vx, vy, omega hold the
   * velocities at the current time and ax, ay, alpha the accelerations. */
  double *x, *y, *vx, *vy, *omega;
  double *ax, *ay, *alpha;
  double *vpx, *vpy, *wp;     /* velocities predicted to the end of a step,
                                 for the dashpots */
  double *x_ref, *y_ref;      /* positions at the last list build */
  int32_t *image_x, *image_y;

  /* Verlet list. */
  double skin, range2;        /* skin; (2 r + skin)^2 */
  dem_pair *pairs;
  size_t n_pairs, cap_pairs;
  uint64_t rebuilds;
  int need_rebuild;
  /* Cell grid for the builds. */
  size_t ncx, ncy;
  double cell_w, cell_h;
  int32_t *cell_head, *cell_next;
  /* Scratch for carrying contact histories over a build. */
  int32_t *carry_start;       /* n + 1 offsets */
  dem_pair *carry;
  size_t cap_carry;

  /* Walls. */
  double wall_speed[2];
  double wall_d;              /* spacing of wall disks */
  int32_t wall_count;         /* disks per wall */
  int32_t *near_wall;         /* disks within 2 r + skin of a wall line */
  size_t n_near;
  int32_t slots;              /* wall-disk contacts a disk can have */
  int32_t *slot_disk;         /* n * slots: wall * wall_count + k, or none */
  double *slot_xi;
  int32_t *last_wall;         /* wall disk of each disk's last collision,
                                 or none (want_sequences only) */
  int32_t *back_touch;        /* backstop contact per disk */
  double *back_xi;

  couette_tally tally;
  int failed;                 /* COUETTE_ENOMEM if a list could not grow */

  /* Frame buffers: wrapped copies of the positions and the image counts
   * that go with them. */
  double *frame_x, *frame_y;
  int32_t *frame_image_x, *frame_image_y;
  couette_frame frame;        /* points at them and at the velocities and
                                 spins, set at alloc; dem_frame fills them
                                 and its time */
};

/* contacts.c: rebuild the Verlet list (wraps positions, carries histories). */
int dem_contacts_rebuild (dem_engine *sim);
/* cells.c: bin disks into the grid; 0 if the grid is too coarse to use
 * (the caller then pairs all disks). */
int dem_cells_bin (dem_engine *sim);
/* forces.c: fill ax, ay, alpha with forces and torques (not yet divided by
 * mass and inertia) and update contact histories and the tally. */
void dem_forces (dem_engine *sim);
/* dem.c: fill the frame buffers (wrapped positions, their images). */
void dem_wrap_copies (dem_engine *sim);
/* Energy left in a tangential spring that opens. */
static inline double
dem_spring_energy (double k, double s)
{
  return 0.5 * k * s * s;
}

#endif
