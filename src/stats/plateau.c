/* couette: a series on its plateau (see plateau.h). */
#include <config.h>
#include <math.h>
#include <stdlib.h>
#include "stats/plateau.h"

/* Rows each side of the running mean that resolves the rise. */
enum { RISE_HALF_WINDOW = 10, MIN_STATE_WINDOW = 20 };

/* The mean of A over rows i - HALF .. i + HALF, clipped to 0..N-1, from
 * the cumulative sums CS (CS[j] = A[0] + ... + A[j-1]). */
static double
running_mean (const double *cs, size_t n, size_t i, size_t half)
{
  size_t lo = i > half ? i - half : 0;
  size_t hi = i + half < n ? i + half : n - 1;
  return (cs[hi + 1] - cs[lo]) / (double) (hi - lo + 1);
}

int
stats_plateau (const double *t, const double *a, size_t n, size_t i0,
               double mean, double err, double tau, stats_plateau_result *r,
               couette_status *status)
{
  if (n < 2 || i0 >= n || !isfinite (mean) || !(err >= 0.0) || !(tau >= 0.0)
      || !isfinite (err) || !isfinite (tau))
    return couette_fail (status, COUETTE_EINVAL,
                         "plateau: %zu rows from row %zu, mean %g +- %g, "
                         "tau %g: allowed >= 2 rows, a plateau inside them, "
                         "finite mean, error and tau >= 0", n, i0, mean, err,
                         tau);
  double dt = t[1] - t[0];
  if (!(dt > 0.0))
    return couette_fail (status, COUETTE_EINVAL,
                         "plateau: time step %g: allowed increasing times", dt);
  double *cs = malloc ((n + 1) * sizeof *cs);
  if (!cs)
    return couette_fail (status, COUETTE_ENOMEM, "plateau: out of memory for "
                         "%zu rows", n);
  cs[0] = 0.0;
  for (size_t i = 0; i < n; i++)
    {
      if (!isfinite (a[i]) || !isfinite (t[i]))
        {
          free (cs);
          return couette_fail (status, COUETTE_EINVAL, "plateau: row %zu (t = "
                               "%g) is %g: allowed finite values", i, t[i],
                               a[i]);
        }
      cs[i + 1] = cs[i] + a[i];
    }
  size_t m = n - i0;
  double var = 0.0;
  for (size_t i = i0; i < n; i++)
    var += (a[i] - mean) * (a[i] - mean);
  var /= (double) m;

  double window = floor (10.0 * tau / dt);
  size_t w = window < MIN_STATE_WINDOW ? MIN_STATE_WINDOW : (size_t) window;
  double noise = sqrt (var * 2.0 * tau / ((double) w * dt));
  double s = mean >= 0.0 ? 1.0 : -1.0;

  r->tau_rise = NAN;
  if (mean * s > 3.0 * err)
    {
      double q0 = running_mean (cs, n, 0, RISE_HALF_WINDOW);
      double target = q0 + (1.0 - exp (-1.0)) * (mean - q0);
      for (size_t i = 0; i < n; i++)
        if ((running_mean (cs, n, i, RISE_HALF_WINDOW) - target) * s >= 0.0)
          {
            r->tau_rise = t[i] - t[0];
            break;
          }
    }
  double h = mean * s / 2.0;
  int state = 0;
  size_t reversed = 0;
  r->switches = 0;
  for (size_t i = i0; i < n; i++)
    {
      if (a[i] * s < 0.0)
        reversed++;
      double rm = running_mean (cs, n, i, w / 2);
      int next = rm > h ? 1 : rm < -h ? -1 : state;
      if (state != 0 && next != state)
        r->switches++;
      state = next;
    }
  r->h_noise = noise > 0.0 ? h / noise : 0.0;
  r->reversed = (double) reversed / (double) m;
  r->t_plateau = t[n - 1] - t[i0];
  free (cs);
  return COUETTE_OK;
}
