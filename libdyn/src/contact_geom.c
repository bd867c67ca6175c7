/* Rigid wheel–rail contact geometry: contact locus, gap minima, rigid wheelset position
 * (see dyn/contact.h). */
#include "dyn/contact.h"

#include "big_array.h"
#include "contact_impl.h"
#include "dyn/error.h"

#include <math.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>

#define WHEEL_STEP_MM 0.2   /* sampling of the wheel profile for the coarse gap scan (minima refined) */
#define RAIL_TABLE_STEP_MM 0.01
#define MAX_WHEEL_SLOPE 11.4 /* dF/dS above ~85 deg (rising): the flange back, which never touches */
#define PROMINENCE_MM 0.01   /* two gap minima are distinct if the gap rises this much between */

/* One wheel side, sampled: wheel-profile y (S), height F, slope dF/dS and arc length. */
typedef struct {
    size_t n;
    double *S, *F, *dF, *s;
    size_t *iv; /* the spline interval of each sample (a hint for dyn_profile_eval_near) */
} wheel_samples;

/* One side of a rail's surface on a uniform grid in rail-profile coordinates: for each grid line of
 * coordinate c the smallest other coordinate v (the top, z(y): the highest surface; the gauge side,
 * y(z): the gauge-most surface) and the profile's arc length there (for spline evaluation). */
typedef struct {
    double c0, step;
    size_t n;
    double *v, *s;
    size_t *iv; /* the spline interval at each grid line's s (a hint for dyn_profile_eval_near) */
} rail_table;

struct dyn_contact_geom {
    dyn_track_geom track;
    dyn_profile *wheel[2], *rail[2];
    wheel_samples ws[2];
    rail_table rt[2]; /* top, z(y) */
    rail_table ft[2]; /* gauge side, y(z) */
};

static void wheel_samples_free(wheel_samples *w) { free(w->S), free(w->F), free(w->dF), free(w->s), free(w->iv); }
static void rail_table_free(rail_table *r) { free(r->v), free(r->s), free(r->iv); }

/* Spline intervals of the last wheel and rail evaluations of a contact search, where the next ones
 * are looked for first (results are the same to the bit; SIZE_MAX: none yet). */
typedef struct {
    size_t wheel, rail;
} spline_hints;
#define NO_HINTS ((spline_hints){SIZE_MAX, SIZE_MAX})

static int sample_wheel(const dyn_profile *p, wheel_samples *w)
{
    double L = dyn_profile_length(p);
    size_t n = (size_t)ceil(L / WHEEL_STEP_MM) + 1;
    w->S = malloc(n * sizeof(double));
    w->F = malloc(n * sizeof(double));
    w->dF = malloc(n * sizeof(double));
    w->s = malloc(n * sizeof(double));
    w->iv = malloc(n * sizeof(size_t));
    if (!w->S || !w->F || !w->dF || !w->s || !w->iv) return dyn_error_set(DYN_ENOMEM, NULL, 0, "out of memory");
    size_t m = 0;
    for (size_t i = 0; i < n; i++) {
        dyn_profile_point pt;
        dyn_profile_eval(p, L * (double)i / (double)(n - 1), &pt);
        /* the flange back (F rising steeply toward the tip) never touches; the flange face (F falling)
         * is kept up to vertical: worn flanks conform to the rail's gauge face, vertical on a 1:20
         * inclined 60E1, and without those samples the contact on such a wall came and went */
        if (pt.ty <= 0 || pt.tz > MAX_WHEEL_SLOPE * pt.ty) continue;
        w->S[m] = pt.y, w->F[m] = pt.z, w->dF[m] = pt.tz / pt.ty, w->s[m] = pt.s;
        w->iv[m] = dyn_profile_interval(p, pt.s);
        m++;
    }
    w->n = m;
    if (m < 3)
        return dyn_error_set(DYN_EINPUT, dyn_profile_source(p), 0,
                             "wheel profile has no usable running surface");
    return 0;
}

/* by_z 0: the top z(y); 1: the gauge side y(z) */
static int build_rail_table(const dyn_profile *p, int by_z, rail_table *r)
{
    double cmin = HUGE_VAL, cmax = -HUGE_VAL;
    const double *pc = by_z ? dyn_profile_z(p) : dyn_profile_y(p);
    for (size_t i = 0; i < dyn_profile_size(p); i++) cmin = fmin(cmin, pc[i]), cmax = fmax(cmax, pc[i]);
    r->c0 = cmin;
    r->step = RAIL_TABLE_STEP_MM;
    r->n = (size_t)ceil((cmax - cmin) / r->step) + 1;
    r->v = malloc(r->n * sizeof(double));
    r->s = malloc(r->n * sizeof(double));
    r->iv = malloc(r->n * sizeof(size_t));
    if (!r->v || !r->s || !r->iv) return dyn_error_set(DYN_ENOMEM, NULL, 0, "out of memory");
    for (size_t k = 0; k < r->n; k++) r->v[k] = HUGE_VAL, r->s[k] = -1;
    /* walk the spline finely; for each grid line crossed keep the smallest other coordinate */
    double L = dyn_profile_length(p);
    size_t m = (size_t)ceil(L / (0.5 * r->step)) + 1;
    dyn_profile_point a, b;
    dyn_profile_eval(p, 0, &a);
    for (size_t i = 1; i < m; i++) {
        dyn_profile_eval(p, L * (double)i / (double)(m - 1), &b);
        double ca = by_z ? a.z : a.y, cb = by_z ? b.z : b.y, va = by_z ? a.y : a.z, vb = by_z ? b.y : b.z;
        double lo = fmin(ca, cb), hi = fmax(ca, cb);
        long k0 = (long)ceil((lo - r->c0) / r->step), k1 = (long)floor((hi - r->c0) / r->step);
        for (long k = k0 < 0 ? 0 : k0; k <= k1 && k < (long)r->n; k++) {
            double ck = r->c0 + (double)k * r->step;
            double t = hi > lo ? (ck - ca) / (cb - ca) : 0.0;
            double vk = va + t * (vb - va), sk = a.s + t * (b.s - a.s);
            if (vk < r->v[k]) r->v[k] = vk, r->s[k] = sk;
        }
        a = b;
    }
    for (size_t k = 0; k < r->n; k++) r->iv[k] = r->s[k] >= 0 ? dyn_profile_interval(p, r->s[k]) : SIZE_MAX;
    return 0;
}

/* The table's v at coordinate c (linear between grid lines) and the arc length there; HUGE_VAL
 * outside the rail. */
static double rail_table_at(const rail_table *r, double c, double *s)
{
    double t = (c - r->c0) / r->step;
    if (!(t >= 0) || t > (double)(r->n - 1)) return HUGE_VAL;
    size_t k = (size_t)t;
    if (k >= r->n - 1) k = r->n - 2;
    double f = t - (double)k;
    if (r->v[k] == HUGE_VAL || r->v[k + 1] == HUGE_VAL) return HUGE_VAL;
    if (s) *s = r->s[k] + f * (r->s[k + 1] - r->s[k]);
    return r->v[k] + f * (r->v[k + 1] - r->v[k]);
}

/* Rail top z at rail-profile y on the spline itself (Newton from the table's arc length), for the
 * final refinement where the table's linear interpolation would shift a flat minimum; s_out (if
 * given) gets the arc length there (the table's when the Newton did not converge), rp_out the
 * profile point when it converged. */
static double rail_z_exact(const dyn_profile *p, const rail_table *r, double y, double *s_out, dyn_profile_point *rp_out,
                           size_t *hint)
{
    double s;
    double z = rail_table_at(r, y, &s);
    if (z == HUGE_VAL) return z;
    if (*hint == SIZE_MAX) *hint = r->iv[(size_t)((y - r->c0) / r->step)]; /* (in the table: checked above) */
    double s_table = s;
    for (int it = 0; it < 4; it++) {
        double py, pty;
        dyn_profile_eval_y_near(p, s, hint, &py, &pty);
        if (fabs(pty) < 1e-6) break;
        double ds = (y - py) / pty;
        s += ds;
        if (fabs(ds) < 1e-10) break;
    }
    dyn_profile_point pt;
    dyn_profile_eval_near(p, s, hint, &pt);
    if (fabs(pt.y - y) > 1e-6) { /* not converged (steep face): keep the table's values */
        if (s_out) *s_out = s_table;
        return z;
    }
    if (s_out) *s_out = s;
    if (rp_out) *rp_out = pt;
    return pt.z;
}

/* Gauge point: first crossing of z = top + depth on the gauge side (y below the top's y). */
static int gauge_point(const dyn_profile *p, double depth, double *yg)
{
    const double *y = dyn_profile_y(p), *z = dyn_profile_z(p);
    size_t n = dyn_profile_size(p), itop = 0;
    for (size_t i = 1; i < n; i++)
        if (z[i] < z[itop]) itop = i;
    double zg = z[itop] + depth;
    for (size_t i = itop; i > 0; i--) {
        if ((z[i] - zg) * (z[i - 1] - zg) <= 0 && z[i - 1] != z[i]) {
            double t = (zg - z[i]) / (z[i - 1] - z[i]);
            *yg = y[i] + t * (y[i - 1] - y[i]);
            return 0;
        }
    }
    return dyn_error_set(DYN_EINPUT, dyn_profile_source(p), 0,
                         "rail profile does not reach %.1f mm below its top on the gauge side", depth);
}

