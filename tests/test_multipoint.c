/* test_multipoint.c — multi-point interfaces (issue 17 item 2): Appendix C
 * recovery, the coupled solver and the bound for an interface of several
 * grids (n_i > 6, any component subset per grid) against a 4-grid model
 * whose exact solution is computed in physical coordinates.
 *
 * Model (core/sample_mp.c, shared with the job fixture; 3-D frames of
 * Euler-Bernoulli beams, assembled in physical
 * DOFs, 6 per node, lumped mass as core/stick: m/2 on each translation and
 * m L^2/24 on each rotation of each end node):
 *   LV   a free-free rectangular tower, 4 columns at (+-1.0, +-0.7) m,
 *        5 levels z = 0, 2, .., 8 m, ring beams at every level and one
 *        diagonal per face and bay; one column heavier (no repeated
 *        frequencies).  20 nodes, 120 DOFs.  The 4 top corners are the
 *        interface grids G1..G4.
 *   SC   a spacecraft on the 4 grids: 4 interface nodes (the grids), 4
 *        deck nodes at z = 9.2 m reached by two legs from each grid, a
 *        deck ring, and a top node at (0.15, 0.10, 10.5) m with a point
 *        mass, on 4 struts.  9 nodes, 54 DOFs; the legs' half-element
 *        masses on the grids are the spacecraft's.  Two of them: the
 *        dummy (stiff, light) and the new spacecraft.
 * The spacecraft is attached by merging its interface DOFs with the LV's:
 * every component in the interface set; a component not in the set stays
 * the spacecraft's own DOF (a pin for rotations left out).
 *
 * References, all in physical coordinates (dense dsygvd):
 *   composite  LV + dummy, every mode: phi_ic, omega_c (the input);
 *   dummy      cantilevered at the interface DOFs (stick_cantilever:
 *              constraint modes phi_R = -K_oo^-1 K_oi, M_ii,d and m_di —
 *              for n_i > 6 phi_R is the Craig-Bampton boundary set, not a
 *              rigid-body motion);
 *   LV + M0    the LV with M0 (the new spacecraft's M_ii, n_i x n_i)
 *              added on its interface DOFs: the modes Appendix C recovers;
 *   coupled    LV + new spacecraft under an LV base force: the exact
 *              transient by modal superposition of the physical coupled
 *              modes (undamped, exact first-order hold per mode).
 */
#include "check.h"
#include "bound.h"
#include "recover.h"
#include "sample_mp.h"
#include "sample_mp_write.h"
#include "stick.h"
#include "transient.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <strings.h>
#include <sys/wait.h>
#include <unistd.h>

#include "csv.h"
#include "detect.h"
#include "csv_write.h"
#include "modeset.h"
#include "h5msc_write.h"
#include "fixture_op4.h"
#include "fixture_punch.h"
#include "scmodal.h"

#define RUN_JOB_MAXNI 36

#define PI 3.14159265358979323846

/* Relative frequency agreement of the recovered LV + M0 modes with the
 * direct eigen-solution (issue 17: <= 1e-8).  QZ on the pencil and dsygvd
 * both work to ~1e-13 on this model; 1e-8 is the issue's requirement. */
#define MP_FREQ_RTOL 1e-8
/* Interface shapes: eigenvector error ~ eps ||K|| / (lambda gap); the
 * closest elastic pair of this model is 0.1 % apart in frequency and the
 * stiffness spans ~1e7 in lambda, so up to ~1e-7 (measured 6e-9 .. 9e-8);
 * 1e-6 of the largest interface entry of the mode. */
#define MP_SHAPE_RTOL 1e-6
/* Without the boundary stiffnesses (the paper's pencil, K_bbd = K0 = 0)
 * the recovery is wrong for this redundant interface: measured 15 % in
 * frequency; the check wants more than 1 %. */
#define MP_NO_KBB_MIN_ERR 1e-2
/* Modal damping of the bound check (LV and spacecraft). */
#define MP_ZETA 0.02
/* Coupled transient, gmss's modal coupled solver (recovered LV modes +
 * cantilevered spacecraft) against the physical one: both exact for the
 * same piecewise-linear forcing, so only rounding separates them
 * (measured 3e-10 .. 5e-8 of the largest peak, depending on the thread
 * count); 1e-6 of the largest peak of the quantity. */
#define MP_TRAN_RTOL 1e-6
/* The free-LV route without the spacecraft's K_bb in the coupled
 * equations: measured 1.7 % off (2.67 of 158); the check wants 0.1 %. */
#define MP_NO_KBB_TRAN_MIN 1e-3

/* ---- the model: core/sample_mp (shared with the job fixture) ------------ */

typedef gm_mp_frame frame;
typedef gm_mp_iset iset;
#define LV_TOP(g) GM_MP_LV_TOP(g)
#define iset_fill gm_mp_iset_fill
#define couple gm_mp_couple
#define boundary_stiffness gm_mp_boundary_stiffness
#define base_force gm_mp_base_force
#define frame_free gm_mp_frame_free

static void build_lv(frame *f)
{
    gm_err e = {0};
    if (gm_mp_build_lv(f, &e))
        printf("# build_lv: %s\n", e.msg), exit(1);
}

static void build_sc(frame *f, double ks, double ms, double mt)
{
    gm_err e = {0};
    if (gm_mp_build_sc(f, ks, ms, mt, &e))
        printf("# build_sc: %s\n", e.msg), exit(1);
}

static int cantilever(const frame *sc, const iset *is, gm_cantilever *ct)
{
    gm_err e = {0};
    int rc = gm_mp_cantilever(sc, is, ct, &e);
    if (rc)
        printf("# cantilever: %s\n", e.msg);
    return rc;
}

/* The recovered rigid-body modes Psi_R (the first 6 columns of Psi, ni x 6)
 * against the geometric rigid-body transformation T (ni x 6) of the
 * interface DOFs about the origin, u = t + theta x r at each grid: the
 * largest |(I - T (T^T T)^-1 T^T) Psi_R| over the largest |Psi_R|. */
static double rigid_span_resid(const iset *is, const frame *lv,
                               const double *Psi)
{
    int ni = is->ni;
    double T[24 * 6] = {0}, A[36] = {0}, big = 0, worst = 0;
    for (int a = 0; a < ni; a++) {
        int node = is->lv_dof[a] / 6, q = is->lv_dof[a] % 6;
        const double *x = lv->xyz[node];
        double *t = T + a; /* T[a + ni * k] */
        if (q < 3) {
            t[ni * q] = 1;
            /* (theta x r)_q */
            int q1 = (q + 1) % 3, q2 = (q + 2) % 3;
            t[ni * (3 + q1)] = x[q2];
            t[ni * (3 + q2)] = -x[q1];
        } else {
            t[ni * q] = 1;
        }
    }
    for (int i = 0; i < 6; i++)
        for (int j = 0; j < 6; j++)
            for (int a = 0; a < ni; a++)
                A[i + 6 * j] += T[a + ni * i] * T[a + ni * j];
    /* Cholesky of T^T T (lower, in place) */
    for (int j = 0; j < 6; j++) {
        for (int k = 0; k < j; k++)
            A[j + 6 * j] -= A[j + 6 * k] * A[j + 6 * k];
        A[j + 6 * j] = sqrt(A[j + 6 * j]);
        for (int i = j + 1; i < 6; i++) {
            for (int k = 0; k < j; k++)
                A[i + 6 * j] -= A[i + 6 * k] * A[j + 6 * k];
            A[i + 6 * j] /= A[j + 6 * j];
        }
    }
    for (int l = 0; l < 6; l++) {
        const double *p = Psi + (size_t)ni * l;
        double b[6] = {0};
        for (int i = 0; i < 6; i++)
            for (int a = 0; a < ni; a++)
                b[i] += T[a + ni * i] * p[a];
        for (int i = 0; i < 6; i++) { /* L y = b */
            for (int k = 0; k < i; k++)
                b[i] -= A[i + 6 * k] * b[k];
            b[i] /= A[i + 6 * i];
        }
        for (int i = 5; i >= 0; i--) { /* L^T x = y */
            for (int k = i + 1; k < 6; k++)
                b[i] -= A[k + 6 * i] * b[k];
            b[i] /= A[i + 6 * i];
        }
        for (int a = 0; a < ni; a++) {
            double r = p[a];
            for (int i = 0; i < 6; i++)
                r -= T[a + ni * i] * b[i];
            worst = fmax(worst, fabs(r));
            big = fmax(big, fabs(p[a]));
        }
    }
    return big > 0 ? worst / big : INFINITY;
}

static int eigen(int n, const double *K, const double *M, double *lam,
                 double *phi)
{
    gm_err e = {0};
    int rc = stick_eigen(n, K, M, lam, phi, &e);
    if (rc)
        printf("# eigen: %s\n", e.msg);
    return rc;
}

/* ---- the check of one interface set --------------------------------------- */

