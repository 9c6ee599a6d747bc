/* bench_pair.c — pair-bound throughput (pairs/s) of the paper closed form and
 * the exact 2-DOF peak, 1 and 2 threads, median of 5 runs; and, with
 * --grid FILE, the paper/exact validity grid of doc/pair-bounds.md as CSV.
 *
 *   bench_pair [--pairs N] [--exact-pairs N] [--grid FILE]
 *
 * For each figure: wall rate (pairs / wall second) and CPU rate (pairs /
 * CPU second of the process, all threads: on a shared, loaded machine the
 * steadier figure).  The paper form is also run through the reference
 * root path pair_peak_paper_scan (one call a pair, the code before issue
 * 20) in the same invocation: its rate and the largest relative difference
 * of the two are printed, so the speed-up is a ratio of the same run.
 *
 * Pairs are spread log-uniformly over R in [0.5, 2], mu in [1e-4, 1] with
 * xi1 = xi2 cycling through 0.005, 0.02, 0.05 (the validity grid). */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "pair.h"

#define RUNS 5

static double now_s(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return ts.tv_sec + 1e-9 * ts.tv_nsec;
}

static int cmp_d(const void *a, const void *b)
{
    double x = *(const double *)a, y = *(const double *)b;
    return (x > y) - (x < y);
}

static const double XIS[3] = {0.005, 0.02, 0.05};

static double beat_ratio(double R, double mu)
{
    return sqrt((R - 1) * (R - 1) + mu) / sqrt((R + 1) * (R + 1) + mu);
}

/* The validity grid: nR x nmu x 3 points, CSV to f (may be NULL), summary
 * to stdout. */
static int grid(FILE *f, int nR, int nmu)
{
    if (f)
        fprintf(f, "R,mu,xi,q,exact,paper,paper_over_exact,a5,"
                   "a5_over_exact\n");
    /* worst per xi: overall, seed analog band R in [1/1.2, 1.25] with
     * mu >= 1e-3, method band R in [0.8, 1.25] with mu >= 1e-3 */
    for (int x = 0; x < 3; x++) {
        double xi = XIS[x];
        double hi = 0, lo = 0, hiR = 0, hiM = 0, loR = 0, loM = 0;
        double band_hi = 0, band_lo = 0, q15 = 0, q10 = 0;
        long n_bad = 0, n = 0;
        for (int i = 0; i < nR; i++) {
            double R = 0.5 * pow(4.0, (double)i / (nR - 1));
            for (int j = 0; j < nmu; j++) {
                double mu = 1e-4 * pow(1e4, (double)j / (nmu - 1));
                double pe, pp, pa;
                gm_err e;
                if (pair_peak_exact(R, mu, xi, xi, &pe, NULL, &e) ||
                    pair_peak_paper(R, mu, xi, xi, &pp, &e) ||
                    pair_peak_a5(R, mu, xi, xi, &pa, &e)) {
                    fprintf(stderr, "grid R=%g mu=%g xi=%g: %s\n", R, mu, xi,
                            e.msg);
                    return 1;
                }
                double r = pp / pe, q = beat_ratio(R, mu);
                if (f)
                    fprintf(f, "%.6g,%.6g,%.3g,%.5f,%.8g,%.8g,%.6f,%.8g,%.6f\n",
                            R, mu, xi, q, pe, pp, r, pa, pa / pe);
                n++;
                if (fabs(r - 1) > 0.03)
                    n_bad++;
                if (r - 1 > hi) {
                    hi = r - 1;
                    hiR = R;
                    hiM = mu;
                }
                if (r - 1 < lo) {
                    lo = r - 1;
                    loR = R;
                    loM = mu;
                }
                if (R >= 0.8 - 1e-12 && R <= 1.25 + 1e-12 && mu >= 1e-3) {
                    band_hi = fmax(band_hi, r - 1);
                    band_lo = fmin(band_lo, r - 1);
                }
                if (q < 0.15)
                    q15 = fmax(q15, fabs(r - 1));
                if (q < 0.10)
                    q10 = fmax(q10, fabs(r - 1));
            }
        }
        printf("xi=%.3f: paper/exact-1 in [%+.4f (R=%.3f mu=%.2g), %+.4f "
               "(R=%.3f mu=%.2g)]; |err|>3%% at %ld of %ld; "
               "R[0.8,1.25]xmu[1e-3,1]: [%+.4f, %+.4f]; q<0.10: %.4f; "
               "q<0.15: %.4f\n",
               xi, lo, loR, loM, hi, hiR, hiM, n_bad, n, band_lo, band_hi,
               q10, q15);
    }
    return 0;
}

static double cpu_s(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts);
    return ts.tv_sec + 1e-9 * ts.tv_nsec;
}

/* form 0/1: pair_peak_batch; form 2: pair_peak_paper_scan one by one.
 * Median wall and CPU rates of RUNS runs into *wall, *cpu. */
