/* railwear pipeline — rigid contact geometry of a wheelset on its rails, as run outputs (issue 7).
 *
 * A `sim` run (its leading wheelset on the track's rails) and a `campaign` run after every step (the
 * leading wheelset new and worn, on the new rails) write two files that the report plots:
 *  - contact_geometry.csv: for each set and lateral shift y of the wheelset (−Y..Y mm at 0.1 mm, plus
 *    the rows on both sides of each contact jump) the roll, the rolling-radius difference Δr and every
 *    contact candidate within 0.5 mm of touching (contact positions on wheel and rail);
 *  - conicity.csv: for each set the equivalent conicity tanγe vs amplitude by the EN 15302
 *    integration method (PHYSICS.md §4, libdyn/conicity.h) from that Δr.
 * The wheelset is rigid and free to roll (DYN_TABLE_ROLL_FREE, as the dynamics' tables); `railwear
 * conicity --roll-free` gives the same numbers for one set. */
#ifndef RW_CONTACT_GEOMETRY_H
#define RW_CONTACT_GEOMETRY_H

#include "dyn/contact.h"
#include "dyn/contact_table.h"
#include "dyn/profile.h"
#include "dyn/vehicle.h"

#include <stddef.h>

typedef struct {
    const char *label;           /* e.g. "new", "step 12 (1520 km)"; no commas */
    const dyn_profile *wheel[2]; /* left, right */
    const dyn_profile *rail[2];  /* left, right, as mounted (inclination applied) */
} rw_geometry_set;

/* Track geometry of a vehicle's wheelset on a track of the given gauge (b2b, flange back, r0 from
 * the vehicle; gauge measured 14 mm below the top of rail). */
dyn_track_geom rw_vehicle_track_geom(const dyn_vehicle *v, double gauge_mm);
/* A copy of an upright rail head rotated by the inclination (the rail as the contact tables mount it). */
int rw_mounted_rail(const dyn_profile *upright, double incline_rad, dyn_profile **out);

/* Δr(y) [mm] sampled every sample_mm over the table's range (rows at jumps located by the table),
 * signed r_right − r_left (grows with y, as EN 15302 needs), and e = half the lateral distance between
 * the two primary contact points at y = 0 [mm]. *y and *dr are malloc'ed (caller frees). */
int rw_dr_sample(const dyn_contact_table *t, double y_max_mm, double sample_mm, double **y, double **dr, size_t *n,
                 double *e_mm);

/* Writes the two files (atomically; paths of contact_geometry.csv and conicity.csv) for n sets on
 * one track geometry. A set whose Δr has no stable equilibrium gets no conicity rows (a '#' line in
 * the file says so). */
int rw_contact_geometry_write(const char *geometry_path, const char *conicity_path, const rw_geometry_set *sets,
                              size_t n, const dyn_track_geom *track);

/* The same in two parts, for a caller that keeps a set's rows: a campaign builds its "new" set once
 * and only the worn one after each step. The paths name the files in error messages. */
typedef struct rw_geometry_rows rw_geometry_rows;
int rw_geometry_rows_build(const rw_geometry_set *set, const dyn_track_geom *track, const char *geometry_path,
                           const char *conicity_path, rw_geometry_rows **out);
void rw_geometry_rows_free(rw_geometry_rows *r);
/* Writes the two files (atomically) from rows in the given order. */
int rw_contact_geometry_write_rows(const char *geometry_path, const char *conicity_path,
                                   const rw_geometry_rows *const *rows, size_t n);

#endif
