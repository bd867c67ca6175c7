/* libFuzzer target: the measured-data reader rw_measured_read (pipeline/measured.c, the input of
 * `railwear gap`). The reader takes a path, so each input is written to one private temporary file.
 * Invariants: refused -> negative code, *out NULL, a message; accepted -> axis s_m or distance_km,
 * >= 2 rows, >= 1 channel, axis finite and strictly increasing, values finite or missing (NaN),
 * channel names non-empty and distinct; written back with rw_measured_write and read again it gives
 * the same table bit for bit (%.17g). A broken invariant is a crash (__builtin_trap).
 * Build and run: tools/fuzz.sh (see docs/reliability.md). */
#include "fuzz_tempfile.h"
#include "measured.h"

#include "dyn/error.h"

#include <math.h>
#include <stddef.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

static int same_value(double a, double b) { return (isnan(a) && isnan(b)) || a == b; }

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    const char *in = fuzz_temp_write("measured", data, size);
    rw_measured *m = (rw_measured *)1; /* must be overwritten */
    int rc = rw_measured_read(&m, in);
    if (rc) {
        if (rc >= 0 || m != NULL || !dyn_error_message()[0]) __builtin_trap();
        return 0;
    }
    if (!m || m->n_rows < 2 || m->n_cols < 1) __builtin_trap();
    if (strcmp(m->axis, "s_m") && strcmp(m->axis, "distance_km")) __builtin_trap();
    for (size_t i = 0; i < m->n_rows; i++) {
        if (!isfinite(m->x[i]) || (i && !(m->x[i] > m->x[i - 1]))) __builtin_trap();
        for (size_t j = 0; j < m->n_cols; j++)
            if (isinf(m->v[i * m->n_cols + j])) __builtin_trap();
    }
    for (size_t j = 0; j < m->n_cols; j++) {
        if (!m->col[j][0]) __builtin_trap();
        for (size_t k = 0; k < j; k++)
            if (!strcmp(m->col[j], m->col[k])) __builtin_trap();
    }
    if (rw_measured_write(m, fuzz_temp_out)) __builtin_trap();
    rw_measured *b = NULL;
    if (rw_measured_read(&b, fuzz_temp_out) || b->n_rows != m->n_rows || b->n_cols != m->n_cols || b->n_meta != m->n_meta)
        __builtin_trap();
    for (size_t i = 0; i < m->n_rows; i++) {
        if (b->x[i] != m->x[i]) __builtin_trap();
        for (size_t j = 0; j < m->n_cols; j++)
            if (!same_value(b->v[i * m->n_cols + j], m->v[i * m->n_cols + j])) __builtin_trap();
    }
    for (size_t j = 0; j < m->n_cols; j++)
        if (strcmp(b->col[j], m->col[j])) __builtin_trap();
    for (size_t k = 0; k < m->n_meta; k++)
        if (strcmp(b->meta[k].key, m->meta[k].key) || strcmp(b->meta[k].value, m->meta[k].value)) __builtin_trap();
    rw_measured_free(b);
    rw_measured_free(m);
    return 0;
}
