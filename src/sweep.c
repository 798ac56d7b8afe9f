/* couette: sweeps over scene keys (see sweep.h). */
#include <config.h>
#include "sweep.h"
#include "scene_override.h"

#include <errno.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

typedef struct
{
  char *key;              /* section.key */
  char **value;
  size_t n;
} axis;

struct sweep
{
  couette_scene *base;
  axis *axes;
  size_t n_axes, runs;
  char **names;           /* [runs] */
};

sweep *
sweep_alloc (const couette_scene *base, couette_status *status)
{
  sweep *s = couette_calloc (1, sizeof *s, "sweep", status);
  if (s && !(s->base = scene_parse (base->text, base->path, status)))
    {
      free (s);
      return NULL;
    }
  if (s)
    s->runs = 1;
  return s;
}

static void
axis_free (axis *ax)
{
  for (size_t j = 0; j < ax->n; j++)
    free (ax->value[j]);
  free (ax->value);
  free (ax->key);
}

static void
names_free (sweep *s)
{
  if (s->names)
    for (size_t i = 0; i < s->runs; i++)
      free (s->names[i]);
  free (s->names);
  s->names = NULL;
}

void
sweep_free (sweep *s)
{
  if (!s)
    return;
  names_free (s);
  for (size_t k = 0; k < s->n_axes; k++)
    axis_free (&s->axes[k]);
  free (s->axes);
  scene_free (s->base);
  free (s);
}

size_t
sweep_runs (const sweep *s)
{
  return s->runs;
}

size_t
sweep_keys (const sweep *s)
{
  return s->n_axes;
}

const char *
sweep_key (const sweep *s, size_t k)
{
  return s->axes[k].key;
}

/* The index into key K's values of run I: the first key slowest. */
static size_t
digit (const sweep *s, size_t i, size_t k)
{
  for (size_t j = s->n_axes; j-- > k + 1;)
    i /= s->axes[j].n;
  return i % s->axes[k].n;
}

const char *
sweep_value (const sweep *s, size_t i, size_t k)
{
  return s->axes[k].value[digit (s, i, k)];
}

const char *
sweep_name (const sweep *s, size_t i)
{
  return s->names[i];
}

int
sweep_in_slice (size_t i, size_t task, size_t tasks)
{
  return tasks == 0 || i % tasks == task;
}

couette_scene *
sweep_scene (const sweep *s, size_t i, couette_status *status)
{
  couette_scene *scene = scene_parse (s->base->text, s->base->path, status);
  for (size_t k = 0; scene && k < s->n_axes; k++)
    {
      size_t len = strlen (s->axes[k].key) + strlen (sweep_value (s, i, k)) + 2;
      char *a = malloc (len);
      int rc = a ? (snprintf (a, len, "%s=%s", s->axes[k].key, sweep_value (s, i, k)),
                    scene_override_apply (scene, a, status))
                 : couette_fail (status, COUETTE_ENOMEM, "sweep: out of memory");
      free (a);
      if (rc)
        {
          scene_free (scene);
          scene = NULL;
        }
    }
  return scene;
}

/* Append copies of the values of LIST (values and ranges A..B) to AX. */
static int
parse_values (axis *ax, const char *vary, const char *list, couette_status *status)
{
  char *copy = strdup (list), *save = NULL;
  if (!copy)
    return couette_fail (status, COUETTE_ENOMEM, "sweep: out of memory");
  int rc = 0;
  for (char *item = strtok_r (copy, ",", &save); item && !rc;
       item = strtok_r (NULL, ",", &save))
    {
      char *dots = strstr (item, ".."), *end1, *end2;
      long lo = 0, hi = -1;
      if (dots)
        {
          errno = 0;
          lo = strtol (item, &end1, 10);
          hi = strtol (dots + 2, &end2, 10);
          if (errno || end1 != dots || end1 == item || *end2 || end2 == dots + 2 || lo > hi
              || hi - lo >= 100000)
            {
              rc = couette_fail (status, COUETTE_EINVAL, "--vary %s: %s: allowed an "
                                 "integer range A..B with A <= B (fewer than 100000 "
                                 "values)", vary, item);
              break;
            }
        }
      for (long v = lo; v <= hi || (!dots && v == lo); v++)
        {
          char **grown = realloc (ax->value, (ax->n + 1) * sizeof *grown);
          char buf[32];
          if (dots)
            snprintf (buf, sizeof buf, "%ld", v);
          if (!grown || !(grown[ax->n] = strdup (dots ? buf : item)))
            {
              if (grown)
                ax->value = grown;
              rc = couette_fail (status, COUETTE_ENOMEM, "sweep: out of memory");
              break;
            }
          ax->value = grown;
          ax->n++;
          if (!dots)
            break;
        }
    }
  free (copy);
  if (!rc && ax->n == 0)
    rc = couette_fail (status, COUETTE_EINVAL, "--vary %s: no values; allowed "
                       "section.key=V1,V2,... or section.key=A..B", vary);
  return rc;
}

