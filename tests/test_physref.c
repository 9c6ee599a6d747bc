/* test_physref.c — issue 16, session 12: why the default job's bounds fell
 * below the sample generator's PHYSICAL model (doc/verification.md "Two
 * damping conventions"), and that they no longer do.
 *
 * Part 1 (core, in memory): the generator's own assembled LV + spacecraft
 * model (sample_build: all 156 modes of the physical model, classical
 * modal damping zeta on every coupled mode, ref_coupled_qs_peaks /
 * ref_coupled_iface_accel) against the coupled modal equations of
 * core/transient (the equations gmss verify and the floors integrate) on
 * the EXACT LV + M0 modes — computed here by a direct eigen-solution of
 * the generator's LV with the dummy's rigid mass at the interface, so no
 * recovery error at all — and the new spacecraft's cantilevered modes:
 *   - with each component mode damped at zeta (gmss verify's convention)
 *     the q_s and interface-acceleration peaks differ from the physical
 *     model's by up to a few per cent, either way: the shortfall of the
 *     floors measured in session 11 (0.969 - 0.994) is this, not an error
 *     of the recovered LV;
 *   - with the system-mode damping MF-4 (massive.h) they agree to
 *     PHYSREF_TOL: the difference is the damping convention alone;
 *   - the floors' envelope over both conventions (gm_massive_floor_exact_ex,
 *     the default since this session) is >= the physical peaks.
 * Part 2 (the CLI, gmss verify of the default job on tuned and offset, the
 * problems of the session-11 shortfall): every q_s bound of a mode with
 * >= 0.5 % of the mass and every absolute-acceleration bound of the
 * interface grid is >= its physical peak (before: tuned q_s 0.973, offset
 * q_s 0.994 and the interface acceleration 0.993). */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "bound.h"
#include "check.h"
#include "lapack.h"
#include "massive.h"
#include "sample.h"
#include "stick.h"
#include "transient.h"

/* Both sides are exact for piecewise-linear forcing (first-order hold):
 * what is left is the rounding of two different eigen-solutions (the
 * physical model's 156 DOF, the LV + M0's 96 then the coupled modal
 * system's) and of the integrations; measured below 1e-8. */
#define PHYSREF_TOL 1e-6
/* The coupled LV + M0 / cantilevered-spacecraft system of core/transient.h
 * for the sample s (spacecraft modes ws, xs; LV + M0 modes Om, xl, Psi;
 * M0), starting as the variant's event does. */
static void coupled_setup(gm_tr_coupled *cp, const gm_sample *s, size_t S,
                          size_t L, const double *ws, const double *xs,
                          const double *Om, const double *xl,
                          const double *Psi, const double *M0, int variant)
{
    memset(cp, 0, sizeof *cp);
    cp->S = S;
    cp->L = L;
    cp->ni = 6;
    cp->omega_s = ws;
    cp->xi_s = xs;
    cp->m_si = s->sc_cant.m_di;
    cp->ldmsi = S;
    cp->M_ii = s->sc_cant.M_ii;
    cp->Omega_l = Om;
    cp->xi_l = xl;
    cp->Psi = Psi;
    cp->ldpsi = 6;
    cp->M0 = M0;
    cp->start = variant == GM_SAMPLE_CUTOFF ? GM_TR_START_STATIC
                                            : GM_TR_START_REST;
}

/* Peaks below this fraction of the largest of their kind are not compared
 * (a relative error of a near-zero peak says nothing). */
#define PHYSREF_NEGLIGIBLE 1e-6
#define MASSIVE_SHARE 0.005

typedef struct phys_cmp {
    double comp_min, comp_max;   /* component damping / physical, q_s */
    double sys_dev;              /* max |system / physical - 1|, q_s */
    double both_min;             /* envelope of both / physical, q_s */
    double acc_comp_min, acc_comp_max, acc_sys_dev, acc_both_min;
    int nq;
} phys_cmp;

