/* couette: profiles across the channel (see profiles.h). */
#include <config.h>
#include "observe/profiles.h"
#include "observe/type.h"

#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include "observe/checkpoint.h"
#include "observe/stripes.h"

/* The sums kept per block and stripe. */
enum { S_COUNT, S_VX, S_VX2, S_VY, S_VY2, S_W, S_W2, S_N };

struct observe_profiles
{
  double lx, ly, width;
  size_t n_stripes;
  observe_block_layout layout;
  /* meta: [0] has spins, [1 + b] samples in block b */
  double *meta;
  double *sums;     /* [block][stripe][S_N] */
  double radius, mass, inertia;
};

static size_t
meta_len (const observe_profiles *p)
{
  return 1 + p->layout.n_blocks;
}

static size_t
sums_len (const observe_profiles *p)
{
  return p->layout.n_blocks * p->n_stripes * S_N;
}

static void
row_free (void *o)
{
  observe_profiles *p = o;
  if (!p)
    return;
  free (p->meta);
  free (p->sums);
  free (p);
}

observe_profiles *
observe_profiles_alloc (double lx, double ly, double width, observe_block_layout layout,
                couette_status *status)
{
  if (!(width > 0.0) || !(ly > 0.0))
    {
      couette_fail (status, COUETTE_EINVAL,
                    "profiles: stripe width %g in a channel %g wide: need both > 0",
                    width, ly);
      return NULL;
    }
  observe_profiles *p = calloc (1, sizeof *p);
  if (!p)
    {
      couette_fail (status, COUETTE_ENOMEM, "profiles: out of memory");
      return NULL;
    }
  p->lx = lx;
  p->ly = ly;
  observe_stripes st = observe_stripes_of (ly, width);
  p->n_stripes = st.n;
  p->width = st.width;
  p->layout = layout;
  p->meta = calloc (meta_len (p), sizeof *p->meta);
  p->sums = calloc (sums_len (p), sizeof *p->sums);
  if (!p->meta || !p->sums)
    {
      row_free (p);
      couette_fail (status, COUETTE_ENOMEM, "profiles: out of memory");
      return NULL;
    }
  return p;
}

size_t
observe_profiles_stripes (const observe_profiles *p)
{
  return p->n_stripes;
}

static size_t
stripe_of (const observe_profiles *p, double y)
{
  observe_stripes st = { p->ly, p->width, p->n_stripes };
  return observe_stripe_at (&st, y);
}

static int
row_sample (void *o, const couette_frame *f, const couette_tally *tally, size_t sample,
            couette_status *status)
{
  observe_profiles *p = o;
  size_t b = observe_blocks_of (&p->layout, sample);
  double *block = p->sums + b * p->n_stripes * S_N;

  p->meta[0] = f->omega != NULL;
  p->meta[1 + b] += 1.0;
  p->radius = f->radius;
  p->mass = f->mass;
  p->inertia = f->inertia;
  for (size_t i = 0; i < f->n; i++)
    {
      double *s = block + stripe_of (p, f->y[i]) * S_N;
      s[S_COUNT] += 1.0;
      s[S_VX] += f->vx[i];
      s[S_VX2] += f->vx[i] * f->vx[i];
      s[S_VY] += f->vy[i];
      s[S_VY2] += f->vy[i] * f->vy[i];
      if (f->omega)
        {
          s[S_W] += f->omega[i];
          s[S_W2] += f->omega[i] * f->omega[i];
        }
    }
  return 0;
}

enum { F_DENSITY, F_AREA, F_UX, F_TX, F_TY, F_TROT, F_N };
static const char *const field_names[F_N] =
  { "density", "area_fraction", "u_x", "T_x", "T_y", "T_rot" };

/* The fields of one stripe from its sums over SAMPLES frames; NAN where
 * the stripe held no disk. */
static void
fields_of (const observe_profiles *p, const double *s, double samples, double *out)
{
  double n = s[S_COUNT];
  out[F_DENSITY] = samples > 0 ? n / (samples * p->lx * p->width) : NAN;
  out[F_AREA] = out[F_DENSITY] * M_PI * p->radius * p->radius;
  if (n > 0)
    {
      double ux = s[S_VX] / n, uy = s[S_VY] / n, w = s[S_W] / n;
      out[F_UX] = ux;
      out[F_TX] = p->mass * (s[S_VX2] / n - ux * ux);
      out[F_TY] = p->mass * (s[S_VY2] / n - uy * uy);
      out[F_TROT] = p->inertia * (s[S_W2] / n - w * w);
    }
  else
    out[F_UX] = out[F_TX] = out[F_TY] = out[F_TROT] = NAN;
}

