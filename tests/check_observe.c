/* couette: the observables (src/observe/) on synthetic frames whose
 * answers are known: block errors of white and correlated noise, profiles
 * of a uniform gas with a linear velocity profile, the time series,
 * pressure and wall tallies of prescribed frames and tallies, MSD and
 * VACF of ballistic disks and the per-stripe VACF against its definition,
 * and a checkpointed run that must resume to the same bits.
 * Random numbers: gsl_rng_mt19937 with fixed seeds.  */
#include <config.h>
#include <check.h>
#include "check_main.h"
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>
#include <gsl/gsl_randist.h>
#include <gsl/gsl_rng.h>

#include "engine.h"
#include "io/h5.h"
#include "measure.h"
#include "observe/blocks.h"
#include "observe/observe.h"
#include "observe/pressure.h"
#include "observe/profiles.h"
#include "observe/timeseries.h"
#include "observe/transport.h"
#include "observe/type.h"
#include "scene.h"
#include "stats/blocking.h"
#include "status.h"

/* A new HDF5 file to write an observable's output into and read it back
 * from; scratch_close closes and removes it. */
typedef struct
{
  char path[32];
  hid_t file;
  couette_store store;
} scratch;

static void
scratch_open (scratch *s)
{
  strcpy (s->path, "/tmp/check_observe.XXXXXX");
  close (mkstemp (s->path));
  s->file = H5Fcreate (s->path, H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT);
  ck_assert (s->file >= 0);
  s->store = h5_store (&s->file);
}

static void
scratch_close (scratch *s)
{
  H5Fclose (s->file);
  unlink (s->path);
}

/* A frame that owns its arrays. */
typedef struct
{
  couette_frame f;
  double *x, *y, *vx, *vy, *omega;
  int32_t *image_x;
} test_frame;

static test_frame *
frame_new (size_t n, double lx, double ly)
{
  test_frame *t = calloc (1, sizeof *t);
  t->x = calloc (n, sizeof (double));
  t->y = calloc (n, sizeof (double));
  t->vx = calloc (n, sizeof (double));
  t->vy = calloc (n, sizeof (double));
  t->omega = calloc (n, sizeof (double));
  t->image_x = calloc (n, sizeof (int32_t));
  t->f = (couette_frame) { .n = n, .lx = lx, .ly = ly, .x = t->x, .y = t->y,
                           .vx = t->vx, .vy = t->vy, .omega = t->omega,
                           .image_x = t->image_x, .mass = 1.0,
                           .inertia = 0.4, .radius = 1.0 };
  return t;
}

static void
frame_free (test_frame *t)
{
  free (t->x); free (t->y); free (t->vx); free (t->vy); free (t->omega);
  free (t->image_x); free (t);
}

static gsl_rng *
seeded (unsigned long seed)
{
  gsl_rng *r = gsl_rng_alloc (gsl_rng_mt19937);
  gsl_rng_set (r, seed);
  return r;
}

/* --- blocks ----------------------------------------------------------- */

/* Mean and block error of a series fed through the block layout. */
static void
block_estimate (const double *x, size_t n, double *mean, observe_error *err)
{
  observe_block_layout l = observe_blocks_layout (n);
  double sum[BLOCKS_MAX] = { 0 }, cnt[BLOCKS_MAX] = { 0 }, total = 0.0;
  for (size_t i = 0; i < n; i++)
    {
      size_t b = observe_blocks_of (&l, i);
      sum[b] += x[i];
      cnt[b] += 1.0;
      total += x[i];
    }
  for (size_t b = 0; b < l.n_blocks; b++)
    sum[b] /= cnt[b];
  *mean = total / (double) n;
  ck_assert_int_eq (observe_blocks_error (sum, l.n_blocks, 1, l.block_len, err, NULL), 0);
}

/* AR(1) noise x_i = phi x_{i-1} + e_i, tau_int = (1 + phi) / (2 (1 - phi)). */
static double *
ar1 (size_t n, double phi, unsigned long seed)
{
  double *x = malloc (n * sizeof *x);
  gsl_rng *r = seeded (seed);
  x[0] = gsl_ran_gaussian (r, 1.0 / sqrt (1.0 - phi * phi));
  for (size_t i = 1; i < n; i++)
    x[i] = phi * x[i - 1] + gsl_ran_gaussian (r, 1.0);
  gsl_rng_free (r);
  return x;
}

/* The block error of N samples of AR(1) noise (PHI, SEED) into *ERR; the
 * exact error of their mean, sigma_x sqrt(2 tau_int / n), returned. */
static double
ar1_block_error (size_t n, double phi, unsigned long seed, observe_error *err)
{
  double *x = ar1 (n, phi, seed), mean;
  block_estimate (x, n, &mean, err);
  free (x);
  return sqrt ((1.0 + phi) / (1.0 - phi) / (1.0 - phi * phi) / (double) n);
}

/* 32000 samples in 1000 fine blocks of 32: the plateau the blocking
 * analysis picks has about 60 blocks, so the error is uncertain by
 * 1/sqrt(2 * 60) = 9 %; the bounds allow 4 of those (40 %). */
START_TEST (block_error_of_white_noise)
{
  size_t n = 32000;
  double *x = malloc (n * sizeof *x), mean, sigma = 2.5;
  observe_error err;
  gsl_rng *r = seeded (21);
  for (size_t i = 0; i < n; i++)
    x[i] = 1.0 + gsl_ran_gaussian (r, sigma);
  block_estimate (x, n, &mean, &err);
  double want = sigma / sqrt ((double) n);
  ck_assert_msg (fabs (err.err / want - 1.0) < 0.4, "err %g, sigma/sqrt(n) %g", err.err, want);
  ck_assert (err.converged);
  ck_assert (fabs (mean - 1.0) < 4.0 * want);
  free (x);
  gsl_rng_free (r);
}
END_TEST

/* AR(1) with phi = 0.9: the error of the mean is sqrt((1 + phi)/(1 -
 * phi)) = 4.4 times sigma_x/sqrt(n).  Fine blocks of 32 samples and the
 * pairs of them recover it (40 %, as above), where the naive estimate
 * would be 4.4 times too small. */
START_TEST (block_error_of_correlated_noise)
{
  observe_error err;
  double want = ar1_block_error (32000, 0.9, 22, &err);
  ck_assert_msg (fabs (err.err / want - 1.0) < 0.4, "err %g, want %g", err.err, want);
  ck_assert (err.converged);
}
END_TEST

/* One sample per block (1000 <= BLOCKS_MAX): the error, its flag and its
 * tau are stats_blocking's on the series itself, bit for bit, and tau
 * is tau_int = 1.5 for phi = 0.5: the plateau has about 30 blocks, so
 * err is uncertain by 1/sqrt(60) = 13 % and tau = (err/err_0)^2 / 2 by
 * twice that; the bound 60 % is 2.3 of those on a fixed seed. */
