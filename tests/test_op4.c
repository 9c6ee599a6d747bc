/* test_op4.c — OP4 reader: every layout variant the fixture writes, a text
 * file and a binary file written by hand byte for byte (independent of the
 * fixture), and bad input. */
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

#include "bytes.h"
#include "check.h"
#include "fixture_op4.h"
#include "op4.h"

static char dir[64];

static void path_in(char *buf, size_t n, const char *name)
{
    snprintf(buf, n, "%s/%s", dir, name);
}

static void write_bytes(const char *path, const void *p, size_t n)
{
    FILE *f = fopen(path, "wb");
    if (f) {
        if (n)
            fwrite(p, 1, n, f);
        fclose(f);
    }
}

static unsigned char *slurp(const char *path, size_t *n)
{
    FILE *f = fopen(path, "rb");
    if (!f)
        return NULL;
    fseek(f, 0, SEEK_END);
    long len = ftell(f);
    fseek(f, 0, SEEK_SET);
    unsigned char *p = malloc((size_t)len + 1);
    *n = fread(p, 1, (size_t)len, f);
    fclose(f);
    return p;
}

/* A (5 x 4): column 3 all zero, zeros inside columns 1 and 4; values are
 * multiples of 1/8 (exact in single precision). */
static const double A[20] = {
    /* col 1 */ 0, 1.5, 0, -2.25, 0,
    /* col 2 */ 4, 0.125, 8, 0, 0,
    /* col 3 */ 0, 0, 0, 0, 0,
    /* col 4 */ 0, 0, 0, 0, -1024.5,
};
/* B (3 x 3) symmetric, form 6. */
static const double B[9] = { 2, -1, 0, -1, 2, -1, 0, -1, 2 };

/* Dense value (i, j) of a CSC matrix. */
static double at(const gm_matrix *a, int i, int j)
{
    for (int64_t k = a->colptr[j]; k < a->colptr[j + 1]; k++)
        if (a->rowind[k] == i)
            return a->val[k];
    return 0;
}

static int same_dense(const gm_matrix *a, const double *x, int nrow, int ncol)
{
    if (a->nrow != nrow || a->ncol != ncol)
        return 0;
    for (int j = 0; j < ncol; j++)
        for (int i = 0; i < nrow; i++)
            if (at(a, i, j) != x[(size_t)j * nrow + i])
                return 0;
    return 1;
}

