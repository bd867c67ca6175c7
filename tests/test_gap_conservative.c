/* The gap field's normal contact forces must derive from a potential, as an elastic contact's do: a
 * force field with a potential does no work around a closed path (a conservation law). For new S1002
 * on 60E1 1:20 (the demo's wheels and rails), one wheel pressed to 70 kN at the rigid pose's roll, on
 * its tread, flange root and flange, the work of the zones' forces (each zone's Hertz load from its
 * normal approach, times its weight, along its normal: the law of sim.c) around circles of 5 um radius
 * in the (lateral shift, axle height) plane must stay below 1 % of |F| x radius.
 *
 * Known exception, not tested here (docs/performance.md, "Cases to whoever asks next"): on a worn
 * flange with two contact bands 12 deg apart (the demo's ws1 left after 930 km) the same loop gives
 * 2-18 % of |F| x radius, a likely source of a sustained 235 Hz vibration of the wheelset. */
#include "dyn/contact.h"
#include "dyn/error.h"
#include "dyn/hertz.h"
#include "dyn/profile_builtin.h"
#include "dyn/wheel_contact.h"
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

int main(void)
{
    dyn_profile *w = NULL, *r = NULL;
    dyn_contact_geom *g = NULL;
    dyn_gap_field *f = NULL;
    estar = dyn_hertz_estar(mat.E_mm, mat.nu, mat.E_mm, mat.nu);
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
    }
    dyn_gap_field_free(f);
    dyn_contact_geom_free(g);
    dyn_profile_free(w);
    dyn_profile_free(r);
    TEST_MAIN_END();
}
