/* Vehicle YAML → dyn_vehicle (see inputs.h; keys documented in missions/vehicles/metro.yaml). */
#include "inputs.h"

#include "cli.h"
#include "dyn/error.h"
#include "dyn/profile_builtin.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

/* ---- store --------------------------------------------------------------------------------- */

void rw_store_free(rw_store *st)
{
    if (!st) return;
    for (size_t i = 0; i < st->n_profiles; i++) dyn_profile_free(st->profiles[i]);
    for (size_t i = 0; i < st->n_blocks; i++) free(st->blocks[i]);
    free(st->profiles);
    free(st->blocks);
    memset(st, 0, sizeof *st);
}

static int grow(void ***arr, size_t *n, size_t *cap)
{
    if (*n < *cap) return 0;
    size_t c = *cap ? 2 * *cap : 16;
    void **a = realloc(*arr, c * sizeof *a);
    if (!a) return -1;
    *arr = a;
    *cap = c;
    return 0;
}

double *rw_store_doubles(rw_store *st, size_t n)
{
    if (grow(&st->blocks, &st->n_blocks, &st->cap_blocks)) return NULL;
    double *p = calloc(n ? n : 1, sizeof *p);
    if (p) st->blocks[st->n_blocks++] = p;
    return p;
}

void *rw_store_block(rw_store *st, size_t size)
{
    if (grow(&st->blocks, &st->n_blocks, &st->cap_blocks)) return NULL;
    void *p = calloc(1, size ? size : 1);
    if (p) st->blocks[st->n_blocks++] = p;
    return p;
}

int rw_store_adopt_profile(rw_store *st, dyn_profile *p)
{
    if (grow((void ***)&st->profiles, &st->n_profiles, &st->cap_profiles))
        return dyn_error_set(DYN_ENOMEM, NULL, 0, "out of memory");
    st->profiles[st->n_profiles++] = p;
    return 0;
}

int rw_store_profile(rw_store *st, const rw_ynode *map, const char *key, dyn_profile_kind kind,
                     const dyn_profile **out)
{
    const char *name = NULL;
    int rc = rw_yget_string(map, key, RW_YREQUIRED, &name);
    if (rc) return rc;
    const rw_ynode *node = rw_ymap_get(map, key);
    char path[4096];
    /* a built-in name stays as written; anything else is a path relative to this YAML file */
    if (dyn_profile_builtin_exists(name)) snprintf(path, sizeof path, "%s", name);
    else if ((rc = rw_ypath(node, name, path, sizeof path))) return rc;
    if (grow((void ***)&st->profiles, &st->n_profiles, &st->cap_profiles))
        return dyn_error_set(DYN_ENOMEM, NULL, 0, "out of memory");
    dyn_profile *p = NULL;
    rc = rw_load_profile(path, kind, 0.0, &p);
    if (rc) {
        char msg[900];
        snprintf(msg, sizeof msg, "%s", dyn_error_message());
        return rw_yerror(node, "%s: cannot load %s profile '%s': %s", key, dyn_profile_kind_name(kind),
                         name, msg);
    }
    st->profiles[st->n_profiles++] = p;
    *out = p;
    return 0;
}

int rw_input_resolve(rw_ydoc *doc, const rw_ynode *node, const char *what, const rw_ynode **map)
{
    if (node && node->kind == RW_YNODE_SCALAR) {
        const rw_ynode *root = NULL;
        int rc = rw_ydoc_load_ref(doc, node, node->text, &root);
        if (rc) return rc;
        node = root;
    }
    int rc = rw_yexpect_map(node, what);
    if (rc) return rc;
    *map = node;
    return 0;
}

int rw_yget_inclination(const rw_ynode *map, const char *key, rw_yreq req, double *rad)
{
    double ratio = NAN;
    int rc = rw_yget_ratio(map, key, req, RW_YRANGE_CLOSED(0.0, 0.2), &ratio);
    if (rc) return rc;
    if (!isnan(ratio)) *rad = atan(ratio);
    return 0;
}

