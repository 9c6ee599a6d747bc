/* test_srs.c — the SRS kernel (core/srs.c) against independent references:
 *
 *   1. coefficients: Phi against the textbook e^{At} formula, gam0/gam1
 *      against Gauss-Legendre quadrature of the convolution integral, the
 *      digital filters against Smallwood's absolute-acceleration and the
 *      ISO 18431-4 relative-displacement closed forms;
 *   2. sine dwell: exact transient + steady-state solution for a sine input,
 *      and the resonant steady-state amplitude A / (w^2 2 xi);
 *   3. piecewise-linear pulses (triangle, one-step-rise step): closed-form
 *      ramp superposition, at the sample instants (exact) and as the
 *      continuous peak (dense evaluation + golden-section maximisation);
 *   4. residual peak after the record caught by the padding;
 *   5. fine-step RK4 of the oscillator under random piecewise-linear input,
 *      xi in {0, 0.02, 0.05}, both SIMD and scalar kernels, batch + threads;
 *   6. relations (pseudo = w^2 D, xi = 0: absacc = pseudo), helpers, and
 *      bad input.
 */
#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "check.h"
#include "srs.h"

#define TWO_PI 6.283185307179586476925286766559
#define ALL_KINDS (GM_SRS_RELDISP | GM_SRS_PSEUDO | GM_SRS_ABSACC)

/* ---------------------------------------------------------------------
 * Closed forms
 * --------------------------------------------------------------------- */

/* Oscillator at rest at t = 0 under the unit ramp u''(t) = t (t >= 0):
 * z'' + 2 xi w z' + w^2 z = -t.  z_p = -t/w^2 + 2 xi/w^3 plus the decaying
 * homogeneous part fitted to z(0) = z'(0) = 0.  Zero for t <= 0. */
static void ramp_resp(double w, double xi, double t, double *z, double *v)
{
    if (t <= 0) {
        *z = *v = 0.0;
        return;
    }
    double sg = xi * w, wd = w * sqrt(1.0 - xi * xi);
    double c1 = -2.0 * xi / (w * w * w);
    double c2 = (1.0 / (w * w) + sg * c1) / wd;
    double ex = exp(-sg * t), co = cos(wd * t), si = sin(wd * t);
    *z = -t / (w * w) + 2.0 * xi / (w * w * w) + ex * (c1 * co + c2 * si);
    *v = -1.0 / (w * w) +
         ex * ((-sg * c1 + wd * c2) * co + (-sg * c2 - wd * c1) * si);
}

/* Piecewise-linear input given by kinks: slope changes s[i] at times tk[i]
 * (input = sum s_i (t - tk_i)_+).  Response by superposition. */
typedef struct pl_input {
    int n;
    double tk[8], s[8];
} pl_input;

static void pl_resp(const pl_input *in, double w, double xi, double t,
                    double *z, double *v)
{
    *z = *v = 0.0;
    for (int i = 0; i < in->n; i++) {
        double zi, vi;
        ramp_resp(w, xi, t - in->tk[i], &zi, &vi);
        *z += in->s[i] * zi;
        *v += in->s[i] * vi;
    }
}

static double pl_value(const pl_input *in, double t)
{
    double a = 0.0;
    for (int i = 0; i < in->n; i++)
        if (t > in->tk[i])
            a += in->s[i] * (t - in->tk[i]);
    return a;
}

/* Which response: 0 = |z|, 1 = |absacc| = |2 xi w z' + w^2 z| */
static double pl_abs(const pl_input *in, double w, double xi, double t,
                     int which)
{
    double z, v;
    pl_resp(in, w, xi, t, &z, &v);
    return which == 0 ? fabs(z) : fabs(2.0 * xi * w * v + w * w * z);
}

/* Continuous max of |response| on [0, tend]: dense grid (200 points per
 * period), then golden-section refinement inside each bracketing triple. */
static double pl_peak(const pl_input *in, double w, double xi, double tend,
                      int which)
{
    double h = TWO_PI / w / 200.0;
    int64_t n = (int64_t)ceil(tend / h);
    h = tend / (double)n;
    double best = 0.0;
    double fm = pl_abs(in, w, xi, 0.0, which), f0 = pl_abs(in, w, xi, h, which);
    for (int64_t i = 1; i <= n; i++) {
        double fp = i < n ? pl_abs(in, w, xi, (double)(i + 1) * h, which) : 0;
        if (f0 > best)
            best = f0;
        if (f0 >= fm && f0 >= fp) {
            double a = (double)(i - 1) * h, b = (double)(i + 1) * h;
            if (b > tend)
                b = tend;
            const double g = 0.6180339887498949;
            double x1 = b - g * (b - a), x2 = a + g * (b - a);
            double f1 = pl_abs(in, w, xi, x1, which),
                   f2 = pl_abs(in, w, xi, x2, which);
            for (int it = 0; it < 80 && b - a > 1e-15 * b; it++) {
                if (f1 > f2) {
                    b = x2, x2 = x1, f2 = f1;
                    x1 = b - g * (b - a);
                    f1 = pl_abs(in, w, xi, x1, which);
                } else {
                    a = x1, x1 = x2, f1 = f2;
                    x2 = a + g * (b - a);
                    f2 = pl_abs(in, w, xi, x2, which);
                }
            }
            if (f1 > best)
                best = f1;
            if (f2 > best)
                best = f2;
        }
        fm = f0;
        f0 = fp;
    }
    return best;
}

/* Max over the sample instants k h, k = 0..n-1, of the closed form. */
static double pl_sample_peak(const pl_input *in, double w, double xi,
                             double h, int64_t n, int which, int64_t *kmax)
{
    double best = 0.0;
    *kmax = 0;
    for (int64_t k = 0; k < n; k++) {
        double f = pl_abs(in, w, xi, (double)k * h, which);
        if (f > best)
            best = f, *kmax = k;
    }
    return best;
}

/* Exact response to u'' = A sin(W t) from rest (W != w when xi = 0). */
static void sine_resp(double A, double W, double w, double xi, double t,
                      double *z, double *v)
{
    /* particular: Im(Z e^{iWt}), Z = -A / (w^2 - W^2 + 2 i xi w W) */
    double dr = w * w - W * W, di = 2.0 * xi * w * W, dd = dr * dr + di * di;
    double Zr = -A * dr / dd, Zi = A * di / dd;
    double c = cos(W * t), s = sin(W * t);
    double zp = Zr * s + Zi * c, vp = W * (Zr * c - Zi * s);
    double sg = xi * w, wd = w * sqrt(1.0 - xi * xi);
    double C1 = -Zi, C2 = (-W * Zr + sg * C1) / wd; /* z(0) = z'(0) = 0 */
    double ex = exp(-sg * t), co = cos(wd * t), si = sin(wd * t);
    *z = zp + ex * (C1 * co + C2 * si);
    *v = vp + ex * ((-sg * C1 + wd * C2) * co + (-sg * C2 - wd * C1) * si);
}

