/* Large arrays for the gap field (big_array.h). The gap arrays are large (about 9 MB per side on a
 * 14 mm table) and read a row here and a row there. A fresh page costs a fault (about 9 us per 4 KiB
 * page on the project's machines: a fresh 18 MB array 42 ms, most of a field's build) and the
 * kernel's zeroing of it, so the arrays are asked for in transparent huge pages where the system has
 * them (Linux, THP in madvise mode; elsewhere a plain aligned allocation), and freed arrays are kept
 * for the next ones (a campaign builds fields of about the same sizes step after step): up to
 * BIG_POOL_BYTES, reused for a request of at least BIG_POOL_FIT of their size. Smaller requests are
 * plain malloc. */
#define _DEFAULT_SOURCE /* madvise's MADV_HUGEPAGE (Linux) beside the project's _POSIX_C_SOURCE */
#include "big_array.h"

#include <pthread.h>
#include <stdlib.h>
#include <sys/mman.h>

#define BIG_HUGE_PAGE (2u << 20)
#define BIG_POOL 32
#define BIG_POOL_BYTES ((size_t)256 << 20)
#define BIG_POOL_FIT 0.8
static struct {
    pthread_mutex_t mu;
    void *p[BIG_POOL];
    size_t bytes[BIG_POOL];
    size_t n, total;
} pool = {PTHREAD_MUTEX_INITIALIZER, {NULL}, {0}, 0, 0};

static void pool_remove(size_t k, void **p, size_t *bytes) /* (under the mutex) */
{
    *p = pool.p[k], *bytes = pool.bytes[k];
    pool.total -= *bytes;
    pool.n--;
    pool.p[k] = pool.p[pool.n], pool.bytes[k] = pool.bytes[pool.n];
}

void *dyn_big_array_alloc(size_t bytes, size_t *got)
{
    *got = bytes;
    if (bytes < BIG_HUGE_PAGE) return malloc(bytes);
    /* whole huge pages: the next step's field, of a few samples more or less, fits the same array */
    bytes = (bytes + BIG_HUGE_PAGE - 1) / BIG_HUGE_PAGE * BIG_HUGE_PAGE;
    *got = bytes;
    void *p = NULL, *stale[BIG_POOL];
    size_t n_stale = 0, unused;
    pthread_mutex_lock(&pool.mu);
    size_t best = pool.n;
    for (size_t k = 0; k < pool.n; k++)
        if (pool.bytes[k] >= bytes && BIG_POOL_FIT * (double)pool.bytes[k] <= (double)bytes &&
            (best == pool.n || pool.bytes[k] < pool.bytes[best]))
            best = k;
    if (best < pool.n) pool_remove(best, &p, got);
    else /* a miss: the smaller arrays are of profiles that grew since, let them go */
        for (size_t k = pool.n; k-- > 0;)
            if (pool.bytes[k] < bytes) pool_remove(k, &stale[n_stale++], &unused);
    pthread_mutex_unlock(&pool.mu);
    for (size_t k = 0; k < n_stale; k++) free(stale[k]);
    if (p) return p;
    if (posix_memalign(&p, BIG_HUGE_PAGE, bytes)) return NULL;
#ifdef MADV_HUGEPAGE
    (void)madvise(p, bytes, MADV_HUGEPAGE); /* advice only: the array is the same without it */
#endif
    return p;
}

void dyn_big_array_free(void *p, size_t bytes)
{
    if (!p) return;
    if (bytes >= BIG_HUGE_PAGE) {
        pthread_mutex_lock(&pool.mu);
        int kept = pool.n < BIG_POOL && pool.total + bytes <= BIG_POOL_BYTES;
        if (kept) pool.p[pool.n] = p, pool.bytes[pool.n++] = bytes, pool.total += bytes;
        pthread_mutex_unlock(&pool.mu);
        if (kept) return;
    }
    free(p);
}
