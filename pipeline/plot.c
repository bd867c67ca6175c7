/* railwear pipeline — plotting on cairo (see plot.h). The figure stores its series in data units and
 * is drawn by one function for both surfaces, so the SVG and the PNG are the same picture. */
#include "plot.h"

#include "output_files.h"

#include "dyn/error.h"

#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#ifndef M_PI
#define M_PI 3.14159265358979323846
#endif

#if defined(__has_include)
#if __has_include(<cairo.h>) && __has_include(<cairo-svg.h>)
#define RW_PLOT_CAIRO 1
#include <cairo-svg.h>
#include <cairo.h>
#if __has_include(<fontconfig/fontconfig.h>)
#define RW_PLOT_FONTCONFIG 1
#include <fontconfig/fontconfig.h>
#endif
#endif
#endif

typedef enum { S_LINE, S_MARKERS, S_HLINE, S_VLINE, S_XSPAN, S_YSPAN, S_TEXT } series_kind;

typedef struct {
    series_kind kind;
    rw_style st;
    char *label;
    double *x, *y; /* n points (lines, markers); hline/vline/text/spans use v0, v1 */
    size_t n;
    double v0, v1;
} series;

struct rw_axes {
    char *title, *xlabel, *ylabel;
    int fixed_x, fixed_y, invert_y;
    double xmin, xmax, ymin, ymax;
    rw_legend_pos legend;
    series *s;
    size_t ns, cap;
};

struct rw_figure {
    double w, h;
    int nrows, ncols;
    char *title;
    rw_axes *ax;
};

/* ---- style: one look for every plot ---- */
static const double palette[RW_PLOT_NCOLORS][3] = {
    {0.122, 0.467, 0.706}, {0.839, 0.373, 0.000}, {0.173, 0.627, 0.173}, {0.580, 0.404, 0.741},
    {0.549, 0.337, 0.294}, {0.890, 0.467, 0.761}, {0.090, 0.745, 0.812}, {0.737, 0.741, 0.133}};
#define FONT_FAMILY "DejaVu Sans"
#define FONT_PX 12.0
#define TITLE_PX 13.0
#define FIG_TITLE_PX 15.0

__attribute__((unused)) static void color_of(int c, double rgb[3])
{
    if (c == RW_COLOR_GREY) rgb[0] = rgb[1] = rgb[2] = 0.62;
    else if (c == RW_COLOR_RED) rgb[0] = 0.85, rgb[1] = 0.10, rgb[2] = 0.10;
    else if (c == RW_COLOR_BLACK) rgb[0] = rgb[1] = rgb[2] = 0.0;
    else {
        int i = ((c % RW_PLOT_NCOLORS) + RW_PLOT_NCOLORS) % RW_PLOT_NCOLORS;
        memcpy(rgb, palette[i], sizeof palette[i]);
    }
}

static char *dupstr(const char *s)
{
    if (!s) return NULL;
    size_t n = strlen(s) + 1;
    char *d = malloc(n);
    if (d) memcpy(d, s, n);
    return d;
}

int rw_figure_create(rw_figure **out, double width_px, double height_px, int nrows, int ncols, const char *title)
{
    if (!out || nrows < 1 || ncols < 1 || nrows * ncols > 64 || !(width_px >= 100) || !(height_px >= 80))
        return dyn_error_set(DYN_EINVAL, NULL, 0, "figure: bad size or panel grid");
    rw_figure *f = calloc(1, sizeof *f);
    if (!f) return dyn_error_set(DYN_ENOMEM, NULL, 0, "out of memory");
    f->w = width_px, f->h = height_px, f->nrows = nrows, f->ncols = ncols;
    f->ax = calloc((size_t)(nrows * ncols), sizeof *f->ax);
    if (!f->ax || (title && !(f->title = dupstr(title)))) {
        rw_figure_free(f);
        return dyn_error_set(DYN_ENOMEM, NULL, 0, "out of memory");
    }
    *out = f;
    return 0;
}

void rw_figure_free(rw_figure *f)
{
    if (!f) return;
    for (int i = 0; f->ax && i < f->nrows * f->ncols; i++) {
        rw_axes *a = &f->ax[i];
        for (size_t k = 0; k < a->ns; k++) free(a->s[k].label), free(a->s[k].x), free(a->s[k].y);
        free(a->s), free(a->title), free(a->xlabel), free(a->ylabel);
    }
    free(f->ax), free(f->title), free(f);
}