/* ---------------------------------------------------------------------
 * Brute force: RK4 with m substeps per sample interval of the oscillator
 * under the piecewise-linear interpolant of acc (zeros after nsamp).
 * Returns peaks of |z| and |absacc| over k = 0..ntot-1 and the |z| history.
 * --------------------------------------------------------------------- */
static void rk4_peaks(const double *acc, int64_t nsamp, int64_t ntot,
                      double dt, double w, double xi, double *pz, double *pa,
                      double *zhist)
{
    double z = 0, v = 0;
    *pz = *pa = 0;
    zhist[0] = 0;
    int m = (int)ceil(w * dt / 0.004);
    if (m < 4)
        m = 4;
    double hs = dt / m;
    for (int64_t k = 0; k + 1 < ntot; k++) {
        double a0 = k < nsamp ? acc[k] : 0, a1 = k + 1 < nsamp ? acc[k + 1] : 0;
        for (int j = 0; j < m; j++) {
            double s0 = (double)j / m, sm = (j + 0.5) / m, s1 = (j + 1.0) / m;
            double u0 = a0 + (a1 - a0) * s0, um = a0 + (a1 - a0) * sm,
                   u1 = a0 + (a1 - a0) * s1;
#define RK_F(zz, vv, uu, dz, dv)                                              \
    do {                                                                      \
        dz = (vv);                                                            \
        dv = -2.0 * xi * w * (vv) - w * w * (zz) - (uu);                      \
    } while (0)
            double k1z, k1v, k2z, k2v, k3z, k3v, k4z, k4v;
            RK_F(z, v, u0, k1z, k1v);
            RK_F(z + 0.5 * hs * k1z, v + 0.5 * hs * k1v, um, k2z, k2v);
            RK_F(z + 0.5 * hs * k2z, v + 0.5 * hs * k2v, um, k3z, k3v);
            RK_F(z + hs * k3z, v + hs * k3v, u1, k4z, k4v);
#undef RK_F
            z += hs / 6.0 * (k1z + 2 * k2z + 2 * k3z + k4z);
            v += hs / 6.0 * (k1v + 2 * k2v + 2 * k3v + k4v);
        }
        zhist[k + 1] = fabs(z);
        if (fabs(z) > *pz)
            *pz = fabs(z);
        double aa = fabs(2.0 * xi * w * v + w * w * z);
        if (aa > *pa)
            *pa = aa;
    }
}

static uint64_t rng_state = 0x2545F4914F6CDD1DULL;
static double urand(void)
{
    rng_state ^= rng_state << 13;
    rng_state ^= rng_state >> 7;
    rng_state ^= rng_state << 17;
    return (double)(rng_state >> 11) * (1.0 / 9007199254740992.0);
}

/* ---------------------------------------------------------------------
 * 1. coefficients
 * --------------------------------------------------------------------- */
static void textbook_phi(double w, double xi, double t, double P[4])
{
    double sg = xi * w, wd = w * sqrt(1.0 - xi * xi);
    double E = exp(-sg * t), c = cos(wd * t), s = sin(wd * t);
    P[0] = E * (c + sg / wd * s);
    P[1] = E * s / wd;
    P[2] = -w * w * E * s / wd;
    P[3] = E * (c - sg / wd * s);
}

