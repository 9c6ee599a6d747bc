/* make_seeds.c — writes starting corpora for the fuzz harnesses from the
 * project's own fixture writers (tests/fixture_*.c), so fuzzing starts from
 * well-formed files of every variant the readers know.
 *
 *   make_seeds DIR      writes DIR/op2/, DIR/punch/, DIR/h5msc/, DIR/op4/,
 *                       DIR/csv/, DIR/cbread/, DIR/history/, DIR/job/
 *                       (directories created when missing)
 *
 * Seeds are deliberately small (a few modes and points) so that the fuzzer
 * spends its time on structure, not on long arrays.  Exit status 0 when
 * every seed was written, 1 otherwise (the message says which).
 */
#include <errno.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>

#include "fixture_h5msc.h"
#include "fixture_op2.h"
#include "fixture_op4.h"
#include "fixture_punch.h"

static int failures;

static void subdir(char *out, size_t n, const char *dir, const char *sub,
                   const char *name)
{
    snprintf(out, n, "%s/%s", dir, sub);
    if (mkdir(out, 0777) != 0 && errno != EEXIST)
        fprintf(stderr, "make_seeds: mkdir %s: %s\n", out, strerror(errno));
    snprintf(out, n, "%s/%s/%s", dir, sub, name);
}

static void failed(const char *path, const char *why)
{
    fprintf(stderr, "make_seeds: %s: %s\n", path, why);
    failures++;
}

