/* bench_modes.c — read time against the number of modes (issue 21).
 *
 *   bench_modes [MAX_MODES] [FORMAT]
 *
 * For N = 1e3, 1e4, 1e5, 1e6 (up to MAX_MODES, default 1e6) one-point modes,
 * writes a punch file (fixture_punch: one $EIGENVECTOR block per mode) and
 * an OP2 file (fixture_op2: LAMA and one OUGV1 header/data pair per mode,
 * 32-bit little-endian) into a mkdtemp directory under /tmp, reads each
 * with the project's reader (shapes wanted, one thread), prints the best of
 * 3 reads (wall and process CPU time), the time per mode, and the ratio of the read
 * time to that of N / 10: about 10 for a read linear in N, 100 for a
 * quadratic one (both readers were quadratic before issue 21: 80k punch
 * modes 1.6 s, 160k 6.1 s, 320k 23.9 s).  FORMAT "punch" or "op2" runs one of the two.
 * The files are deleted afterwards.  Not a test: figures go to
 * doc/formats-op2.md and doc/formats-text.md.
 */
#define _DEFAULT_SOURCE 1
#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <time.h>
#include <unistd.h>

#include "../tests/fixture_op2.h" /* tests/ is not on the bench include path */
#include "../tests/fixture_punch.h"
#include "op2.h"
#include "punch.h"

static double clock_s(clockid_t id)
{
    struct timespec t;
    clock_gettime(id, &t);
    return (double)t.tv_sec + 1e-9 * (double)t.tv_nsec;
}

static long long file_bytes(const char *path)
{
    struct stat st;
    return stat(path, &st) == 0 ? (long long)st.st_size : -1;
}

typedef int (*reader)(const char *, const gm_read_opts *, gm_file *, gm_err *);

/* Best of runs reads of path (wall time; *cpu the process CPU time of that
 * read, which a loaded machine disturbs less); -1 when a read fails or
 * gives the wrong number of modes. */
static double time_read(reader rd, const char *path, int32_t n, int runs,
                        double *cpu)
{
    double best = -1;
    for (int r = 0; r < runs; r++) {
        gm_read_opts o;
        gm_read_opts_default(&o);
        o.threads = 1;
        gm_file f;
        gm_err e;
        gm_err_clear(&e);
        double t0 = clock_s(CLOCK_MONOTONIC);
        double c0 = clock_s(CLOCK_PROCESS_CPUTIME_ID);
        int rc = rd(path, &o, &f, &e);
        double t = clock_s(CLOCK_MONOTONIC) - t0;
        double c = clock_s(CLOCK_PROCESS_CPUTIME_ID) - c0;
        int ok = rc == 0 && f.nset == 1 && f.set[0].nmode == n;
        if (!ok)
            fprintf(stderr, "read %s: %s\n", path, rc ? e.msg : "wrong count");
        gm_file_free(&f);
        if (!ok)
            return -1;
        if (best < 0 || t < best) {
            best = t;
            *cpu = c;
        }
    }
    return best;
}

int main(int argc, char **argv)
{
    int64_t max = argc > 1 ? atoll(argv[1]) : 1000000;
    const char *only = argc > 2 ? argv[2] : "";
    char dir[] = "/tmp/gmss_bench_modes_XXXXXX";
    if (!mkdtemp(dir)) {
        perror("mkdtemp");
        return 1;
    }
    int32_t *id = malloc((size_t)max * sizeof *id);
    int *idp = malloc((size_t)max * sizeof *idp);
    double *eig = malloc((size_t)max * sizeof *eig);
    double *gm = malloc((size_t)max * sizeof *gm);
    double *shape = malloc((size_t)max * 6 * sizeof *shape);
    if (!id || !idp || !eig || !gm || !shape) {
        fprintf(stderr, "out of memory\n");
        return 1;
    }
    for (int64_t k = 0; k < max; k++) {
        id[k] = (int32_t)(k + 1);
        idp[k] = (int)(k + 1);
        double f = 1.0 + 0.001 * (double)k; /* Hz, distinct */
        eig[k] = (2 * M_PI * f) * (2 * M_PI * f);
        gm[k] = 1.0;
        for (int c = 0; c < 6; c++)
            shape[k * 6 + c] = 0.125 * (c + 1);
    }
    static const int32_t pid32[1] = { 101 };
    static const int pid[1] = { 101 };
    static const char ptype[1] = { 'G' };
    printf("read time against the number of one-point modes (best of 3 "
           "reads, file synced first; shapes wanted, 1 thread)\n");
    printf("%-6s %9s %10s %9s %9s %10s %12s %12s\n", "format", "modes",
           "file MB", "read s", "CPU s", "us / mode", "t / t(N/10)",
           "CPU ratio");
    for (int fmt = 0; fmt < 2; fmt++) {
        const char *name = fmt ? "op2" : "punch";
        if (only[0] && strcmp(only, name) != 0)
            continue;
        double prev = -1, prevc = -1;
        for (int64_t n = 1000; n <= max; n *= 10) {
            char path[256];
            snprintf(path, sizeof path, "%s/modes.%s", dir, fmt ? "op2" : "pch");
            int rc;
            if (fmt == 0) {
                fx_punch_set s = { 1, "BENCH", (int)n, idp, eig, 1, pid, ptype,
                                   shape, 0, NULL, 0, NULL, 0, NULL };
                rc = fx_punch_write(path, &s, 1, NULL, 0);
            } else {
                fixture_modes m;
                memset(&m, 0, sizeof m);
                m.subcase = 1;
                m.nmode = (int32_t)n;
                m.mode_id = id;
                m.eigenvalue = eig;
                m.genmass = gm;
                m.with_lama = 1;
                m.with_vectors = 1;
                m.npoint = 1;
                m.point_id = pid32;
                m.shape = shape;
                gm_err e;
                rc = fixture_op2_write(path, 0, 4, &m, &e);
            }
            if (rc) {
                fprintf(stderr, "cannot write %s\n", path);
                return 1;
            }
            sync(); /* the read is not to compete with the write-back */
            double cpu = 0;
            double t = time_read(fmt ? gm_op2_read : gm_punch_read, path,
                                 (int32_t)n, 3, &cpu);
            double per = t / (double)n * 1e6;
            printf("%-6s %9lld %10.1f %9.4f %9.4f %10.3f %12.1f %12.1f\n",
                   name, (long long)n, (double)file_bytes(path) / 1e6, t, cpu,
                   per, prev > 0 ? t / prev : 0.0,
                   prevc > 0 ? cpu / prevc : 0.0);
            prev = t;
            prevc = cpu;
            fflush(stdout);
            unlink(path);
            if (t < 0)
                return 1;
        }
    }
    rmdir(dir);
    free(id);
    free(idp);
    free(eig);
    free(gm);
    free(shape);
    return 0;
}
