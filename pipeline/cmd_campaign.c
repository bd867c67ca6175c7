/* railwear campaign — runs a wear mission (see campaign.h); also the engine of `railwear demo`. */
#include "cli.h"

#include "campaign.h"
#include "report.h"
#include "dyn/error.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#ifdef RW_HAVE_MPI
#include <mpi.h>
#endif

static const char usage[] =
    "usage: railwear campaign MISSION.yaml --out DIR [--resume] [--threads N] [--distance KM] [--json]\n"
    "Runs the wear campaign of a mission: dynamics of every case, wear, adaptive steps, profile\n"
    "updates, until the mission distance (or --distance) or, if the mission says so, the first\n"
    "reprofiling limit. Writes DIR/history.csv, DIR/summary.json, DIR/profiles/, DIR/checkpoint.txt\n"
    "(after every step). --resume continues a stopped run from its last checkpoint. --threads runs\n"
    "the cases of a step in parallel (results do not depend on it). In an MPI build, start with\n"
    "mpirun -np N railwear campaign ...; each case goes to whichever rank asks next.\n";

int rw_campaign_main(const char *cmd, const char *mission_path, const char *out, int resume, int threads,
                     double distance, int json);

int rw_campaign_main(const char *cmd, const char *mission_path, const char *out, int resume, int threads,
                     double distance, int json)
{
    rw_campaign_opts o = {out, resume, threads, distance, isatty(2) && !json, 0, 1, 0, 0, NAN, 0, 0};
    const char *fault = getenv("RAILWEAR_FAULT_CASE"); /* test hook (campaign.h) */
    if (fault && sscanf(fault, "%d:%d:%lf", &o.fault_step, &o.fault_case, &o.fault_s_m) != 3) o.fault_step = 0;
#ifdef RW_HAVE_MPI
    int inited = 0;
    MPI_Initialized(&inited);
    int level = MPI_THREAD_SINGLE;
    /* the threads of a rank draw cases through MPI one at a time (case_queue.c) */
    if (!inited) MPI_Init_thread(NULL, NULL, MPI_THREAD_SERIALIZED, &level);
    else MPI_Query_thread(&level);
    MPI_Comm_rank(MPI_COMM_WORLD, &o.mpi_rank);
    MPI_Comm_size(MPI_COMM_WORLD, &o.mpi_size);
    if (o.mpi_size > 1 && o.threads > 1 && level < MPI_THREAD_SERIALIZED) {
        if (o.mpi_rank == 0)
            fprintf(stderr, "railwear %s: this MPI library does not allow threads to call it (MPI_THREAD_SERIALIZED); "
                    "running one thread per rank\n", cmd);
        o.threads = 1;
    }
#endif
    rw_mission *m = NULL;
    int rc = rw_mission_load(&m, mission_path);
    rw_campaign_result r;
    if (rc == 0) rc = rw_campaign_run(m, &o, &r);
    int ec = 0;
    if (rc) ec = o.mpi_rank == 0 ? rw_report_error(cmd, rc) : rw_exit_code(rc);
    else if (o.mpi_rank == 0) {
        /* tiny wear-step thresholds make many short steps: the mission's max_steps ends the run early,
         * which must not look like a finished distance */
        if (!strcmp(r.stopped_by, "max_steps"))
            fprintf(stderr, "railwear %s: stopped after max_steps = %.0f wear steps at %.3f of %.3f km, before the "
                    "requested distance (raise max_steps in the mission; many short steps come from small "
                    "wheel_step_mm / rail_step_mm)\n", cmd, m->max_steps, r.distance_km, r.target_km);
        /* the report is part of every campaign's outputs */
        int rr = rw_report_run(out, NULL);
        if (rr) fprintf(stderr, "railwear %s: the campaign finished but its report failed: %s\n", cmd, dyn_error_message());
        if (rr) ec = RW_EXIT_RUNTIME;
        if (json) {
            FILE *f = fopen(r.summary_path, "r");
            char buf[8192];
            size_t n = f ? fread(buf, 1, sizeof buf, f) : 0;
            if (f) fclose(f);
            fwrite(buf, 1, n, stdout);
        } else {
            printf("%s: %d wear steps, %.1f km in %.1f s\n", m->name, r.steps, r.distance_km, r.wall_s);
            if (r.interval_found)
                printf("reprofiling interval: %.0f km (limiting parameter %s on wheel %s)\n", r.interval_km,
                       r.limiting_parameter, r.limiting_wheel);
            else {
                printf("reprofiling interval: not reached within %.0f km (no wheel reached Sh %.1f / Sd %.1f / qR %.1f mm)\n",
                       r.distance_km, m->Sh_max_mm, m->Sd_min_mm, m->qR_min_mm);
                if (r.projection.found)
                    printf("projected reprofiling interval: %.0f km (limiting parameter %s on wheel %s; linear trend "
                           "of %.0f-%.0f km, extrapolated)\n",
                           r.projection.interval_km, r.projection.parameter, r.projection.wheel,
                           r.projection.basis_from_km, r.projection.basis_to_km);
            }
            if (r.rail_limit.found)
                printf("rail limit: %s of rail %s reaches its limit after %.0f km\n", r.rail_limit.parameter,
                       r.rail_limit.rail, r.rail_limit.km);
            else if (m->W1_max_mm > 0 || m->W3_max_mm > 0)
                printf("rail limit: not reached within %.0f km (W1 %.3g / W3 %.3g mm)\n", r.distance_km, m->W1_max_mm,
                       m->W3_max_mm);
            printf("history: %s\nsummary: %s\nreport:  %s/report.html\n", r.history_path, r.summary_path, out);
        }
    }
    rw_mission_free(m);
#ifdef RW_HAVE_MPI
    if (!inited) MPI_Finalize();
#endif
    return ec;
}

int rw_cmd_campaign(int argc, char **argv)
{
    if (rw_wants_help(argc, argv)) {
        fputs(usage, stdout);
        return 0;
    }
    const char *mission = NULL, *out = NULL;
    int resume = 0, json = 0;
    double threads = 1, distance = NAN;
    for (int i = 1; i < argc; i++) {
        const char *a = argv[i];
        if (!strcmp(a, "--resume")) resume = 1;
        else if (!strcmp(a, "--json")) json = 1;
        else if (!strcmp(a, "--out") || !strcmp(a, "--threads") || !strcmp(a, "--distance")) {
            if (i + 1 >= argc) return rw_usage_error("campaign", "%s needs a value", a);
            const char *v = argv[++i];
            if (!strcmp(a, "--out")) out = v;
            else if (!strcmp(a, "--threads")) {
                if (rw_parse_double(v, &threads) || threads < 1 || threads > 256 || threads != floor(threads))
                    return rw_usage_error("campaign", "--threads expects an integer 1..256, got '%s'", v);
            } else if (rw_parse_double(v, &distance) || !(distance > 0))
                return rw_usage_error("campaign", "--distance expects km > 0, got '%s'", v);
        } else if (a[0] == '-') return rw_usage_error("campaign", "unknown option '%s' (see --help)", a);
        else if (mission) return rw_usage_error("campaign", "one mission file expected, got '%s' too", a);
        else mission = a;
    }
    if (!mission || !out) return rw_usage_error("campaign", "MISSION.yaml and --out DIR are required");
    return rw_campaign_main("campaign", mission, out, resume, (int)threads, distance, json);
}
