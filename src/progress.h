/* couette: progress reports of long runs on a stream (stderr).
 *
 * On a terminal one line is rewritten in place; in a batch job's log
 * (PROGRESS_LINES) a plain line is added every EVERY seconds.  Both say
 * the same: the percent done, disk-disk collisions per second of wall
 * time, and the wall time left at the rate so far.  */
#ifndef COUETTE_PROGRESS_H
#define COUETTE_PROGRESS_H

#include <stdio.h>

typedef enum { PROGRESS_NONE, PROGRESS_TERMINAL, PROGRESS_LINES } progress_mode;

typedef struct
{
  progress_mode mode;
  double every;          /* seconds between reports */
  FILE *out;
  const char *who;       /* "couette simulate" */
  double wall0, last;    /* wall clock at the start and the last report */
  double done0;          /* fraction done at the start (a resumed run) */
  double collisions;     /* since the start */
} progress;

/* Start reporting (nothing when MODE is PROGRESS_NONE); DONE: the
 * fraction already done. */
void progress_start (progress *p, progress_mode mode, double every, FILE *out,
                     const char *who, double done);
/* COLLISIONS more collisions and now DONE of the whole; a report when due. */
void progress_update (progress *p, double done, double collisions);
/* End the terminal line. */
void progress_end (progress *p);

#endif
