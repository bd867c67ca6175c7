/* railwear pipeline — YAML vehicle, track and case files mapped to the libdyn descriptions
 * (dyn/vehicle.h, dyn/track.h, dyn/sim.h). The key names and their units are documented at the top of
 * missions/vehicles/metro.yaml, missions/tracks/metro-r100.yaml and missions/cases/metro-r100.yaml;
 * file units (kN/mm, kN m/rad, km/h, m) are converted here to the library units (N/mm, N mm/rad, ...).
 *
 * Every value is range-checked with its file and line (yaml_doc.h), so that bad inputs are reported as
 * "FILE:LINE: ..." before any output is created. Profiles are a built-in name (s1002, 60e1, 54e1, 50e6)
 * or a file path relative to the YAML file that names it (rw_load_profile).
 *
 * Reuse for missions: rw_vehicle_read / rw_track_read take a node (the value of `vehicle:` / `track:`:
 * a file name or a mapping, which may `include:` a file and override some of its keys) and fill the dyn
 * description, with profiles and arrays owned by an rw_store. */
#ifndef RW_INPUTS_H
#define RW_INPUTS_H

#include "yaml_doc.h"

#include "dyn/sim.h"
#include "dyn/track.h"
#include "dyn/vehicle.h"

#include <stddef.h>

/* Owner of what the dyn descriptions point to (profiles, arrays). */
typedef struct {
    dyn_profile **profiles;
    size_t n_profiles, cap_profiles;
    void **blocks;
    size_t n_blocks, cap_blocks;
} rw_store;

void rw_store_free(rw_store *st); /* frees the contents (st itself may be on the stack) */
/* calloc'd block of n doubles owned by st (NULL on failure) */
double *rw_store_doubles(rw_store *st, size_t n);
void *rw_store_block(rw_store *st, size_t size); /* zeroed, owned by st */
/* Hands p over to st (freed with it); on failure p is still the caller's. */
int rw_store_adopt_profile(rw_store *st, dyn_profile *p);
/* Loads a profile named by `key` in map (built-in name or path relative to the map's file);
 * stores it in st; DYN_EINPUT with the key's file:line if it cannot be read. */
int rw_store_profile(rw_store *st, const rw_ynode *map, const char *key, dyn_profile_kind kind,
                     const dyn_profile **out);

/* node: file name (loaded into doc) or mapping. */
int rw_vehicle_read(rw_ydoc *doc, const rw_ynode *node, rw_store *st, dyn_vehicle *out);
int rw_track_read(rw_ydoc *doc, const rw_ynode *node, rw_store *st, dyn_track *out);
/* Resolves `node` (a file name or a mapping) to a mapping; what names it in messages. */
int rw_input_resolve(rw_ydoc *doc, const rw_ynode *node, const char *what, const rw_ynode **map);
/* `traction:` mapping applied to the vehicle's torques (used by the vehicle file and by cases). */
int rw_traction_read(const rw_ynode *map, rw_store *st, dyn_vehicle *v);
/* friction: {mu, mu_flange} (values left untouched when absent). */
int rw_friction_read(const rw_ynode *map, double *mu, double *mu_flange);
/* Flexible-track parameters (kN/mm, kN m/rad in the file) over the values already in f. */
int rw_flex_read(const rw_ynode *map, dyn_flex_track *f);
/* Rail inclination key (ratio 1/40, number or inf) as an angle [rad]. */
int rw_yget_inclination(const rw_ynode *map, const char *key, rw_yreq req, double *rad);

/* A case: vehicle + track + speed + options. */
typedef struct {
    const char *path;      /* case file as given */
    const char *name;      /* `name:` or the file name */
    const char *vehicle_name, *track_name;
    dyn_vehicle vehicle;
    dyn_track track;
    dyn_sim_options options;
    double mu_flange_max;  /* largest flange friction over the track (Nadal limit in the summary) */
    unsigned long long seed;
    int seed_given;
    rw_ydoc *doc;
    rw_store store;        /* profiles, sections and tables the descriptions point to */
} rw_case;

/* Loads and validates a case file; *out is NULL on failure (message in dyn_error_message()). */
int rw_case_load(rw_case **out, const char *path);
void rw_case_free(rw_case *c);

#endif
