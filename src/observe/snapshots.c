/* couette: snapshots of the whole state (Fig. 1 of the paper).
 *
 * observe.snapshots = S evenly spaced snapshots of a measurement of length
 * T, at t0 + k T / S, k = 0 .. S-1, written into the group /snapshots as
 * datasets t [S] and x, y, vx, vy, omega (with spins) [S, N], chunked by
 * snapshot and compressed.  x is folded into the box (0 <= x < Lx).
 * A run streams them into its output as they are taken (memory does not
 * grow with S, and checkpoints count them without copying them); an
 * ensemble's worker holds its member's in memory to hand them on.  */
#include <config.h>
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

typedef struct
{
  size_t count, n, taken;
  int rough;        /* the scene's disks have spins: omega is written */
  /* Snapshots FIRST .. TAKEN-1 held in memory, field by field
   * (data[field][snapshot - first][disk], room for CAPACITY): an
   * ensemble's worker holds all to hand them on, a resumed run those its
   * checkpoint kept.  A run streams the rest into its output. */
  size_t first, capacity;
  double *data[F_N];
  h5stream *stream;
} observe_snapshots;

static size_t
width (const observe_snapshots *s, int field)
{
  return field == F_T ? 1 : s->n;
}

/* Room in memory for ROWS snapshots from the first held one on. */
static int
hold (observe_snapshots *s, size_t rows, couette_status *status)
{
  if (s->data[F_T])
    return 0;
  for (int f = 0; f < F_N; f++)
    if (!(s->data[f] = malloc ((rows ? rows : 1) * width (s, f) * sizeof **s->data)))
      {
        for (int g = 0; g <= f; g++)
          free (s->data[g]), s->data[g] = NULL;
        return couette_fail (status, COUETTE_ENOMEM,
                             "snapshots: no memory for %zu snapshots of %zu disks",
                             rows, s->n);
      }
  s->capacity = rows;
  return 0;
}

static void
unhold (observe_snapshots *s)
{
  for (int f = 0; f < F_N; f++)
    free (s->data[f]), s->data[f] = NULL;
  s->capacity = 0;
}

static int
row_stream (void *o, h5out *out, couette_status *status)
{
  observe_snapshots *s = o;
  size_t widths[F_N] = { 0, s->n, s->n, s->n, s->n, s->n };
  int fields = s->rough ? F_N : F_OMEGA;
  size_t chunk = s->n < CHUNK_VALUES ? CHUNK_VALUES / s->n : 1;
  size_t held = s->data[F_T] ? s->taken - s->first : 0;
  s->stream = h5stream_open (out, "/snapshots", field_names, widths, fields,
                             s->taken - held, chunk, status);
  if (!s->stream)
    return couette_context (status, "snapshots: ");
  /* the held snapshots follow those in the file */
  int rc = 0;
  for (size_t k = 0; k < held && !rc; k++)
    {
      const double *row[F_N];
      for (int f = 0; f < F_N; f++)
        row[f] = s->data[f] + k * width (s, f);
      rc = h5stream_append (s->stream, row, status);
    }
  unhold (s);
  return rc;
}

static int
row_sample (void *o, const couette_frame *f, const couette_tally *tally, size_t sample,
            couette_status *status)
{
  observe_snapshots *s = o;
  if (s->taken >= s->count)
    return couette_fail (status, COUETTE_EINTERNAL,
                         "snapshots: all %zu snapshots already taken", s->count);
  if (f->n != s->n)
    return couette_fail (status, COUETTE_EINTERNAL,
                         "snapshots: frame of %zu disks, expected %zu", f->n, s->n);
  const double *row[F_N] = { &f->t, f->x, f->y, f->vx, f->vy, f->omega };
  int rc = s->stream ? h5stream_append (s->stream, row, status)
                     : hold (s, s->count, status);
  if (!rc && !s->stream)
    {
      size_t k = s->taken - s->first;
      for (int field = 0; field < F_N; field++)
        if (row[field])
          memcpy (s->data[field] + k * width (s, field), row[field],
                  width (s, field) * sizeof **s->data);
        else
          memset (s->data[field] + k * width (s, field), 0,
                  width (s, field) * sizeof **s->data);
    }
  s->taken += !rc;
  return rc;
}

