/* Rigid contact geometry against plane geometry: a 1:20 cone on circular rails, circle on circle,
 * a straight flank at 87 deg on a gauge-corner circle, and the S1002 / 60E1 1:40 flange-contact onset
 * (PHYSICS.md §4). */
#include "dyn/contact.h"
#include "dyn/contact_table.h"
#include "dyn/error.h"
#include "dyn/profile_builtin.h"
#include "test_profile_util.h"
#include "testing.h"

#include <stdlib.h>
#include <string.h>

#ifndef M_PI
#define M_PI 3.14159265358979323846
#endif

static const double RAIL_R = 300.0, LAMBDA = 1.0 / 20.0, WHEEL_R = 60.0, WHEEL_SC = -10.0;
static double cone(double S) { return -LAMBDA * S; }
static double crown(double y) { return RAIL_R - sqrt(RAIL_R * RAIL_R - y * y); }
static double wheel_circle(double S) /* convex, centre above the profile at (SC, -WHEEL_R) */
{
    return -WHEEL_R + sqrt(WHEEL_R * WHEEL_R - (S - WHEEL_SC) * (S - WHEEL_SC));
}

/* Independent plane geometry for the cone on two circular rails: unknowns axle height zc and roll
 * phi; each cone line (in the wheelset frame w = r0 - lambda*(|u| - 750) below the axle) must be at
 * distance R from its rail centre. Returns r_right - r_left. */
static double cone_dr_geometry(double y, double r0, double *phi_out)
{
    double zc = -r0, phi = 0;
    double cyR = 750.0, czR = RAIL_R; /* right rail circle centre (track frame), left at -750 */
    for (int it = 0; it < 100; it++) {
        double F[2], J[2][2];
        for (int side = 0; side < 2; side++) {
            double sg = side ? 1 : -1;
            /* line in wheelset coordinates (u along axle, w down): w = r0 + lambda*750 - lambda*sg*u.
             * Point on line at u = sg*750: (sg*750, r0); direction (sg, -lambda) normalised. */
            for (int k = 0; k < 3; k++) {
                double zc_k = zc + (k == 1 ? 1e-6 : 0), ph = phi + (k == 2 ? 1e-7 : 0);
                double pu = sg * 750.0, pw = r0, du = sg, dw = -LAMBDA;
                double c = cos(ph), s = sin(ph);
                double Py = y + pu * c - pw * s, Pz = zc_k + pu * s + pw * c;
                double Dy = du * c - dw * s, Dz = du * s + dw * c, dn = hypot(Dy, Dz);
                double cy = sg * cyR, cz = czR;
                /* signed distance from the rail centre to the line minus R */
                double dist = fabs((cy - Py) * Dz - (cz - Pz) * Dy) / dn - RAIL_R;
                if (k == 0) F[side] = dist;
                else J[side][k - 1] = (dist - F[side]) / (k == 1 ? 1e-6 : 1e-7);
            }
        }
        double det = J[0][0] * J[1][1] - J[0][1] * J[1][0];
        double dz = (-F[0] * J[1][1] + F[1] * J[0][1]) / det, dp = (-F[1] * J[0][0] + F[0] * J[1][0]) / det;
        zc += dz, phi += dp;
        if (fabs(dz) < 1e-12 && fabs(dp) < 1e-15) break;
    }
    /* tangent points: foot of the perpendicular from each centre; rolling radius = distance from
     * the axle measured perpendicular to the axle */
    double r[2];
    for (int side = 0; side < 2; side++) {
        double sg = side ? 1 : -1, c = cos(phi), s = sin(phi);
        double pu = sg * 750.0, pw = r0, du = sg, dw = -LAMBDA;
        double Py = y + pu * c - pw * s, Pz = zc + pu * s + pw * c;
        double Dy = du * c - dw * s, Dz = du * s + dw * c, dn = hypot(Dy, Dz);
        Dy /= dn, Dz /= dn;
        double cy = sg * 750.0, cz = RAIL_R;
        double t = (cy - Py) * Dy + (cz - Pz) * Dz;
        double Ty = Py + t * Dy - y, Tz = Pz + t * Dz - zc; /* relative to the axle centre */
        double w = -Ty * s + Tz * c;                        /* component perpendicular to the axle */
        r[side] = w;
    }
    *phi_out = phi;
    return r[1] - r[0];
}

