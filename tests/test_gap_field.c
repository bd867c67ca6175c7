/* Gap field zones (dyn/contact.h) against analytic geometry:
 *  1. a convex wheel circle (R 60 mm) pressed 0.05 mm into a rail crown (R 300 mm): one zone of full
 *     weight, overlap = the imposed approach, lateral relative curvature B = (1/60 + 1/300) / 2 (the
 *     Hertz value for two circles), B taken from the zone's width;
 *  2. a 1:20 cone with a 3 mm, 0.004 mm ripple on the same crown: several basins whose depths swap as
 *     the wheelset shifts. The Hertz load of the zones must be a continuous function of the shift (as
 *     the elastic contact it models): the largest change between shifts 0.1 um apart must be about a
 *     tenth of the largest between shifts 1 um apart, which no jump satisfies; again with 2 mm waves,
 *     whose 5-7 basins give more zones than the 8 a wheel once had room for; and with 0.7 mm waves
 *     only within 3-4 mm of the centre, pressed 0.08 mm in: one run of more basins (10 at y = 0.26 mm)
 *     than the 8 groups it keeps apart, with local maxima appearing and vanishing inside it as it
 *     shifts (the rule that joined the basins beyond the 8th to the last jumped there);
 *  3. a straight flange wall at 86 and 89.5 deg (a worn flange face) pushed laterally against a rail's gauge
 *     corner (R 8 mm) above a vertical gauge face, the tread clear: a plane against a circle, so the
 *     normal approach is the lateral push beyond touching x sin a, at every shift (the zone must
 *     not appear with the vertical overlap of samples that just passed the vertical face), and the
 *     load continuous as in 2;
 *  4. a conformal stretch (a worn flange or tread that has taken the rail's shape): the circle of 1
 *     whose gap, beside the basin, is flat over 6 mm at 0.01 mm above the basin's bottom. Pressed in,
 *     the virtual-penetration cut reaches the flat at once over its whole length; the zone's load must
 *     still be continuous in the approach (tested as in 2). With the zone's width taken as the
 *     length under the cut it jumped there (a worn flange: 25 kN within 10 nm of lateral shift);
 *  5. every zone has a rail point on the rail (finite, within the rail profile), also on a worn
 *     flange wall whose zone's reference point lies beside the rail head's gauge face. */
#include "dyn/contact.h"
#include "dyn/error.h"
#include "dyn/hertz.h"
#include "dyn/profile_builtin.h"
#include "dyn/profile_io.h"
#include "test_profile_util.h"
#include "test_worn_field.h"
#include "testing.h"

#include <stdlib.h>

#ifndef M_PI
#define M_PI 3.14159265358979323846
#endif

static const double RAIL_R = 300.0, WHEEL_R = 60.0, WHEEL_SC = -10.0, LAMBDA = 1.0 / 20.0;
static const double RIPPLE_MM = 0.004;
static double ripple_l_mm = 3.0; /* ripple wavelength of the cone in use */
static const double KP_EPS = 0.55, PROMINENCE_MM = 0.02;
static double crown(double y) { return RAIL_R - sqrt(RAIL_R * RAIL_R - y * y); }
static double wheel_circle(double S) { return -WHEEL_R + sqrt(WHEEL_R * WHEEL_R - (S - WHEEL_SC) * (S - WHEEL_SC)); }
static double ripple_window_mm = 0; /* > 0: the ripple only within this distance of the contact centre */
/* 1 within ripple_window_mm of the cone's contact centre on the crown (S = -RAIL_R LAMBDA), a cosine
 * taper to 0 over the next 1 mm */
static double ripple_window(double S)
{
    double u = fabs(S + RAIL_R * LAMBDA) - ripple_window_mm;
    if (ripple_window_mm <= 0 || u <= 0) return 1.0;
    return u >= 1.0 ? 0.0 : 0.5 * (1 + cos(M_PI * u));
}
static double rippled_cone(double S)
{
    return -LAMBDA * S + RIPPLE_MM * cos(2 * M_PI * S / ripple_l_mm) * ripple_window(S);
}

