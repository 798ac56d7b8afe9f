/* couette: the one measuring loop, shared by `couette simulate`, the
 * ensemble members and the benchmarks.
 *
 * It advances an engine to each instant the observers ask for and samples
 * them there.  It owns the overshoot rule: a time-step engine stops at the
 * first step at or past the instant asked for (or within round-off short
 * of it), and a sample counts as due when the engine stands within 1e-9
 * of the sample spacing of its instant -- the observers' own tolerance
 * (observe/schedule.h).  A sample due by the end of the measurement is
 * taken even when the engine has to go past the end for it.  */
#ifndef COUETTE_MEASURE_H
#define COUETTE_MEASURE_H

#include "engine.h"
#include "scene.h"
#include "status.h"
#include "observe/observe.h"

/* Sample OBS at every instant due, advancing ENGINE to STOP (<= END, the
 * end of the measurement).  STOP = the engine's time takes only the
 * samples due now.  0, or the engine's code (COUETTE_ECOLLAPSE: the
 * engine stands at the collapse), or the observers'. */
int measure_until (const couette_scene *scene, couette_engine *engine,
                   couette_observers *obs, double stop, double end,
                   couette_status *status);

#endif
