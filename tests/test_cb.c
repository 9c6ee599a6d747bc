/* test_cb.c — core/cb and io/cbread: a Craig–Bampton spacecraft from
 * NASTRAN-style matrices (doc/craig-bampton.md).
 *
 *   closed form   a 6 + 2 CB model in punch DMIG (q-set = SPOINTs,
 *                 component 0, the case issue 17 found refused) whose
 *                 q-set is a spring chain, not modal: λ = k (3 ∓ √5)/2,
 *                 m_si = Xᵀ M_qb by hand;
 *   the sample    the project's new spacecraft frame (core/sample) reduced
 *                 to CB form here (T = [I 0; φ_R Φ], KAA = Tᵀ K T,
 *                 MAA = Tᵀ M T, the q-set scrambled by a random rotation so
 *                 that the eigen-solution has work to do), written as
 *                 binary OP4 with the fixture writer, DTM = T and MEF1 =
 *                 the CBAR forces of T's columns (sample_cbar_force), row
 *                 labels as CSV: ω_s, m_si, M_ii, shapes and modal forces
 *                 against the sample's own tables and modes (dsygvd on the
 *                 physical K_oo, M_oo);
 *   bad files     each refused with the file, matrix, row or value named;
 *   peer          pyYeti (PYTHONPATH=/tmp/pyyeti_py, its NASTRAN EXTSEOUT
 *                 test data, never copied here): tests/peer_check_cb.py
 *                 compares what gmss read and computed from outboard.op4
 *                 and inboard.op4 with pyYeti's op4 reader and cbcheck;
 *                 skipped when absent.
 */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include "cb.h"
#include "cbread.h"
#include "check.h"
#include "fixture_op4.h"
#include "fixture_punch.h"
#include "job.h"
#include "op2_write.h"
#include "op4.h"
#include "detect.h"
#include "sample.h"
#include "sample_write.h"

#define TWO_PI_ 6.283185307179586476925286766559
/* DMIG* (large field) carries K and M to 10 significant digits
   (%16.9E): half a unit of the 10th digit, relative */
#define RUN_DMIG_DIGIT 5e-10
/* The rotated q-set's K_qq entries are all of the size of λ_max, so that
   rounding is an absolute error ~RUN_DMIG_DIGIT λ_max in every λ_s: the
   lowest mode's frequency moves by ~RUN_DMIG_DIGIT κ / 2 (κ = λ_max /
   λ_min), and a bound by at most a few times that (the spectra's slope):
   the tolerance is RUN_DMIG_SLOPE RUN_DMIG_DIGIT κ */
#define RUN_DMIG_SLOPE 1.0
/* A DMIG of every digit (free field %.17G) is the OP4's matrices
   exactly: what differs is the order of operations in the readers'
   assembly (the union of DOFs), rounding ~1e-13 through the q-set
   eigen-solution; 1e-9 */
#define RUN_DMIG_FULL_TOL 1e-9

static char tmpdir[] = "/tmp/gmss_test_cb_XXXXXX";

static void path_in(char *buf, size_t cap, const char *name)
{
    snprintf(buf, cap, "%s/%s", tmpdir, name);
}

static int write_text(const char *name, const char *text)
{
    char p[512];
    path_in(p, sizeof p, name);
    FILE *f = fopen(p, "w");
    if (!f)
        return -1;
    fputs(text, f);
    return fclose(f);
}


/* dense column-major nrow x ncol into CSC (zeros left out) */
static void dense_to_csc(int nrow, int ncol, const double *A, gm_matrix *m)
{
    memset(m, 0, sizeof *m);
    m->nrow = nrow;
    m->ncol = ncol;
    m->form = 2;
    m->colptr = calloc((size_t)ncol + 1, sizeof *m->colptr);
    int64_t nnz = 0;
    for (size_t k = 0; k < (size_t)nrow * ncol; k++)
        nnz += A[k] != 0;
    m->rowind = malloc((size_t)(nnz ? nnz : 1) * sizeof *m->rowind);
    m->val = malloc((size_t)(nnz ? nnz : 1) * sizeof *m->val);
    nnz = 0;
    for (int c = 0; c < ncol; c++) {
        m->colptr[c] = nnz;
        for (int r = 0; r < nrow; r++)
            if (A[r + (size_t)nrow * c] != 0) {
                m->rowind[nnz] = r;
                m->val[nnz++] = A[r + (size_t)nrow * c];
            }
    }
    m->colptr[ncol] = nnz;
    m->nnz = nnz;
}

/* ---- cb_otm_modal over several row blocks against a plain loop -------- */

static void test_otm_blocks(void)
{
    /* a 6 + 40 CB model: K_qq diagonal, M_qq = I + a small symmetric
       coupling (not modal), M_bb = I */
    int nb = 6, nq = 40, n = nb + nq, p = 5000;
    double *K = calloc((size_t)n * n, sizeof *K), *M = calloc((size_t)n * n, sizeof *M);
    unsigned long x = 777;
#define RND() (x = x * 6364136223846793005UL + 1442695040888963407UL, \
               (double)(x >> 11) / 9007199254740992.0 - 0.5)
    for (int i = 0; i < n; i++)
        M[i + n * i] = 1;
    for (int j = nb; j < n; j++) {
        K[j + n * j] = 100.0 * (j - nb + 1) * (j - nb + 1);
        for (int i = nb; i < j; i++)
            M[i + n * j] = M[j + n * i] = 0.01 * RND();
        for (int i = 0; i < nb; i++)
            M[i + n * j] = M[j + n * i] = 0.1 * RND();
    }
    gm_matrix Km, Mm, O;
    dense_to_csc(n, n, K, &Km);
    dense_to_csc(n, n, M, &Mm);
    double *A = calloc((size_t)p * n, sizeof *A);
    for (size_t k = 0; k < (size_t)p * n; k++)
        A[k] = (k % 7 == 3) ? 0 : RND();
#undef RND
    dense_to_csc(p, n, A, &O);
    int32_t rows[6] = {0, 1, 2, 3, 4, 5};
    gm_cb_input in = {&Km, &Mm, nb, rows, "K", "M"};
    gm_cb c;
    gm_err e;
    gm_err_clear(&e);
    int s = cb_compute(&in, &c, &e);
    CHECK(s == GMSS_OK && !c.q_modal, "blocks: 6 + 40 model solved (%s)",
          e.msg);
    if (!s) {
        double *mod = calloc((size_t)p * c.S, sizeof *mod);
        double *bd = calloc((size_t)p * nb, sizeof *bd);
        s = cb_otm_modal(&c, &O, "OTM", mod, bd, &e);
        double d = 0, big = 0, db = 0;
        for (int r = 0; r < p; r++) {
            for (int k = 0; k < c.S; k++) {
                double w = 0;
                for (int j = 0; j < nq; j++)
                    w += A[r + (size_t)p * (nb + j)] * c.X[j + (size_t)nq * k];
                d = fmax(d, fabs(mod[r + (size_t)p * k] - w));
                big = fmax(big, fabs(w));
            }
            for (int i = 0; i < nb; i++)
                db = fmax(db, fabs(bd[r + (size_t)p * i] - A[r + (size_t)p * i]));
        }
        CHECK(s == GMSS_OK && d < 1e-13 * big && db == 0,
              "blocks: %d rows in blocks of 2048: OTM_q X = the plain sum "
              "(%.3g relative), OTM_b exact", p, d / big);
        /* the dense route (a copy of A: consumed) */
        double *Ad = malloc(sizeof *Ad * (size_t)p * n);
        memcpy(Ad, A, sizeof *Ad * (size_t)p * n);
        memset(bd, 0, sizeof *bd * (size_t)p * nb);
        gm_err_clear(&e);
        s = cb_otm_modal_dense(&c, &Ad, p, n, "OTM", "A", bd, &e);
        double d2 = 0, db2 = 0;
        for (size_t k = 0; s == GMSS_OK && k < (size_t)p * c.S; k++)
            d2 = fmax(d2, fabs(Ad[k] - mod[k]));
        for (int r = 0; r < p; r++)
            for (int i = 0; i < nb; i++)
                db2 = fmax(db2, fabs(bd[r + (size_t)p * i] - A[r + (size_t)p * i]));
        CHECK(s == GMSS_OK && d2 < 1e-13 * big && db2 == 0,
              "blocks: dense route (dgemm, not modal) = the CSC route within "
              "%.3g relative, OTM_b exact (%s)", d2 / big, e.msg);
        free(Ad);
        free(mod);
        free(bd);
        cb_free(&c);
    }
    gm_matrix_free(&Km);
    gm_matrix_free(&Mm);
    gm_matrix_free(&O);
    free(K);
    free(M);
    free(A);
}

/* ---- cb_otm_modal_dense in place: a modal q-set out of order ------------
 * K_qq diagonal with the frequencies scrambled, M_qq = I (X a
 * permutation), the b-set rows scattered among the q-set: the in-place
 * column moves meet chains and cycles.  Reference: mode s is the q-set
 * coordinate of the s-th smallest K_qq, its column of the OTM. */
static void test_otm_dense_perm(void)
{
    int nb = 6, nq = 37, n = nb + nq, p = 301;
    static const int32_t brow[6] = {3, 10, 11, 20, 30, 42};
    unsigned long x = 4242;
#define RND() (x = x * 6364136223846793005UL + 1442695040888963407UL, \
               (double)(x >> 11) / 9007199254740992.0 - 0.5)
    int isb[64] = {0}, perm[64];
    for (int i = 0; i < nb; i++)
        isb[brow[i]] = 1;
    for (int j = 0; j < nq; j++)
        perm[j] = j;
    for (int j = nq - 1; j > 0; j--) {
        int k = (int)((RND() + 0.5) * (j + 1)) % (j + 1), t = perm[j];
        perm[j] = perm[k];
        perm[k] = t;
    }
    double *K = calloc((size_t)n * n, sizeof *K), *M = calloc((size_t)n * n, sizeof *M);
    int qrow[64], jq = 0;
    for (int r = 0; r < n; r++)
        if (!isb[r])
            qrow[jq++] = r;
    for (int i = 0; i < nb; i++)
        M[brow[i] + (size_t)n * brow[i]] = 10;
    for (int j = 0; j < nq; j++) {
        int r = qrow[j];
        K[r + (size_t)n * r] = 100.0 * (perm[j] + 1) * (perm[j] + 1);
        M[r + (size_t)n * r] = 1;
        for (int i = 0; i < nb; i++)
            M[r + (size_t)n * brow[i]] = M[brow[i] + (size_t)n * r] = 0.3 * RND();
    }
    double *A = calloc((size_t)p * n, sizeof *A);
    for (size_t k = 0; k < (size_t)p * n; k++)
        A[k] = RND();
