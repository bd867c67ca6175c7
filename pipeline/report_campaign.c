/* railwear report — the section of a `campaign` run directory (files: pipeline/campaign.c):
 *  - Sh, Sd, qR of every wheel vs distance with the limits and the reprofiling interval marked;
 *  - where the wheels wore: wear depth vs lateral position S on the wheel, flange zone (S < -26 mm)
 *    and tread zone shaded, with the share of removed area in each zone;
 *  - wheel profiles new vs worn at the first, middle and last steps with the wear depth as a second
 *    panel, for both wheels of the leading wheelset (and the limiting wheel if it is another one);
 *  - rail profiles new vs worn per curve class (outer and inner), when the rails evolved.
 * Wear depth = new minus worn measured along the normal of the new profile at each of its points
 * (into the material), plotted against the lateral position y of that point: on the near-vertical
 * flange flank a vertical difference would overstate the loss. */
#include "report.h"

#include "dyn/error.h"
#include "dyn/profile.h"
#include "dyn/profile_io.h"

#include <dirent.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

/* Zone boundary on the wheel (EN 13715 S, mm): flange below, tread above (as in report_sim.c). */
#define FLANGE_ZONE_S_MM (-26.0)
#define DEPTH_STEP_MM 0.25 /* sampling of the new profile for the depth */

int rw_report_detect_campaign(const char *dir)
{
    return rw_report_has_file(dir, "summary.json") && rw_report_has_file(dir, "history.csv");
}

typedef struct {
    size_t n;
    double *y, *d; /* lateral position on the new profile, depth [mm] (NaN where not found) */
} depth_curve;

static void depth_free(depth_curve *c)
{
    free(c->y), free(c->d);
    c->y = c->d = NULL, c->n = 0;
}

/* Depth of worn below new along the new profile's inward normal. Wheel material lies toward -z
 * (z down, the axle above), rail material toward +z; with the tangent (ty, tz) the inward normal is
 * (tz, -ty) for a wheel and (-tz, ty) for a rail. */
static int depth_normal(const dyn_profile *nw, const dyn_profile *worn, depth_curve *out)
{
    memset(out, 0, sizeof *out);
    double len = dyn_profile_length(nw);
    size_t n = (size_t)(len / DEPTH_STEP_MM) + 1;
    out->y = malloc(n * sizeof *out->y);
    out->d = malloc(n * sizeof *out->d);
    if (!out->y || !out->d) {
        depth_free(out);
        return dyn_error_set(DYN_ENOMEM, NULL, 0, "out of memory");
    }
    int wheel = dyn_profile_get_kind(nw) == DYN_PROFILE_WHEEL;
    const double *wy = dyn_profile_y(worn), *wz = dyn_profile_z(worn);
    size_t m = dyn_profile_size(worn);
    for (size_t i = 0; i < n; i++) {
        dyn_profile_point p;
        int rc = dyn_profile_eval(nw, fmin(len, (double)i * DEPTH_STEP_MM), &p);
        if (rc) {
            depth_free(out);
            return rc;
        }
        double ny = wheel ? p.tz : -p.tz, nz = wheel ? -p.ty : p.ty;
        double best = NAN;
        for (size_t j = 0; j + 1 < m; j++) {
            /* P + t n = A + u (B - A), u in [0, 1] */
            double ey = wy[j + 1] - wy[j], ez = wz[j + 1] - wz[j];
            double det = ny * (-ez) - nz * (-ey);
            if (fabs(det) < 1e-12) continue;
            double ry = wy[j] - p.y, rz = wz[j] - p.z;
            double t = (ry * (-ez) - rz * (-ey)) / det;
            double u = (ny * rz - nz * ry) / det;
            if (u < 0 || u > 1 || t < -5 || t > 15) continue;
            if (!isfinite(best) || fabs(t) < fabs(best)) best = t;
        }
        out->y[i] = p.y;
        out->d[i] = best;
    }
    out->n = n;
    return 0;
}

/* Removed area [mm^2] of the cross-section on each side of the zone boundary (trapezoids in arc
 * length along the new profile, positive depths only). */
