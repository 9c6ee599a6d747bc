/* test_recover.c — Appendix C recovery against method.md §11 and against
 * an independent direct eigen-solution / transient of LV + M0.
 *
 * Model (method.md §11, built with core/stick): LV = 21-node planar
 * free-free beam 0..30 m (EA 5e9, EI 2e9, rhoA 800); dummy = 6-node beam
 * 30..33 m (EA 2e8, EI 4e6, rhoA 150), tip mass 400 (both translations) and
 * 50 (rotation), cantilevered at the LV top node (interface ux, uy, theta_z).
 * The dummy's spacecraft mass is 805: the half-element mass of its root
 * element sits on the interface node, which is the LV's, so the dummy
 * carries no mass there (stick_clear_node_mass) — with it the spacecraft
 * would weigh 850 and the table's frequencies are not reproduced.
 */
#include "check.h"
#include "lapack.h"
#include "bound.h"
#include "recover.h"
#include "sample.h"
#include "stick.h"
#include "transient.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

#define PI 3.14159265358979323846

/* run a call, then check its status and show its message (CHECK formats
 * its message before evaluating the condition) */
#define EXPECT_RC(call, want, ...)                                           \
    do {                                                                     \
        int rc_ = (call);                                                    \
        char w_[256];                                                        \
        snprintf(w_, sizeof w_, __VA_ARGS__);                                \
        CHECK(rc_ == (want), "%s (rc %d: %s)", w_, rc_, e.msg);              \
    } while (0)
#define HZ(w) ((w) / (2 * PI))

typedef struct model {
    gm_stick lv, dummy, comp;
    gm_cantilever cant;         /* dummy cantilevered at its node 0 */
    int nc;                     /* composite DOF = modes */
    double *lam_c, *phi_c;      /* composite modes */
    double *omega_c, *phi_ic;   /* omega (0 for rigid), interface rows */
    double omega_d[16];
} model;

static const int IDOF_LV_TOP[3] = {60, 61, 62}; /* node 20 ux uy theta_z */

static int beam(gm_stick *s, int nn, double x0, double x1, double EA,
                double EI, double rhoA)
{
    double x[32];
    gm_beam_section sec[32];
    gm_err e = {0};
    for (int i = 0; i < nn; i++)
        x[i] = x0 + (x1 - x0) * i / (nn - 1);
    for (int i = 0; i < nn - 1; i++)
        sec[i] = (gm_beam_section){.EA = EA, .EIz = EI, .rhoA = rhoA};
    int rc = stick_beam_build(2, nn, x, sec, s, &e);
    if (rc)
        printf("# %s\n", e.msg);
    return rc;
}

static void model_free(model *m)
{
    stick_free(&m->lv);
    stick_free(&m->dummy);
    stick_free(&m->comp);
    cantilever_free(&m->cant);
    free(m->lam_c);
    free(m->phi_c);
    free(m->omega_c);
    free(m->phi_ic);
    memset(m, 0, sizeof *m);
}

/* LV + dummy (rhoA_d, EI_d, tip mass mt / rotary jt), nd dummy modes. */
static int model_build(model *m, double EI_d, double rhoA_d, double mt,
                       double jt, int nd)
{
    gm_err e = {0};
    memset(m, 0, sizeof *m);
    if (beam(&m->lv, 21, 0, 30, 5e9, 2e9, 800) ||
        beam(&m->dummy, 6, 30, 33, 2e8, EI_d, rhoA_d))
        return -1;
    stick_add_point_mass(&m->dummy, 5, mt, 0, 0, jt, &e);
    stick_clear_node_mass(&m->dummy, 0, &e);
    const int idof[3] = {0, 1, 2};
    if (stick_cantilever(&m->dummy, 3, idof, nd, &m->cant, &e)) {
        printf("# %s\n", e.msg);
        return -1;
    }
    for (int d = 0; d < nd; d++)
        m->omega_d[d] = sqrt(m->cant.lambda[d]);
    int map[6];
    if (stick_attach(&m->lv, 20, &m->dummy, 0, &m->comp, map, &e))
        return -1;
    int n = m->nc = m->comp.ndof;
    m->lam_c = malloc(sizeof(double) * n);
    m->phi_c = malloc(sizeof(double) * n * n);
    m->omega_c = malloc(sizeof(double) * n);
    m->phi_ic = malloc(sizeof(double) * 3 * n);
    if (stick_eigen(n, m->comp.K, m->comp.M, m->lam_c, m->phi_c, &e)) {
        printf("# %s\n", e.msg);
        return -1;
    }
    for (int c = 0; c < n; c++) {
        double w = sqrt(fmax(m->lam_c[c], 0));
        m->omega_c[c] = w < GM_RECOVER_RIGID_OMEGA ? 0 : w;
        for (int a = 0; a < 3; a++)
            m->phi_ic[a + 3 * c] = m->phi_c[IDOF_LV_TOP[a] + (size_t)n * c];
    }
    return 0;
}

static gm_recover_input model_input(const model *m, int C, const double *M0)
{
    gm_recover_input in = {.ni = 3, .C = C, .Sd = m->cant.nmode,
                           .phi_ic = m->phi_ic, .omega_c = m->omega_c,
                           .omega_d = m->omega_d, .m_di = m->cant.m_di,
                           .M_iid = m->cant.M_ii, .M0 = M0};
    return in;
}

/* Direct reference: modes of LV + M0 at the top node (lambda, phi 63x63). */
static int lv_direct(const double *M0, double *lam,
                     double *phi)
{
    gm_stick s;
    gm_err e = {0};
    beam(&s, 21, 0, 30, 5e9, 2e9, 800);
    if (M0)
        stick_add_node_mass(&s, 20, M0, &e);
    int rc = stick_eigen(s.ndof, s.K, s.M, lam, phi, &e);
    stick_free(&s);
    return rc;
}

/* value rounded to the digits printed in a table entry `printed` with
 * `dec` decimals equals it */
static int same_printed(double v, double printed, int dec)
{
    double s = pow(10, dec);
    return fabs(round(v * s) - round(printed * s)) < 0.5;
}

/* ---- §11 recovery table -------------------------------------------------- */

static void test_table(void)
{
    model m;
    if (model_build(&m, 4e6, 150, 400, 50, 12)) {
        CHECK(0, "§11 model build");
        model_free(&m);
        return;
    }
    const double fd_tab[4] = {4.630, 36.06, 54.85, 86.90};
    const int fd_dec[4] = {3, 2, 2, 2};
    for (int d = 0; d < 4; d++)
        CHECK(same_printed(HZ(m.omega_d[d]), fd_tab[d], fd_dec[d]),
              "dummy cantilevered mode %d: %.5f Hz = table %.*f", d + 1,
              HZ(m.omega_d[d]), fd_dec[d], fd_tab[d]);
    CHECK_REL(m.cant.M_ii[0], 805, 1e-12, "dummy (spacecraft) mass 805");
    CHECK(m.nc == 78, "composite has 78 DOF -> 78 modes (got %d)", m.nc);
    int nrig = 0;
    for (int c = 0; c < m.nc; c++)
        nrig += m.omega_c[c] == 0;
    CHECK(nrig == 3, "composite has 3 rigid-body modes (got %d)", nrig);

    /* the table, and the printed decimals of each entry */
    const double tab[3][6] = {
        {6.17639, 16.8360, 32.5909, 41.6238, 53.1142, 78.1165},
        {6.1778, 16.8361, 32.5972, 41.6433, 53.1146, 78.1201},
        {5.58172, 14.8773, 28.3666, 40.2777, 46.0201, 68.0327}};
    const int dec[3][6] = {{5, 4, 4, 4, 4, 4}, {4, 4, 4, 4, 4, 4},
                           {5, 4, 4, 4, 4, 4}};
    const double direct_tab[2][6] = {
        {6.17639, 16.83604, 32.59093, 41.62384, 53.1143, 78.11662},
        {5.58172, 14.87729, 28.36657, 40.27767, 46.02007, 68.03272}};
    const int ddec[2][6] = {{5, 5, 5, 5, 4, 5}, {5, 5, 5, 5, 5, 5}};
    const char *name[3] = {"all 78, M0 = 0", "lowest 40, M0 = 0",
                           "all 78, M0 = dummy rigid mass"};
    double lam[63], *phi = malloc(sizeof(double) * 63 * 63);
    gm_err e = {0};
    for (int row = 0; row < 3; row++) {
        const double *M0 = row == 2 ? m.cant.M_ii : NULL;
        gm_recover_input in = model_input(&m, row == 1 ? 40 : 78, M0);
        gm_recovery r;
        int rc = recover_modes(&in, &r, &e);
        CHECK(rc == 0, "%s: recovery %s", name[row], rc ? e.msg : "ok");
        if (rc) {
            recover_free(&r);
            continue;
        }
        CHECK(r.L == in.C - 12, "%s: L = C - S_d = %d", name[row], r.L);
        printf("# %s: f =", name[row]);
        for (int k = 0; k < 6; k++)
            printf(" %.6f", HZ(r.Omega[3 + k]));
        printf("  ortho M %.1e K %.1e\n", r.ortho_mass, r.ortho_stiff);
        for (int k = 0; k < 6; k++) {
            double f = HZ(r.Omega[3 + k]);
            CHECK(same_printed(f, tab[row][k], dec[row][k]),
                  "%s: elastic LV mode %d %.6f Hz = table %.*f", name[row],
                  k + 1, f, dec[row][k], tab[row][k]);
            if (row != 1)
                CHECK_REL(f, tab[row][k], 5e-5, "%s: mode %d to 5 "
                          "significant figures", name[row], k + 1);
        }
        for (int k = 0; k < 3; k++)
            CHECK(r.Omega[k] < GM_RECOVER_RIGID_OMEGA, "%s: recovered mode "
                  "%d rigid", name[row], k + 1);
        CHECK(r.ortho_mass < 1e-9 && r.ortho_stiff < 1e-9,
              "%s: V^T Mt V = I and V^T Kt V diagonal (%.1e, %.1e)",
              name[row], r.ortho_mass, r.ortho_stiff);
        /* the direct column of the table, with my own direct solution */
        if (row != 1) {
            lv_direct(M0, lam, phi);
            const double *dt = direct_tab[row == 2];
            const int *dd = ddec[row == 2];
            for (int k = 0; k < 6; k++)
                CHECK(same_printed(HZ(sqrt(lam[3 + k])), dt[k], dd[k]),
                      "%s: direct LV + M0 mode %d %.7f = table %.*f",
                      name[row], k + 1, HZ(sqrt(lam[3 + k])), dd[k], dt[k]);
        }
        /* spurious-root pattern.  With all composite modes kept each
         * dummy root is a double root of the pencil; whether rounding
         * splits it into a complex pair or into two real roots with
         * |g| ~ 0 depends on the last bits (a different BLAS kernel, e.g.
         * under valgrind, flips some), so both count as "at omega_d". */
        int ncx = 0, nnull = 0, npair = 0, cx463 = 0, at_d[4] = {0},
            strad[4] = {0};
        for (int k = 0; k < r.nroot; k++) {
            const gm_root *p = &r.root[k];
            if (p->cls == GM_ROOT_COMPLEX) {
                ncx++;
                if (fabs(p->freq_hz - 4.630) < 0.01)
                    cx463++;
            } else if (p->cls == GM_ROOT_NULLMASS) {
                nnull++;
            } else if (p->cls == GM_ROOT_PAIRED) {
                npair++;
                const gm_root *q = &r.root[p->partner];
                for (int d = 1; d < 4; d++) {
                    double fd = HZ(m.omega_d[d]);
                    double lo = fmin(p->freq_hz, q->freq_hz),
                           hi = fmax(p->freq_hz, q->freq_hz);
                    if (lo < fd && fd < hi && p->g * q->g < 0 &&
                        hi - lo < 0.05 * fd)
                        strad[d]++;
                }
            }
            if (p->cls == GM_ROOT_COMPLEX || p->cls == GM_ROOT_NULLMASS)
                for (int d = 0; d < 4; d++)
                    if (fabs(p->freq_hz - HZ(m.omega_d[d])) <
                        1e-5 * p->freq_hz)
                        at_d[d]++;
        }
        printf("# %s: %d complex, %d null-mass, %d paired roots\n",
               name[row], ncx, nnull, npair);
        CHECK(ncx + nnull + npair == 24, "%s: 2 S_d = 24 spurious roots",
              name[row]);
        if (row != 1) {
            CHECK(at_d[0] == 2, "%s: spurious pair at 4.630 Hz (%s)",
                  name[row], cx463 == 2 ? "complex, as in the table"
                                        : "real with |g| ~ 0");
            for (int d = 1; d < 4; d++)
                CHECK(at_d[d] == 2, "%s: |g| ~ 0 (or complex) pair at "
                      "%.2f Hz", name[row], HZ(m.omega_d[d]));
        } else {
            CHECK(cx463 == 2, "40 kept: complex pair at 4.63 Hz");
        }
        if (row == 1) {
            const double st[3][2] = {{35.86, 36.24}, {54.25, 55.29},
                                     {86.60, 87.17}};
            for (int d = 1; d < 4; d++)
                CHECK(strad[d] == 2, "40 kept: opposite-g pair straddles "
                      "%.2f Hz", HZ(m.omega_d[d]));
            for (int s = 0; s < 3; s++) {
                int hit = 0;
                for (int k = 0; k < r.nroot; k++)
                    if (r.root[k].cls == GM_ROOT_PAIRED)
                        for (int h = 0; h < 2; h++)
                            hit += same_printed(r.root[k].freq_hz, st[s][h],
                                                2);
                CHECK(hit == 2, "40 kept: straddling pair %.2f / %.2f Hz "
                      "as in the table", st[s][0], st[s][1]);
            }
        }
        char tab_txt[256];
        size_t need = recover_root_table(&r, tab_txt, sizeof tab_txt);
        CHECK(need > sizeof tab_txt && strlen(tab_txt) < sizeof tab_txt,
              "root table text truncates safely (%zu chars needed)", need);
        recover_free(&r);
    }
    free(phi);
    model_free(&m);
}

