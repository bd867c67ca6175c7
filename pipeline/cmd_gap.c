/* railwear gap --measured DATA --case CASE.yaml|MISSION.yaml --out DIR [--json] [--threads N]
 * railwear gap synth --case CASE.yaml|MISSION.yaml --effect NAME[=VALUE,...] [--noise SIGMA] [--seed N] --out DATA
 * railwear gap --list-effects [--json]
 * Sim-to-real gap diagnosis (gap_diagnose.h) and the pseudo-measured data to check it with. */
#include "cli.h"
#include "gap_diagnose.h"
#include "gap_wear_model.h"
#include "mission.h"
#include "output_files.h"
#include "plot.h"

#include "dyn/error.h"
#include "dyn/track.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

static const char help[] =
    "usage: railwear gap --measured DATA --case CASE.yaml --out DIR [--json] [--threads N] [--effects A,B,...]\n"
    "       railwear gap --measured WEAR --case MISSION.yaml --out DIR [--wear-steps N] [...]\n"
    "       railwear gap synth --case CASE.yaml --effect NAME[=VALUE,...] [--effect ...] [--noise SIGMA]\n"
    "                          [--seed N] [--channels A,B,...] --out DATA\n"
    "       railwear gap synth --case MISSION.yaml [--effect ...] [--noise SIGMA] [--seed N]\n"
    "                          [--distance KM] [--visit-km KM] [--wear-steps N] [--channels A,B,...] --out DATA\n"
    "       railwear gap --list-effects [--json]\n"
    "\n"
    "Diagnoses where measured channels (DATA: CSV with a '# railwear-measured 1' header, docs/gap.md)\n"
    "depart from the dynamics of CASE, which unmodelled effect explains it and how far the gap shrinks\n"
    "on held-out stretches once that effect is fitted. Writes DIR/summary.json (where, ranking,\n"
    "significant), DIR/traces.csv.gz (measured, baseline, corrected per channel) and DIR/gap.svg/.png.\n"
    "Wear outcomes (DATA with a distance_km axis: Sh, Sd, qR per wheel at workshop visits) are\n"
    "diagnosed against the wear campaign of MISSION; the later distances are held out.\n"
    "  --wear-steps N  equal wear steps of every campaign to the last measured distance (3)\n"
    "  --json          print summary.json to stdout\n"
    "  --threads N     runs in parallel (OpenMP; results do not depend on it)\n"
    "  --effects A,B   candidates to try (default: the whole library)\n"
    "synth writes pseudo-measured data from CASE with the effects switched on (no VALUE: a random\n"
    "magnitude within the bounds, from the seed), Gaussian noise of SIGMA times each channel's spread\n"
    "(0.02), a random track-position lag of up to 2 m, a few missing values and spikes. The file keeps\n"
    "no trace of the effects. For a MISSION synth runs the campaign to --distance (the mission's) and\n"
    "writes Sh, Sd, qR of every wheel every --visit-km (a tenth of the distance) with noise, spikes\n"
    "and missing values. --list-effects prints the effects with their parameters and bounds.\n"
    "exit: 0 ok, 1 runtime failure (solver), 2 bad input (message names file and line)\n";

static void list_effects(int json)
{
    if (json) {
        printf("{\"effects\":[");
        for (size_t i = 0; i < rw_gap_n_effects; i++) {
            const rw_gap_effect *e = &rw_gap_effects[i];
            printf("%s{\"name\":\"%s\",\"what\":\"%s\",\"params\":[", i ? "," : "", e->name, e->what);
            for (int p = 0; p < e->np; p++)
                printf("%s{\"name\":\"%s\",\"min\":%g,\"max\":%g,\"probe\":%g}", p ? "," : "", e->p[p].name, e->p[p].lo,
                       e->p[p].hi, e->p[p].probe);
            printf("]}");
        }
        printf("]}\n");
        return;
    }
    printf("%-17s %-26s %10s %10s %8s  %s\n", "effect", "parameter", "min", "max", "probe", "what");
    for (size_t i = 0; i < rw_gap_n_effects; i++) {
        const rw_gap_effect *e = &rw_gap_effects[i];
        for (int p = 0; p < e->np; p++)
            printf("%-17s %-26s %10g %10g %8g  %s\n", p ? "" : e->name, e->p[p].name, e->p[p].lo, e->p[p].hi,
                   e->p[p].probe, p ? "" : e->what);
    }
}

