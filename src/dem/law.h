/* couette dem: the contact law of the soft-sphere engine.
 *
 * Normal force (linear spring-dashpot), on the overlap delta = 2 r - |r_ij|
 * and its rate g_n = d(delta)/dt (> 0 approaching):
 *     F_n = k_n delta + gamma_n g_n          (repulsive when positive)
 * With the reduced mass m_n (m/2 disk-disk, m disk-wall) the overlap obeys
 * a damped oscillator, m_n delta'' = -k_n delta - gamma_n delta'.  With
 * eta = gamma_n / (2 m_n), omega_0^2 = k_n / m_n, omega^2 = omega_0^2 - eta^2
 * the contact ends (delta = 0 again) after t_c = pi / omega with
 *     e_n = exp (-eta t_c),
 * independent of the impact speed (Schaefer, Dippel, Wolf, J. Phys. I
 * France 6, 5 (1996); Luding, "Collisions & contacts between two particles",
 * in Physics of dry granular media, 1998).  So
 *     eta = -ln(e_n) omega_0 / sqrt (pi^2 + ln^2 e_n).
 * The force is not clipped at zero: the small attractive dashpot tail at
 * the end of a contact is what makes e_n exact.
 *
 * Tangential force (Cundall-Strack): a spring on the tangential
 * displacement xi of the contact points, accumulated over the contact
 * (xi' = g_t, the contact-point slip velocity), with a dashpot, and a
 * Coulomb limit:
 *     F_t = -k_t xi - gamma_t g_t,  |F_t| <= mu |F_n|;
 * when the limit is exceeded F_t is set to the limit and xi to the value
 * that gives it (xi = -(F_t + gamma_t g_t) / k_t).  In 2D the tangent is a
 * single direction, so storing xi as a scalar along the current tangent is
 * the rotation of the spring with the contact.
 * While sticking, g_t obeys m_t g_t'' = -k_t g_t - gamma_t g_t' with the
 * tangential reduced mass m_t = m q / (2 (1 + q)) disk-disk and
 * m q / (1 + q) disk-wall (I = q m r^2; both spins turn by r F_t / I).
 * Choosing the tangential oscillator's damped frequency so that the
 * contact lasts half its period (e_t < 0) or a full period (e_t > 0) gives
 * g_t' = e_t g_t at the end of a sticking contact, with
 *     eta_t = -ln|e_t| / t_c,  k_t = m_t ((j pi / t_c)^2 + eta_t^2), j = 1, 2
 * (Schaefer, Dippel, Wolf 1996, Sec. 2.2: the half-period rule for
 * negative e_t).  */
#ifndef COUETTE_DEM_LAW_H
#define COUETTE_DEM_LAW_H

#include "scene.h"
#include "status.h"

typedef struct
{
  double k_n, gamma_n;   /* normal spring and dashpot */
  double k_t, gamma_t;   /* tangential spring and dashpot; 0 if frictionless */
  double mu;             /* Coulomb limit; 0 if frictionless */
  double t_contact;      /* duration of a normal contact */
  int rough;             /* 1 if there is a tangential force at all */
} dem_law;

/* Fill LAW for stiffness K_N between bodies of normal reduced mass M_N and
 * tangential reduced mass M_T with the restitution and friction of C.
 * ROUGH = 0 gives a frictionless contact (the smooth model).  WHAT names
 * the scene section in messages ("collisions" or "walls"). */
int dem_law_make (dem_law *law, double k_n, double m_n, double m_t,
                  const scene_contact *c, int rough, const char *what,
                  couette_status *status);

/* Duration of a normal contact for stiffness K_N, reduced mass M_N and
 * restitution E_N. */
double dem_contact_time (double k_n, double m_n, double e_n);

#endif
