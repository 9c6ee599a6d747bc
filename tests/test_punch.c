/* test_punch.c — punch reader: fixture-written modes / element forces /
 * DMIG (three field forms), a hand-typed punch, the real fsi.pch against
 * its f06 and the peer-data README, and bad input. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "check.h"
#include "fixture_punch.h"
#include "punch.h"

static char dir[64];
static char path[128];

static int write_text(const char *txt)
{
    FILE *f = fopen(path, "wb");
    if (!f)
        return -1;
    fputs(txt, f);
    return fclose(f);
}

/* Dense value (i, j) of a CSC matrix. */
static double at(const gm_matrix *a, int i, int j)
{
    for (int64_t k = a->colptr[j]; k < a->colptr[j + 1]; k++)
        if (a->rowind[k] == i)
            return a->val[k];
    return 0;
}

static int dof_of(const int32_t *g, const int32_t *c, int n, int gg, int cc)
{
    for (int i = 0; i < n; i++)
        if (g[i] == gg && c[i] == cc)
            return i;
    return -1;
}

/* ---- fixture round trip --------------------------------------------------- */

static const int mode1[3] = { 3, 1, 2 };          /* written out of order */
static const double eig1[3] = { 400.0, 0.0, 1.0e4 };
static const int pid1[3] = { 20, 10, 5 };         /* written out of order */
static const char ptype1[3] = { 'G', 'S', 'G' };
/* shape[mode k][point p][6]: value = 0.5*(k+1) + p + 0.125*c, scalar c=0 */
static double shape1[3 * 3 * 6];
static const int eid1[2] = { 7, 3 };
static double force1[3 * 2 * 8];

static void fill(void)
{
    for (int k = 0; k < 3; k++)
        for (int p = 0; p < 3; p++)
            for (int c = 0; c < 6; c++)
                shape1[(k * 3 + p) * 6 + c] =
                    ptype1[p] == 'S' && c > 0 ? 0
                                              : 0.5 * (k + 1) + p + 0.125 * c;
    for (int k = 0; k < 3; k++)
        for (int el = 0; el < 2; el++)
            for (int c = 0; c < 8; c++)
                force1[(k * 2 + el) * 8 + c] = 100.0 * (k + 1) + 10 * el - c;
}

