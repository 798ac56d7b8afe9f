/* couette: eigenvalues of a small complex general matrix (LAPACKE_zgeev;
 * GSL has no complex non-Hermitian eigensolver).
 *
 * Order: ascending real part; real parts within 1e-12 of the largest
 * |eigenvalue| of each other count as equal and are ordered by ascending
 * imaginary part.
 * With the convention d/dt x = -A x the first eigenvalue is the least
 * stable mode: Re < 0 means unstable. */
#ifndef COUETTE_KINETIC_EIGEN_H
#define COUETTE_KINETIC_EIGEN_H

#include <complex.h>
#include <stddef.h>
#include "status.h"

/* Eigenvalues of the N x N row-major matrix A (not modified) into EVAL,
 * sorted as above.  N <= 16. */
int eigen_values (size_t n, const double complex *a, double complex *eval,
                  couette_status *status);

#endif
