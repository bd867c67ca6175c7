/* railwear pipeline — measurable channels of a dynamics run for the gap diagnosis (docs/gap.md).
 *
 * Names follow the `railwear sim` time series (k = wheelset 0..3, 0 leads; L/R = left/right wheel):
 *   wskL_Y_N, wskL_Q_N       lateral / vertical wheel-rail force on that rail [N] (measuring wheelset)
 *   wsk_sumY_N               sum of the lateral forces of the wheelset on the track [N]
 *   wsk_y_mm, wsk_aoa_mrad   wheelset lateral displacement [mm] and angle of attack [mrad]
 *   wsk_gauge_dyn_mm         loaded (dynamic) gauge under the wheelset [mm]; on rigid track the
 *                            nominal gauge + widening at that point
 *   wskL_rail_roll_mrad      rail roll under that wheel [mrad] (0 on rigid track)
 *   wskL_rail_dy_mm          rail head lateral displacement toward the field side [mm] (0 rigid)
 * Every channel belongs to one wheelset; its track position is that wheelset's.
 *
 * Wear outcomes against distance run (workshop measurements; names as the columns of a campaign's
 * history.csv, wheelsets numbered 1..4 there, 0..3 in rw_channel.ws):
 *   wsN_left_Sh_mm, wsN_right_Sd_mm, wsN_left_qR_mm   flange height, thickness, slope [mm] */
#ifndef RW_GAP_CHANNELS_H
#define RW_GAP_CHANNELS_H

#include "dyn/sim.h"
#include "dyn/track.h"

#include <stddef.h>

typedef enum {
    RW_CH_Y = 0,
    RW_CH_Q,
    RW_CH_SUMY,
    RW_CH_WS_Y,
    RW_CH_AOA,
    RW_CH_GAUGE,
    RW_CH_ROLL,
    RW_CH_RAIL_DY,
    RW_CH_NTRACK, /* the types above are channels along the track, those below wear outcomes */
    RW_CH_SH = RW_CH_NTRACK,
    RW_CH_SD,
    RW_CH_QR,
    RW_CH_NTYPES
} rw_channel_type;

typedef struct {
    rw_channel_type type;
    int ws;   /* 0..DYN_VEH_NWS-1 */
    int side; /* 0 left, 1 right; -1 for wheelset channels */
} rw_channel;

/* 0 and *out filled for a known name, -1 otherwise. */
int rw_channel_parse(const char *name, rw_channel *out);
void rw_channel_name(const rw_channel *c, char *buf, size_t n);
/* Type name without wheelset and side ("Y_N", "gauge_dyn_mm", ...). */
const char *rw_channel_type_name(rw_channel_type t);
/* Smallest meaningful scale of a channel type (its unit), so that a channel that hardly varies does
 * not dominate the normalised residual: 500 N, 0.2 mm, 0.2 mrad; 0.1 mm for the wear outcomes (the
 * resolution of a workshop flange gauge [U]). */
double rw_channel_scale_floor(rw_channel_type t);
int rw_channel_is_wear(rw_channel_type t);
/* Profile zone a wear outcome reflects: Sh the tread (tread wear lowers the tread datum below the
 * flange tip), Sd the flange root (measured 10 mm above the tread datum), qR the flange flank (between
 * the Sd point and 2 mm below the tip); NULL for the other types. */
const char *rw_channel_profile_zone(rw_channel_type t);
/* Value of the channel in one output sample; tm gives the nominal gauge on rigid track. */
double rw_channel_value(const rw_channel *c, const dyn_sim_sample *smp, const dyn_track_model *tm, int flex);
/* All channels along the track the simulation provides (8 per wheelset and side kind). */
size_t rw_channel_all(rw_channel *out, size_t max);
/* All wear outcomes a campaign provides (Sh, Sd, qR of the 8 wheels). */
size_t rw_channel_all_wear(rw_channel *out, size_t max);

#endif
