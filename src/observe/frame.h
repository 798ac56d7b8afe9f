/* couette: what an engine shows the observers.
 *
 * A frame is the state of every disk at one instant, all brought up to the
 * same time (an event-driven engine synchronises its lazily updated disks
 * before making one).  A tally is what only the engine can see: the
 * collisions themselves.  Both engines (event-driven and soft-sphere) fill
 * the same structures, so every observable works with either.  */
#ifndef COUETTE_OBSERVE_FRAME_H
#define COUETTE_OBSERVE_FRAME_H

#include <stddef.h>
#include <stdint.h>

typedef struct
{
  size_t n;
  double t;                 /* simulated time, continuous across rebasing */
  double lx, ly;
  const double *x, *y;      /* 0 <= x < lx; -ly/2 < y < ly/2 */
  const double *vx, *vy;
  const double *omega;      /* spins; NULL for smooth disks */
  const int32_t *image_x;   /* periodic images crossed in x: unwrapped
                               x = x + image_x * lx */
  const int32_t *image_y;   /* the same in y (fully periodic box); NULL
                               when the box has walls */
  double mass, inertia;     /* m and I = q m r^2 */
  double radius;
} couette_frame;

/* Index 0 is the lower wall (y = -Ly/2), 1 the upper wall. */
enum { TALLY_LOWER = 0, TALLY_UPPER = 1 };

typedef struct
{
  uint64_t events;            /* all events handled (edmd) or steps (dem) */
  uint64_t collisions;        /* disk-disk collisions (dem: new contacts) */
  uint64_t wall_collisions[2];/* disk-wall-disk collisions, per wall */
  uint64_t backstop_collisions[2];
  /* A disk that hits two different wall disks of the same wall with no
   * other collision in between (the paper's Sec. V sequences); counted
   * only when the scene asks for wall_sequences. */
  uint64_t wall_sequences[2];
  uint64_t overlaps_fixed;    /* approaching overlapping pairs resolved */
  double dissipated;          /* kinetic energy lost in all collisions */
  double wall_work[2];        /* work done by each wall on the gas */
  double wall_impulse[2][2];  /* momentum given by each wall, (x, y) */
  /* Collisional part of the pressure tensor times area and time:
   * sum over disk-disk collisions of r_ij (x) J_ij (xx, xy, yx, yy), with
   * r_ij = r_i - r_j and J_ij the impulse on i; counted only when the
   * scene asks for the pressure tensor. */
  double virial[4];
} couette_tally;

#endif
