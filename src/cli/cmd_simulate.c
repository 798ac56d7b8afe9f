/* couette simulate: run a scene with the event-driven (or soft-sphere)
 * engine and write the observables (see src/simulate.h). */
#include <config.h>
#include "cli/commands.h"
#include "cli/run_control.h"
#include "cli/ranks.h"
#include "cli/simulate_ranks.h"
#include "scene.h"
#include "scene_override.h"
#include "engine.h"
#include "simulate.h"
#include "status.h"
#include "io/file.h"

#include <errno.h>
#include <getopt.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

enum { OPT_RESUME = 256, OPT_CHECKPOINT, OPT_ENGINE, OPT_TIME, OPT_SEED, OPT_PROGRESS,
       OPT_PROGRESS_EVERY, OPT_MEMBERS, OPT_SET, OPT_DRY_RUN };

static void
simulate_usage (FILE *out)
{
  fprintf (out,
    "Usage: couette simulate SCENE -o FILE [OPTION]...\n"
    "  or:  couette simulate --resume=CHECKPOINT -o FILE [OPTION]...\n"
    "Simulate the disks of a scene file (INI): relax for run.relax, then\n"
    "measure for run.time, sampling the observables the scene asks for, and\n"
    "write everything to an HDF5 file (written under a temporary name and\n"
    "renamed when complete, so it is never half-written).\n"
    "\n"
    "  -o, --output=FILE       HDF5 file to write (required unless --dry-run)\n"
    "      --set=SECTION.KEY=VALUE\n"
    "                          set one key of the scene as if the file gave it\n"
    "                          (repeatable, applied in order, validated like\n"
    "                          the file; the output's scene text has it)\n"
    "  -n, --dry-run           print the resolved scene, every default filled\n"
    "                          in, as a scene file on stdout, and exit\n"
    "      --resume=CKPT       continue the run saved in checkpoint CKPT bit for\n"
    "                          bit (the scene comes from the checkpoint)\n"
    "      --checkpoint=FILE   where checkpoints go every run.checkpoint_every\n"
    "                          (default: FILE.ckpt beside the output)\n"
    "      --engine=ENGINE     edmd (event-driven hard disks) or dem\n"
    "                          (soft-sphere time steps); overrides run.engine\n"
    "      --time=T            measurement time, T > 0; overrides run.time\n"
    "      --seed=S            random seed of the initial condition;\n"
    "                          overrides init.seed\n"
    "  -j, --jobs=N            worker processes for the members of a transport\n"
    "                          ensemble (observe.ensemble > 1; default: the\n"
    "                          CPUs this process may use, as nproc counts\n"
    "                          them); the result does not depend on N\n"
    "      --members=A:B       of an ensemble scene, members A to B only (from 0,\n"
    "                          both included), run in this process: FILE is a\n"
    "                          part for `couette merge` (a job array's task)\n"
    "      --progress=WHEN     progress on stderr: auto (default: a line kept\n"
    "                          up to date when stderr is a terminal, else\n"
    "                          none), terminal, lines (a plain line every\n"
    "                          --progress-every seconds, for batch logs) or\n"
    "                          none; each says the percent done, collisions\n"
    "                          per second and the time left\n"
    "      --progress-every=S  seconds between progress lines (default 60)\n"
    "  -q, --quiet             --progress=none\n"
    "  -h, --help              display this help and exit\n"
    "\n"
    "The file holds /scene, /state (final positions, velocities, spins), the\n"
    "observables and, as root attributes, the run's scalars (collisions,\n"
    "cpu_s, collisions_per_s, power_in, power_dissipated, ...): see\n"
    "`couette info FILE`.  When inelastic collapse stops the run (exit\n"
    "status 3), the file is still written, with the collapse recorded in its\n"
    "attributes collapsed, collapse_time and collapse_message.\n"
    "\n"
    "SIGTERM or SIGINT (a batch system's end of a job, Ctrl-C) stops the run\n"
    "at the engine's next safe instant with a checkpoint (--checkpoint), from\n"
    "which --resume goes on exactly as a run never stopped; no FILE is\n"
    "written.  A second signal ends the process at once.\n");
}

static int
parse_double (const char *text, double *out)
{
  char *end;
  errno = 0;
  *out = strtod (text, &end);
  return errno || end == text || *end || !isfinite (*out) ? -1 : 0;
}

