/* couette: HDF5 output and input helpers (see h5.h). */
#include <config.h>
#include "io/h5.h"

#include <errno.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>
#include <unistd.h>
#include <sys/stat.h>

/* The root attribute that marks a file as one of ours. */
#define H5_MARK "couette_version"

struct h5out
{
  hid_t file;
  char *target;
  char *tmp;
};

void
h5_quiet (void)
{
  H5Eset_auto2 (H5E_DEFAULT, NULL, NULL);
}

static char *
join_argv (int argc, char **argv)
{
  size_t len = 1;
  int i;
  char *s;

  for (i = 0; i < argc; i++)
    len += strlen (argv[i]) + 1;
  s = malloc (len);
  if (!s)
    return NULL;
  s[0] = '\0';
  for (i = 0; i < argc; i++)
    {
      if (i)
        strcat (s, " ");
      strcat (s, argv[i]);
    }
  return s;
}

static int
write_provenance (hid_t root, const h5_provenance *prov,
                  couette_status *status)
{
  char when[64];
  time_t now = time (NULL);
  struct tm tm;
  int rc;

  gmtime_r (&now, &tm);
  strftime (when, sizeof when, "%Y-%m-%dT%H:%M:%SZ", &tm);
  if ((rc = h5_write_attr_string (root, H5_MARK, PACKAGE_VERSION, status))
      || (rc = h5_write_attr_int (root, "format_version", COUETTE_FORMAT_VERSION,
                                  status))
      || (rc = h5_write_attr_string (root, "created", when, status)))
    return rc;
  if (!prov)
    return 0;
  if (prov->argc > 0)
    {
      char *cmd = join_argv (prov->argc, prov->argv);
      if (!cmd)
        return couette_fail (status, COUETTE_ENOMEM, "out of memory");
      rc = h5_write_attr_string (root, "command_line", cmd, status);
      free (cmd);
      if (rc)
        return rc;
    }
  if ((rc = h5_write_attr_int (root, "seed", (long long) prov->seed, status)))
    return rc;
  if (prov->scene_text
      && (rc = h5_write_attr_string (root, "scene_text", prov->scene_text,
                                     status)))
    return rc;
  if (prov->scene_path
      && (rc = h5_write_attr_string (root, "scene_path", prov->scene_path,
                                     status)))
    return rc;
  return 0;
}

/* A new h5out for TARGET with its temporary file beside it made, open as
 * *FD; NULL on failure. */
static h5out *
begin (const char *target, int *fd, couette_status *status)
{
  h5out *out = calloc (1, sizeof *out);
  size_t len = strlen (target);

  if (!out)
    {
      couette_fail (status, COUETTE_ENOMEM, "out of memory");
      return NULL;
    }
  out->file = H5I_INVALID_HID;
  out->target = strdup (target);
  out->tmp = malloc (len + 16);
  if (!out->target || !out->tmp)
    {
      couette_fail (status, COUETTE_ENOMEM, "out of memory");
      h5out_abort (out);
      return NULL;
    }
  /* The temporary lives beside the target, so rename() stays within one
   * file system and is atomic. */
  snprintf (out->tmp, len + 16, "%s.tmp.XXXXXX", target);
  *fd = mkstemp (out->tmp);
  if (*fd < 0)
    {
      couette_fail (status, COUETTE_EIO, "%s: cannot create a file beside it: %s",
                    target, strerror (errno));
      free (out->tmp);
      out->tmp = NULL;
      h5out_abort (out);
      return NULL;
    }
  /* mkstemp makes the file private (0600); a result is a file like any
   * other, readable as the umask allows */
  mode_t mask = umask (0);
  umask (mask);
  fchmod (*fd, 0666 & ~mask);
  return out;
}