#undef RND
    gm_matrix Km, Mm;
    dense_to_csc(n, n, K, &Km);
    dense_to_csc(n, n, M, &Mm);
    gm_cb_input in = {&Km, &Mm, nb, brow, "K", "M"};
    gm_cb c;
    gm_err e;
    gm_err_clear(&e);
    int s = cb_compute(&in, &c, &e);
    CHECK(s == GMSS_OK && c.q_modal && c.S == nq,
          "dense perm: 6 + 37 modal q-set out of order solved (%s)", e.msg);
    if (!s) {
        double *Ad = malloc(sizeof *Ad * (size_t)p * n);
        memcpy(Ad, A, sizeof *Ad * (size_t)p * n);
        double *bd = calloc((size_t)p * nb, sizeof *bd);
        double *keep = Ad;
        s = cb_otm_modal_dense(&c, &Ad, p, n, "OTM", "A", bd, &e);
        double d = 0, db = 0;
        int ncyc = 0;
        for (int k = 0; k < nq; k++) {
            int j = 0;
            while (perm[j] != k)
                j++;
            ncyc += qrow[j] != k;
            for (int r = 0; s == GMSS_OK && r < p; r++)
                d = fmax(d, fabs(Ad[r + (size_t)p * k] - A[r + (size_t)p * qrow[j]]));
        }
        for (int r = 0; r < p; r++)
            for (int i = 0; i < nb; i++)
                db = fmax(db, fabs(bd[r + (size_t)p * i] - A[r + (size_t)p * brow[i]]));
        CHECK(s == GMSS_OK && Ad == keep && d == 0 && db == 0 && ncyc > nq / 2,
              "dense perm: in place (%s), every mode's column = the OTM "
              "column of its q-set coordinate exactly (%d of %d moved), "
              "OTM_b exact (%s)", Ad == keep ? "same array" : "new array",
              ncyc, nq, e.msg);
        /* a wrong column count */
        gm_err_clear(&e);
        s = cb_otm_modal_dense(&c, &Ad, p, n - 1, "OTM", "A", bd, &e);
        CHECK(s == GMSS_E_FORMAT && strstr(e.msg, "42 columns"),
              "dense perm: column count named: %s", e.msg);
        free(Ad);
        free(bd);
        cb_free(&c);
    }
    gm_matrix_free(&Km);
    gm_matrix_free(&Mm);
    free(K);
    free(M);
    free(A);
}

/* ---- closed form through DMIG ------------------------------------------- */

#define CF_K 4.0
static const double cf_mb[6] = {2, 2, 2, 1, 1, 1};

static int write_cf_dmig(const char *name, int bad_comp, int kbb_terms)
{
    /* K: q-set chain k [2 -1; -1 1] on SPOINTs 1995001/2; M: b-set
       diag(cf_mb) on grid 7, M_qq = I, M(q1, T1) = 0.5, M(q2, T2) = 0.25 */
    /* K_bb = 0 written as explicit zero terms so that K has the a-set's
       8 rows (a DMIG matrix has the DOFs its terms name) */
    int kgj[9] = {7, 7, 7, 7, 7, 7, 1995001, 1995002, 1995002};
    int kcj[9] = {1, 2, 3, 4, 5, 6, 0, 0, 0};
    int kgi[9] = {7, 7, 7, 7, 7, 7, 1995001, 1995001, 1995002};
    int kci[9] = {1, 2, 3, 4, 5, 6, 0, 0, 0};
    double ka[9] = {0, 0, 0, 0, 0, 0, 2 * CF_K, -CF_K, CF_K};
    int mgj[10], mcj[10], mgi[10], mci[10];
    double ma[10];
    int t = 0;
    for (int c = 1; c <= 6; c++) {
        mgj[t] = 7; mcj[t] = c; mgi[t] = 7; mci[t] = c; ma[t++] = cf_mb[c - 1];
    }
    mgj[t] = 1995001; mcj[t] = 0; mgi[t] = 7; mci[t] = 1; ma[t++] = 0.5;
    mgj[t] = 1995001; mcj[t] = 0; mgi[t] = 1995001; mci[t] = 0; ma[t++] = 1;
    mgj[t] = 1995002; mcj[t] = 0; mgi[t] = 7; mci[t] = 2; ma[t++] = 0.25;
    mgj[t] = 1995002; mcj[t] = 0; mgi[t] = 1995002; mci[t] = 0; ma[t++] = 1;
    if (bad_comp)
        mci[0] = 0; /* grid 7 component 0: neither b-set nor SPOINT-like */
    fx_dmig d[2] = {
        {"KAA", 6, 2, FX_DMIG_LARGE, kbb_terms ? 9 : 3, kgj + 6 * !kbb_terms,
         kcj + 6 * !kbb_terms, kgi + 6 * !kbb_terms, kci + 6 * !kbb_terms,
         ka + 6 * !kbb_terms},
        {"MAA", 6, 2, FX_DMIG_LARGE, t, mgj, mcj, mgi, mci, ma},
    };
    char p[512];
    path_in(p, sizeof p, name);
    return fx_punch_write(p, NULL, 0, d, 2);
}

static void test_closed_form(void)
{
    char pk[512], pd[512], pl[512];
    CHECK(write_cf_dmig("cf.pch", 0, 1) == 0, "closed form: DMIG written");
    path_in(pk, sizeof pk, "cf.pch");
    /* DTM: rows = grid 7 T1..R3 then SPOINT 1995001 (1 per a-set row) */
    int n = 8;
    double dtm[7 * 8];
    memset(dtm, 0, sizeof dtm);
    /* a-set order of the DMIG reader: (grid, comp) sorted: 7/1..6 then
       1995001, 1995002 — identity on the b-set, q1 into row 7 */
    for (int i = 0; i < 6; i++)
        dtm[i + 7 * i] = 1;
    dtm[6 + 7 * 6] = 1;
    fx_op4_matrix m = {"MUG1", 7, n, 2, dtm};
    fx_op4_opts o = {1, 0, 0, 2, FX_OP4_DENSE};
    path_in(pd, sizeof pd, "cf_dtm.op4");
    CHECK(fx_op4_write(pd, &m, 1, &o) == 0, "closed form: DTM written");
    write_text("cf_dtm.csv", "# closed form\ngrid,component\n7,1\n7,2\n7,3\n"
                             "7,4\n7,5\n7,6\n1995001,0\n");
    path_in(pl, sizeof pl, "cf_dtm.csv");
    gm_cb_spec sp;
    memset(&sp, 0, sizeof sp);
    sp.k_path = pk;
    sp.m_path = pk;
    sp.dtm_path = pd;
    sp.dtm_rows = pl;
    gm_cb_model cm;
    gm_err e;
    gm_err_clear(&e);
    int s = gm_cb_load(&sp, &cm, &e);
    CHECK(s == GMSS_OK, "closed form: DMIG with SPOINT q-set read (%s)",
          e.msg);
    if (s)
        return;
    const gm_cb *c = &cm.cb;
    CHECK(cm.labelled && c->nb == 6 && c->nq == 2,
          "closed form: b-set 6 from the labels, q-set 2 (%d, %d)", c->nb,
          c->nq);
    CHECK(cm.b_grid[0] == 7 && cm.b_comp[5] == 6,
          "closed form: b-set grid 7 T1..R3");
    double r5 = sqrt(5.0);
    double lam[2] = {CF_K * (3 - r5) / 2, CF_K * (3 + r5) / 2};
    for (int k = 0; k < 2; k++) {
        CHECK_REL(c->lambda[k], lam[k], 1e-14, "closed form: lambda_%d", k + 1);
        /* x for [2 -1; -1 1] x = mu x: x2 = (2 - mu) x1, unit norm */
        double mu = lam[k] / CF_K, x1 = 1, x2 = 2 - mu,
               nn = sqrt(x1 * x1 + x2 * x2);
        x1 /= nn;
        x2 /= nn;
        if (fabs(x2) > fabs(x1) ? x2 < 0 : x1 < 0) {
            x1 = -x1;
            x2 = -x2;
        }
        CHECK_REL(c->m_si[k + 2 * 0], 0.5 * x1, 1e-13,
                  "closed form: m_%d,T1 = 0.5 x1", k + 1);
        CHECK_REL(c->m_si[k + 2 * 1], 0.25 * x2, 1e-13,
                  "closed form: m_%d,T2 = 0.25 x2", k + 1);
        CHECK_ABS(c->m_si[k + 2 * 2], 0, 0, "closed form: m_%d,T3 = 0", k + 1);
        /* the DTM's SPOINT row recovers q1 = x1 of each mode */
        const gm_modeset *ms = &cm.modes.set[0];
        int sp1 = gm_modeset_point_index(ms, 1995001);
        CHECK(sp1 >= 0 && ms->point[sp1].kind == GM_POINT_SCALAR,
              "closed form: SPOINT 1995001 a scalar point of the shapes");
        if (sp1 >= 0)
            CHECK_REL(ms->shape[((size_t)k * ms->npoint + sp1) * 6], x1,
                      1e-13, "closed form: mode %d shape at q1", k + 1);
    }
    for (int i = 0; i < 6; i++)
        CHECK_REL(c->M_bb[i + 6 * i], cf_mb[i], 0, "closed form: M_ii(%d,%d)",
                  i + 1, i + 1);
    CHECK(c->kbb_hz == 0 && c->q_modal == 0,
          "closed form: K_bb = 0 (determinate), q-set not modal");
    CHECK_REL(c->effmass_frac[0], 0.25 / 2, 1e-13,
              "closed form: effective mass T1 = 0.5^2 / 2 (complete q-set)");
    gm_cb_model_free(&cm);

    /* KAA without its K_bb = 0 terms (what a DMIG of a determinate CB
       stiffness may hold): 2 rows, put on MAA's 8 */
    CHECK(write_cf_dmig("cf_nokbb.pch", 0, 0) == 0,
          "closed form: DMIG without K_bb terms written");
    char pn[512];
    path_in(pn, sizeof pn, "cf_nokbb.pch");
    sp.k_path = pn;
    sp.m_path = pn;
    gm_err_clear(&e);
    s = gm_cb_load(&sp, &cm, &e);
    CHECK(s == GMSS_OK && cm.cb.nq == 2 && cm.cb.nb == 6,
          "closed form: KAA of 2 rows on MAA's 8 (%s)", e.msg);
    if (!s) {
        CHECK_REL(cm.cb.lambda[0], lam[0], 1e-14,
                  "closed form without K_bb terms: lambda_1");
        gm_cb_model_free(&cm);
    }

    /* a grid row of component 0 */
    CHECK(write_cf_dmig("cf_bad.pch", 1, 1) == 0, "closed form: bad DMIG written");
    char pb[512];
    path_in(pb, sizeof pb, "cf_bad.pch");
    sp.k_path = pk;
    sp.m_path = pb;
    gm_err_clear(&e);
    s = gm_cb_load(&sp, &cm, &e);
    CHECK(s == GMSS_E_FORMAT, "bad: M with a term at grid 7 component 0 (a q-set row without stiffness or with a non-definite mass) refused: %s",
          e.msg);
}


/* ---- the sample run through both routes ------------------------------- */

static int sh(const char *cmd)
{
    fflush(stdout);
    int rc = system(cmd);
    return rc != -1 && WIFEXITED(rc) ? WEXITSTATUS(rc) : -1;
}

/* samples/sample.ini into DIR/NAME.ini: HDF5 output only, basename NAME,
 * truncation off (the modal bounds; the punch route has no phi_R),
 * without the LTM run; cb: the spacecraft_modes / rigid_mass lines
 * replaced by the CB keys (cbkeys). */
static int job_variant_t(const char *dir, const char *name,
                         const char *cbkeys, int trunc);
static int job_variant(const char *dir, const char *name, const char *cbkeys)
{
    return job_variant_t(dir, name, cbkeys, 0);
}

