/* sample_mp_write.c — the 4-grid multi-point problem as job files
 * (sample_mp_write.h).  Moved from tests/test_multipoint.c's job fixture
 * (issue 17 item 2) so that `gmss demo --variant multipoint` writes the
 * same problem the test checks against its physical solution. */
#include "sample_mp_write.h"

#include "csv_write.h"
#include "h5msc_write.h"
#include "lapack.h"
#include "modeset.h"
#include "recover.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#define PI 3.14159265358979323846

static const char *const cnm[6] = {"T1", "T2", "T3", "R1", "R2", "R3"};

/* Grid ids: G1..G4 = 101..104, the other spacecraft nodes 201..205. */
static int sc_node_id(int node) { return node < 4 ? 101 + node : 197 + node; }

static void dof_name(const gm_mp_iset *is, int a, char *b, size_t cap)
{
    snprintf(b, cap, "%d_%s", 101 + is->sc_dof[a] / 6, cnm[is->sc_dof[a] % 6]);
}

static int path_of(char *p, size_t cap, const char *dir, const char *name,
                   gm_err *e)
{
    int n = snprintf(p, cap, "%s/%s", dir, name);
    if (n < 0 || (size_t)n >= cap)
        return gm_err_set(e, GMSS_E_ARG, "multi-point sample: directory "
                          "name too long (%s)", dir);
    return 0;
}

/* A CSV table: ncol named columns, nrow rows (row-major data). */
int gm_mp_write_table(const char *dir, const char *name, int ncol, int nrow,
                     char (*names)[GM_NAME_MAX], const double *data,
                     gm_err *e)
{
    gm_table t;
    memset(&t, 0, sizeof t);
    t.ncol = ncol;
    t.nrow = nrow;
    t.colname = calloc((size_t)ncol, sizeof *t.colname);
    t.data = malloc(sizeof(double) * (size_t)ncol * nrow);
    if (!t.colname || !t.data) {
        gm_table_free(&t);
        return gm_err_set(e, GMSS_E_NOMEM, "multi-point sample: %s: no "
                          "memory", name);
    }
    for (int j = 0; j < ncol; j++)
        snprintf(t.colname[j], sizeof t.colname[j], "%s", names[j]);
    memcpy(t.data, data, sizeof(double) * (size_t)ncol * nrow);
    char path[4096];
    int rc = path_of(path, sizeof path, dir, name, e);
    if (!rc)
        rc = csv_write_table(&t, path, "gmss multi-point sample (4 grids)", e);
    gm_table_free(&t);
    return rc;
}

/* An n_i x n_i interface matrix with columns GRID_COMP. */
static int put_iface(const char *dir, const char *name, const gm_mp_iset *is,
                     const double *A, gm_err *e)
{
    int ni = is->ni;
    char (*nm)[GM_NAME_MAX] = calloc((size_t)ni, sizeof *nm);
    double *d = malloc(sizeof(double) * (size_t)ni * ni);
    int rc = GMSS_E_NOMEM;
    if (nm && d) {
        for (int a = 0; a < ni; a++) {
            dof_name(is, a, nm[a], sizeof nm[a]);
            for (int b = 0; b < ni; b++)
                d[(size_t)a * ni + b] = A[a + (size_t)ni * b];
        }
        rc = gm_mp_write_table(dir, name, ni, ni, nm, d, e);
    } else {
        gm_err_set(e, rc, "multi-point sample: %s: no memory", name);
    }
    free(nm);
    free(d);
    return rc;
}

/* A mode set: nmode modes of eigenvalues lam, npoint grids ids[], shapes
 * sh[(k npoint + p) 6 + q], unit modal mass, as MSC HDF5 (doubles: a
 * punch file's 11 digits were measured to move the recovered interface
 * shapes by 8e-5 through the near-repeated pairs of this model); the grid
 * geometry (INPUT/NODE/GRID, basic system) when geo is given: node p of
 * geo is point p. */
/* Session 13: CROD forces (AF, TRQ) of every beam of geo for nv DOF
 * vectors u[v][geo->n] (node p = point p) into a new element block of the
 * set with nv modes / one static solution. */
