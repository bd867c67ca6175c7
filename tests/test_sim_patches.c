/* Every loaded contact patch of an output sample reaches the patch records (the wear input): per
 * sample, the patches delivered equal the sum of the wheels' loaded-patch counts, and their normal
 * loads sum to the wheels' own. The wheels are S1002 with a 0.03 mm, 2.5 mm-wavelength ripple on the
 * tread, the kind of undulation a worn, conformal tread has: the gap field splits each tread contact
 * into several zones, more than four per wheel (the record buffer held four per wheel, and the
 * trailing wheelsets' patches were dropped). */
#include "test_sim_util.h"
#include "testing.h"

#include <stdlib.h>

typedef struct {
    long samples, patches, counted, short_samples, most_per_wheel;
    double worst_load_rel;
} tally;

static int on_sample(const dyn_sim_sample *s, const dyn_sim_patch *p, size_t np, void *user)
{
    tally *t = user;
    long counted = 0;
    double q = 0, n_vert = 0;
    for (int k = 0; k < DYN_VEH_NWS; k++)
        for (int sd = 0; sd < 2; sd++) {
            const dyn_wheel_sample *w = &s->ws[k].w[sd];
            counted += w->n_contact, q += w->Q_N;
            if (w->n_contact > t->most_per_wheel) t->most_per_wheel = w->n_contact;
        }
    t->samples++;
    t->patches += (long)np, t->counted += counted;
    if ((long)np != counted) t->short_samples++;
    /* the patches' normal loads against the vertical loads of the wheels: contact angles are small on
     * the tread, so sum N cos(angle) ~ sum Q; a dropped patch shows as a deficit */
    for (size_t i = 0; i < np; i++) n_vert += p[i].patch.N * cos(p[i].patch.geo.contact_angle_rad);
    double rel = q > 0 ? fabs(n_vert - q) / q : 1;
    if (rel > t->worst_load_rel) t->worst_load_rel = rel;
    return 0;
}

static double ripple_mm(double y) { return fabs(y) < 25.0 ? 0.03 * cos(2 * M_PI * y / 2.5) * pow(cos(M_PI * y / 50.0), 2) : 0.0; }

int main(void)
{
    gsl_set_error_handler_off();
    dyn_profile *s1002 = NULL, *rail = NULL, *wheel = NULL;
    CHECK_OK(dyn_profile_builtin(&s1002, "s1002", 0.5, 0));
    CHECK_OK(dyn_profile_builtin(&rail, "60e1", 0.5, 0));
    size_t n = dyn_profile_size(s1002);
    double *y = malloc(n * sizeof *y), *z = malloc(n * sizeof *z);
    CHECK(y && z);
    for (size_t i = 0; i < n; i++) y[i] = dyn_profile_y(s1002)[i], z[i] = dyn_profile_z(s1002)[i] + ripple_mm(y[i]);
    CHECK_OK(dyn_profile_create(&wheel, DYN_PROFILE_WHEEL, y, z, n, "s1002 rippled"));
    free(y), free(z);

    ts_track T;
    ts_curve_track(&T, rail, 40.0, 0, 0, 0, 0);
    dyn_vehicle v;
    dyn_vehicle_init_metro(&v);
    v.wheel_default = wheel;
    dyn_sim_options o = DYN_SIM_OPTIONS_INIT;
    o.v_kmh = 20.0;
    o.s_start_m = 10.0;
    o.s_end_m = 12.0;
    o.ds_out_m = 0.1;
    o.record_patches = 0, o.record_samples = 0;
    dyn_sim *S = NULL;
    tally t = {0};
    int rc = dyn_sim_create(&S, &v, &T.track, &o);
    if (!rc) rc = dyn_sim_run(S, on_sample, &t);
    if (rc) printf("%s\n", dyn_error_message());
    CHECK(rc == 0);
    printf("rippled S1002, tangent, 20 km/h: %ld samples, up to %ld loaded zones on one wheel; patches delivered %ld, "
           "counted by the wheels %ld (%ld samples short); worst |sum N cos(angle) - sum Q| / sum Q %.2e\n",
           t.samples, t.most_per_wheel, t.patches, t.counted, t.short_samples, t.worst_load_rel);
    CHECK_MSG(t.most_per_wheel > 4, "the ripple gives only %ld zones per wheel: the test does not reach the old buffer's limit",
              t.most_per_wheel);
    CHECK_MSG(t.short_samples == 0, "%ld samples lost patches", t.short_samples);
    CHECK_MSG(t.worst_load_rel < 0.02, "patch loads do not add up to the wheel loads (%.3f)", t.worst_load_rel);
    dyn_sim_free(S);
    dyn_profile_free(wheel), dyn_profile_free(rail), dyn_profile_free(s1002);
    TEST_MAIN_END();
}
