/* couette: D from the MSD and the VACF (see diffusion.h). */
#include <config.h>
#include "diffusion/diffusion.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>
#include <gsl/gsl_fit.h>

/* The index range [*first, *first + *count) of T inside W. */
static int
select_window (const double *t, size_t n, diffusion_window *w, size_t *first,
               size_t *count, const char *what, couette_status *status)
{
  if (w->from > w->to)
    return couette_fail (status, COUETTE_EINVAL,
                         "%s fit window [%g, %g]: from must not exceed to",
                         what, w->from, w->to);
  size_t i = 0;
  while (i < n && t[i] < w->from)
    i++;
  size_t j = i;
  while (j < n && t[j] <= w->to)
    j++;
  *first = i;
  *count = j - i;
  if (*count < 3)
    return couette_fail (status, COUETTE_EINVAL,
                         "%s fit window [%g, %g] holds %zu lags (measured: %g to %g): "
                         "need >= 3", what, w->from, w->to, *count,
                         n ? t[0] : NAN, n ? t[n - 1] : NAN);
  return 0;
}

/* D from the slope of a straight line through N points: the line is
 * weighted by 1/err^2 (ERR not NULL; covariance as it is) or unweighted
 * (covariance from the scatter, as gsl_fit_linear gives it). */
static int
slope_fit (const double *t, const double *y, const double *err, size_t n,
           double *D, double *D_err, couette_status *status)
{
  double c0, c1, c00, c01, c11, chi2;
  if (err)
    {
      double *w = malloc (n * sizeof *w);
      if (!w)
        return couette_fail (status, COUETTE_ENOMEM, "out of memory");
      for (size_t i = 0; i < n; i++)
        w[i] = err[i] > 0.0 ? 1.0 / (err[i] * err[i]) : 0.0;
      gsl_fit_wlinear (t, 1, w, 1, y, 1, n, &c0, &c1, &c00, &c01, &c11, &chi2);
      free (w);
    }
  else
    gsl_fit_linear (t, 1, y, 1, n, &c0, &c1, &c00, &c01, &c11, &chi2);
  *D = c1 / 2.0;
  *D_err = sqrt (c11) / 2.0;
  return 0;
}

int
diffusion_fit (const double *t, size_t n, const double *msd, const double *msd_err,
               const double *vacf, const double *vacf_err, diffusion_window mw, diffusion_window vw, diffusion_estimate *out,
               couette_status *status)
{
  double t_max = n ? t[n - 1] : 0.0;
  size_t first, count;
  int rc;

  memset (out, 0, sizeof *out);
  if (msd)
    {
      if (isnan (mw.from))
        mw.from = t_max / 2.0;
      if (isnan (mw.to))
        mw.to = t_max;
      if ((rc = select_window (t, n, &mw, &first, &count, "MSD", status))
          || (rc = fit_power (t + first, msd + first, msd_err ? msd_err + first : NULL,
                                 count, &out->msd, status)))
        return rc;
      if ((rc = slope_fit (t + first, msd + first, msd_err ? msd_err + first : NULL,
                           count, &out->D_slope, &out->D_slope_err, status)))
        return rc;
      out->have_msd = 1;
      out->msd_weighted = msd_err != NULL;
      out->msd_window = mw;
      out->msd_points = count;
    }
  if (vacf)
    {
      if (isnan (vw.from))
        vw.from = n ? t[0] : 0.0;
      if (isnan (vw.to))
        vw.to = t_max;
      if ((rc = select_window (t, n, &vw, &first, &count, "VACF", status))
          || (rc = fit_exp (t + first, vacf + first, vacf_err ? vacf_err + first : NULL,
                               count, &out->vacf, status)))
        return rc;
      out->have_vacf = 1;
      out->vacf_weighted = vacf_err != NULL;
      out->vacf_window = vw;
      out->vacf_points = count;
    }
  return 0;
}
