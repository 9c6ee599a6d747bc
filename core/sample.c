/* sample.c — the project's own sample problem; see sample.h and
 * doc/sample.md (model data, the exact modal recursion, sign conventions). */
#include "sample.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "lapack.h"

#define NDN 6
#define TWO_PI 6.283185307179586476925
/* Largest event length in samples: 2e6 x C columns is already ~1.6 GB. */
#define SAMPLE_MAX_NT 2000000L

/* ======================================================================
 * Model data
 * ====================================================================== */

/* LV stages: x range, outer radius (for the cross-section rotary inertia
 * m r^2 / 2 of a thin-walled tube slice about a diameter) and section. */
typedef struct lv_stage {
    double x0, x1, r;
    double EA, EIz, EIy, GJ, rhoA;
} lv_stage;

static const lv_stage LV_STAGES[] = {
    /* x0    x1     r     EA      EIz     EIy     GJ      rhoA */
    {0.0, 14.0, 1.25, 6.0e9, 4.0e9, 4.2e9, 3.0e9, 2600.0}, /* stage 1 */
    {14.0, 24.0, 1.25, 4.0e9, 2.6e9, 2.7e9, 2.0e9, 1200.0}, /* stage 2 */
    {24.0, 28.0, 1.00, 2.5e9, 1.3e9, 1.35e9, 1.0e9, 700.0}, /* stage 3 */
    {28.0, 30.0, 0.90, 1.6e9, 8.0e8, 8.3e8, 6.0e8, 500.0},  /* upper stage */
};
#define LV_NSTAGE ((int)(sizeof LV_STAGES / sizeof LV_STAGES[0]))

/* Concentrated LV masses: engines, interstage rings, payload adapter. */
static const gm_sample_pmass LV_POINT[] = {
    {0, 3000.0, 2000.0, 3000.0, 3000.0},   /* engines + thrust structure */
    {7, 400.0, 600.0, 300.0, 300.0},       /* interstage 1/2 at 14 m */
    {12, 200.0, 200.0, 100.0, 100.0},      /* interstage 2/3 at 24 m */
    {14, 100.0, 80.0, 40.0, 40.0},         /* 3 / upper at 28 m */
    {15, 120.0, 100.0, 50.0, 50.0},        /* payload adapter + sep. ring */
};

static void model_inputs(gm_sample *s)
{
    s->lv_engine_node = 0;
    s->lv_iface_node = GM_SAMPLE_LV_NODES - 1;
    for (int k = 0; k < GM_SAMPLE_LV_NODES; k++)
        s->lv_x[k] = 2.0 * k;
    s->iface_xyz[0] = s->lv_x[s->lv_iface_node];
    s->iface_xyz[1] = s->iface_xyz[2] = 0;
    s->lv_npm = 0;
    for (size_t k = 0; k < sizeof LV_POINT / sizeof LV_POINT[0]; k++)
        s->lv_pm[s->lv_npm++] = LV_POINT[k];
    for (int el = 0; el < GM_SAMPLE_LV_NODES - 1; el++) {
        double xm = 0.5 * (s->lv_x[el] + s->lv_x[el + 1]);
        const lv_stage *st = &LV_STAGES[LV_NSTAGE - 1];
        for (int k = 0; k < LV_NSTAGE; k++)
            if (xm >= LV_STAGES[k].x0 && xm < LV_STAGES[k].x1) {
                st = &LV_STAGES[k];
                break;
            }
        gm_beam_section *p = &s->lv_sec[el];
        p->EA = st->EA;
        p->EIz = st->EIz;
        p->EIy = st->EIy;
        p->GJ = st->GJ;
        p->rhoA = st->rhoA;
        p->rhoIx = st->rhoA * st->r * st->r; /* thin tube polar inertia */
        /* tube wall slice about a diameter: (m/2) r^2 / 2 at each node */
        double m = st->rhoA * (s->lv_x[el + 1] - s->lv_x[el]);
        double ir = 0.5 * m * st->r * st->r / 2;
        s->lv_pm[s->lv_npm++] = (gm_sample_pmass){el, 0, 0, ir, ir};
        s->lv_pm[s->lv_npm++] = (gm_sample_pmass){el + 1, 0, 0, ir, ir};
    }

    /* dummy: one beam element 30 -> 32.5 m and a tip mass */
    s->dummy_x[0] = s->iface_xyz[0];
    s->dummy_x[1] = s->iface_xyz[0] + 2.5;
    s->dummy_sec = (gm_beam_section){2.0e9, 6.0e7, 6.3e7, 5.0e7, 100.0, 25.0};
    s->dummy_tip = (gm_sample_pmass){1, 1500.0, 450.0, 400.0, 400.0};

    /* new spacecraft: central tube along x (nodes 0-5, decks at 1, 3, 5),
     * antenna booms from the middle deck (+y 2.0 m, -y 1.6 m), a mast on the
     * top deck (+z), a tank on a strut (-z) and an equipment box on a
     * bracket. */
    static const double xyz[GM_SAMPLE_SC_NODES][3] = {
        {0.0, 0.0, 0.0}, {0.8, 0.0, 0.0}, {1.6, 0.0, 0.0}, {2.4, 0.0, 0.0},
        {3.2, 0.0, 0.0}, {4.0, 0.0, 0.0}, {2.4, 2.0, 0.0}, {2.4, -1.6, 0.0},
        {4.0, 0.0, 1.2}, {1.6, 0.0, -0.8}, {3.2, -0.6, 0.6},
    };
    for (int k = 0; k < GM_SAMPLE_SC_NODES; k++) {
        s->sc_xyz[k][0] = s->iface_xyz[0] + xyz[k][0];
        s->sc_xyz[k][1] = xyz[k][1];
        s->sc_xyz[k][2] = xyz[k][2];
    }
    const double rt = 0.6; /* tube radius */
    const gm_beam_section tube = {1.2e9, 2.0e8, 2.1e8, 1.6e8, 80.0,
                                  80.0 * rt * rt};
    const gm_beam_section boomp = {3.0e8, 6.0e5, 5.0e5, 4.0e5, 6.0, 0.04};
    const gm_beam_section boomm = {3.0e8, 5.0e5, 4.5e5, 4.0e5, 6.0, 0.04};
    const gm_beam_section mast = {2.0e8, 3.0e5, 3.0e5, 2.5e5, 4.0, 0.02};
    const gm_beam_section strut = {5.0e8, 2.0e6, 2.0e6, 1.5e6, 10.0, 0.1};
    const gm_beam_section brack = {5.0e8, 1.5e6, 1.5e6, 1.0e6, 8.0, 0.08};
    const struct { int a, b; const gm_beam_section *sec; double v[3]; } E[] = {
        {0, 1, &tube, {0, 1, 0}},  {1, 2, &tube, {0, 1, 0}},
        {2, 3, &tube, {0, 1, 0}},  {3, 4, &tube, {0, 1, 0}},
        {4, 5, &tube, {0, 1, 0}},  {3, 6, &boomp, {1, 0, 0}},
        {3, 7, &boomm, {1, 0, 0}}, {5, 8, &mast, {1, 0, 0}},
        {2, 9, &strut, {1, 0, 0}}, {4, 10, &brack, {1, 0, 0}},
    };
    for (int j = 0; j < GM_SAMPLE_SC_ELEMS; j++) {
        gm_sample_elem *el = &s->sc_elem[j];
        memset(el, 0, sizeof *el);
        el->eid = GM_SAMPLE_SC_EID0 + j;
        el->a = E[j].a;
        el->b = E[j].b;
        el->sec = *E[j].sec;
        memcpy(el->vref, E[j].v, sizeof el->vref);
    }
    static const gm_sample_pmass SCP[] = {
        {1, 350.0, 160.0, 85.0, 85.0},  /* lower deck */
        {3, 280.0, 130.0, 70.0, 70.0},  /* middle deck */
        {5, 220.0, 100.0, 55.0, 55.0},  /* upper deck */
        {2, 80.0, 40.0, 30.0, 30.0},    /* propulsion module */
        {4, 70.0, 35.0, 25.0, 25.0},    /* avionics ring */
        {6, 45.0, 3.0, 6.0, 6.0},       /* antenna +y */
        {7, 30.0, 2.0, 4.0, 4.0},       /* antenna -y */
        {8, 18.0, 1.2, 1.2, 0.8},       /* instrument on the mast */
        {9, 160.0, 12.0, 12.0, 12.0},   /* propellant tank */
        {10, 60.0, 3.0, 3.0, 3.0},      /* equipment box */
    };
    s->sc_npm = 0;
    for (size_t k = 0; k < sizeof SCP / sizeof SCP[0]; k++)
        s->sc_pm[s->sc_npm++] = SCP[k];
    /* tube wall rotary inertia about a diameter at the tube's o-set nodes */
    for (int j = 0; j < 5; j++) {
        double ir = 0.5 * tube.rhoA * 0.8 * rt * rt / 2;
        if (j > 0)
            s->sc_pm[s->sc_npm++] = (gm_sample_pmass){j, 0, 0, ir, ir};
        s->sc_pm[s->sc_npm++] = (gm_sample_pmass){j + 1, 0, 0, ir, ir};
    }
}

/* The variants (sample.h): new-SC masses x fm, section stiffnesses x fk. */
static void scale_spacecraft(gm_sample *s, double fm, double fk)
{
    for (int j = 0; j < GM_SAMPLE_SC_ELEMS; j++) {
        gm_beam_section *p = &s->sc_elem[j].sec;
        p->EA *= fk;
        p->EIz *= fk;
        p->EIy *= fk;
        p->GJ *= fk;
        p->rhoA *= fm;
        p->rhoIx *= fm;
    }
    for (int k = 0; k < s->sc_npm; k++) {
        s->sc_pm[k].m *= fm;
        s->sc_pm[k].Ix *= fm;
        s->sc_pm[k].Iy *= fm;
        s->sc_pm[k].Iz *= fm;
    }
    s->sc_mass_scale = fm;
    s->sc_stiff_scale = fk;
}

/* OFFSET (sample.h): the +y antenna (node 6) and its boom (element 5,
 * nodes 3-6) heavier and stiffer by the same factor. */