static void check_set(iset *is)
{
    iset_fill(is);
    int ni = is->ni;
    frame lv, dum, sc;
    build_lv(&lv);
    build_sc(&dum, GM_MP_DUMMY_KS, GM_MP_DUMMY_MS, GM_MP_DUMMY_MT);
    build_sc(&sc, GM_MP_SC_KS, GM_MP_SC_MS, GM_MP_SC_MT);
    gm_cantilever cd = {0}, cs = {0};
    gm_recovery r = {0};
    double *Kc = NULL, *Mc = NULL, *lam_c = NULL, *phi_c = NULL,
           *omega_c = NULL, *phi_ic = NULL, *omega_d = NULL;
    int mapd[54], C = 0;
    gm_err e = {0};
    if (cantilever(&dum, is, &cd) || cantilever(&sc, is, &cs)) {
        CHECK(0, "%s: cantilevered dummy and spacecraft", is->name);
        goto done;
    }
    /* the composite: LV + dummy, every mode */
    C = couple(&lv, &dum, is, &Kc, &Mc, mapd);
    lam_c = malloc(sizeof(double) * C);
    phi_c = malloc(sizeof(double) * (size_t)C * C);
    omega_c = malloc(sizeof(double) * C);
    phi_ic = malloc(sizeof(double) * (size_t)ni * C);
    omega_d = malloc(sizeof(double) * cd.nmode);
    if (eigen(C, Kc, Mc, lam_c, phi_c)) {
        CHECK(0, "%s: composite eigen-solution", is->name);
        goto done;
    }
    int nrig_c = 0;
    for (int c = 0; c < C; c++) {
        double w = sqrt(fmax(lam_c[c], 0));
        omega_c[c] = w < GM_RECOVER_RIGID_OMEGA ? 0 : w;
        nrig_c += omega_c[c] == 0;
        for (int a = 0; a < ni; a++)
            phi_ic[a + (size_t)ni * c] = phi_c[is->lv_dof[a] + (size_t)C * c];
    }
    CHECK(nrig_c == 6, "%s: the composite has 6 rigid-body modes (%d)",
          is->name, nrig_c);
    for (int d = 0; d < cd.nmode; d++)
        omega_d[d] = sqrt(cd.lambda[d]);
    double Kbbd[24 * 24], Kbbs[24 * 24], kmax = 0, kdiag = 0;
    boundary_stiffness(&dum, is, &cd, Kbbd);
    boundary_stiffness(&sc, is, &cs, Kbbs);
    for (int a = 0; a < ni * ni; a++)
        kmax = fmax(kmax, fabs(Kbbs[a]));
    for (int a = 0; a < ni; a++)
        kdiag = fmax(kdiag, sc.K[is->sc_dof[a] * (size_t)(sc.n + 1)]);
    /* a redundant interface: the boundary stiffness is not small */
    CHECK(kmax > 1e-3 * kdiag, "%s: the spacecraft's boundary stiffness "
          "K_bb is %.3g of its largest interface stiffness (redundant "
          "interface)", is->name, kmax / kdiag);

    /* the paper's pencil (no boundary stiffness) on this redundant
     * interface, against the direct free LV */
    {
        gm_recover_input in = {.ni = ni, .C = C, .Sd = cd.nmode,
                               .phi_ic = phi_ic, .omega_c = omega_c,
                               .omega_d = omega_d, .m_di = cd.m_di,
                               .M_iid = cd.M_ii};
        double *lam = malloc(sizeof(double) * lv.n);
        double *phi = malloc(sizeof(double) * (size_t)lv.n * lv.n);
        int rc = recover_modes(&in, &r, &e), ok = 0;
        double fe = 0;
        if (rc == 0 && r.L == lv.n && eigen(lv.n, lv.K, lv.M, lam, phi) == 0) {
            ok = 1;
            for (int l = 6; l < lv.n; l++)
                fe = fmax(fe, fabs(r.Omega[l] / sqrt(lam[l]) - 1));
        }
        CHECK(!ok || fe > MP_NO_KBB_MIN_ERR, "%s: without K_bb,d the "
              "recovered free-LV frequencies are off by %.3g (rc %d): the "
              "boundary stiffness must be removed", is->name, fe, rc);
        free(lam);
        free(phi);
    }
    /* recovery with M0 = 0 (the free LV) and M0 = the new spacecraft's
     * M_ii (its Craig-Bampton boundary mass) against the direct modes of
     * LV + M0 */
    for (int pass = 0; pass < 2; pass++) {
        const double *M0 = pass ? cs.M_ii : NULL, *K0 = pass ? Kbbs : NULL;
        gm_recover_input in = {.ni = ni, .C = C, .Sd = cd.nmode,
                               .phi_ic = phi_ic, .omega_c = omega_c,
                               .omega_d = omega_d, .m_di = cd.m_di,
                               .M_iid = cd.M_ii, .M0 = M0};
        gm_recover_boundary bd = {.K_bbd = Kbbd, .K0 = K0};
        recover_free(&r);
        int rc = recover_modes_ex(&in, &bd, &r, &e);
        CHECK(rc == 0 && r.L == lv.n, "%s, M0 %s: recovered %d LV modes "
              "from %d composite and %d dummy modes (want %d; rc %d %s)",
              is->name, pass ? "M_ii" : "0", r.L, C, cd.nmode, lv.n, rc,
              rc ? e.msg : "");
        if (rc || r.L != lv.n)
            continue;
        int n = lv.n;
        double *M = malloc(sizeof(double) * (size_t)n * n);
        double *K = malloc(sizeof(double) * (size_t)n * n);
        double *lam = malloc(sizeof(double) * n);
        double *phi = malloc(sizeof(double) * (size_t)n * n);
        memcpy(M, lv.M, sizeof(double) * (size_t)n * n);
        memcpy(K, lv.K, sizeof(double) * (size_t)n * n);
        for (int b = 0; b < ni && M0; b++)
            for (int a = 0; a < ni; a++) {
                M[is->lv_dof[a] + (size_t)n * is->lv_dof[b]] +=
                    M0[a + (size_t)ni * b];
                K[is->lv_dof[a] + (size_t)n * is->lv_dof[b]] +=
                    K0[a + (size_t)ni * b];
            }
        if (eigen(n, K, M, lam, phi) == 0) {
            double fe = 0, se = 0, gap = INFINITY;
            int nrig = 0;
            for (int l = 0; l < n; l++) {
                if (sqrt(fmax(lam[l], 0)) < GM_RECOVER_RIGID_OMEGA) {
                    nrig += r.Omega[l] < GM_RECOVER_RIGID_OMEGA;
                    continue;
                }
                double w = sqrt(lam[l]);
                fe = fmax(fe, fabs(r.Omega[l] - w) / w);
                if (l + 1 < n)
                    gap = fmin(gap, (sqrt(lam[l + 1]) - w) / w);
                double dp = 0, big = 0, err = 0;
                for (int a = 0; a < ni; a++) {
                    double p = phi[is->lv_dof[a] + (size_t)n * l];
                    dp += p * r.Psi[a + (size_t)ni * l];
                    big = fmax(big, fabs(p));
                }
                for (int a = 0; a < ni; a++)
                    err = fmax(err, fabs(r.Psi[a + (size_t)ni * l] -
                                         (dp < 0 ? -1 : 1) *
                                             phi[is->lv_dof[a] +
                                                 (size_t)n * l]));
                se = fmax(se, err / big);
            }
            CHECK(nrig == 6, "%s, M0 %s: 6 rigid-body LV modes recovered "
                  "(%d) for the %d-DOF interface", is->name,
                  pass ? "M_ii" : "0", nrig, ni);
            CHECK(fe <= MP_FREQ_RTOL, "%s, M0 %s: %d elastic LV + M0 "
                  "frequencies %.4g .. %.4g Hz equal the direct ones to "
                  "%.2e (<= %.0e; closest pair %.2g apart)", is->name,
                  pass ? "M_ii" : "0", n - 6, sqrt(lam[6]) / (2 * PI),
                  sqrt(lam[n - 1]) / (2 * PI), fe, MP_FREQ_RTOL, gap);
            CHECK(se <= MP_SHAPE_RTOL, "%s, M0 %s: interface shapes Psi at "
                  "the %d DOFs of 4 grids equal the direct ones to %.2e "
                  "(<= %.0e)", is->name, pass ? "M_ii" : "0", ni, se,
                  MP_SHAPE_RTOL);
            /* the rigid-body block, basis-free: Psi_R Psi_R^T */
            double pe = 0, pb = 0;
            for (int a = 0; a < ni; a++)
                for (int b = 0; b < ni; b++) {
                    double x = 0, y = 0;
                    for (int l = 0; l < 6; l++) {
                        x += r.Psi[a + (size_t)ni * l] *
                             r.Psi[b + (size_t)ni * l];
                        y += phi[is->lv_dof[a] + (size_t)n * l] *
                             phi[is->lv_dof[b] + (size_t)n * l];
                    }
                    pe = fmax(pe, fabs(x - y));
                    pb = fmax(pb, fabs(y));
                }
            CHECK(pe <= MP_SHAPE_RTOL * pb, "%s, M0 %s: rigid-body "
                  "subspace Psi_R Psi_R^T equals the direct one to %.2e of "
                  "%.3g", is->name, pass ? "M_ii" : "0", pe, pb);
            double gres = rigid_span_resid(is, &lv, r.Psi);
            CHECK(gres <= MP_SHAPE_RTOL, "%s, M0 %s: the 6 rigid-body LV "
                  "modes move the %d interface DOFs as 6 combinations of "
                  "the geometric rigid-body transformation of the 4 grids "
                  "(residual %.2e of |Psi_R|)", is->name,
                  pass ? "M_ii" : "0", ni, gres);
        } else {
            CHECK(0, "%s: direct LV + M0 eigen-solution", is->name);
        }
        free(M);
        free(K);
        free(lam);
        free(phi);
    }
    if (r.L != lv.n)
        goto done;
    {
        /* Coupled transient: gmss (recovered LV + M0 modes, the new
         * spacecraft cantilevered) against LV + spacecraft in physical
         * coordinates, undamped, under the base force. */
        /* 0.15 s; under valgrind 0.08 s (check.h), which still holds the
         * ramp (to 0.03 s) and the pulse (0.05 s, sigma 0.008 s): the same
         * code on about half the steps */
        const int nt = check_under_valgrind() ? 800 : 1500;
        const double dt = 1e-4;
        int L = r.L, S = cs.nmode, n = lv.n;
        double *f = malloc(sizeof(double) * C);
        double *F_c = malloc(sizeof(double) * (size_t)C * nt);
        double *F_l = malloc(sizeof(double) * (size_t)L * nt);
        double *xi_l = calloc((size_t)L, sizeof *xi_l);
        double *xi_s = calloc((size_t)S, sizeof *xi_s);
        double *om_s = malloc(sizeof(double) * S);
        double *pk_q = malloc(sizeof(double) * S);
        double *pk_R = malloc(sizeof(double) * ni);
        for (int k = 0; k < nt; k++) {
            base_force(k * dt, n, f);
            for (int c = 0; c < C; c++) {
                double s = 0;
                for (int j = 0; j < n; j++)
                    s += phi_c[j + (size_t)C * c] * f[j];
                F_c[c + (size_t)C * k] = s; /* [C-1] phi_c^T f */
            }
        }
        recover_forcing(&r, nt, F_c, F_l); /* [R-24] */
        for (int s = 0; s < S; s++)
            om_s[s] = sqrt(cs.lambda[s]);
        gm_tr_coupled cp = {.S = (size_t)S, .L = (size_t)L, .ni = (size_t)ni,
                            .omega_s = om_s, .xi_s = xi_s, .m_si = cs.m_di,
                            .ldmsi = (size_t)S, .M_ii = cs.M_ii,
                            .Omega_l = r.Omega, .xi_l = xi_l, .Psi = r.Psi,
                            .ldpsi = (size_t)ni, .M0 = cs.M_ii};
        int rc = gm_tr_coupled_run(&cp, dt, (size_t)nt, F_l, (size_t)L,
                                   NULL, pk_q, NULL, NULL, pk_R, NULL, &e);
        CHECK(rc == 0, "%s: gmss coupled transient, L %d + S %d (%s)",
              is->name, L, S, rc ? e.msg : "ok");
        /* the same from the FREE LV (recovered with M0 = K0 = 0): the
         * spacecraft's M_ii and its boundary stiffness K_bb enter the
         * coupled equations (gm_tr_coupled.K_bb) */
        double *pk_R0 = calloc((size_t)ni, sizeof *pk_R0);
        double *pk_R1 = calloc((size_t)ni, sizeof *pk_R1);
        int rc0;
        {
            gm_recover_input in0 = {.ni = ni, .C = C, .Sd = cd.nmode,
                                    .phi_ic = phi_ic, .omega_c = omega_c,
                                    .omega_d = omega_d, .m_di = cd.m_di,
                                    .M_iid = cd.M_ii};
            gm_recover_boundary bd0 = {.K_bbd = Kbbd};
            gm_recovery r0 = {0};
            rc0 = recover_modes_ex(&in0, &bd0, &r0, &e);
            if (!rc0 && r0.L == L) {
                double *F0 = malloc(sizeof(double) * (size_t)L * nt);
                double *Om0 = malloc(sizeof(double) * L);
                recover_forcing(&r0, nt, F_c, F0);
                for (int l = 0; l < L; l++) /* as plugin/run.c */
                    Om0[l] = r0.Omega[l] < GM_RECOVER_RIGID_OMEGA
                                 ? 0.0 : r0.Omega[l];
                gm_tr_coupled cp0 = cp;
                cp0.Omega_l = Om0;
                cp0.Psi = r0.Psi;
                cp0.M0 = NULL;
                cp0.K_bb = Kbbs;
                rc0 = gm_tr_coupled_run(&cp0, dt, (size_t)nt, F0, (size_t)L,
                                        NULL, NULL, NULL, NULL, pk_R0, NULL,
                                        &e);
                cp0.K_bb = NULL; /* the same without the boundary stiffness */
                if (!rc0)
                    rc0 = gm_tr_coupled_run(&cp0, dt, (size_t)nt, F0,
                                            (size_t)L, NULL, NULL, NULL, NULL,
                                            pk_R1, NULL, &e);
                free(F0);
                free(Om0);
            } else if (!rc0) {
                rc0 = -1;
            }
            recover_free(&r0);
        }
        CHECK(rc0 == 0, "%s: gmss coupled transient from the free LV with "
              "the spacecraft's K_bb (%s)", is->name, rc0 ? e.msg : "ok");
        /* physical: LV + new spacecraft, every mode */
        double *Kp = NULL, *Mp = NULL;
        int maps[54];
        int np = couple(&lv, &sc, is, &Kp, &Mp, maps);
        double *lam = malloc(sizeof(double) * np);
        double *phi = malloc(sizeof(double) * (size_t)np * np);
        double *u = calloc((size_t)np * nt, sizeof *u);
        double *udd = calloc((size_t)np * nt, sizeof *udd);
        double *fm = malloc(sizeof(double) * nt), *qm = malloc(sizeof(double) * nt),
               *am = malloc(sizeof(double) * nt);
        if (rc == 0 && eigen(np, Kp, Mp, lam, phi) == 0) {
            for (int m = 0; m < np; m++) {
                double w = sqrt(fmax(lam[m], 0));
                if (w < GM_RECOVER_RIGID_OMEGA)
                    w = 0;
                for (int k = 0; k < nt; k++) {
                    base_force(k * dt, n, f);
                    double s = 0;
                    for (int j = 0; j < n; j++)
                        s += phi[j + (size_t)np * m] * f[j];
                    fm[k] = s;
                }
                recover_sdof_ramp(w, 0, dt, nt, fm, 0, 0, qm, NULL, am, &e);
                for (int k = 0; k < nt; k++)
                    for (int j = 0; j < np; j++) {
                        u[j + (size_t)np * k] += phi[j + (size_t)np * m] * qm[k];
                        udd[j + (size_t)np * k] += phi[j + (size_t)np * m] * am[k];
                    }
            }
            /* interface accelerations per grid and component */
            double eR = 0, bR = 0;
            for (int a = 0; a < ni; a++) {
                double p = 0;
                for (int k = 0; k < nt; k++)
                    p = fmax(p, fabs(udd[is->lv_dof[a] + (size_t)np * k]));
                eR = fmax(eR, fabs(p - pk_R[a]));
                bR = fmax(bR, p);
            }
            CHECK(eR <= MP_TRAN_RTOL * bR, "%s: interface acceleration "
                  "peaks at the %d DOFs of 4 grids, gmss coupled = physical "
                  "to %.2e of %.4g", is->name, ni, eR, bR);
            double eR0 = 0, eR1 = 0;
            for (int a = 0; a < ni; a++) {
                double p = 0;
                for (int k = 0; k < nt; k++)
                    p = fmax(p, fabs(udd[is->lv_dof[a] + (size_t)np * k]));
                eR0 = fmax(eR0, fabs(p - pk_R0[a]));
                eR1 = fmax(eR1, fabs(p - pk_R1[a]));
            }
            CHECK(rc0 == 0 && eR0 <= MP_TRAN_RTOL * bR, "%s: ... and from "
                  "the free LV + K_bb in the coupled equations: = physical "
                  "to %.2e of %.4g", is->name, eR0, bR);
            CHECK(rc0 == 0 && eR1 > MP_NO_KBB_TRAN_MIN * bR, "%s: without "
                  "K_bb in the coupled equations the free-LV route is off "
                  "by %.3g of %.4g (the term matters)", is->name, eR1, bR);
            /* spacecraft modal coordinates q_s = phi_s^T M_oo (u_o -
             * phi_R u_i) of the physical response */
            int no = cs.no;
            double *w = malloc(sizeof(double) * no);
            double eq = 0, bq = 0;
            double *pq = calloc((size_t)S, sizeof *pq);
            for (int k = 0; k < nt; k++) {
                const double *uk = u + (size_t)np * k;
                for (int o = 0; o < no; o++) {
                    double x = uk[maps[cs.idof_o[o]]];
                    for (int a = 0; a < ni; a++)
                        x -= cs.phi_R[o + (size_t)no * a] * uk[is->lv_dof[a]];
                    w[o] = x;
                }
                for (int s = 0; s < S; s++) {
                    double q = 0;
                    for (int o = 0; o < no; o++) {
                        double Mw = 0;
                        for (int o2 = 0; o2 < no; o2++)
                            Mw += sc.M[cs.idof_o[o] +
                                       (size_t)sc.n * cs.idof_o[o2]] * w[o2];
                        q += cs.phi[o + (size_t)no * s] * Mw;
                    }
                    pq[s] = fmax(pq[s], fabs(q));
                }
            }
            for (int s = 0; s < S; s++) {
                eq = fmax(eq, fabs(pq[s] - pk_q[s]));
                bq = fmax(bq, pq[s]);
            }
            CHECK(eq <= MP_TRAN_RTOL * bq, "%s: spacecraft modal peaks "
                  "|q_s|, %d modes, gmss coupled = physical to %.2e of %.4g",
                  is->name, S, eq, bq);
            free(w);
            free(pq);
        } else {
            CHECK(0, "%s: physical coupled transient", is->name);
        }
        /* The bound (paper form with the job's default RSS, paper and
         * srs-coupled with ABS; no tuning, v0 from the SRS) on this 4-grid
         * interface, against the exact coupled peaks of q_s with 2 %
         * damping on both sides. */
        if (rc == 0) {
            double *Qdd = malloc(sizeof(double) * (size_t)L * nt);
            double *pk_q2 = malloc(sizeof(double) * S);
            double fz[1] = {0}, xz[1] = {MP_ZETA};
            for (int s = 0; s < S; s++)
                xi_s[s] = MP_ZETA;
            int st = recover_damping_table(&r, 1, fz, xz, &e);
            if (!st)
                st = recover_accel_forcing(&r, nt, dt, F_c, Qdd, &e);
            if (!st) {
                cp.xi_l = r.xi;
                cp.xi_s = xi_s;
                st = gm_tr_coupled_run(&cp, dt, (size_t)nt, F_l, (size_t)L,
                                       NULL, pk_q2, NULL, NULL, NULL, NULL,
                                       &e);
            }
            gm_bound_lv blv = {.L = L, .ni = ni, .Omega = r.Omega,
                               .xi = r.xi, .Psi = r.Psi, .M0 = cs.M_ii,
                               .nt = nt, .dt = dt, .Qdd = Qdd, .ld_mode = 1,
                               .ld_time = L};
            gm_bound_sc bsc = {.S = S, .ni = ni, .omega = om_s, .xi = xi_s,
                               .m_si = cs.m_di, .M_ii = cs.M_ii};
            gm_bound_opts o;
            bound_opts_default(&o);
            o.want_grids = o.want_members = 0;
            gm_bound_case bc[3] = {
                {GM_BFORM_PAPER, GM_TUNE_NONE, GM_COMB_RSS, GM_COMB_RSS},
                {GM_BFORM_PAPER, GM_TUNE_NONE, GM_COMB_ABS, GM_COMB_ABS},
                {GM_BFORM_SRS_COUPLED, GM_TUNE_NONE, GM_COMB_ABS,
                 GM_COMB_ABS}};
            gm_results res = {0};
            gm_bound_diag dg;
            memset(&dg, 0, sizeof dg);
            if (!st)
                st = bound_run(&blv, &bsc, 3, bc, &o, &res, &dg, &e);
            CHECK(st == 0, "%s: bound_run on the %d-DOF interface, %d "
                  "rigid-body LV modes (%s)", is->name, ni, st ? -1 :
                  dg.nrigid, st ? e.msg : "ok");
            if (!st) {
                /* modes that carry response: exact above 1e-3 of the
                 * largest */
                /* modes that carry response: exact above 1e-3 of the
                 * largest.  Case 0 (the job defaults, RSS) is reported, not
                 * checked: RSS is no bound (0.62 / 0.59 here); the ABS
                 * cases are. */
                static const char *const cname[3] = {
                    "paper RSS/RSS (job default)", "paper ABS/ABS",
                    "srs-coupled ABS/ABS"};
                double big = 0;
                for (int s = 0; s < S; s++)
                    big = fmax(big, pk_q2[s]);
                for (int k = 0; k < 3; k++) {
                    double rmin = INFINITY, rmax = 0;
                    int smin = -1;
                    for (int s = 0; s < S; s++) {
                        if (!(pk_q2[s] > 1e-3 * big))
                            continue;
                        double q = dg.cd[k].Q_s[s] / pk_q2[s];
                        if (q < rmin)
                            rmin = q, smin = s;
                        rmax = fmax(rmax, q);
                    }
                    if (k == 0)
                        printf("# %s: %s: bound / exact %.4g (mode %d, "
                               "%.4g Hz) .. %.4g (not a bound with RSS)\n",
                               is->name, cname[k], rmin, smin + 1,
                               smin >= 0 ? om_s[smin] / (2 * PI) : 0, rmax);
                    else
                        CHECK(rmin >= 1, "%s: %s: bound / exact >= 1 for "
                              "every responding spacecraft mode: %.4g "
                              "(mode %d) .. %.4g", is->name, cname[k], rmin,
                              smin + 1, rmax);
                }
            }
            bound_diag_free(&dg);
            gm_results_free(&res);
            free(Qdd);
            free(pk_q2);
        }
        free(Kp);
        free(Mp);
        free(lam);
        free(phi);
        free(u);
        free(udd);
        free(fm);
        free(qm);
        free(am);
        free(f);
        free(F_c);
        free(F_l);
        free(xi_l);
        free(xi_s);
        free(om_s);
        free(pk_q);
        free(pk_R);
        free(pk_R0);
        free(pk_R1);
    }
done:
    recover_free(&r);
    cantilever_free(&cd);
    cantilever_free(&cs);
    frame_free(&lv);
    frame_free(&dum);
    frame_free(&sc);
    free(Kc);
    free(Mc);
    free(lam_c);
    free(phi_c);
    free(omega_c);
    free(phi_ic);
    free(omega_d);
}

/* ---- the multi-point job (gmss run / verify end to end) ------------------- *
 * The mixed set's model written as the files a job reads, by the project's
 * own writers (h5msc_write: composite and spacecraft modes in MSC's HDF5,
 * doubles; csv_write: tables at 17 digits), and run through `gmss verify`:
 *   job A (damping 1e-9, i.e. none): the recovered LV + M0 + K0 modes and
 *     interface shapes against the direct physical eigen-solution, and the
 *     exact coupled transient's interface accelerations per grid against
 *     the physical integration of LV + spacecraft;
 *   job B (2 % damping, the default analysis with ABS cases beside): its
 *     Q_s against this test's own core chain on the same data
 *     (recover_modes_ex, recover_accel_forcing, bound_run), and the
 *     bound / exact ratios of gmss verify printed. */

/* Grid ids of the job: interface grids G1..G4 = 101..104, the other
 * spacecraft nodes 201..205. */
static int sc_node_id(int node) { return node < 4 ? 101 + node : 197 + node; }

static const char *const cnm[6] = {"T1", "T2", "T3", "R1", "R2", "R3"};

static void dof_name(const iset *is, int a, char *b, size_t cap)
{
    snprintf(b, cap, "%d_%s", 101 + is->sc_dof[a] / 6, cnm[is->sc_dof[a] % 6]);
}

/* The fixture's writers: io/sample_mp_write (shared with gmss demo
 * --variant multipoint). */
static int put_table(const char *dir, const char *name, int ncol, int nrow,
                     char (*names)[GM_NAME_MAX], const double *data)
{
    gm_err e = {0};
    int rc = gm_mp_write_table(dir, name, ncol, nrow, names, data, &e);
    if (rc)
        printf("# %s: %s\n", name, e.msg);
    return rc;
}

static int put_modes(const char *dir, const char *name, int nmode,
                     const double *lam, int npoint, const int *ids,
                     const double *sh, const frame *geo)
{
    gm_err e = {0};
    int rc = gm_mp_write_modes(dir, name, nmode, lam, npoint, ids, sh, geo,
                               &e);
    if (rc)
        printf("# %s: %s\n", name, e.msg);
    return rc;
}

/* Job fixture: time steps and step of the event (the core checks' base
 * force; 0.12 s holds the thrust ramp and the gust). */
#define MP_JOB_NT GM_MP_JOB_NT
#define MP_JOB_DT GM_MP_JOB_DT
/* "No damping" of job A: lv_damping must be in (0, 1) (the pair bounds
 * divide by it); 1e-9 moves a peak by ~xi omega t <= 1e-9 x 2e3 x 0.12 =
 * 2.4e-7 of itself, below MP_TRAN_RTOL. */
#define MP_JOB_ZETA_NONE 1e-9
/* Job B's Q_s against the core chain on exact doubles: the job reads the
 * shapes from punch files with 10 digits (relative rounding 5e-11) and the
 * eigenvalues and histories at 17; measured agreement is reported; 1e-6
 * of the largest Q_s of the case allows the rounding to be amplified
 * 1e4-fold through the recovery and the spectra. */
#define MP_JOB_BOUND_RTOL 1e-6
/* The run summary prints the interface acceleration peaks as %.6g: half a
 * unit of the 6th digit is up to 5e-6 of the value. */
#define MP_JOB_SUMMARY_RTOL 5e-6

/* Run the gmss command with args (shell-quoted by the caller), its stdout
 * (the --json summary) into a malloc'd string; the exit status. */
static int gmss_json(const char *exe, const char *args, char **out)
{
    char cmd[2048];
    snprintf(cmd, sizeof cmd, "'%s' %s 2>/dev/null </dev/null", exe, args);
    FILE *p = popen(cmd, "r");
    size_t cap = 1 << 16, n = 0;
    char *b = malloc(cap);
    if (!p) {
        *out = b, b[0] = '\0';
        return -1;
    }
    for (size_t r; (r = fread(b + n, 1, cap - n - 1, p)) > 0;) {
        n += r;
        if (cap - n < 4096)
            b = realloc(b, cap *= 2);
    }
    b[n] = '\0';
    *out = b;
    int rc = pclose(p);
    return WIFEXITED(rc) ? WEXITSTATUS(rc) : -1;
}

static int write_job(const char *dir, const char *name, const char *grids,
                     double zeta_lv,
                     const char *sc_table, const char *bounds)
{
    /* the massive-mode floor off: check_job_b compares the job with a core
       chain of bound_run without it (the floor's coupled transient is
       verify's, checked against the physical integration above) */
    char b[512];
    snprintf(b, sizeof b, "massive_floor = off\n%s", bounds);
    gm_err e = {0};
    int rc = gm_mp_job_write(dir, name, grids, zeta_lv, sc_table, b, &e);
    if (rc)
        printf("# %s: %s\n", name, e.msg);
    return rc;
}

static int read_recovered(const char *path, const iset *is, int L,
                          double *fhz, double *psi)
{
    gm_read_opts o;
    gm_read_opts_default(&o);
    gm_file f;
    gm_err e = {0};
    if (gm_csv_read(path, &o, &f, &e)) {
        printf("# %s: %s\n", path, e.msg);
        return -1;
    }
    const gm_table *t = &f.series[0];
    int rc = t->nrow == L ? 0 : -1, jf = -1, jp[24];
    for (int j = 0; j < t->ncol; j++)
        if (!strcmp(t->colname[j], "freq_hz"))
            jf = j;
    for (int a = 0; a < is->ni; a++) {
        char nm[48], dn[32];
        dof_name(is, a, dn, sizeof dn);
        snprintf(nm, sizeof nm, "psi_%s", dn);
        jp[a] = -1;
        for (int j = 0; j < t->ncol; j++)
            if (!strcmp(t->colname[j], nm))
                jp[a] = j;
        rc |= jp[a] < 0;
    }
    rc |= jf < 0;
    for (int l = 0; !rc && l < L; l++) {
        fhz[l] = t->data[(size_t)l * t->ncol + jf];
        for (int a = 0; a < is->ni; a++)
            psi[a + (size_t)is->ni * l] = t->data[(size_t)l * t->ncol + jp[a]];
    }
    gm_file_free(&f);
    return rc;
}

/* The numbers of the JSON array after the first "key":[ at or after from;
 * n read (at most cap), -1 when absent. */
static int json_nums(const char *from, const char *key, double *x, int cap)
{
    char k[64];
    snprintf(k, sizeof k, "\"%s\":[", key);
    const char *p = from ? strstr(from, k) : NULL;
    if (!p)
        return -1;
    p += strlen(k);
    int n = 0;
    while (*p && *p != ']' && n < cap) {
        char *end;
        x[n] = strtod(p, &end);
        if (end == p) { /* null */
            x[n] = NAN;
            end = (char *)p + strcspn(p, ",]");
        }
        n++;
        p = end;
        if (*p == ',')
            p++;
    }
    return n;
}

/* The string value of the last "key":"..." before end (from start). */
static void json_str_before(const char *start, const char *end,
                            const char *key, char *buf, size_t cap)
{
    char k[64];
    snprintf(k, sizeof k, "\"%s\":\"", key);
    const char *best = NULL;
    for (const char *p = strstr(start, k); p && p < end; p = strstr(p + 1, k))
        best = p;
    buf[0] = '\0';
    if (best) {
        best += strlen(k);
        size_t n = strcspn(best, "\"");
        snprintf(buf, cap, "%.*s", (int)(n < cap ? n : cap - 1), best);
    }
}

