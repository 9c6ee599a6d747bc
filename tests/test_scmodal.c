/* test_scmodal.c — core/scmodal (method.md §1): CHOLMOD sparse results
 * against the dense LAPACK computations of core/stick (stick_cantilever)
 * and dense solves written here, on the sample problem's 3-D spacecraft
 * frame; effective masses summing to M_ii; interface determinacy. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "check.h"
#include "lapack.h"
#include "sample.h"
#include "sample_mp.h"
#include "scmodal.h"
#include "stick.h"

/* Dense column-major n x n to CSC; upper = 1 keeps only r <= c. */
static void dense_to_csc(int n, const double *A, int upper, gm_matrix *m)
{
    memset(m, 0, sizeof *m);
    m->nrow = m->ncol = n;
    m->form = upper ? 6 : 1;
    m->colptr = calloc((size_t)n + 1, sizeof *m->colptr);
    int64_t nnz = 0;
    for (int c = 0; c < n; c++)
        for (int r = 0; r < n; r++)
            nnz += A[r + (size_t)n * c] != 0 && (!upper || r <= c);
    m->rowind = malloc((size_t)(nnz ? nnz : 1) * sizeof *m->rowind);
    m->val = malloc((size_t)(nnz ? nnz : 1) * sizeof *m->val);
    nnz = 0;
    for (int c = 0; c < n; c++) {
        m->colptr[c] = nnz;
        for (int r = 0; r < n; r++)
            if (A[r + (size_t)n * c] != 0 && (!upper || r <= c)) {
                m->rowind[nnz] = r;
                m->val[nnz++] = A[r + (size_t)n * c];
            }
    }
    m->colptr[n] = nnz;
    m->nnz = nnz;
}

static double maxdiff(size_t n, const double *a, const double *b,
                      double *scale)
{
    double d = 0, s = 0;
    for (size_t k = 0; k < n; k++) {
        d = fmax(d, fabs(a[k] - b[k]));
        s = fmax(s, fabs(b[k]));
    }
    if (scale)
        *scale = s;
    return s > 0 ? d / s : d;
}

typedef struct geo {
    double *xyz;
    int32_t *comp;
} geo;

static void sample_geo(const gm_sample *s, geo *g)
{
    int n = s->newsc.ndof;
    g->xyz = malloc((size_t)n * 3 * sizeof *g->xyz);
    g->comp = malloc((size_t)n * sizeof *g->comp);
    for (int r = 0; r < n; r++) {
        memcpy(g->xyz + 3 * r, s->sc_xyz[r / 6], 3 * sizeof *g->xyz);
        g->comp[r] = r % 6 + 1;
    }
}

static int ltm_rows(void *user, int64_t n, const double *u, int64_t p,
                    double *out, gm_err *e)
{
    (void)e;
    (void)n;
    const int *rows = user;
    for (int64_t k = 0; k < p; k++)
        out[k] = 2.0 * u[rows[k]];
    return 0;
}

