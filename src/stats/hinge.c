/* couette: two-segment fit with a profile-likelihood knee (see hinge.h). */
#include <config.h>
#include "stats/hinge.h"

#include <math.h>
#include <stdlib.h>
#include <gsl/gsl_fit.h>

stats_hinge_workspace *
stats_hinge_alloc (size_t nmax, couette_status *status)
{
  stats_hinge_workspace *w = calloc (1, sizeof *w);
  if (w)
    {
      w->nmax = nmax;
      w->arg = malloc (nmax * sizeof *w->arg);
      w->w = malloc (nmax * sizeof *w->w);
    }
  if (!w || !w->arg || !w->w)
    {
      stats_hinge_free (w);
      couette_fail (status, COUETTE_ENOMEM,
                    "stats_hinge_alloc: no memory for %zu points", nmax);
      return NULL;
    }
  return w;
}

void
stats_hinge_free (stats_hinge_workspace *w)
{
  if (!w)
    return;
  free (w->arg);
  free (w->w);
  free (w);
}

typedef struct
{
  double a, s, cov_aa, cov_ss, chi2;
} hinge_fit;

/* The fit at knee K; 0 when K has fewer than two points on a side or the
 * fit is singular. */
static int
fit_at (const double *x, const double *y, size_t n, stats_hinge_side side,
        double k, stats_hinge_workspace *w, hinge_fit *f)
{
  size_t below = 0, above = 0;
  for (size_t i = 0; i < n; i++)
    {
      below += x[i] < k;
      above += x[i] > k;
      if (side == STATS_HINGE_BELOW)
        w->arg[i] = k > x[i] ? k - x[i] : 0.0;
      else
        w->arg[i] = x[i] > k ? -(x[i] - k) : 0.0;
    }
  if (below < 2 || above < 2)
    return 0;
  double cov_as;
  if (gsl_fit_wlinear (w->arg, 1, w->w, 1, y, 1, n, &f->a, &f->s, &f->cov_aa,
                       &cov_as, &f->cov_ss, &f->chi2))
    return 0;
  return isfinite (f->chi2);
}

int
stats_hinge (const double *x, const double *y, const double *err, size_t n,
             stats_hinge_side side, double step, stats_hinge_workspace *w,
             stats_hinge_result *result, couette_status *status)
{
  if (n < 5 || n > w->nmax)
    return couette_fail (status, COUETTE_EINVAL,
                         "stats_hinge: %zu points: allowed 5..%zu", n, w->nmax);
  if (!(step > 0.0) || !isfinite (step))
    return couette_fail (status, COUETTE_EINVAL,
                         "stats_hinge: step = %g: allowed > 0", step);
  double lo = INFINITY, hi = -INFINITY;
  for (size_t i = 0; i < n; i++)
    {
      if (!isfinite (x[i]) || !isfinite (y[i]) || !(err[i] > 0.0)
          || !isfinite (err[i]))
        return couette_fail (status, COUETTE_EINVAL,
                             "stats_hinge: point %zu (%g, %g +- %g): allowed "
                             "finite numbers, error > 0", i, x[i], y[i],
                             err[i]);
      w->w[i] = 1.0 / (err[i] * err[i]);
      lo = fmin (lo, x[i]);
      hi = fmax (hi, x[i]);
    }
  size_t grid = (size_t) floor ((hi - lo) / step + 1e-9) + 1;
  hinge_fit f, best = { 0 };
  double kbest = NAN, kfirst = NAN, klast = NAN;
  for (size_t j = 0; j < grid; j++)
    {
      double k = lo + step * (double) j;
      if (!fit_at (x, y, n, side, k, w, &f))
        continue;
      if (isnan (kfirst))
        kfirst = k;
      klast = k;
      if (isnan (kbest) || f.chi2 < best.chi2)
        {
          best = f;
          kbest = k;
        }
    }
  if (isnan (kbest))
    return couette_fail (status, COUETTE_ENUMERIC,
                         "stats_hinge: no knee on the grid %g..%g (step %g) "
                         "has two points on each side", lo, hi, step);
  result->dof = n - 3;
  double scale = best.chi2 > (double) result->dof
    ? best.chi2 / (double) result->dof : 1.0;
  result->knee_lo = result->knee_hi = kbest;
  for (size_t j = 0; j < grid; j++)
    {
      double k = lo + step * (double) j;
      if (fit_at (x, y, n, side, k, w, &f) && f.chi2 <= best.chi2 + scale)
        {
          result->knee_lo = fmin (result->knee_lo, k);
          result->knee_hi = fmax (result->knee_hi, k);
        }
    }
  result->knee = kbest;
  result->bounded = result->knee_lo > kfirst && result->knee_hi < klast;
  result->plateau = best.a;
  result->plateau_err = sqrt (best.cov_aa * scale);
  result->slope = best.s;
  result->slope_err = sqrt (best.cov_ss * scale);
  result->chi2 = best.chi2;
  return COUETTE_OK;
}
