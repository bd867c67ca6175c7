/* railwear pipeline — measurable channels of a dynamics run (gap_channels.h). */
#include "gap_channels.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

static const struct {
    const char *suffix;
    int per_wheel;
    double floor;
} kinds[RW_CH_NTYPES] = {
    [RW_CH_Y] = {"Y_N", 1, 500.0},
    [RW_CH_Q] = {"Q_N", 1, 500.0},
    [RW_CH_SUMY] = {"sumY_N", 0, 500.0},
    [RW_CH_WS_Y] = {"y_mm", 0, 0.2},
    [RW_CH_AOA] = {"aoa_mrad", 0, 0.2},
    [RW_CH_GAUGE] = {"gauge_dyn_mm", 0, 0.2},
    [RW_CH_ROLL] = {"rail_roll_mrad", 1, 0.2},
    [RW_CH_RAIL_DY] = {"rail_dy_mm", 1, 0.2},
    [RW_CH_SH] = {"Sh_mm", 1, 0.1},
    [RW_CH_SD] = {"Sd_mm", 1, 0.1},
    [RW_CH_QR] = {"qR_mm", 1, 0.1},
};

const char *rw_channel_type_name(rw_channel_type t) { return t < RW_CH_NTYPES ? kinds[t].suffix : "?"; }
double rw_channel_scale_floor(rw_channel_type t) { return t < RW_CH_NTYPES ? kinds[t].floor : 1.0; }

int rw_channel_is_wear(rw_channel_type t) { return t >= RW_CH_NTRACK && t < RW_CH_NTYPES; }

const char *rw_channel_profile_zone(rw_channel_type t)
{
    return t == RW_CH_SH ? "tread" : t == RW_CH_SD ? "flange root" : t == RW_CH_QR ? "flange flank" : NULL;
}

/* history.csv style: wsN_left_Sh_mm, N = 1..4 */
static int parse_wear(const char *name, rw_channel *out)
{
    if (strncmp(name, "ws", 2) || name[2] < '1' || name[2] >= '1' + DYN_VEH_NWS || name[3] != '_') return -1;
    const char *p = name + 4;
    int side = !strncmp(p, "left_", 5) ? 0 : !strncmp(p, "right_", 6) ? 1 : -1;
    if (side < 0) return -1;
    p += side ? 6 : 5;
    for (int t = RW_CH_NTRACK; t < RW_CH_NTYPES; t++)
        if (!strcmp(p, kinds[t].suffix)) {
            out->type = (rw_channel_type)t, out->ws = name[2] - '1', out->side = side;
            return 0;
        }
    return -1;
}

int rw_channel_parse(const char *name, rw_channel *out)
{
    if (parse_wear(name, out) == 0) return 0;
    if (strncmp(name, "ws", 2) || name[2] < '0' || name[2] >= '0' + DYN_VEH_NWS) return -1;
    int ws = name[2] - '0', side = -1;
    const char *p = name + 3;
    if (*p == 'L' || *p == 'R') side = *p++ == 'R';
    if (*p++ != '_') return -1;
    for (int t = 0; t < RW_CH_NTRACK; t++)
        if (!strcmp(p, kinds[t].suffix) && kinds[t].per_wheel == (side >= 0)) {
            out->type = (rw_channel_type)t, out->ws = ws, out->side = side;
            return 0;
        }
    return -1;
}

void rw_channel_name(const rw_channel *c, char *buf, size_t n)
{
    if (rw_channel_is_wear(c->type))
        snprintf(buf, n, "ws%d_%s_%s", c->ws + 1, c->side ? "right" : "left", kinds[c->type].suffix);
    else if (c->side >= 0) snprintf(buf, n, "ws%d%c_%s", c->ws, c->side ? 'R' : 'L', kinds[c->type].suffix);
    else snprintf(buf, n, "ws%d_%s", c->ws, kinds[c->type].suffix);
}

double rw_channel_value(const rw_channel *c, const dyn_sim_sample *smp, const dyn_track_model *tm, int flex)
{
    const dyn_wheelset_sample *w = &smp->ws[c->ws];
    int s = c->side < 0 ? 0 : c->side;
    switch (c->type) {
    case RW_CH_Y: return w->w[s].Y_N;
    case RW_CH_Q: return w->w[s].Q_N;
    case RW_CH_SUMY: return w->sumY_N;
    case RW_CH_WS_Y: return w->y_mm;
    case RW_CH_AOA: return w->yaw_rad * 1e3;
    case RW_CH_GAUGE:
        if (flex) return w->gauge_dyn_mm;
        {
            dyn_track_point tp;
            if (dyn_track_model_at(tm, smp->ws_s_m[c->ws], &tp)) return NAN;
            return tp.gauge_mm; /* as the flexible model: nominal + widening */
        }
    case RW_CH_ROLL: return flex ? w->rail_roll_rad[s] * 1e3 : 0.0;
    case RW_CH_RAIL_DY: return flex ? w->rail_head_dy_mm[s] : 0.0;
    default: return NAN;
    }
}

size_t rw_channel_all(rw_channel *out, size_t max)
{
    size_t n = 0;
    for (int k = 0; k < DYN_VEH_NWS; k++)
        for (int t = 0; t < RW_CH_NTRACK; t++)
            for (int s = kinds[t].per_wheel ? 0 : -1; s < (kinds[t].per_wheel ? 2 : 0); s++)
                if (n < max) out[n].type = (rw_channel_type)t, out[n].ws = k, out[n].side = s, n++;
    return n;
}

size_t rw_channel_all_wear(rw_channel *out, size_t max)
{
    size_t n = 0;
    for (int k = 0; k < DYN_VEH_NWS; k++)
        for (int s = 0; s < 2; s++)
            for (int t = RW_CH_NTRACK; t < RW_CH_NTYPES; t++)
                if (n < max) out[n].type = (rw_channel_type)t, out[n].ws = k, out[n].side = s, n++;
    return n;
}
