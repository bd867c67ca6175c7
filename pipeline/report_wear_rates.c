/* railwear report — where on the profile each curve class wears the wheels (campaign runs).
 *
 * Reads profiles/stepNNNN_wear_rates.csv.gz (pipeline/campaign.c: per wheel and curve class the
 * depth per km of running the class's cases contributed, before smoothing) of the last step that
 * has one, and draws the rate over the lateral position on the wheel for the two wheels of the
 * leading wheelset, one line per class, the flange and tread zones shaded. The legend gives each
 * class's share of the wheel's worn area and the part of it on the flange, so that the plot says
 * which classes wear the flange and which the tread. */
#include "report.h"

#include "dyn/error.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#define FLANGE_ZONE_S_MM (-26.0) /* as report_campaign.c / report_sim.c: flange below, tread above */
#define PER_1000KM 1000.0
#define MAX_CLASSES 64

/* Last step <= last_step with a rates file, 0 if none. */
static int rates_step(const char *dir, int last_step, char *path, size_t n)
{
    for (int s = last_step; s >= 1; s--) {
        char name[64];
        snprintf(name, sizeof name, "profiles/step%04d_wear_rates.csv.gz", s);
        if (rw_report_has_file(dir, name)) {
            snprintf(path, n, "%s/%s", dir, name);
            return s;
        }
    }
    return 0;
}

/* Distinct class names of the wheel rows, in file order (the mission's class order). */
static int class_names(const rw_table *t, int cp, int cc, char names[][64], int max)
{
    int n = 0;
    for (size_t i = 0; i < t->nrow; i++) {
        if (strncmp(t->text[cp][i], "ws", 2)) continue;
        int seen = 0;
        for (int k = 0; k < n && !seen; k++) seen = !strcmp(names[k], t->text[cc][i]);
        if (!seen && n < max) snprintf(names[n++], 64, "%s", t->text[cc][i]);
    }
    return n;
}

int rw_report_wear_rates_figure(rw_report *r, const char *dir, int last_step, double last_km)
{
    char path[4400];
    int step = rates_step(dir, last_step, path, sizeof path);
    if (step == 0) return rw_report_note(r, "No wear-rate file in profiles/ (stepNNNN_wear_rates.csv.gz): no wear-rate plot.");
    rw_table t;
    int rc = rw_table_read(&t, path);
    if (rc) return rc;
    int cp = rw_table_col(&t, "profile"), cc = rw_table_col(&t, "class"), cy = rw_table_col(&t, "y_mm"),
        cs = rw_table_col(&t, "s_mm"), cr = rw_table_col(&t, "rate_mm_per_km");
    if (cp < 0 || cc < 0 || cy < 0 || cs < 0 || cr < 0) {
        rw_table_free(&t);
        return dyn_error_set(DYN_EINPUT, path, 1, "expected the columns profile,class,s_mm,y_mm,z_mm,rate_mm_per_km");
    }
    char classes[MAX_CLASSES][64];
    int nc = class_names(&t, cp, cc, classes, MAX_CLASSES);
    rw_figure *f = NULL;
    char title[200];
    snprintf(title, sizeof title, "Wear rate over the wheel profile by curve class (step %d, profiles after %.0f km)",
             step, last_km);
    rc = rw_figure_create(&f, 1200, 760, 2, 1, title);
    static const char *const wheels[2] = {"ws1_left", "ws1_right"};
    double *x = malloc((2 * t.nrow + 1) * sizeof *x), *y = malloc((2 * t.nrow + 1) * sizeof *y); /* + line breaks */
    if (rc == 0 && (!x || !y)) rc = dyn_error_set(DYN_ENOMEM, NULL, 0, "out of memory");
    for (int w = 0; w < 2 && rc == 0; w++) {
        rw_axes *a = rw_figure_axes(f, w, 0);
        char pt[96];
        snprintf(pt, sizeof pt, "Wheel %s (leading wheelset)", wheels[w]);
        rw_axes_labels(a, pt, "lateral position S on the wheel [mm]  (flange at negative S)",
                       "wear rate [mm per 1000 km]");
        rw_axes_legend(a, RW_LEGEND_UPPER_RIGHT);
        rw_axes_xspan(a, -80, FLANGE_ZONE_S_MM, "FLANGE", RW_COLOR_RED);
        rw_axes_xspan(a, FLANGE_ZONE_S_MM, 80, "TREAD", 2);
        /* total worn area rate of this wheel, for the shares */
        double total = 0, ds = NAN;
        for (size_t i = 0; i < t.nrow; i++)
            if (!strcmp(t.text[cp][i], wheels[w])) total += t.num[cr][i];
        for (size_t i = 1; i < t.nrow && !isfinite(ds); i++)
            if (!strcmp(t.text[cp][i], t.text[cp][i - 1]) && !strcmp(t.text[cc][i], t.text[cc][i - 1]))
                ds = t.num[cs][i] - t.num[cs][i - 1];
        double xmin = INFINITY, xmax = -INFINITY, ymax = 0;
        for (int k = 0; k < nc && rc == 0; k++) {
            size_t n = 0;
            double prev_s = NAN, area = 0, flange = 0;
            for (size_t i = 0; i < t.nrow; i++) {
                if (strcmp(t.text[cp][i], wheels[w]) || strcmp(t.text[cc][i], classes[k])) continue;
                /* cells are written only where the rate is non-zero: a gap in s breaks the line */
                if (n && isfinite(ds) && t.num[cs][i] - prev_s > 1.5 * ds) x[n] = y[n] = NAN, n++;
                prev_s = t.num[cs][i];
                x[n] = t.num[cy][i], y[n] = PER_1000KM * t.num[cr][i];
                xmin = fmin(xmin, x[n]), xmax = fmax(xmax, x[n]), ymax = fmax(ymax, y[n]);
                area += t.num[cr][i];
                if (x[n] < FLANGE_ZONE_S_MM) flange += t.num[cr][i];
                n++;
            }
            if (n == 0) continue;
            char lab[200], share[16];
            double pc = total > 0 ? 100 * area / total : 0.0;
            if (pc > 0 && pc < 0.5) snprintf(share, sizeof share, "< 1");
            else snprintf(share, sizeof share, "%.0f", pc);
            snprintf(lab, sizeof lab, "%s: %s %% of the wear, %.0f %% of it on the flange", classes[k], share,
                     area > 0 ? 100 * flange / area : 0.0);
            rw_style st = RW_STYLE_INIT;
            st.color = k;
            rc = rw_axes_line(a, x, y, n, lab, &st);
        }
        if (rc == 0 && xmin < xmax) rw_axes_xlim(a, fmax(-75, xmin - 5), fmin(75, xmax + 5));
        if (rc == 0 && ymax > 0) rw_axes_ylim(a, 0, 1.1 * ymax);
    }
    free(x), free(y);
    rw_table_free(&t);
    if (rc) {
        rw_figure_free(f);
        return rc;
    }
    return rw_report_figure(r, f, "campaign_wear_rates",
                            "Wear rate (depth per 1000 km of the campaign's running, as the dynamics cases of the "
                            "step produced it, before smoothing) over the lateral position on the two wheels of the "
                            "leading wheelset, one line per curve class; the classes' shares of the line are "
                            "included, so the lines add up to the wheel's total. Red zone: flange (S < -26 mm), "
                            "green zone: tread. Data: profiles/stepNNNN_wear_rates.csv.gz.");
}
