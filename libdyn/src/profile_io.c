/* Profile files: reading (gzip-transparent, format detection, dispatch to the readers), shared
 * helpers of the readers, and the atomic writers. See dyn/profile_io.h. */
#include "profile_io_impl.h"

#include "dyn/error.h"

#include <ctype.h>
#include <errno.h>
#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <strings.h>
#include <unistd.h>
#include <zlib.h>

/* Larger inputs are not profiles (a dense profile is < 1 MB); the cap also stops gzip bombs. */
#define IO_MAX_BYTES ((size_t)32 << 20) /* real profile files are < 1 MB; caps gzip bombs */

/* ---------------------------------------------------------------- shared helpers */

int dyn_io_points_push(dyn_io_points *p, double y, double z, int line)
{
    if (p->n == p->cap) {
        size_t cap = p->cap ? 2 * p->cap : 256;
        double *ny = realloc(p->y, cap * sizeof *ny);
        if (!ny) return dyn_error_set(DYN_ENOMEM, NULL, 0, "out of memory");
        p->y = ny;
        double *nz = realloc(p->z, cap * sizeof *nz);
        if (!nz) return dyn_error_set(DYN_ENOMEM, NULL, 0, "out of memory");
        p->z = nz;
        int *nl = realloc(p->line, cap * sizeof *nl);
        if (!nl) return dyn_error_set(DYN_ENOMEM, NULL, 0, "out of memory");
        p->line = nl;
        p->cap = cap;
    }
    p->y[p->n] = y;
    p->z[p->n] = z;
    p->line[p->n] = line;
    p->n++;
    return 0;
}

void dyn_io_points_free(dyn_io_points *p)
{
    if (!p) return;
    free(p->y), free(p->z), free(p->line);
    memset(p, 0, sizeof *p);
}

int dyn_io_next_line(char **cursor, char **line, int *lineno)
{
    char *s = *cursor;
    if (!s || !*s) return 0;
    char *nl = strchr(s, '\n');
    if (nl) {
        *nl = '\0';
        *cursor = nl + 1;
    } else {
        *cursor = s + strlen(s);
    }
    size_t len = strlen(s);
    if (len && s[len - 1] == '\r') s[len - 1] = '\0';
    *line = s;
    (*lineno)++;
    return 1;
}

char *dyn_io_trim(char *s)
{
    while (*s && isspace((unsigned char)*s)) s++;
    size_t len = strlen(s);
    while (len && isspace((unsigned char)s[len - 1])) s[--len] = '\0';
    return s;
}

int dyn_io_is_blank(const char *s)
{
    for (; *s; s++)
        if (!isspace((unsigned char)*s)) return 0;
    return 1;
}

int dyn_io_parse_numbers(char *s, const char *seps, double *vals, int max, char **bad)
{
    int count = 0;
    char *save = NULL;
    for (char *tok = strtok_r(s, seps, &save); tok; tok = strtok_r(NULL, seps, &save)) {
        char *end = NULL;
        errno = 0;
        double v = strtod(tok, &end);
        /* ERANGE on underflow (1e-400) is harmless; on overflow v is inf and caught later */
        if (end == tok || *end != '\0') {
            if (bad) *bad = tok;
            return -1;
        }
        if (count < max) vals[count] = v;
        count++;
    }
    return count;
}

int dyn_io_make_profile(const dyn_io_source *src, dyn_profile_kind kind, const dyn_io_points *pts,
                        dyn_profile **out)
{
    for (size_t i = 0; i < pts->n; i++)
        if (!isfinite(pts->y[i]) || !isfinite(pts->z[i]))
            return dyn_error_set(DYN_EINPUT, src->name, pts->line[i],
                                 "value is not a finite number (NaN or infinity)");
    if (pts->n == 0) return dyn_error_set(DYN_EINPUT, src->name, 0, "no profile points found");
    /* dyn_profile_create names the file in its messages (length, fold-back, self-intersection) */
    return dyn_profile_create(out, kind, pts->y, pts->z, pts->n, src->name);
}

