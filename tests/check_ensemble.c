/* couette: the ensemble protocol (src/ensemble.h) and observe_merge.
 *
 *  - the same ensemble run in one process and in 2 or 3 worker processes
 *    gives the same observables to the last bit (the members' trajectories
 *    are the same bits, and every way adds each member's sums to the total
 *    in member order), and the same costs (collisions exactly);
 *  - the T(y) profile it perturbs with is the temperature of the base
 *    state, and the members differ from one another (the perturbation
 *    took effect);
 *  - observe_merge refuses observers in the middle of a member;
 *  - synthetic Ornstein-Uhlenbeck disks (VACF T exp(-t/tau) exactly,
 *    D = T tau) fed to observers member by member, sequentially and in
 *    two merged halves: the merged MSD and VACF equal the sequential ones,
 *    and the fits of transport/diffusion.h recover A = T, tau and
 *    D = T tau from both the MSD and the VACF.  */
#include <config.h>
#include <check.h>
#include "check_main.h"
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>
#include <gsl/gsl_rng.h>

#include "engine.h"
#include "ensemble.h"
#include "io/h5.h"
#include "io/state.h"
#include "observe/observe.h"
#include "scene.h"
#include "status.h"
#include "diffusion/diffusion.h"
#include <gsl/gsl_randist.h>

/* The paper's small cell (Fig. 10/11: 20 x 20, N = 50), short. */
static const char cell_ini[] =
  "[box]\nLx = 20\nLy = 20\n"
  "[particles]\nN = 50\n"
  "[collisions]\ne_n = 0.8\ne_t = -0.3\nmu = 0.2\n"
  "[walls]\nU = 5\n"
  "[init]\ntemperature = 10\nseed = 7\n"
  "[run]\ntime = 10\nrelax = 20\n"
  "[observe]\nsample_every = 0.5\nstripe_width = 4\nmsd = yes\nvacf = yes\n"
  "corr_time = 5\ntransport_stripe = 4\nensemble = 6\nensemble_relax = 5\n"
  "ensemble_profile_time = 10\npressure = yes\ntimeseries = 1\nsnapshots = 3\n"
  "wall_sequences = yes\nstress = yes\n";

typedef struct
{
  char path[64];
  ensemble_result res;
  int rc;
} run_out;

static void
run_ensemble (const char *ini, int jobs, run_out *o)
{
  couette_status st;
  couette_status_clear (&st);
  couette_scene *s = scene_parse (ini, "ensemble.ini", &st);
  ck_assert_msg (s != NULL, "%s", st.msg);
  gsl_rng *r = gsl_rng_alloc (gsl_rng_mt19937);
  gsl_rng_set (r, s->seed);
  couette_engine *e = engine_alloc (s, r, &st);
  ck_assert_msg (e != NULL, "%s", st.msg);
  couette_observers *obs = observe_alloc (s, s->time, &st);
  ck_assert_msg (obs != NULL, "%s", st.msg);
  strcpy (o->path, "/tmp/check_ensemble.XXXXXX");
  close (mkstemp (o->path));
  ensemble_options opt = { jobs, o->path, PROGRESS_NONE, 0, NULL, 0, 0, NULL };
  o->rc = ensemble_run (s, e, obs, &opt, &o->res, &st);
  ck_assert_msg (o->rc == 0, "jobs %d: %s", jobs, st.msg);
  char *argv[] = { "check_ensemble", NULL };
  h5_provenance prov = { 1, argv, 1, NULL, NULL };
  h5out *out = h5out_create (o->path, &prov, &st);
  ck_assert_ptr_nonnull (out);
  ck_assert_int_eq (ensemble_write (&o->res, s, out, &st), 0);
  hid_t g = h5out_group (out, "/state", &st);
  couette_store store = h5_store (&g);
  ck_assert_int_eq (engine_save (e, &store, &st), 0);
  H5Gclose (g);
  ck_assert_msg (observe_write (obs, out, &st) == 0, "%s", st.msg);
  ck_assert_int_eq (h5out_commit (out, &st), 0);
  observe_free (obs);
  engine_free (e);
  gsl_rng_free (r);
  scene_free (s);
}

