/* test_peakscreen.c — exact peaks of y = A w + d screened in single
 * precision (core/peakscreen.c, issue 20) against an independent
 * reference: the same peaks and sample indices computed here by a plain
 * loop in long double (64-bit significand on x86-64), over many blocks:
 *   a. random A, W, a decaying and growing response, with and without d;
 *   b. near-ties: the peak row has values 1 + k 1e-12 at a few samples, far
 *      below single precision's resolution (the index must be the exact
 *      one);
 *   c. heavy cancellation (rows = a - (1 - 1e-9) a'): the bound is large
 *      against the value, the block falls back to dgemm;
 *   d. zero rows, zero columns, huge (1e250) and tiny (1e-250) scales;
 *   e. the screen is worth it: on a smooth response few values are
 *      recomputed (guards against a bound so loose that every value is);
 *   f. a plateau (steady part plus a 1e-6 ripple): exact peaks, and few
 *      rows fall back to dgemm (the screen works on w_k - w_ref).
 */
#include "peakscreen.h"

#include <float.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "check.h"

static double lcg(unsigned long long *s)
{
    *s = *s * 6364136223846793005ULL + 1442695040888963407ULL;
    return (double)(*s >> 11) / 4503599627370496.0 - 1.0;
}

/* reference running peaks in long double over all nt samples */
static void ref_peaks(size_t rows, size_t n, const double *A,
                      const double *W, const double *D, size_t nt,
                      double *peak, size_t *pk)
{
    for (size_t i = 0; i < rows; i++) {
        long double best = -1.0L;
        size_t bk = 0;
        for (size_t k = 0; k < nt; k++) {
            long double s = D ? (long double)D[i + rows * k] : 0.0L;
            for (size_t j = 0; j < n; j++)
                s += (long double)A[i + rows * j] * (long double)W[j + n * k];
            long double a = fabsl(s);
            if (a > best) {
                best = a;
                bk = k;
            }
        }
        peak[i] = (double)best;
        pk[i] = bk;
    }
}

/* run the screen over nt samples in blocks of cap; returns recomputed and
 * fallback counts */
static int run_screen(size_t rows, size_t n, const double *A,
                      const double *W, const double *D, size_t nt,
                      size_t cap, double *peak, size_t *pk, size_t *nrec,
                      size_t *nfb)
{
    gm_ps_map mp;
    gm_ps_block bl;
    gm_err e;
    gm_err_clear(&e);
    if (gm_ps_map_init(&mp, rows, n, A, rows, cap, &e) ||
        gm_ps_block_init(&bl, n, cap, &e))
        return -1;
    for (size_t i = 0; i < rows; i++) {
        peak[i] = 0.0;
        pk[i] = 0;
    }
    for (size_t k0 = 0; k0 < nt; k0 += cap) {
        size_t nb = nt - k0 < cap ? nt - k0 : cap;
        gm_ps_block_set(&bl, W + n * k0, n, nb);
        gm_ps_peaks(&mp, &bl, W + n * k0, n, D ? D + rows * k0 : NULL, rows,
                    k0, peak, pk);
    }
    *nrec = mp.n_recomputed;
    *nfb = mp.n_fallback;
    gm_ps_map_free(&mp);
    gm_ps_block_free(&bl);
    return 0;
}

/* compare with the reference: peaks to a few ulps of the row's scale
 * sum_j |A_ij| max|w| (the double dot's own rounding), indices equal
 * unless the two values tie within that */
static void compare(const char *name, size_t rows, size_t n, const double *A,
                    const double *W, const double *D, size_t nt, size_t cap,
                    size_t *nrec_out, size_t *nfb_out)
{
    double *p = calloc(rows, sizeof *p), *pr = calloc(rows, sizeof *pr);
    size_t *k = calloc(rows, sizeof *k), *kr = calloc(rows, sizeof *kr);
    size_t nrec = 0, nfb = 0;
    int st = run_screen(rows, n, A, W, D, nt, cap, p, k, &nrec, &nfb);
    CHECK(st == 0, "%s: screen ran", name);
    ref_peaks(rows, n, A, W, D, nt, pr, kr);
    double wmax = 0.0, worst = 0.0;
    for (size_t i = 0; i < n * nt; i++)
        wmax = fmax(wmax, fabs(W[i]));
    int idx_ok = 1;
    for (size_t i = 0; i < rows; i++) {
        double sc = 0.0;
        for (size_t j = 0; j < n; j++)
            sc += fabs(A[i + rows * j]);
        sc = sc * wmax + (D ? fabs(pr[i]) : 0.0);
        double tol = (double)(n + 4) * DBL_EPSILON * sc;
        double d = fabs(p[i] - pr[i]);
        if (sc > 0.0)
            worst = fmax(worst, d / sc);
        CHECK(d <= tol || (sc == 0.0 && p[i] == pr[i]),
              "%s: row %zu peak %.17g, reference %.17g (diff %.3g, tol %.3g)",
              name, i, p[i], pr[i], d, tol);
        if (k[i] != kr[i]) {
            /* a tie within rounding: the reference's value at k[i] */
            long double s = D ? (long double)D[i + rows * k[i]] : 0.0L;
            for (size_t j = 0; j < n; j++)
                s += (long double)A[i + rows * j] *
                     (long double)W[j + n * k[i]];
            idx_ok &= fabs((double)fabsl(s) - pr[i]) <= tol;
        }
    }
    CHECK(idx_ok, "%s: peak sample indices equal the reference's (or tie "
          "within rounding)", name);
    printf("# %s: %zu rows x %zu, %zu samples: max |diff| / scale %.3g, %zu "
           "values recomputed (%.2f %%), %zu rows x blocks by dgemm\n",
           name, rows, n, nt, worst, nrec,
           100.0 * (double)nrec / (double)(rows * nt), nfb);
    if (nrec_out)
        *nrec_out = nrec;
    if (nfb_out)
        *nfb_out = nfb;
    free(p);
    free(pr);
    free(k);
    free(kr);
}

