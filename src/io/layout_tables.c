/* couette io: the layout tables, one per writer (see layout.h): its
 * datasets, then its scalar results (0-D datasets).  Units: L length,
 * M mass, T time (the scene's units); temperatures are energies; "s" for
 * CPU seconds; "mixed" for the engines' packed bookkeeping. */
#include <config.h>
#include "io/layout.h"

#define ROWS(t) t, sizeof t / sizeof *t
#define NO_ROWS NULL, 0
#define E "M L^2 T^-2"
#define POWER "M L^2 T^-3"
#define NO_SCALE { NULL, NULL }

static const h5_layout_row profiles[] = {
  { "y", "L", "stripe centre (stripe 0 at the lower wall)", { NULL, NULL } },
  { "density", "L^-2", "number density of the stripe", { "y", NULL } },
  { "area_fraction", "1", "density times pi r^2", { "y", NULL } },
  { "u_x", "L T^-1", "mean v_x of the disks in the stripe", { "y", NULL } },
  { "T_x", E, "m <(v_x - u_x)^2> in the stripe", { "y", NULL } },
  { "T_y", E, "m <(v_y - u_y)^2> in the stripe", { "y", NULL } },
  { "T_rot", E, "I <(omega - <omega>)^2> in the stripe (rough disks)", { "y", NULL } },
};

static const h5_layout_row timeseries[] = {
  { "t", "T", "time of the row", { NULL, NULL } },
  { "mean_y", "L", "<y> over the disks", { "t", NULL } },
  { "asymmetry", "1", "<y> / (Ly/2): -1 all at the lower wall, +1 upper", { "t", NULL } },
  { "dn", "1", "disks with y > 0 minus disks with y < 0", { "t", NULL } },
  { "e_trans", E, "sum of m v^2 / 2", { "t", NULL } },
  { "e_rot", E, "sum of I omega^2 / 2", { "t", NULL } },
  { "power_in", "M L^2 T^-3", "work of both walls since the previous row, per unit time",
    { "t", NULL } },
  { "power_dissipated", "M L^2 T^-3",
    "energy lost in collisions since the previous row, per unit time", { "t", NULL } },
  { "mean_vx", "L T^-1", "<v_x> over the disks", { "t", NULL } },
};

static const h5_layout_row snapshots[] = {
  { "t", "T", "time of each snapshot", { NULL, NULL } },
  { "x", "L", "x of each disk, in [0, Lx); a row per snapshot", { "t", NULL } },
  { "y", "L", "y of each disk", { "t", NULL } },
  { "vx", "L T^-1", "v_x of each disk", { "t", NULL } },
  { "vy", "L T^-1", "v_y of each disk", { "t", NULL } },
  { "omega", "T^-1", "spin of each disk, counter-clockwise positive (rough disks)",
    { "t", NULL } },
};

static const h5_layout_row pressure[] = {
  { "tensor", "M T^-2", "pressure tensor P_ab (row a, column b; x first)", { NULL, NULL } },
  { "kinetic", "M T^-2", "kinetic part of P_ab", { NULL, NULL } },
  { "collisional", "M T^-2", "collisional (virial) part of P_ab", { NULL, NULL } },
};

static const h5_layout_row stress[] = {
  { "y", "L", "stripe centre (stripe 0 at the lower wall)", { NULL, NULL } },
  { "P_xy", "M T^-2", "shear stress across the stripe: kinetic plus collisional",
    { "y", NULL } },
  { "P_yy", "M T^-2", "normal stress across the stripe: kinetic plus collisional",
    { "y", NULL } },
  { "P_xy_kin", "M T^-2", "kinetic part of P_xy (about the stripe's mean velocity)",
    { "y", NULL } },
  { "P_yy_kin", "M T^-2", "kinetic part of P_yy", { "y", NULL } },
  { "P_xy_coll", "M T^-2",
    "collisional part of P_xy: impulses across the stripe (method of planes)",
    { "y", NULL } },
  { "P_yy_coll", "M T^-2", "collisional part of P_yy", { "y", NULL } },
  { "wall_P_xy", "M T^-2", "shear stress of each wall on the gas (0 lower, 1 upper)",
    { NULL, NULL } },
  { "wall_P_yy", "M T^-2", "normal stress of each wall on the gas", { NULL, NULL } },
};

