/* couette bench (default): what a cache miss costs on this machine.
 *
 * The event-driven engine's large runs touch their memory at random --
 * about 10 MB at N = 1e5 -- so their speed depends less on the code than
 * on where that working set lands: in the last-level cache, if the
 * machine's other processes leave it free, or in main memory.  This
 * benchmark measures it directly, as the time of one dependent load from
 * a random place in working sets of 1 to 64 MiB (a pointer chase along
 * one random cycle through all cache lines, in memory laid out as the
 * engine's), so that the N = 1e5 figure can be read against it. */
#include <config.h>
#include "cli/commands.h"
#include "edmd/hot.h"
#include "clock.h"

#include <gsl/gsl_rng.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>

#define LINE 64

/* Nanoseconds per load over BYTES, chasing LOADS times; negative when
 * out of memory. */
static double
chase (size_t bytes, long loads, gsl_rng *rng)
{
  size_t lines = bytes / LINE;
  size_t *next = edmd_alloc_hot (lines * LINE);
  size_t *order = malloc (lines * sizeof (size_t));
  if (!next || !order)
    {
      free (next);
      free (order);
      return -1;
    }
  /* Sattolo's shuffle: a single cycle through every line */
  for (size_t k = 0; k < lines; k++)
    order[k] = k;
  for (size_t k = lines - 1; k > 0; k--)
    {
      size_t j = gsl_rng_uniform_int (rng, k);
      size_t t = order[k];
      order[k] = order[j];
      order[j] = t;
    }
  const size_t stride = LINE / sizeof (size_t);
  for (size_t k = 0; k < lines; k++)
    next[order[k] * stride] = order[(k + 1) % lines] * stride;
  size_t at = 0;
  for (size_t k = 0; k < lines; k++)   /* touch every page once */
    at = next[at];
  double c0 = clock_cpu_seconds ();
  for (long k = 0; k < loads; k++)
    at = next[at];
  double ns = 1e9 * (clock_cpu_seconds () - c0) / loads;
  /* use the chase's end, so that the loop is not optimised away */
  if (at == (size_t) -1)
    ns = -ns;
  free (next);
  free (order);
  return ns;
}

int
bench_memory (int quick)
{
  static const size_t mib[] = { 1, 4, 8, 16, 64 };
  long loads = quick ? 200000 : 2000000;
  gsl_rng *rng = gsl_rng_alloc (gsl_rng_mt19937);
  if (!rng)
    return 1;
  int rc = 0;
  for (size_t k = 0; k < sizeof mib / sizeof mib[0] && !rc; k++)
    {
      double ns = chase (mib[k] << 20, loads, rng);
      if (ns < 0)
        {
          cli_error ("bench", "memory: out of memory for %zu MiB", mib[k]);
          rc = 1;
        }
      else
        printf ("bench memory MiB=%zu loads=%ld ns_per_load=%.3g\n", mib[k],
                loads, ns);
    }
  fflush (stdout);
  gsl_rng_free (rng);
  return rc;
}
