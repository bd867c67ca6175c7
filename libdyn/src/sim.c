/* Vehicle–track dynamics: equations of motion, contact in the loop, CVODE integration (dyn/sim.h).
 *
 * Coordinates. Each body has a track-following frame at its own track position s_b = s_car + x_b
 * (x_b its nominal longitudinal offset): origin on the track centre line in the rail plane, axes rotated
 * by the track heading and rolled by the cant angle. Body coordinates are the displacement of its CoG
 * from the nominal position (0, 0, -h_cog) in that frame: y, z, roll, pitch, yaw (wheelsets: y, z, roll,
 * yaw, plus spin). Springs join attachment points of two bodies; the position of the lower body's point
 * is transformed into the upper body's frame with the exact frame offset (heading difference, cant
 * difference, lateral offset dy = ds^2 (2 k_A + k_B)/6 of the centre line for a linearly varying
 * curvature), the body rotations are linearised. So on a curve the versine offsets between carbody,
 * bogies and wheelsets come out of the geometry (the carbody settles inward of the track centre line).
 * Inertial terms per body: m (g sin(c) - V^2 k cos(c)) laterally and m (g cos(c) + V^2 k sin(c))
 * vertically (k curvature, c cant angle: the cant deficiency drives the lateral load), and the yaw
 * acceleration -Iz (V^2 dk/ds + dV/dt k) of the frame; on wheelsets the gyroscopic moments of the spin
 * W (angular momentum -Is W about the axle): roll -Is W (V k + yaw'), yaw +Is W roll'. Spring vertical
 * preloads carry the weights.
 *
 * Contact (per wheel): the side's rail lateral offset (gauge, alignment and gauge irregularity,
 * flexible rail head shift) gives the lateral shift at which that side is looked up in the contact
 * table; the table's rigid pose (z, roll) at that shift is the reference from which the vertical
 * overlap of every candidate point follows: overlap = (z - z_rigid) + (roll - roll_rigid) yc - rail
 * vertical displacement - gap; normal approach = overlap cos(delta); Hertz N = 4/3 E*(A+B) Q^3 with
 * Q = sqrt(approach / (r (A+B))) (r, m, n from a lookup of the exact Hertz shape), plus normal damping
 * contact_damping * dN/d(approach) * (approach rate from the vertical motion). Yaw does not move the
 * contact points (tables at yaw 0). Creepages from the rigid wheelset motion:
 *   xi  = [V (1 - k (y + yc)) - W r - yaw' yc] / V
 *   eta = [(y' - yaw (yaw' + V k) yc - (roll' + W yaw) r) cos d + (z' + roll' yc) sin d] / V
 *   phi = [W sin d + (yaw' + V k) cos d] / V
 * (W spin speed, r rolling radius, yc contact position from the wheelset centre, d contact angle), with
 * the rail's own velocity subtracted on flexible track. Forces on the wheel: Fx t1 + Fy t2 - N n. */
#include "dyn/sim.h"

#include "dense_lu.h"
#include "dyn/error.h"
#include "sim_impl.h"

#include <cvode/cvode.h>
#include <nvector/nvector_serial.h>
#include <sundials/sundials_config.h>
#include <sunlinsol/sunlinsol_klu.h>
#include <sunmatrix/sunmatrix_dense.h>
#include <sunmatrix/sunmatrix_sparse.h>

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

/* nominal lateral half-distance of the two wheels' contact points (standard gauge, S1002 datum) */
#define CONTACT_HALF_DISTANCE_MM 750.0

#ifndef M_PI
#define M_PI 3.14159265358979323846
#endif
#define NB (1 + DYN_VEH_NBOGIE + DYN_VEH_NWS)
#define B_CAR 0
#define B_BOG(k) (1 + (k))
#define B_WS(i) (1 + DYN_VEH_NBOGIE + (i))
#define MAX_CONN 32
#define MAX_TABLES 64
#define MAX_LEVELS 32
#define OMEGA_EPS 0.05 /* rad/s, regularisation of the differential's friction clutch */
/* Absolute tolerance of a velocity = (angular frequency of that DOF's fastest mode) x the tolerance of
 * its displacement, so that both carry the same accuracy: wheelset vertical and roll on the Hertz
 * contact and the flexible rails on pads/contact vibrate at ~150 Hz..1 kHz (W_FAST, 1/s), the
 * suspended bodies and the wheelset's lateral/yaw motion at ~1..10 Hz (W_SLOW). With 10/s on the rail
 * and contact DOFs CVODE resolved sub-micrometre kHz ripple (7248 steps for 4 m of the R = 183 m flexible
 * case vs 1841 with these values). */
#define W_FAST 1000.0
#define W_SLOW 10.0

typedef struct {
    double xoff;            /* mm, + forward of the carbody centre */
    double m, I[3];         /* N s^2/mm; N mm s^2 (roll, pitch, yaw) */
    double hcog;            /* mm above the rail plane */
    int is_ws;
    int iq, ndof;           /* first state index, number of DOFs */
    int map[6];             /* generalized coordinate (x y z roll pitch yaw) -> dof or -1 */
} sim_body;

typedef struct {
    int A, B;
    double pA[3], pB[3];
    const dyn_spring_1d *spr[3];
    double preload;          /* N on B, downward */
    int yaw_damper;
} sim_conn;

typedef struct {
    dyn_wheelset_type type;
    int nspin, ispin, irail;  /* state indices (irail -1 if rigid track) */
    double Ispin;             /* N mm s^2, whole wheelset */
    double tau_f;             /* N mm */
    double z_ref;             /* rigid axle height at y = 0 (z down) */
    const dyn_profile *wheel[2];
    double Qstat[2];
    double flange_angle[2];
    double pen0;              /* initial normal approach estimate [mm] */
} sim_ws;

/* The gap-field zones of one wheel and the inputs they came from (field_side_memo), and the strip
 * law's load at those inputs once computed (the Jacobian's columns of the wheelset's own rates move
 * the wheel's creep but not its strips). */
typedef struct {
    const sim_table *tb;
    double in[5]; /* lateral shift, axle height, roll, rail drop, Kik-Piotrowski epsilon */
    int valid;
    sim_side side;
    int strips_valid;
    double strips[3]; /* Qy, Qz, Qroll of dyn_gap_field_strips */
} zone_memo;

/* What one wheel's contact adds to the equations: per loaded zone, in zone order, the increments
 * of the wheelset's lateral and vertical force, roll and yaw moments, spin torque, the vehicle's
 * longitudinal force and the rail's loads (applied by apply_wheel_load in that order, so a
 * replayed load sums to the same bits as a computed one). */
typedef struct {
    int n;
#define WHEEL_LOAD_N (SIM_MAX_ZONES + 1) /* the zones and, with the strip law, its elastic load */
    double fy[WHEEL_LOAD_N], fz[WHEEL_LOAD_N], mx[WHEEL_LOAD_N], mz[WHEEL_LOAD_N], fx[WHEEL_LOAD_N],
        tq[WHEEL_LOAD_N], fu[WHEEL_LOAD_N], fw[WHEEL_LOAD_N], mth[WHEEL_LOAD_N];
} wheel_load;

/* A wheel's last contact load and every input it came from (the loop in eval reads nothing else
 * that changes during a run: a new input of that loop must join the key, or a replay would return
 * a stale load): the columns of a finite-difference Jacobian that move other bodies meet them
 * unchanged and replay the load instead of the creep forces of every zone. */
#define WHEEL_KEY_N 19

#define MAX_STEP_TRAVEL_M 1.0 /* the largest solver step, as travel [m] (dyn_sim_run) */
typedef struct {
    const sim_table *tb;
    double key[WHEEL_KEY_N];
    int valid;
    wheel_load load;
} wheel_memo;

struct dyn_sim {
    dyn_vehicle veh;
    dyn_sim_options opt;
    dyn_track_model *track;
    const dyn_track *td;
    sim_lookup look;
    sim_table tab[MAX_TABLES];
    int ntab;
    double levels[MAX_LEVELS];
    int nlevels;
    sim_body body[NB];
    sim_conn conn[MAX_CONN];
    int nconn;
    sim_ws ws[DYN_VEH_NWS];
    int N;                    /* number of states */
    int iS, iV;               /* free speed: s [mm] and V [mm/s] states, else -1 */
    double V0, s0_mm, s_end_mm, Mtot, g;
    double settle_s; /* length of the settling phase in use (t from -settle_s to 0) */
    double gauge_table;
    double table_y_max_mm;    /* opt.table_y_max_mm widened by the track's largest gauge widening */
    double rows_lo_mm, rows_hi_mm; /* the tables' rigid rows cover at least this range (table_rows_range) */
    double half_len_m;
    double *atol;
    char (*names)[32];
    /* CVODE */
    SUNContext ctx;
    void *cv;
    N_Vector y, ewt, tmpv;
    SUNMatrix A;
    SUNLinearSolver LS;
    /* sparsity pattern of the Jacobian (DYN_JAC_SPARSE): CSC column pointers and row indices */
    sunindextype *jp_col, *jp_row;
    /* outputs */
    dyn_sim_sample *samples;
    size_t nsamp, capsamp;
    dyn_sim_patch *patches;
    size_t npat, cappat;
    dyn_sim_summary sum;
    int rhs_error;            /* last RHS failure reason (for messages) */
    char rhs_msg[320];
    double fault_s_mm;        /* dyn_sim_inject_failure: fail from this carbody position on (NaN: never) */
    long n_jac_rhs;
    dyn_flex_support flex_sup[3]; /* flexible track support: tangent (mean sleeper), outer, inner rail */
    /* colored Jacobian groups: block starts/lengths */
    int blk_start[NB + 1], blk_len[NB + 1], nblk;
    zone_memo memo[DYN_VEH_NWS][2]; /* last gap-field zones of each wheel (field_side_memo) */
    wheel_memo wmemo[DYN_VEH_NWS][2]; /* last contact load of each wheel (eval) */
};

/* Record buffers filled by an output evaluation: room for every zone a wheel can carry
 * (SIM_MAX_ZONES; with 4 per wheel, worn conformal treads with 5-8 zones on the leading wheels
 * filled it, and the trailing wheelsets' patches were lost to the wear). */
typedef struct {
    dyn_sim_sample *smp;
    dyn_sim_patch pat[DYN_VEH_NWS * 2 * SIM_MAX_ZONES];
    size_t npat;
    double t;
} sim_rec;

static double now_s(void)
{
    struct timespec t;
    clock_gettime(CLOCK_MONOTONIC, &t);
    return (double)t.tv_sec + 1e-9 * (double)t.tv_nsec;
}

/* ---------------------------------------------------------------- small linear algebra */
static void rotx(double a, double R[3][3])
{
    double c = cos(a), s = sin(a);
    double M[3][3] = {{1, 0, 0}, {0, c, -s}, {0, s, c}};
    memcpy(R, M, sizeof M);
}
static void rotz(double a, double R[3][3])
{
    double c = cos(a), s = sin(a);
    double M[3][3] = {{c, -s, 0}, {s, c, 0}, {0, 0, 1}};
    memcpy(R, M, sizeof M);
}
static void matmul(double A[3][3], double B[3][3], double C[3][3])
{
    double T[3][3];
    for (int i = 0; i < 3; i++)
        for (int j = 0; j < 3; j++) T[i][j] = A[i][0] * B[0][j] + A[i][1] * B[1][j] + A[i][2] * B[2][j];
    memcpy(C, T, sizeof T);
}
static void mv(double R[3][3], const double v[3], double o[3])
{
    for (int i = 0; i < 3; i++) o[i] = R[i][0] * v[0] + R[i][1] * v[1] + R[i][2] * v[2];
}
static void mtv(double R[3][3], const double v[3], double o[3])
{
    for (int i = 0; i < 3; i++) o[i] = R[0][i] * v[0] + R[1][i] * v[1] + R[2][i] * v[2];
}
static void cross(const double a[3], const double b[3], double c[3])
{
    c[0] = a[1] * b[2] - a[2] * b[1];
    c[1] = a[2] * b[0] - a[0] * b[2];
    c[2] = a[0] * b[1] - a[1] * b[0];
}

