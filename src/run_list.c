/* couette: run lists (see run_list.h). */
#include <config.h>
#include "run_list.h"
#include "scene_override.h"

#include <errno.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

typedef struct
{
  char *name;
  char *path;             /* the scene's file, for its messages */
  char *text;             /* the run's whole scene */
  char **words;           /* [n_columns] */
  char *where;            /* "LIST:LINE" of a list file's run, or NULL */
} run_entry;

struct run_list
{
  size_t n_columns;
  char **columns;
  run_entry *runs;
  size_t n, cap;
};

static const char name_chars[] =
  "abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ0123456789.+-_=,";

static void
strings_free (char **s, size_t n)
{
  if (s)
    for (size_t k = 0; k < n; k++)
      free (s[k]);
  free (s);
}

/* Copies of S[0 .. N-1]; NULL when out of memory. */
static char **
strings_copy (const char *const *s, size_t n)
{
  char **c = calloc (n ? n : 1, sizeof *c);
  for (size_t k = 0; c && k < n; k++)
    if (!(c[k] = strdup (s[k])))
      {
        strings_free (c, k);
        return NULL;
      }
  return c;
}

run_list *
run_list_alloc (size_t n_columns, const char *const *columns, couette_status *status)
{
  run_list *l = couette_calloc (1, sizeof *l, "run list", status);
  if (l && !(l->columns = strings_copy (columns, n_columns)))
    {
      free (l);
      couette_fail (status, COUETTE_ENOMEM, "run list: out of memory");
      return NULL;
    }
  if (l)
    l->n_columns = n_columns;
  return l;
}

static void
entry_free (run_entry *e, size_t n_columns)
{
  free (e->name);
  free (e->path);
  free (e->text);
  free (e->where);
  strings_free (e->words, n_columns);
}

void
run_list_free (run_list *l)
{
  if (!l)
    return;
  for (size_t i = 0; i < l->n; i++)
    entry_free (&l->runs[i], l->n_columns);
  free (l->runs);
  strings_free (l->columns, l->n_columns);
  free (l);
}

int
run_list_add (run_list *l, const char *name, const couette_scene *scene,
              const char *const *words, const char *where, couette_status *status)
{
  /* a few thousand runs at most: a quadratic check is cheap */
  for (size_t i = 0; i < l->n; i++)
    if (!strcmp (l->runs[i].name, name))
      {
        char other[4200];
        if (l->runs[i].where)
          snprintf (other, sizeof other, "the run of %s", l->runs[i].where);
        else
          snprintf (other, sizeof other, "run %zu", i + 1);
        return couette_fail (status, COUETTE_EINVAL, "%s%s%s: already the name of %s; "
                             "allowed one run per name", where ? where : "",
                             where ? ": " : "", name, other);
      }
  if (l->n == l->cap)
    {
      size_t cap = l->cap ? 2 * l->cap : 16;
      run_entry *grown = realloc (l->runs, cap * sizeof *grown);
      if (!grown)
        return couette_fail (status, COUETTE_ENOMEM, "run list: out of memory");
      l->runs = grown;
      l->cap = cap;
    }
  run_entry e = { strdup (name), strdup (scene->path ? scene->path : ""),
                  strdup (scene->text), strings_copy (words, l->n_columns),
                  where ? strdup (where) : NULL };
  if (!e.name || !e.path || !e.text || !e.words || (where && !e.where))
    {
      entry_free (&e, e.words ? l->n_columns : 0);
      return couette_fail (status, COUETTE_ENOMEM, "run list: out of memory");
    }
  l->runs[l->n++] = e;
  return 0;
}

size_t
run_list_runs (const run_list *l)
{
  return l->n;
}

size_t
run_list_columns (const run_list *l)
{
  return l->n_columns;
}

const char *
run_list_column (const run_list *l, size_t k)
{
  return l->columns[k];
}

const char *
run_list_name (const run_list *l, size_t i)
{
  return l->runs[i].name;
}

const char *
run_list_word (const run_list *l, size_t i, size_t k)
{
  return l->runs[i].words[k];
}

couette_scene *
run_list_scene (const run_list *l, size_t i, couette_status *status)
{
  return scene_parse (l->runs[i].text, l->runs[i].path, status);
}

/* The name of a run without -o: SCENE's file name without its extension,
 * then KEY=VALUE for each of the N assignments A, the key without its
 * section, characters outside name_chars made _.  NULL when out of memory. */
static char *
default_name (const char *scene, char *const *a, size_t n)
{
  const char *base = strrchr (scene, '/');
  base = base ? base + 1 : scene;
  const char *dot = strrchr (base, '.');
  size_t len = dot && dot != base ? (size_t) (dot - base) : strlen (base), size = len + 1;
  for (size_t k = 0; k < n; k++)
    size += strlen (a[k]) + 1;
  char *name = malloc (size);
  if (!name)
    return NULL;
  memcpy (name, base, len);
  name[len] = 0;
  for (size_t k = 0; k < n; k++)
    {
      const char *eq = strchr (a[k], '='), *sec = memchr (a[k], '.', (size_t) (eq - a[k]));
      strcat (name, ",");
      strcat (name, sec ? sec + 1 : a[k]);
    }
  for (char *c = name; *c; c++)
    if (!strchr (name_chars, *c))
      *c = '_';
  return name;
}