static void test_sample_frame(void)
{
    gm_sample s;
    gm_err e;
    gm_err_clear(&e);
    if (sample_build(NULL, &s, &e)) {
        CHECK(0, "sample_build (%s)", e.msg);
        return;
    }
    const gm_stick *sc = &s.newsc;
    const gm_cantilever *ca = &s.sc_cant;
    int n = sc->ndof, no = ca->no, S = ca->nmode;
    gm_matrix K, M, Ku, Mu;
    dense_to_csc(n, sc->K, 0, &K);
    dense_to_csc(n, sc->M, 0, &M);
    dense_to_csc(n, sc->K, 1, &Ku);
    dense_to_csc(n, sc->M, 1, &Mu);
    geo g;
    sample_geo(&s, &g);
    int32_t idof[7] = {0, 1, 2, 3, 4, 5, 6};
    /* OGPWG-like mass properties about the basic origin, independently:
     * dense M with the rigid-body modes about (0,0,0) written out here */
    double mo[36] = {0}, org[3] = {0, 0, 0};
    {
        double *G = calloc((size_t)n * 6, sizeof *G);
        for (int r = 0; r < n; r++) {
            const double *x = g.xyz + 3 * r;
            int c = r % 6;
            if (c < 3) {
                G[r + (size_t)n * c] = 1;
                /* rotation about X: (0, -z, y); Y: (z, 0, -x); Z: (-y, x, 0) */
                double rot[3][3] = {{0, x[2], -x[1]}, {-x[2], 0, x[0]},
                                    {x[1], -x[0], 0}};
                for (int k = 0; k < 3; k++)
                    G[r + (size_t)n * (3 + k)] = rot[c][k];
            } else {
                G[r + (size_t)n * c] = 1;
            }
        }
        for (int a = 0; a < 6; a++)
            for (int b = 0; b < 6; b++) {
                double v = 0;
                for (int i = 0; i < n; i++)
                    for (int j = 0; j < n; j++)
                        v += G[i + (size_t)n * a] * sc->M[i + (size_t)n * j] *
                             G[j + (size_t)n * b];
                mo[a + 6 * b] = v;
            }
        free(G);
    }
    int rows[4] = {6, 13, 20, 64};
    gm_scm_input in = {0};
    in.K = &K;
    in.M = &M;
    in.ni = 6;
    in.idof_i = idof;
    in.dof_xyz = g.xyz;
    in.dof_comp = g.comp;
    in.ref_xyz = s.sc_xyz[0];
    in.S = S;
    in.phi_s = ca->phi;
    in.ldphi = no;
    in.gpwg_mo = mo;
    in.gpwg_ref_xyz = org;
    in.ltm_map = ltm_rows;
    in.ltm_user = rows;
    in.ltm_p = 4;
    gm_scmodal r;
    int st = scm_compute(&in, &r, &e);
    CHECK(st == 0, "scm_compute on the sample frame (%s)", e.msg);
    if (!st) {
        CHECK(r.no == no && r.idof_o[0] == 6 && r.idof_o[no - 1] == n - 1,
              "o-set = DOFs 6..%d", n - 1);
        CHECK(maxdiff((size_t)no * 6, r.phi_R, ca->phi_R, NULL) < 1e-9,
              "phi_R (CHOLMOD) = dense LAPACK -K_oo^-1 K_oi (%.1e)",
              maxdiff((size_t)no * 6, r.phi_R, ca->phi_R, NULL));
        CHECK(r.determinate == 1 && r.nrb == 6 && r.rigid_diff_rel < 1e-10,
              "determinate interface: phi_R = geometric to %.1e",
              r.rigid_diff_rel);
        CHECK(maxdiff(36, r.M_ii, ca->M_ii, NULL) < 1e-10,
              "M_ii = dense [phi_R; I]^T M [phi_R; I] (%.1e)",
              maxdiff(36, r.M_ii, ca->M_ii, NULL));
        CHECK_REL(r.M_ii[0], 1642.19, 1e-5, "spacecraft mass");
        CHECK(r.gpwg_diff_rel < 1e-10, "mass properties about the origin "
              "moved to the interface (scm_gpwg_move) = M_ii (%.1e)",
              r.gpwg_diff_rel);
        CHECK(maxdiff((size_t)S * 6, r.m_si, ca->m_di, NULL) < 1e-9,
              "m_si = dense phi_s^T M phi_R (%.1e)",
              maxdiff((size_t)S * 6, r.m_si, ca->m_di, NULL));
        CHECK(r.genmass_maxdev < 1e-9, "modes unit modal mass (%.1e)",
              r.genmass_maxdev);
        int ok = 1;
        double resmax = 0;
        for (int i = 0; i < 6; i++) {
            ok &= fabs(r.eff_cum_pct[(S - 1) + (size_t)S * i] - 100) < 1e-8;
            for (int j = 0; j < 6; j++)
                resmax = fmax(resmax, fabs(r.M_res[i + 6 * j]));
        }
        CHECK(ok, "effective masses of all %d modes sum to 100 %% of M_ii "
              "per direction", S);
        CHECK(resmax < 1e-9 * r.M_ii[0], "M_res = 0 with all modes (%.1e)",
              resmax);
        /* u_static by a dense LAPACK solve */
        double *Ko = malloc((size_t)no * no * sizeof *Ko);
        double *Bd = malloc((size_t)no * 6 * sizeof *Bd);
        int *ip = malloc((size_t)no * sizeof *ip);
        for (int j = 0; j < no; j++)
            for (int i = 0; i < no; i++)
                Ko[i + (size_t)no * j] =
                    sc->K[ca->idof_o[i] + (size_t)n * ca->idof_o[j]];
        for (int a = 0; a < 6; a++)
            for (int i = 0; i < no; i++) {
                double v = sc->M[ca->idof_o[i] + (size_t)n * a];
                for (int j = 0; j < no; j++)
                    v += sc->M[ca->idof_o[i] + (size_t)n * ca->idof_o[j]] *
                         ca->phi_R[j + (size_t)no * a];
                Bd[i + (size_t)no * a] = v;
            }
        int six = 6, info;
        dgesv_(&no, &six, Ko, &no, ip, Bd, &no, &info);
        CHECK(info == 0 && maxdiff((size_t)no * 6, r.u_static, Bd, NULL) <
              1e-9, "u_static = dense K_oo^-1 M_oo phi_R (%.1e)",
              maxdiff((size_t)no * 6, r.u_static, Bd, NULL));
        /* the modal expansion of u_static: sum_s phi_s m_si / w_s^2 */
        double mx = 0, um = 0;
        for (int a = 0; a < 6; a++)
            for (int i = 0; i < no; i++) {
                double v = 0;
                for (int k = 0; k < S; k++)
                    v += ca->phi[i + (size_t)no * k] * r.m_si[k + (size_t)S * a] /
                         ca->lambda[k];
                mx = fmax(mx, fabs(v - r.u_static[i + (size_t)no * a]));
                um = fmax(um, fabs(r.u_static[i + (size_t)no * a]));
            }
        CHECK(mx < 1e-8 * um, "u_static = sum_s phi_s m_si / omega_s^2 "
              "with all modes (%.1e)", mx / um);
        int lok = r.ltm_static != NULL && r.ltm_p == 4;
        for (int a = 0; lok && a < 6; a++)
            for (int k = 0; k < 4; k++)
                lok &= fabs(r.ltm_static[k + 4 * a] -
                            2 * Bd[(rows[k] - 6) + (size_t)no * a]) <=
                       1e-9 * um;
        CHECK(lok, "LTM_static through the user map");
        free(Ko);
        free(Bd);
        free(ip);
    }

    /* one-triangle storage (form 6 DMIG) gives the same */
    gm_scmodal ru;
    in.K = &Ku;
    in.M = &Mu;
    st = scm_compute(&in, &ru, &e);
    CHECK(st == 0 && maxdiff((size_t)no * 6, ru.phi_R, r.phi_R, NULL) < 1e-12 &&
          maxdiff(36, ru.M_ii, r.M_ii, NULL) < 1e-12 &&
          maxdiff((size_t)no * 6, ru.u_static, r.u_static, NULL) < 1e-12,
          "upper-triangle storage = full storage (%s)", e.msg);
    scm_free(&ru);
    in.K = &K;
    in.M = &M;
    scm_free(&r);

    /* six DOFs on two grids that still fix the rigid body: determinate */
    int32_t kin[6] = {0, 1, 2, 3, 4, 6 + 1};
    in.idof_i = kin;
    in.S = 0;
    in.gpwg_mo = NULL;
    in.ltm_map = NULL;
    st = scm_compute(&in, &r, &e);
    CHECK(st == 0 && r.determinate == 1 && r.rigid_diff_rel < 1e-9,
          "T1 T2 T3 R1 R2 at the interface + T2 of the next node: "
          "determinate (%.1e) %s", r.rigid_diff_rel, e.msg);
    scm_free(&r);
    /* a redundant (non-determinate) interface */
    in.idof_i = idof;
    in.ni = 7;
    gm_err_clear(&e);
    st = scm_compute(&in, &r, &e);
    CHECK(st == GMSS_E_ARG && strstr(e.msg, "not statically determinate"),
          "redundant 7-DOF interface detected: %s", e.msg);
    scm_free(&r);
    in.accept_nondeterminate = 1;
    st = scm_compute(&in, &r, &e);
    CHECK(st == 0 && r.determinate == 0, "accepted when asked (%s)", e.msg);
    scm_free(&r);
    /* a redundant interface with a determinate count: node 0 T1..R3 minus
     * R1, plus T1 of node 1 — the axial DOF twice, torsion free */
    int32_t red[6] = {0, 1, 2, 4, 5, 6};
    in.idof_i = red;
    in.ni = 6;
    in.accept_nondeterminate = 0;
    gm_err_clear(&e);
    st = scm_compute(&in, &r, &e);
    CHECK(st < 0 && (strstr(e.msg, "restrain") ||
                     strstr(e.msg, "not statically determinate")),
          "axial DOF twice, torsion free: rejected (%s)", e.msg);
    scm_free(&r);
    /* too few: translations only */
    in.ni = 3;
    in.idof_i = idof;
    gm_err_clear(&e);
    st = scm_compute(&in, &r, &e);
    CHECK(st < 0 && (strstr(e.msg, "restrain") || strstr(e.msg, "too few")),
          "translations-only interface rejected (%s)", e.msg);
    scm_free(&r);
    in.ni = 6;

    /* non-unit modes, asymmetric K */
    double *ph2 = malloc((size_t)no * S * sizeof *ph2);
    for (size_t k = 0; k < (size_t)no * S; k++)
        ph2[k] = 2 * ca->phi[k];
    in.S = S;
    in.phi_s = ph2;
    gm_err_clear(&e);
    st = scm_compute(&in, &r, &e);
    CHECK(st == GMSS_E_ARG && strstr(e.msg, "modal mass"),
          "modes not unit modal mass: %s", e.msg);
    scm_free(&r);
    free(ph2);
    in.S = 0;
    K.val[K.colptr[7] + 1] *= 1.01;
    gm_err_clear(&e);
    st = scm_compute(&in, &r, &e);
    CHECK(st == GMSS_E_ARG && strstr(e.msg, "not symmetric"),
          "asymmetric K: %s", e.msg);
    scm_free(&r);

    /* DOF labels (DMIG) -> interface DOFs and geometry */
    gm_matrix Kl = Ku;
    int32_t *rg = malloc((size_t)n * sizeof *rg), *rc = malloc((size_t)n * sizeof *rc);
    gm_grid grids[GM_SAMPLE_SC_NODES];
    for (int p = 0; p < GM_SAMPLE_SC_NODES; p++) {
        grids[p] = (gm_grid){p == 0 ? 116 : 300 + p, 0, 0, 0,
                             {s.sc_xyz[p][0], s.sc_xyz[p][1], s.sc_xyz[p][2]}};
    }
    for (int k = 0; k < n; k++) {
        rg[k] = grids[k / 6].id;
        rc[k] = k % 6 + 1;
    }
    Kl.row_grid = rg;
    Kl.row_comp = rc;
    int32_t li[6], lni = 0;
    st = scm_grid_dofs(&Kl, 116, li, &lni, &e);
    CHECK(st == 0 && lni == 6 && li[0] == 0 && li[5] == 5,
          "interface DOFs of grid 116 from labels");
    double *xyz = malloc((size_t)n * 3 * sizeof *xyz);
    int32_t *cp = malloc((size_t)n * sizeof *cp);
    st = scm_dof_geometry(&Kl, grids, GM_SAMPLE_SC_NODES, xyz, cp, &e);
    CHECK(st == 0 && memcmp(xyz, g.xyz, (size_t)n * 3 * sizeof *xyz) == 0 &&
          memcmp(cp, g.comp, (size_t)n * sizeof *cp) == 0,
          "DOF geometry from labels and grids");
    st = scm_grid_dofs(&Kl, 999, li, &lni, &e);
    CHECK(st == GMSS_E_NOTFOUND, "absent grid: %s", e.msg);
    free(xyz);
    free(cp);
    free(rg);
    free(rc);

    gm_matrix_free(&K);
    gm_matrix_free(&M);
    gm_matrix_free(&Ku);
    gm_matrix_free(&Mu);
    free(g.xyz);
    free(g.comp);
    sample_free(&s);
}

