/* edmd: collision rules (see collide.h for the derivation's conventions). */
#include <math.h>
#include "edmd/collide.h"

void
edmd_contact_init (edmd_contact *c, double e_n, double e_t, double mu,
                   double q, double radius, int pair)
{
  /* For a pair the relative motion has reduced mass m/2, so each impulse
   * changes g by twice what it would for a disk against an immovable
   * obstacle; the factor "half" carries that difference. */
  double half = pair ? 0.5 : 1.0;
  c->e_n = e_n;
  c->e_t = e_t;
  c->mu = mu;
  c->q = q;
  c->radius = radius;
  c->normal = half * (1 + e_n);
  c->stick = half * q * (1 - e_t) / (1 + q);
  c->slide = mu * c->normal;
  c->spin = 1.0 / (q * radius);
  c->tangential_gain = (1 + q) / (q * half);
}

/* The tangential impulse / m for contact-point velocities g_n > 0, g_t:
 * sticking (g_t' = e_t g_t) unless that needs more than mu times the
 * normal impulse, then Coulomb sliding against g_t. */
static inline double
tangential_impulse (const edmd_contact *c, double gn, double gt, int *sliding)
{
  double stick = -c->stick * gt;
  double limit = c->slide * gn;
  if (fabs (stick) <= limit)
    {
      *sliding = 0;
      return stick;
    }
  *sliding = 1;
  return gt > 0 ? -limit : limit;
}

/* Energy lost, per unit m: the work of the impulse J = -j_n n + j_t t at
 * the mean of the contact velocities before and after, with sign
 * reversed.  Written from the impulses, not as a difference of kinetic
 * energies, so it keeps its relative precision when the disks move fast
 * and the relative velocity is small. */
static inline double
impulse_loss (const edmd_contact *c, double gn, double gt, double jn,
              double jt)
{
  double gt_after = gt + c->tangential_gain * jt;
  return 0.5 * (jn * gn * (1 - c->e_n) - jt * (gt + gt_after));
}

void
edmd_collide_rough (const edmd_contact *c, double nx, double ny,
                    double *vxi, double *vyi, double *wi,
                    double *vxj, double *vyj, double *wj,
                    edmd_impulse *out)
{
  double tx = -ny, ty = nx;
  double dvx = *vxi - *vxj, dvy = *vyi - *vyj;
  double gn = dvx * nx + dvy * ny;
  double gt = dvx * tx + dvy * ty + c->radius * (*wi + *wj);
  int sliding;
  double jn = c->normal * gn;
  double jt = tangential_impulse (c, gn, gt, &sliding);
  double jx = -jn * nx + jt * tx, jy = -jn * ny + jt * ty;
  double dw = c->spin * jt;
  *vxi += jx;
  *vyi += jy;
  *vxj -= jx;
  *vyj -= jy;
  *wi += dw;
  *wj += dw;
  out->j_n = jn;
  out->j_t = jt;
  out->sliding = sliding;
  out->loss = impulse_loss (c, gn, gt, jn, jt);
}

void
edmd_collide_smooth (const edmd_contact *c, double nx, double ny,
                     double *vxi, double *vyi, double *vxj, double *vyj,
                     edmd_impulse *out)
{
  double gn = (*vxi - *vxj) * nx + (*vyi - *vyj) * ny;
  double jn = c->normal * gn;
  double jx = -jn * nx, jy = -jn * ny;
  *vxi += jx;
  *vyi += jy;
  *vxj -= jx;
  *vyj -= jy;
  out->j_n = jn;
  out->j_t = 0;
  out->sliding = 0;
  out->loss = impulse_loss (c, gn, 0, jn, 0);
}

void
edmd_collide_wall (const edmd_contact *c, double nx, double ny,
                   double ux, double uy,
                   double *vxi, double *vyi, double *wi,
                   edmd_impulse *out)
{
  double tx = -ny, ty = nx;
  double dvx = *vxi - ux, dvy = *vyi - uy;
  double gn = dvx * nx + dvy * ny;
  double gt = 0, jt = 0, jn = c->normal * gn;
  int sliding = 0;
  if (wi)
    {
      gt = dvx * tx + dvy * ty + c->radius * *wi;
      jt = tangential_impulse (c, gn, gt, &sliding);
      *wi += c->spin * jt;
    }
  *vxi += -jn * nx + jt * tx;
  *vyi += -jn * ny + jt * ty;
  out->j_n = jn;
  out->j_t = jt;
  out->sliding = sliding;
  out->loss = impulse_loss (c, gn, gt, jn, jt);
}
