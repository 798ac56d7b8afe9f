/* couette: progress reports (see progress.h). */
#include <config.h>
#include "progress.h"
#include "clock.h"

void
progress_start (progress *p, progress_mode mode, double every, FILE *out,
                const char *who, double done)
{
  double w = clock_wall_seconds ();
  *p = (progress) { mode, every, out, who, w, w, done, 0 };
}

void
progress_update (progress *p, double done, double collisions)
{
  if (p->mode == PROGRESS_NONE)
    return;
  p->collisions += collisions;
  double w = clock_wall_seconds (), spent = w - p->wall0;
  if (w - p->last < p->every || spent <= 0)
    return;
  p->last = w;
  double rate = (done - p->done0) / spent;
  char left[32] = "?";
  if (rate > 0)
    snprintf (left, sizeof left, "%.0f s", (1 - done) / rate);
  fprintf (p->out, "%s%s: %.1f %% done, %.3g collisions/s, %s left%s",
           p->mode == PROGRESS_TERMINAL ? "\r" : "", p->who, 100 * done,
           p->collisions / spent, left, p->mode == PROGRESS_TERMINAL ? "   " : "\n");
  fflush (p->out);
}

void
progress_end (progress *p)
{
  if (p->mode == PROGRESS_TERMINAL && p->last > p->wall0)
    fputc ('\n', p->out);
}
