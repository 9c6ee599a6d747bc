/* bench_bulk.c — the bulk shape getter against the per-call one, in C.
 *
 *   bench_bulk write PATH [NGRID [NMODE]]   write the generated OP2
 *   bench_bulk time PATH [CALLS]            time it through the ABI
 *
 * `write` writes a 32-bit little-endian OP2 (LAMA + OUGV1, NGRID grids,
 * default 50 000, x NMODE modes, default 300; values
 * fixture_op2_shape_value) with the tests' fixture writer.  `time` reads
 * PATH through gmss_file_read (shapes only) and prints one line each,
 * medians of 5 runs:
 *   read      gmss_file_read, seconds
 *   bulk      gmss_shapes_copy of every mode into one fresh buffer
 *             (2 MB-aligned, MADV_HUGEPAGE, as numpy allocates large
 *             arrays; the first touch of its pages included), s and GB/s
 *             (GB = 1e9 bytes of doubles delivered)
 *   bulk_warm the same into a buffer already touched
 *   percall   gmss_shape_get over CALLS (mode, grid) pairs (default
 *             200 000, spread over all modes and grids), microseconds
 *             per call, and that rate extrapolated to every pair
 * and checks a sample of the bulk values against gmss_shape_get (exit 1
 * when one differs).  bench/bench_bulk.py drives it beside the Python
 * package and pyNastran; figures go to doc/python.md.
 */
#define _DEFAULT_SOURCE 1
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/mman.h>
#include <time.h>

#include "../tests/fixture_op2.h" /* tests/ is not on the bench path */
#include "gmss.h"

#define RUNS 5

static double now(void)
{
    struct timespec t;
    clock_gettime(CLOCK_MONOTONIC, &t);
    return (double)t.tv_sec + 1e-9 * (double)t.tv_nsec;
}

static int cmp_d(const void *a, const void *b)
{
    double x = *(const double *)a, y = *(const double *)b;
    return (x > y) - (x < y);
}