static void test_fixture(void)
{
    fill();
    const int mode2[2] = { 1, 2 };
    const double eig2[2] = { 25.0, 2500.0 };
    const int pid2[1] = { 99 };
    const double shape2[12] = { 1, 0, 0, 0, 0, 0.25, -1, 0, 0, 0, 0, 0.5 };
    fx_punch_set sets[2] = {
        { 1, "FIXTURE RUN", 3, mode1, eig1, 3, pid1, ptype1, shape1, 34, "BAR",
          2, eid1, 8, force1 },
        { 2, "SECOND", 2, mode2, eig2, 1, pid2, "G", shape2, 0, NULL, 0, NULL,
          0, NULL },
    };
    /* KSYM (form 6, small field): upper triangle terms plus one given below
     * the diagonal (row 10/1, column 20/3 -> stored at its mirror). */
    const int kgj[4] = { 10, 20, 20, 30 }, kcj[4] = { 1, 3, 3, 0 };
    const int kgi[4] = { 10, 10, 20, 10 }, kci[4] = { 1, 1, 3, 1 };
    const double ka[4] = { 155.6, -1.25, 381.5, 7.0 };
    /* MSQ (form 1, large field, D exponents written %E) */
    const int mgj[2] = { 5, 6 }, mcj[2] = { 2, 2 }, mgi[2] = { 6, 5 },
              mci[2] = { 2, 2 };
    const double ma[2] = { 1.0e-3, -2.5e7 };
    /* RECT (form 2, free field): 3 rows x 2 columns */
    const int rgj[4] = { 1, 1, 1, 2 }, rcj[4] = { 1, 1, 1, 0 },
              rgi[4] = { 4, 4, 5, 4 }, rci[4] = { 1, 2, 0, 2 };
    const double ra[4] = { 0.5, -0.75, 1.0 / 3.0, 42.0 };
    fx_dmig dm[3] = {
        { "KSYM", 6, 2, FX_DMIG_SMALL, 4, kgj, kcj, kgi, kci, ka },
        { "MSQ", 1, 1, FX_DMIG_LARGE, 2, mgj, mcj, mgi, mci, ma },
        { "RECT", 2, 2, FX_DMIG_FREE, 4, rgj, rcj, rgi, rci, ra },
    };
    CHECK(fx_punch_write(path, sets, 2, dm, 3) == 0, "fixture punch written");
    FILE *fp = fopen(path, "rb");
    unsigned char head[512];
    size_t nh = fp ? fread(head, 1, sizeof head, fp) : 0;
    if (fp)
        fclose(fp);
    CHECK(gm_punch_sniff(head, (int64_t)nh), "fixture sniffed as punch");

    gm_file f;
    gm_err e;
    gm_err_clear(&e);
    int st = gm_punch_read(path, NULL, &f, &e);
    CHECK(st == 0, "fixture read (%s)", e.msg);
    if (st)
        return;
    CHECK(f.nset == 2 && f.nmatrix == 3, "2 subcases, 3 DMIG matrices");
    const gm_modeset *m = gm_file_find_set(&f, 1);
    CHECK(m && m->nmode == 3 && m->npoint == 3, "subcase 1: 3 modes x 3 "
          "points");
    if (m && m->nmode == 3 && m->npoint == 3) {
        CHECK(strcmp(m->title, "FIXTURE RUN") == 0, "title '%s'", m->title);
        CHECK(m->mode[0].id == 1 && m->mode[1].id == 2 && m->mode[2].id == 3,
              "modes ascending by number");
        CHECK(m->point[0].id == 5 && m->point[1].id == 10
                  && m->point[2].id == 20,
              "points ascending by id");
        CHECK(m->point[1].kind == GM_POINT_SCALAR
                  && m->point[0].kind == GM_POINT_GRID,
              "point kinds");
        /* mode 3 (file order 0) eigenvalue 400: omega 20, f = 20/2pi */
        CHECK_REL(m->mode[2].eigenvalue, 400.0, 1e-15, "mode 3 eigenvalue");
        CHECK_REL(m->mode[2].radians, 20.0, 1e-15, "mode 3 radians");
        CHECK_REL(m->mode[2].cycles, 20.0 / (2 * 3.14159265358979323846),
                  1e-15, "mode 3 cycles");
        CHECK(m->mode[0].eigenvalue == 0 && m->mode[0].cycles == 0,
              "rigid mode 1");
        CHECK(isnan(m->mode[1].genmass) && isnan(m->mode[1].genstiff),
              "generalized mass NAN (the punch has none)");
        /* shape of mode id 1 (file index 1), point 20 (file index 0) */
        int ok = 1;
        for (int k = 0; k < 3; k++)
            for (int p = 0; p < 3; p++)
                for (int c = 0; c < 6; c++) {
                    int fk = mode1[0] == m->mode[k].id   ? 0
                             : mode1[1] == m->mode[k].id ? 1
                                                         : 2;
                    int fp2 = pid1[0] == m->point[p].id   ? 0
                              : pid1[1] == m->point[p].id ? 1
                                                          : 2;
                    double want = shape1[(fk * 3 + fp2) * 6 + c];
                    if (m->shape[((size_t)k * 3 + p) * 6 + c] != want)
                        ok = 0;
                }
        CHECK(ok, "all shapes as written (scalar point: component 1 only)");
        CHECK(m->nelemres == 1, "one element-force set");
        if (m->nelemres == 1) {
            const gm_elemres *r = &m->elemres[0];
            CHECK(r->etype_code == 34 && strcmp(r->etype, "BAR") == 0
                      && r->kind == GM_RES_FORCE && r->ncomp == 8
                      && r->nitem == 2 && r->nmode == 3,
                  "BAR (34): 2 items x 8 values x 3 modes");
            CHECK(r->eid[0] == 7 && r->eid[1] == 3 && r->sub[0] == 0,
                  "items in punch order");
            /* CBAR force order of the DMAP guide (OEF record 4) */
            static const char *const bar[8] = { "BM1A", "BM2A", "BM1B",
                                                "BM2B", "TS1", "TS2", "AF",
                                                "TRQ" };
            int named = 0;
            for (int c = 0; c < 8; c++)
                named += strcmp(r->comp[c], bar[c]) == 0;
            CHECK(named == 8, "CBAR force components named BM1A ... TRQ "
                  "(%d of 8; first '%s')", named, r->comp[0]);
            /* mode id 2 is file mode index 2: value 300 + 10*el - c */
            CHECK(r->value[((size_t)1 * 2 + 1) * 8 + 5] == 300.0 + 10 - 5,
                  "force of element 3, mode 2, component 6");
            CHECK(r->value[((size_t)2 * 2 + 0) * 8 + 0] == 100.0,
                  "force of element 7, mode 3, component 1");
        }
    }
    const gm_modeset *m2 = gm_file_find_set(&f, 2);
    CHECK(m2 && m2->nmode == 2 && m2->npoint == 1 && m2->shape
              && m2->shape[5] == 0.25 && m2->shape[6] == -1
              && m2->mode[1].radians == 50.0,
          "subcase 2");
    if (f.nmatrix == 3) {
        const gm_matrix *k = &f.matrix[0];
        CHECK(strcmp(k->name, "KSYM") == 0 && k->form == 6 && k->nrow == 3
                  && k->ncol == 3 && k->nnz == 4 && k->precision == 8,
              "KSYM: 3 x 3 form 6, 4 terms");
        int i10 = dof_of(k->row_grid, k->row_comp, k->nrow, 10, 1);
        int i20 = dof_of(k->row_grid, k->row_comp, k->nrow, 20, 3);
        int i30 = dof_of(k->col_grid, k->col_comp, k->ncol, 30, 0);
        CHECK(i10 == 0 && i20 == 1 && i30 == 2,
              "KSYM DOFs sorted (10/1, 20/3, 30/0)");
        CHECK(at(k, i10, i10) == 155.6 && at(k, i20, i20) == 381.5
                  && at(k, i10, i30) == 7.0,
              "KSYM values");
        CHECK(at(k, i10, i20) == -1.25 && at(k, i20, i10) == 0,
              "KSYM term below the diagonal stored in the upper triangle");
        const gm_matrix *q = &f.matrix[1];
        CHECK(strcmp(q->name, "MSQ") == 0 && q->form == 1 && q->nrow == 2
                  && q->ncol == 2 && q->precision == 4
                  && at(q, 1, 0) == 1.0e-3 && at(q, 0, 1) == -2.5e7,
              "MSQ (large field): square, union DOFs, values");
        const gm_matrix *r = &f.matrix[2];
        CHECK(strcmp(r->name, "RECT") == 0 && r->nrow == 3 && r->ncol == 2,
              "RECT (free field): 3 rows x 2 columns (%d x %d)", r->nrow,
              r->ncol);
        int r41 = dof_of(r->row_grid, r->row_comp, r->nrow, 4, 1);
        int r42 = dof_of(r->row_grid, r->row_comp, r->nrow, 4, 2);
        int r50 = dof_of(r->row_grid, r->row_comp, r->nrow, 5, 0);
        int c11 = dof_of(r->col_grid, r->col_comp, r->ncol, 1, 1);
        int c20 = dof_of(r->col_grid, r->col_comp, r->ncol, 2, 0);
        CHECK(r41 >= 0 && r42 >= 0 && r50 >= 0 && c11 >= 0 && c20 >= 0
                  && at(r, r41, c11) == 0.5 && at(r, r42, c11) == -0.75
                  && at(r, r50, c11) == 1.0 / 3.0 && at(r, r42, c20) == 42.0,
              "RECT values and labels (1/3 kept to 17 digits)");
    }
    gm_file_free(&f);

    /* options: one subcase; no shapes; no elements; no matrices */
    gm_read_opts o;
    gm_read_opts_default(&o);
    o.subcase = 2;
    o.want_matrices = 0;
    st = gm_punch_read(path, &o, &f, &e);
    CHECK(st == 0 && f.nset == 1 && f.set[0].subcase == 2 && f.nmatrix == 0,
          "subcase filter and want_matrices = 0 (%s)", e.msg);
    gm_file_free(&f);
    gm_read_opts_default(&o);
    o.want_shapes = 0;
    o.want_elements = 0;
    st = gm_punch_read(path, &o, &f, &e);
    m = st == 0 ? gm_file_find_set(&f, 1) : NULL;
    CHECK(m && m->nmode == 3 && !m->shape && m->nelemres == 0,
          "want_shapes = 0, want_elements = 0: modes only");
    gm_file_free(&f);
    gm_read_opts_default(&o);
    o.subcase = 7;
    st = gm_punch_read(path, &o, &f, &e);
    CHECK(st == GMSS_E_NOTFOUND, "absent subcase: %s", e.msg);
}

