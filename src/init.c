/* couette: initial conditions shared by both engines (see init.h). */
#include <config.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>
#include "init.h"
#include "init_lattice.h"
#include "io/state.h"

/* Random sequential placement gives up after this many tries per disk
 * (plus a floor): enough to reach area fractions of about 0.5, where
 * random sequential adsorption of disks slows towards its jamming limit
 * (0.547). */
#define TRIES_PER_DISK 4000
#define TRIES_FLOOR 1000000

/* A coarse grid (cells at least sigma wide) for overlap tests. */
typedef struct
{
  int ncx, ncy;
  double w, h, y0;
  int32_t *head, *next;
} grid;

static int
grid_init (grid *g, const couette_scene *s, size_t n)
{
  double sigma = 2 * s->radius;
  g->ncx = (int) floor (s->lx / sigma);
  g->ncy = (int) floor (s->ly / sigma);
  if (g->ncx < 1)
    g->ncx = 1;
  if (g->ncy < 1)
    g->ncy = 1;
  g->w = s->lx / g->ncx;
  g->h = s->ly / g->ncy;
  g->y0 = -0.5 * s->ly;
  g->head = malloc ((size_t) g->ncx * g->ncy * sizeof (int32_t));
  g->next = malloc ((n ? n : 1) * sizeof (int32_t));
  if (!g->head || !g->next)
    return -1;
  for (int k = 0; k < g->ncx * g->ncy; k++)
    g->head[k] = -1;
  return 0;
}

static int
grid_cell (const grid *g, double x, double y, int *cx, int *cy)
{
  *cx = (int) floor (x / g->w);
  *cy = (int) floor ((y - g->y0) / g->h);
  if (*cx >= g->ncx)
    *cx = g->ncx - 1;
  if (*cy >= g->ncy)
    *cy = g->ncy - 1;
  if (*cy < 0)
    *cy = 0;
  return *cy * g->ncx + *cx;
}

/* Does a disk at (X, Y) overlap any disk already in the grid? */
static int
grid_overlaps (const grid *g, const couette_scene *s, const double *px,
               const double *py, double x, double y)
{
  double sigma2 = 4 * s->radius * s->radius;
  int periodic_y = s->periodic == SCENE_PERIODIC_XY;
  int cx, cy;
  grid_cell (g, x, y, &cx, &cy);
  for (int dy = -1; dy <= 1; dy++)
    for (int dx = -1; dx <= 1; dx++)
      {
        int ax = (cx + dx + g->ncx) % g->ncx, ay = cy + dy;
        if (ay < 0 || ay >= g->ncy)
          {
            if (!periodic_y)
              continue;
            ay = (ay + g->ncy) % g->ncy;
          }
        for (int32_t j = g->head[ay * g->ncx + ax]; j >= 0; j = g->next[j])
          {
            double ddx = px[j] - x, ddy = py[j] - y;
            ddx -= s->lx * nearbyint (ddx / s->lx);
            if (periodic_y)
              ddy -= s->ly * nearbyint (ddy / s->ly);
            if (ddx * ddx + ddy * ddy < sigma2)
              return 1;
          }
      }
  return 0;
}

/* Does a disk at (X, Y) overlap a wall disk (at their starting places
 * x = k d) or cross the backstop? */
static int
wall_overlaps (const couette_scene *s, double x, double y)
{
  if (s->periodic == SCENE_PERIODIC_XY)
    return 0;
  double sigma = 2 * s->radius, d = s->lx / (double) scene_wall_disks (s);
  double half = 0.5 * s->ly;
  if (fabs (y) > half - s->radius && s->has_backstop)
    return 1;
  double wy = y > 0 ? half : -half;
  double k = nearbyint (x / d);
  for (int m = -2; m <= 2; m++)
    {
      double dx = (k + m) * d - x, dy = wy - y;
      if (dx * dx + dy * dy < sigma * sigma)
        return 1;
    }
  return 0;
}

