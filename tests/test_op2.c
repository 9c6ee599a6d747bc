/* test_op2.c — the OP2 reader against fixtures with known values (both byte
 * orders, both word sizes), against bad input, and against the real NASTRAN
 * files in shared/peer-data (reference facts from its README, read there by
 * pyNastran, and numbers printed in the .f06 files beside the OP2s). */
#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/resource.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include "check.h"
#include "fixture_op2.h"
#include "fuzz/op2_records.h"
#include "op2.h"
#include "elemsrc.h"
#include "op2_write.h"

static char tmpdir[256];

static void tmp_path(char *out, size_t n, const char *name)
{
    snprintf(out, n, "%s/%s", tmpdir, name);
}

/* ---- the basic fixture: 3 modes, 5 points written out of id order ---- */

enum { NM = 3, NP = 5, NBAR = 2, MR = 4, MC = 3 };
static const int32_t mode_id[NM] = { 1, 2, 3 };
static const double eig[NM] = { 39.478417604357432, 1579.1367041742973,
                                35530.575843921691 }; /* (2 pi f)^2, f=1,
                                                         6.3245553, 30 */
static const double gmass[NM] = { 1.5, 0.25, 2.0 };
static const int32_t pid[NP] = { 30, 10, 50, 20, 40 };
static double shape[NM * NP * 6];
static const int32_t bar_eid[NBAR] = { 101, 7 };
static double bar_force[NM * NBAR * 8];
static double mat[MC * MR];

static void fill_arrays(void)
{
    for (int k = 0; k < NM; k++)
        for (int i = 0; i < NP; i++)
            for (int c = 0; c < 6; c++)
                shape[(k * NP + i) * 6 + c] =
                    (k + 1) * 0.5 - pid[i] * 0.01 + c * 0.125;
    for (int k = 0; k < NM; k++)
        for (int b = 0; b < NBAR; b++)
            for (int c = 0; c < 8; c++)
                bar_force[(k * NBAR + b) * 8 + c] = 100.0 * (k + 1) + 10 * b + c;
    /* 4 x 3, column-major, with zeros between nonzeros (two strings) */
    const double m[MC * MR] = { 1.5, 0, 0, -2.25, 0, 0, 0, 0, 0, 3.75, 4.5, 0 };
    memcpy(mat, m, sizeof m);
}

static fixture_modes basic(void)
{
    fixture_modes m;
    memset(&m, 0, sizeof m);
    m.subcase = 7;
    m.title = "FIXTURE MODES";
    m.nmode = NM;
    m.mode_id = mode_id;
    m.eigenvalue = eig;
    m.genmass = gmass;
    m.with_lama = 1;
    m.with_vectors = 1;
    m.npoint = NP;
    m.point_id = pid;
    m.shape = shape;
    m.nbar = NBAR;
    m.bar_eid = bar_eid;
    m.bar_force = bar_force;
    m.mat_name = "KAAX";
    m.mat_nrow = MR;
    m.mat_ncol = MC;
    m.mat_type = 2;
    m.mat_dense = mat;
    return m;
}

static int read_file(const char *path, const gm_read_opts *o, gm_file *f,
                     gm_err *e)
{
    gm_err_clear(e);
    return gm_op2_read(path, o, f, e);
}

/* The shape array a set holds, whichever precision, and its element size. */
static const void *shape_bytes(const gm_modeset *m, size_t *elsize)
{
    *elsize = m->shape ? sizeof(double) : sizeof(float);
    return m->shape ? (const void *)m->shape : (const void *)m->shape32;
}

static void test_roundtrip(int big, int wb, int nx, int no_header)
{
    char path[512], tag[64];
    snprintf(tag, sizeof tag, "%s/%d-bit/%s%s", big ? "BE" : "LE", wb * 8,
             nx ? "NX" : "MSC", no_header ? "/no header" : "");
    tmp_path(path, sizeof path, "rt.op2");
    fixture_modes fm = basic();
    fm.nx = nx;
    fm.no_header = no_header;
    gm_err e;
    gm_err_clear(&e);
    CHECK(fixture_op2_write(path, big, wb, &fm, &e) == 0, "%s: fixture written", tag);
    gm_file f;
    int rc = read_file(path, NULL, &f, &e);
    CHECK(rc == 0, "%s: read ok (%s)", tag, e.msg);
    CHECK(f.big_endian == big && f.word_bytes == wb, "%s: endianness %d word %d",
          tag, f.big_endian, f.word_bytes);
    CHECK(strcmp(f.format, "op2") == 0, "%s: format op2", tag);
    CHECK(strcmp(f.variant, nx ? "NX" : "MSC") == 0 || no_header,
          "%s: variant %s", tag, f.variant);
    gm_modeset *m = gm_file_find_set(&f, 7);
    CHECK(f.nset == 1 && m, "%s: one mode set, subcase 7", tag);
    if (m) {
        /* single precision words hold the values to float rounding */
        double rt = wb == 4 ? 1e-7 : 1e-15;
        CHECK(m->nmode == NM && m->npoint == NP, "%s: %d modes x %d points", tag,
              m->nmode, m->npoint);
        CHECK(strcmp(m->title, "FIXTURE MODES") == 0, "%s: title '%s'", tag,
              m->title);
        for (int k = 0; k < NM && k < m->nmode; k++) {
            CHECK_REL(m->mode[k].eigenvalue, eig[k], rt, "%s: eigenvalue %d", tag, k);
            CHECK_REL(m->mode[k].genmass, gmass[k], rt, "%s: genmass %d", tag, k);
            CHECK_REL(m->mode[k].genstiff, eig[k] * gmass[k], 2 * rt,
                      "%s: genstiff %d", tag, k);
            CHECK_REL(m->mode[k].cycles, sqrt(eig[k]) / (2 * 3.14159265358979323846), 2 * rt,
                      "%s: cycles %d", tag, k);
        }
        CHECK(m->npoint == NP && m->point[0].id == 10 && m->point[1].id == 20
                  && m->point[4].id == 50 && m->point[2].kind == GM_POINT_GRID,
              "%s: points sorted by id", tag);
        int bad = 0;
        for (int k = 0; gm_modeset_has_shapes(m) && k < NM; k++)
            for (int i = 0; i < NP; i++) {
                int32_t s = gm_modeset_point_index(m, pid[i]);
                for (int c = 0; c < 6; c++) {
                    double want = shape[(k * NP + i) * 6 + c];
                    double got = gm_shape_at(m, ((size_t)k * NP + s) * 6 + c);
                    if (fabs(got - want) > rt * fabs(want) + 1e-300)
                        bad++;
                }
            }
        CHECK(gm_modeset_has_shapes(m) && bad == 0,
              "%s: all shape components (%d off)", tag, bad);
        /* the file's precision is kept: floats from a 32-bit file (each
         * the written value rounded to float, exactly), doubles from a
         * 64-bit one; widening gives the same values as doubles */
        CHECK(wb == 4 ? (m->shape32 && !m->shape) : (m->shape && !m->shape32),
              "%s: shapes held in %s precision", tag,
              wb == 4 ? "single" : "double");
        int exact = gm_modeset_has_shapes(m);
        for (int k = 0; exact && k < NM; k++)
            for (int i = 0; i < NP; i++)
                for (int c = 0; c < 6; c++) {
                    int32_t s = gm_modeset_point_index(m, pid[i]);
                    double want = shape[(k * NP + i) * 6 + c];
                    if (wb == 4)
                        want = (double)(float)want;
                    exact &= gm_shape_at(m, ((size_t)k * NP + s) * 6 + c)
                             == want;
                }
        CHECK(exact, "%s: every shape value is the file's, bit for bit", tag);
        size_t n6 = (size_t)NM * NP * 6;
        double *before = malloc(n6 * sizeof *before);
        if (before && gm_modeset_has_shapes(m)) {
            gm_shape_copy(m, 0, n6, before);
            gm_err ew;
            gm_err_clear(&ew);
            int rw = gm_modeset_widen(m, &ew);
            CHECK(rw == 0 && m->shape && !m->shape32
                      && memcmp(m->shape, before, n6 * sizeof *before) == 0,
                  "%s: widened to doubles, same values (%s)", tag, ew.msg);
        }
        free(before);
        gm_elemres *r = m->nelemres ? &m->elemres[0] : NULL;
        CHECK(m->nelemres == 1 && r && strcmp(r->etype, "CBAR") == 0
                  && r->etype_code == 34 && r->kind == GM_RES_FORCE
                  && r->ncomp == 8 && r->nitem == NBAR && r->nmode == NM,
              "%s: one CBAR force result", tag);
        if (r && r->ncomp == 8 && r->nitem == NBAR) {
            CHECK(strcmp(r->comp[0], "BM1A") == 0 && strcmp(r->comp[7], "TRQ") == 0
                      && strcmp(r->table, "OEF1X") == 0,
                  "%s: CBAR component names", tag);
            CHECK(r->eid[0] == 101 && r->eid[1] == 7, "%s: CBAR element ids", tag);
            CHECK_REL(r->value[(2 * NBAR + 1) * 8 + 6], bar_force[(2 * NBAR + 1) * 8 + 6],
                      rt, "%s: CBAR mode 3 element 7 AF", tag);
        }
    }
    gm_matrix *a = f.nmatrix == 1 ? &f.matrix[0] : NULL;
    CHECK(a && strcmp(a->name, "KAAX") == 0 && a->nrow == MR && a->ncol == MC
              && a->nnz == 4 && a->precision == 8,
          "%s: matrix KAAX 4x3 with 4 nonzeros", tag);
    if (a && a->nnz == 4) {
        CHECK(a->colptr[0] == 0 && a->colptr[1] == 2 && a->colptr[2] == 2
                  && a->colptr[3] == 4,
              "%s: CSC column pointers", tag);
        CHECK(a->rowind[0] == 0 && a->rowind[1] == 3 && a->rowind[2] == 1
                  && a->rowind[3] == 2,
              "%s: CSC row indices", tag);
        CHECK(a->val[0] == 1.5 && a->val[1] == -2.25 && a->val[2] == 3.75
                  && a->val[3] == 4.5,
              "%s: CSC values", tag);
    }
    int has_lama = 0, has_oug = 0;
    for (int i = 0; i < f.ntable; i++) {
        has_lama |= strcmp(f.table[i].name, "LAMA") == 0 && f.table[i].offset >= 0
                    && f.table[i].size > 0;
        has_oug |= strcmp(f.table[i].name, "OUGV1") == 0 && f.table[i].size > 0;
    }
    CHECK(has_lama && has_oug, "%s: inventory lists LAMA and OUGV1", tag);
    gm_file_free(&f);
    unlink(path);
}

/* Options: memory close to what is asked. */
static void test_options(void)
{
    char path[512];
    tmp_path(path, sizeof path, "opt.op2");
    fixture_modes fm = basic();
    gm_err e;
    fixture_op2_write(path, 0, 4, &fm, &e);
    gm_read_opts o;
    gm_file f;
    gm_read_opts_default(&o);
    o.want_shapes = 0;
    o.want_elements = 0;
    o.want_matrices = 0;
    int rc = read_file(path, &o, &f, &e);
    CHECK(rc == 0 && f.nset == 1 && !gm_modeset_has_shapes(&f.set[0])
              && f.set[0].nelemres == 0 && f.nmatrix == 0
              && f.set[0].nmode == NM && f.set[0].npoint == NP,
          "eigenvalues only: no shapes, elements or matrices allocated");
    CHECK(rc == 0 && f.nset == 1 && f.set[0].mode[1].genmass == gmass[1],
          "eigenvalues only: LAMA still read");
    gm_file_free(&f);
    gm_read_opts_default(&o);
    o.subcase = 8;
    rc = read_file(path, &o, &f, &e);
    CHECK(rc == 0 && f.nset == 0 && f.nmatrix == 1,
          "subcase 8 filter: no mode set, the matrix still read");
    gm_file_free(&f);
    o.want_matrices = 0;
    rc = read_file(path, &o, &f, &e);
    CHECK(rc == GMSS_E_NOTFOUND && f.nset == 0, "subcase 8 filter, no matrices: "
          "no modes (%s)", e.msg);
    gm_file_free(&f);
    o.subcase = 7;
    o.want_matrices = 1;
    rc = read_file(path, &o, &f, &e);
    CHECK(rc == 0 && f.nset == 1 && f.set[0].subcase == 7, "subcase 7 filter");
    gm_file_free(&f);
    rc = gm_op2_read(path, NULL, &f, NULL);
    CHECK(rc == 0, "NULL error pointer accepted");
    gm_file_free(&f);
    unlink(path);
}

static int has_notice(const gm_file *f, const char *a, const char *b)
{
    for (int i = 0; i < f->nnotice; i++)
        if (strstr(f->notice[i], a) && (!b || strstr(f->notice[i], b)))
            return 1;
    return 0;
}