/* trunc: the job's truncation default (on) kept */
static int job_variant_t(const char *dir, const char *name,
                         const char *cbkeys, int trunc)
{
    const char *root = getenv("GMSS_SOURCE_ROOT");
    char src[1024], dst[1024], line[512];
    snprintf(src, sizeof src, "%s/samples/sample.ini", root ? root : ".");
    snprintf(dst, sizeof dst, "%s/%s.ini", dir, name);
    FILE *in = fopen(src, "r"), *out = fopen(dst, "w");
    if (!in || !out) {
        if (in)
            fclose(in);
        if (out)
            fclose(out);
        return -1;
    }
    while (fgets(line, sizeof line, in)) {
        if (!strncmp(line, "spacecraft_ltm", 14))
            continue;
        if (cbkeys && (!strncmp(line, "spacecraft_modes", 16) ||
                       !strncmp(line, "spacecraft_rigid_mass", 21))) {
            if (!strncmp(line, "spacecraft_modes", 16))
                fputs(cbkeys, out);
            continue;
        }
        if (!strncmp(line, "op2 =", 5) || !strncmp(line, "punch =", 7) ||
            !strncmp(line, "html =", 6))
            continue;
        if (!strncmp(line, "basename", 8)) {
            fprintf(out, "basename = %s\nop2 = no\npunch = no\nhtml = no\n",
                    name);
            continue;
        }
        fputs(line, out);
        if (!strncmp(line, "[bounds]", 8) && !trunc)
            fputs("truncation = off\n", out);
    }
    fclose(in);
    return fclose(out);
}

static double vmax(const double *a, size_t n)
{
    double m = 0;
    for (size_t k = 0; k < n; k++)
        if (!isnan(a[k]))
            m = fmax(m, fabs(a[k]));
    return m;
}

/* Largest differences between two runs' HDF5 result sets (each bound
 * over its quantity's largest); 1 when the cases, grids and elements are
 * the same in both. */
static int compare_h5(const char *pa, const char *pb, double *dg, double *de,
                      long *ng, long *ne, int *nset)
{
    gm_file f[2];
    gm_err e;
    for (int k = 0; k < 2; k++) {
        gm_read_opts o;
        gm_read_opts_default(&o);
        o.want_results = 1;
        gm_err_clear(&e);
        int s = gm_read_any(k ? pb : pa, &o, &f[k], &e);
        CHECK(s == GMSS_OK && f[k].results, "run: %s read back (%s)",
              k ? pb : pa, e.msg);
        if (s || !f[k].results) {
            if (k)
                gm_file_free(&f[0]);
            if (!s)
                gm_file_free(&f[k]);
            return 0;
        }
    }
    const gm_results *a = f[0].results, *b = f[1].results;
    int same = a->nset == b->nset && a->nset > 0;
    *dg = *de = 0;
    *ng = *ne = 0;
    *nset = a->nset;
    for (int32_t s = 0; same && s < a->nset; s++) {
        const gm_resultset *x = &a->set[s], *y = &b->set[s];
        same = x->ngridres == y->ngridres && x->nelemres == y->nelemres;
        for (int32_t g = 0; same && g < x->ngridres; g++) {
            const gm_gridres *p = &x->gridres[g], *q = &y->gridres[g];
            same = p->quantity == q->quantity && p->npoint == q->npoint;
            for (int32_t i = 0; same && i < p->npoint; i++)
                same = p->point[i].id == q->point[i].id;
            size_t nv = (size_t)p->npoint * 6;
            double big = vmax(p->value, same ? nv : 0);
            for (size_t v = 0; same && v < nv; v++) {
                *dg = fmax(*dg, fabs(p->value[v] - q->value[v]) / big);
                (*ng)++;
            }
        }
        for (int32_t r = 0; same && r < x->nelemres; r++) {
            const gm_elemres *p = &x->elemres[r], *q = &y->elemres[r];
            same = p->nitem == q->nitem && p->ncomp == q->ncomp;
            for (int64_t i = 0; same && i < p->nitem; i++)
                same = p->eid[i] == q->eid[i];
            size_t nv = (size_t)p->nitem * p->ncomp;
            double big = vmax(p->value, same ? nv : 0);
            for (size_t v = 0; same && v < nv; v++) {
                if (isnan(p->value[v]) != isnan(q->value[v]))
                    same = 0;
                else if (!isnan(p->value[v]))
                    *de = fmax(*de, fabs(p->value[v] - q->value[v]) / big);
                (*ne)++;
            }
        }
    }
    gm_file_free(&f[0]);
    gm_file_free(&f[1]);
    return same;
}

/* gmss run of the sample through today's route (ref), the CB OP4 route
 * (cb: kpath with the row list 1-6) and, when dmig is given, the CB
 * DMIG route (the same matrices as labelled DMIG, the q-set as SPOINTs,
 * no row list: issue 17's refused case). */
static void run_routes(const gm_sample *smp, const char *kpath,
                       const char *dpath, const char *drows,
                       const char *lpath, const char *lrows,
                       const char *dmig)
{
    const char *exe = getenv("GMSS_EXE");
    if (!exe || access(exe, X_OK) != 0 || !getenv("GMSS_SOURCE_ROOT")) {
        printf("# SKIP run routes: GMSS_EXE / GMSS_SOURCE_ROOT not set\n");
        return;
    }
    char dir[600], cbkeys[4096], dmkeys[4096], cmd[2048];
    snprintf(dir, sizeof dir, "%s/run", tmpdir);
    gm_err e;
    gm_err_clear(&e);
    if (mkdir(dir, 0700) != 0 || sample_write(smp, dir, &e) != GMSS_OK) {
        CHECK(0, "run: sample written (%s)", e.msg);
        return;
    }
    snprintf(cbkeys, sizeof cbkeys,
             "spacecraft_cb_k = %s\nspacecraft_cb_m = %s\n"
             "spacecraft_cb_bset = 1-6\nspacecraft_otm_disp = %s\n"
             "spacecraft_otm_disp_rows = %s\nspacecraft_otm_force = %s\n"
             "spacecraft_otm_force_rows = %s\n",
             kpath, kpath, dpath, drows, lpath, lrows);
    snprintf(dmkeys, sizeof dmkeys,
             "spacecraft_cb_k = %s\nspacecraft_cb_m = %s\n"
             "spacecraft_otm_disp = %s\n"
             "spacecraft_otm_disp_rows = %s\nspacecraft_otm_force = %s\n"
             "spacecraft_otm_force_rows = %s\n",
             dmig, dmig, dpath, drows, lpath, lrows);
    static const char *const nm3[3] = {"ref", "cb", "dmig"};
    int nrun = dmig ? 3 : 2;
    CHECK(job_variant(dir, "ref", NULL) == 0 &&
              job_variant(dir, "cb", cbkeys) == 0 &&
              (!dmig || job_variant(dir, "dmig", dmkeys) == 0),
          "run: jobs written (today's route: punch shapes + tables; CB OP4%s)",
          dmig ? "; CB DMIG" : "");
    int rc[3] = {0, 0, 0};
    for (int k = 0; k < nrun; k++) {
        snprintf(cmd, sizeof cmd, "'%s' run %s/%s.ini --quiet >%s/%s.log 2>&1",
                 exe, dir, nm3[k], dir, nm3[k]);
        rc[k] = sh(cmd);
        CHECK(rc[k] == 0, "run: gmss run %s.ini exit %d", nm3[k], rc[k]);
        if (rc[k]) {
            snprintf(cmd, sizeof cmd, "sed 's/^/# /' %s/%s.log | tail -5",
                     dir, nm3[k]);
            sh(cmd);
        }
    }
    if (rc[0] || rc[1])
        return;
    char ha[700], hb[700], hc[700];
    snprintf(ha, sizeof ha, "%s/ref.h5", dir);
    snprintf(hb, sizeof hb, "%s/cb.h5", dir);
    snprintf(hc, sizeof hc, "%s/dmig.h5", dir);
    double dg, de;
    long ng, ne;
    int nset;
    int same = compare_h5(ha, hb, &dg, &de, &ng, &ne, &nset);
    CHECK(same, "run: the same %d bound cases, grids and elements in both "
          "outputs", nset);
    /* the punch route's shapes carry 9 digits (GM_SAMPLE_PUNCH_DIGITS) */
    CHECK(same && dg < 1e-7 && de < 1e-7,
          "run: CB route = today's route: %ld grid bounds within %.2g, %ld "
          "element bounds within %.2g of each quantity's largest",
          ng, dg, ne, de);
    if (dmig && rc[2] == 0) {
        /* DMIG* large field: %16.9E, 10 significant digits of K and M; the
           OP4 carries all 17 */
        same = compare_h5(hb, hc, &dg, &de, &ng, &ne, &nset);
        CHECK(same && dg < RUN_DMIG_FULL_TOL && de < RUN_DMIG_FULL_TOL,
              "run: CB DMIG route (free field, 17 digits; SPOINT q-set, "
              "b-set from the labels) = the CB OP4 route: %d cases, %ld grid "
              "bounds within %.2g, %ld element bounds within %.2g of each "
              "quantity's largest", nset, ng, dg, ne, de);
    }

    /* gmss verify through both routes: the exact coupled transient's
       interface acceleration peaks (6 printed digits) */
    double pk6[2][6];
    int vok = 1;
    for (int k = 0; k < 2 && vok; k++) {
        const char *nm = k ? "cb" : "ref";
        snprintf(cmd, sizeof cmd,
                 "'%s' verify %s/%s.ini --json --quiet --force >%s/%s.json "
                 "2>/dev/null",
                 exe, dir, nm, dir, nm);
        int r = sh(cmd);
        char jp[700];
        snprintf(jp, sizeof jp, "%s/%s.json", dir, nm);
        FILE *jf = fopen(jp, "r");
        static char js[1 << 20];
        size_t nread = jf ? fread(js, 1, sizeof js - 1, jf) : 0;
        if (jf)
            fclose(jf);
        js[nread] = 0;
        const char *q = strstr(js, "\"interface_accel_peak\":[");
        vok = r == 0 && q;
        for (int i = 0; vok && i < 6; i++) {
            q = strchr(q, i ? ',' : '[') + 1;
            pk6[k][i] = strtod(q, NULL);
        }
        CHECK(vok, "run: gmss verify %s.ini exit %d, interface peaks found", nm,
              r);
    }
    if (vok) {
        double d = 0;
        for (int i = 0; i < 6; i++)
            d = fmax(d, fabs(pk6[1][i] - pk6[0][i]) / fabs(pk6[0][i]));
        CHECK(d < 1e-5, "run: verify's exact coupled transient: interface "
              "acceleration peaks of the CB route = today's (T1 %.6g vs "
              "%.6g; largest difference %.2g relative, 6 digits printed)",
              pk6[1][0], pk6[0][0], d);
    }

    /* the job keys' rules (io/job.c) */
    char base[2048], k1[4096];
    snprintf(base, sizeof base,
             "spacecraft_cb_k = %s\nspacecraft_cb_m = %s\n"
             "spacecraft_cb_bset = 1-6\n", kpath, kpath);
    struct {
        const char *extra, *want;
        int status;
    } jb[] = {
        {"", "spacecraft_otm_disp: required key missing", GMSS_E_FORMAT},
        {"@spacecraft_modes = newsc_modes.pch\n",
         "spacecraft_modes: does not apply to a Craig-Bampton", GMSS_E_ARG},
        {"@spacecraft_damping = 0.02\n", "exactly one of spacecraft_table",
         GMSS_E_ARG},
        {"@spacecraft_otm_force = newsc_modes.csv\n",
         "spacecraft_otm_force and spacecraft_otm_force_rows go together",
         GMSS_E_ARG},
        {"#spacecraft_modes = newsc_modes.pch\nspacecraft_damping = 0.02\n",
         "spacecraft_damping: the spacecraft's damping comes from exactly "
         "one of spacecraft_table", GMSS_E_ARG}, /* issue 17: not CB-only */
        {"#spacecraft_cb_m = newsc_modes.csv\n",
         "spacecraft_cb_m: spacecraft_cb_k and spacecraft_cb_m go together",
         GMSS_E_ARG},
        /* session 13: the CB geometry key is for several grids only */
        {"@spacecraft_cb_geometry = newsc_modes.pch\n",
         "spacecraft_cb_geometry: applies only to a multi-point interface",
         GMSS_E_ARG},
        {"#spacecraft_cb_geometry = newsc_modes.pch\n",
         "spacecraft_cb_geometry: applies only to a Craig-Bampton",
         GMSS_E_ARG},
    };
    for (size_t t = 0; t < sizeof jb / sizeof jb[0]; t++) {
        const char *x = jb[t].extra;
        if (*x == '#') /* not a CB job: only the extra lines */
            snprintf(k1, sizeof k1, "%s", x + 1);
        else if (*x == '@') /* the complete CB keys and the extra */
            snprintf(k1, sizeof k1, "%sspacecraft_otm_disp = %s\n"
                     "spacecraft_otm_disp_rows = %s\n%s", base, dpath,
                     drows, x + 1);
        else
            snprintf(k1, sizeof k1, "%s%s", base, x);
        char jp[700];
        snprintf(jp, sizeof jp, "%s/j%zu.ini", dir, t);
        char name[32];
        snprintf(name, sizeof name, "j%zu", t);
        job_variant(dir, name, k1);
        gm_job j;
        gm_err_clear(&e);
        int s = job_load(jp, &j, &e);
        CHECK(s == jb[t].status && strstr(e.msg, jb[t].want),
              "job %zu refused (%d): %s", t, s, e.msg);
        if (s == GMSS_OK)
            job_free(&j);
    }
}

