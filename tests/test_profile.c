/* Profile model: spline geometry against analytic circles, transformations, validation. */
#include "dyn/error.h"
#include "dyn/profile.h"
#include "testing.h"

#include <stdint.h>
#include <stdlib.h>
#include <string.h>

#define PI 3.14159265358979323846

/* Points on an arc of radius R centred at (0, R) in the z-down frame (a rail crown). */
static dyn_profile *crown_arc(double R, double half_angle, size_t n)
{
    double *y = malloc(n * sizeof *y), *z = malloc(n * sizeof *z);
    for (size_t i = 0; i < n; i++) {
        double t = -half_angle + 2 * half_angle * (double)i / (double)(n - 1);
        y[i] = R * sin(t);
        z[i] = R - R * cos(t);
    }
    dyn_profile *p = NULL;
    dyn_profile_create(&p, DYN_PROFILE_RAIL, y, z, n, "arc");
    free(y), free(z);
    return p;
}

static void test_circle_geometry(void)
{
    const double R = 80.0;
    dyn_profile *p = crown_arc(R, 0.5, 201);
    CHECK(p != NULL);
    if (!p) return;
    CHECK_NEAR(dyn_profile_length(p), R * 1.0, 1e-3 * R * 1.0 / 200); /* chord vs arc */
    for (double s = 5; s < dyn_profile_length(p) - 5; s += 7.3) {
        dyn_profile_point pt;
        CHECK_OK(dyn_profile_eval(p, s, &pt));
        /* on the circle, with curvature 1/R; the tangent turns clockwise (z down, centre below) */
        CHECK_NEAR(hypot(pt.y, pt.z - R), R, 1e-6);
        CHECK_NEAR(fabs(pt.curvature), 1.0 / R, 1e-6);
        CHECK_NEAR(pt.ty * pt.y + pt.tz * (pt.z - R), 0.0, 1e-6); /* tangent ⟂ radius */
    }
    double z, dzdy;
    CHECK_OK(dyn_profile_z_at_y(p, 10.0, &z, &dzdy));
    CHECK_NEAR(z, R - sqrt(R * R - 100.0), 1e-7);
    CHECK_NEAR(dzdy, 10.0 / sqrt(R * R - 100.0), 1e-6);
    CHECK(dyn_profile_z_at_y(p, 1000.0, &z, &dzdy) == DYN_ENOTFOUND);

    dyn_profile *r = NULL;
    CHECK_OK(dyn_profile_resample(&r, p, 0.25));
    if (r) {
        const double *ry = dyn_profile_y(r), *rz = dyn_profile_z(r);
        double worst = 0;
        for (size_t i = 0; i < dyn_profile_size(r); i++) worst = fmax(worst, fabs(hypot(ry[i], rz[i] - R) - R));
        CHECK(worst < 1e-6);
        CHECK(dyn_profile_size(r) >= (size_t)(dyn_profile_length(p) / 0.25));
    }
    dyn_profile_free(r);

    /* rotate by +a (cant toward the track centre): top moves to y = +R sin a, field side rises */
    const double a = atan(1.0 / 40.0);
    CHECK_OK(dyn_profile_rotate(p, a));
    double best_y = 0, best_z = 1e9;
    for (double yy = -20; yy <= 20; yy += 0.001)
        if (dyn_profile_z_at_y(p, yy, &z, NULL) == 0 && z < best_z) best_z = z, best_y = yy;
    CHECK_NEAR(best_y, R * sin(a), 2e-3);
    /* rotation about a point on the circle: */
    /* the new top lies at distance R from the rotated centre (R sin a, R cos a): z = R cos a - R */
    CHECK_NEAR(best_z, R * cos(a) - R, 1e-5);

    /* mirror: y -> -y keeps canonical order (first y smallest) */
    CHECK_OK(dyn_profile_mirror(p));
    CHECK(dyn_profile_y(p)[0] < dyn_profile_y(p)[dyn_profile_size(p) - 1]);
    CHECK_OK(dyn_profile_z_at_y(p, -R * sin(a), &z, NULL));
    CHECK_NEAR(z, R * cos(a) - R, 1e-5);

    CHECK_OK(dyn_profile_shift(p, 1.5, -2.0));
    CHECK_OK(dyn_profile_z_at_y(p, -R * sin(a) + 1.5, &z, NULL));
    CHECK_NEAR(z, R * cos(a) - R - 2.0, 1e-5);

    dyn_profile *c = NULL;
    CHECK_OK(dyn_profile_copy(&c, p));
    if (c) {
        CHECK(dyn_profile_size(c) == dyn_profile_size(p));
        CHECK(dyn_profile_get_kind(c) == DYN_PROFILE_RAIL);
        CHECK(strcmp(dyn_profile_source(c), "arc") == 0);
    }
    dyn_profile_free(c);
    dyn_profile_free(p);
}

