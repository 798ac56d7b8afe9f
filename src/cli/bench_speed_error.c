/* couette bench --speed-error: the soft-sphere engine's error against the
 * event-driven engine at each cost, on the paper's cell; the statistics
 * over seeds are the library's (seeds.h). */
#include <config.h>
#include "cli/bench.h"
#include "cli/commands.h"
#include "dem/dem.h"
#include "engine.h"
#include "io/read.h"
#include "io/file.h"
#include "measure.h"
#include "pool.h"
#include "seeds.h"
#include "observe/observe.h"
#include "scene.h"
#include "clock.h"

#include <gsl/gsl_rng.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

static int
read_column (h5file *file, const char *name, double **out, size_t *n,
             couette_status *status)
{
  size_t rows, cols;
  char path[64];
  snprintf (path, sizeof path, "/profiles/%s", name);
  if (h5file_read (file, path, out, &rows, &cols, status))
    return status->code;
  *n = rows * cols;
  return 0;
}

/* Profiles from the observers' file. */
static int
read_profiles (const char *path, seeds_run *r, couette_status *status)
{
  h5file *file = h5file_open (path, status);
  double *t_y = NULL, *t_y_err = NULL;
  size_t n, k;
  int rc;

  if (!file)
    return status->code;
  rc = read_column (file, "density", &r->density, &r->stripes, status);
  if (!rc) rc = read_column (file, "density_err", &r->density_err, &n, status);
  if (!rc) rc = read_column (file, "u_x", &r->u_x, &n, status);
  if (!rc) rc = read_column (file, "u_x_err", &r->u_x_err, &n, status);
  if (!rc) rc = read_column (file, "T_x", &r->temp, &n, status);
  if (!rc) rc = read_column (file, "T_x_err", &r->temp_err, &n, status);
  if (!rc) rc = read_column (file, "T_y", &t_y, &n, status);
  if (!rc) rc = read_column (file, "T_y_err", &t_y_err, &n, status);
  h5file_close (file);
  if (!rc)
    for (k = 0; k < r->stripes; k++)
      {
        r->temp[k] = 0.5 * (r->temp[k] + t_y[k]);
        /* T_x and T_y errors combined as if independent. */
        r->temp_err[k] = 0.5 * hypot (r->temp_err[k], t_y_err[k]);
      }
  free (t_y);
  free (t_y_err);
  return rc;
}

/* Run SCENE (either engine) through relaxation and measurement, sampling
 * the observers as `couette simulate` does, and return the profiles. */
static int
run_scene (const couette_scene *scene, seeds_run *out, couette_status *status)
{
  gsl_rng *rng = gsl_rng_alloc (gsl_rng_mt19937);
  couette_engine *engine = NULL;
  couette_observers *obs = NULL;
  h5out *file = NULL;
  char path[] = "/tmp/couette-speed-error-XXXXXX";
  char target[64];
  h5_provenance prov = { 0, NULL, scene->seed, scene->text, scene->path };
  double cpu0;
  int fd, rc = 0;

  memset (out, 0, sizeof *out);
  if (!rng)
    return couette_fail (status, COUETTE_ENOMEM, "bench: no memory for the RNG");
  gsl_rng_set (rng, scene->seed);
  cpu0 = clock_cpu_seconds ();
  if (!(engine = engine_alloc (scene, rng, status))
      || (rc = engine_step (engine, scene->relax, status))
      || !(obs = observe_alloc (scene, scene->time, status)))
    goto done;
  observe_start (obs, scene->relax);
  if ((rc = measure_until (scene, engine, obs, scene->relax + scene->time,
                           scene->relax + scene->time, status)))
    goto done;
  out->cpu = clock_cpu_seconds () - cpu0;
  out->cpu_per_time = out->cpu / (scene->relax + scene->time);

  fd = mkstemp (path);
  if (fd < 0)
    {
      rc = couette_fail (status, COUETTE_EIO, "bench: no temporary file in /tmp");
      goto done;
    }
  close (fd);
  unlink (path);
  snprintf (target, sizeof target, "%s.h5", path);
  if (!(file = h5out_create (target, &prov, status))
      || (rc = observe_write (obs, file, status)))
    goto done;
  rc = h5out_commit (file, status);
  file = NULL;
  if (!rc)
    rc = read_profiles (target, out, status);
  unlink (target);

done:
  if (!rc && status->code)
    rc = status->code;
  h5out_abort (file);
  observe_free (obs);
  engine_free (engine);
  gsl_rng_free (rng);
  return rc;
}

