/* test_cgw.c — the Chen-Garba-Wada reduced transient (core/cgw) against
 * independent references.
 *
 *  0. Closed form: rigid LV mass + a one-mode payload under a step force.
 *  a. A small planar stick problem built from physics (core/stick): LV =
 *     11-node free-free beam 0..20 m, payload = 5-node beam 20..24 m with a
 *     tip mass, cantilevered at the LV top node (interface ux, uy, theta_z).
 *     Reference: the PHYSICAL coupled finite-element model (stick_attach),
 *     integrated directly in physical coordinates (no modes at all) under a
 *     thrust ramp + lateral burst at the LV base.  Its damping matrix is the
 *     component-mode damping mapped to physical coordinates,
 *     C = T^-T diag(2 xi omega) T^-1, T = [Phi_L 0; phi_R Psi  phi_s] the
 *     complete component-mode basis, so that with all modes kept the CGW
 *     equations and the reference describe the same system.  The CGW side
 *     sees only what the seed says the payload organisation gets: the
 *     LV + M0 modes (direct eigen-solution), their interface rows and the
 *     rigid-payload modal accelerations (exact SDOF solutions), plus the
 *     payload's cantilevered modes.
 *     - all modes kept: CGW = physical up to the sampling of y_I'' (error
 *       must fall ~4x when dt halves) — for M0 = M_ii (seed) and M0 = 0
 *       (this project's extension);
 *     - modal truncation: error vs the same physical reference as more LV
 *       and payload modes are kept; the uncorrected (rigid-payload)
 *       interface acceleration and base-drive V2 for contrast.
 *     - T^T M T equals the coupled modal mass of [CGW-13] (the equations'
 *       mass matrix, from the physical model).
 *  b. The project's sample (core/sample): LV + M0 modes recovered by
 *     Appendix C (forcing route), new spacecraft with 60 modes; CGW against
 *     the exact coupled (S + L) transient of core/transient forced by F_l
 *     (a different formulation: coupled modal equations driven by the LV
 *     forcing, no interface accelerations), at two time steps.
 *  c. Argument errors.
 */
#include "cgw.h"
#include "check.h"
#include "lapack.h"
#include "recover.h"
#include "sample.h"
#include "stick.h"
#include "transient.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

#define PI 3.14159265358979323846

#define EXPECT_RC(call, want, ...)                                           \
    do {                                                                     \
        int rc_ = (call);                                                    \
        char w_[256];                                                        \
        snprintf(w_, sizeof w_, __VA_ARGS__);                                \
        CHECK(rc_ == (want), "%s (rc %d: %s)", w_, rc_, e.msg);              \
    } while (0)

static double *dz(size_t n)
{
    return calloc(n ? n : 1, sizeof(double));
}

/* ---------------------------------------------------------------------- */
/* 0. closed form: rigid LV mass m1 + payload mass m2 on a spring k        */

/* Step force F0 on m1 from rest, undamped.  Total-mass acceleration
 * F0/(m1+m2); relative coordinate z = x2 - x1 = -(F0 m2 / ((m1+m2) k))
 * (1 - cos W t), W^2 = k (m1+m2)/(m1 m2); interface acceleration
 * x1'' = F0/(m1+m2) + F0 m2/(m1 (m1+m2)) cos W t.  The LV + M0 (M0 = m2)
 * model is one rigid mode Psi = 1/sqrt(m1+m2); the payload one mode,
 * phi_s = 1/sqrt(m2), m_si = sqrt(m2), q_s = sqrt(m2) z.  y_I'' is constant
 * (piecewise linear): CGW must be exact to rounding. */
static void test_closed_form(void)
{
    const double m1 = 1000, m2 = 200, k = 4e6, F0 = 5e3, dt = 1e-3;
    const size_t nt = 800;
    double om = sqrt(k / m2), xi = 0, msi = sqrt(m2), Mii = m2;
    double Om = 0, xl = 0, Psi = 1 / sqrt(m1 + m2);
    gm_tr_coupled cp = {.S = 1, .L = 1, .ni = 1, .omega_s = &om, .xi_s = &xi,
                        .m_si = &msi, .ldmsi = 1, .M_ii = &Mii,
                        .Omega_l = &Om, .xi_l = &xl, .Psi = &Psi, .ldpsi = 1,
                        .M0 = &Mii};
    double *Q = dz(nt), *x = dz(nt), *q = dz(nt);
    for (size_t j = 0; j < nt; j++)
        Q[j] = Psi * F0; /* rigid-payload modal acceleration */
    gm_cgw_input in = {.dt = dt, .nt = nt, .Qdd_l = Q, .ldq = 1};
    gm_cgw_outputs out = {.xI_dd = x, .ldx = 1, .q = q, .ldqs = 1};
    gm_err e = {0};
    int rc = gm_cgw_run(&cp, &in, &out, &e);
    double W = sqrt(k * (m1 + m2) / (m1 * m2)), ex = 0, eq = 0, px = 0,
           pq = 0;
    for (size_t j = 0; !rc && j < nt; j++) {
        double t = dt * (double)j;
        double xw = F0 / (m1 + m2) + F0 * m2 / (m1 * (m1 + m2)) * cos(W * t);
        double qw = -sqrt(m2) * F0 * m2 / ((m1 + m2) * k) * (1 - cos(W * t));
        ex = fmax(ex, fabs(x[j] - xw));
        eq = fmax(eq, fabs(q[j] - qw));
        px = fmax(px, fabs(xw));
        pq = fmax(pq, fabs(qw));
    }
    CHECK(rc == 0 && ex <= 1e-10 * px && eq <= 1e-10 * pq,
          "closed form 2-mass: CGW interface acceleration and q_s exact "
          "(errors %.2e, %.2e of peaks %.4g, %.4g) (%s)",
          ex / px, eq / pq, px, pq, e.msg);
    free(Q), free(x), free(q);
}

