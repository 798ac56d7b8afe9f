/* couette dem: the time step, velocity Verlet (kick, drift, forces, kick).
 *
 * Velocity Verlet is symplectic and second order for the conservative
 * springs.  The dashpots need a velocity at the end of the step, where the
 * forces are evaluated; they get the prediction v(t) + a(t) dt, which keeps
 * the damping second order too (the mid-step velocity would lag by dt/2). */
#include <config.h>
#include "dem/state.h"

#include <string.h>

static inline __attribute__ ((always_inline)) void
drift (dem_engine *restrict sim, const int rough)
{
  const size_t n = sim->n;
  const double dt = sim->dt, half = 0.5 * dt;
  const double limit2 = 0.25 * sim->skin * sim->skin;
  double *restrict x = sim->x, *restrict y = sim->y;
  double *restrict vx = sim->vx, *restrict vy = sim->vy, *restrict omega = sim->omega;
  double *restrict vpx = sim->vpx, *restrict vpy = sim->vpy, *restrict wp = sim->wp;
  const double *restrict ax = sim->ax, *restrict ay = sim->ay, *restrict alpha = sim->alpha;
  const double *restrict x_ref = sim->x_ref, *restrict y_ref = sim->y_ref;
  double moved2 = 0;
  size_t i;

  for (i = 0; i < n; i++)
    {
      double hx = vx[i] + half * ax[i];
      double hy = vy[i] + half * ay[i];
      double ex, ey;
      x[i] += dt * hx;
      y[i] += dt * hy;
      vx[i] = hx;
      vy[i] = hy;
      vpx[i] = hx + half * ax[i];
      vpy[i] = hy + half * ay[i];
      ex = x[i] - x_ref[i];
      ey = y[i] - y_ref[i];
      moved2 = ex * ex + ey * ey > moved2 ? ex * ex + ey * ey : moved2;
    }
  if (rough)
    for (i = 0; i < n; i++)
      {
        omega[i] += half * alpha[i];
        wp[i] = omega[i] + half * alpha[i];
      }
  if (moved2 > limit2)
    sim->need_rebuild = 1;
}

/* Turn forces into accelerations and finish the step's velocities. */
static inline __attribute__ ((always_inline)) void
kick (dem_engine *restrict sim, const int rough)
{
  const size_t n = sim->n;
  const double half = 0.5 * sim->dt, inv_m = 1 / sim->mass;
  double *restrict vx = sim->vx, *restrict vy = sim->vy, *restrict omega = sim->omega;
  double *restrict ax = sim->ax, *restrict ay = sim->ay, *restrict alpha = sim->alpha;
  size_t i;

  for (i = 0; i < n; i++)
    {
      ax[i] *= inv_m;
      ay[i] *= inv_m;
      vx[i] += half * ax[i];
      vy[i] += half * ay[i];
    }
  if (rough)
    {
      const double inv_i = 1 / sim->inertia;
      for (i = 0; i < n; i++)
        {
          alpha[i] *= inv_i;
          omega[i] += half * alpha[i];
        }
    }
}

static inline __attribute__ ((always_inline)) void
step (dem_engine *restrict sim, const int rough)
{
  drift (sim, rough);
  if (sim->need_rebuild)
    {
      int rc = dem_contacts_rebuild (sim);
      if (rc)
        {
          sim->failed = rc;
          return;
        }
    }
  sim->steps++;
  memset (sim->ax, 0, sim->n * sizeof *sim->ax);
  memset (sim->ay, 0, sim->n * sizeof *sim->ay);
  if (rough)
    memset (sim->alpha, 0, sim->n * sizeof *sim->alpha);
  dem_forces (sim);
  kick (sim, rough);
}

void
dem_step (dem_engine *sim, uint64_t nsteps)
{
  uint64_t s;
  if (sim->rough)
    for (s = 0; s < nsteps && !sim->failed; s++)
      step (sim, 1);
  else
    for (s = 0; s < nsteps && !sim->failed; s++)
      step (sim, 0);
  sim->tally.events += s;
}
