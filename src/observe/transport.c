/* couette: MSD and VACF of the disks (see transport.h). */
#include <config.h>
#include "observe/transport.h"
#include "observe/type.h"
#include "observe/schedule.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>
#include <gsl/gsl_fit.h>
#include "observe/checkpoint.h"
#include "diffusion/corr.h"
#include "diffusion/msd.h"

/* Per disk and sample: unwrapped x, y, the velocity and the stripe. */
enum { T_X, T_Y, T_VX, T_VY, T_STRIPE, T_N };

/* Accumulated sums per lag. */
enum { A_PAIRS, A_DX, A_DX2, A_DY2, A_CX, A_CY, A_N };
/* Per stripe and lag. */
enum { SA_PAIRS, SA_CX, SA_CY, SA_N };
/* Over members, per lag: the number of members that reached the lag and
 * sums of their own means f_m (and squares, and one cross term), for
 * errors from the spread between independent members. */
enum { X_COUNT, X_DX2, X_DX2_SQ, X_DX, X_DX_SQ, X_DX2_DX, X_DY2, X_DY2_SQ,
       X_CX, X_CX_SQ, X_CY, X_CY_SQ, X_N };

struct observe_transport
{
  observe_transport_config c;
  size_t n_stripes;
  double stripe_w;
  size_t taken;        /* samples of the current member */
  double members;      /* members folded in */
  double *traj;        /* [sample][disk][T_N] */
  double *acc;         /* [A_N][lag] */
  double *member;      /* [A_N][lag]: the current member's part of acc */
  double *spread;      /* [X_N][lag] */
  double *stripe_acc;  /* [SA_N][stripe][lag] */
  double *series, *out, *work; /* per-disk scratch, length samples */
  /* per-stripe scratch */
  double *s_count, *s_v0, *s_v, *s_pxx, *s_pyy;
};

static void
row_free (void *o)
{
  observe_transport *tr = o;
  if (!tr)
    return;
  free (tr->traj);
  free (tr->acc);
  free (tr->member);
  free (tr->spread);
  free (tr->stripe_acc);
  free (tr->series);
  free (tr->out);
  free (tr->work);
  free (tr->s_count);
  free (tr->s_v0);
  free (tr->s_v);
  free (tr->s_pxx);
  free (tr->s_pyy);
  free (tr);
}

observe_transport *
observe_transport_alloc (const observe_transport_config *c, couette_status *status)
{
  if (c->samples < 1 || c->lags < 1 || !(c->dt > 0.0))
    {
      couette_fail (status, COUETTE_EINVAL,
                    "transport: %zu samples, %zu lags, sample interval %g: "
                    "need >= 1, >= 1, > 0", c->samples, c->lags, c->dt);
      return NULL;
    }
  observe_transport *tr = calloc (1, sizeof *tr);
  if (!tr)
    goto nomem;
  tr->c = *c;
  if (tr->c.lags > tr->c.samples)
    tr->c.lags = tr->c.samples;
  if (c->vacf && c->stripe_width > 0.0)
    {
      long ns = lround (c->ly / c->stripe_width);
      tr->n_stripes = ns < 1 ? 1 : (size_t) ns;
      tr->stripe_w = c->ly / (double) tr->n_stripes;
    }
  size_t m = tr->c.samples, L = tr->c.lags, ns = tr->n_stripes;
  tr->traj = malloc (m * c->n * T_N * sizeof *tr->traj);
  tr->acc = calloc (A_N * L, sizeof *tr->acc);
  tr->member = calloc (A_N * L, sizeof *tr->member);
  tr->spread = calloc (X_N * L, sizeof *tr->spread);
  tr->stripe_acc = calloc (SA_N * (ns ? ns : 1) * L, sizeof *tr->stripe_acc);
  tr->series = malloc (m * sizeof *tr->series);
  tr->out = malloc (m * sizeof *tr->out);
  tr->work = malloc (m * sizeof *tr->work);
  size_t nss = ns ? ns : 1;
  tr->s_count = malloc (nss * sizeof (double));
  tr->s_v0 = malloc (nss * sizeof (double));
  tr->s_v = malloc (nss * sizeof (double));
  tr->s_pxx = malloc (nss * sizeof (double));
  tr->s_pyy = malloc (nss * sizeof (double));
  if (!tr->traj || !tr->acc || !tr->member || !tr->spread || !tr->stripe_acc || !tr->series || !tr->out
      || !tr->work || !tr->s_count || !tr->s_v0 || !tr->s_v || !tr->s_pxx
      || !tr->s_pyy)
    goto nomem;
  return tr;

nomem:
  row_free (tr);
  couette_fail (status, COUETTE_ENOMEM,
                "transport: no memory for %zu samples of %zu disks",
                c->samples, c->n);
  return NULL;
}