static void offset_spacecraft(gm_sample *s)
{
    for (int k = 0; k < s->sc_npm; k++)
        if (s->sc_pm[k].node == 6) {
            s->sc_pm[k].m *= GM_SAMPLE_OFFSET_FACTOR;
            s->sc_pm[k].Ix *= GM_SAMPLE_OFFSET_FACTOR;
            s->sc_pm[k].Iy *= GM_SAMPLE_OFFSET_FACTOR;
            s->sc_pm[k].Iz *= GM_SAMPLE_OFFSET_FACTOR;
        }
    for (int j = 0; j < GM_SAMPLE_SC_ELEMS; j++) {
        gm_sample_elem *el = &s->sc_elem[j];
        if (!(el->a == 3 && el->b == 6))
            continue;
        el->sec.EA *= GM_SAMPLE_OFFSET_FACTOR;
        el->sec.EIz *= GM_SAMPLE_OFFSET_FACTOR;
        el->sec.EIy *= GM_SAMPLE_OFFSET_FACTOR;
        el->sec.GJ *= GM_SAMPLE_OFFSET_FACTOR;
    }
}

/* INERTIA (sample.h): roll inertias (Ix of the point masses, rhoIx of the
 * tube along x) and the tube's GJ times fr. */
static void roll_spacecraft(gm_sample *s, double fr)
{
    for (int k = 0; k < s->sc_npm; k++)
        s->sc_pm[k].Ix *= fr;
    for (int j = 0; j < GM_SAMPLE_SC_ELEMS; j++) {
        gm_sample_elem *el = &s->sc_elem[j];
        if (el->b != el->a + 1 || el->b > 5) /* the tube: nodes 0-1-...-5 */
            continue;
        el->sec.rhoIx *= fr;
        el->sec.GJ *= fr;
    }
}

/* ======================================================================
 * 3-D frame element (new spacecraft)
 * ====================================================================== */

/* Local 12x12 stiffness (row-major), DOF order u1 v1 w1 tx1 ty1 tz1 u2 ...
 * Same element as stick.c: plane 1 (v, theta_z = dv/dx) with EIz, plane 2
 * (w, theta_y = -dw/dx) with EIy. */
static void frame_k_local(const gm_beam_section *p, double L, double *k)
{
    memset(k, 0, 144 * sizeof *k);
#define KL(i, j) k[(i) * 12 + (j)]
    double a = p->EA / L, t = p->GJ / L;
    KL(0, 0) = KL(6, 6) = a;
    KL(0, 6) = KL(6, 0) = -a;
    KL(3, 3) = KL(9, 9) = t;
    KL(3, 9) = KL(9, 3) = -t;
    for (int plane = 0; plane < 2; plane++) {
        double EI = plane == 0 ? p->EIz : p->EIy;
        double sg = plane == 0 ? 1.0 : -1.0;
        int v1 = plane == 0 ? 1 : 2, r1 = plane == 0 ? 5 : 4;
        int d[4] = {v1, r1, v1 + 6, r1 + 6};
        double c = EI / (L * L * L), b = sg * 6 * L;
        double m[4][4] = {{12, b, -12, b},
                          {b, 4 * L * L, -b, 2 * L * L},
                          {-12, -b, 12, -b},
                          {b, 2 * L * L, -b, 4 * L * L}};
        for (int i = 0; i < 4; i++)
            for (int j = 0; j < 4; j++)
                KL(d[i], d[j]) = c * m[i][j];
    }
#undef KL
}

static void cross3(const double *a, const double *b, double *c)
{
    c[0] = a[1] * b[2] - a[2] * b[1];
    c[1] = a[2] * b[0] - a[0] * b[2];
    c[2] = a[0] * b[1] - a[1] * b[0];
}

static int frame_geometry(gm_sample *s, gm_err *e)
{
    for (int j = 0; j < GM_SAMPLE_SC_ELEMS; j++) {
        gm_sample_elem *el = &s->sc_elem[j];
        double d[3], e3[3], e2[3];
        for (int c = 0; c < 3; c++)
            d[c] = s->sc_xyz[el->b][c] - s->sc_xyz[el->a][c];
        el->L = sqrt(d[0] * d[0] + d[1] * d[1] + d[2] * d[2]);
        if (!(el->L > 0))
            return gm_err_set(e, GMSS_E_ARG, "sample: element %d has zero "
                              "length", (int)el->eid);
        for (int c = 0; c < 3; c++)
            d[c] /= el->L;
        cross3(d, el->vref, e3);
        double n3 = sqrt(e3[0] * e3[0] + e3[1] * e3[1] + e3[2] * e3[2]);
        if (!(n3 > 1e-6))
            return gm_err_set(e, GMSS_E_ARG, "sample: element %d orientation "
                              "vector is parallel to its axis", (int)el->eid);
        for (int c = 0; c < 3; c++)
            e3[c] /= n3;
        cross3(e3, d, e2);
        for (int c = 0; c < 3; c++) {
            el->R[0 * 3 + c] = d[c];
            el->R[1 * 3 + c] = e2[c];
            el->R[2 * 3 + c] = e3[c];
        }
    }
    return GMSS_OK;
}

/* u_local (12) = T u_basic, T = blockdiag(R, R, R, R). */
static void frame_to_local(const double *R, const double *ug, double *ul)
{
    for (int blk = 0; blk < 4; blk++)
        for (int i = 0; i < 3; i++) {
            double v = 0;
            for (int c = 0; c < 3; c++)
                v += R[i * 3 + c] * ug[blk * 3 + c];
            ul[blk * 3 + i] = v;
        }
}

/* Assemble the new spacecraft into a gm_stick container (dim 3; x = node x
 * coordinate, used by stick_attach to check the merged interface node).
 * Lumped mass as stick.c: m/2 translations per node, local rotary
 * diag(rhoIx L/2, m L^2/24, m L^2/24) rotated to basic; then point masses.
 * Node 0 (interface) is left massless (see sample.h). */
static int frame_build(gm_sample *s, gm_err *e)
{
    gm_stick *st = &s->newsc;
    memset(st, 0, sizeof *st);
    int nn = GM_SAMPLE_SC_NODES, n = nn * NDN;
    st->x = calloc((size_t)nn, sizeof *st->x);
    st->K = calloc((size_t)n * n, sizeof *st->K);
    st->M = calloc((size_t)n * n, sizeof *st->M);
    if (!st->x || !st->K || !st->M) {
        stick_free(st);
        return gm_err_set(e, GMSS_E_NOMEM, "sample: out of memory (new SC)");
    }
    st->dim = 3;
    st->ndn = NDN;
    st->nnode = nn;
    st->ndof = n;
    for (int k = 0; k < nn; k++)
        st->x[k] = s->sc_xyz[k][0];
    double kl[144], kg[144], tmp[144];
    for (int j = 0; j < GM_SAMPLE_SC_ELEMS; j++) {
        const gm_sample_elem *el = &s->sc_elem[j];
        const double *R = el->R;
        frame_k_local(&el->sec, el->L, kl);
        /* T (12x12 row-major) */
        double T[144] = {0};
        for (int blk = 0; blk < 4; blk++)
            for (int i = 0; i < 3; i++)
                for (int c = 0; c < 3; c++)
                    T[(blk * 3 + i) * 12 + blk * 3 + c] = R[i * 3 + c];
        /* kg = T^T kl T */
        for (int i = 0; i < 12; i++)
            for (int c = 0; c < 12; c++) {
                double v = 0;
                for (int q = 0; q < 12; q++)
                    v += kl[i * 12 + q] * T[q * 12 + c];
                tmp[i * 12 + c] = v;
            }
        for (int i = 0; i < 12; i++)
            for (int c = 0; c < 12; c++) {
                double v = 0;
                for (int q = 0; q < 12; q++)
                    v += T[q * 12 + i] * tmp[q * 12 + c];
                kg[i * 12 + c] = v;
            }
        int dof[12];
        for (int i = 0; i < 6; i++) {
            dof[i] = el->a * NDN + i;
            dof[6 + i] = el->b * NDN + i;
        }
        for (int i = 0; i < 12; i++)
            for (int c = 0; c < 12; c++)
                st->K[dof[i] + (size_t)n * dof[c]] += kg[i * 12 + c];
        /* lumped mass */
        double m = el->sec.rhoA * el->L;
        double Dloc[3] = {el->sec.rhoIx * el->L / 2, m * el->L * el->L / 24,
                          m * el->L * el->L / 24};
        int nodes[2] = {el->a, el->b};
        for (int q = 0; q < 2; q++) {
            int b0 = nodes[q] * NDN;
            for (int c = 0; c < 3; c++)
                st->M[(b0 + c) * (size_t)(n + 1)] += m / 2;
            for (int i = 0; i < 3; i++)
                for (int c = 0; c < 3; c++) {
                    double v = 0;
                    for (int q2 = 0; q2 < 3; q2++)
                        v += R[q2 * 3 + i] * Dloc[q2] * R[q2 * 3 + c];
                    st->M[(b0 + 3 + i) + (size_t)n * (b0 + 3 + c)] += v;
                }
        }
    }
    for (int k = 0; k < s->sc_npm; k++) {
        const gm_sample_pmass *p = &s->sc_pm[k];
        int rc = stick_add_point_mass(st, p->node, p->m, p->Ix, p->Iy, p->Iz,
                                      e);
        if (rc) {
            stick_free(st);
            return rc;
        }
    }
    /* interface node massless */
    int rc = stick_clear_node_mass(st, 0, e);
    if (rc)
        stick_free(st);
    return rc;
}

void sample_cbar_force(const gm_sample_elem *el, const double *ue,
                       double *out)
{
    double kl[144], ul[12], f[12];
    frame_k_local(&el->sec, el->L, kl);
    frame_to_local(el->R, ue, ul);
    for (int i = 0; i < 12; i++) {
        double v = 0;
        for (int j = 0; j < 12; j++)
            v += kl[i * 12 + j] * ul[j];
        f[i] = v;
    }
    /* f = forces the nodes apply on the element (local).  Internal
     * resultants on the positive face: end A = -f_A, end B = +f_B. */
    out[0] = -f[5];  /* BM1A: moment about e3 (plane 1) at A */
    out[1] = -f[4];  /* BM2A: moment about e2 (plane 2) at A */
    out[2] = f[11];  /* BM1B */
    out[3] = f[10];  /* BM2B */
    out[4] = f[7];   /* TS1: shear along e2 */
    out[5] = f[8];   /* TS2: shear along e3 */
    out[6] = f[6];   /* AF: axial, tension positive */
    out[7] = f[9];   /* TRQ: torque about e1 */
}

