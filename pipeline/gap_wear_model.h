/* railwear pipeline — one wear campaign of a mission with some candidate effects switched on, reduced
 * to the wear outcomes (Sh, Sd, qR per wheel) against distance: the model of the wear-outcome gap
 * diagnosis and of `railwear gap synth` for a mission (docs/gap.md "Wear outcomes"). */
#ifndef RW_GAP_WEAR_MODEL_H
#define RW_GAP_WEAR_MODEL_H

#include "gap_model.h"

/* 1 in *is_mission if the YAML file at path is a mission (it has a `line` or `route` key), 0 if it is
 * a case; DYN_EINPUT if it cannot be read. */
int rw_gap_is_mission(const char *path, int *is_mission);

/* Loads the mission, applies the effects, runs the campaign to distance_km (one thread, history
 * only, in a temporary directory that is removed afterwards; wear steps of fixed_step_km, or the
 * mission's adaptive steps if 0) and returns the history: t->s are the distances of the wear steps
 * [km] (0 first), t->v the channels ch (wear outcomes) at each. Errors: DYN_EINPUT (mission, effect
 * not applicable), DYN_ENUMERIC (a dynamics run failed), DYN_EIO. */
int rw_gap_wear_simulate(const char *mission_path, const rw_gap_on *on, size_t n_on, const rw_channel *ch, size_t nch,
                         double distance_km, double fixed_step_km, rw_gap_trace *out);

#endif