size_t dyn_io_apex(const double *v, size_t n, int *sign)
{
    *sign = 0;
    if (n < 3) return 0;
    double lo_end = v[0] < v[n - 1] ? v[0] : v[n - 1];
    double hi_end = v[0] > v[n - 1] ? v[0] : v[n - 1];
    size_t imax = 0, imin = 0;
    for (size_t i = 1; i < n; i++) {
        if (v[i] > v[imax]) imax = i;
        if (v[i] < v[imin]) imin = i;
    }
    double up = v[imax] - hi_end;   /* how far the maximum stands above both ends */
    double down = lo_end - v[imin]; /* how far the minimum stands below both ends */
    if (up < 0.5 && down < 0.5) return n / 2;
    if (up >= down) {
        *sign = 1;
        return imax;
    }
    *sign = -1;
    return imin;
}

dyn_profile_kind dyn_io_shape_kind(const double *lat, const double *v, size_t n)
{
    if (n < 3) return DYN_PROFILE_RAIL;
    double lo = lat[0], hi = lat[0];
    for (size_t i = 1; i < n; i++) {
        if (lat[i] < lo) lo = lat[i];
        if (lat[i] > hi) hi = lat[i];
    }
    double width = hi - lo;
    if (width > 100.0) return DYN_PROFILE_WHEEL; /* rail heads are 50..80 mm wide */
    int sign;
    size_t ia = dyn_io_apex(v, n, &sign);
    if (sign == 0 || width <= 0) return DYN_PROFILE_RAIL;
    double f = (lat[ia] - lo) / width;
    return (f < 0.2 || f > 0.8) ? DYN_PROFILE_WHEEL : DYN_PROFILE_RAIL;
}

/* ---------------------------------------------------------------- file names */

/* Extension of name without a trailing ".gz" (pointer into a static-free buffer given by caller). */
static void base_extension(const char *name, char *ext, size_t cap)
{
    ext[0] = '\0';
    if (!name) return;
    const char *slash = strrchr(name, '/');
    const char *base = slash ? slash + 1 : name;
    size_t len = strlen(base);
    if (len > 3 && strcasecmp(base + len - 3, ".gz") == 0) len -= 3;
    for (size_t i = len; i-- > 0;) {
        if (base[i] == '.') {
            size_t el = len - i - 1;
            if (el >= cap) return;
            for (size_t k = 0; k < el; k++) ext[k] = (char)tolower((unsigned char)base[i + 1 + k]);
            ext[el] = '\0';
            return;
        }
    }
}

static dyn_profile_kind ext_kind(const char *ext)
{
    if (!strcmp(ext, "prw") || !strcmp(ext, "whl") || !strcmp(ext, "whe")) return DYN_PROFILE_WHEEL;
    if (!strcmp(ext, "prr") || !strcmp(ext, "ban") || !strcmp(ext, "rai")) return DYN_PROFILE_RAIL;
    return DYN_PROFILE_UNKNOWN;
}

static dyn_profile_format ext_format(const char *ext)
{
    if (!strcmp(ext, "prw") || !strcmp(ext, "prr")) return DYN_FMT_SIMPACK;
    if (!strcmp(ext, "whl") || !strcmp(ext, "ban")) return DYN_FMT_MINIPROF;
    if (!strcmp(ext, "mpt")) return DYN_FMT_MPT;
    if (!strcmp(ext, "txt") || !strcmp(ext, "csv") || !strcmp(ext, "dat")) return DYN_FMT_TEXT;
    return DYN_FMT_UNKNOWN;
}

static int ends_with_gz(const char *path)
{
    size_t len = strlen(path);
    return len > 3 && strcasecmp(path + len - 3, ".gz") == 0;
}

/* ---------------------------------------------------------------- gzip */

