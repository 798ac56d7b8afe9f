/* edmd: the particle arrays and lazy updates.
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

/* Kinds of event, stored in edmd_event.partner when negative. */
enum
{
  EDMD_EV_NONE = -1,      /* nothing predicted (time = +inf) */
  EDMD_EV_WALL_DISK = -3, /* aux = wall * disks_per_wall + k */
  EDMD_EV_BACKSTOP = -4,  /* aux = wall (0 lower, 1 upper) */
  EDMD_EV_HORIZON = -5    /* wall-disk search horizon reached: predict again */
};

/* A predicted collision: PARTNER >= 0 is a disk, AUX its stamp at the
 * prediction (the event is stale, and skipped, when the stamp has changed
 * since); otherwise a kind above.  8 bytes. */
typedef struct
{
  int32_t partner;
  uint32_t aux;
} edmd_event;

/* No cell crossing pending (edmd_motion.cross). */
#define EDMD_NO_CROSS (-1)

/* What the event loop reads of a disk at every turn -- its motion, its
 * place in the cell lists, its pending event -- kept together in one
 * cache line, so that one disk costs one memory access, not one per
 * quantity: with N = 1e5 the disks no longer fit in the caches, and every
 * separate array costs about one cache miss per event.  The time of the
 * pending event is kept by the calendar (queue.h). */
typedef struct
{
  double x, y, vx, vy;
  double t;                 /* time of the last update */
  uint32_t stamp;           /* counts velocity changes: invalidates the
                               events other disks predicted with this one */
  int32_t next;             /* next disk in the cell's list, -1: none */
  int16_t cx, cy;           /* the cell's column and row (cells.h) */
  edmd_event best;          /* the best collision predicted */
  int8_t cross;             /* the pending event: a crossing in this
                               direction (cells.h) before BEST, or
                               EDMD_NO_CROSS: BEST itself */
} edmd_motion;              /* 64 bytes: one cache line */

/* What only the disk's own collisions read and write. */
typedef struct
{
  double last_collision;    /* time of the disk's last collision */
  int32_t short_intervals;  /* consecutive collisions of the disk closer
                               than collisions.collapse_dt to the last */
  int32_t last_wall_disk;   /* wall * disks_per_wall + k of the last
                               collision if it was with a wall disk, else -1 */
} edmd_history;

typedef struct
{
  size_t n;
  edmd_motion *m;           /* the hot part, one record per disk */
  edmd_history *h;
  double *w;                /* spins; NULL for smooth disks */
  int32_t *image_x, *image_y;
  int32_t *id;              /* the disk's index in the scene's numbering */
} edmd_state;

/* ROUGH = 0 leaves w NULL.  Returns 0 or -1 (out of memory). */
int edmd_state_init (edmd_state *s, size_t n, int rough);
void edmd_state_release (edmd_state *s);

/* Move disk I to time T along its straight path. */
static inline void
edmd_state_move (edmd_state *s, size_t i, double t)
{
  edmd_motion *m = &s->m[i];
  double dt = t - m->t;
  m->x += m->vx * dt;
  m->y += m->vy * dt;
  m->t = t;
}

/* Reorder the disks: disk ORDER[k] becomes disk k (used to keep memory in
 * cell order, so that neighbours in space are neighbours in memory).
 * Returns 0 or -1 (out of memory). */
int edmd_state_permute (edmd_state *s, const size_t *order);

/* The same for any array of N elements of SIZE bytes; SCRATCH holds N
 * elements. */
void edmd_permute (void *array, size_t size, const size_t *order, size_t n,
                   void *scratch);

#endif