/* modal-table route: hand numbers */
static void test_tables(void)
{
    double m[4] = {3, 1, 0.5, 2}; /* S = 2, ni = 2: m_s1 = {3, 1}, m_s2 = {0.5, 2} */
    double Mii[4] = {20, 1, 1, 10}, eff[4], cum[4], Mres[4];
    gm_err e;
    int st = scm_effective_mass(2, 2, m, 2, Mii, eff, cum, Mres, &e);
    CHECK(st == 0, "effective mass table");
    CHECK(eff[0] == 9 && eff[1] == 1 && eff[2] == 0.25 && eff[3] == 4,
          "effective masses m_si^2");
    CHECK_REL(cum[1], 50.0, 1e-15, "cumulative %% direction 1 (10 of 20)");
    CHECK_REL(cum[3], 42.5, 1e-15, "cumulative %% direction 2 (4.25 of 10)");
    CHECK_REL(Mres[0], 10, 1e-15, "M_res(1,1)");
    CHECK_REL(Mres[2], 1 - (3 * 0.5 + 1 * 2), 1e-15, "M_res(1,2)");
    Mii[0] = 0;
    st = scm_effective_mass(2, 2, m, 2, Mii, eff, cum, Mres, &e);
    CHECK(st == 0 && isnan(cum[0]), "zero rigid mass: NAN percentage");
    Mii[0] = -1;
    st = scm_effective_mass(2, 2, m, 2, Mii, eff, cum, Mres, &e);
    CHECK(st == GMSS_E_ARG, "negative rigid mass rejected: %s", e.msg);
}

