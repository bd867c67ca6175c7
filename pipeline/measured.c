/* railwear pipeline — measured-data files (format in measured.h and docs/gap.md). */
#include "measured.h"

#include "output_files.h"

#include "dyn/error.h"

#include <ctype.h>
#include <errno.h>
#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <zlib.h>

#define LINE_MAX_BYTES 65536

void rw_measured_free(rw_measured *m)
{
    if (!m) return;
    for (size_t i = 0; i < m->n_cols; i++) free(m->col[i]);
    free(m->col);
    free(m->x);
    free(m->v);
    free(m);
}

int rw_measured_find(const rw_measured *m, const char *name)
{
    for (size_t i = 0; i < m->n_cols; i++)
        if (!strcmp(m->col[i], name)) return (int)i;
    return -1;
}

const char *rw_measured_meta_get(const rw_measured *m, const char *key)
{
    for (size_t i = 0; i < m->n_meta; i++)
        if (!strcmp(m->meta[i].key, key)) return m->meta[i].value;
    return NULL;
}

int rw_measured_add_meta(rw_measured *m, const char *key, const char *value)
{
    if (m->n_meta >= RW_MEASURED_MAX_META) return dyn_error_set(DYN_EINVAL, NULL, 0, "measured: too many metadata lines");
    if (!*key || strpbrk(key, ":\n\r") || strpbrk(value, "\n\r") || strlen(key) >= sizeof m->meta[0].key ||
        strlen(value) >= sizeof m->meta[0].value)
        return dyn_error_set(DYN_EINVAL, NULL, 0, "measured: bad metadata '%s'", key);
    snprintf(m->meta[m->n_meta].key, sizeof m->meta[0].key, "%s", key);
    snprintf(m->meta[m->n_meta].value, sizeof m->meta[0].value, "%s", value);
    m->n_meta++;
    return 0;
}

static int valid_name(const char *s)
{
    if (!*s) return 0;
    for (; *s; s++)
        if (!isalnum((unsigned char)*s) && *s != '_' && *s != '.') return 0;
    return 1;
}

int rw_measured_create(rw_measured **out, const char *axis, const char *const *cols, size_t n_cols, size_t n_rows)
{
    *out = NULL;
    if (n_cols > RW_MEASURED_MAX_COLS) return dyn_error_set(DYN_EINVAL, NULL, 0, "measured: too many channels");
    rw_measured *m = calloc(1, sizeof *m);
    if (!m) return DYN_ENOMEM;
    snprintf(m->axis, sizeof m->axis, "%s", axis);
    m->col = calloc(n_cols ? n_cols : 1, sizeof *m->col);
    m->x = calloc(n_rows ? n_rows : 1, sizeof *m->x);
    m->v = malloc((n_rows * n_cols > 0 ? n_rows * n_cols : 1) * sizeof *m->v);
    if (!m->col || !m->x || !m->v) {
        rw_measured_free(m);
        return DYN_ENOMEM;
    }
    for (size_t i = 0; i < n_cols; i++) {
        m->col[i] = strdup(cols[i]);
        m->n_cols = i + 1;
        if (!m->col[i]) {
            rw_measured_free(m);
            return DYN_ENOMEM;
        }
    }
    m->n_cols = n_cols, m->n_rows = n_rows;
    for (size_t i = 0; i < n_rows * n_cols; i++) m->v[i] = NAN;
    *out = m;
    return 0;
}

/* ---------------------------------------------------------------- reading */
typedef struct {
    const char *path;
    int line;
    gzFile f;
    char *buf;
} reader;

/* Next line without its end; 1 = got one, 0 = end of file, < 0 error. */
static int next_line(reader *r)
{
    if (!gzgets(r->f, r->buf, LINE_MAX_BYTES)) {
        int err = 0;
        const char *msg = gzerror(r->f, &err);
        if (err && err != Z_STREAM_END)
            return dyn_error_set(DYN_EINPUT, r->path, r->line + 1, "cannot read (%s)", msg ? msg : "zlib error");
        return 0;
    }
    r->line++;
    size_t len = strlen(r->buf);
    if (len == LINE_MAX_BYTES - 1 && r->buf[len - 1] != '\n')
        return dyn_error_set(DYN_EINPUT, r->path, r->line, "line longer than %d bytes", LINE_MAX_BYTES - 1);
    while (len && (r->buf[len - 1] == '\n' || r->buf[len - 1] == '\r')) r->buf[--len] = '\0';
    return 1;
}

static char *trim(char *s)
{
    while (*s == ' ' || *s == '\t') s++;
    size_t n = strlen(s);
    while (n && (s[n - 1] == ' ' || s[n - 1] == '\t')) s[--n] = '\0';
    return s;
}

