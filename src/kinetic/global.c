/* couette: global stability of the steady channel (see global.h). */
#include <config.h>
#include "kinetic/global.h"

#include <float.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>
#include <lapacke.h>
#include "kinetic/wall.h"

#define GLOBAL_STEP 1e-60   /* complex step (hydro.c) */
/* zggevx returns beta of round-off size for the wall rows, so their
   |s| is about |A| / eps; finite eigenvalues of the pencil are bounded by
   a modest multiple of |A|.  The gap between is 1e16: cut in its middle */
#define GLOBAL_INFINITE 1e6
/* a base state this close to symmetric (relative to each field) splits
   into the parity subspaces at k_x = 0; Newton leaves the symmetric branch
   symmetric to 1e-12 */
#define GLOBAL_SYMMETRIC 1e-9
/* parity: the defect of the reflected vector, relative to the vector */
#define GLOBAL_PARITY_TOL 1e-6

/* one resolution: the grid, the pencil, its eigenvalues and vectors */
typedef struct
{
  size_t n, m;               /* points, unknowns 4 n */
  cheb_grid *grid;
  lapack_complex_double *a, *b, *alpha, *beta, *vr;
} pencil;

struct global_workspace
{
  pencil coarse, fine;
  steady_workspace *fine_steady;
  steady_state *fine_state;
};

static void
pencil_free (pencil *p)
{
  cheb_free (p->grid);
  free (p->a);
  free (p->b);
  free (p->alpha);
  free (p->beta);
  free (p->vr);
}

static int
pencil_init (pencil *p, size_t n)
{
  size_t m = 4 * n;
  memset (p, 0, sizeof *p);
  p->n = n;
  p->m = m;
  p->a = malloc (m * m * sizeof *p->a);
  p->b = malloc (m * m * sizeof *p->b);
  p->alpha = malloc (m * sizeof *p->alpha);
  p->beta = malloc (m * sizeof *p->beta);
  p->vr = malloc (m * m * sizeof *p->vr);
  return p->a && p->b && p->alpha && p->beta && p->vr;
}

void
global_free (global_workspace *w)
{
  if (!w)
    return;
  pencil_free (&w->coarse);
  pencil_free (&w->fine);
  steady_free (w->fine_steady);
  steady_state_free (w->fine_state);
  free (w);
}

global_workspace *
global_alloc (size_t points, couette_status *status)
{
  global_workspace *w;
  size_t fine = points + points / 2;
  if (points < 9 || fine > 1025)
    {
      couette_fail (status, COUETTE_EINVAL,
                    "global: points = %zu: allowed 9..683 (the check grid "
                    "has 3/2 as many)", points);
      return NULL;
    }
  w = calloc (1, sizeof *w);
  if (!w || !pencil_init (&w->coarse, points) || !pencil_init (&w->fine, fine)
      || !(w->fine_steady = steady_alloc (fine, status))
      || !(w->fine_state = steady_state_alloc (fine, status)))
    {
      global_free (w);
      couette_fail (status, COUETTE_ENOMEM, "global: out of memory");
      return NULL;
    }
  return w;
}

void
global_spectrum_free (global_spectrum *out)
{
  if (!out)
    return;
  free (out->modes);
  free (out->eigenfunction);
  memset (out, 0, sizeof *out);
}

static double
dot_row (const double *row, const double *v, size_t n)
{
  double s = 0;
  size_t j;
  for (j = 0; j < n; j++)
    s += row[j] * v[j];
  return s;
}

/* column-major element (row r, column c) */
#define AT(M, m, r, c) (M)[(size_t) (c) * (m) + (size_t) (r)]

