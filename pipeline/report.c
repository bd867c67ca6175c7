/* railwear pipeline — report.html builder, run-kind detection and the small readers the sections use
 * (see report.h). */
#include "report.h"

#include "output_files.h"

#include "dyn/error.h"

#include <ctype.h>
#include <errno.h>
#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <strings.h>
#include <sys/stat.h>
#include <zlib.h>

/* One row per run kind (a new kind is one detect and one build function here). */
static const rw_report_kind kinds[] = {
    {"campaign", rw_report_detect_campaign, rw_report_build_campaign},
    {"gap", rw_report_detect_gap, rw_report_build_gap},
    {"sim", rw_report_detect_sim, rw_report_build_sim},
};

/* ---- growing string ---- */
typedef struct {
    char *p;
    size_t len, cap;
    int err;
} str;

static void s_add(str *b, const char *t, size_t n)
{
    if (b->err) return;
    if (b->len + n + 1 > b->cap) {
        size_t cap = b->cap ? b->cap : 4096;
        while (cap < b->len + n + 1) cap *= 2;
        char *q = realloc(b->p, cap);
        if (!q) {
            b->err = 1;
            return;
        }
        b->p = q, b->cap = cap;
    }
    memcpy(b->p + b->len, t, n);
    b->len += n;
    b->p[b->len] = 0;
}

static void s_puts(str *b, const char *t) { s_add(b, t, strlen(t)); }

static void s_printf(str *b, const char *fmt, ...) __attribute__((format(printf, 2, 3)));
static void s_printf(str *b, const char *fmt, ...)
{
    char tmp[1024];
    va_list ap;
    va_start(ap, fmt);
    int k = vsnprintf(tmp, sizeof tmp, fmt, ap);
    va_end(ap);
    if (k < 0) {
        b->err = 1;
        return;
    }
    if ((size_t)k < sizeof tmp) {
        s_add(b, tmp, (size_t)k);
        return;
    }
    char *big = malloc((size_t)k + 1);
    if (!big) {
        b->err = 1;
        return;
    }
    va_start(ap, fmt);
    vsnprintf(big, (size_t)k + 1, fmt, ap);
    va_end(ap);
    s_add(b, big, (size_t)k);
    free(big);
}

static void s_escape(str *b, const char *t)
{
    for (; t && *t; t++) {
        if (*t == '<') s_puts(b, "&lt;");
        else if (*t == '>') s_puts(b, "&gt;");
        else if (*t == '&') s_puts(b, "&amp;");
        else if (*t == '"') s_puts(b, "&quot;");
        else s_add(b, t, 1);
    }
}

/* ---- the report ---- */
struct rw_report {
    char dir[4096];
    char title[256];
    str rows, heads, body;
    int nfig;
    int numeric_err;      /* a formatted number came out as nan/inf: report.html is not written */
    char numeric_msg[600];
};

/* 1 if text holds "nan" or "inf" as a word: what printf makes of NaN/Inf (the run files the report
 * reads are checked on write, but a hand-edited history.csv holding "nan" reaches here) */
static int has_nonfinite_word(const char *t)
{
    for (const char *p = t; *p; p++) {
        if (p > t && isalnum((unsigned char)p[-1])) continue;
        if ((!strncasecmp(p, "nan", 3) || !strncasecmp(p, "inf", 3)) && !isalnum((unsigned char)p[3])) return 1;
    }
    return 0;
}

static void check_numbers(rw_report *r, const char *where, const char *text)
{
    if (r->numeric_err || !has_nonfinite_word(text)) return;
    r->numeric_err = DYN_ENUMERIC;
    snprintf(r->numeric_msg, sizeof r->numeric_msg, "refusing to write a non-finite value in the %s ('%.200s')",
             where, text);
}

const char *rw_report_dir(const rw_report *r) { return r->dir; }

