/* Mission YAML -> rw_mission and its weighted cases (see mission.h). */
#include "mission.h"

#include "dyn/error.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <zlib.h>

#ifndef M_PI
#define M_PI 3.14159265358979323846
#endif

static int file_crc(const char *path, uint32_t *crc)
{
    FILE *f = fopen(path, "rb");
    if (!f) return dyn_error_set(DYN_EINPUT, path, 0, "cannot open the mission file");
    uLong c = crc32(0L, Z_NULL, 0);
    unsigned char buf[65536];
    size_t n;
    while ((n = fread(buf, 1, sizeof buf, f)) > 0) c = crc32(c, buf, (uInt)n);
    fclose(f);
    *crc = (uint32_t)c;
    return 0;
}

double rw_gauge_widening(rw_gauge_rule rule, double fixed_mm, double R)
{
    if (!(R > 0)) return rule == RW_GW_FIXED ? fixed_mm : 0.0;
    switch (rule) {
    case RW_GW_CHINA: /* R >= 295: 0; 295-245: 5; 245-195: 10; < 195: 15 (PHYSICS.md §9) */
        return R >= 295 ? 0 : R >= 245 ? 5 : R >= 195 ? 10 : 15;
    case RW_GW_RUSSIA: /* >= 350: 0; 349-300: 10; <= 299: 15 */
        return R >= 350 ? 0 : R >= 300 ? 10 : 15;
    case RW_GW_GERMANY1963: /* > 300: 0; 300-200: 5; 200-150: 10; 150-120: 15; 120-100: 20 */
        return R > 300 ? 0 : R > 200 ? 5 : R > 150 ? 10 : R > 120 ? 15 : 20;
    default: return fixed_mm;
    }
}

static int read_range(const rw_ynode *map, const char *single, const char *range, rw_yrange r, double out[2],
                      int required)
{
    int rc;
    const rw_ynode *a = rw_ymap_get(map, single), *b = rw_ymap_get(map, range);
    if (a && b) return rw_yerror(map, "give %s or %s, not both", single, range);
    if (b) {
        size_t n = 0;
        if ((rc = rw_yget_doubles(map, range, RW_YREQUIRED, r, 2, 2, out, &n))) return rc;
        if (!(out[1] >= out[0])) return rw_yerror(b, "%s: [low, high] with low <= high", range);
        return 0;
    }
    if (!a && !required) return 0;
    if ((rc = rw_yget_double(map, single, RW_YREQUIRED, r, &out[0]))) return rc;
    out[1] = out[0];
    return 0;
}