static gm_elemres *put_rods(gm_elemres *er, const gm_mp_frame *geo, int nv,
                            const double *u, gm_err *e)
{
    if (!er)
        return NULL;
    int ne = geo->nel;
    snprintf(er->table, sizeof er->table, "OEF1X");
    snprintf(er->etype, sizeof er->etype, "CROD");
    er->etype_code = 1;
    er->kind = GM_RES_FORCE;
    er->ncomp = 2;
    er->comp = calloc(2, sizeof *er->comp);
    er->eid = calloc((size_t)ne, sizeof *er->eid);
    er->sub = calloc((size_t)ne, sizeof *er->sub);
    er->value = calloc((size_t)nv * ne * 2, sizeof *er->value);
    if (!er->comp || !er->eid || !er->sub || !er->value) {
        gm_err_set(e, GMSS_E_NOMEM, "multi-point sample: no memory");
        return NULL;
    }
    er->nitem = ne;
    er->nmode = nv;
    snprintf(er->comp[0], GM_NAME_MAX, "AF");
    snprintf(er->comp[1], GM_NAME_MAX, "TRQ");
    for (int j = 0; j < ne; j++)
        er->eid[j] = GM_MP_SC_EID(j);
    for (int v = 0; v < nv; v++)
        gm_mp_rod_forces(geo, u + (size_t)v * geo->n,
                         er->value + (size_t)v * ne * 2);
    return er;
}

int gm_mp_write_modes(const char *dir, const char *name, int nmode,
                     const double *lam, int npoint, const int *ids,
                     const double *sh, const gm_mp_frame *geo, gm_err *e)
{
    gm_modeset m;
    memset(&m, 0, sizeof m);
    m.subcase = 1;
    snprintf(m.title, sizeof m.title, "GMSS MULTI-POINT FIXTURE");
    m.nmode = nmode;
    m.mode = calloc((size_t)nmode, sizeof *m.mode);
    m.npoint = npoint;
    m.point = calloc((size_t)npoint, sizeof *m.point);
    m.shape = malloc(sizeof(double) * (size_t)nmode * npoint * 6);
    int rc = 0;
    if (!m.mode || !m.point || !m.shape) {
        rc = gm_err_set(e, GMSS_E_NOMEM, "multi-point sample: %s: no "
                        "memory", name);
        goto out;
    }
    for (int k = 0; k < nmode; k++) {
        double w = sqrt(fabs(lam[k])); /* as NASTRAN: sqrt |lambda| */
        m.mode[k] = (gm_mode){k + 1, k + 1, lam[k], w, w / (2 * PI), 1.0,
                              lam[k]};
    }
    for (int p = 0; p < npoint; p++)
        m.point[p] = (gm_point){ids[p], GM_POINT_GRID, 0};
    memcpy(m.shape, sh, sizeof(double) * (size_t)nmode * npoint * 6);
    /* session 13: the spacecraft's beam forces per mode (CROD AF, TRQ) */
    if (geo && geo->nel > 0 && geo->n == npoint * 6 &&
        !put_rods(gm_modeset_add_elemres(&m, e), geo, nmode, sh, e)) {
        rc = e->status ? e->status : GMSS_E_NOMEM;
        goto out;
    }
    gm_h5_write_opts o;
    h5msc_write_opts_default(&o);
    o.force = 1;
    char path[4096];
    rc = path_of(path, sizeof path, dir, name, e);
    gm_grid g[GM_MP_MAXN];
    for (int p = 0; geo && p < npoint; p++) {
        g[p] = (gm_grid){ids[p], 0, 0, 0, {0, 0, 0}};
        memcpy(g[p].x, geo->xyz[p], sizeof g[p].x);
    }
    if (!rc)
        rc = h5msc_write_modesets(path, &m, 1, geo ? g : NULL,
                                  geo ? npoint : 0, &o, e);
out:
    for (int32_t b = 0; b < m.nelemres; b++)
        gm_elemres_free(&m.elemres[b]);
    free(m.elemres);
    free(m.mode);
    free(m.point);
    free(m.shape);
    return rc;
}