static int core_problem(int variant, phys_cmp *pc)
{
    gm_sample_opts o;
    sample_opts_default(&o);
    o.variant = variant;
    gm_sample s;
    gm_err e;
    gm_err_clear(&e);
    const char *vn = sample_variant_name(variant);
    int st = sample_build(&o, &s, &e);
    CHECK(st == 0, "%s: sample_build: %s", vn, e.msg);
    if (st)
        return -1;
    /* the exact LV + M0 modes: the generator's LV with the dummy's rigid
       mass at the interface (Appendix C's M0), by dsygvd */
    int n = s.lv.ndof, d0 = s.lv_engine_node * 6, di = s.lv_iface_node * 6;
    size_t nn = (size_t)n * n;
    double *K = malloc(nn * sizeof *K), *M = malloc(nn * sizeof *M),
           *lam = malloc((size_t)n * sizeof *lam);
    memcpy(K, s.lv.K, nn * sizeof *K);
    memcpy(M, s.lv.M, nn * sizeof *M);
    const double *M0 = s.dummy_cant.M_ii;
    for (int j = 0; j < 6; j++)
        for (int i = 0; i < 6; i++)
            M[(size_t)(di + i) + (size_t)n * (di + j)] += M0[i + 6 * j];
    gm_lapack_int N = n, one = 1, info = 0, lw = -1, liw = -1, iwq = 0;
    double wq = 0;
    dsygvd_(&one, "V", "U", &N, K, &N, M, &N, lam, &wq, &lw, &iwq, &liw,
            &info, 1, 1);
    lw = (gm_lapack_int)wq + 1;
    liw = iwq + 1;
    double *work = malloc((size_t)lw * sizeof *work);
    gm_lapack_int *iwork = malloc((size_t)liw * sizeof *iwork);
    dsygvd_(&one, "V", "U", &N, K, &N, M, &N, lam, work, &lw, iwork, &liw,
            &info, 1, 1);
    CHECK(info == 0, "%s: LV + M0 eigen-solution (info %d)", vn, (int)info);
    const double *Phi = K; /* the eigenvectors, unit modal mass */
    size_t L = (size_t)n, S = (size_t)s.sc_cant.nmode;
    long nt = s.event_force.nrow;
    double *Om = malloc(L * sizeof *Om), *xl = malloc(L * sizeof *xl),
           *Psi = malloc(6 * L * sizeof *Psi),
           *F = malloc(L * (size_t)nt * sizeof *F),
           *ws = malloc(S * sizeof *ws), *xs = malloc(S * sizeof *xs);
    double wr = 2 * 3.14159265358979323846 * GM_SAMPLE_RIGID_HZ;
    for (size_t l = 0; l < L; l++) {
        /* rigid-body modes exactly 0: the coupled K rows are then exactly
           zero, as gmss's recovered rigid modes */
        Om[l] = lam[l] < wr * wr ? 0.0 : sqrt(lam[l]);
        xl[l] = o.zeta;
        for (int i = 0; i < 6; i++)
            Psi[(size_t)i + 6 * l] = Phi[(size_t)(di + i) + L * l];
    }
    for (long k = 0; k < nt; k++) {
        const double *ev = s.event_force.data + (size_t)k * 4;
        for (size_t l = 0; l < L; l++) {
            double f = 0;
            for (int c = 0; c < 3; c++)
                f += Phi[(size_t)(d0 + c) + L * l] * ev[1 + c];
            F[l + L * (size_t)k] = f;
        }
    }
    for (size_t q = 0; q < S; q++) {
        ws[q] = sqrt(s.sc_cant.lambda[q]);
        xs[q] = o.zeta;
    }
    gm_tr_coupled cp;
    coupled_setup(&cp, &s, S, L, ws, xs, Om, xl, Psi, M0, variant);
    /* the interface acceleration Psi Q'' as the map's rows */
    size_t Nc = L + S;
    double *Ca = calloc(6 * Nc, sizeof *Ca);
    for (size_t l = 0; l < L; l++)
        for (int i = 0; i < 6; i++)
            Ca[(size_t)i + 6 * l] = Psi[(size_t)i + 6 * l];
    gm_massive_map map = {6, NULL, Ca, 6};
    double *Qc = malloc(S * sizeof *Qc), *Qs = malloc(S * sizeof *Qs),
           *Qb = malloc(S * sizeof *Qb), Yc[6], Ys[6], Yb[6];
    gm_massive_info inf;
    st = gm_massive_floor_exact_conv(&cp, o.dt, nt, F, 0, 2, &map,
                                     GM_MASSIVE_DAMP_COMPONENT, Qc, Yc, NULL,
                                     &e);
    CHECK(st == 0, "%s: component-damped coupled run: %s", vn, e.msg);
    if (!st) {
        st = gm_massive_floor_exact_conv(&cp, o.dt, nt, F, 0, 2, &map,
                                         GM_MASSIVE_DAMP_SYSTEM, Qs, Ys,
                                         NULL, &e);
        CHECK(st == 0, "%s: system-damped coupled run: %s", vn, e.msg);
    }
    if (!st) {
        st = gm_massive_floor_exact_conv(&cp, o.dt, nt, F, 0, 2, &map,
                                         GM_MASSIVE_DAMP_BOTH, Qb, Yb, &inf,
                                         &e);
        CHECK(st == 0, "%s: both conventions: %s", vn, e.msg);
    }
    memset(pc, 0, sizeof *pc);
    pc->comp_min = pc->both_min = pc->acc_comp_min = pc->acc_both_min =
        INFINITY;
    pc->comp_max = pc->acc_comp_max = 0;
    if (!st) {
        const gm_table *rq = &s.ref_qs_peaks, *ra = &s.ref_iface_accel;
        double qmax = 0, amax = 0;
        for (int r = 0; r < rq->nrow; r++)
            qmax = fmax(qmax, rq->data[(size_t)r * rq->ncol + 2]);
        for (int r = 0; r < ra->nrow; r++)
            amax = fmax(amax, ra->data[(size_t)r * ra->ncol + 1]);
        int worst_sys = -1;
        for (int r = 0; r < rq->nrow && (size_t)r < S; r++) {
            int m = (int)rq->data[(size_t)r * rq->ncol] - 1;
            double ref = rq->data[(size_t)r * rq->ncol + 2];
            if (m < 0 || (size_t)m >= S || !(ref > PHYSREF_NEGLIGIBLE * qmax))
                continue;
            /* the massive modes only for the convention ratios (the
               issue's item class); every compared mode for the MF-4
               agreement */
            double share = 0;
            for (int i = 0; i < 6; i++) {
                double mi = s.sc_cant.m_di[(size_t)m + S * i],
                       Mi = s.sc_cant.M_ii[i + 6 * i];
                if (Mi > 0)
                    share = fmax(share, mi * mi / Mi);
            }
            double dev = fabs(Qs[m] / ref - 1);
            if (dev > pc->sys_dev) {
                pc->sys_dev = dev;
                worst_sys = m + 1;
            }
            pc->both_min = fmin(pc->both_min, Qb[m] / ref);
            if (share >= MASSIVE_SHARE) {
                pc->nq++;
                pc->comp_min = fmin(pc->comp_min, Qc[m] / ref);
                pc->comp_max = fmax(pc->comp_max, Qc[m] / ref);
            }
        }
        for (int r = 0; r < ra->nrow && r < 6; r++) {
            int c = (int)ra->data[(size_t)r * ra->ncol] - 1;
            double ref = ra->data[(size_t)r * ra->ncol + 1];
            if (c < 0 || c > 5 || !(ref > PHYSREF_NEGLIGIBLE * amax))
                continue;
            pc->acc_comp_min = fmin(pc->acc_comp_min, Yc[c] / ref);
            pc->acc_comp_max = fmax(pc->acc_comp_max, Yc[c] / ref);
            pc->acc_sys_dev = fmax(pc->acc_sys_dev, fabs(Ys[c] / ref - 1));
            pc->acc_both_min = fmin(pc->acc_both_min, Yb[c] / ref);
        }
        CHECK(pc->sys_dev <= PHYSREF_TOL && pc->acc_sys_dev <= PHYSREF_TOL,
              "%s: with system-mode damping (MF-4) the coupled modal "
              "equations on the exact LV + M0 modes reproduce the physical "
              "model: q_s peaks within %.2g (mode %d), interface "
              "accelerations within %.2g", vn, pc->sys_dev, worst_sys,
              pc->acc_sys_dev);
        CHECK(pc->both_min >= 1 - PHYSREF_TOL &&
                  pc->acc_both_min >= 1 - PHYSREF_TOL,
              "%s: the envelope over both conventions >= the physical "
              "peaks: q_s %.6f, interface accelerations %.6f (raised over "
              "the component runs by up to %.4f on q_s, %.4f on the "
              "accelerations)", vn, pc->both_min, pc->acc_both_min,
              inf.q_raise, inf.y_raise);
        printf("# %s: component damping / physical: q_s of %d massive modes "
               "%.4f .. %.4f, interface accelerations %.4f .. %.4f\n", vn,
               pc->nq, pc->comp_min, pc->comp_max, pc->acc_comp_min,
               pc->acc_comp_max);
    }
    free(Qc);
    free(Qs);
    free(Qb);
    free(Ca);
    free(Om);
    free(xl);
    free(Psi);
    free(F);
    free(ws);
    free(xs);
    free(work);
    free(iwork);
    free(K);
    free(M);
    free(lam);
    sample_free(&s);
    return st;
}