/* ---- typed by hand ---------------------------------------------------------- */

/* Types whose layout the reader does not know, or a known type with
 * another number of values, keep generic names V1..Vn. */
static void test_generic_names(void)
{
    fill();
    static const struct { int code; const char *name; int ncomp; } cs[2] = {
        { 999, "WHATEVER", 8 }, /* no layout */
        { 34, "BAR", 5 },       /* CBAR forces are 8 values */
    };
    for (int t = 0; t < 2; t++) {
        fx_punch_set set = { 1, "GENERIC", 3, mode1, eig1, 3, pid1, ptype1,
                             shape1, cs[t].code, cs[t].name, 2, eid1,
                             cs[t].ncomp, force1 };
        CHECK(fx_punch_write(path, &set, 1, NULL, 0) == 0, "punch written");
        gm_file f;
        gm_err e;
        gm_err_clear(&e);
        int st = gm_punch_read(path, NULL, &f, &e);
        const gm_modeset *m = st ? NULL : gm_file_find_set(&f, 1);
        const gm_elemres *r = m && m->nelemres == 1 ? &m->elemres[0] : NULL;
        char last[8];
        snprintf(last, sizeof last, "V%d", cs[t].ncomp);
        CHECK(r && r->ncomp == cs[t].ncomp && strcmp(r->comp[0], "V1") == 0
                  && strcmp(r->comp[r->ncomp - 1], last) == 0,
              "%s (%d), %d values: generic names V1..V%d (%s)", cs[t].name,
              cs[t].code, cs[t].ncomp, cs[t].ncomp, st ? e.msg : "read");
        if (!st)
            gm_file_free(&f);
    }
}

