/* couette: block-averaged standard errors (see blocks.h). */
#include <config.h>
#include "observe/blocks.h"

#include <math.h>

observe_block_layout
observe_blocks_layout (size_t expected)
{
  observe_block_layout l;
  if (expected < 1)
    expected = 1;
  l.n_blocks = expected < BLOCKS_COUNT ? expected : BLOCKS_COUNT;
  l.block_len = (expected + l.n_blocks - 1) / l.n_blocks;
  return l;
}

size_t
observe_blocks_of (const observe_block_layout *l, size_t sample)
{
  size_t b = sample / l->block_len;
  return b < l->n_blocks ? b : l->n_blocks - 1;
}

double
observe_blocks_error (const double *values, size_t n, size_t stride)
{
  double sum = 0.0, sum2 = 0.0;
  size_t used = 0;
  for (size_t i = 0; i < n; i++)
    {
      double v = values[i * stride];
      if (isfinite (v))
        {
          sum += v;
          used++;
        }
    }
  if (used < 2)
    return NAN;
  double mean = sum / (double) used;
  for (size_t i = 0; i < n; i++)
    {
      double v = values[i * stride];
      if (isfinite (v))
        sum2 += (v - mean) * (v - mean);
    }
  return sqrt (sum2 / ((double) used - 1.0) / (double) used);
}