/* ---- all dummy modes: exact recovery vs direct LV + M0 ------------------- */

static void test_exact(void)
{
    model m;
    if (model_build(&m, 4e6, 150, 400, 50, 15)) {
        CHECK(0, "model with 15 dummy modes");
        model_free(&m);
        return;
    }
    double lam[63], *phi = malloc(sizeof(double) * 63 * 63);
    gm_err e = {0};
    for (int pass = 0; pass < 2; pass++) {
        const double *M0 = pass ? m.cant.M_ii : NULL;
        gm_recover_input in = model_input(&m, 78, M0);
        gm_recovery r;
        int rc = recover_modes(&in, &r, &e);
        CHECK(rc == 0 && r.L == 63, "15 dummy modes, M0 %s: 63 LV modes "
              "(%s)", pass ? "rigid" : "0", rc ? e.msg : "ok");
        if (rc) {
            recover_free(&r);
            continue;
        }
        lv_direct(M0, lam, phi);
        double worst = 0, wshape = 0, wpsi = 0;
        int nbad = 0, nskip = 0;
        for (int l = 3; l < 63; l++) {
            double fr = r.Omega[l], fd = sqrt(lam[l]);
            worst = fmax(worst, fabs(fr - fd) / fd);
            /* physical LV shape of the recovered mode: Phi_c(LV rows) V_c */
            double sh[63], sg = 0;
            for (int i = 0; i < 63; i++) {
                double s = 0;
                for (int c = 0; c < 78; c++)
                    s += m.phi_c[i + (size_t)78 * c] *
                         r.V[c + (size_t)r.N * l];
                sh[i] = s;
                sg += s * m.lv.M[i * 64] * phi[i + 63 * l];
            }
            sg = sg < 0 ? -1 : 1;
            double nrm = 0, dif = 0;
            for (int i = 0; i < 63; i++) {
                nrm = fmax(nrm, fabs(phi[i + 63 * l]));
                dif = fmax(dif, fabs(sg * sh[i] - phi[i + 63 * l]));
            }
            /* a shape is defined only up to its neighbours' gap: the two
             * top modes of the 20-element LV (1408.2 Hz) coincide to 3e-10 */
            double gap = fmin(l > 3 ? (lam[l] - lam[l - 1]) / lam[l] : 1,
                              l < 62 ? (lam[l + 1] - lam[l]) / lam[l] : 1);
            if (gap < 1e-6) {
                nskip++;
            } else {
                wshape = fmax(wshape, dif / nrm);
                for (int a = 0; a < 3; a++)
                    wpsi = fmax(wpsi, fabs(sg * r.Psi[a + 3 * l] -
                                           phi[IDOF_LV_TOP[a] + 63 * l]) /
                                          nrm);
            }
            nbad += fabs(fr - fd) / fd > 1e-8;
        }
        printf("# 15 dummy modes, M0 %s: max rel freq diff %.2e over 60 "
               "elastic modes, shape %.2e, Psi %.2e\n", pass ? "rigid" : "0",
               worst, wshape, wpsi);
        CHECK(nbad == 0, "all kept: every elastic frequency within 1e-8 of "
              "direct LV + M0 (max %.2e)", worst);
        CHECK(wshape < 1e-6, "recovered LV shapes = direct modes (%.1e; %d "
              "repeated-root modes not compared)", wshape, nskip);
        CHECK(wpsi < 1e-6, "Psi_il = phi_ic V_c = direct interface shapes "
              "(%.1e)", wpsi);
        recover_free(&r);
    }
    free(phi);
    model_free(&m);
}

/* ---- modal-acceleration recovery ---------------------------------------- */

/* base forcing: thrust step 2e6 (20 ms rise) on ux, Gaussian lateral pulse
 * 5e4 (sigma 10 ms, centred at 40 ms) on uy of LV node 0 */
static void base_force(double t, double *fx, double *fy)
{
    *fx = 2e6 * fmin(t / 0.02, 1.0);
    double z = (t - 0.04) / 0.01;
    *fy = 5e4 * exp(-0.5 * z * z);
}

/* modal acceleration of n modes (phi ndof x n) under the base force,
 * exact ramp-invariant, damping xi (rigid modes undamped) */
static void modal_transient(int ndof, int n, const double *phi,
                            const double *omega, double xi, int nt, double dt,
                            double *q, double *qd, double *qdd)
{
    double *f = malloc(sizeof(double) * nt);
    double *a = malloc(sizeof(double) * nt), *v = malloc(sizeof(double) * nt),
           *u = malloc(sizeof(double) * nt);
    gm_err e = {0};
    for (int c = 0; c < n; c++) {
        for (int k = 0; k < nt; k++) {
            double fx, fy;
            base_force(k * dt, &fx, &fy);
            f[k] = phi[0 + (size_t)ndof * c] * fx +
                   phi[1 + (size_t)ndof * c] * fy;
        }
        recover_sdof_ramp(omega[c], omega[c] > 0 ? xi : 0, dt, nt, f, 0, 0, u,
                          v, a, &e);
        for (int k = 0; k < nt; k++) {
            qdd[c + (size_t)n * k] = a[k];
            if (q)
                q[c + (size_t)n * k] = u[k];
            if (qd)
                qd[c + (size_t)n * k] = v[k];
        }
    }
    free(f);
    free(a);
    free(v);
    free(u);
}

static double peak(int n, int l, int nt, const double *x)
{
    double p = 0;
    for (int k = 0; k < nt; k++)
        p = fmax(p, fabs(x[l + (size_t)n * k]));
    return p;
}

/* One row of §11's modal-acceleration table: dummy = beam 30..33 m
 * (EA 2e8, rhoA 15, EI), tip mass mt on both translations and mt/8 on the
 * rotation; recovery with M0 = the dummy's rigid mass and the lowest C
 * composite modes; peak |Qdd_l| error over LV modes 4-12 against the exact
 * LV + M0 transient, for the forcing route (ef) and approximate solution 1
 * (e1).  `full` adds the cross-checks of the other routes. */
static void accel_case(double EI, double mt, int C, double mass_want,
                       double fd_want, int full, double *ef_out,
                       double *e1_out)
{
    model m;
    *ef_out = *e1_out = INFINITY;
    if (model_build(&m, EI, 15, mt, mt / 8, 12)) {
        CHECK(0, "dummy model");
        model_free(&m);
        return;
    }
    CHECK_REL(m.cant.M_ii[0], mass_want, 1e-12, "dummy mass %.1f",
              mass_want);
    CHECK(fabs(HZ(m.omega_d[0]) - fd_want) < 0.005 * fd_want, "dummy "
          "fundamental %.3f Hz = %.3g", HZ(m.omega_d[0]), fd_want);
    const double dt = 2.5e-4, xi = 0.02;
    const int nt = 1201; /* 0.3 s */
    const int Sd = 12;
    double *qdd = malloc(sizeof(double) * C * nt);
    double *qd = malloc(sizeof(double) * C * nt);
    double *q = malloc(sizeof(double) * C * nt);
    /* the delivered composite response: lowest C modes only */
    modal_transient(78, C, m.phi_c, m.omega_c, xi, nt, dt, q, qd, qdd);
    gm_err e = {0};
    gm_recover_input in = model_input(&m, C, m.cant.M_ii);
    gm_recovery r;
    int rc = recover_modes(&in, &r, &e);
    CHECK(rc == 0, "recovery (C = %d): %s", C, rc ? e.msg : "ok");
    if (rc) {
        recover_free(&r);
        model_free(&m);
        free(qdd);
        free(qd);
        free(q);
        return;
    }
    double ftab = 0;
    CHECK(recover_damping_table(&r, 1, &ftab, &xi, &e) == 0 &&
              r.damping_rule == GM_DAMP_TABLE && r.xi[5] == xi,
          "damping table (constant 2 %%) evaluated at Omega_l");
    /* reference: LV + M0 direct modes and their exact transient */
    double lam[63], *phi = malloc(sizeof(double) * 63 * 63), om[63];
    lv_direct(m.cant.M_ii, lam, phi);
    for (int l = 0; l < 63; l++) {
        double w = sqrt(fmax(lam[l], 0));
        om[l] = w < GM_RECOVER_RIGID_OMEGA ? 0 : w;
    }
    double *ref = malloc(sizeof(double) * 63 * nt);
    modal_transient(63, 63, phi, om, xi, nt, dt, NULL, NULL, ref);
    int L = r.L;
    double *F_c = malloc(sizeof(double) * C * nt);
    double *Qf = malloc(sizeof(double) * L * nt);
    double *Qi = malloc(sizeof(double) * L * nt);
    double *Qp = malloc(sizeof(double) * L * nt);
    double *Q1 = malloc(sizeof(double) * L * nt);
    double *Q2 = malloc(sizeof(double) * L * nt);
    double xi_d[12];
    for (int d = 0; d < Sd; d++)
        xi_d[d] = xi;
    /* forcing route, delivered q, qd and integrated from qdd alone */
    CHECK(recover_composite_forcing(C, nt, dt, m.omega_c, (double[78]){0}, qdd,
                                    qd, NULL, F_c, NULL, &e) == GMSS_E_ARG,
          "only one of q_c / qd_c refused");
    double xic[78];
    for (int c = 0; c < C; c++)
        xic[c] = xi;
    rc = recover_composite_forcing(C, nt, dt, m.omega_c, xic, qdd, qd, q, F_c,
                                   NULL, &e);
    rc = rc ? rc : recover_accel_forcing(&r, nt, dt, F_c, Qf, &e);
    CHECK(rc == 0, "forcing route (delivered q_c, qd_c): %s",
          rc ? e.msg : "ok");
    rc = recover_composite_forcing(C, nt, dt, m.omega_c, xic, qdd, NULL, NULL,
                                   F_c, NULL, &e);
    rc = rc ? rc : recover_accel_forcing(&r, nt, dt, F_c, Qi, &e);
    CHECK(rc == 0, "forcing route (q_c, qd_c integrated from qdd_c)");
    rc = recover_accel_pencil(&r, nt, dt, F_c, Qp, &e);
    CHECK(rc == 0, "pencil transient [C-14]: %s", rc ? e.msg : "ok");
    rc = recover_accel_approx1(&r, xi_d, nt, dt, qdd, Q1, &e);
    CHECK(rc == 0, "approximate solution 1: %s", rc ? e.msg : "ok");
    rc = recover_accel_approx2(&r, xi_d, nt, dt, qdd, Q2, &e);
    CHECK(rc == 0, "approximate solution 2: %s", rc ? e.msg : "ok");
    /* mode match: recovered l <-> direct l by frequency (checked) */
    double ef = 0, ei = 0, ep = 0, e1min = 1e9, e1max = 0, e2max = 0;
    for (int l = 3; l < 12; l++) {
        if (C == 78)
            CHECK_REL(r.Omega[l], sqrt(lam[l]), 1e-4, "mode %d recovered "
                      "freq %.4f Hz matches direct", l + 1, HZ(r.Omega[l]));
        double pr = peak(63, l, nt, ref);
        double d_f = fabs(peak(L, l, nt, Qf) - pr) / pr;
        double d_i = fabs(peak(L, l, nt, Qi) - pr) / pr;
        double d_p = fabs(peak(L, l, nt, Qp) - peak(L, l, nt, Qi)) /
                     peak(L, l, nt, Qi);
        double d_1 = fabs(peak(L, l, nt, Q1) - pr) / pr;
        double d_2 = fabs(peak(L, l, nt, Q2) - pr) / pr;
        printf("# mode %2d %7.3f Hz peak |Qdd| ref %.4e: forcing %.2e "
               "(integrated %.2e), pencil vs forcing %.2e, approx1 %.2e, "
               "approx2 %.2e\n", l + 1, HZ(r.Omega[l]), pr, d_f, d_i, d_p,
               d_1, d_2);
        ef = fmax(ef, d_f);
        ei = fmax(ei, d_i);
        ep = fmax(ep, d_p);
        e1min = fmin(e1min, d_1);
        e1max = fmax(e1max, d_1);
        e2max = fmax(e2max, d_2);
    }
    printf("# modes 4-12 peak error: forcing %.2f %% (from qdd only %.2f %%), "
           "pencil vs forcing %.2f %%, approx 1 %.1f-%.1f %%, approx 2 max "
           "%.1f %%\n", 100 * ef, 100 * ei, 100 * ep, 100 * e1min,
           100 * e1max, 100 * e2max);
    *ef_out = fmax(ef, ei);
    *e1_out = e1max;
    if (!full)
        goto out;
    CHECK(ef <= 1e-6, "forcing route with delivered q_c, qd_c and all modes "
          "is exact (max %.1e)", ef);
    CHECK(ep <= 0.03, "pencil transient agrees with the forcing route to "
          "3 %% (max %.2f %%)", 100 * ep);
    double diff[GM_STICK_MAX_DOF / 8]; /* >= L = 66 */
    int nwarn = 0;
    gm_log lg = {.fn = NULL, .user = NULL};
    double worst = recover_accel_compare(L, nt, Q1, Qf, diff, &lg,
                                         "approximate solution 1");
    for (int l = 3; l < 12; l++)
        nwarn += diff[l] > GM_RECOVER_APPROX_WARN;
    CHECK(worst > GM_RECOVER_APPROX_WARN && nwarn > 0,
          "compare flags approximate solution 1 above 10 %% (%d modes)",
          nwarn);
    /* energy-weighted damping map: 2 % composite -> about 2 % recovered */
    CHECK(recover_damping_energy(&r, xic, &e) == 0 &&
              r.damping_rule == GM_DAMP_ENERGY,
          "energy-weighted damping map");
    CHECK(r.xi[0] == 0 && fabs(r.xi[3] - xi) < 0.5 * xi, "energy map: rigid "
          "0, mode 4 %.4f near 0.02", r.xi[3]);
out:
    free(ref);
    free(phi);
    free(F_c);
    free(Qf);
    free(Qi);
    free(Qp);
    free(Q1);
    free(Q2);
    free(qdd);
    free(qd);
    free(q);
    recover_free(&r);
    model_free(&m);
}