static int is_gzip(const unsigned char *d, size_t n) { return n >= 2 && d[0] == 0x1f && d[1] == 0x8b; }

/* Inflates one or more concatenated gzip members. A stream that ends before its trailer is a
 * truncated file: an input error, not an I/O error. */
static int gunzip(const char *name, const unsigned char *in, size_t n, unsigned char **out,
                  size_t *out_n)
{
    *out = NULL;
    *out_n = 0;
    size_t cap = n * 4 + 1024, len = 0;
    unsigned char *buf = malloc(cap + 1);
    if (!buf) return dyn_error_set(DYN_ENOMEM, name, 0, "out of memory");
    z_stream zs;
    memset(&zs, 0, sizeof zs);
    if (inflateInit2(&zs, 16 + MAX_WBITS) != Z_OK) {
        free(buf);
        return dyn_error_set(DYN_ENOMEM, name, 0, "cannot initialise zlib");
    }
    size_t pos = 0;
    int rc = 0;
    for (;;) {
        if (len == cap) {
            if (cap >= IO_MAX_BYTES) {
                rc = dyn_error_set(DYN_EINPUT, name, 0, "decompressed data larger than %zu MB",
                                   IO_MAX_BYTES >> 20);
                break;
            }
            cap *= 2;
            unsigned char *nb = realloc(buf, cap + 1);
            if (!nb) {
                rc = dyn_error_set(DYN_ENOMEM, name, 0, "out of memory");
                break;
            }
            buf = nb;
        }
        size_t in_chunk = n - pos > (1u << 30) ? (1u << 30) : n - pos;
        size_t out_chunk = cap - len > (1u << 30) ? (1u << 30) : cap - len;
        zs.next_in = (unsigned char *)(in + pos);
        zs.avail_in = (uInt)in_chunk;
        zs.next_out = buf + len;
        zs.avail_out = (uInt)out_chunk;
        int zr = inflate(&zs, Z_NO_FLUSH);
        pos += in_chunk - zs.avail_in;
        len += out_chunk - zs.avail_out;
        if (zr == Z_STREAM_END) {
            /* another member follows? (gzip allows concatenation) */
            if (pos + 2 <= n && is_gzip(in + pos, n - pos)) {
                inflateReset(&zs);
                continue;
            }
            break;
        }
        if (zr == Z_DATA_ERROR || zr == Z_NEED_DICT) {
            rc = dyn_error_set(DYN_EINPUT, name, 0, "corrupt gzip data (%s)",
                               zs.msg ? zs.msg : "invalid stream");
            break;
        }
        if (zr == Z_MEM_ERROR) {
            rc = dyn_error_set(DYN_ENOMEM, name, 0, "out of memory in zlib");
            break;
        }
        if (zr == Z_BUF_ERROR || zr == Z_OK) {
            if (pos >= n && zs.avail_out > 0) {
                rc = dyn_error_set(DYN_EINPUT, name, 0,
                                   "truncated gzip data (the compressed stream ends early)");
                break;
            }
            continue;
        }
        rc = dyn_error_set(DYN_EINPUT, name, 0, "gzip error %d", zr);
        break;
    }
    inflateEnd(&zs);
    if (rc) {
        free(buf);
        return rc;
    }
    buf[len] = '\0';
    *out = buf;
    *out_n = len;
    return 0;
}

/* ---------------------------------------------------------------- detection */

/* First byte that makes the data binary (NUL or a control character other than white space and
 * the DOS end-of-file mark), or size if it is text. */
static size_t first_binary_byte(const unsigned char *d, size_t n)
{
    for (size_t i = 0; i < n; i++) {
        unsigned char c = d[i];
        if (c == '\t' || c == '\n' || c == '\r' || c == '\f' || c == '\v' || c == 0x1a) continue;
        if (c < 0x20 || c == 0x7f) return i;
    }
    return n;
}