static void test_coefficients(void)
{
    static const double gl_x[5] = {-0.9061798459386640, -0.5384693101056831,
                                   0.0, 0.5384693101056831,
                                   0.9061798459386640};
    static const double gl_w[5] = {0.2369268850561891, 0.4786286704993665,
                                   0.5688888888888889, 0.4786286704993665,
                                   0.2369268850561891};
    const double whs[] = {1e-4, 3e-3, 0.05, 0.6, 1.3, 3.0, 7.0};
    const double xis[] = {0.0, 0.02, 0.05, 0.3, 0.9};
    double worst_phi = 0, worst_gam = 0;
    for (size_t a = 0; a < sizeof whs / sizeof whs[0]; a++)
        for (size_t b = 0; b < sizeof xis / sizeof xis[0]; b++) {
            double f = 7.3, w = TWO_PI * f, dt = whs[a] / w, xi = xis[b];
            gm_srs_coef c;
            gm_err e;
            if (gm_srs_ramp_coef(f, dt, xi, &c, &e) != GMSS_OK) {
                CHECK(0, "gm_srs_ramp_coef(wh=%g, xi=%g): %s", whs[a], xi,
                      e.msg);
                continue;
            }
            double P[4];
            textbook_phi(w, xi, dt, P);
            double scale = fabs(P[0]) + fabs(P[1]) * w + fabs(P[2]) / w +
                           fabs(P[3]);
            double err = fabs(c.phi[0] - P[0]) + fabs(c.phi[1] - P[1]) * w +
                         fabs(c.phi[2] - P[2]) / w + fabs(c.phi[3] - P[3]);
            if (err / scale > worst_phi)
                worst_phi = err / scale;
            /* gam0 = -int_0^h Phi(h-s) b (1 - s/h) ds,
             * gam1 = -int_0^h Phi(h-s) b (s/h) ds: composite 5-point
             * Gauss-Legendre, 64 panels */
            double g0[2] = {0, 0}, g1[2] = {0, 0};
            const int np = 64;
            for (int p = 0; p < np; p++)
                for (int q = 0; q < 5; q++) {
                    double s = dt * (p + 0.5 * (gl_x[q] + 1.0)) / np;
                    double wq = gl_w[q] * 0.5 * dt / np;
                    double Q[4];
                    textbook_phi(w, xi, dt - s, Q);
                    double l0 = 1.0 - s / dt, l1 = s / dt;
                    g0[0] -= wq * Q[1] * l0, g0[1] -= wq * Q[3] * l0;
                    g1[0] -= wq * Q[1] * l1, g1[1] -= wq * Q[3] * l1;
                }
            double eg = 0;
            eg = fmax(eg, fabs(c.gam0[0] - g0[0]) / fabs(g0[0]));
            eg = fmax(eg, fabs(c.gam1[0] - g1[0]) / fabs(g1[0]));
            double vs = fmax(fabs(g0[1]), fabs(g1[1]));
            eg = fmax(eg, fabs(c.gam0[1] - g0[1]) / vs);
            eg = fmax(eg, fabs(c.gam1[1] - g1[1]) / vs);
            if (eg > worst_gam)
                worst_gam = eg;
        }
    CHECK(worst_phi < 1e-13,
          "Phi = textbook e^{A h} for w h in [1e-4, 7], xi in [0, 0.9] "
          "(worst scaled error %.2e)",
          worst_phi);
    CHECK(worst_gam < 1e-12,
          "ramp forcing terms = Gauss-Legendre convolution integral "
          "(worst relative error %.2e)",
          worst_gam);

    /* Smallwood's absacc filter (Shock & Vibration Bull. 51, 1981) and the
     * ISO 18431-4 relative-displacement filter, in their published closed
     * forms (these cancel for small w h: compared where they are good). */
    double worst_sw = 0, worst_iso = 0, worst_den = 0;
    const double whs2[] = {0.05, 0.2, 0.7, 1.5, 2.5};
    const double xis2[] = {0.0, 0.02, 0.05, 0.2};
    for (size_t a = 0; a < sizeof whs2 / sizeof whs2[0]; a++)
        for (size_t q = 0; q < sizeof xis2 / sizeof xis2[0]; q++) {
            double f = 31.0, w = TWO_PI * f, dt = whs2[a] / w, xi = xis2[q];
            double sqz = sqrt(1 - xi * xi), E = exp(-xi * w * dt),
                   B = w * sqz * dt, C = E * cos(B), S = E * sin(B),
                   Sb = S / B;
            double sw[3] = {1 - Sb, 2 * (Sb - C), E * E - Sb};
            double b[3], den[3];
            gm_err e;
            CHECK(gm_srs_filter(f, dt, xi, GM_SRS_ABSACC, b, den, &e) == 0,
                  "gm_srs_filter ABSACC");
            double sc = fabs(sw[0]) + fabs(sw[1]) + fabs(sw[2]);
            for (int i = 0; i < 3; i++)
                worst_sw = fmax(worst_sw, fabs(b[i] - sw[i]) / sc);
            worst_den = fmax(worst_den, fabs(den[0] - 1) +
                                            fabs(den[1] + 2 * C) +
                                            fabs(den[2] - E * E));
            if (xi > 0) {
                double Q = 1 / (2 * xi), fq = dt * w * w * w,
                       qq = (2 * xi * xi - 1) / sqz;
                double iso[3] = {
                    ((1 - C) / Q - qq * S - w * dt) / fq,
                    (2 * C * w * dt - (1 - E * E) / Q + 2 * qq * S) / fq,
                    (-E * E * (w * dt + 1 / Q) + C / Q - qq * S) / fq};
                CHECK(gm_srs_filter(f, dt, xi, GM_SRS_RELDISP, b, den, &e) ==
                          0,
                      "gm_srs_filter RELDISP");
                sc = fabs(iso[0]) + fabs(iso[1]) + fabs(iso[2]);
                for (int i = 0; i < 3; i++)
                    worst_iso = fmax(worst_iso, fabs(b[i] - iso[i]) / sc);
            }
        }
    CHECK(worst_sw < 1e-11,
          "ABSACC filter = Smallwood ramp-invariant coefficients (worst "
          "%.2e)",
          worst_sw);
    CHECK(worst_den < 1e-14, "filter denominator = [1, -2E cos, E^2]");
    CHECK(worst_iso < 1e-9,
          "RELDISP filter = ISO 18431-4 coefficients (worst %.2e)", worst_iso);

    /* DC gains: a constant input gives z = -a/w^2 and absacc = a */
    {
        double f = 3.0, dt = 1e-3, w = TWO_PI * f, b[3], den[3];
        gm_err e;
        gm_srs_filter(f, dt, 0.05, GM_SRS_RELDISP, b, den, &e);
        CHECK_REL((b[0] + b[1] + b[2]) / (den[0] + den[1] + den[2]),
                  -1 / (w * w), 1e-9, "RELDISP filter static gain -1/w^2");
        gm_srs_filter(f, dt, 0.05, GM_SRS_ABSACC, b, den, &e);
        CHECK_REL((b[0] + b[1] + b[2]) / (den[0] + den[1] + den[2]), 1.0,
                  1e-9, "ABSACC filter static gain 1");
        gm_srs_filter(f, dt, 0.05, GM_SRS_RELVEL, b, den, &e);
        CHECK_ABS((b[0] + b[1] + b[2]) / (den[0] + den[1] + den[2]) * w, 0.0,
                  1e-9, "RELVEL filter static gain 0");
    }
}

/* ---------------------------------------------------------------------
 * 2. sine dwell
 * --------------------------------------------------------------------- */
static void test_sine_dwell(void)
{
    const double A = 3.0, f0 = 20.0, W = TWO_PI * f0;
    const double dt = 1.0 / (f0 * 4000.0); /* interpolation error ~2e-7 */
    const int64_t n = 32000;                /* 8 input cycles */
    double *acc = malloc((size_t)n * sizeof *acc);
    for (int64_t k = 0; k < n; k++)
        acc[k] = A * sin(W * (double)k * dt);
    const double fr[] = {6.0, 11.0, 17.0, 26.0, 45.0};
    const int nf = 5;
    const double xis[] = {0.0, 0.02, 0.05};
    for (int q = 0; q < 3; q++) {
        double D[5], PA[5], AA[5];
        int64_t idx[5];
        gm_err e;
        int st = gm_srs(acc, n, dt, 0, fr, nf, xis[q], ALL_KINDS, D, PA, AA,
                        idx, NULL, &e);
        CHECK(st == GMSS_OK, "gm_srs sine dwell xi=%g", xis[q]);
        for (int j = 0; j < nf; j++) {
            double w = TWO_PI * fr[j], bz = 0, ba = 0;
            for (int64_t k = 0; k < n; k++) {
                double z, v;
                sine_resp(A, W, w, xis[q], (double)k * dt, &z, &v);
                bz = fmax(bz, fabs(z));
                ba = fmax(ba, fabs(2 * xis[q] * w * v + w * w * z));
            }
            CHECK_REL(D[j], bz, 1e-6,
                      "sine %g Hz -> %g Hz osc, xi=%g: D = exact transient + "
                      "steady-state peak",
                      f0, fr[j], xis[q]);
            CHECK_REL(AA[j], ba, 1e-6, "  absacc = exact peak");
            CHECK_REL(PA[j], w * w * D[j], 1e-15, "  pseudo = w^2 D");
        }
    }
    free(acc);

    /* resonance from rest, xi = 0.05: the envelope grows to the steady-state
     * amplitude |H| = A / (w^2 2 xi); after 19 decay times it is there to
     * ~1e-8 */
    {
        const double xi = 0.05, w = W;
        int64_t nr = (int64_t)ceil(19.0 / (xi * w) / dt);
        double *x = malloc((size_t)nr * sizeof *x);
        for (int64_t k = 0; k < nr; k++)
            x[k] = A * sin(W * (double)k * dt);
        double D, H = A / (w * w * 2 * xi);
        gm_err e;
        int st = gm_srs(x, nr, dt, 0, &f0, 1, xi, GM_SRS_RELDISP, &D, NULL,
                        NULL, NULL, NULL, &e);
        CHECK(st == GMSS_OK, "gm_srs resonant dwell");
        CHECK_REL(D, H, 1e-6,
                  "resonant sine dwell: D = |H| = A/(w^2 sqrt((1-r^2)^2 + "
                  "(2 xi r)^2)) at r = 1");
        free(x);
    }
}

