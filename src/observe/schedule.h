/* couette: when an observer wants a sample.
 *
 * Sample k of a measurement that starts at T0 is due at T0 + k DT
 * (computed from k, so no round-off piles up), k = 0 .. COUNT-1.  A sample
 * is due when the time has reached its instant to within 1e-9 DT (the
 * driver advances the engine to exactly the time asked, but time rebasing
 * may move the last bits).  */
#ifndef COUETTE_OBSERVE_SCHEDULE_H
#define COUETTE_OBSERVE_SCHEDULE_H

#include <stddef.h>

typedef struct
{
  double t0, dt;
  size_t count;   /* samples per measurement */
  size_t next;    /* index of the next sample */
} observe_schedule;

/* DT > 0; COUNT samples from the start (0: never). */
void observe_schedule_init (observe_schedule *s, double dt, size_t count);
/* The number of samples in [0, T] at spacing DT, both ends included. */
size_t observe_schedule_count_in (double t, double dt);
/* Start (or restart, for the next ensemble member) at T0. */
void observe_schedule_start (observe_schedule *s, double t0);
/* Time of the next sample, +infinity when all were taken. */
double observe_schedule_next (const observe_schedule *s);
/* 1 if the sample for time T is due; then observe_schedule_take moves on past T. */
int observe_schedule_due (const observe_schedule *s, double t);
void observe_schedule_take (observe_schedule *s, double t);

#endif
