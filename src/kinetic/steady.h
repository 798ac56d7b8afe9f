/* couette: the exact steady state of the discretised channel equations.
 *
 * Unknowns on the Chebyshev points of the channel (cheb.h): nu(y), u(y)
 * (u_x; u_y = 0), T(y), and the normal stress P_yy.  Equations, from the
 * right-hand side of hydro.h with d/dx = 0 and u_y = 0:
 *   p(nu, T) = P_yy at every point (y-momentum: P_yy is constant, and in
 *              a steady parallel flow it is the pressure),
 *   dP_xy/dy = 0 and the energy balance at the interior points,
 *   the tangential-momentum and energy conditions of wall.h at each wall,
 *   the mean of nu over the width equal to the area fraction (the one
 *   condition that fixes P_yy; there is no condition on nu at a wall).
 * Newton's method with the analytic Jacobian (pointwise complex-step
 * partials of hydro_rhs and of the wall conditions, times the
 * differentiation matrices) and LAPACKE_dgesvx, which equilibrates rows
 * and columns and estimates the condition number. */
#ifndef COUETTE_KINETIC_STEADY_H
#define COUETTE_KINETIC_STEADY_H

#include <stddef.h>
#include "kinetic/cheb.h"
#include "kinetic/hydro.h"
#include "kinetic/jr.h"
#include "status.h"

/* A channel: the gas, its walls and how much of it there is. */
typedef struct
{
  hydro_model model;      /* sigma, mass, e_n, constitutive relations */
  double width;           /* L: walls at y = +-L/2 */
  double theta;           /* bumpiness angle of both walls */
  double wall_u;          /* upper wall at +U, lower at -U */
  double area_fraction;   /* mean of nu over the width */
} steady_problem;

typedef struct
{
  size_t n;                /* points */
  double *y, *nu, *u, *T;  /* y_j = (L/2) cos(pi j / (n - 1)) */
  double normal_stress;    /* P_yy */
  double shear_stress;     /* -P_xy (> 0 for U > 0), constant */
  double residual_max;     /* largest scaled residual of the equations */
  double rcond;            /* reciprocal condition number of the Jacobian */
  double asymmetry;        /* <y> / (L/2), <y> weighted by nu */
  int iterations;          /* Newton iterations */
} steady_state;

typedef struct steady_workspace steady_workspace;

/* POINTS >= 5 Chebyshev points. */
steady_workspace *steady_alloc (size_t points, couette_status *status);
void steady_free (steady_workspace *w);

/* The grid of the last problem solved or guessed (NULL before). */
const cheb_grid *steady_grid (const steady_workspace *w);

/* The grid for P's width (made when it changes); NULL on failure. */
const cheb_grid *steady_grid_for (steady_workspace *w, const steady_problem *p,
                                  couette_status *status);

steady_state *steady_state_alloc (size_t points, couette_status *status);
void steady_state_free (steady_state *s);
void steady_state_copy (steady_state *dst, const steady_state *src);

/* The problem of a JR parameter set, with constitutive relations LAW
 * (PAR's own law is not read). */
void steady_problem_from_jr (const jr_params *par,
                             const constitutive_type *law,
                             steady_problem *p);

/* Check P; a message names the offending value and the allowed range. */
int steady_problem_check (const steady_problem *p, couette_status *status);

/* The analytic JR state of P (dense relations, leading order in
 * sigma / L) on the grid, as a starting guess. */
int steady_guess_jr (steady_workspace *w, const steady_problem *p,
                     steady_state *s, couette_status *status);

/* Newton from the state in S (a guess on the same number of points) to the
 * steady state of P; S is left unchanged on failure. */
int steady_solve (steady_workspace *w, const steady_problem *p,
                  steady_state *s, couette_status *status);

/* The symmetric steady state of P: Newton from the JR guess, and where
 * that fails, from the solution at e_n = 0.99 (reached from its own JR
 * guess) marched toward P's e_n in steps of log(1 - e_n), each step
 * halved until Newton converges from the last solution. */
int steady_find (steady_workspace *w, const steady_problem *p,
                 steady_state *s, couette_status *status);

/* The residual vector of the discretised equations at S, scaled as
 * residual_max is (3 n + 1 entries); for tests and continuation. */
int steady_residual (steady_workspace *w, const steady_problem *p,
                     const steady_state *s, double *f,
                     couette_status *status);

/* The Jacobian d(residual)/d(nu, u, T, P_yy), (3n+1)^2 row-major.  The
 * residual's rows are scaled by the normal stress and temperature of the
 * state they are evaluated at, and this Jacobian holds those scales fixed:
 * it is the exact derivative wherever the residual vanishes, and Newton's
 * iteration matrix elsewhere. */
int steady_jacobian (steady_workspace *w, const steady_problem *p,
                     const steady_state *s, double *jac,
                     couette_status *status);

/* The fields at Y by interpolation, with their first two y-derivatives
 * (the base state of the local analysis). */
int steady_fields_at (steady_workspace *w, const steady_problem *p,
                      const steady_state *s, double y, jr_fields *f,
                      couette_status *status);

#endif