static int
row_sample (void *o, const couette_frame *f, const couette_tally *tally, size_t sample,
            couette_status *status)
{
  observe_transport *tr = o;
  if (f->n != tr->c.n)
    return couette_fail (status, COUETTE_EINTERNAL,
                         "transport: frame of %zu disks, expected %zu", f->n, tr->c.n);
  if (tr->taken >= tr->c.samples)
    return couette_fail (status, COUETTE_EINTERNAL,
                         "transport: more than the %zu samples of a member",
                         tr->c.samples);
  double *row = tr->traj + tr->taken * f->n * T_N;
  for (size_t i = 0; i < f->n; i++)
    {
      double *d = row + i * T_N;
      d[T_X] = f->x[i] + (f->image_x ? (double) f->image_x[i] * f->lx : 0.0);
      d[T_Y] = f->y[i] + (f->image_y ? (double) f->image_y[i] * f->ly : 0.0);
      d[T_VX] = f->vx[i];
      d[T_VY] = f->vy[i];
      double s = tr->n_stripes ? floor ((f->y[i] + f->ly / 2.0) / tr->stripe_w) : 0.0;
      if (s < 0.0)
        s = 0.0;
      if (tr->n_stripes && s > (double) (tr->n_stripes - 1))
        s = (double) (tr->n_stripes - 1);
      d[T_STRIPE] = s;
    }
  tr->taken++;
  return 0;
}

static double *
acc (observe_transport *tr, int k)
{
  return tr->acc + (size_t) k * tr->c.lags;
}

static double *
member (observe_transport *tr, int k)
{
  return tr->member + (size_t) k * tr->c.lags;
}

static double *
spread (observe_transport *tr, int k)
{
  return tr->spread + (size_t) k * tr->c.lags;
}

/* Add the member's sums to the totals and its means to the spread sums. */
static void
fold_member (observe_transport *tr, size_t lags)
{
  static const struct { int a, sum, sq; } f[] = {
    { A_DX2, X_DX2, X_DX2_SQ }, { A_DX, X_DX, X_DX_SQ }, { A_DY2, X_DY2, X_DY2_SQ },
    { A_CX, X_CX, X_CX_SQ }, { A_CY, X_CY, X_CY_SQ } };
  for (size_t l = 0; l < lags; l++)
    {
      double pairs = member (tr, A_PAIRS)[l];
      for (int k = 0; k < A_N; k++)
        acc (tr, k)[l] += member (tr, k)[l];
      spread (tr, X_COUNT)[l] += 1.0;
      for (size_t i = 0; i < sizeof f / sizeof *f; i++)
        {
          double mean = member (tr, f[i].a)[l] / pairs;
          spread (tr, f[i].sum)[l] += mean;
          spread (tr, f[i].sq)[l] += mean * mean;
        }
      spread (tr, X_DX2_DX)[l] += member (tr, A_DX2)[l] / pairs
                                  * (member (tr, A_DX)[l] / pairs);
    }
}

/* Standard error of the mean over members of a + b F + c G at lag L,
 * F, G two of the member means (G may be F with c = 0), from the sums of
 * the spread: var(bF + cG) = b^2 var F + 2 b c cov(F, G) + c^2 var G. */
