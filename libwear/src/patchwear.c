/* Wear of one patch from its element field, and its distribution along the profiles
 * (wear/patchwear.h). */
#include "wear/patchwear.h"

#include "dyn/error.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

#ifndef M_PI
#define M_PI 3.14159265358979323846
#endif

int wear_patch_field(const wear_law *law, const wear_law_params *prm, const wear_patch_opts *opt,
                     const dyn_creep_element *el, size_t n, double a, double b, double N, double V,
                     wear_patch_result *out)
{
    wear_patch_opts o = WEAR_PATCH_OPTS_INIT;
    if (opt) o = *opt;
    if (!law || !out || (n && !el)) return dyn_error_set(DYN_EINVAL, NULL, 0, "patch wear: NULL argument");
    int rc = wear_law_params_check(prm);
    if (rc) return rc;
    if (!(V > 0)) return dyn_error_set(DYN_EINVAL, NULL, 0, "patch wear: rolling speed must be > 0, got %g", V);
    if (o.pressure == WEAR_PRESSURE_HERTZ && !(a > 0 && b > 0 && N > 0))
        return dyn_error_set(DYN_EINVAL, NULL, 0, "patch wear: Hertz pressure needs a, b, N > 0");
    memset(out, 0, sizeof *out);
    /* Hertz pressure shape, scaled so that the discrete normal force is N; each element's shape is
     * kept for the loop below (a patch's elements fit the stack unless the grid is unusually fine) */
    enum { SHAPE_STACK_N = 1024 };
    double shape_stack[SHAPE_STACK_N], *shape = NULL;
    double hscale = 1.0;
    if (o.pressure == WEAR_PRESSURE_HERTZ) {
        shape = n <= SHAPE_STACK_N ? shape_stack : malloc(n * sizeof *shape);
        if (!shape) return dyn_error_set(DYN_ENOMEM, NULL, 0, "patch wear: out of memory");
        double sum = 0, y_last = NAN, ty = 0; /* (a strip's elements share y: its term once) */
        for (size_t i = 0; i < n; i++) {
            if (!(el[i].y == y_last)) y_last = el[i].y, ty = el[i].y * el[i].y / (b * b);
            double u = 1.0 - el[i].x * el[i].x / (a * a) - ty;
            shape[i] = u > 0 ? sqrt(u) : 0.0;
            sum += shape[i] * el[i].area;
        }
        if (!(sum > 0)) {
            if (shape != shape_stack) free(shape);
            return dyn_error_set(DYN_EINPUT, NULL, 0, "patch wear: field has no area inside the ellipse");
        }
        hscale = N / sum;
    }
    for (size_t i = 0; i < n;) {
        size_t j = i;
        double tol = 1e-9 * (fabs(el[i].y) + b + 1.0);
        while (j < n && fabs(el[j].y - el[i].y) <= tol) j++;
        if (out->nstrips >= WEAR_MAX_STRIPS) {
            rc = dyn_error_set(DYN_EINVAL, NULL, 0, "patch wear: more than %d strips", WEAR_MAX_STRIPS);
            break;
        }
        wear_strip *st = &out->strip[out->nstrips++];
        double dx = j - i >= 2 ? fabs(el[i].x - el[i + 1].x) : sqrt(el[i].area);
        st->y = el[i].y;
        st->dy = dx > 0 ? el[i].area / dx : 0.0;
        st->q = 0.0;
        for (size_t k = i; k < j; k++) {
            const dyn_creep_element *e = &el[k];
            out->area_mm2 += e->area;
            if (!e->slip) { /* adhesion: no sliding, no wear */
                out->area_none += e->area;
                continue;
            }
            wear_point pt = {e->p, e->px, e->py, 0.0, 0.0, V};
            if (o.pressure == WEAR_PRESSURE_HERTZ) {
                pt.p = hscale * shape[k];
                double f = e->p > 0 ? pt.p / e->p : 0.0;
                pt.tx *= f, pt.ty *= f;
            }
            if (o.slip == WEAR_SLIP_RIGID) pt.vx = e->wx, pt.vy = e->wy;
            else pt.vx = e->sx, pt.vy = e->sy;
            double rate = 0;
            int reg = -1;
            if ((rc = law->local(prm, &pt, &rate, &reg))) break;
            double dq = rate * e->area / V;
            st->q += dq;
            if (reg >= 0 && reg < WEAR_MAX_REGIMES && rate > 0) {
                out->regime_area[reg] += e->area;
                out->regime_volume[reg] += dq;
            } else {
                out->area_none += e->area;
            }
        }
        if (rc) break;
        out->volume_mm3_per_mm += st->q;
        i = j;
    }
    if (shape != shape_stack) free(shape);
    if (rc) return rc;
    out->mass_ug_per_m = out->volume_mm3_per_mm * 1e3 * prm->density_kg_mm3 * 1e9;
    if (out->area_mm2 > 0)
        for (int r = 0; r < WEAR_MAX_REGIMES; r++) out->regime_area[r] /= out->area_mm2;
    if (out->area_mm2 > 0) out->area_none /= out->area_mm2;
    if (out->volume_mm3_per_mm > 0)
        for (int r = 0; r < WEAR_MAX_REGIMES; r++) out->regime_volume[r] /= out->volume_mm3_per_mm;
    return 0;
}

