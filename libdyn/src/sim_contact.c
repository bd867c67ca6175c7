/* Contact tables and fast Hertz/Kalker lookups for the dynamics loop. */
#include "sim_impl.h"

#include "dyn/creep.h"
#include "dyn/error.h"
#include "dyn/hertz.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

#define LQ_MIN (-9.0)
#define LQ_MAX 9.0
#define LG_MIN (-5.0)
#define LG_MAX 5.0

int sim_lookup_build(sim_lookup *L, double E, double nu, double G)
{
    memset(L, 0, sizeof *L);
    L->n = 361;
    L->lq0 = LQ_MIN;
    L->dlq = (LQ_MAX - LQ_MIN) / (L->n - 1);
    L->nk = 201;
    L->lg0 = LG_MIN;
    L->dlg = (LG_MAX - LG_MIN) / (L->nk - 1);
    L->m = malloc((size_t)(3 * L->n + 3 * L->nk) * sizeof(double));
    if (!L->m) return dyn_error_set(DYN_ENOMEM, NULL, 0, "out of memory");
    L->nn = L->m + L->n;
    L->r = L->nn + L->n;
    L->c11 = L->r + L->n;
    L->c22 = L->c11 + L->nk;
    L->c23 = L->c22 + L->nk;
    for (int i = 0; i < L->n; i++) {
        double q = exp(L->lq0 + i * L->dlq);
        dyn_hertz_result h;
        int rc = dyn_hertz_shape(q, 1.0, &h);
        if (rc) return rc;
        L->m[i] = h.m, L->nn[i] = h.n, L->r[i] = h.r;
    }
    for (int i = 0; i < L->nk; i++) {
        double g = exp(L->lg0 + i * L->dlg);
        int rc = dyn_kalker_coeffs(g, nu, &L->c11[i], &L->c22[i], &L->c23[i]);
        if (rc) return rc;
    }
    L->Estar = dyn_hertz_estar(E, nu, E, nu);
    L->G = G > 0 ? G : E / (2 * (1 + nu));
    L->nu = nu;
    return 0;
}

void sim_lookup_free(sim_lookup *L)
{
    free(L->m);
    memset(L, 0, sizeof *L);
}

static void lerp_grid(const double *v, int n, double x0, double dx, double x, double *out)
{
    double u = (x - x0) / dx;
    if (u < 0) u = 0;
    if (u > n - 1) u = n - 1;
    int i = (int)u;
    if (i >= n - 1) i = n - 2;
    double f = u - i;
    *out = v[i] + f * (v[i + 1] - v[i]);
}

void sim_hertz_shape(const sim_lookup *L, double q, double *m, double *n, double *r)
{
    double lq = log(q);
    lerp_grid(L->m, L->n, L->lq0, L->dlq, lq, m);
    lerp_grid(L->nn, L->n, L->lq0, L->dlq, lq, n);
    lerp_grid(L->r, L->n, L->lq0, L->dlq, lq, r);
}

void sim_kalker(const sim_lookup *L, double g, double *c11, double *c22, double *c23)
{
    double lg = log(g);
    lerp_grid(L->c11, L->nk, L->lg0, L->dlg, lg, c11);
    lerp_grid(L->c22, L->nk, L->lg0, L->dlg, lg, c22);
    lerp_grid(L->c23, L->nk, L->lg0, L->dlg, lg, c23);
}

