/* test_bound.c — core/bound (method.md §4-8, §10) against independent
 * references: closed-form limits, an RK4 integration of the 2-DOF system,
 * an RK4 SDOF for the spectrum peak, hand sums of the combination rules,
 * pair.h evaluated directly, dense LAPACK static solutions and the sample
 * problem's exact coupled transient (core/sample.h). */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "bound.h"
#include "check.h"
#include "lapack.h"
#include "massive.h"
#include "pair.h"
#include "sample.h"
#include "srs.h"
#include "transient.h"
#include "stick.h"

#ifndef M_PI
#define M_PI 3.14159265358979323846
#endif
#define TWO_PI (2 * M_PI)
#define E_NUM 2.71828182845904523536

/* ---- independent references -------------------------------------------- */

/* Free decay of an SDOF (w, xi) from x(0) = 0, x'(0) = v0: acceleration. */
static double decay_acc(double w, double xi, double v0, double t)
{
    double wd = w * sqrt(1 - xi * xi), g = exp(-xi * w * t);
    double x = v0 * g * sin(wd * t) / wd;
    double v = v0 * g * (cos(wd * t) - xi * w / wd * sin(wd * t));
    return -2 * xi * w * v - w * w * x;
}

/* RK4 of the [B-1] 2-DOF system (dimensional), x1'(0) = v0; peak |x2|
 * with a parabola through the three samples around the largest. */
static double rk4_two_dof(double w1, double xi1, double w2, double xi2,
                          double mu, double v0, double tend, double h)
{
    double y[4] = {0, 0, v0, 0}, best = 0;
    double prev2 = 0, prev1 = 0;
    long n = (long)(tend / h);
    for (long k = 0; k < n; k++) {
        double ks[4][4], yt[4];
        for (int st = 0; st < 4; st++) {
            double c = st == 0 ? 0 : (st == 3 ? 1 : 0.5);
            for (int j = 0; j < 4; j++)
                yt[j] = y[j] + (st ? c * h * ks[st - 1][j] : 0);
            double f1 = -2 * xi1 * w1 * yt[2] - w1 * w1 * yt[0];
            double f2 = -2 * mu * xi2 * w2 * yt[3] - mu * w2 * w2 * yt[1];
            ks[st][0] = yt[2];
            ks[st][1] = yt[3];
            ks[st][2] = f1 - f2;                 /* M^-1 = [1 -1; -1 (1+mu)/mu] */
            ks[st][3] = -f1 + (1 + mu) / mu * f2;
        }
        for (int j = 0; j < 4; j++)
            y[j] += h / 6 * (ks[0][j] + 2 * ks[1][j] + 2 * ks[2][j] + ks[3][j]);
        double a = fabs(y[1]);
        if (prev1 >= prev2 && prev1 >= a && prev1 > 0) { /* local max at k-1 */
            double den = prev2 - 2 * prev1 + a;
            double pk = den != 0 ? prev1 - (prev2 - a) * (prev2 - a) / (8 * den)
                                 : prev1;
            best = fmax(best, pk);
        }
        prev2 = prev1;
        prev1 = a;
    }
    return best;
}

/* RK4 SDOF under piecewise-linear base acceleration: max |z| at samples
 * (the SRS definition), sub substeps per sample. */
static double rk4_sdof_peak(const double *a, long nt, double dt, double w,
                            double xi, int sub)
{
    double z = 0, v = 0, best = 0, h = dt / sub;
    for (long k = 0; k + 1 < nt; k++) {
        for (int j = 0; j < sub; j++) {
            double t0 = j * h;
#define ACC(t) (a[k] + (a[k + 1] - a[k]) * (t) / dt)
#define F(zz, vv, t) (-ACC(t) - 2 * xi * w * (vv) - w * w * (zz))
            double k1z = v, k1v = F(z, v, t0);
            double k2z = v + 0.5 * h * k1v, k2v = F(z + 0.5 * h * k1z, v + 0.5 * h * k1v, t0 + 0.5 * h);
            double k3z = v + 0.5 * h * k2v, k3v = F(z + 0.5 * h * k2z, v + 0.5 * h * k2v, t0 + 0.5 * h);
            double k4z = v + h * k3v, k4v = F(z + h * k3z, v + h * k3v, t0 + h);
#undef F
#undef ACC
            z += h / 6 * (k1z + 2 * k2z + 2 * k3z + k4z);
            v += h / 6 * (k1v + 2 * k2v + 2 * k3v + k4v);
        }
        best = fmax(best, fabs(z));
    }
    return best;
}

static double sum_sq(size_t n, const double *v)
{
    double s = 0;
    for (size_t k = 0; k < n; k++)
        s += v[k] * v[k];
    return s;
}

static double hand_comb(int rule, int n, const double *q, const double *w,
                        const int32_t *rig)
{
    double s = 0, qs = 0;
    for (int k = 0; k < n; k++) {
        if (rule == GM_COMB_ABS)
            s += fabs(q[k]);
        else if (rule == GM_COMB_RSS)
            s += q[k] * q[k];
        else if (rule == GM_COMB_WEIGHTED)
            s += (w[k] * q[k]) * (w[k] * q[k]);
        else if (rig[k])
            qs += fabs(q[k]);
        else
            s += q[k] * q[k];
    }
    return rule == GM_COMB_ABS ? s : qs + sqrt(s);
}

/* ---- 1. kernels ---------------------------------------------------------- */

static void test_kernels(void)
{
    const char *nl[] = {"VONMISES1", "von mises", "MAJOR2", "MINOR1",
                        "ANGLE1", "SMAXA", "SMINB", "MST", "MSC", "AMS",
                        "TMS", "MAX_SHEAR", "OCTAHEDRAL", "Principal 1",
                        "MARGIN", "OVM",
                        /* MSC HDF5 field names (CBAR, CBEAM, CROD stress) */
                        "MAXA", "MINA", "MAXB", "MINB", "MAX", "MIN", "MSA"};
    const char *lin[] = {"BM1A", "AF", "TRQ", "SX1", "TXY2", "FX", "QX",
                         "S1A", "AX", "TS1", "MXY", "F", "T1",
                         "X1A", "X4B", "XC", "A", "T"};
    const char *lab[] = {"GRID", "SD", "FD1", "FD2"};
    int ok = 1;
    for (size_t k = 0; k < sizeof nl / sizeof *nl; k++)
        ok &= bound_comp_nonlinear(nl[k]) == 1;
    CHECK(ok, "non-linear component names detected");
    ok = 1;
    for (size_t k = 0; k < sizeof lin / sizeof *lin; k++)
        ok &= bound_comp_nonlinear(lin[k]) == 0;
    CHECK(ok, "linear component names bounded");
    ok = 1;
    for (size_t k = 0; k < sizeof lab / sizeof *lab; k++)
        ok &= bound_comp_nonlinear(lab[k]) == 2;
    CHECK(ok, "label columns recognised");

    /* absolute rigid threshold: one very stiff mode does not turn a 0.5 Hz
     * elastic mode into a rigid one */
    double Om[5] = {0, 1e-4, TWO_PI * 0.005, TWO_PI * 0.5, TWO_PI * 1e5};
    int32_t rig[5];
    int32_t n = bound_rigid_detect(5, Om, GM_BOUND_RIGID_HZ, rig);
    CHECK(n == 3 && rig[2] && !rig[3] && !rig[4],
          "rigid modes by absolute 0.01 Hz threshold (%d)", n);

    double q[5] = {3, -4, 1, -2, 0.5}, w[5] = {1, 0.5, 2, 1, 0};
    int32_t rg[5] = {1, 0, 0, 1, 0};
    CHECK_REL(bound_combine(GM_COMB_ABS, 5, q, 1, NULL, NULL), 10.5, 1e-15,
              "ABS hand sum");
    CHECK_REL(bound_combine(GM_COMB_RSS, 5, q, 1, NULL, NULL),
              sqrt(9 + 16 + 1 + 4 + 0.25), 1e-15, "RSS hand sum");
    CHECK_REL(bound_combine(GM_COMB_WEIGHTED, 5, q, 1, w, NULL),
              sqrt(9 + 4 + 4 + 4), 1e-15, "weighted hand sum");
    CHECK_REL(bound_combine(GM_COMB_QSRSS, 5, q, 1, NULL, rg),
              5 + sqrt(16 + 1 + 0.25), 1e-15, "QS+RSS hand sum");

    double f1[3] = {1, 10, 100}, f2[2] = {0, 50}, W[6] = {1, 2, 3, 4, 5, 6};
    gm_bound_weight wt = {0, 3, 2, f1, f2, W, 0};
    double v;
    gm_err e;
    gm_err_clear(&e);
    int st = bound_weight_eval(&wt, 55, 25, &v, &e);
    /* f1 = 55: t = 0.5 between 10 and 100; f2 = 25: u = 0.5 */
    CHECK(st == 0, "weight eval (%s)", e.msg);
    CHECK_REL(v, 0.25 * (2 + 3 + 5 + 6), 1e-15, "bilinear weight");
    st = bound_weight_eval(&wt, 150, 25, &v, &e);
    CHECK(st == GMSS_E_ARG && strstr(e.msg, "outside"),
          "weight table not covering 150 Hz: %s", e.msg);
}

/* ---- 2. mu -> 0, R = 1 limit and v0 [R-29] ------------------------------ */

static void test_limit(void)
{
    double f = 5, W = TWO_PI * f, xi = 0.02, dt = 1.0 / (f * 200);
    long nt = (long)(14 / (xi * W) / dt);
    double *a = malloc((size_t)nt * sizeof *a);
    for (long k = 0; k < nt; k++)
        a[k] = decay_acc(W, xi, 1.0, k * dt);
    double Psi = 1, msi = 1e-4, Mii = msi * msi; /* M_res = 0, M_l = 0 */
    double om = W, xs = xi;
    gm_bound_lv lv = {0};
    lv.L = 1;
    lv.ni = 1;
    lv.Omega = &W;
    lv.xi = &xi;
    lv.Psi = &Psi;
    lv.nt = nt;
    lv.dt = dt;
    lv.Qdd = a;
    lv.ld_mode = nt;
    lv.ld_time = 1;
    gm_bound_sc sc = {0};
    sc.S = 1;
    sc.ni = 1;
    sc.omega = &om;
    sc.xi = &xs;
    sc.m_si = &msi;
    sc.M_ii = &Mii;
    gm_bound_opts o;
    bound_opts_default(&o);
    o.rigid_expected = 0;
    o.want_grids = o.want_members = 0;
    gm_bound_case cs = {GM_BFORM_PAPER, GM_TUNE_NONE, GM_COMB_RSS,
                        GM_COMB_RSS};
    gm_results r = {0};
    gm_bound_diag d;
    gm_err e;
    gm_err_clear(&e);
    int st = bound_run(&lv, &sc, 1, &cs, &o, &r, &d, &e);
    CHECK(st == 0, "limit case runs (%s)", e.msg);
    if (!st) {
        double v0 = d.v0[0];
        CHECK_REL(v0, 1.0, 3e-3, "v0 from the SRS peak recovers the "
                  "impulse velocity 1 (O(xi^2) limit)");
        CHECK_REL(v0 * d.omega1[0], E_NUM * (d.xi1[0] + xi) * d.A_peak[0],
                  1e-13, "[R-29]: omega1 v0 = e (xi1 + xi) A_peak");
        double Dmax = d.cd[0].Q_s[0] / msi / (d.omega1[0] * v0);
        CHECK_REL(Dmax, 1 / (E_NUM * om * om * (xi + xs)), 1e-3,
                  "mu -> 0, R = 1: D_max = 1/(e w^2 (xi1 + xi2))");
        CHECK(r.nset == 1 && r.set[0].ngridres == 0, "one result set");
    }
    bound_diag_free(&d);
    gm_results_free(&r);
    free(a);
}

/* ---- 3. exact form = RK4 of the 2-DOF system ---------------------------- */

static void test_rk4(void)
{
    double fl = 1.1, W = TWO_PI * fl, xil = 0.04, dt = 0.005;
    long nt = (long)(30.0 / dt);
    double *a = malloc((size_t)nt * sizeof *a);
    for (long k = 0; k < nt; k++)
        a[k] = 0.7 * decay_acc(W, xil, 1.0, k * dt);
    /* ni = 1: M_res = M_ii - m_si^2 = 0.01, M0 = 0.21 -> 1 + M_l = 0.8 */
    double Psi = 1, msi = 0.2, Mii = 0.05, M0 = 0.21;
    double om = TWO_PI * 1.1 / sqrt(0.8) / 0.9, xs = 0.05; /* R = 0.9 */
    gm_bound_lv lv = {0};
    lv.L = 1;
    lv.ni = 1;
    lv.Omega = &W;
    lv.xi = &xil;
    lv.Psi = &Psi;
    lv.M0 = &M0;
    lv.nt = nt;
    lv.dt = dt;
    lv.Qdd = a;
    lv.ld_mode = nt;
    lv.ld_time = 1;
    gm_bound_sc sc = {0};
    sc.S = 1;
    sc.ni = 1;
    sc.omega = &om;
    sc.xi = &xs;
    sc.m_si = &msi;
    sc.M_ii = &Mii;
    gm_bound_opts o;
    bound_opts_default(&o);
    o.rigid_expected = 0;
    o.want_grids = o.want_members = 0;
    gm_bound_case cs = {GM_BFORM_EXACT, GM_TUNE_NONE, GM_COMB_ABS,
                        GM_COMB_ABS};
    gm_results r = {0};
    gm_bound_diag d;
    gm_err e;
    gm_err_clear(&e);
    int st = bound_run(&lv, &sc, 1, &cs, &o, &r, &d, &e);
    CHECK(st == 0, "2-DOF case runs (%s)", e.msg);
    if (!st) {
        double opM = 1 + (Mii - msi * msi - M0), msl = msi * msi;
        CHECK_REL(d.one_plus_Ml[0], opM, 1e-14, "1 + M_l = %.3f", opM);
        double w1 = W / sqrt(opM), x1 = xil / sqrt(opM), mu = msl / opM;
        double v0 = d.v0[0];
        double T = TWO_PI / om;
        double pk = rk4_two_dof(w1, x1, om, xs, mu, v0, 60 * T, T / 2000);
        double Qref = sqrt(msl) / opM * pk;
        CHECK_REL(d.cd[0].Q_s[0], Qref, 1e-6, "exact-form Q_sl = RK4 peak "
                  "of the 2-DOF system (R 0.9, mu %.3f)", mu);
        /* the v0 spectrum peak against an RK4 SDOF at its frequency */
        double wp = TWO_PI * d.f_peak_hz[0];
        double zpk = rk4_sdof_peak(a, nt, dt, wp, xs, 20);
        CHECK_REL(d.A_peak[0], wp * wp * zpk, 1e-6,
                  "A_peak = w^2 max|z| of an RK4 SDOF at %.4f Hz",
                  d.f_peak_hz[0]);
        /* a neighbouring frequency does not exceed the refined peak */
        double z2 = rk4_sdof_peak(a, nt, dt, wp * 1.002, xs, 20);
        CHECK(wp * wp * 1.002 * 1.002 * z2 <= d.A_peak[0] * (1 + 1e-6),
              "refined peak is a maximum");
    }
    bound_diag_free(&d);
    gm_results_free(&r);
    free(a);
}

/* ---- 4. synthetic problem: combinations, tuning, responses ------------- */

#define SL_L 5
#define SL_S 3

typedef struct synth {
    double Om[SL_L], xil[SL_L], Psi[SL_L], M0;
    double om[SL_S], xs[SL_S], msi[SL_S], Mii;
    long nt;
    double dt;
    double *a;
    gm_modeset ms;
    gm_bound_lv lv;
    gm_bound_sc sc;
} synth;

static void synth_build(synth *z)
{
    memset(z, 0, sizeof *z);
    double fl[SL_L] = {0, 3, 5, 8, 13}, ps[SL_L] = {1.0, 0.6, -0.4, 0.3, 0.2};
    double fs[SL_S] = {4, 7.5, 12}, ms[SL_S] = {0.5, 0.3, 0.2};
    for (int l = 0; l < SL_L; l++) {
        z->Om[l] = TWO_PI * fl[l];
        z->xil[l] = 0.02;
        z->Psi[l] = ps[l];
    }
    for (int s = 0; s < SL_S; s++) {
        z->om[s] = TWO_PI * fs[s];
        z->xs[s] = 0.02;
        z->msi[s] = ms[s];
    }
    z->Mii = 1.0;
    z->M0 = 0.5;
    z->dt = 0.002;
    z->nt = 3000;
    z->a = calloc((size_t)z->nt * SL_L, sizeof *z->a);
    for (long k = 0; k < z->nt; k++) { /* time-major: a[l + L k] */
        double t = k * z->dt;
        z->a[0 + SL_L * k] = t < 0.1 ? t / 0.1 : 1.0; /* thrust-like step */
        for (int l = 1; l < SL_L; l++)
            z->a[l + SL_L * k] = (1.0 + l) * decay_acc(z->Om[l], 0.02, 1, t) +
                                 0.3 * sin(TWO_PI * 4.2 * t) * (t < 2);
    }
    z->lv.L = SL_L;
    z->lv.ni = 1;
    z->lv.Omega = z->Om;
    z->lv.xi = z->xil;
    z->lv.Psi = z->Psi;
    z->lv.M0 = &z->M0;
    z->lv.nt = z->nt;
    z->lv.dt = z->dt;
    z->lv.Qdd = z->a;
    z->lv.ld_mode = 1;
    z->lv.ld_time = SL_L;
    /* modeset: 2 points, 1 element block with a label, a force and a
     * von Mises column */
    gm_modeset *m = &z->ms;
    m->nmode = SL_S;
    m->mode = calloc(SL_S, sizeof *m->mode);
    m->npoint = 2;
    m->point = calloc(2, sizeof *m->point);
    m->point[0] = (gm_point){10, GM_POINT_GRID, 0};
    m->point[1] = (gm_point){20, GM_POINT_GRID, 0};
    m->shape = calloc((size_t)SL_S * 2 * 6, sizeof *m->shape);
    for (int s = 0; s < SL_S; s++)
        for (int k = 0; k < 12; k++)
            m->shape[s * 12 + k] = sin(1.0 + s + 0.7 * k);
    m->nelemres = 1;
    m->elemres = calloc(1, sizeof *m->elemres);
    gm_elemres *r = &m->elemres[0];
    snprintf(r->table, sizeof r->table, "OES1X1");
    snprintf(r->etype, sizeof r->etype, "CQUAD4");
    r->kind = GM_RES_STRESS;
    r->ncomp = 3;
    r->comp = calloc(3, sizeof *r->comp);
    snprintf(r->comp[0], GM_NAME_MAX, "GRID");
    snprintf(r->comp[1], GM_NAME_MAX, "SX1");
    snprintf(r->comp[2], GM_NAME_MAX, "VONMISES1");
    r->nitem = 2;
    r->eid = calloc(2, sizeof *r->eid);
    r->sub = calloc(2, sizeof *r->sub);
    r->eid[0] = 7;
    r->eid[1] = 8;
    r->nmode = SL_S;
    r->value = calloc((size_t)SL_S * 6, sizeof *r->value);
    for (int s = 0; s < SL_S; s++)
        for (int it = 0; it < 2; it++) {
            r->value[(s * 2 + it) * 3 + 0] = 100 + it;
            r->value[(s * 2 + it) * 3 + 1] = cos(2.0 * s + it) * 1e3;
            r->value[(s * 2 + it) * 3 + 2] = 5e2;
        }
    z->sc.S = SL_S;
    z->sc.ni = 1;
    z->sc.omega = z->om;
    z->sc.xi = z->xs;
    z->sc.m_si = z->msi;
    z->sc.M_ii = &z->Mii;
    z->sc.modes = m;
}

static void synth_free(synth *z)
{
    free(z->a);
    gm_modeset_free(&z->ms);
}

static double rel_disp_srs(const double *a, long nt, double dt, long lda,
                           int l, double f_hz, double xi)
{
    double *b = malloc((size_t)nt * sizeof *b), D = -1;
    for (long k = 0; k < nt; k++)
        b[k] = a[l + lda * k];
    gm_err e;
    gm_srs(b, nt, dt, gm_srs_default_pad(f_hz, dt), &f_hz, 1, xi,
           GM_SRS_RELDISP, &D, NULL, NULL, NULL, NULL, &e);
    free(b);
    return D;
}