/* Job A: recovered modes vs the direct LV + M0 + K0 eigen-solution, and
 * gmss verify's interface acceleration peaks per grid vs the physical
 * integration of LV + spacecraft. */
/* Issue 17: the resultant interface force and moment about grid 101 (the
 * first interface grid) of a multi-point interface, gmss's bounded item
 * there (core/iface.h).  Physical reference, independent of the
 * Craig-Bampton form gmss uses (M_ii u_b'' + m_is q'' + K_bb u_b at the
 * boundary, T^T on the left): Newton's law for the whole free spacecraft,
 * the resultant of the forces the LV exerts on it is its momentum rate,
 *     R(t) = T_sc^T M_sc u_sc''(t)          (T_sc^T K_sc = 0)
 * with T_sc (54 x 6) the rigid-body motions of its 54 DOFs about grid 101
 * and u_sc'' the physical coupled transient's accelerations.  Both sides
 * are exact for the same piecewise-linear forcing; only rounding separates
 * them: the accelerations agree to MP_TRAN_RTOL-scale differences of ~5e-8
 * of the largest (above), and the resultant sums 54 of them, so
 * MP_IFRES_RTOL of the largest force (moment) peak.  The verify CSV
 * (%.17g) gives gmss's exact peak (and its bound, printed here; job B
 * checks the bounds). */
#define MP_IFRES_RTOL 1e-7
static int csv_fields(char *line, char **f, int cap);
static int text_variant(const char *dir, const char *from, const char *to,
                        const char *old, const char *new_);
/* the physical resultant peaks of the current set (job E compares with
   them): force T1..T3, moment R1..R3 */
static double mp_phys_res[6];
static void iface_resultant_check(const char *dir, const char *base,
                                  const iset *is, const frame *sc, int nt,
                                  const double *usc, int ref_node,
                                  int ref_id)
{
    double W[6 * 54]; /* T_sc^T M_sc, 6 x 54 */
    double T[54 * 6];
    static const int32_t all6[6] = {1, 2, 3, 4, 5, 6};
    for (int d = 0; d < sc->n; d++) {
        double G[36];
        gm_err e = {0};
        scm_rigid_point(sc->xyz[d / 6], sc->xyz[ref_node], 6, all6, G, &e);
        for (int j = 0; j < 6; j++)
            T[d + 54 * j] = G[(d % 6) * 6 + j];
    }
    for (int j = 0; j < 6; j++)
        for (int d = 0; d < sc->n; d++) {
            double v = 0;
            for (int d2 = 0; d2 < sc->n; d2++)
                v += T[d2 + 54 * j] * sc->M[d2 + (size_t)sc->n * d];
            W[j + 6 * d] = v;
        }
    double pr[6] = {0};
    for (int k = 0; k < nt; k++)
        for (int j = 0; j < 6; j++) {
            double v = 0;
            for (int d = 0; d < sc->n; d++)
                v += W[j + 6 * d] * usc[d + (size_t)54 * k];
            pr[j] = fmax(pr[j], fabs(v));
        }
    if (ref_id == 101)
        memcpy(mp_phys_res, pr, sizeof pr);
    /* the moment is a sum of forces x lever arms (up to lev, the farthest
       spacecraft node from the reference): about a point where the
       moments cancel (the top node 205: 2.8e4 against forces of 2.3e5 at
       ~2 m) its rounding is that of the terms, so moments are compared
       to the larger of their peak and the largest force x lev */
    double lev = 0;
    for (int p = 0; p < sc->nn; p++) {
        double r2 = 0;
        for (int q = 0; q < 3; q++)
            r2 += (sc->xyz[p][q] - sc->xyz[ref_node][q]) *
                  (sc->xyz[p][q] - sc->xyz[ref_node][q]);
        lev = fmax(lev, sqrt(r2));
    }
    double big[2] = {fmax(pr[0], fmax(pr[1], pr[2])),
                     fmax(pr[3], fmax(pr[4], pr[5]))};
    big[1] = fmax(big[1], big[0] * lev);
    char path[600], line[1024], *fl[20];
    snprintf(path, sizeof path, "%s/%s_base_verify.csv", dir, base);
    FILE *f = fopen(path, "r");
    int nrow = 0, nbad = 0, nabs = 0;
    double err = 0, rmin = 1e300, rmin_rss = 1e300;
    int wj = 0;
    while (f && fgets(line, sizeof line, f)) {
        if (csv_fields(line, fl, 20) < 15 ||
            strcmp(fl[7], "interface_force") != 0)
            continue;
        int j = -1;
        for (int c = 0; c < 6; c++)
            if (!strcmp(fl[11], cnm[c]))
                j = c;
        if (j < 0 || atoi(fl[9]) != ref_id) {
            nbad++;
            continue;
        }
        double bd = strtod(fl[12], NULL), ex = strtod(fl[13], NULL);
        double d = fabs(ex - pr[j]) / big[j >= 3];
        if (d > err)
            err = d, wj = j;
        int absr = !strcasecmp(fl[4], "abs");
        if (absr) {
            rmin = fmin(rmin, bd / pr[j]);
            nabs++;
        } else {
            rmin_rss = fmin(rmin_rss, bd / pr[j]);
        }
        nrow++;
    }
    if (f)
        fclose(f);
    printf("# %s (%s): physical resultant peaks about %d: force %.6g %.6g "
           "%.6g, moment %.6g %.6g %.6g\n", base, is->name, ref_id, pr[0],
           pr[1], pr[2], pr[3], pr[4], pr[5]);
    CHECK(nrow >= 6 && nbad == 0 && err <= MP_IFRES_RTOL,
          "%s: gmss verify's exact coupled peaks of the resultant interface "
          "force and moment about grid %d (%d rows of %s) = the physical "
          "spacecraft's momentum rate T^T M u'' to %.2e of the largest "
          "force peak / of max(moment peak, force peak x %.3g m) (worst "
          "%s; <= %.0e)", base, ref_id, nrow, path, err, lev, cnm[wj],
          MP_IFRES_RTOL);
    /* job A is undamped (its Q_s are not bounds: 39 of 39 below 1) */
    printf("# %s: resultant bound / physical peak (undamped: printed), SC "
           "ABS min %.4g (%d items), SC RSS min %.4g\n", base,
           nabs ? rmin : NAN, nabs, rmin_rss < 1e300 ? rmin_rss : NAN);
}

/* Issue 17: job B (2 % damping, 8 cases), the resultant bounds against
 * gmss verify's exact coupled peaks (equal to the physical resultant to
 * ~1e-8 in job A, same map): with ABS over LV and SC modes every item is
 * >= 1 (the Q_s of those cases are, min 1.118 / 1.085); the other rules
 * are printed (RSS over spacecraft modes is no bound on this model, as
 * its Q_s are not). */
static void iface_resultant_bounds(const char *dir, const char *base)
{
    char path[600], line[1024], *fl[20];
    snprintf(path, sizeof path, "%s/%s_base_verify.csv", dir, base);
    FILE *f = fopen(path, "r");
    double mn[2][2] = {{1e300, 1e300}, {1e300, 1e300}}; /* [lv][sc] abs */
    int n[2][2] = {{0, 0}, {0, 0}};
    while (f && fgets(line, sizeof line, f)) {
        if (csv_fields(line, fl, 20) < 15 ||
            strcmp(fl[7], "interface_force") != 0)
            continue;
        int la = !strcasecmp(fl[3], "abs"), sa = !strcasecmp(fl[4], "abs");
        mn[la][sa] = fmin(mn[la][sa], strtod(fl[14], NULL));
        n[la][sa]++;
    }
    if (f)
        fclose(f);
    printf("# %s: resultant bound / exact, min: LV RSS / SC RSS %.4g, RSS / "
           "ABS %.4g, ABS / RSS %.4g (%d, %d, %d items)\n", base, mn[0][0],
           mn[0][1], mn[1][0], n[0][0], n[0][1], n[1][0]);
    CHECK(n[1][1] >= 12 && mn[1][1] >= 1, "%s: the resultant interface "
          "force and moment bounds with ABS / ABS (2 forms x 6) are >= the "
          "exact coupled peaks: min %.4g over %d items", base, mn[1][1],
          n[1][1]);
}

static void check_job_a(const char *exe, const char *dir, const iset *is,
                        const frame *lv, const frame *sc,
                        const gm_cantilever *cs, const double *Kbbs, int nt,
                        double dt)
{
    int ni = is->ni, n = lv->n, L = n;
    char args[1024], path[600], *js = NULL;
    snprintf(args, sizeof args, "verify '%s/job_a.ini' --json", dir);
    int rc = gmss_json(exe, args, &js);
    CHECK(rc == 0 && strstr(js, "\"verify\""), "job A: gmss verify on the "
          "4-grid interface (n_i %d) exits %d", ni, rc);
    double *fhz = malloc(sizeof(double) * L);
    double *psi = malloc(sizeof(double) * (size_t)ni * L);
    double *M = malloc(sizeof(double) * (size_t)n * n);
    double *K = malloc(sizeof(double) * (size_t)n * n);
    double *lam = malloc(sizeof(double) * n);
    double *phi = malloc(sizeof(double) * (size_t)n * n);
    snprintf(path, sizeof path, "%s/job_a_recovered_modes.csv", dir);
    int rr = rc == 0 ? read_recovered(path, is, L, fhz, psi) : -1;
    CHECK(rr == 0, "job A: %d recovered modes with psi at the %d DOFs in %s",
          L, ni, path);
    memcpy(M, lv->M, sizeof(double) * (size_t)n * n);
    memcpy(K, lv->K, sizeof(double) * (size_t)n * n);
    for (int b = 0; b < ni; b++)
        for (int a = 0; a < ni; a++) {
            M[is->lv_dof[a] + (size_t)n * is->lv_dof[b]] +=
                cs->M_ii[a + (size_t)ni * b];
            K[is->lv_dof[a] + (size_t)n * is->lv_dof[b]] +=
                Kbbs[a + (size_t)ni * b];
        }
    if (rr == 0 && eigen(n, K, M, lam, phi) == 0) {
        double fe = 0, se = 0;
        for (int l = 0; l < n; l++) {
            double w = sqrt(fmax(lam[l], 0));
            if (w < GM_RECOVER_RIGID_OMEGA)
                continue;
            fe = fmax(fe, fabs(2 * PI * fhz[l] - w) / w);
            double dp = 0, big = 0, err = 0;
            for (int a = 0; a < ni; a++) {
                double p = phi[is->lv_dof[a] + (size_t)n * l];
                dp += p * psi[a + (size_t)ni * l];
                big = fmax(big, fabs(p));
            }
            for (int a = 0; a < ni; a++)
                err = fmax(err, fabs(psi[a + (size_t)ni * l] -
                                     (dp < 0 ? -1 : 1) *
                                         phi[is->lv_dof[a] + (size_t)n * l]));
            se = fmax(se, err / big);
        }
        CHECK(fe <= MP_FREQ_RTOL, "job A: the job's %d elastic LV + M0 + K0 "
              "frequencies equal the direct physical ones to %.2e (<= %.0e)",
              n - 6, fe, MP_FREQ_RTOL);
        CHECK(se <= MP_SHAPE_RTOL, "job A: the job's interface shapes "
              "psi_GRID_COMP equal the direct ones to %.2e (<= %.0e)", se,
              MP_SHAPE_RTOL);
    }
    /* physical LV + spacecraft, undamped, every mode */
    double *Kp = NULL, *Mp = NULL;
    int maps[54];
    int np = couple(lv, sc, is, &Kp, &Mp, maps);
    double *lp = malloc(sizeof(double) * np);
    double *pp = malloc(sizeof(double) * (size_t)np * np);
    double *udd = calloc((size_t)ni * nt, sizeof *udd);
    /* issue 17: the accelerations of the 54 spacecraft DOFs, for the
       resultant interface force */
    double *usc = calloc((size_t)54 * nt, sizeof *usc);
    double *f = malloc(sizeof(double) * np), *fm = malloc(sizeof(double) * nt),
           *am = malloc(sizeof(double) * nt);
    double pk[RUN_JOB_MAXNI], pj[RUN_JOB_MAXNI];
    int npk = rc == 0 ? json_nums(strstr(js, "\"verify\":{"),
                                  "interface_accel_peak", pj, RUN_JOB_MAXNI)
                      : -1;
    CHECK(npk == ni, "job A: the verify summary has %d interface "
          "acceleration peaks (want one per DOF, %d)", npk, ni);
    gm_err e = {0};
    if (npk == ni && eigen(np, Kp, Mp, lp, pp) == 0) {
        for (int m = 0; m < np; m++) {
            double w = sqrt(fmax(lp[m], 0));
            if (w < GM_RECOVER_RIGID_OMEGA)
                w = 0;
            for (int k = 0; k < nt; k++) {
                gm_mp_base_force(k * dt, np, f);
                double s = 0;
                for (int j = 0; j < n; j++)
                    s += pp[j + (size_t)np * m] * f[j];
                fm[k] = s;
            }
            recover_sdof_ramp(w, 0, dt, nt, fm, 0, 0, NULL, NULL, am, &e);
            for (int k = 0; k < nt; k++) {
                for (int a = 0; a < ni; a++)
                    udd[a + (size_t)ni * k] +=
                        pp[is->lv_dof[a] + (size_t)np * m] * am[k];
                for (int d = 0; d < sc->n; d++)
                    usc[d + (size_t)54 * k] +=
                        pp[maps[d] + (size_t)np * m] * am[k];
            }
        }
        double err = 0, big = 0, q = 0;
        int worst = 0;
        for (int a = 0; a < ni; a++) {
            pk[a] = 0;
            for (int k = 0; k < nt; k++)
                pk[a] = fmax(pk[a], fabs(udd[a + (size_t)ni * k]));
            big = fmax(big, pk[a]);
        }
        for (int a = 0; a < ni; a++) {
            /* the summary prints %.6g: up to MP_JOB_SUMMARY_RTOL of the
               value is its rounding, on top of MP_TRAN_RTOL */
            double d = fabs(pj[a] - pk[a]),
                   tol = MP_TRAN_RTOL * big + MP_JOB_SUMMARY_RTOL * pk[a];
            if (d / tol > q)
                q = d / tol, err = d, worst = a;
        }
        char dn[32];
        dof_name(is, worst, dn, sizeof dn);
        CHECK(q <= 1, "job A: gmss verify's exact coupled transient = the "
              "physical integration of LV + spacecraft: interface "
              "acceleration peaks at the %d DOFs of 4 grids, worst %s %.6g "
              "vs %.9g (%.2e; allowed %.0e of %.4g + the summary's 6 digits)",
              ni, dn, pj[worst], pk[worst], err, MP_TRAN_RTOL, big);
        iface_resultant_check(dir, "job_a", is, sc, nt, usc, 0, 101);
        /* about the top node 205 ([inputs] interface_resultant_grid) */
        char *jr = NULL;
        int wr = text_variant(dir, "job_a.ini", "job_r1.ini", "[inputs]\n",
                              "[inputs]\ninterface_resultant_grid = 205\n") ||
                 text_variant(dir, "job_r1.ini", "job_r.ini",
                              "basename = job_a", "basename = job_r");
        snprintf(args, sizeof args, "verify '%s/job_r.ini' --json", dir);
        int rr2 = wr ? -2 : gmss_json(exe, args, &jr);
        CHECK(rr2 == 0 && strstr(jr, "\"interface_force_about_grid\":205"),
              "job A about grid 205 (interface_resultant_grid): gmss verify "
              "exit %d", rr2);
        free(jr);
        if (rr2 == 0)
            iface_resultant_check(dir, "job_r", is, sc, nt, usc, 8, 205);
    }
    free(usc);
    free(js);
    free(fhz);
    free(psi);
    free(M);
    free(K);
    free(lam);
    free(phi);
    free(Kp);
    free(Mp);
    free(lp);
    free(pp);
    free(udd);
    free(f);
    free(fm);
    free(am);
}

/* The K/M route (issue 17 item 1) and its truncation data (item 2): the
 * tables the K/M route gives must equal the dense cantilever's written in
 * the fixture (%.17g): CHOLMOD against LAPACK on the same matrices,
 * measured ~1e-15 (tests/test_scmodal.c); 1e-9 allows either to lose six
 * digits more. */
#define MP_KM_TAB_RTOL 1e-9

/* The fields of a CSV line (quoted fields allowed, no embedded quotes):
 * up to cap pointers into line, which is modified; the count. */
static int csv_fields(char *line, char **f, int cap)
{
    int n = 0;
    char *p = line;
    while (n < cap) {
        if (*p == '"') {
            f[n++] = ++p;
            while (*p && *p != '"')
                p++;
            if (*p)
                *p++ = '\0';
        } else {
            f[n++] = p;
        }
        while (*p && *p != ',' && *p != '\n')
            p++;
        if (*p != ',') {
            *p = '\0';
            break;
        }
        *p++ = '\0';
    }
    return n;
}

/* Exact peaks of BASENAME_base_verify.csv for `kind` (displacements,
 * accelerations) at the 9 spacecraft nodes x 6: pk[node * 6 + comp], NAN
 * where the file has none; the number of rows read. */
static int verify_peaks(const char *path, const char *kind, double *pk,
                        double *bd)
{
    for (int k = 0; k < 54; k++)
        pk[k] = NAN;
    for (int k = 0; bd && k < 54; k++)
        bd[k] = NAN;
    FILE *f = fopen(path, "r");
    if (!f)
        return -1;
    char line[1024], *fl[20];
    int nrow = 0;
    while (fgets(line, sizeof line, f)) {
        if (csv_fields(line, fl, 20) < 14 || strcmp(fl[7], kind) != 0)
            continue;
        int id = atoi(fl[9]), node = -1, q = -1;
        for (int p = 0; p < 9; p++)
            if (sc_node_id(p) == id)
                node = p;
        for (int c = 0; c < 6; c++)
            if (!strcmp(fl[11], cnm[c]))
                q = c;
        if (node < 0 || q < 0)
            continue;
        pk[node * 6 + q] = strtod(fl[13], NULL);
        if (bd)
            bd[node * 6 + q] = strtod(fl[12], NULL);
        nrow++;
    }
    fclose(f);
    return nrow;
}

static int text_variant(const char *dir, const char *from, const char *to,
                        const char *old, const char *new_);

static double json_num_after(const char *js, const char *key)
{
    const char *p = js ? strstr(js, key) : NULL;
    return p ? strtod(p + strlen(key), NULL) : NAN;
}

/* Issue 17 item 3, what the interface force of a redundant interface is:
 * with the spacecraft in Craig-Bampton form, u = [phi_R; I] u_b + [phi_s;
 * 0] q, the force the LV exerts on it at the n_i boundary DOFs is
 *     F_b = M_ii u_b'' + m_is q'' + K_bb u_b            (K_bq = 0)
 * (one grid: K_bb = 0, the method's M_ii R_i'' + m_is q_s'' [R-6]).  On
 * the physical coupled transient (every mode, u and u'' at the 54
 * spacecraft DOFs) the identity is checked against the spacecraft's own
 * equations at its interface rows, F = (M u'' + K u)_b, and the share of
 * the K_bb u_b term is printed: it needs the coupled interface
 * displacement, which the method does not bound (doc/recovery.md).  The
 * resultant about grid 101, T^T F (T the n_i x 6 rigid-body motions), has
 * no K_bb term: T^T K_bb = 0.  Rounding: the rigid drift of u (~1 m) in K u
 * (|K| ~ 1e9) leaves ~1e-7 N of forces ~1e5 N; 1e-8 of the largest. */
