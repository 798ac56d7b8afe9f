/* couette: Chebyshev Gauss-Lobatto collocation (see cheb.h). */
#include <config.h>
#include "kinetic/cheb.h"

#include <math.h>
#include <stdlib.h>

void
cheb_free (cheb_grid *g)
{
  if (!g)
    return;
  free (g->y);
  free (g->d1);
  free (g->d2);
  free (g->weights);
  free (g);
}

/* x_i - x_j on [-1, 1] from the product of sines: no cancellation near
   the ends, where the points cluster */
static double
difference (size_t i, size_t j, size_t N)
{
  return 2.0 * sin (M_PI * (double) (i + j) / (2.0 * N))
         * sin (M_PI * ((double) j - (double) i) / (2.0 * N));
}

static void
first_derivative (size_t N, double scale, double *d)
{
  size_t n = N + 1, i, j;
  for (i = 0; i < n; i++)
    {
      double ci = (i == 0 || i == N) ? 2.0 : 1.0, sum = 0;
      for (j = 0; j < n; j++)
        {
          double cj = (j == 0 || j == N) ? 2.0 : 1.0;
          if (i == j)
            continue;
          d[i * n + j] = (ci / cj) * (((i + j) % 2) ? -1.0 : 1.0)
                         / difference (i, j, N) * scale;
          sum += d[i * n + j];
        }
      /* the rows of an exact derivative sum to zero: the negative-sum
         diagonal keeps that to round-off (Baltensperger and Trummer) */
      d[i * n + i] = -sum;
    }
}

/* Clenshaw-Curtis weights on [-1, 1] (Trefethen, Spectral Methods in
   MATLAB, clencurt), times SCALE */
static void
clenshaw_curtis (size_t N, double scale, double *w)
{
  size_t j, k;
  for (j = 0; j <= N; j++)
    {
      double theta = M_PI * (double) j / (double) N, v = 1.0;
      if (j == 0 || j == N)
        {
          w[j] = scale / ((double) N * N - ((N % 2) ? 0.0 : 1.0));
          continue;
        }
      if (N % 2 == 0)
        {
          v -= cos (N * theta) / ((double) N * N - 1.0);
          for (k = 1; k < N / 2; k++)
            v -= 2.0 * cos (2.0 * k * theta) / (4.0 * k * k - 1.0);
        }
      else
        for (k = 1; k <= (N - 1) / 2; k++)
          v -= 2.0 * cos (2.0 * k * theta) / (4.0 * k * k - 1.0);
      w[j] = scale * 2.0 * v / (double) N;
    }
}

cheb_grid *
cheb_alloc (size_t points, double width, couette_status *status)
{
  cheb_grid *g;
  size_t N = points - 1, n = points, i, j, k;
  if (points < 3 || points > 4097)
    {
      couette_fail (status, COUETTE_EINVAL,
                    "cheb: points = %zu: allowed 3..4097", points);
      return NULL;
    }
  if (!(width > 0) || !isfinite (width))
    {
      couette_fail (status, COUETTE_EINVAL,
                    "cheb: width = %g: allowed > 0", width);
      return NULL;
    }
  g = calloc (1, sizeof *g);
  if (g)
    {
      g->y = malloc (n * sizeof *g->y);
      g->d1 = malloc (n * n * sizeof *g->d1);
      g->d2 = calloc (n * n, sizeof *g->d2);
      g->weights = malloc (n * sizeof *g->weights);
    }
  if (!g || !g->y || !g->d1 || !g->d2 || !g->weights)
    {
      cheb_free (g);
      couette_fail (status, COUETTE_ENOMEM, "cheb: out of memory");
      return NULL;
    }
  g->n = n;
  g->width = width;
  for (j = 0; j < n; j++)
    /* sin form: exactly antisymmetric, y_{N-j} = -y_j */
    g->y[j] = 0.5 * width * sin (M_PI * ((double) N - 2.0 * j) / (2.0 * N));
  first_derivative (N, 2.0 / width, g->d1);
  for (i = 0; i < n; i++)
    for (k = 0; k < n; k++)
      {
        double a = g->d1[i * n + k];
        for (j = 0; j < n; j++)
          g->d2[i * n + j] += a * g->d1[k * n + j];
      }
  clenshaw_curtis (N, 0.5 * width, g->weights);
  return g;
}

double
cheb_interpolate (const cheb_grid *g, const double *f, double y)
{
  size_t j, N = g->n - 1;
  double num = 0, den = 0;
  for (j = 0; j < g->n; j++)
    {
      double wj = ((j % 2) ? -1.0 : 1.0) * ((j == 0 || j == N) ? 0.5 : 1.0),
             dy = y - g->y[j];
      if (dy == 0)
        return f[j];
      num += wj / dy * f[j];
      den += wj / dy;
    }
  return num / den;
}
