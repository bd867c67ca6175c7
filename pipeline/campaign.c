/* The wear campaign loop (see campaign.h). */
#include "campaign.h"

#include "case_queue.h"
#include "checkpoint.h"
#include "contact_geometry.h"
#include "dyn/error.h"
#include "dyn/profile_io.h"
#include "output_files.h"
#include "wear/interval.h"
#include "wear/measure.h"
#include "wear/patchwear.h"
#include "wear/profile_update.h"
#include "wear/version.h"
#include "wear/wearlaw.h"
#include "wear/wearstep.h"

#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <time.h>
#include <unistd.h>

#ifdef _OPENMP
#include <omp.h>
#endif
#ifdef RW_HAVE_MPI
#include <mpi.h>
#endif

#define DIST_DS_MM 0.2 /* cell width of the depth distributions along the profiles */

static const char *const side_name[2] = {"left", "right"};

typedef struct {
    dyn_profile *wheel[DYN_VEH_NWS][2];
    size_t n_rails;              /* 2 per curve class: [2k] outer (left on tangent), [2k+1] inner */
    dyn_profile *rail[RW_CKPT_MAX_RAILS];
} profiles_t;

/* (STAT_WALL_S: the dynamics; STAT_CASE_S: the whole case with its wear, the queue's cost) */
enum { STAT_STEPS, STAT_RHS, STAT_JAC_RHS, STAT_SIM_S, STAT_WALL_S, STAT_CASE_S, CASE_NSTATS };

/* Wear of one case on the current profiles (grids of the current profiles). */
typedef struct {
    wear_dist *wheel[DYN_VEH_NWS][2];
    wear_dist *rail[2]; /* the case class's outer, inner */
    int rc;
    int retries; /* solver retries the case needed (0, 1, 2) */
    /* what the dynamics cost (stepNNNN_cases.csv): the last attempt's solver steps, right-hand sides
     * (CVODE's and the Jacobians'), simulated time; the wall time of all attempts */
    double stats[CASE_NSTATS];
    char msg[1024];
} case_result;

static double now_s(void)
{
    struct timespec t;
    clock_gettime(CLOCK_MONOTONIC, &t);
    return (double)t.tv_sec + 1e-9 * (double)t.tv_nsec;
}

static void profiles_free(profiles_t *p)
{
    for (int k = 0; k < DYN_VEH_NWS; k++)
        for (int s = 0; s < 2; s++) dyn_profile_free(p->wheel[k][s]);
    for (size_t i = 0; i < p->n_rails; i++) dyn_profile_free(p->rail[i]);
    memset(p, 0, sizeof *p);
}

static void case_result_free(case_result *r)
{
    for (int k = 0; k < DYN_VEH_NWS; k++)
        for (int s = 0; s < 2; s++) wear_dist_free(r->wheel[k][s]);
    wear_dist_free(r->rail[0]);
    wear_dist_free(r->rail[1]);
}

/* Rail index (into profiles_t.rail) for a case's side: right-hand curves (radius > 0) have the outer
 * rail on the left (dyn/track.h). */
static size_t rail_index(const rw_case_spec *c, int side)
{
    int inner = c->radius_m > 0 ? side == 1 : c->radius_m < 0 ? side == 0 : side == 1;
    return 2 * (size_t)c->cls + (size_t)inner;
}

/* Is track position s of a case inside its wheel-wear window (whole curve zone incl. transitions) or
 * its rail-wear window (curve body)? Tangent classes and routes count everywhere. */
static void windows(const rw_case_spec *c, const dyn_track_model *tm, double s, int *wheel_in, int *rail_in)
{
    if (c->radius_m == 0 || c->cls < 0) {
        *wheel_in = *rail_in = 1;
        return;
    }
    dyn_track_point pt;
    dyn_track_model_at(tm, s, &pt);
    *wheel_in = pt.zone != DYN_ZONE_TANGENT;
    *rail_in = pt.zone == DYN_ZONE_CURVE;
}

/* Creates and runs one dynamics run (with the test hook's failure if fault_s_m is finite). */
static int run_dynamics(dyn_sim **sim, const dyn_vehicle *veh, const dyn_track *track, const dyn_sim_options *so,
                        double fault_s_m)
{
    int rc = dyn_sim_create(sim, veh, track, so);
    if (rc == 0 && isfinite(fault_s_m)) rc = dyn_sim_inject_failure(*sim, fault_s_m);
    if (rc == 0) rc = dyn_sim_run(*sim, NULL, NULL);
    return rc;
}