/* ---------------------------------------------------------------- synth */
static int parse_effect(const char *arg, dyn_rng *rng, rw_gap_on *on)
{
    char name[64];
    const char *eq = strchr(arg, '=');
    size_t len = eq ? (size_t)(eq - arg) : strlen(arg);
    if (len >= sizeof name) len = sizeof name - 1;
    memcpy(name, arg, len);
    name[len] = '\0';
    on->effect = rw_gap_effect_find(name);
    if (!on->effect) {
        fprintf(stderr, "railwear gap synth: --effect %s: unknown effect; known:", name);
        for (size_t i = 0; i < rw_gap_n_effects; i++) fprintf(stderr, " %s", rw_gap_effects[i].name);
        fprintf(stderr, "\n");
        return RW_EXIT_INPUT;
    }
    const rw_gap_effect *e = on->effect;
    if (!eq) {
        for (int p = 0; p < e->np; p++) on->v[p] = rw_gap_param_from_unit(&e->p[p], dyn_rng_uniform(rng));
        return 0;
    }
    char buf[256];
    snprintf(buf, sizeof buf, "%s", eq + 1);
    int p = 0;
    for (char *tok = strtok(buf, ","); tok; tok = strtok(NULL, ","), p++) {
        double v;
        if (p >= e->np || rw_parse_double(tok, &v))
            return rw_usage_error("gap synth", "--effect %s: expected %d number(s) (%s%s%s)", arg, e->np, e->p[0].name,
                                  e->np > 1 ? "," : "", e->np > 1 ? e->p[1].name : "");
        if (v < e->p[p].lo || v > e->p[p].hi)
            return rw_usage_error("gap synth", "--effect %s: %s = %g outside [%g, %g]", arg, e->p[p].name, v, e->p[p].lo,
                                  e->p[p].hi);
        on->v[p] = v;
    }
    if (p != e->np)
        return rw_usage_error("gap synth", "--effect %s: expected %d number(s) (%s%s%s)", arg, e->np, e->p[0].name,
                              e->np > 1 ? "," : "", e->np > 1 ? e->p[1].name : "");
    return 0;
}

/* Drawn values of the effects, printed to the terminal only (never into the file). */
static void print_drawn(const rw_gap_on *on, size_t n_on)
{
    for (size_t i = 0; i < n_on; i++)
        for (int p = 0; p < on[i].effect->np; p++)
            printf(" %s.%s=%.6g", on[i].effect->name, on[i].effect->p[p].name, on[i].v[p]);
    if (!n_on) printf(" none");
}

/* Wear outcomes of a mission's campaign at workshop visits every visit_km, as a workshop measures
 * them: Gaussian noise of noise x each outcome's spread (floored at the gauge resolution), 1 % gross
 * errors of 6-10 spreads, 3 % wheels not measured at a visit. */