/* ---------------------------------------------------------------------- */
/* a. planar stick problem                                                 */

enum { NI = 3, LV_NODES = 11, PL_NODES = 5 };
#define LV_TOP (LV_NODES - 1)
#define XI_ALL 0.02
#define DURATION 0.5

typedef struct stick_prob {
    gm_stick lv, pl, cpl;
    gm_cantilever cant;      /* payload, all modes */
    int map[PL_NODES];       /* payload node -> coupled node */
    int nlv, no, np;         /* LV DOF, payload o-set DOF, coupled DOF */
    double M0[9];
    double *lamL, *phiL;     /* LV + M0 modes, nlv x nlv */
    double *OmL, *xiL, *Psi; /* Psi NI x nlv */
    double *omS, *xiS;
    int *co;                 /* [no] coupled DOF of payload o-set DOF r */
    double *Cphys;           /* np x np */
    double *T;               /* np x np component-mode basis */
} stick_prob;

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

static void prob_free(stick_prob *p)
{
    stick_free(&p->lv);
    stick_free(&p->pl);
    stick_free(&p->cpl);
    cantilever_free(&p->cant);
    free(p->lamL), free(p->phiL), free(p->OmL), free(p->xiL), free(p->Psi);
    free(p->omS), free(p->xiS), free(p->co), free(p->Cphys), free(p->T);
    memset(p, 0, sizeof *p);
}

/* m0_scale: M0 = m0_scale * M_ii (1 = the seed's case). */
static int prob_build(stick_prob *p, double m0_scale)
{
    gm_err e = {0};
    memset(p, 0, sizeof *p);
    if (beam(&p->lv, LV_NODES, 0, 20, 5e9, 2e9, 800) ||
        beam(&p->pl, PL_NODES, 20, 24, 2e8, 4e6, 150))
        return -1;
    stick_add_point_mass(&p->pl, PL_NODES - 1, 300, 0, 0, 40, &e);
    stick_clear_node_mass(&p->pl, 0, &e); /* the interface node is the LV's */
    const int idof[3] = {0, 1, 2};
    int no = 3 * (PL_NODES - 1);
    if (stick_cantilever(&p->pl, 3, idof, no, &p->cant, &e) ||
        stick_attach(&p->lv, LV_TOP, &p->pl, 0, &p->cpl, p->map, &e)) {
        printf("# %s\n", e.msg);
        return -1;
    }
    int n = p->nlv = p->lv.ndof, np = p->np = p->cpl.ndof;
    p->no = no;
    for (int k = 0; k < 9; k++)
        p->M0[k] = m0_scale * p->cant.M_ii[k];
    /* LV + M0 modes: direct eigen-solution */
    gm_stick lvm = {0};
    if (beam(&lvm, LV_NODES, 0, 20, 5e9, 2e9, 800) ||
        stick_add_node_mass(&lvm, LV_TOP, p->M0, &e))
        return -1;
    p->lamL = dz((size_t)n);
    p->phiL = dz((size_t)n * n);
    p->OmL = dz((size_t)n);
    p->xiL = dz((size_t)n);
    p->Psi = dz((size_t)NI * n);
    p->omS = dz((size_t)no);
    p->xiS = dz((size_t)no);
    p->co = calloc((size_t)no, sizeof(int));
    p->Cphys = dz((size_t)np * np);
    p->T = dz((size_t)np * np);
    int rc = stick_eigen(n, lvm.K, lvm.M, p->lamL, p->phiL, &e);
    stick_free(&lvm);
    if (rc) {
        printf("# %s\n", e.msg);
        return -1;
    }
    for (int l = 0; l < n; l++) {
        double w = sqrt(fmax(p->lamL[l], 0));
        p->OmL[l] = w < GM_RECOVER_RIGID_OMEGA ? 0.0 : w;
        p->xiL[l] = p->OmL[l] > 0 ? XI_ALL : 0.0;
        for (int i = 0; i < NI; i++)
            p->Psi[i + NI * l] = p->phiL[(LV_TOP * 3 + i) + (size_t)n * l];
    }
    for (int s = 0; s < no; s++) {
        p->omS[s] = sqrt(p->cant.lambda[s]);
        p->xiS[s] = XI_ALL;
    }
    for (int r = 0; r < no; r++) {
        int d = p->cant.idof_o[r];
        p->co[r] = p->map[d / 3] * 3 + d % 3;
    }
    /* T: coupled physical DOF <- {U1 (n); U2 (no)} */
    double *T = p->T;
    for (int l = 0; l < n; l++) {
        for (int j = 0; j < n; j++)
            T[j + (size_t)np * l] = p->phiL[j + (size_t)n * l];
        for (int r = 0; r < no; r++) {
            double v = 0;
            for (int i = 0; i < NI; i++)
                v += p->cant.phi_R[r + (size_t)no * i] * p->Psi[i + NI * l];
            T[p->co[r] + (size_t)np * l] = v;
        }
    }
    for (int s = 0; s < no; s++)
        for (int r = 0; r < no; r++)
            T[p->co[r] + (size_t)np * (n + s)] =
                p->cant.phi[r + (size_t)no * s];
    /* C = T^-T D T^-1 */
    double *A = dz((size_t)np * np), *X = dz((size_t)np * np);
    gm_lapack_int *ipiv = calloc((size_t)np, sizeof *ipiv);
    memcpy(A, T, sizeof(double) * np * np);
    for (int j = 0; j < np; j++)
        X[j + (size_t)np * j] = 1.0;
    gm_lapack_int nn = np, info = 0;
    dgesv_(&nn, &nn, A, &nn, ipiv, X, &nn, &info); /* X = T^-1 */
    if (info) {
        printf("# T singular (info %d)\n", (int)info);
        rc = -1;
    }
    for (int a = 0; !rc && a < np; a++)
        for (int b = 0; b < np; b++) {
            double v = 0;
            for (int m = 0; m < np; m++) {
                double d = m < n ? 2 * p->xiL[m] * p->OmL[m]
                                 : 2 * p->xiS[m - n] * p->omS[m - n];
                v += X[m + (size_t)np * a] * d * X[m + (size_t)np * b];
            }
            p->Cphys[a + (size_t)np * b] = v;
        }
    free(A), free(X), free(ipiv);
    return rc;
}

