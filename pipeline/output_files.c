/* Atomic output files, gzip CSV, JSON builder, run directories (see output_files.h). */
#include "output_files.h"

#include "dyn/error.h"

#include <dirent.h>
#include <errno.h>
#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>
#include <zlib.h>

static int io_error(const char *path, const char *what)
{
    return dyn_error_set(DYN_EIO, path, 0, "%s: %s", what, strerror(errno));
}

/* mkstemp on "<path>.tmp-XXXXXX"; tmp receives the name */
static int make_temp(const char *path, char *tmp, size_t size)
{
    int n = snprintf(tmp, size, "%s.tmp-XXXXXX", path);
    if (n < 0 || (size_t)n >= size) return dyn_error_set(DYN_EINVAL, path, 0, "path too long");
    int fd = mkstemp(tmp);
    if (fd < 0) return io_error(path, "cannot create a temporary file");
    fchmod(fd, 0644); /* mkstemp makes 0600; outputs are ordinary files */
    return fd;
}

int rw_atomic_write(const char *path, const void *data, size_t len)
{
    char tmp[4200];
    int fd = make_temp(path, tmp, sizeof tmp);
    if (fd < 0) return fd;
    const char *p = data;
    size_t left = len;
    while (left > 0) {
        ssize_t w = write(fd, p, left);
        if (w < 0 && errno == EINTR) continue;
        if (w <= 0) {
            int rc = io_error(path, "write failed");
            close(fd);
            unlink(tmp);
            return rc;
        }
        p += w;
        left -= (size_t)w;
    }
    if (fsync(fd) || close(fd)) {
        int rc = io_error(path, "write failed");
        unlink(tmp);
        return rc;
    }
    if (rename(tmp, path)) {
        int rc = io_error(path, "cannot rename the temporary file into place");
        unlink(tmp);
        return rc;
    }
    return 0;
}

size_t rw_csv_nonfinite_field(const char *row)
{
    size_t field = 1;
    for (const char *p = row; *p; field++) {
        const char *e = strchr(p, ',');
        size_t n = e ? (size_t)(e - p) : strlen(p);
        char buf[64], *end;
        if (n > 0 && n < sizeof buf) {
            memcpy(buf, p, n), buf[n] = '\0';
            double v = strtod(buf, &end);
            if (*end == '\0' && !isfinite(v)) return field;
        }
        if (!e) break;
        p = e + 1;
    }
    return 0;
}

/* Name of the k-th (1-based) column of a CSV header line. */
static void header_column(const char *header, size_t k, char *buf, size_t n)
{
    const char *p = header;
    for (size_t i = 1; i < k && p; i++) p = strchr(p, ',') ? strchr(p, ',') + 1 : NULL;
    size_t len = p ? strcspn(p, ",") : 1;
    snprintf(buf, n, "%.*s", (int)(len < n ? len : n - 1), p ? p : "?");
}

int rw_csv_write_rows(const char *path, const char *header, const char *const *rows, size_t n)
{
    size_t cap = strlen(header) + 2;
    for (size_t i = 0; i < n; i++) {
        size_t f = rw_csv_nonfinite_field(rows[i]);
        if (f) {
            char col[128];
            header_column(header, f, col, sizeof col);
            return dyn_error_set(DYN_ENUMERIC, path, 0, "refusing to write a non-finite value in column '%s', "
                                 "row %zu: not written", col, i + 1);
        }
        cap += strlen(rows[i]) + 1;
    }
    char *s = malloc(cap), *p = s;
    if (!s) return dyn_error_set(DYN_ENOMEM, NULL, 0, "out of memory");
    p += sprintf(p, "%s\n", header);
    for (size_t i = 0; i < n; i++) p += sprintf(p, "%s\n", rows[i]);
    int rc = rw_atomic_write(path, s, (size_t)(p - s));
    free(s);
    return rc;
}

/* ---- gzip CSV ------------------------------------------------------------------------------ */

