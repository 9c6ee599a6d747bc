/* test_trunc — core/trunc: the coupled dynamic residual (TC-1, TC-2),
 * against closed forms. */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "check.h"
#include "trunc.h"

#ifndef M_PI
#define M_PI 3.14159265358979323846
#endif

/* The SDOF's step overshoot of the dynamic residual tests (test_bound.c
 * test_rdd_dyn): a step base acceleration a from rest gives a relative
 * displacement peak a/w^2 (1 + exp(-pi xi / sqrt(1 - xi^2))). */
static double step_psa(double a, double xi)
{
    return a * (1 + exp(-M_PI * xi / sqrt(1 - xi * xi)));
}

/* One rigid LV mode (Omega = 0) loaded by M0, the spacecraft's rigid mass
 * M_ii at the interface (no kept mode, S = 0): under a constant modal force
 * f the coupled mass 1 + Psi^2 (M_ii - M0) accelerates uniformly, so the
 * coupled interface acceleration is the step Psi f / (1 + Psi^2 (M_ii -
 * M0)) -- not the M0-loaded Psi f -- and its PSA is the step overshoot
 * at every oscillator of the scan (a step's PSA does not depend on the
 * frequency). */
static void test_rigid_step(void)
{
    const double psi = 0.5, Mii = 3.0, M0 = 1.0, f = 1.2, xi = 0.02;
    const double dt = 1e-3;
    const int64_t nt = 4001;
    double Om = 0, xl = 0;
    gm_tr_coupled cp;
    memset(&cp, 0, sizeof cp);
    cp.S = 0;
    cp.L = 1;
    cp.ni = 1;
    cp.M_ii = &Mii;
    cp.M0 = &M0;
    cp.Omega_l = &Om;
    cp.xi_l = &xl;
    cp.Psi = &psi;
    cp.ldpsi = 1;
    double *F = malloc((size_t)nt * sizeof *F);
    for (int64_t k = 0; k < nt; k++)
        F[k] = f;
    double A = -1, Ahz = -1, Aal = -1;
    gm_err e;
    gm_err_clear(&e);
    int rc = gm_trunc_coupled_dyn(&cp, dt, nt, F, 0.1, 20.0, xi, 0.2 * xi,
                                  8000, 1, &A, &Ahz, &Aal, &e);
    CHECK(rc == 0, "rigid step: runs (%s)", e.msg);
    double a = psi * f / (1 + psi * psi * (Mii - M0));
    /* the sampled step is exact (piecewise linear forcing) and so is the
       SRS recursion for it; a sampled peak is low by at most (w dt)^2 / 8,
       which is 2e-3 at f0 = 20 Hz: the maximum over the scan is at least
       that close (measured 1e-9) */
    const double tol = pow(2 * M_PI * 20.0 * dt, 2) / 8;
    CHECK_REL(A, step_psa(a, xi), tol, "rigid step: A_c = the coupled step "
              "%g x (1 + exp(-pi xi / sqrt(1 - xi^2)))", a);
    CHECK(fabs(A - step_psa(psi * f, xi)) > 0.3 * A, "rigid step: not the "
          "M0-loaded step %g (the rigid mass M_ii - M0 is in it)", psi * f);
    CHECK(Ahz >= 20.0 && Ahz < 0.5 / dt, "rigid step: oscillator %g Hz in "
          "[f0, Nyquist)", Ahz);
    CHECK(Aal == 1.0, "rigid step: alpha 1 (no spacecraft mode to scale)");
    /* nothing above the kept modes below Nyquist: 0 */
    rc = gm_trunc_coupled_dyn(&cp, dt, nt, F, 0.1, 600.0, xi, 0.2 * xi,
                              8000, 1, &A, &Ahz, &Aal, &e);
    CHECK(rc == 0 && A == 0 && Ahz == 0, "f0 above Nyquist: A = 0");
    /* bad arguments: an error, not a crash */
    rc = gm_trunc_coupled_dyn(&cp, dt, nt, NULL, 0.1, 20.0, xi, 0.2 * xi,
                              8000, 1, &A, &Ahz, &Aal, &e);
    CHECK(rc == GMSS_E_ARG, "NULL forcing: GMSS_E_ARG (%s)", e.msg);
    free(F);
}

/* A kept spacecraft mode (omega_s, m_si) on a rigid LV mode: the coupled
 * system is two masses; under a constant force f from rest the interface
 * acceleration is a(t) = Psi Q'' with, for the rigid LV coordinate and the
 * spacecraft's relative coordinate, the closed form of the two-DOF system
 * M x'' + K x = [f; 0]:
 *   M = [[M11, M12], [M12, 1]] = [[1 + Psi^2 (M_ii - M0), Psi m], [Psi m,
 *   1]], K = diag(0, w^2), undamped; eliminating Q'':
 *   q'' + W^2 q = -M12 f / det,  W^2 = w^2 M11 / det,  det = M11 - M12^2,
 *   q'' = -(M12 f / det) cos(W t),  Q'' = (f - M12 q'') / M11.
 * Check: the scan's maximum against an RK4 integration of the oscillator
 * at its frequency driven by that closed-form Psi Q''(t), and its
 * frequency against W (the coupled mode, which the M0-loaded LV has not). */
