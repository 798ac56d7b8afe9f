/* couette diffusion: fit the MSD and VACF of a run (/transport) and
 * report the diffusion coefficient both ways (Sec. IV of the paper). */
#include <config.h>
#include "cli/commands.h"
#include "io/read.h"
#include "io/state.h"
#include "status.h"
#include "diffusion/diffusion.h"

#include <errno.h>
#include <getopt.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

static void
diffusion_usage (FILE *out)
{
  fprintf (out,
           "Usage: couette diffusion [OPTION]... RUN.h5\n"
           "Fit the mean square displacement and the velocity autocorrelation\n"
           "that `couette simulate` measured (/transport; observe.msd and\n"
           "observe.vacf) and print the diffusion coefficient both ways:\n"
           "  r^2(t) = 2 D t^b         D_msd, b (refitted with b = 1 when\n"
           "                           |b - 1| <= 0.02: then diffusive = 1)\n"
           "  c(t)   = A exp(-t/tau)   A, tau and D_vacf = A tau\n"
           "and, from the MSD window, D_slope: half the slope of a straight\n"
           "line a + 2 D t (a diffusive MSD offset by the ballistic start,\n"
           "2 D (t - t_c), makes b > 1 unless the window is far beyond t_c)\n"
           "as `name = value` lines, each with its standard error (*_err).\n"
           "Points are weighted by the errors between ensemble members\n"
           "(msd_x_err, vacf_x_err) where the run has them (*_weighted = 1);\n"
           "otherwise equally, with errors scaled by chi^2/dof.  The MSD and\n"
           "VACF points are correlated, so fit errors understate the\n"
           "uncertainty; the spread over independent runs is the honest one.\n"
           "The results are stored as attributes of a group /fits, with the\n"
           "fitted curves msd_model and vacf_model over /transport/t.\n"
           "\n"
           "  -f, --fit-from=T    start of the MSD fit window (default: half\n"
           "                      the longest lag)\n"
           "  -t, --fit-to=T      end of the MSD fit window (default: the\n"
           "                      longest lag)\n"
           "      --vacf-from=T   start of the VACF fit window (default: 0)\n"
           "      --vacf-to=T     end of the VACF fit window (default: the\n"
           "                      longest lag)\n"
           "  -d, --direction=D   x (along the flow: r_x^2, c_x; default) or y\n"
           "  -p, --print         only print; write no file\n"
           "  -o, --output=FILE   write /fits into a new file FILE instead of\n"
           "                      into RUN.h5 (RUN.h5 is then left untouched)\n"
           "  -h, --help          display this help and exit\n"
           "\n"
           "Without -o, RUN.h5 is rewritten as a copy with /fits added (a\n"
           "previous /fits replaced) and renamed over the original only when\n"
           "complete, so an interrupted command leaves the old file.\n");
}

static int
parse_time (const char *arg, const char *option, double *value)
{
  char *end;
  errno = 0;
  *value = strtod (arg, &end);
  if (errno || end == arg || *end || !isfinite (*value))
    {
      cli_error ("diffusion", "%s '%s': not a number", option, arg);
      return 0;
    }
  return 1;
}

typedef struct
{
  double *t, *msd, *msd_err, *vacf, *vacf_err;
  size_t n;
} transport_data;

static void
data_free (transport_data *d)
{
  free (d->t);
  free (d->msd);
  free (d->msd_err);
  free (d->vacf);
  free (d->vacf_err);
}

/* Dataset PATH of FILE into *DATA if it exists, checked to have N values. */
static int
read_optional (h5file *file, const char *path, size_t n, double **data,
               couette_status *status)
{
  size_t rows, cols;
  int rc;
  if (!h5file_has (file, path))
    return 0;
  if ((rc = h5file_read (file, path, data, &rows, &cols, status)))
    return rc;
  if (rows * cols != n)
    return couette_fail (status, COUETTE_EFORMAT, "%s has %zu values, /transport/t has %zu",
                         path, rows * cols, n);
  return 0;
}