int rw_report_row(rw_report *r, const char *key, const char *value)
{
    s_puts(&r->rows, "<tr><th>");
    s_escape(&r->rows, key);
    s_puts(&r->rows, "</th><td>");
    s_escape(&r->rows, value);
    s_puts(&r->rows, "</td></tr>\n");
    return r->rows.err ? dyn_error_set(DYN_ENOMEM, NULL, 0, "out of memory") : 0;
}

int rw_report_rowf(rw_report *r, const char *key, const char *fmt, ...)
{
    char v[1024];
    va_list ap;
    va_start(ap, fmt);
    vsnprintf(v, sizeof v, fmt, ap);
    va_end(ap);
    char where[300];
    snprintf(where, sizeof where, "summary row '%.200s'", key);
    check_numbers(r, where, v);
    return rw_report_row(r, key, v);
}

int rw_report_headline(rw_report *r, const char *text)
{
    check_numbers(r, "headline", text);
    s_puts(&r->heads, "<p class=\"headline\">");
    s_escape(&r->heads, text);
    s_puts(&r->heads, "</p>\n");
    return r->heads.err ? dyn_error_set(DYN_ENOMEM, NULL, 0, "out of memory") : 0;
}

int rw_report_note(rw_report *r, const char *text)
{
    s_puts(&r->body, "<p class=\"note\">");
    s_escape(&r->body, text);
    s_puts(&r->body, "</p>\n");
    return r->body.err ? dyn_error_set(DYN_ENOMEM, NULL, 0, "out of memory") : 0;
}

static int read_all(const char *path, char **out, size_t *len)
{
    gzFile g = gzopen(path, "rb");
    if (!g) return dyn_error_set(DYN_EINPUT, path, 0, "cannot open: %s", strerror(errno));
    str b = {0};
    char buf[65536];
    int k;
    while ((k = gzread(g, buf, sizeof buf)) > 0) s_add(&b, buf, (size_t)k);
    int bad = k < 0;
    gzclose(g);
    if (bad) {
        free(b.p);
        return dyn_error_set(DYN_EINPUT, path, 0, "read error (damaged or truncated file)");
    }
    if (b.err) {
        free(b.p);
        return dyn_error_set(DYN_ENOMEM, NULL, 0, "out of memory");
    }
    if (!b.p) {
        b.p = calloc(1, 1);
        if (!b.p) return dyn_error_set(DYN_ENOMEM, NULL, 0, "out of memory");
    }
    *out = b.p;
    *len = b.len;
    return 0;
}

/* Cairo names its SVG ids glyph0-1, clip1, surface5 ... in every file; inline SVGs share the page's
 * id namespace, so each figure's ids get the figure's name as prefix. */
static void inline_svg(str *b, const char *svg, const char *name, const char *caption)
{
    const char *p = strstr(svg, "<svg");
    if (!p) return;
    const char *tag_end = strchr(p, '>');
    if (!tag_end) return;
    /* opening tag: drop width/height in pt, keep the rest (xmlns, viewBox) */
    s_printf(b, "<svg id=\"svg-%s\" class=\"plot\" role=\"img\"", name);
    const char *q = p + 4;
    while (q < tag_end) {
        while (q < tag_end && isspace((unsigned char)*q)) q++;
        const char *a = q;
        while (q < tag_end && *q != '=' && !isspace((unsigned char)*q) && *q != '/') q++;
        size_t an = (size_t)(q - a);
        if (q < tag_end && *q == '=') {
            q++;
            char quote = *q;
            const char *v = ++q;
            while (q < tag_end && *q != quote) q++;
            size_t vn = (size_t)(q - v);
            q++;
            if ((an == 5 && !strncmp(a, "width", 5)) || (an == 6 && !strncmp(a, "height", 6))) {
                s_add(b, " ", 1);
                s_add(b, a, an);
                s_puts(b, "=\"");
                double val = strtod(v, NULL);
                s_printf(b, "%.0f\"", val);
                (void)vn;
                continue;
            }
            s_add(b, " ", 1);
            s_add(b, a, (size_t)(q - a));
        } else if (an == 0) q++;
    }
    s_puts(b, "><title>");
    s_escape(b, caption);
    s_puts(b, "</title>\n");
    /* body with prefixed ids */
    const char *t = tag_end + 1;
    while (*t) {
        if (!strncmp(t, "id=\"", 4)) {
            s_printf(b, "id=\"%s-", name);
            t += 4;
        } else if (!strncmp(t, "href=\"#", 7)) {
            s_printf(b, "href=\"#%s-", name);
            t += 7;
        } else if (!strncmp(t, "url(#", 5)) {
            s_printf(b, "url(#%s-", name);
            t += 5;
        } else {
            const char *n = t + 1;
            while (*n && *n != 'i' && *n != 'h' && *n != 'u') n++;
            s_add(b, t, (size_t)(n - t));
            t = n;
        }
    }
}

