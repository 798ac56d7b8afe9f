/* couette: the constitutive rows (see constitutive.h). */
#include <config.h>
#include "kinetic/constitutive.h"

#include <math.h>
#include <stddef.h>
#include <string.h>

/* A function of nu and its nu-derivative: enough calculus for rational
   coefficients in nu without writing each derivative by hand. */
typedef struct
{
  double complex f, d;
} dual;

static dual
dconst (double complex c)
{
  dual r = { c, 0 };
  return r;
}

static dual
dadd (dual a, dual b)
{
  dual r = { a.f + b.f, a.d + b.d };
  return r;
}

static dual
dscale (double complex c, dual a)
{
  dual r = { c * a.f, c * a.d };
  return r;
}

static dual
dmul (dual a, dual b)
{
  dual r = { a.f * b.f, a.d * b.f + a.f * b.d };
  return r;
}

static dual
ddiv (dual a, dual b)
{
  dual r = { a.f / b.f, (a.d * b.f - a.f * b.d) / (b.f * b.f) };
  return r;
}

/* g0 = (16 - 7 nu) / (16 (1 - nu)^2) */
static dual
g0_of (double complex nu)
{
  double complex s = 1.0 - nu;
  dual r = { (16.0 - 7.0 * nu) / (16.0 * s * s),
             (25.0 - 7.0 * nu) / (16.0 * s * s * s) };
  return r;
}

/* X = h(nu) T^a */
static constitutive_value
power_law (dual h, double complex T, double a)
{
  constitutive_value v;
  double complex ta = cpow (T, a);
  v.v = h.f * ta;
  v.v_nu = h.d * ta;
  v.v_T = a * h.f * ta / T;
  return v;
}

static void
dense_coeffs (const constitutive_gas *gas, double complex nu, double complex T,
              constitutive_coeffs *c)
{
  double sigma = gas->sigma, mass = gas->mass, e_n = gas->e_n;
  double vartheta = M_PI * sigma * sigma / (4.0 * mass);
  dual n = { nu, 1 }, G = dmul (n, g0_of (nu)),
       rhoG = dscale (1.0 / vartheta, dmul (n, G)),
       kappa = dscale (2.0 * sigma / sqrt (M_PI), rhoG);
  c->pressure = power_law (dscale (2.0, rhoG), T, 1.0);
  c->shear_viscosity = power_law (dscale (0.5, kappa), T, 0.5);
  c->bulk_viscosity = power_law (kappa, T, 0.5);
  c->conductivity = power_law (kappa, T, 0.5);
  c->dissipation = power_law (dscale (4.0 * (1.0 - e_n) / (sigma * sigma),
                                      kappa), T, 1.5);
}

/* The Enskog coefficients with EPS_COLL for the 1 + e_n of the Maxwellian
 * collisional viscosity and LOSS for the 1 - e_n^2 of the dissipation. */
static void
enskog_with (double sigma, double mass, double e_n, double eps_coll, double loss,
             double complex nu, double complex T, constitutive_coeffs *c)
{
  double vartheta = M_PI * sigma * sigma / (4.0 * mass),
         eps = 1.0 + e_n,
         eta0 = mass / (2.0 * sigma * sqrt (M_PI));   /* times sqrt(T) */
  dual n = { nu, 1 }, g0 = g0_of (nu), G = dmul (n, g0),
       nuG = dmul (n, G), one = dconst (1.0), eta, zeta, lambda, nu_eta,
       nu_lambda;

  nu_eta = dscale (0.375 * (7.0 / 3.0 - e_n) * eps, g0);
  eta = dadd (ddiv (dmul (dadd (one, dscale (-0.25 * eps * (1 - 3 * e_n), G)),
                          dadd (one, dscale (0.5 * eps, G))),
                    nu_eta),
              dscale (4.0 / M_PI * eps_coll, nuG));
  zeta = dscale (8.0 / M_PI * eps, nuG);
  nu_lambda = dscale (0.5 * eps * (0.5 + 1.875 * (1.0 - e_n)), g0);
  lambda = dadd (ddiv (dmul (dadd (one, dscale (0.375 * eps * eps
                                                * (2 * e_n - 1), G)),
                             dadd (one, dscale (0.75 * eps, G))),
                       dscale (2.0, nu_lambda)),
                 dscale (2.0 / M_PI * eps, nuG));

  c->pressure = power_law (dscale (1.0 / vartheta,
                                   dmul (n, dadd (one, dscale (eps, G)))),
                           T, 1.0);
  c->shear_viscosity = power_law (dscale (eta0, eta), T, 0.5);
  c->bulk_viscosity = power_law (dscale (eta0, zeta), T, 0.5);
  c->conductivity = power_law (dscale (4.0 * eta0, lambda), T, 0.5);
  c->dissipation = power_law (dscale (4.0 * loss / (vartheta * sigma * sqrt (M_PI)),
                                      nuG), T, 1.5);
}