static void test_synthetic(void)
{
    synth z;
    synth_build(&z);
    gm_bound_opts o;
    bound_opts_default(&o);
    double f1[2] = {0, 20}, f2[2] = {0, 20}, W2[4] = {1, 0.5, 0.8, 0.2};
    double W1[2] = {1.0, 0.6};
    o.w_lv = (gm_bound_weight){0, 2, 2, f1, f2, W2, 0};
    o.w_sc = (gm_bound_weight){0, 2, 0, f1, NULL, W1, 0};
    o.tune_step = 0.01;
    o.max_threads = 2;
    o.event = "SYNTH";
    gm_bound_case cs[] = {
        {GM_BFORM_PAPER, GM_TUNE_NONE, GM_COMB_ABS, GM_COMB_ABS},
        {GM_BFORM_PAPER, GM_TUNE_NONE, GM_COMB_RSS, GM_COMB_RSS},
        {GM_BFORM_PAPER, GM_TUNE_NONE, GM_COMB_QSRSS, GM_COMB_WEIGHTED},
        {GM_BFORM_PAPER, GM_TUNE_NONE, GM_COMB_WEIGHTED, GM_COMB_RSS},
        {GM_BFORM_PAPER, GM_TUNE_GLOBAL, GM_COMB_RSS, GM_COMB_RSS},
        {GM_BFORM_EXACT, GM_TUNE_LOCAL, GM_COMB_RSS, GM_COMB_ABS},
        {GM_BFORM_SRS_COUPLED, GM_TUNE_NONE, GM_COMB_RSS, GM_COMB_RSS},
        {GM_BFORM_SRS_COUPLED, GM_TUNE_GLOBAL, GM_COMB_RSS, GM_COMB_RSS},
    };
    int nc = (int)(sizeof cs / sizeof *cs);
    gm_results r = {0};
    gm_bound_diag d;
    gm_err e;
    gm_err_clear(&e);
    int st = bound_run(&z.lv, &z.sc, nc, cs, &o, &r, &d, &e);
    CHECK(st == 0, "synthetic: %d cases run (%s)", nc, e.msg);
    if (st) {
        synth_free(&z);
        return;
    }
    CHECK(d.nrigid == 1 && d.is_rigid[0], "one rigid LV mode");
    double Mres = z.Mii;
    for (int s = 0; s < SL_S; s++)
        Mres -= z.msi[s] * z.msi[s];
    CHECK_REL(d.M_res[0], Mres, 1e-14, "M_res [R-7]");

    /* pairs against pair.h directly (params derived independently) */
    double maxrel = 0, maxrig = 0;
    for (int s = 0; s < SL_S; s++)
        for (int l = 0; l < SL_L; l++) {
            double got = d.cd[1].Q_sl[s + SL_S * l], want;
            if (l == 0) {
                double D = rel_disp_srs(z.a, z.nt, z.dt, SL_L, 0,
                                        z.om[s] / TWO_PI, z.xs[s]);
                want = fabs(z.Psi[0] * z.msi[s]) * D;
                maxrig = fmax(maxrig, fabs(got - want) / want);
                continue;
            }
            gm_pair_params p;
            pair_params_derive(z.Om[l], z.xil[l], 1, &z.Psi[l], &Mres, &z.M0,
                               &z.msi[s], z.om[s], z.xs[s], &p, &e);
            pair_q_sl(&p, d.v0[l], GM_PAIR_PAPER, &want, &e);
            maxrel = fmax(maxrel, fabs(got - want) / want);
        }
    CHECK(maxrel < 1e-12, "paper pairs = pair_q_sl with v0 (%.2e)", maxrel);
    CHECK(maxrig < 1e-12, "rigid pairs = sqrt(m_sl) D_l(omega_s) [R-D] "
          "(%.2e)", maxrig);

    /* Q_s by every rule vs hand sums of Q_sl */
    int32_t rig[SL_L] = {1, 0, 0, 0, 0};
    double worst = 0;
    for (int c = 0; c < nc; c++)
        for (int s = 0; s < SL_S; s++) {
            double q[SL_L], w[SL_L];
            for (int l = 0; l < SL_L; l++) {
                q[l] = d.cd[c].Q_sl[s + SL_S * l];
                double fl = 0;
                if (l) {
                    double a = d.cd[c].alpha;
                    if (d.cd[c].local_l && d.cd[c].local_l[s] == l)
                        a = z.om[s] / d.omega1[l];
                    fl = a * d.omega1[l] / TWO_PI;
                }
                double fs = z.om[s] / TWO_PI;
                double t = fs / 20, u = fl / 20;
                w[l] = (1 - t) * (1 - u) * 1 + t * (1 - u) * 0.5 +
                       (1 - t) * u * 0.8 + t * u * 0.2;
            }
            double want = hand_comb(cs[c].lv_rule, SL_L, q, w, rig);
            worst = fmax(worst, fabs(d.cd[c].Q_s[s] - want) / want);
        }
    CHECK(worst < 1e-13, "Q_s = hand ABS/RSS/QS+RSS/weighted sums (%.2e)",
          worst);

    /* global tuning: curve maximum, design alpha, pairs at alpha */
    gm_bound_case_diag *g = &d.cd[4];
    int kb = 0;
    for (int k = 1; k < g->ncurve; k++)
        if (g->curve_qbar[k] > g->curve_qbar[kb])
            kb = k;
    CHECK(g->ncurve == 21 && fabs(g->curve_alpha[kb] - g->alpha) < 1e-15,
          "global tuning: 21 steps, design alpha %.3f at the curve maximum",
          g->alpha);
    CHECK_REL(sqrt(sum_sq(SL_S * SL_L, g->Q_sl)),
              g->curve_qbar[kb], 1e-14, "Qbar(alpha*) = sqrt(sum Q_sl^2)");
    {
        int s = 1, l = 2;
        gm_pair_params p;
        double want;
        pair_params_derive(g->alpha * z.Om[l], z.xil[l], 1, &z.Psi[l], &Mres,
                           &z.M0, &z.msi[s], z.om[s], z.xs[s], &p, &e);
        pair_q_sl(&p, d.w1v0[l] / p.omega1, GM_PAIR_PAPER, &want, &e);
        CHECK_REL(g->Q_sl[s + SL_S * l], want, 1e-12,
                  "tuned pair at alpha* with omega1 v0 held");
    }
    /* local tuning: the chosen pair at R = 1 */
    gm_bound_case_diag *lc = &d.cd[5];
    int nloc = 0;
    for (int s = 0; s < SL_S; s++) {
        int l = lc->local_l[s];
        if (l < 0)
            continue;
        nloc++;
        gm_pair_params p;
        double want;
        pair_params_derive(z.Om[l], z.xil[l], 1, &z.Psi[l], &Mres, &z.M0,
                           &z.msi[s], z.om[s], z.xs[s], &p, &e);
        CHECK(fabs(p.R - 1) <= 0.10, "local pick within 10 %% (R %.3f)", p.R);
        p.omega1 = p.omega2;
        p.R = 1;
        pair_q_sl(&p, d.w1v0[l] / p.omega1, GM_PAIR_EXACT, &want, &e);
        CHECK_REL(lc->Q_sl[s + SL_S * l], want, 1e-12,
                  "local tuning: pair (s %d, l %d) at R = 1", s + 1, l + 1);
    }
    CHECK(nloc >= 1, "local tuning found %d near pairs", nloc);
    /* srs-coupled, untuned and tuned */
    {
        int s = 0, l = 1;
        gm_pair_params p;
        double C, D;
        pair_params_derive(z.Om[l], z.xil[l], 1, &z.Psi[l], &Mres, &z.M0,
                           &z.msi[s], z.om[s], z.xs[s], &p, &e);
        pair_coupling_factor(p.R, p.mu, p.xi1, p.xi2, &C, &e);
        D = rel_disp_srs(z.a, z.nt, z.dt, SL_L, l, z.om[s] / TWO_PI, z.xs[s]);
        CHECK_REL(d.cd[6].Q_sl[s + SL_S * l], sqrt(p.m_sl) * D * C, 1e-12,
                  "srs-coupled pair = sqrt(m_sl) D_l(omega_s) C_sl");
        double al = d.cd[7].alpha;
        pair_coupling_factor(al * p.R, p.mu, p.xi1, p.xi2, &C, &e);
        D = rel_disp_srs(z.a, z.nt, z.dt, SL_L, l, z.om[s] / TWO_PI / al,
                         z.xs[s]) / (al * al);
        CHECK_REL(d.cd[7].Q_sl[s + SL_S * l], sqrt(p.m_sl) * D * C, 1e-12,
                  "srs-coupled tuned pair (alpha %.3f): time-scaled "
                  "spectrum", al);
    }

    /* responses vs hand sums */
    CHECK(r.nset == nc, "one result set per case (%d)", r.nset);
    int distinct = 1;
    for (int a = 0; a < r.nset; a++)
        for (int b = a + 1; b < r.nset; b++)
            distinct &= strcmp(r.set[a].subtitle, r.set[b].subtitle) != 0;
    CHECK(distinct, "subtitles tell the cases apart (%s | %s)",
          r.set[0].subtitle, r.set[4].subtitle);
    CHECK(r.set[0].subcase == 1 && r.set[nc - 1].subcase == nc &&
          strcmp(r.set[0].title, "GMSS BOUND SYNTH") == 0,
          "subcases and title");
    double wr = 0;
    int nanok = 1, labok = 1;
    for (int c = 0; c < 3; c++) {
        const gm_resultset *rs = &r.set[c];
        int ok = rs->ngridres == 2 &&
                 rs->gridres[0].quantity == GM_QTY_DISPLACEMENT &&
                 rs->gridres[1].quantity == GM_QTY_ACCELERATION &&
                 rs->nelemres == 1 && rs->elemres[0].nmode == 1;
        CHECK(ok, "case %d: displacement + acceleration + element bounds", c);
        if (!ok)
            continue;
        double q[SL_S], qa[SL_S], qf[SL_S];
        for (int p = 0; p < 2; p++)
            for (int k = 0; k < 6; k++) {
                for (int s = 0; s < SL_S; s++) {
                    double W = c == 2 ? 1.0 - 0.4 * (z.om[s] / TWO_PI) / 20
                                      : 1.0;
                    double ph = z.ms.shape[s * 12 + p * 6 + k];
                    q[s] = W * ph * d.cd[c].Q_s[s];
                    qa[s] = q[s] * z.om[s] * z.om[s];
                }
                int rule = cs[c].sc_rule == GM_COMB_ABS ? GM_COMB_ABS
                                                        : GM_COMB_RSS;
                double dw = hand_comb(rule, SL_S, q, NULL, NULL);
                double aw = hand_comb(rule, SL_S, qa, NULL, NULL);
                wr = fmax(wr, fabs(rs->gridres[0].value[p * 6 + k] - dw) / dw);
                wr = fmax(wr, fabs(rs->gridres[1].value[p * 6 + k] - aw) / aw);
            }
        const gm_elemres *er = &rs->elemres[0];
        for (int it = 0; it < 2; it++) {
            for (int s = 0; s < SL_S; s++) {
                double W = c == 2 ? 1.0 - 0.4 * (z.om[s] / TWO_PI) / 20 : 1.0;
                qf[s] = W * z.ms.elemres[0].value[(s * 2 + it) * 3 + 1] *
                        d.cd[c].Q_s[s];
            }
            int rule = cs[c].sc_rule == GM_COMB_ABS ? GM_COMB_ABS
                                                    : GM_COMB_RSS;
            double fw = hand_comb(rule, SL_S, qf, NULL, NULL);
            wr = fmax(wr, fabs(er->value[it * 3 + 1] - fw) / fw);
            nanok &= isnan(er->value[it * 3 + 2]);
            labok &= er->value[it * 3 + 0] == 100 + it && er->eid[it] == 7 + it;
        }
    }
    CHECK(wr < 1e-13, "displacement, acceleration, member bounds = hand "
          "sums ABS/RSS/weighted (%.2e)", wr);
    CHECK(nanok, "von Mises column gets no bound (NaN)");
    CHECK(labok, "label column and element ids copied");
    CHECK(d.nskipped == 1 && strcmp(d.skipped[0], "CQUAD4 VONMISES1") == 0,
          "diagnostics list the skipped component (%s)",
          d.nskipped ? d.skipped[0] : "-");
    CHECK(d.cd[1].dom_l[0] >= 0 && d.cd[1].dom_frac[0] > 0 &&
          d.cd[1].dom_frac[0] <= 1, "dominant pair of mode 1: LV mode %d "
          "(%.0f %%)", d.cd[1].dom_l[0] + 1, 100 * d.cd[1].dom_frac[0]);

    /* thread count does not change the numbers */
    gm_results r1 = {0};
    gm_bound_diag d1;
    o.max_threads = 1;
    st = bound_run(&z.lv, &z.sc, nc, cs, &o, &r1, &d1, &e);
    int same = st == 0;
    for (int c = 0; same && c < nc; c++)
        for (int s = 0; s < SL_S; s++)
            same &= d1.cd[c].Q_s[s] == d.cd[c].Q_s[s];
    CHECK(same, "serial run gives identical Q_s");
    bound_diag_free(&d1);
    gm_results_free(&r1);
    bound_diag_free(&d);
    gm_results_free(&r);
    synth_free(&z);
}

/* ---- 3b. v0 routes and the frequency-ratio weighting ------------------- */

/* v0 = rigid (GM_V0_AT_OMEGA): omega1 v0l = e (xi1 + xi) A_l(Omega_l) with
 * A from an RK4 SDOF at Omega_l (no band search); v0 given by the caller
 * (GM_V0_GIVEN): the pair bound of the exact form equals the RK4 peak of
 * the 2-DOF system started with that v0. */
static void test_v0_routes(void)
{
    double fl = 1.1, W = TWO_PI * fl, xil = 0.04, dt = 0.005;
    long nt = (long)(30.0 / dt);
    double *a = malloc((size_t)nt * sizeof *a);
    for (long k = 0; k < nt; k++) /* off-resonance content: the band peak
                                     and the value at Omega differ */
        a[k] = 0.7 * decay_acc(W, xil, 1.0, k * dt) +
               0.4 * sin(TWO_PI * 1.4 * k * dt) * (k * dt < 8);
    double Psi = 1, msi = 0.2, Mii = 0.05, M0 = 0.21;
    double om = TWO_PI * 1.1 / sqrt(0.8) / 0.9, xs = 0.05;
    gm_bound_lv lv = {0};
    lv.L = 1;
    lv.ni = 1;
    lv.Omega = &W;
    lv.xi = &xil;
    lv.Psi = &Psi;
    lv.M0 = &M0;
    lv.nt = nt;
    lv.dt = dt;
    lv.Qdd = a;
    lv.ld_mode = nt;
    lv.ld_time = 1;
    gm_bound_sc sc = {0};
    sc.S = 1;
    sc.ni = 1;
    sc.omega = &om;
    sc.xi = &xs;
    sc.m_si = &msi;
    sc.M_ii = &Mii;
    gm_bound_opts o;
    bound_opts_default(&o);
    o.rigid_expected = 0;
    o.want_grids = o.want_members = 0;
    gm_bound_case cs = {GM_BFORM_EXACT, GM_TUNE_NONE, GM_COMB_ABS,
                        GM_COMB_ABS};
    double opM = 1 + (Mii - msi * msi - M0), msl = msi * msi;
    double w1 = W / sqrt(opM), x1 = xil / sqrt(opM), mu = msl / opM;
    double T = TWO_PI / om;
    gm_err e;
    gm_err_clear(&e);
    /* band peak (default) for comparison */
    gm_results r = {0};
    gm_bound_diag d;
    int st = bound_run(&lv, &sc, 1, &cs, &o, &r, &d, &e);
    double band = st ? NAN : d.w1v0[0];
    bound_diag_free(&d);
    gm_results_free(&r);
    o.v0_rule = GM_V0_AT_OMEGA;
    st = bound_run(&lv, &sc, 1, &cs, &o, &r, &d, &e);
    CHECK(st == 0, "v0 = rigid (SRS at Omega_l) runs (%s)", e.msg);
    if (!st) {
        double z = rk4_sdof_peak(a, nt, dt, W, xs, 20);
        double want = E_NUM * (x1 + xs) * W * W * z;
        CHECK_REL(d.w1v0[0], want, 1e-6, "v0 = rigid: omega1 v0l = e(xi1+xi) "
                  "A(Omega_l), A by an RK4 SDOF at %.3f Hz", fl);
        CHECK(d.w1v0[0] < band * (1 - 1e-3),
              "v0 = rigid is below the band peak here (%.4g < %.4g)",
              d.w1v0[0], band);
        double pk = rk4_two_dof(w1, x1, om, xs, mu, d.v0[0], 60 * T, T / 2000);
        CHECK_REL(d.cd[0].Q_s[0], sqrt(msl) / opM * pk, 1e-6,
                  "v0 = rigid: Q_sl = RK4 2-DOF peak with that v0");
    }
    bound_diag_free(&d);
    gm_results_free(&r);
    double given = 3.7;
    o.v0_rule = GM_V0_GIVEN;
    o.w1v0_given = &given;
    st = bound_run(&lv, &sc, 1, &cs, &o, &r, &d, &e);
    CHECK(st == 0, "v0 given runs (%s)", e.msg);
    if (!st) {
        CHECK_REL(d.v0[0], given / w1, 1e-14, "v0 given: v0l = (omega1 v0l)/"
                  "omega1");
        double pk = rk4_two_dof(w1, x1, om, xs, mu, given / w1, 60 * T,
                                T / 2000);
        CHECK_REL(d.cd[0].Q_s[0], sqrt(msl) / opM * pk, 1e-6,
                  "v0 given: Q_sl = RK4 2-DOF peak with that v0");
    }
    bound_diag_free(&d);
    gm_results_free(&r);
    given = NAN;
    st = bound_run(&lv, &sc, 1, &cs, &o, &r, &d, &e);
    CHECK(st == GMSS_E_ARG && strstr(e.msg, "LV mode 1"),
          "a non-finite given v0 is a clear error (%s)", e.msg);
    bound_diag_free(&d);
    gm_results_free(&r);
    o.w1v0_given = NULL;
    st = bound_run(&lv, &sc, 1, &cs, &o, &r, &d, &e);
    CHECK(st == GMSS_E_ARG, "v0 GIVEN without values: error (%s)", e.msg);
    bound_diag_free(&d);
    gm_results_free(&r);
    free(a);

    /* W(f_l / f_s) table (job file weights = FILE) on the synthetic
       problem: Q_s = hand weighted RSS with W interpolated by hand */
    synth z;
    synth_build(&z);
    bound_opts_default(&o);
    double rt[3] = {0, 1, 4}, Wt[3] = {1.0, 0.5, 2.0};
    o.w_lv = (gm_bound_weight){0, 3, 0, rt, NULL, Wt, 1};
    gm_bound_case cw = {GM_BFORM_PAPER, GM_TUNE_NONE, GM_COMB_WEIGHTED,
                        GM_COMB_RSS};
    st = bound_run(&z.lv, &z.sc, 1, &cw, &o, &r, &d, &e);
    CHECK(st == 0, "ratio-weighted case runs (%s)", e.msg);
    if (!st) {
        double worst = 0;
        for (int s2 = 0; s2 < SL_S; s2++) {
            double sum = 0;
            for (int l = 0; l < SL_L; l++) {
                double ratio = l ? d.omega1[l] / z.om[s2] : 0;
                double w = ratio <= 1 ? 1.0 + (0.5 - 1.0) * ratio
                                      : 0.5 + (2.0 - 0.5) * (ratio - 1) / 3;
                double q = w * d.cd[0].Q_sl[s2 + SL_S * l];
                sum += q * q;
            }
            worst = fmax(worst, fabs(d.cd[0].Q_s[s2] - sqrt(sum)) / sqrt(sum));
        }
        CHECK(worst < 1e-13, "W(f_l/f_s) weighted RSS = hand sum (%.2e)",
              worst);
    }
    bound_diag_free(&d);
    gm_results_free(&r);
    /* a ratio table that does not cover 13 Hz / 4 Hz = 3.25 */
    double rt2[2] = {0, 3}, Wt2[2] = {1, 1};
    o.w_lv = (gm_bound_weight){0, 2, 0, rt2, NULL, Wt2, 1};
    st = bound_run(&z.lv, &z.sc, 1, &cw, &o, &r, &d, &e);
    CHECK(st == GMSS_E_ARG && strstr(e.msg, "f_l/f_s") &&
              strstr(e.msg, "outside") && strstr(e.msg, "f_s 4 Hz"),
          "ratio table short of f_l/f_s: error naming the frequencies (%s)",
          e.msg);
    bound_diag_free(&d);
    gm_results_free(&r);
    /* a ratio table for the rule over spacecraft modes is refused */
    bound_opts_default(&o);
    o.w_sc = (gm_bound_weight){0, 3, 0, rt, NULL, Wt, 1};
    gm_bound_case cws = {GM_BFORM_PAPER, GM_TUNE_NONE, GM_COMB_RSS,
                         GM_COMB_WEIGHTED};
    st = bound_run(&z.lv, &z.sc, 1, &cws, &o, &r, &d, &e);
    CHECK(st == GMSS_E_ARG && strstr(e.msg, "over LV modes only"),
          "ratio table over spacecraft modes refused (%s)", e.msg);
    bound_diag_free(&d);
    gm_results_free(&r);
    synth_free(&z);
}

/* ---- 5. bad input -------------------------------------------------------- */

static void expect_err(synth *z, const gm_bound_opts *o,
                       const gm_bound_case *cs, const char *needle,
                       const char *what)
{
    gm_results r = {0};
    gm_bound_diag d;
    gm_err e;
    gm_err_clear(&e);
    int st = bound_run(&z->lv, &z->sc, 1, cs, o, &r, &d, &e);
    CHECK(st == GMSS_E_ARG && strstr(e.msg, needle) && r.nset == 0,
          "%s: clear error (%s)", what, e.msg);
    gm_results_free(&r);
    bound_diag_free(&d);
}

static void test_bad_input(void)
{
    synth z;
    synth_build(&z);
    gm_bound_opts o;
    bound_opts_default(&o);
    gm_bound_case cs = {GM_BFORM_PAPER, GM_TUNE_NONE, GM_COMB_RSS,
                        GM_COMB_RSS};
    /* a spacecraft mode with no member forces */
    z.ms.elemres[0].nmode = SL_S - 1;
    expect_err(&z, &o, &cs, "no member forces", "mode without member forces");
    z.ms.elemres[0].nmode = SL_S;
    z.ms.elemres[0].value[2 * 3 * 2 + 1] = NAN; /* mode 3, element 7, SX1 */
    expect_err(&z, &o, &cs, "mode 3 has no member force", "NaN member force");
    z.ms.elemres[0].value[2 * 3 * 2 + 1] = 1;
    /* grids missing from the shapes */
    int32_t ids[2] = {10, 99};
    o.grid_ids = ids;
    o.ngrid_ids = 2;
    expect_err(&z, &o, &cs, "grid 99 is not in", "grid missing from shapes");
    o.grid_ids = NULL;
    o.ngrid_ids = 0;
    /* weighting table not covering the frequencies */
    double f1[2] = {0, 10}, W1[2] = {1, 1};
    o.w_sc = (gm_bound_weight){0, 2, 0, f1, NULL, W1, 0};
    gm_bound_case cw = {GM_BFORM_PAPER, GM_TUNE_NONE, GM_COMB_RSS,
                        GM_COMB_WEIGHTED};
    expect_err(&z, &o, &cw, "outside", "SC weighting table short of 12 Hz");
    double f2[2] = {0, 10};
    double W2[4] = {1, 1, 1, 1}, f1b[2] = {0, 20};
    o.w_lv = (gm_bound_weight){0, 2, 2, f1b, f2, W2, 0};
    gm_bound_case cw2 = {GM_BFORM_PAPER, GM_TUNE_NONE, GM_COMB_WEIGHTED,
                         GM_COMB_RSS};
    expect_err(&z, &o, &cw2, "f_l axis", "LV weighting table short of 13 Hz");
    bound_opts_default(&o);
    /* 1 + M_l <= 0 */
    double M0 = z.M0;
    z.M0 = 5.0;
    expect_err(&z, &o, &cs, "1 + M_l", "1 + M_l <= 0");
    z.M0 = M0;
    /* rigid-mode count against the interface */
    o.rigid_expected = 6;
    expect_err(&z, &o, &cs, "rigid-body LV modes", "rigid count mismatch");
    bound_opts_default(&o);
    /* member bounds asked without element results */
    z.ms.nelemres = 0;
    expect_err(&z, &o, &cs, "no element results", "no element results");
    z.ms.nelemres = 1;
    /* QS+RSS is not a rule over spacecraft modes */
    gm_bound_case cq = {GM_BFORM_PAPER, GM_TUNE_NONE, GM_COMB_RSS,
                        GM_COMB_QSRSS};
    expect_err(&z, &o, &cq, "QS+RSS", "QS+RSS over spacecraft modes");
    synth_free(&z);
}

/* ---- 6. the sample problem ---------------------------------------------- */

/* LV + M0 (the dummy's rigid mass) modes and their modal accelerations
 * under the sample event, directly (what Appendix C recovers). */
typedef struct lvm0 {
    int n;
    double *Om, *xi, *Psi, *Qdd; /* Qdd time-major [l + n k] */
    double *F;                   /* modal forcing, time-major [l + n k] */
} lvm0;