static double
member_error (observe_transport *tr, size_t l, int f, int f_sq, double b, int g,
              int g_sq, int fg, double c)
{
  double m = spread (tr, X_COUNT)[l];
  if (m < 2)
    return NAN;
  double mf = spread (tr, f)[l] / m;
  double var = b * b * (spread (tr, f_sq)[l] / m - mf * mf);
  if (c != 0.0)
    {
      double mg = spread (tr, g)[l] / m;
      var += c * c * (spread (tr, g_sq)[l] / m - mg * mg)
             + 2.0 * b * c * (spread (tr, fg)[l] / m - mf * mg);
    }
  var *= m / (m - 1.0);
  return sqrt (var > 0.0 ? var / m : 0.0);
}

static double *
stripe_acc (observe_transport *tr, int k, size_t stripe)
{
  return tr->stripe_acc + ((size_t) k * tr->n_stripes + stripe) * tr->c.lags;
}

/* Gather field K of disk I over the member's samples into tr->series. */
static void
gather (observe_transport *tr, size_t i, int k)
{
  for (size_t s = 0; s < tr->taken; s++)
    tr->series[s] = tr->traj[(s * tr->c.n + i) * T_N + k];
}

/* The per-stripe VACF by direct sums over origins, lags and disks. */
static void
fold_stripes (observe_transport *tr, size_t lags)
{
  size_t n = tr->c.n, ns = tr->n_stripes;
  for (size_t k = 0; k < tr->taken; k++)
    {
      const double *origin = tr->traj + k * n * T_N;
      memset (tr->s_count, 0, ns * sizeof *tr->s_count);
      memset (tr->s_v0, 0, ns * sizeof *tr->s_v0);
      for (size_t i = 0; i < n; i++)
        {
          size_t g = (size_t) origin[i * T_N + T_STRIPE];
          tr->s_count[g] += 1.0;
          tr->s_v0[g] += origin[i * T_N + T_VX];
        }
      for (size_t l = 0; l < lags && k + l < tr->taken; l++)
        {
          const double *now = tr->traj + (k + l) * n * T_N;
          memset (tr->s_v, 0, ns * sizeof *tr->s_v);
          memset (tr->s_pxx, 0, ns * sizeof *tr->s_pxx);
          memset (tr->s_pyy, 0, ns * sizeof *tr->s_pyy);
          for (size_t i = 0; i < n; i++)
            {
              size_t g = (size_t) origin[i * T_N + T_STRIPE];
              tr->s_v[g] += now[i * T_N + T_VX];
              tr->s_pxx[g] += now[i * T_N + T_VX] * origin[i * T_N + T_VX];
              tr->s_pyy[g] += now[i * T_N + T_VY] * origin[i * T_N + T_VY];
            }
          /* sum_G (v(t) - vbar(t))(v(0) - vbar(0))
           *   = sum_G v(t) v(0) - S(t) S(0) / n_G */
          for (size_t g = 0; g < ns; g++)
            if (tr->s_count[g] > 0)
              {
                stripe_acc (tr, SA_PAIRS, g)[l] += tr->s_count[g];
                stripe_acc (tr, SA_CX, g)[l] += tr->s_pxx[g]
                  - tr->s_v[g] * tr->s_v0[g] / tr->s_count[g];
                stripe_acc (tr, SA_CY, g)[l] += tr->s_pyy[g];
              }
        }
    }
}

