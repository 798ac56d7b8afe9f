/* couette: constitutive relations of a gas of smooth inelastic hard disks,
 * one table row per theory.
 *
 * Every row gives, at area fraction nu and granular temperature T (JR's T,
 * velocity squared: the energy density is rho T in two dimensions), the
 *   pressure p                    P = (p - (zeta - eta) div u) I - 2 eta D,
 *   shear viscosity eta           D = (grad u + grad u^T) / 2,
 *   bulk viscosity zeta           Q = -lambda grad T,
 *   thermal conductivity lambda
 *   collisional dissipation gamma (energy lost per unit area and time),
 * each with its partial derivatives in nu and T, for complex nu and T so
 * that the right-hand side built on them stays holomorphic (hydro.h).
 * rho = nu / vartheta with vartheta = pi sigma^2 / (4 m); G = nu g0(nu),
 * g0 = (16 - 7 nu) / (16 (1 - nu)^2) (Henderson).
 *
 * Rows:
 *   dense   the paper's (Sec. III A): p = 2 rho G T, eta = kappa / 2,
 *           zeta = lambda = kappa = 2 rho sigma G sqrt(T/pi),
 *           gamma = 4 (1 - e_n) kappa T / sigma^2.  Only the collisional
 *           transfer of an elastic dense gas, dissipation to first order in
 *           1 - e_n.
 *   enskog  the Enskog theory of inelastic disks with kinetic and
 *           collisional parts: Garzo and Dufty, Phys. Rev. E 59, 5895
 *           (1999), in d = 2, first Sonine approximation with a Maxwellian
 *           weight (a2 = 0), without their cooling-rate shifts of the
 *           kinetic parts (the reference state here is steady, not
 *           cooling; the same choice as Lun et al., J. Fluid Mech. 140,
 *           223 (1984)), and without the heat flux along grad nu, which is
 *           O(1 - e_n).  With eps = 1 + e_n, eta0 = (m / (2 sigma))
 *           sqrt(T / pi) (the dilute elastic viscosity of disks):
 *             p      = rho T (1 + eps G)
 *             eta    = eta0 ([1 - eps (1 - 3 e_n) G / 4] [1 + eps G / 2]
 *                            / nu_eta + (4 / pi) eps nu G),
 *                      nu_eta = (3/8) g0 (7/3 - e_n) eps
 *             zeta   = eta0 (8 / pi) eps nu G
 *             lambda = 4 eta0 ([1 + (3/8) eps^2 (2 e_n - 1) G]
 *                              [1 + (3/4) eps G] / (2 nu_lambda)
 *                              + (2 / pi) eps nu G),
 *                      nu_lambda = (eps / 2) g0 [1/2 + (15/8) (1 - e_n)]
 *             gamma  = 4 (1 - e_n^2) rho G T^1.5 / (sigma sqrt pi).
 *           At e_n = 1 these are Gass's (J. Chem. Phys. 54, 1898 (1971))
 *           Enskog coefficients of hard disks, and their collisional parts
 *           are the dense row's.
 *   rough   the enskog row for rough disks whose spins follow the local
 *           balance of rotational energy (rough.h, doc/kinetic.texi):
 *           gamma with the loss for 1 - e_n^2 (the energy the
 *           tangential impulses take as well), and the Maxwellian
 *           collisional viscosity (4 / pi) eps nu G with eps + eta_t
 *           (the tangential impulses' momentum transfer).  p is the
 *           enskog row's (tangential impulses are normal to the line of
 *           centres and carry no pressure); the kinetic parts of eta and
 *           lambda and the collisional part of lambda stay those of
 *           smooth disks with e_n, and the rotational energy is not
 *           transported.  With e_t = 1 or mu = 0 it is the enskog row. */
#ifndef COUETTE_KINETIC_CONSTITUTIVE_H
#define COUETTE_KINETIC_CONSTITUTIVE_H

#include <complex.h>
#include "status.h"
#include "kinetic/rough.h"

/* A coefficient and its partial derivatives in nu and T. */
typedef struct
{
  double complex v, v_nu, v_T;
} constitutive_value;

typedef struct
{
  constitutive_value pressure, shear_viscosity, bulk_viscosity,
                     conductivity, dissipation;
} constitutive_coeffs;

/* The gas the coefficients are of: disk diameter, mass, e_n, and for
 * rough disks the averages of their collision rule (NULL: smooth; a row
 * that needs them recomputes them where their e_n is not E_N). */
typedef struct
{
  double sigma, mass, e_n;
  const rough_averages *rough;
} constitutive_gas;

typedef struct
{
  const char *name;
  const char *summary;   /* one line for --help */
  void (*coeffs) (const constitutive_gas *gas, double complex nu,
                  double complex T, constitutive_coeffs *c);
  /* The factor of the energy a bumpy wall takes from the gas, the 1 - e_n
   * of wall.h for smooth disks; for rough ones 1 - e_n plus the
   * tangential impulses' share, (loss - 1 + e_n^2) / 2 (rough.h: a
   * disk against a wall disk loses energy as a pair does) */
  double (*wall_loss) (const constitutive_gas *gas);
  /* The tangential impulses' grip on a bumpy wall (wall.h): 0 for smooth
   * disks, eta_t for rough ones */
  double (*wall_grip) (const constitutive_gas *gas);
} constitutive_type;

extern const constitutive_type constitutive_dense;
extern const constitutive_type constitutive_enskog;
extern const constitutive_type constitutive_rough;

/* Every row, NULL-terminated; the first is the default. */
extern const constitutive_type *const constitutive_types[];

/* The row named NAME; NULL with a message listing the names otherwise. */
const constitutive_type *constitutive_find (const char *name,
                                            couette_status *status);

/* The names of every row, comma separated ("dense, enskog, rough"). */
const char *constitutive_names (void);

#endif