/* ---------------------------------------------------------------- spring characteristic */
static double spring_force(const dyn_spring_1d *s, double d)
{
    double f;
    if (s->n_pwl >= 2) {
        const double *x = s->pwl_x_mm, *F = s->pwl_f_N;
        int n = s->n_pwl;
        double f0;
        /* force at d and at 0, linear inside, end slopes outside */
        double xs[2] = {d, 0.0}, fs[2];
        for (int k = 0; k < 2; k++) {
            double u = xs[k];
            int i = 0;
            while (i < n - 2 && u > x[i + 1]) i++;
            fs[k] = F[i] + (F[i + 1] - F[i]) * (u - x[i]) / (x[i + 1] - x[i]);
        }
        f0 = fs[1];
        f = fs[0] - f0;
    } else {
        f = s->k * d;
    }
    if (s->gap_mm > 0 && fabs(d) > s->gap_mm) f += s->k_stop * (fabs(d) - s->gap_mm) * (d > 0 ? 1 : -1);
    return f;
}

/* ---------------------------------------------------------------- tables */
static int level_index(const dyn_sim *S, double incl)
{
    int best = 0;
    for (int j = 1; j < S->nlevels; j++)
        if (fabs(S->levels[j] - incl) < fabs(S->levels[best] - incl)) best = j;
    return best;
}

static const sim_table *find_table(const dyn_sim *S, const sim_ws *w, int rail, double incl)
{
    double lv = S->levels[level_index(S, incl)];
    for (int k = 0; k < S->ntab; k++) {
        const sim_table *t = &S->tab[k];
        if (t->wheel[0] == w->wheel[0] && t->wheel[1] == w->wheel[1] && t->rail == rail && t->incl == lv) return t;
    }
    return NULL;
}

/* Records a table a wheelset needs (its key only; acquire_tables builds or fetches them all). */
static int add_table(dyn_sim *S, const dyn_profile *wl, const dyn_profile *wr, int rail, double lv)
{
    for (int k = 0; k < S->ntab; k++) {
        const sim_table *t = &S->tab[k];
        if (t->wheel[0] == wl && t->wheel[1] == wr && t->rail == rail && t->incl == lv) return 0;
    }
    if (S->ntab >= MAX_TABLES) return dyn_error_set(DYN_EINPUT, NULL, 0, "sim: more than %d contact tables needed", MAX_TABLES);
    sim_table *t = &S->tab[S->ntab++];
    memset(t, 0, sizeof *t);
    t->wheel[0] = wl, t->wheel[1] = wr, t->rail = rail, t->incl = lv;
    return 0;
}

/* On rigid track the loop takes its contact from the gap field, and the tables' rigid rows serve
 * only the start: the reference axle height at y = 0 and each wheelset's initial approach at its
 * initial shift (sim_table_side, left side). So only the rows around those are built, about 25 of
 * the 281 of a 14 mm table and half of a table's build time; they are the whole table's rows to the
 * bit. The margin covers the jump blending (half the 1 mm jump width) and the bracketing grid rows.
 * Flexible track runs on the rigid rows: the whole range. */
static void table_rows_range(dyn_sim *S)
{
    double lo = 0, hi = 0, margin = 1.0 + 2 * S->opt.table_step_mm;
    for (int i = 0; i < DYN_VEH_NWS; i++) lo = fmin(lo, S->opt.init_ws_y_mm[i]), hi = fmax(hi, S->opt.init_ws_y_mm[i]);
    S->rows_lo_mm = S->td->flex.enabled ? -S->table_y_max_mm : lo - margin;
    S->rows_hi_mm = S->td->flex.enabled ? S->table_y_max_mm : hi + margin;
}

/* Builds the recorded tables, or takes them from the cache all at once (so that runs starting
 * together build different tables at the same time). */
static int acquire_tables(dyn_sim *S)
{
    dyn_track_geom g = DYN_TRACK_GEOM_INIT;
    g.gauge_mm = S->gauge_table;
    g.b2b_mm = S->veh.b2b_mm;
    g.flange_back_y_mm = S->veh.flange_back_y_mm;
    g.r0_mm = S->veh.r0_mm;
    sim_table_grid grid = {S->table_y_max_mm, S->opt.table_step_mm, S->opt.table_gap_max_mm, S->rows_lo_mm, S->rows_hi_mm};
    if (S->opt.table_cache)
        return sim_table_cache_get_all(S->opt.table_cache, S->tab, S->ntab, S->td->rail_profiles, &g, &grid);
    for (int k = 0; k < S->ntab; k++) {
        sim_table *t = &S->tab[k];
        int rc = sim_table_build(t, t->wheel[0], t->wheel[1], S->td->rail_profiles[t->rail], t->rail, t->incl, &g, &grid);
        if (rc) return rc;
    }
    return 0;
}

/* largest flank angle of a wheel profile: between the flange tip (largest z) and the tread */
static double flange_angle(const dyn_profile *p)
{
    size_t n = dyn_profile_size(p);
    const double *y = dyn_profile_y(p), *z = dyn_profile_z(p);
    size_t it = 0;
    for (size_t i = 1; i < n; i++)
        if (z[i] > z[it]) it = i;
    double best = 0;
    for (size_t i = it; i + 1 < n; i++) {
        double dy = y[i + 1] - y[i], dz = z[i] - z[i + 1];
        if (dy > 0) {
            double a = atan2(dz, dy);
            if (a > best) best = a;
        }
    }
    return best;
}

/* ---------------------------------------------------------------- driving torque */
static double interp_tab(const double *x, const double *f, size_t n, double u)
{
    if (n == 1 || u <= x[0]) return f[0];
    if (u >= x[n - 1]) return f[n - 1];
    size_t i = 0;
    while (i + 2 < n && u > x[i + 1]) i++;
    return f[i] + (f[i + 1] - f[i]) * (u - x[i]) / (x[i + 1] - x[i]);
}

static double drive_torque_Nmm(const dyn_sim *S, int i, double s_m, double V)
{
    const dyn_torque *t = &S->veh.torque[i];
    switch (t->mode) {
    case DYN_TORQUE_CONSTANT: return t->torque_Nm * 1000.0;
    case DYN_TORQUE_TABLE: return interp_tab(t->s_m_tab, t->torque_Nm_tab, t->n_tab, s_m) * 1000.0;
    case DYN_TORQUE_SPEED: {
        const dyn_speed_profile *p = &S->veh.speed_profile;
        double vt = interp_tab(p->s_m, p->v_kmh, p->n, s_m) / 3.6 * 1000.0; /* mm/s */
        double ds = 1.0, vt2 = interp_tab(p->s_m, p->v_kmh, p->n, s_m + ds) / 3.6 * 1000.0;
        double at = vt * (vt2 - vt) / (ds * 1000.0);
        int nd = 0;
        for (int k = 0; k < DYN_VEH_NWS; k++) nd += S->veh.torque[k].mode == DYN_TORQUE_SPEED;
        double Fres = dyn_vehicle_resistance_N(&S->veh, V / 1000.0);
        double F = S->Mtot * at + Fres + p->k_p * S->Mtot * (vt - V);
        double T = S->veh.r0_mm * F / (nd > 0 ? nd : 1);
        if (t->torque_max_Nm > 0) {
            double Tm = t->torque_max_Nm * 1000.0;
            if (T > Tm) T = Tm;
            if (T < -Tm) T = -Tm;
        }
        return T;
    }
    default: return 0.0;
    }
}

/* ---------------------------------------------------------------- creep */
static int creep_forces(const dyn_sim *S, double a, double b, double N, double mu, double xi, double eta, double phi,
                        double V, dyn_creep_result *cr)
{
    memset(cr, 0, sizeof *cr);
    double c11, c22, c23;
    sim_kalker(&S->look, a / b, &c11, &c22, &c23);
    cr->c11 = c11, cr->c22 = c22, cr->c23 = c23, cr->mu = mu, cr->slip_fraction = -1;
    double G = S->look.G, c2 = a * b, c = sqrt(c2);
    if (S->opt.creep == DYN_CREEP_IN_LOOP_LINEAR) {
        double fx = -G * c2 * c11 * xi, fy = -G * c2 * c22 * eta - G * c2 * c * c23 * phi;
        double F = hypot(fx, fy), Fm = mu * N;
        if (F > 0 && Fm > 0) {
            double u = F / Fm, k = u < 3 ? (u - u * u / 3 + u * u * u / 27) / u : 1 / u;
            fx *= k, fy *= k;
        } else if (Fm <= 0) {
            fx = fy = 0;
        }
        cr->Fx = fx, cr->Fy = fy;
        return 0;
    }
    dyn_creep_input in = {a, b, N, G, S->look.nu, mu, xi, eta, phi, V, 0.0}; /* plane patch: chi 0 */
    dyn_creep_options o = DYN_CREEP_OPTIONS_INIT;
    o.c11 = c11, o.c22 = c22, o.c23 = c23;
    o.polach_kA = S->opt.polach_kA, o.polach_kS = S->opt.polach_kS;
    o.polach_A = S->opt.polach_A, o.polach_B = S->opt.polach_B_s_per_mm;
    if (S->opt.creep == DYN_CREEP_IN_LOOP_FASTSIM) {
        o.nx = S->opt.fastsim_nx, o.ny = S->opt.fastsim_ny;
        return dyn_creep_fastsim.solve(&in, &o, cr, NULL, 0);
    }
    return dyn_creep_polach.solve(&in, &o, cr, NULL, 0);
}

/* Settling ramp: the vehicle starts centred, and under the full curvature at once the creep forces
 * of curving (the outer wheel has further to go) yaw the leading wheelset and throw it at its
 * flange at ~0.4 m/s; on a worn flange that impact climbed the rail within 0.05 s (the gap test's
 * R 300 m campaign after 200 km). So curvature, cant and the headings of the bodies rise smoothly
 * from 0 over the first SETTLE_RAMP_SHARE of the settling, and the rest settles at the full values. */
#define SETTLE_RAMP_SHARE 0.6
static void settle_ramp(dyn_track_point *tp, double t, double settle_s)
{
    double u = settle_s > 0 ? (t + settle_s) / (SETTLE_RAMP_SHARE * settle_s) : 1.0;
    if (u >= 1.0) return;
    double r = u <= 0.0 ? 0.0 : u * u * (3.0 - 2.0 * u);
    tp->curvature *= r;
    tp->cant_angle_rad *= r;
    tp->heading_rad *= r;
}

/* ---------------------------------------------------------------- right-hand side */
/* sim_field_side through the wheel's memo. The zones depend only on these inputs, and most
 * evaluations of a finite-difference Jacobian column meet a wheel's inputs unchanged (the column
 * moves another body, or a rate): those reuse the last result, which is the same to the bit. */
static int field_side_memo(dyn_sim *S, int ws, int side, const sim_table *tb, double y, double zw, double rl,
                           double dzr, const sim_side **out)
{
    zone_memo *M = &S->memo[ws][side];
    const double in[5] = {y, zw, rl, dzr, S->opt.material.kp_epsilon};
    if (!(M->valid && M->tb == tb && memcmp(M->in, in, sizeof in) == 0)) {
        M->valid = 0, M->strips_valid = 0;
        if (sim_field_side(tb, side, y, zw, rl, dzr, in[4], &M->side)) return 1;
        M->valid = 1, M->tb = tb;
        memcpy(M->in, in, sizeof in);
    }
    *out = &M->side;
    return 0;
}

/* Adds a wheel's contact load to its wheelset's forces, spin torque, the longitudinal total and the
 * rail loads, zone by zone in the order the zones were computed. */
