/* Case YAML → vehicle + track + dyn_sim_options (see inputs.h; keys documented in
 * missions/cases/metro-r100.yaml). */
#include "inputs.h"

#include "dyn/error.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

#ifndef M_PI
#define M_PI 3.14159265358979323846
#endif

static int read_output(const rw_ynode *m, dyn_sim_options *o)
{
    static const char *const keys[] = {"interval_s", "interval_m", "samples", "patches", NULL};
    int rc;
    if ((rc = rw_yexpect_map(m, "output"))) return rc;
    if ((rc = rw_ymap_check_keys(m, keys))) return rc;
    if (rw_ymap_get(m, "interval_s") && rw_ymap_get(m, "interval_m"))
        return rw_yerror(m, "output: give interval_s or interval_m, not both");
    if ((rc = rw_yget_double(m, "interval_s", RW_YOPTIONAL, RW_YRANGE_CLOSED(1e-5, 100.0), &o->dt_out_s))) return rc;
    if ((rc = rw_yget_double(m, "interval_m", RW_YOPTIONAL, RW_YRANGE_CLOSED(1e-3, 1000.0), &o->ds_out_m))) return rc;
    if ((rc = rw_yget_bool(m, "samples", RW_YOPTIONAL, &o->record_samples))) return rc;
    return rw_yget_bool(m, "patches", RW_YOPTIONAL, &o->record_patches);
}

static int read_solver(const rw_ynode *m, dyn_sim_options *o)
{
    static const char *const keys[] = {"rtol", "atol_mm", "h_max_s", "max_order", "jacobian", "max_steps",
                                       "newton_conv_coef", NULL};
    static const char *const jac[] = {"dense", "band", "sparse", NULL}; /* dyn_jacobian_mode order */
    int rc, j = (int)o->jacobian;
    long order = o->max_order;
    if ((rc = rw_yexpect_map(m, "solver"))) return rc;
    if ((rc = rw_ymap_check_keys(m, keys))) return rc;
    if ((rc = rw_yget_double(m, "rtol", RW_YOPTIONAL, RW_YRANGE_CLOSED(1e-10, 1e-1), &o->rtol))) return rc;
    if ((rc = rw_yget_double(m, "atol_mm", RW_YOPTIONAL, RW_YRANGE_CLOSED(1e-10, 1.0), &o->atol_mm))) return rc;
    if ((rc = rw_yget_double(m, "h_max_s", RW_YOPTIONAL, RW_YRANGE_NONNEG, &o->h_max_s))) return rc;
    if ((rc = rw_yget_long(m, "max_order", RW_YOPTIONAL, 1, 5, &order))) return rc;
    o->max_order = (int)order;
    if ((rc = rw_yget_double(m, "newton_conv_coef", RW_YOPTIONAL, RW_YRANGE_CLOSED(1e-3, 1.0), &o->newton_conv_coef)))
        return rc;
    if ((rc = rw_yget_enum(m, "jacobian", RW_YOPTIONAL, jac, &j))) return rc;
    o->jacobian = (dyn_jacobian_mode)j;
    return rw_yget_long(m, "max_steps", RW_YOPTIONAL, 10, 100000000L, &o->max_steps);
}

