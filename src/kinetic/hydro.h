/* couette: the Jenkins-Richman hydrodynamic right-hand side, written once.
 *
 * Fields q = (rho, u_x, u_y, T): mass density, flow velocity, granular
 * temperature.  hydro_rhs evaluates dq/dt from the fields and their first
 * and second derivatives at one point:
 *   d rho/dt = -div(rho u)
 *   rho (du/dt + u.grad u) = -div P
 *   rho (dT/dt + u.grad T) = div(kappa grad T) - P : grad u - gamma
 * with P = (p - kappa div(u) / 2) I - kappa D, p = 2 rho G T, G = nu g0(nu),
 * nu = (pi sigma^2 / (4 m)) rho, kappa = 2 rho sigma G sqrt(T) / sqrt(pi),
 * gamma = 4 (1 - e_n) kappa T / sigma^2 (Sasvari et al., Sec. III A).
 *
 * Everything is complex (C99) and holomorphic in its inputs, so a
 * complex-step derivative of hydro_rhs is exact to round-off; this is how
 * stability.c linearises it.  Second derivatives of rho never enter. */
#ifndef COUETTE_KINETIC_HYDRO_H
#define COUETTE_KINETIC_HYDRO_H

#include <complex.h>

enum { HYDRO_RHO = 0, HYDRO_UX = 1, HYDRO_UY = 2, HYDRO_T = 3,
       HYDRO_NFIELDS = 4 };

typedef struct
{
  double sigma;   /* disk diameter */
  double mass;    /* disk mass */
  double e_n;     /* normal restitution */
} hydro_model;

/* The fields and their derivatives at one point, indexed by HYDRO_*. */
typedef struct
{
  double complex q[HYDRO_NFIELDS];
  double complex qx[HYDRO_NFIELDS], qy[HYDRO_NFIELDS];
  double complex qxx[HYDRO_NFIELDS], qxy[HYDRO_NFIELDS], qyy[HYDRO_NFIELDS];
} hydro_jet;

/* dnu/drho = pi sigma^2 / (4 m) (the appendix's vartheta). */
double hydro_nu_per_rho (const hydro_model *m);

/* G(nu) = nu g0(nu) and dG/dnu, for complex nu. */
double complex hydro_G (double complex nu);
double complex hydro_dG (double complex nu);
double complex hydro_d2G (double complex nu);

/* dq/dt at the point described by JET. */
void hydro_rhs (const hydro_model *m, const hydro_jet *jet,
                double complex dqdt[HYDRO_NFIELDS]);

#endif