#define MP_IFORCE_RTOL 1e-8
static void iface_force_check(const iset *is, const frame *sc,
                              const gm_cantilever *cs, int nt,
                              const double *u, const double *udd)
{
    int ni = is->ni, n = sc->n, no = cs->no, S = cs->nmode;
    double Kbb[GM_MP_MAXNI * GM_MP_MAXNI], T[GM_MP_MAXNI * 6];
    boundary_stiffness(sc, is, cs, Kbb);
    for (int a = 0; a < ni; a++) { /* T(a, j): DOF a under rigid motion j */
        static const int32_t all6[6] = {1, 2, 3, 4, 5, 6};
        double G[36];
        gm_err e = {0};
        scm_rigid_point(sc->xyz[is->sc_dof[a] / 6], sc->xyz[0], 6, all6, G,
                        &e);
        for (int j = 0; j < 6; j++)
            T[a + ni * j] = G[(is->sc_dof[a] % 6) * 6 + j];
    }
    double *q = malloc(sizeof(double) * S), *qdd = malloc(sizeof(double) * S);
    double pF[GM_MP_MAXNI] = {0}, pK[GM_MP_MAXNI] = {0}, err = 0, big = 0,
           rerr = 0, rbig = 0, kbig = 0;
    for (int k = 0; k < nt; k++) {
        const double *uk = u + (size_t)n * k, *ak = udd + (size_t)n * k;
        /* q = phi_s^T M_oo (u_o - phi_R u_b), every cantilevered mode */
        double r[GM_MP_MAXN * 6], ra[GM_MP_MAXN * 6], mr[GM_MP_MAXN * 6],
            mra[GM_MP_MAXN * 6];
        for (int o = 0; o < no; o++) {
            int j = cs->idof_o[o];
            r[o] = uk[j];
            ra[o] = ak[j];
            for (int b = 0; b < ni; b++) {
                r[o] -= cs->phi_R[o + (size_t)no * b] * uk[is->sc_dof[b]];
                ra[o] -= cs->phi_R[o + (size_t)no * b] * ak[is->sc_dof[b]];
            }
        }
        for (int o = 0; o < no; o++) {
            mr[o] = mra[o] = 0;
            for (int o2 = 0; o2 < no; o2++) {
                double m = sc->M[cs->idof_o[o] + (size_t)n * cs->idof_o[o2]];
                mr[o] += m * r[o2];
                mra[o] += m * ra[o2];
            }
        }
        for (int s_ = 0; s_ < S; s_++) {
            double v = 0, va = 0;
            for (int o = 0; o < no; o++) {
                v += cs->phi[o + (size_t)no * s_] * mr[o];
                va += cs->phi[o + (size_t)no * s_] * mra[o];
            }
            q[s_] = v;
            qdd[s_] = va;
        }
        double F[GM_MP_MAXNI], Fk[GM_MP_MAXNI];
        for (int a = 0; a < ni; a++) {
            int r = is->sc_dof[a];
            double f = 0, fc = 0, fk = 0;
            for (int j = 0; j < n; j++)
                f += sc->M[r + (size_t)n * j] * ak[j] +
                     sc->K[r + (size_t)n * j] * uk[j];
            for (int b = 0; b < ni; b++) {
                fc += cs->M_ii[a + (size_t)ni * b] * ak[is->sc_dof[b]];
                fk += Kbb[a + (size_t)ni * b] * uk[is->sc_dof[b]];
            }
            for (int s_ = 0; s_ < S; s_++)
                fc += cs->m_di[s_ + (size_t)S * a] * qdd[s_];
            F[a] = f;
            Fk[a] = fk;
            err = fmax(err, fabs(f - fc - fk));
            big = fmax(big, fabs(f));
            pF[a] = fmax(pF[a], fabs(f));
            pK[a] = fmax(pK[a], fabs(fk));
        }
        for (int j = 0; j < 6; j++) {
            double rf = 0, rk = 0;
            for (int a = 0; a < ni; a++) {
                rf += T[a + ni * j] * F[a];
                rk += T[a + ni * j] * Fk[a];
                kbig = fmax(kbig, fabs(Fk[a]));
            }
            rerr = fmax(rerr, fabs(rk));
            rbig = fmax(rbig, fabs(rf));
        }
    }
    double smin = 1e300, smax = 0;
    int amax = 0;
    for (int a = 0; a < ni; a++) {
        double sh = pF[a] > 0 ? pK[a] / pF[a] : 0;
        smin = fmin(smin, sh);
        if (sh > smax)
            smax = sh, amax = a;
    }
    char dn[32];
    dof_name(is, amax, dn, sizeof dn);
    printf("# %s: interface force per DOF, peak |K_bb u_b| / peak |F|: "
           "%.3g .. %.3g (at %s); resultant about 101: |T^T K_bb u_b| "
           "%.2e of the largest resultant %.4g\n", is->name, smin, smax, dn,
           rerr / rbig, rbig);
    CHECK(err <= MP_IFORCE_RTOL * big, "%s: the interface force at the %d "
          "DOFs of 4 grids, (M u'' + K u)_b of the physical transient, = "
          "M_ii u_b'' + m_is q'' + K_bb u_b (Craig-Bampton) to %.2e of %.4g",
          is->name, ni, err / big, big);
    CHECK(smax > 0.1 && rerr <= MP_IFORCE_RTOL * fmax(rbig, kbig),
          "%s: the K_bb u_b term is up to %.3g of a DOF's peak force (the "
          "rigid-body form M_ii R'' + m_is q'' alone is wrong per grid) but "
          "0 in the resultant (%.2e)", is->name, smax, rerr / rbig);
    free(q);
    free(qdd);
}

/* Job E: job C with the spacecraft truncated to its MP_TRUNC_S lowest
 * cantilevered modes (modes file and table cut; K and M whole), truncation
 * on: the bounds of gmss verify (paper ABS / ABS, the job's one case) at the
 * non-interface spacecraft DOFs against the peaks of the physical LV +
 * spacecraft with every mode (pa absolute accelerations, pd displacements
 * relative to the interface).  The corrections (phi_R R_i'' and
 * ||(DTM_static - sum_s phi_s m_si / omega_s^2) R_i''||) carry the cut
 * modes' quasi-static part only, so they are not bounds of the cut
 * modes' dynamics: measured min bound / physical, displacements 1.005
 * (n_i 15) and 0.898 (n_i 24), absolute accelerations 0.93 and 0.66; with
 * truncation off the displacement bounds are 0.08 of the physical peaks
 * (the cut modes carry ~90 % of the displacement).  The check: the
 * residual term lifts the displacement bound from below MP_TRUNC_OFF_MAX
 * to above MP_TRUNC_ON_MIN of the physical peak (the DTM_static of
 * several grids is wired and carries the cut modes' static part; a
 * wrong layout or sign leaves it near the "off" value). */
#define MP_TRUNC_S 8
#define MP_TRUNC_OFF_MAX 0.2
#define MP_TRUNC_ON_MIN 0.8
/* Session 13, job G: job E's cut spacecraft (MP_TRUNC_S modes) through the
 * modal-table route (sc_t.h5, a table with the m_si columns, M_ii and K_bb
 * tables; no K and M) with the LTM run of the multi-point interface
 * (sc_ltm.h5 of io/sample_mp_write: n_i static subcases, the displacements
 * under -(M [phi_R; I] e_a)_o by dense LU of K_oo) as [inputs]
 * spacecraft_ltm: DTM_static from the file instead of CHOLMOD on K and M.
 * Its displacement bounds must equal job E's at every spacecraft DOF (the
 * same correction from an independent solve; the modes are the same
 * cantilevered modes) and be >= MP_TRUNC_ON_MIN of the physical peaks pd
 * with every mode, as job E's. */
#define MP_LTM_RTOL 1e-7 /* dense LU vs CHOLMOD, 17-digit HDF5 */
/* The member rows of a verify CSV: bd / pk [2 k + c] for beam k (element
 * GM_MP_SC_EID(k)), c = AF, TRQ; NaN where absent.  Rows or -1. */
static int verify_members(const char *path, int nel, double *pk, double *bd)
{
    for (int k = 0; k < 2 * nel; k++)
        pk[k] = bd[k] = NAN;
    FILE *f = fopen(path, "r");
    if (!f)
        return -1;
    char line[1024], *fl[20];
    int nrow = 0;
    while (fgets(line, sizeof line, f)) {
        if (csv_fields(line, fl, 20) < 14 || strcmp(fl[7], "members") != 0)
            continue;
        int k = atoi(fl[9]) - GM_MP_SC_EID(0);
        int c = !strcmp(fl[11], "AF") ? 0 : !strcmp(fl[11], "TRQ") ? 1 : -1;
        if (k < 0 || k >= nel || c < 0)
            continue;
        pk[2 * k + c] = strtod(fl[13], NULL);
        bd[2 * k + c] = strtod(fl[12], NULL);
        nrow++;
    }
    fclose(f);
    return nrow;
}

/* Job H: job G with every mode (sc.h5, sc_a.csv): LTM_static from the
 * file = sum over all modes of C phi_s m_si / omega_s^2, so the member-load
 * correction is rounding (trunc_load_rel <= MP_LTM_ALL_REL), and verify's
 * exact member peaks (C phi_s q_s of the coupled transient) = the physical
 * member peaks relative to the interface motion, C (u - [I; phi_R] u_i)
 * (pm + 2 GM_MP_MAXEL; MP_TRAN_RTOL of the largest).  The physical total
 * C u(t) (pm) also has C phi_R u_i, the loads of the redundant interface's
 * own deformation, which the method's item lacks: printed.  Job G's member
 * bounds (8 modes, the LTM correction) against the physical all-mode
 * peaks, total and relative: printed and checked >= MP_LTM_MEMBER_MIN;
 * without the correction (truncation off) they are lower (printed). */
#define MP_LTM_ALL_REL 1e-9
#define MP_LTM_MEMBER_MIN 1.0
static void check_job_ltm_members(const char *exe, const char *dir,
                                  const iset *is, const frame *sc,
                                  const double *pm, double tl_g)
{
    int nel = sc->nel, rc =
        text_variant(dir, "job_g.ini", "ltm_h1.ini", "sc_t.h5", "sc.h5") ||
        text_variant(dir, "ltm_h1.ini", "ltm_h2.ini", "sc_tm.csv",
                     "sc_a.csv") ||
        text_variant(dir, "ltm_h2.ini", "job_h.ini", "basename = job_g",
                     "basename = job_h") ||
        text_variant(dir, "job_g.ini", "ltm_i1.ini", "truncation = on",
                     "truncation = off") ||
        text_variant(dir, "ltm_i1.ini", "job_i.ini", "basename = job_g",
                     "basename = job_i");
    CHECK(rc == 0 && nel == 16, "job H / I (%s): written (%d beams)",
          is->name, nel);
    if (rc || nel != 16)
        return;
    double big = 0;
    for (int j = 0; j < 2 * nel; j++)
        big = fmax(big, pm[j]);
    char args[1024], path[600];
    snprintf(args, sizeof args, "verify '%s/job_h.ini' --json", dir);
    char *js = NULL;
    int r = gmss_json(exe, args, &js);
    double tlm = json_num_after(js, "\"trunc_load_max\":"),
           tlr = json_num_after(js, "\"trunc_load_rel\":");
    int nblk = (int)json_num_after(js, "\"ltm_blocks\":");
    free(js);
    double pk[2 * GM_MP_MAXEL], bd[2 * GM_MP_MAXEL];
    snprintf(path, sizeof path, "%s/job_h_base_verify.csv", dir);
    int nh = r == 0 ? verify_members(path, nel, pk, bd) : -1;
    const double *pmr = pm + 2 * GM_MP_MAXEL;
    double dx = 0, dt = 0, bigr = 0;
    int wx = 0, miss = 0;
    for (int j = 0; j < 2 * nel; j++)
        bigr = fmax(bigr, pmr[j]);
    for (int j = 0; j < 2 * nel; j++) {
        if (isnan(pk[j])) {
            miss++;
            continue;
        }
        double d = fabs(pk[j] - pmr[j]) / bigr;
        if (d > dx)
            dx = d, wx = j;
        dt = fmax(dt, fabs(pk[j] - pm[j]) / big);
    }
    printf("# job H (%s, every mode, %s): trunc_load_max %.4g, rel %.3g; "
           "verify's member peaks vs the physical relative C (u - [I; "
           "phi_R] u_i): worst CROD %d %s %.9g vs %.9g (largest %.4g); vs "
           "the physical total C u: up to %.3g of the largest %.4g (the "
           "interface deformation's C phi_R u_i)\n", is->name,
           GM_MP_LTM_FILE, tlm, tlr, GM_MP_SC_EID(wx / 2),
           wx % 2 ? "TRQ" : "AF", pk[wx], pmr[wx], bigr, dt, big);
    CHECK(r == 0 && nblk == 1 && tlr >= 0 && tlr <= MP_LTM_ALL_REL &&
              nh == 2 * nel && miss == 0 && dx <= MP_TRAN_RTOL,
          "job H (%s, every mode): LTM_static from %s (1 CROD block) = the "
          "modal sum over all modes: member-load correction %.3g of the "
          "bound (<= %.0e); verify's %d exact member peaks = the physical "
          "relative C (u - [I; phi_R] u_i) to %.2e of the largest (<= %.0e)",
          is->name,
          GM_MP_LTM_FILE, tlr, MP_LTM_ALL_REL, nh, dx, MP_TRAN_RTOL);
    double rmin[2] = {1e300, 1e300}, rrel[2] = {1e300, 1e300},
           tl[2] = {NAN, NAN};
    for (int pass = 0; pass < 2; pass++) {
        /* job G ran in check_job_ltm: its CSV and trunc_load_max */
        r = 0;
        tl[pass] = tl_g;
        if (pass) {
            snprintf(args, sizeof args, "verify '%s/job_i.ini' --json", dir);
            js = NULL;
            r = gmss_json(exe, args, &js);
            tl[pass] = json_num_after(js, "\"trunc_load_max\":");
            free(js);
        }
        snprintf(path, sizeof path, "%s/%s_base_verify.csv", dir,
                 pass ? "job_i" : "job_g");
        int nr = r == 0 ? verify_members(path, nel, pk, bd) : -1;
        for (int j = 0; nr > 0 && j < 2 * nel; j++) {
            if (!isnan(bd[j]) && pm[j] > MP_TRAN_RTOL * big)
                rmin[pass] = fmin(rmin[pass], bd[j] / pm[j]);
            if (!isnan(bd[j]) && pmr[j] > MP_TRAN_RTOL * bigr)
                rrel[pass] = fmin(rrel[pass], bd[j] / pmr[j]);
        }
    }
    printf("# job G / I (%s, %d modes): member bounds / physical all-mode "
           "peaks (total C u; relative): min %.4g, %.4g with the LTM "
           "correction (trunc_load_max %.4g); %.4g, %.4g without\n",
           is->name, MP_TRUNC_S, rmin[0], rrel[0], tl[0], rmin[1], rrel[1]);
    /* job K: job E (K and M, 8 modes) with the LTM run too: the K/M
       DTM_static is replaced by the file's (it leaked before session 13's
       fix: LeakSanitizer in the ASan run), the member correction is job
       G's (same file, m_si from K/M instead of the table) */
    {
        int wk = text_variant(dir, "job_e.ini", "ltm_k1.ini",
                              "spacecraft_m = sc_m.op4\n",
                              "spacecraft_m = sc_m.op4\nspacecraft_ltm = "
                              GM_MP_LTM_FILE "\n") ||
                 text_variant(dir, "ltm_k1.ini", "job_k.ini",
                              "basename = job_e", "basename = job_k");
        snprintf(args, sizeof args, "run '%s/job_k.ini' --json", dir);
        js = NULL;
        int rk = wk ? -2 : gmss_json(exe, args, &js);
        double tk = json_num_after(js, "\"trunc_load_max\":");
        int phk = js && strstr(js, "\"phi_R\":\"K/M\"") != NULL;
        free(js);
        CHECK(rk == 0 && phk && fabs(tk - tl[0]) <= MP_LTM_RTOL * tl[0],
              "job K (%s): K and M + %s: exit %d, phi_R from K/M, member "
              "correction %.9g = job G's %.9g", is->name, GM_MP_LTM_FILE, rk,
              tk, tl[0]);
    }
    CHECK(tl[0] > 0 && rmin[0] >= MP_LTM_MEMBER_MIN &&
              rrel[0] >= MP_LTM_MEMBER_MIN && rmin[0] > rmin[1],
          "job G (%s, %d modes + %s): the member-load correction (max %.4g) "
          "lifts the member bounds / the physical all-mode peaks from %.4g "
          "(truncation off) to %.4g (>= %g)", is->name, MP_TRUNC_S,
          GM_MP_LTM_FILE, tl[0], rmin[1], rmin[0], MP_LTM_MEMBER_MIN);
}

static void check_job_ltm(const char *exe, const char *dir, const iset *is,
                          const frame *sc, const gm_cantilever *cs,
                          const double *pd, const double *pm)
{
    int St = MP_TRUNC_S, ni = is->ni;
    char (*nm)[GM_NAME_MAX] = calloc((size_t)ni + 4, sizeof *nm);
    double *row = calloc((size_t)(ni + 4) * St, sizeof *row);
    snprintf(nm[0], sizeof nm[0], "mode");
    snprintf(nm[1], sizeof nm[1], "freq_hz");
    snprintf(nm[2], sizeof nm[2], "zeta");
    snprintf(nm[3], sizeof nm[3], "genmass");
    for (int a = 0; a < ni; a++) {
        char dn[32];
        dof_name(is, a, dn, sizeof dn);
        snprintf(nm[4 + a], sizeof nm[4 + a], "m_%s", dn);
    }
    for (int k = 0; k < St; k++) {
        double *r = row + (size_t)(4 + ni) * k;
        r[0] = k + 1, r[1] = sqrt(cs->lambda[k]) / (2 * PI), r[2] = 0,
        r[3] = 1;
        for (int a = 0; a < ni; a++)
            r[4 + a] = cs->m_di[k + (size_t)cs->nmode * a];
    }
    int rc = put_table(dir, "sc_tm.csv", 4 + ni, St, nm, row) ||
             text_variant(dir, "job_e.ini", "ltm_g1.ini",
                          "spacecraft_k = sc_k.op4\n"
                          "spacecraft_m = sc_m.op4\n",
                          "spacecraft_rigid_mass = sc_mass.csv\n"
                          "spacecraft_boundary_stiffness = sc_kbb.csv\n"
                          "spacecraft_ltm = " GM_MP_LTM_FILE "\n") ||
             text_variant(dir, "ltm_g1.ini", "ltm_g2.ini", "sc_t.csv",
                          "sc_tm.csv") ||
             text_variant(dir, "ltm_g2.ini", "job_g.ini", "basename = job_e",
                          "basename = job_g");
    free(nm);
    free(row);
    CHECK(rc == 0, "job G (%s): the modal-table route with %s written",
          is->name, GM_MP_LTM_FILE);
    if (rc)
        return;
    char args[1024], path[600];
    snprintf(args, sizeof args, "verify '%s/job_g.ini' --json", dir);
    char *js = NULL;
    int r = gmss_json(exe, args, &js);
    int dtm = js && strstr(js, "\"dtm_static\":true") != NULL;
    double tdm = json_num_after(js, "\"trunc_disp_max\":"),
           tlg = json_num_after(js, "\"trunc_load_max\":");
    free(js);
    double pk[54], bg[54], be[54];
    snprintf(path, sizeof path, "%s/job_g_base_verify.csv", dir);
    int ng = r == 0 ? verify_peaks(path, "displacements", pk, bg) : -1;
    snprintf(path, sizeof path, "%s/job_e_base_verify.csv", dir);
    int ne = verify_peaks(path, "displacements", pk, be);
    double big = 0, dmax = 0, rmin = 1e300;
    int nc = 0, wj = 0;
    for (int j = 0; j < 54; j++)
        if (!isnan(be[j]))
            big = fmax(big, fabs(be[j]));
    for (int j = 0; j < 54; j++) {
        if (isnan(be[j]) != isnan(bg[j])) {
            dmax = INFINITY, wj = j;
            continue;
        }
        if (isnan(be[j]))
            continue;
        double d = fabs(bg[j] - be[j]) / big;
        if (d > dmax)
            dmax = d, wj = j;
        nc++;
        int isi = 0;
        for (int a = 0; a < ni; a++)
            isi |= is->sc_dof[a] == j;
        if (!isi && j >= 24 && pd[j] > 0)
            rmin = fmin(rmin, bg[j] / pd[j]);
    }
    printf("# job G (%s): DTM_static from %s: trunc_disp_max %.6g; "
           "displacement bounds vs job E (K/M): %d rows, worst %d_%s %.3e "
           "of the largest %.4g; min bound / physical (deck, top) %.4g\n",
           is->name, GM_MP_LTM_FILE, tdm, nc, sc_node_id(wj / 6),
           cnm[wj % 6], dmax, big, rmin);
    CHECK(r == 0 && dtm && tdm > 0 && ng > 0 && ne == ng && nc == ng &&
              dmax <= MP_LTM_RTOL && rmin >= MP_TRUNC_ON_MIN,
          "job G (%s, %d of %d modes, n_i %d): spacecraft_ltm of a "
          "multi-point interface gives DTM_static (summary dtm_static, "
          "trunc_disp_max %.4g); its %d displacement bounds = job E's from "
          "K and M to %.2e of the largest (<= %.0e), and >= %g of the "
          "physical all-mode peaks (min %.4g)", is->name, St, cs->nmode, ni,
          tdm, nc, dmax, MP_LTM_RTOL, MP_TRUNC_ON_MIN, rmin);
    check_job_ltm_members(exe, dir, is, sc, pm, r == 0 ? tlg : NAN);
}