static void apply_wheel_load(const wheel_load *L, double Fb[6], double *Tspin, double *Fx_total, double *Fu,
                             double *Fw, double *Mth)
{
    for (int z = 0; z < L->n; z++) {
        Fb[1] += L->fy[z];
        Fb[2] += L->fz[z];
        Fb[3] += L->mx[z];
        Fb[5] += L->mz[z];
        *Tspin += L->tq[z];
        *Fx_total += L->fx[z];
        *Fu += L->fu[z], *Fw += L->fw[z], *Mth += L->mth[z];
    }
}

static int eval(dyn_sim *S, double t, const double *y, double *yd, sim_rec *R)
{
    const dyn_vehicle *veh = &S->veh;
    const double g = S->g;
    double V, s_car, Vdot = 0;
    if (S->iS >= 0) {
        s_car = y[S->iS];
        V = y[S->iV];
    } else {
        V = S->V0;
        s_car = S->s0_mm + V * fmax(t, 0.0);
    }
    /* settling phase (t < 0): the vehicle runs at V but its frames stay at s_start (steady curving
     * there), so the frame does not turn faster: no yaw acceleration term */
    const int settling = t < 0;
    if (!(V > 1.0)) {
        snprintf(S->rhs_msg, sizeof S->rhs_msg, "speed dropped to %g m/s", V / 1000.0);
        return -1;
    }
    double q[NB][6], qd[NB][6], F[NB][6];
    dyn_track_point tp[NB];
    for (int b = 0; b < NB; b++) {
        const sim_body *B = &S->body[b];
        for (int k = 0; k < 6; k++) {
            q[b][k] = qd[b][k] = F[b][k] = 0;
            if (B->map[k] >= 0) {
                q[b][k] = y[B->iq + B->map[k]];
                qd[b][k] = y[B->iq + B->ndof + B->map[k]];
            }
        }
        dyn_track_model_at(S->track, (s_car + B->xoff) / 1000.0, &tp[b]);
        if (settling) settle_ramp(&tp[b], t, S->settle_s);
    }
    /* free speed: longitudinal balance needs the creep forces first; Vdot is computed at the end and
     * the inertial yaw term uses the previous estimate 0 (it is tiny). */
    for (int b = 0; b < NB; b++) {
        const sim_body *B = &S->body[b];
        double k = tp[b].curvature / 1000.0, c = tp[b].cant_angle_rad, dk = settling ? 0.0 : tp[b].dcurvature_ds * 1e-6;
        F[b][1] += B->m * (g * sin(c) - V * V * k * cos(c));
        F[b][2] += B->m * (g * cos(c) + V * V * k * sin(c));
        F[b][5] -= B->I[2] * (V * V * dk);
        /* carbody weight at its lateral CoG offset (same sign rule as the gear weight below) */
        if (b == B_CAR) F[b][3] += B->m * g * veh->carbody_cog_y_mm;
    }
    /* suspension */
    for (int ic = 0; ic < S->nconn; ic++) {
        const sim_conn *C = &S->conn[ic];
        int a = C->A, b = C->B;
        const sim_body *BA = &S->body[a], *BB = &S->body[b];
        double RA[3][3], RZ[3][3], RB[3][3], RAB[3][3];
        rotx(tp[a].cant_angle_rad, RA);
        rotz(tp[b].heading_rad - tp[a].heading_rad, RZ);
        rotx(tp[b].cant_angle_rad, RB);
        double RAt[3][3];
        for (int i = 0; i < 3; i++)
            for (int j = 0; j < 3; j++) RAt[i][j] = RA[j][i];
        matmul(RAt, RZ, RAB);
        matmul(RAB, RB, RAB);
        double ds = BB->xoff - BA->xoff, kA = tp[a].curvature / 1000.0, kB = tp[b].curvature / 1000.0;
        double off_h[3] = {ds, ds * ds * (2 * kA + kB) / 6.0, 0}, T[3];
        mtv(RA, off_h, T);
        double rhoA[3] = {C->pA[0], C->pA[1], C->pA[2] + BA->hcog}, rhoB[3] = {C->pB[0], C->pB[1], C->pB[2] + BB->hcog};
        double thA[3] = {q[a][3], q[a][4], q[a][5]}, thB[3] = {q[b][3], q[b][4], q[b][5]};
        double wA[3] = {qd[a][3], qd[a][4], qd[a][5]}, wB[3] = {qd[b][3], qd[b][4], qd[b][5]};
        double tA[3], tB[3], vA[3], vB[3];
        cross(thA, rhoA, tA);
        cross(thB, rhoB, tB);
        cross(wA, rhoA, vA);
        cross(wB, rhoB, vB);
        double pB[3], pBA[3], vBl[3], vBA[3], d[3], dd[3];
        for (int i = 0; i < 3; i++) {
            pB[i] = C->pB[i] + q[b][i] + tB[i];
            vBl[i] = qd[b][i] + vB[i];
        }
        mv(RAB, pB, pBA);
        mv(RAB, vBl, vBA);
        for (int i = 0; i < 3; i++) {
            d[i] = T[i] + pBA[i] - (C->pA[i] + q[a][i] + tA[i]);
            dd[i] = vBA[i] - (qd[a][i] + vA[i]);
        }
        double f[3] = {0, 0, 0};
        if (C->yaw_damper) {
            double fx = veh->yaw_damper_c * dd[0];
            double fm = veh->yaw_damper_force_max_N;
            if (fm > 0 && fabs(fx) > fm) fx = fx > 0 ? fm : -fm;
            f[0] = -fx;
        } else {
            for (int i = 0; i < 3; i++)
                if (C->spr[i]) f[i] = -(spring_force(C->spr[i], d[i]) + C->spr[i]->c * dd[i]);
            f[2] += C->preload;
        }
        double fB[3], mB[3], mA[3], fA[3] = {-f[0], -f[1], -f[2]};
        mtv(RAB, f, fB);
        cross(rhoB, fB, mB);
        cross(rhoA, fA, mA);
        for (int i = 0; i < 3; i++) {
            F[b][i] += fB[i], F[b][3 + i] += mB[i];
            F[a][i] += fA[i], F[a][3 + i] += mA[i];
        }
    }
    if (veh->anti_roll_k > 0)
        for (int k = 0; k < DYN_VEH_NBOGIE; k++) {
            int b = B_BOG(k);
            double rel = q[b][3] + tp[b].cant_angle_rad - tp[B_CAR].cant_angle_rad - q[B_CAR][3];
            F[b][3] -= veh->anti_roll_k * rel;
            F[B_CAR][3] += veh->anti_roll_k * rel;
        }
    /* wheel–rail contact */
    const dyn_flex_track *fx = &S->td->flex;
    double Fx_total = 0;
    for (int i = 0; i < DYN_VEH_NWS; i++) {
        const sim_ws *W = &S->ws[i];
        int b = B_WS(i);
        const sim_body *B = &S->body[b];
        const dyn_track_point *P = &tp[b];
        double k = P->curvature / 1000.0;
        double spin[2], Tspin[2] = {0, 0};
        double Wn = V / veh->r0_mm;
        const double *ys = y + W->ispin;
        spin[0] = Wn + ys[0];
        spin[1] = Wn + (W->nspin == 2 ? ys[1] : ys[0]);
        double yw = q[b][1], zw = W->z_ref + q[b][2], rl = q[b][3], yaw = q[b][5];
        double ywd = qd[b][1], zwd = qd[b][2], rld = qd[b][3], yawd = qd[b][5];
        /* gear weight at its lateral offset */
        F[b][3] += veh->gear_mass_kg / 1000.0 * g * veh->gear_offset_y_mm;
        /* gyroscopic moments of the spin: angular momentum -Is W about the axle (forward rolling is
         * omega_y = -W, z down) carried round by the yaw rate V k + yaw' and the roll rate; in a curve
         * this loads the outer wheel (Is W V k / b0 more on the outer side) */
        double Lspin = 0.5 * W->Ispin * (spin[0] + spin[1]);
        F[b][3] -= Lspin * (V * k + yawd);
        F[b][5] += Lspin * rld;
        dyn_wheelset_sample *ws_s = R ? &R->smp->ws[i] : NULL;
        if (ws_s) {
            memset(ws_s, 0, sizeof *ws_s);
            ws_s->y_mm = yw;
            ws_s->yaw_rad = yaw;
            ws_s->spin_dev[0] = spin[0] - Wn;
            ws_s->spin_dev[1] = spin[1] - Wn;
            R->smp->ws_s_m[i] = P->s_m;
        }
        for (int sd = 0; sd < 2; sd++) {
            double sg = sd ? 1.0 : -1.0;
            double ru = 0, rw = 0, rth = 0, rud = 0, rwd = 0, rthd = 0;
            const double *rs = NULL;
            if (W->irail >= 0) {
                rs = y + W->irail + 6 * sd;
                ru = rs[0], rw = rs[1], rth = rs[2], rud = rs[3], rwd = rs[4], rthd = rs[5];
            }
            double H = fx->roll_centre_depth_mm;
            double shift = P->irr[DYN_IRR_LATERAL] + sg * (0.5 * P->irr[DYN_IRR_GAUGE] + 0.5 * (P->gauge_mm - S->gauge_table)) +
                           sg * (ru + H * rth);
            double shift_d = sg * (rud + H * rthd);
            double dzr = P->irr[DYN_IRR_VERTICAL] + sg * 0.5 * P->irr[DYN_IRR_CROSSLEVEL] + rw;
            const sim_table *tb = find_table(S, W, P->rail_profile[sd], P->inclination_rad[sd]);
            if (!tb) {
                snprintf(S->rhs_msg, sizeof S->rhs_msg, "no contact table for wheelset %d side %d", i, sd);
                return -1;
            }
            wheel_memo *WM = &S->wmemo[i][sd];
            const double key[WHEEL_KEY_N] = {yw,  shift, shift_d, dzr, zw, rl,       rth,   zwd,   rld, rwd,
                                             rthd, ywd,  V,       k,   spin[sd], yawd, yaw, P->mu, P->mu_flange};
            double Fu = 0, Fw = 0, Mth = 0;
            if (!R && WM->valid && WM->tb == tb && memcmp(WM->key, key, sizeof key) == 0) {
                apply_wheel_load(&WM->load, F[b], &Tspin[sd], &Fx_total, &Fu, &Fw, &Mth);
            } else {
                WM->valid = 0;
                wheel_load *LD = &WM->load;
                LD->n = 0;
                sim_side sdat;
                sdat.has_geo = 0;
                const sim_side *zs = &sdat;
                /* Flexible track: the rigid-table path. With the gap field the moving rail masses (60 kg,
                 * 0.7 kg m^2) react to the jumps of its zone positions along the rail head (a zone's lever
                 * yr and angle move at once when zones merge or split): Newton failed at steps of 1e-7 s
                 * (CV_TOO_MUCH_WORK in the R = 183 m case); the table path blends such jumps over 1 mm. */
                double yl = yw - shift;
                const int on_field = tb->field && !S->td->flex.enabled;
                if (on_field ? field_side_memo(S, i, sd, tb, yl, zw, rl, dzr, &zs) : sim_table_side(tb, sd, yl, &sdat)) {
                    /* the gap field is indexed by the shift of the wheel's lowest point, y - r0 roll: a
                     * Newton iterate with a wild roll leaves it as well as a real flange climb does */
                    snprintf(S->rhs_msg, sizeof S->rhs_msg,
                             "wheelset %d %s wheel: lateral shift %.2f mm relative to its rail, roll %.2g rad: outside "
                             "the contact table (+-%g mm, roll included): flange climb, derailment or a diverging "
                             "Newton iterate",
                             i, sd ? "right" : "left", yl, rl, S->table_y_max_mm);
                    return 1;
                }
                dyn_wheel_sample *wsmp = ws_s ? &ws_s->w[sd] : NULL;
                double Nbest = -1, Fwy = 0, Fwz = 0;
                /* The strip law: the elastic load is the gradient of the wheel's strip energy (added
                 * after the zones); each zone carries its share of it for its patch, creep forces and
                 * damping, and adds only its damping and creep forces to the equations. */
                const int strips = on_field && S->opt.normal_law == DYN_NORMAL_STRIPS;
                const double c_strip = S->look.Estar / sqrt(2.0); /* Hertz for a circular patch (dyn/contact.h) */
                for (int kp = 0; kp < zs->n; kp++) {
                    const sim_cpt *c = &zs->p[kp];
                    double dl = c->delta + sg * rth, cd = cos(dl), sdl = sin(dl);
                    double over = (zw - zs->z_axle) + (rl - zs->roll) * c->yc - (dzr + c->yr * rth) - c->gap;
                    double pen = over * cd;
                    if (!(pen > 0)) continue;
                    double A = c->A, Bc = c->B;
                    if (!(Bc > S->opt.material.b_min_ratio * A)) Bc = S->opt.material.b_min_ratio * A;
                    double hm, hn, hr;
                    sim_hertz_shape(&S->look, A / Bc, &hm, &hn, &hr);
                    double Q, Nel;
                    if (strips) { /* the patch that carries the zone's share (Hertz: N = 4/3 E* (A + B) Q^3) */
                        Nel = c_strip * c->strip;
                        if (!(Nel > 0)) continue;
                        Q = cbrt(Nel / (4.0 / 3.0 * S->look.Estar * (A + Bc)));
                    } else {
                        Q = sqrt(pen / (hr * (A + Bc)));
                        Nel = 4.0 / 3.0 * S->look.Estar * (A + Bc) * Q * Q * Q;
                    }
                    double kN = 1.5 * Nel / pen; /* dN/dpen of N ~ pen^1.5, Hertz's and the strips' */
                    /* approach rate: relative velocity of the wheel point along the rail's normal */
                    double over_d = zwd + rld * c->yc - (rwd + c->yr * rthd);
                    double pen_d = over_d * cd - (ywd - shift_d) * sdl;
                    double N = Nel + S->opt.contact_damping * kN * pen_d;
                    if (N < 0) N = 0;
                    double Nn = strips ? N - Nel : N; /* what the zone adds along its normal */
                    double a = hm * Q, bb = hn * Q; /* (of the full patch; w only scales the loads) */
                    double Om = spin[sd];
                    double vx = V * (1 - k * (yw + c->yc)) - Om * c->r - yawd * c->yc;
                    double vy = ywd - shift_d - (yawd + V * k) * yaw * c->yc - (rld + Om * yaw) * c->r;
                    double vz = zwd + rld * c->yc - rwd;
                    double xi = vx / V, eta = (vy * cd + vz * sdl) / V, phi = (Om * sdl + (yawd + V * k) * cd) / V;
                    int flange = fabs(dl) > S->opt.material.flange_angle_rad;
                    double mu = flange ? P->mu_flange : P->mu;
                    dyn_creep_result cr;
                    if (N > 0) {
                        int rc = creep_forces(S, a, bb, N, mu, xi, eta, phi, V, &cr);
                        if (rc) {
                            snprintf(S->rhs_msg, sizeof S->rhs_msg, "creep model failed: %s", dyn_error_message());
                            return 1;
                        }
                    } else {
                        memset(&cr, 0, sizeof cr);
                    }
                    if (c->w < 1) N *= c->w, Nn *= c->w, cr.Fx *= c->w, cr.Fy *= c->w;
                    double Ft[3] = {cr.Fx, cr.Fy * cd + Nn * sdl, cr.Fy * sdl - Nn * cd};
                    double fu = sg * (-Ft[1]), fw = -Ft[2];
                    int z = LD->n++;
                    LD->fy[z] = Ft[1], LD->fz[z] = Ft[2], LD->mx[z] = c->yc * Ft[2] - c->zc * Ft[1];
                    LD->mz[z] = -c->yc * Ft[0], LD->tq[z] = -c->r * Ft[0], LD->fx[z] = Ft[0];
                    LD->fu[z] = fu, LD->fw[z] = fw, LD->mth[z] = fu * (H - c->zr) + fw * c->yr;
                    if (R) {
                        Fwy += Ft[1], Fwz += Ft[2];
                        if (N > 0 && R->npat < sizeof R->pat / sizeof R->pat[0]) {
                            dyn_sim_patch *pp = &R->pat[R->npat++];
                            memset(pp, 0, sizeof *pp);
                            pp->t_s = R->t;
                            pp->s_m = P->s_m;
                            pp->wheelset = i;
                            pp->side = sd;
                            dyn_patch *pa = &pp->patch;
                            if (zs->has_geo) pa->geo = zs->geo[kp];
                            else sim_table_point(tb, sd, c, &pa->geo);
                            pa->geo.gap_mm = -over;
                            pa->geo.contact_angle_rad = dl;
                            pa->penetration_mm = pen;
                            dyn_hertz_result *h = &pa->hertz;
                            h->A = A, h->B = Bc, h->N = N, h->Estar = S->look.Estar, h->a = a, h->b = bb, h->m = hm, h->n = hn;
                            h->r = hr, h->Q = Q, h->p0 = 3 * N / (2 * M_PI * a * bb), h->delta = pen, h->stiffness = kN;
                            pa->mu = mu, pa->xi = xi, pa->eta = eta, pa->phi = phi, pa->creep = cr, pa->N = N, pa->V = V;
                            double n3[3] = {0, -sdl, cd}, t2[3] = {0, cd, sdl};
                            for (int m3 = 0; m3 < 3; m3++) pa->f_rail[m3] = N * n3[m3] - cr.Fx * (m3 == 0) - cr.Fy * t2[m3];
                            pa->slip_power_W = fabs(cr.Fx * xi + cr.Fy * eta) * V * 1e-3;
                        }
                        if (N > 0) {
                            wsmp->n_contact++;
                            wsmp->Tgamma_N += fabs(cr.Fx * xi) + fabs(cr.Fy * eta);
                            if (flange) wsmp->flange = 1;
                        }
                        if (N > Nbest) {
                            Nbest = N;
                            wsmp->y_wheel_mm = c->yw, wsmp->y_rail_mm = c->yr, wsmp->contact_angle_rad = dl;
                            wsmp->xi = xi, wsmp->eta = eta, wsmp->phi = phi, wsmp->N_N = N, wsmp->mu = mu;
                        }
                    }
                }
                if (strips) {
                    zone_memo *ZM = &S->memo[i][sd]; /* its inputs are this wheel's (field_side_memo above) */
                    double U;
                    if (!ZM->strips_valid &&
                        dyn_gap_field_strips(tb->field, sd, yl, zw, rl, dzr, c_strip, &ZM->strips[0], &ZM->strips[1],
                                             &ZM->strips[2], &U)) {
                        snprintf(S->rhs_msg, sizeof S->rhs_msg, "wheelset %d %s wheel: %s", i, sd ? "right" : "left",
                                 dyn_error_message());
                        return 1;
                    }
                    ZM->strips_valid = 1;
                    double Qy = ZM->strips[0], Qz = ZM->strips[1], Qr = ZM->strips[2];
                    int z = LD->n++;
                    LD->fy[z] = Qy, LD->fz[z] = Qz, LD->mx[z] = Qr;
                    LD->mz[z] = LD->tq[z] = LD->fx[z] = LD->fu[z] = LD->fw[z] = LD->mth[z] = 0;
                    Fwy += Qy, Fwz += Qz;
                }
                if (wsmp) {
                    wsmp->Y_N = sg * (-Fwy);
                    wsmp->Q_N = -Fwz;
                    wsmp->YQ = wsmp->Q_N > 1.0 ? wsmp->Y_N / wsmp->Q_N : 0.0;
                    ws_s->sumY_N += -Fwy;
                    if (W->irail >= 0) {
                        ws_s->rail_head_dy_mm[sd] = ru + (H - 14.0) * rth; /* at the gauge point */
                        ws_s->rail_roll_rad[sd] = rth;
                        ws_s->rail_dz_mm[sd] = rw;
                    }
                }
                apply_wheel_load(LD, F[b], &Tspin[sd], &Fx_total, &Fu, &Fw, &Mth);
                memcpy(WM->key, key, sizeof key);
                WM->tb = tb, WM->valid = 1;
            }
            if (W->irail >= 0) {
                /* right-hand curve (curvature > 0): left rail outer */
                const dyn_flex_support *sp = P->curvature > 1e-9 ? &S->flex_sup[sd ? 2 : 1]
                                             : P->curvature < -1e-9 ? &S->flex_sup[sd ? 1 : 2] : &S->flex_sup[0];
                double kl = sp->k_lat, kv = sp->k_vert;
                double mr = fx->rail_mass_kg / 1000.0, Ir = fx->rail_roll_inertia_kgm2 * 1000.0;
                double *rdd = yd + W->irail + 6 * sd;
                rdd[0] = rud, rdd[1] = rwd, rdd[2] = rthd;
                rdd[3] = (Fu - kl * ru - sp->n_lat * fx->c_lat * rud) / mr;
                rdd[4] = (Fw - kv * rw - sp->n_vert * fx->c_vert * rwd) / mr;
                rdd[5] = (Mth - sp->k_roll * rth - sp->n_roll * fx->c_roll * rthd) / Ir;
            }
        }
        if (ws_s && W->irail >= 0) ws_s->gauge_dyn_mm = P->gauge_mm + ws_s->rail_head_dy_mm[0] + ws_s->rail_head_dy_mm[1];
        /* spin */
        double Td = drive_torque_Nmm(S, i, P->s_m, V);
        double *sdd = yd + W->ispin;
        if (W->nspin == 1) {
            sdd[0] = (Tspin[0] + Tspin[1] + Td) / W->Ispin;
        } else {
            double Iw = 0.5 * W->Ispin, Tc = 0;
            if (W->type == DYN_WS_DIFFERENTIAL) Tc = -W->tau_f * tanh((spin[0] - spin[1]) / OMEGA_EPS);
            sdd[0] = (Tspin[0] + 0.5 * Td + Tc) / Iw;
            sdd[1] = (Tspin[1] + 0.5 * Td - Tc) / Iw;
        }
        (void)B;
    }
    /* longitudinal */
    if (S->iS >= 0) {
        double Fres = dyn_vehicle_resistance_N(veh, V / 1000.0);
        Vdot = (Fx_total - Fres) / S->Mtot;
        if (settling) Vdot = 0;
        yd[S->iS] = settling ? 0.0 : V;
        yd[S->iV] = Vdot;
    }
    for (int i = 0; i < DYN_VEH_NWS; i++) {
        const sim_ws *W = &S->ws[i];
        for (int k = 0; k < W->nspin; k++) yd[W->ispin + k] -= Vdot / veh->r0_mm;
    }
    /* accelerations */
    for (int b = 0; b < NB; b++) {
        const sim_body *B = &S->body[b];
        for (int k = 1; k < 6; k++) {
            int j = B->map[k];
            if (j < 0) continue;
            double inertia = k < 3 ? B->m : B->I[k - 3];
            yd[B->iq + j] = qd[b][k];
            yd[B->iq + B->ndof + j] = F[b][k] / inertia;
        }
    }
    if (R) {
        dyn_sim_sample *s = R->smp;
        s->t_s = t;
        s->s_m = s_car / 1000.0;
        s->v_mps = V / 1000.0;
        s->carbody_y_mm = q[B_CAR][1];
        s->carbody_roll_rad = q[B_CAR][3];
        for (int k = 0; k < DYN_VEH_NBOGIE; k++) s->bogie_y_mm[k] = q[B_BOG(k)][1];
    }
    return 0;
}

