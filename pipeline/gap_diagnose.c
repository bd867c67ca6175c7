/* railwear pipeline — sim-to-real gap diagnosis (gap_diagnose.h; method and its limits in docs/gap.md). */
#include "gap_diagnose.h"
#include "gap_wear_model.h"

#include "inputs.h"

#include "dyn/error.h"

#include <math.h>
#include <omp.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/time.h>

static double now_s(void)
{
    struct timeval tv;
    gettimeofday(&tv, NULL);
    return (double)tv.tv_sec + 1e-6 * (double)tv.tv_usec;
}

/* What every run is compared with. */
typedef struct {
    const char *case_path;
    const rw_gap_result *r;
    const unsigned char *use; /* per value: 0 unused, 1 training, 2 held-out */
    const double *base;       /* baseline model values (fallback where a run has none) */
    dyn_table_cache *cache;   /* contact tables shared by all runs */
    double distance_km;       /* wear outcomes: the campaigns run this far */
    double fixed_step_km;     /* in wear steps of this length */
    int grid1, grid2, golden; /* fit effort: grid points for one / per two parameters, golden-section steps */
} fit_ctx;

/* One run of the model with effects: a dynamics run of the case (channels along the track) or a wear
 * campaign of the mission (wear outcomes). */
static int model_run(const char *path, int wear, double distance_km, double fixed_step_km, const rw_gap_on *on,
                     size_t n_on, const rw_channel *ch, size_t nch, dyn_table_cache *cache, rw_gap_trace *t)
{
    if (wear) return rw_gap_wear_simulate(path, on, n_on, ch, nch, distance_km, fixed_step_km, t);
    return rw_gap_simulate(path, on, n_on, ch, nch, cache, t);
}

static int cmp_double(const void *a, const void *b)
{
    double x = *(const double *)a, y = *(const double *)b;
    return (x > y) - (x < y);
}