static void test_variants(void)
{
    static const char *sp_name[] = { "dense", "nonbigmat", "bigmat" };
    /* entries stored: dense keeps first..last written rows per column:
     * A: col1 rows 2..4 (3), col2 rows 1..3 (3), col4 row 5 (1) = 7;
     * sparse keeps the nonzeros: 2 + 3 + 1 = 6.
     * B: dense 2 + 3 + 2 = 7 = its nonzeros. */
    const int64_t nnz_a[3] = { 7, 6, 6 };
    fx_op4_matrix mats[2] = { { "AMAT", 5, 4, 2, A }, { "BSYM", 3, 3, 6, B } };
    for (int bin = 0; bin <= 1; bin++)
        for (int big = 0; big <= bin; big++)
            for (int w8 = 0; w8 <= bin; w8++)
                for (int type = 1; type <= 2; type++)
                    for (int sp = 0; sp < 3; sp++) {
                        fx_op4_opts o = { bin, big, w8, type, sp };
                        char path[128], what[128];
                        snprintf(what, sizeof what, "%s %s%s %s %s",
                                 bin ? "binary" : "text",
                                 bin ? (big ? "BE " : "LE ") : "",
                                 bin ? (w8 ? "i64" : "i32") : "",
                                 type == 1 ? "RS" : "RD", sp_name[sp]);
                        path_in(path, sizeof path, "v.op4");
                        if (fx_op4_write(path, mats, 2, &o) != 0) {
                            CHECK(0, "%s: fixture written", what);
                            continue;
                        }
                        size_t n = 0;
                        unsigned char *p = slurp(path, &n);
                        CHECK(p && gm_op4_sniff(p, (int64_t)n),
                              "%s: sniffed as OP4", what);
                        free(p);
                        gm_file f;
                        gm_err e;
                        gm_err_clear(&e);
                        int st = gm_op4_read(path, NULL, &f, &e);
                        CHECK(st == 0, "%s: read (%s)", what, e.msg);
                        if (st)
                            continue;
                        {
                            /* the dense reader: the values written, zeros
                               elsewhere */
                            gm_file fd;
                            gm_op4_dense *dm = NULL;
                            int32_t ndm = 0;
                            gm_err_clear(&e);
                            int sd = gm_op4_read_dense(path, NULL, &fd, &dm,
                                                       &ndm, &e);
                            int ok = sd == 0 && ndm == 2 && fd.nmatrix == 0 &&
                                     fd.ntable == 2 &&
                                     !strcmp(dm[0].name, "AMAT") &&
                                     dm[0].nrow == 5 && dm[0].ncol == 4 &&
                                     dm[1].nrow == 3 && dm[1].ncol == 3;
                            for (int k = 0; ok && k < 20; k++)
                                ok = dm[0].val[k] == A[k];
                            for (int k = 0; ok && k < 9; k++)
                                ok = dm[1].val[k] == B[k];
                            CHECK(ok, "%s: dense read = the values written "
                                  "(%s)", what, e.msg);
                            if (!sd) {
                                gm_op4_dense_free(dm, ndm);
                                gm_file_free(&fd);
                            }
                        }
                        CHECK(f.nmatrix == 2 && f.ntable == 2,
                              "%s: two matrices", what);
                        if (f.nmatrix == 2) {
                            const gm_matrix *a = &f.matrix[0], *b = &f.matrix[1];
                            CHECK(strcmp(a->name, "AMAT") == 0
                                      && strcmp(b->name, "BSYM") == 0,
                                  "%s: names '%s' '%s'", what, a->name,
                                  b->name);
                            CHECK(same_dense(a, A, 5, 4), "%s: A values",
                                  what);
                            CHECK(same_dense(b, B, 3, 3), "%s: B values",
                                  what);
                            CHECK(a->nnz == nnz_a[sp] && b->nnz == 7,
                                  "%s: nnz %lld %lld", what,
                                  (long long)a->nnz, (long long)b->nnz);
                            CHECK(a->form == 2 && b->form == 6,
                                  "%s: forms", what);
                            int prec = type == 2 ? 8 : (bin && w8 ? 8 : 4);
                            CHECK(a->precision == prec, "%s: precision %d",
                                  what, a->precision);
                            CHECK(a->colptr[4] == a->nnz
                                      && a->colptr[2] == a->colptr[3],
                                  "%s: CSC column pointers", what);
                        }
                        CHECK(strcmp(f.format, "op4") == 0
                                  && strcmp(f.variant, bin ? "binary" : "text") == 0
                                  && f.big_endian == (bin ? big : -1)
                                  && f.word_bytes == (bin ? (w8 ? 8 : 4) : 0),
                              "%s: file description", what);
                        gm_file_free(&f);
                    }
}

/* A text OP4 typed by hand (not by the fixture): 3 x 2, real double,
 * Fortran 'D' exponents, 5E16.9 format, one dense and one non-bigmat
 * matrix, blank-free adjacent negative numbers. */
static void test_hand_text(void)
{
    const char *txt =
        "       2       3       2       2HAND    1P,5D16.9\n"
        "       1       1       3\n"
        " 1.000000000D+00-2.500000000D-01 3.000000000D+02\n"
        "       2       2       1\n"
        "-7.000000000D+00\n"
        "       3       1       1\n"
        " 1.000000000D+00\n"
        "       2       3       2       2SPRS    1P,5E16.9\n"
        "       2       0       6\n"
        /* IS = row 1 + (L+1)*65536 with L = 2 words (one double) */
        "      196609\n"
        " 5.000000000E-01\n"
        "      196611\n"
        "-6.000000000E+00\n"
        "       3       1       1\n"
        " 1.000000000E+00\n";
    char path[128];
    path_in(path, sizeof path, "hand.op4");
    write_bytes(path, txt, strlen(txt));
    gm_file f;
    gm_err e;
    gm_err_clear(&e);
    int st = gm_op4_read(path, NULL, &f, &e);
    CHECK(st == 0 && f.nmatrix == 2, "hand text: read (%s)", e.msg);
    if (st == 0 && f.nmatrix == 2) {
        const double h[6] = { 1.0, -0.25, 300.0, 0, -7.0, 0 };
        const double s[6] = { 0, 0, 0, 0.5, 0, -6.0 };
        CHECK(same_dense(&f.matrix[0], h, 3, 2), "hand text: HAND values");
        CHECK(same_dense(&f.matrix[1], s, 3, 2), "hand text: SPRS values");
        CHECK(f.matrix[1].nnz == 2, "hand text: SPRS keeps 2 entries");
    }
    gm_file_free(&f);
}

/* Lines shorter than their last field (pyNastran's mat_t_s1.op4: an
 * E23.16 matrix whose lines hold 22-character values, CRLF endings): the
 * field is what the line holds, as Fortran pads a short record with
 * blanks; a field that starts past the line's end is still an error. */