static void test_accel(void)
{
    double ef, e1;
    printf("# dummy 440 kg, 5.15 Hz, all 78 composite modes\n");
    accel_case(4e6, 400, 78, 440.5, 5.15, 1, &ef, &e1);
    CHECK(ef <= 0.03, "440 kg / 5.15 Hz, all 78: forcing route peak error "
          "<= 3 %% on modes 4-12 (max %.2f %%)", 100 * ef);
    CHECK(e1 > 0.20 && e1 > 5 * ef, "440 kg / 5.15 Hz: approximate solution "
          "1 misses by far more (max %.0f %%; table 22-324 %%)", 100 * e1);
    printf("# dummy 80 kg, 46.3 Hz, all 78 composite modes\n");
    accel_case(4e7, 40, 78, 80.5, 46.3, 0, &ef, &e1);
    CHECK(ef <= 0.03, "80 kg / 46.3 Hz, all 78: forcing route <= 3 %% (max "
          "%.2f %%)", 100 * ef);
    CHECK(e1 > 0.10 && e1 > 5 * ef, "80 kg / 46.3 Hz: approximate solution "
          "1 misses by far more (max %.0f %%; table 0.3-173 %%)", 100 * e1);
    printf("# dummy 80 kg, 46.3 Hz, lowest 40 composite modes\n");
    accel_case(4e7, 40, 40, 80.5, 46.3, 0, &ef, &e1);
    CHECK(ef <= 0.08, "80 kg / 46.3 Hz, lowest 40: forcing route <= 8 %% "
          "(max %.2f %%; table 0.0-7.9 %%)", 100 * ef);
    printf("# dummy 50 kg, 228 Hz, all 78 composite modes\n");
    accel_case(4e8, 10, 78, 50.5, 228, 0, &ef, &e1);
    CHECK(e1 <= 0.03, "50 kg / 228 Hz (dummy above the LV band): "
          "approximate solution 1 within 3 %% (max %.2f %%; table 0.0-1.8 "
          "%%)", 100 * e1);
}

/* ---- SDOF integrator against closed forms -------------------------------- */

static void test_sdof(void)
{
    const double w = 7.0, xi = 0.05, dt = 0.013, F = 2.5;
    const int nt = 400;
    double f[400], q[400], qd[400], qdd[400];
    gm_err e = {0};
    for (int k = 0; k < nt; k++)
        f[k] = F;
    recover_sdof_ramp(w, xi, dt, nt, f, 0, 0, q, qd, qdd, &e);
    double wd = w * sqrt(1 - xi * xi), wmax = 0;
    for (int k = 0; k < nt; k++) {
        double t = k * dt;
        double ex = F / (w * w) *
                    (1 - exp(-xi * w * t) *
                             (cos(wd * t) + xi * w / wd * sin(wd * t)));
        wmax = fmax(wmax, fabs(q[k] - ex));
    }
    CHECK(wmax < 1e-12 * F, "step response exact at large dt (%.1e)", wmax);
    /* ramp f = t on an undamped oscillator: q = (t - sin(w t)/w)/w^2 */
    for (int k = 0; k < nt; k++)
        f[k] = k * dt;
    recover_sdof_ramp(w, 0, dt, nt, f, 0, 0, q, qd, qdd, &e);
    wmax = 0;
    for (int k = 0; k < nt; k++) {
        double t = k * dt;
        wmax = fmax(wmax, fabs(q[k] - (t - sin(w * t) / w) / (w * w)));
    }
    CHECK(wmax < 1e-12, "ramp response exact (%.1e)", wmax);
    /* omega = 0: qdd = f, q = t^3/6 for f = t */
    recover_sdof_ramp(0, 0, dt, nt, f, 0, 0, q, qd, qdd, &e);
    double t = (nt - 1) * dt;
    CHECK_REL(q[nt - 1], t * t * t / 6, 1e-12, "rigid mode double integral");
    CHECK_REL(qdd[nt - 1], t, 1e-14, "rigid mode qdd = f");
    /* free vibration from an initial state */
    for (int k = 0; k < nt; k++)
        f[k] = 0;
    recover_sdof_ramp(w, 0, dt, nt, f, 1.0, 0, q, NULL, NULL, &e);
    CHECK_ABS(q[nt - 1], cos(w * t), 1e-12, "free vibration cos(w t)");
    f[7] = NAN;
    EXPECT_RC(recover_sdof_ramp(w, 0, dt, nt, f, 0, 0, q, NULL, NULL, &e),
              GMSS_E_ARG, "NaN forcing refused");
    CHECK(recover_sdof_ramp(-1, 0, dt, nt, f, 0, 0, q, NULL, NULL, &e) ==
              GMSS_E_ARG, "negative omega refused");
}

/* ---- bad input ----------------------------------------------------------- */

static void test_errors(void)
{
    gm_err e = {0};
    gm_recovery r;
    double phi[3] = {1, 0.5, 0.2}, om[3] = {1, 2, 3}, omd[1] = {3},
           mdi[1] = {0}, Mii[1] = {0}, M0[1] = {0};
    gm_recover_input in = {.ni = 1, .C = 3, .Sd = 1, .phi_ic = phi,
                           .omega_c = om, .omega_d = omd, .m_di = mdi,
                           .M_iid = Mii, .M0 = M0};
    gm_recover_input b = in;
    b.Sd = 4;
    EXPECT_RC(recover_modes(&b, &r, &e), GMSS_E_ARG, "S_d > C refused");
    recover_free(&r);
    b = in;
    b.ni = GM_PAIR_MAX_NI + 1; /* refused before any array is read */
    CHECK(recover_modes(&b, &r, &e) == GMSS_E_ARG, "n_i = GM_PAIR_MAX_NI + "
          "1 = %d refused", GM_PAIR_MAX_NI + 1);
    recover_free(&r);
    b = in;
    double phin[3] = {1, NAN, 0.2};
    b.phi_ic = phin;
    EXPECT_RC(recover_modes(&b, &r, &e), GMSS_E_ARG, "NaN in phi_ic refused");
    recover_free(&r);
    b = in;
    double omdn[1] = {0};
    b.omega_d = omdn;
    CHECK(recover_modes(&b, &r, &e) == GMSS_E_ARG, "omega_d = 0 refused");
    recover_free(&r);
    /* singular Mt: M_iid - M0 = 1 cancels the composite mass in the only
     * interface direction of a one-mode composite */
    double p1[1] = {1}, o1[1] = {1}, m1[1] = {1};
    gm_recover_input s = {.ni = 1, .C = 1, .Sd = 0, .phi_ic = p1,
                          .omega_c = o1, .M_iid = m1};
    EXPECT_RC(recover_modes(&s, &r, &e), GMSS_E_NUMERIC, "singular Mtilde");
    recover_free(&r);
    /* 2x2 M0 not symmetric */
    double p2[2] = {1, 0}, M2[4] = {1, 0, 0, 1}, M02[4] = {0, 1, 0, 0};
    gm_recover_input a = {.ni = 2, .C = 1, .Sd = 0, .phi_ic = p2,
                          .omega_c = o1, .M_iid = M2, .M0 = M02};
    EXPECT_RC(recover_modes(&a, &r, &e), GMSS_E_ARG, "asymmetric M0 refused");
    recover_free(&r);
    /* classification count failure: M_ii,d phi^2 = 4 > 1 takes more mass
     * out of composite mode 1 than it has (Mt_11 = -3 < 0); with the
     * uncoupled dummy root (g = -1) there are two g < 0 roots for one
     * g > 0 root: 0 LV roots, C - S_d = 1 expected */
    double pc[2] = {2, 0}, oc[2] = {1, 2}, od[1] = {3}, md[1] = {0},
           Mi[1] = {1};
    gm_recover_input f = {.ni = 1, .C = 2, .Sd = 1, .phi_ic = pc,
                          .omega_c = oc, .omega_d = od, .m_di = md,
                          .M_iid = Mi};
    int rc = recover_modes(&f, &r, &e);
    CHECK(rc == GMSS_E_NUMERIC && strstr(e.msg, "expected") != NULL,
          "wrong LV count is an error: %.120s", e.msg);
    CHECK(r.nroot == 3 && r.root != NULL && r.L == 0 && r.V == NULL,
          "root table kept for the diagnostics on that error");
    char txt[2048];
    recover_root_table(&r, txt, sizeof txt);
    CHECK(strstr(txt, "g<0, unassigned") && strstr(txt, "paired"),
          "root table names the classes and the unpaired root");
    recover_free(&r);
    /* damping/transient routes refuse a recovery without modes or xi */
    double Q[4], Fc[4] = {0};
    CHECK(recover_accel_forcing(&r, 2, 0.1, Fc, Q, &e) == GMSS_E_ARG,
          "forcing route without modes refused");
    double ft[2] = {10, 5};
    double xt[2] = {0.01, 0.02};
    CHECK(recover_damping_table(&r, 2, ft, xt, &e) == GMSS_E_ARG,
          "damping table decreasing frequencies refused");
    recover_free(&r);
}


