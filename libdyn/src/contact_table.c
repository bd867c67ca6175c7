/* Contact tables with jump-aware interpolation (see dyn/contact_table.h). */
#include "dyn/contact_table.h"

#include "dyn/error.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

#define CORRESPOND_MM 1.0 /* points of two rows correspond if their wheel positions are this close */

struct dyn_contact_table {
    dyn_table_mode mode;
    size_t n, cap;
    dyn_contact_row *rows;
    size_t njumps;
    double *jumps;
};

static int touching(const dyn_contact_side *s, int *idx, int max)
{
    int m = 0;
    for (int k = 0; k < s->n && m < max; k++)
        if (s->pt[k].gap_mm < DYN_CONTACT_TOUCH_MM) idx[m++] = k;
    return m;
}

/* Do the touching points of two rows correspond (same count, close wheel positions)? */
static int rows_correspond(const dyn_contact_row *a, const dyn_contact_row *b)
{
    for (int side = 0; side < 2; side++) {
        int ia[DYN_CONTACT_MAX_POINTS], ib[DYN_CONTACT_MAX_POINTS];
        int na = touching(&a->side[side], ia, DYN_CONTACT_MAX_POINTS);
        int nb = touching(&b->side[side], ib, DYN_CONTACT_MAX_POINTS);
        if (na != nb) return 0;
        for (int k = 0; k < na; k++)
            if (fabs(a->side[side].pt[ia[k]].y_wheel - b->side[side].pt[ib[k]].y_wheel) > CORRESPOND_MM) return 0;
    }
    return 1;
}

static int compute_row(const dyn_contact_table *t, const dyn_contact_geom *g, double y, double yaw, double gap_max,
                       dyn_contact_row *r)
{
    memset(r, 0, sizeof *r);
    r->y_mm = y;
    int rc = t->mode == DYN_TABLE_LEVEL ? dyn_contact_level(g, y, yaw, gap_max, &r->pose, r->side)
                                        : dyn_contact_rigid(g, y, yaw, gap_max, &r->pose, r->side);
    if (rc) return rc;
    r->dr_mm = r->side[1].pt[r->side[1].primary].rolling_radius_mm -
               r->side[0].pt[r->side[0].primary].rolling_radius_mm;
    return 0;
}

static int push_row(dyn_contact_table *t, const dyn_contact_row *r)
{
    if (t->n == t->cap) {
        size_t cap = t->cap ? 2 * t->cap : 256;
        dyn_contact_row *nr = realloc(t->rows, cap * sizeof *nr);
        if (!nr) return dyn_error_set(DYN_ENOMEM, NULL, 0, "out of memory");
        t->rows = nr, t->cap = cap;
    }
    t->rows[t->n++] = *r;
    return 0;
}

static int push_jump(dyn_contact_table *t, double y)
{
    double *nj = realloc(t->jumps, (t->njumps + 1) * sizeof *nj);
    if (!nj) return dyn_error_set(DYN_ENOMEM, NULL, 0, "out of memory");
    t->jumps = nj;
    t->jumps[t->njumps++] = y;
    return 0;
}

/* Pushes the rows strictly between lo and hi whose points do not correspond. Halves the interval
 * until the halves correspond (a fast but continuous change: the midpoints are enough) or the
 * interval is below the jump tolerance (a true jump: recorded). */
static int refine(dyn_contact_table *t, const dyn_contact_geom *g, const dyn_contact_row *lo,
                  const dyn_contact_row *hi, double yaw, double gap_max, int depth)
{
    if (hi->y_mm - lo->y_mm <= DYN_CONTACT_JUMP_TOL_MM || depth > 40)
        return push_jump(t, 0.5 * (lo->y_mm + hi->y_mm));
    dyn_contact_row mid;
    int rc = compute_row(t, g, 0.5 * (lo->y_mm + hi->y_mm), yaw, gap_max, &mid);
    if (rc) return rc;
    int ca = rows_correspond(lo, &mid), cb = rows_correspond(&mid, hi);
    if (!ca && (rc = refine(t, g, lo, &mid, yaw, gap_max, depth + 1))) return rc;
    if ((rc = push_row(t, &mid))) return rc;
    if (!cb && (rc = refine(t, g, &mid, hi, yaw, gap_max, depth + 1))) return rc;
    return 0;
}

int dyn_contact_table_build(dyn_contact_table **out, const dyn_contact_geom *g, double y_min, double y_max,
                            double step, double yaw, double gap_max, dyn_table_mode mode)
{
    if (!out || !g || !(step > 0) || !(y_max >= y_min))
        return dyn_error_set(DYN_EINVAL, NULL, 0, "contact table: bad range %g:%g:%g", y_min, y_max, step);
    return dyn_contact_table_build_part(out, g, y_min, y_max, step, y_min, y_max, yaw, gap_max, mode);
}