static void zone_areas(const depth_curve *c, double *flange, double *tread)
{
    *flange = *tread = 0;
    for (size_t i = 0; i + 1 < c->n; i++) {
        if (!isfinite(c->d[i]) || !isfinite(c->d[i + 1])) continue;
        double a = 0.5 * (fmax(c->d[i], 0) + fmax(c->d[i + 1], 0)) * DEPTH_STEP_MM;
        if (0.5 * (c->y[i] + c->y[i + 1]) < FLANGE_ZONE_S_MM) *flange += a;
        else *tread += a;
    }
}

static int load(const char *dir, int step, const char *name, const char *ext, dyn_profile **p)
{
    char path[4400];
    snprintf(path, sizeof path, "%s/profiles/step%04d_%s.%s", dir, step, name, ext);
    return dyn_profile_read(p, path, DYN_PROFILE_UNKNOWN);
}

/* Profiles at the chosen steps over the new one (panel 0) and the depths (panel 1). */
static int profile_figure(rw_report *r, const char *dir, const char *name, int is_wheel, const int *steps,
                          const double *km, int nsteps, const char *title, const char *fig, const char *caption,
                          double *max_depth, double *flange_share)
{
    *max_depth = 0;
    if (flange_share) *flange_share = NAN;
    dyn_profile *p0 = NULL;
    int rc = load(dir, steps[0], name, is_wheel ? "prw" : "prr", &p0);
    if (rc) return rc;
    rw_figure *f = NULL;
    rc = rw_figure_create(&f, 1200, 720, 2, 1, title);
    if (rc) {
        dyn_profile_free(p0);
        return rc;
    }
    rw_axes *ap = rw_figure_axes(f, 0, 0), *ad = rw_figure_axes(f, 1, 0);
    rw_axes_labels(ap, is_wheel ? "Profile (z down: flange at the bottom)" : "Profile (z down: rail head at the top)",
                   is_wheel ? "lateral position S on the wheel [mm]" : "lateral position y on the rail [mm]",
                   "z [mm]");
    rw_axes_invert_y(ap, 1);
    rw_axes_labels(ad, "Wear depth, new minus worn, normal to the profile",
                   is_wheel ? "lateral position S on the wheel [mm]" : "lateral position y on the rail [mm]",
                   "depth [mm]");
    rw_axes_legend(ad, RW_LEGEND_UPPER_RIGHT);
    if (is_wheel) {
        rw_axes_xspan(ad, -80, FLANGE_ZONE_S_MM, "flange", RW_COLOR_RED);
        rw_axes_xspan(ad, FLANGE_ZONE_S_MM, 80, "tread", 2);
        rw_axes_xspan(ap, -80, FLANGE_ZONE_S_MM, "flange", RW_COLOR_RED);
        rw_axes_xspan(ap, FLANGE_ZONE_S_MM, 80, "tread", 2);
    }
    double ymin, ymax;
    dyn_profile_y_range(p0, &ymin, &ymax);
    rw_axes_xlim(ap, ymin - 2, ymax + 2);
    rw_axes_xlim(ad, ymin - 2, ymax + 2);
    rw_style st = RW_STYLE_INIT;
    st.color = RW_COLOR_BLACK, st.width_px = 1.4, st.dash = RW_LINE_DASHED;
    char lab[128];
    snprintf(lab, sizeof lab, "new (step %d, %.0f km)", steps[0], km[0]);
    rc = rw_axes_line(ap, dyn_profile_y(p0), dyn_profile_z(p0), dyn_profile_size(p0), lab, &st);
    for (int k = 1; k < nsteps && rc == 0; k++) {
        dyn_profile *pk = NULL;
        rc = load(dir, steps[k], name, is_wheel ? "prw" : "prr", &pk);
        if (rc) break;
        rw_style sk = RW_STYLE_INIT;
        sk.color = k == nsteps - 1 ? 1 : 0; /* last step orange, middle blue */
        sk.width_px = k == nsteps - 1 ? 2.2 : 1.6;
        snprintf(lab, sizeof lab, "step %d, %.0f km", steps[k], km[k]);
        rc = rw_axes_line(ap, dyn_profile_y(pk), dyn_profile_z(pk), dyn_profile_size(pk), lab, &sk);
        depth_curve c;
        if (rc == 0) rc = depth_normal(p0, pk, &c);
        if (rc == 0) {
            rc = rw_axes_line(ad, c.y, c.d, c.n, lab, &sk);
            for (size_t i = 0; i < c.n; i++)
                if (isfinite(c.d[i])) *max_depth = fmax(*max_depth, c.d[i]);
            if (k == nsteps - 1 && flange_share) {
                double fa, ta;
                zone_areas(&c, &fa, &ta);
                if (fa + ta > 0) *flange_share = fa / (fa + ta);
            }
            depth_free(&c);
        }
        dyn_profile_free(pk);
    }
    dyn_profile_free(p0);
    if (rc == 0) {
        rw_style zero = RW_STYLE_INIT;
        zero.color = RW_COLOR_GREY, zero.width_px = 0.8, zero.in_legend = 0;
        rc = rw_axes_hline(ad, 0, NULL, &zero);
    }
    if (rc) {
        rw_figure_free(f);
        return rc;
    }
    return rw_report_figure(r, f, fig, caption);
}

