/* edmd: the particle arrays (structure of arrays) and lazy updates.
 *
 * Each disk carries the time T[i] of its last update; its true position at
 * a later time t is x[i] + vx[i] (t - t[i]).  A disk is moved only when it
 * takes part in an event ("delayed" updates), and all of them together only
 * when a frame, a checkpoint or a time rebasing needs it.  Times are
 * measured from the engine's last rebasing.  */
#ifndef COUETTE_EDMD_STATE_H
#define COUETTE_EDMD_STATE_H

#include <stddef.h>
#include <stdint.h>

typedef struct
{
  size_t n;
  double *x, *y, *vx, *vy;
  double *w;                /* spins; NULL for smooth disks */
  double *t;                /* time of the last update */
  int32_t *image_x, *image_y;
  uint32_t *stamp;          /* counts velocity changes: invalidates the
                               events other disks predicted with this one */
  double *last_collision;   /* time of the disk's last collision */
  int32_t *short_intervals; /* consecutive collisions of the disk closer
                               than collisions.collapse_dt to the last */
  int32_t *last_wall_disk;  /* wall * disks_per_wall + k of the last
                               collision if it was with a wall disk, else -1 */
  int32_t *id;              /* the disk's index in the scene's numbering */
} edmd_state;

/* ROUGH = 0 leaves w NULL.  Returns 0 or -1 (out of memory). */
int edmd_state_init (edmd_state *s, size_t n, int rough);
void edmd_state_release (edmd_state *s);

/* Move disk I to time T along its straight path. */
static inline void
edmd_state_move (edmd_state *s, size_t i, double t)
{
  double dt = t - s->t[i];
  s->x[i] += s->vx[i] * dt;
  s->y[i] += s->vy[i] * dt;
  s->t[i] = t;
}

/* Reorder the disks: disk ORDER[k] becomes disk k (used to keep memory in
 * cell order, so that neighbours in space are neighbours in memory).
 * Returns 0 or -1 (out of memory). */
int edmd_state_permute (edmd_state *s, const size_t *order);

#endif
