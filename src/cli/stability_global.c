/* couette stability --global: the spectrum of the whole channel
 * (kinetic/global.h), printed and written to /global. */
#include <config.h>
#include "cli/stability_modes.h"
#include "cli/commands.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include "io/h5group.h"
#include "kinetic/global.h"
#include "kinetic/global_scan.h"

/* eigenfunctions written: the least stable few */
#define GLOBAL_FUNCTIONS 4

/* the spectrum, the eigenfunctions and the base state as datasets */
static int
write_global (const char *output, const h5_provenance *prov,
              const steady_state *s, const global_spectrum *sp,
              const h5_scalar *scalars, size_t ns, couette_status *status)
{
  static const char *fn_names[8] = { "drho_re", "drho_im", "dux_re",
                                     "dux_im", "duy_re", "duy_im", "dT_re",
                                     "dT_im" };
  size_t n = s->n, m = sp->count, nf = sp->functions, i, k, f;
  double *buf = malloc ((4 * (m ? m : 1) + 8 * (nf ? nf : 1) * n)
                        * sizeof *buf);
  h5_column cols[16];
  size_t nc = 0;
  int rc;
  if (!buf)
    return couette_fail (status, COUETTE_ENOMEM, "stability: out of memory");
  for (i = 0; i < m; i++)
    {
      buf[i] = creal (sp->modes[i].eigenvalue);
      buf[m + i] = cimag (sp->modes[i].eigenvalue);
      buf[2 * m + i] = sp->modes[i].parity;
      buf[3 * m + i] = sp->modes[i].convergence;
    }
  for (k = 0; k < nf; k++)
    for (f = 0; f < 4; f++)
      for (i = 0; i < n; i++)
        {
          double complex v = sp->eigenfunction[k * 4 * n + f * n + i];
          buf[4 * m + (2 * f) * nf * n + k * n + i] = creal (v);
          buf[4 * m + (2 * f + 1) * nf * n + k * n + i] = cimag (v);
        }
#define COL(nm, d, r, c) (cols[nc].name = (nm), cols[nc].data = (d), \
                          cols[nc].rows = (r), cols[nc].cols = (c), nc++)
  COL ("re", buf, m, 1);
  COL ("im", buf + m, m, 1);
  COL ("parity", buf + 2 * m, m, 1);
  COL ("convergence", buf + 3 * m, m, 1);
  COL ("y", s->y, n, 1);
  COL ("nu", s->nu, n, 1);
  COL ("u", s->u, n, 1);
  COL ("T", s->T, n, 1);
  if (nf)
    for (f = 0; f < 8; f++)
      COL (fn_names[f], buf + 4 * m + f * nf * n, nf, n);
#undef COL
  rc = h5_write_group_file (output, prov, "/global", cols, nc, scalars, ns,
                            status);
  free (buf);
  return rc;
}

int
stability_global (const jr_params *par, double kx, size_t points,
                  size_t modes, int print, const char *output,
                  const h5_provenance *prov, couette_status *status)
{
  steady_problem p;
  steady_workspace *sw = steady_alloc (points, status);
  steady_state *s = steady_state_alloc (points, status);
  global_workspace *gw = global_alloc (points, status);
  global_spectrum sp = { 0 };
  h5_scalar sc[24];
  size_t ns = 0, i;
  int rc;

  if (!sw || !s || !gw)
    {
      rc = status->code;
      goto done;
    }
  steady_problem_from_jr (par, par->law ? par->law : &constitutive_dense, &p);
  if ((rc = steady_find (sw, &p, s, status))
      || (rc = global_solve (gw, &p, s, kx, GLOBAL_FUNCTIONS, &sp, status)))
    goto done;
  if (sp.count == 0)
    {
      rc = couette_fail (status, COUETTE_ENUMERIC,
                         "stability: no eigenvalue converged between %zu and "
                         "%zu points: raise --points", points,
                         points + points / 2);
      goto done;
    }
#define PUT(nm, v) (sc[ns++] = h5_number ((nm), (v)))
  sc[ns++] = h5_text ("constitutive", p.model.law->name);
  sc[ns++] = h5_text ("parity", global_parity_name (sp.modes[0].parity));
  PUT ("least_stable_re", creal (sp.modes[0].eigenvalue));
  PUT ("least_stable_im", cimag (sp.modes[0].eigenvalue));
  PUT ("convergence", sp.modes[0].convergence);
  PUT ("kx", kx);
  PUT ("k_system", 2 * M_PI / par->width);
  PUT ("e_n", par->e_n);
  PUT ("L", par->width);
  PUT ("points", (double) points);
  PUT ("modes", (double) sp.count);
  PUT ("discarded_infinite", (double) sp.infinite);
  PUT ("discarded_spurious", (double) sp.spurious);
  PUT ("discarded_neutral", (double) sp.neutral);
  PUT ("discarded_less_stable", (double) sp.spurious_less_stable);
  PUT ("rate_scale", sp.rate_scale);
  PUT ("steady_residual_max", s->residual_max);
  PUT ("steady_rcond", s->rcond);
#undef PUT
  if (sp.spurious_less_stable)
    fprintf (stderr, "couette stability: warning: %zu modes that do not "
             "converge between %zu and %zu points are less stable than the "
             "first converged one: the least stable mode is not resolved; "
             "raise --points\n", sp.spurious_less_stable, points,
             points + points / 2);
  if (print)
    {
      for (i = 0; i < sp.count && i < modes; i++)
        printf ("eigenvalue = %.17g %.17g\n", creal (sp.modes[i].eigenvalue),
                cimag (sp.modes[i].eigenvalue));
      cli_print_scalars (sc, ns);
    }
  if (output)
    rc = write_global (output, prov, s, &sp, sc, ns, status);
done:
  global_spectrum_free (&sp);
  global_free (gw);
  steady_state_free (s);
  steady_free (sw);
  return rc;
}

int
stability_global_critical (const jr_params *par, double kx, size_t points,
                           double en_min, double en_max, int print,
                           const char *output, const h5_provenance *prov,
                           couette_status *status)
{
  steady_problem p;
  global_mode mode;
  double ec = NAN, scanned = NAN;
  int found = 0, rc;
  h5_scalar sc[12];
  size_t ns = 0;

  steady_problem_from_jr (par, par->law ? par->law : &constitutive_dense, &p);
  if ((rc = global_critical_en (&p, points, kx, en_min, en_max, &ec, &found,
                                &scanned, &mode, status)))
    return rc;
#define PUT(nm, v) (sc[ns++] = h5_number ((nm), (v)))
  sc[ns++] = h5_text ("constitutive", p.model.law->name);
  sc[ns++] = h5_text ("parity", global_parity_name (mode.parity));
  PUT ("critical_e_n", found ? ec : NAN);
  PUT ("found", found);
  PUT ("scanned_to_e_n", scanned);
  PUT ("kx", kx);
  PUT ("L", par->width);
  PUT ("points", (double) points);
  PUT ("least_stable_im", cimag (mode.eigenvalue));
#undef PUT
  if (print)
    {
      cli_print_scalars (sc, ns);
    }
  if (output)
    rc = h5_write_group_file (output, prov, "/global", NULL, 0, sc, ns,
                              status);
  return rc;
}
