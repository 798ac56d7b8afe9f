/* The paper's channel as a steady problem, for the kinetic tests: sigma =
 * 2, mass 1, theta = pi/6, mean area fraction 0.486, U = 5, width WIDTH
 * (38.5 for the paper's cell, L/sigma = 19.25). */
#ifndef COUETTE_TESTS_KINETIC_TESTLIB_H
#define COUETTE_TESTS_KINETIC_TESTLIB_H

#include <math.h>
#include "kinetic/steady.h"

#define PAPER_WIDTH 38.5

static inline steady_problem
paper_problem (const constitutive_type *law, double e_n, double width)
{
  jr_params par = { 2.0, 1.0, width, M_PI / 6, e_n, 0.486, 5.0, NULL, 1.0, 0.0, 0.4,
                  WALL_CONTACT_PAPER };
  steady_problem p;
  steady_problem_from_jr (&par, law, &p);
  return p;
}

#endif
