/* railwear — one vehicle–track dynamics run (libdyn): equations of motion in a track-following frame,
 * contact from contact tables, elastic normal contact, creep forces, CVODE integration, outputs.
 *
 * Model (see sim.c for the equations):
 *  - Every body (carbody, 2 bogies, 4 wheelsets) moves with its own track-following frame at its track
 *    position (frames rotate with the curvature and roll with the cant); its coordinates are relative to
 *    that frame: carbody and bogies y, z, roll, pitch, yaw; wheelsets y, z, roll, yaw and spin (1 spin
 *    for a conventional wheelset, 2 for IRW / differential). Inertial terms: centrifugal v^2 curvature and
 *    gravity in the canted frame (so the cant deficiency drives the lateral load), yaw acceleration
 *    v^2 dcurvature/ds in transitions; gyroscopic moments of the wheelset spin (roll -Is W (V k + yaw'),
 *    yaw +Is W roll').
 *  - Wheelset vertical and roll are DOFs on elastic contact: at every contact candidate (from the contact
 *    tables, up to 4 per wheel, or the gap field's zones, up to 8) the normal approach is computed from
 *    the wheelset's z and roll relative to the rigid table pose and the Hertz normal force follows from
 *    it (two-point contact: both points carry load; flange contact is resolved through its elastic
 *    force, nothing is clipped), with a small normal contact damping. Creepages come from the
 *    wheelset's rigid motion at each contact point.
 *  - Contact tables (dyn/contact_table.h, roll free, yaw 0) are built once per distinct (wheel profiles,
 *    rail profiles, inclination) at dyn_sim_create; each wheel uses its own rail's lateral offset (gauge,
 *    irregularities, flexible rail), so the two sides are evaluated at their own lateral shift.
 *  - Flexible track (dyn_track.flex.enabled): under each wheel a moving rail mass with lateral, vertical
 *    and roll DOFs on pad/sleeper springs spread over several supports by the rail's bending and torsion
 *    (dyn/track.h, dyn_flex_support_eval); its head displacement enters that wheel's contact. The
 *    contact then uses the rigid-table path (the gap field's zone jumps make the light rail masses
 *    chatter; see sim.c).
 *  - Start: each wheelset's height is corrected until its wheels carry the static load; inside a curve
 *    a quasi-static settling phase before t = 0 (dyn_sim_options.settle_s).
 *  - Speed: constant (default) or free (integrated from creep forces, traction and running resistance).
 * Units: as everywhere in libdyn, mm, N, s, rad inside; speeds in the options in km/h, positions m. */
#ifndef DYN_SIM_H
#define DYN_SIM_H

#include "dyn/track.h"
#include "dyn/vehicle.h"
#include "dyn/wheel_contact.h"

#include <stddef.h>

typedef enum { DYN_SPEED_CONSTANT = 0, DYN_SPEED_FREE = 1 } dyn_speed_mode;

typedef enum {
    DYN_CREEP_IN_LOOP_POLACH = 0,  /* Polach (1999) per patch (~0.2 us) */
    DYN_CREEP_IN_LOOP_FASTSIM = 1, /* FASTSIM on a coarse grid (fastsim_nx x fastsim_ny) */
    DYN_CREEP_IN_LOOP_LINEAR = 2   /* Kalker linear, saturated (Vermeulen-Johnson cubic) */
} dyn_creep_in_loop;

/* Contact tables shared between runs, e.g. the cases of one wear step, which use the same wheel and
 * rail profiles: each distinct (wheel pair, rail profile and inclination by content, track geometry,
 * grid) is built once, by the first run that needs it, and reused read-only by the others (the runs'
 * results are the same as without the cache). Thread-safe. Free it after the last run that used it. */
typedef struct dyn_table_cache dyn_table_cache;
int dyn_table_cache_create(dyn_table_cache **out);
void dyn_table_cache_free(dyn_table_cache *c);