rw_axes *rw_figure_axes(rw_figure *f, int row, int col)
{
    if (!f || row < 0 || col < 0 || row >= f->nrows || col >= f->ncols) return NULL;
    return &f->ax[row * f->ncols + col];
}

static void set_str(char **dst, const char *s)
{
    free(*dst);
    *dst = dupstr(s);
}

void rw_axes_labels(rw_axes *a, const char *title, const char *xlabel, const char *ylabel)
{
    if (!a) return;
    set_str(&a->title, title), set_str(&a->xlabel, xlabel), set_str(&a->ylabel, ylabel);
}

void rw_axes_xlim(rw_axes *a, double min, double max)
{
    if (a && min < max) a->fixed_x = 1, a->xmin = min, a->xmax = max;
}

void rw_axes_ylim(rw_axes *a, double min, double max)
{
    if (a && min < max) a->fixed_y = 1, a->ymin = min, a->ymax = max;
}

void rw_axes_invert_y(rw_axes *a, int invert)
{
    if (a) a->invert_y = invert != 0;
}

void rw_axes_legend(rw_axes *a, rw_legend_pos pos)
{
    if (a) a->legend = pos;
}

static series *add_series(rw_axes *a, series_kind kind, const char *label, const rw_style *st)
{
    if (!a) {
        dyn_error_set(DYN_EINVAL, NULL, 0, "plot: no axes");
        return NULL;
    }
    if (a->ns == a->cap) {
        size_t cap = a->cap ? 2 * a->cap : 8;
        series *s = realloc(a->s, cap * sizeof *s);
        if (!s) {
            dyn_error_set(DYN_ENOMEM, NULL, 0, "out of memory");
            return NULL;
        }
        a->s = s, a->cap = cap;
    }
    series *s = &a->s[a->ns];
    memset(s, 0, sizeof *s);
    rw_style def = RW_STYLE_INIT;
    s->kind = kind;
    s->st = st ? *st : def;
    if (label && !(s->label = dupstr(label))) {
        dyn_error_set(DYN_ENOMEM, NULL, 0, "out of memory");
        return NULL;
    }
    a->ns++;
    return s;
}

static int add_xy(rw_axes *a, series_kind kind, const double *x, const double *y, size_t n, const char *label,
                  const rw_style *st)
{
    if (!x || !y) return dyn_error_set(DYN_EINVAL, NULL, 0, "plot: no data");
    series *s = add_series(a, kind, label, st);
    if (!s) return DYN_ENOMEM;
    s->x = malloc((n ? n : 1) * sizeof *s->x);
    s->y = malloc((n ? n : 1) * sizeof *s->y);
    if (!s->x || !s->y) return dyn_error_set(DYN_ENOMEM, NULL, 0, "out of memory");
    memcpy(s->x, x, n * sizeof *x);
    memcpy(s->y, y, n * sizeof *y);
    s->n = n;
    return 0;
}

int rw_axes_line(rw_axes *a, const double *x, const double *y, size_t n, const char *label, const rw_style *st)
{
    return add_xy(a, S_LINE, x, y, n, label, st);
}

int rw_axes_markers(rw_axes *a, const double *x, const double *y, size_t n, const char *label, const rw_style *st)
{
    return add_xy(a, S_MARKERS, x, y, n, label, st);
}

static int add_value(rw_axes *a, series_kind kind, double v0, double v1, const char *label, const rw_style *st)
{
    series *s = add_series(a, kind, label, st);
    if (!s) return DYN_ENOMEM;
    s->v0 = v0, s->v1 = v1;
    return 0;
}

int rw_axes_hline(rw_axes *a, double y, const char *label, const rw_style *st)
{
    return add_value(a, S_HLINE, y, y, label, st);
}

int rw_axes_vline(rw_axes *a, double x, const char *label, const rw_style *st)
{
    return add_value(a, S_VLINE, x, x, label, st);
}

int rw_axes_xspan(rw_axes *a, double x0, double x1, const char *label, int color)
{
    rw_style st = RW_STYLE_INIT;
    st.color = color, st.in_legend = 0;
    return add_value(a, S_XSPAN, fmin(x0, x1), fmax(x0, x1), label, &st);
}

int rw_axes_yspan(rw_axes *a, double y0, double y1, const char *label, int color)
{
    rw_style st = RW_STYLE_INIT;
    st.color = color, st.in_legend = 0;
    return add_value(a, S_YSPAN, fmin(y0, y1), fmax(y0, y1), label, &st);
}

