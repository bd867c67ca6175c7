/* railwear pipeline — measured-data files for the sim-to-real gap diagnosis (docs/gap.md "Measured
 * data format").
 *
 * A measured file is CSV with a metadata header:
 *   # railwear-measured 1                 first line, format and version
 *   # case: ../cases/loco-r183.yaml       metadata "# key: value" lines (case, source, date, ...;
 *   # source: measuring wheelset, run 3    informational: railwear gap takes the case from --case)
 *   s_m,ws0L_Y_N,ws0R_Y_N,...             header: the axis column, then one column per channel
 *   101.0,12345.6,-2345.1,...             one row per axis value; an empty field is a missing value
 * The axis is s_m (track position of the vehicle reference point, the carbody centre, m) for
 * channels along the track, or distance_km for wear outcomes; it increases strictly. Channel names
 * are those of rw_channel_parse (gap_channels.h) for s_m files and of the wear columns for
 * distance_km files. Values must be finite numbers; "NaN", "inf" and text are errors, not gaps.
 * Lines are at most 64 kB, at most 512 channels. Errors name the file and line (DYN_EINPUT). */
#ifndef RW_MEASURED_H
#define RW_MEASURED_H

#include <stddef.h>

#define RW_MEASURED_MAX_COLS 512
#define RW_MEASURED_MAX_META 32

typedef struct {
    char key[64], value[448];
} rw_measured_meta;

typedef struct {
    char axis[32];               /* "s_m" or "distance_km" */
    size_t n_rows, n_cols;       /* n_cols channels (the axis not counted) */
    char **col;                  /* channel names */
    double *x;                   /* axis values, n_rows */
    double *v;                   /* n_rows x n_cols, row-major; NaN = missing */
    size_t n_meta;
    rw_measured_meta meta[RW_MEASURED_MAX_META];
} rw_measured;

/* Reads path (plain or gzip). *out is NULL on failure (DYN_EINPUT naming file:line:column). */
int rw_measured_read(rw_measured **out, const char *path);
/* Builds an empty table with the given axis and channels (values all missing). */
int rw_measured_create(rw_measured **out, const char *axis, const char *const *cols, size_t n_cols, size_t n_rows);
/* Adds a metadata line (key without ':' or newline, value without newline). */
int rw_measured_add_meta(rw_measured *m, const char *key, const char *value);
const char *rw_measured_meta_get(const rw_measured *m, const char *key); /* NULL if absent */
/* Writes atomically (missing values as empty fields; refuses NaN-free non-finite values). */
int rw_measured_write(const rw_measured *m, const char *path);
void rw_measured_free(rw_measured *m);
/* Column index of a channel, -1 if absent. */
int rw_measured_find(const rw_measured *m, const char *name);

#endif
