/* fuzz_op2.c — libFuzzer harness for the op2 reader (io/op2.c).
 *
 * Each input is one whole file: it goes through the format sniffer and then
 * gm_op2_read with everything requested (shapes, elements, matrices),
 * serially, again with 3 value threads and again walking every piece of
 * every record (GMSS_OP2_PREDICT=0) — all three must agree: status,
 * message, points and shapes bit for bit — and once more asking for
 * eigenvalues only, so both the decoding and the skipping paths run.  The
 * result is freed; LeakSanitizer checks that nothing leaks on success or
 * on error.  Build: meson setup build-fuzz -Dfuzz=true with CC=clang (see
 * tests/fuzz/README.md).
 *
 * Record-aware mutation (issue 21): half of the mutations find the file's
 * record groups (op2_records.h) and change one the way a damaged file
 * does — a results-header word (approach code, table code, element type,
 * subcase, mode number, eigenvalue, format, width) set to a value another
 * record has there, to 0, -1, +-1 of itself or a 64-bit extreme; an entry
 * word of a data record (LAMA's eigenvalue, radians, cycles; a point id);
 * a whole group removed (the header of a lost data record) or a (header,
 * data) pair written twice, with the later record numbers renumbered so
 * the framing stays valid.  Byte-level mutations (libFuzzer's own) rarely
 * keep the framing valid, so they did not reach the content checks these
 * defects needed.
 */
#include "fuzz_input.h"

#include "meff.h"
#include <math.h>
#include "op2.h"
#include "op2_records.h"

#include <stdlib.h>
#include <string.h>

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size);
size_t LLVMFuzzerCustomMutator(uint8_t *data, size_t size, size_t max_size,
                               unsigned int seed);
size_t LLVMFuzzerMutate(uint8_t *data, size_t size, size_t max_size);

static uint64_t rnd_next(uint64_t *s)
{
    *s ^= *s << 13;
    *s ^= *s >> 7;
    *s ^= *s << 17;
    return *s;
}

/* One record-aware mutation of data (size, capacity max); the new size,
 * or 0 when the file has no record to mutate. */
static size_t op2_mutate_records(uint8_t *data, size_t size, size_t max,
                                 uint64_t *rs)
{
    op2r_file f;
    if (op2r_scan(data, (int64_t)size, &f) || f.nrec == 0) {
        op2r_free(&f);
        return 0;
    }
    int32_t i = (int32_t)(rnd_next(rs) % (uint64_t)f.nrec);
    const op2r_rec *r = &f.rec[i];
    int64_t n = (int64_t)size;
    int what = (int)(rnd_next(rs) % 8);
    if (what == 6) {
        op2r_remove(&f, data, &n, i);
    } else if (what == 7) {
        if (op2r_duplicate_pair(&f, data, &n, (int64_t)max, i))
            n = 0;
    } else if (r->data >= 0 && r->dlen >= f.wb) {
        int64_t nw = r->dlen / f.wb;
        /* header words 1..11 most of the time, else any word */
        int64_t w = what < 4 && nw >= 11 ? (int64_t)(rnd_next(rs) % 11)
                                         : (int64_t)(rnd_next(rs) % (uint64_t)nw);
        uint8_t *p = data + op2r_word_at(&f, i, w);
        int64_t v = op2r_word(&f, p);
        /* the same word of another record of the same size (its header) */
        int32_t j = (int32_t)(rnd_next(rs) % (uint64_t)f.nrec);
        int64_t other = op2r_word_at(&f, j, w);
        switch (rnd_next(rs) % 9) {
        case 0: v = 0; break;
        case 1: v = -1; break;
        case 2: v = (int64_t)((uint64_t)v + 1); break; /* wraps, no UB */
        case 3: v = (int64_t)((uint64_t)v - 1); break;
        case 4: v = f.wb == 8 ? INT64_MAX : INT32_MAX; break;
        case 5: v = f.wb == 8 ? INT64_MIN : INT32_MIN; break;
        case 6: if (other >= 0) v = op2r_word(&f, data + other); break;
        case 7: op2r_put_real(&f, p, op2r_real(&f, p) * 1.5 + 1.0);
                op2r_free(&f);
                return size;
        default: v = (int64_t)(rnd_next(rs) % 100); break;
        }
        op2r_put_word(&f, p, v);
    } else {
        n = 0;
    }
    op2r_free(&f);
    return (size_t)n;
}

