/* test_v0fit.c — core/v0fit (method.md §4 fallback [R-30 … R-31]) against
 * independent references: the free decay of an SDOF written from its
 * displacement/velocity solution (not the seed's a/b form), a closed-form
 * single mode, and histories synthesised in the test from known v0n whose
 * fit must envelope the given spectrum and reproduce v0n and v0l. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "check.h"
#include "srs.h"
#include "pair.h"
#include "v0fit.h"

#ifndef M_PI
#define M_PI 3.14159265358979323846
#endif
#define TWO_PI (2 * M_PI)

/* Free decay from x(0) = 0, x'(0) = v0: acceleration -2 xi w x' - w^2 x
 * from the displacement and velocity solution. */
static double decay_acc(double w, double xi, double v0, double t)
{
    double wd = w * sqrt(1 - xi * xi), g = exp(-xi * w * t);
    double x = v0 * g * sin(wd * t) / wd;
    double v = v0 * g * (cos(wd * t) - xi * w / wd * sin(wd * t));
    return -2 * xi * w * v - w * w * x;
}

/* History of N modes at ni DOFs, acc[i + ni k] (the test's own synthesis). */
static double *synth(int N, int ni, const double *w, const double *xi,
                     const double *phi, const double *v0, long nt, double dt)
{
    double *a = calloc((size_t)ni * nt, sizeof *a);
    for (long k = 0; k < nt; k++)
        for (int n = 0; n < N; n++) {
            double g = decay_acc(w[n], xi[n], v0[n], k * dt);
            for (int i = 0; i < ni; i++)
                a[i + ni * k] += phi[i + ni * n] * g;
        }
    return a;
}

/* Pseudo-acceleration SRS of DOF i of a history at the given frequencies. */
static void srs_dof(const double *a, int ni, int i, long nt, double dt,
                    const double *f, int nf, double xi, double *out)
{
    double *b = malloc((size_t)nt * sizeof *b);
    for (long k = 0; k < nt; k++)
        b[k] = a[i + ni * k];
    gm_err e;
    gm_srs(b, nt, dt, gm_srs_default_pad(f[0], dt), f, nf, xi, GM_SRS_PSEUDO,
           NULL, out, NULL, NULL, NULL, &e);
    free(b);
}

static void test_synth_formula(void)
{
    double w[2] = {TWO_PI * 3.0, TWO_PI * 11.0}, xi[2] = {0.02, 0.3};
    double phi[4] = {1.0, -0.5, 0.25, 2.0}, v0[2] = {1.3, -0.7};
    long nt = 2000;
    double dt = 1e-3;
    double *a = synth(2, 2, w, xi, phi, v0, nt, dt);
    double *b = calloc((size_t)2 * nt, sizeof *b);
    v0fit_synth(2, 2, w, xi, phi, v0, nt, dt, b);
    double worst = 0, big = 0;
    for (long k = 0; k < 2 * nt; k++) {
        worst = fmax(worst, fabs(a[k] - b[k]));
        big = fmax(big, fabs(a[k]));
    }
    CHECK(worst <= 1e-12 * big, "[R-30] synthesis = the SDOF free decay "
          "from its displacement/velocity solution (%.2e of %.3g)", worst,
          big);
    free(a);
    free(b);
}

/* One mode: the fit must return v0n exactly (the SRS is proportional to
 * v0), and omega_1 v0l = |V| omega v0. */
