/* transient.c — exact transient verification solvers.  See transient.h and
 * doc/transient.md (method.md §9). */
#include "transient.h"

#include <complex.h>
#include <float.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "lapack.h"
#include "pair.h" /* GM_PAIR_MAX_NI */
#include "peakscreen.h"

/* BLAS/LAPACK routines not in lapack.h. */
void dgemv_(const char *trans, const gm_lapack_int *m, const gm_lapack_int *n,
            const double *alpha, const double *a, const gm_lapack_int *lda,
            const double *x, const gm_lapack_int *incx, const double *beta,
            double *y, const gm_lapack_int *incy, size_t);
void dgebal_(const char *job, const gm_lapack_int *n, double *a,
             const gm_lapack_int *lda, gm_lapack_int *ilo, gm_lapack_int *ihi,
             double *scale, gm_lapack_int *info, size_t);
void dpotrs_(const char *uplo, const gm_lapack_int *n,
             const gm_lapack_int *nrhs, const double *a,
             const gm_lapack_int *lda, double *b, const gm_lapack_int *ldb,
             gm_lapack_int *info, size_t);

/* Higham (2005), Table 2.3: the largest ||A||_1 for which the [13/13] Pade
 * approximant of e^A has backward error below the unit roundoff. */
#define GM_TR_THETA13 5.371920351148152

#define PADE_M 13

/* ---------------------------------------------------------------------- */
/* small helpers                                                           */

static void gemm(char ta, char tb, size_t m, size_t n, size_t k, double alpha,
                 const double *A, size_t lda, const double *B, size_t ldb,
                 double beta, double *C, size_t ldc)
{
    if (m == 0 || n == 0)
        return;
    gm_lapack_int im = (gm_lapack_int)m, in = (gm_lapack_int)n,
                  ik = (gm_lapack_int)k, ia = (gm_lapack_int)lda,
                  ib = (gm_lapack_int)ldb, ic = (gm_lapack_int)ldc;
    if (k == 0) { /* C = beta C */
        for (size_t j = 0; j < n; j++)
            for (size_t i = 0; i < m; i++)
                C[i + ldc * j] = beta == 0.0 ? 0.0 : beta * C[i + ldc * j];
        return;
    }
    dgemm_(&ta, &tb, &im, &in, &ik, &alpha, A, &ia, B, &ib, &beta, C, &ic, 1,
           1);
}

static void gemv(size_t m, size_t n, const double *A, size_t lda,
                 const double *x, double *y) /* y += A x */
{
    gm_lapack_int im = (gm_lapack_int)m, in = (gm_lapack_int)n,
                  ia = (gm_lapack_int)lda, one = 1;
    double alpha = 1.0, beta = 1.0;
    dgemv_("N", &im, &in, &alpha, A, &ia, x, &one, &beta, y, &one, 1);
}

/* GMSS_E_ARG naming the first non-finite entry of a rows x cols array. */
static int check_finite(const double *A, size_t rows, size_t cols, size_t ld,
                        const char *what, gm_err *err)
{
    for (size_t j = 0; j < cols; j++)
        for (size_t i = 0; i < rows; i++)
            if (!isfinite(A[i + ld * j]))
                return gm_err_set(err, GMSS_E_ARG,
                                  "%s: non-finite entry %g at row %zu, "
                                  "column %zu",
                                  what, A[i + ld * j], i, j);
    return GMSS_OK;
}

/* GMSS_E_ARG when the n x n A is not symmetric to GM_TR_SYM_RTOL. */
static int check_symmetric(const double *A, size_t n, size_t ld,
                           const char *what, gm_err *err)
{
    double amax = 0.0;
    for (size_t j = 0; j < n; j++)
        for (size_t i = 0; i < n; i++)
            amax = fmax(amax, fabs(A[i + ld * j]));
    for (size_t j = 0; j < n; j++)
        for (size_t i = j + 1; i < n; i++) {
            double d = fabs(A[i + ld * j] - A[j + ld * i]);
            if (d > GM_TR_SYM_RTOL * amax)
                return gm_err_set(err, GMSS_E_ARG,
                                  "%s is not symmetric: entry (%zu,%zu) = "
                                  "%.17g but (%zu,%zu) = %.17g",
                                  what, i, j, A[i + ld * j], j, i,
                                  A[j + ld * i]);
        }
    return GMSS_OK;
}

static double norm1(const double *A, size_t n, size_t ld)
{
    double nrm = 0.0;
    for (size_t j = 0; j < n; j++) {
        double s = 0.0;
        for (size_t i = 0; i < n; i++)
            s += fabs(A[i + ld * j]);
        nrm = fmax(nrm, s);
    }
    return nrm;
}

static double *alloc_doubles(size_t count)
{
    return count ? calloc(count, sizeof(double)) : NULL; /* calloc checks
                                                               overflow */
}

/* ---------------------------------------------------------------------- */
/* Matrix exponential, scaling and squaring, [13/13] Pade (Higham 2005)     */

int gm_tr_expm(size_t n, const double *A, size_t lda, double *E, size_t lde,
               gm_err *err)
{
    if (!A || !E || n == 0)
        return gm_err_set(err, GMSS_E_ARG,
                          "expm: NULL matrix or zero dimension (n = %zu)", n);
    if (lda < n || lde < n)
        return gm_err_set(err, GMSS_E_ARG,
                          "expm: leading dimension lda = %zu / lde = %zu "
                          "below n = %zu",
                          lda, lde, n);
    if (n > 4 * (size_t)GM_TR_MAX_N)
        return gm_err_set(err, GMSS_E_LIMIT,
                          "expm: n = %zu exceeds the limit %zu", n,
                          4 * (size_t)GM_TR_MAX_N);
    int st = check_finite(A, n, n, lda, "expm: matrix", err);
    if (st)
        return st;

    size_t nn = n * n;
    double *w = alloc_doubles(7 * nn + n);
    gm_lapack_int *ipiv = calloc(n, sizeof *ipiv);
    if (!w || !ipiv) {
        free(w);
        free(ipiv);
        return gm_err_set(err, GMSS_E_NOMEM,
                          "expm: cannot allocate %zu doubles of workspace",
                          7 * nn + n);
    }
    double *As = w, *A2 = w + nn, *A4 = w + 2 * nn, *A6 = w + 3 * nn,
           *U = w + 4 * nn, *V = w + 5 * nn, *T = w + 6 * nn,
           *dscale = w + 7 * nn;

    /* Balance first (LAPACK dgebal, job 'S': a diagonal similarity
     * D^-1 A D with powers of two, exact in floating point), kept only when
     * it lowers ||A||_1.  State-space matrices of structures are badly
     * scaled ([0 I; -w^2 -2 xi w]: ||A||_1 ~ w^2 but ||D^-1 A D||_1 ~ w), and
     * every halving of the norm saves one squaring. */
    double anorm = norm1(A, n, lda);
    for (size_t j = 0; j < n; j++)
        memcpy(As + n * j, A + lda * j, n * sizeof *As);
    gm_lapack_int in = (gm_lapack_int)n, ilo = 0, ihi = 0, info = 0;
    dgebal_("S", &in, As, &in, &ilo, &ihi, dscale, &info, 1);
    double bnorm = info == 0 ? norm1(As, n, n) : INFINITY;
    int balanced = bnorm < anorm;
    if (balanced) {
        anorm = bnorm;
    } else {
        for (size_t j = 0; j < n; j++)
            memcpy(As + n * j, A + lda * j, n * sizeof *As);
    }

    /* scaling: ||A/2^s||_1 <= theta_13 */
    int s = 0;
    if (anorm > GM_TR_THETA13) {
        s = (int)ceil(log2(anorm / GM_TR_THETA13));
        if (s < 0)
            s = 0;
    }
    for (size_t k = 0; k < nn; k++)
        As[k] = ldexp(As[k], -s);

    /* Pade coefficients c_j = (2m-j)! m! / ((2m)! j! (m-j)!), j = 0..m */
    double c[PADE_M + 1];
    c[0] = 1.0;
    for (int j = 0; j < PADE_M; j++)
        c[j + 1] = c[j] * (double)(PADE_M - j) /
                   ((double)(j + 1) * (double)(2 * PADE_M - j));

    gemm('N', 'N', n, n, n, 1.0, As, n, As, n, 0.0, A2, n);
    gemm('N', 'N', n, n, n, 1.0, A2, n, A2, n, 0.0, A4, n);
    gemm('N', 'N', n, n, n, 1.0, A4, n, A2, n, 0.0, A6, n);

    /* U = A [A6 (c13 A6 + c11 A4 + c9 A2) + c7 A6 + c5 A4 + c3 A2 + c1 I]
     * V =    A6 (c12 A6 + c10 A4 + c8 A2) + c6 A6 + c4 A4 + c2 A2 + c0 I */
    for (size_t k = 0; k < nn; k++)
        T[k] = c[13] * A6[k] + c[11] * A4[k] + c[9] * A2[k];
    gemm('N', 'N', n, n, n, 1.0, A6, n, T, n, 0.0, V, n);
    for (size_t k = 0; k < nn; k++)
        V[k] += c[7] * A6[k] + c[5] * A4[k] + c[3] * A2[k];
    for (size_t i = 0; i < n; i++)
        V[i + n * i] += c[1];
    gemm('N', 'N', n, n, n, 1.0, As, n, V, n, 0.0, U, n);
    for (size_t k = 0; k < nn; k++)
        T[k] = c[12] * A6[k] + c[10] * A4[k] + c[8] * A2[k];
    gemm('N', 'N', n, n, n, 1.0, A6, n, T, n, 0.0, V, n);
    for (size_t k = 0; k < nn; k++)
        V[k] += c[6] * A6[k] + c[4] * A4[k] + c[2] * A2[k];
    for (size_t i = 0; i < n; i++)
        V[i + n * i] += c[0];

    /* (V - U) R = (V + U) */
    double *P = A2, *Q = A4;
    for (size_t k = 0; k < nn; k++) {
        P[k] = V[k] + U[k];
        Q[k] = V[k] - U[k];
    }
    dgesv_(&in, &in, Q, &in, ipiv, P, &in, &info);
    free(ipiv);
    if (info != 0) {
        free(w);
        return gm_err_set(err, GMSS_E_NUMERIC,
                          "expm: Pade denominator q13(A/2^%d) is singular "
                          "(dgesv info %d; ||A||_1 = %g)",
                          s, (int)info, anorm);
    }
    /* squaring: R <- R^2, s times */
    double *R = P, *R2 = A6;
    for (int k = 0; k < s; k++) {
        gemm('N', 'N', n, n, n, 1.0, R, n, R, n, 0.0, R2, n);
        double *t = R;
        R = R2;
        R2 = t;
    }
    /* undo the balancing: e^A = D e^{D^-1 A D} D^-1 */
    int bad = 0;
    for (size_t j = 0; j < n; j++)
        for (size_t i = 0; i < n; i++) {
            double v = R[i + n * j];
            if (balanced)
                v = v * dscale[i] / dscale[j];
            bad |= !isfinite(v);
            E[i + lde * j] = v;
        }
    free(w);
    if (bad)
        return gm_err_set(err, GMSS_E_NUMERIC,
                          "expm: result overflowed (||A||_1 = %g, %d "
                          "squarings)",
                          anorm, s);
    return GMSS_OK;
}