/* ---- the project's sample problem: recovered Qdd_l by the forcing route
 * against an independent exact transient of the LV + M0 model -------------
 * Reference: the LV stick with the dummy's rigid mass M_ii at the interface
 * node, its own free-free modes (dsygvd), the event's physical load at the
 * engine grid projected on them, each mode integrated exactly with the same
 * 1 % damping.  Recovered: Appendix C from the composite modes + dummy data,
 * composite forcing [C-1] from the delivered q, qd, qdd, F_l = V_L' {F_c; 0}.
 * Modes whose frequencies coincide (within GROUP_RTOL) are compared as a
 * group through max_t of the norm of their accelerations (the basis inside
 * a repeated eigenvalue is arbitrary). */
#define GROUP_RTOL 1e-6
static void test_sample_accel(double dt)
{
    gm_sample_opts so;
    sample_opts_default(&so);
    so.dt = dt;
    gm_sample smp;
    gm_err e;
    gm_err_clear(&e);
    int st = sample_build(&so, &smp, &e);
    CHECK(st == 0, "sample built at dt %.3g (%s)", dt, e.msg);
    if (st)
        return;
    const int n = smp.lv.ndof, C = smp.ncomp, Sd = smp.dummy_cant.nmode;
    const int nt = smp.event_qddot.nrow;
    const int iface = smp.lv_iface_node, eng = smp.lv_engine_node;
    double *K = malloc(sizeof(double) * n * n), *M = malloc(sizeof(double) * n * n);
    double *lam = malloc(sizeof(double) * n), *phi = malloc(sizeof(double) * n * n);
    memcpy(K, smp.lv.K, sizeof(double) * n * n);
    memcpy(M, smp.lv.M, sizeof(double) * n * n);
    for (int a = 0; a < 6; a++)
        for (int b = 0; b < 6; b++)
            M[(iface * 6 + a) + (size_t)n * (iface * 6 + b)] +=
                smp.dummy_cant.M_ii[a + 6 * b];
    st = stick_eigen(n, K, M, lam, phi, &e);
    CHECK(st == 0, "direct LV + M0 eigen-solution (%s)", e.msg);
    const double wrig = 2 * PI * 0.01;
    double *Qref = calloc((size_t)n * nt, sizeof(double));
    double *f = calloc((size_t)nt, sizeof(double));
    double *qdd = calloc((size_t)nt, sizeof(double));
    const gm_table *F = &smp.event_force;
    for (int l = 0; !st && l < n; l++) {
        for (int k = 0; k < nt; k++) {
            double s = 0;
            for (int c = 0; c < 3; c++)
                s += phi[(eng * 6 + c) + (size_t)n * l] *
                     F->data[(size_t)k * F->ncol + 1 + c];
            f[k] = s;
        }
        double w = lam[l] > wrig * wrig ? sqrt(lam[l]) : 0.0;
        st = recover_sdof_ramp(w, w > 0 ? 0.01 : 0.0, dt, nt, f, 0, 0, NULL,
                               NULL, qdd, &e);
        for (int k = 0; k < nt; k++)
            Qref[l + (size_t)n * k] = qdd[k];
    }
    /* recovery from the deliveries (in memory) */
    double *phi_ic = malloc(sizeof(double) * 6 * C);
    double *omega_c = malloc(sizeof(double) * C), *omega_d = malloc(sizeof(double) * Sd);
    for (int c = 0; c < C; c++) {
        for (int i = 0; i < 6; i++)
            phi_ic[i + 6 * c] =
                smp.comp_phi[(iface * 6 + i) + (size_t)smp.composite.ndof * c];
        omega_c[c] = smp.comp_lambda[c] > wrig * wrig ? sqrt(smp.comp_lambda[c]) : 0;
    }
    for (int d = 0; d < Sd; d++)
        omega_d[d] = sqrt(smp.dummy_cant.lambda[d]);
    gm_recover_input in = {6, C, Sd, phi_ic, omega_c, omega_d,
                           smp.dummy_cant.m_di, smp.dummy_cant.M_ii,
                           smp.dummy_cant.M_ii};
    gm_recovery rec;
    memset(&rec, 0, sizeof rec);
    if (!st)
        st = recover_modes(&in, &rec, &e);
    CHECK(st == 0 && rec.L == n, "sample: %d LV modes recovered (%s)", rec.L,
          e.msg);
    /* issue 20, session 13: the standard form from the Schur complement
     * of Mt's -I dummy block.  Its roots against the direct LV + M0
     * eigen-solution (the issue asks 1e-8), and its rcond(Mt), exact from
     * the explicit inverse, against 1 / (|Mt|_1 |Mt^-1|_1) with Mt^-1 from
     * an LU solve (dgesv) of the pencil's own Mt */
    if (!st && rec.L == n && dt == 2e-4) {
        double wf = 0;
        int ne = 0;
        for (int l = 0; l < n; l++)
            if (sqrt(fabs(lam[l])) >= wrig) {
                wf = fmax(wf, fabs(rec.Omega[l] * rec.Omega[l] / lam[l] - 1));
                ne++;
            }
        printf("# sample: %d elastic recovered Omega^2 vs direct LV + M0, "
               "worst rel %.2e\n", ne, wf);
        CHECK(ne >= 90 && wf <= 1e-8, "sample: %d elastic roots = direct LV "
              "+ M0 to 1e-8 (%.2e)", ne, wf);
        gm_lapack_int N = rec.N, info = 0;
        double *Mi = calloc((size_t)N * N, sizeof(double));
        double *Mc = malloc(sizeof(double) * (size_t)N * N);
        gm_lapack_int *ip = malloc(sizeof(gm_lapack_int) * (size_t)N);
        double mn = 0, in1 = 0;
        if (Mi && Mc && ip) {
            memcpy(Mc, rec.Mt, sizeof(double) * (size_t)N * N);
            for (int i = 0; i < N; i++)
                Mi[i * ((size_t)N + 1)] = 1;
            dgesv_(&N, &N, Mc, &N, ip, Mi, &N, &info);
            for (int j = 0; j < N; j++) {
                double a = 0, b = 0;
                for (int i = 0; i < N; i++) {
                    a += fabs(rec.Mt[i + (size_t)N * j]);
                    b += fabs(Mi[i + (size_t)N * j]);
                }
                mn = fmax(mn, a);
                in1 = fmax(in1, b);
            }
        }
        double rc_ref = info == 0 && mn > 0 && in1 > 0 ? 1 / (mn * in1) : 0;
        printf("# sample: rcond(Mt) %.6e, exact by dgesv %.6e\n",
               rec.rcond_Mt, rc_ref);
        CHECK(rc_ref > 0 && fabs(rec.rcond_Mt / rc_ref - 1) <= 1e-8,
              "sample: rcond(Mt) %.3e = 1 / (|Mt|_1 |Mt^-1|_1) by an LU "
              "inverse (%.3e)", rec.rcond_Mt, rc_ref);
        free(Mi);
        free(Mc);
        free(ip);
    }
    double one = 1.0, z = 0.01;
    if (!st)
        st = recover_damping_table(&rec, 1, &one, &z, &e);
    double *qddc = malloc(sizeof(double) * C * nt), *qdc = malloc(sizeof(double) * C * nt);
    double *qc = malloc(sizeof(double) * C * nt), *Fc = malloc(sizeof(double) * C * nt);
    double *Qrec = calloc((size_t)n * nt, sizeof(double));
    for (int k = 0; k < nt; k++)
        for (int c = 0; c < C; c++) {
            size_t col = (size_t)k * (C + 1) + 1 + c;
            qddc[c + (size_t)C * k] = smp.event_qddot.data[col];
            qdc[c + (size_t)C * k] = smp.event_qdot.data[col];
            qc[c + (size_t)C * k] = smp.event_q.data[col];
        }
    if (!st)
        st = recover_composite_forcing(C, nt, dt, omega_c, smp.comp_zeta, qddc,
                                       qdc, qc, Fc, NULL, &e);
    if (!st)
        st = recover_accel_forcing(&rec, nt, dt, Fc, Qrec, &e);
    CHECK(st == 0, "sample: forcing route ran (%s)", e.msg);
    if (!st) {
        double gmax = 0;
        for (size_t j = 0; j < (size_t)n * nt; j++)
            gmax = fmax(gmax, fabs(Qref[j]));
        double worst = 0;
        int worst_l = -1, ngroups = 0;
        for (int l = 0; l < n;) {
            int g1 = l + 1;
            while (g1 < n && fabs(sqrt(fabs(lam[g1])) - sqrt(fabs(lam[l]))) <=
                                 GROUP_RTOL * sqrt(fabs(lam[g1])))
                g1++;
            double pr = 0, pc = 0;
            for (int k = 0; k < nt; k++) {
                double a = 0, b = 0;
                for (int q = l; q < g1; q++) {
                    a += Qref[q + (size_t)n * k] * Qref[q + (size_t)n * k];
                    b += Qrec[q + (size_t)n * k] * Qrec[q + (size_t)n * k];
                }
                pr = fmax(pr, sqrt(a));
                pc = fmax(pc, sqrt(b));
            }
            if (sqrt(fabs(lam[l])) >= wrig && pr > 1e-9 * gmax) {
                double err = fabs(pc - pr) / pr;
                if (err > worst) {
                    worst = err;
                    worst_l = l;
                }
                ngroups++;
            }
            l = g1;
        }
        printf("# dt %.3g: %d elastic mode groups, worst peak error %.3e "
               "(mode %d, %.4g Hz)\n",
               dt, ngroups, worst, worst_l + 1,
               worst_l >= 0 ? sqrt(lam[worst_l]) / (2 * PI) : 0.0);
        /* exact for piecewise-linear forcing on both sides: what is left
           is the recovery's rounding (the issue asks 1 %) */
        CHECK(worst <= 1e-6,
              "sample, dt %.3g: recovered Qdd_l peaks (forcing route, all "
              "composite modes) within 1e-6 of the exact LV + M0 transient "
              "(worst %.2e over %d elastic modes)",
              dt, worst, ngroups);
        /* the seed's approximate solutions on the same data, for the record
           (doc/recovery.md): their largest per-mode peak difference */
        double *A = calloc((size_t)n * nt, sizeof(double));
        double *xi_d = malloc(sizeof(double) * Sd);
        for (int d = 0; d < Sd; d++)
            xi_d[d] = 0.01;
        for (int route = 1; route <= 2 && A; route++) {
            int r2 = route == 1
                         ? recover_accel_approx1(&rec, xi_d, nt, dt, qddc, A, &e)
                         : recover_accel_approx2(&rec, xi_d, nt, dt, qddc, A, &e);
            CHECK(r2 == 0, "sample: approximate solution %d ran (%s)", route,
                  e.msg);
            double w2 = 0;
            int wl = -1;
            for (int l = 0; r2 == 0 && l < n; l++) {
                double pr = 0, pa = 0;
                for (int k = 0; k < nt; k++) {
                    pr = fmax(pr, fabs(Qrec[l + (size_t)n * k]));
                    pa = fmax(pa, fabs(A[l + (size_t)n * k]));
                }
                /* modes carrying at least 0.1 % of the largest peak */
                if (sqrt(fabs(lam[l])) >= wrig && pr > 1e-3 * gmax &&
                    fabs(pa - pr) / pr > w2) {
                    w2 = fabs(pa - pr) / pr;
                    wl = l;
                }
            }
            printf("# dt %.3g: approximate solution %d: largest peak "
                   "difference from the forcing route over the modes "
                   "carrying >= 0.1 %% of the largest peak: %.1f %% (mode %d, "
                   "%.4g Hz)\n",
                   dt, route, 100 * w2, wl + 1,
                   wl >= 0 ? rec.Omega[wl] / (2 * PI) : 0.0);
        }
        free(A);
        free(xi_d);
    }
    recover_free(&rec);
    free(K), free(M), free(lam), free(phi), free(Qref), free(f), free(qdd);
    free(phi_ic), free(omega_c), free(omega_d), free(qddc), free(qdc);
    free(qc), free(Fc), free(Qrec);
    sample_free(&smp);
}


/* ==== robustness (issue #7) ===============================================
 * Each case has a defined behaviour checked against an independent
 * reference (direct eigen-solution of LV + M0 from the assembled stick or
 * hand matrices), doc/bad-inputs.md "Numerical robustness" lists them. */

/* Largest M-weighted residual of the columns of S (n x k) off the span of
 * the M-orthonormal columns of P (n x kp): ||(I - P P^T M) s||_M / ||s||_M
 * (the sine of the largest principal angle for orthonormal S). */