int rw_report_figure(rw_report *r, rw_figure *f, const char *name, const char *caption)
{
    for (const char *c = name; *c; c++)
        if (!(islower((unsigned char)*c) || isdigit((unsigned char)*c) || *c == '_' || *c == '-')) {
            rw_figure_free(f);
            return dyn_error_set(DYN_EINVAL, NULL, 0, "figure name '%s': only [a-z0-9_-]", name);
        }
    char base[4400], svgpath[4500];
    snprintf(base, sizeof base, "%s/plots/%s", r->dir, name);
    int rc = rw_figure_save(f, base);
    rw_figure_free(f);
    if (rc) return rc;
    snprintf(svgpath, sizeof svgpath, "%s.svg", base);
    char *svg = NULL;
    size_t len = 0;
    rc = read_all(svgpath, &svg, &len);
    if (rc) return rc;
    s_printf(&r->body, "<figure id=\"fig-%s\">\n", name);
    inline_svg(&r->body, svg, name, caption);
    free(svg);
    s_puts(&r->body, "<figcaption>");
    s_escape(&r->body, caption);
    s_printf(&r->body, " <span class=\"files\">(plots/%s.svg, .png, data .csv)</span></figcaption>\n</figure>\n", name);
    r->nfig++;
    return r->body.err ? dyn_error_set(DYN_ENOMEM, NULL, 0, "out of memory") : 0;
}

static const char css[] =
    "body{font-family:'DejaVu Sans',Arial,sans-serif;margin:24px;color:#222;max-width:1320px}"
    "h1{font-size:22px;margin:0 0 12px}h2{font-size:17px;margin:28px 0 8px}"
    "table.summary{border-collapse:collapse;font-size:13px}"
    "table.summary th{text-align:left;padding:3px 14px 3px 6px;background:#f2f4f7;font-weight:600}"
    "table.summary td{padding:3px 8px;border-bottom:1px solid #e3e3e3}"
    ".headline{font-size:16px;font-weight:bold;margin:10px 0;color:#a01010}"
    "figure{margin:18px 0;border-top:1px solid #ddd;padding-top:8px}"
    "svg.plot{max-width:100%;height:auto;display:block}"
    "figcaption{font-size:13px;color:#444;margin-top:4px}.files{color:#888}"
    ".note{font-size:13px;color:#444}";

