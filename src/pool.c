/* couette: worker processes (see pool.h). */
#include <config.h>
#include <errno.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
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
