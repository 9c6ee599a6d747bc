/* fuzz_h5msc.c — libFuzzer harness for the h5msc reader (io/h5msc.c).
 *
 * Each input is one whole file, written to a tmpfs file (HDF5 cannot open
 * a memfd through /proc/self/fd): it goes through the format sniffer and then
 * gm_h5msc_read with everything requested (shapes, elements, matrices), and
 * once more asking for eigenvalues only, so both the decoding and the
 * skipping paths run.  The result is freed, and no HDF5 object may remain
 * open afterwards (H5Fget_obj_count); LeakSanitizer checks gmss's own
 * allocations (HDF5's internal ones are suppressed, tests/fuzz/lsan.supp).
 * Each read first runs in a forked checking child (io/isolate.h), so a
 * crash inside libhdf5 on a damaged file ends as GMSS_E_FORMAT, not as a
 * fuzzer crash; gmss's own crashes still abort.  Build: meson setup build-fuzz
 * -Dfuzz=true with CC=clang (see tests/fuzz/README.md).
 */
#include "fuzz_input.h"

#include <hdf5.h>
#include <string.h>

#include "h5msc.h"

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size);

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    char path[96];
    fuzz_input_tmpfile(data, size, path, sizeof path);
    (void)gm_h5msc_sniff(data, (int64_t)size);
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
        int rc = gm_h5msc_read(path, &o, &f, &e);
        fuzz_check_read(rc, &e);
        /* gmss's own code crashed in the checking child (io/isolate.h):
         * the child's sanitizer report is in the log; fail loudly here too.
         * A crash inside libhdf5 is the file's fault and a clean error. */
        if (rc == GMSS_E_INTERNAL && strstr(e.msg, "checking process"))
            abort();
        gm_file_free(&f);
        /* Every file, group, dataset, datatype and attribute the reader
         * opened must be closed again, on success and on every error path:
         * an id left open keeps the file (and its descriptor) alive and is
         * invisible to LeakSanitizer. */
        if (H5Fget_obj_count(H5F_OBJ_ALL, H5F_OBJ_ALL) > 0)
            abort();
    }
    unlink(path);
    return 0;
}