/* Runs one case's dynamics and turns its contact patches into depth distributions. */
static void run_case(const rw_mission *m, const rw_case_spec *c, const profiles_t *pr, const wear_law *law,
                     dyn_table_cache *tables, double fault_s_m, case_result *out)
{
    memset(out, 0, sizeof *out);
    rw_store st = {0};
    dyn_sim *sim = NULL;
    dyn_vehicle veh = m->vehicle;
    for (int k = 0; k < DYN_VEH_NWS; k++) {
        veh.wheel_profile[k][0] = pr->wheel[k][0];
        veh.wheel_profile[k][1] = pr->wheel[k][1];
        if (c->torque_Nm != 0) {
            veh.torque[k].mode = DYN_TORQUE_CONSTANT;
            veh.torque[k].torque_Nm = c->torque_Nm;
        }
    }
    const dyn_profile *rl = m->is_route ? NULL : pr->rail[rail_index(c, 0)];
    const dyn_profile *rr = m->is_route ? NULL : pr->rail[rail_index(c, 1)];
    dyn_track track;
    int rc = rw_case_track(m, c, rl, rr, &st, &track);
    dyn_sim_options so = m->sim;
    so.v_kmh = c->speed_kmh;
    so.record_patches = 1;
    so.record_samples = 1;
    so.table_cache = tables; /* the cases of a step share their contact tables */
    double wall0 = now_s();
    if (rc == 0) rc = run_dynamics(&sim, &veh, &track, &so, fault_s_m);
    /* Flange contact on worn profiles makes the Newton iteration of a step diverge now and then
     * (CV_CONV_FAILURE; the mountain line at 1 750 km). Before giving up, the case is run again with
     * more Newton iterations per step and CVODE's strict convergence test (coefficient 0.1, in case the
     * mission loosened it: 1 can accept an iterate that then diverges), then also 5x tighter
     * tolerances (both: with the missions' rtol of 1e-6 the absolute one sets the step): the first
     * attempt stays the model of record, the retries are deterministic, and their count is reported. */
    for (int attempt = 1; rc == DYN_ENUMERIC && attempt <= 2; attempt++) {
        char first[512];
        snprintf(first, sizeof first, "%s", dyn_error_message());
        dyn_sim_free(sim);
        sim = NULL;
        so.max_nonlin_iters = 6;
        so.newton_conv_coef = DYN_NEWTON_COEF_STRICT;
        if (attempt == 2) so.rtol = m->sim.rtol / 5, so.atol_mm = m->sim.atol_mm / 5;
        out->retries = attempt;
        rc = run_dynamics(&sim, &veh, &track, &so, fault_s_m);
        if (rc == DYN_ENUMERIC && attempt == 2)
            rc = dyn_error_set(DYN_ENUMERIC, NULL, 0, "%s (also with 6 Newton iterations per step, Newton coefficient %g, "
                               "rtol %g and atol %g mm)", first, DYN_NEWTON_COEF_STRICT, so.rtol, so.atol_mm);
    }
    if (sim) {
        const dyn_sim_summary *su = dyn_sim_get_summary(sim);
        out->stats[STAT_STEPS] = (double)su->n_steps, out->stats[STAT_RHS] = (double)su->n_rhs;
        out->stats[STAT_JAC_RHS] = (double)su->n_jac_rhs, out->stats[STAT_SIM_S] = su->sim_time_s;
    }
    out->stats[STAT_WALL_S] = now_s() - wall0;
    for (int k = 0; rc == 0 && k < DYN_VEH_NWS; k++)
        for (int s = 0; rc == 0 && s < 2; s++) rc = wear_dist_create(&out->wheel[k][s], pr->wheel[k][s], DIST_DS_MM);
    for (int s = 0; rc == 0 && s < 2 && !m->is_route; s++)
        rc = wear_dist_create(&out->rail[s], pr->rail[2 * (size_t)c->cls + (size_t)s], DIST_DS_MM);
    if (rc == 0) {
        const dyn_track_model *tm = dyn_sim_track(sim);
        size_t ns = 0, np = 0;
        const dyn_sim_sample *smp = dyn_sim_samples(sim, &ns);
        const dyn_sim_patch *pat = dyn_sim_patches(sim, &np);
        /* samples of each wheelset inside the windows: the averaging denominators */
        double nw[DYN_VEH_NWS] = {0}, nr_axles = 0;
        for (size_t i = 0; i < ns; i++)
            for (int k = 0; k < DYN_VEH_NWS; k++) {
                int wi, ri;
                windows(c, tm, smp[i].ws_s_m[k], &wi, &ri);
                nw[k] += wi, nr_axles += ri;
            }
        const rw_curve_class *cl = c->cls >= 0 ? &m->classes[c->cls] : NULL;
        double passages_per_km = wear_axles_per_mgt(m->axle_load_N) * m->mgt_per_1000km / 1000.0;
        double rail_w = cl && cl->share > 0 && nr_axles > 0 ? (c->weight / cl->share) * passages_per_km / nr_axles : 0;
        wear_law_params prm = WEAR_LAW_PARAMS_INIT;
        wear_patch_opts po = WEAR_PATCH_OPTS_INIT;
        po.nx = po.ny = 10;
        for (size_t i = 0; rc == 0 && i < np; i++) {
            const dyn_sim_patch *p = &pat[i];
            int wi, ri;
            windows(c, tm, p->s_m, &wi, &ri);
            if (!wi && !ri) continue;
            wear_patch_result wr;
            if ((rc = wear_patch_compute(law, &prm, &po, &p->patch, &so.material, &wr))) break;
            if (wi && nw[p->wheelset] > 0)
                rc = wear_dist_add_wheel(out->wheel[p->wheelset][p->side], &p->patch, p->side, &wr,
                                         c->weight / nw[p->wheelset]);
            if (rc == 0 && ri && rail_w > 0 && !m->is_route) {
                int inner = rail_index(c, p->side) % 2;
                rc = wear_dist_add_rail(out->rail[inner], &p->patch, p->side, &wr, rail_w);
            }
        }
    }
    if (rc) {
        out->rc = rc;
        snprintf(out->msg, sizeof out->msg, "case '%s': %s", c->label, dyn_error_message());
    }
    dyn_sim_free(sim);
    rw_store_free(&st);
}

static int mkdir_p(const char *dir)
{
    if (mkdir(dir, 0777) == 0 || errno == EEXIST) return 0;
    return dyn_error_set(DYN_EIO, dir, 0, "cannot create the directory: %s", strerror(errno));
}

static int file_exists(const char *p)
{
    struct stat sb;
    return stat(p, &sb) == 0;
}

static void wheel_name(int k, int s, char *buf, size_t n) { snprintf(buf, n, "ws%d_%s", k + 1, side_name[s]); }
/* wheel i of the history columns: ws1_left, ws1_right, ws2_left, ... */
static void history_wheel_name(int i, char *buf, size_t n) { wheel_name(i / 2, i % 2, buf, n); }

/* Side name of rail i (profiles_t.rail): outer/inner in a curve class, left/right on tangent track;
 * the same in history.csv columns, profile files and wear-rate files. */
static const char *rail_side(const rw_mission *m, size_t i)
{
    int curve = m->classes[i / 2].radius_m[0] > 0;
    return i % 2 ? (curve ? "inner" : "right") : (curve ? "outer" : "left");
}

static int measure_wheels(const profiles_t *pr, wear_wheel_params w[DYN_VEH_NWS][2])
{
    for (int k = 0; k < DYN_VEH_NWS; k++)
        for (int s = 0; s < 2; s++) {
            int rc = wear_measure_wheel(pr->wheel[k][s], NULL, &w[k][s]);
            if (rc) return rc;
        }
    return 0;
}

/* History header: step, distance, step length, what limited it; per wheel Sh Sd qR and the step's
 * peak depth; per rail W1 W3 worn area. */
static void history_header(const rw_mission *m, char *buf, size_t n)
{
    size_t len = (size_t)snprintf(buf, n, "step,distance_km,step_km,limited_by");
    for (int k = 0; k < DYN_VEH_NWS; k++)
        for (int s = 0; s < 2; s++) {
            char w[32];
            wheel_name(k, s, w, sizeof w);
            len += (size_t)snprintf(buf + len, n - len, ",%s_Sh_mm,%s_Sd_mm,%s_qR_mm,%s_depth_mm", w, w, w, w);
        }
    for (size_t c = 0; !m->is_route && c < m->n_classes; c++)
        for (int s = 0; s < 2; s++) {
            const char *r = rail_side(m, 2 * c + (size_t)s);
            len += (size_t)snprintf(buf + len, n - len, ",%s_%s_W1_mm,%s_%s_W3_mm,%s_%s_area_mm2", m->classes[c].name,
                                    r, m->classes[c].name, r, m->classes[c].name, r);
        }
}

/* Frozen rails keep their profile to the bit, so their measurement is taken once and reused by every
 * step's history row (a rail measure is a CGAL area; ten of them were 0.024 s of each step). */
