/* couette: steady branches of the channel by pseudo-arclength continuation.
 *
 * The unknowns of steady.h, Z = (nu, u, T, P_yy), and a parameter mu are
 * followed along the arclength s of the curve F(Z, mu) = 0 (Keller): a
 * step predicts along the tangent and corrects by Newton on F = 0 with
 * the arclength condition t.(Z - Z_predicted) = 0, so that the curve is
 * followed through folds.  Distances are measured in relative units: nu
 * as it is, u over U, T over its value, P_yy over its value, mu as it is.
 * The parameter is mu = -log(1 - e_n) for e_n (so that the steps stay
 * even as e_n -> 1 and T ~ 1 / (1 - e_n)), the area fraction itself, or
 * log(L / sigma) (BRANCH_EN, BRANCH_AREA, BRANCH_WIDTH).
 *
 * Bifurcations: the sign of det(dF/dZ) changes where a real eigenvalue of
 * the Jacobian passes through zero.  Where the tangent's parameter
 * component changes sign with it the point is a fold; otherwise it is a
 * branch point, located by bisection to round-off, where the branch that
 * leaves it is entered along the Jacobian's null vector (its right
 * singular vector of the smallest singular value) and followed too.  A
 * sign change counts only when the steady states of the same bracket on
 * 2N - 1 points show it too.  The
 * mirror image y -> -y of an asymmetric branch is a branch as well and is
 * not followed twice. */
#ifndef COUETTE_KINETIC_BRANCH_H
#define COUETTE_KINETIC_BRANCH_H

#include <complex.h>
#include <stddef.h>
#include "kinetic/global.h"
#include "kinetic/steady.h"
#include "status.h"

typedef enum { BRANCH_EN = 0, BRANCH_AREA, BRANCH_WIDTH } branch_parameter;

/* END: the last point of a branch that stops inside the range, where no
 * corrector converges however short the step (the states beyond are not
 * physical, e.g. nu reaches close packing).  UNRESOLVED: a sign change of
 * det(dF/dZ) that the check grid of 2N - 1 points does not show on the
 * same bracket: an artefact of too few points (a cold dense centre), not
 * followed; raise the points. */
typedef enum { BRANCH_POINT_REGULAR = 0, BRANCH_POINT_BIFURCATION,
               BRANCH_POINT_FOLD, BRANCH_POINT_END,
               BRANCH_POINT_UNRESOLVED } branch_point_kind;

typedef struct
{
  int branch;               /* 0: the symmetric branch; 1, 2, ...: others */
  branch_point_kind kind;
  double parameter;         /* e_n, the area fraction or L/sigma */
  double e_n, area_fraction, width;
  double asymmetry;         /* <y> / (L/2) */
  double normal_stress, T_center, T_wall;
  double nu_max;            /* the densest point */
  int det_sign;             /* sign of det(dF/dZ) */
  /* the least stable global eigenvalue at k_x = 0, when asked for; not at
     a bifurcation, where one real eigenvalue is zero by construction, nor
     where no mode converges between the grids or an unconverged one is
     less stable than the first converged one (has_spectrum = 0) */
  int has_spectrum;
  double complex least;
  global_parity parity;
} branch_point;

/* Called at every point of every branch, in the order they are found;
 * a nonzero return stops the continuation with that status. */
typedef int (*branch_callback) (const branch_point *pt,
                                const steady_problem *p,
                                const steady_state *s, void *data);

typedef struct
{
  branch_parameter parameter;
  double from, to;        /* the range: the continuation starts at FROM */
  double step;            /* first step in arclength (relative units) */
  double step_max;
  size_t max_points;      /* per branch */
  int spectrum;           /* the global k_x = 0 spectrum at every point */
  int follow;             /* follow the branches that leave bifurcations */
} branch_options;

/* Defaults: e_n from 0.9999 down to 0.5, steps 0.02 .. 0.2, 400 points a
 * branch, spectrum and branches on. */
void branch_options_default (branch_options *o);

/* Continue the steady states of P (P's value of the parameter is
 * replaced by O->from) on POINTS Chebyshev points. */
int branch_continue (const steady_problem *p, size_t points,
                     const branch_options *o, branch_callback callback,
                     void *data, couette_status *status);

#endif