static int lv_m0_build(const gm_sample *s, lvm0 *o)
{
    gm_err e;
    gm_stick lv;
    memset(o, 0, sizeof *o);
    if (stick_beam_build(3, GM_SAMPLE_LV_NODES, s->lv_x, s->lv_sec, &lv, &e))
        return -1;
    int n = lv.ndof;
    memcpy(lv.M, s->lv.M, (size_t)n * n * sizeof *lv.M);
    stick_add_node_mass(&lv, s->lv_iface_node, s->dummy_cant.M_ii, &e);
    double *lam = malloc((size_t)n * sizeof *lam);
    double *phi = malloc((size_t)n * n * sizeof *phi);
    if (stick_eigen(n, lv.K, lv.M, lam, phi, &e)) {
        free(lam);
        free(phi);
        stick_free(&lv);
        return -1;
    }
    long nt = s->event_force.nrow;
    o->n = n;
    o->Om = malloc((size_t)n * sizeof *o->Om);
    o->xi = malloc((size_t)n * sizeof *o->xi);
    o->Psi = malloc((size_t)6 * n * sizeof *o->Psi);
    o->Qdd = malloc((size_t)n * nt * sizeof *o->Qdd);
    o->F = malloc((size_t)n * nt * sizeof *o->F);
    double *f = malloc((size_t)nt * sizeof *f);
    double *q = malloc((size_t)nt * sizeof *q);
    double *qd = malloc((size_t)nt * sizeof *qd);
    double *qdd = malloc((size_t)nt * sizeof *qdd);
    int di = s->lv_iface_node * 6, d0 = s->lv_engine_node * 6;
    for (int l = 0; l < n; l++) {
        o->Om[l] = sqrt(fmax(lam[l], 0));
        if (o->Om[l] < TWO_PI * GM_SAMPLE_RIGID_HZ)
            o->Om[l] = 0;
        o->xi[l] = s->opts.zeta;
        const double *ph = phi + (size_t)n * l;
        for (int c = 0; c < 6; c++)
            o->Psi[c + 6 * l] = ph[di + c];
        for (long k = 0; k < nt; k++) {
            const double *F = s->event_force.data + k * 4 + 1;
            f[k] = ph[d0] * F[0] + ph[d0 + 1] * F[1] + ph[d0 + 2] * F[2];
        }
        sample_sdof_foh(o->Om[l], s->opts.zeta, s->opts.dt, nt, f, 1, q, qd,
                        qdd, 1);
        for (long k = 0; k < nt; k++) {
            o->Qdd[l + (size_t)n * k] = qdd[k];
            o->F[l + (size_t)n * k] = f[k];
        }
    }
    free(f);
    free(q);
    free(qd);
    free(qdd);
    free(lam);
    free(phi);
    stick_free(&lv);
    return 0;
}

static void lv_m0_free(lvm0 *o)
{
    free(o->Om);
    free(o->xi);
    free(o->Psi);
    free(o->Qdd);
    free(o->F);
}

/* Static transformation of the new SC by dense LAPACK: u_static =
 * K_oo^-1 (M_oo phi_R + M_oi), then the CBAR forces of each column:
 * LTM (10*8) x 6 column-major. */
static int sample_ltm(const gm_sample *s, double *ltm)
{
    const gm_cantilever *c = &s->sc_cant;
    const gm_stick *sc = &s->newsc;
    int no = c->no, n = sc->ndof;
    double *K = malloc((size_t)no * no * sizeof *K);
    double *B = malloc((size_t)no * 6 * sizeof *B);
    int *ip = malloc((size_t)no * sizeof *ip);
    for (int j = 0; j < no; j++)
        for (int i = 0; i < no; i++)
            K[i + (size_t)no * j] = sc->K[c->idof_o[i] + (size_t)n * c->idof_o[j]];
    for (int a = 0; a < 6; a++)
        for (int i = 0; i < no; i++) {
            double v = sc->M[c->idof_o[i] + (size_t)n * a]; /* M_oi */
            for (int j = 0; j < no; j++)
                v += sc->M[c->idof_o[i] + (size_t)n * c->idof_o[j]] *
                     c->phi_R[j + (size_t)no * a];
            B[i + (size_t)no * a] = v;
        }
    int six = 6, info;
    dgesv_(&no, &six, K, &no, ip, B, &no, &info);
    if (!info)
        for (int a = 0; a < 6; a++) {
            double u[GM_SAMPLE_SC_NODES * 6] = {0};
            for (int i = 0; i < no; i++)
                u[c->idof_o[i]] = B[i + (size_t)no * a];
            for (int j = 0; j < GM_SAMPLE_SC_ELEMS; j++) {
                const gm_sample_elem *el = &s->sc_elem[j];
                double ue[12], fo[8];
                memcpy(ue, u + el->a * 6, 6 * sizeof *ue);
                memcpy(ue + 6, u + el->b * 6, 6 * sizeof *ue);
                sample_cbar_force(el, ue, fo);
                for (int q = 0; q < 8; q++)
                    ltm[(j * 8 + q) + (size_t)GM_SAMPLE_SC_ELEMS * 8 * a] = fo[q];
            }
        }
    free(K);
    free(B);
    free(ip);
    return info;
}

/* geometric rigid-body motion of each SC point about the interface */
static void sample_phiR_pt(const gm_sample *s, double *phiR)
{
    const double *r0 = s->sc_xyz[0];
    for (int p = 0; p < GM_SAMPLE_SC_NODES; p++) {
        double d[3] = {s->sc_xyz[p][0] - r0[0], s->sc_xyz[p][1] - r0[1],
                       s->sc_xyz[p][2] - r0[2]};
        double *P = phiR + (size_t)p * 36; /* [k][i] */
        memset(P, 0, 36 * sizeof *P);
        for (int i = 0; i < 3; i++) {
            P[i * 6 + i] = 1;          /* translations */
            P[(3 + i) * 6 + 3 + i] = 1; /* rotations */
        }
        /* u = theta x d */
        P[1 * 6 + 3] = -d[2]; P[2 * 6 + 3] = d[1];
        P[0 * 6 + 4] = d[2];  P[2 * 6 + 4] = -d[0];
        P[0 * 6 + 5] = -d[1]; P[1 * 6 + 5] = d[0];
    }
}

/* Issue 16: static displacements of the new SC under unit interface
 * accelerations by dense LAPACK, u_static = K_oo^-1 (M_oo phi_R + M_oi)
 * (method §1.4, the sign of sum_s phi_s m_si / omega_s^2), in the layout
 * of gm_bound_sc.dtm_static: [point][6][ni = 6], interface point 0. */
static int sample_dtm(const gm_sample *s, double *dtm)
{
    const gm_cantilever *c = &s->sc_cant;
    const gm_stick *sc = &s->newsc;
    int no = c->no, n = sc->ndof;
    double *K = malloc((size_t)no * no * sizeof *K);
    double *B = malloc((size_t)no * 6 * sizeof *B);
    int *ip = malloc((size_t)no * sizeof *ip);
    for (int j = 0; j < no; j++)
        for (int i = 0; i < no; i++)
            K[i + (size_t)no * j] = sc->K[c->idof_o[i] + (size_t)n * c->idof_o[j]];
    for (int a = 0; a < 6; a++)
        for (int i = 0; i < no; i++) {
            double v = sc->M[c->idof_o[i] + (size_t)n * a];
            for (int j = 0; j < no; j++)
                v += sc->M[c->idof_o[i] + (size_t)n * c->idof_o[j]] *
                     c->phi_R[j + (size_t)no * a];
            B[i + (size_t)no * a] = v;
        }
    int six = 6, info;
    dgesv_(&no, &six, K, &no, ip, B, &no, &info);
    memset(dtm, 0, (size_t)GM_SAMPLE_SC_NODES * 36 * sizeof *dtm);
    if (!info)
        for (int a = 0; a < 6; a++)
            for (int i = 0; i < no; i++)
                dtm[(size_t)c->idof_o[i] * 6 + a] = B[i + (size_t)no * a];
    free(K);
    free(B);
    free(ip);
    return info;
}

/* CQC and the double sum over spacecraft modes (issue 16; bound.h
 * GM_COMB_CQC / GM_COMB_DSC) against hand-computed values. */
static void test_corr_rules(void)
{
    /* Der Kiureghian's rho at r = 0.9, xi = 5 %: 8 (0.05) (0.05 + 0.045)
       0.9^1.5 / ((1 - 0.81)^2 + 4 (0.0025) 0.9 (1.81) + 4 (0.005) 0.81)
       = 0.0324535 / 0.0686090 = 0.473028 */
    CHECK_REL(bound_rho_cqc(1, 0.05, 0.9, 0.05), 0.473027683, 1e-8,
              "CQC rho(r = 0.9, xi = 0.05) by hand");
    CHECK_REL(bound_rho_cqc(0.9, 0.05, 1, 0.05), 0.473027683, 1e-8,
              "CQC rho symmetric (r = 1/0.9)");
    CHECK(bound_rho_cqc(3, 0.02, 3, 0.02) == 1 &&
              bound_rho_cqc(3, 0, 3, 0) == 1 && bound_rho_cqc(3, 0, 4, 0) == 0,
          "CQC rho = 1 for one mode (also undamped), 0 undamped apart");
    /* well separated: r = 10, xi = 2 %: rho = 1.1355e-4 */
    CHECK_REL(bound_rho_cqc(1, 0.02, 10, 0.02), 1.13549832e-4, 1e-7,
              "CQC rho(r = 10, xi = 0.02) by hand");
    /* Rosenblueth: w 10 and 9 rad/s, xi 5 %, s = 5 s: w' = 9.98749,
       8.98874; xi' = 0.09, 0.094444; eps = 0.99875 / 1.75 = 0.570714;
       rho = 1 / (1 + eps^2) = 0.754310 */
    CHECK_REL(bound_rho_dsc(10, 0.05, 9, 0.05, 5), 0.754310345, 1e-8,
              "DSC rho(10, 9 rad/s, xi 0.05, 5 s) by hand");
    CHECK_REL(bound_rho_dsc(10, 0.02, 100, 0.02, 2), 2.17391304e-3, 1e-8,
              "DSC rho(10, 100 rad/s, xi 0.02, 2 s) by hand");
    CHECK(bound_rho_dsc(10, 0.02, 10, 0.02, 1) == 1, "DSC rho = 1 for "
          "equal modes");
    /* the double sum of two terms 3, -4: rho 0 -> 5 (RSS), 1 -> 7 (ABS:
       Q_s carry no sign) */
    double r2[2] = {3, -4}, R0[4] = {1, 0, 0, 1}, R1[4] = {1, 1, 1, 1};
    double rw = bound_rho_cqc(1, 0.02, 10, 0.02);
    double Rw[4] = {1, rw, rw, 1};
    CHECK_REL(bound_combine_corr(2, r2, R0), 5, 1e-15, "rho 0: RSS");
    CHECK_REL(bound_combine_corr(2, r2, R1), 7, 1e-15, "rho 1: ABS");
    CHECK_REL(bound_combine_corr(2, r2, Rw), sqrt(25 + 24 * rw), 1e-15,
              "two modes a decade apart: sqrt(9 + 16 + 2 rho 12)");
    CHECK(fabs(bound_combine_corr(2, r2, Rw) / 5 - 1) < 1e-4,
          "two modes a decade apart: CQC within 1e-4 of RSS");
    /* interface force (bound_interface_force): two coincident modes add
       like ABS under CQC and DSC, two far apart like RSS */
    double om[3] = {TWO_PI * 20, TWO_PI * 20, TWO_PI * 200};
    double xs[3] = {0.02, 0.02, 0.02}, msi[3] = {0.3, -0.5, 0.2};
    double Q[3] = {1e-4, 2e-4, 1e-6}, Mres = 0, Rdd = 0;
    gm_bound_sc sc = {0};
    sc.S = 3;
    sc.ni = 1;
    sc.omega = om;
    sc.xi = xs;
    sc.m_si = msi;
    gm_bound_opts o;
    bound_opts_default(&o);
    double t[3];
    for (int s = 0; s < 3; s++)
        t[s] = fabs(msi[s]) * om[s] * om[s] * sqrt(1 + 4 * xs[s] * xs[s]) *
               Q[s];
    double r13 = bound_rho_cqc(om[0], xs[0], om[2], xs[2]);
    double want = sqrt((t[0] + t[1]) * (t[0] + t[1]) + t[2] * t[2] +
                       2 * r13 * t[2] * (t[0] + t[1]));
    double F = 0;
    gm_err e;
    gm_err_clear(&e);
    int st = bound_interface_force(&sc, &o, GM_COMB_CQC, Q, &Mres, &Rdd, &F,
                                   NULL, NULL, &e);
    CHECK(st == 0, "interface force CQC (%s)", e.msg);
    CHECK_REL(F, want, 1e-13, "interface force CQC = sqrt((t1 + t2)^2 + "
              "t3^2 + 2 rho13 t3 (t1 + t2)) by hand");
    st = bound_interface_force(&sc, &o, GM_COMB_DSC, Q, &Mres, &Rdd, &F,
                               NULL, NULL, &e);
    CHECK(st == GMSS_E_ARG, "interface force DSC without a duration: an "
          "error (%s)", e.msg);
    o.dsc_duration = 3;
    st = bound_interface_force(&sc, &o, GM_COMB_DSC, Q, &Mres, &Rdd, &F,
                               NULL, NULL, &e);
    double d13 = bound_rho_dsc(om[0], xs[0], om[2], xs[2], 3);
    want = sqrt((t[0] + t[1]) * (t[0] + t[1]) + t[2] * t[2] +
                2 * d13 * t[2] * (t[0] + t[1]));
    CHECK(st == 0, "interface force DSC (%s)", e.msg);
    CHECK_REL(F, want, 1e-13, "interface force DSC by hand");
}

/* CQC / DSC through bound_run on the sample (60 modes, every mode kept so
 * the truncation terms vanish): every member-load and displacement bound
 * equals sqrt(sum_ij rho_ij |C_i Q_i| |C_j Q_j|) from the case's own Q_s
 * and the modeset, with rho from the formulas of the text (computed here,
 * not with bound_rho_*), and lies between the RSS and the ABS bound. */
static double hand_rho(int dsc, double wi, double xi, double wj, double xj,
                       double sd)
{
    if (dsc) {
        double a = wi * sqrt(1 - xi * xi) - wj * sqrt(1 - xj * xj);
        double b = (xi + 2 / (wi * sd)) * wi + (xj + 2 / (wj * sd)) * wj;
        return 1 / (1 + (a / b) * (a / b));
    }
    if (wi == wj && xi == xj)
        return 1;
    double r = wj / wi;
    return 8 * sqrt(xi * xj) * (xi + r * xj) * pow(r, 1.5) /
           (pow(1 - r * r, 2) + 4 * xi * xj * r * (1 + r * r) +
            4 * (xi * xi + xj * xj) * r * r);
}

static void corr_sample_check(const gm_bound_lv *lv, const gm_bound_sc *sc,
                              const gm_bound_opts *o_in)
{
    gm_bound_opts o = *o_in;
    gm_bound_case cs[4] = {
        {GM_BFORM_PAPER, GM_TUNE_NONE, GM_COMB_ABS, GM_COMB_RSS},
        {GM_BFORM_PAPER, GM_TUNE_NONE, GM_COMB_ABS, GM_COMB_ABS},
        {GM_BFORM_PAPER, GM_TUNE_NONE, GM_COMB_ABS, GM_COMB_CQC},
        {GM_BFORM_PAPER, GM_TUNE_NONE, GM_COMB_ABS, GM_COMB_DSC}};
    gm_results r = {0};
    gm_bound_diag d;
    gm_err e;
    gm_err_clear(&e);
    int st = bound_run(lv, sc, 4, cs, &o, &r, &d, &e);
    CHECK(st == 0, "sample CQC / DSC: bound runs (%s)", e.msg);
    if (st)
        return;
    const gm_modeset *m = sc->modes;
    const gm_elemres *er = &m->elemres[0];
    int S = sc->S;
    size_t nrow = (size_t)er->nitem * er->ncomp, NP = (size_t)m->npoint;
    double sd = (double)(lv->nt - 1) * lv->dt;
    CHECK_REL(d.dsc_duration, sd, 1e-15, "DSC duration = the record, %.4g s",
              sd);
    double *x = malloc((size_t)S * sizeof *x);
    for (int k = 2; k < 4; k++) {
        double *R = malloc((size_t)S * S * sizeof *R);
        for (int i = 0; i < S; i++)
            for (int j = 0; j < S; j++)
                R[i + S * j] = hand_rho(k == 3, sc->omega[i], sc->xi[i],
                                        sc->omega[j], sc->xi[j], sd);
        const double *Q = d.cd[k].Q_s;
        double worst = 0, lo = 1e300, hi = 0;
        int order = 1, nb = 0;
        for (size_t row = 0; row < nrow; row++) {
            double got = r.set[k].elemres[0].value[row];
            if (!isfinite(got) || bound_comp_nonlinear(
                                      er->comp[row % (size_t)er->ncomp]))
                continue;
            double s2 = 0;
            for (int i = 0; i < S; i++)
                for (int j = 0; j < S; j++)
                    s2 += R[i + S * j] *
                          fabs(er->value[(size_t)i * nrow + row] * Q[i]) *
                          fabs(er->value[(size_t)j * nrow + row] * Q[j]);
            double want = sqrt(s2);
            if (want > 0)
                worst = fmax(worst, fabs(got - want) / want);
            double vr = r.set[0].elemres[0].value[row];
            double va = r.set[1].elemres[0].value[row];
            order &= got >= vr * (1 - 1e-12) && got <= va * (1 + 1e-12);
            if (vr > 0) {
                lo = fmin(lo, got / vr);
                hi = fmax(hi, got / vr);
            }
            nb++;
        }
        for (size_t p = 0; p < NP; p++)
            for (int c = 0; c < 6; c++) {
                double s2 = 0;
                for (int i = 0; i < S; i++)
                    x[i] = fabs(gm_shape_at(m, (size_t)i * NP * 6 + p * 6 +
                                               c) * Q[i]);
                for (int i = 0; i < S; i++)
                    for (int j = 0; j < S; j++)
                        s2 += R[i + S * j] * x[i] * x[j];
                double want = sqrt(s2);
                double got = r.set[k].gridres[0].value[p * 6 + c];
                if (want > 0)
                    worst = fmax(worst, fabs(got - want) / want);
                nb++;
            }
        CHECK(worst < 1e-9 && order,
              "sample %s: %d member loads and displacements = the double sum "
              "by hand (worst rel %.1e), RSS <= it <= ABS; members %.3g .. "
              "%.3g x RSS", k == 2 ? "CQC" : "DSC", nb, worst, lo, hi);
        free(R);
    }
    free(x);
    bound_diag_free(&d);
    gm_results_free(&r);
}

/* The same four cases with the spacecraft's forces held as floats
 * (gm_elemres_narrow, what gmss run does for a 32-bit OP2): the forces
 * rounded to float first, then bound_run on the double array and on the
 * narrowed one must agree bit for bit in every case, CQC / DSC included
 * (session 10: their per-row sum read the double array, NULL when
 * narrowed). */
static void corr_float_check(const gm_bound_lv *lv, const gm_bound_sc *sc,
                             const gm_bound_opts *o)
{
    gm_bound_case cs[4] = {
        {GM_BFORM_PAPER, GM_TUNE_NONE, GM_COMB_ABS, GM_COMB_RSS},
        {GM_BFORM_PAPER, GM_TUNE_NONE, GM_COMB_ABS, GM_COMB_ABS},
        {GM_BFORM_PAPER, GM_TUNE_NONE, GM_COMB_ABS, GM_COMB_CQC},
        {GM_BFORM_PAPER, GM_TUNE_NONE, GM_COMB_ABS, GM_COMB_DSC}};
    gm_modeset m = *sc->modes;  /* shallow: only elemres[0] is replaced */
    gm_elemres er = m.elemres[0];
    size_t nval = (size_t)er.nmode * (size_t)er.nitem * (size_t)er.ncomp;
    er.value = malloc(nval * sizeof *er.value);
    if (!er.value) {
        CHECK(0, "float storage: out of memory");
        return;
    }
    for (size_t i = 0; i < nval; i++)
        er.value[i] = (double)(float)m.elemres[0].value[i];
    er.value32 = NULL;
    er.scale32 = NULL;
    m.elemres = &er;
    m.nelemres = 1;
    gm_bound_sc sc2 = *sc;
    sc2.modes = &m;
    gm_results r[2] = {{0}, {0}};
    gm_bound_diag d[2];
    gm_err e;
    gm_err_clear(&e);
    int st0 = bound_run(lv, &sc2, 4, cs, o, &r[0], &d[0], &e), st = st0;
    int narrowed = st0 == 0 && gm_elemres_narrow(&er) == 1;
    if (narrowed)
        st = bound_run(lv, &sc2, 4, cs, o, &r[1], &d[1], &e);
    CHECK(narrowed && st == 0, "float storage: narrowed and bound runs (%s)",
          e.msg);
    if (narrowed && st == 0) {
        size_t nrow = (size_t)er.nitem * (size_t)er.ncomp, ndiff = 0;
        for (int k = 0; k < 4; k++)
            for (size_t row = 0; row < nrow; row++) {
                double a = r[0].set[k].elemres[0].value[row];
                double b = r[1].set[k].elemres[0].value[row];
                ndiff += !(a == b || (isnan(a) && isnan(b)));
            }
        CHECK(ndiff == 0, "float storage: RSS, ABS, CQC, DSC member bounds "
              "equal the double array's bit for bit (%zu of %zu differ)",
              ndiff, 4 * nrow);
        bound_diag_free(&d[1]);
        gm_results_free(&r[1]);
    }
    if (st0 == 0) {
        bound_diag_free(&d[0]);
        gm_results_free(&r[0]);
    }
    free(er.value);
    free(er.value32);
    free(er.scale32);
}

