/* couette: global linear stability of the steady channel state.
 *
 * A perturbation (drho, du_x, du_y, dT)(y) exp(i k_x x + s t) of the whole
 * steady state (steady.h), walls included, on the Chebyshev points:
 *   s B f = A f,
 * A the linearisation of hydro_rhs (hydro_linearise) with d/dx = i k_x and
 * d/dy, d2/dy2 the differentiation matrices; at each wall the rows of
 * u_y, u_x and T are replaced by du_y = 0 and the linearised tangential
 * and energy conditions (wall.h), whose rows of B are zero.  The mass
 * equation holds at every point, walls included: it is first order in
 * u_y and has no derivative of drho, so it needs no wall condition.  B is
 * singular; LAPACKE_zggevx (balanced: the rows of the wall conditions and
 * of the four fields differ in scale by orders of magnitude) gives alpha,
 * beta with s = alpha / beta, and the infinite eigenvalues (beta = 0 up to
 * round-off) of the wall rows are discarded, never shifted.
 *
 * Sign convention, as in the local analysis (stability.h): the reported
 * eigenvalue is lambda = -s, so d/dt f = -lambda f and Re lambda < 0 is an
 * unstable mode.  Modes are sorted by ascending Re lambda (least stable
 * first; a conjugate pair, equal real parts to GLOBAL_TIE, by ascending
 * imaginary part).  At k_x = 0 on a symmetric base state the pencil
 * splits into the two parity subspaces, solved apart (a quarter of the
 * work; the real QZ of dggevx would be cheaper still but loses up to 1e-7
 * relative on small eigenvalues of the elastic limit, where zggevx keeps
 * 1e-12).
 *
 * Spurious modes: every eigenvalue is computed at two resolutions, N and
 * N + N/2 points (the steady state solved afresh on the finer grid); an
 * eigenvalue is kept only when the finer spectrum has one within
 * GLOBAL_MATCH of it (relative to max(|lambda|, the diffusive rate of the
 * channel eta / (rho L^2))).  At k_x = 0 two modes are neutral, s = 0 to
 * round-off at every resolution, and are filtered out: the perturbation
 * that adds mass (a neighbouring steady state with more particles), and a
 * spurious one of the collocation, du_y = 0 with a normal stress whose
 * derivative vanishes at the interior points only (y-momentum is
 * collocated there, as u_y has wall conditions) but not at the walls.
 * A physical mode crosses s = 0 only at a bifurcation, where it is
 * filtered with them; the continuation (branch.h) finds those points from
 * the sign of the Jacobian's determinant instead.
 *
 * Parity (exact at k_x = 0, where the problem commutes with the reflection
 * y -> -y, u -> -u): a mode is odd when drho(-y) = -drho(y) (a band at
 * one wall), even when drho(-y) = drho(y). */
#ifndef COUETTE_KINETIC_GLOBAL_H
#define COUETTE_KINETIC_GLOBAL_H

#include <complex.h>
#include <stddef.h>
#include "kinetic/steady.h"
#include "status.h"

#define GLOBAL_MATCH 1e-6
/* real parts this close (relative to the modulus) are a tie, ordered by
   ascending imaginary part: the spread of a converged eigenvalue between
   resolutions is about 1e-9 */
#define GLOBAL_TIE 1e-8
/* |lambda| below this times rate_scale at k_x = 0: a neutral mode */
#define GLOBAL_NEUTRAL 1e-7

typedef enum { GLOBAL_EVEN = 1, GLOBAL_ODD = -1, GLOBAL_MIXED = 0 }
  global_parity;

typedef struct
{
  double complex eigenvalue;   /* lambda = -s */
  double convergence;          /* |lambda(N) - lambda(3N/2)| / scale */
  global_parity parity;
} global_mode;

typedef struct
{
  size_t count;               /* converged finite modes, sorted */
  global_mode *modes;
  size_t points;              /* N */
  size_t infinite, spurious, neutral;   /* discarded modes, by cause */
  /* spurious modes less stable than the least stable one kept: where the
     true least stable mode is not resolved on N points it is among them,
     and what is reported first is not the least stable mode (raise N) */
  size_t spurious_less_stable;
  double rate_scale;          /* eta / (rho L^2) at the centre */
  /* eigenfunctions of the first min(count, functions) modes, each
     4 x points: drho, du_x, du_y, dT on the grid (steady.h's y), scaled
     so that the largest |drho| is 1 and real */
  size_t functions;
  double complex *eigenfunction;
} global_spectrum;

typedef struct global_workspace global_workspace;

/* POINTS for the spectrum (>= 9); the check grid has POINTS + POINTS / 2. */
global_workspace *global_alloc (size_t points, couette_status *status);
void global_free (global_workspace *w);

/* The spectrum at wave number KX of the steady state S of P (S on POINTS
 * points, as steady_solve leaves it), with the eigenfunctions of the
 * FUNCTIONS least stable modes.  OUT is filled anew (free with
 * global_spectrum_free). */
int global_solve (global_workspace *w, const steady_problem *p,
                  const steady_state *s, double kx, size_t functions,
                  global_spectrum *out, couette_status *status);

void global_spectrum_free (global_spectrum *out);

/* "odd", "even" or "mixed". */
const char *global_parity_name (global_parity p);

/* The raw spectrum at one resolution: every finite eigenvalue lambda of
 * the pencil (unsorted) into EV (4 POINTS entries), their number in *COUNT.
 * For tests of the filter. */
int global_raw (global_workspace *w, const steady_problem *p,
                const steady_state *s, double kx, double complex *ev,
                size_t *count, couette_status *status);

#endif
