/* railwear pipeline — campaign checkpoints: the complete state after a finished wear step, so that
 * `railwear campaign --resume` continues exactly where a run stopped (bit for bit: profiles are
 * stored with 17 significant digits, the history rows as the exact CSV text).
 *
 * Format (text): "railwear-checkpoint 1", then key lines (mission_crc, step, distance_km, interval),
 * profile blocks ("profile wheel WS SIDE N" / "profile rail K N" followed by N lines "y z"), history
 * rows ("row TEXT"), and a last line "crc32 XXXXXXXX" = CRC-32 of every byte before it. A checkpoint
 * whose checksum, magic or structure does not match is refused with DYN_EINPUT and a message naming
 * the file and line. Written atomically (temp file + rename). */
#ifndef RW_CHECKPOINT_H
#define RW_CHECKPOINT_H

#include "dyn/profile.h"
#include "dyn/vehicle.h"

#include <stddef.h>
#include <stdint.h>

#define RW_CKPT_MAX_RAILS 64

typedef struct {
    uint32_t mission_crc;
    int step;                 /* steps finished */
    double distance_km;
    int interval_found;
    double interval_km;
    char limiting_param[8];
    char limiting_wheel[16];
    dyn_profile *wheel[DYN_VEH_NWS][2];
    size_t n_rails;
    dyn_profile *rail[RW_CKPT_MAX_RAILS];
    size_t n_rows;
    char **rows;              /* history rows without the newline */
} rw_checkpoint;

/* Frees profiles and rows (the struct itself may be on the stack). */
void rw_checkpoint_clear(rw_checkpoint *c);
int rw_checkpoint_write(const char *path, const rw_checkpoint *c);
/* The same in two parts: the checkpoint's text with its checksum line (malloc'ed; nothing written),
 * for a caller that formats it beside other work and writes it later with rw_atomic_write. */
int rw_checkpoint_format(const char *path, const rw_checkpoint *c, char **text, size_t *len);
/* Reads and verifies; *c is cleared first. */
int rw_checkpoint_read(const char *path, rw_checkpoint *c);
/* Appends a history row (copied). */
int rw_checkpoint_add_row(rw_checkpoint *c, const char *row);

#endif
