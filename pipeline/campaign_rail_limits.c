/* railwear — first crossing of the rail wear limits in a campaign history (campaign_rail_limits.h).
 * W1 and W3 only grow with wear (they are depths below the new profile), so the first row at or
 * above the limit brackets the crossing with the row before it; the crossing distance is linear
 * between the two, as for the wheels' reprofiling interval (wear/interval.h). */
#include "campaign_rail_limits.h"

#include "dyn/error.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#define MAX_COLS 4096

/* Splits a CSV line into fields (copy in buf); returns the count. */
static size_t split(const char *line, char *buf, size_t bufn, char **f, size_t maxf)
{
    snprintf(buf, bufn, "%s", line);
    size_t n = 0;
    for (char *p = buf; n < maxf;) {
        f[n++] = p;
        char *c = strchr(p, ',');
        if (!c) break;
        *c = 0, p = c + 1;
    }
    return n;
}

int rw_campaign_rail_limit(const char *header, char *const *rows, size_t n_rows, double w1_max_mm, double w3_max_mm,
                           rw_rail_limit *out)
{
    memset(out, 0, sizeof *out);
    out->km = NAN;
    if (!(w1_max_mm > 0) && !(w3_max_mm > 0)) return 0;
    size_t hn = strlen(header) + 1;
    char *hb = malloc(hn), *rb = malloc(65536), *pb = malloc(65536);
    char **h = malloc(MAX_COLS * sizeof *h), **r = malloc(MAX_COLS * sizeof *r), **p = malloc(MAX_COLS * sizeof *p);
    if (!hb || !rb || !pb || !h || !r || !p) {
        free(hb), free(rb), free(pb), free(h), free(r), free(p);
        return dyn_error_set(DYN_ENOMEM, NULL, 0, "out of memory");
    }
    size_t nh = split(header, hb, hn, h, MAX_COLS);
    for (size_t i = 1; i < n_rows && !out->found; i++) {
        size_t nr = split(rows[i], rb, 65536, r, MAX_COLS), np = split(rows[i - 1], pb, 65536, p, MAX_COLS);
        if (nr != nh || np != nh) continue;
        double d0 = strtod(p[1], NULL), d1 = strtod(r[1], NULL), best = INFINITY;
        for (size_t c = 4; c < nh; c++) {
            size_t L = strlen(h[c]);
            int w1 = L > 6 && !strcmp(h[c] + L - 6, "_W1_mm"), w3 = L > 6 && !strcmp(h[c] + L - 6, "_W3_mm");
            double lim = w1 ? w1_max_mm : w3 ? w3_max_mm : 0;
            if (!(lim > 0)) continue;
            double a = strtod(p[c], NULL), b = strtod(r[c], NULL);
            if (!(b >= lim)) continue;
            double km = a >= lim ? d0 : d0 + (d1 - d0) * (lim - a) / (b - a);
            if (km < best) {
                best = km;
                out->found = 1, out->km = km;
                snprintf(out->parameter, sizeof out->parameter, "%s", w1 ? "W1" : "W3");
                snprintf(out->rail, sizeof out->rail, "%.*s", (int)(L - 6 < 79 ? L - 6 : 79), h[c]);
            }
        }
    }
    free(hb), free(rb), free(pb), free(h), free(r), free(p);
    return 0;
}
