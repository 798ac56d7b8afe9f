/* couette: decay rate of an ensemble mean with a jackknife error (see
 * decay.h). */
#include <config.h>
#include "stats/decay.h"

#include <math.h>
#include <stdlib.h>
#include "stats/fit.h"
#include "stats/jackknife.h"

typedef struct
{
  const double *y;
  size_t runs, bins;
  size_t fitted;
  const size_t *which;  /* the fitted bins */
  const double *t;      /* their centres */
  const double *err;    /* their ensemble errors (the weights) */
  double *m;            /* scratch: the means of a subset */
  double *birge;        /* the full fit's Birge factor, when not NULL */
  double *cov11;
} decay_data;

/* Ensemble mean and standard error of bin B over the runs but OMIT;
 * *COUNT runs had a value. */
static void
bin_stats (const double *y, size_t runs, size_t bins, size_t b, size_t omit,
           double *mean, double *err, size_t *count)
{
  double s = 0.0, ss = 0.0;
  size_t c = 0;
  for (size_t r = 0; r < runs; r++)
    {
      double v = y[r * bins + b];
      if (r == omit || isnan (v))
        continue;
      s += v;
      ss += v * v;
      c++;
    }
  *count = c;
  *mean = c > 0 ? s / (double) c : NAN;
  double var = c > 1 ? (ss - (double) c * *mean * *mean) / ((double) c - 1.0)
    : NAN;
  *err = sqrt (fmax (var, 0.0) / (double) c);
}

static int
rate_of (size_t omit, void *data, double *value, couette_status *status)
{
  decay_data *d = data;
  for (size_t k = 0; k < d->fitted; k++)
    {
      double e;
      size_t c;
      bin_stats (d->y, d->runs, d->bins, d->which[k], omit, &d->m[k], &e, &c);
    }
  stats_fit_result f;
  int rc = stats_fit_loglinear (d->t, d->m, d->err, d->fitted, &f, status);
  if (rc)
    return rc;
  *value = -f.c1;
  if (omit == STATS_JACKKNIFE_ALL)
    {
      *d->birge = f.birge;
      *d->cov11 = f.cov11;
    }
  return COUETTE_OK;
}

int
stats_decay (const double *y, size_t runs, size_t bins, const double *t,
             double tmin, stats_decay_result *result, couette_status *status)
{
  if (runs < 2)
    return couette_fail (status, COUETTE_EINVAL,
                         "stats_decay: %zu runs: allowed >= 2", runs);
  size_t *which = malloc (bins * sizeof *which);
  double *buf = malloc (3 * bins * sizeof *buf);
  if (!which || !buf)
    {
      free (which);
      free (buf);
      return couette_fail (status, COUETTE_ENOMEM, "stats_decay: %zu bins",
                           bins);
    }
  double *tc = buf, *err = buf + bins, *m = buf + 2 * bins;
  size_t k = 0;
  result->runs = runs;
  for (size_t b = 0; b < bins; b++)
    {
      double mean, e;
      size_t c;
      bin_stats (y, runs, bins, b, STATS_JACKKNIFE_ALL, &mean, &e, &c);
      if (c < 2 || !(t[b] >= tmin) || !(mean > 3.0 * e) || !(e > 0.0))
        continue;
      if (k == 0)
        {
          result->first = mean;
          result->first_err = e;
          result->t_first = t[b];
        }
      result->last = mean;
      result->last_err = e;
      result->t_last = t[b];
      which[k] = b;
      tc[k] = t[b];
      err[k] = e;
      k++;
    }
  result->bins = k;
  int rc;
  if (k < 3)
    rc = couette_fail (status, COUETTE_ENUMERIC,
                       "stats_decay: %zu bins with t >= %g and a mean above "
                       "3 errors: allowed >= 3", k, tmin);
  else
    {
      double birge = 1.0, cov11 = 0.0;
      decay_data d = { y, runs, bins, k, which, tc, err, m, &birge, &cov11 };
      stats_jackknife_result j;
      rc = stats_jackknife (runs, rate_of, &d, &j, status);
      if (!rc)
        {
          result->rate = j.value;
          result->rate_err = j.err;
          result->rate_unbiased = j.unbiased;
          result->rate_fit_err = sqrt (cov11) * birge;
        }
    }
  free (which);
  free (buf);
  return rc;
}