static int synth_wear(const char *path, const rw_gap_on *on, size_t n_on, const rw_channel *ch, size_t nch,
                      double distance_km, double visit_km, int wear_steps, double noise, dyn_rng *rng, const char *out)
{
    if (isnan(distance_km)) {
        rw_mission *ms = NULL;
        int rc = rw_mission_load(&ms, path);
        if (rc) return rw_report_error("gap synth", rc);
        distance_km = ms->distance_km;
        rw_mission_free(ms);
    }
    if (isnan(visit_km)) visit_km = distance_km / 10;
    size_t nv = (size_t)floor(distance_km / visit_km * (1 + 1e-12)) + 1;
    if (nv < 3 || nv > 100000)
        return rw_usage_error("gap synth", "--visit-km %g with --distance %g gives %zu visits (expected 3..100000)", visit_km,
                              distance_km, nv);
    double last = visit_km * (double)(nv - 1);
    rw_gap_trace t;
    /* the diagnosis's model: equal wear steps to the last visit */
    int rc = rw_gap_wear_simulate(path, on, n_on, ch, nch, last, last / wear_steps, &t);
    if (rc) return rw_report_error("gap synth", rc);
    char names[RW_MEASURED_MAX_COLS][32];
    const char *cols[RW_MEASURED_MAX_COLS];
    for (size_t j = 0; j < nch; j++) rw_channel_name(&ch[j], names[j], sizeof names[j]), cols[j] = names[j];
    rw_measured *m = NULL;
    if ((rc = rw_measured_create(&m, "distance_km", cols, nch, nv))) {
        rw_gap_trace_free(&t);
        return rw_report_error("gap synth", rc);
    }
    rw_measured_add_meta(m, "case", path);
    for (size_t i = 0; i < nv; i++) m->x[i] = visit_km * (double)i;
    for (size_t j = 0; j < nch; j++) {
        size_t hint = 0;
        double s = 0, s2 = 0;
        for (size_t i = 0; i < nv; i++) {
            double v = rw_gap_trace_at(&t, j, m->x[i], &hint);
            m->v[i * nch + j] = v, s += v, s2 += v * v;
        }
        double nn = (double)nv, sd = sqrt(fmax(0.0, (s2 - s * s / nn) / (nn - 1)));
        sd = fmax(sd, rw_channel_scale_floor(ch[j].type));
        for (size_t i = 0; i < nv; i++) {
            double v = m->v[i * nch + j] + noise * sd * dyn_rng_normal(rng), u = dyn_rng_uniform(rng);
            if (u < 0.01) v += (dyn_rng_uniform(rng) < 0.5 ? -1 : 1) * (6 + 4 * dyn_rng_uniform(rng)) * sd; /* gross error */
            else if (u < 0.04) v = NAN; /* not measured */
            m->v[i * nch + j] = v;
        }
    }
    rw_gap_trace_free(&t);
    rc = rw_measured_write(m, out);
    rw_measured_free(m);
    if (rc) return rw_report_error("gap synth", rc);
    printf("%s: %zu wear outcomes x %zu visits (0-%g km); effects:", out, nch, nv, last);
    print_drawn(on, n_on);
    printf("; noise %.3g\n", noise);
    return 0;
}

