/* couette stats: the modes on numbers given as options: binomial
 * bounds (--binomial), Student's t (--student), Welch's test (--welch)
 * and two estimates in their errors (--compare). */
#include <config.h>
#include "cli/stats_modes.h"

#include "cli/commands.h"
#include "stats/binomial.h"
#include "stats/compare.h"
#include "stats/welch.h"
#include "status.h"

#include <gsl/gsl_cdf.h>
#include <math.h>
#include <stdarg.h>
#include <stdio.h>

/* A mode's numbers refused: "couette stats: WHAT: the cause" (WHAT from
 * FMT, naming the options), exit status 2. */
static int __attribute__ ((format (printf, 2, 3)))
refuse (const couette_status *st, const char *fmt, ...)
{
  char what[256];
  va_list ap;
  va_start (ap, fmt);
  vsnprintf (what, sizeof what, fmt, ap);
  va_end (ap);
  cli_error (STATS_SUB, "%s: %s", what, st->msg);
  return 2;
}

int
cmd_stats_binomial (const stats_options *o)
{
  couette_status st;
  double lo, hi, cdf;
  if (stats_binomial_lower (o->k, o->n, o->alpha, &lo, &st)
      || stats_binomial_upper (o->k, o->n, o->alpha, &hi, &st)
      || (o->have_p && stats_binomial_cdf (o->k, o->n, o->p, &cdf, &st)))
    return refuse (&st, "--binomial=%u/%u", o->k, o->n);
  printf ("k = %u\nn = %u\nfraction = %.6g\nlower = %.6g\nupper = %.6g\n",
          o->k, o->n, (double) o->k / o->n, lo, hi);
  if (o->have_p)
    printf ("cdf = %.6g\n", cdf);
  return 0;
}

/* Student's t with o->dof degrees of freedom (any > 0: Welch's are not
 * whole): the two-sided quantile at level alpha and, with --t, the
 * two-sided tail probability of t. */
int
cmd_stats_student (const stats_options *o)
{
  couette_status st;
  double q;
  if (stats_student_quantile (o->dof, o->alpha, &q, &st))
    return refuse (&st, "--student=%g --alpha=%g", o->dof, o->alpha);
  printf ("dof = %g\nalpha = %g\nquantile = %.6g\n", o->dof, o->alpha, q);
  if (o->have_t)
    printf ("p = %.6g\n", 2.0 * gsl_cdf_tdist_Q (fabs (o->t), o->dof));
  return 0;
}

/* Welch's test of o->welch at level o->alpha.  The test takes the whole
 * number of degrees of freedom below Welch's (test_dof), the
 * conservative rounding of the tables: the level is then at most
 * alpha. */
int
cmd_stats_welch (const stats_options *o)
{
  const double *w = o->welch;
  couette_status st;
  stats_welch_result r;
  double q;
  if (stats_welch (w[0], w[1], (size_t) w[2], w[3], w[4], (size_t) w[5], &r, &st))
    return refuse (&st, "--welch");
  double dof = floor (r.dof);
  if (stats_student_quantile (dof, o->alpha, &q, &st))
    return refuse (&st, "--welch --alpha=%g", o->alpha);
  double p = 2.0 * gsl_cdf_tdist_Q (fabs (r.t), dof);
  printf ("diff = %.17g\nerr = %.17g\nt = %.6g\ndof = %.6g\ntest_dof = %g\n"
          "p = %.6g\nalpha = %g\nquantile = %.6g\nagree = %d\n", r.diff, r.err,
          r.t, r.dof, dof, p, o->alpha, q, fabs (r.t) <= q);
  return 0;
}

/* --compare at the threshold --q, or Student's quantile with --dof. */
int
cmd_stats_compare (const stats_options *o)
{
  const double *c = o->compare;
  couette_status st;
  stats_compare_result r;
  double q = o->q;
  couette_status_clear (&st);
  if (o->have_compare_dof
      && stats_student_quantile (o->compare_dof, o->alpha, &q, &st))
    return refuse (&st, "--compare --dof=%g --alpha=%g", o->compare_dof, o->alpha);
  int rc = stats_compare (c[0], c[1], c[2], c[3], &r, &st);
  if (rc == COUETTE_EINVAL)
    return refuse (&st, "--compare");
  printf ("diff = %.10g\nerr = %.6g\nz = %.4g\nrel = %.6g\nrel_err = %.4g\n"
          "q = %.6g\n", r.diff, r.err, r.z, r.rel, r.rel_err, q);
  if (rc == COUETTE_OK)
    printf ("side = %d\n", stats_side (r.z, q));
  else
    printf ("side = nan\nnote = %s\n", st.msg);
  return 0;
}
