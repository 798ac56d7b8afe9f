/* Writes a couette file with a /transport group of known MSD and VACF,
 * for the shell test of `couette diffusion`:
 *   msd_x = 2 D t (1 + 0.01 s(t)),  D = 1.7, b = 1
 *   msd_y = 2 D_y t^0.5 (1 + 0.01 s(t)), D_y = 0.3 (not diffusive)
 *   vacf_x = A exp(-t/tau) + 0.002 s(t), A = 2, tau = 4 (D = 8)
 *   vacf_y = the same with tau = 1
 * and errors for y only (msd_y_err = 1 % of msd_y, vacf_y_err = 0.002),
 * as a run with an ensemble has them, so both fit paths are exercised.
 * with s(t) = sin(7.3 t) a fixed, zero-mean wiggle so that the fits have
 * nonzero residuals (and errors) and the run is reproducible.  */
#include <config.h>
#include <math.h>
#include <stdio.h>
#include "io/h5.h"

enum { N = 201 };

int
main (int argc, char **argv)
{
  couette_status st;
  h5_provenance prov = { argc, argv, 1, NULL, NULL };
  double t[N], mx[N], my[N], cx[N], cy[N], my_err[N], cy_err[N];

  if (argc != 2)
    return 2;
  for (int i = 0; i < N; i++)
    {
      t[i] = 0.5 * i;
      double s = sin (7.3 * t[i]);
      mx[i] = 2.0 * 1.7 * t[i] * (1.0 + 0.01 * s);
      my[i] = 2.0 * 0.3 * sqrt (t[i]) * (1.0 + 0.01 * s);
      cx[i] = 2.0 * exp (-t[i] / 4.0) + 0.002 * s;
      cy[i] = 2.0 * exp (-t[i]) + 0.002 * s;
      my_err[i] = 0.01 * 2.0 * 0.3 * sqrt (t[i]);
      cy_err[i] = 0.002;
    }
  h5out *out = h5out_create (argv[1], &prov, &st);
  if (!out)
    {
      fprintf (stderr, "%s\n", st.msg);
      return 1;
    }
  hid_t g = h5out_group (out, "/transport", &st);
  if (g < 0 || h5_write_vector (g, "t", t, N, &st)
      || h5_write_vector (g, "msd_x", mx, N, &st)
      || h5_write_vector (g, "msd_y", my, N, &st)
      || h5_write_vector (g, "vacf_x", cx, N, &st)
      || h5_write_vector (g, "vacf_y", cy, N, &st)
      || h5_write_vector (g, "msd_y_err", my_err, N, &st)
      || h5_write_vector (g, "vacf_y_err", cy_err, N, &st))
    {
      fprintf (stderr, "%s\n", st.msg);
      h5out_abort (out);
      return 1;
    }
  H5Gclose (g);
  if (h5out_commit (out, &st))
    {
      fprintf (stderr, "%s\n", st.msg);
      return 1;
    }
  return 0;
}
