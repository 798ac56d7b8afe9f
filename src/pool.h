/* couette: a pool of worker processes, for work that splits into
 * independent tasks (ensemble members, runs from independent seeds).
 *
 * Task k runs in a forked child, which hands its result to the parent
 * through a pipe; the parent collects the results in the order of k, so
 * that what it builds from them does not depend on how many ran at once.
 * Each child leaves by _exit: nothing buffered in the parent is written
 * twice.  */
#ifndef COUETTE_POOL_H
#define COUETTE_POOL_H

#include <signal.h>
#include <stddef.h>
#include "status.h"

/* In the child: do task K and write its result to FD; 0 on success (the
 * child's exit status). */
typedef int (*pool_task) (void *ctx, size_t k, int fd);
/* In the parent: read task K's result from FD. */
typedef int (*pool_collect) (void *ctx, size_t k, int fd, couette_status *status);

/* Tasks 0 .. N-1, at most JOBS at a time.  0, or the first failure: a
 * collect's, or a child that did not exit with 0 (its exit status or
 * signal named). */
int pool_run (size_t n, int jobs, pool_task task, pool_collect collect, void *ctx,
              couette_status *status);

/* In the child: do task K; its return value is the child's exit status. */
typedef int (*pool_job) (void *ctx, size_t k);
/* In the parent: task K's child ended with wait status WS after CPU_S
 * seconds of CPU time (its own and its children's). */
typedef int (*pool_ended) (void *ctx, size_t k, int ws, double cpu_s,
                           couette_status *status);

/* Tasks K = 0 .. N-1 for which WANTED (CTX, K) is true, in children, at
 * most JOBS at a time, the next started as soon as one ends (runs of
 * unequal lengths keep every worker busy); ENDED is called as each ends,
 * in the order they end.  Once *STOP is set (STOP may be NULL) no more
 * are started and the running ones are waited for.  0, or the first
 * failure of ENDED or of starting a child. */
int pool_run_each (size_t n, int jobs, int (*wanted) (void *ctx, size_t k), pool_job job,
                   pool_ended ended, void *ctx, volatile sig_atomic_t *stop,
                   couette_status *status);

/* All LEN bytes to or from FD; 0, or -1 when the other end is gone. */
int pool_write (int fd, const void *buf, size_t len);
int pool_read (int fd, void *buf, size_t len);

#endif