int wear_patch_compute(const wear_law *law, const wear_law_params *prm, const wear_patch_opts *opt,
                       const dyn_patch *pt, const dyn_contact_material *mat, wear_patch_result *out)
{
    wear_patch_opts o = WEAR_PATCH_OPTS_INIT;
    if (opt) o = *opt;
    if (!law || !pt || !out) return dyn_error_set(DYN_EINVAL, NULL, 0, "patch wear: NULL argument");
    memset(out, 0, sizeof *out);
    if (!(pt->N > 0) || !(pt->V > 0)) return 0;
    if (o.ny < 1 || o.ny > WEAR_MAX_STRIPS || o.nx < 1)
        return dyn_error_set(DYN_EINVAL, NULL, 0, "patch wear: FASTSIM grid %d x %d (ny 1..%d)", o.nx, o.ny,
                             WEAR_MAX_STRIPS);
    double nu = mat ? mat->nu : 0.28;
    double G = mat ? (mat->G > 0 ? mat->G : mat->E_mm / (2 * (1 + mat->nu))) : 82000.0;
    dyn_creep_options co = DYN_CREEP_OPTIONS_INIT;
    if (mat) co = mat->creep_opt;
    co.nx = o.nx, co.ny = o.ny;
    dyn_creep_input in = {pt->hertz.a, pt->hertz.b, pt->N, G, nu, pt->mu, pt->xi, pt->eta, pt->phi, pt->V, pt->chi};
    size_t n = dyn_creep_field_size(&dyn_creep_fastsim, &co);
    dyn_creep_element *el = malloc(n * sizeof *el);
    if (!el) return dyn_error_set(DYN_ENOMEM, NULL, 0, "patch wear: out of memory");
    dyn_creep_result cr;
    int rc = dyn_creep_solve(&dyn_creep_fastsim, &in, &co, &cr, el, n);
    if (!rc) rc = wear_patch_field(law, prm, &o, el, cr.n_elem, pt->hertz.a, pt->hertz.b, pt->N, pt->V, out);
    free(el);
    if (rc) return rc;
    if (law->patch) {
        wear_patch_in pin = {pt->N, pt->hertz.a, pt->hertz.b, pt->xi, pt->eta, pt->phi, cr.Fx, cr.Fy, pt->mu, pt->V};
        if ((rc = law->patch(prm, &pin, &out->total))) return rc;
        out->has_total = 1;
    }
    return 0;
}

/* ---------------- distribution ---------------- */
struct wear_dist {
    const dyn_profile *prof;
    size_t n;
    double ds, length, lost;
    double *d;
};

int wear_dist_create(wear_dist **out, const dyn_profile *p, double ds_mm)
{
    if (!out || !p) return dyn_error_set(DYN_EINVAL, NULL, 0, "wear distribution: NULL argument");
    *out = NULL;
    double L = dyn_profile_length(p);
    if (!(ds_mm > 0) || !(L > 0) || ds_mm > L)
        return dyn_error_set(DYN_EINVAL, NULL, 0, "wear distribution: cell width %g mm for a %g mm profile", ds_mm, L);
    size_t n = (size_t)floor(L / ds_mm + 0.5);
    if (n < 1) n = 1;
    wear_dist *d = calloc(1, sizeof *d);
    if (d) d->d = calloc(n, sizeof *d->d);
    if (!d || !d->d) {
        free(d);
        return dyn_error_set(DYN_ENOMEM, NULL, 0, "wear distribution: out of memory");
    }
    d->prof = p, d->n = n, d->length = L, d->ds = L / (double)n;
    *out = d;
    return 0;
}

void wear_dist_free(wear_dist *d)
{
    if (!d) return;
    free(d->d);
    free(d);
}

void wear_dist_clear(wear_dist *d)
{
    if (!d) return;
    memset(d->d, 0, d->n * sizeof *d->d);
    d->lost = 0;
}

size_t wear_dist_size(const wear_dist *d) { return d ? d->n : 0; }
double wear_dist_ds(const wear_dist *d) { return d ? d->ds : 0.0; }
double wear_dist_s(const wear_dist *d, size_t i) { return ((double)i + 0.5) * d->ds; }
double *wear_dist_depth(wear_dist *d) { return d ? d->d : NULL; }
const double *wear_dist_depth_const(const wear_dist *d) { return d ? d->d : NULL; }
const dyn_profile *wear_dist_profile(const wear_dist *d) { return d ? d->prof : NULL; }
double wear_dist_lost(const wear_dist *d) { return d ? d->lost : 0.0; }

double wear_dist_integral(const wear_dist *d)
{
    double s = 0;
    for (size_t i = 0; d && i < d->n; i++) s += d->d[i];
    return d ? s * d->ds : 0.0;
}