static int line_of_offset(const unsigned char *d, size_t off)
{
    int line = 1;
    for (size_t i = 0; i < off; i++)
        if (d[i] == '\n') line++;
    return line;
}

/* Detection on plain text (NUL-terminated copy available as d[0..n)). */
static dyn_profile_format detect_text(const unsigned char *d, size_t n)
{
    size_t i = 0;
    if (n >= 3 && d[0] == 0xef && d[1] == 0xbb && d[2] == 0xbf) i = 3; /* UTF-8 BOM */
    int nonblank = 0;
    dyn_profile_format first_guess = DYN_FMT_UNKNOWN;
    char buf[256];
    while (i < n) {
        size_t j = i;
        while (j < n && d[j] != '\n') j++;
        size_t len = j - i < sizeof buf - 1 ? j - i : sizeof buf - 1;
        memcpy(buf, d + i, len);
        buf[len] = '\0';
        i = j + 1;
        char *bang = strchr(buf, '!');
        if (bang) *bang = '\0';
        char *s = dyn_io_trim(buf);
        /* SIMPACK blocks anywhere in the file win */
        if (!strncmp(s, "header.begin", 12) || !strncmp(s, "spline.begin", 12) ||
            !strncmp(s, "point.begin", 11))
            return DYN_FMT_SIMPACK;
        if (!*s) continue;
        nonblank++;
        if (first_guess != DYN_FMT_UNKNOWN) continue;
        if (nonblank <= 3 && (strstr(s, "MINIPROF") || strstr(s, "MINIWHEELPROF"))) {
            first_guess = DYN_FMT_MINIPROF;
            continue;
        }
        if (nonblank == 1) {
            size_t l = strlen(s);
            if (s[0] == '[' && s[l - 1] == ']') {
                first_guess = DYN_FMT_MPT;
                continue;
            }
            const char *k = s[0] == '"' ? s + 1 : s;
            const char *q = k;
            while (isalnum((unsigned char)*q) || *q == '_' || *q == '.') q++;
            if (q > k && isalpha((unsigned char)*k) && *q == '=') {
                first_guess = DYN_FMT_MINIPROF;
                continue;
            }
        }
        if (nonblank > 3 && first_guess == DYN_FMT_UNKNOWN) first_guess = DYN_FMT_TEXT;
    }
    if (first_guess == DYN_FMT_UNKNOWN && nonblank > 0) first_guess = DYN_FMT_TEXT;
    return first_guess;
}

dyn_profile_format dyn_profile_detect_format(const unsigned char *data, size_t size)
{
    if (!data || size == 0) return DYN_FMT_UNKNOWN;
    if (is_gzip(data, size)) {
        unsigned char *plain = NULL;
        size_t n = 0;
        if (gunzip("buffer", data, size, &plain, &n)) return DYN_FMT_UNKNOWN;
        dyn_profile_format f =
            first_binary_byte(plain, n) < n ? DYN_FMT_UNKNOWN : detect_text(plain, n);
        free(plain);
        return f;
    }
    if (first_binary_byte(data, size) < size) return DYN_FMT_UNKNOWN;
    return detect_text(data, size);
}

/* ---------------------------------------------------------------- reading */

