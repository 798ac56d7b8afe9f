/* couette stability: eigenvalues of the local stability matrix of the JR
 * state, at one wave vector or along the scans of the paper's Figs 4-9. */
#include <config.h>
#include "cli/commands.h"
#include "cli/stability_modes.h"
#include "io/h5group.h"
#include "kinetic/input.h"
#include "kinetic/scan.h"
#include "status.h"

#include <getopt.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

enum { OPT_INPUT = 256, OPT_RANGE, OPT_Y, OPT_KX, OPT_KY, OPT_ALPHA, OPT_KABS,
       OPT_SCAN, OPT_TABLE, OPT_MODES, OPT_GLOBAL };

typedef enum { SCAN_POINT, SCAN_K, SCAN_KY, SCAN_ANGLE, SCAN_EDGE,
               SCAN_CRITICAL } scan_kind;

static void
stability_usage (FILE *out)
{
  fprintf (out,
    "Usage: couette stability [OPTION]...\n"
    "Eigenvalues of the local linear stability matrix A of the symmetric\n"
    "Jenkins-Richman state at one height y: a perturbation\n"
    "x exp(i k.r), x = (drho, du_x, du_y, dT), evolves as dx/dt = -A x, so an\n"
    "eigenvalue with negative real part is unstable.  Eigenvalues are sorted\n"
    "by ascending real part (ties: ascending imaginary part); the first is\n"
    "the least stable.  k is in inverse scene length units; scan ranges and\n"
    "the upper zero are also given in units of pi/L.\n"
    "\n"
    "Inputs: as for `couette jr`:\n"
    "      --scene=FILE --e-n=E --area-fraction=NU --ly=LY --radius=R\n"
    "      --mass=M --spacing=D --wall-speed=U --width=L --theta=RAD\n"
    "      --e-t=E --mu=M        rough disks, for --constitutive=rough\n"
    "      --y=Y                 height of the frozen base state (default 0)\n"
    "What to compute (--scan, default point):\n"
    "      --scan=point          one wave vector --kx, --ky (default 2pi/L, 0)\n"
    "      --scan=k              |k| from --from to --to (units pi/L, default\n"
    "                            0.02 .. 8) along --alpha (default pi/4), and\n"
    "                            the upper zero of the least stable branch\n"
    "      --scan=ky             k_y from --from to --to (units pi/L, default\n"
    "                            -8 .. 8) at fixed --kx (default 2pi/L)\n"
    "      --scan=angle          the direction alpha from 0 to 2pi at fixed\n"
    "                            --kabs (default 2pi/L), and the most unstable\n"
    "                            direction\n"
    "      --scan=edge           the upper zero along --alpha for e_n from\n"
    "                            --en-min to --en-max (log-spaced in 1-e_n)\n"
    "      --scan=critical       the e_n in [--en-min, --en-max] at which the\n"
    "                            upper zero along --alpha equals 2pi/L\n"
    "      --kx=KX --ky=KY --alpha=RAD --kabs=K\n"
    "      --from=X --to=X       scan range in units of pi/L\n"
    "      --points=N            points of a scan (default 201; edge 41)\n"
    "      --en-min=E --en-max=E e_n range (default 0.9 .. 0.999999)\n"
    "      --constitutive=NAME   dense (the paper's, default), enskog or rough;\n"
    "                            with enskog or rough the base state is the\n"
    "                            steady state of the discretised equations\n"
    "                            (couette jr --steady)\n"
    "      --wall-contact=C      paper (default) or balance (couette jr)\n"
    "Global analysis of the whole channel, walls included:\n"
    "      --global              the spectrum of perturbations f(y)\n"
    "                            exp(i kx x + s t) of the steady state, with\n"
    "                            the linearised wall conditions; eigenvalues\n"
    "                            lambda = -s in the same convention (Re < 0\n"
    "                            unstable), least stable first; only those\n"
    "                            that agree between N and 3N/2 points\n"
    "      --kx=KX               wave number along the flow (default 0: the\n"
    "                            shear-banding mode)\n"
    "      --points=N            Chebyshev points, 9..683 (default 65)\n"
    "      --modes=M             eigenvalue lines printed (default 8)\n"
    "      --scan=critical       the largest e_n in [--en-min, --en-max] at\n"
    "                            which the least stable mode at --kx becomes\n"
    "                            unstable (default 33 points), and its parity;\n"
    "                            scanned_to_e_n: where the scan ended (early\n"
    "                            where the symmetric state ends)\n"
    "Output:\n"
    "  -o, --output=FILE         HDF5 file to write (group /stability)\n"
    "  -p, --print               print `eigenvalue = RE IM` lines (point) and\n"
    "                            the scalars as `name = value` lines\n"
    "  -t, --table               print the scan as columns: parameter, kx, ky,\n"
    "                            then RE IM of each eigenvalue in order (edge:\n"
    "                            e_n, upper zero, upper zero in pi/L)\n"
    "  -h, --help                display this help and exit\n"
    "\n"
    "Datasets: param (the scanned variable), param_L_over_pi (k scans in\n"
    "units of pi/L), kx, ky, re and im (N x 4), least_stable; edge: e_n,\n"
    "upper_zero, upper_zero_L_over_pi.  Scalars: e_n, y, alpha, L, k_system\n"
    "(2pi/L), upper_zero, upper_zero_L_over_pi, alpha_most_unstable,\n"
    "re_most_unstable, critical_e_n, as computed.\n"
    "--global prints `eigenvalue = RE IM` lines, then parity (odd: the\n"
    "density perturbation of the least stable mode is antisymmetric, a\n"
    "band at one wall; even; mixed) and least_stable_re, least_stable_im,\n"
    "convergence, kx, modes and the discarded modes by cause (infinite,\n"
    "spurious, neutral at kx = 0); /global holds re, im, parity (-1 odd, 1 even, 0\n"
    "mixed), convergence, the base state y, nu, u, T and the eigenfunctions\n"
    "drho, dux, duy, dT (_re, _im; one row per mode) of the least stable\n"
    "modes.\n");
}

