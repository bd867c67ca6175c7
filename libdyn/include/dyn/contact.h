/* railwear — rigid wheel–rail contact geometry of one wheelset on one track cross-section (libdyn).
 *
 * Track frame: x along the track (direction of travel), y lateral from the track centre, positive to
 * the RIGHT, z vertical, positive DOWN; mm and rad. Side index 0 = left, 1 = right.
 * Profiles are in their canonical frames (dyn/profile.h): each wheel and rail y points toward its own
 * field side, z down. Wheels are placed by the back-to-back distance (flange back at wheel y =
 * flange_back_y), rails by the gauge measured gauge_depth below the top of rail, unless explicit rail
 * offsets are given (so that a worn rail keeps the position of its foot and its side wear shows up as
 * gauge widening). Rails are used as given: an inclination must already be in the rail profile.
 *
 * Wheelset pose: lateral shift y_ws (+ = to the right), axle-centre height z_axle (nominal -r0),
 * roll (rotation about +x: the right wheel moves down for roll > 0), yaw (rotation about +z, which
 * points down: for yaw > 0 the wheels head toward +y, the right end of the axle moves backward).
 * With yaw, contact points lie off the vertical axle plane: each wheel circle touches where its surface
 * normal has no x component (the contact locus), which gives x_track of each point.
 *
 * Contact angle (CONTACT's convention): delta = atan(dz/dy) of the contact plane in the track frame,
 * so a flange contact on the right rail has delta < 0 and on the left rail delta > 0.
 * Curvatures: convex positive for both bodies (a crown or a flange tip is convex; a flange root concave).
 * A, B: Hertz half sums of principal relative curvatures, A along the rolling direction, B lateral. */
#ifndef DYN_CONTACT_H
#define DYN_CONTACT_H

#include "dyn/profile.h"

typedef struct {
    double gauge_mm;         /* track gauge between the gauge points (default 1435) */
    double gauge_depth_mm;   /* gauge measured this far below the top of rail (14) */
    double b2b_mm;           /* wheelset back-to-back distance between flange backs (1360) */
    double flange_back_y_mm; /* wheel-profile y of the flange back (-70) */
    double r0_mm;            /* nominal rolling radius at wheel-profile y = 0 (460) */
    /* Lateral position of each rail profile's origin, |y_track| of rail y = 0 (field side positive).
     * NaN: computed from gauge_mm and the rail's gauge point. */
    double rail_offset_mm[2];
    /* Extra displacement of each rail (flexible track, irregularity): lateral, positive toward the
     * field side; vertical, positive down; roll about the rail origin, positive = rail head tilting
     * toward the field side (widening the gauge). */
    double rail_dy_mm[2], rail_dz_mm[2], rail_roll_rad[2];
} dyn_track_geom;

#define DYN_TRACK_GEOM_INIT                                                                       \
    {1435.0, 14.0, 1360.0, -70.0, 460.0, {__builtin_nan(""), __builtin_nan("")}, {0, 0}, {0, 0}, \
     {0, 0}}

typedef struct {
    double y_mm;     /* lateral shift of the wheelset centre, + to the right */
    double z_axle_mm; /* height of the axle centre (z down); about -r0 when the wheels touch */
    double roll_rad;
    double yaw_rad;
} dyn_wheelset_pose;

typedef struct {
    double gap_mm;                        /* vertical wheel–rail gap at this point (<0: overlap) */
    double x_track, y_track, z_track;     /* point on the wheel surface, track frame */
    double y_wheel, z_wheel, s_wheel;     /* wheel-profile coordinates and arc length */
    double y_rail, z_rail, s_rail;        /* rail-profile coordinates (of the rail point below) */
    double rolling_radius_mm;             /* distance from the axle to the wheel point */
    double contact_angle_rad;             /* atan(dz/dy) of the rail surface, track frame */
    double curv_wheel_lat, curv_rail_lat; /* lateral profile curvatures, 1/mm, convex positive */
    double A, B;                          /* Hertz relative curvature half sums, 1/mm */
} dyn_contact_point;

#define DYN_CONTACT_MAX_POINTS 4

