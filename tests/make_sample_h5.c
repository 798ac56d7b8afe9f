/* Writes a small couette file through the library's HDF5 helpers, for the
 * shell tests of `info` and `export`. */
#include <config.h>
#include <stdio.h>
#include "io/h5.h"

int
main (int argc, char **argv)
{
  couette_status st;
  h5_provenance prov = { argc, argv, 5, NULL, NULL };
  double t[3] = { 0, 1, 2 };
  double xy[6] = { 0, 0, 2, -2, 4, -4 };
  double s[2] = { 1, 2 };
  h5out *out;
  hid_t g;

  if (argc != 2)
    return 2;
  out = h5out_create (argv[1], &prov, &st);
  if (!out)
    {
      fprintf (stderr, "%s\n", st.msg);
      return 1;
    }
  g = h5out_group (out, "/results", &st);
  h5_write_scalar (g, "marker", 7.25, &st);
  h5_write_vector (g, "t", t, 3, &st);
  h5_write_matrix (g, "xy", xy, 3, 2, &st);
  h5_write_vector (g, "short", s, 2, &st);
  H5Gclose (g);
  g = h5out_group (out, "/scene", &st);
  h5_write_attr_double (g, "e_n", 0.8, &st);
  H5Gclose (g);
  if (h5out_commit (out, &st))
    {
      fprintf (stderr, "%s\n", st.msg);
      return 1;
    }
  return 0;
}
