/* edmd: collision rules of rough inelastic disks (Walton's model).
 *
 * Conventions (derived in doc/simulate.texi, checked in tests/check_collide.c):
 *   n = (r_j - r_i)/|r_j - r_i|, t = n rotated by +pi/2;
 *   g = (v_i - v_j) + r (omega_i + omega_j) t is the relative velocity of
 *   the contact points, g_n = g.n > 0 when approaching, g_t = g.t;
 *   the impulse on i is J = -j_n n + j_t t, on j it is -J, and both spins
 *   change by r j_t / I (I = q m r^2).
 * Pair (reduced mass m/2):
 *   j_n = m (1 + e_n) g_n / 2                    so that g_n' = -e_n g_n,
 *   sticking: j_t = m q (e_t - 1) g_t / (2 (1+q)) so that g_t' = e_t g_t,
 *   sliding:  j_t = -mu j_n sgn(g_t)  when |g_t| / g_n > phi_0,
 *   phi_0 = (1+q) mu (1+e_n) / (q (1-e_t)).
 * Wall disk (infinite mass, no spin, moving with its wall at u): the same
 * with v_j = u, omega_j = 0 and the reduced mass m in place of m/2.
 * Smooth disks: j_t = 0 and no spins at all.  */
#ifndef COUETTE_EDMD_COLLIDE_H
#define COUETTE_EDMD_COLLIDE_H

/* Coefficients of one kind of contact, precomputed once. */
typedef struct
{
  double e_n, e_t, mu;
  double q;            /* I = q m r^2 */
  double radius;
  double normal;       /* (1 + e_n) / 2: j_n / (m g_n) for a pair */
  double stick;        /* q (1 - e_t) / (2 (1+q)): -j_t / (m g_t) sticking */
  double slide;        /* mu (1 + e_n) / 2: |j_t| / (m g_n) sliding */
  double spin;         /* r / I times m: omega change per unit j_t / m */
  double tangential_gain; /* change of g_t per unit j_t / m */
} edmd_contact;

/* PAIR = 1 for two gas disks (reduced mass m/2), 0 for a disk against an
 * immovable wall disk or flat wall (reduced mass m). */
void edmd_contact_init (edmd_contact *c, double e_n, double e_t, double mu,
                        double q, double radius, int pair);

/* What a collision did, for the tallies (energy in units of m). */
typedef struct
{
  double j_n, j_t;     /* impulse magnitudes / m, as in the header comment */
  double loss;         /* kinetic energy lost / m (>= 0) */
  int sliding;
} edmd_impulse;

/* Rough pair: velocities and spins of i and j updated in place;
 * (nx, ny) is the unit normal from i to j. */
void edmd_collide_rough (const edmd_contact *c, double nx, double ny,
                         double *vxi, double *vyi, double *wi,
                         double *vxj, double *vyj, double *wj,
                         edmd_impulse *out);

/* Smooth pair: normal impulse only. */
void edmd_collide_smooth (const edmd_contact *c, double nx, double ny,
                          double *vxi, double *vyi, double *vxj, double *vyj,
                          edmd_impulse *out);

/* Disk i against an immovable obstacle moving with velocity (ux, uy) and
 * no spin (a wall disk, or a flat wall with n = (0, +-1)); WI may be NULL
 * for smooth disks (then j_t = 0).  The loss is measured in the obstacle's
 * frame, where it is the energy dissipated. */
void edmd_collide_wall (const edmd_contact *c, double nx, double ny,
                        double ux, double uy,
                        double *vxi, double *vyi, double *wi,
                        edmd_impulse *out);

#endif