static int read_contact(const rw_ynode *m, dyn_sim_options *o)
{
    static const char *const keys[] = {"creep_model", "fastsim_grid", "E_MPa", "nu", "G_MPa", "flange_angle_deg",
                                       "table_y_max_mm", "table_step_mm", "table_gap_max_mm", "damping_s", "normal_law",
                                       NULL};
    /* order of dyn_creep_in_loop */
    static const char *const creep[] = {"polach", "fastsim", "linear", NULL};
    int rc, c = (int)o->creep;
    if ((rc = rw_yexpect_map(m, "contact"))) return rc;
    if ((rc = rw_ymap_check_keys(m, keys))) return rc;
    if ((rc = rw_yget_enum(m, "creep_model", RW_YOPTIONAL, creep, &c))) return rc;
    o->creep = (dyn_creep_in_loop)c;
    static const char *const laws[] = {"zones", "strips", NULL}; /* order of dyn_normal_law */
    int nl = (int)o->normal_law;
    if ((rc = rw_yget_enum(m, "normal_law", RW_YOPTIONAL, laws, &nl))) return rc;
    o->normal_law = (dyn_normal_law)nl;
    double grid[2] = {o->fastsim_nx, o->fastsim_ny};
    if ((rc = rw_yget_doubles(m, "fastsim_grid", RW_YOPTIONAL, RW_YRANGE_CLOSED(2, 100), 2, 2, grid, NULL)))
        return rc;
    if (grid[0] != floor(grid[0]) || grid[1] != floor(grid[1]))
        return rw_yerror(rw_ymap_get(m, "fastsim_grid"), "fastsim_grid: two integers [nx, ny]");
    o->fastsim_nx = (int)grid[0];
    o->fastsim_ny = (int)grid[1];
    dyn_contact_material *mat = &o->material;
    if ((rc = rw_yget_double(m, "E_MPa", RW_YOPTIONAL, RW_YRANGE_CLOSED(1e3, 1e6), &mat->E_mm))) return rc;
    if ((rc = rw_yget_double(m, "nu", RW_YOPTIONAL, RW_YRANGE_CLOSED(0.0, 0.5), &mat->nu))) return rc;
    if ((rc = rw_yget_double(m, "G_MPa", RW_YOPTIONAL, RW_YRANGE_CLOSED(1e3, 1e6), &mat->G))) return rc;
    double fa = NAN;
    if ((rc = rw_yget_double(m, "flange_angle_deg", RW_YOPTIONAL, RW_YRANGE_CLOSED(5.0, 85.0), &fa))) return rc;
    if (!isnan(fa)) mat->flange_angle_rad = fa * M_PI / 180.0;
    if ((rc = rw_yget_double(m, "table_y_max_mm", RW_YOPTIONAL, RW_YRANGE_CLOSED(2.0, 40.0), &o->table_y_max_mm)))
        return rc;
    if ((rc = rw_yget_double(m, "table_step_mm", RW_YOPTIONAL, RW_YRANGE_CLOSED(0.005, 2.0), &o->table_step_mm)))
        return rc;
    if ((rc = rw_yget_double(m, "table_gap_max_mm", RW_YOPTIONAL, RW_YRANGE_CLOSED(0.1, 20.0), &o->table_gap_max_mm)))
        return rc;
    return rw_yget_double(m, "damping_s", RW_YOPTIONAL, RW_YRANGE_CLOSED(0.0, 1e-2), &o->contact_damping);
}

static int read_initial(const rw_ynode *m, dyn_sim_options *o)
{
    static const char *const keys[] = {"ws_y_mm", "ws_yaw_rad", "body_y_mm", NULL};
    int rc;
    if ((rc = rw_yexpect_map(m, "initial"))) return rc;
    if ((rc = rw_ymap_check_keys(m, keys))) return rc;
    if ((rc = rw_yget_doubles(m, "ws_y_mm", RW_YOPTIONAL, RW_YRANGE_CLOSED(-20, 20), DYN_VEH_NWS, DYN_VEH_NWS,
                              o->init_ws_y_mm, NULL)))
        return rc;
    if ((rc = rw_yget_doubles(m, "ws_yaw_rad", RW_YOPTIONAL, RW_YRANGE_CLOSED(-0.05, 0.05), DYN_VEH_NWS,
                              DYN_VEH_NWS, o->init_ws_yaw_rad, NULL)))
        return rc;
    return rw_yget_double(m, "body_y_mm", RW_YOPTIONAL, RW_YRANGE_CLOSED(-50, 50), &o->init_body_y_mm);
}

static double track_length_m(const dyn_track *t)
{
    double L = 0.0;
    for (size_t i = 0; i < t->n_sections; i++) L += t->sections[i].length_m;
    return L;
}

