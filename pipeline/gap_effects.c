/* railwear pipeline — candidate unmodelled effects (gap_effects.h). Bounds and probes are the
 * ranges PHYSICS.md §9/§12 and the cited studies give for each effect; where a source gives no range
 * the bound is an engineering assumption [U] noted beside it. */
#include "gap_effects.h"

#include "dyn/error.h"
#include "dyn/profile.h"
#include "wear/profile_update.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

/* A private copy of the track's sections, so that an effect can change them. */
static dyn_track_section *own_sections(rw_case *c)
{
    size_t n = c->track.n_sections;
    dyn_track_section *s = rw_store_block(&c->store, (n ? n : 1) * sizeof *s);
    if (!s) return NULL;
    if (n) memcpy(s, c->track.sections, n * sizeof *s);
    c->track.sections = s;
    return s;
}

/* rail roll and lateral flexibility: the flexible track of PHYSICS.md §9 with the given pad torsional
 * stiffness, bounded by the studied 100..400 kN m/rad (softer pads, 60-80 kN m/rad, let the 75 kN
 * locomotive on R 183 m roll the rail until its wheel leaves the contact table) */
static int apply_rail_roll(rw_case *c, const double *v)
{
    c->track.flex.enabled = 1;
    c->track.flex.pad_k_roll = v[0] * 1e6; /* kN m/rad -> N mm/rad */
    return 0;
}

/* nominal gauge offset: every section's gauge (track default and explicit values) */
static int apply_gauge_offset(rw_case *c, const double *v)
{
    dyn_track_section *s = own_sections(c);
    if (!s) return DYN_ENOMEM;
    c->track.gauge_mm += v[0];
    for (size_t i = 0; i < c->track.n_sections; i++)
        if (!isnan(s[i].gauge_mm)) s[i].gauge_mm += v[0];
    return 0;
}

/* friction on the day: tread and flange values everywhere */
static int apply_friction(rw_case *c, const double *v)
{
    dyn_track_section *s = own_sections(c);
    if (!s) return DYN_ENOMEM;
    c->track.mu = v[0], c->track.mu_flange = v[1];
    for (size_t i = 0; i < c->track.n_sections; i++) s[i].mu = NAN, s[i].mu_flange = NAN;
    c->mu_flange_max = v[1];
    return 0;
}

/* unmeasured traction (+) or braking (-): a tractive force shared by the four wheelsets, added to
 * the case's constant torques */
static int apply_traction(rw_case *c, const double *v)
{
    for (int k = 0; k < DYN_VEH_NWS; k++) {
        dyn_torque *q = &c->vehicle.torque[k];
        if (q->mode == DYN_TORQUE_NONE) q->mode = DYN_TORQUE_CONSTANT, q->torque_Nm = 0;
        if (q->mode != DYN_TORQUE_CONSTANT)
            return dyn_error_set(DYN_EINPUT, c->path, 0, "effect traction: the case's wheelset %d torque is not constant", k);
        q->torque_Nm += v[0] * c->vehicle.r0_mm / DYN_VEH_NWS; /* kN x mm = N m */
    }
    return 0;
}

static int apply_cog_offset(rw_case *c, const double *v)
{
    c->vehicle.carbody_cog_y_mm = v[0];
    return 0;
}

/* Worn rail heads: gauge-face wear of depth w at 14 mm below the crown (W3 = w), fading out toward
 * the crown and the lower gauge face, plus crown wear of w/4 (an assumed wear shape [U] after the
 * measured R 300..600 m heads in reference/measured: side wear four times crown wear). */
static int worn_rail(const dyn_profile *p, double w, dyn_profile **out)
{
    size_t n = dyn_profile_size(p);
    const double *y = dyn_profile_y(p), *z = dyn_profile_z(p);
    double *d = malloc(n * sizeof *d);
    if (!d) return DYN_ENOMEM;
    for (size_t i = 0; i < n; i++) {
        double side = y[i] < -15.0 ? fmin(1.0, (-15.0 - y[i]) / 10.0) : 0.0; /* gauge-face side of the head */
        double gauge = side * exp(-pow((z[i] - 14.0) / 9.0, 2));
        double crown = 0.25 * exp(-pow(y[i] / 20.0, 2)) * (z[i] < 5.0);
        d[i] = w * fmax(gauge, crown);
    }
    int rc = wear_profile_update_points(out, p, d, NULL, NULL);
    free(d);
    return rc;
}

