// The only CGAL translation unit of railwear (see wear/geom.h). Keep CGAL out of every other file:
// this one costs ~20 s and ~1 GB to compile.
#include "wear/geom.h"

extern "C" {
#include "dyn/error.h"
}

#include <CGAL/Boolean_set_operations_2.h>
#include <CGAL/Exact_predicates_exact_constructions_kernel.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Polygon_2.h>
#include <CGAL/Polygon_set_2.h>
#include <CGAL/Polygon_with_holes_2.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <exception>
#include <iterator>
#include <new>
#include <vector>

namespace {

using Kernel = CGAL::Exact_predicates_exact_constructions_kernel;
using Point = Kernel::Point_2;
using Polygon = CGAL::Polygon_2<Kernel>;
using PolygonWH = CGAL::Polygon_with_holes_2<Kernel>;
using PolygonSet = CGAL::Polygon_set_2<Kernel>;
// A test that only asks a yes/no question of the input's doubles needs exact predicates, not exact
// constructions: the answer is the same, without a lazy exact number per vertex.
using PredicatesKernel = CGAL::Exact_predicates_inexact_constructions_kernel;

// Builds a counter-clockwise simple polygon; returns 0 or a DYN_E* code with the message set.
template <class K>
int build(const char *what, const double *x, const double *y, size_t n, CGAL::Polygon_2<K> &poly, bool need_simple)
{
    using Point = typename K::Point_2;
    if (!x || !y) return dyn_error_set(DYN_EINVAL, nullptr, 0, "geom: polygon %s: NULL coordinates", what);
    std::vector<Point> pts;
    pts.reserve(n);
    for (size_t i = 0; i < n; i++) {
        if (!std::isfinite(x[i]) || !std::isfinite(y[i]))
            return dyn_error_set(DYN_EINPUT, nullptr, 0, "geom: polygon %s: vertex %zu is not finite",
                                 what, i);
        // exact duplicates would be zero-length edges, which CGAL treats as non-simple
        if (!pts.empty() && pts.back().x() == x[i] && pts.back().y() == y[i]) continue;
        pts.emplace_back(x[i], y[i]);
    }
    while (pts.size() > 1 && pts.front() == pts.back()) pts.pop_back();
    if (pts.size() < 3)
        return dyn_error_set(DYN_EINPUT, nullptr, 0,
                             "geom: polygon %s has %zu distinct vertices, at least 3 needed", what,
                             pts.size());
    poly = CGAL::Polygon_2<K>(pts.begin(), pts.end());
    if (need_simple && !poly.is_simple())
        return dyn_error_set(DYN_EINPUT, nullptr, 0,
                             "geom: polygon %s (%zu vertices) is not simple: its edges intersect", what,
                             pts.size());
    if (need_simple && poly.orientation() == CGAL::ZERO)
        return dyn_error_set(DYN_EINPUT, nullptr, 0, "geom: polygon %s is degenerate (zero area)", what);
    if (need_simple && poly.is_clockwise_oriented()) poly.reverse_orientation();
    return 0;
}

double area_of(const std::vector<PolygonWH> &parts)
{
    Kernel::FT total = 0;
    for (const PolygonWH &p : parts) {
        total += p.outer_boundary().area();
        for (auto h = p.holes_begin(); h != p.holes_end(); ++h) total += h->area(); // holes are CW: < 0
    }
    return CGAL::to_double(total);
}

// Runs f, turning every exception into a DYN_E* code with a message.
template <class F> int guarded(const char *op, F &&f)
{
    try {
        return f();
    } catch (const std::bad_alloc &) {
        return dyn_error_set(DYN_ENOMEM, nullptr, 0, "geom: %s: out of memory", op);
    } catch (const std::exception &e) {
        return dyn_error_set(DYN_ENUMERIC, nullptr, 0, "geom: %s failed: %s", op, e.what());
    } catch (...) {
        return dyn_error_set(DYN_ENUMERIC, nullptr, 0, "geom: %s failed: unknown exception", op);
    }
}

enum class BoolOp { Difference, Intersection };

int boolean_area(BoolOp op, const double *ax, const double *ay, size_t na, const double *bx,
                 const double *by, size_t nb, double *area)
{
    const char *name = op == BoolOp::Difference ? "difference" : "intersection";
    if (!area) return dyn_error_set(DYN_EINVAL, nullptr, 0, "geom: %s: NULL result", name);
    return guarded(name, [&]() -> int {
        Polygon a, b;
        int rc = build("A", ax, ay, na, a, true);
        if (rc) return rc;
        rc = build("B", bx, by, nb, b, true);
        if (rc) return rc;
        // equal polygons (a frozen rail against its reference): the answer is exact without the
        // sweep, which is slowest exactly there (every edge overlaps its twin)
        if (a == b) {
            *area = op == BoolOp::Difference ? 0.0 : std::fabs(CGAL::to_double(a.area()));
            return 0;
        }
        std::vector<PolygonWH> parts;
        if (op == BoolOp::Difference) CGAL::difference(a, b, std::back_inserter(parts));
        else CGAL::intersection(a, b, std::back_inserter(parts));
        double v = area_of(parts);
        if (!std::isfinite(v))
            return dyn_error_set(DYN_ENUMERIC, nullptr, 0, "geom: %s: area is not finite", name);
        *area = v < 0 ? 0.0 : v;
        return 0;
    });
}

// Copies the outer boundaries of parts (sorted by decreasing area) into malloc'ed arrays.
int export_pieces(std::vector<PolygonWH> &parts, double **x, double **y, size_t **start, size_t *npieces,
                  size_t *holes)
{
    std::vector<std::pair<double, size_t>> order;
    size_t total = 0, nh = 0;
    for (size_t k = 0; k < parts.size(); k++) {
        order.emplace_back(-std::fabs(CGAL::to_double(parts[k].outer_boundary().area())), k);
        total += parts[k].outer_boundary().size();
        nh += (size_t)std::distance(parts[k].holes_begin(), parts[k].holes_end());
    }
    std::sort(order.begin(), order.end());
    *x = nullptr, *y = nullptr, *start = nullptr, *npieces = 0;
    if (holes) *holes = nh;
    if (parts.empty()) return 0;
    double *ox = (double *)std::malloc(total * sizeof(double));
    double *oy = (double *)std::malloc(total * sizeof(double));
    size_t *os = (size_t *)std::malloc((parts.size() + 1) * sizeof(size_t));
    if (!ox || !oy || !os) {
        std::free(ox), std::free(oy), std::free(os);
        return dyn_error_set(DYN_ENOMEM, nullptr, 0, "geom: difference: out of memory");
    }
    size_t m = 0;
    for (size_t r = 0; r < order.size(); r++) {
        Polygon ob = parts[order[r].second].outer_boundary();
        if (ob.is_clockwise_oriented()) ob.reverse_orientation();
        os[r] = m;
        for (auto v = ob.vertices_begin(); v != ob.vertices_end(); ++v) {
            ox[m] = CGAL::to_double(v->x());
            oy[m] = CGAL::to_double(v->y());
            m++;
        }
    }
    os[order.size()] = m;
    *x = ox, *y = oy, *start = os, *npieces = parts.size();
    return 0;
}

// Adds polygon pts to the list if it is simple and not degenerate; returns true if added.
bool add_if_simple(std::vector<Point> pts, std::vector<Polygon> &out)
{
    std::vector<Point> clean;
    for (const Point &q : pts)
        if (clean.empty() || clean.back() != q) clean.push_back(q);
    while (clean.size() > 1 && clean.front() == clean.back()) clean.pop_back();
    if (clean.size() < 3) return true; // nothing to remove: counts as handled
    Polygon poly(clean.begin(), clean.end());
    if (!poly.is_simple()) return false;
    if (poly.orientation() == CGAL::ZERO) return true;
    if (poly.is_clockwise_oriented()) poly.reverse_orientation();
    out.push_back(std::move(poly));
    return true;
}

} // namespace

