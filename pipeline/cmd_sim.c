/* railwear sim CASE.yaml --out DIR [--json] [--start M] [--distance M]
 * One dynamics run of a case (pipeline/inputs.h); writes DIR/timeseries.csv.gz, DIR/contacts.csv.gz
 * and DIR/summary.json atomically (the directory appears complete or not at all). */
#include "cli.h"
#include "contact_geometry.h"
#include "inputs.h"
#include "output_files.h"

#include "dyn/error.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#ifndef M_PI
#define M_PI 3.14159265358979323846
#endif

static const char help[] =
    "usage: railwear sim CASE.yaml --out DIR [--json] [--start M] [--distance M]\n"
    "\n"
    "Runs the vehicle-track dynamics of one case (vehicle + track + speed + options, YAML; see\n"
    "missions/cases/*.yaml for the keys and their units) and writes into DIR:\n"
    "  timeseries.csv.gz  one row per output time: t_s, s_m, v_kmh, carbody; per wheelset k (0 leads)\n"
    "                     wsk_s_m, wsk_y_mm, wsk_aoa_mrad, wsk_sumY_N; per wheel (L/R) wskL_Y_N, _Q_N,\n"
    "                     _YQ, _y_wheel_mm, _y_rail_mm, _contact_angle_deg, _xi, _eta, _phi_per_m,\n"
    "                     _Tgamma_N, _flange; flexible track: wsk_gauge_dyn_mm, wsk_gauge_widening_mm,\n"
    "                     wskL_rail_dy_mm, wskL_rail_roll_mrad, wskL_rail_dz_mm (and R)\n"
    "  contacts.csv.gz    one row per loaded contact patch per output time (for the wear module)\n"
    "  summary.json       maxima per wheel of Y/Q, Y, Q, dQ/Q; max sum Y per wheelset; Nadal limit for\n"
    "                     the flange angle and friction in use; simulated and wall time, real-time factor\n"
    "options:\n"
    "  --out DIR       output directory (created; a previous sim output there is replaced)\n"
    "  --json          print summary.json to stdout\n"
    "  --start M       carbody start position along the track [m] (overrides start_m)\n"
    "  --distance M    run only this distance [m] from the start (shortens a case, e.g. in tests)\n"
    "exit: 0 ok, 1 runtime failure (solver), 2 bad input (message names file and line)\n";

static const char *const outputs[] = {"timeseries.csv.gz", "contacts.csv.gz", "summary.json", "contact_geometry.csv",
                                      "conicity.csv", NULL};
static const char *const side_name[2] = {"left", "right"};
static const char *const side_tag[2] = {"L", "R"};

#define MAX_COLS 256

typedef struct {
    rw_csvgz *ts, *ct;
    const rw_case *c;
    const dyn_sim *sim;
    int flex;
    int rc;
    /* extra maxima not in dyn_sim_summary */
    double max_gauge_widening_mm[DYN_VEH_NWS], max_rail_roll_rad[DYN_VEH_NWS][2];
    double max_contact_angle_rad[DYN_VEH_NWS][2];
} run_ctx;

static int add_col(const char **cols, char names[][48], size_t *n, const char *fmt, int k, const char *tag)
{
    if (*n >= MAX_COLS) return -1;
    if (tag) snprintf(names[*n], 48, fmt, k, tag);
    else snprintf(names[*n], 48, fmt, k);
    cols[*n] = names[*n];
    (*n)++;
    return 0;
}

