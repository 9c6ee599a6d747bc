/* fuzz_op4.c — libFuzzer harness for the op4 reader (io/op4.c).
 *
 * Two kinds of input:
 *
 *  - a whole file, text or binary (the raw mode);
 *  - "GMSSOP4W" + a recipe (the structured mode, issue 21): byte 8 picks a
 *    binary fixture (tests/fixture_op4.h: dense / non-bigmat / bigmat, RS /
 *    RD, byte order, 8-byte words unless bit 5 is set), then every 11 bytes
 *    set one word of the file: record index, word index, value selector
 *    and 8 value bytes.  The values are fx_op4_extreme[] (INT64_MIN/MAX
 *    and their neighbours, 2^31, 2^48 + 1), small integers (-4..27: row,
 *    column and count fields that almost fit) or the raw bytes.  Random
 *    byte flips rarely produce a row field of exactly INT64_MAX - 1 in an
 *    otherwise valid record; these inputs do in one step (the signed
 *    overflows of `row + nv - 1` and `L - 1` of issue 21).
 *
 * Either way the file goes through the sniffer and gm_op4_read with
 * everything requested, and once more asking for eigenvalues only, and
 * through gm_op4_read_dense (session 12), whose matrices must equal the
 * CSC read's entry for entry when both succeed.  The
 * harness aborts on a failure without a message and on a success whose
 * matrices are not well-formed CSC (column pointers from 0 to nnz, never
 * decreasing; every row index inside the matrix): gmss_matrix_csc hands
 * those arrays to a host as they are.  Build: meson setup build-fuzz
 * -Dfuzz=true with CC=clang (see tests/fuzz/README.md).
 */
#include "fuzz_input.h"

#include <string.h>

#include "fixture_op4.h"
#include "op4.h"

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size);

#define W8_MAGIC "GMSSOP4W"
#define W8_EDIT_BYTES 11
#define W8_MAX_EDITS 8

/* A (5 x 4) with an empty column and zeros inside columns; B symmetric. */
static const double A[20] = {0, 1.5, 0, -2.25, 0, 4, 0.125, 8, 0, 0,
                             0, 0,   0, 0,     0, 0, 0,     0, 0, -1024.5};
static const double B[9] = {2, -1, 0, -1, 2, -1, 0, -1, 2};

/* Build the recipe's binary file into a malloc'ed buffer (*n bytes). */
static unsigned char *build_recipe(const uint8_t *p, size_t n, size_t *len)
{
    unsigned sel = n > 0 ? p[0] : 0;
    fx_op4_opts o = {1, (int)((sel >> 2) & 1), !((sel >> 5) & 1),
                     1 + (int)((sel >> 3) & 1), (int)(sel & 3) % 3};
    fx_op4_matrix m[2] = {{"AMAT", 5, 4, 2, A}, {"BSYM", 3, 3, 6, B}};
    int nmat = (sel >> 4) & 1 ? 2 : 1;
    char path[64];
    snprintf(path, sizeof path, "/dev/shm/gmss_fuzz_op4_%ld", (long)getpid());
    if (fx_op4_write(path, m, nmat, &o) != 0) {
        snprintf(path, sizeof path, "/tmp/gmss_fuzz_op4_%ld", (long)getpid());
        if (fx_op4_write(path, m, nmat, &o) != 0)
            return NULL;
    }
    FILE *f = fopen(path, "rb");
    unsigned char *buf = malloc(4096);
    *len = f && buf ? fread(buf, 1, 4096, f) : 0;
    if (f)
        fclose(f);
    unlink(path);
    if (!buf)
        return NULL;
    const int w = o.word8 ? 8 : 4;
    size_t body[64], rlen[64];
    int nrec = fx_op4_records(buf, *len, o.big_endian, body, rlen, 64);
    int ned = 0;
    for (size_t at = 1; at + W8_EDIT_BYTES <= n && ned < W8_MAX_EDITS && nrec;
         at += W8_EDIT_BYTES, ned++) {
        const uint8_t *q = p + at;
        int r = q[0] % nrec;
        size_t nw = rlen[r] / (size_t)w;
        if (nw == 0)
            continue;
        size_t wd = q[1] % nw;
        int64_t raw;
        memcpy(&raw, q + 3, 8);
        unsigned vs = q[2] % 3;
        int64_t v = vs == 0 ? fx_op4_extreme[(size_t)(raw & 0xff)
                                             % FX_OP4_NEXTREME]
                    : vs == 1 ? (raw & 0x1f) - 4
                              : raw;
        fx_op4_put_word(buf + body[r] + wd * (size_t)w, w, o.big_endian, v);
    }
    return buf;
}