/* ---------------------------------------------------------------------- */
/* First-order-hold discretisation (Van Loan's block exponential)          */

int gm_tr_foh(size_t N, size_t m, const double *A, size_t lda,
              const double *Bz, size_t ldb, double dt, double *Phi,
              size_t ldphi, double *Gamma0, double *Gamma1, size_t ldg,
              gm_err *err)
{
    if (!A || !Bz || !Phi || !Gamma0 || !Gamma1 || N == 0 || m == 0)
        return gm_err_set(err, GMSS_E_ARG,
                          "foh: NULL matrix or zero dimension (N = %zu, "
                          "m = %zu)",
                          N, m);
    if (lda < N || ldb < N || ldphi < N || ldg < N)
        return gm_err_set(err, GMSS_E_ARG,
                          "foh: a leading dimension is below N = %zu", N);
    if (!(dt > 0.0) || !isfinite(dt))
        return gm_err_set(err, GMSS_E_ARG,
                          "foh: time step dt = %g must be positive and "
                          "finite",
                          dt);
    if (N > 2 * (size_t)GM_TR_MAX_N || m > GM_TR_MAX_N)
        return gm_err_set(err, GMSS_E_LIMIT,
                          "foh: N = %zu or m = %zu exceeds the limit", N, m);
    int st = check_finite(A, N, N, lda, "foh: state matrix A", err);
    if (!st)
        st = check_finite(Bz, N, m, ldb, "foh: input matrix B", err);
    if (st)
        return st;

    /* Scale the input block by a power of two beta so that it does not
     * dominate ||.||_1 of the block matrix (the H blocks scale by beta
     * exactly; this only avoids needless squarings). */
    double an = norm1(A, N, lda) * dt, bn = 0.0;
    for (size_t j = 0; j < m; j++) {
        double s = 0.0;
        for (size_t i = 0; i < N; i++)
            s += fabs(Bz[i + ldb * j]);
        bn = fmax(bn, s * dt);
    }
    int be = 0;
    if (bn > 0.0)
        be = (int)floor(log2(fmax(an, 1.0) / bn));

    size_t Nb = N + 2 * m;
    double *X = alloc_doubles(Nb * Nb);
    double *Y = alloc_doubles(Nb * Nb);
    if (!X || !Y) {
        free(X);
        free(Y);
        return gm_err_set(err, GMSS_E_NOMEM,
                          "foh: cannot allocate 2 x %zu^2 doubles", Nb);
    }
    for (size_t j = 0; j < N; j++)
        for (size_t i = 0; i < N; i++)
            X[i + Nb * j] = A[i + lda * j] * dt;
    for (size_t j = 0; j < m; j++)
        for (size_t i = 0; i < N; i++)
            X[i + Nb * (N + j)] = ldexp(Bz[i + ldb * j] * dt, be);
    for (size_t j = 0; j < m; j++)
        X[(N + j) + Nb * (N + m + j)] = 1.0;

    st = gm_tr_expm(Nb, X, Nb, Y, Nb, err);
    if (st) {
        free(X);
        free(Y);
        return gm_err_prefix(err, "foh (dt = %g): ", dt);
    }
    for (size_t j = 0; j < N; j++)
        for (size_t i = 0; i < N; i++)
            Phi[i + ldphi * j] = Y[i + Nb * j];
    for (size_t j = 0; j < m; j++)
        for (size_t i = 0; i < N; i++) {
            double h0 = ldexp(Y[i + Nb * (N + j)], -be);
            double h1 = ldexp(Y[i + Nb * (N + m + j)], -be);
            Gamma1[i + ldg * j] = h1;
            Gamma0[i + ldg * j] = h0 - h1;
        }
    free(X);
    free(Y);
    return GMSS_OK;
}

/* ---------------------------------------------------------------------- */
/* General second-order LTI system                                         */

static int check_outputs(const gm_tr_outputs *out, size_t n, size_t nt,
                         gm_err *err)
{
    if (!out)
        return GMSS_OK;
    if (out->p > 0) {
        if (out->ldc < out->p)
            return gm_err_set(err, GMSS_E_ARG,
                              "outputs: ldc = %zu below p = %zu", out->ldc,
                              out->p);
        if (out->p > 16 * (size_t)GM_TR_MAX_N)
            return gm_err_set(err, GMSS_E_LIMIT,
                              "outputs: p = %zu output rows exceeds %zu",
                              out->p, 16 * (size_t)GM_TR_MAX_N);
        const double *maps[3] = {out->Cx, out->Cv, out->Ca};
        const char *names[3] = {"outputs: Cx", "outputs: Cv", "outputs: Ca"};
        for (int k = 0; k < 3; k++)
            if (maps[k]) {
                int st = check_finite(maps[k], out->p, n, out->ldc, names[k],
                                      err);
                if (st)
                    return st;
            }
    }
    if (out->nh > 0) {
        if (!out->hist || !out->hist_rows)
            return gm_err_set(err, GMSS_E_ARG,
                              "outputs: nh = %zu histories but hist or "
                              "hist_rows is NULL",
                              out->nh);
        if (out->ldh < out->nh)
            return gm_err_set(err, GMSS_E_ARG,
                              "outputs: ldh = %zu below nh = %zu", out->ldh,
                              out->nh);
        for (size_t h = 0; h < out->nh; h++)
            if (out->hist_rows[h] >= out->p)
                return gm_err_set(err, GMSS_E_ARG,
                                  "outputs: hist_rows[%zu] = %zu is not an "
                                  "output row (p = %zu)",
                                  h, out->hist_rows[h], out->p);
    }
    (void)nt;
    return GMSS_OK;
}

static void peak_update(const double *Xb, size_t rows, size_t ld, size_t nb,
                        size_t k0, double *peak, size_t *peak_k)
{
    for (size_t j = 0; j < nb; j++)
        for (size_t i = 0; i < rows; i++) {
            double a = fabs(Xb[i + ld * j]);
            if (a > peak[i]) {
                peak[i] = a;
                if (peak_k)
                    peak_k[i] = k0 + j;
            }
        }
}

/* Reset the peaks the caller asked for. */
static void peaks_reset(const gm_tr_outputs *out, size_t n, size_t p)
{
    if (!out)
        return;
    double *pk[3] = {out->peak_x, out->peak_v, out->peak_a};
    for (int q = 0; q < 3; q++)
        if (pk[q])
            for (size_t i = 0; i < n; i++)
                pk[q][i] = 0.0;
    if (out->peak_k_x)
        for (size_t i = 0; i < n; i++)
            out->peak_k_x[i] = 0;
    if (out->peak_y)
        for (size_t i = 0; i < p; i++)
            out->peak_y[i] = 0.0;
    if (out->peak_k_y)
        for (size_t i = 0; i < p; i++)
            out->peak_k_y[i] = 0;
}

/* Peaks and histories of the output combinations of one block. */
static void outputs_block(const gm_tr_outputs *out, const double *Yb,
                          size_t p, size_t nb, size_t k0)
{
    if (out->peak_y)
        peak_update(Yb, p, p, nb, k0, out->peak_y, out->peak_k_y);
    for (size_t j = 0; j < nb; j++)
        for (size_t h = 0; h < out->nh; h++)
            out->hist[h + out->ldh * (k0 + j)] =
                Yb[out->hist_rows[h] + p * j];
}

/* The problem after validation: M = Lm Lm^T, the state-space matrices and
 * the output maps folded onto the state (shared by both paths). */
typedef struct lti_prep {
    size_t n, m, p;
    const double *A;   /* 2n x 2n (ld 2n); rows n..2n-1 = [-M^-1K -M^-1C] */
    const double *Bz;  /* 2n x m (ld 2n); rows n.. = M^-1 B */
    const double *Dz;  /* p x 2n: y = Dz z + Df f */
    const double *Df;  /* p x m, used when out->Ca */
    /* Rows [xlo, xhi) of x and [alo, ahi) of x'' whose peaks the caller
     * reads (gm_tr_coupled_run_ex asks only for those it returns); the
     * modal path computes only these rows, the dense path all of them. */
    size_t xlo, xhi, alo, ahi;
} lti_prep;

/* ---------------------------------------------------------------------- */
/* Dense path: z_{k+1} = Phi z_k + Gamma0 f_k + Gamma1 f_{k+1}              */

static int dense_path(const lti_prep *pr, double dt, size_t nt,
                      const double *F, size_t ldf, const double *x0,
                      const double *v0, const gm_tr_outputs *out,
                      gm_err *err)
{
    size_t n = pr->n, m = pr->m, p = pr->p, n2 = 2 * n, b = GM_TR_BLOCK;
    int st;
    /* Phi (4n^2), G0, G1 (2nm each), blocks Zb (2n b), Gb (2n b),
     * Ab (n b), Yb (p b), z next (2n) */
    double *Phi = alloc_doubles(n2 * n2), *G0 = alloc_doubles(n2 * m),
           *G1 = alloc_doubles(n2 * m), *Zb = alloc_doubles(n2 * b),
           *Gb = alloc_doubles(n2 * b), *Ab = alloc_doubles(n * b),
           *zn = alloc_doubles(n2), *Yb = p ? alloc_doubles(p * b) : NULL;
    if (!Phi || !G0 || !G1 || !Zb || !Gb || !Ab || !zn || (p && !Yb)) {
        st = gm_err_set(err, GMSS_E_NOMEM,
                        "transient: cannot allocate the discretised system "
                        "(n = %zu, m = %zu, p = %zu)",
                        n, m, p);
        goto done;
    }
    st = gm_tr_foh(n2, m, pr->A, n2, pr->Bz, n2, dt, Phi, n2, G0, G1, n2,
                   err);
    if (st) {
        gm_err_prefix(err, "transient: ");
        goto done;
    }
    const double *Arow = pr->A + n, *MiB = pr->Bz + n; /* ld n2 */

    for (size_t i = 0; i < n; i++) {
        Zb[i] = x0 ? x0[i] : 0.0;
        Zb[n + i] = v0 ? v0[i] : 0.0;
    }
    peaks_reset(out, n, p);
    int want_a = out && out->peak_a;
    int want_y = p > 0 && (out->peak_y || out->nh > 0);

    for (size_t k0 = 0; k0 < nt; k0 += b) {
        size_t nb = nt - k0 < b ? nt - k0 : b;
        /* steps k0 .. k0+ns-1 (the last block stops at sample nt-1) */
        size_t ns = k0 + nb < nt ? nb : nb - 1;
        if (ns > 0) { /* Gb = Gamma0 F_k + Gamma1 F_{k+1} [one dgemm each] */
            gemm('N', 'N', n2, ns, m, 1.0, G0, n2, F + ldf * k0, ldf, 0.0,
                 Gb, n2);
            gemm('N', 'N', n2, ns, m, 1.0, G1, n2, F + ldf * (k0 + 1), ldf,
                 1.0, Gb, n2);
        }
        for (size_t j = 0; j < ns; j++) { /* z_{k+1} = Phi z_k + g_k */
            double *dst = j + 1 < nb ? Zb + n2 * (j + 1) : zn;
            memcpy(dst, Gb + n2 * j, n2 * sizeof *dst);
            gemv(n2, n2, Phi, n2, Zb + n2 * j, dst);
        }
        for (size_t i = 0; i < n2 * nb; i++)
            if (!isfinite(Zb[i])) {
                st = gm_err_set(err, GMSS_E_NUMERIC,
                                "transient: state %zu became non-finite "
                                "at sample %zu (unstable system?)",
                                i % n2, k0 + i / n2);
                goto done;
            }
        if (out) {
            if (out->peak_x)
                peak_update(Zb, n, n2, nb, k0, out->peak_x, out->peak_k_x);
            if (out->peak_v)
                peak_update(Zb + n, n, n2, nb, k0, out->peak_v, NULL);
        }
        if (want_a) { /* a = [-M^-1 K, -M^-1 C] z + M^-1 B f */
            gemm('N', 'N', n, nb, n2, 1.0, Arow, n2, Zb, n2, 0.0, Ab, n);
            gemm('N', 'N', n, nb, m, 1.0, MiB, n2, F + ldf * k0, ldf, 1.0,
                 Ab, n);
            peak_update(Ab, n, n, nb, k0, out->peak_a, NULL);
        }
        if (want_y) { /* y = Dz z + Df f */
            gemm('N', 'N', p, nb, n2, 1.0, pr->Dz, p, Zb, n2, 0.0, Yb, p);
            if (out->Ca)
                gemm('N', 'N', p, nb, m, 1.0, pr->Df, p, F + ldf * k0, ldf,
                     1.0, Yb, p);
            outputs_block(out, Yb, p, nb, k0);
        }
        if (k0 + nb < nt)
            memcpy(Zb, zn, n2 * sizeof *Zb);
    }
    st = GMSS_OK;
done:
    free(Phi);
    free(G0);
    free(G1);
    free(Zb);
    free(Gb);
    free(Ab);
    free(zn);
    free(Yb);
    return st;
}