/* ---- part 2: the default job through the CLI ---------------------------- */

static const char *exe;
static char out_[1 << 21], err_[1 << 16];

static int run(const char *args)
{
    return check_run_cmd(exe, args, "physref", out_, sizeof out_, err_,
                         sizeof err_);
}

/* The sample's job with the rule keys removed (the job defaults), the OP2
 * spacecraft (geometry: absolute accelerations), outputs HDF5 only. */
static int write_job(const char *dir)
{
    char in[512], op[512];
    snprintf(in, sizeof in, "%s/sample.ini", dir);
    snprintf(op, sizeof op, "%s/pr.ini", dir);
    static const char *const drop[] = {"form", "combine_lv", "combine_sc",
                                       "tuning", "base_floor",
                                       "massive_floor", "response_floor",
                                       "basename", "op2", "punch", "html",
                                       "spacecraft_modes"};
    return check_rewrite_job(in, op, drop, sizeof drop / sizeof drop[0],
                             "spacecraft_modes",
                             "spacecraft_modes = newsc_modes.op2\n",
                             "basename = pr\nop2 = no\npunch = no\n"
                             "html = no\n");
}

static int split(char *line, char **fld, int cap)
{
    int nf = 0, inq = 0;
    fld[nf++] = line;
    for (char *p = line; *p && nf < cap; p++) {
        if (*p == '"')
            inq = !inq;
        else if (*p == ',' && !inq) {
            *p = '\0';
            fld[nf++] = p + 1;
        }
    }
    return nf;
}