static const h5_layout_row walls[] = {
  { "collisions", "1", "disk-wall-disk collisions, per wall (0 lower, 1 upper)",
    { NULL, NULL } },
  { "sequences", "1", "hits of two different disks of one wall in a row, per wall",
    { NULL, NULL } },
  { "backstop", "1", "collisions with the flat backstop, per wall", { NULL, NULL } },
  { "work", E, "work of each wall on the gas", { NULL, NULL } },
  { "impulse", "M L T^-1", "impulse on each wall (row: wall; column: x, y)",
    { NULL, NULL } },
};

static const h5_layout_row transport[] = {
  { "t", "T", "lag", { NULL, NULL } },
  { "pairs", "1", "(disk, origin) pairs behind each lag", { "t", NULL } },
  { "mean_dx", "L", "<x(t) - x(0)>", { "t", NULL } },
  { "msd_x", "L^2", "<(x(t) - x(0) - <v_x> t)^2>", { "t", NULL } },
  { "msd_y", "L^2", "<(y(t) - y(0))^2>", { "t", NULL } },
  { "vacf_x", "L^2 T^-2", "<(v_x(t) - <v_x>)(v_x(0) - <v_x>)>", { "t", NULL } },
  { "vacf_y", "L^2 T^-2", "<v_y(t) v_y(0)>", { "t", NULL } },
  { "stripe_y", "L", "centre of each transport stripe", { NULL, NULL } },
  { "stripe_pairs", "1", "(disk, origin) pairs per stripe and lag", { "stripe_y", "t" } },
  { "vacf_x_stripe", "L^2 T^-2", "VACF of v_x per stripe of the origin",
    { "stripe_y", "t" } },
  { "vacf_y_stripe", "L^2 T^-2", "VACF of v_y per stripe of the origin",
    { "stripe_y", "t" } },
};

static const h5_layout_row state[] = {
  { "x", "L", "x of each disk, in [0, Lx)", { NULL, NULL } },
  { "y", "L", "y of each disk", { NULL, NULL } },
  { "vx", "L T^-1", "v_x of each disk", { NULL, NULL } },
  { "vy", "L T^-1", "v_y of each disk", { NULL, NULL } },
  { "omega", "T^-1", "spin of each disk (rough disks)", { NULL, NULL } },
  { "image_x", "1", "periodic images crossed in x (unwrapped x = x + image_x Lx)",
    { NULL, NULL } },
  { "image_y", "1", "periodic images crossed in y (fully periodic box)", { NULL, NULL } },
  { "last_collision", "T", "time of each disk's last collision (edmd)", { NULL, NULL } },
  { "last_wall_disk", "1", "wall disk each disk hit last, -1 none (edmd)", { NULL, NULL } },
  { "short_intervals", "1", "collisions in a row closer than collapse_dt (edmd)",
    { NULL, NULL } },
  { "wall_phase", "L", "x offset of each wall's disks", { NULL, NULL } },
  { "tally", "mixed", "the engine's collision totals (counts, energies, impulses), "
    "packed as src/tally.h lays them out",
    { NULL, NULL } },
  { "list_x", "L", "x at the step (dem; x is the folded copy)", { NULL, NULL } },
  { "list_y", "L", "y at the step (dem)", { NULL, NULL } },
  { "list_image_x", "1", "periodic images crossed in x at the step (dem)", { NULL, NULL } },
  { "list_image_y", "1", "periodic images crossed in y at the step (dem)", { NULL, NULL } },
  { "ax", "L T^-2", "acceleration in x (dem)", { NULL, NULL } },
  { "ay", "L T^-2", "acceleration in y (dem)", { NULL, NULL } },
  { "alpha", "T^-2", "angular acceleration (dem, rough disks)", { NULL, NULL } },
  { "x_ref", "L", "x at the last neighbour-list build (dem)", { NULL, NULL } },
  { "y_ref", "L", "y at the last neighbour-list build (dem)", { NULL, NULL } },
  { "slot_disk", "1", "wall disk in each contact slot of each disk, or none (dem)",
    { NULL, NULL } },
  { "slot_xi", "L", "tangential spring of each wall contact (dem)", { NULL, NULL } },
  { "back_touch", "1", "backstop contact of each disk (dem)", { NULL, NULL } },
  { "back_xi", "L", "tangential spring of each backstop contact (dem)", { NULL, NULL } },
  { "last_wall", "1", "wall disk of each disk's last collision, or none (dem)",
    { NULL, NULL } },
  { "pairs", "mixed", "contacts, a row each: the two disks and the contact's "
    "spring state, as src/dem/engine.c saves them (dem)", { NULL, NULL } },
  { "near_wall", "1", "disks within reach of a wall line (dem)", { NULL, NULL } },
};