static int cv_rhs(sunrealtype t, N_Vector y, N_Vector yd, void *user)
{
    dyn_sim *S = user;
    const double *yy = N_VGetArrayPointer(y);
    for (int i = 0; i < S->N; i++)
        if (!isfinite(yy[i])) {
            snprintf(S->rhs_msg, sizeof S->rhs_msg, "state %s is %g", S->names[i], yy[i]);
            return 1;
        }
    if (isfinite(S->fault_s_mm) && t >= 0) {
        double s_car = S->iS >= 0 ? yy[S->iS] : S->s0_mm + S->V0 * t;
        if (s_car >= S->fault_s_mm) {
            snprintf(S->rhs_msg, sizeof S->rhs_msg, "injected failure from s = %.3f m on (test hook)",
                     S->fault_s_mm / 1000.0);
            return -1; /* unrecoverable: CVODE stops as on a real failure */
        }
    }
    return eval(S, t, yy, N_VGetArrayPointer(yd), NULL);
}

int dyn_sim_inject_failure(dyn_sim *S, double s_m)
{
    if (!S || !isfinite(s_m)) return dyn_error_set(DYN_EINVAL, NULL, 0, "dyn_sim_inject_failure: bad arguments");
    S->fault_s_mm = s_m * 1000.0;
    return 0;
}