static void cli_problem(const char *variant)
{
    char dir[] = "/tmp/gmss_physref_XXXXXX", args[1024], p[700], line[2048];
    CHECK(mkdtemp(dir) != NULL, "%s: scratch dir", variant);
    snprintf(args, sizeof args, "demo '%s' --variant %s --quiet", dir,
             variant);
    int rc = run(args);
    CHECK(rc == 0 && write_job(dir) == 0, "%s: demo and the default job "
          "(%d: %.300s)", variant, rc, err_);
    snprintf(args, sizeof args, "verify '%s/pr.ini' --json --quiet", dir);
    rc = run(args);
    CHECK(rc == 0, "%s: gmss verify (%d: %.300s)", variant, rc, err_);
    /* item 3: with the floors on, the summary separates the items whose
       bound is the rule's own (the independent part of the comparison) */
    CHECK(strstr(out_, "\"set_by_response_floor\"") &&
              strstr(out_, "\"independent\":{\"items\"") &&
              strstr(out_, "\"independent\":{\"modes\""),
          "%s: the verify summary counts the independent items beside the "
          "floored ones", variant);
    /* the physical references */
    double qref[256] = {0}, aref[6] = {0};
    snprintf(p, sizeof p, "%s/ref_coupled_qs_peaks.csv", dir);
    FILE *f = fopen(p, "r");
    while (f && fgets(line, sizeof line, f)) {
        int m;
        double hz, pk;
        if (sscanf(line, "%d,%lf,%lf", &m, &hz, &pk) == 3 && m >= 1 &&
            m < 256)
            qref[m] = pk;
    }
    if (f)
        fclose(f);
    snprintf(p, sizeof p, "%s/ref_coupled_iface_accel.csv", dir);
    f = fopen(p, "r");
    while (f && fgets(line, sizeof line, f)) {
        int c;
        double a;
        if (sscanf(line, "%d,%lf", &c, &a) == 2 && c >= 1 && c <= 6)
            aref[c - 1] = a;
    }
    if (f)
        fclose(f);
    static const char *const dof[6] = {"T1", "T2", "T3", "R1", "R2", "R3"};
    snprintf(p, sizeof p, "%s/pr_thrust_verify.csv", dir);
    f = fopen(p, "r");
    CHECK(f != NULL, "%s: %s", variant, p);
    int nq = 0, na = 0, bq = 0, ba = 0, wq = 0;
    double qmin = INFINITY, amin = INFINITY;
    char wa[8] = "";
    while (f && fgets(line, sizeof line, f)) {
        char *fld[20];
        int nf = split(line, fld, 20);
        if (nf < 17)
            continue;
        double b = strtod(fld[12], NULL);
        int id = atoi(fld[9]);
        if (!strcmp(fld[7], "q_s") && strtod(fld[16], NULL) >= MASSIVE_SHARE &&
            id >= 1 && id < 256 && qref[id] > 0) {
            double r = b / qref[id];
            nq++;
            bq += r < 1;
            if (r < qmin) {
                qmin = r;
                wq = id;
            }
        } else if (!strcmp(fld[7], "accelerations") && id == 116)
            for (int c = 0; c < 6; c++)
                if (!strcmp(fld[11], dof[c]) && aref[c] > 0) {
                    double r = b / aref[c];
                    na++;
                    ba += r < 1;
                    if (r < amin) {
                        amin = r;
                        snprintf(wa, sizeof wa, "%s", dof[c]);
                    }
                }
    }
    if (f)
        fclose(f);
    CHECK(nq >= 30 && bq == 0,
          "%s: q_s bounds of the %d massive modes over the physical model's "
          "peaks: %d below 1, smallest %.7f (mode %d)", variant, nq, bq,
          qmin, wq);
    CHECK(na == 6 && ba == 0,
          "%s: the interface grid's %d absolute-acceleration bounds over "
          "the physical model's: %d below 1, smallest %.7f (%s)", variant,
          na, ba, amin, wa);
    snprintf(args, sizeof args, "rm -rf '%s'", dir);
    if (system(args) != 0)
        fprintf(stderr, "could not remove %s\n", dir);
}