typedef struct {
    int valid[RW_CKPT_MAX_RAILS];
    wear_rail_params p[RW_CKPT_MAX_RAILS];
} frozen_rail_measures;

static int history_row(const rw_mission *m, const profiles_t *pr, int step, double dist, double step_km,
                       const char *by, const wear_wheel_params w[DYN_VEH_NWS][2], const double depth[DYN_VEH_NWS][2],
                       frozen_rail_measures *frozen, char *buf, size_t n)
{
    size_t len = (size_t)snprintf(buf, n, "%d,%.6f,%.6f,%s", step, dist, step_km, by);
    for (int k = 0; k < DYN_VEH_NWS; k++)
        for (int s = 0; s < 2; s++)
            if (!isfinite(w[k][s].Sh) || !isfinite(w[k][s].Sd) || !isfinite(w[k][s].qR) || !isfinite(depth[k][s]))
                return dyn_error_set(DYN_ENUMERIC, NULL, 0, "step %d: wheel ws%d %s has a non-finite measurement "
                                     "(Sh %g, Sd %g, qR %g): not written", step, k + 1, side_name[s], w[k][s].Sh,
                                     w[k][s].Sd, w[k][s].qR);
    if (!isfinite(dist) || !isfinite(step_km))
        return dyn_error_set(DYN_ENUMERIC, NULL, 0, "step %d: non-finite distance", step);
    for (int k = 0; k < DYN_VEH_NWS; k++)
        for (int s = 0; s < 2; s++)
            len += (size_t)snprintf(buf + len, n - len, ",%.4f,%.4f,%.4f,%.5f", w[k][s].Sh, w[k][s].Sd, w[k][s].qR,
                                    depth[k][s]);
    for (size_t i = 0; !m->is_route && i < pr->n_rails; i++) {
        wear_rail_params rp;
        if (m->freeze_rails && frozen->valid[i]) {
            rp = frozen->p[i];
        } else {
            int rc = wear_measure_rail(pr->rail[i], m->rail0, NULL, &rp);
            if (rc) return rc;
            if (m->freeze_rails) frozen->p[i] = rp, frozen->valid[i] = 1;
        }
        if (!isfinite(rp.W1) || !isfinite(rp.W3) || !isfinite(rp.worn_area_mm2))
            return dyn_error_set(DYN_ENUMERIC, NULL, 0, "step %d: rail %zu has a non-finite measurement: not written",
                                 step, i);
        len += (size_t)snprintf(buf + len, n - len, ",%.4f,%.4f,%.3f", rp.W1, rp.W3, rp.worn_area_mm2);
    }
    if (len >= n) return dyn_error_set(DYN_EINVAL, NULL, 0, "history row too long");
    return 0;
}

static int write_history(const char *path, const char *header, const rw_checkpoint *ck)
{
    /* rows are checked when measured (history_row) and when read from a checkpoint; the writer checks
     * them again and writes nothing if any field is "nan"/"inf" */
    return rw_csv_write_rows(path, header, (const char *const *)ck->rows, ck->n_rows);
}

static int write_step_profiles(const char *dir, int step, const profiles_t *pr, const rw_mission *m)
{
    char path[4600];
    for (int k = 0; k < DYN_VEH_NWS; k++)
        for (int s = 0; s < 2; s++) {
            char w[32];
            wheel_name(k, s, w, sizeof w);
            snprintf(path, sizeof path, "%s/profiles/step%04d_%s.prw", dir, step, w);
            int rc = dyn_profile_write(pr->wheel[k][s], path);
            if (rc) return rc;
        }
    for (size_t i = 0; !m->is_route && i < pr->n_rails; i++) {
        snprintf(path, sizeof path, "%s/profiles/step%04d_%s_%s.prr", dir, step, m->classes[i / 2].name,
                 rail_side(m, i));
        int rc = dyn_profile_write(pr->rail[i], path);
        if (rc) return rc;
    }
    return 0;
}

/* Contact geometry and conicity of the leading wheelset, new and as worn at this step, on new rails
 * (the report's contact plots; rewritten after every step). The new set's rows are the same at every
 * step: built at the first call and kept in *new_rows (the caller frees them). */
static int write_contact_geometry(const char *dir, int step, double km, const profiles_t *pr, const rw_mission *m,
                                  rw_geometry_rows **new_rows)
{
    dyn_profile *rail = NULL;
    if (!m->rail0) return 0;
    int rc = rw_mounted_rail(m->rail0, m->incline_rad, &rail);
    if (rc) return rc;
    char label[64], gpath[4400], cpath[4400];
    snprintf(label, sizeof label, "step %d (%.0f km)", step, km);
    rw_geometry_set sets[2] = {{"new", {m->wheel0[0][0], m->wheel0[0][1]}, {rail, rail}},
                               {label, {pr->wheel[0][0], pr->wheel[0][1]}, {rail, rail}}};
    dyn_track_geom g = rw_vehicle_track_geom(&m->vehicle, m->gauge_mm);
    snprintf(gpath, sizeof gpath, "%s/contact_geometry.csv", dir);
    snprintf(cpath, sizeof cpath, "%s/conicity.csv", dir);
    rw_geometry_rows *worn = NULL;
    if (!*new_rows) rc = rw_geometry_rows_build(&sets[0], &g, gpath, cpath, new_rows);
    if (rc == 0 && step > 0) rc = rw_geometry_rows_build(&sets[1], &g, gpath, cpath, &worn);
    const rw_geometry_rows *rows[2] = {*new_rows, worn};
    if (rc == 0) rc = rw_contact_geometry_write_rows(gpath, cpath, rows, step > 0 ? 2 : 1);
    rw_geometry_rows_free(worn);
    dyn_profile_free(rail);
    return rc;
}

/* Runs jobs 0..n-1 of a step's serial part side by side when there are threads for it (job k is
 * job(k, ctx); the jobs must be independent). The first failing job in index order is reported, its
 * message carried to the calling thread. */
typedef int (*step_job)(int k, void *ctx);
static int side_by_side(int threads, int n, step_job job, void *ctx)
{
    int rc[4] = {0};
    char msg[4][1024];
    if (n > 4) return dyn_error_set(DYN_EINVAL, NULL, 0, "side_by_side: %d jobs", n);
#pragma omp parallel for num_threads(2) schedule(dynamic, 1) if (threads > 1)
    for (int k = 0; k < n; k++) {
        rc[k] = job(k, ctx);
        if (rc[k]) snprintf(msg[k], sizeof msg[k], "%s", dyn_error_message()); /* the message is per thread */
    }
    for (int k = 0; k < n; k++)
        if (rc[k]) return dyn_error_set(rc[k], NULL, 0, "%s", msg[k]);
    return 0;
}

/* What a finished step writes before its history and checkpoint: the contact geometry (the longest
 * job, first), the profile files, and the checkpoint's text, which is written last. */
