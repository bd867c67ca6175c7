/* railwear plot DATA.csv --out BASE — renders plot data in the CSV form every railwear plot writes
 * (plot.h: '# TITLE', '# panel N: TITLE; x = LABEL; y = LABEL', then panel,kind,series,x,y) to
 * BASE.svg and BASE.png in the program's style. Users restyle a report plot by editing its CSV;
 * scripts (tools/validation-figures.sh) draw comparisons with external references the same way.
 * Series are the runs of rows with the same panel, kind and series name; colours follow their order
 * in a panel, except that a series whose name starts with "reference" is drawn in black (the external
 * data a comparison is judged against) and hline/vline are red dashed limits. */
#include "cli.h"
#include "plot.h"

#include "dyn/error.h"

#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#define MAX_PANELS 64
#define MAX_LINE 4096

static const char help[] =
    "usage: railwear plot DATA.csv --out BASE [--grid ROWSxCOLS] [--size WxH]\n"
    "\n"
    "Renders plot data in railwear's plot CSV form (the NAME.csv beside every plot: '# TITLE',\n"
    "'# panel N: TITLE; x = LABEL; y = LABEL' lines, then the columns panel,kind,series,x,y with kind\n"
    "line, markers, hline, vline, xspan or yspan) to BASE.svg and BASE.png (and BASE.csv, the data as\n"
    "drawn). Panels are stacked in one\n"
    "column unless --grid says otherwise; --size is in pixels (default 1200 x 360 per row). A series\n"
    "named reference... is drawn black.\n"
    "exit: 0 ok, 1 runtime failure, 2 usage or bad input (message names the file and line)\n";

typedef struct {
    int panel;
    char kind[16], name[200];
    size_t n, cap;
    double *x, *y;
} series_buf;

typedef struct {
    char title[300];
    char ptitle[MAX_PANELS][200], xl[MAX_PANELS][200], yl[MAX_PANELS][200];
    int npanels;
    series_buf *s;
    size_t ns, cap;
} plot_data;

static void trim(char *s)
{
    size_t n = strlen(s);
    while (n && (s[n - 1] == '\n' || s[n - 1] == '\r' || s[n - 1] == ' ')) s[--n] = 0;
}

/* "# panel N: T; x = X; y = Y" */
static int panel_line(plot_data *d, const char *l)
{
    int k = 0, used = 0;
    if (sscanf(l, "# panel %d:%n", &k, &used) != 1 || k < 1 || k > MAX_PANELS) return 0;
    const char *t = l + used, *xs = strstr(t, "; x = "), *ys = xs ? strstr(xs, "; y = ") : NULL;
    if (!xs || !ys) return 0;
    while (*t == ' ') t++;
    snprintf(d->ptitle[k - 1], sizeof d->ptitle[0], "%.*s", (int)(xs - t), t);
    snprintf(d->xl[k - 1], sizeof d->xl[0], "%.*s", (int)(ys - xs - 6), xs + 6);
    snprintf(d->yl[k - 1], sizeof d->yl[0], "%s", ys + 6);
    if (k > d->npanels) d->npanels = k;
    return 1;
}

static int add_point(plot_data *d, int panel, const char *kind, const char *name, double x, double y)
{
    series_buf *s = d->ns ? &d->s[d->ns - 1] : NULL;
    if (!s || s->panel != panel || strcmp(s->kind, kind) || strcmp(s->name, name)) {
        if (d->ns == d->cap) {
            size_t c = d->cap ? 2 * d->cap : 16;
            series_buf *q = realloc(d->s, c * sizeof *q);
            if (!q) return dyn_error_set(DYN_ENOMEM, NULL, 0, "out of memory");
            d->s = q, d->cap = c;
        }
        s = &d->s[d->ns++];
        memset(s, 0, sizeof *s);
        s->panel = panel;
        snprintf(s->kind, sizeof s->kind, "%s", kind);
        snprintf(s->name, sizeof s->name, "%s", name);
    }
    if (s->n == s->cap) {
        size_t c = s->cap ? 2 * s->cap : 64;
        double *qx = realloc(s->x, c * sizeof *qx);
        if (!qx) return dyn_error_set(DYN_ENOMEM, NULL, 0, "out of memory");
        s->x = qx;
        double *qy = realloc(s->y, c * sizeof *qy);
        if (!qy) return dyn_error_set(DYN_ENOMEM, NULL, 0, "out of memory");
        s->y = qy, s->cap = c;
    }
    s->x[s->n] = x, s->y[s->n] = y, s->n++;
    return 0;
}