/* ---------------------------------------------------------------------- */
/* Modal path: diagonalised state matrix, one scalar FOH map per mode       */

/* The modal path does not apply (reason in *why); the caller falls back. */
#define GM_TR_NOT_MODAL 1000

/* Scalar first-order hold for eta' = lambda eta + u(t), u linear over a
 * step h:  eta_{k+1} = mu eta_k + g0 u_k + g1 u_{k+1} with x = lambda h,
 * mu = e^x, g1 = h phi2(x), g0 = h (phi1(x) - phi2(x)),
 * phi1 = (e^x - 1)/x, phi2 = (e^x - 1 - x)/x^2 (the scalar case of the
 * Van Loan blocks H0 = h phi1, H1 = h phi2).  Taylor series below
 * |x| = 1/2 (no cancellation; 24 terms leave < 1e-30). */
static void foh_scalar(double complex x, double h, double complex *mu,
                       double complex *g0, double complex *g1)
{
    double complex e = cexp(x), p1, p2;
    if (cabs(x) < 0.5) {
        /* phi_k(x) = sum_j x^j / (j + k)!, nested (Horner) from j = 24:
         * phi1 = 1/1! + x (1/2! + x (1/3! + ...)), i.e.
         * s <- 1 + s x / (j + 1) for j = 25, 24, .., 1 gives
         * sum_j x^j / (j+1)! as s / 1 after the last step */
        double complex s1 = 1.0, s2 = 1.0;
        for (int j = 25; j >= 1; j--) {
            s1 = 1.0 + s1 * x / (double)(j + 1);
            s2 = 1.0 + s2 * x / (double)(j + 2);
        }
        p1 = s1;
        p2 = 0.5 * s2;
    } else {
        p1 = (e - 1.0) / x;
        p2 = (e - 1.0 - x) / (x * x);
    }
    *mu = e;
    *g1 = h * p2;
    *g0 = h * (p1 - p2);
}

/* Coordinates whose rows and columns of K and C are all exactly zero. */
static size_t rigid_coords(const gm_tr_system *sys, size_t *J, size_t *Fi)
{
    size_t n = sys->n, ld = sys->ldm, r = 0, f = 0;
    for (size_t j = 0; j < n; j++) {
        int zero = 1;
        for (size_t i = 0; i < n && zero; i++) {
            zero = sys->K[i + ld * j] == 0.0 && sys->K[j + ld * i] == 0.0;
            if (zero && sys->C)
                zero = sys->C[i + ld * j] == 0.0 && sys->C[j + ld * i] == 0.0;
        }
        if (zero)
            J[r++] = j;
        else
            Fi[f++] = j;
    }
    return r;
}

static double Bent(const gm_tr_system *sys, size_t i, size_t j)
{
    return sys->B ? sys->B[i + sys->ldb * j] : (i == j ? 1.0 : 0.0);
}

/* Modal-path transformation and coefficients.
 * w = {a (r); a' (r); xi (2nf)}: z = T w.  For the rigid coordinates J and
 * the others Fc, with H = M_rr^-1 M_rf, G = M_rr^-1 B_r,
 *   x_J = a - H b, x_F = b,  {b; b'} = D Vb xi
 * where b solves the M-orthogonally reduced elastic system
 *   Ms b'' + C_ff b' + K_ff b = Bs f,  Ms = M_ff - M_fr H,
 *   Bs = B_f - M_fr G,
 * and a'' = G f (exact, since K and C vanish on J's rows and columns and
 * M-orthogonality removes the mass coupling).  D = dgebal scaling, Vb the
 * eigenvectors of D^-1 Af D, Af = [0 I; -Ms^-1 K_ff, -Ms^-1 C_ff]. */
typedef struct modal_sys {
    size_t n, m, r, nf, nw;   /* nw = 2n = rows of w */
    double *T;                /* 2n x 2n, ld 2n */
    double *P;                /* (r + 2nf) x m: u = P f  ([G; Vb^-1 D^-1 Bzf]) */
    double complex *mu, *g0, *g1; /* [2nf] (a pair stored at its first) */
    double complex *lam;      /* [2nf] eigenvalue (a pair at its first) */
    double *cf;               /* [6 x 2nf] re, im of mu, g0, g1 */
    unsigned char *kind;      /* [2nf]: 0 real, 1 first of a pair, 2 second */
    double *w0;               /* [2n] initial w */
    double rcond;
} modal_sys;

static void modal_free(modal_sys *ms)
{
    free(ms->T);
    free(ms->P);
    free(ms->mu);
    free(ms->g0);
    free(ms->g1);
    free(ms->lam);
    free(ms->cf);
    free(ms->kind);
    free(ms->w0);
    memset(ms, 0, sizeof *ms);
}

