/* FASTSIM (Kalker 1982, VSD 11, 1-13) on an elliptical patch; conventions in dyn/creep.h.
 *
 * Flexibilities from Kalker's coefficients (so that full adhesion reproduces linear theory):
 *   L1 = 8a/(3 C11 G), L2 = 8a/(3 C22 G), L3 = pi a sqrt(a/b)/(4 C23 G)   [mm/MPa].
 * Grid: ny strips of equal width 2b/ny; strip j (centre y_j) has half-length a_j = a sqrt(1 -
 * y_j^2/b^2) and nx equal elements. Tractions are evaluated at element centres: marching from
 * the leading edge x = a_j, the adhesion increment over a step h ending at x is
 *   dpx = -(xi/L1 - phi y/L3 + chi y^2/L1) h,   dpy = -(eta/L2 + phi x_mid/L3) h
 * (x_mid = step midpoint), which integrates the linear theory exactly; chi (dyn/creep.h) is the
 * longitudinal rigid slip of a patch curved out of its tangent plane, taken with L1 like xi. Where |p_t| would exceed mu p the element slips and
 * the traction is mu p opposite the local slip at the element centre, i.e. along the prediction
 * with the rigid slip taken at x (not x_mid): with x_mid, gross spin leaves a spurious lateral
 * force of order dx/a (6 % of mu N on a 20 x 20 grid).
 * Pressure: parabolic p ~ (1 - x^2/a^2 - y^2/b^2), scaled so that the discrete sum of p·area is
 * N exactly (full slip then gives |F| = mu N exactly).
 * Local slip velocity in slip elements: s = V L (p - p_H)/h (p_H: that prediction) with Kalker's
 * weighted flexibility L = (|xi| L1 + |eta| L2 + c |phi| L3)/sqrt(xi^2 + eta^2 + c^2 phi^2), c = sqrt(ab); it points
 * opposite to the traction. */
#include "dyn/creep.h"

#include <math.h>

#ifndef M_PI
#define M_PI 3.14159265358979323846
#endif

/* One strip of the grid: its geometry, and its march state from the leading edge. */
typedef struct {
    double y, aj, aj2, dx, area, rx, wx;
    double px, py, xprev, sfx, sfy;
} fs_strip;

/* Strip-independent quantities of a solve. */
typedef struct {
    double gy, gs, mu, pscale, inv_a2, V, VLw, eta, phi;
} fs_patch;

static void strip_begin(const fs_patch *P, const dyn_creep_input *in, double L1, double b, double dy, int nx, int j,
                        fs_strip *st)
{
    const double a = in->a, y = -b + (j + 0.5) * dy;
    st->y = y;
    st->aj = a * sqrt(1.0 - (y / b) * (y / b)), st->aj2 = st->aj * st->aj;
    st->dx = 2.0 * st->aj / nx, st->area = st->dx * dy;
    st->rx = in->xi / L1 - P->gs * y + in->chi * y * y / L1; /* constant along the strip */
    st->wx = P->V * (in->xi - in->phi * y + in->chi * y * y); /* rigid slip along the strip */
    st->px = st->py = 0.0, st->xprev = st->aj, st->sfx = st->sfy = 0.0;
}

/* Element i of a strip: its traction (and the element record, if e); returns its moment term
 * (xc py - y px) area and sets *slip. */
static inline double strip_element(const fs_patch *P, fs_strip *st, int i, dyn_creep_element *e, int *slip)
{
    const double xc = st->aj - (i + 0.5) * st->dx, h = st->xprev - xc;
    const double pHx = st->px - st->rx * h;
    const double pHy = st->py - (P->gy + P->gs * 0.5 * (st->xprev + xc)) * h;
    const double pHyc = st->py - (P->gy + P->gs * xc) * h; /* rigid slip at the centre */
    const double lim = P->mu * P->pscale * (st->aj2 - xc * xc) * P->inv_a2, lim2 = lim * lim;
    const double t2 = pHx * pHx + pHy * pHy, t2c = pHx * pHx + pHyc * pHyc;
    double vx = 0.0, vy = 0.0;
    *slip = 0;
    if (t2 > lim2 || t2c > lim2) {
        /* Coulomb: traction opposite the local slip at the element centre. */
        double qy = t2c > 0.0 ? pHyc : pHy, q2 = t2c > 0.0 ? t2c : t2;
        double sc = lim / sqrt(q2);
        st->px = pHx * sc;
        st->py = qy * sc;
        *slip = 1;
        if (q2 > lim2) {
            vx = st->px - pHx;
            vy = st->py - qy;
        }
    } else {
        st->px = pHx;
        st->py = pHy;
    }
    st->sfx += st->px;
    st->sfy += st->py;
    if (e) {
        e->x = xc;
        e->y = st->y;
        e->area = st->area;
        e->p = P->pscale * (st->aj2 - xc * xc) * P->inv_a2;
        e->px = st->px;
        e->py = st->py;
        e->slip = *slip;
        /* (vx = vy = 0 outside sliding elements: the quotients are 0, not computed) */
        e->sx = vx != 0.0 ? P->VLw * vx / h : 0.0;
        e->sy = vy != 0.0 ? P->VLw * vy / h : 0.0;
        e->wx = st->wx;
        e->wy = P->V * (P->eta + P->phi * xc);
    }
    st->xprev = xc;
    return (xc * st->py - st->y * st->px) * st->area;
}