static void test_cone_on_arc(void)
{
    dyn_profile *w = make_analytic_profile(DYN_PROFILE_WHEEL, cone, -60, 60, 0.25);
    dyn_profile *r = make_analytic_profile(DYN_PROFILE_RAIL, crown, -35, 35, 0.1);
    CHECK(w && r);
    if (!w || !r) return;
    dyn_track_geom tg = DYN_TRACK_GEOM_INIT;
    tg.rail_offset_mm[0] = tg.rail_offset_mm[1] = 750.0; /* crowns under the measuring circles */
    dyn_contact_geom *g = NULL;
    CHECK_OK(dyn_contact_geom_create(&g, w, w, r, r, &tg));
    if (!g) return;
    for (double y = -8; y <= 8.01; y += 2) {
        dyn_wheelset_pose pose;
        dyn_contact_side sides[2];
        CHECK_OK(dyn_contact_rigid(g, y, 0.0, 0.5, &pose, sides));
        double phi;
        double dr_ref = cone_dr_geometry(y, 460.0, &phi);
        double dr = sides[1].pt[sides[1].primary].rolling_radius_mm - sides[0].pt[sides[0].primary].rolling_radius_mm;
        CHECK_NEAR(dr, dr_ref, 2e-5);
        CHECK_NEAR(pose.roll_rad, phi, 1e-8);
        /* held level (roll 0), each wheel touching its rail: exactly dr = 2 y / 20 (PHYSICS.md §4) */
        double r_level[2];
        for (int side = 0; side < 2; side++) {
            dyn_wheelset_pose level = {y, -460.0, 0.0, 0.0};
            double gap;
            CHECK_OK(dyn_contact_min_gap(g, &level, side, &gap));
            level.z_axle_mm += gap;
            dyn_contact_side one;
            CHECK_OK(dyn_contact_side_points(g, &level, side, 0.5, &one));
            r_level[side] = one.pt[one.primary].rolling_radius_mm;
        }
        CHECK_NEAR(r_level[1] - r_level[0], 2 * y * LAMBDA, 2e-5);
        CHECK(sides[0].n == 1 && sides[1].n == 1);
        /* the tread contact angle equals the cone angle plus the roll */
        CHECK_NEAR(sides[1].pt[0].contact_angle_rad, -atan(LAMBDA) + phi, 1e-4);
        CHECK_NEAR(sides[0].pt[0].contact_angle_rad, atan(LAMBDA) + phi, 1e-4);
    }
    dyn_contact_geom_free(g);
    dyn_profile_free(w), dyn_profile_free(r);
}

/* geometry with wheel w and rail r on both sides, rail origins 750 mm from the centre (NULL on error) */
static dyn_contact_geom *geom_750(const dyn_profile *w, const dyn_profile *r)
{
    dyn_track_geom tg = DYN_TRACK_GEOM_INIT;
    tg.rail_offset_mm[0] = tg.rail_offset_mm[1] = 750.0;
    dyn_contact_geom *g = NULL;
    CHECK_OK(dyn_contact_geom_create(&g, w, w, r, r, &tg));
    return g;
}

/* the level wheelset at shift y, lowered until its right wheel just touches */
static dyn_wheelset_pose touching_right(const dyn_contact_geom *g, double y)
{
    dyn_wheelset_pose pose = {y, -460.0, 0.0, 0.0};
    double gap = 0;
    CHECK_OK(dyn_contact_min_gap(g, &pose, 1, &gap));
    pose.z_axle_mm += gap;
    return pose;
}

static void test_circle_on_circle(void)
{
    dyn_profile *w = make_analytic_profile(DYN_PROFILE_WHEEL, wheel_circle, -50, 30, 0.1);
    dyn_profile *r = make_analytic_profile(DYN_PROFILE_RAIL, crown, -35, 35, 0.1);
    CHECK(w && r);
    if (!w || !r) return;
    dyn_contact_geom *g = geom_750(w, r);
    for (double y = -6; g && y <= 6.01; y += 3) {
        dyn_wheelset_pose pose = touching_right(g, y);
        dyn_contact_side side;
        CHECK_OK(dyn_contact_side_points(g, &pose, 1, 0.5, &side));
        /* plane geometry: wheel circle centre (track) and rail circle centre; the contact point
         * lies on the line between them at distance RAIL_R from the rail centre */
        double wcy = y + 750.0 + WHEEL_SC, wcz = pose.z_axle_mm + 460.0 - WHEEL_R;
        double rcy = 750.0, rcz = RAIL_R;
        double d = hypot(wcy - rcy, wcz - rcz);
        CHECK_NEAR(d, RAIL_R + WHEEL_R, 1e-4); /* touching */
        double py = rcy + (wcy - rcy) * RAIL_R / d, pz = rcz + (wcz - rcz) * RAIL_R / d;
        const dyn_contact_point *cp = &side.pt[side.primary];
        CHECK_NEAR(cp->y_track, py, 2e-3);
        CHECK_NEAR(cp->z_track, pz, 1e-4);
        CHECK_NEAR(cp->contact_angle_rad, atan((wcy - rcy) / (rcz - wcz)), 1e-5);
        CHECK_NEAR(cp->curv_rail_lat, 1.0 / RAIL_R, 1e-5);
        CHECK_NEAR(cp->curv_wheel_lat, 1.0 / WHEEL_R, 1e-5);
        CHECK_NEAR(cp->gap_mm, 0.0, 1e-6);
    }
    dyn_contact_geom_free(g);
    dyn_profile_free(w), dyn_profile_free(r);
}