static int cmd_synth(int argc, char **argv)
{
    const char *case_path = NULL, *out = NULL, *channels = NULL;
    double noise = 0.02, distance_km = NAN, visit_km = NAN;
    int wear_steps = RW_GAP_WEAR_STEPS;
    long seed = 1;
    rw_gap_on on[16];
    size_t n_on = 0;
    const char *effect_args[16];
    size_t n_eff = 0;
    for (int i = 1; i < argc; i++) {
        const char *a = argv[i];
        if (i + 1 >= argc) return rw_usage_error("gap synth", "%s needs a value (or unknown option)", a);
        if (!strcmp(a, "--case")) case_path = argv[++i];
        else if (!strcmp(a, "--out")) out = argv[++i];
        else if (!strcmp(a, "--channels")) channels = argv[++i];
        else if (!strcmp(a, "--effect")) {
            if (n_eff == 16) return rw_usage_error("gap synth", "at most 16 --effect");
            effect_args[n_eff++] = argv[++i];
        } else if (!strcmp(a, "--noise")) {
            if (rw_parse_double(argv[++i], &noise) || noise < 0 || noise > 1)
                return rw_usage_error("gap synth", "--noise: expected a number in [0, 1] (fraction of each channel's spread)");
        } else if (!strcmp(a, "--distance") || !strcmp(a, "--visit-km")) {
            double v;
            if (rw_parse_double(argv[++i], &v) || !(v > 0) || v > 1e7)
                return rw_usage_error("gap synth", "%s: expected a distance > 0 [km]", a);
            *(a[2] == 'd' ? &distance_km : &visit_km) = v;
        } else if (!strcmp(a, "--wear-steps")) {
            double v;
            if (rw_parse_double(argv[++i], &v) || v < 1 || v > 1000 || v != floor(v))
                return rw_usage_error("gap synth", "--wear-steps: expected an integer 1..1000");
            wear_steps = (int)v;
        } else if (!strcmp(a, "--seed")) {
            double v;
            if (rw_parse_double(argv[++i], &v) || v < 0 || v > 2147483647.0 || v != floor(v))
                return rw_usage_error("gap synth", "--seed: expected a non-negative integer");
            seed = (long)v;
        } else return rw_usage_error("gap synth", "unknown option %s", a);
    }
    if (!case_path || !out) return rw_usage_error("gap synth", "--case and --out are required");
    int wear = 0;
    int rcm = rw_gap_is_mission(case_path, &wear);
    if (rcm) return rw_report_error("gap synth", rcm);
    if (!wear && (!isnan(distance_km) || !isnan(visit_km) || wear_steps != RW_GAP_WEAR_STEPS))
        return rw_usage_error("gap synth", "--distance, --visit-km and --wear-steps are for a mission (wear outcomes); %s is a case",
                              case_path);
    dyn_rng rng;
    dyn_rng_seed(&rng, (uint64_t)seed * 2654435761u + 17u);
    for (size_t i = 0; i < n_eff; i++) {
        int rc = parse_effect(effect_args[i], &rng, &on[n_on]);
        if (rc) return rc;
        n_on++;
    }
    rw_channel ch[RW_MEASURED_MAX_COLS];
    size_t nch = 0;
    if (channels) {
        char buf[8192];
        snprintf(buf, sizeof buf, "%s", channels);
        for (char *tok = strtok(buf, ","); tok; tok = strtok(NULL, ","))
            if (nch == RW_MEASURED_MAX_COLS || rw_channel_parse(tok, &ch[nch]) || rw_channel_is_wear(ch[nch++].type) != wear)
                return rw_usage_error("gap synth", "--channels: unknown %s '%s'", wear ? "wear outcome" : "channel", tok);
    } else nch = wear ? rw_channel_all_wear(ch, RW_MEASURED_MAX_COLS) : rw_channel_all(ch, RW_MEASURED_MAX_COLS);
    if (wear) return synth_wear(case_path, on, n_on, ch, nch, distance_km, visit_km, wear_steps, noise, &rng, out);
    rw_gap_trace t;
    int rc = rw_gap_simulate(case_path, on, n_on, ch, nch, NULL, &t);
    if (rc) return rw_report_error("gap synth", rc);
    char names[RW_MEASURED_MAX_COLS][32];
    const char *cols[RW_MEASURED_MAX_COLS];
    for (size_t j = 0; j < nch; j++) rw_channel_name(&ch[j], names[j], sizeof names[j]), cols[j] = names[j];
    /* rows at the case's output interval, from the filtered 0.1 m samples */
    size_t stride = (size_t)fmax(1.0, floor(t.case_ds_m / RW_GAP_SAMPLE_M + 0.5)), nrow = (t.n + stride - 1) / stride;
    for (size_t i = 0, k = 0; i < t.n; i += stride, k++) {
        t.s[k] = t.s[i];
        memmove(t.v + k * nch, t.v + i * nch, nch * sizeof *t.v);
    }
    t.n = nrow;
    rw_measured *m = NULL;
    if ((rc = rw_measured_create(&m, "s_m", cols, nch, t.n))) {
        rw_gap_trace_free(&t);
        return rw_report_error("gap synth", rc);
    }
    rw_measured_add_meta(m, "case", case_path);
    /* the measuring system's position reference is off by a lag of up to 2 m */
    double lag = 4.0 * dyn_rng_uniform(&rng) - 2.0;
    for (size_t i = 0; i < t.n; i++) m->x[i] = t.s[i] - lag;
    size_t gap_at = (size_t)(dyn_rng_uniform(&rng) * (double)t.n), gap_len = 8; /* one 4 m dropout */
    for (size_t j = 0; j < nch; j++) {
        double s = 0, s2 = 0;
        for (size_t i = 0; i < t.n; i++) s += t.v[i * nch + j], s2 += t.v[i * nch + j] * t.v[i * nch + j];
        double nn = (double)t.n, sd = sqrt(fmax(0.0, (s2 - s * s / nn) / (nn > 1 ? nn - 1 : 1)));
        sd = fmax(sd, rw_channel_scale_floor(ch[j].type));
        for (size_t i = 0; i < t.n; i++) {
            double v = t.v[i * nch + j] + noise * sd * dyn_rng_normal(&rng);
            double u = dyn_rng_uniform(&rng);
            if (u < 0.001) v += (dyn_rng_uniform(&rng) < 0.5 ? -1 : 1) * (6 + 4 * dyn_rng_uniform(&rng)) * sd; /* spike */
            else if (u < 0.006) v = NAN;                                                                    /* missing */
            if (i >= gap_at && i < gap_at + gap_len) v = NAN;
            m->v[i * nch + j] = v;
        }
    }
    size_t rows = t.n;
    rw_gap_trace_free(&t);
    rc = rw_measured_write(m, out);
    rw_measured_free(m);
    if (rc) return rw_report_error("gap synth", rc);
    /* the drawn values go to the terminal only, never into the file */
    printf("%s: %zu channels x %zu rows; effects:", out, nch, rows);
    print_drawn(on, n_on);
    printf("; lag %.3f m, noise %.3g\n", lag, noise);
    return 0;
}

