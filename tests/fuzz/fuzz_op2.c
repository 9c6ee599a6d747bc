/* fuzz_op2.c — libFuzzer harness for the op2 reader (io/op2.c).
 *
 * Each input is one whole file: it goes through the format sniffer and then
 * gm_op2_read with everything requested (shapes, elements, matrices),
 * serially, again with 3 value threads and again walking every piece of
 * every record (GMSS_OP2_PREDICT=0) — all three must agree: status,
 * message, points and shapes bit for bit — and once more asking for
 * eigenvalues only, so both the decoding and the skipping paths run.  The result is freed; LeakSanitizer checks that
 * nothing leaks on success or on error.  Build: meson setup build-fuzz
 * -Dfuzz=true with CC=clang (see tests/fuzz/README.md).
 */
#include "fuzz_input.h"

#include "op2.h"

#include <stdlib.h>
#include <string.h>

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size);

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
    gm_file_free(&f1);
    gm_file_free(&f3);
    (void)read_op2(path, 0, 1, &f1, &e1);
    gm_file_free(&f1);
    close(fd);
    return 0;
}