h5out *
h5out_create (const char *target, const h5_provenance *prov,
              couette_status *status)
{
  int fd;
  h5out *out = begin (target, &fd, status);
  if (!out)
    return NULL;
  close (fd);
  /* Freed file space is never reused: a stream's chunks that a checkpoint
   * counted stay where the last flush left them (h5out_flush). */
  hid_t fcpl = H5Pcreate (H5P_FILE_CREATE);
  H5Pset_file_space_strategy (fcpl, H5F_FSPACE_STRATEGY_NONE, 0, 0);
  out->file = H5Fcreate (out->tmp, H5F_ACC_TRUNC, fcpl, H5P_DEFAULT);
  H5Pclose (fcpl);
  if (out->file < 0)
    {
      couette_fail (status, COUETTE_EIO, "%s: cannot create HDF5 file", out->tmp);
      goto fail;
    }
  if (write_provenance (out->file, prov, status))
    {
      couette_context (status, "%s: ", target);
      goto fail;
    }
  return out;

fail:
  h5out_abort (out);
  return NULL;
}

/* Copy SRC byte for byte into the open descriptor FD (closed here). */
static int
copy_into (const char *src, int fd, couette_status *status)
{
  FILE *in = fopen (src, "rb");
  FILE *out = fdopen (fd, "wb");
  char buf[1 << 16];
  size_t got;
  int rc = 0;

  if (!in || !out)
    rc = couette_fail (status, COUETTE_EIO, "%s: cannot copy: %s", src, strerror (errno));
  while (!rc && (got = fread (buf, 1, sizeof buf, in)) > 0)
    if (fwrite (buf, 1, got, out) != got)
      rc = couette_fail (status, COUETTE_EIO, "%s: cannot copy: %s", src, strerror (errno));
  if (!rc && ferror (in))
    rc = couette_fail (status, COUETTE_EIO, "%s: read error", src);
  if (in)
    fclose (in);
  if (out ? fclose (out) : close (fd))
    if (!rc)
      rc = couette_fail (status, COUETTE_EIO, "%s: cannot write the copy: %s",
                         src, strerror (errno));
  return rc;
}

h5out *
h5out_amend (const char *target, couette_status *status)
{
  int fd;
  h5out *out = begin (target, &fd, status);
  if (!out)
    return NULL;
  /* mkstemp makes the copy private (0600): give it the original's mode */
  struct stat st;
  if (stat (target, &st) == 0)
    fchmod (fd, st.st_mode & 07777);
  if (copy_into (target, fd, status))
    goto fail;
  out->file = H5Fopen (out->tmp, H5F_ACC_RDWR, H5P_DEFAULT);
  if (out->file < 0)
    {
      couette_fail (status, COUETTE_EIO, "%s: cannot open the copy", out->tmp);
      goto fail;
    }
  if (h5_layout_upgrade (out->file, status))
    {
      couette_context (status, "%s: ", target);
      goto fail;
    }
  return out;

fail:
  h5out_abort (out);
  return NULL;
}

static int is_hdf5 (const char *path);

h5out *
h5out_resume (const char *target, const char *partial, couette_status *status)
{
  h5out *out = calloc (1, sizeof *out);
  if (!out || !(out->target = strdup (target)) || !(out->tmp = strdup (partial)))
    {
      couette_fail (status, COUETTE_ENOMEM, "out of memory");
      h5out_abort (out);
      return NULL;
    }
  out->file = is_hdf5 (partial) ? H5Fopen (partial, H5F_ACC_RDWR, H5P_DEFAULT)
                                : H5I_INVALID_HID;
  if (out->file < 0)
    {
      couette_fail (status, COUETTE_EFORMAT, "%s: the partial output of the "
                    "interrupted run is missing or damaged", partial);
      free (out->tmp);
      out->tmp = NULL;  /* not ours to delete */
      h5out_abort (out);
      return NULL;
    }
  return out;
}

const char *
h5out_partial (const h5out *out)
{
  return out->tmp;
}

int
h5out_flush (h5out *out, couette_status *status)
{
  if (H5Fflush (out->file, H5F_SCOPE_GLOBAL) < 0)
    return couette_fail (status, COUETTE_EIO, "%s: cannot flush", out->tmp);
  return 0;
}

void
h5out_keep (h5out *out)
{
  if (!out)
    return;
  H5Fclose (out->file);
  free (out->tmp);
  free (out->target);
  free (out);
}

