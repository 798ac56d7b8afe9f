/* couette io: appendable datasets (see stream.h). */
#include <config.h>
#include "io/stream.h"
#include "io/h5.h"

#include <stdlib.h>
#include <string.h>

/* zlib's fastest level: shuffled snapshots of random disks shrink by 28 %
 * at level 1 and by 28.3 % at level 4, which costs 10 % more CPU. */
enum { DEFLATE_LEVEL = 1 };

struct h5stream
{
  size_t n, chunk, written, pending;
  size_t *widths;
  hid_t *sets;
  double **rows;      /* per dataset: CHUNK rows gathered */
};

static size_t
width_of (const h5stream *s, size_t k)
{
  return s->widths[k] ? s->widths[k] : 1;
}

/* Dataset NAME of G: opened and cut to KEPT rows, or made empty. */
static hid_t
open_set (hid_t g, const char *name, size_t width, size_t kept, size_t chunk)
{
  int rank = width ? 2 : 1;
  hsize_t dims[2] = { kept, width };
  if (H5Lexists (g, name, H5P_DEFAULT) > 0)
    {
      hid_t set = H5Dopen2 (g, name, H5P_DEFAULT);
      if (set >= 0 && H5Dset_extent (set, dims) < 0)
        {
          H5Dclose (set);
          return H5I_INVALID_HID;
        }
      return set;
    }
  hsize_t zero[2] = { 0, width }, max[2] = { H5S_UNLIMITED, width };
  hsize_t chunks[2] = { chunk, width };
  hid_t space = H5Screate_simple (rank, zero, max);
  hid_t dcpl = H5Pcreate (H5P_DATASET_CREATE);
  H5Pset_chunk (dcpl, rank, chunks);
  H5Pset_shuffle (dcpl);
  H5Pset_deflate (dcpl, DEFLATE_LEVEL);
  hid_t set = H5Dcreate2 (g, name, H5T_NATIVE_DOUBLE, space, H5P_DEFAULT, dcpl,
                          H5P_DEFAULT);
  H5Pclose (dcpl);
  H5Sclose (space);
  return set;
}

h5stream *
h5stream_open (h5out *out, const char *group, const char *const *names,
               const size_t *widths, size_t n, size_t written, size_t chunk,
               couette_status *status)
{
  h5stream *s = calloc (1, sizeof *s);
  if (!s || !(s->widths = calloc (n, sizeof *s->widths))
      || !(s->sets = malloc (n * sizeof *s->sets))
      || !(s->rows = calloc (n, sizeof *s->rows)))
    {
      h5stream_close (s);
      couette_fail (status, COUETTE_ENOMEM, "%s: out of memory", group);
      return NULL;
    }
  hid_t g = h5out_group (out, group, status);
  if (g < 0)
    {
      h5stream_close (s);
      return NULL;
    }
  s->chunk = chunk ? chunk : 1;
  s->written = written;
  for (; s->n < n; s->n++)
    {
      s->widths[s->n] = widths[s->n];
      s->sets[s->n] = open_set (g, names[s->n], widths[s->n], written, s->chunk);
      s->rows[s->n] = malloc (s->chunk * width_of (s, s->n) * sizeof **s->rows);
      if (s->sets[s->n] < 0 || !s->rows[s->n])
        {
          couette_fail (status, COUETTE_EIO, "%s/%s: cannot open it to append "
                        "(or cut it to %zu rows)", group, names[s->n], written);
          if (s->sets[s->n] >= 0)
            s->n++;
          else
            free (s->rows[s->n]);
          H5Gclose (g);
          h5stream_close (s);
          return NULL;
        }
    }
  H5Gclose (g);
  return s;
}

int
h5stream_finish (h5stream *s, couette_status *status)
{
  for (size_t k = 0; k < s->n && s->pending; k++)
    {
      size_t w = s->widths[k];
      int rank = w ? 2 : 1;
      hsize_t dims[2] = { s->written + s->pending, w }, start[2] = { s->written, 0 };
      hsize_t count[2] = { s->pending, w };
      herr_t err = H5Dset_extent (s->sets[k], dims);
      hid_t file = err < 0 ? -1 : H5Dget_space (s->sets[k]);
      hid_t mem = H5Screate_simple (rank, count, NULL);
      if (file < 0
          || H5Sselect_hyperslab (file, H5S_SELECT_SET, start, NULL, count, NULL) < 0
          || H5Dwrite (s->sets[k], H5T_NATIVE_DOUBLE, mem, file, H5P_DEFAULT,
                       s->rows[k]) < 0)
        err = -1;
      H5Sclose (mem);
      if (file >= 0)
        H5Sclose (file);
      if (err < 0)
        return couette_fail (status, COUETTE_EIO, "cannot write rows %zu to %zu",
                             s->written, s->written + s->pending);
    }
  s->written += s->pending;
  s->pending = 0;
  return 0;
}

int
h5stream_append (h5stream *s, const double *const *values, couette_status *status)
{
  for (size_t k = 0; k < s->n; k++)
    memcpy (s->rows[k] + s->pending * width_of (s, k), values[k],
            width_of (s, k) * sizeof **s->rows);
  s->pending++;
  return s->pending == s->chunk ? h5stream_finish (s, status) : 0;
}

size_t
h5stream_rows (const h5stream *s)
{
  return s->written + s->pending;
}

size_t
h5stream_written (const h5stream *s)
{
  return s->written;
}

const double *
h5stream_pending (const h5stream *s, size_t k)
{
  return s->rows[k];
}

int
h5stream_read (h5stream *s, size_t k, double *out, couette_status *status)
{
  if (s->written && H5Dread (s->sets[k], H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL,
                             H5P_DEFAULT, out) < 0)
    return couette_fail (status, COUETTE_EIO, "cannot read back %zu rows", s->written);
  memcpy (out + s->written, s->rows[k], s->pending * sizeof *out);
  return 0;
}

void
h5stream_close (h5stream *s)
{
  if (!s)
    return;
  for (size_t k = 0; k < s->n; k++)
    {
      H5Dclose (s->sets[k]);
      free (s->rows[k]);
    }
  free (s->rows);
  free (s->sets);
  free (s->widths);
  free (s);
}