/* The runs of one batch: scenes in, profiles out. */
typedef struct
{
  couette_scene *const *scenes;
  seeds_run *out;
} batch;

/* In a child of the pool: run scene K, its profiles into FD. */
static int
run_child (void *ctx, size_t k, int fd)
{
  const couette_scene *scene = ((const batch *) ctx)->scenes[k];
  seeds_run r;
  couette_status status;
  int rc;
  couette_status_clear (&status);
  rc = run_scene (scene, &r, &status);
  if (pool_write (fd, &rc, sizeof rc))
    return 1;
  if (rc)
    {
      char msg[sizeof status.msg];
      snprintf (msg, sizeof msg, "%s", status.msg);
      return pool_write (fd, msg, sizeof msg) ? 1 : 0;
    }
  if (pool_write (fd, &r.stripes, sizeof r.stripes)
      || pool_write (fd, &r.cpu, sizeof r.cpu)
      || pool_write (fd, &r.cpu_per_time, sizeof r.cpu_per_time)
      || pool_write (fd, r.density, r.stripes * sizeof (double))
      || pool_write (fd, r.u_x, r.stripes * sizeof (double))
      || pool_write (fd, r.temp, r.stripes * sizeof (double))
      || pool_write (fd, r.density_err, r.stripes * sizeof (double))
      || pool_write (fd, r.u_x_err, r.stripes * sizeof (double))
      || pool_write (fd, r.temp_err, r.stripes * sizeof (double)))
    return 1;
  seeds_run_free (&r);
  return 0;
}

/* In the parent: run K's profiles from FD. */
static int
read_child (void *ctx, size_t k, int fd, couette_status *status)
{
  seeds_run *r = &((batch *) ctx)->out[k];
  int rc;
  double **cols[6];
  size_t j;
  memset (r, 0, sizeof *r);
  if (pool_read (fd, &rc, sizeof rc))
    return couette_fail (status, COUETTE_EIO, "bench: a run's process died");
  if (rc)
    {
      char msg[sizeof status->msg];
      if (pool_read (fd, msg, sizeof msg))
        msg[0] = 0;
      msg[sizeof msg - 1] = 0;
      return couette_fail (status, rc, "%s", msg);
    }
  if (pool_read (fd, &r->stripes, sizeof r->stripes)
      || pool_read (fd, &r->cpu, sizeof r->cpu)
      || pool_read (fd, &r->cpu_per_time, sizeof r->cpu_per_time))
    return couette_fail (status, COUETTE_EIO, "bench: a run's process died");
  cols[0] = &r->density;
  cols[1] = &r->u_x;
  cols[2] = &r->temp;
  cols[3] = &r->density_err;
  cols[4] = &r->u_x_err;
  cols[5] = &r->temp_err;
  for (j = 0; j < 6; j++)
    {
      *cols[j] = malloc (r->stripes * sizeof (double));
      if (!*cols[j] || pool_read (fd, *cols[j], r->stripes * sizeof (double)))
        {
          seeds_run_free (r);
          return couette_fail (status, COUETTE_EIO, "bench: a run's process died");
        }
    }
  return 0;
}

/* Run the N scenes SCENES[0..N-1] (independent: other seeds), JOBS at a
 * time in worker processes (each times its own CPU), and return their
 * profiles in OUT[0..N-1]. */
static int
run_batch (couette_scene *const *scenes, size_t n, int jobs, seeds_run *out,
           couette_status *status)
{
  int rc = 0;
  if (jobs <= 1)
    {
      for (size_t i = 0; i < n && !rc; i++)
        rc = run_scene (scenes[i], &out[i], status);
      return rc;
    }
  batch b = { scenes, out };
  return pool_run (n, jobs, run_child, read_child, &b, status);
}

static void
print_ensemble (const char *label, const seeds_summary *e)
{
  double ly = e->ly;
  size_t k;
  for (k = 0; k < e->stripes; k++)
    printf ("profile %s y=%.3g density=%.4g+-%.2g u_x=%.4g+-%.2g T=%.4g+-%.2g\n",
            label, -0.5 * ly + ((double) k + 0.5) * ly / (double) e->stripes,
            e->mean[0][k], e->se[0][k], e->mean[1][k], e->se[1][k],
            e->mean[2][k], e->se[2][k]);
}