static int
place_random (const couette_scene *s, gsl_rng *rng, double *x, double *y,
              couette_status *status)
{
  grid g;
  int rc = 0;
  memset (&g, 0, sizeof g);
  if (grid_init (&g, s, s->n))
    {
      rc = couette_fail (status, COUETTE_ENOMEM, "init: out of memory");
      goto done;
    }
  int walls = s->periodic == SCENE_PERIODIC_X;
  double ylo = walls ? -0.5 * s->ly + s->radius : -0.5 * s->ly;
  double yhi = walls ? 0.5 * s->ly - s->radius : 0.5 * s->ly;
  double budget = (double) TRIES_PER_DISK * s->n + TRIES_FLOOR;
  double tries = 0;
  for (size_t i = 0; i < s->n; i++)
    {
      double px, py;
      do
        {
          if (++tries > budget)
            {
              rc = couette_fail (status, COUETTE_EINVAL,
                                 "init.placement = random: placed only %zu of %zu "
                                 "disks after %.0f tries (area fraction %.3g is "
                                 "too dense for random placement; try "
                                 "placement = lattice or a restart)",
                                 i, s->n, tries - 1, s->area_fraction);
              goto done;
            }
          px = s->lx * gsl_rng_uniform (rng);
          py = ylo + (yhi - ylo) * gsl_rng_uniform (rng);
          if (py >= 0.5 * s->ly)
            py -= s->ly;
        }
      while (wall_overlaps (s, px, py) || grid_overlaps (&g, s, x, y, px, py));
      x[i] = px;
      y[i] = py;
      int cx, cy, cell = grid_cell (&g, px, py, &cx, &cy);
      g.next[i] = g.head[cell];
      g.head[cell] = (int32_t) i;
    }
done:
  free (g.head);
  free (g.next);
  return rc;
}

/* Uniform velocities in a square, then shifted and scaled so that the
 * sample has exactly the asked mean (U_MEAN + v_d, 0) and temperature. */
static void
draw_velocities (const couette_scene *s, gsl_rng *rng, double u_mean,
                 double *vx, double *vy)
{
  size_t n = s->n;
  double a = sqrt (3 * s->temperature);
  double mx = 0, my = 0;
  for (size_t i = 0; i < n; i++)
    {
      vx[i] = a * (2 * gsl_rng_uniform (rng) - 1);
      vy[i] = a * (2 * gsl_rng_uniform (rng) - 1);
      mx += vx[i];
      my += vy[i];
    }
  mx /= n;
  my /= n;
  double var = 0;
  for (size_t i = 0; i < n; i++)
    {
      vx[i] -= mx;
      vy[i] -= my;
      var += vx[i] * vx[i] + vy[i] * vy[i];
    }
  var /= 2.0 * n;
  double scale = (n > 1 && var > 0) ? sqrt (s->temperature / var) : 0;
  for (size_t i = 0; i < n; i++)
    {
      vx[i] = vx[i] * scale + u_mean + s->v_d;
      vy[i] *= scale;
    }
}

/* The paper's stripe: a square lattice in |y| < stripe_width / 2 moving
 * with the mean wall speed; the lowest disk is shot at the lower wall and
 * the highest at the upper wall.  The start is Galilei-symmetric: the
 * point reflection (x, y, v) -> (-x, -y, -v), which swaps the walls, maps
 * it onto itself, so that only rounding can choose a wall.  Site k of
 * the lattice (row-major) reflects onto site S - 1 - k, so the disks fill
 * the first and last N/2 sites (and the centre site for odd N), and disk
 * i reflects onto disk N - 1 - i. */
static int
place_stripe (const couette_scene *s, double u_mean, double *x, double *y,
              double *vx, double *vy, couette_status *status)
{
  size_t n = s->n;
  double width = s->stripe_width, sigma = 2 * s->radius;
  /* the lattice whose smaller spacing is largest */
  size_t cols = 1, rows = n;
  double ax = s->lx, ay = width / n;
  for (size_t c = 2; c <= n; c++)
    {
      size_t r = (n + c - 1) / c;
      if (fmin (s->lx / c, width / r) > fmin (ax, ay))
        {
          cols = c;
          rows = r;
          ax = s->lx / c;
          ay = width / r;
        }
    }
  if (ax <= sigma || ay <= sigma || width >= s->ly - 2 * sigma)
    return couette_fail (status, COUETTE_EINVAL,
                         "init.stripe_width = %g: %zu disks need a lattice of "
                         "%zu x %zu with spacing %g x %g, which must exceed "
                         "the diameter %g and fit between the walls",
                         width, n, cols, rows, ax, ay, sigma);
  size_t sites = cols * rows;
  if (n % 2 == 1 && sites % 2 == 0)
    return couette_fail (status, COUETTE_EINVAL,
                         "init.stripe_width = %g: %zu disks on a lattice of "
                         "%zu x %zu sites have no filling symmetric under the "
                         "point reflection (an odd N needs an odd number of "
                         "sites); allowed: an even particles.N, or a width "
                         "with an odd number of rows and columns",
                         width, n, cols, rows);
  for (size_t i = 0; i < n; i++)
    {
      size_t k = i < n / 2 ? i : i >= n - n / 2 ? sites - n + i : sites / 2;
      x[i] = (k % cols + 0.5) * ax;
      y[i] = -0.5 * width + (k / cols + 0.5) * ay;
      vx[i] = u_mean;
      vy[i] = 0;
    }
  double u_half = 0.5 * (scene_wall_speed (s, 1) - scene_wall_speed (s, 0));
  double shot = u_half != 0 ? fabs (u_half) : sqrt (s->temperature);
  if (n >= 2)
    {
      vx[0] = u_mean - u_half;
      vy[0] = -shot;
      vx[n - 1] = u_mean + u_half;
      vy[n - 1] = shot;
    }
  return 0;
}

