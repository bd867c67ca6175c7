/* Profile model: validated polyline + natural cubic spline in chord length (see dyn/profile.h). */
#include "dyn/profile.h"

#include "dyn/error.h"
#include "spline.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

#ifndef M_PI
#define M_PI 3.14159265358979323846
#endif

struct dyn_profile {
    dyn_profile_kind kind;
    size_t n;
    double *y, *z, *s;  /* points and chord-length parameter */
    double *my, *mz;    /* spline second derivatives d2y/ds2, d2z/ds2 at the points */
    char source[256];
};

#define DUP_EPS_MM 1e-9
#define MAX_TURN_COS (-0.8660254037844386) /* cos(150 deg): sharper turns mean the line doubles back */

static const char *src_name(const char *source) { return source && *source ? source : "profile"; }

/* Do segments p1-p2 and q1-q2 properly intersect (touching at shared end points excluded)? */
static int segments_cross(double ay, double az, double by, double bz, double cy, double cz, double dy,
                          double dz)
{
    double d1 = (by - ay) * (cz - az) - (bz - az) * (cy - ay);
    double d2 = (by - ay) * (dz - az) - (bz - az) * (dy - ay);
    double d3 = (dy - cy) * (az - cz) - (dz - cz) * (ay - cy);
    double d4 = (dy - cy) * (bz - cz) - (dz - cz) * (by - cy);
    return ((d1 > 0 && d2 < 0) || (d1 < 0 && d2 > 0)) && ((d3 > 0 && d4 < 0) || (d3 < 0 && d4 > 0));
}

typedef struct {
    double lo, hi;
    size_t i;
} seg_span;

static int span_cmp(const void *a, const void *b)
{
    const seg_span *x = a, *y = b;
    return (x->lo > y->lo) - (x->lo < y->lo);
}

/* Sweep over y: only segments whose y ranges overlap are tested against each other. */
static int find_self_intersection(const double *y, const double *z, size_t n, size_t *ia, size_t *ib)
{
    size_t m = n - 1;
    seg_span *sp = malloc(m * sizeof *sp);
    if (!sp) return -1;
    for (size_t i = 0; i < m; i++) {
        sp[i].lo = fmin(y[i], y[i + 1]);
        sp[i].hi = fmax(y[i], y[i + 1]);
        sp[i].i = i;
    }
    qsort(sp, m, sizeof *sp, span_cmp);
    int found = 0;
    for (size_t k = 0; k < m && !found; k++) {
        for (size_t l = k + 1; l < m && sp[l].lo <= sp[k].hi; l++) {
            size_t i = sp[k].i, j = sp[l].i;
            if (i + 1 == j || j + 1 == i) continue; /* neighbours share a point */
            if (segments_cross(y[i], z[i], y[i + 1], z[i + 1], y[j], z[j], y[j + 1], z[j + 1])) {
                *ia = i < j ? i : j;
                *ib = i < j ? j : i;
                found = 1;
                break;
            }
        }
    }
    free(sp);
    return found;
}