static void test_short_lines(void)
{
    const char *txt =
        "       2       2       2       2SHORT   1P,3E23.16\r\n"
        "       1       1       2\r\n"
        " 1.000000000000000E+00 -2.50000000000000E-01\r\n"
        "       2       2       1\r\n"
        " 7.000000000000000E+00\r\n"
        "       3       1       1\r\n"
        " 1.000000000000000E+00\r\n";
    char path[128];
    path_in(path, sizeof path, "short.op4");
    write_bytes(path, txt, strlen(txt));
    gm_file f;
    gm_err e;
    gm_err_clear(&e);
    int st = gm_op4_read(path, NULL, &f, &e);
    const double want[4] = { 1.0, -0.25, 0, 7.0 };
    CHECK(st == 0 && f.nmatrix == 1 && same_dense(&f.matrix[0], want, 2, 2),
          "short last fields, CRLF: read as Fortran pads them (%s)", e.msg);
    gm_file_free(&f);
    const char *missing =
        "       2       2       2       2SHORT   1P,3E23.16\n"
        "       1       1       2\n"
        " 1.000000000000000E+00\n";
    write_bytes(path, missing, strlen(missing));
    gm_err_clear(&e);
    st = gm_op4_read(path, NULL, &f, &e);
    CHECK(st == GMSS_E_FORMAT && strstr(e.msg, "line 3, column 24")
              && strstr(e.msg, "too short"),
          "a value missing from a line: error at its column (%s)", e.msg);
    gm_file_free(&f);
    unlink(path);
}

/* Issue 21: a value that lost characters inside its field.  Fortran's
 * Ew.d output is right-justified and ends in an exponent of at least two
 * digits, so a number that stops short of its field's end without one has
 * lost its last characters (a line cut inside a value: -406.2 written
 * "-4.062000000E+02" and cut to "-4.06" was read as -4.06); and a field
 * followed on its line by more digits is a number wider than the format
 * says (pyNastran's long_name.op4 writes 1.00000000000000000E+01 under
 * 5E16.9: the first 16 characters read 1.0, not 10). */
static void test_short_values(void)
{
    const char *head = "       1       2       2       2CUT     1P,5E16.9\n"
                       "       1       1       2\n";
    const char *tail = "       2       1       1\n 1.000000000E+00\n";
    struct {
        const char *line, *want, *what;
        int ok;
        double v0, v1;
    } cases[] = {
        { "-4.062000000E+02-1.000000000E+00", NULL, "intact", 1, -406.2,
          -1.0 },
        { "-4.062000000E+02-1.00000000E+00", NULL,
          "last field one character short, exponent intact", 1, -406.2,
          -1.0 },
        { "-1.000000000E+00-4.06", "line 3, column 17", "value cut to -4.06",
          0, 0, 0 },
        { "-1.000000000E+00-4.062000000E+0", "line 3, column 17",
          "exponent cut to one digit", 0, 0, 0 },
        { "-4.06           -1.000000000E+00", "line 3, column 1",
          "blanks inside a field where digits were", 0, 0, 0 },
        { " 1.00000000000000000E+01", "line 3, column 1",
          "number wider than its field (read as 1.0 and 0.0 before)", 0, 0,
          0 },
    };
    char path[128];
    path_in(path, sizeof path, "cut.op4");
    for (size_t k = 0; k < sizeof cases / sizeof cases[0]; k++) {
        char txt[512];
        snprintf(txt, sizeof txt, "%s%s\n%s", head, cases[k].line, tail);
        write_bytes(path, txt, strlen(txt));
        gm_file f;
        gm_err e;
        gm_err_clear(&e);
        int st = gm_op4_read(path, NULL, &f, &e);
        if (cases[k].ok) {
            const double want[2] = { cases[k].v0, cases[k].v1 };
            CHECK(st == 0 && f.nmatrix == 1
                      && same_dense(&f.matrix[0], want, 2, 1),
                  "text %s: read (%s)", cases[k].what, e.msg);
        } else {
            CHECK(st == GMSS_E_FORMAT && strstr(e.msg, path)
                      && strstr(e.msg, cases[k].want)
                      && strstr(e.msg, "field"),
                  "text %s: error at %s (%d: %s)", cases[k].what,
                  cases[k].want, st, e.msg);
        }
        gm_file_free(&f);
    }
    unlink(path);
}

/* A big-endian i32 binary OP4 built word by word: 2 x 2 RS dense
 * [[1, 0], [2, 3]] (column-major 1 2 0 3). */
