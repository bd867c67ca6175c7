/* railwear report — the section of a `gap` run directory (files: pipeline/cmd_gap.c, docs/gap.md):
 *  - summary: case, measured file, alignment (lag, values, missing, outliers), verdict, and one row per
 *    fitted candidate effect (held-out RMS before -> after, shrink, parameters with their 1-sigma);
 *  - where the residual lies: its energy shares by track zone and by channel, as bars;
 *  - measured, baseline and corrected traces of the channels that carry most of the residual.
 * Everything comes from summary.json and traces.csv.gz; the report never reruns the dynamics. */
#include "report.h"

#include "dyn/error.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#define MAX_BARS 12
#define MAX_TRACES 4

int rw_report_detect_gap(const char *dir)
{
    return rw_report_has_file(dir, "summary.json") && rw_report_has_file(dir, "traces.csv.gz");
}

/* "a=1.5 +- 0.02, b=..." of ranking[i].params (and params_sd). */
static void params_text(const rw_kv *kv, int i, char *buf, size_t n)
{
    char pre[64];
    int L = snprintf(pre, sizeof pre, "ranking[%d].params.", i);
    size_t len = 0;
    buf[0] = 0;
    for (size_t k = 0; k < kv->n && len + 96 < n; k++) {
        if (strncmp(kv->key[k], pre, (size_t)L)) continue;
        const char *name = kv->key[k] + L;
        char sdkey[256];
        snprintf(sdkey, sizeof sdkey, "ranking[%d].params_sd.%s", i, name);
        double v = strtod(kv->value[k], NULL), sd = rw_kv_num(kv, sdkey, NAN);
        len += (size_t)snprintf(buf + len, n - len, "%s%s = %.4g", len ? ", " : "", name, v);
        if (isfinite(sd) && sd > 0 && len + 32 < n) len += (size_t)snprintf(buf + len, n - len, " +- %.2g", sd);
        else if (len + 32 < n) len += (size_t)snprintf(buf + len, n - len, " (1-sigma not available)");
    }
}

/* Horizontal bars of the shares in list KEY[i].NAME / KEY[i].share. */
static int bars(rw_axes *a, const rw_kv *kv, const char *list, const char *name_key, const char *title)
{
    rw_axes_labels(a, title, "share of the residual energy [%]", NULL);
    rw_axes_legend(a, RW_LEGEND_NONE);
    int n = 0, rc = 0;
    for (; n < MAX_BARS && rc == 0; n++) {
        char k1[96], k2[96];
        snprintf(k1, sizeof k1, "%s[%d].%s", list, n, name_key);
        snprintf(k2, sizeof k2, "%s[%d].share", list, n);
        const char *label = rw_kv_get(kv, k1);
        double share = rw_kv_num(kv, k2, NAN);
        if (!label || !isfinite(share)) break;
        double x[2] = {0, 100 * share}, y[2] = {-n, -n};
        rw_style st = RW_STYLE_INIT;
        st.color = 0, st.width_px = 14, st.in_legend = 0;
        rc = rw_axes_line(a, x, y, 2, NULL, &st);
        char t[160];
        snprintf(t, sizeof t, "%s  %.1f %%", label, 100 * share);
        if (rc == 0) rc = rw_axes_text(a, 100 * share + 1.5, -n - 0.15, t);
    }
    rw_axes_xlim(a, 0, 130);
    rw_axes_ylim(a, -(n > 0 ? n : 1) + 0.4, 0.6);
    return rc;
}

/* Trace columns "<channel>_measured" that belong to where[i] (type and wheelset), the one with the
 * largest residual energy; -1 if none. Wear outcomes are named as in history.csv (ws1_left_Sd_mm:
 * wheelsets from 1). */
static int trace_column(const rw_table *t, const char *type, int ws, int wear, const int *taken, int ntaken)
{
    int best = -1;
    double best_e = -1;
    char pre[32];
    snprintf(pre, sizeof pre, "ws%d", ws + wear);
    size_t lp = strlen(pre);
    for (size_t c = 0; c < t->ncol; c++) {
        const char *s = t->names[c];
        size_t L = strlen(s);
        if (strncmp(s, pre, lp) || L < 9 || strcmp(s + L - 9, "_measured")) continue;
        const char *rest = s + lp;
        if (*rest == 'L' || *rest == 'R') rest++;
        else if (wear && !strncmp(rest, "_left", 5)) rest += 5;
        else if (wear && !strncmp(rest, "_right", 6)) rest += 6;
        if (*rest != '_' || strncmp(rest + 1, type, strlen(type)) || rest + 1 + strlen(type) != s + L - 9) continue;
        int dup = 0;
        for (int q = 0; q < ntaken; q++) dup |= taken[q] == (int)c;
        if (dup || c + 1 >= t->ncol) continue;
        double e = 0;
        for (size_t i = 0; i < t->nrow; i++) {
            double d = t->num[c][i] - t->num[c + 1][i];
            if (isfinite(d)) e += d * d;
        }
        if (e > best_e) best_e = e, best = (int)c;
    }
    return best;
}