static void test_hand(void)
{
    const char *txt =
        "$TITLE   = HAND TYPED                                                   1\n"
        "$SUBTITLE=                                                              2\n"
        "$LABEL   =                                                              3\n"
        "$EIGENVECTOR                                                            4\n"
        "$REAL OUTPUT                                                            5\n"
        "$SUBCASE ID =           3                                               6\n"
        "$EIGENVALUE =  1.5791367E+05  MODE =     1                              7\n"
        "       101       G      1.000000E+00     -2.500000E-01      0.000000E+00       8\n"
        "-CONT-                  0.000000E+00      0.000000E+00      3.000000E-03       9\n"
        "      2001       S     -7.500000E-01                                     10\n"
        "$ a comment\n"
        "DMIG    KAA            0       6       2\n"
        "DMIG    KAA          101       1             101       1    1.+2\n"
        "DMIG*   KAA                          101               2\n"
        "*                    101               1-2.50000000D+01\n"
        "*                    101               2 4.00000000D+02\n"
        "DMIG,KAA,2001,0,,101,1,-3.5-1\n"
        ",2001,0,1.\n";
    write_text(txt);
    gm_file f;
    gm_err e;
    gm_err_clear(&e);
    int st = gm_punch_read(path, NULL, &f, &e);
    CHECK(st == 0 && f.nset == 1 && f.nmatrix == 1, "hand punch read (%s)",
          e.msg);
    if (st == 0 && f.nset == 1 && f.nmatrix == 1) {
        const gm_modeset *m = &f.set[0];
        CHECK(m->subcase == 3 && m->nmode == 1 && m->npoint == 2,
              "subcase 3, 1 mode, 2 points");
        /* 1.5791367e5 = (2 pi 63.245...)^2: f = sqrt(lambda) / 2 pi */
        CHECK_REL(m->mode[0].cycles, sqrt(1.5791367e5) / (2 * 3.14159265358979323846), 1e-14,
                  "cycles = sqrt(eigenvalue) / 2 pi");
        const double want[12] = { 1, -0.25, 0, 0, 0, 3e-3, -0.75, 0, 0, 0, 0, 0 };
        int ok = 1;
        for (int i = 0; i < 12; i++)
            ok &= m->shape[i] == want[i];
        CHECK(ok, "grid 101 T1..R3 and scalar 2001");
        const gm_matrix *a = &f.matrix[0];
        /* DOFs 101/1, 101/2, 2001/0 */
        CHECK(a->nrow == 3 && a->ncol == 3 && a->nnz == 5, "KAA 3x3, 5 terms");
        CHECK(at(a, 0, 0) == 100.0 && at(a, 0, 1) == -25.0
                  && at(a, 1, 1) == 400.0 && at(a, 0, 2) == -0.35,
              "NASTRAN shorthand 1.+2 and -3.5-1, D exponents");
        CHECK(at(a, 2, 2) == 1.0 && at(a, 1, 0) == 0 && f.nnotice == 0,
              "continuation term, upper triangle only, no notices");
    }
    gm_file_free(&f);
}