static int
row_write (void *o, h5out *out, const couette_store *store, couette_status *status)
{
  const observe_profiles *p = o;
  size_t ns = p->n_stripes, nb = p->layout.n_blocks;
  double *y = malloc (ns * sizeof *y);
  double *total = calloc (ns * F_N, sizeof *total);
  observe_error *err = malloc (ns * F_N * sizeof *err);
  double *per_block = malloc (nb * F_N * sizeof *per_block);
  double *column = malloc (ns * sizeof *column);
  int rc = 0;

  if (!y || !total || !err || !per_block || !column)
    {
      rc = couette_fail (status, COUETTE_ENOMEM, "profiles: out of memory");
      goto done;
    }
  double all_samples = 0.0;
  for (size_t b = 0; b < nb; b++)
    all_samples += p->meta[1 + b];
  for (size_t i = 0; i < ns && !rc; i++)
    {
      double s[S_N] = { 0 };
      y[i] = -p->ly / 2.0 + ((double) i + 0.5) * p->width;
      for (size_t b = 0; b < nb; b++)
        {
          const double *sb = p->sums + (b * ns + i) * S_N;
          for (int k = 0; k < S_N; k++)
            s[k] += sb[k];
          if (p->meta[1 + b] > 0)
            fields_of (p, sb, p->meta[1 + b], per_block + b * F_N);
          else
            for (int k = 0; k < F_N; k++)
              per_block[b * F_N + k] = NAN;
        }
      fields_of (p, s, all_samples, total + i * F_N);
      for (int k = 0; k < F_N && !rc; k++)
        rc = observe_blocks_error (per_block + k, nb, F_N, p->layout.block_len,
                                   err + i * F_N + k, status);
    }

  if (!rc)
    rc = store_vector (store, "y", y, ns, status);
  int fields = p->meta[0] ? F_N : F_TROT;   /* no T_rot without spins */
  for (int k = 0; k < fields && !rc; k++)
    {
      char name[32];
      for (size_t i = 0; i < ns; i++)
        column[i] = total[i * F_N + k];
      rc = store_vector (store, field_names[k], column, ns, status);
      for (size_t i = 0; i < ns; i++)
        column[i] = err[i * F_N + k].err;
      snprintf (name, sizeof name, "%s_err", field_names[k]);
      if (!rc)
        rc = store_vector (store, name, column, ns, status);
      for (size_t i = 0; i < ns; i++)
        column[i] = err[i * F_N + k].tau;
      snprintf (name, sizeof name, "%s_err_tau", field_names[k]);
      if (!rc)
        rc = store_vector (store, name, column, ns, status);
      for (size_t i = 0; i < ns; i++)
        column[i] = err[i * F_N + k].converged;
      snprintf (name, sizeof name, "%s_err_converged", field_names[k]);
      if (!rc)
        rc = store_vector (store, name, column, ns, status);
    }
  if (!rc)
    rc = store_scalar (store, "stripe_width", p->width, status);
  if (!rc)
    rc = store_int (store, "blocks", (long long) nb, status);

done:
  free (y);
  free (total);
  free (err);
  free (per_block);
  free (column);
  return rc;
}

/* Disk-weighted mean of (T_x + T_y)/2 over the stripes, from the sums of
 * blocks FIRST .. END - 1. */
static double
granular_temperature (const observe_profiles *p, size_t first, size_t end)
{
  double weighted = 0.0, disks = 0.0;
  for (size_t i = 0; i < p->n_stripes; i++)
    {
      double s[S_N] = { 0 }, f[F_N];
      for (size_t b = first; b < end; b++)
        for (int k = 0; k < S_N; k++)
          s[k] += p->sums[(b * p->n_stripes + i) * S_N + k];
      if (s[S_COUNT] == 0)
        continue;
      fields_of (p, s, 1.0, f);
      weighted += s[S_COUNT] * (f[F_TX] + f[F_TY]) / 2.0;
      disks += s[S_COUNT];
    }
  return disks > 0 ? weighted / disks : NAN;
}