static const h5_layout_row ensemble[] = {
  { "y", "L", "stripe centre", { NULL, NULL } },
  { "T", E, "granular temperature profile of the ensemble", { "y", NULL } },
};

static const h5_layout_row fits[] = {
  { "t", "T", "lag", { NULL, NULL } },
  { "msd_model", "L^2", "the fitted MSD, 2 D t^b", { "t", NULL } },
  { "vacf_model", "L^2 T^-2", "the fitted VACF, A exp(-t/tau)", { "t", NULL } },
};

static const h5_layout_row jr[] = {
  { "y", "L", "position across the channel, 0 on the centre line", { NULL, NULL } },
  { "nu", "1", "area fraction", { "y", NULL } },
  { "rho", "M L^-2", "mass density", { "y", NULL } },
  { "T", E, "granular temperature", { "y", NULL } },
  { "w", "L T^-1", "square root of the temperature", { "y", NULL } },
  { "u", "L T^-1", "flow velocity u_x", { "y", NULL } },
  { "shear_rate", "T^-1", "du/dy", { "y", NULL } },
};

static const h5_layout_row stability[] = {
  { "param", "L^-1 or rad", "the scanned variable: |k|, k_y or the angle alpha",
    { NULL, NULL } },
  { "param_L_over_pi", "1", "the scanned variable in units of pi/L (angle / pi)",
    { NULL, NULL } },
  { "kx", "L^-1", "wave number along the flow", { "param", NULL } },
  { "ky", "L^-1", "wave number across the flow", { "param", NULL } },
  { "re", "T^-1", "real parts of the 4 eigenvalues", { "param", NULL } },
  { "im", "T^-1", "imaginary parts of the 4 eigenvalues", { "param", NULL } },
  { "least_stable", "T^-1", "largest real part", { "param", NULL } },
  { "e_n", "1", "normal restitution (edge scan)", { NULL, NULL } },
  { "upper_zero", "L^-1", "upper end of the unstable band (edge scan)", { "e_n", NULL } },
  { "upper_zero_L_over_pi", "1", "upper_zero in units of pi/L", { "e_n", NULL } },
};

static const h5_layout_row global[] = {
  { "re", "T^-1", "real part of each mode's eigenvalue, least stable first",
    { NULL, NULL } },
  { "im", "T^-1", "imaginary part of each mode's eigenvalue", { NULL, NULL } },
  { "parity", "1", "-1 odd, 1 even, 0 mixed", { NULL, NULL } },
  { "convergence", "1", "change of the eigenvalue with the Chebyshev points", { NULL, NULL } },
  { "y", "L", "Chebyshev points across the channel", { NULL, NULL } },
  { "nu", "1", "steady area fraction", { "y", NULL } },
  { "u", "L T^-1", "steady flow velocity", { "y", NULL } },
  { "T", E, "steady temperature", { "y", NULL } },
  { "drho_re", "1", "density eigenfunction, real part (largest |drho| = 1)", { NULL, "y" } },
  { "drho_im", "1", "density eigenfunction, imaginary part", { NULL, "y" } },
  { "dux_re", "1", "u_x eigenfunction, real part, in the scaling of drho", { NULL, "y" } },
  { "dux_im", "1", "u_x eigenfunction, imaginary part", { NULL, "y" } },
  { "duy_re", "1", "u_y eigenfunction, real part", { NULL, "y" } },
  { "duy_im", "1", "u_y eigenfunction, imaginary part", { NULL, "y" } },
  { "dT_re", "1", "temperature eigenfunction, real part", { NULL, "y" } },
  { "dT_im", "1", "temperature eigenfunction, imaginary part", { NULL, "y" } },
};