/* scm_rigid_point (the geometric phi_R per point the run passes to the
 * bound's truncation corrections) against the closed form written out
 * here, and against the dense constraint modes -K_oo^-1 K_oi of
 * stick_cantilever (a different route: the stiffness, not the geometry)
 * at every point of the sample frame; a component subset selects
 * columns. */
static void test_rigid_point(void)
{
    gm_sample s;
    gm_err e;
    gm_err_clear(&e);
    if (sample_build(NULL, &s, &e)) {
        CHECK(0, "sample_build (%s)", e.msg);
        return;
    }
    const gm_cantilever *ca = &s.sc_cant;
    const double *ref = s.sc_xyz[0];
    int32_t all[6] = {1, 2, 3, 4, 5, 6};
    double worst_cf = 0, worst_k = 0;
    int st = 0;
    for (int p = 0; p < GM_SAMPLE_SC_NODES; p++) {
        double G[36];
        st |= scm_rigid_point(s.sc_xyz[p], ref, 6, all, G, &e);
        double dx = s.sc_xyz[p][0] - ref[0], dy = s.sc_xyz[p][1] - ref[1],
               dz = s.sc_xyz[p][2] - ref[2];
        /* rows T1 T2 T3 R1 R2 R3, columns unit t1 t2 t3 theta1 theta2 theta3 */
        const double cf[36] = {1, 0, 0, 0,   dz,  -dy,
                               0, 1, 0, -dz, 0,   dx,
                               0, 0, 1, dy,  -dx, 0,
                               0, 0, 0, 1,   0,   0,
                               0, 0, 0, 0,   1,   0,
                               0, 0, 0, 0,   0,   1};
        for (int k = 0; k < 36; k++)
            worst_cf = fmax(worst_cf, fabs(G[k] - cf[k]));
        /* node p >= 1 holds o-set rows 6 (p - 1) .. of the cantilever */
        for (int k = 0; p > 0 && k < 6; k++)
            for (int a = 0; a < 6; a++)
                worst_k = fmax(worst_k,
                               fabs(G[k * 6 + a] -
                                    ca->phi_R[(size_t)(6 * (p - 1) + k) +
                                              (size_t)ca->no * a]));
    }
    CHECK(st == 0 && worst_cf == 0, "scm_rigid_point = the closed form "
          "t + theta x d at all %d points (%.1e)", GM_SAMPLE_SC_NODES,
          worst_cf);
    CHECK(worst_k < 1e-9, "scm_rigid_point = -K_oo^-1 K_oi (dense, "
          "stick_cantilever) at the o-set points (%.1e)", worst_k);
    int32_t sub[3] = {1, 2, 6};
    double G3[18], G6[36];
    const double *x = s.sc_xyz[GM_SAMPLE_SC_NODES - 1];
    st = scm_rigid_point(x, ref, 3, sub, G3, &e) |
         scm_rigid_point(x, ref, 6, all, G6, &e);
    double dsub = 0;
    for (int k = 0; k < 6; k++)
        for (int a = 0; a < 3; a++)
            dsub = fmax(dsub, fabs(G3[k * 3 + a] - G6[k * 6 + sub[a] - 1]));
    CHECK(st == 0 && dsub == 0 && G3[1 * 3 + 2] == x[0] - ref[0] &&
              G3[0 * 3 + 2] == -(x[1] - ref[1]),
          "components 126: columns T1, T2, R3 of the full transformation");
    double bad[3] = {0, NAN, 0};
    int32_t badc[1] = {7};
    st = scm_rigid_point(bad, ref, 6, all, G6, &e);
    CHECK(st == GMSS_E_ARG && strstr(e.msg, "not finite"),
          "non-finite coordinate: error (%s)", e.msg);
    st = scm_rigid_point(x, ref, 1, badc, G6, &e);
    CHECK(st == GMSS_E_ARG && strstr(e.msg, "component 7"),
          "component 7: error (%s)", e.msg);
    sample_free(&s);
}