/* W: modal-like coordinates, oscillating with a growing then decaying
 * envelope: w_j(t) = env(t) sin(om_j t + ph_j) */
static void make_w(double *W, size_t n, size_t nt, unsigned long long *s)
{
    double *om = malloc(n * sizeof *om), *ph = malloc(n * sizeof *ph),
           *am = malloc(n * sizeof *am);
    for (size_t j = 0; j < n; j++) {
        om[j] = 0.05 + 0.5 * fabs(lcg(s));
        ph[j] = 3.0 * lcg(s);
        am[j] = pow(10.0, 2.0 * lcg(s));
    }
    for (size_t k = 0; k < nt; k++) {
        double t = (double)k, env = (t / 300.0) * exp(-t / 900.0);
        for (size_t j = 0; j < n; j++)
            W[j + n * k] = am[j] * env * sin(om[j] * t + ph[j]);
    }
    free(om);
    free(ph);
    free(am);
}

static void test_random(void)
{
    const size_t rows = 40, n = 120, nt = 1500, cap = 256;
    unsigned long long s = 12345;
    double *A = malloc(rows * n * sizeof *A), *W = malloc(n * nt * sizeof *W),
           *D = malloc(rows * nt * sizeof *D);
    for (size_t i = 0; i < rows * n; i++)
        A[i] = lcg(&s);
    make_w(W, n, nt, &s);
    for (size_t k = 0; k < nt; k++)
        for (size_t i = 0; i < rows; i++)
            D[i + rows * k] = 30.0 * sin(0.01 * (double)(k * (i + 1)));
    size_t nrec = 0, nfb = 0;
    compare("a. random rows, growing/decaying response", rows, n, A, W, NULL,
            nt, cap, &nrec, &nfb);
    /* e. the screen must leave most values alone on such a response */
    CHECK(nrec < rows * nt / 20 && nfb <= 2,
          "e. smooth response: %zu of %zu values recomputed, %zu rows x "
          "blocks by dgemm (want < 5 %%, <= 2)",
          nrec, rows * nt, nfb);
    /* f. a plateau: a steady part (as from a constant thrust) with a
     * ripple 1e-6 of it, below single precision's bound on the value:
     * the difference from each block's first sample keeps the screen
     * effective (few rows by dgemm) */
    double *Wp = malloc(n * nt * sizeof *Wp), *ws = malloc(n * sizeof *ws);
    for (size_t j = 0; j < n; j++)
        ws[j] = 10.0 * lcg(&s);
    for (size_t k = 0; k < nt; k++)
        for (size_t j = 0; j < n; j++)
            Wp[j + n * k] = ws[j] * fmin(1.0, (double)k / 200.0) +
                            1e-6 * W[j + n * k];
    compare("f. plateau with a 1e-6 ripple", rows, n, A, Wp, NULL, nt, cap,
            &nrec, &nfb);
    CHECK(nfb <= rows * ((nt + cap - 1) / cap) / 10,
          "f. plateau: %zu of %zu rows x blocks by dgemm (want <= 10 %%)",
          nfb, rows * ((nt + cap - 1) / cap));
    free(Wp);
    free(ws);
    compare("a. random rows plus an additive term d", rows, n, A, W, D, nt,
            cap, NULL, NULL);
    compare("a. random rows, blocks of 7 samples", rows, n, A, W, D, nt, 7,
            NULL, NULL);
    free(A);
    free(W);
    free(D);
}

/* b. row 0: y_k = 0.5 except at samples 100, 600, 601, 1200, where it is
 * 1 + c 1e-12 (c = 1, 3, 2, 3): the first 1 + 3e-12 (sample 600) wins. */
