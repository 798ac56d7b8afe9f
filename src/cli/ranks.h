/* couette: the ranks of an MPI job (`mpirun -np K couette simulate ...`),
 * for the commands that spread their work over them: simulate divides an
 * ensemble's members, sweep its runs.  MPI is started only when a
 * launcher (mpirun, srun) started the process; otherwise, and in a build
 * without MPI, there is one rank, 0.  */
#ifndef COUETTE_CLI_RANKS_H
#define COUETTE_CLI_RANKS_H

#include <stddef.h>

/* Start MPI when a launcher started this process; 0, or 1 on failure. */
int ranks_start (int *argc, char ***argv);
void ranks_end (void);
int ranks_rank (void);
int ranks_size (void);

/* Each rank's RC and MESSAGE (up to MSG_MAX bytes) to rank 0, into RCS
 * and MSGS (size x MSG_MAX) there; then rank 0's RESULT to every rank,
 * which returns it. */
int ranks_gather (int rc, const char *message, int *rcs, char *msgs, size_t msg_max);
int ranks_share (int result);

/* The sum over the ranks of N doubles and the bytewise maximum of N
 * bytes, in place, on rank 0. */
void ranks_sum (double *v, size_t n);
void ranks_max_bytes (char *v, size_t n);

#endif