/* ======================================================================
 * Exact modal SDOF recursion (first-order hold)
 * ====================================================================== */

/* qdd + 2 z w qd + w^2 q = f,  f(tau) = a + b tau on [0, dt],
 * a = f_k, b = (f_{k+1} - f_k)/dt.  Particular solution of a linear force:
 *   q_p(tau) = (a + b tau)/w^2 - 2 z b / w^3,  qd_p = b / w^2.
 * Full solution x = x_p + e^{A tau}(x_k - x_p(0)), so
 *   x_{k+1} = x_p(dt) + E (x_k - x_p(0)),   E = e^{A dt}
 * with, for wd = w sqrt(1 - z^2), g = e^{-z w dt}, c = cos wd dt,
 * sn = sin wd dt:
 *   E11 = g (c + z w / wd sn)   E12 = g sn / wd
 *   E21 = -g w^2 / wd sn        E22 = g (c - z w / wd sn).
 * Rigid-body (w = 0): qd_{k+1} = qd_k + dt (f_k + f_{k+1})/2,
 *   q_{k+1} = q_k + dt qd_k + dt^2 (2 f_k + f_{k+1})/6.
 * qdd_k = f_k - 2 z w qd_k - w^2 q_k (the equation of motion). */
void sample_sdof_foh(double omega, double zeta, double dt, long nt,
                     const double *f, long fstride, double *q, double *qd,
                     double *qdd, long stride)
{
    sample_sdof_foh_from(omega, zeta, dt, nt, f, fstride, 0, 0, q, qd, qdd,
                         stride);
}

void sample_sdof_foh_from(double omega, double zeta, double dt, long nt,
                          const double *f, long fstride, double x0,
                          double v0, double *q, double *qd, double *qdd,
                          long stride)
{
    if (nt < 1)
        return;
    double x = x0, v = v0;
    if (omega < TWO_PI * GM_SAMPLE_RIGID_HZ) {
        for (long k = 0; k < nt; k++) {
            double fk = f[k * fstride];
            q[k * stride] = x;
            qd[k * stride] = v;
            qdd[k * stride] = fk;
            if (k + 1 < nt) {
                double f1 = f[(k + 1) * fstride];
                x += dt * v + dt * dt * (2 * fk + f1) / 6;
                v += dt * (fk + f1) / 2;
            }
        }
        return;
    }
    double w = omega, z = zeta, w2 = w * w;
    double wd = w * sqrt(1 - z * z);
    double g = exp(-z * w * dt), c = cos(wd * dt), sn = sin(wd * dt);
    double E11 = g * (c + z * w / wd * sn), E12 = g * sn / wd;
    double E21 = -g * w2 / wd * sn, E22 = g * (c - z * w / wd * sn);
    for (long k = 0; k < nt; k++) {
        double fk = f[k * fstride];
        q[k * stride] = x;
        qd[k * stride] = v;
        qdd[k * stride] = fk - 2 * z * w * v - w2 * x;
        if (k + 1 < nt) {
            double b = (f[(k + 1) * fstride] - fk) / dt;
            double qp0 = (fk - 2 * z * b / w) / w2, vp = b / w2;
            double qp1 = qp0 + b * dt / w2;
            double dx = x - qp0, dv = v - vp;
            x = qp1 + E11 * dx + E12 * dv;
            v = vp + E21 * dx + E22 * dv;
        }
    }
}

/* ======================================================================
 * Small helpers
 * ====================================================================== */

static int table_alloc(gm_table *t, const char *name, int nrow, int ncol,
                       gm_err *e)
{
    memset(t, 0, sizeof *t);
    snprintf(t->name, sizeof t->name, "%s", name);
    t->colname = gm_calloc_array((size_t)ncol, sizeof *t->colname);
    t->data = gm_calloc_array((size_t)nrow * (size_t)ncol, sizeof *t->data);
    if (!t->colname || !t->data) {
        gm_table_free(t);
        return gm_err_set(e, GMSS_E_NOMEM, "sample: out of memory for table "
                          "%s (%d x %d)", name, nrow, ncol);
    }
    t->nrow = nrow;
    t->ncol = ncol;
    return GMSS_OK;
}

static void colname(gm_table *t, int c, const char *fmt, int k)
{
    snprintf(t->colname[c], GM_NAME_MAX, fmt, k);
}

static const char *const COMP6[6] = {"T1", "T2", "T3", "R1", "R2", "R3"};

static int count_rigid(int n, const double *lambda)
{
    double w0 = TWO_PI * GM_SAMPLE_RIGID_HZ;
    int r = 0;
    for (int k = 0; k < n; k++)
        if (lambda[k] < w0 * w0)
            r++;
    return r;
}

static double freq_hz(double lambda)
{
    return lambda > 0 ? sqrt(lambda) / TWO_PI : 0;
}

/* Free-free eigen-solution of a model; checks 6 rigid modes. */
static int eigen_free(const gm_stick *m, const char *what, double **lam,
                      double **phi, gm_err *e)
{
    int n = m->ndof;
    *lam = gm_calloc_array((size_t)n, sizeof **lam);
    *phi = gm_calloc_array((size_t)n * n, sizeof **phi);
    if (!*lam || !*phi)
        return gm_err_set(e, GMSS_E_NOMEM, "sample: out of memory (%s)",
                          what);
    int rc = stick_eigen(n, m->K, m->M, *lam, *phi, e);
    if (rc)
        return gm_err_prefix(e, "sample: %s: ", what);
    int nr = count_rigid(n, *lam);
    if (nr != 6)
        return gm_err_set(e, GMSS_E_NUMERIC, "sample: %s free-free has %d "
                          "modes below %g Hz (want 6 rigid-body modes)", what,
                          nr, GM_SAMPLE_RIGID_HZ);
    return GMSS_OK;
}

/* Modal table of a cantilevered spacecraft. */
static int cant_tables(const gm_cantilever *c, double zeta, const char *name,
                       const char *mname, gm_table *modes, gm_table *mass,
                       gm_err *e)
{
    /* 11 columns: mode freq_hz eigenvalue zeta m_T1..m_R3 genmass (the
       shapes are unit modal mass; the column says so, since a punch file
       carries no generalized mass) */
    int rc = table_alloc(modes, name, c->nmode, 11, e);
    if (rc)
        return rc;
    snprintf(modes->colname[0], GM_NAME_MAX, "mode");
    snprintf(modes->colname[1], GM_NAME_MAX, "freq_hz");
    snprintf(modes->colname[2], GM_NAME_MAX, "eigenvalue");
    snprintf(modes->colname[3], GM_NAME_MAX, "zeta");
    for (int k = 0; k < 6; k++)
        snprintf(modes->colname[4 + k], GM_NAME_MAX, "m_%s", COMP6[k]);
    snprintf(modes->colname[10], GM_NAME_MAX, "genmass");
    for (int d = 0; d < c->nmode; d++) {
        double *row = modes->data + (size_t)d * 11;
        row[10] = 1.0;
        row[0] = d + 1;
        row[1] = freq_hz(c->lambda[d]);
        row[2] = c->lambda[d];
        row[3] = zeta;
        for (int k = 0; k < 6; k++)
            row[4 + k] = c->m_di[d + (size_t)c->nmode * k];
    }
    rc = table_alloc(mass, mname, 6, 6, e);
    if (rc)
        return rc;
    for (int k = 0; k < 6; k++)
        snprintf(mass->colname[k], GM_NAME_MAX, "%s", COMP6[k]);
    for (int i = 0; i < 6; i++)
        for (int j = 0; j < 6; j++)
            mass->data[i * 6 + j] = c->M_ii[i + 6 * j];
    return GMSS_OK;
}

static int modeset_alloc(gm_modeset *m, const char *title, int nmode,
                         int npoint, gm_err *e)
{
    memset(m, 0, sizeof *m);
    m->subcase = 1;
    snprintf(m->title, sizeof m->title, "%s", title);
    snprintf(m->source_table, sizeof m->source_table, "EIGENVECTOR");
    m->mode = gm_calloc_array((size_t)nmode, sizeof *m->mode);
    m->point = gm_calloc_array((size_t)npoint, sizeof *m->point);
    m->shape = gm_calloc_array((size_t)nmode * npoint * 6, sizeof *m->shape);
    if (!m->mode || !m->point || !m->shape) {
        gm_modeset_free(m);
        return gm_err_set(e, GMSS_E_NOMEM, "sample: out of memory (%s)",
                          title);
    }
    m->nmode = nmode;
    m->npoint = npoint;
    return GMSS_OK;
}

static void set_mode(gm_mode *md, int k, double lambda)
{
    md->id = k + 1;
    md->order = k + 1;
    md->eigenvalue = lambda;
    md->radians = lambda > 0 ? sqrt(lambda) : 0;
    md->cycles = md->radians / TWO_PI;
    md->genmass = 1.0;
    md->genstiff = lambda;
}

/* ======================================================================
 * Build steps
 * ====================================================================== */

static int build_models(gm_sample *s, gm_err *e)
{
    int rc = stick_beam_build(3, GM_SAMPLE_LV_NODES, s->lv_x, s->lv_sec,
                              &s->lv, e);
    for (int k = 0; !rc && k < s->lv_npm; k++) {
        const gm_sample_pmass *p = &s->lv_pm[k];
        rc = stick_add_point_mass(&s->lv, p->node, p->m, p->Ix, p->Iy, p->Iz,
                                  e);
    }
    if (!rc)
        rc = stick_rigid_mass(&s->lv, s->iface_xyz, s->lv_Mrr, e);
    if (!rc)
        rc = stick_beam_build(3, 2, s->dummy_x, &s->dummy_sec, &s->dummy, e);
    if (!rc)
        rc = stick_add_point_mass(&s->dummy, 1, s->dummy_tip.m,
                                  s->dummy_tip.Ix, s->dummy_tip.Iy,
                                  s->dummy_tip.Iz, e);
    if (!rc) /* interface node massless */
        rc = stick_clear_node_mass(&s->dummy, 0, e);
    if (rc)
        return gm_err_prefix(e, "sample: ");
    rc = frame_geometry(s, e);
    if (!rc)
        rc = frame_build(s, e);
    if (!rc)
        rc = stick_attach(&s->lv, s->lv_iface_node, &s->dummy, 0,
                          &s->composite, NULL, e);
    if (!rc)
        rc = stick_attach(&s->lv, s->lv_iface_node, &s->newsc, 0,
                          &s->coupled, s->coupled_sc_node, e);
    if (rc)
        return gm_err_prefix(e, "sample: ");
    return GMSS_OK;
}