/* ---- part 3 (issue 16, session 13): a damping that is neither
 * convention --------------------------------------------------------------
 * The floors take the envelope of the component-mode and the system-mode
 * (MF-4) transients.  A CLA may damp the coupled system otherwise; two
 * such "third" conventions, each integrated here on the exact LV + M0
 * modes of part 1 (dsygvd of the generator's LV + the dummy's M0) and the
 * spacecraft's cantilevered modes, classical damping C = M Y diag(2 zeta_k
 * w_k) Y^T M over the undamped coupled modes:
 *   TABLE: ratios from a table by frequency, zeta(f) = 1 % to 10 Hz,
 *     rising linearly to 3 % at 100 Hz, 3 % above (a CLA's TABDMP1 on
 *     system modes): zeta_k = zeta(w_k / 2 pi); the component ratios the
 *     floors get are the same table at each component mode's frequency
 *     (what recovered_damping = table / spacecraft_damping give a job);
 *   KE: LV 1 %, spacecraft 3 % (differing components), each coupled mode
 *     the KINETIC-energy average zeta_k = sum_j xi_j M_jj y_jk^2 / sum_j
 *     M_jj y_jk^2 instead of MF-4's strain-energy one;
 *   the control: KE weights with one ratio (1 %) everywhere, where every
 *     convention is that ratio on every coupled mode.
 * Measured: the floors fall below both third conventions (offset: q_s
 * 0.9810, interface accelerations 0.9757 under KE; 0.9927 under the
 * table), not below the control: so run_bound.c damping_report warns when
 * the ratios differ, and says nothing for one ratio.  Checked: the
 * control >= 1 - PHYSREF_TOL; some third convention below 1 (the warning
 * is needed) and none below DAMP3_FLOOR_MIN (its figures hold).
 * Compared: the floor's envelope (gm_massive_floor_exact_conv, both
 * conventions; at alpha = 1 alone and over the run's alpha = 1, 0.9, 1.1)
 * over the third convention's peaks, for q_s of the massive modes and the
 * interface accelerations. */
#define DAMP3_ZLO 0.01   /* the table: 1 % up to DAMP3_FLO */
#define DAMP3_ZHI 0.03   /* 3 % from DAMP3_FHI */
#define DAMP3_FLO 10.0
#define DAMP3_FHI 100.0
#define DAMP3_XI_SC 0.03 /* KE: the spacecraft's ratio (LV o.zeta = 1 %) */
/* The warning quotes a shortfall of 2.4 % (0.976 at the smallest): a
 * floor more than 3 % below a third convention would make it wrong. */
#define DAMP3_FLOOR_MIN 0.97

static double damp3_table(double hz)
{
    if (hz <= DAMP3_FLO)
        return DAMP3_ZLO;
    if (hz >= DAMP3_FHI)
        return DAMP3_ZHI;
    return DAMP3_ZLO + (DAMP3_ZHI - DAMP3_ZLO) * (hz - DAMP3_FLO) /
                           (DAMP3_FHI - DAMP3_FLO);
}

/* The coupled transient of cp with classical damping: zeta_k =
 * damp3_table(w_k / 2 pi) (ke = 0) or the kinetic-energy average of the
 * component ratios (ke = 1).  pq [S] peaks of |q_s|, py [p] of the map's
 * acceleration rows Ca (p x N). */
