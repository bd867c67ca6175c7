/* railwear pipeline — the wear campaign driver: the iterative loop of dynamics runs, wear, adaptive
 * step, profile update, measurement, history and checkpoints (issue 6).
 *
 * One step: every case of the mission runs its dynamics with the current wheel and rail profiles (in
 * parallel: OpenMP threads and, in an MPI build, ranks); each contact-patch record of a case becomes
 * wear (the mission's law on the FASTSIM element field) distributed along the wheel profile of that
 * wheel (depth per km run, averaged over the case's samples in its window) and along the rail profile
 * of the case's curve class (depth per axle passage times the passages per km); the case results are
 * summed in case order with their weights (so any thread or rank layout gives the same numbers bit for
 * bit), smoothed, and the step length is chosen so that the peak depth reaches the step threshold;
 * wheel profiles (per wheelset, left and right) and rail profiles (per curve class, outer and inner)
 * are updated, measured (Sh, Sd, qR; W1, W3, worn area against the new rail), recorded and
 * checkpointed. The loop ends at the mission distance, or at the reprofiling limit if the mission
 * says so. */
#ifndef RW_CAMPAIGN_H
#define RW_CAMPAIGN_H

#include "campaign_projection.h"
#include "campaign_rail_limits.h"
#include "mission.h"

typedef struct {
    const char *out_dir;
    int resume;          /* continue from out_dir/checkpoint.txt */
    int threads;         /* OpenMP threads over the cases of a step (>= 1) */
    double distance_km;  /* NaN: the mission's */
    int progress;        /* 1: progress line on stderr */
    int mpi_rank, mpi_size; /* 0, 1 without MPI */
    /* fault-injection hook for the tests ($RAILWEAR_FAULT_CASE = "STEP:CASE:S_M", read by
     * cmd_campaign.c): the dynamics of case CASE (0-based) in wear step STEP (1-based) fails from
     * track position S_M on as on a solver failure; fault_step 0: none */
    int fault_step, fault_case;
    double fault_s_m;
    int history_only;    /* 1: no profiles, wear rates or contact geometry per step (history.csv,
                          * summary.json and the checkpoint only: the gap diagnosis's model runs) */
    double fixed_step_km; /* > 0: every wear step this long (the last one what remains), instead of the
                           * mission's depth thresholds: the outcome at a given distance then varies
                           * continuously with a fitted parameter (gap diagnosis); 0: adaptive */
} rw_campaign_opts;

typedef struct {
    int steps;
    double distance_km;
    int interval_found;
    double interval_km;          /* reprofiling interval (NaN if no wheel reached a limit) */
    char limiting_parameter[8];  /* "Sh", "Sd", "qR" */
    char limiting_wheel[16];     /* "ws1_left" ... */
    rw_projection projection;    /* when no limit was reached: the trend's projection (campaign_projection.h) */
    double wall_s;
    /* why the loop ended: "distance" (the requested distance run), "limit" (stop_at_limit), or
     * "max_steps" (the mission's safety limit on wear steps, before the distance) */
    char stopped_by[16];
    double target_km;            /* the distance requested */
    char history_path[4200], summary_path[4200];
    rw_rail_limit rail_limit; /* first rail to reach limits.W1_max_mm / W3_max_mm */
} rw_campaign_result;

/* Runs (or resumes) the campaign; writes out_dir/history.csv, out_dir/summary.json, profiles per step
 * in out_dir/profiles/, out_dir/checkpoint.txt. Errors: DYN_EINPUT (bad resume state, output dir in
 * use), DYN_EIO, DYN_ENUMERIC (a dynamics run failed: the message names the case, time and track
 * position; the finished steps stay saved). */
int rw_campaign_run(const rw_mission *m, const rw_campaign_opts *o, rw_campaign_result *res);

#endif