static int read_class(const rw_ynode *c, rw_curve_class *k, double mu, double mu_flange)
{
    static const char *const keys[] = {"name", "share", "radius_m", "radius_range_m", "cant_mm", "speed_kmh",
                                       "speed_range_kmh", "gauge_widening_mm", "gauge_widening_rule", "friction",
                                       "transition_m", "curve_m", "tangent_m", "traction_share",
                                       "traction_torque_Nm", "directions", NULL};
    static const char *const rules[] = {"fixed", "china", "russia", "germany1963", NULL};
    int rc;
    if ((rc = rw_yexpect_map(c, "curve class")) || (rc = rw_ymap_check_keys(c, keys))) return rc;
    memset(k, 0, sizeof *k);
    k->mu = mu, k->mu_flange = mu_flange;
    k->transition_m = 40.0, k->curve_m = 150.0, k->tangent_m = 30.0;
    if ((rc = rw_yget_string(c, "name", RW_YREQUIRED, &k->name))) return rc;
    if ((rc = rw_yget_double(c, "share", RW_YREQUIRED, RW_YRANGE_CLOSED(0.0, 1.0), &k->share))) return rc;
    if ((rc = read_range(c, "radius_m", "radius_range_m", RW_YRANGE_CLOSED(50.0, 1e5), k->radius_m, 0))) return rc;
    if ((rc = rw_yget_double(c, "cant_mm", RW_YOPTIONAL, RW_YRANGE_CLOSED(0.0, 200.0), &k->cant_mm))) return rc;
    if ((rc = read_range(c, "speed_kmh", "speed_range_kmh", RW_YRANGE_CLOSED(1.0, 400.0), k->speed_kmh, 1)))
        return rc;
    int rule = RW_GW_FIXED;
    if ((rc = rw_yget_enum(c, "gauge_widening_rule", RW_YOPTIONAL, rules, &rule))) return rc;
    k->gauge_rule = (rw_gauge_rule)rule;
    if ((rc = rw_yget_double(c, "gauge_widening_mm", RW_YOPTIONAL, RW_YRANGE_CLOSED(0.0, 40.0), &k->gauge_widening_mm)))
        return rc;
    const rw_ynode *fr = NULL;
    if ((rc = rw_yget_map(c, "friction", RW_YOPTIONAL, &fr))) return rc;
    if (fr && (rc = rw_friction_read(fr, &k->mu, &k->mu_flange))) return rc;
    if ((rc = rw_yget_double(c, "transition_m", RW_YOPTIONAL, RW_YRANGE_CLOSED(1.0, 1000.0), &k->transition_m)))
        return rc;
    if ((rc = rw_yget_double(c, "curve_m", RW_YOPTIONAL, RW_YRANGE_CLOSED(10.0, 5000.0), &k->curve_m))) return rc;
    if ((rc = rw_yget_double(c, "tangent_m", RW_YOPTIONAL, RW_YRANGE_CLOSED(5.0, 5000.0), &k->tangent_m))) return rc;
    if ((rc = rw_yget_double(c, "traction_share", RW_YOPTIONAL, RW_YRANGE_CLOSED(0.0, 1.0), &k->traction_share)))
        return rc;
    if ((rc = rw_yget_double(c, "traction_torque_Nm", RW_YOPTIONAL, RW_YRANGE_CLOSED(-1e5, 1e5),
                             &k->traction_torque_Nm)))
        return rc;
    long dirs = 2;
    if ((rc = rw_yget_long(c, "directions", RW_YOPTIONAL, 1, 2, &dirs))) return rc;
    k->directions = (int)dirs;
    if (k->traction_share > 0 && k->traction_torque_Nm == 0)
        return rw_yerror(c, "traction_share needs traction_torque_Nm");
    return 0;
}

static int add_case(rw_mission *m, const rw_ynode *at, rw_case_spec c)
{
    if (m->n_cases >= RW_MAX_CASES) return rw_yerror(at, "more than %d cases: fewer classes or ranges", RW_MAX_CASES);
    m->cases[m->n_cases++] = c;
    return 0;
}

/* Curve classes -> cases (see mission.h). */
static int expand_classes(rw_mission *m, const rw_ynode *at)
{
    for (size_t k = 0; k < m->n_classes; k++) {
        const rw_curve_class *cl = &m->classes[k];
        if (cl->share == 0) continue;
        int nr = cl->radius_m[1] > cl->radius_m[0] ? 3 : 1, ns = cl->speed_kmh[1] > cl->speed_kmh[0] ? 2 : 1;
        int nt = cl->traction_share > 0 && cl->traction_share < 1 ? 2 : 1, nd = cl->radius_m[0] > 0 ? cl->directions : 1;
        for (int ir = 0; ir < nr; ir++) {
            double R = cl->radius_m[0];
            if (nr == 3) { /* evenly spaced in curvature over the range */
                double c0 = 1.0 / cl->radius_m[1], c1 = 1.0 / cl->radius_m[0];
                R = 1.0 / (c0 + (c1 - c0) * (ir + 0.5) / 3.0);
            }
            for (int is = 0; is < ns; is++)
                for (int it = 0; it < nt; it++)
                    for (int id = 0; id < nd; id++) {
                        rw_case_spec c;
                        memset(&c, 0, sizeof c);
                        c.cls = (int)k;
                        double wt = nt == 1 ? 1.0 : (it ? cl->traction_share : 1.0 - cl->traction_share);
                        c.weight = cl->share * wt / (nr * ns * nd);
                        c.radius_m = nd == 2 && id ? -R : R;
                        c.speed_kmh = cl->speed_kmh[is];
                        c.torque_Nm = (nt == 2 ? it : cl->traction_share >= 1) ? cl->traction_torque_Nm : 0.0;
                        snprintf(c.label, sizeof c.label, "%s%s R%.0f v%.0f%s", cl->name,
                                 R > 0 ? (id ? " left" : " right") : "", R, c.speed_kmh, c.torque_Nm ? " traction" : "");
                        int rc = add_case(m, at, c);
                        if (rc) return rc;
                    }
        }
    }
    return 0;
}

