/* The gap field's normal contact forces must derive from a potential, as an elastic contact's do: a
 * force field with a potential does no work around a closed path (a conservation law). For new S1002
 * on 60E1 1:20 (the demo's wheels and rails), one wheel pressed to 70 kN at the rigid pose's roll, on
 * its tread, flange root and flange, the work of the zones' forces (each zone's Hertz load from its
 * normal approach, times its weight, along its normal: the law of sim.c) around circles of 5 um radius
 * in the (lateral shift, axle height) plane must stay below 1 % of |F| x radius.
 *
 * Known exception, not tested here (docs/performance.md, "Cases to whoever asks next"): on a worn
 * flange with two contact bands 12 deg apart (the demo's ws1 left after 930 km) the same loop gives
 * 2-18 % of |F| x radius, a likely source of a sustained 235 Hz vibration of the wheelset.
 *
 * The strip law (dyn_gap_field_strips, docs/theory.md §8.2) is a gradient by construction. Checked:
 *  - its work around the loops above and around +-0.04 mm squares on the demo's ws3 left wheel after
 *    4 467 km (tests/data/worn), tread and worn flange wall both in contact, where the zones' loads
 *    gain 6-35 % of |F| x side, stays below 0.1 %; and along an open path it equals the fall of U
 *    (energy conservation) within 0.1 %;
 *  - against Hertz: a cylindrical tread on a rail crown of the rolling radius (460 mm) gives a circular
 *    patch, A = B = 1/920 /mm, for which the strips' load must equal Hertz's within 1 % at 0.02-0.1 mm
 *    approach;
 *  - the zones' shares (weight x c x strip_mm2) add up to the strips' normal load within 2 %. */
#include "dyn/contact.h"
#include "dyn/error.h"
#include "dyn/hertz.h"
#include "dyn/profile_builtin.h"
#include "dyn/profile_io.h"
#include "dyn/wheel_contact.h"
#include "test_profile_util.h"
#include "test_worn_field.h"
#include "testing.h"

#include <stdlib.h>

#ifndef M_PI
#define M_PI 3.14159265358979323846
#endif

#define PROMINENCE_MM 0.02 /* the dynamics' zone prominence scale (sim.c) */
#define LOOP_R_MM 0.005
#define LOOP_SEGMENTS 400

static double estar;
static const dyn_contact_material mat = DYN_CONTACT_MATERIAL_INIT; /* the dynamics' default */

/* Normal force of one side's zones on the wheel, track frame (lateral, vertical; z down). */
static int zone_force(const dyn_gap_field *f, int side, double y, double z, double roll, double *fy, double *fz)
{
    dyn_gap_zone zn[DYN_GAP_FIELD_MAX_ZONES];
    int n = 0, rc = dyn_gap_field_zones(f, side, y, z, roll, 0.0, mat.kp_epsilon, PROMINENCE_MM, zn, DYN_GAP_FIELD_MAX_ZONES, &n);
    *fy = *fz = 0;
    for (int i = 0; rc == 0 && i < n; i++) {
        double d = zn[i].geo.contact_angle_rad, approach = zn[i].overlap_mm * cos(d), N = 0;
        double A = zn[i].geo.A, B = zn[i].geo.B;
        if (!(B > mat.b_min_ratio * A)) B = mat.b_min_ratio * A; /* as sim.c on conformal zones */
        if (approach > 0) rc = dyn_hertz_force_from_approach(A, B, approach, estar, &N, NULL);
        N *= zn[i].weight;
        *fy += N * sin(d), *fz -= N * cos(d);
    }
    return rc;
}

/* Work of the zone forces once around a circle (counter-clockwise in y, z) centred at the pose. */
static int loop_work(const dyn_gap_field *f, int side, double y, double z, double roll, double *w)
{
    *w = 0;
    for (int m = 0; m < LOOP_SEGMENTS; m++) {
        double t0 = 2 * M_PI * m / LOOP_SEGMENTS, t1 = 2 * M_PI * (m + 1) / LOOP_SEGMENTS, tm = 0.5 * (t0 + t1);
        double fy, fz;
        int rc = zone_force(f, side, y + LOOP_R_MM * cos(tm), z + LOOP_R_MM * sin(tm), roll, &fy, &fz);
        if (rc) return rc;
        *w += fy * LOOP_R_MM * (cos(t1) - cos(t0)) + fz * LOOP_R_MM * (sin(t1) - sin(t0));
    }
    return 0;
}

/* The strip law's force (lateral, vertical) and energy at a pose of one side; the roll is held. */
static double c_strip;
static int strip_force(const dyn_gap_field *f, int side, double y, double z, double roll, double *fy, double *fz,
                       double *U)
{
    double qr;
    return dyn_gap_field_strips(f, side, y, z, roll, 0.0, c_strip, fy, fz, &qr, U);
}

/* Work of the strip forces along the polygon p[0..n-1] (closed if p[n-1] == p[0]), midpoint rule on
 * sub-segments of at most 0.2 um. */
