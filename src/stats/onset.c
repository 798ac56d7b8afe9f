/* couette: onset of a lasting departure from zero (see onset.h). */
#include <config.h>
#include "stats/onset.h"

#include <math.h>
#include <stdlib.h>

int
stats_onset (const double *x, size_t n, size_t block, size_t hold,
             double level, stats_onset_result *r, couette_status *status)
{
  if (block < 1 || hold < 1 || !(level > 0))
    return couette_fail (status, COUETTE_EINVAL,
                         "stats_onset: block %zu, hold %zu, level %g: allowed "
                         "block >= 1, hold >= 1, level > 0", block, hold, level);
  size_t blocks = n / block;
  if (blocks < hold + 1)
    return couette_fail (status, COUETTE_EINVAL,
                         "stats_onset: %zu rows make %zu blocks of %zu: allowed "
                         "at least hold + 1 = %zu blocks", n, blocks, block,
                         hold + 1);
  double *m = malloc (blocks * sizeof *m);
  if (!m)
    return couette_fail (status, COUETTE_ENOMEM, "stats_onset: out of memory");
  for (size_t j = 0; j < blocks; j++)
    {
      double s = 0;
      for (size_t i = j * block; i < (j + 1) * block; i++)
        s += x[i];
      m[j] = s / (double) block;
    }
  double d2 = 0;
  for (size_t j = 0; j + 1 < blocks; j++)
    d2 += (m[j + 1] - m[j]) * (m[j + 1] - m[j]);
  r->sigma = sqrt (d2 / (2.0 * (double) (blocks - 1)));
  r->blocks = blocks;
  r->found = 0;
  if (!isfinite (r->sigma))
    {
      free (m);
      return couette_fail (status, COUETTE_EINVAL,
                           "stats_onset: the series is not finite");
    }
  double bar = level * r->sigma;
  size_t run = 0;
  for (size_t j = 0; j < blocks && !r->found; j++)
    {
      int side = m[j] > 0 ? 1 : -1;
      if (fabs (m[j]) > bar && (run == 0 || side == r->side))
        run++;
      else
        run = fabs (m[j]) > bar ? 1 : 0;
      r->side = side;
      if (run == hold)
        {
          r->found = 1;
          r->block = j + 1 - hold;
          r->level = 0;
          for (size_t k = r->block; k <= j; k++)
            r->level += m[k] / (double) hold;
        }
    }
  free (m);
  return 0;
}
