/* libFuzzer target: the campaign checkpoint reader rw_checkpoint_read (pipeline/checkpoint.c). The
 * reader takes a path, so each input is written to one private temporary file. Almost every mutated
 * input fails the CRC-32 of the last line, so each input is read twice: as it is, and with its last
 * line replaced by the right "crc32 XXXXXXXX" line, which takes the parser past the checksum.
 * Invariants: refused -> negative code, message, the struct cleared (no profile, no row); accepted ->
 * every wheel profile present, finite points, n_rails within bounds, rows present, distance and
 * interval finite, step >= 0; an accepted checkpoint written back with rw_checkpoint_write and read
 * again gives the same state (profiles bit for bit, rows byte for byte). A broken invariant is a crash
 * (__builtin_trap). Build and run: tools/fuzz.sh (see docs/reliability.md). */
#include "checkpoint.h"
#include "fuzz_tempfile.h"

#include "dyn/error.h"

#include <math.h>
#include <stddef.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>
#include <zlib.h>

static int cleared(const rw_checkpoint *c)
{
    for (int k = 0; k < DYN_VEH_NWS; k++)
        for (int s = 0; s < 2; s++)
            if (c->wheel[k][s]) return 0;
    return c->n_rails == 0 && c->n_rows == 0 && c->rows == NULL;
}

static void check_profile(const dyn_profile *p)
{
    if (!p || dyn_profile_size(p) < 2) __builtin_trap();
    const double *y = dyn_profile_y(p), *z = dyn_profile_z(p);
    for (size_t i = 0; i < dyn_profile_size(p); i++)
        if (!isfinite(y[i]) || !isfinite(z[i])) __builtin_trap();
}

static void same_profile(const dyn_profile *a, const dyn_profile *b)
{
    size_t n = dyn_profile_size(a);
    if (n != dyn_profile_size(b)) __builtin_trap();
    if (memcmp(dyn_profile_y(a), dyn_profile_y(b), n * sizeof(double)) ||
        memcmp(dyn_profile_z(a), dyn_profile_z(b), n * sizeof(double)))
        __builtin_trap();
}

static void check_accepted(const rw_checkpoint *c)
{
    for (int k = 0; k < DYN_VEH_NWS; k++)
        for (int s = 0; s < 2; s++) check_profile(c->wheel[k][s]);
    if (c->n_rails > RW_CKPT_MAX_RAILS) __builtin_trap();
    for (size_t i = 0; i < c->n_rails; i++) check_profile(c->rail[i]);
    for (size_t i = 0; i < c->n_rows; i++)
        if (!c->rows || !c->rows[i]) __builtin_trap();
    if (!isfinite(c->distance_km) || c->distance_km < 0 || !isfinite(c->interval_km) || c->step < 0)
        __builtin_trap();
}

/* write back, read again, compare */
static void round_trip(const rw_checkpoint *c)
{
    if (rw_checkpoint_write(fuzz_temp_out, c) != 0) __builtin_trap();
    rw_checkpoint d;
    if (rw_checkpoint_read(fuzz_temp_out, &d) != 0) __builtin_trap();
    if (d.mission_crc != c->mission_crc || d.step != c->step || d.distance_km != c->distance_km ||
        d.interval_found != c->interval_found || d.interval_km != c->interval_km || d.n_rails != c->n_rails ||
        d.n_rows != c->n_rows || strcmp(d.limiting_param, c->limiting_param) ||
        strcmp(d.limiting_wheel, c->limiting_wheel))
        __builtin_trap();
    for (int k = 0; k < DYN_VEH_NWS; k++)
        for (int s = 0; s < 2; s++) same_profile(c->wheel[k][s], d.wheel[k][s]);
    for (size_t i = 0; i < c->n_rails; i++) same_profile(c->rail[i], d.rail[i]);
    for (size_t i = 0; i < c->n_rows; i++)
        if (strcmp(c->rows[i], d.rows[i])) __builtin_trap();
    rw_checkpoint_clear(&d);
}

static void one(const uint8_t *data, size_t size)
{
    const char *in = fuzz_temp_write("checkpoint", data, size);
    rw_checkpoint c;
    memset(&c, 0x5a, sizeof c); /* the reader must initialise everything itself */
    int rc = rw_checkpoint_read(in, &c);
    if (rc == 0) {
        check_accepted(&c);
        round_trip(&c);
        rw_checkpoint_clear(&c);
    } else if (rc > 0 || dyn_error_message()[0] == '\0' || !cleared(&c)) {
        __builtin_trap();
    }
    dyn_error_clear();
}

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    one(data, size);
    /* the same body with a matching checksum line */
    size_t body = size;
    if (body > 0 && data[body - 1] == '\n') body--;
    while (body > 0 && data[body - 1] != '\n') body--;
    if (body == 0) body = size; /* one line: checksum over all of it, on a new line */
    uint8_t *fixed = malloc(body + 32);
    if (!fixed) return 0;
    memcpy(fixed, data, body);
    size_t n = body;
    if (n > 0 && fixed[n - 1] != '\n') fixed[n++] = '\n';
    unsigned long crc = crc32(crc32(0L, Z_NULL, 0), fixed, (uInt)n);
    n += (size_t)snprintf((char *)fixed + n, 32, "crc32 %08lx\n", crc);
    one(fixed, n);
    free(fixed);
    return 0;
}
