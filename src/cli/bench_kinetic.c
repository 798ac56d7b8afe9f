/* couette bench --kinetic: convergence and cost of the JR solver and of the
 * stability scans.  One line per case: `bench CASE key=value ...`. */
#include <config.h>
#include "cli/commands.h"
#include "kinetic/branch.h"
#include "kinetic/global.h"
#include "kinetic/scan.h"
#include "status.h"
#include "clock.h"

#include <getopt.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#define BENCH_REF_POINTS 256

static void
bench_kinetic_usage (FILE *out)
{
  fprintf (out,
    "Usage: couette bench --kinetic [OPTION]...\n"
    "Convergence and cost of the kinetic module, on the paper's cell\n"
    "(sigma = 2, L = 38.5, theta = pi/6, mean area fraction 0.486, U = 5):\n"
    "\n"
    "  bench jr-quadrature: the mean area fraction is a Gauss-Legendre\n"
    "    quadrature of nu(y) with `points` nodes on the half width; for each\n"
    "    count, the relative errors of the normal stress N and of nu at the\n"
    "    centre against 256 nodes, the particle-number error of that\n"
    "    solution measured with 256 nodes, and the time of one solve\n"
    "  bench jr-iteration: iterations of the normal-stress (density) loop and\n"
    "    the final |mean nu - target|\n"
    "  bench scans: the six figure scans of reproduce/fig04..09 (241 wave\n"
    "    vectors each, with the upper zero or the most unstable angle)\n"
    "  bench critical: the critical e_n along pi/4\n"
    "  bench global: for each number of Chebyshev points, the time of the\n"
    "    steady state (steady_find), of one spectrum (zggev on the pencil,\n"
    "    eigenvalues only) and of the checked spectrum (two grids, vectors),\n"
    "    and the relative error of the least stable eigenvalue at k_x = 0\n"
    "    and 2 pi/40 against 257 points (e_n = 0.9, dense and enskog)\n"
    "  bench continuation: the branches over e_n in 0.5 .. 0.9999 on 33\n"
    "    points, with and without the spectrum at each point\n"
    "\n"
    "  -r, --repeat=N   time each case as the best of N runs (default 5)\n"
    "  -h, --help       display this help and exit\n");
}

static jr_params
paper (double e_n)
{
  jr_params p = { 2.0, 1.0, 38.5, M_PI / 6, e_n, 0.486, 5.0, NULL, 1.0, 0.0, 0.4,
                  WALL_CONTACT_PAPER };
  return p;
}

static int
bench_quadrature (double e_n, int repeat, couette_status *st)
{
  static const size_t counts[] = { 2, 3, 4, 6, 8, 12, 16, 24, 32, 64 };
  jr_workspace *ref = jr_alloc (BENCH_REF_POINTS, st), *w;
  jr_params p = paper (e_n);
  jr_solution sref, s;
  size_t i;
  int r, rc = 0;
  if (!ref)
    return st->code;
  if ((rc = jr_solve (ref, &p, &sref, st)))
    goto done;
  for (i = 0; i < sizeof counts / sizeof counts[0] && !rc; i++)
    {
      double best = INFINITY, mass_err;
      if (!(w = jr_alloc (counts[i], st)))
        {
          rc = st->code;
          break;
        }
      for (r = 0; r < repeat && !rc; r++)
        {
          double t0 = clock_wall_seconds ();
          rc = jr_solve (w, &p, &s, st);
          best = fmin (best, clock_wall_seconds () - t0);
        }
      /* the particle number this solution really holds */
      if (!rc)
        {
          jr_fields f;
          double sum = 0;
          size_t k, nk = 4096;
          /* midpoint rule on 4096 cells: error ~ 1e-8 of the curvature,
             far below the errors reported for <= 8 points, and a check of
             the Gauss-Legendre values independent of both rules */
          for (k = 0; k < nk && !rc; k++)
            {
              rc = jr_fields_at (ref, &s, 0.5 * p.width * (k + 0.5) / nk,
                                 &f, st);
              sum += f.nu;
            }
          mass_err = fabs (sum / nk - p.area_fraction) / p.area_fraction;
        }
      if (!rc)
        printf ("bench jr-quadrature e_n=%g points=%zu N_rel_error=%.3e "
                "nu_center_rel_error=%.3e mass_rel_error_midpoint=%.3e "
                "seconds=%.3e\n", e_n, counts[i],
                fabs (s.normal_stress - sref.normal_stress)
                  / sref.normal_stress,
                fabs (s.nu_center - sref.nu_center) / sref.nu_center,
                mass_err, best);
      jr_free (w);
    }
  if (!rc)
    printf ("bench jr-iteration e_n=%g points=%d iterations=%d "
            "mean_error=%.3e resid_energy=%.4f\n", e_n, BENCH_REF_POINTS,
            sref.iterations, fabs (sref.mean_nu - p.area_fraction),
            sref.resid_energy);
done:
  jr_free (ref);
  return rc;
}