int
h5out_remove (h5out *out, const char *path, couette_status *status)
{
  if (H5Lexists (out->file, path, H5P_DEFAULT) > 0
      && H5Ldelete (out->file, path, H5P_DEFAULT) < 0)
    return couette_fail (status, COUETTE_EIO, "%s: cannot remove %s", out->target, path);
  return 0;
}

hid_t
h5out_root (h5out *out)
{
  return out->file;
}

hid_t
h5out_group (h5out *out, const char *path, couette_status *status)
{
  hid_t lcpl, g;

  if (H5Lexists (out->file, path, H5P_DEFAULT) > 0)
    g = H5Gopen2 (out->file, path, H5P_DEFAULT);
  else
    {
      lcpl = H5Pcreate (H5P_LINK_CREATE);
      H5Pset_create_intermediate_group (lcpl, 1);
      g = H5Gcreate2 (out->file, path, lcpl, H5P_DEFAULT, H5P_DEFAULT);
      H5Pclose (lcpl);
    }
  if (g < 0)
    couette_fail (status, COUETTE_EIO, "%s: cannot create group %s",
                  out->target, path);
  return g;
}

int
h5out_commit (h5out *out, couette_status *status)
{
  int rc = h5_layout_apply (out->file, status);

  if (H5Fclose (out->file) < 0 && !rc)
    rc = couette_fail (status, COUETTE_EIO, "%s: closing the file failed",
                       out->tmp);
  out->file = H5I_INVALID_HID;
  if (!rc && rename (out->tmp, out->target) != 0)
    rc = couette_fail (status, COUETTE_EIO, "%s: cannot rename %s over it: %s",
                       out->target, out->tmp, strerror (errno));
  if (rc)
    unlink (out->tmp);
  free (out->tmp);
  free (out->target);
  free (out);
  return rc;
}

void
h5out_abort (h5out *out)
{
  if (!out)
    return;
  if (out->file >= 0)
    H5Fclose (out->file);
  if (out->tmp)
    {
      unlink (out->tmp);
      free (out->tmp);
    }
  free (out->target);
  free (out);
}

/* ---- writers ---- */

static int
write_attr (hid_t loc, const char *name, hid_t type, const void *value,
            couette_status *status)
{
  hid_t space = H5Screate (H5S_SCALAR);
  hid_t attr;
  herr_t err;

  if (H5Aexists (loc, name) > 0)
    H5Adelete (loc, name);
  attr = H5Acreate2 (loc, name, type, space, H5P_DEFAULT, H5P_DEFAULT);
  err = attr < 0 ? -1 : H5Awrite (attr, type, value);
  if (attr >= 0)
    H5Aclose (attr);
  H5Sclose (space);
  if (err < 0)
    return couette_fail (status, COUETTE_EIO, "cannot write attribute %s", name);
  return 0;
}

int
h5_write_attr_double (hid_t loc, const char *name, double value,
                      couette_status *status)
{
  return write_attr (loc, name, H5T_NATIVE_DOUBLE, &value, status);
}

int
h5_write_attr_int (hid_t loc, const char *name, long long value,
                   couette_status *status)
{
  return write_attr (loc, name, H5T_NATIVE_LLONG, &value, status);
}

/* Variable-length UTF-8: what h5py and netCDF read as str. */
static hid_t
text_type (void)
{
  hid_t type = H5Tcopy (H5T_C_S1);
  H5Tset_size (type, H5T_VARIABLE);
  H5Tset_cset (type, H5T_CSET_UTF8);
  return type;
}

int
h5_write_attr_string (hid_t loc, const char *name, const char *value,
                      couette_status *status)
{
  hid_t type = text_type ();
  int rc = write_attr (loc, name, type, &value, status);
  H5Tclose (type);
  return rc;
}