int rw_axes_text(rw_axes *a, double x, double y, const char *text)
{
    rw_style st = RW_STYLE_INIT;
    st.color = RW_COLOR_BLACK, st.in_legend = 0;
    return add_value(a, S_TEXT, x, y, text ? text : "", &st);
}

size_t rw_figure_npoints(const rw_figure *f)
{
    size_t n = 0;
    for (int i = 0; f && i < f->nrows * f->ncols; i++)
        for (size_t k = 0; k < f->ax[i].ns; k++)
            if (f->ax[i].s[k].kind == S_LINE || f->ax[i].s[k].kind == S_MARKERS) n += f->ax[i].s[k].n;
    return n;
}

/* ---- ranges and ticks (unused only in a build without cairo) ---- */

__attribute__((unused)) static double nice_step(double range, int target)
{
    double raw = range / target, mag = pow(10.0, floor(log10(raw))), r = raw / mag;
    double m = r < 1.5 ? 1 : r < 3 ? 2 : r < 7 ? 5 : 10;
    return m * mag;
}

/* Data range of one axis (0 = x, 1 = y), including limit lines and spans along that axis. */
__attribute__((unused)) static void data_range(const rw_axes *a, int axis, double *lo, double *hi)
{
    double mn = INFINITY, mx = -INFINITY;
    for (size_t k = 0; k < a->ns; k++) {
        const series *s = &a->s[k];
        if (s->kind == S_LINE || s->kind == S_MARKERS) {
            const double *v = axis ? s->y : s->x;
            for (size_t i = 0; i < s->n; i++)
                if (isfinite(s->x[i]) && isfinite(s->y[i])) mn = fmin(mn, v[i]), mx = fmax(mx, v[i]);
        } else if ((axis == 1 && s->kind == S_HLINE) || (axis == 0 && s->kind == S_VLINE)) {
            if (isfinite(s->v0)) mn = fmin(mn, s->v0), mx = fmax(mx, s->v0);
        }
    }
    if (!(mn <= mx)) mn = 0, mx = 1;
    if (mx - mn < 1e-12 * fmax(1.0, fabs(mx))) {
        double d = fabs(mx) > 0 ? 0.1 * fabs(mx) : 1.0;
        mn -= d, mx += d;
    }
    double m = 0.04 * (mx - mn);
    *lo = mn - m, *hi = mx + m;
}

typedef struct {
    double lo, hi, step;
} axis_scale;

__attribute__((unused)) static axis_scale make_scale(double lo, double hi, int fixed)
{
    axis_scale sc;
    sc.step = nice_step(hi - lo, 5);
    if (fixed) sc.lo = lo, sc.hi = hi;
    else sc.lo = floor(lo / sc.step + 1e-9) * sc.step, sc.hi = ceil(hi / sc.step - 1e-9) * sc.step;
    return sc;
}

__attribute__((unused)) static void format_tick(double v, double step, char *buf, size_t n)
{
    int dec = step >= 1 ? 0 : (int)ceil(-log10(step) - 1e-9);
    if (dec > 6) dec = 6;
    if (fabs(v) < 1e-9 * step) v = 0;
    if (fabs(v) >= 1e6 || (fabs(v) > 0 && fabs(v) < 1e-4)) snprintf(buf, n, "%.3g", v);
    else snprintf(buf, n, "%.*f", dec, v);
}

/* ---- CSV of the data ---- */

typedef struct {
    char *p;
    size_t len, cap;
    int err;
} sbuf;

static void sb_printf(sbuf *b, const char *fmt, ...) __attribute__((format(printf, 2, 3)));

static void sb_printf(sbuf *b, const char *fmt, ...)
{
    if (b->err) return;
    for (;;) {
        va_list ap;
        va_start(ap, fmt);
        int k = vsnprintf(b->p ? b->p + b->len : NULL, b->p ? b->cap - b->len : 0, fmt, ap);
        va_end(ap);
        if (k < 0) {
            b->err = 1;
            return;
        }
        if (b->p && b->len + (size_t)k < b->cap) {
            b->len += (size_t)k;
            return;
        }
        size_t cap = b->cap ? b->cap : 4096;
        while (cap < b->len + (size_t)k + 1) cap *= 2;
        char *q = realloc(b->p, cap);
        if (!q) {
            b->err = 1;
            return;
        }
        b->p = q, b->cap = cap;
    }
}