static void data_free(plot_data *d)
{
    for (size_t i = 0; i < d->ns; i++) free(d->s[i].x), free(d->s[i].y);
    free(d->s);
}

/* An empty field is NaN (hline rows have no x, vline rows no y). */
static int field_num(const char *f, double *v)
{
    if (!*f) {
        *v = NAN;
        return 0;
    }
    char *end;
    errno = 0;
    *v = strtod(f, &end);
    return (*end || errno || !isfinite(*v)) ? -1 : 0;
}

static int read_data(const char *path, plot_data *d)
{
    FILE *f = fopen(path, "r");
    if (!f) return dyn_error_set(DYN_EINPUT, path, 0, "cannot open: %s", strerror(errno));
    char line[MAX_LINE];
    int lineno = 0, header = 0, rc = 0;
    while (rc == 0 && fgets(line, sizeof line, f)) {
        lineno++;
        trim(line);
        if (!line[0]) continue;
        if (line[0] == '#') {
            if (!panel_line(d, line) && !d->title[0] && lineno == 1) snprintf(d->title, sizeof d->title, "%.290s", line + 2);
            continue;
        }
        if (!header) {
            if (strcmp(line, "panel,kind,series,x,y"))
                rc = dyn_error_set(DYN_EINPUT, path, lineno, "expected the header 'panel,kind,series,x,y', got '%.80s'", line);
            header = 1;
            continue;
        }
        char *fld[5], *p = line;
        int n = 0;
        for (; n < 5 && p; n++) {
            fld[n] = p;
            p = strchr(p, ',');
            if (p) *p++ = 0;
        }
        int panel = atoi(fld[0]);
        double x, y;
        if (n != 5 || p)
            rc = dyn_error_set(DYN_EINPUT, path, lineno, "expected 5 fields panel,kind,series,x,y");
        else if (panel < 1 || panel > MAX_PANELS)
            rc = dyn_error_set(DYN_EINPUT, path, lineno, "panel '%s': expected 1..%d", fld[0], MAX_PANELS);
        else if (strcmp(fld[1], "line") && strcmp(fld[1], "markers") && strcmp(fld[1], "hline") && strcmp(fld[1], "vline") &&
                 strcmp(fld[1], "xspan") && strcmp(fld[1], "yspan"))
            rc = dyn_error_set(DYN_EINPUT, path, lineno, "kind '%s': expected line, markers, hline, vline, xspan or yspan",
                               fld[1]);
        else if (field_num(fld[3], &x) || field_num(fld[4], &y))
            rc = dyn_error_set(DYN_EINPUT, path, lineno, "x '%s', y '%s': expected finite numbers (or empty)", fld[3], fld[4]);
        else {
            if (panel > d->npanels) d->npanels = panel;
            rc = add_point(d, panel, fld[1], fld[2], x, y);
        }
    }
    fclose(f);
    if (rc == 0 && !header) rc = dyn_error_set(DYN_EINPUT, path, lineno, "no 'panel,kind,series,x,y' header: not plot data");
    if (rc == 0 && d->ns == 0) rc = dyn_error_set(DYN_EINPUT, path, lineno, "no data rows");
    return rc;
}