/* Validates and stores points (already copied into py/pz of length n); takes ownership. */
static int install_points(dyn_profile *p, double *py, double *pz, size_t n)
{
    const char *name = src_name(p->source);
    for (size_t i = 0; i < n; i++)
        if (!isfinite(py[i]) || !isfinite(pz[i])) {
            free(py), free(pz);
            return dyn_error_set(DYN_EINPUT, name, 0, "point %zu is not a finite number", i + 1);
        }
    /* drop consecutive duplicates */
    size_t m = 0;
    for (size_t i = 0; i < n; i++) {
        if (m > 0 && hypot(py[i] - py[m - 1], pz[i] - pz[m - 1]) < DUP_EPS_MM) continue;
        py[m] = py[i], pz[m] = pz[i], m++;
    }
    n = m;
    if (n < 3) {
        free(py), free(pz);
        return dyn_error_set(DYN_EINPUT, name, 0, "a profile needs at least 3 distinct points, got %zu", n);
    }
    if (py[0] > py[n - 1]) /* canonical order: track-centre side first */
        for (size_t i = 0, j = n - 1; i < j; i++, j--) {
            double t = py[i]; py[i] = py[j]; py[j] = t;
            t = pz[i]; pz[i] = pz[j]; pz[j] = t;
        }
    double *s = malloc(n * sizeof *s), *my = malloc(n * sizeof *my), *mz = malloc(n * sizeof *mz);
    double *work = malloc(n * sizeof *work);
    if (!s || !my || !mz || !work) {
        free(py), free(pz), free(s), free(my), free(mz), free(work);
        return dyn_error_set(DYN_ENOMEM, name, 0, "out of memory for %zu points", n);
    }
    s[0] = 0.0;
    for (size_t i = 1; i < n; i++) s[i] = s[i - 1] + hypot(py[i] - py[i - 1], pz[i] - pz[i - 1]);
    int rc = 0;
    double len = s[n - 1];
    if (!(len >= DYN_PROFILE_MIN_LENGTH_MM && len <= DYN_PROFILE_MAX_LENGTH_MM)) {
        rc = dyn_error_set(DYN_EINPUT, name, 0,
                           "profile length %.4g mm is outside %.0f..%.0f mm (coordinates must be in mm)",
                           len, DYN_PROFILE_MIN_LENGTH_MM, DYN_PROFILE_MAX_LENGTH_MM);
    }
    for (size_t i = 1; rc == 0 && i + 1 < n; i++) {
        double ay = py[i] - py[i - 1], az = pz[i] - pz[i - 1], by = py[i + 1] - py[i], bz = pz[i + 1] - pz[i];
        double c = (ay * by + az * bz) / (hypot(ay, az) * hypot(by, bz));
        if (c < MAX_TURN_COS)
            rc = dyn_error_set(DYN_EINPUT, name, 0,
                               "points %zu..%zu double back (turn of %.0f deg): points must run from the "
                               "track-centre side to the field side without reversing",
                               i, i + 2, acos(fmax(-1.0, c)) * 180.0 / M_PI);
    }
    size_t ia = 0, ib = 0;
    if (rc == 0) {
        int f = find_self_intersection(py, pz, n, &ia, &ib);
        if (f < 0) rc = dyn_error_set(DYN_ENOMEM, name, 0, "out of memory");
        else if (f > 0)
            rc = dyn_error_set(DYN_EINPUT, name, 0,
                               "the profile intersects itself (segment %zu-%zu crosses segment %zu-%zu)",
                               ia + 1, ia + 2, ib + 1, ib + 2);
    }
    if (rc) {
        free(py), free(pz), free(s), free(my), free(mz), free(work);
        return rc;
    }
    /* end slopes from the parabola through the three end points: a natural spline would bend a
     * circular crown wrongly at the ends */
    dyn_spline_second_derivatives(s, py, n, DYN_SPLINE_END_PARABOLA, my, work);
    dyn_spline_second_derivatives(s, pz, n, DYN_SPLINE_END_PARABOLA, mz, work);
    free(work);
    free(p->y), free(p->z), free(p->s), free(p->my), free(p->mz);
    p->y = py, p->z = pz, p->s = s, p->my = my, p->mz = mz, p->n = n;
    return 0;
}

static int copy_arrays(const double *y, const double *z, size_t n, double **py, double **pz)
{
    *py = malloc((n ? n : 1) * sizeof **py);
    *pz = malloc((n ? n : 1) * sizeof **pz);
    if (!*py || !*pz) {
        free(*py), free(*pz);
        return dyn_error_set(DYN_ENOMEM, NULL, 0, "out of memory for %zu points", n);
    }
    if (n) {
        memcpy(*py, y, n * sizeof *y);
        memcpy(*pz, z, n * sizeof *z);
    }
    return 0;
}