static void check_csc(const gm_file *f)
{
    for (int32_t k = 0; k < f->nmatrix; k++) {
        const gm_matrix *a = &f->matrix[k];
        if (a->nrow < 0 || a->ncol < 0 || a->colptr[0] != 0
            || a->colptr[a->ncol] != a->nnz)
            abort();
        for (int32_t j = 0; j < a->ncol; j++)
            if (a->colptr[j + 1] < a->colptr[j])
                abort();
        for (int64_t q = 0; q < a->nnz; q++)
            if (a->rowind[q] < 0 || a->rowind[q] >= a->nrow)
                abort();
    }
}

/* The dense route (gm_op4_read_dense, what io/cbread.c reads OTMs with)
 * against the CSC read of the same file: when both succeed, the same real
 * matrices with the same values, entry for entry (zeros where the CSC
 * matrix has no entry).  The CSC read f is the one with everything asked
 * for. */
static void check_dense(const char *path, const gm_file *csc, int csc_rc)
{
    gm_file f;
    gm_err e;
    gm_err_clear(&e);
    gm_op4_dense *dm = NULL;
    int32_t ndm = 0;
    int rc = gm_op4_read_dense(path, NULL, &f, &dm, &ndm, &e);
    fuzz_check_read(rc, &e);
    if (rc == GMSS_OK) {
        if (f.nmatrix != 0)
            abort(); /* the matrices go to dm only */
        for (int32_t k = 0; k < ndm; k++)
            if (!dm[k].val || dm[k].nrow < 0 || dm[k].ncol < 0)
                abort();
    }
    if (rc == GMSS_OK && csc_rc == GMSS_OK) {
        if (ndm != csc->nmatrix)
            abort();
        for (int32_t k = 0; k < ndm; k++) {
            const gm_matrix *a = &csc->matrix[k];
            const gm_op4_dense *d = &dm[k];
            if (a->nrow != d->nrow || a->ncol != d->ncol
                || strcmp(a->name, d->name) != 0)
                abort();
            size_t nv = (size_t)d->nrow * (size_t)d->ncol, got = 0;
            for (int32_t j = 0; j < a->ncol; j++)
                for (int64_t q = a->colptr[j]; q < a->colptr[j + 1]; q++) {
                    if (d->val[(size_t)j * (size_t)d->nrow
                               + (size_t)a->rowind[q]] != a->val[q])
                        abort();
                    got++;
                }
            size_t nz = 0;
            for (size_t i = 0; i < nv; i++)
                nz += d->val[i] != 0.0;
            if (nz > got)
                abort(); /* a value the CSC read does not have */
        }
    }
    gm_op4_dense_free(dm, ndm);
    if (rc == GMSS_OK)
        gm_file_free(&f);
}

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    char path[64];
    const size_t nm = sizeof W8_MAGIC - 1;
    unsigned char *built = NULL;
    if (size >= nm && memcmp(data, W8_MAGIC, nm) == 0) {
        size_t len = 0;
        built = build_recipe(data + nm, size - nm, &len);
        if (!built)
            return 0;
        data = built;
        size = len;
    }
    int fd = fuzz_input_open(data, size, path, sizeof path);
    (void)gm_op4_sniff(data, (int64_t)size);
    for (int pass = 0; pass < 2; pass++) {
        gm_read_opts o;
        gm_read_opts_default(&o);
        if (pass == 1) {
            o.want_shapes = 0;
            o.want_elements = 0;
            o.want_matrices = 0;
        }
        gm_file f;
        gm_err e;
        gm_err_clear(&e);
        int rc = gm_op4_read(path, &o, &f, &e);
        fuzz_check_read(rc, &e);
        if (rc == GMSS_OK)
            check_csc(&f);
        if (pass == 0)
            check_dense(path, &f, rc);
        gm_file_free(&f);
    }
    close(fd);
    free(built);
    return 0;
}