int sim_table_build(sim_table *t, const dyn_profile *wl, const dyn_profile *wr, const dyn_profile *rail_upright,
                    int rail_index, double incl, const dyn_track_geom *geom, const sim_table_grid *grid)
{
    double ymax = grid->y_max_mm;
    memset(t, 0, sizeof *t);
    t->wheel[0] = wl, t->wheel[1] = wr, t->rail = rail_index, t->incl = incl;
    dyn_profile *rail = NULL;
    int rc = dyn_profile_copy(&rail, rail_upright);
    if (!rc && incl != 0) rc = dyn_profile_rotate(rail, incl);
    dyn_contact_geom *g = NULL;
    if (!rc) rc = dyn_contact_geom_create(&g, wl, wr, rail, rail, geom);
    dyn_contact_table *tab = NULL;
    if (!rc) rc = dyn_contact_table_build_part(&tab, g, -ymax, ymax, grid->step_mm, grid->rows_lo_mm, grid->rows_hi_mm, 0.0,
                                                grid->gap_max_mm, DYN_TABLE_ROLL_FREE);
    if (!rc) {
        t->n = dyn_contact_table_size(tab);
        t->rows = malloc(t->n * sizeof *t->rows);
        if (!t->rows) rc = dyn_error_set(DYN_ENOMEM, NULL, 0, "out of memory");
        else
            for (size_t i = 0; i < t->n; i++) t->rows[i] = *dyn_contact_table_row(tab, i);
    }
    t->jump_width_mm = 1.0;
    for (int sd = 0; sd < 2 && !rc; sd++) {
        t->jump[sd] = malloc((t->n + 1) * sizeof(size_t));
        if (!t->jump[sd]) {
            rc = dyn_error_set(DYN_ENOMEM, NULL, 0, "out of memory");
            break;
        }
        for (size_t i = 0; i + 1 < t->n; i++) {
            const dyn_contact_side *a = &t->rows[i].side[sd], *b = &t->rows[i + 1].side[sd];
            if (t->rows[i + 1].y_mm - t->rows[i].y_mm > 0.01) continue;
            int ok = a->n == b->n;
            for (int k = 0; ok && k < a->n; k++) {
                int found = 0;
                for (int j = 0; j < b->n; j++) found |= fabs(a->pt[k].y_wheel - b->pt[j].y_wheel) <= 1.0;
                ok = found;
            }
            if (!ok) t->jump[sd][t->njump[sd]++] = i;
        }
    }
    dyn_contact_table_free(tab);
    if (!rc) rc = dyn_gap_field_create(&t->field, g, ymax, 0.02);
    if (!rc) t->geom = g, g = NULL; /* the field keeps using the geometry */
    dyn_contact_geom_free(g);
    dyn_profile_free(rail);
    return rc;
}

#define ZONE_PROMINENCE_MM 0.02 /* basins shallower than this below their rim enter partly weighted */

int sim_field_side(const sim_table *t, int side, double y, double zw, double rl, double dzr, double kp_epsilon,
                   sim_side *out)
{
    dyn_gap_zone z[SIM_MAX_ZONES];
    int n = 0;
    if (dyn_gap_field_zones(t->field, side, y, zw, rl, dzr, kp_epsilon, ZONE_PROMINENCE_MM, z, SIM_MAX_ZONES,
                            &n))
        return 1;
    out->z_axle = zw, out->roll = rl, out->n = n, out->has_geo = 1;
    for (int k = 0; k < n; k++) {
        const dyn_contact_point *g = &z[k].geo;
        sim_cpt *c = &out->p[k];
        memset(c, 0, sizeof *c);
        c->gap = -z[k].overlap_mm - dzr;
        c->yc = g->y_track - y;
        c->zc = g->z_track - zw;
        c->r = g->rolling_radius_mm;
        c->delta = g->contact_angle_rad;
        c->yw = g->y_wheel, c->yr = g->y_rail, c->zr = g->z_rail;
        c->A = g->A, c->B = g->B;
        c->w = z[k].weight;
        c->strip = z[k].strip_mm2;
        out->geo[k] = *g;
    }
    return 0;
}

void sim_table_free(sim_table *t)
{
    if (t->shared) {
        memset(t, 0, sizeof *t);
        return;
    }
    dyn_gap_field_free(t->field);
    dyn_contact_geom_free(t->geom);
    free(t->jump[0]);
    free(t->jump[1]);
    free(t->rows);
    memset(t, 0, sizeof *t);
}

static void fill_cpt(const dyn_contact_row *row, const dyn_contact_point *p, sim_cpt *c)
{
    c->gap = p->gap_mm;
    c->yc = p->y_track - row->pose.y_mm;
    c->zc = p->z_track - row->pose.z_axle_mm;
    c->r = p->rolling_radius_mm;
    c->delta = p->contact_angle_rad;
    c->yw = p->y_wheel;
    c->yr = p->y_rail;
    c->zr = p->z_rail;
    c->A = p->A;
    c->B = p->B;
}

/* Points of neighbouring rows are matched by their wheel position; matched points are interpolated,
 * a point found in one row only (a candidate appearing or vanishing, a contact jump) enters with the
 * weight of its row, (1 - f) or f, so that the loads stay continuous in y. */