static int modal_setup(const gm_tr_system *sys, double dt, const double *x0,
                       const double *v0, modal_sys *ms, char *why,
                       size_t whylen, gm_err *err)
{
    size_t n = sys->n, m = sys->m, ld = sys->ldm;
    memset(ms, 0, sizeof *ms);
    int st = GMSS_OK;
    size_t *J = calloc(n, sizeof *J), *Fc = calloc(n, sizeof *Fc);
    double *Mrr = NULL, *X = NULL, *Ms = NULL, *Af = NULL, *Bzf = NULL,
           *Vb = NULL, *LU = NULL, *wr = NULL, *wi = NULL, *dsc = NULL,
           *work = NULL, *Vx = NULL, *y0 = NULL;
    gm_lapack_int *ipiv = NULL, *iwork = NULL;
    if (!J || !Fc) {
        st = gm_err_set(err, GMSS_E_NOMEM, "transient: out of memory");
        goto done;
    }
    size_t r = rigid_coords(sys, J, Fc), nf = n - r, f2 = 2 * nf;
    ms->n = n, ms->m = m, ms->r = r, ms->nf = nf, ms->nw = 2 * n;
    ms->T = alloc_doubles(4 * n * n);
    ms->P = alloc_doubles((r + f2) * m);
    ms->w0 = alloc_doubles(2 * n);
    ms->mu = calloc(f2 + 1, sizeof *ms->mu);
    ms->g0 = calloc(f2 + 1, sizeof *ms->g0);
    ms->g1 = calloc(f2 + 1, sizeof *ms->g1);
    ms->lam = calloc(f2 + 1, sizeof *ms->lam);
    ms->cf = calloc(6 * (f2 + 1), sizeof *ms->cf);
    ms->kind = calloc(f2 + 1, 1);
    /* X = M_rr^-1 [M_rf, B_r] (r x (nf + m)) */
    Mrr = alloc_doubles(r * r + 1);
    X = alloc_doubles(r * (nf + m) + 1);
    Ms = alloc_doubles(nf * nf + 1);
    Af = alloc_doubles(f2 * f2 + 1);
    Bzf = alloc_doubles(f2 * m + 1);
    y0 = alloc_doubles(f2 + 1);
    if (!ms->T || !ms->P || !ms->w0 || !ms->mu || !ms->g0 || !ms->g1 ||
        !ms->lam || !ms->cf || !ms->kind || !Mrr || !X || !Ms || !Af || !Bzf || !y0) {
        st = gm_err_set(err, GMSS_E_NOMEM,
                        "transient: cannot allocate the modal system "
                        "(n = %zu)",
                        n);
        goto done;
    }
    gm_lapack_int info = 0;
    if (r > 0) {
        for (size_t b = 0; b < r; b++)
            for (size_t a = 0; a < r; a++)
                Mrr[a + r * b] = sys->M[J[a] + ld * J[b]];
        for (size_t c = 0; c < nf; c++)
            for (size_t a = 0; a < r; a++)
                X[a + r * c] = sys->M[J[a] + ld * Fc[c]];
        for (size_t c = 0; c < m; c++)
            for (size_t a = 0; a < r; a++)
                X[a + r * (nf + c)] = Bent(sys, J[a], c);
        gm_lapack_int ir = (gm_lapack_int)r,
                      nrhs = (gm_lapack_int)(nf + m);
        dpotrf_("L", &ir, Mrr, &ir, &info, 1);
        if (info == 0)
            dpotrs_("L", &ir, &nrhs, Mrr, &ir, X, &ir, &info, 1);
        if (info != 0) { /* cannot happen for an SPD M; be safe */
            snprintf(why, whylen, "rigid-coordinate mass block not "
                     "positive definite (dpotrf info %d)", (int)info);
            st = GM_TR_NOT_MODAL;
            goto done;
        }
    }
    const double *H = X, *G = X + r * nf; /* ld r */
    if (nf > 0) {
        /* Ms = M_ff - M_fr H, Bs = B_f - M_fr G (Bs into Bzf rows nf..) */
        for (size_t c = 0; c < nf; c++)
            for (size_t a = 0; a < nf; a++)
                Ms[a + nf * c] = sys->M[Fc[a] + ld * Fc[c]];
        for (size_t c = 0; c < m; c++)
            for (size_t a = 0; a < nf; a++)
                Bzf[nf + a + f2 * c] = Bent(sys, Fc[a], c);
        if (r > 0) {
            double *Mfr = alloc_doubles(nf * r);
            if (!Mfr) {
                st = gm_err_set(err, GMSS_E_NOMEM, "transient: out of "
                                "memory");
                goto done;
            }
            for (size_t c = 0; c < r; c++)
                for (size_t a = 0; a < nf; a++)
                    Mfr[a + nf * c] = sys->M[Fc[a] + ld * J[c]];
            gemm('N', 'N', nf, nf, r, -1.0, Mfr, nf, H, r, 1.0, Ms, nf);
            gemm('N', 'N', nf, m, r, -1.0, Mfr, nf, G, r, 1.0, Bzf + nf, f2);
            free(Mfr);
            for (size_t c = 0; c < nf; c++) /* exact symmetry */
                for (size_t a = c + 1; a < nf; a++) {
                    double v = 0.5 * (Ms[a + nf * c] + Ms[c + nf * a]);
                    Ms[a + nf * c] = Ms[c + nf * a] = v;
                }
        }
        /* Af = [0 I; -Ms^-1 K_ff, -Ms^-1 C_ff], Bzf = [0; Ms^-1 Bs] */
        for (size_t c = 0; c < nf; c++) {
            Af[c + f2 * (nf + c)] = 1.0;
            for (size_t a = 0; a < nf; a++) {
                Af[nf + a + f2 * c] = -sys->K[Fc[a] + ld * Fc[c]];
                Af[nf + a + f2 * (nf + c)] =
                    sys->C ? -sys->C[Fc[a] + ld * Fc[c]] : 0.0;
            }
        }
        gm_lapack_int inf = (gm_lapack_int)nf, if2 = (gm_lapack_int)f2,
                      im = (gm_lapack_int)m;
        dpotrf_("L", &inf, Ms, &inf, &info, 1);
        if (info != 0) {
            snprintf(why, whylen, "reduced elastic mass matrix not positive "
                     "definite (dpotrf info %d)", (int)info);
            st = GM_TR_NOT_MODAL;
            goto done;
        }
        dpotrs_("L", &inf, &if2, Ms, &inf, Af + nf, &if2, &info, 1);
        dpotrs_("L", &inf, &im, Ms, &inf, Bzf + nf, &if2, &info, 1);

        /* balance: Af <- D^-1 Af D (powers of two, exact) */
        dsc = alloc_doubles(f2);
        wr = alloc_doubles(f2);
        wi = alloc_doubles(f2);
        Vb = alloc_doubles(f2 * f2);
        LU = alloc_doubles(f2 * f2);
        ipiv = calloc(f2, sizeof *ipiv);
        iwork = calloc(f2, sizeof *iwork);
        if (!dsc || !wr || !wi || !Vb || !LU || !ipiv || !iwork) {
            st = gm_err_set(err, GMSS_E_NOMEM, "transient: out of memory "
                            "(eigenvectors, 2 x %zu^2 doubles)", f2);
            goto done;
        }
        gm_lapack_int ilo = 0, ihi = 0;
        dgebal_("S", &if2, Af, &if2, &ilo, &ihi, dsc, &info, 1);
        if (info != 0)
            for (size_t i = 0; i < f2; i++)
                dsc[i] = 1.0; /* (cannot happen for job 'S') */
        for (size_t c = 0; c < m; c++)
            for (size_t a = 0; a < f2; a++)
                Bzf[a + f2 * c] /= dsc[a];
        /* eigen-decomposition D^-1 Af D = Vb Lambda Vb^-1 */
        gm_lapack_int lwork = -1, one = 1;
        double wq = 0.0, dum = 0.0;
        dgeev_("N", "V", &if2, Af, &if2, wr, wi, &dum, &one, Vb, &if2, &wq,
               &lwork, &info, 1, 1);
        lwork = info == 0 && wq > 0 ? (gm_lapack_int)wq : 8 * if2;
        work = alloc_doubles((size_t)lwork);
        if (!work) {
            st = gm_err_set(err, GMSS_E_NOMEM, "transient: out of memory");
            goto done;
        }
        dgeev_("N", "V", &if2, Af, &if2, wr, wi, &dum, &one, Vb, &if2, work,
               &lwork, &info, 1, 1);
        if (info != 0) {
            snprintf(why, whylen, "dgeev did not converge (info %d)",
                     (int)info);
            st = GM_TR_NOT_MODAL;
            goto done;
        }
        /* conditioning of Vb (unit columns) */
        memcpy(LU, Vb, f2 * f2 * sizeof *LU);
        double vnorm = norm1(Vb, f2, f2), rcond = 0.0;
        dgetrf_(&if2, &if2, LU, &if2, ipiv, &info);
        if (info == 0) {
            free(work);
            work = alloc_doubles(4 * f2);
            if (!work) {
                st = gm_err_set(err, GMSS_E_NOMEM, "transient: out of "
                                "memory");
                goto done;
            }
            dgecon_("1", &if2, LU, &if2, &vnorm, &rcond, work, iwork, &info,
                    1);
        }
        ms->rcond = rcond;
        if (!(rcond >= GM_TR_EIG_RCOND_MIN)) {
            snprintf(why, whylen, "eigenvector matrix ill-conditioned "
                     "(rcond %.3g < %.0e: defective or nearly defective "
                     "state matrix)", rcond, GM_TR_EIG_RCOND_MIN);
            st = GM_TR_NOT_MODAL;
            goto done;
        }
        /* P rows r.. = Vb^-1 D^-1 Bzf; initial elastic state */
        dgetrs_("N", &if2, &im, LU, &if2, ipiv, Bzf, &if2, &info, 1);
        for (size_t c = 0; c < m; c++)
            for (size_t a = 0; a < f2; a++)
                ms->P[r + a + (r + f2) * c] = Bzf[a + f2 * c];
        for (size_t a = 0; a < nf; a++) {
            y0[a] = (x0 ? x0[Fc[a]] : 0.0) / dsc[a];
            y0[nf + a] = (v0 ? v0[Fc[a]] : 0.0) / dsc[nf + a];
        }
        dgetrs_("N", &if2, &one, LU, &if2, ipiv, y0, &if2, &info, 1);
        for (size_t a = 0; a < f2; a++)
            ms->w0[2 * r + a] = y0[a];
        /* scalar FOH coefficients */
        for (size_t c = 0; c < f2; c++) {
            if (wi[c] != 0.0 && c + 1 < f2) {
                ms->kind[c] = 1;
                ms->kind[c + 1] = 2;
                ms->lam[c] = wr[c] + wi[c] * I;
                foh_scalar((wr[c] + wi[c] * I) * dt, dt, &ms->mu[c],
                           &ms->g0[c], &ms->g1[c]);
                c++;
            } else {
                ms->lam[c] = wr[c];
                foh_scalar(wr[c] * dt, dt, &ms->mu[c], &ms->g0[c],
                           &ms->g1[c]);
            }
        }
        for (size_t c = 0; c < f2; c++) {
            double complex v[3] = {ms->mu[c], ms->g0[c], ms->g1[c]};
            for (int q = 0; q < 3; q++) {
                ms->cf[6 * c + 2 * q] = creal(v[q]);
                ms->cf[6 * c + 2 * q + 1] = cimag(v[q]);
            }
        }
        /* Vb <- D Vb */
        for (size_t c = 0; c < f2; c++)
            for (size_t a = 0; a < f2; a++)
                Vb[a + f2 * c] *= dsc[a];
    } else {
        ms->rcond = 1.0;
    }
    /* T: columns a_i, a'_i, then xi */
    size_t n2 = 2 * n;
    double *T = ms->T;
    for (size_t i = 0; i < r; i++) {
        T[J[i] + n2 * i] = 1.0;
        T[n + J[i] + n2 * (r + i)] = 1.0;
    }
    for (size_t c = 0; c < f2; c++)
        for (size_t a = 0; a < nf; a++) {
            T[Fc[a] + n2 * (2 * r + c)] = Vb[a + f2 * c];
            T[n + Fc[a] + n2 * (2 * r + c)] = Vb[nf + a + f2 * c];
        }
    if (r > 0 && nf > 0) { /* x_J = a - H b, x'_J = a' - H b' */
        Vx = alloc_doubles(r * f2);
        if (!Vx) {
            st = gm_err_set(err, GMSS_E_NOMEM, "transient: out of memory");
            goto done;
        }
        for (int half = 0; half < 2; half++) {
            gemm('N', 'N', r, f2, nf, -1.0, H, r, Vb + half * nf, f2, 0.0,
                 Vx, r);
            for (size_t c = 0; c < f2; c++)
                for (size_t i = 0; i < r; i++)
                    T[half * n + J[i] + n2 * (2 * r + c)] = Vx[i + r * c];
        }
    }
    /* P rows 0..r-1 = G; initial rigid state a = x_J + H x_F */
    for (size_t c = 0; c < m; c++)
        for (size_t i = 0; i < r; i++)
            ms->P[i + (r + f2) * c] = G[i + r * c];
    for (size_t i = 0; i < r; i++) {
        double a = x0 ? x0[J[i]] : 0.0, va = v0 ? v0[J[i]] : 0.0;
        for (size_t c = 0; c < nf; c++) {
            a += H[i + r * c] * (x0 ? x0[Fc[c]] : 0.0);
            va += H[i + r * c] * (v0 ? v0[Fc[c]] : 0.0);
        }
        ms->w0[i] = a;
        ms->w0[r + i] = va;
    }
    st = GMSS_OK;
done:
    free(J);
    free(Fc);
    free(Mrr);
    free(X);
    free(Ms);
    free(Af);
    free(Bzf);
    free(Vb);
    free(LU);
    free(wr);
    free(wi);
    free(dsc);
    free(work);
    free(Vx);
    free(y0);
    free(ipiv);
    free(iwork);
    if (st != GMSS_OK) { /* keep the condition number for the report */
        double rc = ms->rcond;
        modal_free(ms);
        ms->rcond = rc;
    }
    return st;
}

/* One exact step w -> wn of the modal coordinates (u = P f at both ends).
 * A pair (c, c+1) is zeta = xi_c - i xi_{c+1} with
 * zeta' = lambda zeta + (u_c - i u_{c+1}), so
 * zeta_{k+1} = mu zeta_k + g0 (u_c - i u_{c+1})_k + g1 (...)_{k+1},
 * written out in real arithmetic on the coefficients ms->cf (mu, g0, g1 as
 * re, im pairs: the same products as the complex form, no complex
 * multiplication's NaN/inf recovery branch in the inner loop). */