static void test_validation(void)
{
    dyn_profile *p = NULL;
    /* reversed order is accepted and put in canonical order */
    double y1[] = {10, 5, 0, -5, -10}, z1[] = {1, 0.2, 0, 0.2, 1};
    CHECK_OK(dyn_profile_create(&p, DYN_PROFILE_RAIL, y1, z1, 5, "rev"));
    if (p) CHECK(dyn_profile_y(p)[0] == -10);
    dyn_profile_free(p);

    /* metres instead of mm: total length 0.02 */
    double y2[] = {-0.01, 0, 0.01}, z2[] = {0, 0, 0};
    CHECK(dyn_profile_create(&p, DYN_PROFILE_RAIL, y2, z2, 3, "metres.csv") == DYN_EINPUT);
    CHECK(strstr(dyn_error_message(), "metres.csv") != NULL);
    CHECK(strstr(dyn_error_message(), "length") != NULL);

    /* NaN */
    double y3[] = {-10, NAN, 10}, z3[] = {0, 0, 0};
    CHECK(dyn_profile_create(&p, DYN_PROFILE_RAIL, y3, z3, 3, "nan.csv") == DYN_EINPUT);

    /* zig-zag: doubles back */
    double y4[] = {-10, 0, -5, 10}, z4[] = {0, 0, 0.1, 0};
    CHECK(dyn_profile_create(&p, DYN_PROFILE_RAIL, y4, z4, 4, "zigzag.csv") == DYN_EINPUT);
    CHECK(strstr(dyn_error_message(), "double back") != NULL);

    /* self-intersecting loop (no sharp reversal) */
    double y5[] = {-10, 5, 5, 0, 0, 10}, z5[] = {0, 0, 5, 5, -5, -5};
    CHECK(dyn_profile_create(&p, DYN_PROFILE_RAIL, y5, z5, 6, "loop.csv") == DYN_EINPUT);
    CHECK(strstr(dyn_error_message(), "intersects itself") != NULL);

    /* duplicates only */
    double y6[] = {1, 1, 1, 2}, z6[] = {0, 0, 0, 0};
    CHECK(dyn_profile_create(&p, DYN_PROFILE_RAIL, y6, z6, 4, "dup.csv") == DYN_EINPUT);
}

/* dyn_profile_eval_near and dyn_profile_eval_y_near must give dyn_profile_eval's result to the bit
 * whatever the hint (the contact searches rely on it: their results do not change), at knots, ends
 * and outside [0, L]. */
static void test_eval_near(void)
{
    dyn_profile *p = crown_arc(80.0, 0.5, 57);
    CHECK(p != NULL);
    if (!p) return;
    const double *s = dyn_profile_s(p), L = dyn_profile_length(p);
    size_t n = dyn_profile_size(p), bad = 0, tried = 0;
    double probes[400];
    int np = 0;
    for (size_t i = 0; i < n; i++) probes[np++] = s[i];                     /* knots */
    for (size_t i = 0; i + 1 < n; i++) probes[np++] = 0.5 * (s[i] + s[i + 1]); /* mid-intervals */
    probes[np++] = -1.0, probes[np++] = L + 1.0, probes[np++] = nextafter(L, 0);
    const size_t hints[] = {0, 1, 2, n / 2, n - 3, n - 2, n - 1, n, SIZE_MAX};
    for (int k = 0; k < np; k++)
        for (size_t h = 0; h < sizeof hints / sizeof hints[0]; h++) {
            dyn_profile_point a, b;
            size_t hint = hints[h];
            CHECK_OK(dyn_profile_eval(p, probes[k], &a));
            CHECK_OK(dyn_profile_eval_near(p, probes[k], &hint, &b));
            tried++;
            if (memcmp(&a, &b, sizeof a) != 0 || hint != dyn_profile_interval(p, probes[k])) bad++;
            /* the y-only evaluation of the contact geometry's Newton iteration: the same y and ty */
            double y, ty;
            hint = hints[h];
            dyn_profile_eval_y_near(p, probes[k], &hint, &y, &ty);
            if (memcmp(&y, &a.y, sizeof y) != 0 || memcmp(&ty, &a.ty, sizeof ty) != 0 ||
                hint != dyn_profile_interval(p, probes[k]))
                bad++;
        }
    CHECK_MSG(bad == 0, "%zu of %zu evaluations differ from dyn_profile_eval", bad, tried);
    dyn_profile_free(p);
}

int main(void)
{
    test_circle_geometry();
    test_eval_near();
    test_validation();
    TEST_MAIN_END();
}
