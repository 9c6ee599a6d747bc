/* peakscreen.c — exact peaks of y = A w + d, screened in single precision.
 * See peakscreen.h and doc/transient.md §1c (issue 20). */
#include "peakscreen.h"

#include <float.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "lapack.h"

/* BLAS routines not in lapack.h. */
void sgemm_(const char *transa, const char *transb, const gm_lapack_int *m,
            const gm_lapack_int *n, const gm_lapack_int *k,
            const float *alpha, const float *a, const gm_lapack_int *lda,
            const float *b, const gm_lapack_int *ldb, const float *beta,
            float *c, const gm_lapack_int *ldc, size_t, size_t);
void dgemv_(const char *trans, const gm_lapack_int *m, const gm_lapack_int *n,
            const double *alpha, const double *a, const gm_lapack_int *lda,
            const double *x, const gm_lapack_int *incx, const double *beta,
            double *y, const gm_lapack_int *incy, size_t);
double ddot_(const gm_lapack_int *n, const double *x,
             const gm_lapack_int *incx, const double *y,
             const gm_lapack_int *incy);

/* below this, squared moduli may lose accuracy to underflow (block_maxima
 * then uses hypot): 2^-900, far above DBL_MIN's 2^-1022 */
#define PS_SQ_MIN 0x1p-900

/* unit roundoff of float */
#define PS_U32 (FLT_EPSILON / 2.0)

/* 1 / the power of two 2^e with m = f 2^e, f in [1/2, 1) (m > 0) */
static double pow2_scale(double m)
{
    int e = 0;
    (void)frexp(m, &e);
    return ldexp(1.0, -e);
}

void gm_ps_map_free(gm_ps_map *mp)
{
    free(mp->Af);
    free(mp->At);
    free(mp->rinv);
    free(mp->n1);
    free(mp->n2);
    free(mp->Xf);
    free(mp->hi);
    free(mp->Xd);
    free(mp->thr);
    free(mp->yref);
    free(mp->Sg);
    free(mp->Bg);
    free(mp->cnt);
    free(mp->dense);
    free(mp->Ag);
    free(mp->Ah);
    free(mp->Bs);
    free(mp->Afg);
    free(mp->Sgg);
    free(mp->act);
    memset(mp, 0, sizeof *mp);
}

int gm_ps_map_init(gm_ps_map *mp, size_t rows, size_t n, const double *A,
                   size_t lda, size_t cap, gm_err *err)
{
    memset(mp, 0, sizeof *mp);
    mp->rows = rows, mp->n = n, mp->cap = cap;
    size_t rn = rows * n + 1, rc = rows * cap + 1;
    mp->Af = malloc(rn * sizeof *mp->Af);
    mp->At = malloc(rn * sizeof *mp->At);
    mp->rinv = malloc((rows + 1) * sizeof *mp->rinv);
    mp->n1 = calloc(rows + 1, sizeof *mp->n1);
    mp->n2 = calloc(rows + 1, sizeof *mp->n2);
    mp->Xf = malloc(rc * sizeof *mp->Xf);
    mp->hi = malloc(rc * sizeof *mp->hi);
    size_t ng = rows < GM_PS_GATHER ? rows : GM_PS_GATHER;
    mp->Xd = malloc((ng * cap + 1) * sizeof *mp->Xd);
    mp->Ag = malloc((ng * n + 1) * sizeof *mp->Ag);
    mp->cnt = malloc((rows + 1) * sizeof *mp->cnt);
    mp->yref = malloc((rows + 1) * sizeof *mp->yref);
    mp->ng = n < GM_PS_GROUPS ? n : GM_PS_GROUPS;
    mp->Sg = calloc(rows * mp->ng + 1, sizeof *mp->Sg);
    mp->Bg = malloc(rc * sizeof *mp->Bg);
    mp->dense = malloc((rows + 1) * sizeof *mp->dense);
    mp->thr = malloc((rows + 1) * sizeof *mp->thr);
    mp->Ah = malloc(rn * sizeof *mp->Ah);
    mp->Bs = malloc((2 * rows + 1) * sizeof *mp->Bs);
    mp->Afg = malloc(rn * sizeof *mp->Afg);
    mp->Sgg = malloc((rows * mp->ng + 1) * sizeof *mp->Sgg);
    mp->act = malloc((rows + 1) * sizeof *mp->act);
    if (!mp->Ah || !mp->Bs || !mp->Afg || !mp->Sgg || !mp->act ||
        !mp->Af || !mp->At || !mp->rinv || !mp->n1 || !mp->n2 || !mp->Xf ||
        !mp->hi || !mp->Xd || !mp->thr || !mp->Ag || !mp->cnt || !mp->yref ||
        !mp->Sg || !mp->Bg ||
        !mp->dense) {
        gm_ps_map_free(mp);
        return gm_err_set(err, GMSS_E_NOMEM,
                          "transient: cannot allocate the single-precision "
                          "output map (%zu x %zu)",
                          rows, n);
    }
    for (size_t i = 0; i < rows; i++) {
        double amax = 0.0;
        for (size_t j = 0; j < n; j++) {
            double a = fabs(A[i + lda * j]);
            amax = a > amax ? a : amax;
            mp->At[j + n * i] = A[i + lda * j];
        }
        double rho = amax > 0.0 ? pow2_scale(amax) : 1.0, s1 = 0.0, s2 = 0.0;
        for (size_t j = 0; j < n; j++) {
            double a = rho * A[i + lda * j];
            mp->Af[i + rows * j] = (float)a;
            mp->Sg[i + rows * (j * mp->ng / n)] += fabs(a);
            s1 += fabs(a);
            s2 += a * a;
        }
        mp->rinv[i] = 1.0 / rho;
        mp->n1[i] = s1;
        mp->n2[i] = sqrt(s2);
    }
    gm_ps_map_pairs(mp, NULL);
    return GMSS_OK;
}