/* ---------------------------------------------------------------------
 * 3./4. piecewise-linear pulses
 * --------------------------------------------------------------------- */
static void sample_pl(const pl_input *in, double dt, int64_t n, double *acc)
{
    for (int64_t k = 0; k < n; k++)
        acc[k] = pl_value(in, (double)k * dt);
}

static void test_pulses(void)
{
    /* triangle: rise to A over t1, fall to 0 at t2; and a one-step-rise
     * step to A */
    const double A = 9.81;
    const double fr[] = {2.0, 5.0, 13.0, 40.0};
    const int nf = 4;
    for (int shape = 0; shape < 2; shape++) {
        for (int q = 0; q < 2; q++) {
            double xi = q == 0 ? 0.0 : 0.05;
            for (int grid = 0; grid < 2; grid++) {
                /* grid 0: coarse dt, compare at the samples (the recursion
                 * is exact there); grid 1: fine dt, compare with the
                 * continuous peak */
                double dt = grid == 0 ? 2e-3 : 2.5e-6;
                double tend = 0.6;
                int64_t n = (int64_t)llround(tend / dt) + 1;
                pl_input in;
                if (shape == 0) {
                    double t1 = 40 * 2e-3, t2 = 70 * 2e-3;
                    in.n = 3;
                    in.tk[0] = 0, in.s[0] = A / t1;
                    in.tk[1] = t1, in.s[1] = -A / t1 - A / (t2 - t1);
                    in.tk[2] = t2, in.s[2] = A / (t2 - t1);
                } else {
                    in.n = 2;
                    in.tk[0] = 0, in.s[0] = A / dt;
                    in.tk[1] = dt, in.s[1] = -A / dt;
                }
                if (grid == 1 && shape == 1)
                    continue; /* the step's rise time is dt itself */
                double *acc = malloc((size_t)n * sizeof *acc);
                sample_pl(&in, dt, n, acc);
                double D[4], AA[4];
                int64_t idx[4];
                gm_err e;
                int st = gm_srs(acc, n, dt, 0, fr, nf, xi,
                                GM_SRS_RELDISP | GM_SRS_ABSACC, D, NULL, AA,
                                idx, NULL, &e);
                CHECK(st == GMSS_OK, "gm_srs pulse");
                for (int j = 0; j < nf; j++) {
                    double w = TWO_PI * fr[j];
                    const char *nm = shape == 0 ? "triangle" : "step";
                    if (grid == 0) {
                        int64_t kz, ka;
                        double rz = pl_sample_peak(&in, w, xi, dt, n, 0, &kz);
                        double ra = pl_sample_peak(&in, w, xi, dt, n, 1, &ka);
                        CHECK_REL(D[j], rz, 1e-9,
                                  "%s, %g Hz, xi=%g: D = closed form at the "
                                  "samples",
                                  nm, fr[j], xi);
                        CHECK_REL(AA[j], ra, 1e-9, "  absacc likewise");
                        /* undamped peaks recur: ties make the index
                         * ambiguous, so check the value there */
                        CHECK(idx[j] >= 0 && idx[j] < n &&
                                  pl_abs(&in, w, xi, (double)idx[j] * dt, 0) >=
                                      rz * (1 - 1e-9) &&
                                  (xi == 0 || idx[j] == kz),
                              "  peak index %lld (closed form: %lld)",
                              (long long)idx[j], (long long)kz);
                    } else {
                        double rz = pl_peak(&in, w, xi, tend, 0);
                        double ra = pl_peak(&in, w, xi, tend, 1);
                        CHECK_REL(D[j], rz, 1e-6,
                                  "%s, %g Hz, xi=%g, fine dt: D = continuous "
                                  "closed-form peak",
                                  nm, fr[j], xi);
                        CHECK_REL(AA[j], ra, 1e-6, "  absacc likewise");
                    }
                }
                free(acc);
            }
        }
    }
}

static void test_residual_pad(void)
{
    /* a short triangle (0.1 period) ending with the record: the peak comes
     * after the record ends, in free vibration */
    const double f = 10.0, w = TWO_PI * f, xi = 0.02, dt = 2e-6, A = 5.0;
    const int64_t n1 = 5000, n = 2 * n1 + 1; /* rise 0.01 s, fall 0.01 s */
    pl_input in;
    double t1 = n1 * dt, t2 = 2 * n1 * dt;
    in.n = 3;
    in.tk[0] = 0, in.s[0] = A / t1;
    in.tk[1] = t1, in.s[1] = -2 * A / t1;
    in.tk[2] = t2, in.s[2] = A / t1;
    double *acc = malloc((size_t)n * sizeof *acc);
    sample_pl(&in, dt, n, acc);
    int64_t pad = gm_srs_default_pad(f, dt);
    CHECK(pad == (int64_t)ceil(1.0 / (f * dt)), "default pad = one period "
          "(%lld samples)", (long long)pad);
    double D0, D1, A1;
    int64_t i0, i1;
    gm_err e;
    gm_srs(acc, n, dt, 0, &f, 1, xi, GM_SRS_RELDISP, &D0, NULL, NULL, &i0,
           NULL, &e);
    int st = gm_srs(acc, n, dt, pad, &f, 1, xi, GM_SRS_RELDISP | GM_SRS_ABSACC,
                    &D1, NULL, &A1, &i1, NULL, &e);
    CHECK(st == GMSS_OK, "gm_srs with padding");
    double ref = pl_peak(&in, w, xi, t2 + 1.0 / f, 0);
    double refa = pl_peak(&in, w, xi, t2 + 1.0 / f, 1);
    double during = pl_peak(&in, w, xi, t2, 0);
    CHECK(ref > 1.5 * during,
          "case really has its peak after the record (%.4g vs %.4g)", ref,
          during);
    CHECK_REL(D0, during, 1e-6, "no padding: D = peak during the record");
    CHECK_REL(D1, ref, 1e-6, "one period of padding catches the residual "
              "peak");
    CHECK_REL(A1, refa, 1e-6, "  absacc residual peak");
    CHECK(i1 >= n && i1 < n + pad, "peak index %lld is in the padding "
          "[%lld, %lld)", (long long)i1, (long long)n, (long long)(n + pad));
    free(acc);
}