/* A worn flange face: a straight flank at 87 deg (every sample steeper than the 85 deg beyond which
 * the wheel sampling once skipped points, so the geometry could not even be built) touching a 13 mm
 * gauge-corner circle. Plane geometry: the contact lies where the circle's tangent is at 87 deg,
 * y = -R sin 87, z = R (1 - cos 87), contact angle 87 deg. */
static const double CORNER_R = 13.0, FLANK_RAD = 87.0 * M_PI / 180;
static double flank(double S) { return -tan(FLANK_RAD) * S; }
static double corner(double y) { return CORNER_R - sqrt(CORNER_R * CORNER_R - y * y); }

static void test_steep_flank(void)
{
    dyn_profile *w = make_analytic_profile(DYN_PROFILE_WHEEL, flank, -0.6, 0.6, 0.01);
    dyn_profile *r = make_analytic_profile(DYN_PROFILE_RAIL, corner, -12.999, 6.0, 0.002);
    CHECK(w && r);
    if (!w || !r) return;
    dyn_contact_geom *g = geom_750(w, r);
    for (double dy = -0.2; g && dy <= 0.21; dy += 0.2) {
        /* the flank's S = 0 sits at rail y = shift */
        dyn_wheelset_pose pose = touching_right(g, -CORNER_R * sin(FLANK_RAD) + dy);
        dyn_contact_side side;
        CHECK_OK(dyn_contact_side_points(g, &pose, 1, 0.5, &side));
        if (side.n < 1) continue;
        const dyn_contact_point *cp = &side.pt[side.primary];
        CHECK_NEAR(cp->y_rail, -CORNER_R * sin(FLANK_RAD), 2e-3);
        CHECK_NEAR(cp->z_rail, CORNER_R * (1 - cos(FLANK_RAD)), 2e-3);
        CHECK_NEAR(fabs(cp->contact_angle_rad), FLANK_RAD, 1e-3);
        CHECK_NEAR(cp->gap_mm, 0.0, 1e-6);
    }
    dyn_contact_geom_free(g);
    dyn_profile_free(w), dyn_profile_free(r);
}

/* S1002 on 60E1 1:40, gauge 1435, back-to-back 1360: the right flange takes over between 5 and
 * 6.5 mm (PHYSICS.md §4: jumps near 5.6-6 mm), with two-point contact reported at the jump.
 * Flange contact = the primary point on the flange flank, contact angle above 0.6 rad (34 deg);
 * the earlier jump onto the flange root (about 17 deg, near 5 mm) is reported, not counted. */