void gm_ps_map_double(gm_ps_map *mp, int on)
{
    mp->dbl = on != 0;
}

void gm_ps_map_pairs(gm_ps_map *mp, const unsigned char *pair)
{
    size_t rows = mp->rows, n = mp->n;
    for (size_t i = 0; i < rows; i++) {
        const double *a = mp->At + n * i;
        for (size_t j = 0; j < n; j++) {
            if (pair && pair[j] && j + 1 < n) {
                mp->Ah[i + rows * j] = hypot(a[j], a[j + 1]);
                mp->Ah[i + rows * (j + 1)] = 0.0;
                j++;
            } else {
                mp->Ah[i + rows * j] = fabs(a[j]);
            }
        }
    }
}

void gm_ps_block_free(gm_ps_block *bl)
{
    free(bl->Wf);
    free(bl->sinv);
    free(bl->winf);
    free(bl->w2);
    free(bl->finf);
    free(bl->f2);
    free(bl->wref);
    free(bl->Mg);
    free(bl->pair);
    free(bl->mx);
    memset(bl, 0, sizeof *bl);
}

int gm_ps_block_init(gm_ps_block *bl, size_t n, size_t cap, gm_err *err)
{
    memset(bl, 0, sizeof *bl);
    bl->n = n, bl->cap = cap;
    bl->Wf = malloc((n * cap + 1) * sizeof *bl->Wf);
    bl->sinv = malloc((cap + 1) * sizeof *bl->sinv);
    bl->winf = malloc((cap + 1) * sizeof *bl->winf);
    bl->w2 = malloc((cap + 1) * sizeof *bl->w2);
    bl->finf = malloc((cap + 1) * sizeof *bl->finf);
    bl->f2 = malloc((cap + 1) * sizeof *bl->f2);
    bl->wref = malloc((n + 1) * sizeof *bl->wref);
    bl->ng = n < GM_PS_GROUPS ? n : GM_PS_GROUPS;
    bl->Mg = calloc(bl->ng * cap + 1, sizeof *bl->Mg);
    bl->mx = calloc(2 * n + 1, sizeof *bl->mx);
    if (!bl->mx || !bl->Wf || !bl->sinv || !bl->winf || !bl->w2 || !bl->finf ||
        !bl->f2 || !bl->wref || !bl->Mg) {
        gm_ps_block_free(bl);
        return gm_err_set(err, GMSS_E_NOMEM,
                          "transient: cannot allocate a single-precision "
                          "block (%zu x %zu)",
                          n, cap);
    }
    return GMSS_OK;
}

int gm_ps_block_pairs(gm_ps_block *bl, const unsigned char *pair,
                      gm_err *err)
{
    free(bl->pair);
    bl->pair = NULL;
    if (!pair)
        return GMSS_OK;
    bl->pair = malloc(bl->n + 1);
    if (!bl->pair)
        return gm_err_set(err, GMSS_E_NOMEM,
                          "transient: cannot allocate the column pairs (%zu)",
                          bl->n);
    memcpy(bl->pair, pair, bl->n);
    return GMSS_OK;
}