typedef struct {
    const char *dir, *ckpt_path;
    int step, files;
    double km;
    const profiles_t *pr;
    const rw_mission *m;
    rw_geometry_rows **new_rows;
    const rw_checkpoint *ck;
    char *ck_text;
    size_t ck_len;
} step_outputs;

static int step_outputs_job(int k, void *ctx)
{
    step_outputs *j = ctx;
    if (k == 2) return rw_checkpoint_format(j->ckpt_path, j->ck, &j->ck_text, &j->ck_len);
    if (!j->files) return 0;
    return k == 0 ? write_contact_geometry(j->dir, j->step, j->km, j->pr, j->m, j->new_rows)
                  : write_step_profiles(j->dir, j->step, j->pr, j->m);
}

/* Why the step loop of rw_campaign_run ends (same conditions, same order). */
static const char *stop_reason(const rw_mission *m, const rw_checkpoint *ck, double total_km)
{
    if (ck->distance_km >= total_km * (1 - 1e-12)) return "distance";
    if (m->stop_at_limit && ck->interval_found) return "limit";
    return "max_steps";
}

static int write_summary(const char *path, const rw_mission *m, const rw_campaign_opts *o, const rw_checkpoint *ck,
                         const rw_projection *pj, const rw_rail_limit *rl, double wall, double total_km)
{
    rw_json *j = NULL;
    int rc = rw_json_create(&j);
    if (rc) return rc;
    rw_json_begin_object(j);
    rw_json_key(j, "mission"), rw_json_str(j, m->name);
    rw_json_key(j, "reprofiling_interval_km");
    if (ck->interval_found) rw_json_num(j, ck->interval_km);
    else rw_json_str(j, "not reached");
    rw_json_key(j, "limiting_parameter"), rw_json_str(j, ck->interval_found ? ck->limiting_param : "none");
    rw_json_key(j, "limiting_wheel"), rw_json_str(j, ck->interval_found ? ck->limiting_wheel : "none");
    if (!ck->interval_found) {
        /* linear trend of the second half of the history, extrapolated to the first limit */
        rw_json_key(j, "projected_interval_km");
        if (pj->found) rw_json_num(j, pj->interval_km);
        else rw_json_str(j, "none");
        rw_json_key(j, "projected_limiting_parameter"), rw_json_str(j, pj->found ? pj->parameter : "none");
        rw_json_key(j, "projected_limiting_wheel"), rw_json_str(j, pj->found ? pj->wheel : "none");
        rw_json_key(j, "projection_basis_km");
        rw_json_begin_array(j);
        rw_json_num(j, pj->basis_from_km), rw_json_num(j, pj->basis_to_km);
        rw_json_end_array(j);
    }
    if (m->W1_max_mm > 0 || m->W3_max_mm > 0) {
        /* rail maintenance: the first rail to reach limits.W1_max_mm / W3_max_mm (reported, no stop) */
        rw_json_key(j, "rail_limit_km");
        if (rl->found) rw_json_num(j, rl->km);
        else rw_json_str(j, "not reached");
        rw_json_key(j, "rail_limit_parameter"), rw_json_str(j, rl->found ? rl->parameter : "none");
        rw_json_key(j, "rail_limit_rail"), rw_json_str(j, rl->found ? rl->rail : "none");
    }
    rw_json_key(j, "limits");
    rw_json_begin_object(j);
    rw_json_key(j, "Sh_max_mm"), rw_json_num(j, m->Sh_max_mm);
    rw_json_key(j, "Sd_min_mm"), rw_json_num(j, m->Sd_min_mm);
    rw_json_key(j, "qR_min_mm"), rw_json_num(j, m->qR_min_mm);
    rw_json_key(j, "W1_max_mm"), rw_json_num(j, m->W1_max_mm);
    rw_json_key(j, "W3_max_mm"), rw_json_num(j, m->W3_max_mm);
    rw_json_end_object(j);
    rw_json_key(j, "distance_km"), rw_json_num(j, ck->distance_km);
    rw_json_key(j, "stopped_by"), rw_json_str(j, stop_reason(m, ck, total_km));
    rw_json_key(j, "steps"), rw_json_int(j, ck->step);
    rw_json_key(j, "cases"), rw_json_int(j, (long long)m->n_cases);
    rw_json_key(j, "wear_law"), rw_json_str(j, m->law == RW_LAW_USFD ? "usfd" : "archard");
    rw_json_key(j, "wall_s"), rw_json_num(j, wall);
    rw_json_key(j, "threads"), rw_json_int(j, o->threads);
    rw_json_key(j, "mpi_ranks"), rw_json_int(j, o->mpi_size);
    rw_json_key(j, "versions");
    rw_json_begin_object(j);
    rw_json_key(j, "railwear"), rw_json_str(j, wear_version());
    rw_json_end_object(j);
    rw_json_key(j, "inputs");
    rw_json_begin_object(j);
    char crc[16];
    snprintf(crc, sizeof crc, "%08x", (unsigned)m->crc);
    rw_json_key(j, "mission_file"), rw_json_str(j, m->path);
    rw_json_key(j, "mission_crc32"), rw_json_str(j, crc);
    rw_json_end_object(j);
    rw_json_end_object(j);
    rc = rw_json_write_file(j, path, 1); /* a refused NaN is named with the file, nothing written */
    rw_json_free(j);
    return rc;
}

/* Case results of one step. Threads and ranks take the cases from the queue (case_queue.h); every
 * case writes only its own slot, and the sums run in case order, so the numbers do not depend on who
 * ran what. With MPI the owner of each case then sends its slot to the other ranks. */
