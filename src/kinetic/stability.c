/* couette: the local stability matrix (see stability.h). */
#include <config.h>
#include "kinetic/stability.h"

#include <math.h>
#include <string.h>

/* Complex-step size: Im f(x + i h d) / h = f'(x) d + O(h^2), with no
 * cancellation, so any h far below round-off of the inputs is exact. */
#define STABILITY_STEP 1e-60

void
stability_model (const jr_params *par, hydro_model *m)
{
  m->sigma = par->sigma;
  m->mass = par->mass;
  m->e_n = par->e_n;
  m->law = par->law ? par->law : &constitutive_dense;
  hydro_model_roughness (m, par->e_t, par->mu, par->q);
}

void
stability_base_jet (const jr_fields *f, hydro_jet *j)
{
  memset (j, 0, sizeof *j);
  j->q[HYDRO_RHO] = f->rho;
  j->q[HYDRO_UX] = f->u;
  j->q[HYDRO_T] = f->T;
  j->qy[HYDRO_RHO] = f->drho;
  j->qy[HYDRO_UX] = f->du;
  j->qy[HYDRO_T] = f->dT;
  j->qyy[HYDRO_UX] = f->d2u;
  j->qyy[HYDRO_T] = f->d2T;
}

void
stability_base_rhs (const hydro_model *m, const jr_fields *f,
                    double complex dqdt[STABILITY_N])
{
  hydro_jet j;
  stability_base_jet (f, &j);
  hydro_rhs (m, &j, dqdt);
}

void
stability_matrix (const hydro_model *m, const jr_fields *f, double kx,
                  double ky, double complex a[STABILITY_N * STABILITY_N])
{
  const double h = STABILITY_STEP;
  hydro_jet base, jet;
  double complex re[STABILITY_N], im[STABILITY_N];
  int col, row;

  stability_base_jet (f, &base);
  for (col = 0; col < STABILITY_N; col++)
    {
      /* delta q exp(i k.r): d/dx -> i kx, d/dy -> i ky.  The real part of
         the direction (q, q_xx, q_xy, q_yy) and its imaginary part
         (q_x, q_y) are stepped separately. */
      jet = base;
      jet.q[col] += I * h;
      jet.qxx[col] += I * h * (-kx * kx);
      jet.qxy[col] += I * h * (-kx * ky);
      jet.qyy[col] += I * h * (-ky * ky);
      hydro_rhs (m, &jet, re);
      jet = base;
      jet.qx[col] += I * h * kx;
      jet.qy[col] += I * h * ky;
      hydro_rhs (m, &jet, im);
      for (row = 0; row < STABILITY_N; row++)
        a[row * STABILITY_N + col] = -(cimag (re[row]) / h
                                       + I * (cimag (im[row]) / h));
    }
}

void
stability_matrix_appendix (const hydro_model *m, const jr_fields *f,
                           double kx, double ky,
                           double complex a[STABILITY_N * STABILITY_N])
{
  /* The appendix's symbols.  Its phi stands for two things: the header
     defines phi = d/dy (nu g0) (phi_y here), but most terms multiplied by
     vartheta use phi = d(nu g0)/d nu (phi_nu here); dphi is d/dy phi_nu. */
  const double s = m->sigma, e = m->e_n, vt = hydro_nu_per_rho (m),
               c = s / sqrt (M_PI);
  double rho = f->rho, drho = f->drho, u = f->u, du = f->du, d2u = f->d2u,
         T = f->T, dT = f->dT, d2T = f->d2T, sT = sqrt (T), nu = f->nu,
         G = creal (hydro_G (nu)), phi_nu = creal (hydro_dG (nu)),
         phi_y = phi_nu * f->dnu, dphi = creal (hydro_d2G (nu)) * f->dnu,
         k2 = kx * kx + ky * ky, lg = drho / rho + dT / (2 * T);
  double complex ikx = I * kx, iky = I * ky;
#define A(i, j) a[((i) - 1) * STABILITY_N + (j) - 1]

  A (1, 1) = u * ikx;
  A (1, 2) = rho * ikx;
  A (1, 3) = rho * iky + drho;
  A (1, 4) = 0;

  /* erratum: 2 T phi i k_x is 2 T phi_nu vartheta i k_x */
  A (2, 1) = 2 * T * phi_nu * vt * ikx + 2 * G * T * ikx / rho
             - c * d2u * (G * sT / rho + sT * phi_nu * vt)
             - c * du / rho * (phi_y * sT + G * (dT / (2 * sT) + sT * iky)
                               + drho * sT * phi_nu * vt)
             - c * du * vt * (dT * phi_nu / (2 * sT) + sT * dphi
                              + sT * phi_nu * iky);
  A (2, 2) = u * ikx + c * G * sT * (3 * kx * kx + ky * ky - lg * iky)
             - c * phi_y * sT * iky;
  A (2, 3) = du + c * G * sT * (2 * kx * ky - lg * ikx)
             - c * phi_y * sT * ikx;
  /* errata: "- -" is one minus; the bracket multiplies du/dy, not d2u/dy2 */
  A (2, 4) = 2 * G * ikx - c * G * d2u / (2 * sT)
             - c * du / (2 * sT)
               * (phi_y + G * (drho / rho - dT / (2 * T) + iky));

  A (3, 1) = 2 * (drho * T * phi_nu / rho + dT * phi_nu + T * dphi) * vt
             + 2 * T * phi_nu * vt * iky + 2 * phi_y * T / rho
             + 2 * G / rho * (dT + T * iky)
             - c * du * (G * sT * ikx / rho + sT * phi_nu * ikx * vt);
  A (3, 2) = c * G * sT * (2 * kx * ky - lg * ikx) - c * phi_y * sT * ikx;
  A (3, 3) = u * ikx + c * G * sT * (kx * kx + 3 * ky * ky - lg * 3 * iky)
             - c * phi_y * sT * 3 * iky;
  /* erratum: sqrt(t pi) is sqrt(T pi) */
  A (3, 4) = 2 * G * (drho / rho + iky) + 2 * phi_y
             - c * G * du * ikx / (2 * sT);

  /* errata: partial_phi is d/dy phi_nu; (partial_u)^2 is (du/dy)^2 */
  A (4, 1) = (8 * (1 - e) / (s * sqrt (M_PI)) * T * sT - 2 * c * sT * d2T)
             * (G / rho + phi_nu * vt)
             - 2 * c * dT / rho * (phi_y * sT + G * (dT / (2 * sT) + sT * iky)
                                   + phi_nu * drho * sT * vt)
             - 2 * c * dT * vt * (dphi * sT + phi_nu * dT / (2 * sT)
                                  + phi_nu * sT * iky)
             - c * sT * du * du * (G / rho + phi_nu * vt);
  A (4, 2) = 2 * G * T * ikx - 2 * c * G * sT * du * iky;
  A (4, 3) = dT + 2 * G * T * iky - 2 * c * G * sT * du * ikx;
  A (4, 4) = u * ikx + 12 * (1 - e) * G * sT / (s * sqrt (M_PI))
             + 2 * c * G * sT * (k2 - lg * iky) - 2 * c * phi_y * sT * iky
             - c * G / sT * d2T
             - c / sT * dT * (phi_y + G * (drho / rho - dT / (2 * T))
                              + G * iky)
             - c * G / (2 * sT) * du * du;
#undef A
}
