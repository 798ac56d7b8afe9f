/* couette: power-law and exponential fits (see fits.h). */
#include <config.h>
#include "diffusion/fits.h"

#include <math.h>
#include <stdlib.h>
#include <gsl/gsl_blas.h>
#include <gsl/gsl_errno.h>
#include <gsl/gsl_fit.h>
#include <gsl/gsl_multifit_nlinear.h>

typedef enum { MODEL_POWER, MODEL_EXP } fit_model;

typedef struct
{
  fit_model model;
  const double *t, *y;
  size_t n;
} fit_points;

/* Model value and its gradient in the two parameters P. */
static double
model_eval (fit_model model, const double *p, double t, double grad[2])
{
  if (model == MODEL_POWER)
    {
      /* 2 D t^b */
      double tb = pow (t, p[1]);
      grad[0] = 2.0 * tb;
      grad[1] = 2.0 * p[0] * tb * log (t);
      return 2.0 * p[0] * tb;
    }
  /* A exp(-t/tau) */
  double e = exp (-t / p[1]);
  grad[0] = e;
  grad[1] = p[0] * e * t / (p[1] * p[1]);
  return p[0] * e;
}

static int
residuals (const gsl_vector *x, void *data, gsl_vector *f)
{
  const fit_points *d = data;
  double p[2] = { gsl_vector_get (x, 0), gsl_vector_get (x, 1) }, g[2];
  for (size_t i = 0; i < d->n; i++)
    gsl_vector_set (f, i, model_eval (d->model, p, d->t[i], g) - d->y[i]);
  return GSL_SUCCESS;
}

static int
jacobian (const gsl_vector *x, void *data, gsl_matrix *J)
{
  const fit_points *d = data;
  double p[2] = { gsl_vector_get (x, 0), gsl_vector_get (x, 1) }, g[2];
  for (size_t i = 0; i < d->n; i++)
    {
      model_eval (d->model, p, d->t[i], g);
      gsl_matrix_set (J, i, 0, g[0]);
      gsl_matrix_set (J, i, 1, g[1]);
    }
  return GSL_SUCCESS;
}

typedef struct
{
  double p[2], err[2], cov01;
  double chi2;
  size_t dof;
} fit_solution;

/* Nonlinear least squares of D's model from the start P0.  W (NULL for
 * equal weights) holds 1/err^2. */
static int
fit_nonlinear (const fit_points *d, const double *w, const double p0[2],
               fit_solution *s, couette_status *status)
{
  const gsl_multifit_nlinear_type *type = gsl_multifit_nlinear_trust;
  gsl_multifit_nlinear_parameters params = gsl_multifit_nlinear_default_parameters ();
  gsl_multifit_nlinear_fdf fdf = { residuals, jacobian, NULL, d->n, 2, (void *) d,
                                   0, 0, 0 };
  gsl_multifit_nlinear_workspace *work = gsl_multifit_nlinear_alloc (type, &params, d->n, 2);
  gsl_matrix *covar = gsl_matrix_alloc (2, 2);
  int rc = 0, info;

  if (!work || !covar)
    {
      rc = couette_fail (status, COUETTE_ENOMEM, "fit: out of memory");
      goto done;
    }
  gsl_vector_const_view x0 = gsl_vector_const_view_array (p0, 2);
  if (w)
    {
      gsl_vector_const_view wv = gsl_vector_const_view_array (w, d->n);
      gsl_multifit_nlinear_winit (&x0.vector, &wv.vector, &fdf, work);
    }
  else
    gsl_multifit_nlinear_init (&x0.vector, &fdf, work);

  int gsl_rc = gsl_multifit_nlinear_driver (500, 1e-10, 1e-10, 1e-12, NULL, NULL,
                                            &info, work);
  if (gsl_rc != GSL_SUCCESS)
    {
      rc = couette_fail (status, COUETTE_ENUMERIC,
                         "fit: least squares did not converge (%s) from start (%g, %g)",
                         gsl_strerror (gsl_rc), p0[0], p0[1]);
      goto done;
    }

  gsl_matrix *J = gsl_multifit_nlinear_jac (work);
  gsl_multifit_nlinear_covar (J, 0.0, covar);
  /* With weights the residual vector is already sqrt(w) (f - y). */
  gsl_vector *f = gsl_multifit_nlinear_residual (work);
  gsl_blas_ddot (f, f, &s->chi2);
  s->dof = d->n - 2;
  double scale = w ? 1.0 : s->chi2 / (double) s->dof;
  for (int i = 0; i < 2; i++)
    {
      s->p[i] = gsl_vector_get (gsl_multifit_nlinear_position (work), i);
      s->err[i] = sqrt (scale * gsl_matrix_get (covar, i, i));
    }
  s->cov01 = scale * gsl_matrix_get (covar, 0, 1);

done:
  gsl_multifit_nlinear_free (work);
  gsl_matrix_free (covar);
  return rc;
}