static int run_step_cases(const rw_mission *m, const rw_campaign_opts *o, rw_case_queue *queue, int step,
                          const profiles_t *pr, const wear_law *law, case_result *res)
{
    int n = (int)m->n_cases;
    int *owner = calloc((size_t)n + 1, sizeof *owner);
    dyn_table_cache *tables = NULL;
    if (!owner || dyn_table_cache_create(&tables)) {
        free(owner);
        return dyn_error_set(DYN_ENOMEM, NULL, 0, "out of memory");
    }
    int rc = rw_case_queue_begin(queue, n);
    for (int i = 0; i < n; i++) memset(&res[i], 0, sizeof res[i]);
    if (rc == 0) {
#pragma omp parallel num_threads(o->threads)
        for (int i; (i = rw_case_queue_next(queue)) >= 0;) {
            double fault = o->fault_step == step && o->fault_case == i ? o->fault_s_m : NAN;
            double t0 = now_s();
            run_case(m, &m->cases[i], pr, law, tables, fault, &res[i]);
            res[i].stats[STAT_CASE_S] = now_s() - t0;
        }
        rc = rw_case_queue_end(queue, owner);
    }
    dyn_table_cache_free(tables);
#ifdef RW_HAVE_MPI
    if (rc == 0 && o->mpi_size > 1) {
        for (int i = 0; i < n; i++) {
            int rcm = res[i].rc;
            MPI_Bcast(&rcm, 1, MPI_INT, owner[i], MPI_COMM_WORLD);
            MPI_Bcast(res[i].msg, (int)sizeof res[i].msg, MPI_CHAR, owner[i], MPI_COMM_WORLD);
            MPI_Bcast(&res[i].retries, 1, MPI_INT, owner[i], MPI_COMM_WORLD);
            MPI_Bcast(res[i].stats, CASE_NSTATS, MPI_DOUBLE, owner[i], MPI_COMM_WORLD);
            res[i].rc = rcm;
            if (rcm) continue;
            for (int k = 0; k < 2 * DYN_VEH_NWS + 2; k++) {
                wear_dist **d = k < 2 * DYN_VEH_NWS ? &res[i].wheel[k / 2][k % 2] : &res[i].rail[k - 2 * DYN_VEH_NWS];
                const dyn_profile *p = k < 2 * DYN_VEH_NWS ? pr->wheel[k / 2][k % 2]
                                       : m->is_route ? NULL
                                                     : pr->rail[2 * (size_t)m->cases[i].cls + (size_t)(k - 2 * DYN_VEH_NWS)];
                if (!p) continue;
                if (!*d && wear_dist_create(d, p, DIST_DS_MM)) {
                    free(owner);
                    return dyn_error_set(DYN_ENOMEM, NULL, 0, "out of memory");
                }
                MPI_Bcast(wear_dist_depth(*d), (int)wear_dist_size(*d), MPI_DOUBLE, owner[i], MPI_COMM_WORLD);
            }
        }
    }
#endif
    free(owner);
    if (rc) return rc;
    for (int i = 0; i < n; i++)
        if (res[i].rc) return dyn_error_set(res[i].rc, NULL, 0, "%s", res[i].msg);
    double cost[RW_MAX_CASES];
    for (int i = 0; i < n; i++) cost[i] = res[i].stats[STAT_CASE_S];
    return rw_case_queue_set_cost(queue, n, cost);
}

/* The wear-rate distributions of a step by curve class, as the cases produced them (before the
 * smoothing of the update): for each wheel and class the depth per km of the campaign's running that
 * the class's cases contributed (their shares included, so a wheel's classes add up to its total);
 * for each rail, its own class's cases. Non-zero cells only, at the cell centre's arc length s and
 * position (y, z) on the profile the step started from. */
static int write_wear_rates(const char *path, const rw_mission *m, const profiles_t *pr, const case_result *res)
{
    static const char *const cols[] = {"profile", "class", "s_mm", "y_mm", "z_mm", "rate_mm_per_km"};
    rw_csvgz *w = NULL;
    int rc = rw_csvgz_open(&w, path, cols, sizeof cols / sizeof cols[0]);
    size_t ngroups = m->is_route ? 1 : m->n_classes;
    for (int t = 0; rc == 0 && t < 2 * DYN_VEH_NWS + (int)pr->n_rails; t++) {
        int is_wheel = t < 2 * DYN_VEH_NWS;
        size_t ri = is_wheel ? 0 : (size_t)(t - 2 * DYN_VEH_NWS);
        const dyn_profile *p = is_wheel ? pr->wheel[t / 2][t % 2] : pr->rail[ri];
        char name[96];
        if (is_wheel) wheel_name(t / 2, t % 2, name, sizeof name);
        else snprintf(name, sizeof name, "%s_%s", m->classes[ri / 2].name, rail_side(m, ri));
        for (size_t g = 0; rc == 0 && g < ngroups; g++) {
            if (!is_wheel && g != ri / 2) continue;
            wear_dist *sum = NULL;
            rc = wear_dist_create(&sum, p, DIST_DS_MM);
            for (size_t i = 0; rc == 0 && i < m->n_cases; i++) {
                if (!m->is_route && m->cases[i].cls != (int)g) continue;
                const wear_dist *d = is_wheel ? res[i].wheel[t / 2][t % 2] : res[i].rail[ri % 2];
                if (d) rc = wear_dist_axpy(sum, 1.0, d);
            }
            const double *v = rc == 0 ? wear_dist_depth_const(sum) : NULL;
            for (size_t c = 0; rc == 0 && c < wear_dist_size(sum); c++) {
                if (!(v[c] > 0)) continue;
                dyn_profile_point pt;
                double sc = wear_dist_s(sum, c);
                rc = dyn_profile_eval(p, sc, &pt);
                if (rc == 0) rc = rw_csvgz_str(w, name);
                if (rc == 0) rc = rw_csvgz_str(w, m->is_route ? "route" : m->classes[g].name);
                if (rc == 0) rc = rw_csvgz_num(w, sc);
                if (rc == 0) rc = rw_csvgz_num(w, pt.y);
                if (rc == 0) rc = rw_csvgz_num(w, pt.z);
                if (rc == 0) rc = rw_csvgz_num(w, v[c]);
                if (rc == 0) rc = rw_csvgz_end_row(w);
            }
            wear_dist_free(sum);
        }
    }
    int crc = rw_csvgz_close(w, rc == 0);
    return rc ? rc : crc;
}

/* What each case of a step cost: profiles/stepNNNN_cases.csv (user-guide.md). The solver counts
 * are deterministic; the wall time is the machine's and is the only column that varies between runs. */
static int write_case_costs(const char *path, const rw_mission *m, const case_result *res)
{
    static const char header[] =
        "case,weight,solver_retries,solver_steps,rhs_evals,jacobian_rhs_evals,simulated_s,wall_s";
    size_t n = m->n_cases;
    char **rows = calloc(n, sizeof *rows);
    int rc = rows ? 0 : dyn_error_set(DYN_ENOMEM, NULL, 0, "out of memory");
    for (size_t i = 0; rc == 0 && i < n; i++) {
        const double *st = res[i].stats;
        char row[512];
        snprintf(row, sizeof row, "%s,%.9g,%d,%.0f,%.0f,%.0f,%.6f,%.3f", m->cases[i].label, m->cases[i].weight,
                 res[i].retries, st[STAT_STEPS], st[STAT_RHS], st[STAT_JAC_RHS], st[STAT_SIM_S], st[STAT_WALL_S]);
        if (!(rows[i] = strdup(row))) rc = dyn_error_set(DYN_ENOMEM, NULL, 0, "out of memory");
    }
    if (rc == 0) rc = rw_csv_write_rows(path, header, (const char *const *)rows, n);
    for (size_t i = 0; rows && i < n; i++) free(rows[i]);
    free(rows);
    return rc;
}

/* A step's profile updates (job 0: wheels, then rails; a frozen profile is copied) and its wear-rate
 * and case-cost files (job 1, from the profiles the step started from). */