static int open_timeseries(run_ctx *r, const char *path)
{
    static char names[MAX_COLS][48];
    const char *cols[MAX_COLS];
    size_t n = 0;
    static const char *const head[] = {"t_s", "s_m", "v_kmh", "carbody_y_mm", "carbody_roll_mrad"};
    for (size_t i = 0; i < 5; i++) {
        snprintf(names[n], 48, "%s", head[i]);
        cols[n] = names[n];
        n++;
    }
    static const char *const wsc[] = {"ws%d_s_m", "ws%d_y_mm", "ws%d_aoa_mrad", "ws%d_sumY_N"};
    static const char *const wc[] = {"ws%d%s_Y_N", "ws%d%s_Q_N", "ws%d%s_YQ", "ws%d%s_y_wheel_mm",
                                     "ws%d%s_y_rail_mm", "ws%d%s_contact_angle_deg", "ws%d%s_xi",
                                     "ws%d%s_eta", "ws%d%s_phi_per_m", "ws%d%s_Tgamma_N", "ws%d%s_flange"};
    static const char *const fwc[] = {"ws%d_gauge_dyn_mm", "ws%d_gauge_widening_mm"};
    static const char *const fc[] = {"ws%d%s_rail_dy_mm", "ws%d%s_rail_roll_mrad", "ws%d%s_rail_dz_mm"};
    for (int k = 0; k < DYN_VEH_NWS; k++) {
        for (size_t i = 0; i < 4; i++) add_col(cols, names, &n, wsc[i], k, NULL);
        for (int s = 0; s < 2; s++)
            for (size_t i = 0; i < sizeof wc / sizeof wc[0]; i++) add_col(cols, names, &n, wc[i], k, side_tag[s]);
        if (r->flex) {
            for (size_t i = 0; i < 2; i++) add_col(cols, names, &n, fwc[i], k, NULL);
            for (int s = 0; s < 2; s++)
                for (size_t i = 0; i < 3; i++) add_col(cols, names, &n, fc[i], k, side_tag[s]);
        }
    }
    return rw_csvgz_open(&r->ts, path, cols, n);
}

static const char *const contact_cols[] = {
    "t_s", "s_m", "wheelset", "side", "y_wheel_mm", "z_wheel_mm", "s_wheel_mm", "y_rail_mm", "z_rail_mm",
    "s_rail_mm", "contact_angle_rad", "rolling_radius_mm", "penetration_mm", "N_N", "a_mm", "b_mm", "p0_MPa",
    "xi", "eta", "phi_per_mm", "Fx_N", "Fy_N", "Mz_Nmm", "mu", "V_mps", "slip_power_W"};
#define N_CONTACT_COLS (sizeof contact_cols / sizeof contact_cols[0])

static int write_sample(run_ctx *r, const dyn_sim_sample *smp)
{
    rw_csvgz *w = r->ts;
    int rc = 0;
    rc |= rw_csvgz_num(w, smp->t_s);
    rc |= rw_csvgz_num(w, smp->s_m);
    rc |= rw_csvgz_num(w, smp->v_mps * 3.6);
    rc |= rw_csvgz_num(w, smp->carbody_y_mm);
    rc |= rw_csvgz_num(w, smp->carbody_roll_rad * 1e3);
    for (int k = 0; k < DYN_VEH_NWS && !rc; k++) {
        const dyn_wheelset_sample *ws = &smp->ws[k];
        rc |= rw_csvgz_num(w, smp->ws_s_m[k]);
        rc |= rw_csvgz_num(w, ws->y_mm);
        rc |= rw_csvgz_num(w, ws->yaw_rad * 1e3);
        rc |= rw_csvgz_num(w, ws->sumY_N);
        for (int s = 0; s < 2 && !rc; s++) {
            const dyn_wheel_sample *ww = &ws->w[s];
            rc |= rw_csvgz_num(w, ww->Y_N);
            rc |= rw_csvgz_num(w, ww->Q_N);
            rc |= rw_csvgz_num(w, ww->YQ);
            rc |= rw_csvgz_num(w, ww->y_wheel_mm);
            rc |= rw_csvgz_num(w, ww->y_rail_mm);
            rc |= rw_csvgz_num(w, ww->contact_angle_rad * 180.0 / M_PI);
            rc |= rw_csvgz_num(w, ww->xi);
            rc |= rw_csvgz_num(w, ww->eta);
            rc |= rw_csvgz_num(w, ww->phi * 1e3);
            rc |= rw_csvgz_num(w, ww->Tgamma_N);
            rc |= rw_csvgz_int(w, ww->flange);
            if (ww->n_contact > 0 && fabs(ww->contact_angle_rad) > r->max_contact_angle_rad[k][s])
                r->max_contact_angle_rad[k][s] = fabs(ww->contact_angle_rad);
        }
        if (r->flex && !rc) {
            dyn_track_point tp;
            double nominal = NAN;
            if (!dyn_track_model_at(dyn_sim_track(r->sim), smp->ws_s_m[k], &tp)) nominal = tp.gauge_mm;
            double widening = ws->gauge_dyn_mm - nominal;
            rc |= rw_csvgz_num(w, ws->gauge_dyn_mm);
            rc |= rw_csvgz_num(w, widening);
            if (widening > r->max_gauge_widening_mm[k]) r->max_gauge_widening_mm[k] = widening;
            for (int s = 0; s < 2 && !rc; s++) {
                rc |= rw_csvgz_num(w, ws->rail_head_dy_mm[s]);
                rc |= rw_csvgz_num(w, ws->rail_roll_rad[s] * 1e3);
                rc |= rw_csvgz_num(w, ws->rail_dz_mm[s]);
                if (fabs(ws->rail_roll_rad[s]) > r->max_rail_roll_rad[k][s])
                    r->max_rail_roll_rad[k][s] = fabs(ws->rail_roll_rad[s]);
            }
        }
    }
    if (rc) return rc < 0 ? rc : DYN_EIO;
    return rw_csvgz_end_row(w);
}