/* ---------------------------------------------------------------------
 * 5. RK4 brute force, random piecewise-linear input
 * --------------------------------------------------------------------- */
static void test_rk4(void)
{
    const int64_t nsamp = 300, npad = 60, ntot = nsamp + npad;
    const double dt = 0.01;
    const int nsig = 3;
    const int64_t lda = nsamp + 5, ldo = 41;
    const int32_t nf = 37; /* not a multiple of the tile */
    double fr[37];
    gm_err e;
    CHECK(gm_srs_logspace(0.5, 30.0, nf, fr, &e) == 0, "logspace");
    int32_t nunder_ref = 0;
    for (int j = 0; j < nf; j++)
        nunder_ref += TWO_PI * fr[j] * dt > TWO_PI / 10;
    double *acc = calloc((size_t)(nsig * lda), sizeof *acc);
    for (int s = 0; s < nsig; s++)
        for (int64_t k = 0; k < nsamp; k++)
            acc[s * lda + k] = (urand() - 0.5) * (s + 1) + (k == 0 ? 0.7 : 0);
    double *zh = malloc((size_t)ntot * sizeof *zh);
    double *rz = malloc((size_t)(nsig * nf) * sizeof *rz);
    double *ra = malloc((size_t)(nsig * nf) * sizeof *ra);
    double *zhs = malloc((size_t)(nsig * nf * ntot) * sizeof *zhs);
    const double xis[] = {0.0, 0.02, 0.05};
    for (int q = 0; q < 3; q++) {
        double xi = xis[q];
        for (int s = 0; s < nsig; s++)
            for (int j = 0; j < nf; j++) {
                rk4_peaks(acc + s * lda, nsamp, ntot, dt, TWO_PI * fr[j], xi,
                          &rz[s * nf + j], &ra[s * nf + j], zh);
                memcpy(zhs + (s * nf + j) * ntot, zh,
                       (size_t)ntot * sizeof *zh);
            }
        for (int path = 0; path < 2; path++) {
            int kinds = ALL_KINDS | (path ? GM_SRS_SCALAR : 0);
            const char *pn = path ? "scalar" : "simd";
            for (int nt = 0; nt <= 2; nt++) {
                double D[3 * 41], PA[3 * 41], AA[3 * 41];
                int64_t idx[3 * 41];
                int32_t nunder = -1;
                int st = gm_srs_batch(acc, lda, nsig, nsamp, dt, npad, fr, nf,
                                      xi, kinds, D, PA, AA, ldo, idx, &nunder,
                                      nt, &e);
                CHECK(st == GMSS_OK, "gm_srs_batch %s nthreads=%d: %s", pn,
                      nt, st ? e.msg : "ok");
                double wd = 0, wa = 0, wp = 0;
                int idx_ok = 1;
                for (int s = 0; s < nsig; s++)
                    for (int j = 0; j < nf; j++) {
                        double w = TWO_PI * fr[j];
                        double d = D[s * ldo + j], r = rz[s * nf + j];
                        wd = fmax(wd, fabs(d - r) / r);
                        wa = fmax(wa, fabs(AA[s * ldo + j] - ra[s * nf + j]) /
                                          ra[s * nf + j]);
                        wp = fmax(wp, fabs(PA[s * ldo + j] - w * w * r) /
                                          (w * w * r));
                        int64_t k = idx[s * ldo + j];
                        if (k < 0 || k >= ntot ||
                            zhs[(s * nf + j) * ntot + k] < r * (1 - 1e-9))
                            idx_ok = 0;
                    }
                CHECK(wd < 1e-8,
                      "RK4: D, xi=%g, %s, nthreads=%d, 3 signals x 37 freqs "
                      "(worst rel %.2e)",
                      xi, pn, nt, wd);
                CHECK(wa < 1e-8, "RK4: absacc (worst rel %.2e)", wa);
                CHECK(wp < 1e-8, "RK4: pseudo (worst rel %.2e)", wp);
                CHECK(idx_ok, "RK4: |z| at the reported peak index is the "
                      "peak");
                CHECK(nunder == nunder_ref, "under-sampled count %d = %d",
                      (int)nunder, (int)nunder_ref);
                if (nt == 2 && path == 0) {
                    /* results do not depend on the thread count */
                    double D1[3 * 41], P1[3 * 41], A1[3 * 41];
                    int64_t i1[3 * 41];
                    gm_srs_batch(acc, lda, nsig, nsamp, dt, npad, fr, nf, xi,
                                 kinds, D1, P1, A1, ldo, i1, NULL, 1, &e);
                    int same = 1;
                    for (int s = 0; s < nsig; s++)
                        for (int j = 0; j < nf; j++)
                            same &= D1[s * ldo + j] == D[s * ldo + j] &&
                                    A1[s * ldo + j] == AA[s * ldo + j] &&
                                    i1[s * ldo + j] == idx[s * ldo + j];
                    CHECK(same, "nthreads 1 and 2 give identical bits");
                    /* single-signal entry point, no peak index */
                    double Ds[37];
                    gm_srs(acc + lda, nsamp, dt, npad, fr, nf, xi,
                           GM_SRS_RELDISP, Ds, NULL, NULL, NULL, NULL, &e);
                    double ws = 0;
                    for (int j = 0; j < nf; j++)
                        ws = fmax(ws, fabs(Ds[j] - rz[nf + j]) / rz[nf + j]);
                    CHECK(ws < 1e-8, "gm_srs signal 1 = RK4 (worst %.2e)", ws);
                }
            }
        }
        if (xi == 0.0) {
            double D[3 * 41], PA[3 * 41], AA[3 * 41];
            gm_srs_batch(acc, lda, nsig, nsamp, dt, npad, fr, nf, xi,
                         ALL_KINDS, D, PA, AA, ldo, NULL, NULL, 1, &e);
            double w0 = 0;
            for (int s = 0; s < nsig; s++)
                for (int j = 0; j < nf; j++)
                    w0 = fmax(w0, fabs(AA[s * ldo + j] - PA[s * ldo + j]) /
                                      PA[s * ldo + j]);
            CHECK(w0 < 1e-9, "xi = 0: absacc = pseudo-acceleration (worst "
                  "%.2e)", w0);
        }
    }
    free(acc);
    free(zh);
    free(rz);
    free(ra);
    free(zhs);
}

/* Last tiles with at most 8 used channels are run 4 signals at a time
 * (core/srs.c srs_group): 1 .. 9 signals, with 40 absacc frequencies
 * (1 full tile + 8) and with 36 frequencies of both series (2 tiles + 8),
 * each signal against its own RK4 integration. */