int dyn_profile_create(dyn_profile **out, dyn_profile_kind kind, const double *y, const double *z, size_t n,
                       const char *source)
{
    if (!out) return dyn_error_set(DYN_EINVAL, NULL, 0, "dyn_profile_create: out is NULL");
    *out = NULL;
    if ((n && (!y || !z))) return dyn_error_set(DYN_EINVAL, NULL, 0, "dyn_profile_create: NULL points");
    dyn_profile *p = calloc(1, sizeof *p);
    if (!p) return dyn_error_set(DYN_ENOMEM, NULL, 0, "out of memory");
    p->kind = kind;
    dyn_profile_set_source(p, source);
    double *py, *pz;
    int rc = copy_arrays(y, z, n, &py, &pz);
    if (rc == 0) rc = install_points(p, py, pz, n);
    if (rc) {
        free(p);
        return rc;
    }
    *out = p;
    return 0;
}

void dyn_profile_free(dyn_profile *p)
{
    if (!p) return;
    free(p->y), free(p->z), free(p->s), free(p->my), free(p->mz);
    free(p);
}

int dyn_profile_copy(dyn_profile **out, const dyn_profile *src)
{
    if (!src) return dyn_error_set(DYN_EINVAL, NULL, 0, "dyn_profile_copy: NULL source");
    return dyn_profile_create(out, src->kind, src->y, src->z, src->n, src->source);
}

int dyn_profile_set_points(dyn_profile *p, const double *y, const double *z, size_t n)
{
    double *py, *pz;
    int rc = copy_arrays(y, z, n, &py, &pz);
    if (rc) return rc;
    return install_points(p, py, pz, n);
}

dyn_profile_kind dyn_profile_get_kind(const dyn_profile *p) { return p->kind; }

const char *dyn_profile_kind_name(dyn_profile_kind kind)
{
    return kind == DYN_PROFILE_WHEEL ? "wheel" : kind == DYN_PROFILE_RAIL ? "rail" : "unknown";
}

size_t dyn_profile_size(const dyn_profile *p) { return p->n; }
const double *dyn_profile_y(const dyn_profile *p) { return p->y; }
const double *dyn_profile_z(const dyn_profile *p) { return p->z; }
const double *dyn_profile_s(const dyn_profile *p) { return p->s; }
double dyn_profile_length(const dyn_profile *p) { return p->s[p->n - 1]; }
const char *dyn_profile_source(const dyn_profile *p) { return p->source; }

void dyn_profile_set_source(dyn_profile *p, const char *source)
{
    if (!source) source = "";
    size_t len = strlen(source);
    if (len >= sizeof p->source) len = sizeof p->source - 1;
    memmove(p->source, source, len); /* source may alias p->source */
    p->source[len] = '\0';
}

/* Interval index i with s[i] <= t <= s[i+1]. */
static size_t find_interval(const dyn_profile *p, double t)
{
    size_t lo = 0, hi = p->n - 1;
    while (hi - lo > 1) {
        size_t mid = (lo + hi) / 2;
        if (p->s[mid] <= t) lo = mid;
        else hi = mid;
    }
    return lo;
}

/* find_interval's answer, looked for first by walking from the guess toward t (a few intervals at
 * most): the contact searches evaluate at arc lengths close to the previous one (a Newton or Brent
 * iteration, a table row, a zone's reference point beside one of its samples), and the binary
 * search was more than half of each evaluation's time. Measured profiles have knots every 0.1 mm
 * or closer, so the answer can be a few intervals from the guess. */
#define NEAR_WALK 8
static size_t find_interval_near(const dyn_profile *p, double t, size_t guess)
{
    size_t last = p->n - 2; /* the last interval, also find_interval's answer at t = length */
    size_t i = guess > last ? last : guess;
    for (int k = 0; k < NEAR_WALK; k++) {
        if (t < p->s[i]) {
            if (i == 0) break;
            i--;
        } else if (i < last && !(t < p->s[i + 1])) {
            i++;
        } else {
            return i; /* s[i] <= t and (i == last or t < s[i + 1]) */
        }
    }
    return find_interval(p, t);
}

/* Arc length clamped to [0, length] (NaN to 0), as every evaluation takes it. */
static double clamp_arc(const dyn_profile *p, double t)
{
    double L = p->s[p->n - 1];
    return !(t >= 0) ? 0 : t > L ? L : t;
}