/* Weights 1/err^2 of the points kept, or NULL without errors. */
static int
make_weights (const double *err, const size_t *keep, size_t n, double **w,
              couette_status *status)
{
  *w = NULL;
  if (!err)
    return 0;
  *w = malloc (n * sizeof **w);
  if (!*w)
    return couette_fail (status, COUETTE_ENOMEM, "fit: out of memory");
  for (size_t i = 0; i < n; i++)
    {
      double e = err[keep[i]];
      if (!(e > 0.0) || !isfinite (e))
        return couette_fail (status, COUETTE_EINVAL,
                             "fit: error of point %zu is %g: need > 0", keep[i], e);
      (*w)[i] = 1.0 / (e * e);
    }
  return 0;
}

/* Start values from a straight-line fit of log y against X (log t for the
 * power law, t for the exponential) over the points with y > 0, weighted
 * by y^2 since noise of size s on y is noise of size s/y on log y. */
static int
log_linear_start (const double *x, const double *y, size_t n,
                  double *intercept, double *slope)
{
  double *lx = malloc (n * sizeof *lx), *ly = malloc (n * sizeof *ly);
  double *w = malloc (n * sizeof *w);
  size_t m = 0;
  int ok = 0;
  if (lx && ly && w)
    {
      for (size_t i = 0; i < n; i++)
        if (y[i] > 0.0)
          {
            lx[m] = x[i];
            ly[m] = log (y[i]);
            w[m] = y[i] * y[i];
            m++;
          }
      double c00, c01, c11, chisq;
      ok = m >= 2 && gsl_fit_wlinear (lx, 1, w, 1, ly, 1, m, intercept, slope,
                                      &c00, &c01, &c11, &chisq) == GSL_SUCCESS;
    }
  free (lx);
  free (ly);
  free (w);
  return ok;
}

