/* couette: pressure tensor, temperature and collision rate (see pressure.h). */
#include <config.h>
#include "observe/pressure.h"
#include "observe/type.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include "observe/checkpoint.h"

/* Sums per block: over samples (kinetic) and over the intervals between
 * consecutive samples that end in the block (collisional). */
enum { B_SAMPLES, B_K, B_KE = B_K + 4, B_DT, B_VIR, B_COLL = B_VIR + 4,
       B_N };
/* The previous sample's time and tally. */
enum { P_HAVE, P_T, P_VIR, P_COLL = P_VIR + 4, P_N };

struct observe_pressure
{
  double area;
  int want_z;
  observe_block_layout layout;
  double n_disks;
  double *blocks;   /* [block][B_N] */
  double prev[P_N];
};

static void
row_free (void *o)
{
  observe_pressure *p = o;
  if (!p)
    return;
  free (p->blocks);
  free (p);
}

observe_pressure *
observe_pressure_alloc (double area, int want_z, observe_block_layout layout,
                couette_status *status)
{
  observe_pressure *p = calloc (1, sizeof *p);
  if (p)
    p->blocks = calloc (layout.n_blocks * B_N, sizeof *p->blocks);
  if (!p || !p->blocks)
    {
      row_free (p);
      couette_fail (status, COUETTE_ENOMEM, "pressure: out of memory");
      return NULL;
    }
  p->area = area;
  p->want_z = want_z;
  p->layout = layout;
  return p;
}

static int
row_sample (void *o, const couette_frame *f, const couette_tally *tally, size_t sample,
            couette_status *status)
{
  observe_pressure *p = o;
  double *b = p->blocks + observe_blocks_of (&p->layout, sample) * B_N;
  double vx = 0.0, vy = 0.0, k[4] = { 0 };
  for (size_t i = 0; i < f->n; i++)
    {
      vx += f->vx[i];
      vy += f->vy[i];
    }
  vx /= (double) f->n;
  vy /= (double) f->n;
  for (size_t i = 0; i < f->n; i++)
    {
      double cx = f->vx[i] - vx, cy = f->vy[i] - vy;
      k[0] += cx * cx;
      k[1] += cx * cy;
      k[3] += cy * cy;
    }
  k[2] = k[1];
  b[B_SAMPLES] += 1.0;
  for (int a = 0; a < 4; a++)
    b[B_K + a] += f->mass * k[a];
  b[B_KE] += f->mass * (k[0] + k[3]);
  p->n_disks = (double) f->n;

  if (p->prev[P_HAVE])
    {
      b[B_DT] += f->t - p->prev[P_T];
      for (int a = 0; a < 4; a++)
        b[B_VIR + a] += tally->virial[a] - p->prev[P_VIR + a];
      b[B_COLL] += (double) tally->collisions - p->prev[P_COLL];
    }
  p->prev[P_HAVE] = 1.0;
  p->prev[P_T] = f->t;
  for (int a = 0; a < 4; a++)
    p->prev[P_VIR + a] = tally->virial[a];
  p->prev[P_COLL] = (double) tally->collisions;
  return 0;
}

static int
row_restart (void *o, couette_status *status)
{
  observe_pressure *p = o;
  p->prev[P_HAVE] = 0.0;
  return 0;
}

/* The estimates of one set of sums S (a block, or the whole run). */
enum { E_P, E_T, E_RATE, E_Z, E_TENSOR, E_KIN = E_TENSOR + 4,
       E_COLL = E_KIN + 4, E_N = E_COLL + 4 };

static void
estimate (const observe_pressure *p, const double *s, double *e)
{
  double n = s[B_SAMPLES], dt = s[B_DT];
  for (int a = 0; a < 4; a++)
    {
      e[E_KIN + a] = n > 0 ? s[B_K + a] / (n * p->area) : NAN;
      e[E_COLL + a] = dt > 0 ? s[B_VIR + a] / (dt * p->area) : NAN;
      e[E_TENSOR + a] = e[E_KIN + a] + e[E_COLL + a];
    }
  e[E_P] = (e[E_TENSOR + 0] + e[E_TENSOR + 3]) / 2.0;
  e[E_T] = n > 0 ? s[B_KE] / (2.0 * n * p->n_disks) : NAN;
  e[E_RATE] = dt > 0 ? 2.0 * s[B_COLL] / (p->n_disks * dt) : NAN;
  e[E_Z] = e[E_P] * p->area / (p->n_disks * e[E_T]);
}

/* Whole-run estimates and their block errors. */
static int
estimates (const observe_pressure *p, double *value, observe_error *err,
           couette_status *status)
{
  size_t nb = p->layout.n_blocks;
  double total[B_N] = { 0 };
  double *per_block = malloc (nb * E_N * sizeof *per_block);
  if (!per_block)
    return couette_fail (status, COUETTE_ENOMEM, "pressure: out of memory");
  for (size_t b = 0; b < nb; b++)
    for (int k = 0; k < B_N; k++)
      total[k] += p->blocks[b * B_N + k];
  estimate (p, total, value);
  for (size_t b = 0; b < nb; b++)
    estimate (p, p->blocks + b * B_N, per_block + b * E_N);
  int rc = 0;
  for (int k = 0; k < E_N && !rc; k++)
    rc = observe_blocks_error (per_block + k, nb, E_N, p->layout.block_len,
                               err + k, status);
  free (per_block);
  return rc;
}