/* One line of a list file, its words in WORD[0 .. N-1] (SCENE first),
 * into L with the N_SETS common assignments SETS first; WHERE is
 * "PATH:LINE". */
static int
add_line (run_list *l, char **word, size_t n, const char *const *sets, size_t n_sets,
          const char *where, couette_status *status)
{
  const char *name = NULL;
  char **a = calloc (n_sets + n, sizeof *a);   /* the common and the line's assignments */
  if (!a)
    return couette_fail (status, COUETTE_ENOMEM, "run list: out of memory");
  size_t n_a = 0;
  int rc = 0;
  for (size_t k = 0; k < n_sets; k++)
    a[n_a++] = (char *) sets[k];
  for (size_t k = 1; k < n && !rc; k++)
    {
      if (!strcmp (word[k], "-o"))
        {
          if (name || k + 1 == n)
            rc = couette_fail (status, COUETTE_EINVAL, "%s: %s; allowed one -o NAME a line",
                               where, name ? "-o given twice" : "-o without a NAME");
          else
            name = word[++k];
        }
      else if (strchr (word[k], '='))
        a[n_a++] = word[k];
      else
        rc = couette_fail (status, COUETTE_EINVAL, "%s: %s: allowed SECTION.KEY=VALUE or "
                           "-o NAME after the scene", where, word[k]);
    }
  if (!rc && name && (!*name || name[0] == '.' || name[strspn (name, name_chars)]))
    rc = couette_fail (status, COUETTE_EINVAL, "%s: -o %s: allowed a name of letters, "
                       "digits and . + - _ = , not starting with a dot", where, name);
  couette_scene *scene = rc ? NULL : scene_load (word[0], status);
  if (!rc && !scene)
    rc = couette_context (status, "%s: ", where);
  if (!rc && scene_override_apply_all (scene, (const char *const *) a, n_a, status))
    rc = couette_context (status, "%s: ", where);
  char *made = rc || name ? NULL : default_name (word[0], a + n_sets, n_a - n_sets);
  if (!rc && !name && !made)
    rc = couette_fail (status, COUETTE_ENOMEM, "run list: out of memory");
  /* the index's words: the scene and the line's assignments */
  size_t len = 1;
  for (size_t k = n_sets; k < n_a; k++)
    len += strlen (a[k]) + 1;
  char *set = rc ? NULL : malloc (len);
  if (!rc && !set)
    rc = couette_fail (status, COUETTE_ENOMEM, "run list: out of memory");
  if (!rc)
    {
      set[0] = 0;
      for (size_t k = n_sets; k < n_a; k++)
        {
          if (k > n_sets)
            strcat (set, " ");
          strcat (set, a[k]);
        }
      const char *words[2] = { word[0], set };
      rc = run_list_add (l, name ? name : made, scene, words, where, status);
    }
  free (set);
  free (made);
  scene_free (scene);
  free (a);
  return rc;
}

run_list *
run_list_read (const char *path, const char *const *sets, size_t n_sets,
               couette_status *status)
{
  static const char *const columns[] = { "scene", "set" };
  FILE *f = fopen (path, "r");
  if (!f)
    {
      couette_fail (status, COUETTE_ENOINPUT, "%s: %s", path, strerror (errno));
      return NULL;
    }
  run_list *l = run_list_alloc (2, columns, status);
  char *line = NULL, **word = NULL;
  size_t cap = 0, line_no = 0;
  int rc = l ? 0 : status->code;
  while (!rc && getline (&line, &cap, f) != -1)
    {
      line_no++;
      char *hash = strchr (line, '#'), *save = NULL;
      if (hash)
        *hash = 0;
      size_t n = 0;
      free (word);
      if (!(word = calloc (strlen (line) / 2 + 1, sizeof *word)))
        {
          rc = couette_fail (status, COUETTE_ENOMEM, "run list: out of memory");
          break;
        }
      for (char *w = strtok_r (line, " \t\r\n", &save); w; w = strtok_r (NULL, " \t\r\n", &save))
        word[n++] = w;
      char where[4200];
      snprintf (where, sizeof where, "%s:%zu", path, line_no);
      if (n)
        rc = add_line (l, word, n, sets, n_sets, where, status);
    }
  if (!rc && ferror (f))
    rc = couette_fail (status, COUETTE_ENOINPUT, "%s: %s", path, strerror (errno));
  if (!rc && run_list_runs (l) == 0)
    rc = couette_fail (status, COUETTE_EINVAL, "%s: no runs; allowed one run a line, "
                       "SCENE [SECTION.KEY=VALUE]... [-o NAME]", path);
  free (word);
  free (line);
  fclose (f);
  if (rc)
    {
      run_list_free (l);
      return NULL;
    }
  return l;
}