static int read_wear(const rw_ynode *w, rw_mission *m)
{
    static const char *const keys[] = {"law", "wheel_step_mm", "rail_step_mm", "smoothing_mm", "freeze_wheels",
                                       "freeze_rails", NULL};
    static const char *const laws[] = {"archard", "usfd", NULL};
    int rc, law = (int)m->law;
    if ((rc = rw_yexpect_map(w, "wear")) || (rc = rw_ymap_check_keys(w, keys))) return rc;
    if ((rc = rw_yget_enum(w, "law", RW_YOPTIONAL, laws, &law))) return rc;
    m->law = (rw_law_kind)law;
    if ((rc = rw_yget_double(w, "wheel_step_mm", RW_YOPTIONAL, RW_YRANGE_CLOSED(1e-4, 5.0), &m->wheel_step_mm)))
        return rc;
    if ((rc = rw_yget_double(w, "rail_step_mm", RW_YOPTIONAL, RW_YRANGE_CLOSED(1e-4, 5.0), &m->rail_step_mm)))
        return rc;
    if ((rc = rw_yget_double(w, "smoothing_mm", RW_YOPTIONAL, RW_YRANGE_CLOSED(0.0, 20.0), &m->smooth_mm))) return rc;
    if ((rc = rw_yget_bool(w, "freeze_wheels", RW_YOPTIONAL, &m->freeze_wheels))) return rc;
    return rw_yget_bool(w, "freeze_rails", RW_YOPTIONAL, &m->freeze_rails);
}

static int read_limits(const rw_ynode *l, rw_mission *m)
{
    static const char *const keys[] = {"Sh_max_mm", "Sd_min_mm", "qR_min_mm", "W1_max_mm", "W3_max_mm", NULL};
    int rc;
    if ((rc = rw_yexpect_map(l, "limits")) || (rc = rw_ymap_check_keys(l, keys))) return rc;
    if ((rc = rw_yget_double(l, "Sh_max_mm", RW_YOPTIONAL, RW_YRANGE_CLOSED(20, 50), &m->Sh_max_mm))) return rc;
    if ((rc = rw_yget_double(l, "Sd_min_mm", RW_YOPTIONAL, RW_YRANGE_CLOSED(10, 40), &m->Sd_min_mm))) return rc;
    if ((rc = rw_yget_double(l, "qR_min_mm", RW_YOPTIONAL, RW_YRANGE_CLOSED(1, 20), &m->qR_min_mm))) return rc;
    if ((rc = rw_yget_double(l, "W1_max_mm", RW_YOPTIONAL, RW_YRANGE_CLOSED(0, 30), &m->W1_max_mm))) return rc;
    return rw_yget_double(l, "W3_max_mm", RW_YOPTIONAL, RW_YRANGE_CLOSED(0, 30), &m->W3_max_mm);
}