static void test_sample(void)
{
    gm_sample s;
    gm_err e;
    gm_err_clear(&e);
    if (sample_build(NULL, &s, &e)) {
        CHECK(0, "sample_build (%s)", e.msg);
        return;
    }
    lvm0 lm;
    CHECK(lv_m0_build(&s, &lm) == 0, "LV + M0 modes and histories");
    /* the direct LV + M0 eigen-solution agrees with the sample reference */
    double fr = lm.Om[6] / TWO_PI, fref = s.ref_lv_m0_dummy.data[6 * 9 + 1];
    CHECK_REL(fr, fref, 1e-9, "first elastic LV + M0 mode %.4f Hz", fr);

    int S = s.sc_cant.nmode;
    double *om = malloc((size_t)S * sizeof *om), *xs = malloc((size_t)S * sizeof *xs);
    for (int k = 0; k < S; k++) {
        om[k] = sqrt(s.sc_cant.lambda[k]);
        xs[k] = s.opts.zeta;
    }
    size_t nrow = GM_SAMPLE_SC_ELEMS * 8;
    double *ltm = calloc(nrow * 6, sizeof *ltm);
    double *phiR = calloc(GM_SAMPLE_SC_NODES * 36, sizeof *phiR);
    CHECK(sample_ltm(&s, ltm) == 0, "dense static solution of the new SC");
    sample_phiR_pt(&s, phiR);
    const double *ltms[1] = {ltm};

    gm_bound_lv lv = {0};
    lv.L = lm.n;
    lv.ni = 6;
    lv.Omega = lm.Om;
    lv.xi = lm.xi;
    lv.Psi = lm.Psi;
    lv.M0 = s.dummy_cant.M_ii;
    lv.nt = s.event_force.nrow;
    lv.dt = s.opts.dt;
    lv.Qdd = lm.Qdd;
    lv.ld_mode = 1;
    lv.ld_time = lm.n;
    lv.M_RR = s.lv_Mrr;
    gm_bound_sc sc = {0};
    sc.S = S;
    sc.ni = 6;
    sc.omega = om;
    sc.xi = xs;
    sc.m_si = s.sc_cant.m_di;
    sc.M_ii = s.sc_cant.M_ii;
    sc.modes = &s.sc_modes;
    sc.phi_R_pt = phiR;
    sc.ltm_static = ltms;
    gm_bound_opts o;
    bound_opts_default(&o);
    o.max_threads = 2;
    o.event = "SAMPLE THRUST";
    gm_bound_case cs[] = {
        {GM_BFORM_PAPER, GM_TUNE_NONE, GM_COMB_ABS, GM_COMB_RSS},
        {GM_BFORM_PAPER, GM_TUNE_NONE, GM_COMB_RSS, GM_COMB_RSS},
        {GM_BFORM_PAPER, GM_TUNE_NONE, GM_COMB_QSRSS, GM_COMB_RSS},
        {GM_BFORM_EXACT, GM_TUNE_NONE, GM_COMB_ABS, GM_COMB_RSS},
        {GM_BFORM_EXACT, GM_TUNE_NONE, GM_COMB_RSS, GM_COMB_RSS},
        {GM_BFORM_EXACT, GM_TUNE_NONE, GM_COMB_QSRSS, GM_COMB_RSS},
        {GM_BFORM_SRS_COUPLED, GM_TUNE_NONE, GM_COMB_ABS, GM_COMB_RSS},
        {GM_BFORM_SRS_COUPLED, GM_TUNE_NONE, GM_COMB_RSS, GM_COMB_RSS},
        {GM_BFORM_SRS_COUPLED, GM_TUNE_NONE, GM_COMB_QSRSS, GM_COMB_RSS},
        {GM_BFORM_PAPER, GM_TUNE_GLOBAL, GM_COMB_QSRSS, GM_COMB_ABS},
        {GM_BFORM_PAPER, GM_TUNE_LOCAL, GM_COMB_QSRSS, GM_COMB_RSS},
    };
    int nc = (int)(sizeof cs / sizeof *cs);
    gm_results r = {0};
    gm_bound_diag d;
    int st = bound_run(&lv, &sc, nc, cs, &o, &r, &d, &e);
    CHECK(st == 0, "sample: bound of %d cases (%s)", nc, e.msg);
    if (!st) {
        CHECK(d.nrigid == 6, "6 rigid-body LV + M0 modes");
        int effok = 1;
        for (int i = 0; i < 6; i++)
            effok &= fabs(d.eff_frac[i] - 1) < 1e-8 &&
                     fabs(d.eff_cum_pct[(S - 1) + (size_t)S * i] - 100) < 1e-6;
        CHECK(effok, "effective masses of all 60 modes sum to M_ii (100 %%)");
        CHECK_REL(s.sc_cant.M_ii[0], 1642.19, 1e-5, "spacecraft mass");
        CHECK(d.mass_ratio > 0 && d.mass_ratio < 1, "mass ratio %.4f",
              d.mass_ratio);
        int opmok = 1;
        for (int l = 0; l < lm.n; l++)
            opmok &= d.one_plus_Ml[l] > 0 && d.one_plus_Ml[l] <= 1 + 1e-9;
        CHECK(opmok, "1 + M_l in (0, 1] (M_res = 0 with all modes)");
        /* every member load, displacement, acceleration bounded */
        int allok = 1, nb = 0;
        double tacc = 0, tload = 0;
        for (int c = 0; c < nc; c++) {
            const gm_resultset *rs = &r.set[c];
            allok &= rs->ngridres == 2 && rs->nelemres == 1;
            if (!allok)
                break;
            for (int g = 0; g < 2; g++)
                for (int p = 0; p < rs->gridres[g].npoint; p++)
                    for (int k = 0; k < 6; k++) {
                        double v = rs->gridres[g].value[p * 6 + k];
                        /* displacement at the interface point is 0 */
                        int zero_ok = g == 0 && p == 0;
                        allok &= isfinite(v) && (v > 0 || (zero_ok && v == 0));
                        nb++;
                    }
            const gm_elemres *er = &rs->elemres[0];
            for (size_t k = 0; k < nrow; k++) {
                allok &= isfinite(er->value[k]) && er->value[k] > 0;
                nb++;
            }
            tacc = fmax(tacc, d.cd[c].trunc_acc_rel);
            tload = fmax(tload, d.cd[c].trunc_load_rel);
        }
        CHECK(allok, "all %d member loads, displacements, accelerations "
              "bounded (finite, > 0)", nb);
        CHECK(tacc < 1e-8 && tload < 1e-8, "truncation corrections vanish "
              "with all modes kept (acc %.1e, loads %.1e of the bound)",
              tacc, tload);
        /* truncated to the lowest 20 modes the corrections appear: the
         * mode shapes and element forces are prefixes of the full set */
        {
            int St = 20;
            gm_modeset mt = s.sc_modes;
            gm_elemres et = s.sc_modes.elemres[0];
            mt.nmode = St;
            et.nmode = St;
            mt.elemres = &et;
            double *mst = malloc((size_t)St * 6 * sizeof *mst);
            for (int i = 0; i < 6; i++)
                for (int k = 0; k < St; k++)
                    mst[k + St * i] = s.sc_cant.m_di[k + (size_t)S * i];
            gm_bound_sc st2 = sc;
            st2.S = St;
            st2.m_si = mst;
            st2.modes = &mt;
            gm_results rt = {0};
            gm_bound_diag dt;
            int rc2 = bound_run(&lv, &st2, 1, &cs[1], &o, &rt, &dt, &e);
            CHECK(rc2 == 0 && dt.cd[0].trunc_acc_rel > 1e-3 &&
                  dt.cd[0].trunc_load_rel > 1e-4 && dt.eff_frac[0] < 1,
                  "20 of 60 modes: corrections acc %.2g, loads %.2g of the "
                  "bound; effective mass T1 %.1f %%",
                  rc2 ? 0 : dt.cd[0].trunc_acc_rel,
                  rc2 ? 0 : dt.cd[0].trunc_load_rel,
                  rc2 ? 0 : 100 * dt.eff_frac[0]);
            bound_diag_free(&dt);
            gm_results_free(&rt);
            free(mst);
        }
        corr_sample_check(&lv, &sc, &o);
        corr_float_check(&lv, &sc, &o);
        /* Issue 16: displacement truncation correction and interface
         * force bounds against the exact coupled transient with ALL 60
         * modes (core/transient, the LV + M0 modes of lv_m0_build: an
         * independent solution of the coupled equations, no bound
         * ingredient in it). */
        {
            int NP = GM_SAMPLE_SC_NODES, ND = NP * 6, St = 20;
            int L = lm.n;
            size_t N = (size_t)L + (size_t)S, P = (size_t)ND + 6;
            double *dtm = malloc((size_t)NP * 36 * sizeof *dtm);
            double *Cx = calloc(P * N, sizeof *Cx);
            double *Ca = calloc(P * N, sizeof *Ca);
            double *pk = calloc(P, sizeof *pk);
            CHECK(sample_dtm(&s, dtm) == 0, "dense static displacements");
            for (int q = 0; q < S; q++)
                for (int j = 0; j < ND; j++)
                    Cx[j + P * ((size_t)L + q)] =
                        gm_shape_at(&s.sc_modes, (size_t)q * ND + j);
            gm_tr_coupled cp;
            memset(&cp, 0, sizeof cp);
            cp.S = (size_t)S;
            cp.L = (size_t)L;
            cp.ni = 6;
            cp.omega_s = om;
            cp.xi_s = xs;
            cp.m_si = s.sc_cant.m_di;
            cp.ldmsi = (size_t)S;
            cp.M_ii = s.sc_cant.M_ii;
            cp.Omega_l = lm.Om;
            cp.xi_l = lm.xi;
            cp.Psi = lm.Psi;
            cp.ldpsi = 6;
            cp.M0 = s.dummy_cant.M_ii;
            int rc = gm_tr_interface_force_map(&cp, Ca, P, (size_t)ND, &e);
            gm_tr_outputs out;
            memset(&out, 0, sizeof out);
            out.p = P;
            out.Cx = Cx;
            out.Ca = Ca;
            out.ldc = P;
            out.peak_y = pk;
            if (!rc)
                rc = gm_tr_coupled_run(&cp, s.opts.dt,
                                       (size_t)s.event_force.nrow, lm.F,
                                       (size_t)L, NULL, NULL, NULL, NULL,
                                       NULL, &out, &e);
            CHECK(rc == 0, "exact coupled transient, all 60 modes, with the "
                  "interface force rows (%s)", rc ? e.msg : "ok");
            /* all 60 modes: the displacement correction vanishes */
            gm_bound_sc sd = sc;
            sd.dtm_static = dtm;
            gm_results ra = {0};
            gm_bound_diag da;
            int rca = bound_run(&lv, &sd, 1, &cs[1], &o, &ra, &da, &e);
            CHECK(rca == 0 && da.cd[0].trunc_disp_rel < 1e-8,
                  "all 60 modes: displacement correction %.2g of the bound "
                  "(identity DTM_static = sum_s phi_s m_si / w_s^2)",
                  rca ? -1.0 : da.cd[0].trunc_disp_rel);
            /* interface force bounds, all modes, every case above */
            static const char *const cn[6] = {"T1", "T2", "T3", "R1", "R2",
                                              "R3"};
            printf("# interface force bound / exact coupled peak (all 60 "
                   "modes; exact peaks");
            for (int a = 0; a < 6; a++)
                printf(" %s %.5g", cn[a], pk[ND + a]);
            printf(")\n");
            int ifok = rc == 0;
            for (int c = 0; c < nc && !rc; c++) {
                double Rdd[6], F[6], Fm[6], Fr[6];
                bound_case_rdd(&d, o.rdd_rule, c, Rdd);
                int q = bound_interface_force(&sc, &o, cs[c].sc_rule,
                                              d.cd[c].Q_s, d.M_res, Rdd, F,
                                              Fm, Fr, &e);
                ifok &= q == 0;
                printf("# %-12s LV %-7s SC %-4s", bound_form_name(cs[c].form),
                       bound_comb_name(cs[c].lv_rule),
                       bound_comb_name(cs[c].sc_rule));
                for (int a = 0; a < 6 && !q; a++) {
                    printf(" %s %.3g", cn[a], F[a] / pk[ND + a]);
                    ifok &= isfinite(F[a]) && F[a] > 0 &&
                            fabs(Fr[a]) < 1e-9 * F[a]; /* M_res = 0 */
                }
                printf("\n");
            }
            CHECK(ifok, "interface force bounds of %d cases finite, > 0, no "
                  "residual part with all modes (M_res = 0)", nc);
            /* 20 of 60 modes, paper RSS / RSS: without and with DTM */
            gm_modeset mt = s.sc_modes;
            gm_elemres et = s.sc_modes.elemres[0];
            mt.nmode = St;
            et.nmode = St;
            mt.elemres = &et;
            double *mst = malloc((size_t)St * 6 * sizeof *mst);
            for (int i = 0; i < 6; i++)
                for (int k = 0; k < St; k++)
                    mst[k + St * i] = s.sc_cant.m_di[k + (size_t)S * i];
            gm_bound_sc s0 = sc, s1 = sc;
            s0.S = s1.S = St;
            s0.m_si = s1.m_si = mst;
            s0.modes = s1.modes = &mt;
            s1.dtm_static = dtm;
            gm_results r0 = {0}, r1 = {0};
            gm_bound_diag d0, d1;
            int q0 = bound_run(&lv, &s0, 1, &cs[1], &o, &r0, &d0, &e);
            int q1 = q0 ? q0 : bound_run(&lv, &s1, 1, &cs[1], &o, &r1, &d1, &e);
            CHECK(q0 == 0 && q1 == 0, "20 modes: bounds without and with "
                  "DTM_static (%s)", e.msg);
            if (!q0 && !q1 && !rc) {
                const double *b0 = r0.set[0].gridres[0].value;
                const double *b1 = r1.set[0].gridres[0].value;
                double Rdd[6];
                bound_case_rdd(&d1, o.rdd_rule, 0, Rdd);
                /* the wiring: b1 - b0 = || (DTM - sum_20 phi m / w^2) Rdd ||
                   by hand (RSS rule over s: RSS over i) */
                double wire = 0, cmax[6] = {0};
                for (int j = 0; j < ND; j++)
                    cmax[j % 6] = fmax(cmax[j % 6], pk[j]);
                double mn0 = INFINITY, mn1 = INFINITY;
                int n0 = 0, n1 = 0, nn = 0;
                for (int j = 0; j < ND; j++) {
                    double h2 = 0;
                    for (int i = 0; i < 6; i++) {
                        double h = dtm[(size_t)j * 6 + i];
                        for (int k = 0; k < St; k++)
                            h -= gm_shape_at(&s.sc_modes, (size_t)k * ND + j) *
                                 mst[k + St * i] / (om[k] * om[k]);
                        h2 += h * h * Rdd[i] * Rdd[i];
                    }
                    wire = fmax(wire, fabs(b1[j] - b0[j] - sqrt(h2)));
                    if (!(pk[j] > 1e-9 * cmax[j % 6]))
                        continue; /* interface DOFs: no displacement */
                    nn++;
                    mn0 = fmin(mn0, b0[j] / pk[j]);
                    mn1 = fmin(mn1, b1[j] / pk[j]);
                    n0 += b0[j] / pk[j] < 1;
                    n1 += b1[j] / pk[j] < 1;
                }
                CHECK(wire < 1e-12 * d1.cd[0].trunc_disp_max / fmax(
                          d1.cd[0].trunc_disp_rel, 1e-300) + 1e-300,
                      "20 modes: displacement bound with DTM - without = "
                      "||(DTM - sum phi m/w^2) Rdd|| by hand (largest "
                      "difference %.2g; correction %.3g = %.3g of the "
                      "largest bound)", wire, d1.cd[0].trunc_disp_max,
                      d1.cd[0].trunc_disp_rel);
                printf("# displacements, 20 of 60 modes (paper RSS/RSS) vs "
                       "the exact transient with all 60: %d items; without "
                       "DTM min %.3g, %d below 1; with DTM min %.3g, %d "
                       "below 1\n", nn, mn0, n0, mn1, n1);
                CHECK(mn1 > mn0 && n1 < n0, "20 modes: the DTM correction "
                      "raises the smallest displacement ratio (%.3g -> "
                      "%.3g) and lowers the count below 1 (%d -> %d of %d)",
                      mn0, mn1, n0, n1, nn);
                /* interface force, 20 modes: consistent vs separate */
                double F[6], Fm[6], Fr[6];
                int q = bound_interface_force(&s1, &o, GM_COMB_RSS,
                                              d1.cd[0].Q_s, d1.M_res, Rdd,
                                              F, Fm, Fr, &e);
                CHECK(q == 0, "20 modes: interface force bound (%s)",
                      q ? e.msg : "ok");
                printf("# interface force, 20 modes, paper RSS/RSS: bound / "
                       "exact (all 60) [modal part, residual part; the "
                       "separate |M_ii Rdd| + ||m w^2 Q||]:\n");
                for (int a = 0; a < 6 && !q; a++) {
                    double sep = Fm[a];
                    for (int b = 0; b < 6; b++)
                        sep += fabs(s.sc_cant.M_ii[a + 6 * b] * Rdd[b]);
                    printf("#   %s %.3g [%.4g, %.4g; separate %.3g]\n", cn[a],
                           F[a] / pk[ND + a], Fm[a], Fr[a],
                           sep / pk[ND + a]);
                }
                bound_diag_free(&d0);
                bound_diag_free(&d1);
            }
            gm_results_free(&r0);
            gm_results_free(&r1);
            if (!rca)
                bound_diag_free(&da);
            gm_results_free(&ra);
            free(mst);
            free(dtm);
            free(Cx);
            free(Ca);
            free(pk);
        }
        /* interface acceleration = Rdd_i at the interface point */
        CHECK_REL(r.set[1].gridres[1].value[0], d.Rdd_rss[0], 1e-9,
                  "absolute acceleration at the interface = Rdd_T1");

        /* conservatism table: bound / exact coupled-transient peak of q_s */
        printf("# bound / exact transient peak of q_s, sample problem (60 "
               "modes; modes 1-12 and all)\n");
        printf("# %-12s %-7s %8s %8s %8s %8s %6s\n", "form", "LV rule",
               "min1-12", "max1-12", "min all", "max all", "n<1");
        for (int c = 0; c < 9; c++) {
            double mn = INFINITY, mx = 0, mna = INFINITY, mxa = 0;
            int nlow = 0;
            for (int k = 0; k < S; k++) {
                double ref = s.ref_qs_peaks.data[k * 4 + 2];
                double ratio = d.cd[c].Q_s[k] / ref;
                if (k < 12) {
                    mn = fmin(mn, ratio);
                    mx = fmax(mx, ratio);
                }
                mna = fmin(mna, ratio);
                mxa = fmax(mxa, ratio);
                nlow += ratio < 1;
            }
            printf("# %-12s %-7s %8.3f %8.3f %8.3f %8.3g %6d\n",
                   bound_form_name(cs[c].form), bound_comb_name(cs[c].lv_rule),
                   mn, mx, mna, mxa, nlow);
        }
        printf("# per mode (first 12): f_Hz ref paper/RSS exact/RSS "
               "srs/RSS srs/QS+RSS\n");
        for (int k = 0; k < 12; k++) {
            double ref = s.ref_qs_peaks.data[k * 4 + 2];
            printf("# %2d %8.3f %10.4g %7.3f %7.3f %7.3f %7.3f\n", k + 1,
                   s.ref_qs_peaks.data[k * 4 + 1], ref, d.cd[1].Q_s[k] / ref,
                   d.cd[4].Q_s[k] / ref, d.cd[7].Q_s[k] / ref,
                   d.cd[8].Q_s[k] / ref);
        }
        /* member loads vs transient peaks (case srs-coupled QS+RSS) */
        double mmin = INFINITY, mmax = 0;
        for (int j = 0; j < GM_SAMPLE_SC_ELEMS; j++)
            for (int q = 0; q < 8; q++) {
                double ref = s.ref_member_peaks.data[j * 9 + 1 + q];
                double b = r.set[8].elemres[0].value[j * 8 + q];
                if (ref > 0) {
                    mmin = fmin(mmin, b / ref);
                    mmax = fmax(mmax, b / ref);
                }
            }
        printf("# member loads srs-coupled QS+RSS / transient: %.3f .. %.3f\n",
               mmin, mmax);
        CHECK(mmin > 0 && isfinite(mmax), "member-load ratios computed");
        const gm_bound_case_diag *g = &d.cd[9];
        printf("# global tuning (paper): design alpha %.3f, Qbar %.4g .. "
               "%.4g over %d steps\n", g->alpha, g->curve_qbar[0],
               g->curve_qbar[g->ncurve - 1], g->ncurve);
        CHECK(g->ncurve == 41, "global tuning curve 0.9..1.1 step 0.005: "
              "%d points", g->ncurve);
        /* tuning can only raise Qbar: the design value >= the alpha = 1 one */
        CHECK(g->curve_qbar[20] <= sqrt(sum_sq((size_t)S * lm.n, g->Q_sl)) *
                                       (1 + 1e-12),
              "design alpha maximises Qbar (alpha 1 value %.4g)",
              g->curve_qbar[20]);
    }
    bound_diag_free(&d);
    gm_results_free(&r);
    free(om);
    free(xs);
    free(ltm);
    free(phiR);
    lv_m0_free(&lm);
    sample_free(&s);
}

/* ==== robustness (issue #7) ===============================================
 * The synthetic problem of test_synthetic with (a) an extremely light
 * spacecraft (mass x 1e-9: mass ratio 1e-9), (b) extremely heavy ones
 * (mass ratio 2 and 20, beyond the small-mass assumption [R-10]), (c)
 * 1 + M_l -> 0+ on an elastic LV mode, (d) two LV modes of exactly the
 * same frequency.  doc/bad-inputs.md "Numerical robustness" lists them. */

typedef struct warn_log {
    int nwarn;
    char last[512];
} warn_log;

static void warn_fn(void *user, int level, const char *msg)
{
    warn_log *w = user;
    if (level == GMSS_LOG_WARNING && strstr(msg, "mass ratio")) {
        w->nwarn++;
        snprintf(w->last, sizeof w->last, "%s", msg);
    }
}