static int write_patch(run_ctx *r, const dyn_sim_patch *p)
{
    rw_csvgz *w = r->ct;
    const dyn_patch *q = &p->patch;
    int rc = 0;
    rc |= rw_csvgz_num(w, p->t_s);
    rc |= rw_csvgz_num(w, p->s_m);
    rc |= rw_csvgz_int(w, p->wheelset);
    rc |= rw_csvgz_str(w, side_tag[p->side ? 1 : 0]);
    rc |= rw_csvgz_num(w, q->geo.y_wheel);
    rc |= rw_csvgz_num(w, q->geo.z_wheel);
    rc |= rw_csvgz_num(w, q->geo.s_wheel);
    rc |= rw_csvgz_num(w, q->geo.y_rail);
    rc |= rw_csvgz_num(w, q->geo.z_rail);
    rc |= rw_csvgz_num(w, q->geo.s_rail);
    rc |= rw_csvgz_num(w, q->geo.contact_angle_rad);
    rc |= rw_csvgz_num(w, q->geo.rolling_radius_mm);
    rc |= rw_csvgz_num(w, q->penetration_mm);
    rc |= rw_csvgz_num(w, q->N);
    rc |= rw_csvgz_num(w, q->hertz.a);
    rc |= rw_csvgz_num(w, q->hertz.b);
    rc |= rw_csvgz_num(w, q->hertz.p0);
    rc |= rw_csvgz_num(w, q->xi);
    rc |= rw_csvgz_num(w, q->eta);
    rc |= rw_csvgz_num(w, q->phi);
    rc |= rw_csvgz_num(w, q->creep.Fx);
    rc |= rw_csvgz_num(w, q->creep.Fy);
    rc |= rw_csvgz_num(w, q->creep.has_mz ? q->creep.Mz : 0.0);
    rc |= rw_csvgz_num(w, q->mu);
    rc |= rw_csvgz_num(w, q->V / 1000.0);
    rc |= rw_csvgz_num(w, q->slip_power_W);
    if (rc) return rc < 0 ? rc : DYN_EIO;
    return rw_csvgz_end_row(w);
}

static int on_output(const dyn_sim_sample *sample, const dyn_sim_patch *patches, size_t n_patches, void *user)
{
    run_ctx *r = user;
    int rc = write_sample(r, sample);
    for (size_t i = 0; i < n_patches && !rc; i++) rc = write_patch(r, &patches[i]);
    if (rc) {
        r->rc = rc;
        return 1;
    }
    return 0;
}

static const char *creep_name(dyn_creep_in_loop c)
{
    switch (c) {
    case DYN_CREEP_IN_LOOP_FASTSIM: return "fastsim";
    case DYN_CREEP_IN_LOOP_LINEAR: return "linear";
    default: return "polach";
    }
}

