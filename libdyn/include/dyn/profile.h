/* railwear — wheel and rail cross-section profiles (libdyn).
 *
 * Canonical frame (PHYSICS.md §1): lengths in mm; y lateral, positive toward the field side of the
 * wheel or rail; z vertical, positive DOWNWARDS. Points are ordered from the track-centre side to the
 * field side (y broadly increasing along the polyline).
 *   wheel: y = S of EN 13715 (0 at the measuring circle, flange back at -70), z = F(S) = radius above
 *          the measuring circle (the flange tip is at z = +Sh, the lowest point of the wheel).
 *   rail:  origin at the top of the (upright) head, so the crown is at z = 0 and the head sides have
 *          z > 0; the gauge face is on the y < 0 side.
 * A profile is a validated polyline plus a cubic spline in arc length s (mm) through its points,
 * which gives position, tangent and curvature anywhere. Ownership: a dyn_profile owns its arrays;
 * getters return pointers valid until the profile is modified or freed. */
#ifndef DYN_PROFILE_H
#define DYN_PROFILE_H

#include <stddef.h>

typedef enum { DYN_PROFILE_UNKNOWN = 0, DYN_PROFILE_WHEEL = 1, DYN_PROFILE_RAIL = 2 } dyn_profile_kind;

typedef struct dyn_profile dyn_profile;

/* Position, unit tangent (direction of increasing s) and signed curvature at one arc length.
 * curvature [1/mm] > 0 where the profile turns counter-clockwise in the (y, z) plane,
 * i.e. d(tangent angle)/ds with angle = atan2(dz/ds, dy/ds). */
typedef struct {
    double s, y, z;
    double ty, tz;
    double curvature;
} dyn_profile_point;

/* Validation limits (PHYSICS.md §1): total length 5..500 mm catches unit mistakes. */
#define DYN_PROFILE_MIN_LENGTH_MM 5.0
#define DYN_PROFILE_MAX_LENGTH_MM 500.0

/* Creates a profile from n points (copied). Consecutive duplicate points (< 1e-9 mm apart) are
 * dropped. Fails with DYN_EINPUT (message names `source`, may be NULL) when: n < 3 after that, a
 * value is not finite, the total length is outside the limits, the polyline doubles back on itself
 * (a turn of more than 150 degrees between consecutive segments) or intersects itself.
 * If the first point has a larger y than the last, the order is reversed to the canonical one. */
int dyn_profile_create(dyn_profile **out, dyn_profile_kind kind, const double *y, const double *z,
                       size_t n, const char *source);
void dyn_profile_free(dyn_profile *p);
int dyn_profile_copy(dyn_profile **out, const dyn_profile *src);

dyn_profile_kind dyn_profile_get_kind(const dyn_profile *p);
const char *dyn_profile_kind_name(dyn_profile_kind kind); /* "wheel", "rail", "unknown" */
size_t dyn_profile_size(const dyn_profile *p);
const double *dyn_profile_y(const dyn_profile *p);
const double *dyn_profile_z(const dyn_profile *p);
/* Arc length at point i (s[0] = 0) and the total length, mm. */
const double *dyn_profile_s(const dyn_profile *p);
double dyn_profile_length(const dyn_profile *p);
/* Name given at creation (file name or built-in name); "" if none. */
const char *dyn_profile_source(const dyn_profile *p);
void dyn_profile_set_source(dyn_profile *p, const char *source);

/* Spline evaluation at arc length s (clamped to [0, length]). */
int dyn_profile_eval(const dyn_profile *p, double s, dyn_profile_point *out);
/* The same evaluation, bit for bit, with the spline interval looked for first at *hint (an index
 * from dyn_profile_interval or an earlier call at a nearby s; any value is safe) and stored there:
 * for a contact search's many evaluations at nearby arc lengths. */
int dyn_profile_eval_near(const dyn_profile *p, double s, size_t *hint, dyn_profile_point *out);
/* Only y and ty of dyn_profile_eval_near (the same values to the bit; hint must not be NULL): what a
 * Newton iteration for the point at a given y needs (the contact geometry's rail point). */
void dyn_profile_eval_y_near(const dyn_profile *p, double s, size_t *hint, double *y, double *ty);
/* Index i of the spline interval [s_i, s_i+1] holding arc length s (clamped to [0, length]). */
size_t dyn_profile_interval(const dyn_profile *p, double s);
/* First arc length (in point order) where the profile crosses the vertical line at y, searching
 * s in [s_from, s_to]; DYN_ENOTFOUND if it does not cross there. */
int dyn_profile_s_at_y(const dyn_profile *p, double y, double s_from, double s_to, double *s);
/* Height z(y) and slope dz/dy at the first crossing of y (convenience for graph-like parts). */
int dyn_profile_z_at_y(const dyn_profile *p, double y, double *z, double *dzdy);
/* Range of y over all points. */
void dyn_profile_y_range(const dyn_profile *p, double *ymin, double *ymax);

/* New profile with points every step_mm of arc length (both end points kept), on the spline. */
int dyn_profile_resample(dyn_profile **out, const dyn_profile *p, double step_mm);

/* In-place transformations; each keeps the canonical point order and rebuilds the spline. */
int dyn_profile_mirror(dyn_profile *p);                     /* y -> -y */
int dyn_profile_shift(dyn_profile *p, double dy, double dz); /* y += dy, z += dz */
/* Rotation about the origin by angle [rad]; positive = rail inclination (cant) toward the track
 * centre for a rail in the canonical frame: the field side rises.
 *   y' = y cos(a) + z sin(a),  z' = -y sin(a) + z cos(a). */
int dyn_profile_rotate(dyn_profile *p, double angle_rad);
/* Replaces all points (validated as in create); kind and source are kept. */
int dyn_profile_set_points(dyn_profile *p, const double *y, const double *z, size_t n);

#endif
