/* couette dem: contact forces (law.h) between disks, with the wall disks
 * and with the backstop, and what the tally records of them.
 *
 * Conventions: for a contact of disk i with body j, n is the unit vector
 * from i to j and t is n turned by +pi/2; g = v_i - v_j + a (omega_i +
 * omega_j) t is the contact-point relative velocity, with the lever arm
 * a = |r_ij| / 2 (the contact point is the middle of the overlap;
 * omega_j = 0 for a wall disk and the backstop, where a = r - delta), g_n =
 * g.n > 0 approaching, g_t = g.t.  The force on i is -F_n n + F_t t, its
 * torque a F_t; j gets the opposite force and the same torque.  The
 * dashpots see the velocities predicted to the end of the step; the spring
 * xi advances with the mid-step velocities, as the positions do. */
#include <config.h>
#include "dem/state.h"

#include <math.h>

/* The tangential force of one contact: advances the spring XI by the
 * mid-step slip G_HALF * SLIP_DT (SLIP_DT = DT but in the step the contact
 * opened, see contact_age), applies the Coulomb limit MU |F_N|, and
 * returns F_t; adds the energy the contact dissipated tangentially to
 * *DISS. */
static inline __attribute__ ((always_inline)) double
tangential (const dem_law *law, double f_n, double g_pred, double g_half,
            double dt, double slip_dt, double *xi, double *diss)
{
  double xi_old = *xi;
  double xi_new = xi_old + g_half * slip_dt;
  double f_t = -law->k_t * xi_new - law->gamma_t * g_pred;
  double limit = law->mu * fabs (f_n);
  if (fabs (f_t) > limit)
    {
      f_t = copysign (limit, f_t);
      xi_new = -(f_t + law->gamma_t * g_pred) / law->k_t;
      /* Sliding: the work taken from the disks' relative motion less
       * what the spring kept. */
      *diss += -f_t * g_half * dt
        - (dem_spring_energy (law->k_t, xi_new)
           - dem_spring_energy (law->k_t, xi_old));
    }
  else
    /* Sticking: the spring is conservative, the dashpot dissipates.  (The
     * work of -k_t xi_new over the step would book k_t (g dt)^2 / 2 too
     * much each step.) */
    *diss += law->gamma_t * g_pred * g_half * dt;
  *xi = xi_new;
  return f_t;
}

/* How long a contact found open at the end of a step has been open, at
 * most DT: the overlap over the approach speed.  Starting the spring with
 * the full step would err by up to g_t dt, an error of first order that
 * is 2-5% of e_t at dt = t_c / 50. */
static inline __attribute__ ((always_inline)) double
contact_age (double delta, double g_n, double dt)
{
  return g_n * dt > delta ? delta / g_n : dt;
}