/* ---- the real file ----------------------------------------------------------- */

static void test_fsi(void)
{
    const char *sh = check_shared_dir();
    if (!sh) {
        CHECK(1, "fsi.pch # SKIP no shared/");
        return;
    }
    char p[512];
    snprintf(p, sizeof p, "%s/peer-data/fsi/fsi.pch", sh);
    gm_file f;
    gm_err e;
    gm_err_clear(&e);
    int st = gm_punch_read(p, NULL, &f, &e);
    CHECK(st == 0, "fsi.pch read (%s)", e.msg);
    if (st)
        return;
    const gm_modeset *m = gm_file_find_set(&f, 1);
    /* README (pyNastran on fsi.op2): 10 modes x 36 points, point 218 mode 1
     * = [1, 0, 0, 0, 0, 0] */
    CHECK(m && m->nmode == 10 && m->npoint == 36,
          "fsi: subcase 1, 10 modes x 36 points");
    if (m && m->nmode == 10 && m->npoint == 36) {
        int p218 = gm_modeset_point_index(m, 218);
        const double *v = p218 >= 0 ? m->shape + (size_t)p218 * 6 : NULL;
        CHECK(v && v[0] == 1 && v[1] == 0 && v[2] == 0 && v[3] == 0
                  && v[4] == 0 && v[5] == 0,
              "fsi: point 218 mode 1 = [1 0 0 0 0 0] (README)");
        /* fsi.f06 complex eigenvalue summary: FREQUENCY (CYCLES), printed
         * to 7 significant digits */
        const double f06_cycles[10] = { 0.0, 3.911805E+01, 5.757518E+01,
                                        6.056278E+01, 6.056278E+01,
                                        7.374578E+01, 9.829269E+01,
                                        1.442471E+02, 3.584114E+02,
                                        3.584114E+02 };
        for (int k = 0; k < 10; k++)
            CHECK_ABS(m->mode[k].cycles, f06_cycles[k],
                      1e-6 * fmax(1.0, f06_cycles[k]),
                      "fsi mode %d cycles vs f06", k + 1);
        /* f06 IMAG column for mode 2: 2.457860E+02 rad/s */
        CHECK_REL(m->mode[1].radians, 2.457860E+02, 1e-6,
                  "fsi mode 2 radians vs f06 imaginary part");
        CHECK(f.nnotice == 1 && strstr(f.notice[0], "complex"),
              "fsi: notice that complex output was read as real modes");
    }
    gm_file_free(&f);
}

/* ---- bad input ---------------------------------------------------------------- */

#define HDR(type, cplx, eigline)                                             \
    "$TITLE   = T\n$SUBTITLE=\n$LABEL   =\n" type "\n" cplx                  \
    "\n$SUBCASE ID =           1\n" eigline "\n"
#define EIG1 "$EIGENVALUE =  1.0000000E+02  MODE =     1"
#define GRID1                                                                \
    "         1       G      1.000000E+00      0.000000E+00      0.000000E+00\n" \
    "-CONT-                  0.000000E+00      0.000000E+00      0.000000E+00\n"

