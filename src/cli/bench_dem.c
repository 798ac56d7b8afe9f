/* couette bench --dem, --speed-error: the soft-sphere engine on the
 * paper's cell -- its speed, and its error against the event-driven
 * engine at each cost. */
#include <config.h>
#include "cli/commands.h"
#include "dem/dem.h"
#include "engine.h"
#include "init.h"
#include "io/h5.h"
#include "observe/observe.h"
#include "scene.h"

#include <gsl/gsl_rng.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>
#include <unistd.h>

static double
cpu_seconds (void)
{
  struct timespec ts;
  clock_gettime (CLOCK_PROCESS_CPUTIME_ID, &ts);
  return (double) ts.tv_sec + 1e-9 * (double) ts.tv_nsec;
}

/* The paper's cell (Sec. II): N = 240, Lx = Ly = 40, r = 1, U = 5,
 * e_t = -0.3, mu = 0.2, with E_N, the collision MODEL, the engine and its
 * stiffness and time step (0 = default).  Runs RELAX, then measures TIME.
 * v_d (default 2.5, as in reproduce/fig01) sends the dense band to the
 * upper wall (v_d < 0: the lower), so that runs of both engines break the
 * symmetry the same way. */
static double cell_v_d = 2.5;

static couette_scene *
paper_cell (double e_n, const char *model, const char *engine,
            double stiffness, double dt, double relax, double time,
            uint64_t seed, couette_status *status)
{
  char text[2048];
  snprintf (text, sizeof text,
            "[box]\nLx = 40\nLy = 40\n"
            "[particles]\nN = 240\n"
            "[collisions]\nmodel = %s\ne_n = %.17g\n%s"
            "[walls]\nU = 5\n"
            "[init]\ntemperature = 25\nv_d = %.17g\nseed = %llu\n"
            "[run]\nengine = %s\ntime = %.17g\nrelax = %.17g\n"
            "stiffness = %.17g\ndt = %.17g\n",
            model, e_n,
            strcmp (model, "smooth") ? "e_t = -0.3\nmu = 0.2\n" : "",
            cell_v_d, (unsigned long long) seed, engine, time, relax, stiffness, dt);
  return scene_parse (text, "(bench: the paper's cell)", status);
}

static double
dem_params_dt (const couette_scene *scene)
{
  dem_params params;
  couette_status status;
  return dem_params_resolve (scene, &params, &status) ? NAN : params.dt;
}

static void
bench_dem_usage (FILE *out)
{
  fprintf (out,
           "Usage: couette bench --dem [--time T] [--relax T] [--model walton|smooth]\n"
           "                           [--e_n E] [--stiffness K] [--dt DT]\n"
           "Run the soft-sphere engine on the paper's cell (N = 240, 40 x 40,\n"
           "U = 5, e_t = -0.3, mu = 0.2; default e_n = 0.8, model walton) for\n"
           "RELAX (default 100: the band has formed) time units, then time TIME\n"
           "more (default 20) and print\n"
           "  bench dem-cell N=240 steps=... cpu_s=... particle_steps_per_s=... model=...\n"
           "The target is 4e7 particle-steps per CPU second on one core.\n");
}

/* Parse "--key value" options shared by both benchmarks. */
static int
option_value (int argc, char **argv, int *k, const char *key, double *value)
{
  char *end;
  if (strcmp (argv[*k], key))
    return 0;
  if (*k + 1 >= argc)
    {
      cli_error ("bench", "%s needs a value", key);
      return -1;
    }
  *value = strtod (argv[*k + 1], &end);
  if (*end || end == argv[*k + 1])
    {
      cli_error ("bench", "%s %s: not a number", key, argv[*k + 1]);
      return -1;
    }
  *k += 1;
  return 1;
}