static void
speed_error_usage (FILE *out)
{
  fprintf (out,
           "Usage: couette bench --speed-error [--time T] [--relax T] [--v_d V] [--e_n E]...\n"
           "                                   [--overlap F]... [--steps-per-contact S]...\n"
           "                                   [--ref-seeds K] [--dem-seeds M] [--jobs J]\n"
           "                                   [--data FILE] [--profiles]\n"
           "For the paper's cell (N = 240, Lx = Ly = 40, r = 1, U = 5, e_t = -0.3,\n"
           "mu = 0.2, v_d = 2.5 so that the band forms at the upper wall in every\n"
           "run) run the event-driven engine as the reference from K independent\n"
           "seeds (default 16: seeds 1..K) and the soft-sphere engine from M seeds\n"
           "(default 6: seeds 1001..1000+M) for each overlap bound F\n"
           "(run.max_overlap; default 0.04 0.02 0.01 0.005) and time step t_c / S\n"
           "(default S = 20 50 100); every run relaxes RELAX (default 100) then\n"
           "measures TIME (default 300) time units.  J runs (default 2) go at once,\n"
           "in forked processes.  Each engine's profile (density, u_x, T) is the\n"
           "mean over its seeds, its standard error the scatter of the seeds over\n"
           "sqrt(seeds); the error of a setting, err_X, is the root mean square\n"
           "over the stripes of (dem mean - edmd mean) / sqrt(se_edmd^2 + se_dem^2),\n"
           "the difference in units of its combined standard error.  Prints\n"
           "  bench speed-error e_n=... engine=edmd seeds=K cpu_per_time=...\n"
           "  bench speed-error e_n=... engine=edmd-half err_density=... rms=...\n"
           "    (half of the reference seeds against the other half: noise alone;\n"
           "    the rms of the standardized differences, averaged over 200 random\n"
           "    balanced splits, over all fields should be near 1; check_half=ok\n"
           "    if in [0.5, 2])\n"
           "  bench speed-error e_n=... overlap=... dt=... cpu_per_time=...\n"
           "    err_density=... err_u_x=... err_T=...\n"
           "and last, for each e_n, the cheapest setting with every err_X <= 2:\n"
           "  cheapest_within_2se e_n=... overlap=... dt=... cost_ratio=...\n"
           "(cost_ratio: its CPU seconds per time unit over the event-driven\n"
           "engine's), or `cheapest_within_2se e_n=... none reason=...'.\n"
           "--data FILE writes the same as columns for reproduce/speed-error;\n"
           "--profiles prints the ensembles' profiles too; A = <y>/(Ly/2) from the\n"
           "mean density profile says where the dense band sits.\n");
}

#define MAX_LIST 8
#define MAX_SEEDS 64

static int
list_value (int argc, char **argv, int *k, const char *key, double *list,
            size_t *n, int *given)
{
  double v;
  int rc = bench_option_value (argc, argv, k, key, &v);
  if (rc <= 0)
    return rc;
  if (!*given)
    *n = 0;
  *given = 1;
  if (*n == MAX_LIST)
    {
      cli_error ("bench", "%s: at most %d values", key, MAX_LIST);
      return -1;
    }
  list[(*n)++] = v;
  return 1;
}

/* Build the scenes of one seeds_summary: seeds FIRST .. FIRST+K-1; for the
 * soft-sphere engine with overlap bound OVERLAP and dt = t_c / SPC
 * (*PARAMS gets the resolved parameters). */
static int
ensemble_scenes (double e_n, const char *engine, double overlap, double spc,
                 double v_d, double relax, double time, uint64_t first, size_t k,
                 couette_scene **scenes, dem_params *params, couette_status *status)
{
  size_t i;
  for (i = 0; i < k; i++)
    {
      scenes[i] = bench_paper_cell (e_n, "walton", engine, 0, 0, v_d, relax, time, first + i,
                                    status);
      if (!scenes[i])
        return status->code ? status->code : COUETTE_EINVAL;
      if (!strcmp (engine, "dem"))
        {
          scenes[i]->dem_max_overlap = overlap;
          if (dem_params_resolve (scenes[i], params, status))
            return status->code;
          scenes[i]->dem_dt = params->t_contact / spc;
        }
    }
  return 0;
}

