/* couette: sampling schedules (see schedule.h). */
#include <config.h>
#include "observe/schedule.h"

#include <math.h>

void
observe_schedule_init (observe_schedule *s, double dt, size_t count)
{
  s->t0 = 0.0;
  s->dt = dt;
  s->count = count;
  s->next = 0;
}

size_t
observe_schedule_count_in (double t, double dt)
{
  return (size_t) floor (t / dt + 1e-9) + 1;
}

void
observe_schedule_start (observe_schedule *s, double t0)
{
  s->t0 = t0;
  s->next = 0;
}

double
observe_schedule_next (const observe_schedule *s)
{
  if (s->next >= s->count)
    return INFINITY;
  return s->t0 + (double) s->next * s->dt;
}

int
observe_schedule_due (const observe_schedule *s, double t)
{
  return s->next < s->count && t >= observe_schedule_next (s) - 1e-9 * s->dt;
}

void
observe_schedule_take (observe_schedule *s, double t)
{
  /* Skip every instant up to T, so a late sample is taken once. */
  while (s->next < s->count && observe_schedule_next (s) <= t + 1e-9 * s->dt)
    s->next++;
}