/* the event: thrust ramp (half-cosine, 40 ms) with a 5 % oscillation at
   f_ax, lateral burst at f_lat under a sin^2 window of 0.2 s */
static void event_force(double t, double f_ax, double f_lat, double *F)
{
    double r = t < 0.04 ? 0.5 * (1 - cos(PI * t / 0.04)) : 1.0;
    F[0] = 1e6 * r * (1 + 0.05 * sin(2 * PI * f_ax * t));
    double w = t < 0.2 ? pow(sin(PI * t / 0.2), 2) : 0.0;
    F[1] = 3e4 * w * sin(2 * PI * f_lat * t);
}

typedef struct ref_run {
    size_t nt;
    double dt;
    double *F;    /* 2 x nt */
    double *xI;   /* NI x nt physical interface accelerations */
    double *q;    /* no x nt payload modal coordinates (projected) */
    double *tip;  /* 2 x nt: payload tip uy absolute acceleration, tip uy
                     displacement relative to the interface's rigid motion */
} ref_run;

static void ref_free(ref_run *r)
{
    free(r->F), free(r->xI), free(r->q), free(r->tip);
    memset(r, 0, sizeof *r);
}

/* o-set row of the payload tip's uy */
static int tip_row(const stick_prob *p)
{
    for (int r = 0; r < p->no; r++)
        if (p->cant.idof_o[r] == (PL_NODES - 1) * 3 + 1)
            return r;
    return 0;
}

static int ref_build(const stick_prob *p, double dt, ref_run *r)
{
    memset(r, 0, sizeof *r);
    size_t nt = r->nt = (size_t)llround(DURATION / dt) + 1;
    r->dt = dt;
    int np = p->np, no = p->no;
    double f_lat = p->omS[0] / (2 * PI), f_ax = 0;
    for (int s = 0; s < no && f_ax == 0; s++) /* first axial payload mode */
        if (fabs(p->cant.m_di[s + (size_t)no * 0]) >
            fabs(p->cant.m_di[s + (size_t)no * 1]))
            f_ax = p->omS[s] / (2 * PI);
    r->F = dz(2 * nt);
    for (size_t k = 0; k < nt; k++)
        event_force(dt * (double)k, f_ax, f_lat, r->F + 2 * k);
    double *B = dz((size_t)np * 2);
    B[0] = 1.0;              /* node 0 ux */
    B[1 + (size_t)np] = 1.0; /* node 0 uy */
    size_t pr = NI + (size_t)no + 2;
    double *Cx = dz(pr * np), *Ca = dz(pr * np);
    int rt = tip_row(p);
    Ca[(NI + no) + pr * p->co[rt]] = 1.0;
    Cx[(NI + no + 1) + pr * p->co[rt]] = 1.0;
    for (int i = 0; i < NI; i++)
        Cx[(NI + no + 1) + pr * (LV_TOP * 3 + i)] =
            -p->cant.phi_R[rt + (size_t)no * i];
    for (int i = 0; i < NI; i++)
        Ca[i + pr * (LV_TOP * 3 + i)] = 1.0;
    /* q_s = phi_s^T M_oo (u_o - phi_R u_I) */
    int npl = p->pl.ndof;
    for (int s = 0; s < no; s++)
        for (int r2 = 0; r2 < no; r2++) {
            double v = 0;
            for (int q = 0; q < no; q++)
                v += p->cant.phi[q + (size_t)no * s] *
                     p->pl.M[p->cant.idof_o[q] +
                             (size_t)npl * p->cant.idof_o[r2]];
            Cx[(NI + s) + pr * p->co[r2]] += v;
            for (int i = 0; i < NI; i++)
                Cx[(NI + s) + pr * (LV_TOP * 3 + i)] -=
                    v * p->cant.phi_R[r2 + (size_t)no * i];
        }
    size_t *rows = calloc(pr, sizeof *rows);
    for (size_t j = 0; j < pr; j++)
        rows[j] = j;
    double *H = dz(pr * nt);
    gm_tr_system sys = {.n = (size_t)np, .m = 2, .M = p->cpl.M,
                        .C = p->Cphys, .K = p->cpl.K, .ldm = (size_t)np,
                        .B = B, .ldb = (size_t)np};
    gm_tr_outputs o = {.p = pr, .Cx = Cx, .Ca = Ca, .ldc = pr, .nh = pr,
                       .hist_rows = rows, .hist = H, .ldh = pr};
    gm_err e = {0};
    int rc = gm_tr_lti2_run(&sys, dt, nt, r->F, 2, NULL, NULL, &o, &e);
    if (rc)
        printf("# physical reference: %s\n", e.msg);
    r->xI = dz(NI * nt);
    r->q = dz((size_t)no * nt);
    r->tip = dz(2 * nt);
    for (size_t k = 0; k < nt; k++) {
        r->tip[2 * k] = H[(NI + no) + pr * k];
        r->tip[2 * k + 1] = H[(NI + no + 1) + pr * k];
        for (int i = 0; i < NI; i++)
            r->xI[i + NI * k] = H[i + pr * k];
        for (int s = 0; s < no; s++)
            r->q[s + (size_t)no * k] = H[(NI + s) + pr * k];
    }
    free(B), free(Cx), free(Ca), free(rows), free(H);
    return rc;
}