/* Layouts seen in real files (pyNastran's model collection, session 6):
 * MSC 2014+ version records, GEOM1 GRID in double precision, tables whose
 * trailer reads like a matrix's, a static subcase repeated (superelements,
 * design cycles). */
static void test_layouts(int big, int wb)
{
    char path[512];
    tmp_path(path, sizeof path, "layouts.op2");
    gm_err e;
    gm_file f;
    /* MSC 2014+: the header's and every table's version record */
    fixture_modes fm = basic();
    fm.msc_version = "20211";
    gm_err_clear(&e);
    CHECK(fixture_op2_write(path, big, wb, &fm, &e) == 0, "write: %s", e.msg);
    int rc = read_file(path, NULL, &f, &e);
    int same = rc == 0 && f.nset == 1 && f.set[0].nmode == NM
               && f.set[0].npoint == NP && f.nmatrix == 1
               && f.set[0].nelemres == 1;
    for (int k = 0; same && k < NM; k++)
        same = f.set[0].mode[k].genmass == gmass[k];
    for (int k = 0; same && k < NM; k++)
        for (int i = 0; same && i < NP; i++) {
            int at = gm_modeset_point_index(&f.set[0], pid[i]);
            for (int c = 0; same && c < 6; c++) {
                double want = shape[(k * NP + i) * 6 + c];
                if (wb == 4)
                    want = (double)(float)want;
                same = at >= 0 && gm_shape_at(&f.set[0],
                                              ((size_t)k * NP + (size_t)at) * 6
                                                  + (size_t)c) == want;
            }
        }
    CHECK(same, "big=%d wb=%d MSC 2021.1 version records: modes, LAMA, "
          "shapes, CBAR forces and the matrix read as without them (%s)",
          big, wb, rc ? e.msg : "");
    if (wb == 4)
        CHECK(rc == 0 && strcmp(f.variant, "MSC 2021.1") == 0,
              "big=%d: variant \"%s\" names the version", big, f.variant);
    gm_file_free(&f);

    /* GEOM1 GRID, single and double precision; 8 double-precision cards
     * are 352 bytes = 11 single-precision cards, which the reader must not
     * take for those */
    enum { NG = 8 };
    int32_t gid[NG] = { 11, 3, 25, 4, 99, 7, 8, 12 };
    double gx[NG * 3];
    for (int g = 0; g < NG * 3; g++)
        gx[g] = 0.1 * (g + 1) - 1.0 / 3.0 + 1e-9 * g;
    for (int dp = 0; dp < 2; dp++) {
        fm = basic();
        fm.ngrid = NG;
        fm.grid_id = gid;
        fm.grid_x = gx;
        fm.grid_dp = dp;
        fixture_op2_write(path, big, wb, &fm, &e);
        rc = read_file(path, NULL, &f, &e);
        int ok = rc == 0 && f.ngrid == NG && f.nset == 1;
        for (int g = 0; ok && g < NG; g++) {
            ok = f.grid[g].id == gid[g] && f.grid[g].cd == gid[g] % 3
                 && f.grid[g].cp == 0;
            for (int c = 0; ok && c < 3; c++) {
                double want = gx[3 * g + c];
                if (!dp && wb == 4)
                    want = (double)(float)want;
                ok = f.grid[g].x[c] == want;
            }
        }
        CHECK(ok, "big=%d wb=%d GEOM1 GRID key 4501 45 %s: %d grids, ids, "
              "cd and coordinates %s (%s)", big, wb, dp ? "1120001" : "1", NG,
              dp || wb == 8 ? "to the bit" : "as float32",
              rc ? e.msg : "");
        gm_file_free(&f);
    }

    /* a table with a matrix's trailer that is not a matrix: skipped */
    for (int like = 1; like <= 2; like++) {
        fm = basic();
        fm.unknown_table = "CSTM";
        fm.unknown_matrix_like = like;
        fixture_op2_write(path, big, wb, &fm, &e);
        rc = read_file(path, NULL, &f, &e);
        CHECK(rc == 0 && f.nset == 1 && f.nmatrix == 1
                  && strcmp(f.matrix[0].name, "KAAX") == 0
                  && has_notice(&f, "CSTM", "not a matrix"),
              "big=%d wb=%d CSTM with a matrix-like trailer and %s: "
              "skipped with a notice, KAAX still read (%s)", big, wb,
              like == 1 ? "an ordinary record" : "no records",
              rc ? e.msg : "");
        gm_file_free(&f);
    }

    /* complex eigenvectors beside a real LAMA (as in pyNastran's
     * mass_spring_damper file): real parts kept, frequencies from the
     * imaginary parts of their own eigenvalues, LAMA's values not applied */
    fm = basic();
    fm.complex_vectors = 1;
    fm.nbar = 0;
    fixture_op2_write(path, big, wb, &fm, &e);
    rc = read_file(path, NULL, &f, &e);
    same = rc == 0 && f.nset == 1 && f.set[0].nmode == NM
           && has_notice(&f, "complex eigenvectors", NULL);
    for (int k = 0; same && k < NM; k++) {
        double om = sqrt(eig[k]);
        if (wb == 4)
            om = (double)(float)om;
        same = f.set[0].mode[k].radians == om && isnan(f.set[0].mode[k].genmass);
    }
    for (int k = 0; same && k < NM; k++)
        for (int i = 0; same && i < NP; i++) {
            int at = gm_modeset_point_index(&f.set[0], pid[i]);
            double want = shape[(k * NP + i) * 6 + 2];
            if (wb == 4)
                want = (double)(float)want;
            same = at >= 0 && gm_shape_at(&f.set[0],
                                          ((size_t)k * NP + (size_t)at) * 6
                                              + 2) == want;
        }
    CHECK(same, "big=%d wb=%d complex eigenvectors with a real LAMA: real "
          "parts, omega = |imaginary part|, generalized masses NaN, not "
          "LAMA's (%s)", big, wb, rc ? e.msg : "");
    gm_file_free(&f);

    /* a static subcase repeated in the table: the first kept */
    enum { NS = 4 };
    const int32_t sid[NS] = { 2, 5, 9, 14 };
    memset(&fm, 0, sizeof fm);
    fm.npoint = NS;
    fm.point_id = sid;
    fm.static_dup = 3;
    fixture_op2_write(path, big, wb, &fm, &e);
    gm_read_opts o;
    gm_read_opts_default(&o);
    o.want_results = 1;
    rc = read_file(path, &o, &f, &e);
    int ok = rc == 0 && f.results && f.results->nset == 1
             && f.results->set[0].ngridres == 1
             && f.results->set[0].gridres[0].npoint == NS;
    for (int i = 0; ok && i < NS; i++) {
        const gm_gridres *gr = &f.results->set[0].gridres[0];
        ok = gr->point[i].id == sid[i];
        for (int c = 0; ok && c < 6; c++) {
            double want = fixture_op2_shape_value(0, i, c);
            if (wb == 4)
                want = (double)(float)want;
            ok = gr->value[i * 6 + c] == want;
        }
    }
    CHECK(ok && has_notice(&f, "subcase 1", "keeps the first"),
          "big=%d wb=%d static subcase 1 written 3 times: the first "
          "displacements kept, a notice for the others (%s)", big, wb,
          rc ? e.msg : "");
    gm_file_free(&f);
    unlink(path);
}

/* No LAMA: eigenvalues from the eigenvector record headers, genmass NAN. */
static void test_no_lama(void)
{
    char path[512];
    tmp_path(path, sizeof path, "nolama.op2");
    fixture_modes fm = basic();
    fm.with_lama = 0;
    gm_err e;
    fixture_op2_write(path, 1, 8, &fm, &e);
    gm_file f;
    int rc = read_file(path, NULL, &f, &e);
    CHECK(rc == 0 && f.nset == 1, "no LAMA: read ok (%s)", e.msg);
    if (rc == 0 && f.nset == 1) {
        CHECK_REL(f.set[0].mode[2].eigenvalue, eig[2], 1e-15,
                  "no LAMA: eigenvalue from record header");
        CHECK_REL(f.set[0].mode[2].cycles, 30.0, 1e-12, "no LAMA: cycles = sqrt(lambda)/2pi");
        CHECK(isnan(f.set[0].mode[0].genmass), "no LAMA: genmass NAN");
    }
    gm_file_free(&f);
    unlink(path);
}

/* Records longer than one 16386-word piece: entries straddle pieces. */
/* A LAMA whose header carries no subcase id (NASTRAN writes 0 there) read
 * with a subcase selected: the reader once gave its eigenvalues the
 * selected number, so subcase 99 of a file of subcase 7 answered with
 * subcase 7's modes. */
static void test_lama_subcase(void)
{
    char path[600];
    snprintf(path, sizeof path, "%s/lama_sub.op2", tmpdir);
    gm_err e;
    gm_read_opts o;
    gm_file f;
    for (int vectors = 1; vectors >= 0; vectors--) {
        fixture_modes fm = basic();
        fm.lama_no_subcase = 1;
        fm.with_vectors = vectors;
        fm.nbar = 0;          /* modal element results name a subcase too */
        fm.mat_name = NULL;   /* a matrix would make the read succeed */
        const char *what = vectors ? "LAMA (no subcase id) + eigenvectors of "
                                     "subcase 7"
                                   : "LAMA only (no subcase id)";
        CHECK(fixture_op2_write(path, 0, 4, &fm, &e) == 0, "%s written", what);
        int32_t absent = vectors ? 99 : 7, present = vectors ? 7 : 1;
        gm_read_opts_default(&o);
        o.subcase = absent;
        int rc = read_file(path, &o, &f, &e);
        CHECK(rc == GMSS_E_NOTFOUND && f.nset == 0,
              "%s, subcase %d selected: not found (rc %d, %d sets%s%d)", what,
              (int)absent, rc, (int)f.nset, f.nset ? ", the first subcase " : "",
              f.nset ? (int)f.set[0].subcase : 0);
        gm_file_free(&f);
        o.subcase = present;
        rc = read_file(path, &o, &f, &e);
        CHECK(rc == 0 && f.nset == 1 && f.set[0].subcase == present
                  && f.set[0].nmode == NM
                  && f.set[0].mode[1].genmass == gmass[1],
              "%s, subcase %d selected: its %d modes with LAMA's generalized "
              "masses (rc %d: %s)", what, (int)present, NM, rc, e.msg);
        gm_file_free(&f);
        o.subcase = 0;
        rc = read_file(path, &o, &f, &e);
        CHECK(rc == 0 && f.nset == 1 && f.set[0].subcase == present,
              "%s, no selection: subcase %d", what, (int)present);
        gm_file_free(&f);
    }
    unlink(path);
}

static void test_big_records(int big, int wb)
{
    char path[512];
    tmp_path(path, sizeof path, "big.op2");
    enum { BP = 5000 };
    static int32_t ids[BP];
    for (int i = 0; i < BP; i++)
        ids[i] = 2 * (BP - i); /* descending in the file */
    fixture_modes fm;
    memset(&fm, 0, sizeof fm);
    fm.subcase = 1;
    fm.nmode = NM;
    fm.mode_id = mode_id;
    fm.eigenvalue = eig;
    fm.with_vectors = 1;
    fm.npoint = BP;
    fm.point_id = ids;
    gm_err e;
    fixture_op2_write(path, big, wb, &fm, &e);
    gm_file f;
    int rc = read_file(path, NULL, &f, &e);
    CHECK(rc == 0 && f.nset == 1 && f.set[0].npoint == BP,
          "%s %d-bit: 5000 points over several pieces (%s)", big ? "BE" : "LE",
          wb * 8, e.msg);
    if (rc == 0 && f.nset == 1 && gm_modeset_has_shapes(&f.set[0])) {
        gm_modeset *m = &f.set[0];
        int bad = 0;
        double tol = wb == 4 ? 1e-7 : 1e-15;
        for (int k = 0; k < NM; k++)
            for (int i = 0; i < BP; i++) {
                int32_t s = gm_modeset_point_index(m, ids[i]);
                for (int c = 0; c < 6; c++) {
                    double w = fixture_op2_shape_value(k, i, c);
                    double g = gm_shape_at(m, ((size_t)k * BP + s) * 6 + c);
                    if (s < 0 || fabs(g - w) > tol * (fabs(w) + 1e-30) + 1e-30)
                        bad++;
                }
            }
        CHECK(bad == 0, "%s %d-bit: every component of 3 x 5000 points (%d off)",
              big ? "BE" : "LE", wb * 8, bad);
        CHECK(m->point[0].id == 2 && m->point[BP - 1].id == 2 * BP,
              "points sorted ascending");
    }
    gm_file_free(&f);
    unlink(path);
}

static unsigned char *slurp(const char *path, long *n);
static void spit(const char *path, const unsigned char *b, long n);

