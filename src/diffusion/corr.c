/* couette: autocorrelation through the FFT (see corr.h). */
#include <config.h>
#include "diffusion/corr.h"

#include <stdlib.h>
#include <string.h>
#include <fftw3.h>

struct corr_plan
{
  size_t n;          /* series length */
  size_t nfft;       /* padded length, >= 2n, of the form 2^a 3^b 5^c */
  double *buf;       /* nfft reals: padded series, then the correlation */
  fftw_complex *spec;/* nfft/2 + 1 coefficients */
  fftw_plan forward, backward;
};

/* The smallest 2^a 3^b 5^c >= N (FFTW is fastest on such sizes). */
static size_t
smooth_size (size_t n)
{
  for (size_t m = n;; m++)
    {
      size_t r = m;
      while (r % 2 == 0) r /= 2;
      while (r % 3 == 0) r /= 3;
      while (r % 5 == 0) r /= 5;
      if (r == 1)
        return m;
    }
}

corr_plan *
corr_plan_alloc (size_t n, couette_status *status)
{
  if (n < 1)
    {
      couette_fail (status, COUETTE_EINVAL, "corr_plan_alloc: series length 0: need >= 1");
      return NULL;
    }
  corr_plan *p = couette_calloc (1, sizeof *p, "corr_plan_alloc", status);
  if (!p)
    return NULL;
  p->n = n;
  p->nfft = smooth_size (2 * n);
  p->buf = fftw_alloc_real (p->nfft);
  p->spec = fftw_alloc_complex (p->nfft / 2 + 1);
  if (p->buf && p->spec)
    {
      p->forward = fftw_plan_dft_r2c_1d ((int) p->nfft, p->buf, p->spec, FFTW_ESTIMATE);
      p->backward = fftw_plan_dft_c2r_1d ((int) p->nfft, p->spec, p->buf, FFTW_ESTIMATE);
    }
  if (!p->forward || !p->backward)
    {
      corr_plan_free (p);
      couette_fail (status, COUETTE_ENOMEM,
                    "corr_plan_alloc: no FFTW plan for length %zu", n);
      return NULL;
    }
  return p;
}

size_t
corr_plan_length (const corr_plan *plan)
{
  return plan->n;
}

void
corr_execute_sum (corr_plan *p, const double *x, double *sum)
{
  memcpy (p->buf, x, p->n * sizeof *x);
  memset (p->buf + p->n, 0, (p->nfft - p->n) * sizeof *p->buf);
  fftw_execute (p->forward);
  for (size_t k = 0; k <= p->nfft / 2; k++)
    {
      double re = p->spec[k][0], im = p->spec[k][1];
      p->spec[k][0] = re * re + im * im;
      p->spec[k][1] = 0.0;
    }
  fftw_execute (p->backward);
  /* FFTW's inverse is unnormalised: it multiplies by nfft. */
  for (size_t m = 0; m < p->n; m++)
    sum[m] = p->buf[m] / (double) p->nfft;
}

void
corr_execute (corr_plan *p, const double *x, double *acf)
{
  corr_execute_sum (p, x, acf);
  for (size_t m = 0; m < p->n; m++)
    acf[m] /= (double) (p->n - m);
}

void
corr_plan_free (corr_plan *p)
{
  if (!p)
    return;
  if (p->forward)
    fftw_destroy_plan (p->forward);
  if (p->backward)
    fftw_destroy_plan (p->backward);
  fftw_free (p->buf);
  fftw_free (p->spec);
  free (p);
}
