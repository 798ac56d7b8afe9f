/* Writes a couette file of known statistics for the shell test of
 * `couette stats`: make_stats_h5 FILE SEED SIGN.
 *
 * /timeseries/t        0, 1, ..., 19999
 * /timeseries/ar       0.3 + an AR(1) series of phi = 0.5, variance 1:
 *                      tau_int = 1.5 rows, error of the mean
 *                      sqrt(2 * 1.5 / 20000) = 0.0122
 * /timeseries/decay    SIGN (1 + 0.1 g) exp(-t / 2000) + 0.05 noise, g a
 *                      standard normal drawn once per file
 * /results/x           SEED (a scalar)  */
#include <config.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <gsl/gsl_randist.h>
#include <gsl/gsl_rng.h>
#include "io/h5.h"

enum { ROWS = 20000 };

int
main (int argc, char **argv)
{
  couette_status st;
  if (argc != 4)
    return 2;
  unsigned long seed = strtoul (argv[2], NULL, 10);
  double sign = atof (argv[3]);
  h5_provenance prov = { argc, argv, seed, NULL, NULL };
  static double t[ROWS], ar[ROWS], decay[ROWS];
  gsl_rng *rng = gsl_rng_alloc (gsl_rng_mt19937);
  gsl_rng_set (rng, seed);
  double x = gsl_ran_gaussian (rng, 1.0), amp = 1.0 + 0.1 * gsl_ran_gaussian (rng, 1.0);
  for (int i = 0; i < ROWS; i++)
    {
      t[i] = i;
      if (i > 0)
        x = 0.5 * x + sqrt (0.75) * gsl_ran_gaussian (rng, 1.0);
      ar[i] = 0.3 + x;
      decay[i] = sign * amp * exp (-t[i] / 2000.0) + gsl_ran_gaussian (rng, 0.05);
    }
  gsl_rng_free (rng);
  h5out *out = h5out_create (argv[1], &prov, &st);
  if (!out)
    {
      fprintf (stderr, "%s\n", st.msg);
      return 1;
    }
  hid_t g = h5out_group (out, "/timeseries", &st);
  int rc = h5_write_vector (g, "t", t, ROWS, &st)
    || h5_write_vector (g, "ar", ar, ROWS, &st)
    || h5_write_vector (g, "decay", decay, ROWS, &st);
  H5Gclose (g);
  g = h5out_group (out, "/results", &st);
  rc = rc || h5_write_scalar (g, "x", (double) seed, &st);
  H5Gclose (g);
  if (rc || h5out_commit (out, &st))
    {
      fprintf (stderr, "%s\n", st.msg);
      h5out_abort (out);
      return 1;
    }
  return 0;
}