static void test_rk4_groups(void)
{
    const int64_t nsamp = 240, npad = 40, ntot = nsamp + npad;
    const double dt = 0.01, xi = 0.03;
    enum { MAXSIG = 9, MAXF = 40 };
    double fr[MAXF];
    gm_err e;
    double *acc = calloc((size_t)MAXSIG * nsamp, sizeof *acc);
    double *zh = malloc((size_t)ntot * sizeof *zh);
    for (int s = 0; s < MAXSIG; s++)
        for (int64_t k = 0; k < nsamp; k++)
            acc[s * nsamp + k] = (urand() - 0.5) * (1 + 0.3 * s);
    static const int nsigs[] = {1, 2, 3, 4, 5, 9};
    for (int cfg = 0; cfg < 2; cfg++) {
        int nf = cfg == 0 ? 40 : 36;
        int kinds = cfg == 0 ? GM_SRS_ABSACC : ALL_KINDS;
        gm_srs_logspace(0.5, 9.0, nf, fr, &e);
        double rz[MAXSIG][MAXF], ra[MAXSIG][MAXF];
        for (int s = 0; s < MAXSIG; s++)
            for (int j = 0; j < nf; j++)
                rk4_peaks(acc + s * nsamp, nsamp, ntot, dt, TWO_PI * fr[j],
                          xi, &rz[s][j], &ra[s][j], zh);
        for (size_t q = 0; q < sizeof nsigs / sizeof nsigs[0]; q++) {
            int nsig = nsigs[q];
            double D[MAXSIG * MAXF], PA[MAXSIG * MAXF], AA[MAXSIG * MAXF];
            int64_t idx[MAXSIG * MAXF];
            int st = gm_srs_batch(acc, nsamp, nsig, nsamp, dt, npad, fr, nf,
                                  xi, kinds, D, PA, AA, nf, idx, NULL, 2, &e);
            double wa = 0, wd = 0;
            for (int s = 0; s < nsig; s++)
                for (int j = 0; j < nf; j++) {
                    wa = fmax(wa, fabs(AA[s * nf + j] - ra[s][j]) / ra[s][j]);
                    if (kinds & GM_SRS_RELDISP)
                        wd = fmax(wd, fabs(D[s * nf + j] - rz[s][j]) /
                                          rz[s][j]);
                }
            CHECK(st == GMSS_OK && wa < 1e-8 && wd < 1e-8,
                  "grouped last tiles: %d signals x %d freqs (%s): absacc "
                  "worst rel %.2e, reldisp %.2e vs RK4", nsig, nf,
                  cfg ? "both series" : "absacc", wa, wd);
            /* peak indices: the same as each signal run alone (one signal
             * is never grouped) */
            int same = 1;
            for (int s = 0; s < nsig && nsig > 1; s++) {
                double D1[MAXF], P1[MAXF], A1[MAXF];
                int64_t i1[MAXF];
                gm_srs_batch(acc + s * nsamp, nsamp, 1, nsamp, dt, npad, fr,
                             nf, xi, kinds, D1, P1, A1, nf, i1, NULL, 1, &e);
                for (int j = 0; j < nf; j++)
                    same &= i1[j] == idx[s * nf + j] && A1[j] == AA[s * nf + j];
            }
            CHECK(same, "grouped last tiles: %d signals: peak indices and "
                  "values = single-signal runs", nsig);
        }
    }
    free(acc);
    free(zh);
}

/* ---------------------------------------------------------------------
 * 6. helpers, edge sizes, bad input
 * --------------------------------------------------------------------- */
static void test_helpers(void)
{
    double g[7];
    gm_err e;
    CHECK(gm_srs_logspace(2.0, 2000.0, 7, g, &e) == GMSS_OK, "logspace ok");
    CHECK(g[0] == 2.0 && g[6] == 2000.0, "logspace endpoints exact");
    int ok = 1;
    for (int i = 0; i < 7; i++)
        ok &= fabs(g[i] - 2.0 * pow(10.0, 0.5 * i)) <= 1e-13 * g[i];
    CHECK(ok, "logspace = 2 * 10^(i/2)");
    CHECK(gm_srs_logspace(5.0, 5.0, 1, g, &e) == GMSS_OK && g[0] == 5.0,
          "logspace n = 1");
    CHECK(gm_srs_logspace(5.0, 6.0, 1, g, &e) == GMSS_E_ARG,
          "logspace n = 1 with f_lo != f_hi rejected");
    CHECK(gm_srs_logspace(0.0, 6.0, 3, g, &e) == GMSS_E_ARG,
          "logspace f_lo = 0 rejected");
    CHECK(gm_srs_logspace(7.0, 6.0, 3, g, &e) == GMSS_E_ARG,
          "logspace f_lo > f_hi rejected");
    CHECK(gm_srs_default_pad(0.5, 0.001) == 2000, "default pad 0.5 Hz @ 1 ms");
    CHECK(gm_srs_default_pad(3.0, 0.1) == 4, "default pad rounds up");
    CHECK(gm_srs_default_pad(0.0, 0.1) == GMSS_E_ARG, "default pad f = 0");
    CHECK(gm_srs_default_pad(1.0, NAN) == GMSS_E_ARG, "default pad dt NaN");
    CHECK(gm_srs_default_pad(1e-30, 1e-10) == GMSS_E_LIMIT,
          "default pad too long");

    /* one and two samples: the response is 0 at k = 0; at k = 1 it is
     * r . (gam0 a0 + gam1 a1) */
    double a2[2] = {1.0, 2.0}, f = 50.0, D, AA;
    int64_t ix;
    CHECK(gm_srs(a2, 1, 1e-3, 0, &f, 1, 0.05, GM_SRS_RELDISP, &D, NULL, NULL,
                 &ix, NULL, &e) == GMSS_OK &&
              D == 0.0 && ix == 0,
          "one sample, no pad: D = 0 at k = 0");
    gm_srs_coef c;
    gm_srs_ramp_coef(f, 1e-3, 0.05, &c, &e);
    CHECK(gm_srs(a2, 2, 1e-3, 0, &f, 1, 0.05, GM_SRS_RELDISP | GM_SRS_ABSACC,
                 &D, NULL, &AA, &ix, NULL, &e) == GMSS_OK,
          "two samples");
    double z1 = c.gam0[0] * 1.0 + c.gam1[0] * 2.0;
    double v1 = c.gam0[1] * 1.0 + c.gam1[1] * 2.0;
    double w = TWO_PI * f;
    CHECK_REL(D, fabs(z1), 1e-15, "two samples: D = |z_1|");
    CHECK_REL(AA, fabs(2 * 0.05 * w * v1 + w * w * z1), 1e-12,
              "two samples: absacc = |2 xi w z'_1 + w^2 z_1|");
    CHECK(ix == 1, "two samples: index 1");
}