typedef struct cgw_res {
    double eh_x[NI], ep_x[NI];   /* interface accel: history / peak error */
    double eh_y[NI], ep_y[NI];   /* uncorrected y_I'' */
    double ep_q, eh_q, ep_v2;    /* worst over the kept payload modes */
    double eh_tipa, eh_tipd;     /* physical outputs: tip absolute accel,
                                    tip relative displacement */
    int worst_q;
} cgw_res;

/* CGW with the lowest Lk LV modes and Sk payload modes against ref */
static int cgw_vs_ref(const stick_prob *p, const ref_run *r, int Lk, int Sk,
                      cgw_res *res)
{
    size_t nt = r->nt;
    int n = p->nlv, no = p->no;
    memset(res, 0, sizeof *res);
    double *g = dz(nt), *a = dz(nt), *Qdd = dz((size_t)Lk * nt);
    gm_err e = {0};
    int rc = 0;
    for (int l = 0; l < Lk && !rc; l++) { /* rigid-payload LV solution */
        for (size_t k = 0; k < nt; k++)
            g[k] = p->phiL[0 + (size_t)n * l] * r->F[2 * k] +
                   p->phiL[1 + (size_t)n * l] * r->F[2 * k + 1];
        rc = recover_sdof_ramp(p->OmL[l], p->xiL[l], r->dt, (int)nt, g, 0, 0,
                               NULL, NULL, a, &e);
        for (size_t k = 0; k < nt; k++)
            Qdd[l + (size_t)Lk * k] = a[k];
    }
    gm_tr_coupled cp = {.S = (size_t)Sk, .L = (size_t)Lk, .ni = NI,
                        .omega_s = p->omS, .xi_s = p->xiS,
                        .m_si = p->cant.m_di, .ldmsi = (size_t)no,
                        .M_ii = p->cant.M_ii, .Omega_l = p->OmL,
                        .xi_l = p->xiL, .Psi = p->Psi, .ldpsi = NI,
                        .M0 = p->M0};
    gm_cgw_input in = {.dt = r->dt, .nt = nt, .Qdd_l = Qdd,
                       .ldq = (size_t)Lk};
    double *x = dz(NI * nt), *q = dz((size_t)Sk * nt);
    double pV2[32], pq[32];
    /* physical outputs: tip absolute acceleration phi_s qdd + phi_R xI''
       and tip relative displacement phi_s q (the kind of linear map a
       member load is) */
    int rt = tip_row(p);
    double *Dq = dz(2 * (size_t)Sk), *Da = dz(2 * (size_t)Sk), Di[2 * NI];
    double *yo = dz(2 * nt);
    for (int s = 0; s < Sk; s++) {
        Da[0 + 2 * s] = p->cant.phi[rt + (size_t)no * s];
        Dq[1 + 2 * s] = p->cant.phi[rt + (size_t)no * s];
    }
    for (int i = 0; i < NI; i++) {
        Di[0 + 2 * i] = p->cant.phi_R[rt + (size_t)no * i];
        Di[1 + 2 * i] = 0.0;
    }
    gm_cgw_outputs out = {.xI_dd = x, .ldx = NI, .q = q, .ldqs = (size_t)Sk,
                          .peak_V2 = pV2, .peak_q = pq, .p = 2, .Dq = Dq,
                          .Da = Da, .Di = Di, .ldd = 2, .y = yo, .ldyo = 2};
    if (!rc)
        rc = gm_cgw_run(&cp, &in, &out, &e);
    if (rc)
        printf("# cgw: %s\n", e.msg);
    for (int i = 0; !rc && i < NI; i++) {
        double pk_r = 0, pk_x = 0, pk_y = 0, dx = 0, dy = 0;
        for (size_t k = 0; k < nt; k++) {
            double xr = r->xI[i + NI * k], xc = x[i + NI * k], y = 0;
            for (int l = 0; l < Lk; l++)
                y += p->Psi[i + NI * l] * Qdd[l + (size_t)Lk * k];
            pk_r = fmax(pk_r, fabs(xr));
            pk_x = fmax(pk_x, fabs(xc));
            pk_y = fmax(pk_y, fabs(y));
            dx = fmax(dx, fabs(xc - xr));
            dy = fmax(dy, fabs(y - xr));
        }
        res->eh_x[i] = dx / pk_r;
        res->ep_x[i] = fabs(pk_x - pk_r) / pk_r;
        res->eh_y[i] = dy / pk_r;
        res->ep_y[i] = fabs(pk_y - pk_r) / pk_r;
    }
    /* payload modes: the lowest min(Sk, 6) (the rest carry little) */
    for (int s = 0; !rc && s < Sk && s < 6; s++) {
        double pk_r = 0, d = 0;
        for (size_t k = 0; k < nt; k++) {
            double qr = r->q[s + (size_t)no * k];
            pk_r = fmax(pk_r, fabs(qr));
            d = fmax(d, fabs(q[s + (size_t)Sk * k] - qr));
        }
        double ep = fabs(pq[s] - pk_r) / pk_r;
        if (ep > res->ep_q) {
            res->ep_q = ep;
            res->worst_q = s;
        }
        res->eh_q = fmax(res->eh_q, d / pk_r);
        res->ep_v2 = fmax(res->ep_v2, fabs(pV2[s] - pk_r) / pk_r);
    }
    for (int j = 0; !rc && j < 2; j++) {
        double pk = 0, d = 0;
        for (size_t k = 0; k < nt; k++) {
            pk = fmax(pk, fabs(r->tip[j + 2 * k]));
            d = fmax(d, fabs(yo[j + 2 * k] - r->tip[j + 2 * k]));
        }
        *(j ? &res->eh_tipd : &res->eh_tipa) = d / pk;
    }
    free(g), free(a), free(Qdd), free(x), free(q), free(Dq), free(Da),
        free(yo);
    return rc;
}

