/* test_sample.c — the sample problem (core/sample.c, io/sample_write.c,
 * io/punch_write.c, io/csv_write.c) against independent references:
 * hand sums of the model inputs, geometric rigid-body modes, the effective-
 * mass identity, a fine-step RK4 of the modal equations, free-body
 * equilibrium of the element forces, and the written files read back (CSV
 * by the project's reader io/csv.c, punch by a small parser here). */
#include <dirent.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>
#include <unistd.h>

#include "check.h"
#include "lapack.h"
#include "csv.h"
#include "csv_write.h"
#include "detect.h"
#include "punch_write.h"
#include "sample.h"
#include "sample_write.h"

#define TWO_PI 6.283185307179586476925

static double now_s(void)
{
    struct timespec t;
    clock_gettime(CLOCK_MONOTONIC, &t);
    return (double)t.tv_sec + 1e-9 * (double)t.tv_nsec;
}

static double maxabs(const double *a, size_t n)
{
    double m = 0;
    for (size_t k = 0; k < n; k++)
        m = fmax(m, fabs(a[k]));
    return m;
}

/* ---- 1. LV mass and rigid-body mass matrix by hand sums ---------------- */
static void test_lv_mass(const gm_sample *s)
{
    /* lumped rule of stick.h: m/2 per node translations, m L^2/24 per node
     * bending rotations, rhoIx L / 2 torsion; plus the point masses */
    double mt[GM_SAMPLE_LV_NODES] = {0}, ix[GM_SAMPLE_LV_NODES] = {0},
           iy[GM_SAMPLE_LV_NODES] = {0}, iz[GM_SAMPLE_LV_NODES] = {0};
    double total = 0;
    for (int el = 0; el < GM_SAMPLE_LV_NODES - 1; el++) {
        double L = s->lv_x[el + 1] - s->lv_x[el];
        double m = s->lv_sec[el].rhoA * L;
        total += m;
        for (int q = el; q <= el + 1; q++) {
            mt[q] += m / 2;
            ix[q] += s->lv_sec[el].rhoIx * L / 2;
            iy[q] += m * L * L / 24;
            iz[q] += m * L * L / 24;
        }
    }
    for (int k = 0; k < s->lv_npm; k++) {
        const gm_sample_pmass *p = &s->lv_pm[k];
        mt[p->node] += p->m;
        ix[p->node] += p->Ix;
        iy[p->node] += p->Iy;
        iz[p->node] += p->Iz;
        total += p->m;
    }
    double want[36] = {0}, xr = s->iface_xyz[0];
    for (int k = 0; k < GM_SAMPLE_LV_NODES; k++) {
        double dx = s->lv_x[k] - xr;
        for (int t = 0; t < 3; t++)
            want[t * 7] += mt[k];
        want[3 * 7] += ix[k];
        want[4 * 7] += mt[k] * dx * dx + iy[k];
        want[5 * 7] += mt[k] * dx * dx + iz[k];
        /* u = theta x d, d = (dx, 0, 0): R2 -> T3 = -dx, R3 -> T2 = +dx */
        want[2 + 6 * 4] += -mt[k] * dx;
        want[4 + 6 * 2] += -mt[k] * dx;
        want[1 + 6 * 5] += mt[k] * dx;
        want[5 + 6 * 1] += mt[k] * dx;
    }
    CHECK_REL(s->lv_Mrr[0], total, 1e-13, "LV total mass = hand sum");
    CHECK(total > 2e4 && total < 1e5, "LV mass %.0f kg is tens of tonnes",
          total);
    double err = 0, big = maxabs(want, 36);
    for (int k = 0; k < 36; k++)
        err = fmax(err, fabs(s->lv_Mrr[k] - want[k]));
    CHECK(err <= 1e-12 * big, "LV rigid mass matrix about the interface = "
          "hand sums (max diff %.3g of %.3g)", err, big);
}

/* ---- 2. rigid-body modes of the free-free models ------------------------ */
static void test_rigid_modes(const gm_sample *s)
{
    int n = s->lv.ndof;
    double *lam = calloc((size_t)n, sizeof *lam);
    double *phi = calloc((size_t)n * n, sizeof *phi);
    gm_err e = {0};
    int rc = stick_eigen(n, s->lv.K, s->lv.M, lam, phi, &e);
    CHECK(rc == 0, "LV free-free eigen-solution (%s)", e.msg);
    double w0 = TWO_PI * GM_SAMPLE_RIGID_HZ;
    int nr = 0;
    for (int k = 0; k < n; k++)
        nr += fabs(lam[k]) < w0 * w0;
    CHECK(nr == 6, "LV free-free has 6 rigid-body modes (got %d)", nr);
    CHECK(maxabs(lam, 6) < 1e-9 * lam[6], "LV rigid |lambda| %.3g tiny "
          "against first elastic %.3g", maxabs(lam, 6), lam[6]);
    double f1 = sqrt(lam[6]) / TWO_PI;
    CHECK(f1 > 2 && f1 < 10, "LV first bending %.3f Hz is a few Hz", f1);
    nr = 0;
    for (int k = 0; k < s->ncomp; k++)
        nr += fabs(s->comp_lambda[k]) < w0 * w0;
    CHECK(nr == 6 && s->comp_nrigid == 6, "composite has 6 rigid-body modes "
          "(got %d)", nr);
    CHECK(maxabs(s->comp_lambda, 6) < 1e-9 * s->comp_lambda[6],
          "composite rigid |lambda| tiny");
    free(lam);
    free(phi);
}

/* ---- 3. spacecraft: effective masses, phi_R, M_ii ------------------------ */

/* geometric rigid-body modes of node p (xyz) about ref: 6 x 6 (rows
 * T1..R3 of the node, columns unit interface motions), column-major */
static void geo_rigid(const double *p, const double *ref, double *G)
{
    memset(G, 0, 36 * sizeof *G);
    double d[3] = {p[0] - ref[0], p[1] - ref[1], p[2] - ref[2]};
    for (int t = 0; t < 6; t++)
        G[t + 6 * t] = 1;
    /* theta x d for unit theta_x, theta_y, theta_z */
    G[1 + 6 * 3] = -d[2];
    G[2 + 6 * 3] = d[1];
    G[0 + 6 * 4] = d[2];
    G[2 + 6 * 4] = -d[0];
    G[0 + 6 * 5] = -d[1];
    G[1 + 6 * 5] = d[0];
}