/* The resolved scene as a scene file: every key with its value, a key
 * that follows from others as a comment. */
static void
print_scene (const couette_scene *scene)
{
  const char *section = "";
  scene_key_view v;

  printf ("; the scene %s resolved by couette simulate --dry-run\n",
          scene->path);
  for (size_t i = 0; i < scene_key_count (); i++)
    {
      scene_key_show (scene, i, &v);
      if (v.role == SCENE_KEY_UNUSED)
        continue;
      if (strcmp (v.section, section))
        printf ("%s[%s]\n", i ? "\n" : "", section = v.section);
      printf ("%s%s = %s\n", v.role == SCENE_KEY_DERIVED ? "; " : "", v.name,
              v.value);
    }
}

/* SETS has room for every argument: the --set assignments, in order. */
static int
simulate_main (int argc, char **argv, const char **sets)
{
  static const struct option longopts[] = {
    { "output", required_argument, NULL, 'o' },
    { "resume", required_argument, NULL, OPT_RESUME },
    { "checkpoint", required_argument, NULL, OPT_CHECKPOINT },
    { "engine", required_argument, NULL, OPT_ENGINE },
    { "time", required_argument, NULL, OPT_TIME },
    { "seed", required_argument, NULL, OPT_SEED },
    { "jobs", required_argument, NULL, 'j' },
    { "members", required_argument, NULL, OPT_MEMBERS },
    { "progress", required_argument, NULL, OPT_PROGRESS },
    { "progress-every", required_argument, NULL, OPT_PROGRESS_EVERY },
    { "quiet", no_argument, NULL, 'q' },
    { "set", required_argument, NULL, OPT_SET },
    { "dry-run", no_argument, NULL, 'n' },
    { "help", no_argument, NULL, 'h' },
    { NULL, 0, NULL, 0 }
  };
  simulate_options opt = { NULL, NULL, NULL, PROGRESS_NONE, 60, 0, NULL, 0, 0 };
  const char *engine = NULL;
  scene_engine engine_kind = SCENE_ENGINE_EDMD;
  double time = NAN;
  unsigned long long seed = 0;
  int have_seed = 0, quiet = 0, dry_run = 0, c;
  size_t n_sets = 0;

  couette_gsl_quiet ();
  h5_quiet ();
  run_control_progress ("simulate", "auto", &opt.progress);
  optind = 1;
  while ((c = getopt_long (argc, argv, "o:j:qnh", longopts, NULL)) != -1)
    switch (c)
      {
      case 'o':
        opt.output = optarg;
        break;
      case OPT_RESUME:
        opt.resume = optarg;
        break;
      case OPT_CHECKPOINT:
        opt.checkpoint = optarg;
        break;
      case OPT_ENGINE:
        if (!engine_find (optarg, &engine_kind))
          {
            cli_error ("simulate", "--engine=%s: allowed edmd or dem", optarg);
            return cli_usage_error ("simulate");
          }
        engine = optarg;
        break;
      case OPT_TIME:
        if (parse_double (optarg, &time) || time <= 0)
          {
            cli_error ("simulate", "--time=%s: allowed a number > 0", optarg);
            return cli_usage_error ("simulate");
          }
        break;
      case OPT_SEED:
        {
          char *end;
          errno = 0;
          seed = strtoull (optarg, &end, 10);
          if (errno || end == optarg || *end || optarg[0] == '-')
            {
              cli_error ("simulate", "--seed=%s: allowed an integer >= 0", optarg);
              return cli_usage_error ("simulate");
            }
          have_seed = 1;
        }
        break;
      case 'j':
        if (!cli_parse_int ("simulate", "jobs", optarg, 1, 4096, &opt.jobs))
          return cli_usage_error ("simulate");
        break;
      case OPT_MEMBERS:
        {
          unsigned long a, b;
          int used = 0;
          if (strchr (optarg, '-') || sscanf (optarg, "%lu:%lu%n", &a, &b, &used) != 2
              || optarg[used] || a > b)
            {
              cli_error ("simulate", "--members=%s: allowed A:B, whole numbers "
                         "0 <= A <= B (members A to B, from 0)", optarg);
              return cli_usage_error ("simulate");
            }
          opt.members_first = a;
          opt.members_end = b + 1;
        }
        break;
      case OPT_PROGRESS:
        if (!run_control_progress ("simulate", optarg, &opt.progress))
          return cli_usage_error ("simulate");
        break;
      case OPT_PROGRESS_EVERY:
        if (parse_double (optarg, &opt.progress_every) || opt.progress_every <= 0)
          {
            cli_error ("simulate", "--progress-every=%s: allowed a number of seconds > 0",
                       optarg);
            return cli_usage_error ("simulate");
          }
        break;
      case 'q':
        quiet = 1;
        break;
      case OPT_SET:
        sets[n_sets++] = optarg;
        break;
      case 'n':
        dry_run = 1;
        break;
      case 'h':
        simulate_usage (stdout);
        return 0;
      default:
        return cli_usage_error ("simulate");
      }
  int positional = argc - optind;
  if (!opt.output && !dry_run)
    {
      cli_error ("simulate", "no output file: give -o FILE");
      return cli_usage_error ("simulate");
    }
  if (opt.resume ? positional != 0 : positional != 1)
    {
      cli_error ("simulate", opt.resume
                 ? "--resume takes the scene from the checkpoint: give no SCENE"
                 : positional ? "one SCENE file only" : "no SCENE file given");
      return cli_usage_error ("simulate");
    }
  if (opt.resume && n_sets)
    {
      cli_error ("simulate", "--set cannot change a resumed run");
      return cli_usage_error ("simulate");
    }
  if (opt.resume && opt.members_end)
    {
      cli_error ("simulate", "--members: an ensemble run writes no checkpoints to resume");
      return cli_usage_error ("simulate");
    }
  if (opt.resume && have_seed)
    {
      cli_error ("simulate", "--seed cannot change a resumed run");
      return cli_usage_error ("simulate");
    }

  couette_status status;
  couette_status_clear (&status);
  couette_scene *scene = opt.resume ? simulate_checkpoint_scene (opt.resume, &status)
                                    : scene_load (argv[optind], &status);
  if (!scene)
    {
      /* an unreadable scene or checkpoint is bad input, like a bad option */
      cli_error ("simulate", "%s", status.msg);
      return 2;
    }
  if (scene_override_apply_all (scene, (const char *const *) sets, n_sets, &status))
    {
      cli_error ("simulate", "--set %s", status.msg);
      scene_free (scene);
      return 2;
    }
  if (engine)
    {
      scene_engine e = engine_kind;
      if (opt.resume && e != scene->engine)
        {
          cli_error ("simulate", "--engine=%s: the checkpoint was made by the other engine",
                     engine);
          scene_free (scene);
          return 2;
        }
      scene->engine = e;
    }
  /* The observers' blocks are laid out for the whole run.time, so a
   * resumed run must keep it (extend a finished run with placement =
   * restart instead). */
  if (opt.resume && !isnan (time) && time != scene->time)
    {
      cli_error ("simulate", "--time=%g: a resumed run keeps the run.time of "
                 "its checkpoint (%g); to go further, start a new run with "
                 "init.placement = restart", time, scene->time);
      scene_free (scene);
      return 2;
    }
  if (!isnan (time))
    scene->time = time;
  if (have_seed)
    scene->seed = seed;
  if (dry_run)
    {
      print_scene (scene);
      scene_free (scene);
      return 0;
    }
  if (quiet)
    opt.progress = PROGRESS_NONE;
  opt.stop = run_control_catch ();

  if (ranks_start (&argc, &argv))
    {
      cli_error ("simulate", "MPI_Init failed");
      scene_free (scene);
      return 1;
    }
  int rc;
  if (ranks_size () > 1)
    rc = simulate_over_ranks (scene, argc, argv, &opt);
  else if ((rc = simulate_run (scene, argc, argv, &opt, &status)))
    cli_error ("simulate", "%s", status.msg);
  ranks_end ();
  scene_free (scene);
  if (rc == COUETTE_EINTERRUPTED)
    return 128 + run_control_signal ();
  return rc ? couette_exit_code (rc) : 0;
}

int
cmd_simulate (int argc, char **argv)
{
  const char **sets = calloc ((size_t) argc, sizeof *sets);
  int rc;

  if (!sets)
    {
      cli_error ("simulate", "out of memory");
      return 1;
    }
  rc = simulate_main (argc, argv, sets);
  free (sets);
  return rc;
}