static void check_job_trunc(const char *exe, const char *dir, const iset *is,
                            const frame *sc, const gm_cantilever *cs,
                            const double *pa, const double *pd,
                            const double *pm)
{
    int St = MP_TRUNC_S, ni = is->ni;
    int ids[9];
    for (int p = 0; p < 9; p++)
        ids[p] = sc_node_id(p);
    double *sh = calloc((size_t)St * 54, sizeof *sh);
    for (int k = 0; k < St; k++)
        for (int o = 0; o < cs->no; o++)
            sh[(size_t)k * 54 + cs->idof_o[o]] = cs->phi[o + (size_t)cs->no * k];
    char nm[4][GM_NAME_MAX] = {"mode", "freq_hz", "zeta", "genmass"};
    double row[4 * MP_TRUNC_S];
    for (int k = 0; k < St; k++) {
        row[4 * k] = k + 1;
        row[4 * k + 1] = sqrt(cs->lambda[k]) / (2 * PI);
        row[4 * k + 2] = 0;
        row[4 * k + 3] = 1;
    }
    int rc = put_modes(dir, "sc_t.h5", St, cs->lambda, 9, ids, sh, sc) ||
             put_table(dir, "sc_t.csv", 4, St, nm, row) ||
             text_variant(dir, "job_c.ini", "km_t4.ini", "sc.h5", "sc_t.h5") ||
             text_variant(dir, "km_t4.ini", "km_t5.ini", "sc_a.csv",
                          "sc_t.csv") ||
             /* the paper ABS / ABS rules the check was measured with
                and the base-drive floor on (session 11's defaults, RSS over
                spacecraft modes and no base floor, give displacements 0.49
                / 0.37 of the physical peaks: a cut spacecraft is not
                bounded either way, doc/recovery.md) */
             text_variant(dir, "km_t5.ini", "km_t6.ini", "truncation = on",
                          "truncation = on\ncombine_lv = abs\n"
                          "combine_sc = abs\nbase_floor = on") ||
             text_variant(dir, "km_t6.ini", "job_e.ini", "basename = job_c",
                          "basename = job_e") ||
             text_variant(dir, "job_e.ini", "job_f.ini", "truncation = on",
                          "truncation = off") ||
             text_variant(dir, "job_f.ini", "job_f2.ini", "basename = job_e",
                          "basename = job_f");
    free(sh);
    CHECK(rc == 0, "job E: the spacecraft cut to %d of %d modes written", St,
          cs->nmode);
    if (rc)
        return;
    double rmin[2][2] = {{1e300, 1e300}, {1e300, 1e300}},
           rres[2] = {1e300, 1e300};
    int nres[2] = {0, 0};
    for (int pass = 0; pass < 2; pass++) {
        char args[1024], path[600];
        snprintf(args, sizeof args, "verify '%s/%s' --json", dir,
                 pass ? "job_f2.ini" : "job_e.ini");
        char *js = NULL;
        int r = gmss_json(exe, args, &js);
        free(js);
        snprintf(path, sizeof path, "%s/%s_base_verify.csv", dir,
                 pass ? "job_f" : "job_e");
        double pk[54], ba[54], bd[54];
        int na = r == 0 ? verify_peaks(path, "accelerations", pk, ba) : -1;
        int nd = r == 0 ? verify_peaks(path, "displacements", pk, bd) : -1;
        CHECK(r == 0 && na > 0 && nd > 0, "job %s (%d modes, truncation "
              "%s): gmss verify exit %d, %d / %d rows", pass ? "F" : "E", St,
              pass ? "off" : "on", r, na, nd);
        /* issue 17: the resultant interface force of the cut spacecraft
           against the physical one with every mode (job A's model) */
        FILE *f = r == 0 ? fopen(path, "r") : NULL;
        char line[1024], *fl[20];
        while (f && fgets(line, sizeof line, f)) {
            if (csv_fields(line, fl, 20) < 15 ||
                strcmp(fl[7], "interface_force") != 0)
                continue;
            for (int c = 0; c < 6; c++)
                if (!strcmp(fl[11], cnm[c]) && mp_phys_res[c] > 0) {
                    rres[pass] = fmin(rres[pass],
                                      strtod(fl[12], NULL) / mp_phys_res[c]);
                    nres[pass]++;
                }
        }
        if (f)
            fclose(f);
        for (int j = 0; j < 54; j++) {
            int isi = 0;
            for (int a = 0; a < ni; a++)
                isi |= is->sc_dof[a] == j;
            if (isi || j < 24) /* the interface grids' nodes */
                continue;
            if (!isnan(ba[j]) && pa[j] > 0)
                rmin[pass][0] = fmin(rmin[pass][0], ba[j] / pa[j]);
            if (!isnan(bd[j]) && pd[j] > 0)
                rmin[pass][1] = fmin(rmin[pass][1], bd[j] / pd[j]);
        }
    }
    printf("# %s, spacecraft cut to %d modes, paper ABS/ABS bound / "
           "physical peak at the deck and top grids: truncation on: "
           "absolute accelerations >= %.4g, displacements >= %.4g; off "
           "(relative accelerations, no residual): %.4g, %.4g\n", is->name,
           St, rmin[0][0], rmin[0][1], rmin[1][0], rmin[1][1]);
    CHECK(rmin[0][1] >= MP_TRUNC_ON_MIN && rmin[1][1] <= MP_TRUNC_OFF_MAX,
          "job E (%s, %d of %d modes): the displacement bounds at the deck "
          "and top grids / the physical peaks with every mode: min %.4g "
          "with the DTM_static residual (>= %g), %.4g without (<= %g); not "
          "bounds of a cut spacecraft (doc/recovery.md)", is->name, St,
          cs->nmode, rmin[0][1], MP_TRUNC_ON_MIN, rmin[1][1],
          MP_TRUNC_OFF_MAX);
    /* the residual-mass part ||T^T M_res Rdd|| carries the cut modes'
       mass (M_res = M_ii - sum of the 8 kept modes' m_is m_si), with or
       without truncation corrections */
    CHECK(nres[0] == 6 && nres[1] == 6 && rres[0] >= 1 && rres[1] >= 1,
          "job E / F (%s, %d of %d modes): the resultant interface force "
          "and moment bounds (paper ABS/ABS) / the physical resultant peaks "
          "with every mode: min %.4g (truncation on), %.4g (off)", is->name,
          St, cs->nmode, rres[0], rres[1]);
    check_job_ltm(exe, dir, is, sc, cs, pd, pm);
}

static void check_job_km(const char *exe, const char *dir, const iset *is,
                         const frame *lv, const frame *sc,
                         const gm_cantilever *cs, int nt, double dt)
{
    int ni = is->ni, n = sc->n;
    char path[600], args[1024];
    /* the new spacecraft's own K and M, OP4 (no DOF labels: rows = the
       points of sc.h5 in order, T1..R3 each) */
    fx_op4_matrix mk[1] = {{"KAA", n, n, 6, sc->K}};
    fx_op4_matrix mm[1] = {{"MAA", n, n, 6, sc->M}};
    fx_op4_opts oo = {1, 0, 0, 2, FX_OP4_NONBIGMAT};
    char pk_[600], pm_[600];
    snprintf(pk_, sizeof pk_, "%s/sc_k.op4", dir);
    snprintf(pm_, sizeof pm_, "%s/sc_m.op4", dir);
    int rc = fx_op4_write(pk_, mk, 1, &oo) || fx_op4_write(pm_, mm, 1, &oo);
    /* job D: job A + K and M, the tables kept (compared); job C: job A
       with K and M instead of sc_mass.csv / sc_kbb.csv, truncation on */
    static const char kmlines[] = "spacecraft_k = sc_k.op4\n"
                                  "spacecraft_m = sc_m.op4\n";
    char withkm[256];
    snprintf(withkm, sizeof withkm, "spacecraft_boundary_stiffness = "
             "sc_kbb.csv\n%s", kmlines);
    rc = rc || text_variant(dir, "job_a.ini", "km_t1.ini",
                            "spacecraft_boundary_stiffness = sc_kbb.csv\n",
                            withkm) ||
         text_variant(dir, "km_t1.ini", "job_d.ini", "basename = job_a",
                      "basename = job_d") ||
         text_variant(dir, "job_a.ini", "km_t2.ini",
                      "spacecraft_rigid_mass = sc_mass.csv\n"
                      "spacecraft_boundary_stiffness = sc_kbb.csv\n",
                      kmlines) ||
         text_variant(dir, "km_t2.ini", "km_t3.ini", "truncation = off",
                      "truncation = on") ||
         text_variant(dir, "km_t3.ini", "job_c.ini", "basename = job_a",
                      "basename = job_c");
    CHECK(rc == 0, "K/M jobs: sc_k.op4, sc_m.op4 (%d DOFs), job_c.ini and "
          "job_d.ini written", n);
    if (rc)
        return;
    char *js = NULL;
    /* gmss recover loads the spacecraft too (m0 = spacecraft): the
       cheapest command that shows the comparison */
    snprintf(args, sizeof args, "recover '%s/job_d.ini' --json", dir);
    rc = gmss_json(exe, args, &js);
    double rM = json_num_after(js, "\"M_ii_vs_table\":"),
           rm = json_num_after(js, "\"m_si_vs_table\":"),
           rK = json_num_after(js, "\"K_bb_vs_table\":");
    CHECK(rc == 0 && strstr(js, "\"m_si_from\":\"K/M\"") && rM >= 0 &&
              rM <= MP_KM_TAB_RTOL && rm >= 0 && rm <= MP_KM_TAB_RTOL &&
              rK >= 0 && rK <= MP_KM_TAB_RTOL,
          "job D (n_i %d): M_ii, m_si, K_bb from K and M = the tables of "
          "the dense cantilever to %.2e, %.2e, %.2e (<= %.0e; exit %d)", ni,
          rM, rm, rK, MP_KM_TAB_RTOL, rc);
    free(js);
    js = NULL;
    snprintf(args, sizeof args, "verify '%s/job_c.ini' --json", dir);
    rc = gmss_json(exe, args, &js);
    CHECK(rc == 0 && js && strstr(js, "\"phi_R\":\"K/M\""), "job C: gmss "
          "verify from K and M alone (no M_ii / K_bb tables), truncation "
          "on, phi_R from K/M: exit %d", rc);
    double pj[RUN_JOB_MAXNI];
    int npk = rc == 0 ? json_nums(strstr(js, "\"verify\":{"),
                                  "interface_accel_peak", pj, RUN_JOB_MAXNI)
                      : -1;
    free(js);
    double vacc[54], vdis[54];
    snprintf(path, sizeof path, "%s/job_c_base_verify.csv", dir);
    int na = rc == 0 ? verify_peaks(path, "accelerations", vacc, NULL) : -1;
    int nd = rc == 0 ? verify_peaks(path, "displacements", vdis, NULL) : -1;
    CHECK(npk == ni && na > 0 && nd > 0, "job C: %d interface peaks, %d "
          "acceleration and %d displacement rows in %s", npk, na, nd, path);
    if (npk != ni || na <= 0 || nd <= 0)
        return;
    /* physical LV + spacecraft, undamped, every mode: absolute
       accelerations and displacements relative to the interface motion,
       u_o - phi_R u_i (phi_R of the dense cantilever), at the 54 DOFs */
    double *Kp = NULL, *Mp = NULL;
    int maps[54];
    int np = couple(lv, sc, is, &Kp, &Mp, maps), nl = lv->n;
    double *lp = malloc(sizeof(double) * np);
    double *pp = malloc(sizeof(double) * (size_t)np * np);
    double *udd = calloc((size_t)n * nt, sizeof *udd);
    double *u = calloc((size_t)n * nt, sizeof *u);
    double *f = malloc(sizeof(double) * np), *fm = malloc(sizeof(double) * nt),
           *am = malloc(sizeof(double) * nt), *xm = malloc(sizeof(double) * nt);
    gm_err e = {0};
    if (eigen(np, Kp, Mp, lp, pp) == 0) {
        for (int m = 0; m < np; m++) {
            double w = sqrt(fmax(lp[m], 0));
            if (w < GM_RECOVER_RIGID_OMEGA)
                w = 0;
            for (int k = 0; k < nt; k++) {
                gm_mp_base_force(k * dt, np, f);
                double s = 0;
                for (int j = 0; j < nl; j++)
                    s += pp[j + (size_t)np * m] * f[j];
                fm[k] = s;
            }
            recover_sdof_ramp(w, 0, dt, nt, fm, 0, 0, xm, NULL, am, &e);
            for (int k = 0; k < nt; k++)
                for (int j = 0; j < n; j++) {
                    double ph = pp[maps[j] + (size_t)np * m];
                    udd[j + (size_t)n * k] += ph * am[k];
                    u[j + (size_t)n * k] += ph * xm[k];
                }
        }
        double pa[54] = {0}, pd[54] = {0}, biga = 0, bigd = 0;
        for (int k = 0; k < nt; k++) {
            const double *uk = u + (size_t)n * k;
            for (int j = 0; j < n; j++) {
                pa[j] = fmax(pa[j], fabs(udd[j + (size_t)n * k]));
                double rel = 0; /* interface DOFs: 0 */
                for (int o = 0; o < cs->no; o++)
                    if (cs->idof_o[o] == j) {
                        rel = uk[j];
                        for (int a = 0; a < ni; a++)
                            rel -= cs->phi_R[o + (size_t)cs->no * a] *
                                   uk[is->sc_dof[a]];
                    }
                pd[j] = fmax(pd[j], fabs(rel));
            }
        }
        for (int j = 0; j < n; j++)
            biga = fmax(biga, pa[j]), bigd = fmax(bigd, pd[j]);
        /* session 13: the beams' CROD forces C u(t) of the physical
           solution (gm_mp_rod_forces), peaks over time */
        double pm[4 * GM_MP_MAXEL] = {0}, fe[2 * GM_MP_MAXEL], ur[54];
        for (int k = 0; k < nt; k++) {
            const double *uk = u + (size_t)n * k;
            gm_mp_rod_forces(sc, uk, fe);
            for (int j = 0; j < 2 * sc->nel; j++)
                pm[j] = fmax(pm[j], fabs(fe[j]));
            /* relative to the interface motion, u - [I; phi_R] u_i: the
               item the method bounds (sum_s C phi_s q_s) */
            memset(ur, 0, sizeof ur);
            for (int o = 0; o < cs->no; o++) {
                int j = cs->idof_o[o];
                ur[j] = uk[j];
                for (int a = 0; a < ni; a++)
                    ur[j] -= cs->phi_R[o + (size_t)cs->no * a] *
                             uk[is->sc_dof[a]];
            }
            gm_mp_rod_forces(sc, ur, fe);
            for (int j = 0; j < 2 * sc->nel; j++)
                pm[2 * GM_MP_MAXEL + j] =
                    fmax(pm[2 * GM_MP_MAXEL + j], fabs(fe[j]));
        }
        double qa = 0, qd = 0;
        int wa = 0, wd = 0, miss = 0;
        for (int j = 0; j < n; j++) {
            /* the interface DOFs' relative displacements are 0: no rows */
            int isi = 0;
            for (int a = 0; a < ni; a++)
                isi |= is->sc_dof[a] == j;
            if (isnan(vacc[j]) || (isnan(vdis[j]) && !isi)) {
                miss++;
                continue;
            }
            double da = fabs(vacc[j] - pa[j]) / (MP_TRAN_RTOL * biga),
                   dd = isi && isnan(vdis[j])
                            ? 0
                            : fabs(vdis[j] - pd[j]) / (MP_TRAN_RTOL * bigd);
            if (da > qa)
                qa = da, wa = j;
            if (dd > qd)
                qd = dd, wd = j;
        }
        printf("# job C: absolute accelerations worst %d_%s %.9g vs %.9g "
               "(largest %.4g); relative displacements worst %d_%s %.9g vs "
               "%.9g (largest %.4g)\n", sc_node_id(wa / 6), cnm[wa % 6],
               vacc[wa], pa[wa], biga, sc_node_id(wd / 6), cnm[wd % 6],
               vdis[wd], pd[wd], bigd);
        CHECK(miss == 0 && qa <= 1, "job C: gmss verify's absolute grid "
              "accelerations phi_R Psi Q'' + phi_s q_s'' (phi_R from K and "
              "M at every point) = the physical LV + spacecraft at the 54 "
              "DOFs of 9 grids: worst %d_%s off %.2e of the largest %.4g "
              "(<= %.0e; %d missing)", sc_node_id(wa / 6), cnm[wa % 6],
              qa * MP_TRAN_RTOL, biga, MP_TRAN_RTOL, miss);
        CHECK(miss == 0 && qd <= 1, "job C: its relative displacements "
              "(DTM_static from K and M; every mode kept, so the residual "
              "term is 0) = the physical u_o - phi_R u_i: worst %d_%s off "
              "%.2e of the largest %.4g (<= %.0e)", sc_node_id(wd / 6),
              cnm[wd % 6], qd * MP_TRAN_RTOL, bigd, MP_TRAN_RTOL);
        iface_force_check(is, sc, cs, nt, u, udd);
        check_job_trunc(exe, dir, is, sc, cs, pa, pd, pm);
    } else {
        CHECK(0, "job C: physical coupled eigen-solution");
    }
    free(Kp);
    free(Mp);
    free(lp);
    free(pp);
    free(udd);
    free(u);
    free(f);
    free(fm);
    free(am);
    free(xm);
}

/* Session 13 (issue 17): the new spacecraft as a Craig-Bampton model with
 * the multi-point b-set, its physical K and M reduced by T = [I 0; phi_R
 * Phi] (b-set = the n_i interface DOFs, q-set = every fixed-interface
 * mode of the dense cantilever: the reduction is exact), MUG1 = T at the
 * 54 DOFs, MEF1 = C T (the CROD forces of each column), written as OP4
 * with CSV row labels.  Job CB = job C (K/M route, truncation on) with the
 * CB keys instead of sc.h5 + K/M: the same problem through another route,
 * so Q_s of every case and the member, displacement and acceleration
 * bounds must agree to rounding of the reduction (MP_CB_RTOL of each
 * quantity's largest).  Then a b-set whose rows are not the interface DOFs
 * in order, and one row short, refused naming the matrix and the DOF. */
#define MP_CB_RTOL 1e-8
#define MP_CB_SPOINT 9000001
static int gmss_stderr(const char *exe, const char *args, char *buf,
                       size_t cap);
static int cb_write_labels(const char *path, const char *text)
{
    FILE *f = fopen(path, "w");
    if (!f)
        return -1;
    int bad = fputs(text, f) < 0;
    return fclose(f) != 0 || bad ? -1 : 0;
}