static void test_robust(void)
{
    const gm_bound_case cs[3] = {
        {GM_BFORM_PAPER, GM_TUNE_NONE, GM_COMB_RSS, GM_COMB_RSS},
        {GM_BFORM_EXACT, GM_TUNE_NONE, GM_COMB_RSS, GM_COMB_RSS},
        {GM_BFORM_SRS_COUPLED, GM_TUNE_NONE, GM_COMB_RSS, GM_COMB_RSS}};
    const double fac[3] = {1e-9, 2.0, 20.0};
    for (int k = 0; k < 3; k++) {
        synth z;
        synth_build(&z);
        double f = fac[k], M_RR = 1.0;
        z.Mii *= f;
        for (int s = 0; s < SL_S; s++)
            z.msi[s] *= sqrt(f);
        z.M0 = 0;
        z.lv.M0 = NULL;
        z.lv.M_RR = &M_RR;
        gm_bound_opts o;
        bound_opts_default(&o);
        o.want_members = 0;
        o.want_grids = 0;
        warn_log wl = {0, ""};
        o.log = (gm_log){warn_fn, &wl};
        gm_results r = {0};
        gm_bound_diag d;
        gm_err e = {0};
        int st = bound_run(&z.lv, &z.sc, 3, cs, &o, &r, &d, &e);
        CHECK(st == 0, "robustness: mass ratio %g: 3 forms run (%s)", f,
              st ? e.msg : "ok");
        if (st) {
            synth_free(&z);
            continue;
        }
        int fin = 1;
        for (int c = 0; c < 3; c++)
            for (int s = 0; s < SL_S; s++) {
                fin &= isfinite(d.cd[c].Q_s[s]) && d.cd[c].Q_s[s] > 0;
                for (int l = 0; l < SL_L; l++)
                    fin &= isfinite(d.cd[c].Q_sl[s + SL_S * l]);
            }
        CHECK(fin, "robustness: mass ratio %g: every Q_sl finite, Q_s > 0",
              f);
        CHECK_REL(d.mass_ratio, f, 1e-12, "robustness: mass ratio %g "
                  "reported (§10)", f);
        CHECK(f > GM_BOUND_MASS_RATIO_WARN ? wl.nwarn == 1 : wl.nwarn == 0,
              "robustness: mass ratio %g: %d mass-ratio warning (%s)", f,
              wl.nwarn, wl.nwarn ? wl.last : "none");
        if (k == 0) {
            /* mu ~ 1e-10: srs-coupled = sqrt(m_sl) D_l(omega_s) (C -> 1),
             * the exact value for an infinitesimal spacecraft */
            double worst = 0, wlim = 0;
            for (int s = 0; s < SL_S; s++)
                for (int l = 0; l < SL_L; l++) {
                    double D = rel_disp_srs(z.a, z.nt, z.dt, SL_L, l,
                                            z.om[s] / TWO_PI, z.xs[s]);
                    double want = fabs(z.Psi[l] * z.msi[s]) * D;
                    worst = fmax(worst, fabs(d.cd[2].Q_sl[s + SL_S * l] -
                                             want) / want);
                    if (l == 0)
                        continue;
                    /* paper form at mu -> 0 against the §5 limit at the
                     * tuned pair: Q = sqrt(m_sl) (v0/w_s) R/(e (xi1+xi2))
                     * holds at R = 1 only; check the pair nearest 1 */
                    double R = d.omega1[l] / z.om[s];
                    if (fabs(R - 1) < 0.1) {
                        double pk;
                        pair_peak_exact(R, 0, d.xi1[l], z.xs[s], &pk, NULL,
                                        NULL);
                        double q0 = fabs(z.Psi[l] * z.msi[s]) * d.v0[l] /
                                    z.om[s] * pk;
                        wlim = fmax(wlim, fabs(d.cd[1].Q_sl[s + SL_S * l] -
                                               q0) / q0);
                    }
                }
            CHECK(worst < 1e-6, "robustness: mass ratio 1e-9, srs-coupled "
                  "Q_sl = sqrt(m_sl) D_l(w_s) (rel %.1e)", worst);
            CHECK(wlim < 1e-4, "robustness: mass ratio 1e-9, exact Q_sl = "
                  "its mu = 0 limit near R = 1 (rel %.1e)", wlim);
        }
        bound_diag_free(&d);
        gm_results_free(&r);
        synth_free(&z);
    }

    /* (c) 1 + M_l -> 0+ on elastic mode 1 (Psi 1.5) through M0 */
    const double del[5] = {1e-2, 1e-3, 1e-4, 1e-12, 0.0};
    for (int k = 0; k < 5; k++) {
        synth z;
        synth_build(&z);
        z.Psi[1] = 1.5;
        double Mres = z.Mii;
        for (int s = 0; s < SL_S; s++)
            Mres -= z.msi[s] * z.msi[s];
        z.M0 = Mres + (1 - del[k]) / (1.5 * 1.5);
        gm_bound_opts o;
        bound_opts_default(&o);
        o.want_members = 0;
        o.want_grids = 0;
        gm_results r = {0};
        gm_bound_diag d;
        gm_err e = {0};
        int st = bound_run(&z.lv, &z.sc, 3, cs, &o, &r, &d, &e);
        int fin = st == 0;
        for (int c = 0; fin && c < 3; c++)
            for (int s = 0; s < SL_S; s++)
                fin &= isfinite(d.cd[c].Q_s[s]);
        printf("# 1 + M_l = %g: rc %d %s; 1+M_1 %.3g\n", del[k], st,
               st ? e.msg : "", st ? NAN : d.one_plus_Ml[1]);
        /* xi1 = 0.02/sqrt(1 + M_l): below 1 finite bounds, beyond it
         * GMSS_E_ARG naming the mode (messages count modes from 1) */
        int crit = 0.02 / sqrt(del[k] > 0 ? del[k] : 1e-300) >= 1;
        CHECK(crit ? st == GMSS_E_ARG && strstr(e.msg, "LV mode 2") &&
                         strstr(e.msg, "1 + M_l")
                   : st == 0 && fin && fabs(d.one_plus_Ml[1] / del[k] - 1) <
                                           1e-9,
              "robustness: 1 + M_l = %g on LV index 1: %s (%s)", del[k],
              crit ? "GMSS_E_ARG naming the mode" : "finite bounds",
              st ? e.msg : "finite");
        if (st == 0)
            bound_diag_free(&d);
        gm_results_free(&r);
        synth_free(&z);
    }

    /* (d) two LV modes of exactly the same frequency (3 Hz) with different
     * shapes and histories.  degen_rel = 0: each pair is its own, against
     * pair.h.  Default: one degenerate cluster (method §5, Correction):
     * with n_i = 1 every spacecraft mode sees the combination
     * Psi_e = sqrt(Psi_1^2 + Psi_2^2), Qdd_e = (Psi_1 Qdd_1 + Psi_2 Qdd_2)
     * / Psi_e, whose pair (pair.h, v0 from bound_v0_peak of Qdd_e) sits in
     * column 1 and 0 in column 2. */
    for (int clus = 0; clus < 2; clus++) {
        synth z;
        synth_build(&z);
        z.Om[2] = z.Om[1];
        gm_bound_opts o;
        bound_opts_default(&o);
        o.want_members = 0;
        o.want_grids = 0;
        if (!clus)
            o.degen_rel = 0;
        gm_results r = {0};
        gm_bound_diag d;
        gm_err e = {0};
        int st = bound_run(&z.lv, &z.sc, 3, cs, &o, &r, &d, &e);
        CHECK(st == 0, "robustness: repeated LV frequency%s: bound runs (%s)",
              clus ? ", one cluster" : "", st ? e.msg : "ok");
        if (st == 0 && !clus) {
            double Mres = z.Mii, worst = 0;
            for (int s = 0; s < SL_S; s++)
                Mres -= z.msi[s] * z.msi[s];
            for (int s = 0; s < SL_S; s++)
                for (int l = 1; l <= 2; l++) {
                    gm_pair_params p;
                    double want;
                    pair_params_derive(z.Om[l], z.xil[l], 1, &z.Psi[l],
                                       &Mres, &z.M0, &z.msi[s], z.om[s],
                                       z.xs[s], &p, &e);
                    pair_q_sl(&p, d.v0[l], GM_PAIR_PAPER, &want, &e);
                    worst = fmax(worst, fabs(d.cd[0].Q_sl[s + SL_S * l] -
                                             want) / want);
                }
            CHECK(worst < 1e-12 && d.A_peak[1] != d.A_peak[2],
                  "robustness: repeated LV frequency, degen_rel = 0: both "
                  "pairs = pair.h (%.1e), each with its own v0 spectrum peak "
                  "(%.6g, %.6g)", worst, d.A_peak[1], d.A_peak[2]);
        }
        if (st == 0 && clus) {
            double Mres = z.Mii, worst = 0, zero = 0;
            for (int s = 0; s < SL_S; s++)
                Mres -= z.msi[s] * z.msi[s];
            double Pe = hypot(z.Psi[1], z.Psi[2]);
            double *h = malloc((size_t)z.nt * sizeof *h), A = 0, f = 0;
            for (long k = 0; k < z.nt; k++)
                h[k] = (z.Psi[1] * z.a[1 + SL_L * k] +
                        z.Psi[2] * z.a[2 + SL_L * k]) / Pe;
            bound_v0_peak(h, z.nt, z.dt, z.Om[1], z.xs[0], 0.5, 2.0,
                          GM_BOUND_V0_NPTS, GM_BOUND_V0_REFINE, &A, &f, NULL,
                          &e);
            free(h);
            for (int s = 0; s < SL_S; s++) {
                gm_pair_params p;
                double want;
                pair_params_derive(z.Om[1], z.xil[1], 1, &Pe, &Mres, &z.M0,
                                   &z.msi[s], z.om[s], z.xs[s], &p, &e);
                double v0 = E_NUM * (p.xi1 + z.xs[0]) * A / p.omega1;
                pair_q_sl(&p, v0, GM_PAIR_PAPER, &want, &e);
                worst = fmax(worst, fabs(d.cd[0].Q_sl[s + SL_S * 1] - want) /
                                        want);
                zero = fmax(zero, fabs(d.cd[0].Q_sl[s + SL_S * 2]));
            }
            CHECK(worst < 1e-12 && zero == 0 && d.ncluster == 1 &&
                      d.term_col[2] == 1,
                  "robustness: repeated LV frequency: one cluster, its pair "
                  "= pair.h of the combined mode (%.1e), member column 0 "
                  "(%.1g)", worst, zero);
        }
        if (st == 0)
            bound_diag_free(&d);
        gm_results_free(&r);
        synth_free(&z);
    }
}

/* [srs] pad_periods (method §3: pad so the residual peak is caught).  A
 * symmetric triangular pulse of LV modal acceleration, 0 -> A0 -> 0 over
 * td, sampled exactly (piecewise linear: the ramp-invariant kernel is
 * exact for it), then the record ends.  Undamped SDOF from rest: after the
 * pulse z is a free vibration of amplitude |F(w)| / w, F the Fourier
 * transform of the pulse, |F| = A0 (td/2) sinc^2(w td / 4), so the
 * residual pseudo-acceleration spectrum is
 *     A_res(f) = w^2 |F| / w = (2 A0 / x) sin^2 x,   x = pi f td / 2.
 * With x <= 0.6 over the band [Omega/2, 2 Omega] A_res rises with f and
 * exceeds the in-pulse peak (0.99 vs 1.06 A0 at the top, checked with an
 * independent Duhamel integration in numpy), so the v0 band peak is
 * A_res(2 f0) when the record is padded long enough, and smaller without
 * padding. */
static void test_v0_padding(void)
{
    const double A0 = 3.0, f0 = 10.0, x_hi = 0.6;
    const double td = 2 * x_hi / (M_PI * 2 * f0);
    const long half = 1000, nt = 2 * half + 1;
    const double dt = td / (2 * half);
    double *a = malloc((size_t)nt * sizeof *a);
    for (long k = 0; k < nt; k++)
        a[k] = A0 * (k <= half ? (double)k / half : (double)(nt - 1 - k) / half);
    double want = 2 * A0 / x_hi * sin(x_hi) * sin(x_hi);
    double W = TWO_PI * f0;
    gm_err e;
    gm_err_clear(&e);
    /* the padding itself */
    CHECK(bound_pad_samples(0, 5.0, dt) == 0, "pad_periods 0: no samples");
    CHECK(bound_pad_samples(1, 5.0, dt) == (int64_t)ceil(0.2 / dt) &&
              bound_pad_samples(2.5, 5.0, dt) == (int64_t)ceil(0.5 / dt),
          "pad samples: ceil(pad_periods / (f dt)) (%lld, %lld)",
          (long long)bound_pad_samples(1, 5.0, dt),
          (long long)bound_pad_samples(2.5, 5.0, dt));
    CHECK(bound_pad_samples(-1, 5.0, dt) == GMSS_E_ARG &&
              bound_pad_samples(NAN, 5.0, dt) == GMSS_E_ARG,
          "negative / NaN pad_periods: GMSS_E_ARG");
    /* bound_v0_peak_pad directly */
    double A = 0, f = 0;
    int st = bound_v0_peak_pad(a, nt, dt, W, 0.0, 0.5, 2.0, 50,
                               GM_BOUND_V0_REFINE, 1.0, &A, &f, NULL, &e);
    CHECK(st == 0, "bound_v0_peak_pad runs (%s)", e.msg);
    CHECK_REL(A, want, 1e-6, "padded one period: the band peak is the "
              "closed-form residual spectrum (2 A0/x) sin^2 x at 2 f0");
    CHECK_REL(f, 2 * f0, 1e-12, "its frequency is the band's top, 2 f0");
    double A1 = 0;
    st = bound_v0_peak(a, nt, dt, W, 0.0, 0.5, 2.0, 50, GM_BOUND_V0_REFINE,
                       &A1, &f, NULL, &e);
    CHECK(st == 0 && A1 == A, "bound_v0_peak = bound_v0_peak_pad with 1 "
          "period (%.17g, %.17g)", A1, A);
    st = bound_v0_peak_pad(a, nt, dt, W, 0.0, 0.5, 2.0, 50,
                           GM_BOUND_V0_REFINE, -0.5, &A, &f, NULL, &e);
    CHECK(st == GMSS_E_ARG && strstr(e.msg, "padding"),
          "negative padding refused: %s", e.msg);
    /* through bound_run: gm_bound_opts.v0_pad_periods (job [srs]
       pad_periods) reaches the v0 spectra */
    double Psi = 1, msi = 0.2, Mii = 0.05, M0 = 0.21, xil = 0.02;
    double om = TWO_PI * 7.0, xs = 0.02;
    gm_bound_lv lv = {0};
    lv.L = 1;
    lv.ni = 1;
    lv.Omega = &W;
    lv.xi = &xil;
    lv.Psi = &Psi;
    lv.M0 = &M0;
    lv.nt = nt;
    lv.dt = dt;
    lv.Qdd = a;
    lv.ld_mode = nt;
    lv.ld_time = 1;
    gm_bound_sc sc = {0};
    sc.S = 1;
    sc.ni = 1;
    sc.omega = &om;
    sc.xi = &xs;
    sc.m_si = &msi;
    sc.M_ii = &Mii;
    gm_bound_opts o;
    bound_opts_default(&o);
    CHECK(o.v0_pad_periods == 1.0, "default v0 padding: one period");
    o.rigid_expected = 0;
    o.want_grids = o.want_members = 0;
    o.xi_v0 = 0.0;
    gm_bound_case cs = {GM_BFORM_PAPER, GM_TUNE_NONE, GM_COMB_ABS,
                        GM_COMB_ABS};
    static const double pads[3] = {1.0, 3.0, 0.0};
    double Ap[3] = {NAN, NAN, NAN};
    for (int k = 0; k < 3; k++) {
        o.v0_pad_periods = pads[k];
        gm_results r = {0};
        gm_bound_diag d;
        gm_err_clear(&e);
        st = bound_run(&lv, &sc, 1, &cs, &o, &r, &d, &e);
        CHECK(st == 0, "bound_run with v0 padding %.0f periods (%s)", pads[k],
              e.msg);
        if (!st)
            Ap[k] = d.A_peak[0];
        if (!st)
            bound_diag_free(&d);
        gm_results_free(&r);
    }
    CHECK_REL(Ap[0], want, 1e-6, "bound_run, pad 1 period: A^P = closed-form "
              "residual spectrum %.9g", want);
    CHECK_REL(Ap[1], want, 1e-6, "bound_run, pad 3 periods: the same (the "
              "residual peak is caught within one)");
    CHECK(Ap[2] < 0.95 * want,
          "bound_run, pad_periods = 0: A^P %.6g is the in-pulse peak, below "
          "the residual %.6g by %.1f %%", Ap[2], want,
          100 * (1 - Ap[2] / want));
    /* the in-pulse peak at 2 f0: 0.99051249 A0 by a Duhamel integration
       in numpy (4e5 trapezoid steps over the pulse, computed once) */
    CHECK_REL(Ap[2], 0.99051249 * A0, 1e-6, "bound_run, pad_periods = 0: "
              "A^P is the in-pulse peak at 2 f0 of an independent "
              "integration");
    o.v0_pad_periods = -1;
    gm_results r = {0};
    st = bound_run(&lv, &sc, 1, &cs, &o, &r, NULL, &e);
    CHECK(st == GMSS_E_ARG && strstr(e.msg, "padding"),
          "bound_run refuses a negative v0 padding: %s", e.msg);
    gm_results_free(&r);
    free(a);
}

/* ---- 9. interface acceleration of the truncation corrections ------------
 * One interface component, L = 2 LV modes: a rigid mode with Qdd_0(t) = 1
 * (t > 0) and an elastic 5 Hz mode with Qdd_1(t) = sin(2 pi 5 t), Psi =
 * {0.8, -0.5}, dt = 1 ms.  Closed form: Rdd(t) = 0.8 - 0.5 sin(2 pi 5 t),
 * peak 1.3 at t = 0.15 s (sample 150); [J-41] with omega1 v0 = g given:
 * RSS sqrt(0.8^2 + (0.5 g)^2), ABS 0.8 + 0.5 g.  One spacecraft mode,
 * points 1 (interface, phi = 0) and 2 (phi_T1 = 0.6), phi_R = 1 in T1,
 * m_si = 0.5: the T1 residual r = 1 - 0.6 x 0.5 = 0.7, so the absolute
 * acceleration bound is omega^2 0.6 Q_s + 0.7 Rdd at point 2 and Rdd at
 * point 1. */
typedef struct rdd_log {
    int nwarn;
    char last[1024];
} rdd_log;

static void rdd_log_fn(void *user, int level, const char *msg)
{
    rdd_log *w = user;
    if (level == GMSS_LOG_WARNING && strstr(msg, "[J-41]")) {
        w->nwarn++;
        snprintf(w->last, sizeof w->last, "%s", msg);
    }
}

/* The dynamic residual (core/bound.c rdd_dyn_compute; doc/bounds.md
 * "Truncated spacecraft: dynamic residual"), closed form: one rigid LV mode
 * with Qdd = 1 from t = 0 (a step of the interface acceleration Psi = 0.8)
 * and a spacecraft whose highest kept mode is at f_S = 10 Hz, xi = 0.05.
 * An oscillator at any f >= f_S driven by the step peaks at
 *     omega^2 z_max = 0.8 (1 + exp(-pi xi / sqrt(1 - xi^2)))
 * (the step overshoot), and the 5 s record lets the oscillation decay
 * (xi omega T >= 15.7) before the release at its end, so that is the
 * scan's maximum; sampled at 100 points per cycle at 10 Hz the peak
 * between samples is missed by at most 1 - cos(pi / 100) = 4.9e-4.  The
 * residual (phi_R - phi m) at point 2 multiplies it: the acceleration bound
 * there = omega^2 phi Q_s + 0.7 A. */
static void test_rdd_dyn(void)
{
    enum { NT = 5001 };
    static double a[NT];
    const double dt = 1e-3;
    for (int k = 0; k < NT; k++)
        a[k] = 1.0;
    double Om[1] = {0}, xl[1] = {0.02}, Psi[1] = {0.8};
    gm_bound_lv lv = {0};
    lv.L = 1;
    lv.ni = 1;
    lv.Omega = Om;
    lv.xi = xl;
    lv.Psi = Psi;
    lv.nt = NT;
    lv.dt = dt;
    lv.Qdd = a;
    lv.ld_mode = 1;
    lv.ld_time = 1;
    double om = TWO_PI * 10, xs = 0.05, msi = 0.5, Mii = 1.0;
    gm_modeset m;
    memset(&m, 0, sizeof m);
    m.nmode = 1;
    m.mode = calloc(1, sizeof *m.mode);
    m.npoint = 2;
    m.point = calloc(2, sizeof *m.point);
    m.point[0] = (gm_point){1, GM_POINT_GRID, 0};
    m.point[1] = (gm_point){2, GM_POINT_GRID, 0};
    m.shape = calloc(12, sizeof *m.shape);
    m.shape[6 + 0] = 0.6;
    double phiR[2 * 6] = {0};
    phiR[0] = 1;
    phiR[6] = 1;
    gm_bound_sc sc = {0};
    sc.S = 1;
    sc.ni = 1;
    sc.omega = &om;
    sc.xi = &xs;
    sc.m_si = &msi;
    sc.M_ii = &Mii;
    sc.modes = &m;
    sc.phi_R_pt = phiR;
    const gm_bound_case cs[1] = {
        {GM_BFORM_PAPER, GM_TUNE_NONE, GM_COMB_ABS, GM_COMB_ABS}};
    gm_bound_opts o;
    bound_opts_default(&o);
    o.want_members = 0;
    o.base_floor = 0;
    o.massive_floor = 0;
    gm_results r = {0};
    gm_bound_diag d;
    gm_err e = {0};
    int st = bound_run(&lv, &sc, 1, cs, &o, &r, &d, &e);
    CHECK(st == 0, "dynamic residual: bound_run runs (%s)", st ? e.msg : "ok");
    if (st == 0) {
        const double pi = acos(-1.0);
        const double want = 0.8 * (1 + exp(-pi * xs / sqrt(1 - xs * xs)));
        const double miss = 1 - cos(pi / 100); /* sampling, at 10 Hz */
        CHECK(d.Rdd_dyn[0] <= want * (1 + 1e-12) &&
                  d.Rdd_dyn[0] >= want * (1 - miss),
              "Rdd_dyn = 0.8 (1 + exp(-pi xi/sqrt(1-xi^2))) = %.6g (the step "
              "overshoot), got %.6g at %.4g Hz", want, d.Rdd_dyn[0],
              d.Rdd_dyn_f[0]);
        CHECK(fabs(d.Rdd_dyn_f0 - 10) < 1e-12,
              "the scan starts at f_S = 10 Hz (%.12g)", d.Rdd_dyn_f0);
        CHECK(d.Rdd_dyn_xi == xs, "with the kept modes' damping (%g)",
              d.Rdd_dyn_xi);
        CHECK_REL(d.Rdd_peak[0], 0.8, 1e-14, "the peak is 0.8 (the step)");
        const gm_gridres *ga = NULL;
        for (int32_t q = 0; q < r.set[0].ngridres; q++)
            if (r.set[0].gridres[q].quantity == GM_QTY_ACCELERATION)
                ga = &r.set[0].gridres[q];
        double rj = fmax(d.Rdd_abs[0], d.Rdd_peak[0]); /* interface_acc max */
        CHECK(ga && fabs(ga->value[0] - rj) <= 1e-12 * rj,
              "at the interface DOF the bound stays Rdd of the rule, %.6g "
              "(got %.6g)", rj, ga ? ga->value[0] : NAN);
        double w2 =
            om * om * 0.6 * d.cd[0].Q_s[0] + 0.7 * fmax(rj, d.Rdd_dyn[0]);
        CHECK(ga && fabs(ga->value[6] - w2) <= 1e-12 * w2,
              "at point 2 = omega^2 phi Q_s + 0.7 Rdd_dyn = %.6g (got %.6g)",
              w2, ga ? ga->value[6] : NAN);
        bound_diag_free(&d);
        gm_results_free(&r);
    }
    gm_modeset_free(&m);
}

static void test_interface_acc(void)
{
    enum { NT = 1001 };
    static double a[2 * NT];
    const double dt = 1e-3, f1 = 5.0;
    for (int k = 0; k < NT; k++) {
        a[0 + 2 * k] = k == 0 ? 0.0 : 1.0;
        a[1 + 2 * k] = sin(TWO_PI * f1 * k * dt);
    }
    double Om[2] = {0, TWO_PI * f1}, xl[2] = {0.02, 0.02},
           Psi[2] = {0.8, -0.5};
    gm_bound_lv lv = {0};
    lv.L = 2;
    lv.ni = 1;
    lv.Omega = Om;
    lv.xi = xl;
    lv.Psi = Psi;
    lv.nt = NT;
    lv.dt = dt;
    lv.Qdd = a;
    lv.ld_mode = 1;
    lv.ld_time = 2;
    double om = TWO_PI * 8, xs = 0.02, msi = 0.5, Mii = 1.0;
    gm_modeset m;
    memset(&m, 0, sizeof m);
    m.nmode = 1;
    m.mode = calloc(1, sizeof *m.mode);
    m.npoint = 2;
    m.point = calloc(2, sizeof *m.point);
    m.point[0] = (gm_point){1, GM_POINT_GRID, 0};
    m.point[1] = (gm_point){2, GM_POINT_GRID, 0};
    m.shape = calloc(12, sizeof *m.shape);
    m.shape[6 + 0] = 0.6;
    double phiR[2 * 6] = {0};
    phiR[0] = 1; /* point 1, T1 */
    phiR[6] = 1; /* point 2, T1 */
    gm_bound_sc sc = {0};
    sc.S = 1;
    sc.ni = 1;
    sc.omega = &om;
    sc.xi = &xs;
    sc.m_si = &msi;
    sc.M_ii = &Mii;
    sc.modes = &m;
    sc.phi_R_pt = phiR;
    const gm_bound_case cs[2] = {
        {GM_BFORM_PAPER, GM_TUNE_NONE, GM_COMB_RSS, GM_COMB_RSS},
        {GM_BFORM_PAPER, GM_TUNE_NONE, GM_COMB_ABS, GM_COMB_RSS}};
    const double peak = 1.3;
    const double gv[2] = {0.1, 10.0}; /* [J-41] below / above the peak */
    for (int gi = 0; gi < 2; gi++) {
        double g = gv[gi], w1v0[2] = {0, g};
        double j41[2] = {sqrt(0.64 + 0.25 * g * g), 0.8 + 0.5 * g};
        double acc1[3][2], acc2[3][2], qs[3][2], dyn[3][2];
        for (int rule = 0; rule < 3; rule++) {
            gm_bound_opts o;
            bound_opts_default(&o);
            o.want_members = 0;
            o.v0_rule = GM_V0_GIVEN;
            o.w1v0_given = w1v0;
            o.rdd_rule = (gm_bound_rdd)rule;
            rdd_log wl = {0, ""};
            o.log = (gm_log){rdd_log_fn, &wl};
            gm_results r = {0};
            gm_bound_diag d;
            gm_err e = {0};
            int st = bound_run(&lv, &sc, 2, cs, &o, &r, &d, &e);
            CHECK(st == 0, "interface_acc: rule %d runs (%s)", rule,
                  st ? e.msg : "ok");
            if (st)
                continue;
            CHECK_REL(d.Rdd_peak[0], peak, 1e-14,
                      "max_t|sum_l Psi_l Qdd_l(t)| = 0.8 + 0.5 (closed form)");
            CHECK(fabs(d.Rdd_peak_t[0] - 0.15) < 1e-12,
                  "its time 0.15 s (%.6g)", d.Rdd_peak_t[0]);
            CHECK_REL(d.Rdd_rss[0], j41[0], 1e-14, "[J-41] RSS");
            CHECK_REL(d.Rdd_abs[0], j41[1], 1e-14, "[J-41] ABS");
            int below = j41[0] < peak;
            CHECK(d.Rdd_below == below && wl.nwarn == below,
                  "g = %g: [J-41] RSS %.6g %s the peak: bit %d, %d warning(s)"
                  " (%s)", g, j41[0], below ? "below" : "above",
                  d.Rdd_below, wl.nwarn, wl.last);
            if (below)
                CHECK(strstr(wl.last, "0.801561") && strstr(wl.last, "1.3") &&
                          strstr(wl.last, "t = 0.15"),
                      "the warning names both numbers and the time (%s)",
                      wl.last);
            for (int c = 0; c < 2; c++) {
                const gm_gridres *ga = NULL;
                for (int32_t q = 0; q < r.set[c].ngridres; q++)
                    if (r.set[c].gridres[q].quantity == GM_QTY_ACCELERATION)
                        ga = &r.set[c].gridres[q];
                acc1[rule][c] = ga ? ga->value[0] : NAN;
                acc2[rule][c] = ga ? ga->value[6] : NAN;
                qs[rule][c] = d.cd[c].Q_s[0];
                dyn[rule][c] = d.Rdd_dyn[0]; /* test_rdd_dyn checks it */
            }
            bound_diag_free(&d);
            gm_results_free(&r);
        }
        for (int c = 0; c < 2; c++) {
            double want[3] = {j41[c], peak, fmax(j41[c], peak)};
            for (int rule = 0; rule < 3; rule++) {
                CHECK_REL(acc1[rule][c], want[rule], 1e-13,
                          "g = %g, LV %s, rule %d: acceleration bound at the "
                          "interface = Rdd", g, c ? "ABS" : "RSS", rule);
                /* the residual's Rdd: the rule's raised to the dynamic
                   residual's (doc/bounds.md "Truncated spacecraft") */
                CHECK_REL(acc2[rule][c],
                          om * om * 0.6 * qs[rule][c] +
                              0.7 * fmax(want[rule], dyn[rule][c]),
                          1e-12, "g = %g, LV %s, rule %d: at point 2 = "
                          "omega^2 phi Q_s + 0.7 max(Rdd, Rdd_dyn %.6g)", g,
                          c ? "ABS" : "RSS", rule, dyn[rule][c]);
            }
        }
    }
    gm_modeset_free(&m);
}