int
fit_power (const double *t, const double *msd, const double *err, size_t n,
           fit_power_result *r, couette_status *status)
{
  size_t *keep = malloc ((n ? n : 1) * sizeof *keep);
  double *tk = malloc ((n ? n : 1) * sizeof *tk), *yk = malloc ((n ? n : 1) * sizeof *yk);
  double *w = NULL, *logt = NULL;
  size_t m = 0;
  int rc = 0;

  if (!keep || !tk || !yk)
    {
      rc = couette_fail (status, COUETTE_ENOMEM, "fit_power: out of memory");
      goto done;
    }
  for (size_t i = 0; i < n; i++)
    if (t[i] > 0.0)
      {
        keep[m] = i;
        tk[m] = t[i];
        yk[m] = msd[i];
        m++;
      }
  if (m < 3)
    {
      rc = couette_fail (status, COUETTE_EINVAL,
                         "fit_power: %zu points with t > 0: need >= 3", m);
      goto done;
    }
  if ((rc = make_weights (err, keep, m, &w, status)))
    goto done;

  double p0[2] = { 0.0, 1.0 }, a, b;
  logt = malloc (m * sizeof *logt);
  if (!logt)
    {
      rc = couette_fail (status, COUETTE_ENOMEM, "fit_power: out of memory");
      goto done;
    }
  for (size_t i = 0; i < m; i++)
    logt[i] = log (tk[i]);
  if (log_linear_start (logt, yk, m, &a, &b))
    {
      p0[0] = exp (a) / 2.0;
      p0[1] = b;
    }
  else
    p0[0] = yk[m - 1] / (2.0 * tk[m - 1]);

  fit_points d = { MODEL_POWER, tk, yk, m };
  fit_solution s;
  if ((rc = fit_nonlinear (&d, w, p0, &s, status)))
    {
      couette_context (status, "fit_power (2 D t^b): ");
      goto done;
    }
  r->D = s.p[0];
  r->D_err = s.err[0];
  r->b = s.p[1];
  r->b_err = s.err[1];
  r->chi2 = s.chi2;
  r->dof = s.dof;
  r->diffusive = fabs (r->b - 1.0) <= FIT_DIFFUSIVE_TOL;
  if (r->diffusive)
    {
      /* msd = c1 t with c1 = 2 D.  gsl_fit_mul scales cov11 by the
       * scatter; gsl_fit_wmul takes the weights as exact. */
      double c1, cov11, sumsq;
      if (w)
        gsl_fit_wmul (tk, 1, w, 1, yk, 1, m, &c1, &cov11, &sumsq);
      else
        gsl_fit_mul (tk, 1, yk, 1, m, &c1, &cov11, &sumsq);
      r->D = c1 / 2.0;
      r->D_err = sqrt (cov11) / 2.0;
      r->chi2 = sumsq;
      r->dof = m - 1;
    }

done:
  free (keep);
  free (tk);
  free (yk);
  free (w);
  free (logt);
  return rc;
}

int
fit_exp (const double *t, const double *c, const double *err, size_t n,
         fit_exp_result *r, couette_status *status)
{
  size_t *keep = malloc ((n ? n : 1) * sizeof *keep);
  double *w = NULL;
  int rc = 0;

  if (!keep)
    return couette_fail (status, COUETTE_ENOMEM, "fit_exp: out of memory");
  if (n < 3)
    {
      rc = couette_fail (status, COUETTE_EINVAL, "fit_exp: %zu points: need >= 3", n);
      goto done;
    }
  for (size_t i = 0; i < n; i++)
    keep[i] = i;
  if ((rc = make_weights (err, keep, n, &w, status)))
    goto done;

  double p0[2], a, b;
  if (log_linear_start (t, c, n, &a, &b) && b < 0.0)
    {
      p0[0] = exp (a);
      p0[1] = -1.0 / b;
    }
  else
    {
      p0[0] = c[0];
      p0[1] = (t[n - 1] - t[0]) / 2.0;
    }

  fit_points d = { MODEL_EXP, t, c, n };
  fit_solution s;
  if ((rc = fit_nonlinear (&d, w, p0, &s, status)))
    {
      couette_context (status, "fit_exp (A exp(-t/tau)): ");
      goto done;
    }
  r->A = s.p[0];
  r->A_err = s.err[0];
  r->tau = s.p[1];
  r->tau_err = s.err[1];
  r->cov_A_tau = s.cov01;
  r->chi2 = s.chi2;
  r->dof = s.dof;
  r->D = r->A * r->tau;
  /* var(A tau) = tau^2 var(A) + A^2 var(tau) + 2 A tau cov(A, tau) */
  double var = r->tau * r->tau * r->A_err * r->A_err
               + r->A * r->A * r->tau_err * r->tau_err
               + 2.0 * r->A * r->tau * r->cov_A_tau;
  r->D_err = sqrt (var > 0.0 ? var : 0.0);

done:
  free (keep);
  free (w);
  return rc;
}