/* ---- the CB model's own truncation data (LTM_static, DTM_static) ------
 * Reference: the sample's LTM run (core/sample build_ltm: the static
 * solution u_o = -K_oo^-1 (M_oo phi_R + M_oi) e_j by dense LU on the
 * physical frame's K_oo, CBAR forces of u by sample_cbar_force; not the
 * modes), subcase j = T1..R3, file sign -(LTM_static).  The CB model's
 * LTM_static = MEF1_q X Lambda^-1 m_si of the rotated q-set's dsygvd: a
 * different algorithm on different matrices; equal because the sample's
 * 60 modes are its complete o-set. */
#define CB_STATIC_TOL 1e-9 /* of the largest static value: the LU and the
                              eigen-solution each round at ~1e-13 of the
                              static response; 1e-9 leaves room for the
                              rotated q-set's conditioning (kappa ~3e4) */
static void cb_static_checks(const gm_sample *smp, const gm_cb_spec *sp0)
{
    static const int keeps[2] = {0, 20};
    double msi60[60 * 6];
    for (int t = 0; t < 2; t++) {
        gm_cb_spec sp = *sp0;
        sp.keep_modes = keeps[t];
        gm_cb_model cm;
        gm_err e;
        gm_err_clear(&e);
        int s = gm_cb_load(&sp, &cm, &e);
        CHECK(s == GMSS_OK, "static: CB read, keep %d (%s)", keeps[t], e.msg);
        if (s)
            continue;
        const gm_modeset *m = &cm.modes.set[0];
        int S = cm.cb.S, want = keeps[t] ? keeps[t] : 60;
        CHECK(cm.S_all == 60 && S == want && m->nmode == want &&
                  m->nelemres == 1 && cm.nltm == 1 && m->elemres[0].nmode == want,
              "static: keep %d: %d of %d q-set modes kept as modes (%d in "
              "the shapes and element block)", keeps[t], S, cm.S_all,
              m->nmode);
        double dl = 0, lbig = 0, dd = 0, dbig = 0;
        int nmatch = 0;
        const gm_elemres *r = &m->elemres[0];
        size_t nrow = (size_t)r->nitem * r->ncomp;
        for (int j = 0; j < 6 && m->nelemres == 1 && cm.nltm == 1; j++) {
            const gm_resultset *rs = gm_results_find_set(&smp->sc_ltm, j + 1);
            if (!rs || rs->nelemres < 1 || rs->ngridres < 1)
                continue;
            const gm_elemres *x = &rs->elemres[0];
            for (int64_t i = 0; i < r->nitem; i++) {
                int64_t ix = -1;
                for (int64_t q = 0; q < x->nitem && ix < 0; q++)
                    if (x->eid[q] == r->eid[i])
                        ix = q;
                for (int32_t c = 0; c < r->ncomp && ix >= 0; c++) {
                    int32_t cx = -1;
                    for (int32_t q = 0; q < x->ncomp && cx < 0; q++)
                        if (!strcmp(x->comp[q], r->comp[c]))
                            cx = q;
                    if (cx < 0)
                        continue;
                    double ref = -gm_elemres_at(x, (size_t)ix * x->ncomp + cx);
                    double v = cm.ltm_static[0][(size_t)i * r->ncomp + c +
                                                nrow * j];
                    dl = fmax(dl, fabs(v - ref));
                    lbig = fmax(lbig, fabs(ref));
                    nmatch++;
                }
            }
            const gm_gridres *g = &rs->gridres[0];
            for (int32_t q = 0; q < g->npoint; q++) {
                int32_t pt = gm_modeset_point_index(m, g->point[q].id);
                for (int c = 0; c < 6 && pt >= 0; c++) {
                    double ref = -g->value[(size_t)q * 6 + c];
                    double v = cm.dtm_static[((size_t)pt * 6 + c) * 6 + j];
                    dd = fmax(dd, fabs(v - ref));
                    dbig = fmax(dbig, fabs(ref));
                }
            }
        }
        CHECK(nmatch == 6 * (int)nrow && dl < CB_STATIC_TOL * lbig,
              "static: keep %d: LTM_static of the CB matrices = the sample's "
              "LTM run (LU of the physical K_oo): %d values, largest "
              "difference %.3g of %.6g N", keeps[t], nmatch, dl, lbig);
        CHECK(dbig > 0 && dd < CB_STATIC_TOL * dbig,
              "static: keep %d: DTM_static = the LTM run's displacements: "
              "%.3g of %.3g m", keeps[t], dd, dbig);
        if (t == 0)
            memcpy(msi60, cm.cb.m_si, sizeof msi60);
        double dm = 0;
        for (int i = 0; i < 6 && t == 1; i++)
            for (int k = 0; k < S; k++)
                dm = fmax(dm, fabs(cm.cb.m_si[k + (size_t)S * i] -
                                   msi60[k + (size_t)60 * i]));
        if (t == 1)
            CHECK(dm == 0 && cm.cb.effmass_frac[0] < 1 - 1e-6,
                  "static: keep 20: m_si = the first 20 rows of the full set "
                  "(difference %.3g), effective mass T1 %.6f of M_bb", dm,
                  cm.cb.effmass_frac[0]);
        gm_cb_model_free(&cm);
    }
}

/* gmss run of the sample with truncation on: the modes route with the
 * lowest 20 modes (8-byte OP2 with geometry: phi_R from the geometry) and
 * the sample's LTM run (8-byte OP2: LTM_static and DTM_static) against the
 * CB route keeping 20 of its 60 modes (spacecraft_cb_keep_modes = 20: the
 * truncation data from the CB matrices, no LTM run). */
#define CB_TRUNC_RUN_TOL 1e-8 /* of each quantity's largest bound: both
                                 files carry 16 digits; the two static
                                 solutions agree to 2e-13 (above) */
