/* The main of every Check test program: run SUITE and exit with the
 * result.  GSL's abort handler and HDF5's error printing are off, as in
 * the program; CK_VERBOSITY and CK_FORK come from the environment. */
#ifndef COUETTE_TESTS_CHECK_MAIN_H
#define COUETTE_TESTS_CHECK_MAIN_H

#include <check.h>
#include <stdlib.h>
#include "io/h5.h"
#include "status.h"

static inline int
check_run (Suite *suite)
{
  SRunner *runner;
  int failed;

  couette_gsl_quiet ();
  h5_quiet ();
  runner = srunner_create (suite);
  srunner_run_all (runner, CK_ENV);
  failed = srunner_ntests_failed (runner);
  srunner_free (runner);
  return failed ? EXIT_FAILURE : EXIT_SUCCESS;
}

#endif