/* Colored difference-quotient Jacobian: a wheelset's states only act on its own block and its bogie's,
 * a bogie's on its wheelsets, itself and the carbody; so the columns of blocks that share no neighbour
 * are perturbed together. */
/* block ids: 0..3 ws, 4..5 bogies, 6 carbody (+ speed states if any); neighbours of each block (the
 * rows its states act on: wheelsets through the primary suspension on their bogie, bogies through the
 * secondary on the carbody) */
static const int jac_nbr[7][4] = {{0, 4, -1, -1}, {1, 4, -1, -1}, {2, 5, -1, -1}, {3, 5, -1, -1},
                                  {4, 0, 1, 6},   {5, 2, 3, 6},   {6, 4, 5, -1}};

/* Block of state j (-1: a speed state). */
static int state_block(const dyn_sim *S, int j)
{
    for (int b = 0; b < S->nblk; b++)
        if (j >= S->blk_start[b] && j < S->blk_start[b] + S->blk_len[b]) return b;
    return -1;
}

/* 1 if the Jacobian may have an entry at (row r, column j): r in a neighbour block of j's block, a
 * speed row, or any row of a speed column. */
static int jac_entry(const dyn_sim *S, int r, int j)
{
    int bj = state_block(S, j), br = state_block(S, r);
    if (bj < 0 || br < 0) return 1;
    for (int nb = 0; nb < 4 && jac_nbr[bj][nb] >= 0; nb++)
        if (jac_nbr[bj][nb] == br) return 1;
    return 0;
}

/* CSC sparsity pattern of the Jacobian (rows sorted within each column). */
static int jac_pattern(dyn_sim *S)
{
    size_t nnz = 0;
    for (int j = 0; j < S->N; j++)
        for (int r = 0; r < S->N; r++) nnz += (size_t)jac_entry(S, r, j);
    S->jp_col = malloc((size_t)(S->N + 1) * sizeof *S->jp_col);
    S->jp_row = malloc(nnz * sizeof *S->jp_row);
    if (!S->jp_col || !S->jp_row) return dyn_error_set(DYN_ENOMEM, NULL, 0, "out of memory");
    sunindextype k = 0;
    for (int j = 0; j < S->N; j++) {
        S->jp_col[j] = k;
        for (int r = 0; r < S->N; r++)
            if (jac_entry(S, r, j)) S->jp_row[k++] = r;
    }
    S->jp_col[S->N] = k;
    return 0;
}

static int cv_jac(sunrealtype t, N_Vector y, N_Vector fy, SUNMatrix J, void *user, N_Vector t1, N_Vector t2, N_Vector t3)
{
    dyn_sim *S = user;
    (void)t3;
    double *yy = N_VGetArrayPointer(y), *f0 = N_VGetArrayPointer(fy), *f1 = N_VGetArrayPointer(t1);
    double *w = N_VGetArrayPointer(t2);
    CVodeGetErrWeights(S->cv, t2);
    int sparse = SUNMatGetID(J) == SUNMATRIX_SPARSE;
    SUNMatZero(J); /* (for a sparse matrix this clears the pattern too) */
    if (sparse) {
        /* the fixed pattern (CVODE's I - gamma J keeps it: every diagonal entry is in it) */
        memcpy(SM_INDEXPTRS_S(J), S->jp_col, (size_t)(S->N + 1) * sizeof *S->jp_col);
        memcpy(SM_INDEXVALS_S(J), S->jp_row, (size_t)S->jp_col[S->N] * sizeof *S->jp_row);
    }
    static const int groups[4][3] = {{0, 5, -1}, {2, 4, -1}, {1, 3, -1}, {6, -1, -1}};
    const int (*nbr)[4] = jac_nbr;
    int ngroups = 4;
    double inc[4];
    for (int gi = 0; gi < ngroups + (S->iS >= 0 ? 1 : 0); gi++) {
        int is_speed = gi == ngroups;
        int gl = is_speed ? 2 : 0;
        if (!is_speed)
            for (int m = 0; m < 3 && groups[gi][m] >= 0; m++)
                if (S->blk_len[groups[gi][m]] > gl) gl = S->blk_len[groups[gi][m]];
        for (int col = 0; col < gl; col++) {
            int cols[3], cblk[3], nc = 0;
            if (is_speed) cols[nc] = S->iS + col, cblk[nc++] = -1;
            else
                for (int m = 0; m < 3 && groups[gi][m] >= 0; m++) {
                    int bk = groups[gi][m];
                    if (col < S->blk_len[bk]) cols[nc] = S->blk_start[bk] + col, cblk[nc++] = bk;
                }
            for (int c = 0; c < nc; c++) {
                int j = cols[c];
                double h = 1e-7 * fmax(fabs(yy[j]), 1.0 / w[j]);
                if (!(h > 0)) h = 1e-8;
                inc[c] = h;
                yy[j] += h;
            }
            int rc = eval(S, t, yy, f1, NULL);
            S->n_jac_rhs++;
            for (int c = 0; c < nc; c++) yy[cols[c]] -= inc[c];
            if (rc) return rc;
            for (int c = 0; c < nc && sparse; c++) {
                /* the same entries as the dense branch below, in pattern order */
                int j = cols[c];
                for (sunindextype k = S->jp_col[j]; k < S->jp_col[j + 1]; k++) {
                    int r = (int)S->jp_row[k];
                    int speed_row = S->iS >= 0 && r >= S->iS && r < S->iS + 2 && cblk[c] >= 0;
                    SM_DATA_S(J)[k] = speed_row && c != 0 ? 0.0 : (f1[r] - f0[r]) / inc[c];
                }
            }
            for (int c = 0; c < nc && !sparse; c++) {
                int j = cols[c], bk = cblk[c];
                if (bk < 0) {
                    for (int r = 0; r < S->N; r++) SM_ELEMENT_D(J, r, j) = (f1[r] - f0[r]) / inc[c];
                    continue;
                }
                for (int nb = 0; nb < 4 && nbr[bk][nb] >= 0; nb++) {
                    int rb = nbr[bk][nb];
                    for (int r = S->blk_start[rb]; r < S->blk_start[rb] + S->blk_len[rb]; r++)
                        SM_ELEMENT_D(J, r, j) = (f1[r] - f0[r]) / inc[c];
                }
                /* speed rows see every wheelset: attributed to the group's first column only (approximate) */
                if (S->iS >= 0 && c == 0)
                    for (int r = S->iS; r < S->iS + 2; r++) SM_ELEMENT_D(J, r, j) = (f1[r] - f0[r]) / inc[c];
            }
        }
    }
    return 0;
}

#if SUNDIALS_VERSION_MAJOR < 7
static void cv_silent(int code, const char *module, const char *function, char *msg, void *data)
{
    (void)code, (void)module, (void)function, (void)msg, (void)data;
}
#endif

/* ---------------------------------------------------------------- setup */
static void set_body(sim_body *B, const dyn_body_param *p, double xoff, int is_ws, double extra_mass)
{
    B->xoff = xoff;
    B->m = (p->mass_kg + extra_mass) / 1000.0;
    B->I[0] = p->Ixx * 1000.0, B->I[1] = p->Iyy * 1000.0, B->I[2] = p->Izz * 1000.0;
    B->hcog = p->h_cog_mm;
    B->is_ws = is_ws;
    for (int k = 0; k < 6; k++) B->map[k] = -1;
    if (is_ws) {
        B->map[1] = 0, B->map[2] = 1, B->map[3] = 2, B->map[5] = 3;
        B->ndof = 4;
    } else {
        B->map[1] = 0, B->map[2] = 1, B->map[3] = 2, B->map[4] = 3, B->map[5] = 4;
        B->ndof = 5;
    }
}

static void add_conn(dyn_sim *S, int A, int B, double x, double yv, double hz, const dyn_spring_3d *sp, double preload,
                     int yaw_damper)
{
    sim_conn *C = &S->conn[S->nconn++];
    memset(C, 0, sizeof *C);
    C->A = A, C->B = B;
    C->pA[0] = x, C->pA[1] = yv, C->pA[2] = -hz;
    C->pB[0] = 0, C->pB[1] = yv, C->pB[2] = -hz;
    for (int i = 0; i < 3; i++) C->spr[i] = sp ? &sp->dir[i] : NULL;
    C->preload = preload;
    C->yaw_damper = yaw_damper;
}

void dyn_sim_free(dyn_sim *S)
{
    if (!S) return;
    if (S->cv) CVodeFree(&S->cv);
    if (S->LS) SUNLinSolFree(S->LS);
    if (S->A) SUNMatDestroy(S->A);
    free(S->jp_col), free(S->jp_row);
    if (S->y) N_VDestroy(S->y);
    if (S->ewt) N_VDestroy(S->ewt);
    if (S->tmpv) N_VDestroy(S->tmpv);
    if (S->ctx) SUNContext_Free(&S->ctx);
    for (int k = 0; k < S->ntab; k++) sim_table_free(&S->tab[k]);
    sim_lookup_free(&S->look);
    dyn_track_model_free(S->track);
    free(S->atol);
    free(S->names);
    free(S->samples);
    free(S->patches);
    free(S);
}

static void name_state(dyn_sim *S, int i, const char *fmt, int a, const char *b)
{
    snprintf(S->names[i], sizeof S->names[i], fmt, a, b);
}