/* Histories: time + one column per composite mode, nt rows. */
static int put_hist(const char *dir, const char *name, int C, int nt,
                    double dt, const double *x /* C x nt */, gm_err *e)
{
    char (*nm)[GM_NAME_MAX] = calloc((size_t)C + 1, sizeof *nm);
    double *d = malloc(sizeof(double) * (size_t)(C + 1) * nt);
    int rc = GMSS_E_NOMEM;
    if (nm && d) {
        snprintf(nm[0], sizeof nm[0], "time");
        for (int c = 0; c < C; c++)
            snprintf(nm[c + 1], sizeof nm[c + 1], "mode_%d", c + 1);
        for (int k = 0; k < nt; k++) {
            d[(size_t)k * (C + 1)] = k * dt;
            for (int c = 0; c < C; c++)
                d[(size_t)k * (C + 1) + c + 1] = x[c + (size_t)C * k];
        }
        rc = gm_mp_write_table(dir, name, C + 1, nt, nm, d, e);
    } else {
        gm_err_set(e, rc, "multi-point sample: %s: no memory", name);
    }
    free(nm);
    free(d);
    return rc;
}

void gm_mp_grids_string(const int comps[GM_MP_NGRID], char *buf, size_t cap)
{
    size_t gl = 0;
    buf[0] = '\0';
    for (int g = 0; g < GM_MP_NGRID && gl < cap; g++) {
        gl += (size_t)snprintf(buf + gl, cap - gl, "%s%d:", g ? ", " : "",
                               101 + g);
        for (int q = 0; q < 6 && gl < cap; q++)
            if (comps[g] & (1 << q))
                gl += (size_t)snprintf(buf + gl, cap - gl, "%d", q + 1);
    }
}

void gm_mp_fixture_free(gm_mp_fixture *fx)
{
    if (!fx)
        return;
    free(fx->lam_c);
    free(fx->phi_c);
    free(fx->omega_c);
    free(fx->phi_ic);
    free(fx->F_c);
    cantilever_free(&fx->cd);
    cantilever_free(&fx->cs);
    gm_mp_frame_free(&fx->lv);
    gm_mp_frame_free(&fx->dum);
    gm_mp_frame_free(&fx->sc);
    memset(fx, 0, sizeof *fx);
}

/* Session 13: the new spacecraft's LTM run for a multi-point interface
 * (doc/recovery.md "LTM_static with several grids"): the spacecraft
 * cantilevered at the set's n_i DOFs, static subcase a + 1 under the
 * inertial loads of interface DOF a accelerating by +1 with the others
 * held, f_o = -(M Phi_b e_a)_o, Phi_b = [I; phi_R] the constraint modes;
 * its displacements at the 9 nodes (the interface DOFs 0).  Solved here
 * by dense LU of K_oo (phi_R = -K_oo^-1 K_oi, u_o = K_oo^-1 f_o): no
 * modes.  Written as MSC HDF5 static results with the geometry. */