static int
place_restart (const couette_scene *s, double *x, double *y, double *vx,
               double *vy, double *omega, couette_status *status)
{
  if (!s->restart_file)
    return couette_fail (status, COUETTE_EINVAL,
                         "init.placement = restart needs init.restart_file");
  couette_store *store = h5_store_open (s->restart_file, "/state", status);
  if (!store)
    return couette_context (status, "init.restart_file: ");
  const couette_field f[] = {
    { "x", FIELD_DOUBLE, x, s->n, 0 },
    { "y", FIELD_DOUBLE, y, s->n, 0 },
    { "vx", FIELD_DOUBLE, vx, s->n, 0 },
    { "vy", FIELD_DOUBLE, vy, s->n, 0 },
    { "omega", FIELD_DOUBLE, omega, s->n, 0 },
  };
  /* spins only where the scene has them and the file gives them (a
   * smooth run saves none) */
  int spins = omega && store->count (store->ctx, "omega", NULL) >= 0;
  int rc = store->get (store->ctx, f, spins ? 5 : 4, status);
  if (!rc && omega && !spins)
    memset (omega, 0, s->n * sizeof (double));
  h5_store_close (store);
  if (rc)
    return couette_context (status, "init.restart_file %s: ", s->restart_file);
  return 0;
}

int
init_place (const couette_scene *scene, gsl_rng *rng, double *x, double *y,
            double *vx, double *vy, double *omega, couette_status *status)
{
  double u_mean = 0;
  if (scene->periodic == SCENE_PERIODIC_X)
    u_mean = 0.5 * (scene_wall_speed (scene, 0) + scene_wall_speed (scene, 1));
  if (omega)
    memset (omega, 0, scene->n * sizeof (double));
  switch (scene->placement)
    {
    case SCENE_PLACE_STRIPE:
      return place_stripe (scene, u_mean, x, y, vx, vy, status);
    case SCENE_PLACE_RESTART:
      if (place_restart (scene, x, y, vx, vy, omega, status))
        return status->code;
      /* a uniform shift of v_x by v_d: an antisymmetric perturbation of
       * a restarted state (reproduce/instability) */
      for (size_t i = 0; i < scene->n; i++)
        vx[i] += scene->v_d;
      return 0;
    case SCENE_PLACE_LATTICE:
      if (init_lattice_place (scene, rng, x, y, status))
        return status->code;
      draw_velocities (scene, rng, u_mean, vx, vy);
      return 0;
    default:
      if (place_random (scene, rng, x, y, status))
        return status->code;
      draw_velocities (scene, rng, u_mean, vx, vy);
      return 0;
    }
}

couette_initial *
init_alloc (const couette_scene *scene, gsl_rng *rng, couette_status *status)
{
  size_t n = scene->n, m = n ? n : 1;
  int smooth = scene->model == SCENE_MODEL_SMOOTH;
  couette_initial *initial = malloc (sizeof *initial);
  double *buf = malloc (5 * m * sizeof (double));
  if (!initial || !buf)
    {
      free (initial);
      free (buf);
      couette_fail (status, COUETTE_ENOMEM, "init: out of memory for %zu disks", n);
      return NULL;
    }
  double *omega = smooth ? NULL : buf + 4 * m;
  if (init_place (scene, rng, buf, buf + m, buf + 2 * m, buf + 3 * m, omega, status))
    {
      free (initial);
      free (buf);
      return NULL;
    }
  *initial = (couette_initial) { n, buf, buf + m, buf + 2 * m, buf + 3 * m, omega, 0.0 };
  return initial;
}

void
init_free (couette_initial *initial)
{
  if (!initial)
    return;
  free ((double *) initial->x);
  free (initial);
}