/* Steps to show: first, middle (by distance) and last of the history rows. */
static int choose_steps(const rw_table *h, int steps[3], double km[3])
{
    int cs = rw_table_col(h, "step"), cd = rw_table_col(h, "distance_km");
    if (cs < 0 || cd < 0 || h->nrow == 0) return 0;
    size_t last = h->nrow - 1, mid = 0;
    double half = 0.5 * h->num[cd][last];
    for (size_t i = 0; i < h->nrow; i++)
        if (fabs(h->num[cd][i] - half) < fabs(h->num[cd][mid] - half)) mid = i;
    int n = 0;
    steps[n] = (int)h->num[cs][0], km[n++] = h->num[cd][0];
    if (mid != 0 && mid != last) steps[n] = (int)h->num[cs][mid], km[n++] = h->num[cd][mid];
    if (last != 0) steps[n] = (int)h->num[cs][last], km[n++] = h->num[cd][last];
    return n;
}

/* Wheel names present in the history (ws1_left ...), in column order. */
static int wheel_names(const rw_table *h, char names[][24], int max)
{
    int n = 0;
    for (size_t c = 0; c < h->ncol && n < max; c++) {
        const char *s = h->names[c];
        size_t L = strlen(s);
        if (L > 6 && !strcmp(s + L - 6, "_Sh_mm") && L - 6 < 24) {
            memcpy(names[n], s, L - 6);
            names[n][L - 6] = 0;
            n++;
        }
    }
    return n;
}