static int write_html(rw_report *r, const char *kind)
{
    str h = {0};
    s_puts(&h, "<!DOCTYPE html>\n<html lang=\"en\"><head><meta charset=\"utf-8\">\n<title>");
    s_escape(&h, r->title);
    s_puts(&h, "</title>\n<style>");
    s_puts(&h, css);
    s_puts(&h, "</style></head>\n<body>\n<h1>");
    s_escape(&h, r->title);
    s_printf(&h, "</h1>\n<h2>Summary</h2>\n<table class=\"summary\" id=\"summary\" data-kind=\"%s\">\n", kind);
    s_add(&h, r->rows.p ? r->rows.p : "", r->rows.len);
    s_puts(&h, "</table>\n");
    s_add(&h, r->heads.p ? r->heads.p : "", r->heads.len);
    s_puts(&h, "<h2>Plots</h2>\n");
    s_add(&h, r->body.p ? r->body.p : "", r->body.len);
    s_puts(&h, "<p class=\"note\">Written by railwear " RAILWEAR_VERSION " (railwear report). Each plot's data is in "
               "plots/NAME.csv.</p>\n</body></html>\n");
    int rc;
    char path[4200];
    snprintf(path, sizeof path, "%s/report.html", r->dir);
    if (r->numeric_err) rc = dyn_error_set(r->numeric_err, path, 0, "%s: report not written", r->numeric_msg);
    else if (h.err) rc = dyn_error_set(DYN_ENOMEM, NULL, 0, "out of memory");
    else rc = rw_atomic_write(path, h.p, h.len);
    free(h.p);
    return rc;
}

int rw_report_has_file(const char *dir, const char *name)
{
    char path[4400];
    snprintf(path, sizeof path, "%s/%s", dir, name);
    struct stat st;
    return stat(path, &st) == 0 && S_ISREG(st.st_mode);
}

int rw_report_run(const char *dir, const char **kind)
{
    struct stat st;
    if (stat(dir, &st) != 0 || !S_ISDIR(st.st_mode))
        return dyn_error_set(DYN_EINPUT, dir, 0, "not a directory");
    const rw_report_kind *k = NULL;
    for (size_t i = 0; i < sizeof kinds / sizeof kinds[0] && !k; i++)
        if (kinds[i].detect(dir)) k = &kinds[i];
    if (!k)
        return dyn_error_set(DYN_EINPUT, dir, 0,
                             "not a railwear run directory (expected summary.json with history.csv (campaign) "
                             "or timeseries.csv.gz (sim))");
    if (kind) *kind = k->name;
    rw_report *r = calloc(1, sizeof *r);
    if (!r) return dyn_error_set(DYN_ENOMEM, NULL, 0, "out of memory");
    snprintf(r->dir, sizeof r->dir, "%s", dir);
    snprintf(r->title, sizeof r->title, "railwear %s report: %s", k->name, dir);
    char plots[4200];
    snprintf(plots, sizeof plots, "%s/plots", dir);
    int rc = 0;
    if (mkdir(plots, 0777) != 0 && errno != EEXIST) rc = dyn_error_set(DYN_EIO, plots, 0, "cannot create: %s", strerror(errno));
    if (rc == 0) rc = k->build(r, dir);
    if (rc == 0) rc = write_html(r, k->name);
    free(r->rows.p), free(r->heads.p), free(r->body.p), free(r);
    rw_plot_release_caches();
    return rc;
}

/* ---- CSV table ---- */

static char *dupn(const char *s, size_t n)
{
    char *d = malloc(n + 1);
    if (d) memcpy(d, s, n), d[n] = 0;
    return d;
}

void rw_table_free(rw_table *t)
{
    if (!t) return;
    for (size_t c = 0; c < t->ncol; c++) {
        if (t->names) free(t->names[c]);
        if (t->num) free(t->num[c]);
        if (t->text) {
            for (size_t i = 0; t->text[c] && i < t->nrow; i++) free(t->text[c][i]);
            free(t->text[c]);
        }
    }
    free(t->names), free(t->num), free(t->text);
    memset(t, 0, sizeof *t);
}

int rw_table_col(const rw_table *t, const char *name)
{
    for (size_t c = 0; c < t->ncol; c++)
        if (!strcmp(t->names[c], name)) return (int)c;
    return -1;
}