/* The name of key K in run names: without its section, unless another
 * key has the same name. */
static const char *
short_key (const sweep *s, size_t k)
{
  const char *dot = strchr (s->axes[k].key, '.');
  const char *mine = dot ? dot + 1 : s->axes[k].key;
  for (size_t j = 0; j < s->n_axes; j++)
    {
      const char *d = strchr (s->axes[j].key, '.');
      if (j != k && !strcmp (d ? d + 1 : s->axes[j].key, mine))
        return s->axes[k].key;
    }
  return mine;
}

static int
name_runs (sweep *s, const char *vary, couette_status *status)
{
  names_free (s);
  if (!(s->names = calloc (s->runs, sizeof *s->names)))
    return couette_fail (status, COUETTE_ENOMEM, "sweep: out of memory");
  for (size_t i = 0; i < s->runs; i++)
    {
      size_t len = 1;
      for (size_t k = 0; k < s->n_axes; k++)
        len += strlen (short_key (s, k)) + strlen (sweep_value (s, i, k)) + 2;
      char *n = s->names[i] = malloc (len);
      if (!n)
        return couette_fail (status, COUETTE_ENOMEM, "sweep: out of memory");
      n[0] = 0;
      for (size_t k = 0; k < s->n_axes; k++)
        {
          size_t at = strlen (n);
          snprintf (n + at, len - at, "%s%s=%s", k ? "," : "", short_key (s, k),
                    sweep_value (s, i, k));
        }
      for (char *c = n; *c; c++)
        if (!strchr ("abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ0123456789.+-_=,",
                     *c))
          *c = '_';
    }
  /* a few thousand runs at most: a quadratic check is cheap */
  for (size_t i = 0; i < s->runs; i++)
    for (size_t j = i + 1; j < s->runs; j++)
      if (!strcmp (s->names[i], s->names[j]))
        return couette_fail (status, COUETTE_EINVAL, "--vary %s: runs %zu and %zu would "
                             "both be named %s; allowed: values that differ in their "
                             "letters, digits and . + -", vary, i, j, s->names[i]);
  return 0;
}

int
sweep_add (sweep *s, const char *vary, couette_status *status)
{
  const char *eq = strchr (vary, '=');
  if (!eq || eq == vary || !memchr (vary, '.', (size_t) (eq - vary)))
    return couette_fail (status, COUETTE_EINVAL, "--vary %s: allowed section.key=VALUES "
                         "(e.g. collisions.e_n=0.7,0.8 or init.seed=1..8)", vary);
  axis ax = { strndup (vary, (size_t) (eq - vary)), NULL, 0 };
  if (!ax.key)
    return couette_fail (status, COUETTE_ENOMEM, "sweep: out of memory");
  int rc = parse_values (&ax, vary, eq + 1, status);
  for (size_t k = 0; k < s->n_axes && !rc; k++)
    if (!strcmp (s->axes[k].key, ax.key))
      rc = couette_fail (status, COUETTE_EINVAL, "--vary %s: %s is varied twice; allowed "
                         "one --vary per key", vary, ax.key);
  /* every value as the scene file would take it */
  for (size_t j = 0; j < ax.n && !rc; j++)
    {
      couette_scene *trial = scene_parse (s->base->text, s->base->path, status);
      size_t len = strlen (ax.key) + strlen (ax.value[j]) + 2;
      char *a = trial ? malloc (len) : NULL;
      if (!a)
        rc = trial ? couette_fail (status, COUETTE_ENOMEM, "sweep: out of memory")
                   : status->code;
      else
        {
          snprintf (a, len, "%s=%s", ax.key, ax.value[j]);
          if ((rc = scene_override_apply (trial, a, status)))
            couette_context (status, "--vary: ");
        }
      free (a);
      scene_free (trial);
    }
  axis *grown = rc ? NULL : realloc (s->axes, (s->n_axes + 1) * sizeof *grown);
  if (!rc && !grown)
    rc = couette_fail (status, COUETTE_ENOMEM, "sweep: out of memory");
  if (rc)
    {
      axis_free (&ax);
      return rc;
    }
  names_free (s);
  s->axes = grown;
  s->axes[s->n_axes++] = ax;
  s->runs *= ax.n;
  if (!(rc = name_runs (s, vary, status)))
    return 0;
  /* as it was */
  s->n_axes--;
  s->runs /= ax.n;
  axis_free (&ax);
  names_free (s);
  couette_status again;
  couette_status_clear (&again);
  return name_runs (s, vary, &again) ? again.code : rc;
}
