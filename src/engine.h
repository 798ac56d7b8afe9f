/* couette: what the simulation driver needs of an engine.
 *
 * `couette simulate` runs either the event-driven engine (edmd) or the
 * soft-sphere engine (dem) through this table, so relaxation, sampling,
 * checkpoints and output are written once.  */
#ifndef COUETTE_ENGINE_H
#define COUETTE_ENGINE_H

#include <hdf5.h>
#include <gsl/gsl_rng.h>
#include "scene.h"
#include "status.h"
#include "observe/frame.h"

typedef struct couette_engine couette_engine;

typedef struct
{
  const char *name;
  /* Advance to simulated time T_END.  Returns 0, or COUETTE_ECOLLAPSE
   * (with the place and time in the status) when inelastic collapse stops
   * the run, or another code. */
  int (*advance) (void *impl, double t_end, couette_status *status);
  /* Bring every disk to the current time and describe it. */
  void (*frame) (void *impl, couette_frame *frame);
  /* Running totals since the start (or the last tally_reset). */
  couette_tally *(*tally) (void *impl);
  double (*time) (void *impl);
  /* Full state for a checkpoint or the final /state group; load_state
   * continues from one bit for bit. */
  int (*save_state) (void *impl, hid_t group, couette_status *status);
  int (*load_state) (void *impl, hid_t group, couette_status *status);
  void (*free) (void *impl);
} couette_engine_ops;

struct couette_engine
{
  const couette_engine_ops *ops;
  void *impl;
};

/* Make the engine the scene asks for ([run] engine), with initial
 * conditions from the scene ([init]) drawn with RNG.  NULL on failure. */
couette_engine *engine_alloc (const couette_scene *scene, gsl_rng *rng,
                              couette_status *status);
void engine_free (couette_engine *engine);

#endif
