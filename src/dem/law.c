/* couette dem: the contact law (see law.h for the derivation). */
#include <config.h>
#include "dem/law.h"

#include <math.h>

double
dem_contact_time (double k_n, double m_n, double e_n)
{
  double l = log (e_n);
  double omega_0 = sqrt (k_n / m_n);
  double eta = -l * omega_0 / sqrt (M_PI * M_PI + l * l);
  return M_PI / sqrt (omega_0 * omega_0 - eta * eta);
}

int
dem_law_make (dem_law *law, double k_n, double m_n, double m_t,
              const scene_contact *c, int rough, const char *what,
              couette_status *status)
{
  double l;

  if (!(c->e_n > 0 && c->e_n <= 1))
    return couette_fail (status, COUETTE_EINVAL,
                         "%s.e_n = %g: the soft-sphere engine needs 0 < e_n <= 1 "
                         "(e_n = 0 would need infinite damping)", what, c->e_n);
  if (!(k_n > 0))
    return couette_fail (status, COUETTE_EINVAL,
                         "run.dem_stiffness = %g: allowed > 0", k_n);
  l = log (c->e_n);
  law->k_n = k_n;
  law->gamma_n = 2 * m_n * (-l * sqrt (k_n / m_n) / sqrt (M_PI * M_PI + l * l));
  law->t_contact = dem_contact_time (k_n, m_n, c->e_n);
  law->k_t = law->gamma_t = law->mu = 0;
  law->rough = rough && c->mu > 0;
  if (!law->rough)
    return 0;
  if (c->e_t == 0 || !(c->e_t >= -1 && c->e_t <= 1))
    return couette_fail (status, COUETTE_EINVAL,
                         "%s.e_t = %g: the soft-sphere engine needs -1 <= e_t < 0 "
                         "or 0 < e_t <= 1 (e_t = 0 would need infinite damping)",
                         what, c->e_t);
  {
    double periods = c->e_t < 0 ? 1 : 2;   /* half or full periods per contact */
    double eta_t = -log (fabs (c->e_t)) / law->t_contact;
    double omega_t = periods * M_PI / law->t_contact;
    law->k_t = m_t * (omega_t * omega_t + eta_t * eta_t);
    law->gamma_t = 2 * m_t * eta_t;
    law->mu = c->mu;
  }
  return 0;
}
