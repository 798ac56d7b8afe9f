/* couette: the momentum each collision moves across the channel, for the
 * observers that ask for it (the local stress, observe/stress.h).
 *
 * A collision moves impulse (jx, jy) from the centre of one body at height
 * Y_FROM to the centre of the disk at Y_TO that receives it: for two disks
 * the impulse on disk i, from j's centre to i's; for a wall contact the
 * impulse on the disk, from the wall's centre line.  Y_FROM is unwrapped:
 * in a box periodic in y it may lie outside -Ly/2 .. Ly/2.  An engine calls
 * the hook only when one is set, so a run that does not ask pays one test
 * per collision.  */
#ifndef COUETTE_TRANSFER_H
#define COUETTE_TRANSFER_H

typedef struct
{
  void (*transfer) (void *ctx, double y_from, double y_to, double jx, double jy);
  void *ctx;                /* NULL transfer: nobody asks */
} couette_transfer_hook;

#endif
