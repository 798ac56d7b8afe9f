/* couette: what a series does on its plateau -- how fast it got there,
 * whether it switched between two states, how often it stood on the
 * other side.  For the asymmetry A(t) of a run (reproduce/asymmetry).
 *
 * The series A(t_i), i = 0..N-1, has rows evenly spaced in t; the
 * plateau is the rows from I0 on, with mean MEAN, the error ERR of that
 * mean and its integrated autocorrelation time TAU (time units), all from
 * stats/blocking.h and stats/tau.h.  With s = sign(MEAN) (+1 for 0):
 *   tau_rise   the first time, from t_0, at which the running mean of A
 *              over +-10 rows has covered 1 - 1/e of the way from its
 *              value at t_0 to MEAN; nan when the plateau is not resolved
 *              (|MEAN| <= 3 ERR) or the running mean never gets there;
 *   switches   changes of state on the plateau, the state being +1 while
 *              the running mean over W = max(20, 10 TAU / dt) rows is
 *              above h = |MEAN| / 2, -1 while it is below -h, unchanged
 *              in between;
 *   h_noise    h over the noise of that running mean, sqrt(2 TAU var /
 *              (W dt)) with var the plateau's variance about MEAN: a
 *              switch is a change of state only where this is well
 *              above 1 (0 when the noise is 0);
 *   reversed   the fraction of plateau rows with s A < 0;
 *   t_plateau  t_{N-1} - t_{I0}.  */
#ifndef COUETTE_STATS_PLATEAU_H
#define COUETTE_STATS_PLATEAU_H

#include <stddef.h>
#include "status.h"

typedef struct
{
  double tau_rise;
  size_t switches;
  double h_noise;
  double reversed;
  double t_plateau;
} stats_plateau_result;

/* N >= 2, I0 < N, T increasing, all values finite, ERR and TAU >= 0. */
int stats_plateau (const double *t, const double *a, size_t n, size_t i0,
                   double mean, double err, double tau,
                   stats_plateau_result *result, couette_status *status);

#endif