static int build_summary(rw_json *j, const rw_case *c, const run_ctx *r, const dyn_sim_summary *s)
{
    const dyn_sim_options *o = &c->options;
    rw_json_begin_object(j);
    rw_json_key(j, "command"), rw_json_str(j, "sim");
    rw_json_key(j, "version"), rw_json_str(j, RAILWEAR_VERSION);
    rw_json_key(j, "case"), rw_json_str(j, c->name);
    rw_json_key(j, "case_file"), rw_json_str(j, c->path);
    rw_json_key(j, "vehicle"), rw_json_str(j, c->vehicle_name);
    rw_json_key(j, "track"), rw_json_str(j, c->track_name);
    rw_json_key(j, "speed_kmh"), rw_json_num(j, o->v_kmh);
    rw_json_key(j, "speed_mode"), rw_json_str(j, o->speed_mode == DYN_SPEED_FREE ? "free" : "constant");
    rw_json_key(j, "creep_model"), rw_json_str(j, creep_name(o->creep));
    rw_json_key(j, "flexible_track"), rw_json_bool(j, c->track.flex.enabled);
    rw_json_key(j, "mu"), rw_json_num(j, c->track.mu);
    rw_json_key(j, "mu_flange"), rw_json_num(j, c->mu_flange_max);
    rw_json_key(j, "irregularity_seed"), rw_json_int(j, (long long)s->irregularity_seed);
    rw_json_key(j, "sim_time_s"), rw_json_num(j, s->sim_time_s);
    rw_json_key(j, "wall_time_s"), rw_json_num(j, s->wall_time_s);
    rw_json_key(j, "real_time_factor"), rw_json_num(j, s->real_time_factor);
    rw_json_key(j, "distance_m"), rw_json_num(j, s->distance_m);
    rw_json_key(j, "n_steps"), rw_json_int(j, s->n_steps);
    rw_json_key(j, "n_rhs"), rw_json_int(j, s->n_rhs);
    rw_json_key(j, "n_samples"), rw_json_int(j, (long long)s->n_samples);
    rw_json_key(j, "n_patches"), rw_json_int(j, (long long)s->n_patches);
    rw_json_key(j, "n_contact_tables"), rw_json_int(j, (long long)s->n_contact_tables);
    rw_json_key(j, "table_build_s"), rw_json_num(j, s->table_build_s);
    double max_yq = 0, max_sumy = 0, nadal_min = INFINITY;
    for (int k = 0; k < DYN_VEH_NWS; k++) {
        if (s->max_sumY_N[k] > max_sumy) max_sumy = s->max_sumY_N[k];
        for (int d = 0; d < 2; d++) {
            if (s->max_YQ[k][d] > max_yq) max_yq = s->max_YQ[k][d];
            if (s->nadal_limit[k][d] < nadal_min) nadal_min = s->nadal_limit[k][d];
        }
    }
    rw_json_key(j, "max_YQ"), rw_json_num(j, max_yq);
    rw_json_key(j, "max_sumY_N"), rw_json_num(j, max_sumy);
    rw_json_key(j, "nadal_limit"), rw_json_num(j, nadal_min);
    rw_json_key(j, "wheels");
    rw_json_begin_array(j);
    for (int k = 0; k < DYN_VEH_NWS; k++)
        for (int d = 0; d < 2; d++) {
            rw_json_begin_object(j);
            rw_json_key(j, "wheelset"), rw_json_int(j, k);
            rw_json_key(j, "side"), rw_json_str(j, side_name[d]);
            rw_json_key(j, "max_YQ"), rw_json_num(j, s->max_YQ[k][d]);
            rw_json_key(j, "max_Y_N"), rw_json_num(j, s->max_Y_N[k][d]);
            rw_json_key(j, "max_Q_N"), rw_json_num(j, s->max_Q_N[k][d]);
            rw_json_key(j, "max_dQQ"), rw_json_num(j, s->max_dQQ[k][d]);
            rw_json_key(j, "Q_static_N"), rw_json_num(j, s->Q_static_N[k][d]);
            rw_json_key(j, "flange_angle_deg"), rw_json_num(j, s->flange_angle_rad[k][d] * 180.0 / M_PI);
            rw_json_key(j, "nadal_limit"), rw_json_num(j, s->nadal_limit[k][d]);
            rw_json_key(j, "max_contact_angle_deg"), rw_json_num(j, r->max_contact_angle_rad[k][d] * 180.0 / M_PI);
            if (r->flex) {
                rw_json_key(j, "max_rail_roll_mrad"), rw_json_num(j, r->max_rail_roll_rad[k][d] * 1e3);
            }
            rw_json_end_object(j);
        }
    rw_json_end_array(j);
    rw_json_key(j, "wheelsets");
    rw_json_begin_array(j);
    for (int k = 0; k < DYN_VEH_NWS; k++) {
        rw_json_begin_object(j);
        rw_json_key(j, "wheelset"), rw_json_int(j, k);
        rw_json_key(j, "max_sumY_N"), rw_json_num(j, s->max_sumY_N[k]);
        if (r->flex) {
            rw_json_key(j, "max_gauge_widening_mm"), rw_json_num(j, r->max_gauge_widening_mm[k]);
        }
        rw_json_end_object(j);
    }
    rw_json_end_array(j);
    rw_json_end_object(j);
    return rw_json_error(j);
}

