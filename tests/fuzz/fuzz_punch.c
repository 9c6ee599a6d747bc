/* fuzz_punch.c — libFuzzer harness for the punch reader (io/punch.c).
 *
 * Each input is one whole file: it goes through the format sniffer and then
 * gm_punch_read with everything requested (shapes, elements, matrices), and
 * once more asking for eigenvalues only, so both the decoding and the
 * skipping paths run.  The result is freed; LeakSanitizer checks that
 * nothing leaks on success or on error.  Build: meson setup build-fuzz
 * -Dfuzz=true with CC=clang (see tests/fuzz/README.md).
 *
 * Line-aware mutation (issues 19, 21): half of the mutations change the
 * text the way a cut or edited punch file is damaged — a line deleted or
 * written twice, an 18-column value field deleted (the sequence number of
 * columns 73-80 slides into the values), a field's characters shifted
 * across a field boundary, text appended to a number ("MODE = 12xyz"),
 * every LF turned into CR, a line cut short.  Byte-level mutations seldom
 * keep a file line-structured enough to reach those checks.
 */
#include "fuzz_input.h"

#include "punch.h"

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

/* Start and end (after its LF) of line k of data, or -1. */
static int line_span(const uint8_t *d, size_t n, size_t k, size_t *a,
                     size_t *b)
{
    size_t i = 0, line = 0;
    while (i < n && line < k) {
        const uint8_t *nl = memchr(d + i, '\n', n - i);
        if (!nl)
            return -1;
        i = (size_t)(nl - d) + 1;
        line++;
    }
    if (i >= n)
        return -1;
    const uint8_t *nl = memchr(d + i, '\n', n - i);
    *a = i;
    *b = nl ? (size_t)(nl - d) + 1 : n;
    return 0;
}

static size_t punch_mutate_lines(uint8_t *d, size_t n, size_t max,
                                 uint64_t *rs)
{
    size_t lines = 0;
    for (size_t i = 0; i < n; i++)
        lines += d[i] == '\n';
    if (lines == 0)
        return 0;
    size_t a, b;
    if (line_span(d, n, (size_t)(rnd_next(rs) % lines), &a, &b))
        return 0;
    switch (rnd_next(rs) % 7) {
    case 0: /* delete the line */
        memmove(d + a, d + b, n - b);
        return n - (b - a);
    case 1: /* the line twice */
        if (n + (b - a) > max)
            return 0;
        memmove(d + b + (b - a), d + b, n - b);
        memcpy(d + b, d + a, b - a);
        return n + (b - a);
    case 2: { /* one 18-column value field deleted (columns 19-36, ...) */
        size_t f = 18 + 18 * (size_t)(rnd_next(rs) % 3);
        if (a + f + 18 > b)
            return 0;
        memmove(d + a + f, d + a + f + 18, n - (a + f + 18));
        return n - 18;
    }
    case 3: { /* characters shifted right across a field boundary */
        size_t at = a + (size_t)(rnd_next(rs) % (b - a)), k = 1 + rnd_next(rs) % 4;
        if (n + k > max)
            return 0;
        memmove(d + at + k, d + at, n - at);
        memset(d + at, ' ', k);
        return n + k;
    }
    case 4: { /* text after a number: "12" -> "12xyz", "1" -> "1.5" */
        for (size_t i = a; i + 1 < b; i++)
            if (d[i] >= '0' && d[i] <= '9' && (d[i + 1] == ' ' || d[i + 1] == '\n')
                && n + 3 <= max) {
                memmove(d + i + 4, d + i + 1, n - i - 1);
                memcpy(d + i + 1, rnd_next(rs) % 2 ? "xyz" : ".50", 3);
                return n + 3;
            }
        return 0;
    }
    case 5: /* CR-only line ends */
        for (size_t i = 0; i < n; i++)
            if (d[i] == '\n')
                d[i] = '\r';
        return n;
    default: { /* the line cut short */
        size_t keep = (size_t)(rnd_next(rs) % (b - a));
        if (b == a + keep + 1)
            return 0;
        d[a + keep] = '\n';
        memmove(d + a + keep + 1, d + b, n - b);
        return n - (b - a) + keep + 1;
    }
    }
}

size_t LLVMFuzzerCustomMutator(uint8_t *data, size_t size, size_t max_size,
                               unsigned int seed)
{
    uint64_t rs = (uint64_t)seed * 0x9E3779B97F4A7C15ull + 1;
    if (rnd_next(&rs) % 2) {
        size_t n = punch_mutate_lines(data, size, max_size, &rs);
        if (n > 0)
            return n;
    }
    return LLVMFuzzerMutate(data, size, max_size);
}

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