static void test_bad(void)
{
    struct {
        const char *txt, *want1, *want2, *what;
        int status;
    } cases[] = {
        { HDR("$EIGENVECTOR", "$REAL OUTPUT", EIG1)
          "         1       G      1.000000E+00      0.000000E+00      0.000000E+00\n",
          "line 8", "3 values", "truncated record (no -CONT-)", GMSS_E_FORMAT },
        { HDR("$EIGENVECTOR", "$REAL OUTPUT", EIG1)
          "         1       G      1.000000E+00               NaN      0.000000E+00\n"
          "-CONT-                  0.000000E+00      0.000000E+00      0.000000E+00\n",
          "line 8, columns 37-54", "NaN", "NaN value", GMSS_E_FORMAT },
        { HDR("$EIGENVECTOR", "$REAL OUTPUT", EIG1)
          "         1       G      1.000000E+00      garbage!!!!!      0.000000E+00\n",
          "line 8, columns 37-54", "not a number", "garbage value",
          GMSS_E_FORMAT },
        { "         1       G      1.000000E+00\n", "line 1", "outside",
          "data before any header", GMSS_E_FORMAT },
        { HDR("$EIGENVECTOR", "$REAL OUTPUT", "$SUBCASE ID = 1") GRID1,
          "line 8", "$EIGENVALUE", "eigenvector without eigenvalue",
          GMSS_E_FORMAT },
        { HDR("$EIGENVECTOR", "$REAL OUTPUT", EIG1) GRID1
          HDR("$EIGENVECTOR", "$REAL OUTPUT",
              "$EIGENVALUE =  4.0000000E+02  MODE =     2")
          "         2       G      1.000000E+00      0.000000E+00      0.000000E+00\n"
          "-CONT-                  0.000000E+00      0.000000E+00      0.000000E+00\n",
          "mode 2", "points other than", "mode missing a point",
          GMSS_E_FORMAT },
        { HDR("$EIGENVECTOR", "$REAL OUTPUT", EIG1) GRID1 GRID1,
          "line 10", "twice", "repeated point", GMSS_E_FORMAT },
        { HDR("$EIGENVECTOR", "$REAL-IMAGINARY OUTPUT",
              "$EIGENVALUE = ( -1.0000000E+00,  2.0000000E+01) MODE =     1")
          GRID1 GRID1,
          "line 7", "damped", "damped complex mode", GMSS_E_UNSUPPORTED },
        { HDR("$EIGENVECTOR", "$REAL OUTPUT", "$EIGENVALUE =  1.0E+02  MODE = x"),
          "line 7", "EIGENVALUE", "bad eigenvalue line", GMSS_E_FORMAT },
        { "DMIG    K              0       6       2\n"
          "DMIG    K            101       1             101       1    1.+2\n"
          "DMIG    K            101       1             101       1    2.\n",
          "line 3", "twice", "duplicate DMIG term", GMSS_E_FORMAT },
        { "DMIG    K            101       1             101       1    1.+2\n",
          "line 1", "no header", "DMIG without header", GMSS_E_FORMAT },
        { "DMIG    K              0       6       2\n"
          "DMIG    K            101       9             101       1    1.\n",
          "line 2", "component 9", "DMIG component 9", GMSS_E_FORMAT },
        { "DMIG    K              0       6       2\n"
          "DMIG    K            101       1             101       1     nan\n",
          "line 2", "not a finite", "DMIG NaN", GMSS_E_FORMAT },
        { "\x01\x02garbage\n", "line 1", "not punch", "garbage bytes",
          GMSS_E_FORMAT },
    };
    gm_file f;
    gm_err e;
    for (size_t k = 0; k < sizeof cases / sizeof cases[0]; k++) {
        write_text(cases[k].txt);
        gm_err_clear(&e);
        int st = gm_punch_read(path, NULL, &f, &e);
        CHECK(st == cases[k].status && strstr(e.msg, cases[k].want1)
                  && strstr(e.msg, cases[k].want2) && strstr(e.msg, path)
                  && f.nset == 0 && f.nmatrix == 0,
              "%s: %s", cases[k].what, e.msg);
        gm_file_free(&f);
    }
    write_text("");
    int st = gm_punch_read(path, NULL, &f, &e);
    CHECK(st == GMSS_E_FORMAT && strstr(e.msg, "empty"), "empty: %s", e.msg);
    write_text("$ only a comment\n");
    st = gm_punch_read(path, NULL, &f, &e);
    CHECK(st == GMSS_E_FORMAT && strstr(e.msg, "no punch"),
          "comment only: %s", e.msg);
    st = gm_punch_read(dir, NULL, &f, &e);
    CHECK(st == GMSS_E_IO && strstr(e.msg, "directory"), "directory: %s",
          e.msg);
    /* a record longer than GM_PUNCH_MAX_RECORD values */
    size_t cap = 64 + (GM_PUNCH_MAX_RECORD / 3 + 2) * 80 + 400;
    char *big = malloc(cap);
    size_t n = (size_t)snprintf(big, cap, "%s",
                                HDR("$EIGENVECTOR", "$REAL OUTPUT", EIG1)
                                "         1       G               1.0"
                                "               1.0               1.0\n");
    for (int i = 0; i < GM_PUNCH_MAX_RECORD / 3 + 1; i++)
        n += (size_t)snprintf(big + n, cap - n, "-CONT-            %18s%18s%18s\n",
                              "1.0", "1.0", "1.0");
    write_text(big);
    free(big);
    st = gm_punch_read(path, NULL, &f, &e);
    CHECK(st == GMSS_E_LIMIT && strstr(e.msg, "more than"),
          "over-long record: %s", e.msg);
    /* truncation of a good file at every line boundary never crashes and
     * either reads or fails with a line number */
    fill();
    fx_punch_set s = { 1, "T", 3, mode1, eig1, 3, pid1, ptype1, shape1, 34,
                       "BAR", 2, eid1, 8, force1 };
    fx_punch_write(path, &s, 1, NULL, 0);
    FILE *fp = fopen(path, "rb");
    static char whole[65536];
    size_t len = fread(whole, 1, sizeof whole, fp);
    fclose(fp);
    int good = 1, nfail = 0;
    for (size_t cut = 1; cut < len; cut++) {
        if (whole[cut - 1] != '\n' && cut % 7)
            continue;
        FILE *g = fopen(path, "wb");
        fwrite(whole, 1, cut, g);
        fclose(g);
        st = gm_punch_read(path, NULL, &f, &e);
        if (st) {
            nfail++;
            if (!strstr(e.msg, path))
                good = 0;
        }
        gm_file_free(&f);
    }
    CHECK(good && nfail > 0, "truncated copies: %d fail, each naming the file",
          nfail);
}