typedef struct
{
  scan_kind kind;
  double y, kx, ky, alpha, kabs;
  jr_range range;
} stab_opts;

typedef struct
{
  size_t n;
  double *param, *param_pi, *kx, *ky, *re, *im, *least;
} stab_table;

static void
table_free (stab_table *t)
{
  free (t->param);
  free (t->param_pi);
  free (t->kx);
  free (t->ky);
  free (t->re);
  free (t->im);
  free (t->least);
}

static int
table_alloc (stab_table *t, size_t n, couette_status *status)
{
  memset (t, 0, sizeof *t);
  t->n = n;
  t->param = malloc (n * sizeof (double));
  t->param_pi = malloc (n * sizeof (double));
  t->kx = malloc (n * sizeof (double));
  t->ky = malloc (n * sizeof (double));
  t->re = malloc (n * STABILITY_N * sizeof (double));
  t->im = malloc (n * STABILITY_N * sizeof (double));
  t->least = malloc (n * sizeof (double));
  if (!t->param || !t->param_pi || !t->kx || !t->ky || !t->re || !t->im
      || !t->least)
    {
      table_free (t);
      return couette_fail (status, COUETTE_ENOMEM, "stability: out of memory");
    }
  return 0;
}

/* Fill one row of a scan table. */
static int
table_row (stab_table *t, size_t i, const scan_base *b, double param,
           double param_pi, double kx, double ky, couette_status *status)
{
  double complex ev[STABILITY_N];
  size_t j;
  int rc = scan_eigenvalues (b, kx, ky, ev, status);
  if (rc)
    return rc;
  t->param[i] = param;
  t->param_pi[i] = param_pi;
  t->kx[i] = kx;
  t->ky[i] = ky;
  for (j = 0; j < STABILITY_N; j++)
    {
      t->re[i * STABILITY_N + j] = creal (ev[j]);
      t->im[i * STABILITY_N + j] = cimag (ev[j]);
    }
  t->least[i] = creal (ev[0]);
  return 0;
}

static double
lerp (double a, double b, size_t i, size_t n)
{
  return n > 1 ? a + (b - a) * (double) i / (double) (n - 1) : a;
}

/* /stability: the table's columns (when it has rows) and the scalars */
static int
write_output (const char *path, int argc, char **argv,
              const couette_scene *sc, const stab_table *t,
              const h5_scalar *s, size_t ns, couette_status *status)
{
  h5_provenance prov = { argc, argv, 0, sc->text, sc->path };
  h5_column cols[7] = {
    { "param", t->param, t->n, 1 },
    { "param_L_over_pi", t->param_pi, t->n, 1 },
    { "kx", t->kx, t->n, 1 },
    { "ky", t->ky, t->n, 1 },
    { "re", t->re, t->n, STABILITY_N },
    { "im", t->im, t->n, STABILITY_N },
    { "least_stable", t->least, t->n, 1 }
  };
  return h5_write_group_file (path, &prov, "/stability", cols,
                              t->n ? 7 : 0, s, ns, status);
}