static void test_hand_binary(void)
{
    unsigned char buf[256];
    size_t n = 0;
#define W32(v) (gm_put_u32(buf + n, (uint32_t)(v), 1), n += 4)
#define F32(x)                                                              \
    do {                                                                    \
        float f_ = (x);                                                     \
        uint32_t u_;                                                        \
        memcpy(&u_, &f_, 4);                                                \
        W32(u_);                                                            \
    } while (0)
    W32(24); W32(2); W32(2); W32(1); W32(1);
    memcpy(buf + n, "HB      ", 8); n += 8;
    W32(24);
    W32(20); W32(1); W32(1); W32(2); F32(1.0f); F32(2.0f); W32(20);
    W32(16); W32(2); W32(2); W32(1); F32(3.0f); W32(16);
    W32(16); W32(3); W32(1); W32(1); F32(1.0f); W32(16);
    char path[128];
    path_in(path, sizeof path, "hand.bin");
    write_bytes(path, buf, n);
    gm_file f;
    gm_err e;
    gm_err_clear(&e);
    int st = gm_op4_read(path, NULL, &f, &e);
    CHECK(st == 0 && f.nmatrix == 1 && f.big_endian == 1,
          "hand binary BE: read (%s)", e.msg);
    if (st == 0 && f.nmatrix == 1) {
        const double x[4] = { 1, 2, 0, 3 };
        CHECK(same_dense(&f.matrix[0], x, 2, 2), "hand binary: values");
        CHECK(strcmp(f.matrix[0].name, "HB") == 0, "hand binary: name");
    }
    gm_file_free(&f);

    /* the same file with the second column record's trailing length marker
     * changed: a record length that lies */
    unsigned char bad[256];
    memcpy(bad, buf, n);
    gm_put_u32(bad + 80, 99, 1); /* record at 60 */
    write_bytes(path, bad, n);
    st = gm_op4_read(path, NULL, &f, &e);
    CHECK(st == GMSS_E_FORMAT && strstr(e.msg, "byte offset 60")
              && strstr(e.msg, "disagree"),
          "lying record length: %s", e.msg);
    gm_file_free(&f);

    /* NWORDS says 5 while the record holds 2 words */
    memcpy(bad, buf, n);
    gm_put_u32(bad + 32 + 12, 5, 1);
    write_bytes(path, bad, n);
    st = gm_op4_read(path, NULL, &f, &e);
    CHECK(st == GMSS_E_FORMAT && strstr(e.msg, "NWORDS = 5")
              && strstr(e.msg, "byte offset 32"),
          "lying NWORDS: %s", e.msg);

    /* a NaN value */
    memcpy(bad, buf, n);
    gm_put_u32(bad + 32 + 16, 0x7fc00000u, 1);
    write_bytes(path, bad, n);
    st = gm_op4_read(path, NULL, &f, &e);
    CHECK(st == GMSS_E_FORMAT && strstr(e.msg, "NaN")
              && strstr(e.msg, "byte offset 48"),
          "binary NaN: %s", e.msg);
    {
        gm_op4_dense *dm = NULL;
        int32_t ndm = 0;
        gm_err_clear(&e);
        st = gm_op4_read_dense(path, NULL, &f, &dm, &ndm, &e);
        CHECK(st == GMSS_E_FORMAT && strstr(e.msg, "NaN")
                  && strstr(e.msg, "byte offset 48") && !dm && ndm == 0,
              "binary NaN, dense read: %s", e.msg);
    }

    /* a header claiming 2e9 rows */
    memcpy(bad, buf, n);
    gm_put_u32(bad + 8, 2000000000u, 1);
    write_bytes(path, bad, n);
    st = gm_op4_read(path, NULL, &f, &e);
    CHECK(st == GMSS_E_LIMIT && strstr(e.msg, "byte offset 0"),
          "binary 2e9 rows: %s", e.msg);

    /* complex type: the first column's two floats are one complex value;
     * the second column's single float cannot be one */
    memcpy(bad, buf, n);
    gm_put_u32(bad + 16, 3, 1);
    write_bytes(path, bad, n);
    st = gm_op4_read(path, NULL, &f, &e);
    CHECK(st == GMSS_E_FORMAT && strstr(e.msg, "byte offset 60"),
          "complex matrix with half a value: %s", e.msg);
    /* drop the second column record (bytes 60..83): a valid complex file */
    memcpy(bad, buf, 60);
    memcpy(bad + 60, buf + 84, n - 84);
    gm_put_u32(bad + 16, 3, 1);
    write_bytes(path, bad, n - 24);
    st = gm_op4_read(path, NULL, &f, &e);
    CHECK(st == GMSS_E_UNSUPPORTED && strstr(e.msg, "complex"),
          "binary complex only: %s", e.msg);

    /* every truncation of the file fails cleanly, none succeeds */
    int all_fail = 1;
    for (size_t cut = 1; cut < n; cut++) {
        write_bytes(path, buf, cut);
        st = gm_op4_read(path, NULL, &f, &e);
        if (st == 0 || f.nmatrix != 0 || !strstr(e.msg, "byte offset"))
            all_fail = 0;
        gm_file_free(&f);
    }
    CHECK(all_fail, "every truncation of a binary file is an error with a "
                    "byte offset");
#undef W32
#undef F32
}

