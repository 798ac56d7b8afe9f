/* couette: the measuring loop (see measure.h). */
#include <config.h>
#include <math.h>
#include "measure.h"

static int
advance_sampling (const couette_scene *scene, couette_engine *engine,
                  couette_observers *obs, double stop, double end,
                  couette_status *status)
{
  const double tol = 1e-9 * scene->sample_every, last = end + tol;
  /* past STOP only for a sample due by the end */
  const double horizon = stop >= end ? last : stop;
  for (;;)
    {
      double t = engine_time (engine), next;
      int rc;
      while ((next = observe_next_time (obs)) <= fmin (t + tol, last))
        {
          couette_frame frame;
          engine_frame (engine, &frame);
          if ((rc = observe_sample (obs, &frame, engine_tally (engine), status)))
            return rc;
        }
      if (t >= stop && !(next <= horizon))
        return 0;
      if ((rc = engine_step (engine, t < stop ? fmin (stop, next) : next, status)))
        return rc;
    }
}

/* The engine shows its collisions to the observers only while they
 * measure, and never to observers that may be gone. */
int
measure_until (const couette_scene *scene, couette_engine *engine,
               couette_observers *obs, double stop, double end,
               couette_status *status)
{
  engine_set_transfer (engine, observe_transfer (obs));
  int rc = advance_sampling (scene, engine, obs, stop, end, status);
  engine_set_transfer (engine, (couette_transfer_hook) { NULL, NULL });
  return rc;
}
