/* railwear pipeline — wear missions: what a campaign runs (mission YAML -> weighted cases).
 *
 * A mission names a vehicle, the initial wheel and rail profiles, the line (a statistical description
 * as curve classes, or a route run outward and back), the distance or stop rule, the wear law and step
 * thresholds, and the traffic that loads the rails. Keys and units: docs/user-guide.md ("Mission
 * files") and the comment block of missions/missions/mountain-line.yaml.
 *
 * Expansion into cases: every curve class becomes a short track (tangent, transition, curve of the
 * class, transition, tangent) run at the class speed, as a right-hand and a left-hand curve (half the
 * class share each: outward and return journeys see both); a radius range gives three radii evenly
 * spaced in curvature, a speed range two speeds (its ends), a traction share a case with the traction
 * torque beside one without. A route gives its track outward and the same track reversed for the
 * return. Each case carries its weight (the share of the line length it stands for; the weights sum
 * to 1) and the curve class whose rails it uses and wears. */
#ifndef RW_MISSION_H
#define RW_MISSION_H

#include "inputs.h"

#include <stdint.h>

#define RW_MAX_CLASSES 32
#define RW_MAX_CASES 256

typedef enum { RW_GW_FIXED = 0, RW_GW_CHINA, RW_GW_RUSSIA, RW_GW_GERMANY1963 } rw_gauge_rule;

typedef struct {
    const char *name;
    double share;              /* of the line length, 0..1 */
    double radius_m[2];        /* [lo, hi]; 0 = tangent; lo == hi: one representative radius */
    double cant_mm;
    double speed_kmh[2];       /* [lo, hi] */
    rw_gauge_rule gauge_rule;
    double gauge_widening_mm;  /* RW_GW_FIXED */
    double mu, mu_flange;      /* NaN: the mission's */
    double transition_m, curve_m, tangent_m;
    double traction_share;     /* share of this class's distance run with traction_torque_Nm */
    double traction_torque_Nm; /* per wheelset, + driving */
    int directions;            /* 2: right- and left-hand curves (half the share each); 1: right-hand only */
} rw_curve_class;

typedef struct {
    int cls;                   /* curve class (route: -1) */
    double weight;             /* share of the line length, sums to 1 over the cases */
    double radius_m;           /* signed (dyn/track.h: > 0 right-hand), 0 tangent */
    double speed_kmh;
    double torque_Nm;
    int reversed;              /* route return journey */
    char label[64];
} rw_case_spec;

typedef enum { RW_LAW_ARCHARD = 0, RW_LAW_USFD = 1 } rw_law_kind;

typedef struct {
    const char *path;
    const char *name;
    uint32_t crc;              /* CRC-32 of the mission file's bytes (checkpoint compatibility) */
    rw_ydoc *doc;
    rw_store store;
    dyn_vehicle vehicle;       /* profiles replaced by the current ones at every step */
    const dyn_profile *wheel0[DYN_VEH_NWS][2];
    const dyn_profile *rail0;  /* upright rail head (inclination applied by the contact tables) */
    const dyn_profile *rail_start; /* the rails' profile at the start (NULL: rail0); rail wear W1/W3 is
                                    * still measured against rail0 (the gap diagnosis's worn_rail) */
    double incline_rad, gauge_mm, mu, mu_flange;
    /* track extensions of every case of a statistical line (off unless an effect of the gap
     * diagnosis switches them on: gap_effects.h) */
    dyn_flex_track flex;
    dyn_irregularity irregularity;
    /* line */
    int is_route;
    dyn_track route;           /* route mode */
    size_t n_classes;
    rw_curve_class classes[RW_MAX_CLASSES];
    double line_length_km;     /* informational (statistical line) */
    size_t n_cases;
    rw_case_spec cases[RW_MAX_CASES];
    /* stop rule */
    double distance_km;
    int stop_at_limit;         /* stop when a wheel reaches a limit (reprofiling) */
    double max_steps;
    /* wear */
    rw_law_kind law;
    double wheel_step_mm, rail_step_mm; /* peak depth per step */
    double smooth_mm;          /* Gaussian smoothing width (sigma) of the depth distributions */
    int freeze_wheels, freeze_rails;
    /* traffic for rail wear */
    double axle_load_N;
    double mgt_per_1000km;     /* MGT the line's rails carry while the vehicle runs 1000 km */
    /* limits (PHYSICS.md §3) */
    double Sh_max_mm, Sd_min_mm, qR_min_mm;
    double W1_max_mm, W3_max_mm; /* rail limits (0: none) */
    /* dynamics options for every case */
    dyn_sim_options sim;
} rw_mission;

/* Loads, validates and expands a mission file; errors name file and line (DYN_EINPUT). */
int rw_mission_load(rw_mission **out, const char *path);
void rw_mission_free(rw_mission *m);
/* Gauge widening [mm] of a rule at radius R [m] (PHYSICS.md §9 tables). */
double rw_gauge_widening(rw_gauge_rule rule, double fixed_mm, double radius_m);
/* Builds the track description of one case (sections and profiles owned by st; rail profiles given
 * per side). */
int rw_case_track(const rw_mission *m, const rw_case_spec *c, const dyn_profile *rail_left,
                  const dyn_profile *rail_right, rw_store *st, dyn_track *out);

#endif
