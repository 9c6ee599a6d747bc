/* srs.c — shock response spectra by the exact ramp-invariant recursion
 * (method.md §3; derivation and checks in doc/srs.md).
 *
 * Reading order:
 *   1. phi-functions of the 2x2 oscillator matrix -> the exact one-step
 *      state recursion x_{k+1} = Phi x_k + gam0 a_k + gam1 a_{k+1}
 *      (gm_srs_ramp_coef)
 *   2. the same recursion as a second-order digital filter per output
 *      (gm_srs_filter; Smallwood's filter for absolute acceleration)
 *   3. the hot loop: a tile of SRS_TILE filter "channels" (one channel = one
 *      frequency x one output series) run over a whole record, in three
 *      interchangeable kernels (portable scalar, AVX2+FMA, AVX-512) chosen at
 *      run time
 *   4. argument checks, gm_srs_batch / gm_srs, the helpers.
 */
#include "srs.h"

#include <math.h>
#include <string.h>

#ifdef _OPENMP
#include <omp.h>
#define SRS_PRAGMA(x) _Pragma(#x)
#define SRS_OMP_SIMD SRS_PRAGMA(omp simd)
#else
#define SRS_OMP_SIMD
#endif

#if defined(__x86_64__) && (defined(__GNUC__) || defined(__clang__))
#include <immintrin.h>
#define SRS_HAVE_X86 1
#else
#define SRS_HAVE_X86 0
#endif

/* 2 pi (M_PI is not ISO C). */
#define SRS_TWO_PI 6.283185307179586476925286766559

/* Channels per tile (capacity): one tile is processed over the whole record
 * with its state in registers.  A tile with at most SRS_HALF used channels
 * runs only its first half (section 3). */
#define SRS_TILE 32
#define SRS_HALF 16

/* A tile is normalised by b0 (section 3) when every |b0| is in
 * [SRS_NORM_MIN, 1 / SRS_NORM_MIN]: y / b0 then overflows only for peak
 * responses above ~1e208 (reported as overflow, like any non-finite peak). */
#define SRS_NORM_MIN 1e-100

/* |mu| below which the phi-functions are summed as Taylor series (no
 * cancellation); above it the closed forms lose at most a factor ~2. */
#define SRS_PHI_SERIES_RADIUS 1.0
/* Taylor terms: 1/(k+2)! < 1e-19 for k >= 20 when |mu| < 1. */
#define SRS_PHI_SERIES_TERMS 24

/* =====================================================================
 * 1. The exact one-step recursion.
 *
 * State x = (z, z'), x' = A x + b f(t), A = [0 1; -w^2 -2 xi w], b = (0, 1),
 * f = -u''.  Over one step, f is linear: f(t_k + s) = f_k (1 - s/h) +
 * f_{k+1} s/h.  Variation of constants gives exactly
 *     x_{k+1} = e^{Ah} x_k + h [phi1(Ah) - phi2(Ah)] b f_k + h phi2(Ah) b f_{k+1}
 * with phi_p(M) = sum_j M^j / (j+p)!  (phi1 = (e^M - I) M^-1,
 * phi2 = (e^M - I - M) M^-2).  For a 2x2 matrix with eigenvalues mu, conj(mu)
 * (mu = lambda h, lambda = -xi w + i w sqrt(1 - xi^2)), any such function is
 * F(Ah) = c0 I + c1 Ah with c1 = Im F(mu) / Im mu, c0 = Re F(mu) - c1 Re mu.
 * ===================================================================== */

typedef struct srs_cplx {
    double re, im;
} srs_cplx;

static srs_cplx srs_cmul(srs_cplx a, srs_cplx b)
{
    srs_cplx r = {a.re * b.re - a.im * b.im, a.re * b.im + a.im * b.re};
    return r;
}

static srs_cplx srs_cdiv(srs_cplx a, srs_cplx b)
{
    /* Smith's algorithm: no overflow for |b| large or small. */
    srs_cplx r;
    if (fabs(b.re) >= fabs(b.im)) {
        double t = b.im / b.re, d = b.re + b.im * t;
        r.re = (a.re + a.im * t) / d;
        r.im = (a.im - a.re * t) / d;
    } else {
        double t = b.re / b.im, d = b.re * t + b.im;
        r.re = (a.re * t + a.im) / d;
        r.im = (a.im * t - a.re) / d;
    }
    return r;
}

/* phi_p(mu) for p = 1, 2 (complex mu): series inside SRS_PHI_SERIES_RADIUS,
 * closed forms outside, with e^mu - 1 formed without cancellation. */
static srs_cplx srs_phi(srs_cplx mu, int p)
{
    if (hypot(mu.re, mu.im) < SRS_PHI_SERIES_RADIUS) {
        double fact = 1.0; /* (j+p)! */
        for (int i = 2; i <= p; i++)
            fact *= i;
        srs_cplx pw = {1.0, 0.0}, sum = {0.0, 0.0};
        for (int j = 0; j < SRS_PHI_SERIES_TERMS; j++) {
            sum.re += pw.re / fact;
            sum.im += pw.im / fact;
            pw = srs_cmul(pw, mu);
            fact *= (double)(j + 1 + p);
        }
        return sum;
    }
    /* e^mu - 1 = expm1(re) cos(im) - 2 sin^2(im/2) + i e^re sin(im) */
    double s2 = sin(0.5 * mu.im);
    srs_cplx em1 = {expm1(mu.re) * cos(mu.im) - 2.0 * s2 * s2,
                    exp(mu.re) * sin(mu.im)};
    srs_cplx phi1 = srs_cdiv(em1, mu);
    if (p == 1)
        return phi1;
    srs_cplx t = {phi1.re - 1.0, phi1.im};
    return srs_cdiv(t, mu);
}

static int srs_check_osc(double freq_hz, double dt, double xi, gm_err *e)
{
    if (!(isfinite(freq_hz) && freq_hz > 0))
        return gm_err_set(e, GMSS_E_ARG,
                          "srs: frequency %g Hz is not finite and > 0",
                          freq_hz);
    if (!(isfinite(dt) && dt > 0))
        return gm_err_set(e, GMSS_E_ARG,
                          "srs: time step dt = %g is not finite and > 0", dt);
    if (!(isfinite(xi) && xi >= 0 && xi < 1))
        return gm_err_set(e, GMSS_E_ARG,
                          "srs: damping ratio xi = %g is outside [0, 1) "
                          "(critically damped and overdamped oscillators are "
                          "not supported)",
                          xi);
    double w = SRS_TWO_PI * freq_hz;
    if (!isfinite(w * w) || !isfinite(w * dt))
        return gm_err_set(e, GMSS_E_ARG,
                          "srs: frequency %g Hz with dt = %g overflows",
                          freq_hz, dt);
    return GMSS_OK;
}

