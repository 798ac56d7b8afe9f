/* couette bench --dem: the speed of the soft-sphere engine on the paper's
 * cell, in particle-steps per CPU second. */
#include <config.h>
#include "cli/bench.h"
#include "cli/commands.h"
#include "dem/dem.h"
#include "engine.h"
#include "clock.h"

#include <gsl/gsl_rng.h>
#include <math.h>
#include <stdio.h>
#include <string.h>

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
      if ((rc = bench_option_value (argc, argv, &k, "--time", &time))
          || (rc = bench_option_value (argc, argv, &k, "--relax", &relax))
          || (rc = bench_option_value (argc, argv, &k, "--e_n", &e_n))
          || (rc = bench_option_value (argc, argv, &k, "--stiffness", &stiffness))
          || (rc = bench_option_value (argc, argv, &k, "--dt", &dt)))
        {
          if (rc < 0)
            return cli_usage_error ("bench");
          continue;
        }
      cli_error ("bench", "--dem: unknown option %s", argv[k]);
      return cli_usage_error ("bench");
    }
  couette_gsl_quiet ();
  scene = bench_paper_cell (e_n, model, "dem", stiffness, dt, BENCH_CELL_V_D, relax, time, 1,
                            &status);
  if (!scene)
    {
      cli_error ("bench", "%s", status.msg);
      return couette_exit_code (status.code);
    }
  rng = gsl_rng_alloc (gsl_rng_mt19937);
  gsl_rng_set (rng, scene->seed);
  engine = engine_alloc (scene, rng, &status);
  if (!engine || engine_step (engine, relax, &status))
    {
      cli_error ("bench", "%s", status.msg);
      rc = couette_exit_code (status.code);
      goto done;
    }
  steps = (double) engine_tally (engine)->events;
  t0 = clock_cpu_seconds ();
  if (engine_step (engine, relax + time, &status))
    {
      cli_error ("bench", "%s", status.msg);
      rc = couette_exit_code (status.code);
      goto done;
    }
  cpu = clock_cpu_seconds () - t0;
  steps = (double) engine_tally (engine)->events - steps;
  {
    couette_tally *tally = engine_tally (engine);
    couette_frame frame;
    double kinetic = 0;
    size_t i;
    engine_frame (engine, &frame);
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
  engine_free (engine);
  gsl_rng_free (rng);
  scene_free (scene);
  return rc;
}

