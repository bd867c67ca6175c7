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
 * position [m] (the measured files' axis). The run is sampled every RW_GAP_SAMPLE_M and every channel
 * is low-pass filtered by a centred moving average over RW_GAP_FILTER_M, as a measuring system's
 * anti-alias filter would: the wheel loads of a stiff track carry oscillations of 10-50 Hz (0.3-2 m at
 * 60 km/h) whose sampled values jump with the smallest change of a parameter and would make the fit
 * chase noise. case_ds_m is the case's own output interval (synth writes rows at that spacing). */
#define RW_GAP_SAMPLE_M 0.1
#define RW_GAP_FILTER_M 3.0
typedef struct {
    size_t n, nch;
    double *s;
    double *v;
    double ws_offset_m[DYN_VEH_NWS]; /* wheelset position minus carbody position */
    double case_ds_m;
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