static void test_single_mode(void)
{
    double w = TWO_PI * 4.0, xi = 0.02, phi = 0.8, v0 = 2.5;
    long nt = 4000;
    double dt = 1e-3;
    double *a = synth(1, 1, &w, &xi, &phi, &v0, nt, dt);
    gm_v0fit_input in = {0};
    in.N = 1;
    in.ni = 1;
    in.omega = &w;
    in.xi = &xi;
    in.phi = &phi;
    in.nt = nt;
    in.dt = dt;
    in.acc = a;
    in.xi_srs = 0.05;
    in.nthreads = 1;
    gm_v0fit f;
    gm_err e;
    gm_err_clear(&e);
    int st = v0fit_run(&in, &f, &e);
    CHECK(st == 0, "single mode fit runs (%s)", e.msg);
    if (!st) {
        CHECK_REL(f.v0n[0], v0, 1e-9, "single mode: v0n recovered");
        CHECK(fabs(f.rms_log) < 1e-9 && f.min_ratio >= 1 - 1e-12,
              "single mode: synthesised SRS = given (rms log %.2e, min "
              "ratio %.15f)", f.rms_log, f.min_ratio);
        CHECK(f.nfreq == GM_V0FIT_NFREQ && fabs(f.f_hz[0] - 2.0) < 1e-12 &&
                  fabs(f.f_hz[f.nfreq - 1] - 8.0) < 1e-12,
              "default grid [f/2, 2f] = %.4g .. %.4g Hz", f.f_hz[0],
              f.f_hz[f.nfreq - 1]);
        double V = -0.7, w1v0;
        v0fit_lv(1, &w, f.v0n, 1, &V, 1, &w1v0, &e);
        CHECK_REL(w1v0, 0.7 * w * v0, 1e-9, "[R-31] single mode: omega1 v0l "
                  "= |V| omega v0");
    }
    v0fit_free(&f);
    free(a);
}

/* Known v0n on a small problem: 4 modes (2, 5.5, 13, 31 Hz), 3 interface
 * DOFs.  The fit envelopes the given SRS at every grid frequency (checked
 * by the test's own synthesis and spectra), and v0n, v0l come back within
 * the stated tolerance of the known values. */