static int put_ltm(const char *dir, const char *name, const gm_mp_frame *sc,
                   const gm_mp_iset *is, gm_err *e)
{
    int n = sc->n, ni = is->ni, no = n - ni;
    int *io = malloc(sizeof(int) * (size_t)no);
    double *Koo = malloc(sizeof(double) * (size_t)no * no);
    double *Koo2 = malloc(sizeof(double) * (size_t)no * no);
    double *phR = malloc(sizeof(double) * (size_t)no * ni);
    double *F = malloc(sizeof(double) * (size_t)no * ni);
    gm_lapack_int *piv = malloc(sizeof(gm_lapack_int) * (size_t)no);
    gm_results r;
    memset(&r, 0, sizeof r);
    int rc = 0;
    if (!io || !Koo || !Koo2 || !phR || !F || !piv) {
        rc = gm_err_set(e, GMSS_E_NOMEM, "multi-point sample: %s: no "
                        "memory", name);
        goto out;
    }
    int k = 0;
    for (int j = 0; j < n; j++) {
        int isi = 0;
        for (int a = 0; a < ni; a++)
            isi |= is->sc_dof[a] == j;
        if (!isi)
            io[k++] = j;
    }
    for (int b = 0; b < no; b++)
        for (int a = 0; a < no; a++)
            Koo[a + (size_t)no * b] = sc->K[io[a] + (size_t)n * io[b]];
    memcpy(Koo2, Koo, sizeof(double) * (size_t)no * no);
    for (int a = 0; a < ni; a++)
        for (int o = 0; o < no; o++)
            phR[o + (size_t)no * a] =
                -sc->K[io[o] + (size_t)n * is->sc_dof[a]];
    gm_lapack_int N = no, NR = ni, info = 0;
    dgesv_(&N, &NR, Koo, &N, piv, phR, &N, &info);
    if (info == 0) {
        for (int a = 0; a < ni; a++)
            for (int o = 0; o < no; o++) {
                double v = sc->M[io[o] + (size_t)n * is->sc_dof[a]];
                for (int q = 0; q < no; q++)
                    v += sc->M[io[o] + (size_t)n * io[q]] *
                         phR[q + (size_t)no * a];
                F[o + (size_t)no * a] = -v;
            }
        dgesv_(&N, &NR, Koo2, &N, piv, F, &N, &info);
    }
    if (info != 0) {
        rc = gm_err_set(e, GMSS_E_NUMERIC, "multi-point sample: %s: K_oo "
                        "LU failed (info %d)", name, (int)info);
        goto out;
    }
    r.grid = calloc(9, sizeof *r.grid);
    if (!r.grid) {
        rc = gm_err_set(e, GMSS_E_NOMEM, "multi-point sample: no memory");
        goto out;
    }
    r.ngrid = 9;
    for (int p = 0; p < 9; p++) {
        r.grid[p] = (gm_grid){sc_node_id(p), 0, 0, 0, {0, 0, 0}};
        memcpy(r.grid[p].x, sc->xyz[p], sizeof r.grid[p].x);
    }
    for (int a = 0; a < ni && !rc; a++) {
        gm_resultset *rs = gm_results_add_set(&r, e);
        gm_gridres *g = rs ? gm_resultset_add_gridres(rs, e) : NULL;
        if (!g) {
            rc = e->status ? e->status : GMSS_E_NOMEM;
            break;
        }
        char dn[32];
        dof_name(is, a, dn, sizeof dn);
        rs->subcase = a + 1;
        snprintf(rs->title, sizeof rs->title, "GMSS MULTI-POINT LTM RUN");
        snprintf(rs->subtitle, sizeof rs->subtitle, "INERTIAL LOADS OF "
                 "INTERFACE DOF %s ACCELERATING BY +1", dn);
        g->quantity = GM_QTY_DISPLACEMENT;
        g->npoint = 9;
        g->point = calloc(9, sizeof *g->point);
        g->value = calloc(54, sizeof *g->value);
        if (!g->point || !g->value) {
            rc = gm_err_set(e, GMSS_E_NOMEM, "multi-point sample: no memory");
            break;
        }
        for (int p = 0; p < 9; p++)
            g->point[p] = (gm_point){sc_node_id(p), GM_POINT_GRID, 0};
        for (int o = 0; o < no; o++)
            g->value[io[o]] = F[o + (size_t)no * a];
        /* the beams' forces of the static solution (the same CROD
           output as the modes file's) */
        if (sc->nel > 0 && !put_rods(gm_resultset_add_elemres(rs, e), sc, 1,
                                     g->value, e)) {
            rc = e->status ? e->status : GMSS_E_NOMEM;
            break;
        }
    }
    char path[4096];
    if (!rc)
        rc = path_of(path, sizeof path, dir, name, e);
    if (!rc) {
        gm_h5_write_opts o;
        h5msc_write_opts_default(&o);
        o.force = 1;
        rc = h5msc_write_results(path, &r, &o, e);
    }
out:
    gm_results_free(&r);
    free(io);
    free(Koo);
    free(Koo2);
    free(phR);
    free(F);
    free(piv);
    return rc;
}

