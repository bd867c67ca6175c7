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

static int fastsim_solve(const dyn_creep_input *in, const dyn_creep_options *opt,
                         dyn_creep_result *out, dyn_creep_element *elem, size_t cap)
{
    (void)cap; /* checked by dyn_creep_solve */
    const int nx = opt->nx, ny = opt->ny;
    const double a = in->a, b = in->b, G = in->G, mu = in->mu, V = in->V;
    const double L1 = 8.0 * a / (3.0 * out->c11 * G);
    const double L2 = 8.0 * a / (3.0 * out->c22 * G);
    const double L3 = M_PI * a * sqrt(a / b) / (4.0 * out->c23 * G);
    const double gx = in->xi / L1, gy = in->eta / L2, gs = in->phi / L3;
    const double c = sqrt(a * b);
    const double snorm = sqrt(in->xi * in->xi + in->eta * in->eta + c * c * in->phi * in->phi);
    const double Lw = snorm > 0.0
                          ? (fabs(in->xi) * L1 + fabs(in->eta) * L2 + c * fabs(in->phi) * L3) / snorm
                          : L1;
    const double dy = 2.0 * b / ny, inv_a2 = 1.0 / (a * a), VLw = V * Lw;

    /* Discrete normal force of the unit-scaled parabola: sum over strips of
     * (1/a^2) sum_i (a_j^2 - x_i^2) dx dy = (4 a_j^3/3 + a_j dx^2/6) dy / a^2 (midpoint rule). */
    double sum = 0.0;
    for (int j = 0; j < ny; j++) {
        double y = -b + (j + 0.5) * dy, aj = a * sqrt(1.0 - (y / b) * (y / b));
        double dx = 2.0 * aj / nx;
        sum += (4.0 / 3.0 * aj * aj * aj + aj * dx * dx / 6.0) * dy;
    }
    const double pscale = in->N / (sum * inv_a2); /* p = pscale (a_j^2 - x^2)/a^2 */

    double Fx = 0.0, Fy = 0.0, Mz = 0.0, aslip = 0.0, atot = 0.0;
    size_t k = 0;
    for (int j = 0; j < ny; j++) {
        const double y = -b + (j + 0.5) * dy;
        const double aj = a * sqrt(1.0 - (y / b) * (y / b)), aj2 = aj * aj;
        const double dx = 2.0 * aj / nx, area = dx * dy;
        const double rx = gx - gs * y + in->chi * y * y / L1; /* constant along the strip */
        const double wx = V * (in->xi - in->phi * y + in->chi * y * y); /* rigid slip along the strip */
        double px = 0.0, py = 0.0, xprev = aj, sfx = 0.0, sfy = 0.0;
        for (int i = 0; i < nx; i++) {
            const double xc = aj - (i + 0.5) * dx, h = xprev - xc;
            const double pHx = px - rx * h;
            const double pHy = py - (gy + gs * 0.5 * (xprev + xc)) * h;
            const double pHyc = py - (gy + gs * xc) * h; /* rigid slip at the centre */
            const double lim = mu * pscale * (aj2 - xc * xc) * inv_a2, lim2 = lim * lim;
            const double t2 = pHx * pHx + pHy * pHy, t2c = pHx * pHx + pHyc * pHyc;
            int slip = 0;
            double vx = 0.0, vy = 0.0;
            if (t2 > lim2 || t2c > lim2) {
                /* Coulomb: traction opposite the local slip at the element centre. */
                double qy = t2c > 0.0 ? pHyc : pHy, q2 = t2c > 0.0 ? t2c : t2;
                double sc = lim / sqrt(q2);
                px = pHx * sc;
                py = qy * sc;
                slip = 1;
                aslip += area;
                if (q2 > lim2) {
                    vx = px - pHx;
                    vy = py - qy;
                }
            } else {
                px = pHx;
                py = pHy;
            }
            sfx += px;
            sfy += py;
            Mz += (xc * py - y * px) * area;
            if (elem) {
                dyn_creep_element *e = &elem[k++];
                e->x = xc;
                e->y = y;
                e->area = area;
                e->p = pscale * (aj2 - xc * xc) * inv_a2;
                e->px = px;
                e->py = py;
                e->slip = slip;
                /* (vx = vy = 0 outside sliding elements: the quotients are 0, not computed) */
                e->sx = vx != 0.0 ? VLw * vx / h : 0.0;
                e->sy = vy != 0.0 ? VLw * vy / h : 0.0;
                e->wx = wx;
                e->wy = V * (in->eta + in->phi * xc);
            }
            xprev = xc;
        }
        Fx += sfx * area;
        Fy += sfy * area;
        atot += 2.0 * aj * dy;
    }
    out->Fx = Fx;
    out->Fy = Fy;
    out->Mz = Mz;
    out->has_mz = 1;
    out->slip_fraction = aslip / atot;
    out->n_elem = k;
    return 0;
}

const dyn_creep_model dyn_creep_fastsim = {
    "fastsim", "Kalker FASTSIM (strip theory, parabolic pressure, element field)", 1, fastsim_solve,
};