static int build_composite(gm_sample *s, gm_err *e)
{
    int rc = eigen_free(&s->composite, "composite LV + dummy",
                        &s->comp_lambda, &s->comp_phi, e);
    if (rc)
        return rc;
    int C = s->composite.ndof;
    s->ncomp = C;
    s->comp_nrigid = count_rigid(C, s->comp_lambda);
    s->comp_zeta = gm_calloc_array((size_t)C, sizeof *s->comp_zeta);
    if (!s->comp_zeta)
        return gm_err_set(e, GMSS_E_NOMEM, "sample: out of memory");
    for (int k = 0; k < C; k++)
        s->comp_zeta[k] = s->opts.zeta;
    double fmax = freq_hz(s->comp_lambda[C - 1]);
    if (fmax * s->opts.dt * GM_SAMPLE_MIN_SAMPLES_PER_PERIOD > 1)
        return gm_err_set(e, GMSS_E_ARG, "sample: dt %g s leaves composite "
                          "mode %d (%.6g Hz) fewer than %g samples per "
                          "period; use dt <= %g s", s->opts.dt, C, fmax,
                          GM_SAMPLE_MIN_SAMPLES_PER_PERIOD,
                          1 / (GM_SAMPLE_MIN_SAMPLES_PER_PERIOD * fmax));
    int np = GM_SAMPLE_LV_NODES;
    rc = modeset_alloc(&s->comp_modes, "GMSS SAMPLE COMPOSITE LV + DUMMY "
                       "FREE-FREE", C, np, e);
    if (rc)
        return rc;
    gm_modeset *m = &s->comp_modes;
    for (int p = 0; p < np; p++)
        m->point[p] = (gm_point){GM_SAMPLE_LV_GRID0 + p, GM_POINT_GRID, 0};
    size_t nd = (size_t)C;
    for (int k = 0; k < C; k++) {
        set_mode(&m->mode[k], k, s->comp_lambda[k]);
        for (int p = 0; p < np; p++)
            for (int c = 0; c < 6; c++)
                m->shape[((size_t)k * np + p) * 6 + c] =
                    s->comp_phi[(size_t)p * NDN + c + nd * k];
    }
    rc = table_alloc(&s->comp_summary, "composite_modes", C, 5, e);
    if (rc)
        return rc;
    const char *cn[5] = {"mode", "freq_hz", "eigenvalue", "genmass", "zeta"};
    for (int c = 0; c < 5; c++)
        snprintf(s->comp_summary.colname[c], GM_NAME_MAX, "%s", cn[c]);
    for (int k = 0; k < C; k++) {
        double *row = s->comp_summary.data + (size_t)k * 5;
        row[0] = k + 1;
        row[1] = freq_hz(s->comp_lambda[k]);
        row[2] = s->comp_lambda[k];
        row[3] = 1.0;
        row[4] = s->comp_zeta[k];
    }
    return GMSS_OK;
}

static int build_spacecraft(gm_sample *s, gm_err *e)
{
    const int idof[6] = {0, 1, 2, 3, 4, 5};
    int rc = stick_cantilever(&s->dummy, 6, idof, s->dummy.ndof - 6,
                              &s->dummy_cant, e);
    if (!rc)
        rc = stick_cantilever(&s->newsc, 6, idof, s->newsc.ndof - 6,
                              &s->sc_cant, e);
    if (rc)
        return gm_err_prefix(e, "sample: ");
    rc = cant_tables(&s->dummy_cant, s->opts.zeta, "dummy_modes",
                     "dummy_rigid_mass", &s->dummy_modes, &s->dummy_mass, e);
    if (!rc)
        rc = cant_tables(&s->sc_cant, s->opts.zeta, "newsc_modes",
                         "newsc_rigid_mass", &s->sc_modes_tab, &s->sc_mass,
                         e);
    if (rc)
        return rc;

    /* new SC modes: shapes at every SC grid (interface 116 first, zero) */
    const gm_cantilever *c = &s->sc_cant;
    int S = c->nmode, np = GM_SAMPLE_SC_NODES, no = c->no;
    rc = modeset_alloc(&s->sc_modes, "GMSS SAMPLE NEW SPACECRAFT "
                       "CANTILEVERED", S, np, e);
    if (rc)
        return rc;
    gm_modeset *m = &s->sc_modes;
    m->point[0] = (gm_point){GM_SAMPLE_LV_GRID0 + s->lv_iface_node,
                             GM_POINT_GRID, 0};
    for (int p = 1; p < np; p++)
        m->point[p] = (gm_point){GM_SAMPLE_SC_GRID0 - 1 + p, GM_POINT_GRID,
                                 0};
    for (int k = 0; k < S; k++) {
        set_mode(&m->mode[k], k, c->lambda[k]);
        for (int r = 0; r < no; r++) {
            int dof = c->idof_o[r]; /* node-major SC DOF */
            m->shape[((size_t)k * np + dof / NDN) * 6 + dof % NDN] =
                c->phi[r + (size_t)no * k];
        }
    }
    gm_elemres *er = gm_modeset_add_elemres(m, e);
    if (!er)
        return gm_err_prefix(e, "sample: ");
    int ne = GM_SAMPLE_SC_ELEMS;
    snprintf(er->table, sizeof er->table, "OEF1X");
    snprintf(er->etype, sizeof er->etype, "CBAR");
    er->etype_code = 34;
    er->kind = GM_RES_FORCE;
    er->ncomp = 8;
    er->comp = gm_calloc_array(8, sizeof *er->comp);
    er->eid = gm_calloc_array((size_t)ne, sizeof *er->eid);
    er->sub = gm_calloc_array((size_t)ne, sizeof *er->sub);
    er->value = gm_calloc_array((size_t)S * ne * 8, sizeof *er->value);
    if (!er->comp || !er->eid || !er->sub || !er->value)
        return gm_err_set(e, GMSS_E_NOMEM, "sample: out of memory");
    er->nitem = ne;
    er->nmode = S;
    static const char *const CB[8] = {"BM1A", "BM2A", "BM1B", "BM2B",
                                      "TS1",  "TS2",  "AF",   "TRQ"};
    for (int k = 0; k < 8; k++)
        snprintf(er->comp[k], GM_NAME_MAX, "%s", CB[k]);
    for (int j = 0; j < ne; j++)
        er->eid[j] = s->sc_elem[j].eid;
    for (int k = 0; k < S; k++) {
        const double *sh = m->shape + (size_t)k * np * 6;
        for (int j = 0; j < ne; j++) {
            const gm_sample_elem *el = &s->sc_elem[j];
            double ue[12];
            memcpy(ue, sh + (size_t)el->a * 6, 6 * sizeof *ue);
            memcpy(ue + 6, sh + (size_t)el->b * 6, 6 * sizeof *ue);
            sample_cbar_force(el, ue, er->value + ((size_t)k * ne + j) * 8);
        }
    }
    return GMSS_OK;
}

/* The LTM run of the new spacecraft (method §1.4), what a NASTRAN SOL 101
 * of the cantilevered spacecraft with one static subcase per interface
 * direction gives: subcase j (1..6 = T1..R3) carries the inertial loads of
 * a unit interface acceleration in +j, -(M_oo phi_R + M_oi) e_j (the
 * rigid-body acceleration field [phi_R; I] e_j), solved on the sample's own
 * K_oo (dense LU, not the modes): u_o = -K_oo^-1 (M_oo phi_R + M_oi) e_j;
 * the CBAR forces of u by sample_cbar_force, the displacements at every SC
 * grid (the interface 116 fixed: zero). */