int
bench_dem (int argc, char **argv)
{
  double time = 20, relax = 100, e_n = 0.8, stiffness = 0, dt = 0;
  const char *model = "walton";
  couette_status status;
  couette_scene *scene;
  couette_engine *engine;
  gsl_rng *rng;
  double t0, cpu, steps;
  int k, rc;

  for (k = 1; k < argc; k++)
    {
      if (!strcmp (argv[k], "--help") || !strcmp (argv[k], "-h"))
        {
          bench_dem_usage (stdout);
          return 0;
        }
      if (!strcmp (argv[k], "--model") && k + 1 < argc)
        {
          model = argv[++k];
          continue;
        }
      if ((rc = option_value (argc, argv, &k, "--time", &time))
          || (rc = option_value (argc, argv, &k, "--relax", &relax))
          || (rc = option_value (argc, argv, &k, "--e_n", &e_n))
          || (rc = option_value (argc, argv, &k, "--stiffness", &stiffness))
          || (rc = option_value (argc, argv, &k, "--dt", &dt)))
        {
          if (rc < 0)
            return cli_usage_error ("bench");
          continue;
        }
      cli_error ("bench", "--dem: unknown option %s", argv[k]);
      return cli_usage_error ("bench");
    }
  couette_gsl_quiet ();
  scene = paper_cell (e_n, model, "dem", stiffness, dt, relax, time, 1, &status);
  if (!scene)
    {
      cli_error ("bench", "%s", status.msg);
      return couette_exit_code (status.code);
    }
  rng = gsl_rng_alloc (gsl_rng_mt19937);
  gsl_rng_set (rng, scene->seed);
  engine = dem_engine_alloc (scene, rng, &status);
  if (!engine || engine->ops->advance (engine->impl, relax, &status))
    {
      cli_error ("bench", "%s", status.msg);
      rc = couette_exit_code (status.code);
      goto done;
    }
  steps = (double) engine->ops->tally (engine->impl)->events;
  t0 = cpu_seconds ();
  if (engine->ops->advance (engine->impl, relax + time, &status))
    {
      cli_error ("bench", "%s", status.msg);
      rc = couette_exit_code (status.code);
      goto done;
    }
  cpu = cpu_seconds () - t0;
  steps = (double) engine->ops->tally (engine->impl)->events - steps;
  {
    couette_tally *tally = engine->ops->tally (engine->impl);
    couette_frame frame;
    double kinetic = 0;
    size_t i;
    engine->ops->frame (engine->impl, &frame);
    for (i = 0; i < frame.n; i++)
      kinetic += 0.5 * frame.mass * (frame.vx[i] * frame.vx[i] + frame.vy[i] * frame.vy[i]);
    printf ("bench dem-cell N=%zu steps=%.0f cpu_s=%.3f particle_steps_per_s=%.4g "
            "model=%s e_n=%g dt=%.4g contacts=%llu wall_contacts=%llu "
            "kinetic_per_disk=%.4g\n", scene->n, steps, cpu,
            steps * (double) scene->n / cpu, model, e_n, dem_params_dt (scene),
            (unsigned long long) tally->collisions,
            (unsigned long long) (tally->wall_collisions[0] + tally->wall_collisions[1]),
            kinetic / (double) frame.n);
  }
  rc = 0;

done:
  if (engine)
    engine->ops->free (engine->impl);
  free (engine);
  gsl_rng_free (rng);
  scene_free (scene);
  return rc;
}

/* ---- --speed-error ---- */

/* Steady profiles of one run (stripes across the channel), its cost. */
typedef struct
{
  size_t stripes;
  double *density, *u_x, *temp;            /* temp = (T_x + T_y) / 2 */
  double *density_err, *u_x_err, *temp_err;
  double cpu_per_time;                     /* CPU seconds per time unit */
  double cpu;
} run_profiles;

static void
run_profiles_free (run_profiles *r)
{
  free (r->density);
  free (r->u_x);
  free (r->temp);
  free (r->density_err);
  free (r->u_x_err);
  free (r->temp_err);
  memset (r, 0, sizeof *r);
}

static int
read_column (hid_t file, const char *name, double **out, size_t *n,
             couette_status *status)
{
  size_t rows, cols;
  char path[64];
  snprintf (path, sizeof path, "/profiles/%s", name);
  if (h5_read_dataset (file, path, out, &rows, &cols, status))
    return status->code;
  *n = rows * cols;
  return 0;
}