/* CSV-safe copy of a label (commas and quotes would break the columns). */
static void csv_label(const char *s, char *out, size_t n)
{
    size_t j = 0;
    for (; s && *s && j + 1 < n; s++) out[j++] = (*s == ',' || *s == '"' || *s == '\n') ? ' ' : *s;
    out[j] = 0;
}

static const char *kind_name(series_kind k)
{
    static const char *const names[] = {"line", "markers", "hline", "vline", "xspan", "yspan", "text"};
    return names[k];
}

static int write_csv(const rw_figure *f, const char *path)
{
    sbuf b = {0};
    sb_printf(&b, "# %s\n", f->title ? f->title : "railwear plot");
    for (int i = 0; i < f->nrows * f->ncols; i++) {
        const rw_axes *a = &f->ax[i];
        sb_printf(&b, "# panel %d: %s; x = %s; y = %s\n", i + 1, a->title ? a->title : "", a->xlabel ? a->xlabel : "",
                  a->ylabel ? a->ylabel : "");
    }
    sb_printf(&b, "panel,kind,series,x,y\n");
    for (int i = 0; i < f->nrows * f->ncols; i++) {
        const rw_axes *a = &f->ax[i];
        for (size_t k = 0; k < a->ns; k++) {
            const series *s = &a->s[k];
            char lab[200];
            csv_label(s->label, lab, sizeof lab);
            if (s->kind == S_LINE || s->kind == S_MARKERS) {
                for (size_t j = 0; j < s->n; j++) {
                    if (!isfinite(s->x[j]) || !isfinite(s->y[j])) continue;
                    sb_printf(&b, "%d,%s,%s,%.9g,%.9g\n", i + 1, kind_name(s->kind), lab, s->x[j], s->y[j]);
                }
            } else if (s->kind == S_HLINE) sb_printf(&b, "%d,hline,%s,,%.9g\n", i + 1, lab, s->v0);
            else if (s->kind == S_VLINE) sb_printf(&b, "%d,vline,%s,%.9g,\n", i + 1, lab, s->v0);
            else if (s->kind == S_XSPAN) {
                sb_printf(&b, "%d,xspan,%s,%.9g,\n", i + 1, lab, s->v0);
                sb_printf(&b, "%d,xspan,%s,%.9g,\n", i + 1, lab, s->v1);
            } else if (s->kind == S_YSPAN) {
                sb_printf(&b, "%d,yspan,%s,,%.9g\n", i + 1, lab, s->v0);
                sb_printf(&b, "%d,yspan,%s,,%.9g\n", i + 1, lab, s->v1);
            }
        }
    }
    int rc = b.err ? dyn_error_set(DYN_ENOMEM, NULL, 0, "out of memory") : rw_atomic_write(path, b.p, b.len);
    free(b.p);
    return rc;
}

#ifdef RW_PLOT_CAIRO

/* ---- drawing ---- */

typedef struct {
    double x0, y0, w, h; /* plot area in px */
    axis_scale sx, sy;
    int inv;
} frame;

static double px(const frame *fr, double x) { return fr->x0 + (x - fr->sx.lo) / (fr->sx.hi - fr->sx.lo) * fr->w; }
static double py(const frame *fr, double y)
{
    double t = (y - fr->sy.lo) / (fr->sy.hi - fr->sy.lo);
    return fr->inv ? fr->y0 + t * fr->h : fr->y0 + fr->h - t * fr->h;
}

static void set_rgb(cairo_t *cr, int c, double alpha)
{
    double rgb[3];
    color_of(c, rgb);
    cairo_set_source_rgba(cr, rgb[0], rgb[1], rgb[2], alpha);
}

static void set_font(cairo_t *cr, double size, int bold)
{
    cairo_select_font_face(cr, FONT_FAMILY, CAIRO_FONT_SLANT_NORMAL, bold ? CAIRO_FONT_WEIGHT_BOLD : CAIRO_FONT_WEIGHT_NORMAL);
    cairo_set_font_size(cr, size);
}