START_TEST (block_error_is_the_blocking_analysis)
{
  size_t n = 1000;
  double *x = ar1 (n, 0.5, 23), mean;
  observe_error err;
  block_estimate (x, n, &mean, &err);
  stats_blocking_workspace *w = stats_blocking_alloc (n, NULL);
  stats_blocking_result r;
  ck_assert_int_eq (stats_blocking (x, n, w, &r, NULL), 0);
  ck_assert (err.err == r.err);
  ck_assert_int_eq (err.converged, r.converged);
  ck_assert (err.tau == 0.5 * (r.err / w->err[0]) * (r.err / w->err[0]));
  ck_assert_msg (fabs (err.tau / 1.5 - 1.0) < 0.6, "tau %g, want 1.5", err.tau);
  ck_assert (err.converged);
  stats_blocking_free (w);
  free (x);
}
END_TEST

/* tau_int = 19.5 (phi = 0.95) in 1000 samples: the plateau needs blocks
 * of B^3 > 2 n (2 tau)^2, B = 128, of which there are 7 < 8: not
 * converged, and the error is a lower bound below the true one. */
START_TEST (block_error_of_a_short_run_is_not_converged)
{
  observe_error err;
  double want = ar1_block_error (1000, 0.95, 24, &err);
  ck_assert (!err.converged);
  ck_assert_msg (err.err < want, "err %g, true %g", err.err, want);
}
END_TEST

START_TEST (block_error_needs_two_blocks)
{
  double one = 3.0, two[2] = { NAN, 1.0 };
  observe_error e;
  ck_assert_int_eq (observe_blocks_error (&one, 1, 1, 1, &e, NULL), 0);
  ck_assert (isnan (e.err) && isnan (e.tau) && !e.converged);
  ck_assert_int_eq (observe_blocks_error (two, 2, 1, 1, &e, NULL), 0);
  ck_assert (isnan (e.err));
  observe_block_layout l = observe_blocks_layout (10);
  ck_assert_uint_eq (l.n_blocks, 10);
  ck_assert_uint_eq (observe_blocks_of (&l, 25), 9);
  l = observe_blocks_layout (3000);
  ck_assert_uint_eq (l.n_blocks, BLOCKS_MAX);
  ck_assert_uint_eq (l.block_len, 3);
}
END_TEST

/* The observers' own errors are the blocking analysis of their samples:
 * 500 frames whose velocities scale with an AR(1) amplitude (phi = 0.5),
 * so that the temperature of a frame is correlated with the last one.
 * The pressure observer's temperature (one sample per fine block) and
 * the time series' e_trans (one row per block) must carry the error,
 * tau and flag of stats_blocking on the per-frame values the test
 * computes itself, to round-off: the observer sums the same squares in
 * another order, 1e-12 relative is 10^4 times the rounding of 200 terms. */
START_TEST (observer_errors_are_blocking_errors)
{
  size_t n = 200, samples = 500;
  double lx = 20, ly = 20, *amp = ar1 (samples, 0.5, 25);
  double *temp = malloc (samples * sizeof *temp), *energy = malloc (samples * sizeof *energy);
  test_frame *t = frame_new (n, lx, ly);
  gsl_rng *r = seeded (26);
  couette_status st;
  couette_tally tally;
  tally_reset (&tally);
  observe_pressure *p = observe_pressure_alloc (lx * ly, 0, observe_blocks_layout (samples), &st);
  observe_timeseries *ts = observe_timeseries_alloc (ly, samples, &st);
  ck_assert (p && ts);
  for (size_t s = 0; s < samples; s++)
    {
      double a = 1.0 + 0.3 * amp[s], vx = 0.0, vy = 0.0, c2 = 0.0, v2 = 0.0;
      for (size_t i = 0; i < n; i++)
        {
          t->y[i] = (gsl_rng_uniform (r) - 0.5) * ly;
          t->vx[i] = a * gsl_ran_gaussian (r, 1.0);
          t->vy[i] = a * gsl_ran_gaussian (r, 1.0);
          vx += t->vx[i] / (double) n;
          vy += t->vy[i] / (double) n;
          v2 += t->vx[i] * t->vx[i] + t->vy[i] * t->vy[i];
        }
      for (size_t i = 0; i < n; i++)
        c2 += (t->vx[i] - vx) * (t->vx[i] - vx) + (t->vy[i] - vy) * (t->vy[i] - vy);
      temp[s] = t->f.mass * c2 / (2.0 * (double) n);
      energy[s] = 0.5 * t->f.mass * v2;
      t->f.t = (double) s;
      observe_pressure_type.sample (p, &t->f, &tally, s, NULL);
      ck_assert_int_eq (observe_timeseries_type.sample (ts, &t->f, &tally, 0, &st), 0);
    }
  scratch out;
  scratch_open (&out);
  ck_assert_int_eq (observe_pressure_type.results (p, &out.store, &st), 0);
  ck_assert_int_eq (observe_timeseries_type.results (ts, &out.store, &st), 0);
  stats_blocking_workspace *w = stats_blocking_alloc (samples, NULL);
  const struct { const char *name; const double *x; } cases[] = {
    { "temperature", temp }, { "e_trans", energy } };
  for (int c = 0; c < 2; c++)
    {
      stats_blocking_result br;
      double err, tau, converged;
      char name[48];
      ck_assert_int_eq (stats_blocking (cases[c].x, samples, w, &br, NULL), 0);
      double want_tau = 0.5 * (br.err / w->err[0]) * (br.err / w->err[0]);
      snprintf (name, sizeof name, "%s_err", cases[c].name);
      ck_assert_int_eq (h5_read_scalar (out.file, "/", name, &err, &st), 0);
      snprintf (name, sizeof name, "%s_err_tau", cases[c].name);
      ck_assert_int_eq (h5_read_scalar (out.file, "/", name, &tau, &st), 0);
      snprintf (name, sizeof name, "%s_err_converged", cases[c].name);
      ck_assert_int_eq (h5_read_scalar (out.file, "/", name, &converged, &st), 0);
      ck_assert_msg (fabs (err / br.err - 1.0) < 1e-12, "%s: err %.17g, blocking %.17g",
                     cases[c].name, err, br.err);
      ck_assert_msg (fabs (tau / want_tau - 1.0) < 1e-12, "%s: tau %g, blocking %g",
                     cases[c].name, tau, want_tau);
      ck_assert (converged == br.converged);
      /* the amplitude's correlation shows: tau above the 1/2 of
       * independent samples (tau_int of the amplitude is 1.5) */
      ck_assert_msg (tau > 0.75, "%s: tau %g", cases[c].name, tau);
    }
  stats_blocking_free (w);
  scratch_close (&out);
  observe_pressure_type.free (p);
  observe_timeseries_type.free (ts);
  frame_free (t);
  gsl_rng_free (r);
  free (amp);
  free (temp);
  free (energy);
}
END_TEST

/* --- profiles --------------------------------------------------------- */