static int build(const plot_data *d, int rows, int cols, double w, double h, rw_figure **out)
{
    int rc = rw_figure_create(out, w, h, rows, cols, d->title[0] ? d->title : NULL);
    if (rc) return rc;
    int color[MAX_PANELS] = {0};
    for (int k = 0; k < rows * cols && k < d->npanels; k++) {
        rw_axes *a = rw_figure_axes(*out, k / cols, k % cols);
        rw_axes_labels(a, d->ptitle[k][0] ? d->ptitle[k] : NULL, d->xl[k][0] ? d->xl[k] : NULL,
                       d->yl[k][0] ? d->yl[k] : NULL);
    }
    for (size_t i = 0; rc == 0 && i < d->ns; i++) {
        const series_buf *s = &d->s[i];
        int k = s->panel - 1;
        if (k >= rows * cols) {
            rc = dyn_error_set(DYN_EINPUT, NULL, 0, "panel %d does not fit the %dx%d grid (see --grid)", s->panel, rows, cols);
            break;
        }
        rw_axes *a = rw_figure_axes(*out, k / cols, k % cols);
        rw_style st = RW_STYLE_INIT;
        int ref = !strncmp(s->name, "reference", 9);
        st.color = ref ? RW_COLOR_BLACK : color[k]++;
        const char *lab = s->name[0] ? s->name : NULL;
        if (!strcmp(s->kind, "line")) rc = rw_axes_line(a, s->x, s->y, s->n, lab, &st);
        else if (!strcmp(s->kind, "markers")) {
            st.width_px = ref ? 7 : 5;
            rc = rw_axes_markers(a, s->x, s->y, s->n, lab, &st);
        } else if (!strcmp(s->kind, "hline") || !strcmp(s->kind, "vline")) {
            st.color = RW_COLOR_RED, st.dash = RW_LINE_DASHED, color[k]--;
            for (size_t j = 0; rc == 0 && j < s->n; j++)
                rc = s->kind[0] == 'h' ? rw_axes_hline(a, s->y[j], lab, &st) : rw_axes_vline(a, s->x[j], lab, &st);
        } else {
            color[k]--;
            for (size_t j = 0; rc == 0 && j + 1 < s->n; j += 2)
                rc = s->kind[0] == 'x' ? rw_axes_xspan(a, s->x[j], s->x[j + 1], lab, RW_COLOR_GREY)
                                       : rw_axes_yspan(a, s->y[j], s->y[j + 1], lab, RW_COLOR_GREY);
        }
    }
    return rc;
}

int rw_cmd_plot(int argc, char **argv)
{
    if (rw_wants_help(argc, argv)) {
        fputs(help, stdout);
        return RW_EXIT_OK;
    }
    const char *in = NULL, *out = NULL;
    int rows = 0, cols = 1;
    double w = 1200, h = 0;
    for (int i = 1; i < argc; i++) {
        const char *a = argv[i];
        if (a[0] != '-') {
            if (in) return rw_usage_error("plot", "one data file expected, got '%s' and '%s'", in, a);
            in = a;
            continue;
        }
        if (i + 1 >= argc) return rw_usage_error("plot", "%s needs a value (or unknown option)", a);
        const char *v = argv[++i];
        if (!strcmp(a, "--out")) out = v;
        else if (!strcmp(a, "--grid")) {
            if (sscanf(v, "%dx%d", &rows, &cols) != 2 || rows < 1 || cols < 1 || rows * cols > MAX_PANELS)
                return rw_usage_error("plot", "--grid expects ROWSxCOLS (at most %d panels), got '%s'", MAX_PANELS, v);
        } else if (!strcmp(a, "--size")) {
            if (sscanf(v, "%lfx%lf", &w, &h) != 2 || !(w >= 200 && w <= 8000) || !(h >= 150 && h <= 8000))
                return rw_usage_error("plot", "--size expects WxH in pixels (200-8000), got '%s'", v);
        } else return rw_usage_error("plot", "unknown option '%s' (see --help)", a);
    }
    if (!in || !out) return rw_usage_error("plot", "usage: railwear plot DATA.csv --out BASE");
    plot_data *d = calloc(1, sizeof *d);
    if (!d) return rw_report_error("plot", dyn_error_set(DYN_ENOMEM, NULL, 0, "out of memory"));
    int rc = read_data(in, d);
    if (rc == 0) {
        if (rows == 0) rows = (d->npanels + cols - 1) / cols;
        if (!(h > 0)) h = 360.0 * rows + 60;
        rw_figure *f = NULL;
        rc = build(d, rows, cols, w, h, &f);
        if (rc == 0) rc = rw_figure_save(f, out);
        rw_figure_free(f);
        rw_plot_release_caches();
    }
    data_free(d);
    free(d);
    if (rc) return rw_report_error("plot", rc);
    printf("plot: %s.svg, %s.png\n", out, out);
    return RW_EXIT_OK;
}
