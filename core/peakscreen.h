/* peakscreen.h — exact peaks of y = A w + d over blocks of samples,
 * screened in single precision (issue 20; doc/transient.md §1c).
 *
 * The exact transient's modal path spends most of its time forming output
 * rows y_k = A w_k (+ d_k) only to keep their running peaks max_k |y_ik|.
 * Here the product is formed in single precision (sgemm: about twice
 * dgemm's speed), each value comes with a rigorous bound e_ik of its
 * difference from the double-precision value, and only the samples that
 * can still hold the peak (|y~| + e >= the larger of the peak so far and
 * the block's largest |y~| - e) are recomputed in double precision (one
 * dot product each).  The peaks and their sample indices are therefore
 * the double-precision ones: what a dgemm of the whole block would give,
 * up to the rounding of a different summation order.
 *
 * Error bound (Higham 2002, §3.1 and the conversion of each operand to
 * float, one rounding each): with A's row i scaled by rho_i and w_k by
 * sigma_k (powers of two, exact, so that the largest entry is in
 * [1/2, 1)),
 *   |fl32(A~ W~)_ik - rho_i sigma_k (A w)_ik|
 *        <= gamma_{n+2} sum_j |rho_i A_ij| |sigma_k w_jk| + (n+2) 2^-124
 *   gamma_m = m u / (1 - m u),  u = 2^-24,
 * the last term covering products and operands below FLT_MIN (flushed to
 * zero or subnormal).  The sum is bounded by the smaller of
 * ||A_i||_1 ||w_k||_inf, ||A_i||_2 ||w_k||_2 and the grouped bound below
 * (computed in double).  The
 * double-precision value differs from the exact one by gamma_n(double)
 * times the same sum, ~1e-13 of it, far inside the margin GM_PS_SAFETY
 * puts on gamma_{n+2} (1e-2 of it, ~1e-6 of the sum).
 *
 * Fallback: a row of a block in which more than 1/GM_PS_FALLBACK_DIV of
 * the samples are candidates (a plateau or a slow growth within the bound,
 * e.g. a steady rigid-body acceleration with a small ripple, or heavy
 * cancellation) is formed by dgemm instead: never wrong, only slower.
 */
#ifndef GM_PEAKSCREEN_H
#define GM_PEAKSCREEN_H

#include <stddef.h>

#include "error.h"

/* Relative margin on gamma_{n+2}: covers the double-precision rounding of
 * the norms, of the scaled-back value and of the double recomputation
 * itself (each below 1e-12 relative). */
#define GM_PS_SAFETY 1.01

/* A row with more than nb / GM_PS_FALLBACK_DIV candidates in a block of nb
 * samples is formed in double by dgemm over that block (a candidate costs
 * a dot product of length n, at 2-4 times dgemm's cost per multiply-add:
 * past 1/8 of the samples, dgemm of the whole row is as fast).  Such rows
 * are gathered GM_PS_GATHER at a time. */
#define GM_PS_FALLBACK_DIV 8
#define GM_PS_GATHER 64

/* The columns are cut into this many contiguous groups for a third bound
 * of sum_j |A_ij| |dw_jk|: sum_g (sum_{j in g} |A_ij|) max_{j in g} |dw_jk|,
 * one small dgemm (rows x GM_PS_GROUPS x nb) per block.  It is tight
 * when the modal coordinates' differences differ by orders of magnitude
 * between groups (high-frequency modes rotate, low ones barely move). */
#define GM_PS_GROUPS 32

/* Row skip (session 13): before the single-precision product, each row's
 * largest value over the block is bounded in double by
 *   min( sum_j |A_ij| max_k |w_jk|,  |y_ref| + sum_j |A_ij| max_k |w_jk -
 *        w_ref,j| ) + max_k |d_ik|
 * (two columns of one dgemm with |A|, rows x n x 2 per block; a pair of
 * columns (c, c+1) marked by gm_ps_map_pairs / gm_ps_block_pairs is
 * bounded together by Cauchy-Schwarz, hypot(A_ic, A_ic+1) times
 * max_k hypot(w_ck, w_c+1,k): a rotating complex mode's coordinate pair
 * has a near-constant modulus).  A row whose bound, with the rounding
 * margin below, is below its peak so far holds no sample that could
 * change the peak: it is not formed at all for the block.  The margin is
 * GM_PS_SKIP_ROUNDINGS times (n + 8) eps of the sums: the rounding of the
 * double value the row would be compared with, of y_ref, of the bound's
 * own sums and of the differences and moduli (each within (n + 2) eps
 * relative, far above what the hypot and max add). */
#define GM_PS_SKIP_ROUNDINGS 4.0