extern "C" int wear_geom_difference(const double *ax, const double *ay, size_t na, const double *bx,
                                    const double *by, size_t nb, double **x, double **y, size_t **start,
                                    size_t *npieces, size_t *holes_dropped)
{
    if (!x || !y || !start || !npieces)
        return dyn_error_set(DYN_EINVAL, nullptr, 0, "geom: difference: NULL result");
    *x = nullptr, *y = nullptr, *start = nullptr, *npieces = 0;
    return guarded("difference", [&]() -> int {
        Polygon a, b;
        int rc = build("A", ax, ay, na, a, true);
        if (rc) return rc;
        rc = build("B", bx, by, nb, b, true);
        if (rc) return rc;
        std::vector<PolygonWH> parts;
        CGAL::difference(a, b, std::back_inserter(parts));
        return export_pieces(parts, x, y, start, npieces, holes_dropped);
    });
}

extern "C" int wear_geom_remove_strips(const double *mx, const double *my, size_t nm, const double *px,
                                       const double *py, const double *qx, const double *qy,
                                       const size_t *first, const size_t *len, size_t nruns, double **x,
                                       double **y, size_t *n, double *removed, size_t *pieces_dropped)
{
    if (!x || !y || !n || !removed || (nruns && (!px || !py || !qx || !qy || !first || !len)))
        return dyn_error_set(DYN_EINVAL, nullptr, 0, "geom: remove_strips: NULL argument");
    *x = nullptr, *y = nullptr, *n = 0;
    return guarded("remove_strips", [&]() -> int {
        Polygon m;
        int rc = build("M", mx, my, nm, m, true);
        if (rc) return rc;
        std::vector<Polygon> cut;
        for (size_t r = 0; r < nruns; r++) {
            size_t f = first[r], l = len[r];
            if (l < 2) continue;
            for (size_t i = f; i < f + l; i++)
                if (!std::isfinite(px[i]) || !std::isfinite(py[i]) || !std::isfinite(qx[i]) ||
                    !std::isfinite(qy[i]))
                    return dyn_error_set(DYN_EINPUT, nullptr, 0, "geom: remove_strips: point %zu is not finite",
                                         i);
            std::vector<Point> strip;
            for (size_t i = f; i < f + l; i++) strip.emplace_back(px[i], py[i]);
            for (size_t i = f + l; i-- > f;) strip.emplace_back(qx[i], qy[i]);
            if (add_if_simple(strip, cut)) continue;
            for (size_t i = f; i + 1 < f + l; i++) {
                Point p0(px[i], py[i]), p1(px[i + 1], py[i + 1]), q1(qx[i + 1], qy[i + 1]), q0(qx[i], qy[i]);
                if (add_if_simple({p0, p1, q1, q0}, cut)) continue;
                add_if_simple({p0, p1, q1}, cut);
                add_if_simple({p0, q1, q0}, cut);
            }
        }
        PolygonSet set(m);
        if (!cut.empty()) {
            PolygonSet w;
            w.join(cut.begin(), cut.end());
            set.difference(w);
        }
        std::vector<PolygonWH> parts;
        set.polygons_with_holes(std::back_inserter(parts));
        if (parts.empty())
            return dyn_error_set(DYN_EINPUT, nullptr, 0, "geom: remove_strips: all material removed");
        double *ox = nullptr, *oy = nullptr;
        size_t *os = nullptr, np = 0;
        rc = export_pieces(parts, &ox, &oy, &os, &np, nullptr);
        if (rc) return rc;
        // the result is the largest piece only; everything else counts as removed
        size_t nv = os[1];
        Polygon big;
        for (size_t i = 0; i < nv; i++) big.push_back(Point(ox[i], oy[i]));
        std::free(os);
        double *rx = (double *)std::realloc(ox, nv * sizeof(double));
        double *ry = (double *)std::realloc(oy, nv * sizeof(double));
        *x = rx ? rx : ox, *y = ry ? ry : oy, *n = nv;
        *removed = std::fabs(CGAL::to_double(m.area())) - std::fabs(CGAL::to_double(big.area()));
        if (pieces_dropped) *pieces_dropped = np - 1;
        return 0;
    });
}