struct rw_csvgz {
    gzFile gz;
    int fd_sync; /* duplicate descriptor for fsync after gzclose */
    char path[4096], tmp[4200];
    const char **columns;
    size_t ncol, field, rows;
    char line[65536];
    size_t len;
    int failed;
};

static int csv_append(rw_csvgz *w, const char *text)
{
    size_t n = strlen(text);
    if (w->len + n + 2 > sizeof w->line) {
        w->failed = 1;
        return dyn_error_set(DYN_EINVAL, w->path, 0, "CSV row too long");
    }
    if (w->field > 0) w->line[w->len++] = ',';
    memcpy(w->line + w->len, text, n);
    w->len += n;
    return 0;
}

static int csv_field(rw_csvgz *w, const char *text)
{
    if (w->failed) return DYN_EIO;
    if (w->field >= w->ncol) {
        w->failed = 1;
        return dyn_error_set(DYN_EINVAL, w->path, 0, "row %zu has more than %zu fields", w->rows + 1, w->ncol);
    }
    int rc = csv_append(w, text);
    if (!rc) w->field++;
    return rc;
}

int rw_csvgz_open(rw_csvgz **out, const char *path, const char *const *columns, size_t ncol)
{
    *out = NULL;
    rw_csvgz *w = calloc(1, sizeof *w);
    if (!w) return dyn_error_set(DYN_ENOMEM, NULL, 0, "out of memory");
    snprintf(w->path, sizeof w->path, "%s", path);
    int fd = make_temp(path, w->tmp, sizeof w->tmp);
    if (fd < 0) {
        free(w);
        return fd;
    }
    w->fd_sync = dup(fd);
    /* zlib level 1 (its fastest): level 6 took a quarter of `railwear sim`'s wall time for files
     * 7-8 % smaller (docs/performance.md, "What the coach's outputs cost") */
    w->gz = gzdopen(fd, "wb1");
    if (!w->gz || w->fd_sync < 0) {
        int rc = io_error(path, "cannot open gzip stream");
        if (w->gz) gzclose(w->gz);
        else close(fd);
        if (w->fd_sync >= 0) close(w->fd_sync);
        unlink(w->tmp);
        free(w);
        return rc;
    }
    w->columns = calloc(ncol ? ncol : 1, sizeof *w->columns);
    w->ncol = ncol;
    for (size_t i = 0; i < ncol && w->columns; i++) w->columns[i] = columns[i];
    int rc = w->columns ? 0 : dyn_error_set(DYN_ENOMEM, NULL, 0, "out of memory");
    for (size_t i = 0; i < ncol && !rc; i++) rc = csv_field(w, columns[i]);
    if (!rc) {
        w->line[w->len++] = '\n';
        if (gzwrite(w->gz, w->line, (unsigned)w->len) != (int)w->len) rc = io_error(path, "gzip write failed");
        w->len = 0;
        w->field = 0;
    }
    if (rc) {
        rw_csvgz_close(w, 0);
        return rc;
    }
    *out = w;
    return 0;
}

int rw_csvgz_num(rw_csvgz *w, double v)
{
    if (!isfinite(v)) {
        w->failed = 1;
        return dyn_error_set(DYN_ENUMERIC, w->path, 0, "refusing to write a non-finite value (%g) in column '%s', "
                             "row %zu", v, w->field < w->ncol ? w->columns[w->field] : "?", w->rows + 1);
    }
    char buf[40];
    snprintf(buf, sizeof buf, "%.10g", v == 0.0 ? 0.0 : v); /* no "-0" */
    return csv_field(w, buf);
}

int rw_csvgz_int(rw_csvgz *w, long v)
{
    char buf[32];
    snprintf(buf, sizeof buf, "%ld", v);
    return csv_field(w, buf);
}

int rw_csvgz_str(rw_csvgz *w, const char *s)
{
    if (strpbrk(s, ",\"\n\r")) {
        w->failed = 1;
        return dyn_error_set(DYN_EINVAL, w->path, 0, "CSV text field with a comma, quote or newline");
    }
    return csv_field(w, s);
}

