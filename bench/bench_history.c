/* bench_history.c — reading event histories (io/history.h) and resampling
 * them (core/resample.h) at the size of issue 17: 500 LV modes, 20 s at
 * 1 kHz (20 001 samples, 1e7 values), as CSV (17 digits), binary OP4, .mat
 * v5 and .mat v7.3.  Target: each read <= 2 s.
 *   bench_history [DIR] [MODES] [SECONDS] [RATE]
 * Writes its files into DIR (default /tmp), prints wall seconds, best of 3. */
#include <math.h>
#include <matio.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/resource.h>
#include <time.h>

#include "../tests/fixture_op4.h"
#include "history.h"
#include "resample.h"

static double now(void)
{
    struct timespec t;
    clock_gettime(CLOCK_MONOTONIC, &t);
    return (double)t.tv_sec + 1e-9 * (double)t.tv_nsec;
}

/* CPU seconds of this process and its finished children (the .mat
 * checking child): on the shared machine (load 15-20 on 2 cores) wall time
 * is several times CPU time; CPU time is what an idle machine's wall time
 * would be for these single-threaded reads. */
static double cpu(void)
{
    struct rusage a, b;
    getrusage(RUSAGE_SELF, &a);
    getrusage(RUSAGE_CHILDREN, &b);
    return (double)(a.ru_utime.tv_sec + a.ru_stime.tv_sec + b.ru_utime.tv_sec +
                    b.ru_stime.tv_sec) +
           1e-6 * (double)(a.ru_utime.tv_usec + a.ru_stime.tv_usec +
                           b.ru_utime.tv_usec + b.ru_stime.tv_usec);
}

int main(int argc, char **argv)
{
    const char *dir = argc > 1 ? argv[1] : "/tmp";
    int C = argc > 2 ? atoi(argv[2]) : 500;
    double T = argc > 3 ? atof(argv[3]) : 20, sr = argc > 4 ? atof(argv[4]) : 1000;
    int nt = (int)(T * sr) + 1;
    double *x = malloc(sizeof(double) * (size_t)C * nt);
    double *t = malloc(sizeof(double) * (size_t)nt);
    for (int k = 0; k < nt; k++) {
        t[k] = k / sr;
        for (int c = 0; c < C; c++)
            x[c + (size_t)C * k] = sin(0.37 * (c + 1) * t[k]) * (1 + 0.01 * c);
    }
    char p[4][512];
    snprintf(p[0], sizeof p[0], "%s/bench_history.csv", dir);
    snprintf(p[1], sizeof p[1], "%s/bench_history.op4", dir);
    snprintf(p[2], sizeof p[2], "%s/bench_history5.mat", dir);
    snprintf(p[3], sizeof p[3], "%s/bench_history73.mat", dir);
    FILE *f = fopen(p[0], "w");
    if (!f)
        return 1;
    fprintf(f, "time");
    for (int c = 0; c < C; c++)
        fprintf(f, ",qdd_%d", c + 1);
    fprintf(f, "\n");
    for (int k = 0; k < nt; k++) {
        fprintf(f, "%.17g", t[k]);
        for (int c = 0; c < C; c++)
            fprintf(f, ",%.17g", x[c + (size_t)C * k]);
        fprintf(f, "\n");
    }
    fclose(f);
    fx_op4_matrix mx[2] = {{"QDD", C, nt, 2, x}, {"TIME", 1, nt, 2, t}};
    fx_op4_opts oo = {1, 0, 0, 2, FX_OP4_DENSE};
    if (fx_op4_write(p[1], mx, 2, &oo))
        return 1;
    for (int v = 0; v < 2; v++) {
        mat_t *m = Mat_CreateVer(p[2 + v], NULL, v ? MAT_FT_MAT73 : MAT_FT_MAT5);
        if (!m)
            return 1;
        size_t d[2] = {(size_t)C, (size_t)nt}, dt[2] = {1, (size_t)nt};
        matvar_t *a = Mat_VarCreate("qdd", MAT_C_DOUBLE, MAT_T_DOUBLE, 2, d, x,
                                    MAT_F_DONT_COPY_DATA);
        matvar_t *b = Mat_VarCreate("t", MAT_C_DOUBLE, MAT_T_DOUBLE, 2, dt, t,
                                    MAT_F_DONT_COPY_DATA);
        Mat_VarWrite(m, a, MAT_COMPRESSION_NONE);
        Mat_VarWrite(m, b, MAT_COMPRESSION_NONE);
        Mat_VarFree(a);
        Mat_VarFree(b);
        Mat_Close(m);
    }
    printf("%d modes x %d samples (%.0f s at %.0f Hz)\n", C, nt, T, sr);
    const char *name[4] = {"csv", "op4 binary", ".mat v5", ".mat v7.3"};
    int bad = 0;
    for (int i = 0; i < 4; i++) {
        double best = 1e30, bestc = 1e30;
        for (int rep = 0; rep < 3; rep++) {
            gm_history h;
            gm_err e;
            gm_history_spec sp = {p[i], "bench", NULL, NULL, 0, C};
            double t0 = now(), c0 = cpu();
            int rc = gm_history_read(&sp, NULL, &h, &e);
            double w = now() - t0, wc = cpu() - c0;
            bestc = wc < bestc ? wc : bestc;
            if (rc) {
                printf("%s: %s\n", name[i], e.msg);
                return 1;
            }
            for (size_t q = 0; q < (size_t)C * nt; q++)
                if (fabs(h.x[q] - x[q]) > 1e-15 * (1 + fabs(x[q]))) {
                    printf("%s: value %zu differs\n", name[i], q);
                    bad = 1;
                    break;
                }
            gm_history_free(&h);
            best = w < best ? w : best;
        }
        printf("read %-10s wall %8.3f s, cpu %8.3f s %s\n", name[i], best,
               bestc, bestc <= 2 ? "(cpu <= 2 s)" : "(cpu ABOVE the 2 s)");
    }
    int32_t r = 4;
    double *y = malloc(sizeof(double) * (size_t)C * (size_t)gm_resample_length(nt, r));
    double t0 = now(), c0 = cpu();
    gm_err e;
    if (gm_resample_cubic(C, nt, x, r, y, &e))
        return 1;
    printf("resample x %d     wall %8.3f s, cpu %8.3f s\n", r, now() - t0,
           cpu() - c0);
    free(y);
    free(x);
    free(t);
    return bad;
}
