/* railwear report — contact geometry of a run (sim and campaign directories).
 *
 * From contact_geometry.csv and conicity.csv (pipeline/contact_geometry.c) two figures:
 *  - contact points vs lateral shift: where each wheel touches its rail (position on the wheel and
 *    on the rail profile) for every lateral shift of the rigid wheelset, per set (new / worn);
 *    contact jumps show as steps, two-point contact as two markers at one shift;
 *  - Δr vs lateral shift and the equivalent conicity vs amplitude (EN 15302), per set.
 * Files absent (runs of older versions): a note instead of the figures. */
#include "report.h"

#include "dyn/error.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#define MAX_SETS 8
#define TOUCH_GAP_MM 0.05 /* a candidate this close to touching counts as a contact point (two-point contact) */

static int set_names(const rw_table *t, int col, char names[][96], int max)
{
    int n = 0;
    for (size_t i = 0; i < t->nrow; i++) {
        int seen = 0;
        for (int k = 0; k < n && !seen; k++) seen = !strcmp(names[k], t->text[col][i]);
        if (!seen && n < max) snprintf(names[n++], 96, "%s", t->text[col][i]);
    }
    return n;
}

static int points_figure(rw_report *r, const rw_table *t, const char *prefix, const char *what)
{
    int cset = rw_table_col(t, "set"), cy = rw_table_col(t, "y_mm"), cside = rw_table_col(t, "side"),
        cgap = rw_table_col(t, "gap_mm"), cw = rw_table_col(t, "y_wheel_mm"), crl = rw_table_col(t, "y_rail_mm");
    if (cset < 0 || cy < 0 || cside < 0 || cgap < 0 || cw < 0 || crl < 0)
        return dyn_error_set(DYN_EINPUT, "contact_geometry.csv", 1, "missing columns");
    char sets[MAX_SETS][96];
    int ns = set_names(t, cset, sets, MAX_SETS);
    rw_figure *f = NULL;
    char title[200];
    snprintf(title, sizeof title, "Contact points vs lateral shift of the %s (rigid wheelset, free to roll)", what);
    int rc = rw_figure_create(&f, 1200, 820, 2, 2, title);
    double *x = malloc((t->nrow + 1) * sizeof *x), *y = malloc((t->nrow + 1) * sizeof *y);
    if (rc == 0 && (!x || !y)) rc = dyn_error_set(DYN_ENOMEM, NULL, 0, "out of memory");
    static const char *const side[2] = {"left", "right"};
    for (int row = 0; row < 2 && rc == 0; row++)
        for (int s = 0; s < 2 && rc == 0; s++) {
            rw_axes *a = rw_figure_axes(f, row, s);
            char pt[96];
            snprintf(pt, sizeof pt, "%s %s", side[s], row ? "rail" : "wheel");
            rw_axes_labels(a, pt, "lateral shift of the wheelset y [mm]  (+ to the right)",
                           row ? "contact position on the rail [mm]  (gauge face < 0)"
                               : "contact position on the wheel S [mm]  (flange < 0)");
            rw_axes_legend(a, s ? RW_LEGEND_UPPER_RIGHT : RW_LEGEND_UPPER_LEFT);
            for (int k = 0; k < ns && rc == 0; k++) {
                size_t n = 0;
                for (size_t i = 0; i < t->nrow; i++) {
                    if (strcmp(t->text[cset][i], sets[k]) || strcmp(t->text[cside][i], side[s])) continue;
                    if (!(t->num[cgap][i] <= TOUCH_GAP_MM)) continue;
                    x[n] = t->num[cy][i], y[n] = t->num[row ? crl : cw][i];
                    n++;
                }
                if (n == 0) continue;
                rw_style st = RW_STYLE_INIT;
                st.color = k, st.width_px = k ? 3.0 : 4.5;
                rc = rw_axes_markers(a, x, y, n, sets[k], &st);
            }
        }
    free(x), free(y);
    if (rc) {
        rw_figure_free(f);
        return rc;
    }
    char name[96], cap[600];
    snprintf(name, sizeof name, "%s_contact_points", prefix);
    snprintf(cap, sizeof cap,
             "Contact points of the %s for each lateral shift y (0.1 mm steps, plus both sides of every contact "
             "jump): position on the wheel profile (top, EN 13715 S) and on the rail profile (bottom, canonical "
             "frame, field side positive) of every point within %.2f mm of touching; a vertical step is a contact "
             "jump, two markers at one y a two-point contact. Data: contact_geometry.csv.",
             what, TOUCH_GAP_MM);
    return rw_report_figure(r, f, name, cap);
}