static void test_spacecraft(const gm_sample *s, const gm_cantilever *c,
                            const char *what, int nnode,
                            const double (*xyz)[3], double mass_hand)
{
    int S = c->nmode;
    double sum[36] = {0};
    for (int d = 0; d < S; d++)
        for (int i = 0; i < 6; i++)
            for (int j = 0; j < 6; j++)
                sum[i + 6 * j] += c->m_di[d + (size_t)S * i] *
                                  c->m_di[d + (size_t)S * j];
    double err = 0, big = maxabs(c->M_ii, 36);
    for (int k = 0; k < 36; k++)
        err = fmax(err, fabs(sum[k] - c->M_ii[k]));
    CHECK(err <= 1e-8 * big, "%s: effective masses of all %d modes sum to "
          "M_ii (max diff %.3g of %.3g)", what, S, err, big);
    CHECK(c->no == (nnode - 1) * 6 && S == c->no, "%s: %d cantilevered "
          "modes, all kept", what, S);
    /* phi_R against the geometric transformation */
    double G[36];
    err = 0;
    for (int r = 0; r < c->no; r++) {
        int dof = c->idof_o[r], node = dof / 6, comp = dof % 6;
        geo_rigid(xyz[node], s->iface_xyz, G);
        for (int i = 0; i < 6; i++)
            err = fmax(err, fabs(c->phi_R[r + (size_t)c->no * i] -
                                 G[comp + 6 * i]));
    }
    CHECK(err <= 1e-10, "%s: phi_R = geometric rigid-body transformation "
          "(max diff %.3g)", what, err);
    CHECK_REL(c->M_ii[0], mass_hand, 1e-12, "%s: rigid mass = hand sum",
              what);
    /* unit modal mass: phi^T M_oo phi = I is what makes the sum above
     * work; check the frequencies ascend and are positive */
    int ok = c->lambda[0] > 0;
    for (int d = 1; d < S; d++)
        ok = ok && c->lambda[d] >= c->lambda[d - 1];
    CHECK(ok, "%s: positive ascending frequencies (f1 %.3f Hz)", what,
          sqrt(c->lambda[0]) / TWO_PI);
}

static void test_spacecraft_all(const gm_sample *s)
{
    double dxyz[2][3] = {{s->dummy_x[0], 0, 0}, {s->dummy_x[1], 0, 0}};
    double md = s->dummy_tip.m +
                s->dummy_sec.rhoA * (s->dummy_x[1] - s->dummy_x[0]) / 2;
    test_spacecraft(s, &s->dummy_cant, "dummy", 2,
                    (const double (*)[3])dxyz, md);
    double f1 = sqrt(s->dummy_cant.lambda[0]) / TWO_PI;
    CHECK(f1 >= 10 && f1 <= 20, "dummy fundamental %.3f Hz in 10..20", f1);
    double ms = 0;
    for (int j = 0; j < GM_SAMPLE_SC_ELEMS; j++) {
        const gm_sample_elem *el = &s->sc_elem[j];
        double L = 0;
        for (int c = 0; c < 3; c++)
            L += pow(s->sc_xyz[el->b][c] - s->sc_xyz[el->a][c], 2);
        L = sqrt(L);
        double m = el->sec.rhoA * L;
        ms += (el->a != 0 ? m / 2 : 0) + (el->b != 0 ? m / 2 : 0);
    }
    for (int k = 0; k < s->sc_npm; k++)
        ms += s->sc_pm[k].node != 0 ? s->sc_pm[k].m : 0;
    test_spacecraft(s, &s->sc_cant, "new SC", GM_SAMPLE_SC_NODES,
                    (const double (*)[3])s->sc_xyz, ms);
    CHECK(s->sc_cant.nmode >= 20 && s->sc_cant.nmode <= 100,
          "new SC has %d modes (20..100)", s->sc_cant.nmode);
}

/* ---- 4. exact modal recursion vs fine-step RK4 ---------------------------- */
static double lerp_f(const double *f, long nt, double dt, double t)
{
    double u = t / dt;
    long k = (long)floor(u);
    if (k >= nt - 1)
        return f[nt - 1];
    double a = u - (double)k;
    return f[k] * (1 - a) + f[k + 1] * a;
}

static void test_recursion(const gm_sample *s)
{
    const gm_table *F = &s->event_force;
    long nt = F->nrow;
    double dt = s->opts.dt;
    int C = s->ncomp;
    size_t ld = (size_t)s->composite.ndof;
    double *f = calloc((size_t)nt, sizeof *f);
    /* a rigid mode, the first bending pair, the mode near the thrust
     * oscillation, a mid and the highest mode */
    int modes[6] = {2, 6, 7, 20, 60, C - 1};
    for (int im = 0; im < 6; im++) {
        int m = modes[im];
        const double *ph = s->comp_phi + ld * m + s->lv_engine_node * 6;
        for (long k = 0; k < nt; k++) {
            const double *r = F->data + k * 4;
            f[k] = ph[0] * r[1] + ph[1] * r[2] + ph[2] * r[3];
        }
        double w = sqrt(fmax(s->comp_lambda[m], 0)), z = s->comp_zeta[m];
        if (w < TWO_PI * GM_SAMPLE_RIGID_HZ)
            w = 0;
        /* RK4, 40 sub-steps per sample, f interpolated linearly */
        int sub = 40;
        double h = dt / sub, x = 0, v = 0;
        double eq = 0, ev = 0, ea = 0, mq = 0, mv = 0, ma = 0;
        const double *Q = s->event_q.data, *V = s->event_qdot.data,
                     *A = s->event_qddot.data;
        for (long k = 0; k < nt; k++) {
            double a = f[k] - 2 * z * w * v - w * w * x;
            size_t at = (size_t)k * (C + 1) + 1 + m;
            eq = fmax(eq, fabs(Q[at] - x));
            ev = fmax(ev, fabs(V[at] - v));
            ea = fmax(ea, fabs(A[at] - a));
            mq = fmax(mq, fabs(x));
            mv = fmax(mv, fabs(v));
            ma = fmax(ma, fabs(a));
            for (int j = 0; j < sub && k + 1 < nt; j++) {
                double t = k * dt + j * h;
#define ACC(tt, xx, vv) (lerp_f(f, nt, dt, tt) - 2 * z * w * (vv) - w * w * (xx))
                double k1x = v, k1v = ACC(t, x, v);
                double k2x = v + h / 2 * k1v,
                       k2v = ACC(t + h / 2, x + h / 2 * k1x, v + h / 2 * k1v);
                double k3x = v + h / 2 * k2v,
                       k3v = ACC(t + h / 2, x + h / 2 * k2x, v + h / 2 * k2v);
                double k4x = v + h * k3v,
                       k4v = ACC(t + h, x + h * k3x, v + h * k3v);
#undef ACC
                x += h / 6 * (k1x + 2 * k2x + 2 * k3x + k4x);
                v += h / 6 * (k1v + 2 * k2v + 2 * k3v + k4v);
            }
        }
        CHECK(eq <= 1e-6 * mq && ev <= 1e-6 * mv && ea <= 1e-6 * ma,
              "composite mode %d (%.2f Hz): exact recursion = RK4 (rel q "
              "%.2g qd %.2g qdd %.2g)", m + 1, w / TWO_PI, eq / mq, ev / mv,
              ea / ma);
    }
    free(f);
    double fmaxhz = sqrt(s->comp_lambda[C - 1]) / TWO_PI;
    CHECK(fmaxhz * dt * 10 <= 1, "top composite mode %.1f Hz has >= 10 "
          "samples per period at dt %g", fmaxhz, dt);
    CHECK_REL(F->data[(nt - 1) * 4], s->opts.duration, 1e-12,
              "event lasts the duration");
}

