/* couette: worker processes (see pool.h). */
#include <config.h>
#include <errno.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/resource.h>
#include <sys/types.h>
#include <sys/wait.h>
#include <unistd.h>
#include "pool.h"

int
pool_write (int fd, const void *buf, size_t len)
{
  const char *p = buf;
  while (len)
    {
      ssize_t w = write (fd, p, len);
      if (w < 0 && errno == EINTR)
        continue;
      if (w <= 0)
        return -1;
      p += w;
      len -= (size_t) w;
    }
  return 0;
}

int
pool_read (int fd, void *buf, size_t len)
{
  char *p = buf;
  while (len)
    {
      ssize_t r = read (fd, p, len);
      if (r < 0 && errno == EINTR)
        continue;
      if (r <= 0)
        return -1;
      p += r;
      len -= (size_t) r;
    }
  return 0;
}

/* The status of child K that did not end well, as a failure. */
static int
child_failed (size_t k, int ws, couette_status *status)
{
  if (WIFSIGNALED (ws))
    return couette_fail (status, COUETTE_EINTERNAL, "worker %zu died of signal %d",
                         k, WTERMSIG (ws));
  return couette_fail (status, COUETTE_EINTERNAL, "worker %zu exited with status %d",
                       k, WEXITSTATUS (ws));
}

int
pool_run (size_t n, int jobs, pool_task task, pool_collect collect, void *ctx,
          couette_status *status)
{
  size_t batch = jobs > 0 ? (size_t) jobs : 1;
  pid_t *pid = malloc (batch * sizeof *pid);
  int *fd = malloc (batch * sizeof *fd);
  int rc = 0;
  if (!pid || !fd)
    {
      free (pid);
      free (fd);
      return couette_fail (status, COUETTE_ENOMEM, "pool: out of memory");
    }
  fflush (NULL);
  for (size_t first = 0; first < n && !rc; first += batch)
    {
      size_t m = n - first < batch ? n - first : batch, started = 0;
      for (size_t j = 0; j < m; j++)
        {
          int p[2];
          if (pipe (p))
            {
              rc = couette_fail (status, COUETTE_EIO, "pool: pipe: %s", strerror (errno));
              break;
            }
          pid[j] = fork ();
          if (pid[j] == 0)
            {
              close (p[0]);
              _exit (task (ctx, first + j, p[1]) ? 1 : 0);
            }
          close (p[1]);
          if (pid[j] < 0)
            {
              close (p[0]);
              rc = couette_fail (status, COUETTE_EIO, "pool: fork: %s", strerror (errno));
              break;
            }
          fd[j] = p[0];
          started++;
        }
      for (size_t j = 0; j < started; j++)
        {
          int crc = rc ? 0 : collect (ctx, first + j, fd[j], status);
          int ws = 0;
          close (fd[j]);
          while (waitpid (pid[j], &ws, 0) < 0 && errno == EINTR)
            ;
          int ended_well = WIFEXITED (ws) && WEXITSTATUS (ws) == 0;
          if (!rc && !ended_well)
            rc = child_failed (first + j, ws, status);
          else if (!rc)
            rc = crc;
        }
    }
  free (pid);
  free (fd);
  return rc;
}

int
pool_run_each (size_t n, int jobs, int (*wanted) (void *ctx, size_t k), pool_job job,
               pool_ended ended, void *ctx, volatile sig_atomic_t *stop,
               couette_status *status)
{
  size_t slots = jobs > 0 ? (size_t) jobs : 1, running = 0, next = 0;
  pid_t *pid = calloc (slots, sizeof *pid);
  size_t *task = calloc (slots, sizeof *task);
  int rc = 0;
  if (!pid || !task)
    {
      free (pid);
      free (task);
      return couette_fail (status, COUETTE_ENOMEM, "pool: out of memory");
    }
  fflush (NULL);
  for (;;)
    {
      while (!rc && running < slots && next < n && !(stop && *stop))
        {
          size_t k = next++;
          if (!wanted (ctx, k))
            continue;
          size_t j = 0;
          while (pid[j])
            j++;
          pid_t p = fork ();
          if (p == 0)
            _exit (job (ctx, k));
          if (p < 0)
            {
              rc = couette_fail (status, COUETTE_EIO, "pool: fork: %s", strerror (errno));
              break;
            }
          pid[j] = p;
          task[j] = k;
          running++;
        }
      if (!running)
        break;
      int ws;
      struct rusage ru;
      pid_t p = wait4 (-1, &ws, 0, &ru);
      if (p < 0 && errno == EINTR)
        continue;
      if (p < 0)
        {
          rc = rc ? rc : couette_fail (status, COUETTE_EINTERNAL, "pool: wait: %s",
                                       strerror (errno));
          break;
        }
      for (size_t j = 0; j < slots; j++)
        if (pid[j] == p)
          {
            pid[j] = 0;
            running--;
            double cpu = (double) ru.ru_utime.tv_sec + 1e-6 * (double) ru.ru_utime.tv_usec
                         + (double) ru.ru_stime.tv_sec + 1e-6 * (double) ru.ru_stime.tv_usec;
            int erc = ended (ctx, task[j], ws, cpu, status);
            if (!rc)
              rc = erc;
          }
    }
  free (pid);
  free (task);
  return rc;
}
