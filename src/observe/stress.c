/* couette: the local stress across the channel, per stripe (the stripes
 * of observe/profiles.c: n = round(Ly / observe.stripe_width)), and the
 * stress each wall exerts, asked for by observe.stress.
 *
 * P_ya is the flux in +y of a-momentum (a = x, y), per length of Lx:
 *   kinetic      m sum (v_y - u_y)(v_a - u_a) / (samples Lx width) over
 *                the disks whose centres lie in the stripe, u the
 *                stripe's mean velocity over the whole run;
 *   collisional  the method of planes (Irving-Kirkwood): a collision
 *                moving impulse J from height y_from to y_to
 *                (transfer.h) adds sign(y_to - y_from) J_a / Lx to every
 *                plane between them; its stripe value is the mean over
 *                the planes of the stripe, the overlap of the segment with
 *                the stripe over the width.  Wall contacts count from the
 *                wall's centre line, so in a steady channel P_xy and P_yy
 *                are the same in every stripe (momentum balance);
 *   wall         the impulse each wall gives per time and length, as the
 *                flux it starts: +J/(Lx t) at the lower wall, -J/(Lx t) at
 *                the upper one.
 * Datasets in /stress: y, P_xy, P_yy, their _kin and _coll parts, and
 * wall_P_xy, wall_P_yy (lower, upper), each with _err, _err_tau and
 * _err_converged from the blocking analysis (blocks.h).  A collision
 * counts into the block of the sample that ends its interval, so the
 * first sample of a measurement only starts the clock. */
#include <config.h>
#include "observe/type.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include "observe/checkpoint.h"
#include "observe/stripes.h"

/* Sums per block and stripe. */
enum { S_COUNT, S_VX, S_VY, S_VXVY, S_VY2, S_CXY, S_CYY, S_N };
/* Sums per block: samples, time between samples, wall impulses. */
enum { B_SAMPLES, B_DT, B_IMP, B_N = B_IMP + 4 };
/* Since the last sample: whether there is one, its time and wall
 * impulses; then per stripe the collisional sums (xy, yy). */
enum { P_HAVE, P_T, P_IMP, P_STRIPES = P_IMP + 4 };

/* The estimates, in the order of their datasets; one list so that each
 * writer-side attribute (units, description) has one place to go. */
enum { E_PXY, E_PYY, E_PXY_KIN, E_PYY_KIN, E_PXY_COLL, E_PYY_COLL, E_N };
static const char *const stripe_names[E_N] =
  { "P_xy", "P_yy", "P_xy_kin", "P_yy_kin", "P_xy_coll", "P_yy_coll" };
enum { W_PXY, W_PYY, W_N };
static const char *const wall_names[W_N] = { "wall_P_xy", "wall_P_yy" };

typedef struct
{
  double lx, ly, mass;
  int periodic_y;
  observe_stripes grid;
  observe_block_layout layout;
  double *stripes;    /* [block][stripe][S_N] */
  double *blocks;     /* [block][B_N] */
  double *pending;    /* [P_STRIPES + 2 * stripe] */
} observe_stress;

static size_t
stripes_len (const observe_stress *p)
{
  return p->layout.n_blocks * p->grid.n * S_N;
}

static size_t
blocks_len (const observe_stress *p)
{
  return p->layout.n_blocks * B_N;
}

static size_t
pending_len (const observe_stress *p)
{
  return P_STRIPES + 2 * p->grid.n;
}

static void
stress_free (observe_stress *p)
{
  if (!p)
    return;
  free (p->stripes);
  free (p->blocks);
  free (p->pending);
  free (p);
}

static observe_stress *
stress_alloc (const couette_scene *s, observe_block_layout layout, couette_status *status)
{
  if (!(s->stripe_width_obs > 0.0))
    {
      couette_fail (status, COUETTE_EINVAL,
                    "observe.stripe_width = %g: the stress needs stripes, allowed > 0",
                    s->stripe_width_obs);
      return NULL;
    }
  observe_stress *p = couette_calloc (1, sizeof *p, "stress", status);
  if (!p)
    return NULL;
  p->lx = s->lx;
  p->ly = s->ly;
  p->grid = observe_stripes_of (s->ly, s->stripe_width_obs);
  p->periodic_y = s->periodic == SCENE_PERIODIC_XY;
  p->layout = layout;
  p->stripes = calloc (stripes_len (p), sizeof *p->stripes);
  p->blocks = calloc (blocks_len (p), sizeof *p->blocks);
  p->pending = calloc (pending_len (p), sizeof *p->pending);
  if (!p->stripes || !p->blocks || !p->pending)
    {
      stress_free (p);
      couette_fail (status, COUETTE_ENOMEM, "stress: out of memory");
      return NULL;
    }
  return p;
}