/* Long records: the table walk skips over runs of full pieces
 * (op2_record's prediction) and the values pass checks them.  The mode set
 * is the same, bit for bit, as from a read that walks every piece
 * (GMSS_OP2_PREDICT=0) and equals the written values: on regular pieces,
 * and on records with one piece split in 2 or 9 that still take one full
 * piece's bytes, so the pieces after it sit where full pieces would (the
 * prediction is wrong: with 2 parts the record's length is no whole number
 * of entries, with 9 it is, 5 entries too long, and only reading the
 * values finds out).  A NaN in a skipped piece is the same error both
 * ways. */
static void test_predict(int big, int wb)
{
    char path[512];
    tmp_path(path, sizeof path, "predict.op2");
    enum { PM = 3, PP = 30000 };
    static int32_t ids[PP], mid[PM];
    static double ev[PM], sh[PM * PP * 6];
    for (int i = 0; i < PP; i++)
        ids[i] = i + 1;
    for (int k = 0; k < PM; k++) {
        mid[k] = k + 1;
        ev[k] = 100.0 * (k + 1) * (k + 1);
        for (int i = 0; i < PP; i++)
            for (int c = 0; c < 6; c++)
                sh[((size_t)k * PP + i) * 6 + c] =
                    fixture_op2_shape_value(k, i, c);
    }
    fixture_modes fm;
    memset(&fm, 0, sizeof fm);
    fm.subcase = 1;
    fm.nmode = PM;
    fm.mode_id = mid;
    fm.eigenvalue = ev;
    fm.with_vectors = 1;
    fm.npoint = PP;
    fm.point_id = ids;
    fm.shape = sh;
    const char *lab = big ? (wb == 4 ? "BE/32" : "BE/64")
                          : (wb == 4 ? "LE/32" : "LE/64");
    gm_read_opts o;
    gm_read_opts_default(&o);
    const int parts[] = { 0, 2, 9 };
    for (int pi = 0; pi < 3; pi++) {
        fm.split_piece = parts[pi] ? 5 : 0; /* a piece the probes pass over */
        fm.split_parts = parts[pi];
        gm_err e;
        fixture_op2_write(path, big, wb, &fm, &e);
        for (int nt = 1; nt <= 2; nt++) {
            gm_file fp, fw;
            gm_err ep, ew;
            o.threads = nt;
            int rcp = read_file(path, &o, &fp, &ep);
            setenv("GMSS_OP2_PREDICT", "0", 1);
            int rcw = read_file(path, &o, &fw, &ew);
            unsetenv("GMSS_OP2_PREDICT");
            int ok = rcp == 0 && rcw == 0 && fp.nset == 1 && fw.nset == 1
                     && fp.set[0].npoint == PP && fw.set[0].npoint == PP
                     && gm_modeset_has_shapes(&fp.set[0])
                     && gm_modeset_has_shapes(&fw.set[0]);
            CHECK(ok, "%s, %s pieces, %d thread(s): read with and without "
                  "prediction (%s | %s)", lab,
                  parts[pi] ? (parts[pi] == 2 ? "one split in 2" : "one split "
                                                "in 9") : "regular",
                  nt, ep.msg, ew.msg);
            if (ok) {
                size_t nv = (size_t)PM * PP * 6;
                int bad = 0;
                double tol = wb == 4 ? 1e-7 : 1e-15;
                for (size_t k = 0; k < nv; k++)
                    bad += fabs(gm_shape_at(&fp.set[0], k) - sh[k])
                           > tol * fabs(sh[k]) + 1e-30;
                size_t ep, ew2;
                const void *vp = shape_bytes(&fp.set[0], &ep);
                const void *vw = shape_bytes(&fw.set[0], &ew2);
                CHECK(bad == 0 && ep == ew2 && memcmp(vp, vw, nv * ep) == 0,
                      "%s, split %d, %d thread(s): the values written, the "
                      "same bit for bit both ways (%d off)", lab, parts[pi],
                      nt, bad);
            }
            gm_file_free(&fp);
            gm_file_free(&fw);
        }
    }
    /* a NaN well inside a run of skipped pieces (mode 2, point 20001) */
    fm.split_piece = 0;
    fm.split_parts = 0;
    sh[((size_t)1 * PP + 20000) * 6 + 2] = NAN;
    gm_err e, ep, ew;
    fixture_op2_write(path, big, wb, &fm, &e);
    gm_file fp, fw;
    o.threads = 2;
    int rcp = read_file(path, &o, &fp, &ep);
    setenv("GMSS_OP2_PREDICT", "0", 1);
    int rcw = read_file(path, &o, &fw, &ew);
    unsetenv("GMSS_OP2_PREDICT");
    gm_file_free(&fp);
    gm_file_free(&fw);
    CHECK(rcp == GMSS_E_NUMERIC && rcw == GMSS_E_NUMERIC
              && strstr(ep.msg, "mode 2 point 20001 T3 is NaN")
              && strcmp(ep.msg, ew.msg) == 0,
          "%s: a NaN in a skipped piece: the same error with and without "
          "prediction (%s | %s)", lab, ep.msg, ew.msg);
    sh[((size_t)1 * PP + 20000) * 6 + 2] = fixture_op2_shape_value(1, 20000, 2);
    unlink(path);
}


/* The eigenvector loops decode entries in blocks (4 at a time on AVX2):
 * a NaN or a changed point id at each position of the first two blocks of
 * mode 2, in a 32-bit little-endian file, is reported exactly as by the
 * one-entry path (point, component, byte); the other values are the
 * file's.  Run as well with GMSS_OP2_SCALAR=1 and GMSS_OP2_STREAM=1
 * (meson tests op2_scalar, op2_stream). */
static void test_block_positions(void)
{
    char path[512];
    tmp_path(path, sizeof path, "blocks.op2");
    enum { BM = 2, BQ = 13 };
    static const char *const cn[6] = { "T1", "T2", "T3", "R1", "R2", "R3" };
    int32_t ids[BQ], mid[BM] = { 1, 2 };
    double ev[BM] = { 400.0, 900.0 }, sh[BM * BQ * 6];
    for (int i = 0; i < BQ; i++)
        ids[i] = 1000 + 7 * i;
    fixture_modes fm;
    memset(&fm, 0, sizeof fm);
    fm.subcase = 1;
    fm.nmode = BM;
    fm.mode_id = mid;
    fm.eigenvalue = ev;
    fm.with_vectors = 1;
    fm.npoint = BQ;
    fm.point_id = ids;
    fm.shape = sh;
    int ok_nan = 1, ok_id = 1, ok_vals = 1;
    char why[600] = "";
    for (int pos = 0; pos < 8; pos++) {
        for (size_t k = 0; k < (size_t)BM * BQ * 6; k++)
            sh[k] = fixture_op2_shape_value((int32_t)(k / (BQ * 6)),
                                            (int64_t)(k / 6 % BQ), (int)(k % 6));
        int c = pos % 6;
        sh[((size_t)1 * BQ + (size_t)pos) * 6 + (size_t)c] = NAN;
        gm_err e;
        gm_err_clear(&e);
        fixture_op2_write(path, 0, 4, &fm, &e);
        gm_file f;
        int rc = read_file(path, NULL, &f, &e);
        char want[96];
        snprintf(want, sizeof want, "mode 2 point %d %s is NaN", ids[pos],
                 cn[c]);
        if (rc != GMSS_E_NUMERIC || !strstr(e.msg, want)) {
            ok_nan = 0;
            snprintf(why, sizeof why, "NaN at %d: rc %d %s", pos, rc, e.msg);
        }
        gm_file_free(&f); /* after an error too */

        /* no NaN; mode 2's entry pos given the id of the next point */
        sh[((size_t)1 * BQ + (size_t)pos) * 6 + (size_t)c] =
            fixture_op2_shape_value(1, pos, c);
        fixture_op2_write(path, 0, 4, &fm, &e);
        rc = read_file(path, NULL, &f, &e);
        /* every value the file's (each a float) */
        for (int k = 0; !rc && k < BM; k++)
            for (int i = 0; i < BQ; i++)
                for (int cc = 0; cc < 6; cc++)
                    if (gm_shape_at(&f.set[0], ((size_t)k * BQ + (size_t)i) * 6
                                                   + (size_t)cc)
                        != (double)(float)sh[((size_t)k * BQ + (size_t)i) * 6
                                             + (size_t)cc])
                        ok_vals = 0;
        if (rc)
            ok_vals = 0;
        gm_file_free(&f);
        long n = 0;
        unsigned char *b = slurp(path, &n);
        /* the word 10 id + 1 of point pos: its second occurrence (mode 2) */
        uint32_t w = (uint32_t)ids[pos] * 10 + 1, w2 = (uint32_t)(ids[pos] + 1) * 10 + 1;
        int seen = 0, patched = 0;
        for (long q = 0; b && q + 4 <= n && !patched; q += 4) {
            uint32_t x;
            memcpy(&x, b + q, 4);
            if (x == w && ++seen == 2) {
                memcpy(b + q, &w2, 4);
                patched = 1;
            }
        }
        if (patched)
            spit(path, b, n);
        free(b);
        rc = read_file(path, NULL, &f, &e);
        snprintf(want, sizeof want, "mode 2: point %d where mode 1 has point "
                 "%d", ids[pos] + 1, ids[pos]);
        if (!patched || rc != GMSS_E_FORMAT || !strstr(e.msg, want)) {
            ok_id = 0;
            snprintf(why, sizeof why, "id at %d: patched %d rc %d %s", pos,
                     patched, rc, e.msg);
        }
        gm_file_free(&f);
    }
    CHECK(ok_nan, "blocks: a NaN at each of 8 positions is named (%s)", why);
    CHECK(ok_id, "blocks: a changed point id at each of 8 positions is named "
          "(%s)", why);
    CHECK(ok_vals, "blocks: every other read gives the file's values");
    unlink(path);
}

/* Values split over threads (gm_read_opts.threads): the same mode set as a
 * serial read, bit for bit, and both equal to the fixture's closed form;
 * with NaN in two modes that different threads decode, the error is the
 * lowest mode's, as the serial read reports it. */