/* Phi, gam0, gam1 of the oscillator (arguments already checked). */
static void srs_ramp_coef(double freq_hz, double dt, double xi,
                          gm_srs_coef *c)
{
    double w = SRS_TWO_PI * freq_hz, h = dt;
    double wd = w * sqrt((1.0 - xi) * (1.0 + xi));
    srs_cplx mu = {-xi * w * h, wd * h};

    /* F = exp: c1 = e^{-xi w h} sin(wd h) / (wd h), c0 = Re e^mu - c1 Re mu */
    double E = exp(mu.re);
    double e_c1 = E * sin(mu.im) / mu.im;
    double e_c0 = E * cos(mu.im) - e_c1 * mu.re;
    /* Ah = h [0 1; -w^2 -2 xi w];  Phi = c0 I + c1 Ah */
    c->omega = w;
    c->xi = xi;
    c->dt = dt;
    c->phi[0] = e_c0;
    c->phi[1] = e_c1 * h;
    c->phi[2] = -e_c1 * h * w * w;
    c->phi[3] = e_c0 - e_c1 * h * 2.0 * xi * w;

    /* F(Ah) b = (c1 h, c0 - 2 xi w h c1) for b = (0, 1) */
    srs_cplx p1 = srs_phi(mu, 1), p2 = srs_phi(mu, 2);
    double p2_c1 = p2.im / mu.im, p2_c0 = p2.re - p2_c1 * mu.re;
    /* psi = phi1 - phi2 = sum_j M^j (j+1)/(j+2)!: leading term 1/2, no
     * cancellation in the difference of the coefficients */
    double ps_c1 = (p1.im - p2.im) / mu.im;
    double ps_c0 = (p1.re - p2.re) - ps_c1 * mu.re;
    double twoxiwh = 2.0 * xi * w * h;
    /* gam = -h F(Ah) b: the minus sign of f = -u'' folded in */
    c->gam0[0] = -h * (ps_c1 * h);
    c->gam0[1] = -h * (ps_c0 - twoxiwh * ps_c1);
    c->gam1[0] = -h * (p2_c1 * h);
    c->gam1[1] = -h * (p2_c0 - twoxiwh * p2_c1);
}

int gm_srs_ramp_coef(double freq_hz, double dt, double xi, gm_srs_coef *c,
                     gm_err *e)
{
    if (!c)
        return gm_err_set(e, GMSS_E_ARG, "srs: coefficient output is NULL");
    int st = srs_check_osc(freq_hz, dt, xi, e);
    if (st)
        return st;
    srs_ramp_coef(freq_hz, dt, xi, c);
    return GMSS_OK;
}

/* =====================================================================
 * 2. One output y = r . x as a second-order filter.
 *
 * Y(z)/U(z) = r (zI - Phi)^{-1} (gam1 z + gam0)
 *           = [z^2 r.gam1 + z (r.gam0 - r J gam1) - r J gam0] / (z^2 - tr z + det)
 * with J = adj(Phi) = [Phi22 -Phi12; -Phi21 Phi11].  tr = 2 e^{-xi w h}
 * cos(wd h), det = e^{-2 xi w h} are formed directly (not from the entries
 * of Phi, which would cancel for small w h).
 * ===================================================================== */

typedef struct srs_filt {
    double a1, a2;     /* y_k = a1 y_{k-1} + a2 y_{k-2} + ...  (a1 = tr, a2 = -det) */
    double b0, b1, b2; /* ... + b0 a_k + b1 a_{k-1} + b2 a_{k-2} */
    double r0g0;       /* r . gam0: y_1 = r0g0 a_0 + b0 a_1 from rest */
} srs_filt;

/* Output row r for a kind (w, xi of the oscillator). */
static void srs_out_row(int kind, double w, double xi, double r[2])
{
    switch (kind) {
    case GM_SRS_RELVEL:
        r[0] = 0.0, r[1] = 1.0;
        break;
    case GM_SRS_PSEUDO:
        r[0] = w * w, r[1] = 0.0;
        break;
    case GM_SRS_ABSACC: /* z'' + u'' = -(2 xi w z' + w^2 z) */
        r[0] = -w * w, r[1] = -2.0 * xi * w;
        break;
    default: /* GM_SRS_RELDISP */
        r[0] = 1.0, r[1] = 0.0;
        break;
    }
}

static void srs_make_filt(const gm_srs_coef *c, int kind, srs_filt *f)
{
    double r[2];
    srs_out_row(kind, c->omega, c->xi, r);
    const double *P = c->phi;
    double rJ0 = r[0] * P[3] - r[1] * P[2]; /* r J, J = adj(Phi) */
    double rJ1 = -r[0] * P[1] + r[1] * P[0];
    double xwh = c->xi * c->omega * c->dt;
    double wdh = c->omega * sqrt((1.0 - c->xi) * (1.0 + c->xi)) * c->dt;
    f->a1 = 2.0 * exp(-xwh) * cos(wdh);
    f->a2 = -exp(-2.0 * xwh);
    f->b0 = r[0] * c->gam1[0] + r[1] * c->gam1[1];
    f->r0g0 = r[0] * c->gam0[0] + r[1] * c->gam0[1];
    f->b1 = f->r0g0 - (rJ0 * c->gam1[0] + rJ1 * c->gam1[1]);
    f->b2 = -(rJ0 * c->gam0[0] + rJ1 * c->gam0[1]);
}

int gm_srs_filter(double freq_hz, double dt, double xi, int kind, double b[3],
                  double a[3], gm_err *e)
{
    if (!b || !a)
        return gm_err_set(e, GMSS_E_ARG, "srs: filter output is NULL");
    if (kind != GM_SRS_RELDISP && kind != GM_SRS_RELVEL &&
        kind != GM_SRS_PSEUDO && kind != GM_SRS_ABSACC)
        return gm_err_set(e, GMSS_E_ARG,
                          "srs: filter kind %d is not exactly one of "
                          "RELDISP, RELVEL, PSEUDO, ABSACC",
                          kind);
    int st = srs_check_osc(freq_hz, dt, xi, e);
    if (st)
        return st;
    gm_srs_coef c;
    srs_filt f;
    srs_ramp_coef(freq_hz, dt, xi, &c);
    srs_make_filt(&c, kind, &f);
    b[0] = f.b0, b[1] = f.b1, b[2] = f.b2;
    a[0] = 1.0, a[1] = -f.a1, a[2] = -f.a2;
    return GMSS_OK;
}