/* ---------------------------------------------------------------- diagnosis outputs */
/* Shares of the residual energy summed by channel type (by_zone 0) or by track zone (1), largest first. */
static size_t where_totals(const rw_gap_result *r, int by_zone, char names[][32], double *share, size_t max)
{
    size_t n = 0;
    for (size_t i = 0; i < r->n_where; i++) {
        const char *key = by_zone ? r->where[i].zone : r->where[i].channel;
        size_t q = 0;
        while (q < n && strcmp(names[q], key)) q++;
        if (q == n) {
            if (n == max) continue;
            snprintf(names[n], 32, "%s", key);
            share[n++] = 0;
        }
        share[q] += r->where[i].share;
    }
    for (size_t a = 1; a < n; a++)
        for (size_t b = a; b > 0 && share[b] > share[b - 1]; b--) {
            char t[32];
            double ts = share[b];
            memcpy(t, names[b], 32), memcpy(names[b], names[b - 1], 32), memcpy(names[b - 1], t, 32);
            share[b] = share[b - 1], share[b - 1] = ts;
        }
    return n;
}

static void json_totals(rw_json *j, const rw_gap_result *r, int by_zone)
{
    char names[32][32];
    double share[32];
    size_t n = where_totals(r, by_zone, names, share, 32);
    rw_json_begin_array(j);
    for (size_t i = 0; i < n; i++) {
        rw_json_begin_object(j);
        rw_json_key(j, by_zone ? "zone" : "channel"), rw_json_str(j, names[i]);
        rw_json_key(j, "share"), rw_json_num(j, share[i]);
        rw_json_end_object(j);
    }
    rw_json_end_array(j);
}

static int write_summary(rw_json *j, const rw_gap_result *r, const char *case_path, const char *mpath)
{
    rw_json_begin_object(j);
    rw_json_key(j, "command"), rw_json_str(j, "gap");
    rw_json_key(j, "version"), rw_json_str(j, RAILWEAR_VERSION);
    rw_json_key(j, "case"), rw_json_str(j, case_path);
    rw_json_key(j, "measured"), rw_json_str(j, mpath);
    rw_json_key(j, "data"), rw_json_str(j, r->wear ? "wear_outcomes" : "channels");
    rw_json_key(j, "alignment");
    rw_json_begin_object(j);
    rw_json_key(j, "lag_m"), rw_json_num(j, r->lag_m);
    rw_json_key(j, "rows"), rw_json_int(j, (long long)r->n_rows);
    rw_json_key(j, "channels"), rw_json_int(j, (long long)r->nch);
    rw_json_key(j, "values_used"), rw_json_int(j, (long long)r->n_values);
    rw_json_key(j, "missing"), rw_json_int(j, (long long)r->n_missing);
    rw_json_key(j, "outliers_removed"), rw_json_int(j, (long long)r->n_outliers);
    rw_json_key(j, "outside_simulation"), rw_json_int(j, (long long)r->n_outside);
    rw_json_end_object(j);
    rw_json_key(j, "where_by_channel");
    json_totals(j, r, 0);
    rw_json_key(j, "where_by_zone");
    json_totals(j, r, 1);
    rw_json_key(j, "where");
    rw_json_begin_array(j);
    for (size_t i = 0; i < r->n_where; i++) {
        const rw_gap_where *w = &r->where[i];
        rw_json_begin_object(j);
        rw_json_key(j, "channel"), rw_json_str(j, w->channel);
        rw_json_key(j, "zone"), rw_json_str(j, w->zone);
        rw_json_key(j, "wheelset"), rw_json_int(j, w->wheelset);
        rw_json_key(j, "share"), rw_json_num(j, w->share);
        rw_json_key(j, "bias_share"), rw_json_num(j, w->bias_share);
        rw_json_key(j, "rms"), rw_json_num(j, w->rms);
        rw_json_key(j, "values"), rw_json_int(j, (long long)w->n);
        rw_json_end_object(j);
    }
    rw_json_end_array(j);
    rw_json_key(j, "ranking");
    rw_json_begin_array(j);
    for (size_t i = 0; i < r->n_cand; i++) {
        const rw_gap_candidate *c = &r->cand[i];
        rw_json_begin_object(j);
        rw_json_key(j, "effect"), rw_json_str(j, c->effect->name);
        rw_json_key(j, "signature"), rw_json_num(j, c->signature);
        rw_json_key(j, "fitted"), rw_json_bool(j, c->fitted);
        if (c->fitted) {
            rw_json_key(j, "params");
            rw_json_begin_object(j);
            for (int p = 0; p < c->effect->np; p++) rw_json_key(j, c->effect->p[p].name), rw_json_num(j, c->v[p]);
            rw_json_end_object(j);
            rw_json_key(j, "params_sd");
            rw_json_begin_object(j);
            for (int p = 0; p < c->effect->np; p++) rw_json_key(j, c->effect->p[p].name), rw_json_num(j, c->sd[p]);
            rw_json_end_object(j);
            rw_json_key(j, "train_rms_before"), rw_json_num(j, c->train_rms_before);
            rw_json_key(j, "train_rms_after"), rw_json_num(j, c->train_rms_after);
            rw_json_key(j, "heldout_rms_before"), rw_json_num(j, c->heldout_rms_before);
            rw_json_key(j, "heldout_rms_after"), rw_json_num(j, c->heldout_rms_after);
            rw_json_key(j, "shrink"), rw_json_num(j, c->shrink);
            rw_json_key(j, "score"), rw_json_num(j, c->score);
        }
        rw_json_key(j, "runs"), rw_json_int(j, c->n_runs);
        if (c->failed) rw_json_key(j, "failed"), rw_json_str(j, c->message);
        rw_json_end_object(j);
    }
    rw_json_end_array(j);
    rw_json_key(j, "significant"), rw_json_bool(j, r->significant);
    rw_json_key(j, "runs"), rw_json_int(j, r->n_runs);
    rw_json_key(j, "wall_s"), rw_json_num(j, r->wall_s);
    rw_json_end_object(j);
    return rw_json_error(j);
}