/* Segment A < B (channel coordinates from the lower wall, 0 .. Ly) with
 * weights WX, WY per unit length, onto the stripes it overlaps. */
static void
spread (observe_stress *p, double a, double b, double wx, double wy)
{
  double *c = p->pending + P_STRIPES;
  double lo = fmax (a, 0.0), hi = fmin (b, p->ly);
  if (!(hi > lo))
    return;
  size_t k = (size_t) fmin (floor (lo / p->grid.width), (double) (p->grid.n - 1));
  for (; k < p->grid.n; k++)
    {
      double s0 = (double) k * p->grid.width, s1 = s0 + p->grid.width;
      if (s0 >= hi)
        break;
      double len = fmin (hi, s1) - fmax (lo, s0);
      if (len > 0.0)
        {
          c[2 * k] += wx * len;
          c[2 * k + 1] += wy * len;
        }
    }
}

static void
transfer (void *ctx, double y_from, double y_to, double jx, double jy)
{
  observe_stress *p = ctx;
  double sign = y_to > y_from ? 1.0 : -1.0;
  double a = fmin (y_from, y_to) + p->ly / 2.0, b = fmax (y_from, y_to) + p->ly / 2.0;
  /* a periodic box: the segment's parts past either end are those of the
   * image the collision's other disk sits in */
  if (p->periodic_y)
    {
      double shift = p->ly * floor (a / p->ly);
      a -= shift;
      b -= shift;
      spread (p, a - p->ly, b - p->ly, sign * jx, sign * jy);
    }
  spread (p, a, b, sign * jx, sign * jy);
}

static void
read_impulse (const couette_tally *tally, double *imp)
{
  for (int w = 0; w < 2; w++)
    {
      imp[2 * w] = tally->wall_impulse[w][0];
      imp[2 * w + 1] = tally->wall_impulse[w][1];
    }
}

static int
row_sample (void *o, const couette_frame *f, const couette_tally *tally, size_t sample,
            couette_status *status)
{
  observe_stress *p = o;
  size_t b = observe_blocks_of (&p->layout, sample);
  double *block = p->blocks + b * B_N, *stripes = p->stripes + b * p->grid.n * S_N;
  double imp[4];
  read_impulse (tally, imp);
  p->mass = f->mass;
  block[B_SAMPLES] += 1.0;
  for (size_t i = 0; i < f->n; i++)
    {
      double *s = stripes + observe_stripe_at (&p->grid, f->y[i]) * S_N;
      s[S_COUNT] += 1.0;
      s[S_VX] += f->vx[i];
      s[S_VY] += f->vy[i];
      s[S_VXVY] += f->vx[i] * f->vy[i];
      s[S_VY2] += f->vy[i] * f->vy[i];
    }
  double *c = p->pending + P_STRIPES;
  if (p->pending[P_HAVE])
    {
      block[B_DT] += f->t - p->pending[P_T];
      for (int k = 0; k < 4; k++)
        block[B_IMP + k] += imp[k] - p->pending[P_IMP + k];
      for (size_t k = 0; k < p->grid.n; k++)
        {
          stripes[k * S_N + S_CXY] += c[2 * k];
          stripes[k * S_N + S_CYY] += c[2 * k + 1];
        }
    }
  for (size_t k = 0; k < 2 * p->grid.n; k++)
    c[k] = 0.0;
  p->pending[P_HAVE] = 1.0;
  p->pending[P_T] = f->t;
  for (int k = 0; k < 4; k++)
    p->pending[P_IMP + k] = imp[k];
  return 0;
}

static int
row_restart (void *o, couette_status *status)
{
  ((observe_stress *) o)->pending[P_HAVE] = 0.0;
  return 0;
}