static double median(double *v, size_t n)
{
    qsort(v, n, sizeof *v, cmp_double);
    return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

/* Hampel filter: a value further than 6 scaled MADs (and 3 channel-scale floors) from the median of
 * its 15 neighbours is a spike and becomes missing. Returns the number removed. */
static size_t remove_spikes(double *v, size_t n, size_t stride, double floor)
{
    enum { HALF = 7 };
    size_t removed = 0;
    double win[2 * HALF + 1], dev[2 * HALF + 1];
    unsigned char *spike = calloc(n ? n : 1, 1);
    if (!spike) return 0;
    for (size_t i = 0; i < n; i++) {
        double x = v[i * stride];
        if (isnan(x)) continue;
        size_t k = 0;
        size_t a = i > HALF ? i - HALF : 0, b = i + HALF < n ? i + HALF : n - 1;
        for (size_t j = a; j <= b; j++)
            if (!isnan(v[j * stride])) win[k++] = v[j * stride];
        if (k < 5) continue;
        double med = median(win, k);
        for (size_t j = 0; j < k; j++) dev[j] = fabs(win[j] - med);
        double mad = 1.4826 * median(dev, k);
        if (fabs(x - med) > 6.0 * mad && fabs(x - med) > 3.0 * floor) spike[i] = 1;
    }
    for (size_t i = 0; i < n; i++)
        if (spike[i]) v[i * stride] = NAN, removed++;
    free(spike);
    return removed;
}

static void model_matrix(const rw_gap_trace *t, const double *x, size_t n, size_t nch, const double *fallback,
                         double *out)
{
    for (size_t j = 0; j < nch; j++) {
        size_t hint = 0;
        for (size_t i = 0; i < n; i++) {
            double v = rw_gap_trace_at(t, j, x[i], &hint);
            out[i * nch + j] = isnan(v) && fallback ? fallback[i * nch + j] : v;
        }
    }
}

/* Normalised residual sums of squares over training and held-out values. */
static void residual_sse(const fit_ctx *f, const double *model, double *sse_train, double *sse_held, size_t *n_train,
                         size_t *n_held)
{
    const rw_gap_result *r = f->r;
    double st = 0, sh = 0;
    size_t nt = 0, nh = 0;
    for (size_t i = 0; i < r->n_rows; i++)
        for (size_t j = 0; j < r->nch; j++) {
            size_t k = i * r->nch + j;
            if (!f->use[k]) continue;
            double e = (r->meas[k] - model[k]) / r->scale[j];
            if (f->use[k] == 1) st += e * e, nt++;
            else sh += e * e, nh++;
        }
    *sse_train = st, *sse_held = sh;
    if (n_train) *n_train = nt;
    if (n_held) *n_held = nh;
}

/* One run of the case with effect e at unit parameters u, as model values at the rows. */
static int run_unit(const fit_ctx *f, const rw_gap_effect *e, const double *u, double *model)
{
    rw_gap_on on = {e, {0}};
    for (int p = 0; p < e->np; p++) on.v[p] = rw_gap_param_from_unit(&e->p[p], u[p]);
    rw_gap_trace t;
    double t0 = now_s();
    int rc = model_run(f->case_path, f->r->wear, f->distance_km, f->fixed_step_km, &on, 1, f->r->ch, f->r->nch, f->cache, &t);
    if (getenv("RW_GAP_DEBUG"))
        fprintf(stderr, "gap run %s %g%s: %.2f s%s\n", e->name, on.v[0], e->np > 1 ? " .." : "", now_s() - t0,
                rc ? " (failed)" : "");
    if (rc) return rc;
    model_matrix(&t, f->r->x, f->r->n_rows, f->r->nch, f->base, model);
    rw_gap_trace_free(&t);
    return 0;
}

/* Training residual vector (normalised) of a model, packed over the training values. */
static size_t train_vector(const fit_ctx *f, const double *model, double *vec)
{
    const rw_gap_result *r = f->r;
    size_t n = 0;
    for (size_t i = 0; i < r->n_rows; i++)
        for (size_t j = 0; j < r->nch; j++) {
            size_t k = i * r->nch + j;
            if (f->use[k] == 1) vec[n++] = (r->meas[k] - model[k]) / r->scale[j];
        }
    return n;
}

/* Training cost of effect e at unit parameters u (INFINITY if the run fails; *rc set only for
 * running out of memory); the packed training residual goes to vec, the model values to model. */
static double eval_cost(const fit_ctx *f, const rw_gap_effect *e, const double *u, double *model, double *vec,
                        size_t ntr, rw_gap_candidate *c, int *rc)
{
    int r = run_unit(f, e, u, model);
    c->n_runs++;
    if (getenv("RW_GAP_DEBUG")) fprintf(stderr, "gap fit %s: u %.4f%s\n", e->name, u[0], r ? " failed" : "");
    if (r == DYN_ENOMEM) *rc = r;
    if (r) {
        snprintf(c->message, sizeof c->message, "%s", dyn_error_message());
        return INFINITY;
    }
    train_vector(f, model, vec);
    double cs = 0;
    for (size_t k = 0; k < ntr; k++) cs += vec[k] * vec[k];
    if (getenv("RW_GAP_DEBUG")) fprintf(stderr, "gap fit %s: u %.4f cost %.6g\n", e->name, u[0], cs);
    return cs;
}

/* Fit of one candidate in the unit parameter box: a grid scan, then golden-section search (one
 * parameter) or bounded Levenberg-Marquardt with a forward-difference Jacobian refreshed by Broyden
 * updates (two). On return best_model holds the model values at the solution. */
static int fit_candidate(const fit_ctx *f, rw_gap_candidate *c, int max_iter, double *best_model)
{
    const rw_gap_effect *e = c->effect;
    const rw_gap_result *r = f->r;
    int np = e->np, rc = 0;
    size_t nv = r->n_rows * r->nch;
    double *model = malloc(nv * sizeof *model), *fv = NULL, *fp[RW_GAP_MAX_PARAMS] = {NULL};
    size_t ntr = 0;
    for (size_t k = 0; k < nv; k++) ntr += f->use[k] == 1;
    fv = malloc((ntr ? ntr : 1) * sizeof *fv);
    for (int p = 0; p < np; p++) fp[p] = malloc((ntr ? ntr : 1) * sizeof *fp[p]);
    if (!model || !fv || (np > 0 && !fp[0]) || (np > 1 && !fp[1])) {
        rc = DYN_ENOMEM;
        goto done;
    }
    double u[RW_GAP_MAX_PARAMS], J[RW_GAP_MAX_PARAMS][RW_GAP_MAX_PARAMS] = {{0}};
    /* Global stage: a grid over the unit box (10 points for one parameter, 4 x 4 for two) and the
     * probe. The runs' response to a parameter is not smooth everywhere: a wheelset that switches
     * between flange and tread contact makes the residual jump, so a local method alone can stall
     * far from the answer. A run that fails (solver) counts as infinitely bad. */
    double cost = INFINITY;
    int ng = np == 1 ? f->grid1 : f->grid2, npts = (np == 1 ? ng : ng * ng) + 1;
    for (int st = 0; st < npts; st++) {
        double us[RW_GAP_MAX_PARAMS];
        if (st == npts - 1)
            for (int p = 0; p < np; p++) us[p] = rw_gap_param_to_unit(&e->p[p], e->p[p].probe);
        else {
            us[0] = (st % ng + 0.5) / ng;
            if (np == 2) us[1] = (st / ng + 0.5) / ng;
        }
        double cs = eval_cost(f, e, us, model, fp[0], ntr, c, &rc);
        if (rc) goto done;
        if (cs < cost) {
            cost = cs;
            memcpy(u, us, sizeof us);
            memcpy(fv, fp[0], ntr * sizeof *fv);
            memcpy(best_model, model, nv * sizeof *model);
        }
    }
    if (!isfinite(cost)) {
        rc = DYN_ENUMERIC;
        goto done;
    }
    c->message[0] = '\0';
    /* one parameter: golden-section search in the grid cells either side of the best point */
    if (np == 1) {
        double lo = fmax(0.0, u[0] - 1.0 / ng), hi = fmin(1.0, u[0] + 1.0 / ng), g = 0.5 * (sqrt(5.0) - 1.0);
        double x1 = hi - g * (hi - lo), x2 = lo + g * (hi - lo);
        double c1 = eval_cost(f, e, &x1, model, fp[0], ntr, c, &rc);
        if (!rc && c1 < cost) cost = c1, u[0] = x1, memcpy(fv, fp[0], ntr * sizeof *fv), memcpy(best_model, model, nv * sizeof *model);
        double c2 = rc ? INFINITY : eval_cost(f, e, &x2, model, fp[0], ntr, c, &rc);
        if (!rc && c2 < cost) cost = c2, u[0] = x2, memcpy(fv, fp[0], ntr * sizeof *fv), memcpy(best_model, model, nv * sizeof *model);
        for (int it = 0; it < f->golden && !rc; it++) {
            if (c1 <= c2) {
                hi = x2, x2 = x1, c2 = c1, x1 = hi - g * (hi - lo);
                c1 = eval_cost(f, e, &x1, model, fp[0], ntr, c, &rc);
                if (!rc && c1 < cost) cost = c1, u[0] = x1, memcpy(fv, fp[0], ntr * sizeof *fv), memcpy(best_model, model, nv * sizeof *model);
            } else {
                lo = x1, x1 = x2, c1 = c2, x2 = lo + g * (hi - lo);
                c2 = eval_cost(f, e, &x2, model, fp[0], ntr, c, &rc);
                if (!rc && c2 < cost) cost = c2, u[0] = x2, memcpy(fv, fp[0], ntr * sizeof *fv), memcpy(best_model, model, nv * sizeof *model);
            }
        }
        if (rc) goto done;
        max_iter = 0; /* no local iterations; a central difference gives the formal uncertainty */
        double h = 0.01, um = fmax(0.0, u[0] - h), up = fmin(1.0, u[0] + h);
        double *fm = malloc((ntr ? ntr : 1) * sizeof *fm);
        if (!fm) {
            rc = DYN_ENOMEM;
            goto done;
        }
        double cm = eval_cost(f, e, &um, model, fm, ntr, c, &rc);
        double cp = rc ? INFINITY : eval_cost(f, e, &up, model, fp[0], ntr, c, &rc);
        if (!rc && isfinite(cm) && isfinite(cp) && up > um)
            for (size_t k = 0; k < ntr; k++) {
                double d = (fm[k] - fp[0][k]) / (up - um); /* d model / du */
                J[0][0] += d * d;
            }
        free(fm);
        if (rc) goto done;
    }
    double lambda = 1e-2;
    double *tv = malloc((ntr ? ntr : 1) * sizeof *tv);
    if (!tv) {
        rc = DYN_ENOMEM;
        goto done;
    }
    for (int it = 0, need_fd = 1; it < max_iter; it++) {
        int fresh = need_fd; /* Jacobian from finite differences at u this iteration (else Broyden) */
        if (need_fd) {
            for (int p = 0; p < np; p++) {
                double h = u[p] + 0.04 <= 1.0 ? 0.04 : -0.04, up[RW_GAP_MAX_PARAMS];
                memcpy(up, u, sizeof up);
                up[p] += h;
                rc = run_unit(f, e, up, model);
                c->n_runs++;
                if (rc && rc != DYN_ENOMEM && u[p] - h >= 0.0 && u[p] - h <= 1.0) { /* failed: the other side */
                    h = -h, up[p] = u[p] + h;
                    rc = run_unit(f, e, up, model);
                    c->n_runs++;
                }
                if (rc) break;
                train_vector(f, model, fp[p]);
                for (size_t k = 0; k < ntr; k++) fp[p][k] = -(fp[p][k] - fv[k]) / h; /* d model / du, normalised */
            }
            if (rc && rc != DYN_ENOMEM) {
                /* the model fails on both sides of the point: keep the best point found so far (the
                 * grid's or an accepted step's) instead of losing the fit; its 1-sigma stays at the
                 * last Jacobian (zero if none: reported as unavailable) */
                snprintf(c->message, sizeof c->message, "local refinement stopped: %s", dyn_error_message());
                rc = 0;
                break;
            }
            if (rc) break;
            need_fd = 0;
        }
        double A[RW_GAP_MAX_PARAMS][RW_GAP_MAX_PARAMS] = {{0}}, g[RW_GAP_MAX_PARAMS] = {0};
        for (int p = 0; p < np; p++) {
            for (int q = 0; q < np; q++)
                for (size_t k = 0; k < ntr; k++) A[p][q] += fp[p][k] * fp[q][k];
            for (size_t k = 0; k < ntr; k++) g[p] += fp[p][k] * fv[k];
        }
        memcpy(J, A, sizeof A);
        int accepted = 0, converged = 0;
        double step = 0;
        for (int tries = 0; tries < 3 && !accepted; tries++) {
            double M[2][2] = {{0}}, d[2] = {0};
            for (int p = 0; p < np; p++) {
                for (int q = 0; q < np; q++) M[p][q] = A[p][q];
                M[p][p] += lambda * A[p][p] + 1e-12;
            }
            if (np == 1) d[0] = g[0] / M[0][0];
            else {
                double det = M[0][0] * M[1][1] - M[0][1] * M[1][0];
                if (fabs(det) < 1e-300) break;
                d[0] = (M[1][1] * g[0] - M[0][1] * g[1]) / det;
                d[1] = (M[0][0] * g[1] - M[1][0] * g[0]) / det;
            }
            double un[RW_GAP_MAX_PARAMS], du[RW_GAP_MAX_PARAMS], du2 = 0;
            step = 0;
            for (int p = 0; p < np; p++) {
                un[p] = fmin(1.0, fmax(0.0, u[p] + d[p]));
                du[p] = un[p] - u[p], du2 += du[p] * du[p];
                step = fmax(step, fabs(du[p]));
            }
            if (step < 1e-4) {
                converged = 1;
                break;
            }
            int rct = run_unit(f, e, un, model);
            c->n_runs++;
            if (rct == DYN_ENOMEM) {
                rc = rct;
                break;
            }
            if (rct) { /* the model fails there: a rejected step */
                lambda *= 5;
                continue;
            }
            train_vector(f, model, tv);
            double cn = 0;
            for (size_t k = 0; k < ntr; k++) cn += tv[k] * tv[k];
            if (getenv("RW_GAP_DEBUG"))
                fprintf(stderr, "gap fit %s: it %d try %d u %.4f -> %.4f, cost %.6g -> %.6g (lambda %.3g)\n", e->name, it,
                        tries, u[0], un[0], cost, cn, lambda);
            /* Broyden update of d model / du along the step (dm = fv - tv) */
            for (size_t k = 0; k < ntr; k++) {
                double pred = 0;
                for (int p = 0; p < np; p++) pred += fp[p][k] * du[p];
                double corr = (fv[k] - tv[k] - pred) / du2;
                for (int p = 0; p < np; p++) fp[p][k] += corr * du[p];
            }
            if (cn < cost) {
                accepted = 1;
                converged = (cost - cn) < 1e-3 * cost || step < 2e-3;
                memcpy(u, un, sizeof un);
                memcpy(fv, tv, ntr * sizeof *fv);
                memcpy(best_model, model, nv * sizeof *model);
                cost = cn;
                lambda /= 3;
            } else {
                lambda *= 5;
            }
        }
        if (rc || converged) break;
        if (!accepted) {
            if (fresh) break; /* no descent even with a fresh Jacobian */
            need_fd = 1;
        }
    }
    free(tv);
    if (rc) goto done;
    /* formal uncertainty from the last Jacobian: cov_u = s^2 (J'J)^-1 */
    double s2 = ntr > (size_t)np ? cost / (double)(ntr - (size_t)np) : 0;
    double inv[2] = {0, 0};
    if (np == 1 && J[0][0] > 0) inv[0] = 1 / J[0][0];
    else if (np == 2) {
        double det = J[0][0] * J[1][1] - J[0][1] * J[1][0];
        if (det > 0) inv[0] = J[1][1] / det, inv[1] = J[0][0] / det;
    }
    for (int p = 0; p < np; p++) {
        c->v[p] = rw_gap_param_from_unit(&e->p[p], u[p]);
        double du = sqrt(fmax(0.0, s2 * inv[p]));
        double dvdu = (rw_gap_param_from_unit(&e->p[p], fmin(1.0, u[p] + 1e-3)) -
                       rw_gap_param_from_unit(&e->p[p], fmax(0.0, u[p] - 1e-3))) /
                      (fmin(1.0, u[p] + 1e-3) - fmax(0.0, u[p] - 1e-3));
        c->sd[p] = du * fabs(dvdu);
    }
    c->fitted = 1;
done:
    free(model);
    free(fv);
    for (int p = 0; p < np; p++) free(fp[p]);
    return rc;
}

/* ---------------------------------------------------------------- where */
static const char *zone_label(const dyn_track_point *tp, char *buf, size_t n)
{
    switch (tp->zone) {
    case DYN_ZONE_TANGENT: return "tangent";
    case DYN_ZONE_TRANSITION_IN: return "transition_in";
    case DYN_ZONE_TRANSITION_OUT: return "transition_out";
    default: break;
    }
    double R = tp->curvature != 0 ? fabs(1.0 / tp->curvature) : INFINITY;
    snprintf(buf, n, "curve %s", R < 300 ? "R<300" : R < 600 ? "R300-600" : R < 1500 ? "R600-1500" : "R>1500");
    return buf;
}

/* Groups: channel type x zone x wheelset; the zone is the track zone at the wheelset's position, or
 * for wear outcomes the profile zone the parameter reflects. */
static int where_decompose(rw_gap_result *r, const char *case_path, const double *ws_off)
{
    rw_case *c = NULL;
    dyn_track_model *tm = NULL;
    int rc = r->wear ? 0 : rw_case_load(&c, case_path);
    if (!rc && !r->wear) rc = dyn_track_model_create(&tm, &c->track);
    if (rc) {
        rw_case_free(c);
        return rc;
    }
    size_t cap = 64, ng = 0;
    rw_gap_where *g = calloc(cap, sizeof *g);
    /* sum and count per group and wheel side (index 0 left or wheelset channel, 1 right): the bias is
     * taken per channel, so that opposite biases of the two wheels (a load shift) do not cancel */
    double (*sum)[2] = calloc(cap, sizeof *sum), *sum2 = calloc(cap, sizeof *sum2), *sumu = calloc(cap, sizeof *sumu);
    size_t (*cnt)[2] = calloc(cap, sizeof *cnt);
    double total = 0;
    if (!g || !sum || !sum2 || !sumu || !cnt) rc = DYN_ENOMEM;
    for (size_t i = 0; i < r->n_rows && !rc; i++)
        for (size_t j = 0; j < r->nch && !rc; j++) {
            size_t k = i * r->nch + j;
            double m = r->meas[k], b = r->base[k];
            if (isnan(m) || isnan(b)) continue;
            const rw_channel *ch = &r->ch[j];
            dyn_track_point tp;
            char zb[32];
            const char *zone = rw_channel_profile_zone(ch->type), *type = rw_channel_type_name(ch->type);
            if (!r->wear) {
                if (dyn_track_model_at(tm, r->x[i] + ws_off[ch->ws], &tp)) continue;
                zone = zone_label(&tp, zb, sizeof zb);
            }
            size_t q = 0;
            while (q < ng && !(g[q].wheelset == ch->ws && !strcmp(g[q].zone, zone) && !strcmp(g[q].channel, type))) q++;
            if (q == ng) {
                if (ng == cap) {
                    cap *= 2;
                    void *a = realloc(g, cap * sizeof *g), *b1 = realloc(sum, cap * sizeof *sum);
                    if (a) g = a;
                    if (b1) sum = b1;
                    void *b2 = realloc(sum2, cap * sizeof *sum2), *b3 = realloc(sumu, cap * sizeof *sumu);
                    if (b2) sum2 = b2;
                    if (b3) sumu = b3;
                    void *b4 = realloc(cnt, cap * sizeof *cnt);
                    if (b4) cnt = b4;
                    if (!a || !b1 || !b2 || !b3 || !b4) {
                        rc = DYN_ENOMEM;
                        break;
                    }
                }
                memset(&g[ng], 0, sizeof g[ng]);
                snprintf(g[ng].channel, sizeof g[ng].channel, "%s", type);
                snprintf(g[ng].zone, sizeof g[ng].zone, "%s", zone);
                g[ng].wheelset = ch->ws;
                sum[ng][0] = sum[ng][1] = sum2[ng] = sumu[ng] = 0;
                cnt[ng][0] = cnt[ng][1] = 0;
                ng++;
            }
            double e = (m - b) / r->scale[j];
            int sd = ch->side > 0;
            sum[q][sd] += e, cnt[q][sd]++, sum2[q] += e * e, sumu[q] += (m - b) * (m - b);
            g[q].n++;
            total += e * e;
        }
    for (size_t q = 0; q < ng && !rc; q++) {
        g[q].share = total > 0 ? sum2[q] / total : 0;
        double bias = 0;
        for (int sd = 0; sd < 2; sd++)
            if (cnt[q][sd]) bias += sum[q][sd] * sum[q][sd] / (double)cnt[q][sd];
        g[q].bias_share = sum2[q] > 0 ? bias / sum2[q] : 0;
        g[q].rms = sqrt(sumu[q] / (double)g[q].n);
    }
    /* largest share first (insertion sort: tens of groups) */
    for (size_t a = 1; a < ng; a++)
        for (size_t b = a; b > 0 && g[b].share > g[b - 1].share; b--) {
            rw_gap_where t = g[b];
            g[b] = g[b - 1], g[b - 1] = t;
        }
    free(sum), free(sum2), free(sumu), free(cnt);
    dyn_track_model_free(tm);
    rw_case_free(c);
    if (rc) {
        free(g);
        return rc;
    }
    r->where = g, r->n_where = ng;
    return 0;
}

/* ---------------------------------------------------------------- the diagnosis */
void rw_gap_result_free(rw_gap_result *r)
{
    if (!r) return;
    free(r->ch), free(r->scale), free(r->where), free(r->x);
    free(r->meas), free(r->base), free(r->corr), free(r->heldout);
    free(r);
}

/* Lag (model position = measured + lag) minimising the scaled squared difference to the baseline. */
static double estimate_lag(const rw_gap_result *r, const double *s_meas, const rw_gap_trace *bt, double max_lag)
{
    double best = 0, best_cost = INFINITY, step = 0.1;
    int nstep = (int)floor(max_lag / step + 0.5);
    double costs[2 * 1000 + 1];
    if (nstep > 1000) nstep = 1000;
    for (int l = -nstep; l <= nstep; l++) {
        double lag = l * step, cost = 0;
        size_t n = 0;
        for (size_t j = 0; j < r->nch; j++) {
            size_t hint = 0;
            for (size_t i = 0; i < r->n_rows; i++) {
                double m = r->meas[i * r->nch + j];
                if (isnan(m)) continue;
                double b = rw_gap_trace_at(bt, j, s_meas[i] + lag, &hint);
                if (isnan(b)) continue;
                double e = (m - b) / r->scale[j];
                cost += e * e, n++;
            }
        }
        cost = n ? cost / (double)n : INFINITY;
        costs[l + nstep] = cost;
        if (cost < best_cost) best_cost = cost, best = lag;
    }
    /* parabolic refinement around the grid minimum */
    int i = (int)floor(best / step + 0.5) + nstep;
    if (i > 0 && i < 2 * nstep) {
        double c0 = costs[i - 1], c1 = costs[i], c2 = costs[i + 1], den = c0 - 2 * c1 + c2;
        if (den > 0) best += 0.5 * step * (c0 - c2) / den;
    }
    return best;
}

int rw_gap_diagnose(const char *case_path, const rw_measured *m, const char *mpath, const rw_gap_opts *opts,
                    rw_gap_result **out)
{
    *out = NULL;
    double t0 = now_s();
    int wear = !strcmp(m->axis, "distance_km"), is_mission = 0;
    if (!wear && strcmp(m->axis, "s_m"))
        return dyn_error_set(DYN_EINPUT, mpath, 0, "axis %s: expected s_m (channels along the track) or distance_km "
                             "(wear outcomes)", m->axis);
    int rcm = rw_gap_is_mission(case_path, &is_mission);
    if (rcm) return rcm;
    if (wear != is_mission)
        return dyn_error_set(DYN_EINPUT, case_path, 0,
                             wear ? "the measured file %s holds wear outcomes (distance_km): --case must be a mission "
                                    "(a campaign's input), not a dynamics case"
                                  : "the measured file %s holds channels along the track (s_m): --case must be a "
                                    "dynamics case, not a mission",
                             mpath);
    rw_gap_result *r = calloc(1, sizeof *r);
    if (!r) return DYN_ENOMEM;
    r->wear = wear;
    r->nch = m->n_cols, r->n_rows = m->n_rows;
    size_t nv = r->n_rows * r->nch;
    r->ch = calloc(r->nch, sizeof *r->ch);
    r->scale = calloc(r->nch, sizeof *r->scale);
    r->x = calloc(r->n_rows, sizeof *r->x);
    r->meas = malloc(nv * sizeof *r->meas);
    r->base = malloc(nv * sizeof *r->base);
    r->corr = malloc(nv * sizeof *r->corr);
    r->heldout = calloc(r->n_rows, sizeof *r->heldout);
    unsigned char *use = calloc(nv ? nv : 1, 1);
    int rc = 0;
    rw_gap_trace bt = {0};
    dyn_table_cache *cache = NULL;
    if (!rc) rc = dyn_table_cache_create(&cache);
    if (rc) goto fail;
    if (!r->ch || !r->scale || !r->x || !r->meas || !r->base || !r->corr || !r->heldout || !use) {
        rc = DYN_ENOMEM;
        goto fail;
    }
    for (size_t j = 0; j < r->nch; j++)
        if (rw_channel_parse(m->col[j], &r->ch[j]) || rw_channel_is_wear(r->ch[j].type) != wear) {
            if (wear) {
                rc = dyn_error_set(DYN_EINPUT, mpath, 0, "column %zu: unknown wear outcome '%s' (expected wsN_left_Sh_mm, "
                                   "wsN_right_Sd_mm, wsN_left_qR_mm, ...; N = 1..4, as in a campaign's history.csv)",
                                   j + 2, m->col[j]);
                goto fail;
            }
            rc = dyn_error_set(DYN_EINPUT, mpath, 0,
                               "column %zu: unknown channel '%s' (expected wsK[L|R]_Y_N, _Q_N, wsK_sumY_N, wsK_y_mm, "
                               "wsK_aoa_mrad, wsK_gauge_dyn_mm, wsKL_rail_roll_mrad, wsKL_rail_dy_mm; K = 0..3)",
                               j + 2, m->col[j]);
            goto fail;
        }
    memcpy(r->meas, m->v, nv * sizeof *r->meas);
    for (size_t k = 0; k < nv; k++) r->n_missing += isnan(r->meas[k]);
    /* spikes out; scale per channel = spread of the measured values (floored) */
    for (size_t j = 0; j < r->nch; j++) {
        double fl = rw_channel_scale_floor(r->ch[j].type);
        r->n_outliers += remove_spikes(r->meas + j, r->n_rows, r->nch, fl);
        double s = 0, s2 = 0;
        size_t n = 0;
        for (size_t i = 0; i < r->n_rows; i++) {
            double v = r->meas[i * r->nch + j];
            if (!isnan(v)) s += v, s2 += v * v, n++;
        }
        double dn = (double)n, var = n > 1 ? (s2 - s * s / dn) / (dn - 1) : 0;
        r->scale[j] = fmax(sqrt(fmax(var, 0)), fl);
    }
    /* baseline and alignment (a wear history's distances are taken as they are) */
    double x0 = m->n_rows ? m->x[0] : 0, x1 = m->n_rows ? m->x[m->n_rows - 1] : 0;
    if (wear && !(x1 > 0)) {
        rc = dyn_error_set(DYN_EINPUT, mpath, 0, "the wear outcomes need distances beyond 0 km");
        goto fail;
    }
    /* wear outcomes: every campaign takes opts->wear_steps equal steps to the last measured distance,
     * so that a fitted parameter does not move the step ends (an adaptive step would, and the outcome
     * at a visit would jump with the parameter) */
    double fixed_step_km = wear ? x1 / opts->wear_steps : 0.0;
    if ((rc = model_run(case_path, wear, x1, fixed_step_km, NULL, 0, r->ch, r->nch, cache, &bt))) goto fail;
    r->n_runs++;
    r->lag_m = wear ? 0.0 : estimate_lag(r, m->x, &bt, opts->max_lag_m);
    for (size_t i = 0; i < r->n_rows; i++) r->x[i] = m->x[i] + r->lag_m;
    model_matrix(&bt, r->x, r->n_rows, r->nch, NULL, r->base);
    x0 = r->x[0];
    for (size_t i = 0; i < r->n_rows; i++) {
        /* held out: alternate track blocks, or the later distances of a wear history */
        if (wear) r->heldout[i] = r->x[i] > x0 + opts->wear_train_fraction * (x1 - x0);
        else r->heldout[i] = ((long)floor((r->x[i] - x0) / opts->block_m)) % 2 == 1;
        for (size_t j = 0; j < r->nch; j++) {
            size_t k = i * r->nch + j;
            if (isnan(r->meas[k])) continue;
            if (isnan(r->base[k])) {
                r->n_outside++;
                continue;
            }
            use[k] = r->heldout[i] ? 2 : 1;
            r->n_values++;
        }
    }
    size_t nt = 0, nh = 0;
    for (size_t k = 0; k < nv; k++) nt += use[k] == 1, nh += use[k] == 2;
    if (r->n_values < (wear ? 6u : 20u) || !nt || !nh) {
        rc = dyn_error_set(DYN_EINPUT, mpath, 0,
                           wear ? "only %zu measured values (%zu training, %zu held out: the later distances) for the "
                                  "campaign of %s: give wear outcomes at several distances"
                                : "only %zu measured values (%zu training, %zu held out) lie on the simulated stretch of "
                                  "%s (check the case and the s_m axis)",
                           r->n_values, nt, nh, case_path);
        goto fail;
    }
    if ((rc = where_decompose(r, case_path, bt.ws_offset_m))) goto fail;

    /* which: signatures of every effect at its probe and on the other side */
    fit_ctx f = {case_path, r, use, r->base, cache, x1, fixed_step_km, wear ? 6 : 10, wear ? 3 : 4, wear ? 4 : 6};
    double sse_t0, sse_h0;
    size_t nt0, nh0;
    residual_sse(&f, r->base, &sse_t0, &sse_h0, &nt0, &nh0);
    r->n_cand = 0;
    for (size_t e = 0; e < rw_gap_n_effects && r->n_cand < 16; e++) {
        const char *list = opts->effects, *name = rw_gap_effects[e].name;
        int on = !list;
        for (const char *p = list; p && *p && !on;) {
            size_t len = strcspn(p, ",");
            on = len == strlen(name) && !strncmp(p, name, len);
            p += len + (p[len] == ',');
        }
        if (on) r->cand[r->n_cand++].effect = &rw_gap_effects[e];
    }
    if (!r->n_cand) {
        rc = dyn_error_set(DYN_EINPUT, NULL, 0, "no known effect in '%s' (railwear gap --list-effects)", opts->effects);
        goto fail;
    }
    int nthreads = opts->threads > 0 ? opts->threads : omp_get_max_threads();
    int err = 0;
    char errmsg[512] = "";
#pragma omp parallel for schedule(dynamic) num_threads(nthreads)
    for (size_t e = 0; e < r->n_cand; e++) {
        rw_gap_candidate *c = &r->cand[e];
        const rw_gap_effect *eff = c->effect;
        memset(c, 0, sizeof *c);
        c->effect = eff;
        double *model = malloc(nv * sizeof *model);
        /* two signatures: at the probe and on the other side of the box (1 - u, or 0.35 further when
         * that is too close), because the response is not linear across the neutral value: raising
         * the friction changes little where the contacts do not saturate, lowering it a lot. For
         * wear outcomes a two-parameter effect also gets the two mixed corners (probe of one, other
         * side of the other): the diagonal runs move both parameters together (tread and flange
         * friction), so a gap of one parameter alone (lubricated flanges) is only in the span of the
         * mixed pair, which is scored as a pair (two-column least squares). */
        int np = c->effect->np, nsig = wear && np == 2 ? 4 : 2;
        double *dcol = malloc(4 * (nv ? nv : 1) * sizeof *dcol); /* scaled model - base per signature */
        int have[4] = {0};
        for (int side = 0; side < nsig; side++) {
            double u[RW_GAP_MAX_PARAMS];
            for (int p = 0; p < np; p++) {
                double up = rw_gap_param_to_unit(&c->effect->p[p], c->effect->p[p].probe), um = 1.0 - up;
                if (fabs(um - up) < 0.3) um = up + (up < 0.5 ? 0.35 : -0.35);
                int other = side == 1 || (side == 2 && p == 1) || (side == 3 && p == 0);
                u[p] = other ? um : up;
            }
            int rce = model && dcol ? run_unit(&f, c->effect, u, model) : DYN_ENOMEM;
            c->n_runs++;
            if (rce) {
                if (side == 0 || c->failed) {
                    c->failed = 1;
                    snprintf(c->message, sizeof c->message, "%s", dyn_error_message());
                }
                if (rce == DYN_ENOMEM) {
#pragma omp critical
                    err = rce;
                }
                continue;
            }
            c->failed = 0, c->message[0] = '\0';
            have[side] = 1;
            /* share of the training residual explained by a multiple of (model - base) */
            double jr = 0, jj = 0;
            for (size_t k = 0; k < nv; k++) {
                size_t j = k % r->nch;
                double d = (model[k] - r->base[k]) / r->scale[j];
                dcol[side * nv + k] = use[k] == 1 && isfinite(d) ? d : 0.0;
                if (use[k] != 1) continue;
                double res = (r->meas[k] - r->base[k]) / r->scale[j];
                jr += d * res, jj += d * d;
            }
            double sig = jj > 0 && sse_t0 > 0 ? jr * jr / (jj * sse_t0) : 0;
            if (sig > c->signature) c->signature = sig;
        }
        if (nsig == 4 && have[2] && have[3] && sse_t0 > 0) {
            /* the mixed pair: share explained by the best combination a d2 + b d3 */
            double a11 = 0, a12 = 0, a22 = 0, g1 = 0, g2 = 0;
            const double *d2 = dcol + 2 * nv, *d3 = dcol + 3 * nv;
            for (size_t k = 0; k < nv; k++) {
                if (use[k] != 1) continue;
                double res = (r->meas[k] - r->base[k]) / r->scale[k % r->nch];
                a11 += d2[k] * d2[k], a12 += d2[k] * d3[k], a22 += d3[k] * d3[k];
                g1 += d2[k] * res, g2 += d3[k] * res;
            }
            double det = a11 * a22 - a12 * a12;
            if (det > 1e-12 * a11 * a22 && det > 0) {
                double c2 = (a22 * g1 - a12 * g2) / det, c3 = (a11 * g2 - a12 * g1) / det;
                double sig = (c2 * g1 + c3 * g2) / sse_t0;
                if (sig > c->signature) c->signature = fmin(sig, 1.0);
            }
        }
        free(dcol);
        free(model);
    }
    if (err) {
        rc = dyn_error_set(err, NULL, 0, "%s", errmsg[0] ? errmsg : "out of memory");
        goto fail;
    }
    /* order by signature, fit the leading ones */
    for (size_t a = 1; a < r->n_cand; a++)
        for (size_t b = a; b > 0 && r->cand[b].signature > r->cand[b - 1].signature; b--) {
            rw_gap_candidate t = r->cand[b];
            r->cand[b] = r->cand[b - 1], r->cand[b - 1] = t;
        }
    size_t nfit = (size_t)opts->n_fit < r->n_cand ? (size_t)opts->n_fit : r->n_cand;
    double *fitted = malloc((nfit ? nfit : 1) * nv * sizeof *fitted);
    if (!fitted) {
        rc = DYN_ENOMEM;
        goto fail;
    }
    /* one thread per fit even beyond the cores: the fits are long chains of dependent runs, and with
     * three fits on two threads the third would run alone at the end with a core idle */
    int fit_threads = nthreads > 1 && (int)nfit > nthreads ? (int)nfit : nthreads;
#pragma omp parallel for schedule(dynamic) num_threads(fit_threads)
    for (size_t e = 0; e < nfit; e++) {
        rw_gap_candidate *c = &r->cand[e];
        if (c->failed) continue;
        int rce = fit_candidate(&f, c, opts->max_iter, fitted + e * nv);
        if (rce) {
            c->failed = 1, c->fitted = 0;
            snprintf(c->message, sizeof c->message, "%s", dyn_error_message());
            continue;
        }
        double st, sh;
        residual_sse(&f, fitted + e * nv, &st, &sh, NULL, NULL);
        c->train_rms_before = sqrt(sse_t0 / (double)nt0), c->train_rms_after = sqrt(st / (double)nt0);
        c->heldout_rms_before = nh0 ? sqrt(sse_h0 / (double)nh0) : 0, c->heldout_rms_after = nh0 ? sqrt(sh / (double)nh0) : 0;
        c->shrink = c->heldout_rms_before > 0 ? 1 - c->heldout_rms_after / c->heldout_rms_before : 0;
        c->score = c->shrink - opts->param_penalty * c->effect->np;
    }
    /* rank the fitted ones by penalised held-out shrink; the others follow by signature */
    size_t order[16];
    for (size_t e = 0; e < r->n_cand; e++) order[e] = e;
    for (size_t a = 1; a < nfit; a++)
        for (size_t b = a; b > 0; b--) {
            const rw_gap_candidate *x = &r->cand[order[b]], *y = &r->cand[order[b - 1]];
            double sx = x->fitted ? x->score : -INFINITY, sy = y->fitted ? y->score : -INFINITY;
            if (sx <= sy) break;
            size_t t = order[b];
            order[b] = order[b - 1], order[b - 1] = t;
        }
    rw_gap_candidate ranked[16];
    for (size_t e = 0; e < r->n_cand; e++) ranked[e] = r->cand[order[e]];
    if (nfit && ranked[0].fitted) memcpy(r->corr, fitted + order[0] * nv, nv * sizeof *r->corr);
    else memcpy(r->corr, r->base, nv * sizeof *r->corr);
    memcpy(r->cand, ranked, sizeof ranked);
    free(fitted);
    r->significant = r->cand[0].fitted && r->cand[0].score >= opts->min_shrink;
    for (size_t e = 0; e < r->n_cand; e++) r->n_runs += r->cand[e].n_runs;
    r->wall_s = now_s() - t0;
    rw_gap_trace_free(&bt);
    dyn_table_cache_free(cache);
    free(use);
    *out = r;
    return 0;
fail:
    rw_gap_trace_free(&bt);
    dyn_table_cache_free(cache);
    free(use);
    rw_gap_result_free(r);
    return rc;
}