static int write_traces(const rw_gap_result *r, const char *path)
{
    size_t nc = 2 + 3 * r->nch;
    const char **cols = calloc(nc, sizeof *cols);
    char (*names)[48] = calloc(nc, sizeof *names);
    rw_csvgz *w = NULL;
    int rc = cols && names ? 0 : DYN_ENOMEM;
    if (!rc) {
        cols[0] = r->wear ? "distance_km" : "s_m", cols[1] = "heldout";
        for (size_t j = 0; j < r->nch; j++) {
            char n[32];
            rw_channel_name(&r->ch[j], n, sizeof n);
            snprintf(names[2 + 3 * j], 48, "%s_measured", n);
            snprintf(names[3 + 3 * j], 48, "%s_baseline", n);
            snprintf(names[4 + 3 * j], 48, "%s_corrected", n);
            for (int q = 0; q < 3; q++) cols[2 + 3 * j + q] = names[2 + 3 * j + q];
        }
        rc = rw_csvgz_open(&w, path, cols, nc);
    }
    /* a missing value is written as an empty field (CSV convention of the measured format) */
    for (size_t i = 0; i < r->n_rows && !rc; i++) {
        rc = rw_csvgz_num(w, r->x[i]);
        if (!rc) rc = rw_csvgz_int(w, r->heldout[i]);
        for (size_t j = 0; j < r->nch && !rc; j++) {
            const double v[3] = {r->meas[i * r->nch + j], r->base[i * r->nch + j], r->corr[i * r->nch + j]};
            for (int q = 0; q < 3 && !rc; q++) rc = isnan(v[q]) ? rw_csvgz_str(w, "") : rw_csvgz_num(w, v[q]);
        }
        if (!rc) rc = rw_csvgz_end_row(w);
    }
    int rc2 = rw_csvgz_close(w, rc == 0);
    free(cols);
    free(names);
    return rc ? rc : rc2;
}

/* Measured, baseline and corrected traces of the channels with the largest residual share (one per
 * channel type, up to four panels). */