static int read_dynamics(const rw_ynode *d, rw_mission *m)
{
    static const char *const keys[] = {"creep_model", "rtol", "atol_mm", "output_interval_m", "jacobian",
                                       "newton_conv_coef", "normal_law", NULL};
    static const char *const creep[] = {"polach", "fastsim", "linear", NULL};
    static const char *const laws[] = {"zones", "strips", NULL}; /* dyn_normal_law order; default strips */
    static const char *const jac[] = {"dense", "band", "sparse", NULL}; /* dyn_jacobian_mode order */
    int rc, c = (int)m->sim.creep, j = (int)m->sim.jacobian;
    if ((rc = rw_yexpect_map(d, "dynamics")) || (rc = rw_ymap_check_keys(d, keys))) return rc;
    if ((rc = rw_yget_enum(d, "creep_model", RW_YOPTIONAL, creep, &c))) return rc;
    m->sim.creep = (dyn_creep_in_loop)c;
    if ((rc = rw_yget_enum(d, "jacobian", RW_YOPTIONAL, jac, &j))) return rc;
    m->sim.jacobian = (dyn_jacobian_mode)j;
    int nl = (int)m->sim.normal_law;
    if ((rc = rw_yget_enum(d, "normal_law", RW_YOPTIONAL, laws, &nl))) return rc;
    m->sim.normal_law = (dyn_normal_law)nl;
    if ((rc = rw_yget_double(d, "rtol", RW_YOPTIONAL, RW_YRANGE_CLOSED(1e-8, 1e-2), &m->sim.rtol))) return rc;
    if ((rc = rw_yget_double(d, "atol_mm", RW_YOPTIONAL, RW_YRANGE_CLOSED(1e-8, 1.0), &m->sim.atol_mm))) return rc;
    if ((rc = rw_yget_double(d, "newton_conv_coef", RW_YOPTIONAL, RW_YRANGE_CLOSED(1e-3, 1.0), &m->sim.newton_conv_coef)))
        return rc;
    return rw_yget_double(d, "output_interval_m", RW_YOPTIONAL, RW_YRANGE_CLOSED(0.01, 10.0), &m->sim.ds_out_m);
}

static int read_line(const rw_ynode *line, rw_mission *m)
{
    static const char *const keys[] = {"length_km", "classes", NULL};
    int rc;
    if ((rc = rw_yexpect_map(line, "line")) || (rc = rw_ymap_check_keys(line, keys))) return rc;
    if ((rc = rw_yget_double(line, "length_km", RW_YOPTIONAL, RW_YRANGE_POS, &m->line_length_km))) return rc;
    const rw_ynode *cls = NULL;
    if ((rc = rw_yget_seq(line, "classes", RW_YREQUIRED, &cls))) return rc;
    if (cls->n == 0 || cls->n > RW_MAX_CLASSES)
        return rw_yerror(cls, "classes: 1 to %d curve classes expected, got %zu", RW_MAX_CLASSES, cls->n);
    double sum = 0;
    for (size_t i = 0; i < cls->n; i++) {
        if ((rc = read_class(cls->items[i], &m->classes[i], m->mu, m->mu_flange))) return rc;
        for (size_t j = 0; j < i; j++)
            if (!strcmp(m->classes[j].name, m->classes[i].name))
                return rw_yerror(cls->items[i], "curve class name '%s' used twice", m->classes[i].name);
        sum += m->classes[i].share;
    }
    m->n_classes = cls->n;
    if (fabs(sum - 1.0) > 1e-6) return rw_yerror(cls, "the shares of the curve classes sum to %.6g, expected 1", sum);
    return expand_classes(m, cls);
}