/* ---- content checks: mutations of the fixture's text ---------------------
 * Each case damages the fixture the way a cut, edited or mis-copied file
 * is damaged; every one used to read "successfully" (issues 19 and 21). */

static char *slurp_text(size_t *n)
{
    FILE *fp = fopen(path, "rb");
    if (!fp)
        return NULL;
    static char buf[1 << 16];
    *n = fread(buf, 1, sizeof buf - 1, fp);
    fclose(fp);
    buf[*n] = '\0';
    char *c = malloc(*n + 64);
    if (c)
        memcpy(c, buf, *n + 1);
    return c;
}

/* Replace len bytes at at by the string rep (the text grows or shrinks). */
static void splice(char *t, size_t at, size_t len, const char *rep)
{
    size_t n = strlen(t), r = strlen(rep);
    memmove(t + at + r, t + at + len, n - at - len + 1);
    memcpy(t + at, rep, r);
}

/* Offset of the start of the line holding the occ-th (0-based) match of
 * key, or -1. */
static long line_of(const char *t, const char *key, int occ)
{
    const char *p = t;
    for (int i = 0; p && i <= occ; i++) {
        p = strstr(p, key);
        if (p && i < occ)
            p++;
    }
    if (!p)
        return -1;
    while (p > t && p[-1] != '\n')
        p--;
    return p - t;
}

