/* Contact tables shared between runs (dyn/sim.h, dyn_table_cache). A campaign step runs every case
 * with the same wheel profiles and, where rails are frozen or shared, the same rail profiles; without
 * the cache each case built the same tables and gap fields again (two thirds of a mountain-line step).
 * Profiles are compared by content, so two curve classes whose rails are equal share tables.
 *
 * A run asks for all its tables at once (sim_table_cache_get_all). The mutex covers lookup only: an
 * entry is claimed (its key copied, marked as being built) under the mutex and built outside it, so
 * the cases that start a step together build its distinct tables in parallel instead of one after the
 * other; a run skips the tables others are building, builds the rest, then waits for the skipped ones.
 * A table's arrays are read-only once built; whoever builds it, its content is the same. */
#include "sim_impl.h"

#include "dyn/error.h"

#include <pthread.h>
#include <stdlib.h>
#include <string.h>

typedef struct {
    dyn_profile *wheel[2], *rail; /* copies: the key, compared by content */
    double incl;
    sim_table_grid grid;
    dyn_track_geom geom;
    int ready; /* 0: being built by the run that claimed it */
    sim_table table;
} cache_entry;

struct dyn_table_cache {
    pthread_mutex_t mu;
    pthread_cond_t built; /* an entry became ready or was given up */
    cache_entry **e;      /* pointers: an entry being built stays put when the array grows */
    size_t n, cap;
};

int dyn_table_cache_create(dyn_table_cache **out)
{
    if (!out) return dyn_error_set(DYN_EINVAL, NULL, 0, "dyn_table_cache_create: NULL");
    *out = calloc(1, sizeof **out);
    if (!*out) return dyn_error_set(DYN_ENOMEM, NULL, 0, "out of memory");
    pthread_mutex_init(&(*out)->mu, NULL);
    pthread_cond_init(&(*out)->built, NULL);
    return 0;
}

static void entry_free(cache_entry *e)
{
    e->table.shared = 0;
    sim_table_free(&e->table);
    dyn_profile_free(e->wheel[0]), dyn_profile_free(e->wheel[1]), dyn_profile_free(e->rail);
    free(e);
}

void dyn_table_cache_free(dyn_table_cache *c)
{
    if (!c) return;
    for (size_t i = 0; i < c->n; i++) entry_free(c->e[i]);
    free(c->e);
    pthread_cond_destroy(&c->built);
    pthread_mutex_destroy(&c->mu);
    free(c);
}

static int same_profile(const dyn_profile *a, const dyn_profile *b)
{
    if (a == b) return 1;
    size_t n = dyn_profile_size(a);
    return dyn_profile_get_kind(a) == dyn_profile_get_kind(b) && n == dyn_profile_size(b) &&
           !memcmp(dyn_profile_y(a), dyn_profile_y(b), n * sizeof(double)) &&
           !memcmp(dyn_profile_z(a), dyn_profile_z(b), n * sizeof(double));
}

static cache_entry *find(const dyn_table_cache *c, const dyn_profile *wl, const dyn_profile *wr,
                         const dyn_profile *rail, double incl, const dyn_track_geom *g, const sim_table_grid *grid)
{
    for (size_t i = 0; i < c->n; i++) {
        const cache_entry *e = c->e[i];
        if (e->incl == incl && !memcmp(&e->grid, grid, sizeof *grid) && !memcmp(&e->geom, g, sizeof *g) &&
            same_profile(e->wheel[0], wl) && same_profile(e->wheel[1], wr) && same_profile(e->rail, rail))
            return c->e[i];
    }
    return NULL;
}

/* A new entry holding the key, not yet built (under the mutex). */
static cache_entry *claim(dyn_table_cache *c, const dyn_profile *wl, const dyn_profile *wr, const dyn_profile *rail,
                          double incl, const dyn_track_geom *g, const sim_table_grid *grid)
{
    if (c->n == c->cap) {
        size_t cap = c->cap ? 2 * c->cap : 8;
        cache_entry **ne = realloc(c->e, cap * sizeof *ne);
        if (!ne) return NULL;
        c->e = ne, c->cap = cap;
    }
    cache_entry *e = calloc(1, sizeof *e);
    if (!e) return NULL;
    e->incl = incl, e->grid = *grid, e->geom = *g;
    if (dyn_profile_copy(&e->wheel[0], wl) || dyn_profile_copy(&e->wheel[1], wr) || dyn_profile_copy(&e->rail, rail)) {
        entry_free(e);
        return NULL;
    }
    c->e[c->n++] = e;
    return e;
}

/* A failed build leaves the cache (under the mutex); a run waiting for it builds it itself and so
 * reports its own error. */
static void give_up(dyn_table_cache *c, cache_entry *e)
{
    for (size_t i = 0; i < c->n; i++)
        if (c->e[i] == e) {
            c->e[i] = c->e[--c->n];
            break;
        }
    entry_free(e);
}

int sim_table_cache_get_all(dyn_table_cache *c, sim_table *t, int n, const dyn_profile *const *rail_upright,
                            const dyn_track_geom *geom, const sim_table_grid *grid)
{
    int rc = 0, left = n;
    unsigned char done[64] = {0};
    if (n > (int)sizeof done) return dyn_error_set(DYN_EINVAL, NULL, 0, "sim_table_cache_get_all: %d tables", n);
    pthread_mutex_lock(&c->mu);
    while (left > 0 && !rc) {
        int progress = 0;
        for (int k = 0; k < n && !rc; k++) {
            if (done[k]) continue;
            const dyn_profile *wl = t[k].wheel[0], *wr = t[k].wheel[1], *rail = rail_upright[t[k].rail];
            int ri = t[k].rail;
            double incl = t[k].incl;
            cache_entry *e = find(c, wl, wr, rail, incl, geom, grid);
            if (e && !e->ready) continue; /* another run builds it: come back to it */
            if (!e) {
                e = claim(c, wl, wr, rail, incl, geom, grid);
                if (!e) {
                    rc = dyn_error_set(DYN_ENOMEM, NULL, 0, "out of memory");
                    break;
                }
                pthread_mutex_unlock(&c->mu);
                sim_table tb;
                rc = sim_table_build(&tb, wl, wr, rail, ri, incl, geom, grid);
                pthread_mutex_lock(&c->mu);
                if (rc) {
                    sim_table_free(&tb);
                    give_up(c, e);
                } else {
                    e->table = tb, e->ready = 1;
                }
                pthread_cond_broadcast(&c->built);
                if (rc) break;
            }
            /* the caller's view: its own profile pointers and rail index (find_table matches on them) */
            t[k] = e->table;
            t[k].wheel[0] = wl, t[k].wheel[1] = wr, t[k].rail = ri, t[k].incl = incl, t[k].shared = 1;
            done[k] = 1, left--, progress = 1;
        }
        if (left > 0 && !rc && !progress) pthread_cond_wait(&c->built, &c->mu);
    }
    pthread_mutex_unlock(&c->mu);
    return rc;
}
