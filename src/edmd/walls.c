/* edmd: bumpy-wall geometry and wall-disk predictions. */
#include <math.h>
#include "edmd/walls.h"
#include "edmd/predict.h"

/* Wall-frame coordinate of X at time T, in [0, Lx). */
static double
wall_frame_x (const edmd_walls *walls, int w, double t, double x)
{
  double xi = x - walls->phase[w] - walls->u[w] * t;
  return xi - walls->lx * floor (xi / walls->lx);
}

double
edmd_walls_predict (const edmd_walls *walls, int w, double t,
                    double x, double y, double vx, double vy,
                    double h, double sigma2, int *k)
{
  double sigma = sqrt (sigma2);
  double xi = wall_frame_x (walls, w, t, x);
  double rel = vx - walls->u[w];
  double end = xi + rel * h;
  double lo = (rel > 0 ? xi : end) - sigma;
  double hi = (rel > 0 ? end : xi) + sigma;
  double d = walls->spacing;
  long k_lo = (long) ceil (lo / d), k_hi = (long) floor (hi / d);
  double dy = walls->y[w] - y;
  double best = INFINITY;
  *k = -1;
  for (long kk = k_lo; kk <= k_hi; kk++)
    {
      double tk = edmd_predict_pair (kk * d - xi, dy, -rel, -vy, sigma2);
      if (tk < best)
        {
          best = tk;
          long m = kk % (long) walls->disks;
          *k = (int) (m < 0 ? m + (long) walls->disks : m);
        }
    }
  return best <= h ? best : INFINITY;
}

void
edmd_walls_disk (const edmd_walls *walls, int w, int k, double t,
                 double x, double *xk, double *yk)
{
  double xw = walls->phase[w] + k * walls->spacing + walls->u[w] * t;
  /* nearest image of the wall disk to x */
  xw -= walls->lx * floor ((xw - x) / walls->lx + 0.5);
  *xk = xw;
  *yk = walls->y[w];
}

void
edmd_walls_rebase (edmd_walls *walls, double t)
{
  for (int w = 0; w < 2; w++)
    {
      double p = walls->phase[w] + walls->u[w] * t;
      walls->phase[w] = p - walls->lx * floor (p / walls->lx);
    }
}