static int apply_worn_rail(rw_case *c, const double *v)
{
    size_t n = c->track.n_rail_profiles;
    const dyn_profile **rp = rw_store_block(&c->store, (n ? n : 1) * sizeof *rp);
    if (!rp) return DYN_ENOMEM;
    for (size_t i = 0; i < n; i++) {
        dyn_profile *w = NULL;
        int rc = worn_rail(c->track.rail_profiles[i], v[0], &w);
        if (!rc && (rc = rw_store_adopt_profile(&c->store, w))) dyn_profile_free(w);
        if (rc) return rc;
        rp[i] = w;
    }
    c->track.rail_profiles = rp;
    return 0;
}

/* rail inclination that differs from the design value (0 = upright .. 1:15) */
static int apply_rail_inclination(rw_case *c, const double *v)
{
    dyn_track_section *s = own_sections(c);
    if (!s) return DYN_ENOMEM;
    c->track.inclination_rad = v[0] * 1e-3;
    c->track.inclination_process.enabled = 0;
    for (size_t i = 0; i < c->track.n_sections; i++) s[i].inclination_rad = NAN;
    return 0;
}

/* creep-force saturation at large creepage: Polach's falling friction mu = mu0 [(1-A) e^(-B w) + A]
 * with B = 0.4 s/m (Polach 2005: 0.2..0.6 s/m) and the fitted A = mu_inf / mu0 */
static int apply_creep_saturation(rw_case *c, const double *v)
{
    c->options.creep = DYN_CREEP_IN_LOOP_POLACH;
    c->options.polach_A = v[0];
    c->options.polach_B_s_per_mm = 0.4e-3;
    return 0;
}

/* irregularity amplitude: the PSD of PHYSICS.md §9 (seeded by the case) with the scale v, over the
 * 1..25 m band of the shipped irregular tracks (missions/tracks/straight-irregular.yaml, scale 0.08);
 * a case with its own PSD irregularity keeps its band and gets the scale v */
static int apply_irregularity(rw_case *c, const double *v)
{
    dyn_irregularity *ir = &c->track.irregularity;
    if (ir->mode == DYN_IRR_SAMPLED)
        return dyn_error_set(DYN_EINPUT, c->path, 0, "effect irregularity: the case's irregularity is a measured record");
    if (ir->mode == DYN_IRR_NONE) {
        ir->mode = DYN_IRR_PSD;
        ir->lambda_min_m = 1.0, ir->lambda_max_m = 25.0;
        if (c->seed_given) ir->seed = c->seed;
    }
    ir->scale = v[0];
    return 0;
}

const rw_gap_effect rw_gap_effects[] = {
    {"rail_roll", "rail roll and lateral flexibility (flexible track, pad torsional stiffness)", 1,
     {{"pad_k_roll_kNm_per_rad", 100.0, 400.0, 150.0, 1}}, apply_rail_roll},
    {"gauge_offset", "nominal gauge differs from the design value", 1, {{"offset_mm", -4.0, 8.0, 3.0, 0}},
     apply_gauge_offset},
    {"friction", "friction level on the day, tread and flange", 2,
     {{"mu", 0.10, 0.60, 0.25, 0}, {"mu_flange", 0.10, 0.60, 0.25, 0}}, apply_friction},
    {"traction", "unmeasured traction (+) or braking (-) force of the vehicle", 1,
     {{"tractive_force_kN", -150.0, 150.0, 40.0, 0}}, apply_traction},
    {"cog_offset", "lateral offset of the carbody centre of gravity (+ right)", 1,
     {{"carbody_cog_y_mm", -150.0, 150.0, 60.0, 0}}, apply_cog_offset},
    {"worn_rail", "worn rail heads: gauge-face wear W3 (crown wear W3/4)", 1, {{"side_wear_mm", 0.5, 8.0, 3.0, 0}},
     apply_worn_rail},
    {"rail_inclination", "rail inclination differs from the design value", 1,
     {{"inclination_mrad", 0.0, 70.0, 35.0, 0}}, apply_rail_inclination},
    {"creep_saturation", "creep-force saturation at large creepage (Polach falling friction)", 1,
     {{"polach_A", 0.3, 1.0, 0.5, 0}}, apply_creep_saturation},
    {"irregularity", "track irregularity amplitude (PSD of PHYSICS.md 9, case seed)", 1,
     {{"scale", 0.02, 0.3, 0.08, 1}}, apply_irregularity},
};
const size_t rw_gap_n_effects = sizeof rw_gap_effects / sizeof rw_gap_effects[0];