double wear_dist_peak(const wear_dist *d, size_t *at)
{
    double m = 0;
    size_t k = 0;
    for (size_t i = 0; d && i < d->n; i++)
        if (d->d[i] > m) m = d->d[i], k = i;
    if (at) *at = k;
    return m;
}

int wear_dist_axpy(wear_dist *d, double f, const wear_dist *o)
{
    if (!d || !o || d->n != o->n)
        return dyn_error_set(DYN_EINVAL, NULL, 0, "wear distribution: grids differ (%zu, %zu cells)", d ? d->n : 0,
                             o ? o->n : 0);
    for (size_t i = 0; i < d->n; i++) d->d[i] += f * o->d[i];
    d->lost += f * o->lost;
    return 0;
}

/* Adds density rho over the arc-length interval [s0, s1], cell by cell by overlap. */
static void deposit(wear_dist *d, double s0, double s1, double rho)
{
    if (s1 < s0) {
        double t = s0;
        s0 = s1, s1 = t;
    }
    if (!(s1 > s0) || rho == 0) return;
    double lo = s0 < 0 ? 0 : s0, hi = s1 > d->length ? d->length : s1;
    d->lost += rho * ((s1 - s0) - (hi > lo ? hi - lo : 0.0));
    if (!(hi > lo)) return;
    size_t i0 = (size_t)floor(lo / d->ds), i1 = (size_t)floor(hi / d->ds);
    if (i1 >= d->n) i1 = d->n - 1;
    if (i0 >= d->n) i0 = d->n - 1;
    for (size_t i = i0; i <= i1; i++) {
        double c0 = (double)i * d->ds, c1 = c0 + d->ds;
        double a = lo > c0 ? lo : c0, b = hi < c1 ? hi : c1;
        if (b > a) d->d[i] += rho * (b - a) / d->ds;
    }
}

int wear_dist_add_strips(wear_dist *d, double s_ref, int sign, const wear_strip *st, int n, double factor)
{
    if (!d || (n > 0 && !st)) return dyn_error_set(DYN_EINVAL, NULL, 0, "wear distribution: NULL argument");
    if (!isfinite(s_ref) || !isfinite(factor) || (sign != 1 && sign != -1))
        return dyn_error_set(DYN_EINVAL, NULL, 0, "wear distribution: bad reference s %g, sign %d or factor %g",
                             s_ref, sign, factor);
    for (int j = 0; j < n; j++) {
        if (!(st[j].dy > 0) || !(st[j].q != 0)) continue;
        double c = s_ref + sign * st[j].y;
        deposit(d, c - 0.5 * st[j].dy, c + 0.5 * st[j].dy, factor * st[j].q / st[j].dy);
    }
    return 0;
}

int wear_patch_profile_sign(const dyn_profile *p, double s, int side, double delta, int *sign)
{
    dyn_profile_point pp;
    int rc = dyn_profile_eval(p, s, &pp);
    if (rc) return rc;
    /* contact-frame t2 = (0, cos d, sin d) in the track frame; profile y = track y on the right,
     * -track y on the left; z is down in both */
    double ty = side ? cos(delta) : -cos(delta), tz = sin(delta);
    *sign = ty * pp.ty + tz * pp.tz >= 0 ? 1 : -1;
    return 0;
}

int wear_dist_add_wheel(wear_dist *d, const dyn_patch *pt, int side, const wear_patch_result *r, double weight)
{
    if (!d || !pt || !r) return dyn_error_set(DYN_EINVAL, NULL, 0, "wear distribution: NULL argument");
    double R = pt->geo.rolling_radius_mm;
    if (!(R > 0)) return dyn_error_set(DYN_EINPUT, NULL, 0, "wear distribution: rolling radius %g mm", R);
    int sign;
    int rc = wear_patch_profile_sign(d->prof, pt->geo.s_wheel, side, pt->geo.contact_angle_rad, &sign);
    if (rc) return rc;
    return wear_dist_add_strips(d, pt->geo.s_wheel, sign, r->strip, r->nstrips, weight * 1e6 / (2 * M_PI * R));
}

int wear_dist_add_rail(wear_dist *d, const dyn_patch *pt, int side, const wear_patch_result *r, double weight)
{
    if (!d || !pt || !r) return dyn_error_set(DYN_EINVAL, NULL, 0, "wear distribution: NULL argument");
    int sign;
    int rc = wear_patch_profile_sign(d->prof, pt->geo.s_rail, side, pt->geo.contact_angle_rad, &sign);
    if (rc) return rc;
    return wear_dist_add_strips(d, pt->geo.s_rail, sign, r->strip, r->nstrips, weight);
}

double wear_axles_per_mgt(double axle_load_N)
{
    if (!(axle_load_N > 0)) return 0.0;
    return 1e9 / (axle_load_N / 9.80665); /* 1e6 t = 1e9 kg over the axle mass in kg */
}