static int read_route(rw_mission *m, const rw_ynode *route)
{
    static const char *const keys[] = {"track", "return_journey", NULL};
    int rc, ret = 1;
    if ((rc = rw_yexpect_map(route, "route")) || (rc = rw_ymap_check_keys(route, keys))) return rc;
    const rw_ynode *t = rw_ymap_get(route, "track");
    if (!t) return rw_yerror(route, "missing required key 'track' in route");
    if ((rc = rw_track_read(m->doc, t, &m->store, &m->route))) return rc;
    if ((rc = rw_yget_bool(route, "return_journey", RW_YOPTIONAL, &ret))) return rc;
    m->is_route = 1;
    rw_case_spec c;
    memset(&c, 0, sizeof c);
    c.cls = -1, c.weight = ret ? 0.5 : 1.0, c.speed_kmh = m->sim.v_kmh;
    snprintf(c.label, sizeof c.label, "route outward");
    if ((rc = add_case(m, route, c))) return rc;
    if (ret) {
        c.reversed = 1;
        snprintf(c.label, sizeof c.label, "route return");
        if ((rc = add_case(m, route, c))) return rc;
    }
    return 0;
}

int rw_mission_load(rw_mission **out, const char *path)
{
    static const char *const keys[] = {"name", "vehicle", "wheel_profile", "rail_profile", "rail_inclination",
                                       "gauge_mm", "friction", "line", "route", "route_speed_kmh", "distance_km",
                                       "stop_at_limit", "max_steps", "wear", "traffic", "limits", "dynamics", NULL};
    *out = NULL;
    rw_mission *m = calloc(1, sizeof *m);
    if (!m) return dyn_error_set(DYN_ENOMEM, NULL, 0, "out of memory");
    dyn_sim_options so = DYN_SIM_OPTIONS_INIT;
    m->sim = so;
    /* wear comes from creepages (small differences of velocities): at the dynamics' rtol 1e-4 the
     * wear of halved wear steps agreed only to 21 %, at 1e-6 to 13-22 % at 250 km, depending on the
     * solver's other settings (tests/cli/campaign_convergence, docs/performance.md). 1e-7 with the
     * Newton coefficient 1 failed cases of the mountain-line variants even with the strict retries. */
    m->sim.rtol = 1e-6;
    /* With rtol 1e-6 the absolute tolerance (the dynamics' 1e-3 mm) sets the step everywhere. It agrees
     * with a 3x tighter ensemble within the run-to-run scatter; 1e-2 mm was 1.7x faster on the demo,
     * as accurate per case, but as an ensemble it lost 14 % more qR on the 1:40 variant than the
     * tighter one: bench/bench_tolerance.sh, docs/performance.md. */
    /* Campaigns run on worn flanges, where the zones' normal loads are not conservative and bounced
     * the wheelsets: with the strip law the five-member ensembles of docs/validation.md §10.1 agree
     * within 0.4-4.5 % instead of 9-39 %, and the demo runs 1.5x faster (docs/performance.md, "The
     * strip law"). Cases (railwear sim) keep the zones' law by default. */
    m->sim.normal_law = DYN_NORMAL_STRIPS;
    m->path = path;
    m->incline_rad = atan(1.0 / 40.0), m->gauge_mm = 1435.0, m->mu = 0.36, m->mu_flange = 0.36;
    m->distance_km = 5000.0, m->stop_at_limit = 0, m->max_steps = 10000;
    m->law = RW_LAW_ARCHARD, m->wheel_step_mm = 0.1, m->rail_step_mm = 0.1, m->smooth_mm = 1.0;
    m->mgt_per_1000km = 1.0;
    dyn_track plain;
    dyn_track_init(&plain);
    m->flex = plain.flex, m->irregularity = plain.irregularity;
    m->Sh_max_mm = 36.0, m->Sd_min_mm = 22.0, m->qR_min_mm = 6.5;
    int rc = file_crc(path, &m->crc);
    if (rc == 0) rc = rw_ydoc_load(&m->doc, path);
    const rw_ynode *root = rc ? NULL : rw_ydoc_root(m->doc);
    if (rc == 0 && (rc = rw_yexpect_map(root, "mission")) == 0) rc = rw_ymap_check_keys(root, keys);
    if (rc == 0) {
        m->name = "mission";
        rc = rw_yget_string(root, "name", RW_YOPTIONAL, &m->name);
    }
    const rw_ynode *veh = rc ? NULL : rw_ymap_get(root, "vehicle");
    if (rc == 0 && !veh) rc = rw_yerror(root, "missing required key 'vehicle' in mission");
    if (rc == 0) rc = rw_vehicle_read(m->doc, veh, &m->store, &m->vehicle);
    if (rc == 0 && rw_ymap_get(root, "wheel_profile")) {
        const dyn_profile *w = NULL;
        rc = rw_store_profile(&m->store, root, "wheel_profile", DYN_PROFILE_WHEEL, &w);
        m->vehicle.wheel_default = w;
        for (int k = 0; k < DYN_VEH_NWS; k++) m->vehicle.wheel_profile[k][0] = m->vehicle.wheel_profile[k][1] = NULL;
    }
    for (int k = 0; rc == 0 && k < DYN_VEH_NWS; k++)
        for (int s = 0; s < 2; s++) {
            m->wheel0[k][s] = m->vehicle.wheel_profile[k][s] ? m->vehicle.wheel_profile[k][s] : m->vehicle.wheel_default;
            if (!m->wheel0[k][s]) rc = rw_yerror(veh, "the vehicle has no wheel profile (give wheel_profile)");
        }
    if (rc == 0) rc = rw_store_profile(&m->store, root, "rail_profile", DYN_PROFILE_RAIL, &m->rail0);
    if (rc == 0) rc = rw_yget_inclination(root, "rail_inclination", RW_YOPTIONAL, &m->incline_rad);
    if (rc == 0) rc = rw_yget_double(root, "gauge_mm", RW_YOPTIONAL, RW_YRANGE_CLOSED(1000, 1700), &m->gauge_mm);
    const rw_ynode *fr = NULL;
    if (rc == 0) rc = rw_yget_map(root, "friction", RW_YOPTIONAL, &fr);
    if (rc == 0 && fr) rc = rw_friction_read(fr, &m->mu, &m->mu_flange);
    if (rc == 0) rc = rw_yget_double(root, "route_speed_kmh", RW_YOPTIONAL, RW_YRANGE_CLOSED(1, 400), &m->sim.v_kmh);
    const rw_ynode *line = rc ? NULL : rw_ymap_get(root, "line"), *route = rc ? NULL : rw_ymap_get(root, "route");
    if (rc == 0 && line && route) rc = rw_yerror(root, "give line or route, not both");
    if (rc == 0 && !line && !route) rc = rw_yerror(root, "missing 'line' (curve classes) or 'route' (a track)");
    if (rc == 0) rc = line ? read_line(line, m) : read_route(m, route);
    if (rc == 0) rc = rw_yget_double(root, "distance_km", RW_YOPTIONAL, RW_YRANGE_POS, &m->distance_km);
    if (rc == 0) rc = rw_yget_bool(root, "stop_at_limit", RW_YOPTIONAL, &m->stop_at_limit);
    if (rc == 0) rc = rw_yget_double(root, "max_steps", RW_YOPTIONAL, RW_YRANGE_CLOSED(1, 1e6), &m->max_steps);
    const rw_ynode *sub = NULL;
    if (rc == 0 && !(sub = NULL) && (rc = rw_yget_map(root, "wear", RW_YOPTIONAL, &sub)) == 0 && sub) rc = read_wear(sub, m);
    if (rc == 0 && !(sub = NULL) && (rc = rw_yget_map(root, "limits", RW_YOPTIONAL, &sub)) == 0 && sub) rc = read_limits(sub, m);
    if (rc == 0 && !(sub = NULL) && (rc = rw_yget_map(root, "dynamics", RW_YOPTIONAL, &sub)) == 0 && sub) rc = read_dynamics(sub, m);
    if (rc == 0 && !(sub = NULL) && (rc = rw_yget_map(root, "traffic", RW_YOPTIONAL, &sub)) == 0 && sub) {
        static const char *const tk[] = {"mgt_per_1000km", NULL};
        rc = rw_ymap_check_keys(sub, tk);
        if (rc == 0) rc = rw_yget_double(sub, "mgt_per_1000km", RW_YOPTIONAL, RW_YRANGE_POS, &m->mgt_per_1000km);
    }
    if (rc == 0) {
        m->axle_load_N = dyn_vehicle_total_mass(&m->vehicle) * 9.80665 / DYN_VEH_NWS;
        if (m->is_route) m->freeze_rails = 1; /* rails evolve per curve class only */
    }
    if (rc) {
        rw_mission_free(m);
        return rc;
    }
    *out = m;
    return 0;
}