static void median_rate(int form, size_t n, const double *R, const double *mu,
                        const double *xi, int threads, double *out,
                        double *wall, double *cpu)
{
    double rate[RUNS], crate[RUNS];
    for (int r = 0; r < RUNS; r++) {
        gm_err e;
        double t0 = now_s(), c0 = cpu_s();
        if (form == 2) {
            for (size_t k = 0; k < n; k++)
                if (pair_peak_paper_scan(R[k], mu[k], xi[k], xi[k], &out[k],
                                         &e)) {
                    fprintf(stderr, "scan pair %zu: %s\n", k, e.msg);
                    exit(1);
                }
        } else if (pair_peak_batch((gm_pair_form)form, n, R, mu, xi, xi,
                                   threads, out, &e)) {
            fprintf(stderr, "batch: %s\n", e.msg);
            exit(1);
        }
        rate[r] = n / (now_s() - t0);
        crate[r] = n / (cpu_s() - c0);
    }
    qsort(rate, RUNS, sizeof rate[0], cmp_d);
    qsort(crate, RUNS, sizeof crate[0], cmp_d);
    *wall = rate[RUNS / 2];
    *cpu = crate[RUNS / 2];
}

int main(int argc, char **argv)
{
    size_t n = 1000000, nx = 20000;
    const char *grid_file = NULL;
    for (int a = 1; a < argc; a++) {
        if (!strcmp(argv[a], "--pairs") && a + 1 < argc)
            n = (size_t)strtoul(argv[++a], NULL, 10);
        else if (!strcmp(argv[a], "--exact-pairs") && a + 1 < argc)
            nx = (size_t)strtoul(argv[++a], NULL, 10);
        else if (!strcmp(argv[a], "--grid") && a + 1 < argc)
            grid_file = argv[++a];
        else {
            fprintf(stderr, "usage: %s [--pairs N] [--exact-pairs N] "
                            "[--grid FILE]\n", argv[0]);
            return 2;
        }
    }
    if (grid_file) {
        FILE *f = fopen(grid_file, "w");
        if (!f) {
            perror(grid_file);
            return 1;
        }
        printf("grid 25 x 13 x 3 (written to %s):\n", grid_file);
        int st = grid(f, 25, 13);
        fclose(f);
        if (st)
            return st;
        printf("fine grid 121 x 49 x 3 (summary only):\n");
        return grid(NULL, 121, 49);
    }
    if (n == 0 || nx == 0)
        return 2;
    if (nx > n)
        nx = n;
    double *R = malloc(n * sizeof *R), *mu = malloc(n * sizeof *mu);
    double *xi = malloc(n * sizeof *xi), *out = malloc(n * sizeof *out);
    if (!R || !mu || !xi || !out)
        return 1;
    unsigned long s = 12345;
    for (size_t k = 0; k < n; k++) { /* LCG: deterministic spread */
        s = s * 6364136223846793005UL + 1442695040888963407UL;
        double u1 = (double)(s >> 11) / 9007199254740992.0;
        s = s * 6364136223846793005UL + 1442695040888963407UL;
        double u2 = (double)(s >> 11) / 9007199254740992.0;
        R[k] = 0.5 * pow(4.0, u1);
        mu[k] = 1e-4 * pow(1e4, u2);
        xi[k] = XIS[k % 3];
    }
    printf("pairs: %zu (exact form: the first %zu), R in [0.5,2], mu in "
           "[1e-4,1], xi1 = xi2 in {0.005,0.02,0.05}; median of %d runs\n",
           n, nx, RUNS);
    double *ref = malloc(n * sizeof *ref);
    if (!ref)
        return 1;
    double w, c, w1 = 0, c1 = 0;
    median_rate(2, n, R, mu, xi, 1, ref, &w, &c);
    printf("paper  reference (scan, 1 thread): %11.0f pairs/s wall %11.0f "
           "pairs/s cpu\n", w, c);
    double cref = c;
    for (int t = 1; t <= 2; t++) {
        median_rate(0, n, R, mu, xi, t, out, &w, &c);
        if (t == 1)
            w1 = w, c1 = c;
        printf("paper  %d thread%s:                %11.0f pairs/s wall "
               "%11.0f pairs/s cpu  (%.1fx the reference cpu rate%s)\n", t,
               t > 1 ? "s" : " ", w, c, c / cref,
               t > 1 ? "" : "");
        if (t == 2)
            printf("paper  2 threads / 1 thread: wall %.2fx, cpu %.2fx\n",
                   w / w1, c / c1);
    }
    double dmax = 0;
    for (size_t k = 0; k < n; k++)
        dmax = fmax(dmax, fabs(out[k] / ref[k] - 1));
    printf("paper  largest |batch / reference - 1| over the %zu pairs: "
           "%.3g\n", n, dmax);
    for (int t = 1; t <= 2; t++) {
        median_rate(1, nx, R, mu, xi, t, out, &w, &c);
        printf("exact  %d thread%s:                %11.0f pairs/s wall "
               "%11.0f pairs/s cpu\n", t, t > 1 ? "s" : " ", w, c);
    }
    free(ref);
    free(R);
    free(mu);
    free(xi);
    free(out);
    return 0;
}