static void test_known(int mixed)
{
    enum { N = 4, NI = 3, L = 3 };
    double fr[N] = {2.0, 5.5, 13.0, 31.0}, w[N], xi[N] = {0.02, 0.03, 0.02,
                                                            0.04};
    double phi[NI * N] = {1.0,  0.2,  0.0,   /* mode 1 */
                          0.3,  -0.9, 0.1,   /* mode 2 */
                          -0.4, 0.5,  0.8,   /* mode 3 */
                          0.6,  0.1,  -0.7}; /* mode 4 */
    double v0[N] = {1.0, 0.6, 0.3, 0.12};
    if (mixed) { /* signs the fit cannot see (it fits v0n >= 0) */
        v0[1] = -0.6;
        v0[3] = -0.12;
    }
    for (int n = 0; n < N; n++)
        w[n] = TWO_PI * fr[n];
    long nt = 3000; /* 3 s; 31 Hz has 32 samples per cycle */
    double dt = 1e-3;
    double *a = synth(N, NI, w, xi, phi, v0, nt, dt);
    gm_v0fit_input in = {0};
    in.N = N;
    in.ni = NI;
    in.omega = w;
    in.xi = xi;
    in.phi = phi;
    in.nt = nt;
    in.dt = dt;
    in.acc = a;
    in.xi_srs = 0.02;
    in.nfreq = 60;
    in.nthreads = 2;
    gm_v0fit f;
    gm_err e;
    gm_err_clear(&e);
    int st = v0fit_run(&in, &f, &e);
    CHECK(st == 0, "4-mode fit runs (%s)", e.msg);
    if (st) {
        free(a);
        return;
    }
    printf("# v0fit known (%s signs): scale %.4f, rms log LS %.4f, after %.4f, ratio "
           "%.4f .. %.4f, iters %d + %d\n", mixed ? "mixed" : "equal",
           f.envelope_scale, f.rms_log_ls,
           f.rms_log, f.min_ratio, f.max_ratio, f.iters_model, f.iters_true);
    double worst = 0;
    for (int n = 0; n < N; n++) {
        printf("# mode %d: v0n %.5f sign %+d known %.5f\n", n + 1, f.v0n[n],
               f.sign[n], v0[n]);
        worst = fmax(worst, fabs(f.v0n[n] - fabs(v0[n])) / fabs(v0[n]));
    }
    CHECK(f.nfixed == 0, "all 4 modes fitted");
    CHECK(worst < 1e-3, "%s signs: |v0n| within 0.1 %% of the known "
          "values (%.4f %%)", mixed ? "mixed" : "equal", 100 * worst);
    int sok = 1;
    for (int n = 0; n < N; n++)
        sok &= f.sign[n] * (v0[n] > 0 ? 1 : -1) == f.sign[0];
    CHECK(sok, "%s signs: relative signs recovered", mixed ? "mixed" : "equal");
    /* the envelope, checked independently: the test's synthesis with the
       fitted v0n and its own spectra against the given spectra */
    double sv[N];
    for (int n = 0; n < N; n++)
        sv[n] = f.sign[n] * f.v0n[n];
    double *b = synth(N, NI, w, xi, phi, sv, nt, dt);
    double *Sg = malloc((size_t)f.nfreq * sizeof *Sg);
    double *Ss = malloc((size_t)f.nfreq * sizeof *Ss);
    double rmin = INFINITY;
    for (int i = 0; i < NI; i++) {
        srs_dof(a, NI, i, nt, dt, f.f_hz, f.nfreq, 0.02, Sg);
        srs_dof(b, NI, i, nt, dt, f.f_hz, f.nfreq, 0.02, Ss);
        for (int k = 0; k < f.nfreq; k++)
            rmin = fmin(rmin, Ss[k] / Sg[k]);
    }
    CHECK(rmin >= 1 - 1e-9, "the synthesised SRS envelopes the given one at "
          "all %d frequencies x %d DOFs (min ratio %.12f)", f.nfreq, NI, rmin);
    CHECK(f.envelope_scale >= 1 - 1e-12 && f.envelope_scale < 1.001,
          "envelope factor %.6f (the fit already envelopes)",
          f.envelope_scale);
    /* with a 4 x 3 V: within 10 % of the value from the known v0n */
    double V[N * L] = {0.9, 0.1, -0.2, 0.05,   /* l = 1 */
                       -0.3, 0.8, 0.4, 0.1,    /* l = 2 */
                       0.05, -0.2, 0.7, 0.6};  /* l = 3 */
    double got[L], want[L];
    v0fit_lv(N, w, f.v0n, L, V, N, got, &e);
    v0fit_lv(N, w, v0, L, V, N, want, &e);
    double wl = 0;
    for (int l = 0; l < L; l++) {
        double h = 0;
        for (int n = 0; n < N; n++)
            h += pow(V[n + N * l] * w[n] * v0[n], 2);
        CHECK_REL(want[l], sqrt(h), 1e-14, "[R-31] LV mode %d by hand", l + 1);
        wl = fmax(wl, fabs(got[l] - want[l]) / want[l]);
    }
    CHECK(wl < 1e-3, "omega1 v0l within 0.1 %% of the value from the known "
          "v0n (%.4f %%)", 100 * wl);
    free(b);
    free(Sg);
    free(Ss);
    v0fit_free(&f);
    free(a);
}

/* A history that is not a sum of free decays (a half-sine pulse through
 * two modes' base excitation): the envelope must still hold; the factor
 * and the misfit are reported. */
