/* couette simulate under mpirun: the members of an ensemble scene divided
 * over the ranks, each rank's a part (ensemble.h) beside the output,
 * merged on rank 0 into the output -- the same file, to the last bit, as
 * one process's.  A rank that fails ends the job with its message and no
 * output; the parts are removed either way. */
#include <config.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>
#include "cli/commands.h"
#include "cli/ranks.h"
#include "cli/simulate_ranks.h"
#include "ensemble.h"

/* OUTPUT.part.R */
static char *
part_path (const char *output, int r)
{
  size_t len = strlen (output) + 32;
  char *p = malloc (len);
  if (p)
    snprintf (p, len, "%s.part.%d", output, r);
  return p;
}

int
simulate_over_ranks (couette_scene *scene, int argc, char **argv,
                     const simulate_options *options)
{
  int rank = ranks_rank (), size = ranks_size ();
  couette_status status;
  couette_status_clear (&status);
  if (!ensemble_wanted (scene) || options->members_end || options->resume)
    {
      if (rank == 0)
        cli_error ("simulate", "mpirun with %d ranks: %s", size,
                   options->resume ? "--resume runs in one process"
                   : options->members_end ? "--members picks the members itself; give "
                     "one or the other"
                   : "only an ensemble scene (observe.ensemble > 1 with msd or vacf) "
                     "is divided over ranks; spread runs with couette sweep");
      return COUETTE_EINVAL;
    }
  size_t M = (size_t) scene->ensemble;
  char **part = calloc ((size_t) size, sizeof *part);
  int rc = part ? 0 : COUETTE_ENOMEM;
  for (int r = 0; r < size && !rc; r++)
    if (!(part[r] = part_path (options->output, r)))
      rc = COUETTE_ENOMEM;
  if (rc)
    couette_fail (&status, rc, "out of memory");
  /* rank R: members M R / K .. M (R + 1) / K - 1; none when K > M */
  simulate_options mine = *options;
  mine.members_first = M * (size_t) rank / (size_t) size;
  mine.members_end = M * (size_t) (rank + 1) / (size_t) size;
  mine.jobs = 1;
  if (!rc && mine.members_end > mine.members_first)
    {
      mine.output = part[rank];
      if (rank != 0)
        mine.progress = PROGRESS_NONE;
      rc = simulate_run (scene, argc, argv, &mine, &status);
      if (rc == COUETTE_ECOLLAPSE)   /* recorded in the part; merge reports it */
        rc = 0;
    }
  int *rcs = rank == 0 ? calloc ((size_t) size, sizeof *rcs) : NULL;
  char *msgs = rank == 0 ? calloc ((size_t) size, COUETTE_STATUS_MSG_MAX) : NULL;
  ranks_gather (rc, status.msg, rcs, msgs, COUETTE_STATUS_MSG_MAX);
  int result = 0;
  if (rank == 0)
    {
      int worst = 0;
      for (int r = 0; r < size; r++)
        if (rcs[r])
          {
            cli_error ("simulate", "rank %d of %d: %s", r, size,
                       msgs + (size_t) r * COUETTE_STATUS_MSG_MAX);
            if (!worst || rcs[r] == COUETTE_EINTERRUPTED)
              worst = rcs[r];
          }
      /* the ranks that held members, in rank order */
      const char **held = calloc ((size_t) size, sizeof *held);
      size_t n = 0;
      for (int r = 0; r < size && held; r++)
        if (M * (size_t) (r + 1) / (size_t) size > M * (size_t) r / (size_t) size)
          held[n++] = part[r];
      if (!worst && held)
        {
          couette_status_clear (&status);
          worst = simulate_merge (held, n, argc, argv, options->output, &status);
          if (worst)
            cli_error ("simulate", "%s", status.msg);
        }
      else if (!worst)
        worst = COUETTE_ENOMEM;
      else
        cli_error ("simulate", "no output written: %s", options->output);
      free (held);
      for (int r = 0; r < size; r++)
        unlink (part[r]);
      result = worst;
    }
  result = ranks_share (result);
  for (int r = 0; part && r < size; r++)
    free (part[r]);
  free (part);
  free (rcs);
  free (msgs);
  return result;
}
