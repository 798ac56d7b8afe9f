/* couette: the one error path.
 *
 * Every library function that can fail returns an int status (0 = success)
 * and, on failure, fills a couette_status with a message that names the
 * cause: the place, the offending value and what is allowed.  Library code
 * never prints and never calls exit(); the program turns a status into a
 * message on stderr and an exit code.  */
#ifndef COUETTE_STATUS_H
#define COUETTE_STATUS_H

#include <stddef.h>

enum couette_code
{
  COUETTE_OK = 0,
  COUETTE_EINVAL = 1,    /* bad input: scene key, option, argument */
  COUETTE_EIO = 2,       /* file could not be read or written */
  COUETTE_ENOMEM = 3,    /* allocation failed */
  COUETTE_EFORMAT = 4,   /* a file that is not a couette file, or is corrupt */
  COUETTE_ENUMERIC = 5,  /* a numerical method failed (no root, no convergence) */
  COUETTE_ECOLLAPSE = 6, /* inelastic collapse stopped a simulation */
  COUETTE_EINTERNAL = 7, /* an invariant of the program itself was broken */
  COUETTE_ENOINPUT = 8,  /* an input file is missing or cannot be read */
  COUETTE_EINTERRUPTED = 9 /* a run was asked to stop (a signal) and did */
};

#define COUETTE_STATUS_MSG_MAX 1024

typedef struct
{
  int code;
  char msg[COUETTE_STATUS_MSG_MAX];
} couette_status;

/* Clear a status to success. */
void couette_status_clear (couette_status *status);

/* Record a failure and return CODE, so that callers can write
 *   return couette_fail (status, COUETTE_EINVAL, "e_n = %g: allowed 0..1", e);
 * STATUS may be NULL (the message is then dropped). */
int couette_fail (couette_status *status, int code, const char *fmt, ...)
  __attribute__ ((format (printf, 3, 4)));

/* calloc (COUNT, SIZE); on failure record "WHO: out of memory" in STATUS
 * and return NULL. */
void *couette_calloc (size_t count, size_t size, const char *who,
                      couette_status *status);

/* Prefix the message already in STATUS with more context ("reading FILE: ").
 * Returns status->code. */
int couette_context (couette_status *status, const char *fmt, ...)
  __attribute__ ((format (printf, 2, 3)));

/* Exit code the program uses for a status code: 2 for bad input, a
 * missing or unreadable input file and format errors (usage errors, as GNU
 * tools do), 3 for inelastic collapse, 1 for everything else. */
int couette_exit_code (int code);

/* Switch GSL's abort-on-error handler off (the library reports errors
 * through return values instead).  Call once at program or test start. */
void couette_gsl_quiet (void);

#endif