static int build_ltm(gm_sample *s, gm_err *e)
{
    const gm_cantilever *c = &s->sc_cant;
    const gm_stick *sc = &s->newsc;
    int no = c->no, n = sc->ndof, np = GM_SAMPLE_SC_NODES;
    double *K = gm_calloc_array((size_t)no * no, sizeof *K);
    double *B = gm_calloc_array((size_t)no * 6, sizeof *B);
    gm_lapack_int *ip = gm_calloc_array((size_t)no, sizeof *ip);
    int rc = GMSS_OK;
    if (!K || !B || !ip) {
        rc = gm_err_set(e, GMSS_E_NOMEM, "sample: out of memory (LTM)");
        goto done;
    }
    for (int j = 0; j < no; j++)
        for (int i = 0; i < no; i++)
            K[i + (size_t)no * j] =
                sc->K[c->idof_o[i] + (size_t)n * c->idof_o[j]];
    for (int a = 0; a < 6; a++) /* interface DOFs are 0..5 of the frame */
        for (int i = 0; i < no; i++) {
            double v = sc->M[c->idof_o[i] + (size_t)n * a];
            for (int j = 0; j < no; j++)
                v += sc->M[c->idof_o[i] + (size_t)n * c->idof_o[j]] *
                     c->phi_R[j + (size_t)no * a];
            B[i + (size_t)no * a] = -v; /* inertial load of +1 along a */
        }
    gm_lapack_int N = no, six = 6, info = 0;
    dgesv_(&N, &six, K, &N, ip, B, &N, &info);
    if (info) {
        rc = gm_err_set(e, GMSS_E_NUMERIC, "sample: LTM static solution: "
                        "K_oo singular (dgesv info %d)", (int)info);
        goto done;
    }
    static const char *const dir[6] = {"T1", "T2", "T3", "R1", "R2", "R3"};
    static const char *const CB[8] = {"BM1A", "BM2A", "BM1B", "BM2B",
                                      "TS1",  "TS2",  "AF",   "TRQ"};
    int ne = GM_SAMPLE_SC_ELEMS;
    for (int a = 0; a < 6 && !rc; a++) {
        gm_resultset *rs = gm_results_add_set(&s->sc_ltm, e);
        gm_gridres *g = rs ? gm_resultset_add_gridres(rs, e) : NULL;
        gm_elemres *er = g ? gm_resultset_add_elemres(rs, e) : NULL;
        if (!er) {
            rc = gm_err_prefix(e, "sample: LTM: ");
            break;
        }
        rs->subcase = a + 1;
        snprintf(rs->title, sizeof rs->title, "GMSS SAMPLE NEW SPACECRAFT "
                 "LTM (CANTILEVERED AT GRID 116)");
        snprintf(rs->subtitle, sizeof rs->subtitle, "UNIT INTERFACE "
                 "ACCELERATION +%s: INERTIAL LOADS -M PHI_R", dir[a]);
        snprintf(rs->label, sizeof rs->label, "SUBCASE %d = INTERFACE "
                 "COMPONENT %d", a + 1, a + 1);
        g->quantity = GM_QTY_DISPLACEMENT;
        g->npoint = np;
        g->point = gm_calloc_array((size_t)np, sizeof *g->point);
        g->value = gm_calloc_array((size_t)np * 6, sizeof *g->value);
        snprintf(er->table, sizeof er->table, "OEF1X");
        snprintf(er->etype, sizeof er->etype, "CBAR");
        er->etype_code = 34;
        er->kind = GM_RES_FORCE;
        er->ncomp = 8;
        er->nitem = ne;
        er->nmode = 1;
        er->comp = gm_calloc_array(8, sizeof *er->comp);
        er->eid = gm_calloc_array((size_t)ne, sizeof *er->eid);
        er->sub = gm_calloc_array((size_t)ne, sizeof *er->sub);
        er->value = gm_calloc_array((size_t)ne * 8, sizeof *er->value);
        if (!g->point || !g->value || !er->comp || !er->eid || !er->sub ||
            !er->value) {
            rc = gm_err_set(e, GMSS_E_NOMEM, "sample: out of memory (LTM)");
            break;
        }
        for (int p = 0; p < np; p++)
            g->point[p] = s->sc_modes.point[p];
        for (int i = 0; i < no; i++) /* node-major SC DOF, node 0 = 116 */
            g->value[c->idof_o[i]] = B[i + (size_t)no * a];
        for (int k = 0; k < 8; k++)
            snprintf(er->comp[k], GM_NAME_MAX, "%s", CB[k]);
        for (int j = 0; j < ne; j++) {
            const gm_sample_elem *el = &s->sc_elem[j];
            double ue[12];
            er->eid[j] = el->eid;
            memcpy(ue, g->value + (size_t)el->a * 6, 6 * sizeof *ue);
            memcpy(ue + 6, g->value + (size_t)el->b * 6, 6 * sizeof *ue);
            sample_cbar_force(el, ue, er->value + (size_t)j * 8);
        }
    }
done:
    free(K);
    free(B);
    free(ip);
    return rc;
}

/* Thrust transient at the engine grid, basic frame (see sample.h). */
static void event_load(const gm_sample_opts *o, double t, double *F)
{
    if (o->variant == GM_SAMPLE_CUTOFF) { /* engine cut-off, issue 15 */
        double tc = t - GM_SAMPLE_CUTOFF_T, r = 1.0;
        if (tc > 0)
            r = tc < o->rise_time
                    ? 0.5 * (1 + cos((TWO_PI / 2) * tc / o->rise_time))
                    : 0.0;
        double on = tc > 0 ? 1.0 : 0.0;
        F[0] = o->thrust * (r + 4 * o->osc_amp * r * (1 - r) *
                                    sin(TWO_PI * o->osc_hz * tc) * on);
        F[1] = o->lat_amp * o->thrust * (1 - r) *
               sin(TWO_PI * o->lat_hz * tc) * on;
        F[2] = 0.5 * o->lat_amp * o->thrust * r;
        return;
    }
    double r = t < o->rise_time ? 0.5 * (1 - cos((TWO_PI / 2) * t / o->rise_time))
                                : 1.0;
    F[0] = o->thrust * r * (1 + o->osc_amp * sin(TWO_PI * o->osc_hz * t));
    F[1] = o->lat_amp * o->thrust * r * sin(TWO_PI * o->lat_hz * t);
    F[2] = 0.5 * o->lat_amp * o->thrust * r;
}

/* The elastic mode (of n, shapes phi ld x n) with the largest
 * |phi(da) phi(db)| — the mode through which a load at DOF da moves DOF db
 * most; returns its frequency in Hz. */
static double dominant_mode_hz(int n, const double *lam, const double *phi,
                               size_t ld, int da, int db)
{
    double best = -1, hz = 0, w0 = TWO_PI * GM_SAMPLE_RIGID_HZ;
    for (int k = 0; k < n; k++) {
        if (lam[k] < w0 * w0)
            continue;
        double a = fabs(phi[da + ld * k] * phi[db + ld * k]);
        if (a > best) {
            best = a;
            hz = freq_hz(lam[k]);
        }
    }
    return hz;
}

/* The initial displacement of a modal coordinate (frequency^2 lam, first
 * modal force f0): 0 from rest; in the CUTOFF variant the static
 * deflection f0 / lam of an elastic mode (rigid modes: 0, their
 * acceleration f0 is the steady one). */
static double start_x0(const gm_sample *s, double lam, double f0)
{
    double w0 = TWO_PI * GM_SAMPLE_RIGID_HZ;
    if (s->opts.variant != GM_SAMPLE_CUTOFF || lam < w0 * w0)
        return 0.0;
    return f0 / lam;
}

static int build_event(gm_sample *s, long nt, gm_err *e)
{
    int C = s->ncomp, rc;
    size_t ld = (size_t)s->composite.ndof;
    int d0 = s->lv_engine_node * NDN, di = s->lv_iface_node * NDN;
    if (s->opts.osc_hz == 0)
        s->opts.osc_hz = 0.98 * dominant_mode_hz(C, s->comp_lambda,
                                                 s->comp_phi, ld, d0 + 0,
                                                 di + 0);
    if (s->opts.lat_hz == 0)
        s->opts.lat_hz = 1.02 * dominant_mode_hz(C, s->comp_lambda,
                                                 s->comp_phi, ld, d0 + 1,
                                                 di + 1);
    rc = table_alloc(&s->event_force, "event_force", (int)nt, 4, e);
    if (!rc)
        rc = table_alloc(&s->event_qddot, "event_qddot", (int)nt, C + 1, e);
    if (!rc)
        rc = table_alloc(&s->event_q, "event_q", (int)nt, C + 1, e);
    if (!rc)
        rc = table_alloc(&s->event_qdot, "event_qdot", (int)nt, C + 1, e);
    if (rc)
        return rc;
    snprintf(s->event_force.colname[0], GM_NAME_MAX, "time");
    for (int c = 0; c < 3; c++)
        snprintf(s->event_force.colname[1 + c], GM_NAME_MAX, "F_%s",
                 COMP6[c]);
    gm_table *h[3] = {&s->event_qddot, &s->event_q, &s->event_qdot};
    const char *pre[3] = {"qdd_%d", "q_%d", "qd_%d"};
    for (int j = 0; j < 3; j++) {
        snprintf(h[j]->colname[0], GM_NAME_MAX, "time");
        for (int k = 0; k < C; k++)
            colname(h[j], k + 1, pre[j], k + 1);
    }
    double *fm = gm_calloc_array((size_t)nt * C, sizeof *fm);
    if (!fm)
        return gm_err_set(e, GMSS_E_NOMEM, "sample: out of memory (event)");
    for (long k = 0; k < nt; k++) {
        double t = k * s->opts.dt, F[3];
        event_load(&s->opts, t, F);
        double *row = s->event_force.data + k * 4;
        row[0] = t;
        for (int c = 0; c < 3; c++)
            row[1 + c] = F[c];
        for (int j = 0; j < 3; j++)
            h[j]->data[k * (C + 1)] = t;
        for (int m = 0; m < C; m++) { /* modal force phi_c^T F */
            const double *ph = s->comp_phi + ld * m + d0;
            fm[k * C + m] = ph[0] * F[0] + ph[1] * F[1] + ph[2] * F[2];
        }
    }
    for (int m = 0; m < C; m++)
        sample_sdof_foh_from(sqrt(fmax(s->comp_lambda[m], 0)),
                             s->comp_zeta[m], s->opts.dt, nt, fm + m, C,
                             start_x0(s, s->comp_lambda[m], fm[m]), 0,
                             s->event_q.data + 1 + m,
                             s->event_qdot.data + 1 + m,
                             s->event_qddot.data + 1 + m, C + 1);
    free(fm);
    return GMSS_OK;
}

/* Free-free LV with a rigid mass Mnode (NULL: none) at the interface:
 * frequencies and interface shapes. */
static int build_ref_lv(gm_sample *s, const double *Mnode, const char *name,
                        gm_table *t, gm_err *e)
{
    gm_stick lv;
    int rc = stick_beam_build(3, GM_SAMPLE_LV_NODES, s->lv_x, s->lv_sec, &lv,
                              e);
    if (rc)
        return gm_err_prefix(e, "sample: %s: ", name);
    memcpy(lv.M, s->lv.M, (size_t)lv.ndof * lv.ndof * sizeof *lv.M);
    if (Mnode)
        rc = stick_add_node_mass(&lv, s->lv_iface_node, Mnode, e);
    double *lam = NULL, *phi = NULL;
    if (!rc)
        rc = eigen_free(&lv, name, &lam, &phi, e);
    int n = lv.ndof;
    if (!rc)
        rc = table_alloc(t, name, n, 9, e);
    if (!rc) {
        const char *cn[3] = {"mode", "freq_hz", "eigenvalue"};
        for (int c = 0; c < 3; c++)
            snprintf(t->colname[c], GM_NAME_MAX, "%s", cn[c]);
        for (int c = 0; c < 6; c++)
            snprintf(t->colname[3 + c], GM_NAME_MAX, "phi_%s", COMP6[c]);
        int di = s->lv_iface_node * NDN;
        for (int k = 0; k < n; k++) {
            double *row = t->data + (size_t)k * 9;
            row[0] = k + 1;
            row[1] = freq_hz(lam[k]);
            row[2] = lam[k];
            for (int c = 0; c < 6; c++)
                row[3 + c] = phi[di + c + (size_t)n * k];
        }
    }
    free(lam);
    free(phi);
    stick_free(&lv);
    return rc;
}