static int write_plot(const rw_gap_result *r, const char *base)
{
    int pick[4], np = 0;
    for (size_t g = 0; g < r->n_where && np < 4; g++) {
        double best = -1;
        int bj = -1;
        for (size_t j = 0; j < r->nch; j++) {
            if (strcmp(rw_channel_type_name(r->ch[j].type), r->where[g].channel) || r->ch[j].ws != r->where[g].wheelset) continue;
            int dup = 0;
            for (int q = 0; q < np; q++) dup |= r->ch[pick[q]].type == r->ch[j].type;
            if (dup) continue;
            double e = 0;
            for (size_t i = 0; i < r->n_rows; i++) {
                double d = r->meas[i * r->nch + j] - r->base[i * r->nch + j];
                if (!isnan(d)) e += d * d / (r->scale[j] * r->scale[j]);
            }
            if (e > best) best = e, bj = (int)j;
        }
        if (bj >= 0) pick[np++] = bj;
    }
    if (!np) return 0;
    rw_figure *f = NULL;
    char title[160];
    snprintf(title, sizeof title, "gap diagnosis: measured, baseline, corrected with %s%s",
             r->cand[0].fitted ? r->cand[0].effect->name : "(none)", r->significant ? "" : " (not significant)");
    int rc = rw_figure_create(&f, 900, 230.0 * np + 60, np, 1, title);
    double *y = malloc(r->n_rows * sizeof *y);
    if (!y) rc = DYN_ENOMEM;
    for (int q = 0; q < np && !rc; q++) {
        rw_axes *a = rw_figure_axes(f, q, 0);
        int j = pick[q];
        char name[32], yl[64];
        rw_channel_name(&r->ch[j], name, sizeof name);
        snprintf(yl, sizeof yl, "%s", name);
        rw_axes_labels(a, name, q != np - 1 ? NULL : r->wear ? "distance run [km]" : "track position of the carbody [m]", yl);
        const char *lab[3] = {"measured", "baseline", "corrected"};
        const double *src[3] = {r->meas, r->base, r->corr};
        for (int k = 0; k < 3 && !rc; k++) {
            for (size_t i = 0; i < r->n_rows; i++) y[i] = src[k][i * r->nch + j];
            rw_style st = RW_STYLE_INIT;
            st.color = k == 0 ? RW_COLOR_GREY : k - 1;
            st.width_px = k == 0 ? 1.0 : 1.8;
            if (k == 1) st.dash = RW_LINE_DASHED;
            rc = rw_axes_line(a, r->x, y, r->n_rows, lab[k], &st);
        }
        rw_axes_legend(a, RW_LEGEND_UPPER_RIGHT);
    }
    free(y);
    if (!rc) rc = rw_figure_save(f, base);
    rw_figure_free(f);
    rw_plot_release_caches(); /* fontconfig's caches, so that the run ends with nothing allocated */
    return rc;
}

static const char *const outputs[] = {"summary.json", "traces.csv.gz", "gap.svg", "gap.png", "gap.csv", NULL};