static int damp3_run(const gm_tr_coupled *cp, double dt, size_t nt,
                     const double *F, int ke, size_t p, const double *Ca,
                     double *pq, double *py, gm_err *e)
{
    size_t L = cp->L, S = cp->S, N = L + S;
    double *M = calloc(N * N, sizeof *M), *K = calloc(N * N, sizeof *K),
           *C = calloc(N * N, sizeof *C), *B = calloc(N * L, sizeof *B),
           *Y = calloc(N * N, sizeof *Y), *Mw = calloc(N * N, sizeof *Mw),
           *G = calloc(N * N, sizeof *G), *lam = calloc(N, sizeof *lam),
           *px = calloc(N, sizeof *px), *x0 = calloc(N, sizeof *x0);
    int st = gm_tr_coupled_build(cp, M, NULL, K, N, B, N, e);
    memcpy(Y, K, N * N * sizeof *Y);
    memcpy(Mw, M, N * N * sizeof *Mw);
    gm_lapack_int n = (gm_lapack_int)N, one = 1, info = 0, lw = -1,
                  liw = -1, iwq = 0;
    double wq = 0;
    if (!st)
        dsygvd_(&one, "V", "U", &n, Y, &n, Mw, &n, lam, &wq, &lw, &iwq,
                &liw, &info, 1, 1);
    lw = (gm_lapack_int)wq + 1;
    liw = iwq + 1;
    double *work = malloc((size_t)lw * sizeof *work);
    gm_lapack_int *iwork = malloc((size_t)liw * sizeof *iwork);
    if (!st && info == 0)
        dsygvd_(&one, "V", "U", &n, Y, &n, Mw, &n, lam, work, &lw, iwork,
                &liw, &info, 1, 1);
    if (!st && info != 0)
        st = gm_err_set(e, GMSS_E_NUMERIC, "dsygvd info %d", (int)info);
    if (!st) {
        double a1 = 1, b0 = 0;
        dgemm_("N", "N", &n, &n, &n, &a1, M, &n, Y, &n, &b0, G, &n, 1, 1);
        for (size_t k = 0; k < N; k++) {
            const double *y = Y + N * k;
            double w = sqrt(fmax(lam[k], 0)), zeta;
            if (ke) {
                double en = 0, ex = 0;
                for (size_t j = 0; j < N; j++) {
                    double xj = j < L ? cp->xi_l[j] : cp->xi_s[j - L];
                    double ej = M[j + N * j] * y[j] * y[j];
                    en += ej;
                    ex += xj * ej;
                }
                zeta = en > 0 ? ex / en : 0;
            } else {
                zeta = damp3_table(w / (2 * 3.14159265358979323846));
            }
            double sc = sqrt(2 * zeta * w);
            for (size_t j = 0; j < N; j++)
                G[j + N * k] *= sc;
        }
        dgemm_("N", "T", &n, &n, &n, &a1, G, &n, G, &n, &b0, C, &n, 1, 1);
        /* rigid-body coordinates (K row exactly 0): no damping, as MF-4 */
        for (size_t j = 0; j < N; j++) {
            int rigid = 1;
            for (size_t i = 0; i < N && rigid; i++)
                rigid = K[i + N * j] == 0;
            if (rigid)
                for (size_t i = 0; i < N; i++)
                    C[i + N * j] = C[j + N * i] = 0;
        }
        for (size_t j = 0; j < N; j++)
            for (size_t i = j + 1; i < N; i++)
                C[i + N * j] = C[j + N * i] =
                    0.5 * (C[i + N * j] + C[j + N * i]);
        gm_tr_system sys = {.n = N, .m = L, .M = M, .C = C, .K = K,
                            .ldm = N, .B = B, .ldb = N};
        if (cp->start == GM_TR_START_STATIC)
            st = gm_tr_static_state(&sys, F, x0, NULL, e);
        gm_tr_outputs o;
        memset(&o, 0, sizeof o);
        o.peak_x = px;
        o.p = p;
        o.Ca = Ca;
        o.ldc = p;
        o.peak_y = py;
        if (!st)
            st = gm_tr_lti2_run(&sys, dt, nt, F, L,
                                cp->start == GM_TR_START_STATIC ? x0 : NULL,
                                NULL, &o, e);
        for (size_t s = 0; !st && s < S; s++)
            pq[s] = px[L + s];
    }
    free(M);
    free(K);
    free(C);
    free(B);
    free(Y);
    free(Mw);
    free(G);
    free(lam);
    free(px);
    free(x0);
    free(work);
    free(iwork);
    return st;
}

typedef struct damp3_res {
    double q1, q3, a1, a3; /* min floor / third: alpha 1 alone, 3 alphas */
    int worst_q1, worst_q3;
} damp3_res;

