/* Private parts of the dynamics run (sim.c, sim_contact.c). Internal units: mm, N, s, rad; masses in
 * N s^2/mm (= kg / 1000), inertias in N mm s^2 (= kg m^2 * 1000). */
#ifndef DYN_SIM_IMPL_H
#define DYN_SIM_IMPL_H

#include "dyn/contact_table.h"
#include "dyn/sim.h"

/* Contact table of one wheelset profile pair on one rail profile/inclination (both rails alike; each
 * side uses its own side's data). */
typedef struct {
    const dyn_profile *wheel[2];
    int rail;
    double incl;
    dyn_contact_row *rows;
    size_t n;
    /* per side: row index i of jumps (rows i and i+1 a few um apart whose points do not all match);
     * around each, the two branches are blended over jump_width_mm */
    size_t *jump[2];
    int njump[2];
    double jump_width_mm;
    /* elastic contact without jumps (dyn/contact.h gap field); used by the loop when not NULL */
    dyn_contact_geom *geom;
    dyn_gap_field *field;
    int shared;      /* the arrays belong to a dyn_table_cache: sim_table_free leaves them */
} sim_table;

/* Most contact zones of one wheel in one evaluation (the gap field's basins and their segments). A
 * run of 8 basins alone has 36 segments: with room for 8 zones, a worn tread's whole-run zone was cut
 * off whenever the flange run split (docs/theory.md section 8.1). */
#define SIM_MAX_ZONES DYN_GAP_FIELD_MAX_ZONES

/* Interpolated data of one contact candidate (rigid table pose at that side's lateral shift). */
typedef struct {
    double gap, yc, zc, r, delta, yw, yr, zr, A, B;
    int idx_a, idx_b; /* rows used (a == b: a point of one row only) */
    int ka, kb;       /* point index in each row */
    double f;
    double w;         /* weight: 1 for points present in both rows; (1-f) or f for a point of one row only */
    double strip;     /* gap-field zones: the zone's share of the strip law's load over c [mm^2] */
} sim_cpt;

typedef struct {
    double z_axle, roll; /* rigid pose at that shift */
    int n;
    sim_cpt p[SIM_MAX_ZONES];
    int has_geo;         /* geo[] holds each point's geometry (gap field) */
    dyn_contact_point geo[SIM_MAX_ZONES];
} sim_side;

/* Hertz shape and Kalker coefficient lookups (log-spaced grids). */
typedef struct {
    int n;
    double lq0, dlq;           /* log(A/B) grid */
    double *m, *nn, *r;
    int nk;
    double lg0, dlg;           /* log(a/b) grid */
    double *c11, *c22, *c23;
    double Estar, G, nu;
} sim_lookup;

int sim_lookup_build(sim_lookup *L, double E, double nu, double G);
void sim_lookup_free(sim_lookup *L);
/* m, n, r for A/B = q */
void sim_hertz_shape(const sim_lookup *L, double q, double *m, double *n, double *r);
void sim_kalker(const sim_lookup *L, double a_over_b, double *c11, double *c22, double *c23);

/* A table's grid: the gap field and the rigid rows' grid over y in [-y_max, y_max] (mm) with the rows'
 * step and gap limit; the rigid rows are built only where the grid meets [rows_lo, rows_hi] (widened
 * to the bracketing grid rows). */
typedef struct {
    double y_max_mm, step_mm, gap_max_mm, rows_lo_mm, rows_hi_mm;
} sim_table_grid;

/* sim_table_build through a cache (sim_table_cache.c) for the n tables t[] whose keys (wheel, rail
 * index into rail_upright, incl) are set: each t[k] then refers to the cache's table (shared). */
int sim_table_cache_get_all(dyn_table_cache *c, sim_table *t, int n, const dyn_profile *const *rail_upright,
                            const dyn_track_geom *geom, const sim_table_grid *grid);
int sim_table_build(sim_table *t, const dyn_profile *wl, const dyn_profile *wr, const dyn_profile *rail_upright,
                    int rail_index, double incl, const dyn_track_geom *geom, const sim_table_grid *grid);
void sim_table_free(sim_table *t);
/* Side data at lateral shift y (returns 1 if y is outside the table). */
int sim_table_side(const sim_table *t, int side, double y, sim_side *out);
/* Contact zones of one side from the gap field at the actual wheelset height zw, roll rl and rail
 * vertical shift dzr; gaps are set so that the loop's overlap formula gives each zone's overlap. */
int sim_field_side(const sim_table *t, int side, double y, double zw, double rl, double dzr, double kp_epsilon,
                   sim_side *out);
/* Full contact point for output (interpolated like sim_table_side). */
void sim_table_point(const sim_table *t, int side, const sim_cpt *c, dyn_contact_point *out);

#endif