/* one figure scan as reproduce/figNN/checks runs it */
static int
figure_scan (jr_workspace *w, double e_n, int kind, couette_status *st)
{
  jr_params p = paper (e_n);
  scan_base b;
  double complex ev[STABILITY_N];
  double L = p.width, ksys = 2 * M_PI / L, x, y;
  int i, rc;
  if ((rc = scan_base_init (w, &p, 0.0, &b, st)))
    return rc;
  for (i = 0; i < 241 && !rc; i++)
    {
      double t = i / 240.0;
      if (kind == 0)          /* |k| along pi/4, 0 .. 6 pi/L */
        rc = scan_eigenvalues (&b, 6 * t * M_PI / L * cos (M_PI / 4),
                               6 * t * M_PI / L * sin (M_PI / 4), ev, st);
      else if (kind == 1)     /* k_y at k_x = 2 pi/L */
        rc = scan_eigenvalues (&b, ksys, (-6 + 12 * t) * M_PI / L, ev, st);
      else                    /* the angle at |k| = 2 pi/L */
        rc = scan_eigenvalues (&b, ksys * cos (2 * M_PI * t),
                               ksys * sin (2 * M_PI * t), ev, st);
    }
  if (rc)
    return rc;
  if (kind == 0)
    return scan_upper_zero (&b, M_PI / 4, &x, st);
  if (kind == 2)
    return scan_most_unstable_angle (&b, ksys, &x, &y, st);
  return 0;
}

static int
bench_scans (int repeat, couette_status *st)
{
  static const struct
  {
    double e_n;
    int kind;
  } figs[] = { { 0.9, 0 }, { 0.95, 1 }, { 0.997, 0 }, { 0.999, 0 },
               { 0.95, 2 }, { 0.997, 2 } };
  jr_workspace *w = jr_alloc (32, st);
  double best = INFINITY, bestc = INFINITY, ec = 0;
  int r, rc = 0;
  size_t i;
  if (!w)
    return st->code;
  for (r = 0; r < repeat && !rc; r++)
    {
      double t0 = clock_wall_seconds ();
      for (i = 0; i < 6 && !rc; i++)
        rc = figure_scan (w, figs[i].e_n, figs[i].kind, st);
      best = fmin (best, clock_wall_seconds () - t0);
    }
  if (!rc)
    printf ("bench scans figures=6 wave_vectors=%d seconds=%.3e "
            "under_1s=%s\n", 6 * 241, best, best < 1 ? "yes" : "no");
  for (r = 0; r < repeat && !rc; r++)
    {
      jr_params p = paper (0.9);
      double t0 = clock_wall_seconds ();
      rc = scan_critical_en (w, &p, 0.0, M_PI / 4, 2 * M_PI / p.width, 0.9,
                             0.999999, &ec, st);
      bestc = fmin (bestc, clock_wall_seconds () - t0);
    }
  if (!rc)
    printf ("bench critical alpha=pi/4 critical_e_n=%.12f seconds=%.3e\n", ec,
            bestc);
  jr_free (w);
  return rc;
}

/* the times of the steady state, of one raw spectrum and of the checked
   one (CHECKED = 0: skipped), and the least stable eigenvalue: of the
   checked spectrum, or the raw eigenvalue nearest to NEAR */
static int
global_case (const steady_problem *p, size_t n, double kx, int repeat,
             int checked, double complex near, double complex *least,
             double t[3], couette_status *st)
{
  steady_workspace *sw = steady_alloc (n, st);
  steady_state *s = steady_state_alloc (n, st);
  global_workspace *gw = global_alloc (n, st);
  double complex *ev = malloc (4 * n * sizeof *ev);
  global_spectrum sp;
  size_t count, i;
  int r, rc = !sw || !s || !gw || !ev ? COUETTE_ENOMEM : 0;
  t[0] = t[1] = t[2] = NAN;
  *least = NAN;
  for (r = 0; r < repeat && !rc; r++)
    {
      double t0 = clock_wall_seconds (), t1, t2;
      if ((rc = steady_find (sw, p, s, st)))
        break;
      t1 = clock_wall_seconds ();
      if ((rc = global_raw (gw, p, s, kx, ev, &count, st)))
        break;
      t2 = clock_wall_seconds ();
      t[0] = r ? fmin (t[0], t1 - t0) : t1 - t0;
      t[1] = r ? fmin (t[1], t2 - t1) : t2 - t1;
      if (checked)
        {
          if ((rc = global_solve (gw, p, s, kx, 1, &sp, st)))
            break;
          t[2] = r ? fmin (t[2], clock_wall_seconds () - t2)
                   : clock_wall_seconds () - t2;
          *least = sp.count ? sp.modes[0].eigenvalue : NAN;
          global_spectrum_free (&sp);
        }
      else
        for (i = 0; i < count; i++)
          if (isnan (creal (*least)) || cabs (ev[i] - near)
                                          < cabs (*least - near))
            *least = ev[i];
    }
  free (ev);
  global_free (gw);
  steady_state_free (s);
  steady_free (sw);
  return rc;
}