static void modal_step(const modal_sys *ms, double dt, const double *w,
                       const double *uk, const double *uk1, double *wn)
{
    size_t r = ms->r, f2 = 2 * ms->nf;
    for (size_t i = 0; i < r; i++) { /* a'' = g linear over the step */
        double ga = uk[i], gb = uk1[i];
        wn[r + i] = w[r + i] + 0.5 * dt * (ga + gb);
        wn[i] = w[i] + dt * w[r + i] +
                dt * dt * (ga / 3.0 + gb / 6.0);
    }
    const double *xi = w + 2 * r, *ua = uk + r, *ub = uk1 + r;
    double *xn = wn + 2 * r;
    for (size_t c = 0; c < f2; c++) {
        const double *k = ms->cf + 6 * c; /* mu, g0, g1: re, im */
        if (ms->kind[c] == 1) {
            double p = xi[c], q = xi[c + 1];
            xn[c] = k[0] * p + k[1] * q + k[2] * ua[c] + k[3] * ua[c + 1] +
                    k[4] * ub[c] + k[5] * ub[c + 1];
            xn[c + 1] = k[0] * q - k[1] * p + k[2] * ua[c + 1] -
                        k[3] * ua[c] + k[4] * ub[c + 1] - k[5] * ub[c];
            c++;
        } else {
            xn[c] = k[0] * xi[c] + k[2] * ua[c] + k[4] * ub[c];
        }
    }
}

/* The rates w' = Lambda_w w + u of nb samples (W, U, Y with leading
 * dimensions nw, nu, nw): a' = a_dot, a_dot' = G f (the rigid rows of u),
 * xi' = lambda xi + u per mode (a pair as its complex zeta = xi_c -
 * i xi_{c+1}).  Then z' = T w' exactly, so x'' = T_v w' (rows n.. of T):
 * no separate M^-1 B f product. */
static void modal_rates(const modal_sys *ms, const double *W,
                        const double *U, size_t nu, size_t nb, double *Y)
{
    size_t r = ms->r, f2 = 2 * ms->nf, nw = ms->nw;
    for (size_t j = 0; j < nb; j++) {
        const double *w = W + nw * j, *u = U + nu * j;
        double *y = Y + nw * j;
        for (size_t i = 0; i < r; i++) {
            y[i] = w[r + i];
            y[r + i] = u[i];
        }
        const double *xi = w + 2 * r, *ue = u + r;
        double *yx = y + 2 * r;
        for (size_t c = 0; c < f2; c++) {
            if (ms->kind[c] == 1) {
                double lr = creal(ms->lam[c]), li = cimag(ms->lam[c]);
                /* zeta' = lambda zeta + (u_c - i u_{c+1}), zeta = p - iq */
                double pr = xi[c], qi = -xi[c + 1];
                yx[c] = lr * pr - li * qi + ue[c];
                yx[c + 1] = -(lr * qi + li * pr) + ue[c + 1];
                c++;
            } else {
                yx[c] = creal(ms->lam[c]) * xi[c] + ue[c];
            }
        }
    }
}

static int modal_path(const gm_tr_system *sys, const lti_prep *pr,
                      double dt, size_t nt,
                      const double *F, size_t ldf, const double *x0,
                      const double *v0, const gm_tr_outputs *out,
                      int screen, double *rcond, size_t *nrigid,
                      size_t *nscr, char *why, size_t whylen, gm_err *err)
{
    size_t n = pr->n, m = pr->m, p = pr->p, n2 = 2 * n, b = GM_TR_BLOCK;
    modal_sys ms;
    int st = modal_setup(sys, dt, x0, v0, &ms, why, whylen, err);
    if (st == GM_TR_NOT_MODAL)
        *rcond = ms.rcond;
    if (st)
        return st;
    *rcond = ms.rcond;
    *nrigid = ms.r;
    size_t nu = ms.r + 2 * ms.nf;
    gm_ps_map psx, psa, psy;
    gm_ps_block pbw, pbd;
    memset(&psx, 0, sizeof psx);
    memset(&psa, 0, sizeof psa);
    memset(&psy, 0, sizeof psy);
    memset(&pbw, 0, sizeof pbw);
    memset(&pbd, 0, sizeof pbd);
    /* only the rows the caller reads (pr->xlo.. / pr->alo..) */
    size_t xlo = pr->xlo, nx = pr->xhi > xlo ? pr->xhi - xlo : 0;
    size_t alo = pr->alo, na = pr->ahi > alo ? pr->ahi - alo : 0;
    int want_x = out && out->peak_x && nx > 0;
    int want_a = out && out->peak_a && na > 0;
    int want_y = p > 0 && (out->peak_y || out->nh > 0);
    /* Oy = Dz T (p x 2n); blocks W (2n b), U (nu (b+1)), the rates Wd
     * (2n b, for x''), Xb (n b), Yb (p b), w next (2n) */
    double *Oy = want_y ? alloc_doubles(p * n2) : NULL,
           *W = alloc_doubles(n2 * b), *U = alloc_doubles(nu * (b + 1) + 1),
           *Wd = want_a ? alloc_doubles(n2 * b) : NULL,
           *Xb = alloc_doubles(n * b), *Yb = want_y ? alloc_doubles(p * b)
                                                     : NULL,
           *wn = alloc_doubles(n2);
    if ((want_a && !Wd) || (want_y && (!Oy || !Yb)) || !W || !U || !Xb ||
        !wn) {
        st = gm_err_set(err, GMSS_E_NOMEM,
                        "transient: cannot allocate the modal output maps "
                        "(n = %zu, p = %zu)",
                        n, p);
        goto done;
    }
    if (want_y)
        gemm('N', 'N', p, n2, n2, 1.0, pr->Dz, p, ms.T, n2, 0.0, Oy, p);
    /* issue 20: peaks of x, x'' and y screened in single precision, exact
     * in double (core/peakscreen.h); y's histories need every sample in
     * double, so y is screened only without them */
    int scr_x = screen && want_x, scr_a = screen && want_a,
        scr_y = screen && want_y && out->peak_y && out->nh == 0;
    if ((scr_x && gm_ps_map_init(&psx, nx, n2, ms.T + xlo, n2, b, err)) ||
        (scr_a && gm_ps_map_init(&psa, na, n2, ms.T + n + alo, n2, b, err)) ||
        (scr_y && gm_ps_map_init(&psy, p, n2, Oy, p, b, err)) ||
        ((scr_x || scr_y) && gm_ps_block_init(&pbw, n2, b, err)) ||
        (scr_a && gm_ps_block_init(&pbd, n2, b, err))) {
        st = GMSS_E_NOMEM;
        goto done;
    }
    if (scr_x || scr_y || scr_a) { /* a complex mode's two coordinates
                                      bound together (peakscreen.h) */
        unsigned char *pair = calloc(n2 + 1, 1);
        if (!pair) {
            st = gm_err_set(err, GMSS_E_NOMEM,
                            "transient: cannot allocate the column pairs");
            goto done;
        }
        for (size_t c = 0; c < 2 * ms.nf; c++)
            pair[2 * ms.r + c] = ms.kind[c] == 1;
        gm_ps_map_pairs(&psx, scr_x ? pair : NULL);
        gm_ps_map_pairs(&psa, scr_a ? pair : NULL);
        gm_ps_map_pairs(&psy, scr_y ? pair : NULL);
        gm_ps_map_double(&psx, screen == 1);
        gm_ps_map_double(&psa, screen == 1);
        gm_ps_map_double(&psy, screen == 1);
        st = gm_ps_block_pairs(&pbw, scr_x || scr_y ? pair : NULL, err);
        if (!st)
            st = gm_ps_block_pairs(&pbd, scr_a ? pair : NULL, err);
        free(pair);
        if (st)
            goto done;
    }

    memcpy(W, ms.w0, n2 * sizeof *W);
    peaks_reset(out, n, p);
    for (size_t k0 = 0; k0 < nt; k0 += b) {
        size_t nb = nt - k0 < b ? nt - k0 : b;
        size_t nuc = k0 + nb < nt ? nb + 1 : nb; /* samples k0..k0+nuc-1 */
        /* U = P F over the block's samples (and the next block's first) */
        gemm('N', 'N', nu, nuc, m, 1.0, ms.P, nu, F + ldf * k0, ldf, 0.0, U,
             nu);
        for (size_t j = 0; j + 1 < nuc; j++)
            modal_step(&ms, dt, W + n2 * j, U + nu * j, U + nu * (j + 1),
                       j + 1 < nb ? W + n2 * (j + 1) : wn);
        /* a non-finite coordinate stays non-finite (each is mu w + finite
         * terms, mu != 0 or inf * 0 = NaN), so the block's last sample
         * tells; the first bad sample is then looked up for the message */
        int bad = 0;
        for (size_t i = n2 * (nb - 1); i < n2 * nb && !bad; i++)
            bad = !isfinite(W[i]);
        for (size_t i = 0; bad && i < n2 * nb; i++)
            if (!isfinite(W[i])) {
                st = gm_err_set(err, GMSS_E_NUMERIC,
                                "transient: modal coordinate %zu became "
                                "non-finite at sample %zu (unstable "
                                "system?)",
                                i % n2, k0 + i / n2);
                goto done;
            }
        if (scr_x || scr_y)
            gm_ps_block_set(&pbw, W, n2, nb);
        if (scr_x) { /* x = T_x w, screened */
            gm_ps_peaks(&psx, &pbw, W, n2, NULL, 0, k0, out->peak_x + xlo,
                        out->peak_k_x ? out->peak_k_x + xlo : NULL);
        } else if (want_x) { /* x = T_x w */
            gemm('N', 'N', nx, nb, n2, 1.0, ms.T + xlo, n2, W, n2, 0.0, Xb,
                 nx);
            peak_update(Xb, nx, nx, nb, k0, out->peak_x + xlo,
                        out->peak_k_x ? out->peak_k_x + xlo : NULL);
        }
        if (out && out->peak_v) { /* x' = T_v w */
            gemm('N', 'N', n, nb, n2, 1.0, ms.T + n, n2, W, n2, 0.0, Xb, n);
            peak_update(Xb, n, n, nb, k0, out->peak_v, NULL);
        }
        if (want_a) { /* x'' = T_v w' (z' = T w'), w' = Lambda_w w + u */
            modal_rates(&ms, W, U, nu, nb, Wd);
            if (scr_a) {
                gm_ps_block_set(&pbd, Wd, n2, nb);
                gm_ps_peaks(&psa, &pbd, Wd, n2, NULL, 0, k0,
                            out->peak_a + alo, NULL);
            } else {
                gemm('N', 'N', na, nb, n2, 1.0, ms.T + n + alo, n2, Wd, n2,
                     0.0, Xb, na);
                peak_update(Xb, na, na, nb, k0, out->peak_a + alo, NULL);
            }
        }
        if (scr_y) { /* y = Oy w + Df f, Oy w screened */
            if (out->Ca)
                gemm('N', 'N', p, nb, m, 1.0, pr->Df, p, F + ldf * k0, ldf,
                     0.0, Yb, p);
            gm_ps_peaks(&psy, &pbw, W, n2, out->Ca ? Yb : NULL, p, k0,
                        out->peak_y, out->peak_k_y);
        } else if (want_y) { /* y = Oy w + Df f */
            gemm('N', 'N', p, nb, n2, 1.0, Oy, p, W, n2, 0.0, Yb, p);
            if (out->Ca)
                gemm('N', 'N', p, nb, m, 1.0, pr->Df, p, F + ldf * k0, ldf,
                     1.0, Yb, p);
            outputs_block(out, Yb, p, nb, k0);
        }
        if (k0 + nb < nt)
            memcpy(W, wn, n2 * sizeof *W);
    }
    st = GMSS_OK;
done:
    nscr[0] = psx.n_recomputed + psa.n_recomputed + psy.n_recomputed;
    nscr[1] = psx.n_fallback + psa.n_fallback + psy.n_fallback;
    nscr[2] = psx.n_skipped + psa.n_skipped + psy.n_skipped;
    gm_ps_map_free(&psx);
    gm_ps_map_free(&psa);
    gm_ps_map_free(&psy);
    gm_ps_block_free(&pbw);
    gm_ps_block_free(&pbd);
    modal_free(&ms);
    free(Wd);
    free(Oy);
    free(W);
    free(U);
    free(Xb);
    free(Yb);
    free(wn);
    return st;
}

