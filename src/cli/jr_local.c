/* couette jr --local: what a constitutive row says of a uniform shear flow
 * at one area fraction, temperature and shear rate -- the bulk of a
 * simulation measured against the relations alone, walls left out. */
#include <config.h>
#include "cli/jr_modes.h"
#include "cli/commands.h"

#include <complex.h>
#include "kinetic/stability.h"

int
jr_local (const jr_params *par, double nu, double T, double shear,
          couette_status *status)
{
  if (!(nu > 0 && nu < JR_CLOSE_PACKING && T > 0 && shear >= 0))
    return couette_fail (status, COUETTE_EINVAL,
                         "--local = %g,%g,%g: allowed 0 < nu < %g, T > 0, shear >= 0",
                         nu, T, shear, JR_CLOSE_PACKING);
  hydro_model m;
  constitutive_coeffs c;
  stability_model (par, &m);
  hydro_coeffs (&m, nu / hydro_nu_per_rho (&m), T, &c);
  double p = creal (c.pressure.v), eta = creal (c.shear_viscosity.v);
  h5_scalar out[7 + JR_INPUT_SCALARS];
  size_t n = 0;
  out[n++] = h5_text ("constitutive", m.law->name);
  out[n++] = h5_number ("pressure", p);
  out[n++] = h5_number ("shear_viscosity", eta);
  out[n++] = h5_number ("shear_stress", eta * shear);
  out[n++] = h5_number ("S_over_N", eta * shear / p);
  out[n++] = h5_number ("dissipation", creal (c.dissipation.v));
  out[n++] = h5_number ("heating_over_dissipation",
                        eta * shear * shear / creal (c.dissipation.v));
  n += jr_input_scalars (par, out + n);
  cli_print_scalars (out, n);
  return 0;
}
