/* couette: MPI ranks (see ranks.h). */
#include <config.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include "cli/ranks.h"
#ifdef HAVE_MPI
#include <mpi.h>
#endif

#ifdef HAVE_MPI
static int started, rank, size = 1;

/* Set by mpirun (OpenMPI), by PMI (MPICH, Slurm) or PMIx launchers. */
static int
launched (void)
{
  return getenv ("OMPI_COMM_WORLD_SIZE") || getenv ("PMI_SIZE") || getenv ("PMIX_RANK");
}

int
ranks_start (int *argc, char ***argv)
{
  if (!launched ())
    return 0;
  if (MPI_Init (argc, argv) != MPI_SUCCESS)
    return 1;
  started = 1;
  MPI_Comm_rank (MPI_COMM_WORLD, &rank);
  MPI_Comm_size (MPI_COMM_WORLD, &size);
  return 0;
}

void
ranks_end (void)
{
  if (started)
    MPI_Finalize ();
  started = 0;
}

int
ranks_rank (void)
{
  return rank;
}

int
ranks_size (void)
{
  return size;
}

/* One rank: the collectives below are copies or nothing. */
static int
ranks_gather_one (int rc, const char *message, int *rcs, char *msgs, size_t msg_max)
{
  rcs[0] = rc;
  snprintf (msgs, msg_max, "%s", message);
  return 0;
}

int
ranks_gather (int rc, const char *message, int *rcs, char *msgs, size_t msg_max)
{
  if (!started)
    return ranks_gather_one (rc, message, rcs, msgs, msg_max);
  char *mine = calloc (1, msg_max);
  if (mine)
    strncpy (mine, message, msg_max - 1);
  MPI_Gather (&rc, 1, MPI_INT, rcs, 1, MPI_INT, 0, MPI_COMM_WORLD);
  MPI_Gather (mine ? mine : "", (int) msg_max, MPI_CHAR, msgs, (int) msg_max, MPI_CHAR, 0,
              MPI_COMM_WORLD);
  free (mine);
  return 0;
}

int
ranks_share (int result)
{
  if (!started)
    return result;
  MPI_Bcast (&result, 1, MPI_INT, 0, MPI_COMM_WORLD);
  return result;
}

void
ranks_sum (double *v, size_t n)
{
  if (started)
    MPI_Reduce (rank ? v : MPI_IN_PLACE, v, (int) n, MPI_DOUBLE, MPI_SUM, 0, MPI_COMM_WORLD);
}

void
ranks_max_bytes (char *v, size_t n)
{
  if (started)
    MPI_Reduce (rank ? v : MPI_IN_PLACE, v, (int) n, MPI_UNSIGNED_CHAR, MPI_MAX, 0,
              MPI_COMM_WORLD);
}
#else
int
ranks_start (int *argc, char ***argv)
{
  (void) argc, (void) argv;
  return 0;
}

void
ranks_end (void)
{
}

int
ranks_rank (void)
{
  return 0;
}

int
ranks_size (void)
{
  return 1;
}

int
ranks_gather (int rc, const char *message, int *rcs, char *msgs, size_t msg_max)
{
  rcs[0] = rc;
  snprintf (msgs, msg_max, "%s", message);
  return 0;
}

int
ranks_share (int result)
{
  return result;
}

void
ranks_sum (double *v, size_t n)
{
  (void) v, (void) n;
}

void
ranks_max_bytes (char *v, size_t n)
{
  (void) v, (void) n;
}
#endif
