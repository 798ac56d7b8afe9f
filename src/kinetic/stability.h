/* couette: the local linear stability matrix of a frozen base state.
 *
 * A perturbation (drho, du_x, du_y, dT) exp(+i k.r), k = (k_x, k_y) in
 * inverse scene length units, on the base state at one y (its fields and
 * y-derivatives frozen, as in the paper's appendix) evolves as
 *   d/dt x = -A x,
 * so an eigenvalue of A with negative real part is an unstable mode (the
 * paper's sign convention).  Matrices are 4 x 4, row-major, in the order
 * (rho, u_x, u_y, T) (the appendix's rho, u, w, T; its "delta w" is the
 * y-velocity perturbation).
 *
 * stability_matrix linearises hydro_rhs by complex steps: exact to
 * round-off.  stability_matrix_appendix is the appendix of Sasvari,
 * Kertesz, Wolf as printed, with the corrections in doc/errata.md. */
#ifndef COUETTE_KINETIC_STABILITY_H
#define COUETTE_KINETIC_STABILITY_H

#include <complex.h>
#include "kinetic/hydro.h"
#include "kinetic/jr.h"

#define STABILITY_N 4

/* The hydro model of a parameter set: sigma, mass, e_n, relations. */
void stability_model (const jr_params *par, hydro_model *m);

/* The base state at one point as a jet (x-derivatives and u_y vanish). */
void stability_base_jet (const jr_fields *f, hydro_jet *jet);

/* dq/dt of the base state itself (zero for an exact steady state). */
void stability_base_rhs (const hydro_model *m, const jr_fields *f,
                         double complex dqdt[STABILITY_N]);

/* A = -J from the numerical linearisation of hydro_rhs. */
void stability_matrix (const hydro_model *m, const jr_fields *f, double kx,
                       double ky, double complex a[STABILITY_N * STABILITY_N]);

/* A from the appendix formulas (corrected). */
void stability_matrix_appendix (const hydro_model *m, const jr_fields *f,
                                double kx, double ky,
                                double complex a[STABILITY_N * STABILITY_N]);

#endif