static int traces_figure(rw_report *r, const char *dir, const rw_kv *kv, const char *effect)
{
    char path[4400];
    snprintf(path, sizeof path, "%s/traces.csv.gz", dir);
    rw_table t;
    int rc = rw_table_read(&t, path);
    if (rc) return rc;
    int cs = rw_table_col(&t, "s_m"), pick[MAX_TRACES], np = 0, wear = cs < 0;
    if (wear) cs = rw_table_col(&t, "distance_km");
    char types[MAX_TRACES][48];
    for (int i = 0; cs >= 0 && np < MAX_TRACES && i < 64; i++) {
        char k1[64], k2[64];
        snprintf(k1, sizeof k1, "where[%d].channel", i);
        snprintf(k2, sizeof k2, "where[%d].wheelset", i);
        const char *type = rw_kv_get(kv, k1);
        double ws = rw_kv_num(kv, k2, NAN);
        if (!type || !isfinite(ws)) break;
        int dup = 0;
        for (int q = 0; q < np; q++) dup |= !strcmp(types[q], type);
        if (dup) continue;
        int c = trace_column(&t, type, (int)ws, wear, pick, np);
        if (c < 0) continue;
        snprintf(types[np], sizeof types[np], "%s", type);
        pick[np++] = c;
    }
    if (np == 0) {
        rw_table_free(&t);
        return rw_report_note(r, "traces.csv.gz has none of the channels named in the where list: no trace plot.");
    }
    rw_figure *f = NULL;
    char title[200];
    snprintf(title, sizeof title, "Measured, baseline and corrected (%s) traces of the channels with the largest residual",
             effect ? effect : "no effect fitted");
    rc = rw_figure_create(&f, 1200, 240.0 * np + 70, np, 1, title);
    for (int q = 0; q < np && rc == 0; q++) {
        rw_axes *a = rw_figure_axes(f, q, 0);
        int c = pick[q];
        char name[96];
        size_t L = strlen(t.names[c]) - 9;
        snprintf(name, sizeof name, "%.*s", (int)(L < 90 ? L : 90), t.names[c]);
        rw_axes_labels(a, name, q != np - 1 ? NULL : wear ? "distance run [km]" : "track position s [m]", name);
        rw_axes_legend(a, RW_LEGEND_UPPER_RIGHT);
        if (t.nrow > 1) rw_axes_xlim(a, t.num[cs][0], t.num[cs][t.nrow - 1]);
        static const char *const lab[3] = {"measured", "baseline (model as given)", "corrected (fitted effect)"};
        /* measured drawn last, thin, so that it stays visible over a corrected trace that fits it */
        for (int kk = 0; kk < 3 && rc == 0 && c + 2 < (int)t.ncol; kk++) {
            int k = (kk + 1) % 3;
            rw_style st = RW_STYLE_INIT;
            st.color = k == 0 ? RW_COLOR_GREY : k - 1;
            st.width_px = k == 0 ? 1.0 : 1.8;
            if (k == 1) st.dash = RW_LINE_DASHED;
            rc = rw_axes_line(a, t.num[cs], t.num[c + k], t.nrow, lab[k], &st);
        }
    }
    rw_table_free(&t);
    if (rc) {
        rw_figure_free(f);
        return rc;
    }
    return rw_report_figure(r, f, "gap_traces",
                            "Measured data (grey, aligned by the estimated lag, outliers removed), the simulation of "
                            "the case as given (baseline, dashed) and with the leading effect at its fitted "
                            "parameters (corrected), for the channels that carry the largest parts of the residual "
                            "(one wheel or wheelset each). Data: traces.csv.gz.");
}

