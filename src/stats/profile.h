/* couette: a profile measured stripe by stripe in independent runs set
 * beside a theory's values at the stripe centres (reproduce/theory-md).
 *
 * For S stripes with centres Y and R runs, MD[r S + i] is run r's value in
 * stripe i and THEORY[i] the theory's at y_i (NAN where it says nothing:
 * outside its channel, or a field it does not carry).  Per stripe:
 *   mean, err   the runs' mean and its error sd / sqrt(R)
 *   z           (theory - mean) / err: the distance in seed errors
 *   rel         theory / mean - 1 (nan where mean = 0)
 * Over the stripes where z is finite (compared of them):
 *   max_abs_z   the largest |z|, at stripe worst (its y: Y[worst])
 *   beyond      how many have |z| > Q
 *   rms_z       sqrt(mean z^2) (about 1 where the theory is right and the
 *               errors are honest, larger with few runs: Student's t)
 *   max_abs_rel the largest |rel|
 *   bulk_max_abs_z  the largest |z| over the stripes with |y| <= BULK (the
 *               bulk, away from the walls' layering), NAN when none.  */
#ifndef COUETTE_STATS_PROFILE_H
#define COUETTE_STATS_PROFILE_H

#include <stddef.h>
#include "status.h"

typedef struct
{
  double mean, err, theory, z, rel;
} stats_stripe;

typedef struct
{
  size_t compared, beyond, worst;
  double max_abs_z, rms_z, max_abs_rel, bulk_max_abs_z;
} stats_profile_summary;

/* S >= 1 stripes with increasing finite Y, R >= 2 runs of finite values,
 * Q > 0, BULK >= 0; COUETTE_EINVAL otherwise.  STRIPES gets S entries.
 * No stripe compared (every theory value NAN, or every err 0) is no
 * failure: compared = 0 and the rest NAN.  */
int stats_profile (const double *y, const double *md, size_t stripes,
                   size_t runs, const double *theory, double q, double bulk,
                   stats_stripe *out, stats_profile_summary *summary,
                   couette_status *status);

#endif