int gm_mp_fixture_write(const char *dir, const int comps[GM_MP_NGRID],
                        gm_mp_fixture *fx, gm_err *e)
{
    memset(fx, 0, sizeof *fx);
    gm_mp_iset *is = &fx->is;
    is->name = "sample";
    for (int g = 0; g < GM_MP_NGRID; g++)
        is->comps[g] = comps[g];
    gm_mp_iset_fill(is);
    int ni = is->ni, nt = GM_MP_JOB_NT;
    double dt = GM_MP_JOB_DT;
    fx->nt = nt;
    fx->dt = dt;
    int rc = gm_mp_build_lv(&fx->lv, e);
    if (!rc)
        rc = gm_mp_build_sc(&fx->dum, GM_MP_DUMMY_KS, GM_MP_DUMMY_MS,
                            GM_MP_DUMMY_MT, e);
    if (!rc)
        rc = gm_mp_build_sc(&fx->sc, GM_MP_SC_KS, GM_MP_SC_MS, GM_MP_SC_MT, e);
    if (!rc)
        rc = gm_mp_cantilever(&fx->dum, is, &fx->cd, e);
    if (!rc)
        rc = gm_mp_cantilever(&fx->sc, is, &fx->cs, e);
    if (rc)
        return rc;
    gm_mp_boundary_stiffness(&fx->dum, is, &fx->cd, fx->Kbbd);
    gm_mp_boundary_stiffness(&fx->sc, is, &fx->cs, fx->Kbbs);
    double *Kc = NULL, *Mc = NULL;
    int mapd[6 * GM_MP_MAXN];
    int C = gm_mp_couple(&fx->lv, &fx->dum, is, &Kc, &Mc, mapd);
    if (C < 0)
        return gm_err_set(e, GMSS_E_NOMEM, "multi-point sample: coupling: "
                          "no memory");
    const gm_cantilever *cd = &fx->cd, *cs = &fx->cs;
    int S = cs->nmode, Sd = cd->nmode, n = fx->lv.n, CS = C > S ? C : S;
    fx->C = C;
    fx->lam_c = malloc(sizeof(double) * C);
    fx->phi_c = malloc(sizeof(double) * (size_t)C * C);
    fx->omega_c = malloc(sizeof(double) * C);
    fx->phi_ic = malloc(sizeof(double) * (size_t)ni * C);
    fx->F_c = malloc(sizeof(double) * (size_t)C * nt);
    double *sh = calloc((size_t)CS * 9 * 6, sizeof *sh);
    double *q = malloc(sizeof(double) * (size_t)C * nt);
    double *qd = malloc(sizeof(double) * (size_t)C * nt);
    double *qdd = malloc(sizeof(double) * (size_t)C * nt);
    double *f = malloc(sizeof(double) * C);
    double *x = malloc(sizeof(double) * nt), *v = malloc(sizeof(double) * nt),
           *acc = malloc(sizeof(double) * nt), *fm = malloc(sizeof(double) * nt);
    char (*nm)[GM_NAME_MAX] = calloc((size_t)ni + 5, sizeof *nm);
    double *row = calloc((size_t)(ni + 5) * CS + 1, sizeof *row);
    if (!fx->lam_c || !fx->phi_c || !fx->omega_c || !fx->phi_ic ||
        !fx->F_c || !sh || !q || !qd || !qdd || !f || !x || !v || !acc ||
        !fm || !nm || !row) {
        rc = gm_err_set(e, GMSS_E_NOMEM, "multi-point sample: no memory");
        goto out;
    }
    double *lam_c = fx->lam_c, *phi_c = fx->phi_c, *omega_c = fx->omega_c,
           *phi_ic = fx->phi_ic, *F_c = fx->F_c;
    rc = stick_eigen(C, Kc, Mc, lam_c, phi_c, e);
    /* composite modes at the 4 grids, all 6 components */
    static const int gid[4] = {101, 102, 103, 104};
    for (int k = 0; !rc && k < C; k++) {
        double w = sqrt(fmax(lam_c[k], 0));
        omega_c[k] = w < GM_RECOVER_RIGID_OMEGA ? 0 : w;
        for (int g = 0; g < 4; g++)
            for (int c = 0; c < 6; c++)
                sh[((size_t)k * 4 + g) * 6 + c] =
                    phi_c[6 * GM_MP_LV_TOP(g) + c + (size_t)C * k];
        for (int a = 0; a < ni; a++)
            phi_ic[a + (size_t)ni * k] = phi_c[is->lv_dof[a] + (size_t)C * k];
    }
    if (!rc)
        rc = gm_mp_write_modes(dir, "composite.h5", C, lam_c, 4, gid, sh,
                               NULL, e);
    if (!rc) { /* composite table */
        snprintf(nm[0], sizeof nm[0], "mode");
        snprintf(nm[1], sizeof nm[1], "genmass");
        snprintf(nm[2], sizeof nm[2], "eigenvalue");
        snprintf(nm[3], sizeof nm[3], "zeta");
        for (int k = 0; k < C; k++) {
            double *r = row + (size_t)4 * k;
            r[0] = k + 1, r[1] = 1, r[2] = lam_c[k], r[3] = 0;
        }
        rc = gm_mp_write_table(dir, "composite.csv", 4, C, nm, row, e);
    }
    /* modal tables: mode, freq_hz, zeta, genmass, m_GRID_COMP */
    for (int pass = 0; !rc && pass < 3; pass++) {
        int N = pass == 0 ? Sd : S;
        const double *lam = pass == 0 ? cd->lambda : cs->lambda;
        const double *m = pass == 0 ? cd->m_di : cs->m_di;
        double z = pass == 2 ? GM_MP_JOB_ZETA : 0;
        snprintf(nm[0], sizeof nm[0], "mode");
        snprintf(nm[1], sizeof nm[1], "freq_hz");
        snprintf(nm[2], sizeof nm[2], "zeta");
        snprintf(nm[3], sizeof nm[3], "genmass");
        for (int a = 0; a < ni; a++) {
            char dn[32];
            dof_name(is, a, dn, sizeof dn);
            snprintf(nm[4 + a], sizeof nm[4 + a], "m_%s", dn);
        }
        for (int k = 0; k < N; k++) {
            double *r = row + (size_t)(4 + ni) * k;
            r[0] = k + 1, r[1] = sqrt(lam[k]) / (2 * PI), r[2] = z, r[3] = 1;
            for (int a = 0; a < ni; a++)
                r[4 + a] = m[k + (size_t)N * a];
        }
        static const char *const tn[3] = {"dummy_modes.csv", "sc_a.csv",
                                          "sc_b.csv"};
        rc = gm_mp_write_table(dir, tn[pass], 4 + ni, N, nm, row, e);
    }
    if (!rc)
        rc = put_iface(dir, "dummy_mass.csv", is, cd->M_ii, e) ||
             put_iface(dir, "dummy_kbb.csv", is, fx->Kbbd, e) ||
             put_iface(dir, "sc_mass.csv", is, cs->M_ii, e) ||
             put_iface(dir, "sc_kbb.csv", is, fx->Kbbs, e);
    if (!rc) { /* the spacecraft's cantilevered modes at its 9 nodes */
        int ids[9];
        for (int p = 0; p < 9; p++)
            ids[p] = sc_node_id(p);
        memset(sh, 0, sizeof(double) * (size_t)S * 9 * 6);
        for (int k = 0; k < S; k++)
            for (int o = 0; o < cs->no; o++)
                sh[(size_t)k * 54 + cs->idof_o[o]] =
                    cs->phi[o + (size_t)cs->no * k];
        rc = gm_mp_write_modes(dir, "sc.h5", S, cs->lambda, 9, ids, sh,
                               &fx->sc, e);
    }
    if (!rc) /* session 13: its LTM run (spacecraft_ltm) */
        rc = put_ltm(dir, GM_MP_LTM_FILE, &fx->sc, is, e);
    /* the event: the composite's exact undamped modal response to the
       base force (piecewise linear between samples), q, qd, qdd */
    for (int k = 0; !rc && k < nt; k++) {
        gm_mp_base_force(k * dt, n, f);
        for (int c = 0; c < C; c++) {
            double s = 0;
            for (int j = 0; j < n; j++)
                s += phi_c[j + (size_t)C * c] * f[j];
            F_c[c + (size_t)C * k] = s; /* [C-1] */
        }
    }
    for (int c = 0; !rc && c < C; c++) {
        for (int k = 0; k < nt; k++)
            fm[k] = F_c[c + (size_t)C * k];
        rc = recover_sdof_ramp(omega_c[c], 0, dt, nt, fm, 0, 0, x, v, acc, e);
        for (int k = 0; !rc && k < nt; k++) {
            q[c + (size_t)C * k] = x[k];
            qd[c + (size_t)C * k] = v[k];
            qdd[c + (size_t)C * k] = acc[k];
        }
    }
    if (!rc)
        rc = put_hist(dir, "ev_qdd.csv", C, nt, dt, qdd, e) ||
             put_hist(dir, "ev_qd.csv", C, nt, dt, qd, e) ||
             put_hist(dir, "ev_q.csv", C, nt, dt, q, e);
    if (rc && e->status) /* put_* || put_* collapses the status to 1 */
        rc = e->status;
out:
    free(Kc);
    free(Mc);
    free(sh);
    free(q);
    free(qd);
    free(qdd);
    free(f);
    free(x);
    free(v);
    free(acc);
    free(fm);
    free(nm);
    free(row);
    return rc;
}

