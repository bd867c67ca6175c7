/* railwear — contact tables: rigid contact of one wheelset over a grid of lateral shifts (libdyn).
 * Built once per profile state (profiles are frozen within a wear step) and interpolated by the
 * dynamics. Contact jumps (tread -> flange, one -> two points) are located by bisection to
 * DYN_CONTACT_JUMP_TOL_MM and get a row on each side, so interpolation never smooths a jump away:
 * between two rows whose contact points do not correspond, the nearer row is used. */
#ifndef DYN_CONTACT_TABLE_H
#define DYN_CONTACT_TABLE_H

#include "dyn/contact.h"

#include <stddef.h>

#define DYN_CONTACT_JUMP_TOL_MM 1e-3
/* A point is "in contact" in a rigid row when its gap is below this. */
#define DYN_CONTACT_TOUCH_MM 1e-4

typedef struct {
    double y_mm;
    dyn_wheelset_pose pose;   /* rigid z_axle and roll at this shift */
    dyn_contact_side side[2]; /* candidates up to the table's gap_max */
    double dr_mm;             /* r_right - r_left of the primary points (EN 15302 sign: > 0 for y > 0) */
} dyn_contact_row;

typedef struct dyn_contact_table dyn_contact_table;

typedef enum {
    DYN_TABLE_ROLL_FREE = 0, /* rigid wheelset: roll and height from contact on both rails */
    DYN_TABLE_LEVEL = 1      /* roll held at 0, each wheel on its rail (EN 15302 reference) */
} dyn_table_mode;

/* Builds rows for y = y_min, y_min + step, ..., y_max (plus the rows at jumps), yaw fixed.
 * gap_max_mm: candidates with a larger gap are not stored (e.g. 1 mm). */
int dyn_contact_table_build(dyn_contact_table **out, const dyn_contact_geom *g, double y_min, double y_max,
                            double step, double yaw_rad, double gap_max_mm, dyn_table_mode mode);
/* Part of that table: its grid rows that bracket [y_lo, y_hi] (from the last at or below y_lo to the
 * first at or above y_hi, within the grid) and the jump rows between them, the same rows to the bit
 * as the whole table's (every row is solved on its own). */
int dyn_contact_table_build_part(dyn_contact_table **out, const dyn_contact_geom *g, double y_min, double y_max,
                                 double step, double y_lo, double y_hi, double yaw, double gap_max, dyn_table_mode mode);
void dyn_contact_table_free(dyn_contact_table *t);
size_t dyn_contact_table_size(const dyn_contact_table *t);
const dyn_contact_row *dyn_contact_table_row(const dyn_contact_table *t, size_t i);
/* Contact state at any y within the table range (DYN_EINVAL outside): linear interpolation between
 * neighbouring rows whose points correspond, else the nearer row. */
int dyn_contact_table_eval(const dyn_contact_table *t, double y_mm, dyn_contact_row *out);
/* y values where a jump was found (count and values, within the tolerance). */
size_t dyn_contact_table_jumps(const dyn_contact_table *t, const double **y_jumps);

#endif
