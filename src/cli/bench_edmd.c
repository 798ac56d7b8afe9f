/* couette bench (default): speed of the event-driven engine, in
 * collisions per CPU second, on elastic periodic fluids and on the
 * paper's cell.  A benchmark, never a test: the machine's load moves the
 * figures; --repeat reports the best of several runs. */
#include <config.h>
#include "cli/commands.h"
#include "edmd/edmd.h"
#include "engine.h"
#include "scene.h"
#include "status.h"
#include "clock.h"

#include <getopt.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

static void
bench_edmd_usage (FILE *out)
{
  fprintf (out,
    "Usage: couette bench [OPTION]...\n"
    "Time the event-driven engine on one core and print one line per case:\n"
    "  bench CASE N=... phi=... collisions=... cpu_s=... collisions_per_s=...\n"
    "Cases: fluid (elastic smooth disks, fully periodic, temperature 1) at\n"
    "area fractions phi = 0.3 and 0.5 with N = 1e3, 1e4, 1e5, each timed\n"
    "over 20 collisions per disk after 2 per disk of equilibration; and\n"
    "paper-cell (N = 240, e_n = 0.8, e_t = -0.3, mu = 0.2, Lx = Ly = 40,\n"
    "r = 1, U = 5), timed over t = 500..2500 after relaxing from a random\n"
    "start.  First, the cost of a cache miss here: the time of a dependent\n"
    "load from a random place in 1, 4, 8, 16 and 64 MiB (memory: MiB=...\n"
    "ns_per_load=...); at N = 1e5 the engine touches about 10 MB at random,\n"
    "so its rate follows that cost.\n"
    "\n"
    "      --quick        a few-second smoke run: N <= 1e4, shorter runs\n"
    "      --repeat=K     time each case K times and report the fastest\n"
    "                     (default 1)\n"
    "  -h, --help         display this help and exit\n");
}

/* The engine of scene TEXT (an edmd scene), timed through the engine it
 * runs in; *ENGINE_OUT frees it. */
static edmd_engine *
make_engine (const char *text, couette_status *status, couette_scene **scene_out,
             couette_engine **engine_out)
{
  couette_scene *scene = scene_parse (text, "(benchmark)", status);
  if (!scene)
    return NULL;
  gsl_rng *rng = gsl_rng_alloc (gsl_rng_mt19937);
  couette_engine *engine = NULL;
  if (!rng)
    couette_fail (status, COUETTE_ENOMEM, "out of memory");
  else
    engine = engine_alloc (scene, rng, status);
  gsl_rng_free (rng);
  if (!engine)
    {
      scene_free (scene);
      return NULL;
    }
  *scene_out = scene;
  *engine_out = engine;
  return engine->state;
}

/* Advance until COUNT more collisions have happened; the CPU seconds. */
static double
run_collisions (edmd_engine *sim, uint64_t count, couette_status *status, int *rc)
{
  uint64_t start = sim->tally.collisions;
  /* steps of about a tenth of the work, from the rate seen so far */
  double rate = 0;
  double c0 = clock_cpu_seconds ();
  while (sim->tally.collisions - start < count && !*rc)
    {
      double dt = rate > 0 ? 0.1 * count / rate : 0.01;
      double t0 = edmd_time (sim);
      uint64_t before = sim->tally.collisions;
      *rc = edmd_advance (sim, t0 + dt, status);
      if (sim->tally.collisions > before)
        rate = (sim->tally.collisions - before) / dt;
      else if (!(rate > 0))
        rate = 0;
    }
  return clock_cpu_seconds () - c0;
}