/* Strips march in pairs: each strip's march is one long chain of dependent operations (the slip
 * test, a square root and a division per sliding element), and two independent chains side by
 * side keep the processor busy. The patch sums are then added in the grid's order, so the result
 * is the same to the bit as one strip after the other. */
#define FS_PAIR_MAX_NX 64

static int fastsim_solve(const dyn_creep_input *in, const dyn_creep_options *opt,
                         dyn_creep_result *out, dyn_creep_element *elem, size_t cap)
{
    (void)cap; /* checked by dyn_creep_solve */
    const int nx = opt->nx, ny = opt->ny;
    const double a = in->a, b = in->b, G = in->G, V = in->V;
    const double L1 = 8.0 * a / (3.0 * out->c11 * G);
    const double L2 = 8.0 * a / (3.0 * out->c22 * G);
    const double L3 = M_PI * a * sqrt(a / b) / (4.0 * out->c23 * G);
    const double c = sqrt(a * b);
    const double snorm = sqrt(in->xi * in->xi + in->eta * in->eta + c * c * in->phi * in->phi);
    const double Lw = snorm > 0.0
                          ? (fabs(in->xi) * L1 + fabs(in->eta) * L2 + c * fabs(in->phi) * L3) / snorm
                          : L1;
    const double dy = 2.0 * b / ny, inv_a2 = 1.0 / (a * a);

    /* Discrete normal force of the unit-scaled parabola: sum over strips of
     * (1/a^2) sum_i (a_j^2 - x_i^2) dx dy = (4 a_j^3/3 + a_j dx^2/6) dy / a^2 (midpoint rule). */
    double sum = 0.0;
    for (int j = 0; j < ny; j++) {
        double y = -b + (j + 0.5) * dy, aj = a * sqrt(1.0 - (y / b) * (y / b));
        double dx = 2.0 * aj / nx;
        sum += (4.0 / 3.0 * aj * aj * aj + aj * dx * dx / 6.0) * dy;
    }
    const fs_patch P = {in->eta / L2, in->phi / L3, in->mu, in->N / (sum * inv_a2) /* p = pscale (a_j^2 - x^2)/a^2 */,
                        inv_a2, V, V * Lw, in->eta, in->phi};

    double Fx = 0.0, Fy = 0.0, Mz = 0.0, aslip = 0.0, atot = 0.0;
    size_t k = 0;
    for (int j = 0; j < ny;) {
        int pair = j + 1 < ny && nx <= FS_PAIR_MAX_NX;
        fs_strip st[2];
        double mz[2][FS_PAIR_MAX_NX];
        int sl[2][FS_PAIR_MAX_NX];
        strip_begin(&P, in, L1, b, dy, nx, j, &st[0]);
        if (pair) {
            strip_begin(&P, in, L1, b, dy, nx, j + 1, &st[1]);
            dyn_creep_element *e0 = elem ? elem + k : NULL, *e1 = elem ? elem + k + (size_t)nx : NULL;
            for (int i = 0; i < nx; i++) {
                mz[0][i] = strip_element(&P, &st[0], i, e0 ? e0 + i : NULL, &sl[0][i]);
                mz[1][i] = strip_element(&P, &st[1], i, e1 ? e1 + i : NULL, &sl[1][i]);
            }
        }
        for (int q = 0; q <= pair; q++) {
            fs_strip *t = &st[q];
            for (int i = 0; i < nx; i++) {
                int slip;
                double m;
                if (pair) slip = sl[q][i], m = mz[q][i]; /* (marched above) */
                else m = strip_element(&P, t, i, elem ? elem + k + (size_t)i : NULL, &slip);
                if (slip) aslip += t->area;
                Mz += m;
            }
            k += (size_t)nx;
            Fx += t->sfx * t->area;
            Fy += t->sfy * t->area;
            atot += 2.0 * t->aj * dy;
        }
        j += 1 + pair;
    }
    out->Fx = Fx;
    out->Fy = Fy;
    out->Mz = Mz;
    out->has_mz = 1;
    out->slip_fraction = aslip / atot;
    out->n_elem = elem ? k : 0;
    return 0;
}

const dyn_creep_model dyn_creep_fastsim = {
    "fastsim", "Kalker FASTSIM (strip theory, parabolic pressure, element field)", 1, fastsim_solve,
};
