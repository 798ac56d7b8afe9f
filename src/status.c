/* couette: the one error path (see status.h). */
#include <config.h>
#include "status.h"

#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <gsl/gsl_errno.h>

void
couette_status_clear (couette_status *status)
{
  if (status)
    {
      status->code = COUETTE_OK;
      status->msg[0] = '\0';
    }
}

int
couette_fail (couette_status *status, int code, const char *fmt, ...)
{
  if (status)
    {
      va_list ap;
      va_start (ap, fmt);
      vsnprintf (status->msg, sizeof status->msg, fmt, ap);
      va_end (ap);
      status->code = code;
    }
  return code;
}

void *
couette_calloc (size_t count, size_t size, const char *who,
                couette_status *status)
{
  void *p = calloc (count, size);
  if (!p)
    couette_fail (status, COUETTE_ENOMEM, "%s: out of memory", who);
  return p;
}

int
couette_context (couette_status *status, const char *fmt, ...)
{
  char prefix[COUETTE_STATUS_MSG_MAX];
  size_t lp, lm;
  va_list ap;

  if (!status)
    return COUETTE_EINTERNAL;
  va_start (ap, fmt);
  vsnprintf (prefix, sizeof prefix, fmt, ap);
  va_end (ap);
  /* Shift the message right and put the prefix in front; the tail is cut
   * if the two together do not fit. */
  lp = strlen (prefix);
  lm = strlen (status->msg);
  if (lp + lm > COUETTE_STATUS_MSG_MAX - 1)
    lm = COUETTE_STATUS_MSG_MAX - 1 - lp;
  memmove (status->msg + lp, status->msg, lm);
  memcpy (status->msg, prefix, lp);
  status->msg[lp + lm] = '\0';
  return status->code;
}

int
couette_exit_code (int code)
{
  switch (code)
    {
    case COUETTE_OK:
      return 0;
    case COUETTE_EINVAL:
    case COUETTE_EFORMAT:
    case COUETTE_ENOINPUT:
      return 2;
    case COUETTE_ECOLLAPSE:
      return 3;
    default:
      return 1;
    }
}

void
couette_gsl_quiet (void)
{
  gsl_set_error_handler_off ();
}