/* The estimates of stripe sums S over N samples and time DT. */
static void
stripe_estimates (const observe_stress *p, const double *s, double n, double dt, double *e)
{
  double count = s[S_COUNT], per_area = p->lx * p->grid.width;
  double kxy = NAN, kyy = NAN;
  if (count > 0 && n > 0)
    {
      kxy = p->mass * (s[S_VXVY] - s[S_VX] * s[S_VY] / count) / (n * per_area);
      kyy = p->mass * (s[S_VY2] - s[S_VY] * s[S_VY] / count) / (n * per_area);
    }
  else if (n > 0)
    kxy = kyy = 0.0;    /* no disk in the stripe: no kinetic flux */
  e[E_PXY_KIN] = kxy;
  e[E_PYY_KIN] = kyy;
  e[E_PXY_COLL] = dt > 0 ? s[S_CXY] / (dt * per_area) : NAN;
  e[E_PYY_COLL] = dt > 0 ? s[S_CYY] / (dt * per_area) : NAN;
  e[E_PXY] = e[E_PXY_KIN] + e[E_PXY_COLL];
  e[E_PYY] = e[E_PYY_KIN] + e[E_PYY_COLL];
}

static void
wall_estimates (const observe_stress *p, const double *b, double *e)
{
  double per = b[B_DT] * p->lx;
  for (int w = 0; w < 2; w++)
    {
      double sign = w == TALLY_LOWER ? 1.0 : -1.0;
      e[W_PXY * 2 + w] = per > 0 ? sign * b[B_IMP + 2 * w] / per : NAN;
      e[W_PYY * 2 + w] = per > 0 ? sign * b[B_IMP + 2 * w + 1] / per : NAN;
    }
}

/* NAME, NAME_err, NAME_err_tau, NAME_err_converged, N values each. */
static int
store_with_errors (const couette_store *store, const char *name, const double *v,
                   const observe_error *err, size_t n, double *column,
                   couette_status *status)
{
  static const char *const suffix[3] = { "_err", "_err_tau", "_err_converged" };
  int rc = store_vector (store, name, v, n, status);
  for (int q = 0; q < 3 && !rc; q++)
    {
      char full[48];
      for (size_t i = 0; i < n; i++)
        column[i] = q == 0 ? err[i].err : q == 1 ? err[i].tau : err[i].converged;
      snprintf (full, sizeof full, "%s%s", name, suffix[q]);
      rc = store_vector (store, full, column, n, status);
    }
  return rc;
}

static int
row_write (void *o, h5out *out, const couette_store *store, couette_status *status)
{
  const observe_stress *p = o;
  size_t ns = p->grid.n, nb = p->layout.n_blocks;
  size_t n_est = ns * E_N + 2 * W_N;
  double *value = malloc (n_est * sizeof *value);
  double *per_block = malloc (nb * n_est * sizeof *per_block);
  observe_error *err = malloc (n_est * sizeof *err);
  double *column = malloc ((ns > 2 ? ns : 2) * sizeof *column);
  double *tmp = malloc (ns * sizeof *tmp);
  int rc = 0;
  if (!value || !per_block || !err || !column || !tmp)
    {
      rc = couette_fail (status, COUETTE_ENOMEM, "stress: out of memory");
      goto done;
    }
  double total_b[B_N] = { 0 };
  for (size_t b = 0; b < nb; b++)
    {
      const double *blk = p->blocks + b * B_N;
      for (int k = 0; k < B_N; k++)
        total_b[k] += blk[k];
      for (size_t i = 0; i < ns; i++)
        stripe_estimates (p, p->stripes + (b * ns + i) * S_N, blk[B_SAMPLES], blk[B_DT],
                          per_block + b * n_est + i * E_N);
      wall_estimates (p, blk, per_block + b * n_est + ns * E_N);
    }
  for (size_t i = 0; i < ns; i++)
    {
      double s[S_N] = { 0 };
      for (size_t b = 0; b < nb; b++)
        for (int k = 0; k < S_N; k++)
          s[k] += p->stripes[(b * ns + i) * S_N + k];
      stripe_estimates (p, s, total_b[B_SAMPLES], total_b[B_DT], value + i * E_N);
    }
  wall_estimates (p, total_b, value + ns * E_N);
  for (size_t k = 0; k < n_est && !rc; k++)
    rc = observe_blocks_error (per_block + k, nb, n_est, p->layout.block_len, err + k,
                               status);
  for (size_t i = 0; i < ns; i++)
    tmp[i] = -p->ly / 2.0 + ((double) i + 0.5) * p->grid.width;
  if (!rc)
    rc = store_vector (store, "y", tmp, ns, status);
  observe_error *e_col = malloc (ns * sizeof *e_col);
  if (!e_col && !rc)
    rc = couette_fail (status, COUETTE_ENOMEM, "stress: out of memory");
  for (int q = 0; q < E_N && !rc; q++)
    {
      for (size_t i = 0; i < ns; i++)
        {
          tmp[i] = value[i * E_N + q];
          e_col[i] = err[i * E_N + q];
        }
      rc = store_with_errors (store, stripe_names[q], tmp, e_col, ns, column, status);
    }
  free (e_col);
  for (int q = 0; q < W_N && !rc; q++)
    rc = store_with_errors (store, wall_names[q], value + ns * E_N + 2 * q,
                            err + ns * E_N + 2 * q, 2, column, status);
  if (!rc)
    rc = store_scalar (store, "stripe_width", p->grid.width, status);
done:
  free (value);
  free (per_block);
  free (err);
  free (column);
  free (tmp);
  return rc;
}