static const h5_layout_row steady[] = {
  { "y", "L", "Chebyshev points across the channel", { NULL, NULL } },
  { "nu", "1", "area fraction", { "y", NULL } },
  { "rho", "M L^-2", "mass density", { "y", NULL } },
  { "T", E, "granular temperature", { "y", NULL } },
  { "u", "L T^-1", "flow velocity u_x", { "y", NULL } },
  { "shear_rate", "T^-1", "du/dy", { "y", NULL } },
};

static const h5_layout_row continuation[] = {
  { "parameter", "1", "the continued parameter (e_n or the mean area fraction)",
    { NULL, NULL } },
  { "e_n", "1", "normal restitution", { "parameter", NULL } },
  { "branch", "1", "branch number", { "parameter", NULL } },
  { "kind", "1", "0 regular, 1 bifurcation, 2 fold, 3 end, 4 unresolved",
    { "parameter", NULL } },
  { "asymmetry", "1", "<y>/(L/2) weighted by nu", { "parameter", NULL } },
  { "least_re", "T^-1", "real part of the least stable eigenvalue", { "parameter", NULL } },
  { "least_im", "T^-1", "its imaginary part", { "parameter", NULL } },
  { "parity", "1", "its parity: -1 odd, 1 even, 0 mixed", { "parameter", NULL } },
  { "normal_stress", "M T^-2", "normal stress", { "parameter", NULL } },
  { "T_center", E, "temperature on the centre line", { "parameter", NULL } },
  { "nu_max", "1", "largest area fraction", { "parameter", NULL } },
};


/* ---- scalar results ---- */

static const h5_layout_row run_scalars[] = {
  { "t_end", "T", "time at the end of the run", NO_SCALE },
  { "measured_time", "T", "length of the measurement (after run.relax)", NO_SCALE },
  { "events", "1", "events the engine handled in the measurement (edmd; dem: steps)",
    NO_SCALE },
  { "collisions", "1", "disk-disk collisions in the measurement", NO_SCALE },
  { "wall_collisions_lower", "1", "disk-wall-disk collisions at the lower wall",
    NO_SCALE },
  { "wall_collisions_upper", "1", "disk-wall-disk collisions at the upper wall",
    NO_SCALE },
  { "backstop_collisions", "1", "collisions with the flat backstops behind the wall disks",
    NO_SCALE },
  { "overlaps_fixed", "1", "approaching overlapping pairs made to collide at once",
    NO_SCALE },
  { "tc_elastic", "1", "collisions the TC model made elastic", NO_SCALE },
  { "cpu_s", "s", "CPU seconds of the measurement", NO_SCALE },
  { "collisions_per_s", "s^-1", "collisions per CPU second", NO_SCALE },
  { "dissipated", E, "energy lost in collisions during the measurement", NO_SCALE },
  { "wall_work", E, "work of both walls on the gas during the measurement", NO_SCALE },
  { "power_in", POWER, "wall_work / measured_time (without a time series)", NO_SCALE },
  { "power_dissipated", POWER, "dissipated / measured_time (without a time series)",
    NO_SCALE },
  { "collapsed", "1", "1 if inelastic collapse stopped the run, else 0", NO_SCALE },
  { "collapse_time", "T", "time of the collapse (collapsed runs)", NO_SCALE },
  { "ensemble_members", "1", "members of the ensemble (run.ensemble)", NO_SCALE },
  { "ensemble_jobs", "1", "processes or parts that ran the members", NO_SCALE },
  { "ensemble_cpu_s", "s", "CPU seconds of all members and the base run", NO_SCALE },
  { "ensemble_collisions", "1", "collisions of all members and the base run", NO_SCALE },
  { "ensemble_measured_time", "T", "measured time summed over the members", NO_SCALE },
  { "ensemble_relax", "T", "relaxation of each member from the base state", NO_SCALE },
  { "ensemble_profile_time", "T", "length of the base run's T(y) measurement", NO_SCALE },
};

