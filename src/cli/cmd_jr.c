/* couette jr: the symmetric Jenkins-Richman steady state of a scene. */
#include <config.h>
#include "cli/commands.h"
#include "io/h5group.h"
#include "cli/jr_modes.h"
#include "kinetic/input.h"
#include "kinetic/jr.h"
#include "status.h"

#include <getopt.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

enum { OPT_INPUT = 256, OPT_RANGE, OPT_QUAD, OPT_STEADY, OPT_CONTINUE,
       OPT_CONTINUE_IN, OPT_NO_SPECTRUM, OPT_LOCAL };

static void
jr_usage (FILE *out)
{
  fprintf (out,
    "Usage: couette jr [OPTION]...\n"
    "Solve the symmetric steady state of the Jenkins-Richman equations with\n"
    "the JR bumpy-wall boundary conditions for a scene, and write it to the\n"
    "group /jr of an HDF5 file.\n"
    "\n"
    "Inputs (a scene file, or the default scene, with overrides):\n"
    "      --scene=FILE          scene file (INI); default: the paper's cell\n"
    "      --e-n=E               normal restitution, 0 < E < 1\n"
    "      --area-fraction=NU    mean area fraction over the width L\n"
    "      --ly=LY               box height (wall-disk centres at +-LY/2)\n"
    "      --radius=R            disk radius (sigma = 2 R)\n"
    "      --mass=M              disk mass\n"
    "      --spacing=D           wall-disk spacing; sin(theta) = D/(2 sigma)\n"
    "      --wall-speed=U        wall speed: walls at +-U\n"
    "      --width=L             channel width of the theory (default\n"
    "                            LY - 1.5 R, the width the area fraction\n"
    "                            refers to)\n"
    "      --theta=RAD           bumpiness angle (overrides --spacing)\n"
    "      --constitutive=NAME   constitutive relations: dense (the paper's,\n"
    "                            default), enskog (kinetic and collisional\n"
    "                            parts) or rough (enskog for rough disks);\n"
    "                            the analytic state needs dense\n"
    "      --wall-contact=C      the gas's contact density at the walls:\n"
    "                            paper (default, chi = 2 nu g0) or balance\n"
    "                            (the wall's push is the row's pressure);\n"
    "                            the analytic state needs paper\n"
    "      --e-t=E --mu=M        the rough disks' tangential restitution and\n"
    "                            friction (default: the scene's; smooth\n"
    "                            scenes e_t = 1, mu = 0)\n"
    "Mode:\n"
    "      --local=NU,T,SHEAR    the relations alone in a uniform shear flow:\n"
    "                            pressure, shear_viscosity, shear_stress,\n"
    "                            S_over_N, dissipation,\n"
    "                            heating_over_dissipation, printed\n"
    "      --steady              the exact steady state of the discretised\n"
    "                            equations (Chebyshev collocation, Newton from\n"
    "                            the analytic state), written to /steady\n"
    "      --continue            follow the steady branches by pseudo-\n"
    "                            arclength continuation from the symmetric\n"
    "                            branch: every bifurcation on it is located\n"
    "                            and the branch leaving it followed too\n"
    "      --en-min=E --en-max=E the e_n range, from --en-max down (default\n"
    "                            0.5 .. 0.9999)\n"
    "      --continue-in=NAME    e-n (default), area-fraction or L-over-sigma\n"
    "      --from=X --to=X       the range of area-fraction or L-over-sigma\n"
    "      --no-spectrum         skip the global k_x = 0 spectrum at each\n"
    "                            point (faster)\n"
    "  -t, --table               with --continue: one row per point, as it is\n"
    "                            found: e_n, branch (0 symmetric), asymmetry,\n"
    "                            least_re, least_im (the least stable global\n"
    "                            eigenvalue at k_x = 0), parity, kind\n"
    "                            (regular, bifurcation, fold, end), parameter\n"
    "Numerics:\n"
    "      --points=N            profile points written, >= 2 (default 201);\n"
    "                            with --steady the Chebyshev points, 5..1025\n"
    "                            (default 65); with --continue 9..683\n"
    "                            (default 33)\n"
    "      --quad=N              Gauss-Legendre points for the mean area\n"
    "                            fraction on the half width (default 32)\n"
    "Output:\n"
    "  -o, --output=FILE         HDF5 file to write (group /jr)\n"
    "  -p, --print               print the scalars as `name = value` lines\n"
    "  -h, --help                display this help and exit\n"
    "\n"
    "Scalars: lambda, lambda_scaled (lambda/sqrt(1-e_n)), S_over_N, slip,\n"
    "T_center, T_wall, nu_center, nu_wall, shear_rate_center, normal_stress,\n"
    "shear_stress, and the relative residuals of the three wall boundary\n"
    "conditions (resid_normal, resid_tangential, resid_energy), which the\n"
    "leading-order theory leaves at O(1 - e_n) and O(sigma/L).\n"
    "Datasets: y, nu, rho, T, w, u, shear_rate (du/dy).\n"
    "\n"
    "--steady prints constitutive, S_over_N, slip, T_center, T_wall,\n"
    "nu_center, nu_wall, shear_rate_center, normal_stress, shear_stress,\n"
    "mean_nu, asymmetry (<y>/(L/2), weighted by nu), residual_max (the\n"
    "largest residual of the discretised equations relative to its terms),\n"
    "rcond (of the Newton matrix), points, iterations and the inputs; its\n"
    "datasets are y, nu, rho, T, u, shear_rate on the Chebyshev points.\n"
    "\n"
    "At least one of --output and --print must be given.\n");
}