/* Contact candidates of one side, ordered from the field side toward the flange (by wheel y, high
 * to low). pt[k].gap_mm tells whether the point is in contact; the smallest gap comes first in
 * `primary`. */
typedef struct {
    int n;
    int primary; /* index of the point with the smallest gap */
    dyn_contact_point pt[DYN_CONTACT_MAX_POINTS];
} dyn_contact_side;

typedef struct dyn_contact_geom dyn_contact_geom;

/* Prepares wheel and rail profiles (copied: the caller keeps ownership) for fast contact search.
 * Profiles: left wheel, right wheel, left rail, right rail; kinds are not checked (measured files
 * may lack them). */
int dyn_contact_geom_create(dyn_contact_geom **out, const dyn_profile *wheel_left,
                            const dyn_profile *wheel_right, const dyn_profile *rail_left,
                            const dyn_profile *rail_right, const dyn_track_geom *track);
void dyn_contact_geom_free(dyn_contact_geom *g);
/* Track geometry in use (rail offsets filled in). */
const dyn_track_geom *dyn_contact_geom_track(const dyn_contact_geom *g);
/* Changes the rail displacements (flexible track) without rebuilding the profile tables. */
void dyn_contact_geom_set_rail_motion(dyn_contact_geom *g, int side, double dy_mm, double dz_mm,
                                      double roll_rad);

/* Contact candidates of one side for a given pose: the local minima of the wheel–rail gap along the
 * wheel's contact locus whose gap is at most gap_max_mm (a prominence filter drops noise minima). */
int dyn_contact_side_points(const dyn_contact_geom *g, const dyn_wheelset_pose *pose, int side,
                            double gap_max_mm, dyn_contact_side *out);

/* Rigid contact: for lateral shift y and yaw, finds z_axle and roll so that each wheel just touches
 * its rail (smallest gap 0 on both sides), and the contact candidates (gap <= gap_max_mm). */
int dyn_contact_rigid(const dyn_contact_geom *g, double y_mm, double yaw_rad, double gap_max_mm,
                      dyn_wheelset_pose *pose, dyn_contact_side sides[2]);

/* Level wheelset: roll held at 0 and each wheel lowered onto its own rail (the two wheels may end
 * at different heights; pose->z_axle_mm is their mean). EN 15302's reference delta-r functions
 * are of this kind. */
int dyn_contact_level(const dyn_contact_geom *g, double y_mm, double yaw_rad, double gap_max_mm,
                      dyn_wheelset_pose *pose, dyn_contact_side sides[2]);

/* ---- Gap field: elastic contact for the dynamics without contact jumps ----
 * For a level wheelset (roll 0) at the reference height z_axle = -r0, the vertical gap at every wheel
 * sample of each side, tabulated over the lateral shift y (rows every dy_mm). The dynamics evaluates a
 * pose (y, z_axle, roll, rail vertical shift) from it by interpolating two rows and adding the rigid
 * vertical terms: gap(S) = g0(y - r0 roll, S) - (z_axle + r0) - u(S) roll + rail_dz, u the signed
 * lateral arm of the sample. On wheel samples steeper than 75 deg (a worn flange wall, where the
 * vertical gap jumps beside a vertical gauge face) the field holds instead the gap along the wheel's
 * normal, n, as n / cos(min(a, 85 deg)), the vertical terms scaled by cos a / cos(min(a, 85 deg))
 * (docs/theory.md 8.1). The gap below zero forms runs of overlap, each split at its interior
 * local maxima into basins. Neighbouring basins are separate zones (each of full weight) when the
 * saddle between them is prominent, one zone across when it is not: with beta = the saddle's
 * prominence (the shallower basin's depth above it) / prominence_mm, clamped to [0, 1], the zones of
 * a run are all segments of consecutive basins, segment [a..b] weighted (beta left of a) x (beta
 * right of b) x product of (1 - beta) inside. Every weight is continuous in the pose and symmetric in
 * the basins, so loads change continuously when zones merge, split or swap as the deepest. A zone's
 * penetration is its deepest overlap, its reference point the Kik-Piotrowski centre (eps as in
 * dyn_contact_material) of the samples under the cut -(1 - eps) depth. The geometry of the reference
 * point (contact angle, radius, curvatures) comes from the exact profile geometry at the pose, except
 * the lateral relative curvature: once the zone's half-width w is resolved by the wheel sampling, B =
 * eps*delta/w^2, the curvature of the parabola with that zone (equal to the point's for a Hertzian
 * zone; on nearly conformal profiles it follows the gap's real shape instead of the point curvature,
 * which jumps where the profiles' arcs meet). The field keeps a pointer to
 * g: g must outlive it. */
