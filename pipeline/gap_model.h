/* railwear pipeline — one dynamics run of a case with some candidate effects switched on, reduced to
 * the measurable channels (gap diagnosis and `railwear gap synth`). */
#ifndef RW_GAP_MODEL_H
#define RW_GAP_MODEL_H

#include "gap_channels.h"
#include "gap_effects.h"

#include <stddef.h>

/* One effect switched on with its parameter values. */
typedef struct {
    const rw_gap_effect *effect;
    double v[RW_GAP_MAX_PARAMS];
} rw_gap_on;

/* Channel traces along the track: value j of sample i is v[i * nch + j]; s[i] is the carbody
 * position [m] (the measured files' axis). */
typedef struct {
    size_t n, nch;
    double *s;
    double *v;
    double ws_offset_m[DYN_VEH_NWS]; /* wheelset position minus carbody position */
} rw_gap_trace;

/* Loads case_path, applies the effects, runs the dynamics and samples the channels at every output.
 * cache (may be NULL) shares contact tables between the runs of one diagnosis. Errors: DYN_EINPUT (case, effect not applicable), DYN_ENUMERIC (solver; message names time and
 * position). */
int rw_gap_simulate(const char *case_path, const rw_gap_on *on, size_t n_on, const rw_channel *ch, size_t nch,
                    dyn_table_cache *cache, rw_gap_trace *out);
void rw_gap_trace_free(rw_gap_trace *t);
/* Channel j linearly interpolated at carbody position s; NaN outside the run. *hint speeds up
 * monotone queries (start with 0). */
double rw_gap_trace_at(const rw_gap_trace *t, size_t j, double s, size_t *hint);

#endif
