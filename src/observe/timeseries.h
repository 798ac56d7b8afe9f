/* couette: time series of the whole system (Figs. 1, 2 of the paper).
 *
 * One row every observe.timeseries time units:
 *   t                 simulated time
 *   mean_y            <y> over the disks
 *   asymmetry         A = <y> / (Ly/2): -1 all at the lower wall, +1 upper
 *   dn                disks with y > 0 minus disks with y < 0
 *   e_trans, e_rot    sum m v^2 / 2 and sum I omega^2 / 2
 *   power_in          work of both walls on the gas since the previous row,
 *                     per unit time (from the engine's tally)
 *   power_dissipated  energy lost in collisions since the previous row, per
 *                     unit time
 *   mean_vx           <v_x> over the disks (in the scene's frame: v_d is
 *                     mean_vx less the mean of the two wall speeds)
 * The powers are NaN on the first row of a measurement (no interval yet).
 * Results: the means of asymmetry, power_in, power_dissipated and e_trans
 * over the rows (the finite ones), each as NAME with NAME_err, the error
 * by the blocking analysis of the rows, NAME_err_tau its correlation time
 * in rows and NAME_err_converged (blocks.h).  */
#ifndef COUETTE_OBSERVE_TIMESERIES_H
#define COUETTE_OBSERVE_TIMESERIES_H

#include <stddef.h>
#include "status.h"

typedef struct observe_timeseries observe_timeseries;

observe_timeseries *observe_timeseries_alloc (double ly, size_t expected_rows,
                              couette_status *status);
/* The rest through observe_timeseries_type (observe/type.h): sample (one
 * row), restart (the next row opens a new measurement, an ensemble
 * member: no power is computed across the gap), stream (from now on
 * append each row to /timeseries of OUT, rows held in memory first;
 * datasets there already, a resumed run's partial output, are cut to the
 * rows counted), write (datasets t, mean_y, asymmetry, dn, e_trans,
 * e_rot, power_in, power_dissipated, mean_vx of /timeseries in OUT
 * complete, written now if held in memory, and closed; the results
 * computed from them), results (scalars as attributes of RESULTS), save,
 * load, merge, free. */

#endif