int dyn_profile_read_buffer(dyn_profile **out, const char *name, const unsigned char *data,
                            size_t size, dyn_profile_kind kind_hint)
{
    if (!out) return dyn_error_set(DYN_EINVAL, NULL, 0, "dyn_profile_read_buffer: out is NULL");
    *out = NULL;
    if (!name) name = "(buffer)";
    if (!data && size) return dyn_error_set(DYN_EINVAL, name, 0, "NULL data");
    if (size > IO_MAX_BYTES)
        return dyn_error_set(DYN_EINPUT, name, 0, "file larger than %zu MB: not a profile",
                             IO_MAX_BYTES >> 20);

    unsigned char *text = NULL;
    size_t n = 0;
    if (is_gzip(data, size)) {
        int rc = gunzip(name, data, size, &text, &n);
        if (rc) return rc;
    } else {
        text = malloc(size + 1);
        if (!text) return dyn_error_set(DYN_ENOMEM, name, 0, "out of memory");
        if (size) memcpy(text, data, size);
        text[size] = '\0';
        n = size;
    }

    int rc = 0;
    size_t bad = first_binary_byte(text, n);
    if (bad < n) {
        rc = dyn_error_set(DYN_EINPUT, name, line_of_offset(text, bad),
                           "binary data (byte 0x%02x at offset %zu): not a profile text file",
                           text[bad], bad);
        free(text);
        return rc;
    }
    /* DOS end-of-file marks become blanks so that the readers see plain text */
    for (size_t i = 0; i < n; i++)
        if (text[i] == 0x1a) text[i] = ' ';
    if (dyn_io_is_blank((const char *)text)) {
        free(text);
        return dyn_error_set(DYN_EINPUT, name, 0, "empty file: no profile data");
    }

    char ext[16];
    base_extension(name, ext, sizeof ext);
    dyn_profile_format fmt = detect_text(text, n);
    dyn_profile_format efmt = ext_format(ext);
    /* the extension breaks ties: bare numbers in a .prw are a broken SIMPACK file, in a .whl a
     * MiniProf file without header */
    if ((fmt == DYN_FMT_TEXT || fmt == DYN_FMT_UNKNOWN) && efmt != DYN_FMT_UNKNOWN) fmt = efmt;
    if (fmt == DYN_FMT_UNKNOWN) fmt = DYN_FMT_TEXT;

    char *start = (char *)text;
    if (n >= 3 && text[0] == 0xef && text[1] == 0xbb && text[2] == 0xbf) start += 3;
    dyn_io_source src = {name, start, n - (size_t)(start - (char *)text), kind_hint, ext_kind(ext)};
    switch (fmt) {
    case DYN_FMT_SIMPACK: rc = dyn_io_read_simpack(&src, out); break;
    case DYN_FMT_MINIPROF: rc = dyn_io_read_miniprof(&src, out); break;
    case DYN_FMT_MPT: rc = dyn_io_read_mpt(&src, out); break;
    default: rc = dyn_io_read_text(&src, out); break;
    }
    free(text);
    if (rc) {
        dyn_profile_free(*out);
        *out = NULL;
    }
    return rc;
}

int dyn_profile_read(dyn_profile **out, const char *path, dyn_profile_kind kind_hint)
{
    if (!out) return dyn_error_set(DYN_EINVAL, NULL, 0, "dyn_profile_read: out is NULL");
    *out = NULL;
    if (!path) return dyn_error_set(DYN_EINVAL, NULL, 0, "dyn_profile_read: path is NULL");
    FILE *f = fopen(path, "rb");
    if (!f) return dyn_error_set(DYN_EIO, path, 0, "cannot open: %s", strerror(errno));
    size_t cap = 1 << 16, n = 0;
    unsigned char *buf = malloc(cap);
    if (!buf) {
        fclose(f);
        return dyn_error_set(DYN_ENOMEM, path, 0, "out of memory");
    }
    for (;;) {
        if (n == cap) {
            if (cap >= IO_MAX_BYTES) {
                free(buf);
                fclose(f);
                return dyn_error_set(DYN_EINPUT, path, 0, "file larger than %zu MB: not a profile",
                                     IO_MAX_BYTES >> 20);
            }
            unsigned char *nb = realloc(buf, cap * 2);
            if (!nb) {
                free(buf);
                fclose(f);
                return dyn_error_set(DYN_ENOMEM, path, 0, "out of memory");
            }
            buf = nb;
            cap *= 2;
        }
        size_t got = fread(buf + n, 1, cap - n, f);
        n += got;
        if (got == 0) break;
    }
    int err = ferror(f);
    fclose(f);
    if (err) {
        free(buf);
        return dyn_error_set(DYN_EIO, path, 0, "read error");
    }
    int rc = dyn_profile_read_buffer(out, path, buf, n, kind_hint);
    free(buf);
    return rc;
}