static int
write_dataset (hid_t loc, const char *name, hid_t type, const void *data,
               int rank, const hsize_t *dims, couette_status *status)
{
  hid_t space, set;
  herr_t err;

  if (H5Lexists (loc, name, H5P_DEFAULT) > 0)
    H5Ldelete (loc, name, H5P_DEFAULT);
  space = H5Screate_simple (rank, dims, NULL);
  set = H5Dcreate2 (loc, name, type, space, H5P_DEFAULT, H5P_DEFAULT,
                    H5P_DEFAULT);
  /* An empty dataset has nothing to write. */
  err = set < 0 ? -1
        : (dims[0] == 0 || (rank == 2 && dims[1] == 0)) ? 0
        : H5Dwrite (set, type, H5S_ALL, H5S_ALL, H5P_DEFAULT, data);
  if (set >= 0)
    H5Dclose (set);
  H5Sclose (space);
  if (err < 0)
    return couette_fail (status, COUETTE_EIO, "cannot write dataset %s", name);
  return 0;
}

int
h5_write_vector (hid_t loc, const char *name, const double *data, size_t n,
                 couette_status *status)
{
  hsize_t dims[1] = { n };
  return write_dataset (loc, name, H5T_NATIVE_DOUBLE, data, 1, dims, status);
}

int
h5_write_matrix (hid_t loc, const char *name, const double *data, size_t rows,
                 size_t cols, couette_status *status)
{
  hsize_t dims[2] = { rows, cols };
  return write_dataset (loc, name, H5T_NATIVE_DOUBLE, data, 2, dims, status);
}

int
h5_write_ivector (hid_t loc, const char *name, const int64_t *data, size_t n,
                  couette_status *status)
{
  hsize_t dims[1] = { n };
  return write_dataset (loc, name, H5T_NATIVE_INT64, data, 1, dims, status);
}

/* A 0-D dataset NAME of LOC holding VALUE of TYPE, or the attribute NAME
 * where a dataset of that name is there (see h5.h). */