/* geometry with the given wheel on both sides, rails 750 mm either side of the centre */
static dyn_contact_geom *geom(double (*wheel)(double), dyn_profile **w, dyn_profile **r)
{
    *w = make_analytic_profile(DYN_PROFILE_WHEEL, wheel, -50, 30, 0.05);
    *r = make_analytic_profile(DYN_PROFILE_RAIL, crown, -35, 35, 0.05);
    if (!*w || !*r) return NULL;
    dyn_track_geom tg = DYN_TRACK_GEOM_INIT;
    tg.rail_offset_mm[0] = tg.rail_offset_mm[1] = 750.0;
    dyn_contact_geom *g = NULL;
    CHECK_OK(dyn_contact_geom_create(&g, *w, *w, *r, *r, &tg));
    return g;
}

/* axle height at which the right wheel just touches at lateral shift y */
static double touching_height(const dyn_contact_geom *g, double y)
{
    dyn_wheelset_pose pose = {y, -460.0, 0.0, 0.0};
    double gap = NAN;
    CHECK_OK(dyn_contact_min_gap(g, &pose, 1, &gap));
    return pose.z_axle_mm + gap;
}

/* sum over the zones of weight x Hertz force of the zone's normal approach (B raised to 0.02 A
 * where a conformal zone has B <= 0, as the dynamics do: DYN_CONTACT_MATERIAL_INIT b_min_ratio) */
static double zone_load(const dyn_gap_zone *z, int n)
{
    double sum = 0;
    for (int k = 0; k < n; k++) {
        double N = 0, B = fmax(z[k].geo.B, 0.02 * z[k].geo.A);
        CHECK_OK(dyn_hertz_force_from_approach(z[k].geo.A, B, z[k].overlap_mm * cos(z[k].geo.contact_angle_rad),
                                               dyn_hertz_estar(210000.0, 0.3, 210000.0, 0.3), &N, NULL));
        sum += z[k].weight * N;
    }
    return sum;
}

static void test_circle_zone(void)
{
    dyn_profile *w = NULL, *r = NULL;
    dyn_contact_geom *g = geom(wheel_circle, &w, &r);
    dyn_gap_field *f = NULL;
    if (g) CHECK_OK(dyn_gap_field_create(&f, g, 10.0, 0.02));
    if (!f) goto done;
    const double approach = 0.05;
    for (double y = -3; y <= 3.01; y += 1.5) {
        double z = touching_height(g, y) + approach;
        dyn_gap_zone zones[8];
        int n = 0;
        CHECK_OK(dyn_gap_field_zones(f, 1, y, z, 0.0, 0.0, KP_EPS, PROMINENCE_MM, zones, 8, &n));
        CHECK_MSG(n == 1, "y %.1f: %d zones, want one", y, n);
        if (n < 1) continue;
        CHECK_NEAR(zones[0].weight, 1.0, 1e-12);
        CHECK_NEAR(zones[0].overlap_mm, approach, 1e-3);
        /* Hertz lateral relative curvature of two circles: (1/R_wheel + 1/R_rail) / 2 */
        double B = 0.5 * (1.0 / WHEEL_R + 1.0 / RAIL_R);
        CHECK_MSG(fabs(zones[0].geo.B / B - 1) < 0.03, "y %.1f: zone B %.5f /mm, circles %.5f /mm", y, zones[0].geo.B, B);
    }
done:
    dyn_gap_field_free(f);
    dyn_contact_geom_free(g);
    dyn_profile_free(w), dyn_profile_free(r);
}

/* Largest relative change of the right wheel's zone load between poses h apart along a sweep:
 * lateral shift y0 + ay t, axle height z0 + az t, t from t0 to t1 (at: the t of the largest change;
 * most_zones, split: the most zones seen, whether any had weight < 1). */
static double worst_change(const dyn_gap_field *f, double y0, double z0, double ay, double az, double t0, double t1,
                           double h, double *at, int *most_zones, int *split)
{
    double prev = NAN, worst = 0;
    for (double t = t0; t <= t1; t += h) {
        dyn_gap_zone zones[DYN_GAP_FIELD_MAX_ZONES];
        int n = 0;
        CHECK_OK(dyn_gap_field_zones(f, 1, y0 + ay * t, z0 + az * t, 0.0, 0.0, KP_EPS, PROMINENCE_MM, zones,
                                     DYN_GAP_FIELD_MAX_ZONES, &n));
        if (n > *most_zones) *most_zones = n;
        for (int k = 0; k < n; k++) *split |= zones[k].weight < 1;
        double L = zone_load(zones, n);
        if (!isnan(prev) && prev > 0 && fabs(L - prev) / prev > worst) worst = fabs(L - prev) / prev, *at = t;
        prev = L;
    }
    return worst;
}

