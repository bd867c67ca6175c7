/* railwear — rail maintenance limits of a campaign: the first distance at which a rail's vertical
 * wear W1 (crown) or lateral wear W3 (gauge point) reaches the mission's limits.W1_max_mm /
 * W3_max_mm (see campaign_rail_limits.c). */
#ifndef RW_CAMPAIGN_RAIL_LIMITS_H
#define RW_CAMPAIGN_RAIL_LIMITS_H

#include <stddef.h>

typedef struct {
    int found;          /* 1: a rail reached a limit within the history */
    double km;          /* distance at which it did (linear between the wear steps) */
    char parameter[4];  /* "W1" or "W3" */
    char rail[80];      /* history name of the rail, e.g. "R300_outer" */
} rw_rail_limit;

/* header: history.csv's header line; rows: its data rows (distance_km in column 2, rail columns
 * NAME_W1_mm / NAME_W3_mm). A limit <= 0 is not checked. */
int rw_campaign_rail_limit(const char *header, char *const *rows, size_t n_rows, double w1_max_mm, double w3_max_mm,
                           rw_rail_limit *out);

#endif