/* The scalar results, in the order printed. */
static size_t
jr_scalars (const jr_solution *s, h5_scalar *out)
{
  const jr_params *p = &s->par;
  double x = 0.5 * s->lambda, up = p->wall_u - s->slip;
  size_t n = 0;
#define PUT(nm, v) (out[n++] = h5_number ((nm), (v)))
  PUT ("lambda", s->lambda);
  PUT ("lambda_scaled", s->lambda_scaled);
  PUT ("S_over_N", s->s_over_n);
  PUT ("slip", s->slip);
  PUT ("T_center", s->amplitude * s->amplitude);
  PUT ("T_wall", pow (s->amplitude * cosh (x), 2));
  PUT ("nu_center", s->nu_center);
  PUT ("nu_wall", s->nu_wall);
  PUT ("shear_rate_center", up * 2.0 / p->width
                            * (x > 0 ? x / sinh (x) : 1.0));
  PUT ("normal_stress", s->normal_stress);
  PUT ("shear_stress", s->shear_stress);
  PUT ("mean_nu", s->mean_nu);
  PUT ("resid_normal", s->resid_normal);
  PUT ("resid_tangential", s->resid_tangential);
  PUT ("resid_energy", s->resid_energy);
  PUT ("iterations", s->iterations);
#undef PUT
  return n + jr_input_scalars (p, out + n);
}

static int
jr_write (const char *path, int argc, char **argv, const couette_scene *sc,
          const jr_solution *s, const h5_scalar *scal, size_t n_scalars,
          jr_workspace *w, size_t points, couette_status *status)
{
  h5_provenance prov = { argc, argv, 0, sc->text, sc->path };
  static const char *names[] = { "y", "nu", "rho", "T", "w", "u",
                                 "shear_rate" };
  h5_column cols[7];
  double *col[7];
  size_t i, k;
  int rc = 0;

  for (k = 0; k < 7; k++)
    if (!(col[k] = malloc (points * sizeof (double))))
      {
        while (k-- > 0)
          free (col[k]);
        return couette_fail (status, COUETTE_ENOMEM, "jr: out of memory");
      }
  for (i = 0; i < points && !rc; i++)
    {
      jr_fields f;
      double y = s->par.width * (-0.5 + (double) i / (double) (points - 1));
      rc = jr_fields_at (w, s, y, &f, status);
      col[0][i] = y;
      col[1][i] = f.nu;
      col[2][i] = f.rho;
      col[3][i] = f.T;
      col[4][i] = sqrt (f.T);
      col[5][i] = f.u;
      col[6][i] = f.du;
    }
  for (k = 0; k < 7; k++)
    {
      cols[k].name = names[k];
      cols[k].data = col[k];
      cols[k].rows = points;
      cols[k].cols = 1;
    }
  if (!rc)
    rc = h5_write_group_file (path, &prov, "/jr", cols, 7, scal, n_scalars,
                              status);
  for (k = 0; k < 7; k++)
    free (col[k]);
  return rc;
}