static int
run_ensemble (double e_n, const char *engine, double overlap, double spc,
              double v_d, double relax, double time, uint64_t first, size_t k, int jobs,
              seeds_summary *e, dem_params *params, couette_status *status)
{
  couette_scene *scenes[MAX_SEEDS] = { 0 };
  seeds_run runs[MAX_SEEDS];
  size_t i;
  int rc;
  memset (runs, 0, sizeof runs);
  rc = ensemble_scenes (e_n, engine, overlap, spc, v_d, relax, time, first, k, scenes,
                        params, status);
  if (!rc)
    rc = run_batch (scenes, k, jobs, runs, status);
  if (!rc)
    rc = seeds_summarize (runs, k, scenes[0]->ly, e, status);
  for (i = 0; i < k; i++)
    {
      scene_free (scenes[i]);
      seeds_run_free (&runs[i]);
    }
  return rc;
}

/* The reference split in halves, to validate the statistic: the runs
 * are exchangeable, so any balanced split of them differs by noise
 * alone.  One split gives a noisy rms -- the 3 x stripes z are strongly
 * correlated (the band's position moves density, u_x and T of all
 * stripes together), so they hold only a few independent numbers, and
 * single splits of 16 runs gave rms 0.4 .. 2.4 (measured) -- so the check
 * averages the mean z^2 of each field over SPLITS random balanced splits
 * (fixed RNG seed: the same answer every time) and reports the root of
 * that average in ERR[0..2], and over all fields in *RMS. */
#define SPLITS 200

static int
half_ensembles (double e_n, double v_d, double relax, double time, size_t k, int jobs,
                seeds_summary *whole, double *err, double *rms, couette_status *status)
{
  couette_scene *scenes[MAX_SEEDS] = { 0 };
  seeds_run runs[MAX_SEEDS], order[MAX_SEEDS];
  size_t i, j, half = k / 2, perm[MAX_SEEDS];
  double field_sum[3] = { 0, 0, 0 }, all_sum = 0;
  gsl_rng *rng = NULL;
  int rc, f, sp;
  memset (runs, 0, sizeof runs);
  rc = ensemble_scenes (e_n, "edmd", 0, 0, v_d, relax, time, 1, k, scenes, NULL, status);
  if (!rc)
    rc = run_batch (scenes, k, jobs, runs, status);
  if (!rc)
    rc = seeds_summarize (runs, k, scenes[0]->ly, whole, status);
  if (!rc && !(rng = gsl_rng_alloc (gsl_rng_mt19937)))
    rc = couette_fail (status, COUETTE_ENOMEM, "bench: no memory for the RNG");
  if (rng)
    gsl_rng_set (rng, 20261213);
  for (i = 0; i < k; i++)
    perm[i] = i;
  for (sp = 0; sp < SPLITS && !rc; sp++)
    {
      seeds_summary h1, h2;
      double sum2_all = 0;
      size_t used_all = 0;
      if (sp > 0)      /* split 0: seeds 1..K/2 against the rest */
        for (i = k - 1; i > 0; i--)
          {
            size_t t;
            j = gsl_rng_uniform_int (rng, i + 1);
            t = perm[i];
            perm[i] = perm[j];
            perm[j] = t;
          }
      for (i = 0; i < k; i++)
        order[i] = runs[perm[i]];       /* shallow copies: not freed */
      if ((rc = seeds_summarize (order, half, whole->ly, &h1, status)))
        break;
      if ((rc = seeds_summarize (order + half, k - half, whole->ly, &h2, status)))
        {
          seeds_summary_free (&h1);
          break;
        }
      for (f = 0; f < 3; f++)
        {
          size_t used = 0;
          double sum2 = 0;
          seeds_error_in_se (&h1, &h2, f, &used, &sum2);
          field_sum[f] += used ? sum2 / (double) used : NAN;
          used_all += used;
          sum2_all += sum2;
        }
      all_sum += used_all ? sum2_all / (double) used_all : NAN;
      seeds_summary_free (&h1);
      seeds_summary_free (&h2);
    }
  for (f = 0; f < 3; f++)
    err[f] = sqrt (field_sum[f] / SPLITS);
  *rms = sqrt (all_sum / SPLITS);
  gsl_rng_free (rng);
  for (i = 0; i < k; i++)
    {
      scene_free (scenes[i]);
      seeds_run_free (&runs[i]);
    }
  return rc;
}