static void test_threads(int big, int wb)
{
    char path[512];
    tmp_path(path, sizeof path, "threads.op2");
    enum { TM = 7, TP = 3000 };
    static int32_t ids[TP], mid[TM];
    static double ev[TM], sh[TM * TP * 6];
    for (int i = 0; i < TP; i++)
        ids[i] = 3 * i + 1;
    for (int k = 0; k < TM; k++) {
        mid[k] = k + 1;
        ev[k] = 100.0 * (k + 1) * (k + 1);
        for (int i = 0; i < TP; i++)
            for (int c = 0; c < 6; c++)
                sh[((size_t)k * TP + i) * 6 + c] =
                    fixture_op2_shape_value(k, i, c);
    }
    fixture_modes fm;
    memset(&fm, 0, sizeof fm);
    fm.subcase = 1;
    fm.nmode = TM;
    fm.mode_id = mid;
    fm.eigenvalue = ev;
    fm.with_vectors = 1;
    fm.npoint = TP;
    fm.point_id = ids;
    fm.shape = sh;
    gm_err e;
    fixture_op2_write(path, big, wb, &fm, &e);
    const char *lab = big ? (wb == 4 ? "BE/32" : "BE/64")
                          : (wb == 4 ? "LE/32" : "LE/64");
    gm_read_opts o;
    gm_read_opts_default(&o);
    gm_file f1, f4;
    o.threads = 1;
    int rc1 = read_file(path, &o, &f1, &e);
    o.threads = 4;
    int rc4 = read_file(path, &o, &f4, &e);
    CHECK(rc1 == 0 && rc4 == 0 && f1.nset == 1 && f4.nset == 1,
          "%s: 7 modes read serially and over 4 threads (%s)", lab, e.msg);
    if (!rc1 && !rc4 && f1.nset == 1 && f4.nset == 1) {
        const gm_modeset *a = &f1.set[0], *b = &f4.set[0];
        size_t nv = (size_t)TM * TP * 6;
        size_t ea, eb;
        const void *va = shape_bytes(a, &ea), *vb = shape_bytes(b, &eb);
        CHECK(va && vb && ea == eb && memcmp(va, vb, nv * ea) == 0,
              "%s: threaded shapes equal the serial ones bit for bit", lab);
        int bad = 0;
        double tol = wb == 4 ? 1e-7 : 1e-15;
        for (size_t k = 0; vb && k < nv; k++)
            bad += fabs(gm_shape_at(b, k) - sh[k]) > tol * fabs(sh[k]) + 1e-30;
        CHECK(bad == 0, "%s: threaded shapes equal the written ones (%d off)",
              lab, bad);
    }
    gm_file_free(&f1);
    gm_file_free(&f4);

    /* NaN in modes 6 and 2 (threads 3 and 1 of 4 decode them) */
    sh[((size_t)5 * TP + 2000) * 6 + 1] = NAN;
    sh[((size_t)1 * TP + 10) * 6 + 3] = NAN;
    fixture_op2_write(path, big, wb, &fm, &e);
    gm_err e1, e4;
    o.threads = 1;
    rc1 = read_file(path, &o, &f1, &e1);
    gm_file_free(&f1);
    o.threads = 4;
    rc4 = read_file(path, &o, &f4, &e4);
    gm_file_free(&f4);
    CHECK(rc1 == GMSS_E_NUMERIC && rc4 == GMSS_E_NUMERIC
              && strstr(e4.msg, "mode 2 point 31 R1 is NaN")
              && strcmp(e1.msg, e4.msg) == 0,
          "%s: NaN in modes 2 and 6: the threaded error is mode 2's, as the "
          "serial one (%s | %s)", lab, e1.msg, e4.msg);
    /* the byte the message names holds that NaN */
    const char *at = strstr(e4.msg, ": byte ");
    long n = 0, off = at ? atol(at + 7) : -1;
    unsigned char *b = slurp(path, &n);
    int isnan_there = 0;
    if (b && off >= 0 && off + wb <= n) {
        unsigned char w[8];
        for (int i = 0; i < wb; i++)
            w[i] = b[off + (big ? wb - 1 - i : i)];
        if (wb == 4) {
            float x;
            memcpy(&x, w, 4);
            isnan_there = isnan(x);
        } else {
            double x;
            memcpy(&x, w, 8);
            isnan_there = isnan(x);
        }
    }
    free(b);
    CHECK(isnan_there, "%s: the file holds a NaN at the byte the error names "
          "(%ld)", lab, off);

    /* mode 6's point 2001 (file entry 2000) given another id: mode index 5
     * starts the last of 4 threads' ranges, whose ids are compared with
     * the first mode's only after the join; the error is the serial one.
     * The entry is found from a NaN's byte offset, then the NaN undone. */
    sh[((size_t)1 * TP + 10) * 6 + 3] = fixture_op2_shape_value(1, 10, 3);
    sh[((size_t)5 * TP + 2000) * 6 + 1] = fixture_op2_shape_value(5, 2000, 1);
    sh[((size_t)5 * TP + 2000) * 6 + 0] = NAN;
    fixture_op2_write(path, big, wb, &fm, &e);
    o.threads = 1;
    rc1 = read_file(path, &o, &f1, &e1);
    gm_file_free(&f1);
    at = strstr(e1.msg, ": byte ");
    long ent_off = at ? atol(at + 7) - 2 * wb : -1; /* T1 is word 3 */
    sh[((size_t)5 * TP + 2000) * 6 + 0] = fixture_op2_shape_value(5, 2000, 0);
    fixture_op2_write(path, big, wb, &fm, &e);
    b = slurp(path, &n);
    int patched = 0;
    if (rc1 == GMSS_E_NUMERIC && b && ent_off > 0 && ent_off + wb <= n) {
        int64_t w = (int64_t)(ids[2000] + 1) * 10 + 1; /* id 6002, device 1 */
        for (int i = 0; i < wb; i++)
            b[ent_off + (big ? wb - 1 - i : i)] = (unsigned char)(w >> (8 * i));
        spit(path, b, n);
        patched = 1;
    }
    free(b);
    o.threads = 1;
    rc1 = read_file(path, &o, &f1, &e1);
    gm_file_free(&f1);
    o.threads = 4;
    rc4 = read_file(path, &o, &f4, &e4);
    gm_file_free(&f4);
    CHECK(patched && rc1 == GMSS_E_FORMAT && rc4 == GMSS_E_FORMAT
              && strstr(e4.msg, "mode 6: point 6002 where mode 1 has point "
                                "6001")
              && strcmp(e1.msg, e4.msg) == 0,
          "%s: a point id changed in mode 6, which starts a thread's range: "
          "the serial error over 4 threads (%s | %s)", lab, e1.msg, e4.msg);
    unlink(path);
}

/* ---- bad input ---- */

static unsigned char *slurp(const char *path, long *n)
{
    FILE *fp = fopen(path, "rb");
    if (!fp)
        return NULL;
    fseek(fp, 0, SEEK_END);
    *n = ftell(fp);
    fseek(fp, 0, SEEK_SET);
    unsigned char *b = malloc((size_t)*n + 1);
    if (b && fread(b, 1, (size_t)*n, fp) != (size_t)*n) {
        free(b);
        b = NULL;
    }
    fclose(fp);
    return b;
}

static void spit(const char *path, const unsigned char *b, long n)
{
    FILE *fp = fopen(path, "wb");
    if (fp) {
        if (n > 0)
            fwrite(b, 1, (size_t)n, fp);
        fclose(fp);
    }
}

/* Offset of the leading length of the largest Fortran block (a walk written
 * here, independent of the reader). */
static long largest_block(const unsigned char *b, long n)
{
    long pos = 0, best = -1, bestlen = -1;
    while (pos + 8 <= n) {
        int32_t len;
        memcpy(&len, b + pos, 4);
        if (len < 0 || pos + 8 + len > n)
            break;
        if (len > bestlen) {
            bestlen = len;
            best = pos;
        }
        pos += 8 + len;
    }
    return best;
}

static void expect_fail(const char *what, const char *path, int want_status,
                        const char *must1, const char *must2)
{
    gm_file f;
    gm_err e;
    int rc = read_file(path, NULL, &f, &e);
    CHECK(rc != 0 && (want_status == 0 || rc == want_status),
          "%s: status %d (%s)", what, rc, e.msg);
    CHECK(strstr(e.msg, path) != NULL, "%s: message names the file", what);
    CHECK(!must1 || strstr(e.msg, must1), "%s: message says '%s'", what,
          must1 ? must1 : "");
    CHECK(!must2 || strstr(e.msg, must2), "%s: message says '%s'", what,
          must2 ? must2 : "");
    gm_file_free(&f);
}

static void test_bad_input(void)
{
    char good[512], path[512];
    tmp_path(good, sizeof good, "good.op2");
    tmp_path(path, sizeof path, "bad.op2");
    fixture_modes fm = basic();
    fm.mat_name = NULL;
    static int32_t ids[200];
    for (int i = 0; i < 200; i++)
        ids[i] = i + 1;
    fm.npoint = 200; /* the OUGV1 data blocks are the largest */
    fm.point_id = ids;
    fm.shape = NULL;
    fm.nbar = 0;
    gm_err e;
    fixture_op2_write(good, 0, 4, &fm, &e);
    long n = 0;
    unsigned char *b = slurp(good, &n);
    CHECK(b && n > 1000, "fixture bytes read back (%ld)", n);
    if (!b)
        return;

    spit(path, b, 0);
    expect_fail("empty file", path, GMSS_E_FORMAT, "empty", NULL);
    expect_fail("a directory", tmpdir, GMSS_E_IO, "directory", NULL);
    tmp_path(path, sizeof path, "missing.op2");
    expect_fail("missing file", path, GMSS_E_IO, NULL, NULL);
    tmp_path(path, sizeof path, "bad.op2");

    unsigned char junk[16] = "hello, world!!!";
    spit(path, junk, 16);
    expect_fail("not an OP2", path, GMSS_E_FORMAT, "byte 0", NULL);

    spit(path, b, n / 2);
    expect_fail("truncated at half", path, GMSS_E_FORMAT, "byte", "table");
    spit(path, b, n - 3);
    expect_fail("truncated by 3 bytes", path, GMSS_E_FORMAT, "byte", NULL);

    long big = largest_block(b, n); /* an OUGV1 or OEF1X data block */
    CHECK(big > 0, "largest block found at %ld", big);
    spit(path, b, big + 4 + 50);
    expect_fail("table cut mid-record", path, GMSS_E_FORMAT, "byte", "OUGV1");

    unsigned char *c = malloc((size_t)n);
    memcpy(c, b, (size_t)n);
    int32_t len;
    memcpy(&len, c + big, 4);
    len += 8;
    memcpy(c + big, &len, 4);
    spit(path, c, n);
    char at[64];
    snprintf(at, sizeof at, "byte %ld", big);
    expect_fail("record length that lies (Fortran length)", path, GMSS_E_FORMAT,
                at, "disagree");

    memcpy(c, b, (size_t)n);
    int32_t words; /* the word-count marker before the block: [4][n][4] */
    memcpy(&words, c + big - 8, 4);
    words -= 1;
    memcpy(c + big - 8, &words, 4);
    spit(path, c, n);
    expect_fail("record length that lies (word count)", path, GMSS_E_FORMAT,
                "word-count", "OUGV1");
    free(c);
    free(b);

    /* unknown table: skipped with a notice, the rest read */
    fixture_modes fu = basic();
    fu.unknown_table = "XYZTAB";
    fixture_op2_write(path, 1, 4, &fu, &e);
    gm_file f;
    int rc = read_file(path, NULL, &f, &e);
    int noticed = 0, listed = 0;
    for (int i = 0; rc == 0 && i < f.nnotice; i++)
        noticed |= strstr(f.notice[i], "XYZTAB") != NULL;
    for (int i = 0; rc == 0 && i < f.ntable; i++)
        listed |= strcmp(f.table[i].name, "XYZTAB") == 0;
    CHECK(rc == 0 && noticed && listed && f.nset == 1,
          "unknown table skipped with a notice and listed");
    gm_file_free(&f);

    /* a file without modes */
    fixture_modes f0;
    memset(&f0, 0, sizeof f0);
    f0.unknown_table = "XYZTAB";
    fixture_op2_write(path, 0, 8, &f0, &e);
    expect_fail("file without modes", path, GMSS_E_NOTFOUND, "no modes", NULL);

    /* NaN in a shape: the error names where */
    fixture_modes fnan = basic();
    static double sh[NM * NP * 6];
    memcpy(sh, shape, sizeof sh);
    sh[(1 * NP + 4) * 6 + 4] = NAN; /* mode 2, point 40, R2 */
    fnan.shape = sh;
    fixture_op2_write(path, 0, 4, &fnan, &e);
    expect_fail("NaN in a shape", path, GMSS_E_NUMERIC, "mode 2 point 40 R2",
                "OUGV1");

    /* SORT2 eigenvectors: a clear unsupported error */
    fixture_modes fs = basic();
    fs.sort2 = 1;
    fixture_op2_write(path, 0, 4, &fs, &e);
    expect_fail("SORT2 eigenvectors", path, GMSS_E_UNSUPPORTED, "SORT2", NULL);
    unlink(path);
    unlink(good);

    unsigned char s1[12] = { 4, 0, 0, 0, 3, 0, 0, 0, 4, 0, 0, 0 };
    unsigned char s2[20] = { 0, 0, 0, 8, 0, 0, 0, 0, 0, 0, 0, 2, 0, 0, 0, 8 };
    CHECK(gm_op2_sniff(s1, 12) == 1 && gm_op2_sniff(s2, 16) == 1
              && gm_op2_sniff(junk, 16) == 0 && gm_op2_sniff(s1, 3) == 0,
          "sniff: LE 32-bit and BE 64-bit headers yes, text no");
}

/* ---- content checks: record-aware mutations of the basic fixture ----
 * Each case changes the content of one record of a valid file (the
 * framing stays valid, record numbers renumbered where a group is removed
 * or added: tests/fuzz/op2_records.h), so only the reader's consistency
 * checks can catch it.  Every one used to read "successfully" (issue 21:
 * a dropped or duplicated mode, LAMA overriding the eigenvector headers,
 * element results filled with NaN). */

/* MUT_LAMA: LAMA entry `word` gets eigenvalue rval with its radians and
 * cycles (a consistent entry, so only the cross-check can see it) */
typedef enum { MUT_WORD, MUT_REAL, MUT_LAMA, MUT_REMOVE, MUT_DUP } mut_kind;

typedef struct mutation {
    const char *what;
    mut_kind kind;
    const char *table;
    int64_t k;          /* record number */
    int64_t word;       /* word of its first piece (MUT_WORD / MUT_REAL) */
    int64_t ival;
    double rval;
    int status;
    const char *must1, *must2;
} mutation;

/* The fixture bytes b (n) with mutation u applied, written to path; 0 when
 * the record was found. */