/* Exact coupled transient of LV + new SC (all modes of the assembled
 * model, modal damping zeta), same forcing.  Peaks of q_s (projected from
 * the SC's relative motion), member forces and interface accelerations. */
static int build_ref_coupled(gm_sample *s, long nt, gm_err *e)
{
    double *lam = NULL, *phi = NULL, *fm = NULL, *Q = NULL, *Qd = NULL,
           *Qdd = NULL, *P = NULL, *PR = NULL;
    int rc = eigen_free(&s->coupled, "coupled LV + new SC", &lam, &phi, e);
    if (rc)
        goto done;
    int N = s->coupled.ndof, S = s->sc_cant.nmode, no = s->sc_cant.no;
    size_t ld = (size_t)N;
    int d0 = s->lv_engine_node * NDN;
    fm = gm_calloc_array((size_t)nt * N, sizeof *fm);
    Q = gm_calloc_array((size_t)nt * N, sizeof *Q);
    Qd = gm_calloc_array((size_t)nt * N, sizeof *Qd);
    Qdd = gm_calloc_array((size_t)nt * N, sizeof *Qdd);
    P = gm_calloc_array((size_t)S * no, sizeof *P);
    PR = gm_calloc_array((size_t)S * 6, sizeof *PR);
    if (!fm || !Q || !Qd || !Qdd || !P || !PR) {
        rc = gm_err_set(e, GMSS_E_NOMEM, "sample: out of memory (coupled)");
        goto done;
    }
    for (long k = 0; k < nt; k++) {
        double F[3];
        event_load(&s->opts, k * s->opts.dt, F);
        for (int m = 0; m < N; m++) {
            const double *ph = phi + ld * m + d0;
            fm[k * N + m] = ph[0] * F[0] + ph[1] * F[1] + ph[2] * F[2];
        }
    }
    for (int m = 0; m < N; m++)
        sample_sdof_foh_from(sqrt(fmax(lam[m], 0)), s->opts.zeta, s->opts.dt,
                             nt, fm + m, N, start_x0(s, lam[m], fm[m]), 0,
                             Q + m, Qd + m, Qdd + m, N);
    /* P = phi_s^T M_oo (S x no), PR = P phi_R (S x 6): q_s = P u_o - PR u_i
     * (method.md §1: the SC's relative motion u_o - phi_R u_i). */
    const gm_cantilever *c = &s->sc_cant;
    int nsc = s->newsc.ndof;
    for (int k = 0; k < S; k++)
        for (int r = 0; r < no; r++) {
            double v = 0;
            for (int q = 0; q < no; q++)
                v += c->phi[q + (size_t)no * k] *
                     s->newsc.M[c->idof_o[q] + (size_t)nsc * c->idof_o[r]];
            P[k + (size_t)S * r] = v;
        }
    for (int k = 0; k < S; k++)
        for (int i = 0; i < 6; i++) {
            double v = 0;
            for (int r = 0; r < no; r++)
                v += P[k + (size_t)S * r] * c->phi_R[r + (size_t)no * i];
            PR[k + (size_t)S * i] = v;
        }
    /* coupled DOF of every SC DOF */
    int nsd = GM_SAMPLE_SC_NODES * NDN;
    int *cdof = gm_calloc_array((size_t)nsd, sizeof *cdof);
    double *qpk = gm_calloc_array((size_t)S, sizeof *qpk);
    double *qtk = gm_calloc_array((size_t)S, sizeof *qtk);
    /* the SC DOFs' rows of phi (nsd x N), the SC physical motion of every
     * step U = Pc Q^T (nsd x nt), q_s = Pq U with Pq = [-PR | P at the
     * o-set columns] (S x nsd), the interface acceleration A = Pc(0:6) Qdd^T:
     * three products instead of strided dot products per step (the loop
     * was most of the sample's time, and of its tests' under valgrind) */
    double *Pc = gm_calloc_array((size_t)nsd * N, sizeof *Pc);
    double *Pq = gm_calloc_array((size_t)S * nsd, sizeof *Pq);
    double *U = gm_calloc_array((size_t)nsd * nt, sizeof *U);
    double *Qs = gm_calloc_array((size_t)S * nt, sizeof *Qs);
    double *A = gm_calloc_array((size_t)6 * nt, sizeof *A);
    double mpk[GM_SAMPLE_SC_ELEMS][8] = {{0}};
    double apk[6] = {0}, atk[6] = {0};
    if (!cdof || !qpk || !qtk || !Pc || !Pq || !U || !Qs || !A) {
        rc = gm_err_set(e, GMSS_E_NOMEM, "sample: out of memory (coupled)");
        goto done2;
    }
    for (int j = 0; j < nsd; j++)
        cdof[j] = s->coupled_sc_node[j / NDN] * NDN + j % NDN;
    for (int m = 0; m < N; m++)
        for (int j = 0; j < nsd; j++)
            Pc[j + (size_t)nsd * m] = phi[cdof[j] + ld * m];
    for (int i = 0; i < 6; i++)
        for (int kk = 0; kk < S; kk++)
            Pq[kk + (size_t)S * i] -= PR[kk + (size_t)S * i];
    for (int r = 0; r < no; r++)
        for (int kk = 0; kk < S; kk++)
            Pq[kk + (size_t)S * c->idof_o[r]] += P[kk + (size_t)S * r];
    {
        gm_lapack_int ns = nsd, nn = N, nT = (gm_lapack_int)nt, nS = S,
                      six = 6;
        double one = 1, zero = 0;
        dgemm_("N", "N", &ns, &nT, &nn, &one, Pc, &ns, Q, &nn, &zero, U, &ns,
               1, 1);
        dgemm_("N", "N", &nS, &nT, &ns, &one, Pq, &nS, U, &ns, &zero, Qs, &nS,
               1, 1);
        dgemm_("N", "N", &six, &nT, &nn, &one, Pc, &ns, Qdd, &nn, &zero, A,
               &six, 1, 1);
    }
    for (long k = 0; k < nt; k++) {
        double t = k * s->opts.dt;
        const double *uk = U + (size_t)nsd * k;
        for (int i = 0; i < 6; i++) {
            double a = A[(size_t)6 * k + i];
            if (fabs(a) > apk[i]) {
                apk[i] = fabs(a);
                atk[i] = t;
            }
        }
        for (int kk = 0; kk < S; kk++) {
            double v = Qs[(size_t)S * k + kk];
            if (fabs(v) > qpk[kk]) {
                qpk[kk] = fabs(v);
                qtk[kk] = t;
            }
        }
        for (int j = 0; j < GM_SAMPLE_SC_ELEMS; j++) {
            const gm_sample_elem *el = &s->sc_elem[j];
            double ue[12], fo[8];
            memcpy(ue, uk + el->a * NDN, 6 * sizeof *ue);
            memcpy(ue + 6, uk + el->b * NDN, 6 * sizeof *ue);
            sample_cbar_force(el, ue, fo);
            for (int q2 = 0; q2 < 8; q2++)
                mpk[j][q2] = fmax(mpk[j][q2], fabs(fo[q2]));
        }
    }
    rc = table_alloc(&s->ref_qs_peaks, "ref_coupled_qs_peaks", S, 4, e);
    if (!rc)
        rc = table_alloc(&s->ref_member_peaks, "ref_coupled_member_peaks",
                         GM_SAMPLE_SC_ELEMS, 9, e);
    if (!rc)
        rc = table_alloc(&s->ref_iface_accel, "ref_coupled_iface_accel", 6,
                         3, e);
    if (rc)
        goto done2;
    {
        const char *a[4] = {"mode", "freq_hz", "peak_abs_q", "time_of_peak"};
        for (int j = 0; j < 4; j++)
            snprintf(s->ref_qs_peaks.colname[j], GM_NAME_MAX, "%s", a[j]);
        for (int kk = 0; kk < S; kk++) {
            double *row = s->ref_qs_peaks.data + kk * 4;
            row[0] = kk + 1;
            row[1] = freq_hz(c->lambda[kk]);
            row[2] = qpk[kk];
            row[3] = qtk[kk];
        }
        const gm_elemres *er = &s->sc_modes.elemres[0];
        snprintf(s->ref_member_peaks.colname[0], GM_NAME_MAX, "eid");
        for (int q2 = 0; q2 < 8; q2++)
            snprintf(s->ref_member_peaks.colname[1 + q2], GM_NAME_MAX,
                     "peak_%s", er->comp[q2]);
        for (int j = 0; j < GM_SAMPLE_SC_ELEMS; j++) {
            double *row = s->ref_member_peaks.data + j * 9;
            row[0] = s->sc_elem[j].eid;
            for (int q2 = 0; q2 < 8; q2++)
                row[1 + q2] = mpk[j][q2];
        }
        const char *b[3] = {"comp", "peak_abs_accel", "time_of_peak"};
        for (int j = 0; j < 3; j++)
            snprintf(s->ref_iface_accel.colname[j], GM_NAME_MAX, "%s", b[j]);
        for (int i = 0; i < 6; i++) {
            double *row = s->ref_iface_accel.data + i * 3;
            row[0] = i + 1;
            row[1] = apk[i];
            row[2] = atk[i];
        }
    }
done2:
    free(cdof);
    free(Pc);
    free(Pq);
    free(U);
    free(Qs);
    free(A);
    free(qpk);
    free(qtk);
done:
    free(lam);
    free(phi);
    free(fm);
    free(Q);
    free(Qd);
    free(Qdd);
    free(P);
    free(PR);
    return rc;
}

/* ======================================================================
 * Public
 * ====================================================================== */

void sample_opts_default(gm_sample_opts *o)
{
    memset(o, 0, sizeof *o);
    o->dt = 2e-4;
    o->duration = 1.0;
    o->zeta = 0.01;
    o->thrust = 8e5;
    o->rise_time = 0.08;
    o->osc_amp = 0.03;
    o->osc_hz = 0;
    o->lat_amp = 0.01;
    o->lat_hz = 0;
}