static const h5_layout_row results_scalars[] = {
  { "samples", "1", "samples the observers took", NO_SCALE },
  { "granular_temperature", E, "mean of (T_x + T_y)/2 over the stripes, about the "
    "local flow", NO_SCALE },
  { "pressure", "M T^-2", "(P_xx + P_yy)/2", NO_SCALE },
  { "P_xx", "M T^-2", "xx component of the pressure tensor", NO_SCALE },
  { "P_xy", "M T^-2", "xy component of the pressure tensor", NO_SCALE },
  { "P_yy", "M T^-2", "yy component of the pressure tensor", NO_SCALE },
  { "temperature", E, "<sum m |v - V|^2> / (2N), V the mean velocity (includes the "
    "shear flow)", NO_SCALE },
  { "collision_rate", "T^-1", "2 N_coll / (N t): collisions per disk per unit time",
    NO_SCALE },
  { "Z", "1", "compressibility p A / (N T) (fully periodic box)", NO_SCALE },
  { "asymmetry", "1", "time average of <y> / (Ly/2)", NO_SCALE },
  { "power_in", POWER, "time average of the walls' power", NO_SCALE },
  { "power_dissipated", POWER, "time average of the power lost in collisions", NO_SCALE },
  { "e_trans", E, "time average of the translational kinetic energy", NO_SCALE },
};

static const h5_layout_row profiles_scalars[] = {
  { "stripe_width", "L", "width of the stripes", NO_SCALE },
  { "blocks", "1", "blocks of the error analysis of the profiles", NO_SCALE },
};

static const h5_layout_row pressure_scalars[] = {
  { "area", "L^2", "area the pressure refers to", NO_SCALE },
};

static const h5_layout_row stress_scalars[] = {
  { "stripe_width", "L", "width of the stripes", NO_SCALE },
};

static const h5_layout_row walls_scalars[] = {
  { "time", "T", "length of the measurement the totals cover", NO_SCALE },
};

static const h5_layout_row transport_scalars[] = {
  { "members", "1", "ensemble members averaged", NO_SCALE },
  { "v_drift", "L T^-1", "<v_x>: slope of a straight-line fit of mean_dx against t",
    NO_SCALE },
  { "v_drift_err", "L T^-1", "standard error of that slope", NO_SCALE },
};

static const h5_layout_row fits_scalars[] = {
  { "D_msd", "L^2 T^-1", "D of the fit r^2 = 2 D t^b (units L^2 T^-b unless diffusive)",
    NO_SCALE },
  { "D_msd_err", "L^2 T^-1", "fit error of D_msd", NO_SCALE },
  { "b", "1", "exponent of the MSD fit", NO_SCALE },
  { "b_err", "1", "fit error of b", NO_SCALE },
  { "diffusive", "1", "1 if |b - 1| <= 0.02 and D was refitted with b = 1, else 0",
    NO_SCALE },
  { "D_slope", "L^2 T^-1", "half the slope of a straight line a + 2 D t over the MSD "
    "window", NO_SCALE },
  { "D_slope_err", "L^2 T^-1", "fit error of D_slope", NO_SCALE },
  { "msd_weighted", "1", "1 if the MSD points were weighted by 1/err^2", NO_SCALE },
  { "msd_fit_from", "T", "start of the MSD fit window", NO_SCALE },
  { "msd_fit_to", "T", "end of the MSD fit window", NO_SCALE },
  { "msd_fit_points", "1", "lags in the MSD fit window", NO_SCALE },
  { "A", "L^2 T^-2", "amplitude of the VACF fit A exp(-t/tau)", NO_SCALE },
  { "A_err", "L^2 T^-2", "fit error of A", NO_SCALE },
  { "tau", "T", "decay time of the VACF fit", NO_SCALE },
  { "tau_err", "T", "fit error of tau", NO_SCALE },
  { "D_vacf", "L^2 T^-1", "A tau: D from the VACF", NO_SCALE },
  { "D_vacf_err", "L^2 T^-1", "error of D_vacf, with the A-tau covariance", NO_SCALE },
  { "vacf_weighted", "1", "1 if the VACF points were weighted by 1/err^2", NO_SCALE },
  { "vacf_fit_from", "T", "start of the VACF fit window", NO_SCALE },
  { "vacf_fit_to", "T", "end of the VACF fit window", NO_SCALE },
  { "vacf_fit_points", "1", "lags in the VACF fit window", NO_SCALE },
};

