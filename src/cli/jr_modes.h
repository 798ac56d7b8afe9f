/* couette jr: the modes beyond the analytic state, --steady and
 * --continue. */
#ifndef COUETTE_CLI_JR_MODES_H
#define COUETTE_CLI_JR_MODES_H

#include <stddef.h>
#include "io/h5group.h"
#include "kinetic/branch.h"
#include "kinetic/jr.h"
#include "status.h"

/* The inputs of PAR as results (sigma, width, L_over_sigma, theta, e_n,
 * area_fraction, U, e_t, mu, T_rot_over_T, wall_contact) into OUT, which
 * has room for JR_INPUT_SCALARS: their number. */
#define JR_INPUT_SCALARS 11
size_t jr_input_scalars (const jr_params *par, h5_scalar *out);

/* The steady state of PAR on POINTS Chebyshev points: its scalars printed
 * as `name = value` lines when PRINT, group /steady written to OUTPUT when
 * not NULL. */
int jr_steady (const jr_params *par, size_t points, int print,
               const char *output, const h5_provenance *prov,
               couette_status *status);

/* The steady branches of PAR under the options O on POINTS Chebyshev
 * points: a row per point as it is found when TABLE, the bifurcations,
 * folds and ends as `name = value` lines when PRINT, /continuation written
 * to OUTPUT when not NULL. */
int jr_continue (const jr_params *par, const branch_options *o,
                 size_t points, int print, int table, const char *output,
                 const h5_provenance *prov, couette_status *status);

/* The row's pressure, shear viscosity and stress, stress ratio,
 * dissipation and viscous heating over dissipation in a uniform shear
 * flow at area fraction NU, temperature T and shear rate SHEAR, printed
 * as `name = value` lines with the inputs. */
int jr_local (const jr_params *par, double nu, double T, double shear,
              couette_status *status);

#endif