static void
fill_pencil (pencil *pc, const steady_problem *p, const double *nu,
             const double *u, const double *T, double kx)
{
  size_t n = pc->n, m = pc->m, j, i;
  const double *d1 = pc->grid->d1, *d2 = pc->grid->d2;
  double rho_per_nu = 1.0 / hydro_nu_per_rho (&p->model);

  memset (pc->a, 0, m * m * sizeof *pc->a);
  memset (pc->b, 0, m * m * sizeof *pc->b);
  for (j = 0; j < n; j++)
    {
      hydro_jet jet;
      double lin[HYDRO_NSLOTS][HYDRO_NFIELDS][HYDRO_NFIELDS];
      int wall = j == 0 || j == n - 1, k, f;

      memset (&jet, 0, sizeof jet);
      jet.q[HYDRO_RHO] = rho_per_nu * nu[j];
      jet.q[HYDRO_UX] = u[j];
      jet.q[HYDRO_T] = T[j];
      jet.qy[HYDRO_RHO] = rho_per_nu * dot_row (d1 + j * n, nu, n);
      jet.qy[HYDRO_UX] = dot_row (d1 + j * n, u, n);
      jet.qy[HYDRO_T] = dot_row (d1 + j * n, T, n);
      jet.qyy[HYDRO_RHO] = rho_per_nu * dot_row (d2 + j * n, nu, n);
      jet.qyy[HYDRO_UX] = dot_row (d2 + j * n, u, n);
      jet.qyy[HYDRO_T] = dot_row (d2 + j * n, T, n);
      hydro_linearise (&p->model, &jet, lin);

      for (k = 0; k < HYDRO_NFIELDS; k++)
        {
          size_t row = (size_t) k * n + j;
          if (wall && k != HYDRO_RHO)
            continue;
          AT (pc->b, m, row, row) = 1.0;
          for (f = 0; f < HYDRO_NFIELDS; f++)
            {
              double complex local = lin[HYDRO_SLOT_Q][k][f]
                                     + I * kx * lin[HYDRO_SLOT_QX][k][f]
                                     - kx * kx * lin[HYDRO_SLOT_QXX][k][f],
                             dy = lin[HYDRO_SLOT_QY][k][f]
                                  + I * kx * lin[HYDRO_SLOT_QXY][k][f];
              double dyy = lin[HYDRO_SLOT_QYY][k][f];
              size_t col0 = (size_t) f * n;
              AT (pc->a, m, row, col0 + j) += local;
              if (dy != 0 || dyy != 0)
                for (i = 0; i < n; i++)
                  AT (pc->a, m, row, col0 + i) += dy * d1[j * n + i]
                                                  + dyy * d2[j * n + i];
            }
        }
      if (wall)
        {
          wall_side side = { p->theta, j == 0 ? p->wall_u : -p->wall_u,
                             j == 0 ? -1.0 : 1.0 };
          wall_fields base = { jet.q[HYDRO_RHO], jet.q[HYDRO_UX],
                               jet.q[HYDRO_T], jet.qy[HYDRO_UX], 0,
                               jet.qy[HYDRO_T] };
          int s;
          AT (pc->a, m, HYDRO_UY * n + j, HYDRO_UY * n + j) = 1.0;
          /* the slots of wall_fields: rho, u_x, T (at the point), du_x/dy,
             du_y/dx = i kx du_y, dT/dy */
          for (s = 0; s < 6; s++)
            {
              wall_fields wf = base;
              double complex *slot[6] = { &wf.rho, &wf.ux, &wf.T, &wf.ux_y,
                                          &wf.uy_x, &wf.T_y };
              static const int field[6] = { HYDRO_RHO, HYDRO_UX, HYDRO_T,
                                            HYDRO_UX, HYDRO_UY, HYDRO_T };
              double complex r[2];
              int e;
              *slot[s] += I * GLOBAL_STEP;
              wall_residuals (&p->model, &side, &wf, r);
              for (e = 0; e < 2; e++)
                {
                  size_t row = (size_t) (e == 0 ? HYDRO_UX : HYDRO_T) * n + j,
                         col0 = (size_t) field[s] * n;
                  double d = cimag (r[e]) / GLOBAL_STEP;
                  if (s < 3)
                    AT (pc->a, m, row, col0 + j) += d;
                  else if (s == 4)
                    AT (pc->a, m, row, col0 + j) += I * kx * d;
                  else
                    for (i = 0; i < n; i++)
                      AT (pc->a, m, row, col0 + i) += d * d1[j * n + i];
                }
            }
        }
    }
}

static int
grid_for (pencil *pc, double width, couette_status *status)
{
  if (pc->grid && pc->grid->width == width)
    return 0;
  cheb_free (pc->grid);
  pc->grid = cheb_alloc (pc->n, width, status);
  return pc->grid ? 0 : status->code;
}

