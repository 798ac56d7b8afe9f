/* couette jr --steady: the steady state of the discretised channel
 * equations (kinetic/steady.h), printed and written to /steady. */
#include <config.h>
#include "cli/jr_modes.h"
#include "cli/commands.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include "io/h5group.h"
#include "kinetic/rough.h"
#include "kinetic/steady.h"

#define STEADY_SCALARS 32

size_t
jr_input_scalars (const jr_params *par, h5_scalar *out)
{
  size_t n = 0;
  out[n++] = h5_number ("sigma", par->sigma);
  out[n++] = h5_number ("width", par->width);
  out[n++] = h5_number ("L_over_sigma", par->width / par->sigma);
  out[n++] = h5_number ("theta", par->theta);
  out[n++] = h5_number ("e_n", par->e_n);
  out[n++] = h5_number ("area_fraction", par->area_fraction);
  out[n++] = h5_number ("U", par->wall_u);
  out[n++] = h5_number ("e_t", par->e_t);
  out[n++] = h5_number ("mu", par->mu);
  /* what the rough row assumes of the spins: T_rot / T of the rule */
  rough_averages r;
  out[n++] = h5_number ("T_rot_over_T", rough_average (par->e_n, par->e_t, par->mu,
                                                       par->q, &r) ? NAN : r.ratio);
  out[n++] = h5_text ("wall_contact", wall_contact_name (par->contact));
  return n;
}

static size_t
steady_scalars (steady_workspace *w, const steady_problem *p,
                const jr_params *par, const steady_state *s, h5_scalar *out,
                couette_status *status)
{
  const cheb_grid *g = steady_grid (w);
  jr_fields centre;
  double mean = 0;
  size_t n = 0, j;
  if (steady_fields_at (w, p, s, 0.0, &centre, status))
    return 0;
  for (j = 0; j < s->n; j++)
    mean += g->weights[j] * s->nu[j] / p->width;
#define PUT(nm, v) (out[n++] = h5_number ((nm), (v)))
  out[n++] = h5_text ("constitutive", p->model.law->name);
  PUT ("S_over_N", s->shear_stress / s->normal_stress);
  PUT ("slip", p->wall_u - s->u[0]);
  PUT ("T_center", centre.T);
  PUT ("T_wall", s->T[0]);
  PUT ("nu_center", centre.nu);
  PUT ("nu_wall", s->nu[0]);
  PUT ("shear_rate_center", centre.du);
  PUT ("normal_stress", s->normal_stress);
  PUT ("shear_stress", s->shear_stress);
  PUT ("mean_nu", mean);
  PUT ("asymmetry", s->asymmetry);
  PUT ("residual_max", s->residual_max);
  PUT ("rcond", s->rcond);
  PUT ("points", (double) s->n);
  PUT ("iterations", s->iterations);
#undef PUT
  return n + jr_input_scalars (par, out + n);
}

int
jr_steady (const jr_params *par, size_t points, int print,
           const char *output, const h5_provenance *prov,
           couette_status *status)
{
  steady_problem p;
  steady_workspace *w = steady_alloc (points, status);
  steady_state *s = steady_state_alloc (points, status);
  h5_scalar scalars[STEADY_SCALARS];
  double *rho = NULL, *du = NULL;
  size_t n = 0, j;
  int rc;

  if (!w || !s)
    {
      rc = status->code;
      goto done;
    }
  steady_problem_from_jr (par, par->law ? par->law : &constitutive_dense, &p);
  if ((rc = steady_find (w, &p, s, status)))
    goto done;
  if (!(n = steady_scalars (w, &p, par, s, scalars, status)))
    {
      rc = status->code;
      goto done;
    }
  if (print)
    cli_print_scalars (scalars, n);
  if (output)
    {
      const cheb_grid *g = steady_grid (w);
      h5_column cols[6] = {
        { "y", s->y, points, 1 }, { "nu", s->nu, points, 1 },
        { "rho", NULL, points, 1 }, { "T", s->T, points, 1 },
        { "u", s->u, points, 1 }, { "shear_rate", NULL, points, 1 }
      };
      rho = malloc (points * sizeof *rho);
      du = calloc (points, sizeof *du);
      if (!rho || !du)
        {
          rc = couette_fail (status, COUETTE_ENOMEM, "jr: out of memory");
          goto done;
        }
      for (j = 0; j < points; j++)
        {
          size_t i;
          rho[j] = s->nu[j] / hydro_nu_per_rho (&p.model);
          for (i = 0; i < points; i++)
            du[j] += g->d1[j * points + i] * s->u[i];
        }
      cols[2].data = rho;
      cols[5].data = du;
      rc = h5_write_group_file (output, prov, "/steady", cols, 6, scalars, n,
                                status);
    }
done:
  free (rho);
  free (du);
  steady_state_free (s);
  steady_free (w);
  return rc;
}