static int params_figure(rw_report *r, const rw_table *h, char wheels[][24], int nw, const double lim[3],
                         double interval_km, const char *limiting_wheel, double distance_km, double projected_km)
{
    static const char *const par[3] = {"Sh", "Sd", "qR"};
    static const char *const what[3] = {"Flange height Sh (limit: maximum)", "Flange thickness Sd (limit: minimum)",
                                        "Flange slope qR (limit: minimum)"};
    int cd = rw_table_col(h, "distance_km");
    if (cd < 0) return dyn_error_set(DYN_EINPUT, "history.csv", 1, "no distance_km column");
    rw_figure *f = NULL;
    int rc = rw_figure_create(&f, 1200, 900, 3, 1, "Wheel parameters vs distance, with limits and the reprofiling interval");
    if (rc) return rc;
    for (int p = 0; p < 3 && rc == 0; p++) {
        rw_axes *a = rw_figure_axes(f, p, 0);
        char yl[32];
        snprintf(yl, sizeof yl, "%s [mm]", par[p]);
        rw_axes_labels(a, what[p], "distance run [km]", yl);
        rw_axes_legend(a, p == 0 ? RW_LEGEND_UPPER_LEFT : RW_LEGEND_LOWER_LEFT);
        double xmax = h->nrow ? h->num[cd][h->nrow - 1] : 1;
        if (isfinite(distance_km)) xmax = fmax(xmax, distance_km);
        if (isfinite(interval_km)) xmax = fmax(xmax, interval_km);
        else if (isfinite(projected_km) && projected_km < 3 * xmax) xmax = fmax(xmax, projected_km);
        if (xmax > 0) rw_axes_xlim(a, 0, xmax * 1.04);
        int others = 0;
        for (int w = 0; w < nw && rc == 0; w++) {
            char cname[512];
            snprintf(cname, sizeof cname, "%s_%s_mm", wheels[w], par[p]);
            int c = rw_table_col(h, cname);
            if (c < 0) continue;
            int lead = !strncmp(wheels[w], "ws1_", 4), limiting = !strcmp(wheels[w], limiting_wheel);
            rw_style st = RW_STYLE_INIT;
            char lab[512];
            if (lead || limiting) {
                st.color = !strcmp(wheels[w], "ws1_left") ? 0 : !strcmp(wheels[w], "ws1_right") ? 1 : 3;
                st.width_px = 2.2;
                snprintf(lab, sizeof lab, "%s%s", wheels[w], limiting ? " (limiting)" : lead ? " (leading)" : "");
            } else {
                st.color = RW_COLOR_GREY, st.width_px = 1.0, st.in_legend = !others;
                snprintf(lab, sizeof lab, "other wheels");
                others = 1;
            }
            rc = rw_axes_line(a, h->num[cd], h->num[c], h->nrow, lab, &st);
            if (rc == 0 && (lead || limiting)) {
                rw_style mk = st;
                mk.width_px = 5, mk.in_legend = 0;
                rc = rw_axes_markers(a, h->num[cd], h->num[c], h->nrow, NULL, &mk);
            }
        }
        rw_style ls = RW_STYLE_INIT;
        ls.color = RW_COLOR_RED, ls.dash = RW_LINE_DASHED, ls.width_px = 2.0;
        char lab[64];
        snprintf(lab, sizeof lab, "limit %s %.1f mm", par[p], lim[p]);
        if (rc == 0) rc = rw_axes_hline(a, lim[p], lab, &ls);
        if (rc == 0) {
            /* the limit zone shaded: beyond the limit the wheel must be reprofiled */
            double far = p == 0 ? lim[p] + 100 : lim[p] - 100;
            rc = rw_axes_yspan(a, lim[p], far, NULL, RW_COLOR_RED);
        }
        if (rc == 0 && isfinite(interval_km)) {
            rw_style vs = RW_STYLE_INIT;
            vs.color = RW_COLOR_RED, vs.width_px = 2.4;
            snprintf(lab, sizeof lab, "reprofile at %.0f km", interval_km);
            rc = rw_axes_vline(a, interval_km, lab, &vs);
        }
        if (rc == 0 && !isfinite(interval_km) && isfinite(projected_km) && projected_km < 3 * xmax) {
            rw_style vs = RW_STYLE_INIT;
            vs.color = RW_COLOR_RED, vs.width_px = 1.6, vs.dash = RW_LINE_DASHED;
            snprintf(lab, sizeof lab, "projected %.0f km (trend)", projected_km);
            rc = rw_axes_vline(a, projected_km, lab, &vs);
        }
        if (rc == 0 && !isfinite(interval_km) && p == 1) {
            snprintf(lab, sizeof lab, "no limit reached within %.0f km", distance_km);
            rc = rw_axes_text(a, NAN, NAN, lab);
        }
    }
    if (rc) {
        rw_figure_free(f);
        return rc;
    }
    return rw_report_figure(r, f, "campaign_wheel_params",
                            "Sh, Sd and qR (EN 15313 / UIC 510-2) of every wheel after each wear step; leading "
                            "wheelset in colour, other wheels grey; dashed red lines and the shaded bands are the "
                            "limits; the solid red vertical line is the reprofiling interval (first wheel "
                            "parameter to reach its limit); a dashed one, when no limit was reached, the interval "
                            "projected from the trend of the second half of the run.");
}