/* the row skip's column maxima: max_k |w_jk| and max_k |w_jk - w_ref,j|,
 * a marked pair as its modulus in its first column */
static void block_maxima(gm_ps_block *bl, const double *W, size_t ldw)
{
    size_t n = bl->n, nb = bl->nb;
    double *ma = bl->mx, *md = bl->mx + n;
    const double *wr = bl->wref;
    for (size_t j = 0; j < n; j++) {
        double a = 0.0, d = 0.0;
        if (bl->pair && bl->pair[j] && j + 1 < n) {
            /* squared moduli, one sqrt per column; hypot if they overflow */
            for (size_t k = 0; k < nb; k++) {
                const double *w = W + ldw * k + j;
                double p = w[0] - wr[j], q = w[1] - wr[j + 1],
                       h = w[0] * w[0] + w[1] * w[1], e = p * p + q * q;
                a = h > a ? h : a;
                d = e > d ? e : d;
            }
            if (isfinite(a) && isfinite(d) &&
                (a >= PS_SQ_MIN || a == 0.0)) {
                /* sqrt of the rounded sums: within 2 eps of the moduli
                 * (inside the skip margin) */
                a = sqrt(a), d = sqrt(d);
            } else { /* overflow or underflow of the squares */
                a = d = 0.0;
                for (size_t k = 0; k < nb; k++) {
                    const double *w = W + ldw * k + j;
                    double h = hypot(w[0], w[1]),
                           e = hypot(w[0] - wr[j], w[1] - wr[j + 1]);
                    a = h > a ? h : a;
                    d = e > d ? e : d;
                }
            }
            ma[j] = a, md[j] = d;
            ma[j + 1] = md[j + 1] = 0.0;
            j++;
            continue;
        }
        for (size_t k = 0; k < nb; k++) {
            double w = W[ldw * k + j], h = fabs(w), e = fabs(w - wr[j]);
            a = h > a ? h : a;
            d = e > d ? e : d;
        }
        ma[j] = a, md[j] = d;
    }
}

void gm_ps_block_set(gm_ps_block *bl, const double *W, size_t ldw,
                     size_t nb)
{
    size_t n = bl->n;
    bl->nb = nb;
    if (nb == 0)
        return;
    /* reference: the block's last sample (in a growing response the
     * peak's neighbourhood, so the differences there are small) */
    memcpy(bl->wref, W + ldw * (nb - 1), n * sizeof *bl->wref);
    block_maxima(bl, W, ldw);
    bl->W = W, bl->ldw = ldw, bl->conv = 0;
}

/* the single-precision differences and their norms, formed only when some
 * row of some map is not skipped */
static void block_convert(gm_ps_block *bl)
{
    size_t n = bl->n, nb = bl->nb, ldw = bl->ldw;
    const double *W = bl->W;
    bl->conv = 1;
    for (size_t k = 0; k < nb; k++) {
        const double *w = W + ldw * k;
        float *wf = bl->Wf + n * k;
        double dmax = 0.0, fmx = 0.0, fs2 = 0.0;
        for (size_t j = 0; j < n; j++) {
            double a = fabs(w[j] - bl->wref[j]), b = fabs(w[j]);
            dmax = a > dmax ? a : dmax;
            fmx = b > fmx ? b : fmx;
            fs2 += b * b;
        }
        bl->finf[k] = fmx;
        bl->f2[k] = sqrt(fs2);
        double *mg = bl->Mg + bl->ng * k;
        for (size_t g = 0; g < bl->ng; g++)
            mg[g] = 0.0;
        if (dmax == 0.0) { /* w_k = w_ref exactly: y = y_ref + d */
            memset(wf, 0, n * sizeof *wf);
            bl->sinv[k] = 0.0;
            bl->winf[k] = bl->w2[k] = 0.0;
            continue;
        }
        double sg = pow2_scale(dmax), s2 = 0.0;
        for (size_t j = 0; j < n; j++) {
            double a = sg * (w[j] - bl->wref[j]);
            size_t g = j * bl->ng / n;
            wf[j] = (float)a;
            s2 += a * a;
            mg[g] = fabs(a) > mg[g] ? fabs(a) : mg[g];
        }
        bl->sinv[k] = 1.0 / sg;
        bl->winf[k] = sg * dmax;
        bl->w2[k] = sqrt(s2);
    }
}