/* Text with its anchor: ha 0 left, 0.5 centre, 1 right; va 0 baseline-ish top, 0.5 middle, 1 bottom. */
static void text_at(cairo_t *cr, double x, double y, const char *s, double ha, double va, double angle)
{
    cairo_text_extents_t e;
    cairo_text_extents(cr, s, &e);
    cairo_save(cr);
    cairo_translate(cr, x, y);
    cairo_rotate(cr, angle);
    cairo_move_to(cr, -e.x_advance * ha, -e.y_bearing * (1.0 - va) - (e.height + e.y_bearing) * va);
    cairo_show_text(cr, s);
    cairo_restore(cr);
}

static void set_dash(cairo_t *cr, rw_line_dash d, double w)
{
    double dash[2];
    if (d == RW_LINE_DASHED) dash[0] = 6 * fmax(w, 1) / 1.5, dash[1] = 4 * fmax(w, 1) / 1.5, cairo_set_dash(cr, dash, 2, 0);
    else if (d == RW_LINE_DOTTED) dash[0] = 1.5, dash[1] = 3, cairo_set_dash(cr, dash, 2, 0);
    else cairo_set_dash(cr, NULL, 0, 0);
}

static void draw_legend(cairo_t *cr, const rw_axes *a, const frame *fr)
{
    if (a->legend == RW_LEGEND_NONE) return;
    set_font(cr, FONT_PX - 1, 0);
    double wmax = 0;
    int n = 0;
    for (size_t k = 0; k < a->ns; k++) {
        const series *s = &a->s[k];
        if (!s->label || !s->st.in_legend || s->kind == S_TEXT || s->kind == S_XSPAN || s->kind == S_YSPAN) continue;
        cairo_text_extents_t e;
        cairo_text_extents(cr, s->label, &e);
        wmax = fmax(wmax, e.x_advance);
        n++;
    }
    if (!n) return;
    double row = 16, bw = wmax + 42, bh = n * row + 8;
    int right = a->legend == RW_LEGEND_UPPER_RIGHT || a->legend == RW_LEGEND_LOWER_RIGHT;
    int upper = a->legend == RW_LEGEND_UPPER_RIGHT || a->legend == RW_LEGEND_UPPER_LEFT;
    double bx = right ? fr->x0 + fr->w - bw - 6 : fr->x0 + 6, by = upper ? fr->y0 + 6 : fr->y0 + fr->h - bh - 6;
    cairo_set_dash(cr, NULL, 0, 0);
    cairo_rectangle(cr, bx, by, bw, bh);
    cairo_set_source_rgba(cr, 1, 1, 1, 0.88);
    cairo_fill_preserve(cr);
    cairo_set_source_rgb(cr, 0.75, 0.75, 0.75);
    cairo_set_line_width(cr, 0.8);
    cairo_stroke(cr);
    int i = 0;
    for (size_t k = 0; k < a->ns; k++) {
        const series *s = &a->s[k];
        if (!s->label || !s->st.in_legend || s->kind == S_TEXT || s->kind == S_XSPAN || s->kind == S_YSPAN) continue;
        double yy = by + 4 + row * (i + 0.5);
        set_rgb(cr, s->st.color, 1);
        if (s->kind == S_MARKERS) {
            cairo_arc(cr, bx + 18, yy, fmax(s->st.width_px, 3) / 2 + 0.5, 0, 2 * M_PI);
            cairo_fill(cr);
        } else {
            cairo_set_line_width(cr, s->st.width_px);
            set_dash(cr, s->st.dash, s->st.width_px);
            cairo_move_to(cr, bx + 6, yy);
            cairo_line_to(cr, bx + 30, yy);
            cairo_stroke(cr);
            cairo_set_dash(cr, NULL, 0, 0);
        }
        cairo_set_source_rgb(cr, 0.1, 0.1, 0.1);
        text_at(cr, bx + 36, yy, s->label, 0, 0.5, 0);
        i++;
    }
}