int rw_csvgz_end_row(rw_csvgz *w)
{
    if (w->failed) return DYN_EIO;
    if (w->field != w->ncol) {
        w->failed = 1;
        return dyn_error_set(DYN_EINVAL, w->path, 0, "row %zu has %zu fields, expected %zu", w->rows + 1, w->field,
                             w->ncol);
    }
    w->line[w->len++] = '\n';
    if (gzwrite(w->gz, w->line, (unsigned)w->len) != (int)w->len) {
        w->failed = 1;
        return io_error(w->path, "gzip write failed");
    }
    w->len = 0;
    w->field = 0;
    w->rows++;
    return 0;
}

size_t rw_csvgz_rows(const rw_csvgz *w) { return w ? w->rows : 0; }

int rw_csvgz_close(rw_csvgz *w, int commit)
{
    if (!w) return 0;
    int rc = 0;
    if (commit && (w->failed || w->field != 0))
        rc = dyn_error_set(DYN_EIO, w->path, 0, "incomplete CSV (an earlier write failed)");
    if (gzclose(w->gz) != Z_OK && !rc && commit) rc = io_error(w->path, "gzip close failed");
    if (!rc && commit && fsync(w->fd_sync)) rc = io_error(w->path, "fsync failed");
    close(w->fd_sync);
    if (!rc && commit && rename(w->tmp, w->path)) rc = io_error(w->path, "cannot rename the temporary file");
    if (rc || !commit) unlink(w->tmp);
    free(w->columns);
    free(w);
    return rc;
}

/* ---- JSON ---------------------------------------------------------------------------------- */

#define JSON_DEPTH 32

struct rw_json {
    char *buf;
    size_t len, cap;
    int depth;
    int is_array[JSON_DEPTH];
    size_t count[JSON_DEPTH];
    int have_key;
    char key[128];
    int err;
};

static void jput(rw_json *j, const char *s, size_t n)
{
    if (j->err) return;
    if (j->len + n + 1 > j->cap) {
        size_t cap = j->cap ? j->cap : 1024;
        while (j->len + n + 1 > cap) cap *= 2;
        char *b = realloc(j->buf, cap);
        if (!b) {
            j->err = dyn_error_set(DYN_ENOMEM, NULL, 0, "out of memory");
            return;
        }
        j->buf = b;
        j->cap = cap;
    }
    memcpy(j->buf + j->len, s, n);
    j->len += n;
    j->buf[j->len] = '\0';
}

static void jputs(rw_json *j, const char *s) { jput(j, s, strlen(s)); }

static void jstring(rw_json *j, const char *s)
{
    jputs(j, "\"");
    for (const unsigned char *p = (const unsigned char *)s; *p; p++) {
        char esc[8];
        if (*p == '"' || *p == '\\') {
            esc[0] = '\\';
            esc[1] = (char)*p;
            jput(j, esc, 2);
        } else if (*p < 0x20) {
            snprintf(esc, sizeof esc, "\\u%04x", *p);
            jputs(j, esc);
        } else
            jput(j, (const char *)p, 1);
    }
    jputs(j, "\"");
}

int rw_json_create(rw_json **out)
{
    *out = calloc(1, sizeof **out);
    return *out ? 0 : dyn_error_set(DYN_ENOMEM, NULL, 0, "out of memory");
}

void rw_json_free(rw_json *j)
{
    if (!j) return;
    free(j->buf);
    free(j);
}