/* ---- vehicle ------------------------------------------------------------------------------- */

static int read_body(const rw_ynode *parent, const char *key, dyn_body_param *b, int need_height)
{
    static const char *const keys[] = {"mass_kg", "Ixx_kgm2", "Iyy_kgm2", "Izz_kgm2", "h_cog_mm", NULL};
    const rw_ynode *m = NULL;
    int rc;
    if ((rc = rw_yget_map(parent, key, RW_YREQUIRED, &m))) return rc;
    if ((rc = rw_ymap_check_keys(m, keys))) return rc;
    if ((rc = rw_yget_double(m, "mass_kg", RW_YREQUIRED, RW_YRANGE_POS, &b->mass_kg))) return rc;
    if ((rc = rw_yget_double(m, "Ixx_kgm2", RW_YREQUIRED, RW_YRANGE_POS, &b->Ixx))) return rc;
    if ((rc = rw_yget_double(m, "Iyy_kgm2", RW_YREQUIRED, RW_YRANGE_POS, &b->Iyy))) return rc;
    if ((rc = rw_yget_double(m, "Izz_kgm2", RW_YREQUIRED, RW_YRANGE_POS, &b->Izz))) return rc;
    return rw_yget_double(m, "h_cog_mm", need_height ? RW_YREQUIRED : RW_YOPTIONAL,
                          RW_YRANGE_CLOSED(0.0, 5000.0), &b->h_cog_mm);
}

static int read_spring_1d(const rw_ynode *m, const char *key, dyn_spring_1d *s)
{
    static const char *const keys[] = {"k_N_per_mm", "c_Ns_per_mm", "bump_gap_mm", "bump_k_N_per_mm",
                                       "curve_mm_N", NULL};
    const rw_ynode *d = NULL, *curve = NULL;
    int rc;
    *s = (dyn_spring_1d)DYN_SPRING_1D_INIT;
    if ((rc = rw_yget_map(m, key, RW_YOPTIONAL, &d))) return rc;
    if (!d) return 0; /* direction absent: no stiffness, no damping */
    if ((rc = rw_ymap_check_keys(d, keys))) return rc;
    if ((rc = rw_yget_double(d, "k_N_per_mm", RW_YOPTIONAL, RW_YRANGE_NONNEG, &s->k))) return rc;
    if ((rc = rw_yget_double(d, "c_Ns_per_mm", RW_YOPTIONAL, RW_YRANGE_NONNEG, &s->c))) return rc;
    if ((rc = rw_yget_double(d, "bump_gap_mm", RW_YOPTIONAL, RW_YRANGE_NONNEG, &s->gap_mm))) return rc;
    if ((rc = rw_yget_double(d, "bump_k_N_per_mm", RW_YOPTIONAL, RW_YRANGE_NONNEG, &s->k_stop))) return rc;
    if (s->gap_mm > 0 && !(s->k_stop > 0))
        return rw_yerror(d, "bump_gap_mm given without bump_k_N_per_mm");
    if ((rc = rw_yget_seq(d, "curve_mm_N", RW_YOPTIONAL, &curve))) return rc;
    if (curve) {
        if (curve->n < 2 || curve->n > DYN_PWL_MAX)
            return rw_yerror(curve, "curve_mm_N: expected 2 to %d points [x_mm, F_N]", DYN_PWL_MAX);
        for (size_t i = 0; i < curve->n; i++) {
            const rw_ynode *pt = curve->items[i];
            if (pt->kind != RW_YNODE_SEQ || pt->n != 2)
                return rw_yerror(pt, "curve_mm_N: each point is [x_mm, F_N]");
            if ((rc = rw_ynode_double(pt->items[0], "curve_mm_N x_mm", RW_YRANGE_ANY, &s->pwl_x_mm[i])))
                return rc;
            if ((rc = rw_ynode_double(pt->items[1], "curve_mm_N F_N", RW_YRANGE_ANY, &s->pwl_f_N[i])))
                return rc;
            if (i > 0 && !(s->pwl_x_mm[i] > s->pwl_x_mm[i - 1]))
                return rw_yerror(pt, "curve_mm_N: x_mm must be strictly ascending");
        }
        if (s->pwl_x_mm[0] > 0 || s->pwl_x_mm[curve->n - 1] < 0)
            return rw_yerror(curve, "curve_mm_N: the points must span x = 0");
        s->n_pwl = (int)curve->n;
    }
    return 0;
}

