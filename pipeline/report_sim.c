/* railwear report — the section of a `sim` run directory: forces of the leading wheelset along the
 * track (Y, Q, Y/Q with the Nadal limit), where the contact sits on the wheel (flange zone shaded),
 * wheelset lateral shift and, on flexible track, the dynamic gauge. Input columns: cmd_sim.c. */
#include "report.h"

#include "dyn/error.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

/* Lateral position on the wheel below which the contact is on the flange (EN 13715 S, mm): the
 * flange root of S1002-like profiles; the same boundary as the campaign's wear-zone plot. */
#define FLANGE_ZONE_S_MM (-26.0)

int rw_report_detect_sim(const char *dir)
{
    return rw_report_has_file(dir, "summary.json") && rw_report_has_file(dir, "timeseries.csv.gz");
}

static const double *col(const rw_table *t, const char *name)
{
    int c = rw_table_col(t, name);
    return c < 0 ? NULL : t->num[c];
}

/* y scaled by k (N -> kN) into a new array. */
static double *scaled(const double *y, size_t n, double k)
{
    double *o = malloc((n ? n : 1) * sizeof *o);
    if (o)
        for (size_t i = 0; i < n; i++) o[i] = y[i] * k;
    return o;
}

static int line_k(rw_axes *a, const double *x, const double *y, size_t n, double k, const char *label, int color)
{
    double *v = scaled(y, n, k);
    if (!v) return dyn_error_set(DYN_ENOMEM, NULL, 0, "out of memory");
    rw_style st = RW_STYLE_INIT;
    st.color = color;
    int rc = rw_axes_line(a, x, v, n, label, &st);
    free(v);
    return rc;
}

static void summary_rows(rw_report *r, const rw_kv *kv)
{
    static const char *const keys[][2] = {
        {"case", "case"}, {"case_file", "case file"}, {"vehicle", "vehicle"}, {"track", "track"},
        {"speed_kmh", "speed [km/h]"}, {"speed_mode", "speed mode"}, {"creep_model", "creep model"},
        {"flexible_track", "flexible track"}, {"mu", "friction coefficient (tread)"},
        {"mu_flange", "friction coefficient (flange)"}, {"sim_time_s", "simulated time [s]"},
        {"n_samples", "output samples"}, {"n_patches", "contact patches recorded"},
        {"max_YQ", "max Y/Q (all wheels)"}, {"nadal_limit", "Nadal limit Y/Q"}, {"max_sumY_N", "max sum Y [N]"},
        {"wall_time_s", "wall time [s]"}, {"real_time_factor", "real-time factor"}, {"version", "railwear version"}};
    for (size_t i = 0; i < sizeof keys / sizeof keys[0]; i++) {
        const char *v = rw_kv_get(kv, keys[i][0]);
        if (v) rw_report_row(r, keys[i][1], v);
    }
    /* per wheel of the leading wheelset */
    for (size_t w = 0; w < 64; w++) {
        char k[64];
        snprintf(k, sizeof k, "wheels[%zu].wheelset", w);
        const char *ws = rw_kv_get(kv, k);
        if (!ws) break;
        if (strcmp(ws, "0") != 0) continue;
        snprintf(k, sizeof k, "wheels[%zu].side", w);
        const char *side = rw_kv_get(kv, k);
        const char *fields[][2] = {{"max_YQ", "max Y/Q"}, {"max_Y_N", "max Y [N]"}, {"max_Q_N", "max Q [N]"},
                                   {"max_contact_angle_deg", "max contact angle [deg]"}};
        for (size_t f = 0; f < 4; f++) {
            snprintf(k, sizeof k, "wheels[%zu].%s", w, fields[f][0]);
            const char *v = rw_kv_get(kv, k);
            char label[128];
            snprintf(label, sizeof label, "leading wheelset, %s wheel: %s", side ? side : "?", fields[f][1]);
            if (v) rw_report_row(r, label, v);
        }
    }
}