int dyn_contact_geom_create(dyn_contact_geom **out, const dyn_profile *wl, const dyn_profile *wr,
                            const dyn_profile *rl, const dyn_profile *rr, const dyn_track_geom *track)
{
    if (!out || !wl || !wr || !rl || !rr || !track)
        return dyn_error_set(DYN_EINVAL, NULL, 0, "dyn_contact_geom_create: NULL argument");
    *out = NULL;
    dyn_contact_geom *g = calloc(1, sizeof *g);
    if (!g) return dyn_error_set(DYN_ENOMEM, NULL, 0, "out of memory");
    g->track = *track;
    const dyn_profile *w[2] = {wl, wr}, *r[2] = {rl, rr};
    int rc = 0;
    for (int k = 0; k < 2 && rc == 0; k++) {
        rc = dyn_profile_copy(&g->wheel[k], w[k]);
        if (rc == 0) rc = dyn_profile_copy(&g->rail[k], r[k]);
        if (rc == 0) rc = sample_wheel(g->wheel[k], &g->ws[k]);
        if (rc == 0) rc = build_rail_table(g->rail[k], 0, &g->rt[k]);
        if (rc == 0) rc = build_rail_table(g->rail[k], 1, &g->ft[k]);
        if (rc == 0 && isnan(g->track.rail_offset_mm[k])) {
            double yg = 0;
            rc = gauge_point(g->rail[k], g->track.gauge_depth_mm, &yg);
            g->track.rail_offset_mm[k] = 0.5 * g->track.gauge_mm - yg;
        }
    }
    if (rc) {
        dyn_contact_geom_free(g);
        return rc;
    }
    *out = g;
    return 0;
}

void dyn_contact_geom_free(dyn_contact_geom *g)
{
    if (!g) return;
    for (int k = 0; k < 2; k++) {
        dyn_profile_free(g->wheel[k]);
        dyn_profile_free(g->rail[k]);
        wheel_samples_free(&g->ws[k]);
        rail_table_free(&g->rt[k]);
        rail_table_free(&g->ft[k]);
    }
    free(g);
}

const dyn_track_geom *dyn_contact_geom_track(const dyn_contact_geom *g) { return &g->track; }

void dyn_contact_geom_set_rail_motion(dyn_contact_geom *g, int side, double dy, double dz, double roll)
{
    g->track.rail_dy_mm[side] = dy;
    g->track.rail_dz_mm[side] = dz;
    g->track.rail_roll_rad[side] = roll;
}

/* Wheelset orientation: columns e1 (rolling direction), a (axle), e3 (down in the wheel plane). */
typedef struct {
    double e1[3], a[3], e3[3], c[3];
    double locus_A, locus_phi; /* e1x sin th + e3x cos th = A sin(th + phi), for locus_point */
} ws_frame;

static void make_frame(const dyn_wheelset_pose *p, ws_frame *f)
{
    double cy = cos(p->yaw_rad), sy = sin(p->yaw_rad), cr = cos(p->roll_rad), sr = sin(p->roll_rad);
    f->e1[0] = cy, f->e1[1] = sy, f->e1[2] = 0;
    f->a[0] = -sy * cr, f->a[1] = cy * cr, f->a[2] = sr;
    f->e3[0] = sy * sr, f->e3[1] = -cy * sr, f->e3[2] = cr;
    f->c[0] = 0, f->c[1] = p->y_mm, f->c[2] = p->z_axle_mm;
    f->locus_A = hypot(f->e1[0], f->e3[0]), f->locus_phi = atan2(f->e3[0], f->e1[0]);
}

/* Rail placement of one side: track (y, z) -> rail-profile (y, z) and back. */
typedef struct {
    double sgn, off, dz, cr, sr;
} rail_map;

static rail_map make_rail_map(const dyn_contact_geom *g, int side)
{
    rail_map m;
    m.sgn = side ? 1.0 : -1.0;
    m.off = g->track.rail_offset_mm[side] + g->track.rail_dy_mm[side];
    m.dz = g->track.rail_dz_mm[side];
    /* roll toward the field side = rotation by -roll in the profile's inclination sense */
    m.cr = cos(-g->track.rail_roll_rad[side]);
    m.sr = sin(-g->track.rail_roll_rad[side]);
    return m;
}

static void track_to_rail(const rail_map *m, double Y, double Z, double *yr, double *zr)
{
    double yp = m->sgn * Y - m->off, zp = Z - m->dz; /* in the displaced (rotated) rail frame */
    /* undo the rotation y' = y c + z s, z' = -y s + z c */
    *yr = yp * m->cr - zp * m->sr;
    *zr = yp * m->sr + zp * m->cr;
}

/* Wheel locus point of wheel sample (S, F, dF) on one side: track coordinates. */
static void locus_point(const dyn_contact_geom *g, const ws_frame *f, int side, double S, double F,
                        double dF, double P[3])
{
    double sgn = side ? 1.0 : -1.0;
    double u = sgn * (0.5 * g->track.b2b_mm - g->track.flange_back_y_mm + S);
    double r = g->track.r0_mm + F, rp = sgn * dF; /* dr/du */
    double th = 0;
    if (f->e1[1] != 0 || f->e3[0] != 0) {
        /* the wheel normal ~ (-sin th, r', -cos th) in (e1, a, e3) has no track-x component:
         * e1x sin th + e3x cos th = r' ax, i.e. A sin(th + phi) = r' ax; the root nearest th = 0.
         * A flank steeper than the yaw allows (|r' ax| > A, a near-vertical worn flange face) has
         * none: it gets the nearest angle, the normal as close to axial as the rotation brings it. */
        double c = rp * f->a[0] / f->locus_A;
        th = asin(fmax(-0.999, fmin(0.999, c))) - f->locus_phi;
    }
    double st = th != 0 ? sin(th) : 0.0, ct = th != 0 ? cos(th) : 1.0;
    for (int k = 0; k < 3; k++) P[k] = f->c[k] + u * f->a[k] + r * (st * f->e1[k] + ct * f->e3[k]);
}

/* Vertical gap at one wheel point: rail surface below minus wheel point. In the rolled rail frame
 * "vertical" is taken along the rail's own z, which is exact for zero rail roll. */
static double point_gap(const dyn_contact_geom *g, const rail_map *m, int side, const double P[3],
                        double *yr, double *zr, double *sr, dyn_profile_point *rp, size_t *exact_hint)
{
    double y_r, z_w;
    track_to_rail(m, P[1], P[2], &y_r, &z_w);
    double zr_top = exact_hint ? rail_z_exact(g->rail[side], &g->rt[side], y_r, sr, rp, exact_hint)
                               : rail_table_at(&g->rt[side], y_r, sr);
    if (yr) *yr = y_r;
    if (zr) *zr = zr_top;
    return zr_top == HUGE_VAL ? HUGE_VAL : zr_top - z_w;
}

static double gap_at_s(const dyn_contact_geom *g, const ws_frame *f, const rail_map *m, int side, double s,
                       spline_hints *h, double P[3], double *yr, double *zr, double *sr, dyn_profile_point *wp,
                       dyn_profile_point *rp)
{
    dyn_profile_point pt;
    dyn_profile_eval_near(g->wheel[side], s, &h->wheel, &pt);
    double dF = pt.ty > 1e-9 ? pt.tz / pt.ty : copysign(1e9, pt.tz);
    locus_point(g, f, side, pt.y, pt.z, dF, P);
    if (wp) *wp = pt;
    return point_gap(g, m, side, P, yr, zr, sr, rp, &h->rail);
}

/* Brent's minimisation (parabolic steps with golden-section fallback) of the gap on the wheel arc
 * length interval [a, b]; the gap is smooth there, so a few evaluations reach 1e-7 mm in s. */
static double refine_min(const dyn_contact_geom *g, const ws_frame *f, const rail_map *m, int side,
                         double a, double b, spline_hints *h)
{
    const double cgold = 0.3819660112501051, tol = 1e-7;
    double P[3];
    if (!(b > a)) return a;
    double x = 0.5 * (a + b), w = x, v = x;
    double fx = gap_at_s(g, f, m, side, x, h, P, NULL, NULL, NULL, NULL, NULL), fw = fx, fv = fx;
    double d = 0, e = 0;
    for (int it = 0; it < 60; it++) {
        double xm = 0.5 * (a + b);
        if (fabs(x - xm) <= 2 * tol - 0.5 * (b - a)) break;
        double u;
        int golden = 1;
        if (fabs(e) > tol) {
            double r = (x - w) * (fx - fv), q = (x - v) * (fx - fw), pp = (x - v) * q - (x - w) * r;
            q = 2 * (q - r);
            if (q > 0) pp = -pp;
            q = fabs(q);
            if (fabs(pp) < fabs(0.5 * q * e) && pp > q * (a - x) && pp < q * (b - x)) {
                e = d;
                d = pp / q;
                u = x + d;
                if (u - a < 2 * tol || b - u < 2 * tol) d = x < xm ? tol : -tol;
                golden = 0;
            }
        }
        if (golden) {
            e = (x < xm ? b : a) - x;
            d = cgold * e;
        }
        u = fabs(d) >= tol ? x + d : x + (d > 0 ? tol : -tol);
        double fu = gap_at_s(g, f, m, side, u, h, P, NULL, NULL, NULL, NULL, NULL);
        if (fu <= fx) {
            if (u < x) b = x; else a = x;
            v = w, fv = fw, w = x, fw = fx, x = u, fx = fu;
        } else {
            if (u < x) a = u; else b = u;
            if (fu <= fw || w == x) v = w, fv = fw, w = u, fw = fu;
            else if (fu <= fv || v == x || v == w) v = u, fv = fu;
        }
    }
    return x;
}