/* The cubic spline on interval i at arc length t (clamped): its interval and weights, then the value
 * and first and second derivatives of coordinate k (0: y, 1: z). eval_at and dyn_profile_eval_y_near
 * share these, so they give the same bits. */
typedef struct {
    size_t i;
    double t, h, A, B;
} spline_pos;

static inline void spline_locate(const dyn_profile *p, double t, size_t *hint, spline_pos *q)
{
    q->t = clamp_arc(p, t);
    q->i = hint && *hint < p->n - 1 ? find_interval_near(p, q->t, *hint) : find_interval(p, q->t);
    if (hint) *hint = q->i;
    q->h = p->s[q->i + 1] - p->s[q->i];
    q->A = (p->s[q->i + 1] - q->t) / q->h, q->B = 1.0 - q->A;
}

static inline double spline_val(const double *v, const double *m, const spline_pos *q)
{
    size_t i = q->i;
    double A = q->A, B = q->B, h = q->h;
    return A * v[i] + B * v[i + 1] + ((A * A * A - A) * m[i] + (B * B * B - B) * m[i + 1]) * h * h / 6.0;
}

static inline double spline_d1(const double *v, const double *m, const spline_pos *q)
{
    size_t i = q->i;
    double A = q->A, B = q->B, h = q->h;
    return (v[i + 1] - v[i]) / h - (3 * A * A - 1) * h / 6.0 * m[i] + (3 * B * B - 1) * h / 6.0 * m[i + 1];
}

static int eval_at(const dyn_profile *p, double t, size_t *hint, dyn_profile_point *out)
{
    spline_pos q;
    spline_locate(p, t, hint, &q);
    double d1y = spline_d1(p->y, p->my, &q), d1z = spline_d1(p->z, p->mz, &q);
    double d2y = q.A * p->my[q.i] + q.B * p->my[q.i + 1], d2z = q.A * p->mz[q.i] + q.B * p->mz[q.i + 1];
    double sp = hypot(d1y, d1z);
    out->s = q.t;
    out->y = spline_val(p->y, p->my, &q);
    out->z = spline_val(p->z, p->mz, &q);
    out->ty = d1y / sp;
    out->tz = d1z / sp;
    out->curvature = (d1y * d2z - d1z * d2y) / (sp * sp * sp);
    return 0;
}

void dyn_profile_eval_y_near(const dyn_profile *p, double t, size_t *hint, double *y, double *ty)
{
    spline_pos q;
    spline_locate(p, t, hint, &q);
    double d1y = spline_d1(p->y, p->my, &q), d1z = spline_d1(p->z, p->mz, &q);
    *y = spline_val(p->y, p->my, &q);
    *ty = d1y / hypot(d1y, d1z);
}

int dyn_profile_eval(const dyn_profile *p, double t, dyn_profile_point *out)
{
    if (!p || !out) return dyn_error_set(DYN_EINVAL, NULL, 0, "dyn_profile_eval: NULL argument");
    return eval_at(p, t, NULL, out);
}

int dyn_profile_eval_near(const dyn_profile *p, double t, size_t *hint, dyn_profile_point *out)
{
    if (!p || !out || !hint) return dyn_error_set(DYN_EINVAL, NULL, 0, "dyn_profile_eval_near: NULL argument");
    return eval_at(p, t, hint, out);
}

size_t dyn_profile_interval(const dyn_profile *p, double t) { return find_interval(p, clamp_arc(p, t)); }