int rw_report_build_sim(rw_report *r, const char *dir)
{
    char path[4400];
    rw_kv kv;
    snprintf(path, sizeof path, "%s/summary.json", dir);
    int rc = rw_kv_read_json(&kv, path);
    if (rc) return rc;
    summary_rows(r, &kv);
    rw_table t;
    snprintf(path, sizeof path, "%s/timeseries.csv.gz", dir);
    rc = rw_table_read(&t, path);
    if (rc) {
        rw_kv_free(&kv);
        return rc;
    }
    double nadal = NAN;
    const char *nv = rw_kv_get(&kv, "nadal_limit");
    if (nv) nadal = strtod(nv, NULL);
    const char *mq = rw_kv_get(&kv, "max_YQ");
    if (mq && isfinite(nadal)) {
        char h[256];
        double m = strtod(mq, NULL);
        snprintf(h, sizeof h, "Maximum Y/Q %.2f is %s the Nadal limit %.2f (derailment criterion).", m,
                 m < nadal ? "below" : "ABOVE", nadal);
        rw_report_headline(r, h);
    }

    size_t n = t.nrow;
    const double *s = col(&t, "ws0_s_m");
    if (!s) s = col(&t, "s_m");
    static const char *const side[2] = {"L", "R"};
    static const char *const side_long[2] = {"left wheel", "right wheel"};
    if (!s || n < 2) {
        rc = rw_report_note(r, "The time series has fewer than 2 samples or no track position: no plots.");
        goto done;
    }

    /* Y, Q, Y/Q */
    {
        rw_figure *f = NULL;
        rc = rw_figure_create(&f, 1200, 820, 3, 1, "Leading wheelset: wheel-rail forces along the track");
        if (rc) goto done;
        rw_axes *aY = rw_figure_axes(f, 0, 0), *aQ = rw_figure_axes(f, 1, 0), *aR = rw_figure_axes(f, 2, 0);
        rw_axes_labels(aY, "Lateral force Y", "track position s [m]", "Y [kN]");
        rw_axes_labels(aQ, "Vertical force Q", "track position s [m]", "Q [kN]");
        rw_axes_labels(aR, "Derailment quotient Y/Q", "track position s [m]", "Y/Q [-]");
        for (int k = 0; k < 2 && rc == 0; k++) {
            char name[64];
            const double *v;
            snprintf(name, sizeof name, "ws0%s_Y_N", side[k]);
            if ((v = col(&t, name))) rc = line_k(aY, s, v, n, 1e-3, side_long[k], k);
            snprintf(name, sizeof name, "ws0%s_Q_N", side[k]);
            if (rc == 0 && (v = col(&t, name))) rc = line_k(aQ, s, v, n, 1e-3, side_long[k], k);
            snprintf(name, sizeof name, "ws0%s_YQ", side[k]);
            if (rc == 0 && (v = col(&t, name))) rc = line_k(aR, s, v, n, 1.0, side_long[k], k);
        }
        if (rc == 0 && isfinite(nadal)) {
            rw_style lim = RW_STYLE_INIT;
            lim.color = RW_COLOR_RED, lim.dash = RW_LINE_DASHED, lim.width_px = 1.5;
            char lab[64];
            snprintf(lab, sizeof lab, "Nadal limit %.2f", nadal);
            rc = rw_axes_hline(aR, nadal, lab, &lim);
        }
        if (rc == 0)
            rc = rw_report_figure(r, f, "sim_forces",
                                  "Y (lateral), Q (vertical) and Y/Q of the left and right wheels of the leading "
                                  "wheelset along the track; the dashed red line is the Nadal limit of the flange "
                                  "angle and friction in use.");
        else rw_figure_free(f);
        if (rc) goto done;
    }

    /* contact position on the wheel; wheelset shift */
    {
        rw_figure *f = NULL;
        rc = rw_figure_create(&f, 1200, 560, 2, 1, "Leading wheelset: where the wheels touch the rails");
        if (rc) goto done;
        rw_axes *aC = rw_figure_axes(f, 0, 0), *aS = rw_figure_axes(f, 1, 0);
        rw_axes_labels(aC, "Contact position on the wheel profile", "track position s [m]",
                       "S on wheel [mm]");
        rw_axes_labels(aS, "Wheelset lateral shift and angle of attack", "track position s [m]",
                       "y [mm] / aoa [mrad]");
        for (int k = 0; k < 2 && rc == 0; k++) {
            char name[64];
            snprintf(name, sizeof name, "ws0%s_y_wheel_mm", side[k]);
            const double *v = col(&t, name);
            if (v) {
                rw_style st = RW_STYLE_INIT;
                st.color = k, st.width_px = 4;
                rc = rw_axes_markers(aC, s, v, n, side_long[k], &st);
            }
        }
        if (rc == 0) rc = rw_axes_yspan(aC, -80, FLANGE_ZONE_S_MM, "flange", RW_COLOR_RED);
        if (rc == 0) rc = rw_axes_yspan(aC, FLANGE_ZONE_S_MM, 80, "tread", 2);
        const double *y = col(&t, "ws0_y_mm"), *aoa = col(&t, "ws0_aoa_mrad");
        if (rc == 0 && y) rc = line_k(aS, s, y, n, 1.0, "lateral shift y [mm]", 0);
        if (rc == 0 && aoa) rc = line_k(aS, s, aoa, n, 1.0, "angle of attack [mrad]", 1);
        if (rc == 0) {
            /* the flange zone is only shown if the data reach it: fix the contact panel's range */
            double lo = INFINITY, hi = -INFINITY;
            for (int k = 0; k < 2; k++) {
                char name[64];
                snprintf(name, sizeof name, "ws0%s_y_wheel_mm", side[k]);
                const double *v = col(&t, name);
                for (size_t i = 0; v && i < n; i++)
                    if (isfinite(v[i])) lo = fmin(lo, v[i]), hi = fmax(hi, v[i]);
            }
            if (lo <= hi) rw_axes_ylim(aC, fmin(lo - 3, FLANGE_ZONE_S_MM - 8), fmax(hi + 3, FLANGE_ZONE_S_MM + 20));
            rc = rw_report_figure(r, f, "sim_contact",
                                  "Lateral position S of the contact point on each wheel of the leading wheelset "
                                  "(EN 13715 frame: 0 at the measuring circle, flange at negative S; shaded red: "
                                  "flange, S < -26 mm; green: tread), and the wheelset's lateral shift and angle "
                                  "of attack.");
        } else rw_figure_free(f);
        if (rc) goto done;
    }

    /* dynamic gauge on flexible track */
    {
        const double *g = col(&t, "ws0_gauge_dyn_mm"), *gw = col(&t, "ws0_gauge_widening_mm");
        if (g || gw) {
            rw_figure *f = NULL;
            rc = rw_figure_create(&f, 1200, 340, 1, 1, "Leading wheelset: dynamic track gauge");
            if (rc) goto done;
            rw_axes *a = rw_figure_axes(f, 0, 0);
            rw_axes_labels(a, NULL, "track position s [m]", g ? "gauge [mm]" : "gauge widening [mm]");
            rc = line_k(a, s, g ? g : gw, n, 1.0, g ? "dynamic gauge" : "gauge widening", 0);
            if (rc == 0)
                rc = rw_report_figure(r, f, "sim_gauge",
                                      "Dynamic gauge under the leading wheelset (flexible track: rails displaced "
                                      "by the wheel forces).");
            else rw_figure_free(f);
        } else rc = rw_report_note(r, "Rigid track: no dynamic gauge (set flexible track in the case to get it).");
    }
    if (rc == 0) rc = rw_report_contact_figures(r, dir, "sim", "leading wheelset on the track's rails");
done:
    rw_table_free(&t);
    rw_kv_free(&kv);
    return rc;
}