typedef enum {
    DYN_JAC_DENSE_DQ = 0,  /* CVODE's internal difference quotients, dense matrix */
    DYN_JAC_BAND_DQ = 1,   /* difference quotients by groups of uncoupled bodies (fewer RHS calls), dense LU */
    DYN_JAC_SPARSE = 2     /* the same quotients into the bodies' sparsity pattern, sparse LU (KLU) */
} dyn_jacobian_mode;

typedef enum {
    DYN_NORMAL_ZONES = 0,  /* Hertz per gap-field zone, along the zone's normal */
    DYN_NORMAL_STRIPS = 1  /* the strip law: one elastic energy per wheel, its gradient */
} dyn_normal_law;

typedef struct {
    double v_kmh;            /* initial (and, for DYN_SPEED_CONSTANT, constant) speed, > 0 */
    dyn_speed_mode speed_mode;
    double s_start_m;        /* position of the carbody centre at t = 0 (NaN: track start + vehicle half
                                length + 1 m) */
    double s_end_m;          /* stop when the carbody centre reaches it (NaN: track end - half length - 1 m) */
    double t_max_s;          /* stop also after this time (0: none) */
    double dt_out_s;         /* output interval [s] (> 0); NaN: ds_out_m / v */
    double ds_out_m;         /* output interval along the track [m] if dt_out_s is NaN (default 0.1 m) */
    /* Integration (CVODE BDF + Newton) */
    double rtol;             /* relative tolerance (1e-4) */
    double atol_mm;          /* absolute tolerance on displacements [mm] (1e-3); angles use atol_mm/1000
                                rad; velocities 1000x the value per second for the wheelset vertical/roll
                                and the flexible rails (modes of 150 Hz..1 kHz), 10x for the others */
    double h_max_s;          /* maximum step [s] (0: 1 m of travel at the initial speed, or the current one if faster) */
    int max_order;           /* BDF order limit 1..5 (default 2: orders 3-5 are not A-stable, see docs/performance.md) */
    dyn_jacobian_mode jacobian;
    long max_steps;          /* per output interval (default 20000) */
    /* Contact */
    dyn_contact_material material; /* E, nu, G; the friction comes from the track (per section and zone) */
    dyn_creep_in_loop creep;
    int fastsim_nx, fastsim_ny;    /* coarse FASTSIM grid for the loop (default 6 x 6) */
    double table_y_max_mm;   /* contact tables over y in [-y_max, y_max] (default 14) */
    double table_step_mm;    /* grid step (default 0.1) */
    double table_gap_max_mm; /* candidates kept up to this gap (default 3) */
    double contact_damping;  /* normal contact damping as a time constant: c = contact_damping * dN/ddelta
                                [s] on the normal approach rate (default 4e-4 s: about 20 % of critical
                                for a wheelset on its flange contact; an assumption [U] that stands for
                                the track and contact damping and stops flange-impact chatter) */
    /* Initial conditions [mm, rad] added to the static state (e.g. a lateral offset for a hunting test) */
    double init_ws_y_mm[DYN_VEH_NWS];
    double init_ws_yaw_rad[DYN_VEH_NWS];
    double init_body_y_mm;   /* carbody and bogies */
    /* Outputs */
    int record_samples;      /* keep dyn_sim_sample records in memory (default 1) */
    int record_patches;      /* keep contact-patch records (default 1) */
    double gravity;          /* m/s^2 (9.81) */
    /* Quasi-static start: before t = 0 the vehicle runs for settle_s at its speed with its frames held
     * at s_start (steady curving at that point, no output), so that a run started inside a curve does
     * not begin with the transient of a centred state. Curvature, cant and the bodies' headings rise
     * smoothly from 0 over the first 60 % of it (the rest settles at the full values), so that the
     * centred start is not thrown at its flange. NaN (default): 1 s if any body starts where the
     * curvature or cant is not zero, else 0 (so initial offsets on tangent track stay as given). */
    double settle_s;
    int max_nonlin_iters;    /* Newton iterations per step before CVODE cuts the step (0: CVODE's 3) */
    double newton_conv_coef; /* Newton convergence test: correction below this fraction of the local
                                error tolerance (CVODE's nlscoef). Default 0.1, CVODE's own. 1 was 4-14x
                                faster on worn treads while the gap-field zone width jumped (fixed
                                2026-12-20; now 1.0-2.2x) and made the wear-gap fit lose its effect:
                                an option (docs/performance.md) */
    dyn_table_cache *table_cache; /* NULL: the run builds its own tables */
    /* Polach creep model in the loop (dyn/creep.h): kA, kS reduction factors and falling friction
     * mu = mu0 [(1 - A) exp(-B w) + A]; defaults 1, 1, 1, 0 (Polach 1999, constant friction). */
    double polach_kA, polach_kS, polach_A, polach_B_s_per_mm;
    /* Elastic normal contact on rigid track (docs/theory.md §8.2): each zone's Hertz load along its
     * normal (DYN_NORMAL_ZONES, the default here and for cases), or the strip law (DYN_NORMAL_STRIPS,
     * the missions' default), the gradient of one elastic energy per wheel (dyn_gap_field_strips),
     * whose zones keep the patches, the creep forces and the damping with their share of its load.
     * Flexible track always uses the zones. */
    dyn_normal_law normal_law;
} dyn_sim_options;