/* The rigid-body part of [J-41] does not depend on the basis of the
 * rigid-body subspace: two rigid modes, n_i = 2, interface accelerations
 * a(t) = 1 (t > 0) and b(t) = sin(2 pi 3 t); basis 1 Psi = I with Qdd =
 * (a, b), basis 2 Psi' = R(30 deg), Qdd' = R^T (a, b) — the same motion.
 * Closed form: the rigid term per component = max|a| = 1, max|b| = 1 in
 * both bases (per-mode terms Psi_il max|Qdd_l| would give 1 in basis 1 and
 * sqrt((c max|Qdd'_1|)^2 + (s max|Qdd'_2|)^2) = 1.37 in basis 2). */
static void test_rdd_rigid_basis(void)
{
    enum { NT = 1001 };
    static double a[2][2 * NT];
    const double dt = 1e-3, th = M_PI / 6, cs = cos(th), sn = sin(th);
    for (int k = 0; k < NT; k++) {
        double x = k == 0 ? 0.0 : 1.0, y = sin(TWO_PI * 3 * k * dt);
        a[0][0 + 2 * k] = x;
        a[0][1 + 2 * k] = y;
        a[1][0 + 2 * k] = cs * x + sn * y; /* R^T (x, y) */
        a[1][1 + 2 * k] = -sn * x + cs * y;
    }
    /* Psi ni x L column-major: basis 2 columns = the columns of R */
    double Psi[2][4] = {{1, 0, 0, 1}, {cs, sn, -sn, cs}};
    double Om[2] = {0, 0}, xl[2] = {0.02, 0.02};
    double om = TWO_PI * 8, xs = 0.02, msi[2] = {0.3, 0.2}, Mii[4] = {1, 0,
                                                                      0, 1};
    const gm_bound_case cs1 = {GM_BFORM_PAPER, GM_TUNE_NONE, GM_COMB_RSS,
                               GM_COMB_RSS};
    double rss[2][2] = {{0}}, ab[2][2] = {{0}};
    for (int b = 0; b < 2; b++) {
        gm_bound_lv lv = {0};
        lv.L = 2;
        lv.ni = 2;
        lv.Omega = Om;
        lv.xi = xl;
        lv.Psi = Psi[b];
        lv.nt = NT;
        lv.dt = dt;
        lv.Qdd = a[b];
        lv.ld_mode = 1;
        lv.ld_time = 2;
        gm_bound_sc sc = {0};
        sc.S = 1;
        sc.ni = 2;
        sc.omega = &om;
        sc.xi = &xs;
        sc.m_si = msi;
        sc.M_ii = Mii;
        gm_bound_opts o;
        bound_opts_default(&o);
        o.want_members = 0;
        o.want_grids = 0;
        gm_results r = {0};
        gm_bound_diag d;
        gm_err e = {0};
        int st = bound_run(&lv, &sc, 1, &cs1, &o, &r, &d, &e);
        CHECK(st == 0, "rigid basis %d runs (%s)", b + 1, st ? e.msg : "ok");
        if (st)
            continue;
        for (int i = 0; i < 2; i++) {
            rss[b][i] = d.Rdd_rss[i];
            ab[b][i] = d.Rdd_abs[i];
        }
        bound_diag_free(&d);
        gm_results_free(&r);
    }
    for (int i = 0; i < 2; i++)
        CHECK(fabs(rss[0][i] - 1) < 1e-14 && fabs(rss[1][i] - 1) < 1e-14 &&
                  fabs(ab[0][i] - 1) < 1e-14 && fabs(ab[1][i] - 1) < 1e-14,
              "[J-41] rigid term, component %d: %.15g (basis 1), %.15g "
              "(basis 2, rotated 30 deg) = max|a|, max|b| = 1", i + 1,
              rss[0][i], rss[1][i]);
}

/* ==== basis invariance (issue 15) ==========================================
 * Any orthonormal rotation of the rigid-body LV modes (the modal
 * accelerations rotated alike: Psi_R' = Psi_R Q, Qdd_R' = Q^T Qdd_R, the
 * interface motion sum_l Psi_il Qdd_l(t) unchanged) is an equally valid
 * delivery, and so is a rotation inside a cluster of degenerate elastic LV
 * modes (equal Omega and xi).  Every output of bound_run — Q_s, the pair
 * matrix (its rigid / cluster terms lumped in the first column of the
 * subspace), tuning, dominant pairs, the interface accelerations and every
 * result-set value — must not change.  The reference is the unrotated run
 * of the same problem (the property under test is the invariance itself);
 * the values of the rigid term are checked against closed forms and RK4 in
 * test_rigid_term. */

#define INV_LMAX 16
#define INV_S 5
#define INV_NP 3
#define INV_NIT 4
#define INV_NC 3

typedef struct inv_prob {
    int ni, nrig, L;
    long nt;
    double dt;
    double Om[INV_LMAX], xl[INV_LMAX], Psi[6 * INV_LMAX], M0[36];
    double om[INV_S], xs[INV_S], msi[INV_S * 6], Mii[36];
    double *a; /* time-major a[l + L k] */
    double phiR[INV_NP * 6 * 6], ltm[INV_NIT * INV_NC * 6];
    const double *ltmv[1];
    gm_modeset ms;
    gm_bound_lv lv;
    gm_bound_sc sc;
} inv_prob;

static double inv_rand(unsigned long long *s) /* uniform in [-1, 1) */
{
    *s = *s * 6364136223846793005ULL + 1442695040888963407ULL;
    return (double)(*s >> 11) / 4503599627370496.0 - 1.0;
}

/* ni = nrig rigid modes, then elastic modes (Hz); the pairs at 3.1 Hz and
 * 9 Hz are exactly degenerate (equal Omega and xi). */
static const double inv_fel[] = {2.5, 3.1, 3.1, 6.0, 9.0, 9.0, 14.0, 21.0};
#define INV_NEL ((int)(sizeof inv_fel / sizeof *inv_fel))

static void inv_build(inv_prob *z, int ni, unsigned long long seed)
{
    memset(z, 0, sizeof *z);
    unsigned long long r = seed;
    z->ni = ni;
    z->nrig = ni;
    z->L = ni + INV_NEL;
    z->dt = 0.002;
    z->nt = 4000;
    int L = z->L, S = INV_S;
    for (int l = 0; l < L; l++) {
        z->Om[l] = l < ni ? 0 : TWO_PI * inv_fel[l - ni];
        z->xl[l] = 0.02;
        for (int i = 0; i < ni; i++)
            z->Psi[i + ni * l] = 0.8 * inv_rand(&r) + (i == l ? 1.0 : 0.0);
    }
    double fs[INV_S] = {3.0, 4.5, 8.8, 13.0, 30.0};
    for (int s = 0; s < S; s++) {
        z->om[s] = TWO_PI * fs[s];
        z->xs[s] = 0.02;
        for (int i = 0; i < ni; i++)
            z->msi[s + S * i] = 0.3 * inv_rand(&r);
    }
    for (int i = 0; i < ni; i++)
        for (int j = 0; j < ni; j++) {
            double v = i == j ? 1.0 : 0.0; /* M_res = I */
            for (int s = 0; s < S; s++)
                v += z->msi[s + S * i] * z->msi[s + S * j];
            z->Mii[i + ni * j] = v;
            z->M0[i + ni * j] = i == j ? 0.3 : 0.02;
        }
    z->a = calloc((size_t)z->nt * L, sizeof *z->a);
    double amp[INV_LMAX], ph[INV_LMAX], fr[INV_LMAX];
    for (int l = 0; l < L; l++) {
        amp[l] = 1 + 0.5 * inv_rand(&r);
        ph[l] = M_PI * inv_rand(&r);
        fr[l] = 0.7 + 0.3 * inv_rand(&r);
    }
    for (long k = 0; k < z->nt; k++) {
        double t = k * z->dt;
        for (int l = 0; l < L; l++) {
            double v;
            if (l < ni) /* thrust-like ramp-step + a slow oscillation */
                v = amp[l] * (t < 0.1 ? t / 0.1 : 1.0) +
                    0.5 * sin(TWO_PI * fr[l] * t + ph[l]);
            else /* free decay + a forced oscillation with its own phase */
                v = amp[l] * decay_acc(z->Om[l], 0.02, 1, t) +
                    0.3 * sin(TWO_PI * 4.2 * t + ph[l]) * (t < 2);
            z->a[l + L * k] = v;
        }
    }
    z->lv = (gm_bound_lv){0};
    z->lv.L = L;
    z->lv.ni = ni;
    z->lv.Omega = z->Om;
    z->lv.xi = z->xl;
    z->lv.Psi = z->Psi;
    z->lv.M0 = z->M0;
    z->lv.nt = z->nt;
    z->lv.dt = z->dt;
    z->lv.Qdd = z->a;
    z->lv.ld_mode = 1;
    z->lv.ld_time = L;
    gm_modeset *m = &z->ms;
    m->nmode = S;
    m->mode = calloc(S, sizeof *m->mode);
    m->npoint = INV_NP;
    m->point = calloc(INV_NP, sizeof *m->point);
    for (int p = 0; p < INV_NP; p++)
        m->point[p] = (gm_point){10 * (p + 1), GM_POINT_GRID, 0};
    m->shape = calloc((size_t)S * INV_NP * 6, sizeof *m->shape);
    for (int k = 0; k < S * INV_NP * 6; k++)
        m->shape[k] = inv_rand(&r);
    m->nelemres = 1;
    m->elemres = calloc(1, sizeof *m->elemres);
    gm_elemres *er = &m->elemres[0];
    snprintf(er->table, sizeof er->table, "OEF1X");
    snprintf(er->etype, sizeof er->etype, "CBAR");
    er->kind = GM_RES_FORCE;
    er->ncomp = INV_NC;
    er->comp = calloc(INV_NC, sizeof *er->comp);
    snprintf(er->comp[0], GM_NAME_MAX, "AF");
    snprintf(er->comp[1], GM_NAME_MAX, "BM1A");
    snprintf(er->comp[2], GM_NAME_MAX, "TS1");
    er->nitem = INV_NIT;
    er->eid = calloc(INV_NIT, sizeof *er->eid);
    er->sub = calloc(INV_NIT, sizeof *er->sub);
    for (int it = 0; it < INV_NIT; it++)
        er->eid[it] = 100 + it;
    er->nmode = S;
    er->value = calloc((size_t)S * INV_NIT * INV_NC, sizeof *er->value);
    for (int k = 0; k < S * INV_NIT * INV_NC; k++)
        er->value[k] = 1e3 * inv_rand(&r);
    for (int k = 0; k < INV_NP * 6 * ni; k++)
        z->phiR[k] = inv_rand(&r);
    for (int k = 0; k < INV_NIT * INV_NC * ni; k++)
        z->ltm[k] = 10 * inv_rand(&r);
    z->ltmv[0] = z->ltm;
    z->sc = (gm_bound_sc){0};
    z->sc.S = S;
    z->sc.ni = ni;
    z->sc.omega = z->om;
    z->sc.xi = z->xs;
    z->sc.m_si = z->msi;
    z->sc.M_ii = z->Mii;
    z->sc.modes = m;
    z->sc.phi_R_pt = z->phiR;
    z->sc.ltm_static = z->ltmv;
}

static void inv_free(inv_prob *z)
{
    free(z->a);
    gm_modeset_free(&z->ms);
}

/* Random orthogonal n x n Q (column-major), reflections included. */
static void inv_orth(int n, unsigned long long *r, double *Q)
{
    for (int k = 0; k < n * n; k++)
        Q[k] = inv_rand(r);
    for (int j = 0; j < n; j++) { /* modified Gram-Schmidt */
        for (int i = 0; i < j; i++) {
            double d = 0;
            for (int k = 0; k < n; k++)
                d += Q[k + n * i] * Q[k + n * j];
            for (int k = 0; k < n; k++)
                Q[k + n * j] -= d * Q[k + n * i];
        }
        double nn = sqrt(sum_sq((size_t)n, Q + n * j));
        for (int k = 0; k < n; k++)
            Q[k + n * j] /= nn;
    }
}

/* Rotate LV modes idx[0..n) of z by Q: Psi' = Psi Q, Qdd' = Q^T Qdd. */
static void inv_rotate(inv_prob *z, int n, const int *idx, const double *Q)
{
    int ni = z->ni, L = z->L;
    double P[6 * INV_LMAX], a[INV_LMAX];
    for (int j = 0; j < n; j++)
        for (int i = 0; i < ni; i++) {
            double v = 0;
            for (int k = 0; k < n; k++)
                v += z->Psi[i + ni * idx[k]] * Q[k + n * j];
            P[i + ni * j] = v;
        }
    for (int j = 0; j < n; j++)
        for (int i = 0; i < ni; i++)
            z->Psi[i + ni * idx[j]] = P[i + ni * j];
    for (long t = 0; t < z->nt; t++) {
        for (int j = 0; j < n; j++) {
            double v = 0;
            for (int k = 0; k < n; k++)
                v += Q[k + n * j] * z->a[idx[k] + L * t];
            a[j] = v;
        }
        for (int j = 0; j < n; j++)
            z->a[idx[j] + L * t] = a[j];
    }
}

/* Cases: every form x tuning x LV rule, the SC rule cycling. */
static int inv_cases(gm_bound_case *cs)
{
    int n = 0;
    for (int f = 0; f < 3; f++)
        for (int t = 0; t < 3; t++)
            for (int lr = 0; lr < 4; lr++)
                cs[n++] = (gm_bound_case){(gm_bound_form)f, (gm_bound_tune)t,
                                          (gm_bound_comb)lr,
                                          (gm_bound_comb)((f + t + lr) % 3)};
    return n;
}

static void inv_opts(gm_bound_opts *o, const double *fa, const double *fb,
                     const double *W2, const double *W1)
{
    bound_opts_default(o);
    o->tune_step = 0.02; /* 11 steps: enough to exercise the argmax */
    o->w_lv = (gm_bound_weight){0, 3, 3, fa, fb, W2, 0};
    o->w_sc = (gm_bound_weight){0, 3, 0, fa, NULL, W1, 0};
    o->max_threads = 2;
}

/* Largest |x - y| / scale over n values (NaN == NaN). */
static double inv_dev(size_t n, const double *x, const double *y)
{
    double sc = 0, w = 0;
    for (size_t k = 0; k < n; k++)
        if (isfinite(x[k]))
            sc = fmax(sc, fabs(x[k]));
    for (size_t k = 0; k < n; k++) {
        if (isnan(x[k]) && isnan(y[k]))
            continue;
        double d = fabs(x[k] - y[k]);
        w = fmax(w, sc > 0 ? d / sc : d);
        if (!isfinite(d))
            w = INFINITY;
    }
    return w;
}

/* Worst relative deviation between two runs over every output; *what names
 * the first output at the worst. */
static double inv_compare(const gm_bound_diag *d1, const gm_results *r1,
                          const gm_bound_diag *d2, const gm_results *r2,
                          char *what, size_t cap, double *wbound)
{
    double worst = 0, wb = 0;
    snprintf(what, cap, "-");
#define INV_NOTE(v, ...)                                                     \
    do {                                                                     \
        double v_ = (v);                                                     \
        if (v_ > worst) {                                                    \
            worst = v_;                                                      \
            snprintf(what, cap, __VA_ARGS__);                                \
        }                                                                    \
    } while (0)
    int S = d1->S, L = d1->L;
    INV_NOTE(inv_dev((size_t)d1->ni, d1->Rdd_rss, d2->Rdd_rss), "Rdd_rss");
    INV_NOTE(inv_dev((size_t)d1->ni, d1->Rdd_abs, d2->Rdd_abs), "Rdd_abs");
    INV_NOTE(inv_dev((size_t)d1->ni, d1->Rdd_peak, d2->Rdd_peak), "Rdd_peak");
    for (int c = 0; c < d1->ncase; c++) {
        const gm_bound_case_diag *a = &d1->cd[c], *b = &d2->cd[c];
        wb = fmax(wb, inv_dev((size_t)S, a->Q_s, b->Q_s));
        INV_NOTE(inv_dev((size_t)S, a->Q_s, b->Q_s), "case %d Q_s", c + 1);
        for (int s = 0; s < S; s++) {
            double x[INV_LMAX], y[INV_LMAX];
            for (int l = 0; l < L; l++) {
                x[l] = a->Q_sl[s + (size_t)S * l];
                y[l] = b->Q_sl[s + (size_t)S * l];
            }
            INV_NOTE(inv_dev((size_t)L, x, y), "case %d Q_sl row %d", c + 1,
                     s + 1);
            for (int k = 0; k < GM_BOUND_NDOM; k++)
                INV_NOTE(a->dom_l[s * GM_BOUND_NDOM + k] !=
                                 b->dom_l[s * GM_BOUND_NDOM + k]
                             ? 1.0 : 0.0,
                         "case %d dominant term %d of mode %d: %d vs %d",
                         c + 1, k + 1, s + 1,
                         a->dom_l[s * GM_BOUND_NDOM + k] + 1,
                         b->dom_l[s * GM_BOUND_NDOM + k] + 1);
            INV_NOTE(inv_dev(GM_BOUND_NDOM, a->dom_frac + s * GM_BOUND_NDOM,
                             b->dom_frac + s * GM_BOUND_NDOM),
                     "case %d dom_frac mode %d", c + 1, s + 1);
            if (a->local_l)
                INV_NOTE(a->local_l[s] != b->local_l[s] ? 1.0 : 0.0,
                         "case %d local tuning of mode %d", c + 1, s + 1);
        }
        INV_NOTE(fabs(a->alpha - b->alpha), "case %d alpha", c + 1);
        if (a->ncurve == b->ncurve)
            INV_NOTE(inv_dev((size_t)a->ncurve, a->curve_qbar, b->curve_qbar),
                     "case %d Qbar curve", c + 1);
        double t1[4] = {a->trunc_acc_max, a->trunc_load_max, a->trunc_acc_rel,
                        a->trunc_load_rel};
        double t2[4] = {b->trunc_acc_max, b->trunc_load_max, b->trunc_acc_rel,
                        b->trunc_load_rel};
        for (int k = 0; k < 4; k++)
            INV_NOTE(inv_dev(1, &t1[k], &t2[k]), "case %d truncation diag %d",
                     c + 1, k);
    }
    for (int k = 0; k < r1->nset && k < r2->nset; k++) {
        const gm_resultset *a = &r1->set[k], *b = &r2->set[k];
        for (int g = 0; g < a->ngridres; g++)
            wb = fmax(wb, inv_dev((size_t)a->gridres[g].npoint * 6,
                                  a->gridres[g].value, b->gridres[g].value));
        for (int j = 0; j < a->nelemres; j++)
            wb = fmax(wb, inv_dev((size_t)a->elemres[j].nitem *
                                      (size_t)a->elemres[j].ncomp,
                                  a->elemres[j].value, b->elemres[j].value));
        for (int g = 0; g < a->ngridres; g++)
            INV_NOTE(inv_dev((size_t)a->gridres[g].npoint * 6,
                             a->gridres[g].value, b->gridres[g].value),
                     "set %d grid results %d", k + 1, g + 1);
        for (int j = 0; j < a->nelemres; j++)
            INV_NOTE(inv_dev((size_t)a->elemres[j].nitem *
                                 (size_t)a->elemres[j].ncomp,
                             a->elemres[j].value, b->elemres[j].value),
                     "set %d element results %d", k + 1, j + 1);
        INV_NOTE(strcmp(a->subtitle, b->subtitle) ? 1.0 : 0.0,
                 "set %d subtitle", k + 1);
    }
#undef INV_NOTE
    *wbound = wb;
    return worst;
}

static int inv_run(inv_prob *z, gm_bound_diag *d, gm_results *r, gm_err *e)
{
    static const double fa[3] = {0, 10, 100}, fb[3] = {0, 10, 100};
    static const double W2[9] = {1.2, 0.8, 1.0, 0.9, 1.3, 0.7, 1.1, 1.0, 0.6};
    static const double W1[3] = {1.1, 0.9, 1.2};
    gm_bound_case cs[GM_BOUND_MAX_CASES];
    int nc = inv_cases(cs);
    gm_bound_opts o;
    inv_opts(&o, fa, fb, W2, W1);
    memset(r, 0, sizeof *r);
    return bound_run(&z->lv, &z->sc, nc, cs, &o, r, d, e);
}