/* max |a - b| / max |a| over a dataset (NaN where both are NaN is equal) */
static double
dataset_diff (hid_t fa, hid_t fb, const char *name)
{
  couette_status st;
  double *a, *b;
  size_t ra, ca, rb, cb;
  ck_assert_msg (h5_read_dataset (fa, name, &a, &ra, &ca, &st) == 0, "%s: %s", name, st.msg);
  ck_assert_msg (h5_read_dataset (fb, name, &b, &rb, &cb, &st) == 0, "%s: %s", name, st.msg);
  ck_assert_uint_eq (ra * ca, rb * cb);
  double scale = 0.0, diff = 0.0;
  for (size_t i = 0; i < ra * ca; i++)
    {
      if (isnan (a[i]) && isnan (b[i]))
        continue;
      ck_assert_msg (isfinite (a[i]) == isfinite (b[i]), "%s[%zu]: %g vs %g", name, i,
                     a[i], b[i]);
      scale = fmax (scale, fabs (a[i]));
      diff = fmax (diff, fabs (a[i] - b[i]));
    }
  free (a);
  free (b);
  return scale > 0 ? diff / scale : diff;
}

static double
attr (hid_t f, const char *obj, const char *name)
{
  couette_status st;
  double v = NAN;
  ck_assert_msg (h5_read_scalar (f, obj, name, &v, &st) == 0, "%s", st.msg);
  return v;
}

/* (The synthetic test below adds samples one by one and, merged, by
 * halves.)  Sums of the same terms added in another order differ by a few ulps of
 * the largest partial sum (seen: 2e-16 for the means): bound 1e-12.  The
 * member errors (*_err) are square roots of <f^2> - <f>^2, which
 * cancels: their round-off is amplified by <f>^2 / (2 var f), up to ~1e5
 * where the members agree closely (c(0) of the synthetic test below:
 * relative spread ~3e-3; seen 1e-12 there, 8e-14 in the engine runs):
 * bound 1e-9.  Any real difference between the members (another
 * trajectory: the dynamics is chaotic) shows at the 1e-2 level or more. */
#define ROUNDOFF 1e-12
#define ROUNDOFF_ERR 1e-9

static double
tolerance_of (const char *name)
{
  return strstr (name, "_err") ? ROUNDOFF_ERR : ROUNDOFF;
}

