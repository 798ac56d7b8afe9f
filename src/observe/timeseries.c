/* couette: time series of the whole system (see timeseries.h). */
#include <config.h>
#include "observe/timeseries.h"
#include "observe/type.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include "observe/blocks.h"
#include "observe/checkpoint.h"
#include "io/stream.h"

enum { C_T, C_MEAN_Y, C_ASYM, C_DN, C_ETRANS, C_EROT, C_PIN, C_PDISS,
       C_MEAN_VX, C_N };
static const char *const column_names[C_N] =
  { "t", "mean_y", "asymmetry", "dn", "e_trans", "e_rot", "power_in",
    "power_dissipated", "mean_vx" };

/* Rows per chunk of the streamed datasets: 8 KiB each. */
enum { CHUNK_ROWS = 1024 };

/* The tally values a power is a difference of. */
enum { P_HAVE, P_T, P_WORK, P_DISS, P_N };

enum { N_WANTED = 4 };
typedef struct
{
  double mean;
  observe_error err;
} summary;

struct observe_timeseries
{
  double ly;
  size_t rows, capacity, expected;
  /* rows FIRST .. ROWS-1 held in memory, [row][C_N] (made when needed):
   * all of them in an ensemble's worker, those a checkpoint kept in a
   * resumed run until it streams them */
  size_t first;
  double *data;
  h5stream *stream;      /* the rows in the output (row_stream) */
  double prev[P_N];      /* the previous row's time and tally */
  summary summary[N_WANTED];  /* the results, once the rows are written */
  int summarized;
};

observe_timeseries *
observe_timeseries_alloc (double ly, size_t expected_rows, couette_status *status)
{
  observe_timeseries *ts = calloc (1, sizeof *ts);
  if (!ts)
    {
      couette_fail (status, COUETTE_ENOMEM, "timeseries: out of memory");
      return NULL;
    }
  ts->ly = ly;
  ts->expected = expected_rows > 0 ? expected_rows : 1;
  return ts;
}

static int
grow (observe_timeseries *ts, size_t rows, couette_status *status)
{
  if (rows <= ts->capacity && ts->data)
    return 0;
  size_t cap = ts->capacity ? ts->capacity : ts->expected;
  while (cap < rows)
    cap *= 2;
  double *d = realloc (ts->data, cap * C_N * sizeof *d);
  if (!d)
    return couette_fail (status, COUETTE_ENOMEM, "timeseries: out of memory");
  ts->data = d;
  ts->capacity = cap;
  return 0;
}

static int
row_sample (void *o, const couette_frame *f, const couette_tally *tally, size_t sample,
            couette_status *status)
{
  observe_timeseries *ts = o;
  double streamed[C_N];
  int rc = ts->stream ? 0 : grow (ts, ts->rows - ts->first + 1, status);
  if (rc)
    return rc;
  double *row = ts->stream ? streamed : ts->data + (ts->rows - ts->first) * C_N;
  double sum_y = 0.0, sum_vx = 0.0, e_trans = 0.0, e_rot = 0.0;
  long dn = 0;
  for (size_t i = 0; i < f->n; i++)
    {
      sum_y += f->y[i];
      sum_vx += f->vx[i];
      dn += (f->y[i] > 0.0) - (f->y[i] < 0.0);
      e_trans += f->vx[i] * f->vx[i] + f->vy[i] * f->vy[i];
      if (f->omega)
        e_rot += f->omega[i] * f->omega[i];
    }
  double work = tally->wall_work[TALLY_LOWER] + tally->wall_work[TALLY_UPPER];
  row[C_T] = f->t;
  row[C_MEAN_Y] = f->n ? sum_y / (double) f->n : NAN;
  row[C_ASYM] = row[C_MEAN_Y] / (ts->ly / 2.0);
  row[C_DN] = (double) dn;
  row[C_MEAN_VX] = f->n ? sum_vx / (double) f->n : NAN;
  row[C_ETRANS] = 0.5 * f->mass * e_trans;
  row[C_EROT] = 0.5 * f->inertia * e_rot;
  if (ts->prev[P_HAVE] && f->t > ts->prev[P_T])
    {
      double dt = f->t - ts->prev[P_T];
      row[C_PIN] = (work - ts->prev[P_WORK]) / dt;
      row[C_PDISS] = (tally->dissipated - ts->prev[P_DISS]) / dt;
    }
  else
    row[C_PIN] = row[C_PDISS] = NAN;
  ts->prev[P_HAVE] = 1.0;
  ts->prev[P_T] = f->t;
  ts->prev[P_WORK] = work;
  ts->prev[P_DISS] = tally->dissipated;
  if (ts->stream)
    {
      const double *columns[C_N];
      for (int c = 0; c < C_N; c++)
        columns[c] = row + c;
      if ((rc = h5stream_append (ts->stream, columns, status)))
        return rc;
    }
  ts->rows++;
  return 0;
}