static void test_s1002_60e1(void)
{
    dyn_profile *w = NULL, *r = NULL;
    CHECK_OK(dyn_profile_builtin(&w, "s1002", 0.1, 0));
    CHECK_OK(dyn_profile_builtin(&r, "60e1", 0.1, atan(1.0 / 40.0)));
    if (!w || !r) return;
    dyn_track_geom tg = DYN_TRACK_GEOM_INIT;
    dyn_contact_geom *g = NULL;
    dyn_contact_table *t = NULL;
    CHECK_OK(dyn_contact_geom_create(&g, w, w, r, r, &tg));
    if (g) CHECK_OK(dyn_contact_table_build(&t, g, -10, 10, 0.1, 0.0, 2.0, DYN_TABLE_ROLL_FREE));
    if (!t) goto done;
    const double *jumps;
    size_t nj = dyn_contact_table_jumps(t, &jumps);
    printf("S1002/60E1 1:40 jumps at y =");
    for (size_t k = 0; k < nj; k++) printf(" %.3f", jumps[k]);
    printf(" mm\n");
    /* first jump for y > 0 that puts the primary contact onto the flange */
    double y_flange = NAN;
    for (size_t k = 0; k < nj && isnan(y_flange); k++) {
        if (jumps[k] <= 0) continue;
        dyn_contact_row a, b;
        CHECK_OK(dyn_contact_table_eval(t, jumps[k] - 2e-3, &a));
        CHECK_OK(dyn_contact_table_eval(t, jumps[k] + 2e-3, &b));
        if (b.side[1].pt[b.side[1].primary].contact_angle_rad < -0.6 && isnan(y_flange)) {
            y_flange = jumps[k];
            /* never smoothed: 2 um either side of the jump the contact angles differ by the jump */
            CHECK(a.side[1].pt[a.side[1].primary].contact_angle_rad -
                      b.side[1].pt[b.side[1].primary].contact_angle_rad > 0.3);
        }
    }
    /* two-point contact: two touching points more than 5 mm apart on the wheel (tread + flange) */
    double y_two = NAN;
    for (size_t i = 0; i < dyn_contact_table_size(t) && isnan(y_two); i++) {
        const dyn_contact_row *row = dyn_contact_table_row(t, i);
        const dyn_contact_side *rs = &row->side[1];
        for (int p = 0; p < rs->n; p++)
            for (int q = p + 1; q < rs->n; q++)
                if (row->y_mm > 0 && rs->pt[p].gap_mm < 5e-3 && rs->pt[q].gap_mm < 5e-3 &&
                    fabs(rs->pt[p].y_wheel - rs->pt[q].y_wheel) > 5.0)
                    y_two = row->y_mm;
    }
    printf("flange-flank contact begins at y = %.3f mm, two-point (tread + flange root) at %.3f mm\n",
           y_flange, y_two);
    CHECK(y_flange >= 5.0 && y_flange <= 6.5);
    CHECK(y_two >= 4.5 && y_two <= y_flange);
    /* symmetric profiles: the jumps come in +/- pairs */
    for (size_t k = 0; k < nj; k++) {
        int mirrored = 0;
        for (size_t l = 0; l < nj; l++) mirrored |= fabs(jumps[k] + jumps[l]) < 3e-3;
        CHECK_MSG(mirrored, "jump at %.4f has no mirror image", jumps[k]);
    }
    /* part of the table (the dynamics builds the rows around its start only): the grid rows that
     * bracket 3.05..7.45 mm, i.e. rows 130..175,
     * y = 3..7.5 mm, across the flange jumps, are the whole table's rows from the one at 3 mm on,
     * jump rows included, to the bit */
    dyn_contact_table *part = NULL;
    CHECK_OK(dyn_contact_table_build_part(&part, g, -10, 10, 0.1, 3.05, 7.45, 0.0, 2.0, DYN_TABLE_ROLL_FREE));
    size_t i0 = 0;
    while (i0 < dyn_contact_table_size(t) && dyn_contact_table_row(t, i0)->y_mm < 3.0 - 1e-9) i0++;
    if (part) {
        size_t np = dyn_contact_table_size(part);
        CHECK(np > 46 && i0 + np <= dyn_contact_table_size(t)); /* 46 grid rows and the jumps' rows */
        for (size_t i = 0; i < np && i0 + i < dyn_contact_table_size(t); i++)
            CHECK_MSG(!memcmp(dyn_contact_table_row(part, i), dyn_contact_table_row(t, i0 + i), sizeof(dyn_contact_row)),
                      "row %zu of the part (y = %.4f mm) differs from the whole table's", i, dyn_contact_table_row(part, i)->y_mm);
        CHECK(fabs(dyn_contact_table_row(part, np - 1)->y_mm - 7.5) < 1e-9);
    }
    dyn_contact_table_free(part);
    dyn_contact_row a, b;
    /* dr is odd in y for identical left/right profiles */
    CHECK_OK(dyn_contact_table_eval(t, 2.5, &a));
    CHECK_OK(dyn_contact_table_eval(t, -2.5, &b));
    CHECK_NEAR(a.dr_mm, -b.dr_mm, 1e-6);
done:
    dyn_contact_table_free(t);
    dyn_contact_geom_free(g);
    dyn_profile_free(w), dyn_profile_free(r);
}

int main(void)
{
    test_cone_on_arc();
    test_circle_on_circle();
    test_steep_flank();
    test_s1002_60e1();
    TEST_MAIN_END();
}