int dyn_sim_create(dyn_sim **out, const dyn_vehicle *veh, const dyn_track *track, const dyn_sim_options *opt_in)
{
    if (!out || !veh || !track) return dyn_error_set(DYN_EINVAL, NULL, 0, "dyn_sim_create: NULL argument");
    *out = NULL;
    dyn_sim_options opt = DYN_SIM_OPTIONS_INIT;
    if (opt_in) opt = *opt_in;
    int rc = dyn_vehicle_validate(veh);
    if (rc) return rc;
    if (!(opt.v_kmh > 0 && opt.v_kmh < 600)) return dyn_error_set(DYN_EINPUT, NULL, 0, "sim: speed v_kmh must be in 0..600, got %g", opt.v_kmh);
    if (!(opt.rtol > 0 && opt.rtol < 0.1) || !(opt.atol_mm > 0))
        return dyn_error_set(DYN_EINPUT, NULL, 0, "sim: tolerances must be rtol in (0, 0.1), atol_mm > 0");
    if (!(opt.table_y_max_mm >= 5 && opt.table_y_max_mm <= 40) || !(opt.table_step_mm > 0.005 && opt.table_step_mm <= 1))
        return dyn_error_set(DYN_EINPUT, NULL, 0, "sim: table range 5..40 mm and step 0.005..1 mm");
    if (opt.max_order < 1 || opt.max_order > 5) return dyn_error_set(DYN_EINPUT, NULL, 0, "sim: max_order must be 1..5");
    if (!(opt.newton_conv_coef >= 0 && opt.newton_conv_coef <= 1))
        return dyn_error_set(DYN_EINPUT, NULL, 0, "sim: newton_conv_coef must be in [0, 1] (0: CVODE's 0.1), got %g",
                             opt.newton_conv_coef);
    if (opt.fastsim_nx < 2 || opt.fastsim_ny < 2) return dyn_error_set(DYN_EINPUT, NULL, 0, "sim: FASTSIM grid at least 2 x 2");
    if (!(opt.contact_damping >= 0)) return dyn_error_set(DYN_EINPUT, NULL, 0, "sim: contact_damping must be >= 0");
    for (int i = 0; i < DYN_VEH_NWS; i++)
        if (veh->torque[i].mode == DYN_TORQUE_SPEED && opt.speed_mode != DYN_SPEED_FREE)
            return dyn_error_set(DYN_EINPUT, NULL, 0, "sim: torque from a speed profile needs speed_mode free");
    dyn_sim *S = calloc(1, sizeof *S);
    if (S) S->fault_s_mm = NAN;
    if (!S) return dyn_error_set(DYN_ENOMEM, NULL, 0, "out of memory");
    S->veh = *veh;
    S->opt = opt;
    S->g = opt.gravity * 1000.0;
    if ((rc = dyn_track_model_create(&S->track, track))) goto fail;
    S->td = dyn_track_model_desc(S->track);
    S->gauge_table = S->td->gauge_mm;
    /* with gauge widening w each rail sits w/2 further out, and with the outer flange against its
     * rail the inner wheel is up to w further from its own rail's centre than on nominal gauge: the
     * tables must reach that far (rail-wear campaign, R 250 m with 10 mm widening) */
    S->table_y_max_mm = opt.table_y_max_mm;
    for (size_t k = 0; k < S->td->n_sections; k++)
        S->table_y_max_mm = fmax(S->table_y_max_mm, opt.table_y_max_mm + fabs(S->td->sections[k].gauge_widening_mm));
    S->table_y_max_mm = fmin(S->table_y_max_mm, 40.0);
    table_rows_range(S);
    {
        const dyn_flex_track *f = &S->td->flex;
        dyn_flex_support_eval(f, 0.5 * (f->sleeper_k_vert_outer + f->sleeper_k_vert_inner), &S->flex_sup[0]);
        dyn_flex_support_eval(f, f->sleeper_k_vert_outer, &S->flex_sup[1]);
        dyn_flex_support_eval(f, f->sleeper_k_vert_inner, &S->flex_sup[2]);
    }
    if ((rc = sim_lookup_build(&S->look, opt.material.E_mm, opt.material.nu, opt.material.G))) goto fail;
    /* bodies */
    double a = veh->bogie_pivot_half_mm, bw = veh->half_wheelbase_mm;
    set_body(&S->body[B_CAR], &veh->carbody, 0, 0, 0);
    set_body(&S->body[B_BOG(0)], &veh->bogie, a, 0, 0);
    set_body(&S->body[B_BOG(1)], &veh->bogie, -a, 0, 0);
    double wx[DYN_VEH_NWS] = {a + bw, a - bw, -a + bw, -a - bw};
    for (int i = 0; i < DYN_VEH_NWS; i++) {
        dyn_body_param wp = veh->wheelset;
        wp.h_cog_mm = veh->r0_mm;
        set_body(&S->body[B_WS(i)], &wp, wx[i], 1, veh->gear_mass_kg);
    }
    S->half_len_m = (a + bw) / 1000.0;
    S->Mtot = dyn_vehicle_total_mass(veh) / 1000.0;
    /* suspension */
    double gN = opt.gravity;
    double P2 = veh->carbody.mass_kg * gN / 4.0, P1 = (veh->carbody.mass_kg / 2 + veh->bogie.mass_kg) * gN / 4.0;
    for (int k = 0; k < DYN_VEH_NBOGIE; k++) {
        double xb = k == 0 ? a : -a;
        for (int sd = 0; sd < 2; sd++) {
            double ys = (sd ? 1 : -1) * veh->secondary_half_spacing_mm;
            add_conn(S, B_CAR, B_BOG(k), xb, ys, veh->secondary_height_mm, &veh->secondary, P2, 0);
            if (veh->yaw_damper_c > 0)
                add_conn(S, B_CAR, B_BOG(k), xb, (sd ? 1 : -1) * veh->yaw_damper_half_spacing_mm, veh->secondary_height_mm,
                         NULL, 0, 1);
        }
        for (int j = 0; j < 2; j++) {
            int i = 2 * k + j;
            double xw = j == 0 ? bw : -bw;
            for (int sd = 0; sd < 2; sd++) {
                double ys = (sd ? 1 : -1) * veh->primary_half_spacing_mm;
                add_conn(S, B_BOG(k), B_WS(i), xw, ys, veh->primary_height_mm, &veh->primary, P1, 0);
            }
        }
    }
    /* inclination levels */
    const dyn_inclination_process *ip = &S->td->inclination_process;
    if (ip->enabled) {
        S->nlevels = ip->n_levels;
        double sdv = ip->rel_sd * fabs(ip->mean_rad);
        for (int j = 0; j < S->nlevels; j++) S->levels[j] = ip->mean_rad + sdv * (-2.5 + 5.0 * j / (S->nlevels - 1));
    } else {
        S->levels[S->nlevels++] = S->td->inclination_rad;
        for (size_t k = 0; k < S->td->n_sections; k++) {
            double v = S->td->sections[k].inclination_rad;
            if (isnan(v)) continue;
            int found = 0;
            for (int j = 0; j < S->nlevels; j++) found |= S->levels[j] == v;
            if (!found && S->nlevels < MAX_LEVELS) S->levels[S->nlevels++] = v;
        }
    }
    /* rail profiles in use */
    int used[256] = {0};
    size_t nr = S->td->n_rail_profiles < 256 ? S->td->n_rail_profiles : 256;
    used[S->td->default_rail[0]] = used[S->td->default_rail[1]] = 1;
    for (size_t k = 0; k < S->td->n_sections; k++)
        for (int sd = 0; sd < 2; sd++)
            if (S->td->sections[k].rail_profile[sd] >= 0) used[S->td->sections[k].rail_profile[sd]] = 1;
    double t0 = now_s();
    for (int i = 0; i < DYN_VEH_NWS; i++) {
        sim_ws *W = &S->ws[i];
        for (int sd = 0; sd < 2; sd++) {
            W->wheel[sd] = veh->wheel_profile[i][sd] ? veh->wheel_profile[i][sd] : veh->wheel_default;
            W->flange_angle[sd] = flange_angle(W->wheel[sd]);
        }
        for (size_t r = 0; r < nr; r++)
            if (used[r])
                for (int j = 0; j < S->nlevels; j++)
                    if ((rc = add_table(S, W->wheel[0], W->wheel[1], (int)r, S->levels[j]))) goto fail;
    }
    if ((rc = acquire_tables(S))) goto fail;
    for (int i = 0; i < DYN_VEH_NWS; i++) {
        sim_ws *W = &S->ws[i];
        W->type = veh->ws_type[i];
        W->nspin = W->type == DYN_WS_CONVENTIONAL ? 1 : 2;
        W->Ispin = (veh->wheelset_spin_inertia > 0 ? veh->wheelset_spin_inertia : veh->wheelset.Iyy) * 1000.0;
        W->tau_f = veh->tau_f_Nm[i] * 1000.0;
        /* reference axle height: rigid pose at y = 0 on the default rail/inclination */
        const sim_table *tb = find_table(S, W, S->td->default_rail[0], S->levels[0]);
        sim_side sdat;
        if (!tb || sim_table_side(tb, 0, 0.0, &sdat)) {
            rc = dyn_error_set(DYN_ENUMERIC, NULL, 0, "sim: contact table without y = 0");
            goto fail;
        }
        W->z_ref = sdat.z_axle;
        /* static wheel loads */
        double Qws = (veh->carbody.mass_kg / 4 + veh->bogie.mass_kg / 2 + veh->wheelset.mass_kg + veh->gear_mass_kg) * gN;
        double b0 = CONTACT_HALF_DISTANCE_MM, dq = veh->gear_mass_kg * gN * veh->gear_offset_y_mm / (2 * b0) +
                                veh->carbody.mass_kg / DYN_VEH_NWS * gN * veh->carbody_cog_y_mm / (2 * b0);
        W->Qstat[0] = 0.5 * Qws - dq, W->Qstat[1] = 0.5 * Qws + dq;
    }
    S->sum.table_build_s = now_s() - t0;
    S->sum.n_contact_tables = (size_t)S->ntab;
    /* state layout: ws0 ws1 bog0 car bog1 ws2 ws3 [s V] */
    {
        int order[NB] = {B_WS(0), B_WS(1), B_BOG(0), B_CAR, B_BOG(1), B_WS(2), B_WS(3)};
        int blkid[NB] = {0, 1, 4, 6, 5, 2, 3}; /* block ids used by the Jacobian: ws 0..3, bogies 4..5, car 6 */
        int idx = 0;
        S->nblk = 7;
        for (int o = 0; o < NB; o++) {
            int b = order[o];
            sim_body *B = &S->body[b];
            int start = idx;
            B->iq = idx;
            idx += 2 * B->ndof;
            if (B->is_ws) {
                int i = b - B_WS(0);
                S->ws[i].ispin = idx;
                idx += S->ws[i].nspin;
                S->ws[i].irail = -1;
                if (S->td->flex.enabled) {
                    S->ws[i].irail = idx;
                    idx += 12;
                }
            }
            S->blk_start[blkid[o]] = start;
            S->blk_len[blkid[o]] = idx - start;
        }
        S->iS = S->iV = -1;
        if (opt.speed_mode == DYN_SPEED_FREE) {
            S->iS = idx++;
            S->iV = idx++;
        }
        S->N = idx;
    }
    S->atol = malloc((size_t)S->N * sizeof(double));
    S->names = malloc((size_t)S->N * sizeof *S->names);
    if (!S->atol || !S->names) {
        rc = dyn_error_set(DYN_ENOMEM, NULL, 0, "out of memory");
        goto fail;
    }
    {
        static const char *cn[6] = {"x", "y", "z", "roll", "pitch", "yaw"};
        for (int b = 0; b < NB; b++) {
            const sim_body *B = &S->body[b];
            char nm[16];
            if (b == B_CAR) snprintf(nm, sizeof nm, "carbody");
            else if (b <= B_BOG(1)) snprintf(nm, sizeof nm, "bogie%d", b - 1);
            else snprintf(nm, sizeof nm, "ws%d", b - B_WS(0));
            for (int k = 0; k < 6; k++) {
                int j = B->map[k];
                if (j < 0) continue;
                double at = k < 3 ? opt.atol_mm : opt.atol_mm * 1e-3;
                S->atol[B->iq + j] = at;
                S->atol[B->iq + B->ndof + j] = (B->is_ws && (k == 2 || k == 3) ? W_FAST : W_SLOW) * at;
                snprintf(S->names[B->iq + j], 32, "%s.%s", nm, cn[k]);
                snprintf(S->names[B->iq + B->ndof + j], 32, "%s.%s_rate", nm, cn[k]);
            }
        }
        for (int i = 0; i < DYN_VEH_NWS; i++) {
            const sim_ws *W = &S->ws[i];
            for (int k = 0; k < W->nspin; k++) {
                S->atol[W->ispin + k] = opt.atol_mm;
                name_state(S, W->ispin + k, W->nspin == 1 ? "ws%d.spin%s" : "ws%d.spin_%s", i, W->nspin == 1 ? "" : (k ? "R" : "L"));
            }
            if (W->irail >= 0)
                for (int sd = 0; sd < 2; sd++) {
                    static const char *rn[6] = {"u", "w", "roll", "u_rate", "w_rate", "roll_rate"};
                    for (int k = 0; k < 6; k++) {
                        int j = W->irail + 6 * sd + k;
                        double at = (k % 3 == 2) ? opt.atol_mm * 1e-3 : opt.atol_mm;
                        S->atol[j] = k >= 3 ? W_FAST * at : at;
                        snprintf(S->names[j], 32, "rail%d%c.%s", i, sd ? 'R' : 'L', rn[k]);
                    }
                }
        }
        if (S->iS >= 0) {
            S->atol[S->iS] = 1.0, S->atol[S->iV] = opt.atol_mm;
            snprintf(S->names[S->iS], 32, "s");
            snprintf(S->names[S->iV], 32, "speed");
        }
    }
    /* positions */
    S->V0 = opt.v_kmh / 3.6 * 1000.0;
    double s_lo = S->td->s_start_m, s_hi = dyn_track_model_s_end(S->track);
    double s0 = isnan(opt.s_start_m) ? s_lo + S->half_len_m + 1.0 : opt.s_start_m;
    double s1 = isnan(opt.s_end_m) ? s_hi - S->half_len_m - 1.0 : opt.s_end_m;
    if (!(s0 - S->half_len_m >= s_lo - 1e-9) || !(s1 + S->half_len_m <= s_hi + 1e-9) || !(s1 > s0)) {
        rc = dyn_error_set(DYN_EINPUT, NULL, 0,
                           "sim: run from %g to %g m does not fit the track %g..%g m with the vehicle half length %g m", s0, s1,
                           s_lo, s_hi, S->half_len_m);
        goto fail;
    }
    S->s0_mm = s0 * 1000.0;
    S->s_end_mm = s1 * 1000.0;
    *out = S;
    return 0;
fail:
    dyn_sim_free(S);
    return rc;
}