/* CVODE's own Newton convergence coefficient (the default): the strict test that the campaign's and
 * the gap fit's retries of a failed run and the wear-gap runs use whatever the case or mission says */
#define DYN_NEWTON_COEF_STRICT 0.1

#define DYN_SIM_OPTIONS_INIT                                                                         \
    {20.0, DYN_SPEED_CONSTANT, __builtin_nan(""), __builtin_nan(""), 0.0, __builtin_nan(""), 0.1,   \
     1e-4, 1e-3, 0.0, 2, DYN_JAC_BAND_DQ, 20000, DYN_CONTACT_MATERIAL_INIT, DYN_CREEP_IN_LOOP_POLACH, \
     6, 6, 14.0, 0.1, 3.0, 4e-4, {0, 0, 0, 0}, {0, 0, 0, 0}, 0.0, 1, 1, 9.81, __builtin_nan(""), 0, 0.1, NULL, 1.0, 1.0, 1.0, 0.0, \
     DYN_NORMAL_ZONES}

/* One wheel at one output time. Forces on the RAIL, N: Y lateral positive toward the field side of that
 * rail (flange force on the outer rail is positive), Q vertical positive down. */
typedef struct {
    double Y_N, Q_N, YQ;
    int n_contact;           /* patches carrying load */
    /* of the most loaded patch: */
    double y_wheel_mm, y_rail_mm; /* contact position on the wheel / rail profile (canonical frames) */
    double contact_angle_rad;     /* track frame (dyn/contact.h) */
    double xi, eta, phi;          /* creepages (-, -, rad/mm) */
    double N_N;                   /* normal force of that patch */
    double Tgamma_N;              /* sum over patches |Fx xi| + |Fy eta| [N] (T-gamma) */
    double mu;                    /* friction in use at that patch */
    int flange;                   /* 1 if a patch with |contact angle| > flange_angle_rad carries load */
} dyn_wheel_sample;

typedef struct {
    double y_mm;             /* lateral displacement relative to the track centre line */
    double yaw_rad;          /* angle of attack (yaw relative to the track tangent; + heads to the right) */
    double sumY_N;           /* sum of the lateral forces of both wheels on the track, + to the right (ΣY) */
    double spin_dev[2];      /* wheel spin minus v/r0, rad/s (left, right) */
    double gauge_dyn_mm;     /* flexible track: loaded gauge (nominal + both heads' lateral shift) */
    double rail_head_dy_mm[2]; /* flexible: head lateral displacement toward the field side */
    double rail_roll_rad[2];   /* flexible: rail roll, + head toward the field side */
    double rail_dz_mm[2];      /* flexible: rail vertical displacement, + down */
    dyn_wheel_sample w[2];
} dyn_wheelset_sample;