/* /stability of an edge scan: e_n, the upper zero, the zero in pi/L */
static int
write_edge (const char *path, int argc, char **argv, const couette_scene *sc,
            const stab_table *t, const h5_scalar *s, size_t ns,
            couette_status *status)
{
  h5_provenance prov = { argc, argv, 0, sc->text, sc->path };
  h5_column cols[3] = {
    { "e_n", t->param, t->n, 1 },
    { "upper_zero", t->kx, t->n, 1 },
    { "upper_zero_L_over_pi", t->param_pi, t->n, 1 }
  };
  return h5_write_group_file (path, &prov, "/stability", cols, 3, s, ns,
                              status);
}

/* The upper zero for a list of e_n: kept in a table whose columns are
 * e_n (param), the zero (kx column) and the zero in pi/L (param_pi). */
static int
edge_scan (jr_workspace *w, const jr_params *par, const stab_opts *o,
           stab_table *t, couette_status *status)
{
  size_t i;
  int rc;
  if (!(o->range.en_min > 0 && o->range.en_min < o->range.en_max
        && o->range.en_max < 1))
    return couette_fail (status, COUETTE_EINVAL,
                         "stability: --en-min = %g, --en-max = %g: allowed "
                         "0 < min < max < 1", o->range.en_min, o->range.en_max);
  if ((rc = table_alloc (t, o->range.points, status)))
    return rc;
  for (i = 0; i < t->n; i++)
    {
      jr_params p = *par;
      scan_base b;
      double k0, lq = lerp (log (1 - o->range.en_min), log (1 - o->range.en_max), i,
                            t->n);
      p.e_n = 1 - exp (lq);
      if ((rc = scan_base_init (w, &p, o->y, &b, status))
          || (rc = scan_upper_zero (&b, o->alpha, &k0, status)))
        return rc;
      t->param[i] = p.e_n;
      t->kx[i] = k0;
      t->param_pi[i] = k0 * p.width / M_PI;
      t->ky[i] = 0;
      memset (t->re + i * STABILITY_N, 0, STABILITY_N * sizeof (double));
      memset (t->im + i * STABILITY_N, 0, STABILITY_N * sizeof (double));
      t->least[i] = 0;
    }
  return 0;
}

static int
parse_scan (const char *text, scan_kind *kind)
{
  static const char *names[] = { "point", "k", "ky", "angle", "edge",
                                 "critical" };
  size_t i;
  for (i = 0; i < sizeof names / sizeof names[0]; i++)
    if (!strcmp (text, names[i]))
      {
        *kind = (scan_kind) i;
        return 0;
      }
  return -1;
}