/* =====================================================================
 * 3. The hot loop.
 *
 * A tile holds SRS_TILE channels in structure-of-arrays form.  Its response
 * at k = 0 is 0 and at k = 1 is y1 (set up from rest); a kernel runs
 *     y_k = a1 y_{k-1} + a2 y_{k-2} + b0 a_k + b1 a_{k-1} + b2 a_{k-2}
 * for k = 2 .. ntot-1 (a_k = 0 for k >= nsamp: the padding) and keeps the
 * running peak of |y_k| and, on request, its sample index.  Per channel and
 * sample: 5 multiply-adds, 1 abs, 1 max.  Unused channels of the last tile
 * have zero coefficients.
 *
 * Normalised tiles: the peak of |y| is |b0| times the peak of |y / b0|, and
 * y / b0 obeys the same recursion with b0 = 1, b1 / b0, b2 / b0.  Then the
 * input term b0 a_k is a_k itself, the addend of the first multiply-add:
 *     f = b2' a_{k-2} + (b1' a_{k-1} + a_k),  y' = a1 y'_{k-1} + (a2 y'_{k-2} + f)
 * is 4 multiply-adds per channel-sample instead of 5.  A tile is normalised
 * when every channel's b0 is a safe divisor (srs_tile_setup); otherwise it
 * runs the 5-multiply-add form.
 *
 * Latency: y_k waits for y_{k-1} through one multiply-add (4 cycles), so a
 * kernel needs 4 cycles x 2 FMA/cycle / (multiply-adds per vector-step)
 * independent vectors to be throughput-bound: 2 AVX-512 vectors (16
 * channels) for the 5-multiply-add form, 4 (32 channels) for the normalised
 * one.  The AVX-512 kernel therefore runs a full normalised tile as 4
 * vectors and everything else as 16-channel halves of 2 vectors; AVX2 and
 * the scalar loop run 16-channel halves.
 * ===================================================================== */

typedef struct srs_tile {
    _Alignas(64) double a1[SRS_TILE];
    _Alignas(64) double a2[SRS_TILE];
    _Alignas(64) double b0[SRS_TILE];
    _Alignas(64) double b1[SRS_TILE];
    _Alignas(64) double b2[SRS_TILE];
    _Alignas(64) double y1[SRS_TILE];   /* in: response at k = 1 */
    _Alignas(64) double peak[SRS_TILE]; /* in: peak over k <= 1; out */
    _Alignas(64) double idx[SRS_TILE];  /* in/out: sample index of peak */
    _Alignas(64) double scale[SRS_TILE]; /* |b0| of a normalised tile, or 1 */
    int norm;                            /* b0 = 1 in every channel */
} srs_tile;

/* Loop k = 2 .. ntot-1 with the input sample a = a_k: two passes so the
 * record (k < nsamp) and the zero padding each run without a per-sample
 * test.  Used as  SRS_FOR_RECORD_THEN_PAD(k, a) { body }  (both loops close
 * with the body). */
#define SRS_FOR_RECORD_THEN_PAD(k, a)                                         \
    for (int pass_ = 0; pass_ < 2; pass_++)                                   \
        for (int64_t k = pass_ == 0 ? 2 : (nsamp > 2 ? nsamp : 2),            \
                     kend_ = pass_ == 0 ? (nsamp < ntot ? nsamp : ntot)       \
                                        : ntot;                               \
             k < kend_; k++)                                                  \
            for (double a = pass_ == 0 ? acc[k] : 0.0, once_ = 1.0;           \
                 once_ > 0.0; once_ = 0.0)

typedef void (*srs_kernel_fn)(const double *acc, int64_t nsamp, int64_t ntot,
                              srs_tile *t, int want_idx, int norm,
                              int width);

/* Portable scalar kernel (any C11 compiler; gcc/clang vectorise the inner
 * loop when OpenMP simd is on): channels h .. h + SRS_HALF - 1. */
static void srs_half_scalar(const double *acc, int64_t nsamp, int64_t ntot,
                            srs_tile *t, int h, int want_idx, int norm)
{
    double y0[SRS_HALF], y1[SRS_HALF], pk[SRS_HALF], ix[SRS_HALF];
    const double *A1 = t->a1 + h, *A2 = t->a2 + h, *B0 = t->b0 + h,
                 *B1 = t->b1 + h, *B2 = t->b2 + h;
    for (int j = 0; j < SRS_HALF; j++) {
        y0[j] = 0.0;
        y1[j] = t->y1[h + j];
        pk[j] = t->peak[h + j];
        ix[j] = t->idx[h + j];
    }
    double am2 = acc[0], am1 = nsamp > 1 ? acc[1] : 0.0;
    SRS_FOR_RECORD_THEN_PAD(k, a)
    {
        double kd = (double)k;
        SRS_OMP_SIMD
        for (int j = 0; j < SRS_HALF; j++) {
            double f = norm ? B2[j] * am2 + (B1[j] * am1 + a)
                            : B0[j] * a + B1[j] * am1 + B2[j] * am2;
            double y = A1[j] * y1[j] + (A2[j] * y0[j] + f);
            y0[j] = y1[j];
            y1[j] = y;
            double ay = fabs(y);
            if (ay > pk[j]) {
                pk[j] = ay;
                ix[j] = kd;
            }
        }
        am2 = am1;
        am1 = a;
    }
    for (int j = 0; j < SRS_HALF; j++) {
        t->peak[h + j] = pk[j];
        t->idx[h + j] = want_idx ? ix[j] : 0.0;
    }
}

static void srs_run_scalar(const double *acc, int64_t nsamp, int64_t ntot,
                           srs_tile *t, int want_idx, int norm, int width)
{
    for (int h = 0; h < width; h += SRS_HALF)
        srs_half_scalar(acc, nsamp, ntot, t, h, want_idx, norm);
}

#if SRS_HAVE_X86

/* The SIMD kernels keep every coefficient and state vector in a named local
 * (arrays of vectors indexed in a loop end up in memory at -O2), so one
 * channel-vector's step is a macro over its name suffix.  want_idx is a
 * compile-time constant in each instantiation (always_inline), so the
 * peak-index blend costs nothing when it is not asked for. */