void gm_ps_peaks(gm_ps_map *mp, gm_ps_block *bl, const double *W,
                 size_t ldw, const double *D, size_t ldd, size_t k0,
                 double *peak, size_t *peak_k)
{
    size_t rows = mp->rows, n = mp->n, nb = bl->nb;
    if (rows == 0 || nb == 0)
        return;
    gm_lapack_int ir = (gm_lapack_int)rows, ib = (gm_lapack_int)nb,
                  in = (gm_lapack_int)n, one = 1;
    double dl1 = 1.0, dl0 = 0.0;
    /* y_ref = A w_ref in double */
    dgemv_("T", &in, &ir, &dl1, mp->At, &in, bl->wref, &one, &dl0, mp->yref,
           &one, 1);
    /* row skip: bound each row's largest |y| over the block (peakscreen.h,
     * GM_PS_SKIP_ROUNDINGS); only the rows that can reach their peak are
     * formed */
    {
        gm_lapack_int i2 = 2;
        dgemm_("N", "N", &ir, &i2, &in, &dl1, mp->Ah, &ir, bl->mx, &in, &dl0,
               mp->Bs, &ir, 1, 1);
    }
    double gs = GM_PS_SKIP_ROUNDINGS * (double)(n + 8) * DBL_EPSILON,
           us = (double)(n + 8) * DBL_MIN;
    size_t nact = 0;
    for (size_t i = 0; i < rows; i++) {
        double dm = 0.0;
        if (D)
            for (size_t k = 0; k < nb; k++) {
                double a = fabs(D[i + ldd * k]);
                dm = a > dm ? a : dm;
            }
        double b0 = mp->Bs[i], b1 = fabs(mp->yref[i]) + mp->Bs[i + rows];
        double bnd = (b0 < b1 ? b0 : b1) + dm,
               mar = gs * (b0 + b1 + dm) + us;
        if (bnd + mar < peak[i])
            continue;
        mp->act[nact++] = i;
    }
    mp->n_skipped += rows - nact;
    if (nact == 0)
        return;
    size_t ndense = 0, ncand = 0,
           dmax = (nb + GM_PS_FALLBACK_DIV - 1) / GM_PS_FALLBACK_DIV;
    if (mp->dbl) { /* the rows formed all in double */
        memcpy(mp->dense, mp->act, nact * sizeof *mp->dense);
        ndense = nact;
        mp->n_fallback += ndense;
        goto formed;
    }
    if (!bl->conv)
        block_convert(bl);
    /* the rows formed: gathered unless all of them */
    const float *Af = mp->Af;
    const double *Sg = mp->Sg;
    if (nact < rows) {
        for (size_t j = 0; j < n; j++) {
            const float *a = mp->Af + rows * j;
            float *g = mp->Afg + nact * j;
            for (size_t c = 0; c < nact; c++)
                g[c] = a[mp->act[c]];
        }
        for (size_t g = 0; g < mp->ng; g++)
            for (size_t c = 0; c < nact; c++)
                mp->Sgg[c + nact * g] = mp->Sg[mp->act[c] + rows * g];
        Af = mp->Afg;
        Sg = mp->Sgg;
    }
    gm_lapack_int ia = (gm_lapack_int)nact;
    float fone = 1.0f, fzero = 0.0f;
    sgemm_("N", "N", &ia, &ib, &in, &fone, Af, &ia, bl->Wf, &in, &fzero,
           mp->Xf, &ia, 1, 1);
    /* gamma_{n+2} with its margin, and the underflow term (scaled units) */
    double m2 = (double)(n + 2) * PS_U32;
    double gam = GM_PS_SAFETY * m2 / (1.0 - m2);
    double tiny = (double)(n + 2) * ldexp(1.0, -124);
    /* the grouped bound sum_g (sum_{j in g} |A_ij|) max_{j in g} |dw_jk|
     * (tighter than the norms when the differences differ by group) */
    {
        gm_lapack_int ig = (gm_lapack_int)mp->ng;
        dgemm_("N", "N", &ia, &ib, &ig, &dl1, Sg, &ia, bl->Mg, &ig, &dl0,
               mp->Bg, &ia, 1, 1);
    }
    /* the double-precision rounding of y_ref and of the recomputed value:
     * gamma_{n+2}(double) sum_j |A_ij| (|w_ref,j| + |w_kj|) */
    double gd = 2.0 * (double)(n + 2) * DBL_EPSILON;
    /* pass 1: screened values y~ = y_ref + fl32(A (w_k - w_ref)) + d, their
     * upper bounds, the largest lower bound of each row (row i = act[c],
     * its values at c + nact k) */
    for (size_t c = 0; c < nact; c++)
        mp->thr[mp->act[c]] = peak[mp->act[c]];
    for (size_t k = 0; k < nb; k++) {
        double sk = bl->sinv[k];
        for (size_t c = 0; c < nact; c++) {
            size_t i = mp->act[c];
            double d = D ? D[i + ldd * k] : 0.0, x = d, e = 0.0;
            if (mp->n1[i] != 0.0) {
                double ri = mp->rinv[i], s = ri * sk, xs = 0.0;
                double r1 = mp->n1[i] * bl->finf[nb - 1],
                       r2 = mp->n2[i] * bl->f2[nb - 1],
                       f1 = mp->n1[i] * bl->finf[k], f2 = mp->n2[i] * bl->f2[k];
                e = gd * ri * ((r1 < r2 ? r1 : r2) + (f1 < f2 ? f1 : f2));
                if (sk != 0.0) {
                    double b1 = mp->n1[i] * bl->winf[k],
                           b2 = mp->n2[i] * bl->w2[k],
                           b3 = mp->Bg[c + nact * k];
                    b1 = b1 < b2 ? b1 : b2;
                    /* b3 is itself a sum in double: (ng + 1) eps margin */
                    b3 *= 1.0 + (double)(mp->ng + 1) * DBL_EPSILON;
                    xs = (double)mp->Xf[c + nact * k] * s;
                    e += (gam * (b1 < b3 ? b1 : b3) + tiny) * s;
                }
                x = mp->yref[i] + xs + d;
                e += 4.0 * DBL_EPSILON *
                     (fabs(mp->yref[i]) + fabs(xs) + fabs(d));
            }
            double a = fabs(x);
            mp->hi[c + nact * k] = a + e;
            if (a - e > mp->thr[i])
                mp->thr[i] = a - e;
        }
    }
    /* candidates: the exact value can exceed both the peak so far and the
     * block's certain maximum; counted per row */
    for (size_t c = 0; c < nact; c++)
        mp->cnt[mp->act[c]] = 0;
    for (size_t k = 0; k < nb; k++)
        for (size_t c = 0; c < nact; c++) {
            size_t i = mp->act[c];
            double h = mp->hi[c + nact * k];
            mp->cnt[i] += h >= mp->thr[i] && h > peak[i];
        }
    for (size_t c = 0; c < nact; c++) {
        size_t i = mp->act[c];
        if (mp->cnt[i] > dmax)
            mp->dense[ndense++] = i;
        else
            ncand += mp->cnt[i];
    }
    /* rows with many candidates (a plateau, a slow growth, cancellation):
     * their block in double by dgemm, GM_PS_GATHER rows at a time */
    mp->n_fallback += ndense;
formed:
    for (size_t c0 = 0; c0 < ndense; c0 += GM_PS_GATHER) {
        size_t nd = ndense - c0 < GM_PS_GATHER ? ndense - c0 : GM_PS_GATHER;
        for (size_t c = 0; c < nd; c++)
            memcpy(mp->Ag + n * c, mp->At + n * mp->dense[c0 + c],
                   n * sizeof *mp->Ag);
        double done = 1.0, dzero = 0.0;
        gm_lapack_int id = (gm_lapack_int)nd, iw = (gm_lapack_int)ldw;
        dgemm_("T", "N", &id, &ib, &in, &done, mp->Ag, &in, W, &iw, &dzero,
               mp->Xd, &id, 1, 1);
        for (size_t k = 0; k < nb; k++)
            for (size_t c = 0; c < nd; c++) {
                size_t i = mp->dense[c0 + c];
                double a = mp->Xd[c + nd * k];
                if (D)
                    a += D[i + ldd * k];
                a = fabs(a);
                if (a > peak[i]) {
                    peak[i] = a;
                    if (peak_k)
                        peak_k[i] = k0 + k;
                }
            }
    }
    if (ncand == 0)
        return;
    mp->n_recomputed += ncand;
    for (size_t k = 0; k < nb; k++)
        for (size_t c = 0; c < nact; c++) {
            size_t i = mp->act[c];
            double h = mp->hi[c + nact * k];
            if (mp->cnt[i] > dmax ||
                !(h >= mp->thr[i] && h > peak[i]))
                continue;
            double a = ddot_(&in, mp->At + n * i, &one, W + ldw * k, &one);
            if (D)
                a += D[i + ldd * k];
            a = fabs(a);
            if (a > peak[i]) {
                peak[i] = a;
                if (peak_k)
                    peak_k[i] = k0 + k;
            }
        }
}