static int
row_save (const void *o, const couette_store *store, couette_status *status)
{
  const observe_stress *p = o;
  int rc = observe_checkpoint_put (store, "stress_stripes", p->stripes, stripes_len (p), status);
  if (!rc)
    rc = observe_checkpoint_put (store, "stress_blocks", p->blocks, blocks_len (p), status);
  if (!rc)
    rc = observe_checkpoint_put (store, "stress_pending", p->pending, pending_len (p), status);
  if (!rc)
    rc = observe_checkpoint_put (store, "stress_mass", &p->mass, 1, status);
  return rc;
}

static int
row_load (void *o, const couette_store *store, couette_status *status)
{
  observe_stress *p = o;
  int rc = observe_checkpoint_get (store, "stress_stripes", p->stripes, stripes_len (p), status);
  if (!rc)
    rc = observe_checkpoint_get (store, "stress_blocks", p->blocks, blocks_len (p), status);
  if (!rc)
    rc = observe_checkpoint_get (store, "stress_pending", p->pending, pending_len (p), status);
  if (!rc)
    rc = observe_checkpoint_get (store, "stress_mass", &p->mass, 1, status);
  return rc;
}

/* Fine-block sums added, as for the profiles (observe/type.h). */
static int
row_merge (void *to, const void *from, couette_status *status)
{
  observe_stress *dst = to;
  const observe_stress *src = from;
  if (dst->grid.n != src->grid.n || dst->layout.n_blocks != src->layout.n_blocks
      || dst->layout.block_len != src->layout.block_len)
    return couette_fail (status, COUETTE_EINVAL,
                         "stress: merging %zu stripes x %zu blocks into %zu x %zu",
                         src->grid.n, src->layout.n_blocks, dst->grid.n,
                         dst->layout.n_blocks);
  if (src->mass > 0)
    dst->mass = src->mass;
  for (size_t k = 0; k < stripes_len (src); k++)
    dst->stripes[k] += src->stripes[k];
  for (size_t k = 0; k < blocks_len (src); k++)
    dst->blocks[k] += src->blocks[k];
  return 0;
}

static int
row_alloc (const observe_setup *setup, void **o, couette_status *status)
{
  *o = NULL;
  if (setup->scene->stress
      && !(*o = stress_alloc (setup->scene, setup->layout, status)))
    return status ? status->code : COUETTE_ENOMEM;
  return 0;
}

static void
row_transfer (void *o, couette_transfer_hook *hook)
{
  hook->transfer = transfer;
  hook->ctx = o;
}

static void
row_free (void *o)
{
  stress_free (o);
}

const observe_type observe_stress_type = {
  "stress", OBSERVE_SAMPLE, row_alloc, row_sample, row_restart, row_write,
  NULL, row_save, row_load, row_merge, row_free, NULL, row_transfer
};
