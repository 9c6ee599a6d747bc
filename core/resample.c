/* resample.c — not-a-knot cubic-spline upsampling (see resample.h).
 *
 * With uniform knots t_k = k h and m_k = h^2 S''(t_k) / 6, the spline on
 * [t_k, t_k+1] at t = t_k + s h is
 *     S = (1-s) y_k + s y_k+1 + ((1-s)^3 - (1-s)) m_k + (s^3 - s) m_k+1
 * and continuity of S' gives, for k = 1 .. n-2,
 *     m_k-1 + 4 m_k + m_k+1 = d_k = y_k+1 - 2 y_k + y_k-1.
 * Not-a-knot (S''' continuous at t_1 and t_n-2): m_0 = 2 m_1 - m_2 and
 * m_n-1 = 2 m_n-2 - m_n-3, which turn the first and last equations into
 * 6 m_1 = d_1 and 6 m_n-2 = d_n-2; the rest is the constant tridiagonal
 * system [1 4 1] in m_2 .. m_n-3, one factorisation for every signal
 * (Thomas, pivots >= 2 + sqrt 3: no growth).  h itself drops out.
 */
#include "resample.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "modeset.h" /* gm_calloc_array */

double gm_resample_err_bound(double w_h)
{
    double x2 = w_h * w_h;
    return 5.0 / 384.0 * x2 * x2;
}

int gm_resample_factor(double dt, double f_max_hz, double ppc, int32_t *r,
                       gm_err *e)
{
    if (!r || !(dt > 0) || !isfinite(dt) || !(f_max_hz > 0) ||
        !isfinite(f_max_hz) || !(ppc > 0) || !isfinite(ppc))
        return gm_err_set(e, GMSS_E_ARG, "resample: dt %g, f_max %g Hz, "
                          "samples per cycle %g must be positive and finite",
                          dt, f_max_hz, ppc);
    /* the few ulps of dt * f * ppc must not add a factor: 1e-9 slack */
    double need = ceil(dt * f_max_hz * ppc * (1 - 1e-9));
    if (need < 1)
        need = 1;
    if (need > GM_RESAMPLE_MAX_FACTOR)
        return gm_err_set(e, GMSS_E_LIMIT, "resample: %g samples per cycle "
                          "at %.6g Hz need dt %.6g s / %.0f, above the "
                          "largest factor %d: the history is too coarse for "
                          "that frequency (%.3g samples per cycle) to be "
                          "interpolated",
                          ppc, f_max_hz, dt, need, GM_RESAMPLE_MAX_FACTOR,
                          1 / (dt * f_max_hz));
    *r = (int32_t)need;
    return GMSS_OK;
}

int64_t gm_resample_length(int32_t nt, int32_t r)
{
    return nt < 1 || r < 1 ? 0 : ((int64_t)nt - 1) * r + 1;
}

int gm_resample_cubic(int32_t C, int32_t nt, const double *x, int32_t r,
                      double *out, gm_err *e)
{
    if (!x || !out || C < 1 || nt < 4 || r < 1)
        return gm_err_set(e, GMSS_E_ARG, "resample: %d signals of %d "
                          "samples by %d (at least 1 signal of 4 samples, "
                          "factor >= 1)", C, nt, r);
    int64_t n2 = gm_resample_length(nt, r);
    if ((int64_t)C * n2 > GM_RESAMPLE_MAX_VALUES)
        return gm_err_set(e, GMSS_E_LIMIT, "resample: %d signals x %lld "
                          "samples exceed %lld values",
                          C, (long long)n2,
                          (long long)GM_RESAMPLE_MAX_VALUES);
    size_t Cs = (size_t)C;
    for (int32_t k = 0; k < nt; k++)
        for (int32_t c = 0; c < C; c++)
            if (!isfinite(x[c + Cs * k]))
                return gm_err_set(e, GMSS_E_ARG, "resample: signal %d sample "
                                  "%d is %g", c + 1, k + 1, x[c + Cs * k]);
    if (r == 1) {
        memcpy(out, x, sizeof(double) * Cs * (size_t)nt);
        return GMSS_OK;
    }
    double *m = gm_calloc_array(Cs * (size_t)nt, sizeof(double));
    double *w = gm_calloc_array((size_t)nt, sizeof(double));
    double *cs = gm_calloc_array((size_t)r * 4, sizeof(double));
    if (!m || !w || !cs) {
        free(m);
        free(w);
        free(cs);
        return gm_err_set(e, GMSS_E_NOMEM, "resample: out of memory (%d x %d)",
                          C, nt);
    }
#define Y(c, k) x[(c) + Cs * (size_t)(k)]
#define M(c, k) m[(c) + Cs * (size_t)(k)]
    int32_t n = nt, lo = 2, hi = n - 3; /* unknowns m_lo .. m_hi */
    for (int32_t c = 0; c < C; c++) {
        M(c, 1) = (Y(c, 2) - 2 * Y(c, 1) + Y(c, 0)) / 6;
        M(c, n - 2) = (Y(c, n - 1) - 2 * Y(c, n - 2) + Y(c, n - 3)) / 6;
    }
    /* forward sweep: w_k = 1 / (4 - w_k-1), z_k into M */
    double wp = 0;
    for (int32_t k = lo; k <= hi; k++) {
        w[k] = 1 / (4 - wp);
        wp = w[k];
        for (int32_t c = 0; c < C; c++) {
            double d = Y(c, k + 1) - 2 * Y(c, k) + Y(c, k - 1);
            if (k == lo)
                d -= M(c, 1);
            else
                d -= M(c, k - 1);
            if (k == hi)
                d -= M(c, n - 2);
            M(c, k) = d * w[k];
        }
    }
    for (int32_t k = hi - 1; k >= lo; k--)
        for (int32_t c = 0; c < C; c++)
            M(c, k) -= w[k] * M(c, k + 1);
    for (int32_t c = 0; c < C; c++) {
        M(c, 0) = 2 * M(c, 1) - M(c, 2);
        M(c, n - 1) = 2 * M(c, n - 2) - M(c, n - 3);
    }
    /* weights of y_k, y_k+1, m_k, m_k+1 at s = j / r */
    for (int32_t j = 0; j < r; j++) {
        double s = (double)j / r, u = 1 - s;
        cs[4 * j] = u;
        cs[4 * j + 1] = s;
        cs[4 * j + 2] = u * u * u - u;
        cs[4 * j + 3] = s * s * s - s;
    }
    for (int32_t k = 0; k + 1 < n; k++)
        for (int32_t j = 0; j < r; j++) {
            const double *a = cs + 4 * j;
            double *o = out + Cs * ((size_t)k * r + j);
            if (j == 0) {
                memcpy(o, x + Cs * k, sizeof(double) * Cs);
                continue;
            }
            for (int32_t c = 0; c < C; c++)
                o[c] = a[0] * Y(c, k) + a[1] * Y(c, k + 1) + a[2] * M(c, k) +
                       a[3] * M(c, k + 1);
        }
    memcpy(out + Cs * (size_t)(n2 - 1), x + Cs * (size_t)(n - 1),
           sizeof(double) * Cs);
#undef Y
#undef M
    free(m);
    free(w);
    free(cs);
    return GMSS_OK;
}