/* Coarse scan of the gap over the wheel samples. gaps must hold ws.n values. */
static void scan_gaps(const dyn_contact_geom *g, const ws_frame *f, const rail_map *m, int side, double *gaps)
{
    const wheel_samples *w = &g->ws[side];
    const rail_table *rt = &g->rt[side];
    if (f->e1[1] == 0 && f->e3[0] == 0 && m->sr == 0) {
        /* no yaw, no rail roll (the common case of a table): the locus is the wheel profile itself,
         * rolled; inline the mapping, it is the hot loop of every contact search */
        double sgn = side ? 1.0 : -1.0, u0 = 0.5 * g->track.b2b_mm - g->track.flange_back_y_mm;
        double ay = f->a[1], az = f->a[2], ey = f->e3[1], ez = f->e3[2];
        double cy = f->c[1], cz = f->c[2], r0 = g->track.r0_mm, inv = 1.0 / rt->step;
        for (size_t i = 0; i < w->n; i++) {
            double u = sgn * (u0 + w->S[i]), r = r0 + w->F[i];
            double Py = cy + u * ay + r * ey, Pz = cz + u * az + r * ez;
            double t = ((m->sgn * Py - m->off) - rt->c0) * inv;
            if (!(t >= 0) || t >= (double)(rt->n - 1)) {
                gaps[i] = HUGE_VAL;
                continue;
            }
            size_t k = (size_t)t;
            double za = rt->v[k], zb = rt->v[k + 1];
            gaps[i] = (za == HUGE_VAL || zb == HUGE_VAL) ? HUGE_VAL : za + (t - (double)k) * (zb - za) - (Pz - m->dz);
        }
        return;
    }
    double P[3];
    for (size_t i = 0; i < w->n; i++) {
        locus_point(g, f, side, w->S[i], w->F[i], w->dF[i], P);
        gaps[i] = point_gap(g, m, side, P, NULL, NULL, NULL, NULL, NULL);
    }
}

/* Smallest gap and, if droll is not NULL, its derivative with respect to the wheelset roll. */
static int min_gap_arm(const dyn_contact_geom *g, const dyn_wheelset_pose *pose, int side, double *gap, double *droll)
{
    ws_frame f;
    make_frame(pose, &f);
    rail_map m = make_rail_map(g, side);
    const wheel_samples *w = &g->ws[side];
    double best = HUGE_VAL, P[3];
    size_t ib = 0;
    double stack_gaps[4096], *gaps = w->n <= 4096 ? stack_gaps : malloc(w->n * sizeof *gaps);
    if (!gaps) return dyn_error_set(DYN_ENOMEM, NULL, 0, "out of memory");
    scan_gaps(g, &f, &m, side, gaps);
    for (size_t i = 0; i < w->n; i++)
        if (gaps[i] < best) best = gaps[i], ib = i;
    if (gaps != stack_gaps) free(gaps);
    if (best == HUGE_VAL)
        return dyn_error_set(DYN_ENUMERIC, NULL, 0, "wheel %s is off its rail (y = %.3f mm)",
                             side ? "right" : "left", pose->y_mm);
    size_t i0 = ib > 0 ? ib - 1 : ib, i1 = ib + 1 < w->n ? ib + 1 : ib;
    spline_hints hints = {w->iv[ib], SIZE_MAX};
    double s = refine_min(g, &f, &m, side, w->s[i0], w->s[i1], &hints);
    double gr = gap_at_s(g, &f, &m, side, s, &hints, P, NULL, NULL, NULL, NULL, NULL);
    *gap = fmin(best, gr);
    if (droll) {
        /* d(gap)/d(roll) at the fixed wheel point (envelope theorem): rolling by dphi moves the
         * point by (-(Pz - Cz), (Py - Cy)) dphi; the rail surface below changes by its slope */
        double yr, zr, h = 2 * RAIL_TABLE_STEP_MM;
        track_to_rail(&m, P[1], P[2], &yr, &zr);
        double z1 = rail_table_at(&g->rt[side], yr + h, NULL), z0 = rail_table_at(&g->rt[side], yr - h, NULL);
        double slope = (z1 == HUGE_VAL || z0 == HUGE_VAL) ? 0.0 : m.sgn * (z1 - z0) / (2 * h);
        *droll = -slope * (P[2] - pose->z_axle_mm) - (P[1] - pose->y_mm);
    }
    return 0;
}

int dyn_contact_min_gap(const dyn_contact_geom *g, const dyn_wheelset_pose *pose, int side, double *gap)
{
    return min_gap_arm(g, pose, side, gap, NULL);
}

static void fill_point(const dyn_contact_geom *g, const ws_frame *f, const rail_map *m, int side, double s,
                       spline_hints *h, dyn_contact_point *cp)
{
    double P[3], yr, zr, sr = -1;
    dyn_profile_point wp, rp;
    rp.s = NAN; /* set by the exact rail point; else evaluated at sr below */
    cp->gap_mm = gap_at_s(g, f, m, side, s, h, P, &yr, &zr, &sr, &wp, &rp);
    if (zr == HUGE_VAL) {
        /* The vertical line from the wheel point misses the rail head: a zone on a worn flange wall
         * (steep samples, whose gap the field measures along the wheel's normal) with its reference
         * point beside the head's gauge face. Its rail point (the record's position, the arc length
         * rail wear goes to) is the face's at the wheel point's height, no longer z_rail = inf and
         * s_rail = -1. Its slope and curvature stay those of the rail profile's first point (the
         * face's lower end, below): taking the face point's instead changed the demo's worn-flange
         * dynamics from 4 465 km on, and that run failed at 7 512 km (docs/performance.md). */
        double yw_r, zw_r, sf = 0;
        track_to_rail(m, P[1], P[2], &yw_r, &zw_r);
        if (rail_table_at(&g->ft[side], zw_r, &sf) == HUGE_VAL) sf = 0; /* (below the face: its end) */
        dyn_profile_point fp;
        dyn_profile_eval_near(g->rail[side], sf, &h->rail, &fp);
        yr = fp.y, zr = fp.z, sr = fp.s;
        dyn_profile_eval_near(g->rail[side], 0.0, &h->rail, &rp);
    }
    cp->x_track = P[0], cp->y_track = P[1], cp->z_track = P[2];
    cp->y_wheel = wp.y, cp->z_wheel = wp.z, cp->s_wheel = s;
    cp->y_rail = yr, cp->z_rail = zr, cp->s_rail = sr;
    cp->rolling_radius_mm = g->track.r0_mm + wp.z;
    if (isnan(rp.s)) dyn_profile_eval_near(g->rail[side], sr, &h->rail, &rp);
    /* slope of the rail in the track frame, including the rail roll */
    double ty = rp.ty * m->cr + rp.tz * m->sr, tz = -rp.ty * m->sr + rp.tz * m->cr;
    double dzdy_profile = tz / ty;
    cp->contact_angle_rad = atan(m->sgn * dzdy_profile);
    /* convex positive: the rail crown has profile curvature > 0, a convex wheel < 0 (z down) */
    cp->curv_rail_lat = rp.curvature;
    cp->curv_wheel_lat = -wp.curvature;
    double cd = cos(cp->contact_angle_rad);
    cp->A = 0.5 * cd / cp->rolling_radius_mm;
    cp->B = 0.5 * (cp->curv_rail_lat + cp->curv_wheel_lat);
}