static inline __attribute__ ((always_inline)) void
pair_forces (dem_engine *restrict sim, const int rough)
{
  const double *restrict x = sim->x, *restrict y = sim->y;
  const double *restrict vx = sim->vx, *restrict vy = sim->vy;
  const double *restrict vpx = sim->vpx, *restrict vpy = sim->vpy;
  const double *restrict omega = sim->omega, *restrict wp = sim->wp;
  double *restrict fx = sim->ax, *restrict fy = sim->ay, *restrict torque = sim->alpha;
  const dem_law law = sim->pp;
  const double r = sim->radius, contact2 = 4 * r * r, dt = sim->dt;
  const int virial = sim->want_virial;
  double diss_dashpot = 0, diss = 0;
  uint64_t new_contacts = 0;
  dem_pair *restrict pair = sim->pairs, *end = sim->pairs + sim->n_pairs;

  for (; pair < end; pair++)
    {
      const int32_t i = pair->i, j = pair->j;
      const double dx = x[i] - x[j] + pair->sx;
      const double dy = y[i] - y[j] + pair->sy;
      const double d2 = dx * dx + dy * dy;
      double dist, nx, ny, g_n, f_n, f_x, f_y;

      if (d2 >= contact2)
        {
          if (pair->touching)
            {
              if (rough)
                diss += dem_spring_energy (law.k_t, pair->xi);
              pair->touching = 0;
              pair->xi = 0;
            }
          continue;
        }
      dist = sqrt (d2);
      nx = -dx / dist;
      ny = -dy / dist;
      g_n = (vpx[i] - vpx[j]) * nx + (vpy[i] - vpy[j]) * ny;
      f_n = law.k_n * (2 * r - dist) + law.gamma_n * g_n;
      diss_dashpot += law.gamma_n * g_n * g_n;
      f_x = -f_n * nx;
      f_y = -f_n * ny;
      if (rough && law.rough)
        {
          /* t = (-ny, nx); the contact point is the middle of the overlap,
           * dist/2 from both centres, which makes the torques conserve
           * angular momentum exactly. */
          const double arm = 0.5 * dist;
          double g_pred = -(vpx[i] - vpx[j]) * ny + (vpy[i] - vpy[j]) * nx
            + arm * (wp[i] + wp[j]);
          double g_half = -(vx[i] - vx[j]) * ny + (vy[i] - vy[j]) * nx
            + arm * (omega[i] + omega[j]);
          double slip_dt = pair->touching ? dt : contact_age (2 * r - dist, g_n, dt);
          double f_t = tangential (&law, f_n, g_pred, g_half, dt, slip_dt,
                                   &pair->xi, &diss);
          f_x -= f_t * ny;
          f_y += f_t * nx;
          torque[i] += arm * f_t;
          torque[j] += arm * f_t;
        }
      if (!pair->touching)
        {
          new_contacts++;
          if (sim->want_sequences)
            sim->last_wall[i] = sim->last_wall[j] = DEM_NO_WALL_DISK;
        }
      pair->touching = 1;
      fx[i] += f_x;
      fy[i] += f_y;
      fx[j] -= f_x;
      fy[j] -= f_y;
      if (virial)
        {
          sim->tally.virial[0] += dx * f_x * dt;
          sim->tally.virial[1] += dx * f_y * dt;
          sim->tally.virial[2] += dy * f_x * dt;
          sim->tally.virial[3] += dy * f_y * dt;
        }
      if (sim->transfer.transfer)
        sim->transfer.transfer (sim->transfer.ctx, y[i] - dy, y[i], f_x * dt, f_y * dt);
    }
  sim->tally.collisions += new_contacts;
  sim->tally.dissipated += diss_dashpot * dt + diss;
}

/* Force of one wall contact on disk I: normal N (from the disk to the
 * wall body), overlap DELTA, lever ARM from the centre to the contact
 * point, wall speed U; FRESH if the contact opened in this step; XI the
 * spring.  Adds to the disk's force and
 * torque and to the tally of wall W. */
static inline __attribute__ ((always_inline)) void
wall_contact (dem_engine *restrict sim, const int rough, int32_t i, int w,
              double nx, double ny, double delta, double arm, int fresh,
              double *xi)
{
  const dem_law *law = &sim->pw;
  const double dt = sim->dt, u = sim->wall_speed[w];
  double g_n = (sim->vpx[i] - u) * nx + sim->vpy[i] * ny;
  double f_n = law->k_n * delta + law->gamma_n * g_n;
  double f_x = -f_n * nx, f_y = -f_n * ny;
  double diss = law->gamma_n * g_n * g_n * dt;

  if (rough && law->rough)
    {
      double g_pred = -(sim->vpx[i] - u) * ny + sim->vpy[i] * nx + arm * sim->wp[i];
      double g_half = -(sim->vx[i] - u) * ny + sim->vy[i] * nx + arm * sim->omega[i];
      double slip_dt = fresh ? contact_age (delta, g_n, dt) : dt;
      double f_t = tangential (law, f_n, g_pred, g_half, dt, slip_dt, xi, &diss);
      f_x -= f_t * ny;
      f_y += f_t * nx;
      sim->alpha[i] += arm * f_t;
    }
  sim->ax[i] += f_x;
  sim->ay[i] += f_y;
  sim->tally.dissipated += diss;
  sim->tally.wall_work[w] += f_x * u * dt;
  sim->tally.wall_impulse[w][0] += f_x * dt;
  sim->tally.wall_impulse[w][1] += f_y * dt;
  if (sim->transfer.transfer)
    sim->transfer.transfer (sim->transfer.ctx, w ? 0.5 * sim->ly : -0.5 * sim->ly,
                            sim->y[i], f_x * dt, f_y * dt);
}

