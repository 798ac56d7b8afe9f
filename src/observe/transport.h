/* couette: mean square displacement and velocity autocorrelation (Sec. IV).
 *
 * Over the disks and every sample as a time origin (lags 0 .. L-1,
 * L = corr_time / sample_every + 1), with unwrapped positions
 * x = x + image_x Lx (and y likewise in a fully periodic box):
 *   msd_x  r_x^2(t) = <(x(t) - x(0) - <v_x> t)^2>, the drift <v_x> from a
 *          straight-line fit (gsl_fit_linear) of the mean displacement
 *          mean_dx(t) = <x(t) - x(0)>; computed exactly as
 *          <dx^2> - 2 <v_x> t mean_dx + <v_x>^2 t^2
 *   msd_y  r_y^2(t) = <(y(t) - y(0))^2>
 *   vacf_x c_x(t) = <(v_x(t) - <v_x>)(v_x(0) - <v_x>)>, <v_x> the mean over
 *          the disks and samples of the ensemble member
 *   vacf_y c_y(t) = <v_y(t) v_y(0)>
 * and per stripe i of width transport_stripe (stripe 0 at the lower wall),
 * over the disks in stripe i at the time origin:
 *   vacf_x_stripe c_x^i(t) = <(v_x(t) - vbar^i(t))(v_x(0) - vbar^i(0))>_i,
 *                 vbar^i(t) the mean v_x at time t of that same group
 *   vacf_y_stripe c_y^i(t) = <v_y(t) v_y(0)>_i
 * The trajectories of an ensemble member are kept until it ends
 * (observe_transport_restart or observe_transport_write); then the system-wide functions
 * come from the FFT (diffusion/msd.h, diffusion/corr.h) and the per-stripe
 * ones, whose groups change with the origin, from direct sums.  Averages
 * are over all (disk, origin) pairs of all members.  With two or more
 * members msd_x_err, msd_y_err, vacf_x_err and vacf_y_err give the
 * standard error from the spread between the members' own averages
 * (independent runs, so an honest error bar for each lag).  */
#ifndef COUETTE_OBSERVE_TRANSPORT_H
#define COUETTE_OBSERVE_TRANSPORT_H

#include <stddef.h>
#include "status.h"

typedef struct observe_transport observe_transport;

typedef struct
{
  size_t n;              /* disks */
  double lx, ly;
  double dt;             /* time between samples */
  size_t samples;        /* samples per ensemble member */
  size_t lags;           /* L */
  int msd, vacf;         /* which functions */
  double stripe_width;   /* > 0: per-stripe VACF (needs vacf) */
} observe_transport_config;

observe_transport *observe_transport_alloc (const observe_transport_config *config, couette_status *status);
/* The rest through observe_transport_type (observe/type.h): sample,
 * restart (end the ensemble member: fold its trajectories into the
 * averages), write (datasets into GROUP, ending the current member
 * first), save, load, merge, free. */

#endif