static double max3(const double *v)
{
    return fmax(v[0], fmax(v[1], v[2]));
}

/* T^T M T of the physical coupled model = the coupled modal mass */
static void test_stick_mass(const stick_prob *p)
{
    int np = p->np, n = p->nlv;
    gm_tr_coupled cp = {.S = (size_t)p->no, .L = (size_t)n, .ni = NI,
                        .omega_s = p->omS, .xi_s = p->xiS,
                        .m_si = p->cant.m_di, .ldmsi = (size_t)p->no,
                        .M_ii = p->cant.M_ii, .Omega_l = p->OmL,
                        .xi_l = p->xiL, .Psi = p->Psi, .ldpsi = NI,
                        .M0 = p->M0};
    double *Mc = dz((size_t)np * np), *MT = dz((size_t)np * np);
    gm_err e = {0};
    int rc = gm_tr_coupled_build(&cp, Mc, NULL, NULL, (size_t)np, NULL, 0,
                                 &e);
    double d = 0, mx = 0;
    for (int a = 0; a < np; a++)
        for (int b = 0; b < np; b++) {
            double v = 0;
            for (int j = 0; j < np; j++) {
                double mt = 0;
                for (int m = 0; m < np; m++)
                    mt += p->cpl.M[j + (size_t)np * m] * p->T[m + (size_t)np * b];
                v += p->T[j + (size_t)np * a] * mt;
            }
            MT[a + (size_t)np * b] = v;
            d = fmax(d, fabs(v - Mc[a + (size_t)np * b]));
            mx = fmax(mx, fabs(v));
        }
    CHECK(rc == 0 && d <= 1e-10 * mx,
          "stick: T^T M T of the physical model = the [CGW-13] coupled modal "
          "mass (max difference %.2e of %.4g)",
          d, mx);
    free(Mc), free(MT);
}

static void test_stick(void)
{
    const double scales[2] = {1.0, 0.0};
    for (int sc = 0; sc < 2; sc++) {
        stick_prob p;
        if (prob_build(&p, scales[sc])) {
            CHECK(0, "stick problem built");
            prob_free(&p);
            continue;
        }
        if (sc == 0) {
            printf("# stick: LV %d DOF, payload %d modes %.3f .. %.1f Hz, "
                   "M_ii[0] %.1f kg; LV + M0 first elastic %.3f Hz\n",
                   p.nlv, p.no, p.omS[0] / (2 * PI),
                   p.omS[p.no - 1] / (2 * PI), p.cant.M_ii[0],
                   p.OmL[3] / (2 * PI));
            test_stick_mass(&p);
        }
        /* all modes, two time steps */
        const double dts[2] = {2e-4, 1e-4};
        double eh[2] = {0, 0}, eq[2] = {0, 0}, et[2] = {0, 0};
        for (int q = 0; q < 2; q++) {
            ref_run r;
            cgw_res res;
            int rc = ref_build(&p, dts[q], &r);
            rc = rc ? rc : cgw_vs_ref(&p, &r, p.nlv, p.no, &res);
            CHECK(rc == 0, "stick (M0 = %g M_ii), dt %.0e: reference and CGW "
                           "ran", scales[sc], dts[q]);
            if (!rc) {
                eh[q] = max3(res.eh_x);
                eq[q] = res.eh_q;
                et[q] = fmax(res.eh_tipa, res.eh_tipd);
                printf("# stick M0 = %g M_ii, dt %.0e: payload tip uy "
                       "absolute acceleration history error / peak %.2e, "
                       "tip relative displacement %.2e\n",
                       scales[sc], dts[q], res.eh_tipa, res.eh_tipd);
                printf("# stick M0 = %g M_ii, all %d LV + %d payload modes, "
                       "dt %.0e: interface accel history error / peak "
                       "T1 %.2e T2 %.2e R3 %.2e, peak errors %.2e %.2e "
                       "%.2e; q_s (lowest 6) history %.2e, peak %.2e; "
                       "uncorrected y_I'' peak errors %.3f %.3f %.3f, "
                       "base-drive V2 peak error %.3f\n",
                       scales[sc], p.nlv, p.no, dts[q], res.eh_x[0],
                       res.eh_x[1], res.eh_x[2], res.ep_x[0], res.ep_x[1],
                       res.ep_x[2], res.eh_q, res.ep_q, res.ep_y[0],
                       res.ep_y[1], res.ep_y[2], res.ep_v2);
            }
            ref_free(&r);
        }
        CHECK(eh[1] < 2e-3 && eq[1] < 2e-3,
              "stick (M0 = %g M_ii), all modes, dt 1e-4: CGW = physical "
              "coupled transient (interface accel %.2e, q_s %.2e of peak)",
              scales[sc], eh[1], eq[1]);
        CHECK(et[1] < 2e-3,
              "stick (M0 = %g M_ii), all modes, dt 1e-4: CGW physical "
              "outputs (payload tip absolute acceleration, relative "
              "displacement) = physical transient (%.2e of peak)",
              scales[sc], et[1]);
        CHECK(eh[0] / eh[1] > 3.0 && eq[0] / eq[1] > 3.0,
              "stick (M0 = %g M_ii), all modes: the difference is the "
              "sampling of y_I'' (second order: falls %.2fx / %.2fx when dt "
              "halves)",
              scales[sc], eh[0] / eh[1], eq[0] / eq[1]);
        if (sc == 0) {
            /* truncation: error against the same physical reference */
            ref_run r;
            int rc = ref_build(&p, 1e-4, &r);
            const int Ls[5] = {5, 8, 12, 20, 33}, Ss[5] = {2, 3, 5, 8, 12};
            double first = 0, last = 0, prev = 1e300;
            int mono = 1;
            for (int t = 0; !rc && t < 5; t++) {
                cgw_res res;
                rc = cgw_vs_ref(&p, &r, Ls[t], Ss[t], &res);
                if (rc)
                    break;
                double ex = max3(res.eh_x);
                printf("# truncation: %2d LV + %2d payload modes: interface "
                       "accel history error / peak %.2e (peaks %.2e %.2e "
                       "%.2e); q_s history %.2e, peak %.2e (mode %d); "
                       "uncorrected y_I'' history %.3f, V2 peak %.3f\n",
                       Ls[t], Ss[t], ex, res.ep_x[0], res.ep_x[1],
                       res.ep_x[2], res.eh_q, res.ep_q, res.worst_q + 1,
                       max3(res.eh_y), res.ep_v2);
                if (t == 0)
                    first = ex;
                last = ex;
                mono &= ex <= prev * 1.05;
                prev = ex;
            }
            CHECK(rc == 0 && last < first / 10,
                  "stick: the CGW error falls as modes are kept (%.2e with "
                  "5 LV + 2 payload modes -> %.2e with all)",
                  first, last);
            printf("# truncation: error %s with the number of modes kept\n",
                   mono ? "non-increasing (5 % slack)" : "NOT monotone");
            ref_free(&r);
        }
        prob_free(&p);
    }
}