static void run_trunc_routes(const gm_sample *smp, const char *kpath,
                             const char *dpath, const char *drows,
                             const char *lpath, const char *lrows,
                             const char *const atm[4])
{
    const char *exe = getenv("GMSS_EXE");
    if (!exe || access(exe, X_OK) != 0 || !getenv("GMSS_SOURCE_ROOT")) {
        printf("# SKIP truncation routes: GMSS_EXE / GMSS_SOURCE_ROOT not "
               "set\n");
        return;
    }
    char dir[600], keys[3][4096], cmd[2048], path[800];
    snprintf(dir, sizeof dir, "%s/trunc", tmpdir);
    gm_err e;
    gm_err_clear(&e);
    if (mkdir(dir, 0700) != 0 || sample_write(smp, dir, &e) != GMSS_OK) {
        CHECK(0, "trunc: sample written (%s)", e.msg);
        return;
    }
    /* the modes 1..20 and the LTM run with the frame's geometry */
    gm_grid g[GM_SAMPLE_SC_NODES];
    memset(g, 0, sizeof g);
    for (int k = 0; k < GM_SAMPLE_SC_NODES; k++) {
        g[k].id = k == 0 ? GM_SAMPLE_LV_GRID0 + smp->lv_iface_node
                         : GM_SAMPLE_SC_GRID0 + k - 1;
        memcpy(g[k].x, smp->sc_xyz[k], sizeof g[k].x);
    }
    gm_modeset ms = smp->sc_modes;
    gm_elemres er[4];
    int nkeep = 20, okw = ms.nelemres <= 4;
    for (int32_t b = 0; okw && b < ms.nelemres; b++) {
        er[b] = ms.elemres[b];
        er[b].nmode = nkeep;
    }
    ms.elemres = er;
    ms.nmode = nkeep;
    gm_op2_write_opts o;
    op2_write_opts_default(&o);
    o.word_bytes = 8;
    o.force = 1;
    snprintf(path, sizeof path, "%s/newsc_20.op2", dir);
    okw = okw && op2_write_modesets(path, &ms, 1, g, GM_SAMPLE_SC_NODES, &o,
                                    &e) == GMSS_OK;
    gm_results r = smp->sc_ltm;
    r.grid = g;
    r.ngrid = GM_SAMPLE_SC_NODES;
    snprintf(path, sizeof path, "%s/ltm.op2", dir);
    okw = okw && op2_write_results(path, &r, &o, &e) == GMSS_OK;
    CHECK(okw, "trunc: modes 1..20 and the LTM run written as 8-byte OP2 "
          "(%s)", e.msg);
    if (!okw)
        return;
    snprintf(keys[0], sizeof keys[0],
             "spacecraft_modes = newsc_20.op2\nspacecraft_rigid_mass = "
             "newsc_rigid_mass.csv\nspacecraft_ltm = ltm.op2\n");
    snprintf(keys[1], sizeof keys[1],
             "spacecraft_cb_k = %s\nspacecraft_cb_m = %s\n"
             "spacecraft_cb_bset = 1-6\nspacecraft_otm_disp = %s\n"
             "spacecraft_otm_disp_rows = %s\nspacecraft_otm_force = %s\n"
             "spacecraft_otm_force_rows = %s\nspacecraft_cb_keep_modes = 20\n",
             kpath, kpath, dpath, drows, lpath, lrows);
    /* the same with the output DOFs split into MUG1 and ATM: phi_R of
       the ATM-only grids from its b-set columns */
    snprintf(keys[2], sizeof keys[2],
             "spacecraft_cb_k = %s\nspacecraft_cb_m = %s\n"
             "spacecraft_cb_bset = 1-6\nspacecraft_otm_disp = %s\n"
             "spacecraft_otm_disp_rows = %s\nspacecraft_otm_accel = %s\n"
             "spacecraft_otm_accel_rows = %s\nspacecraft_otm_force = %s\n"
             "spacecraft_otm_force_rows = %s\nspacecraft_cb_keep_modes = 20\n",
             kpath, kpath, atm[0], atm[1], atm[2], atm[3], lpath, lrows);
    static const char *const nm[3] = {"mref", "mcb", "matm"};
    int rc[3];
    static char js[3][1 << 20];
    for (int k = 0; k < 3; k++) {
        CHECK(job_variant_t(dir, nm[k], keys[k], 1) == 0, "trunc: job %s "
              "written", nm[k]);
        snprintf(cmd, sizeof cmd, "'%s' run %s/%s.ini --json --quiet "
                 ">%s/%s.json 2>%s/%s.log", exe, dir, nm[k], dir, nm[k], dir,
                 nm[k]);
        rc[k] = sh(cmd);
        CHECK(rc[k] == 0, "trunc: gmss run %s.ini exit %d", nm[k], rc[k]);
        snprintf(path, sizeof path, "%s/%s.json", dir, nm[k]);
        FILE *jf = fopen(path, "r");
        size_t nread = jf ? fread(js[k], 1, sizeof js[k] - 1, jf) : 0;
        if (jf)
            fclose(jf);
        js[k][nread] = 0;
        if (rc[k]) {
            snprintf(cmd, sizeof cmd, "sed 's/^/# /' %s/%s.log | tail -5",
                     dir, nm[k]);
            sh(cmd);
        }
    }
    if (rc[0] || rc[1] || rc[2])
        return;
    CHECK(strstr(js[0], "\"ltm_static\":\"") &&
              strstr(js[0], "ltm.op2\",\"ltm_subcases\":[1,2,3,4,5,6]") &&
              strstr(js[1], "\"ltm_static\":\"Craig-Bampton\",\"ltm_subcases\":[]") &&
              strstr(js[0], "\"dtm_static\":true") &&
              strstr(js[1], "\"dtm_static\":true") &&
              strstr(js[1], "\"q_set_modes\":60"),
          "trunc: truncation_data: LTM_static and DTM_static from ltm.op2 / "
          "from the Craig-Bampton matrices (60 q-set modes)");
    /* the first case's member-load correction, both routes */
    double tl[2];
    for (int k = 0; k < 2; k++) {
        const char *q = strstr(js[k], "\"trunc_load_max\":");
        tl[k] = q ? strtod(q + 17, NULL) : NAN;
    }
    CHECK(tl[0] > 1e3 && fabs(tl[1] - tl[0]) <= 1e-6 * tl[0],
          "trunc: first case's member-load correction %.9g N (LTM run) vs "
          "%.9g N (CB, 20 of 60 modes kept)", tl[0], tl[1]);
    char ha[700], hb[700];
    snprintf(ha, sizeof ha, "%s/mref.h5", dir);
    snprintf(hb, sizeof hb, "%s/mcb.h5", dir);
    double dg, de;
    long ng, ne;
    int nset;
    int same = compare_h5(ha, hb, &dg, &de, &ng, &ne, &nset);
    CHECK(same && dg < CB_TRUNC_RUN_TOL && de < CB_TRUNC_RUN_TOL,
          "trunc: CB route keeping 20 modes = the modes route with 20 modes "
          "and the LTM run, truncation on: %d cases, %ld grid bounds within "
          "%.2g, %ld element bounds within %.2g of each quantity's largest",
          nset, ng, dg, ne, de);
    snprintf(hb, sizeof hb, "%s/matm.h5", dir);
    same = compare_h5(ha, hb, &dg, &de, &ng, &ne, &nset);
    CHECK(same && dg < CB_TRUNC_RUN_TOL && de < CB_TRUNC_RUN_TOL,
          "trunc: CB with MUG1 (116, 301..305) + ATM (304..310), 20 of 60 "
          "modes = the modes route, truncation on (absolute accelerations "
          "with phi_R from the ATM's b-set columns): %d cases, %ld grid "
          "bounds within %.2g, %ld element bounds within %.2g",
          nset, ng, dg, ne, de);
}

/* gmss run of the sample's CB model with its output DOFs split between a
 * displacement OTM (grids 116, 301..305) and an acceleration OTM (pyYeti
 * ATM, grids 304..310; 304 and 305 in both): the same bounds as the run
 * with every grid in the displacement OTM (run_routes' cb.h5, itself =
 * the modes route), after run_routes. */
#define CB_ATM_RUN_TOL 1e-12 /* the same rows, the same arithmetic up to
                                the dgemm blocks' row positions */
static void run_atm_route(const char *kpath, const char *dpath,
                          const char *drows, const char *apath,
                          const char *arows, const char *lpath,
                          const char *lrows)
{
    const char *exe = getenv("GMSS_EXE");
    if (!exe || access(exe, X_OK) != 0 || !getenv("GMSS_SOURCE_ROOT")) {
        printf("# SKIP ATM route: GMSS_EXE / GMSS_SOURCE_ROOT not set\n");
        return;
    }
    char dir[600], keys[4096], cmd[2048], path[800];
    snprintf(dir, sizeof dir, "%s/run", tmpdir);
    snprintf(keys, sizeof keys,
             "spacecraft_cb_k = %s\nspacecraft_cb_m = %s\n"
             "spacecraft_cb_bset = 1-6\nspacecraft_otm_disp = %s\n"
             "spacecraft_otm_disp_rows = %s\nspacecraft_otm_accel = %s\n"
             "spacecraft_otm_accel_rows = %s\nspacecraft_otm_force = %s\n"
             "spacecraft_otm_force_rows = %s\n",
             kpath, kpath, dpath, drows, apath, arows, lpath, lrows);
    CHECK(job_variant(dir, "atm", keys) == 0, "atm: job written");
    snprintf(cmd, sizeof cmd, "'%s' run %s/atm.ini --json --quiet "
             ">%s/atm.json 2>%s/atm.log", exe, dir, dir, dir);
    int rc = sh(cmd);
    CHECK(rc == 0, "atm: gmss run atm.ini exit %d", rc);
    if (rc) {
        snprintf(cmd, sizeof cmd, "sed 's/^/# /' %s/atm.log | tail -5", dir);
        sh(cmd);
        return;
    }
    static char js[1 << 20];
    snprintf(path, sizeof path, "%s/atm.json", dir);
    FILE *jf = fopen(path, "r");
    size_t nread = jf ? fread(js, 1, sizeof js - 1, jf) : 0;
    if (jf)
        fclose(jf);
    js[nread] = 0;
    CHECK(strstr(js, "\"accel_otm_rows\":42,\"accel_otm_new_rows\":30"),
          "atm: summary: 42 ATM rows, 30 of them new points' (grids "
          "306..310)");
    char ha[700], hb[700];
    snprintf(ha, sizeof ha, "%s/cb.h5", dir);
    snprintf(hb, sizeof hb, "%s/atm.h5", dir);
    double dg, de;
    long ng, ne;
    int nset;
    int same = compare_h5(ha, hb, &dg, &de, &ng, &ne, &nset);
    CHECK(same && dg < CB_ATM_RUN_TOL && de < CB_ATM_RUN_TOL,
          "atm: DTM (6 grids) + ATM (7 grids, 2 shared) = the DTM of all 11 "
          "grids: %d cases, %ld grid bounds within %.2g, %ld element bounds "
          "within %.2g", nset, ng, dg, ne, de);
}

/* ---- the sample's new spacecraft as CB OP4 ---------------------------- */

/* a random orthogonal S x S (Gram-Schmidt of a fixed pseudo-random
 * matrix) */
static void rotation(int S, double *Q)
{
    unsigned long x = 12345;
    for (int k = 0; k < S * S; k++) {
        x = x * 6364136223846793005UL + 1442695040888963407UL;
        Q[k] = (double)(x >> 11) / 9007199254740992.0 - 0.5;
    }
    for (int j = 0; j < S; j++) {
        for (int i = 0; i < j; i++) {
            double d = 0;
            for (int r = 0; r < S; r++)
                d += Q[r + S * i] * Q[r + S * j];
            for (int r = 0; r < S; r++)
                Q[r + S * j] -= d * Q[r + S * i];
        }
        double nn = 0;
        for (int r = 0; r < S; r++)
            nn += Q[r + S * j] * Q[r + S * j];
        nn = sqrt(nn);
        for (int r = 0; r < S; r++)
            Q[r + S * j] /= nn;
    }
}

/* C = A^T B (A: n x p, B: n x q, column-major) */
static void atb(int n, int p, int q, const double *A, const double *B,
                double *C)
{
    for (int j = 0; j < q; j++)
        for (int i = 0; i < p; i++) {
            double a = 0;
            for (int r = 0; r < n; r++)
                a += A[r + (size_t)n * i] * B[r + (size_t)n * j];
            C[i + (size_t)p * j] = a;
        }
}

static double col_of(const gm_table *t, int row, const char *name)
{
    for (int c = 0; c < t->ncol; c++)
        if (strcmp(t->colname[c], name) == 0)
            return t->data[(size_t)row * t->ncol + c];
    return NAN;
}