/* ---- 5. element forces: free-body equilibrium --------------------------- */
static void test_equilibrium(const gm_sample *s, int mode)
{
    const gm_cantilever *c = &s->sc_cant;
    const gm_modeset *m = &s->sc_modes;
    const gm_elemres *er = &m->elemres[0];
    int np = m->npoint, n = s->newsc.ndof;
    const double *sh = m->shape + (size_t)mode * np * 6;
    double lam = c->lambda[mode];
    double res[GM_SAMPLE_SC_NODES][6] = {{0}};
    double elem_err = 0, elem_big = 0;
    for (int j = 0; j < er->nitem; j++) {
        const gm_sample_elem *el = &s->sc_elem[j];
        const double *v = er->value + ((size_t)mode * er->nitem + j) * 8;
        /* independent local frame from the geometry */
        double e1[3], e2[3], e3[3], L = 0;
        for (int q = 0; q < 3; q++) {
            e1[q] = s->sc_xyz[el->b][q] - s->sc_xyz[el->a][q];
            L += e1[q] * e1[q];
        }
        L = sqrt(L);
        for (int q = 0; q < 3; q++)
            e1[q] /= L;
        e3[0] = e1[1] * el->vref[2] - e1[2] * el->vref[1];
        e3[1] = e1[2] * el->vref[0] - e1[0] * el->vref[2];
        e3[2] = e1[0] * el->vref[1] - e1[1] * el->vref[0];
        double n3 = sqrt(e3[0] * e3[0] + e3[1] * e3[1] + e3[2] * e3[2]);
        for (int q = 0; q < 3; q++)
            e3[q] /= n3;
        e2[0] = e3[1] * e1[2] - e3[2] * e1[1];
        e2[1] = e3[2] * e1[0] - e3[0] * e1[2];
        e2[2] = e3[0] * e1[1] - e3[1] * e1[0];
        /* end forces on the element (local) from the CBAR components */
        double fa[6] = {-v[6], -v[4], -v[5], -v[7], -v[1], -v[0]};
        double fb[6] = {v[6], v[4], v[5], v[7], v[3], v[2]};
        const double *fl[2] = {fa, fb};
        int nodes[2] = {el->a, el->b};
        for (int q = 0; q < 2; q++)
            for (int g = 0; g < 3; g++) {
                res[nodes[q]][g] += fl[q][0] * e1[g] + fl[q][1] * e2[g] +
                                    fl[q][2] * e3[g];
                res[nodes[q]][3 + g] += fl[q][3] * e1[g] + fl[q][4] * e2[g] +
                                        fl[q][5] * e3[g];
            }
        /* element moment equilibrium: TS1 L = BM1A - BM1B,
         * TS2 L = BM2B - BM2A */
        elem_err = fmax(elem_err, fabs(v[4] * L - (v[0] - v[2])));
        elem_err = fmax(elem_err, fabs(v[5] * L - (v[3] - v[1])));
        elem_big = fmax(elem_big, maxabs(v, 4));
    }
    /* inertia forces lambda M phi at every free node */
    double err = 0, big = 0;
    for (int p = 1; p < np; p++)
        for (int g = 0; g < 6; g++) {
            int d = p * 6 + g;
            double in = 0;
            for (int q = 0; q < n; q++)
                in += s->newsc.M[d + (size_t)n * q] * sh[q];
            in *= lam;
            err = fmax(err, fabs(res[p][g] - in));
            big = fmax(big, fabs(in));
        }
    CHECK(err <= 1e-8 * big, "new SC mode %d: element end forces at each "
          "node = lambda M phi (max diff %.3g of %.3g)", mode + 1, err, big);
    CHECK(elem_err <= 1e-9 * elem_big, "new SC mode %d: each element's "
          "shear x length = moment difference (%.3g)", mode + 1, elem_err);
}

/* ---- 6. written files ------------------------------------------------------- */

/* A small punch parser: checks the 80-column records and sequence numbers
 * and collects, for each $EIGENVALUE block, the values of its data lines in
 * file order.  Returns number of blocks, -1 on a format error. */
typedef struct pch_read {
    int nblock;
    int nelem_blocks;
    long nval;
    double *val;  /* all data values in file order */
    double *eig;  /* eigenvalue per block */
    int bad_seq;
} pch_read;

static int pch_parse(const char *path, pch_read *r)
{
    memset(r, 0, sizeof *r);
    FILE *fp = fopen(path, "r");
    if (!fp)
        return -1;
    char line[256];
    long seq = 0, cap = 1 << 16, ecap = 1024;
    r->val = malloc((size_t)cap * sizeof *r->val);
    r->eig = malloc((size_t)ecap * sizeof *r->eig);
    while (fgets(line, sizeof line, fp)) {
        size_t len = strcspn(line, "\n");
        seq++;
        if (len != 80 || atol(line + 72) != seq)
            r->bad_seq++;
        line[72] = 0;
        if (line[0] == '$') {
            if (!strncmp(line, "$EIGENVALUE =", 13)) {
                if (r->nblock == ecap) {
                    ecap *= 2;
                    r->eig = realloc(r->eig, (size_t)ecap * sizeof *r->eig);
                }
                r->eig[r->nblock++] = strtod(line + 13, NULL);
            }
            if (!strncmp(line, "$ELEMENT FORCES", 15))
                r->nelem_blocks++;
            continue;
        }
        for (int f = 0; f < 3; f++) {
            char fld[19];
            memcpy(fld, line + 18 + 18 * f, 18);
            fld[18] = 0;
            char *end;
            double v = strtod(fld, &end);
            if (end == fld)
                continue;
            if (r->nval == cap) {
                cap *= 2;
                r->val = realloc(r->val, (size_t)cap * sizeof *r->val);
            }
            r->val[r->nval++] = v;
        }
    }
    fclose(fp);
    return r->nblock;
}

