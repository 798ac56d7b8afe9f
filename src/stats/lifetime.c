/* couette: decay to zero against decay to a plateau (see lifetime.h). */
#include <config.h>
#include "stats/lifetime.h"

#include <math.h>
#include <stdlib.h>
#include <gsl/gsl_cdf.h>
#include <stdint.h>

enum { RATE_GRID = 200, GOLDEN_STEPS = 60, BISECTIONS = 60 };
/* the farthest an interval end is looked for, in linear errors of c */
#define FARTHEST 100.0

typedef struct
{
  const double *t, *y, *e;
  size_t n;
  double offset;   /* c held fixed in the profile; 0 for the zero model */
  int plateau;     /* 1: c fitted too */
} problem;

typedef struct
{
  double c, a, chi2, var_c;
} linear_fit;

/* The best amplitudes at RATE, exactly (weighted least squares). */
static linear_fit
fit_at (const problem *p, double rate)
{
  double s1 = 0, sg = 0, sgg = 0, sy = 0, sgy = 0;
  for (size_t i = 0; i < p->n; i++)
    {
      double w = 1.0 / (p->e[i] * p->e[i]);
      double g = exp (-rate * (p->t[i] - p->t[0]));
      double y = p->y[i] - p->offset;
      s1 += w;
      sg += w * g;
      sgg += w * g * g;
      sy += w * y;
      sgy += w * g * y;
    }
  linear_fit f = { p->offset, 0, 0, 0 };
  if (!p->plateau)
    f.a = sgy / sgg;
  else
    {
      double det = s1 * sgg - sg * sg;
      if (det > 1e-12 * s1 * sgg)
        {
          f.c = (sgg * sy - sg * sgy) / det;
          f.a = (s1 * sgy - sg * sy) / det;
          f.var_c = sgg / det;
        }
      else
        {
          /* the exponential is a constant on these times: c alone */
          f.c = sy / s1;
          f.var_c = 1.0 / s1;
        }
    }
  for (size_t i = 0; i < p->n; i++)
    {
      double g = exp (-rate * (p->t[i] - p->t[0]));
      double r = (p->y[i] - f.c - f.a * g) / p->e[i];
      f.chi2 += r * r;
    }
  return f;
}

/* The rate of least chi^2 in [LO, HI]: the log grid, then golden
 * sections between the neighbours of its best point. */
static double
best_rate (const problem *p, double lo, double hi)
{
  double ulo = log (lo), du = (log (hi) - ulo) / (RATE_GRID - 1);
  size_t best = 0;
  double chi_best = INFINITY;
  for (size_t k = 0; k < RATE_GRID; k++)
    {
      double chi = fit_at (p, exp (ulo + du * (double) k)).chi2;
      if (chi < chi_best)
        {
          chi_best = chi;
          best = k;
        }
    }
  double a = ulo + du * (best > 0 ? (double) best - 1 : 0.0);
  double b = ulo + du * (best + 1 < RATE_GRID ? (double) best + 1 : (double) best);
  const double phi = (sqrt (5.0) - 1.0) / 2.0;
  double x1 = b - phi * (b - a), x2 = a + phi * (b - a);
  double f1 = fit_at (p, exp (x1)).chi2, f2 = fit_at (p, exp (x2)).chi2;
  for (int k = 0; k < GOLDEN_STEPS; k++)
    if (f1 < f2)
      {
        b = x2;
        x2 = x1;
        f2 = f1;
        x1 = b - phi * (b - a);
        f1 = fit_at (p, exp (x1)).chi2;
      }
    else
      {
        a = x1;
        x1 = x2;
        f1 = f2;
        x2 = a + phi * (b - a);
        f2 = fit_at (p, exp (x2)).chi2;
      }
  double u = f1 < f2 ? x1 : x2;
  double chi = fmin (f1, f2);
  return chi <= chi_best ? exp (u) : exp (ulo + du * (double) best);
}

/* The profile chi^2 of the plateau at C: the least over a and the rate. */
static double
profile (problem p, double c, double lo, double hi)
{
  p.offset = c;
  p.plateau = 0;
  return fit_at (&p, best_rate (&p, lo, hi)).chi2;
}