static void test_sample(void)
{
    gm_sample smp;
    gm_err e;
    gm_err_clear(&e);
    if (sample_build(NULL, &smp, &e)) {
        CHECK(0, "sample built: %s", e.msg);
        return;
    }
    const gm_cantilever *ct = &smp.sc_cant;
    const gm_stick *sc = &smp.newsc;
    int n = sc->ndof, S = ct->nmode, no = ct->no;
    CHECK(n == 66 && S == 60 && no == 60, "sample: 66 DOFs, 60 modes");
    double *T = calloc((size_t)n * n, sizeof *T);
    double *T2 = calloc((size_t)n * n, sizeof *T2);
    double *Q = calloc((size_t)S * S, sizeof *Q);
    double *W = calloc((size_t)n * n, sizeof *W);
    double *KA = calloc((size_t)n * n, sizeof *KA);
    double *MA = calloc((size_t)n * n, sizeof *MA);
    /* T: columns [b 0..5; q 6..65], rows physical DOFs (node-major) */
    for (int i = 0; i < 6; i++) {
        T[i + (size_t)n * i] = 1;
        for (int r = 0; r < no; r++)
            T[ct->idof_o[r] + (size_t)n * i] = ct->phi_R[r + (size_t)no * i];
    }
    for (int k = 0; k < S; k++)
        for (int r = 0; r < no; r++)
            T[ct->idof_o[r] + (size_t)n * (6 + k)] = ct->phi[r + (size_t)no * k];
    rotation(S, Q);
    memcpy(T2, T, (size_t)n * 6 * sizeof *T2);
    for (int j = 0; j < S; j++)
        for (int r = 0; r < n; r++) {
            double a = 0;
            for (int k = 0; k < S; k++)
                a += T[r + (size_t)n * (6 + k)] * Q[k + (size_t)S * j];
            T2[r + (size_t)n * (6 + j)] = a;
        }
    /* KAA = T2' K T2, MAA = T2' M T2 (then symmetrised: the product's
       rounding leaves ~1e-16 asymmetry, which NASTRAN never writes) */
    for (int pass = 0; pass < 2; pass++) {
        const double *A = pass ? sc->M : sc->K;
        double *out = pass ? MA : KA;
        for (int j = 0; j < n; j++)
            for (int r = 0; r < n; r++) {
                double a = 0;
                for (int k = 0; k < n; k++)
                    a += A[r + (size_t)n * k] * T2[k + (size_t)n * j];
                W[r + (size_t)n * j] = a;
            }
        atb(n, n, n, T2, W, out);
        for (int j = 0; j < n; j++)
            for (int r = j + 1; r < n; r++) {
                double v = 0.5 * (out[r + (size_t)n * j] + out[j + (size_t)n * r]);
                out[r + (size_t)n * j] = out[j + (size_t)n * r] = v;
            }
    }
    /* CB form: the K_bq terms are rounding; NASTRAN writes exact zeros */
    for (int i = 0; i < 6; i++)
        for (int j = 6; j < n; j++)
            KA[i + (size_t)n * j] = KA[j + (size_t)n * i] = 0;
    /* MEF1: CBAR forces of each column of T2 */
    int ne = GM_SAMPLE_SC_ELEMS, pl = ne * 8;
    double *LT = calloc((size_t)pl * n, sizeof *LT);
    for (int j = 0; j < n; j++)
        for (int el = 0; el < ne; el++) {
            const gm_sample_elem *se = &smp.sc_elem[el];
            double ue[12], f[8];
            for (int q = 0; q < 6; q++) {
                ue[q] = T2[se->a * 6 + q + (size_t)n * j];
                ue[6 + q] = T2[se->b * 6 + q + (size_t)n * j];
            }
            sample_cbar_force(se, ue, f);
            for (int q = 0; q < 8; q++)
                LT[el * 8 + q + (size_t)pl * j] = f[q];
        }
    fx_op4_opts o = {1, 0, 0, 2, FX_OP4_DENSE};
    fx_op4_matrix mk[2] = {{"KAA", n, n, 6, KA}, {"MAA", n, n, 6, MA}};
    fx_op4_matrix md = {"MUG1", n, n, 2, T2};
    fx_op4_matrix ml = {"MEF1", pl, n, 2, LT};
    char pk[512], pd[512], pl_[512], rd[512], rl[512];
    path_in(pk, sizeof pk, "sc_cb.op4");
    path_in(pd, sizeof pd, "sc_mug1.op4");
    path_in(pl_, sizeof pl_, "sc_mef1.op4");
    CHECK(fx_op4_write(pk, mk, 2, &o) == 0 && fx_op4_write(pd, &md, 1, &o) == 0 &&
              fx_op4_write(pl_, &ml, 1, &o) == 0,
          "sample: KAA, MAA (one file), MUG1, MEF1 written as binary OP4");
    /* the same KAA, MAA as labelled DMIG* (punch bulk data, symmetric
       form 6, upper triangle by column, as EXTSEOUT writes them): the
       b-set at the interface grid T1..R3, the q-set as SPOINTs
       1995001.. (component 0) */
    char pdm[512], pdf[512];
    path_in(pdm, sizeof pdm, "sc_cb_dmig.pch");
    path_in(pdf, sizeof pdf, "sc_cb_dmigf.pch");
    {
        size_t cap = (size_t)n * (n + 1) / 2;
        int *lab = calloc((size_t)8 * cap, sizeof *lab);
        double *va = calloc(2 * cap, sizeof *va);
        int ig = GM_SAMPLE_LV_GRID0 + smp.lv_iface_node, nt[2] = {0, 0};
        for (int pass = 0; pass < 2; pass++) {
            const double *A = pass ? MA : KA;
            int *gj = lab + (size_t)4 * cap * pass, *cj = gj + cap,
                *gi = cj + cap, *ci = gi + cap;
            double *a = va + cap * pass;
            for (int j = 0; j < n; j++)
                for (int r = 0; r <= j; r++) {
                    double v = A[r + (size_t)n * j];
                    if (v == 0 && r != j)
                        continue;
                    int t = nt[pass]++;
                    gj[t] = j < 6 ? ig : 1995001 + j - 6;
                    cj[t] = j < 6 ? j + 1 : 0;
                    gi[t] = r < 6 ? ig : 1995001 + r - 6;
                    ci[t] = r < 6 ? r + 1 : 0;
                    a[t] = v;
                }
        }
        fx_dmig dm[2], df[2];
        for (int pass = 0; pass < 2; pass++) {
            int *gj = lab + (size_t)4 * cap * pass;
            fx_dmig d = {pass ? "MAA" : "KAA", 6, 2, FX_DMIG_LARGE, nt[pass],
                         gj, gj + cap, gj + 2 * cap, gj + 3 * cap,
                         va + cap * pass};
            dm[pass] = df[pass] = d;
            df[pass].field = FX_DMIG_FREE; /* %.17G: every digit */
        }
        CHECK(ig < 1995001 && fx_punch_write(pdm, NULL, 0, dm, 2) == 0 &&
                  fx_punch_write(pdf, NULL, 0, df, 2) == 0,
              "sample: KAA, MAA written as DMIG* (10 digits) and free-field "
              "DMIG (17 digits) (%d, %d terms; b-set grid %d, q-set SPOINTs "
              "1995001-%d)", nt[0], nt[1], ig, 1995000 + S);
        free(lab);
        free(va);
    }
    /* labels */
    path_in(rd, sizeof rd, "sc_mug1.csv");
    path_in(rl, sizeof rl, "sc_mef1.csv");
    FILE *f = fopen(rd, "w");
    fprintf(f, "grid,component\n");
    for (int r = 0; r < n; r++)
        fprintf(f, "%d,%d\n",
                r / 6 == 0 ? GM_SAMPLE_LV_GRID0 + smp.lv_iface_node
                           : GM_SAMPLE_SC_GRID0 - 1 + r / 6,
                r % 6 + 1);
    fclose(f);
    static const char *const cn[8] = {"BM1A", "BM2A", "BM1B", "BM2B",
                                      "TS1",  "TS2",  "AF",   "TRQ"};
    f = fopen(rl, "w");
    fprintf(f, "element,type,component\n");
    for (int r = 0; r < pl; r++)
        fprintf(f, "%d,CBAR,%s\n", smp.sc_elem[r / 8].eid, cn[r % 8]);
    fclose(f);
    /* the output DOFs split: a displacement OTM of nodes 0..5 (grids 116,
       301..305) and an acceleration OTM of nodes 4..10 (304..310) */
    char pds[512], rds[512], pat[512], rat[512], pab[512];
    path_in(pds, sizeof pds, "sc_mug1_part.op4");
    path_in(rds, sizeof rds, "sc_mug1_part.csv");
    path_in(pat, sizeof pat, "sc_atm.op4");
    path_in(rat, sizeof rat, "sc_atm.csv");
    path_in(pab, sizeof pab, "sc_atm_bad.op4");
    {
        int nd = 36, na = n - 24;
        double *Dp = calloc((size_t)nd * n, sizeof *Dp);
        double *Ap = calloc((size_t)na * n, sizeof *Ap);
        for (int j = 0; j < n; j++) {
            for (int r = 0; r < nd; r++)
                Dp[r + (size_t)nd * j] = T2[r + (size_t)n * j];
            for (int r = 0; r < na; r++)
                Ap[r + (size_t)na * j] = T2[24 + r + (size_t)n * j];
        }
        fx_op4_matrix mdp = {"MUG1", nd, n, 2, Dp};
        fx_op4_matrix map_ = {"ATM", na, n, 2, Ap};
        int okw = fx_op4_write(pds, &mdp, 1, &o) == 0 &&
                  fx_op4_write(pat, &map_, 1, &o) == 0;
        Ap[5 + (size_t)na * 20] += 1e-3; /* row 6: grid 304 R3 (shared) */
        okw = okw && fx_op4_write(pab, &map_, 1, &o) == 0;
        FILE *g1 = fopen(rds, "w"), *g2 = fopen(rat, "w");
        if (g1 && g2) {
            fprintf(g1, "grid,component\n");
            fprintf(g2, "grid,component\n");
            for (int r = 0; r < n; r++) {
                int gid = r / 6 == 0 ? GM_SAMPLE_LV_GRID0 + smp.lv_iface_node
                                     : GM_SAMPLE_SC_GRID0 - 1 + r / 6;
                if (r < nd)
                    fprintf(g1, "%d,%d\n", gid, r % 6 + 1);
                if (r >= 24)
                    fprintf(g2, "%d,%d\n", gid, r % 6 + 1);
            }
        }
        okw = okw && g1 && g2;
        if (g1)
            fclose(g1);
        if (g2)
            fclose(g2);
        CHECK(okw, "sample: a 36-row MUG1 and a 42-row ATM written");
        free(Dp);
        free(Ap);
    }

    gm_cb_spec sp;
    memset(&sp, 0, sizeof sp);
    sp.k_path = pk;
    sp.m_path = pk;
    sp.bset = "1-6";
    sp.dtm_path = pd;
    sp.dtm_rows = rd;
    sp.ltm_path = pl_;
    sp.ltm_rows = rl;
    gm_cb_model cm;
    gm_err_clear(&e);
    int s = gm_cb_load(&sp, &cm, &e);
    CHECK(s == GMSS_OK, "sample: CB OP4 route read (%s)", e.msg);
    if (!s) {
        const gm_cb *c = &cm.cb;
        CHECK(c->S == 60 && !c->q_modal && !cm.labelled,
              "sample: 60 modes, the rotated q-set not modal (M_qq dev "
              "%.3g)", c->mqq_dev);
        /* the sample's tables (dsygvd on the physical K_oo, M_oo) */
        const gm_table *tab = &smp.sc_modes_tab;
        double df = 0, dm = 0, mbig = 0;
        static const char *const mc[6] = {"m_T1", "m_T2", "m_T3",
                                          "m_R1", "m_R2", "m_R3"};
        int sgn[60];
        for (int k = 0; k < S; k++) {
            double fr = col_of(tab, k, "freq_hz");
            df = fmax(df, fabs(c->omega[k] / TWO_PI_ / fr - 1));
            /* sign of the mode against the sample's (largest m_si) */
            int ib = 0;
            for (int i = 1; i < 6; i++)
                if (fabs(col_of(tab, k, mc[i])) > fabs(col_of(tab, k, mc[ib])))
                    ib = i;
            sgn[k] = (c->m_si[k + S * ib] < 0) == (col_of(tab, k, mc[ib]) < 0)
                         ? 1
                         : -1;
            for (int i = 0; i < 6; i++) {
                double w = col_of(tab, k, mc[i]);
                dm = fmax(dm, fabs(sgn[k] * c->m_si[k + S * i] - w));
                mbig = fmax(mbig, fabs(w));
            }
        }
        CHECK(df < 1e-10, "sample: 60 frequencies = the sample's table "
              "within 1e-10 (largest %.3g)", df);
        CHECK(dm < 1e-9 * mbig, "sample: m_si = the table's within 1e-9 of "
              "the largest (%.3g)", dm / mbig);
        double dM = 0, Mbig = 0;
        for (int i = 0; i < 6; i++)
            for (int j = 0; j < 6; j++) {
                double w = smp.sc_mass.data[i * smp.sc_mass.ncol + j];
                dM = fmax(dM, fabs(c->M_bb[i + 6 * j] - w));
                Mbig = fmax(Mbig, fabs(w));
            }
        CHECK(dM < 1e-12 * Mbig, "sample: M_ii = M_bb = the sample's rigid "
              "mass (%.3g relative)", dM / Mbig);
        double mass = c->M_bb[0];
        CHECK_REL(c->effmass_frac[0], 1.0, 1e-10,
                  "sample: complete q-set: effective mass T1 = 100%% of %.6g",
                  mass);
        /* shapes and forces per mode vs the sample's modes */
        const gm_modeset *ms = &cm.modes.set[0], *ref = &smp.sc_modes;
        double ds = 0, sbig = 0, dfc = 0, fbig = 0;
        int pts = ms->npoint == ref->npoint;
        for (int p = 0; pts && p < ms->npoint; p++)
            pts = ms->point[p].id == ref->point[p].id;
        CHECK(pts, "sample: the DTM's 11 grids = the modes' points");
        const gm_elemres *er = ms->nelemres == 1 ? &ms->elemres[0] : NULL;
        const gm_elemres *rr = &ref->elemres[0];
        CHECK(er && er->nitem == rr->nitem && er->ncomp == 8 &&
                  er->etype_code == 34 && strcmp(er->comp[6], "AF") == 0,
              "sample: one CBAR block of 10 elements x 8 components");
        for (int k = 0; pts && k < S; k++) {
            for (int j = 0; j < ms->npoint * 6; j++) {
                double w = ref->shape[(size_t)k * ref->npoint * 6 + j];
                ds = fmax(ds, fabs(sgn[k] * ms->shape[(size_t)k * ms->npoint * 6 + j] - w));
                sbig = fmax(sbig, fabs(w));
            }
            for (int j = 0; er && j < rr->nitem * 8; j++) {
                double w = rr->value[(size_t)k * rr->nitem * 8 + j];
                dfc = fmax(dfc, fabs(sgn[k] * er->value[(size_t)k * er->nitem * 8 + j] - w));
                fbig = fmax(fbig, fabs(w));
            }
        }
        CHECK(ds < 1e-9 * sbig, "sample: shapes DTM_q X = the sample's "
              "modes (%.3g relative)", ds / sbig);
        CHECK(dfc < 1e-9 * fbig, "sample: modal CBAR forces MEF1_q X = the "
              "sample's (%.3g relative)", dfc / fbig);
        CHECK(cm.ltm_b_rel < 1e-9, "sample: MEF1_b (rigid motion) loads "
              "nothing: %.3g", cm.ltm_b_rel);
        /* phi_R at the points: the interface grid identity, a deck grid
           the geometric rigid motion (T1 row of R3: -dy) */
        int nd = 1;
        for (int q = 2; q < GM_SAMPLE_SC_NODES; q++)
            if (fabs(smp.sc_xyz[q][1]) > fabs(smp.sc_xyz[nd][1]))
                nd = q;
        int p5 = gm_modeset_point_index(ms, GM_SAMPLE_SC_GRID0 - 1 + nd);
        double dy = smp.sc_xyz[nd][1] - smp.sc_xyz[0][1];
        CHECK(p5 >= 0 && fabs(dy) > 0.1, "sample: grid %d (dy %.3g) in the "
              "shapes", GM_SAMPLE_SC_GRID0 - 1 + nd, dy);
        if (p5 >= 0)
            CHECK_REL(cm.phi_R_pt[((size_t)p5 * 6 + 0) * 6 + 5], -dy, 1e-9,
                      "sample: phi_R(%d T1, R3) = -dy (rigid motion)",
                      GM_SAMPLE_SC_GRID0 - 1 + nd);
        double kappa = c->lambda[S - 1] / c->lambda[0];
        /* the DMIG route read directly: b-set from the labels, the same
           frequencies to its 10 digits */
        gm_cb_spec sd = sp;
        sd.k_path = sd.m_path = pdm;
        sd.bset = NULL;
        gm_cb_model cd;
        gm_err_clear(&e);
        int sdm = gm_cb_load(&sd, &cd, &e);
        CHECK(sdm == GMSS_OK, "sample: CB DMIG route read (%s)", e.msg);
        if (!sdm) {
            double dw = 0;
            for (int k = 0; k < S && cd.cb.S == S; k++)
                dw = fmax(dw, fabs(cd.cb.omega[k] / c->omega[k] - 1));
            CHECK(cd.labelled && cd.cb.nb == 6 && cd.cb.S == S &&
                      cd.b_grid[0] == GM_SAMPLE_LV_GRID0 + smp.lv_iface_node &&
                      cd.b_comp[5] == 6 &&
                      dw < RUN_DMIG_SLOPE * RUN_DMIG_DIGIT * kappa,
                  "sample: DMIG: b-set grid %d T1..R3 from the labels, %d "
                  "q-set SPOINTs, frequencies = the OP4 route's within %.2g",
                  cd.b_grid[0], cd.cb.nq, dw);
            gm_cb_model_free(&cd);
        }
        gm_cb_model_free(&cm);
        cb_static_checks(&smp, &sp);
        {
            /* single-precision OTMs of a modal q-set (T's own columns:
               K_qq = diag, M_qq = I exactly, as NASTRAN writes a modal
               q-set): the modal part is the file's floats moved, no
               product, so the shapes and CBAR values stay floats
               (shape32, value32) and equal the file's exactly */
            double *K1 = calloc((size_t)n * n, sizeof *K1);
            double *M1 = calloc((size_t)n * n, sizeof *M1);
            for (int pass = 0; pass < 2; pass++) {
                const double *Aq = pass ? sc->M : sc->K;
                double *o1 = pass ? M1 : K1;
                for (int j = 0; j < n; j++)
                    for (int r = 0; r < n; r++) {
                        double a = 0;
                        for (int k = 0; k < n; k++)
                            a += Aq[r + (size_t)n * k] * T[k + (size_t)n * j];
                        W[r + (size_t)n * j] = a;
                    }
                atb(n, n, n, T, W, o1);
            }
            for (int j = 0; j < n; j++) /* symmetric M_bq */
                for (int r = j + 1; r < n; r++) {
                    double v = 0.5 * (M1[r + (size_t)n * j] + M1[j + (size_t)n * r]);
                    M1[r + (size_t)n * j] = M1[j + (size_t)n * r] = v;
                }
            for (int j = 0; j < n; j++) /* exact zeros, M_qq = I */
                for (int r = 0; r < n; r++) {
                    if (r != j || r < 6)
                        K1[r + (size_t)n * j] = 0;
                    if (r >= 6 && j >= 6)
                        M1[r + (size_t)n * j] = r == j;
                }
            double *LT1 = calloc((size_t)pl * n, sizeof *LT1);
            for (int j = 0; j < n; j++)
                for (int el = 0; el < ne; el++) {
                    const gm_sample_elem *se = &smp.sc_elem[el];
                    double ue[12], f8[8];
                    for (int q = 0; q < 6; q++) {
                        ue[q] = T[se->a * 6 + q + (size_t)n * j];
                        ue[6 + q] = T[se->b * 6 + q + (size_t)n * j];
                    }
                    sample_cbar_force(se, ue, f8);
                    for (int q = 0; q < 8; q++)
                        LT1[el * 8 + q + (size_t)pl * j] = f8[q];
                }
            fx_op4_opts o1 = {1, 0, 0, 1, FX_OP4_DENSE}; /* RS */
            fx_op4_matrix mk1[2] = {{"KAA", n, n, 6, K1}, {"MAA", n, n, 6, M1}};
            fx_op4_matrix md1 = {"MUG1", n, n, 2, T};
            fx_op4_matrix ml1 = {"MEF1", pl, n, 2, LT1};
            char pk1[512], pd1[512], pl1[512];
            path_in(pk1, sizeof pk1, "sc_cb_modal.op4");
            path_in(pd1, sizeof pd1, "sc_mug1_rs.op4");
            path_in(pl1, sizeof pl1, "sc_mef1_rs.op4");
            int okw = fx_op4_write(pk1, mk1, 2, &o) == 0 &&
                      fx_op4_write(pd1, &md1, 1, &o1) == 0 &&
                      fx_op4_write(pl1, &ml1, 1, &o1) == 0;
            gm_cb_spec s1 = sp;
            s1.k_path = s1.m_path = pk1;
            s1.dtm_path = pd1;
            s1.ltm_path = pl1;
            gm_cb_model c1;
            gm_err_clear(&e);
            int st1 = okw ? gm_cb_load(&s1, &c1, &e) : -1;
            CHECK(st1 == GMSS_OK, "float: modal CB with single-precision "
                  "MUG1 / MEF1 read (%s)", e.msg);
            if (!st1) {
                const gm_modeset *a = &c1.modes.set[0];
                const gm_elemres *r1 = a->nelemres ? &a->elemres[0] : NULL;
                int exact = c1.cb.q_modal && a->shape32 && !a->shape &&
                            r1 && r1->value32 && !r1->value &&
                            a->npoint * 6 == n && r1->nitem * r1->ncomp == pl;
                for (int k = 0; exact && k < c1.cb.S; k++)
                    for (int r = 0; exact && r < n; r++)
                        exact = a->shape32[(size_t)k * n + r] ==
                                (float)T[r + (size_t)n * (6 + k)];
                for (int k = 0; exact && k < c1.cb.S; k++)
                    for (int r = 0; exact && r < pl; r++)
                        exact = r1->value32[(size_t)k * pl + r] ==
                                (float)LT1[r + (size_t)pl * (6 + k)];
                int xperm = 1;
                for (size_t k = 0; k < (size_t)c1.cb.nq * c1.cb.S; k++)
                    xperm &= c1.cb.X[k] == 0 || fabs(c1.cb.X[k]) == 1;
                CHECK(exact, "float: q-set modal (%d, X a signed permutation "
                      "%d), shapes (%s) and CBAR values (%s) kept as floats, "
                      "equal to the file's floats (%d modes)",
                      c1.cb.q_modal, xperm, a->shape32 ? "float" : "double",
                      r1 && r1->value32 ? "float" : "double", c1.cb.S);
                gm_cb_model_free(&c1);
            }
            free(K1);
            free(M1);
            free(LT1);
        }
        {
            /* the ATM route read directly: the same points, shapes and
               phi_R as the full MUG1's */
            gm_cb_spec sa = sp;
            sa.dtm_path = pds;
            sa.dtm_rows = rds;
            sa.atm_path = pat;
            sa.atm_rows = rat;
            gm_cb_model ca, cf;
            gm_err_clear(&e);
            int sa1 = gm_cb_load(&sa, &ca, &e);
            CHECK(sa1 == GMSS_OK, "atm: read (%s)", e.msg);
            gm_err_clear(&e);
            int sf = gm_cb_load(&sp, &cf, &e);
            if (!sa1 && !sf) {
                const gm_modeset *a = &ca.modes.set[0], *b = &cf.modes.set[0];
                int same = a->npoint == b->npoint && a->nmode == b->nmode;
                for (int32_t q = 0; same && q < a->npoint; q++)
                    same = a->point[q].id == b->point[q].id;
                double dsh = 0, dph = 0, dst = 0;
                size_t ns = same ? (size_t)a->nmode * a->npoint * 6 : 0;
                for (size_t k = 0; k < ns; k++)
                    dsh = fmax(dsh, fabs(a->shape[k] - b->shape[k]));
                for (size_t k = 0; same && k < (size_t)a->npoint * 36; k++) {
                    dph = fmax(dph, fabs(ca.phi_R_pt[k] - cf.phi_R_pt[k]));
                    dst = fmax(dst, fabs(ca.dtm_static[k] - cf.dtm_static[k]));
                }
                CHECK(same && ca.atm_rows == 42 && ca.atm_new_rows == 30 &&
                          ca.atm_dev == 0 && dsh < 1e-14 && dph == 0 &&
                          dst < 1e-18,
                      "atm: MUG1 (116, 301..305) + ATM (304..310): %d "
                      "points as the full MUG1's, shapes within %.3g, "
                      "phi_R %.3g, DTM_static %.3g; shared rows differ by "
                      "%.3g", a->npoint, dsh, dph, dst, ca.atm_dev);
            }
            if (!sa1)
                gm_cb_model_free(&ca);
            if (!sf)
                gm_cb_model_free(&cf);
            sa.atm_path = pab;
            gm_err_clear(&e);
            sa1 = gm_cb_load(&sa, &ca, &e);
            CHECK(sa1 == GMSS_E_FORMAT && strstr(e.msg, "row 6 (grid 304 "
                  "component 6) differs from the displacement OTM's row 30"),
                  "atm: a shared row that differs is named: %s", e.msg);
            if (!sa1)
                gm_cb_model_free(&ca);
        }
        const char *const atmf[4] = {pds, rds, pat, rat};
        run_trunc_routes(&smp, pk, pd, rd, pl_, rl, atmf);
        run_routes(&smp, pk, pd, rd, pl_, rl, pdf);
        run_atm_route(pk, pds, rds, pat, rat, pl_, rl);
    }

    /* ---- bad inputs on the same files ---------------------------------- */
    struct {
        const char *bset, *drows, *lrows, *want;
        int status;
    } bad[] = {
        {NULL, NULL, NULL, "carries no DOF labels", GMSS_E_FORMAT},
        {"7-12", NULL, NULL, "not in Craig-Bampton form", GMSS_E_FORMAT},
        {"1-6,6", NULL, NULL, "given twice", GMSS_E_ARG},
        {"1-67", NULL, NULL, "outside the matrices' rows", GMSS_E_ARG},
        {"1-x", NULL, NULL, "is not a row number", GMSS_E_FORMAT},
        {"1-6", "grid,component\n116,1\n", NULL, "1 label lines for an OTM of 66",
         GMSS_E_FORMAT},
        {"1-6", "grid,comp\n", NULL, "the header must be", GMSS_E_FORMAT},
        {"1-6", "", "element,type,component\n3001,CBAR,AF\n",
         "1 label lines for an OTM of 80", GMSS_E_FORMAT},
    };
    for (size_t b = 0; b < sizeof bad / sizeof bad[0]; b++) {
        char dr[512], lr[512];
        sp.bset = bad[b].bset;
        sp.dtm_rows = rd;
        sp.ltm_rows = rl;
        if (bad[b].drows && *bad[b].drows) {
            write_text("bad_d.csv", bad[b].drows);
            path_in(dr, sizeof dr, "bad_d.csv");
            sp.dtm_rows = dr;
        }
        if (bad[b].lrows) {
            write_text("bad_l.csv", bad[b].lrows);
            path_in(lr, sizeof lr, "bad_l.csv");
            sp.ltm_rows = lr;
        }
        gm_err_clear(&e);
        s = gm_cb_load(&sp, &cm, &e);
        CHECK(s == bad[b].status && strstr(e.msg, bad[b].want),
              "bad %zu refused (%d): %s", b, s, e.msg);
    }
    /* a DTM label file whose grid lacks R3 (66 lines, 116 R3 -> 999 R3) */
    {
        f = fopen(rd, "w");
        fprintf(f, "grid,component\n");
        for (int r = 0; r < n; r++)
            fprintf(f, "%d,%d\n",
                    r == 5 ? 999
                    : r / 6 == 0 ? 116
                                 : 300 + r / 6,
                    r % 6 + 1);
        fclose(f);
        sp.bset = "1-6";
        sp.dtm_rows = rd;
        sp.ltm_rows = rl;
        gm_err_clear(&e);
        s = gm_cb_load(&sp, &cm, &e);
        CHECK(s == GMSS_E_FORMAT && strstr(e.msg, "grid 116") &&
                  strstr(e.msg, "R3"),
              "bad: grid 116 without R3 named: %s", e.msg);
    }
    /* an asymmetric mass and a q-set with a rigid mode */
    {
        MA[7 + (size_t)n * 8] += 1e-3;
        KA[6 + (size_t)n * 6] = -1;
        fx_op4_matrix m2[2] = {{"KAA", n, n, 6, KA}, {"MAA", n, n, 6, MA}};
        char p2[512];
        path_in(p2, sizeof p2, "sc_bad.op4");
        fx_op4_write(p2, m2, 2, &o);
        sp.k_path = pk;
        sp.m_path = p2;
        gm_err_clear(&e);
        s = gm_cb_load(&sp, &cm, &e);
        CHECK(s == GMSS_E_FORMAT && strstr(e.msg, "not symmetric") &&
                  strstr(e.msg, "row 9") && strstr(e.msg, "column 8"),
              "bad: asymmetric MAA named with row and column: %s", e.msg);
        MA[7 + (size_t)n * 8] -= 1e-3;
        fx_op4_write(p2, m2, 2, &o);
        sp.k_path = p2;
        sp.m_path = pk;
        gm_err_clear(&e);
        s = gm_cb_load(&sp, &cm, &e);
        CHECK(s == GMSS_E_FORMAT && strstr(e.msg, "q-set eigenvalue 1"),
              "bad: a negative q-set stiffness is a rigid mode: %s", e.msg);
    }
    free(T);
    free(T2);
    free(Q);
    free(W);
    free(KA);
    free(MA);
    free(LT);
    sample_free(&smp);
}