int dyn_contact_side_points(const dyn_contact_geom *g, const dyn_wheelset_pose *pose, int side,
                            double gap_max, dyn_contact_side *out)
{
    ws_frame f;
    make_frame(pose, &f);
    rail_map m = make_rail_map(g, side);
    const wheel_samples *w = &g->ws[side];
    double *gaps = malloc(w->n * sizeof *gaps);
    size_t *cand = malloc(w->n * sizeof *cand);
    if (!gaps || !cand) {
        free(gaps), free(cand);
        return dyn_error_set(DYN_ENOMEM, NULL, 0, "out of memory");
    }
    scan_gaps(g, &f, &m, side, gaps);
    /* local minima of the sampled gap */
    size_t nc = 0;
    for (size_t i = 0; i < w->n; i++) {
        if (gaps[i] == HUGE_VAL) continue;
        int left_ok = i == 0 || gaps[i] < gaps[i - 1];
        int right_ok = i + 1 == w->n || gaps[i] <= gaps[i + 1];
        if (left_ok && right_ok) cand[nc++] = i;
    }
    /* keep minima by increasing gap; a candidate is distinct from a kept one if the gap rises by
     * PROMINENCE between them */
    size_t kept[DYN_CONTACT_MAX_POINTS];
    int nk = 0;
    for (;;) {
        size_t best = (size_t)-1;
        for (size_t c = 0; c < nc; c++)
            if (cand[c] != (size_t)-1 && (best == (size_t)-1 || gaps[cand[c]] < gaps[cand[best]])) best = c;
        if (best == (size_t)-1) break;
        size_t i = cand[best];
        cand[best] = (size_t)-1;
        if (gaps[i] > gap_max) break;
        int distinct = 1;
        for (int k = 0; k < nk && distinct; k++) {
            size_t lo = kept[k] < i ? kept[k] : i, hi = kept[k] < i ? i : kept[k];
            double peak = -HUGE_VAL;
            for (size_t j = lo; j <= hi; j++) peak = fmax(peak, gaps[j]);
            if (peak - gaps[i] < PROMINENCE_MM) distinct = 0;
        }
        if (distinct && nk < DYN_CONTACT_MAX_POINTS) kept[nk++] = i;
    }
    out->n = 0;
    out->primary = 0;
    for (int k = 0; k < nk; k++) {
        size_t i = kept[k];
        size_t i0 = i > 0 ? i - 1 : i, i1 = i + 1 < w->n ? i + 1 : i;
        spline_hints h = {w->iv[i], SIZE_MAX};
        double s = refine_min(g, &f, &m, side, w->s[i0], w->s[i1], &h);
        fill_point(g, &f, &m, side, s, &h, &out->pt[out->n++]);
    }
    free(gaps), free(cand);
    /* order field side -> flange (wheel y decreasing) */
    for (int a = 1; a < out->n; a++)
        for (int b = a; b > 0 && out->pt[b].y_wheel > out->pt[b - 1].y_wheel; b--) {
            dyn_contact_point t = out->pt[b];
            out->pt[b] = out->pt[b - 1];
            out->pt[b - 1] = t;
        }
    for (int k = 1; k < out->n; k++)
        if (out->pt[k].gap_mm < out->pt[out->primary].gap_mm) out->primary = k;
    if (out->n == 0)
        return dyn_error_set(DYN_ENUMERIC, NULL, 0, "no contact point on the %s wheel within %.3g mm (y = %.3f mm)",
                             side ? "right" : "left", gap_max, pose->y_mm);
    return 0;
}

int dyn_contact_rigid(const dyn_contact_geom *g, double y_mm, double yaw, double gap_max,
                      dyn_wheelset_pose *pose, dyn_contact_side sides[2])
{
    /* A vertical shift of the wheelset changes every gap by exactly the shift, so the two contact
     * conditions reduce to one equation in the roll: h(roll) = gap_left - gap_right = 0 at any fixed
     * height. h is continuous (a minimum of continuous functions) and increases with the roll (the
     * right wheel goes down); Newton steps from the contact points' derivatives, safeguarded by
     * bisection inside a bracket, converge even where a contact point jumps. */
    dyn_wheelset_pose p = {y_mm, -g->track.r0_mm, 0.0, yaw};
    double gl, gr, dl, dr;
    int rc;
    double a = NAN, b = NAN; /* bracket: h(a) < 0 < h(b) */
    double h = 0;
    for (int it = 0; it < 200; it++) {
        if ((rc = min_gap_arm(g, &p, 0, &gl, &dl)) || (rc = min_gap_arm(g, &p, 1, &gr, &dr))) return rc;
        h = gl - gr;
        if (fabs(h) < 1e-9) break;
        if (h < 0) a = p.roll_rad;
        else b = p.roll_rad;
        double dh = dl - dr, next = dh > 0 ? p.roll_rad - h / dh : NAN;
        if (!isnan(a) && !isnan(b)) {
            if (fabs(b - a) < 1e-13) break;
            if (!(next > fmin(a, b) && next < fmax(a, b))) next = 0.5 * (a + b);
        } else if (!(fabs(next - p.roll_rad) <= 0.01)) {
            next = p.roll_rad + (h < 0 ? 0.01 : -0.01); /* search for the bracket */
        }
        p.roll_rad = next;
        if (it == 199)
            return dyn_error_set(DYN_ENUMERIC, NULL, 0, "rigid contact did not converge at y = %.3f mm (gaps %.3g, %.3g)",
                                 y_mm, gl, gr);
    }
    p.z_axle_mm += 0.5 * (gl + gr); /* both gaps to ~0 (they differ by |h| < 1e-9) */
    *pose = p;
    if (sides) {
        if ((rc = dyn_contact_side_points(g, &p, 0, gap_max, &sides[0]))) return rc;
        if ((rc = dyn_contact_side_points(g, &p, 1, gap_max, &sides[1]))) return rc;
    }
    return 0;
}

int dyn_contact_level(const dyn_contact_geom *g, double y_mm, double yaw, double gap_max, dyn_wheelset_pose *pose,
                      dyn_contact_side sides[2])
{
    double zsum = 0;
    for (int side = 0; side < 2; side++) {
        dyn_wheelset_pose p = {y_mm, -g->track.r0_mm, 0.0, yaw};
        double gap;
        int rc = dyn_contact_min_gap(g, &p, side, &gap);
        if (rc) return rc;
        p.z_axle_mm += gap;
        zsum += p.z_axle_mm;
        if (sides && (rc = dyn_contact_side_points(g, &p, side, gap_max, &sides[side]))) return rc;
    }
    pose->y_mm = y_mm, pose->yaw_rad = yaw, pose->roll_rad = 0.0, pose->z_axle_mm = 0.5 * zsum;
    return 0;
}

/* ---- private interface for wheel_contact.c (contact_impl.h) ---- */
size_t dyn_contact_nsamples(const dyn_contact_geom *g, int side) { return g->ws[side].n; }
const double *dyn_contact_sample_s(const dyn_contact_geom *g, int side) { return g->ws[side].s; }

void dyn_contact_scan(const dyn_contact_geom *g, const dyn_wheelset_pose *pose, int side, double *gaps)
{
    ws_frame f;
    make_frame(pose, &f);
    rail_map m = make_rail_map(g, side);
    scan_gaps(g, &f, &m, side, gaps);
}

void dyn_contact_refine_point(const dyn_contact_geom *g, const dyn_wheelset_pose *pose, int side, double s_lo,
                              double s_hi, dyn_contact_point *out)
{
    ws_frame f;
    make_frame(pose, &f);
    rail_map m = make_rail_map(g, side);
    spline_hints h = NO_HINTS;
    double s = refine_min(g, &f, &m, side, s_lo, s_hi, &h);
    fill_point(g, &f, &m, side, s, &h, out);
}

/* ---- gap field (see dyn/contact.h) ---- */
#define GAP_FIELD_WINDOW_MM 3.0
#define DYN_GAP_FIELD_MIN_HALF_W (WHEEL_STEP_MM) /* below ~3 samples the zone width is not resolved */
struct dyn_gap_field {
    const dyn_contact_geom *g;
    double y0, dy;
    size_t ny;
    size_t ns[2];
    double *g0[2]; /* [ny][ns] gaps of the level wheelset at z_axle = -r0 */
    size_t g0_bytes[2]; /* their allocation (dyn_big_array_alloc) */
    size_t *win[2]; /* [ny][2] samples [lo, hi) that can touch: gap within WINDOW_MM of the row's minimum */
    double *u[2];  /* signed lateral arm of each wheel sample, mm */
    double *vk[2]; /* response of each sample's stored gap to the pose's vertical terms: 1, or on a
                    * steep sample cos a / cos a_c (its normal gap moves by cos a per mm) */
    double *ca[2]; /* steep_cos of each sample's slope: its normal approach per unit of stored gap
                    * (the strips' and the zones' strip shares use it for every overlapping sample) */
    double *ds[2]; /* arc length each sample stands for (half the distance of its neighbours), the
                    * strip law's strip width (emit_zone, dyn_gap_field_strips) */
    /* Blocks of GAP_FIELD_BLOCK samples, so that dyn_gap_field_zones can skip those that cannot
     * touch: each row's smallest stored gap in the block, and the block's range of arms u. */
    size_t nblk[2];
    double *bmin[2];        /* [ny][nblk] */
    double *bu_lo[2], *bu_hi[2]; /* [nblk] */
};
#define GAP_FIELD_BLOCK 16
/* A zone's width counts a stretch of the gap fully from ZONE_RAMP x the virtual penetration below
 * the cut on (emit_zone); a parabola's width is then ZONE_RAMP_PARABOLA of its true one:
 * x0 + ((1 - x0) - (1 - x0^3) / 3) / ZONE_RAMP with x0 = sqrt(1 - ZONE_RAMP). 0.1: the smallest
 * change of the widths (flat zones 2.6 % wider) that makes the load continuous; 0.5 changed the
 * worn-wheel outcomes beyond the tests' bounds (docs/theory.md §8.1). */
#define ZONE_RAMP 0.1
#define ZONE_RAMP_PARABOLA 0.9745668783635838