static int cmd_diagnose(int argc, char **argv)
{
    const char *mpath = NULL, *case_path = NULL, *out = NULL;
    int json = 0;
    rw_gap_opts opts = RW_GAP_OPTS_INIT;
    for (int i = 1; i < argc; i++) {
        const char *a = argv[i];
        if (!strcmp(a, "--json")) {
            json = 1;
            continue;
        }
        if (i + 1 >= argc) return rw_usage_error("gap", "%s needs a value (or unknown option)", a);
        if (!strcmp(a, "--measured")) mpath = argv[++i];
        else if (!strcmp(a, "--case")) case_path = argv[++i];
        else if (!strcmp(a, "--out")) out = argv[++i];
        else if (!strcmp(a, "--effects")) {
            opts.effects = argv[++i];
            char buf[1024];
            snprintf(buf, sizeof buf, "%s", opts.effects);
            for (char *tok = strtok(buf, ","); tok; tok = strtok(NULL, ","))
                if (!rw_gap_effect_find(tok))
                    return rw_usage_error("gap", "--effects: unknown effect '%s' (railwear gap --list-effects)", tok);
        } else if (!strcmp(a, "--threads")) {
            double v;
            if (rw_parse_double(argv[++i], &v) || v < 1 || v > 256 || v != floor(v))
                return rw_usage_error("gap", "--threads: expected an integer 1..256");
            opts.threads = (int)v;
        } else if (!strcmp(a, "--wear-steps")) {
            double v;
            if (rw_parse_double(argv[++i], &v) || v < 1 || v > 1000 || v != floor(v))
                return rw_usage_error("gap", "--wear-steps: expected an integer 1..1000");
            opts.wear_steps = (int)v;
        } else return rw_usage_error("gap", "unknown option %s", a);
    }
    if (!mpath || !case_path || !out) return rw_usage_error("gap", "--measured, --case and --out are required");
    rw_measured *m = NULL;
    int rc = rw_measured_read(&m, mpath);
    if (rc) return rw_report_error("gap", rc);
    rw_gap_result *r = NULL;
    rc = rw_gap_diagnose(case_path, m, mpath, &opts, &r);
    rw_measured_free(m);
    if (rc) return rw_report_error("gap", rc);
    rw_outdir *od = NULL;
    rw_json *j = NULL;
    if (!(rc = rw_outdir_begin(&od, out, outputs))) {
        rc = rw_json_create(&j);
        if (!rc) rc = write_summary(j, r, case_path, mpath);
        size_t len = 0;
        const char *text = j ? rw_json_text(j, &len) : "";
        if (!rc) rc = rw_atomic_write(rw_outdir_path(od, "summary.json"), text, len);
        if (!rc) rc = write_traces(r, rw_outdir_path(od, "traces.csv.gz"));
        if (!rc) {
            char base[4096];
            snprintf(base, sizeof base, "%s", rw_outdir_path(od, "gap"));
            rc = write_plot(r, base);
        }
        int rc2 = rw_outdir_end(od, rc == 0);
        if (!rc) rc = rc2;
        if (!rc && json) fwrite(text, 1, len, stdout);
    }
    if (!rc && !json) {
        if (r->wear)
            printf("gap of %s (wear outcomes): %zu values (%zu missing, %zu outliers removed), %d campaigns in %.0f s\n",
                   case_path, r->n_values, r->n_missing, r->n_outliers, r->n_runs, r->wall_s);
        else
            printf("gap of %s: lag %.2f m, %zu values (%zu missing, %zu spikes removed), %d runs in %.0f s\n", case_path,
                   r->lag_m, r->n_values, r->n_missing, r->n_outliers, r->n_runs, r->wall_s);
        char names[32][32];
        double share[32];
        size_t nz = where_totals(r, 1, names, share, 32);
        printf("  where (zones):   ");
        for (size_t i = 0; i < nz && i < 4; i++) printf("%s%s %.0f %%", i ? ", " : "", names[i], 100 * share[i]);
        nz = where_totals(r, 0, names, share, 32);
        printf("\n  where (channels):");
        for (size_t i = 0; i < nz && i < 5; i++) printf("%s %s %.0f %%", i ? "," : "", names[i], 100 * share[i]);
        printf("\n");
        for (size_t i = 0; i < r->n_where && i < 5; i++)
            printf("  where: %-15s %-15s ws%d  %5.1f %% of the residual (bias %3.0f %%)\n", r->where[i].channel,
                   r->where[i].zone, r->where[i].wheelset + r->wear, 100 * r->where[i].share, 100 * r->where[i].bias_share);
        for (size_t i = 0; i < r->n_cand; i++) {
            const rw_gap_candidate *c = &r->cand[i];
            if (!c->fitted) continue;
            printf("  %zu. %-17s held-out RMS %.3f -> %.3f, shrink %5.1f %%  (", i + 1, c->effect->name,
                   c->heldout_rms_before, c->heldout_rms_after, 100 * c->shrink);
            for (int p = 0; p < c->effect->np; p++) {
                printf("%s%s %.4g", p ? ", " : "", c->effect->p[p].name, c->v[p]);
                if (c->sd[p] > 0) printf(" +- %.2g", c->sd[p]);
                else printf(" (1-sigma not available)");
            }
            printf(")%s%s\n", c->message[0] ? "; " : "", c->message[0] ? c->message : "");
        }
        printf("%s\n", r->significant ? "significant: the leading effect explains the gap"
                                      : "no significant effect: none of the candidates explains the gap");
    }
    rw_json_free(j);
    rw_gap_result_free(r);
    if (rc) return rw_report_error("gap", rc);
    return 0;
}

int rw_cmd_gap(int argc, char **argv)
{
    if (rw_wants_help(argc, argv)) {
        fputs(help, stdout);
        return 0;
    }
    if (argc >= 2 && !strcmp(argv[1], "synth")) return cmd_synth(argc - 1, argv + 1);
    for (int i = 1; i < argc; i++)
        if (!strcmp(argv[i], "--list-effects")) {
            int json = 0;
            for (int k = 1; k < argc; k++) json |= !strcmp(argv[k], "--json");
            list_effects(json);
            return 0;
        }
    return cmd_diagnose(argc, argv);
}