/* The end of the interval of C on the side DIR (+1, -1) where the
 * profile exceeds MIN + DELTA; infinite beyond FARTHEST linear errors. */
static double
interval_end (const problem *p, double c, double sigma, double min,
              double delta, int dir, double lo, double hi)
{
  double inner = c, outer = c;
  for (double k = 1.0; ; k *= 2.0)
    {
      if (k > FARTHEST)
        return dir * INFINITY;
      outer = c + dir * k * sigma;
      if (profile (*p, outer, lo, hi) - min >= delta)
        break;
      inner = outer;
    }
  for (int k = 0; k < BISECTIONS; k++)
    {
      double mid = 0.5 * (inner + outer);
      if (profile (*p, mid, lo, hi) - min >= delta)
        outer = mid;
      else
        inner = mid;
    }
  return 0.5 * (inner + outer);
}

/* The fits into R; the intervals of c only with INTERVALS (they cost
 * most of the time, and the jackknife does not use them). */
static int
lifetime_fit (const double *t, const double *y, const double *e, size_t n,
              int intervals, stats_lifetime_result *r, couette_status *status)
{
  if (n < 4)
    return couette_fail (status, COUETTE_EINVAL,
                         "stats_lifetime: %zu points: allowed >= 4", n);
  double spacing = INFINITY;
  for (size_t i = 0; i < n; i++)
    {
      if (!isfinite (t[i]) || !isfinite (y[i]) || !isfinite (e[i]) || !(e[i] > 0))
        return couette_fail (status, COUETTE_EINVAL,
                             "stats_lifetime: point %zu (t = %g, y = %g, err = %g): "
                             "allowed finite values with err > 0", i, t[i], y[i], e[i]);
      if (i > 0 && !(t[i] > t[i - 1]))
        return couette_fail (status, COUETTE_EINVAL,
                             "stats_lifetime: point %zu: t = %g after %g: allowed "
                             "increasing times", i, t[i], t[i - 1]);
      if (i > 0)
        spacing = fmin (spacing, t[i] - t[i - 1]);
    }
  double lo = 0.01 / (t[n - 1] - t[0]), hi = 10.0 / spacing;

  problem zero = { t, y, e, n, 0.0, 0 };
  double rz = best_rate (&zero, lo, hi);
  linear_fit fz = fit_at (&zero, rz);
  r->zero.amp = fz.a;
  r->zero.rate = rz;
  r->zero.chi2 = fz.chi2;
  r->zero.dof = n - 2;
  r->zero.p = gsl_cdf_chisq_Q (fz.chi2, (double) r->zero.dof);

  problem plat = { t, y, e, n, 0.0, 1 };
  double rp = best_rate (&plat, lo, hi);
  linear_fit fp = fit_at (&plat, rp);
  /* nested: the plateau model is never worse than the zero model */
  if (fp.chi2 > fz.chi2)
    {
      fp = fz;
      fp.c = 0.0;
      fp.var_c = fit_at (&plat, rz).var_c;
      rp = rz;
    }
  r->plateau.c = fp.c;
  r->plateau.amp = fp.a;
  r->plateau.rate = rp;
  r->plateau.chi2 = fp.chi2;
  r->plateau.dof = n - 3;
  r->plateau.p = gsl_cdf_chisq_Q (fp.chi2, (double) r->plateau.dof);
  r->plateau.resolved = rp * (t[n - 1] - t[0]) >= 3.0;
  r->points = n;

  r->delta_chi2 = fmax (0.0, fz.chi2 - fp.chi2);
  double s2 = fp.chi2 / (double) r->plateau.dof;
  r->f = s2 > 0 ? r->delta_chi2 / s2 : INFINITY;
  r->p_f = s2 > 0 ? gsl_cdf_fdist_Q (r->f, 1.0, (double) r->plateau.dof) : 0.0;
  r->birge = fmax (1.0, s2);

  if (!intervals)
    return COUETTE_OK;
  double min = fmin (fp.chi2, profile (plat, fp.c, lo, hi));
  double sigma = sqrt (fp.var_c * r->birge);
  r->plateau.c_lo = interval_end (&plat, fp.c, sigma, min, r->birge, -1, lo, hi);
  r->plateau.c_hi = interval_end (&plat, fp.c, sigma, min, r->birge, +1, lo, hi);
  r->plateau.c_lo95 = interval_end (&plat, fp.c, sigma, min, 3.84 * r->birge, -1, lo, hi);
  r->plateau.c_hi95 = interval_end (&plat, fp.c, sigma, min, 3.84 * r->birge, +1, lo, hi);
  return COUETTE_OK;
}