/* the inputs that jr and jr --steady repeat (jr_input_scalars) */
#define JR_INPUT_ROWS \
  { "sigma", "L", "disk diameter", NO_SCALE }, \
  { "width", "L", "channel width L between the wall lines", NO_SCALE }, \
  { "L_over_sigma", "1", "width / sigma", NO_SCALE }, \
  { "theta", "rad", "wall bumpiness angle, sin theta = d / (2 sigma)", NO_SCALE }, \
  { "e_n", "1", "normal restitution", NO_SCALE }, \
  { "area_fraction", "1", "mean area fraction asked for", NO_SCALE }, \
  { "U", "L T^-1", "wall speed", NO_SCALE }, \
  { "e_t", "1", "tangential restitution", NO_SCALE }, \
  { "mu", "1", "Coulomb friction coefficient", NO_SCALE }, \
  { "T_rot_over_T", "1", "T_rot / T that the rough row assumes", NO_SCALE }

#define JR_STATE_ROWS \
  { "S_over_N", "1", "shear stress over normal stress", NO_SCALE }, \
  { "slip", "L T^-1", "wall speed minus the gas's speed at the wall", NO_SCALE }, \
  { "T_center", E, "temperature on the centre line", NO_SCALE }, \
  { "T_wall", E, "temperature at the wall", NO_SCALE }, \
  { "nu_center", "1", "area fraction on the centre line", NO_SCALE }, \
  { "nu_wall", "1", "area fraction at the wall", NO_SCALE }, \
  { "shear_rate_center", "T^-1", "du/dy on the centre line", NO_SCALE }, \
  { "normal_stress", "M T^-2", "normal stress N", NO_SCALE }, \
  { "shear_stress", "M T^-2", "shear stress S", NO_SCALE }, \
  { "mean_nu", "1", "area fraction averaged across the channel", NO_SCALE }, \
  { "iterations", "1", "iterations of the solver", NO_SCALE }

static const h5_layout_row jr_scalars[] = {
  { "lambda", "1", "lambda of w = A cosh(lambda y / L)", NO_SCALE },
  { "lambda_scaled", "1", "lambda / sqrt(1 - e_n)", NO_SCALE },
  JR_STATE_ROWS,
  { "resid_normal", "1", "relative residual of the normal-momentum balance", NO_SCALE },
  { "resid_tangential", "1", "relative residual of the tangential-momentum balance",
    NO_SCALE },
  { "resid_energy", "1", "relative residual of the energy balance", NO_SCALE },
  JR_INPUT_ROWS,
};

static const h5_layout_row steady_scalars[] = {
  JR_STATE_ROWS,
  { "asymmetry", "1", "<y>/(L/2) weighted by nu", NO_SCALE },
  { "residual_max", "1", "largest residual of the discretised equations", NO_SCALE },
  { "rcond", "1", "reciprocal condition number of the Newton matrix", NO_SCALE },
  { "points", "1", "Chebyshev points", NO_SCALE },
  JR_INPUT_ROWS,
};

static const h5_layout_row continuation_scalars[] = {
  { "branches", "1", "branches followed", NO_SCALE },
  { "chebyshev_points", "1", "Chebyshev points of each steady state", NO_SCALE },
};

/* kx and ky of a point scan share their names with its datasets: those
 * stay attributes (io/h5.h h5_write_scalar) */