/* A uniform gas, N disks in Lx x Ly, v_x = gamma y + Gaussian(T/m),
 * v_y Gaussian(T/m), omega Gaussian(T/I); every sample independent.
 * Per stripe of width w the expectations are: density N/(Lx Ly),
 * u_x = gamma y_c, T_x = T + m gamma^2 w^2 / 12 (the shear across the
 * stripe), T_y = T, T_rot = T.  The pulls (estimate - expectation)/error
 * over all stripes and fields must have an rms near 1 (60 pulls: the rms
 * is uncertain by ~ 0.1; the bound 0.6 .. 1.4 is 4 of those), and none
 * may exceed 4.5. */
START_TEST (profiles_of_a_sheared_uniform_gas)
{
  size_t n = 2000, samples = 320;
  double lx = 40, ly = 40, width = 4, gamma = 0.25, T = 2.0;
  test_frame *t = frame_new (n, lx, ly);
  gsl_rng *r = seeded (31);
  couette_status st;
  observe_profiles *p = observe_profiles_alloc (lx, ly, width, observe_blocks_layout (samples), &st);
  ck_assert_ptr_nonnull (p);
  ck_assert_uint_eq (observe_profiles_stripes (p), 10);
  for (size_t s = 0; s < samples; s++)
    {
      for (size_t i = 0; i < n; i++)
        {
          t->x[i] = gsl_rng_uniform (r) * lx;
          t->y[i] = (gsl_rng_uniform (r) - 0.5) * ly;
          t->vx[i] = gamma * t->y[i] + gsl_ran_gaussian (r, sqrt (T / t->f.mass));
          t->vy[i] = gsl_ran_gaussian (r, sqrt (T / t->f.mass));
          t->omega[i] = gsl_ran_gaussian (r, sqrt (T / t->f.inertia));
        }
      observe_profiles_type.sample (p, &t->f, NULL, s, NULL);
    }

  scratch out;
  scratch_open (&out);
  ck_assert_int_eq (observe_profiles_type.write (p, NULL, &out.store, &st), 0);
  const char *fields[] = { "density", "u_x", "T_x", "T_y", "T_rot" };
  double *y, *v, *e, sum2 = 0.0, worst = 0.0;
  size_t rows, cols, pulls = 0;
  ck_assert_int_eq (h5_read_dataset (out.file, "y", &y, &rows, &cols, &st), 0);
  ck_assert_uint_eq (rows, 10);
  for (int k = 0; k < 5; k++)
    {
      char name[32];
      snprintf (name, sizeof name, "%s_err", fields[k]);
      ck_assert_int_eq (h5_read_dataset (out.file, fields[k], &v, &rows, &cols, &st), 0);
      ck_assert_int_eq (h5_read_dataset (out.file, name, &e, &rows, &cols, &st), 0);
      for (size_t i = 0; i < rows; i++)
        {
          double want[] = { n / (lx * ly), gamma * y[i],
                            T + t->f.mass * gamma * gamma * width * width / 12.0,
                            T, T };
          double pull = (v[i] - want[k]) / e[i];
          sum2 += pull * pull;
          pulls++;
          worst = fmax (worst, fabs (pull));
        }
      free (v);
      free (e);
    }
  double rms = sqrt (sum2 / (double) pulls);
  ck_assert_msg (rms > 0.6 && rms < 1.4, "rms pull %g", rms);
  ck_assert_msg (worst < 4.5, "worst pull %g", worst);
  /* the disk-weighted (T_x + T_y)/2, within 4 of its errors */
  double tg, tg_err;
  ck_assert_int_eq (observe_profiles_type.results (p, &out.store, &st), 0);
  ck_assert_int_eq (h5_read_scalar (out.file, "/", "granular_temperature", &tg, &st), 0);
  ck_assert_int_eq (h5_read_scalar (out.file, "/", "granular_temperature_err", &tg_err, &st), 0);
  double tg_want = T + t->f.mass * gamma * gamma * width * width / 24.0;
  ck_assert_msg (fabs (tg - tg_want) < 4.0 * tg_err, "T %g +- %g, want %g", tg, tg_err, tg_want);
  free (y);
  scratch_close (&out);
  observe_profiles_type.free (p);
  frame_free (t);
  gsl_rng_free (r);
}
END_TEST

/* Smooth disks (omega NULL) get no T_rot. */
START_TEST (profiles_without_spins_omit_T_rot)
{
  test_frame *t = frame_new (4, 10, 10);
  t->f.omega = NULL;
  for (int i = 0; i < 4; i++)
    t->y[i] = -4.0 + 2.5 * i;
  observe_profiles *p = observe_profiles_alloc (10, 10, 5, observe_blocks_layout (2), NULL);
  observe_profiles_type.sample (p, &t->f, NULL, 0, NULL);
  observe_profiles_type.sample (p, &t->f, NULL, 1, NULL);
  scratch out;
  scratch_open (&out);
  ck_assert_int_eq (observe_profiles_type.write (p, NULL, &out.store, NULL), 0);
  ck_assert (h5_has (out.file, "/T_y"));
  ck_assert (!h5_has (out.file, "/T_rot"));
  scratch_close (&out);
  observe_profiles_type.free (p);
  frame_free (t);
}
END_TEST

/* --- transport -------------------------------------------------------- */

/* Ballistic disks x_i(t) = x0_i + (V + a_i) t, wrapped into the box with
 * image counts, y fixed: after the drift fit r_x^2 = var(a) t^2 exactly,
 * c_x = var(a) at every lag (the velocities never change), r_y^2 = 0.
 * All to round-off: the FFT and the drift algebra are exact identities. */