/* A read that succeeded must hand over a well-formed CSC matrix: column
 * pointers from 0 to nnz, never decreasing, every row index inside the
 * matrix (gmss_matrix_csc passes them to a host as they are). */
static int csc_ok(const gm_file *f, char *why, size_t n)
{
    for (int32_t k = 0; k < f->nmatrix; k++) {
        const gm_matrix *a = &f->matrix[k];
        if (a->nrow < 0 || a->ncol < 0 || a->colptr[0] != 0
            || a->colptr[a->ncol] != a->nnz) {
            snprintf(why, n, "matrix %s: %d x %d, colptr[0] %lld, colptr[ncol]"
                     " %lld, nnz %lld", a->name, a->nrow, a->ncol,
                     (long long)a->colptr[0], (long long)a->colptr[a->ncol],
                     (long long)a->nnz);
            return 0;
        }
        for (int32_t j = 0; j < a->ncol; j++)
            if (a->colptr[j + 1] < a->colptr[j]) {
                snprintf(why, n, "matrix %s: colptr decreases at %d", a->name,
                         j);
                return 0;
            }
        for (int64_t q = 0; q < a->nnz; q++)
            if (a->rowind[q] < 0 || a->rowind[q] >= a->nrow) {
                snprintf(why, n, "matrix %s: entry %lld has row index %d of "
                         "%d rows", a->name, (long long)q, a->rowind[q],
                         a->nrow);
                return 0;
            }
    }
    return 1;
}

/* Issue 21: 8-byte-word binary OP4 with extreme row / count / column
 * fields.  Every 8-byte word of every record of the fixture (dense,
 * non-bigmat and bigmat; RS and RD; both byte orders) is set in turn to
 * each of fx_op4_extreme[]; each read must either fail with a message
 * naming the file and a byte offset, or give well-formed matrices.  On
 * main this found signed overflow in `irow - 1 + nv / nc` and
 * `bin_int() - 1` (UBSan) and, in a plain build, an accepted matrix whose
 * row indices were -2 and -1. */
