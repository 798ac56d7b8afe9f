/* couette: the symmetric steady state of the Jenkins-Richman (JR) equations
 * for a gas of smooth inelastic disks sheared between two bumpy walls
 * (Sasvari, Kertesz, Wolf, Sec. III A; Jenkins and Richman, JFM 171 (1986)).
 *
 * Units and conventions (also in the manual, "jr"):
 *   - lengths in the units of the scene file; sigma = 2 r is the disk
 *     diameter; the mass m of a disk is explicit;
 *   - nu is the area fraction, rho = 4 m nu / (pi sigma^2) the mass density;
 *   - g0(nu) = (16 - 7 nu) / (16 (1 - nu)^2), G = nu g0;
 *   - the channel is -L/2 <= y <= L/2 with L = Ly - 1.5 r by default, the
 *     width the scene's area fraction refers to (src/scene.h), so the mean
 *     of nu(y) over the channel is the scene's area fraction;
 *   - the walls move with +-U in x; the slip v = U - u(L/2) >= 0;
 *   - T is the granular temperature of JR (P = 2 rho G T for a uniform gas),
 *     w = sqrt(T).
 *
 * The bulk solution w = A cosh(lambda y / L), u = (U - v) sinh(lambda y/L) /
 * sinh(lambda/2) is an exact steady solution of the bulk JR equations when
 *   (S/N)^2 = (2 (1 - e_n) - (lambda sigma / L)^2) / pi,
 * which is how S/N is computed here.  lambda comes from the paper's
 * (leading order in sigma/L) boundary-condition equation
 *   (lambda/2) tanh(lambda/2) = (1 - e_n) L / (2 sqrt2 sigma) K(theta),
 *   K = (1 - (4 sqrt2 / 3) sin^2 theta) / (theta/sin theta - cos theta)
 *       - theta / sin theta,
 * so the wall boundary conditions hold only to leading order: their
 * relative residuals are part of the solution (jr_solution.resid_*).  */
#ifndef COUETTE_KINETIC_JR_H
#define COUETTE_KINETIC_JR_H

#include <stddef.h>
#include "kinetic/constitutive.h"
#include "kinetic/wall_contact.h"
#include "scene.h"
#include "status.h"

/* Close packing of disks, the largest area fraction allowed anywhere. */
#define JR_CLOSE_PACKING 0.9068996821171089

typedef struct
{
  double sigma;          /* disk diameter */
  double mass;           /* disk mass */
  double width;          /* L, the channel width the theory uses */
  double theta;          /* wall bumpiness angle, 0 < theta < pi/2 */
  double e_n;            /* normal restitution, 0 < e_n < 1 */
  double area_fraction;  /* mean of nu over the width */
  double wall_u;         /* U */
  /* the constitutive relations of everything built on these parameters;
     NULL stands for the paper's, constitutive_dense, the only ones for
     which jr_solve's analytic state exists */
  const constitutive_type *law;
  /* the rough-disk rule (rough.h) for the rows that read it: the scene's,
     or smooth (e_t = 1, mu = 0) for a smooth scene */
  double e_t, mu, q;
  /* the bumpy walls' contact density (wall_contact.h); the analytic
     state exists for the paper's only */
  wall_contact contact;
} jr_params;

typedef struct
{
  jr_params par;
  double lambda;          /* exponent of the cosh profile */
  double lambda_scaled;   /* lambda / sqrt(1 - e_n): finite as e_n -> 1 */
  double s_over_n;        /* shear stress over normal stress */
  double slip;            /* v = U - u(L/2) */
  double amplitude;       /* A: w(y) = A cosh(lambda y / L) */
  double normal_stress;   /* N = 2 rho G T, constant across the channel */
  double shear_stress;    /* S = (kappa/2) du/dy, constant */
  double nu_center, nu_wall;
  double mean_nu;         /* quadrature of nu(y) at the solution */
  double resid_normal;    /* normal-momentum BC: (M_y - (P.n)_y) / N */
  double resid_tangential;/* tangential BC: (M_x - (P.n)_x) / S */
  double resid_energy;    /* energy BC: (M.v - D - Q.n) / (M.v) */
  double nu_g_scale;      /* C: nu G(nu) = C / cosh^2(lambda y / L) */
  int iterations;         /* iterations of the normal-stress loop */
} jr_solution;

/* Base-state fields and their y-derivatives at one y. */
typedef struct
{
  double y;
  double nu, dnu, rho, drho;
  double u, du, d2u;
  double T, dT, d2T;
} jr_fields;

typedef struct jr_workspace jr_workspace;

/* QUAD_POINTS: Gauss-Legendre points on the half channel for the mean area
 * fraction (the profile is analytic: 32 give round-off, see bench). */
jr_workspace *jr_alloc (size_t quad_points, couette_status *status);
void jr_free (jr_workspace *w);

/* Parameters from a scene: sigma = 2 r, L = Ly - 1.5 r, sin theta =
 * d / (2 sigma) for the wall spacing d, the gas e_n, the area fraction and
 * U.  Fails for scenes without walls. */
int jr_params_from_scene (const couette_scene *scene, jr_params *par,
                          couette_status *status);

/* Check PAR; a message names the offending value and the allowed range. */
int jr_params_check (const jr_params *par, couette_status *status);

/* Solve for the steady state. */
int jr_solve (jr_workspace *w, const jr_params *par, jr_solution *sol,
              couette_status *status);

/* The fields at Y (|y| <= L/2). */
int jr_fields_at (jr_workspace *w, const jr_solution *sol, double y,
                  jr_fields *f, couette_status *status);

/* Pieces of the theory, exposed for tests. */
double jr_g0 (double nu);
/* theta / sin(theta) - cos(theta), accurate for small theta. */
double jr_wall_bracket (double theta);
/* K(theta) above. */
double jr_geometry_factor (double theta);
/* Solve nu^2 g0(nu) = C for nu in (0, 1). */
int jr_nu_from_pressure (jr_workspace *w, double c, double *nu,
                         couette_status *status);

#endif