START_TEST (transport_of_ballistic_disks)
{
  size_t n = 50, m = 200;
  double lx = 20, ly = 20, dt = 0.5, V = 3.0;
  test_frame *t = frame_new (n, lx, ly);
  double *x0 = malloc (n * sizeof *x0), *a = malloc (n * sizeof *a);
  gsl_rng *r = seeded (41);
  double abar = 0.0, var = 0.0;
  for (size_t i = 0; i < n; i++)
    {
      x0[i] = gsl_rng_uniform (r) * lx;
      a[i] = gsl_ran_gaussian (r, 0.7);
      t->y[i] = (gsl_rng_uniform (r) - 0.5) * ly;
      abar += a[i] / (double) n;
    }
  for (size_t i = 0; i < n; i++)
    var += (a[i] - abar) * (a[i] - abar) / (double) n;
  observe_transport_config c = { .n = n, .lx = lx, .ly = ly, .dt = dt, .samples = m,
                         .lags = 41, .msd = 1, .vacf = 1, .stripe_width = 0 };
  couette_status st;
  observe_transport *tr = observe_transport_alloc (&c, &st);
  ck_assert_ptr_nonnull (tr);
  for (size_t s = 0; s < m; s++)
    {
      t->f.t = dt * (double) s;
      for (size_t i = 0; i < n; i++)
        {
          double x = x0[i] + (V + a[i]) * t->f.t;
          double img = floor (x / lx);
          t->x[i] = x - img * lx;
          t->image_x[i] = (int32_t) img;
          t->vx[i] = V + a[i];
        }
      ck_assert_int_eq (observe_transport_type.sample (tr, &t->f, NULL, 0, &st), 0);
    }
  scratch out;
  scratch_open (&out);
  ck_assert_int_eq (observe_transport_type.write (tr, NULL, &out.store, &st), 0);
  double *time, *msdx, *msdy, *cx, drift;
  size_t rows, cols;
  ck_assert_int_eq (h5_read_dataset (out.file, "t", &time, &rows, &cols, &st), 0);
  ck_assert_uint_eq (rows, 41);
  ck_assert_int_eq (h5_read_dataset (out.file, "msd_x", &msdx, &rows, &cols, &st), 0);
  ck_assert_int_eq (h5_read_dataset (out.file, "msd_y", &msdy, &rows, &cols, &st), 0);
  ck_assert_int_eq (h5_read_dataset (out.file, "vacf_x", &cx, &rows, &cols, &st), 0);
  ck_assert_int_eq (h5_read_scalar (out.file, "/", "v_drift", &drift, &st), 0);
  ck_assert_double_eq_tol (drift, V + abar, 1e-10);
  for (size_t l = 0; l < rows; l++)
    {
      double want = var * time[l] * time[l];
      /* positions up to ~ 100: round-off of the detrended FFT ~ 1e-12 */
      ck_assert_double_eq_tol (msdx[l], want, 1e-9 * (1.0 + want));
      ck_assert_double_eq_tol (msdy[l], 0.0, 1e-9);
      ck_assert_double_eq_tol (cx[l], var, 1e-12 * (1.0 + var));
    }
  free (time); free (msdx); free (msdy); free (cx);
  scratch_close (&out);
  observe_transport_type.free (tr);
  frame_free (t);
  free (x0); free (a);
  gsl_rng_free (r);
}
END_TEST

/* Per-stripe VACF against its definition, computed here origin by origin:
 * random positions and velocities each sample, so the groups change with
 * the origin.  Equal to round-off (1e-12 relative). */
START_TEST (transport_stripes_match_definition)
{
  size_t n = 30, m = 40, lags = 8, ns = 4;
  double lx = 10, ly = 8;
  gsl_rng *r = seeded (42);
  double *Y = malloc (m * n * sizeof *Y), *VX = malloc (m * n * sizeof *VX),
         *VY = malloc (m * n * sizeof *VY);
  test_frame *t = frame_new (n, lx, ly);
  observe_transport_config c = { .n = n, .lx = lx, .ly = ly, .dt = 1.0, .samples = m,
                         .lags = lags, .msd = 0, .vacf = 1, .stripe_width = 2.0 };
  observe_transport *tr = observe_transport_alloc (&c, NULL);
  for (size_t s = 0; s < m; s++)
    {
      for (size_t i = 0; i < n; i++)
        {
          t->y[i] = Y[s * n + i] = (gsl_rng_uniform (r) - 0.5) * ly;
          t->vx[i] = VX[s * n + i] = 1.0 + gsl_ran_gaussian (r, 1.0);
          t->vy[i] = VY[s * n + i] = gsl_ran_gaussian (r, 1.0);
        }
      observe_transport_type.sample (tr, &t->f, NULL, 0, NULL);
    }
  scratch out;
  scratch_open (&out);
  ck_assert_int_eq (observe_transport_type.write (tr, NULL, &out.store, NULL), 0);
  double *cx, *cy;
  size_t rows, cols;
  ck_assert_int_eq (h5_read_dataset (out.file, "vacf_x_stripe", &cx, &rows, &cols, NULL), 0);
  ck_assert_int_eq (h5_read_dataset (out.file, "vacf_y_stripe", &cy, &rows, &cols, NULL), 0);
  ck_assert_uint_eq (rows, ns);
  ck_assert_uint_eq (cols, lags);
  for (size_t g = 0; g < ns; g++)
    for (size_t l = 0; l < lags; l++)
      {
        double sx = 0.0, sy = 0.0, pairs = 0.0;
        for (size_t k = 0; k + l < m; k++)
          {
            double n_g = 0, v0 = 0, vt = 0;
            for (size_t i = 0; i < n; i++)
              if ((size_t) floor ((Y[k * n + i] + ly / 2) / 2.0) == g)
                {
                  n_g++;
                  v0 += VX[k * n + i];
                  vt += VX[(k + l) * n + i];
                }
            if (n_g == 0)
              continue;
            v0 /= n_g;
            vt /= n_g;
            for (size_t i = 0; i < n; i++)
              if ((size_t) floor ((Y[k * n + i] + ly / 2) / 2.0) == g)
                {
                  sx += (VX[(k + l) * n + i] - vt) * (VX[k * n + i] - v0);
                  sy += VY[(k + l) * n + i] * VY[k * n + i];
                }
            pairs += n_g;
          }
        ck_assert_double_eq_tol (cx[g * lags + l], sx / pairs, 1e-12);
        ck_assert_double_eq_tol (cy[g * lags + l], sy / pairs, 1e-12);
      }
  free (cx); free (cy);
  scratch_close (&out);
  observe_transport_type.free (tr);
  frame_free (t);
  free (Y); free (VX); free (VY);
  gsl_rng_free (r);
}
END_TEST

/* Errors from the spread between ensemble members, against the same
 * computed here from each member's own r_x^2 (with the pooled drift) and
 * c_x: equal to round-off, which checks the variance algebra, the
 * covariance term of r_x^2 included. */
