/* Shared helper of the gap-field tests: the demo's ws3 left wheel after 4 467 km (tests/data/worn)
 * on 60E1 1:20, its contact geometry and its gap field (+-14 mm, 0.02 mm rows, as the dynamics). */
#ifndef TEST_WORN_FIELD_H
#define TEST_WORN_FIELD_H

#include "dyn/contact.h"
#include "dyn/profile_builtin.h"
#include "dyn/profile_io.h"
#include "testing.h"

#include <math.h>

typedef struct {
    dyn_profile *w, *r;
    dyn_contact_geom *g;
    dyn_gap_field *f; /* NULL if anything failed (the failure is counted) */
} worn_field;

static inline void worn_field_open(worn_field *wf)
{
    wf->w = wf->r = NULL, wf->g = NULL, wf->f = NULL;
    CHECK_OK(dyn_profile_read(&wf->w, RW_SOURCE_DIR "/tests/data/worn/demo-4467km-ws3-left.prw.gz", DYN_PROFILE_WHEEL));
    CHECK_OK(dyn_profile_builtin(&wf->r, "60e1", 0.1, atan(1.0 / 20.0)));
    dyn_track_geom tg = DYN_TRACK_GEOM_INIT;
    if (wf->w && wf->r) CHECK_OK(dyn_contact_geom_create(&wf->g, wf->w, wf->w, wf->r, wf->r, &tg));
    if (wf->g) CHECK_OK(dyn_gap_field_create(&wf->f, wf->g, 14.0, 0.02));
}

static inline void worn_field_close(worn_field *wf)
{
    dyn_gap_field_free(wf->f);
    dyn_contact_geom_free(wf->g);
    dyn_profile_free(wf->w);
    dyn_profile_free(wf->r);
}

#endif