static double
norm_inf (const lapack_complex_double *a, size_t m)
{
  double worst = 0;
  size_t r, c;
  for (r = 0; r < m; r++)
    {
      double sum = 0;
      for (c = 0; c < m; c++)
        sum += cabs (AT (a, m, r, c));
      worst = fmax (worst, sum);
    }
  return worst;
}

/* Balanced QZ on the K x K pencil (A, B), column-major: alpha, beta and
   (VECTORS) the right eigenvectors into VR */
static int
qz (size_t k, lapack_complex_double *a, lapack_complex_double *b,
    lapack_complex_double *alpha, lapack_complex_double *beta,
    lapack_complex_double *vr, int vectors, couette_status *status)
{
  lapack_int info, ilo, ihi;
  double anorm, bnorm, *sc = malloc (2 * k * sizeof *sc);
  if (!sc)
    return couette_fail (status, COUETTE_ENOMEM, "global: out of memory");
  info = LAPACKE_zggevx (LAPACK_COL_MAJOR, 'B', 'N', vectors ? 'V' : 'N',
                         'N', (lapack_int) k, a, (lapack_int) k, b,
                         (lapack_int) k, alpha, beta, NULL, 1, vr,
                         (lapack_int) k, &ilo, &ihi, sc, sc + k, &anorm,
                         &bnorm, NULL, NULL);
  free (sc);
  if (info != 0)
    return couette_fail (status, COUETTE_ENUMERIC,
                         "global: zggevx failed (info = %d)", (int) info);
  return 0;
}

/* The reflection y -> -y maps point j to N - j (cheb.h) and the fields
   rho, u_x, u_y, T to themselves with the signs +, -, -, +.  At k_x = 0 on
   a symmetric base state the pencil commutes with it and splits into the
   subspace of even density perturbations (PARITY = +1) and that of odd
   ones (-1): two problems of half the size, a quarter of the work.  Basis
   vector b of a subspace is (e_first + sign e_second) / sqrt 2, or
   e_first alone at the centre point. */
typedef struct
{
  size_t first, second;   /* second == first: the centre point */
  double sign;
} mirror_basis;

static size_t
mirror_subspace (size_t n, double parity, mirror_basis *q)
{
  static const double field_sign[HYDRO_NFIELDS] = { 1, -1, -1, 1 };
  size_t f, j, k = 0;
  for (f = 0; f < HYDRO_NFIELDS; f++)
    {
      for (j = 0; j < n / 2; j++)
        {
          q[k].first = f * n + j;
          q[k].second = f * n + n - 1 - j;
          q[k++].sign = parity * field_sign[f];
        }
      if (n % 2 && parity * field_sign[f] > 0)
        {
          q[k].first = q[k].second = f * n + n / 2;
          q[k++].sign = 1;
        }
    }
  return k;
}

/* Q^T M Q for the m x m column-major M */
static void
project (const lapack_complex_double *mat, size_t m, const mirror_basis *q,
         size_t k, lapack_complex_double *out)
{
  size_t a, b;
  for (b = 0; b < k; b++)
    for (a = 0; a < k; a++)
      {
        const mirror_basis *qa = q + a, *qb = q + b;
        int pa = qa->second != qa->first, pb = qb->second != qb->first;
        double complex v = mat[qb->first * m + qa->first];
        if (pb)
          v += qb->sign * mat[qb->second * m + qa->first];
        if (pa)
          v += qa->sign * (mat[qb->first * m + qa->second]
                           + (pb ? qb->sign * mat[qb->second * m
                                                  + qa->second] : 0));
        out[b * k + a] = v * (pa && pb ? 0.5 : pa || pb ? M_SQRT1_2 : 1.0);
      }
}

/* the pencil split by parity: eigenvalues and vectors (mapped back by Q)
   into the pencil's arrays */
