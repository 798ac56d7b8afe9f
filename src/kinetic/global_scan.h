/* couette: the global analysis along a parameter: the least stable mode
 * of the symmetric steady state at one e_n, and the critical e_n where its
 * real part changes sign (the symmetric state becomes unstable at that
 * k_x, in the convention of global.h: Re lambda < 0 unstable). */
#ifndef COUETTE_KINETIC_GLOBAL_SCAN_H
#define COUETTE_KINETIC_GLOBAL_SCAN_H

#include <complex.h>
#include <stddef.h>
#include "kinetic/global.h"
#include "kinetic/steady.h"
#include "status.h"

/* e_n scanned from the top of the range in this many even steps of
 * log(1 - e_n) before the sign change is bisected: the least stable real
 * part can cross zero more than once (a real mode and a complex pair), and
 * the first crossing from the top is wanted */
#define GLOBAL_SCAN_STEPS 48

/* The least stable mode at KX of P's symmetric steady state (steady_find)
 * on POINTS points; COUETTE_ENUMERIC when it is not resolved there (no
 * mode converged, or an unconverged one is less stable). */
int global_least_stable (const steady_problem *p, size_t points, double kx,
                         global_mode *mode, couette_status *status);

/* The largest e_n in [E_LO, E_HI] at which the least stable real part at
 * KX changes sign, to 1e-8 in log(1 - e_n) (less where the states next to
 * a steady bifurcation, whose Jacobian is singular, cannot be solved on
 * the check grid); *FOUND = 0 (and return 0) when it keeps one sign over
 * the scan.  The scan stops early, without a crossing, where the steady
 * state or its spectrum cannot be had (the symmetric branch ends, or no
 * mode converges between the grids): *E_SCANNED is the lowest e_n whose
 * spectrum was found (E_LO when the scan was complete).  *MODE is the least stable mode
 * at the first scan point past the crossing (its parity and imaginary part
 * tell the instability's kind: odd and real, a steady band at one wall). */
int global_critical_en (const steady_problem *p, size_t points, double kx,
                        double e_lo, double e_hi, double *e_c, int *found,
                        double *e_scanned, global_mode *mode,
                        couette_status *status);

#endif