/* Extreme but legal inputs stop the solver with CVODE's own words; say what the user can change
 * (found with tests/cli/extreme_inputs.sh: 0.5 km/h with 0.5 m output intervals exceeds the step
 * budget of one interval; mu = 0.6 on R 100 m needs a tighter tolerance). */
static void solver_hint(const char *msg, const rw_case *c)
{
    if (strstr(msg, "CV_TOO_MUCH_WORK"))
        fprintf(stderr, "railwear sim: hint: more than solver.max_steps (%ld) solver steps in one output interval; "
                "at low speed an output interval in metres is long in time: shorten output.interval_m / "
                "interval_s or raise solver.max_steps\n", c->options.max_steps > 0 ? c->options.max_steps : 20000L);
    else if (strstr(msg, "CV_CONV_FAILURE") || strstr(msg, "CV_ERR_FAILURE"))
        fprintf(stderr, "railwear sim: hint: the solver did not converge (rtol %g); if no wheel climbed its rail, "
                "a tighter solver.rtol (e.g. rtol/5) usually gets through (railwear campaign retries so)\n",
                c->options.rtol);
}

/* Contact geometry and conicity of the leading wheelset on the track's default rails (the report's
 * contact plots). */
static int write_contact_geometry(const rw_case *c, rw_outdir *od)
{
    const dyn_track *t = &c->track;
    if (t->n_rail_profiles == 0) return 0;
    dyn_profile *rail[2] = {NULL, NULL};
    int rc = 0;
    for (int s = 0; rc == 0 && s < 2; s++) {
        int k = t->default_rail[s];
        if (k < 0 || (size_t)k >= t->n_rail_profiles) k = 0;
        rc = rw_mounted_rail(t->rail_profiles[k], t->inclination_rad, &rail[s]);
    }
    const dyn_vehicle *v = &c->vehicle;
    rw_geometry_set set = {"leading wheelset",
                           {v->wheel_profile[0][0] ? v->wheel_profile[0][0] : v->wheel_default,
                            v->wheel_profile[0][1] ? v->wheel_profile[0][1] : v->wheel_default},
                           {rail[0], rail[1]}};
    dyn_track_geom g = rw_vehicle_track_geom(&c->vehicle, t->gauge_mm);
    char gpath[4400];
    if (rc == 0) {
        snprintf(gpath, sizeof gpath, "%s", rw_outdir_path(od, "contact_geometry.csv"));
        rc = rw_contact_geometry_write(gpath, rw_outdir_path(od, "conicity.csv"), &set, 1, &g);
    }
    dyn_profile_free(rail[0]), dyn_profile_free(rail[1]);
    return rc;
}

