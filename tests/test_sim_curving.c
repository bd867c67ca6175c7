/* (b) Steady curving on a canted curve at constant speed (R = 1000 m, cant 80 mm, 100 km/h, no flange
 * contact): the sum of the lateral wheel-rail forces on the vehicle balances the uncompensated
 * centrifugal force m (v^2/R - g h/s) within 3 %, and the outer-minus-inner wheel load difference
 * matches the roll-moment balance of the vehicle within 5 % (body forces at the CoGs, rail forces at
 * the contact points, gyroscopic moment of the wheelsets; details below). Both normal contact laws
 * (the zones' and the strip law, dyn/sim.h): the balances are conservation laws, whatever the law. */
#include "test_sim_util.h"
#include "testing.h"

static void run_case(dyn_normal_law law)
{
    printf("normal law: %s\n", law == DYN_NORMAL_STRIPS ? "strips" : "zones");
    dyn_profile *w = NULL, *r = NULL;
    CHECK_OK(dyn_profile_builtin(&w, "s1002", 0.5, 0));
    CHECK_OK(dyn_profile_builtin(&r, "60e1", 0.5, 0));
    const double R = 1000.0, h = 80.0, v_kmh = 100.0, s_base = 1500.0, g = 9.81;
    ts_track T;
    ts_curve_track(&T, r, 60.0, 60.0, R, h, 250.0);
    dyn_vehicle v;
    dyn_vehicle_init_metro(&v);
    v.wheel_default = w;
    v.secondary.dir[1].k = 20000.0, v.secondary.dir[2].k = 20000.0, v.secondary.dir[2].c = 50;
    v.primary.dir[2].k = 20000.0;
    v.resistance.enabled = 0;
    dyn_sim_options o = DYN_SIM_OPTIONS_INIT;
    o.v_kmh = v_kmh;
    o.s_start_m = 20.0;
    o.s_end_m = 300.0;
    o.ds_out_m = 0.5;
    o.normal_law = law;
    dyn_sim *S = NULL;
    CHECK_OK(dyn_sim_create(&S, &v, &T.track, &o));
    if (!S) return;
    CHECK_OK(dyn_sim_run(S, NULL, NULL));
    size_t n;
    const dyn_sim_sample *sm = dyn_sim_samples(S, &n);
    double sumY = 0, dQ = 0;
    int cnt = 0;
    for (size_t k = 0; k < n; k++) {
        if (sm[k].s_m < 240 || sm[k].s_m > 290) continue; /* last 50 m of the curve, all wheelsets inside */
        double sy = 0, dq = 0;
        for (int i = 0; i < 4; i++) {
            sy += sm[k].ws[i].sumY_N;
            dq += sm[k].ws[i].w[0].Q_N - sm[k].ws[i].w[1].Q_N; /* right-hand curve: left = outer */
        }
        sumY += sy, dQ += dq, cnt++;
    }
    sumY /= cnt, dQ /= cnt;
    double vm = v_kmh / 3.6, a = vm * vm / R - g * h / s_base;
    double M = dyn_vehicle_total_mass(&v);
    double Fref = M * a;
    /* the rails push the vehicle toward the curve centre (+y): the vehicle pushes the track to -y */
    printf("sum of lateral forces on the track %.1f N, uncompensated centrifugal force %.1f N (%.2f %%)\n", -sumY, Fref,
           100 * (-sumY / Fref - 1));
    CHECK_NEAR(-sumY, Fref, 0.03 * fabs(Fref));
    /* Wheel-load difference against the roll-moment balance of the whole vehicle in steady curving
     * (a conservation law; all moments about the carbody frame's x axis at rail level, x forward,
     * y right, z down): the body forces m (g sin c - V^2 k cos c) laterally at the CoG heights and
     * m (g cos c + V^2 k sin c) vertically at the CoGs' lateral positions, and the rail forces at the
     * contact points, balance the gyroscopic moment of the wheelsets' spin, sum Is W V k. Positions
     * in another body's frame are moved into the carbody frame by the versine k dx^2 / 2 of the centre
     * line (dx the longitudinal offset). The "simple" reference, a (sum m h) / 750 mm, assumes contact
     * points at +-750 mm, bodies on the centre line and no gyroscopic moment; its difference is printed
     * with those three parts. */
    const double kc = 1.0 / (R * 1000.0), Vmm = v_kmh / 3.6 * 1000.0, c = asin(h / s_base), gmm = g * 1000.0;
    const double gl = gmm * sin(c) - Vmm * Vmm * kc * cos(c), gv = gmm * cos(c) + Vmm * Vmm * kc * sin(c);
    const double A = v.bogie_pivot_half_mm, bw = v.half_wheelbase_mm;
    const double xws[4] = {A + bw, A - bw, -A + bw, -A - bw}, xbog[2] = {A, -A};
    const double m_car = v.carbody.mass_kg / 1000, m_bog = v.bogie.mass_kg / 1000;
    const double m_ws = (v.wheelset.mass_kg + v.gear_mass_kg) / 1000;
    const double Is = (v.wheelset_spin_inertia > 0 ? v.wheelset_spin_inertia : v.wheelset.Iyy) * 1000.0; /* N mm s^2 */
    size_t np = 0;
    const dyn_sim_patch *pp = dyn_sim_patches(S, &np);
    double res = 0, m_lat = 0, m_off = 0, m_arm = 0, m_vers = 0, gyro = 0;
    int nres = 0;
    for (size_t k = 0; k < n; k++) {
        if (sm[k].s_m < 240 || sm[k].s_m > 290) continue;
        double lat = (m_car * v.carbody.h_cog_mm + 2 * m_bog * v.bogie.h_cog_mm + 4 * m_ws * v.r0_mm) * gl;
        /* the bodies' displacements in their own frames, and the versine parts apart */
        double off = m_car * sm[k].carbody_y_mm * gv, vers = 0;
        for (int j = 0; j < 2; j++) off += m_bog * sm[k].bogie_y_mm[j] * gv, vers += m_bog * 0.5 * kc * xbog[j] * xbog[j] * gv;
        for (int i = 0; i < 4; i++) off += m_ws * sm[k].ws[i].y_mm * gv, vers += m_ws * 0.5 * kc * xws[i] * xws[i] * gv;
        double cont = 0, arm = 0, vers_b = vers;
        for (size_t q = 0; q < np; q++) {
            if (pp[q].t_s != sm[k].t_s) continue;
            const dyn_patch *p = &pp[q].patch;
            double vw = 0.5 * kc * xws[pp[q].wheelset] * xws[pp[q].wheelset], y = p->geo.y_track + vw;
            cont -= y * p->f_rail[2] - p->geo.z_track * p->f_rail[1]; /* the rail's force on the wheel is -f_rail */
            /* what the contact moment differs by from loads at +-750 mm: the arms' deviation */
            arm -= (p->geo.y_track - (pp[q].side ? 750.0 : -750.0)) * p->f_rail[2] - p->geo.z_track * p->f_rail[1];
            vers -= vw * p->f_rail[2];
        }
        double gy = 0;
        for (int i = 0; i < 4; i++) gy += Is * (Vmm / v.r0_mm) * Vmm * kc;
        res += lat + off + vers_b + cont - gy, m_lat += lat, m_off += off, m_arm += arm, m_vers += vers, gyro += gy, nres++;
    }
    res /= nres, m_lat /= nres, m_off /= nres, m_arm /= nres, m_vers /= nres, gyro /= nres;
    double dQref = -m_lat / 750.0; /* the simple reference */
    /* 750 dQ = -lat - off - arm - versine + gyro + residual */
    printf("outer - inner wheel loads %.1f N; simple moment balance a sum(m h) / 750 mm %.1f N (%+.1f %%); the "
           "difference: contact arms other than 750 mm %+.1f N, CoGs off their supports' centre lines (own displacement "
           "and versine) %+.1f N, gyroscopic %+.1f N\n",
           dQ, dQref, 100 * (dQ / dQref - 1), -m_arm / 750.0, -(m_off + m_vers) / 750.0, gyro / 750.0);
    printf("roll-moment balance residual %.1f N m = %.1f N of load difference (%.2f %% of it)\n", res / 1000, res / 750.0,
           100 * res / 750.0 / dQ);
    CHECK(nres > 10);
    CHECK_MSG(fabs(res / 750.0) <= 0.05 * dQ, "load difference %.1f N off the moment balance by %.1f N", dQ, res / 750.0);
    CHECK(isfinite(dQ) && dQ > 0); /* the outer wheels carry more */
    const dyn_sim_summary *su = dyn_sim_get_summary(S);
    printf("sim %.1f s, wall %.2f s, RTF %.0f, steps %ld\n", su->sim_time_s, su->wall_time_s, su->real_time_factor, su->n_steps);
    dyn_sim_free(S);
    dyn_profile_free(w), dyn_profile_free(r);
}

int main(void)
{
    gsl_set_error_handler_off();
    run_case(DYN_NORMAL_ZONES);
    run_case(DYN_NORMAL_STRIPS);
    TEST_MAIN_END();
}