/* scm_gpwg_move / scm_rigid_mass_diff against closed forms: one point
 * mass m with inertia diag(Jx, Jy, Jz) at c; its rigid mass about a point
 * q is [m I, -m [c-q]x; m [c-q]x, J + m (|c-q|^2 I - (c-q)(c-q)^T)]
 * (the standard mass matrix of a rigid body, [d]x the cross-product
 * matrix). */
static void rigid_mass_closed(double m, const double *J, const double *c,
                              const double *q, double *M)
{
    double d[3] = {c[0] - q[0], c[1] - q[1], c[2] - q[2]};
    double dd = d[0] * d[0] + d[1] * d[1] + d[2] * d[2];
    double X[9] = {0, -d[2], d[1], d[2], 0, -d[0], -d[1], d[0], 0}; /* [d]x
                                                                     row-major */
    memset(M, 0, 36 * sizeof *M);
    for (int a = 0; a < 3; a++) {
        M[a + 6 * a] = m;
        for (int b = 0; b < 3; b++) {
            /* translation-rotation block: f = m (theta x d) = -m [d]x theta */
            M[a + 6 * (3 + b)] = -m * X[3 * a + b];
            M[(3 + b) + 6 * a] = -m * X[3 * a + b];
            M[(3 + a) + 6 * (3 + b)] =
                (a == b ? J[a] + m * dd : 0) - m * d[a] * d[b];
        }
    }
}

