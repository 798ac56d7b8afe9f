/* couette: observe_merge and observe_first_member (see observe.h and
 * observe/merge.h). */
#include <config.h>
#include "observe/observe.h"
#include "observe/merge.h"

int
observe_first_member (couette_observers *obs, size_t first, couette_status *status)
{
  observe_parts p;
  observe_get_parts (obs, &p);
  if (*p.started || *p.samples)
    return couette_fail (status, COUETTE_EINTERNAL,
                         "observe_first_member: the observers have sampled already");
  /* the samples of member m are numbered m * (samples per member) + k in
   * a sequential run; the block of a profile or pressure sample follows
   * from its number */
  *p.samples = first * p.sample->count;
  if (first > 0)
    p.snaps->next = p.snaps->count;     /* snapshots: member 0 only */
  return 0;
}

int
observe_merge (couette_observers *dst, couette_observers *src,
               couette_status *status)
{
  observe_parts d, s;
  observe_get_parts (dst, &d);
  observe_get_parts (src, &s);
  if (*d.started || *s.started)
    return couette_fail (status, COUETTE_EINTERNAL,
                         "observe_merge: a member is still being measured "
                         "(call observe_next_member first)");
  if (!d.profiles != !s.profiles || !d.timeseries != !s.timeseries
      || !d.snapshots != !s.snapshots || !d.pressure != !s.pressure
      || !d.walls != !s.walls || !d.transport != !s.transport
      || d.sample->count != s.sample->count)
    return couette_fail (status, COUETTE_EINVAL,
                         "observe_merge: observers of different scenes");
  int rc = 0;
  if (d.profiles)
    rc = profiles_merge (d.profiles, s.profiles, status);
  if (!rc && d.timeseries)
    rc = timeseries_merge (d.timeseries, s.timeseries, status);
  if (!rc && d.snapshots)
    rc = snapshots_merge (d.snapshots, s.snapshots, status);
  if (!rc && d.pressure)
    rc = pressure_merge (d.pressure, s.pressure, status);
  if (!rc && d.walls)
    rc = walls_merge (d.walls, s.walls, status);
  if (!rc && d.transport)
    rc = transport_merge (d.transport, s.transport, status);
  if (rc)
    return rc;
  /* sample numbers run on across the members (observe_first_member), so
   * the merged count is the highest number reached */
  if (*s.samples > *d.samples)
    *d.samples = *s.samples;
  return 0;
}