static int cb_verify(const char *exe, const char *dir, const char *job,
                     double *Q, int cap, int *nq)
{
    char args[1024], *js = NULL;
    snprintf(args, sizeof args, "verify '%s/%s' --json", dir, job);
    int rc = gmss_json(exe, args, &js);
    *nq = 0;
    const char *p = rc == 0 && js ? strstr(js, "\"cases\":[") : NULL;
    while (p && *nq < cap) {
        const char *qp = strstr(p, "\"Q_s\":[");
        if (!qp)
            break;
        int k = json_nums(qp, "Q_s", Q + *nq, cap - *nq);
        if (k <= 0)
            break;
        *nq += k;
        p = qp + 6;
    }
    if (rc == 0 && js && !strstr(js, "\"m_si_from\":\"Craig-Bampton\"") &&
        strstr(job, "cb"))
        rc = -2;
    free(js);
    return rc;
}

static double cb_rel(const double *a, const double *b, int n, int *nan_)
{
    double d = 0, big = 0;
    *nan_ = 0;
    for (int k = 0; k < n; k++) {
        if (isnan(a[k]) != isnan(b[k]))
            (*nan_)++;
        if (isnan(a[k]) || isnan(b[k]))
            continue;
        d = fmax(d, fabs(a[k] - b[k]));
        big = fmax(big, fabs(b[k]));
    }
    return big > 0 ? d / big : (d > 0 ? INFINITY : 0);
}

/* The interface_force rows of a verify CSV: bound and exact peak, in file
 * order; the count or -1. */
static int cb_iface_rows(const char *path, double *bd, double *pk, int cap)
{
    FILE *f = fopen(path, "r");
    if (!f)
        return -1;
    char line[1024], *fl[20];
    int n = 0;
    while (fgets(line, sizeof line, f) && n < cap) {
        if (csv_fields(line, fl, 20) < 14 ||
            strcmp(fl[7], "interface_force") != 0)
            continue;
        bd[n] = strtod(fl[12], NULL);
        pk[n++] = strtod(fl[13], NULL);
    }
    fclose(f);
    return n;
}

static void check_job_cb(const char *exe, const char *dir, const iset *is,
                         const frame *sc, const gm_cantilever *cs,
                         int with_errors)
{
    int ni = is->ni, n = sc->n, S = cs->nmode, no = cs->no, nc = ni + S;
    int nel = sc->nel;
    CHECK(S == no && n == 54, "CB: every fixed-interface mode kept (%d of "
          "%d o-set DOFs)", S, no);
    if (S != no || n != 54)
        return;
    double *T = calloc((size_t)n * nc, sizeof *T);
    double *A = calloc((size_t)n * nc, sizeof *A);
    double *Kc = calloc((size_t)nc * nc, sizeof *Kc);
    double *Mc = calloc((size_t)nc * nc, sizeof *Mc);
    double *F = calloc((size_t)2 * nel * nc + 1, sizeof *F);
    char *lab = malloc(64 * (size_t)(n + 2 * nel) + 64);
    int rc = !T || !A || !Kc || !Mc || !F || !lab;
    for (int a = 0; !rc && a < ni; a++) {
        T[is->sc_dof[a] + (size_t)n * a] = 1;
        for (int o = 0; o < no; o++)
            T[cs->idof_o[o] + (size_t)n * a] = cs->phi_R[o + (size_t)no * a];
    }
    for (int k = 0; !rc && k < S; k++)
        for (int o = 0; o < no; o++)
            T[cs->idof_o[o] + (size_t)n * (ni + k)] =
                cs->phi[o + (size_t)no * k];
    /* K_cb = T' K T, M_cb = T' M T (symmetrised: both triangles stored) */
    for (int pass = 0; !rc && pass < 2; pass++) {
        const double *P = pass ? sc->M : sc->K;
        double *out = pass ? Mc : Kc;
        for (int j = 0; j < nc; j++)
            for (int r = 0; r < n; r++) {
                double v = 0;
                for (int q = 0; q < n; q++)
                    v += P[r + (size_t)n * q] * T[q + (size_t)n * j];
                A[r + (size_t)n * j] = v;
            }
        for (int j = 0; j < nc; j++)
            for (int i = 0; i < nc; i++) {
                double v = 0;
                for (int r = 0; r < n; r++)
                    v += T[r + (size_t)n * i] * A[r + (size_t)n * j];
                out[i + (size_t)nc * j] = v;
            }
        for (int j = 0; j < nc; j++)
            for (int i = 0; i < j; i++) {
                double v = 0.5 * (out[i + (size_t)nc * j] +
                                  out[j + (size_t)nc * i]);
                out[i + (size_t)nc * j] = out[j + (size_t)nc * i] = v;
            }
    }
    for (int j = 0; !rc && j < nc; j++)
        gm_mp_rod_forces(sc, T + (size_t)n * j, F + (size_t)2 * nel * j);
    char pk[600], pm[600], pd[600], pf[600], pdl[600], pfl[600];
    snprintf(pk, sizeof pk, "%s/cb_k.op4", dir);
    snprintf(pm, sizeof pm, "%s/cb_m.op4", dir);
    snprintf(pd, sizeof pd, "%s/cb_mug1.op4", dir);
    snprintf(pf, sizeof pf, "%s/cb_mef1.op4", dir);
    snprintf(pdl, sizeof pdl, "%s/cb_mug1.csv", dir);
    snprintf(pfl, sizeof pfl, "%s/cb_mef1.csv", dir);
    fx_op4_opts oo = {1, 0, 0, 2, FX_OP4_DENSE};
    fx_op4_matrix mk[1] = {{"KAA", nc, nc, 6, Kc}};
    fx_op4_matrix mm[1] = {{"MAA", nc, nc, 6, Mc}};
    fx_op4_matrix md[1] = {{"MUG1", n, nc, 2, T}};
    fx_op4_matrix mf[1] = {{"MEF1", 2 * nel, nc, 2, F}};
    rc = rc || fx_op4_write(pk, mk, 1, &oo) || fx_op4_write(pm, mm, 1, &oo) ||
         fx_op4_write(pd, md, 1, &oo) || fx_op4_write(pf, mf, 1, &oo);
    if (!rc) {
        size_t l = (size_t)sprintf(lab, "grid,component\n");
        for (int r = 0; r < n; r++)
            l += (size_t)sprintf(lab + l, "%d,%d\n", sc_node_id(r / 6),
                                 r % 6 + 1);
        rc = cb_write_labels(pdl, lab);
        l = (size_t)sprintf(lab, "element,type,component\n");
        for (int k = 0; k < 2 * nel; k++)
            l += (size_t)sprintf(lab + l, "%d,CROD,%s\n",
                                 GM_MP_SC_EID(k / 2), k % 2 ? "TRQ" : "AF");
        rc = rc || cb_write_labels(pfl, lab);
    }
    /* the same K and M as labelled DMIG (free field, every digit): b-set
       rows the interface DOFs (grid, component), the q-set SPOINTs
       MP_CB_SPOINT + k; the reader's a-set order (grid, component
       ascending) is the OP4's.  bad: the last b-set row relabelled as grid
       150 T1 (same position in that order) */
    char pp[600], pbad[600];
    snprintf(pp, sizeof pp, "%s/cb.pch", dir);
    snprintf(pbad, sizeof pbad, "%s/cb_bad.pch", dir);
    for (int pass = 0; !rc && with_errors && pass < 2; pass++) {
        size_t cap = (size_t)nc * (nc + 1) / 2;
        int *ij = malloc(sizeof(int) * 4 * cap * 2 + 1);
        double *va = malloc(sizeof(double) * cap * 2 + 1);
        rc = !ij || !va;
        int gid[6 * GM_MP_MAXNI + 64], cid[6 * GM_MP_MAXNI + 64];
        for (int a = 0; a < nc; a++) {
            gid[a] = a < ni ? 101 + is->sc_dof[a] / 6 : MP_CB_SPOINT + a - ni;
            cid[a] = a < ni ? is->sc_dof[a] % 6 + 1 : 0;
        }
        if (pass) /* grid 150 T1: after 104, before the SPOINTs */
            gid[ni - 1] = 150, cid[ni - 1] = 1;
        fx_dmig d[2];
        for (int w = 0; !rc && w < 2; w++) {
            const double *P = w ? Mc : Kc;
            int t = 0, *g = ij + (size_t)4 * cap * w;
            double *v = va + cap * w;
            for (int j = 0; j < nc; j++)
                for (int i = 0; i <= j; i++) /* upper triangle, mirrored */
                    if (P[i + (size_t)nc * j] != 0 || i == j) {
                        g[t] = gid[j], g[cap + t] = cid[j];
                        g[2 * cap + t] = gid[i], g[3 * cap + t] = cid[i];
                        v[t++] = P[i + (size_t)nc * j];
                    }
            d[w] = (fx_dmig){w ? "MAA" : "KAA", 6, 2, FX_DMIG_FREE, t, g,
                             g + cap, g + 2 * cap, g + 3 * cap, v};
        }
        rc = rc || fx_punch_write(pass ? pbad : pp, NULL, 0, d, 2);
        free(ij);
        free(va);
    }
    char cbk[1024];
    snprintf(cbk, sizeof cbk,
             "spacecraft_cb_k = cb_k.op4\nspacecraft_cb_m = cb_m.op4\n"
             "spacecraft_cb_bset = 1-%d\n"
             "spacecraft_otm_disp = cb_mug1.op4\n"
             "spacecraft_otm_disp_rows = cb_mug1.csv\n"
             "spacecraft_otm_force = cb_mef1.op4\n"
             "spacecraft_otm_force_rows = cb_mef1.csv\n"
             "spacecraft_cb_geometry = sc.h5\n", ni);
    rc = rc ||
         text_variant(dir, "job_c.ini", "cb_t1.ini", "spacecraft_modes = "
                      "sc.h5\n", "") ||
         text_variant(dir, "cb_t1.ini", "cb_t2.ini",
                      "spacecraft_k = sc_k.op4\nspacecraft_m = sc_m.op4\n",
                      cbk) ||
         text_variant(dir, "cb_t2.ini", "job_cb.ini", "basename = job_c",
                      "basename = job_cb");
    free(T);
    free(A);
    free(Kc);
    free(Mc);
    free(F);
    free(lab);
    CHECK(rc == 0, "CB (n_i %d): K, M (%d x %d), MUG1 (%d x %d), MEF1 (%d x "
          "%d) OP4 + row labels, job_cb.ini written", ni, nc, nc, n, nc,
          2 * nel, nc);
    if (rc)
        return;
    /* job C's run is check_job_km's; its verify again for the Q_s */
    static double Qc[4096], Qb[4096];
    int nqc = 0, nqb = 0;
    int r1 = cb_verify(exe, dir, "job_c.ini", Qc, 4096, &nqc);
    int r2 = cb_verify(exe, dir, "job_cb.ini", Qb, 4096, &nqb);
    int qn = 0;
    double rq = nqc == nqb ? cb_rel(Qb, Qc, nqc, &qn) : INFINITY;
    CHECK(r1 == 0 && r2 == 0 && nqc > 0 && nqc == nqb && qn == 0 &&
              rq <= MP_CB_RTOL,
          "job CB (n_i %d): gmss verify through the Craig-Bampton route "
          "(exit %d, m_si from the CB matrices) = job C through K/M (exit "
          "%d): %d Q_s of every case within %.2e of the largest (<= %.0e)",
          ni, r2, r1, nqb, rq, MP_CB_RTOL);
    char path[600];
    static const char *const kind[2] = {"accelerations", "displacements"};
    for (int q = 0; q < 2; q++) {
        double pc[54], bc[54], pb[54], bb[54];
        snprintf(path, sizeof path, "%s/job_c_base_verify.csv", dir);
        int na = verify_peaks(path, kind[q], pc, bc);
        snprintf(path, sizeof path, "%s/job_cb_base_verify.csv", dir);
        int nb = verify_peaks(path, kind[q], pb, bb);
        int n1 = 0, n2 = 0;
        double rb = cb_rel(bb, bc, 54, &n1), rp = cb_rel(pb, pc, 54, &n2);
        CHECK(na > 0 && na == nb && n1 == 0 && n2 == 0 && rb <= MP_CB_RTOL &&
                  rp <= MP_TRAN_RTOL,
              "job CB: %d grid %s bounds within %.2e (<= %.0e), verify's "
              "exact peaks within %.2e (<= %.0e, the transient's rounding) "
              "of job C's largest (%d rows)", nb, kind[q], rb, MP_CB_RTOL, rp,
              MP_TRAN_RTOL, na);
    }
    double pc[4 * GM_MP_MAXEL], bc[4 * GM_MP_MAXEL], pb[4 * GM_MP_MAXEL],
        bb[4 * GM_MP_MAXEL];
    snprintf(path, sizeof path, "%s/job_c_base_verify.csv", dir);
    int ma = verify_members(path, nel, pc, bc);
    snprintf(path, sizeof path, "%s/job_cb_base_verify.csv", dir);
    int mb = verify_members(path, nel, pb, bb);
    int n1 = 0, n2 = 0;
    double rb = cb_rel(bb, bc, 2 * nel, &n1), rp = cb_rel(pb, pc, 2 * nel, &n2);
    CHECK(ma > 0 && ma == mb && n1 == 0 && n2 == 0 && rb <= MP_CB_RTOL &&
              rp <= MP_TRAN_RTOL,
          "job CB: %d member bounds (CROD AF, TRQ from MEF1) within %.2e "
          "(<= %.0e), exact peaks within %.2e (<= %.0e) of job C's (%d "
          "rows)", mb, rb, MP_CB_RTOL, rp, MP_TRAN_RTOL, ma);
    /* the resultant interface force about G1 (spacecraft_cb_geometry =
       sc.h5: the grids' positions) */
    double fb1[64], fp1[64], fb2[64], fp2[64];
    snprintf(path, sizeof path, "%s/job_c_base_verify.csv", dir);
    int nf1 = cb_iface_rows(path, fb1, fp1, 64);
    snprintf(path, sizeof path, "%s/job_cb_base_verify.csv", dir);
    int nf2 = cb_iface_rows(path, fb2, fp2, 64);
    int n5 = 0, n6 = 0;
    double rf = nf1 == nf2 && nf1 > 0 ? cb_rel(fb2, fb1, nf1, &n5) : INFINITY;
    double rfp = nf1 == nf2 && nf1 > 0 ? cb_rel(fp2, fp1, nf1, &n6) : INFINITY;
    CHECK(nf1 > 0 && nf1 == nf2 && n5 == 0 && n6 == 0 && rf <= MP_CB_RTOL &&
              rfp <= MP_TRAN_RTOL,
          "job CB: %d resultant interface force bounds within %.2e (<= "
          "%.0e), exact peaks within %.2e (<= %.0e) of job C's (%d rows; "
          "grid geometry from spacecraft_cb_geometry)", nf2, rf, MP_CB_RTOL,
          rfp, MP_TRAN_RTOL, nf1);
    if (!with_errors)
        return;
    /* DMIG: the b-set from the labels (no row list) */
    char cbo[128], cbd[128];
    snprintf(cbo, sizeof cbo, "spacecraft_cb_k = cb_k.op4\nspacecraft_cb_m "
             "= cb_m.op4\nspacecraft_cb_bset = 1-%d\n", ni);
    snprintf(cbd, sizeof cbd, "spacecraft_cb_k = cb.pch\nspacecraft_cb_m = "
             "cb.pch\n");
    rc = text_variant(dir, "job_cb.ini", "cb_t3.ini", cbo, cbd) ||
         text_variant(dir, "cb_t3.ini", "job_cbd.ini", "basename = job_cb",
                      "basename = job_cbd");
    static double Qd[4096];
    int nqd = 0;
    int r3 = rc ? -1 : cb_verify(exe, dir, "job_cbd.ini", Qd, 4096, &nqd);
    double dq = nqd == nqb ? cb_rel(Qd, Qb, nqb, &qn) : INFINITY;
    double b1[54], p1[54], b2[54], p2[54];
    snprintf(path, sizeof path, "%s/job_cb_base_verify.csv", dir);
    int nd1 = verify_peaks(path, "displacements", p1, b1);
    snprintf(path, sizeof path, "%s/job_cbd_base_verify.csv", dir);
    int nd2 = verify_peaks(path, "displacements", p2, b2);
    double bm1[4 * GM_MP_MAXEL], pm1[4 * GM_MP_MAXEL], bm2[4 * GM_MP_MAXEL],
        pm2[4 * GM_MP_MAXEL];
    int nm2 = verify_members(path, nel, pm2, bm2);
    snprintf(path, sizeof path, "%s/job_cb_base_verify.csv", dir);
    int nm1 = verify_members(path, nel, pm1, bm1);
    int n3 = 0, n4 = 0;
    double dd = cb_rel(b2, b1, 54, &n3), dm = cb_rel(bm2, bm1, 2 * nel, &n4);
    CHECK(r3 == 0 && nqd == nqb && qn == 0 && dq <= MP_CB_RTOL &&
              nd1 > 0 && nd1 == nd2 && nm1 > 0 && nm1 == nm2 && n3 == 0 &&
              n4 == 0 && dd <= MP_CB_RTOL && dm <= MP_CB_RTOL,
          "job CBD: the same CB model as labelled DMIG (b-set from the "
          "labels, q-set SPOINTs) = the OP4 route: %d Q_s within %.2e, %d "
          "displacement bounds %.2e, %d member bounds %.2e (exit %d; <= "
          "%.0e)", nqd, dq, nd2, dd, nm2, dm, r3, MP_CB_RTOL);
    /* a labelled b-set row that is not an interface DOF */
    rc = text_variant(dir, "job_cbd.ini", "cb_bad0.ini", cbd,
                      "spacecraft_cb_k = cb_bad.pch\n"
                      "spacecraft_cb_m = cb_bad.pch\n");
    char msg0[4096], want0[128];
    snprintf(path, sizeof path, "run '%s/cb_bad0.ini'", dir);
    int st0 = rc ? -1 : gmss_stderr(exe, path, msg0, sizeof msg0);
    snprintf(want0, sizeof want0, "b-set row %d (matrix row %d) is grid 150 "
             "component 1, not an interface DOF", ni, ni);
    CHECK(st0 != 0 && strstr(msg0, "cb_bad.pch") && strstr(msg0, "KAA") &&
              strstr(msg0, want0),
          "CB DMIG: a b-set row labelled grid 150 T1 refused (exit %d), "
          "naming the matrix and the row: %.300s", st0, msg0);
    /* a b-set in the wrong order: rows 1 and 2 swapped (still CB form) */
    char bad[64], old[64], msg[4096];
    snprintf(old, sizeof old, "spacecraft_cb_bset = 1-%d\n", ni);
    snprintf(bad, sizeof bad, "spacecraft_cb_bset = 2,1,3-%d\n", ni);
    rc = text_variant(dir, "job_cb.ini", "cb_bad1.ini", old, bad);
    snprintf(path, sizeof path, "run '%s/cb_bad1.ini'", dir);
    int st = rc ? -1 : gmss_stderr(exe, path, msg, sizeof msg);
    CHECK(st != 0 && strstr(msg, "cb_mug1.op4") && strstr(msg, "MUG1") &&
              strstr(msg, "interface DOF 1 of") && strstr(msg, "101_T1") &&
              strstr(msg, "not the interface DOFs"),
          "CB: b-set rows 2,1,... (not the interface DOFs in order) refused "
          "(exit %d), naming MUG1 and the DOF: %.300s", st, msg);
    /* one row short: the last interface DOF is in the q-set */
    snprintf(bad, sizeof bad, "spacecraft_cb_bset = 1-%d\n", ni - 1);
    rc = text_variant(dir, "job_cb.ini", "cb_bad2.ini", old, bad);
    snprintf(path, sizeof path, "run '%s/cb_bad2.ini'", dir);
    st = rc ? -1 : gmss_stderr(exe, path, msg, sizeof msg);
    char want[48];
    snprintf(want, sizeof want, ", %d) = ", ni); /* K(r, n_i): the DOF */
    CHECK(st != 0 && strstr(msg, "cb_k.op4") && strstr(msg, want) &&
              strstr(msg, "Craig-Bampton form"),
          "CB: a b-set of n_i - 1 = %d rows refused (exit %d), naming the "
          "matrix and row: %.300s", ni - 1, st, msg);
}