/* AVX2 + FMA: 4 vectors of 4 channels (coefficients partly spill: AVX2 has
 * 16 registers; they are then FMA memory operands). */
#define SRS_T256 __attribute__((target("avx2,fma")))

#define SRS_LOAD256(v, o)                                                     \
    __m256d A1##v = _mm256_load_pd(t->a1 + (o)),                              \
            A2##v = _mm256_load_pd(t->a2 + (o)),                              \
            B0##v = _mm256_load_pd(t->b0 + (o)),                              \
            B1##v = _mm256_load_pd(t->b1 + (o)),                              \
            B2##v = _mm256_load_pd(t->b2 + (o)), Y0##v = _mm256_setzero_pd(), \
            Y1##v = _mm256_load_pd(t->y1 + (o)),                              \
            P##v = _mm256_load_pd(t->peak + (o)),                             \
            I##v = _mm256_load_pd(t->idx + (o))

#define SRS_STEP256(v)                                                        \
    do {                                                                      \
        __m256d f_ =                                                          \
            norm ? _mm256_fmadd_pd(B2##v, v2, _mm256_fmadd_pd(B1##v, v1, va)) \
                 : _mm256_fmadd_pd(B0##v, va,                                 \
                                   _mm256_fmadd_pd(B1##v, v1,                 \
                                                   _mm256_mul_pd(B2##v, v2)));\
        __m256d y_ = _mm256_fmadd_pd(A1##v, Y1##v,                            \
                                     _mm256_fmadd_pd(A2##v, Y0##v, f_));      \
        Y0##v = Y1##v;                                                        \
        Y1##v = y_;                                                           \
        __m256d ay_ = _mm256_and_pd(y_, absmask);                             \
        if (want_idx) {                                                       \
            __m256d m_ = _mm256_cmp_pd(ay_, P##v, _CMP_GT_OQ);                \
            P##v = _mm256_blendv_pd(P##v, ay_, m_);                           \
            I##v = _mm256_blendv_pd(I##v, kd, m_);                            \
        } else {                                                              \
            P##v = _mm256_max_pd(ay_, P##v);                                  \
        }                                                                     \
    } while (0)

#define SRS_STORE256(v, o)                                                    \
    do {                                                                      \
        _mm256_store_pd(t->peak + (o), P##v);                                 \
        _mm256_store_pd(t->idx + (o), I##v);                                  \
    } while (0)

static inline __attribute__((always_inline)) SRS_T256 void
srs_body_avx2(const double *acc, int64_t nsamp, int64_t ntot, srs_tile *t,
              const int h, const int want_idx, const int norm)
{
    SRS_LOAD256(a, h);
    SRS_LOAD256(b, h + 4);
    SRS_LOAD256(c, h + 8);
    SRS_LOAD256(d, h + 12);
    const __m256d absmask = _mm256_castsi256_pd(
        _mm256_set1_epi64x(0x7fffffffffffffffLL));
    __m256d v2 = _mm256_set1_pd(acc[0]),
            v1 = _mm256_set1_pd(nsamp > 1 ? acc[1] : 0.0);
    SRS_FOR_RECORD_THEN_PAD(k, a)
    {
        __m256d va = _mm256_set1_pd(a);
        __m256d kd = want_idx ? _mm256_set1_pd((double)k) : va;
        SRS_STEP256(a);
        SRS_STEP256(b);
        SRS_STEP256(c);
        SRS_STEP256(d);
        v2 = v1;
        v1 = va;
    }
    SRS_STORE256(a, h);
    SRS_STORE256(b, h + 4);
    SRS_STORE256(c, h + 8);
    SRS_STORE256(d, h + 12);
}

static SRS_T256 void srs_run_avx2(const double *acc, int64_t nsamp,
                                  int64_t ntot, srs_tile *t, int want_idx,
                                  int norm, int width)
{
    for (int h = 0; h < width; h += SRS_HALF) {
        if (want_idx && norm)
            srs_body_avx2(acc, nsamp, ntot, t, h, 1, 1);
        else if (want_idx)
            srs_body_avx2(acc, nsamp, ntot, t, h, 1, 0);
        else if (norm)
            srs_body_avx2(acc, nsamp, ntot, t, h, 0, 1);
        else
            srs_body_avx2(acc, nsamp, ntot, t, h, 0, 0);
    }
}

/* AVX-512F: 2 or 4 vectors of 8 channels; coefficients and state stay in
 * the 32 zmm registers (4 vectors with the peak index: 36 values, the
 * compiler keeps a few coefficients as FMA memory operands). */
#define SRS_T512 __attribute__((target("avx512f,avx512dq,fma")))

#define SRS_LOAD512(v, o)                                                     \
    __m512d A1##v = _mm512_load_pd(t->a1 + (o)),                              \
            A2##v = _mm512_load_pd(t->a2 + (o)),                              \
            B0##v = _mm512_load_pd(t->b0 + (o)),                              \
            B1##v = _mm512_load_pd(t->b1 + (o)),                              \
            B2##v = _mm512_load_pd(t->b2 + (o)), Y0##v = _mm512_setzero_pd(), \
            Y1##v = _mm512_load_pd(t->y1 + (o)),                              \
            P##v = _mm512_load_pd(t->peak + (o)),                             \
            I##v = _mm512_load_pd(t->idx + (o))

/* Running peak of |y| (and, with want_idx, the sample index kd of it). */
#define SRS_PEAK512(v, y)                                                     \
    do {                                                                      \
        if (want_idx) {                                                       \
            __m512d ay_ = _mm512_abs_pd(y);                                   \
            __mmask8 m_ = _mm512_cmp_pd_mask(ay_, P##v, _CMP_GT_OQ);          \
            P##v = _mm512_mask_blend_pd(m_, P##v, ay_);                       \
            I##v = _mm512_mask_blend_pd(m_, I##v, kd);                        \
        } else { /* VRANGEPD 0x0B: max(|P|, |y|), sign cleared: one op */     \
            P##v = _mm512_range_pd(P##v, y, 0x0B);                            \
        }                                                                     \
    } while (0)

#define SRS_STEP512(v)                                                        \
    do {                                                                      \
        __m512d f_ =                                                          \
            norm ? _mm512_fmadd_pd(B2##v, v2, _mm512_fmadd_pd(B1##v, v1, va)) \
                 : _mm512_fmadd_pd(B0##v, va,                                 \
                                   _mm512_fmadd_pd(B1##v, v1,                 \
                                                   _mm512_mul_pd(B2##v, v2)));\
        __m512d y_ = _mm512_fmadd_pd(A1##v, Y1##v,                            \
                                     _mm512_fmadd_pd(A2##v, Y0##v, f_));      \
        Y0##v = Y1##v;                                                        \
        Y1##v = y_;                                                           \
        SRS_PEAK512(v, y_);                                                   \
    } while (0)

#define SRS_STORE512(v, o)                                                    \
    do {                                                                      \
        _mm512_store_pd(t->peak + (o), P##v);                                 \
        _mm512_store_pd(t->idx + (o), I##v);                                  \
    } while (0)

static inline __attribute__((always_inline)) SRS_T512 void
srs_body_avx512(const double *acc, int64_t nsamp, int64_t ntot, srs_tile *t,
                const int h, const int want_idx, const int norm)
{
    SRS_LOAD512(a, h);
    SRS_LOAD512(b, h + 8);
    /* a_{k-2}, a_{k-1} stay broadcast: one broadcast per sample */
    __m512d v2 = _mm512_set1_pd(acc[0]),
            v1 = _mm512_set1_pd(nsamp > 1 ? acc[1] : 0.0);
    SRS_FOR_RECORD_THEN_PAD(k, a)
    {
        __m512d va = _mm512_set1_pd(a);
        __m512d kd = want_idx ? _mm512_set1_pd((double)k) : va;
        SRS_STEP512(a);
        SRS_STEP512(b);
        v2 = v1;
        v1 = va;
    }
    SRS_STORE512(a, h);
    SRS_STORE512(b, h + 8);
}

/* The full normalised tile: 4 vectors (section 3, latency). */
static inline __attribute__((always_inline)) SRS_T512 void
srs_body4_avx512(const double *acc, int64_t nsamp, int64_t ntot, srs_tile *t,
                 const int want_idx)
{
    const int norm = 1;
    SRS_LOAD512(a, 0);
    SRS_LOAD512(b, 8);
    SRS_LOAD512(c, 16);
    SRS_LOAD512(d, 24);
    __m512d v2 = _mm512_set1_pd(acc[0]),
            v1 = _mm512_set1_pd(nsamp > 1 ? acc[1] : 0.0);
    SRS_FOR_RECORD_THEN_PAD(k, a)
    {
        __m512d va = _mm512_set1_pd(a);
        __m512d kd = want_idx ? _mm512_set1_pd((double)k) : va;
        SRS_STEP512(a);
        SRS_STEP512(b);
        SRS_STEP512(c);
        SRS_STEP512(d);
        v2 = v1;
        v1 = va;
    }
    SRS_STORE512(a, 0);
    SRS_STORE512(b, 8);
    SRS_STORE512(c, 16);
    SRS_STORE512(d, 24);
}

static SRS_T512 void srs_run_avx512(const double *acc, int64_t nsamp,
                                    int64_t ntot, srs_tile *t, int want_idx,
                                    int norm, int width)
{
    if (norm && width == SRS_TILE) {
        if (want_idx)
            srs_body4_avx512(acc, nsamp, ntot, t, 1);
        else
            srs_body4_avx512(acc, nsamp, ntot, t, 0);
        return;
    }
    for (int h = 0; h < width; h += SRS_HALF) {
        if (want_idx && norm)
            srs_body_avx512(acc, nsamp, ntot, t, h, 1, 1);
        else if (want_idx)
            srs_body_avx512(acc, nsamp, ntot, t, h, 1, 0);
        else if (norm)
            srs_body_avx512(acc, nsamp, ntot, t, h, 0, 1);
        else
            srs_body_avx512(acc, nsamp, ntot, t, h, 0, 0);
    }
}

/* Last tiles of up to 4 signals at once (section 3, latency): when the
 * last tile uses at most SRS_QUARTER channels (one vector), a tile run
 * alone is 1 vector, latency-bound at the cost of a full tile.  Here
 * vector v holds channels 0 .. 7 of tile tv[v], driven by signal av[v]:
 * 4 independent vectors, throughput-bound like a full tile.  Normalised
 * tiles only (their coefficients are the same for every signal: they
 * depend on the frequencies, dt and xi). */
#define SRS_QUARTER 8

/* Coefficients once (the same in the 4 tiles), state per vector; the
 * input history is re-read from memory (a broadcast load) instead of kept
 * in registers, so that everything fits the 32 zmm registers. */
#define SRS_LOAD512T(v, tp)                                                   \
    __m512d Y0##v = _mm512_setzero_pd(), Y1##v = _mm512_load_pd((tp)->y1),    \
            P##v = _mm512_load_pd((tp)->peak), I##v = _mm512_load_pd((tp)->idx)

#define SRS_STEP512T(v, x0, x1, x2)                                           \
    do {                                                                      \
        __m512d f_ = _mm512_fmadd_pd(                                         \
            B2, _mm512_set1_pd(x2),                                           \
            _mm512_fmadd_pd(B1, _mm512_set1_pd(x1), _mm512_set1_pd(x0)));     \
        __m512d y_ = _mm512_fmadd_pd(A1, Y1##v,                               \
                                     _mm512_fmadd_pd(A2, Y0##v, f_));         \
        Y0##v = Y1##v;                                                        \
        Y1##v = y_;                                                           \
        SRS_PEAK512(v, y_);                                                   \
    } while (0)

#define SRS_STORE512T(v, tp)                                                  \
    do {                                                                      \
        _mm512_store_pd((tp)->peak, P##v);                                    \
        _mm512_store_pd((tp)->idx, I##v);                                     \
    } while (0)

/* a_k of signal v: the record, then the zero padding */
#define SRS_AT(v, k) ((k) < nsamp ? av[v][k] : 0.0)

static inline __attribute__((always_inline)) SRS_T512 void
srs_body4sig_avx512(const double *const av[4], int64_t nsamp, int64_t ntot,
                    srs_tile *const tv[4], const int want_idx)
{
    const __m512d A1 = _mm512_load_pd(tv[0]->a1),
                  A2 = _mm512_load_pd(tv[0]->a2),
                  B1 = _mm512_load_pd(tv[0]->b1),
                  B2 = _mm512_load_pd(tv[0]->b2);
    SRS_LOAD512T(0, tv[0]);
    SRS_LOAD512T(1, tv[1]);
    SRS_LOAD512T(2, tv[2]);
    SRS_LOAD512T(3, tv[3]);
    const double *a0 = av[0], *a1 = av[1], *a2 = av[2], *a3 = av[3];
    int64_t kr = nsamp < ntot ? nsamp : ntot;
    /* the record: k-1, k-2 < nsamp as well */
    for (int64_t k = 2; k < kr; k++) {
        /* keep the compiler from carrying the 8 input values of the last
         * two steps in registers (it spills them): re-read them, as
         * broadcast operands of the multiply-adds */
        __asm__ __volatile__("" ::: "memory");
        __m512d kd = _mm512_set1_pd((double)k);
        (void)kd;
        SRS_STEP512T(0, a0[k], a0[k - 1], a0[k - 2]);
        SRS_STEP512T(1, a1[k], a1[k - 1], a1[k - 2]);
        SRS_STEP512T(2, a2[k], a2[k - 1], a2[k - 2]);
        SRS_STEP512T(3, a3[k], a3[k - 1], a3[k - 2]);
    }
    /* the padding: its first two steps still see the record's end */
    for (int64_t k = kr > 2 ? kr : 2; k < ntot; k++) {
        __m512d kd = _mm512_set1_pd((double)k);
        (void)kd;
        SRS_STEP512T(0, 0.0, SRS_AT(0, k - 1), SRS_AT(0, k - 2));
        SRS_STEP512T(1, 0.0, SRS_AT(1, k - 1), SRS_AT(1, k - 2));
        SRS_STEP512T(2, 0.0, SRS_AT(2, k - 1), SRS_AT(2, k - 2));
        SRS_STEP512T(3, 0.0, SRS_AT(3, k - 1), SRS_AT(3, k - 2));
    }
    SRS_STORE512T(0, tv[0]);
    SRS_STORE512T(1, tv[1]);
    SRS_STORE512T(2, tv[2]);
    SRS_STORE512T(3, tv[3]);
}

static SRS_T512 void srs_run4sig_avx512(const double *const av[4],
                                        int64_t nsamp, int64_t ntot,
                                        srs_tile *const tv[4], int want_idx)
{
    if (want_idx)
        srs_body4sig_avx512(av, nsamp, ntot, tv, 1);
    else
        srs_body4sig_avx512(av, nsamp, ntot, tv, 0);
}
#endif /* SRS_HAVE_X86 */

static srs_kernel_fn srs_pick_kernel(int kinds)
{
#if SRS_HAVE_X86
    if (!(kinds & GM_SRS_SCALAR)) {
        if (__builtin_cpu_supports("avx512f")
            && __builtin_cpu_supports("avx512dq"))
            return srs_run_avx512;
        if (__builtin_cpu_supports("avx2") && __builtin_cpu_supports("fma"))
            return srs_run_avx2;
    }
#else
    (void)kinds;
#endif
    return srs_run_scalar;
}

/* =====================================================================
 * 4. Driver.
 * ===================================================================== */

/* Output series: 0 = relative displacement (RELDISP and PSEUDO share it),
 * 1 = absolute acceleration.  Channel c of nchan = nser * nfreq is series
 * ser[c / nfreq] at frequency c % nfreq. */
typedef struct srs_plan {
    const double *freq;
    int32_t nfreq;
    int nser;
    int ser_kind[2]; /* GM_SRS_RELDISP or GM_SRS_ABSACC */
    double dt, xi;
    int64_t nsamp, ntot;
    int64_t ntile;
    int want_idx;
    srs_kernel_fn kernel;
} srs_plan;

/* Fill tile `tile` for the signal acc: filter coefficients, the response at
 * k = 1 from rest (y_0 = 0), and the peak over k <= 1. */
static void srs_tile_setup(const srs_plan *pl, int64_t tile, const double *acc,
                           srs_tile *t)
{
    double a0 = acc[0], a1 = pl->nsamp > 1 ? acc[1] : 0.0;
    t->norm = 1;
    for (int j = 0; j < SRS_TILE; j++) {
        int64_t c = tile * SRS_TILE + j;
        t->a1[j] = t->a2[j] = t->b1[j] = t->b2[j] = 0.0;
        t->b0[j] = t->scale[j] = 1.0; /* unused channel: y = a_k, finite */
        t->y1[j] = t->peak[j] = t->idx[j] = 0.0;
        if (c >= (int64_t)pl->nser * pl->nfreq)
            continue;
        int s = (int)(c / pl->nfreq);
        int32_t fj = (int32_t)(c % pl->nfreq);
        gm_srs_coef cf;
        srs_filt f;
        srs_ramp_coef(pl->freq[fj], pl->dt, pl->xi, &cf);
        srs_make_filt(&cf, pl->ser_kind[s], &f);
        t->a1[j] = f.a1;
        t->a2[j] = f.a2;
        t->b0[j] = f.b0;
        t->b1[j] = f.b1;
        t->b2[j] = f.b2;
        if (pl->ntot > 1) {
            double y1 = f.r0g0 * a0 + f.b0 * a1;
            t->y1[j] = y1;
            if (fabs(y1) > 0.0) {
                t->peak[j] = fabs(y1);
                t->idx[j] = 1.0;
            }
        }
        /* b0 = r . gam1 is of order (w h)^2 h^2 .. h^2: a safe divisor
         * unless absurdly small or large */
        double ab0 = fabs(f.b0);
        if (!(ab0 >= SRS_NORM_MIN && ab0 <= 1.0 / SRS_NORM_MIN))
            t->norm = 0;
    }
    if (!t->norm)
        return;
    for (int j = 0; j < SRS_TILE; j++) {
        double b0 = t->b0[j];
        t->b0[j] = 1.0;
        t->b1[j] /= b0;
        t->b2[j] /= b0;
        t->y1[j] /= b0;
        t->peak[j] /= fabs(b0);
        t->scale[j] = fabs(b0);
    }
}

/* Scatter a finished tile into the outputs of signal sig. */
static void srs_tile_store(const srs_plan *pl, int64_t tile,
                           const srs_tile *t, int kinds, int64_t sig,
                           int64_t ldo, double *out_reldisp,
                           double *out_pseudo, double *out_absacc,
                           int64_t *out_peak_index)
{
    for (int j = 0; j < SRS_TILE; j++) {
        int64_t c = tile * SRS_TILE + j;
        if (c >= (int64_t)pl->nser * pl->nfreq)
            break;
        int s = (int)(c / pl->nfreq);
        int32_t fj = (int32_t)(c % pl->nfreq);
        int64_t o = sig * ldo + fj;
        double w = SRS_TWO_PI * pl->freq[fj];
        double peak = t->scale[j] * t->peak[j];
        if (pl->ser_kind[s] == GM_SRS_RELDISP) {
            if (kinds & GM_SRS_RELDISP)
                out_reldisp[o] = peak;
            if (kinds & GM_SRS_PSEUDO)
                out_pseudo[o] = w * w * peak; /* A = w^2 D */
        } else {
            out_absacc[o] = peak;
        }
        if (s == 0 && out_peak_index)
            out_peak_index[o] = (int64_t)t->idx[j];
    }
}

/* The last tiles of signals s0 .. s0+3 (fewer at the end: the missing
 * ones repeat signal s0 into a scratch tile that is not stored). */
static void srs_group(const srs_plan *pl, const double *acc, int64_t lda,
                      int64_t nsig, int64_t s0, int kinds, int64_t ldo,
                      double *out_reldisp, double *out_pseudo,
                      double *out_absacc, int64_t *out_peak_index)
{
    int64_t tile = pl->ntile - 1;
    srs_tile t[4];
    const double *av[4];
    srs_tile *tv[4];
    int n = nsig - s0 < 4 ? (int)(nsig - s0) : 4, norm = 1;
    for (int v = 0; v < 4; v++) {
        int64_t s = s0 + (v < n ? v : 0);
        av[v] = acc + s * lda;
        tv[v] = &t[v];
        srs_tile_setup(pl, tile, av[v], &t[v]);
        norm &= t[v].norm;
    }
#if SRS_HAVE_X86
    if (norm)
        srs_run4sig_avx512(av, pl->nsamp, pl->ntot, tv, pl->want_idx);
    else
#endif
        for (int v = 0; v < n; v++)
            pl->kernel(av[v], pl->nsamp, pl->ntot, &t[v], pl->want_idx,
                       t[v].norm, SRS_HALF);
    for (int v = 0; v < n; v++)
        srs_tile_store(pl, tile, &t[v], kinds, s0 + v, ldo, out_reldisp,
                       out_pseudo, out_absacc, out_peak_index);
}

/* First non-finite sample of one signal, or -1.  The simd sum of x*0 is NaN
 * exactly when some x is Inf or NaN. */
static int64_t srs_first_bad(const double *x, int64_t n)
{
    double s = 0.0;
#ifdef _OPENMP
    SRS_PRAGMA(omp simd reduction(+ : s))
#endif
    for (int64_t k = 0; k < n; k++)
        s += x[k] * 0.0;
    if (s == 0.0)
        return -1;
    for (int64_t k = 0; k < n; k++)
        if (!isfinite(x[k]))
            return k;
    return -1;
}

int gm_srs_batch(const double *acc, int64_t lda, int64_t nsig, int64_t nsamp,
                 double dt, int64_t npad, const double *freq_hz,
                 int32_t nfreq, double xi, int kinds, double *out_reldisp,
                 double *out_pseudo, double *out_absacc, int64_t ldo,
                 int64_t *out_peak_index, int32_t *out_nunder, int nthreads,
                 gm_err *e)
{
    /* ---- arguments ---- */
    const int known = GM_SRS_RELDISP | GM_SRS_PSEUDO | GM_SRS_ABSACC |
                      GM_SRS_SCALAR;
    const int spectra = GM_SRS_RELDISP | GM_SRS_PSEUDO | GM_SRS_ABSACC;
    if ((kinds & ~known) || !(kinds & spectra))
        return gm_err_set(e, GMSS_E_ARG,
                          "srs: kinds = %#x must request RELDISP, PSEUDO "
                          "and/or ABSACC and nothing else",
                          (unsigned)kinds);
    if ((kinds & GM_SRS_RELDISP) && !out_reldisp)
        return gm_err_set(e, GMSS_E_ARG,
                          "srs: RELDISP requested but out_reldisp is NULL");
    if ((kinds & GM_SRS_PSEUDO) && !out_pseudo)
        return gm_err_set(e, GMSS_E_ARG,
                          "srs: PSEUDO requested but out_pseudo is NULL");
    if ((kinds & GM_SRS_ABSACC) && !out_absacc)
        return gm_err_set(e, GMSS_E_ARG,
                          "srs: ABSACC requested but out_absacc is NULL");
    if (!acc)
        return gm_err_set(e, GMSS_E_ARG, "srs: acceleration array is NULL");
    if (nsig < 1)
        return gm_err_set(e, GMSS_E_ARG, "srs: nsig = %lld < 1",
                          (long long)nsig);
    if (nsamp < 1)
        return gm_err_set(e, GMSS_E_ARG, "srs: nsamp = %lld < 1",
                          (long long)nsamp);
    if (lda < nsamp)
        return gm_err_set(e, GMSS_E_ARG, "srs: lda = %lld < nsamp = %lld",
                          (long long)lda, (long long)nsamp);
    if (npad < 0)
        return gm_err_set(e, GMSS_E_ARG, "srs: npad = %lld < 0",
                          (long long)npad);
    if (nsamp > GM_SRS_MAX_SAMPLES || npad > GM_SRS_MAX_SAMPLES - nsamp)
        return gm_err_set(e, GMSS_E_LIMIT,
                          "srs: nsamp + npad = %lld + %lld exceeds %lld",
                          (long long)nsamp, (long long)npad,
                          (long long)GM_SRS_MAX_SAMPLES);
    if (nsig > 1 && lda > INT64_MAX / nsig)
        return gm_err_set(e, GMSS_E_LIMIT, "srs: nsig x lda overflows");
    if (!freq_hz || nfreq < 1)
        return gm_err_set(e, GMSS_E_ARG,
                          "srs: frequency list is NULL or nfreq = %d < 1",
                          (int)nfreq);
    if (ldo < nfreq)
        return gm_err_set(e, GMSS_E_ARG, "srs: ldo = %lld < nfreq = %d",
                          (long long)ldo, (int)nfreq);
    if (nsig > 1 && ldo > INT64_MAX / nsig)
        return gm_err_set(e, GMSS_E_LIMIT, "srs: nsig x ldo overflows");
    if (nthreads < 0)
        return gm_err_set(e, GMSS_E_ARG, "srs: nthreads = %d < 0", nthreads);
    int32_t nunder = 0;
    for (int32_t j = 0; j < nfreq; j++) {
        int st = srs_check_osc(freq_hz[j], dt, xi, e);
        if (st)
            return gm_err_prefix(e, "frequency %d: ", (int)j);
        /* w dt > 2 pi / ppc  <=>  f dt > 1 / ppc */
        if (freq_hz[j] * dt > 1.0 / GM_SRS_MIN_PPC)
            nunder++;
    }
    for (int64_t s = 0; s < nsig; s++) {
        int64_t k = srs_first_bad(acc + s * lda, nsamp);
        if (k >= 0)
            return gm_err_set(e, GMSS_E_ARG,
                              "srs: signal %lld, sample %lld is not finite "
                              "(%g)",
                              (long long)s, (long long)k, acc[s * lda + k]);
    }

    /* ---- plan ---- */
    srs_plan pl;
    pl.freq = freq_hz;
    pl.nfreq = nfreq;
    pl.nser = 0;
    if (kinds & (GM_SRS_RELDISP | GM_SRS_PSEUDO))
        pl.ser_kind[pl.nser++] = GM_SRS_RELDISP;
    if (kinds & GM_SRS_ABSACC)
        pl.ser_kind[pl.nser++] = GM_SRS_ABSACC;
    pl.dt = dt;
    pl.xi = xi;
    pl.nsamp = nsamp;
    pl.ntot = nsamp + npad;
    pl.ntile = ((int64_t)pl.nser * nfreq + SRS_TILE - 1) / SRS_TILE;
    pl.want_idx = out_peak_index != NULL;
    pl.kernel = srs_pick_kernel(kinds);

    /* ---- run: one work item = (signal, tile), or the last tiles of up to
     * 4 signals when they use at most one vector (srs_run4sig_avx512) ---- */
    int64_t last_used = (int64_t)pl.nser * nfreq - (pl.ntile - 1) * SRS_TILE;
    int grouped = 0;
#if SRS_HAVE_X86
    grouped = pl.kernel == srs_run_avx512 && last_used <= SRS_QUARTER &&
              nsig >= 2;
#endif
    int64_t nfull = grouped ? pl.ntile - 1 : pl.ntile;
    int64_t ngroup = grouped ? (nsig + 3) / 4 : 0;
    int64_t nitem = nsig * nfull + ngroup;
    int nt = 1;
#ifdef _OPENMP
    nt = nthreads == 0 ? omp_get_max_threads() : nthreads;
    if ((int64_t)nt > nitem)
        nt = (int)nitem;
    if (nt < 1)
        nt = 1;
#pragma omp parallel for schedule(dynamic, 1) num_threads(nt) if (nt > 1)
#else
    (void)nthreads;
#endif
    for (int64_t it = 0; it < nitem; it++) {
        if (it >= nsig * nfull) {
            srs_group(&pl, acc, lda, nsig, 4 * (it - nsig * nfull), kinds,
                      ldo, out_reldisp, out_pseudo, out_absacc,
                      out_peak_index);
            continue;
        }
        int64_t s = it / nfull, tile = it % nfull;
        const double *x = acc + s * lda;
        srs_tile t;
        srs_tile_setup(&pl, tile, x, &t);
        int64_t used = (int64_t)pl.nser * pl.nfreq - tile * SRS_TILE;
        pl.kernel(x, pl.nsamp, pl.ntot, &t, pl.want_idx, t.norm,
                  used > SRS_HALF ? SRS_TILE : SRS_HALF);
        srs_tile_store(&pl, tile, &t, kinds, s, ldo, out_reldisp, out_pseudo,
                       out_absacc, out_peak_index);
    }
    (void)nt;

    /* ---- outputs finite ---- */
    for (int64_t s = 0; s < nsig; s++)
        for (int32_t j = 0; j < nfreq; j++) {
            int64_t o = s * ldo + j;
            double v = (kinds & GM_SRS_RELDISP)  ? out_reldisp[o]
                       : (kinds & GM_SRS_PSEUDO) ? out_pseudo[o]
                                                 : out_absacc[o];
            double va = (kinds & GM_SRS_ABSACC) ? out_absacc[o] : 0.0;
            if (!isfinite(v) || !isfinite(va))
                return gm_err_set(e, GMSS_E_NUMERIC,
                                  "srs: signal %lld, frequency %g Hz: peak "
                                  "response overflows",
                                  (long long)s, freq_hz[j]);
        }
    if (out_nunder)
        *out_nunder = nunder;
    return GMSS_OK;
}

int gm_srs(const double *acc, int64_t nsamp, double dt, int64_t npad,
           const double *freq_hz, int32_t nfreq, double xi, int kinds,
           double *out_reldisp, double *out_pseudo, double *out_absacc,
           int64_t *out_peak_index, int32_t *out_nunder, gm_err *e)
{
    return gm_srs_batch(acc, nsamp, 1, nsamp, dt, npad, freq_hz, nfreq, xi,
                        kinds, out_reldisp, out_pseudo, out_absacc, nfreq,
                        out_peak_index, out_nunder, 1, e);
}

int64_t gm_srs_default_pad(double f_lowest_hz, double dt)
{
    if (!(isfinite(f_lowest_hz) && f_lowest_hz > 0 && isfinite(dt) &&
          dt > 0))
        return GMSS_E_ARG;
    double n = ceil(1.0 / (f_lowest_hz * dt));
    if (!(n <= (double)GM_SRS_MAX_SAMPLES))
        return GMSS_E_LIMIT;
    return n < 1.0 ? 1 : (int64_t)n;
}

int gm_srs_logspace(double f_lo, double f_hi, int32_t n, double *out,
                    gm_err *e)
{
    if (!out || n < 1)
        return gm_err_set(e, GMSS_E_ARG,
                          "srs: logspace output is NULL or n = %d < 1",
                          (int)n);
    if (!(isfinite(f_lo) && isfinite(f_hi) && f_lo > 0 && f_hi >= f_lo))
        return gm_err_set(e, GMSS_E_ARG,
                          "srs: logspace needs 0 < f_lo <= f_hi finite "
                          "(got %g, %g)",
                          f_lo, f_hi);
    if (n == 1) {
        if (f_lo != f_hi)
            return gm_err_set(e, GMSS_E_ARG,
                              "srs: logspace with n = 1 needs f_lo == f_hi "
                              "(got %g, %g)",
                              f_lo, f_hi);
        out[0] = f_lo;
        return GMSS_OK;
    }
    double l0 = log(f_lo), l1 = log(f_hi);
    for (int32_t i = 0; i < n; i++)
        out[i] = exp(l0 + (l1 - l0) * ((double)i / (double)(n - 1)));
    out[0] = f_lo;
    out[n - 1] = f_hi;
    return GMSS_OK;
}