static void test_word8_extremes(void)
{
    static const char *sp_name[] = { "dense", "nonbigmat", "bigmat" };
    fx_op4_matrix m = { "AMAT", 5, 4, 2, A };
    char path[128];
    path_in(path, sizeof path, "w8.op4");
    int nread = 0, nok = 0, nerr = 0, nbad = 0;
    char first_bad[400] = "";
    for (int big = 0; big <= 1; big++)
        for (int type = 1; type <= 2; type++)
            for (int sp = 0; sp < 3; sp++) {
                fx_op4_opts o = { 1, big, 1, type, sp };
                if (fx_op4_write(path, &m, 1, &o) != 0) {
                    CHECK(0, "i64 fixture written");
                    return;
                }
                size_t n = 0;
                unsigned char *p = slurp(path, &n);
                unsigned char *q = malloc(n);
                size_t body[64], len[64];
                int nrec = p && q ? fx_op4_records(p, n, big, body, len, 64)
                                  : 0;
                for (int r = 0; r < nrec; r++)
                    for (size_t wd = 0; wd + 8 <= len[r]; wd += 8)
                        for (int v = 0; v < FX_OP4_NEXTREME; v++) {
                            memcpy(q, p, n);
                            fx_op4_put_word(q + body[r] + wd, 8, big,
                                            fx_op4_extreme[v]);
                            write_bytes(path, q, n);
                            gm_file f;
                            gm_err e;
                            gm_err_clear(&e);
                            int st = gm_op4_read(path, NULL, &f, &e);
                            char why[200] = "";
                            nread++;
                            if (st == 0 && csc_ok(&f, why, sizeof why))
                                nok++;
                            else if (st != 0 && strstr(e.msg, path)
                                     && strstr(e.msg, "byte offset"))
                                nerr++;
                            else {
                                if (!nbad++)
                                    snprintf(first_bad, sizeof first_bad,
                                             "%s %s %s record %d word %zu = "
                                             "%lld: status %d %s%s",
                                             big ? "BE" : "LE",
                                             type == 1 ? "RS" : "RD",
                                             sp_name[sp], r, wd / 8,
                                             (long long)fx_op4_extreme[v], st,
                                             e.msg, why);
                            }
                            gm_file_free(&f);
                        }
                free(p);
                free(q);
            }
    CHECK(nread > 1000 && nbad == 0,
          "i64 OP4, every word set to each extreme value: %d reads, %d "
          "well-formed, %d errors naming file and byte offset, %d other "
          "(first: %s)", nread, nok, nerr, nbad, first_bad);

    /* the named cases: dense IROW = INT64_MAX (first row past the end and
     * `irow - 1 + nv` overflowing), bigmat L + 1 = INT64_MIN (`L - 1`) */
    struct {
        int sp, rec;
        size_t word;
        int64_t v;
        const char *need;
        int at; /* byte offset named, relative to the record body */
    } named[] = {
        { FX_OP4_DENSE, 1, 1, INT64_MAX, "from row 9223372036854775807", -4 },
        { FX_OP4_DENSE, 1, 1, INT64_MAX - 1, "from row 9223372036854775806",
          -4 },
        { FX_OP4_BIGMAT, 1, 3, INT64_MIN, "string", 24 },
        { FX_OP4_BIGMAT, 1, 4, INT64_MAX, "at row 9223372036854775807", 24 },
        { FX_OP4_NONBIGMAT, 1, 3, INT64_MAX, "string", 24 },
    };
    for (size_t k = 0; k < sizeof named / sizeof named[0]; k++) {
        fx_op4_opts o = { 1, 0, 1, 2, named[k].sp };
        fx_op4_write(path, &m, 1, &o);
        size_t n = 0;
        unsigned char *p = slurp(path, &n);
        size_t body[64], len[64];
        int nrec = fx_op4_records(p, n, 0, body, len, 64);
        if (named[k].rec < nrec && (named[k].word + 1) * 8 <= len[named[k].rec])
            fx_op4_put_word(p + body[named[k].rec] + 8 * named[k].word, 8, 0,
                            named[k].v);
        write_bytes(path, p, n);
        free(p);
        gm_file f;
        gm_err e;
        gm_err_clear(&e);
        int st = gm_op4_read(path, NULL, &f, &e);
        char where[48];
        snprintf(where, sizeof where, "byte offset %lld",
                 (long long)body[named[k].rec] + named[k].at);
        CHECK(st == GMSS_E_FORMAT && strstr(e.msg, "AMAT")
                  && strstr(e.msg, named[k].need) && strstr(e.msg, where),
              "i64 %s record %d word %zu = %lld: error naming %s, '%s' "
              "(%d: %s)", sp_name[named[k].sp], named[k].rec, named[k].word,
              (long long)named[k].v, where, named[k].need, st, e.msg);
        gm_file_free(&f);
    }
    unlink(path);
}