static int damp3_problem(int variant, int ke, damp3_res *r)
{
    gm_sample_opts o;
    sample_opts_default(&o);
    o.variant = variant;
    gm_sample s;
    gm_err e;
    gm_err_clear(&e);
    const char *vn = sample_variant_name(variant);
    int st = sample_build(&o, &s, &e);
    CHECK(st == 0, "damping %s, %s: sample_build: %s", ke ? "KE" : "table",
          vn, e.msg);
    if (st)
        return -1;
    int n = s.lv.ndof, d0 = s.lv_engine_node * 6, di = s.lv_iface_node * 6;
    size_t nn = (size_t)n * n;
    double *K = malloc(nn * sizeof *K), *M = malloc(nn * sizeof *M),
           *lam = malloc((size_t)n * sizeof *lam);
    memcpy(K, s.lv.K, nn * sizeof *K);
    memcpy(M, s.lv.M, nn * sizeof *M);
    const double *M0 = s.dummy_cant.M_ii;
    for (int j = 0; j < 6; j++)
        for (int i = 0; i < 6; i++)
            M[(size_t)(di + i) + (size_t)n * (di + j)] += M0[i + 6 * j];
    gm_lapack_int N = n, one = 1, info = 0, lw = -1, liw = -1, iwq = 0;
    double wq = 0;
    dsygvd_(&one, "V", "U", &N, K, &N, M, &N, lam, &wq, &lw, &iwq, &liw,
            &info, 1, 1);
    lw = (gm_lapack_int)wq + 1;
    liw = iwq + 1;
    double *work = malloc((size_t)lw * sizeof *work);
    gm_lapack_int *iwork = malloc((size_t)liw * sizeof *iwork);
    dsygvd_(&one, "V", "U", &N, K, &N, M, &N, lam, work, &lw, iwork, &liw,
            &info, 1, 1);
    const double *Phi = K;
    size_t L = (size_t)n, S = (size_t)s.sc_cant.nmode;
    long nt = s.event_force.nrow;
    double *Om = malloc(L * sizeof *Om), *xl = malloc(L * sizeof *xl),
           *Psi = malloc(6 * L * sizeof *Psi),
           *F = malloc(L * (size_t)nt * sizeof *F),
           *ws = malloc(S * sizeof *ws), *xs = malloc(S * sizeof *xs);
    double wr = 2 * 3.14159265358979323846 * GM_SAMPLE_RIGID_HZ;
    for (size_t l = 0; l < L; l++) {
        Om[l] = lam[l] < wr * wr ? 0.0 : sqrt(lam[l]);
        xl[l] = ke ? o.zeta
                   : damp3_table(Om[l] / (2 * 3.14159265358979323846));
        for (int i = 0; i < 6; i++)
            Psi[(size_t)i + 6 * l] = Phi[(size_t)(di + i) + L * l];
    }
    for (long k = 0; k < nt; k++) {
        const double *ev = s.event_force.data + (size_t)k * 4;
        for (size_t l = 0; l < L; l++) {
            double f = 0;
            for (int c = 0; c < 3; c++)
                f += Phi[(size_t)(d0 + c) + L * l] * ev[1 + c];
            F[l + L * (size_t)k] = f;
        }
    }
    for (size_t q = 0; q < S; q++) {
        ws[q] = sqrt(s.sc_cant.lambda[q]);
        xs[q] = ke == 2 ? o.zeta /* the uniform control */
                : ke     ? DAMP3_XI_SC
                         : damp3_table(ws[q] / (2 * 3.14159265358979323846));
    }
    gm_tr_coupled cp;
    coupled_setup(&cp, &s, S, L, ws, xs, Om, xl, Psi, M0, variant);
    size_t Nc = L + S;
    double *Ca = calloc(6 * Nc, sizeof *Ca);
    for (size_t l = 0; l < L; l++)
        for (int i = 0; i < 6; i++)
            Ca[(size_t)i + 6 * l] = Psi[(size_t)i + 6 * l];
    gm_massive_map map = {6, NULL, Ca, 6};
    double *Q1 = malloc(S * sizeof *Q1), *Q3 = malloc(S * sizeof *Q3),
           *Qt = malloc(S * sizeof *Qt), Y1[6], Y3[6], Yt[6];
    st = gm_massive_floor_exact_conv(&cp, o.dt, nt, F, 0, 2, &map,
                                     GM_MASSIVE_DAMP_BOTH, Q1, Y1, NULL, &e);
    if (!st)
        st = gm_massive_floor_exact_conv(&cp, o.dt, nt, F,
                                         GM_BOUND_MASSIVE_DETUNE, 2, &map,
                                         GM_MASSIVE_DAMP_BOTH, Q3, Y3, NULL,
                                         &e);
    if (!st)
        st = damp3_run(&cp, o.dt, (size_t)nt, F, ke, 6, Ca, Qt, Yt, &e);
    CHECK(st == 0, "damping %s, %s: the runs: %s", ke ? "KE" : "table", vn,
          e.msg);
    r->q1 = r->q3 = r->a1 = r->a3 = INFINITY;
    r->worst_q1 = r->worst_q3 = -1;
    double qmax = 0, amax = 0;
    for (size_t q = 0; !st && q < S; q++)
        qmax = fmax(qmax, Qt[q]);
    for (int i = 0; !st && i < 6; i++)
        amax = fmax(amax, Yt[i]);
    for (size_t q = 0; !st && q < S; q++) {
        double share = 0;
        for (int i = 0; i < 6; i++) {
            double mi = s.sc_cant.m_di[q + S * i],
                   Mi = s.sc_cant.M_ii[i + 6 * i];
            if (Mi > 0)
                share = fmax(share, mi * mi / Mi);
        }
        if (share < MASSIVE_SHARE || !(Qt[q] > PHYSREF_NEGLIGIBLE * qmax))
            continue;
        if (Q1[q] / Qt[q] < r->q1) {
            r->q1 = Q1[q] / Qt[q];
            r->worst_q1 = (int)q + 1;
        }
        if (Q3[q] / Qt[q] < r->q3) {
            r->q3 = Q3[q] / Qt[q];
            r->worst_q3 = (int)q + 1;
        }
    }
    for (int i = 0; !st && i < 6; i++) {
        if (!(Yt[i] > PHYSREF_NEGLIGIBLE * amax))
            continue;
        r->a1 = fmin(r->a1, Y1[i] / Yt[i]);
        r->a3 = fmin(r->a3, Y3[i] / Yt[i]);
    }
    if (!st)
        printf("# damping %s, %s: floor / third convention, massive q_s "
               "min %.4f (mode %d) at alpha 1, %.4f (mode %d) over alpha "
               "1, 0.9, 1.1; interface accelerations %.4f, %.4f\n",
               ke == 2 ? "KE, one ratio (1 %)"
               : ke    ? "KE (LV 1 %, SC 3 %)"
                       : "table (1 % -> 3 %)",
               vn, r->q1,
               r->worst_q1, r->q3, r->worst_q3, r->a1, r->a3);
    free(Q1);
    free(Q3);
    free(Qt);
    free(Ca);
    free(Om);
    free(xl);
    free(Psi);
    free(F);
    free(ws);
    free(xs);
    free(work);
    free(iwork);
    free(K);
    free(M);
    free(lam);
    sample_free(&s);
    return st;
}