int
cmd_jr (int argc, char **argv)
{
  static const struct option longopts[] = {
    JR_INPUT_OPTIONS (OPT_INPUT),
    JR_RANGE_OPTIONS (OPT_RANGE),
    { "quad", required_argument, NULL, OPT_QUAD },
    { "steady", no_argument, NULL, OPT_STEADY },
    { "continue", no_argument, NULL, OPT_CONTINUE },
    { "continue-in", required_argument, NULL, OPT_CONTINUE_IN },
    { "no-spectrum", no_argument, NULL, OPT_NO_SPECTRUM },
    { "local", required_argument, NULL, OPT_LOCAL },
    CLI_RESULT_OPTIONS
  };
  couette_status status;
  jr_input in;
  jr_params par;
  jr_solution sol;
  h5_scalar scalars[32];
  couette_scene *scene = NULL;
  jr_workspace *w = NULL;
  const char *output = NULL;
  double num;
  size_t quad = 32, n;
  int c, idx, known, print = 0, steady = 0, cont = 0, table = 0, rc;
  branch_options bo;
  jr_range r = { NAN, NAN, 0.5, 0.9999, 0 };
  double local[3] = { NAN, NAN, NAN };
  int have_local = 0;

  couette_gsl_quiet ();
  couette_status_clear (&status);
  jr_input_init (&in);
  branch_options_default (&bo);
  optind = 1;
  while ((c = getopt_long (argc, argv, "o:tph", longopts, &idx)) != -1)
    switch (c)
      {
      case OPT_INPUT:
        if (jr_input_set (&in, longopts[idx].name, optarg, &known, &status))
          {
            cli_error ("jr", "%s", status.msg);
            return cli_usage_error ("jr");
          }
        break;
      case OPT_QUAD:
        if (jr_input_number ("quad", optarg, &num, &status)
            || !(num >= 2 && num <= 1e6 && num == floor (num)))
          {
            cli_error ("jr", "--quad = '%s': allowed a whole number 2..1e6",
                       optarg);
            return cli_usage_error ("jr");
          }
        quad = (size_t) num;
        break;
      case OPT_STEADY:
        steady = 1;
        break;
      case OPT_LOCAL:
        {
          char tail;
          if (sscanf (optarg, "%lf,%lf,%lf%c", &local[0], &local[1], &local[2], &tail) != 3)
            {
              cli_error ("jr", "--local = '%s': allowed NU,T,SHEAR (three numbers)", optarg);
              return cli_usage_error ("jr");
            }
          have_local = 1;
        }
        break;
      case OPT_CONTINUE:
        cont = 1;
        break;
      case OPT_NO_SPECTRUM:
        bo.spectrum = 0;
        break;
      case 't':
        table = 1;
        break;
      case OPT_CONTINUE_IN:
        if (!strcmp (optarg, "e-n"))
          bo.parameter = BRANCH_EN;
        else if (!strcmp (optarg, "area-fraction"))
          bo.parameter = BRANCH_AREA;
        else if (!strcmp (optarg, "L-over-sigma"))
          bo.parameter = BRANCH_WIDTH;
        else
          {
            cli_error ("jr", "--continue-in = '%s': allowed e-n, "
                       "area-fraction, L-over-sigma", optarg);
            return cli_usage_error ("jr");
          }
        break;
      case OPT_RANGE:
        if (jr_range_set (&r, longopts[idx].name, optarg, &status))
          {
            cli_error ("jr", "%s", status.msg);
            return cli_usage_error ("jr");
          }
        break;
      case 'o':
        output = optarg;
        break;
      case 'p':
        print = 1;
        break;
      case 'h':
        jr_usage (stdout);
        return 0;
      default:
        return cli_usage_error ("jr");
      }
  if (cli_no_operands ("jr", optind, argc, argv))
    return 2;
  if (have_local && (steady || cont || output))
    {
      cli_error ("jr", "--local prints alone: without --steady, --continue, --output");
      return cli_usage_error ("jr");
    }
  if (!output && !print && !(cont && table) && !have_local)
    {
      cli_error ("jr", "nothing to do: give --output=FILE or --print%s",
                 cont ? " or --table" : "");
      return cli_usage_error ("jr");
    }
  if (steady && cont)
    {
      cli_error ("jr", "--steady and --continue: give one");
      return cli_usage_error ("jr");
    }
  if (table && !cont)
    {
      cli_error ("jr", "--table is for --continue");
      return cli_usage_error ("jr");
    }
  if (bo.parameter == BRANCH_EN)
    {
      if (!(r.en_min > 0 && r.en_min < r.en_max && r.en_max < 1))
        {
          cli_error ("jr", "--en-min = %g, --en-max = %g: allowed 0 < min "
                     "< max < 1", r.en_min, r.en_max);
          return cli_usage_error ("jr");
        }
      bo.from = r.en_max;
      bo.to = r.en_min;
      if (!isnan (r.from) || !isnan (r.to))
        {
          cli_error ("jr", "--from and --to are for --continue-in="
                     "area-fraction or L-over-sigma; e_n takes --en-min and "
                     "--en-max");
          return cli_usage_error ("jr");
        }
    }
  else if (isnan (r.from) || isnan (r.to))
    {
      cli_error ("jr", "--continue-in=%s needs --from and --to",
                 bo.parameter == BRANCH_AREA ? "area-fraction"
                                             : "L-over-sigma");
      return cli_usage_error ("jr");
    }
  else
    {
      bo.from = r.from;
      bo.to = r.to;
    }

  if ((steady && r.points && (r.points < 5 || r.points > 1025))
      || (cont && r.points && (r.points < 9 || r.points > 683)))
    {
      cli_error ("jr", "--points = %zu: allowed %s with --%s", r.points,
                 steady ? "5..1025" : "9..683", steady ? "steady"
                                                       : "continue");
      return cli_usage_error ("jr");
    }
  rc = jr_input_params (&in, &par, &scene, &status);
  if (!rc && have_local)
    {
      rc = jr_local (&par, local[0], local[1], local[2], &status);
      goto done;
    }
  if (!rc && steady)
    {
      h5_provenance prov = { argc, argv, 0, scene->text, scene->path };
      rc = jr_steady (&par, r.points ? r.points : 65, print, output, &prov,
                      &status);
      goto done;
    }
  if (!rc && cont)
    {
      h5_provenance prov = { argc, argv, 0, scene->text, scene->path };
      rc = jr_continue (&par, &bo, r.points ? r.points : 33, print, table,
                        output, &prov, &status);
      goto done;
    }
  if (!r.points)
    r.points = 201;
  if (!rc)
    w = jr_alloc (quad, &status);
  if (!rc && !w)
    rc = status.code;
  if (!rc)
    rc = jr_solve (w, &par, &sol, &status);
  if (!rc)
    {
      n = jr_scalars (&sol, scalars);
      if (print)
        cli_print_scalars (scalars, n);
      if (output)
        rc = jr_write (output, argc, argv, scene, &sol, scalars, n, w, r.points,
                       &status);
    }
done:
  if (rc)
    cli_error ("jr", "%s", status.msg);
  jr_free (w);
  scene_free (scene);
  return rc ? couette_exit_code (rc) : 0;
}
