/* couette: eigenvalue scans of the local stability matrix on a JR state.
 *
 * A scan_base freezes the JR state of one parameter set at one y.  The
 * least stable eigenvalue is the first in eigen.h's order (smallest real
 * part); Re < 0 is unstable (d/dt x = -A x).
 *
 * The upper zero along a direction alpha (k = |k| (cos alpha, sin alpha),
 * alpha from the flow direction x, anticlockwise) is the largest |k| at
 * which the least stable real part changes sign; the critical e_n is the
 * e_n at which that zero equals a given |k| (2 pi / L: the longest wave the
 * channel holds). */
#ifndef COUETTE_KINETIC_SCAN_H
#define COUETTE_KINETIC_SCAN_H

#include <complex.h>
#include "kinetic/jr.h"
#include "kinetic/steady.h"
#include "kinetic/hydro.h"
#include "kinetic/stability.h"

/* The base state at one y: the analytic JR state for the dense relations
 * (par.law NULL or constitutive_dense), the steady state of the
 * discretised equations on SCAN_STEADY_POINTS points otherwise. */
typedef struct
{
  jr_params par;
  jr_fields base;
  hydro_model model;
} scan_base;

#define SCAN_STEADY_POINTS 65

/* Grid of the search for the upper zero: log-spaced |k| from
 * SCAN_KMIN_PI pi/L up to pi/sigma (a wavelength of two diameters, the
 * end of hydrodynamics), SCAN_GRID points. */
#define SCAN_KMIN_PI 1e-3
#define SCAN_GRID 160

int scan_base_init (jr_workspace *w, const jr_params *par, double y,
                    scan_base *b, couette_status *status);

/* Sorted eigenvalues of A at (kx, ky). */
int scan_eigenvalues (const scan_base *b, double kx, double ky,
                      double complex ev[STABILITY_N],
                      couette_status *status);

/* Largest |k| along ALPHA where the least stable eigenvalue crosses zero;
 * *K0 = 0 with return 0 when no |k| on the grid is unstable. */
int scan_upper_zero (const scan_base *b, double alpha, double *k0,
                     couette_status *status);

/* The direction of |k| = KABS whose least stable eigenvalue has the
 * smallest real part, searched in [0, pi) (A(-k) is the complex conjugate
 * of A(k), so alpha and alpha + pi have the same real parts). */
int scan_most_unstable_angle (const scan_base *b, double kabs, double *alpha,
                              double *re_min, couette_status *status);

/* e_n in [E_LO, E_HI] at which the upper zero along ALPHA equals K_TARGET
 * (PAR's e_n is ignored). */
int scan_critical_en (jr_workspace *w, const jr_params *par, double y,
                      double alpha, double k_target, double e_lo,
                      double e_hi, double *e_c, couette_status *status);

#endif