/* ---------------------------------------------------------------------- */
/* Entry points                                                            */

int gm_tr_lti2_run(const gm_tr_system *sys, double dt, size_t nt,
                   const double *F, size_t ldf, const double *x0,
                   const double *v0, const gm_tr_outputs *out, gm_err *err)
{
    return gm_tr_lti2_run_ex(sys, dt, nt, F, ldf, x0, v0, out, GM_TR_AUTO,
                             NULL, err);
}

/* gm_tr_lti2_run_ex; rows (NULL = all) = {xlo, xhi, alo, ahi}: the rows of
 * x and x'' whose peaks the caller reads (lti_prep). */
static int lti2_run_rows(const gm_tr_system *sys, double dt, size_t nt,
                         const double *F, size_t ldf, const double *x0,
                         const double *v0, const gm_tr_outputs *out,
                         gm_tr_method method, const size_t *rows,
                         gm_tr_info *info, gm_err *err)
{
    if (info) {
        memset(info, 0, sizeof *info);
        info->method = GM_TR_DENSE;
    }
    if (method != GM_TR_AUTO && method != GM_TR_DENSE &&
        method != GM_TR_MODAL && method != GM_TR_MODAL64 &&
        method != GM_TR_MODAL32)
        return gm_err_set(err, GMSS_E_ARG,
                          "transient: unknown method %d", (int)method);
    if (!sys || !sys->M || !sys->K || !F)
        return gm_err_set(err, GMSS_E_ARG,
                          "transient: NULL system, M, K or forcing F");
    size_t n = sys->n, m = sys->m;
    if (n == 0 || m == 0 || nt == 0)
        return gm_err_set(err, GMSS_E_ARG,
                          "transient: zero dimension (n = %zu DOF, m = %zu "
                          "inputs, nt = %zu samples)",
                          n, m, nt);
    if (n > GM_TR_MAX_N || m > GM_TR_MAX_N)
        return gm_err_set(err, GMSS_E_LIMIT,
                          "transient: n = %zu or m = %zu exceeds the limit "
                          "%d",
                          n, m, GM_TR_MAX_N);
    if (!sys->B && m != n)
        return gm_err_set(err, GMSS_E_ARG,
                          "transient: B = NULL means B = I, but m = %zu != "
                          "n = %zu",
                          m, n);
    if (sys->ldm < n || (sys->B && sys->ldb < n) || ldf < m)
        return gm_err_set(err, GMSS_E_ARG,
                          "transient: leading dimension too small (ldm = "
                          "%zu, ldb = %zu for n = %zu; ldf = %zu for m = "
                          "%zu)",
                          sys->ldm, sys->ldb, n, ldf, m);
    if (!(dt > 0.0) || !isfinite(dt))
        return gm_err_set(err, GMSS_E_ARG,
                          "transient: time step dt = %g must be positive "
                          "and finite",
                          dt);
    int st = check_finite(sys->M, n, n, sys->ldm, "transient: mass matrix M",
                          err);
    if (!st)
        st = check_finite(sys->K, n, n, sys->ldm,
                          "transient: stiffness matrix K", err);
    if (!st && sys->C)
        st = check_finite(sys->C, n, n, sys->ldm,
                          "transient: damping matrix C", err);
    if (!st && sys->B)
        st = check_finite(sys->B, n, m, sys->ldb,
                          "transient: input matrix B", err);
    if (!st && x0)
        st = check_finite(x0, n, 1, n, "transient: initial displacement x0",
                          err);
    if (!st && v0)
        st = check_finite(v0, n, 1, n, "transient: initial velocity v0",
                          err);
    if (st)
        return st;
    for (size_t k = 0; k < nt; k++)
        for (size_t j = 0; j < m; j++)
            if (!isfinite(F[j + ldf * k]))
                return gm_err_set(err, GMSS_E_ARG,
                                  "transient: forcing signal %zu is "
                                  "non-finite (%g) at sample %zu (t = %g)",
                                  j, F[j + ldf * k], k, (double)k * dt);
    st = check_symmetric(sys->M, n, sys->ldm, "transient: mass matrix M",
                         err);
    if (!st)
        st = check_outputs(out, n, nt, err);
    if (st)
        return st;

    size_t n2 = 2 * n, p = out ? out->p : 0;
    /* Lm (n^2), A (4n^2), Bz (2nm), Dz (2pn), Df (pm) */
    double *Lm = alloc_doubles(n * n), *A = alloc_doubles(n2 * n2),
           *Bz = alloc_doubles(n2 * m);
    double *Dz = NULL, *Df = NULL;
    int nomem = !Lm || !A || !Bz;
    if (p > 0) {
        Dz = alloc_doubles(p * n2);
        Df = alloc_doubles(p * m);
        nomem |= !Dz || !Df;
    }
    if (nomem) {
        st = gm_err_set(err, GMSS_E_NOMEM,
                        "transient: cannot allocate the state-space system "
                        "(n = %zu, m = %zu, p = %zu)",
                        n, m, p);
        goto done;
    }

    /* Cholesky of M: proves it positive definite, gives M^-1 K, M^-1 C,
     * M^-1 B by dpotrs. */
    gm_lapack_int in = (gm_lapack_int)n, linfo = 0;
    for (size_t j = 0; j < n; j++)
        memcpy(Lm + n * j, sys->M + sys->ldm * j, n * sizeof *Lm);
    dpotrf_("L", &in, Lm, &in, &linfo, 1);
    if (linfo != 0) {
        st = gm_err_set(err, GMSS_E_ARG,
                        "transient: mass matrix M (n = %zu) is not positive "
                        "definite: the leading minor of order %d is not "
                        "positive (dpotrf)",
                        n, (int)linfo);
        goto done;
    }
    /* A = [0 I; -M^-1 K  -M^-1 C] (2n x 2n); the lower block rows are
     * solved in place. */
    for (size_t j = 0; j < n; j++) {
        A[j + n2 * (n + j)] = 1.0;
        for (size_t i = 0; i < n; i++) {
            A[(n + i) + n2 * j] = -sys->K[i + sys->ldm * j];
            A[(n + i) + n2 * (n + j)] =
                sys->C ? -sys->C[i + sys->ldm * j] : 0.0;
        }
    }
    gm_lapack_int nrhs = (gm_lapack_int)n2, ldA = (gm_lapack_int)n2;
    dpotrs_("L", &in, &nrhs, Lm, &in, A + n, &ldA, &linfo, 1);
    /* Bz = [0; M^-1 B] */
    for (size_t j = 0; j < m; j++)
        for (size_t i = 0; i < n; i++)
            Bz[(n + i) + n2 * j] =
                sys->B ? sys->B[i + sys->ldb * j] : (i == j ? 1.0 : 0.0);
    nrhs = (gm_lapack_int)m;
    dpotrs_("L", &in, &nrhs, Lm, &in, Bz + n, &ldA, &linfo, 1);

    /* Outputs y = Cx x + Cv v + Ca a with a = Arow z + M^-1 B f:
     * Dz = [Cx Cv] + Ca Arow, Df = Ca M^-1 B. */
    const double *Arow = A + n, *MiB = Bz + n; /* ld n2 */
    if (p > 0) {
        for (size_t j = 0; j < n; j++)
            for (size_t i = 0; i < p; i++) {
                Dz[i + p * j] = out->Cx ? out->Cx[i + out->ldc * j] : 0.0;
                Dz[i + p * (n + j)] =
                    out->Cv ? out->Cv[i + out->ldc * j] : 0.0;
            }
        if (out->Ca) {
            gemm('N', 'N', p, n2, n, 1.0, out->Ca, out->ldc, Arow, n2, 1.0,
                 Dz, p);
            gemm('N', 'N', p, m, n, 1.0, out->Ca, out->ldc, MiB, n2, 0.0, Df,
                 p);
        }
    }

    lti_prep pr = {.n = n, .m = m, .p = p, .A = A, .Bz = Bz, .Dz = Dz,
                   .Df = Df, .xlo = 0, .xhi = n, .alo = 0, .ahi = n};
    if (rows) {
        pr.xlo = rows[0] < n ? rows[0] : n;
        pr.xhi = rows[1] < n ? rows[1] : n;
        pr.alo = rows[2] < n ? rows[2] : n;
        pr.ahi = rows[3] < n ? rows[3] : n;
    }
    if (method != GM_TR_DENSE) {
        char why[160] = "";
        double rcond = 0.0;
        size_t nrigid = 0;
        size_t nscr[3] = {0, 0, 0};
        /* screen: 0 every row in double (MODAL64), 1 the row skip with
         * double products, 2 the row skip and the single-precision screen
         * (doc/transient.md §1c, §1d) */
        st = modal_path(sys, &pr, dt, nt, F, ldf, x0, v0, out,
                        method == GM_TR_MODAL64 ? 0
                        : method == GM_TR_MODAL32 ||
                                2 * n >= GM_TR_SCREEN_MIN_N2
                            ? 2
                            : 1,
                        &rcond, &nrigid, nscr, why,
                        sizeof why, err);
        if (info) {
            info->rcond = rcond;
            info->nrigid = nrigid;
            info->n_recomputed = nscr[0];
            info->n_fallback = nscr[1];
            info->n_skipped = nscr[2];
        }
        if (st != GM_TR_NOT_MODAL) {
            if (info && st == GMSS_OK)
                info->method = method == GM_TR_MODAL64 ||
                                       method == GM_TR_MODAL32
                                   ? method
                                   : GM_TR_MODAL;
            goto done;
        }
        if (method == GM_TR_MODAL || method == GM_TR_MODAL64 ||
            method == GM_TR_MODAL32) {
            st = gm_err_set(err, GMSS_E_NUMERIC,
                            "transient: modal path not applicable: %s", why);
            goto done;
        }
        if (info)
            snprintf(info->why_dense, sizeof info->why_dense, "%s", why);
    }
    st = dense_path(&pr, dt, nt, F, ldf, x0, v0, out, err);

done:
    free(Lm);
    free(A);
    free(Bz);
    free(Dz);
    free(Df);
    return st;
}

int gm_tr_lti2_run_ex(const gm_tr_system *sys, double dt, size_t nt,
                      const double *F, size_t ldf, const double *x0,
                      const double *v0, const gm_tr_outputs *out,
                      gm_tr_method method, gm_tr_info *info, gm_err *err)
{
    return lti2_run_rows(sys, dt, nt, F, ldf, x0, v0, out, method, NULL,
                         info, err);
}