static int read_spring_3d(const rw_ynode *parent, const char *key, dyn_spring_3d *s)
{
    static const char *const keys[] = {"x", "y", "z", NULL};
    const rw_ynode *m = NULL;
    int rc;
    if ((rc = rw_yget_map(parent, key, RW_YREQUIRED, &m))) return rc;
    if ((rc = rw_ymap_check_keys(m, keys))) return rc;
    static const char *const dirs[] = {"x", "y", "z"};
    for (int i = 0; i < 3; i++)
        if ((rc = read_spring_1d(m, dirs[i], &s->dir[i]))) return rc;
    if (!(s->dir[2].k > 0) && s->dir[2].n_pwl < 2)
        return rw_yerror(m, "%s: the vertical (z) stiffness must be > 0", key);
    return 0;
}

static const char *const ws_types[] = {"conventional", "irw", "differential", NULL};

int rw_traction_read(const rw_ynode *t, rw_store *st, dyn_vehicle *v)
{
    static const char *const keys[] = {"mode", "driven", "torque_Nm", "tractive_force_kN", "s_m",
                                       "torque_table_Nm", "torque_max_Nm", "speed_profile", NULL};
    static const char *const modes[] = {"none", "constant", "table", "speed", NULL};
    int rc, mode = 0;
    if ((rc = rw_yexpect_map(t, "traction"))) return rc;
    if ((rc = rw_ymap_check_keys(t, keys))) return rc;
    if ((rc = rw_yget_enum(t, "mode", RW_YREQUIRED, modes, &mode))) return rc;
    double driven_d[DYN_VEH_NWS] = {0, 1, 2, 3};
    size_t n_driven = DYN_VEH_NWS;
    if ((rc = rw_yget_doubles(t, "driven", RW_YOPTIONAL, RW_YRANGE_CLOSED(0, DYN_VEH_NWS - 1), 1,
                              DYN_VEH_NWS, driven_d, &n_driven)))
        return rc;
    int driven[DYN_VEH_NWS] = {0};
    for (size_t i = 0; i < n_driven; i++) {
        int k = (int)driven_d[i];
        if ((double)k != driven_d[i] || driven[k])
            return rw_yerror(rw_ymap_get(t, "driven"), "driven: wheelset indices 0..3, each once");
        driven[k] = 1;
    }
    double torque = 0.0, force_kN = NAN, tmax = 0.0;
    if ((rc = rw_yget_double(t, "torque_Nm", RW_YOPTIONAL, RW_YRANGE_ANY, &torque))) return rc;
    if ((rc = rw_yget_double(t, "tractive_force_kN", RW_YOPTIONAL, RW_YRANGE_ANY, &force_kN))) return rc;
    if ((rc = rw_yget_double(t, "torque_max_Nm", RW_YOPTIONAL, RW_YRANGE_NONNEG, &tmax))) return rc;
    if (mode == DYN_TORQUE_CONSTANT) {
        int has_t = rw_ymap_get(t, "torque_Nm") != NULL, has_f = !isnan(force_kN);
        if (has_t == has_f)
            return rw_yerror(t, "traction: mode constant needs exactly one of torque_Nm (per driven "
                                "wheelset) or tractive_force_kN (whole vehicle)");
        /* the force at the rails shared by the driven wheelsets: torque = F r0 / n */
        if (has_f) torque = force_kN * 1000.0 * (v->r0_mm / 1000.0) / (double)n_driven;
    }
    const double *s_tab = NULL, *t_tab = NULL;
    size_t n_tab = 0;
    if (mode == DYN_TORQUE_TABLE) {
        const rw_ynode *sn = NULL;
        if ((rc = rw_yget_seq(t, "s_m", RW_YREQUIRED, &sn))) return rc;
        n_tab = sn->n;
        double *s = rw_store_doubles(st, n_tab), *q = rw_store_doubles(st, n_tab);
        if (!s || !q) return dyn_error_set(DYN_ENOMEM, NULL, 0, "out of memory");
        if ((rc = rw_yget_doubles(t, "s_m", RW_YREQUIRED, RW_YRANGE_ANY, 2, 100000, s, NULL))) return rc;
        if ((rc = rw_yget_doubles(t, "torque_table_Nm", RW_YREQUIRED, RW_YRANGE_ANY, n_tab, n_tab, q, NULL)))
            return rc;
        for (size_t i = 1; i < n_tab; i++)
            if (!(s[i] > s[i - 1])) return rw_yerror(sn->items[i], "s_m: positions must be ascending");
        s_tab = s;
        t_tab = q;
    }
    if (mode == DYN_TORQUE_SPEED) {
        static const char *const pkeys[] = {"s_m", "v_kmh", "k_p_per_s", NULL};
        const rw_ynode *sp = NULL, *sn = NULL;
        if ((rc = rw_yget_map(t, "speed_profile", RW_YREQUIRED, &sp))) return rc;
        if ((rc = rw_ymap_check_keys(sp, pkeys))) return rc;
        if ((rc = rw_yget_seq(sp, "s_m", RW_YREQUIRED, &sn))) return rc;
        size_t n = sn->n;
        double *s = rw_store_doubles(st, n), *vk = rw_store_doubles(st, n);
        if (!s || !vk) return dyn_error_set(DYN_ENOMEM, NULL, 0, "out of memory");
        if ((rc = rw_yget_doubles(sp, "s_m", RW_YREQUIRED, RW_YRANGE_ANY, 2, 100000, s, NULL))) return rc;
        if ((rc = rw_yget_doubles(sp, "v_kmh", RW_YREQUIRED, RW_YRANGE_CLOSED(0, 500), n, n, vk, NULL)))
            return rc;
        for (size_t i = 1; i < n; i++)
            if (!(s[i] > s[i - 1])) return rw_yerror(sn->items[i], "s_m: positions must be ascending");
        v->speed_profile.n = n;
        v->speed_profile.s_m = s;
        v->speed_profile.v_kmh = vk;
        v->speed_profile.k_p = 0.5;
        if ((rc = rw_yget_double(sp, "k_p_per_s", RW_YOPTIONAL, RW_YRANGE_POS, &v->speed_profile.k_p)))
            return rc;
    }
    for (int w = 0; w < DYN_VEH_NWS; w++) {
        dyn_torque *q = &v->torque[w];
        memset(q, 0, sizeof *q);
        if (!driven[w] || mode == DYN_TORQUE_NONE) continue;
        q->mode = (dyn_torque_mode)mode;
        q->torque_Nm = torque;
        q->n_tab = n_tab;
        q->s_m_tab = s_tab;
        q->torque_Nm_tab = t_tab;
        q->torque_max_Nm = tmax;
    }
    return 0;
}