void rw_mission_free(rw_mission *m)
{
    if (!m) return;
    rw_store_free(&m->store);
    rw_ydoc_free(m->doc);
    free(m);
}

int rw_case_track(const rw_mission *m, const rw_case_spec *c, const dyn_profile *rail_left,
                  const dyn_profile *rail_right, rw_store *st, dyn_track *out)
{
    if (m->is_route) {
        *out = m->route;
        if (!c->reversed) return 0;
        /* return journey: the same sections in reverse order, curves turning the other way */
        size_t n = m->route.n_sections;
        dyn_track_section *sec = rw_store_block(st, n * sizeof *sec);
        if (!sec) return dyn_error_set(DYN_ENOMEM, NULL, 0, "out of memory");
        for (size_t i = 0; i < n; i++) {
            sec[i] = m->route.sections[n - 1 - i];
            sec[i].radius_m = -sec[i].radius_m;
        }
        out->sections = sec;
        return 0;
    }
    const rw_curve_class *cl = &m->classes[c->cls];
    dyn_track_init(out);
    out->gauge_mm = m->gauge_mm;
    out->inclination_rad = m->incline_rad;
    out->mu = cl->mu, out->mu_flange = cl->mu_flange;
    out->flex = m->flex, out->irregularity = m->irregularity;
    const dyn_profile **rails = rw_store_block(st, 2 * sizeof *rails);
    dyn_track_section *sec = rw_store_block(st, 5 * sizeof *sec);
    if (!rails || !sec) return dyn_error_set(DYN_ENOMEM, NULL, 0, "out of memory");
    rails[0] = rail_left, rails[1] = rail_right;
    out->rail_profiles = rails;
    out->n_rail_profiles = 2;
    out->default_rail[0] = 0, out->default_rail[1] = 1;
    dyn_track_section base = DYN_TRACK_SECTION_INIT;
    double R = fabs(c->radius_m);
    double gw = rw_gauge_widening(cl->gauge_rule, cl->gauge_widening_mm, R);
    size_t n = 0;
    if (R > 0) {
        sec[n] = base, sec[n].type = DYN_SECTION_TANGENT, sec[n++].length_m = cl->tangent_m;
        sec[n] = base, sec[n].type = DYN_SECTION_TRANSITION, sec[n++].length_m = cl->transition_m;
        sec[n] = base, sec[n].type = DYN_SECTION_CURVE, sec[n].length_m = cl->curve_m;
        sec[n].radius_m = c->radius_m, sec[n].cant_mm = cl->cant_mm, sec[n++].gauge_widening_mm = gw;
        sec[n] = base, sec[n].type = DYN_SECTION_TRANSITION, sec[n++].length_m = cl->transition_m;
        sec[n] = base, sec[n].type = DYN_SECTION_TANGENT, sec[n++].length_m = cl->tangent_m;
    } else {
        sec[n] = base, sec[n].type = DYN_SECTION_TANGENT, sec[n++].length_m = 2 * cl->tangent_m + cl->curve_m;
    }
    out->sections = sec;
    out->n_sections = n;
    return 0;
}
