/* test_meff.c — the spacecraft's tables from NASTRAN output (issue 17 item
 * 3, io/meff.c, plugin/run_spacecraft.c): MEFFMASS matrices written and
 * read back, the participation factors and rigid mass moved to the
 * interface, and the same problem through the CSV route and through an
 * OP2 with LAMA + MEFFMASS + OGPWG and no CSV giving the same bounds.
 *
 * Independent references: the participation factors about the basic
 * origin are summed here over the sample frame's node masses,
 * Gamma_s = sum_n D_n^T M_n phi_s,n (D_n the rigid motion of node n for a
 * unit motion of the origin), not computed by the code under test; moved
 * to the interface they must equal the sample generator's m_si (from its
 * cantilever eigen-solution, newsc_modes.csv).  The rigid mass is the
 * generator's own OGPWG sum (sample_gpwg), moved to the interface against
 * the cantilever's M_ii (newsc_rigid_mass.csv).  The real NX file
 * femap_exhaust/modal_example.op2 (../shared, skipped when absent): its
 * MEFF table against the values pyNastran reads (peer-data facts,
 * tests/peer_check_meff.py prints them).
 */
#define _DEFAULT_SOURCE 1

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/wait.h>
#include <unistd.h>

#include "check.h"
#include "detect.h"
#include "meff.h"
#include "op2.h"
#include "op2_write.h"
#include "sample.h"
#include "sample_write.h"
#include "scmodal.h"

static const char *exe;
static char out_[1 << 21], err_[1 << 16];

static int run(const char *args)
{
    return check_run_cmd(exe, args, "meff", out_, sizeof out_, err_,
                         sizeof err_);
}

/* Q_s of case k (0-based) of a summary, n values at most */
static int case_qs(const char *json, int k, double *q, int nmax)
{
    const char *p = strstr(json, "\"cases\":[");
    for (int j = 0; p && j <= k; j++)
        p = strstr(p + 1, "{\"form\":");
    p = p ? strstr(p, "\"Q_s\":[") : NULL;
    if (!p)
        return -1;
    p += 7;
    int n = 0;
    while (n < nmax && *p && *p != ']') {
        char *end;
        q[n++] = strtod(p, &end);
        p = *end == ',' ? end + 1 : end;
    }
    return n;
}

static int col(const gm_table *t, const char *name)
{
    for (int j = 0; j < t->ncol; j++)
        if (strcmp(t->colname[j], name) == 0)
            return j;
    return -1;
}

/* dense 6 x n column-major into a CSC gm_matrix named name */
static void mk_matrix(gm_matrix *a, const char *name, int nrow, int ncol,
                      const double *d)
{
    memset(a, 0, sizeof *a);
    snprintf(a->name, sizeof a->name, "%s", name);
    a->nrow = nrow;
    a->ncol = ncol;
    a->form = 2;
    a->precision = 8;
    a->colptr = calloc((size_t)ncol + 1, sizeof *a->colptr);
    a->rowind = calloc((size_t)nrow * ncol, sizeof *a->rowind);
    a->val = calloc((size_t)nrow * ncol, sizeof *a->val);
    int64_t p = 0;
    for (int j = 0; j < ncol; j++) {
        for (int i = 0; i < nrow; i++)
            if (d[i + (size_t)nrow * j] != 0) {
                a->rowind[p] = i;
                a->val[p++] = d[i + (size_t)nrow * j];
            }
        a->colptr[j + 1] = p;
    }
    a->nnz = p;
}

static void free_matrix(gm_matrix *a)
{
    free(a->colptr);
    free(a->rowind);
    free(a->val);
}

static int write_text(const char *path, const char *text)
{
    FILE *f = fopen(path, "w");
    if (!f)
        return -1;
    fputs(text, f);
    return fclose(f);
}

/* The sample's new spacecraft as OP2 with the MEFFMASS matrices given,
 * a PVT0 table when pv (non-NULL), GEOM1 unless no_geom */
static int write_meff_op2x(const gm_sample *sm, const char *path,
                           const gm_matrix *mats, int nmat,
                           const gm_gpwg *gpwg, const gm_pvt0 *pv,
                           int no_geom)
{
    gm_grid g[GM_SAMPLE_SC_NODES];
    memset(g, 0, sizeof g);
    for (int k = 0; k < GM_SAMPLE_SC_NODES; k++) {
        g[k].id = sm->sc_modes.point[k].id;
        memcpy(g[k].x, sm->sc_xyz[k], sizeof g[k].x);
    }
    gm_op2_write_opts o;
    op2_write_opts_default(&o);
    o.force = 1;
    o.gpwg = gpwg;
    o.matrix = mats;
    o.nmatrix = nmat;
    o.pvt0 = pv;
    o.geometry = !no_geom;
    gm_err e;
    gm_err_clear(&e);
    int rc = op2_write_modesets(path, &sm->sc_modes, 1, g, GM_SAMPLE_SC_NODES,
                                &o, &e);
    if (rc)
        printf("# write %s: %s\n", path, e.msg);
    return rc;
}

/* The sample's new spacecraft as OP2 with the MEFFMASS matrices given */
static int write_meff_op2(const gm_sample *sm, const char *path,
                          const gm_matrix *mats, int nmat, int gpwg)
{
    gm_grid g[GM_SAMPLE_SC_NODES];
    memset(g, 0, sizeof g);
    for (int k = 0; k < GM_SAMPLE_SC_NODES; k++) {
        g[k].id = sm->sc_modes.point[k].id;
        memcpy(g[k].x, sm->sc_xyz[k], sizeof g[k].x);
    }
    gm_op2_write_opts o;
    op2_write_opts_default(&o);
    o.force = 1;
    o.gpwg = gpwg ? &sm->sc_gpwg : NULL;
    o.matrix = mats;
    o.nmatrix = nmat;
    gm_err e;
    gm_err_clear(&e);
    int rc = op2_write_modesets(path, &sm->sc_modes, 1, g, GM_SAMPLE_SC_NODES,
                                &o, &e);
    if (rc)
        printf("# write %s: %s\n", path, e.msg);
    return rc;
}

static const char *job_common =
    "[job]\ntitle = meff\n"
    "[inputs]\ncomposite_modes = composite_modes.pch\n"
    "composite_table = composite_modes.csv\ninterface_grid = 116\n"
    "dummy_modes = dummy_modes.csv\ndummy_rigid_mass = dummy_rigid_mass.csv\n"
    "%s"
    "[event thrust]\nqddot = event_qddot.csv\nq = event_q.csv\n"
    "qdot = event_qdot.csv\n"
    "[recovery]\nlv_damping = 0.01\n"
    "[bounds]\nform = paper,srs-coupled\ncombine_lv = rss,qs+rss\n"
    "combine_sc = rss\n"
    "[outputs]\nbasename = %s\nop2 = no\nhdf5 = no\nhtml = no\npunch = yes\n"
    "force = yes\n";

static int write_job(const char *dir, const char *name, const char *inputs)
{
    char path[1024], text[4096];
    snprintf(path, sizeof path, "%s/%s.ini", dir, name);
    snprintf(text, sizeof text, job_common, inputs, name);
    return write_text(path, text);
}

/* gmss bound DIR/NAME.ini --json; Q_s of every case into q[case][s] */
#define NCASE_MAX 8
static int run_job(const char *dir, const char *name, double q[][128],
                   int *ncase, int *S)
{
    char args[2048];
    snprintf(args, sizeof args, "bound '%s/%s.ini' --json", dir, name);
    int rc = run(args);
    *ncase = 0;
    *S = 0;
    for (int k = 0; rc == 0 && k < NCASE_MAX; k++) {
        int n = case_qs(out_, k, q[k], 128);
        if (n <= 0)
            break;
        *S = n;
        (*ncase)++;
    }
    return rc;
}