static void op2_seeds(const char *dir)
{
    static const int32_t mode_id[2] = { 1, 2 };
    static const double eig[2] = { 39.478417604357432, 1579.1367041742973 };
    static const double gmass[2] = { 1.5, 0.25 };
    static const int32_t pid[3] = { 30, 10, 20 };
    static const int32_t bar_eid[1] = { 101 };
    static double bar_force[2 * 1 * 8];
    static const double mat[2 * 3] = { 1.5, 0, -2.25, 0, 3.75, 4.5 };
    for (int i = 0; i < 16; i++)
        bar_force[i] = 10.0 * i - 3;
    fixture_modes m;
    memset(&m, 0, sizeof m);
    m.subcase = 1;
    m.title = "SEED";
    m.nmode = 2;
    m.mode_id = mode_id;
    m.eigenvalue = eig;
    m.genmass = gmass;
    m.with_lama = 1;
    m.with_vectors = 1;
    m.npoint = 3;
    m.point_id = pid;
    m.nbar = 1;
    m.bar_eid = bar_eid;
    m.bar_force = bar_force;
    m.mat_name = "KAAX";
    m.mat_nrow = 3;
    m.mat_ncol = 2;
    m.mat_type = 2;
    m.mat_dense = mat;
    m.unknown_table = "XYZTAB";
    char path[1024], name[64];
    for (int big = 0; big <= 1; big++)
        for (int wb = 4; wb <= 8; wb += 4)
            for (int variant = 0; variant < 3; variant++) {
                fixture_modes v = m;
                v.nx = variant == 1;
                v.no_header = variant == 2;
                snprintf(name, sizeof name, "%s%d_%s.op2", big ? "be" : "le",
                         wb * 8, variant == 0 ? "msc" : variant == 1 ? "nx" : "nohdr");
                subdir(path, sizeof path, dir, "op2", name);
                gm_err e;
                gm_err_clear(&e);
                if (fixture_op2_write(path, big, wb, &v, &e) != 0)
                    failed(path, e.msg);
            }
    /* eigenvalues only (no vectors), and SORT2 vectors */
    fixture_modes v = m;
    v.with_vectors = 0;
    v.nbar = 0;
    v.mat_name = NULL;
    subdir(path, sizeof path, dir, "op2", "lama_only.op2");
    gm_err e;
    gm_err_clear(&e);
    if (fixture_op2_write(path, 0, 4, &v, &e) != 0)
        failed(path, e.msg);
    v = m;
    v.sort2 = 1;
    subdir(path, sizeof path, dir, "op2", "sort2.op2");
    if (fixture_op2_write(path, 1, 4, &v, &e) != 0)
        failed(path, e.msg);
    /* one mode of 7000 points: a record of four pieces, the third skipped
     * over by the table walk's prediction (under -max_len) */
    static int32_t lid[7000];
    for (int i = 0; i < 7000; i++)
        lid[i] = 2 * i + 1;
    v = m;
    v.nmode = 1;
    v.with_lama = 0;
    v.npoint = 7000;
    v.point_id = lid;
    v.nbar = 0;
    v.mat_name = NULL;
    v.unknown_table = NULL;
    subdir(path, sizeof path, dir, "op2", "long_record.op2");
    if (fixture_op2_write(path, 0, 4, &v, &e) != 0)
        failed(path, e.msg);
    /* layouts of real files (session 6): MSC 2014+ version records, GEOM1
     * GRID in double precision, a matrix-like CSTM, complex modes, a
     * repeated static subcase */
    static const int32_t gid[3] = { 4, 2, 9 };
    static const double gx[9] = { 0.1, 0.2, 0.3, -1, 2.5, 1e3, 0, 0, 7 };
    for (int k = 0; k < 3; k++) {
        v = m;
        v.msc_version = "20211";
        v.ngrid = 3;
        v.grid_id = gid;
        v.grid_x = gx;
        v.grid_dp = 1;
        v.unknown_table = "CSTM";
        v.unknown_matrix_like = 1 + (k == 2);
        v.complex_vectors = k == 1;
        v.static_dup = k == 2 ? 2 : 0;
        snprintf(name, sizeof name, "layouts%d.op2", k);
        subdir(path, sizeof path, dir, "op2", name);
        if (fixture_op2_write(path, k == 1, k == 2 ? 8 : 4, &v, &e) != 0)
            failed(path, e.msg);
    }
    /* session 11: the MEFFMASS matrices (io/meff.c) as the file's DMAP
     * matrix, with GEOM1 grids 10 / 20 / 30 for gm_meff_to_grid: MPFACS and
     * MEFMASS 6 x 2 (the two modes), RBMASSS 6 x 6 symmetric */
    static const int32_t mgid[3] = { 10, 20, 30 };
    static const double mgx[9] = { 0, 0, 0, 1, 0, 0, 2, 0.5, 0 };
    static const double mpf[12] = { 0.5, 0.1, 0, 0, 0.2, -0.3,
                                    -0.2, 0.4, 0.1, 0.05, 0, 0.7 };
    static double mef[12], rb[36];
    for (int k = 0; k < 12; k++)
        mef[k] = mpf[k] * mpf[k] * gmass[k / 6];
    for (int i = 0; i < 6; i++)
        rb[i + 6 * i] = i < 3 ? 4 : 2;
    rb[1 + 6 * 5] = rb[5 + 6 * 1] = 3;
    rb[2 + 6 * 4] = rb[4 + 6 * 2] = -3;
    const struct { const char *name; int nc; const double *a; } mm[3] = {
        { "MPFACS", 2, mpf }, { "MEFMASS", 2, mef }, { "RBMASSS", 6, rb } };
    for (int k = 0; k < 3; k++) {
        v = m;
        v.ngrid = 3;
        v.grid_id = mgid;
        v.grid_x = mgx;
        v.mat_name = mm[k].name;
        v.mat_nrow = 6;
        v.mat_ncol = mm[k].nc;
        v.mat_type = k == 2 ? 2 : 1;
        v.mat_dense = mm[k].a;
        v.unknown_table = NULL;
        snprintf(name, sizeof name, "meff_%s.op2", mm[k].name);
        subdir(path, sizeof path, dir, "op2", name);
        if (fixture_op2_write(path, 0, 4, &v, &e) != 0)
            failed(path, e.msg);
    }
}

