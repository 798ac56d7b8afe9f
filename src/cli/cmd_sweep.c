/* couette sweep: `couette simulate` over the runs of a run list
 * (src/run_list.h) -- the product of the values of scene keys
 * (src/sweep.h) or the lines of a list file -- one output file each, in
 * worker processes, MPI ranks or the slices of a job array, resuming
 * where a killed sweep stopped. */
#include <config.h>
#include "cli/commands.h"
#include "cli/run_control.h"
#include "cli/ranks.h"
#include "cpus.h"
#include "pool.h"
#include "run_list.h"
#include "scene.h"
#include "scene_override.h"
#include "simulate.h"
#include "status.h"
#include "sweep.h"
#include "io/h5.h"

#include <errno.h>
#include <getopt.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

enum { OPT_VARY = 256, OPT_SET, OPT_RUNS, OPT_TASK, OPT_TASKS, OPT_PROGRESS };

static void
sweep_usage (FILE *out)
{
  fprintf (out,
    "Usage: couette sweep SCENE --vary SECTION.KEY=VALUES... -o DIR [OPTION]...\n"
    "  or:  couette sweep --runs LIST -o DIR [OPTION]...\n"
    "Run `couette simulate` on SCENE for every combination of the values of\n"
    "the keys varied (the product; the first --vary varies slowest), one\n"
    "output file each, DIR/NAME.h5 with NAME made of the values\n"
    "(e_n=0.7,seed=3.h5).  VALUES: a comma-separated list of values and\n"
    "integer ranges A..B (init.seed=1..8); every value is checked on the scene\n"
    "as the scene file's own would be before anything runs.\n"
    "\n"
    "With --runs, the runs are the lines of the file LIST instead, one run a\n"
    "line ('#' starts a comment):\n"
    "  SCENE [SECTION.KEY=VALUE]... [-o NAME]\n"
    "the scene file SCENE with the keys set as --set sets them, into\n"
    "DIR/NAME.h5 (NAME: letters, digits and . + - _ = ,; without -o, SCENE's\n"
    "file name without its extension and the KEY=VALUEs, joined by commas).\n"
    "Every line is checked before anything runs; a bad one is refused with\n"
    "LIST:LINE and what is allowed.\n"
    "\n"
    "A file already in DIR from the same scene is complete (files\n"
    "are renamed into place only when complete) and is skipped, and a run\n"
    "with a checkpoint DIR/NAME.h5.ckpt continues from it: a killed or\n"
    "stopped sweep goes on where it ended when run again.  DIR/index.tsv (with\n"
    "--tasks, DIR/index.I.tsv) gets one line per run: its values (with --runs:\n"
    "its scene and assignments), file, status (done, collapsed, skipped,\n"
    "stopped, failed, not-run) and the CPU seconds it took here.\n"
    "\n"
    "  -o, --output=DIR        directory of the output files (made if need be)\n"
    "      --vary=SECTION.KEY=VALUES  a key and its values (repeatable)\n"
    "      --runs=LIST         the runs of the run list LIST (no SCENE, no --vary)\n"
    "      --set=SECTION.KEY=VALUE    a key set the same in every run, before\n"
    "                          the --vary keys or the list's (repeatable; not\n"
    "                          in the names)\n"
    "  -j, --jobs=N            runs at a time, each in its own process (default:\n"
    "                          the CPUs this process may use); an ensemble\n"
    "                          scene's members run in turn within each run\n"
    "      --task=I --tasks=M  only the runs I, I + M, I + 2M, ... (I from 0):\n"
    "                          task I of a job array of M tasks\n"
    "      --progress=WHEN     a line per run on stderr as it ends: auto\n"
    "                          (default: when stderr is a terminal), lines,\n"
    "                          terminal or none\n"
    "  -q, --quiet             --progress=none\n"
    "  -h, --help              display this help and exit\n"
    "  -V, --version           output version information and exit\n"
    "\n"
    "SIGTERM or SIGINT sent to the sweep's process group (as batch systems\n"
    "and Ctrl-C send them) stops the running runs at a checkpoint and starts\n"
    "no more; run the same command again to go on.\n"
    "\n"
    "Exit status: 0 when every run of the slice is done (or collapsed: exit\n"
    "3 of simulate, file written), 2 on bad input (a bad line of LIST\n"
    "included), 143 (SIGTERM) or 130 (SIGINT) when stopped, 1 when a run\n"
    "failed (the others still run).\n");
}