START_TEST (transport_member_errors)
{
  enum { MEMBERS = 6, N = 4, M = 30, LAGS = 6 };
  double lx = 10, ly = 10;
  static double X[MEMBERS][M][N], VX[MEMBERS][M][N];
  gsl_rng *r = seeded (43);
  test_frame *t = frame_new (N, lx, ly);
  t->f.image_x = NULL;
  observe_transport_config c = { .n = N, .lx = lx, .ly = ly, .dt = 1.0, .samples = M,
                         .lags = LAGS, .msd = 1, .vacf = 1 };
  observe_transport *tr = observe_transport_alloc (&c, NULL);
  for (int e = 0; e < MEMBERS; e++)
    {
      for (int s = 0; s < M; s++)
        for (int i = 0; i < N; i++)
          {
            X[e][s][i] = (s ? X[e][s - 1][i] : 0.0) + 0.8 + gsl_ran_gaussian (r, 1.0);
            VX[e][s][i] = 0.8 + gsl_ran_gaussian (r, 1.0);
          }
      for (int s = 0; s < M; s++)
        {
          for (int i = 0; i < N; i++)
            {
              t->x[i] = X[e][s][i];   /* unwrapped: image_x is NULL */
              t->vx[i] = VX[e][s][i];
            }
          observe_transport_type.sample (tr, &t->f, NULL, 0, NULL);
        }
      observe_transport_type.restart (tr, NULL);
    }
  scratch out;
  scratch_open (&out);
  ck_assert_int_eq (observe_transport_type.write (tr, NULL, &out.store, NULL), 0);
  double *msd_err, *vacf_err, v;
  size_t rows, cols;
  ck_assert_int_eq (h5_read_dataset (out.file, "msd_x_err", &msd_err, &rows, &cols, NULL), 0);
  ck_assert_int_eq (h5_read_dataset (out.file, "vacf_x_err", &vacf_err, &rows, &cols, NULL), 0);
  ck_assert_int_eq (h5_read_scalar (out.file, "/", "v_drift", &v, NULL), 0);
  for (int l = 0; l < LAGS; l++)
    {
      double f[MEMBERS], g[MEMBERS], fs = 0, gs = 0, fv = 0, gv = 0;
      for (int e = 0; e < MEMBERS; e++)
        {
          double mean_v = 0.0, sx = 0.0, sc = 0.0;
          for (int s = 0; s < M; s++)
            for (int i = 0; i < N; i++)
              mean_v += VX[e][s][i] / (N * M);
          for (int k = 0; k + l < M; k++)
            for (int i = 0; i < N; i++)
              {
                double d = X[e][k + l][i] - X[e][k][i] - v * l;
                sx += d * d;
                sc += (VX[e][k + l][i] - mean_v) * (VX[e][k][i] - mean_v);
              }
          f[e] = sx / (N * (M - l));
          g[e] = sc / (N * (M - l));
          fs += f[e] / MEMBERS;
          gs += g[e] / MEMBERS;
        }
      for (int e = 0; e < MEMBERS; e++)
        {
          fv += (f[e] - fs) * (f[e] - fs) / (MEMBERS - 1);
          gv += (g[e] - gs) * (g[e] - gs) / (MEMBERS - 1);
        }
      ck_assert_double_eq_tol (msd_err[l], sqrt (fv / MEMBERS), 1e-9 * (1 + msd_err[l]));
      ck_assert_double_eq_tol (vacf_err[l], sqrt (gv / MEMBERS), 1e-9 * (1 + vacf_err[l]));
    }
  ck_assert (msd_err[LAGS - 1] > 0.0);
  free (msd_err);
  free (vacf_err);
  scratch_close (&out);
  observe_transport_type.free (tr);
  frame_free (t);
  gsl_rng_free (r);
}
END_TEST

/* --- the whole observer set, through observe.h ------------------------ */

static couette_scene *
test_scene (void)
{
  couette_status st;
  couette_scene *s = scene_default (&st);
  ck_assert_msg (s != NULL, "%s", st.msg);
  s->n = 40;
  s->lx = 20;
  s->ly = 20;
  s->profiles = 1;
  s->stripe_width_obs = 5;
  s->sample_every = 0.5;
  s->snapshots = 4;
  s->timeseries = 1.0;
  s->pressure = 1;
  s->stress = 1;
  s->wall_sequences = 1;
  s->msd = 1;
  s->vacf = 1;
  s->corr_time = 5.0;
  s->transport_stripe = 5.0;
  s->ensemble = 1;
  return s;
}

/* Frames and tallies of a made-up run: every disk at y = +Ly/4 (so the
 * asymmetry is 1/2), velocities from the rng, the walls doing work at
 * rate 3, collisions dissipating at rate 2, a virial growing at rate
 * 5 per unit time in xx and yy and 40 collisions per unit time. */
static void
fake_state (test_frame *t, couette_tally *tally, gsl_rng *r, double time)
{
  t->f.t = time;
  for (size_t i = 0; i < t->f.n; i++)
    {
      t->x[i] = fmod (0.37 * i + time, t->f.lx);
      t->y[i] = t->f.ly / 4.0;
      t->vx[i] = gsl_ran_gaussian (r, 1.0);
      t->vy[i] = gsl_ran_gaussian (r, 1.0);
      t->omega[i] = gsl_ran_gaussian (r, 1.0);
    }
  tally_reset (tally);
  tally->collisions = (uint64_t) llround (40.0 * time);
  tally->wall_collisions[0] = (uint64_t) llround (7.0 * time);
  tally->wall_sequences[1] = (uint64_t) llround (2.0 * time);
  tally->wall_work[0] = tally->wall_work[1] = 1.5 * time;
  tally->dissipated = 2.0 * time;
  tally->virial[0] = tally->virial[3] = 5.0 * time;
}

/* Write what OBS measured to a new file at PATH. */
static void
write_observers (couette_observers *obs, const char *path)
{
  couette_status st;
  char *argv[] = { "check_observe", NULL };
  h5_provenance prov = { 1, argv, 1, NULL, NULL };
  h5out *out = h5out_create (path, &prov, &st);
  ck_assert_msg (out != NULL, "%s", st.msg);
  ck_assert_msg (observe_write (obs, out, &st) == 0, "%s", st.msg);
  ck_assert_msg (h5out_commit (out, &st) == 0, "%s", st.msg);
}

/* Run the observers from T0 over T_MEASURE; with SPLIT > 0 save them at
 * time T0 + SPLIT, load them into a fresh set and go on. */
static void
run_observers (const couette_scene *s, double t0, double t_measure, double split,
               const char *target)
{
  couette_status st;
  couette_observers *obs = observe_alloc (s, t_measure, &st);
  ck_assert_msg (obs != NULL, "%s", st.msg);
  test_frame *t = frame_new (s->n, s->lx, s->ly);
  couette_tally tally;
  gsl_rng *r = seeded (51);
  int split_done = split <= 0;
  ck_assert (isinf (observe_next_time (obs)) && observe_next_time (obs) < 0);
  double time = t0;
  while (isfinite (time))
    {
      if (!split_done && time > t0 + split)
        {
          char ck[] = "/tmp/check_observe_ck.XXXXXX";
          close (mkstemp (ck));
          hid_t f = H5Fcreate (ck, H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT);
          couette_store fs = h5_store (&f);
          ck_assert_int_eq (observe_save (obs, &fs, &st), 0);
          H5Fclose (f);
          observe_free (obs);
          obs = observe_alloc (s, t_measure, &st);
          f = H5Fopen (ck, H5F_ACC_RDONLY, H5P_DEFAULT);
          ck_assert_msg (observe_load (obs, &fs, &st) == 0, "%s", st.msg);
          H5Fclose (f);
          unlink (ck);
          split_done = 1;
        }
      fake_state (t, &tally, r, time);
      ck_assert_msg (observe_sample (obs, &t->f, &tally, &st) == 0, "%s", st.msg);
      double next = observe_next_time (obs);
      ck_assert (next > time);
      time = next;
    }
  write_observers (obs, target);
  observe_free (obs);
  frame_free (t);
  gsl_rng_free (r);
}

static double
result (hid_t file, const char *name)
{
  double v = NAN;
  couette_status st;
  ck_assert_msg (h5_read_scalar (file, "/results", name, &v, &st) == 0,
                 "%s", st.msg);
  return v;
}