int
bench_speed_error (int argc, char **argv)
{
  double time = 300, relax = 100, ref_seeds = 16, dem_seeds = 6, jobs_d = 2;
  double v_d = BENCH_CELL_V_D;
  double e_ns[MAX_LIST] = { 0.8, 0.9 };
  double overlaps[MAX_LIST] = { 0.04, 0.02, 0.01, 0.005 };
  double spcs[MAX_LIST] = { 20, 50, 100 };
  size_t n_en = 2, n_ov = 4, n_spc = 3, a, b, c, k_ref, k_dem;
  int given_en = 0, given_ov = 0, given_spc = 0, show = 0, k, rc = 0, jobs;
  const char *data_path = NULL;
  FILE *data = NULL;
  couette_status status;
  /* the cheapest setting within 2 se, per e_n */
  double best_cpu[MAX_LIST], best_ov[MAX_LIST], best_dt[MAX_LIST], ref_cpu[MAX_LIST];

  for (k = 1; k < argc; k++)
    {
      if (!strcmp (argv[k], "--help") || !strcmp (argv[k], "-h"))
        {
          speed_error_usage (stdout);
          return 0;
        }
      if (!strcmp (argv[k], "--profiles"))
        {
          show = 1;
          continue;
        }
      if (!strcmp (argv[k], "--data") && k + 1 < argc)
        {
          data_path = argv[++k];
          continue;
        }
      if ((rc = bench_option_value (argc, argv, &k, "--time", &time))
          || (rc = bench_option_value (argc, argv, &k, "--relax", &relax))
          || (rc = bench_option_value (argc, argv, &k, "--v_d", &v_d))
          || (rc = bench_option_value (argc, argv, &k, "--ref-seeds", &ref_seeds))
          || (rc = bench_option_value (argc, argv, &k, "--dem-seeds", &dem_seeds))
          || (rc = bench_option_value (argc, argv, &k, "--jobs", &jobs_d))
          || (rc = list_value (argc, argv, &k, "--e_n", e_ns, &n_en, &given_en))
          || (rc = list_value (argc, argv, &k, "--overlap", overlaps, &n_ov, &given_ov))
          || (rc = list_value (argc, argv, &k, "--steps-per-contact", spcs, &n_spc,
                               &given_spc)))
        {
          if (rc < 0)
            return cli_usage_error ("bench");
          continue;
        }
      cli_error ("bench", "--speed-error: unknown option %s", argv[k]);
      return cli_usage_error ("bench");
    }
  /* A standard error needs 2 runs; the half-seeds_summary check, 2 per half. */
  if (!(ref_seeds >= 4 && ref_seeds <= MAX_SEEDS && dem_seeds >= 2 && dem_seeds <= MAX_SEEDS
        && jobs_d >= 1 && jobs_d <= 64))
    {
      cli_error ("bench", "--speed-error: need 4 <= ref-seeds <= %d, 2 <= dem-seeds <= %d, "
                 "1 <= jobs <= 64", MAX_SEEDS, MAX_SEEDS);
      return cli_usage_error ("bench");
    }
  k_ref = (size_t) ref_seeds;
  k_dem = (size_t) dem_seeds;
  jobs = (int) jobs_d;
  rc = 0;
  couette_status_clear (&status);
  couette_gsl_quiet ();
  h5_quiet ();
  if (data_path && !(data = fopen (data_path, "w")))
    {
      cli_error ("bench", "%s: cannot write", data_path);
      return 1;
    }
  printf ("bench speed-error: each engine's profiles averaged over its seeds (edmd %zu, "
          "dem %zu), relax %g + time %g each; err_X = rms over the stripes of "
          "(mean_dem - mean_edmd) / sqrt(se_edmd^2 + se_dem^2), se = seed scatter / "
          "sqrt(seeds)\n", k_ref, k_dem, relax, time);
  if (data)
    fprintf (data, "# couette bench --speed-error: the paper's cell, relax %g, time %g, "
             "edmd seeds %zu, dem seeds %zu\n"
             "# err_X: rms over stripes of (mean - mean_ref) / sqrt(se^2 + se_ref^2), "
             "se over seeds\n"
             "# e_n engine max_overlap steps_per_contact k_n dt cpu_per_time "
             "err_density err_u_x err_T\n", relax, time, k_ref, k_dem);

  for (a = 0; a < n_en && !rc; a++)
    {
      seeds_summary ref;
      double ed, eu, et, half_err[3], rms;
      best_cpu[a] = INFINITY;
      best_ov[a] = best_dt[a] = NAN;
      if ((rc = half_ensembles (e_ns[a], v_d, relax, time, k_ref, jobs, &ref, half_err, &rms, &status)))
        {
          cli_error ("bench", "reference e_n = %g: %s", e_ns[a], status.msg);
          break;
        }
      ref_cpu[a] = ref.cpu_per_time;
      printf ("bench speed-error e_n=%g engine=edmd seeds=%zu cpu_per_time=%.4g "
              "stripes=%zu A=%.4g\n", e_ns[a], ref.runs, ref.cpu_per_time, ref.stripes,
              ref.asym);
      if (show)
        print_ensemble ("edmd", &ref);
      if (data)
        fprintf (data, "%g edmd nan nan nan nan %.6g 0 0 0\n", e_ns[a], ref.cpu_per_time);

      /* The statistic's validation: the two halves of the reference
       * differ by chance alone, so their z have unit variance and the rms
       * over all stripes and fields is near 1 (a little more: the se of
       * each half come from K/2 runs only, so z is t-distributed; with 8
       * runs the variance is 7/5, rms 1.18).  [0.5, 2]: even averaged
       * over splits the runs hold few independent numbers (see
       * half_ensembles); a factor 2 either way still catches a se wrong
       * by a factor 2, as the block errors were (noise floor 3 .. 8). */
      ed = half_err[0];
      eu = half_err[1];
      et = half_err[2];
      printf ("bench speed-error e_n=%g engine=edmd-half seeds=%zu+%zu err_density=%.3g "
              "err_u_x=%.3g err_T=%.3g rms=%.3g splits=%d check_half=%s\n", e_ns[a],
              k_ref / 2, k_ref - k_ref / 2, ed, eu, et, rms, SPLITS, rms >= 0.5 && rms <= 2 ? "ok" : "FAILED");
      if (data)
        fprintf (data, "%g edmd-half nan nan nan nan %.6g %.4g %.4g %.4g\n", e_ns[a],
                 ref.cpu_per_time, ed, eu, et);
      fflush (stdout);

      for (b = 0; b < n_ov && !rc; b++)
        for (c = 0; c < n_spc && !rc; c++)
          {
            seeds_summary run;
            dem_params params;
            double dt;
            /* Seeds 1001.. : none shared with the reference, whose start
             * the runs would otherwise remember. */
            if ((rc = run_ensemble (e_ns[a], "dem", overlaps[b], spcs[c], v_d, relax, time,
                                    1001, k_dem, jobs, &run, &params, &status)))
              break;
            dt = params.t_contact / spcs[c];
            ed = seeds_error_in_se (&run, &ref, 0, NULL, NULL);
            eu = seeds_error_in_se (&run, &ref, 1, NULL, NULL);
            et = seeds_error_in_se (&run, &ref, 2, NULL, NULL);
            printf ("bench speed-error e_n=%g overlap=%g dt=%.4g steps_per_contact=%g "
                    "k_n=%.4g seeds=%zu cpu_per_time=%.4g err_density=%.3g err_u_x=%.3g "
                    "err_T=%.3g A=%.4g\n", e_ns[a], overlaps[b], dt, spcs[c], params.k_n,
                    run.runs, run.cpu_per_time, ed, eu, et, run.asym);
            if (show)
              print_ensemble ("dem", &run);
            fflush (stdout);
            if (data)
              fprintf (data, "%g dem %g %g %.6g %.6g %.6g %.4g %.4g %.4g\n", e_ns[a],
                       overlaps[b], spcs[c], params.k_n, dt, run.cpu_per_time, ed, eu, et);
            /* Within 2 combined standard errors in every field. */
            if (ed <= 2 && eu <= 2 && et <= 2 && run.cpu_per_time < best_cpu[a])
              {
                best_cpu[a] = run.cpu_per_time;
                best_ov[a] = overlaps[b];
                best_dt[a] = dt;
              }
            seeds_summary_free (&run);
          }
      if (data)
        fprintf (data, "\n\n");
      seeds_summary_free (&ref);
    }
  if (rc)
    cli_error ("bench", "--speed-error: %s", status.msg);
  else
    for (a = 0; a < n_en; a++)
      if (isfinite (best_cpu[a]))
        printf ("cheapest_within_2se e_n=%g overlap=%g dt=%.4g cpu_per_time=%.4g "
                "cost_ratio=%.4g\n", e_ns[a], best_ov[a], best_dt[a], best_cpu[a],
                best_cpu[a] / ref_cpu[a]);
      else
        printf ("cheapest_within_2se e_n=%g none reason=no setting tried has every "
                "err_X <= 2\n", e_ns[a]);
  if (data && fclose (data))
    {
      cli_error ("bench", "%s: write failed", data_path);
      rc = COUETTE_EIO;
    }
  return rc ? couette_exit_code (rc) : 0;
}