static void punch_seeds(const char *dir)
{
    static const int mode_id[2] = { 2, 1 };
    static const double eig[2] = { 400.0, 0.0 };
    static const int pid[3] = { 20, 10, 5 };
    static const char ptype[3] = { 'G', 'S', 'G' };
    static double shape[2 * 3 * 6];
    static const int eid[2] = { 7, 3 };
    static double force[2 * 2 * 8];
    for (int k = 0; k < 2; k++)
        for (int p = 0; p < 3; p++)
            for (int c = 0; c < 6; c++)
                shape[(k * 3 + p) * 6 + c] =
                    ptype[p] == 'S' && c > 0 ? 0 : 0.5 * (k + 1) + p + 0.125 * c;
    for (int i = 0; i < 32; i++)
        force[i] = 100.0 - 2.5 * i;
    fx_punch_set s = { 1, "SEED", 2, mode_id, eig, 3, pid, ptype, shape, 34,
                       "BAR", 2, eid, 8, force };
    static const int kgj[3] = { 10, 20, 20 }, kcj[3] = { 1, 3, 3 };
    static const int kgi[3] = { 10, 10, 20 }, kci[3] = { 1, 1, 3 };
    static const double ka[3] = { 155.6, -1.25, 381.5 };
    fx_dmig dm[3] = {
        { "KSYM", 6, 2, FX_DMIG_SMALL, 3, kgj, kcj, kgi, kci, ka },
        { "MSQ", 1, 1, FX_DMIG_LARGE, 3, kgj, kcj, kgi, kci, ka },
        { "RECT", 2, 2, FX_DMIG_FREE, 3, kgj, kcj, kgi, kci, ka },
    };
    char path[1024];
    subdir(path, sizeof path, dir, "punch", "modes_forces.pch");
    if (fx_punch_write(path, &s, 1, NULL, 0) != 0)
        failed(path, "fx_punch_write");
    subdir(path, sizeof path, dir, "punch", "dmig.pch");
    if (fx_punch_write(path, NULL, 0, dm, 3) != 0)
        failed(path, "fx_punch_write");
    s.nelem = 0;
    subdir(path, sizeof path, dir, "punch", "modes_dmig.pch");
    if (fx_punch_write(path, &s, 1, dm, 1) != 0)
        failed(path, "fx_punch_write");
}

static void h5msc_seeds(const char *dir)
{
    static const struct { unsigned flags; const char *name; } v[] = {
        { FX_H5_PLAIN, "plain.h5" },
        { FX_H5_FLOAT32 | FX_H5_REORDER, "float32_reorder.h5" },
        { FX_H5_USERBLOCK, "userblock.h5" },
        { FX_H5_NO_EIGENVALUE, "no_eigenvalue.h5" },
        { FX_H5_BAD_DOMAIN, "bad_domain.h5" },
    };
    char path[1024], why[256];
    for (size_t i = 0; i < sizeof v / sizeof v[0]; i++) {
        subdir(path, sizeof path, dir, "h5msc", v[i].name);
        if (fx_h5msc_write(path, v[i].flags, why, sizeof why) != 0)
            failed(path, why);
    }
}

/* Write n bytes to path. */
static void write_blob(const char *path, const void *p, size_t n)
{
    FILE *f = fopen(path, "wb");
    if (!f || fwrite(p, 1, n, f) != n || fclose(f) != 0)
        failed(path, "cannot write");
}

/* Recipes of the structured modes of fuzz_h5msc ("GMSSEDIT") and fuzz_op4
 * ("GMSSOP4W"); their layouts are described in those harnesses. */
static void recipe_seeds(const char *dir)
{
    char path[1024];
    /* h5msc: no edit; DOMAINS ANALYSIS = 8 (field 2) in row 5 (small value
     * selector 1, raw 16 -> 16 - 8 = 8); GRID X[1] (field 18) = NaN
     * (extreme selector 0, index 0); float32 variant, EIGENVALUE FREQ
     * (field 8) raw */
    static const unsigned char h0[] = "GMSSEDIT\0";
    static const unsigned char h1[] = "GMSSEDIT\0"
        "\x02\x05\x00\x01\x10\0\0\0\0\0\0\0";
    static const unsigned char h2[] = "GMSSEDIT\0"
        "\x12\x02\x01\x00\x00\0\0\0\0\0\0\0";
    static const unsigned char h3[] = "GMSSEDIT\x01"
        "\x08\x01\x00\x02\x00\0\0\0\0\0\x30\x40";
    const struct { const unsigned char *p; size_t n; const char *name; } h[] = {
        { h0, sizeof h0 - 1, "edit_none.bin" },
        { h1, sizeof h1 - 1, "edit_analysis.bin" },
        { h2, sizeof h2 - 1, "edit_grid_nan.bin" },
        { h3, sizeof h3 - 1, "edit_f32_freq.bin" },
    };
    for (size_t i = 0; i < sizeof h / sizeof h[0]; i++) {
        subdir(path, sizeof path, dir, "h5msc", h[i].name);
        write_blob(path, h[i].p, h[i].n);
    }
    /* op4, 8-byte words: dense / nonbigmat / bigmat RD with no edit, and
     * dense with record 1 word 1 (IROW) = fx_op4_extreme[7] = INT64_MAX-1 */
    static const unsigned char o0[] = "GMSSOP4W\x08";
    static const unsigned char o1[] = "GMSSOP4W\x09";
    static const unsigned char o2[] = "GMSSOP4W\x1a";
    static const unsigned char o3[] = "GMSSOP4W\x08"
        "\x01\x01\x00\x07\0\0\0\0\0\0\0";
    const struct { const unsigned char *p; size_t n; const char *name; } o[] = {
        { o0, sizeof o0 - 1, "w8_dense.bin" },
        { o1, sizeof o1 - 1, "w8_nonbig.bin" },
        { o2, sizeof o2 - 1, "w8_bigmat_two.bin" },
        { o3, sizeof o3 - 1, "w8_dense_irow.bin" },
    };
    for (size_t i = 0; i < sizeof o / sizeof o[0]; i++) {
        subdir(path, sizeof path, dir, "op4", o[i].name);
        write_blob(path, o[i].p, o[i].n);
    }
}

