/* couette: block errors by the blocking analysis (see blocks.h). */
#include <config.h>
#include "observe/blocks.h"

#include <math.h>
#include <stdlib.h>
#include "stats/blocking.h"

observe_block_layout
observe_blocks_layout (size_t expected)
{
  observe_block_layout l;
  if (expected < 1)
    expected = 1;
  l.n_blocks = expected < BLOCKS_MAX ? expected : BLOCKS_MAX;
  l.block_len = (expected + l.n_blocks - 1) / l.n_blocks;
  return l;
}

size_t
observe_blocks_of (const observe_block_layout *l, size_t sample)
{
  size_t b = sample / l->block_len;
  return b < l->n_blocks ? b : l->n_blocks - 1;
}

int
observe_blocks_error (const double *values, size_t n, size_t stride,
                      size_t block_len, observe_error *error,
                      couette_status *status)
{
  error->err = error->tau = NAN;
  error->converged = 0;
  double *x = malloc ((n ? n : 1) * sizeof *x);
  if (!x)
    return couette_fail (status, COUETTE_ENOMEM,
                         "block error: no memory for %zu blocks", n);
  size_t used = 0;
  for (size_t i = 0; i < n; i++)
    if (isfinite (values[i * stride]))
      x[used++] = values[i * stride];
  int rc = 0;
  if (used >= 2)
    {
      stats_blocking_workspace *w = stats_blocking_alloc (used, status);
      stats_blocking_result r;
      if (!w)
        rc = status ? status->code : COUETTE_ENOMEM;
      else if (!(rc = stats_blocking (x, used, w, &r, status)))
        {
          double ratio = w->err[0] > 0.0 ? r.err / w->err[0] : 1.0;
          error->err = r.err;
          error->tau = 0.5 * ratio * ratio * (double) block_len;
          error->converged = r.converged;
        }
      stats_blocking_free (w);
    }
  free (x);
  return rc;
}