START_TEST (observers_write_what_they_measured)
{
  couette_scene *s = test_scene ();
  char path[] = "/tmp/check_observe_run.XXXXXX";
  close (mkstemp (path));
  run_observers (s, 100.0, 20.0, 0, path);
  couette_status st;
  hid_t f = h5in_open (path, &st);
  ck_assert_msg (f >= 0, "%s", st.msg);
  /* exact values: every disk sits at y = Ly/4 */
  ck_assert_double_eq_tol (result (f, "asymmetry"), 0.5, 1e-15);
  ck_assert_double_eq_tol (result (f, "asymmetry_err"), 0.0, 1e-15);
  /* tally rates, differenced over equal intervals: exact to round-off */
  ck_assert_double_eq_tol (result (f, "power_in"), 3.0, 1e-12);
  ck_assert_double_eq_tol (result (f, "power_dissipated"), 2.0, 1e-12);
  ck_assert_double_eq_tol (result (f, "collision_rate"), 2.0 * 40.0 / 40.0, 1e-12);
  /* pressure: the kinetic part (P_xx + P_yy)/2 = N T / A by the
   * definitions of both (the same sums, so to round-off), plus the
   * collisional part (5 + 5)/2 / A; temperature ~ 1 */
  double area = scene_free_area (s), p = result (f, "pressure");
  double T = result (f, "temperature");
  ck_assert_double_eq_tol (p, (40.0 * T + 5.0) / area, 1e-12 * p);
  ck_assert (fabs (T - 1.0) < 0.1);   /* 41 samples x 40 disks x 2: +-2.5 % */
  double rows = 0, *col;
  size_t n, c;
  ck_assert_int_eq (h5_read_dataset (f, "/timeseries/t", &col, &n, &c, &st), 0);
  rows = n;
  ck_assert_double_eq (col[0], 100.0);
  ck_assert_double_eq (col[n - 1], 120.0);
  free (col);
  ck_assert_double_eq (rows, 21);
  /* mean_vx: each row the mean of 40 unit Gaussians, standard deviation
   * 1/sqrt(40) = 0.16; 5 of them bound every row (a sum instead of a
   * mean, or another column, would be of order 1 or more) */
  ck_assert_int_eq (h5_read_dataset (f, "/timeseries/mean_vx", &col, &n, &c, &st), 0);
  ck_assert_uint_eq (n, 21);
  for (size_t k = 0; k < n; k++)
    ck_assert_msg (fabs (col[k]) < 5.0 / sqrt (40.0), "mean_vx[%zu] = %g", k, col[k]);
  free (col);
  /* 4 snapshots of 40 disks, at 100, 105, 110, 115 */
  ck_assert_int_eq (h5_read_dataset (f, "/snapshots/x", &col, &n, &c, &st), 0);
  ck_assert_uint_eq (n, 4);
  ck_assert_uint_eq (c, 40);
  free (col);
  ck_assert_int_eq (h5_read_dataset (f, "/snapshots/t", &col, &n, &c, &st), 0);
  ck_assert_uint_eq (n, 4);
  ck_assert_double_eq_tol (col[2], 110.0, 1e-12);
  free (col);
  ck_assert_int_eq (h5_read_dataset (f, "/walls/sequences", &col, &n, &c, &st), 0);
  ck_assert_double_eq (col[0], 0.0);
  ck_assert_double_eq (col[1], 40.0);   /* 2 per unit time over 20 */
  free (col);
  ck_assert (h5_has (f, "/profiles/T_rot"));
  ck_assert (h5_has (f, "/transport/vacf_x_stripe"));
  ck_assert_int_eq (h5_read_dataset (f, "/transport/t", &col, &n, &c, &st), 0);
  ck_assert_uint_eq (n, 11);            /* corr_time 5 / 0.5 + 1 lags */
  free (col);
  h5in_close (f);
  unlink (path);
  scene_free (s);
}
END_TEST

/* Every dataset and result of a run saved and loaded half way equals the
 * uninterrupted run's, bit for bit. */
START_TEST (observers_resume_exactly)
{
  couette_scene *s = test_scene ();
  char a[] = "/tmp/check_observe_a.XXXXXX", b[] = "/tmp/check_observe_b.XXXXXX";
  close (mkstemp (a));
  close (mkstemp (b));
  run_observers (s, 3.0, 20.0, 0, a);
  run_observers (s, 3.0, 20.0, 9.7, b);
  couette_status st;
  hid_t fa = h5in_open (a, &st), fb = h5in_open (b, &st);
  const char *sets[] = { "/profiles/u_x", "/profiles/T_x_err", "/profiles/density",
                         "/profiles/T_x_err_tau", "/profiles/T_x_err_converged",
                         "/timeseries/power_in", "/timeseries/asymmetry",
                         "/pressure/tensor", "/pressure/tensor_err",
                         "/pressure/tensor_err_tau",
                         "/walls/collisions", "/stress/P_yy", "/stress/P_xy_err",
                         "/stress/wall_P_xy", "/transport/msd_x",
                         "/transport/vacf_x", "/transport/vacf_y_stripe",
                         "/snapshots/vx" };
  for (size_t k = 0; k < sizeof sets / sizeof *sets; k++)
    {
      double *da, *db;
      size_t ra, ca, rb, cb;
      ck_assert_msg (h5_read_dataset (fa, sets[k], &da, &ra, &ca, &st) == 0, "%s", st.msg);
      ck_assert_int_eq (h5_read_dataset (fb, sets[k], &db, &rb, &cb, &st), 0);
      ck_assert_uint_eq (ra * ca, rb * cb);
      ck_assert_msg (memcmp (da, db, ra * ca * sizeof *da) == 0, "%s differs", sets[k]);
      free (da);
      free (db);
    }
  const char *results[] = { "pressure", "temperature_err", "temperature_err_tau",
                            "temperature_err_converged", "power_in_err",
                            "power_in_err_tau", "granular_temperature_err_tau",
                            "collision_rate" };
  for (size_t k = 0; k < sizeof results / sizeof *results; k++)
    {
      double va = result (fa, results[k]), vb = result (fb, results[k]);
      ck_assert_msg (memcmp (&va, &vb, sizeof va) == 0, "%s: %.17g vs %.17g",
                     results[k], va, vb);
    }
  h5in_close (fa);
  h5in_close (fb);
  unlink (a);
  unlink (b);
  scene_free (s);
}
END_TEST

/* Two ensemble members through observe_next_member: each starts its own
 * schedules at its first sample, the transport averages count both,
 * snapshots are of the first member only, and no power interval spans the
 * gap between them (the tally jumps there, which would show). */
