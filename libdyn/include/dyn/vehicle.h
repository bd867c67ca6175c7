/* railwear — vehicle parameters for the dynamics (libdyn): one carbody on two bogies with two wheelsets
 * each (the standard layout; wheelset 0 leads, then 1 (same bogie), 2, 3), primary and secondary
 * suspension, yaw dampers, anti-roll bars, wheelset type (conventional, independently rotating wheels,
 * differential with friction torque), traction/braking torque, running resistance (PHYSICS.md §10).
 *
 * Frames (as dyn/contact.h): x forward, y right, z down; side 0 = left, 1 = right.
 * Units: masses kg; inertias kg m^2 (Ixx roll, Iyy pitch / spin axis, Izz yaw); geometry mm; springs
 * N/mm; dampers N s/mm; roll stiffness N mm/rad; torques N m; speed in the tables km/h.
 * Heights are measured UP from the top of rail (a positive number), as vehicle data sheets give them.
 * Suspension elements are per spring (per side of a wheelset for the primary, per side of a bogie for the
 * secondary), directions x/y/z of the upper body's track-following frame. Vertical static preloads are
 * computed from the masses (each spring carries its share of the weight), so every characteristic below
 * is the force CHANGE from the static position; the static position is the nominal geometry.
 * Ownership: plain description; tables and profile pointers are caller-owned and only read by
 * dyn_sim_create (which copies what it keeps). */
#ifndef DYN_VEHICLE_H
#define DYN_VEHICLE_H

#include "dyn/profile.h"

#include <stddef.h>

#define DYN_VEH_NBOGIE 2
#define DYN_VEH_NWS 4
#define DYN_PWL_MAX 16

typedef struct {
    double mass_kg;
    double Ixx, Iyy, Izz; /* kg m^2 about the CoG */
    double h_cog_mm;      /* CoG height above the top of rail */
} dyn_body_param;

/* One direction of one suspension element: force change f(d) - f(0) for the relative displacement d
 * [mm] of the lower body's attachment point from the upper one's, in the upper body's frame (the force
 * on the lower body is -f - c d'). A bump stop adds k_stop (|d| - gap) beyond |d| > gap. */
typedef struct {
    double k;          /* N/mm (used when n_pwl < 2) */
    double c;          /* N s/mm, linear damper in parallel */
    double gap_mm;     /* bump-stop clearance; <= 0: no bump stop */
    double k_stop;     /* N/mm beyond the clearance */
    int n_pwl;         /* >= 2: piecewise-linear force [N] vs displacement [mm] replaces k (ascending
                          x, must contain a point at or around 0; extrapolated with the end slopes) */
    double pwl_x_mm[DYN_PWL_MAX];
    double pwl_f_N[DYN_PWL_MAX];
} dyn_spring_1d;

#define DYN_SPRING_1D_INIT {0.0, 0.0, 0.0, 0.0, 0, {0}, {0}}

typedef struct {
    dyn_spring_1d dir[3]; /* x, y, z */
} dyn_spring_3d;

typedef enum {
    DYN_WS_CONVENTIONAL = 0,  /* rigid axle: both wheels spin together */
    DYN_WS_IRW = 1,           /* independently rotating wheels: each wheel its own spin */
    /* differential: omega0 = (omegaL + omegaR)/2 driven, the wheels lock while |tauL - tauR| < 2 tau_f
     * (PHYSICS.md §10); modelled as a regularised friction clutch between the two wheels. */
    DYN_WS_DIFFERENTIAL = 2
} dyn_wheelset_type;

typedef enum {
    DYN_TORQUE_NONE = 0,
    DYN_TORQUE_CONSTANT = 1,  /* torque_Nm */
    DYN_TORQUE_TABLE = 2,     /* torque_Nm_tab[i] at s_m_tab[i] (track position, m), linear, held at ends */
    DYN_TORQUE_SPEED = 3      /* from the vehicle speed profile (dyn_vehicle.speed_profile) */
} dyn_torque_mode;

/* Traction (> 0) / braking (< 0) torque on a wheelset [N m], split equally between its wheels
 * (a differential splits it through its gear; IRW: per wheel half). */
typedef struct {
    dyn_torque_mode mode;
    double torque_Nm;
    size_t n_tab;
    const double *s_m_tab;       /* caller-owned */
    const double *torque_Nm_tab; /* caller-owned */
    double torque_max_Nm;        /* DYN_TORQUE_SPEED: |torque| limit per wheelset (0: none) */
} dyn_torque;

/* Target speed v(s) for DYN_TORQUE_SPEED: the driven wheelsets share the torque of a proportional
 * controller plus feed-forward, torque = r0 (m_total a_target + resistance + k_p m_total (v_t - v)) / n
 * (k_p [1/s]). Requires the free-speed mode of the simulation (dyn_sim_options.speed_mode). */
