/* couette io: the layout tables, one per writer (see layout.h).  Units:
 * L length, M mass, T time (the scene's units); temperatures are
 * energies; "mixed" for the engines' packed bookkeeping. */
#include <config.h>
#include "io/layout.h"

#define ROWS(t) t, sizeof t / sizeof *t
#define E "M L^2 T^-2"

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

static const h5_layout_group groups[] = {
  { "/profiles", "simulate, observe.profiles", ROWS (profiles), 1 },
  { "/timeseries", "simulate, observe.timeseries", ROWS (timeseries), 0 },
  { "/snapshots", "simulate, observe.snapshots", ROWS (snapshots), 0 },
  { "/pressure", "simulate, observe.pressure", ROWS (pressure), 1 },
  { "/stress", "simulate, observe.stress", ROWS (stress), 1 },
  { "/walls", "simulate, observe.wall_sequences", ROWS (walls), 0 },
  { "/transport", "simulate, observe.msd and vacf", ROWS (transport), 1 },
  { "/state", "simulate", ROWS (state), 0 },
  { "/ensemble", "simulate, run.ensemble", ROWS (ensemble), 0 },
  { "/fits", "diffusion", ROWS (fits), 0 },
  { "/jr", "jr -o", ROWS (jr), 0 },
  { "/stability", "stability -o", ROWS (stability), 0 },
  { "/global", "stability --global -o", ROWS (global), 0 },
  { "/steady", "jr --steady -o", ROWS (steady), 0 },
  { "/continuation", "jr --continue -o", ROWS (continuation), 0 },
};

const h5_layout_group *
h5_layout_groups (size_t *n)
{
  *n = sizeof groups / sizeof *groups;
  return groups;
}