START_TEST (observers_run_an_ensemble)
{
  couette_scene *s = test_scene ();
  s->ensemble = 2;
  couette_status st;
  couette_observers *obs = observe_alloc (s, 10.0, &st);
  ck_assert_ptr_nonnull (obs);
  test_frame *t = frame_new (s->n, s->lx, s->ly);
  couette_tally tally;
  gsl_rng *r = seeded (52);
  size_t samples = 0;
  for (int member = 0; member < 2; member++)
    {
      double t0 = member ? 500.0 : 0.0;   /* the second member starts later */
      ck_assert (isinf (observe_next_time (obs)) && observe_next_time (obs) < 0);
      for (double time = t0; isfinite (time); time = observe_next_time (obs))
        {
          fake_state (t, &tally, r, time - t0);   /* a fresh engine's tally */
          t->f.t = time;
          if (member)
            tally.wall_work[0] += 1e6;      /* a jump between the members */
          ck_assert_int_eq (observe_sample (obs, &t->f, &tally, &st), 0);
          samples++;
        }
      ck_assert_int_eq (observe_next_member (obs, &st), 0);
    }
  char path[] = "/tmp/check_observe_ens.XXXXXX";
  close (mkstemp (path));
  write_observers (obs, path);
  hid_t f = h5in_open (path, &st);
  double members;
  ck_assert_int_eq (h5_read_scalar (f, "/transport", "members", &members, &st), 0);
  ck_assert_double_eq (members, 2.0);
  ck_assert (h5_has (f, "/transport/msd_x_err"));
  ck_assert_double_eq (result (f, "samples"), 2 * 21);   /* 0 .. 10 every 0.5 */
  ck_assert_double_eq_tol (result (f, "power_in"), 3.0, 1e-12);
  double *ts;
  size_t n, c;
  /* snapshots of the first member only: 4 */
  ck_assert_int_eq (h5_read_dataset (f, "/snapshots/t", &ts, &n, &c, &st), 0);
  ck_assert_uint_eq (n, 4);
  free (ts);
  ck_assert_int_eq (h5_read_dataset (f, "/timeseries/t", &ts, &n, &c, &st), 0);
  ck_assert_uint_eq (n, 22);
  ck_assert_double_eq (ts[11], 500.0);
  free (ts);
  h5in_close (f);
  unlink (path);
  observe_free (obs);
  frame_free (t);
  gsl_rng_free (r);
  scene_free (s);
}
END_TEST

/* --- with a real engine ------------------------------------------------ */

/* A run of SCENE_TEXT by its engine, measured into a file at PATH. */
static couette_scene *
simulate_into (const char *scene_text, char *path)
{
  couette_status st;
  couette_scene *s = scene_parse (scene_text, "test.ini", &st);
  ck_assert_msg (s != NULL, "%s", st.msg);
  gsl_rng *r = seeded (s->seed);
  couette_engine *e = engine_alloc (s, r, &st);
  ck_assert_msg (e != NULL, "%s", st.msg);
  ck_assert_int_eq (engine_step (e, engine_time (e) + s->relax, &st), 0);
  couette_observers *obs = observe_alloc (s, s->time, &st);
  ck_assert_msg (obs != NULL, "%s", st.msg);
  double end = engine_time (e) + s->time;
  ck_assert_msg (measure_until (s, e, obs, end, end, &st) == 0, "%s", st.msg);
  close (mkstemp (path));
  write_observers (obs, path);
  observe_free (obs);
  engine_free (e);
  gsl_rng_free (r);
  return s;
}


/* Elastic smooth disks in a periodic box, simulated by the event-driven
 * engine and measured by the observers.  Checks of the pressure module
 * against hard-disk physics:
 *   - Z = p A / (N T) against Henderson's equation of state
 *     (1 + nu^2/8) / (1 - nu)^2, good to ~0.3 % at nu = 0.3: the bound is
 *     4 statistical errors plus 0.3 %;
 *   - the collision rate against the exact equilibrium relation
 *     rate = 4 (Z - 1) sqrt(T / (pi m)) / sigma (from Z = 1 + 2 nu g(sigma)
 *     and rate = 2 n sigma g(sigma) sqrt(pi T / m)), within 4 errors.
 * Both fail if the virial tally, the kinetic part, the area or the rate
 * normalisation is off by a factor. */
START_TEST (elastic_hard_disks)
{
  static const char ini[] =
    "[box]\nLx = 60\nLy = 60\nperiodic = xy\n"
    "[particles]\narea_fraction = 0.3\n"
    "[collisions]\nmodel = smooth\ne_n = 1\n"
    "[init]\ntemperature = 1\nseed = 3\n"
    "[run]\ntime = 400\nrelax = 50\n"
    "[observe]\nprofiles = no\nsample_every = 0.5\npressure = yes\n"
    "msd = yes\nvacf = yes\ncorr_time = 10\n";
  couette_status st;
  char path[] = "/tmp/check_observe_gas.XXXXXX";
  couette_scene *s = simulate_into (ini, path);
  hid_t file = h5in_open (path, &st);
  double nu = s->area_fraction, sigma = scene_sigma (s);
  double Z = result (file, "Z"), Z_err = result (file, "Z_err");
  double T = result (file, "temperature");
  double rate = result (file, "collision_rate"), rate_err = result (file, "collision_rate_err");
  double henderson = (1.0 + nu * nu / 8.0) / ((1.0 - nu) * (1.0 - nu));
  ck_assert_msg (fabs (Z - henderson) < 4.0 * Z_err + 0.003 * henderson,
                 "Z = %g +- %g, Henderson %g", Z, Z_err, henderson);
  double k = 4.0 * sqrt (T / (M_PI * s->mass)) / sigma;
  double rate_want = k * (Z - 1.0);
  ck_assert_msg (fabs (rate - rate_want) < 4.0 * hypot (rate_err, k * Z_err),
                 "collision rate %g +- %g, from Z %g", rate, rate_err, rate_want);
  /* The MSD and the VACF of the same trajectories agree:
   * d(MSD)/dt / 2 = integral of c up to t.  At t = 9.5 (the slope by central
   * differences, the integral by the trapezoid rule on samples 0.5 apart,
   * which overestimates it by ~ 2.5 % where c falls fast at the start) the
   * bound is 5 %.  In y this needs the unwrapping across the periodic
   * boundary (image_y): a wrapped y would give a bounded MSD. */
  const char *dirs[2][2] = { { "/transport/msd_x", "/transport/vacf_x" },
                             { "/transport/msd_y", "/transport/vacf_y" } };
  for (int d = 0; d < 2; d++)
    {
      double *lag, *msd, *vacf, integral = 0.0;
      size_t n, c;
      ck_assert_int_eq (h5_read_dataset (file, "/transport/t", &lag, &n, &c, &st), 0);
      ck_assert_int_eq (h5_read_dataset (file, dirs[d][0], &msd, &n, &c, &st), 0);
      ck_assert_int_eq (h5_read_dataset (file, dirs[d][1], &vacf, &n, &c, &st), 0);
      ck_assert_uint_eq (n, 21);
      for (size_t l = 1; l < n - 1; l++)
        integral += (vacf[l] + vacf[l - 1]) / 2.0 * (lag[l] - lag[l - 1]);
      double slope = (msd[n - 1] - msd[n - 3]) / (2.0 * (lag[n - 1] - lag[n - 3]));
      ck_assert_msg (fabs (slope - integral) < 0.05 * integral,
                     "%s: D(t = %g) from the MSD %g, from the VACF %g",
                     dirs[d][0], lag[n - 2], slope, integral);
      free (lag);
      free (msd);
      free (vacf);
    }
  h5in_close (file);
  unlink (path);
  scene_free (s);
}
END_TEST


