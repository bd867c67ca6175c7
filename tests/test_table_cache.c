/* The contact-table cache (dyn_table_cache, libdyn/src/sim_table_cache.c) is transparent: runs that
 * start together on several threads and share one cache build its tables in parallel (each distinct
 * table once, the others waiting for it), and every run gives the same numbers, bit for bit, as a run
 * that builds its own tables. The four wheelsets carry four different wheel profiles (S1002 sampled at
 * four steps), so a run needs four distinct tables and the threads compete for them. */
#include "test_sim_util.h"
#include "testing.h"

#include <pthread.h>
#include <stdlib.h>

#define NRUN 4

typedef struct {
    const dyn_vehicle *veh;
    const dyn_track *track;
    const dyn_sim_options *opt;
    pthread_barrier_t *start;
    dyn_sim *sim;
    int rc;
    char msg[1024];
} run_arg;

static void *run(void *p)
{
    run_arg *a = p;
    pthread_barrier_wait(a->start); /* all runs ask for their tables at the same moment */
    a->rc = dyn_sim_create(&a->sim, a->veh, a->track, a->opt);
    if (!a->rc) a->rc = dyn_sim_run(a->sim, NULL, NULL);
    if (a->rc) snprintf(a->msg, sizeof a->msg, "%s", dyn_error_message());
    return NULL;
}

/* every output the wear loop reads from a sample, compared exactly */
static int same_samples(const dyn_sim *a, const dyn_sim *b)
{
    size_t na = 0, nb = 0;
    const dyn_sim_sample *sa = dyn_sim_samples(a, &na), *sb = dyn_sim_samples(b, &nb);
    if (na != nb || na == 0) return 0;
    for (size_t k = 0; k < na; k++)
        for (int i = 0; i < DYN_VEH_NWS; i++) {
            const dyn_wheelset_sample *x = &sa[k].ws[i], *y = &sb[k].ws[i];
            if (x->y_mm != y->y_mm || x->yaw_rad != y->yaw_rad) return 0;
            for (int s = 0; s < 2; s++)
                if (x->w[s].Y_N != y->w[s].Y_N || x->w[s].Q_N != y->w[s].Q_N ||
                    x->w[s].Tgamma_N != y->w[s].Tgamma_N || x->w[s].y_wheel_mm != y->w[s].y_wheel_mm)
                    return 0;
        }
    return 1;
}

int main(void)
{
    gsl_set_error_handler_off();
    const double step_mm[DYN_VEH_NWS] = {0.5, 0.45, 0.4, 0.35};
    dyn_profile *w[DYN_VEH_NWS] = {NULL}, *r = NULL;
    for (int i = 0; i < DYN_VEH_NWS; i++) CHECK_OK(dyn_profile_builtin(&w[i], "s1002", step_mm[i], 0));
    CHECK_OK(dyn_profile_builtin(&r, "60e1", 0.5, 0));
    ts_track T;
    ts_curve_track(&T, r, 20.0, 10.0, 300.0, 50.0, 20.0); /* into a curve: flange contact, every zone */
    dyn_vehicle v;
    dyn_vehicle_init_metro(&v);
    v.wheel_default = w[0];
    for (int i = 0; i < DYN_VEH_NWS; i++) v.wheel_profile[i][0] = v.wheel_profile[i][1] = w[i];
    dyn_sim_options o = DYN_SIM_OPTIONS_INIT;
    o.v_kmh = 20.0;
    o.s_start_m = 20.0;
    o.s_end_m = 40.0;
    o.ds_out_m = 0.5;

    dyn_sim *ref = NULL;
    CHECK_OK(dyn_sim_create(&ref, &v, &T.track, &o));
    if (ref) CHECK_OK(dyn_sim_run(ref, NULL, NULL));
    const dyn_sim_summary *rs = ref ? dyn_sim_get_summary(ref) : NULL;
    CHECK(rs && rs->n_contact_tables == DYN_VEH_NWS);

    dyn_table_cache *cache = NULL;
    CHECK_OK(dyn_table_cache_create(&cache));
    dyn_sim_options oc = o;
    oc.table_cache = cache;
    pthread_barrier_t start;
    pthread_barrier_init(&start, NULL, NRUN);
    run_arg a[NRUN];
    pthread_t th[NRUN];
    for (int k = 0; k < NRUN; k++) {
        a[k] = (run_arg){&v, &T.track, &oc, &start, NULL, 0, ""};
        CHECK(pthread_create(&th[k], NULL, run, &a[k]) == 0);
    }
    double build_s = 0;
    for (int k = 0; k < NRUN; k++) {
        pthread_join(th[k], NULL);
        CHECK_MSG(a[k].rc == 0, "run %d: %s", k, a[k].msg);
        if (a[k].rc || !ref) continue;
        CHECK_MSG(same_samples(ref, a[k].sim), "run %d differs from the run with its own tables", k);
        const dyn_sim_summary *s = dyn_sim_get_summary(a[k].sim);
        CHECK(s->n_contact_tables == DYN_VEH_NWS);
        build_s += s->table_build_s;
    }
    if (rs) printf("tables: %.3f s for one run alone, %.3f s summed over %d runs sharing a cache\n", rs->table_build_s,
                   build_s, NRUN);
    /* the same cache afterwards: the tables are found, not built again, and still give the same run */
    dyn_sim *again = NULL;
    CHECK_OK(dyn_sim_create(&again, &v, &T.track, &oc));
    if (again) CHECK_OK(dyn_sim_run(again, NULL, NULL));
    if (again && ref) CHECK(same_samples(ref, again));
    dyn_sim_free(again);
    for (int k = 0; k < NRUN; k++) dyn_sim_free(a[k].sim);
    dyn_table_cache_free(cache);
    pthread_barrier_destroy(&start);
    dyn_sim_free(ref);
    for (int i = 0; i < DYN_VEH_NWS; i++) dyn_profile_free(w[i]);
    dyn_profile_free(r);
    TEST_MAIN_END();
}