static void test_files(const gm_sample *s, const char *dir)
{
    char path[2048];
    gm_err e = {0};
    gm_file f;
    /* CSV through the project's reader */
    const char *names[] = {"event_qddot.csv", "event_q.csv",
                           "event_qdot.csv", "newsc_modes.csv",
                           "ref_lv_m0_dummy.csv", "ref_coupled_qs_peaks.csv"};
    const gm_table *tabs[] = {&s->event_qddot, &s->event_q, &s->event_qdot,
                              &s->sc_modes_tab, &s->ref_lv_m0_dummy,
                              &s->ref_qs_peaks};
    for (int k = 0; k < 6; k++) {
        snprintf(path, sizeof path, "%s/%s", dir, names[k]);
        int rc = gm_csv_read(path, NULL, &f, &e);
        CHECK(rc == 0 && f.nseries == 1, "%s read back by io/csv.c (%s)",
              names[k], e.msg);
        if (rc)
            continue;
        const gm_table *t = &f.series[0], *w = tabs[k];
        int same = t->nrow == w->nrow && t->ncol == w->ncol;
        for (int c = 0; same && c < t->ncol; c++)
            same = !strcmp(t->colname[c], w->colname[c]);
        size_t nv = (size_t)w->nrow * w->ncol;
        for (size_t q = 0; same && q < nv; q++)
            same = t->data[q] == w->data[q];
        CHECK(same, "%s: %d x %d values identical after %%.17g round trip",
              names[k], (int)w->nrow, (int)w->ncol);
        gm_file_free(&f);
    }
    /* composite punch */
    pch_read r;
    snprintf(path, sizeof path, "%s/composite_modes.pch", dir);
    int nb = pch_parse(path, &r);
    CHECK(nb == s->ncomp && r.bad_seq == 0, "composite_modes.pch: %d "
          "eigenvector blocks, 80-column records numbered 1.. (%d bad)", nb,
          r.bad_seq);
    const gm_modeset *m = &s->comp_modes;
    size_t want = (size_t)m->nmode * m->npoint * 6;
    int ok = r.nval == (long)want;
    double err = 0;
    for (size_t q = 0; ok && q < want; q++) {
        size_t mode = q / ((size_t)m->npoint * 6);
        double scale = maxabs(m->shape + mode * m->npoint * 6,
                              (size_t)m->npoint * 6);
        err = fmax(err, fabs(r.val[q] - m->shape[q]) / scale);
    }
    CHECK(ok && err < 1e-9, "composite_modes.pch shapes = in-memory modes "
          "(%ld values, rel err %.2g)", r.nval, err);
    err = 0;
    for (int k = 0; ok && k < nb; k++)
        if (s->comp_lambda[k] > 1)
            err = fmax(err, fabs(r.eig[k] / s->comp_lambda[k] - 1));
    CHECK(ok && err < 1e-7, "composite_modes.pch eigenvalues (rel err %.2g)",
          err);
    free(r.val);
    free(r.eig);
    /* new SC punch: shapes then CBAR forces */
    snprintf(path, sizeof path, "%s/newsc_modes.pch", dir);
    nb = pch_parse(path, &r);
    m = &s->sc_modes;
    const gm_elemres *er = &m->elemres[0];
    CHECK(nb == 2 * m->nmode && r.nelem_blocks == m->nmode &&
              r.bad_seq == 0,
          "newsc_modes.pch: %d eigenvector + %d element force blocks", nb,
          r.nelem_blocks);
    size_t nsh = (size_t)m->nmode * m->npoint * 6;
    size_t nel = (size_t)m->nmode * er->nitem * er->ncomp;
    ok = r.nval == (long)(nsh + nel);
    err = 0;
    for (size_t q = 0; ok && q < nel; q++) {
        size_t mode = q / ((size_t)er->nitem * er->ncomp);
        double scale = maxabs(er->value + mode * er->nitem * er->ncomp,
                              (size_t)er->nitem * er->ncomp);
        err = fmax(err, fabs(r.val[nsh + q] - er->value[q]) / scale);
    }
    CHECK(ok && err < 1e-9, "newsc_modes.pch element forces = in-memory "
          "(rel err %.2g)", err);
    free(r.val);
    free(r.eig);
    /* no temporary left behind (io/outfile.h: .gmss-PID-XXXX directories;
       .part files of earlier versions) */
    snprintf(path, sizeof path, "%s/event_q.csv.part", dir);
    int left = access(path, F_OK) == 0;
    DIR *dd = opendir(dir);
    struct dirent *de;
    while (dd && (de = readdir(dd)))
        left += strncmp(de->d_name, ".gmss-", 6) == 0;
    if (dd)
        closedir(dd);
    CHECK(dd && left == 0, "no temporary file left (%d)", left);
}

/* ---- 6b. the LTM run (method §1.4) ------------------------------------------
 * The sample's static solution u = -K_oo^-1 (M_oo phi_R + M_oi) e_j (a
 * linear solve) against an independent route, the modal completeness
 * identity over all 60 mass-normalised modes:
 *   K_oo^-1 (M_oo phi_R + M_oi) = sum_s phi_s m_si / omega_s^2,
 * for the displacements and the CBAR forces (C phi_s: the per-mode element
 * forces of sc_modes); then newsc_ltm.pch read back by io/punch.c. */
static void test_ltm(const gm_sample *s, const char *dir)
{
    const gm_cantilever *c = &s->sc_cant;
    const gm_modeset *m = &s->sc_modes;
    const gm_elemres *F = &m->elemres[0];
    int S = c->nmode, np = m->npoint;
    size_t nrow = (size_t)F->nitem * F->ncomp;
    CHECK(s->sc_ltm.nset == 6, "LTM: 6 static subcases (%d)", s->sc_ltm.nset);
    double ef = 0, eu = 0, bf = 0, bu = 0;
    for (int a = 0; a < 6 && s->sc_ltm.nset == 6; a++) {
        const gm_resultset *rs = &s->sc_ltm.set[a];
        const gm_elemres *x = &rs->elemres[0];
        const gm_gridres *g = &rs->gridres[0];
        CHECK(rs->subcase == a + 1 && rs->nelemres == 1 &&
                  rs->ngridres == 1 && x->nitem == F->nitem &&
                  x->ncomp == F->ncomp && g->npoint == np,
              "LTM subcase %d: CBAR forces and displacements in the modal "
              "layout", a + 1);
        for (size_t k = 0; k < nrow; k++) {
            double v = 0;
            for (int q = 0; q < S; q++)
                v += F->value[(size_t)q * nrow + k] *
                     c->m_di[q + (size_t)S * a] / c->lambda[q];
            ef = fmax(ef, fabs(x->value[k] + v)); /* file = -LTM_static */
            bf = fmax(bf, fabs(v));
        }
        for (size_t k = 0; k < (size_t)np * 6; k++) {
            double v = 0;
            for (int q = 0; q < S; q++)
                v += m->shape[(size_t)q * np * 6 + k] *
                     c->m_di[q + (size_t)S * a] / c->lambda[q];
            eu = fmax(eu, fabs(g->value[k] + v));
            bu = fmax(bu, fabs(v));
        }
    }
    CHECK(ef <= 1e-8 * bf && eu <= 1e-8 * bu && bf > 0,
          "LTM (K_oo solve) = -sum over all %d modes of C phi_s m_si / "
          "omega_s^2: forces %.2e of %.4g N, displacements %.2e of %.4g m",
          S, ef, bf, eu, bu);
    /* the file, through the project's punch reader */
    char path[2048];
    snprintf(path, sizeof path, "%s/newsc_ltm.pch", dir);
    gm_read_opts o;
    gm_read_opts_default(&o);
    o.want_results = 1;
    gm_file f;
    gm_err e = {0};
    int rc = gm_read_any(path, &o, &f, &e);
    const gm_results *rr = rc == 0 ? f.results : NULL;
    CHECK(rr && rr->nset == 6, "newsc_ltm.pch: 6 static subcases (%s)",
          rc ? e.msg : "");
    double err = 0;
    for (int a = 0; rr && rr->nset == 6 && a < 6; a++) {
        const gm_resultset *rs = gm_results_find_set(rr, a + 1);
        const gm_elemres *x = rs && rs->nelemres == 1 ? &rs->elemres[0]
                                                      : NULL;
        const gm_elemres *w = &s->sc_ltm.set[a].elemres[0];
        if (!x || x->nitem != w->nitem || x->ncomp != w->ncomp) {
            err = INFINITY;
            break;
        }
        double big = maxabs(w->value, nrow);
        for (size_t k = 0; k < nrow; k++)
            err = fmax(err, fabs(x->value[k] - w->value[k]) / big);
    }
    CHECK(err < 1e-8, "newsc_ltm.pch CBAR forces = in-memory (rel %.2g)",
          err);
    if (rc == 0)
        gm_file_free(&f);
}