static int
row_restart (void *o, couette_status *status)
{
  observe_transport *tr = o;
  size_t m = tr->taken, n = tr->c.n;
  size_t lags = tr->c.lags < m ? tr->c.lags : m;
  int rc = 0;
  if (m == 0)
    return 0;

  msd_plan *mp = tr->c.msd ? msd_plan_alloc (m, status) : NULL;
  corr_plan *cp = tr->c.vacf ? corr_plan_alloc (m, status) : NULL;
  if ((tr->c.msd && !mp) || (tr->c.vacf && !cp))
    {
      rc = status ? status->code : COUETTE_ENOMEM;
      goto done;
    }

  double mean_vx = 0.0;
  for (size_t s = 0; s < m * n; s++)
    mean_vx += tr->traj[s * T_N + T_VX];
  mean_vx /= (double) (m * n);

  memset (tr->member, 0, A_N * tr->c.lags * sizeof *tr->member);
  for (size_t l = 0; l < lags; l++)
    member (tr, A_PAIRS)[l] = (double) n * (double) (m - l);
  for (size_t i = 0; i < n; i++)
    {
      if (mp)
        {
          gather (tr, i, T_X);
          msd_execute (mp, tr->series, tr->out);
          msd_displacement (m, tr->series, tr->work);
          for (size_t l = 0; l < lags; l++)
            {
              member (tr, A_DX2)[l] += tr->out[l] * (double) (m - l);
              member (tr, A_DX)[l] += tr->work[l] * (double) (m - l);
            }
          gather (tr, i, T_Y);
          msd_execute (mp, tr->series, tr->out);
          for (size_t l = 0; l < lags; l++)
            member (tr, A_DY2)[l] += tr->out[l] * (double) (m - l);
        }
      if (cp)
        {
          gather (tr, i, T_VX);
          for (size_t s = 0; s < m; s++)
            tr->series[s] -= mean_vx;
          corr_execute_sum (cp, tr->series, tr->out);
          for (size_t l = 0; l < lags; l++)
            member (tr, A_CX)[l] += tr->out[l];
          gather (tr, i, T_VY);
          corr_execute_sum (cp, tr->series, tr->out);
          for (size_t l = 0; l < lags; l++)
            member (tr, A_CY)[l] += tr->out[l];
        }
    }
  fold_member (tr, lags);
  if (tr->n_stripes)
    fold_stripes (tr, lags);
  tr->members += 1.0;
  tr->taken = 0;

done:
  msd_plan_free (mp);
  corr_plan_free (cp);
  return rc;
}

/* Column NAME over LAGS lags (W their buffer): accumulator A per pair, or
 * (A < 0) the error over members of spread sums X, X_SQ, written only
 * when there are two members or more. */
static int
put_column (observe_transport *tr, const couette_store *store, const char *name, int a,
            int x, int x_sq, size_t lags, double *w, couette_status *status)
{
  if (a < 0 && tr->members < 2)
    return 0;
  for (size_t l = 0; l < lags; l++)
    w[l] = a >= 0 ? acc (tr, a)[l] / acc (tr, A_PAIRS)[l]
                  : member_error (tr, l, x, x_sq, 1.0, 0, 0, 0, 0.0);
  return store_vector (store, name, w, lags, status);
}

