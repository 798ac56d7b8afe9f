/* couette: the engine a scene asks for (see engine.h). */
#include <config.h>
#include <stdlib.h>
#include "engine.h"
#include "edmd/engine_ops.h"
#if __has_include ("dem/dem.h")
#include "dem/dem.h"
#define HAVE_DEM_ENGINE 1
#endif

couette_engine *
engine_alloc (const couette_scene *scene, gsl_rng *rng, couette_status *status)
{
  switch (scene->engine)
    {
    case SCENE_ENGINE_EDMD:
      return edmd_engine_alloc (scene, rng, status);
    case SCENE_ENGINE_DEM:
#ifdef HAVE_DEM_ENGINE
      return dem_engine_alloc (scene, rng, status);
#else
      couette_fail (status, COUETTE_EINVAL, "run.engine = dem: not built");
      return NULL;
#endif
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