static void op4_seeds(const char *dir)
{
    /* 4 x 3 with a zero run (two sparse strings) and a 2 x 2 symmetric */
    static const double a[3 * 4] = { 0, 1.5, 0, -2, 0, 0, 0, 0, 3, 4, 0, 5 };
    static const double b[2 * 2] = { 2, -1, -1, 2 };
    fx_op4_matrix m[2] = { { "AMAT", 4, 3, 2, a }, { "BSYM", 2, 2, 6, b } };
    static const char *sp[3] = { "dense", "nonbig", "bigmat" };
    char path[1024], name[64];
    for (int bin = 0; bin <= 1; bin++)
        for (int big = 0; big <= bin; big++)
            for (int w8 = 0; w8 <= bin; w8++)
                for (int type = 1; type <= 2; type++)
                    for (int s = 0; s < 3; s++) {
                        /* keep the corpus small: every form in text and in
                         * LE i32; the other binary variants dense only */
                        if (bin && (big || w8) && s != 0)
                            continue;
                        fx_op4_opts o = { bin, big, w8, type, s };
                        snprintf(name, sizeof name, "%s%s%s_r%c_%s.op4",
                                 bin ? "bin_" : "text", bin ? (big ? "be" : "le") : "",
                                 bin ? (w8 ? "64" : "32") : "",
                                 type == 1 ? 's' : 'd', sp[s]);
                        subdir(path, sizeof path, dir, "op4", name);
                        if (fx_op4_write(path, m, 2, &o) != 0)
                            failed(path, "fx_op4_write");
                    }
}

static void csv_seeds(const char *dir)
{
    static const struct { const char *name, *text; } v[] = {
        { "history.csv", "# acceleration history\ntime,ax,\"ay\"\n"
                         "0,0,1.5\n0.001,2.5e-3,-1\n0.002,1E2,0\n" },
        { "table.csv", "a, b ,c\n1,2,3\n-4.5,+6,.7\n" },
        { "blank_lines.csv", "\n\n  # c\nTime,x\n\n0.0,1\n0.5,2\n1.0,3\n" },
    };
    char path[1024];
    for (size_t i = 0; i < sizeof v / sizeof v[0]; i++) {
        subdir(path, sizeof path, dir, "csv", v[i].name);
        FILE *f = fopen(path, "wb");
        if (!f || fputs(v[i].text, f) < 0 || fclose(f) != 0)
            failed(path, "cannot write");
    }
}


/* the bytes of file `src` behind one selector byte `sel`, into dst (the
 * harnesses whose first input byte picks a mode: fuzz_cbread) */
static void write_prefixed(const char *dst, unsigned char sel,
                           const char *src)
{
    FILE *f = fopen(src, "rb");
    unsigned char buf[65536];
    size_t n = f ? fread(buf + 1, 1, sizeof buf - 1, f) : 0;
    if (f)
        fclose(f);
    remove(src);
    if (!n) {
        failed(src, "cannot read back");
        return;
    }
    buf[0] = sel;
    write_blob(dst, buf, n + 1);
}

/* fuzz_cbread (session 11): a 6 + 2 Craig-Bampton K and M as punch DMIG
 * with the q-set on SPOINTs (tests/test_cb.c's closed form: small, large
 * and free fields), the same as binary OP4 KAA / MAA, and a row-label CSV
 * of the odd-byte mode */
