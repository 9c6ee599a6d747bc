/* bench_cb.c — reading a Craig–Bampton spacecraft and its histories at the
 * size of issue 17's goal: a 300-mode CB spacecraft (6 b-set + 300 q-set
 * rows) with 1e5-row OTMs (a displacement OTM of 16 667 grids x 6 =
 * 100 002 rows, an element force OTM of 12 500 CBARs x 8 = 100 000 rows,
 * both dense binary double OP4 as NASTRAN's OUTPUT4 writes MUG1 / MEF1)
 * and 20 s of 1 kHz histories for 500 LV modes (binary OP4, 500 x 20 001).
 * Goal: the whole read <= 2 s.
 *
 *   bench_cb [DIR] [RUNS] [PEER] [reuse]
 *
 * Writes its files into DIR (default /tmp), times RUNS (default 5) reads
 * of each and prints medians of wall and CPU seconds, and the load
 * average.  PEER (default bench/op4_peer.py, run from the source root; "-" none):
 * pyYeti's OP4 reader on the same OTM and history files in the same run,
 * when PYTHONPATH reaches pyYeti (doc/craig-bampton.md, "Cost").
 * reuse: read the files an earlier run wrote into DIR.
 * The q-set is modal (K_qq = diag(ω²), M_qq = I, what NASTRAN writes), so
 * the dense OTMs' columns are moved in place, not multiplied, and become
 * the shapes and the element block without a copy (core/cb.c
 * cb_otm_modal_dense, io/cbread.c; doc/craig-bampton.md "Cost"). */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/resource.h>
#include <time.h>

#include "../tests/fixture_op4.h"
#include "cbread.h"
#include "history.h"
#include "op4.h"

#define NB 6
#define NQ 300
#define NGRID 16667
#define NELEM 12500
#define NHMODE 500
#define NHT 20001
#define MAXRUN 15

static double now(void)
{
    struct timespec t;
    clock_gettime(CLOCK_MONOTONIC, &t);
    return (double)t.tv_sec + 1e-9 * (double)t.tv_nsec;
}

/* CPU seconds of this process: on the shared machine wall time is
 * several times CPU time at high load; CPU time is what an idle
 * machine's wall time would be for these single-threaded reads. */
static double cpu(void)
{
    struct rusage a;
    getrusage(RUSAGE_SELF, &a);
    return (double)(a.ru_utime.tv_sec + a.ru_stime.tv_sec) +
           1e-6 * (double)(a.ru_utime.tv_usec + a.ru_stime.tv_usec);
}

static int cmpd(const void *a, const void *b)
{
    double x = *(const double *)a, y = *(const double *)b;
    return (x > y) - (x < y);
}

