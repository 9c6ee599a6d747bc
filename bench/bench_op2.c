/* bench_op2.c — eigenvector read throughput of the OP2 reader.
 *
 *   bench_op2 [REAL.op2] [GENERATED_MB]
 *
 * For the real file (default: $GMSS_SHARED/peer-data/femap_exhaust/
 * modal_example.op2) and for a generated OP2 of GENERATED_MB megabytes
 * (default 1024; written into a mkdtemp directory under /tmp by the fixture
 * writer and deleted afterwards; 0 skips it), prints the median of 5 runs of
 *   - `cat FILE > /dev/null`           (page-cache read floor),
 *   - gm_op2_read, eigenvectors only   (want_elements = want_matrices = 0),
 *   - pyNastran reading the same file  (bench/op2_peer.py under
 *     /usr/bin/python3, when GMSS_PYNASTRAN_PATH gives its PYTHONPATH),
 * as seconds and MB/s (MB = 1e6 bytes of file), gmss's process CPU time
 * per read beside its wall time (all threads; gm_read_opts.threads = 0: one
 * per online CPU), the first of gmss's runs (huge pages not yet free), and
 *   - the floor: allocating the shapes' nmode x npoint x 6 values in the
 *     precision the reader holds them (floats for a 32-bit file, doubles
 *     for a 64-bit one) the way it does (2 MB-aligned, MADV_HUGEPAGE) and
 *     writing each once (one thread per CPU, streaming stores) — what any
 *     reader that returns the shapes in fresh memory pays, whatever its
 *     decoding costs; for a 32-bit file also the floor in doubles, what
 *     the reader paid before it kept the file's floats.
 * `cat` is started without a shell, so only its own start-up counts.
 * Not a test: figures go to doc/formats-op2.md.
 */
/* madvise(MADV_HUGEPAGE), as io/op2.c: without it the floor took 4 KB pages */
#define _DEFAULT_SOURCE 1
#include <stdint.h>
#include <sys/mman.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <time.h>
#include <unistd.h>
#include <fcntl.h>
#include <spawn.h>
#include <sys/wait.h>
#if defined(__x86_64__)
#include <emmintrin.h>
#endif

extern char **environ;

#include "../tests/fixture_op2.h" /* tests/ is not on the bench include path */
#include "op2.h"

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
    return v[n / 2];
}

/* `cat FILE > /dev/null`, started without a shell (posix_spawn, stdout
 * on /dev/null): the command's own start-up counts, a shell's does not. */
static double time_cat(const char *path)
{
    double t[RUNS];
    for (int i = 0; i < RUNS; i++) {
        posix_spawn_file_actions_t fa;
        posix_spawn_file_actions_init(&fa);
        posix_spawn_file_actions_addopen(&fa, 1, "/dev/null", O_WRONLY, 0);
        char *argv[] = { "cat", (char *)path, NULL };
        double t0 = now();
        pid_t pid;
        int st = 0;
        int rc = posix_spawnp(&pid, "cat", &fa, NULL, argv, environ);
        if (rc == 0 && waitpid(pid, &st, 0) < 0)
            rc = -1;
        t[i] = now() - t0;
        posix_spawn_file_actions_destroy(&fa);
        if (rc != 0 || !WIFEXITED(st) || WEXITSTATUS(st) != 0)
            return -1;
    }
    return median(t, RUNS);
}

static double cpu_now(void)
{
    struct timespec t;
    clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
    return (double)t.tv_sec + 1e-9 * (double)t.tv_nsec;
}

/* The floor: n values of elsize bytes (4 or 8) in fresh 2 MB-aligned,
 * huge-page-advised memory,
 * each written once, as the reader writes them: split over one thread per
 * online CPU, with streaming stores (x86-64): the best of RUNS (and the
 * first in floor_first).  On
 * the virtual machines measured, memory freed back to the host is slow to
 * touch again (first use of 1.5 GB: ~3 s against ~0.2 s), and which runs
 * get such memory varies, so the median is not a floor. */