/* Error against points against time: each resolution's least stable
   eigenvalue against the next finer one (257 points: the raw eigenvalue
   nearest to the 129-point one, as the checked spectrum would need a
   385-point check grid) */
static int
bench_global (int repeat, couette_status *st)
{
  static const size_t counts[] = { 17, 33, 49, 65, 97, 129, 257 };
  static const double kxs[] = { 0.0, 2 * M_PI / 40 };
  enum { NC = sizeof counts / sizeof counts[0] };
  size_t l, k, i;
  int rc = 0;
  for (l = 0; constitutive_types[l] && !rc; l++)
    for (k = 0; k < 2 && !rc; k++)
      {
        jr_params par = paper (0.9);
        steady_problem p;
        double complex least[NC];
        double t[NC][3];
        steady_problem_from_jr (&par, constitutive_types[l], &p);
        for (i = 0; i < NC && !rc; i++)
          rc = global_case (&p, counts[i], kxs[k], counts[i] > 65 ? 1 : repeat,
                            i + 1 < NC, i ? least[i - 1] : 0, &least[i], t[i],
                            st);
        for (i = 0; i < NC && !rc; i++)
          {
            printf ("bench global law=%s e_n=0.9 kx=%.6g points=%zu "
                    "least_re=%.12e least_im=%.6e ", constitutive_types[l]->name,
                    kxs[k], counts[i], creal (least[i]), cimag (least[i]));
            if (i + 1 < NC)
              printf ("diff_to_next=%.2e ", cabs (least[i] - least[i + 1])
                                            / cabs (least[i + 1]));
            printf ("steady_s=%.3e spectrum_s=%.3e checked_s=%.3e%s\n",
                    t[i][0], t[i][1], t[i][2],
                    counts[i] == 65 ? (t[i][1] < 0.05
                                       ? " spectrum_under_50ms=yes"
                                       : " spectrum_under_50ms=no") : "");
          }
      }
  return rc;
}

static int
count_point (const branch_point *pt, const steady_problem *p,
             const steady_state *s, void *data)
{
  (void) pt;
  (void) p;
  (void) s;
  ++*(size_t *) data;
  return 0;
}

static int
bench_continuation (couette_status *st)
{
  size_t l;
  int spectrum, rc = 0;
  for (l = 0; constitutive_types[l] && !rc; l++)
    for (spectrum = 0; spectrum < 2 && !rc; spectrum++)
      {
        jr_params par = paper (0.9);
        steady_problem p;
        branch_options o;
        size_t points = 0;
        double t0;
        steady_problem_from_jr (&par, constitutive_types[l], &p);
        branch_options_default (&o);
        o.spectrum = spectrum;
        t0 = clock_wall_seconds ();
        rc = branch_continue (&p, 33, &o, count_point, &points, st);
        t0 = clock_wall_seconds () - t0;
        if (!rc)
          printf ("bench continuation law=%s e_n=0.5..0.9999 points=33 "
                  "spectrum=%s states=%zu seconds=%.3e under_10s=%s\n",
                  constitutive_types[l]->name, spectrum ? "yes" : "no",
                  points, t0, t0 < 10 ? "yes" : "no");
      }
  return rc;
}

int
bench_kinetic (int argc, char **argv)
{
  static const struct option longopts[] = {
    { "repeat", required_argument, NULL, 'r' },
    { "help", no_argument, NULL, 'h' },
    { NULL, 0, NULL, 0 }
  };
  couette_status st;
  int c, repeat = 5, rc = 0;

  couette_gsl_quiet ();
  couette_status_clear (&st);
  optind = 1;
  while ((c = getopt_long (argc, argv, "r:h", longopts, NULL)) != -1)
    switch (c)
      {
      case 'r':
        if (!cli_parse_int ("bench", "repeat", optarg, 1, 1000, &repeat))
          return cli_usage_error ("bench");
        break;
      case 'h':
        bench_kinetic_usage (stdout);
        return 0;
      default:
        return cli_usage_error ("bench");
      }
  if (cli_no_operands ("bench", optind, argc, argv))
    return 2;
  rc = bench_quadrature (0.9, repeat, &st);
  if (!rc)
    rc = bench_quadrature (0.999, repeat, &st);
  if (!rc)
    rc = bench_scans (repeat, &st);
  if (!rc)
    rc = bench_global (repeat, &st);
  if (!rc)
    rc = bench_continuation (&st);
  if (rc)
    {
      cli_error ("bench", "kinetic: %s", st.msg);
      return couette_exit_code (rc);
    }
  return 0;
}