typedef struct
{
  const char *dir;
  run_list *runs;
  size_t task, tasks;
  progress_mode progress;
  volatile sig_atomic_t *stop;
  char (*status)[32];     /* [runs]: each run's word in the index */
  double *cpu;            /* [runs] */
  int failed;
  int argc;
  char **argv;
} sweep_run;

static char *
run_path (const sweep_run *r, size_t i, const char *suffix)
{
  size_t len = strlen (r->dir) + strlen (run_list_name (r->runs, i)) + strlen (suffix) + 8;
  char *p = malloc (len);
  if (p)
    snprintf (p, len, "%s/%s.h5%s", r->dir, run_list_name (r->runs, i), suffix);
  return p;
}

static void
set_status (sweep_run *r, size_t i, const char *word)
{
  snprintf (r->status[i], sizeof r->status[i], "%s", word);
}

/* Run I is this rank's (under mpirun the runs of the slice are dealt out
 * in turn). */
static int
mine (const sweep_run *r, size_t i)
{
  size_t j = r->tasks ? i / r->tasks : i;
  return sweep_in_slice (i, r->task, r->tasks)
         && j % (size_t) ranks_size () == (size_t) ranks_rank ();
}

/* Run I is to be run here: this rank's, and not complete already (a
 * complete file of another scene is refused: it is not this sweep's). */
static int
wanted (void *ctx, size_t i)
{
  sweep_run *r = ctx;
  if (!mine (r, i) || r->failed == 2)
    return 0;
  char *out = run_path (r, i, "");
  couette_status st;
  couette_status_clear (&st);
  couette_scene *scene = out ? run_list_scene (r->runs, i, &st) : NULL;
  /* 1: complete, 0: another scene's, -1: unreadable, 2: not there */
  int have = !scene ? -1 : access (out, F_OK) ? 2 : simulate_holds (out, scene->text, &st);
  if (have == 1)
    set_status (r, i, "skipped");
  else if (have != 2)
    {
      cli_error ("sweep", "%s: %s", out, have < 0 ? st.msg : "made from another scene "
                 "or values than this sweep's run; remove it or give another -o");
      r->failed = 2;
    }
  scene_free (scene);
  free (out);
  return have == 2 && r->failed != 2;
}

/* In the child: run I, from its checkpoint when it has one of its scene. */
static int
job (void *ctx, size_t i)
{
  sweep_run *r = ctx;
  couette_status st;
  couette_status_clear (&st);
  char *out = run_path (r, i, ""), *ckpt = run_path (r, i, ".ckpt");
  couette_scene *scene = out && ckpt ? run_list_scene (r->runs, i, &st) : NULL;
  if (!scene)
    {
      cli_error ("sweep", "%s: %s", run_list_name (r->runs, i), st.msg);
      return 1;
    }
  simulate_options opt = { out, ckpt, NULL, PROGRESS_NONE, 60, 1, r->stop, 0, 0 };
  if (access (ckpt, F_OK) == 0 && simulate_holds (ckpt, scene->text, &st) == 1)
    {
      couette_scene *again = simulate_checkpoint_scene (ckpt, &st);
      if (again)
        {
          scene_free (scene);
          scene = again;
          opt.resume = ckpt;
        }
    }
  int rc = simulate_run (scene, r->argc, r->argv, &opt, &st);
  if (rc)
    cli_error ("sweep", "%s: %s", run_list_name (r->runs, i), st.msg);
  scene_free (scene);
  free (out);
  free (ckpt);
  return rc == COUETTE_EINTERRUPTED ? 128 + run_control_signal ()
                                    : rc ? couette_exit_code (rc) : 0;
}

static int
ended (void *ctx, size_t i, int ws, double cpu_s, couette_status *status)
{
  (void) status;
  sweep_run *r = ctx;
  int code = WIFEXITED (ws) ? WEXITSTATUS (ws) : 128 + WTERMSIG (ws);
  char word[32];
  snprintf (word, sizeof word, code == 0 ? "done" : code == 3 ? "collapsed"
            : code > 128 ? "stopped" : "failed(%d)", code);
  set_status (r, i, word);
  r->cpu[i] = cpu_s;
  if (code != 0 && code != 3 && code <= 128 && !r->failed)
    r->failed = 1;
  if (r->progress != PROGRESS_NONE)
    fprintf (stderr, "couette sweep: %s: %s, %.1f s CPU\n", run_list_name (r->runs, i), word,
             cpu_s);
  return 0;
}

