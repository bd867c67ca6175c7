/* Large scratch arrays (the gap field's rows) in transparent huge pages, kept for reuse (big_array.c).
 * Private to libdyn. */
#ifndef DYN_BIG_ARRAY_H
#define DYN_BIG_ARRAY_H

#include <stddef.h>

/* An array of at least bytes bytes (uninitialised; NULL if out of memory); *got is what to hand
 * back to dyn_big_array_free. Thread-safe. */
void *dyn_big_array_alloc(size_t bytes, size_t *got);
void dyn_big_array_free(void *p, size_t got);

#endif