static int apply_mutation(const unsigned char *b, long n, const mutation *u,
                          const char *path)
{
    op2r_file f;
    if (op2r_scan(b, n, &f))
        return -1;
    int64_t cap = 2 * (int64_t)n, len = n;
    unsigned char *c = malloc((size_t)cap);
    memcpy(c, b, (size_t)n);
    int32_t i = op2r_find(&f, u->table, 0, u->k);
    int rc = i < 0 ? -1 : 0;
    if (!rc && (u->kind == MUT_WORD || u->kind == MUT_REAL)) {
        int64_t at = op2r_word_at(&f, i, u->word);
        rc = at < 0 ? -1 : 0;
        if (!rc && u->kind == MUT_WORD)
            op2r_put_word(&f, c + at, u->ival);
        else if (!rc)
            op2r_put_real(&f, c + at, u->rval);
    } else if (!rc && u->kind == MUT_LAMA) {
        int64_t at = op2r_word_at(&f, i, 7 * u->word + 4);
        rc = at < 0 ? -1 : 0;
        double om = sqrt(fabs(u->rval));
        if (!rc) {
            op2r_put_real(&f, c + at - 2 * f.wb, u->rval);
            op2r_put_real(&f, c + at - f.wb, om);
            op2r_put_real(&f, c + at, om / 6.283185307179586476925286766559);
        }
    } else if (!rc && u->kind == MUT_REMOVE) {
        op2r_remove(&f, c, &len, i);
    } else if (!rc) {
        rc = op2r_duplicate_pair(&f, c, &len, cap, i);
    }
    if (!rc)
        spit(path, c, len);
    free(c);
    op2r_free(&f);
    return rc;
}

/* ---- element forces read as floats (gm_read_opts.elem_float, issue 20)
 * The float route must hold exactly the floats the double route's
 * gm_elemres_narrow leaves (bit for bit), in the mode set's mode order
 * (here the OEF1X headers of modes 1 and 3 are swapped, so the reader's
 * reordering runs), checked against the fixture's own force table; a 64-bit
 * file and the GRID-word layouts stay double. */
static void check_float_route(const char *tag, const char *path, int wb,
                              const double *want, int swapped)
{
    gm_read_opts o;
    gm_read_opts_default(&o);
    gm_file fd, ff;
    gm_err e;
    int rc = read_file(path, &o, &fd, &e);
    CHECK(rc == 0, "%s: double route read (%s)", tag, e.msg);
    o.elem_float = 1;
    int rc2 = read_file(path, &o, &ff, &e);
    CHECK(rc2 == 0, "%s: float route read (%s)", tag, e.msg);
    if (rc || rc2) {
        gm_file_free(&fd);
        gm_file_free(&ff);
        return;
    }
    int nblk = 0, nfl = 0, same = 1;
    for (int32_t s = 0; s < fd.nset && s < ff.nset; s++)
        for (int32_t b = 0; b < fd.set[s].nelemres &&
                        b < ff.set[s].nelemres; b++) {
            gm_elemres *d = &fd.set[s].elemres[b];
            const gm_elemres *f = &ff.set[s].elemres[b];
            size_t n = (size_t)d->nmode * (size_t)d->nitem * (size_t)d->ncomp;
            nblk++;
            nfl += f->value32 != NULL;
            if (fd.word_bytes == 8 || strcmp(d->comp[0], "GRID") == 0)
                same &= f->value != NULL && f->value32 == NULL && d->value &&
                        memcmp(f->value, d->value, n * sizeof(double)) == 0;
            else
                same &= gm_elemres_narrow(d) && f->value == NULL &&
                        f->value32 &&
                        memcmp(f->value32, d->value32, n * sizeof(float)) == 0;
            same &= f->nmode == d->nmode && f->nitem == d->nitem &&
                    memcmp(f->eid, d->eid, (size_t)f->nitem * sizeof *f->eid)
                        == 0;
        }
    CHECK(fd.word_bytes == wb, "%s: %d-byte words", tag, fd.word_bytes);
    CHECK(same && nblk > 0, "%s: %d element blocks, %d as floats: the "
          "narrowed doubles bit for bit (64-bit and GRID-word layouts "
          "double)", tag, nblk, nfl);
    if (want && ff.nset == 1 && ff.set[0].nelemres == 1) {
        const gm_elemres *f = &ff.set[0].elemres[0];
        int ok = f->nmode == NM && f->nitem == NBAR && f->ncomp == 8;
        for (int k = 0; ok && k < NM; k++) {
            int src = swapped && k != 1 ? 2 - k : k; /* file order 3 2 1 */
            for (int i = 0; i < NBAR * 8; i++)
                ok &= gm_elemres_at(f, (size_t)(k * NBAR * 8 + i)) ==
                      want[(src * NBAR) * 8 + i];
        }
        CHECK(ok, "%s: values in the mode set's order = the fixture's "
              "forces", tag);
    }
    gm_file_free(&fd);
    gm_file_free(&ff);
}

static void test_float_read(int big, int wb)
{
    char good[512], path[512], tag[64];
    snprintf(tag, sizeof tag, "float route %s/%d-bit", big ? "BE" : "LE",
             wb * 8);
    tmp_path(good, sizeof good, "float_good.op2");
    tmp_path(path, sizeof path, "float_swap.op2");
    fixture_modes fm = basic();
    gm_err e;
    CHECK(fixture_op2_write(good, big, wb, &fm, &e) == 0, "%s: fixture", tag);
    check_float_route(tag, good, wb, bar_force, 0);
    long n = 0;
    unsigned char *b = slurp(good, &n);
    if (!b)
        return;
    /* OEF1X headers -3 (mode 1) and -7 (mode 3): mode ids swapped */
    const mutation m1 = { "swap", MUT_WORD, "OEF1X", -3, 4, 3, 0, 0, 0, 0 };
    const mutation m2 = { "swap", MUT_WORD, "OEF1X", -7, 4, 1, 0, 0, 0, 0 };
    int rc = apply_mutation(b, n, &m1, path);
    free(b);
    b = rc ? NULL : slurp(path, &n);
    rc = b ? apply_mutation(b, n, &m2, path) : -1;
    free(b);
    CHECK(rc == 0, "%s: OEF1X mode headers swapped", tag);
    if (!rc) {
        char t2[96];
        snprintf(t2, sizeof t2, "%s, element modes 3 2 1", tag);
        check_float_route(t2, path, wb, bar_force, 1);
    }
    unlink(good);
    unlink(path);
}

/* ---- element forces left in the file (gm_read_opts.elem_index, issue
 * 20): an indexed read holds no values; the row-block source
 * (io/elemsrc.h) must return the floats the float route holds, bit for bit,
 * for whole blocks, ranges cutting entries and pieces, the last row alone,
 * in the mode set's order (the swapped-header file), and refuse a range
 * past the end.  The big file is written with 146-word pieces (entries of
 * 9 words straddle them). */
static int index_rows_match(const char *tag, const char *path)
{
    gm_read_opts o;
    gm_read_opts_default(&o);
    o.elem_float = 1;
    gm_file ff, fi;
    gm_err e;
    int rc = read_file(path, &o, &ff, &e);
    o.elem_float = 0;
    o.elem_index = 1;
    int rc2 = read_file(path, &o, &fi, &e);
    CHECK(rc == 0 && rc2 == 0, "%s: float and indexed reads (%s)", tag,
          e.msg);
    int ok = rc == 0 && rc2 == 0 && ff.nset == fi.nset, nidx = 0;
    for (int32_t s = 0; ok && s < fi.nset; s++) {
        const gm_modeset *mf = &ff.set[s], *mi = &fi.set[s];
        gm_elemsrc_op2 so;
        gm_elem_source src;
        ok &= gm_elemsrc_op2_open(path, mi, &so, &src, &e) == 0;
        for (int32_t b = 0; ok && b < mi->nelemres; b++) {
            const gm_elemres *rf = &mf->elemres[b], *ri = &mi->elemres[b];
            if (!rf->value32) { /* GRID-word layouts stay held */
                ok &= ri->value != NULL && ri->ext == NULL;
                continue;
            }
            nidx++;
            ok &= !ri->value && !ri->value32 && ri->ext &&
                  ri->nmode == rf->nmode && ri->nitem == rf->nitem;
            size_t nrow = (size_t)ri->nitem * (size_t)ri->ncomp;
            size_t S = (size_t)ri->nmode;
            float *buf = malloc(S * GM_BOUND_ROW_BLOCK * sizeof *buf);
            size_t cuts[][2] = {{0, GM_BOUND_ROW_BLOCK}, {5, 1000},
                                {nrow - 1, 1}, {nrow / 3, 777},
                                {GM_BOUND_ROW_BLOCK, GM_BOUND_ROW_BLOCK}};
            for (size_t c = 0; ok && buf && c < 5; c++) {
                size_t r0 = cuts[c][0], n = cuts[c][1];
                if (r0 >= nrow)
                    continue;
                if (r0 + n > nrow)
                    n = nrow - r0;
                ok &= src.rows(src.ctx, b, r0, n, buf, &e) == 0;
                for (size_t k = 0; ok && k < S; k++)
                    ok &= memcmp(buf + k * n, rf->value32 + k * nrow + r0,
                                 n * sizeof *buf) == 0;
            }
            if (ok && buf) {
                gm_err_clear(&e);
                int bad = src.rows(src.ctx, b, nrow - 1, 2, buf, &e);
                ok &= bad == GMSS_E_ARG && strstr(e.msg, "rows") != NULL;
            }
            free(buf);
        }
        gm_elemsrc_op2_close(&so);
    }
    CHECK(ok && nidx > 0, "%s: %d indexed blocks, source rows = the float "
          "route's bit for bit (%s)", tag, nidx, ok ? "" : e.msg);
    if (rc == 0)
        gm_file_free(&ff);
    if (rc2 == 0)
        gm_file_free(&fi);
    return ok;
}

static void test_index_read(void)
{
    char good[512], path[512];
    tmp_path(good, sizeof good, "index_good.op2");
    tmp_path(path, sizeof path, "index_swap.op2");
    fixture_modes fm = basic();
    gm_err e;
    gm_err_clear(&e); /* printed below after a success too */
    CHECK(fixture_op2_write(good, 1, 4, &fm, &e) == 0, "index: fixture");
    index_rows_match("index BE/32-bit fixture", good);
    long n = 0;
    unsigned char *b = slurp(good, &n);
    const mutation m1 = { "swap", MUT_WORD, "OEF1X", -3, 4, 3, 0, 0, 0, 0 };
    const mutation m2 = { "swap", MUT_WORD, "OEF1X", -7, 4, 1, 0, 0, 0, 0 };
    int rc = b ? apply_mutation(b, n, &m1, path) : -1;
    free(b);
    b = rc ? NULL : slurp(path, &n);
    rc = b ? apply_mutation(b, n, &m2, path) : -1;
    free(b);
    if (rc == 0)
        index_rows_match("index, element modes 3 2 1", path);

    /* 3000 CBARs x 3 modes in 146-word pieces */
    enum { XS = 3, XE = 3000 };
    gm_modeset m;
    memset(&m, 0, sizeof m);
    gm_mode md[XS];
    gm_point pt[1] = {{1, GM_POINT_GRID, 0}};
    double sh[XS * 6];
    for (int k = 0; k < XS; k++) {
        md[k] = (gm_mode){k + 1, k + 1, 100.0 * (k + 1), sqrt(100.0 * (k + 1)),
                          sqrt(100.0 * (k + 1)) / 6.283185307179586, 1, 100.0 * (k + 1)};
        for (int c = 0; c < 6; c++)
            sh[k * 6 + c] = 0.5 + k + c;
    }
    gm_elemres er;
    memset(&er, 0, sizeof er);
    snprintf(er.table, sizeof er.table, "OEF1X");
    snprintf(er.etype, sizeof er.etype, "CBAR");
    er.etype_code = 34;
    er.kind = GM_RES_FORCE;
    er.ncomp = 8;
    er.nitem = XE;
    er.nmode = XS;
    static const char cn[8][GM_NAME_MAX] = {"BM1A", "BM2A", "BM1B", "BM2B",
                                           "TS1", "TS2", "AF", "TRQ"};
    er.comp = (char(*)[GM_NAME_MAX])cn;
    er.eid = malloc(XE * sizeof *er.eid);
    er.sub = calloc(XE, sizeof *er.sub);
    er.value = malloc((size_t)XS * XE * 8 * sizeof *er.value);
    for (int i = 0; er.eid && i < XE; i++)
        er.eid[i] = 10 + 3 * i;
    for (size_t i = 0; er.value && i < (size_t)XS * XE * 8; i++)
        er.value[i] = ldexp((double)((int64_t)(i * 2654435761u % 2000001) -
                                     1000000), -7); /* exact in float */
    m.subcase = 1;
    m.nmode = XS;
    m.mode = md;
    m.npoint = 1;
    m.point = pt;
    m.shape = sh;
    m.nelemres = 1;
    m.elemres = &er;
    gm_op2_write_opts wo;
    op2_write_opts_default(&wo);
    wo.force = 1;
    wo.piece_words = 146;
    tmp_path(path, sizeof path, "index_big.op2");
    rc = er.eid && er.sub && er.value
             ? op2_write_modesets(path, &m, 1, NULL, 0, &wo, &e) : -1;
    CHECK(rc == 0, "index: 3000 CBARs x 3 modes written, 146-word pieces "
          "(%s)", e.msg);
    if (rc == 0 && index_rows_match("index, 3000 CBARs in 146-word pieces",
                                    path)) {
        /* and against the values written (an independent reference) */
        gm_read_opts o;
        gm_read_opts_default(&o);
        o.elem_index = 1;
        gm_file fi;
        int ok = read_file(path, &o, &fi, &e) == 0 && fi.nset == 1;
        gm_elemsrc_op2 so;
        gm_elem_source src;
        ok = ok && gm_elemsrc_op2_open(path, &fi.set[0], &so, &src, &e) == 0;
        size_t nrow = (size_t)XE * 8;
        float *buf = malloc((size_t)XS * GM_BOUND_ROW_BLOCK * sizeof *buf);
        for (size_t r0 = 0; ok && buf && r0 < nrow; r0 += GM_BOUND_ROW_BLOCK) {
            size_t nn = nrow - r0 < GM_BOUND_ROW_BLOCK ? nrow - r0
                                                       : GM_BOUND_ROW_BLOCK;
            ok &= src.rows(src.ctx, 0, r0, nn, buf, &e) == 0;
            for (size_t k = 0; ok && k < XS; k++)
                for (size_t i = 0; i < nn; i++)
                    ok &= (double)buf[k * nn + i] == er.value[k * nrow + r0 + i];
        }
        free(buf);
        if (ok)
            gm_elemsrc_op2_close(&so);
        CHECK(ok, "index: every block = the forces written (%s)", e.msg);
        gm_file_free(&fi);
    }
    free(er.eid);
    free(er.sub);
    free(er.value);
    unlink(good);
    unlink(path);
}