/* Profiles from the observers' file. */
static int
read_profiles (const char *path, run_profiles *r, couette_status *status)
{
  hid_t file = h5in_open (path, status);
  double *t_y = NULL, *t_y_err = NULL;
  size_t n, k;
  int rc;

  if (file < 0)
    return status->code;
  rc = read_column (file, "density", &r->density, &r->stripes, status);
  if (!rc) rc = read_column (file, "density_err", &r->density_err, &n, status);
  if (!rc) rc = read_column (file, "u_x", &r->u_x, &n, status);
  if (!rc) rc = read_column (file, "u_x_err", &r->u_x_err, &n, status);
  if (!rc) rc = read_column (file, "T_x", &r->temp, &n, status);
  if (!rc) rc = read_column (file, "T_x_err", &r->temp_err, &n, status);
  if (!rc) rc = read_column (file, "T_y", &t_y, &n, status);
  if (!rc) rc = read_column (file, "T_y_err", &t_y_err, &n, status);
  h5in_close (file);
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
run_scene (const couette_scene *scene, run_profiles *out, couette_status *status)
{
  gsl_rng *rng = gsl_rng_alloc (gsl_rng_mt19937);
  couette_engine *engine = NULL;
  couette_observers *obs = NULL;
  h5out *file = NULL;
  char path[] = "/tmp/couette-speed-error-XXXXXX";
  char target[64];
  h5_provenance prov = { 0, NULL, scene->seed, scene->text, scene->path };
  couette_frame frame;
  double cpu0;
  int fd, rc = 0;

  memset (out, 0, sizeof *out);
  if (!rng)
    return couette_fail (status, COUETTE_ENOMEM, "bench: no memory for the RNG");
  gsl_rng_set (rng, scene->seed);
  cpu0 = cpu_seconds ();
  if (!(engine = engine_alloc (scene, rng, status))
      || (rc = engine->ops->advance (engine->impl, scene->relax, status))
      || !(obs = observe_alloc (scene, scene->time, status)))
    goto done;
  for (;;)
    {
      double t;
      engine->ops->frame (engine->impl, &frame);
      if ((rc = observe_sample (obs, &frame, engine->ops->tally (engine->impl), status)))
        goto done;
      t = observe_next_time (obs);
      if (isinf (t) || t > scene->relax + scene->time * (1 + 1e-12))
        break;
      if ((rc = engine->ops->advance (engine->impl, t, status)))
        goto done;
    }
  out->cpu = cpu_seconds () - cpu0;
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

/* A = <y> / (Ly/2) from the density profile: the sign says at which wall
 * the dense band sits (+1: all disks at the upper wall). */
static double
asymmetry (const run_profiles *r, double ly)
{
  double mass = 0, moment = 0;
  size_t k;
  for (k = 0; k < r->stripes; k++)
    {
      double y = -0.5 * ly + ((double) k + 0.5) * ly / (double) r->stripes;
      mass += r->density[k];
      moment += r->density[k] * y;
    }
  return mass > 0 ? moment / mass / (0.5 * ly) : NAN;
}

/* One line per stripe: the profile beside its error. */
static void
print_profiles (const char *label, const run_profiles *r, double ly)
{
  size_t k;
  for (k = 0; k < r->stripes; k++)
    printf ("profile %s y=%.3g density=%.4g+-%.2g u_x=%.4g+-%.2g T=%.4g+-%.2g\n",
            label, -0.5 * ly + ((double) k + 0.5) * ly / (double) r->stripes,
            r->density[k], r->density_err[k], r->u_x[k], r->u_x_err[k],
            r->temp[k], r->temp_err[k]);
}

/* Root mean square over the stripes of (run - reference) / reference's
 * standard error, for one field; stripes without disks are skipped. */
static double
error_in_se (const double *run, const double *ref, const double *ref_err,
             size_t n)
{
  double sum = 0;
  size_t k, used = 0;
  for (k = 0; k < n; k++)
    if (ref_err[k] > 0 && isfinite (run[k]) && isfinite (ref[k]))
      {
        double z = (run[k] - ref[k]) / ref_err[k];
        sum += z * z;
        used++;
      }
  return used ? sqrt (sum / (double) used) : NAN;
}

static void
speed_error_usage (FILE *out)
{
  fprintf (out,
           "Usage: couette bench --speed-error [--time T] [--relax T] [--v_d V] [--e_n E]...\n"
           "                                   [--overlap F]... [--steps-per-contact S]...\n"
           "                                   [--data FILE]\n"
           "For the paper's cell (N = 240, Lx = Ly = 40, r = 1, U = 5, e_t = -0.3,\n"
           "mu = 0.2, v_d = 2.5 so that the band forms at the upper wall in every\n"
           "run) run the event-driven engine as the reference (seed 1) and the\n"
           "soft-sphere engine (seed 2) for each overlap bound F (run.max_overlap;\n"
           "default 0.04 0.02 0.01 0.005) and time step t_c / S (default S = 20\n"
           "50 100), each for\n"
           "RELAX (default 100) then TIME (default 200) time units, and print\n"
           "  bench speed-error e_n=... engine=... max_overlap=... k_n=... dt=...\n"
           "    cpu_per_time=... err_density=... err_u_x=... err_T=...\n"
           "where err_X is the root mean square over the stripes of the steady\n"
           "profile's difference from the reference, in units of the reference's\n"
           "own (block-averaged) standard error.  A second event-driven run with\n"
           "another seed (engine=edmd-seed2) measures the noise floor: what two\n"
           "runs that differ only by chance give (about 1.4 if the block errors\n"
           "are honest).\n"
           "--data FILE writes the same as columns for reproduce/speed-error;\n"
           "--profiles prints every run's profiles too; A = <y>/(Ly/2) from the\n"
           "density profile says where the dense band sits.  --v_d V (default 2.5)\n"
           "sets the initial drift that chooses the band's wall.\n");
}

#define MAX_LIST 8

static int
list_value (int argc, char **argv, int *k, const char *key, double *list,
            size_t *n, int *given)
{
  double v;
  int rc = option_value (argc, argv, k, key, &v);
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

int
bench_dem_speed_error (int argc, char **argv)
{
  double time = 200, relax = 100;
  double e_ns[MAX_LIST] = { 0.8, 0.9 };
  double overlaps[MAX_LIST] = { 0.04, 0.02, 0.01, 0.005 };
  double spcs[MAX_LIST] = { 20, 50, 100 };
  size_t n_en = 2, n_ov = 4, n_spc = 3, a, b, c;
  int given_en = 0, given_ov = 0, given_spc = 0, show = 0, k, rc = 0;
  const char *data_path = NULL;
  FILE *data = NULL;
  couette_status status;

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
      if ((rc = option_value (argc, argv, &k, "--time", &time))
          || (rc = option_value (argc, argv, &k, "--relax", &relax))
          || (rc = option_value (argc, argv, &k, "--v_d", &cell_v_d))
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
  rc = 0;
  couette_status_clear (&status);
  couette_gsl_quiet ();
  h5_quiet ();
  if (data_path && !(data = fopen (data_path, "w")))
    {
      cli_error ("bench", "%s: cannot write", data_path);
      return 1;
    }
  if (data)
    fprintf (data, "# couette bench --speed-error: the paper's cell, relax %g, time %g\n"
             "# e_n engine max_overlap steps_per_contact k_n dt cpu_per_time "
             "err_density err_u_x err_T\n", relax, time);

  for (a = 0; a < n_en && !rc; a++)
    {
      run_profiles ref;
      couette_scene *scene = paper_cell (e_ns[a], "walton", "edmd", 0, 0, relax,
                                         time, 1, &status);
      if (!scene || (rc = run_scene (scene, &ref, &status)))
        {
          cli_error ("bench", "reference e_n = %g: %s", e_ns[a], status.msg);
          scene_free (scene);
          rc = rc ? rc : status.code;
          break;
        }
      scene_free (scene);
      printf ("bench speed-error e_n=%g engine=edmd cpu_per_time=%.4g stripes=%zu "
              "A=%.4g\n", e_ns[a], ref.cpu_per_time, ref.stripes, asymmetry (&ref, 40));
      if (show)
        print_profiles ("edmd", &ref, 40);
      if (data)
        fprintf (data, "%g edmd nan nan nan nan %.6g 0 0 0\n", e_ns[a], ref.cpu_per_time);

      /* The noise floor: the reference engine again with another seed. */
      {
        run_profiles again;
        double ed, eu, et;
        scene = paper_cell (e_ns[a], "walton", "edmd", 0, 0, relax, time, 2, &status);
        if (!scene || (rc = run_scene (scene, &again, &status)))
          {
            scene_free (scene);
            rc = rc ? rc : status.code;
            run_profiles_free (&ref);
            break;
          }
        scene_free (scene);
        ed = error_in_se (again.density, ref.density, ref.density_err, ref.stripes);
        eu = error_in_se (again.u_x, ref.u_x, ref.u_x_err, ref.stripes);
        et = error_in_se (again.temp, ref.temp, ref.temp_err, ref.stripes);
        printf ("bench speed-error e_n=%g engine=edmd-seed2 cpu_per_time=%.4g "
                "err_density=%.3g err_u_x=%.3g err_T=%.3g A=%.4g\n", e_ns[a],
                again.cpu_per_time, ed, eu, et, asymmetry (&again, 40));
        if (show)
          print_profiles ("edmd-seed2", &again, 40);
        if (data)
          fprintf (data, "%g edmd-seed2 nan nan nan nan %.6g %.4g %.4g %.4g\n", e_ns[a],
                   again.cpu_per_time, ed, eu, et);
        run_profiles_free (&again);
      }
      for (b = 0; b < n_ov && !rc; b++)
        for (c = 0; c < n_spc && !rc; c++)
          {
            run_profiles run;
            dem_params params;
            double ed, eu, et;
            /* Seed 2, as the noise-floor run: the initial state is
             * remembered for hundreds of time units, and a soft-sphere
             * run from the reference's own start would look closer to
             * it than chance allows. */
            scene = paper_cell (e_ns[a], "walton", "dem", 0, 0, relax, time, 2,
                                &status);
            if (!scene)
              {
                rc = status.code;
                break;
              }
            scene->dem_max_overlap = overlaps[b];
            if ((rc = dem_params_resolve (scene, &params, &status)))
              {
                scene_free (scene);
                break;
              }
            scene->dem_dt = params.t_contact / spcs[c];
            if ((rc = run_scene (scene, &run, &status)))
              {
                scene_free (scene);
                break;
              }
            scene_free (scene);
            ed = error_in_se (run.density, ref.density, ref.density_err, ref.stripes);
            eu = error_in_se (run.u_x, ref.u_x, ref.u_x_err, ref.stripes);
            et = error_in_se (run.temp, ref.temp, ref.temp_err, ref.stripes);
            printf ("bench speed-error e_n=%g engine=dem max_overlap=%g k_n=%.4g "
                    "dt=%.4g steps_per_contact=%g cpu_per_time=%.4g err_density=%.3g "
                    "err_u_x=%.3g err_T=%.3g A=%.4g\n", e_ns[a], overlaps[b], params.k_n,
                    params.t_contact / spcs[c], spcs[c], run.cpu_per_time, ed, eu, et,
                    asymmetry (&run, 40));
            if (show)
              print_profiles ("dem", &run, 40);
            fflush (stdout);
            if (data)
              fprintf (data, "%g dem %g %g %.6g %.6g %.6g %.4g %.4g %.4g\n", e_ns[a],
                       overlaps[b], spcs[c], params.k_n, params.t_contact / spcs[c],
                       run.cpu_per_time, ed, eu, et);
            run_profiles_free (&run);
          }
      if (data)
        fprintf (data, "\n\n");
      run_profiles_free (&ref);
    }
  if (rc)
    cli_error ("bench", "--speed-error: %s", status.msg);
  if (data && fclose (data))
    {
      cli_error ("bench", "%s: write failed", data_path);
      rc = COUETTE_EIO;
    }
  return rc ? couette_exit_code (rc) : 0;
}