static double subspace_resid(int n, const double *Mdiag_full, int k,
                             const double *S, int kp, const double *P)
{
    double worst = 0;
    double *r = malloc(sizeof(double) * n);
    for (int j = 0; j < k; j++) {
        const double *s = S + (size_t)n * j;
        memcpy(r, s, sizeof(double) * n);
        for (int q = 0; q < kp; q++) {
            const double *p = P + (size_t)n * q;
            double c = 0;
            for (int a = 0; a < n; a++)
                for (int b = 0; b < n; b++)
                    c += p[a] * Mdiag_full[a + (size_t)n * b] * s[b];
            for (int a = 0; a < n; a++)
                r[a] -= c * p[a];
        }
        double nr = 0, ns = 0;
        for (int a = 0; a < n; a++)
            for (int b = 0; b < n; b++) {
                nr += r[a] * Mdiag_full[a + (size_t)n * b] * r[b];
                ns += s[a] * Mdiag_full[a + (size_t)n * b] * s[b];
            }
        worst = fmax(worst, sqrt(fabs(nr) / ns));
    }
    free(r);
    return worst;
}

/* 1. repeated frequencies: axisymmetric 3-D stick (EIy = EIz, Iy = Iz) so
 * the bending modes of LV, dummy, composite and LV + M0 come in exactly
 * repeated pairs, and the 6 rigid-body modes are one 6-fold root. */
static int beam3(gm_stick *s, int nn, double x0, double x1, double EA,
                 double EI, double GJ, double rhoA, double rhoIx)
{
    double x[32];
    gm_beam_section sec[32];
    gm_err e = {0};
    for (int i = 0; i < nn; i++)
        x[i] = x0 + (x1 - x0) * i / (nn - 1);
    for (int i = 0; i < nn - 1; i++)
        sec[i] = (gm_beam_section){.EA = EA, .EIz = EI, .EIy = EI, .GJ = GJ,
                                   .rhoA = rhoA, .rhoIx = rhoIx};
    int rc = stick_beam_build(3, nn, x, sec, s, &e);
    if (rc)
        printf("# %s\n", e.msg);
    return rc;
}

static void test_robust_repeated(void)
{
    gm_stick lv, dm, comp;
    gm_cantilever cant;
    gm_err e = {0};
    memset(&cant, 0, sizeof cant);
    const int nl = 11, top = nl - 1, nlv = 6 * nl;
    beam3(&lv, nl, 0, 30, 5e9, 2e9, 1.5e9, 800, 400);
    beam3(&dm, 4, 30, 33, 2e8, 4e6, 3e6, 150, 20);
    stick_add_point_mass(&dm, 3, 400, 50, 50, 50, &e);
    stick_clear_node_mass(&dm, 0, &e);
    const int idof[6] = {0, 1, 2, 3, 4, 5};
    int rc = stick_cantilever(&dm, 6, idof, 18, &cant, &e);
    int map[4];
    rc = rc ? rc : stick_attach(&lv, top, &dm, 0, &comp, map, &e);
    CHECK(rc == 0, "robustness/repeated: axisymmetric 3-D LV + dummy built "
          "(%s)", rc ? e.msg : "ok");
    if (rc)
        return;
    int n = comp.ndof, Sd = cant.nmode; /* 84 composite modes, 18 dummy */
    double *lam = malloc(sizeof(double) * n), *phi = malloc(sizeof(double) *
                                                             n * n);
    double *oc = malloc(sizeof(double) * n), *pic = malloc(sizeof(double) *
                                                           6 * n);
    double od[18];
    stick_eigen(n, comp.K, comp.M, lam, phi, &e);
    for (int d = 0; d < Sd; d++)
        od[d] = sqrt(cant.lambda[d]);
    for (int c = 0; c < n; c++) {
        double w = sqrt(fmax(lam[c], 0));
        oc[c] = w < GM_RECOVER_RIGID_OMEGA ? 0 : w;
        for (int a = 0; a < 6; a++)
            pic[a + 6 * c] = phi[6 * top + a + (size_t)n * c];
    }
    int npair_c = 0;
    for (int c = 7; c < n; c++)
        npair_c += fabs(lam[c] - lam[c - 1]) < 1e-10 * lam[c];
    printf("# axisymmetric composite: %d repeated pairs among %d modes\n",
           npair_c, n);
    CHECK(npair_c >= 20, "robustness/repeated: composite has %d exactly "
          "repeated pairs (>= 20)", npair_c);
    double *lamd = malloc(sizeof(double) * nlv),
           *phid = malloc(sizeof(double) * nlv * nlv),
           *sh = malloc(sizeof(double) * nlv * nlv);
    for (int pass = 0; pass < 2; pass++) {
        const double *M0 = pass ? cant.M_ii : NULL;
        gm_recover_input in = {.ni = 6, .C = n, .Sd = Sd, .phi_ic = pic,
                               .omega_c = oc, .omega_d = od,
                               .m_di = cant.m_di, .M_iid = cant.M_ii,
                               .M0 = M0};
        gm_recovery r;
        rc = recover_modes(&in, &r, &e);
        CHECK(rc == 0 && r.L == nlv, "robustness/repeated, M0 %s: %d LV "
              "modes recovered (%s)", pass ? "rigid" : "0", r.L,
              rc ? e.msg : "ok");
        if (rc) {
            if (getenv("GMSS_ROBUST_DEBUG")) {
                static char tab[1 << 16];
                recover_root_table(&r, tab, sizeof tab);
                printf("%s", tab);
            }
            recover_free(&r);
            continue;
        }
        /* direct LV + M0 */
        gm_stick d;
        beam3(&d, nl, 0, 30, 5e9, 2e9, 1.5e9, 800, 400);
        if (M0)
            stick_add_node_mass(&d, top, M0, &e);
        stick_eigen(nlv, d.K, d.M, lamd, phid, &e);
        /* physical LV shapes of the recovered modes: Phi_c(LV rows) V_c */
        for (int l = 0; l < nlv; l++)
            for (int i = 0; i < nlv; i++) {
                double sum = 0;
                for (int c = 0; c < n; c++)
                    sum += phi[i + (size_t)n * c] * r.V[c + (size_t)r.N * l];
                sh[i + (size_t)nlv * l] = sum;
            }
        double wf = 0, wpair = 0, wsub = 0, wrig = 0;
        int nclus = 0;
        for (int l = 0; l < nlv;) {
            int k = 1;
            if (l < 6)
                k = 6; /* the rigid-body 6-fold root */
            else
                while (l + k < nlv &&
                       lamd[l + k] - lamd[l] < 1e-8 * lamd[l])
                    k++;
            double res = subspace_resid(nlv, d.M, k, sh + (size_t)nlv * l, k,
                                        phid + (size_t)nlv * l);
            if (l < 6) {
                wrig = res;
            } else {
                for (int q = l; q < l + k; q++)
                    wf = fmax(wf, fabs(r.Omega[q] - sqrt(lamd[q])) /
                                      sqrt(lamd[q]));
                if (k == 2) {
                    nclus++;
                    wpair = fmax(wpair, fabs(r.Omega[l + 1] - r.Omega[l]) /
                                            r.Omega[l]);
                    /* the top pairs of the 10-element LV are 4-fold
                     * (near-coincident to 1e-9); compare pairs below
                     * 500 Hz, where gaps are clear */
                    if (HZ(r.Omega[l]) < 500)
                        wsub = fmax(wsub, res);
                }
            }
            l += k;
        }
        printf("# repeated, M0 %s: %d repeated pairs, freq diff %.2e, "
               "within-pair split %.2e, pair subspace %.2e, rigid subspace "
               "%.2e\n", pass ? "rigid" : "0", nclus, wf, wpair, wsub, wrig);
        CHECK(nclus >= 15 && wf < 1e-8, "robustness/repeated, M0 %s: every "
              "elastic frequency = direct LV + M0 to 1e-8 (%.1e), %d pairs",
              pass ? "rigid" : "0", wf, nclus);
        CHECK(wpair < 1e-9, "robustness/repeated, M0 %s: recovered pairs "
              "repeated to 1e-9 (%.1e)", pass ? "rigid" : "0", wpair);
        CHECK(wsub < 1e-6, "robustness/repeated, M0 %s: recovered pair "
              "subspaces = direct (sin max principal angle %.1e)",
              pass ? "rigid" : "0", wsub);
        CHECK(wrig < 1e-6, "robustness/repeated, M0 %s: rigid-body subspace "
              "= direct (%.1e)", pass ? "rigid" : "0", wrig);
        CHECK(r.ortho_mass < 1e-9, "robustness/repeated, M0 %s: V^T Mt V = I "
              "within pairs too (%.1e)", pass ? "rigid" : "0", r.ortho_mass);
        stick_free(&d);
        recover_free(&r);
    }
    free(lam), free(phi), free(oc), free(pic), free(lamd), free(phid);
    free(sh);
    stick_free(&lv), stick_free(&dm), stick_free(&comp);
    cantilever_free(&cant);
}

/* 2. rigid-body composite modes among the elastic ones, unsorted, with
 * the tiny eigenvalues real decks carry: the §11 planar model (15 dummy
 * modes, all 78 composite modes), composite modes delivered in a shuffled
 * order with the 3 rigid ones last, their lambda = +1e-6 (omega 1e-3
 * rad/s) or -1e-6 (which the reader maps to omega 0, plugin/run.c).
 * Same recovery as the sorted input; rigid LV modes by the absolute
 * threshold of method §4, count = interface size 3. */
static void test_robust_unsorted(void)
{
    model m;
    if (model_build(&m, 4e6, 150, 400, 50, 15)) {
        CHECK(0, "robustness/unsorted: model");
        model_free(&m);
        return;
    }
    const int C = 78;
    int perm[78];
    /* elastic modes 3..77 in a stride-7 shuffle, then rigid 2, 0, 1 */
    for (int k = 0; k < 75; k++)
        perm[k] = 3 + (k * 7) % 75;
    perm[75] = 2, perm[76] = 0, perm[77] = 1;
    double oc[78], pic[3 * 78];
    for (int k = 0; k < C; k++) {
        int c = perm[k];
        oc[k] = m.omega_c[c];
        if (c < 3) /* lambda +1e-6, -1e-6 (-> 0), +1e-6 */
            oc[k] = c == 1 ? 0.0 : 1e-3;
        for (int a = 0; a < 3; a++)
            pic[a + 3 * k] = m.phi_ic[a + 3 * c];
    }
    double lam[63], *phi = malloc(sizeof(double) * 63 * 63);
    gm_err e = {0};
    for (int pass = 0; pass < 2; pass++) {
        const double *M0 = pass ? m.cant.M_ii : NULL;
        gm_recover_input in = model_input(&m, C, M0);
        in.omega_c = oc;
        in.phi_ic = pic;
        gm_recovery r;
        int rc = recover_modes(&in, &r, &e);
        CHECK(rc == 0 && r.L == 63, "robustness/unsorted, M0 %s: 63 LV "
              "modes (%s)", pass ? "rigid" : "0", rc ? e.msg : "ok");
        if (rc) {
            recover_free(&r);
            continue;
        }
        lv_direct(M0, lam, phi);
        double wf = 0, wpsi = 0;
        for (int l = 3; l < 63; l++) {
            double fd = sqrt(lam[l]);
            wf = fmax(wf, fabs(r.Omega[l] - fd) / fd);
            double gap = fmin((lam[l] - lam[l - 1]) / lam[l],
                              l < 62 ? (lam[l + 1] - lam[l]) / lam[l] : 1);
            if (gap < 1e-6)
                continue;
            double sg = r.Psi[0 + 3 * l] * phi[IDOF_LV_TOP[0] + 63 * l] +
                        r.Psi[1 + 3 * l] * phi[IDOF_LV_TOP[1] + 63 * l] +
                        r.Psi[2 + 3 * l] * phi[IDOF_LV_TOP[2] + 63 * l];
            sg = sg < 0 ? -1 : 1;
            for (int a = 0; a < 3; a++)
                wpsi = fmax(wpsi, fabs(sg * r.Psi[a + 3 * l] -
                                       phi[IDOF_LV_TOP[a] + 63 * l]));
        }
        /* rigid: Psi of the 3 rigid LV modes spans the interface rigid
         * motion with unit mass of LV + M0: Psi_R Psi_R^T = M_RR^-1 at the
         * top (interface) point, independent of the basis in the cluster */
        double Pr[9] = {0}, Pd[9] = {0};
        for (int l = 0; l < 3; l++)
            for (int a = 0; a < 3; a++)
                for (int b = 0; b < 3; b++) {
                    Pr[a + 3 * b] += r.Psi[a + 3 * l] * r.Psi[b + 3 * l];
                    Pd[a + 3 * b] += phi[IDOF_LV_TOP[a] + 63 * l] *
                                     phi[IDOF_LV_TOP[b] + 63 * l];
                }
        double wr = 0, sc = 0;
        for (int k = 0; k < 9; k++) {
            wr = fmax(wr, fabs(Pr[k] - Pd[k]));
            sc = fmax(sc, fabs(Pd[k]));
        }
        int32_t rig[63];
        int nr = bound_rigid_detect(63, r.Omega, 0.01, rig);
        double wmax = 0;
        for (int l = 0; l < 3; l++)
            wmax = fmax(wmax, r.Omega[l]);
        printf("# unsorted, M0 %s: freq %.2e, Psi %.2e, rigid Psi Psi^T "
               "%.2e, rigid Omega <= %.2e rad/s, %d rigid\n",
               pass ? "rigid" : "0", wf, wpsi, wr / sc, wmax, nr);
        CHECK(wf < 1e-8, "robustness/unsorted, M0 %s: elastic frequencies "
              "= direct LV + M0 (%.1e)", pass ? "rigid" : "0", wf);
        CHECK(wpsi < 1e-6, "robustness/unsorted, M0 %s: elastic Psi = "
              "direct (%.1e)", pass ? "rigid" : "0", wpsi);
        CHECK(wr < 1e-8 * sc, "robustness/unsorted, M0 %s: rigid Psi Psi^T "
              "= direct (rel %.1e)", pass ? "rigid" : "0", wr / sc);
        CHECK(nr == 3 && rig[0] && rig[1] && rig[2] && !rig[3],
              "robustness/unsorted, M0 %s: 3 rigid LV modes by the 0.01 Hz "
              "absolute threshold = interface size (Omega <= %.1e rad/s)",
              pass ? "rigid" : "0", wmax);
        recover_free(&r);
    }
    free(phi);
    model_free(&m);
}