static double qs_diff(double a[][128], double b[][128], int ncase, int S)
{
    double d = 0;
    for (int k = 0; k < ncase; k++) {
        double big = 0;
        for (int s = 0; s < S; s++)
            big = fmax(big, fabs(a[k][s]));
        for (int s = 0; s < S; s++)
            d = fmax(d, fabs(a[k][s] - b[k][s]) / big);
    }
    return d;
}

static void peer_meff(void)
{
    const char *shared = getenv("GMSS_SHARED");
    char path[4096];
    snprintf(path, sizeof path, "%s/peer-data/femap_exhaust/modal_example.op2",
             shared ? shared : "../shared");
    if (access(path, R_OK) != 0) {
        printf("# skip: %s absent (peer data)\n", path);
        return;
    }
    gm_read_opts o;
    gm_read_opts_default(&o);
    o.want_matrices = 1;
    o.want_shapes = 0;
    gm_file f;
    gm_err e;
    gm_err_clear(&e);
    int rc = gm_op2_read(path, &o, &f, &e);
    const gm_matrix *a = NULL;
    for (int32_t k = 0; rc == 0 && k < f.nmatrix; k++)
        if (strcmp(f.matrix[k].name, "MEFF") == 0)
            a = &f.matrix[k];
    CHECK(rc == 0 && a && a->nrow == 10 && a->ncol == 6,
          "peer NX modal_example.op2: table MEFF read as a 10 x 6 matrix "
          "(rc %d %s; %d x %d)", rc, e.msg, a ? a->nrow : -1,
          a ? a->ncol : -1);
    if (a) {
        double d[60] = {0};
        for (int j = 0; j < a->ncol; j++)
            for (int64_t p = a->colptr[j]; p < a->colptr[j + 1]; p++)
                d[a->rowind[p] + 10 * j] = a->val[p];
        /* pyNastran 1.4 (tests/peer_check_meff.py): row 1 and the column
           sums, float32 */
        static const double row1[6] = {9.169619e-02, 1.773481e+00,
                                       4.447159e-03, 1.941663e+03,
                                       6.073748e+01, 1.090467e+03};
        static const double sums[6] = {22.283947, 25.303741, 23.96801,
                                       3870.2373, 16147.454, 11815.976};
        double dr = 0, ds = 0;
        for (int j = 0; j < 6; j++) {
            double s = 0;
            for (int i = 0; i < 10; i++)
                s += d[i + 10 * j];
            dr = fmax(dr, fabs(d[10 * j] - row1[j]) / row1[j]);
            ds = fmax(ds, fabs(s - sums[j]) / sums[j]);
        }
        CHECK(dr < 1e-6 && ds < 1e-6, "peer MEFF: row 1 and the column sums "
              "equal pyNastran's to %.2g / %.2g (float32: 1e-6)", dr, ds);
        gm_meff mf;
        rc = gm_meff_get(&f, path, 10, &mf, &e);
        CHECK(rc == 0 && !mf.mpf && !mf.eff && !mf.have_rbmass,
              "peer: no MPFACS / MEFMASS / RBMASSS there, MEFF not taken "
              "for participation factors (rc %d)", rc);
        gm_meff_free(&mf);
    }
    gm_file_free(&f);
}

/* Participation factors about the point ref (basic) by node sums over the
 * sample spacecraft's node masses: Gamma_s = sum_n D_n^T M_n phi_s,n, D_n
 * the rigid motion of node n for a unit motion of ref (G [6 * S]). */
static void node_gamma(const gm_sample *sm, const double ref[3], double *G)
{
    const gm_modeset *m = &sm->sc_modes;
    const gm_stick *st = &sm->newsc;
    int S = m->nmode;
    memset(G, 0, (size_t)6 * S * sizeof *G);
    for (int s = 0; s < S; s++)
        for (int n = 0; n < GM_SAMPLE_SC_NODES; n++) {
            int pi = gm_modeset_point_index(m, m->point[n].id);
            double x[3];
            for (int c = 0; c < 3; c++)
                x[c] = sm->sc_xyz[n][c] - ref[c];
            /* D_n: unit motion of ref -> node n: u = t + th x d */
            double D[36] = {0};
            for (int k = 0; k < 6; k++)
                D[k + 6 * k] = 1;
            D[0 + 6 * 4] = x[2];
            D[0 + 6 * 5] = -x[1];
            D[1 + 6 * 3] = -x[2];
            D[1 + 6 * 5] = x[0];
            D[2 + 6 * 3] = x[1];
            D[2 + 6 * 4] = -x[0];
            double phi[6], Mp[6];
            for (int c = 0; c < 6; c++)
                phi[c] = gm_shape_at(m, ((size_t)s * m->npoint + pi) * 6 + c);
            if (n == 0)
                continue; /* the interface node is massless and fixed */
            int nd = n;   /* newsc node n = sc_xyz[n] = point n */
            for (int a = 0; a < 6; a++) {
                Mp[a] = 0;
                for (int b = 0; b < 6; b++)
                    Mp[a] += st->M[stick_dof(st, nd, a) +
                                   (size_t)st->ndof * stick_dof(st, nd, b)] *
                             phi[b];
            }
            for (int j = 0; j < 6; j++)
                for (int a = 0; a < 6; a++)
                    G[j + 6 * s] += D[a + 6 * j] * Mp[a];
        }
}

static const gm_param *find_param(const gm_pvt0 *pv, const char *name)
{
    for (int32_t k = 0; k < pv->nparam; k++)
        if (strcmp(pv->param[k].name, name) == 0)
            return &pv->param[k];
    return NULL;
}

/* PVT0 of the real files against pyNastran 1.4's reading
 * (op2.params, tests/peer_check_meff.py --params prints them): the PARAM
 * entries, in file order, and the MEFFMASS reference point they give. */
