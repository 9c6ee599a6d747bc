/* fuzz_op4.c — libFuzzer harness for the op4 reader (io/op4.c).
 *
 * Each input is one whole file: it goes through the format sniffer and then
 * gm_op4_read with everything requested (shapes, elements, matrices), and
 * once more asking for eigenvalues only, so both the decoding and the
 * skipping paths run.  The result is freed; LeakSanitizer checks that
 * nothing leaks on success or on error.  Build: meson setup build-fuzz
 * -Dfuzz=true with CC=clang (see tests/fuzz/README.md).
 */
#include "fuzz_input.h"

#include "op4.h"

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size);

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    char path[64];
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
        gm_file_free(&f);
    }
    close(fd);
    return 0;
}