/* Steep wheel samples (a worn flange wall). Beside a vertical gauge face a wall sample has no rail
 * below it, and one row further it is over the gauge corner with millimetres of vertical overlap:
 * the vertical gap jumps, and the zone's load with it. On samples steeper than STEEP_DEG the field
 * therefore holds the gap along the wheel's normal, n (to the rail's gauge side, the table ft), as an
 * equivalent vertical gap n / cos a_c, a_c = min(a, STEEP_CAP_DEG); a zone whose deepest sample is
 * steep converts back with the same a_c (steep_cos), so its normal approach is n. The cap keeps
 * 1 / cos a_c <= 11.5: on a wall that turns vertical the neighbouring samples' 1 / cos a would
 * differ by orders of magnitude and the 3-point parabola through them would not be a depth. It costs
 * accuracy only in the response to vertical motion, cos a_c instead of cos a (both small).
 * Below STEEP_DEG (flange root, tread) the vertical gap is kept: there it is continuous. */
#define STEEP_DEG 75.0
#define STEEP_CAP_DEG 85.0
#define STEEP_DF 3.7320508 /* tan STEEP_DEG */
static int is_steep(double dF) { return fabs(dF) > STEEP_DF; }
static double cos_of_slope(double dF) { return 1.0 / sqrt(1.0 + dF * dF); } /* cos a, tan a = dF */
static double steep_cos(double dF)
{
    return fmax(cos_of_slope(dF), 0.08715574 /* cos STEEP_CAP_DEG */);
}

/* Signed distance from a wheel point (rail coordinates yr, zr) along the unit direction (dy, dz),
 * dy > 0 (toward the field side), to the rail's gauge side; HUGE_VAL where there is none. The
 * fixed-point iteration contracts by |dy_face/dz| dz / dy: fast where the rail is nearly parallel
 * to the wheel, i.e. wherever the two can touch. */
static double normal_gap(const rail_table *ft, double yr, double zr, double dy, double dz)
{
    double yf = rail_table_at(ft, zr, NULL);
    if (yf == HUGE_VAL) return HUGE_VAL;
    double t = (yf - yr) / dy;
    for (int it = 0; it < 4; it++) {
        yf = rail_table_at(ft, zr + t * dz, NULL);
        if (yf == HUGE_VAL) break;
        t = (yf - yr) / dy;
    }
    return t;
}

static void steep_gaps(const dyn_contact_geom *g, const ws_frame *f, const rail_map *m, int side, double *gaps)
{
    const wheel_samples *w = &g->ws[side];
    double P[3], Q[3];
    for (size_t i = 0; i < w->n; i++) {
        double df = w->dF[i];
        if (!is_steep(df)) continue;
        /* the wheel point and one 1 mm out along its normal (-dF, 1) / |.| (toward larger radius) */
        double nrm = sqrt(1.0 + df * df);
        locus_point(g, f, side, w->S[i], w->F[i], df, P);
        locus_point(g, f, side, w->S[i] - df / nrm, w->F[i] + 1.0 / nrm, df, Q);
        double yr, zr, yq, zq;
        track_to_rail(m, P[1], P[2], &yr, &zr);
        track_to_rail(m, Q[1], Q[2], &yq, &zq);
        double n = (yq - yr > 0) ? normal_gap(&g->ft[side], yr, zr, yq - yr, zq - zr) : HUGE_VAL;
        gaps[i] = n == HUGE_VAL ? HUGE_VAL : n / steep_cos(df);
    }
}

/* The largest vertical term a sample of block blk can see at the pose (before its vk <= 1): with a
 * stored gap above it (and above 0) no sample of the block overlaps. */
static double block_lift(const dyn_gap_field *f, int side, size_t blk, double dz, double roll, double rail_dz)
{
    double ul = f->bu_lo[side][blk] * roll, uh = f->bu_hi[side][blk] * roll;
    return dz - rail_dz + (ul > uh ? ul : uh);
}

/* Smallest and largest of v[i] over block b of GAP_FIELD_BLOCK samples (of n). */
static void block_range(const double *v, size_t n, size_t b, double *lo, double *hi)
{
    double l = HUGE_VAL, h = -HUGE_VAL;
    for (size_t i = b * GAP_FIELD_BLOCK; i < n && i < (b + 1) * GAP_FIELD_BLOCK; i++) {
        /* (not fmin / fmax, libm calls: the field's build does this for every sample of every row) */
        if (v[i] < l) l = v[i];
        if (v[i] > h) h = v[i];
    }
    *lo = l, *hi = h;
}

/* The gap arrays are large (about 9 MB per side on a 14 mm table) and fresh pages cost their faults
 * and the kernel's zeroing, most of a field's build: they come from big_array.c (huge pages, reused
 * from field to field). Each field writes every element, so a reused array gives the same field. */

int dyn_gap_field_create(dyn_gap_field **out, const dyn_contact_geom *g, double y_max, double dy)
{
    if (!out || !g || !(y_max > 0) || !(dy > 0)) return dyn_error_set(DYN_EINVAL, NULL, 0, "gap field: bad arguments");
    *out = NULL;
    dyn_gap_field *f = calloc(1, sizeof *f);
    if (!f) return dyn_error_set(DYN_ENOMEM, NULL, 0, "out of memory");
    f->g = g, f->dy = dy, f->y0 = -y_max;
    f->ny = (size_t)ceil(2 * y_max / dy) + 1;
    int rc = 0;
    for (int side = 0; side < 2 && rc == 0; side++) {
        const wheel_samples *w = &g->ws[side];
        f->ns[side] = w->n;
        f->g0[side] = dyn_big_array_alloc(f->ny * w->n * sizeof(double), &f->g0_bytes[side]);
        f->u[side] = malloc(w->n * sizeof(double));
        f->vk[side] = malloc(w->n * sizeof(double));
        f->ds[side] = malloc(w->n * sizeof(double));
        f->ca[side] = malloc(w->n * sizeof(double));
        f->win[side] = malloc(2 * f->ny * sizeof(size_t));
        size_t nb = f->nblk[side] = (w->n + GAP_FIELD_BLOCK - 1) / GAP_FIELD_BLOCK;
        f->bmin[side] = malloc(f->ny * (nb ? nb : 1) * sizeof(double));
        f->bu_lo[side] = malloc((nb ? nb : 1) * sizeof(double));
        f->bu_hi[side] = malloc((nb ? nb : 1) * sizeof(double));
        if (!f->g0[side] || !f->u[side] || !f->vk[side] || !f->ds[side] || !f->ca[side] || !f->win[side] || !f->bmin[side] || !f->bu_lo[side] ||
            !f->bu_hi[side]) {
            rc = dyn_error_set(DYN_ENOMEM, NULL, 0, "out of memory");
            break;
        }
        double sgn = side ? 1.0 : -1.0;
        for (size_t i = 0; i < w->n; i++) {
            double df = w->dF[i];
            f->u[side][i] = sgn * (0.5 * g->track.b2b_mm - g->track.flange_back_y_mm + w->S[i]);
            f->vk[side][i] = is_steep(df) ? cos_of_slope(df) / steep_cos(df) : 1.0;
            f->ca[side][i] = steep_cos(df);
            f->ds[side][i] = 0.5 * fabs(w->s[i + 1 < w->n ? i + 1 : i] - w->s[i > 0 ? i - 1 : i]);
        }
        for (size_t b = 0; b < nb; b++) block_range(f->u[side], w->n, b, &f->bu_lo[side][b], &f->bu_hi[side][b]);
        for (size_t k = 0; k < f->ny; k++) {
            dyn_wheelset_pose p = {f->y0 + (double)k * dy, -g->track.r0_mm, 0.0, 0.0};
            ws_frame fr;
            make_frame(&p, &fr);
            rail_map m = make_rail_map(g, side);
            const double *row = f->g0[side] + k * w->n;
            scan_gaps(g, &fr, &m, side, f->g0[side] + k * w->n);
            steep_gaps(g, &fr, &m, side, f->g0[side] + k * w->n);
            /* only samples near the row's lowest gap can touch: within the pose's vertical terms the
             * gap varies across the wheel by at most |S| * roll (< 1 mm for roll < 0.01 rad) */
            double gmin = HUGE_VAL;
            for (size_t i = 0; i < w->n; i++)
                if (row[i] < gmin) gmin = row[i];
            size_t lo = 0, hi = w->n;
            while (lo < w->n && !(row[lo] < gmin + GAP_FIELD_WINDOW_MM)) lo++;
            while (hi > lo && !(row[hi - 1] < gmin + GAP_FIELD_WINDOW_MM)) hi--;
            f->win[side][2 * k] = lo > 0 ? lo - 1 : 0;
            f->win[side][2 * k + 1] = hi < w->n ? hi + 1 : w->n;
            for (size_t b = 0; b < nb; b++) {
                double unused;
                block_range(row, w->n, b, &f->bmin[side][k * nb + b], &unused);
            }
        }
    }
    if (rc) {
        dyn_gap_field_free(f);
        return rc;
    }
    *out = f;
    return 0;
}