static int strip_path_work(const dyn_gap_field *f, int side, double roll, const double (*p)[2], int n, double *w)
{
    *w = 0;
    for (int k = 0; k + 1 < n; k++) {
        double dy = p[k + 1][0] - p[k][0], dz = p[k + 1][1] - p[k][1];
        int m = (int)ceil(hypot(dy, dz) / 2e-4);
        for (int j = 0; j < m; j++) {
            double t = (j + 0.5) / m, fy, fz, U;
            int rc = strip_force(f, side, p[k][0] + t * dy, p[k][1] + t * dz, roll, &fy, &fz, &U);
            if (rc) return rc;
            *w += (fy * dy + fz * dz) / m;
        }
    }
    return 0;
}

/* The worn wheel: closed squares must take no work, an open path the fall of U. */
static void test_strips_worn(void)
{
    worn_field wf;
    worn_field_open(&wf);
    dyn_contact_geom *g = wf.g;
    dyn_gap_field *f = wf.f;
    const double y = -8.66, side_mm = 0.04;
    dyn_wheelset_pose pose;
    dyn_contact_side sides[2];
    if (f) CHECK_OK(dyn_contact_rigid(g, y, 0.0, 3.0, &pose, sides));
    for (double press = 0.05; f && press < 0.21; press *= 2) {
        double z = pose.z_axle_mm + press, fy, fz, U0, U1, wk, wo;
        const double sq[5][2] = {{y - side_mm, z - side_mm}, {y + side_mm, z - side_mm}, {y + side_mm, z + side_mm},
                                 {y - side_mm, z + side_mm}, {y - side_mm, z - side_mm}};
        const double open[3][2] = {{y - side_mm, z - side_mm}, {y + side_mm, z - side_mm}, {y + side_mm, z + side_mm}};
        CHECK_OK(strip_force(f, 0, y, z, pose.roll_rad, &fy, &fz, &U0));
        double sy = fy, sz = fz;
        CHECK_OK(strip_path_work(f, 0, pose.roll_rad, sq, 5, &wk));
        CHECK_OK(strip_path_work(f, 0, pose.roll_rad, open, 3, &wo));
        CHECK_OK(strip_force(f, 0, open[0][0], open[0][1], pose.roll_rad, &fy, &fz, &U0));
        CHECK_OK(strip_force(f, 0, open[2][0], open[2][1], pose.roll_rad, &fy, &fz, &U1));
        double scale = hypot(sy, sz) * 2 * side_mm;
        /* the zones' normal loads share: weight x c x strip_mm2 along each zone's normal */
        dyn_gap_zone zn[DYN_GAP_FIELD_MAX_ZONES];
        int n = 0;
        CHECK_OK(dyn_gap_field_zones(f, 0, y, z, pose.roll_rad, 0.0, mat.kp_epsilon, PROMINENCE_MM, zn,
                                     DYN_GAP_FIELD_MAX_ZONES, &n));
        double zy = 0, zz = 0;
        for (int i = 0; i < n; i++) {
            double d = zn[i].geo.contact_angle_rad, N = zn[i].weight * c_strip * zn[i].strip_mm2;
            zy += N * sin(d), zz -= N * cos(d);
        }
        printf("worn wheel, y %.2f mm, pressed %.2f mm: strips Fy %.0f N, Fz %.0f N; square work %.3g N mm "
               "(%.4f %% of |F| side); open path %.1f N mm, U fall %.1f N mm; zones' shares Fy %.0f Fz %.0f N\n",
               y, press, sy, sz, wk, 100 * fabs(wk) / scale, wo, U0 - U1, zy, zz);
        CHECK_MSG(fabs(wk) < 1e-3 * scale, "square work %.3g N mm against |F| side %.3g N mm", wk, scale);
        CHECK_MSG(fabs(wo - (U0 - U1)) < 1e-3 * fabs(U0 - U1) + 1e-6 * scale, "open path %.6g against U fall %.6g",
                  wo, U0 - U1);
        double Fn = hypot(sy, sz), Fz_share = hypot(zy, zz);
        CHECK_MSG(fabs(Fz_share - Fn) < 0.02 * Fn, "zones' shares %.0f N against the strips' %.0f N", Fz_share, Fn);
    }
    worn_field_close(&wf);
}

static double flat_tread(double S) { (void)S; return 0.0; }
static double crown_460(double y) { return 460.0 - sqrt(460.0 * 460.0 - y * y); }