/* Hand model for cases 3 and 4 (n_i = 1): LV = masses m1 (base) and m2
 * (top = interface) joined by a spring k; dummy = mass md on a spring kd
 * from the top.  Composite 3 DOF, dummy 1 mode (omega_d^2 = kd/md,
 * phi_d = 1/sqrt(md), m_di = sqrt(md), M_ii,d = md).  Direct LV + M0:
 * lambda = 0 and k (1/m1 + 1/(m2 + M0)). */
typedef struct hand {
    double lam[3], phi[9], oc[3], pic[3], od, mdi, Mii;
} hand;

static int hand_build(double m1, double m2, double k, double md, double kd,
                      hand *h)
{
    double M[9] = {m1, 0, 0, 0, m2, 0, 0, 0, md};
    double K[9] = {k, -k, 0, -k, k + kd, -kd, 0, -kd, kd};
    gm_err e = {0};
    int rc = stick_eigen(3, K, M, h->lam, h->phi, &e);
    for (int c = 0; c < 3; c++) {
        double w = sqrt(fmax(h->lam[c], 0));
        h->oc[c] = w < GM_RECOVER_RIGID_OMEGA ? 0 : w;
        h->pic[c] = h->phi[1 + 3 * c];
    }
    h->od = sqrt(kd / md);
    h->mdi = sqrt(md);
    h->Mii = md;
    return rc;
}

/* 3. omega_d equal to a composite frequency.  With k/m1 = kd/md the
 * composite has a mode at exactly omega_d with no interface motion (the
 * base mass and the dummy swing against each other about a still top):
 * m1 = 2, m2 = 1, k = 8, md = 0.5, kd = 2: omega_d^2 = 4 = lambda_c.
 * Variants: as solved (lambda_c = 4 to rounding, phi_ic ~ 1e-16), made
 * exact (omega_c = omega_d = 2, phi_ic = 0), and omega_d moved by 1e-12
 * relative.  The recovered LV must be the direct one: lambda 0 and
 * 12 (M0 = 0), 8 (1/2 + 1/1.5) (M0 = M_ii,d). */
static void test_robust_wd_equal(void)
{
    hand h;
    gm_err e = {0};
    CHECK(hand_build(2, 1, 8, 0.5, 2, &h) == 0, "robustness/omega_d: hand "
          "model");
    int jc = -1;
    for (int c = 0; c < 3; c++)
        if (fabs(h.lam[c] - 4) < 1e-9)
            jc = c;
    CHECK(jc >= 0 && fabs(h.pic[jc]) < 1e-12, "robustness/omega_d: "
          "composite mode %d at lambda %.17g = omega_d^2, phi_ic %.1e", jc,
          jc >= 0 ? h.lam[jc] : NAN, jc >= 0 ? h.pic[jc] : NAN);
    if (jc < 0)
        return;
    for (int var = 0; var < 3; var++)
        for (int pass = 0; pass < 2; pass++) {
            double oc[3], pic[3], od = h.od;
            memcpy(oc, h.oc, sizeof oc);
            memcpy(pic, h.pic, sizeof pic);
            if (var == 1)
                oc[jc] = od, pic[jc] = 0;
            if (var == 2)
                od *= 1 + 1e-12;
            double M0 = h.Mii;
            gm_recover_input in = {.ni = 1, .C = 3, .Sd = 1, .phi_ic = pic,
                                   .omega_c = oc, .omega_d = &od,
                                   .m_di = &h.mdi, .M_iid = &h.Mii,
                                   .M0 = pass ? &M0 : NULL};
            gm_recovery r;
            int rc = recover_modes(&in, &r, &e);
            double want = 8 * (0.5 + 1 / (1 + (pass ? M0 : 0)));
            const char *vn[3] = {"as solved", "exact", "1e-12 apart"};
            if (rc == 0)
                printf("# omega_d %s, M0 %s: Omega^2 = %.3g, %.15g\n",
                       vn[var], pass ? "rigid" : "0", r.Omega[0] * r.Omega[0],
                       r.Omega[1] * r.Omega[1]);
            CHECK(rc == 0 && r.L == 2 && r.Omega[0] < GM_RECOVER_RIGID_OMEGA
                  && fabs(r.Omega[1] * r.Omega[1] / want - 1) < 1e-12,
                  "robustness/omega_d %s, M0 %s: L = 2, Omega^2 = 0 and "
                  "%.6g = direct (%s)", vn[var], pass ? "rigid" : "0", want,
                  rc ? e.msg : "ok");
            recover_free(&r);
        }
}

/* 4. nearly singular Mtilde.  (a) A dummy far heavier than the LV
 * (md = rho, kd = 3 rho, rho = 1e2 .. 1e16) recovered with M0 = 0: Mtilde
 * = I - phi_ci M_ii,d phi_ic loses its rigid direction, rcond ~ 1/rho^2.
 * (b) M0 = -(1 - eps) m2, a retained mass cancelling the LV top mass
 * (eps = 1e-1 .. 1e-15), rcond ~ 3 eps.  The measured accuracy of the
 * recovered elastic lambda against rcond(Mtilde): lambda = direct to
 * max(1e-12, 1e-15 / rcond), or GMSS_E_NUMERIC naming rcond (below
 * GM_RECOVER_RCOND_MIN, or when the |g| classification fails). */
static void test_robust_singular(void)
{
    gm_err e = {0};
    for (int p = 8; p <= 64; p += (p >= 14 && p < 22) ? 1 : 8) {
        double rho = pow(10.0, p / 4.0);
        hand h;
        hand_build(2, 1, 8, rho, 3 * rho, &h);
        gm_recover_input in = {.ni = 1, .C = 3, .Sd = 1, .phi_ic = h.pic,
                               .omega_c = h.oc, .omega_d = &h.od,
                               .m_di = &h.mdi, .M_iid = &h.Mii, .M0 = NULL};
        gm_recovery r;
        int rc = recover_modes(&in, &r, &e);
        double err = rc == 0 && r.L == 2
                         ? fabs(r.Omega[1] * r.Omega[1] / 12 - 1) : NAN;
        printf("# heavy dummy rho %.1e: rcond %.2e, rc %d, err %.2e (%.90s)\n",
               rho, r.rcond_Mt, rc, err, rc ? e.msg : "");
        double tol = fmax(1e-12, 1e-15 / r.rcond_Mt);
        int want_err = r.rcond_Mt < GM_RECOVER_RCOND_MIN;
        CHECK(want_err || rc ? rc == GMSS_E_NUMERIC && strstr(e.msg, "rcond")
                             : err <= tol,
              "robustness/singular Mtilde, dummy %.1e x LV, rcond %.1e: %s "
              "(%.1e)", rho, r.rcond_Mt, want_err ? "GMSS_E_NUMERIC naming "
              "rcond" : "lambda_1 = 12 to max(1e-12, 1e-15/rcond)", err);
        recover_free(&r);
    }
    /* the same through M0: a negative retained mass cancelling the LV top
     * mass, M0 = -(1 - eps) m2 (LV + M0 top mass eps): direct lambda =
     * 8 (1/2 + 1/eps) */
    hand h;
    hand_build(2, 1, 8, 0.5, 1.5, &h);
    for (int p = 4; p <= 60; p += 4) {
        double eps = pow(10.0, -p / 4.0), M0 = -(1 - eps);
        gm_recover_input in = {.ni = 1, .C = 3, .Sd = 1, .phi_ic = h.pic,
                               .omega_c = h.oc, .omega_d = &h.od,
                               .m_di = &h.mdi, .M_iid = &h.Mii, .M0 = &M0};
        gm_recovery r;
        int rc = recover_modes(&in, &r, &e);
        double want = 8 * (0.5 + 1 / eps);
        double err = rc == 0 && r.L == 2
                         ? fabs(r.Omega[1] * r.Omega[1] / want - 1) : NAN;
        printf("# M0 -> -m2, eps %.1e: rcond %.2e, rc %d, err %.2e (%.90s)\n",
               eps, r.rcond_Mt, rc, err, rc ? e.msg : "");
        double tol = fmax(1e-12, 1e-15 / r.rcond_Mt);
        int want_err = r.rcond_Mt < GM_RECOVER_RCOND_MIN;
        CHECK(want_err || rc ? rc == GMSS_E_NUMERIC && strstr(e.msg, "rcond")
                             : err <= tol,
              "robustness/singular Mtilde, LV + M0 top mass %.1e, rcond "
              "%.1e: %s (%.1e)", eps, r.rcond_Mt, want_err ?
              "GMSS_E_NUMERIC naming rcond" : "lambda_1 = direct to max(1e-12, "
              "1e-15/rcond)",
              err);
        recover_free(&r);
    }
}

/* ---- issue 15: truncated composite sets (campaign) ----------------------
 * Stick models with composite AND dummy modes cut at the same frequency, as
 * a delivery is: f_cut = k x the dummy's first cantilevered frequency,
 * k = 2 .. 20 (10 cut-offs), M0 = 0 and M0 = the dummy's rigid mass.
 * Reference: the direct eigen-solution of LV + M0 (stick_eigen).  Every
 * recovered LV root (i-th recovered against i-th direct, both ascending:
 * a spurious root kept or a true one dropped shifts the index and shows)
 * whose frequency is below f_cut / 3 must be within 2 % of the direct
 * one, or the recovery is refused (GMSS_E_NUMERIC) with a message naming
 * roots by frequency. */
typedef struct camp_model {
    const char *name;
    int dim, nl;          /* LV: 2 or 3-D, nodes over 0..30 m */
    double eiy;           /* LV EIy / EIz (3-D: close bending pairs) */
    double EI_d, rhoA_d, mt; /* dummy 6-node beam 30..33 m, tip mass */
} camp_model;

static int camp_beam(gm_stick *s, int dim, int nn, double x0, double x1,
                     double EA, double EIz, double EIy, double rhoA)
{
    double x[64];
    gm_beam_section sec[64];
    gm_err e = {0};
    for (int i = 0; i < nn; i++)
        x[i] = x0 + (x1 - x0) * i / (nn - 1);
    for (int i = 0; i < nn - 1; i++)
        sec[i] = (gm_beam_section){.EA = EA, .EIz = EIz, .EIy = EIy,
                                   .GJ = 0.75 * EIz, .rhoA = rhoA,
                                   .rhoIx = 0.5 * rhoA};
    return stick_beam_build(dim, nn, x, sec, s, &e);
}

