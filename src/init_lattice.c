/* couette: the triangular-lattice placement (see init_lattice.h). */
#include <config.h>
#include "init_lattice.h"

#include <math.h>
#include <stdlib.h>

/* The distance between rows.  In a fully periodic box the rows tile Ly;
 * between walls they reach from wall to wall, the outer rows a diameter
 * (and 1 % of a radius, so that no disk starts in contact) from the
 * wall-disk centres at y = +-Ly/2. */
static double
wall_band (const couette_scene *s)
{
  return s->ly - 4.02 * s->radius;
}

static double
row_spacing (const couette_scene *s, size_t rows)
{
  if (s->periodic == SCENE_PERIODIC_XY)
    return s->ly / (double) rows;
  return rows > 1 ? wall_band (s) / (double) (rows - 1) : INFINITY;
}

static double
row_y (const couette_scene *s, size_t row, size_t rows)
{
  double ay = row_spacing (s, rows);
  if (s->periodic == SCENE_PERIODIC_XY)
    return -0.5 * s->ly + ((double) row + 0.5) * ay;
  return rows > 1 ? -0.5 * wall_band (s) + (double) row * ay : 0.0;
}

/* Nearest distance in a lattice of COLS columns and ROWS rows: along a
 * row, to the shifted neighbour row, and to the row after that (in a
 * fully periodic box the rows wrap, so both neighbours always exist). */
static double
nearest (const couette_scene *s, size_t cols, size_t rows)
{
  const int wraps = s->periodic == SCENE_PERIODIC_XY;
  double ax = s->lx / (double) cols, ay = row_spacing (s, rows);
  double d = ax;
  if (wraps || rows >= 2)
    d = fmin (d, hypot (0.5 * ax, ay));
  if (wraps || rows >= 3)
    d = fmin (d, 2 * ay);
  return d;
}

/* Rows for N disks in COLS columns: a fully periodic box needs an even
 * number, so that the shifted rows alternate across the boundary too. */
static size_t
rows_for (const couette_scene *s, size_t n, size_t cols)
{
  size_t rows = (n + cols - 1) / cols;
  if (s->periodic == SCENE_PERIODIC_XY && rows % 2)
    rows++;
  return rows;
}

/* The most disks any lattice keeps apart, for the error message. */
static size_t
most_disks (const couette_scene *s)
{
  const double sigma = 2 * s->radius;
  const size_t step = s->periodic == SCENE_PERIODIC_XY ? 2 : 1;
  size_t best = 0;
  for (size_t cols = 1; s->lx / (double) cols > sigma; cols++)
    for (size_t rows = step; nearest (s, cols, rows) > sigma; rows += step)
      if (cols * rows > best)
        best = cols * rows;
  return best;
}

int
init_lattice_place (const couette_scene *s, gsl_rng *rng, double *x,
                    double *y, couette_status *status)
{
  const double sigma = 2 * s->radius;
  size_t n = s->n, cols = 0, rows = 0;
  double best = 0;

  for (size_t c = 1; c <= n && s->lx / (double) c > sigma; c++)
    {
      size_t r = rows_for (s, n, c);
      double d = nearest (s, c, r);
      if (d > best)
        best = d, cols = c, rows = r;
    }
  if (!(best > sigma))
    return couette_fail (status, COUETTE_EINVAL,
                         "init.placement = lattice: %zu disks (area fraction "
                         "%.4g) do not fit a triangular lattice in this box "
                         "(nearest distance %.4g at best, diameter %g); "
                         "allowed: particles.N <= %zu", n, s->area_fraction,
                         best, sigma, most_disks (s));

  size_t sites = cols * rows;
  size_t *site = malloc (sites * sizeof *site);
  if (!site)
    return couette_fail (status, COUETTE_ENOMEM, "init: out of memory");
  for (size_t k = 0; k < sites; k++)
    site[k] = k;
  /* the occupied sites: the first N of a partial Fisher-Yates shuffle */
  for (size_t i = 0; i < n && n < sites; i++)
    {
      size_t j = i + gsl_rng_uniform_int (rng, sites - i), t = site[i];
      site[i] = site[j];
      site[j] = t;
    }
  const double ax = s->lx / (double) cols;
  for (size_t i = 0; i < n; i++)
    {
      size_t col = site[i] % cols, row = site[i] / cols;
      x[i] = ((double) col + (row % 2 ? 0.75 : 0.25)) * ax;
      y[i] = row_y (s, row, rows);
    }
  free (site);
  return 0;
}
