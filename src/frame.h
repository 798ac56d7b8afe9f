/* couette: what an engine shows the observers.
 *
 * A frame is the state of every disk at one instant, all brought up to the
 * same time (an event-driven engine synchronises its lazily updated disks
 * before making one).  Every engine fills the same structure, so every
 * observable works with any engine; what only the engine can see, the
 * collisions themselves, is its tally (tally.h).  */
#ifndef COUETTE_FRAME_H
#define COUETTE_FRAME_H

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

#endif