static void cbread_seeds(const char *dir)
{
    int kgj[9] = {7, 7, 7, 7, 7, 7, 1995001, 1995002, 1995002};
    int kcj[9] = {1, 2, 3, 4, 5, 6, 0, 0, 0};
    int kgi[9] = {7, 7, 7, 7, 7, 7, 1995001, 1995001, 1995002};
    int kci[9] = {1, 2, 3, 4, 5, 6, 0, 0, 0};
    double ka[9] = {0, 0, 0, 0, 0, 0, 8, -4, 4};
    int mgj[10], mcj[10], mgi[10], mci[10];
    double ma[10];
    int t = 0;
    for (int c = 1; c <= 6; c++) {
        mgj[t] = 7; mcj[t] = c; mgi[t] = 7; mci[t] = c;
        ma[t++] = c <= 3 ? 2 : 1;
    }
    mgj[t] = 1995001; mcj[t] = 0; mgi[t] = 7; mci[t] = 1; ma[t++] = 0.5;
    mgj[t] = 1995001; mcj[t] = 0; mgi[t] = 1995001; mci[t] = 0; ma[t++] = 1;
    mgj[t] = 1995002; mcj[t] = 0; mgi[t] = 7; mci[t] = 2; ma[t++] = 0.25;
    mgj[t] = 1995002; mcj[t] = 0; mgi[t] = 1995002; mci[t] = 0; ma[t++] = 1;
    static const char *const fname[3] = {"small", "large", "free"};
    char tmpf[1024], path[1024], name[64];
    for (int fld = FX_DMIG_SMALL; fld <= FX_DMIG_FREE; fld++) {
        fx_dmig d[2] = {
            {"KAA", 6, 2, fld, 9, kgj, kcj, kgi, kci, ka},
            {"MAA", 6, 2, fld, t, mgj, mcj, mgi, mci, ma},
        };
        snprintf(tmpf, sizeof tmpf, "%s/.cb_tmp.pch", dir);
        if (fx_punch_write(tmpf, NULL, 0, d, 2) != 0) {
            failed(tmpf, "fx_punch_write");
            continue;
        }
        snprintf(name, sizeof name, "dmig_spoint_%s.bin", fname[fld]);
        subdir(path, sizeof path, dir, "cbread", name);
        write_prefixed(path, 0, tmpf);
    }
    double K[64] = {0}, M[64] = {0};
    for (int i = 0; i < 8; i++)
        M[i + 8 * i] = 1;
    K[6 + 8 * 6] = 8;
    K[7 + 8 * 7] = 4;
    K[6 + 8 * 7] = K[7 + 8 * 6] = -4;
    M[6 + 8 * 0] = M[0 + 8 * 6] = 0.5;
    fx_op4_matrix km[2] = {{"KAA", 8, 8, 6, K}, {"MAA", 8, 8, 6, M}};
    fx_op4_opts o = {1, 0, 0, 2, FX_OP4_DENSE};
    snprintf(tmpf, sizeof tmpf, "%s/.cb_tmp.op4", dir);
    if (fx_op4_write(tmpf, km, 2, &o) != 0)
        failed(tmpf, "fx_op4_write");
    else {
        subdir(path, sizeof path, dir, "cbread", "op4_kaa_maa.bin");
        write_prefixed(path, 0, tmpf);
    }
    static const char lab[] = "\001# rows\ngrid,component\n7,1\n7,2\n7,3\n"
                              "7,4\n7,5\n7,6\n1995001,0\n";
    subdir(path, sizeof path, dir, "cbread", "labels.bin");
    write_blob(path, lab, sizeof lab - 1);
    /* the same 7 rows as an EXTSEOUT punch's DTI TUG1 record 2 (session
       12, io/dti.c): grid 7 (6 rows), scalar point 1995001 (1 row) */
    static const char dti[] =
        "\001$ EXTSEOUT punch\n"
        "DTI     TUG1    2\n"
        "        TYPE    ID      COMP    ROW     TYPE    ID      COMP    ROW\n"
        "        1       7       6       1       2       1995001 1       7\n"
        "        ENDREC\n"
        "DTI     TEF1    2\n"
        "        34      3       8       1       ENDREC\n";
    subdir(path, sizeof path, dir, "cbread", "labels_dti.bin");
    write_blob(path, dti, sizeof dti - 1);
}

/* fuzz_history (session 11): a 3-mode history as CSV (with a time
 * column), as a text OP4 matrix (3 x 5) and as a MATLAB v5 .mat (one
 * 3 x 4 double variable, written byte by byte: 128-byte header, one
 * miMATRIX element with flags, dimensions, name and real part) */
