/* couette: the JR hydrodynamic right-hand side (see hydro.h). */
#include <config.h>
#include "kinetic/hydro.h"

#include <math.h>

double
hydro_nu_per_rho (const hydro_model *m)
{
  return M_PI * m->sigma * m->sigma / (4.0 * m->mass);
}

double complex
hydro_G (double complex nu)
{
  return nu * (16.0 - 7.0 * nu) / (16.0 * (1.0 - nu) * (1.0 - nu));
}

double complex
hydro_dG (double complex nu)
{
  /* d/dnu [nu (16 - 7 nu) / (16 (1 - nu)^2)] */
  return (16.0 + 2.0 * nu) / (16.0 * (1.0 - nu) * (1.0 - nu) * (1.0 - nu));
}

double complex
hydro_d2G (double complex nu)
{
  double complex s = 1.0 - nu;
  return (25.0 + 2.0 * nu) / (8.0 * s * s * s * s);
}

void
hydro_model_roughness (hydro_model *m, double e_t, double mu, double q)
{
  if (rough_average (m->e_n, e_t, mu, q, &m->rough))
    m->rough = (rough_averages) { m->e_n, 1.0, 0.0, 1.0, 0.0, 1.0, 1.0 - m->e_n * m->e_n,
                                  0.0 };
}

void
hydro_model_set_e_n (hydro_model *m, double e_n)
{
  m->e_n = e_n;
  hydro_model_roughness (m, m->rough.e_t, m->rough.mu, m->rough.q);
}

void
hydro_coeffs (const hydro_model *m, double complex rho, double complex T,
              constitutive_coeffs *c)
{
  constitutive_gas gas = { m->sigma, m->mass, m->e_n, &m->rough };
  m->law->coeffs (&gas, hydro_nu_per_rho (m) * rho, T, c);
}

/* The gradient of a coefficient from those of rho and T */
static double complex
grad_of (const constitutive_value *v, double vartheta, double complex rho_d,
         double complex T_d)
{
  return v->v_nu * vartheta * rho_d + v->v_T * T_d;
}

void
hydro_rhs (const hydro_model *m, const hydro_jet *j,
           double complex dqdt[HYDRO_NFIELDS])
{
  const double complex *q = j->q, *qx = j->qx, *qy = j->qy, *qxx = j->qxx,
                       *qxy = j->qxy, *qyy = j->qyy;
  const double vt = hydro_nu_per_rho (m);
  double complex rho = q[HYDRO_RHO], ux = q[HYDRO_UX], uy = q[HYDRO_UY],
                 T = q[HYDRO_T];
  double complex ux_x = qx[HYDRO_UX], ux_y = qy[HYDRO_UX],
                 uy_x = qx[HYDRO_UY], uy_y = qy[HYDRO_UY];
  constitutive_coeffs c;
  double complex eta, lb, p_x, p_y, eta_x, eta_y, lb_x, lb_y, lam_x, lam_y,
                 div, div_x, div_y, shear, pxx, pyy, pxy, dpxx_x, dpxy_x,
                 dpxy_y, dpyy_y, heat, work;

  hydro_coeffs (m, rho, T, &c);
  /* P = (p - lb div u) I - 2 eta D with lb = zeta - eta */
  eta = c.shear_viscosity.v;
  lb = c.bulk_viscosity.v - eta;
  p_x = grad_of (&c.pressure, vt, qx[HYDRO_RHO], qx[HYDRO_T]);
  p_y = grad_of (&c.pressure, vt, qy[HYDRO_RHO], qy[HYDRO_T]);
  eta_x = grad_of (&c.shear_viscosity, vt, qx[HYDRO_RHO], qx[HYDRO_T]);
  eta_y = grad_of (&c.shear_viscosity, vt, qy[HYDRO_RHO], qy[HYDRO_T]);
  lb_x = grad_of (&c.bulk_viscosity, vt, qx[HYDRO_RHO], qx[HYDRO_T]) - eta_x;
  lb_y = grad_of (&c.bulk_viscosity, vt, qy[HYDRO_RHO], qy[HYDRO_T]) - eta_y;
  lam_x = grad_of (&c.conductivity, vt, qx[HYDRO_RHO], qx[HYDRO_T]);
  lam_y = grad_of (&c.conductivity, vt, qy[HYDRO_RHO], qy[HYDRO_T]);

  div = ux_x + uy_y;
  div_x = qxx[HYDRO_UX] + qxy[HYDRO_UY];
  div_y = qxy[HYDRO_UX] + qyy[HYDRO_UY];
  shear = ux_y + uy_x;                               /* 2 D_xy */
  pxx = c.pressure.v - lb * div - 2.0 * eta * ux_x;
  pyy = c.pressure.v - lb * div - 2.0 * eta * uy_y;
  pxy = -eta * shear;
  dpxx_x = p_x - lb_x * div - lb * div_x - 2.0 * (eta_x * ux_x
                                                  + eta * qxx[HYDRO_UX]);
  dpyy_y = p_y - lb_y * div - lb * div_y - 2.0 * (eta_y * uy_y
                                                  + eta * qyy[HYDRO_UY]);
  dpxy_x = -eta_x * shear - eta * (qxy[HYDRO_UX] + qxx[HYDRO_UY]);
  dpxy_y = -eta_y * shear - eta * (qyy[HYDRO_UX] + qxy[HYDRO_UY]);

  heat = lam_x * qx[HYDRO_T] + lam_y * qy[HYDRO_T]
         + c.conductivity.v * (qxx[HYDRO_T] + qyy[HYDRO_T]);
  work = pxx * ux_x + pxy * shear + pyy * uy_y;         /* P : grad u */

  dqdt[HYDRO_RHO] = -(qx[HYDRO_RHO] * ux + rho * ux_x
                      + qy[HYDRO_RHO] * uy + rho * uy_y);
  dqdt[HYDRO_UX] = -(ux * ux_x + uy * ux_y) - (dpxx_x + dpxy_y) / rho;
  dqdt[HYDRO_UY] = -(ux * uy_x + uy * uy_y) - (dpxy_x + dpyy_y) / rho;
  dqdt[HYDRO_T] = -(ux * qx[HYDRO_T] + uy * qy[HYDRO_T])
                  + (heat - work - c.dissipation.v) / rho;
}

/* Complex-step size: far below the round-off of the inputs, so the step
   itself leaves no truncation error (there is no cancellation to fear). */
#define HYDRO_STEP 1e-60

void
hydro_linearise (const hydro_model *m, const hydro_jet *base,
                 double j[HYDRO_NSLOTS][HYDRO_NFIELDS][HYDRO_NFIELDS])
{
  int s, f, k;
  for (s = 0; s < HYDRO_NSLOTS; s++)
    for (f = 0; f < HYDRO_NFIELDS; f++)
      {
        hydro_jet jet = *base;
        double complex *slot[HYDRO_NSLOTS] = { jet.q, jet.qx, jet.qy,
                                               jet.qxx, jet.qxy, jet.qyy };
        double complex r[HYDRO_NFIELDS];
        slot[s][f] += I * HYDRO_STEP;
        hydro_rhs (m, &jet, r);
        for (k = 0; k < HYDRO_NFIELDS; k++)
          j[s][k][f] = cimag (r[k]) / HYDRO_STEP;
      }
}