int
cmd_stability (int argc, char **argv)
{
  static const struct option longopts[] = {
    JR_INPUT_OPTIONS (OPT_INPUT),
    { "y", required_argument, NULL, OPT_Y },
    { "kx", required_argument, NULL, OPT_KX },
    { "ky", required_argument, NULL, OPT_KY },
    { "alpha", required_argument, NULL, OPT_ALPHA },
    { "kabs", required_argument, NULL, OPT_KABS },
    JR_RANGE_OPTIONS (OPT_RANGE),
    { "scan", required_argument, NULL, OPT_SCAN },
    { "global", no_argument, NULL, OPT_GLOBAL },
    { "modes", required_argument, NULL, OPT_MODES },
    CLI_RESULT_OPTIONS
  };
  couette_status status;
  jr_input in;
  jr_params par;
  stab_opts o = { SCAN_POINT, 0, NAN, NAN, M_PI / 4, NAN,
                  { NAN, NAN, 0.9, 0.999999, 0 } };
  stab_table t;
  h5_scalar sc[16];
  size_t ns = 0, i, j;
  couette_scene *scene = NULL;
  jr_workspace *w = NULL;
  scan_base b;
  const char *output = NULL;
  double num, L, ksys;
  int c, idx, known, print = 0, table = 0, global = 0, modes = 8, rc;

  couette_gsl_quiet ();
  couette_status_clear (&status);
  jr_input_init (&in);
  memset (&t, 0, sizeof t);
  optind = 1;
  while ((c = getopt_long (argc, argv, "o:pth", longopts, &idx)) != -1)
    {
      switch (c)
        {
        case OPT_INPUT:
          if (jr_input_set (&in, longopts[idx].name, optarg, &known, &status))
            goto bad_option;
          continue;
        case OPT_RANGE:
          if (jr_range_set (&o.range, longopts[idx].name, optarg, &status))
            goto bad_option;
          continue;
        case OPT_SCAN:
          if (parse_scan (optarg, &o.kind))
            {
              cli_error ("stability", "--scan = '%s': allowed point, k, ky, "
                         "angle, edge, critical", optarg);
              return cli_usage_error ("stability");
            }
          continue;
        case 'o':
          output = optarg;
          continue;
        case 'p':
          print = 1;
          continue;
        case 't':
          table = 1;
          continue;
        case OPT_GLOBAL:
          global = 1;
          continue;
        case OPT_MODES:
          if (!cli_parse_int ("stability", "modes", optarg, 1, 100000,
                              &modes))
            return cli_usage_error ("stability");
          continue;
        case 'h':
          stability_usage (stdout);
          return 0;
        default:
          if (c < OPT_Y)
            return cli_usage_error ("stability");
        }
      /* the numeric options */
      if (jr_input_number (longopts[idx].name, optarg, &num, &status))
        goto bad_option;
      switch (c)
        {
        case OPT_Y: o.y = num; break;
        case OPT_KX: o.kx = num; break;
        case OPT_KY: o.ky = num; break;
        case OPT_ALPHA: o.alpha = num; break;
        case OPT_KABS: o.kabs = num; break;
        }
      continue;
    bad_option:
      cli_error ("stability", "%s", status.msg);
      return cli_usage_error ("stability");
    }
  if (cli_no_operands ("stability", optind, argc, argv))
    return 2;
  if (!output && !print && !table)
    {
      cli_error ("stability", "nothing to do: give --output=FILE, --print "
                 "or --table");
      return cli_usage_error ("stability");
    }
  if (global && ((o.kind != SCAN_POINT && o.kind != SCAN_CRITICAL)
                 || table))
    {
      cli_error ("stability", "--global computes one spectrum, or with "
                 "--scan=critical the critical e_n: the other scans and "
                 "--table are for the local analysis");
      return cli_usage_error ("stability");
    }
  if (global && o.range.points && (o.range.points < 9 || o.range.points > 683))
    {
      cli_error ("stability", "--points = %zu: allowed 9..683 with --global",
                 o.range.points);
      return cli_usage_error ("stability");
    }
  rc = jr_input_params (&in, &par, &scene, &status);
  if (!rc && global)
    {
      h5_provenance prov = { argc, argv, 0, scene->text, scene->path };
      if (o.kind == SCAN_CRITICAL)
        rc = stability_global_critical (&par, isnan (o.kx) ? 0 : o.kx,
                                        o.range.points ? o.range.points : 33,
                                        o.range.en_min, o.range.en_max, print,
                                        output, &prov, &status);
      else
        rc = stability_global (&par, isnan (o.kx) ? 0 : o.kx,
                               o.range.points ? o.range.points : 65, (size_t) modes,
                               print, output, &prov, &status);
      goto done;
    }
  if (o.range.points == 0)
    o.range.points = o.kind == SCAN_EDGE ? 41 : 201;

  if (!rc && !(w = jr_alloc (32, &status)))
    rc = status.code;
  if (rc)
    goto done;
  L = par.width;
  ksys = 2 * M_PI / L;
#define SCALAR(nm, v) (sc[ns++] = h5_number ((nm), (v)))
  if (o.kind != SCAN_EDGE && o.kind != SCAN_CRITICAL)
    {
      if ((rc = scan_base_init (w, &par, o.y, &b, &status)))
        goto done;
      SCALAR ("e_n", par.e_n);
    }
  SCALAR ("y", o.y);
  SCALAR ("L", L);
  SCALAR ("k_system", ksys);

  switch (o.kind)
    {
    case SCAN_POINT:
      {
        double kx = isnan (o.kx) ? ksys : o.kx, ky = isnan (o.ky) ? 0 : o.ky;
        if ((rc = table_alloc (&t, 1, &status))
            || (rc = table_row (&t, 0, &b, hypot (kx, ky),
                                hypot (kx, ky) * L / M_PI, kx, ky, &status)))
          goto done;
        SCALAR ("kx", kx);
        SCALAR ("ky", ky);
        break;
      }
    case SCAN_K:
      {
        double from = isnan (o.range.from) ? 0.02 : o.range.from,
               to = isnan (o.range.to) ? 8 : o.range.to, k0;
        if ((rc = table_alloc (&t, o.range.points, &status)))
          goto done;
        for (i = 0; i < t.n && !rc; i++)
          {
            double kp = lerp (from, to, i, t.n), k = kp * M_PI / L;
            rc = table_row (&t, i, &b, k, kp, k * cos (o.alpha),
                            k * sin (o.alpha), &status);
          }
        if (rc || (rc = scan_upper_zero (&b, o.alpha, &k0, &status)))
          goto done;
        SCALAR ("alpha", o.alpha);
        SCALAR ("upper_zero", k0);
        SCALAR ("upper_zero_L_over_pi", k0 * L / M_PI);
        break;
      }
    case SCAN_KY:
      {
        double from = isnan (o.range.from) ? -8 : o.range.from,
               to = isnan (o.range.to) ? 8 : o.range.to, kx = isnan (o.kx) ? ksys : o.kx;
        if ((rc = table_alloc (&t, o.range.points, &status)))
          goto done;
        for (i = 0; i < t.n && !rc; i++)
          {
            double kp = lerp (from, to, i, t.n);
            rc = table_row (&t, i, &b, kp * M_PI / L, kp, kx, kp * M_PI / L,
                            &status);
          }
        if (rc)
          goto done;
        SCALAR ("kx", kx);
        break;
      }
    case SCAN_ANGLE:
      {
        double kabs = isnan (o.kabs) ? ksys : o.kabs, am, rm;
        if ((rc = table_alloc (&t, o.range.points, &status)))
          goto done;
        for (i = 0; i < t.n && !rc; i++)
          {
            double a = lerp (0, 2 * M_PI, i, t.n);
            rc = table_row (&t, i, &b, a, a / M_PI, kabs * cos (a),
                            kabs * sin (a), &status);
          }
        if (rc || (rc = scan_most_unstable_angle (&b, kabs, &am, &rm,
                                                  &status)))
          goto done;
        SCALAR ("kabs", kabs);
        SCALAR ("alpha_most_unstable", am);
        SCALAR ("re_most_unstable", rm);
        break;
      }
    case SCAN_EDGE:
      if ((rc = edge_scan (w, &par, &o, &t, &status)))
        goto done;
      SCALAR ("alpha", o.alpha);
      break;
    case SCAN_CRITICAL:
      {
        double ec;
        if ((rc = scan_critical_en (w, &par, o.y, o.alpha, ksys, o.range.en_min,
                                    o.range.en_max, &ec, &status)))
          goto done;
        SCALAR ("alpha", o.alpha);
        SCALAR ("critical_e_n", ec);
        break;
      }
    }
#undef SCALAR

  if (print)
    {
      if (o.kind == SCAN_POINT)
        for (j = 0; j < STABILITY_N; j++)
          printf ("eigenvalue = %.17g %.17g\n", t.re[j], t.im[j]);
      cli_print_scalars (sc, ns);
    }
  if (table)
    for (i = 0; i < t.n; i++)
      {
        if (o.kind == SCAN_EDGE)
          printf ("%.17g %.17g %.17g\n", t.param[i], t.kx[i], t.param_pi[i]);
        else
          {
            printf ("%.17g %.17g %.17g", o.kind == SCAN_ANGLE ? t.param[i]
                                                             : t.param_pi[i],
                    t.kx[i], t.ky[i]);
            for (j = 0; j < STABILITY_N; j++)
              printf (" %.17g %.17g", t.re[i * STABILITY_N + j],
                      t.im[i * STABILITY_N + j]);
            printf ("\n");
          }
      }
  if (output)
    rc = o.kind == SCAN_EDGE
           ? write_edge (output, argc, argv, scene, &t, sc, ns, &status)
           : write_output (output, argc, argv, scene, &t, sc, ns, &status);

done:
  if (rc)
    cli_error ("stability", "%s", status.msg);
  table_free (&t);
  jr_free (w);
  scene_free (scene);
  return rc ? couette_exit_code (rc) : 0;
}
