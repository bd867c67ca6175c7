/* CGAL facade (wear/geom.h): areas against the shoelace formula and analytic values, Boolean
 * operations against analytic overlaps, refusal of non-simple polygons. */
#include "testing.h"

#include "dyn/error.h"
#include "wear/geom.h"

#include <string.h>

#ifndef M_PI
#define M_PI 3.14159265358979323846
#endif

static double shoelace(const double *x, const double *y, size_t n)
{
    double a = 0;
    for (size_t i = 0; i < n; i++) {
        size_t j = (i + 1) % n;
        a += x[i] * y[j] - x[j] * y[i];
    }
    return fabs(0.5 * a);
}

static void rect(double x0, double y0, double x1, double y1, double *x, double *y)
{
    x[0] = x0, y[0] = y0;
    x[1] = x1, y[1] = y0;
    x[2] = x1, y[2] = y1;
    x[3] = x0, y[3] = y1;
}

int main(void)
{
    double a = -1;

    /* unit square, both orientations */
    double sx[4] = {0, 1, 1, 0}, sy[4] = {0, 0, 1, 1};
    CHECK_OK(wear_geom_polygon_area(sx, sy, 4, &a));
    CHECK_NEAR(a, 1.0, 1e-12);
    double rx[4] = {0, 0, 1, 1}, ry[4] = {0, 1, 1, 0};
    CHECK_OK(wear_geom_polygon_area(rx, ry, 4, &a));
    CHECK_NEAR(a, 1.0, 1e-12);

    /* regular 720-gon of radius 10: shoelace and the analytic n/2 R^2 sin(2 pi/n); close to pi R^2 */
    enum { NC = 720 };
    static double cx[NC + 1], cy[NC + 1];
    for (int i = 0; i < NC; i++) {
        cx[i] = 10.0 * cos(2 * M_PI * i / NC) + 3.0;
        cy[i] = 10.0 * sin(2 * M_PI * i / NC) - 7.0;
    }
    double exact = 0.5 * NC * 100.0 * sin(2 * M_PI / NC);
    CHECK_OK(wear_geom_polygon_area(cx, cy, NC, &a));
    CHECK_NEAR(a, exact, 1e-9);
    CHECK_NEAR(a, shoelace(cx, cy, NC), 1e-9);
    CHECK_NEAR(a, M_PI * 100.0, 0.01);
    /* an explicit closing vertex is accepted */
    cx[NC] = cx[0], cy[NC] = cy[0];
    CHECK_OK(wear_geom_polygon_area(cx, cy, NC + 1, &a));
    CHECK_NEAR(a, exact, 1e-9);

    /* overlapping rectangles: A = [0,4]x[0,3], B = [2,7]x[1,5]; A∩B = [2,4]x[1,3] = 4, A\B = 12-4 */
    double ax[4], ay[4], bx[4], by[4];
    rect(0, 0, 4, 3, ax, ay);
    rect(2, 1, 7, 5, bx, by);
    CHECK_OK(wear_geom_difference_area(ax, ay, 4, bx, by, 4, &a));
    CHECK_NEAR(a, 8.0, 1e-12);
    CHECK_OK(wear_geom_difference_area(bx, by, 4, ax, ay, 4, &a));
    CHECK_NEAR(a, 16.0, 1e-12);
    CHECK_OK(wear_geom_intersection_area(ax, ay, 4, bx, by, 4, &a));
    CHECK_NEAR(a, 4.0, 1e-12);
    /* B inside A: the difference has a hole */
    rect(1, 1, 2, 2, bx, by);
    CHECK_OK(wear_geom_difference_area(ax, ay, 4, bx, by, 4, &a));
    CHECK_NEAR(a, 11.0, 1e-12);
    /* disjoint */
    rect(10, 10, 11, 11, bx, by);
    CHECK_OK(wear_geom_intersection_area(ax, ay, 4, bx, by, 4, &a));
    CHECK_NEAR(a, 0.0, 1e-12);
    /* circle minus its half-plane y > -7 (the rectangle above the centre): half the 720-gon */
    rect(-20, -7, 20, 20, bx, by);
    CHECK_OK(wear_geom_difference_area(cx, cy, NC, bx, by, 4, &a));
    CHECK_NEAR(a, exact / 2, 1e-9);

    /* a polygon against itself (a frozen rail against its reference), also listed from another
     * vertex and clockwise: nothing removed, everything shared */
    double sh_x[NC], sh_y[NC];
    for (int i = 0; i < NC; i++) sh_x[i] = cx[(i + 7) % NC], sh_y[i] = cy[(i + 7) % NC];
    CHECK_OK(wear_geom_difference_area(cx, cy, NC, sh_x, sh_y, NC, &a));
    CHECK_NEAR(a, 0.0, 1e-12);
    CHECK_OK(wear_geom_intersection_area(cx, cy, NC, sh_x, sh_y, NC, &a));
    CHECK_NEAR(a, exact, 1e-9);
    for (int i = 0; i < NC; i++) sh_x[i] = cx[NC - 1 - i], sh_y[i] = cy[NC - 1 - i];
    CHECK_OK(wear_geom_difference_area(sh_x, sh_y, NC, cx, cy, NC, &a));
    CHECK_NEAR(a, 0.0, 1e-12);
    /* one vertex moved 1 outward (R 10 -> 11): a kite of diagonals 2 R sin(2 pi/NC) and 1 more */
    sh_x[0] = 3.0 + 11.0, sh_y[0] = -7.0;
    for (int i = 1; i < NC; i++) sh_x[i] = cx[i], sh_y[i] = cy[i];
    CHECK_OK(wear_geom_difference_area(sh_x, sh_y, NC, cx, cy, NC, &a));
    CHECK_NEAR(a, 0.5 * 2 * 10 * sin(2 * M_PI / NC) * 1.0, 1e-9);

    /* bow-tie: refused, with a message */
    double tx[4] = {0, 1, 1, 0}, ty[4] = {0, 1, 0, 1};
    int simple = -1;
    CHECK_OK(wear_geom_polygon_is_simple(tx, ty, 4, &simple));
    CHECK(simple == 0);
    CHECK_OK(wear_geom_polygon_is_simple(sx, sy, 4, &simple));
    CHECK(simple == 1);
    dyn_error_clear();
    a = -1;
    CHECK(wear_geom_difference_area(tx, ty, 4, sx, sy, 4, &a) == DYN_EINPUT);
    CHECK(strstr(dyn_error_message(), "not simple") != NULL);
    CHECK(a == -1);
    dyn_error_clear();
    CHECK(wear_geom_intersection_area(sx, sy, 4, tx, ty, 4, &a) == DYN_EINPUT);
    CHECK(strstr(dyn_error_message(), "polygon B") != NULL);
    CHECK(wear_geom_polygon_area(tx, ty, 4, &a) == DYN_EINPUT);

    /* bad input */
    double nx[3] = {0, 1, NAN}, ny[3] = {0, 0, 1};
    CHECK(wear_geom_polygon_area(nx, ny, 3, &a) == DYN_EINPUT);
    CHECK(wear_geom_polygon_area(sx, sy, 2, &a) == DYN_EINPUT);
    CHECK(wear_geom_polygon_area(NULL, sy, 4, &a) == DYN_EINVAL);
    double lx[3] = {0, 1, 2}, ly[3] = {0, 1, 2}; /* collinear: zero area */
    CHECK(wear_geom_difference_area(lx, ly, 3, sx, sy, 4, &a) == DYN_EINPUT);

    TEST_MAIN_END();
}
