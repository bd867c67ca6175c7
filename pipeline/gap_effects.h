/* railwear pipeline — the library of candidate unmodelled effects for the gap diagnosis (PHYSICS.md
 * §12, docs/gap.md). Each effect is a switchable extension of a loaded case with 1..2 bounded
 * parameters; `railwear gap --list-effects` prints this table. Applying an effect changes only the
 * case in memory (vehicle, track, options); the baseline is the case as given. */
#ifndef RW_GAP_EFFECTS_H
#define RW_GAP_EFFECTS_H

#include "inputs.h"
#include "mission.h"

#include <stddef.h>

#define RW_GAP_MAX_PARAMS 2

typedef struct {
    const char *name;  /* with its unit in the name, e.g. "offset_mm" */
    double lo, hi;     /* bounds */
    double probe;      /* typical magnitude: the sensitivity signature is taken there */
    int log_scale;     /* 1: fitted and drawn uniformly in log(value) */
} rw_gap_param;

typedef struct {
    const char *name;
    const char *what;  /* one line for --list-effects */
    int np;
    rw_gap_param p[RW_GAP_MAX_PARAMS];
    /* Applies the effect with values v[np] to c (DYN_EINPUT if it cannot apply to this case). */
    int (*apply)(rw_case *c, const double *v);
} rw_gap_effect;

extern const rw_gap_effect rw_gap_effects[];
extern const size_t rw_gap_n_effects;

const rw_gap_effect *rw_gap_effect_find(const char *name);
/* Applies effect e with values v to every case of a wear mission (the wear-outcome diagnosis): the
 * effect's own apply on a case view of the mission (its vehicle, dynamics options and, for a
 * statistical line, a track of the line's gauge, inclination, friction, flexibility, irregularity and
 * rails), the changes copied back into the mission (friction into every curve class, an extra
 * traction torque also into the cases that carry their own, a worn rail as the rails' start). */
int rw_gap_apply_mission(const rw_gap_effect *e, rw_mission *m, const double *v);
/* Parameter value <-> unit interval (linear or logarithmic in the bounds). */
double rw_gap_param_from_unit(const rw_gap_param *p, double u);
double rw_gap_param_to_unit(const rw_gap_param *p, double v);

#endif
