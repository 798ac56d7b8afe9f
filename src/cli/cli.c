/* couette: helpers shared by the subcommands. */
#include <config.h>
#include "cli/commands.h"

#include <errno.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>

void
cli_error (const char *sub, const char *fmt, ...)
{
  va_list ap;
  fprintf (stderr, "couette %s: ", sub);
  va_start (ap, fmt);
  vfprintf (stderr, fmt, ap);
  va_end (ap);
  fputc ('\n', stderr);
}

void
cli_version (void)
{
  printf ("couette (%s) %s\n"
          "Copyright (C) 2026 the couette authors.\n"
          "License GPLv3+: GNU GPL version 3 or later "
          "<https://gnu.org/licenses/gpl.html>.\n"
          "This is free software: you are free to change and redistribute it.\n"
          "There is NO WARRANTY, to the extent permitted by law.\n",
          PACKAGE_NAME, PACKAGE_VERSION);
}

int
cli_usage_error (const char *sub)
{
  fprintf (stderr, "Try 'couette %s --help' for more information.\n", sub);
  return 2;
}

int
cli_parse_int (const char *sub, const char *opt, const char *text, long lo,
               long hi, int *out)
{
  char *end;
  long v;

  errno = 0;
  v = strtol (text, &end, 10);
  if (errno || end == text || *end || v < lo || v > hi)
    {
      cli_error (sub, "--%s=%s: allowed an integer %ld..%ld", opt, text, lo, hi);
      return 0;
    }
  *out = (int) v;
  return 1;
}

int
cli_no_operands (const char *sub, int optind, int argc, char **argv)
{
  if (optind >= argc)
    return 0;
  cli_error (sub, "unexpected argument '%s'", argv[optind]);
  return cli_usage_error (sub);
}

void
cli_print_scalars (const h5_scalar *s, size_t n)
{
  size_t i;
  for (i = 0; i < n; i++)
    if (s[i].text)
      printf ("%s = %s\n", s[i].name, s[i].text);
    else
      printf ("%s = %.17g\n", s[i].name, s[i].value);
}
