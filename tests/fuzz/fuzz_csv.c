/* fuzz_csv.c — libFuzzer harness for the csv reader (io/csv.c).
 *
 * Each input is one whole file read by gm_csv_read; its first line is also
 * given to the shared strict number parser gm_text_number (both with and
 * without Fortran 'D' exponents), which the punch and OP4 text readers use
 * as well.  The result is freed; LeakSanitizer checks that
 * nothing leaks on success or on error.  Build: meson setup build-fuzz
 * -Dfuzz=true with CC=clang (see tests/fuzz/README.md).
 */
#include "fuzz_input.h"

#include "csv.h"

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size);

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    char path[64];
    int fd = fuzz_input_open(data, size, path, sizeof path);
    size_t line = 0;
    while (line < size && data[line] != '\n')
        line++;
    for (int allow_d = 0; allow_d < 2; allow_d++) {
        double v = 0;
        int r = gm_text_number((const char *)data, line, allow_d, &v);
        if (r == 0 && !(v - v == 0)) /* parsed must mean finite */
            abort();
    }
    {
        gm_read_opts o;
        gm_read_opts_default(&o);
        gm_file f;
        gm_err e;
        gm_err_clear(&e);
        int rc = gm_csv_read(path, &o, &f, &e);
        fuzz_check_read(rc, &e);
        gm_file_free(&f);
    }
    close(fd);
    return 0;
}