/* separator, indentation and key before a value */
static int jvalue_start(rw_json *j)
{
    if (j->err) return j->err;
    if (j->depth > 0) {
        int arr = j->is_array[j->depth - 1];
        if (!arr && !j->have_key) return j->err = dyn_error_set(DYN_EINVAL, NULL, 0, "JSON value without a key");
        if (arr && j->have_key) return j->err = dyn_error_set(DYN_EINVAL, NULL, 0, "JSON key inside an array");
        jputs(j, j->count[j->depth - 1]++ ? "," : "");
        if (!arr) {
            jputs(j, "\n");
            for (int i = 0; i < j->depth; i++) jputs(j, "  ");
            jstring(j, j->key);
            jputs(j, ": ");
        } else if (j->count[j->depth - 1] > 1)
            jputs(j, " ");
    } else if (j->len) return j->err = dyn_error_set(DYN_EINVAL, NULL, 0, "JSON: second top-level value");
    j->have_key = 0;
    return j->err;
}

int rw_json_key(rw_json *j, const char *key)
{
    if (j->err) return j->err;
    snprintf(j->key, sizeof j->key, "%s", key);
    j->have_key = 1;
    return 0;
}

int rw_json_num(rw_json *j, double v)
{
    if (j->err) return j->err;
    if (!isfinite(v))
        return j->err = dyn_error_set(DYN_ENUMERIC, NULL, 0, "refusing to write a non-finite value (%g) for "
                                      "JSON key '%s'", v, j->have_key ? j->key : "(array item)");
    int rc = jvalue_start(j);
    if (rc) return rc;
    char buf[40];
    snprintf(buf, sizeof buf, "%.12g", v == 0.0 ? 0.0 : v);
    jputs(j, buf);
    return j->err;
}

int rw_json_int(rw_json *j, long long v)
{
    int rc = jvalue_start(j);
    if (rc) return rc;
    char buf[32];
    snprintf(buf, sizeof buf, "%lld", v);
    jputs(j, buf);
    return j->err;
}

int rw_json_bool(rw_json *j, int v)
{
    int rc = jvalue_start(j);
    if (rc) return rc;
    jputs(j, v ? "true" : "false");
    return j->err;
}

int rw_json_str(rw_json *j, const char *s)
{
    int rc = jvalue_start(j);
    if (rc) return rc;
    jstring(j, s ? s : "");
    return j->err;
}

static int jbegin(rw_json *j, int arr)
{
    int rc = jvalue_start(j);
    if (rc) return rc;
    if (j->depth == JSON_DEPTH) return j->err = dyn_error_set(DYN_EINVAL, NULL, 0, "JSON nested too deeply");
    jputs(j, arr ? "[" : "{");
    j->is_array[j->depth] = arr;
    j->count[j->depth] = 0;
    j->depth++;
    return j->err;
}

static int jend(rw_json *j, int arr)
{
    if (j->err) return j->err;
    if (j->depth == 0 || j->is_array[j->depth - 1] != arr)
        return j->err = dyn_error_set(DYN_EINVAL, NULL, 0, "JSON: unbalanced end");
    j->depth--;
    if (!arr && j->count[j->depth]) {
        jputs(j, "\n");
        for (int i = 0; i < j->depth; i++) jputs(j, "  ");
    }
    jputs(j, arr ? "]" : "}");
    if (j->depth == 0) jputs(j, "\n");
    return j->err;
}

int rw_json_begin_object(rw_json *j) { return jbegin(j, 0); }
int rw_json_end_object(rw_json *j) { return jend(j, 0); }
int rw_json_begin_array(rw_json *j) { return jbegin(j, 1); }
int rw_json_end_array(rw_json *j) { return jend(j, 1); }

const char *rw_json_text(const rw_json *j, size_t *len)
{
    if (len) *len = j->len;
    return j->buf ? j->buf : "";
}

int rw_json_error(const rw_json *j) { return j->err; }

int rw_json_write_file(const rw_json *j, const char *path, int add_newline)
{
    if (j->err) {
        char msg[1024];
        snprintf(msg, sizeof msg, "%s", dyn_error_message());
        return dyn_error_set(j->err, path, 0, "%s: not written", msg);
    }
    if (!add_newline) return rw_atomic_write(path, j->buf ? j->buf : "", j->len);
    char *t = malloc(j->len + 1);
    if (!t) return dyn_error_set(DYN_ENOMEM, NULL, 0, "out of memory");
    if (j->len) memcpy(t, j->buf, j->len);
    t[j->len] = '\n';
    int rc = rw_atomic_write(path, t, j->len + 1);
    free(t);
    return rc;
}