static void
enskog_coeffs (const constitutive_gas *gas, double complex nu, double complex T,
               constitutive_coeffs *c)
{
  double e_n = gas->e_n;
  enskog_with (gas->sigma, gas->mass, e_n, 1.0 + e_n, 1.0 - e_n * e_n, nu, T, c);
}

static double
smooth_wall_loss (const constitutive_gas *gas)
{
  return 1.0 - gas->e_n;
}

/* GAS's averages, recomputed into FRESH where they are of another e_n;
 * NULL for smooth disks. */
static const rough_averages *
averages_of (const constitutive_gas *gas, rough_averages *fresh)
{
  const rough_averages *r = gas->rough;
  if (r && r->e_n != gas->e_n)
    r = rough_average (gas->e_n, r->e_t, r->mu, r->q, fresh) ? NULL : fresh;
  return r;
}

static double
smooth_wall_grip (const constitutive_gas *gas)
{
  return 0.0;
}

static double
rough_wall_grip (const constitutive_gas *gas)
{
  rough_averages fresh;
  const rough_averages *r = averages_of (gas, &fresh);
  return r ? r->eta_t : 0.0;
}

static double
rough_wall_loss (const constitutive_gas *gas)
{
  rough_averages fresh;
  const rough_averages *r = averages_of (gas, &fresh);
  double e_n = gas->e_n, smooth = 1.0 - e_n * e_n, loss = r ? r->loss : smooth;
  return 1.0 - e_n + 0.5 * (loss - smooth);
}

static void
rough_coeffs (const constitutive_gas *gas, double complex nu, double complex T,
              constitutive_coeffs *c)
{
  double e_n = gas->e_n;
  rough_averages fresh;
  const rough_averages *r = averages_of (gas, &fresh);
  double loss = r ? r->loss : 1.0 - e_n * e_n, eta_t = r ? r->eta_t : 0.0;
  enskog_with (gas->sigma, gas->mass, e_n, 1.0 + e_n + eta_t, loss, nu, T, c);
}

const constitutive_type constitutive_dense = {
  "dense", "the paper's dense-limit relations (collisional parts only)",
  dense_coeffs, smooth_wall_loss, smooth_wall_grip
};

const constitutive_type constitutive_enskog = {
  "enskog", "Enskog, kinetic and collisional parts (Garzo-Dufty, d = 2)",
  enskog_coeffs, smooth_wall_loss, smooth_wall_grip
};

const constitutive_type constitutive_rough = {
  "rough", "enskog for rough disks: spins in balance, tangential impulses' "
  "loss and momentum (--e-t, --mu)", rough_coeffs, rough_wall_loss,
  rough_wall_grip
};

const constitutive_type *const constitutive_types[] = {
  &constitutive_dense, &constitutive_enskog, &constitutive_rough, NULL
};

const char *
constitutive_names (void)
{
  return "dense, enskog, rough";
}

const constitutive_type *
constitutive_find (const char *name, couette_status *status)
{
  size_t i;
  for (i = 0; constitutive_types[i]; i++)
    if (strcmp (constitutive_types[i]->name, name) == 0)
      return constitutive_types[i];
  couette_fail (status, COUETTE_EINVAL,
                "constitutive relations '%s': allowed %s", name,
                constitutive_names ());
  return NULL;
}