static void test_content(int big, int wb)
{
    char good[512], path[512];
    tmp_path(good, sizeof good, "content_good.op2");
    tmp_path(path, sizeof path, "content.op2");
    fixture_modes fm = basic();
    gm_err e;
    CHECK(fixture_op2_write(good, big, wb, &fm, &e) == 0, "fixture written");
    long n = 0;
    unsigned char *b = slurp(good, &n);
    if (!b)
        return;
    /* OUGV1: headers -3 -5 -7 (modes 1 2 3), data -4 -6 -8, end -9;
     * LAMA: header -3, data -4 (7 words per mode); OEF1X likewise */
    const mutation cases[] = {
        { "a mode given twice (mode 2's header says mode 1)", MUT_WORD,
          "OUGV1", -5, 4, 1, 0, GMSS_E_FORMAT, "mode 1", "twice" },
        { "a (header, data) pair written twice", MUT_DUP, "OUGV1", -5, 0, 0,
          0, GMSS_E_FORMAT, "mode 2", "twice" },
        { "mode number field 0", MUT_WORD, "OUGV1", -5, 4, 0, 0,
          GMSS_E_FORMAT, "mode number 0", "record -5" },
        { "mode number field -1", MUT_WORD, "OUGV1", -7, 4, -1, 0,
          GMSS_E_FORMAT, "mode number -1", "record -7" },
        { "approach code of one mode damaged (21 -> 12, statics)", MUT_WORD,
          "OUGV1", -5, 0, 12, 0, GMSS_E_FORMAT, "approach code 12",
          "approach code 21" },
        { "approach code of one mode damaged (21 -> 91, complex)", MUT_WORD,
          "OUGV1", -7, 0, 91, 0, GMSS_E_FORMAT, "approach code 91",
          "approach code 21" },
        { "eigenvector header without its data record at the table end",
          MUT_REMOVE, "OUGV1", -8, 0, 0, 0, GMSS_E_FORMAT, "record -7",
          "no data record" },
        { "LAMA eigenvalue disagrees with the eigenvector header",
          MUT_LAMA, "LAMA", -4, 0, 0, 4500.0, GMSS_E_FORMAT, "4500",
          "39.47" },
        { "LAMA eigenvalue alone damaged (~0 Hz mode shown at 10.7 Hz)",
          MUT_REAL, "LAMA", -4, 2, 0, 4500.0, GMSS_E_FORMAT, "radians",
          "4500" },
        { "LAMA cycles inconsistent with its radians", MUT_REAL, "LAMA",
          -4, 7 + 4, 0, 12345.0, GMSS_E_FORMAT, "12345", "cycles" },
        { "LAMA radians inconsistent with its eigenvalue", MUT_REAL, "LAMA",
          -4, 14 + 3, 0, 5.0, GMSS_E_FORMAT, "radians", "188.49" },
        { "LAMA mode given twice", MUT_WORD, "LAMA", -4, 7, 1, 0,
          GMSS_E_FORMAT, "LAMA", "twice" },
        { "element results of a mode the eigenvectors do not have",
          MUT_WORD, "OEF1X", -5, 4, 9, 0, GMSS_E_FORMAT, "OEF1X",
          "mode 9" },
        { "element results: a mode given twice", MUT_WORD, "OEF1X", -7, 4,
          2, 0, GMSS_E_FORMAT, "OEF1X", "twice" },
        { "element header without its data record at the table end",
          MUT_REMOVE, "OEF1X", -8, 0, 0, 0, GMSS_E_FORMAT, "record -7",
          "no data record" },
    };
    for (size_t c = 0; c < sizeof cases / sizeof cases[0]; c++) {
        char what[200];
        snprintf(what, sizeof what, "%s (%s, %d-byte words)", cases[c].what,
                 big ? "big-endian" : "little-endian", wb);
        if (apply_mutation(b, n, &cases[c], path)) {
            CHECK(0, "%s: mutation applied", what);
            continue;
        }
        expect_fail(what, path, cases[c].status, cases[c].must1,
                    cases[c].must2);
        if (big == 0 && wb == 4) { /* the message, for doc/bad-inputs.md */
            gm_file f;
            read_file(path, NULL, &f, &e);
            printf("# %s: %s\n", cases[c].what, e.msg);
            gm_file_free(&f);
        }
    }
    if (wb == 8) {
        /* 64-bit words: a matrix string's first row near INT64_MAX.  Its
         * last row, row + nv - 1, overflowed, passed the bound check and
         * became row indices -2 and -1 (issue 21) */
        const mutation m = { "matrix string at row 2^63 - 1", MUT_WORD,
                             "KAAX", -5, 0, INT64_MAX, 0, GMSS_E_FORMAT,
                             "2 values from row 9223372036854775807",
                             "outside rows 1..4" };
        char what[200];
        snprintf(what, sizeof what, "%s (%s)", m.what,
                 big ? "big-endian" : "little-endian");
        if (apply_mutation(b, n, &m, path) == 0)
            expect_fail(what, path, m.status, m.must1, m.must2);
        else
            CHECK(0, "%s: mutation applied", what);
    }
    if (wb == 8) {
        /* a GRID id beyond int32 (a real 64-bit MSC file numbers its
         * superelement grids 80000000001 ...; pyNastran's
         * sdr11se_s2dclg.op2): the GRID record is skipped with a notice,
         * never truncated into other ids (80000000001 became -1604378623) */
        static const int32_t gid[2] = { 10, 30 };
        static const double gx[6] = { 0, 0, 0, 1, 2, 3 };
        fixture_modes fg = basic();
        fg.ngrid = 2;
        fg.grid_id = gid;
        fg.grid_x = gx;
        char gpath[512];
        tmp_path(gpath, sizeof gpath, "content_grid.op2");
        fixture_op2_write(gpath, big, wb, &fg, &e);
        long gn = 0;
        unsigned char *gb = slurp(gpath, &gn);
        const mutation m = { "GRID id 80000000001", MUT_WORD, "GEOM1", -3, 3,
                             80000000001LL, 0, 0, NULL, NULL };
        gm_file f;
        int rc = gb && apply_mutation(gb, gn, &m, path) == 0
                     ? read_file(path, NULL, &f, &e) : -100;
        CHECK(rc == 0 && f.ngrid == 0 && f.nset == 1
                  && has_notice(&f, "GRID id 80000000001",
                                "beyond the 32-bit range"),
              "64-bit GRID id 80000000001 (%s): GRID record skipped with a "
              "notice, modes read (rc %d, %d grids)",
              big ? "big-endian" : "little-endian", rc, rc ? -1 : f.ngrid);
        if (rc != -100)
            gm_file_free(&f);
        free(gb);
        unlink(gpath);
    }
    /* the unmutated file still reads, with LAMA's generalized masses */
    gm_file f;
    int rc = read_file(good, NULL, &f, &e);
    CHECK(rc == 0 && f.nset == 1 && f.set[0].nmode == NM
              && fabs(f.set[0].mode[1].genmass - gmass[1]) < 1e-6,
          "unmutated fixture reads (%s)", rc ? e.msg : "ok");
    gm_file_free(&f);
    unlink(path);
    unlink(good);
    free(b);
}

/* ---- a file larger than the address space the process may map ----
 * Issue 21: the reader mapped the whole file, so under `ulimit -v 16G` a
 * 60 GB file failed with "cannot map ... bytes".  Here a child limits its
 * address space (RLIMIT_AS) to what it uses now plus 24 MB and reads a
 * 64 MB fixture (eigenvalues and points: nothing large allocated); on the
 * mapping reader this failed with GMSS_E_IO "cannot map".  Skipped under
 * AddressSanitizer and ThreadSanitizer, whose shadow memory needs
 * terabytes of address space, and under valgrind. */
#if defined(__SANITIZE_ADDRESS__) || defined(__SANITIZE_THREAD__)
#define TEST_OP2_ASAN 1
#elif defined(__has_feature)
#if __has_feature(address_sanitizer) || __has_feature(thread_sanitizer)
#define TEST_OP2_ASAN 1
#endif
#endif

static void test_address_limit(void)
{
#ifdef TEST_OP2_ASAN
    printf("ok %d - read under an address-space limit # SKIP a sanitizer "
           "reserves the address space\n", ++check_n_);
#else
    if (check_under_valgrind()) { /* valgrind's own memory */
        printf("ok %d - read under an address-space limit # SKIP under "
               "valgrind\n", ++check_n_);
        return;
    }
    char path[512];
    tmp_path(path, sizeof path, "aslimit.op2");
    enum { AS_NP = 1100000 };
    int32_t *ids = malloc(AS_NP * sizeof *ids);
    for (int i = 0; i < AS_NP; i++)
        ids[i] = i + 1;
    fixture_modes fm = basic();
    fm.npoint = AS_NP;
    fm.point_id = ids;
    fm.shape = NULL;
    fm.nbar = 0;
    fm.mat_name = NULL;
    fm.nmode = 2;
    gm_err e;
    int wr = fixture_op2_write(path, 0, 4, &fm, &e);
    free(ids);
    struct stat st;
    long long size = wr == 0 && stat(path, &st) == 0 ? (long long)st.st_size
                                                     : -1;
    CHECK(size > 64000000, "70 MB fixture written (%lld bytes)", size);
    pid_t pid = fork();
    if (pid == 0) {
        long pages = 0, rss = 0;
        FILE *fp = fopen("/proc/self/statm", "r");
        if (!fp || fscanf(fp, "%ld %ld", &pages, &rss) != 2)
            _exit(3);
        fclose(fp);
        struct rlimit rl;
        rl.rlim_cur = rl.rlim_max =
            (rlim_t)pages * (rlim_t)sysconf(_SC_PAGESIZE) + (24u << 20);
        if (setrlimit(RLIMIT_AS, &rl) != 0)
            _exit(4);
        gm_read_opts o;
        gm_read_opts_default(&o);
        o.want_shapes = 0;
        o.want_elements = 0;
        o.want_matrices = 0;
        o.threads = 1;
        gm_file f;
        gm_err ce;
        int rc = read_file(path, &o, &f, &ce);
        if (rc)
            fprintf(stderr, "# %s\n", ce.msg);
        int ok = rc == 0 && f.nset == 1 && f.set[0].npoint == AS_NP
                 && f.set[0].nmode == 2;
        _exit(ok ? 0 : rc == GMSS_E_IO ? 1 : 2);
    }
    int status = 0;
    waitpid(pid, &status, 0);
    CHECK(WIFEXITED(status) && WEXITSTATUS(status) == 0,
          "a 70 MB file read under an address-space limit of current + 24 MB "
          "(child exit %d: 1 = I/O error such as 'cannot map', 2 other)",
          WIFEXITED(status) ? WEXITSTATUS(status) : -1);
    unlink(path);
#endif
}

/* ---- peer data ---- */

typedef struct fact {
    const char *file;
    int32_t subcase, nmode, npoint;
    const char *table;
    int32_t point;
    double phi[6];     /* mode 1 T1..R3 */
    double phi_tol;    /* absolute, from the printed precision */
    double maxphi;
    int ncyc;
    double cycles[4];
    int ngm;
    double genmass[3];
} fact;