static int side_raw(const sim_table *t, int side, double y, sim_side *out)
{
    if (!(y >= t->rows[0].y_mm) || !(y <= t->rows[t->n - 1].y_mm)) return 1;
    size_t lo = 0, hi = t->n - 1;
    while (hi - lo > 1) {
        size_t mid = (lo + hi) / 2;
        if (t->rows[mid].y_mm <= y) lo = mid;
        else hi = mid;
    }
    const dyn_contact_row *a = &t->rows[lo], *b = &t->rows[hi];
    const dyn_contact_side *sa = &a->side[side], *sb = &b->side[side];
    double span = b->y_mm - a->y_mm, f = span > 0 ? (y - a->y_mm) / span : 0;
    out->z_axle = a->pose.z_axle_mm + f * (b->pose.z_axle_mm - a->pose.z_axle_mm);
    out->roll = a->pose.roll_rad + f * (b->pose.roll_rad - a->pose.roll_rad);
    int used_b[DYN_CONTACT_MAX_POINTS] = {0};
    int n = 0;
    for (int k = 0; k < sa->n; k++) {
        int m = -1;
        for (int j = 0; j < sb->n; j++)
            if (!used_b[j] && fabs(sa->pt[k].y_wheel - sb->pt[j].y_wheel) <= 1.0 &&
                (m < 0 || fabs(sa->pt[k].y_wheel - sb->pt[j].y_wheel) < fabs(sa->pt[k].y_wheel - sb->pt[m].y_wheel)))
                m = j;
        sim_cpt *c = &out->p[n++];
        if (m < 0) {
            fill_cpt(a, &sa->pt[k], c);
            c->idx_a = c->idx_b = (int)lo, c->ka = c->kb = k, c->f = 0, c->w = 1 - f;
            continue;
        }
        used_b[m] = 1;
        sim_cpt ca, cb;
        fill_cpt(a, &sa->pt[k], &ca);
        fill_cpt(b, &sb->pt[m], &cb);
        c->gap = ca.gap + f * (cb.gap - ca.gap);
        c->yc = ca.yc + f * (cb.yc - ca.yc);
        c->zc = ca.zc + f * (cb.zc - ca.zc);
        c->r = ca.r + f * (cb.r - ca.r);
        c->delta = ca.delta + f * (cb.delta - ca.delta);
        c->yw = ca.yw + f * (cb.yw - ca.yw);
        c->yr = ca.yr + f * (cb.yr - ca.yr);
        c->zr = ca.zr + f * (cb.zr - ca.zr);
        c->A = ca.A + f * (cb.A - ca.A);
        c->B = ca.B + f * (cb.B - ca.B);
        c->idx_a = (int)lo, c->idx_b = (int)hi, c->ka = k, c->kb = m, c->f = f, c->w = 1;
    }
    for (int j = 0; j < sb->n; j++) {
        if (used_b[j]) continue;
        sim_cpt *c = &out->p[n++];
        fill_cpt(b, &sb->pt[j], c);
        c->idx_a = c->idx_b = (int)hi, c->ka = c->kb = j, c->f = 0, c->w = f;
    }
    out->n = n;
    return 0;
}

/* Near a jump (rigid contact point leaping along the wheel), the branch left of the jump (frozen at the
 * jump beyond it) and the branch right of it are blended linearly over jump_width_mm, so that the
 * elastic forces change over a finite lateral distance instead of a step. */
int sim_table_side(const sim_table *t, int side, double y, sim_side *out)
{
    double hw = 0.5 * t->jump_width_mm;
    for (int k = 0; k < t->njump[side]; k++) {
        size_t i = t->jump[side][k];
        double yl = t->rows[i].y_mm, yr = t->rows[i + 1].y_mm;
        if (y < yl - hw || y > yr + hw) continue;
        double s = (y - (yl - hw)) / (yr - yl + 2 * hw);
        sim_side L, R;
        if (side_raw(t, side, y < yl ? y : yl, &L) || side_raw(t, side, y > yr ? y : yr, &R)) return 1;
        /* a query exactly at yl/yr may pick the other row of the pair; force the branch rows */
        *out = L;
        out->z_axle = (1 - s) * L.z_axle + s * R.z_axle; /* reference pose: not used with weights */
        out->roll = (1 - s) * L.roll + s * R.roll;
        /* keep each branch's own reference by folding the pose difference into the gaps */
        int n = 0;
        for (int j = 0; j < L.n && n < SIM_MAX_ZONES; j++) {
            sim_cpt c = L.p[j];
            c.gap += (out->z_axle - L.z_axle) + (out->roll - L.roll) * c.yc;
            c.w *= 1 - s;
            out->p[n++] = c;
        }
        for (int j = 0; j < R.n && n < SIM_MAX_ZONES; j++) {
            sim_cpt c = R.p[j];
            c.gap += (out->z_axle - R.z_axle) + (out->roll - R.roll) * c.yc;
            c.w *= s;
            out->p[n++] = c;
        }
        out->n = n;
        return 0;
    }
    return side_raw(t, side, y, out);
}

void sim_table_point(const sim_table *t, int side, const sim_cpt *c, dyn_contact_point *out)
{
    const dyn_contact_point *pa = &t->rows[c->idx_a].side[side].pt[c->ka], *pb = &t->rows[c->idx_b].side[side].pt[c->kb];
    const double *da = (const double *)pa, *db = (const double *)pb;
    double *o = (double *)out;
    for (size_t j = 0; j < sizeof *out / sizeof(double); j++) o[j] = da[j] + c->f * (db[j] - da[j]);
}
