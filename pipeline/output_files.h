/* railwear pipeline — output files written atomically (DESIGN.md "Files").
 *  - rw_atomic_*: write to "<path>.tmp-XXXXXX" in the same directory, fsync, rename over path; on any
 *    failure the temporary file is removed and path is untouched.
 *  - rw_csvgz: gzip-compressed CSV (zlib), same atomic scheme; first line is the header.
 *  - rw_json: a small JSON object builder into memory; written with rw_atomic_write.
 *  - rw_outdir: a run directory built as "<DIR>.tmp-XXXXXX" and renamed to DIR at the end, so that a
 *    failed run leaves no partial DIR behind.
 * NaN and infinite numbers are never written: the writers refuse them with DYN_ENUMERIC and a message
 * naming the column or key. Return codes: 0 ok, negative DYN_E* (message in dyn_error_message()). */
#ifndef RW_OUTPUT_FILES_H
#define RW_OUTPUT_FILES_H

#include <stddef.h>

/* Writes len bytes to path atomically. */
int rw_atomic_write(const char *path, const void *data, size_t len);

/* 1-based index of the first field of a CSV text row that is a non-finite number ("nan", "-inf",
 * "infinity", ...: what printf makes of NaN/Inf), 0 if there is none. For writers of rows that were
 * formatted elsewhere (history.csv, checkpoint rows). */
size_t rw_csv_nonfinite_field(const char *row);

/* Writes header and rows (each without its newline) as a plain CSV file, atomically. A field that is
 * a non-finite number is refused with DYN_ENUMERIC naming the file, column and row; nothing written. */
int rw_csv_write_rows(const char *path, const char *header, const char *const *rows, size_t n);

typedef struct rw_csvgz rw_csvgz;
/* Opens path (temporary until close with commit) and writes the header of ncol columns. */
int rw_csvgz_open(rw_csvgz **out, const char *path, const char *const *columns, size_t ncol);
/* Adds one field to the current row; the row ends with rw_csvgz_end_row (field count checked). */
int rw_csvgz_num(rw_csvgz *w, double v);
int rw_csvgz_int(rw_csvgz *w, long v);
int rw_csvgz_str(rw_csvgz *w, const char *s); /* no commas, quotes or newlines */
int rw_csvgz_end_row(rw_csvgz *w);
/* commit = 1: finish and rename into place; 0: discard. Frees w (NULL ok). */
int rw_csvgz_close(rw_csvgz *w, int commit);
size_t rw_csvgz_rows(const rw_csvgz *w);

/* JSON object builder: keys in insertion order, nested objects and arrays. */
typedef struct rw_json rw_json;
int rw_json_create(rw_json **out);
void rw_json_free(rw_json *j);
int rw_json_key(rw_json *j, const char *key); /* inside an object: next value's key */
int rw_json_num(rw_json *j, double v);        /* non-finite: DYN_ENUMERIC naming the key */
int rw_json_int(rw_json *j, long long v);
int rw_json_bool(rw_json *j, int v);
int rw_json_str(rw_json *j, const char *s);
int rw_json_begin_object(rw_json *j);
int rw_json_end_object(rw_json *j);
int rw_json_begin_array(rw_json *j);
int rw_json_end_array(rw_json *j);
/* Text so far (complete after the outermost end_object); valid until the next call. */
const char *rw_json_text(const rw_json *j, size_t *len);
/* First error met while building (0 if none): builders keep going so callers check once. */
int rw_json_error(const rw_json *j);
/* Writes the finished text (plus a newline if add_newline) to path atomically; a building error
 * (e.g. a refused NaN) is returned with the file named in its message and nothing written. */
int rw_json_write_file(const rw_json *j, const char *path, int add_newline);

/* Run directory. */
typedef struct rw_outdir rw_outdir;
/* Creates "<dir>.tmp-XXXXXX" beside dir. If dir exists it must be empty or a previous output holding
 * only files named in `replaceable` (NULL-terminated), otherwise DYN_EINPUT. */
int rw_outdir_begin(rw_outdir **out, const char *dir, const char *const *replaceable);
/* Path of a file inside the temporary directory (buffer owned by od, valid until the next call). */
const char *rw_outdir_path(rw_outdir *od, const char *name);
/* commit = 1: rename the temporary directory to dir (replacing a previous output); 0: remove it.
 * Frees od (NULL ok). */
int rw_outdir_end(rw_outdir *od, int commit);

#endif