extern "C" int wear_geom_polygon_is_simple(const double *x, const double *y, size_t n, int *simple)
{
    if (!simple) return dyn_error_set(DYN_EINVAL, nullptr, 0, "geom: is_simple: NULL result");
    return guarded("is_simple", [&]() -> int {
        CGAL::Polygon_2<PredicatesKernel> p;
        int rc = build("P", x, y, n, p, false);
        if (rc) return rc;
        *simple = p.is_simple() ? 1 : 0;
        return 0;
    });
}

extern "C" int wear_geom_polygon_area(const double *x, const double *y, size_t n, double *area)
{
    if (!area) return dyn_error_set(DYN_EINVAL, nullptr, 0, "geom: area: NULL result");
    return guarded("area", [&]() -> int {
        Polygon p;
        int rc = build("P", x, y, n, p, true);
        if (rc) return rc;
        *area = std::fabs(CGAL::to_double(p.area()));
        return 0;
    });
}

extern "C" int wear_geom_difference_area(const double *ax, const double *ay, size_t na, const double *bx,
                                         const double *by, size_t nb, double *area)
{
    return boolean_area(BoolOp::Difference, ax, ay, na, bx, by, nb, area);
}

extern "C" int wear_geom_intersection_area(const double *ax, const double *ay, size_t na,
                                           const double *bx, const double *by, size_t nb, double *area)
{
    return boolean_area(BoolOp::Intersection, ax, ay, na, bx, by, nb, area);
}