static int read_case(rw_case *c, const rw_ynode *root)
{
    static const char *const keys[] = {"name", "vehicle", "track", "speed_kmh", "speed_mode", "start_m", "end_m",
                                       "distance_m", "duration_s", "output", "solver", "contact", "friction",
                                       "flexible_track", "traction", "seed", "initial", "gravity_mps2", NULL};
    static const char *const speed_modes[] = {"constant", "free", NULL};
    int rc;
    if ((rc = rw_yexpect_map(root, "case"))) return rc;
    if ((rc = rw_ymap_check_keys(root, keys))) return rc;
    if ((rc = rw_yget_string(root, "name", RW_YOPTIONAL, &c->name))) return rc;

    const rw_ynode *vn = rw_ymap_get(root, "vehicle"), *tn = rw_ymap_get(root, "track");
    if (!vn) return rw_yerror(root, "missing required key 'vehicle'");
    if (!tn) return rw_yerror(root, "missing required key 'track'");
    if ((rc = rw_vehicle_read(c->doc, vn, &c->store, &c->vehicle))) return rc;
    if ((rc = rw_track_read(c->doc, tn, &c->store, &c->track))) return rc;
    c->vehicle_name = c->vehicle.name ? c->vehicle.name : (vn->kind == RW_YNODE_SCALAR ? vn->text : "vehicle");
    const rw_ynode *tm = NULL;
    if ((rc = rw_input_resolve(c->doc, tn, "track", &tm))) return rc;
    c->track_name = tn->kind == RW_YNODE_SCALAR ? tn->text : "track";
    if ((rc = rw_yget_string(tm, "name", RW_YOPTIONAL, &c->track_name))) return rc;

    dyn_sim_options *o = &c->options;
    *o = (dyn_sim_options)DYN_SIM_OPTIONS_INIT;
    if ((rc = rw_yget_double(root, "speed_kmh", RW_YREQUIRED, RW_YRANGE_CLOSED(0.0, 500.0), &o->v_kmh))) return rc;
    if (!(o->v_kmh > 0)) /* "zero speed": its own message, the range text would read oddly */
        return rw_yerror(rw_ymap_get(root, "speed_kmh"), "speed_kmh must be > 0 (found %g)", o->v_kmh);
    int sm = 0;
    if ((rc = rw_yget_enum(root, "speed_mode", RW_YOPTIONAL, speed_modes, &sm))) return rc;
    o->speed_mode = (dyn_speed_mode)sm;

    /* run extent: start/end along the track (carbody centre), or start + distance, and a time limit */
    double L = track_length_m(&c->track), s0 = c->track.s_start_m, s1 = s0 + L;
    double half_len_m = (c->vehicle.bogie_pivot_half_mm + c->vehicle.half_wheelbase_mm) / 1000.0;
    if ((rc = rw_yget_double(root, "start_m", RW_YOPTIONAL, RW_YRANGE_CLOSED(s0, s1), &o->s_start_m))) return rc;
    if ((rc = rw_yget_double(root, "end_m", RW_YOPTIONAL, RW_YRANGE_CLOSED(s0, s1), &o->s_end_m))) return rc;
    double dist = NAN;
    if ((rc = rw_yget_double(root, "distance_m", RW_YOPTIONAL, RW_YRANGE_POS, &dist))) return rc;
    if (!isnan(dist)) {
        if (rw_ymap_get(root, "end_m")) return rw_yerror(root, "give end_m or distance_m, not both");
        if (isnan(o->s_start_m)) o->s_start_m = s0 + half_len_m + 1.0; /* the library's default start */
        o->s_end_m = o->s_start_m + dist;
        if (o->s_end_m > s1 - half_len_m)
            return rw_yerror(rw_ymap_get(root, "distance_m"), "distance_m = %g runs the vehicle off the track "
                             "(track length %g m, vehicle half length %g m)", dist, L, half_len_m);
    }
    double start = isnan(o->s_start_m) ? s0 + half_len_m + 1.0 : o->s_start_m;
    double end = isnan(o->s_end_m) ? s1 - half_len_m - 1.0 : o->s_end_m;
    if (!(end > start))
        return rw_yerror(root, "the run is empty: start %g m, end %g m (track %g m long, vehicle half length %g m)",
                         start, end, L, half_len_m);
    if ((rc = rw_yget_double(root, "duration_s", RW_YOPTIONAL, RW_YRANGE_POS, &o->t_max_s))) return rc;

    const rw_ynode *sub;
    if ((sub = rw_ymap_get(root, "output")) && (rc = read_output(sub, o))) return rc;
    if ((sub = rw_ymap_get(root, "solver")) && (rc = read_solver(sub, o))) return rc;
    if ((sub = rw_ymap_get(root, "contact")) && (rc = read_contact(sub, o))) return rc;
    if ((sub = rw_ymap_get(root, "initial")) && (rc = read_initial(sub, o))) return rc;
    if ((sub = rw_ymap_get(root, "friction")) && (rc = rw_friction_read(sub, &c->track.mu, &c->track.mu_flange)))
        return rc;
    if ((sub = rw_ymap_get(root, "flexible_track"))) {
        c->track.flex.enabled = 1; /* a flexible_track block switches it on unless it says enabled: false */
        if ((rc = rw_flex_read(sub, &c->track.flex))) return rc;
    }
    if ((sub = rw_ymap_get(root, "traction")) && (rc = rw_traction_read(sub, &c->store, &c->vehicle))) return rc;
    if ((rc = rw_yget_double(root, "gravity_mps2", RW_YOPTIONAL, RW_YRANGE_CLOSED(1.0, 20.0), &o->gravity)))
        return rc;
    long seed = 0;
    if ((rc = rw_yget_long(root, "seed", RW_YOPTIONAL, 0, 0x7fffffffL, &seed))) return rc;
    if (rw_ymap_get(root, "seed")) {
        /* one seed for the case: irregularities use it, the inclination process the next value */
        c->seed = (unsigned long long)seed;
        c->seed_given = 1;
        c->track.irregularity.seed = (uint64_t)seed;
        c->track.inclination_process.seed = (uint64_t)seed + 1u;
    }
    if (o->speed_mode == DYN_SPEED_FREE || c->vehicle.speed_profile.n) {
        for (int w = 0; w < DYN_VEH_NWS; w++)
            if (c->vehicle.torque[w].mode == DYN_TORQUE_SPEED && o->speed_mode != DYN_SPEED_FREE)
                return rw_yerror(root, "traction mode speed needs speed_mode: free");
    }
    /* largest flange friction anywhere on the track (for the Nadal limit) */
    double muf = c->track.mu_flange;
    for (size_t i = 0; i < c->track.n_sections; i++)
        if (!isnan(c->track.sections[i].mu_flange) && c->track.sections[i].mu_flange > muf)
            muf = c->track.sections[i].mu_flange;
    c->mu_flange_max = muf;
    return 0;
}

int rw_case_load(rw_case **out, const char *path)
{
    *out = NULL;
    rw_case *c = calloc(1, sizeof *c);
    if (!c) return dyn_error_set(DYN_ENOMEM, NULL, 0, "out of memory");
    c->path = path;
    int rc = rw_ydoc_load(&c->doc, path);
    if (!rc) {
        const rw_ynode *root = rw_ydoc_root(c->doc);
        if (!root) rc = dyn_error_set(DYN_EINPUT, path, 0, "empty case file");
        else rc = read_case(c, root);
    }
    if (rc) {
        rw_case_free(c);
        return rc;
    }
    if (!c->name) {
        const char *slash = strrchr(path, '/');
        c->name = slash ? slash + 1 : path;
    }
    *out = c;
    return 0;
}

void rw_case_free(rw_case *c)
{
    if (!c) return;
    rw_store_free(&c->store);
    rw_ydoc_free(c->doc);
    free(c);
}