static double *
dataset (hid_t file, const char *name, size_t want)
{
  couette_status st;
  double *v;
  size_t n, c;
  ck_assert_msg (h5_read_dataset (file, name, &v, &n, &c, &st) == 0, "%s", st.msg);
  ck_assert_uint_eq (n * c, want);
  return v;
}

/* In a periodic box the collisional stress of the stripes, averaged over
 * the box, is the pair virial of the pressure module: the same
 * collisions, each spread over the stripes its centre line crosses
 * (including across the periodic boundary), so equal to round-off (1e-10
 * relative) with either engine.  A lost wrap, a wrong sign or a missing
 * 1/width fails it by a part in ten or more. */
START_TEST (stress_of_a_periodic_gas_is_its_virial)
{
  static const char *const engines[] = { "edmd", "dem" };
  for (int k = 0; k < 2; k++)
    {
      char ini[1024], path[] = "/tmp/check_observe_stress.XXXXXX";
      snprintf (ini, sizeof ini,
                "[box]\nLx = 20\nLy = 20\nperiodic = xy\n"
                "[particles]\narea_fraction = 0.4\n"
                "[collisions]\nmodel = smooth\ne_n = 1\n"
                "[init]\ntemperature = 1\nseed = 5\n"
                "[run]\nengine = %s\ntime = %s\nrelax = 1\n"
                "[observe]\nprofiles = no\nsample_every = 0.5\npressure = yes\n"
                "stress = yes\nstripe_width = 2.5\n",
                engines[k], k ? "3" : "40");
      couette_scene *s = simulate_into (ini, path);
      couette_status st;
      hid_t f = h5in_open (path, &st);
      double *coll = dataset (f, "/pressure/collisional", 4);
      double *xy = dataset (f, "/stress/P_xy_coll", 8), *yy = dataset (f, "/stress/P_yy_coll", 8);
      double mean_xy = 0, mean_yy = 0;
      for (int i = 0; i < 8; i++)
        {
          mean_xy += xy[i] / 8;
          mean_yy += yy[i] / 8;
        }
      ck_assert_msg (coll[3] > 0.1, "%s: collisional P_yy %g", engines[k], coll[3]);
      ck_assert_msg (fabs (mean_yy - coll[3]) < 1e-10 * coll[3], "%s: P_yy %.15g vs %.15g",
                     engines[k], mean_yy, coll[3]);
      ck_assert_msg (fabs (mean_xy - coll[2]) < 1e-10 * coll[3], "%s: P_xy %.15g vs %.15g",
                     engines[k], mean_xy, coll[2]);
      free (coll);
      free (xy);
      free (yy);
      h5in_close (f);
      unlink (path);
      scene_free (s);
    }
}
END_TEST

/* A sheared channel in a steady state carries the same momentum flux
 * through every plane: P_xy and P_yy of every stripe (kinetic plus
 * collisional, wall contacts counted from the wall line) equal those the
 * walls exert, and the two walls' equal each other.  Each within 5 of the
 * difference's block errors (40 comparisons: a 5-sigma bound fails by
 * chance with odds below 1e-4).  Leaving out the wall contacts drops the
 * two outer stripes' P_yy by a third, the kinetic part alone is 25 % of
 * P_yy in the bulk: either fails. */
START_TEST (stress_of_a_sheared_channel_is_flat)
{
  static const char ini[] =
    "[box]\nLx = 40\nLy = 40\nperiodic = x\n"
    "[particles]\nN = 240\n"
    "[collisions]\nmodel = smooth\ne_n = 0.99\n"
    "[walls]\nU = 5\n"
    "[init]\nv_d = 0\nseed = 2\n"
    "[run]\ntime = 300\nrelax = 100\n"
    "[observe]\nprofiles = no\nsample_every = 1\nstress = yes\nstripe_width = 4\n";
  char path[] = "/tmp/check_observe_flat.XXXXXX";
  couette_scene *s = simulate_into (ini, path);
  couette_status st;
  hid_t f = h5in_open (path, &st);
  const char *names[2][4] = { { "/stress/P_xy", "/stress/P_xy_err", "/stress/wall_P_xy",
                                "/stress/wall_P_xy_err" },
                              { "/stress/P_yy", "/stress/P_yy_err", "/stress/wall_P_yy",
                                "/stress/wall_P_yy_err" } };
  for (int q = 0; q < 2; q++)
    {
      double *v = dataset (f, names[q][0], 10), *e = dataset (f, names[q][1], 10);
      double *w = dataset (f, names[q][2], 2), *we = dataset (f, names[q][3], 2);
      ck_assert_msg (fabs (w[0] - w[1]) < 5 * hypot (we[0], we[1]),
                     "%s: walls %g +- %g, %g +- %g", names[q][2], w[0], we[0], w[1], we[1]);
      for (int i = 0; i < 10; i++)
        ck_assert_msg (fabs (v[i] - w[0]) < 5 * hypot (e[i], we[0]),
                       "%s[%d] = %g +- %g, wall %g +- %g", names[q][0], i, v[i], e[i],
                       w[0], we[0]);
      free (v);
      free (e);
      free (w);
      free (we);
    }
  h5in_close (f);
  unlink (path);
  scene_free (s);
}
END_TEST

int
main (void)
{
  Suite *s = suite_create ("observe");
  TCase *tc = tcase_create ("observe");
  tcase_set_timeout (tc, 30);
  tcase_add_test (tc, block_error_of_white_noise);
  tcase_add_test (tc, block_error_of_correlated_noise);
  tcase_add_test (tc, block_error_is_the_blocking_analysis);
  tcase_add_test (tc, block_error_of_a_short_run_is_not_converged);
  tcase_add_test (tc, block_error_needs_two_blocks);
  tcase_add_test (tc, observer_errors_are_blocking_errors);
  tcase_add_test (tc, profiles_of_a_sheared_uniform_gas);
  tcase_add_test (tc, profiles_without_spins_omit_T_rot);
  tcase_add_test (tc, transport_of_ballistic_disks);
  tcase_add_test (tc, transport_stripes_match_definition);
  tcase_add_test (tc, transport_member_errors);
  tcase_add_test (tc, observers_write_what_they_measured);
  tcase_add_test (tc, observers_resume_exactly);
  tcase_add_test (tc, observers_run_an_ensemble);
  tcase_add_test (tc, elastic_hard_disks);
  tcase_add_test (tc, stress_of_a_periodic_gas_is_its_virial);
  tcase_add_test (tc, stress_of_a_sheared_channel_is_flat);
  suite_add_tcase (s, tc);
  return check_run (s);
}