/* ---------------------------------------------------------------------- */
/* b. the sample problem: CGW vs the exact coupled (S + L) transient       */

static double test_sample(double dt)
{
    double worst_hist = -1;
    gm_sample_opts so;
    sample_opts_default(&so);
    so.dt = dt;
    gm_sample smp;
    gm_err e;
    gm_err_clear(&e);
    int st = sample_build(&so, &smp, &e);
    CHECK(st == 0, "sample built at dt %.3g (%s)", dt, e.msg);
    if (st)
        return -1;
    const int C = smp.ncomp, Sd = smp.dummy_cant.nmode;
    const int nt = smp.event_qddot.nrow, iface = smp.lv_iface_node;
    const double wrig = GM_RECOVER_RIGID_OMEGA;
    double *phi_ic = dz(6 * (size_t)C), *omega_c = dz((size_t)C);
    double *omega_d = dz((size_t)Sd);
    for (int c = 0; c < C; c++) {
        for (int i = 0; i < 6; i++)
            phi_ic[i + 6 * c] =
                smp.comp_phi[(iface * 6 + i) + (size_t)smp.composite.ndof * c];
        omega_c[c] = smp.comp_lambda[c] > wrig * wrig ? sqrt(smp.comp_lambda[c])
                                                      : 0;
    }
    for (int d = 0; d < Sd; d++)
        omega_d[d] = sqrt(smp.dummy_cant.lambda[d]);
    gm_recover_input rin = {6, C, Sd, phi_ic, omega_c, omega_d,
                            smp.dummy_cant.m_di, smp.dummy_cant.M_ii,
                            smp.dummy_cant.M_ii};
    gm_recovery rec;
    memset(&rec, 0, sizeof rec);
    st = recover_modes(&rin, &rec, &e);
    double one = 1.0, z = so.zeta;
    if (!st)
        st = recover_damping_table(&rec, 1, &one, &z, &e);
    const int L = rec.L;
    double *qddc = dz((size_t)C * nt), *qdc = dz((size_t)C * nt);
    double *qc = dz((size_t)C * nt), *Fc = dz((size_t)C * nt);
    double *Qdd = dz((size_t)(L > 0 ? L : 1) * nt);
    double *Fl = dz((size_t)(L > 0 ? L : 1) * nt);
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
        st = recover_accel_forcing(&rec, nt, dt, Fc, Qdd, &e);
    if (!st)
        recover_forcing(&rec, nt, Fc, Fl);
    CHECK(st == 0, "sample: Appendix C recovery and forcing route (%d LV "
                   "modes) (%s)", L, e.msg);
    const gm_cantilever *sc = &smp.sc_cant;
    const int S = sc->nmode;
    double *omS = dz((size_t)S), *xiS = dz((size_t)S);
    for (int s = 0; s < S; s++) {
        omS[s] = sqrt(sc->lambda[s]);
        xiS[s] = so.zeta;
    }
    gm_tr_coupled cp = {.S = (size_t)S, .L = (size_t)L, .ni = 6,
                        .omega_s = omS, .xi_s = xiS, .m_si = sc->m_di,
                        .ldmsi = (size_t)S, .M_ii = sc->M_ii,
                        .Omega_l = rec.Omega, .xi_l = rec.xi, .Psi = rec.Psi,
                        .ldpsi = 6, .M0 = smp.dummy_cant.M_ii};
    /* exact: coupled modal equations forced by F_l, interface histories */
    size_t N = (size_t)L + S;
    double *Ca = dz(6 * N), *Hx = dz(6 * (size_t)nt);
    double pq_ex[64], pqdd_ex[64], pRi[6];
    size_t rows[6] = {0, 1, 2, 3, 4, 5};
    for (int l = 0; l < L; l++)
        for (int i = 0; i < 6; i++)
            Ca[i + 6 * (size_t)l] = rec.Psi[i + 6 * (size_t)l];
    gm_tr_outputs ph = {.p = 6, .Ca = Ca, .ldc = 6, .nh = 6,
                        .hist_rows = rows, .hist = Hx, .ldh = 6};
    if (!st)
        st = gm_tr_coupled_run(&cp, dt, (size_t)nt, Fl, (size_t)L, NULL,
                               pq_ex, NULL, pqdd_ex, pRi, &ph, &e);
    CHECK(st == 0, "sample: exact coupled transient (%s)", e.msg);
    /* CGW from the rigid-payload solution Qdd_l */
    double *Hc = dz(6 * (size_t)nt), pq[64], pqdd[64], pV2[64], pc[6], py[6];
    gm_cgw_input in = {.dt = dt, .nt = (size_t)nt, .Qdd_l = Qdd,
                       .ldq = (size_t)L};
    gm_cgw_outputs out = {.xI_dd = Hc, .ldx = 6, .peak_xI_dd = pc,
                          .peak_yI_dd = py, .peak_q = pq, .peak_qdd = pqdd,
                          .peak_V2 = pV2};
    if (!st)
        st = gm_cgw_run(&cp, &in, &out, &e);
    CHECK(st == 0, "sample: CGW ran (L = %d, S = %d, %d samples) (%s)", L, S,
          nt, e.msg);
    if (!st) {
        const char *nm[6] = {"T1", "T2", "T3", "R1", "R2", "R3"};
        double worst_h = 0, worst_p = 0;
        for (int i = 0; i < 6; i++) {
            double d = 0;
            for (int k = 0; k < nt; k++)
                d = fmax(d, fabs(Hc[i + 6 * (size_t)k] - Hx[i + 6 * (size_t)k]));
            double eh = d / pRi[i], ep = fabs(pc[i] - pRi[i]) / pRi[i];
            printf("# sample dt %.0e: interface %s peak exact %.6g, CGW "
                   "%.6g (%.2e), rigid-payload %.6g (%+.1f %%); history "
                   "max |diff| / peak %.2e\n",
                   dt, nm[i], pRi[i], pc[i], ep, py[i],
                   100 * (py[i] - pRi[i]) / pRi[i], eh);
            worst_h = fmax(worst_h, eh);
            worst_p = fmax(worst_p, ep);
        }
        worst_hist = worst_h;
        double qmax = 0, wq = 0, wqdd = 0, wv2 = 0;
        int wqs = 0;
        for (int s = 0; s < S; s++)
            qmax = fmax(qmax, pq_ex[s]);
        int nq = 0;
        for (int s = 0; s < S; s++) {
            if (pq_ex[s] < 1e-3 * qmax)
                continue;
            nq++;
            double d = fabs(pq[s] - pq_ex[s]) / pq_ex[s];
            if (d > wq) {
                wq = d;
                wqs = s;
            }
            wqdd = fmax(wqdd, fabs(pqdd[s] - pqdd_ex[s]) / pqdd_ex[s]);
            wv2 = fmax(wv2, fabs(pV2[s] - pq_ex[s]) / pq_ex[s]);
        }
        printf("# sample dt %.0e: q_s peaks over %d modes (>= 1e-3 of the "
               "largest): worst CGW error %.2e (mode %d, %.2f Hz), q_s'' "
               "%.2e; base-drive V2 alone worst %.1f %%\n",
               dt, nq, wq, wqs + 1, omS[wqs] / (2 * PI), wqdd, 100 * wv2);
        CHECK(worst_h < 2e-2 && worst_p < 1e-2,
              "sample dt %.0e: CGW interface accelerations vs exact coupled "
              "(history %.2e, peaks %.2e of peak; sampling of y_I'' only)",
              dt, worst_h, worst_p);
        CHECK(wq < 1e-2 && wqdd < 2e-2,
              "sample dt %.0e: CGW q_s peaks vs exact coupled (worst %.2e, "
              "q_s'' %.2e)",
              dt, wq, wqdd);
    }
    free(phi_ic), free(omega_c), free(omega_d), free(qddc), free(qdc);
    free(qc), free(Fc), free(Qdd), free(Fl), free(omS), free(xiS), free(Ca);
    free(Hx), free(Hc);
    recover_free(&rec);
    sample_free(&smp);
    return worst_hist;
}

