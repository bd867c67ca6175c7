/* railwear pipeline — sim-to-real gap diagnosis of one case against measured channels (docs/gap.md).
 *
 *   1. align: spikes removed from each measured channel (Hampel filter), the track-position lag of
 *      the measurement estimated against the baseline run (least squares over all channels);
 *   2. where: the residual measured - baseline, each channel scaled by its spread, split by channel
 *      type, track zone (tangent, transitions, curve by radius class) and wheelset, each part's share
 *      of the residual energy and how much of it is bias (mean) rather than fluctuation;
 *   3. which: every candidate effect's signature (run at its probe value minus baseline) is scored
 *      by the share of the training residual it explains; the leading ones are fitted by bounded
 *      Levenberg-Marquardt on the training rows (alternate blocks of the track);
 *   4. how far: held-out RMS before/after and shrink 1 - after/before for the other blocks; the
 *      diagnosis is significant if the best penalised shrink reaches opts.min_shrink.
 * The diagnosis reads only the measured table and the case.
 *
 * Wear outcomes (a distance_km file: Sh, Sd, qR per wheel at workshop visits) are diagnosed against a
 * mission instead of a case: every run is a wear campaign (gap_wear_model.h) to the last measured
 * distance, there is no lag, the residual is split by wear parameter, profile zone and wheelset, and
 * the later distances are held out (the fit must predict how the wear goes on). */
#ifndef RW_GAP_DIAGNOSE_H
#define RW_GAP_DIAGNOSE_H

#include "gap_channels.h"
#include "gap_effects.h"
#include "gap_model.h"
#include "measured.h"

#include <stddef.h>

typedef struct {
    double block_m;       /* length of the alternating training / held-out blocks (20 m) */
    double max_lag_m;     /* lag search range +- (5 m) */
    double min_shrink;    /* significance threshold on the penalised held-out shrink (0.15) */
    double param_penalty; /* subtracted from the shrink per fitted parameter (0.03) */
    int n_fit;            /* candidates fitted, by signature score (3) */
    int max_iter;         /* Levenberg-Marquardt iterations per candidate (8) */
    int threads;          /* OpenMP threads for the runs (0: default) */
    const char *effects;  /* comma-separated candidates (NULL: the whole library) */
    double wear_train_fraction; /* wear outcomes: the distances up to this fraction of the measured
                                 * span train, the later ones are held out (0.5) */
    int wear_steps;       /* wear outcomes: equal wear steps of every campaign (RW_GAP_WEAR_STEPS) */
} rw_gap_opts;
#define RW_GAP_WEAR_STEPS 3
#define RW_GAP_OPTS_INIT {20.0, 5.0, 0.15, 0.03, 3, 8, 0, NULL, 0.5, RW_GAP_WEAR_STEPS}

typedef struct {
    char channel[24];    /* channel type, e.g. "gauge_dyn_mm" */
    char zone[32];       /* "tangent", "transition_in", "curve R<300", ... */
    int wheelset;
    double share;        /* of the total residual energy */
    double bias_share;   /* part of this group's energy that is its mean (bias) */
    double rms;          /* RMS residual in the channel's unit */
    size_t n;
} rw_gap_where;

typedef struct {
    const rw_gap_effect *effect;
    double signature;    /* share of the training residual energy the probe signature explains */
    int fitted;
    double v[RW_GAP_MAX_PARAMS], sd[RW_GAP_MAX_PARAMS]; /* fitted values, formal 1-sigma */
    double train_rms_before, train_rms_after;            /* normalised residual RMS */
    double heldout_rms_before, heldout_rms_after, shrink, score; /* score: shrink - penalty */
    int n_runs, failed;
    char message[256];   /* why a fit failed */
} rw_gap_candidate;

typedef struct {
    int wear;                     /* 1: wear outcomes against distance (the axis is distance_km) */
    double lag_m;                 /* measured position + lag = model position (0 for wear outcomes) */
    size_t n_rows, n_values, n_missing, n_outliers, n_outside;
    size_t nch;
    rw_channel *ch;
    double *scale;                /* per channel */
    size_t n_where;
    rw_gap_where *where;          /* sorted by share, descending */
    size_t n_cand;
    rw_gap_candidate cand[16];    /* ranked */
    int significant;
    double *x;                    /* model positions of the rows */
    double *meas, *base, *corr;   /* n_rows x nch (NaN where missing); corr from the first candidate */
    int *heldout;                 /* per row */
    int n_runs;
    double wall_s;
} rw_gap_result;

int rw_gap_diagnose(const char *case_path, const rw_measured *m, const char *measured_path, const rw_gap_opts *opts,
                    rw_gap_result **out);
void rw_gap_result_free(rw_gap_result *r);

#endif