/* ---- 7. writers' error paths ------------------------------------------------ */
static void test_writer_errors(const char *dir)
{
    gm_err e = {0};
    gm_table t = {0};
    char cn[2][GM_NAME_MAX] = {"time", "x"};
    double d[4] = {0, 1, 1, NAN};
    t.nrow = 2;
    t.ncol = 2;
    t.colname = cn;
    t.data = d;
    char path[2048];
    snprintf(path, sizeof path, "%s/bad.csv", dir);
    int rc = csv_write_table(&t, path, NULL, &e);
    CHECK(rc == GMSS_E_ARG && strstr(e.msg, "not finite") &&
              access(path, F_OK) != 0,
          "csv writer refuses NaN, writes nothing (%s)", e.msg);
    d[3] = 2;
    snprintf(path, sizeof path, "%s/no/such/dir.csv", dir);
    rc = csv_write_table(&t, path, NULL, &e);
    CHECK(rc == GMSS_E_IO, "csv writer: missing directory is an I/O error "
          "(%s)", e.msg);
    gm_sample_opts o;
    sample_opts_default(&o);
    o.dt = 5e-4;
    gm_sample s;
    rc = sample_build(&o, &s, &e);
    CHECK(rc == GMSS_E_ARG && strstr(e.msg, "samples per"),
          "dt 5e-4 s refused: too few samples per period (%s)", e.msg);
    sample_free(&s);
    snprintf(path, sizeof path, "%s/not-a-dir", dir);
    rc = sample_write(&s, path, &e);
    CHECK(rc == GMSS_E_ARG, "sample_write into a missing directory fails "
          "(%s)", e.msg);
}

/* ---- 9. variants (issue 6): the property each claims, computed here ---- */

/* Gt M G over the nodes of a model (node k at xyz[k]) about ref: the rigid
 * mass from the physical mass matrix and the geometric rigid-body modes
 * (independent of stick_rigid_mass / stick_cantilever). */
static void rigid_mass_direct(const gm_stick *m, const double (*xyz)[3],
                              const double *ref, double *Mrr)
{
    int n = m->ndof, nn = m->nnode;
    double *G = calloc((size_t)n * 6, sizeof *G);
    for (int k = 0; k < nn; k++) {
        double g[36];
        geo_rigid(xyz[k], ref, g);
        for (int r = 0; r < 6; r++)
            for (int c = 0; c < 6; c++)
                G[k * 6 + r + (size_t)n * c] = g[r + 6 * c];
    }
    for (int a = 0; a < 6; a++)
        for (int b = 0; b < 6; b++) {
            double v = 0;
            for (int i = 0; i < n; i++)
                for (int j = 0; j < n; j++)
                    v += G[i + (size_t)n * a] * m->M[i + (size_t)n * j] *
                         G[j + (size_t)n * b];
            Mrr[a + 6 * b] = v;
        }
    free(G);
}

static double frob36(const double *A)
{
    double v = 0;
    for (int k = 0; k < 36; k++)
        v += A[k] * A[k];
    return sqrt(v);
}

/* Direct eigen-solution K x = lambda M x by QZ (LAPACK dggev, not the
 * symmetric solver the sample uses), vectors unit modal mass, ascending.
 * K, M n x n column-major (copied).  Returns 0 on success. */
static int eig_qz(int n, const double *K, const double *M, double *lam,
                  double *phi)
{
    gm_lapack_int nn = n, lwork = -1, info = 0, ld1 = 1;
    double *A = malloc((size_t)n * n * sizeof *A),
           *B = malloc((size_t)n * n * sizeof *B),
           *ar = malloc((size_t)n * sizeof *ar),
           *ai = malloc((size_t)n * sizeof *ai),
           *be = malloc((size_t)n * sizeof *be),
           *vr = malloc((size_t)n * n * sizeof *vr), wq;
    memcpy(A, K, (size_t)n * n * sizeof *A);
    memcpy(B, M, (size_t)n * n * sizeof *B);
    dggev_("N", "V", &nn, A, &nn, B, &nn, ar, ai, be, NULL, &ld1, vr, &nn,
           &wq, &lwork, &info, 1, 1);
    lwork = (gm_lapack_int)wq;
    double *w = malloc((size_t)lwork * sizeof *w);
    dggev_("N", "V", &nn, A, &nn, B, &nn, ar, ai, be, NULL, &ld1, vr, &nn,
           w, &lwork, &info, 1, 1);
    int *ord = malloc((size_t)n * sizeof *ord);
    for (int k = 0; k < n; k++) {
        ord[k] = k;
        lam[k] = ar[k] / be[k];
    }
    for (int a = 1; a < n; a++) /* insertion sort by eigenvalue */
        for (int b = a; b > 0 && lam[ord[b]] < lam[ord[b - 1]]; b--) {
            int t = ord[b];
            ord[b] = ord[b - 1];
            ord[b - 1] = t;
        }
    double *ls = malloc((size_t)n * sizeof *ls);
    for (int k = 0; k < n; k++) {
        ls[k] = lam[ord[k]];
        const double *v = vr + (size_t)n * ord[k];
        double g = 0;
        for (int i = 0; i < n; i++)
            for (int j = 0; j < n; j++)
                g += v[i] * M[i + (size_t)n * j] * v[j];
        for (int i = 0; i < n; i++)
            phi[i + (size_t)n * k] = v[i] / sqrt(g);
    }
    memcpy(lam, ls, (size_t)n * sizeof *lam);
    free(A); free(B); free(ar); free(ai); free(be); free(vr); free(w);
    free(ord); free(ls);
    return info;
}