/* Static initial state: bodies at rest on their springs, wheels on their rails with the Hertz approach
 * of the static load, flexible rails deflected by it. */
static void initial_state(dyn_sim *S, double *y)
{
    memset(y, 0, (size_t)S->N * sizeof(double));
    for (int i = 0; i < DYN_VEH_NWS; i++) {
        sim_ws *W = &S->ws[i];
        sim_body *B = &S->body[B_WS(i)];
        y[B->iq + B->map[1]] = S->opt.init_ws_y_mm[i];
        y[B->iq + B->map[5]] = S->opt.init_ws_yaw_rad[i];
        /* approach of the static load at y = 0 (tread, A and B from the table) */
        dyn_track_point P;
        dyn_track_model_at(S->track, (S->s0_mm + B->xoff) / 1000.0, &P);
        const sim_table *tb = find_table(S, W, P.rail_profile[0], P.inclination_rad[0]);
        sim_side sd;
        double pen = 0.1;
        if (tb && !sim_table_side(tb, 0, S->opt.init_ws_y_mm[i], &sd) && sd.n > 0) {
            const sim_cpt *c = &sd.p[0];
            double A = c->A, Bc = c->B > S->opt.material.b_min_ratio * A ? c->B : S->opt.material.b_min_ratio * A;
            double hm, hn, hr;
            sim_hertz_shape(&S->look, A / Bc, &hm, &hn, &hr);
            double Q = cbrt(3.0 * W->Qstat[0] / (4.0 * S->look.Estar * (A + Bc)));
            pen = hr * Q * Q * (A + Bc);
            y[B->iq + B->map[2]] = sd.z_axle - W->z_ref + pen / cos(c->delta);
        }
        W->pen0 = pen;
        if (W->irail >= 0)
            for (int s = 0; s < 2; s++) {
                double kv = S->flex_sup[0].k_vert;
                y[W->irail + 6 * s + 1] = W->Qstat[s] / kv;
            }
    }
    /* flexible track: the rails start deflected by the static load; everything sits that much lower
     * (otherwise the wheels start out of contact and drop onto the rails) */
    double w0 = 0;
    if (S->td->flex.enabled) {
        for (int i = 0; i < DYN_VEH_NWS; i++) w0 += 0.125 * (S->ws[i].Qstat[0] + S->ws[i].Qstat[1]);
        w0 /= S->flex_sup[0].k_vert;
    }
    for (int b = 0; b < NB; b++) {
        y[S->body[b].iq + S->body[b].map[2]] += w0;
        /* start on the rails: lateral alignment and vertical irregularity at each body's position */
        dyn_track_point P;
        dyn_track_model_at(S->track, (S->s0_mm + S->body[b].xoff) / 1000.0, &P);
        y[S->body[b].iq + S->body[b].map[1]] += P.irr[DYN_IRR_LATERAL];
        y[S->body[b].iq + S->body[b].map[2]] += P.irr[DYN_IRR_VERTICAL];
        /* cross-level: the rails sit -+cl/2 apart vertically, the wheelset rolls with them (arm b0 =
         * 750 mm); unrolled, one wheel would start 1 mm deep in its rail (1.6 MN) and the other lift */
        if (S->body[b].is_ws) y[S->body[b].iq + S->body[b].map[3]] += P.irr[DYN_IRR_CROSSLEVEL] / (2 * CONTACT_HALF_DISTANCE_MM);
        if (!S->body[b].is_ws) y[S->body[b].iq + S->body[b].map[1]] += S->opt.init_body_y_mm;
    }
    if (S->iS >= 0) {
        y[S->iS] = S->s0_mm;
        y[S->iV] = S->V0;
    }
}

/* Room for at least ns samples and np patch records (kept; the records only grow). */
static int records_reserve(dyn_sim *S, size_t ns, size_t np)
{
    if (S->opt.record_samples && ns > S->capsamp) {
        void *q = realloc(S->samples, ns * sizeof *S->samples);
        if (!q) return dyn_error_set(DYN_ENOMEM, NULL, 0, "out of memory");
        S->samples = q, S->capsamp = ns;
    }
    if (S->opt.record_patches && np > S->cappat) {
        void *q = realloc(S->patches, np * sizeof *S->patches);
        if (!q) return dyn_error_set(DYN_ENOMEM, NULL, 0, "out of memory");
        S->patches = q, S->cappat = np;
    }
    return 0;
}

static int push_sample(dyn_sim *S, const dyn_sim_sample *smp, const dyn_sim_patch *p, size_t np)
{
    if (S->opt.record_samples) {
        if (S->nsamp == S->capsamp) {
            size_t nc = S->capsamp ? 2 * S->capsamp : 256;
            void *q = realloc(S->samples, nc * sizeof *S->samples);
            if (!q) return dyn_error_set(DYN_ENOMEM, NULL, 0, "out of memory");
            S->samples = q, S->capsamp = nc;
        }
        S->samples[S->nsamp++] = *smp;
    }
    if (S->opt.record_patches && np) {
        if (S->npat + np > S->cappat) {
            size_t nc = S->cappat ? 2 * S->cappat : 1024;
            while (nc < S->npat + np) nc *= 2;
            void *q = realloc(S->patches, nc * sizeof *S->patches);
            if (!q) return dyn_error_set(DYN_ENOMEM, NULL, 0, "out of memory");
            S->patches = q, S->cappat = nc;
        }
        memcpy(S->patches + S->npat, p, np * sizeof *p);
        S->npat += np;
    }
    return 0;
}

static void update_summary(dyn_sim *S, const dyn_sim_sample *s)
{
    dyn_sim_summary *m = &S->sum;
    for (int i = 0; i < DYN_VEH_NWS; i++) {
        const dyn_wheelset_sample *w = &s->ws[i];
        if (fabs(w->sumY_N) > m->max_sumY_N[i]) m->max_sumY_N[i] = fabs(w->sumY_N);
        for (int sd = 0; sd < 2; sd++) {
            const dyn_wheel_sample *x = &w->w[sd];
            if (x->YQ > m->max_YQ[i][sd]) m->max_YQ[i][sd] = x->YQ;
            if (x->Y_N > m->max_Y_N[i][sd]) m->max_Y_N[i][sd] = x->Y_N;
            if (x->Q_N > m->max_Q_N[i][sd]) m->max_Q_N[i][sd] = x->Q_N;
            double dq = fabs(x->Q_N - m->Q_static_N[i][sd]) / m->Q_static_N[i][sd];
            if (dq > m->max_dQQ[i][sd]) m->max_dQQ[i][sd] = dq;
        }
    }
}

static int fail_numeric(dyn_sim *S, int flag, double t)
{
    const double *yy = N_VGetArrayPointer(S->y);
    int worst = -1, nan_at = -1;
    double best = -1;
    N_Vector ele = S->tmpv;
    int have_err = CVodeGetEstLocalErrors(S->cv, ele) == CV_SUCCESS && CVodeGetErrWeights(S->cv, S->ewt) == CV_SUCCESS;
    const double *e = N_VGetArrayPointer(ele), *w = N_VGetArrayPointer(S->ewt);
    for (int i = 0; i < S->N; i++) {
        if (!isfinite(yy[i]) && nan_at < 0) nan_at = i;
        double v = have_err && isfinite(e[i] * w[i]) ? fabs(e[i] * w[i]) : fabs(yy[i] / S->atol[i]);
        if (v > best) best = v, worst = i;
    }
    double s_m = S->iS >= 0 ? yy[S->iS] / 1000.0 : (S->s0_mm + S->V0 * fmax(t, 0.0)) / 1000.0;
    int k = nan_at >= 0 ? nan_at : worst;
    char *flag_name = CVodeGetReturnFlagName(flag); /* malloc'ed by SUNDIALS */
    char flag_text[64];
    snprintf(flag_text, sizeof flag_text, "%s", flag_name ? flag_name : "?");
    free(flag_name);
    return dyn_error_set(DYN_ENUMERIC, NULL, 0,
                         "integration failed (%s) at t = %.6g s%s, s = %.3f m: %s state %s = %g%s%s",
                         flag_text, t, t < 0 ? " (quasi-static settling before the start)" : "", s_m, nan_at >= 0 ? "non-finite" : "largest weighted error in",
                         k >= 0 ? S->names[k] : "?", k >= 0 ? yy[k] : 0.0, S->rhs_msg[0] ? "; " : "", S->rhs_msg);
}

/* The solver's largest step: the case's h_max_s, else MAX_STEP_TRAVEL_M of travel at speed V [mm/s]. */
static void set_max_step(dyn_sim *S, double V)
{
    CVodeSetMaxStep(S->cv, S->opt.h_max_s > 0 ? S->opt.h_max_s : MAX_STEP_TRAVEL_M * 1000.0 / V);
}