/* ---------------------------------------------------------------- writing */

/* Text sink: plain FILE or gzip. */
typedef struct {
    FILE *f;
    gzFile gz;
    int failed;
    int err; /* errno of the first failure (0: not known) */
} sink;

static void sink_fail(sink *s)
{
    if (!s->failed) s->err = errno;
    s->failed = 1;
}

static void sink_printf(sink *s, const char *fmt, ...) __attribute__((format(printf, 2, 3)));
static void sink_printf(sink *s, const char *fmt, ...)
{
    char buf[512];
    va_list ap;
    va_start(ap, fmt);
    int len = vsnprintf(buf, sizeof buf, fmt, ap);
    va_end(ap);
    if (len < 0 || (size_t)len >= sizeof buf) {
        s->failed = 1;
        return;
    }
    if (s->gz) {
        if (len > 0 && gzwrite(s->gz, buf, (unsigned)len) != len) sink_fail(s);
    } else if (fwrite(buf, 1, (size_t)len, s->f) != (size_t)len) {
        sink_fail(s);
    }
}

typedef void (*body_writer)(sink *s, const dyn_profile *p);

/* Writes into a temporary file beside path, then renames it over path, so that readers never see
 * a half-written profile. */
static int write_atomic(const dyn_profile *p, const char *path, body_writer body)
{
    if (!p || !path) return dyn_error_set(DYN_EINVAL, NULL, 0, "profile writer: NULL argument");
    /* profiles are checked on creation, but a NaN written here would only show when the file is read
     * back (a campaign's profiles of every step): refuse before anything is created */
    const double *py = dyn_profile_y(p), *pz = dyn_profile_z(p);
    for (size_t i = 0; i < dyn_profile_size(p); i++)
        if (!isfinite(py[i]) || !isfinite(pz[i]))
            return dyn_error_set(DYN_ENUMERIC, path, 0, "refusing to write a non-finite value (%g) in column '%s', "
                                 "point %zu: profile not written", isfinite(py[i]) ? pz[i] : py[i],
                                 isfinite(py[i]) ? "z" : "y", i + 1);
    size_t len = strlen(path);
    char *tmp = malloc(len + 16);
    if (!tmp) return dyn_error_set(DYN_ENOMEM, path, 0, "out of memory");
    snprintf(tmp, len + 16, "%s.tmpXXXXXX", path);
    int fd = mkstemp(tmp);
    if (fd < 0) {
        int e = errno;
        free(tmp);
        return dyn_error_set(DYN_EIO, path, 0, "cannot create temporary file: %s", strerror(e));
    }
    sink s = {NULL, NULL, 0, 0};
    if (ends_with_gz(path)) {
        s.gz = gzdopen(fd, "wb");
        if (!s.gz) close(fd);
    } else {
        s.f = fdopen(fd, "w");
        if (!s.f) close(fd);
    }
    if (!s.gz && !s.f) {
        unlink(tmp);
        free(tmp);
        return dyn_error_set(DYN_EIO, path, 0, "cannot open temporary file");
    }
    body(&s, p);
    if (s.gz) {
        if (gzclose(s.gz) != Z_OK) sink_fail(&s);
    } else {
        if (fflush(s.f) != 0 || fsync(fileno(s.f)) != 0) sink_fail(&s);
        if (fclose(s.f) != 0) sink_fail(&s);
    }
    if (s.failed) {
        unlink(tmp);
        free(tmp);
        return dyn_error_set(DYN_EIO, path, 0, "write failed%s%s", s.err ? ": " : "", s.err ? strerror(s.err) : "");
    }
    if (rename(tmp, path) != 0) {
        int e = errno;
        unlink(tmp);
        free(tmp);
        return dyn_error_set(DYN_EIO, path, 0, "cannot rename temporary file: %s", strerror(e));
    }
    free(tmp);
    return 0;
}