/* ripple wavelength L_mm, overlap approach_mm at y = 0; at least min_zones zones somewhere in the sweep */
static void test_continuous_load(double L_mm, double approach_mm, int min_zones)
{
    ripple_l_mm = L_mm;
    dyn_profile *w = NULL, *r = NULL;
    dyn_contact_geom *g = geom(rippled_cone, &w, &r);
    dyn_gap_field *f = NULL;
    if (g) CHECK_OK(dyn_gap_field_create(&f, g, 10.0, 0.02));
    if (!f) goto done;
    /* fixed axle height: approach_mm overlap at y = 0 (the cone's gap changes by lambda * dy with y) */
    double z = touching_height(g, 0.0) + approach_mm;
    double at1 = NAN, at2 = NAN;
    int most_zones = 0, split = 0;
    /* shifts y in [-0.6, 0.6] mm */
    double w1 = worst_change(f, 0.0, z, 1.0, 0.0, -0.6, 0.6, 1e-3, &at1, &most_zones, &split);
    double w2 = worst_change(f, 0.0, z, 1.0, 0.0, -0.6, 0.6, 1e-4, &at2, &most_zones, &split);
    printf("rippled cone (%.1f mm waves): up to %d zones, partly weighted zones %s; largest load change over 1 um "
           "%.3f %% (y %.4f mm), over 0.1 um %.4f %% (y %.4f mm)\n",
           L_mm, most_zones, split ? "present" : "absent", 100 * w1, at1, 100 * w2, at2);
    CHECK_MSG(split && most_zones >= min_zones, "the ripple gives %d zones, want >= %d", most_zones, min_zones);
    /* continuous (Lipschitz) load: ten times smaller steps, about ten times smaller largest change;
     * a jump between zone weights (what this guards against) stays the same size */
    CHECK_MSG(w2 < 0.2 * w1, "load jumps: %.3f %% over 1 um, %.3f %% over 0.1 um", 100 * w1, 100 * w2);
done:
    dyn_gap_field_free(f);
    dyn_contact_geom_free(g);
    dyn_profile_free(w), dyn_profile_free(r);
}

/* Test 4's wheel: the circle, but where its gap to the crown exceeds the basin's bottom by
 * PLATEAU_MM on the side of larger S, the gap stays at that level for PLATEAU_LEN_MM, then rises
 * again with the circle's curvature (continuous profile). */
static const double PLATEAU_MM = 0.01, PLATEAU_LEN_MM = 6.0;
static double circle_gap(double S) { return crown(S) - wheel_circle(S); }
static double plateau_wheel(double S)
{
    /* the circle's gap is least at S_min = SC (1/R_w) / (1/R_w + 1/R_r), curvature 1/R_w + 1/R_r */
    double S_min = WHEEL_SC * (1 / WHEEL_R) / (1 / WHEEL_R + 1 / RAIL_R), k = 0.5 * (1 / WHEEL_R + 1 / RAIL_R);
    double g0 = circle_gap(S_min), S1 = S_min + sqrt(PLATEAU_MM / k), S2 = S1 + PLATEAU_LEN_MM;
    if (S <= S1) return wheel_circle(S);
    double g = g0 + PLATEAU_MM + (S > S2 ? k * (S - S2) * (S - S2) : 0.0);
    return crown(S) - g;
}

