/* couette: sampling schedules (see schedule.h). */
#include <config.h>
#include "observe/schedule.h"

#include <math.h>

void
schedule_init (schedule *s, double dt, size_t count)
{
  s->t0 = 0.0;
  s->dt = dt;
  s->count = count;
  s->next = 0;
}

size_t
schedule_count_in (double t, double dt)
{
  return (size_t) floor (t / dt + 1e-9) + 1;
}

void
schedule_start (schedule *s, double t0)
{
  s->t0 = t0;
  s->next = 0;
}

double
schedule_next (const schedule *s)
{
  if (s->next >= s->count)
    return INFINITY;
  return s->t0 + (double) s->next * s->dt;
}

int
schedule_due (const schedule *s, double t)
{
  return s->next < s->count && t >= schedule_next (s) - 1e-9 * s->dt;
}

void
schedule_take (schedule *s, double t)
{
  /* Skip every instant up to T, so a late sample is taken once. */
  while (s->next < s->count && schedule_next (s) <= t + 1e-9 * s->dt)
    s->next++;
}