/* ---- 10. the new spacecraft's OGPWG (sample_gpwg) -------------------- */
static void test_gpwg(const gm_sample *s, const char *dir)
{
    /* the written OP2 of the new spacecraft carries it (io/op2.c reads) */
    {
        char path[1024];
        snprintf(path, sizeof path, "%s/newsc_modes.op2", dir);
        gm_read_opts ro;
        gm_read_opts_default(&ro);
        gm_file f;
        gm_file_init(&f);
        gm_err e0 = {0};
        int r0 = gm_read_any(path, &ro, &f, &e0);
        double w = 0;
        for (int k = 0; k < 36; k++)
            w = fmax(w, fabs(f.gpwg.mo[k] - s->sc_gpwg.mo[k]) /
                            fmax(fabs(s->sc_gpwg.mo[k]), 1e-300));
        int ok = r0 == 0 && f.gpwg.present && f.gpwg.ref_point == 0 &&
                 f.ngrid == GM_SAMPLE_SC_NODES && f.nset == 1 &&
                 f.set[0].nmode == s->sc_cant.nmode;
        for (int k = 0; k < 36; k++) /* zero entries stay zero */
            ok &= s->sc_gpwg.mo[k] != 0 || f.gpwg.mo[k] == 0;
        CHECK(ok && w < 1e-7, "newsc_modes.op2: %d modes, %d grids, OGPWG "
              "reference point 0 with MO = the sample's to float precision "
              "(%.1e) (%s)", r0 ? -1 : f.set[0].nmode, (int)f.ngrid, w,
              e0.msg);
        gm_file_free(&f);
    }
    /* about the interface point: the cantilever's M_ii (phi_R from K,
       stick_cantilever) — a different route from the node summation */
    gm_gpwg g;
    gm_err e = {0};
    int rc = sample_gpwg(s, s->iface_xyz, 116, &g, &e);
    CHECK(rc == 0 && g.present && g.ref_point == 116, "sample_gpwg about "
          "the interface (%s)", e.msg);
    double d = 0, mx = 0;
    for (int r = 0; r < 6; r++)
        for (int c = 0; c < 6; c++) {
            d = fmax(d, fabs(g.mo[6 * r + c] - s->sc_cant.M_ii[r + 6 * c]));
            mx = fmax(mx, fabs(s->sc_cant.M_ii[r + 6 * c]));
        }
    CHECK(d <= 1e-12 * mx, "OGPWG MO about grid 116 = the cantilever's "
          "M_ii (phi_R = -K_oo^-1 K_oi): largest difference %.2e of %.6g",
          d, mx);
    /* about the basic origin (the sample's own OGPWG): G^T M G with the
       geometric rigid modes over the whole mass matrix, computed here */
    double Md[36], org[3] = {0, 0, 0};
    rigid_mass_direct(&s->newsc, s->sc_xyz, org, Md);
    d = mx = 0;
    for (int r = 0; r < 6; r++)
        for (int c = 0; c < 6; c++) {
            d = fmax(d, fabs(s->sc_gpwg.mo[6 * r + c] - Md[r + 6 * c]));
            mx = fmax(mx, fabs(Md[r + 6 * c]));
        }
    const gm_gpwg *o = &s->sc_gpwg;
    CHECK(o->present && o->ref_point == 0 && d <= 1e-12 * mx,
          "sample OGPWG about the origin = G^T M G (%.2e of %.6g)", d, mx);
    CHECK_REL(o->mass[0], s->sc_cant.M_ii[0], 1e-13, "OGPWG mass = M_ii T1");
    CHECK(o->mass[1] == o->mass[0] && o->mass[2] == o->mass[0] &&
              o->s[0] == 1 && o->s[4] == 1 && o->s[8] == 1,
          "isotropic translational mass, S = I");
    /* c.g. from M_ii about the interface: x = 30 + M(T2,R3)/m */
    double m = s->sc_cant.M_ii[0];
    double cx = s->iface_xyz[0] + s->sc_cant.M_ii[1 + 6 * 5] / m;
    CHECK_REL(o->cg[1 * 3 + 0], cx, 1e-12, "OGPWG c.g. x (direction Y) = 30 "
              "+ M_ii(T2,R3)/m = %.6f", cx);
    CHECK_REL(o->cg[2 * 3 + 0], cx, 1e-12, "OGPWG c.g. x (direction Z)");
    /* Q^T I(S) Q = diag(I(Q)) */
    double wq = 0, sc = fabs(o->iq[2]);
    for (int a = 0; a < 3; a++)
        for (int b = 0; b < 3; b++) {
            double v = 0;
            for (int i = 0; i < 3; i++)
                for (int j = 0; j < 3; j++)
                    v += o->q[3 * i + a] * o->is[3 * i + j] * o->q[3 * j + b];
            wq = fmax(wq, fabs(v - (a == b ? o->iq[a] : 0)));
        }
    CHECK(wq <= 1e-10 * sc && o->iq[0] > 0, "I(Q) = eigenvalues of I(S) "
          "(%.1e), %.6g %.6g %.6g", wq, o->iq[0], o->iq[1], o->iq[2]);
}

/* Under valgrind (check.h) the heavy, offset and inertia variants and the
 * truncated variant's second build are not built: each is the default
 * build with scaled parameters (~50 s of valgrind time apiece, half of
 * test_sample's, session 12); the plain and ASan runs build all. */
static int variant_skipped(const char *name)
{
    if (!check_under_valgrind())
        return 0;
    printf("# %s variant not built under valgrind (the plain and ASan runs "
           "check it)\n", name);
    return 1;
}