/* Depth at the last step vs S for every wheel, zones shaded, share of removed area per zone. */
static int zones_figure(rw_report *r, const char *dir, char wheels[][24], int nw, int last_step, double last_km,
                        char *where, size_t where_n)
{
    rw_figure *f = NULL;
    char title[160];
    snprintf(title, sizeof title, "Where the wheels wore: wear depth over the wheel profile after %.0f km", last_km);
    int rc = rw_figure_create(&f, 1200, 480, 1, 1, title);
    if (rc) return rc;
    rw_axes *a = rw_figure_axes(f, 0, 0);
    rw_axes_labels(a, NULL, "lateral position S on the wheel [mm]  (flange back at -70, measuring circle at 0)",
                   "wear depth [mm]");
    rw_axes_xspan(a, -80, FLANGE_ZONE_S_MM, "FLANGE (S < -26 mm)", RW_COLOR_RED);
    rw_axes_xspan(a, FLANGE_ZONE_S_MM, 80, "TREAD", 2);
    double ymin = INFINITY, ymax = -INFINITY;
    int others = 0;
    where[0] = 0;
    size_t wl = 0;
    for (int w = 0; w < nw && rc == 0; w++) {
        dyn_profile *p0 = NULL, *p1 = NULL;
        rc = load(dir, 0, wheels[w], "prw", &p0);
        if (rc == 0) rc = load(dir, last_step, wheels[w], "prw", &p1);
        depth_curve c = {0};
        if (rc == 0) rc = depth_normal(p0, p1, &c);
        if (rc == 0) {
            dyn_profile_y_range(p0, &ymin, &ymax);
            int lead = !strncmp(wheels[w], "ws1_", 4);
            rw_style st = RW_STYLE_INIT;
            char lab[512];
            double fa, ta;
            zone_areas(&c, &fa, &ta);
            if (lead) {
                st.color = !strcmp(wheels[w], "ws1_left") ? 0 : 1, st.width_px = 2.4;
                if (fa + ta > 0)
                    snprintf(lab, sizeof lab, "%s: %.0f %% of the worn area on the flange", wheels[w],
                             100 * fa / (fa + ta));
                else snprintf(lab, sizeof lab, "%s: no wear", wheels[w]);
                if (fa + ta > 0 && wl + 80 < where_n)
                    wl += (size_t)snprintf(where + wl, where_n - wl, "%s%s wore mostly on the %s (%.0f %% flange)",
                                           wl ? "; " : "", wheels[w], fa > ta ? "flange" : "tread",
                                           100 * fa / (fa + ta));
            } else {
                st.color = RW_COLOR_GREY, st.width_px = 1.0, st.in_legend = !others;
                snprintf(lab, sizeof lab, "other wheels");
                others = 1;
            }
            rc = rw_axes_line(a, c.y, c.d, c.n, lab, &st);
        }
        depth_free(&c);
        dyn_profile_free(p0), dyn_profile_free(p1);
    }
    if (rc == 0 && ymin < ymax) rw_axes_xlim(a, ymin - 2, ymax + 2);
    if (rc) {
        rw_figure_free(f);
        return rc;
    }
    return rw_report_figure(r, f, "campaign_wear_zones",
                            "Wear depth (new minus worn, normal to the new profile) over the lateral position on "
                            "the wheel after the last step, every wheel; red zone: flange (S < -26 mm), green "
                            "zone: tread. The legend gives the share of the removed cross-section area on the "
                            "flange for the leading wheels.");
}

/* Curve classes with rail profiles at step 0: files step0000_CLASS_outer.prr (curves; inner is the
 * other) or step0000_CLASS_left.prr (tangent track; right is the other). tangent[k] says which. */