/* Splits buf at commas in place into at most max fields; returns the count or -1 if more. */
static int split(char *buf, char **field, int max)
{
    int n = 0;
    char *p = buf;
    for (;;) {
        if (n >= max) return -1;
        field[n++] = p;
        char *c = strchr(p, ',');
        if (!c) break;
        *c = '\0';
        p = c + 1;
    }
    return n;
}

static int parse_value(const char *text, double *v)
{
    if (!*text) {
        *v = NAN; /* missing */
        return 0;
    }
    errno = 0;
    char *end = NULL;
    double d = strtod(text, &end);
    if (end == text || *end || errno == ERANGE || !isfinite(d)) return -1;
    *v = d;
    return 0;
}

static int grow(rw_measured *m, size_t *cap)
{
    size_t nc = *cap ? 2 * *cap : 1024;
    double *x = realloc(m->x, nc * sizeof *x);
    if (!x) return DYN_ENOMEM;
    m->x = x;
    double *v = realloc(m->v, nc * (m->n_cols ? m->n_cols : 1) * sizeof *v);
    if (!v) return DYN_ENOMEM;
    m->v = v;
    *cap = nc;
    return 0;
}

static int read_body(reader *r, rw_measured **out)
{
    int rc = next_line(r);
    if (rc < 0) return rc;
    if (rc == 0) return dyn_error_set(DYN_EINPUT, r->path, 0, "empty file; expected '# railwear-measured 1'");
    if (strcmp(trim(r->buf), "# railwear-measured 1"))
        return dyn_error_set(DYN_EINPUT, r->path, r->line, "expected '# railwear-measured 1' as the first line");
    rw_measured *m = calloc(1, sizeof *m);
    if (!m) return DYN_ENOMEM;
    *out = m;
    /* metadata, then the header */
    for (;;) {
        if ((rc = next_line(r)) < 0) return rc;
        if (rc == 0) return dyn_error_set(DYN_EINPUT, r->path, r->line, "no header line (axis and channel names)");
        char *t = trim(r->buf);
        if (!*t) continue;
        if (*t != '#') break;
        t = trim(t + 1);
        if (!*t) continue;
        char *colon = strchr(t, ':');
        if (!colon) return dyn_error_set(DYN_EINPUT, r->path, r->line, "metadata line without 'key: value'");
        *colon = '\0';
        char *key = trim(t), *value = trim(colon + 1);
        if (rw_measured_meta_get(m, key))
            return dyn_error_set(DYN_EINPUT, r->path, r->line, "metadata key '%s' given twice", key);
        if (rw_measured_add_meta(m, key, value))
            return dyn_error_set(DYN_EINPUT, r->path, r->line, "bad or too many metadata lines (key '%.60s')", key);
    }
    char *field[RW_MEASURED_MAX_COLS + 1];
    int nf = split(trim(r->buf), field, RW_MEASURED_MAX_COLS + 1);
    if (nf < 0) return dyn_error_set(DYN_EINPUT, r->path, r->line, "more than %d channels", RW_MEASURED_MAX_COLS);
    const char *axis = trim(field[0]);
    if (strcmp(axis, "s_m") && strcmp(axis, "distance_km"))
        return dyn_error_set(DYN_EINPUT, r->path, r->line, "first column '%.60s': expected the axis s_m or distance_km", axis);
    if (nf < 2) return dyn_error_set(DYN_EINPUT, r->path, r->line, "header names no channel after the axis");
    snprintf(m->axis, sizeof m->axis, "%s", axis);
    m->col = calloc((size_t)nf, sizeof *m->col);
    if (!m->col) return DYN_ENOMEM;
    for (int i = 1; i < nf; i++) {
        const char *name = trim(field[i]);
        if (!valid_name(name))
            return dyn_error_set(DYN_EINPUT, r->path, r->line, "column %d: bad channel name '%.60s' (letters, digits, _ .)", i + 1, name);
        for (size_t j = 0; j < m->n_cols; j++)
            if (!strcmp(m->col[j], name))
                return dyn_error_set(DYN_EINPUT, r->path, r->line, "column %d: channel '%s' given twice", i + 1, name);
        if (!(m->col[m->n_cols] = strdup(name))) return DYN_ENOMEM;
        m->n_cols++;
    }
    size_t cap = 0;
    for (;;) {
        if ((rc = next_line(r)) < 0) return rc;
        if (rc == 0) break;
        char *t = trim(r->buf);
        if (!*t || *t == '#') continue;
        int n = split(t, field, RW_MEASURED_MAX_COLS + 1);
        if (n != (int)m->n_cols + 1)
            return dyn_error_set(DYN_EINPUT, r->path, r->line, "%d fields; expected %zu (the header's)", n < 0 ? RW_MEASURED_MAX_COLS + 1 : n,
                                 m->n_cols + 1);
        if (m->n_rows == cap && (rc = grow(m, &cap))) return rc;
        double x;
        if (parse_value(trim(field[0]), &x) || isnan(x))
            return dyn_error_set(DYN_EINPUT, r->path, r->line, "column 1 (%s): '%.40s' is not a finite number", m->axis, field[0]);
        if (m->n_rows && !(x > m->x[m->n_rows - 1]))
            return dyn_error_set(DYN_EINPUT, r->path, r->line, "%s %.6g does not increase (previous %.6g)", m->axis, x, m->x[m->n_rows - 1]);
        m->x[m->n_rows] = x;
        for (size_t j = 0; j < m->n_cols; j++)
            if (parse_value(trim(field[j + 1]), &m->v[m->n_rows * m->n_cols + j]))
                return dyn_error_set(DYN_EINPUT, r->path, r->line,
                                     "column %zu (%s): '%.40s' is not a finite number (leave the field empty for a missing value)",
                                     j + 2, m->col[j], field[j + 1]);
        m->n_rows++;
    }
    if (m->n_rows < 2) return dyn_error_set(DYN_EINPUT, r->path, r->line, "fewer than 2 data rows");
    return 0;
}