static int conicity_figure(rw_report *r, const rw_table *g, const rw_table *c, const char *prefix, const char *what,
                           char *headline, size_t hn)
{
    int gset = rw_table_col(g, "set"), gy = rw_table_col(g, "y_mm"), gdr = rw_table_col(g, "dr_mm"),
        gside = rw_table_col(g, "side"), gprim = rw_table_col(g, "primary");
    int cset = rw_table_col(c, "set"), ca = rw_table_col(c, "amplitude_mm"), ct = rw_table_col(c, "tan_gamma_e");
    if (gset < 0 || gy < 0 || gdr < 0 || gside < 0 || gprim < 0 || cset < 0 || ca < 0 || ct < 0)
        return dyn_error_set(DYN_EINPUT, "conicity.csv", 1, "missing columns");
    char sets[MAX_SETS][96];
    int ns = set_names(g, gset, sets, MAX_SETS);
    rw_figure *f = NULL;
    char title[200];
    snprintf(title, sizeof title, "Rolling-radius difference and equivalent conicity of the %s", what);
    int rc = rw_figure_create(&f, 1200, 480, 1, 2, title);
    size_t cap_n = g->nrow + c->nrow + 1;
    double *x = malloc(cap_n * sizeof *x), *y = malloc(cap_n * sizeof *y);
    if (rc == 0 && (!x || !y)) rc = dyn_error_set(DYN_ENOMEM, NULL, 0, "out of memory");
    rw_axes *a0 = rw_figure_axes(f, 0, 0), *a1 = rw_figure_axes(f, 0, 1);
    if (rc == 0) {
        rw_axes_labels(a0, "Rolling-radius difference", "lateral shift y [mm]", "delta r = r_right - r_left [mm]");
        rw_axes_labels(a1, "Equivalent conicity (EN 15302)", "amplitude [mm]", "tan gamma_e [-]");
        rw_axes_legend(a0, RW_LEGEND_UPPER_LEFT);
        rw_axes_legend(a1, RW_LEGEND_UPPER_RIGHT);
        rw_axes_xlim(a1, 0, 8.25);
    }
    size_t hl = 0;
    if (hn) headline[0] = 0;
    for (int k = 0; k < ns && rc == 0; k++) {
        size_t n = 0;
        /* one Δr per shift: the left primary row carries it */
        for (size_t i = 0; i < g->nrow; i++)
            if (!strcmp(g->text[gset][i], sets[k]) && !strcmp(g->text[gside][i], "left") && g->num[gprim][i] == 1)
                x[n] = g->num[gy][i], y[n] = g->num[gdr][i], n++;
        rw_style st = RW_STYLE_INIT;
        st.color = k;
        if (k == 0 && ns > 1) st.dash = RW_LINE_DASHED, st.width_px = 2.6; /* "new" stays visible under a worn set */
        if (n) rc = rw_axes_line(a0, x, y, n, sets[k], &st);
        n = 0;
        double at3 = NAN;
        for (size_t i = 0; i < c->nrow; i++)
            if (!strcmp(c->text[cset][i], sets[k])) {
                x[n] = c->num[ca][i], y[n] = c->num[ct][i];
                if (fabs(x[n] - 3.0) < 1e-9) at3 = y[n];
                n++;
            }
        if (rc == 0 && n) {
            char lab[160];
            if (isfinite(at3)) snprintf(lab, sizeof lab, "%.95s: %.3f at 3 mm", sets[k], at3);
            else snprintf(lab, sizeof lab, "%.95s", sets[k]);
            rc = rw_axes_line(a1, x, y, n, lab, &st);
            rw_style mk = st;
            mk.width_px = 5, mk.in_legend = 0;
            if (rc == 0) rc = rw_axes_markers(a1, x, y, n, NULL, &mk);
        } else if (rc == 0) {
            char note[200];
            snprintf(note, sizeof note, "%.95s: no conicity (no stable equilibrium)", sets[k]);
            rc = rw_axes_text(a1, NAN, NAN, note);
        }
        if (rc == 0 && isfinite(at3) && hl + 80 < hn)
            hl += (size_t)snprintf(headline + hl, hn - hl, "%s%s %.3f", hl ? ", " : "", sets[k], at3);
    }
    free(x), free(y);
    if (rc) {
        rw_figure_free(f);
        return rc;
    }
    char name[96], cap[600];
    snprintf(name, sizeof name, "%s_conicity", prefix);
    snprintf(cap, sizeof cap,
             "Left: rolling-radius difference of the %s against its lateral shift (rigid wheelset free to roll, "
             "as in the dynamics). Right: equivalent conicity tan gamma_e against the amplitude of the kinematic "
             "oscillation by the EN 15302 integration method (railwear conicity --roll-free gives the same "
             "numbers). Data: contact_geometry.csv, conicity.csv.",
             what);
    return rw_report_figure(r, f, name, cap);
}

int rw_report_contact_figures(rw_report *r, const char *dir, const char *prefix, const char *what)
{
    if (!rw_report_has_file(dir, "contact_geometry.csv") || !rw_report_has_file(dir, "conicity.csv"))
        return rw_report_note(r, "No contact_geometry.csv / conicity.csv in the run directory: no contact-geometry plots.");
    char path[4400];
    rw_table g, c;
    snprintf(path, sizeof path, "%s/contact_geometry.csv", dir);
    int rc = rw_table_read(&g, path);
    if (rc) return rc;
    snprintf(path, sizeof path, "%s/conicity.csv", dir);
    rc = rw_table_read(&c, path);
    if (rc) {
        rw_table_free(&g);
        return rc;
    }
    char head[600];
    rc = points_figure(r, &g, prefix, what);
    if (rc == 0) rc = conicity_figure(r, &g, &c, prefix, what, head, sizeof head);
    if (rc == 0 && head[0]) {
        char line[700];
        snprintf(line, sizeof line, "Equivalent conicity at 3 mm amplitude: %s.", head);
        rc = rw_report_headline(r, line);
    }
    rw_table_free(&g);
    rw_table_free(&c);
    return rc;
}
