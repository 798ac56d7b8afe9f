/* couette bench: the paper's cell and the options of the soft-sphere
 * benchmarks (see bench.h). */
#include <config.h>
#include "cli/bench.h"
#include "cli/commands.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

couette_scene *
bench_paper_cell (double e_n, const char *model, const char *engine,
                  double stiffness, double dt, double v_d, double relax, double time,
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
            v_d, (unsigned long long) seed, engine, time, relax, stiffness, dt);
  return scene_parse (text, "(bench: the paper's cell)", status);
}

int
bench_option_value (int argc, char **argv, int *k, const char *key, double *value)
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

