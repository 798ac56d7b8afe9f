/* couette: setting one key of a scene from outside its file (see
 * scene_override.h). */
#include <config.h>
#include "scene_override.h"
#include "ini_text.h"

#include <ctype.h>
#include <ini.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#define PART_MAX 64      /* a section or key name */
#define VALUE_MAX 4096   /* a value; the scene line it makes has its own limit */

typedef struct
{
  ini_text text;
  const char *section, *name;  /* the key looked for */
  int found;                   /* its line, 0 = not in the text */
} key_search;

static int
note_key (void *user, const char *section, const char *name,
          const char *value)
{
  key_search *k = user;
  (void) value;
  if (name && !k->found && !strcmp (section, k->section)
      && !strcmp (name, k->name))
    k->found = k->text.line;
  return 1;
}

/* The line of SECTION.NAME in TEXT, 0 if the text does not give it. */
static int
key_line (const char *text, const char *section, const char *name)
{
  key_search k = { { text, 0, NULL, NULL, 0, 0 }, section, name, 0 };
  ini_parse_stream (ini_text_read, &k.text, note_key, &k);
  return k.found;
}

/* TEXT[0..LEN) without surrounding blanks into OUT (SIZE bytes); 0 if
 * empty or too long. */
static int
trimmed (const char *text, size_t len, char *out, size_t size)
{
  while (len && isspace ((unsigned char) *text))
    text++, len--;
  while (len && isspace ((unsigned char) text[len - 1]))
    len--;
  if (!len || len >= size)
    return 0;
  memcpy (out, text, len);
  out[len] = '\0';
  return 1;
}

/* TEXT with line LINE (1-based) replaced by REPLACEMENT, or with
 * REPLACEMENT appended on a line of its own when LINE is 0. */
static char *
text_with (const char *text, int line, const char *replacement)
{
  const char *start = text, *end;
  size_t head, tail_len, len = strlen (text);
  char *out;
  int i;

  if (line == 0)
    {
      int newline = len && text[len - 1] != '\n';
      out = malloc (len + newline + strlen (replacement) + 1);
      if (out)
        sprintf (out, "%s%s%s", text, newline ? "\n" : "", replacement);
      return out;
    }
  for (i = 1; i < line; i++)
    start = strchr (start, '\n') + 1;
  end = strchr (start, '\n');
  end = end ? end + 1 : text + len;
  head = (size_t) (start - text);
  tail_len = len - (size_t) (end - text);
  out = malloc (head + strlen (replacement) + tail_len + 1);
  if (out)
    {
      memcpy (out, text, head);
      strcpy (out + head, replacement);
      strcat (out + head, end);
    }
  return out;
}

/* The text TEXT with ASSIGNMENT made in it, malloc'd into *OUT; 0 or a
 * failure naming the assignment. */
static int
text_assigned (const char *text, const char *assignment, char **out,
               couette_status *status)
{
  const char *eq = strchr (assignment, '='), *dot;
  char section[PART_MAX], name[PART_MAX], value[VALUE_MAX];
  char *line;
  int at;

  dot = eq ? memchr (assignment, '.', (size_t) (eq - assignment)) : NULL;
  if (!dot || !trimmed (assignment, (size_t) (dot - assignment), section, PART_MAX)
      || !trimmed (dot + 1, (size_t) (eq - dot - 1), name, PART_MAX))
    return couette_fail (status, COUETTE_EINVAL,
                         "%s: not an assignment; allowed: section.key=value "
                         "(e.g. collisions.e_n=0.9)", assignment);
  if (!trimmed (eq + 1, strlen (eq + 1), value, VALUE_MAX)
      || strpbrk (value, "\r\n"))
    return couette_fail (status, COUETTE_EINVAL,
                         "%s: the value is empty, too long or spans lines; "
                         "allowed: one value of up to %d characters",
                         assignment, VALUE_MAX - 1);
  if (!text)
    return couette_fail (status, COUETTE_EINVAL,
                         "%s: the scene has no text to set it in (only a "
                         "parsed scene can take an assignment)", assignment);
  at = key_line (text, section, name);
  line = malloc (2 * PART_MAX + strlen (value) + 16);
  if (!line)
    return couette_fail (status, COUETTE_ENOMEM, "%s: out of memory",
                         assignment);
  if (at)
    sprintf (line, "%s = %s\n", name, value);
  else
    sprintf (line, "[%s]\n%s = %s\n", section, name, value);
  *out = text_with (text, at, line);
  free (line);
  if (!*out)
    return couette_fail (status, COUETTE_ENOMEM, "%s: out of memory",
                         assignment);
  return 0;
}

int
scene_override_apply_all (couette_scene *scene, const char *const *assignments,
                          size_t n, couette_status *status)
{
  char *text = NULL;
  for (size_t i = 0; i < n; i++)
    {
      char *next;
      if (text_assigned (text ? text : scene->text, assignments[i], &next, status))
        {
          free (text);
          return status->code;
        }
      free (text);
      text = next;
    }
  if (!text)
    return 0;
  couette_scene *fresh = scene_parse (text, scene->path, status);
  free (text);
  if (!fresh)
    return n == 1 ? couette_context (status, "%s: ", assignments[0])
                  : couette_context (status, "with the %zu assignments: ", n);
  couette_scene old = *scene;
  *scene = *fresh;
  *fresh = old;
  scene_free (fresh);
  return 0;
}

int
scene_override_apply (couette_scene *scene, const char *assignment,
                      couette_status *status)
{
  return scene_override_apply_all (scene, &assignment, 1, status);
}