static void test_bad_input(void)
{
    double acc[3 * 20], f[2] = {5.0, 50.0}, D[6], PA[6], AA[6];
    for (int i = 0; i < 60; i++)
        acc[i] = sin(0.3 * i);
    gm_err e;
    int st;
    acc[20 + 17] = NAN;
    gm_err_clear(&e);
    st = gm_srs_batch(acc, 20, 3, 20, 1e-3, 0, f, 2, 0.05, GM_SRS_RELDISP, D,
                      NULL, NULL, 2, NULL, NULL, 1, &e);
    CHECK(st == GMSS_E_ARG && strstr(e.msg, "signal 1, sample 17"),
          "NaN sample rejected naming signal and sample: %s", e.msg);
    acc[20 + 17] = 0.0;
    acc[2 * 20 + 3] = -INFINITY;
    st = gm_srs_batch(acc, 20, 3, 20, 1e-3, 0, f, 2, 0.05, GM_SRS_RELDISP, D,
                      NULL, NULL, 2, NULL, NULL, 1, &e);
    CHECK(st == GMSS_E_ARG && strstr(e.msg, "signal 2, sample 3"),
          "-Inf sample rejected: %s", e.msg);
    acc[2 * 20 + 3] = 0.0;
    st = gm_srs(acc, 20, 1e-3, 0, f, 2, 0.05, ALL_KINDS, D, PA, AA, NULL,
                NULL, &e);
    CHECK(st == GMSS_OK, "clean signal accepted");

#define BAD(call, what)                                                       \
    do {                                                                      \
        gm_err_clear(&e);                                                     \
        int s_ = (call);                                                      \
        CHECK(s_ == GMSS_E_ARG && e.msg[0] != '\0', "rejected: %s (%s)",      \
              what, e.msg);                                                   \
    } while (0)
    double fb[2] = {5.0, 0.0}, fn[2] = {5.0, NAN};
    BAD(gm_srs(acc, 20, 1e-3, 0, f, 2, 1.0, GM_SRS_RELDISP, D, 0, 0, 0, 0, &e),
        "xi = 1");
    BAD(gm_srs(acc, 20, 1e-3, 0, f, 2, 1.5, GM_SRS_RELDISP, D, 0, 0, 0, 0, &e),
        "xi > 1");
    BAD(gm_srs(acc, 20, 1e-3, 0, f, 2, -0.01, GM_SRS_RELDISP, D, 0, 0, 0, 0,
               &e),
        "xi < 0");
    BAD(gm_srs(acc, 20, 1e-3, 0, f, 2, NAN, GM_SRS_RELDISP, D, 0, 0, 0, 0, &e),
        "xi NaN");
    BAD(gm_srs(acc, 20, 1e-3, 0, fb, 2, 0.05, GM_SRS_RELDISP, D, 0, 0, 0, 0,
               &e),
        "frequency 0");
    BAD(gm_srs(acc, 20, 1e-3, 0, fn, 2, 0.05, GM_SRS_RELDISP, D, 0, 0, 0, 0,
               &e),
        "frequency NaN");
    BAD(gm_srs(acc, 20, 0.0, 0, f, 2, 0.05, GM_SRS_RELDISP, D, 0, 0, 0, 0, &e),
        "dt = 0");
    BAD(gm_srs(acc, 20, INFINITY, 0, f, 2, 0.05, GM_SRS_RELDISP, D, 0, 0, 0, 0,
               &e),
        "dt = Inf");
    BAD(gm_srs(acc, 0, 1e-3, 0, f, 2, 0.05, GM_SRS_RELDISP, D, 0, 0, 0, 0, &e),
        "nsamp = 0");
    BAD(gm_srs(acc, 20, 1e-3, -1, f, 2, 0.05, GM_SRS_RELDISP, D, 0, 0, 0, 0,
               &e),
        "npad < 0");
    BAD(gm_srs(acc, 20, 1e-3, 0, f, 0, 0.05, GM_SRS_RELDISP, D, 0, 0, 0, 0, &e),
        "nfreq = 0");
    BAD(gm_srs(acc, 20, 1e-3, 0, NULL, 2, 0.05, GM_SRS_RELDISP, D, 0, 0, 0, 0,
               &e),
        "freq NULL");
    BAD(gm_srs(NULL, 20, 1e-3, 0, f, 2, 0.05, GM_SRS_RELDISP, D, 0, 0, 0, 0,
               &e),
        "acc NULL");
    BAD(gm_srs(acc, 20, 1e-3, 0, f, 2, 0.05, 0, D, 0, 0, 0, 0, &e),
        "kinds = 0");
    BAD(gm_srs(acc, 20, 1e-3, 0, f, 2, 0.05, GM_SRS_RELVEL, D, 0, 0, 0, 0, &e),
        "kinds = RELVEL (filter only)");
    BAD(gm_srs(acc, 20, 1e-3, 0, f, 2, 0.05, GM_SRS_RELDISP | 1024, D, 0, 0,
               0, 0, &e),
        "unknown kind bit");
    BAD(gm_srs(acc, 20, 1e-3, 0, f, 2, 0.05, GM_SRS_PSEUDO, D, NULL, 0, 0, 0,
               &e),
        "PSEUDO requested, out_pseudo NULL");
    BAD(gm_srs(acc, 20, 1e-3, 0, f, 2, 0.05, GM_SRS_ABSACC, D, PA, NULL, 0, 0,
               &e),
        "ABSACC requested, out_absacc NULL");
    BAD(gm_srs_batch(acc, 19, 3, 20, 1e-3, 0, f, 2, 0.05, GM_SRS_RELDISP, D,
                     0, 0, 2, 0, 0, 1, &e),
        "lda < nsamp");
    BAD(gm_srs_batch(acc, 20, 3, 20, 1e-3, 0, f, 2, 0.05, GM_SRS_RELDISP, D,
                     0, 0, 1, 0, 0, 1, &e),
        "ldo < nfreq");
    BAD(gm_srs_batch(acc, 20, 0, 20, 1e-3, 0, f, 2, 0.05, GM_SRS_RELDISP, D,
                     0, 0, 2, 0, 0, 1, &e),
        "nsig = 0");
    BAD(gm_srs_batch(acc, 20, 3, 20, 1e-3, 0, f, 2, 0.05, GM_SRS_RELDISP, D,
                     0, 0, 2, 0, 0, -1, &e),
        "nthreads < 0");
    gm_srs_coef c;
    double b[3], a[3];
    BAD(gm_srs_ramp_coef(5.0, 1e-3, 1.0, &c, &e), "ramp_coef xi = 1");
    BAD(gm_srs_ramp_coef(-5.0, 1e-3, 0.0, &c, &e), "ramp_coef f < 0");
    BAD(gm_srs_filter(5.0, 1e-3, 0.05, GM_SRS_RELDISP | GM_SRS_ABSACC, b, a,
                      &e),
        "filter with two kinds");
    gm_err_clear(&e);
    st = gm_srs_batch(acc, 20, 3, 20, 1e-3, (int64_t)1 << 51, f, 2, 0.05,
                      GM_SRS_RELDISP, D, 0, 0, 2, 0, 0, 1, &e);
    CHECK(st == GMSS_E_LIMIT, "absurd padding -> GMSS_E_LIMIT (%s)", e.msg);
#undef BAD
}


