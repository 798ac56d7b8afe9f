/* edmd: cache-line aligned memory, on huge pages where offered. */
#include <config.h>
#include <stdlib.h>
#include <sys/mman.h>
#include "edmd/hot.h"

#define CACHE_LINE 64
#define HUGE_PAGE ((size_t) 2 << 20)

void *
edmd_alloc_hot (size_t bytes)
{
  size_t align = CACHE_LINE;
#ifdef MADV_HUGEPAGE
  /* below a megabyte a huge page would mostly be wasted */
  if (bytes >= HUGE_PAGE / 2)
    align = HUGE_PAGE;
#endif
  size_t size = (bytes + align - 1) / align * align;
  void *p = aligned_alloc (align, size ? size : align);
#ifdef MADV_HUGEPAGE
  if (p && align == HUGE_PAGE)
    madvise (p, size, MADV_HUGEPAGE);   /* a hint: failure changes nothing */
#endif
  return p;
}