static int
row_write (void *o, h5out *out, const couette_store *group, couette_status *status)
{
  observe_snapshots *s = o;
  int rc = s->stream ? 0 : row_stream (s, out, status);
  if (!rc)
    rc = h5stream_finish (s->stream, status);
  /* the output is closed after this: no dataset may stay open */
  h5stream_close (s->stream);
  s->stream = NULL;
  return rc;
}

/* Snapshots taken, how many of them are in the output's file and whether
 * they are streamed; the others (held, or pending in the stream: fewer
 * than a chunk) are saved, field by field. */
static int
row_save (const void *o, const couette_store *store, couette_status *status)
{
  const observe_snapshots *s = o;
  size_t first = s->stream ? h5stream_written (s->stream) : s->first;
  double meta[3] = { (double) s->taken, (double) first, s->stream != NULL };
  int rc = observe_checkpoint_put (store, "snapshots_taken", meta, 3, status);
  for (int f = 0; f < F_N && !rc; f++)
    {
      char name[32];
      snprintf (name, sizeof name, "snapshots_%s", field_names[f]);
      const double *rows = !s->stream ? s->data[f]
                           : f < (s->rough ? F_N : F_OMEGA) ? h5stream_pending (s->stream, f)
                           : NULL;
      rc = observe_checkpoint_put (store, name, rows,
                                   rows ? (s->taken - first) * width (s, f) : 0, status);
    }
  return rc;
}

static int
row_load (void *o, const couette_store *store, couette_status *status)
{
  observe_snapshots *s = o;
  double meta[3];
  int rc = observe_checkpoint_get (store, "snapshots_taken", meta, 3, status);
  if (rc)
    return rc;
  if (meta[0] > (double) s->count || meta[1] > meta[0])
    return couette_fail (status, COUETTE_EFORMAT,
                         "checkpoint: %g snapshots (%g in the output), this scene "
                         "allows %zu", meta[0], meta[1], s->count);
  unhold (s);
  s->taken = (size_t) meta[0];
  s->first = (size_t) meta[1];
  size_t held = s->taken - s->first;
  /* room for every snapshot while none is streamed (an ensemble's worker) */
  if ((rc = hold (s, meta[2] ? held : s->count, status)))
    return rc;
  for (int f = 0; f < F_N && !rc; f++)
    {
      char name[32];
      snprintf (name, sizeof name, "snapshots_%s", field_names[f]);
      long have = store->count (store->ctx, name, status);
      if (have == 0 && f == F_OMEGA)
        memset (s->data[f], 0, held * width (s, f) * sizeof **s->data);
      else
        rc = observe_checkpoint_get (store, name, s->data[f], held * width (s, f), status);
    }
  return rc;
}

static void
row_free (void *o)
{
  observe_snapshots *s = o;
  if (!s)
    return;
  h5stream_close (s->stream);
  unhold (s);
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
  if (dst->stream || src->stream || src->first)
    return couette_fail (status, COUETTE_EINTERNAL,
                         "snapshots: merging needs both in memory");
  int rc = hold (dst, dst->count, status);
  for (int f = 0; f < F_N && !rc; f++)
    memcpy (dst->data[f], src->data[f], src->taken * width (src, f) * sizeof **src->data);
  if (!rc)
    dst->taken = src->taken;
  return rc;
}

/* ---- the row (observe/type.h) ---- */

static int
row_alloc (const observe_setup *setup, void **o, couette_status *status)
{
  const couette_scene *s = setup->scene;
  *o = NULL;
  if (!s->snapshots)
    return 0;
  observe_snapshots *snap = couette_calloc (1, sizeof *snap, "snapshots", status);
  if (!snap)
    return status ? status->code : COUETTE_ENOMEM;
  snap->count = s->snapshots;
  snap->n = s->n;
  snap->rough = s->model != SCENE_MODEL_SMOOTH;
  *o = snap;
  return 0;
}

const observe_type observe_snapshots_type = {
  "snapshots", OBSERVE_SNAPSHOT, row_alloc, row_sample, NULL, row_write,
  NULL, row_save, row_load, row_merge, row_free, row_stream, NULL
};