void dyn_gap_field_free(dyn_gap_field *f)
{
    if (!f) return;
    for (int s = 0; s < 2; s++) {
        dyn_big_array_free(f->g0[s], f->g0_bytes[s]), free(f->u[s]), free(f->vk[s]), free(f->ds[s]), free(f->ca[s]), free(f->win[s]);
        free(f->bmin[s]), free(f->bu_lo[s]), free(f->bu_hi[s]);
    }
    free(f);
}

/* What dyn_gap_field_zones needs to turn samples [lo, hi] of its gap window into one zone (the
 * wheelset frame and rail map of the pose are built once per call). */
typedef struct {
    const dyn_contact_geom *g;
    int side;
    double eps;
    const double *gap, *s_w, *dF, *ds_w, *ca_w; /* the window's gaps and wheel samples' arc length, slope,
                                                 * width and steep_cos */
    const size_t *iv_w;           /* and their spline intervals */
    size_t n;
    ws_frame fm;
    rail_map m;
} zone_ctx;

/* Mean over a stretch of min(1, max(0, h) / ramp), h linear from ha to hb: the weight of that
 * stretch in a zone's width (emit_zone). */
static double ramp_mean(double ha, double hb, double ramp)
{
    if (ha > hb) {
        double t = ha;
        ha = hb, hb = t;
    }
    /* piecewise linear in h: 0 below 0, h/ramp up to ramp, 1 above; integrate over [ha, hb] */
    /* (no fmin / fmax: libm calls in the zones' inner loop) */
    if (hb - ha < 1e-300) return ha <= 0 ? 0.0 : ha >= ramp ? 1.0 : ha / ramp;
    double lo = ha > 0 ? ha : 0.0, mid = hb < ramp ? hb : ramp, sum = 0;
    if (mid > lo) sum += (mid * mid - lo * lo) / (2 * ramp);
    if (hb > ramp) sum += hb - (ha > ramp ? ha : ramp);
    return sum / (hb - ha);
}

/* A segment [lo, hi] of the gap window, its weight and the sums that make it a zone (emit_zone). The
 * sums run over the samples in window order, so a segment that extends another of the same first
 * basin continues that one's sums instead of starting again (segment_extend, segment_finish): a run
 * of 8 groups of basins has 36 segments, and on worn treads their samples were summed 15 times. The
 * sums are the same to the bit as one pass over [lo, hi], because each is added to in the same order;
 * the only sample whose terms depend on the segment's end is its last one (no right neighbour), and
 * an inner basin's end is a local maximum of the gap, which is never a local minimum. */
typedef struct {
    size_t lo, hi, deep;
    double w;
    double depth, strip;     /* the deepest refined local minimum; the strip law's share */
    double cut_depth;        /* the depth the cut sums below were taken with (NAN: none yet) */
    size_t cut_hi;           /* the sums below cover [lo, cut_hi] (the stretch beyond cut_hi not yet) */
    double sw, ss, under;    /* Kik-Piotrowski weights below the cut, and the length under it */
} zone_segment;

static void segment_begin(zone_segment *z, size_t lo)
{
    *z = (zone_segment){.lo = lo, .hi = SIZE_MAX /* nothing summed yet */, .deep = lo, .cut_depth = NAN};
}

/* Depth: the deepest of the segment's local minima, each refined by the parabola through its sample
 * and the two neighbours, so the overlap varies smoothly with the pose instead of kinking whenever the
 * deepest sample changes (which would cripple the integrator's step size). The largest refined depth,
 * not the deepest sample's: where two basins' bottoms are level within the sampling a sharp and a flat
 * one differ in their refinement, and taking the deepest sample's made the depth jump by 0.6 um when
 * they swapped (test_gap_field, 0.7 mm waves). Extends the segment's depth and strip sums to hi. */
static void segment_extend(const zone_ctx *c, zone_segment *z, size_t hi)
{
    const double *gap = c->gap;
    size_t lo = z->lo;
    for (size_t q = z->hi == SIZE_MAX ? lo : z->hi + 1; q <= hi; q++) {
        double gq = gap[q];
        /* (also the zone's share of the strip law's load, below) */
        if (gq < 0) z->strip += c->ds_w[q] * c->ca_w[q] * -gq;
        if (gq == HUGE_VAL || (q > lo && gap[q - 1] < gq) || (q < hi && gap[q + 1] < gq)) continue;
        double d = -gq;
        if (q > 0 && q + 1 < c->n && gap[q - 1] != HUGE_VAL && gap[q + 1] != HUGE_VAL) {
            double c2 = gap[q + 1] - 2 * gq + gap[q - 1], c1 = gap[q + 1] - gap[q - 1];
            if (c2 > 0) d = -(gq - c1 * c1 / (8 * c2));
        }
        if (d > z->depth) z->depth = d, z->deep = q;
    }
    z->hi = hi;
}

/* Kik-Piotrowski centre of the virtual penetration eps*depth within the zone (sw, ss), and in the same
 * pass the zone's half-width (under). Lateral half-width of the virtual-penetration zone: half the
 * length under the cut, each stretch of it (the gap linear between samples) counted by how far it is
 * under: fully from ZONE_RAMP eps delta below the cut on, in proportion above that. Divided by what a
 * parabola g = B s^2 - delta gives (ZONE_RAMP_PARABOLA of its length), it is exact for a Hertzian zone
 * and a flat-bottomed conformal zone keeps (nearly) its length; unlike the plain length under the cut
 * it is continuous in the pose: on a conformal worn flange the gap is flat over millimetres, and when
 * the cut reached that flat the length jumped by all of it within 10 nm of lateral shift, B fell and
 * the flange load jumped by 25 kN (coach, R 400 m, the demo's 5 000 km wheels: the wheelset bounced
 * off the flange at every affordable solver step). Nor is it the span from the first to the last
 * sample under the cut (a shallower basin's bottom dipping below the cut would add the whole stretch
 * to it). Brings these sums to the segment's end; they start again when its depth has changed. */
static void segment_finish(const zone_ctx *c, zone_segment *z)
{
    const double *gap = c->gap, *s_w = c->s_w;
    double eps = c->eps, depth = z->depth;
    double cut = -(1.0 - eps) * depth, ramp = ZONE_RAMP * eps * depth;
    size_t q0 = z->cut_hi;
    int fresh = !(z->cut_depth == depth); /* (NAN before the first call) */
    if (fresh) z->sw = z->ss = z->under = 0, q0 = z->lo, z->cut_depth = depth;
    else if (q0 == z->hi) return;
    /* Each sum is added to in window order, as one pass would; when continuing, sample q0 has its
     * own terms already and only its stretch to q0 + 1 is new. (A segment lies within one run of
     * overlap, so none of its gaps is HUGE_VAL.) */
    double sw = z->sw, ss = z->ss, under = z->under;
    if (fresh && gap[q0] < cut) sw += cut - gap[q0], ss += (cut - gap[q0]) * s_w[q0];
    int stretches = ramp > 0;
    for (size_t q = q0; q < z->hi; q++) {
        double ga = gap[q], gb = gap[q + 1];
        if (gb < cut) sw += cut - gb, ss += (cut - gb) * s_w[q + 1];
        if (!stretches || (ga >= cut && gb >= cut)) continue;
        double ha = cut - ga, hb = cut - gb, ds = s_w[q + 1] - s_w[q];
        under += ha >= ramp && hb >= ramp ? ds : ds * ramp_mean(ha, hb, ramp); /* (most stretches: fully) */
    }
    z->sw = sw, z->ss = ss, z->under = under;
    z->cut_hi = z->hi;
}

static void emit_zone(const zone_ctx *c, const zone_segment *zs, dyn_gap_zone *zones, int *n_zones)
{
    const double *s_w = c->s_w;
    double eps = c->eps, depth = zs->depth, w = zs->w;
    size_t deep = zs->deep;
    if (!(depth > 0)) return;
    double sw = zs->sw, ss = zs->ss, under = zs->under, strip = zs->strip;
    double sref = sw > 0 ? ss / sw : s_w[deep];
    double half_w = 0.5 * under / ZONE_RAMP_PARABOLA;
    /* strip: the zone's share of the strip law's load (dyn_gap_field_strips, here on the rows' linear
     * interpolation): every overlapping sample, its arc length times its normal approach */
    dyn_gap_zone *z = &zones[(*n_zones)++];
    z->strip_mm2 = strip;
    /* The wheel spline's interval is looked up from a hint: that of the segment's last sample at or
     * below sref (bisection), which is within a knot or two of sref's own. The deepest sample's
     * can be millimetres away on a wide worn zone, and then the lookup fell back to a binary search
     * of the whole profile. (Either way the lookup finds the same interval.) */
    size_t qa = zs->lo, qb = zs->hi;
    while (qb - qa > 1) {
        size_t mid = qa + (qb - qa) / 2;
        if (s_w[mid] <= sref) qa = mid;
        else qb = mid;
    }
    if (s_w[qb] <= sref) qa = qb;
    spline_hints h = {c->iv_w[qa], SIZE_MAX};
    fill_point(c->g, &c->fm, &c->m, c->side, sref, &h, &z->geo);
    /* normal approach; on a steep deepest sample the field held n / steep_cos: undo that, and give
     * the vertical overlap that the rail point's angle turns into n */
    double cd = cos(z->geo.contact_angle_rad), dn = depth * cd;
    if (is_steep(c->dF[deep])) {
        dn = depth * steep_cos(c->dF[deep]);
        depth = dn / fmax(cd, 1e-6);
    }
    z->overlap_mm = depth;
    z->geo.gap_mm = -depth;
    z->weight = w;
    /* Lateral relative curvature from the zone itself: a parabola g = B y^2 - delta gives the
     * virtual zone half-width sqrt(eps delta / B), so B = eps delta / w^2 reproduces B for a
     * Hertzian zone and follows the real gap shape of a nearly conformal one, where the profile
     * curvatures nearly cancel. It replaces the point's curvature once the zone is resolved by
     * the wheel sampling (blended in between): the point's B jumps where the profiles' arcs meet,
     * and in a conformal flange-root zone (metro, R = 100 m) those jumps made the patch width and
     * the load flip from sample to sample (b 5.4 <-> 2 mm) and the integrator chatter. */
    if (eps > 0 && half_w > 2 * DYN_GAP_FIELD_MIN_HALF_W) {
        double B_zone = eps * dn / (half_w * half_w);
        double t = fmin(1.0, (half_w - 2 * DYN_GAP_FIELD_MIN_HALF_W) / (2 * DYN_GAP_FIELD_MIN_HALF_W));
        z->geo.B = (1 - t) * z->geo.B + t * B_zone;
    }
}