static const fact facts[] = {
    { "beam_modes/beam_modes_m1.op2", 1, 10, 12, "OUGV1", 7,
      { 6.744972e-17, 6.822230e-02, 4.572994e-01, 3.267388e-16, -1.231883e-01,
        1.837788e-02 }, 0, 1.0, 4,
      { 456.66034, 456.66034, 2674.5874, 2674.5874 }, 3,
      { 0.008719, 0.008719, 0.017141 } },
    { "beam_modes/beam_modes_m2.op2", 1, 10, 12, "OUGV1", 7,
      { 6.744972e-17, 6.822230e-02, 4.572994e-01, 3.267388e-16, -1.231883e-01,
        1.837788e-02 }, 0, 1.0, 4,
      { 456.66034, 456.66034, 2674.5874, 2674.5874 }, 3,
      { 0.008719, 0.008719, 0.017141 } },
    { "elements/modes_elements.op2", 1, 3, 42, "OUGV1", 22,
      { 0, 0, 0, 0, 0, 0 }, 0, 4.30615, 3,
      { 1.482246e-10, 3.353940e-09, 1.482246e-10 }, 3, { 1, 1, 1 } },
    { "femap_exhaust/modal_example.op2", 1, 10, 4472, "OUGV1", 17366,
      { 0.455657, 0.815538, -3.547661, -0.574404, -0.063125, -0.086632 },
      6e-7, 7.7721, 4, { 3.502451, 71.9576, 93.66592, 101.43599 }, 3,
      { 1, 1, 1 } },
    { "fsi/fsi.op2", 1, 10, 36, "OUGV1", 218, { 1, 0, 0, 0, 0, 0 }, 0, 1.0,
      0, { 0 }, 0, { 0 } },
    { "msc/sol103_test_pcompg_2021.op2", 2, 10, 6, "OUG1", 104,
      { 2.670770e-03, 6.686623e-07, -2.669750e-03, 3.213270e-03, 8.497316e-03,
        3.222076e-03 }, 0, 1.0, 0, { 0 }, 0, { 0 } },
    { "plate_py/plate_py.op2", 1, 10, 231, "OUGV1", 116,
      { 3.088741e+00, -2.106470e+00, -1.237079e+01, -1.139469e+02,
        4.579855e+01, -7.001541e-02 }, 0, 163.066, 0, { 0 }, 0, { 0 } },
    { "sol_101_elements/mode_solid_shell_bar.op2", 1, 3, 25, "OUGV1", 13,
      { -0.363475, -1.347988, 0.007665, 0, 0, 0 }, 6e-7, 1.34799, 0, { 0 }, 0,
      { 0 } },
};

static const char *const comp_name[6] = { "T1", "T2", "T3", "R1", "R2", "R3" };

/* a value printed with 7 significant digits (relative 1e-6), or with a
 * fixed number of decimals (absolute tol) */
static int close_printed(double got, double want, double tol)
{
    if (tol > 0)
        return fabs(got - want) <= tol;
    if (want == 0)
        return fabs(got) <= 1e-12;
    return fabs(got - want) <= 1e-6 * fabs(want);
}

/* printed with 6 significant digits after rounding: pyNastran's max|phi| */
static int close_6sig(double got, double want)
{
    return fabs(got - want) <= 6e-6 * fabs(want) + 1e-12;
}

static const gm_elemres *find_res(const gm_modeset *m, const char *table,
                                  const char *etype)
{
    for (int i = 0; i < m->nelemres; i++)
        if (strcmp(m->elemres[i].table, table) == 0
            && strcmp(m->elemres[i].etype, etype) == 0)
            return &m->elemres[i];
    return NULL;
}

/* value of component comp of (eid, item with GRID==grid or the first) */
static double res_value(const gm_elemres *r, int mode_index, int32_t eid,
                        int32_t grid, const char *comp)
{
    if (!r)
        return NAN;
    int c = -1;
    for (int j = 0; j < r->ncomp; j++)
        if (strcmp(r->comp[j], comp) == 0)
            c = j;
    if (c < 0)
        return NAN;
    for (int64_t it = 0; it < r->nitem; it++) {
        if (r->eid[it] != eid)
            continue;
        const double *v = r->value + ((size_t)mode_index * (size_t)r->nitem
                                      + (size_t)it) * (size_t)r->ncomp;
        if (grid == 0 || (strcmp(r->comp[0], "GRID") == 0 && v[0] == grid))
            return v[c];
    }
    return NAN;
}

static void test_peer_file(const char *shared, const fact *F)
{
    char path[1024];
    snprintf(path, sizeof path, "%s/peer-data/%s", shared, F->file);
    gm_file f;
    gm_err e;
    int rc = read_file(path, NULL, &f, &e);
    CHECK(rc == 0, "%s: read (%s)", F->file, e.msg);
    gm_modeset *m = gm_file_find_set(&f, F->subcase);
    CHECK(m != NULL, "%s: subcase %d present", F->file, F->subcase);
    if (!m) {
        gm_file_free(&f);
        return;
    }
    CHECK(m->nmode == F->nmode && m->npoint == F->npoint,
          "%s: %d modes x %d points (got %d x %d)", F->file, F->nmode, F->npoint,
          m->nmode, m->npoint);
    CHECK(strcmp(m->source_table, F->table) == 0, "%s: eigenvectors from %s",
          F->file, F->table);
    for (int k = 0; k < F->ncyc && k < m->nmode; k++)
        CHECK_REL(m->mode[k].cycles, F->cycles[k], 1e-6, "%s: cycles[%d]", F->file, k);
    for (int k = 0; k < F->ngm && k < m->nmode; k++)
        CHECK_REL(m->mode[k].genmass, F->genmass[k], 6e-5, "%s: genmass[%d]",
                  F->file, k);
    int32_t s = gm_modeset_point_index(m, F->point);
    CHECK(s >= 0 && gm_modeset_has_shapes(m), "%s: point %d present",
          F->file, F->point);
    if (s >= 0 && gm_modeset_has_shapes(m)) {
        double v[6];
        gm_shape_copy(m, (size_t)s * 6, 6, v);
        for (int c = 0; c < 6; c++)
            CHECK(close_printed(v[c], F->phi[c], F->phi_tol),
                  "%s: point %d mode 1 %s = %.9g (want %.7g)", F->file, F->point,
                  comp_name[c], v[c], F->phi[c]);
        double mx = 0;
        for (int64_t j = 0; j < (int64_t)m->npoint * 6; j++)
            mx = fmax(mx, fabs(gm_shape_at(m, (size_t)j)));
        CHECK(close_6sig(mx, F->maxphi), "%s: max|phi| mode 1 = %.7g (want %g)",
              F->file, mx, F->maxphi);
    }
    gm_file_free(&f);
    /* a subcase the file does not hold gets no modes (it once got the
       file's LAMA, which carries no subcase id, under the asked number) */
    gm_read_opts o;
    gm_read_opts_default(&o);
    o.subcase = F->subcase + 98;
    rc = read_file(path, &o, &f, &e);
    CHECK(f.nset == 0, "%s: subcase %d (absent) selected: no mode set (rc %d, "
          "%d sets)", F->file, (int)o.subcase, rc, (int)f.nset);
    gm_file_free(&f);
}

/* Element results and other tables against numbers printed in the .f06
 * beside the OP2 (mode 1, eigenvalue 2.005177E+05). */
static void test_peer_elements(const char *shared)
{
    char path[1024];
    snprintf(path, sizeof path, "%s/peer-data/%s", shared,
             "sol_101_elements/mode_solid_shell_bar.op2");
    gm_file f;
    gm_err e;
    int rc = read_file(path, NULL, &f, &e);
    gm_modeset *m = rc == 0 ? gm_file_find_set(&f, 1) : NULL;
    CHECK(m != NULL, "solid_shell_bar: read (%s)", e.msg);
    if (m) {
        CHECK_REL(m->mode[0].eigenvalue, 2.005177e5, 1e-6, "f06 EIGENVALUE mode 1");
        const gm_elemres *bar = find_res(m, "OEF1X", "CBAR");
        CHECK_REL(res_value(bar, 0, 13, 0, "BM1A"), 5.650596e4, 1e-6, "f06 CBAR 13 BM1A");
        CHECK_REL(res_value(bar, 0, 13, 0, "BM2B"), 3.474428e4, 1e-6, "f06 CBAR 13 BM2B");
        CHECK_REL(res_value(bar, 0, 13, 0, "AF"), 3.472274e5, 1e-6, "f06 CBAR 13 AF");
        CHECK_REL(res_value(bar, 0, 13, 0, "TRQ"), -2.176639e4, 1e-6, "f06 CBAR 13 TRQ");
        const gm_elemres *beam = find_res(m, "OEF1X", "CBEAM");
        CHECK_REL(res_value(beam, 0, 12, 18, "BM1"), 2.563388e4, 1e-6, "f06 CBEAM 12 grid 18 BM1");
        CHECK_REL(res_value(beam, 0, 12, 22, "BM2"), -8.317874e4, 1e-6, "f06 CBEAM 12 grid 22 BM2");
        CHECK_REL(res_value(beam, 0, 12, 22, "SD"), 1.0, 1e-6, "f06 CBEAM 12 grid 22 SD");
        CHECK_REL(res_value(beam, 0, 12, 22, "AF"), -5.029918e5, 1e-6, "f06 CBEAM 12 grid 22 AF");
        const gm_elemres *q4 = find_res(m, "OEF1X", "CQUAD4");
        CHECK_REL(res_value(q4, 0, 6, 4, "FX"), -4.344985e3, 1e-6,
                  "f06 CQUAD4 6 CEN/4 FX (centre row GRID 4)");
        CHECK_REL(res_value(q4, 0, 7, 17, "MX"), -1.231570e2, 1e-6, "f06 CQUAD4 7 corner 17 MX");
        CHECK_REL(res_value(q4, 0, 17, 21, "QY"), 1.272337e3, 1e-6, "f06 CQUAD4 17 corner 21 QY");
        const gm_elemres *rod = find_res(m, "OEF1X", "CROD");
        CHECK_REL(res_value(rod, 0, 14, 0, "AF"), 2.703420e5, 1e-6, "f06 CROD 14 AF");
        CHECK_REL(res_value(rod, 0, 15, 0, "TRQ"), -2.130772e4, 1e-6, "f06 CROD 15 TRQ");
        const gm_elemres *t3 = find_res(m, "OEF1X", "CTRIA3");
        CHECK_REL(res_value(t3, 0, 8, 0, "FY"), 2.010443e5, 1e-6, "f06 CTRIA3 8 FY");
        CHECK_REL(res_value(t3, 0, 20, 0, "QY"), -5.846302e4, 1e-6, "f06 CTRIA3 20 QY");
        const gm_elemres *sbar = find_res(m, "OES1X1", "CBAR");
        CHECK_REL(res_value(sbar, 0, 13, 0, "AX"), 1.388910e6, 1e-6, "f06 CBAR 13 axial stress");
        CHECK_REL(res_value(sbar, 0, 13, 0, "SMAXB"), 1.388910e6, 1e-6, "f06 CBAR 13 SB-MAX");
        const gm_elemres *srod = find_res(m, "OES1X1", "CROD");
        CHECK_REL(res_value(srod, 0, 14, 0, "AX"), 2.703420e6, 1e-6, "f06 CROD 14 axial stress");
        CHECK_REL(res_value(srod, 0, 15, 0, "TR"), -2.420754e6, 1e-6, "f06 CROD 15 torsional stress");
        const gm_elemres *st3 = find_res(m, "OES1X1", "CTRIA3");
        CHECK_REL(res_value(st3, 0, 8, 0, "SX1"), -4.433462e4, 1e-6, "f06 CTRIA3 8 NORMAL-X z1");
        CHECK_REL(res_value(st3, 0, 8, 0, "VONMISES2"), 1.025393e6, 1e-6, "f06 CTRIA3 8 VON MISES z2");
        CHECK_REL(res_value(st3, 0, 11, 0, "ANGLE2"), 14.2709, 1e-5, "f06 CTRIA3 11 ANGLE z2");
        int skipped = 0;
        for (int i = 0; i < f.nnotice; i++)
            skipped |= strcmp(f.notice[i], "skipped OES1X1 element type 39 (CTETRA)") == 0;
        CHECK(skipped, "CTETRA stresses skipped with a notice");
        int g13 = -1;
        for (int i = 0; i < f.ngrid; i++)
            if (f.grid[i].id == 13)
                g13 = i;
        CHECK(g13 >= 0 && f.grid[g13].x[0] == 0.5f && f.grid[g13].x[1] == 0.5f
                  && f.grid[g13].x[2] == 3.0f,
              "GEOM1 GRID 13 at (.5, .5, 3.) as in the .bdf");
    }
    gm_file_free(&f);

    /* README: which element results the beam files carry */
    const char *beams[2][5] = {
        { "beam_modes/beam_modes_m1.op2", "OEF1X", "OES1X1" },
        { "beam_modes/beam_modes_m2.op2", "OEF1", "OES1" } };
    for (int b = 0; b < 2; b++) {
        snprintf(path, sizeof path, "%s/peer-data/%s", shared, beams[b][0]);
        rc = read_file(path, NULL, &f, &e);
        m = rc == 0 ? gm_file_find_set(&f, 1) : NULL;
        CHECK(m && find_res(m, beams[b][1], "CBAR") && find_res(m, beams[b][1], "CBEAM")
                  && find_res(m, beams[b][2], "CBAR") && find_res(m, beams[b][2], "CBEAM"),
              "%s: %s and %s CBAR/CBEAM results", beams[b][0], beams[b][1], beams[b][2]);
        if (m) {
            const gm_elemres *r = find_res(m, beams[b][1], "CBAR");
            CHECK(r && r->nmode == 10 && r->nitem == 9, "%s: CBAR forces 10 modes x 9 bars",
                  beams[b][0]);
        }
        /* OGPWG against the .f06's grid point weight generator print */
        gm_gpwg *g = &f.gpwg;
        CHECK(g->present, "%s: OGPWG read", beams[b][0]);
        CHECK_REL(g->mo[0], 2.610514e-2, 1e-6, "f06 OGPWG MO(1,1)");
        CHECK_REL(g->mo[1 * 6 + 5], 1.434757e-1, 1e-6, "f06 OGPWG MO(2,6)");
        CHECK_REL(g->mo[4 * 6 + 4], 1.049347, 1e-6, "f06 OGPWG MO(5,5)");
        CHECK_REL(g->mass[1], 2.610514e-2, 1e-6, "f06 OGPWG mass Y");
        CHECK_REL(g->cg[1 * 3 + 0], 5.496071, 1e-6, "f06 OGPWG Y-direction X-C.G.");
        CHECK_REL(g->is[4], 2.607945e-1, 1e-6, "f06 OGPWG I(S)(2,2)");
        CHECK(f.ngrid == 12, "%s: 12 grids", beams[b][0]);
        gm_file_free(&f);
    }

    /* README: modes_elements element result list (those gmss reads) */
    snprintf(path, sizeof path, "%s/peer-data/elements/modes_elements.op2", shared);
    rc = read_file(path, NULL, &f, &e);
    m = rc == 0 ? gm_file_find_set(&f, 1) : NULL;
    const char *want[][2] = {
        { "OEF1X", "CBAR" }, { "OEF1X", "CBEAM" }, { "OEF1X", "CELAS1" },
        { "OEF1X", "CELAS2" }, { "OEF1X", "CELAS3" }, { "OEF1X", "CELAS4" },
        { "OEF1X", "CONROD" }, { "OEF1X", "CQUAD4" }, { "OEF1X", "CROD" },
        { "OEF1X", "CTRIA3" }, { "OEF1X", "CTUBE" }, { "OES1X1", "CBAR" },
        { "OES1X1", "CBEAM" }, { "OES1X1", "CELAS1" }, { "OES1X1", "CELAS2" },
        { "OES1X1", "CELAS3" }, { "OES1X1", "CONROD" }, { "OES1X1", "CQUAD4" },
        { "OES1X1", "CROD" }, { "OES1X1", "CTRIA3" }, { "OES1X1", "CTUBE" } };
    int found = 0, nw = (int)(sizeof want / sizeof want[0]);
    for (int i = 0; m && i < nw; i++)
        found += find_res(m, want[i][0], want[i][1]) != NULL;
    CHECK(found == nw, "modes_elements: %d of %d listed element results read", found, nw);
    int cdamp = 0;
    for (int i = 0; rc == 0 && i < f.ntable; i++)
        cdamp |= strstr(f.table[i].what, "skipped element type 20 (CDAMP1)") != NULL;
    CHECK(cdamp, "modes_elements: CDAMP1 forces listed as skipped in the inventory");
    gm_file_free(&f);
}

