/* couette: the statistics of the asymmetry A over independent seeds, for
 * the reproduction scripts' verdicts (couette stats --plateau measures
 * each run; couette stats --seeds prints these).
 *
 * Over the N runs with a finite A, with s = sign(A) and g = sign(v_d) of
 * a run:
 *   abs_a, al_a, dn     means of |A|, A g and dn s, each with its standard
 *                       error from the scatter of the runs (sd / sqrt(N),
 *                       NAN below 2 runs)
 *   decided             runs with |A| > 3 A_err; followed: of those,
 *                       those with s = g; follow = followed / decided with
 *                       the binomial error sqrt(f (1 - f) / decided) and
 *                       the one-sided 95 % Clopper-Pearson bound
 *                       follow_lo95 (0 when none is decided)
 *   unconverged         runs whose A_err is flagged not converged
 *   chi2                mean of (A / A_err)^2 over the runs; for a
 *                       symmetric flow (A = 0) (A / A_err)^2 is Student
 *                       t^2 with nu = blocks - 1 dof, mean nu / (nu - 2),
 *                       variance 2 nu^2 (nu - 1) / ((nu - 2)^2 (nu - 4))
 *                       (nu > 4): chi2_ref and chi2_sd are the mean and
 *                       standard error that chi2 would have
 *   tau_rise            mean over the runs where it is finite, with its
 *                       scatter error; tau_c, reversed: means
 *   resolved            decided runs with h_noise > 3, and the switches
 *                       and plateau time t_obs summed over them.  */
#ifndef COUETTE_STATS_SEEDS_H
#define COUETTE_STATS_SEEDS_H

#include <stddef.h>
#include "status.h"

/* One run; NAN for what it did not measure. */
typedef struct
{
  double sign_vd;     /* +1 or -1 */
  double a, a_err;
  int a_converged;
  double blocks;      /* of A_err's plateau */
  double tau_rise, tau_c, h_noise, switches, t_plateau, reversed, dn;
} stats_seed_run;

typedef struct
{
  size_t runs, decided, followed, unconverged, resolved;
  double abs_a, abs_a_err, al_a, al_a_err, dn, dn_err;
  double follow, follow_err, follow_lo95;
  double chi2, chi2_ref, chi2_sd;
  double tau_rise, tau_rise_err, tau_c, reversed;
  double switches, t_obs;
} stats_seeds_result;

/* N >= 0 runs (those with a non-finite A are left out; with none left,
 * result->runs = 0 and the means are NAN). */
int stats_seeds (const stats_seed_run *runs, size_t n,
                 stats_seeds_result *result, couette_status *status);
/* Mean and variance of Student t^2 with NU > 4 degrees of freedom. */
int stats_t2_moments (double nu, double *mean, double *var,
                      couette_status *status);

#endif