int
stats_lifetime (const double *t, const double *y, const double *e, size_t n,
                stats_lifetime_result *r, couette_status *status)
{
  return lifetime_fit (t, y, e, n, 1, r, status);
}

/* The mean over the runs but OMIT (SIZE_MAX: none) at each time of Y,
 * with its error from their scatter, into MEAN and ERR, and their fit
 * into R. */
static int
fit_runs (const double *t, const double *y, size_t runs, size_t n,
          size_t omit, double *mean, double *err, int intervals,
          stats_lifetime_result *r, couette_status *status)
{
  size_t m = runs - (omit < runs);
  for (size_t i = 0; i < n; i++)
    {
      double s = 0, ss = 0;
      for (size_t k = 0; k < runs; k++)
        if (k != omit)
          s += y[k * n + i];
      mean[i] = s / (double) m;
      for (size_t k = 0; k < runs; k++)
        if (k != omit)
          ss += (y[k * n + i] - mean[i]) * (y[k * n + i] - mean[i]);
      err[i] = sqrt (ss / ((double) m - 1) / (double) m);
    }
  return lifetime_fit (t, mean, err, n, intervals, r, status);
}

/* The jackknife error of the N values THETA (Efron and Tibshirani, ch.
 * 11): sqrt((N - 1) / N sum (theta_i - mean)^2). */
static double
jackknife_err (const double *theta, size_t n)
{
  double s = 0, ss = 0;
  for (size_t i = 0; i < n; i++)
    s += theta[i];
  for (size_t i = 0; i < n; i++)
    ss += (theta[i] - s / (double) n) * (theta[i] - s / (double) n);
  return sqrt ((double) (n - 1) / (double) n * ss);
}

int
stats_lifetime_runs (const double *t, const double *y, size_t runs, size_t n,
                     stats_lifetime_runs_result *r, couette_status *status)
{
  if (runs < 3)
    return couette_fail (status, COUETTE_EINVAL,
                         "stats_lifetime_runs: %zu runs: allowed >= 3", runs);
  double *mean = malloc (n * sizeof *mean), *err = malloc (n * sizeof *err);
  double *theta = malloc (4 * runs * sizeof *theta);
  int rc = COUETTE_OK;
  if (!mean || !err || !theta)
    rc = couette_fail (status, COUETTE_ENOMEM,
                       "stats_lifetime_runs: no memory for %zu runs of %zu times",
                       runs, n);
  if (!rc)
    rc = fit_runs (t, y, runs, n, SIZE_MAX, mean, err, 1, &r->fit, status);
  for (size_t k = 0; k < runs && !rc; k++)
    {
      stats_lifetime_result j;
      rc = fit_runs (t, y, runs, n, k, mean, err, 0, &j, status);
      theta[k] = j.plateau.c;
      theta[runs + k] = j.zero.rate;
      theta[2 * runs + k] = j.plateau.rate;
      theta[3 * runs + k] = j.delta_chi2;
    }
  if (!rc)
    {
      r->c_err = jackknife_err (theta, runs);
      r->zero_rate_err = jackknife_err (theta + runs, runs);
      r->plateau_rate_err = jackknife_err (theta + 2 * runs, runs);
      r->delta_chi2_err = jackknife_err (theta + 3 * runs, runs);
    }
  r->runs = runs;
  free (mean);
  free (err);
  free (theta);
  return rc;
}