typedef struct dyn_gap_field dyn_gap_field;

typedef struct {
    dyn_contact_point geo; /* reference point at the pose; geo.gap_mm = -overlap (vertical) */
    double overlap_mm;     /* deepest vertical overlap of the zone, > 0; times cos(geo.contact_angle_rad)
                            * the normal approach (a steep deepest sample: the normal gap's) */
    double weight;         /* 0..1, see above */
    double strip_mm2;      /* the zone's share of the strip law's load (dyn_gap_field_strips) divided by
                            * its stiffness c: sum over the zone's overlapping samples of ds cos a_c x
                            * overlap [mm^2]; the zone carries weight x c x strip_mm2 [N] */
} dyn_gap_zone;

int dyn_gap_field_create(dyn_gap_field **out, const dyn_contact_geom *g, double y_max_mm, double dy_mm);
void dyn_gap_field_free(dyn_gap_field *f);
/* Capacity: a run keeps at most DYN_GAP_FIELD_MAX_BASINS groups of basins, i.e. up to 36 segments: a
 * run with more basins (up to DYN_GAP_FIELD_MAX_RUN_BASINS; beyond, the rest joins the last) counts
 * its saddles' prominences from the (n - MAX_BASINS)-th smallest, so the least prominent saddles join
 * their basins continuously (docs/theory.md §8.1). A caller with room for DYN_GAP_FIELD_MAX_ZONES gets
 * all 36 plus 12 of other runs. When the segments of all runs exceed max_zones, the lightest are left
 * out (their weight x load is then lost, so the load is continuous only while every segment fits). */
#define DYN_GAP_FIELD_MAX_BASINS 8
#define DYN_GAP_FIELD_MAX_RUN_BASINS 64
#define DYN_GAP_FIELD_MAX_ZONES 48
/* Contact zones of one side; returns DYN_EINVAL (message) if y is outside the field. */
int dyn_gap_field_zones(const dyn_gap_field *f, int side, double y_mm, double z_axle_mm, double roll_rad,
                        double rail_dz_mm, double kp_epsilon, double prominence_mm, dyn_gap_zone *zones,
                        int max_zones, int *n_zones);

/* The strip law (docs/theory.md §8.2): the wheel's elastic normal contact as an energy, one linear
 * elastic strip per wheel sample, U = sum_q 1/2 c ds_q delta_q^2 with delta_q the sample's normal
 * approach (from its gap, the field's rows joined by cubic Hermite interpolation so that the forces
 * are continuous in the pose) and ds_q its arc length. c [N/mm^2] per mm of strip width and mm of
 * approach; with c = E* / sqrt(2) a parabolic gap B s^2 - delta carries (4/3) c delta^1.5 / sqrt(B),
 * Hertz's load for a circular patch (B = A). Returns the generalised forces on the wheelset,
 * Qy = -dU/dy [N], Qz = -dU/dz_axle [N] (z down), Qroll = -dU/droll [N mm], and U [N mm]. Being a
 * gradient, the load does no work around a closed path of the pose (tests/test_gap_conservative.c).
 * DYN_EINVAL if y is outside the field. */
int dyn_gap_field_strips(const dyn_gap_field *f, int side, double y_mm, double z_axle_mm, double roll_rad,
                         double rail_dz_mm, double c_N_mm2, double *Qy, double *Qz, double *Qroll, double *U);

/* Smallest gap on one side for a pose (fast: no point details). */
int dyn_contact_min_gap(const dyn_contact_geom *g, const dyn_wheelset_pose *pose, int side,
                        double *gap_mm);

#endif