static int
row_write (void *o, h5out *out, const couette_store *store, couette_status *status)
{
  observe_transport *tr = o;
  size_t L = tr->c.lags, ns = tr->n_stripes;
  int rc = row_restart (tr, status);
  if (rc)
    return rc;
  /* lags no member reached (members shorter than corr_time) are left out */
  size_t lags = 0;
  while (lags < L && acc (tr, A_PAIRS)[lags] > 0)
    lags++;

  double *t = malloc ((L ? L : 1) * sizeof *t);
  double *v = malloc ((L ? L : 1) * sizeof *v);
  double *w = malloc ((L ? L : 1) * sizeof *w);
  double *m = malloc ((ns ? ns : 1) * L * sizeof *m);
  if (!t || !v || !w || !m)
    {
      rc = couette_fail (status, COUETTE_ENOMEM, "transport: out of memory");
      goto done;
    }
  const double *pairs = acc (tr, A_PAIRS);
  for (size_t l = 0; l < lags; l++)
    t[l] = (double) l * tr->c.dt;
  rc = store_vector (store, "t", t, lags, status);
  if (!rc)
    rc = store_vector (store, "pairs", pairs, lags, status);
  if (!rc)
    rc = store_scalar (store, "members", tr->members, status);

  if (!rc && tr->c.msd)
    {
      double c0 = 0.0, drift = 0.0, c00, c01, c11 = NAN, sumsq;
      for (size_t l = 0; l < lags; l++)
        v[l] = acc (tr, A_DX)[l] / pairs[l];
      if (lags >= 3)
        gsl_fit_linear (t, 1, v, 1, lags, &c0, &drift, &c00, &c01, &c11, &sumsq);
      rc = store_vector (store, "mean_dx", v, lags, status);
      for (size_t l = 0; l < lags; l++)
        w[l] = acc (tr, A_DX2)[l] / pairs[l] - 2.0 * drift * t[l] * v[l]
               + drift * drift * t[l] * t[l];
      if (!rc)
        rc = store_vector (store, "msd_x", w, lags, status);
      for (size_t l = 0; l < lags; l++)
        w[l] = member_error (tr, l, X_DX2, X_DX2_SQ, 1.0, X_DX, X_DX_SQ, X_DX2_DX,
                             -2.0 * drift * t[l]);
      if (!rc && tr->members >= 2)
        rc = store_vector (store, "msd_x_err", w, lags, status);
      if (!rc)
        rc = put_column (tr, store, "msd_y", A_DY2, 0, 0, lags, w, status);
      if (!rc)
        rc = put_column (tr, store, "msd_y_err", -1, X_DY2, X_DY2_SQ, lags, w, status);
      if (!rc)
        rc = store_scalar (store, "v_drift", drift, status);
      if (!rc)
        rc = store_scalar (store, "v_drift_err", sqrt (c11), status);
    }
  if (!rc && tr->c.vacf)
    {
      static const struct { const char *name; int a, x, x_sq; } col[] = {
        { "vacf_x", A_CX, 0, 0 }, { "vacf_y", A_CY, 0, 0 },
        { "vacf_x_err", -1, X_CX, X_CX_SQ }, { "vacf_y_err", -1, X_CY, X_CY_SQ } };
      for (size_t c = 0; c < 4 && !rc; c++)
        rc = put_column (tr, store, col[c].name, col[c].a, col[c].x, col[c].x_sq, lags, v,
                         status);
    }
  if (!rc && ns)
    {
      static const struct { int k; const char *name; } out[] = {
        { SA_CX, "vacf_x_stripe" }, { SA_CY, "vacf_y_stripe" },
        { SA_PAIRS, "stripe_pairs" } };
      for (size_t o = 0; o < 3 && !rc; o++)
        {
          for (size_t g = 0; g < ns; g++)
            for (size_t l = 0; l < lags; l++)
              {
                double p = stripe_acc (tr, SA_PAIRS, g)[l];
                double s = stripe_acc (tr, out[o].k, g)[l];
                m[g * lags + l] = out[o].k == SA_PAIRS ? s : (p > 0 ? s / p : NAN);
              }
          rc = store_matrix (store, out[o].name, m, ns, lags, status);
        }
      if (!rc)
        {
          for (size_t g = 0; g < ns; g++)
            m[g] = -tr->c.ly / 2.0 + ((double) g + 0.5) * tr->stripe_w;
          rc = store_vector (store, "stripe_y", m, ns, status);
        }
    }

done:
  free (t);
  free (v);
  free (w);
  free (m);
  return rc;
}

/* The accumulated buffers a checkpoint holds, in one table so that saving
 * and loading cannot drift apart (the trajectory length depends on the
 * samples taken, so it is set after the meta record). */
typedef struct
{
  const char *name;
  double *data;
  size_t n;
} transport_buffer;

enum { TB_TRAJ, TB_ACC, TB_SPREAD, TB_STRIPE, TB_N };