static void test_variants(const gm_sample *s0)
{
    gm_sample_opts o;
    gm_err e = {0};
    CHECK(sample_variant_parse("Heavy") == GM_SAMPLE_HEAVY &&
              sample_variant_parse("tuned") == GM_SAMPLE_TUNED &&
              sample_variant_parse("default") == GM_SAMPLE_DEFAULT &&
              sample_variant_parse("heavier") == -1,
          "variant names parse");
    sample_opts_default(&o);
    o.variant = GM_SAMPLE_NVARIANT;
    gm_sample bad;
    {
        char want[32];
        snprintf(want, sizeof want, "variant %d", GM_SAMPLE_NVARIANT);
        CHECK(sample_build(&o, &bad, &e) == GMSS_E_ARG &&
                  strstr(e.msg, want),
              "unknown variant refused, named (%s)", e.msg);
    }
    /* truncated (issue 16): the written modes are the lowest 20 % of the
       full spacecraft's, the references and the LTM run stay complete */
    {
        sample_opts_default(&o);
        o.variant = GM_SAMPLE_TRUNCATED;
        gm_sample tr;
        int rc = sample_build(&o, &tr, &e);
        int S = s0->sc_modes.nmode, K = (S + 4) / 5; /* ceil(0.2 S) */
        int same = rc == 0 && tr.sc_modes.nmode == K &&
                   tr.sc_modes_tab.nrow == K &&
                   tr.ref_qs_peaks.nrow == s0->ref_qs_peaks.nrow &&
                   tr.sc_ltm.nset == s0->sc_ltm.nset;
        for (int k = 0; same && k < K; k++)
            same = tr.sc_modes.mode[k].eigenvalue ==
                   s0->sc_modes.mode[k].eigenvalue;
        for (int b = 0; same && b < tr.sc_modes.nelemres; b++)
            same = tr.sc_modes.elemres[b].nmode == K;
        CHECK(same && sample_variant_parse("truncated") ==
                          GM_SAMPLE_TRUNCATED,
              "truncated variant: %d of %d modes written (the first %d of "
              "the default's), %d reference q_s rows, the LTM run's %d "
              "subcases (%s)", rc ? -1 : tr.sc_modes.nmode, S, K,
              rc ? -1 : tr.ref_qs_peaks.nrow, rc ? -1 : tr.sc_ltm.nset,
              rc ? e.msg : "ok");
        if (rc == 0)
            sample_free(&tr);
    }

    /* default: the mass ratio of the documented sample, for the doc */
    double lvx[GM_SAMPLE_LV_NODES][3], Mrr[36], Mii[36];
    for (int k = 0; k < GM_SAMPLE_LV_NODES; k++) {
        lvx[k][0] = s0->lv_x[k];
        lvx[k][1] = lvx[k][2] = 0;
    }
    rigid_mass_direct(&s0->lv, (const double(*)[3])lvx, s0->iface_xyz, Mrr);
    rigid_mass_direct(&s0->newsc, (const double(*)[3])s0->sc_xyz,
                      s0->iface_xyz, Mii);
    double r0 = frob36(Mii) / frob36(Mrr);
    printf("# default sample: ||M_ii||_F / ||M_RR||_F = %.6g (M_ii(1,1) "
           "%.6g kg, M_RR(1,1) %.6g kg)\n", r0, Mii[0], Mrr[0]);
    CHECK(fabs(s0->mass_ratio - r0) <= 1e-9 * r0 && s0->sc_mass_scale == 1 &&
              s0->sc_stiff_scale == 1,
          "default: unscaled, recorded mass ratio %.6g = direct %.6g",
          s0->mass_ratio, r0);

    /* heavy */
    gm_sample h;
    sample_opts_default(&o);
    o.variant = GM_SAMPLE_HEAVY;
    int rc = 1;
    if (!variant_skipped("heavy")) {
        rc = sample_build(&o, &h, &e);
        CHECK(rc == 0, "heavy variant builds (%s)", e.msg);
    }
    if (rc == 0) {
        rigid_mass_direct(&h.lv, (const double(*)[3])lvx, h.iface_xyz, Mrr);
        rigid_mass_direct(&h.newsc, (const double(*)[3])h.sc_xyz,
                          h.iface_xyz, Mii);
        double r = frob36(Mii) / frob36(Mrr);
        printf("# heavy: ||M_ii||_F / ||M_RR||_F = %.6g, spacecraft mass "
               "%.6g kg (x %.6g), LV %.6g kg\n", r, Mii[0],
               h.sc_mass_scale, Mrr[0]);
        CHECK(fabs(r - GM_SAMPLE_HEAVY_MASS_RATIO) <= 0.01 *
                                                        GM_SAMPLE_HEAVY_MASS_RATIO,
              "heavy: mass ratio from the physical mass matrices %.6g "
              "within 1 %% of %g", r, GM_SAMPLE_HEAVY_MASS_RATIO);
        double df = 0;
        for (int k = 0; k < h.sc_cant.nmode; k++)
            df = fmax(df, fabs(h.sc_cant.lambda[k] / s0->sc_cant.lambda[k] -
                               1));
        CHECK(df < 1e-8, "heavy: spacecraft frequencies unchanged (K and M "
              "scaled together): max rel. eigenvalue change %.3g", df);
        CHECK(fabs(h.ref_iface_accel.data[1] - s0->ref_iface_accel.data[1]) >
                  0.1 * s0->ref_iface_accel.data[1],
              "heavy: the physical coupled transient sees the mass "
              "(interface T1 peak %.4g vs %.4g m/s^2)",
              h.ref_iface_accel.data[1], s0->ref_iface_accel.data[1]);
        sample_free(&h);
    }

    /* tuned: direct eigen-solutions of the cantilevered new SC and of the
       LV + M0 (dummy rigid mass from the dummy's mass matrix) */
    gm_sample t;
    sample_opts_default(&o);
    o.variant = GM_SAMPLE_TUNED;
    rc = sample_build(&o, &t, &e);
    CHECK(rc == 0, "tuned variant builds (%s)", e.msg);
    if (rc)
        return;
    int nsc = t.newsc.ndof, no = nsc - 6;
    double *Ko = malloc((size_t)no * no * sizeof *Ko),
           *Mo = malloc((size_t)no * no * sizeof *Mo),
           *ls = malloc((size_t)no * sizeof *ls),
           *ps = malloc((size_t)no * no * sizeof *ps);
    for (int i = 0; i < no; i++)
        for (int j = 0; j < no; j++) {
            Ko[i + (size_t)no * j] = t.newsc.K[(6 + i) + (size_t)nsc * (6 + j)];
            Mo[i + (size_t)no * j] = t.newsc.M[(6 + i) + (size_t)nsc * (6 + j)];
        }
    CHECK(eig_qz(no, Ko, Mo, ls, ps) == 0, "tuned: SC eigen-solution (QZ)");
    int sbest = 0;
    double mbest = -1;
    for (int k = 0; k < no; k++) {
        double m1 = 0; /* phi^T M u_T1 (interface node massless) */
        for (int i = 0; i < no; i++)
            for (int j = 0; j < no; j += 6)
                m1 += ps[i + (size_t)no * k] * Mo[i + (size_t)no * j];
        if (fabs(m1) > mbest) {
            mbest = fabs(m1);
            sbest = k;
        }
    }
    double fs = sqrt(ls[sbest]) / TWO_PI;
    /* LV + M0 */
    double xd[2][3] = {{t.dummy_x[0], 0, 0}, {t.dummy_x[1], 0, 0}}, M0[36];
    rigid_mass_direct(&t.dummy, (const double(*)[3])xd, t.iface_xyz, M0);
    int nl = t.lv.ndof, di = t.lv_iface_node * 6;
    double *Ml = malloc((size_t)nl * nl * sizeof *Ml),
           *ll = malloc((size_t)nl * sizeof *ll),
           *pl = malloc((size_t)nl * nl * sizeof *pl);
    memcpy(Ml, t.lv.M, (size_t)nl * nl * sizeof *Ml);
    for (int a = 0; a < 6; a++)
        for (int b = 0; b < 6; b++)
            Ml[di + a + (size_t)nl * (di + b)] += M0[a + 6 * b];
    CHECK(eig_qz(nl, t.lv.K, Ml, ll, pl) == 0,
          "tuned: LV + M0 eigen-solution (QZ)");
    double pmax = 0, best = INFINITY, fl = NAN;
    for (int k = 6; k < nl; k++)
        pmax = fmax(pmax, fabs(pl[di + (size_t)nl * k]));
    for (int k = 6; k < nl; k++) {
        double f = sqrt(fabs(ll[k])) / TWO_PI;
        if (fabs(pl[di + (size_t)nl * k]) >= 0.1 * pmax &&
            fabs(f - t.opts.osc_hz) < best) {
            best = fabs(f - t.opts.osc_hz);
            fl = f;
        }
    }
    double off = fs / fl - 1;
    printf("# tuned: SC mode %d (largest axial effective mass %.4g kg) at "
           "%.6g Hz, LV + M0 axial mode nearest the thrust oscillation "
           "(%.5g Hz) at %.6g Hz: offset %+.3f %%; stiffness x %.6g\n",
           sbest + 1, mbest * mbest, fs, t.opts.osc_hz, fl, 100 * off,
           t.sc_stiff_scale);
    CHECK(fabs(off) <= 0.02, "tuned: direct eigen-solutions put the SC's "
          "main axial mode within 2 %% of the driven LV + M0 mode (%+.3f %%)",
          100 * off);
    CHECK(sbest + 1 == t.tuned_sc_mode &&
              fabs(fs / t.tuned_sc_hz - 1) < 1e-6 &&
              fabs(fl / t.tuned_lv_hz - 1) < 1e-6,
          "tuned: recorded pair (SC %d %.6g Hz, LV+M0 %.6g Hz) = direct",
          t.tuned_sc_mode, t.tuned_sc_hz, t.tuned_lv_hz);
    free(Ko); free(Mo); free(ls); free(ps); free(Ml); free(ll); free(pl);
    sample_free(&t);

    /* offset, inertia (issue 16): the property each claims, from the
       physical mass matrices (rigid_mass_direct), not the cantilever route */
    gm_sample v;
    sample_opts_default(&o);
    o.variant = GM_SAMPLE_OFFSET;
    rc = 1;
    if (!variant_skipped("offset")) {
        rc = sample_build(&o, &v, &e);
        CHECK(rc == 0, "offset variant builds (%s)", e.msg);
    }
    if (!rc) {
        rigid_mass_direct(&v.newsc, (const double(*)[3])v.sc_xyz,
                          v.iface_xyz, Mii);
        /* M(T1,R3) = -m y_cg, M(T1,R2) = m z_cg about the interface */
        double ycg = -Mii[0 + 6 * 5] / Mii[0], zcg = Mii[0 + 6 * 4] / Mii[0];
        printf("# offset: spacecraft mass %.6g kg, centre of gravity y %.4g "
               "m, z %.4g m off the axis\n", Mii[0], ycg, zcg);
        CHECK(hypot(ycg, zcg) > 0.5 && fabs(v.sc_cant.M_ii[0] - Mii[0]) <=
                                           1e-9 * Mii[0],
              "offset: centre of gravity %.3g m off the axis (> 0.5 m), "
              "M_ii(T1,T1) %.6g = direct %.6g", hypot(ycg, zcg),
              v.sc_cant.M_ii[0], Mii[0]);
        sample_free(&v);
    }
    sample_opts_default(&o);
    o.variant = GM_SAMPLE_INERTIA;
    rc = 1;
    if (!variant_skipped("inertia")) {
        rc = sample_build(&o, &v, &e);
        CHECK(rc == 0, "inertia variant builds (%s)", e.msg);
    }
    if (!rc) {
        rigid_mass_direct(&v.newsc, (const double(*)[3])v.sc_xyz,
                          v.iface_xyz, Mii);
        rigid_mass_direct(&v.lv, (const double(*)[3])lvx, v.iface_xyz, Mrr);
        double q = Mii[3 + 6 * 3] / Mrr[3 + 6 * 3];
        printf("# inertia: roll inertia about the interface: spacecraft "
               "%.6g, LV %.6g kg m^2 (x %.6g); roll factor %.6g\n",
               Mii[21], Mrr[21], q, v.sc_roll_scale);
        CHECK(fabs(q / GM_SAMPLE_INERTIA_RATIO - 1) < 1e-9,
              "inertia: spacecraft roll inertia %.6g = %.6g x the LV's",
              Mii[21], q);
        sample_free(&v);
    }
    sample_opts_default(&o);
    o.variant = GM_SAMPLE_RESONANT;
    rc = sample_build(&o, &v, &e);
    CHECK(rc == 0, "resonant variant builds (%s)", e.msg);
    if (!rc) {
        /* the oscillations sit on LV + M0 frequencies of its own table */
        const gm_table *tb = &v.ref_lv_m0_dummy;
        int hit_a = 0, hit_l = 0;
        for (int r = 0; r < tb->nrow; r++) {
            double f = tb->data[(size_t)r * tb->ncol + 1];
            hit_a |= fabs(f - v.opts.osc_hz) <= 1e-12 * f;
            hit_l |= fabs(f - v.opts.lat_hz) <= 1e-12 * f;
        }
        printf("# resonant: thrust oscillation %.3g of the plateau at %.6g "
               "Hz, lateral %.3g at %.6g Hz\n", v.opts.osc_amp,
               v.opts.osc_hz, v.opts.lat_amp, v.opts.lat_hz);
        CHECK(hit_a && hit_l && v.opts.osc_amp == GM_SAMPLE_RESONANT_OSC,
              "resonant: both oscillations on LV + M0 modes (%.6g, %.6g Hz)",
              v.opts.osc_hz, v.opts.lat_hz);
        sample_free(&v);
    }
    /* issue 16: truncated — the lowest 20 % of the new SC's modes
       delivered, the rigid mass, the LTM run and the references all-mode:
       the delivered modes' effective masses fall short of M_ii, and the
       delivered shapes are the default sample's first 12 */
    sample_opts_default(&o);
    o.variant = GM_SAMPLE_TRUNCATED;
    gm_err_clear(&e);
    rc = 1;
    if (!variant_skipped("truncated (second build)")) {
        rc = sample_build(&o, &v, &e);
        CHECK(rc == 0, "truncated variant builds (%s)", e.msg);
    }
    if (!rc) {
        int keep = v.sc_nkept, S = v.sc_cant.nmode, same = 1;
        double eff = 0;
        for (int k = 0; k < keep; k++)
            eff += v.sc_cant.m_di[k] * v.sc_cant.m_di[k];
        size_t nsh = (size_t)keep * (size_t)v.sc_modes.npoint * 6;
        for (size_t j = 0; j < nsh; j++)
            same &= v.sc_modes.shape[j] == s0->sc_modes.shape[j];
        printf("# truncated: %d of %d modes delivered (up to %.4g Hz), "
               "axial effective mass %.4g of %.6g kg\n", keep, S,
               v.sc_modes.mode[keep - 1].cycles, eff, v.sc_cant.M_ii[0]);
        CHECK(keep == 12 && S == 60 && v.sc_modes.nmode == keep &&
                  v.sc_modes.elemres[0].nmode == keep &&
                  v.sc_modes_tab.nrow == keep && same &&
                  v.ref_qs_peaks.nrow == S && v.sc_ltm.nset == 6 &&
                  v.sc_mass.data[1] == s0->sc_mass.data[1] &&
                  eff < 0.99 * v.sc_cant.M_ii[0],
              "truncated: %d of %d modes delivered (the default's shapes), "
              "rigid mass, LTM run and references of all %d; T1 effective "
              "mass of the delivered modes %.4g of %.6g", keep, S, S, eff,
              v.sc_cant.M_ii[0]);
        sample_free(&v);
    }
}

