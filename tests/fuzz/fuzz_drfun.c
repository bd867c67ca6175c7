/* libFuzzer target: the delta-r (Δr(y)) file reader dyn_drfun_read. The reader takes a path, so
 * each input is written to one private temporary file first (created once per process). An
 * accepted file must give >= 3 finite samples with y strictly increasing; a refused one must leave
 * *out NULL and give a message. A broken invariant is a crash (__builtin_trap).
 * Build and run: tools/fuzz.sh (see docs/reliability.md). */
#include "fuzz_tempfile.h"

#include "dyn/conicity.h"
#include "dyn/error.h"

#include <math.h>
#include <stddef.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    const char *path = fuzz_temp_write("drfun", data, size);
    dyn_drfun *f = (dyn_drfun *)1; /* must be overwritten */
    int rc = dyn_drfun_read(&f, path);
    if (rc == 0) {
        if (!f || f->n < 3 || !f->y || !f->dr) __builtin_trap();
        for (size_t i = 0; i < f->n; i++) {
            if (!isfinite(f->y[i]) || !isfinite(f->dr[i])) __builtin_trap();
            if (i > 0 && !(f->y[i] > f->y[i - 1])) __builtin_trap();
        }
    } else if (f != NULL || rc > 0 || dyn_error_message()[0] == '\0') {
        __builtin_trap();
    }
    dyn_drfun_free(f);
    dyn_error_clear();
    return 0;
}