static int
split_pencil (pencil *pc, int vectors, couette_status *status)
{
  size_t m = pc->m, half = m / 2 + HYDRO_NFIELDS, offset = 0, k, i, j;
  mirror_basis *q = malloc (half * sizeof *q);
  lapack_complex_double *pa = malloc (half * half * sizeof *pa),
                        *pb = malloc (half * half * sizeof *pb),
                        *pv = malloc (half * half * sizeof *pv);
  int p, rc = 0;
  if (!q || !pa || !pb || !pv)
    rc = couette_fail (status, COUETTE_ENOMEM, "global: out of memory");
  for (p = 1; p >= -1 && !rc; p -= 2)
    {
      k = mirror_subspace (pc->n, p, q);
      project (pc->a, m, q, k, pa);
      project (pc->b, m, q, k, pb);
      if ((rc = qz (k, pa, pb, pc->alpha + offset, pc->beta + offset, pv,
                    vectors, status)))
        break;
      if (vectors)
        for (j = 0; j < k; j++)
          {
            lapack_complex_double *out = pc->vr + (offset + j) * m;
            for (i = 0; i < m; i++)
              out[i] = 0;
            for (i = 0; i < k; i++)
              {
                double complex c = pv[j * k + i];
                if (q[i].second == q[i].first)
                  out[q[i].first] = c;
                else
                  {
                    out[q[i].first] = M_SQRT1_2 * c;
                    out[q[i].second] = M_SQRT1_2 * q[i].sign * c;
                  }
              }
          }
      offset += k;
    }
  free (q);
  free (pa);
  free (pb);
  free (pv);
  return rc;
}

/* symmetric to round-off: nu, T even and u odd in y */
static int
is_symmetric (size_t n, const double *nu, const double *u, const double *T)
{
  double size_nu = 0, size_u = 0, size_t_ = 0, defect_nu = 0, defect_u = 0,
         defect_t = 0;
  size_t j;
  for (j = 0; j < n; j++)
    {
      size_t k = n - 1 - j;
      size_nu = fmax (size_nu, fabs (nu[j]));
      size_u = fmax (size_u, fabs (u[j]));
      size_t_ = fmax (size_t_, fabs (T[j]));
      defect_nu = fmax (defect_nu, fabs (nu[j] - nu[k]));
      defect_u = fmax (defect_u, fabs (u[j] + u[k]));
      defect_t = fmax (defect_t, fabs (T[j] - T[k]));
    }
  return defect_nu <= GLOBAL_SYMMETRIC * size_nu
         && defect_u <= GLOBAL_SYMMETRIC * size_u
         && defect_t <= GLOBAL_SYMMETRIC * size_t_;
}

/* QZ on the pencil (split by parity where it can be); finite lambda = -alpha/beta into EV, their column
   indices into IDX (may be NULL) */
static int
solve_pencil (pencil *pc, const steady_problem *p, const double *nu,
              const double *u, const double *T, double kx, int vectors,
              double complex *ev, size_t *idx, size_t *count,
              couette_status *status)
{
  double bound;
  size_t i, k = 0;
  int rc;
  if ((rc = grid_for (pc, p->width, status)))
    return rc;
  fill_pencil (pc, p, nu, u, T, kx);
  for (i = 0; i < pc->m * pc->m; i++)
    if (!isfinite (creal (pc->a[i])) || !isfinite (cimag (pc->a[i])))
      return couette_fail (status, COUETTE_ENUMERIC,
                           "global: the linearised operator is not finite "
                           "(is the steady state physical?)");
  bound = GLOBAL_INFINITE * norm_inf (pc->a, pc->m);
  rc = kx == 0 && is_symmetric (pc->n, nu, u, T)
         ? split_pencil (pc, vectors, status)
         : qz (pc->m, pc->a, pc->b, pc->alpha, pc->beta, pc->vr, vectors,
               status);
  if (rc)
    return rc;
  for (i = 0; i < pc->m; i++)
    if (cabs (pc->alpha[i]) < bound * cabs (pc->beta[i]))
      {
        ev[k] = -pc->alpha[i] / pc->beta[i];
        if (idx)
          idx[k] = i;
        k++;
      }
  *count = k;
  return 0;
}

int
global_raw (global_workspace *w, const steady_problem *p,
            const steady_state *s, double kx, double complex *ev,
            size_t *count, couette_status *status)
{
  if (s->n != w->coarse.n)
    return couette_fail (status, COUETTE_EINVAL,
                         "global: state of %zu points for %zu", s->n,
                         w->coarse.n);
  return solve_pencil (&w->coarse, p, s->nu, s->u, s->T, kx, 0, ev, NULL,
                       count, status);
}