/* ---------------------------------------------------------------------- */
/* Coupled spacecraft / launch-vehicle modal equations                     */

static int check_coupled(const gm_tr_coupled *cp, gm_err *err)
{
    if (!cp)
        return gm_err_set(err, GMSS_E_ARG, "coupled: NULL description");
    size_t S = cp->S, L = cp->L, ni = cp->ni;
    if (L == 0 || ni == 0 || ni > GM_PAIR_MAX_NI)
        return gm_err_set(err, GMSS_E_ARG,
                          "coupled: need L >= 1 LV modes and 1..%d interface "
                          "DOF (L = %zu, ni = %zu)",
                          GM_PAIR_MAX_NI, L, ni);
    if (S + L > GM_TR_MAX_N)
        return gm_err_set(err, GMSS_E_LIMIT,
                          "coupled: S + L = %zu exceeds the limit %d", S + L,
                          GM_TR_MAX_N);
    if (!cp->Omega_l || !cp->xi_l || !cp->Psi || !cp->M_ii ||
        (S > 0 && (!cp->omega_s || !cp->xi_s || !cp->m_si)))
        return gm_err_set(err, GMSS_E_ARG,
                          "coupled: NULL array (omega_s, xi_s, m_si, M_ii, "
                          "Omega_l, xi_l or Psi)");
    if (cp->ldpsi < ni || (S > 0 && cp->ldmsi < S))
        return gm_err_set(err, GMSS_E_ARG,
                          "coupled: ldpsi = %zu below ni = %zu or ldmsi = "
                          "%zu below S = %zu",
                          cp->ldpsi, ni, cp->ldmsi, S);
    for (size_t s = 0; s < S; s++)
        if (!isfinite(cp->omega_s[s]) || !(cp->omega_s[s] > 0.0) ||
            !isfinite(cp->xi_s[s]) || cp->xi_s[s] < 0.0)
            return gm_err_set(err, GMSS_E_ARG,
                              "coupled: spacecraft mode %zu has omega_s = "
                              "%g, xi_s = %g (need omega_s > 0, xi_s >= 0)",
                              s, cp->omega_s[s], cp->xi_s[s]);
    for (size_t l = 0; l < L; l++)
        if (!isfinite(cp->Omega_l[l]) || cp->Omega_l[l] < 0.0 ||
            !isfinite(cp->xi_l[l]) || cp->xi_l[l] < 0.0)
            return gm_err_set(err, GMSS_E_ARG,
                              "coupled: LV mode %zu has Omega_l = %g, xi_l = "
                              "%g (need Omega_l >= 0, xi_l >= 0)",
                              l, cp->Omega_l[l], cp->xi_l[l]);
    int st = check_finite(cp->Psi, ni, L, cp->ldpsi, "coupled: Psi", err);
    if (!st && S > 0)
        st = check_finite(cp->m_si, S, ni, cp->ldmsi, "coupled: m_si", err);
    if (!st)
        st = check_finite(cp->M_ii, ni, ni, ni, "coupled: M_ii", err);
    if (!st)
        st = check_symmetric(cp->M_ii, ni, ni, "coupled: M_ii", err);
    if (!st && cp->M0)
        st = check_finite(cp->M0, ni, ni, ni, "coupled: M0", err);
    if (!st && cp->M0)
        st = check_symmetric(cp->M0, ni, ni, "coupled: M0", err);
    if (!st && cp->K_bb)
        st = check_finite(cp->K_bb, ni, ni, ni, "coupled: K_bb", err);
    if (!st && cp->K_bb)
        st = check_symmetric(cp->K_bb, ni, ni, "coupled: K_bb", err);
    if (!st && cp->K0)
        st = check_finite(cp->K0, ni, ni, ni, "coupled: K0", err);
    if (!st && cp->K0)
        st = check_symmetric(cp->K0, ni, ni, "coupled: K0", err);
    return st;
}

int gm_tr_coupled_build(const gm_tr_coupled *cp, double *M, double *C,
                        double *K, size_t ld, double *B, size_t ldb,
                        gm_err *err)
{
    int st = check_coupled(cp, err);
    if (st)
        return st;
    size_t S = cp->S, L = cp->L, ni = cp->ni, N = S + L;
    if (!M || ld < N || (B && ldb < N))
        return gm_err_set(err, GMSS_E_ARG,
                          "coupled: NULL M or ld = %zu / ldb = %zu below "
                          "N = %zu",
                          ld, ldb, N);
    /* Dm = M_ii - M0: the spacecraft's rigid mass not already in the LV
     * modes; W = Dm Psi (ni x L) */
    double Dm[GM_PAIR_MAX_NI * GM_PAIR_MAX_NI], *W = alloc_doubles(ni * L);
    if (!W)
        return gm_err_set(err, GMSS_E_NOMEM, "coupled: out of memory");
    for (size_t j = 0; j < ni; j++)
        for (size_t i = 0; i < ni; i++)
            Dm[i + ni * j] = cp->M_ii[i + ni * j] -
                             (cp->M0 ? cp->M0[i + ni * j] : 0.0);
    gemm('N', 'N', ni, L, ni, 1.0, Dm, ni, cp->Psi, cp->ldpsi, 0.0, W, ni);

    for (size_t j = 0; j < N; j++)
        for (size_t i = 0; i < N; i++)
            M[i + ld * j] = i == j ? 1.0 : 0.0;
    /* M_QQ = I_L + Psi^T (M_ii - M0) Psi */
    gemm('T', 'N', L, L, ni, 1.0, cp->Psi, cp->ldpsi, W, ni, 1.0, M, ld);
    if (S > 0) {
        /* M_qQ = m_si Psi (S x L); M_Qq = its transpose */
        double *Mq = M + L; /* rows L.., columns 0..L-1 */
        gemm('N', 'N', S, L, ni, 1.0, cp->m_si, cp->ldmsi, cp->Psi,
             cp->ldpsi, 0.0, Mq, ld);
        for (size_t j = 0; j < L; j++)
            for (size_t s = 0; s < S; s++)
                M[j + ld * (L + s)] = M[(L + s) + ld * j];
    }
    /* symmetrise the LV block exactly (dgemm rounding) */
    for (size_t j = 0; j < L; j++)
        for (size_t i = j + 1; i < L; i++) {
            double a = 0.5 * (M[i + ld * j] + M[j + ld * i]);
            M[i + ld * j] = M[j + ld * i] = a;
        }
    free(W);

    for (size_t j = 0; j < N; j++)
        for (size_t i = 0; i < N; i++) {
            if (C)
                C[i + ld * j] = 0.0;
            if (K)
                K[i + ld * j] = 0.0;
        }
    for (size_t l = 0; l < L; l++) {
        double w = cp->Omega_l[l];
        if (C)
            C[l + ld * l] = 2.0 * cp->xi_l[l] * w;
        if (K)
            K[l + ld * l] = w * w;
    }
    for (size_t s = 0; s < S; s++) {
        double w = cp->omega_s[s];
        if (C)
            C[(L + s) + ld * (L + s)] = 2.0 * cp->xi_s[s] * w;
        if (K)
            K[(L + s) + ld * (L + s)] = w * w;
    }
    if (K && (cp->K_bb || cp->K0)) {
        /* issue 17: K_QQ += Psi^T (K_bb - K0) Psi over the elastic LV
         * modes (rigid rows and columns stay exactly 0) */
        double *G = alloc_doubles(ni * L);
        if (!G)
            return gm_err_set(err, GMSS_E_NOMEM, "coupled: out of memory");
        for (size_t j = 0; j < ni; j++)
            for (size_t i = 0; i < ni; i++)
                Dm[i + ni * j] = (cp->K_bb ? cp->K_bb[i + ni * j] : 0.0) -
                                 (cp->K0 ? cp->K0[i + ni * j] : 0.0);
        gemm('N', 'N', ni, L, ni, 1.0, Dm, ni, cp->Psi, cp->ldpsi, 0.0, G,
             ni);
        for (size_t b = 0; b < L; b++)
            for (size_t a = 0; a <= b; a++) {
                if (cp->Omega_l[a] == 0.0 || cp->Omega_l[b] == 0.0)
                    continue;
                double s1 = 0.0, s2 = 0.0;
                for (size_t i = 0; i < ni; i++) {
                    s1 += cp->Psi[i + cp->ldpsi * a] * G[i + ni * b];
                    s2 += cp->Psi[i + cp->ldpsi * b] * G[i + ni * a];
                }
                double v = 0.5 * (s1 + s2);
                K[a + ld * b] += v;
                if (a != b)
                    K[b + ld * a] += v;
            }
        free(G);
    }
    if (B)
        for (size_t j = 0; j < L; j++)
            for (size_t i = 0; i < N; i++)
                B[i + ldb * j] = i == j ? 1.0 : 0.0;
    return GMSS_OK;
}

int gm_tr_static_state(const gm_tr_system *sys, const double *f0,
                       double *x0, double *a0, gm_err *err)
{
    if (!sys || !sys->M || !sys->K || !f0 || !x0 || sys->n == 0 ||
        sys->m == 0 || sys->ldm < sys->n || (sys->B && sys->ldb < sys->n) ||
        (!sys->B && sys->m != sys->n))
        return gm_err_set(err, GMSS_E_ARG, "static state: NULL array or bad "
                          "sizes");
    if (sys->n > GM_TR_MAX_N)
        return gm_err_set(err, GMSS_E_LIMIT, "static state: n = %zu exceeds "
                          "%d", sys->n, GM_TR_MAX_N);
    size_t n = sys->n, ld = sys->ldm, m = sys->m;
    int st = check_finite(f0, m, 1, m, "static state: f0", err);
    if (st)
        return st;
    size_t *J = calloc(n, sizeof *J), *Fi = calloc(n, sizeof *Fi);
    double *bf = alloc_doubles(n), *A = alloc_doubles(n * n);
    gm_lapack_int *ipiv = calloc(n, sizeof *ipiv);
    if (!J || !Fi || !bf || !A || !ipiv) {
        st = gm_err_set(err, GMSS_E_NOMEM, "static state: out of memory");
        goto out;
    }
    size_t r = rigid_coords(sys, J, Fi), f = n - r;
    for (size_t i = 0; i < n; i++) { /* B f0 */
        double v = 0;
        for (size_t j = 0; j < m; j++)
            v += Bent(sys, i, j) * f0[j];
        bf[i] = v;
        x0[i] = 0.0;
        if (a0)
            a0[i] = 0.0;
    }
    gm_lapack_int one = 1, info = 0;
    double *a = alloc_doubles(r ? r : 1), *x = alloc_doubles(f ? f : 1);
    if (!a || !x) {
        free(a);
        free(x);
        st = gm_err_set(err, GMSS_E_NOMEM, "static state: out of memory");
        goto out;
    }
    /* M_JJ a_J = B_J f0 */
    if (r > 0) {
        gm_lapack_int nr = (gm_lapack_int)r;
        for (size_t q = 0; q < r; q++) {
            a[q] = bf[J[q]];
            for (size_t p = 0; p < r; p++)
                A[p + r * q] = sys->M[J[p] + ld * J[q]];
        }
        dgesv_(&nr, &one, A, &nr, ipiv, a, &nr, &info);
        if (info != 0)
            st = gm_err_set(err, GMSS_E_NUMERIC, "static state: the mass "
                            "block of the %zu rigid coordinates is singular "
                            "(dgesv info %d)", r, (int)info);
    }
    /* K_FF x_F = B_F f0 - M_FJ a_J */
    if (!st && f > 0) {
        gm_lapack_int nf = (gm_lapack_int)f;
        for (size_t p = 0; p < f; p++) {
            double v = bf[Fi[p]];
            for (size_t q = 0; q < r; q++)
                v -= sys->M[Fi[p] + ld * J[q]] * a[q];
            x[p] = v;
            for (size_t q = 0; q < f; q++)
                A[p + f * q] = sys->K[Fi[p] + ld * Fi[q]];
        }
        dgesv_(&nf, &one, A, &nf, ipiv, x, &nf, &info);
        if (info != 0)
            st = gm_err_set(err, GMSS_E_NUMERIC, "static state: the "
                            "stiffness of the %zu non-rigid coordinates is "
                            "singular (dgesv info %d): no static equilibrium "
                            "(a rigid-body mode that is not a coordinate?)",
                            f, (int)info);
        for (size_t p = 0; !st && p < f; p++)
            x0[Fi[p]] = x[p];
    }
    for (size_t q = 0; !st && a0 && q < r; q++)
        a0[J[q]] = a[q];
    free(a);
    free(x);
    if (st)
        goto out;
    for (size_t i = 0; i < n; i++)
        if (!isfinite(x0[i]) || (a0 && !isfinite(a0[i]))) {
            st = gm_err_set(err, GMSS_E_NUMERIC, "static state: coordinate "
                            "%zu is not finite", i);
            break;
        }
out:
    free(J);
    free(Fi);
    free(bf);
    free(A);
    free(ipiv);
    return st;
}

