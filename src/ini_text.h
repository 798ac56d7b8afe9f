/* couette: INI text handed to libinih line by line from a string, so that
 * a key handler knows the line it is at (inih gives line numbers only
 * with its error return).  */
#ifndef COUETTE_INI_TEXT_H
#define COUETTE_INI_TEXT_H

typedef struct
{
  const char *rest;   /* the text still to read */
  int line;           /* lines read: the line of the key being handled */
  void (*on_line) (void *user, const char *line);  /* NULL, or told each line */
  void *user;
  int overlong;       /* 0, or the first line longer than libinih reads */
  int line_max;       /* the longest line libinih reads, in characters */
} ini_text;

/* The reader for ini_parse_stream (ini.h); STREAM is an ini_text.  A line
 * that does not fit libinih's buffer ends the text there (libinih would
 * read its rest as a line of its own): the caller reports T->overlong. */
char *ini_text_read (char *buf, int size, void *stream);

#endif