void sample_free(gm_sample *s)
{
    if (!s)
        return;
    stick_free(&s->lv);
    stick_free(&s->dummy);
    stick_free(&s->newsc);
    stick_free(&s->composite);
    stick_free(&s->coupled);
    free(s->comp_lambda);
    free(s->comp_phi);
    free(s->comp_zeta);
    gm_modeset_free(&s->comp_modes);
    cantilever_free(&s->dummy_cant);
    cantilever_free(&s->sc_cant);
    gm_modeset_free(&s->sc_modes);
    gm_results_free(&s->sc_ltm);
    gm_table *t[] = {&s->event_force, &s->event_qddot, &s->event_q,
                     &s->event_qdot, &s->comp_summary, &s->dummy_modes,
                     &s->dummy_mass, &s->sc_modes_tab, &s->sc_mass,
                     &s->ref_lv_m0_dummy, &s->ref_lv_m0_zero,
                     &s->ref_qs_peaks, &s->ref_member_peaks,
                     &s->ref_iface_accel};
    for (size_t k = 0; k < sizeof t / sizeof t[0]; k++)
        gm_table_free(t[k]);
    memset(s, 0, sizeof *s);
}

static int finite_pos(double v) { return isfinite(v) && v > 0; }

const char *sample_variant_name(int variant)
{
    switch (variant) {
    case GM_SAMPLE_DEFAULT: return "default";
    case GM_SAMPLE_HEAVY: return "heavy";
    case GM_SAMPLE_TUNED: return "tuned";
    case GM_SAMPLE_CUTOFF: return "cutoff";
    case GM_SAMPLE_OFFSET: return "offset";
    case GM_SAMPLE_INERTIA: return "inertia";
    case GM_SAMPLE_RESONANT: return "resonant";
    case GM_SAMPLE_TRUNCATED: return "truncated";
    default: return NULL;
    }
}

int sample_variant_parse(const char *name)
{
    for (int v = GM_SAMPLE_DEFAULT; name && v < GM_SAMPLE_NVARIANT; v++) {
        const char *n = sample_variant_name(v);
        size_t k = 0;
        while (n[k] && name[k] &&
               (name[k] | 0x20) == n[k]) /* ASCII lower-case compare */
            k++;
        if (!n[k] && !name[k])
            return v;
    }
    return -1;
}

static double frob6(const double *A)
{
    double v = 0;
    for (int k = 0; k < 36; k++)
        v += A[k] * A[k];
    return sqrt(v);
}

/* The thrust oscillation frequency build_event will use. */
static double osc_hz_of(const gm_sample *s)
{
    if (s->opts.osc_hz > 0)
        return s->opts.osc_hz;
    size_t ld = (size_t)s->composite.ndof;
    int d0 = s->lv_engine_node * NDN, di = s->lv_iface_node * NDN;
    return 0.98 * dominant_mode_hz(s->ncomp, s->comp_lambda, s->comp_phi, ld,
                                   d0, di);
}

/* TUNED pair (sample.h): row of ref_lv_m0_dummy (0-based) and SC mode
 * (0-based).  s must hold sc_cant and ref_lv_m0_dummy. */
static void tuned_pair(const gm_sample *s, double osc_hz, int *lrow,
                       int *smode)
{
    const gm_table *t = &s->ref_lv_m0_dummy;
    double pmax = 0;
    for (int r = 0; r < t->nrow; r++)
        if (t->data[(size_t)r * t->ncol + 1] >= GM_SAMPLE_RIGID_HZ)
            pmax = fmax(pmax, fabs(t->data[(size_t)r * t->ncol + 3]));
    double best = INFINITY;
    *lrow = -1;
    for (int r = 0; r < t->nrow; r++) {
        const double *row = t->data + (size_t)r * t->ncol;
        if (row[1] < GM_SAMPLE_RIGID_HZ || fabs(row[3]) < 0.1 * pmax)
            continue;
        if (fabs(row[1] - osc_hz) < best) {
            best = fabs(row[1] - osc_hz);
            *lrow = r;
        }
    }
    const gm_cantilever *c = &s->sc_cant;
    double mbest = -1;
    *smode = -1;
    for (int k = 0; k < c->nmode; k++)
        if (fabs(c->m_di[k]) > mbest) { /* column T1 of m_si */
            mbest = fabs(c->m_di[k]);
            *smode = k;
        }
}

/* What a variant changes (sample.h), found from first builds of the
 * default models: new-SC masses x fm and stiffnesses x fk (HEAVY, TUNED),
 * the offset antenna (OFFSET), roll inertias x fr (INERTIA), the event's
 * oscillations (RESONANT: osc_hz, lat_hz and their amplitudes in o). */
typedef struct variant_mods {
    double fm, fk, fr;
    int offset;
} variant_mods;

/* The elastic row of ref_lv_m0_dummy (0-based) nearest near_hz among those
 * whose interface shape column col (3 = T1, 4 = T2) is at least 10 % of
 * the largest (the modes the interface moves with), -1 if none. */
static int lv_m0_near(const gm_sample *s, int col, double near_hz)
{
    const gm_table *t = &s->ref_lv_m0_dummy;
    double pmax = 0, dbest = INFINITY;
    int best = -1;
    for (int r = 0; r < t->nrow; r++)
        if (t->data[(size_t)r * t->ncol + 1] >= GM_SAMPLE_RIGID_HZ)
            pmax = fmax(pmax, fabs(t->data[(size_t)r * t->ncol + col]));
    for (int r = 0; r < t->nrow; r++) {
        const double *row = t->data + (size_t)r * t->ncol;
        if (row[1] >= GM_SAMPLE_RIGID_HZ && fabs(row[col]) >= 0.1 * pmax &&
            fabs(row[1] - near_hz) < dbest) {
            dbest = fabs(row[1] - near_hz);
            best = r;
        }
    }
    return best;
}

/* Roll inertia M_ii(R1,R1) of the new SC with its roll inertias x fr. */
static int roll_inertia(const gm_sample_opts *o, double fr, double *I,
                        double *lv_roll, gm_err *e)
{
    gm_sample t;
    memset(&t, 0, sizeof t);
    t.opts = *o;
    t.opts.variant = GM_SAMPLE_DEFAULT;
    model_inputs(&t);
    roll_spacecraft(&t, fr);
    int rc = build_models(&t, e);
    if (!rc)
        rc = build_spacecraft(&t, e);
    if (!rc) {
        *I = t.sc_cant.M_ii[3 + 6 * 3];
        *lv_roll = t.lv_Mrr[3 + 6 * 3];
    }
    sample_free(&t);
    return rc;
}

static int variant_setup(gm_sample_opts *o, variant_mods *v, gm_err *e)
{
    v->fm = v->fk = v->fr = 1;
    v->offset = o->variant == GM_SAMPLE_OFFSET;
    if (o->variant == GM_SAMPLE_DEFAULT || o->variant == GM_SAMPLE_OFFSET ||
        o->variant == GM_SAMPLE_CUTOFF || /* cut-off: the event only */
        o->variant == GM_SAMPLE_TRUNCATED) /* truncated: what is written */
        return GMSS_OK;
    if (o->variant == GM_SAMPLE_INERTIA) {
        /* M_ii(R1,R1) = a + fr b (roll inertias scale, the translational
         * masses' m (y^2 + z^2) do not): two builds give a and b */
        double I1, I2, lv;
        int rc = roll_inertia(o, 1, &I1, &lv, e);
        if (!rc)
            rc = roll_inertia(o, 2, &I2, &lv, e);
        if (rc)
            return rc;
        double b = I2 - I1, a = I1 - b;
        v->fr = (GM_SAMPLE_INERTIA_RATIO * lv - a) / b;
        if (!(b > 0) || !(v->fr >= 1))
            return gm_err_set(e, GMSS_E_NUMERIC, "sample: inertia variant: "
                              "roll inertia %g + %g fr cannot reach %g x the "
                              "LV's %g", a, b, GM_SAMPLE_INERTIA_RATIO, lv);
        return GMSS_OK;
    }
    gm_sample t;
    memset(&t, 0, sizeof t);
    t.opts = *o;
    t.opts.variant = GM_SAMPLE_DEFAULT;
    model_inputs(&t);
    int rc = build_models(&t, e);
    if (!rc)
        rc = build_spacecraft(&t, e);
    if (!rc && o->variant == GM_SAMPLE_HEAVY) {
        /* M_ii scales with fm exactly (geometry fixed) */
        double r0 = frob6(t.sc_cant.M_ii) / frob6(t.lv_Mrr);
        if (!(r0 > 0))
            rc = gm_err_set(e, GMSS_E_NUMERIC, "sample: heavy variant: "
                            "mass ratio of the unscaled spacecraft is %g",
                            r0);
        else
            v->fm = v->fk = GM_SAMPLE_HEAVY_MASS_RATIO / r0;
    } else if (!rc) {
        rc = build_composite(&t, e);
        if (!rc)
            rc = build_ref_lv(&t, t.dummy_cant.M_ii, "ref_lv_m0_dummy",
                              &t.ref_lv_m0_dummy, e);
        if (!rc && o->variant == GM_SAMPLE_RESONANT) {
            /* the LV + M0 modes nearest where the default event puts
               its oscillations (build_event) */
            size_t ld = (size_t)t.composite.ndof;
            int d0 = t.lv_engine_node * NDN, di = t.lv_iface_node * NDN;
            double lat = 1.02 * dominant_mode_hz(t.ncomp, t.comp_lambda,
                                                 t.comp_phi, ld, d0 + 1,
                                                 di + 1);
            int ra = lv_m0_near(&t, 3, osc_hz_of(&t)),
                rl = lv_m0_near(&t, 4, lat);
            if (ra < 0 || rl < 0)
                rc = gm_err_set(e, GMSS_E_NUMERIC, "sample: resonant "
                                "variant: no elastic LV + M0 mode");
            else {
                const gm_table *tb = &t.ref_lv_m0_dummy;
                o->osc_hz = tb->data[(size_t)ra * tb->ncol + 1];
                o->lat_hz = tb->data[(size_t)rl * tb->ncol + 1];
                o->osc_amp = GM_SAMPLE_RESONANT_OSC;
                o->lat_amp = GM_SAMPLE_RESONANT_LAT;
            }
        } else if (!rc) {
            int lr, sm;
            tuned_pair(&t, osc_hz_of(&t), &lr, &sm);
            if (lr < 0 || sm < 0)
                rc = gm_err_set(e, GMSS_E_NUMERIC, "sample: tuned variant: "
                                "no axial LV + M0 mode or SC mode found");
            else {
                double fl = t.ref_lv_m0_dummy.data[(size_t)lr *
                                                   t.ref_lv_m0_dummy.ncol + 1];
                double fs = freq_hz(t.sc_cant.lambda[sm]);
                double c = (1 + GM_SAMPLE_TUNED_OFFSET) * fl / fs;
                v->fk = c * c; /* omega^2 scales with the stiffness */
            }
        }
    }
    sample_free(&t);
    return rc;
}

