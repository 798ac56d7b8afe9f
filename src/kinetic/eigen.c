/* couette: sorted eigenvalues through LAPACKE_zgeev (see eigen.h). */
#include <config.h>
#include "kinetic/eigen.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>
#include <lapacke.h>

#define EIGEN_MAX_N 16
/* real parts closer than this times the largest |eigenvalue| are a tie:
   zgeev is backward stable, so its eigenvalues carry errors of that size */
#define EIGEN_TIE 1e-12

static int
by_real_then_imag (const void *pa, const void *pb)
{
  double complex a = *(const double complex *) pa,
                 b = *(const double complex *) pb;
  if (creal (a) != creal (b))
    return creal (a) < creal (b) ? -1 : 1;
  if (cimag (a) != cimag (b))
    return cimag (a) < cimag (b) ? -1 : 1;
  return 0;
}

int
eigen_values (size_t n, const double complex *a, double complex *eval,
              couette_status *status)
{
  lapack_complex_double work[EIGEN_MAX_N * EIGEN_MAX_N], w[EIGEN_MAX_N];
  lapack_int info;
  size_t i;

  if (n == 0 || n > EIGEN_MAX_N)
    return couette_fail (status, COUETTE_EINVAL,
                         "eigen: matrix order %zu: allowed 1..%d", n,
                         EIGEN_MAX_N);
  for (i = 0; i < n * n; i++)
    if (!isfinite (creal (a[i])) || !isfinite (cimag (a[i])))
      return couette_fail (status, COUETTE_ENUMERIC,
                           "eigen: matrix element %zu is not finite", i);
  memcpy (work, a, n * n * sizeof *work);
  info = LAPACKE_zgeev (LAPACK_ROW_MAJOR, 'N', 'N', (lapack_int) n, work,
                        (lapack_int) n, w, NULL, 1, NULL, 1);
  if (info != 0)
    return couette_fail (status, COUETTE_ENUMERIC,
                         "eigen: zgeev failed (info = %d)", (int) info);
  for (i = 0; i < n; i++)
    eval[i] = w[i];
  qsort (eval, n, sizeof *eval, by_real_then_imag);
  /* a pair whose real parts agree to round-off (e.g. a complex-conjugate
     pair of a real matrix) is a tie: order it by the imaginary part, so
     that round-off does not decide the order */
  {
    double scale = 0;
    for (i = 0; i < n; i++)
      scale = fmax (scale, cabs (eval[i]));
    for (i = 0; i + 1 < n; i++)
      if (fabs (creal (eval[i + 1]) - creal (eval[i])) <= EIGEN_TIE * scale
          && cimag (eval[i]) > cimag (eval[i + 1]))
        {
          double complex tmp = eval[i];
          eval[i] = eval[i + 1];
          eval[i + 1] = tmp;
        }
  }
  return 0;
}