typedef struct {
    size_t n;
    const double *s_m;   /* caller-owned, ascending */
    const double *v_kmh; /* caller-owned */
    double k_p;          /* 1/s, default 0.5 */
} dyn_speed_profile;

/* Running resistance R = (a + b v) Q + c n + (d + z) e v^2 [N], v in m/s, Q vehicle weight in kN,
 * n wheelsets, z body pieces (PHYSICS.md §10: a 0.65, b 0.054, c 147, d 2.7, e 1.271, z 1). Applied to
 * the carbody as a longitudinal force in the free-speed mode; reported always. */
typedef struct {
    int enabled;
    double a, b, c, d, e, z;
} dyn_resistance;

typedef struct {
    const char *name;           /* for messages; may be NULL */
    dyn_body_param carbody, bogie, wheelset; /* all bogies alike, all wheelsets alike */
    double wheelset_spin_inertia; /* Iyy of the whole wheelset about its axle, kg m^2 (IRW/differential:
                                     half per wheel); if 0: wheelset.Iyy */
    /* Extra non-suspended mass on each wheelset (e.g. a 400 kg reduction gear), lateral offset from the
     * wheelset centre (+ right): shifts the static wheel loads. */
    double gear_mass_kg, gear_offset_y_mm;
    /* Lateral offset of the carbody centre of gravity from the vehicle centre line [mm, + right]
     * (uneven loading, PHYSICS.md §12): the carbody weight acts at that offset, a constant roll moment
     * that the suspension carries as a wheel-load shift (0: centred). */
    double carbody_cog_y_mm;
    /* Geometry [mm] */
    double bogie_pivot_half_mm;  /* half distance between bogie centres (metro: 6300) */
    double half_wheelbase_mm;    /* half of the bogie wheelbase (metro: 1050) */
    double primary_half_spacing_mm;   /* lateral half spacing of the primary springs (1000) */
    double secondary_half_spacing_mm; /* lateral half spacing of the secondary springs (1000) */
    double primary_height_mm;    /* height of the primary spring line above top of rail (~ r0) */
    double secondary_height_mm;  /* height of the secondary spring line above top of rail */
    dyn_spring_3d primary;       /* per spring, 2 per wheelset */
    dyn_spring_3d secondary;     /* per spring, 2 per bogie */
    /* Yaw dampers: longitudinal dampers between bogie and carbody at lateral +-half spacing, one per side
     * per bogie; force saturates at force_max_N (0: none). */
    double yaw_damper_c;         /* N s/mm, 0: none */
    double yaw_damper_half_spacing_mm;
    double yaw_damper_force_max_N;
    double anti_roll_k;          /* N mm/rad per bogie between carbody roll and bogie roll, 0: none */
    /* Wheelsets */
    dyn_wheelset_type ws_type[DYN_VEH_NWS];
    double tau_f_Nm[DYN_VEH_NWS]; /* differential friction torque (0 = open) */
    dyn_torque torque[DYN_VEH_NWS];
    dyn_speed_profile speed_profile;
    dyn_resistance resistance;
    double r0_mm;                /* nominal rolling radius at wheel profile y = 0 (metro: 425) */
    double b2b_mm;               /* back-to-back (1360) */
    double flange_back_y_mm;     /* wheel-profile y of the flange back (-70 for S1002) */
    /* Wheel profiles in the canonical frame, per wheelset and side; NULL: wheel_default. */
    const dyn_profile *wheel_profile[DYN_VEH_NWS][2];
    const dyn_profile *wheel_default;
} dyn_vehicle;

/* Fills v with the metro tractive segment of PHYSICS.md §10 (masses, spring rates and damping as stated
 * there; the inertias, heights, spacings, and the yaw-damper/anti-roll values are ASSUMPTIONS listed in
 * vehicle.c). Wheel profiles are left NULL (the caller sets wheel_default). */
void dyn_vehicle_init_metro(dyn_vehicle *v);
/* Fills v with a passenger coach after the Manchester benchmark vehicle (Iwnicki 1998, parameters as
 * published for that benchmark; yaw dampers and heights ASSUMED, see vehicle.c), r0 460 mm. */
void dyn_vehicle_init_coach(dyn_vehicle *v);
/* Total mass [kg] (carbody + bogies + wheelsets + gears). */
double dyn_vehicle_total_mass(const dyn_vehicle *v);
/* Checks the description: DYN_EINPUT with a message naming the field for negative masses, missing
 * profiles, non-ascending tables, etc. */
int dyn_vehicle_validate(const dyn_vehicle *v);
/* Running resistance [N] at speed v [m/s] (0 if disabled). */
double dyn_vehicle_resistance_N(const dyn_vehicle *v, double v_mps);

#endif
