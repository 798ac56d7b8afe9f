/* couette: blocking analysis of the error of a mean (see blocking.h). */
#include <config.h>
#include "stats/blocking.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>
#include "stats/mean.h"

/* Levels of a series of NMAX values that keep at least two. */
static size_t
max_levels (size_t nmax)
{
  size_t k = 0;
  for (size_t m = nmax; m >= 2; m /= 2)
    k++;
  return k;
}

stats_blocking_workspace *
stats_blocking_alloc (size_t nmax, couette_status *status)
{
  if (nmax < 2)
    {
      couette_fail (status, COUETTE_EINVAL,
                    "stats_blocking_alloc: nmax = %zu: allowed >= 2", nmax);
      return NULL;
    }
  stats_blocking_workspace *w = calloc (1, sizeof *w);
  size_t L = max_levels (nmax);
  if (w)
    {
      w->nmax = nmax;
      w->blocks = malloc (L * sizeof *w->blocks);
      w->err = malloc (L * sizeof *w->err);
      w->err_err = malloc (L * sizeof *w->err_err);
      w->work = malloc (nmax * sizeof *w->work);
    }
  if (!w || !w->blocks || !w->err || !w->err_err || !w->work)
    {
      stats_blocking_free (w);
      couette_fail (status, COUETTE_ENOMEM,
                    "stats_blocking_alloc: no memory for %zu values", nmax);
      return NULL;
    }
  return w;
}

void
stats_blocking_free (stats_blocking_workspace *w)
{
  if (!w)
    return;
  free (w->blocks);
  free (w->err);
  free (w->err_err);
  free (w->work);
  free (w);
}

int
stats_blocking (const double *x, size_t n, stats_blocking_workspace *w,
                stats_blocking_result *result, couette_status *status)
{
  if (n < 2 || n > w->nmax)
    return couette_fail (status, COUETTE_EINVAL,
                         "stats_blocking: %zu values: allowed 2..%zu", n,
                         w->nmax);
  int rc = stats_mean_finite ("stats_blocking", x, n, &result->mean, status);
  if (rc)
    return rc;
  memcpy (w->work, x, n * sizeof *x);

  size_t m = n, k = 0;
  while (m >= 2)
    {
      double mu = 0.0, v = 0.0;
      for (size_t i = 0; i < m; i++)
        mu += w->work[i];
      mu /= (double) m;
      for (size_t i = 0; i < m; i++)
        v += (w->work[i] - mu) * (w->work[i] - mu);
      w->blocks[k] = m;
      w->err[k] = sqrt (v / ((double) m * (double) (m - 1)));
      w->err_err[k] = w->err[k] / sqrt (2.0 * (double) (m - 1));
      for (size_t i = 0; i + 1 < m; i += 2)
        w->work[i / 2] = 0.5 * (w->work[i] + w->work[i + 1]);
      m /= 2;
      k++;
    }
  w->levels = k;

  size_t deepest = 0;
  result->converged = 0;
  for (size_t j = 0; j < w->levels; j++)
    {
      if (w->blocks[j] < STATS_BLOCKING_MIN_BLOCKS)
        break;
      deepest = j;
      double B = ldexp (1.0, (int) j);
      double r = w->err[0] > 0.0 ? w->err[j] / w->err[0] : 1.0;
      if (B * B * B > 2.0 * (double) n * r * r * r * r)
        {
          result->converged = 1;
          break;
        }
    }
  result->level = deepest;
  result->blocks = w->blocks[deepest];
  result->err = w->err[deepest];
  result->err_err = w->err_err[deepest];
  return COUETTE_OK;
}