/* k-th smallest (1-based) of v[0..n-1], n <= DYN_GAP_FIELD_MAX_RUN_BASINS (insertion sort of a copy) */
static double kth_smallest(const double *v, int n, int k)
{
    double sorted[DYN_GAP_FIELD_MAX_RUN_BASINS];
    for (int a = 0; a < n; a++) {
        int b = a;
        for (; b > 0 && sorted[b - 1] > v[a]; b--) sorted[b] = sorted[b - 1];
        sorted[b] = v[a];
    }
    return sorted[k - 1];
}

/* heaviest first; equal weights in window order (deterministic) */
static int heavier_segment(const void *a, const void *b)
{
    const zone_segment *x = a, *y = b;
    if (x->w != y->w) return x->w > y->w ? -1 : 1;
    return x->lo < y->lo ? -1 : x->lo > y->lo ? 1 : (x->hi < y->hi ? -1 : x->hi > y->hi);
}

/* The pose's place in the gap field: row k and the fraction fr toward row k + 1 of the lateral shift
 * of the wheel's lowest point (y - r0 roll), the axle's drop dz from the level pose, and the window
 * [w0, w1) of samples that can touch in either row; DYN_EINVAL outside the field. */
static int field_window(const dyn_gap_field *f, int side, double y, double z_axle, double roll, size_t *k_out,
                        double *fr, double *dz, size_t *w0_out, size_t *w1_out)
{
    double r0 = f->g->track.r0_mm, ye = y - r0 * roll;
    double t = (ye - f->y0) / f->dy;
    if (!(t >= 0) || t > (double)(f->ny - 1))
        return dyn_error_set(DYN_EINVAL, NULL, 0, "lateral shift %.2f mm outside the gap field (+-%.1f mm)", ye, -f->y0);
    size_t k = (size_t)t;
    if (k >= f->ny - 1) k = f->ny - 2;
    *fr = t - (double)k, *dz = z_axle + r0;
    size_t w0 = f->win[side][2 * k], w1 = f->win[side][2 * k + 3];
    if (f->win[side][2 * k + 2] < w0) w0 = f->win[side][2 * k + 2];
    if (f->win[side][2 * k + 1] > w1) w1 = f->win[side][2 * k + 1];
    *k_out = k, *w0_out = w0, *w1_out = w1;
    return 0;
}

/* A window sample's gap at the pose: the rows' stored gaps ga, gb interpolated at fr, less its
 * vertical terms; HUGE_VAL where either row has no rail. */
static inline double window_gap(double ga, double gb, double fr, double vk, double u, double dz, double roll,
                                double rail_dz)
{
    return (ga == HUGE_VAL || gb == HUGE_VAL) ? HUGE_VAL : ga + fr * (gb - ga) - vk * (dz + u * roll - rail_dz);
}