size_t LLVMFuzzerCustomMutator(uint8_t *data, size_t size, size_t max_size,
                               unsigned int seed)
{
    uint64_t rs = (uint64_t)seed * 0x9E3779B97F4A7C15ull + 1;
    if (rnd_next(&rs) % 2) {
        size_t n = op2_mutate_records(data, size, max_size, &rs);
        if (n > 0)
            return n;
    }
    return LLVMFuzzerMutate(data, size, max_size);
}

/* One read: everything (result sets too) with threads as given (1 serial,
 * 3: the value threads even for small files), or eigenvalues only (the
 * skipping paths). */
static int read_op2(const char *path, int threads, int eigenvalues_only,
                    gm_file *f, gm_err *e)
{
    gm_read_opts o;
    gm_read_opts_default(&o);
    o.want_results = !eigenvalues_only;
    o.threads = threads;
    if (eigenvalues_only) {
        o.want_shapes = 0;
        o.want_elements = 0;
        o.want_matrices = 0;
    }
    gm_err_clear(e);
    int rc = gm_op2_read(path, &o, f, e);
    fuzz_check_read(rc, e);
    return rc;
}

/* The threaded read, and the read without prediction, must give what the
 * serial one gives: the same status and message, and the same mode sets
 * bit for bit. */
static void same_or_abort(int rc1, const gm_err *e1, const gm_file *a,
                          int rc3, const gm_err *e3, const gm_file *b)
{
    if (rc1 != rc3 || (rc1 && strcmp(e1->msg, e3->msg) != 0))
        abort();
    if (rc1)
        return;
    if (a->nset != b->nset)
        abort();
    for (int32_t i = 0; i < a->nset; i++) {
        const gm_modeset *x = &a->set[i], *y = &b->set[i];
        if (x->nmode != y->nmode || x->npoint != y->npoint
            || !x->shape != !y->shape || !x->shape32 != !y->shape32)
            abort();
        size_t n = (size_t)x->nmode * (size_t)x->npoint * 6;
        if (x->shape && memcmp(x->shape, y->shape, n * sizeof(double)) != 0)
            abort();
        if (x->shape32
            && memcmp(x->shape32, y->shape32, n * sizeof(float)) != 0)
            abort();
        if (x->npoint
            && memcmp(x->point, y->point, (size_t)x->npoint * sizeof *x->point))
            abort();
    }
}

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    char path[64];
    int fd = fuzz_input_open(data, size, path, sizeof path);
    (void)gm_op2_sniff(data, (int64_t)size);
    gm_file f1, f3;
    gm_err e1, e3;
    int rc1 = read_op2(path, 1, 0, &f1, &e1);
    int rc3 = read_op2(path, 3, 0, &f3, &e3);
    same_or_abort(rc1, &e1, &f1, rc3, &e3, &f3);
    gm_file_free(&f3);
    setenv("GMSS_OP2_PREDICT", "0", 1);
    rc3 = read_op2(path, 1, 0, &f3, &e3);
    unsetenv("GMSS_OP2_PREDICT");
    same_or_abort(rc1, &e1, &f1, rc3, &e3, &f3);
    /* issue 17: the MEFFMASS matrices (MPFACS, MEFMASS, RBMASSS) of
       whatever was read, for the first set's mode count and one other:
       a clean status, never a crash */
    if (rc1 == 0) {
        int32_t nm = f1.nset ? f1.set[0].nmode : 0;
        for (int k = 0; k < 2; k++) {
            gm_meff mf;
            gm_err em;
            gm_err_clear(&em);
            int rm = gm_meff_get(&f1, path, k ? nm + 1 : nm, &mf, &em);
            if (rm == 0) {
                /* session 11: the move to an interface grid (the file's
                   first grid, else id 1), whose T must be finite */
                double T[36];
                int32_t g = f1.ngrid ? f1.grid[f1.ngrid - 1].id : 1;
                for (int wm = 0; wm < 2; wm++) { /* with / without modes */
                    gm_err_clear(&em);
                    int rt = gm_meff_to_grid(
                        &f1, wm && f1.nset ? &f1.set[0] : NULL, path, g, T,
                        NULL, &em);
                    if (rt == 0) {
                        for (int q = 0; q < 36; q++)
                            if (!isfinite(T[q]))
                                abort();
                    } else if (rt != GMSS_E_FORMAT || !em.msg[0])
                        abort();
                }
                gm_meff_free(&mf);
            }
            else if (rm != GMSS_E_FORMAT && rm != GMSS_E_NOMEM)
                abort();
        }
    }
    gm_file_free(&f1);
    gm_file_free(&f3);
    (void)read_op2(path, 0, 1, &f1, &e1);
    gm_file_free(&f1);
    close(fd);
    return 0;
}
