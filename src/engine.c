/* couette: the engine a scene asks for (see engine.h). */
#include <config.h>
#include <stdlib.h>
#include "engine.h"
#include "dem/dem.h"
#include "edmd/engine_ops.h"

couette_engine *
engine_alloc (const couette_scene *scene, gsl_rng *rng, couette_status *status)
{
  switch (scene->engine)
    {
    case SCENE_ENGINE_EDMD:
      return edmd_engine_alloc (scene, rng, status);
    case SCENE_ENGINE_DEM:
      return dem_engine_alloc (scene, rng, status);
    }
  couette_fail (status, COUETTE_EINTERNAL, "run.engine = %d: unknown", (int) scene->engine);
  return NULL;
}

void
engine_free (couette_engine *engine)
{
  if (!engine)
    return;
  engine->ops->free (engine->impl);
  free (engine);
}