static int rail_classes(const char *dir, char names[][64], int *tangent, int max)
{
    char path[4200];
    snprintf(path, sizeof path, "%s/profiles", dir);
    DIR *d = opendir(path);
    if (!d) return 0;
    int n = 0;
    struct dirent *e;
    while ((e = readdir(d)) && n < max) {
        const char *s = e->d_name;
        size_t L = strlen(s), suf;
        int tan;
        if (strncmp(s, "step0000_", 9)) continue;
        if (L > 9 + 10 && !strcmp(s + L - 10, "_outer.prr")) suf = 10, tan = 0;
        else if (L > 9 + 9 && !strcmp(s + L - 9, "_left.prr")) suf = 9, tan = 1;
        else continue;
        size_t k = L - 9 - suf;
        if (k >= 64) continue;
        memcpy(names[n], s + 9, k);
        names[n][k] = 0;
        tangent[n] = tan;
        n++;
    }
    closedir(d);
    /* sorted for a stable report */
    for (int i = 1; i < n; i++)
        for (int j = i; j > 0 && strcmp(names[j - 1], names[j]) > 0; j--) {
            char t[64];
            memcpy(t, names[j], 64), memcpy(names[j], names[j - 1], 64), memcpy(names[j - 1], t, 64);
            int tt = tangent[j];
            tangent[j] = tangent[j - 1], tangent[j - 1] = tt;
        }
    return n;
}