static void test_two_mass(void)
{
    const double psi = 1.0, Mii = 2.0, M0 = 0.0, m = 1.0, f = 1.0;
    const double ws = 2 * M_PI * 5.0, xs = 0.0, xi = 0.05;
    const double dt = 2e-4;
    const int64_t nt = 10001;
    double Om = 0, xl = 0;
    gm_tr_coupled cp;
    memset(&cp, 0, sizeof cp);
    cp.S = 1;
    cp.L = 1;
    cp.ni = 1;
    cp.omega_s = &ws;
    cp.xi_s = &xs;
    cp.m_si = &m;
    cp.ldmsi = 1;
    cp.M_ii = &Mii;
    cp.M0 = &M0;
    cp.Omega_l = &Om;
    cp.xi_l = &xl;
    cp.Psi = &psi;
    cp.ldpsi = 1;
    double *F = malloc((size_t)nt * sizeof *F);
    for (int64_t k = 0; k < nt; k++)
        F[k] = f;
    double A, Ahz, Aal;
    gm_err e;
    gm_err_clear(&e);
    const double f0 = 6.0; /* above the kept 5 Hz mode */
    int rc = gm_trunc_coupled_dyn(&cp, dt, nt, F, 0.0, f0, xi, 0.2 * xi,
                                  8000, 1, &A, &Ahz, &Aal, &e);
    CHECK(rc == 0, "two-mass: runs (%s)", e.msg);
    /* closed form of the undamped 2-DOF: M11 = 1 + psi^2 (Mii - M0) = 3,
       M12 = psi m = 1, M22 = 1; the elastic mode of M^-1 K:
       W^2 = ws^2 M11 / det, det = M11 - M12^2 = 2; the interface
       acceleration psi Q'' = psi (f / M11_eff) (rigid part) + oscillation.
       Q'' = (M22 f - M12 q'')/det ... solved as: with q relative,
       q'' + W^2 q = -M12 f / det (from eliminating Q''), from rest:
       q = -(M12 f / (det W^2)) (1 - cos W t); Q'' = (f - M12 q'') / M11 */
    double det = 3.0 * 1.0 - 1.0, W = ws * sqrt(3.0 / det);
    /* RK4 of the oscillator z'' + 2 xi w z' + w^2 z = -a(t) at w = 2 pi Ahz
       with a(t) = psi (f - M12 q''(t)) / M11 from the closed form above */
    double w = 2 * M_PI * Ahz, z = 0, v = 0, peak = 0;
    const double h = dt / 8;
    for (int64_t k = 0; k < (nt + 4000) * 8; k++) {
        double t = (double)k * h;
        double acc[4], tt[4] = {t, t + h / 2, t + h / 2, t + h};
        for (int j = 0; j < 4; j++) {
            double T = tt[j] <= (double)(nt - 1) * dt ? tt[j] : -1;
            double qdd = T < 0 ? 0
                               : -(1.0 * f / (det * W * W)) * W * W * cos(W * T);
            acc[j] = T < 0 ? 0 : psi * (f - 1.0 * qdd) / 3.0;
        }
        double k1z = v, k1v = -acc[0] - 2 * xi * w * v - w * w * z;
        double k2z = v + h / 2 * k1v,
               k2v = -acc[1] - 2 * xi * w * (v + h / 2 * k1v) -
                     w * w * (z + h / 2 * k1z);
        double k3z = v + h / 2 * k2v,
               k3v = -acc[2] - 2 * xi * w * (v + h / 2 * k2v) -
                     w * w * (z + h / 2 * k2z);
        double k4z = v + h * k3v, k4v = -acc[3] - 2 * xi * w * (v + h * k3v) -
                                        w * w * (z + h * k3z);
        z += h / 6 * (k1z + 2 * k2z + 2 * k3z + k4z);
        v += h / 6 * (k1v + 2 * k2v + 2 * k3v + k4v);
        peak = fmax(peak, fabs(z));
    }
    /* the truncation's padding differs from this tail (4000 samples): the
       residual peak of a 5 % damped oscillator is long gone either way;
       tolerance: the sampled peak, (w dt)^2 / 8 at the oscillator */
    const double tol = fmax(pow(w * dt, 2) / 8, 1e-4);
    CHECK_REL(A, w * w * peak, tol, "two-mass: A_c at %.4g Hz = the RK4 "
              "oscillator on the closed-form coupled interface acceleration "
              "(coupled elastic frequency %.4g Hz)", Ahz, W / (2 * M_PI));
    CHECK(fabs(Ahz - W / (2 * M_PI)) < 0.02 * W / (2 * M_PI), "two-mass: the "
          "maximum at the coupled mode's %.4g Hz (got %.4g)", W / (2 * M_PI),
          Ahz);
    free(F);
}

int main(void)
{
    test_rigid_step();
    test_two_mass();
    return check_done();
}
