/* couette: Maxwellian averages of the rough-disk collision rule (see
 * rough.h). */
#include <config.h>
#include "kinetic/rough.h"

#include <math.h>
#include <gsl/gsl_integration.h>

/* One tangential rule: impulse -k g_t, at most mu' g_n; A = var(g_t) a. */
typedef struct
{
  double k, mu, a;
  int which;     /* 0: <j_t g_t>, 1: <j_t^2> */
} rule;

/* <j_t g_t> or <j_t^2> over g_t at fixed g_n = G, with z = g_t / sqrt a
 * standard normal and the contact sticking for |z| <= w. */
static double
at_gn (double g, void *params)
{
  const rule *r = params;
  double w = r->mu * g / (r->k * sqrt (r->a));
  double in, abs_out, out;      /* <z^2; |z| <= w>, <|z|; |z| > w>, P(|z| > w) */
  if (isinf (w))
    {
      in = 1.0;
      abs_out = out = 0.0;
    }
  else
    {
      double gauss = exp (-0.5 * w * w);
      in = erf (w / M_SQRT2) - sqrt (2.0 / M_PI) * w * gauss;
      abs_out = sqrt (2.0 / M_PI) * gauss;
      out = erfc (w / M_SQRT2);
    }
  double v = r->which == 0
    ? -(r->k * r->a * in + r->mu * g * sqrt (r->a) * abs_out)
    : r->k * r->k * r->a * in + r->mu * r->mu * g * g * out;
  return g * exp (-0.5 * g * g) * v;   /* the Rayleigh weight of g_n */
}

/* Over the Rayleigh g_n: adaptive on [0, inf), to 1e-12 relative. */
static double
over_gn (rule *r, int which)
{
  static const size_t LIMIT = 200;
  gsl_integration_workspace *w = gsl_integration_workspace_alloc (LIMIT);
  gsl_function f = { at_gn, r };
  double v = NAN, err;
  r->which = which;
  if (w)
    gsl_integration_qagiu (&f, 0.0, 1e-14, 1e-12, LIMIT, w, &v, &err);
  gsl_integration_workspace_free (w);
  return v;
}

/* The spins' net gain per collision, R A / (q + R) + B / q, at R. */
static double
spin_gain (double k, double mu, double q, double R)
{
  rule r = { k, mu, 1.0 + R / q, 0 };
  return R / (q + R) * over_gn (&r, 0) + over_gn (&r, 1) / q;
}

double
rough_sticking_ratio (double e_t, double q)
{
  return q * (1.0 - e_t) / (1.0 + 2.0 * q + e_t);
}

int
rough_average (double e_n, double e_t, double mu, double q, rough_averages *out)
{
  if (!(e_n >= 0 && e_n <= 1 && e_t >= -1 && e_t <= 1 && mu >= 0 && q > 0))
    return -1;
  *out = (rough_averages) { e_n, e_t, mu, q, 0.0, 1.0, 1.0 - e_n * e_n, 0.0 };
  double k = q * (1.0 - e_t) / (2.0 * (1.0 + q)), mu1 = mu * (1.0 + e_n) / 2.0;
  if (k == 0.0 || mu1 == 0.0)
    return 0;
  /* the gain is positive at R = 0 (collisions spin the disks up) and
   * negative at the sticking ratio and above, which bounds R (sliding
   * only takes less tangential impulse); bisection to round-off */
  double lo = 0.0, hi = 1.01 * rough_sticking_ratio (e_t, q) + 1e-12;
  for (int it = 0; it < 200 && hi - lo > 4e-16 * hi; it++)
    {
      double mid = 0.5 * (lo + hi);
      if (spin_gain (k, mu1, q, mid) > 0.0)
        lo = mid;
      else
        hi = mid;
    }
  double R = 0.5 * (lo + hi), a = 1.0 + R / q, b = mu1 / (k * sqrt (a));
  rule pair = { k, mu1, a, 0 };
  double A = over_gn (&pair, 0), B = over_gn (&pair, 1);
  out->ratio = R;
  out->stick = isinf (b) ? 1.0 : b / sqrt (1.0 + b * b);
  out->loss = 1.0 - e_n * e_n - 2.0 * (A + B * (1.0 + 1.0 / q));
  out->eta_t = k * out->stick;
  return 0;
}