int rw_table_read(rw_table *t, const char *path)
{
    memset(t, 0, sizeof *t);
    char *data = NULL;
    size_t len = 0;
    int rc = read_all(path, &data, &len);
    if (rc) return rc;
    /* lines (skipping '#' comments and blank lines) */
    size_t nl = 0;
    for (size_t i = 0; i < len; i++) nl += data[i] == '\n';
    char **lines = calloc(nl + 2, sizeof *lines);
    if (!lines) {
        free(data);
        return dyn_error_set(DYN_ENOMEM, NULL, 0, "out of memory");
    }
    size_t n = 0;
    for (char *p = data; p < data + len;) {
        char *e = memchr(p, '\n', (size_t)(data + len - p));
        if (!e) e = data + len;
        *e = 0;
        if (e > p && e[-1] == '\r') e[-1] = 0;
        if (*p && *p != '#') lines[n++] = p;
        p = e + 1;
    }
    if (n == 0) {
        free(lines), free(data);
        return dyn_error_set(DYN_EINPUT, path, 0, "empty table (no header)");
    }
    size_t ncol = 1;
    for (const char *p = lines[0]; *p; p++) ncol += *p == ',';
    t->ncol = ncol, t->nrow = n - 1;
    t->names = calloc(ncol, sizeof *t->names);
    t->num = calloc(ncol, sizeof *t->num);
    t->text = calloc(ncol, sizeof *t->text);
    rc = (t->names && t->num && t->text) ? 0 : DYN_ENOMEM;
    for (size_t c = 0; rc == 0 && c < ncol; c++) {
        t->num[c] = calloc(t->nrow + 1, sizeof **t->num);
        t->text[c] = calloc(t->nrow + 1, sizeof **t->text);
        if (!t->num[c] || !t->text[c]) rc = DYN_ENOMEM;
    }
    for (size_t i = 0; rc == 0 && i < n; i++) {
        const char *p = lines[i];
        for (size_t c = 0; c < ncol; c++) {
            const char *e = p;
            while (*e && *e != ',') e++;
            char *field = dupn(p, (size_t)(e - p));
            if (!field) {
                rc = DYN_ENOMEM;
                break;
            }
            if (i == 0) t->names[c] = field;
            else {
                char *end;
                double v = strtod(field, &end);
                t->num[c][i - 1] = (end != field && *end == 0) ? v : NAN;
                t->text[c][i - 1] = field;
            }
            if (*e == ',') p = e + 1;
            else {
                p = e;
                if (c + 1 < ncol) {
                    rc = dyn_error_set(DYN_EINPUT, path, (int)i + 1, "%zu fields, expected %zu", c + 1, ncol);
                    break;
                }
            }
        }
    }
    free(lines), free(data);
    if (rc == DYN_ENOMEM) dyn_error_set(DYN_ENOMEM, NULL, 0, "out of memory");
    if (rc) rw_table_free(t);
    return rc;
}

/* ---- summary.json, flattened ---- */

typedef struct {
    const char *p, *end, *path;
    rw_kv *kv;
    int rc;
} jparser;

static void j_ws(jparser *j)
{
    while (j->p < j->end && isspace((unsigned char)*j->p)) j->p++;
}

static int j_fail(jparser *j, const char *what)
{
    if (!j->rc) j->rc = dyn_error_set(DYN_EINPUT, j->path, 0, "malformed JSON: %s", what);
    return j->rc;
}

static int kv_add(rw_kv *kv, const char *key, const char *value)
{
    char **k = realloc(kv->key, (kv->n + 1) * sizeof *k);
    if (!k) return DYN_ENOMEM;
    kv->key = k;
    char **v = realloc(kv->value, (kv->n + 1) * sizeof *v);
    if (!v) return DYN_ENOMEM;
    kv->value = v;
    kv->key[kv->n] = dupn(key, strlen(key));
    kv->value[kv->n] = dupn(value, strlen(value));
    if (!kv->key[kv->n] || !kv->value[kv->n]) {
        free(kv->key[kv->n]), free(kv->value[kv->n]);
        return DYN_ENOMEM;
    }
    kv->n++;
    return 0;
}