static void peer_pvt0(void)
{
    const char *shared = getenv("GMSS_SHARED");
    static const struct {
        const char *file;
        int nparam;
        const char *text; /* NAME=value ..., pyNastran's values */
        int has_grdpnt, grdpnt;
    } F[] = {
        {"femap_exhaust/modal_example.op2", 7,
         "AUTOSPC=YES GRDPNT=100000 K6ROT=10 OGEOM=NO POST=-1 RESCOMP=0 "
         "WTMASS=0.00259", 1, 100000},
        {"beam_modes/beam_modes_m1.op2", 6,
         "AUTOSPC=YES GRDPNT=0 K6ROT=100 OUGCORD=GLOBAL POST=-1 POSTEXT=YES",
         1, 0},
        {"beam_modes/beam_modes_m2.op2", 6,
         "AUTOSPC=YES GRDPNT=0 K6ROT=100 OUGCORD=GLOBAL POST=-2 POSTEXT=YES",
         1, 0},
        {"elements/modes_elements.op2", 3, "AUTOSPC=NO POST=-1 PRTMAXIM=YES",
         0, -1},
        {"sol_101_elements/mode_solid_shell_bar.op2", -1, "", 0, -1},
    };
    for (size_t i = 0; i < sizeof F / sizeof F[0]; i++) {
        char path[4096];
        snprintf(path, sizeof path, "%s/peer-data/%s",
                 shared ? shared : "../shared", F[i].file);
        if (access(path, R_OK) != 0) {
            printf("ok %d - PVT0 of %s # SKIP absent (peer data)\n",
                   ++check_n_, F[i].file);
            continue;
        }
        gm_read_opts o;
        gm_read_opts_default(&o);
        o.want_shapes = 0;
        o.want_elements = 0;
        gm_file f;
        gm_err e;
        gm_err_clear(&e);
        int rc = gm_op2_read(path, &o, &f, &e);
        const gm_pvt0 *pv = &f.pvt0;
        char got[512] = "";
        size_t n = 0;
        for (int32_t k = 0; rc == 0 && k < pv->nparam; k++) {
            const gm_param *p = &pv->param[k];
            n += (size_t)snprintf(got + n, sizeof got - n, "%s%s=", k ? " " : "",
                                  p->name);
            if (p->type == GM_PARAM_CHAR)
                n += (size_t)snprintf(got + n, sizeof got - n, "%s", p->s);
            else if (p->type == GM_PARAM_REAL)
                n += (size_t)snprintf(got + n, sizeof got - n, "%.6g",
                                      p->r[0]);
            else
                n += (size_t)snprintf(got + n, sizeof got - n, "%lld",
                                      (long long)p->i);
        }
        if (F[i].nparam < 0) {
            CHECK(rc == 0 && !pv->present, "%s: no PVT0 table, none read "
                  "(rc %d %s)", F[i].file, rc, e.msg);
        } else {
            CHECK(rc == 0 && pv->present && pv->complete &&
                      pv->nparam == F[i].nparam && pv->nall == F[i].nparam &&
                      strcmp(got, F[i].text) == 0 &&
                      pv->has_grdpnt == F[i].has_grdpnt &&
                      pv->grdpnt == F[i].grdpnt,
                  "%s: PVT0 = pyNastran's: %s (got %s; GRDPNT %d %d; rc %d "
                  "%s)", F[i].file, F[i].text, got, pv->has_grdpnt,
                  pv->grdpnt, rc, e.msg);
        }
        if (rc == 0 && i == 0) {
            /* NX WTMASS is a float32: 0.00259 to 7 digits; the OGPWG of
               this file is about the same point */
            const gm_param *w = find_param(pv, "WTMASS");
            CHECK(w && pv->has_wtmass &&
                      fabs(pv->wtmass - 0.002589999930933118) < 1e-15 &&
                      f.gpwg.present && f.gpwg.ref_point == 100000,
                  "modal_example: WTMASS %.17g (pyNastran "
                  "0.002589999930933118), OGPWG about %d", pv->wtmass,
                  f.gpwg.ref_point);
            int32_t ref = -5;
            int known = 0;
            rc = gm_meff_ref_point(&f, path, &ref, &known, &e);
            CHECK(rc == 0 && ref == 100000 && known,
                  "modal_example: MEFFMASS reference point = GRDPNT 100000 "
                  "(rc %d, %d, known %d)", rc, ref, known);
            /* the interface at the reference point: T = I */
            double T[36];
            rc = gm_meff_to_grid(&f, NULL, path, 100000, T, NULL, &e);
            int ident = rc == 0;
            for (int k = 0; ident && k < 36; k++)
                ident = T[k] == (k % 7 == 0 ? 1.0 : 0.0);
            CHECK(ident, "modal_example: interface grid 100000 = GRDPNT: "
                  "T = I (rc %d %s)", rc, e.msg);
            /* grid 17366: T = [I -[d]x; 0 I], d = x(100000) - x(17366)
               from pyNastran's GEOM1 (read_op2_geom, float32) */
            static const double x0[3] = {-92.67849731445312,
                                         15.496600151062012,
                                         -34.905399322509766};
            static const double x1[3] = {-71.08219909667969,
                                         19.01919937133789,
                                         -24.16360092163086};
            double d[3] = {x0[0] - x1[0], x0[1] - x1[1], x0[2] - x1[2]};
            rc = gm_meff_to_grid(&f, NULL, path, 17366, T, NULL, &e);
            double dT = fabs(T[0 + 6 * 4] - d[2]) + fabs(T[0 + 6 * 5] + d[1])
                        + fabs(T[1 + 6 * 3] + d[2]) + fabs(T[1 + 6 * 5] - d[0])
                        + fabs(T[2 + 6 * 3] - d[1]) + fabs(T[2 + 6 * 4] + d[0]);
            CHECK(rc == 0 && dT < 1e-12, "modal_example: MEFFMASS moved from "
                  "GRDPNT 100000 to grid 17366 with pyNastran's coordinates "
                  "(|dT| %.2g; rc %d %s)", dT, rc, e.msg);
            /* a grid the file does not have: refused, both ids named */
            rc = gm_meff_to_grid(&f, NULL, path, 99999999, T, NULL, &e);
            CHECK(rc == GMSS_E_FORMAT &&
                      strstr(e.msg, "about reference point 100000 "
                                    "(PARAM,GRDPNT) and cannot be moved to "
                                    "the interface grid 99999999: the "
                                    "interface grid is not in its geometry"),
                  "modal_example: interface grid 99999999 refused: %s", e.msg);
        }
        if (rc == 0 && i == 3) {
            int32_t ref = -5;
            int known = 0;
            rc = gm_meff_ref_point(&f, path, &ref, &known, &e);
            CHECK(rc == 0 && ref == 0 && known && !f.gpwg.present,
                  "modes_elements: PVT0 without GRDPNT: MEFFMASS about the "
                  "basic origin, stated (rc %d, %d, %d)", rc, ref, known);
        }
        gm_file_free(&f);
    }
}