static void history_seeds(const char *dir)
{
    char path[1024];
    static const char csv[] = "time,q1,q2,q3\n0,0,0,0\n0.01,1,-2,3\n"
                              "0.02,0.5,1e-3,-4\n0.03,0,0,1\n";
    subdir(path, sizeof path, dir, "history", "hist.csv");
    write_blob(path, csv, sizeof csv - 1);
    double a[15];
    for (int k = 0; k < 15; k++)
        a[k] = (k % 4) - 1.5 * (k % 3);
    fx_op4_matrix m = {"QDD", 3, 5, 2, a};
    fx_op4_opts o = {0, 0, 0, 2, FX_OP4_DENSE};
    subdir(path, sizeof path, dir, "history", "hist_text.op4");
    if (fx_op4_write(path, &m, 1, &o) != 0)
        failed(path, "fx_op4_write");
    unsigned char mat[128 + 8 + 152];
    memset(mat, ' ', 116);
    memcpy(mat, "MATLAB 5.0 MAT-file, gmss fuzz seed", 35);
    memset(mat + 116, 0, 8);
    mat[124] = 0x00; mat[125] = 0x01; /* version 0x0100, little endian */
    mat[126] = 'I'; mat[127] = 'M';
    unsigned char *p = mat + 128;
    uint32_t w[] = {14, 152,        /* miMATRIX, bytes */
                    6, 8, 6, 0,     /* array flags: mxDOUBLE_CLASS */
                    5, 8, 3, 4,     /* dimensions 3 x 4 */
                    1, 3};          /* name: miINT8, 3 bytes */
    for (size_t k = 0; k < sizeof w / sizeof w[0]; k++)
        for (int b = 0; b < 4; b++)
            *p++ = (unsigned char)(w[k] >> (8 * b));
    memcpy(p, "qdd\0\0\0\0\0", 8);
    p += 8;
    uint32_t rt[2] = {9, 96}; /* miDOUBLE, 12 values */
    for (int k = 0; k < 2; k++)
        for (int b = 0; b < 4; b++)
            *p++ = (unsigned char)(rt[k] >> (8 * b));
    for (int k = 0; k < 12; k++) {
        double v = 0.25 * k - 1;
        memcpy(p, &v, 8); /* the seed machine is little endian (x86) */
        p += 8;
    }
    subdir(path, sizeof path, dir, "history", "hist_v5.mat");
    write_blob(path, mat, (size_t)(p - mat));
}

/* fuzz_job (session 11): a multi-point interface job (issue 17), whose
 * interface_grids list, its per-grid components and the keys it refuses
 * are the parser's newest; the input names are those fuzz_job's scratch
 * directory holds (samples/sample.ini's) */
static void job_seeds(const char *dir)
{
    static const char mp[] =
        "[job]\ntitle = multi-point seed\n[inputs]\n"
        "composite_modes = composite_modes.pch\n"
        "composite_table = composite_modes.csv\n"
        "interface_grids = 101:123456, 102 : 1 2 3, 103:3\n"
        "dummy_modes = dummy_modes.csv\n"
        "dummy_rigid_mass = dummy_rigid_mass.csv\n"
        "dummy_boundary_stiffness = kbb_dummy.csv\n"
        "spacecraft_boundary_stiffness = kbb_sc.csv\n"
        "spacecraft_modes = newsc_modes.pch\n"
        "spacecraft_table = newsc_modes.csv\n"
        "spacecraft_rigid_mass = newsc_rigid_mass.csv\n"
        "[event a]\nqddot = event_qddot.csv\n"
        "[recovery]\nm0 = dummy\nlv_damping = 0.01\n"
        "[bounds]\nform = paper\ncombine_lv = rss,qs+rss\n"
        "combine_sc = rss,cqc,dsc\n[outputs]\nop2 = no\n";
    char path[1024];
    subdir(path, sizeof path, dir, "job", "multipoint.ini");
    write_blob(path, mp, sizeof mp - 1);
}

int main(int argc, char **argv)
{
    if (argc != 2) {
        fprintf(stderr, "usage: make_seeds DIR\n");
        return 2;
    }
    if (mkdir(argv[1], 0777) != 0 && errno != EEXIST) {
        fprintf(stderr, "make_seeds: mkdir %s: %s\n", argv[1], strerror(errno));
        return 1;
    }
    op2_seeds(argv[1]);
    punch_seeds(argv[1]);
    h5msc_seeds(argv[1]);
    op4_seeds(argv[1]);
    recipe_seeds(argv[1]);
    csv_seeds(argv[1]);
    cbread_seeds(argv[1]);
    history_seeds(argv[1]);
    job_seeds(argv[1]);
    return failures ? 1 : 0;
}