/* A real 64-bit MSC OP2: pyNastran's models/msc/64_bit/d173.op2 (SOL 101,
 * two static subcases; fetched outside the tree, never committed), named by
 * GMSS_OP2_64 when present.  Facts below are pyNastran 1d25a92's reading
 * of it (read_op2; it keeps displacements in single precision, hence the
 * 1e-7 tolerance there; element results in full precision). */
static const struct {
    int32_t grid;
    double v[6];
} d173_disp[] = {
    {11, {-0.16816155612468719, -3.5127408504486084, -4.0416064262390137,
          0.093039818108081818, 0.00091820064699277282,
          0.0056299585849046707}},
    {101, {-0.081575401127338409, -3.7157282829284668, 2.217280387878418,
           0.069433741271495819, 0, 0.00094168056966736913}},
    {172, {0.56914633512496948, -195.28410339355469, 3.4409289360046387,
           0.12709315121173859, 0, -0.032614067196846008}},
};

static const gm_elemres *find_block(const gm_resultset *rs, const char *table,
                                    const char *etype)
{
    for (int32_t b = 0; b < rs->nelemres; b++)
        if (strcmp(rs->elemres[b].table, table) == 0
            && strcmp(rs->elemres[b].etype, etype) == 0)
            return &rs->elemres[b];
    return NULL;
}

/* row of element eid in block r (first sub-row), or -1 */
static int64_t elem_row(const gm_elemres *r, int32_t eid)
{
    for (int64_t i = 0; r && i < r->nitem; i++)
        if (r->eid[i] == eid)
            return i;
    return -1;
}

static void test_real_64bit(void)
{
    const char *path = getenv("GMSS_OP2_64");
    if (!path || access(path, R_OK) != 0) {
        printf("ok %d - real 64-bit MSC OP2 # SKIP GMSS_OP2_64 not set "
               "(pyNastran's models/msc/64_bit/d173.op2)\n", ++check_n_);
        return;
    }
    gm_read_opts o;
    gm_read_opts_default(&o);
    o.want_results = 1;
    gm_file f;
    gm_err e;
    int st = gm_op2_read(path, &o, &f, &e);
    CHECK(st == GMSS_OK && f.word_bytes == 8 && f.big_endian == 0,
          "real 64-bit OP2 reads: status %d, %d-byte words (%s)", st,
          f.word_bytes, st ? e.msg : "");
    if (st)
        return;
    CHECK(f.results && f.results->nset == 2, "d173: 2 static subcases (%d)",
          f.results ? f.results->nset : -1);
    if (!f.results || f.results->nset < 1) {
        gm_file_free(&f);
        return;
    }
    const gm_resultset *rs = &f.results->set[0];
    const gm_gridres *g = rs->ngridres > 0 ? &rs->gridres[0] : NULL;
    double worst = 0;
    int found = 0;
    for (size_t k = 0; g && k < sizeof d173_disp / sizeof d173_disp[0]; k++)
        for (int32_t p = 0; p < g->npoint; p++)
            if (g->point[p].id == d173_disp[k].grid) {
                found++;
                for (int c = 0; c < 6; c++) {
                    double w = d173_disp[k].v[c], x = g->value[p * 6 + c];
                    worst = fmax(worst, fabs(x - w) / fmax(fabs(w), 1e-6));
                }
            }
    CHECK(g && g->npoint == 172 && found == 3 && worst < 2e-7,
          "d173 subcase 1: displacements of grids 11, 101, 172 = pyNastran "
          "(172 points; worst rel %.2e)", worst);
    /* element results: pyNastran's first rows */
    const gm_elemres *rod = find_block(rs, "OES1", "CROD");
    const double rod_ax[3] = {-181.01463481378102, -84.605613971396963,
                              -115.11574465547699};
    int ok = rod && rod->nitem == 360;
    for (int k = 0; ok && k < 3; k++) {
        int64_t i = elem_row(rod, 258 + k);
        ok = i >= 0 && fabs(rod->value[i * rod->ncomp] - rod_ax[k])
                           <= 1e-12 * fabs(rod_ax[k]);
    }
    CHECK(ok, "d173: CROD 258..260 axial stress = pyNastran");
    const gm_elemres *bar = find_block(rs, "OES1", "CBAR");
    const double bar_v[7] = {66.50522867437067, 69.472626260191319,
                             -66.50522867437067, -69.472626260191319,
                             -232.67072300927856, -163.19809674908726,
                             -302.14334926946987};
    int64_t ib = elem_row(bar, 274);
    ok = bar && ib >= 0 && bar->ncomp >= 7;
    for (int c = 0; ok && c < 7; c++)
        ok = fabs(bar->value[ib * bar->ncomp + c] - bar_v[c])
             <= 1e-12 * fabs(bar_v[c]);
    CHECK(ok, "d173: CBAR 274 s1a..smina = pyNastran");
    const gm_elemres *qf = find_block(rs, "OEF1", "CQUAD4");
    const double qf_v[8] = {-0.00021395032801051032, -5.9974381996559349e-05,
                            0.0010429020632763955, 7.765284128196344e-06,
                            -1.7232232475427533e-05, -1.1426915943623799e-05,
                            -1.2757031550821919e-07, -1.4887930911544866e-07};
    int64_t iq = elem_row(qf, 3);
    ok = qf && iq >= 0 && qf->ncomp == 8;
    for (int c = 0; ok && c < 8; c++)
        ok = fabs(qf->value[iq * 8 + c] - qf_v[c]) <= 1e-12 * fabs(qf_v[c]);
    CHECK(ok, "d173: CQUAD4 3 forces mx..ty = pyNastran");
    const gm_elemres *qs = find_block(rs, "OES1", "CQUAD4");
    const double qs_v[16] = {
        -1.7999999999999996, -15.8306969266814, -7.7166971215801237,
        42.022262230820452, 47.75723832709658, 30.443950603432938,
        -53.991344651694462, 42.2176476275637, 1.8000000000000018,
        -15.909873868125485, -5.6164029230201526, 44.185861451276899,
        48.321915075806238, 33.721457120356845, -55.247733911502479,
        44.484595515929662};
    int64_t is = elem_row(qs, 3);
    ok = qs && is >= 0 && qs->ncomp == 16;
    for (int c = 0; ok && c < 16; c++)
        ok = fabs(qs->value[is * 16 + c] - qs_v[c]) <= 1e-12 * fabs(qs_v[c]);
    CHECK(ok, "d173: CQUAD4 3 stresses, both fibres = pyNastran");
    gm_file_free(&f);
}

int main(void)
{
    snprintf(tmpdir, sizeof tmpdir, "/tmp/gmss_test_op2_XXXXXX");
    if (!mkdtemp(tmpdir)) {
        printf("Bail out! cannot create a temporary directory\n");
        return 1;
    }
    fill_arrays();
    for (int big = 0; big < 2; big++)
        for (int wb = 4; wb <= 8; wb += 4)
            test_roundtrip(big, wb, big, 0);
    test_roundtrip(0, 8, 0, 0); /* MSC 64-bit: straight 8-character names */
    test_roundtrip(1, 4, 0, 1); /* PARAM,POST,-2 style: no file header */
    test_options();
    for (int big = 0; big < 2; big++)
        for (int wb = 4; wb <= 8; wb += 4)
            test_layouts(big, wb);
    test_no_lama();
    test_lama_subcase();
    test_big_records(0, 4);
    test_big_records(1, 8);
    for (int big = 0; big < 2; big++)
        for (int wb = 4; wb <= 8; wb += 4) {
            test_threads(big, wb);
            test_predict(big, wb);
        }
    test_bad_input();
    for (int big = 0; big < 2; big++)
        for (int wb = 4; wb <= 8; wb += 4)
            test_content(big, wb);
    test_block_positions();
    for (int big = 0; big < 2; big++)
        for (int wb = 4; wb <= 8; wb += 4)
            test_float_read(big, wb);
    test_index_read();
    test_address_limit();
    test_real_64bit();

    const char *shared = check_shared_dir();
    if (shared) {
        for (size_t i = 0; i < sizeof facts / sizeof facts[0]; i++)
            test_peer_file(shared, &facts[i]);
        test_peer_elements(shared);
        char pe[1024];
        snprintf(pe, sizeof pe, "%s/peer-data/%s", shared,
                 "sol_101_elements/mode_solid_shell_bar.op2");
        check_float_route("float route, solid_shell_bar (NASTRAN)", pe, 4,
                          NULL, 0);
        index_rows_match("index, solid_shell_bar (NASTRAN)", pe);
    } else {
        printf("ok %d - peer-data checks # SKIP no shared/ (GMSS_SHARED unset "
               "or folder absent)\n", ++check_n_);
    }
    rmdir(tmpdir);
    return check_done();
}