static int
row_write (void *o, h5out *out, const couette_store *store, couette_status *status)
{
  const observe_pressure *p = o;
  double v[E_N], e[4], tau[4], converged[4];
  observe_error err[E_N];
  int rc = estimates (p, v, err, status);
  for (int a = 0; a < 4; a++)
    {
      e[a] = err[E_TENSOR + a].err;
      tau[a] = err[E_TENSOR + a].tau;
      converged[a] = err[E_TENSOR + a].converged;
    }
  if (!rc)
    rc = store_matrix (store, "tensor", v + E_TENSOR, 2, 2, status);
  if (!rc)
    rc = store_matrix (store, "tensor_err", e, 2, 2, status);
  if (!rc)
    rc = store_matrix (store, "tensor_err_tau", tau, 2, 2, status);
  if (!rc)
    rc = store_matrix (store, "tensor_err_converged", converged, 2, 2, status);
  if (!rc)
    rc = store_matrix (store, "kinetic", v + E_KIN, 2, 2, status);
  if (!rc)
    rc = store_matrix (store, "collisional", v + E_COLL, 2, 2, status);
  if (!rc)
    rc = store_scalar (store, "area", p->area, status);
  return rc;
}

static int
row_results (const void *o, const couette_store *results, couette_status *status)
{
  const observe_pressure *p = o;
  static const struct { const char *name; int k; } out[] = {
    { "pressure", E_P },
    { "P_xx", E_TENSOR + 0 },
    { "P_xy", E_TENSOR + 1 },
    { "P_yy", E_TENSOR + 3 },
    { "temperature", E_T },
    { "collision_rate", E_RATE },
    { "Z", E_Z },
  };
  double v[E_N];
  observe_error e[E_N];
  int rc = estimates (p, v, e, status);
  for (size_t i = 0; i < sizeof out / sizeof *out && !rc; i++)
    {
      if (out[i].k == E_Z && !p->want_z)
        continue;
      char name[48];
      const observe_error *ei = e + out[i].k;
      rc = store_scalar (results, out[i].name, v[out[i].k], status);
      snprintf (name, sizeof name, "%s_err", out[i].name);
      if (!rc)
        rc = store_scalar (results, name, ei->err, status);
      snprintf (name, sizeof name, "%s_err_tau", out[i].name);
      if (!rc)
        rc = store_scalar (results, name, ei->tau, status);
      snprintf (name, sizeof name, "%s_err_converged", out[i].name);
      if (!rc)
        rc = store_int (results, name, ei->converged, status);
    }
  return rc;
}

static int
row_save (const void *o, const couette_store *store, couette_status *status)
{
  const observe_pressure *p = o;
  int rc = observe_checkpoint_put (store, "pressure_blocks", p->blocks,
                           p->layout.n_blocks * B_N, status);
  if (!rc)
    rc = observe_checkpoint_put (store, "pressure_prev", p->prev, P_N, status);
  if (!rc)
    rc = observe_checkpoint_put (store, "pressure_disks", &p->n_disks, 1, status);
  return rc;
}

static int
row_load (void *o, const couette_store *store, couette_status *status)
{
  observe_pressure *p = o;
  int rc = observe_checkpoint_get (store, "pressure_blocks", p->blocks,
                           p->layout.n_blocks * B_N, status);
  if (!rc)
    rc = observe_checkpoint_get (store, "pressure_prev", p->prev, P_N, status);
  if (!rc)
    rc = observe_checkpoint_get (store, "pressure_disks", &p->n_disks, 1, status);
  return rc;
}

/* ---- merging ensemble members (see observe/type.h) ---- */

static int
row_merge (void *to, const void *from, couette_status *status)
{
  observe_pressure *dst = to;
  const observe_pressure *src = from;
  if (dst->layout.n_blocks != src->layout.n_blocks
      || dst->layout.block_len != src->layout.block_len)
    return couette_fail (status, COUETTE_EINVAL,
                         "pressure: merging %zu blocks into %zu",
                         src->layout.n_blocks, dst->layout.n_blocks);
  for (size_t k = 0; k < src->layout.n_blocks * B_N; k++)
    dst->blocks[k] += src->blocks[k];
  if (src->n_disks > 0)
    dst->n_disks = src->n_disks;
  dst->prev[P_HAVE] = 0.0;      /* no collision interval spans the join */
  return 0;
}

/* ---- the row (observe/type.h) ---- */

static int
row_alloc (const observe_setup *setup, void **o, couette_status *status)
{
  const couette_scene *s = setup->scene;
  *o = NULL;
  if (s->pressure
      && !(*o = observe_pressure_alloc (scene_free_area (s), s->periodic == SCENE_PERIODIC_XY,
                                        setup->layout, status)))
    return status ? status->code : COUETTE_ENOMEM;
  return 0;
}

const observe_type observe_pressure_type = {
  "pressure", OBSERVE_SAMPLE, row_alloc, row_sample, row_restart, row_write,
  row_results, row_save, row_load, row_merge, row_free, NULL, NULL
};
