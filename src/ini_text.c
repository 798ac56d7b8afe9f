/* couette: INI text read line by line from a string (see ini_text.h). */
#include <config.h>
#include "ini_text.h"

#include <string.h>

char *
ini_text_read (char *buf, int size, void *stream)
{
  ini_text *t = stream;
  int n = 0;

  if (*t->rest == '\0')
    return NULL;
  while (n < size - 1 && t->rest[n] != '\0' && t->rest[n] != '\n')
    n++;
  if (t->rest[n] == '\n' && n < size - 1)
    n++;
  else if (t->rest[n] != '\0')
    {
      t->overlong = t->line + 1;
      t->line_max = size - 2;   /* the buffer holds the newline and a NUL */
      return NULL;
    }
  memcpy (buf, t->rest, (size_t) n);
  buf[n] = '\0';
  t->rest += n;
  t->line++;
  if (t->on_line)
    t->on_line (t->user, buf);
  return buf;
}
