/* edmd: the event-driven engine behind the engine table (engine.h). */
#ifndef COUETTE_EDMD_ENGINE_OPS_H
#define COUETTE_EDMD_ENGINE_OPS_H

#include "engine.h"

/* Initial conditions from the scene's [init] (init_place), drawn with RNG. */
couette_engine *edmd_engine_alloc (const couette_scene *scene, gsl_rng *rng,
                                   couette_status *status);

#endif