/* ---------------------------------------------------------------------- */
/* c. errors                                                               */

static void test_errors(void)
{
    double om[1] = {10.0}, xi[1] = {0.02}, msi[1] = {2.0}, Mii[1] = {5.0};
    double Om[2] = {0.0, 30.0}, xl[2] = {0.0, 0.02}, Psi[2] = {0.3, 0.2};
    gm_tr_coupled cp = {.S = 1, .L = 2, .ni = 1, .omega_s = om, .xi_s = xi,
                        .m_si = msi, .ldmsi = 1, .M_ii = Mii, .Omega_l = Om,
                        .xi_l = xl, .Psi = Psi, .ldpsi = 1, .M0 = Mii};
    double y[4] = {0, 1, 2, 1}, Q[8] = {0};
    gm_cgw_input in = {.dt = 0.01, .nt = 4, .yI_dd = y, .ldy = 1};
    double px;
    gm_cgw_outputs out = {.peak_xI_dd = &px};
    gm_err e;
    gm_err_clear(&e);
    EXPECT_RC(gm_cgw_run(&cp, &in, &out, &e), GMSS_OK, "small case runs");
    EXPECT_RC(gm_cgw_run(NULL, &in, &out, &e), GMSS_E_ARG, "NULL refused");
    gm_cgw_input b = in;
    b.Qdd_l = Q;
    b.ldq = 2;
    EXPECT_RC(gm_cgw_run(&cp, &b, &out, &e), GMSS_E_ARG,
              "both Qdd_l and yI_dd refused");
    b = in;
    b.dt = -1;
    EXPECT_RC(gm_cgw_run(&cp, &b, &out, &e), GMSS_E_ARG, "dt < 0 refused");
    b = in;
    b.nt = 0;
    EXPECT_RC(gm_cgw_run(&cp, &b, &out, &e), GMSS_E_ARG, "nt = 0 refused");
    double yb[4] = {0, 1, NAN, 1};
    b = in;
    b.yI_dd = yb;
    int rc = gm_cgw_run(&cp, &b, &out, &e);
    CHECK(rc == GMSS_E_ARG && strstr(e.msg, "sample 2"),
          "NaN input sample named (%s)", e.msg);
    gm_tr_coupled c2 = cp;
    c2.S = 0;
    EXPECT_RC(gm_cgw_run(&c2, &in, &out, &e), GMSS_E_ARG, "S = 0 refused");
    c2 = cp;
    c2.ni = 0;
    EXPECT_RC(gm_cgw_run(&c2, &in, &out, &e), GMSS_E_ARG, "ni = 0 refused");
    c2 = cp;
    double bad_om[1] = {-1};
    c2.omega_s = bad_om;
    EXPECT_RC(gm_cgw_run(&c2, &in, &out, &e), GMSS_E_ARG,
              "negative omega_s refused");
    /* a payload heavier than its own rigid mass: Mc not positive definite */
    c2 = cp;
    double big[1] = {100.0};
    c2.m_si = big;
    EXPECT_RC(gm_cgw_run(&c2, &in, &out, &e), GMSS_E_ARG,
              "inconsistent m_si (Mc indefinite) refused");
    gm_cgw_outputs o2 = {.xI_dd = Q, .ldx = 0};
    EXPECT_RC(gm_cgw_run(&cp, &in, &o2, &e), GMSS_E_ARG, "ldx < ni refused");
}