static int run_case(rw_case *c, const char *out_dir, int json)
{
    dyn_sim *sim = NULL;
    c->options.record_samples = 0; /* streamed to the files by the callback */
    c->options.record_patches = 0;
    int rc = dyn_sim_create(&sim, &c->vehicle, &c->track, &c->options);
    if (rc) {
        fprintf(stderr, "railwear sim: %s: %s\n", c->path, dyn_error_message());
        return rw_exit_code(rc);
    }
    rw_outdir *od = NULL;
    if ((rc = rw_outdir_begin(&od, out_dir, outputs))) {
        dyn_sim_free(sim);
        return rw_report_error("sim", rc);
    }
    run_ctx r = {0};
    r.c = c;
    r.sim = sim;
    r.flex = c->track.flex.enabled;
    rc = open_timeseries(&r, rw_outdir_path(od, "timeseries.csv.gz"));
    if (!rc) rc = rw_csvgz_open(&r.ct, rw_outdir_path(od, "contacts.csv.gz"), contact_cols, N_CONTACT_COLS);
    if (!rc) {
        rc = dyn_sim_run(sim, on_output, &r);
        if (!rc && r.rc) rc = r.rc;
    }
    rw_json *j = NULL;
    if (!rc) rc = rw_csvgz_close(r.ts, 1);
    else rw_csvgz_close(r.ts, 0);
    r.ts = NULL;
    if (!rc) rc = rw_csvgz_close(r.ct, 1);
    else rw_csvgz_close(r.ct, 0);
    r.ct = NULL;
    if (!rc) rc = rw_json_create(&j);
    if (!rc) {
        build_summary(j, c, &r, dyn_sim_get_summary(sim));
        rc = write_contact_geometry(c, od);
        if (!rc) rc = rw_json_write_file(j, rw_outdir_path(od, "summary.json"), 0); /* names the file on a refusal */
    }
    size_t len = 0;
    const char *text = j ? rw_json_text(j, &len) : "";
    int rc2 = rw_outdir_end(od, rc == 0);
    if (!rc) rc = rc2;
    if (!rc && json) fwrite(text, 1, len, stdout);
    rw_json_free(j);
    dyn_sim_free(sim);
    if (rc) {
        fprintf(stderr, "railwear sim: %s\n", dyn_error_message());
        solver_hint(dyn_error_message(), c);
        return rc == DYN_EINPUT ? RW_EXIT_INPUT : RW_EXIT_RUNTIME;
    }
    return 0;
}

int rw_cmd_sim(int argc, char **argv)
{
    if (rw_wants_help(argc, argv)) {
        fputs(help, stdout);
        return 0;
    }
    const char *case_file = NULL, *out_dir = NULL;
    int json = 0;
    double start = NAN, distance = NAN;
    for (int i = 1; i < argc; i++) {
        if (!strcmp(argv[i], "--json")) json = 1;
        else if (!strcmp(argv[i], "--out")) {
            if (++i >= argc) return rw_usage_error("sim", "--out needs a directory");
            out_dir = argv[i];
        } else if (!strcmp(argv[i], "--start") || !strcmp(argv[i], "--distance")) {
            double *dst = argv[i][2] == 's' ? &start : &distance;
            if (i + 1 >= argc || rw_parse_double(argv[i + 1], dst) || (dst == &distance && !(*dst > 0)))
                return rw_usage_error("sim", "%s needs a number of metres%s", argv[i],
                                      dst == &distance ? " > 0" : "");
            i++;
        } else if (argv[i][0] == '-')
            return rw_usage_error("sim", "unknown option '%s' (see railwear sim --help)", argv[i]);
        else if (!case_file) case_file = argv[i];
        else return rw_usage_error("sim", "more than one case file ('%s')", argv[i]);
    }
    if (!case_file) return rw_usage_error("sim", "no case file (usage: railwear sim CASE.yaml --out DIR)");
    if (!out_dir) return rw_usage_error("sim", "--out DIR is required");

    rw_case *c = NULL;
    int rc = rw_case_load(&c, case_file);
    if (rc) return rw_report_error("sim", rc);
    dyn_sim_options *o = &c->options;
    double half_len_m = (c->vehicle.bogie_pivot_half_mm + c->vehicle.half_wheelbase_mm) / 1000.0;
    double L = 0.0;
    for (size_t i = 0; i < c->track.n_sections; i++) L += c->track.sections[i].length_m;
    double s0 = c->track.s_start_m + half_len_m + 1.0, s1 = c->track.s_start_m + L - half_len_m - 1.0;
    if (!isnan(start)) {
        if (start < s0 || start >= s1) {
            rw_case_free(c);
            return rw_usage_error("sim", "--start %g: the vehicle must start within [%g, %g) m", start, s0, s1);
        }
        o->s_start_m = start;
    }
    if (!isnan(distance)) {
        double from = isnan(o->s_start_m) ? s0 : o->s_start_m;
        double end = from + distance;
        if (!isnan(o->s_end_m) && o->s_end_m < end) end = o->s_end_m;
        o->s_end_m = end < s1 ? end : s1;
    }
    rc = run_case(c, out_dir, json);
    rw_case_free(c);
    return rc;
}