/* ---- run directory ------------------------------------------------------------------------- */

struct rw_outdir {
    char dir[4096], tmp[4200], path[4400];
};

static int remove_flat_dir(const char *dir)
{
    DIR *d = opendir(dir);
    if (!d) return -1;
    struct dirent *e;
    char p[4400];
    while ((e = readdir(d))) {
        if (!strcmp(e->d_name, ".") || !strcmp(e->d_name, "..")) continue;
        snprintf(p, sizeof p, "%s/%s", dir, e->d_name);
        unlink(p);
    }
    closedir(d);
    return rmdir(dir);
}

/* 0: dir absent; 1: empty or holds only replaceable files; DYN_EINPUT otherwise */
static int check_existing(const char *dir, const char *const *replaceable)
{
    struct stat st;
    if (stat(dir, &st)) return 0;
    if (!S_ISDIR(st.st_mode)) return dyn_error_set(DYN_EINPUT, dir, 0, "exists and is not a directory");
    DIR *d = opendir(dir);
    if (!d) return io_error(dir, "cannot read the directory");
    struct dirent *e;
    int rc = 1;
    while ((e = readdir(d)) && rc == 1) {
        if (!strcmp(e->d_name, ".") || !strcmp(e->d_name, "..")) continue;
        int ok = 0;
        for (const char *const *r = replaceable; r && *r && !ok; r++) ok = !strcmp(*r, e->d_name);
        if (!ok)
            rc = dyn_error_set(DYN_EINPUT, dir, 0, "output directory exists and holds '%s', which this command "
                               "did not write; choose another --out", e->d_name);
    }
    closedir(d);
    return rc;
}

int rw_outdir_begin(rw_outdir **out, const char *dir, const char *const *replaceable)
{
    *out = NULL;
    size_t n = strlen(dir);
    while (n > 1 && dir[n - 1] == '/') n--;
    if (n == 0 || n >= 4000) return dyn_error_set(DYN_EINVAL, NULL, 0, "bad output directory name");
    int rc = check_existing(dir, replaceable);
    if (rc < 0) return rc;
    rw_outdir *od = calloc(1, sizeof *od);
    if (!od) return dyn_error_set(DYN_ENOMEM, NULL, 0, "out of memory");
    memcpy(od->dir, dir, n);
    od->dir[n] = '\0';
    snprintf(od->tmp, sizeof od->tmp, "%s.tmp-XXXXXX", od->dir);
    if (!mkdtemp(od->tmp)) {
        rc = io_error(od->dir, "cannot create the output directory");
        free(od);
        return rc;
    }
    chmod(od->tmp, 0755); /* mkdtemp makes 0700 */
    *out = od;
    return 0;
}

const char *rw_outdir_path(rw_outdir *od, const char *name)
{
    snprintf(od->path, sizeof od->path, "%s/%s", od->tmp, name);
    return od->path;
}

int rw_outdir_end(rw_outdir *od, int commit)
{
    if (!od) return 0;
    int rc = 0;
    if (commit) {
        struct stat st;
        char old[4300] = "";
        if (!stat(od->dir, &st)) {
            /* move the previous output aside, put the new one in place, then delete the old one */
            snprintf(old, sizeof old, "%s.old-%ld", od->dir, (long)getpid());
            if (rename(od->dir, old)) rc = io_error(od->dir, "cannot replace the previous output");
        }
        if (!rc && rename(od->tmp, od->dir)) {
            rc = io_error(od->dir, "cannot rename the output directory into place");
            if (old[0]) rename(old, od->dir);
        }
        if (!rc && old[0]) remove_flat_dir(old);
    }
    if (rc || !commit) remove_flat_dir(od->tmp);
    free(od);
    return rc;
}