/* ---------------------------------------------------------------------- */
/* d. gmss verify (through gmss demo): the CGW peaks in the JSON summary   */

/* the n numbers of the JSON array that follows key in text */
static int json_array(const char *text, const char *key, double *v, int n)
{
    const char *p = strstr(text, key);
    if (!p)
        return -1;
    p += strlen(key);
    for (int i = 0; i < n; i++) {
        char *end;
        v[i] = strtod(p, &end);
        if (end == p)
            return -1;
        p = end + 1;
    }
    return 0;
}

static void test_cli_verify(void)
{
    const char *exe = getenv("GMSS_EXE");
    if (!exe) {
        printf("# GMSS_EXE not set: gmss verify check skipped\n");
        return;
    }
    char dir[] = "/tmp/gmss_cgw_XXXXXX", cmd[1200];
    if (!mkdtemp(dir)) {
        CHECK(0, "scratch directory");
        return;
    }
    snprintf(cmd, sizeof cmd, "'%s' demo '%s' --json 2>/dev/null", exe, dir);
    FILE *f = popen(cmd, "r");
    size_t cap = 1 << 20, len = 0;
    char *buf = malloc(cap + 1);
    if (f && buf) {
        size_t k;
        while ((k = fread(buf + len, 1, cap - len, f)) > 0 && len < cap)
            len += k;
    }
    int rc = f ? pclose(f) : -1;
    buf[len] = '\0';
    double ex[6], cg[6];
    /* the exact coupled peaks come first in "verify" (after its "start",
       issue 15), then "cgw" */
    const char *vj = strstr(buf, "\"verify\":{");
    int ok = rc == 0 && vj &&
             json_array(vj, "\"interface_accel_peak\":[", ex, 6) == 0 &&
             json_array(buf, "\"cgw\":{\"interface_accel_peak\":[", cg, 6) == 0;
    CHECK(ok, "gmss demo (verify) JSON carries verify.cgw.interface_accel_peak "
              "(exit %d)", rc);
    double w = 0;
    for (int i = 0; ok && i < 6; i++)
        w = fmax(w, fabs(cg[i] - ex[i]) / ex[i]);
    CHECK(ok && w < 1e-3,
          "gmss verify: CGW interface acceleration peaks within 1e-3 of the "
          "exact coupled ones (largest %.2e; T1 %.6g vs %.6g)",
          w, ok ? cg[0] : 0.0, ok ? ex[0] : 0.0);
    free(buf);
    snprintf(cmd, sizeof cmd, "rm -rf '%s'", dir);
    CHECK(system(cmd) == 0, "scratch directory removed");
}

/* Valgrind (check_under_valgrind, check.h): the sample part (two 96 + 60
 * mode coupled solves per time step size) takes most of an hour there;
 * the plain and ASan runs cover it, and every code path of core/cgw.c
 * runs in the parts before it. */
int main(void)
{
    test_errors();
    test_closed_form();
    test_stick();
    if (check_under_valgrind()) {
        printf("# sample part skipped under valgrind (plain and ASan runs "
               "cover it)\n");
    } else {
        double h1 = test_sample(2e-4), h2 = test_sample(1e-4);
        CHECK(h1 > 0 && h2 > 0 && h1 / h2 > 3.0,
              "sample: the CGW - exact difference is second order in dt "
              "(interface history error %.2e at 2e-4, %.2e at 1e-4: %.2fx)",
              h1, h2, h2 > 0 ? h1 / h2 : 0.0);
    }
    test_cli_verify();
    return check_done();
}