/* =====================================================================
 * Robustness (issue #7): very long records.
 *
 * A 2e7-sample history (> 2^24, the largest index a float carries
 * exactly): (a) a sine dwell, checked against the closed-form steady
 * state (resonant: D = A/(w^2 2 xi); off resonance: max of the exact
 * transient over its first 20 s, after which it has decayed by e^-25,
 * and the steady amplitude |Z|); (b) zeros then a late triangular pulse,
 * whose peak value and sample index must be the closed form's at offset
 * K0 > 2^24; (c) the resident-set growth during the call stays far below
 * samples x frequencies x 8 bytes (the kernel allocates nothing).  Skipped
 * under valgrind (LD_PRELOAD holding "vgpreload"): 3e8 oscillator steps
 * would take minutes there.
 * ===================================================================== */
#include <sys/resource.h>

static int under_valgrind(void)
{
    const char *p = getenv("LD_PRELOAD");
    return p && strstr(p, "vgpreload") != NULL;
}

static long maxrss_kib(void)
{
    struct rusage ru;
    getrusage(RUSAGE_SELF, &ru);
    return ru.ru_maxrss;
}

static void test_robust_long_record(void)
{
    if (under_valgrind()) {
        CHECK(1, "robustness: 2e7-sample SRS # SKIP under valgrind (3e8 "
              "oscillator steps)");
        return;
    }
    const int64_t n = 20000000;
    const double A = 2.0, f0 = 5.0, W = TWO_PI * f0;
    const double dt = 1.0 / (f0 * 4000.0); /* 1000 s, 5000 cycles */
    double *acc = malloc((size_t)n * sizeof *acc);
    CHECK(acc != NULL, "robustness: 160 MB record allocated");
    if (!acc)
        return;
    for (int64_t k = 0; k < n; k++)
        acc[k] = A * sin(W * (double)k * dt);
    long rss0 = maxrss_kib();

    /* (a) sine dwell: 16 oscillators, the resonant one first */
    enum { NF = 16 };
    double fr[NF], D[NF];
    int64_t idx[NF];
    fr[0] = f0;
    fr[1] = 8.0;
    for (int j = 2; j < NF; j++)
        fr[j] = 0.5 + 1.7 * j;
    const double xi = 0.05;
    gm_err e = {0};
    int st = gm_srs(acc, n, dt, 0, fr, NF, xi, GM_SRS_RELDISP, D, NULL, NULL,
                    idx, NULL, &e);
    long rss1 = maxrss_kib();
    CHECK(st == GMSS_OK, "robustness: gm_srs on 2e7 samples x %d freqs "
          "(%s)", NF, st ? e.msg : "ok");
    double w0 = TWO_PI * f0, H = A / (w0 * w0 * 2 * xi);
    CHECK_REL(D[0], H, 1e-6, "robustness: 2e7-sample resonant dwell, D = "
              "A/(w^2 2 xi)");
    {
        double w = TWO_PI * fr[1], dr = w * w - W * W, di = 2 * xi * w * W;
        double Z = A / sqrt(dr * dr + di * di), ref = Z;
        int64_t n1 = (int64_t)(20.0 / dt); /* e^{-xi w 20 s} = e^-50 */
        for (int64_t k = 0; k < n1; k++) {
            double z, v;
            sine_resp(A, W, w, xi, (double)k * dt, &z, &v);
            ref = fmax(ref, fabs(z));
        }
        CHECK_REL(D[1], ref, 1e-6, "robustness: 2e7-sample dwell, 8 Hz "
                  "oscillator = max(exact transient, steady |Z| = %.6g)", Z);
    }
    int finite = 1;
    for (int j = 0; j < NF; j++)
        finite &= isfinite(D[j]) && idx[j] >= 0 && idx[j] < n;
    CHECK(finite, "robustness: all 16 spectra finite, peak indices in "
          "[0, 2e7)");
    printf("# long record: max RSS %ld KiB before, %ld KiB after the call "
           "(samples x freqs x 8 = %ld KiB)\n", rss0, rss1,
           (long)(n * NF * 8 / 1024));
    CHECK(rss1 - rss0 < 16 * 1024, "robustness: memory growth during the "
          "call %ld KiB < 16 MiB (samples x freqs would be 2.4 GiB)",
          rss1 - rss0);

    /* (b) zeros, then a triangular pulse (peak P at K0 + m) near the end */
    const int64_t K0 = n - 30000, m = 40;
    const double P = 7.0, dtp = 1e-4;
    memset(acc, 0, (size_t)n * sizeof *acc);
    for (int64_t k = 0; k <= 2 * m; k++)
        acc[K0 + k] = P * (double)(k <= m ? k : 2 * m - k) / (double)m;
    const double fp[3] = {3.0, 40.0, 700.0};
    int64_t npad = gm_srs_default_pad(fp[0], dtp);
    double Dp[3];
    int64_t ip[3];
    st = gm_srs(acc, n, dtp, npad, fp, 3, 0.02, GM_SRS_RELDISP, Dp, NULL,
                NULL, ip, NULL, &e);
    CHECK(st == GMSS_OK, "robustness: late pulse in a 2e7 record (%s)",
          st ? e.msg : "ok");
    pl_input tri = {3, {0.0, m * dtp, 2 * m * dtp},
                    {P / (m * dtp), -2 * P / (m * dtp), P / (m * dtp)}};
    for (int j = 0; j < 3; j++) {
        int64_t kloc;
        double ref = pl_sample_peak(&tri, TWO_PI * fp[j], 0.02, dtp,
                                    n - K0 + npad, 0, &kloc);
        CHECK_REL(Dp[j], ref, 1e-9, "robustness: late pulse %g Hz, D = "
                  "closed form", fp[j]);
        CHECK(ip[j] == K0 + kloc, "robustness: late pulse %g Hz, peak index "
              "%lld = K0 + %lld = %lld (> 2^24)", fp[j], (long long)ip[j],
              (long long)kloc, (long long)(K0 + kloc));
    }
    free(acc);
}

int main(void)
{
    test_coefficients();
    test_sine_dwell();
    test_pulses();
    test_residual_pad();
    test_rk4();
    test_rk4_groups();
    test_helpers();
    test_bad_input();
    test_robust_long_record();
    return check_done();
}