int dyn_gap_field_zones(const dyn_gap_field *f, int side, double y, double z_axle, double roll, double rail_dz,
                        double eps, double prom_mm, dyn_gap_zone *zones, int max_zones, int *n_zones)
{
    const dyn_contact_geom *g = f->g;
    *n_zones = 0;
    size_t k, w0, w1;
    double fr, dz;
    int rc0 = field_window(f, side, y, z_axle, roll, &k, &fr, &dz, &w0, &w1);
    if (rc0) return rc0;
    size_t ntot = f->ns[side];
    size_t n = w1 - w0; /* work on the window of the two rows only */
    const double *a = f->g0[side] + k * ntot + w0, *b = a + ntot, *u = f->u[side] + w0, *vk = f->vk[side] + w0;
    const double *s_w = g->ws[side].s + w0, *dF = g->ws[side].dF + w0;
    enum { STACK_N = 4096 };
    double stack[STACK_N], *gap = n <= STACK_N ? stack : malloc(n * sizeof *gap);
    unsigned char clear_stack[STACK_N / GAP_FIELD_BLOCK + 2]; /* per block: cannot overlap (below) */
    unsigned char *clear = n <= STACK_N ? clear_stack : malloc(n / GAP_FIELD_BLOCK + 2);
    if (!gap || !clear) {
        if (gap != stack) free(gap);
        if (clear != clear_stack) free(clear);
        return dyn_error_set(DYN_ENOMEM, NULL, 0, "out of memory");
    }
    /* The gaps, block by block. A block whose smallest stored gap (of either row: the interpolated
     * gap is not below both) exceeds the largest vertical term it can see (vk <= 1) cannot overlap:
     * only its end samples, which a neighbouring run's zone may read, are computed, and the search
     * for runs passes over the rest. (Most of the window is tread clear of the rail; the results
     * are the same to the bit.) */
    const size_t nblk = f->nblk[side], b0 = w0 / GAP_FIELD_BLOCK;
    const double *bmin_a = f->bmin[side] + k * nblk, *bmin_b = bmin_a + nblk;
    for (size_t i = 0; i < n;) {
        size_t blk = (w0 + i) / GAP_FIELD_BLOCK, end = (blk + 1) * GAP_FIELD_BLOCK - w0;
        if (end > n) end = n;
        double ma = bmin_a[blk], mb = bmin_b[blk], low = ma < mb ? ma : mb;
        double lift = block_lift(f, side, blk, dz, roll, rail_dz);
        int skip = clear[blk - b0] = end - i > 2 && low - (lift > 0 ? lift : 0.0) > 1e-9;
        if (skip) { /* the end samples only */
            gap[i] = window_gap(a[i], b[i], fr, vk[i], u[i], dz, roll, rail_dz);
            gap[end - 1] = window_gap(a[end - 1], b[end - 1], fr, vk[end - 1], u[end - 1], dz, roll, rail_dz);
        } else {
            for (size_t q = i; q < end; q++) gap[q] = window_gap(a[q], b[q], fr, vk[q], u[q], dz, roll, rail_dz);
        }
        i = end;
    }
    /* runs of overlap, each split at its interior local maxima into basins */
    zone_ctx zc = {.g = g, .side = side, .eps = eps, .gap = gap, .s_w = s_w, .dF = dF, .ds_w = f->ds[side] + w0, .ca_w = f->ca[side] + w0,
                   .iv_w = g->ws[side].iv + w0,
                   .n = n, .m = make_rail_map(g, side)};
    dyn_wheelset_pose pose = {y, z_axle, roll, 0.0};
    make_frame(&pose, &zc.fm);
    zc.m.dz += rail_dz; /* the rail moved down by rail_dz */
    /* every segment of every run first; zones are made from them at the end */
    enum { MAX_SEGMENTS = 4 * DYN_GAP_FIELD_MAX_ZONES };
    zone_segment seg[MAX_SEGMENTS];
    int nseg = 0;
    size_t i = 0;
    while (i < n && nseg < MAX_SEGMENTS) {
        if (!(gap[i] < 0)) {
            size_t blk = (w0 + i) / GAP_FIELD_BLOCK, last = (blk + 1) * GAP_FIELD_BLOCK - w0 - 1;
            i = clear[blk - b0] && last > i ? last : i + 1; /* (a clear block's last sample is computed) */
            continue;
        }
        size_t j = i;
        while (j < n && gap[j] < 0) j++;
        /* every basin of the run first (up to MAX_RUN_BASINS; beyond that the rest joins the last) */
        enum { MAXB = DYN_GAP_FIELD_MAX_BASINS, MAXR = DYN_GAP_FIELD_MAX_RUN_BASINS };
        size_t blo[MAXR], bhi[MAXR];
        double bdepth[MAXR]; /* each basin's deepest sample overlap */
        int nb = 0;
        for (size_t lo = i; lo < j && nb < MAXR;) {
            size_t hi = lo + 1; /* basin [lo, hi]: up to the next local maximum or the run's end */
            while (hi < j && !(gap[hi] > gap[hi - 1] && (hi + 1 >= j || gap[hi] >= gap[hi + 1]))) hi++;
            if (hi >= j || nb == MAXR - 1) hi = j - 1;
            double d = 0;
            for (size_t q = lo; q <= hi; q++)
                if (-gap[q] > d) d = -gap[q]; /* (not fmax: a libm call in this hot loop) */
            blo[nb] = lo, bhi[nb] = hi, bdepth[nb] = d, nb++;
            if (hi >= j - 1) break;
            lo = hi;
        }
        /* Separation of neighbouring basins: beta = prominence of the saddle between them (the
         * shallower basin's depth above it) / prom_mm, clamped to [0, 1]. The run's zones are the
         * expected zones of a random choice, saddle by saddle, between "split here" (probability
         * beta) and "one zone across" (1 - beta): segment [a..b] of consecutive basins is a zone of
         * weight (beta left of a) x (beta right of b) x product of (1 - beta) inside, with the depth
         * and the Kik-Piotrowski centre of the whole segment. A prominent saddle (beta 1) gives the
         * basins as separate zones of full weight, a vanishing one (beta 0) one zone across; every
         * weight is continuous in the pose, and symmetric in the two basins, so neither a split nor
         * two basins swapping as the deepest makes the load jump. (Rules that gave the deepest basin
         * of a run full weight switched at such a swap; on nearly conformal treads two basins 9 mm
         * apart swap constantly, CVODE chattered and, at high flange friction, a trailing wheelset's
         * load ran away: coach, R = 400 m, mu 0.475/0.56, 2.8 MN.) */
        double prom[MAXR], beta[MAXR];
        for (int kb = 0; kb + 1 < nb; kb++) prom[kb] = fmin(bdepth[kb], bdepth[kb + 1]) + gap[bhi[kb]];
        /* A crowded run (more basins than MAXB: the undulations of a worn tread) keeps room by
         * measuring every saddle's prominence from the (nb - MAXB)-th smallest, t0: the nb - MAXB
         * least prominent saddles get beta 0 (one zone across) and at most MAXB groups of basins
         * remain. t0, an order statistic of prominences that vary continuously, is continuous in the
         * pose, and so is every beta; t0 is 0 while the run has room, which leaves such runs as they
         * were. (Before, the basins beyond the 8th joined the last, and a ripple's local maximum
         * appearing anywhere in the run moved that boundary: 0.11 % of the load within 0.1 um of
         * shift with 0.7 mm waves in test_gap_field, -540 N on a worn tread of the demo.) */
        double t0 = nb > MAXB ? kth_smallest(prom, nb - 1, nb - MAXB) : 0.0;
        for (int kb = 0; kb + 1 < nb; kb++) {
            double s_prom = prom[kb] - t0;
            beta[kb] = prom_mm > 0 ? fmin(1.0, fmax(0.0, s_prom / prom_mm)) : (nb > MAXB && s_prom <= 0 ? 0.0 : 1.0);
        }
        if (nb > MAXB) { /* join the basins across saddles of beta 0 (the segments are the same) */
            int m = 0;
            for (int kb = 0; kb < nb; kb++) {
                if (m > 0 && beta[kb - 1] == 0) {
                    bhi[m - 1] = bhi[kb];
                    if (bdepth[kb] > bdepth[m - 1]) bdepth[m - 1] = bdepth[kb];
                } else {
                    if (kb > 0) beta[m - 1] = beta[kb - 1];
                    blo[m] = blo[kb], bhi[m] = bhi[kb], bdepth[m] = bdepth[kb], m++;
                }
            }
            nb = m;
        }
        for (int first = 0; first < nb; first++) {
            double w_left = first == 0 ? 1.0 : beta[first - 1];
            zone_segment run; /* [blo[first], bhi[last]], extended basin by basin */
            segment_begin(&run, blo[first]);
            for (int last = first; last < nb && w_left > 0 && nseg < MAX_SEGMENTS; last++) {
                double w = w_left * (last == nb - 1 ? 1.0 : beta[last]);
                segment_extend(&zc, &run, bhi[last]);
                if (w > 1e-9) {
                    if (run.depth > 0) segment_finish(&zc, &run);
                    seg[nseg] = run, seg[nseg++].w = w;
                }
                if (last + 1 < nb) w_left *= 1.0 - beta[last];
            }
        }
        i = j;
    }
    /* More segments than room: leave out the lightest. (Cutting the list at the room instead dropped
     * whichever segments came last: on a worn tread the whole-run zone, hundreds of kN, came and went
     * as the flange run split, and a wheelset was thrown off its rails.) */
    if (nseg > max_zones) {
        qsort(seg, (size_t)nseg, sizeof seg[0], heavier_segment);
        nseg = max_zones;
    }
    for (int q = 0; q < nseg; q++) emit_zone(&zc, &seg[q], zones, n_zones);
    if (gap != stack) free(gap);
    if (clear != clear_stack) free(clear);
    return 0;
}

/* The strip law (dyn/contact.h). Each sample's stored gap is its vertical overlap, or on a steep
 * sample its normal one over cos a_c (steep_cos): either way the normal approach is cos a_c times
 * it, so U_q = 1/2 c ds cos^2 a_c overlap^2. The rows are joined by the cubic Hermite curve with
 * central-difference slopes (Catmull-Rom; linear next to the field's ends or a sample without rail),
 * whose slope in y is continuous: with linear rows the lateral force would jump at every row. */
int dyn_gap_field_strips(const dyn_gap_field *f, int side, double y, double z_axle, double roll, double rail_dz,
                         double c, double *Qy, double *Qz, double *Qroll, double *U)
{
    const dyn_contact_geom *g = f->g;
    *Qy = *Qz = *Qroll = *U = 0;
    size_t k, w0, w1;
    double fr, dz;
    int rc0 = field_window(f, side, y, z_axle, roll, &k, &fr, &dz, &w0, &w1);
    if (rc0) return rc0;
    double r0 = g->track.r0_mm;
    size_t ntot = f->ns[side];
    const double *g1 = f->g0[side] + k * ntot, *g2 = g1 + ntot;
    const double *g0 = k > 0 ? g1 - ntot : NULL, *g3 = k + 2 < f->ny ? g2 + ntot : NULL;
    const double *u = f->u[side], *vk = f->vk[side];
    /* Hermite basis and its derivative in fr */
    double h00 = (1 + 2 * fr) * (1 - fr) * (1 - fr), h10 = fr * (1 - fr) * (1 - fr), h01 = fr * fr * (3 - 2 * fr),
           h11 = fr * fr * (fr - 1);
    double d00 = 6 * fr * fr - 6 * fr, d10 = 3 * fr * fr - 4 * fr + 1, d01 = -d00, d11 = 3 * fr * fr - 2 * fr;
    double qy = 0, qz = 0, qr = 0, uu = 0;
    const size_t nblk = f->nblk[side];
    const double *bmin_1 = f->bmin[side] + k * nblk, *bmin_2 = bmin_1 + nblk;
    for (size_t q = w0; q < w1; q++) {
        if (q % GAP_FIELD_BLOCK == 0) { /* a block whose every chord gap exceeds 0.05 mm (below) */
            size_t blk = q / GAP_FIELD_BLOCK;
            double low = fmin(bmin_1[blk], bmin_2[blk]), lift = block_lift(f, side, blk, dz, roll, rail_dz);
            if (low - (lift > 0 ? lift : 0.0) > 0.05) {
                q += GAP_FIELD_BLOCK - 1;
                continue;
            }
        }
        double p1 = g1[q], p2 = g2[q];
        if (p1 == HUGE_VAL || p2 == HUGE_VAL) continue;
        double lift = vk[q] * (dz + u[q] * roll - rail_dz);
        /* far from contact: the cubic departs from the chord by a few micrometres at most */
        if (p1 + fr * (p2 - p1) - lift > 0.05) continue;
        double p0 = g0 ? g0[q] : HUGE_VAL, p3 = g3 ? g3[q] : HUGE_VAL, gv, gt;
        if (p0 != HUGE_VAL && p3 != HUGE_VAL) {
            double m1 = 0.5 * (p2 - p0), m2 = 0.5 * (p3 - p1);
            gv = h00 * p1 + h10 * m1 + h01 * p2 + h11 * m2;
            gt = d00 * p1 + d10 * m1 + d01 * p2 + d11 * m2;
        } else {
            gv = p1 + fr * (p2 - p1), gt = p2 - p1;
        }
        double overlap = lift - gv;
        if (!(overlap > 0)) continue;
        double ca = f->ca[side][q], kq = c * f->ds[side][q] * ca * ca, fq = kq * overlap, gy = gt / f->dy;
        uu += 0.5 * fq * overlap;
        /* d gap / d(y, z, roll) = (gy, -vk, -r0 gy - vk u); the force is fq times it */
        qy += fq * gy;
        qz -= fq * vk[q];
        qr -= fq * (r0 * gy + vk[q] * u[q]);
    }
    *Qy = qy, *Qz = qz, *Qroll = qr, *U = uu;
    return 0;
}