/* String token (escapes \" \\ \/ \n \t kept simple; \u kept literally). */
static int j_string(jparser *j, str *out)
{
    if (j->p >= j->end || *j->p != '"') return j_fail(j, "expected a string");
    j->p++;
    while (j->p < j->end && *j->p != '"') {
        if (*j->p == '\\' && j->p + 1 < j->end) {
            j->p++;
            char c = *j->p == 'n' ? '\n' : *j->p == 't' ? '\t' : *j->p;
            s_add(out, &c, 1);
        } else s_add(out, j->p, 1);
        j->p++;
    }
    if (j->p >= j->end) return j_fail(j, "unterminated string");
    j->p++;
    if (!out->p) s_add(out, "", 0);
    return out->err ? (j->rc = DYN_ENOMEM) : 0;
}

static int j_value(jparser *j, const char *prefix, int depth)
{
    if (depth > 32) return j_fail(j, "nested too deep");
    j_ws(j);
    if (j->p >= j->end) return j_fail(j, "unexpected end");
    char key[512];
    if (*j->p == '{' || *j->p == '[') {
        int obj = *j->p == '{';
        j->p++;
        j_ws(j);
        if (j->p < j->end && *j->p == (obj ? '}' : ']')) {
            j->p++;
            return 0;
        }
        for (int idx = 0;; idx++) {
            j_ws(j);
            if (obj) {
                str k = {0};
                if (j_string(j, &k)) {
                    free(k.p);
                    return j->rc;
                }
                snprintf(key, sizeof key, "%s%s%s", prefix, *prefix ? "." : "", k.p);
                free(k.p);
                j_ws(j);
                if (j->p >= j->end || *j->p != ':') return j_fail(j, "expected ':'");
                j->p++;
            } else snprintf(key, sizeof key, "%s[%d]", prefix, idx);
            if (j_value(j, key, depth + 1)) return j->rc;
            j_ws(j);
            if (j->p < j->end && *j->p == ',') {
                j->p++;
                continue;
            }
            if (j->p < j->end && *j->p == (obj ? '}' : ']')) {
                j->p++;
                return 0;
            }
            return j_fail(j, obj ? "expected ',' or '}'" : "expected ',' or ']'");
        }
    }
    str v = {0};
    if (*j->p == '"') {
        if (j_string(j, &v)) {
            free(v.p);
            return j->rc;
        }
    } else {
        const char *s = j->p;
        while (j->p < j->end && !strchr(",}] \t\r\n", *j->p)) j->p++;
        if (j->p == s) return j_fail(j, "expected a value");
        s_add(&v, s, (size_t)(j->p - s));
    }
    int rc = v.err ? DYN_ENOMEM : kv_add(j->kv, prefix, v.p);
    free(v.p);
    if (rc) j->rc = dyn_error_set(DYN_ENOMEM, NULL, 0, "out of memory");
    return j->rc;
}

double rw_kv_num(const rw_kv *kv, const char *key, double def)
{
    const char *v = rw_kv_get(kv, key);
    char *end;
    if (!v) return def;
    double x = strtod(v, &end);
    return (end != v && *end == 0) ? x : def;
}

int rw_kv_read_json(rw_kv *kv, const char *path)
{
    memset(kv, 0, sizeof *kv);
    char *data = NULL;
    size_t len = 0;
    int rc = read_all(path, &data, &len);
    if (rc) return rc;
    jparser j = {data, data + len, path, kv, 0};
    j_ws(&j);
    if (j.p >= j.end || *j.p != '{') rc = j_fail(&j, "expected an object");
    else rc = j_value(&j, "", 0);
    free(data);
    if (rc) rw_kv_free(kv);
    return rc;
}

void rw_kv_free(rw_kv *kv)
{
    if (!kv) return;
    for (size_t i = 0; i < kv->n; i++) free(kv->key[i]), free(kv->value[i]);
    free(kv->key), free(kv->value);
    memset(kv, 0, sizeof *kv);
}

const char *rw_kv_get(const rw_kv *kv, const char *key)
{
    for (size_t i = 0; i < kv->n; i++)
        if (!strcmp(kv->key[i], key)) return kv->value[i];
    return NULL;
}