/* /transport/t and, where measured, msd_D, vacf_D and their errors. */
static int
read_transport (h5file *file, const char *path, char direction, transport_data *d,
                couette_status *status)
{
  char name[4][64];
  size_t cols;
  int rc;

  memset (d, 0, sizeof *d);
  snprintf (name[0], sizeof name[0], "/transport/msd_%c", direction);
  snprintf (name[1], sizeof name[1], "/transport/msd_%c_err", direction);
  snprintf (name[2], sizeof name[2], "/transport/vacf_%c", direction);
  snprintf (name[3], sizeof name[3], "/transport/vacf_%c_err", direction);
  if (!h5file_has (file, "/transport/t") || (!h5file_has (file, name[0]) && !h5file_has (file, name[2])))
    return couette_fail (status, COUETTE_EINVAL,
                         "%s: no %s or %s: run the scene with observe.msd = yes "
                         "and/or observe.vacf = yes", path, name[0], name[2]);
  if ((rc = h5file_read (file, "/transport/t", &d->t, &d->n, &cols, status)))
    return rc;
  double **into[4] = { &d->msd, &d->msd_err, &d->vacf, &d->vacf_err };
  for (int k = 0; k < 4; k++)
    if ((rc = read_optional (file, name[k], d->n, into[k], status)))
      return couette_context (status, "%s: ", path);
  return 0;
}

typedef struct
{
  const char *name;
  double value;
} named_value;

/* The results as (name, value) pairs; returns their number. */
static size_t
collect (const diffusion_estimate *e, named_value *v)
{
  size_t k = 0;
  if (e->have_msd)
    {
      v[k++] = (named_value) { "D_msd", e->msd.D };
      v[k++] = (named_value) { "D_msd_err", e->msd.D_err };
      v[k++] = (named_value) { "b", e->msd.b };
      v[k++] = (named_value) { "b_err", e->msd.b_err };
      v[k++] = (named_value) { "diffusive", e->msd.diffusive };
      v[k++] = (named_value) { "D_slope", e->D_slope };
      v[k++] = (named_value) { "D_slope_err", e->D_slope_err };
      v[k++] = (named_value) { "msd_weighted", e->msd_weighted };
      v[k++] = (named_value) { "msd_fit_from", e->msd_window.from };
      v[k++] = (named_value) { "msd_fit_to", e->msd_window.to };
      v[k++] = (named_value) { "msd_fit_points", (double) e->msd_points };
    }
  if (e->have_vacf)
    {
      v[k++] = (named_value) { "A", e->vacf.A };
      v[k++] = (named_value) { "A_err", e->vacf.A_err };
      v[k++] = (named_value) { "tau", e->vacf.tau };
      v[k++] = (named_value) { "tau_err", e->vacf.tau_err };
      v[k++] = (named_value) { "D_vacf", e->vacf.D };
      v[k++] = (named_value) { "D_vacf_err", e->vacf.D_err };
      v[k++] = (named_value) { "vacf_weighted", e->vacf_weighted };
      v[k++] = (named_value) { "vacf_fit_from", e->vacf_window.from };
      v[k++] = (named_value) { "vacf_fit_to", e->vacf_window.to };
      v[k++] = (named_value) { "vacf_fit_points", (double) e->vacf_points };
    }
  return k;
}

/* /fits in OUT. */
static int
write_fits (h5out *out, const diffusion_estimate *e, const transport_data *d,
            char direction, couette_status *status)
{
  named_value v[32];
  size_t k = collect (e, v);
  char dir[2] = { direction, '\0' };
  double *model = malloc ((d->n ? d->n : 1) * sizeof *model);
  int rc = 0;

  if (!model)
    return couette_fail (status, COUETTE_ENOMEM, "out of memory");
  couette_store *g = h5_results_create (out, "/fits", status);
  if (!g)
    {
      free (model);
      return status->code;
    }
  for (size_t i = 0; i < k && !rc; i++)
    rc = store_scalar (g, v[i].name, v[i].value, status);
  if (!rc)
    {
      couette_field f = { "direction", FIELD_TEXT, dir, 0, 0 };
      rc = g->put (g->ctx, &f, 1, status);
    }
  if (!rc && e->have_msd)
    {
      double b = e->msd.diffusive ? 1.0 : e->msd.b;
      for (size_t i = 0; i < d->n; i++)
        model[i] = 2.0 * e->msd.D * pow (d->t[i], b);
      rc = store_vector (g, "msd_model", model, d->n, status);
    }
  if (!rc && e->have_vacf)
    {
      for (size_t i = 0; i < d->n; i++)
        model[i] = e->vacf.A * exp (-d->t[i] / e->vacf.tau);
      rc = store_vector (g, "vacf_model", model, d->n, status);
    }
  if (!rc)
    rc = store_vector (g, "t", d->t, d->n, status);
  h5_store_close (g);
  free (model);
  return rc;
}

/* Add /fits to PATH (a previous one replaced): write a copy beside it,
 * then rename it over PATH. */