START_TEST (parallel_equals_sequential)
{
  run_out seq, par[2];
  run_ensemble (cell_ini, 1, &seq);
  run_ensemble (cell_ini, 2, &par[0]);
  run_ensemble (cell_ini, 3, &par[1]);
  couette_status st;
  hid_t fs = h5in_open (seq.path, &st);
  ck_assert_msg (fs >= 0, "%s", st.msg);
  static const char *const sets[] = {
    "/transport/msd_x", "/transport/msd_y", "/transport/vacf_x", "/transport/vacf_y",
    "/transport/msd_x_err", "/transport/vacf_x_err", "/transport/vacf_x_stripe",
    "/transport/vacf_y_stripe", "/transport/stripe_pairs", "/transport/pairs",
    "/transport/mean_dx", "/profiles/density", "/profiles/u_x", "/profiles/T_x",
    "/profiles/T_x_err", "/profiles/T_x_err_tau", "/profiles/T_x_err_converged",
    "/profiles/T_rot", "/pressure/tensor", "/pressure/tensor_err",
    "/pressure/tensor_err_tau", "/stress/P_xy", "/stress/P_yy_coll", "/stress/P_xy_err",
    "/stress/wall_P_yy",
    "/walls/collisions", "/walls/sequences", "/walls/work", "/timeseries/t",
    "/timeseries/power_in", "/timeseries/asymmetry", "/snapshots/vx",
    "/ensemble/T", "/state/vx" };
  for (int p = 0; p < 2; p++)
    {
      hid_t fp = h5in_open (par[p].path, &st);
      ck_assert_msg (fp >= 0, "%s", st.msg);
      for (size_t k = 0; k < sizeof sets / sizeof *sets; k++)
        {
          double d = dataset_diff (fs, fp, sets[k]);
          ck_assert_msg (d == 0, "jobs %d: %s differs by %g (relative)", p + 2, sets[k], d);
        }
      static const char *const results[] = { "pressure", "temperature_err",
                                              "temperature_err_tau",
                                              "temperature_err_converged",
                                              "power_in", "granular_temperature",
                                              "samples" };
      for (size_t k = 0; k < sizeof results / sizeof *results; k++)
        {
          double a = attr (fs, "/results", results[k]), b = attr (fp, "/results", results[k]);
          ck_assert_msg (a == b || (isnan (a) && isnan (b)), "jobs %d: %s %.17g vs %.17g",
                         p + 2, results[k], a, b);
        }
      ck_assert_double_eq (attr (fp, "/transport", "members"), 6.0);
      ck_assert_double_eq (attr (fp, "/", "ensemble_members"), 6.0);
      ck_assert_double_eq (attr (fp, "/", "ensemble_jobs"), p + 2);
      /* collisions are counted exactly */
      ck_assert_double_eq (attr (fp, "/", "ensemble_collisions"),
                           attr (fs, "/", "ensemble_collisions"));
      ck_assert (par[p].res.measure.collisions == seq.res.measure.collisions);
      ck_assert (par[p].res.measure.collisions > 0);
      h5in_close (fp);
      unlink (par[p].path);
      ensemble_result_free (&par[p].res);
    }
  /* six members of 21 samples each */
  ck_assert_double_eq (attr (fs, "/results", "samples"), 6 * 21);
  h5in_close (fs);
  unlink (seq.path);
  ensemble_result_free (&seq.res);
}
END_TEST

/* The T(y) used is finite and positive in every stripe, every member
 * starts at base + ensemble_relax, and the members differ (their
 * perturbations took effect): their first kinetic energies differ. */
START_TEST (members_differ_and_profile_is_sane)
{
  run_out seq;
  run_ensemble (cell_ini, 1, &seq);
  ck_assert_uint_eq (seq.res.stripes, 5);
  for (size_t i = 0; i < seq.res.stripes; i++)
    ck_assert_msg (isfinite (seq.res.T[i]) && seq.res.T[i] > 0, "T[%zu] = %g", i,
                   seq.res.T[i]);
  couette_status st;
  hid_t f = h5in_open (seq.path, &st);
  double *t, *e;
  size_t n, c;
  ck_assert_int_eq (h5_read_dataset (f, "/timeseries/t", &t, &n, &c, &st), 0);
  ck_assert_int_eq (h5_read_dataset (f, "/timeseries/e_trans", &e, &n, &c, &st), 0);
  ck_assert_uint_eq (n, 6 * 11);           /* rows every 1 over 10, per member */
  /* each member starts at the same time (base + ensemble_relax) ... */
  ck_assert_double_eq (t[0], t[11]);
  ck_assert_double_eq_tol (t[0], 20.0 + 10.0 + 5.0, 1e-9);
  /* ... from a perturbed copy of the same state: energies differ */
  ck_assert_msg (e[0] != e[11] && e[11] != e[22], "members 0, 1, 2 start with "
                 "kinetic energy %.17g %.17g %.17g", e[0], e[11], e[22]);
  free (t);
  free (e);
  h5in_close (f);
  unlink (seq.path);
  ensemble_result_free (&seq.res);
}
END_TEST

/* The protocol's scene keys: defaults, and the ranges the manual gives
 * (ensemble_relax >= 0, ensemble_profile_time > 0). */