/* Part 3 through the CLI: the sample (1 % on every mode) does not warn;
 * with lv_damping = 0.02 (LV 2 %, spacecraft 1 %) the bound stage warns
 * (stderr, the summary's warning_list) and the summary's "damping" says
 * why. */
#define DAMP3_WARN "the damping is not one ratio"
static void damping_cli(void)
{
    char dir[] = "/tmp/gmss_physref_XXXXXX", args[1024];
    CHECK(mkdtemp(dir) != NULL, "damping: scratch dir");
    snprintf(args, sizeof args, "demo '%s' --quiet", dir);
    int rc = run(args);
    CHECK(rc == 0 && write_job(dir) == 0, "damping: demo and job (%d)", rc);
    snprintf(args, sizeof args, "bound '%s/pr.ini' --json --quiet", dir);
    rc = run(args);
    CHECK(rc == 0 && !strstr(err_, DAMP3_WARN) &&
              strstr(out_, "\"uniform\":true"),
          "damping: one ratio (the sample, 1 %%): no warning, the summary "
          "says uniform (%d)", rc);
    snprintf(args, sizeof args, "sed -i 's/^lv_damping = .*/lv_damping = "
             "0.02/' '%s/pr.ini'", dir);
    CHECK(system(args) == 0, "damping: lv_damping = 0.02");
    snprintf(args, sizeof args, "bound '%s/pr.ini' --json --quiet --force",
             dir);
    rc = run(args);
    const char *wl = strstr(out_, "\"warning_list\"");
    CHECK(rc == 0 && strstr(err_, DAMP3_WARN) &&
              strstr(err_, "LV + M0 modes 0.02 .. 0.02, spacecraft modes "
                           "0.01 .. 0.01") &&
              wl && strstr(wl, DAMP3_WARN) &&
              strstr(out_, "\"uniform\":false"),
          "damping: LV 2 %%, spacecraft 1 %%: the warning with the ratios, "
          "on stderr and in the summary (%d: %.300s)", rc, err_);
    snprintf(args, sizeof args, "rm -rf '%s'", dir);
    if (system(args) != 0)
        fprintf(stderr, "could not remove %s\n", dir);
}

int main(void)
{
    static const int vars[] = {GM_SAMPLE_TUNED, GM_SAMPLE_OFFSET,
                               GM_SAMPLE_CUTOFF};
    /* not under valgrind (check.h): one problem took 119 CPU-s there
       (4 coupled transients of 156 coordinates x 5001 steps), about a
       tenth of the valgrind stage; the floors' code (both damping
       conventions, core/massive.c) runs under valgrind in test_bound and
       test_run, and this test runs in the plain and ASan stages */
    if (check_under_valgrind())
        check_skip_all("minutes under valgrind: the plain and ASan runs "
                       "check it; the floors' code is valgrinded by "
                       "test_bound and test_run");
    size_t nv = sizeof vars / sizeof vars[0];
    for (size_t k = 0; k < nv; k++) {
        phys_cmp pc;
        core_problem(vars[k], &pc);
    }
    { /* part 3: neither convention */
        double lo = INFINITY;
        for (size_t k = 0; k < nv; k++)
            for (int ke = 0; ke < 2; ke++) {
                damp3_res r3;
                if (damp3_problem(vars[k], ke, &r3) == 0)
                    lo = fmin(lo, fmin(fmin(r3.q3, r3.a3),
                                       fmin(r3.q1, r3.a1)));
            }
        CHECK(lo < 1 && lo >= DAMP3_FLOOR_MIN, "neither convention: the "
              "floors fall below a third damping convention with differing "
              "ratios (smallest floor / peak %.4f; the warning of "
              "run_bound.c is needed) by less than %.0f %% (its figures)",
              lo, 100 * (1 - DAMP3_FLOOR_MIN));
        damp3_res rc;
        int sc = damp3_problem(GM_SAMPLE_OFFSET, 2, &rc);
        CHECK(sc == 0 && rc.q1 >= 1 - PHYSREF_TOL &&
                  rc.a1 >= 1 - PHYSREF_TOL,
              "neither convention, one ratio: the floors >= the third "
              "convention's peaks (q_s %.7f, interface accelerations "
              "%.7f): no warning needed", rc.q1, rc.a1);
    }
    exe = getenv("GMSS_EXE");
    if (!exe || check_under_valgrind()) {
        /* the CLI part runs gmss as a child, which valgrind does not
           trace (the ASan stage runs it) */
        printf("# CLI part skipped (%s)\n",
               exe ? "under valgrind" : "GMSS_EXE not set");
        return check_done();
    }
    cli_problem("tuned");
    cli_problem("offset");
    damping_cli(); /* part 3 */
    return check_done();
}