static void draw_axes(cairo_t *cr, const rw_axes *a, double cx, double cy, double cw, double ch)
{
    frame fr;
    double ml = 66, mr = 14, mt = a->title ? 26 : 10, mb = 44;
    fr.x0 = cx + ml, fr.y0 = cy + mt, fr.w = cw - ml - mr, fr.h = ch - mt - mb;
    if (fr.w < 20 || fr.h < 20) return;
    double lo, hi;
    if (a->fixed_x) lo = a->xmin, hi = a->xmax;
    else data_range(a, 0, &lo, &hi);
    fr.sx = make_scale(lo, hi, a->fixed_x);
    if (a->fixed_y) lo = a->ymin, hi = a->ymax;
    else data_range(a, 1, &lo, &hi);
    fr.sy = make_scale(lo, hi, a->fixed_y);
    fr.inv = a->invert_y;

    /* background, spans, grid */
    cairo_set_source_rgb(cr, 1, 1, 1);
    cairo_rectangle(cr, fr.x0, fr.y0, fr.w, fr.h);
    cairo_fill(cr);
    cairo_save(cr);
    cairo_rectangle(cr, fr.x0, fr.y0, fr.w, fr.h);
    cairo_clip(cr);
    set_font(cr, FONT_PX - 1, 1);
    for (size_t k = 0; k < a->ns; k++) {
        const series *s = &a->s[k];
        if (s->kind != S_XSPAN && s->kind != S_YSPAN) continue;
        double x0 = fr.x0, x1 = fr.x0 + fr.w, y0 = fr.y0, y1 = fr.y0 + fr.h;
        if (s->kind == S_XSPAN) x0 = fmax(x0, px(&fr, s->v0)), x1 = fmin(x1, px(&fr, s->v1));
        else {
            double a0 = py(&fr, s->v0), a1 = py(&fr, s->v1);
            y0 = fmax(y0, fmin(a0, a1)), y1 = fmin(y1, fmax(a0, a1));
        }
        if (x1 <= x0 || y1 <= y0) continue;
        set_rgb(cr, s->st.color, 0.16);
        cairo_rectangle(cr, x0, y0, x1 - x0, y1 - y0);
        cairo_fill(cr);
        if (s->label) {
            set_rgb(cr, s->st.color, 0.95);
            text_at(cr, 0.5 * (x0 + x1), y0 + 4, s->label, 0.5, 0, 0);
        }
    }
    cairo_set_line_width(cr, 0.6);
    cairo_set_source_rgb(cr, 0.88, 0.88, 0.88);
    for (double t = ceil(fr.sx.lo / fr.sx.step - 1e-9) * fr.sx.step; t <= fr.sx.hi + 1e-9 * fr.sx.step; t += fr.sx.step) {
        cairo_move_to(cr, round(px(&fr, t)) + 0.5, fr.y0);
        cairo_line_to(cr, round(px(&fr, t)) + 0.5, fr.y0 + fr.h);
    }
    for (double t = ceil(fr.sy.lo / fr.sy.step - 1e-9) * fr.sy.step; t <= fr.sy.hi + 1e-9 * fr.sy.step; t += fr.sy.step) {
        cairo_move_to(cr, fr.x0, round(py(&fr, t)) + 0.5);
        cairo_line_to(cr, fr.x0 + fr.w, round(py(&fr, t)) + 0.5);
    }
    cairo_stroke(cr);

    /* data */
    cairo_set_line_join(cr, CAIRO_LINE_JOIN_ROUND);
    cairo_set_line_cap(cr, CAIRO_LINE_CAP_ROUND);
    for (size_t k = 0; k < a->ns; k++) {
        const series *s = &a->s[k];
        set_rgb(cr, s->st.color, 1);
        cairo_set_line_width(cr, s->st.width_px);
        set_dash(cr, s->st.dash, s->st.width_px);
        if (s->kind == S_LINE) {
            int pen = 0;
            for (size_t i = 0; i < s->n; i++) {
                if (!isfinite(s->x[i]) || !isfinite(s->y[i])) {
                    pen = 0;
                    continue;
                }
                if (pen) cairo_line_to(cr, px(&fr, s->x[i]), py(&fr, s->y[i]));
                else cairo_move_to(cr, px(&fr, s->x[i]), py(&fr, s->y[i]));
                pen = 1;
            }
            cairo_stroke(cr);
        } else if (s->kind == S_MARKERS) {
            double r = fmax(s->st.width_px, 3) / 2 + 0.5;
            for (size_t i = 0; i < s->n; i++) {
                if (!isfinite(s->x[i]) || !isfinite(s->y[i])) continue;
                cairo_new_sub_path(cr);
                cairo_arc(cr, px(&fr, s->x[i]), py(&fr, s->y[i]), r, 0, 2 * M_PI);
            }
            cairo_fill(cr);
        } else if (s->kind == S_HLINE || s->kind == S_VLINE) {
            double x0, y0, x1, y1;
            if (s->kind == S_HLINE) x0 = fr.x0, x1 = fr.x0 + fr.w, y0 = y1 = py(&fr, s->v0);
            else y0 = fr.y0, y1 = fr.y0 + fr.h, x0 = x1 = px(&fr, s->v0);
            cairo_move_to(cr, x0, y0);
            cairo_line_to(cr, x1, y1);
            cairo_stroke(cr);
            cairo_set_dash(cr, NULL, 0, 0);
            if (s->label) {
                set_font(cr, FONT_PX - 1, 0);
                if (s->kind == S_HLINE) text_at(cr, x1 - 4, y0 - 3, s->label, 1, 1, 0);
                else text_at(cr, x0 - 4, y0 + 6, s->label, 1, 0, -M_PI / 2);
            }
        } else if (s->kind == S_TEXT) {
            set_font(cr, FONT_PX, 0);
            double tx = isfinite(s->v0) ? px(&fr, s->v0) : fr.x0 + 8, ty = isfinite(s->v1) ? py(&fr, s->v1) : fr.y0 + 8;
            text_at(cr, tx, ty, s->label, 0, isfinite(s->v1) ? 1 : 0, 0);
        }
    }
    cairo_set_dash(cr, NULL, 0, 0);
    cairo_restore(cr);

    /* frame, ticks, labels */
    cairo_set_source_rgb(cr, 0.2, 0.2, 0.2);
    cairo_set_line_width(cr, 1.0);
    cairo_rectangle(cr, round(fr.x0) + 0.5, round(fr.y0) + 0.5, round(fr.w), round(fr.h));
    cairo_stroke(cr);
    set_font(cr, FONT_PX - 1, 0);
    char buf[64];
    for (double t = ceil(fr.sx.lo / fr.sx.step - 1e-9) * fr.sx.step; t <= fr.sx.hi + 1e-9 * fr.sx.step; t += fr.sx.step) {
        double x = round(px(&fr, t)) + 0.5;
        cairo_move_to(cr, x, fr.y0 + fr.h);
        cairo_line_to(cr, x, fr.y0 + fr.h + 4);
        cairo_stroke(cr);
        format_tick(t, fr.sx.step, buf, sizeof buf);
        text_at(cr, x, fr.y0 + fr.h + 7, buf, 0.5, 0, 0);
    }
    for (double t = ceil(fr.sy.lo / fr.sy.step - 1e-9) * fr.sy.step; t <= fr.sy.hi + 1e-9 * fr.sy.step; t += fr.sy.step) {
        double y = round(py(&fr, t)) + 0.5;
        cairo_move_to(cr, fr.x0 - 4, y);
        cairo_line_to(cr, fr.x0, y);
        cairo_stroke(cr);
        format_tick(t, fr.sy.step, buf, sizeof buf);
        text_at(cr, fr.x0 - 7, y, buf, 1, 0.5, 0);
    }
    set_font(cr, FONT_PX, 0);
    if (a->xlabel) text_at(cr, fr.x0 + fr.w / 2, fr.y0 + fr.h + 24, a->xlabel, 0.5, 0, 0);
    if (a->ylabel) text_at(cr, cx + 14, fr.y0 + fr.h / 2, a->ylabel, 0.5, 1, -M_PI / 2);
    if (a->title) {
        set_font(cr, TITLE_PX, 1);
        text_at(cr, fr.x0, fr.y0 - 8, a->title, 0, 1, 0);
    }
    draw_legend(cr, a, &fr);
}