static int read_wheelset_overrides(const rw_ynode *root, rw_store *st, dyn_vehicle *v)
{
    static const char *const keys[] = {"type", "tau_f_Nm", "profile", "profile_left", "profile_right", NULL};
    const rw_ynode *seq = NULL;
    int rc = rw_yget_seq(root, "wheelsets", RW_YOPTIONAL, &seq);
    if (rc || !seq) return rc;
    if (seq->n != DYN_VEH_NWS)
        return rw_yerror(seq, "wheelsets: expected %d entries (leading first), found %zu", DYN_VEH_NWS, seq->n);
    for (int w = 0; w < DYN_VEH_NWS; w++) {
        const rw_ynode *m = seq->items[w];
        if ((rc = rw_yexpect_map(m, "wheelsets entry"))) return rc;
        if ((rc = rw_ymap_check_keys(m, keys))) return rc;
        int type = (int)v->ws_type[w];
        if ((rc = rw_yget_enum(m, "type", RW_YOPTIONAL, ws_types, &type))) return rc;
        v->ws_type[w] = (dyn_wheelset_type)type;
        if ((rc = rw_yget_double(m, "tau_f_Nm", RW_YOPTIONAL, RW_YRANGE_NONNEG, &v->tau_f_Nm[w]))) return rc;
        const dyn_profile *p = NULL;
        if (rw_ymap_get(m, "profile")) {
            if ((rc = rw_store_profile(st, m, "profile", DYN_PROFILE_WHEEL, &p))) return rc;
            v->wheel_profile[w][0] = v->wheel_profile[w][1] = p;
        }
        static const char *const side_keys[2] = {"profile_left", "profile_right"};
        for (int s = 0; s < 2; s++)
            if (rw_ymap_get(m, side_keys[s])) {
                if ((rc = rw_store_profile(st, m, side_keys[s], DYN_PROFILE_WHEEL, &p))) return rc;
                v->wheel_profile[w][s] = p;
            }
    }
    return 0;
}