static void
transport_buffers (const observe_transport *tr, transport_buffer b[TB_N])
{
  size_t ns = tr->n_stripes ? tr->n_stripes : 1;
  b[TB_TRAJ] = (transport_buffer) { "transport_traj", tr->traj,
                                    tr->taken * tr->c.n * T_N };
  b[TB_ACC] = (transport_buffer) { "transport_acc", tr->acc, A_N * tr->c.lags };
  b[TB_SPREAD] = (transport_buffer) { "transport_spread", tr->spread,
                                      X_N * tr->c.lags };
  b[TB_STRIPE] = (transport_buffer) { "transport_stripe_acc", tr->stripe_acc,
                                      SA_N * ns * tr->c.lags };
}

static int
row_save (const void *o, const couette_store *store, couette_status *status)
{
  const observe_transport *tr = o;
  double meta[2] = { (double) tr->taken, tr->members };
  transport_buffer b[TB_N];
  int rc = observe_checkpoint_put (store, "transport_meta", meta, 2, status);
  transport_buffers (tr, b);
  for (int k = 0; k < TB_N && !rc; k++)
    rc = observe_checkpoint_put (store, b[k].name, b[k].data, b[k].n, status);
  return rc;
}

static int
row_load (void *o, const couette_store *store, couette_status *status)
{
  observe_transport *tr = o;
  double meta[2];
  transport_buffer b[TB_N];
  int rc = observe_checkpoint_get (store, "transport_meta", meta, 2, status);
  if (rc)
    return rc;
  if (meta[0] > (double) tr->c.samples)
    return couette_fail (status, COUETTE_EFORMAT,
                         "checkpoint: %g transport samples, a member has %zu",
                         meta[0], tr->c.samples);
  tr->taken = (size_t) meta[0];
  tr->members = meta[1];
  transport_buffers (tr, b);
  for (int k = 0; k < TB_N && !rc; k++)
    rc = observe_checkpoint_get (store, b[k].name, b[k].data, b[k].n, status);
  return rc;
}

/* ---- merging ensemble members (see observe/type.h) ---- */

static int
row_merge (void *to, const void *from, couette_status *status)
{
  observe_transport *dst = to;
  const observe_transport *src = from;
  size_t L = dst->c.lags, ns = dst->n_stripes ? dst->n_stripes : 1;
  if (src->c.lags != L || src->n_stripes != dst->n_stripes || src->c.n != dst->c.n
      || src->c.samples != dst->c.samples || src->c.msd != dst->c.msd
      || src->c.vacf != dst->c.vacf)
    return couette_fail (status, COUETTE_EINVAL,
                         "transport: merging %zu lags x %zu stripes into %zu x %zu",
                         src->c.lags, src->n_stripes, L, dst->n_stripes);
  if (src->taken || dst->taken)
    return couette_fail (status, COUETTE_EINTERNAL,
                         "transport: merging in the middle of a member "
                         "(%zu and %zu samples taken)", src->taken, dst->taken);
  for (size_t k = 0; k < A_N * L; k++)
    dst->acc[k] += src->acc[k];
  for (size_t k = 0; k < X_N * L; k++)
    dst->spread[k] += src->spread[k];
  for (size_t k = 0; k < SA_N * ns * L; k++)
    dst->stripe_acc[k] += src->stripe_acc[k];
  dst->members += src->members;
  return 0;
}

/* ---- the row (observe/type.h) ---- */

static int
row_alloc (const observe_setup *setup, void **o, couette_status *status)
{
  const couette_scene *s = setup->scene;
  *o = NULL;
  if (!s->msd && !s->vacf)
    return 0;
  observe_transport_config c = {
    .n = s->n, .lx = s->lx, .ly = s->ly,
    .dt = s->sample_every, .samples = setup->per_member,
    .lags = observe_schedule_count_in (s->corr_time, s->sample_every),
    .msd = s->msd, .vacf = s->vacf,
    .stripe_width = s->transport_stripe,
  };
  if (!(*o = observe_transport_alloc (&c, status)))
    return status ? status->code : COUETTE_ENOMEM;
  return 0;
}

const observe_type observe_transport_type = {
  "transport", OBSERVE_SAMPLE, row_alloc, row_sample, row_restart, row_write,
  NULL, row_save, row_load, row_merge, row_free, NULL, NULL
};
