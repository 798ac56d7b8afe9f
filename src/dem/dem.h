/* couette dem: the time-step soft-sphere engine.
 *
 * Disks interact through the contact law of dem/law.h (linear spring-
 * dashpot normal force, Cundall-Strack tangential spring with a Coulomb
 * limit), integrated with velocity Verlet at a fixed time step.  The walls
 * are the same bumpy walls as the event-driven engine's: disks of the gas
 * radius with centres on y = -Ly/2 and y = +Ly/2, spaced by wall_spacing,
 * moving with the wall speeds, and a flat backstop on the same lines when
 * the scene has one.  Neighbours are found with a cell grid and a Verlet
 * list with a skin; contact histories live in the list.
 *
 * Defaults (scene key 0 = default):
 *   run.max_overlap = 0.01 (fraction of r; the scene default);
 *   run.stiffness   = m v^2 / (dem_max_overlap r)^2 with the impact
 *       speed v = max (2 |U|, 2 sqrt (T0)): an undamped head-on disk-wall
 *       impact at v (reduced mass m) overlaps by at most dem_max_overlap r;
 *       damping and the smaller disk-disk reduced mass m/2 only lower it;
 *   run.dt = t_c / 50, t_c the disk-disk contact duration (the
 *       shortest contact); a dt above t_c / 10 is rejected.  */
#ifndef COUETTE_DEM_DEM_H
#define COUETTE_DEM_DEM_H

#include <stdint.h>
#include "scene.h"
#include "status.h"
#include "frame.h"
#include "tally.h"
#include "dem/law.h"

typedef struct dem_engine dem_engine;

/* Defaults and limits (see above). */
#define DEM_DEFAULT_MAX_OVERLAP 0.01
#define DEM_STEPS_PER_CONTACT 50
#define DEM_MIN_STEPS_PER_CONTACT 10

/* Stiffness and time step the scene gives or implies. */
typedef struct
{
  double k_n;          /* normal stiffness */
  double dt;           /* time step */
  double t_contact;    /* disk-disk contact duration (the shortest) */
  double v_impact;     /* impact speed of the overlap bound */
  double max_overlap;  /* overlap bound, fraction of r */
} dem_params;

int dem_params_resolve (const couette_scene *scene, dem_params *params,
                        couette_status *status);

/* A simulation of the scene with all disks at rest at the origin; give
 * the initial state with dem_set_state.  NULL on failure. */
dem_engine *dem_alloc (const couette_scene *scene, couette_status *status);
/* Positions (0 <= x < Lx, -Ly/2 < y < Ly/2), velocities and spins (OMEGA
 * may be NULL: zero spins) at time T0; resets contacts and the tally. */
int dem_set_state (dem_engine *sim, const double *x, const double *y,
                   const double *vx, const double *vy, const double *omega,
                   double t0, couette_status *status);
/* Advance by NSTEPS time steps. */
void dem_step (dem_engine *sim, uint64_t nsteps);
double dem_time (const dem_engine *sim);
double dem_dt (const dem_engine *sim);
/* Laws of the disk-disk and disk-wall contacts. */
const dem_law *dem_pair_law (const dem_engine *sim);
const dem_law *dem_wall_law (const dem_engine *sim);
/* Kinetic energy (translation and rotation) and the elastic energy stored
 * in open contacts. */
double dem_kinetic_energy (const dem_engine *sim);
double dem_stored_energy (const dem_engine *sim);
/* The state at the current time (wrapped positions). */
void dem_frame (dem_engine *sim, couette_frame *frame);
couette_tally *dem_tally (dem_engine *sim);
/* Neighbour-list rebuilds so far (for benchmarks). */
uint64_t dem_rebuilds (const dem_engine *sim);
void dem_free (dem_engine *sim);

#endif