static double median(double *v, int n)
{
    qsort(v, (size_t)n, sizeof *v, cmp_d);
    return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

/* n doubles, 2 MB-aligned with MADV_HUGEPAGE (numpy's large arrays) */
static double *alloc_huge(size_t n)
{
    size_t align = (size_t)2 << 20, bytes = n * sizeof(double);
    bytes = (bytes + align - 1) / align * align;
    double *p = aligned_alloc(align, bytes);
#ifdef MADV_HUGEPAGE
    if (p)
        madvise(p, bytes, MADV_HUGEPAGE);
#endif
    return p;
}

static int do_write(const char *path, int32_t ngrid, int32_t nmode)
{
    int32_t *mid = malloc((size_t)nmode * sizeof *mid);
    int32_t *pid = malloc((size_t)ngrid * sizeof *pid);
    double *eig = malloc((size_t)nmode * sizeof *eig);
    double *gm = malloc((size_t)nmode * sizeof *gm);
    if (!mid || !pid || !eig || !gm) {
        fprintf(stderr, "bench_bulk: out of memory\n");
        return 1;
    }
    for (int32_t k = 0; k < nmode; k++) {
        mid[k] = k + 1;
        double w = 2 * 3.14159265358979 * (1.0 + 0.5 * k);
        eig[k] = w * w;
        gm[k] = 1.0;
    }
    for (int32_t i = 0; i < ngrid; i++)
        pid[i] = 1000 + i;
    fixture_modes m;
    memset(&m, 0, sizeof m);
    m.subcase = 1;
    m.title = "BENCH BULK";
    m.nmode = nmode;
    m.mode_id = mid;
    m.eigenvalue = eig;
    m.genmass = gm;
    m.with_lama = 1;
    m.with_vectors = 1;
    m.npoint = ngrid;
    m.point_id = pid;
    gm_err e;
    gm_err_clear(&e);
    int rc = fixture_op2_write(path, 0, 4, &m, &e);
    if (rc)
        fprintf(stderr, "bench_bulk: %s\n", e.msg);
    else
        printf("wrote %s: %d grids x %d modes\n", path, ngrid, nmode);
    free(mid);
    free(pid);
    free(eig);
    free(gm);
    return rc != 0;
}

static int do_time(const char *path, long calls)
{
    gmss_session *s = NULL;
    gmss_session_create(&s);
    gmss_session_set_param(s, GMSS_PARAM_READ_ELEMENTS, 0);
    gmss_session_set_param(s, GMSS_PARAM_READ_MATRICES, 0);
    double tr[RUNS], tb[RUNS], tw[RUNS];
    gmss_file *f = NULL;
    for (int r = 0; r < RUNS; r++) {
        gmss_file_destroy(f);
        f = NULL;
        double t0 = now();
        if (gmss_file_read(s, path, &f)) {
            fprintf(stderr, "bench_bulk: %s\n", gmss_last_error());
            return 1;
        }
        tr[r] = now() - t0;
    }
    size_t nmode = 0, npoint = 0;
    gmss_modes_count(f, 0, &nmode);
    gmss_points_count(f, 0, &npoint);
    size_t n = nmode * npoint * 6;
    for (int r = 0; r < RUNS; r++) {
        double t0 = now();
        double *out = alloc_huge(n);
        if (!out || gmss_shapes_copy(f, 0, 0, nmode, n, out)) {
            fprintf(stderr, "bench_bulk: %s\n", gmss_last_error());
            return 1;
        }
        tb[r] = now() - t0;
        free(out);
    }
    double *out = alloc_huge(n);
    if (!out)
        return 1;
    memset(out, 0, n * sizeof *out);
    for (int r = 0; r < RUNS; r++) {
        double t0 = now();
        gmss_shapes_copy(f, 0, 0, nmode, n, out);
        tw[r] = now() - t0;
    }
    int32_t *mid = malloc(nmode * sizeof *mid);
    int32_t *pid = malloc(npoint * sizeof *pid);
    gmss_modes_get(f, 0, nmode, mid, NULL, NULL, NULL, NULL);
    gmss_points_get(f, 0, npoint, pid, NULL, NULL);
    double tp[RUNS];
    int bad = 0;
    for (int r = 0; r < RUNS; r++) {
        double c[6];
        double t0 = now();
        for (long j = 0; j < calls; j++) {
            size_t k = (size_t)(j * 7919) % nmode;
            size_t p = (size_t)(j * 104729) % npoint;
            gmss_shape_get(f, 0, mid[k], pid[p], c);
            if (r == 0 && memcmp(c, out + (k * npoint + p) * 6, sizeof c))
                bad++;
        }
        tp[r] = now() - t0;
    }
    double bytes = (double)n * sizeof(double);
    double mr = median(tr, RUNS), mb = median(tb, RUNS), mw = median(tw, RUNS);
    double mp = median(tp, RUNS) / (double)calls;
    printf("file %s: %zu modes x %zu points, %.1f MB of doubles\n", path,
           nmode, npoint, bytes / 1e6);
    printf("read      %.4f s\n", mr);
    printf("bulk      %.4f s  %.2f GB/s  (fresh buffer)\n", mb,
           bytes / mb / 1e9);
    printf("bulk_warm %.4f s  %.2f GB/s  (buffer already touched)\n", mw,
           bytes / mw / 1e9);
    printf("percall   %.3f us/call over %ld calls; every (mode, grid) pair "
           "%.1f s\n", mp * 1e6, calls, mp * (double)(nmode * npoint));
    if (bad)
        printf("MISMATCH: %d sampled values differ from gmss_shape_get\n",
               bad);
    free(out);
    free(mid);
    free(pid);
    gmss_file_destroy(f);
    gmss_session_destroy(s);
    return bad != 0;
}

int main(int argc, char **argv)
{
    if (argc >= 3 && strcmp(argv[1], "write") == 0)
        return do_write(argv[2], argc > 3 ? atoi(argv[3]) : 50000,
                        argc > 4 ? atoi(argv[4]) : 300);
    if (argc >= 3 && strcmp(argv[1], "time") == 0)
        return do_time(argv[2], argc > 3 ? atol(argv[3]) : 200000);
    fprintf(stderr, "usage: bench_bulk write PATH [NGRID [NMODE]]\n"
                    "       bench_bulk time PATH [CALLS]\n");
    return 2;
}