static void test_conformal_plateau(void)
{
    dyn_profile *w = NULL, *r = NULL;
    dyn_contact_geom *g = geom(plateau_wheel, &w, &r);
    dyn_gap_field *f = NULL;
    if (g) CHECK_OK(dyn_gap_field_create(&f, g, 10.0, 0.02));
    if (!f) goto done;
    double z0 = touching_height(g, 0.0);
    /* approach 0.012 .. 0.03 mm: the cut reaches the flat at PLATEAU_MM / KP_EPS = 0.018 mm */
    double worst[2] = {0, 0}, at[2] = {NAN, NAN}, hs[2] = {1e-5, 1e-6};
    int most = 0, split = 0;
    for (int pass = 0; pass < 2; pass++)
        worst[pass] = worst_change(f, 0.0, z0, 0.0, 1.0, 0.012, 0.03, hs[pass], &at[pass], &most, &split);
    printf("conformal plateau (%.0f mm at %.3f mm): up to %d zones; largest load change over 10 nm of approach "
           "%.4f %% (at %.5f mm), over 1 nm %.5f %% (at %.5f mm)\n",
           PLATEAU_LEN_MM, PLATEAU_MM, most, 100 * worst[0], at[0], 100 * worst[1], at[1]);
    CHECK_MSG(worst[1] < 0.2 * worst[0], "load jumps: %.4f %% over 10 nm, %.4f %% over 1 nm", 100 * worst[0],
              100 * worst[1]);
done:
    dyn_gap_field_free(f);
    dyn_contact_geom_free(g);
    dyn_profile_free(w), dyn_profile_free(r);
}

/* Wheel: 1:40 tread for S >= WALL_S, a straight wall at wall_deg (deg) rising 15 mm, rounded
 * (R 3 mm) into a flat flange top; points every ~0.05 mm of arc (a near-vertical wall spans only a
 * fraction of a mm in S). */
static double wall_deg = 86.0; /* of the wheel in use */
static const double WALL_S = -29.5, WALL_RISE = 15.0, TIP_R = 3.0;
static dyn_profile *walled_wheel(void)
{
    enum { NTOP = 200, NTIP = 100, NW = 300, NT = 1190 };
    static double y[NTOP + NTIP + NW + NT], z[NTOP + NTIP + NW + NT];
    double a = wall_deg * M_PI / 180.0, F1 = -LAMBDA * WALL_S;
    double S_w = WALL_S - WALL_RISE / tan(a), F_w = F1 + WALL_RISE; /* top of the wall */
    /* the rounding: tangent turning from the wall (phi = a) to the flat top (phi = 0) */
    double S_t = S_w - TIP_R * sin(a), F_t = F_w + TIP_R * (1 - cos(a));
    size_t n = 0;
    for (int i = 0; i < NTOP; i++) y[n] = -50.0 + (S_t + 50.0) * i / NTOP, z[n] = F_t, n++;
    for (int i = 0; i < NTIP; i++) {
        double phi = a * i / NTIP;
        y[n] = S_w + TIP_R * (sin(phi) - sin(a)), z[n] = F_w + TIP_R * (cos(phi) - cos(a)), n++;
    }
    for (int i = 0; i < NW; i++) y[n] = S_w + (WALL_S - S_w) * i / NW, z[n] = F1 + WALL_RISE * (NW - i) / NW, n++;
    for (int i = 0; i < NT; i++) y[n] = WALL_S + (30.0 - WALL_S) * i / (NT - 1), z[n] = -LAMBDA * y[n], n++;
    dyn_profile *p = NULL;
    if (dyn_profile_create(&p, DYN_PROFILE_WHEEL, y, z, n, "walled wheel")) fprintf(stderr, "%s\n", dyn_error_message());
    return p;
}

/* Rail: vertical gauge face at y = -28 from z = 30 up to z = 8, a gauge corner of radius 8 mm
 * centred at (-20, 8), a flat top (z = 0) to y = 35; points every ~0.05 mm of arc. */
static const double CORNER_R = 8.0, CORNER_Y = -20.0;
static dyn_profile *cornered_rail(void)
{
    enum { NF = 440, NC = 252, NT = 1100 };
    static double y[NF + NC + NT], z[NF + NC + NT];
    size_t n = 0;
    for (int i = 0; i < NF; i++) y[n] = CORNER_Y - CORNER_R, z[n] = 30.0 - (30.0 - CORNER_R) * i / NF, n++;
    for (int i = 0; i < NC; i++) {
        double th = 0.5 * M_PI * i / NC; /* 0 at the face, pi/2 at the top */
        y[n] = CORNER_Y - CORNER_R * cos(th), z[n] = CORNER_R - CORNER_R * sin(th), n++;
    }
    for (int i = 0; i < NT; i++) y[n] = CORNER_Y + 55.0 * i / (NT - 1), z[n] = 0.0, n++;
    dyn_profile *p = NULL;
    if (dyn_profile_create(&p, DYN_PROFILE_RAIL, y, z, n, "cornered rail")) fprintf(stderr, "%s\n", dyn_error_message());
    return p;
}