static void test_mutations(void)
{
    fill();
    fx_punch_set set = { 1, "MUTATED", 3, mode1, eig1, 3, pid1, ptype1,
                         shape1, 34, "BAR", 2, eid1, 8, force1 };
    const int kgj[2] = { 10, 20 }, kcj[2] = { 1, 3 };
    const int kgi[2] = { 10, 10 }, kci[2] = { 1, 1 };
    const double ka[2] = { 155.6, -1.25 };
    fx_dmig dm = { "KSYM", 6, 2, FX_DMIG_SMALL, 2, kgj, kcj, kgi, kci, ka };
    CHECK(fx_punch_write(path, &set, 1, &dm, 1) == 0, "fixture written");
    size_t n = 0;
    char *good = slurp_text(&n);
    if (!good)
        return;
    enum { M_DMIG_CUT, M_CR, M_MODE_XYZ, M_MODE_REAL, M_VALUE_GONE,
           M_NO_EIGVEC, M_CONT_GONE, M_COUNT };
    static const struct {
        const char *what, *want1, *want2;
    } c[M_COUNT] = {
        { "DMIG value 155.6 cut across the A and B fields (1.55 | 6+2)",
          "6+2", "cut across" },
        { "CR-only line ends", "line 1, column", "carriage return" },
        { "MODE = 12xyz", "'12xyz'", "not an integer" },
        { "MODE = 1.5", "'1.5'", "not an integer" },
        { "a value deleted: the sequence number slides into the values",
          "is an integer", "sequence number" },
        { "the $EIGENVECTOR line of the second block (mode 1) deleted", "mode 1",
          "result type" },
        { "a -CONT- line of an element-force record deleted",
          "values missing", "has 5 values" },
    };
    gm_file f;
    gm_err e;
    for (int k = 0; k < M_COUNT; k++) {
        char *t = malloc(n + 64);
        memcpy(t, good, n + 1);
        long at = -1;
        switch (k) {
        case M_DMIG_CUT: {
            char *v = strstr(t, "   155.6");
            at = v ? v - t : -1;
            if (v)
                splice(t, (size_t)at, 8, "    1.556+2");
            break;
        }
        case M_CR:
            for (char *q = t; *q; q++)
                if (*q == '\n')
                    *q = '\r';
            at = 0;
            break;
        case M_MODE_XYZ:
        case M_MODE_REAL: {
            char *v = strstr(t, "MODE =     1");
            at = v ? v - t : -1;
            if (v)
                splice(t, (size_t)at + 7, 5,
                       k == M_MODE_XYZ ? "12xyz" : "  1.5");
            break;
        }
        case M_VALUE_GONE:
            at = line_of(t, "-CONT-", 0);
            if (at >= 0)
                splice(t, (size_t)at + 18, 18, "");
            break;
        case M_NO_EIGVEC: {
            at = line_of(t, "$EIGENVECTOR", 1);
            char *nl = at >= 0 ? strchr(t + at, '\n') : NULL;
            if (nl)
                splice(t, (size_t)at, (size_t)(nl + 1 - (t + at)), "");
            break;
        }
        case M_CONT_GONE: {
            long ef = line_of(t, "$ELEMENT FORCES", 1);
            char *cont = ef >= 0 ? strstr(t + ef, "\n-CONT-") : NULL;
            at = cont ? cont + 1 - t : -1;
            char *nl = cont ? strchr(cont + 1, '\n') : NULL;
            if (nl)
                splice(t, (size_t)at, (size_t)(nl + 1 - (t + at)), "");
            break;
        }
        }
        CHECK(at >= 0, "%s: mutation applied", c[k].what);
        FILE *fp = fopen(path, "wb");
        fputs(t, fp);
        fclose(fp);
        gm_err_clear(&e);
        int st = gm_punch_read(path, NULL, &f, &e);
        CHECK(st == GMSS_E_FORMAT && strstr(e.msg, path)
                  && strstr(e.msg, c[k].want1) && strstr(e.msg, c[k].want2),
              "%s: status %d: %s", c[k].what, st, st ? e.msg : "(read)");
        gm_file_free(&f);
        free(t);
    }
    /* the unmutated text reads */
    FILE *fp = fopen(path, "wb");
    fputs(good, fp);
    fclose(fp);
    int st = gm_punch_read(path, NULL, &f, &e);
    CHECK(st == 0 && f.nset == 1 && f.nmatrix == 1,
          "unmutated fixture reads (%s)", st ? e.msg : "ok");
    gm_file_free(&f);
    free(good);
}

int main(void)
{
    snprintf(dir, sizeof dir, "/tmp/gmss_pch_XXXXXX");
    if (!mkdtemp(dir))
        check_skip_all("cannot create a temporary directory");
    snprintf(path, sizeof path, "%s/t.pch", dir);
    test_fixture();
    test_generic_names();
    test_hand();
    test_fsi();
    test_bad();
    test_mutations();
    unlink(path);
    rmdir(dir);
    return check_done();
}