typedef struct {
    const rw_mission *m;
    const profiles_t *pr;
    wear_dist *const (*wd)[2];
    wear_dist *const *rd;
    double step_km;
    profiles_t *next;
    double (*depth)[2];
    const char *rates_path, *costs_path;
    const case_result *res;
} step_update;

static int step_update_job(int k, void *ctx)
{
    const step_update *j = ctx;
    const rw_mission *m = j->m;
    const profiles_t *pr = j->pr;
    int rc = 0;
    if (k == 1) {
        if (j->rates_path) rc = write_wear_rates(j->rates_path, m, pr, j->res);
        if (rc == 0 && j->costs_path) rc = write_case_costs(j->costs_path, m, j->res);
        return rc;
    }
    wear_update_opts uo = WEAR_UPDATE_OPTS_INIT;
    for (int w = 0; rc == 0 && w < DYN_VEH_NWS; w++)
        for (int s = 0; rc == 0 && s < 2; s++) {
            j->depth[w][s] = m->freeze_wheels ? 0.0 : wear_dist_peak(j->wd[w][s], NULL) * j->step_km;
            if (m->freeze_wheels) rc = dyn_profile_copy(&j->next->wheel[w][s], pr->wheel[w][s]);
            else rc = wear_profile_update(&j->next->wheel[w][s], pr->wheel[w][s], j->wd[w][s], j->step_km, &uo, NULL);
            if (rc) {
                char msg[900];
                snprintf(msg, sizeof msg, "%s", dyn_error_message());
                rc = dyn_error_set(rc, NULL, 0, "updating wheel ws%d %s: %s", w + 1, side_name[s], msg);
            }
        }
    j->next->n_rails = pr->n_rails;
    for (size_t i = 0; rc == 0 && i < pr->n_rails; i++) {
        if (m->freeze_rails) rc = dyn_profile_copy(&j->next->rail[i], pr->rail[i]);
        else rc = wear_profile_update(&j->next->rail[i], pr->rail[i], j->rd[i], j->step_km, &uo, NULL);
    }
    return rc;
}

/* One wear step: returns 0 and fills the new profiles, the step length and what limited it. */
static int wear_step(const rw_mission *m, const rw_campaign_opts *o, rw_case_queue *queue, int step,
                     const profiles_t *pr, const wear_law *law, double remaining_km, profiles_t *next,
                     double *step_km, const char **by, double depth[DYN_VEH_NWS][2], const char *rates_path,
                     const char *costs_path)
{
    size_t n = m->n_cases;
    case_result *res = calloc(n, sizeof *res);
    wear_dist *wd[DYN_VEH_NWS][2] = {{NULL}}, *rd[RW_CKPT_MAX_RAILS] = {NULL};
    if (!res) return dyn_error_set(DYN_ENOMEM, NULL, 0, "out of memory");
    int rc = run_step_cases(m, o, queue, step, pr, law, res);
    for (size_t i = 0; i < n; i++)
        if (res[i].retries && res[i].rc == 0 && o->mpi_rank == 0) /* (every rank has the counts) */
            fprintf(stderr, "railwear campaign: step %d: case '%s' needed %d solver retr%s (more Newton iterations, "
                                    "strict Newton test%s)\n",
                    step, m->cases[i].label, res[i].retries, res[i].retries > 1 ? "ies" : "y",
                    res[i].retries > 1 ? ", tighter tolerance" : "");
    for (int k = 0; rc == 0 && k < DYN_VEH_NWS; k++)
        for (int s = 0; rc == 0 && s < 2; s++) rc = wear_dist_create(&wd[k][s], pr->wheel[k][s], DIST_DS_MM);
    for (size_t i = 0; rc == 0 && i < pr->n_rails; i++) rc = wear_dist_create(&rd[i], pr->rail[i], DIST_DS_MM);
    /* weighted sums in case order */
    for (size_t i = 0; rc == 0 && i < n; i++) {
        for (int k = 0; rc == 0 && k < DYN_VEH_NWS; k++)
            for (int s = 0; rc == 0 && s < 2; s++)
                if (res[i].wheel[k][s]) rc = wear_dist_axpy(wd[k][s], 1.0, res[i].wheel[k][s]);
        for (int s = 0; rc == 0 && s < 2 && !m->is_route; s++)
            if (res[i].rail[s]) rc = wear_dist_axpy(rd[2 * (size_t)m->cases[i].cls + (size_t)s], 1.0, res[i].rail[s]);
    }
    wear_smooth_opts so = WEAR_SMOOTH_OPTS_INIT;
    so.sigma_mm = m->smooth_mm;
    for (int k = 0; rc == 0 && k < DYN_VEH_NWS; k++)
        for (int s = 0; rc == 0 && s < 2; s++) rc = wear_dist_smooth(wd[k][s], &so);
    for (size_t i = 0; rc == 0 && i < pr->n_rails; i++) rc = wear_dist_smooth(rd[i], &so);
    /* adaptive step */
    wear_step_opts sto = WEAR_STEP_OPTS_INIT;
    sto.wheel_max_mm = m->wheel_step_mm, sto.rail_max_mm = m->rail_step_mm;
    const wear_dist *wl[2 * DYN_VEH_NWS];
    for (int k = 0; k < DYN_VEH_NWS; k++) wl[2 * k] = wd[k][0], wl[2 * k + 1] = wd[k][1];
    wear_step_limit lim = WEAR_STEP_BY_REMAINING;
    if (rc == 0)
        rc = wear_step_length(m->freeze_wheels ? NULL : wl, m->freeze_wheels ? 0 : 2 * DYN_VEH_NWS,
                              m->freeze_rails ? NULL : (const wear_dist *const *)rd, m->freeze_rails ? 0 : pr->n_rails,
                              &sto, remaining_km, step_km, &lim);
    *by = wear_step_limit_name(lim);
    if (rc == 0 && o->fixed_step_km > 0) {
        *step_km = fmin(o->fixed_step_km, remaining_km);
        *by = *step_km < o->fixed_step_km ? "remaining" : "fixed";
    }
    /* the profile updates, and beside them the step's wear-rate and case-cost files */
    step_update j = {m, pr, wd, rd, *step_km, next, depth, rates_path, costs_path, res};
    if (rc == 0) rc = side_by_side(o->threads, 2, step_update_job, &j);
    for (int k = 0; k < DYN_VEH_NWS; k++)
        for (int s = 0; s < 2; s++) wear_dist_free(wd[k][s]);
    for (size_t i = 0; i < pr->n_rails; i++) wear_dist_free(rd[i]);
    for (size_t i = 0; i < n; i++) case_result_free(&res[i]);
    free(res);
    return rc;
}