START_TEST (scene_keys)
{
  couette_status st;
  couette_scene *s = scene_parse ("[box]\nLx = 20\nLy = 20\n[particles]\nN = 10\n[collisions]\ne_n = 0.9\n[run]\ntime = 10\n[walls]\nU = 5\n",
                                  "keys.ini", &st);
  ck_assert_msg (s != NULL, "%s", st.msg);
  ck_assert_double_eq (s->ensemble_relax, 20.0);
  ck_assert_double_eq (s->ensemble_profile_time, 100.0);
  ck_assert (!ensemble_wanted (s));          /* ensemble = 1, no msd */
  scene_free (s);
  s = scene_parse ("[box]\nLx = 20\nLy = 20\n[particles]\nN = 10\n[collisions]\ne_n = 0.9\n[run]\ntime = 10\n[walls]\nU = 5\n[observe]\n"
                   "msd = yes\nensemble = 3\nensemble_relax = 0\n"
                   "ensemble_profile_time = 2.5\n", "keys.ini", &st);
  ck_assert_msg (s != NULL, "%s", st.msg);
  ck_assert (ensemble_wanted (s));
  ck_assert_double_eq (s->ensemble_relax, 0.0);
  ck_assert_double_eq (s->ensemble_profile_time, 2.5);
  scene_free (s);
  static const char *const bad[] = { "ensemble_relax = -1\n",
                                     "ensemble_profile_time = 0\n",
                                     "ensemble_profile_time = x\n" };
  for (size_t k = 0; k < 3; k++)
    {
      char ini[256];
      snprintf (ini, sizeof ini, "[box]\nLx = 20\nLy = 20\n[particles]\nN = 10\n[collisions]\ne_n = 0.9\n[run]\ntime = 10\n[walls]\nU = 5\n"
                "[observe]\n%s", bad[k]);
      s = scene_parse (ini, "keys.ini", &st);
      ck_assert_msg (s == NULL, "accepted %s", bad[k]);
      ck_assert_msg (strstr (st.msg, "observe.ensemble_") != NULL, "%s", st.msg);
    }
}
END_TEST

START_TEST (merge_refuses_a_running_member)
{
  couette_status st;
  couette_scene *s = scene_parse (cell_ini, "ensemble.ini", &st);
  ck_assert_ptr_nonnull (s);
  couette_observers *a = observe_alloc (s, s->time, &st);
  couette_observers *b = observe_alloc (s, s->time, &st);
  gsl_rng *r = gsl_rng_alloc (gsl_rng_mt19937);
  couette_engine *e = engine_alloc (s, r, &st);
  couette_frame f;
  engine_frame (e, &f);
  ck_assert_int_eq (observe_sample (b, &f, engine_tally (e), &st), 0);
  ck_assert_int_ne (observe_merge (a, b, &st), 0);
  ck_assert_int_ne (observe_first_member (b, 3, &st), 0);
  ck_assert_int_eq (observe_next_member (b, &st), 0);
  ck_assert_msg (observe_merge (a, b, &st) == 0, "%s", st.msg);
  engine_free (e);
  gsl_rng_free (r);
  observe_free (a);
  observe_free (b);
  scene_free (s);
}
END_TEST


/* --- synthetic Ornstein-Uhlenbeck disks ------------------------------- */

enum { OU_N = 50, OU_MEMBERS = 4 };
static const double OU_T = 1.0, OU_TAU = 5.0;

static const char ou_ini[] =
  "[box]\nLx = 1000\nLy = 1000\nperiodic = xy\n"
  "[particles]\nN = 50\n"
  "[collisions]\nmodel = smooth\ne_n = 1\n"
  "[run]\ntime = 2000\n"
  "[observe]\nprofiles = no\nsample_every = 0.5\nmsd = yes\nvacf = yes\n"
  "corr_time = 50\nensemble = 4\n";