int dyn_contact_table_build_part(dyn_contact_table **out, const dyn_contact_geom *g, double y_min, double y_max,
                                 double step, double y_lo, double y_hi, double yaw, double gap_max, dyn_table_mode mode)
{
    if (!out || !g || !(step > 0) || !(y_max >= y_min) || !(y_hi >= y_lo))
        return dyn_error_set(DYN_EINVAL, NULL, 0, "contact table: bad range %g:%g:%g (part %g:%g)", y_min, y_max, step,
                             y_lo, y_hi);
    /* the grid rows y_min + i step, i = 0..n-1, from the last at or below y_lo to the first at or
     * above y_hi (within the grid) */
    size_t n = (size_t)floor((y_max - y_min) / step + 1e-9) + 1;
    double top = (double)(n - 1);
    double lo = fmax(0.0, fmin(top, floor((y_lo - y_min) / step)));
    double hi = fmax(lo, fmin(top, ceil((y_hi - y_min) / step)));
    size_t i_lo = (size_t)lo, i_hi = (size_t)hi;
    *out = NULL;
    dyn_contact_table *t = calloc(1, sizeof *t);
    if (!t) return dyn_error_set(DYN_ENOMEM, NULL, 0, "out of memory");
    t->mode = mode;
    dyn_contact_row prev, cur;
    int rc = 0;
    for (size_t i = i_lo; i <= i_hi && rc == 0; i++) {
        double y = y_min + (double)i * step;
        if ((rc = compute_row(t, g, y, yaw, gap_max, &cur))) break;
        if (i > i_lo && !rows_correspond(&prev, &cur)) rc = refine(t, g, &prev, &cur, yaw, gap_max, 0);
        if (rc == 0) rc = push_row(t, &cur);
        prev = cur;
    }
    if (rc) {
        dyn_contact_table_free(t);
        return rc;
    }
    *out = t;
    return 0;
}

void dyn_contact_table_free(dyn_contact_table *t)
{
    if (!t) return;
    free(t->rows);
    free(t->jumps);
    free(t);
}

size_t dyn_contact_table_size(const dyn_contact_table *t) { return t->n; }
const dyn_contact_row *dyn_contact_table_row(const dyn_contact_table *t, size_t i) { return &t->rows[i]; }

size_t dyn_contact_table_jumps(const dyn_contact_table *t, const double **y)
{
    if (y) *y = t->jumps;
    return t->njumps;
}

static void lerp_point(const dyn_contact_point *a, const dyn_contact_point *b, double f, dyn_contact_point *o)
{
    const double *pa = (const double *)a, *pb = (const double *)b;
    double *po = (double *)o;
    for (size_t k = 0; k < sizeof *a / sizeof(double); k++) po[k] = pa[k] + f * (pb[k] - pa[k]);
}

int dyn_contact_table_eval(const dyn_contact_table *t, double y, dyn_contact_row *out)
{
    if (!t || !out || t->n == 0 || !(y >= t->rows[0].y_mm) || !(y <= t->rows[t->n - 1].y_mm))
        return dyn_error_set(DYN_EINVAL, NULL, 0, "contact table: y = %g mm outside the table", y);
    size_t lo = 0, hi = t->n - 1;
    while (hi - lo > 1) {
        size_t mid = (lo + hi) / 2;
        if (t->rows[mid].y_mm <= y) lo = mid;
        else hi = mid;
    }
    const dyn_contact_row *a = &t->rows[lo], *b = &t->rows[hi];
    double span = b->y_mm - a->y_mm, f = span > 0 ? (y - a->y_mm) / span : 0;
    int same = a->side[0].n == b->side[0].n && a->side[1].n == b->side[1].n && rows_correspond(a, b);
    for (int s = 0; same && s < 2; s++)
        for (int k = 0; k < a->side[s].n; k++)
            if (fabs(a->side[s].pt[k].y_wheel - b->side[s].pt[k].y_wheel) > CORRESPOND_MM) same = 0;
    if (!same) {
        *out = f < 0.5 ? *a : *b;
        out->y_mm = y;
        return 0;
    }
    *out = *a;
    out->y_mm = y;
    out->pose.y_mm = y;
    out->pose.z_axle_mm = a->pose.z_axle_mm + f * (b->pose.z_axle_mm - a->pose.z_axle_mm);
    out->pose.roll_rad = a->pose.roll_rad + f * (b->pose.roll_rad - a->pose.roll_rad);
    out->dr_mm = a->dr_mm + f * (b->dr_mm - a->dr_mm);
    for (int s = 0; s < 2; s++)
        for (int k = 0; k < a->side[s].n; k++) lerp_point(&a->side[s].pt[k], &b->side[s].pt[k], f, &out->side[s].pt[k]);
    return 0;
}