static void test_bad_text(void)
{
    char path[128];
    path_in(path, sizeof path, "bad.op4");
    gm_file f;
    gm_err e;
    struct {
        const char *txt, *want, *what;
        int status;
    } cases[] = {
        { "       1       2       2       2X       1P,3E23.16\n"
          "       1       1       2\n"
          " 1.0000000000000000E+00                    NaN\n"
          "       2       1       1\n 1.0E+00\n",
          "line 3, column 24: value is NaN", "NaN value", GMSS_E_FORMAT },
        { "       1       2       2       2X       1P,3E23.16\n"
          "       1       1       2\n"
          " 1.0000000000000000E+00 garbage-garbage-garbag\n",
          "line 3", "garbage value", GMSS_E_FORMAT },
        { "       1       2       2       2X       1P,3E23.16\n"
          "       1       2       2\n"
          " 1.0000000000000000E+00 1.0000000000000000E+00\n",
          "line 2", "rows beyond the matrix", GMSS_E_FORMAT },
        { "       1       2       2       2X       1P,3E23.16\n"
          "       1       1       2\n",
          "truncated", "truncated column", GMSS_E_FORMAT },
        { "       1       2       2       2X       1P,3E23.16\n"
          "       1       1       1\n"
          " 1.0000000000000000E+00\n",
          "closing column", "no closing record", GMSS_E_FORMAT },
        { "               1  -1000000000000       2       2X       "
          "1P,3E23.16|I16\n",
          "line 1", "1e12 rows", GMSS_E_LIMIT },
        { "       1       3       2       2X       1P,3E23.16\n"
          "       1       0       3\n"
          "     589825\n 1.0E+00\n",
          "line 3", "non-bigmat string beyond the rows", GMSS_E_FORMAT },
        { "       1       2       2       4X       1P,3E23.16\n"
          "       1       1       2\n"
          " 1.0000000000000000E+00 2.0000000000000000E+00\n"
          "       2       1       1\n 1.0000000000000000E+00\n",
          "complex", "complex only", GMSS_E_UNSUPPORTED },
    };
    for (size_t k = 0; k < sizeof cases / sizeof cases[0]; k++) {
        write_bytes(path, cases[k].txt, strlen(cases[k].txt));
        gm_err_clear(&e);
        int st = gm_op4_read(path, NULL, &f, &e);
        CHECK(st == cases[k].status && strstr(e.msg, cases[k].want)
                  && strstr(e.msg, path) && f.nmatrix == 0,
              "text %s: %s", cases[k].what, e.msg);
        gm_file_free(&f);
    }

    /* a complex matrix followed by a real one: the real one is read, the
     * complex one skipped with a notice */
    const char *mixed =
        "       1       2       2       4C       1P,3E23.16\n"
        "       1       1       2\n"
        " 1.0000000000000000E+00 2.0000000000000000E+00\n"
        "       2       1       1\n 1.0000000000000000E+00\n"
        "       1       2       2       2R       1P,3E23.16\n"
        "       1       2       1\n"
        " 6.5000000000000000E+00\n"
        "       2       1       1\n 1.0000000000000000E+00\n";
    write_bytes(path, mixed, strlen(mixed));
    int st = gm_op4_read(path, NULL, &f, &e);
    CHECK(st == 0 && f.nmatrix == 1 && f.ntable == 2 && f.nnotice == 1
              && strstr(f.notice[0], "complex")
              && strcmp(f.matrix[0].name, "R") == 0
              && f.matrix[0].nnz == 1 && f.matrix[0].rowind[0] == 1
              && f.matrix[0].val[0] == 6.5,
          "complex + real: real read, complex skipped with a notice (%s)",
          f.nnotice ? f.notice[0] : e.msg);
    gm_file_free(&f);

    write_bytes(path, "", 0);
    st = gm_op4_read(path, NULL, &f, &e);
    CHECK(st == GMSS_E_FORMAT && strstr(e.msg, "empty"), "empty: %s", e.msg);
    write_bytes(path, "hello world, this is not OP4\n", 29);
    st = gm_op4_read(path, NULL, &f, &e);
    CHECK(st == GMSS_E_FORMAT && strstr(e.msg, "not an OP4"),
          "garbage file: %s", e.msg);
    st = gm_op4_read(dir, NULL, &f, &e);
    CHECK(st == GMSS_E_IO && strstr(e.msg, "directory"), "directory: %s",
          e.msg);
    path_in(path, sizeof path, "missing.op4");
    st = gm_op4_read(path, NULL, &f, &e);
    CHECK(st == GMSS_E_IO, "missing file: %s", e.msg);
    CHECK(!gm_op4_sniff((const unsigned char *)"$TITLE   = x", 12),
          "punch text is not sniffed as OP4");
}

/* want_matrices = 0: inventory only */
static void test_inventory_only(void)
{
    fx_op4_matrix m = { "AMAT", 5, 4, 2, A };
    fx_op4_opts o = { 1, 0, 0, 2, FX_OP4_DENSE };
    char path[128];
    path_in(path, sizeof path, "inv.op4");
    fx_op4_write(path, &m, 1, &o);
    gm_read_opts ro;
    gm_read_opts_default(&ro);
    ro.want_matrices = 0;
    gm_file f;
    gm_err e;
    int st = gm_op4_read(path, &ro, &f, &e);
    CHECK(st == 0 && f.nmatrix == 0 && f.ntable == 1
              && strstr(f.table[0].what, "5 x 4"),
          "inventory without values: %s", f.ntable ? f.table[0].what : "");
    gm_file_free(&f);
}

/* A dense read allocates the header's nrow x ncol before any value: the
 * claim is held against the file (gm_op4_dense_cap, op4.h).  The hand
 * binary file of test_hand_binary (108 bytes) with its header made to claim
 * 100000 x 10000 (1e9 values, 8 GB; under GM_OP4_DENSE_MAX_VALUES) and a
 * closing record to match: refused, naming the claim and the bytes, before
 * the allocation (the old reader allocated 8 GB and returned a matrix of
 * zeros with 3 values).  The same file claiming 1000 x 1000 (under the
 * floor) reads, its 3 values in place.  The text route: a 3-line file
 * claiming 200000 x 2000 likewise. */
