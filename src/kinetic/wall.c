/* couette: the bumpy-wall conditions (see wall.h). */
#include <config.h>
#include "kinetic/wall.h"

#include <math.h>
#include "kinetic/jr.h"   /* jr_wall_bracket: theta / sin theta - cos theta */

void
wall_residuals (const hydro_model *m, const wall_side *w,
                const wall_fields *f, double complex r[2])
{
  constitutive_coeffs c;
  double s = sin (w->theta), vt = hydro_nu_per_rho (m);
  double complex nu = vt * f->rho, chi = 2.0 * hydro_G (nu),
                 sT = csqrt (f->T), shear = f->ux_y + f->uy_x,
                 slip = w->wall_u - f->ux, mx, d, pxy, qy;

  constitutive_gas gas = { m->sigma, m->mass, m->e_n, &m->rough };
  hydro_coeffs (m, f->rho, f->T, &c);
  mx = 0.5 * f->rho * chi * (1.0 + m->e_n) * sT * sqrt (2.0 / M_PI)
       * (slip * jr_wall_bracket (w->theta)
          - (2.0 / 3.0) * s * s * w->n_y * m->sigma * shear);
  /* rough disks: the tangential impulse at the contact, whose velocity
   * there is the slip plus the spin's (the mean spin half the vorticity) */
  mx += 0.5 * f->rho * chi * m->law->wall_grip (&gas) * sT * sqrt (2.0 / M_PI)
        * (slip * (w->theta / s + cos (w->theta))
           + w->n_y * 0.5 * m->sigma * (f->ux_y - f->uy_x));
  d = sqrt (2.0 / M_PI) * f->rho * chi * m->law->wall_loss (&gas) * f->T * sT
      * w->theta / s;
  pxy = -c.shear_viscosity.v * shear;
  qy = -c.conductivity.v * f->T_y;
  r[0] = (mx - pxy * w->n_y) / (f->rho * f->T);
  r[1] = (mx * slip - d - qy * w->n_y) / (f->rho * f->T * sT);
}
