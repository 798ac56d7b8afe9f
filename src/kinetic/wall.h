/* couette: the bumpy-wall boundary conditions of Jenkins and Richman, as
 * the package uses them (Sasvari et al., Sec. III A, with the corrections
 * of doc/errata.md), for a wall whose unit normal n = (0, N_Y) points into
 * the gas (N_Y = -1 at the upper wall, +1 at the lower) and which moves
 * with velocity (WALL_U, 0).
 *
 * The wall supplies, per unit length and time, the momentum
 *   M_x = (1/2) rho chi (1 + e_n) T sqrt(2/pi) / sqrt(T)
 *         [v_x (theta / sin theta - cos theta)
 *          - (2/3) sin^2 theta N_Y sigma (du_x/dy + du_y/dx)],
 * v_x = WALL_U - u_x the slip, and the fluctuation energy
 *   D = sqrt(2/pi) rho chi (1 - e_n) T^1.5 theta / sin theta,
 * with chi = 2 nu g0 at the wall (the paper's contact density; with
 * WALL_CONTACT_BALANCE rho chi = 2 p / ((1 + e_n) T) instead, p the row's
 * pressure: wall_contact.h).  The gas must take them up:
 *   tangential   M_x - (P.n)_x = M_x - P_xy N_Y = 0,
 *   energy       M_x v_x - D - Q.n = M_x v_x - D - Q_y N_Y = 0,
 * with P_xy = -eta (du_x/dy + du_y/dx), Q_y = -lambda dT/dy from the
 * model's constitutive relations.  The normal condition M_y = P_yy is not
 * imposed: it holds for the JR state only to O(1 - e_n), and the density
 * at the wall follows from the normal stress and the mass in the channel.
 *
 * Everything is holomorphic in the fields, so complex steps linearise it. */
#ifndef COUETTE_KINETIC_WALL_H
#define COUETTE_KINETIC_WALL_H

#include <complex.h>
#include "kinetic/hydro.h"

typedef struct
{
  double theta;    /* bumpiness angle, 0 < theta < pi/2 */
  double wall_u;   /* the wall's velocity along x */
  double n_y;      /* -1 (upper wall) or +1 (lower wall) */
} wall_side;

/* The fields at the wall that the conditions read. */
typedef struct
{
  double complex rho, ux, T;
  double complex ux_y, uy_x, T_y;
} wall_fields;

/* The two residuals (tangential momentum, energy), in units of the
 * momentum and energy fluxes rho T and rho T^1.5 of the wall's own gas. */
void wall_residuals (const hydro_model *m, const wall_side *w,
                     const wall_fields *f, double complex r[2]);

#endif