/* Single-precision copy of the rows x n matrix A (column-major, lda). */
typedef struct gm_ps_map {
    size_t rows, n, cap;
    float *Af;       /* rows x n, row i scaled by rho_i */
    double *At;      /* n x rows: A^T, for the recomputation of one value */
    double *rinv;    /* [rows] 1 / rho_i */
    double *n1, *n2; /* [rows] ||rho_i A_i||_1, _2 */
    float *Xf;       /* rows x cap: the block's screened product */
    double *hi;      /* rows x cap: |y~| + e */
    double *Xd;      /* GM_PS_GATHER x cap: fallback rows in double */
    double *Ag;      /* n x GM_PS_GATHER: their rows of A, gathered */
    double *thr;     /* [rows] */
    double *yref;    /* [rows] A w_ref in double */
    size_t ng;       /* column groups (GM_PS_GROUPS, contiguous) */
    double *Sg;      /* rows x ng: sum over the group of |rho_i A_ij| */
    double *Bg;      /* rows x cap: the grouped bound of the block */
    size_t *cnt;     /* [rows] candidates of the block */
    size_t *dense;   /* [rows] the rows formed by dgemm */
    size_t n_recomputed;    /* values recomputed in double (statistics) */
    size_t n_fallback;      /* rows x blocks formed by dgemm */
    /* row skip (GM_PS_SKIP_ROUNDINGS) */
    double *Ah;      /* rows x n: |A_ij|, a pair's hypot in its first column */
    double *Bs;      /* rows x 2: the block's two bound sums */
    float *Afg;      /* rows x n: the rows formed, gathered */
    double *Sgg;     /* rows x ng: their group sums, gathered */
    size_t *act;     /* [rows] the rows formed in the block */
    size_t n_skipped;       /* rows x blocks skipped (statistics) */
    int dbl;         /* gm_ps_map_double: no single-precision screen */
} gm_ps_map;

/* A block of up to cap sample columns w_k (n rows) in single precision. */
typedef struct gm_ps_block {
    size_t n, cap, nb;
    double *wref;    /* [n] the reference sample w_ref (the block's last) */
    float *Wf;       /* n x cap, column k: sigma_k (w_k - w_ref) */
    double *sinv;    /* [cap] 1 / sigma_k (0 when w_k = w_ref) */
    double *winf;    /* [cap] ||sigma_k (w_k - w_ref)||_inf */
    double *w2;      /* [cap] ||sigma_k (w_k - w_ref)||_2 */
    double *finf, *f2; /* [cap] ||w_k||_inf, ||w_k||_2 */
    size_t ng;
    double *Mg;      /* ng x cap: max over the group of |sigma_k dw_jk| */
    unsigned char *pair; /* [n] 1: columns j, j+1 bounded together */
    double *mx;      /* n x 2: max_k |w_jk|, max_k |w_jk - w_ref,j| (a pair
                        as its modulus, in its first column; 0 in the
                        second) */
    const double *W; /* the block set (kept for the lazy conversion) */
    size_t ldw;
    int conv;        /* Wf, sinv, ... formed (only when a row is formed) */
} gm_ps_block;

/* Build the map of A (rows x n, lda >= rows) for blocks of up to cap
 * samples (A is copied).  A must be finite.
 * Errors: GMSS_E_NOMEM. */
int gm_ps_map_init(gm_ps_map *mp, size_t rows, size_t n, const double *A,
                   size_t lda, size_t cap, gm_err *err);
void gm_ps_map_free(gm_ps_map *mp);

/* Mark column pairs (pair[j] = 1: columns j and j + 1; pair[j + 1] is
 * then ignored) for the row skip's bound: a complex mode's real and
 * imaginary coordinates.  Any pairing is correct (Cauchy-Schwarz); it is
 * only tighter for rotating pairs.  Call before the first gm_ps_peaks;
 * the map's and the block's pairing must be the same.  pair = NULL: none. */
void gm_ps_map_pairs(gm_ps_map *mp, const unsigned char *pair);

/* on != 0: the rows not skipped are formed in double by dgemm (GM_PS_GATHER
 * rows at a time), without the single-precision screen: for small n, where
 * the screen's per-value work costs more than sgemm saves.  The row skip
 * stays.  n_fallback then counts those rows x blocks. */
void gm_ps_map_double(gm_ps_map *mp, int on);

int gm_ps_block_init(gm_ps_block *bl, size_t n, size_t cap, gm_err *err);
/* Errors: GMSS_E_NOMEM. */
int gm_ps_block_pairs(gm_ps_block *bl, const unsigned char *pair,
                      gm_err *err);
void gm_ps_block_free(gm_ps_block *bl);

/* Load nb <= cap finite columns W (n x nb, ldw >= n) into bl.  W must
 * stay unchanged until the last gm_ps_peaks of the block: its single-
 * precision form is made there, only if some row is formed. */
void gm_ps_block_set(gm_ps_block *bl, const double *W, size_t ldw,
                     size_t nb);

/* Running peaks of |y_k| = |A w_k + d_k| over the block's nb samples
 * (samples k0 .. k0 + nb - 1): peak[i] (and peak_k[i], may be NULL) are
 * updated as a double-precision peak_update would, first sample of the
 * largest value kept.  W is the double block bl was loaded from (ldw);
 * D (rows x nb, ldd) the additive double term, NULL = 0. */
void gm_ps_peaks(gm_ps_map *mp, gm_ps_block *bl, const double *W,
                 size_t ldw, const double *D, size_t ldd, size_t k0,
                 double *peak, size_t *peak_k);

#endif
