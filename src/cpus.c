/* couette: the CPUs this process may use (see cpus.h). */
#include <config.h>
#define _GNU_SOURCE 1
#include <sched.h>
#include <unistd.h>
#include "cpus.h"

int
cpus_available (void)
{
  cpu_set_t set;
  CPU_ZERO (&set);
  if (sched_getaffinity (0, sizeof set, &set) == 0 && CPU_COUNT (&set) > 0)
    return CPU_COUNT (&set);
  long n = sysconf (_SC_NPROCESSORS_ONLN);
  return n > 0 ? (int) n : 1;
}
