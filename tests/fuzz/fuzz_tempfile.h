/* Private temporary files for the fuzz targets whose readers take a path. fuzz_temp_write(tag, ...)
 * creates "$TMPDIR/fuzz_<tag>_XXXXXX" on its first call (fuzz_temp_in; fuzz_temp_out is the same
 * name + ".out" for files a target writes back; both removed at exit), then puts one input into it
 * and returns its path. Header-only: each target is one translation unit. */
#ifndef RW_FUZZ_TEMPFILE_H
#define RW_FUZZ_TEMPFILE_H

#include <stddef.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <unistd.h>

static char fuzz_temp_in[4096], fuzz_temp_out[4200];
static int fuzz_temp_fd = -1;

static void fuzz_temp_remove(void)
{
    if (fuzz_temp_in[0]) unlink(fuzz_temp_in);
    if (fuzz_temp_out[0]) unlink(fuzz_temp_out);
}

static const char *fuzz_temp_write(const char *tag, const uint8_t *data, size_t size)
{
    if (fuzz_temp_fd < 0) {
        const char *dir = getenv("TMPDIR");
        if (!dir || !*dir) dir = "/tmp";
        snprintf(fuzz_temp_in, sizeof fuzz_temp_in, "%s/fuzz_%s_XXXXXX", dir, tag);
        fuzz_temp_fd = mkstemp(fuzz_temp_in);
        if (fuzz_temp_fd < 0) {
            perror("fuzz: mkstemp");
            abort();
        }
        snprintf(fuzz_temp_out, sizeof fuzz_temp_out, "%s.out", fuzz_temp_in);
        atexit(fuzz_temp_remove);
    }
    if (ftruncate(fuzz_temp_fd, 0) != 0) abort();
    size_t done = 0;
    while (done < size) {
        ssize_t w = pwrite(fuzz_temp_fd, data + done, size - done, (off_t)done);
        if (w <= 0) abort();
        done += (size_t)w;
    }
    return fuzz_temp_in;
}

#endif