typedef struct {
    double t_s;              /* simulated time */
    double s_m;              /* carbody centre position along the track */
    double v_mps;            /* vehicle speed */
    double ws_s_m[DYN_VEH_NWS]; /* wheelset positions along the track */
    double carbody_y_mm, carbody_roll_rad;
    double bogie_y_mm[DYN_VEH_NBOGIE]; /* bogie frames' lateral CoG displacement in their own frames */
    dyn_wheelset_sample ws[DYN_VEH_NWS];
} dyn_sim_sample;

/* A contact-patch record for the wear module: the patch (reference point, Hertz, creepages, forces,
 * friction, speed), which wheel it belongs to and where/when. One record per loaded patch per output. */
typedef struct {
    double t_s, s_m;         /* time and track position of that wheelset */
    int wheelset, side;
    dyn_patch patch;
} dyn_sim_patch;

typedef struct {
    double max_YQ[DYN_VEH_NWS][2];
    double max_Y_N[DYN_VEH_NWS][2];
    double max_Q_N[DYN_VEH_NWS][2];
    double max_dQQ[DYN_VEH_NWS][2];   /* max |Q - Q_static| / Q_static */
    double max_sumY_N[DYN_VEH_NWS];   /* max |ΣY| */
    double Q_static_N[DYN_VEH_NWS][2];
    /* Nadal limit (tan g - mu)/(1 + mu tan g) with g the largest flank angle of that wheel's profile and
     * mu the largest flange friction of the track */
    double nadal_limit[DYN_VEH_NWS][2];
    double flange_angle_rad[DYN_VEH_NWS][2];
    double sim_time_s, wall_time_s, real_time_factor; /* factor = simulated / wall */
    double distance_m;
    long n_steps, n_rhs, n_jac_rhs;
    size_t n_samples, n_patches;
    uint64_t irregularity_seed;
    size_t n_contact_tables;
    double table_build_s;    /* wall time spent building contact tables */
} dyn_sim_summary;

typedef struct dyn_sim dyn_sim;

/* Called at every output time; return non-zero to stop the run (dyn_sim_run returns 0 then). */
typedef int (*dyn_sim_callback)(const dyn_sim_sample *sample, const dyn_sim_patch *patches, size_t n_patches,
                                void *user);

/* Validates vehicle, track and options (DYN_EINPUT naming the field), builds the track model and the
 * contact tables, and the static state. */
int dyn_sim_create(dyn_sim **out, const dyn_vehicle *veh, const dyn_track *track, const dyn_sim_options *opt);
void dyn_sim_free(dyn_sim *sim);
/* Integrates from s_start to s_end. Any solver failure returns DYN_ENUMERIC with a message naming the
 * time, the track position and the offending state component (largest or NaN). */
int dyn_sim_run(dyn_sim *sim, dyn_sim_callback cb, void *user);
const dyn_sim_summary *dyn_sim_get_summary(const dyn_sim *sim);
/* Records kept in memory (record_samples / record_patches); valid until the next run or free. */
const dyn_sim_sample *dyn_sim_samples(const dyn_sim *sim, size_t *n);
const dyn_sim_patch *dyn_sim_patches(const dyn_sim *sim, size_t *n);
const dyn_track_model *dyn_sim_track(const dyn_sim *sim);
/* Fault-injection hook for the tests: from carbody position s_m on (after the settling phase), the
 * right-hand side reports an unrecoverable failure, so dyn_sim_run fails exactly as on a solver
 * failure (DYN_ENUMERIC, message with time and position). */
int dyn_sim_inject_failure(dyn_sim *sim, double s_m);
/* Number of state variables and their names ("ws2.y", "bogie0.yaw", "rail1R.roll", ...). */
size_t dyn_sim_n_states(const dyn_sim *sim);
const char *dyn_sim_state_name(const dyn_sim *sim, size_t i);

#endif