static int
bench_fluid (double phi, size_t n, double per_disk, int repeat)
{
  /* r = 1/2 (sigma = 1); the box side from N and phi */
  double side = sqrt (n * M_PI * 0.25 / phi);
  char text[512];
  snprintf (text, sizeof text,
            "[box]\nLx = %.17g\nLy = %.17g\nperiodic = xy\n"
            "[particles]\nN = %zu\nradius = 0.5\n"
            "[collisions]\nmodel = smooth\ne_n = 1\n"
            "[init]\ntemperature = 1\n[run]\ntime = 1\n", side, side, n);
  couette_status status;
  couette_status_clear (&status);
  couette_scene *scene = NULL;
  couette_engine *engine = NULL;
  edmd_engine *sim = make_engine (text, &status, &scene, &engine);
  if (!sim)
    {
      cli_error ("bench", "fluid phi=%g N=%zu: %s", phi, n, status.msg);
      return 1;
    }
  int rc = 0;
  run_collisions (sim, (uint64_t) (2 * n), &status, &rc);
  double best = INFINITY;
  uint64_t count = (uint64_t) (per_disk * n), done = 0;
  for (int k = 0; k < repeat && !rc; k++)
    {
      uint64_t before = sim->tally.collisions;
      double cpu = run_collisions (sim, count, &status, &rc);
      done = sim->tally.collisions - before;
      if (cpu / done < best)
        best = cpu / done;
    }
  if (!rc)
    printf ("bench fluid N=%zu phi=%.2f collisions=%llu cpu_s=%.3f "
            "collisions_per_s=%.4g\n", n, phi, (unsigned long long) done,
            best * done, 1 / best);
  else
    cli_error ("bench", "fluid phi=%g N=%zu: %s", phi, n, status.msg);
  fflush (stdout);
  engine_free (engine);
  scene_free (scene);
  return rc ? 1 : 0;
}

static int
bench_paper_cell (double relax, double measure, int repeat)
{
  static const char text[] =
    "[box]\nLx = 40\nLy = 40\n[particles]\nN = 240\n"
    "[collisions]\ne_n = 0.8\ne_t = -0.3\nmu = 0.2\n"
    "[walls]\nU = 5\n[run]\ntime = 1\n";
  double best = INFINITY;
  uint64_t done = 0;
  for (int k = 0; k < repeat; k++)
    {
      couette_status status;
      couette_status_clear (&status);
      couette_scene *scene = NULL;
      couette_engine *engine = NULL;
      edmd_engine *sim = make_engine (text, &status, &scene, &engine);
      int rc = sim ? edmd_advance (sim, relax, &status) : status.code;
      uint64_t before = sim ? sim->tally.collisions : 0;
      double c0 = clock_cpu_seconds ();
      if (!rc)
        rc = edmd_advance (sim, relax + measure, &status);
      double cpu = clock_cpu_seconds () - c0;
      if (rc)
        {
          cli_error ("bench", "paper-cell: %s", status.msg);
          engine_free (engine);
          scene_free (scene);
          return 1;
        }
      done = sim->tally.collisions - before;
      if (cpu / done < best)
        best = cpu / done;
      engine_free (engine);
      scene_free (scene);
    }
  printf ("bench paper-cell N=240 phi=0.49 collisions=%llu cpu_s=%.3f "
          "collisions_per_s=%.4g\n", (unsigned long long) done, best * done,
          1 / best);
  fflush (stdout);
  return 0;
}

int
bench_edmd (int argc, char **argv)
{
  static const struct option longopts[] = {
    { "quick", no_argument, NULL, 'k' },
    { "repeat", required_argument, NULL, 'r' },
    { "help", no_argument, NULL, 'h' },
    { NULL, 0, NULL, 0 }
  };
  int quick = 0, repeat = 1, c;
  couette_gsl_quiet ();
  optind = 1;
  while ((c = getopt_long (argc, argv, "h", longopts, NULL)) != -1)
    switch (c)
      {
      case 'k':
        quick = 1;
        break;
      case 'r':
        if (!cli_parse_int ("bench", "repeat", optarg, 1, 100, &repeat))
          return cli_usage_error ("bench");
        break;
      case 'h':
        bench_edmd_usage (stdout);
        return 0;
      default:
        return cli_usage_error ("bench");
      }
  if (cli_no_operands ("bench", optind, argc, argv))
    return 2;
  const double phis[] = { 0.3, 0.5 };
  const size_t sizes[] = { 1000, 10000, 100000 };
  int rc = bench_memory (quick);
  for (int p = 0; p < 2; p++)
    for (int s = 0; s < (quick ? 2 : 3); s++)
      rc |= bench_fluid (phis[p], sizes[s], quick ? 5 : 20, repeat);
  rc |= quick ? bench_paper_cell (100, 200, repeat) : bench_paper_cell (500, 2000, repeat);
  return rc;
}
