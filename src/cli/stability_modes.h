/* couette stability: the global analysis (--global). */
#ifndef COUETTE_CLI_STABILITY_MODES_H
#define COUETTE_CLI_STABILITY_MODES_H

#include <stddef.h>
#include "io/h5group.h"
#include "kinetic/global.h"
#include "kinetic/jr.h"
#include "status.h"

/* The global spectrum at KX of PAR's steady state on POINTS Chebyshev
 * points: the MODES least stable eigenvalues and the scalars printed when
 * PRINT, group /global written to OUTPUT when not NULL. */
int stability_global (const jr_params *par, double kx, size_t points,
                      size_t modes, int print, const char *output,
                      const h5_provenance *prov, couette_status *status);

/* The critical e_n of the global analysis at KX in [EN_MIN, EN_MAX]:
 * critical_e_n (NaN and found = 0 when the sign of the least stable real
 * part does not change down to scanned_to_e_n, where the scan stops early
 * if the state or its spectrum ends), the parity of the mode that becomes
 * unstable. */
int stability_global_critical (const jr_params *par, double kx,
                               size_t points, double en_min, double en_max,
                               int print, const char *output,
                               const h5_provenance *prov,
                               couette_status *status);

#endif