const rw_gap_effect *rw_gap_effect_find(const char *name)
{
    for (size_t i = 0; i < rw_gap_n_effects; i++)
        if (!strcmp(rw_gap_effects[i].name, name)) return &rw_gap_effects[i];
    return NULL;
}

int rw_gap_apply_mission(const rw_gap_effect *e, rw_mission *m, const double *v)
{
    rw_case view;
    memset(&view, 0, sizeof view);
    view.path = m->path;
    view.name = m->name;
    view.vehicle = m->vehicle;
    view.options = m->sim;
    view.store = m->store; /* what the effect allocates belongs to the mission */
    view.mu_flange_max = m->mu_flange;
    const dyn_profile *rails[1] = {m->rail0};
    if (m->is_route) view.track = m->route;
    else {
        dyn_track_init(&view.track);
        view.track.gauge_mm = m->gauge_mm;
        view.track.inclination_rad = m->incline_rad;
        view.track.mu = m->mu, view.track.mu_flange = m->mu_flange;
        view.track.flex = m->flex;
        view.track.irregularity = m->irregularity;
        view.track.rail_profiles = rails;
        view.track.n_rail_profiles = 1;
    }
    double torque0 = m->vehicle.torque[0].mode == DYN_TORQUE_CONSTANT ? m->vehicle.torque[0].torque_Nm : 0.0;
    int rc = e->apply(&view, v);
    m->store = view.store;
    if (rc) return rc;
    m->vehicle = view.vehicle;
    m->sim = view.options;
    /* cases with a torque of their own (a traction share) replace the vehicle's: add the same extra */
    double extra = (view.vehicle.torque[0].mode == DYN_TORQUE_CONSTANT ? view.vehicle.torque[0].torque_Nm : 0.0) - torque0;
    for (size_t i = 0; i < m->n_cases; i++)
        if (m->cases[i].torque_Nm != 0) m->cases[i].torque_Nm += extra;
    if (m->is_route) {
        m->route = view.track;
        return 0;
    }
    m->gauge_mm = view.track.gauge_mm;
    m->incline_rad = view.track.inclination_rad;
    if (view.track.mu != m->mu || view.track.mu_flange != m->mu_flange) {
        m->mu = view.track.mu, m->mu_flange = view.track.mu_flange;
        for (size_t k = 0; k < m->n_classes; k++) m->classes[k].mu = m->mu, m->classes[k].mu_flange = m->mu_flange;
    }
    m->flex = view.track.flex;
    m->irregularity = view.track.irregularity;
    if (view.track.rail_profiles[0] != m->rail0) m->rail_start = view.track.rail_profiles[0];
    return 0;
}

double rw_gap_param_from_unit(const rw_gap_param *p, double u)
{
    u = fmin(1.0, fmax(0.0, u));
    if (p->log_scale) return p->lo * pow(p->hi / p->lo, u);
    return p->lo + u * (p->hi - p->lo);
}

double rw_gap_param_to_unit(const rw_gap_param *p, double v)
{
    double u = p->log_scale ? log(v / p->lo) / log(p->hi / p->lo) : (v - p->lo) / (p->hi - p->lo);
    return fmin(1.0, fmax(0.0, u));
}