int sample_gpwg(const gm_sample *s, const double ref_xyz[3],
                int32_t ref_point, gm_gpwg *g, gm_err *e)
{
    if (!s || !ref_xyz || !g || !s->newsc.M)
        return gm_err_set(e, GMSS_E_ARG, "sample_gpwg: NULL argument");
    const gm_stick *st = &s->newsc;
    int n = st->ndof, nn = st->nnode;
    /* node-lumped: no mass between two nodes */
    for (int c = 0; c < n; c++)
        for (int r = 0; r < n; r++)
            if (r / NDN != c / NDN && st->M[r + (size_t)n * c] != 0)
                return gm_err_set(e, GMSS_E_ARG, "sample_gpwg: mass term "
                                  "between DOF %d and %d (nodes %d, %d)", r,
                                  c, r / NDN, c / NDN);
    memset(g, 0, sizeof *g);
    double MO[36] = {0};
    for (int p = 0; p < nn; p++) {
        double d[3], D[36] = {0}, Mn[36], T[36];
        for (int k = 0; k < 3; k++)
            d[k] = s->sc_xyz[p][k] - ref_xyz[k];
        for (int k = 0; k < 6; k++)
            D[k + 6 * k] = 1;
        /* translation of the node for a rotation theta of the reference
           point: theta x d = -[d]x theta (column-major D[row + 6 col]) */
        D[0 + 6 * 4] = d[2];
        D[0 + 6 * 5] = -d[1];
        D[1 + 6 * 3] = -d[2];
        D[1 + 6 * 5] = d[0];
        D[2 + 6 * 3] = d[1];
        D[2 + 6 * 4] = -d[0];
        for (int c = 0; c < 6; c++)
            for (int r = 0; r < 6; r++)
                Mn[r + 6 * c] = st->M[(p * NDN + r) + (size_t)n * (p * NDN + c)];
        for (int c = 0; c < 6; c++) /* T = M_n D */
            for (int r = 0; r < 6; r++) {
                double v = 0;
                for (int k = 0; k < 6; k++)
                    v += Mn[r + 6 * k] * D[k + 6 * c];
                T[r + 6 * c] = v;
            }
        for (int c = 0; c < 6; c++) /* MO += D^T T */
            for (int r = 0; r < 6; r++) {
                double v = 0;
                for (int k = 0; k < 6; k++)
                    v += D[k + 6 * r] * T[k + 6 * c];
                MO[r + 6 * c] += v;
            }
    }
    g->present = 1;
    g->ref_point = ref_point;
    for (int r = 0; r < 6; r++) /* symmetrise against rounding */
        for (int c = 0; c < 6; c++)
            g->mo[6 * r + c] = 0.5 * (MO[r + 6 * c] + MO[c + 6 * r]);
    const double *m6 = g->mo;
    for (int k = 0; k < 3; k++) {
        g->s[3 * k + k] = 1;
        g->mass[k] = m6[7 * k];
    }
    double m = g->mass[0];
    double cg[3] = {0, 0, 0};
    if (m > 0) {
        /* rows X, Y, Z of (x, y, z) c.g. */
        g->cg[0 * 3 + 1] = -m6[0 * 6 + 5] / g->mass[0];
        g->cg[0 * 3 + 2] = m6[0 * 6 + 4] / g->mass[0];
        g->cg[1 * 3 + 0] = m6[1 * 6 + 5] / g->mass[1];
        g->cg[1 * 3 + 2] = -m6[1 * 6 + 3] / g->mass[1];
        g->cg[2 * 3 + 0] = -m6[2 * 6 + 4] / g->mass[2];
        g->cg[2 * 3 + 1] = m6[2 * 6 + 3] / g->mass[2];
        cg[0] = g->cg[1 * 3 + 0];
        cg[1] = g->cg[0 * 3 + 1];
        cg[2] = g->cg[0 * 3 + 2];
    }
    double c2 = cg[0] * cg[0] + cg[1] * cg[1] + cg[2] * cg[2];
    double A[9];
    for (int r = 0; r < 3; r++)
        for (int c = 0; c < 3; c++) {
            g->is[3 * r + c] = m6[6 * (3 + r) + 3 + c] -
                               m * ((r == c ? c2 : 0) - cg[r] * cg[c]);
            A[r + 3 * c] = g->is[3 * r + c];
        }
    gm_lapack_int three = 3, lw = 64, info = 0;
    double w[3], work[64];
    dsyev_("V", "L", &three, A, &three, w, work, &lw, &info, 1, 1);
    if (info != 0)
        return gm_err_set(e, GMSS_E_NUMERIC, "sample_gpwg: dsyev info %d",
                          (int)info);
    for (int k = 0; k < 3; k++) {
        g->iq[k] = w[k];
        for (int r = 0; r < 3; r++)
            g->q[3 * r + k] = A[r + 3 * k];
    }
    return GMSS_OK;
}

int sample_build(const gm_sample_opts *o, gm_sample *out, gm_err *e)
{
    if (!out)
        return gm_err_set(e, GMSS_E_ARG, "sample_build: NULL output");
    memset(out, 0, sizeof *out);
    struct timespec t0, t1;
    clock_gettime(CLOCK_MONOTONIC, &t0);
    gm_sample_opts d;
    if (!o) {
        sample_opts_default(&d);
        o = &d;
    }
    if (!finite_pos(o->dt) || !finite_pos(o->duration) ||
        !finite_pos(o->thrust) || !finite_pos(o->rise_time) ||
        !(isfinite(o->osc_amp) && o->osc_amp >= 0) ||
        !(isfinite(o->lat_amp) && o->lat_amp >= 0) ||
        !(isfinite(o->osc_hz) && o->osc_hz >= 0) ||
        !(isfinite(o->lat_hz) && o->lat_hz >= 0) ||
        !(o->zeta >= 0 && o->zeta < 1))
        return gm_err_set(e, GMSS_E_ARG, "sample_build: bad options (dt %g, "
                          "duration %g, zeta %g, thrust %g, rise_time %g, "
                          "osc %g @ %g Hz, lat %g @ %g Hz)", o->dt,
                          o->duration, o->zeta, o->thrust, o->rise_time,
                          o->osc_amp, o->osc_hz, o->lat_amp, o->lat_hz);
    double ntd = floor(o->duration / o->dt + 0.5) + 1;
    if (ntd > SAMPLE_MAX_NT)
        return gm_err_set(e, GMSS_E_ARG, "sample_build: duration %g s / dt "
                          "%g s gives %.0f samples (limit %ld)", o->duration,
                          o->dt, ntd, SAMPLE_MAX_NT);
    long nt = (long)ntd;
    if (!sample_variant_name(o->variant))
        return gm_err_set(e, GMSS_E_ARG, "sample_build: unknown variant %d "
                          "(0 default, 1 heavy, 2 tuned, 3 cutoff, 4 "
                          "offset, 5 inertia, 6 resonant, 7 truncated)",
                          o->variant);
    out->opts = *o;
    variant_mods vm;
    int rc = variant_setup(&out->opts, &vm, e);
    if (rc) {
        memset(out, 0, sizeof *out);
        return rc;
    }
    model_inputs(out);
    scale_spacecraft(out, vm.fm, vm.fk);
    if (vm.offset)
        offset_spacecraft(out);
    if (vm.fr != 1)
        roll_spacecraft(out, vm.fr);
    out->sc_roll_scale = vm.fr;
    rc = build_models(out, e);
    if (!rc)
        rc = build_composite(out, e);
    if (!rc)
        rc = build_spacecraft(out, e);
    if (!rc) { /* OGPWG of the new SC about the basic origin */
        const double origin[3] = {0, 0, 0};
        rc = sample_gpwg(out, origin, 0, &out->sc_gpwg, e);
    }
    if (!rc)
        rc = build_ltm(out, e);
    if (!rc)
        rc = build_event(out, nt, e);
    if (!rc)
        rc = build_ref_lv(out, out->dummy_cant.M_ii, "ref_lv_m0_dummy",
                          &out->ref_lv_m0_dummy, e);
    if (!rc)
        rc = build_ref_lv(out, NULL, "ref_lv_m0_zero", &out->ref_lv_m0_zero,
                          e);
    if (!rc)
        rc = build_ref_coupled(out, nt, e);
    out->sc_nkept = out->sc_cant.nmode;
    if (!rc && o->variant == GM_SAMPLE_TRUNCATED) {
        /* issue 16: deliver the lowest 20 % of the new SC's modes; the
           arrays keep their size (freed by pointer), only the counts of
           what is written shrink; everything else stays all-mode */
        int keep = (int)ceil(GM_SAMPLE_TRUNCATED_FRACTION *
                             out->sc_cant.nmode);
        out->sc_nkept = keep;
        out->sc_modes.nmode = keep;
        for (int32_t b = 0; b < out->sc_modes.nelemres; b++)
            out->sc_modes.elemres[b].nmode = keep;
        out->sc_modes_tab.nrow = keep;
    }
    if (!rc) {
        out->mass_ratio = frob6(out->sc_cant.M_ii) / frob6(out->lv_Mrr);
        if (o->variant == GM_SAMPLE_TUNED) {
            int lr, sm;
            tuned_pair(out, out->opts.osc_hz, &lr, &sm);
            out->tuned_lv_mode = lr + 1;
            out->tuned_sc_mode = sm + 1;
            out->tuned_lv_hz = lr >= 0 ? out->ref_lv_m0_dummy.data
                                             [(size_t)lr * out->ref_lv_m0_dummy.ncol + 1]
                                       : NAN;
            out->tuned_sc_hz = sm >= 0 ? freq_hz(out->sc_cant.lambda[sm]) : NAN;
        }
    }
    if (rc) {
        sample_free(out);
        return rc;
    }
    clock_gettime(CLOCK_MONOTONIC, &t1);
    out->build_seconds =
        (double)(t1.tv_sec - t0.tv_sec) + 1e-9 * (t1.tv_nsec - t0.tv_nsec);
    return GMSS_OK;
}
