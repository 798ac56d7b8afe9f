/* couette: the bumpy-wall conditions (see wall.h). */
#include <config.h>
#include "kinetic/wall.h"

#include <math.h>
#include "kinetic/jr.h"   /* jr_wall_bracket: theta / sin theta - cos theta */
#include <string.h>

static const char *const contact_names[] = {
  [WALL_CONTACT_PAPER] = "paper", [WALL_CONTACT_BALANCE] = "balance" };

int
wall_contact_find (const char *name, wall_contact *out)
{
  for (int c = 0; c < (int) (sizeof contact_names / sizeof *contact_names); c++)
    if (!strcmp (name, contact_names[c]))
      {
        *out = (wall_contact) c;
        return 0;
      }
  return -1;
}

const char *
wall_contact_name (wall_contact c)
{
  return contact_names[c];
}

const char *
wall_contact_names (void)
{
  return "paper, balance";
}

void
wall_residuals (const hydro_model *m, const wall_side *w,
                const wall_fields *f, double complex r[2])
{
  constitutive_coeffs c;
  double s = sin (w->theta), vt = hydro_nu_per_rho (m);
  double complex nu = vt * f->rho, chi = 2.0 * hydro_G (nu), half_rho_chi, d_rho_chi,
                 sT = csqrt (f->T), shear = f->ux_y + f->uy_x,
                 slip = w->wall_u - f->ux, mx, d, pxy, qy;

  constitutive_gas gas = { m->sigma, m->mass, m->e_n, &m->rough };
  hydro_coeffs (m, f->rho, f->T, &c);
  /* the contact density rho chi (wall_contact.h) as M_x and D take it,
   * (1/2) rho chi and sqrt(2/pi) rho chi; the paper's in its order */
  if (m->contact == WALL_CONTACT_BALANCE)
    {
      double complex rho_chi = 2.0 * c.pressure.v / ((1.0 + m->e_n) * f->T);
      half_rho_chi = 0.5 * rho_chi;
      d_rho_chi = sqrt (2.0 / M_PI) * rho_chi;
    }
  else
    {
      half_rho_chi = 0.5 * f->rho * chi;
      d_rho_chi = sqrt (2.0 / M_PI) * f->rho * chi;
    }
  mx = half_rho_chi * (1.0 + m->e_n) * sT * sqrt (2.0 / M_PI)
       * (slip * jr_wall_bracket (w->theta)
          - (2.0 / 3.0) * s * s * w->n_y * m->sigma * shear);
  /* rough disks: the tangential impulse at the contact, whose velocity
   * there is the slip plus the spin's (the mean spin half the vorticity) */
  mx += half_rho_chi * m->law->wall_grip (&gas) * sT * sqrt (2.0 / M_PI)
        * (slip * (w->theta / s + cos (w->theta))
           + w->n_y * 0.5 * m->sigma * (f->ux_y - f->uy_x));
  d = d_rho_chi * m->law->wall_loss (&gas) * f->T * sT * w->theta / s;
  pxy = -c.shear_viscosity.v * shear;
  qy = -c.conductivity.v * f->T_y;
  r[0] = (mx - pxy * w->n_y) / (f->rho * f->T);
  r[1] = (mx * slip - d - qy * w->n_y) / (f->rho * f->T * sT);
}