static int
write_scalar (hid_t loc, const char *name, hid_t type, const void *value,
              couette_status *status)
{
  if (H5Lexists (loc, name, H5P_DEFAULT) > 0)
    {
      hid_t set = H5Dopen2 (loc, name, H5P_DEFAULT);
      int scalar = h5_is_scalar_set (set);
      if (set >= 0)
        H5Dclose (set);
      if (!scalar)
        return write_attr (loc, name, type, value, status);
      H5Ldelete (loc, name, H5P_DEFAULT);
    }
  if (H5Aexists (loc, name) > 0)
    H5Adelete (loc, name);
  hid_t space = H5Screate (H5S_SCALAR);
  hid_t set = H5Dcreate2 (loc, name, type, space, H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
  herr_t err = set < 0 ? -1 : H5Dwrite (set, type, H5S_ALL, H5S_ALL, H5P_DEFAULT, value);
  if (set >= 0)
    H5Dclose (set);
  H5Sclose (space);
  if (err < 0)
    return couette_fail (status, COUETTE_EIO, "cannot write scalar %s", name);
  return 0;
}

int
h5_write_scalar (hid_t loc, const char *name, double value, couette_status *status)
{
  return write_scalar (loc, name, H5T_NATIVE_DOUBLE, &value, status);
}

int
h5_write_scalar_int (hid_t loc, const char *name, long long value,
                     couette_status *status)
{
  return write_scalar (loc, name, H5T_NATIVE_LLONG, &value, status);
}

int
h5_is_scalar_set (hid_t id)
{
  if (id < 0 || H5Iget_type (id) != H5I_DATASET)
    return 0;
  hid_t space = H5Dget_space (id);
  int scalar = space >= 0 && H5Sget_simple_extent_type (space) == H5S_SCALAR;
  if (space >= 0)
    H5Sclose (space);
  return scalar;
}

/* ---- readers ---- */

static int
is_hdf5 (const char *path)
{
  /* H5Fis_accessible is the 1.12 name; 1.10 has H5Fis_hdf5. */
#if H5_VERSION_GE(1, 12, 0)
  return H5Fis_accessible (path, H5P_DEFAULT) > 0;
#else
  return H5Fis_hdf5 (path) > 0;
#endif
}

hid_t
h5in_open (const char *path, couette_status *status)
{
  hid_t file;

  if (access (path, R_OK) != 0)
    {
      couette_fail (status, COUETTE_ENOINPUT, "%s: %s", path, strerror (errno));
      return H5I_INVALID_HID;
    }
  if (!is_hdf5 (path))
    {
      couette_fail (status, COUETTE_EFORMAT,
                    "%s: not an HDF5 file (or a damaged one)", path);
      return H5I_INVALID_HID;
    }
  file = H5Fopen (path, H5F_ACC_RDONLY, H5P_DEFAULT);
  if (file < 0)
    {
      couette_fail (status, COUETTE_EFORMAT, "%s: cannot open as HDF5 (damaged?)",
                    path);
      return H5I_INVALID_HID;
    }
  if (H5Aexists (file, H5_MARK) <= 0)
    {
      H5Fclose (file);
      couette_fail (status, COUETTE_EFORMAT,
                    "%s: an HDF5 file, but not one written by couette "
                    "(no '%s' attribute)", path, H5_MARK);
      return H5I_INVALID_HID;
    }
  return file;
}

void
h5in_close (hid_t file)
{
  if (file >= 0)
    H5Fclose (file);
}

int
h5_has (hid_t file, const char *path)
{
  const char *p;
  char buf[1024];

  /* H5Lexists needs each parent to exist, so walk the path; "/" and "."
   * (the location itself) always exist. */
  if (!strcmp (path, "/") || !strcmp (path, "."))
    return 1;
  for (p = path + 1;; p++)
    if (*p == '/' || *p == '\0')
      {
        size_t len = (size_t) (p - path);
        if (len >= sizeof buf)
          return 0;
        memcpy (buf, path, len);
        buf[len] = '\0';
        if (H5Lexists (file, buf, H5P_DEFAULT) <= 0)
          return 0;
        if (*p == '\0')
          return 1;
      }
}

int
h5_read_dataset (hid_t file, const char *path, double **data, size_t *rows,
                 size_t *cols, couette_status *status)
{
  hid_t set, space;
  hsize_t dims[2] = { 0, 1 };
  int rank;
  size_t count;

  *data = NULL;
  if (!h5_has (file, path))
    return couette_fail (status, COUETTE_EINVAL, "no dataset %s", path);
  set = H5Dopen2 (file, path, H5P_DEFAULT);
  if (set < 0)
    return couette_fail (status, COUETTE_EINVAL, "%s is not a dataset", path);
  space = H5Dget_space (set);
  rank = H5Sget_simple_extent_ndims (space);
  if (rank < 1 || rank > 2)
    {
      H5Sclose (space);
      H5Dclose (set);
      return rank == 0
             ? couette_fail (status, COUETTE_EFORMAT, "%s is a scalar (`couette info` "
                             "prints it): only vectors and matrices", path)
             : couette_fail (status, COUETTE_EFORMAT,
                             "%s has rank %d: only vectors and matrices", path, rank);
    }
  H5Sget_simple_extent_dims (space, dims, NULL);
  H5Sclose (space);
  count = (size_t) dims[0] * (size_t) dims[1];
  *data = malloc ((count ? count : 1) * sizeof **data);
  if (!*data)
    {
      H5Dclose (set);
      return couette_fail (status, COUETTE_ENOMEM, "out of memory");
    }
  if (count && H5Dread (set, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT,
                        *data) < 0)
    {
      H5Dclose (set);
      free (*data);
      *data = NULL;
      return couette_fail (status, COUETTE_EFORMAT,
                           "%s: cannot be read as numbers", path);
    }
  H5Dclose (set);
  *rows = dims[0];
  *cols = dims[1];
  return 0;
}

int
h5_read_exact (hid_t loc, const char *path, size_t n, double *out,
               couette_status *status)
{
  double *data = NULL;
  size_t rows, cols;

  if (h5_read_dataset (loc, path, &data, &rows, &cols, status))
    return status ? status->code : COUETTE_EFORMAT;
  if (rows * cols != n)
    {
      free (data);
      return couette_fail (status, COUETTE_EFORMAT,
                           "%s holds %zu values, expected %zu", path,
                           rows * cols, n);
    }
  memcpy (out, data, n * sizeof *out);
  free (data);
  return 0;
}

static hid_t
open_attr (hid_t loc, const char *obj, const char *name,
           couette_status *status)
{
  hid_t attr;

  if (!h5_has (loc, obj) || H5Aexists_by_name (loc, obj, name, H5P_DEFAULT) <= 0)
    {
      couette_fail (status, COUETTE_EINVAL, "no attribute %s on %s", name, obj);
      return H5I_INVALID_HID;
    }
  attr = H5Aopen_by_name (loc, obj, name, H5P_DEFAULT, H5P_DEFAULT);
  if (attr < 0)
    couette_fail (status, COUETTE_EFORMAT, "cannot open attribute %s on %s",
                  name, obj);
  return attr;
}

int
h5_read_attr_double (hid_t loc, const char *obj, const char *name,
                     double *value, couette_status *status)
{
  hid_t attr = open_attr (loc, obj, name, status);
  herr_t err;

  if (attr < 0)
    return status ? status->code : COUETTE_EINVAL;
  err = H5Aread (attr, H5T_NATIVE_DOUBLE, value);
  H5Aclose (attr);
  if (err < 0)
    return couette_fail (status, COUETTE_EFORMAT,
                         "attribute %s on %s is not a number", name, obj);
  return 0;
}

int
h5_read_scalar (hid_t loc, const char *obj, const char *name, double *value,
                couette_status *status)
{
  hid_t group = h5_has (loc, obj) ? H5Oopen (loc, obj, H5P_DEFAULT) : H5I_INVALID_HID;
  hid_t set = group >= 0 && H5Lexists (group, name, H5P_DEFAULT) > 0
              ? H5Dopen2 (group, name, H5P_DEFAULT) : H5I_INVALID_HID;
  int rc;
  if (h5_is_scalar_set (set))
    rc = H5Dread (set, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, value) < 0
         ? couette_fail (status, COUETTE_EFORMAT, "scalar %s of %s is not a number",
                         name, obj)
         : 0;
  else if (group >= 0 && H5Aexists (group, name) > 0)
    rc = h5_read_attr_double (loc, obj, name, value, status);
  else
    rc = couette_fail (status, COUETTE_EINVAL, "no scalar %s in %s", name, obj);
  if (set >= 0)
    H5Dclose (set);
  if (group >= 0)
    H5Oclose (group);
  return rc;
}

char *
h5_attr_text (hid_t attr)
{
  hid_t type = H5Aget_type (attr);
  int is_string = H5Tget_class (type) == H5T_STRING;
  char *s = NULL;
  if (is_string && H5Tis_variable_str (type) > 0)
    {
      char *v = NULL;
      hid_t mem = text_type ();
      if (H5Aread (attr, mem, &v) >= 0 && v)
        s = strdup (v);
      H5free_memory (v);
      H5Tclose (mem);
    }
  else if (is_string)
    {
      /* fixed-length: files of earlier versions */
      size_t size = H5Tget_size (type);
      hid_t mem = H5Tcopy (H5T_C_S1);
      H5Tset_size (mem, size);
      s = calloc (size + 1, 1);
      if (s && H5Aread (attr, mem, s) < 0)
        {
          free (s);
          s = NULL;
        }
      H5Tclose (mem);
    }
  H5Tclose (type);
  return s;
}

int
h5_read_attr_string (hid_t loc, const char *obj, const char *name,
                     char **value, couette_status *status)
{
  hid_t attr = open_attr (loc, obj, name, status);

  *value = NULL;
  if (attr < 0)
    return status ? status->code : COUETTE_EINVAL;
  *value = h5_attr_text (attr);
  H5Aclose (attr);
  if (!*value)
    return couette_fail (status, COUETTE_EFORMAT,
                         "attribute %s on %s is not a string", name, obj);
  return 0;
}