/* ---- pyYeti's EXTSEOUT data: gmss's numbers to a file, the peer checks */

static void test_peer(void)
{
    const char *py = getenv("GMSS_PYYETI");
    if (!py)
        py = "/tmp/pyyeti_py";
    const char *root = getenv("GMSS_SOURCE_ROOT");
    char dir[1024], probe[1200], checker[1200];
    snprintf(dir, sizeof dir, "%s/pyyeti/tests/nas2cam_extseout", py);
    snprintf(probe, sizeof probe, "%s/outboard.op4", dir);
    snprintf(checker, sizeof checker, "%s/tests/peer_check_cb.py",
             root ? root : ".");
    if (access(probe, R_OK) != 0 || access("/usr/bin/python3", X_OK) != 0 ||
        access(checker, R_OK) != 0) {
        printf("# SKIP peer: %s or tests/peer_check_cb.py absent\n", probe);
        return;
    }
    static const char *const models[] = {"outboard", "inboard"};
    char out[512];
    path_in(out, sizeof out, "peer.txt");
    FILE *f = fopen(out, "w");
    for (int mi = 0; mi < 2; mi++) {
        char p[1200];
        snprintf(p, sizeof p, "%s/%s.op4", dir, models[mi]);
        gm_file fl;
        gm_err e;
        gm_err_clear(&e);
        int s = gm_op4_read(p, NULL, &fl, &e);
        CHECK(s == GMSS_OK, "peer: %s read (%s)", models[mi], e.msg);
        if (s)
            continue;
        const gm_matrix *K = NULL, *M = NULL, *D = NULL;
        for (int k = 0; k < fl.nmatrix; k++) {
            if (strcmp(fl.matrix[k].name, "KXX") == 0)
                K = &fl.matrix[k];
            if (strcmp(fl.matrix[k].name, "MXX") == 0)
                M = &fl.matrix[k];
            if (strcmp(fl.matrix[k].name, "MUG1") == 0)
                D = &fl.matrix[k];
        }
        CHECK(K && M && D, "peer: %s holds KXX, MXX, MUG1", models[mi]);
        if (!K || !M || !D) {
            gm_file_free(&fl);
            continue;
        }
        /* b-set: the 4 boundary grids' 24 DOFs first (EXTSEOUT a-set
           order; pyYeti's test uses the same) */
        int32_t rows[24], nb = 0;
        gm_cb_parse_rows("1-24", K->nrow, rows, 24, &nb, &e);
        gm_cb_input in = {K, M, nb, rows, p, p};
        gm_cb c;
        s = cb_compute(&in, &c, &e);
        CHECK(s == GMSS_OK, "peer: %s CB solved (%s)", models[mi], e.msg);
        if (s) {
            gm_file_free(&fl);
            continue;
        }
        CHECK(c.q_modal, "peer: %s q-set modal (NASTRAN's CB)", models[mi]);
        /* a 4-grid b-set is redundant: K_bb is not zero (its free-free
           frequencies are NAN when M_bb is singular: inboard's is) */
        CHECK(!(c.kbb_hz < 1e-3), "peer: %s 4-grid b-set not determinate "
              "(K_bb free-free up to %.4g Hz)", models[mi], c.kbb_hz);
        double *dm = calloc((size_t)D->nrow * c.S, sizeof *dm);
        s = cb_otm_modal(&c, D, "MUG1", dm, NULL, &e);
        CHECK(s == GMSS_OK, "peer: %s MUG1 in modal form (%s)", models[mi],
              e.msg);
        fprintf(f, "model %s %s %d %d\n", models[mi], p, c.nb, c.S);
        for (int k = 0; k < c.S; k++)
            fprintf(f, "freq %d %.17g\n", k, c.omega[k] / TWO_PI_);
        for (int k = 0; k < c.S; k++)
            for (int i = 0; i < c.nb; i++)
                fprintf(f, "msi %d %d %.17g\n", k, i, c.m_si[k + c.S * i]);
        for (int i = 0; i < c.nb; i++)
            for (int j = 0; j < c.nb; j++)
                fprintf(f, "mbb %d %d %.17g\n", i, j, c.M_bb[i + c.nb * j]);
        for (int k = 0; k < c.S; k++)
            for (int r = 0; r < D->nrow; r++)
                fprintf(f, "dtm %d %d %.17g\n", r, k, dm[r + (size_t)D->nrow * k]);
        free(dm);
        cb_free(&c);
        gm_file_free(&fl);
    }
    fclose(f);
    char cmd[4096];
    snprintf(cmd, sizeof cmd, "PYTHONPATH=%s /usr/bin/python3 %s %s", py,
             checker, out);
    fflush(stdout);
    int rc = system(cmd);
    CHECK(rc != -1 && WIFEXITED(rc) && WEXITSTATUS(rc) == 0,
          "peer: pyYeti agrees (op4 reader, cbcheck cb_frq and effective "
          "masses, M_bb, MUG1 columns): exit %d",
          rc != -1 && WIFEXITED(rc) ? WEXITSTATUS(rc) : -1);
}

int main(void)
{
    if (!mkdtemp(tmpdir)) {
        printf("Bail out! mkdtemp\n");
        return 1;
    }
    test_closed_form();
    test_otm_blocks();
    test_otm_dense_perm();
    test_sample();
    test_peer();
    char cmd[256];
    snprintf(cmd, sizeof cmd, "rm -rf %s", tmpdir);
    if (system(cmd) != 0)
        printf("# could not remove %s\n", tmpdir);
    return check_done();
}
