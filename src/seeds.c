/* couette: statistics over runs from independent seeds (see seeds.h). */
#include <config.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>
#include "seeds.h"

void
seeds_run_free (seeds_run *r)
{
  free (r->density);
  free (r->u_x);
  free (r->temp);
  free (r->density_err);
  free (r->u_x_err);
  free (r->temp_err);
  memset (r, 0, sizeof *r);
}

/* A = <y> / (Ly/2) from the density profile: the sign says at which wall
 * the dense band sits (+1: all disks at the upper wall). */
double
seeds_asymmetry (const double *density, size_t stripes, double ly)
{
  double mass = 0, moment = 0;
  size_t k;
  for (k = 0; k < stripes; k++)
    {
      double y = -0.5 * ly + ((double) k + 0.5) * ly / (double) stripes;
      mass += density[k];
      moment += density[k] * y;
    }
  return mass > 0 ? moment / mass / (0.5 * ly) : NAN;
}

void
seeds_summary_free (seeds_summary *e)
{
  int f;
  for (f = 0; f < 3; f++)
    {
      free (e->mean[f]);
      free (e->se[f]);
    }
  memset (e, 0, sizeof *e);
}

int
seeds_summarize (const seeds_run *runs, size_t k, double ly, seeds_summary *e,
                 couette_status *status)
{
  size_t s, i;
  int f;
  memset (e, 0, sizeof *e);
  e->stripes = runs[0].stripes;
  e->runs = k;
  for (f = 0; f < 3; f++)
    {
      e->mean[f] = calloc (e->stripes, sizeof (double));
      e->se[f] = calloc (e->stripes, sizeof (double));
      if (!e->mean[f] || !e->se[f])
        {
          seeds_summary_free (e);
          return couette_fail (status, COUETTE_ENOMEM, "seeds: no memory");
        }
    }
  for (i = 0; i < k; i++)
    {
      if (runs[i].stripes != e->stripes)
        {
          seeds_summary_free (e);
          return couette_fail (status, COUETTE_EINVAL, "seeds: runs with different stripes");
        }
      e->cpu_per_time += runs[i].cpu_per_time / (double) k;
    }
  for (f = 0; f < 3; f++)
    for (s = 0; s < e->stripes; s++)
      {
        double sum = 0, sum2 = 0, m;
        size_t used = 0;
        for (i = 0; i < k; i++)
          {
            const double *v = f == 0 ? runs[i].density : f == 1 ? runs[i].u_x : runs[i].temp;
            if (isfinite (v[s]))
              {
                sum += v[s];
                used++;
              }
          }
        if (used < 2)
          {
            e->mean[f][s] = e->se[f][s] = NAN;
            continue;
          }
        m = sum / (double) used;
        for (i = 0; i < k; i++)
          {
            const double *v = f == 0 ? runs[i].density : f == 1 ? runs[i].u_x : runs[i].temp;
            if (isfinite (v[s]))
              sum2 += (v[s] - m) * (v[s] - m);
          }
        e->mean[f][s] = m;
        e->se[f][s] = sqrt (sum2 / (double) (used - 1) / (double) used);
      }
  e->ly = ly;
  e->asym = seeds_asymmetry (e->mean[0], e->stripes, ly);
  return 0;
}

/* The error of seeds_summary A against seeds_summary B in field F: the root mean
 * square over the stripes of z = (mean_A - mean_B) / sqrt(se_A^2 +
 * se_B^2), the difference of the means in units of its combined standard
 * error.  For two ensembles of the same engine z is noise of unit
 * variance (a little more: the se are estimated from few runs), so the
 * rms is about 1.  Stripes without a finite error are skipped; *USED
 * (if given) says how many counted, and *SUM2 adds their z^2. */
double
seeds_error_in_se (const seeds_summary *a, const seeds_summary *b, int f, size_t *used_out,
             double *sum2_out)
{
  double sum = 0;
  size_t s, used = 0;
  for (s = 0; s < a->stripes && s < b->stripes; s++)
    {
      double se = hypot (a->se[f][s], b->se[f][s]);
      if (se > 0 && isfinite (se) && isfinite (a->mean[f][s]) && isfinite (b->mean[f][s]))
        {
          double z = (a->mean[f][s] - b->mean[f][s]) / se;
          sum += z * z;
          used++;
        }
    }
  if (used_out)
    *used_out += used;
  if (sum2_out)
    *sum2_out += sum;
  return used ? sqrt (sum / (double) used) : NAN;
}