static void draw_figure(cairo_t *cr, const rw_figure *f)
{
    cairo_set_source_rgb(cr, 1, 1, 1);
    cairo_paint(cr);
    double top = 0;
    if (f->title) {
        set_font(cr, FIG_TITLE_PX, 1);
        cairo_set_source_rgb(cr, 0.1, 0.1, 0.1);
        text_at(cr, 12, 10, f->title, 0, 0, 0);
        top = 30;
    }
    double cw = f->w / f->ncols, ch = (f->h - top) / f->nrows;
    for (int r = 0; r < f->nrows; r++)
        for (int c = 0; c < f->ncols; c++) draw_axes(cr, &f->ax[r * f->ncols + c], c * cw, top + r * ch, cw, ch);
}

static int tmp_name(const char *path, char *buf, size_t n)
{
    if ((size_t)snprintf(buf, n, "%s.tmp-%ld", path, (long)getpid()) >= n)
        return dyn_error_set(DYN_EINVAL, path, 0, "path too long");
    return 0;
}

static int save_cairo(const rw_figure *f, const char *svg, const char *png)
{
    char tmp[4200];
    int rc = tmp_name(svg, tmp, sizeof tmp);
    if (rc) return rc;
    cairo_surface_t *s = cairo_svg_surface_create(tmp, f->w, f->h);
    cairo_svg_surface_restrict_to_version(s, CAIRO_SVG_VERSION_1_1);
    cairo_t *cr = cairo_create(s);
    draw_figure(cr, f);
    cairo_destroy(cr);
    cairo_surface_finish(s);
    cairo_status_t st = cairo_surface_status(s);
    cairo_surface_destroy(s);
    if (st != CAIRO_STATUS_SUCCESS || rename(tmp, svg) != 0) {
        remove(tmp);
        return dyn_error_set(DYN_EIO, svg, 0, "cannot write SVG: %s", cairo_status_to_string(st));
    }
    rc = tmp_name(png, tmp, sizeof tmp);
    if (rc) return rc;
    s = cairo_image_surface_create(CAIRO_FORMAT_RGB24, (int)ceil(f->w), (int)ceil(f->h));
    cr = cairo_create(s);
    draw_figure(cr, f);
    cairo_destroy(cr);
    st = cairo_surface_status(s);
    if (st == CAIRO_STATUS_SUCCESS) st = cairo_surface_write_to_png(s, tmp);
    cairo_surface_destroy(s);
    if (st != CAIRO_STATUS_SUCCESS || rename(tmp, png) != 0) {
        remove(tmp);
        return dyn_error_set(DYN_EIO, png, 0, "cannot write PNG: %s", cairo_status_to_string(st));
    }
    return 0;
}
#endif