int main(void)
{
    exe = getenv("GMSS_EXE");
    peer_meff();
    peer_pvt0();
    if (!exe)
        check_skip_all("GMSS_EXE not set (run through meson test)");
    char dir[] = "/tmp/gmss_meff_XXXXXX";
    CHECK(mkdtemp(dir) != NULL, "scratch dir");
    gm_sample sm;
    gm_err e;
    gm_err_clear(&e);
    int rc = sample_build(NULL, &sm, &e);
    CHECK(rc == 0, "sample built (%s)", e.msg);
    if (rc)
        return check_done();
    rc = sample_write(&sm, dir, &e);
    CHECK(rc == 0, "sample written (%s)", e.msg);

    /* 1. participation factors about the basic origin, by node sums */
    const gm_modeset *m = &sm.sc_modes;
    const gm_table *tab = &sm.sc_modes_tab;
    int S = m->nmode;
    double *G = calloc((size_t)6 * S, sizeof *G);
    double *E = calloc((size_t)6 * S, sizeof *E);
    const double origin[3] = {0, 0, 0};
    node_gamma(&sm, origin, G);
    for (int k = 0; k < 6 * S; k++)
        E[k] = G[k] * G[k];
    /* moved to grid 116 by the code, against the generator's m_si */
    double T[36], d = 0, big = 0;
    gm_meff_transform(origin, sm.sc_xyz[0], T);
    int jm = col(tab, "m_T1");
    for (int s = 0; s < S && jm >= 0; s++) {
        double b[6];
        gm_meff_move_mpf(T, G + 6 * s, b);
        for (int i = 0; i < 6; i++) {
            double want = tab->data[(size_t)s * tab->ncol + jm + i];
            d = fmax(d, fabs(b[i] - want));
            big = fmax(big, fabs(want));
        }
    }
    CHECK(jm >= 0 && d <= 1e-9 * big,
          "MPFACS about the origin (node sums) moved to grid 116 = the "
          "generator's m_si (cantilever eigen-solution) to %.3g of the "
          "largest %.6g", d / big, big);
    /* the OGPWG (about the origin) moved to 116: the cantilever's M_ii;
       and gm_meff_move_mass agrees with scm_gpwg_move */
    double Mo[36], M1[36], M2[36];
    for (int k = 0; k < 36; k++)
        Mo[k] = sm.sc_gpwg.mo[k]; /* symmetric */
    gm_meff_move_mass(T, Mo, M1);
    scm_gpwg_move(sm.sc_gpwg.mo, origin, sm.sc_xyz[0], M2);
    double dm = 0, dM = 0, Mbig = 0;
    for (int k = 0; k < 36; k++) {
        dm = fmax(dm, fabs(M1[k] - M2[k]));
        dM = fmax(dM, fabs(M1[k] - sm.sc_mass.data[k]));
        Mbig = fmax(Mbig, fabs(M2[k]));
    }
    CHECK(dm <= 1e-12 * Mbig && dM <= 1e-9 * Mbig,
          "RBMASSS-style move: T^T MO T = scm_gpwg_move to %.2g, = the "
          "cantilever's M_ii to %.2g (of %.6g)", dm / Mbig, dM / Mbig, Mbig);

    /* 2. the OP2 with MEFFMASS: written, read back exactly (type 2) */
    gm_matrix mats[3];
    mk_matrix(&mats[0], "MPFACS", 6, S, G);
    mk_matrix(&mats[1], "MEFMASS", 6, S, E);
    mk_matrix(&mats[2], "RBMASSS", 6, 6, Mo);
    char p_meff[1024], p_nompf[1024], p_short[1024], p_bad[1024];
    snprintf(p_meff, sizeof p_meff, "%s/newsc_meff.op2", dir);
    snprintf(p_nompf, sizeof p_nompf, "%s/newsc_nompf.op2", dir);
    snprintf(p_short, sizeof p_short, "%s/newsc_short.op2", dir);
    snprintf(p_bad, sizeof p_bad, "%s/newsc_badeff.op2", dir);
    CHECK(write_meff_op2(&sm, p_meff, mats, 3, 1) == 0,
          "newsc_meff.op2 written: LAMA, shapes, OGPWG, MPFACS, MEFMASS, "
          "RBMASSS");
    {
        gm_read_opts o;
        gm_read_opts_default(&o);
        o.want_matrices = 1;
        gm_file f;
        rc = gm_read_any(p_meff, &o, &f, &e);
        gm_meff mf;
        int r2 = rc ? rc : gm_meff_get(&f, p_meff, S, &mf, &e);
        double dd = 0;
        for (int k = 0; !r2 && k < 6 * S; k++)
            dd = fmax(dd, fabs(mf.mpf[k] - G[k]) + fabs(mf.eff[k] - E[k]));
        for (int k = 0; !r2 && k < 36; k++)
            dd = fmax(dd, fabs(mf.rbmass[k] - Mo[k]));
        CHECK(rc == 0 && r2 == 0 && mf.mpf && mf.eff && mf.have_rbmass &&
                  dd == 0,
              "read back: MPFACS 6 x %d, MEFMASS, RBMASSS exact (%g; %s)", S,
              dd, e.msg);
        if (!r2)
            gm_meff_free(&mf);
        /* a 6 x (S-1) MPFACS: the error names the file and the shapes */
        r2 = gm_meff_get(&f, p_meff, S + 1, &mf, &e);
        CHECK(r2 == GMSS_E_FORMAT &&
                  strstr(e.msg, "newsc_meff.op2: matrix MPFACS (MEFFMASS "
                                "participation factors) is 6 x 60; expected "
                                "6 x 61"),
              "MPFACS of another mode count: %s", e.msg);
        gm_file_free(&f);
    }
    /* pyNastran reads the written matrices (optional: GMSS_PYNASTRAN) */
    {
        const char *pn = getenv("GMSS_PYNASTRAN");
        const char *src = getenv("GMSS_SOURCE_ROOT");
        char p_exp[1024];
        snprintf(p_exp, sizeof p_exp, "%s/newsc_meff.expect", dir);
        FILE *f = fopen(p_exp, "w");
        const double *vals[3] = {G, E, Mo};
        int ncols[3] = {S, S, 6};
        for (int k = 0; f && k < 3; k++) {
            fprintf(f, "%s 6 %d", mats[k].name, ncols[k]);
            for (int q = 0; q < 6 * ncols[k]; q++)
                fprintf(f, " %.17g", vals[k][q]);
            fprintf(f, "\n");
        }
        if (f)
            fclose(f);
        if (!pn || !*pn || !src) {
            printf("ok %d - pyNastran reads the MEFFMASS matrices # SKIP "
                   "GMSS_PYNASTRAN not set\n", ++check_n_);
        } else {
            char cmd[4096], line[1024];
            snprintf(cmd, sizeof cmd,
                     "PYTHONPATH='%s' /usr/bin/python3 "
                     "'%s/tests/peer_check_meff.py' '%s' '%s' 2>&1",
                     pn, src, p_meff, p_exp);
            FILE *p = popen(cmd, "r");
            int ok = 0;
            while (p && fgets(line, sizeof line, p)) {
                printf("# %s", line);
                ok = strncmp(line, "PEER OK", 7) == 0;
            }
            int st2 = p ? pclose(p) : -1;
            CHECK(ok && st2 == 0, "pyNastran reads MPFACS, MEFMASS and "
                  "RBMASSS of newsc_meff.op2 as written (1e-12)");
        }
    }
    CHECK(write_meff_op2(&sm, p_nompf, &mats[2], 1, 0) == 0,
          "newsc_nompf.op2 written (RBMASSS only, no OGPWG)");
    gm_matrix shortm;
    mk_matrix(&shortm, "MPFACS", 6, S - 1, G);
    gm_matrix badm[2] = {mats[0], mats[1]};
    double *E2 = malloc((size_t)6 * S * sizeof *E2);
    memcpy(E2, E, (size_t)6 * S * sizeof *E2);
    E2[0 + 6 * 3] *= 1.01; /* mode 4 T1 */
    gm_matrix eff2;
    mk_matrix(&eff2, "MEFMASS", 6, S, E2);
    badm[1] = eff2;
    CHECK(write_meff_op2(&sm, p_short, &shortm, 1, 1) == 0 &&
              write_meff_op2(&sm, p_bad, badm, 2, 1) == 0,
          "the bad variants written");

    /* 3. damping table: the sample's zeta at its frequencies */
    char p_damp[1024], text[1 << 14];
    snprintf(p_damp, sizeof p_damp, "%s/sc_damping.csv", dir);
    int jf = col(tab, "freq_hz"), jz = col(tab, "zeta");
    size_t at = (size_t)snprintf(text, sizeof text, "freq_hz,zeta\n");
    for (int s = 0; s < S && jf >= 0 && jz >= 0; s++)
        at += (size_t)snprintf(text + at, sizeof text - at, "%.12g,%.12g\n",
                               tab->data[(size_t)s * tab->ncol + jf],
                               tab->data[(size_t)s * tab->ncol + jz]);
    CHECK(jf >= 0 && jz >= 0 && write_text(p_damp, text) == 0,
          "spacecraft damping table written (%d rows)", S);

    /* 4. the same problem: CSV route vs OP2 route */
    static double qa[NCASE_MAX][128], qb[NCASE_MAX][128], qc[NCASE_MAX][128];
    int na = 0, nb = 0, nc = 0, Sa = 0, Sb = 0, Sc = 0;
    CHECK(write_job(dir, "csv_route",
                    "spacecraft_modes = newsc_modes.op2\n"
                    "spacecraft_table = newsc_modes.csv\n"
                    "spacecraft_rigid_mass = newsc_rigid_mass.csv\n") == 0 &&
              write_job(dir, "op2_route",
                        "spacecraft_modes = newsc_meff.op2\n"
                        "spacecraft_damping = sc_damping.csv\n") == 0 &&
              write_job(dir, "ogpwg_route",
                        "spacecraft_modes = newsc_modes.op2\n"
                        "spacecraft_table = newsc_modes.csv\n") == 0,
          "jobs written");
    rc = run_job(dir, "csv_route", qa, &na, &Sa);
    CHECK(rc == 0 && na >= 2 && Sa == S, "CSV route: %d cases of %d modes "
          "(rc %d: %.300s)", na, Sa, rc, err_);
    rc = run_job(dir, "op2_route", qb, &nb, &Sb);
    CHECK(rc == 0 && nb == na && Sb == Sa,
          "OP2 route (LAMA + MEFFMASS + OGPWG, no CSV for the spacecraft): "
          "%d cases (rc %d: %.400s)", nb, rc, err_);
    CHECK(strstr(out_, "\"m_si_from\":\"MEFFMASS MPFACS\"") &&
              strstr(out_, "\"M_ii_from\":\"MEFFMASS RBMASSS\"") &&
              strstr(out_, "\"checked\":1"),
          "OP2 route: m_si from MPFACS, M_ii from RBMASSS, compared with "
          "the OGPWG (summary)");
    if (nb == na && Sb == Sa) {
        double dq = qs_diff(qa, qb, na, Sa);
        /* LAMA frequencies are float32 (7 digits), the CSV's 10 */
        CHECK(dq <= 1e-5, "OP2 route Q_s = CSV route Q_s to %.3g of each "
              "case's largest (float32 LAMA: <= 1e-5)", dq);
    }
    rc = run_job(dir, "ogpwg_route", qc, &nc, &Sc);
    CHECK(rc == 0 && nc == na && Sc == Sa &&
              strstr(out_, "\"M_ii_from\":\"OGPWG\""),
          "table route without spacecraft_rigid_mass: M_ii from the OGPWG "
          "(rc %d: %.300s)", rc, err_);
    if (nc == na && Sc == Sa) {
        double dq = qs_diff(qa, qc, na, Sa);
        CHECK(dq <= 1e-6, "OGPWG M_ii route Q_s = CSV route's to %.3g "
              "(float32 OGPWG)", dq);
    }

    /* 4b. the dummy from an OP2 too: LAMA (its 6 modes, no shapes), grid
     * 116, MPFACS and RBMASSS about the basic origin (the CSV's m_di and
     * M_ii,d moved there with the transform checked in 1.), no CSV for the
     * dummy; the spacecraft as in op2_route: the only CSV left are the
     * composite's table and the histories */
    {
        const gm_table *dt = &sm.dummy_modes;
        int Sd = dt->nrow, df = col(dt, "freq_hz"), dm0 = col(dt, "m_T1");
        gm_modeset dset;
        memset(&dset, 0, sizeof dset);
        dset.subcase = 1;
        dset.nmode = Sd;
        dset.mode = calloc((size_t)Sd, sizeof *dset.mode);
        snprintf(dset.title, sizeof dset.title, "DUMMY CANTILEVERED");
        double *Gd = calloc((size_t)6 * Sd, sizeof *Gd);
        double Tb[36], Md[36], Mdo[36];
        gm_meff_transform(sm.iface_xyz, origin, Tb); /* 116 -> origin */
        for (int d = 0; d < Sd && df >= 0 && dm0 >= 0; d++) {
            double f = dt->data[(size_t)d * dt->ncol + df];
            dset.mode[d].id = d + 1;
            dset.mode[d].order = d + 1;
            dset.mode[d].cycles = f;
            dset.mode[d].radians = 2 * M_PI * f;
            dset.mode[d].eigenvalue = pow(2 * M_PI * f, 2);
            dset.mode[d].genmass = 1;
            dset.mode[d].genstiff = dset.mode[d].eigenvalue;
            gm_meff_move_mpf(Tb, dt->data + (size_t)d * dt->ncol + dm0,
                             Gd + 6 * d);
        }
        for (int k = 0; k < 36; k++)
            Md[k] = sm.dummy_mass.data[k];
        gm_meff_move_mass(Tb, Md, Mdo);
        gm_matrix dm[2];
        mk_matrix(&dm[0], "MPFACS", 6, Sd, Gd);
        mk_matrix(&dm[1], "RBMASSS", 6, 6, Mdo);
        gm_grid g1;
        memset(&g1, 0, sizeof g1);
        g1.id = 116;
        memcpy(g1.x, sm.iface_xyz, sizeof g1.x);
        gm_op2_write_opts o;
        op2_write_opts_default(&o);
        o.force = 1;
        o.matrix = dm;
        o.nmatrix = 2;
        char p_dum[1024];
        snprintf(p_dum, sizeof p_dum, "%s/dummy_meff.op2", dir);
        gm_err_clear(&e);
        rc = op2_write_modesets(p_dum, &dset, 1, &g1, 1, &o, &e);
        CHECK(rc == 0, "dummy_meff.op2 written: LAMA of %d modes, grid 116, "
              "MPFACS, RBMASSS (%s)", Sd, e.msg);
        int jz = col(dt, "zeta");
        char in[512];
        snprintf(in, sizeof in,
                 "dummy_modes = dummy_meff.op2\ndummy_damping = %.12g\n",
                 jz >= 0 ? dt->data[jz] : 0.0);
        /* job_common names the CSV dummy: a job of its own */
        char path[1024], jt[4096];
        snprintf(path, sizeof path, "%s/no_csv.ini", dir);
        snprintf(jt, sizeof jt,
                 "[job]\ntitle = meff\n[inputs]\n"
                 "composite_modes = composite_modes.pch\n"
                 "composite_table = composite_modes.csv\n"
                 "interface_grid = 116\n%s"
                 "spacecraft_modes = newsc_meff.op2\n"
                 "spacecraft_damping = sc_damping.csv\n"
                 "[event thrust]\nqddot = event_qddot.csv\nq = event_q.csv\n"
                 "qdot = event_qdot.csv\n[recovery]\nlv_damping = 0.01\n"
                 "[bounds]\nform = paper,srs-coupled\n"
                 "combine_lv = rss,qs+rss\ncombine_sc = rss\n"
                 "[outputs]\nbasename = no_csv\nop2 = no\nhdf5 = no\n"
                 "html = no\npunch = yes\nforce = yes\n", in);
        write_text(path, jt);
        static double qd[NCASE_MAX][128];
        int nd = 0, Sdd = 0;
        rc = run_job(dir, "no_csv", qd, &nd, &Sdd);
        CHECK(rc == 0 && nd == na && Sdd == Sa &&
                  strstr(out_, "\"dummy_tables\":\"MEFFMASS RBMASSS\""),
              "dummy and spacecraft from OP2 (no dummy / spacecraft CSV): "
              "%d cases (rc %d: %.400s)", nd, rc, err_);
        /* the constant dummy damping: the sample's is one value */
        int same_z = 1;
        for (int d = 1; d < Sd && jz >= 0; d++)
            same_z &= dt->data[(size_t)d * dt->ncol + jz] == dt->data[jz];
        if (nd == na && Sdd == Sa) {
            double dq = qs_diff(qa, qd, na, Sa);
            CHECK(same_z && dq <= 1e-5, "no-CSV route Q_s = CSV route Q_s "
                  "to %.3g (float32 LAMA of both; dummy zeta constant %d)",
                  dq, same_z);
        }
        /* a CSV dummy with dummy_damping: refused, not ignored */
        write_job(dir, "csv_dd", "dummy_damping = 0.02\n"
                                 "spacecraft_modes = newsc_meff.op2\n"
                                 "spacecraft_damping = 0.01\n");
        int qn = 0, qS = 0;
        static double qq[NCASE_MAX][128];
        rc = run_job(dir, "csv_dd", qq, &qn, &qS);
        CHECK(rc != 0 && strstr(err_, "dummy_damping: applies to a NASTRAN "
                                      "dummy_modes file"),
              "dummy_damping with a CSV dummy refused: %.300s", err_);
        free_matrix(&dm[0]);
        free_matrix(&dm[1]);
        free(Gd);
        free(dset.mode);
    }

    /* 4c. PARAM,GRDPNT (issue 17): MEFFMASS about spacecraft grid 305,
     * stated by the file's PVT0 and no OGPWG.  Independent reference: the
     * participation factors summed over the node masses about grid 305
     * (node_gamma), the rigid mass the generator's OGPWG moved there by
     * scm_gpwg_move; the run must move them to 116 and equal the CSV
     * route.  The same matrices without PVT0 (what gmss took about the
     * basic origin, silently, before PVT0 was read) now give a warning. */
    {
        int n305 = -1;
        for (int n = 0; n < GM_SAMPLE_SC_NODES; n++)
            if (m->point[n].id == 305)
                n305 = n;
        CHECK(n305 > 0, "sample spacecraft grid 305 found (point %d)", n305);
        double *G5 = calloc((size_t)6 * S, sizeof *G5);
        double *E5 = calloc((size_t)6 * S, sizeof *E5);
        double M5[36];
        node_gamma(&sm, sm.sc_xyz[n305 > 0 ? n305 : 0], G5);
        for (int k = 0; k < 6 * S; k++)
            E5[k] = G5[k] * G5[k];
        scm_gpwg_move(sm.sc_gpwg.mo, origin, sm.sc_xyz[n305 > 0 ? n305 : 0],
                      M5);
        gm_matrix m5[3];
        mk_matrix(&m5[0], "MPFACS", 6, S, G5);
        mk_matrix(&m5[1], "MEFMASS", 6, S, E5);
        mk_matrix(&m5[2], "RBMASSS", 6, 6, M5);
        gm_pvt0 pv;
        memset(&pv, 0, sizeof pv);
        pv.present = 1;
        const char *cnames[4] = {"POST", "GRDPNT", "WTMASS", "AUTOSPC"};
        for (int k = 0; k < 4; k++)
            snprintf(pv.param[k].name, sizeof pv.param[k].name, "%s",
                     cnames[k]);
        pv.param[0].type = GM_PARAM_INT;
        pv.param[0].i = -1;
        pv.param[1].type = GM_PARAM_INT;
        pv.param[1].i = 305;
        pv.param[2].type = GM_PARAM_REAL;
        pv.param[2].r[0] = 1.0;
        pv.param[3].type = GM_PARAM_CHAR;
        snprintf(pv.param[3].s, sizeof pv.param[3].s, "YES");
        pv.nparam = 4;
        gm_pvt0 pv999 = pv;
        pv999.param[1].i = 999;
        gm_pvt0 pv116 = pv;
        pv116.param[1].i = 116;
        /* about grid 116 (for GRDPNT 116 without geometry): node sums
           about 116, the generator's OGPWG moved there */
        double *G6 = calloc((size_t)6 * S, sizeof *G6);
        double *E6 = calloc((size_t)6 * S, sizeof *E6);
        double M6[36];
        node_gamma(&sm, sm.sc_xyz[0], G6);
        for (int k = 0; k < 6 * S; k++)
            E6[k] = G6[k] * G6[k];
        scm_gpwg_move(sm.sc_gpwg.mo, origin, sm.sc_xyz[0], M6);
        gm_matrix m6[3];
        mk_matrix(&m6[0], "MPFACS", 6, S, G6);
        mk_matrix(&m6[1], "MEFMASS", 6, S, E6);
        mk_matrix(&m6[2], "RBMASSS", 6, 6, M6);
        gm_gpwg g0 = sm.sc_gpwg; /* about the origin: ref_point 0 */
        g0.ref_point = 0;
        char q5[1024], q5n[1024], q5g[1024], q9[1024], q16[1024];
        snprintf(q5, sizeof q5, "%s/newsc_grd305.op2", dir);
        snprintf(q5n, sizeof q5n, "%s/newsc_grd305_nopvt0.op2", dir);
        snprintf(q5g, sizeof q5g, "%s/newsc_grd305_ogpwg0.op2", dir);
        snprintf(q9, sizeof q9, "%s/newsc_grd999.op2", dir);
        snprintf(q16, sizeof q16, "%s/newsc_grd116.op2", dir);
        CHECK(write_meff_op2x(&sm, q5, m5, 3, NULL, &pv, 0) == 0 &&
                  write_meff_op2x(&sm, q5n, m5, 3, NULL, NULL, 0) == 0 &&
                  write_meff_op2x(&sm, q5g, m5, 3, &g0, &pv, 0) == 0 &&
                  write_meff_op2x(&sm, q9, m5, 3, NULL, &pv999, 0) == 0 &&
                  write_meff_op2x(&sm, q16, m6, 3, NULL, &pv116, 1) == 0,
              "GRDPNT files written (PVT0 GRDPNT 305 / none / with an "
              "OGPWG about 0 / 999 / 116 without geometry)");
        /* read back: PVT0 as written */
        {
            gm_read_opts o;
            gm_read_opts_default(&o);
            gm_file f;
            rc = gm_read_any(q5, &o, &f, &e);
            const gm_pvt0 *r5 = &f.pvt0;
            CHECK(rc == 0 && r5->present && r5->complete &&
                      r5->nparam == 4 && r5->has_grdpnt &&
                      r5->grdpnt == 305 && r5->has_wtmass &&
                      r5->wtmass == 1.0 &&
                      strcmp(r5->param[3].s, "YES") == 0 &&
                      r5->param[0].i == -1,
                  "newsc_grd305.op2 read back: PVT0 POST -1, GRDPNT 305, "
                  "WTMASS 1, AUTOSPC YES (rc %d %s)", rc, e.msg);
            gm_file_free(&f);
        }
        /* PVT0 in 64-bit words (MSC and NX name layouts) read back; a
         * type code gmss does not decode (4, patched into the GRDPNT
         * entry) stops decoding with a notice, GRDPNT is then unknown and
         * the reference point not stated */
        for (int v = 0; v < 2; v++) {
            char q64[1024];
            snprintf(q64, sizeof q64, "%s/newsc_grd305_w8_%d.op2", dir, v);
            gm_grid g[GM_SAMPLE_SC_NODES];
            memset(g, 0, sizeof g);
            for (int k = 0; k < GM_SAMPLE_SC_NODES; k++) {
                g[k].id = sm.sc_modes.point[k].id;
                memcpy(g[k].x, sm.sc_xyz[k], sizeof g[k].x);
            }
            gm_op2_write_opts o;
            op2_write_opts_default(&o);
            o.force = 1;
            o.word_bytes = 8;
            o.nx = v;
            o.pvt0 = &pv;
            gm_err_clear(&e);
            rc = op2_write_modesets(q64, &sm.sc_modes, 1, g,
                                    GM_SAMPLE_SC_NODES, &o, &e);
            gm_read_opts ro;
            gm_read_opts_default(&ro);
            ro.want_shapes = 0;
            gm_file f;
            int r2 = rc ? rc : gm_read_any(q64, &ro, &f, &e);
            const gm_pvt0 *r5 = &f.pvt0;
            CHECK(r2 == 0 && r5->present && r5->complete &&
                      r5->nparam == 4 && r5->grdpnt == 305 &&
                      strcmp(r5->param[0].name, "POST") == 0 &&
                      r5->param[0].i == -1 &&
                      strcmp(r5->param[3].name, "AUTOSPC") == 0 &&
                      strcmp(r5->param[3].s, "YES") == 0 &&
                      r5->wtmass == 1.0,
                  "64-bit %s OP2: PVT0 read back (POST -1, GRDPNT 305, "
                  "WTMASS 1, AUTOSPC YES; rc %d %s)", v ? "NX" : "MSC", r2,
                  e.msg);
            if (!r2)
                gm_file_free(&f);
        }
        {
            FILE *fp = fopen(q5, "rb");
            static unsigned char buf[1 << 20];
            size_t nb = fp ? fread(buf, 1, sizeof buf, fp) : 0;
            if (fp)
                fclose(fp);
            long at = -1;
            for (size_t i = 0; i + 12 <= nb && at < 0; i++)
                if (memcmp(buf + i, "GRDPNT  ", 8) == 0)
                    at = (long)i + 8;
            if (at >= 0) {
                buf[at] = 4; /* little-endian type word: 1 -> 4 */
                char qp[1024];
                snprintf(qp, sizeof qp, "%s/newsc_grd305_type4.op2", dir);
                fp = fopen(qp, "wb");
                if (fp) {
                    fwrite(buf, 1, nb, fp);
                    fclose(fp);
                }
                gm_read_opts ro;
                gm_read_opts_default(&ro);
                ro.want_shapes = 0;
                gm_file f;
                gm_err_clear(&e);
                int r2 = gm_read_any(qp, &ro, &f, &e);
                int noted = 0;
                for (int32_t k = 0; !r2 && k < f.nnotice; k++)
                    noted |= strstr(f.notice[k], "PVT0 entry 2 at byte") &&
                             strstr(f.notice[k], "type code not decoded "
                                                 "(GRDPNT 4)");
                int32_t ref = -5;
                int known = 1;
                int r3 = r2 ? r2 : gm_meff_ref_point(&f, qp, &ref, &known,
                                                     &e);
                CHECK(r2 == 0 && noted && f.pvt0.present &&
                          !f.pvt0.complete && f.pvt0.nparam == 1 &&
                          !f.pvt0.has_grdpnt && r3 == 0 && !known &&
                          ref == 0,
                      "PVT0 type code 4 at GRDPNT: decoding stops with a "
                      "notice, 1 entry kept, the reference point not "
                      "stated (rc %d %d, known %d)", r2, r3, known);
                if (!r2)
                    gm_file_free(&f);
            } else
                CHECK(0, "GRDPNT entry found in %s", q5);
        }
        /* pyNastran reads the written PVT0 (optional: GMSS_PYNASTRAN) */
        {
            const char *pn = getenv("GMSS_PYNASTRAN");
            const char *src = getenv("GMSS_SOURCE_ROOT");
            char p_exp[1024];
            snprintf(p_exp, sizeof p_exp, "%s/newsc_grd305.expect", dir);
            write_text(p_exp, "PARAM POST -1\nPARAM GRDPNT 305\n"
                              "PARAM WTMASS 1.0\nPARAM AUTOSPC YES\n");
            if (!pn || !*pn || !src) {
                printf("ok %d - pyNastran reads the PVT0 # SKIP "
                       "GMSS_PYNASTRAN not set\n", ++check_n_);
            } else {
                char cmd[4096], line[1024];
                snprintf(cmd, sizeof cmd,
                         "PYTHONPATH='%s' /usr/bin/python3 "
                         "'%s/tests/peer_check_meff.py' '%s' '%s' 2>&1",
                         pn, src, q5, p_exp);
                FILE *p = popen(cmd, "r");
                int ok = 0;
                while (p && fgets(line, sizeof line, p)) {
                    printf("# %s", line);
                    ok = strncmp(line, "PEER OK", 7) == 0;
                }
                int st2 = p ? pclose(p) : -1;
                CHECK(ok && st2 == 0, "pyNastran reads PVT0 POST, GRDPNT, "
                      "WTMASS, AUTOSPC of newsc_grd305.op2 as written");
            }
        }
        static double q1[NCASE_MAX][128], q2[NCASE_MAX][128];
        int n1 = 0, S1 = 0, n2 = 0, S2 = 0;
        write_job(dir, "grd305", "spacecraft_modes = newsc_grd305.op2\n"
                                 "spacecraft_damping = sc_damping.csv\n");
        rc = run_job(dir, "grd305", q1, &n1, &S1);
        CHECK(rc == 0 && n1 == na && S1 == Sa &&
                  strstr(out_, "\"m_si_from\":\"MEFFMASS MPFACS\"") &&
                  !strstr(err_, "reference point is not stated"),
              "PVT0 GRDPNT 305: the run takes MEFFMASS about 305 (rc %d: "
              "%.300s)", rc, err_);
        if (n1 == na && S1 == Sa) {
            double dq = qs_diff(qa, q1, na, Sa);
            CHECK(dq <= 1e-5, "GRDPNT 305 route Q_s = CSV route Q_s to "
                  "%.3g (float32 LAMA: <= 1e-5)", dq);
        }
        write_job(dir, "grd305n", "spacecraft_modes = "
                                  "newsc_grd305_nopvt0.op2\n"
                                  "spacecraft_damping = sc_damping.csv\n");
        rc = run_job(dir, "grd305n", q2, &n2, &S2);
        const char *wn = "newsc_grd305_nopvt0.op2: the MEFFMASS reference "
                         "point is not stated (no PVT0 PARAM,GRDPNT, no "
                         "OGPWG)";
        const char *w1 = strstr(err_, wn);
        CHECK(w1 && !strstr(w1 + 1, wn),
              "no PVT0, no OGPWG: taken about the basic origin with one "
              "warning (m_si and M_ii both moved) (rc %d): %.300s", rc, err_);
        if (rc == 0 && n2 == na && S2 == Sa) {
            double dq = qs_diff(qa, q2, na, Sa);
            CHECK(dq > 1e-3, "... and those Q_s are off the CSV route's by "
                  "%.3g: what the warning is for", dq);
        }
        write_job(dir, "grd116", "spacecraft_modes = newsc_grd116.op2\n"
                                 "spacecraft_damping = sc_damping.csv\n");
        rc = run_job(dir, "grd116", q2, &n2, &S2);
        CHECK(rc == 0 && n2 == na && S2 == Sa &&
                  !strstr(err_, "reference point is not stated"),
              "PVT0 GRDPNT 116 = the interface, no GEOM1: run (rc %d: "
              "%.300s)", rc, err_);
        if (rc == 0 && n2 == na && S2 == Sa) {
            double dq = qs_diff(qa, q2, na, Sa);
            CHECK(dq <= 1e-5, "GRDPNT 116 route Q_s = CSV route Q_s to %.3g "
                  "(T = I; float32 LAMA: <= 1e-5)", dq);
        }
        struct {
            const char *name, *file, *want;
        } bad5[] = {
            {"grd305g", "newsc_grd305_ogpwg0.op2",
             "newsc_grd305_ogpwg0.op2: PVT0 PARAM,GRDPNT,305 (the MEFFMASS "
             "reference point) but the OGPWG is about point 0"},
            {"grd999", "newsc_grd999.op2",
             "about reference point 999 (PARAM,GRDPNT) and cannot be moved "
             "to the interface grid 116: the reference point (PARAM,GRDPNT) "
             "is not in its geometry (999)"},
        };
        for (size_t k = 0; k < sizeof bad5 / sizeof bad5[0]; k++) {
            char in[512];
            snprintf(in, sizeof in, "spacecraft_modes = %s\n"
                     "spacecraft_damping = sc_damping.csv\n", bad5[k].file);
            write_job(dir, bad5[k].name, in);
            rc = run_job(dir, bad5[k].name, q2, &n2, &S2);
            CHECK(rc != 0 && strstr(err_, bad5[k].want),
                  "%s refused (rc %d): %.400s", bad5[k].name, rc, err_);
        }
        /* PARAM,WTMASS (session 13): an OGPWG in weight units (the rigid
           mass about 305 / 0.5), PVT0 WTMASS 0.5, no RBMASSS: M_ii comes
           from the OGPWG times the file's WTMASS when the job states none
           (before: times 1, M_ii 2 x, with no word from the gpwg check,
           which compared the OGPWG with itself); a stated wtmass that
           differs is an error naming both */
        {
            gm_pvt0 pvw = pv;
            pvw.param[2].r[0] = 0.5;
            gm_gpwg gw = sm.sc_gpwg;
            gw.ref_point = 305;
            for (int k = 0; k < 36; k++)
                gw.mo[k] = M5[k] / 0.5; /* symmetric: either order */
            char qw[1024], cmd[1400];
            snprintf(qw, sizeof qw, "%s/newsc_wtmass05.op2", dir);
            CHECK(write_meff_op2x(&sm, qw, m5, 2, &gw, &pvw, 0) == 0,
                  "WTMASS file written (OGPWG / 0.5 about 305, PVT0 WTMASS "
                  "0.5, MPFACS and MEFMASS only)");
            write_job(dir, "wt05", "spacecraft_modes = newsc_wtmass05.op2\n"
                                   "spacecraft_damping = sc_damping.csv\n");
            rc = run_job(dir, "wt05", q2, &n2, &S2);
            CHECK(rc == 0 && n2 == na && S2 == Sa &&
                      strstr(out_, "\"M_ii_from\":\"OGPWG\""),
                  "PVT0 WTMASS 0.5, no [job] wtmass: M_ii from the OGPWG "
                  "(rc %d: %.300s)", rc, err_);
            if (rc == 0 && n2 == na && S2 == Sa) {
                double dq = qs_diff(qa, q2, na, Sa);
                CHECK(dq <= 1e-5, "... times the file's WTMASS: Q_s = CSV "
                      "route Q_s to %.3g (float32: <= 1e-5)", dq);
            }
            write_job(dir, "wt05j", "spacecraft_modes = newsc_wtmass05.op2\n"
                                    "spacecraft_damping = sc_damping.csv\n");
            snprintf(cmd, sizeof cmd, "sed -i 's/^title = meff$/title = "
                     "meff\\nwtmass = 1/' '%s/wt05j.ini'", dir);
            CHECK(system(cmd) == 0, "wtmass = 1 stated");
            rc = run_job(dir, "wt05j", q2, &n2, &S2);
            CHECK(rc != 0 && strstr(err_, "[job] wtmass = 1, but") &&
                      strstr(err_, "PARAM,WTMASS 0.5"),
                  "[job] wtmass = 1 against PVT0 WTMASS 0.5 refused, naming "
                  "both (rc %d): %.300s", rc, err_);
        }
        for (int k = 0; k < 3; k++) {
            free_matrix(&m5[k]);
            free_matrix(&m6[k]);
        }
        free(G5);
        free(E5);
        free(G6);
        free(E6);
    }

    /* 5. errors and the M_ii comparison (issue 17 item 5) */
    struct {
        const char *name, *inputs, *want;
        int rc;
    } bad[] = {
        {"no_mpf", "spacecraft_modes = newsc_nompf.op2\n"
                   "spacecraft_damping = 0.01\n",
         "no MEFFMASS participation factors (matrix MPFACS", 1},
        {"short_mpf", "spacecraft_modes = newsc_short.op2\n"
                      "spacecraft_damping = 0.01\n",
         "matrix MPFACS (MEFFMASS participation factors) is 6 x 59; "
         "expected 6 x 60", 1},
        {"bad_eff", "spacecraft_modes = newsc_badeff.op2\n"
                    "spacecraft_damping = 0.01\n",
         "MEFFMASS of mode 4 T1: effective mass (MEFMASS)", 1},
        {"no_mass", "spacecraft_modes = newsc_modes.pch\n"
                    "spacecraft_table = newsc_modes.csv\n",
         "the spacecraft's rigid mass M_ii: no spacecraft_rigid_mass", 1},
        {"both_damp", "spacecraft_modes = newsc_meff.op2\n"
                      "spacecraft_table = newsc_modes.csv\n"
                      "spacecraft_damping = 0.01\n",
         "exactly one of spacecraft_table (its zeta column) and "
         "spacecraft_damping", 2},
    };
    for (size_t k = 0; k < sizeof bad / sizeof bad[0]; k++) {
        int qn = 0, qS = 0;
        static double qq[NCASE_MAX][128];
        write_job(dir, bad[k].name, bad[k].inputs);
        rc = run_job(dir, bad[k].name, qq, &qn, &qS);
        CHECK(rc != 0 && strstr(err_, bad[k].want),
              "%s: refused (rc %d), naming it: %.400s", bad[k].name, rc,
              err_);
    }
    /* a table rigid mass twice the model's beside the MEFFMASS one */
    {
        char p2[1024];
        snprintf(p2, sizeof p2, "%s/rigid_x2.csv", dir);
        size_t n = (size_t)snprintf(text, sizeof text, "T1,T2,T3,R1,R2,R3\n");
        for (int i = 0; i < 6; i++)
            for (int j = 0; j < 6; j++)
                n += (size_t)snprintf(text + n, sizeof text - n, "%.12g%s",
                                      2 * sm.sc_mass.data[i * 6 + j],
                                      j < 5 ? "," : "\n");
        write_text(p2, text);
        write_job(dir, "mass_x2", "spacecraft_modes = newsc_meff.op2\n"
                                  "spacecraft_damping = 0.01\n"
                                  "spacecraft_rigid_mass = rigid_x2.csv\n");
        int qn = 0, qS = 0;
        static double qq[NCASE_MAX][128];
        rc = run_job(dir, "mass_x2", qq, &qn, &qS);
        CHECK(strstr(err_, "and the MEFFMASS rigid mass (RBMASSS of") &&
                  strstr(err_, "the decks may not match"),
              "a table M_ii 2x the MEFFMASS one is warned with both numbers "
              "(rc %d): %.500s", rc, err_);
    }

    free(G);
    free(E);
    free(E2);
    for (int k = 0; k < 3; k++)
        free_matrix(&mats[k]);
    free_matrix(&shortm);
    free_matrix(&eff2);
    sample_free(&sm);
    char cmd[1200];
    /* GMSS_TEST_KEEP: leave the files for a look (or another build) */
    snprintf(cmd, sizeof cmd, getenv("GMSS_TEST_KEEP") ? "echo '# kept %s'"
                                                      : "rm -rf '%s'", dir);
    CHECK(system(cmd) == 0, "scratch removed (or kept)");
    return check_done();
}