/* A cylindrical tread on a crown of the rolling radius: a circular Hertz patch. */
static void test_strips_hertz_circle(void)
{
    dyn_profile *w = make_analytic_profile(DYN_PROFILE_WHEEL, flat_tread, -60, 60, 0.25);
    dyn_profile *r = make_analytic_profile(DYN_PROFILE_RAIL, crown_460, -35, 35, 0.1);
    CHECK(w && r);
    dyn_track_geom tg = DYN_TRACK_GEOM_INIT;
    tg.rail_offset_mm[0] = tg.rail_offset_mm[1] = 750.0; /* crowns under the measuring circles */
    dyn_contact_geom *g = NULL;
    dyn_gap_field *f = NULL;
    if (w && r) CHECK_OK(dyn_contact_geom_create(&g, w, w, r, r, &tg));
    if (g) CHECK_OK(dyn_gap_field_create(&f, g, 5.0, 0.02));
    dyn_wheelset_pose pose;
    dyn_contact_side sides[2];
    if (f) CHECK_OK(dyn_contact_rigid(g, 0.0, 0.0, 3.0, &pose, sides));
    const double A = 1.0 / (2 * 460.0), B = 1.0 / (2 * 460.0);
    for (double d = 0.02; f && d < 0.101; d += 0.04) {
        double fy, fz, U, N = 0;
        CHECK_OK(strip_force(f, 0, 0.0, pose.z_axle_mm + d, pose.roll_rad, &fy, &fz, &U));
        CHECK_OK(dyn_hertz_force_from_approach(A, B, d, estar, &N, NULL));
        printf("circular patch, approach %.2f mm: strips %.1f N, Hertz %.1f N (%+.2f %%)\n", d, -fz, N,
               100 * (-fz / N - 1));
        CHECK_MSG(fabs(-fz / N - 1) < 0.01, "approach %.2f mm: strips %.1f N against Hertz %.1f N", d, -fz, N);
    }
    dyn_gap_field_free(f);
    dyn_contact_geom_free(g);
    dyn_profile_free(w);
    dyn_profile_free(r);
}

int main(void)
{
    dyn_profile *w = NULL, *r = NULL;
    dyn_contact_geom *g = NULL;
    dyn_gap_field *f = NULL;
    estar = dyn_hertz_estar(mat.E_mm, mat.nu, mat.E_mm, mat.nu);
    c_strip = estar / sqrt(2.0); /* as sim.c */
    CHECK_OK(dyn_profile_builtin(&w, "s1002", 0.1, 0));
    CHECK_OK(dyn_profile_builtin(&r, "60e1", 0.1, atan(1.0 / 20.0)));
    dyn_track_geom tg = {1435, 14, 1360, -70, 460, {NAN, NAN}, {0, 0}, {0, 0}, {0, 0}};
    if (w && r) CHECK_OK(dyn_contact_geom_create(&g, w, w, r, r, &tg));
    if (g) CHECK_OK(dyn_gap_field_create(&f, g, 14.0, 0.02));
    /* left wheel toward its flange: tread, flange root, flange */
    const double shifts[] = {-5.5, -6.0, -6.5};
    for (int k = 0; f && k < 3; k++) {
        dyn_wheelset_pose pose;
        dyn_contact_side sides[2];
        CHECK_OK(dyn_contact_rigid(g, shifts[k], 0.0, 3.0, &pose, sides));
        double z = pose.z_axle_mm, fy = 0, fz = 0, wk = 0;
        /* press the wheel down until it carries 70 kN (0.5 um steps) */
        while (zone_force(f, 0, shifts[k], z, pose.roll_rad, &fy, &fz) == 0 && -fz < 70e3 && z < pose.z_axle_mm + 1)
            z += 0.0005;
        CHECK_MSG(-fz >= 70e3 && -fz < 75e3, "y %.1f mm: vertical force %.0f N", shifts[k], -fz);
        CHECK_OK(loop_work(f, 0, shifts[k], z, pose.roll_rad, &wk));
        double scale = hypot(fy, fz) * LOOP_R_MM;
        printf("y %.1f mm: Fy %.0f N, Fz %.0f N, loop work %.3f N mm (%.2f %% of |F| r)\n", shifts[k], fy, fz, wk,
               100 * fabs(wk) / scale);
        CHECK_MSG(fabs(wk) < 0.01 * scale, "y %.1f mm: loop work %.3g N mm against |F| r %.3g N mm", shifts[k], wk, scale);
        /* the strip law around the same circle */
        double circle[LOOP_SEGMENTS + 1][2], sy, sz, U, ws = 0;
        for (int m = 0; m <= LOOP_SEGMENTS; m++) {
            double t = 2 * M_PI * m / LOOP_SEGMENTS;
            circle[m][0] = shifts[k] + LOOP_R_MM * cos(t), circle[m][1] = z + LOOP_R_MM * sin(t);
        }
        CHECK_OK(strip_force(f, 0, shifts[k], z, pose.roll_rad, &sy, &sz, &U));
        CHECK_OK(strip_path_work(f, 0, pose.roll_rad, (const double(*)[2])circle, LOOP_SEGMENTS + 1, &ws));
        double sscale = hypot(sy, sz) * LOOP_R_MM;
        printf("  strips: Fy %.0f N, Fz %.0f N, loop work %.3g N mm (%.4f %% of |F| r)\n", sy, sz, ws,
               100 * fabs(ws) / sscale);
        CHECK_MSG(fabs(ws) < 1e-3 * sscale, "y %.1f mm: strips' loop work %.3g N mm", shifts[k], ws);
    }
    dyn_gap_field_free(f);
    dyn_contact_geom_free(g);
    dyn_profile_free(w);
    dyn_profile_free(r);
    test_strips_worn();
    test_strips_hertz_circle();
    TEST_MAIN_END();
}
