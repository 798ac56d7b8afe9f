/* edmd: memory for the arrays that every event touches at random places
 * (the disks' records, the calendar, the cell heads).
 *
 * With N = 1e5 these span about 10 MB: more than the caches, and more
 * than the TLB covers with 4 KiB pages, so a random access costs a page
 * walk on top of the cache miss.  Arrays of a megabyte or more are
 * therefore aligned to 2 MiB and offered to the kernel for transparent
 * huge pages (Linux, madvise); elsewhere, or when the kernel declines,
 * they are ordinary memory.  Free with free().  */
#ifndef COUETTE_EDMD_HOT_H
#define COUETTE_EDMD_HOT_H

#include <stddef.h>

/* BYTES of memory aligned at least to a cache line; NULL when out of
 * memory. */
void *edmd_alloc_hot (size_t bytes);

#endif
