/* Clocks for timings and progress: the process's CPU time and a wall
 * clock that never jumps, both in seconds. */
#ifndef COUETTE_CLOCK_H
#define COUETTE_CLOCK_H

#include <time.h>

static inline double
clock_cpu_seconds (void)
{
  struct timespec ts;
  clock_gettime (CLOCK_PROCESS_CPUTIME_ID, &ts);
  return (double) ts.tv_sec + 1e-9 * (double) ts.tv_nsec;
}

static inline double
clock_wall_seconds (void)
{
  struct timespec ts;
  clock_gettime (CLOCK_MONOTONIC, &ts);
  return (double) ts.tv_sec + 1e-9 * (double) ts.tv_nsec;
}

#endif