static double median(double *v, int n)
{
    qsort(v, (size_t)n, sizeof *v, cmpd);
    return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

static double loadavg(void)
{
    double l = -1;
    FILE *f = fopen("/proc/loadavg", "r");
    if (f) {
        if (fscanf(f, "%lf", &l) != 1)
            l = -1;
        fclose(f);
    }
    return l;
}

/* a deterministic pseudo-random value in [-1, 1) */
static double rnd(unsigned long long *s)
{
    *s = *s * 6364136223846793005ULL + 1442695040888963407ULL;
    return (double)(*s >> 11) / 4503599627370496.0 - 1.0;
}

static int write_files(const char *dir, char p[5][512])
{
    const int n = NB + NQ;
    snprintf(p[0], sizeof p[0], "%s/bench_cb_kaa.op4", dir);
    snprintf(p[1], sizeof p[1], "%s/bench_cb_mug1.op4", dir);
    snprintf(p[2], sizeof p[2], "%s/bench_cb_mug1.csv", dir);
    snprintf(p[3], sizeof p[3], "%s/bench_cb_mef1.op4", dir);
    snprintf(p[4], sizeof p[4], "%s/bench_cb_mef1.csv", dir);
    /* KAA: K_bb = 0, K_qq = diag((2π f_s)²), f_s 1..300 Hz; MAA: M_bb
       diag(1000 kg, 1000, 1000, 500, 500, 500), M_qq = I, M_qb the
       participation factors, 50 modes per direction carrying 90 % */
    double *K = calloc((size_t)n * n, sizeof *K);
    double *M = calloc((size_t)n * n, sizeof *M);
    static const double mb[NB] = {1000, 1000, 1000, 500, 500, 500};
    for (int i = 0; i < NB; i++)
        M[i + (size_t)n * i] = mb[i];
    for (int s = 0; s < NQ; s++) {
        int q = NB + s, i = s % NB;
        double w = 2 * 3.14159265358979 * (1 + s);
        K[q + (size_t)n * q] = w * w;
        M[q + (size_t)n * q] = 1;
        double m = sqrt(0.9 * mb[i] / (NQ / NB));
        M[q + (size_t)n * i] = M[i + (size_t)n * q] = m;
    }
    fx_op4_opts o = {1, 0, 0, 2, FX_OP4_DENSE};
    fx_op4_matrix km[2] = {{"KAA", n, n, 6, K}, {"MAA", n, n, 6, M}};
    int bad = fx_op4_write(p[0], km, 2, &o);
    free(K);
    free(M);
    unsigned long long seed = 17;
    for (int pass = 0; pass < 2 && !bad; pass++) {
        int rows = pass ? NELEM * 8 : NGRID * 6;
        double *A = malloc(sizeof *A * (size_t)rows * n);
        for (size_t k = 0; k < (size_t)rows * n; k++)
            A[k] = rnd(&seed);
        fx_op4_matrix m = {pass ? "MEF1" : "MUG1", rows, n, 2, A};
        bad = fx_op4_write(p[pass ? 3 : 1], &m, 1, &o);
        free(A);
        FILE *f = fopen(p[pass ? 4 : 2], "w");
        if (!f)
            return -1;
        static const char *const cn[8] = {"BM1A", "BM2A", "BM1B", "BM2B",
                                          "TS1",  "TS2",  "AF",   "TRQ"};
        fprintf(f, pass ? "element,type,component\n" : "grid,component\n");
        for (int r = 0; r < rows; r++)
            if (pass)
                fprintf(f, "%d,CBAR,%s\n", 100001 + r / 8, cn[r % 8]);
            else
                fprintf(f, "%d,%d\n", 1 + r / 6, r % 6 + 1);
        bad |= fclose(f) != 0;
    }
    return bad ? -1 : 0;
}

static int write_history(const char *path)
{
    double *x = malloc(sizeof *x * (size_t)NHMODE * NHT), *t = malloc(sizeof *t * NHT);
    for (int k = 0; k < NHT; k++) {
        t[k] = k / 1000.0;
        for (int c = 0; c < NHMODE; c++)
            x[c + (size_t)NHMODE * k] = sin(0.37 * (c + 1) * t[k]) * (1 + 0.01 * c);
    }
    fx_op4_matrix mx[2] = {{"QDD", NHMODE, NHT, 2, x}, {"TIME", 1, NHT, 2, t}};
    fx_op4_opts oo = {1, 0, 0, 2, FX_OP4_DENSE};
    int r = fx_op4_write(path, mx, 2, &oo);
    free(x);
    free(t);
    return r;
}

static void peer(const char *script, const char *path, int runs)
{
    char cmd[2048];
    snprintf(cmd, sizeof cmd, "/usr/bin/python3 '%s' '%s' %d 2>&1 | tail -1",
             script, path, runs);
    printf("  peer %-38s ", strrchr(path, '/') ? strrchr(path, '/') + 1 : path);
    fflush(stdout);
    if (system(cmd) != 0)
        printf("(peer failed)\n");
}

int main(int argc, char **argv)
{
    const char *dir = argc > 1 ? argv[1] : "/tmp";
    int runs = argc > 2 ? atoi(argv[2]) : 5;
    if (runs < 1 || runs > MAXRUN)
        runs = 5;
    const char *pscript = argc > 3 ? argv[3] : "bench/op4_peer.py";
    char p[5][512], ph[512];
    snprintf(ph, sizeof ph, "%s/bench_cb_hist.op4", dir);
    printf("writing the CB spacecraft (%d b + %d q), OTMs %d and %d rows, "
           "history %d x %d ...\n", NB, NQ, NGRID * 6, NELEM * 8, NHMODE, NHT);
    int reuse = argc > 4 && strcmp(argv[4], "reuse") == 0;
    if (reuse) {
        snprintf(p[0], sizeof p[0], "%s/bench_cb_kaa.op4", dir);
        snprintf(p[1], sizeof p[1], "%s/bench_cb_mug1.op4", dir);
        snprintf(p[2], sizeof p[2], "%s/bench_cb_mug1.csv", dir);
        snprintf(p[3], sizeof p[3], "%s/bench_cb_mef1.op4", dir);
        snprintf(p[4], sizeof p[4], "%s/bench_cb_mef1.csv", dir);
    } else if (write_files(dir, p) || write_history(ph)) {
        printf("cannot write into %s\n", dir);
        return 1;
    }
    printf("load average before: %.1f\n", loadavg());
    double w[4][MAXRUN], c[4][MAXRUN];
    for (int r = 0; r < runs; r++) {
        gm_err e;
        gm_err_clear(&e);
        /* 0: the displacement OTM alone through the OP4 reader */
        gm_file f;
        gm_read_opts o;
        gm_read_opts_default(&o);
        o.want_matrices = 1;
        double t0 = now(), c0 = cpu();
        if (gm_op4_read(p[1], &o, &f, &e)) {
            printf("op4: %s\n", e.msg);
            return 1;
        }
        w[0][r] = now() - t0;
        c[0][r] = cpu() - c0;
        gm_file_free(&f);
        /* 1: the whole CB spacecraft: K, M, both OTMs and their labels,
           the q-set solution, the modal OTMs, the mode set */
        gm_cb_spec sp;
        memset(&sp, 0, sizeof sp);
        sp.k_path = sp.m_path = p[0];
        sp.bset = "1-6";
        sp.dtm_path = p[1];
        sp.dtm_rows = p[2];
        sp.ltm_path = p[3];
        sp.ltm_rows = p[4];
        gm_cb_model cm;
        t0 = now();
        c0 = cpu();
        if (gm_cb_load(&sp, &cm, &e)) {
            printf("cb: %s\n", e.msg);
            return 1;
        }
        w[1][r] = now() - t0;
        c[1][r] = cpu() - c0;
        if (cm.cb.S != NQ || !cm.cb.q_modal) {
            printf("cb: %d modes, q_modal %d\n", cm.cb.S, cm.cb.q_modal);
            return 1;
        }
        gm_cb_model_free(&cm);
        /* 2: the history */
        gm_history h;
        gm_history_spec hs = {ph, "bench", "QDD", NULL, 0, NHMODE};
        t0 = now();
        c0 = cpu();
        if (gm_history_read(&hs, NULL, &h, &e)) {
            printf("history: %s\n", e.msg);
            return 1;
        }
        w[2][r] = now() - t0;
        c[2][r] = cpu() - c0;
        gm_history_free(&h);
        w[3][r] = w[1][r] + w[2][r];
        c[3][r] = c[1][r] + c[2][r];
    }
    static const char *const what[4] = {
        "OP4 MUG1 100002 x 306 (gm_op4_read)",
        "CB spacecraft (gm_cb_load, all files)",
        "history OP4 500 x 20001 (gm_history_read)",
        "spacecraft + history (the goal: <= 2 s)"};
    for (int k = 0; k < 4; k++) {
        double mw = median(w[k], runs), mc = median(c[k], runs);
        printf("%-44s median of %d: wall %7.3f s, cpu %7.3f s\n", what[k],
               runs, mw, mc);
    }
    printf("load average after: %.1f\n", loadavg());
    if (strcmp(pscript, "-") != 0) {
        peer(pscript, p[1], runs);
        peer(pscript, ph, runs);
    }
    return 0;
}