static int
row_stream (void *o, h5out *out, couette_status *status)
{
  observe_timeseries *ts = o;
  static const size_t widths[C_N];
  /* the rows held in memory follow those in the file */
  size_t held = ts->rows - ts->first;
  ts->stream = h5stream_open (out, "/timeseries", column_names, widths, C_N,
                              ts->first, CHUNK_ROWS, status);
  if (!ts->stream)
    return couette_context (status, "timeseries: ");
  int rc = 0;
  for (size_t r = 0; r < held && !rc; r++)
    {
      const double *columns[C_N];
      for (int c = 0; c < C_N; c++)
        columns[c] = ts->data + r * C_N + c;
      rc = h5stream_append (ts->stream, columns, status);
    }
  free (ts->data);
  ts->data = NULL;
  ts->capacity = 0;
  return rc;
}

static int
row_restart (void *o, couette_status *status)
{
  observe_timeseries *ts = o;
  ts->prev[P_HAVE] = 0.0;
  return 0;
}

/* Mean of column C over the rows where it is finite, and its error by the
 * blocking analysis of those rows (each row its own block: the series is
 * kept whole anyway). */
static int
column_mean (const double *column, size_t rows, size_t stride, double *mean,
             observe_error *err, couette_status *status)
{
  double total = 0.0, n = 0.0;
  for (size_t r = 0; r < rows; r++)
    {
      double v = column[r * stride];
      if (!isfinite (v))
        continue;
      total += v;
      n += 1.0;
    }
  *mean = n > 0 ? total / n : NAN;
  return observe_blocks_error (column, rows, stride, 1, err, status);
}

/* The columns with results, and each one's mean and error. */
static const int wanted[N_WANTED] = { C_ASYM, C_PIN, C_PDISS, C_ETRANS };

static int
summarize (const observe_timeseries *ts, summary out[N_WANTED], couette_status *status)
{
  /* streamed rows are read back one column at a time */
  double *back = ts->stream ? malloc ((ts->rows ? ts->rows : 1) * sizeof *back) : NULL;
  int rc = ts->stream && !back
           ? couette_fail (status, COUETTE_ENOMEM, "timeseries: out of memory") : 0;
  for (size_t k = 0; k < N_WANTED && !rc; k++)
    if (back)
      rc = h5stream_read (ts->stream, (size_t) wanted[k], back, status)
           || column_mean (back, ts->rows, 1, &out[k].mean, &out[k].err, status);
    else
      rc = column_mean (ts->data + wanted[k], ts->rows, C_N, &out[k].mean, &out[k].err,
                        status);
  free (back);
  return rc ? status->code : 0;
}

static int
row_write (void *o, h5out *out, const couette_store *group, couette_status *status)
{
  observe_timeseries *ts = o;
  int rc = ts->stream ? 0 : row_stream (ts, out, status);
  if (!rc)
    rc = h5stream_finish (ts->stream, status);
  if (!rc && !(rc = summarize (ts, ts->summary, status)))
    ts->summarized = 1;
  /* the output is closed after this: no dataset may stay open */
  h5stream_close (ts->stream);
  ts->stream = NULL;
  return rc;
}