/* DIR/index.tsv (DIR/index.I.tsv for task I), written whole and renamed. */
static int
write_index (const sweep_run *r)
{
  char path[4096], tmp[4200];
  if (r->tasks)
    snprintf (path, sizeof path, "%s/index.%zu.tsv", r->dir, r->task);
  else
    snprintf (path, sizeof path, "%s/index.tsv", r->dir);
  snprintf (tmp, sizeof tmp, "%s.tmp.%ld", path, (long) getpid ());
  FILE *f = fopen (tmp, "w");
  if (!f)
    {
      cli_error ("sweep", "%s: %s", tmp, strerror (errno));
      return 1;
    }
  fputs ("# ", f);
  for (size_t k = 0; k < run_list_columns (r->runs); k++)
    fprintf (f, "%s\t", run_list_column (r->runs, k));
  fprintf (f, "file\tstatus\tcpu_s\n");
  for (size_t i = 0; i < run_list_runs (r->runs); i++)
    {
      if (!sweep_in_slice (i, r->task, r->tasks))
        continue;
      for (size_t k = 0; k < run_list_columns (r->runs); k++)
        fprintf (f, "%s\t", run_list_word (r->runs, i, k));
      fprintf (f, "%s.h5\t%s\t%.3f\n", run_list_name (r->runs, i),
               r->status[i][0] ? r->status[i] : "not-run", r->cpu[i]);
    }
  if (fclose (f) || rename (tmp, path))
    {
      cli_error ("sweep", "%s: %s", path, strerror (errno));
      unlink (tmp);
      return 1;
    }
  return 0;
}

/* The product of the N_VARY --vary options over SCENE_PATH with the N_SETS
 * --set assignments made first, as a run list whose words are the
 * values.  NULL on failure (STATUS says why). */
static run_list *
product_runs (const char *scene_path, const char *const *sets, size_t n_sets,
              const char *const *vary, size_t n_vary, couette_status *status)
{
  couette_scene *base = scene_load (scene_path, status);
  for (size_t k = 0; base && k < n_sets; k++)
    if (scene_override_apply (base, sets[k], status))
      {
        scene_free (base);
        base = NULL;
      }
  if (!base)
    return NULL;
  sweep *sw = sweep_alloc (base, status);
  scene_free (base);
  int rc = !sw;
  for (size_t k = 0; k < n_vary && !rc; k++)
    rc = sweep_add (sw, vary[k], status);
  const char **keys = rc ? NULL : calloc (sweep_keys (sw), sizeof *keys);
  const char **values = keys ? calloc (sweep_keys (sw), sizeof *values) : NULL;
  run_list *runs = NULL;
  if (!rc && !values)
    couette_fail (status, COUETTE_ENOMEM, "sweep: out of memory");
  else if (!rc)
    {
      for (size_t k = 0; k < sweep_keys (sw); k++)
        keys[k] = sweep_key (sw, k);
      runs = run_list_alloc (sweep_keys (sw), keys, status);
      for (size_t i = 0; runs && i < sweep_runs (sw); i++)
        {
          couette_scene *scene = sweep_scene (sw, i, status);
          for (size_t k = 0; k < sweep_keys (sw); k++)
            values[k] = sweep_value (sw, i, k);
          if (!scene || run_list_add (runs, sweep_name (sw, i), scene, values, NULL, status))
            {
              run_list_free (runs);
              runs = NULL;
            }
          scene_free (scene);
        }
    }
  free (keys);
  free (values);
  sweep_free (sw);
  return runs;
}