static const h5_layout_row stability_scalars[] = {
  { "e_n", "1", "normal restitution", NO_SCALE },
  { "y", "L", "position of the base state across the channel", NO_SCALE },
  { "L", "L", "channel width", NO_SCALE },
  { "k_system", "L^-1", "2 pi / L", NO_SCALE },
  { "alpha", "rad", "angle of the wave vector to the flow", NO_SCALE },
  { "upper_zero", "L^-1", "upper end of the unstable band", NO_SCALE },
  { "upper_zero_L_over_pi", "1", "upper_zero in units of pi/L", NO_SCALE },
  { "kabs", "L^-1", "|k| of the angle scan", NO_SCALE },
  { "alpha_most_unstable", "rad", "angle of the least stable mode", NO_SCALE },
  { "re_most_unstable", "T^-1", "its real part", NO_SCALE },
  { "critical_e_n", "1", "e_n where the least stable real part crosses 0", NO_SCALE },
};

/* convergence shares its name with a dataset (its first row): an
 * attribute */
static const h5_layout_row global_scalars[] = {
  { "least_stable_re", "T^-1", "real part of the least stable eigenvalue", NO_SCALE },
  { "least_stable_im", "T^-1", "imaginary part of the least stable eigenvalue", NO_SCALE },
  { "kx", "L^-1", "wave number along the flow", NO_SCALE },
  { "k_system", "L^-1", "2 pi / L", NO_SCALE },
  { "e_n", "1", "normal restitution", NO_SCALE },
  { "L", "L", "channel width", NO_SCALE },
  { "points", "1", "Chebyshev points", NO_SCALE },
  { "modes", "1", "converged modes", NO_SCALE },
  { "discarded_infinite", "1", "infinite eigenvalues discarded", NO_SCALE },
  { "discarded_spurious", "1", "modes that did not converge, discarded", NO_SCALE },
  { "discarded_neutral", "1", "neutral modes discarded", NO_SCALE },
  { "discarded_less_stable", "1", "unconverged modes less stable than the first "
    "converged one", NO_SCALE },
  { "rate_scale", "T^-1", "eta / (rho L^2) at the centre", NO_SCALE },
  { "steady_residual_max", "1", "largest residual of the steady state", NO_SCALE },
  { "steady_rcond", "1", "reciprocal condition number of the steady state's Newton "
    "matrix", NO_SCALE },
  { "critical_e_n", "1", "e_n where the least stable mode turns unstable (critical scan)",
    NO_SCALE },
  { "found", "1", "1 if critical_e_n was found in the range", NO_SCALE },
  { "scanned_to_e_n", "1", "how far the critical scan went", NO_SCALE },
};

static const h5_layout_group groups[] = {
  { "/", "simulate", NO_ROWS, 0, ROWS (run_scalars) },
  { "/results", "simulate, the observers", NO_ROWS, 1, ROWS (results_scalars) },
  { "/profiles", "simulate, observe.profiles", ROWS (profiles), 1, ROWS (profiles_scalars) },
  { "/timeseries", "simulate, observe.timeseries", ROWS (timeseries), 0, NO_ROWS },
  { "/snapshots", "simulate, observe.snapshots", ROWS (snapshots), 0, NO_ROWS },
  { "/pressure", "simulate, observe.pressure", ROWS (pressure), 1, ROWS (pressure_scalars) },
  { "/stress", "simulate, observe.stress", ROWS (stress), 1, ROWS (stress_scalars) },
  { "/walls", "simulate, observe.wall_sequences", ROWS (walls), 0, ROWS (walls_scalars) },
  { "/transport", "simulate, observe.msd and vacf", ROWS (transport), 1,
    ROWS (transport_scalars) },
  { "/state", "simulate", ROWS (state), 0, NO_ROWS },
  { "/ensemble", "simulate, run.ensemble", ROWS (ensemble), 0, NO_ROWS },
  { "/fits", "diffusion", ROWS (fits), 0, ROWS (fits_scalars) },
  { "/jr", "jr -o", ROWS (jr), 0, ROWS (jr_scalars) },
  { "/stability", "stability -o", ROWS (stability), 0, ROWS (stability_scalars) },
  { "/global", "stability --global -o", ROWS (global), 0, ROWS (global_scalars) },
  { "/steady", "jr --steady -o", ROWS (steady), 0, ROWS (steady_scalars) },
  { "/continuation", "jr --continue -o", ROWS (continuation), 0,
    ROWS (continuation_scalars) },
};

const h5_layout_group *
h5_layout_groups (size_t *n)
{
  *n = sizeof groups / sizeof *groups;
  return groups;
}