static void test_gpwg_move(void)
{
    const double m = 7.5, J[3] = {2, 3, 4}, c[3] = {1.2, -0.7, 2.5},
                 ref[3] = {0.3, 0.4, -0.2}, p[3] = {-2, 1.5, 0.8};
    double Mr[36], Mp[36], mo[36], got[36];
    rigid_mass_closed(m, J, c, ref, Mr);
    rigid_mass_closed(m, J, c, p, Mp);
    for (int a = 0; a < 6; a++) /* OGPWG holds it row-major */
        for (int b = 0; b < 6; b++)
            mo[6 * a + b] = Mr[a + 6 * b];
    scm_gpwg_move(mo, ref, p, got);
    double d = 0;
    for (int k = 0; k < 36; k++)
        d = fmax(d, fabs(got[k] - Mp[k]));
    CHECK(d < 1e-12, "scm_gpwg_move: a point mass's rigid mass about the "
          "reference point moved to p = its closed form about p (%.1e)", d);
    scm_gpwg_move(mo, ref, ref, got);
    d = 0;
    for (int k = 0; k < 36; k++)
        d = fmax(d, fabs(got[k] - Mr[k]));
    CHECK(d == 0, "scm_gpwg_move to the reference point itself: unchanged");
    /* normalised difference: one entry off by 0.4 against diag 2 and 8 */
    double B[36] = {0}, A[36];
    for (int k = 0; k < 6; k++)
        B[7 * k] = k < 3 ? 2 : 8;
    memcpy(A, B, sizeof A);
    A[0 + 6 * 4] += 0.4;
    int32_t ia = -1, ib = -1;
    double r = scm_rigid_mass_diff(A, B, &ia, &ib);
    CHECK(fabs(r - 0.1) < 1e-15 && ia == 0 && ib == 4,
          "scm_rigid_mass_diff: 0.4 / sqrt(2 x 8) = 0.1 at (T1, R2): %.17g "
          "(%d, %d)", r, (int)ia, (int)ib);
    CHECK(scm_rigid_mass_diff(B, B, NULL, NULL) == 0, "equal matrices: 0");
}

