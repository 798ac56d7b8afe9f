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

/* p = 2 rho G T and kappa, with their partial derivatives in rho and T */
typedef struct
{
  double complex p, p_rho, p_T;
  double complex kappa, kappa_rho, kappa_T;
} hydro_coeffs;

static void
coeffs (const hydro_model *m, double complex rho, double complex T,
        hydro_coeffs *c)
{
  double vartheta = hydro_nu_per_rho (m);
  double complex nu = vartheta * rho, G = hydro_G (nu),
                 G_rho = G + rho * vartheta * hydro_dG (nu),   /* d(rho G) */
                 sT = csqrt (T), ks = 2.0 * m->sigma / sqrt (M_PI);
  c->p = 2.0 * rho * G * T;
  c->p_rho = 2.0 * G_rho * T;
  c->p_T = 2.0 * rho * G;
  c->kappa = ks * rho * G * sT;
  c->kappa_rho = ks * G_rho * sT;
  c->kappa_T = ks * rho * G / (2.0 * sT);
}

void
hydro_rhs (const hydro_model *m, const hydro_jet *j,
           double complex dqdt[HYDRO_NFIELDS])
{
  const double complex *q = j->q, *qx = j->qx, *qy = j->qy, *qxx = j->qxx,
                       *qxy = j->qxy, *qyy = j->qyy;
  double complex rho = q[HYDRO_RHO], ux = q[HYDRO_UX], uy = q[HYDRO_UY],
                 T = q[HYDRO_T];
  double complex ux_x = qx[HYDRO_UX], ux_y = qy[HYDRO_UX],
                 uy_x = qx[HYDRO_UY], uy_y = qy[HYDRO_UY];
  hydro_coeffs c;
  double complex p_x, p_y, k_x, k_y, shear, pxx, pyy, pxy, dpxx_x, dpxy_x,
                 dpxy_y, dpyy_y, heat, work, gamma;

  coeffs (m, rho, T, &c);
  p_x = c.p_rho * qx[HYDRO_RHO] + c.p_T * qx[HYDRO_T];
  p_y = c.p_rho * qy[HYDRO_RHO] + c.p_T * qy[HYDRO_T];
  k_x = c.kappa_rho * qx[HYDRO_RHO] + c.kappa_T * qx[HYDRO_T];
  k_y = c.kappa_rho * qy[HYDRO_RHO] + c.kappa_T * qy[HYDRO_T];

  /* P = (p - kappa div u / 2) I - kappa D, D = (grad u + grad u^T) / 2 */
  shear = ux_y + uy_x;                               /* 2 D_xy */
  pxx = c.p - c.kappa * (1.5 * ux_x + 0.5 * uy_y);
  pyy = c.p - c.kappa * (0.5 * ux_x + 1.5 * uy_y);
  pxy = -0.5 * c.kappa * shear;
  dpxx_x = p_x - k_x * (1.5 * ux_x + 0.5 * uy_y)
           - c.kappa * (1.5 * qxx[HYDRO_UX] + 0.5 * qxy[HYDRO_UY]);
  dpyy_y = p_y - k_y * (0.5 * ux_x + 1.5 * uy_y)
           - c.kappa * (0.5 * qxy[HYDRO_UX] + 1.5 * qyy[HYDRO_UY]);
  dpxy_x = -0.5 * k_x * shear
           - 0.5 * c.kappa * (qxy[HYDRO_UX] + qxx[HYDRO_UY]);
  dpxy_y = -0.5 * k_y * shear
           - 0.5 * c.kappa * (qyy[HYDRO_UX] + qxy[HYDRO_UY]);

  heat = k_x * qx[HYDRO_T] + k_y * qy[HYDRO_T]
         + c.kappa * (qxx[HYDRO_T] + qyy[HYDRO_T]);     /* div(kappa grad T) */
  work = pxx * ux_x + pxy * shear + pyy * uy_y;         /* P : grad u */
  gamma = 4.0 * (1.0 - m->e_n) * c.kappa * T / (m->sigma * m->sigma);

  dqdt[HYDRO_RHO] = -(qx[HYDRO_RHO] * ux + rho * ux_x
                      + qy[HYDRO_RHO] * uy + rho * uy_y);
  dqdt[HYDRO_UX] = -(ux * ux_x + uy * ux_y) - (dpxx_x + dpxy_y) / rho;
  dqdt[HYDRO_UY] = -(ux * uy_x + uy * uy_y) - (dpxy_x + dpyy_y) / rho;
  dqdt[HYDRO_T] = -(ux * qx[HYDRO_T] + uy * qy[HYDRO_T])
                  + (heat - work - gamma) / rho;
}
