/* couette: the engine types and the generic engine (see engine.h). */
#include <config.h>
#include <stdlib.h>
#include <string.h>
#include "engine.h"

/* In the order of scene_engine. */
const couette_engine_type *const couette_engine_types[] = {
  &couette_engine_edmd, &couette_engine_dem, NULL
};

const char *
engine_name (scene_engine e)
{
  return couette_engine_types[e]->name;
}

int
engine_find (const char *name, scene_engine *e)
{
  for (int k = 0; couette_engine_types[k]; k++)
    if (!strcmp (couette_engine_types[k]->name, name))
      {
        *e = (scene_engine) k;
        return 1;
      }
  return 0;
}

couette_engine *
engine_alloc_at (const couette_scene *scene, const couette_initial *initial,
                 couette_status *status)
{
  couette_engine *engine = couette_calloc (1, sizeof *engine, "engine", status);
  if (!engine)
    return NULL;
  engine->type = couette_engine_types[scene->engine];
  engine->state = engine->type->alloc (scene, initial, status);
  if (!engine->state)
    {
      free (engine);
      return NULL;
    }
  return engine;
}

couette_engine *
engine_alloc (const couette_scene *scene, gsl_rng *rng, couette_status *status)
{
  couette_initial *initial = init_alloc (scene, rng, status);
  couette_engine *engine = initial ? engine_alloc_at (scene, initial, status) : NULL;
  init_free (initial);
  return engine;
}

void
engine_free (couette_engine *engine)
{
  if (!engine)
    return;
  engine->type->free (engine->state);
  free (engine);
}

int
engine_step (couette_engine *engine, double t_end, couette_status *status)
{
  return engine->type->step (engine->state, t_end, status);
}

void
engine_frame (couette_engine *engine, couette_frame *frame)
{
  engine->type->frame (engine->state, frame);
}

couette_tally *
engine_tally (couette_engine *engine)
{
  return engine->type->tally (engine->state);
}

void
engine_tally_reset (couette_engine *engine)
{
  tally_reset (engine_tally (engine));
}

void
engine_set_transfer (couette_engine *engine, couette_transfer_hook hook)
{
  *engine->type->transfer (engine->state) = hook;
}

double
engine_time (const couette_engine *engine)
{
  return engine->type->time (engine->state);
}

double
engine_safe_time (const couette_engine *engine)
{
  return engine->type->safe (engine->state);
}

int
engine_save (couette_engine *engine, const couette_store *store,
             couette_status *status)
{
  return engine->type->save (engine->state, store, status);
}

int
engine_load (couette_engine *engine, const couette_store *store,
             couette_status *status)
{
  return engine->type->load (engine->state, store, status);
}