/* Member M of the OU ensemble into OBS: every velocity component an exact
 * OU process of variance T and correlation time tau (sampled at the
 * sample interval), positions by the trapezoid rule, from an RNG seeded
 * by M alone (so any split of the members sees the same data). */
static void
ou_member (couette_observers *obs, const couette_scene *s, int m)
{
  static double x[OU_N], y[OU_N], vx[OU_N], vy[OU_N];
  couette_frame f = { .n = OU_N, .lx = s->lx, .ly = s->ly, .x = x, .y = y,
                      .vx = vx, .vy = vy, .mass = 1, .inertia = 0.4, .radius = 1 };
  couette_tally tally;
  tally_reset (&tally);
  gsl_rng *r = gsl_rng_alloc (gsl_rng_mt19937);
  gsl_rng_set (r, 1000 + (unsigned long) m);
  double dt = s->sample_every, q = exp (-dt / OU_TAU), kick = sqrt (OU_T * (1 - q * q));
  for (int i = 0; i < OU_N; i++)
    {
      x[i] = 500.0;
      y[i] = 0.0;
      vx[i] = gsl_ran_gaussian (r, sqrt (OU_T));
      vy[i] = gsl_ran_gaussian (r, sqrt (OU_T));
    }
  couette_status st;
  double t0 = 100.0 * m;
  for (double t = observe_next_time (obs); isfinite (t) || t < 0; t = observe_next_time (obs))
    {
      f.t = isfinite (t) ? t : t0;
      ck_assert_int_eq (observe_sample (obs, &f, &tally, &st), 0);
      for (int i = 0; i < OU_N; i++)
        {
          double ux = vx[i] * q + kick * gsl_ran_gaussian (r, 1.0);
          double uy = vy[i] * q + kick * gsl_ran_gaussian (r, 1.0);
          x[i] += (vx[i] + ux) / 2 * dt;
          y[i] += (vy[i] + uy) / 2 * dt;
          vx[i] = ux;
          vy[i] = uy;
        }
    }
  ck_assert_int_eq (observe_next_member (obs, &st), 0);
  gsl_rng_free (r);
}

static void
write_obs (couette_observers *obs, const char *path)
{
  couette_status st;
  char *argv[] = { "check_ensemble", NULL };
  h5_provenance prov = { 1, argv, 1, NULL, NULL };
  h5out *out = h5out_create (path, &prov, &st);
  ck_assert_ptr_nonnull (out);
  ck_assert_msg (observe_write (obs, out, &st) == 0, "%s", st.msg);
  ck_assert_int_eq (h5out_commit (out, &st), 0);
}

static double *
read_set (hid_t f, const char *name, size_t *n)
{
  couette_status st;
  double *d;
  size_t c;
  ck_assert_msg (h5_read_dataset (f, name, &d, n, &c, &st) == 0, "%s", st.msg);
  return d;
}