int dyn_profile_s_at_y(const dyn_profile *p, double y, double s_from, double s_to, double *s_out)
{
    if (!p || !s_out) return dyn_error_set(DYN_EINVAL, NULL, 0, "dyn_profile_s_at_y: NULL argument");
    size_t i0 = find_interval(p, fmax(0.0, s_from));
    for (size_t i = i0; i + 1 < p->n && p->s[i] <= s_to; i++) {
        double y0 = p->y[i] - y, y1 = p->y[i + 1] - y;
        if ((y0 > 0 && y1 > 0) || (y0 < 0 && y1 < 0)) continue;
        /* refine on the spline by bisection + secant inside [s_i, s_i+1] */
        double a = p->s[i], b = p->s[i + 1], fa = y0, fb = y1;
        if (fa == 0) { *s_out = a; goto check; }
        if (fb == 0) { *s_out = b; goto check; }
        for (int it = 0; it < 60; it++) {
            double c = 0.5 * (a + b);
            dyn_profile_point pt;
            dyn_profile_eval(p, c, &pt);
            double fc = pt.y - y;
            if ((fc > 0) == (fa > 0)) a = c, fa = fc;
            else b = c, fb = fc;
            if (b - a < 1e-12) break;
        }
        *s_out = 0.5 * (a + b);
    check:
        if (*s_out >= s_from - 1e-12 && *s_out <= s_to + 1e-12) return 0;
    }
    return dyn_error_set(DYN_ENOTFOUND, src_name(p->source), 0, "profile does not reach y = %.4f mm", y);
}

int dyn_profile_z_at_y(const dyn_profile *p, double y, double *z, double *dzdy)
{
    double s;
    int rc = dyn_profile_s_at_y(p, y, 0.0, p->s[p->n - 1], &s);
    if (rc) return rc;
    dyn_profile_point pt;
    dyn_profile_eval(p, s, &pt);
    if (z) *z = pt.z;
    if (dzdy) *dzdy = pt.ty != 0 ? pt.tz / pt.ty : (pt.tz > 0 ? HUGE_VAL : -HUGE_VAL);
    return 0;
}

void dyn_profile_y_range(const dyn_profile *p, double *ymin, double *ymax)
{
    double lo = p->y[0], hi = p->y[0];
    for (size_t i = 1; i < p->n; i++) {
        if (p->y[i] < lo) lo = p->y[i];
        if (p->y[i] > hi) hi = p->y[i];
    }
    if (ymin) *ymin = lo;
    if (ymax) *ymax = hi;
}

int dyn_profile_resample(dyn_profile **out, const dyn_profile *p, double step_mm)
{
    if (!out || !p || !(step_mm > 0))
        return dyn_error_set(DYN_EINVAL, NULL, 0, "dyn_profile_resample: bad argument (step %g mm)", step_mm);
    double L = p->s[p->n - 1];
    size_t m = (size_t)ceil(L / step_mm) + 1;
    if (m < 3) m = 3;
    double *y = malloc(m * sizeof *y), *z = malloc(m * sizeof *z);
    if (!y || !z) {
        free(y), free(z);
        return dyn_error_set(DYN_ENOMEM, NULL, 0, "out of memory");
    }
    for (size_t i = 0; i < m; i++) {
        dyn_profile_point pt;
        dyn_profile_eval(p, L * (double)i / (double)(m - 1), &pt);
        y[i] = pt.y, z[i] = pt.z;
    }
    int rc = dyn_profile_create(out, p->kind, y, z, m, p->source);
    free(y), free(z);
    return rc;
}

/* Applies an affine map to copies of the points and re-installs them. */
static int transform(dyn_profile *p, double ayy, double ayz, double azy, double azz, double dy, double dz)
{
    double *y = malloc(p->n * sizeof *y), *z = malloc(p->n * sizeof *z);
    if (!y || !z) {
        free(y), free(z);
        return dyn_error_set(DYN_ENOMEM, NULL, 0, "out of memory");
    }
    for (size_t i = 0; i < p->n; i++) {
        y[i] = ayy * p->y[i] + ayz * p->z[i] + dy;
        z[i] = azy * p->y[i] + azz * p->z[i] + dz;
    }
    return install_points(p, y, z, p->n);
}

int dyn_profile_mirror(dyn_profile *p) { return transform(p, -1, 0, 0, 1, 0, 0); }

int dyn_profile_shift(dyn_profile *p, double dy, double dz) { return transform(p, 1, 0, 0, 1, dy, dz); }

int dyn_profile_rotate(dyn_profile *p, double a)
{
    return transform(p, cos(a), sin(a), -sin(a), cos(a), 0, 0);
}