typedef struct camp_data {
    int ni, n, nd, nlv;
    double *oc, *pic, *od, *mdi, Mii[36], *fdir[2]; /* fdir Hz, M0 0 / rigid */
} camp_data;

static void camp_free(camp_data *c)
{
    free(c->oc), free(c->pic), free(c->od), free(c->mdi);
    free(c->fdir[0]), free(c->fdir[1]);
    memset(c, 0, sizeof *c);
}

static int camp_build(const camp_model *cm, camp_data *c)
{
    gm_stick lv, dm, comp;
    gm_cantilever cant;
    gm_err e = {0};
    memset(c, 0, sizeof *c);
    memset(&cant, 0, sizeof cant);
    int dim = cm->dim, ndn = dim == 2 ? 3 : 6, nd = 6;
    if (camp_beam(&lv, dim, cm->nl, 0, 30, 5e9, 2e9, 2e9 * cm->eiy, 800) ||
        camp_beam(&dm, dim, nd, 30, 33, 2e8, cm->EI_d,
                  cm->EI_d * (dim == 3 ? 1.03 : 1), cm->rhoA_d))
        return -1;
    double j = cm->mt / 8;
    stick_add_point_mass(&dm, nd - 1, cm->mt, dim == 3 ? j : 0,
                         dim == 3 ? j : 0, j, &e);
    stick_clear_node_mass(&dm, 0, &e);
    const int idof[6] = {0, 1, 2, 3, 4, 5};
    int ndo = dm.ndof - ndn, map[8], rc;
    rc = stick_cantilever(&dm, ndn, idof, ndo, &cant, &e);
    rc = rc ? rc : stick_attach(&lv, cm->nl - 1, &dm, 0, &comp, map, &e);
    if (rc) {
        stick_free(&lv), stick_free(&dm);
        cantilever_free(&cant);
        return -1;
    }
    int n = comp.ndof, nlv = lv.ndof;
    c->ni = ndn, c->n = n, c->nd = ndo, c->nlv = nlv;
    c->oc = malloc(sizeof(double) * n);
    c->pic = malloc(sizeof(double) * ndn * n);
    c->od = malloc(sizeof(double) * ndo);
    c->mdi = malloc(sizeof(double) * ndo * ndn);
    double *lam = malloc(sizeof(double) * n),
           *phi = malloc(sizeof(double) * n * n);
    rc = stick_eigen(n, comp.K, comp.M, lam, phi, &e);
    for (int k = 0; !rc && k < n; k++) {
        double w = sqrt(fmax(lam[k], 0));
        c->oc[k] = w < GM_RECOVER_RIGID_OMEGA ? 0 : w;
        for (int a = 0; a < ndn; a++)
            c->pic[a + ndn * k] =
                phi[(cm->nl - 1) * ndn + a + (size_t)n * k];
    }
    for (int d = 0; d < ndo; d++)
        c->od[d] = sqrt(cant.lambda[d]);
    memcpy(c->mdi, cant.m_di, sizeof(double) * ndo * ndn);
    memcpy(c->Mii, cant.M_ii, sizeof(double) * ndn * ndn);
    for (int pass = 0; !rc && pass < 2; pass++) {
        gm_stick d;
        rc = camp_beam(&d, dim, cm->nl, 0, 30, 5e9, 2e9, 2e9 * cm->eiy, 800);
        if (!rc && pass)
            rc = stick_add_node_mass(&d, cm->nl - 1, cant.M_ii, &e);
        double *l2 = malloc(sizeof(double) * nlv),
               *p2 = malloc(sizeof(double) * nlv * nlv);
        rc = rc ? rc : stick_eigen(nlv, d.K, d.M, l2, p2, &e);
        c->fdir[pass] = malloc(sizeof(double) * nlv);
        for (int k = 0; k < nlv; k++)
            c->fdir[pass][k] = HZ(sqrt(fmax(l2[k], 0)));
        free(l2), free(p2);
        stick_free(&d);
    }
    free(lam), free(phi);
    stick_free(&lv), stick_free(&dm), stick_free(&comp);
    cantilever_free(&cant);
    return rc;
}

static void test_truncation_campaign(void)
{
    static const camp_model models[] = {
        {"planar, light 805 kg dummy, fd1 4.63 Hz", 2, 41, 1, 4e6, 150, 400},
        {"planar, heavy 5405 kg dummy, fd1 4.62 Hz (LV+M0 4.37)", 2, 41, 1,
         4e7, 150, 5000},
        {"planar, heavy 5405 kg dummy, fd1 12.66 Hz (LV+M0 12.52)", 2, 41,
         1, 3e8, 150, 5000},
        {"3-D, heavy 3405 kg dummy, fd1 5.93 Hz, LV pairs 0.25 % apart", 3,
         31, 1.005, 4e7, 150, 3000},
        {"3-D, light 120 kg dummy, fd1 24.5 Hz", 3, 31, 1.005, 2e7, 15, 80},
        {"3-D, heavy 6405 kg dummy, fd1 7.32 Hz", 3, 31, 1.003, 1.2e8, 150,
         6000},
    };
    static const double mult[] = {2, 3, 4, 5, 6, 8, 10, 12, 15, 20};
    const int nmult = (int)(sizeof mult / sizeof mult[0]);
    int n_acc = 0, n_acc_roots = 0, n_ref = 0, n_bad = 0, n_case = 0;
    /* under valgrind (check.h) every third cut-off of each model */
    const int kstep = check_under_valgrind() ? 3 : 1;
    double worst_acc = 0;
    printf("# truncation campaign: model | cut = k x fd1 | M0 | C, S_d | "
           "outcome | roots below cut/3 | worst error there\n");
    for (size_t mi = 0; mi < sizeof models / sizeof models[0]; mi++) {
        camp_data c;
        if (camp_build(&models[mi], &c)) {
            CHECK(0, "campaign: build %s", models[mi].name);
            camp_free(&c);
            continue;
        }
        double fd1 = HZ(c.od[0]);
        double *mdi = malloc(sizeof(double) * c.nd * c.ni);
        for (int k = (int)(mi % (size_t)kstep); k < nmult; k += kstep)
            for (int rig = 0; rig < 2; rig++) {
                double fcut = mult[k] * fd1;
                int C = 0, Sd = 0;
                while (C < c.n && HZ(c.oc[C]) <= fcut)
                    C++;
                while (Sd < c.nd && HZ(c.od[Sd]) <= fcut)
                    Sd++;
                if (C >= c.n)
                    continue;
                for (int d = 0; d < Sd; d++)
                    for (int a = 0; a < c.ni; a++)
                        mdi[d + Sd * a] = c.mdi[d + c.nd * a];
                gm_recover_input in = {.ni = c.ni, .C = C, .Sd = Sd,
                                       .phi_ic = c.pic, .omega_c = c.oc,
                                       .omega_d = c.od, .m_di = mdi,
                                       .M_iid = c.Mii,
                                       .M0 = rig ? c.Mii : NULL};
                gm_recovery r;
                gm_err e = {0};
                int rc = recover_modes(&in, &r, &e);
                n_case++;
                const double *fd = c.fdir[rig];
                double worst = 0;
                int nb = 0, wl = -1;
                if (rc == 0)
                    for (int l = 0; l < r.L && l < c.nlv; l++) {
                        double f = HZ(r.Omega[l]);
                        if (fd[l] < 0.01 || fmin(f, fd[l]) >= fcut / 3)
                            continue;
                        nb++;
                        double er = fabs(f / fd[l] - 1);
                        if (er > worst)
                            worst = er, wl = l;
                    }
                const char *out;
                if (rc == 0 && worst <= 0.02) {
                    out = "accepted";
                    n_acc++;
                    n_acc_roots += nb;
                    worst_acc = fmax(worst_acc, worst);
                } else if (rc == 0) {
                    out = "WRONG";
                    n_bad++;
                } else {
                    out = "refused";
                    n_ref++;
                }
                printf("# %s | %.0f x %.3g = %.4g Hz | %s | %d, %d | %s | "
                       "%d | %.2e", models[mi].name, mult[k], fd1, fcut,
                       rig ? "rigid" : "0", C, Sd, out, nb, worst);
                if (wl >= 0 && worst > 0.02)
                    printf(" (mode %d: %.4f Hz, direct %.4f Hz)", wl + 1,
                           HZ(r.Omega[wl]), fd[wl]);
                printf("\n");
                if (rc)
                    printf("#   refused: %.300s\n", e.msg);
                CHECK(rc == 0 ? worst <= 0.02
                              : rc == GMSS_E_NUMERIC && strstr(e.msg, "Hz"),
                      "campaign %s, cut %.4g Hz, M0 %s: %s (worst %.2e "
                      "below cut/3)", models[mi].name, fcut,
                      rig ? "rigid" : "0", rc == 0 ? "every root below "
                      "cut/3 within 2 % of the direct LV + M0 solution"
                      : "refused naming roots by frequency", worst);
                recover_free(&r);
            }
        free(mdi);
        camp_free(&c);
    }
    printf("# truncation campaign: %d recoveries: %d accepted (%d roots "
           "below cut/3, worst %.2e), %d refused, %d wrong\n", n_case, n_acc,
           n_acc_roots, worst_acc, n_ref, n_bad);
    CHECK(n_bad == 0, "campaign: no recovery accepted with a root below "
          "cut/3 more than 2 %% off (%d)", n_bad);
    CHECK(n_acc_roots >= 100 / kstep, "campaign: the accepted recoveries "
          "cover %d roots below cut/3 (>= %d: the check is not passed by "
          "refusing)", n_acc_roots, 100 / kstep);
}

/* ==== issue 15: an event that does not start at rest =====================
 * The sample's engine cut-off variant: at t = 0 the structure is in its
 * quasi-static equilibrium under a steady 8e5 N thrust (steady rigid-body
 * acceleration, elastic modes at their static deflection); the thrust then
 * falls to 0.  Independent references: (a) the direct LV + M0 modal
 * solution (stick_eigen of the assembled LV + dummy rigid mass), each mode
 * started at its static deflection; (b) the sample's own exact transient
 * of the physical LV + new SC model (all 156 modes, each from its static
 * deflection = the physical model's static equilibrium). */

/* Worst relative peak error over elastic groups of coinciding frequencies
 * (RSS within a group: repeated bending pairs have a free basis), over the
 * groups carrying at least `floor` of the largest reference peak. */
static double group_peak_err(int n, const double *lam, int nt,
                             const double *Qref, const double *Qrec,
                             double wrig, double floor, int *ngroups)
{
    double gmax = 0, worst = 0;
    for (size_t j = 0; j < (size_t)n * nt; j++)
        gmax = fmax(gmax, fabs(Qref[j]));
    *ngroups = 0;
    for (int l = 0; l < n;) {
        int g1 = l + 1;
        while (g1 < n && fabs(sqrt(fabs(lam[g1])) - sqrt(fabs(lam[l]))) <=
                             GROUP_RTOL * sqrt(fabs(lam[g1])))
            g1++;
        double pr = 0, pc = 0;
        for (int k = 0; k < nt; k++) {
            double a = 0, b = 0;
            for (int q = l; q < g1; q++) {
                a += Qref[q + (size_t)n * k] * Qref[q + (size_t)n * k];
                b += Qrec[q + (size_t)n * k] * Qrec[q + (size_t)n * k];
            }
            pr = fmax(pr, sqrt(a));
            pc = fmax(pc, sqrt(b));
        }
        if (sqrt(fabs(lam[l])) >= wrig && pr > floor * gmax) {
            worst = fmax(worst, fabs(pc - pr) / pr);
            (*ngroups)++;
        }
        l = g1;
    }
    return worst;
}