static void simpack_body(sink *s, const dyn_profile *p)
{
    int wheel = dyn_profile_get_kind(p) == DYN_PROFILE_WHEEL;
    const char *src = dyn_profile_source(p);
    sink_printf(s, "! SIMPACK rail-wheel profile written by railwear\n");
    sink_printf(s, "! canonical frame: y toward the field side, z downward, mm\n");
    sink_printf(s, "  header.begin\n");
    sink_printf(s, "    version       =  1   ! Version flag\n");
    sink_printf(s, "    type          =  %d   ! 0=rail profile, 1=wheel profile\n", wheel ? 1 : 0);
    sink_printf(s, "  header.end\n");
    sink_printf(s, "  spline.begin\n");
    sink_printf(s, "    approx.smooth  = +0.0\n");
    /* the source name goes into a quoted string: drop quote characters and keep it short */
    char name[200];
    size_t k = 0;
    for (const char *c = src; *c && k < sizeof name - 1; c++)
        if (*c != '\'' && *c != '!' && (unsigned char)*c >= 0x20) name[k++] = *c;
    name[k] = '\0';
    sink_printf(s, "    comment        = '%s'\n", name);
    sink_printf(s, "    point.dist.min = +0.0\n");
    sink_printf(s, "    shift.y        = +0.0\n");
    sink_printf(s, "    shift.z        = +0.0\n");
    sink_printf(s, "    rotate         = +0.0\n");
    sink_printf(s, "    bound.y.min    = +1.0   ! min > max: no bound\n");
    sink_printf(s, "    bound.y.max    = +0.0\n");
    sink_printf(s, "    bound.z.min    = +1.0\n");
    sink_printf(s, "    bound.z.max    = +0.0\n");
    sink_printf(s, "    mirror.y       =  0\n");
    sink_printf(s, "    mirror.z       =  0\n");
    sink_printf(s, "    inversion      =  0\n");
    sink_printf(s, "    units.len.f    = +1.0e+03   ! mm\n");
    sink_printf(s, "    units.ang.f    = +1.0e+00   ! rad\n");
    sink_printf(s, "    point.begin\n");
    size_t n = dyn_profile_size(p);
    const double *y = dyn_profile_y(p), *z = dyn_profile_z(p);
    for (size_t i = 0; i < n; i++) sink_printf(s, "%+.15e\t%+.15e\n", y[i], z[i]);
    sink_printf(s, "    point.end\n");
    sink_printf(s, "  spline.end\n");
}

static void csv_body(sink *s, const dyn_profile *p)
{
    sink_printf(s, "# %s profile, canonical frame: y toward the field side, z downward, mm\n",
                dyn_profile_kind_name(dyn_profile_get_kind(p)));
    sink_printf(s, "y_mm,z_mm\n");
    size_t n = dyn_profile_size(p);
    const double *y = dyn_profile_y(p), *z = dyn_profile_z(p);
    for (size_t i = 0; i < n; i++) sink_printf(s, "%.15g,%.15g\n", y[i], z[i]);
}

int dyn_profile_write_simpack(const dyn_profile *p, const char *path)
{
    return write_atomic(p, path, simpack_body);
}

int dyn_profile_write_csv(const dyn_profile *p, const char *path)
{
    return write_atomic(p, path, csv_body);
}

int dyn_profile_write(const dyn_profile *p, const char *path)
{
    if (!path) return dyn_error_set(DYN_EINVAL, NULL, 0, "dyn_profile_write: path is NULL");
    char ext[16];
    base_extension(path, ext, sizeof ext);
    if (ext_format(ext) == DYN_FMT_SIMPACK) return dyn_profile_write_simpack(p, path);
    return dyn_profile_write_csv(p, path);
}