static inline __attribute__ ((always_inline)) void
wall_forces (dem_engine *restrict sim, const int rough)
{
  const double r = sim->radius, contact2 = 4 * r * r, d = sim->wall_d;
  const double t = sim->t0 + (double) sim->steps * sim->dt;
  const int32_t slots = sim->slots, count = sim->wall_count;
  double phase[2];
  size_t k;
  int w;

  /* Wall disk k of wall w is centred at x = phase[w] + k d. */
  for (w = 0; w < 2; w++)
    {
      phase[w] = fmod (sim->wall_speed[w] * t, d);
      if (phase[w] < 0)
        phase[w] += d;
    }
  for (k = 0; k < sim->n_near; k++)
    {
      const int32_t i = sim->near_wall[k];
      const int upper = sim->y[i] > 0;
      const double cy = upper ? 0.5 * sim->ly : -0.5 * sim->ly;
      const double dy = sim->y[i] - cy;
      int32_t *slot_disk = sim->slot_disk + (size_t) i * slots;
      double *slot_xi = sim->slot_xi + (size_t) i * slots;
      int32_t kept_disk[slots];
      double kept_xi[slots];
      int32_t kept = 0, s;
      long first, last, kd;

      if (dy * dy < contact2)
        {
          first = (long) ceil ((sim->x[i] - 2 * r - phase[upper]) / d);
          last = (long) floor ((sim->x[i] + 2 * r - phase[upper]) / d);
          for (kd = first; kd <= last; kd++)
            {
              const double dx = sim->x[i] - (phase[upper] + (double) kd * d);
              const double d2 = dx * dx + dy * dy;
              double dist, xi = 0;
              int32_t id;
              if (d2 >= contact2)
                continue;
              id = (int32_t) (((kd % count) + count) % count) + (upper ? count : 0);
              for (s = 0; s < slots && slot_disk[s] != id; s++)
                ;
              if (s < slots)
                xi = slot_xi[s];
              else
                {
                  sim->tally.wall_collisions[upper]++;
                  if (sim->want_sequences)
                    {
                      /* Two wall disks of one wall in a row: the last
                       * wall disk is another of the same wall. */
                      int32_t last = sim->last_wall[i];
                      if (last != DEM_NO_WALL_DISK && last != id
                          && last / count == upper)
                        sim->tally.wall_sequences[upper]++;
                      sim->last_wall[i] = id;
                    }
                }
              dist = sqrt (d2);
              wall_contact (sim, rough, i, upper, -dx / dist, -dy / dist,
                            2 * r - dist, 0.5 * dist, s == slots, &xi);
              kept_disk[kept] = id;
              kept_xi[kept] = xi;
              kept++;
            }
        }
      /* Springs of wall contacts that opened this step. */
      for (s = 0; s < slots && slot_disk[s] != DEM_NO_WALL_DISK; s++)
        {
          int32_t q;
          for (q = 0; q < kept && kept_disk[q] != slot_disk[s]; q++)
            ;
          if (q == kept && rough)
            sim->tally.dissipated += dem_spring_energy (sim->pw.k_t, slot_xi[s]);
        }
      for (s = 0; s < slots; s++)
        {
          slot_disk[s] = s < kept ? kept_disk[s] : DEM_NO_WALL_DISK;
          slot_xi[s] = s < kept ? kept_xi[s] : 0;
        }

      if (sim->backstop)
        {
          /* The flat backstop lies on the wall-disk centre line. */
          double delta = r - (0.5 * sim->ly - fabs (sim->y[i]));
          if (delta > 0)
            {
              int fresh = !sim->back_touch[i];
              sim->tally.backstop_collisions[upper] += fresh;
              if (fresh && sim->want_sequences)
                sim->last_wall[i] = DEM_NO_WALL_DISK;
              sim->back_touch[i] = 1;
              wall_contact (sim, rough, i, upper, 0, upper ? 1 : -1, delta,
                            r - delta, fresh, &sim->back_xi[i]);
            }
          else if (sim->back_touch[i])
            {
              if (rough)
                sim->tally.dissipated += dem_spring_energy (sim->pw.k_t, sim->back_xi[i]);
              sim->back_touch[i] = 0;
              sim->back_xi[i] = 0;
            }
        }
    }
}

static void
forces_rough (dem_engine *sim)
{
  pair_forces (sim, 1);
  if (sim->walls)
    wall_forces (sim, 1);
}

static void
forces_smooth (dem_engine *sim)
{
  pair_forces (sim, 0);
  if (sim->walls)
    wall_forces (sim, 0);
}

void
dem_forces (dem_engine *sim)
{
  if (sim->rough)
    forces_rough (sim);
  else
    forces_smooth (sim);
}
