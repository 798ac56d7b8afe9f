/* couette: fields kept in memory (see memstore.h). */
#include <config.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include "memstore.h"

typedef struct
{
  char *name;
  field_type type;
  size_t count;
  void *bytes;
} kept;

struct memstore
{
  kept *fields;
  size_t n, cap;
};

static size_t
bytes_of (const couette_field *f)
{
  switch (f->type)
    {
    case FIELD_SCALAR:
      return sizeof (double);
    case FIELD_COUNT:
      return sizeof (uint64_t);
    case FIELD_TEXT:
      return strlen (f->pointer) + 1;
    case FIELD_DOUBLE:
      return f->count * sizeof (double);
    case FIELD_INT32:
      return f->count * sizeof (int32_t);
    case FIELD_BYTES:
      return f->count;
    }
  return 0;
}

static kept *
find (const memstore *m, const char *name)
{
  for (size_t k = 0; k < m->n; k++)
    if (!strcmp (m->fields[k].name, name))
      return &m->fields[k];
  return NULL;
}

static int
store_put (void *ctx, const couette_field *fields, size_t n, couette_status *status)
{
  memstore *m = ctx;
  for (size_t k = 0; k < n; k++)
    {
      const couette_field *f = &fields[k];
      size_t size = bytes_of (f);
      kept *slot = find (m, f->name);
      if (!slot)
        {
          if (m->n == m->cap)
            {
              size_t cap = m->cap ? 2 * m->cap : 32;
              kept *grown = realloc (m->fields, cap * sizeof *grown);
              if (!grown)
                return couette_fail (status, COUETTE_ENOMEM, "memstore: out of memory");
              m->fields = grown;
              m->cap = cap;
            }
          slot = &m->fields[m->n];
          memset (slot, 0, sizeof *slot);
          if (!(slot->name = strdup (f->name)))
            return couette_fail (status, COUETTE_ENOMEM, "memstore: out of memory");
          m->n++;
        }
      void *bytes = realloc (slot->bytes, size ? size : 1);
      if (!bytes)
        return couette_fail (status, COUETTE_ENOMEM, "memstore: no memory for %s", f->name);
      memcpy (bytes, f->pointer, size);
      slot->bytes = bytes;
      slot->type = f->type;
      slot->count = f->type == FIELD_TEXT ? size : f->count;
    }
  return 0;
}

static int
store_get (void *ctx, const couette_field *fields, size_t n, couette_status *status)
{
  memstore *m = ctx;
  for (size_t k = 0; k < n; k++)
    {
      const couette_field *f = &fields[k];
      if (f->type == FIELD_TEXT && !f->count)
        continue;
      const kept *slot = find (m, f->name);
      if (!slot)
        return couette_fail (status, COUETTE_EFORMAT, "memstore: no field %s", f->name);
      if (f->type == FIELD_TEXT && slot->type == FIELD_TEXT)
        {
          snprintf (f->pointer, f->count, "%s", (const char *) slot->bytes);
          continue;
        }
      if (slot->type != f->type || slot->count != f->count)
        return couette_fail (status, COUETTE_EFORMAT,
                             "memstore: %s holds %zu values, expected %zu",
                             f->name, slot->count, f->count);
      memcpy (f->pointer, slot->bytes, bytes_of (f));
    }
  return 0;
}

static long
store_count (void *ctx, const char *name, couette_status *status)
{
  const kept *slot = find (ctx, name);
  if (!slot)
    {
      couette_fail (status, COUETTE_EFORMAT, "memstore: no field %s", name);
      return -1;
    }
  return (long) slot->count;
}

memstore *
memstore_alloc (couette_status *status)
{
  return couette_calloc (1, sizeof (memstore), "memstore", status);
}

void
memstore_free (memstore *m)
{
  if (!m)
    return;
  for (size_t k = 0; k < m->n; k++)
    {
      free (m->fields[k].name);
      free (m->fields[k].bytes);
    }
  free (m->fields);
  free (m);
}

couette_store
memstore_store (memstore *m)
{
  couette_store store = { m, store_put, store_get, store_count };
  return store;
}

double *
memstore_doubles (memstore *m, const char *name, size_t *n)
{
  kept *slot = find (m, name);
  if (!slot || slot->type != FIELD_DOUBLE)
    return NULL;
  *n = slot->count;
  return slot->bytes;
}