/* the steady state on the check grid, from the coarse one interpolated */
static int
fine_state (global_workspace *w, const steady_problem *p,
            const steady_state *s, couette_status *status)
{
  steady_state *f = w->fine_state;
  const cheb_grid *g;
  cheb_grid *coarse;
  size_t j;
  int rc;
  if ((rc = grid_for (&w->fine, p->width, status)))
    return rc;
  if (!(coarse = cheb_alloc (s->n, p->width, status)))
    return status->code;
  g = w->fine.grid;
  for (j = 0; j < f->n; j++)
    {
      f->y[j] = g->y[j];
      f->nu[j] = cheb_interpolate (coarse, s->nu, g->y[j]);
      f->u[j] = cheb_interpolate (coarse, s->u, g->y[j]);
      f->T[j] = cheb_interpolate (coarse, s->T, g->y[j]);
    }
  cheb_free (coarse);
  f->normal_stress = s->normal_stress;
  rc = steady_solve (w->fine_steady, p, f, status);
  return rc ? couette_context (status, "global: the check grid of %zu "
                               "points: ", f->n) : 0;
}

typedef struct
{
  double complex ev;
  size_t column;
  global_mode mode;
} candidate;

static int
by_real_part (const void *pa, const void *pb)
{
  const candidate *a = pa, *b = pb;
  if (creal (a->ev) != creal (b->ev))
    return creal (a->ev) < creal (b->ev) ? -1 : 1;
  if (cimag (a->ev) != cimag (b->ev))
    return cimag (a->ev) < cimag (b->ev) ? -1 : 1;
  return 0;
}

/* a pair whose real parts agree to the spectrum's round-off (a complex
   conjugate pair: at k_x = 0 the operator is real, and otherwise the
   symmetry (x, y) -> (-x, -y) with complex conjugation pairs the modes)
   is a tie, ordered by ascending imaginary part so that round-off does
   not decide which comes first */
static void
order_ties (candidate *c, size_t n)
{
  size_t i;
  for (i = 0; i + 1 < n; i++)
    if (fabs (creal (c[i + 1].ev) - creal (c[i].ev))
          <= GLOBAL_TIE * fmax (cabs (c[i].ev), cabs (c[i + 1].ev))
        && cimag (c[i].ev) > cimag (c[i + 1].ev))
      {
        candidate t = c[i];
        c[i] = c[i + 1];
        c[i + 1] = t;
      }
}

/* odd when drho, dT are odd and du_x, du_y even in y; even the reverse */
static global_parity
parity_of (const lapack_complex_double *v, size_t n)
{
  static const double odd_sign[HYDRO_NFIELDS] = { -1, 1, 1, -1 };
  double size = 0, odd = 0, even = 0;
  size_t f, j;
  for (f = 0; f < HYDRO_NFIELDS; f++)
    for (j = 0; j < n; j++)
      {
        double complex a = v[f * n + j], b = v[f * n + n - 1 - j];
        size = fmax (size, cabs (a));
        odd = fmax (odd, cabs (a - odd_sign[f] * b));
        even = fmax (even, cabs (a + odd_sign[f] * b));
      }
  if (odd <= GLOBAL_PARITY_TOL * size)
    return GLOBAL_ODD;
  if (even <= GLOBAL_PARITY_TOL * size)
    return GLOBAL_EVEN;
  return GLOBAL_MIXED;
}

/* eta / (rho L^2) at the centre point */
static double
rate_scale (const steady_problem *p, const steady_state *s)
{
  constitutive_coeffs c;
  double rho = s->nu[s->n / 2] / hydro_nu_per_rho (&p->model);
  hydro_coeffs (&p->model, rho, s->T[s->n / 2], &c);
  return creal (c.shear_viscosity.v) / (rho * p->width * p->width);
}

