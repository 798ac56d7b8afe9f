/* couette bench --ensemble: the scaling of one ensemble run over worker
 * processes (--jobs) and, in a build with MPI, over ranks (mpirun), on
 * 1 and 2 of each:
 *   bench ensemble workers=K wall_s=... cpu_s=... efficiency=...
 *   bench ensemble ranks=K wall_s=... cpu_s=... efficiency=...
 * efficiency = wall(1) / (K wall(K)): 1 when K processes finish K times
 * sooner; work = cpu(1) / cpu(K): the share of the CPU time that is the
 * same work (what is done again per process, and the merge, lower it),
 * which a shared machine's load moves much less than the wall time.  Each case runs `couette simulate` on the same scene in a child
 * process and takes its wall time and the CPU time of it and its
 * children; the members, relaxations and merge are all in it. */
#include <config.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>
#include "cli/bench.h"
#include "cli/commands.h"
#include "clock.h"

static const char scene_text[] =
  "; bench --ensemble: the paper's small cell (Fig. 10/11)\n"
  "[box]\nLx = 20\nLy = 20\n[particles]\nN = 50\n"
  "[collisions]\ne_n = 0.8\ne_t = -0.3\nmu = 0.2\n[walls]\nU = 5\n"
  "[run]\nrelax = 200\ntime = %g\n"
  "[observe]\nmsd = yes\nvacf = yes\ncorr_time = 100\nensemble = %d\n"
  "ensemble_relax = 50\nensemble_profile_time = 100\n";

/* ARGV run in a child; its wall and CPU seconds; 0 if it ended well. */
static int
timed (char **argv, double *wall, double *cpu)
{
  double w0 = clock_wall_seconds ();
  fflush (NULL);
  pid_t p = fork ();
  if (p == 0)
    {
      execv (argv[0], argv);
      _exit (127);
    }
  int ws = 0;
  struct rusage ru;
  if (p < 0 || wait4 (p, &ws, 0, &ru) < 0)
    return 1;
  *wall = clock_wall_seconds () - w0;
  *cpu = (double) ru.ru_utime.tv_sec + 1e-6 * (double) ru.ru_utime.tv_usec
         + (double) ru.ru_stime.tv_sec + 1e-6 * (double) ru.ru_stime.tv_usec;
  return !(WIFEXITED (ws) && WEXITSTATUS (ws) == 0);
}

/* The cases of one kind (workers or ranks) for K = 1, 2. */
static int
scaling (const char *kind, char *self, const char *scene, const char *out)
{
  double wall1 = 0, cpu1 = 0;
  for (int k = 1; k <= 2; k++)
    {
      char jobs[16], np[16];
      snprintf (jobs, sizeof jobs, "--jobs=%d", !strcmp (kind, "workers") ? k : 1);
      snprintf (np, sizeof np, "%d", k);
      char *simulate[] = { self, "simulate", (char *) scene, "-o", (char *) out, jobs, "-q",
                           NULL };
#ifdef MPIRUN_PATH
      char *mpirun[] = { MPIRUN_PATH, "--oversubscribe", "-np", np, self, "simulate",
                         (char *) scene, "-o", (char *) out, "-q", NULL };
#else
      char **mpirun = NULL;
#endif
      double wall, cpu;
      if (timed (!strcmp (kind, "workers") ? simulate : mpirun, &wall, &cpu))
        {
          cli_error ("bench", "ensemble %s=%d: the run failed", kind, k);
          return 1;
        }
      if (k == 1)
        wall1 = wall, cpu1 = cpu;
      printf ("bench ensemble %s=%d wall_s=%.3f cpu_s=%.3f efficiency=%.3f work=%.3f\n",
              kind, k, wall, cpu, wall1 / (k * wall), cpu1 / cpu);
      fflush (stdout);
    }
  return 0;
}

int
bench_ensemble (int argc, char **argv)
{
  double time = 20000, members = 8;
  for (int k = 1; k < argc; k++)
    {
      int got = bench_option_value (argc, argv, &k, "--time", &time);
      if (!got)
        got = bench_option_value (argc, argv, &k, "--members", &members);
      if (got < 0)
        return 2;
      if (!got || !(time > 0) || !(members >= 2 && members <= 4096))
        {
          fprintf (stderr, "Usage: couette bench --ensemble [--time T] [--members M]\n"
                   "  T > 0 (default 20000), M in 2..4096 (default 8)\n");
          return 2;
        }
    }
  char self[4096];
  ssize_t n = readlink ("/proc/self/exe", self, sizeof self - 1);
  if (n <= 0)
    {
      cli_error ("bench", "--ensemble: cannot find the program itself");
      return 1;
    }
  self[n] = 0;
  char dir[] = "/tmp/couette-bench.XXXXXX";
  if (!mkdtemp (dir))
    {
      cli_error ("bench", "--ensemble: no temporary directory");
      return 1;
    }
  char scene[64], out[64];
  snprintf (scene, sizeof scene, "%s/ensemble.ini", dir);
  snprintf (out, sizeof out, "%s/run.h5", dir);
  FILE *f = fopen (scene, "w");
  int rc = !f;
  if (f)
    {
      fprintf (f, scene_text, time, (int) members);
      rc = fclose (f) != 0;
    }
  printf ("bench ensemble members=%d time=%g (each member; CPUs here: %ld)\n", (int) members,
          time, sysconf (_SC_NPROCESSORS_ONLN));
  if (!rc)
    rc = scaling ("workers", self, scene, out);
#ifdef MPIRUN_PATH
  /* OpenMPI on one machine, perhaps as root */
  setenv ("OMPI_ALLOW_RUN_AS_ROOT", "1", 0);
  setenv ("OMPI_ALLOW_RUN_AS_ROOT_CONFIRM", "1", 0);
  if (!rc)
    rc = scaling ("ranks", self, scene, out);
#else
  printf ("bench ensemble ranks: not built with MPI (./configure --with-mpi)\n");
#endif
  unlink (out);
  unlink (scene);
  rmdir (dir);
  return rc;
}
