/* couette: a tally, the running totals of what only an engine sees (the
 * collisions), and its form as a flat vector of doubles, the form
 * checkpoints, saved states and ensemble workers store it in.  Counts are
 * exact in a double up to 2^53. */
#ifndef COUETTE_TALLY_H
#define COUETTE_TALLY_H

#include <stdint.h>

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
  /* collisions the TC model made elastic (collisions.tc), disk-disk and
   * disk-wall together: how much the remedy changed */
  uint64_t tc_elastic;
  double dissipated;          /* kinetic energy lost in all collisions */
  double wall_work[2];        /* work done by each wall on the gas */
  double wall_impulse[2][2];  /* momentum given by each wall, (x, y) */
  /* Collisional part of the pressure tensor times area and time:
   * sum over disk-disk collisions of r_ij (x) J_ij (xx, xy, yx, yy), with
   * r_ij = r_i - r_j and J_ij the impulse on i; counted only when the
   * scene asks for the pressure tensor. */
  double virial[4];
} couette_tally;


/* events, collisions; per wall: collisions, backstop collisions,
 * sequences, work, impulse x, y; overlaps fixed; dissipated; virial[4];
 * TC-elastic collisions */
#define TALLY_PACKED 21

void tally_pack (const couette_tally *t, double v[TALLY_PACKED]);
void tally_unpack (couette_tally *t, const double v[TALLY_PACKED]);
/* Every total back to zero (the start of a measurement). */
void tally_reset (couette_tally *t);
/* DST += SRC, field by field. */
void tally_add (couette_tally *dst, const couette_tally *src);

#endif