START_TEST (ou_disks_merged_and_fitted)
{
  couette_status st;
  couette_scene *s = scene_parse (ou_ini, "ou.ini", &st);
  ck_assert_msg (s != NULL, "%s", st.msg);
  couette_observers *seq = observe_alloc (s, s->time, &st);
  couette_observers *lo = observe_alloc (s, s->time, &st);
  couette_observers *hi = observe_alloc (s, s->time, &st);
  couette_observers *merged = observe_alloc (s, s->time, &st);
  ck_assert_int_eq (observe_first_member (hi, 2, &st), 0);
  for (int m = 0; m < OU_MEMBERS; m++)
    {
      ou_member (seq, s, m);
      ou_member (m < 2 ? lo : hi, s, m);
    }
  ck_assert_int_eq (observe_merge (merged, lo, &st), 0);
  ck_assert_int_eq (observe_merge (merged, hi, &st), 0);
  char pa[] = "/tmp/check_ensemble_ou_a.XXXXXX", pb[] = "/tmp/check_ensemble_ou_b.XXXXXX";
  close (mkstemp (pa));
  close (mkstemp (pb));
  write_obs (seq, pa);
  write_obs (merged, pb);
  hid_t fa = h5in_open (pa, &st), fb = h5in_open (pb, &st);
  static const char *const sets[] = { "/transport/msd_x", "/transport/msd_y",
    "/transport/vacf_x", "/transport/vacf_y", "/transport/msd_x_err",
    "/transport/vacf_x_err" };
  for (size_t k = 0; k < sizeof sets / sizeof *sets; k++)
    {
      double d = dataset_diff (fa, fb, sets[k]);
      ck_assert_msg (d <= tolerance_of (sets[k]), "%s differs by %g", sets[k], d);
    }
  ck_assert_double_eq (attr (fb, "/transport", "members"), OU_MEMBERS);

  /* the fits, on the merged functions (default windows: the MSD's second
   * half of the lags [25, 50], the VACF's all lags).  Expected: A = T = 1,
   * tau = 5, D = T tau = 5 both ways (the trapezoid positions add
   * (dt/tau)^2/12 ~ 1e-3; the MSD slope on [25, 50] is 2 T tau (1 -
   * exp(-t/tau)), low by ~0.3 %).  Statistics: 200 (disk, member)
   * trajectories of 2000 give 8000 independent stretches of 50, so the
   * MSD at the longest lags is good to ~sqrt(2/8000) ~ 1.6 % and the
   * slope on the window to ~2-3 %; the VACF's A to ~0.3 % and tau to ~1 %.
   * The bounds are ~4 of those: 10 % for D from the MSD, 2 % for A, 5 %
   * for tau and D_vacf. */
  size_t n;
  double *t = read_set (fb, "/transport/t", &n);
  double *msd = read_set (fb, "/transport/msd_x", &n);
  double *msd_err = read_set (fb, "/transport/msd_x_err", &n);
  double *vacf = read_set (fb, "/transport/vacf_x", &n);
  double *vacf_err = read_set (fb, "/transport/vacf_x_err", &n);
  ck_assert_uint_eq (n, 101);
  diffusion_window none = { NAN, NAN };
  diffusion_estimate est;
  ck_assert_msg (diffusion_fit (t, n, msd, msd_err, vacf, vacf_err, none, none, &est, &st)
                 == 0, "%s", st.msg);
  double D = OU_T * OU_TAU;
  ck_assert_msg (fabs (est.D_slope - D) <= 0.10 * D, "D_slope = %g +- %g, want %g",
                 est.D_slope, est.D_slope_err, D);
  ck_assert_msg (fabs (est.vacf.A - OU_T) <= 0.02 * OU_T, "A = %g +- %g", est.vacf.A,
                 est.vacf.A_err);
  ck_assert_msg (fabs (est.vacf.tau - OU_TAU) <= 0.05 * OU_TAU, "tau = %g +- %g",
                 est.vacf.tau, est.vacf.tau_err);
  ck_assert_msg (fabs (est.vacf.D - D) <= 0.05 * D, "D_vacf = %g +- %g", est.vacf.D,
                 est.vacf.D_err);
  free (t); free (msd); free (msd_err); free (vacf); free (vacf_err);
  h5in_close (fa);
  h5in_close (fb);
  unlink (pa);
  unlink (pb);
  observe_free (seq);
  observe_free (lo);
  observe_free (hi);
  observe_free (merged);
  scene_free (s);
}
END_TEST

int
main (void)
{
  Suite *s = suite_create ("ensemble");
  TCase *tc = tcase_create ("ensemble");
  tcase_set_timeout (tc, 60);
  tcase_add_test (tc, parallel_equals_sequential);
  tcase_add_test (tc, members_differ_and_profile_is_sane);
  tcase_add_test (tc, scene_keys);
  tcase_add_test (tc, merge_refuses_a_running_member);
  tcase_add_test (tc, ou_disks_merged_and_fitted);
  suite_add_tcase (s, tc);
  return check_run (s);
}