static double floor_first = -1;
static double time_floor(size_t n, size_t elsize)
{
    double t[RUNS];
    for (int i = 0; i < RUNS; i++) {
        double t0 = now();
        void *p = NULL;
        if (posix_memalign(&p, (size_t)2 << 20, n * elsize + 16))
            return -1;
#ifdef MADV_HUGEPAGE
        (void)madvise(p, n * elsize, MADV_HUGEPAGE);
#endif
        if (elsize == sizeof(double)) {
            double *v = p;
#pragma omp parallel for schedule(static)
            for (size_t k = 0; k < n / 2; k++) {
#if defined(__x86_64__)
                _mm_stream_pd(v + 2 * k, _mm_set_pd((double)(2 * k + 1),
                                                    (double)(2 * k)));
#else
                v[2 * k] = (double)(2 * k);
                v[2 * k + 1] = (double)(2 * k + 1);
#endif
            }
            if (n % 2)
                v[n - 1] = (double)(n - 1);
        } else {
            float *v = p;
#pragma omp parallel for schedule(static)
            for (size_t k = 0; k < n / 4; k++) {
#if defined(__x86_64__)
                _mm_stream_ps(v + 4 * k, _mm_set1_ps((float)k));
#else
                for (int c = 0; c < 4; c++)
                    v[4 * k + c] = (float)k;
#endif
            }
            for (size_t k = n / 4 * 4; k < n; k++)
                v[k] = (float)k;
        }
#if defined(__x86_64__)
        _mm_sfence();
#endif
        /* the stores must not be optimised away */
        volatile unsigned char sink = ((unsigned char *)p)[n * elsize / 3];
        (void)sink;
        free(p);
        t[i] = now() - t0;
    }
    floor_first = t[0];
    double best = t[0];
    for (int i = 1; i < RUNS; i++)
        best = t[i] < best ? t[i] : best;
    return best;
}

static double gmss_cpu_median = -1, gmss_first = -1;

static double time_gmss(const char *path, int *nmode, int *npoint,
                        size_t *elsize)
{
    double t[RUNS], c[RUNS];
    gm_read_opts o;
    gm_read_opts_default(&o);
    o.want_elements = 0;
    o.want_matrices = 0;
    for (int i = 0; i < RUNS; i++) {
        gm_file f;
        gm_err e;
        gm_err_clear(&e);
        double t0 = now(), c0 = cpu_now();
        int rc = gm_op2_read(path, &o, &f, &e);
        t[i] = now() - t0;
        c[i] = cpu_now() - c0;
        if (rc) {
            fprintf(stderr, "bench_op2: %s\n", e.msg);
            gm_file_free(&f);
            return -1;
        }
        *nmode = f.nset ? f.set[0].nmode : 0;
        *npoint = f.nset ? f.set[0].npoint : 0;
        *elsize = f.nset && f.set[0].shape32 ? sizeof(float) : sizeof(double);
        gm_file_free(&f);
    }
    gmss_first = t[0];
    gmss_cpu_median = median(c, RUNS);
    return median(t, RUNS);
}

static double time_pynastran(const char *path, const char *script)
{
    const char *pp = getenv("GMSS_PYNASTRAN_PATH");
    if (!pp || !*pp)
        return -1;
    char cmd[4096];
    snprintf(cmd, sizeof cmd, "PYTHONPATH='%s' /usr/bin/python3 '%s' '%s' %d",
             pp, script, path, RUNS);
    FILE *p = popen(cmd, "r");
    if (!p)
        return -1;
    char line[512];
    double s = -1;
    while (fgets(line, sizeof line, p)) {
        const char *m = strstr(line, "median_s=");
        if (m)
            s = atof(m + 9);
    }
    pclose(p);
    return s;
}

