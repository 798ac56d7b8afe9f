/* couette: how many CPUs this process may run on -- its affinity mask
 * (sched_getaffinity, as nproc counts them), which a batch system or
 * taskset narrows, not all the machine's online CPUs.  The default of
 * every --jobs option. */
#ifndef COUETTE_CPUS_H
#define COUETTE_CPUS_H

/* At least 1. */
int cpus_available (void);

#endif