static int
row_results (const void *o, const couette_store *results, couette_status *status)
{
  const observe_timeseries *ts = o;
  summary computed[N_WANTED];
  const summary *sum = ts->summarized ? ts->summary : computed;
  int rc = ts->summarized ? 0 : summarize (ts, computed, status);
  for (size_t k = 0; k < N_WANTED && !rc; k++)
    {
      char name[48];
      const char *column = column_names[wanted[k]];
      rc = store_scalar (results, column, sum[k].mean, status);
      snprintf (name, sizeof name, "%s_err", column);
      if (!rc)
        rc = store_scalar (results, name, sum[k].err.err, status);
      snprintf (name, sizeof name, "%s_err_tau", column);
      if (!rc)
        rc = store_scalar (results, name, sum[k].err.tau, status);
      snprintf (name, sizeof name, "%s_err_converged", column);
      if (!rc)
        rc = store_int (results, name, sum[k].err.converged, status);
    }
  return rc;
}

/* The rows in the output's file (timeseries_streamed) and the others,
 * held or pending in the stream (fewer than a chunk). */
static int
row_save (const void *o, const couette_store *store, couette_status *status)
{
  const observe_timeseries *ts = o;
  size_t first = ts->stream ? h5stream_written (ts->stream) : ts->first;
  size_t held = ts->rows - first;
  double *rows = ts->stream ? malloc ((held ? held : 1) * C_N * sizeof *rows) : ts->data;
  if (!rows)
    return couette_fail (status, COUETTE_ENOMEM, "timeseries: out of memory");
  for (size_t r = 0; ts->stream && r < held; r++)
    for (int c = 0; c < C_N; c++)
      rows[r * C_N + c] = h5stream_pending (ts->stream, (size_t) c)[r];
  double streamed = (double) first;
  int rc = observe_checkpoint_put (store, "timeseries_rows", rows, held * C_N, status);
  if (!rc)
    rc = observe_checkpoint_put (store, "timeseries_streamed", &streamed, 1, status);
  if (!rc)
    rc = observe_checkpoint_put (store, "timeseries_prev", ts->prev, P_N, status);
  if (ts->stream)
    free (rows);
  return rc;
}

static int
row_load (void *o, const couette_store *store, couette_status *status)
{
  observe_timeseries *ts = o;
  double *data, streamed;
  size_t n;
  int rc = observe_checkpoint_get (store, "timeseries_streamed", &streamed, 1, status);
  if (rc || (rc = observe_checkpoint_get_alloc (store, "timeseries_rows", &data, &n, status)))
    return rc;
  ts->first = (size_t) streamed;
  ts->rows = ts->first;
  if (n % C_N || (n && (rc = grow (ts, n / C_N, status))))
    {
      free (data);
      return rc ? rc : couette_fail (status, COUETTE_EFORMAT,
                                     "checkpoint: timeseries_rows has %zu values, "
                                     "not a multiple of %d", n, C_N);
    }
  if (n)
    memcpy (ts->data, data, n * sizeof *data);
  ts->rows += n / C_N;
  free (data);
  return observe_checkpoint_get (store, "timeseries_prev", ts->prev, P_N, status);
}

static void
row_free (void *o)
{
  observe_timeseries *ts = o;
  if (!ts)
    return;
  h5stream_close (ts->stream);
  free (ts->data);
  free (ts);
}

/* ---- merging ensemble members (see observe/type.h) ---- */

static int
row_merge (void *to, const void *from, couette_status *status)
{
  observe_timeseries *dst = to;
  const observe_timeseries *src = from;
  if (dst->stream || src->stream)
    return couette_fail (status, COUETTE_EINTERNAL,
                         "timeseries: merging needs both in memory");
  int rc = grow (dst, dst->rows + src->rows, status);
  if (rc)
    return rc;
  memcpy (dst->data + dst->rows * C_N, src->data, src->rows * C_N * sizeof *src->data);
  dst->rows += src->rows;
  dst->prev[P_HAVE] = 0.0;      /* no power interval spans the join */
  return 0;
}

/* ---- the row (observe/type.h) ---- */

static int
row_alloc (const observe_setup *setup, void **o, couette_status *status)
{
  *o = NULL;
  if (setup->rows
      && !(*o = observe_timeseries_alloc (setup->scene->ly, setup->rows * setup->members,
                                          status)))
    return status ? status->code : COUETTE_ENOMEM;
  return 0;
}

const observe_type observe_timeseries_type = {
  "timeseries", OBSERVE_SERIES, row_alloc, row_sample, row_restart, row_write,
  row_results, row_save, row_load, row_merge, row_free, row_stream, NULL
};
