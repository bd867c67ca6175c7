/* Campaign checkpoints (see checkpoint.h). */
#include "checkpoint.h"

#include "dyn/error.h"
#include "output_files.h"

#include <errno.h>
#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <zlib.h>

#define MAGIC "railwear-checkpoint 1"

void rw_checkpoint_clear(rw_checkpoint *c)
{
    for (int k = 0; k < DYN_VEH_NWS; k++)
        for (int s = 0; s < 2; s++) dyn_profile_free(c->wheel[k][s]);
    for (size_t i = 0; i < c->n_rails; i++) dyn_profile_free(c->rail[i]);
    for (size_t i = 0; i < c->n_rows; i++) free(c->rows[i]);
    free(c->rows);
    memset(c, 0, sizeof *c);
}

int rw_checkpoint_add_row(rw_checkpoint *c, const char *row)
{
    char **r = realloc(c->rows, (c->n_rows + 1) * sizeof *r);
    if (!r) return dyn_error_set(DYN_ENOMEM, NULL, 0, "out of memory");
    c->rows = r;
    if (!(r[c->n_rows] = strdup(row))) return dyn_error_set(DYN_ENOMEM, NULL, 0, "out of memory");
    c->n_rows++;
    return 0;
}

/* Growing text buffer. */
typedef struct {
    char *s;
    size_t n, cap;
    int err;
} buf_t;

static void put(buf_t *b, const char *fmt, ...) __attribute__((format(printf, 2, 3)));
static void put(buf_t *b, const char *fmt, ...)
{
    if (b->err) return;
    for (;;) {
        va_list ap;
        va_start(ap, fmt);
        int k = vsnprintf(b->s ? b->s + b->n : NULL, b->s ? b->cap - b->n : 0, fmt, ap);
        va_end(ap);
        if (k < 0) { b->err = 1; return; }
        if (b->s && b->n + (size_t)k < b->cap) { b->n += (size_t)k; return; }
        size_t cap = b->cap ? 2 * b->cap : 1 << 16;
        while (cap < b->n + (size_t)k + 1) cap *= 2;
        char *ns = realloc(b->s, cap);
        if (!ns) { b->err = 1; return; }
        b->s = ns, b->cap = cap;
    }
}

static void put_profile(buf_t *b, const dyn_profile *p)
{
    const double *y = dyn_profile_y(p), *z = dyn_profile_z(p);
    for (size_t i = 0; i < dyn_profile_size(p); i++) put(b, "%.17g %.17g\n", y[i], z[i]);
}

/* A "nan" in the checkpoint would be read back by sscanf and carried into every later step: refuse
 * before anything is written (the previous checkpoint stays in place). */
static int check_profile_finite(const char *path, const dyn_profile *p, const char *what)
{
    if (!p) return dyn_error_set(DYN_EINVAL, path, 0, "checkpoint: %s profile missing", what);
    const double *y = dyn_profile_y(p), *z = dyn_profile_z(p);
    for (size_t i = 0; i < dyn_profile_size(p); i++)
        if (!isfinite(y[i]) || !isfinite(z[i]))
            return dyn_error_set(DYN_ENUMERIC, path, 0, "refusing to write a non-finite value (y %g, z %g) in the "
                                 "%s profile, point %zu: checkpoint not written", y[i], z[i], what, i + 1);
    return 0;
}

static int check_finite(const char *path, const rw_checkpoint *c)
{
    if (!isfinite(c->distance_km))
        return dyn_error_set(DYN_ENUMERIC, path, 0, "refusing to write a non-finite value (%g) for key "
                             "'distance_km': checkpoint not written", c->distance_km);
    if (!isfinite(c->interval_km))
        return dyn_error_set(DYN_ENUMERIC, path, 0, "refusing to write a non-finite value (%g) for key "
                             "'interval': checkpoint not written", c->interval_km);
    for (int k = 0; k < DYN_VEH_NWS; k++)
        for (int s = 0; s < 2; s++) {
            char what[32];
            snprintf(what, sizeof what, "wheel %d %d", k, s);
            int rc = check_profile_finite(path, c->wheel[k][s], what);
            if (rc) return rc;
        }
    for (size_t i = 0; i < c->n_rails; i++) {
        char what[32];
        snprintf(what, sizeof what, "rail %zu", i);
        int rc = check_profile_finite(path, c->rail[i], what);
        if (rc) return rc;
    }
    for (size_t i = 0; i < c->n_rows; i++)
        if (rw_csv_nonfinite_field(c->rows[i]))
            return dyn_error_set(DYN_ENUMERIC, path, 0, "refusing to write a non-finite value in history row %zu "
                                 "('%.80s'): checkpoint not written", i + 1, c->rows[i]);
    return 0;
}