int dyn_sim_run(dyn_sim *S, dyn_sim_callback cb, void *user)
{
    if (!S) return dyn_error_set(DYN_EINVAL, NULL, 0, "dyn_sim_run: NULL");
    dyn_sim_summary keep = S->sum;
    memset(&S->sum, 0, sizeof S->sum);
    S->sum.table_build_s = keep.table_build_s;
    S->sum.n_contact_tables = keep.n_contact_tables;
    S->sum.irregularity_seed = dyn_track_model_irregularity_seed(S->track);
    S->nsamp = S->npat = 0;
    S->n_jac_rhs = 0;
    S->rhs_msg[0] = 0;
    double mu_fl = S->td->mu_flange;
    for (size_t k = 0; k < S->td->n_sections; k++)
        if (!isnan(S->td->sections[k].mu_flange) && S->td->sections[k].mu_flange > mu_fl) mu_fl = S->td->sections[k].mu_flange;
    for (int i = 0; i < DYN_VEH_NWS; i++)
        for (int sd = 0; sd < 2; sd++) {
            S->sum.Q_static_N[i][sd] = S->ws[i].Qstat[sd];
            double tg = tan(S->ws[i].flange_angle[sd]);
            S->sum.flange_angle_rad[i][sd] = S->ws[i].flange_angle[sd];
            S->sum.nadal_limit[i][sd] = (tg - mu_fl) / (1 + mu_fl * tg);
        }
    double wall0 = now_s();
    int rc = 0;
    if (S->cv) CVodeFree(&S->cv);
    if (S->LS) SUNLinSolFree(S->LS), S->LS = NULL;
    if (S->A) SUNMatDestroy(S->A), S->A = NULL;
    free(S->jp_col), free(S->jp_row);
    S->jp_col = S->jp_row = NULL;
    if (S->y) N_VDestroy(S->y), S->y = NULL;
    if (S->ewt) N_VDestroy(S->ewt), S->ewt = NULL;
    if (S->tmpv) N_VDestroy(S->tmpv), S->tmpv = NULL;
    if (!S->ctx) {
#if SUNDIALS_VERSION_MAJOR >= 7
        if (SUNContext_Create(SUN_COMM_NULL, &S->ctx)) return dyn_error_set(DYN_ENUMERIC, NULL, 0, "SUNContext_Create failed");
#else
        if (SUNContext_Create(NULL, &S->ctx)) return dyn_error_set(DYN_ENUMERIC, NULL, 0, "SUNContext_Create failed");
#endif
#if SUNDIALS_VERSION_MAJOR >= 7
        SUNContext_ClearErrHandlers(S->ctx);
#endif
    }
    S->y = N_VNew_Serial(S->N, S->ctx);
    S->ewt = N_VNew_Serial(S->N, S->ctx);
    S->tmpv = N_VNew_Serial(S->N, S->ctx);
    N_Vector av = N_VNew_Serial(S->N, S->ctx);
    if (!S->y || !S->ewt || !S->tmpv || !av) {
        if (av) N_VDestroy(av);
        return dyn_error_set(DYN_ENOMEM, NULL, 0, "out of memory (N_Vector)");
    }
    double *yy = N_VGetArrayPointer(S->y);
    initial_state(S, yy);
    {
        /* the tread approach from the table's first point is only an estimate (two-point tread contact,
         * gap-field zones): correct each wheelset's height until its wheels carry the static load
         * (Hertz: Q ~ approach^1.5), so that the run does not start with a drop or a bounce */
        sim_rec *R0 = malloc(sizeof *R0);
        dyn_sim_sample *s0 = malloc(sizeof *s0);
        double *f0 = malloc((size_t)S->N * sizeof(double));
        for (int it = 0; R0 && s0 && f0 && it < 4; it++) {
            memset(s0, 0, sizeof *s0);
            R0->smp = s0, R0->npat = 0, R0->t = 0;
            if (eval(S, 0.0, yy, f0, R0) < 0) break;
            for (int i = 0; i < DYN_VEH_NWS; i++) {
                sim_ws *W = &S->ws[i];
                double Q = s0->ws[i].w[0].Q_N + s0->ws[i].w[1].Q_N, Qt = W->Qstat[0] + W->Qstat[1];
                double f = Q > 0.05 * Qt ? pow(Qt / Q, 2.0 / 3.0) : 2.0;
                if (f > 2.0) f = 2.0;
                if (f < 0.5) f = 0.5;
                yy[S->body[B_WS(i)].iq + S->body[B_WS(i)].map[2]] += W->pen0 * (f - 1.0);
                W->pen0 *= f;
            }
        }
        free(R0), free(s0), free(f0);
        S->rhs_msg[0] = 0;
    }
    memcpy(N_VGetArrayPointer(av), S->atol, (size_t)S->N * sizeof(double));
    double settle = S->opt.settle_s;
    if (isnan(settle)) {
        settle = 0;
        for (int b = 0; b < NB; b++) {
            dyn_track_point P;
            dyn_track_model_at(S->track, (S->s0_mm + S->body[b].xoff) / 1000.0, &P);
            if (fabs(P.curvature) > 1e-9 || fabs(P.cant_angle_rad) > 1e-9) settle = 1.0;
        }
    }
    if (!(settle >= 0)) settle = 0;
    S->settle_s = settle;
    S->cv = CVodeCreate(CV_BDF, S->ctx);
    if (!S->cv || CVodeInit(S->cv, cv_rhs, -settle, S->y) != CV_SUCCESS) {
        N_VDestroy(av);
        return dyn_error_set(DYN_ENUMERIC, NULL, 0, "CVodeInit failed");
    }
#if SUNDIALS_VERSION_MAJOR < 7
    CVodeSetErrHandlerFn(S->cv, cv_silent, NULL);
#endif
    CVodeSVtolerances(S->cv, S->opt.rtol, av);
    N_VDestroy(av);
    CVodeSetUserData(S->cv, S);
    CVodeSetMaxOrd(S->cv, S->opt.max_order);
    /* BDF orders 3-5 are not A-stable: a lightly damped oscillatory mode (the leading wheelset of the
     * metro in flange contact, R = 100 m) then grows numerically at large steps (order 4-5: Q jumps
     * of 3 kN from sample to sample, 8x the steps). CVODE's stability limit detection lowers the order
     * when it sees that happen. */
    CVodeSetStabLimDet(S->cv, SUNTRUE);
    /* Where the solution is steady (tangent track, no irregularities) CVODE's steps grow without
     * bound, and a step that ends beyond a curve passes over it: the error test sees the same steady
     * state at both ends. With the strip law the steps grew to 25 s and passed over a whole 100 m
     * curve (metro, 20 km/h); with the zones' law the same happened at a 3x looser atol_mm (3e-3:
     * 60 steps for 58 s, max Y/Q 0.03 against 0.59, docs/performance.md). So every run's step is
     * kept to MAX_STEP_TRAVEL_M of travel unless the case sets h_max_s. */
    set_max_step(S, S->V0);
    CVodeSetMaxNumSteps(S->cv, S->opt.max_steps > 0 ? S->opt.max_steps : 20000);
    if (S->opt.max_nonlin_iters > 0) CVodeSetMaxNonlinIters(S->cv, S->opt.max_nonlin_iters);
    if (S->opt.newton_conv_coef > 0) CVodeSetNonlinConvCoef(S->cv, S->opt.newton_conv_coef);
    if (S->opt.jacobian == DYN_JAC_BAND_DQ && S->iS < 0) {
        /* banded storage would not gain over the colored dense Jacobian below; the colored one is
         * used for BAND_DQ (fewer RHS calls), the CVODE internal DQ for DENSE_DQ */
    }
    if (S->opt.jacobian == DYN_JAC_SPARSE) {
        /* the states couple only through neighbouring bodies: a sparse LU (KLU) of I - gamma J costs
         * a fraction of the dense one, which took half of the run time */
        if (!S->jp_col && (rc = jac_pattern(S))) return rc;
        S->A = SUNSparseMatrix(S->N, S->N, S->jp_col[S->N], CSC_MAT, S->ctx);
        S->LS = S->A ? SUNLinSol_KLU(S->y, S->A, S->ctx) : NULL;
    } else {
        S->A = dyn_dense_matrix_create(S->N, S->ctx); /* (not SUNDenseMatrix / SUNLinSol_Dense: dense_lu.c) */
        S->LS = S->A ? dyn_dense_lu_create(S->y, S->A, S->ctx) : NULL;
    }
    if (!S->A || !S->LS || CVodeSetLinearSolver(S->cv, S->LS, S->A) != CV_SUCCESS)
        return dyn_error_set(DYN_ENUMERIC, NULL, 0, "CVODE linear solver set-up failed");
    if (S->opt.jacobian != DYN_JAC_DENSE_DQ) CVodeSetJacFn(S->cv, cv_jac);
    double dt = S->opt.dt_out_s;
    if (isnan(dt)) dt = S->opt.ds_out_m / (S->opt.v_kmh / 3.6);
    if (!(dt > 0)) return dyn_error_set(DYN_EINPUT, NULL, 0, "sim: output interval must be > 0");
    {
        /* room for the expected outputs' records at once (at the initial speed, one patch per wheel):
         * grown by doubling from nothing, they were copied at every growth, each new block faulting
         * its pages in again (a third of the profile of a run with few steps) */
        double t_run = (S->s_end_mm - S->s0_mm) / 1000.0 / (S->opt.v_kmh / 3.6);
        if (S->opt.t_max_s > 0 && S->opt.t_max_s < t_run) t_run = S->opt.t_max_s;
        size_t n_out = (size_t)fmin(t_run / dt + 2.0, 1e6);
        if ((rc = records_reserve(S, n_out, n_out * 2 * DYN_VEH_NWS))) return rc;
    }
    sim_rec *R = malloc(sizeof *R);
    dyn_sim_sample *smp = malloc(sizeof *smp);
    if (!R || !smp) {
        free(R), free(smp);
        return dyn_error_set(DYN_ENOMEM, NULL, 0, "out of memory");
    }
    long settle_steps = 0, settle_rhs = 0;
    double s_first_m = 0, s_last_m = 0;
    double t = -settle, *tmp = N_VGetArrayPointer(S->tmpv);
    /* settling, in output-interval chunks (max_steps applies per call) */
    for (long k = 1; settle > 0 && t < 0 && !rc; k++) {
        double tout = fmin(-settle + (double)k * dt, 0.0);
        int flag = CVode(S->cv, tout, S->y, &t, CV_NORMAL);
        if (flag < 0) rc = fail_numeric(S, flag, t);
    }
    if (settle > 0 && !rc) {
        /* restart the integrator at t = 0 from the settled state (the frames start to move) */
        t = 0;
        CVodeGetNumSteps(S->cv, &settle_steps);
        CVodeGetNumRhsEvals(S->cv, &settle_rhs);
        if (CVodeReInit(S->cv, 0.0, S->y) != CV_SUCCESS) rc = dyn_error_set(DYN_ENUMERIC, NULL, 0, "CVodeReInit failed");
    }
    for (long k = 0; !rc; k++) {
        double tout = (double)k * dt;
        if (k > 0) {
            int flag = CVode(S->cv, tout, S->y, &t, CV_NORMAL);
            if (flag < 0) {
                rc = fail_numeric(S, flag, t);
                break;
            }
        }
        memset(smp, 0, sizeof *smp);
        R->smp = smp, R->npat = 0, R->t = tout;
        if (eval(S, tout, yy, tmp, R) < 0) {
            rc = dyn_error_set(DYN_ENUMERIC, NULL, 0, "at t = %.6g s: %s", tout, S->rhs_msg);
            break;
        }
        for (int i = 0; i < S->N; i++)
            if (!isfinite(yy[i])) {
                rc = dyn_error_set(DYN_ENUMERIC, NULL, 0, "at t = %.6g s, s = %.3f m: state %s is %g", tout, smp->s_m,
                                   S->names[i], yy[i]);
                break;
            }
        if (rc) break;
        if (k == 0) s_first_m = smp->s_m;
        s_last_m = smp->s_m;
        update_summary(S, smp);
        if ((rc = push_sample(S, smp, R->pat, R->npat))) break;
        S->sum.n_samples++;
        S->sum.n_patches += R->npat;
        if (cb && cb(smp, R->pat, R->npat, user)) break;
        if (smp->s_m * 1000.0 >= S->s_end_mm) break;
        if (S->opt.t_max_s > 0 && tout >= S->opt.t_max_s) break;
        S->sum.sim_time_s = tout;
        /* free speed: a vehicle faster than at the start would cover more than MAX_STEP_TRAVEL_M in a
         * step of the initial limit; the limit follows the speed (never looser than at the start) */
        if (S->iV >= 0) set_max_step(S, fmax(S->V0, yy[S->iV]));
    }
    S->sum.sim_time_s = t;
    free(R);
    free(smp);
    long ns = 0, nf = 0;
    CVodeGetNumSteps(S->cv, &ns);
    CVodeGetNumRhsEvals(S->cv, &nf);
    S->sum.n_steps = ns + settle_steps, S->sum.n_rhs = nf + settle_rhs, S->sum.n_jac_rhs = S->n_jac_rhs;
    S->sum.wall_time_s = now_s() - wall0;
    S->sum.real_time_factor = S->sum.wall_time_s > 0 ? S->sum.sim_time_s / S->sum.wall_time_s : 0;
    S->sum.distance_m = s_last_m - s_first_m;
    return rc;
}

const dyn_sim_summary *dyn_sim_get_summary(const dyn_sim *S) { return &S->sum; }
const dyn_sim_sample *dyn_sim_samples(const dyn_sim *S, size_t *n)
{
    if (n) *n = S->nsamp;
    return S->samples;
}
const dyn_sim_patch *dyn_sim_patches(const dyn_sim *S, size_t *n)
{
    if (n) *n = S->npat;
    return S->patches;
}
const dyn_track_model *dyn_sim_track(const dyn_sim *S) { return S->track; }
size_t dyn_sim_n_states(const dyn_sim *S) { return (size_t)S->N; }
const char *dyn_sim_state_name(const dyn_sim *S, size_t i) { return i < (size_t)S->N ? S->names[i] : ""; }