static void test_basis_invariance(void)
{
    static const int nis[2] = {3, 6};
    static const unsigned long long seeds[3] = {11, 2027, 987654321};
    /* under valgrind (check.h) the 3-rigid-mode set only: the 6-mode one
       runs the same code with a larger rigid subspace (the plain and ASan
       runs check both; ~25 s of valgrind time, session 11) */
    int nset = check_under_valgrind() ? 1 : 2;
    for (int a = 0; a < nset; a++) {
        int ni = nis[a];
        inv_prob z0;
        inv_build(&z0, ni, 7 + (unsigned long long)ni);
        gm_bound_diag d0;
        gm_results r0;
        gm_err e = {0};
        int st = inv_run(&z0, &d0, &r0, &e);
        CHECK(st == 0, "invariance, %d rigid modes: reference run (%s)", ni,
              st ? e.msg : "ok");
        if (st) {
            inv_free(&z0);
            continue;
        }
        int nseed = check_under_valgrind() ? 1 : 3; /* check.h */
        for (int kind = 0; kind < 2; kind++)
            for (int k = 0; k < nseed; k++) {
                inv_prob z;
                inv_build(&z, ni, 7 + (unsigned long long)ni);
                unsigned long long r = seeds[k] + 31 * kind;
                double Q[36];
                int idx[6];
                for (int j = 0; j < ni; j++)
                    idx[j] = j;
                if (kind == 0) { /* the rigid-body subspace */
                    inv_orth(ni, &r, Q);
                    inv_rotate(&z, ni, idx, Q);
                } else { /* both degenerate elastic pairs */
                    int p1[2] = {ni + 1, ni + 2}, p2[2] = {ni + 4, ni + 5};
                    inv_orth(2, &r, Q);
                    inv_rotate(&z, 2, p1, Q);
                    inv_orth(2, &r, Q);
                    inv_rotate(&z, 2, p2, Q);
                }
                gm_bound_diag d;
                gm_results rr;
                st = inv_run(&z, &d, &rr, &e);
                char what[160];
                double wb = INFINITY;
                double w = st ? INFINITY
                              : inv_compare(&d0, &r0, &d, &rr, what,
                                            sizeof what, &wb);
                CHECK(st == 0 && w < 1e-9,
                      "invariance, %d rigid modes, random rotation of the "
                      "%s (seed %llu), 36 cases: bounds (Q_s, result sets) "
                      "deviate by %.3g, every output by %.3g (%s)", ni,
                      kind ? "two degenerate elastic pairs"
                           : "rigid-body basis",
                      seeds[k], wb, w, st ? e.msg : what);
                if (!st) {
                    bound_diag_free(&d);
                    gm_results_free(&rr);
                }
                inv_free(&z);
            }
        bound_diag_free(&d0);
        gm_results_free(&r0);
        inv_free(&z0);
    }
}

/* The rigid-body term itself (method §5, Correction), against closed forms
 * and RK4, in a rotated basis (3 rigid modes, n_i = 3).
 * (a) Interface acceleration a step R''_i(t) = c_i (sample 0 = 0, so a ramp
 *     over dt): spacecraft mode s sees the base step A_s = m_si^T c, whose
 *     peak relative displacement is (A_s / w^2)(1 + exp(-pi xi /
 *     sqrt(1 - xi^2))) (the ramp over dt lowers it by (w dt)^2 / 24 =
 *     4e-7 here).
 * (b) General histories: the term = RK4 of the SDOF (w_s, xi_s) under
 *     sum_l (Psi_l^T m_is) Qdd_l(t). */
static void test_rigid_term(void)
{
    enum { NR = 3, NT = 40001, S2 = 2 };
    const double dt = 1e-4;
    unsigned long long rs = 424242;
    double Q[9], c[NR] = {0.7, -1.3, 0.4}, Om[NR] = {0, 0, 0};
    double xl[NR] = {0.02, 0.02, 0.02};
    inv_orth(NR, &rs, Q);
    double om[S2] = {TWO_PI * 5, TWO_PI * 11}, xs[S2] = {0.03, 0.03};
    double msi[S2 * NR] = {0.3, -0.2, 0.5, 0.1, -0.4, 0.25}, Mii[9];
    for (int i = 0; i < NR; i++)
        for (int j = 0; j < NR; j++) {
            double v = i == j ? 2.0 : 0.0;
            for (int s = 0; s < S2; s++)
                v += msi[s + S2 * i] * msi[s + S2 * j];
            Mii[i + NR * j] = v;
        }
    double *a = calloc((size_t)NT * NR, sizeof *a);
    for (int part = 0; part < 2; part++) {
        /* Psi = Q (orthogonal): Qdd = Q^T R''(t) reproduces R''(t) */
        for (long k = 0; k < NT; k++) {
            double t = k * dt, R[NR];
            for (int i = 0; i < NR; i++)
                R[i] = part == 0 ? (k ? c[i] : 0.0)
                       : t < 2.0 ? c[i] * (t < 0.05 ? t / 0.05 : 1.0) +
                                       0.4 * sin(TWO_PI * (1.5 + i) * t + i)
                                 : 0.0;
            for (int l = 0; l < NR; l++) {
                double v = 0;
                for (int i = 0; i < NR; i++)
                    v += Q[i + NR * l] * R[i];
                a[l + NR * k] = v;
            }
        }
        gm_bound_lv lv = {0};
        lv.L = NR;
        lv.ni = NR;
        lv.Omega = Om;
        lv.xi = xl;
        lv.Psi = Q;
        lv.nt = NT;
        lv.dt = dt;
        lv.Qdd = a;
        lv.ld_mode = 1;
        lv.ld_time = NR;
        gm_bound_sc sc = {0};
        sc.S = S2;
        sc.ni = NR;
        sc.omega = om;
        sc.xi = xs;
        sc.m_si = msi;
        sc.M_ii = Mii;
        gm_bound_opts o;
        bound_opts_default(&o);
        o.want_members = 0;
        o.want_grids = 0;
        gm_bound_case cs[3] = {
            {GM_BFORM_PAPER, GM_TUNE_NONE, GM_COMB_ABS, GM_COMB_RSS},
            {GM_BFORM_EXACT, GM_TUNE_NONE, GM_COMB_RSS, GM_COMB_RSS},
            {GM_BFORM_SRS_COUPLED, GM_TUNE_NONE, GM_COMB_QSRSS, GM_COMB_RSS}};
        gm_results r = {0};
        gm_bound_diag d;
        gm_err e = {0};
        int st = bound_run(&lv, &sc, 3, cs, &o, &r, &d, &e);
        CHECK(st == 0, "rigid term %s: bound runs (%s)",
              part ? "(b)" : "(a)", st ? e.msg : "ok");
        if (st)
            continue;
        for (int s = 0; s < S2; s++) {
            double A = 0, want;
            for (int i = 0; i < NR; i++)
                A += msi[s + S2 * i] * c[i];
            if (part == 0) {
                double w = om[s], x = xs[s];
                want = fabs(A) / (w * w) *
                       (1 + exp(-M_PI * x / sqrt(1 - x * x)));
            } else {
                double *h = malloc((size_t)NT * sizeof *h);
                for (long k = 0; k < NT; k++) {
                    double v = 0;
                    for (int l = 0; l < NR; l++) {
                        double g = 0;
                        for (int i = 0; i < NR; i++)
                            g += Q[i + NR * l] * msi[s + S2 * i];
                        v += g * a[l + NR * k];
                    }
                    h[k] = v;
                }
                want = rk4_sdof_peak(h, NT, dt, om[s], xs[s], 4);
                free(h);
            }
            double worst = 0;
            for (int k = 0; k < 3; k++)
                worst = fmax(worst, fabs(d.cd[k].Q_s[s] - want) / want);
            /* the per-mode rule of before, for the record */
            double old_rss = 0, old_abs = 0;
            for (int l = 0; l < NR; l++) {
                double g = 0;
                for (int i = 0; i < NR; i++)
                    g += Q[i + NR * l] * msi[s + S2 * i];
                double Dl = rel_disp_srs(a, NT, dt, NR, l, om[s] / TWO_PI,
                                         xs[s]);
                old_rss += g * g * Dl * Dl;
                old_abs += fabs(g) * Dl;
            }
            CHECK(worst < (part ? 1e-6 : 1e-5),
                  "rigid term %s, spacecraft mode %d: Q_s (ABS, RSS, QS+RSS) "
                  "= %s %.8g (rel %.1e); the per-mode rule gave RSS %.4g, "
                  "ABS %.4g", part ? "(b)" : "(a)", s + 1,
                  part ? "RK4" : "closed form", want, worst, sqrt(old_rss),
                  old_abs);
        }
        CHECK(d.rigid_col == 0 && d.cd[0].Q_sl[S2 * 1] == 0 &&
                  d.cd[0].Q_sl[S2 * 2] == 0 && d.cd[0].dom_l[0] == 0 &&
                  d.cd[0].dom_frac[0] == 1,
              "rigid term %s: one column (rigid_col %d), the other rigid "
              "columns 0, dominant term the rigid body (share %.3g)",
              part ? "(b)" : "(a)", d.rigid_col, d.cd[0].dom_frac[0]);
        bound_diag_free(&d);
        gm_results_free(&r);
    }
    free(a);
}

/* Near-degenerate pairs (doc/bounds.md "Basis invariance"): the 3.1 Hz
 * pair of inv_build delivered in a basis rotated by theta, then split by
 * eps (Omega_2 = Omega_1 (1 + eps)).  Below GM_BOUND_DEGEN_REL the pair is
 * one cluster and the bound does not depend on theta; above it each mode
 * is its own term and the bound follows the basis.  Printed for the
 * record; checked: the cluster's values equal the exact-degenerate ones. */
static void test_near_degenerate(void)
{
    static const double eps[4] = {1e-2, 1e-4, 2e-6, 5e-7};
    static const double th[3] = {0, M_PI / 6, M_PI / 3};
    static const double fa[3] = {0, 10, 100}, fb[3] = {0, 10, 100};
    static const double W2[9] = {1, 1, 1, 1, 1, 1, 1, 1, 1};
    const gm_bound_case cs[2] = {
        {GM_BFORM_PAPER, GM_TUNE_NONE, GM_COMB_RSS, GM_COMB_RSS},
        {GM_BFORM_PAPER, GM_TUNE_NONE, GM_COMB_ABS, GM_COMB_RSS}};
    double ref[2][INV_S] = {{0}}, worst_in = 0;
    printf("# near-degenerate pair (3.1 Hz): Q_s / Q_s(exact degenerate), "
           "min .. max over the basis angle 0, 30, 60 deg\n");
    /* under valgrind (check.h) the reference and the checked split (5e-7)
     * only: the printed splits run the same code (~35 % of test_bound's
     * valgrind time, session 12) */
    const int vg = check_under_valgrind();
    for (int k = -1; k < 4; k++) {
        if (vg && k >= 0 && k < 3)
            continue;
        double lo[2] = {INFINITY, INFINITY}, hi[2] = {0, 0};
        for (int t = 0; t < (k < 0 ? 1 : 3); t++) {
            inv_prob z;
            inv_build(&z, 3, 10);
            int p[2] = {4, 5};
            double Q[4] = {cos(th[t]), sin(th[t]), -sin(th[t]), cos(th[t])};
            inv_rotate(&z, 2, p, Q);
            if (k >= 0)
                z.Om[5] = z.Om[4] * (1 + eps[k]);
            gm_bound_opts o;
            inv_opts(&o, fa, fb, W2, W2);
            o.want_members = 0;
            o.want_grids = 0;
            gm_results r = {0};
            gm_bound_diag d;
            gm_err e = {0};
            int st = bound_run(&z.lv, &z.sc, 2, cs, &o, &r, &d, &e);
            if (st) {
                CHECK(0, "near-degenerate eps %g runs: %s",
                      k < 0 ? 0 : eps[k], e.msg);
                inv_free(&z);
                continue;
            }
            for (int c = 0; c < 2; c++)
                for (int s = 0; s < INV_S; s++) {
                    if (k < 0)
                        ref[c][s] = d.cd[c].Q_s[s];
                    double q = d.cd[c].Q_s[s] / ref[c][s];
                    lo[c] = fmin(lo[c], q);
                    hi[c] = fmax(hi[c], q);
                    if (k == 3)
                        worst_in = fmax(worst_in, fabs(q - 1));
                }
            bound_diag_free(&d);
            gm_results_free(&r);
            inv_free(&z);
        }
        if (k >= 0)
            printf("#   eps %-6g %s  RSS %.4f .. %.4f   ABS %.4f .. %.4f\n",
                   eps[k], eps[k] <= GM_BOUND_DEGEN_REL ? "(cluster) "
                                                        : "(per mode)",
                   lo[0], hi[0], lo[1], hi[1]);
    }
    CHECK(worst_in < 1e-5, "near-degenerate pair split by 5e-7 (inside "
          "GM_BOUND_DEGEN_REL): one cluster, Q_s = the exact-degenerate "
          "value whatever the basis (%.1e)", worst_in);
}

/* Issue 16: the interface force bound on one spacecraft mode on a rigid
 * LV (n_i = 1) under a step interface acceleration R''(t) = c (sample 0 =
 * 0: a ramp over the first dt).  Closed forms:
 *   Q_s     = (|m c| / w^2)(1 + D),  D = exp(-pi xi / sqrt(1 - xi^2))
 *   bound   = m^2 w^2 sqrt(1 + 4 xi^2) Q_s + |M_res| c
 *           = m^2 c (1 + D) sqrt(1 + 4 xi^2) + M_res c
 *   exact   (the spacecraft of vanishing mass on the given motion):
 *           F(t) = M_ii c + m qdd(t), qdd of the SDOF under -m c from rest,
 *           peak = M_res c + m^2 c max_t (y + 2 xi y'/w), y = 1 -
 *           e^{-xi w t}(cos w_d t + xi/sqrt(1-xi^2) sin w_d t)
 * Checked: the bound = its closed form (1e-4: the ramp), with the residual
 * mass times the dynamic residual's Rdd c (1 + D) (since session 11; the
 * modal part alone is within 1e-3 of its exact share, the sqrt(1 + 4 xi^2)
 * cover of the damping force), bound >= exact; M_res from two modes of
 * which one is kept. */
static void test_interface_force_bound(void)
{
    enum { NT = 40001 };
    const double dt = 1e-4, c = 3.0, om = TWO_PI * 6.0, x = 0.03;
    const double m = 2.0, mres = 5.0, Mii = m * m + mres;
    double Om = 0, xl = 0.02, psi = 1.0;
    double *a = malloc(NT * sizeof *a);
    for (long k = 0; k < NT; k++)
        a[k] = k ? c : 0.0;
    gm_bound_lv lv = {0};
    lv.L = 1;
    lv.ni = 1;
    lv.Omega = &Om;
    lv.xi = &xl;
    lv.Psi = &psi;
    lv.nt = NT;
    lv.dt = dt;
    lv.Qdd = a;
    lv.ld_mode = 1;
    lv.ld_time = 1;
    double w = om, xs = x, msi = m;
    gm_bound_sc sc = {0};
    sc.S = 1;
    sc.ni = 1;
    sc.omega = &w;
    sc.xi = &xs;
    sc.m_si = &msi;
    sc.M_ii = &Mii;
    gm_bound_opts o;
    bound_opts_default(&o);
    o.iface_residual = 1; /* bound_case_rdd below, as the runner */
    o.want_members = 0;
    o.want_grids = 0;
    o.rigid_expected = 1;
    gm_bound_case cs[2] = {
        {GM_BFORM_PAPER, GM_TUNE_NONE, GM_COMB_RSS, GM_COMB_RSS},
        {GM_BFORM_PAPER, GM_TUNE_NONE, GM_COMB_ABS, GM_COMB_ABS}};
    gm_results r = {0};
    gm_bound_diag d;
    gm_err e = {0};
    int st = bound_run(&lv, &sc, 2, cs, &o, &r, &d, &e);
    CHECK(st == 0, "interface force bound: bound_run (%s)", st ? e.msg : "ok");
    if (st) {
        free(a);
        return;
    }
    double D = exp(-M_PI * x / sqrt(1 - x * x));
    /* the residual mass's Rdd is the dynamic residual's (doc/bounds.md
       "Truncated spacecraft: dynamic residual"): an oscillator at any
       f >= 6 Hz under the step c peaks at c (1 + D), D of the kept mode's
       damping x; the modes left out are taken as dynamic, so a truly rigid
       residual mass (this one) is over-bounded by the factor 1 + D */
    double rdd_dyn = c * (1 + D);
    double want = m * m * c * (1 + D) * sqrt(1 + 4 * x * x) + mres * rdd_dyn;
    /* exact, analytic, sampled at 1e-5 s over 2 s */
    double wd = w * sqrt(1 - x * x), ex = 0;
    for (long k = 0; k <= 200000; k++) {
        double t = k * 1e-5, E = exp(-x * w * t);
        double y = 1 - E * (cos(wd * t) + x / sqrt(1 - x * x) * sin(wd * t));
        double yd = E * (w / sqrt(1 - x * x)) * sin(wd * t);
        ex = fmax(ex, fabs(mres * c + m * m * c * (y + 2 * x * yd / w)));
    }
    for (int k = 0; k < 2; k++) {
        double Rdd, F, Fm, Fr;
        bound_case_rdd(&d, o.rdd_rule, k, &Rdd);
        int q = bound_interface_force(&sc, &o, cs[k].sc_rule, d.cd[k].Q_s,
                                      d.M_res, &Rdd, &F, &Fm, &Fr, &e);
        /* 1e-4: the step is a ramp over the first 1e-4 s (sampled) */
        CHECK(q == 0 && fabs(Rdd - rdd_dyn) < 1e-4 * rdd_dyn &&
                  fabs(d.M_res[0] - mres) < 1e-12 &&
                  fabs(F - want) < 1e-4 * want && F >= ex &&
                  fabs(F / ex - want / ex) < 1e-3,
              "interface force, SC rule %s: bound %.8g = closed form %.8g "
              "(rel %.1e); exact peak %.8g, bound / exact %.6f; parts modal "
              "%.6g, residual %.6g (M_res %.6g x Rdd %.6g)",
              bound_comb_name(cs[k].sc_rule), F, want, fabs(F - want) / want,
              ex, F / ex, Fm, Fr, d.M_res[0], Rdd);
    }
    /* the separate bounds (|M_ii Rdd| + |m| max|qdd|, max|qdd| = |m| c
       (1 + D)) over-predict by the mode's own mass counted twice */
    double sep = Mii * c + m * m * c * (1 + D);
    printf("# interface force, one mode on a rigid LV: separate bounds "
           "%.5g, consistent %.5g, exact %.5g\n", sep, want, ex);
    double Fb;
    int qb = bound_interface_force(&sc, &o, GM_COMB_QSRSS, d.cd[0].Q_s,
                                   d.M_res, &c, &Fb, NULL, NULL, &e);
    CHECK(qb == GMSS_E_ARG, "interface force: QS+RSS over spacecraft modes "
          "refused (%s)", e.msg);
    bound_diag_free(&d);
    gm_results_free(&r);
    free(a);
}

/* Base-drive floor (doc/bounds.md "Base-drive floor", opts.base_floor)
 * against closed forms: two elastic LV modes whose Qdd_l(t) are steps of
 * amplitude A_l (sampled: 0 at t = 0, A_l after), interface shapes Psi_il,
 * two spacecraft modes.  The floor of mode s is the relative-displacement
 * SRS at (omega_s, xi_s) of a_s(t) = sum_l g_sl Qdd_l(t), g_sl = Psi_l^T
 * m_is: a step of amplitude a_s = sum_l g_sl A_l, whose SDOF peak is
 *     |a_s| / omega_s^2 (1 + exp(-pi xi / sqrt(1 - xi^2)))
 * (the first overshoot of a damped oscillator under a suddenly applied
 * load).  Part (b): half-sine pulses Qdd_l = A_l sin(pi t / T_l) of
 * different durations, the reference an RK4 SDOF integration of a_s(t)
 * (rk4_sdof_peak, not the SRS kernel).  Then Q_s with the floor must be
 * max(Q_s without it, floor), and nfloor the count of modes raised. */
static void test_base_floor(void)
{
    enum { L2 = 2, NI = 2, S2 = 3, NT = 20001 };
    const double dt = 1e-4;
    double Om[L2] = {TWO_PI * 3, TWO_PI * 4.5}, xl[L2] = {0.02, 0.02};
    double Psi[NI * L2] = {0.8, -0.5, 0.3, 1.1}; /* ni x L, ld ni */
    double A[L2] = {2.0, -0.7}, Tp[L2] = {0.011, 0.037};
    double om[S2] = {TWO_PI * 7, TWO_PI * 19, TWO_PI * 55};
    double xs[S2] = {0.03, 0.03, 0.03};
    double msi[S2 * NI] = {0.4, -0.2, 0.05, 0.1, 0.6, -0.3}, Mii[NI * NI];
    for (int i = 0; i < NI; i++)
        for (int j = 0; j < NI; j++) {
            double v = i == j ? 3.0 : 0.0;
            for (int s = 0; s < S2; s++)
                v += msi[s + S2 * i] * msi[s + S2 * j];
            Mii[i + NI * j] = v;
        }
    double *a = calloc((size_t)NT * L2, sizeof *a);
    double *h = malloc((size_t)NT * sizeof *h);
    for (int part = 0; part < 2; part++) {
        for (long k = 0; k < NT; k++)
            for (int l = 0; l < L2; l++) {
                double t = k * dt;
                a[l + L2 * k] = part == 0 ? (k ? A[l] : 0.0)
                                : t <= Tp[l] ? A[l] * sin(M_PI * t / Tp[l])
                                             : 0.0;
            }
        gm_bound_lv lv = {0};
        lv.L = L2;
        lv.ni = NI;
        lv.Omega = Om;
        lv.xi = xl;
        lv.Psi = Psi;
        lv.nt = NT;
        lv.dt = dt;
        lv.Qdd = a;
        lv.ld_mode = 1;
        lv.ld_time = L2;
        gm_bound_sc sc = {0};
        sc.S = S2;
        sc.ni = NI;
        sc.omega = om;
        sc.xi = xs;
        sc.m_si = msi;
        sc.M_ii = Mii;
        gm_bound_case cs[2] = {
            {GM_BFORM_PAPER, GM_TUNE_NONE, GM_COMB_ABS, GM_COMB_ABS},
            {GM_BFORM_SRS_COUPLED, GM_TUNE_NONE, GM_COMB_RSS, GM_COMB_RSS}};
        gm_bound_diag d[2];
        gm_results r[2] = {{0}, {0}};
        int st[2];
        for (int fl = 0; fl < 2; fl++) {
            gm_bound_opts o;
            bound_opts_default(&o);
            o.rigid_expected = 0;
            o.want_members = o.want_grids = 0;
            o.base_floor = fl;
            gm_err e;
            gm_err_clear(&e);
            st[fl] = bound_run(&lv, &sc, 2, cs, &o, &r[fl], &d[fl], &e);
            CHECK(st[fl] == 0, "base floor %s, floor %s: bound runs (%s)",
                  part ? "(b)" : "(a)", fl ? "on" : "off", e.msg);
        }
        if (!st[0] && !st[1]) {
            CHECK(d[0].Q_floor == NULL && d[1].Q_floor != NULL,
                  "base floor %s: Q_floor only with the floor",
                  part ? "(b)" : "(a)");
            for (int s = 0; s < S2 && d[1].Q_floor; s++) {
                double g[L2], as = 0, want;
                for (int l = 0; l < L2; l++) {
                    g[l] = 0;
                    for (int i = 0; i < NI; i++)
                        g[l] += Psi[i + NI * l] * msi[s + S2 * i];
                    as += g[l] * A[l];
                }
                if (part == 0) {
                    double x = xs[s];
                    want = fabs(as) / (om[s] * om[s]) *
                           (1 + exp(-M_PI * x / sqrt(1 - x * x)));
                } else {
                    for (long k = 0; k < NT; k++) {
                        double v = 0;
                        for (int l = 0; l < L2; l++)
                            v += g[l] * a[l + L2 * k];
                        h[k] = v;
                    }
                    want = rk4_sdof_peak(h, NT, dt, om[s], xs[s], 4);
                }
                /* the step is sampled (a ramp over the first dt) and
                   the SRS peak taken at samples: O((omega dt)^2) below
                   the continuous closed form (8e-5 at 55 Hz) */
                double wdt = om[s] * dt;
                CHECK_REL(d[1].Q_floor[s], want,
                          part ? 1e-6 : fmax(1e-5, wdt * wdt / 4),
                          "base floor %s, spacecraft mode %d (%.0f Hz): "
                          "Q_floor = %s of m_si^T Psi Qdd",
                          part ? "(b)" : "(a)", s + 1, om[s] / TWO_PI,
                          part ? "RK4 SDOF peak" : "step closed form");
            }
            for (int k = 0; k < 2 && d[1].Q_floor; k++) {
                int raised = 0, ok = 1;
                for (int s = 0; s < S2; s++) {
                    double q0 = d[0].cd[k].Q_s[s], qf = d[1].Q_floor[s];
                    ok &= d[1].cd[k].Q_s[s] == fmax(q0, qf);
                    raised += qf > q0;
                }
                CHECK(ok && d[1].cd[k].nfloor == raised &&
                          d[0].cd[k].nfloor == 0,
                      "base floor %s, case %d: Q_s = max(Q_s without the "
                      "floor, floor), %d of %d modes raised (nfloor %d)",
                      part ? "(b)" : "(a)", k + 1, raised, S2,
                      d[1].cd[k].nfloor);
            }
        }
        for (int fl = 0; fl < 2; fl++) {
            if (!st[fl])
                bound_diag_free(&d[fl]);
            gm_results_free(&r[fl]);
        }
    }
    free(h);
    free(a);
}