static int n_bad_rail_points; /* zones without a finite rail point (wall_approach) */

/* Normal approach (weighted) of the right wheel's zones on its wall, and their count. */
static double wall_approach(const dyn_gap_field *f, double y, double z, int *n_wall)
{
    dyn_gap_zone zones[DYN_GAP_FIELD_MAX_ZONES];
    int n = 0;
    CHECK_OK(dyn_gap_field_zones(f, 1, y, z, 0.0, 0.0, KP_EPS, PROMINENCE_MM, zones, DYN_GAP_FIELD_MAX_ZONES, &n));
    double dn = 0;
    *n_wall = 0;
    for (int k = 0; k < n; k++) {
        /* every zone has a rail point on the rail, also one whose reference point lies beside the
         * gauge face (the vertical line from it misses the head) */
        const dyn_contact_point *c = &zones[k].geo;
        if (!(isfinite(c->y_rail) && isfinite(c->z_rail) && c->s_rail >= 0 && isfinite(c->contact_angle_rad)))
            n_bad_rail_points++;
    }
    for (int k = 0; k < n; k++)
        if (zones[k].geo.y_wheel < WALL_S + 0.5) {
            (*n_wall)++;
            dn = fmax(dn, zones[k].weight * zones[k].overlap_mm * cos(zones[k].geo.contact_angle_rad));
        }
    return dn;
}

static void test_flange_wall(double deg)
{
    wall_deg = deg;
    dyn_profile *w = walled_wheel(), *r = cornered_rail();
    dyn_contact_geom *g = NULL;
    dyn_gap_field *f = NULL;
    if (w && r) {
        dyn_track_geom tg = DYN_TRACK_GEOM_INIT;
        tg.rail_offset_mm[0] = tg.rail_offset_mm[1] = 750.0;
        CHECK_OK(dyn_contact_geom_create(&g, w, w, r, r, &tg));
    }
    if (g) CHECK_OK(dyn_gap_field_create(&f, g, 10.0, 0.02));
    if (!f) goto done;
    /* axle height: wheel-profile height F is at z = F - 1.5 below the rail top (r0 460 mm), so the
     * tread (F <= 0.7 over the rail) is at least 0.8 mm clear and only the wall can touch */
    const double lift = 1.5, z = -460.0 - lift;
    /* Touching: the tangent point of the wall on the corner circle is at angle a from the top; the
     * wall's line through it fixes the shift (wheel-profile S + y = rail y, z = F - lift below the top). */
    double a = wall_deg * M_PI / 180.0, t = tan(a);
    double yc = CORNER_Y - CORNER_R * sin(a), zc = CORNER_R - CORNER_R * cos(a);
    double S_c = WALL_S - (zc + lift + LAMBDA * WALL_S) / t; /* wall point at that height */
    double y0 = yc - S_c;
    int nw = 0;
    double before = wall_approach(f, y0 - 0.01, z, &nw);
    CHECK_MSG(before == 0, "wall zone 0.01 mm before touching (shift %.4f mm): approach %.4f mm", y0 - 0.01, before);
    /* pushed on, 0.02 .. 0.3 mm, or until the wall's lower end (where the rounding starts) reaches
     * the vertical face, after which it is a second contact: the normal approach of a plane on a
     * circle, push x sin a */
    double z_low = -LAMBDA * WALL_S + WALL_RISE - lift; /* the lower end, rail coordinates */
    double push_max = fmin(0.3, (z_low - zc) / t - (yc - (CORNER_Y - CORNER_R)));
    double worst = 0, at = NAN, jump = 0, jat = NAN, prev = NAN;
    const double h = 1e-4;
    for (double y = y0 + 0.02; y <= y0 + push_max; y += h) {
        double dn = wall_approach(f, y, z, &nw), want = (y - y0) * sin(a);
        double e = fabs(dn - want) / want;
        if (e > worst) worst = e, at = y - y0;
        if (!isnan(prev) && fabs(dn - prev) > jump) jump = fabs(dn - prev), jat = y - y0;
        prev = dn;
    }
    printf("flange wall %.1f deg on a gauge corner, pushed up to %.3f mm: normal approach within %.3f %% of push x sin a (worst at push "
           "%.4f mm); largest change over %.0e mm %.2e mm (push %.4f mm), the plane's %.2e mm\n",
           wall_deg, push_max, 100 * worst, at, h, jump, jat, h * sin(a));
    CHECK_MSG(worst < 0.05, "normal approach off by %.1f %% at push %.4f mm", 100 * worst, at);
    CHECK_MSG(jump < 5 * h * sin(a), "normal approach jumps by %.3g mm at push %.4f mm", jump, jat);
    CHECK_MSG(n_bad_rail_points == 0, "%d zones without a finite rail point", n_bad_rail_points);
    n_bad_rail_points = 0;
done:
    dyn_gap_field_free(f);
    dyn_contact_geom_free(g);
    dyn_profile_free(w), dyn_profile_free(r);
}