int rw_checkpoint_format(const char *path, const rw_checkpoint *c, char **text, size_t *len)
{
    *text = NULL, *len = 0;
    int frc = check_finite(path, c);
    if (frc) return frc;
    buf_t b = {0};
    put(&b, "%s\nmission_crc %08x\nstep %d\ndistance_km %.17g\n", MAGIC, (unsigned)c->mission_crc, c->step,
        c->distance_km);
    put(&b, "interval %d %.17g %s %s\n", c->interval_found, c->interval_km,
        c->limiting_param[0] ? c->limiting_param : "-", c->limiting_wheel[0] ? c->limiting_wheel : "-");
    for (int k = 0; k < DYN_VEH_NWS; k++)
        for (int s = 0; s < 2; s++) {
            put(&b, "profile wheel %d %d %zu\n", k, s, dyn_profile_size(c->wheel[k][s]));
            put_profile(&b, c->wheel[k][s]);
        }
    for (size_t i = 0; i < c->n_rails; i++) {
        put(&b, "profile rail %zu %zu\n", i, dyn_profile_size(c->rail[i]));
        put_profile(&b, c->rail[i]);
    }
    for (size_t i = 0; i < c->n_rows; i++) put(&b, "row %s\n", c->rows[i]);
    if (b.err) {
        free(b.s);
        return dyn_error_set(DYN_ENOMEM, path, 0, "out of memory writing the checkpoint");
    }
    uLong crc = crc32(crc32(0L, Z_NULL, 0), (const Bytef *)b.s, (uInt)b.n);
    put(&b, "crc32 %08lx\n", crc);
    if (b.err) {
        free(b.s);
        return dyn_error_set(DYN_ENOMEM, NULL, 0, "out of memory");
    }
    *text = b.s, *len = b.n;
    return 0;
}

int rw_checkpoint_write(const char *path, const rw_checkpoint *c)
{
    char *text;
    size_t len;
    int rc = rw_checkpoint_format(path, c, &text, &len);
    if (rc == 0) rc = rw_atomic_write(path, text, len);
    free(text);
    return rc;
}

/* Reads one line into line (without the newline); returns 0 at EOF. */
static int next_line(const char *text, size_t len, size_t *pos, const char **line, size_t *llen)
{
    if (*pos >= len) return 0;
    const char *s = text + *pos, *e = memchr(s, '\n', len - *pos);
    if (!e) e = text + len;
    *line = s, *llen = (size_t)(e - s);
    *pos = (size_t)(e - text) + 1;
    return 1;
}

static int read_points(const char *path, const char *text, size_t len, size_t *pos, int *lineno, size_t n,
                       dyn_profile_kind kind, dyn_profile **out)
{
    /* each point line has at least 4 bytes ("0 0\n"): a larger count is damage, and allocating it
     * could ask for terabytes (seen while writing fuzz_checkpoint: libFuzzer counts a
     * huge malloc as a crash) */
    if (n > (*pos <= len ? (len - *pos) / 4 + 1 : 0))
        return dyn_error_set(DYN_EINPUT, path, *lineno, "damaged checkpoint: %zu points announced, the file is "
                             "too short for them", n);
    double *y = malloc((n ? n : 1) * sizeof *y), *z = malloc((n ? n : 1) * sizeof *z);
    if (!y || !z) {
        free(y), free(z);
        return dyn_error_set(DYN_ENOMEM, NULL, 0, "out of memory");
    }
    int rc = 0;
    for (size_t i = 0; i < n && rc == 0; i++) {
        const char *l;
        size_t ll;
        char tmp[128];
        ++*lineno;
        if (!next_line(text, len, pos, &l, &ll) || ll >= sizeof tmp) {
            rc = dyn_error_set(DYN_EINPUT, path, *lineno, "damaged checkpoint: expected a point 'y z'");
            break;
        }
        memcpy(tmp, l, ll), tmp[ll] = '\0';
        if (sscanf(tmp, "%lf %lf", &y[i], &z[i]) != 2 || !isfinite(y[i]) || !isfinite(z[i]))
            rc = dyn_error_set(DYN_EINPUT, path, *lineno, "damaged checkpoint: expected a point 'y z' of finite "
                               "numbers");
    }
    if (rc == 0) rc = dyn_profile_create(out, kind, y, z, n, path);
    free(y), free(z);
    return rc;
}

