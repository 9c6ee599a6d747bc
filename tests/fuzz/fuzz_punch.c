/* fuzz_punch.c — libFuzzer harness for the punch reader (io/punch.c).
 *
 * Each input is one whole file: it goes through the format sniffer and then
 * gm_punch_read with everything requested (shapes, elements, matrices), and
 * once more asking for eigenvalues only, so both the decoding and the
 * skipping paths run.  The result is freed; LeakSanitizer checks that
 * nothing leaks on success or on error.  Build: meson setup build-fuzz
 * -Dfuzz=true with CC=clang (see tests/fuzz/README.md).
 */
#include "fuzz_input.h"

#include "punch.h"

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size);

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    char path[64];
    int fd = fuzz_input_open(data, size, path, sizeof path);
    (void)gm_punch_sniff(data, (int64_t)size);
    for (int pass = 0; pass < 2; pass++) {
        gm_read_opts o;
        gm_read_opts_default(&o);
        o.want_results = pass == 0; /* result sets too (static subcases) */
        if (pass == 1) {
            o.want_shapes = 0;
            o.want_elements = 0;
            o.want_matrices = 0;
        }
        gm_file f;
        gm_err e;
        gm_err_clear(&e);
        int rc = gm_punch_read(path, &o, &f, &e);
        fuzz_check_read(rc, &e);
        gm_file_free(&f);
    }
    close(fd);
    return 0;
}