int gm_mp_job_write(const char *dir, const char *name, const char *grids,
                    double zeta_lv, const char *sc_table, const char *bounds,
                    gm_err *e)
{
    char path[4096];
    int rc = path_of(path, sizeof path, dir, name, e);
    if (rc)
        return rc;
    gm_textout w; /* atomic: <name>.part renamed when complete */
    if ((rc = gm_textout_open(&w, path, e)))
        return rc;
    fprintf(w.fp,
            "[job]\ntitle = gmss multi-point sample (4 grids)\n"
            "[inputs]\n"
            "composite_modes = composite.h5\n"
            "composite_table = composite.csv\n"
            "interface_grids = %s\n"
            "dummy_modes = dummy_modes.csv\n"
            "dummy_rigid_mass = dummy_mass.csv\n"
            "dummy_boundary_stiffness = dummy_kbb.csv\n"
            "spacecraft_modes = sc.h5\n"
            "spacecraft_table = %s\n"
            "spacecraft_rigid_mass = sc_mass.csv\n"
            "spacecraft_boundary_stiffness = sc_kbb.csv\n"
            "[event base]\n"
            "qddot = ev_qdd.csv\nqdot = ev_qd.csv\nq = ev_q.csv\n"
            "[recovery]\nlv_damping = %.17g\n"
            "[bounds]\n%s"
            "[outputs]\nbasename = %.*s\nop2 = no\nhdf5 = yes\nhtml = yes\n"
            "force = yes\n",
            grids, sc_table, zeta_lv, bounds, (int)(strlen(name) - 4), name);
    return gm_textout_commit(&w, e);
}