int rw_checkpoint_read(const char *path, rw_checkpoint *c)
{
    memset(c, 0, sizeof *c);
    FILE *f = fopen(path, "rb");
    if (!f) return dyn_error_set(DYN_EINPUT, path, 0, "cannot open the checkpoint: %s", strerror(errno));
    size_t cap = 1 << 16, len = 0;
    char *text = malloc(cap);
    for (size_t k; text && (k = fread(text + len, 1, cap - len, f)) > 0;) {
        len += k;
        if (len == cap) {
            char *nt = realloc(text, cap *= 2);
            if (!nt) free(text);
            text = nt;
        }
    }
    fclose(f);
    if (!text) return dyn_error_set(DYN_ENOMEM, NULL, 0, "out of memory");
    /* the checksum line is the last line */
    int rc = 0;
    size_t end = len;
    if (end > 0 && text[end - 1] == '\n') end--;
    size_t start = end;
    while (start > 0 && text[start - 1] != '\n') start--;
    unsigned long want = 0;
    char last[64] = "";
    if (end - start < sizeof last) memcpy(last, text + start, end - start), last[end - start] = '\0';
    if (len < strlen(MAGIC) + 1 || strncmp(text, MAGIC "\n", strlen(MAGIC) + 1))
        rc = dyn_error_set(DYN_EINPUT, path, 1, "not a railwear checkpoint (expected '%s')", MAGIC);
    else if (sscanf(last, "crc32 %lx", &want) != 1)
        rc = dyn_error_set(DYN_EINPUT, path, 0, "damaged checkpoint: the closing checksum line is missing "
                           "(truncated file?)");
    else if (crc32(crc32(0L, Z_NULL, 0), (const Bytef *)text, (uInt)start) != want)
        rc = dyn_error_set(DYN_EINPUT, path, 0, "damaged checkpoint: checksum mismatch (the file was altered "
                           "or cut); refusing to resume");
    size_t pos = 0;
    int lineno = 0;
    const char *l;
    size_t ll;
    while (rc == 0 && pos < start && next_line(text, start, &pos, &l, &ll)) {
        char line[8192];
        lineno++;
        if (ll >= sizeof line) {
            rc = dyn_error_set(DYN_EINPUT, path, lineno, "damaged checkpoint: line too long");
            break;
        }
        memcpy(line, l, ll), line[ll] = '\0';
        unsigned crc;
        int k, s;
        size_t n, idx;
        char p1[8], p2[16];
        if (lineno == 1) continue;
        /* sscanf takes "nan", "inf" and negative counts: such values are damage, not a state to resume */
        if (sscanf(line, "mission_crc %x", &crc) == 1) c->mission_crc = crc;
        else if (sscanf(line, "step %d", &c->step) == 1) {
            if (c->step < 0) rc = dyn_error_set(DYN_EINPUT, path, lineno, "damaged checkpoint: negative step");
        } else if (sscanf(line, "distance_km %lf", &c->distance_km) == 1) {
            if (!isfinite(c->distance_km) || c->distance_km < 0)
                rc = dyn_error_set(DYN_EINPUT, path, lineno, "damaged checkpoint: distance_km must be a finite "
                                   "number >= 0");
        } else if (sscanf(line, "interval %d %lf %7s %15s", &c->interval_found, &c->interval_km, p1, p2) == 4) {
            if (!isfinite(c->interval_km) || (c->interval_found != 0 && c->interval_found != 1))
                rc = dyn_error_set(DYN_EINPUT, path, lineno, "damaged checkpoint: bad interval line");
            snprintf(c->limiting_param, sizeof c->limiting_param, "%s", strcmp(p1, "-") ? p1 : "");
            snprintf(c->limiting_wheel, sizeof c->limiting_wheel, "%s", strcmp(p2, "-") ? p2 : "");
        } else if (sscanf(line, "profile wheel %d %d %zu", &k, &s, &n) == 3 && k >= 0 && k < DYN_VEH_NWS && s >= 0 &&
                   s < 2 && !c->wheel[k][s])
            rc = read_points(path, text, start, &pos, &lineno, n, DYN_PROFILE_WHEEL, &c->wheel[k][s]);
        else if (sscanf(line, "profile rail %zu %zu", &idx, &n) == 2 && idx == c->n_rails && idx < RW_CKPT_MAX_RAILS) {
            rc = read_points(path, text, start, &pos, &lineno, n, DYN_PROFILE_RAIL, &c->rail[idx]);
            if (rc == 0) c->n_rails++;
        } else if (!strncmp(line, "row ", 4)) {
            if (rw_csv_nonfinite_field(line + 4))
                rc = dyn_error_set(DYN_EINPUT, path, lineno, "damaged checkpoint: non-finite number in a history row");
            else rc = rw_checkpoint_add_row(c, line + 4);
        } else
            rc = dyn_error_set(DYN_EINPUT, path, lineno, "damaged checkpoint: unexpected line");
    }
    for (int k = 0; rc == 0 && k < DYN_VEH_NWS; k++)
        for (int s = 0; s < 2; s++)
            if (!c->wheel[k][s]) rc = dyn_error_set(DYN_EINPUT, path, 0, "damaged checkpoint: wheel profile missing");
    free(text);
    if (rc) rw_checkpoint_clear(c);
    return rc;
}
