/* couette: Chebyshev collocation on the Gauss-Lobatto points of a channel.
 *
 * N + 1 points y_j = (L/2) cos(pi j / N), j = 0..N: y_0 = +L/2 is the
 * upper wall, y_N = -L/2 the lower one, and y_{N-j} = -y_j, so that the
 * reflection y -> -y maps point j to N - j.  d1 and d2 are the first and
 * second differentiation matrices (row-major, (N+1) x (N+1)), exact for
 * polynomials of degree N; weights are the Clenshaw-Curtis quadrature
 * weights, so that sum_j w_j f(y_j) integrates the interpolant of f over
 * [-L/2, L/2] exactly. */
#ifndef COUETTE_KINETIC_CHEB_H
#define COUETTE_KINETIC_CHEB_H

#include <stddef.h>
#include "status.h"

typedef struct
{
  size_t n;          /* number of points, N + 1 */
  double width;      /* L */
  double *y, *d1, *d2, *weights;
} cheb_grid;

/* N + 1 = POINTS >= 3 points on a channel of width WIDTH. */
cheb_grid *cheb_alloc (size_t points, double width, couette_status *status);
void cheb_free (cheb_grid *g);

/* The value at Y of the interpolant through F at the grid's points
 * (barycentric formula, stable for every y in [-L/2, L/2]). */
double cheb_interpolate (const cheb_grid *g, const double *f, double y);

#endif