int rw_measured_read(rw_measured **out, const char *path)
{
    *out = NULL;
    reader r = {path, 0, NULL, NULL};
    r.f = gzopen(path, "rb");
    if (!r.f) return dyn_error_set(DYN_EINPUT, path, 0, "cannot open (%s)", strerror(errno ? errno : ENOENT));
    r.buf = malloc(LINE_MAX_BYTES);
    if (!r.buf) {
        gzclose(r.f);
        return DYN_ENOMEM;
    }
    rw_measured *m = NULL;
    int rc = read_body(&r, &m);
    gzclose(r.f);
    free(r.buf);
    if (rc) {
        rw_measured_free(m);
        return rc;
    }
    *out = m;
    return 0;
}

/* ---------------------------------------------------------------- writing */
typedef struct {
    char *p;
    size_t n, cap;
    int rc;
} sbuf;

static void put(sbuf *b, const char *fmt, ...) __attribute__((format(printf, 2, 3)));
static void put(sbuf *b, const char *fmt, ...)
{
    if (b->rc) return;
    for (;;) {
        va_list ap;
        va_start(ap, fmt);
        int k = vsnprintf(b->p ? b->p + b->n : NULL, b->p ? b->cap - b->n : 0, fmt, ap);
        va_end(ap);
        if (k < 0) {
            b->rc = DYN_EIO;
            return;
        }
        if (b->p && b->n + (size_t)k < b->cap) {
            b->n += (size_t)k;
            return;
        }
        size_t nc = (b->cap ? 2 * b->cap : 65536) + (size_t)k;
        char *q = realloc(b->p, nc);
        if (!q) {
            b->rc = DYN_ENOMEM;
            return;
        }
        b->p = q, b->cap = nc;
    }
}

int rw_measured_write(const rw_measured *m, const char *path)
{
    sbuf b = {0};
    put(&b, "# railwear-measured 1\n");
    for (size_t i = 0; i < m->n_meta; i++) put(&b, "# %s: %s\n", m->meta[i].key, m->meta[i].value);
    put(&b, "%s", m->axis);
    for (size_t j = 0; j < m->n_cols; j++) put(&b, ",%s", m->col[j]);
    put(&b, "\n");
    for (size_t i = 0; i < m->n_rows && !b.rc; i++) {
        if (!isfinite(m->x[i])) {
            free(b.p);
            return dyn_error_set(DYN_ENUMERIC, path, 0, "row %zu: non-finite %s refused", i + 1, m->axis);
        }
        put(&b, "%.17g", m->x[i]); /* round-trips exactly */
        for (size_t j = 0; j < m->n_cols; j++) {
            double v = m->v[i * m->n_cols + j];
            if (isinf(v)) {
                free(b.p);
                return dyn_error_set(DYN_ENUMERIC, path, 0, "row %zu: infinite %s refused", i + 1, m->col[j]);
            }
            if (isnan(v)) put(&b, ",");
            else put(&b, ",%.17g", v);
        }
        put(&b, "\n");
    }
    int rc = b.rc ? b.rc : rw_atomic_write(path, b.p, b.n);
    free(b.p);
    return rc;
}