int
global_solve (global_workspace *w, const steady_problem *p,
              const steady_state *s, double kx, size_t functions,
              global_spectrum *out, couette_status *status)
{
  size_t mc = w->coarse.m, n = w->coarse.n, nc, nf, i, j, kept = 0;
  double complex *evc = NULL, *evf = NULL;
  size_t *idx = NULL;
  double *spurious_re = NULL;
  candidate *cand = NULL;
  double scale;
  int rc;

  memset (out, 0, sizeof *out);
  if (s->n != n)
    return couette_fail (status, COUETTE_EINVAL,
                         "global: state of %zu points for %zu", s->n, n);
  if (!isfinite (kx))
    return couette_fail (status, COUETTE_EINVAL,
                         "global: kx = %g: allowed a finite number", kx);
  evc = malloc (mc * sizeof *evc);
  evf = malloc (w->fine.m * sizeof *evf);
  idx = malloc (mc * sizeof *idx);
  cand = malloc (mc * sizeof *cand);
  spurious_re = malloc (mc * sizeof *spurious_re);
  if (!evc || !evf || !idx || !cand || !spurious_re)
    {
      rc = couette_fail (status, COUETTE_ENOMEM, "global: out of memory");
      goto done;
    }
  if ((rc = solve_pencil (&w->coarse, p, s->nu, s->u, s->T, kx, 1, evc, idx,
                          &nc, status))
      || (rc = fine_state (w, p, s, status))
      || (rc = solve_pencil (&w->fine, p, w->fine_state->nu,
                             w->fine_state->u, w->fine_state->T, kx, 0, evf,
                             NULL, &nf, status)))
    goto done;
  scale = rate_scale (p, s);
  out->points = n;
  out->rate_scale = scale;
  out->infinite = mc - nc;
  for (i = 0; i < nc; i++)
    {
      const lapack_complex_double *v = w->coarse.vr + idx[i] * mc;
      double best = HUGE_VAL, ref = fmax (cabs (evc[i]), scale);
      for (j = 0; j < nf; j++)
        best = fmin (best, cabs (evc[i] - evf[j]));
      if (best > GLOBAL_MATCH * ref)
        {
          spurious_re[out->spurious++] = creal (evc[i]);
          continue;
        }
      if (kx == 0 && cabs (evc[i]) <= GLOBAL_NEUTRAL * scale)
        {
          out->neutral++;
          continue;
        }
      cand[kept].ev = evc[i];
      cand[kept].column = idx[i];
      cand[kept].mode.eigenvalue = evc[i];
      cand[kept].mode.convergence = best / ref;
      cand[kept].mode.parity = parity_of (v, n);
      kept++;
    }
  qsort (cand, kept, sizeof *cand, by_real_part);
  order_ties (cand, kept);
  for (i = 0; i < out->spurious && kept; i++)
    out->spurious_less_stable += spurious_re[i] < creal (cand[0].ev);
  out->count = kept;
  out->functions = functions < kept ? functions : kept;
  out->modes = malloc ((kept ? kept : 1) * sizeof *out->modes);
  out->eigenfunction = malloc ((out->functions ? out->functions : 1) * mc
                               * sizeof *out->eigenfunction);
  if (!out->modes || !out->eigenfunction)
    {
      global_spectrum_free (out);
      rc = couette_fail (status, COUETTE_ENOMEM, "global: out of memory");
      goto done;
    }
  for (i = 0; i < kept; i++)
    out->modes[i] = cand[i].mode;
  for (i = 0; i < out->functions; i++)
    {
      const lapack_complex_double *v = w->coarse.vr + cand[i].column * mc;
      double complex *f = out->eigenfunction + i * mc, norm = 0;
      size_t k;
      for (k = 0; k < mc; k++)
        f[k] = v[k];
      /* normalise on drho; on every field when drho vanishes */
      for (k = 0; k < n; k++)
        if (cabs (f[k]) > cabs (norm))
          norm = f[k];
      if (cabs (norm) <= 1e-12)
        for (k = 0; k < mc; k++)
          if (cabs (f[k]) > cabs (norm))
            norm = f[k];
      for (k = 0; k < mc; k++)
        f[k] /= norm;
    }
  rc = 0;
done:
  free (evc);
  free (evf);
  free (idx);
  free (cand);
  free (spurious_re);
  return rc;
}

const char *
global_parity_name (global_parity p)
{
  return p == GLOBAL_ODD ? "odd" : p == GLOBAL_EVEN ? "even" : "mixed";
}