int rw_vehicle_read(rw_ydoc *doc, const rw_ynode *node, rw_store *st, dyn_vehicle *v)
{
    static const char *const keys[] = {"name", "carbody", "bogie", "wheelset", "geometry", "primary",
                                       "secondary", "yaw_damper", "anti_roll_bar", "wheelsets",
                                       "traction", "running_resistance", NULL};
    static const char *const ws_keys[] = {"mass_kg", "Ixx_kgm2", "Iyy_kgm2", "Izz_kgm2", "spin_inertia_kgm2",
                                          "r0_mm", "b2b_mm", "flange_back_y_mm", "gear_mass_kg",
                                          "gear_offset_y_mm", "type", "tau_f_Nm", "profile", NULL};
    static const char *const geo_keys[] = {"bogie_distance_m", "wheelbase_m", "primary_spacing_mm",
                                           "secondary_spacing_mm", "primary_height_mm",
                                           "secondary_height_mm", NULL};
    const rw_ynode *m = NULL, *ws = NULL, *geo = NULL, *sub = NULL;
    int rc;
    if ((rc = rw_input_resolve(doc, node, "vehicle", &m))) return rc;
    if ((rc = rw_ymap_check_keys(m, keys))) return rc;
    memset(v, 0, sizeof *v);
    v->b2b_mm = 1360.0;
    v->flange_back_y_mm = -70.0;
    if ((rc = rw_yget_string(m, "name", RW_YOPTIONAL, &v->name))) return rc;
    if ((rc = read_body(m, "carbody", &v->carbody, 1))) return rc;
    if ((rc = read_body(m, "bogie", &v->bogie, 1))) return rc;

    /* wheelset: body parameters + wheel geometry + type */
    if ((rc = rw_yget_map(m, "wheelset", RW_YREQUIRED, &ws))) return rc;
    if ((rc = rw_ymap_check_keys(ws, ws_keys))) return rc;
    dyn_body_param *w = &v->wheelset;
    if ((rc = rw_yget_double(ws, "mass_kg", RW_YREQUIRED, RW_YRANGE_POS, &w->mass_kg))) return rc;
    if ((rc = rw_yget_double(ws, "Ixx_kgm2", RW_YREQUIRED, RW_YRANGE_POS, &w->Ixx))) return rc;
    if ((rc = rw_yget_double(ws, "Iyy_kgm2", RW_YREQUIRED, RW_YRANGE_POS, &w->Iyy))) return rc;
    if ((rc = rw_yget_double(ws, "Izz_kgm2", RW_YREQUIRED, RW_YRANGE_POS, &w->Izz))) return rc;
    if ((rc = rw_yget_double(ws, "spin_inertia_kgm2", RW_YOPTIONAL, RW_YRANGE_POS, &v->wheelset_spin_inertia)))
        return rc;
    if ((rc = rw_yget_double(ws, "r0_mm", RW_YREQUIRED, RW_YRANGE_CLOSED(200.0, 800.0), &v->r0_mm))) return rc;
    w->h_cog_mm = v->r0_mm;
    if ((rc = rw_yget_double(ws, "b2b_mm", RW_YOPTIONAL, RW_YRANGE_CLOSED(900.0, 1700.0), &v->b2b_mm))) return rc;
    if ((rc = rw_yget_double(ws, "flange_back_y_mm", RW_YOPTIONAL, RW_YRANGE_CLOSED(-100.0, 0.0),
                             &v->flange_back_y_mm)))
        return rc;
    if ((rc = rw_yget_double(ws, "gear_mass_kg", RW_YOPTIONAL, RW_YRANGE_NONNEG, &v->gear_mass_kg))) return rc;
    if ((rc = rw_yget_double(ws, "gear_offset_y_mm", RW_YOPTIONAL, RW_YRANGE_CLOSED(-1000.0, 1000.0),
                             &v->gear_offset_y_mm)))
        return rc;
    int type = DYN_WS_CONVENTIONAL;
    double tau_f = 0.0;
    if ((rc = rw_yget_enum(ws, "type", RW_YOPTIONAL, ws_types, &type))) return rc;
    if ((rc = rw_yget_double(ws, "tau_f_Nm", RW_YOPTIONAL, RW_YRANGE_NONNEG, &tau_f))) return rc;
    for (int i = 0; i < DYN_VEH_NWS; i++) {
        v->ws_type[i] = (dyn_wheelset_type)type;
        v->tau_f_Nm[i] = tau_f;
    }
    if ((rc = rw_store_profile(st, ws, "profile", DYN_PROFILE_WHEEL, &v->wheel_default))) return rc;

    /* geometry: full distances as data sheets give them, halves inside the library */
    if ((rc = rw_yget_map(m, "geometry", RW_YREQUIRED, &geo))) return rc;
    if ((rc = rw_ymap_check_keys(geo, geo_keys))) return rc;
    double bogie_distance_m, wheelbase_m, psp, ssp;
    if ((rc = rw_yget_double(geo, "bogie_distance_m", RW_YREQUIRED, RW_YRANGE_CLOSED(1.0, 40.0), &bogie_distance_m)))
        return rc;
    if ((rc = rw_yget_double(geo, "wheelbase_m", RW_YREQUIRED, RW_YRANGE_CLOSED(1.0, 5.0), &wheelbase_m))) return rc;
    if (!(wheelbase_m < bogie_distance_m))
        return rw_yerror(rw_ymap_get(geo, "wheelbase_m"), "wheelbase_m must be smaller than bogie_distance_m");
    if ((rc = rw_yget_double(geo, "primary_spacing_mm", RW_YREQUIRED, RW_YRANGE_CLOSED(500.0, 3000.0), &psp)))
        return rc;
    if ((rc = rw_yget_double(geo, "secondary_spacing_mm", RW_YREQUIRED, RW_YRANGE_CLOSED(500.0, 3500.0), &ssp)))
        return rc;
    v->bogie_pivot_half_mm = bogie_distance_m * 500.0;
    v->half_wheelbase_mm = wheelbase_m * 500.0;
    v->primary_half_spacing_mm = psp / 2.0;
    v->secondary_half_spacing_mm = ssp / 2.0;
    if ((rc = rw_yget_double(geo, "primary_height_mm", RW_YREQUIRED, RW_YRANGE_CLOSED(0.0, 2000.0),
                             &v->primary_height_mm)))
        return rc;
    if ((rc = rw_yget_double(geo, "secondary_height_mm", RW_YREQUIRED, RW_YRANGE_CLOSED(0.0, 3000.0),
                             &v->secondary_height_mm)))
        return rc;

    if ((rc = read_spring_3d(m, "primary", &v->primary))) return rc;
    if ((rc = read_spring_3d(m, "secondary", &v->secondary))) return rc;

    if ((rc = rw_yget_map(m, "yaw_damper", RW_YOPTIONAL, &sub))) return rc;
    if (sub) {
        static const char *const yk[] = {"c_Ns_per_mm", "spacing_mm", "force_max_N", NULL};
        double sp = 0.0;
        if ((rc = rw_ymap_check_keys(sub, yk))) return rc;
        if ((rc = rw_yget_double(sub, "c_Ns_per_mm", RW_YREQUIRED, RW_YRANGE_NONNEG, &v->yaw_damper_c))) return rc;
        if ((rc = rw_yget_double(sub, "spacing_mm", RW_YREQUIRED, RW_YRANGE_CLOSED(500.0, 3500.0), &sp))) return rc;
        v->yaw_damper_half_spacing_mm = sp / 2.0;
        if ((rc = rw_yget_double(sub, "force_max_N", RW_YOPTIONAL, RW_YRANGE_NONNEG, &v->yaw_damper_force_max_N)))
            return rc;
    }
    sub = NULL;
    if ((rc = rw_yget_map(m, "anti_roll_bar", RW_YOPTIONAL, &sub))) return rc;
    if (sub) {
        static const char *const ak[] = {"k_kNm_per_rad", NULL};
        double k = 0.0;
        if ((rc = rw_ymap_check_keys(sub, ak))) return rc;
        if ((rc = rw_yget_double(sub, "k_kNm_per_rad", RW_YREQUIRED, RW_YRANGE_NONNEG, &k))) return rc;
        v->anti_roll_k = k * 1.0e6; /* kN m/rad -> N mm/rad */
    }
    if ((rc = read_wheelset_overrides(m, st, v))) return rc;

    const rw_ynode *t = rw_ymap_get(m, "traction");
    if (t && (rc = rw_traction_read(t, st, v))) return rc;

    sub = NULL;
    if ((rc = rw_yget_map(m, "running_resistance", RW_YOPTIONAL, &sub))) return rc;
    if (sub) {
        static const char *const rk[] = {"enabled", "a_N_per_kN", "b_N_s_per_kN_m", "c_N_per_wheelset",
                                         "d", "e_N_s2_per_m2", "z_body_pieces", NULL};
        dyn_resistance *r = &v->resistance;
        /* PHYSICS.md §10 values as defaults */
        *r = (dyn_resistance){1, 0.65, 0.054, 147.0, 2.7, 1.271, 1.0};
        if ((rc = rw_ymap_check_keys(sub, rk))) return rc;
        if ((rc = rw_yget_bool(sub, "enabled", RW_YOPTIONAL, &r->enabled))) return rc;
        if ((rc = rw_yget_double(sub, "a_N_per_kN", RW_YOPTIONAL, RW_YRANGE_NONNEG, &r->a))) return rc;
        if ((rc = rw_yget_double(sub, "b_N_s_per_kN_m", RW_YOPTIONAL, RW_YRANGE_NONNEG, &r->b))) return rc;
        if ((rc = rw_yget_double(sub, "c_N_per_wheelset", RW_YOPTIONAL, RW_YRANGE_NONNEG, &r->c))) return rc;
        if ((rc = rw_yget_double(sub, "d", RW_YOPTIONAL, RW_YRANGE_NONNEG, &r->d))) return rc;
        if ((rc = rw_yget_double(sub, "e_N_s2_per_m2", RW_YOPTIONAL, RW_YRANGE_NONNEG, &r->e))) return rc;
        if ((rc = rw_yget_double(sub, "z_body_pieces", RW_YOPTIONAL, RW_YRANGE_NONNEG, &r->z))) return rc;
    }
    return 0;
}
