/* couette: the engine types, in the style of GSL's solver types.
 *
 * One row of couette_engine_types[] per engine (the event-driven hard-disk
 * engine, the soft-sphere engine); everything above an engine -- the
 * measuring loop, checkpoints, ensembles, output -- goes through a row, so
 * a new engine is one file and one row.  engine_alloc places the initial
 * condition the scene asks for once, for every engine, and hands it to the
 * row's alloc.  */
#ifndef COUETTE_ENGINE_H
#define COUETTE_ENGINE_H

#include <gsl/gsl_rng.h>
#include "scene.h"
#include "status.h"
#include "frame.h"
#include "tally.h"
#include "transfer.h"
#include "init.h"
#include "field.h"

typedef struct
{
  const char *name;         /* the scene's run.engine word */
  void *(*alloc) (const couette_scene *scene, const couette_initial *initial,
                  couette_status *status);
  /* Advance to simulated time T_END; a time-step engine may pass it by
   * less than one step.  0, or COUETTE_ECOLLAPSE (with the place and time
   * in the status) when inelastic collapse stops the run, or another
   * code. */
  int (*step) (void *state, double t_end, couette_status *status);
  /* Bring every disk to the current time and describe it. */
  void (*frame) (void *state, couette_frame *frame);
  /* Running totals since the start or the last engine_tally_reset. */
  couette_tally *(*tally) (void *state);
  double (*time) (const void *state);
  /* The full state, as fields (field.h), into STORE (a checkpoint, the
   * final /state group); load continues from it bit for bit. */
  int (*save) (void *state, const couette_store *store, couette_status *status);
  int (*load) (void *state, const couette_store *store, couette_status *status);
  /* The first instant at or after the engine's time at which save and
   * load change nothing: a run saved there and resumed goes on exactly as
   * one that was never saved (a checkpoint on a signal waits for it). */
  double (*safe) (const void *state);
  void (*free) (void *state);
  /* The engine's hook for the momentum its collisions move (transfer.h) */
  couette_transfer_hook *(*transfer) (void *state);
} couette_engine_type;

extern const couette_engine_type couette_engine_edmd, couette_engine_dem;
/* Indexed by scene_engine, NULL-terminated. */
extern const couette_engine_type *const couette_engine_types[];

typedef struct
{
  const couette_engine_type *type;
  void *state;
} couette_engine;

/* The engine the scene asks for ([run] engine), with initial conditions
 * from the scene ([init]) drawn with RNG.  NULL on failure. */
couette_engine *engine_alloc (const couette_scene *scene, gsl_rng *rng,
                              couette_status *status);
/* The same from given initial conditions. */
couette_engine *engine_alloc_at (const couette_scene *scene,
                                 const couette_initial *initial,
                                 couette_status *status);
void engine_free (couette_engine *engine);

int engine_step (couette_engine *engine, double t_end, couette_status *status);
void engine_frame (couette_engine *engine, couette_frame *frame);
couette_tally *engine_tally (couette_engine *engine);
/* The totals count from now on (the end of a relaxation). */
void engine_tally_reset (couette_engine *engine);
double engine_time (const couette_engine *engine);
double engine_safe_time (const couette_engine *engine);
/* From now on every collision calls HOOK (transfer.h). */
void engine_set_transfer (couette_engine *engine, couette_transfer_hook hook);
int engine_save (couette_engine *engine, const couette_store *store,
                 couette_status *status);
int engine_load (couette_engine *engine, const couette_store *store,
                 couette_status *status);

/* The name of scene engine E ("edmd", "dem"); the engine named NAME
 * into *E (0 if there is none). */
const char *engine_name (scene_engine e);
int engine_find (const char *name, scene_engine *e);

#endif