/* Job B (2 % damping): its Q_s against the core chain on the same model,
 * and gmss verify's bound / exact ratios of q_s printed. */
static void check_job_b(const char *exe, const char *dir, const iset *is,
                        int C, const double *phi_ic, const double *omega_c,
                        const gm_cantilever *cd, const gm_cantilever *cs,
                        const double *Kbbd, const double *Kbbs, int nt,
                        double dt, const double *F_c)
{
    int ni = is->ni, S = cs->nmode;
    char args[1024], *js = NULL;
    snprintf(args, sizeof args, "verify '%s/job_b.ini' --json", dir);
    int rc = gmss_json(exe, args, &js);
    CHECK(rc == 0 && strstr(js, "\"cases\""), "job B: gmss verify, 2 %% "
          "damping, exits %d", rc);
    /* the job's cases, in order: form / lv / sc and Q_s */
    gm_bound_case cs_[GM_BOUND_MAX_CASES];
    double *Qj = malloc(sizeof(double) * (size_t)S * GM_BOUND_MAX_CASES);
    int nc = 0;
    const char *p = rc == 0 ? strstr(js, "\"cases\":[") : NULL;
    while (p && nc < GM_BOUND_MAX_CASES) {
        const char *qp = strstr(p, "\"Q_s\":[");
        if (!qp || json_nums(qp, "Q_s", Qj + (size_t)S * nc, S) != S)
            break;
        char fo[32], lr[32], sr[32];
        json_str_before(p, qp, "form", fo, sizeof fo);
        json_str_before(p, qp, "lv", lr, sizeof lr);
        json_str_before(p, qp, "sc", sr, sizeof sr);
        cs_[nc] = (gm_bound_case){
            !strcmp(fo, "srs-coupled") ? GM_BFORM_SRS_COUPLED
                                       : GM_BFORM_PAPER,
            GM_TUNE_NONE, !strcasecmp(lr, "abs") ? GM_COMB_ABS : GM_COMB_RSS,
            !strcasecmp(sr, "abs") ? GM_COMB_ABS : GM_COMB_RSS};
        nc++;
        p = qp + 6;
    }
    CHECK(nc == 8, "job B: %d bound cases in the summary (paper, "
          "srs-coupled x RSS, ABS x RSS, ABS: 8)", nc);
    /* the core chain: recovery with the boundary stiffnesses, M0 = M_ii
       and K0 = K_bb of the spacecraft, 2 % damping, forcing route */
    double *omega_d = malloc(sizeof(double) * cd->nmode);
    for (int d = 0; d < cd->nmode; d++)
        omega_d[d] = sqrt(cd->lambda[d]);
    gm_recover_input in = {.ni = ni, .C = C, .Sd = cd->nmode,
                           .phi_ic = phi_ic, .omega_c = omega_c,
                           .omega_d = omega_d, .m_di = cd->m_di,
                           .M_iid = cd->M_ii, .M0 = cs->M_ii};
    gm_recover_boundary bd = {.K_bbd = Kbbd, .K0 = Kbbs};
    gm_recovery r = {0};
    gm_err e = {0};
    double fz[1] = {1}, xz[1] = {MP_ZETA};
    int st = recover_modes_ex(&in, &bd, &r, &e);
    int L = r.L;
    double *Qdd = st ? NULL : malloc(sizeof(double) * (size_t)L * nt);
    double *om_s = malloc(sizeof(double) * S), *xi_s = malloc(sizeof(double) * S);
    for (int s = 0; s < S; s++)
        om_s[s] = sqrt(cs->lambda[s]), xi_s[s] = MP_ZETA;
    if (!st)
        st = recover_damping_table(&r, 1, fz, xz, &e);
    if (!st)
        st = recover_accel_forcing(&r, nt, dt, F_c, Qdd, &e);
    gm_results res = {0};
    gm_bound_diag dg;
    memset(&dg, 0, sizeof dg);
    if (!st && nc > 0) {
        gm_bound_lv blv = {.L = L, .ni = ni, .Omega = r.Omega, .xi = r.xi,
                           .Psi = r.Psi, .M0 = cs->M_ii, .nt = nt, .dt = dt,
                           .Qdd = Qdd, .ld_mode = 1, .ld_time = L};
        gm_bound_sc bsc = {.S = S, .ni = ni, .omega = om_s, .xi = xi_s,
                           .m_si = cs->m_di, .M_ii = cs->M_ii};
        gm_bound_opts o; /* as the job's defaults (plugin/run_bound.c) */
        bound_opts_default(&o);
        o.rigid_hz = 0.01;
        o.rigid_expected = 6;
        o.xi_v0 = -1;
        o.v0_npts = 50;
        o.v0_pad_periods = 1;
        o.rdd_rule = GM_RDD_MAX;
        o.base_floor = 1;
        o.truncation = 0;
        o.want_grids = o.want_members = 0;
        st = bound_run(&blv, &bsc, nc, cs_, &o, &res, &dg, &e);
    }
    CHECK(st == 0, "job B: the core chain (recover_modes_ex, "
          "recover_accel_forcing, bound_run) on the same model (%s)",
          st ? e.msg : "ok");
    for (int k = 0; !st && k < nc; k++) {
        double err = 0, big = 0;
        for (int s = 0; s < S; s++) {
            big = fmax(big, dg.cd[k].Q_s[s]);
            err = fmax(err, fabs(Qj[(size_t)S * k + s] - dg.cd[k].Q_s[s]));
        }
        CHECK(err <= MP_JOB_BOUND_RTOL * big, "job B case %d (%s / LV %s / "
              "SC %s): the job's Q_s of %d spacecraft modes = the core "
              "chain's to %.2e of %.4g (<= %.0e; the summary prints 9 "
              "digits)", k + 1, bound_form_name(cs_[k].form),
              bound_comb_name(cs_[k].lv_rule),
              bound_comb_name(cs_[k].sc_rule), S, err, big,
              MP_JOB_BOUND_RTOL);
    }
    /* bound / exact of q_s per case from gmss verify (the default analysis
       is paper RSS / RSS: no bound by construction; ABS is) */
    const char *vq = rc == 0 ? strstr(js, "\"verify\":{") : NULL;
    for (int k = 0; vq && k < nc; k++) {
        const char *mp = strstr(vq, "\"modes\":");
        if (!mp)
            break;
        double mn[1] = {NAN}, md = NAN, mx = NAN;
        const char *a = strstr(mp, "\"min\":"), *b = strstr(mp, "\"median\":"),
                   *c = strstr(mp, "\"max\":");
        if (a && b && c) {
            mn[0] = strtod(a + 6, NULL);
            md = strtod(b + 9, NULL);
            mx = strtod(c + 6, NULL);
        }
        char fo[32], lr[32], sr[32];
        json_str_before(vq, mp, "form", fo, sizeof fo);
        json_str_before(vq, mp, "lv", lr, sizeof lr);
        json_str_before(vq, mp, "sc", sr, sizeof sr);
        if (fo[0]) /* the q_s entry of a case (the others name none) */
            printf("# job B, gmss verify, %s / LV %s / SC %s: bound / exact "
                   "of q_s min %.4g median %.4g max %.4g\n", fo, lr, sr,
                   mn[0], md, mx);
        vq = mp + 8;
    }
    if (rc == 0) {
        CHECK(strstr(js, "\"interface_force_about_grid\":101") != NULL,
              "job B: the summary's cases say the interface force is the "
              "resultant about grid 101");
        iface_resultant_bounds(dir, "job_b");
    }
    bound_diag_free(&dg);
    gm_results_free(&res);
    recover_free(&r);
    free(Qdd);
    free(om_s);
    free(xi_s);
    free(omega_d);
    free(Qj);
    free(js);
}

/* Run the gmss command, its stderr into buf; the exit status. */
static int gmss_stderr(const char *exe, const char *args, char *buf,
                       size_t cap)
{
    char cmd[2048];
    snprintf(cmd, sizeof cmd, "'%s' %s 2>&1 >/dev/null </dev/null", exe, args);
    FILE *p = popen(cmd, "r");
    buf[0] = '\0';
    if (!p)
        return -1;
    size_t n = fread(buf, 1, cap - 1, p);
    buf[n] = '\0';
    int rc = pclose(p);
    return WIFEXITED(rc) ? WEXITSTATUS(rc) : -1;
}

/* dir/to = dir/from with the first occurrence of old replaced by new. */
static int text_variant(const char *dir, const char *from, const char *to,
                        const char *old, const char *new_)
{
    char p[600], buf[8192];
    snprintf(p, sizeof p, "%s/%s", dir, from);
    FILE *f = fopen(p, "r");
    if (!f)
        return -1;
    size_t n = fread(buf, 1, sizeof buf - 1, f);
    fclose(f);
    buf[n] = '\0';
    char *at = strstr(buf, old);
    if (!at)
        return -1;
    snprintf(p, sizeof p, "%s/%s", dir, to);
    if (!(f = fopen(p, "w")))
        return -1;
    fprintf(f, "%.*s%s%s", (int)(at - buf), buf, new_, at + strlen(old));
    return fclose(f);
}

/* dir/to = the n_i x n_i table dir/from with entry (r, c) set to v and,
 * when swap >= 0, the names of columns swap and swap + 1 exchanged. */
static int matrix_variant(const char *dir, const char *from, const char *to,
                          int r, int c, double v, int swap)
{
    char p[600];
    snprintf(p, sizeof p, "%s/%s", dir, from);
    gm_read_opts o;
    gm_read_opts_default(&o);
    gm_file f;
    gm_err e = {0};
    if (gm_csv_read(p, &o, &f, &e))
        return -1;
    gm_table *t = &f.series[0];
    if (r >= 0)
        t->data[(size_t)r * t->ncol + c] = v;
    if (swap >= 0) {
        char tmp[GM_NAME_MAX];
        memcpy(tmp, t->colname[swap], sizeof tmp);
        memcpy(t->colname[swap], t->colname[swap + 1], sizeof tmp);
        memcpy(t->colname[swap + 1], tmp, sizeof tmp);
    }
    snprintf(p, sizeof p, "%s/%s", dir, to);
    int rc = csv_write_table(t, p, "gmss test_multipoint: a bad table", &e);
    gm_file_free(&f);
    return rc;
}

/* Bad multi-point inputs: each a clear error naming the file and the
 * value, never a run. */
static void check_job_errors(const char *exe, const char *dir)
{
    static const struct {
        const char *what, *old, *new_, *want;
    } tc[] = {
        {"a grid missing from the composite shapes",
         "104:123\n", "104:123, 105:1\n",
         "has no shape at the interface grid 105 (interface_grids)"},
        {"a component subset the tables do not have",
         "102:123,", "102:12,",
         "a multi-point interface of n_i = 14 DOFs needs 14 rows x 14 "
         "columns"},
        {"a non-symmetric dummy K_bb",
         "dummy_kbb.csv", "bad_kbb.csv",
         "dummy boundary stiffness: "},
        {"an indefinite spacecraft M_ii",
         "sc_mass.csv", "bad_mass.csv",
         "not positive semi-definite: eigenvalue -"},
        {"dummy mass columns in another order",
         "dummy_mass.csv", "bad_order.csv",
         "column 10 is '103_T2', expected '103_T1' (interface DOF 10 of 15: "
         "grid 103 component T1"},
        {"truncation on in the modal-table route (no phi_R per point)",
         "massive_floor = off\n", "massive_floor = off\ntruncation = on\n",
         "which the table route of a multi-point interface does not have: "
         "give spacecraft_k / spacecraft_m or spacecraft_ltm, or set "
         "truncation = off"},
        /* session 13: an LTM run is taken with several grids (check_job_ltm);
           these are its refusals */
        {"the modes file as the LTM run of several grids",
         "spacecraft_table = sc_b.csv\n",
         "spacecraft_table = sc_b.csv\nspacecraft_ltm = sc.h5\n",
         "sc.h5 holds no static subcases"},
        {"an LTM run with 3 subcases for n_i = 15",
         "spacecraft_table = sc_b.csv\n",
         "spacecraft_table = sc_b.csv\nspacecraft_ltm = " GM_MP_LTM_FILE
         "\nspacecraft_ltm_subcases = 1,2,3\n",
         "3 subcases for 15 interface DOFs (give one per DOF of "
         "interface_grids, in its order)"},
        {"an LTM run lacking a subcase",
         "spacecraft_table = sc_b.csv\n",
         "spacecraft_table = sc_b.csv\nspacecraft_ltm = " GM_MP_LTM_FILE
         "\nspacecraft_ltm_subcases = 1,2,3,4,5,6,7,8,9,10,11,12,13,14,99\n",
         "no static subcase 99 (for interface DOF 104_T3; the file's "
         "subcases: 1, 2, "},
        {"a resultant about a grid the geometry does not have",
         "[inputs]\n", "[inputs]\ninterface_resultant_grid = 999\n",
         "interface_resultant_grid = 999 (line 4): the resultant about it "
         "needs the grids' positions from "},
        {"bounds from LV modes that do not carry the spacecraft's K_bb",
         "[recovery]\n", "[recovery]\nm0 = dummy\n",
         "bounded from LV modes loaded by the new spacecraft's M_ii and "
         "boundary stiffness K_bb"},
    };
    /* K_bb,d(101_T1, 101_T2) set to 1e6 (K(2,1) is 1.76e7); M_ii(1,1) =
       -50 (the spacecraft's is 420 + legs); the names of the columns 10 and
       11 (103_T1, 103_T2) exchanged */
    int rc = matrix_variant(dir, "dummy_kbb.csv", "bad_kbb.csv", 0, 1, 1e6,
                            -1) ||
             matrix_variant(dir, "sc_mass.csv", "bad_mass.csv", 0, 0, -50,
                            -1) ||
             matrix_variant(dir, "dummy_mass.csv", "bad_order.csv", -1, 0, 0,
                            9);
    CHECK(rc == 0, "bad-input variants of the multi-point job written");
    /* the other commands on the good job: gmss recover (no spacecraft
       needed but m0 = spacecraft loads it) and gmss srs (n_i-sized
       residual mass) */
    static const char *const cmd[2] = {"recover", "srs"};
    for (int k = 0; k < 2; k++) {
        char args[1024], err[8192];
        snprintf(args, sizeof args, "%s '%s/job_b.ini'", cmd[k], dir);
        int st = gmss_stderr(exe, args, err, sizeof err);
        CHECK(st == 0, "gmss %s on the multi-point job: exit %d%s%.300s",
              cmd[k], st, st ? ": " : "", st ? err : "");
    }
    for (size_t k = 0; !rc && k < sizeof tc / sizeof tc[0]; k++) {
        char name[32], args[1024], err[8192];
        snprintf(name, sizeof name, "bad_%zu.ini", k);
        int w = text_variant(dir, "job_b.ini", name, tc[k].old, tc[k].new_);
        snprintf(args, sizeof args, "run '%s/%s'", dir, name);
        int st = w ? -2 : gmss_stderr(exe, args, err, sizeof err);
        char *nl = strrchr(err, '\n');
        if (nl && !nl[1])
            *nl = '\0';
        const char *last = strrchr(err, '\n');
        CHECK(st == 1 && strstr(err, tc[k].want) != NULL, "multi-point job "
              "with %s: exit %d (want 1), '%s'", tc[k].what, st,
              last ? last + 1 : err);
    }
}

/* Issue 17: [recovery] m0 = FILE with several grids.  The file is the
 * spacecraft's n_i x n_i M_ii (sc_mass.csv); the LV modes then carry that
 * rigid mass and no boundary stiffness (K0 = 0): gmss recover's
 * frequencies against the direct eigen-solution of the physical LV with
 * M_ii added on its interface DOFs (MP_FREQ_RTOL, as job A).  The same
 * job's bounds are refused (their coupled equations need K0 = K_bb), and
 * an indefinite file is an error naming it. */
static void check_job_m0(const char *exe, const char *dir, const iset *is,
                         const frame *lv, const gm_cantilever *cs)
{
    int ni = is->ni, n = lv->n, L = n;
    int rc = text_variant(dir, "job_a.ini", "m0_file.ini", "[recovery]\n",
                          "[recovery]\nm0 = sc_mass.csv\n") ||
             text_variant(dir, "m0_file.ini", "m0_file_bad.ini",
                          "m0 = sc_mass.csv", "m0 = bad_mass.csv");
    CHECK(rc == 0, "m0 = FILE job variants written");
    if (rc)
        return;
    char args[1024], err[8192], path[600];
    snprintf(args, sizeof args, "recover '%s/m0_file.ini'", dir);
    int st = gmss_stderr(exe, args, err, sizeof err);
    CHECK(st == 0, "gmss recover, m0 = FILE (the spacecraft's M_ii, n_i %d) "
          "with 4 grids: exit %d%s%.300s", ni, st, st ? ": " : "",
          st ? err : "");
    double *fhz = malloc(sizeof(double) * L);
    double *psi = malloc(sizeof(double) * (size_t)ni * L);
    double *M = malloc(sizeof(double) * (size_t)n * n);
    double *K = malloc(sizeof(double) * (size_t)n * n);
    double *lam = malloc(sizeof(double) * n);
    double *phi = malloc(sizeof(double) * (size_t)n * n);
    snprintf(path, sizeof path, "%s/job_a_recovered_modes.csv", dir);
    int rr = st == 0 ? read_recovered(path, is, L, fhz, psi) : -1;
    memcpy(M, lv->M, sizeof(double) * (size_t)n * n);
    memcpy(K, lv->K, sizeof(double) * (size_t)n * n);
    for (int b = 0; b < ni; b++)
        for (int a = 0; a < ni; a++)
            M[is->lv_dof[a] + (size_t)n * is->lv_dof[b]] +=
                cs->M_ii[a + (size_t)ni * b];
    if (rr == 0 && eigen(n, K, M, lam, phi) == 0) {
        double fe = 0, fk = 0;
        for (int l = 0; l < n; l++) {
            double w = sqrt(fmax(lam[l], 0));
            if (w < GM_RECOVER_RIGID_OMEGA)
                continue;
            fe = fmax(fe, fabs(2 * PI * fhz[l] - w) / w);
        }
        CHECK(fe <= MP_FREQ_RTOL, "m0 = FILE: the %d elastic recovered "
              "frequencies = the LV + M0 (no K0) direct ones to %.2e (<= "
              "%.0e)", n - 6, fe, MP_FREQ_RTOL);
        (void)fk;
    } else {
        CHECK(0, "m0 = FILE: %d recovered modes in %s", L, path);
    }
    snprintf(args, sizeof args, "run '%s/m0_file.ini'", dir);
    st = gmss_stderr(exe, args, err, sizeof err);
    const char *ep = strstr(err, "error: ");
    CHECK(st == 1 && strstr(err, "not m0 = file"), "m0 = FILE, gmss run: "
          "the bounds are refused (exit %d: '%.300s')", st, ep ? ep : err);
    snprintf(args, sizeof args, "recover '%s/m0_file_bad.ini'", dir);
    st = gmss_stderr(exe, args, err, sizeof err);
    CHECK(st == 1 && strstr(err, "[recovery] m0: ") &&
              strstr(err, "bad_mass.csv") &&
              strstr(err, "not positive semi-definite"),
          "m0 = an indefinite file: exit %d, '%.300s'", st, err);
    free(fhz);
    free(psi);
    free(M);
    free(K);
    free(lam);
    free(phi);
}

/* Issue 17: the resultant bounds as result sets, OP2 OQG1 and punch $SPCF
 * at the reference grid 101, as the one-grid interface force is written.
 * Job B with op2 and punch on, through gmss verify; read back with gmss's
 * readers (gm_read_any, result sets) and compared with the verify CSV's
 * bounds (%.17g, per subcase and component): the OP2 holds float32
 * (rounding <= 6e-8 of the value), the punch %13.6E (5e-7). */