static void test_pulse(void)
{
    enum { N = 2, NI = 2 };
    double w[N] = {TWO_PI * 3.0, TWO_PI * 9.0}, xi[N] = {0.02, 0.02};
    double phi[NI * N] = {1.0, 0.3, -0.4, 0.9};
    long nt = 3000;
    double dt = 1e-3;
    double *a = calloc((size_t)NI * nt, sizeof *a);
    for (long k = 0; k < nt; k++) {
        double t = k * dt, p = t < 0.08 ? sin(M_PI * t / 0.08) : 0;
        a[0 + NI * k] = 5 * p + 0.5 * sin(TWO_PI * 3.1 * t) * (t < 1.5);
        a[1 + NI * k] = 2 * p + 0.8 * sin(TWO_PI * 8.7 * t) * (t < 1.0);
    }
    gm_v0fit_input in = {0};
    in.N = N;
    in.ni = NI;
    in.omega = w;
    in.xi = xi;
    in.phi = phi;
    in.nt = nt;
    in.dt = dt;
    in.acc = a;
    in.xi_srs = 0.02;
    gm_v0fit f;
    gm_err e;
    gm_err_clear(&e);
    int st = v0fit_run(&in, &f, &e);
    CHECK(st == 0, "pulse fit runs (%s)", e.msg);
    if (!st) {
        printf("# v0fit pulse: scale %.4f, rms log LS %.4f, after %.4f, "
               "ratio %.4f .. %.4f, v0n %.4g %.4g\n", f.envelope_scale,
               f.rms_log_ls, f.rms_log, f.min_ratio, f.max_ratio, f.v0n[0],
               f.v0n[1]);
        double sv[N];
        for (int n = 0; n < N; n++)
            sv[n] = f.sign[n] * f.v0n[n];
        double *b = synth(N, NI, w, xi, phi, sv, nt, dt);
        double *Sg = malloc((size_t)f.nfreq * sizeof *Sg);
        double *Ss = malloc((size_t)f.nfreq * sizeof *Ss);
        double rmin = INFINITY;
        for (int i = 0; i < NI; i++) {
            srs_dof(a, NI, i, nt, dt, f.f_hz, f.nfreq, 0.02, Sg);
            srs_dof(b, NI, i, nt, dt, f.f_hz, f.nfreq, 0.02, Ss);
            for (int k = 0; k < f.nfreq; k++)
                rmin = fmin(rmin, Ss[k] / Sg[k]);
        }
        CHECK(rmin >= 1 - 1e-9 && f.envelope_scale > 1,
              "pulse: envelope holds at every frequency (min ratio %.12f) "
              "after a factor %.3f", rmin, f.envelope_scale);
        free(b);
        free(Sg);
        free(Ss);
    }
    v0fit_free(&f);
    free(a);
}

static void test_bad(void)
{
    double w[2] = {0, TWO_PI * 4}, xi[2] = {0.02, 0.02}, phi[2] = {1, 1};
    long nt = 1000;
    double *a = calloc((size_t)nt, sizeof *a);
    gm_v0fit_input in = {0};
    in.N = 2;
    in.ni = 1;
    in.omega = w;
    in.xi = xi;
    in.phi = phi;
    in.nt = nt;
    in.dt = 1e-3;
    in.acc = a;
    in.xi_srs = 0.02;
    gm_v0fit f;
    gm_err e;
    gm_err_clear(&e);
    int st = v0fit_run(&in, &f, &e);
    CHECK(st == GMSS_E_ARG && strstr(e.msg, "zero spectrum"),
          "all-zero history: nothing to envelope (%s)", e.msg);
    a[10] = NAN;
    st = v0fit_run(&in, &f, &e);
    CHECK(st == GMSS_E_ARG && strstr(e.msg, "sample 10"),
          "NaN sample named (%s)", e.msg);
    a[10] = 1;
    w[1] = 0;
    st = v0fit_run(&in, &f, &e);
    CHECK(st == GMSS_E_ARG && strstr(e.msg, "no elastic mode"),
          "only rigid modes: error (%s)", e.msg);
    w[1] = TWO_PI * 4;
    phi[1] = 0;
    st = v0fit_run(&in, &f, &e);
    CHECK(st == GMSS_E_ARG && strstr(e.msg, "no mode can be fitted"),
          "no interface shape: error (%s)", e.msg);
    phi[1] = 1;
    in.ni = GM_PAIR_MAX_NI + 1; /* refused before any array is read */
    st = v0fit_run(&in, &f, &e);
    CHECK(st == GMSS_E_ARG && strstr(e.msg, "n_i"),
          "n_i = GM_PAIR_MAX_NI + 1 refused (%s)", e.msg);
    in.ni = 1;
    xi[0] = 1.5;
    st = v0fit_run(&in, &f, &e);
    CHECK(st == GMSS_E_ARG && strstr(e.msg, "mode 1"),
          "damping 1.5 named (%s)", e.msg);
    v0fit_free(&f);
    free(a);
}

int main(void)
{
    test_synth_formula();
    test_single_mode();
    test_known(0);
    test_known(1);
    test_pulse();
    test_bad();
    return check_done();
}