static void report(const char *label, const char *path, const char *script)
{
    struct stat st;
    if (stat(path, &st) != 0) {
        printf("%s: %s missing, skipped\n", label, path);
        return;
    }
    double mb = (double)st.st_size / 1e6;
    int nmode = 0, npoint = 0;
    size_t es = sizeof(double);
    double tg = time_gmss(path, &nmode, &npoint, &es); /* warms the cache */
    double first = gmss_first;
    /* the floors right after gmss's reads, before pyNastran's large arrays
     * fragment free memory (which makes huge pages slow to find) */
    size_t nv = (size_t)nmode * (size_t)npoint * 6;
    double tf = time_floor(nv, es), tf_first = floor_first;
    double td = es == sizeof(double) ? -1 : time_floor(nv, sizeof(double));
    double tc = time_cat(path);
    double tp = time_pynastran(path, script);
    printf("%s: %s, %.1f MB, %d modes x %d points, median of %d runs\n", label,
           path, mb, nmode, npoint, RUNS);
    if (tc > 0)
        printf("  cat > /dev/null   %9.4f s  %8.1f MB/s\n", tc, mb / tc);
    if (tg > 0)
        printf("  gmss gm_op2_read  %9.4f s  %8.1f MB/s   (CPU %.4f s; first "
               "of the runs %.4f s)\n", tg, mb / tg, gmss_cpu_median, first);
    if (tf > 0)
        printf("  floor: fresh %.0f MB of %s written once (threads, "
               "streaming)  %9.4f s  "
               "%8.1f MB/s of file  (best of %d; first %.4f s)\n",
               (double)nv * (double)es / 1e6,
               es == sizeof(double) ? "doubles" : "floats (as held)", tf,
               mb / tf, RUNS, tf_first);
    if (td > 0)
        printf("  floor in doubles: fresh %.0f MB  %9.4f s  (best of %d; "
               "first %.4f s)\n", (double)nv * 8 / 1e6, td, RUNS,
               floor_first);
    if (tp > 0)
        printf("  pyNastran         %9.4f s  %8.1f MB/s\n", tp, mb / tp);
    else
        printf("  pyNastran         (not run: set GMSS_PYNASTRAN_PATH)\n");
    if (tg > 0 && tc > 0)
        printf("  ratios: gmss / cat %.2f; pyNastran / gmss %.1f; floor / cat "
               "%.2f; gmss / floor %.2f\n", tg / tc, tp > 0 ? tp / tg : -1.0,
               tf > 0 ? tf / tc : -1.0, tf > 0 ? tg / tf : -1.0);
    fflush(stdout);
}

int main(int argc, char **argv)
{
    char real[1024], script[1024];
    const char *shared = getenv("GMSS_SHARED");
    const char *src = getenv("GMSS_SOURCE_ROOT");
    if (argc > 1 && argv[1][0])
        snprintf(real, sizeof real, "%s", argv[1]);
    else
        snprintf(real, sizeof real, "%s/peer-data/femap_exhaust/modal_example.op2",
                 shared ? shared : "../shared");
    snprintf(script, sizeof script, "%s/bench/op2_peer.py", src ? src : ".");
    long gen_mb = argc > 2 ? atol(argv[2]) : 1024;

    report("real", real, script);
    if (gen_mb <= 0)
        return 0;

    char dir[] = "/tmp/gmss_bench_op2_XXXXXX";
    if (!mkdtemp(dir)) {
        perror("mkdtemp");
        return 1;
    }
    char path[1100];
    snprintf(path, sizeof path, "%s/generated.op2", dir);
    /* 10 modes; each point is 8 words of 4 bytes per mode */
    enum { NMODE = 10 };
    int64_t npoint = gen_mb * 1000000 / (NMODE * 32);
    int32_t *ids = malloc((size_t)npoint * sizeof *ids);
    int32_t mode_id[NMODE];
    double eig[NMODE], gmass[NMODE];
    for (int k = 0; k < NMODE; k++) {
        mode_id[k] = k + 1;
        eig[k] = 1e3 * (k + 1) * (k + 1);
        gmass[k] = 1.0;
    }
    for (int64_t i = 0; i < npoint; i++)
        ids[i] = (int32_t)(i + 1);
    fixture_modes fm;
    memset(&fm, 0, sizeof fm);
    fm.subcase = 1;
    fm.nmode = NMODE;
    fm.mode_id = mode_id;
    fm.eigenvalue = eig;
    fm.genmass = gmass;
    fm.with_lama = 1;
    fm.with_vectors = 1;
    fm.npoint = (int32_t)npoint;
    fm.point_id = ids;
    gm_err e;
    gm_err_clear(&e);
    double t0 = now();
    int rc = ids ? fixture_op2_write(path, 0, 4, &fm, &e) : -1;
    free(ids);
    if (rc) {
        fprintf(stderr, "bench_op2: %s\n", e.msg);
        unlink(path);
        rmdir(dir);
        return 1;
    }
    printf("generated %s in %.1f s\n", path, now() - t0);
    report("generated", path, script);
    unlink(path);
    rmdir(dir);
    return 0;
}