/* Line and marker data may hold NaN (it breaks the line and is not written); limit lines, spans and
 * fixed axis limits may not: they would be drawn at "nan" in the SVG and written to the CSV. Text
 * may use NaN for "panel corner" but not Inf. Checked before any of the three files is written. */
static int check_finite_figure(const rw_figure *f, const char *svg)
{
    for (int i = 0; i < f->nrows * f->ncols; i++) {
        const rw_axes *a = &f->ax[i];
        if ((a->fixed_x && (!isfinite(a->xmin) || !isfinite(a->xmax))) ||
            (a->fixed_y && (!isfinite(a->ymin) || !isfinite(a->ymax))))
            return dyn_error_set(DYN_ENUMERIC, svg, 0, "refusing to draw panel %d with non-finite axis limits", i + 1);
        for (size_t k = 0; k < a->ns; k++) {
            const series *s = &a->s[k];
            int bad = 0;
            if (s->kind == S_HLINE || s->kind == S_VLINE) bad = !isfinite(s->v0);
            else if (s->kind == S_XSPAN || s->kind == S_YSPAN) bad = !isfinite(s->v0) || !isfinite(s->v1);
            else if (s->kind == S_TEXT) bad = isinf(s->v0) || isinf(s->v1);
            if (bad)
                return dyn_error_set(DYN_ENUMERIC, svg, 0, "refusing to write a non-finite value (%g, %g) for the "
                                     "%s '%s' of panel %d: plot not written", s->v0, s->v1, kind_name(s->kind),
                                     s->label ? s->label : "", i + 1);
        }
    }
    return 0;
}

int rw_figure_save(rw_figure *f, const char *base_path)
{
    if (!f || !base_path) return dyn_error_set(DYN_EINVAL, NULL, 0, "figure: no figure or path");
    char svg[4200], png[4200], csv[4200];
    if ((size_t)snprintf(svg, sizeof svg, "%s.svg", base_path) >= sizeof svg) return dyn_error_set(DYN_EINVAL, base_path, 0, "path too long");
    snprintf(png, sizeof png, "%s.png", base_path);
    snprintf(csv, sizeof csv, "%s.csv", base_path);
    int rc = check_finite_figure(f, svg);
    if (rc) return rc;
    rc = write_csv(f, csv);
    if (rc) return rc;
#ifdef RW_PLOT_CAIRO
    return save_cairo(f, svg, png);
#else
    return dyn_error_set(DYN_EINVAL, NULL, 0, "railwear was built without cairo: plots are not available");
#endif
}

void rw_plot_release_caches(void)
{
#ifdef RW_PLOT_CAIRO
    cairo_debug_reset_static_data();
#endif
#ifdef RW_PLOT_FONTCONFIG
    FcFini(); /* the font configuration cairo loaded; fontconfig re-initialises on the next use */
#endif
}
