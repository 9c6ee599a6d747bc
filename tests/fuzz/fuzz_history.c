/* fuzz_history.c — libFuzzer harness for the event-history reader
 * (io/history.c: CSV, OP4 and MATLAB .mat v5 / v7.3 through libmatio) and
 * the cubic resampling of what it reads (core/resample.c).
 *
 * Each input is one whole file read by gm_history_read as a 3-mode history
 * at 100 Hz when it has no time vector; a successful read must be 3 x nt,
 * finite, and is resampled by 2.  The .mat checking child is off
 * (GMSS_HDF5_ISOLATE=0, as fuzz_h5msc's inner reads): a crash inside
 * libmatio is then a finding, reported with its stack.  Build: meson setup
 * build-fuzz -Dfuzz=true with CC=clang (tests/fuzz/README.md).
 */
#include "fuzz_input.h"

#include <math.h>
#include <string.h>

#include "history.h"
#include "resample.h"

int LLVMFuzzerInitialize(int *argc, char ***argv);
int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size);

int LLVMFuzzerInitialize(int *argc, char ***argv)
{
    (void)argc;
    (void)argv;
    setenv("GMSS_HDF5_ISOLATE", "0", 1);
    return 0;
}

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    char path[64];
    fuzz_input_tmpfile(data, size, path, sizeof path);
    gm_history_spec sp = {path, "fuzz", NULL, NULL, 100, 3};
    gm_history h;
    gm_err e;
    gm_err_clear(&e);
    int rc = gm_history_read(&sp, NULL, &h, &e);
    fuzz_check_read(rc, &e);
    if (rc == GMSS_OK) {
        if (h.nmode != 3 || h.nt < 2 || !(h.dt > 0))
            abort();
        for (size_t i = 0; i < (size_t)3 * h.nt; i++)
            if (!isfinite(h.x[i]))
                abort();
        if (h.nt >= 4 && h.nt < 100000) {
            double *y = malloc(sizeof(double) * 3 *
                               (size_t)gm_resample_length(h.nt, 2));
            if (y && gm_resample_cubic(3, h.nt, h.x, 2, y, &e) != GMSS_OK)
                abort();
            free(y);
        }
    }
    gm_history_free(&h);
    unlink(path);
    return 0;
}
