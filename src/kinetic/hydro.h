/* couette: the hydrodynamic right-hand side of a smooth inelastic disk
 * gas, written once.
 *
 * Fields q = (rho, u_x, u_y, T): mass density, flow velocity, granular
 * temperature.  hydro_rhs evaluates dq/dt from the fields and their first
 * and second derivatives at one point:
 *   d rho/dt = -div(rho u)
 *   rho (du/dt + u.grad u) = -div P
 *   rho (dT/dt + u.grad T) = div(lambda grad T) - P : grad u - gamma
 * with P = (p - (zeta - eta) div u) I - 2 eta D and the pressure p, the
 * viscosities eta, zeta, the conductivity lambda and the dissipation gamma
 * of one row of the constitutive table (constitutive.h; the paper's
 * Sec. III A is the row "dense"), nu = (pi sigma^2 / (4 m)) rho.
 *
 * Everything is complex (C99) and holomorphic in its inputs, so a
 * complex-step derivative of hydro_rhs is exact to round-off; this is how
 * stability.c linearises it.  Second derivatives of rho never enter. */
#ifndef COUETTE_KINETIC_HYDRO_H
#define COUETTE_KINETIC_HYDRO_H

#include <complex.h>
#include "kinetic/constitutive.h"
#include "kinetic/wall_contact.h"

enum { HYDRO_RHO = 0, HYDRO_UX = 1, HYDRO_UY = 2, HYDRO_T = 3,
       HYDRO_NFIELDS = 4 };

typedef struct
{
  double sigma;   /* disk diameter */
  double mass;    /* disk mass */
  double e_n;     /* normal restitution */
  const constitutive_type *law;   /* the constitutive relations */
  /* e_t, mu, q of rough disks and their rule's averages at e_n
   * (hydro_model_roughness) */
  rough_averages rough;
  wall_contact contact;   /* the gas's contact density at a wall */
} hydro_model;

/* M's rough-disk averages for its e_n and the rule E_T, MU, Q; smooth
 * disks (no tangential impulse) where these are not a rough rule. */
void hydro_model_roughness (hydro_model *m, double e_t, double mu, double q);
/* A new e_n, with the averages for it (a row recomputes stale ones at
 * every call, slowly). */
void hydro_model_set_e_n (hydro_model *m, double e_n);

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

/* The constitutive coefficients at density RHO and temperature T. */
void hydro_coeffs (const hydro_model *m, double complex rho, double complex T,
                   constitutive_coeffs *c);

/* dq/dt at the point described by JET. */
void hydro_rhs (const hydro_model *m, const hydro_jet *jet,
                double complex dqdt[HYDRO_NFIELDS]);

/* The slots of a jet, in the order of hydro_linearise. */
enum { HYDRO_SLOT_Q = 0, HYDRO_SLOT_QX, HYDRO_SLOT_QY, HYDRO_SLOT_QXX,
       HYDRO_SLOT_QXY, HYDRO_SLOT_QYY, HYDRO_NSLOTS };

/* The partial derivatives of dq/dt at the real jet BASE:
 * j[s][k][f] = d (dq_k/dt) / d (slot s of field f), by complex steps,
 * exact to round-off. */
void hydro_linearise (const hydro_model *m, const hydro_jet *base,
                      double j[HYDRO_NSLOTS][HYDRO_NFIELDS][HYDRO_NFIELDS]);

#endif