int
cmd_sweep (int argc, char **argv)
{
  static const struct option longopts[] = {
    { "output", required_argument, NULL, 'o' },
    { "vary", required_argument, NULL, OPT_VARY },
    { "runs", required_argument, NULL, OPT_RUNS },
    { "set", required_argument, NULL, OPT_SET },
    { "jobs", required_argument, NULL, 'j' },
    { "task", required_argument, NULL, OPT_TASK },
    { "tasks", required_argument, NULL, OPT_TASKS },
    { "progress", required_argument, NULL, OPT_PROGRESS },
    { "quiet", no_argument, NULL, 'q' },
    { "help", no_argument, NULL, 'h' },
    { "version", no_argument, NULL, 'V' },
    { NULL, 0, NULL, 0 }
  };
  sweep_run r;
  memset (&r, 0, sizeof r);
  r.argc = argc;
  r.argv = argv;
  const char **vary = calloc ((size_t) argc, sizeof *vary);
  const char **set = calloc ((size_t) argc, sizeof *set);
  const char *list = NULL;
  size_t n_vary = 0, n_set = 0;
  int jobs = 0, task = -1, tasks = 0, quiet = 0, c, rc = 1;
  couette_gsl_quiet ();
  h5_quiet ();
  run_control_progress ("sweep", "auto", &r.progress);
  optind = 1;
  while ((c = getopt_long (argc, argv, "o:j:qhV", longopts, NULL)) != -1)
    switch (c)
      {
      case 'o':
        r.dir = optarg;
        break;
      case OPT_VARY:
        vary[n_vary++] = optarg;
        break;
      case OPT_RUNS:
        list = optarg;
        break;
      case OPT_SET:
        set[n_set++] = optarg;
        break;
      case 'j':
        if (!cli_parse_int ("sweep", "jobs", optarg, 1, 4096, &jobs))
          goto usage;
        break;
      case OPT_TASK:
        if (!cli_parse_int ("sweep", "task", optarg, 0, 1000000, &task))
          goto usage;
        break;
      case OPT_TASKS:
        if (!cli_parse_int ("sweep", "tasks", optarg, 1, 1000000, &tasks))
          goto usage;
        break;
      case OPT_PROGRESS:
        if (!run_control_progress ("sweep", optarg, &r.progress))
          goto usage;
        break;
      case 'q':
        quiet = 1;
        break;
      case 'h':
        sweep_usage (stdout);
        free (vary);
        free (set);
        return 0;
      case 'V':
        cli_version ();
        free (vary);
        free (set);
        return 0;
      default:
        goto usage;
      }
  int scenes = argc - optind;
  if (!r.dir || (list ? scenes != 0 || n_vary : scenes != 1 || !n_vary)
      || (task >= 0) != (tasks > 0) || task >= tasks)
    {
      cli_error ("sweep", !r.dir ? "no output directory: give -o DIR"
                 : list && scenes ? "--runs takes the scenes from the list: give no SCENE"
                 : list ? "--runs and --vary do not go together: give the values in the list"
                 : scenes != 1 ? "give one SCENE file (or --runs LIST)"
                 : !n_vary ? "nothing to vary: give --vary SECTION.KEY=VALUES"
                 : (task >= 0) != (tasks > 0) ? "--task and --tasks go together"
                 : "--task=I: allowed 0 <= I < --tasks");
      goto usage;
    }
  r.task = task > 0 ? (size_t) task : 0;
  r.tasks = (size_t) tasks;
  couette_status st;
  couette_status_clear (&st);
  r.runs = list ? run_list_read (list, set, n_set, &st)
                : product_runs (argv[optind], set, n_set, vary, n_vary, &st);
  free (vary);
  free (set);
  vary = set = NULL;
  if (!r.runs)
    {
      cli_error ("sweep", "%s", st.msg);
      return 2;
    }
  struct stat sb;
  if (ranks_start (&argc, &argv))
    {
      cli_error ("sweep", "MPI_Init failed");
      run_list_free (r.runs);
      return 1;
    }
  if (mkdir (r.dir, 0777) && (errno != EEXIST || stat (r.dir, &sb) || !S_ISDIR (sb.st_mode)))
    {
      if (errno == EEXIST)
        errno = ENOTDIR;
      cli_error ("sweep", "%s: %s", r.dir, strerror (errno));
      run_list_free (r.runs);
      return 1;
    }
  if (quiet)
    r.progress = PROGRESS_NONE;
  size_t n_runs = run_list_runs (r.runs);
  r.status = calloc (n_runs, sizeof *r.status);
  r.cpu = calloc (n_runs, sizeof *r.cpu);
  r.stop = run_control_catch ();
  if (!r.status || !r.cpu)
    cli_error ("sweep", "out of memory");
  else if (pool_run_each (n_runs, jobs > 0 ? jobs : cpus_available (), wanted, job, ended,
                          &r, r.stop, &st))
    cli_error ("sweep", "%s", st.msg);
  else
    {
      /* every rank's runs and failures to rank 0, which writes the index */
      double failed[3] = { r.failed == 1, r.failed == 2, run_control_signal () };
      ranks_sum (r.cpu, n_runs);
      ranks_max_bytes (&r.status[0][0], n_runs * sizeof *r.status);
      ranks_sum (failed, 3);
      rc = failed[1] ? 2 : ranks_rank () || !write_index (&r) ? failed[0] ? 1 : 0 : 1;
      if (!rc && failed[2])   /* a batch system signals every rank */
        rc = 128 + (run_control_signal () ? run_control_signal () : SIGTERM);
    }
  rc = ranks_share (rc);
  ranks_end ();
  free (r.status);
  free (r.cpu);
  run_list_free (r.runs);
  return rc;

usage:
  free (vary);
  free (set);
  return cli_usage_error ("sweep");
}