static int
rewrite_with_fits (const char *path, const diffusion_estimate *e,
                   const transport_data *d, char direction, couette_status *status)
{
  h5out *out = h5out_amend (path, status);
  if (!out)
    return status->code;
  int rc = h5out_remove (out, "/fits", status)
           || write_fits (out, e, d, direction, status);
  if (rc)
    {
      h5out_abort (out);
      return status->code;
    }
  return h5out_commit (out, status);
}

/* A new file OUTPUT with provenance and /fits. */
static int
write_new_file (const char *output, int argc, char **argv, const diffusion_estimate *e,
                const transport_data *d, char direction, couette_status *status)
{
  h5_provenance prov = { argc, argv, 0, NULL, NULL };
  h5out *out = h5out_create (output, &prov, status);
  if (!out)
    return status->code;
  int rc = write_fits (out, e, d, direction, status);
  if (rc)
    {
      h5out_abort (out);
      return rc;
    }
  return h5out_commit (out, status);
}

enum { OPT_VACF_FROM = 256, OPT_VACF_TO };

int
cmd_diffusion (int argc, char **argv)
{
  static const struct option longopts[] = {
    { "fit-from", required_argument, NULL, 'f' },
    { "fit-to", required_argument, NULL, 't' },
    { "vacf-from", required_argument, NULL, OPT_VACF_FROM },
    { "vacf-to", required_argument, NULL, OPT_VACF_TO },
    { "direction", required_argument, NULL, 'd' },
    { "print", no_argument, NULL, 'p' },
    { "output", required_argument, NULL, 'o' },
    { "help", no_argument, NULL, 'h' },
    { NULL, 0, NULL, 0 }
  };
  diffusion_window mw = { NAN, NAN }, vw = { NAN, NAN };
  const char *output = NULL;
  char direction = 'x';
  int print_only = 0, c;

  optind = 1;
  while ((c = getopt_long (argc, argv, "f:t:d:po:h", longopts, NULL)) != -1)
    switch (c)
      {
      case 'f':
        if (!parse_time (optarg, "--fit-from", &mw.from))
          return cli_usage_error ("diffusion");
        break;
      case 't':
        if (!parse_time (optarg, "--fit-to", &mw.to))
          return cli_usage_error ("diffusion");
        break;
      case OPT_VACF_FROM:
        if (!parse_time (optarg, "--vacf-from", &vw.from))
          return cli_usage_error ("diffusion");
        break;
      case OPT_VACF_TO:
        if (!parse_time (optarg, "--vacf-to", &vw.to))
          return cli_usage_error ("diffusion");
        break;
      case 'd':
        if (strcmp (optarg, "x") && strcmp (optarg, "y"))
          {
            cli_error ("diffusion", "--direction '%s': allowed x or y", optarg);
            return cli_usage_error ("diffusion");
          }
        direction = optarg[0];
        break;
      case 'p':
        print_only = 1;
        break;
      case 'o':
        output = optarg;
        break;
      case 'h':
        diffusion_usage (stdout);
        return 0;
      default:
        return cli_usage_error ("diffusion");
      }
  if (argc - optind != 1)
    {
      cli_error ("diffusion", "expected one RUN.h5");
      return cli_usage_error ("diffusion");
    }
  if (print_only && output)
    {
      cli_error ("diffusion", "--print writes nothing; it cannot go with --output");
      return cli_usage_error ("diffusion");
    }

  const char *path = argv[optind];
  couette_status status;
  couette_status_clear (&status);
  h5_quiet ();
  couette_gsl_quiet ();
  h5file *file = h5file_open (path, &status);
  if (!file)
    {
      cli_error ("diffusion", "%s", status.msg);
      return couette_exit_code (status.code);
    }
  transport_data d;
  int rc = read_transport (file, path, direction, &d, &status);
  h5file_close (file);
  diffusion_estimate e;
  if (!rc)
    rc = diffusion_fit (d.t, d.n, d.msd, d.msd_err, d.vacf, d.vacf_err, mw, vw, &e,
                        &status);
  if (!rc)
    {
      named_value v[32];
      size_t k = collect (&e, v);
      for (size_t i = 0; i < k; i++)
        printf ("%s = %.17g\n", v[i].name, v[i].value);
      if (fflush (stdout) != 0)
        rc = couette_fail (&status, COUETTE_EIO, "cannot write to standard output");
    }
  if (!rc && !print_only)
    rc = output ? write_new_file (output, argc, argv, &e, &d, direction, &status)
                : rewrite_with_fits (path, &e, &d, direction, &status);
  data_free (&d);
  if (rc)
    {
      cli_error ("diffusion", "%s", status.msg);
      return couette_exit_code (status.code);
    }
  return 0;
}