static void test_sample_cutoff(void)
{
    gm_sample_opts so;
    sample_opts_default(&so);
    so.variant = GM_SAMPLE_CUTOFF;
    so.duration = 0.4;
    gm_sample smp;
    gm_err e;
    gm_err_clear(&e);
    int st = sample_build(&so, &smp, &e);
    CHECK(st == 0, "cut-off sample built (%s)", e.msg);
    if (st)
        return;
    const double dt = so.dt, wrig = 2 * PI * 0.01;
    const int n = smp.lv.ndof, C = smp.ncomp, Sd = smp.dummy_cant.nmode;
    const int nt = smp.event_qddot.nrow, S = smp.sc_cant.nmode;
    const int iface = smp.lv_iface_node, eng = smp.lv_engine_node;
    /* (a) direct LV + M0 (M0 = the dummy's rigid mass), from its static
       deflection under the first load sample */
    double *K = malloc(sizeof(double) * n * n), *M = malloc(sizeof(double) * n * n);
    double *lam = malloc(sizeof(double) * n), *phi = malloc(sizeof(double) * n * n);
    memcpy(K, smp.lv.K, sizeof(double) * n * n);
    memcpy(M, smp.lv.M, sizeof(double) * n * n);
    for (int a = 0; a < 6; a++)
        for (int b = 0; b < 6; b++)
            M[(iface * 6 + a) + (size_t)n * (iface * 6 + b)] +=
                smp.dummy_cant.M_ii[a + 6 * b];
    st = stick_eigen(n, K, M, lam, phi, &e);
    CHECK(st == 0, "cut-off: direct LV + M0 eigen-solution (%s)", e.msg);
    double *Qref = calloc((size_t)n * nt, sizeof(double));
    double *f = calloc((size_t)nt, sizeof(double));
    double *qdd = calloc((size_t)nt, sizeof(double));
    const gm_table *F = &smp.event_force;
    for (int l = 0; !st && l < n; l++) {
        for (int k = 0; k < nt; k++) {
            double s = 0;
            for (int c = 0; c < 3; c++)
                s += phi[(eng * 6 + c) + (size_t)n * l] *
                     F->data[(size_t)k * F->ncol + 1 + c];
            f[k] = s;
        }
        double w = lam[l] > wrig * wrig ? sqrt(lam[l]) : 0.0;
        st = recover_sdof_ramp(w, w > 0 ? 0.01 : 0.0, dt, nt, f,
                               w > 0 ? f[0] / (w * w) : 0.0, 0, NULL, NULL,
                               qdd, &e);
        for (int k = 0; k < nt; k++)
            Qref[l + (size_t)n * k] = qdd[k];
    }
    /* the recovery from the deliveries */
    double *phi_ic = malloc(sizeof(double) * 6 * C);
    double *omega_c = malloc(sizeof(double) * C), *omega_d = malloc(sizeof(double) * Sd);
    for (int c = 0; c < C; c++) {
        for (int i = 0; i < 6; i++)
            phi_ic[i + 6 * c] =
                smp.comp_phi[(iface * 6 + i) + (size_t)smp.composite.ndof * c];
        omega_c[c] = smp.comp_lambda[c] > wrig * wrig ? sqrt(smp.comp_lambda[c]) : 0;
    }
    for (int d = 0; d < Sd; d++)
        omega_d[d] = sqrt(smp.dummy_cant.lambda[d]);
    gm_recover_input in = {6, C, Sd, phi_ic, omega_c, omega_d,
                           smp.dummy_cant.m_di, smp.dummy_cant.M_ii,
                           smp.dummy_cant.M_ii};
    gm_recovery rec;
    memset(&rec, 0, sizeof rec);
    if (!st)
        st = recover_modes(&in, &rec, &e);
    CHECK(st == 0 && rec.L == n, "cut-off: %d LV modes recovered (%s)",
          rec.L, e.msg);
    double one = 1.0, z = 0.01;
    if (!st)
        st = recover_damping_table(&rec, 1, &one, &z, &e);
    double *qddc = malloc(sizeof(double) * C * nt), *qdc = malloc(sizeof(double) * C * nt);
    double *qc = malloc(sizeof(double) * C * nt), *Fc = malloc(sizeof(double) * C * nt);
    double *Fc2 = malloc(sizeof(double) * C * nt);
    double *Qrec = calloc((size_t)n * nt, sizeof(double));
    double *Qold = calloc((size_t)n * nt, sizeof(double));
    double q0[600], qd0[600];
    for (int k = 0; k < nt; k++)
        for (int c = 0; c < C; c++) {
            size_t col = (size_t)k * (C + 1) + 1 + c;
            qddc[c + (size_t)C * k] = smp.event_qddot.data[col];
            qdc[c + (size_t)C * k] = smp.event_qdot.data[col];
            qc[c + (size_t)C * k] = smp.event_q.data[col];
        }
    for (int c = 0; c < C && c < 600; c++)
        q0[c] = qc[c], qd0[c] = qdc[c];
    /* the initial state is recognised: static with q, qd; unknown from
       qdd alone (rest under a sudden load or a loaded state?) */
    gm_start_check sc1, sc2;
    if (!st)
        st = recover_start_check(C, nt, omega_c, qddc, qdc, qc, &sc1, &e);
    if (!st)
        st = recover_start_check(C, nt, omega_c, qddc, NULL, NULL, &sc2, &e);
    CHECK(st == 0 && sc1.kind == GM_START_STATIC && sc2.kind == GM_START_UNKNOWN,
          "cut-off: start check: %s with q, qd (rigid qdd(0) %.4g of mode %d; "
          "elastic qdd(0) %.3g, qd(0) %.3g vs scales %.3g, %.3g); %s from "
          "qdd alone", recover_start_name(sc1.kind), sc1.aR0,
          sc1.aR0_mode + 1, sc1.aE0, sc1.vE0, sc1.scale_a, sc1.scale_v,
          recover_start_name(sc2.kind));
    if (!st)
        st = recover_composite_forcing(C, nt, dt, omega_c, smp.comp_zeta, qddc,
                                       qdc, qc, Fc, NULL, &e);
    if (!st)
        st = recover_composite_forcing_from(C, nt, dt, omega_c, smp.comp_zeta,
                                            qddc, NULL, NULL, q0, qd0, Fc2,
                                            NULL, &e);
    int ng = 0, ng2 = 0;
    double w_static = 1, w_int = 1, w_rest = 0;
    if (!st)
        st = recover_accel_forcing_start(&rec, nt, dt, Fc, GM_START_STATIC,
                                         Qrec, &e);
    if (!st)
        w_static = group_peak_err(n, lam, nt, Qref, Qrec, wrig, 1e-9, &ng);
    if (!st)
        st = recover_accel_forcing_start(&rec, nt, dt, Fc2, GM_START_STATIC,
                                         Qrec, &e);
    if (!st)
        w_int = group_peak_err(n, lam, nt, Qref, Qrec, wrig, 1e-3, &ng2);
    if (!st) /* what gmss did before: every recovered mode from rest */
        st = recover_accel_forcing(&rec, nt, dt, Fc, Qold, &e);
    if (!st)
        w_rest = group_peak_err(n, lam, nt, Qref, Qold, wrig, 1e-3, &ng2);
    CHECK(st == 0, "cut-off: forcing routes ran (%s)", e.msg);
    printf("# cut-off: recovered Qdd_l peaks vs the direct LV + M0 "
           "static-start transient: static start %.3e (delivered q, qd; %d "
           "elastic groups); over the %d groups carrying >= 0.1 %% of the "
           "largest peak: %.3e (qdd integrated from q(0), qd(0)), from rest "
           "(before issue 15) %.3g\n", w_static, ng, ng2, w_int, w_rest);
    CHECK(w_static <= 1e-6, "cut-off: forcing route from the static start, "
          "delivered q, qd: Qdd_l peaks within 1e-6 of the direct LV + M0 "
          "(%.2e)", w_static);
    /* the piecewise-linear integration of qdd costs ~0.3 % (recovery.md) */
    CHECK(w_int <= 1e-2, "cut-off: forcing route, qdd integrated from the "
          "delivered initial state: within 1 %% (%.2e)", w_int);
    CHECK(w_rest > 0.5, "cut-off: the rest start is far off (%.3g): the "
          "test tells them apart", w_rest);

    /* (b) the exact coupled transient through the recovered modes, from
       the coupled system's static equilibrium, against the sample's
       physical LV + new SC transient */
    double *Fl = calloc((size_t)n * nt, sizeof(double));
    double *Om = malloc(sizeof(double) * n), *xis = malloc(sizeof(double) * S);
    double *ws = malloc(sizeof(double) * S), *pq = calloc((size_t)S, sizeof(double));
    double *pq_rest = calloc((size_t)S, sizeof(double));
    double pRi[6] = {0}, pRi_rest[6] = {0};
    for (int l = 0; l < n; l++) /* rigid-body modes exactly 0 */
        Om[l] = rec.Omega[l] < wrig ? 0.0 : rec.Omega[l];
    for (int q = 0; q < S; q++) {
        ws[q] = sqrt(smp.sc_cant.lambda[q]);
        xis[q] = 0.01;
    }
    if (!st)
        recover_forcing(&rec, nt, Fc, Fl);
    gm_tr_coupled cp = {.S = (size_t)S, .L = (size_t)n, .ni = 6,
                        .omega_s = ws, .xi_s = xis, .m_si = smp.sc_cant.m_di,
                        .ldmsi = (size_t)S, .M_ii = smp.sc_cant.M_ii,
                        .Omega_l = Om, .xi_l = rec.xi, .Psi = rec.Psi,
                        .ldpsi = 6, .M0 = smp.dummy_cant.M_ii,
                        .start = GM_TR_START_STATIC};
    if (!st)
        st = gm_tr_coupled_run(&cp, dt, (size_t)nt, Fl, (size_t)n, NULL, pq,
                               NULL, NULL, pRi, NULL, &e);
    /* under valgrind (check.h) the rest start is not run: the same solver
     * from another initial state, ~45 % of this test's valgrind time
     * (session 12); the plain and ASan runs check it */
    const int vg_rest = check_under_valgrind();
    cp.start = GM_TR_START_REST;
    if (!st && !vg_rest)
        st = gm_tr_coupled_run(&cp, dt, (size_t)nt, Fl, (size_t)n, NULL,
                               pq_rest, NULL, NULL, pRi_rest, NULL, &e);
    CHECK(st == 0, "cut-off: coupled transients ran (%s)", e.msg);
    const char *cn[6] = {"T1", "T2", "T3", "R1", "R2", "R3"};
    for (int i = 0; !st && i < 6; i++) {
        double want = smp.ref_iface_accel.data[i * 3 + 1];
        printf("# cut-off: interface %s peak: physical %.5g, static start "
               "%.5g (%.4f x), from rest %.5g (%.3g x)\n", cn[i], want,
               pRi[i], pRi[i] / want, pRi_rest[i], pRi_rest[i] / want);
        if (i == 0 || i == 2) /* the loaded directions (thrust, side load) */
            CHECK_REL(pRi[i], want, 0.03, "cut-off: coupled transient from "
                      "the static equilibrium: interface %s peak vs the "
                      "physical model", cn[i]);
    }
    if (!st && !vg_rest)
        CHECK(pRi_rest[0] / smp.ref_iface_accel.data[1] > 1.3,
              "cut-off: from rest the interface T1 peak is %.3g x the "
              "physical one", pRi_rest[0] / smp.ref_iface_accel.data[1]);
    if (!st) {
        /* q_s of the modes carrying >= 1 % of the largest peak */
        double qmax = 0, wq = 0, wq_rest = 0;
        int nq = 0;
        for (int q = 0; q < S; q++)
            qmax = fmax(qmax, smp.ref_qs_peaks.data[q * 4 + 2]);
        for (int q = 0; q < S; q++) {
            double want = smp.ref_qs_peaks.data[q * 4 + 2];
            if (want < 1e-2 * qmax)
                continue;
            nq++;
            wq = fmax(wq, fabs(pq[q] - want) / want);
            wq_rest = fmax(wq_rest, fabs(pq_rest[q] - want) / want);
        }
        printf("# cut-off: q_s peaks of %d modes (>= 1 %% of the largest): "
               "worst relative error static start %.3g, from rest %.3g\n",
               nq, wq, wq_rest);
        CHECK(wq < 0.05, "cut-off: coupled q_s peaks from the static start "
              "within 5 %% of the physical model over %d modes (%.3g)", nq,
              wq);
    }
    recover_free(&rec);
    free(K), free(M), free(lam), free(phi), free(Qref), free(f), free(qdd);
    free(phi_ic), free(omega_c), free(omega_d), free(qddc), free(qdc);
    free(qc), free(Fc), free(Fc2), free(Qrec), free(Qold), free(Fl), free(Om);
    free(xis), free(ws), free(pq), free(pq_rest);
    sample_free(&smp);
}

int main(void)
{
    test_sdof();
    test_table();
    test_exact();
    test_accel();
    test_errors();
    test_sample_accel(2e-4);
    if (!check_under_valgrind()) /* check.h: the same paths at 2e-4 */
        test_sample_accel(1e-4);
    test_robust_repeated();
    test_robust_unsorted();
    test_robust_wd_equal();
    test_robust_singular();
    test_truncation_campaign();
    test_sample_cutoff();
    return check_done();
}
