/* couette: the package's rough-disk collision rule (src/edmd/collide.c:
 * normal restitution e_n, tangential e_t when the contact sticks, Coulomb
 * sliding with friction mu otherwise, moment of inertia I = q m r^2)
 * averaged over colliding pairs with Maxwellian velocities and spins, the
 * numbers the constitutive row "rough" needs (constitutive.h; derived in
 * doc/kinetic.texi, "Rough disks").
 *
 * Per unit s^2 = 2 T / m (the variance of each component of the relative
 * velocity of two disks) a colliding pair has g_n Rayleigh distributed
 * (collision weight g_n), and the tangential contact velocity
 * g_t = c_t + r (omega_i + omega_j) Gaussian with variance a = 1 + R / q,
 * R = T_rot / T_tr, independent of g_n.  The tangential impulse per mass
 * is j_t = -k g_t (sticking, k = q (1 - e_t) / (2 (1 + q))) or
 * -mu' g_n sign(g_t) (sliding, mu' = mu (1 + e_n) / 2) where k |g_t| > mu'
 * g_n.  With A = <j_t g_t> and B = <j_t^2> over the collisions:
 *   ratio    R with R A / (q + R) + B / q = 0: collisions neither feed nor
 *            drain the spins (a sheared gas has no other rotational
 *            source in the bulk);
 *   stick    the fraction of collisions that stick, b / sqrt(1 + b^2),
 *            b = mu' / (k sqrt a);
 *   loss     the energy lost per collision in units of that of the normal
 *            motion, 1 - e_n^2 - 2 (A + B (1 + 1/q)); where it is below 1,
 *            an effective restitution e_energy = sqrt(1 - loss) loses as
 *            much (above 1 none does);
 *   eta_t    k stick: the tangential impulse's share of the collisional
 *            momentum transfer in a shear flow, which adds to the 1 + e_n
 *            of the smooth disks' collisional viscosity.
 * A disk against a fixed wall disk is the pair's relative motion at half
 * the mass (k and mu' twice as large, the velocity variances half), so it
 * loses energy with the same loss at the same R.
 * Without a tangential impulse (e_t = 1 or mu = 0) R = 0, loss = 1 - e_n^2
 * and eta_t = 0.  */
#ifndef COUETTE_KINETIC_ROUGH_H
#define COUETTE_KINETIC_ROUGH_H

typedef struct
{
  double e_n, e_t, mu, q;   /* the rule averaged */
  double ratio, stick, loss, eta_t;
} rough_averages;

/* The averages of the rule (E_N, E_T, MU, Q); 0, or a status-free -1 when
 * an argument lies outside 0 <= e_n <= 1, -1 <= e_t <= 1, mu >= 0,
 * 0 < q (callers check their inputs first and name them). */
int rough_average (double e_n, double e_t, double mu, double q, rough_averages *r);

/* R = q (1 - e_t) / (1 + 2 q + e_t): the ratio when every collision
 * sticks (mu -> infinity), a closed form for the tests. */
double rough_sticking_ratio (double e_t, double q);

#endif