static int
row_results (const void *o, const couette_store *results, couette_status *status)
{
  const observe_profiles *p = o;
  size_t nb = p->layout.n_blocks;
  double *per_block = malloc (nb * sizeof *per_block);
  if (!per_block)
    return couette_fail (status, COUETTE_ENOMEM, "profiles: out of memory");
  for (size_t b = 0; b < nb; b++)
    per_block[b] = granular_temperature (p, b, b + 1);
  observe_error e;
  int rc = observe_blocks_error (per_block, nb, 1, p->layout.block_len, &e, status);
  free (per_block);
  if (!rc)
    rc = store_scalar (results, "granular_temperature",
                       granular_temperature (p, 0, nb), status);
  if (!rc)
    rc = store_scalar (results, "granular_temperature_err", e.err, status);
  if (!rc)
    rc = store_scalar (results, "granular_temperature_err_tau", e.tau, status);
  if (!rc)
    rc = store_int (results, "granular_temperature_err_converged", e.converged, status);
  return rc;
}

static int
row_save (const void *o, const couette_store *store, couette_status *status)
{
  const observe_profiles *p = o;
  double frame[3] = { p->radius, p->mass, p->inertia };
  int rc = observe_checkpoint_put (store, "profiles_meta", p->meta, meta_len (p), status);
  if (!rc)
    rc = observe_checkpoint_put (store, "profiles_sums", p->sums, sums_len (p), status);
  if (!rc)
    rc = observe_checkpoint_put (store, "profiles_frame", frame, 3, status);
  return rc;
}

static int
row_load (void *o, const couette_store *store, couette_status *status)
{
  observe_profiles *p = o;
  double frame[3];
  int rc = observe_checkpoint_get (store, "profiles_meta", p->meta, meta_len (p), status);
  if (!rc)
    rc = observe_checkpoint_get (store, "profiles_sums", p->sums, sums_len (p), status);
  if (!rc)
    rc = observe_checkpoint_get (store, "profiles_frame", frame, 3, status);
  if (!rc)
    {
      p->radius = frame[0];
      p->mass = frame[1];
      p->inertia = frame[2];
    }
  return rc;
}

/* ---- merging ensemble members (see observe/type.h) ---- */

static int
row_merge (void *to, const void *from, couette_status *status)
{
  observe_profiles *dst = to;
  const observe_profiles *src = from;
  if (dst->n_stripes != src->n_stripes
      || dst->layout.n_blocks != src->layout.n_blocks
      || dst->layout.block_len != src->layout.block_len)
    return couette_fail (status, COUETTE_EINVAL,
                         "profiles: merging %zu stripes x %zu blocks into %zu x %zu",
                         src->n_stripes, src->layout.n_blocks, dst->n_stripes,
                         dst->layout.n_blocks);
  double had = 0.0;
  for (size_t b = 0; b < src->layout.n_blocks; b++)
    had += src->meta[1 + b];
  if (had > 0.0)
    {
      dst->meta[0] = src->meta[0] || dst->meta[0];
      dst->radius = src->radius;
      dst->mass = src->mass;
      dst->inertia = src->inertia;
    }
  for (size_t b = 0; b < src->layout.n_blocks; b++)
    dst->meta[1 + b] += src->meta[1 + b];
  for (size_t k = 0; k < sums_len (src); k++)
    dst->sums[k] += src->sums[k];
  return 0;
}

/* ---- the row (observe/type.h) ---- */

static int
row_alloc (const observe_setup *setup, void **o, couette_status *status)
{
  const couette_scene *s = setup->scene;
  *o = NULL;
  if (s->profiles
      && !(*o = observe_profiles_alloc (s->lx, s->ly, s->stripe_width_obs, setup->layout,
                                        status)))
    return status ? status->code : COUETTE_ENOMEM;
  return 0;
}

const observe_type observe_profiles_type = {
  "profiles", OBSERVE_SAMPLE, row_alloc, row_sample, NULL, row_write,
  row_results, row_save, row_load, row_merge, row_free, NULL, NULL
};