int main(void)
{
    gm_sample s;
    gm_err e = {0};
    double t0 = now_s();
    int rc = sample_build(NULL, &s, &e);
    double t1 = now_s();
    CHECK(rc == 0, "sample_build (%s)", e.msg);
    if (rc)
        return check_done();
    char dir[] = "/tmp/gmss_test_sample_XXXXXX";
    CHECK(mkdtemp(dir) != NULL, "scratch directory");
    rc = sample_write(&s, dir, &e);
    double t2 = now_s();
    CHECK(rc == 0, "sample_write (%s)", e.msg);
    printf("# build %.3f s, write %.3f s; C = %d composite modes, dt %g s, "
           "%d samples; thrust oscillation %.3f Hz, lateral %.3f Hz\n",
           t1 - t0, t2 - t1, s.ncomp, s.opts.dt, (int)s.event_q.nrow,
           s.opts.osc_hz, s.opts.lat_hz);

    test_lv_mass(&s);
    test_rigid_modes(&s);
    test_spacecraft_all(&s);
    test_recursion(&s);
    test_equilibrium(&s, 0);
    test_equilibrium(&s, 7);
    test_equilibrium(&s, s.sc_cant.nmode - 1);
    if (rc == 0)
        test_files(&s, dir);
    if (rc == 0)
        test_ltm(&s, dir);
    test_writer_errors(dir);
    test_variants(&s);
    test_gpwg(&s, dir);

    /* coupled reference: plateau rigid-body acceleration T/m is a floor of
     * the interface axial acceleration peak */
    double mtot = s.lv_Mrr[0] + s.sc_cant.M_ii[0];
    double a_rigid = s.opts.thrust / mtot;
    double apk = s.ref_iface_accel.data[1];
    CHECK(apk >= a_rigid && apk <= 4 * a_rigid, "coupled interface T1 peak "
          "%.3f m/s^2 between T/m = %.3f and 4 T/m", apk, a_rigid);

    const char *files[] = {
        "composite_modes.csv", "dummy_modes.csv", "dummy_rigid_mass.csv",
        "newsc_modes.csv", "newsc_rigid_mass.csv", "event_force.csv",
        "event_qddot.csv", "event_q.csv", "event_qdot.csv",
        "ref_lv_m0_dummy.csv", "ref_lv_m0_zero.csv",
        "ref_coupled_qs_peaks.csv", "ref_coupled_member_peaks.csv",
        "ref_coupled_iface_accel.csv", "composite_modes.pch",
        "newsc_modes.pch", "newsc_ltm.pch", "newsc_modes.op2"};
    char path[2048];
    int missing = 0;
    for (size_t k = 0; k < sizeof files / sizeof files[0]; k++) {
        snprintf(path, sizeof path, "%s/%s", dir, files[k]);
        missing += access(path, F_OK) != 0;
        remove(path);
    }
    CHECK(missing == 0, "all %zu sample files written (%d missing)",
          sizeof files / sizeof files[0], missing);
    rmdir(dir);
    sample_free(&s);
    return check_done();
}
