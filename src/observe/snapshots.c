/* couette: snapshots (see snapshots.h). */
#include <config.h>
#include "observe/snapshots.h"
#include "observe/type.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include "observe/checkpoint.h"

enum { F_X, F_Y, F_VX, F_VY, F_OMEGA, F_N };
static const char *const field_names[F_N] = { "x", "y", "vx", "vy", "omega" };

struct observe_snapshots
{
  size_t count, n, taken;
  double spins;     /* 1 when the frames carry spins */
  double *t;        /* [count] */
  double *data;     /* [snapshot][field][disk] */
};

observe_snapshots *
observe_snapshots_alloc (size_t count, size_t n, couette_status *status)
{
  observe_snapshots *s = calloc (1, sizeof *s);
  if (s)
    {
      s->count = count;
      s->n = n;
      s->t = malloc ((count ? count : 1) * sizeof *s->t);
      size_t len = count * F_N * n;
      s->data = malloc ((len ? len : 1) * sizeof *s->data);
    }
  if (!s || !s->t || !s->data)
    {
      observe_snapshots_free (s);
      couette_fail (status, COUETTE_ENOMEM,
                    "snapshots: no memory for %zu snapshots of %zu disks", count, n);
      return NULL;
    }
  return s;
}

int
observe_snapshots_take (observe_snapshots *s, const couette_frame *f, couette_status *status)
{
  if (s->taken >= s->count)
    return couette_fail (status, COUETTE_EINTERNAL,
                         "snapshots: all %zu snapshots already taken", s->count);
  if (f->n != s->n)
    return couette_fail (status, COUETTE_EINTERNAL,
                         "snapshots: frame of %zu disks, expected %zu", f->n, s->n);
  double *d = s->data + s->taken * F_N * s->n;
  memcpy (d + F_X * s->n, f->x, s->n * sizeof *d);
  memcpy (d + F_Y * s->n, f->y, s->n * sizeof *d);
  memcpy (d + F_VX * s->n, f->vx, s->n * sizeof *d);
  memcpy (d + F_VY * s->n, f->vy, s->n * sizeof *d);
  if (f->omega)
    memcpy (d + F_OMEGA * s->n, f->omega, s->n * sizeof *d);
  else
    memset (d + F_OMEGA * s->n, 0, s->n * sizeof *d);
  s->spins = f->omega != NULL;
  s->t[s->taken++] = f->t;
  return 0;
}

size_t
observe_snapshots_taken (const observe_snapshots *s)
{
  return s->taken;
}

int
observe_snapshots_write (const observe_snapshots *s, h5out *out, couette_status *status)
{
  int rc = 0;
  int fields = s->spins ? F_N : F_OMEGA;
  for (size_t k = 0; k < s->taken && !rc; k++)
    {
      char path[32];
      snprintf (path, sizeof path, "/snapshots/%06zu", k);
      couette_store *g = h5_store_create (out, path, status);
      if (!g)
        return status ? status->code : COUETTE_EIO;
      const double *d = s->data + k * F_N * s->n;
      rc = store_scalar (g, "t", s->t[k], status);
      for (int f = 0; f < fields && !rc; f++)
        rc = store_vector (g, field_names[f], d + f * s->n, s->n, status);
      h5_store_close (g);
    }
  return rc;
}

static int
row_save (const void *o, const couette_store *store, couette_status *status)
{
  const observe_snapshots *s = o;
  double meta[2] = { (double) s->taken, s->spins };
  int rc = observe_checkpoint_put (store, "snapshots_meta", meta, 2, status);
  if (!rc)
    rc = observe_checkpoint_put (store, "snapshots_t", s->t, s->taken, status);
  if (!rc)
    rc = observe_checkpoint_put (store, "snapshots_data", s->data, s->taken * F_N * s->n, status);
  return rc;
}

static int
row_load (void *o, const couette_store *store, couette_status *status)
{
  observe_snapshots *s = o;
  double meta[2];
  int rc = observe_checkpoint_get (store, "snapshots_meta", meta, 2, status);
  if (rc)
    return rc;
  if (meta[0] > (double) s->count)
    return couette_fail (status, COUETTE_EFORMAT,
                         "checkpoint: %g snapshots, this scene allows %zu",
                         meta[0], s->count);
  s->taken = (size_t) meta[0];
  s->spins = meta[1];
  rc = observe_checkpoint_get (store, "snapshots_t", s->t, s->taken, status);
  if (!rc)
    rc = observe_checkpoint_get (store, "snapshots_data", s->data, s->taken * F_N * s->n, status);
  return rc;
}

void
observe_snapshots_free (observe_snapshots *s)
{
  if (!s)
    return;
  free (s->t);
  free (s->data);
  free (s);
}

/* ---- merging ensemble members (see observe/type.h) ---- */

static int
row_merge (void *to, const void *from, couette_status *status)
{
  observe_snapshots *dst = to;
  const observe_snapshots *src = from;
  if (dst->count != src->count || dst->n != src->n)
    return couette_fail (status, COUETTE_EINVAL,
                         "snapshots: merging %zu of %zu disks into %zu of %zu",
                         src->count, src->n, dst->count, dst->n);
  if (dst->taken > 0 || src->taken == 0)
    return 0;
  memcpy (dst->t, src->t, src->taken * sizeof *src->t);
  memcpy (dst->data, src->data, src->taken * F_N * src->n * sizeof *src->data);
  dst->taken = src->taken;
  dst->spins = src->spins;
  return 0;
}

/* ---- the row (observe/type.h) ---- */

static int
row_alloc (const observe_setup *setup, void **o, couette_status *status)
{
  const couette_scene *s = setup->scene;
  *o = NULL;
  if (s->snapshots && !(*o = observe_snapshots_alloc (s->snapshots, s->n, status)))
    return status ? status->code : COUETTE_ENOMEM;
  return 0;
}

static int
row_sample (void *o, const couette_frame *frame, const couette_tally *tally, size_t sample,
            couette_status *status)
{
  return observe_snapshots_take (o, frame, status);
}

static int
row_write (void *o, h5out *out, const couette_store *group, couette_status *status)
{
  return observe_snapshots_write (o, out, status);
}

static void
row_free (void *o)
{
  observe_snapshots_free (o);
}

const observe_type observe_snapshots_type = {
  "snapshots", OBSERVE_SNAPSHOT, row_alloc, row_sample, NULL, row_write,
  NULL, row_save, row_load, row_merge, row_free, NULL
};
