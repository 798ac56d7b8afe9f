/* couette: mean square displacement through the FFT (see msd.h). */
#include <config.h>
#include "diffusion/msd.h"
#include "diffusion/corr.h"

#include <stdlib.h>

struct msd_plan
{
  size_t n;
  corr_plan *corr;
  double *detrended;   /* x'[k] */
  double *s2;          /* autocorrelation of x' */
  double *drift;       /* mean displacement of x' per lag */
};

msd_plan *
msd_plan_alloc (size_t n, couette_status *status)
{
  msd_plan *p = couette_calloc (1, sizeof *p, "msd_plan_alloc", status);
  if (!p)
    return NULL;
  p->n = n;
  p->corr = corr_plan_alloc (n, status);
  if (!p->corr)
    {
      msd_plan_free (p);
      return NULL;
    }
  p->detrended = malloc (n * sizeof *p->detrended);
  p->s2 = malloc (n * sizeof *p->s2);
  p->drift = malloc (n * sizeof *p->drift);
  if (!p->detrended || !p->s2 || !p->drift)
    {
      msd_plan_free (p);
      couette_fail (status, COUETTE_ENOMEM, "msd_plan_alloc: out of memory");
      return NULL;
    }
  return p;
}

void
msd_displacement (size_t n, const double *x, double *mean)
{
  /* Sums of x - x[0]: displacements do not depend on the origin, and the
   * smaller terms lose less to round-off. */
  double total = 0.0;
  for (size_t k = 0; k < n; k++)
    total += x[k] - x[0];
  /* At lag m: lead = sum_{k=m}^{n-1} x[k] (the later ends of the pairs),
   * tail = sum_{k=0}^{n-1-m} x[k] (the earlier ends). */
  double lead = total, tail = total;
  for (size_t m = 0; m < n; m++)
    {
      mean[m] = (lead - tail) / (double) (n - m);
      lead -= x[m] - x[0];
      tail -= x[n - 1 - m] - x[0];
    }
}

void
msd_execute (msd_plan *p, const double *x, double *msd)
{
  size_t n = p->n;
  double slope = n > 1 ? (x[n - 1] - x[0]) / (double) (n - 1) : 0.0;
  double q = 0.0;

  for (size_t k = 0; k < n; k++)
    {
      p->detrended[k] = (x[k] - x[0]) - slope * (double) k;
      q += 2.0 * p->detrended[k] * p->detrended[k];
    }
  corr_execute (p->corr, p->detrended, p->s2);
  msd_displacement (n, p->detrended, p->drift);

  msd[0] = 0.0;
  for (size_t m = 1; m < n; m++)
    {
      double a = p->detrended[m - 1], b = p->detrended[n - m];
      q -= a * a + b * b;
      double s1 = q / (double) (n - m);
      double lag = slope * (double) m;
      msd[m] = s1 - 2.0 * p->s2[m] + 2.0 * lag * p->drift[m] + lag * lag;
    }
}

void
msd_plan_free (msd_plan *p)
{
  if (!p)
    return;
  corr_plan_free (p->corr);
  free (p->detrended);
  free (p->s2);
  free (p->drift);
  free (p);
}