/* A zone on a worn flange wall whose reference point lies beside the rail head's gauge face (the
 * vertical line from it misses the head) must still get a rail point on the rail: the demo's ws3
 * left wheel after 4 467 km (tests/data/worn) on 60E1 1:20 at 8.66 mm of shift toward its flange,
 * pressed 0.15-0.19 mm below the rigid pose. Before the fix such zones had z_rail = inf and
 * s_rail = -1 (`railwear sim` then refused to write contacts.csv.gz; docs/performance.md, "Where a
 * worn step's time goes"). */
static void test_wall_zone_rail_point(void)
{
    worn_field wf;
    worn_field_open(&wf);
    dyn_profile *r = wf.r;
    dyn_contact_geom *g = wf.g;
    dyn_gap_field *f = wf.f;
    dyn_wheelset_pose pose;
    dyn_contact_side sides[2];
    const double y = -8.66;
    int n_zones = 0, n_bad = 0;
    if (f) CHECK_OK(dyn_contact_rigid(g, y, 0.0, 3.0, &pose, sides));
    double L = r ? dyn_profile_length(r) : 0;
    for (double dz = 0.15; f && dz <= 0.19 + 1e-9; dz += 0.01) {
        dyn_gap_zone zn[DYN_GAP_FIELD_MAX_ZONES];
        int n = 0;
        CHECK_OK(dyn_gap_field_zones(f, 0, y, pose.z_axle_mm + dz, pose.roll_rad, 0.0, KP_EPS, PROMINENCE_MM, zn,
                                     DYN_GAP_FIELD_MAX_ZONES, &n));
        for (int k = 0; k < n; k++, n_zones++) {
            const dyn_contact_point *c = &zn[k].geo;
            if (!(isfinite(c->y_rail) && isfinite(c->z_rail) && c->s_rail >= 0 && c->s_rail <= L &&
                  isfinite(c->contact_angle_rad) && isfinite(c->B)))
                n_bad++;
        }
    }
    printf("worn flange wall beside the gauge face: %d zones, %d without a rail point\n", n_zones, n_bad);
    CHECK(n_zones > 0);
    CHECK_MSG(n_bad == 0, "%d of %d zones without a finite rail point on the rail", n_bad, n_zones);
    worn_field_close(&wf);
}

int main(void)
{
    test_circle_zone();
    test_continuous_load(3.0, 0.05, 2);
    /* shorter waves: 5-7 basins, more segments (zones) than the 8 a wheel once had room for */
    test_continuous_load(2.0, 0.05, 9);
    /* 0.7 mm waves within 3-4 mm of the centre, pressed 0.08 mm in: 10 or more basins in one run,
     * more than the DYN_GAP_FIELD_MAX_BASINS groups it keeps apart, with local maxima appearing and
     * vanishing in its interior (at the tapers) as it shifts; the run reaches at least 5.4 mm from
     * the centre on either side (0.05 mm overlap at the sweep's ends), so its edges are clear of
     * the ripple and no shallow run joins it */
    ripple_window_mm = 3.0;
    test_continuous_load(0.7, 0.08, 9);
    ripple_window_mm = 0;
    test_flange_wall(86.0);
    /* beyond the 85 deg cap of the equivalent vertical gap, nearly vertical */
    test_flange_wall(89.5);
    test_conformal_plateau();
    test_wall_zone_rail_point();
    TEST_MAIN_END();
}
