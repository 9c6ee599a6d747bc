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
    if (!mp->Af || !mp->At || !mp->rinv || !mp->n1 || !mp->n2 || !mp->Xf ||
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
    return GMSS_OK;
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
    if (!bl->Wf || !bl->sinv || !bl->winf || !bl->w2 || !bl->finf ||
        !bl->f2 || !bl->wref || !bl->Mg) {
        gm_ps_block_free(bl);
        return gm_err_set(err, GMSS_E_NOMEM,
                          "transient: cannot allocate a single-precision "
                          "block (%zu x %zu)",
                          n, cap);
    }
    return GMSS_OK;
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

void gm_ps_peaks(gm_ps_map *mp, const gm_ps_block *bl, const double *W,
                 size_t ldw, const double *D, size_t ldd, size_t k0,
                 double *peak, size_t *peak_k)
{
    size_t rows = mp->rows, n = mp->n, nb = bl->nb;
    if (rows == 0 || nb == 0)
        return;
    gm_lapack_int ir = (gm_lapack_int)rows, ib = (gm_lapack_int)nb,
                  in = (gm_lapack_int)n, one = 1;
    float fone = 1.0f, fzero = 0.0f;
    sgemm_("N", "N", &ir, &ib, &in, &fone, mp->Af, &ir, bl->Wf, &in, &fzero,
           mp->Xf, &ir, 1, 1);
    /* gamma_{n+2} with its margin, and the underflow term (scaled units) */
    double m2 = (double)(n + 2) * PS_U32;
    double gam = GM_PS_SAFETY * m2 / (1.0 - m2);
    double tiny = (double)(n + 2) * ldexp(1.0, -124);
    /* the grouped bound sum_g (sum_{j in g} |A_ij|) max_{j in g} |dw_jk|
     * (tighter than the norms when the differences differ by group) */
    {
        double d1 = 1.0, d0 = 0.0;
        gm_lapack_int ig = (gm_lapack_int)mp->ng;
        dgemm_("N", "N", &ir, &ib, &ig, &d1, mp->Sg, &ir, bl->Mg, &ig, &d0,
               mp->Bg, &ir, 1, 1);
    }
    /* y_ref = A w_ref in double */
    double dl1 = 1.0, dl0 = 0.0;
    dgemv_("T", &in, &ir, &dl1, mp->At, &in, bl->wref, &one, &dl0, mp->yref,
           &one, 1);
    /* the double-precision rounding of y_ref and of the recomputed value:
     * gamma_{n+2}(double) sum_j |A_ij| (|w_ref,j| + |w_kj|) */
    double gd = 2.0 * (double)(n + 2) * DBL_EPSILON;
    /* pass 1: screened values y~ = y_ref + fl32(A (w_k - w_ref)) + d, their
     * upper bounds, the largest lower bound of each row */
    for (size_t i = 0; i < rows; i++)
        mp->thr[i] = peak[i];
    for (size_t k = 0; k < nb; k++) {
        double sk = bl->sinv[k];
        for (size_t i = 0; i < rows; i++) {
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
                           b3 = mp->Bg[i + rows * k];
                    b1 = b1 < b2 ? b1 : b2;
                    /* b3 is itself a sum in double: (ng + 1) eps margin */
                    b3 *= 1.0 + (double)(mp->ng + 1) * DBL_EPSILON;
                    xs = (double)mp->Xf[i + rows * k] * s;
                    e += (gam * (b1 < b3 ? b1 : b3) + tiny) * s;
                }
                x = mp->yref[i] + xs + d;
                e += 4.0 * DBL_EPSILON *
                     (fabs(mp->yref[i]) + fabs(xs) + fabs(d));
            }
            double a = fabs(x);
            mp->hi[i + rows * k] = a + e;
            if (a - e > mp->thr[i])
                mp->thr[i] = a - e;
        }
    }
    /* candidates: the exact value can exceed both the peak so far and the
     * block's certain maximum; counted per row */
    size_t ncand = 0, ndense = 0,
           dmax = (nb + GM_PS_FALLBACK_DIV - 1) / GM_PS_FALLBACK_DIV;
    for (size_t i = 0; i < rows; i++)
        mp->cnt[i] = 0;
    for (size_t k = 0; k < nb; k++)
        for (size_t i = 0; i < rows; i++) {
            double h = mp->hi[i + rows * k];
            mp->cnt[i] += h >= mp->thr[i] && h > peak[i];
        }
    for (size_t i = 0; i < rows; i++) {
        if (mp->cnt[i] > dmax)
            mp->dense[ndense++] = i;
        else
            ncand += mp->cnt[i];
    }
    /* rows with many candidates (a plateau, a slow growth, cancellation):
     * their block in double by dgemm, GM_PS_GATHER rows at a time */
    mp->n_fallback += ndense;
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
        for (size_t i = 0; i < rows; i++) {
            double h = mp->hi[i + rows * k];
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
