/* Benchmark (not a test): real-time factor of the dynamics, one core.
 *  1. metro, PHYSICS.md §11: tangent 100 m, transition 20 m, R = 100 m curve 100 m, transition 20 m,
 *     tangent 100 m, 60E1 1:40, no cant, S1002 wheels, 20 km/h;
 *  2. coach (Manchester benchmark vehicle) at 120 km/h on 400 m of straight track with PSD irregularities.
 * Prints simulated time, wall time (without the contact-table build, which is printed apart), steps and
 * right-hand-side calls. Usage: bench_sim [rtol] [max_order] [creep: 0 polach, 1 fastsim, 2 linear] */
#include "dyn/error.h"
#include "dyn/profile_builtin.h"
#include "dyn/sim.h"

#include <gsl/gsl_errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>

static int run(const char *label, const dyn_vehicle *v, const dyn_track *t, const dyn_sim_options *o)
{
    dyn_sim *S = NULL;
    if (dyn_sim_create(&S, v, t, o) || dyn_sim_run(S, NULL, NULL)) {
        fprintf(stderr, "%s: %s\n", label, dyn_error_message());
        dyn_sim_free(S);
        return 1;
    }
    const dyn_sim_summary *s = dyn_sim_get_summary(S);
    printf("%-28s sim %6.2f s  wall %6.3f s  RTF %7.1f  steps %6ld  rhs %7ld (jac %6ld)  tables %zu in %.2f s\n", label,
           s->sim_time_s, s->wall_time_s, s->real_time_factor, s->n_steps, s->n_rhs, s->n_jac_rhs, s->n_contact_tables,
           s->table_build_s);
    dyn_sim_free(S);
    return 0;
}

int main(int argc, char **argv)
{
    gsl_set_error_handler_off();
    double rtol = argc > 1 ? atof(argv[1]) : 1e-4; /* the library defaults */
    int order = argc > 2 ? atoi(argv[2]) : 2;
    int creep = argc > 3 ? atoi(argv[3]) : 0;
    dyn_profile *w = NULL, *r = NULL;
    if (dyn_profile_builtin(&w, "s1002", 0.5, 0) || dyn_profile_builtin(&r, "60e1", 0.5, 0)) {
        fprintf(stderr, "%s\n", dyn_error_message());
        return 1;
    }
    const dyn_profile *rails[1] = {r};
    dyn_track_section sec[5];
    for (int i = 0; i < 5; i++) {
        dyn_track_section s = DYN_TRACK_SECTION_INIT;
        sec[i] = s;
    }
    sec[0].type = DYN_SECTION_TANGENT, sec[0].length_m = 100;
    sec[1].type = DYN_SECTION_TRANSITION, sec[1].length_m = 20;
    sec[2].type = DYN_SECTION_CURVE, sec[2].length_m = 100, sec[2].radius_m = 100;
    sec[3].type = DYN_SECTION_TRANSITION, sec[3].length_m = 20;
    sec[4].type = DYN_SECTION_TANGENT, sec[4].length_m = 100;
    dyn_track t;
    dyn_track_init(&t);
    t.sections = sec, t.n_sections = 5;
    t.rail_profiles = rails, t.n_rail_profiles = 1;
    dyn_vehicle v;
    dyn_vehicle_init_metro(&v);
    v.wheel_default = w;
    dyn_sim_options o = DYN_SIM_OPTIONS_INIT;
    o.v_kmh = 20;
    o.rtol = rtol;
    o.max_order = order;
    o.creep = (dyn_creep_in_loop)creep;
    int rc = run("metro R100 20 km/h", &v, &t, &o);
    /* coach on straight track with irregularities */
    dyn_track_section st = DYN_TRACK_SECTION_INIT;
    st.type = DYN_SECTION_TANGENT, st.length_m = 400;
    dyn_track t2;
    dyn_track_init(&t2);
    t2.sections = &st, t2.n_sections = 1;
    t2.rail_profiles = rails, t2.n_rail_profiles = 1;
    t2.irregularity.mode = DYN_IRR_PSD;
    t2.irregularity.seed = 42;
    t2.irregularity.scale = 0.1;
    t2.irregularity.lambda_min_m = 3.0;
    dyn_vehicle c;
    dyn_vehicle_init_coach(&c);
    c.wheel_default = w;
    dyn_sim_options o2 = o;
    o2.v_kmh = 120;
    rc |= run("coach 120 km/h irregular", &c, &t2, &o2);
    dyn_profile_free(w), dyn_profile_free(r);
    return rc;
}