static void progress_line(const rw_campaign_opts *o, int step, double dist, double total, double t0,
                          const wear_wheel_params w[DYN_VEH_NWS][2])
{
    if (!o->progress || o->mpi_rank != 0) return;
    double el = now_s() - t0, eta = dist > 0 ? el * (total - dist) / dist : 0;
    double sh = 0, sd = 1e9, qr = 1e9;
    for (int k = 0; k < DYN_VEH_NWS; k++)
        for (int s = 0; s < 2; s++) {
            sh = fmax(sh, w[k][s].Sh), sd = fmin(sd, w[k][s].Sd), qr = fmin(qr, w[k][s].qR);
        }
    fprintf(stderr, "\rstep %d  %.0f / %.0f km  ETA %.0f s  Sh %.2f  Sd %.2f  qR %.2f mm   ", step, dist, total, eta,
            sh, sd, qr);
    fflush(stderr);
}

int rw_campaign_run(const rw_mission *m, const rw_campaign_opts *o, rw_campaign_result *res)
{
    double t0 = now_s();
#ifdef _OPENMP
    omp_set_num_threads(o->threads); /* also for the parallel parts outside the cases (step outputs) */
#endif
    memset(res, 0, sizeof *res);
    const wear_law *law = wear_law_find(m->law == RW_LAW_USFD ? "usfd" : "archard");
    if (!law) return dyn_error_set(DYN_EINVAL, NULL, 0, "wear law not available");
    double total_km = isnan(o->distance_km) ? m->distance_km : o->distance_km;
    char ckpt_path[4200], hist_path[4200], sum_path[4200], prof_dir[4200], header[65536];
    snprintf(ckpt_path, sizeof ckpt_path, "%s/checkpoint.txt", o->out_dir);
    snprintf(hist_path, sizeof hist_path, "%s/history.csv", o->out_dir);
    snprintf(sum_path, sizeof sum_path, "%s/summary.json", o->out_dir);
    snprintf(prof_dir, sizeof prof_dir, "%s/profiles", o->out_dir);
    history_header(m, header, sizeof header);

    rw_checkpoint ck;
    memset(&ck, 0, sizeof ck);
    profiles_t cur = {0};
    int rc = 0, created = 0;
    if (o->resume) {
        if ((rc = rw_checkpoint_read(ckpt_path, &ck))) return rc;
        if (ck.mission_crc != m->crc) {
            rw_checkpoint_clear(&ck);
            return dyn_error_set(DYN_EINPUT, ckpt_path, 0, "the checkpoint belongs to another version of the "
                                 "mission file %s (checksum differs); refusing to resume", m->path);
        }
        /* the cases index the rails by class: a checkpoint with another count would be read past its end */
        size_t want_rails = m->is_route ? 0 : 2 * m->n_classes;
        if (ck.n_rails != want_rails) {
            size_t got = ck.n_rails;
            rw_checkpoint_clear(&ck);
            return dyn_error_set(DYN_EINPUT, ckpt_path, 0, "damaged checkpoint: %zu rail profiles, the mission has "
                                 "%zu; refusing to resume", got, want_rails);
        }
        for (int k = 0; k < DYN_VEH_NWS; k++)
            for (int s = 0; s < 2; s++) cur.wheel[k][s] = ck.wheel[k][s], ck.wheel[k][s] = NULL;
        cur.n_rails = ck.n_rails;
        for (size_t i = 0; i < ck.n_rails; i++) cur.rail[i] = ck.rail[i], ck.rail[i] = NULL;
        ck.n_rails = 0;
    } else {
        if (file_exists(ckpt_path))
            return dyn_error_set(DYN_EINPUT, o->out_dir, 0, "holds a campaign already: use --resume, or another --out");
        ck.mission_crc = m->crc;
        for (int k = 0; rc == 0 && k < DYN_VEH_NWS; k++)
            for (int s = 0; rc == 0 && s < 2; s++) rc = dyn_profile_copy(&cur.wheel[k][s], m->wheel0[k][s]);
        cur.n_rails = m->is_route ? 0 : 2 * m->n_classes;
        if (cur.n_rails > RW_CKPT_MAX_RAILS) rc = dyn_error_set(DYN_EINPUT, m->path, 0, "too many curve classes");
        for (size_t i = 0; rc == 0 && i < cur.n_rails; i++) rc = dyn_profile_copy(&cur.rail[i], m->rail_start ? m->rail_start : m->rail0);
    }
    if (rc == 0 && o->mpi_rank == 0 && !o->resume) {
        created = !file_exists(o->out_dir);
        rc = mkdir_p(o->out_dir);
        if (rc == 0) rc = mkdir_p(prof_dir);
    }
    wear_wheel_params wprev[DYN_VEH_NWS][2];
    double zero_depth[DYN_VEH_NWS][2] = {{0}};
    frozen_rail_measures frozen;
    memset(&frozen, 0, sizeof frozen);
    rw_geometry_rows *new_geometry = NULL; /* the new wheelset's contact geometry, built once */
    if (rc == 0) rc = measure_wheels(&cur, wprev);
    if (rc == 0 && ck.step == 0 && ck.n_rows == 0 && o->mpi_rank == 0) {
        /* step 0: the initial state */
        char row[65536];
        rc = history_row(m, &cur, 0, 0.0, 0.0, "start", wprev, zero_depth, &frozen, row, sizeof row);
        if (rc == 0) rc = rw_checkpoint_add_row(&ck, row);
        if (rc == 0 && !o->history_only) {
            step_outputs j = {o->out_dir, ckpt_path, 0, 1, 0.0, &cur, m, &new_geometry, &ck, NULL, 0};
            rc = side_by_side(o->threads, 2, step_outputs_job, &j);
        }
        if (rc == 0) rc = write_history(hist_path, header, &ck);
    }
    rw_case_queue *queue = NULL;
    if (rc == 0) rc = rw_case_queue_create(&queue, o->mpi_rank, o->mpi_size);
    while (rc == 0 && ck.distance_km < total_km * (1 - 1e-12) && ck.step < m->max_steps &&
           !(m->stop_at_limit && ck.interval_found)) {
        profiles_t next = {0};
        double step_km = 0, depth[DYN_VEH_NWS][2];
        const char *by = "";
        char rates_path[4400], costs_path[4400];
        snprintf(rates_path, sizeof rates_path, "%s/step%04d_wear_rates.csv.gz", prof_dir, ck.step + 1);
        snprintf(costs_path, sizeof costs_path, "%s/step%04d_cases.csv", prof_dir, ck.step + 1);
        int writes = o->mpi_rank == 0 && !o->history_only;
        rc = wear_step(m, o, queue, ck.step + 1, &cur, law, total_km - ck.distance_km, &next, &step_km, &by, depth,
                       writes ? rates_path : NULL, writes ? costs_path : NULL);
        wear_wheel_params wnow[DYN_VEH_NWS][2];
        if (rc == 0) rc = measure_wheels(&next, wnow);
        if (rc) {
            profiles_free(&next);
            break;
        }
        double d1 = ck.distance_km + step_km;
        /* reprofiling interval: the first wheel parameter to reach its limit, between the steps */
        wear_limits lim = {m->Sh_max_mm, m->Sd_min_mm, m->qR_min_mm};
        for (int k = 0; !ck.interval_found && k < DYN_VEH_NWS; k++)
            for (int s = 0; s < 2; s++) {
                double dl;
                wear_limit_param which;
                /* the earliest crossing of all wheels: interval_found is only set after this loop, so
                 * "first found" is an empty limiting_param (a worn-past-limit start had the last wheel win) */
                if (wear_interval_between(&lim, ck.distance_km, &wprev[k][s], d1, &wnow[k][s], &dl, &which) == 0 &&
                    which != WEAR_LIMIT_NONE && (!ck.limiting_param[0] || dl < ck.interval_km)) {
                    ck.interval_km = dl;
                    snprintf(ck.limiting_param, sizeof ck.limiting_param, "%s", wear_limit_name(which));
                    wheel_name(k, s, ck.limiting_wheel, sizeof ck.limiting_wheel);
                }
            }
        if (ck.limiting_param[0]) ck.interval_found = 1;
        char row[65536];
        rc = history_row(m, &next, ck.step + 1, d1, step_km, by, wnow, depth, &frozen, row, sizeof row);
        if (rc) {
            profiles_free(&next);
            break;
        }
        profiles_free(&cur);
        cur = next;
        memcpy(wprev, wnow, sizeof wprev);
        ck.step++;
        ck.distance_km = d1;
        rc = rw_checkpoint_add_row(&ck, row);
        if (rc == 0 && o->mpi_rank == 0) {
            /* profiles, history, then the checkpoint that makes the step count as finished */
            for (int k = 0; k < DYN_VEH_NWS; k++)
                for (int s = 0; s < 2; s++) ck.wheel[k][s] = cur.wheel[k][s];
            ck.n_rails = cur.n_rails;
            for (size_t i = 0; i < cur.n_rails; i++) ck.rail[i] = cur.rail[i];
            step_outputs j = {o->out_dir, ckpt_path, ck.step, !o->history_only, ck.distance_km, &cur, m, &new_geometry,
                              &ck, NULL, 0};
            rc = side_by_side(o->threads, 3, step_outputs_job, &j);
            if (rc == 0) rc = write_history(hist_path, header, &ck);
            if (rc == 0) rc = rw_atomic_write(ckpt_path, j.ck_text, j.ck_len);
            free(j.ck_text);
            memset(ck.wheel, 0, sizeof ck.wheel); /* cur owns them */
            ck.n_rails = 0;
        }
        progress_line(o, ck.step, ck.distance_km, total_km, t0, wprev);
    }
    rw_case_queue_free(queue);
    rw_geometry_rows_free(new_geometry);
    if (o->progress && o->mpi_rank == 0) fputc('\n', stderr);
    double wall = now_s() - t0;
    if (rc == 0 && o->mpi_rank == 0) {
        /* the final write of the state (also when resumed at the end) */
        for (int k = 0; k < DYN_VEH_NWS; k++)
            for (int s = 0; s < 2; s++) ck.wheel[k][s] = cur.wheel[k][s];
        ck.n_rails = cur.n_rails;
        for (size_t i = 0; i < cur.n_rails; i++) ck.rail[i] = cur.rail[i];
        rc = rw_checkpoint_write(ckpt_path, &ck);
        if (rc == 0) rc = write_history(hist_path, header, &ck);
        if (rc == 0 && !ck.interval_found)
            rc = rw_campaign_project(ck.rows, ck.n_rows, 2 * DYN_VEH_NWS, history_wheel_name, m->Sh_max_mm,
                                     m->Sd_min_mm, m->qR_min_mm, &res->projection);
        if (rc == 0)
            rc = rw_campaign_rail_limit(header, ck.rows, ck.n_rows, m->W1_max_mm, m->W3_max_mm, &res->rail_limit);
        if (rc == 0) rc = write_summary(sum_path, m, o, &ck, &res->projection, &res->rail_limit, wall, total_km);
        memset(ck.wheel, 0, sizeof ck.wheel);
        ck.n_rails = 0;
    }
    if (rc && created && ck.step == 0 && o->mpi_rank == 0) {
        /* nothing finished: leave no run directory behind */
        char cmd[4300];
        snprintf(cmd, sizeof cmd, "%s/profiles", o->out_dir);
        for (int k = 0; k < DYN_VEH_NWS; k++)
            for (int s = 0; s < 2; s++) {
                char w[32], p[4400];
                wheel_name(k, s, w, sizeof w);
                snprintf(p, sizeof p, "%s/step0000_%s.prw", cmd, w);
                remove(p);
            }
        for (size_t i = 0; i < cur.n_rails; i++) {
            char p[4400];
            snprintf(p, sizeof p, "%s/step0000_%s_%s.prr", cmd, m->classes[i / 2].name, rail_side(m, i));
            remove(p);
        }
        size_t dir_len = strlen(cmd);
        snprintf(cmd + dir_len, sizeof cmd - dir_len, "/step0001_wear_rates.csv.gz");
        remove(cmd);
        snprintf(cmd + dir_len, sizeof cmd - dir_len, "/step0001_cases.csv");
        remove(cmd);
        snprintf(cmd, sizeof cmd, "%s/profiles", o->out_dir);
        remove(hist_path);
        snprintf(cmd, sizeof cmd, "%s/contact_geometry.csv", o->out_dir);
        remove(cmd);
        snprintf(cmd, sizeof cmd, "%s/conicity.csv", o->out_dir);
        remove(cmd);
        snprintf(cmd, sizeof cmd, "%s/profiles", o->out_dir);
        rmdir(cmd);
        rmdir(o->out_dir);
    }
    res->steps = ck.step;
    res->distance_km = ck.distance_km;
    res->interval_found = ck.interval_found;
    res->interval_km = ck.interval_found ? ck.interval_km : NAN;
    snprintf(res->limiting_parameter, sizeof res->limiting_parameter, "%s", ck.limiting_param);
    snprintf(res->limiting_wheel, sizeof res->limiting_wheel, "%s", ck.limiting_wheel);
    res->wall_s = wall;
    res->target_km = total_km;
    snprintf(res->stopped_by, sizeof res->stopped_by, "%s", stop_reason(m, &ck, total_km));
    snprintf(res->history_path, sizeof res->history_path, "%s", hist_path);
    snprintf(res->summary_path, sizeof res->summary_path, "%s", sum_path);
    profiles_free(&cur);
    rw_checkpoint_clear(&ck);
    return rc;
}