static void test_dense_claims(void)
{
    unsigned char buf[128];
    size_t n = 0;
#define W32(v) (gm_put_u32(buf + n, (uint32_t)(v), 1), n += 4)
#define F32(x)                                                              \
    do {                                                                    \
        float f_ = (x);                                                     \
        uint32_t u_;                                                        \
        memcpy(&u_, &f_, 4);                                                \
        W32(u_);                                                            \
    } while (0)
    W32(24); W32(10000); W32(100000); W32(2); W32(1);
    memcpy(buf + n, "HUGE    ", 8); n += 8;
    W32(24);
    W32(20); W32(1); W32(1); W32(2); F32(1.0f); F32(2.0f); W32(20);
    W32(16); W32(2); W32(2); W32(1); F32(3.0f); W32(16);
    W32(16); W32(10001); W32(1); W32(1); F32(1.0f); W32(16);
#undef W32
#undef F32
    char path[128];
    path_in(path, sizeof path, "hand.bin");
    write_bytes(path, buf, n);
    gm_file f;
    gm_err e;
    gm_err_clear(&e);
    gm_op4_dense *dm = NULL;
    int32_t ndm = 0;
    int st = gm_op4_read_dense(path, NULL, &f, &dm, &ndm, &e);
    CHECK(st == GMSS_E_FORMAT && strstr(e.msg, "100000 x 10000")
              && strstr(e.msg, "108 bytes") && strstr(e.msg, "byte offset 0")
              && !dm && ndm == 0,
          "dense read: a 108-byte file claiming 1e9 values refused before "
          "the allocation (rc %d: %s)", st, e.msg);
    gm_file_free(&f);
    st = gm_op4_read(path, NULL, &f, &e);
    CHECK(st == GMSS_OK && f.nmatrix == 1 && f.matrix[0].nnz == 3,
          "the CSC read of the same file (allocates by content) reads its "
          "3 values (rc %d: %s)", st, e.msg);
    gm_file_free(&f);

    gm_put_u32(buf + 4, 1000, 1);
    gm_put_u32(buf + 8, 1000, 1);
    gm_put_u32(buf + 88, 1001, 1);
    write_bytes(path, buf, n);
    gm_err_clear(&e);
    st = gm_op4_read_dense(path, NULL, &f, &dm, &ndm, &e);
    CHECK(st == GMSS_OK && ndm == 1 && dm[0].nrow == 1000
              && dm[0].ncol == 1000 && dm[0].val[0] == 1.0
              && dm[0].val[1] == 2.0 && dm[0].val[1001] == 3.0
              && dm[0].val[2] == 0.0,
          "dense read: the same file claiming 1000 x 1000 (under the "
          "floor of %lld values) reads, values in place (rc %d: %s)",
          (long long)GM_OP4_DENSE_FLOOR, st, e.msg);
    gm_op4_dense_free(dm, ndm);
    dm = NULL;
    ndm = 0;
    gm_file_free(&f);

    const char *txt =
        "    2000  200000       2       2TXT     1P,5D16.9\n"
        "       1       1       1\n"
        " 1.000000000D+00\n"
        "    2001       1       1\n"
        " 1.000000000D+00\n";
    path_in(path, sizeof path, "hand.op4");
    write_bytes(path, txt, strlen(txt));
    gm_err_clear(&e);
    st = gm_op4_read_dense(path, NULL, &f, &dm, &ndm, &e);
    CHECK(st == GMSS_E_FORMAT && strstr(e.msg, "200000 x 2000")
              && strstr(e.msg, "bytes") && !dm && ndm == 0,
          "dense read of a text file: 4e8 values from a %zu-byte file "
          "refused (rc %d: %s)", strlen(txt), st, e.msg);
    gm_file_free(&f);
}

int main(void)
{
    snprintf(dir, sizeof dir, "/tmp/gmss_op4_XXXXXX");
    if (!mkdtemp(dir))
        check_skip_all("cannot create a temporary directory");
    test_variants();
    test_hand_text();
    test_short_lines();
    test_short_values();
    test_hand_binary();
    test_dense_claims();
    test_word8_extremes();
    test_bad_text();
    test_inventory_only();
    const char *names[] = { "v.op4", "hand.op4", "hand.bin", "bad.op4",
                            "inv.op4" };
    for (size_t k = 0; k < sizeof names / sizeof names[0]; k++) {
        char p[128];
        path_in(p, sizeof p, names[k]);
        unlink(p);
    }
    rmdir(dir);
    return check_done();
}