static void test_near_ties(void)
{
    const size_t rows = 2, n = 3, nt = 1400, cap = 256;
    double A[6] = {1.0, 0.25, 1.0, -0.5, 0.0, 2.0};
    double *W = calloc(n * nt, sizeof *W);
    for (size_t k = 0; k < nt; k++) {
        double y = 0.5;
        if (k == 100)
            y = 1.0 + 1e-12;
        if (k == 600 || k == 1200)
            y = 1.0 + 3e-12;
        if (k == 601)
            y = 1.0 + 2e-12;
        /* w = (y - 0.3, 0.3, 0.1 sin k): row 0 = w0 + w1 = y exactly in
         * the reals, row 1 = 0.25 w0 - 0.5 w1 + 2 w2 */
        W[0 + n * k] = y - 0.3;
        W[1 + n * k] = 0.3;
        W[2 + n * k] = 0.1 * sin((double)k);
    }
    double p[2];
    size_t k[2], nrec = 0, nfb = 0;
    int st = run_screen(rows, n, A, W, NULL, nt, cap, p, k, &nrec, &nfb);
    CHECK(st == 0 && k[0] == 600,
          "b. near-ties 1e-12 apart: peak sample %zu (want 600), %.17g",
          k[0], p[0]);
    compare("b. near-ties", rows, n, A, W, NULL, nt, cap, NULL, NULL);
    free(W);
}

/* c. heavy cancellation: coordinates 0 and 1 of w are equal, the odd
 * rows are w_0 - (1 - 1e-9) w_1 + 1e-12 (random) w: the value is 1e-9 of
 * its terms, the bound is not small against it, most samples are
 * candidates and the blocks fall back to dgemm */
static void test_cancellation(void)
{
    const size_t rows = 6, n = 50, nt = 600, cap = 256;
    unsigned long long s = 99;
    double *A = malloc(rows * n * sizeof *A), *W = malloc(n * nt * sizeof *W);
    for (size_t j = 0; j < n; j++)
        for (size_t i = 0; i < rows; i++)
            A[i + rows * j] = i % 2 ? 1e-12 * lcg(&s) : lcg(&s);
    for (size_t i = 1; i < rows; i += 2) {
        A[i + rows * 0] = 1.0;
        A[i + rows * 1] = -(1.0 - 1e-9);
    }
    make_w(W, n, nt, &s);
    for (size_t k = 0; k < nt; k++)
        W[1 + n * k] = W[0 + n * k];
    size_t nfb = 0;
    compare("c. cancellation (odd rows 1e-9 of their terms)", rows, n, A, W,
            NULL, nt, cap, NULL, &nfb);
    CHECK(nfb > 0, "c. cancellation: %zu rows x blocks fell back to dgemm (want > 0)",
          nfb);
    free(A);
    free(W);
}

/* d. zero rows, zero columns (samples at rest), huge and tiny scales */
static void test_scales(void)
{
    const size_t rows = 5, n = 30, nt = 700, cap = 256;
    unsigned long long s = 4242;
    double *A = calloc(rows * n, sizeof *A), *W = malloc(n * nt * sizeof *W),
           *D = calloc(rows * nt, sizeof *D);
    for (size_t j = 0; j < n; j++) {
        A[0 + rows * j] = lcg(&s);          /* ordinary */
        A[1 + rows * j] = 0.0;              /* zero row */
        A[2 + rows * j] = 1e250 * lcg(&s);  /* huge */
        A[3 + rows * j] = 1e-250 * lcg(&s); /* tiny */
        A[4 + rows * j] = j % 7 == 0 ? lcg(&s) : 0.0;
    }
    make_w(W, n, nt, &s);
    for (size_t k = 0; k < 300; k++) /* at rest for the first 300 samples */
        for (size_t j = 0; j < n; j++)
            W[j + n * k] = 0.0;
    compare("d. zero row, zero columns, 1e250 and 1e-250 rows", rows, n, A, W,
            NULL, nt, cap, NULL, NULL);
    for (size_t k = 0; k < nt; k++)
        D[1 + rows * k] = 1e-3 * (double)(k % 50);
    compare("d. the same with d on the zero row", rows, n, A, W, D, nt, cap,
            NULL, NULL);
    for (size_t j = 0; j < n; j++) /* no 1e-250 x 1e-280 underflow */
        A[3 + rows * j] = 0.0;
    for (size_t i = 0; i < n * nt; i++)
        W[i] *= 1e-280;
    compare("d. the same with w scaled by 1e-280", rows, n, A, W, NULL, nt,
            cap, NULL, NULL);
    free(A);
    free(W);
    free(D);
}

int main(void)
{
    test_random();
    test_near_ties();
    test_cancellation();
    test_scales();
    return check_done();
}
