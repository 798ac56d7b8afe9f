/* couette: statistics of the asymmetry over seeds (see seeds.h). */
#include <config.h>
#include "stats/seeds.h"

#include <math.h>
#include "stats/binomial.h"

int
stats_t2_moments (double nu, double *mean, double *var, couette_status *status)
{
  if (!(nu > 4.0) || !isfinite (nu))
    return couette_fail (status, COUETTE_EINVAL,
                         "stats_t2_moments: nu = %g: allowed > 4 (finite "
                         "variance)", nu);
  *mean = nu / (nu - 2.0);
  *var = 2.0 * nu * nu * (nu - 1.0) / ((nu - 2.0) * (nu - 2.0) * (nu - 4.0));
  return COUETTE_OK;
}

/* Sums of one quantity for its mean and scatter error. */
typedef struct
{
  double n, s, s2;
} sums;

static void
add (sums *m, double x)
{
  m->n += 1.0;
  m->s += x;
  m->s2 += x * x;
}

static double
mean_of (const sums *m)
{
  return m->n > 0 ? m->s / m->n : NAN;
}

static double
err_of (const sums *m)
{
  if (m->n < 2)
    return NAN;
  double v = (m->s2 - m->s * m->s / m->n) / (m->n - 1.0);
  return sqrt ((v > 0.0 ? v : 0.0) / m->n);
}

int
stats_seeds (const stats_seed_run *runs, size_t n, stats_seeds_result *r,
             couette_status *status)
{
  sums abs_a = { 0 }, al_a = { 0 }, dn = { 0 }, rise = { 0 };
  double chi = 0.0, ref = 0.0, var = 0.0, tau_c = 0.0, rev = 0.0;
  *r = (stats_seeds_result) { 0 };
  for (size_t i = 0; i < n; i++)
    {
      const stats_seed_run *u = runs + i;
      if (!isfinite (u->a))
        continue;
      double s = u->a >= 0.0 ? 1.0 : -1.0, mean, v;
      r->runs++;
      add (&abs_a, fabs (u->a));
      add (&al_a, u->a * u->sign_vd);
      add (&dn, u->dn * s);
      chi += u->a_err > 0.0 ? (u->a / u->a_err) * (u->a / u->a_err) : NAN;
      if (stats_t2_moments (u->blocks - 1.0, &mean, &v, NULL))
        mean = v = NAN;
      ref += mean;
      var += v;
      r->unconverged += !u->a_converged;
      int decided = fabs (u->a) > 3.0 * u->a_err;
      if (decided)
        {
          r->decided++;
          r->followed += s == u->sign_vd;
        }
      if (isfinite (u->tau_rise))
        add (&rise, u->tau_rise);
      tau_c += u->tau_c;
      if (decided && u->h_noise > 3.0)
        {
          r->resolved++;
          r->switches += u->switches;
          r->t_obs += u->t_plateau;
        }
      rev += u->reversed;
    }
  double runs_d = (double) r->runs;
  r->abs_a = mean_of (&abs_a);
  r->abs_a_err = err_of (&abs_a);
  r->al_a = mean_of (&al_a);
  r->al_a_err = err_of (&al_a);
  r->dn = mean_of (&dn);
  r->dn_err = err_of (&dn);
  r->tau_rise = mean_of (&rise);
  r->tau_rise_err = err_of (&rise);
  r->chi2 = r->runs ? chi / runs_d : NAN;
  r->chi2_ref = r->runs ? ref / runs_d : NAN;
  r->chi2_sd = r->runs ? sqrt (var) / runs_d : NAN;
  r->tau_c = r->runs ? tau_c / runs_d : NAN;
  r->reversed = r->runs ? rev / runs_d : NAN;
  r->follow = r->follow_err = NAN;
  r->follow_lo95 = 0.0;
  if (r->decided)
    {
      double f = (double) r->followed / (double) r->decided;
      r->follow = f;
      r->follow_err = sqrt (f * (1.0 - f) / (double) r->decided);
      return stats_binomial_lower ((unsigned) r->followed, (unsigned) r->decided,
                                   0.05, &r->follow_lo95, status);
    }
  return COUETTE_OK;
}