#define MP_OUT_OP2_RTOL 1e-7
#define MP_OUT_PCH_RTOL 1e-6
static void check_job_outputs(const char *exe, const char *dir)
{
    int rc = text_variant(dir, "job_b.ini", "job_o1.ini", "op2 = no",
                          "op2 = yes\npunch = yes") ||
             text_variant(dir, "job_o1.ini", "job_o.ini", "basename = job_b",
                          "basename = job_o");
    char args[1024], err[8192], path[600], line[1024], *fl[20];
    snprintf(args, sizeof args, "verify '%s/job_o.ini'", dir);
    int st = rc ? -2 : gmss_stderr(exe, args, err, sizeof err);
    CHECK(st == 0, "job B with op2 and punch: gmss verify exit %d", st);
    if (st)
        return;
    /* the bounds: [subcase][component], subcases 1..8 */
    double ref[9][6];
    for (int k = 0; k < 9 * 6; k++)
        ref[k / 6][k % 6] = NAN;
    snprintf(path, sizeof path, "%s/job_o_base_verify.csv", dir);
    FILE *f = fopen(path, "r");
    while (f && fgets(line, sizeof line, f)) {
        if (csv_fields(line, fl, 20) < 15 ||
            strcmp(fl[7], "interface_force") != 0)
            continue;
        int sc = atoi(fl[1]);
        for (int c = 0; c < 6 && sc >= 1 && sc <= 8; c++)
            if (!strcmp(fl[11], cnm[c]))
                ref[sc][c] = strtod(fl[12], NULL);
    }
    if (f)
        fclose(f);
    static const char *const ext[2] = {"op2", "pch"};
    static const double tol[2] = {MP_OUT_OP2_RTOL, MP_OUT_PCH_RTOL};
    for (int k = 0; k < 2; k++) {
        snprintf(path, sizeof path, "%s/job_o.%s", dir, ext[k]);
        gm_read_opts o;
        gm_read_opts_default(&o);
        o.want_results = 1;
        gm_file gf;
        gm_err e = {0};
        int r = gm_read_any(path, &o, &gf, &e);
        int nset = 0, nval = 0, bad_id = 0;
        double worst = 0;
        for (int32_t q = 0; !r && gf.results && q < gf.results->nset; q++) {
            const gm_resultset *rs = &gf.results->set[q];
            for (int32_t j = 0; j < rs->ngridres; j++) {
                const gm_gridres *g = &rs->gridres[j];
                if (g->quantity != GM_QTY_SPCFORCE)
                    continue;
                nset++;
                if (g->npoint != 1 || g->point[0].id != 101 ||
                    rs->subcase < 1 || rs->subcase > 8) {
                    bad_id++;
                    continue;
                }
                for (int c = 0; c < 6; c++, nval++) {
                    double want = ref[rs->subcase][c];
                    worst = fmax(worst, isfinite(want)
                                            ? fabs(g->value[c] - want) /
                                                  fabs(want)
                                            : INFINITY);
                }
            }
        }
        CHECK(r == 0 && nset == 8 && bad_id == 0 && nval == 48 &&
                  worst <= tol[k],
              "job B, %s (gmss reader): %d SPC-force result sets at grid "
              "101 (%d elsewhere), their %d values = the resultant bounds "
              "of the verify CSV to %.2g (<= %.0e)%s%s", ext[k], nset,
              bad_id, nval, worst, tol[k], r ? ": " : "", r ? e.msg : "");
        if (!r)
            gm_file_free(&gf);
    }
}

static void check_job(const int comps[4], int with_errors)
{
    const char *exe = getenv("GMSS_EXE");
    if (!exe || !*exe) {
        printf("# GMSS_EXE not set: the multi-point job checks skipped\n");
        return;
    }
    char grids[128];
    gm_mp_grids_string(comps, grids, sizeof grids);
    char dir[] = "/tmp/gmss_mp_XXXXXX";
    if (!mkdtemp(dir)) {
        CHECK(0, "job fixture: directory");
        return;
    }
    /* the model's files: io/sample_mp_write (as gmss demo --variant
       multipoint writes them) */
    gm_mp_fixture fx;
    gm_err e = {0};
    int rc = gm_mp_fixture_write(dir, comps, &fx, &e);
    if (rc)
        printf("# fixture: %s\n", e.msg);
    iset *is = &fx.is;
    printf("# multi-point job: interface_grids = %s (n_i %d)\n", grids,
           is->ni);
    static const char bounds_b[] = "form = paper,srs-coupled\n"
                                   "combine_lv = rss,abs\n"
                                   "combine_sc = rss,abs\n"
                                   /* the core chain below has the
                                      base-drive floor (off by default
                                      since session 11) */
                                   "base_floor = on\n";
    if (!rc)
        rc = write_job(dir, "job_a.ini", grids, MP_JOB_ZETA_NONE, "sc_a.csv",
                       "truncation = off\n") ||
             write_job(dir, "job_b.ini", grids, MP_ZETA, "sc_b.csv",
                       bounds_b);
    CHECK(rc == 0, "job fixture written to %s (C %d composite, Sd %d dummy, "
          "S %d spacecraft modes, n_i %d at 4 grids, %d samples)", dir, fx.C,
          fx.cd.nmode, fx.cs.nmode, is->ni, fx.nt);
    if (rc)
        goto out;
    check_job_a(exe, dir, is, &fx.lv, &fx.sc, &fx.cs, fx.Kbbs, fx.nt, fx.dt);
    check_job_b(exe, dir, is, fx.C, fx.phi_ic, fx.omega_c, &fx.cd, &fx.cs,
                fx.Kbbd, fx.Kbbs, fx.nt, fx.dt, fx.F_c);
    check_job_km(exe, dir, is, &fx.lv, &fx.sc, &fx.cs, fx.nt, fx.dt);
    check_job_cb(exe, dir, is, &fx.sc, &fx.cs, with_errors);
    if (with_errors) { /* the messages name the mixed set's DOFs */
        check_job_errors(exe, dir);
        check_job_m0(exe, dir, is, &fx.lv, &fx.cs); /* after: bad_mass.csv */
        check_job_outputs(exe, dir);
    }
out:
    if (!getenv("GMSS_MP_KEEP")) {
        char cmd[600];
        snprintf(cmd, sizeof cmd, "rm -rf '%s'", dir);
        if (system(cmd) != 0)
            printf("# could not remove %s\n", dir);
    } else {
        printf("# job fixture kept in %s (GMSS_MP_KEEP)\n", dir);
    }
    gm_mp_fixture_free(&fx);
}

/* Issue 17: gmss demo --variant multipoint writes the 4 x 123456 problem
 * of check_job (io/sample_mp_write) with 2 % damping and ABS / ABS rules,
 * and runs it.  Its resultant interface force and moment bounds about G1
 * must be >= this test's own physical integration of the undamped LV +
 * spacecraft (mp_phys_res, check_job_a of the 4 x 123456 set: damping only
 * lowers the peaks of this 0.12 s event, so the undamped peaks are the
 * harder reference), and its reference file must hold those peaks. */
#define MP_DEMO_REF_RTOL 1e-9 /* the file's %.17g against the same sum */
/* the terminal table prints 3 (ratios) and 6 (bound, peak) digits */
#define MP_TABLE_RTOL 5e-3
static void check_demo(const char *exe)
{
    char dir[] = "/tmp/gmss_mpdemo_XXXXXX";
    if (!mkdtemp(dir)) {
        CHECK(0, "demo: directory");
        return;
    }
    char args[600], path[700], line[1024], *fl[20];
    /* the terminal summary (its verify table is checked below) */
    snprintf(args, sizeof args, "demo --variant multipoint '%s'", dir);
    char *tab = NULL;
    int rc = gmss_json(exe, args, &tab);
    CHECK(rc == 0 && strstr(tab, "    verification: bound / exact"),
          "demo --variant multipoint exits %d with a verify table", rc);
    /* the resultant bounds about G1 (101) against the physical peaks */
    snprintf(path, sizeof path, "%s/sample_base_verify.csv", dir);
    FILE *f = fopen(path, "r");
    double rmin = 1e300, xmin = 1e300, xbd = NAN, xex = NAN;
    int nrow = 0, seen = 0;
    while (f && fgets(line, sizeof line, f)) {
        if (csv_fields(line, fl, 20) < 15 ||
            strcmp(fl[7], "interface_force") != 0 || atoi(fl[9]) != 101)
            continue;
        for (int c = 0; c < 6; c++)
            if (!strcmp(fl[11], cnm[c]) && mp_phys_res[c] > 0) {
                double bd = strtod(fl[12], NULL), ex = strtod(fl[13], NULL);
                rmin = fmin(rmin, bd / mp_phys_res[c]);
                if (bd / ex < xmin)
                    xbd = bd, xex = ex;
                xmin = fmin(xmin, bd / ex);
                seen |= 1 << c;
                nrow++;
            }
    }
    if (f)
        fclose(f);
    CHECK(nrow >= 6 && seen == 63 && rmin >= 1, "demo: the resultant "
          "interface force and moment bounds about G1 (%d rows of %s, all "
          "6 components) >= the physical undamped peaks: min bound / "
          "physical %.4g (bound / the demo's exact coupled peak: min %.4g)",
          nrow, path, rmin, xmin);
    /* session 13: the verify table on the terminal has the resultant's
       row (gmss_cli.c print_summary): its count, min ratio and the worst
       component's bound and exact peak are those of the CSV rows above */
    {
        int rv = rc;
        const char *row = strstr(tab, "interface resultant ");
        const char *worst = row ? strstr(row, "worst: interface resultant ")
                                : NULL;
        int items = -1, below = -1;
        double tmin = NAN, wb = NAN, wx = NAN;
        if (row)
            sscanf(row + strlen("interface resultant "), "%d %d %lf",
                   &items, &below, &tmin);
        const char *bp = worst ? strstr(worst, ": bound ") : NULL;
        if (bp)
            sscanf(bp, ": bound %lf, exact %lf", &wb, &wx);
        CHECK(rv == 0 && items == 6 && below == 0 &&
                  fabs(tmin - xmin) <= MP_TABLE_RTOL * xmin &&
                  fabs(wb - xbd) <= MP_TABLE_RTOL * xbd &&
                  fabs(wx - xex) <= MP_TABLE_RTOL * xex,
              "demo: verify's table has the interface resultant row (%d "
              "items, %d below 1, min %.4g; CSV min %.4g) and its worst "
              "component (bound %.6g exact %.6g; CSV %.6g, %.6g)", items,
              below, tmin, xmin, wb, wx, xbd, xex);
        free(tab);
    }
    /* the demo's problem is the physical one: its recovered LV + M0 + K0
       frequencies = the direct eigen-solution of the LV frame with the
       spacecraft's M_ii and K_bb on the 24 interface DOFs (as job A) */
    {
        iset is = {.name = "demo", .comps = {63, 63, 63, 63}};
        iset_fill(&is);
        frame lv, sc;
        build_lv(&lv);
        build_sc(&sc, GM_MP_SC_KS, GM_MP_SC_MS, GM_MP_SC_MT);
        gm_cantilever cs = {0};
        int n = lv.n, ni = is.ni;
        double *Kbb = malloc(sizeof(double) * ni * ni);
        double *M = malloc(sizeof(double) * (size_t)n * n);
        double *K = malloc(sizeof(double) * (size_t)n * n);
        double *lam = malloc(sizeof(double) * n);
        double *phi = malloc(sizeof(double) * (size_t)n * n);
        double *fhz = malloc(sizeof(double) * n);
        double *psi = malloc(sizeof(double) * (size_t)ni * n);
        snprintf(path, sizeof path, "%s/sample_recovered_modes.csv", dir);
        int ok = cantilever(&sc, &is, &cs) == 0 &&
                 read_recovered(path, &is, n, fhz, psi) == 0;
        double fe = 0;
        int nel = 0;
        if (ok) {
            gm_mp_boundary_stiffness(&sc, &is, &cs, Kbb);
            memcpy(M, lv.M, sizeof(double) * (size_t)n * n);
            memcpy(K, lv.K, sizeof(double) * (size_t)n * n);
            for (int b = 0; b < ni; b++)
                for (int a = 0; a < ni; a++) {
                    M[is.lv_dof[a] + (size_t)n * is.lv_dof[b]] +=
                        cs.M_ii[a + (size_t)ni * b];
                    K[is.lv_dof[a] + (size_t)n * is.lv_dof[b]] +=
                        Kbb[a + (size_t)ni * b];
                }
            ok = eigen(n, K, M, lam, phi) == 0;
        }
        for (int l = 0; ok && l < n; l++) {
            double w = sqrt(fmax(lam[l], 0));
            if (w < GM_RECOVER_RIGID_OMEGA)
                continue;
            fe = fmax(fe, fabs(2 * PI * fhz[l] - w) / w);
            nel++;
        }
        CHECK(ok && nel == n - 6 && fe <= MP_FREQ_RTOL, "demo: its %d "
              "elastic recovered LV + M0 + K0 frequencies (%s) = the direct "
              "physical ones to %.2e (<= %.0e)", nel, path, fe,
              MP_FREQ_RTOL);
        free(Kbb);
        free(M);
        free(K);
        free(lam);
        free(phi);
        free(fhz);
        free(psi);
        cantilever_free(&cs);
        frame_free(&lv);
        frame_free(&sc);
    }
    /* the physical reference the demo writes for the analyst */
    snprintf(path, sizeof path, "%s/ref_physical_resultant.csv", dir);
    f = fopen(path, "r");
    double err = 0;
    int nref = 0;
    while (f && fgets(line, sizeof line, f)) {
        if (line[0] == '#' || csv_fields(line, fl, 20) < 3)
            continue;
        int c = atoi(fl[1]) - 1;
        if (atoi(fl[0]) != 101 || c < 0 || c > 5)
            continue;
        err = fmax(err, fabs(strtod(fl[2], NULL) - mp_phys_res[c]) /
                            mp_phys_res[c]);
        nref++;
    }
    if (f)
        fclose(f);
    CHECK(nref == 6 && err <= MP_DEMO_REF_RTOL, "demo: %s holds the 6 "
          "physical resultant peaks about G1 of this test to %.2e (<= %.0e)",
          path, err, MP_DEMO_REF_RTOL);
    if (!getenv("GMSS_MP_KEEP")) {
        char cmd[600];
        snprintf(cmd, sizeof cmd, "rm -rf '%s'", dir);
        if (system(cmd) != 0)
            printf("# could not remove %s\n", dir);
    } else {
        printf("# demo kept in %s (GMSS_MP_KEEP)\n", dir);
    }
}

/* Issue 16, session 13: a multi-point resultant bounded with RSS over
 * spacecraft modes and no response floor is no bound (measured 0.486 of
 * gmss verify's exact peak, 0.384 without the massive floor): the run
 * says so -- stderr, the summary's warning_list, the HTML report -- and the
 * warning is true: bound / the physical undamped resultant peak
 * (mp_phys_res, this test's own integration) and bound / verify's exact
 * peak are below 1 for an SC-RSS case.  The demo's own job (ABS / ABS,
 * the floors on) does not warn.  Before run_bound.c noresp_report only the
 * q_s warning of massive_floor = off fired, and nothing with it on. */
static char noresp_out_[1 << 20], noresp_err_[1 << 16];
#define MP_NORESP_WARN "no response floor (response_floor = off)"
static void check_demo_noresp(const char *exe)
{
    char dir[] = "/tmp/gmss_mpnoresp_XXXXXX";
    if (!mkdtemp(dir)) {
        CHECK(0, "no response floor: directory");
        return;
    }
    char args[900], path[700], line[1024], *fl[20];
    snprintf(args, sizeof args, "demo --variant multipoint '%s' --quiet",
             dir);
    int rc = check_run_cmd(exe, args, "mpnr", noresp_out_,
                           sizeof noresp_out_, noresp_err_,
                           sizeof noresp_err_);
    CHECK(rc == 0 && !strstr(noresp_err_, "no response floor"),
          "no response floor: the demo's job (ABS / ABS, floors on) does "
          "not warn (%d)", rc);
    snprintf(args, sizeof args, "sed -e 's/^combine_lv = abs$/combine_lv "
             "= qs+rss/' -e 's/^combine_sc = abs$/combine_sc = "
             "rss\\nresponse_floor = off/' -e 's/^basename = sample$/"
             "basename = nr/' '%s/sample.ini' > '%s/nr.ini'", dir, dir);
    CHECK(system(args) == 0, "no response floor: job written");
    snprintf(args, sizeof args, "verify '%s/nr.ini' --json", dir);
    rc = check_run_cmd(exe, args, "mpnr", noresp_out_, sizeof noresp_out_,
                       noresp_err_, sizeof noresp_err_);
    const char *wl = strstr(noresp_out_, "\"warning_list\"");
    CHECK(rc == 0 && strstr(noresp_err_, MP_NORESP_WARN) &&
              strstr(noresp_err_, "4-grid interface's resultant force") &&
              wl && strstr(wl, MP_NORESP_WARN) &&
              strstr(noresp_out_, "\"no_response_floor\""),
          "no response floor: QS+RSS / RSS with response_floor = off warns "
          "on stderr and in the summary's warning_list, with the "
          "resultant's figure (%d: %.300s)", rc, noresp_err_);
    snprintf(path, sizeof path, "%s/nr.html", dir);
    FILE *f = fopen(path, "r");
    int inhtml = 0;
    while (f && fgets(line, sizeof line, f))
        inhtml |= strstr(line, MP_NORESP_WARN) != NULL;
    if (f)
        fclose(f);
    CHECK(inhtml, "no response floor: the warning is in the report %s",
          path);
    /* the warning is true: against the physical model and verify */
    snprintf(path, sizeof path, "%s/nr_base_verify.csv", dir);
    f = fopen(path, "r");
    double pmin = 1e300, xmin = 1e300;
    int nrow = 0;
    while (f && fgets(line, sizeof line, f)) {
        if (csv_fields(line, fl, 20) < 15 ||
            strcmp(fl[7], "interface_force") != 0 || strcmp(fl[4], "RSS"))
            continue;
        for (int c = 0; c < 6; c++)
            if (!strcmp(fl[11], cnm[c]) && mp_phys_res[c] > 0) {
                double bd = strtod(fl[12], NULL), ex = strtod(fl[13], NULL);
                pmin = fmin(pmin, bd / mp_phys_res[c]);
                xmin = fmin(xmin, bd / ex);
                nrow++;
            }
    }
    if (f)
        fclose(f);
    printf("# no response floor, QS+RSS / RSS: resultant bound / physical "
           "undamped peak min %.4g, bound / verify exact min %.4g (%d "
           "rows)\n", pmin, xmin, nrow);
    CHECK(nrow >= 6 && pmin < 1 && xmin < 1, "no response floor: the "
          "warning is true, the SC-RSS resultant bounds fall below the "
          "physical peaks (min %.4g) and verify's (min %.4g)", pmin, xmin);
    if (!getenv("GMSS_MP_KEEP")) {
        snprintf(args, sizeof args, "rm -rf '%s'", dir);
        if (system(args) != 0)
            printf("# could not remove %s\n", dir);
    }
}

int main(void)
{
    /* 4 grids x 123456: n_i = 24 */
    iset full = {.name = "4 grids 123456", .comps = {63, 63, 63, 63}};
    if (check_under_valgrind()) /* check.h: the mixed set runs the same code */
        printf("# the 4 x 123456 set skipped under valgrind (plain and ASan "
               "runs check it)\n");
    else
        check_set(&full);
    /* G1 123456, G2..G4 123 (pinned): n_i = 15 */
    iset mixed = {.name = "G1 123456, G2-G4 123", .comps = {63, 7, 7, 7}};
    check_set(&mixed);
    /* the same model through gmss verify, end to end (two jobs) */
    if (check_under_valgrind())
        printf("# the multi-point jobs skipped under valgrind (plain and "
               "ASan runs check them)\n");
    else    {
        static const int mixed_c[4] = {63, 7, 7, 7}, full_c[4] = {63, 63, 63,
                                                                    63};
        check_job(mixed_c, 1);
        check_job(full_c, 0); /* sets mp_phys_res: the 4 x 123456 set */
        const char *exe = getenv("GMSS_EXE");
        if (exe && *exe)
            check_demo(exe);
        if (exe && *exe)
            check_demo_noresp(exe); /* after check_job: mp_phys_res */
    }
    return check_done();
}