/* The demo's rules: ABS over LV and over spacecraft modes, the rules under
 * which the resultant bounds of this model hold (tests/test_multipoint.c
 * job B: min bound / exact 1.118 and 1.085; RSS over spacecraft modes is no
 * bound here, doc/sample.md); the floors as the job defaults. */
static const char mp_demo_bounds[] = "combine_lv = abs\ncombine_sc = abs\n";

int gm_mp_demo_write(const char *dir, gm_err *e)
{
    static const int full[GM_MP_NGRID] = {63, 63, 63, 63};
    gm_mp_fixture fx;
    int rc = gm_mp_fixture_write(dir, full, &fx, e);
    char grids[128];
    gm_mp_grids_string(full, grids, sizeof grids);
    if (!rc)
        rc = gm_mp_job_write(dir, "sample.ini", grids, GM_MP_JOB_ZETA,
                             "sc_b.csv", mp_demo_bounds, e);
    double pr[6];
    if (!rc)
        rc = gm_mp_physical_resultant(&fx.lv, &fx.sc, &fx.is, fx.nt, fx.dt,
                                      0, pr, e);
    if (!rc) {
        char nm[3][GM_NAME_MAX] = {"about_grid", "component", "peak"};
        double d[18];
        for (int j = 0; j < 6; j++)
            d[3 * j] = 101, d[3 * j + 1] = j + 1, d[3 * j + 2] = pr[j];
        rc = gm_mp_write_table(dir, GM_MP_DEMO_REF, 3, 6, nm, d, e);
    }
    gm_mp_fixture_free(&fx);
    return rc;
}
