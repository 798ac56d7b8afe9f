/* couette: merging observers that ran different members of one transport
 * ensemble (private to src/observe/; the public face is observe_merge and
 * observe_first_member in observe.h).
 *
 * Each observable adds SRC's accumulated sums to DST's in a small
 * X_merge function at the end of its own file; both must be between
 * members (after observe_next_member), and built from the same scene.
 * What "merged" means, per observable:
 *   profiles, pressure   block sums added (the samples of member m carry
 *                        the same sample numbers, hence blocks, in any
 *                        worker: observe_first_member)
 *   walls                finished-measurement totals added
 *   timeseries           SRC's rows appended after DST's (merge workers in
 *                        the order of their members)
 *   snapshots            of the first member only: SRC's taken if DST has
 *                        none
 *   transport            sums per lag, spread sums and member count added */
#ifndef COUETTE_OBSERVE_MERGE_H
#define COUETTE_OBSERVE_MERGE_H

#include <stddef.h>
#include "status.h"
#include "observe/observe.h"
#include "observe/pressure.h"
#include "observe/profiles.h"
#include "observe/schedule.h"
#include "observe/snapshots.h"
#include "observe/timeseries.h"
#include "observe/transport.h"
#include "observe/walls.h"

/* Pointers into a couette_observers (filled by observe_get_parts, at the
 * end of observe.c); the parts it does not have are NULL. */
typedef struct
{
  int *started;
  size_t *samples;
  schedule *sample, *series, *snaps;
  profiles *profiles;
  timeseries *timeseries;
  snapshots *snapshots;
  pressure *pressure;
  walls *walls;
  transport *transport;
} observe_parts;

void observe_get_parts (couette_observers *obs, observe_parts *parts);

int profiles_merge (profiles *dst, const profiles *src, couette_status *status);
int timeseries_merge (timeseries *dst, const timeseries *src, couette_status *status);
int snapshots_merge (snapshots *dst, const snapshots *src, couette_status *status);
int pressure_merge (pressure *dst, const pressure *src, couette_status *status);
int walls_merge (walls *dst, const walls *src, couette_status *status);
int transport_merge (transport *dst, const transport *src, couette_status *status);

#endif
