/* couette: snapshots (see snapshots.h). */
#include <config.h>
#include "observe/snapshots.h"
#include "observe/type.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include "observe/checkpoint.h"
#include "io/stream.h"

enum { F_T, F_X, F_Y, F_VX, F_VY, F_OMEGA, F_N };
static const char *const field_names[F_N] = { "t", "x", "y", "vx", "vy", "omega" };
/* Chunks of about 64 KiB: one snapshot of 8192 disks or more, several of
 * fewer. */
enum { CHUNK_VALUES = 8192 };

struct observe_snapshots
{
  size_t count, n, taken;
  int rough;        /* the scene's disks have spins: omega is written */
  /* Held in memory (an ensemble's worker, which hands them on) until
   * observe_snapshots_stream, or streamed into the output as taken.
   * data: [snapshot][field][disk], F_X .. F_OMEGA. */
  double *t, *data;
  h5stream *stream;
};

observe_snapshots *
observe_snapshots_alloc (size_t count, size_t n, int rough, couette_status *status)
{
  observe_snapshots *s = calloc (1, sizeof *s);
  if (!s)
    couette_fail (status, COUETTE_ENOMEM, "snapshots: out of memory");
  else
    {
      s->count = count;
      s->n = n;
      s->rough = rough;
    }
  return s;
}

/* Room in memory for every snapshot, made when the first one is kept. */
static int
hold (observe_snapshots *s, couette_status *status)
{
  if (s->data)
    return 0;
  size_t len = s->count * (F_N - 1) * s->n;
  s->t = malloc ((s->count ? s->count : 1) * sizeof *s->t);
  s->data = malloc ((len ? len : 1) * sizeof *s->data);
  if (!s->t || !s->data)
    {
      free (s->t);
      free (s->data);
      s->t = s->data = NULL;
      return couette_fail (status, COUETTE_ENOMEM,
                           "snapshots: no memory for %zu snapshots of %zu disks",
                           s->count, s->n);
    }
  return 0;
}

/* Snapshot K of memory as the rows of the stream's datasets. */
static void
held_row (const observe_snapshots *s, size_t k, const double *row[F_N])
{
  const double *d = s->data + k * (F_N - 1) * s->n;
  row[F_T] = s->t + k;
  for (int f = F_X; f < F_N; f++)
    row[f] = d + (f - F_X) * s->n;
}

int
observe_snapshots_stream (observe_snapshots *s, h5out *out, couette_status *status)
{
  size_t widths[F_N] = { 0, s->n, s->n, s->n, s->n, s->n };
  int fields = s->rough ? F_N : F_OMEGA;
  /* snapshots a checkpoint held in memory go into a new stream first */
  size_t held = s->data ? s->taken : 0;
  s->stream = h5stream_open (out, "/snapshots", field_names, widths, fields,
                             s->taken - held,
                             s->n < CHUNK_VALUES ? CHUNK_VALUES / s->n : 1, status);
  if (!s->stream)
    return couette_context (status, "snapshots: ");
  int rc = 0;
  for (size_t k = 0; k < held && !rc; k++)
    {
      const double *row[F_N];
      held_row (s, k, row);
      rc = h5stream_append (s->stream, row, 1, status);
    }
  free (s->t);
  free (s->data);
  s->t = s->data = NULL;
  return rc;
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
  if (s->stream)
    {
      const double *row[F_N] = { &f->t, f->x, f->y, f->vx, f->vy, f->omega };
      int rc = h5stream_append (s->stream, row, 1, status);
      s->taken += !rc;
      return rc;
    }
  int rc = hold (s, status);
  if (rc)
    return rc;
  double *d = s->data + s->taken * (F_N - 1) * s->n;
  const double *from[F_N] = { NULL, f->x, f->y, f->vx, f->vy, f->omega };
  for (int k = F_X; k < F_N; k++)
    if (from[k])
      memcpy (d + (k - F_X) * s->n, from[k], s->n * sizeof *d);
    else
      memset (d + (k - F_X) * s->n, 0, s->n * sizeof *d);
  s->t[s->taken++] = f->t;
  return 0;
}

size_t
observe_snapshots_taken (const observe_snapshots *s)
{
  return s->taken;
}

int
observe_snapshots_write (observe_snapshots *s, h5out *out, couette_status *status)
{
  int rc = s->stream ? 0 : observe_snapshots_stream (s, out, status);
  /* the output is closed after this: no dataset may stay open */
  h5stream_close (s->stream);
  s->stream = NULL;
  return rc;
}

/* meta: snapshots taken, 1 if they are in the output's stream */
static int
row_save (const void *o, const couette_store *store, couette_status *status)
{
  const observe_snapshots *s = o;
  size_t held = s->stream ? 0 : s->taken;
  double meta[2] = { (double) s->taken, s->stream != NULL };
  int rc = observe_checkpoint_put (store, "snapshots_taken", meta, 2, status);
  if (!rc)
    rc = observe_checkpoint_put (store, "snapshots_t", s->t, held, status);
  if (!rc)
    rc = observe_checkpoint_put (store, "snapshots_data", s->data,
                                 held * (F_N - 1) * s->n, status);
  return rc;
}

static int
row_load (void *o, const couette_store *store, couette_status *status)
{
  observe_snapshots *s = o;
  double meta[2];
  int rc = observe_checkpoint_get (store, "snapshots_taken", meta, 2, status);
  if (rc)
    return rc;
  if (meta[0] > (double) s->count)
    return couette_fail (status, COUETTE_EFORMAT,
                         "checkpoint: %g snapshots, this scene allows %zu",
                         meta[0], s->count);
  s->taken = (size_t) meta[0];
  size_t held = meta[1] ? 0 : s->taken;
  if (held && (rc = hold (s, status)))
    return rc;
  rc = observe_checkpoint_get (store, "snapshots_t", s->t, held, status);
  if (!rc)
    rc = observe_checkpoint_get (store, "snapshots_data", s->data,
                                 held * (F_N - 1) * s->n, status);
  return rc;
}

void
observe_snapshots_free (observe_snapshots *s)
{
  if (!s)
    return;
  h5stream_close (s->stream);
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
  if (dst->stream || !src->data)
    return couette_fail (status, COUETTE_EINTERNAL,
                         "snapshots: merging needs both in memory");
  int rc = hold (dst, status);
  if (rc)
    return rc;
  memcpy (dst->t, src->t, src->taken * sizeof *src->t);
  memcpy (dst->data, src->data, src->taken * (F_N - 1) * src->n * sizeof *src->data);
  dst->taken = src->taken;
  return 0;
}

/* ---- the row (observe/type.h) ---- */

static int
row_alloc (const observe_setup *setup, void **o, couette_status *status)
{
  const couette_scene *s = setup->scene;
  *o = NULL;
  if (s->snapshots
      && !(*o = observe_snapshots_alloc (s->snapshots, s->n,
                                         s->model != SCENE_MODEL_SMOOTH, status)))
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

static int
row_stream (void *o, h5out *out, couette_status *status)
{
  return observe_snapshots_stream (o, out, status);
}

static void
row_free (void *o)
{
  observe_snapshots_free (o);
}

const observe_type observe_snapshots_type = {
  "snapshots", OBSERVE_SNAPSHOT, row_alloc, row_sample, NULL, row_write,
  NULL, row_save, row_load, row_merge, row_free, row_stream
};