int gm_tr_coupled_static(const gm_tr_coupled *cp, const double *F0,
                         double *x0, double *a0, gm_err *err)
{
    int st = check_coupled(cp, err);
    if (st)
        return st;
    if (!F0 || !x0)
        return gm_err_set(err, GMSS_E_ARG, "coupled static: NULL F0 or x0");
    size_t L = cp->L, N = cp->S + L;
    double *M = alloc_doubles(N * N), *C = alloc_doubles(N * N),
           *K = alloc_doubles(N * N), *B = alloc_doubles(N * L);
    if (!M || !C || !K || !B)
        st = gm_err_set(err, GMSS_E_NOMEM, "coupled static: out of memory");
    if (!st)
        st = gm_tr_coupled_build(cp, M, C, K, N, B, N, err);
    if (!st) {
        gm_tr_system sys = {.n = N, .m = L, .M = M, .C = C, .K = K, .ldm = N,
                            .B = B, .ldb = N};
        st = gm_tr_static_state(&sys, F0, x0, a0, err);
    }
    free(M);
    free(C);
    free(K);
    free(B);
    return st;
}

int gm_tr_coupled_run(const gm_tr_coupled *cp, double dt, size_t nt,
                      const double *F, size_t ldf, double *peak_Q,
                      double *peak_q, double *peak_Qdd, double *peak_qdd,
                      double *peak_Ri, const gm_tr_outputs *phys,
                      gm_err *err)
{
    return gm_tr_coupled_run_ex(cp, dt, nt, F, ldf, peak_Q, peak_q, peak_Qdd,
                                peak_qdd, peak_Ri, phys, GM_TR_AUTO, NULL,
                                err);
}

int gm_tr_coupled_run_ex(const gm_tr_coupled *cp, double dt, size_t nt,
                         const double *F, size_t ldf, double *peak_Q,
                         double *peak_q, double *peak_Qdd, double *peak_qdd,
                         double *peak_Ri, const gm_tr_outputs *phys,
                         gm_tr_method method, gm_tr_info *info, gm_err *err)
{
    int st = check_coupled(cp, err);
    if (st)
        return st;
    size_t S = cp->S, L = cp->L, ni = cp->ni, N = S + L;
    size_t pu = phys ? phys->p : 0;
    if (phys) {
        st = check_outputs(phys, N, nt, err);
        if (st)
            return gm_err_prefix(err, "coupled: ");
    }
    size_t p = ni + pu; /* rows 0..ni-1: R_i'' = Psi Q''; then the caller's */
    double *M = alloc_doubles(N * N), *C = alloc_doubles(N * N),
           *K = alloc_doubles(N * N), *B = alloc_doubles(N * L),
           *px = alloc_doubles(N), *pa = alloc_doubles(N),
           *Ca = alloc_doubles(p * N), *py = alloc_doubles(p);
    double *Cx = NULL, *Cv = NULL;
    size_t *rows = NULL, *pky = NULL;
    int nomem = !M || !C || !K || !B || !px || !pa || !Ca || !py;
    if (phys && phys->Cx && pu)
        nomem |= !(Cx = alloc_doubles(p * N));
    if (phys && phys->Cv && pu)
        nomem |= !(Cv = alloc_doubles(p * N));
    if (phys && phys->nh)
        nomem |= !(rows = calloc(phys->nh, sizeof *rows));
    if (phys && phys->peak_k_y && pu)
        nomem |= !(pky = calloc(p, sizeof *pky));
    if (nomem) {
        st = gm_err_set(err, GMSS_E_NOMEM,
                        "coupled: cannot allocate the N = %zu system", N);
        goto done;
    }
    st = gm_tr_coupled_build(cp, M, C, K, N, B, N, err);
    if (st)
        goto done;

    /* output maps: interface acceleration rows, then the caller's rows */
    for (size_t l = 0; l < L; l++)
        for (size_t i = 0; i < ni; i++)
            Ca[i + p * l] = cp->Psi[i + cp->ldpsi * l];
    for (size_t j = 0; j < N && pu; j++)
        for (size_t r = 0; r < pu; r++) {
            size_t src = r + phys->ldc * j, dst = (ni + r) + p * j;
            Ca[dst] = phys->Ca ? phys->Ca[src] : 0.0;
            if (Cx)
                Cx[dst] = phys->Cx[src];
            if (Cv)
                Cv[dst] = phys->Cv[src];
        }
    for (size_t h = 0; phys && h < phys->nh; h++)
        rows[h] = ni + phys->hist_rows[h];

    gm_tr_system sys = {.n = N, .m = L, .M = M, .C = C, .K = K, .ldm = N,
                        .B = B, .ldb = N};
    gm_tr_outputs o = {.peak_x = px,
                       .peak_v = phys ? phys->peak_v : NULL,
                       .peak_a = pa,
                       .peak_k_x = phys ? phys->peak_k_x : NULL,
                       .p = p, .Cx = Cx, .Cv = Cv, .Ca = Ca, .ldc = p,
                       .peak_y = py, .peak_k_y = pky,
                       .nh = phys ? phys->nh : 0, .hist_rows = rows,
                       .hist = phys ? phys->hist : NULL,
                       .ldh = phys ? phys->ldh : 0};
    double *x0 = NULL;
    if (cp->start == GM_TR_START_STATIC) {
        /* issue 15: the event starts from its quasi-static equilibrium
           under the initial loads F(:, 0), the spacecraft included */
        if (!(x0 = alloc_doubles(N))) {
            st = gm_err_set(err, GMSS_E_NOMEM, "coupled: out of memory");
            goto done;
        }
        st = check_finite(F, L, 1, ldf, "coupled: forcing F", err);
        if (!st)
            st = gm_tr_static_state(&sys, F, x0, NULL, err);
        if (st) {
            free(x0);
            gm_err_prefix(err, "coupled: static initial state: ");
            goto done;
        }
    }
    /* only the rows of x = {Q; q} and x'' whose peaks are returned */
    int all_x = phys && (phys->peak_x || phys->peak_k_x),
        all_a = phys && phys->peak_a;
    size_t xa_rows[4] = {all_x || peak_Q ? 0 : L, all_x || peak_q ? N : L,
                         all_a || peak_Qdd ? 0 : L,
                         all_a || peak_qdd ? N : L};
    st = lti2_run_rows(&sys, dt, nt, F, ldf, x0, NULL, &o, method, xa_rows,
                       info, err);
    free(x0);
    if (st) {
        gm_err_prefix(err, "coupled (S = %zu, L = %zu): ", S, L);
        goto done;
    }
    for (size_t l = 0; l < L; l++) {
        if (peak_Q)
            peak_Q[l] = px[l];
        if (peak_Qdd)
            peak_Qdd[l] = pa[l];
    }
    for (size_t s = 0; s < S; s++) {
        if (peak_q)
            peak_q[s] = px[L + s];
        if (peak_qdd)
            peak_qdd[s] = pa[L + s];
    }
    for (size_t i = 0; i < ni && peak_Ri; i++)
        peak_Ri[i] = py[i];
    if (phys) {
        if (phys->peak_x)
            memcpy(phys->peak_x, px, N * sizeof *px);
        if (phys->peak_a)
            memcpy(phys->peak_a, pa, N * sizeof *pa);
        for (size_t r = 0; r < pu; r++) {
            if (phys->peak_y)
                phys->peak_y[r] = py[ni + r];
            if (pky)
                phys->peak_k_y[r] = pky[ni + r];
        }
    }
done:
    free(M);
    free(C);
    free(K);
    free(B);
    free(px);
    free(pa);
    free(Ca);
    free(py);
    free(Cx);
    free(Cv);
    free(rows);
    free(pky);
    return st;
}

/* ---------------------------------------------------------------------- */
/* Issue 16: interface force map (transient.h)                            */

int gm_tr_interface_force_map(const gm_tr_coupled *cp, double *Ca,
                              size_t ldc, size_t r0, gm_err *err)
{
    if (!cp || !Ca || !cp->M_ii || !cp->Psi || (cp->S > 0 && !cp->m_si) ||
        cp->ni < 1 || cp->ni > 6 || ldc < r0 + cp->ni ||
        cp->ldpsi < cp->ni || (cp->S > 0 && cp->ldmsi < cp->S))
        return gm_err_set(err, GMSS_E_ARG, "interface force map: NULL "
                          "argument or bad sizes (ni %zu, ldc %zu, row %zu)",
                          cp ? cp->ni : 0, ldc, r0);
    size_t L = cp->L, S = cp->S, ni = cp->ni;
    for (size_t a = 0; a < ni; a++) {
        for (size_t l = 0; l < L; l++) {
            double v = 0;
            for (size_t b = 0; b < ni; b++)
                v += cp->M_ii[a + ni * b] * cp->Psi[b + cp->ldpsi * l];
            Ca[r0 + a + ldc * l] = v;
        }
        for (size_t s = 0; s < S; s++)
            Ca[r0 + a + ldc * (L + s)] = cp->m_si[s + cp->ldmsi * a];
    }
    return GMSS_OK;
}