/* Issue 17: a redundant interface of several grids (core/sample_mp's
 * 4-grid spacecraft frame, 54 DOFs) through CHOLMOD against the dense
 * LAPACK cantilever of core/stick (the modal-table route's numbers):
 * phi_R, M_ii, m_si, u_static and the boundary stiffness K_bb = K_ii +
 * K_io phi_R (n_i x n_i).  Both are double-precision solves of the same
 * K_oo: measured agreement 1e-15 (4 grids) .. 3e-13 (one grid); the
 * checks want GM_TEST_MP_RTOL.  One grid of it (6 DOFs, determinate):
 * K_bb is rounding only, relative to the largest K entry. */
#define GM_TEST_MP_RTOL 1e-9
static void test_multigrid(void)
{
    static const struct {
        const char *name;
        int comps[GM_MP_NGRID];
    } sets[] = {{"4 x 123456", {63, 63, 63, 63}},
                {"G1 123456, G2-G4 123", {63, 7, 7, 7}},
                {"G1 123456 only", {63, 0, 0, 0}}};
    gm_mp_frame sc;
    gm_err e;
    gm_err_clear(&e);
    if (gm_mp_build_sc(&sc, GM_MP_SC_KS, GM_MP_SC_MS, GM_MP_SC_MT, &e)) {
        CHECK(0, "gm_mp_build_sc (%s)", e.msg);
        gm_mp_frame_free(&sc);
        return;
    }
    int n = sc.n;
    gm_matrix K, M;
    dense_to_csc(n, sc.K, 1, &K); /* one triangle, as DMIG form 6 */
    dense_to_csc(n, sc.M, 0, &M);
    double *xyz = malloc((size_t)n * 3 * sizeof *xyz);
    int32_t *comp = malloc((size_t)n * sizeof *comp);
    for (int r = 0; r < n; r++) {
        memcpy(xyz + 3 * r, sc.xyz[r / 6], 3 * sizeof *xyz);
        comp[r] = r % 6 + 1;
    }
    double kbig = 0;
    for (size_t k = 0; k < (size_t)n * n; k++)
        kbig = fmax(kbig, fabs(sc.K[k]));
    for (size_t t = 0; t < sizeof sets / sizeof sets[0]; t++) {
        gm_mp_iset is = {.name = sets[t].name};
        memcpy(is.comps, sets[t].comps, sizeof is.comps);
        gm_mp_iset_fill(&is);
        int ni = is.ni;
        gm_cantilever ct = {0};
        if (gm_mp_cantilever(&sc, &is, &ct, &e)) {
            CHECK(0, "%s: dense cantilever (%s)", is.name, e.msg);
            cantilever_free(&ct);
            continue;
        }
        double Kbb[GM_MP_MAXNI * GM_MP_MAXNI];
        gm_mp_boundary_stiffness(&sc, &is, &ct, Kbb);
        int32_t idof[GM_MP_MAXNI];
        for (int a = 0; a < ni; a++)
            idof[a] = is.sc_dof[a];
        int S = ct.nmode;
        gm_scm_input in = {0};
        in.K = &K;
        in.M = &M;
        in.ni = ni;
        in.idof_i = idof;
        in.dof_xyz = xyz;
        in.dof_comp = comp;
        in.ref_xyz = sc.xyz[0];
        in.S = S;
        in.phi_s = ct.phi;
        in.ldphi = ct.no;
        gm_scmodal out;
        int rc = scm_compute(&in, &out, &e);
        if (ni > 6)
            CHECK(rc == GMSS_E_ARG && strstr(e.msg, "redundant"),
                  "%s: n_i %d refused unless accepted: '%s'", is.name, ni,
                  e.msg);
        scm_free(&out);
        in.accept_nondeterminate = 1;
        gm_err_clear(&e);
        rc = scm_compute(&in, &out, &e);
        CHECK(rc == 0, "%s: scm_compute, n_i %d (%s)", is.name, ni,
              rc ? e.msg : "ok");
        if (rc) {
            scm_free(&out);
            cantilever_free(&ct);
            continue;
        }
        /* the idof_o of both are the ascending o-set */
        int same_o = out.no == ct.no;
        for (int o = 0; same_o && o < ct.no; o++)
            same_o = out.idof_o[o] == ct.idof_o[o];
        CHECK(same_o, "%s: o-set %d DOFs in the same order", is.name, out.no);
        double sk = 0;
        double dR = maxdiff((size_t)ct.no * ni, out.phi_R, ct.phi_R, NULL);
        double dM = maxdiff((size_t)ni * ni, out.M_ii, ct.M_ii, NULL);
        double dm = maxdiff((size_t)S * ni, out.m_si, ct.m_di, NULL);
        double dK = maxdiff((size_t)ni * ni, out.K_bb, Kbb, &sk);
        printf("# %s: n_i %d, S %d: phi_R %.2e, M_ii %.2e, m_si %.2e, K_bb "
               "%.2e (largest %.4g, %.3g of the largest K entry); "
               "determinate %d\n", is.name, ni, S, dR, dM, dm, dK, sk,
               sk / kbig, out.determinate);
        CHECK(dR <= GM_TEST_MP_RTOL && dM <= GM_TEST_MP_RTOL &&
                  dm <= GM_TEST_MP_RTOL,
              "%s: phi_R, M_ii, m_si = the dense cantilever's (%.2e, %.2e, "
              "%.2e relative)", is.name, dR, dM, dm);
        if (ni > 6)
            CHECK(dK <= GM_TEST_MP_RTOL && sk > 1e-3 * kbig &&
                      out.determinate == 0,
                  "%s: K_bb = K_ii + K_io phi_R of the dense solve (%.2e "
                  "relative), not 0 (%.3g of the largest K entry), not "
                  "determinate", is.name, dK, sk / kbig);
        else
        {
            double kb = 0;
            for (int k = 0; k < ni * ni; k++)
                kb = fmax(kb, fabs(out.K_bb[k]));
            CHECK(kb <= GM_TEST_MP_RTOL * kbig && out.determinate == 1,
                  "%s: K_bb of a determinate interface is rounding (%.2e of "
                  "the largest K entry), determinate", is.name, kb / kbig);
        }
        /* u_static = K_oo^-1 M [phi_R; I] by a dense solve here */
        {
            int no = ct.no;
            double *Koo = malloc((size_t)no * no * sizeof *Koo);
            double *B = calloc((size_t)no * ni, sizeof *B);
            for (int j = 0; j < no; j++)
                for (int i = 0; i < no; i++)
                    Koo[i + (size_t)no * j] =
                        sc.K[ct.idof_o[i] + (size_t)n * ct.idof_o[j]];
            for (int a = 0; a < ni; a++)
                for (int i = 0; i < no; i++) {
                    double v = sc.M[ct.idof_o[i] + (size_t)n * idof[a]];
                    for (int j = 0; j < no; j++)
                        v += sc.M[ct.idof_o[i] + (size_t)n * ct.idof_o[j]] *
                             ct.phi_R[j + (size_t)no * a];
                    B[i + (size_t)no * a] = v;
                }
            gm_lapack_int nn = no, nr = ni, info = 0;
            gm_lapack_int *ip = malloc((size_t)no * sizeof *ip);
            dgesv_(&nn, &nr, Koo, &nn, ip, B, &nn, &info);
            free(ip);
            double du = info ? 1 : maxdiff((size_t)no * ni, out.u_static, B,
                                           NULL);
            CHECK(info == 0 && du <= GM_TEST_MP_RTOL, "%s: u_static = dense "
                  "K_oo^-1 M [phi_R; I] (%.2e relative)", is.name, du);
            free(Koo);
            free(B);
        }
        scm_free(&out);
        cantilever_free(&ct);
    }
    free(xyz);
    free(comp);
    gm_matrix_free(&K);
    gm_matrix_free(&M);
    gm_mp_frame_free(&sc);
}

int main(void)
{
    test_multigrid();
    test_gpwg_move();
    test_tables();
    test_rigid_point();
    test_sample_frame();
    return check_done();
}