int rw_report_build_gap(rw_report *r, const char *dir)
{
    char path[4400];
    rw_kv kv;
    snprintf(path, sizeof path, "%s/summary.json", dir);
    int rc = rw_kv_read_json(&kv, path);
    if (rc) return rc;
    const char *v, *sig = rw_kv_get(&kv, "significant");
    int significant = sig && !strcmp(sig, "true");
    const char *lead = rw_kv_get(&kv, "ranking[0].effect");
    if ((v = rw_kv_get(&kv, "case"))) rw_report_row(r, "case", v);
    if ((v = rw_kv_get(&kv, "measured"))) rw_report_row(r, "measured data", v);
    rw_report_row(r, "verdict", significant ? "significant: the leading effect explains the gap"
                                            : "no significant effect: none of the candidates explains the gap");
    const char *data = rw_kv_get(&kv, "data");
    if (data && !strcmp(data, "wear_outcomes"))
        rw_report_rowf(r, "data", "wear outcomes against distance (later distances held out); %.0f values used, "
                       "%.0f missing, %.0f outliers removed", rw_kv_num(&kv, "alignment.values_used", NAN),
                       rw_kv_num(&kv, "alignment.missing", NAN), rw_kv_num(&kv, "alignment.outliers_removed", NAN));
    else
        rw_report_rowf(r, "alignment", "lag %.2f m; %.0f values used, %.0f missing, %.0f outliers removed",
                       rw_kv_num(&kv, "alignment.lag_m", NAN), rw_kv_num(&kv, "alignment.values_used", NAN),
                       rw_kv_num(&kv, "alignment.missing", NAN), rw_kv_num(&kv, "alignment.outliers_removed", NAN));
    for (int i = 0; i < 16; i++) {
        char k[64], key[96], pt[600];
        snprintf(k, sizeof k, "ranking[%d].effect", i);
        const char *e = rw_kv_get(&kv, k);
        if (!e) break;
        snprintf(k, sizeof k, "ranking[%d].fitted", i);
        const char *fitted = rw_kv_get(&kv, k);
        snprintf(key, sizeof key, "%d. %s", i + 1, e);
        if (!fitted || strcmp(fitted, "true")) {
            snprintf(k, sizeof k, "ranking[%d].signature", i);
            rw_report_rowf(r, key, "not fitted (signature %.2f)", rw_kv_num(&kv, k, NAN));
            continue;
        }
        params_text(&kv, i, pt, sizeof pt);
        char kb[64], ka[64], ks[64];
        snprintf(kb, sizeof kb, "ranking[%d].heldout_rms_before", i);
        snprintf(ka, sizeof ka, "ranking[%d].heldout_rms_after", i);
        snprintf(ks, sizeof ks, "ranking[%d].shrink", i);
        rw_report_rowf(r, key, "held-out RMS %.3f -> %.3f, shrink %.1f %%; %s", rw_kv_num(&kv, kb, NAN), rw_kv_num(&kv, ka, NAN),
                       100 * rw_kv_num(&kv, ks, NAN), pt);
    }
    if ((v = rw_kv_get(&kv, "runs"))) rw_report_row(r, "dynamics runs", v);
    double wall = rw_kv_num(&kv, "wall_s", NAN);
    if (isfinite(wall)) rw_report_rowf(r, "wall time [s]", "%.0f", wall);
    if ((v = rw_kv_get(&kv, "version"))) rw_report_row(r, "railwear version", v);

    char head[600];
    const char *zone = rw_kv_get(&kv, "where_by_zone[0].zone"), *chan = rw_kv_get(&kv, "where_by_channel[0].channel");
    if (significant && lead)
        snprintf(head, sizeof head, "The gap is explained by %s: held-out RMS shrinks by %.0f %% once it is fitted.", lead,
                 100 * rw_kv_num(&kv, "ranking[0].shrink", NAN));
    else snprintf(head, sizeof head, "No significant effect: none of the candidate effects explains the gap.");
    rc = rw_report_headline(r, head);
    if (rc == 0 && zone && chan) {
        snprintf(head, sizeof head, "Where: %.0f %% of the residual lies in the zone '%s'; channel type %s carries %.0f %%.",
                 100 * rw_kv_num(&kv, "where_by_zone[0].share", NAN), zone, chan, 100 * rw_kv_num(&kv, "where_by_channel[0].share", NAN));
        rc = rw_report_headline(r, head);
    }
    rw_figure *f = NULL;
    if (rc == 0) rc = rw_figure_create(&f, 1200, 420, 1, 2, "Where the residual (measured - simulated) lies");
    if (rc == 0) rc = bars(rw_figure_axes(f, 0, 0), &kv, "where_by_zone", "zone", "by track zone");
    if (rc == 0) rc = bars(rw_figure_axes(f, 0, 1), &kv, "where_by_channel", "channel", "by channel type");
    if (rc == 0)
        rc = rw_report_figure(r, f, "gap_where",
                              "Shares of the residual energy (squared residuals, each channel scaled by its spread) "
                              "by track zone (left) and by channel type (right); summary.json's where list splits "
                              "them further by wheelset, with the part that is bias.");
    else rw_figure_free(f);
    if (rc == 0) rc = traces_figure(r, dir, &kv, significant ? lead : NULL);
    rw_kv_free(&kv);
    return rc;
}