int rw_report_build_campaign(rw_report *r, const char *dir)
{
    char path[4400];
    rw_kv kv;
    snprintf(path, sizeof path, "%s/summary.json", dir);
    int rc = rw_kv_read_json(&kv, path);
    if (rc) return rc;
    rw_table h;
    snprintf(path, sizeof path, "%s/history.csv", dir);
    rc = rw_table_read(&h, path);
    if (rc) {
        rw_kv_free(&kv);
        return rc;
    }
    double lim[3] = {rw_kv_num(&kv, "limits.Sh_max_mm", 36.0), rw_kv_num(&kv, "limits.Sd_min_mm", 22.0),
                     rw_kv_num(&kv, "limits.qR_min_mm", 6.5)};
    double interval = rw_kv_num(&kv, "reprofiling_interval_km", NAN);
    double distance = rw_kv_num(&kv, "distance_km", NAN);
    const char *lw = rw_kv_get(&kv, "limiting_wheel"), *lp = rw_kv_get(&kv, "limiting_parameter");
    if (!lw) lw = "none";
    if (!lp) lp = "none";

    /* summary table */
    const char *v;
    if ((v = rw_kv_get(&kv, "mission"))) rw_report_row(r, "mission", v);
    if ((v = rw_kv_get(&kv, "inputs.mission_file"))) rw_report_row(r, "mission file", v);
    if (isfinite(interval)) rw_report_rowf(r, "reprofiling interval [km]", "%.0f", interval);
    else rw_report_rowf(r, "reprofiling interval [km]", "not reached within %.0f km", distance);
    rw_report_row(r, "limiting parameter", lp);
    rw_report_row(r, "limiting wheel", lw);
    double projected = rw_kv_num(&kv, "projected_interval_km", NAN);
    if (!isfinite(interval) && isfinite(projected)) {
        const char *pp = rw_kv_get(&kv, "projected_limiting_parameter"), *pw = rw_kv_get(&kv, "projected_limiting_wheel");
        rw_report_rowf(r, "projected interval [km]", "%.0f (%s on %s; linear trend of %.0f-%.0f km, extrapolated)",
                       projected, pp ? pp : "?", pw ? pw : "?", rw_kv_num(&kv, "projection_basis_km[0]", NAN),
                       rw_kv_num(&kv, "projection_basis_km[1]", NAN));
    }
    rw_report_rowf(r, "limits [mm]", "Sh <= %.1f, Sd >= %.1f, qR >= %.1f", lim[0], lim[1], lim[2]);
    double rail_km = rw_kv_num(&kv, "rail_limit_km", NAN);
    if (isfinite(rail_km))
        rw_report_rowf(r, "rail limit reached [km]", "%.0f (%s of %s; limits W1 %.1f, W3 %.1f mm)", rail_km,
                       rw_kv_get(&kv, "rail_limit_parameter"), rw_kv_get(&kv, "rail_limit_rail"),
                       rw_kv_num(&kv, "limits.W1_max_mm", 0), rw_kv_num(&kv, "limits.W3_max_mm", 0));
    else if (rw_kv_get(&kv, "rail_limit_km"))
        rw_report_rowf(r, "rail limit reached [km]", "not reached (limits W1 %.1f, W3 %.1f mm)",
                       rw_kv_num(&kv, "limits.W1_max_mm", 0), rw_kv_num(&kv, "limits.W3_max_mm", 0));
    if (isfinite(distance)) rw_report_rowf(r, "distance run [km]", "%.1f", distance);
    if ((v = rw_kv_get(&kv, "steps"))) rw_report_row(r, "wear steps", v);
    if ((v = rw_kv_get(&kv, "cases"))) rw_report_row(r, "dynamics cases per step", v);
    if ((v = rw_kv_get(&kv, "wear_law"))) rw_report_row(r, "wear law", v);
    char wheels[16][24];
    int nw = wheel_names(&h, wheels, 16);
    if (h.nrow > 0) {
        for (int w = 0; w < nw; w++) {
            if (strncmp(wheels[w], "ws1_", 4) && strcmp(wheels[w], lw)) continue;
            char c[3][512];
            snprintf(c[0], 512, "%s_Sh_mm", wheels[w]);
            snprintf(c[1], 512, "%s_Sd_mm", wheels[w]);
            snprintf(c[2], 512, "%s_qR_mm", wheels[w]);
            int i0 = rw_table_col(&h, c[0]), i1 = rw_table_col(&h, c[1]), i2 = rw_table_col(&h, c[2]);
            if (i0 < 0 || i1 < 0 || i2 < 0) continue;
            size_t a = 0, b = h.nrow - 1;
            char key[512];
            snprintf(key, sizeof key, "%s Sh / Sd / qR new -> last [mm]", wheels[w]);
            rw_report_rowf(r, key, "%.2f / %.2f / %.2f -> %.2f / %.2f / %.2f", h.num[i0][a], h.num[i1][a], h.num[i2][a],
                           h.num[i0][b], h.num[i1][b], h.num[i2][b]);
        }
    }
    if ((v = rw_kv_get(&kv, "wall_s"))) rw_report_rowf(r, "wall time [s]", "%.1f", strtod(v, NULL));
    if ((v = rw_kv_get(&kv, "threads"))) rw_report_row(r, "threads", v);
    if ((v = rw_kv_get(&kv, "versions.railwear"))) rw_report_row(r, "railwear version", v);

    char head[512];
    if (isfinite(interval))
        snprintf(head, sizeof head, "Reprofile the wheels after %.0f km: %s of %s reaches its limit first.", interval, lp,
                 lw);
    else if (isfinite(projected))
        snprintf(head, sizeof head,
                 "No wheel reached a reprofiling limit within %.0f km; the wear trend projects reprofiling after about "
                 "%.0f km (%s of %s).",
                 distance, projected, rw_kv_get(&kv, "projected_limiting_parameter"),
                 rw_kv_get(&kv, "projected_limiting_wheel"));
    else
        snprintf(head, sizeof head,
                 "No wheel reached a reprofiling limit within %.0f km (Sh %.1f / Sd %.1f / qR %.1f mm).", distance,
                 lim[0], lim[1], lim[2]);
    rw_report_headline(r, head);

    int steps[3];
    double km[3];
    int ns = choose_steps(&h, steps, km);
    if (ns < 1 || nw < 1) {
        rc = rw_report_note(r, "history.csv has no rows or no wheel columns: no plots.");
        goto done;
    }
    rc = params_figure(r, &h, wheels, nw, lim, interval, lw, distance, projected);
    if (rc) goto done;
    if (ns < 2) {
        rc = rw_report_note(r, "Only the initial state is recorded (no wear step yet): no profile plots.");
        goto done;
    }
    char where[400];
    rc = zones_figure(r, dir, wheels, nw, steps[ns - 1], km[ns - 1], where, sizeof where);
    if (rc) goto done;
    if (where[0]) {
        char line[480];
        snprintf(line, sizeof line, "Where: %s.", where);
        rw_report_headline(r, line);
    }
    rc = rw_report_wear_rates_figure(r, dir, steps[ns - 1], km[ns - 1]);
    if (rc == 0) rc = rw_report_contact_figures(r, dir, "campaign", "leading wheelset, new and worn, on new rails");
    if (rc) goto done;
    for (int w = 0; w < nw && rc == 0; w++) {
        if (strncmp(wheels[w], "ws1_", 4) && strcmp(wheels[w], lw)) continue;
        char fig[512], title[512], cap[1024];
        snprintf(fig, sizeof fig, "campaign_wheel_%s", wheels[w]);
        snprintf(title, sizeof title, "Wheel %s: profile new vs worn and wear depth", wheels[w]);
        snprintf(cap, sizeof cap,
                 "Wheel %s (EN 13715 frame: S lateral, z down, flange at negative S): new profile dashed, worn "
                 "profiles at the middle and last recorded steps; lower panel: wear depth, new minus worn, "
                 "measured along the new profile's normal, plotted at the lateral position of the new profile.",
                 wheels[w]);
        double md, fs;
        rc = profile_figure(r, dir, wheels[w], 1, steps, km, ns, title, fig, cap, &md, &fs);
    }
    if (rc) goto done;
    /* rails per curve class */
    char classes[16][64];
    int tangent[16];
    int nc = rail_classes(dir, classes, tangent, 16);
    for (int c = 0; c < nc && rc == 0; c++) {
        for (int side = 0; side < 2 && rc == 0; side++) {
            char name[96], fig[512], title[512], cap[1024];
            snprintf(name, sizeof name, "%s_%s", classes[c], tangent[c] ? (side ? "right" : "left") : (side ? "inner" : "outer"));
            /* did this rail evolve? peak depth at the last step */
            dyn_profile *p0 = NULL, *p1 = NULL;
            depth_curve dc = {0};
            rc = load(dir, 0, name, "prr", &p0);
            if (rc == 0) rc = load(dir, steps[ns - 1], name, "prr", &p1);
            if (rc == 0) rc = depth_normal(p0, p1, &dc);
            double peak = 0;
            for (size_t i = 0; rc == 0 && i < dc.n; i++)
                if (isfinite(dc.d[i])) peak = fmax(peak, dc.d[i]);
            depth_free(&dc);
            dyn_profile_free(p0), dyn_profile_free(p1);
            if (rc) break;
            if (peak < 1e-3) {
                snprintf(cap, sizeof cap, "Rail %s: no visible wear (peak depth %.4f mm), no plot.", name, peak);
                rc = rw_report_note(r, cap);
                continue;
            }
            char lower[96];
            size_t k = 0;
            for (; name[k] && k + 1 < sizeof lower; k++)
                lower[k] = (name[k] >= 'A' && name[k] <= 'Z') ? (char)(name[k] - 'A' + 'a')
                           : ((name[k] >= 'a' && name[k] <= 'z') || (name[k] >= '0' && name[k] <= '9')) ? name[k]
                                                                                                       : '_';
            lower[k] = 0;
            snprintf(fig, sizeof fig, "campaign_rail_%s", lower);
            snprintf(title, sizeof title, "Rail, curve class %s, %s rail: profile new vs worn and wear depth", classes[c],
                     tangent[c] ? (side ? "right" : "left") : (side ? "inner" : "outer"));
            snprintf(cap, sizeof cap,
                     "Rail %s (canonical frame: y toward the field side, gauge face at negative y, z down); new "
                     "profile dashed, worn profiles at the middle and last steps; lower panel: wear depth normal "
                     "to the new profile.",
                     name);
            double md;
            rc = profile_figure(r, dir, name, 0, steps, km, ns, title, fig, cap, &md, NULL);
        }
    }
done:
    rw_table_free(&h);
    rw_kv_free(&kv);
    return rc;
}