/* Issue 16, core/massive.h: MF-1 with every spacecraft mode in the band
 * (beta = 0) is the exact coupled transient rewritten about the uncoupled
 * LV + M0 response.  Reference: gm_tr_coupled_run driven by the modal
 * forcing F_l(t) itself (the other arrangement of the same equations);
 * the uncoupled Qdd_u(t) is integrated here from F_l by the general LTI
 * integrator.  MF-1 takes Qdd_u piecewise linear between samples, F_l is;
 * the difference is the interpolation error of a sampled response,
 * ~ (omega dt)^2 / 12 at the highest frequency present (60 Hz: 3e-5). */
#define MASSIVE_TOL_INTERP 1e-4
static void test_massive_floor(void)
{
    enum { L = 3, S = 3, NT = 16000 };
    const double dt = 5e-5;
    const double Om[L] = {0.0, 2 * M_PI * 12.0, 2 * M_PI * 40.0};
    const double xl[L] = {0.0, 0.01, 0.02};
    const double Psi[L] = {0.9, 0.6, -0.4}; /* ni = 1 */
    const double M0 = 0.5, M_ii = 0.8;
    const double ws[S] = {2 * M_PI * 11.0, 2 * M_PI * 35.0,
                          2 * M_PI * 60.0};
    const double xs[S] = {0.01, 0.015, 0.02};
    const double msi[S] = {0.5, 0.35, 0.4}; /* sum m^2 = 0.5125 < M_ii */
    double *F = calloc((size_t)L * NT, sizeof *F);
    double *Qdd = calloc((size_t)L * NT, sizeof *Qdd);
    CHECK(F && Qdd, "massive: memory");
    if (!F || !Qdd) {
        free(F);
        free(Qdd);
        return;
    }
    for (int k = 0; k < NT; k++) { /* a ramp with an oscillation near 12 Hz */
        double t = k * dt, r = fmin(t / 0.05, 1.0);
        F[0 + L * k] = r;
        F[1 + L * k] = r * (0.3 + 0.2 * sin(2 * M_PI * 11.5 * t));
        F[2 + L * k] = 0.1 * r * sin(2 * M_PI * 37.0 * t);
    }
    /* the uncoupled LV + M0 modes: Qdd_u from F (B = I, Ca = I) */
    double Mm[L * L] = {0}, Cm[L * L] = {0}, Km[L * L] = {0}, Ia[L * L] = {0};
    for (int l = 0; l < L; l++) {
        Mm[l * (L + 1)] = Ia[l * (L + 1)] = 1;
        Cm[l * (L + 1)] = 2 * xl[l] * Om[l];
        Km[l * (L + 1)] = Om[l] * Om[l];
    }
    gm_tr_system sys = {L, L, Mm, Cm, Km, L, NULL, L};
    size_t rows[L] = {0, 1, 2};
    double pk[L];
    gm_tr_outputs out;
    memset(&out, 0, sizeof out);
    out.p = L;
    out.Ca = Ia;
    out.ldc = L;
    out.peak_y = pk;
    out.nh = L;
    out.hist_rows = rows;
    out.hist = Qdd;
    out.ldh = L;
    gm_err e;
    gm_err_clear(&e);
    int st = gm_tr_lti2_run_ex(&sys, dt, NT, F, L, NULL, NULL, &out,
                               GM_TR_AUTO, NULL, &e);
    CHECK(st == 0, "massive: uncoupled LV + M0 transient: %s", e.msg);
    /* the reference: the exact coupled transient from the forcing */
    gm_tr_coupled cp;
    memset(&cp, 0, sizeof cp);
    cp.S = S;
    cp.L = L;
    cp.ni = 1;
    cp.omega_s = ws;
    cp.xi_s = xs;
    cp.m_si = msi;
    cp.ldmsi = S;
    cp.M_ii = &M_ii;
    cp.Omega_l = Om;
    cp.xi_l = xl;
    cp.Psi = Psi;
    cp.ldpsi = 1;
    cp.M0 = &M0;
    double ref[S] = {0};
    st = gm_tr_coupled_run(&cp, dt, NT, F, L, NULL, ref, NULL, NULL, NULL,
                           NULL, &e);
    CHECK(st == 0, "massive: coupled reference transient: %s", e.msg);
    gm_bound_lv lv;
    memset(&lv, 0, sizeof lv);
    lv.L = L;
    lv.ni = 1;
    lv.Omega = Om;
    lv.xi = xl;
    lv.Psi = Psi;
    lv.M0 = &M0;
    lv.nt = NT;
    lv.dt = dt;
    lv.Qdd = Qdd;
    lv.ld_mode = 1;
    lv.ld_time = L;
    gm_bound_sc sc;
    memset(&sc, 0, sizeof sc);
    sc.S = S;
    sc.ni = 1;
    sc.omega = ws;
    sc.xi = xs;
    sc.m_si = msi;
    sc.M_ii = &M_ii;
    gm_massive_opts mo = {0, 0, 0, 0, 1};
    double Qm[S], Q1[S], Qe[S], Qt[S];
    st = gm_massive_floor(&lv, &sc, &mo, Qm, &e);
    CHECK(st == 0, "massive: MF-1, every mode: %s", e.msg);
    for (int s = 0; s < S; s++)
        CHECK_REL(Qm[s], ref[s], MASSIVE_TOL_INTERP,
                  "massive: MF-1 (every mode) = the exact coupled q_%d peak",
                  s + 1);
    /* the exact form at alpha = 1 with component damping is the
       reference computation itself; the default (both damping
       conventions, session 12, massive.h MF-4) is at least it */
    st = gm_massive_floor_exact_conv(&cp, dt, NT, F, 0, 1, NULL,
                                     GM_MASSIVE_DAMP_COMPONENT, Qe, NULL,
                                     NULL, &e);
    CHECK(st == 0, "massive: exact form: %s", e.msg);
    for (int s = 0; s < S; s++)
        CHECK(Qe[s] == ref[s], "massive: exact form q_%d %.17g = %.17g",
              s + 1, Qe[s], ref[s]);
    st = gm_massive_floor_exact(&cp, dt, NT, F, 0, 1, Qe, &e);
    CHECK(st == 0, "massive: exact form, both conventions: %s", e.msg);
    for (int s = 0; s < S; s++)
        CHECK(Qe[s] >= ref[s], "massive: both conventions q_%d %.17g >= "
              "component %.17g", s + 1, Qe[s], ref[s]);
    /* the envelope over omega_s x {0.9, 1, 1.1}: at least the nominal,
       and above it for mode 1 (11 Hz, 1 % under the 11.5 Hz oscillation:
       detuned coupled frequencies move it onto the forcing) */
    st = gm_massive_floor_exact(&cp, dt, NT, F, 0.1, 1, Qt, &e);
    CHECK(st == 0, "massive: envelope: %s", e.msg);
    for (int s = 0; s < S; s++)
        CHECK(Qt[s] >= Qe[s], "massive: envelope q_%d %.6g >= nominal %.6g",
              s + 1, Qt[s], Qe[s]);
    /* issue 16, the response floor (massive.h RF-1/RF-2): the same three
       transients record outputs through a map.  Rows s = 2 q_s (Cx) must
       give twice the envelope of q_s (recorded on another path, peak_q);
       row S = Q_1'' (Ca) at least the nominal run's peak of Q_1''
       (gm_tr_coupled_run's peak_Qdd) */
    {
        enum { P = S + 1 };
        size_t N = (size_t)L + S;
        double *Cx = calloc(P * N, sizeof *Cx), *Ca = calloc(P * N,
                                                            sizeof *Ca);
        double Y[P], Qx[S], pq1[L];
        for (int s = 0; s < S; s++)
            Cx[s + P * ((size_t)L + s)] = 2.0;
        Ca[S + P * 0] = 1.0;
        gm_massive_map map = {P, Cx, Ca, P};
        st = gm_massive_floor_exact_ex(&cp, dt, NT, F, 0.1, 1, &map, Qx, Y,
                                       &e);
        CHECK(st == 0, "response floor: map run: %s", e.msg);
        for (int s = 0; s < S; s++) {
            CHECK(Qx[s] == Qt[s], "response floor: q_%d envelope unchanged "
                  "by the map (%.17g, %.17g)", s + 1, Qx[s], Qt[s]);
            CHECK_REL(Y[s], 2 * Qt[s], 1e-12, "response floor: row 2 q_%d = "
                      "twice the q_s envelope", s + 1);
        }
        st = gm_tr_coupled_run(&cp, dt, NT, F, L, NULL, NULL, pq1, NULL,
                               NULL, NULL, &e);
        CHECK(st == 0 && Y[S] >= pq1[0] * (1 - 1e-12) && pq1[0] > 0,
              "response floor: row Q_1'' envelope %.6g >= the nominal peak "
              "%.6g", Y[S], pq1[0]);
        map.ldc = P - 1;
        st = gm_massive_floor_exact_ex(&cp, dt, NT, F, 0.1, 1, &map, Qx, Y,
                                       &e);
        CHECK(st == GMSS_E_ARG && strstr(e.msg, "bad output map"),
              "response floor: ld < rows refused (%d: %s)", st, e.msg);
        free(Cx);
        free(Ca);
    }
    /* one mode alone (beta = 1) on the residual mass misses the others'
       feedback: it differs from the coupled peak (the reason the default
       keeps every mode, doc/bounds.md "Massive-mode floor") */
    mo.beta = 1;
    st = gm_massive_floor(&lv, &sc, &mo, Q1, &e);
    CHECK(st == 0, "massive: MF-1, one mode per band: %s", e.msg);
    double dmax = 0;
    for (int s = 0; s < S; s++)
        dmax = fmax(dmax, fabs(Q1[s] / ref[s] - 1));
    CHECK(dmax > 10 * MASSIVE_TOL_INTERP, "massive: one mode alone differs "
          "from the coupled peaks (largest relative difference %.3g)", dmax);
    /* errors name the value */
    mo.beta = 0.5;
    st = gm_massive_floor(&lv, &sc, &mo, Q1, &e);
    CHECK(st == GMSS_E_ARG && strstr(e.msg, "beta 0.5"),
          "massive: beta 0.5 refused (%d: %s)", st, e.msg);
    free(F);
    free(Qdd);
}

/* issue 16, session 12: gm_bound_overpred_eval on a hand-made diagnostic
 * (the expected-conservatism warning of gmss run): the median is element
 * n / 2 of the sorted ratios, the mode is the massive one (m_si^2 / M_ii
 * >= GM_BOUND_MASSIVE_SHARE) with the largest share x Q_s / Q_s,massive,
 * its LV term the dominant column with omega1 / 2 pi.  By hand: ratios
 * {3, 1, 2, 5, 4} -> 3; shares 0.01, 0.25, 0.0025 (below the share),
 * Q_s / Q_massive 5, 2, 100 -> scores 0.05, 0.5, - -> mode 2 (1-based). */
/* ---- issue 16, session 13: the dominant term's parts (PT-1) ------------
 * gm_bound_pair_terms_eval on the 2-DOF problem of test_rk4: Q_exact is
 * the exact-form case's Q_sl, and Q_forced (the pair alone under F_l(t),
 * the exact FOH integrator of transient.h) against an RK4 integration of
 * the coupled equations written out here, [I + Psi^T(M_res + m_is m_si -
 * M0)Psi, Psi^T m_is; m_si Psi, 1] x'' + diag(2 xi w) x' + diag(w^2) x =
 * {F(t); 0}, F piecewise linear. */
static double rk4_pair_forced(double M11, double M12, double W, double xil,
                              double om, double xs, const double *F,
                              long nt, double dt, int sub)
{
    double det = M11 - M12 * M12, y[4] = {0, 0, 0, 0}, best = 0;
    double h = dt / sub;
    for (long k = 0; k + 1 < nt; k++)
        for (int j = 0; j < sub; j++) {
            double ks[4][4], yt[4];
            for (int st = 0; st < 4; st++) {
                double c = st == 0 ? 0 : (st == 3 ? 1 : 0.5);
                for (int q = 0; q < 4; q++)
                    yt[q] = y[q] + (st ? c * h * ks[st - 1][q] : 0);
                double t = (j + c) * h;
                double f = F[k] + (F[k + 1] - F[k]) * t / dt;
                double r1 = f - 2 * xil * W * yt[2] - W * W * yt[0];
                double r2 = -2 * xs * om * yt[3] - om * om * yt[1];
                ks[st][0] = yt[2];
                ks[st][1] = yt[3];
                ks[st][2] = (r1 - M12 * r2) / det; /* M^-1 [r1; r2] */
                ks[st][3] = (M11 * r2 - M12 * r1) / det;
            }
            for (int q = 0; q < 4; q++)
                y[q] += h / 6 * (ks[0][q] + 2 * ks[1][q] + 2 * ks[2][q] +
                                 ks[3][q]);
            if (j == sub - 1)
                best = fmax(best, fabs(y[1])); /* at the samples */
        }
    return best;
}

static void test_pair_terms(void)
{
    double fl = 1.1, W = TWO_PI * fl, xil = 0.04, dt = 0.005;
    long nt = (long)(30.0 / dt);
    double *a = malloc((size_t)nt * sizeof *a);
    double *F = malloc((size_t)nt * sizeof *F);
    for (long k = 0; k < nt; k++) {
        double t = k * dt;
        a[k] = 0.7 * decay_acc(W, xil, 1.0, t);
        /* a sustained oscillation off the pair's frequencies, ramped */
        F[k] = 0.3 * sin(TWO_PI * 0.8 * t) * fmin(1.0, t / 2.0) * exp(-t / 8);
    }
    double Psi = 1, msi = 0.2, Mii = 0.05, M0 = 0.21;
    double om = TWO_PI * 1.1 / sqrt(0.8) / 0.9, xs = 0.05; /* R = 0.9 */
    gm_bound_lv lv = {0};
    lv.L = 1;
    lv.ni = 1;
    lv.Omega = &W;
    lv.xi = &xil;
    lv.Psi = &Psi;
    lv.M0 = &M0;
    lv.nt = nt;
    lv.dt = dt;
    lv.Qdd = a;
    lv.ld_mode = nt;
    lv.ld_time = 1;
    gm_bound_sc sc = {0};
    sc.S = 1;
    sc.ni = 1;
    sc.omega = &om;
    sc.xi = &xs;
    sc.m_si = &msi;
    sc.M_ii = &Mii;
    gm_bound_opts o;
    bound_opts_default(&o);
    o.rigid_expected = 0;
    o.want_grids = o.want_members = 0;
    gm_bound_case cs = {GM_BFORM_EXACT, GM_TUNE_NONE, GM_COMB_ABS,
                        GM_COMB_ABS};
    gm_results r = {0};
    gm_bound_diag d;
    gm_err e;
    gm_err_clear(&e);
    int st = bound_run(&lv, &sc, 1, &cs, &o, &r, &d, &e);
    CHECK(st == 0, "pair terms: 2-DOF case runs (%s)", e.msg);
    if (!st) {
        gm_tr_coupled cp = {0};
        cp.S = cp.L = cp.ni = 1;
        cp.omega_s = &om;
        cp.xi_s = &xs;
        cp.m_si = &msi;
        cp.ldmsi = 1;
        cp.M_ii = &Mii;
        cp.Omega_l = &W;
        cp.xi_l = &xil;
        cp.Psi = &Psi;
        cp.ldpsi = 1;
        cp.M0 = &M0;
        gm_bound_pair_terms pt;
        gm_err_clear(&e);
        st = gm_bound_pair_terms_eval(&d, 0, &sc, &cp, F, 1, dt, (size_t)nt,
                                      0, 0, &pt, &e);
        CHECK(st == 0, "pair terms evaluate (%s)", e.msg);
        CHECK_REL(pt.Q_case, d.cd[0].Q_s[0], 1e-15, "pair terms: Q_case is "
                  "the case's Q_sl");
        CHECK_REL(pt.Q_exact, pt.Q_case, 1e-12, "pair terms: Q_exact = the "
                  "exact-form case's Q_sl (%.6g)", pt.Q_case);
        CHECK(isfinite(pt.Q_paper) && fabs(pt.Q_paper / pt.Q_exact - 1) <
                                          0.1,
              "pair terms: Q_paper %.6g within 10 %% of the exact form at R "
              "= 0.9 (doc/pair-bounds.md)", pt.Q_paper);
        CHECK_REL(pt.R, 0.9, 1e-12, "pair terms: R = %.6g", pt.R);
        /* M_res + m_is m_si = M_ii here (one spacecraft mode) */
        double M11 = 1 + (Mii - M0), M12 = msi;
        double ref = rk4_pair_forced(M11, M12, W, xil, om, xs, F, nt, dt, 20);
        CHECK_REL(pt.Q_forced, ref, 1e-6, "pair terms: Q_forced %.8g = RK4 "
                  "of the forced 2-DOF coupled equations %.8g", pt.Q_forced,
                  ref);
        gm_err_clear(&e);
        st = gm_bound_pair_terms_eval(&d, 0, &sc, &cp, F, 1, dt, (size_t)nt,
                                      1, 0, &pt, &e);
        CHECK(st == GMSS_E_ARG && strstr(e.msg, "mode 2"),
              "pair terms: mode out of range refused (%s)", e.msg);
    }
    bound_diag_free(&d);
    gm_results_free(&r);
    free(a);
    free(F);
}

static void test_overpred(void)
{
    double omega[3] = {2 * M_PI * 10, 2 * M_PI * 19, 2 * M_PI * 30};
    double m_si[3] = {1.0, 5.0, 0.5}, M_ii[1] = {100.0};
    double Q_s[3] = {10, 4, 100}, Q_m[3] = {2, 2, 1};
    int32_t dom_l[9] = {0, -1, -1, 1, 0, -1, 0, -1, -1};
    double dom_frac[9] = {1, 0, 0, 0.8, 0.2, 0, 1, 0, 0};
    double omega1[2] = {2 * M_PI * 5, 2 * M_PI * 20};
    gm_bound_case_diag cd;
    memset(&cd, 0, sizeof cd);
    cd.Q_s = Q_s;
    cd.dom_l = dom_l;
    cd.dom_frac = dom_frac;
    gm_bound_diag d;
    memset(&d, 0, sizeof d);
    d.L = 2;
    d.S = 3;
    d.ni = 1;
    d.ncase = 1;
    d.cd = &cd;
    d.omega1 = omega1;
    d.rigid_col = -1;
    d.Q_massive = Q_m;
    gm_bound_sc sc;
    memset(&sc, 0, sizeof sc);
    sc.S = 3;
    sc.ni = 1;
    sc.omega = omega;
    sc.m_si = m_si;
    sc.M_ii = M_ii;
    double r[5] = {3, 1, 2, 5, 4};
    gm_bound_overpred o;
    gm_err e = {0};
    int st = gm_bound_overpred_eval(&d, 0, &sc, r, 5, &o, &e);
    CHECK(st == 0 && o.median == 3 && o.nitem == 5,
          "overpred: median of {3,1,2,5,4} = 3 (%d, %g)", st, o.median);
    CHECK(o.s == 1 && fabs(o.s_ratio - 2) < 1e-15 &&
              fabs(o.s_share - 0.25) < 1e-15 && o.s_dir == 0 &&
              fabs(o.f_s_hz - 19) < 1e-12,
          "overpred: mode 2 carries it (share 0.25, Q_s / Q_massive 2, 19 "
          "Hz): got %d, %g, %g, %g", (int)o.s + 1, o.s_ratio, o.s_share,
          o.f_s_hz);
    CHECK(o.l == 1 && !o.l_rigid && fabs(o.l_frac - 0.8) < 1e-15 &&
              fabs(o.f_l_hz - 20) < 1e-12,
          "overpred: its LV term is column 2 (80 %%, 20 Hz): got %d, %g, %g",
          (int)o.l + 1, o.l_frac, o.f_l_hz);
    /* the rigid-body column is named as such, at 0 Hz */
    d.rigid_col = 1;
    st = gm_bound_overpred_eval(&d, 0, &sc, r, 5, &o, &e);
    CHECK(st == 0 && o.l == 1 && o.l_rigid && o.f_l_hz == 0,
          "overpred: the rigid-body term (%d, %g)", o.l_rigid, o.f_l_hz);
    /* without the massive-mode floor: the median only */
    d.Q_massive = NULL;
    st = gm_bound_overpred_eval(&d, 0, &sc, r, 4, &o, &e);
    CHECK(st == 0 && o.s == -1 && o.l == -1 && o.median == 3,
          "overpred: no floor, no mode; median of 4 = element 2 (%g)",
          o.median);
    st = gm_bound_overpred_eval(&d, 0, &sc, NULL, 0, &o, &e);
    CHECK(st == 0 && isnan(o.median) && o.nitem == 0,
          "overpred: no items, median NAN");
    /* bad arguments: a case out of range, mismatched sizes */
    CHECK(gm_bound_overpred_eval(&d, 1, &sc, r, 5, &o, &e) == GMSS_E_ARG,
          "overpred: case out of range refused");
    sc.S = 2;
    CHECK(gm_bound_overpred_eval(&d, 0, &sc, r, 5, &o, &e) == GMSS_E_ARG,
          "overpred: S mismatch refused (%s)", e.msg);
}

int main(void)
{
    test_kernels();
    test_limit();
    test_rk4();
    test_synthetic();
    test_bad_input();
    test_v0_routes();
    test_v0_padding();
    if (check_under_valgrind()) /* check.h: the plain and ASan runs */
        printf("# the sample's 11 bound cases skipped under valgrind (the "
               "plain and ASan runs check them; the synthetic cases and the "
               "interface-force sample run cover the same code)\n");
    else
        test_sample();
    test_interface_force_bound();
    test_robust();
    test_interface_acc();
    test_rdd_dyn();
    test_rdd_rigid_basis();
    test_basis_invariance();
    test_rigid_term();
    test_near_degenerate();
    test_base_floor();
    test_corr_rules();
    test_massive_floor();
    test_overpred();
    test_pair_terms();
    return check_done();
}
