/* test_transient.c — exact transient solvers (core/transient.c) against
 * independent references:
 *   0. the matrix exponential against closed forms (rotation, Jordan block,
 *      a diagonalisable 3 x 3 with known eigen-decomposition);
 *   a. SDOF step and ramp against the closed-form solutions (the FOH
 *      integrator is exact for piecewise-linear input: ~1e-12);
 *   b. a 3-DOF non-proportionally damped system with a full mass matrix
 *      against classical RK4 at a small step (convergence shown: the error
 *      falls 16x per halving), peaks to 1e-6;
 *   c. the coupled modal formulation (Craig-Bampton spacecraft on LV + M0
 *      modes) against the physical-coordinate planar beam model assembled
 *      here, integrated by Newmark average acceleration with step halving
 *      and Richardson extrapolation (convergence shown), peaks to 1e-4;
 *   d. bad input;
 *   e. the modal (diagonalised) path against the dense Van Loan path on
 *      the coupled problem of c. and on random systems (unsymmetric C,
 *      rigid coordinates, initial state) to 1e-9; defective and nearly
 *      defective systems fall back to the dense path (closed forms).
 */
#include "transient.h"

#include <float.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "check.h"
#include "lapack.h"

static const double PI = 3.14159265358979323846;

static double reldiff(const double *a, const double *b, size_t n);

static double maxabs(const double *x, size_t n)
{
    double m = 0.0;
    for (size_t i = 0; i < n; i++)
        m = fmax(m, fabs(x[i]));
    return m;
}

/* ---------------------------------------------------------------------- */
/* 0. matrix exponential                                                   */

static void test_expm(void)
{
    gm_err e;
    gm_err_clear(&e);
    /* rotation generator: e^{[0 w; -w 0]} = [cos w  sin w; -sin w  cos w];
     * w = 50 needs squarings */
    double ws[2] = {0.3, 50.0};
    for (int t = 0; t < 2; t++) {
        double w = ws[t], A[4] = {0, -w, w, 0}, E[4];
        int st = gm_tr_expm(2, A, 2, E, 2, &e);
        CHECK(st == GMSS_OK, "expm rotation w=%g: status %d %s", w, st,
              e.msg);
        double want[4] = {cos(w), -sin(w), sin(w), cos(w)};
        double d = 0;
        for (int k = 0; k < 4; k++)
            d = fmax(d, fabs(E[k] - want[k]));
        CHECK(d < 1e-13 * (1 + w), "expm rotation w=%g: max error %.3g", w,
              d);
    }
    /* Jordan block: e^{[a 1; 0 a]} = e^a [1 1; 0 1] (non-diagonalisable) */
    {
        double a = -1.7, A[4] = {a, 0, 1, a}, E[4];
        gm_tr_expm(2, A, 2, E, 2, &e);
        double ea = exp(a);
        CHECK(fabs(E[0] - ea) < 1e-15 && fabs(E[2] - ea) < 1e-15 &&
                  fabs(E[1]) < 1e-16 && fabs(E[3] - ea) < 1e-15,
              "expm Jordan block: [%.17g %.17g; %.17g %.17g]", E[0], E[2],
              E[1], E[3]);
    }
    /* A = V diag(l) V^-1, V = [1 1 0; 0 1 1; 0 0 1] (V^-1 = [1 -1 1; 0 1 -1;
     * 0 0 1]), l = (-3, 0.5, 8): large spread, ||A|| > theta13 */
    {
        double l[3] = {-3.0, 0.5, 8.0};
        double V[9] = {1, 0, 0, 1, 1, 0, 0, 1, 1};
        double Vi[9] = {1, 0, 0, -1, 1, 0, 1, -1, 1};
        double A[9], W[9], E[9];
        for (int i = 0; i < 3; i++)
            for (int j = 0; j < 3; j++) {
                double s = 0, s2 = 0;
                for (int k = 0; k < 3; k++) {
                    s += V[i + 3 * k] * l[k] * Vi[k + 3 * j];
                    s2 += V[i + 3 * k] * exp(l[k]) * Vi[k + 3 * j];
                }
                A[i + 3 * j] = s;
                W[i + 3 * j] = s2;
            }
        gm_tr_expm(3, A, 3, E, 3, &e);
        double d = 0;
        for (int k = 0; k < 9; k++)
            d = fmax(d, fabs(E[k] - W[k]));
        CHECK(d < 1e-13 * maxabs(W, 9),
              "expm 3x3 diagonalisable (||e^A|| = %.4g): max error %.3g",
              maxabs(W, 9), d);
    }
}

/* ---------------------------------------------------------------------- */
/* a. SDOF closed forms                                                    */

/* m x'' + c x' + k x = f, f = F0 (step at t = 0+) or r t (ramp), from rest */
static void sdof_exact(int ramp, double w, double xi, double k, double amp,
                       double t, double *x, double *v)
{
    double wd = w * sqrt(1 - xi * xi), ex = exp(-xi * w * t);
    double c = cos(wd * t), s = sin(wd * t);
    if (!ramp) {
        *x = amp / k * (1 - ex * (c + xi / sqrt(1 - xi * xi) * s));
        *v = amp / k * ex * w / sqrt(1 - xi * xi) * s;
    } else {
        double A = 2 * xi / w, Bc = (2 * xi * xi - 1) / wd;
        *x = amp / k * (t - A + ex * (A * c + Bc * s));
        /* d/dt */
        *v = amp / k *
             (1 + ex * (-xi * w * (A * c + Bc * s) + (-A * wd * s +
                                                       Bc * wd * c)));
    }
}

static void test_sdof(void)
{
    const double m = 2.0, k = 800.0, w = sqrt(k / m), dt = 0.01;
    const size_t nt = 700; /* crosses GM_TR_BLOCK boundaries */
    double xis[2] = {0.0, 0.05};
    double *F = malloc(nt * sizeof *F), *H = malloc(3 * nt * sizeof *H);
    for (int ramp = 0; ramp < 2; ramp++)
        for (int q = 0; q < 2; q++) {
            double xi = xis[q], c = 2 * xi * w * m;
            double amp = ramp ? 30.0 : 10.0;
            for (size_t i = 0; i < nt; i++)
                F[i] = ramp ? amp * dt * (double)i : amp;
            gm_tr_system sys = {.n = 1, .m = 1, .M = &m, .C = &c, .K = &k,
                                .ldm = 1, .B = NULL, .ldb = 1};
            double one = 1.0, zero = 0.0;
            /* rows: x, v, a */
            double Cx[3] = {one, zero, zero}, Cv[3] = {zero, one, zero},
                   Ca[3] = {zero, zero, one};
            size_t hr[3] = {0, 1, 2};
            double px, pv, pa, py[3];
            gm_tr_outputs out = {.peak_x = &px, .peak_v = &pv,
                                 .peak_a = &pa, .p = 3, .Cx = Cx, .Cv = Cv,
                                 .Ca = Ca, .ldc = 3, .peak_y = py, .nh = 3,
                                 .hist_rows = hr, .hist = H, .ldh = 3};
            gm_err e;
            gm_err_clear(&e);
            int st = gm_tr_lti2_run(&sys, dt, nt, F, 1, NULL, NULL, &out,
                                    &e);
            CHECK(st == GMSS_OK, "SDOF %s xi=%g: status %d %s",
                  ramp ? "ramp" : "step", xi, st, e.msg);
            double ex = 0, ev = 0, ea = 0, pxw = 0, pvw = 0, paw = 0;
            for (size_t i = 0; i < nt; i++) {
                double t = dt * (double)i, xw, vw;
                sdof_exact(ramp, w, xi, k, amp, t, &xw, &vw);
                if (!ramp && i == 0)
                    vw = 0.0;
                double aw = (F[i] - c * vw - k * xw) / m;
                ex = fmax(ex, fabs(H[0 + 3 * i] - xw));
                ev = fmax(ev, fabs(H[1 + 3 * i] - vw));
                ea = fmax(ea, fabs(H[2 + 3 * i] - aw));
                pxw = fmax(pxw, fabs(xw));
                pvw = fmax(pvw, fabs(vw));
                paw = fmax(paw, fabs(aw));
            }
            CHECK(ex <= 1e-12 * pxw && ev <= 1e-12 * pvw && ea <= 1e-12 * paw,
                  "SDOF %s xi=%g: history errors x %.2g v %.2g a %.2g "
                  "(relative to peaks %.4g %.4g %.4g)",
                  ramp ? "ramp" : "step", xi, ex / pxw, ev / pvw, ea / paw,
                  pxw, pvw, paw);
            CHECK_REL(px, pxw, 1e-12, "SDOF %s xi=%g: peak |x|",
                      ramp ? "ramp" : "step", xi);
            CHECK_REL(pv, pvw, 1e-12, "SDOF %s xi=%g: peak |x'|",
                      ramp ? "ramp" : "step", xi);
            CHECK_REL(pa, paw, 1e-12, "SDOF %s xi=%g: peak |x''|",
                      ramp ? "ramp" : "step", xi);
            /* the peak of x is screened in single precision and
             * recomputed in double by a dot product, y's row by dgemm
             * (histories): equal up to the summation order (issue 20) */
            CHECK(fabs(py[0] - px) <= 4 * DBL_EPSILON * px && py[1] == pv &&
                      fabs(py[2] - pa) <= 1e-13 * pa,
                  "SDOF %s xi=%g: output rows reproduce the DOF peaks "
                  "(x %.3g, a %.3g relative)",
                  ramp ? "ramp" : "step", xi, (py[0] - px) / px,
                  (py[2] - pa) / pa);
        }
    free(F);
    free(H);
}

/* ---------------------------------------------------------------------- */
/* b. 3-DOF, full M, non-proportional damping, against RK4                 */

enum { N3 = 3, M3 = 2 };
static const double M3m[9] = {2.0, 0.3, 0.0, 0.3, 1.5, 0.2, 0.0, 0.2, 1.0};
static const double K3m[9] = {3000, -1200, 0, -1200, 2000, -800, 0, -800, 800};
/* one dashpot to ground at DOF 0 and one between DOF 1 and 2 */
static const double C3m[9] = {9.0, 0, 0, 0, 0.8, -0.8, 0, -0.8, 0.8};
static const double B3m[6] = {1.0, 0.0, 0.5, 0.0, 0.0, 1.0};

static void inv3(const double *a, double *r)
{
    double det = a[0] * (a[4] * a[8] - a[7] * a[5]) -
                 a[3] * (a[1] * a[8] - a[7] * a[2]) +
                 a[6] * (a[1] * a[5] - a[4] * a[2]);
    r[0] = (a[4] * a[8] - a[7] * a[5]) / det;
    r[3] = -(a[3] * a[8] - a[6] * a[5]) / det;
    r[6] = (a[3] * a[7] - a[6] * a[4]) / det;
    r[1] = -(a[1] * a[8] - a[7] * a[2]) / det;
    r[4] = (a[0] * a[8] - a[6] * a[2]) / det;
    r[7] = -(a[0] * a[7] - a[6] * a[1]) / det;
    r[2] = (a[1] * a[5] - a[4] * a[2]) / det;
    r[5] = -(a[0] * a[5] - a[3] * a[2]) / det;
    r[8] = (a[0] * a[4] - a[3] * a[1]) / det;
}

/* accel = M^-1 (B f - C v - K x) */
static void eom3(const double *Mi, const double *x, const double *v,
                 const double *f, double *a)
{
    double r[3];
    for (int i = 0; i < 3; i++) {
        r[i] = 0;
        for (int j = 0; j < 2; j++)
            r[i] += B3m[i + 3 * j] * f[j];
        for (int j = 0; j < 3; j++)
            r[i] -= C3m[i + 3 * j] * v[j] + K3m[i + 3 * j] * x[j];
    }
    for (int i = 0; i < 3; i++) {
        a[i] = 0;
        for (int j = 0; j < 3; j++)
            a[i] += Mi[i + 3 * j] * r[j];
    }
}

static double force3(int j, size_t k, double dt)
{
    double t = dt * (double)k;
    if (j == 0)
        return 100.0 * sin(31.0 * t) * exp(-2.0 * t) + (k % 7 == 3 ? 20.0 : 0);
    return t < 0.05 ? 4000.0 * t : 200.0 * cos(5.0 * t);
}

/* RK4 with nsub substeps per sample interval, f linear within the interval.
 * Writes x, v, a at every sample (3 x nt each). */
static void rk4_3dof(double dt, size_t nt, const double *F, int nsub,
                     double *X, double *V, double *Acc)
{
    double Mi[9];
    inv3(M3m, Mi);
    double x[3] = {0}, v[3] = {0}, h = dt / nsub;
    for (size_t k = 0; k < nt; k++) {
        double a[3];
        eom3(Mi, x, v, F + 2 * k, a);
        memcpy(X + 3 * k, x, sizeof x);
        memcpy(V + 3 * k, v, sizeof v);
        memcpy(Acc + 3 * k, a, sizeof a);
        if (k + 1 == nt)
            break;
        const double *f0 = F + 2 * k, *f1 = F + 2 * (k + 1);
        for (int s = 0; s < nsub; s++) {
            double tau[3] = {(double)s / nsub, (s + 0.5) / nsub,
                             (double)(s + 1) / nsub};
            double fs[3][2];
            for (int q = 0; q < 3; q++)
                for (int j = 0; j < 2; j++)
                    fs[q][j] = f0[j] + (f1[j] - f0[j]) * tau[q];
            double k1x[3], k1v[3], k2x[3], k2v[3], k3x[3], k3v[3], k4x[3],
                k4v[3], xt[3], vt[3];
            memcpy(k1x, v, sizeof v);
            eom3(Mi, x, v, fs[0], k1v);
            for (int i = 0; i < 3; i++) {
                xt[i] = x[i] + 0.5 * h * k1x[i];
                vt[i] = v[i] + 0.5 * h * k1v[i];
            }
            memcpy(k2x, vt, sizeof vt);
            eom3(Mi, xt, vt, fs[1], k2v);
            for (int i = 0; i < 3; i++) {
                xt[i] = x[i] + 0.5 * h * k2x[i];
                vt[i] = v[i] + 0.5 * h * k2v[i];
            }
            memcpy(k3x, vt, sizeof vt);
            eom3(Mi, xt, vt, fs[1], k3v);
            for (int i = 0; i < 3; i++) {
                xt[i] = x[i] + h * k3x[i];
                vt[i] = v[i] + h * k3v[i];
            }
            memcpy(k4x, vt, sizeof vt);
            eom3(Mi, xt, vt, fs[2], k4v);
            for (int i = 0; i < 3; i++) {
                x[i] += h / 6 * (k1x[i] + 2 * k2x[i] + 2 * k3x[i] + k4x[i]);
                v[i] += h / 6 * (k1v[i] + 2 * k2v[i] + 2 * k3v[i] + k4v[i]);
            }
        }
    }
}

static void peaks3(const double *X, size_t nt, double *pk)
{
    for (int i = 0; i < 3; i++) {
        pk[i] = 0;
        for (size_t k = 0; k < nt; k++)
            pk[i] = fmax(pk[i], fabs(X[i + 3 * k]));
    }
}

static void test_3dof(void)
{
    const double dt = 0.002;
    const size_t nt = 1500;
    double *F = malloc(2 * nt * sizeof *F);
    for (size_t k = 0; k < nt; k++)
        for (int j = 0; j < 2; j++)
            F[j + 2 * k] = force3(j, k, dt);

    /* exact, with two output combinations */
    double Cx[6] = {1.0, 0.0, -2.0, 0.5, 0.0, 3.0};
    double Cv[6] = {0.0, 0.1, 0.2, 0.0, 0.0, 0.0};
    double Ca[6] = {0.0, 1.0, 0.0, 0.0, 0.01, 0.0};
    double px[3], pv[3], pa[3], py[2];
    size_t pkx[3];
    gm_tr_system sys = {.n = 3, .m = 2, .M = M3m, .C = C3m, .K = K3m,
                        .ldm = 3, .B = B3m, .ldb = 3};
    gm_tr_outputs out = {.peak_x = px, .peak_v = pv, .peak_a = pa,
                         .peak_k_x = pkx, .p = 2, .Cx = Cx, .Cv = Cv,
                         .Ca = Ca, .ldc = 2, .peak_y = py};
    gm_err e;
    gm_err_clear(&e);
    int st = gm_tr_lti2_run(&sys, dt, nt, F, 2, NULL, NULL, &out, &e);
    CHECK(st == GMSS_OK, "3-DOF exact: status %d %s", st, e.msg);

    /* RK4 references at 8, 16, 32 substeps per sample */
    int subs[3] = {8, 16, 32};
    double ref[3][4][3]; /* [run][x v a y][dof] */
    double *X = malloc(3 * nt * sizeof *X), *V = malloc(3 * nt * sizeof *V),
           *Acc = malloc(3 * nt * sizeof *Acc),
           *Y = malloc(3 * nt * sizeof *Y);
    double errs[3] = {0};
    for (int r = 0; r < 3; r++) {
        rk4_3dof(dt, nt, F, subs[r], X, V, Acc);
        peaks3(X, nt, ref[r][0]);
        peaks3(V, nt, ref[r][1]);
        peaks3(Acc, nt, ref[r][2]);
        for (size_t k = 0; k < nt; k++) {
            for (int o = 0; o < 2; o++) {
                double y = 0;
                for (int j = 0; j < 3; j++)
                    y += Cx[o + 2 * j] * X[j + 3 * k] +
                         Cv[o + 2 * j] * V[j + 3 * k] +
                         Ca[o + 2 * j] * Acc[j + 3 * k];
                Y[o + 3 * k] = y;
            }
            Y[2 + 3 * k] = 0;
        }
        peaks3(Y, nt, ref[r][3]);
        for (int q = 0; q < 3; q++) {
            const double *got = q == 0 ? px : q == 1 ? pv : pa;
            for (int i = 0; i < 3; i++)
                errs[r] = fmax(errs[r],
                               fabs(got[i] - ref[r][q][i]) / ref[r][q][i]);
        }
    }
    printf("# 3-DOF: max relative peak difference exact vs RK4 at "
           "dt/8, dt/16, dt/32: %.3g %.3g %.3g\n",
           errs[0], errs[1], errs[2]);
    /* the RK4 reference converges (4th order: the difference shrinks ~16x
     * per halving) toward the exact solver: proves both */
    CHECK(errs[1] < errs[0] / 8 && errs[2] < errs[1] / 8,
          "3-DOF: RK4 converges to the exact peaks at 4th order (%.3g -> "
          "%.3g -> %.3g)",
          errs[0], errs[1], errs[2]);
    const char *qn[3] = {"x", "x'", "x''"};
    for (int q = 0; q < 3; q++) {
        const double *got = q == 0 ? px : q == 1 ? pv : pa;
        for (int i = 0; i < 3; i++)
            CHECK_REL(got[i], ref[2][q][i], 1e-6,
                      "3-DOF: peak |%s_%d| vs RK4 (dt/32)", qn[q], i);
    }
    for (int o = 0; o < 2; o++)
        CHECK_REL(py[o], ref[2][3][o], 1e-6,
                  "3-DOF: peak |y_%d| (Cx x + Cv x' + Ca x'') vs RK4", o);
    /* peak sample index: the RK4 history at that sample is the peak */
    rk4_3dof(dt, nt, F, 32, X, V, Acc);
    for (int i = 0; i < 3; i++)
        CHECK_REL(fabs(X[i + 3 * pkx[i]]), ref[2][0][i], 1e-6,
                  "3-DOF: peak_k_x[%d] = %zu is where the peak is", i,
                  pkx[i]);

    /* initial conditions: free decay from x0, v0 vs RK4 */
    {
        double x0[3] = {0.01, -0.02, 0.005}, v0[3] = {0.0, 0.3, -0.1};
        double *F0 = calloc(2 * nt, sizeof *F0);
        double pxi[3];
        gm_tr_outputs o2 = {.peak_x = pxi};
        /* reference: RK4 started from x0, v0 (copy of the loop above) */
        double Mi[9];
        inv3(M3m, Mi);
        double x[3], v[3], h = dt / 32, pk[3] = {0};
        memcpy(x, x0, sizeof x);
        memcpy(v, v0, sizeof v);
        for (size_t k = 0; k < nt; k++) {
            for (int i = 0; i < 3; i++)
                pk[i] = fmax(pk[i], fabs(x[i]));
            for (int s = 0; s < 32; s++) {
                double f[2] = {0, 0}, k1v[3], k2v[3], k3v[3], k4v[3],
                       xt[3], vt[3], k2x[3], k3x[3], k4x[3];
                eom3(Mi, x, v, f, k1v);
                for (int i = 0; i < 3; i++) {
                    xt[i] = x[i] + 0.5 * h * v[i];
                    vt[i] = v[i] + 0.5 * h * k1v[i];
                }
                memcpy(k2x, vt, sizeof vt);
                eom3(Mi, xt, vt, f, k2v);
                for (int i = 0; i < 3; i++) {
                    xt[i] = x[i] + 0.5 * h * k2x[i];
                    vt[i] = v[i] + 0.5 * h * k2v[i];
                }
                memcpy(k3x, vt, sizeof vt);
                eom3(Mi, xt, vt, f, k3v);
                for (int i = 0; i < 3; i++) {
                    xt[i] = x[i] + h * k3x[i];
                    vt[i] = v[i] + h * k3v[i];
                }
                memcpy(k4x, vt, sizeof vt);
                eom3(Mi, xt, vt, f, k4v);
                for (int i = 0; i < 3; i++) {
                    x[i] += h / 6 * (v[i] + 2 * k2x[i] + 2 * k3x[i] + k4x[i]);
                    v[i] += h / 6 * (k1v[i] + 2 * k2v[i] + 2 * k3v[i] +
                                     k4v[i]);
                }
            }
        }
        st = gm_tr_lti2_run(&sys, dt, nt, F0, 2, x0, v0, &o2, &e);
        CHECK(st == GMSS_OK, "3-DOF free decay: status %d", st);
        for (int i = 0; i < 3; i++)
            CHECK_REL(pxi[i], pk[i], 1e-6,
                      "3-DOF free decay from x0, v0: peak |x_%d| vs RK4", i);
        free(F0);
    }
    free(X);
    free(V);
    free(Acc);
    free(Y);
    free(F);
}

/* ---------------------------------------------------------------------- */
/* c. coupled modal formulation vs the physical planar beam model          */

/* Planar beam along x, DOFs per node (u, v, theta).  Element stiffness:
 * bar EA/h on u, Euler-Bernoulli on (v, theta); lumped mass m_e/2 per node
 * on u and v, rotary m_e h^2 / 24 per node (m_e/2 times h^2/12). */
static void add_beam(double *K, double *M, size_t ld, size_t a, size_t b,
                     double EA, double EI, double rhoA, double h)
{
    size_t d[6] = {3 * a, 3 * a + 1, 3 * a + 2, 3 * b, 3 * b + 1, 3 * b + 2};
    double ke[36] = {0};
    double ka = EA / h, kb = EI / (h * h * h);
    ke[0 + 6 * 0] = ka, ke[3 + 6 * 3] = ka;
    ke[0 + 6 * 3] = ke[3 + 6 * 0] = -ka;
    int bi[4] = {1, 2, 4, 5};
    double kbe[16] = {12,     6 * h,     -12,     6 * h,
                      6 * h,  4 * h * h, -6 * h,  2 * h * h,
                      -12,    -6 * h,    12,      -6 * h,
                      6 * h,  2 * h * h, -6 * h,  4 * h * h};
    for (int i = 0; i < 4; i++)
        for (int j = 0; j < 4; j++)
            ke[bi[i] + 6 * bi[j]] = kb * kbe[i + 4 * j];
    for (int i = 0; i < 6; i++)
        for (int j = 0; j < 6; j++)
            K[d[i] + ld * d[j]] += ke[i + 6 * j];
    double me = rhoA * h;
    for (int e2 = 0; e2 < 2; e2++) {
        size_t n0 = e2 ? 3 * b : 3 * a;
        M[n0 + ld * n0] += me / 2;
        M[n0 + 1 + ld * (n0 + 1)] += me / 2;
        M[n0 + 2 + ld * (n0 + 2)] += me / 2 * h * h / 12;
    }
}

/* generalized symmetric eigenproblem K v = w M v, vectors M-normalised */
static int sygv(size_t n, const double *K, const double *M, double *w,
                double *V)
{
    gm_lapack_int in = (gm_lapack_int)n, one = 1, info = 0, lwork = -1,
                  liwork = -1, iwq;
    double *B = malloc(n * n * sizeof *B), wq;
    memcpy(V, K, n * n * sizeof *V);
    memcpy(B, M, n * n * sizeof *B);
    dsygvd_(&one, "V", "U", &in, V, &in, B, &in, w, &wq, &lwork, &iwq,
            &liwork, &info, 1, 1);
    lwork = (gm_lapack_int)wq;
    liwork = iwq;
    double *work = malloc((size_t)lwork * sizeof *work);
    gm_lapack_int *iwork = malloc((size_t)liwork * sizeof *iwork);
    dsygvd_(&one, "V", "U", &in, V, &in, B, &in, w, work, &lwork, iwork,
            &liwork, &info, 1, 1);
    free(work);
    free(iwork);
    free(B);
    return (int)info;
}

/* The model */
enum {
    NLV = 6,                 /* LV nodes 0..5, node 5 = interface */
    NSC = 2,                 /* spacecraft nodes 6, 7 */
    NDOF = 3 * (NLV + NSC),  /* 24 */
    NLVD = 3 * NLV,          /* 18 LV DOF */
    NI = 3,                  /* interface DOF 15, 16, 17 */
    NO = 3 * NSC,            /* 6 spacecraft DOF besides the interface */
    NSCD = NI + NO,          /* 9 spacecraft DOF (local: i first) */
    IFC = 3 * (NLV - 1),     /* first interface DOF */
    NOUT = 4                 /* physical outputs */
};
static const double LV_H = 2.0, LV_EA = 2e8, LV_EI = 5e7, LV_RHOA = 200;
static const double SC_H = 1.0, SC_EA = 5e7, SC_EI = 2e6, SC_RHOA = 50;
static const double SC_TIP = 100.0, SC_TIPROT = 10.0;
static const double XI_LV = 0.02, XI_SC = 0.03;
/* a frequency with lambda below this times the largest is a rigid-body
 * mode of the free-free LV (its exact value is 0) */
static const double RIGID_REL = 1e-10;

typedef struct model {
    double K[NDOF * NDOF], M[NDOF * NDOF], C[NDOF * NDOF];
    /* coupled-formulation data */
    double Omega[NLVD], xiL[NLVD], Phi[NLVD * NLVD], MLV0[NLVD * NLVD];
    double Psi[NI * NLVD];
    double omega_s[NO], xis[NO], phis[NO * NO], phiRo[NO * NI];
    double Moo[NO * NO], Mii[NI * NI], msi[NO * NI];
    double M0[NI * NI];
} model;

static int build_model(model *md, const double *M0)
{
    memset(md, 0, sizeof *md);
    double KLV[NLVD * NLVD] = {0}, MLV[NLVD * NLVD] = {0};
    double KSC[NSCD * NSCD] = {0}, MSC[NSCD * NSCD] = {0};
    for (size_t e2 = 0; e2 + 1 < NLV; e2++)
        add_beam(KLV, MLV, NLVD, e2, e2 + 1, LV_EA, LV_EI, LV_RHOA, LV_H);
    for (size_t e2 = 0; e2 < NSC; e2++) /* local nodes 0 = interface */
        add_beam(KSC, MSC, NSCD, e2, e2 + 1, SC_EA, SC_EI, SC_RHOA, SC_H);
    MSC[(NSCD - 3) * (NSCD + 1)] += SC_TIP;
    MSC[(NSCD - 2) * (NSCD + 1)] += SC_TIP;
    MSC[(NSCD - 1) * (NSCD + 1)] += SC_TIPROT;
    /* physical assembly: SC local DOF d -> global IFC + d */
    for (size_t j = 0; j < NLVD; j++)
        for (size_t i = 0; i < NLVD; i++) {
            md->K[i + NDOF * j] += KLV[i + NLVD * j];
            md->M[i + NDOF * j] += MLV[i + NLVD * j];
        }
    for (size_t j = 0; j < NSCD; j++)
        for (size_t i = 0; i < NSCD; i++) {
            md->K[IFC + i + NDOF * (IFC + j)] += KSC[i + NSCD * j];
            md->M[IFC + i + NDOF * (IFC + j)] += MSC[i + NSCD * j];
        }

    /* LV + M0 modes */
    memcpy(md->MLV0, MLV, sizeof MLV);
    memcpy(md->M0, M0, sizeof md->M0);
    for (size_t j = 0; j < NI; j++)
        for (size_t i = 0; i < NI; i++)
            md->MLV0[IFC + i + NLVD * (IFC + j)] += M0[i + NI * j];
    double lam[NLVD];
    if (sygv(NLVD, KLV, md->MLV0, lam, md->Phi))
        return -1;
    for (size_t l = 0; l < NLVD; l++) {
        double lm = lam[l] < RIGID_REL * lam[NLVD - 1] ? 0.0 : lam[l];
        md->Omega[l] = sqrt(lm);
        md->xiL[l] = lm > 0 ? XI_LV : 0.0;
        for (size_t i = 0; i < NI; i++)
            md->Psi[i + NI * l] = md->Phi[IFC + i + NLVD * l];
    }
    /* spacecraft cantilevered at the interface: phi_R = -Koo^-1 Koi */
    double Koo[NO * NO], Kt[NO * NO];
    for (size_t j = 0; j < NO; j++)
        for (size_t i = 0; i < NO; i++) {
            Koo[i + NO * j] = KSC[NI + i + NSCD * (NI + j)];
            md->Moo[i + NO * j] = MSC[NI + i + NSCD * (NI + j)];
        }
    for (size_t j = 0; j < NI; j++)
        for (size_t i = 0; i < NO; i++)
            md->phiRo[i + NO * j] = -KSC[NI + i + NSCD * j];
    memcpy(Kt, Koo, sizeof Kt);
    gm_lapack_int n6 = NO, n3 = NI, ipiv[NO], info;
    dgesv_(&n6, &n3, Kt, &n6, ipiv, md->phiRo, &n6, &info);
    if (info)
        return -2;
    double w2[NO];
    if (sygv(NO, Koo, md->Moo, w2, md->phis))
        return -3;
    for (size_t s = 0; s < NO; s++) {
        md->omega_s[s] = sqrt(w2[s]);
        md->xis[s] = XI_SC;
    }
    /* full phi_R (9 x 3) = [I; phiRo];  M_ii = phi_R^T M_SC phi_R,
     * m_si = phi_s^T (M_oi + M_oo phi_Ro) */
    double phR[NSCD * NI] = {0};
    for (size_t j = 0; j < NI; j++) {
        phR[j + NSCD * j] = 1.0;
        for (size_t i = 0; i < NO; i++)
            phR[NI + i + NSCD * j] = md->phiRo[i + NO * j];
    }
    for (size_t a = 0; a < NI; a++)
        for (size_t b2 = 0; b2 < NI; b2++) {
            double s = 0;
            for (size_t i = 0; i < NSCD; i++)
                for (size_t j = 0; j < NSCD; j++)
                    s += phR[i + NSCD * a] * MSC[i + NSCD * j] *
                         phR[j + NSCD * b2];
            md->Mii[a + NI * b2] = s;
        }
    for (size_t s = 0; s < NO; s++)
        for (size_t a = 0; a < NI; a++) {
            double v = 0;
            for (size_t i = 0; i < NO; i++)
                for (size_t j = 0; j < NSCD; j++)
                    v += md->phis[i + NO * s] * MSC[NI + i + NSCD * j] *
                         phR[j + NSCD * a];
            md->msi[s + NO * a] = v;
        }

    /* damping, modal in each substructure, made physical:
     * LV: C_LV = (M_LV0 Phi) diag(2 xi Omega) (M_LV0 Phi)^T, exact since all
     * 18 LV + M0 modes are kept (Q = Phi^T M_LV0 u_LV);
     * SC: C_SC = D^T diag(2 xi_s omega_s) D, D = phi_s^T M_oo [-phi_Ro  I]
     * (q_s = D u_SC). */
    double MP[NLVD * NLVD];
    for (size_t i = 0; i < NLVD; i++)
        for (size_t l = 0; l < NLVD; l++) {
            double s = 0;
            for (size_t k = 0; k < NLVD; k++)
                s += md->MLV0[i + NLVD * k] * md->Phi[k + NLVD * l];
            MP[i + NLVD * l] = s;
        }
    for (size_t i = 0; i < NLVD; i++)
        for (size_t j = 0; j < NLVD; j++) {
            double s = 0;
            for (size_t l = 0; l < NLVD; l++)
                s += MP[i + NLVD * l] * 2 * md->xiL[l] * md->Omega[l] *
                     MP[j + NLVD * l];
            md->C[i + NDOF * j] += s;
        }
    double D[NO * NSCD];
    for (size_t s = 0; s < NO; s++) {
        double pm[NO];
        for (size_t j = 0; j < NO; j++) {
            pm[j] = 0;
            for (size_t i = 0; i < NO; i++)
                pm[j] += md->phis[i + NO * s] * md->Moo[i + NO * j];
        }
        for (size_t a = 0; a < NI; a++) {
            double v = 0;
            for (size_t j = 0; j < NO; j++)
                v -= pm[j] * md->phiRo[j + NO * a];
            D[s + NO * a] = v;
        }
        for (size_t j = 0; j < NO; j++)
            D[s + NO * (NI + j)] = pm[j];
    }
    for (size_t i = 0; i < NSCD; i++)
        for (size_t j = 0; j < NSCD; j++) {
            double v = 0;
            for (size_t s = 0; s < NO; s++)
                v += D[s + NO * i] * 2 * md->xis[s] * md->omega_s[s] *
                     D[s + NO * j];
            md->C[IFC + i + NDOF * (IFC + j)] += v;
        }
    return 0;
}

/* physical output rows over the 9 SC-local DOFs (element end forces of the
 * SC root element, node 5 - node 6): 0 axial force, 1 bending moment at the
 * interface end. */
static void root_force_rows(double E[2][NSCD])
{
    memset(E, 0, 2 * NSCD * sizeof(double));
    double h = SC_H, kb = SC_EI / (h * h * h);
    E[0][0] = -SC_EA / h;
    E[0][3] = SC_EA / h;
    E[1][1] = kb * 6 * h;
    E[1][2] = kb * 4 * h * h;
    E[1][4] = -kb * 6 * h;
    E[1][5] = kb * 2 * h * h;
}

enum { TIPU = NO - 3, TIPV = NO - 2 }; /* tip node u, v among the o DOF */

static double force_c(int j, size_t k, double dt)
{
    double t = dt * (double)k;
    if (j == 0) /* thrust, ux at node 0: ramp to 2e5 in 20 ms */
        return t < 0.02 ? 2e5 * t / 0.02 : 2e5;
    /* lateral half-sine 1e5, 30 ms, uy at node 0 */
    return t < 0.03 ? 1e5 * sin(PI * t / 0.03) : 0.0;
}

/* Engine cut-off (issue 15): the event starts under a steady thrust 2e5
 * on ux and a steady side load 3e4 on uy at node 0, both in force since
 * long before t = 0 (the structure in its quasi-static equilibrium: steady
 * rigid-body acceleration, elastic deflection in equilibrium with the
 * inertia loads); at 50 ms both fall linearly to 0 in 20 ms. */
static double force_cut(int j, size_t k, double dt)
{
    double t = dt * (double)k, f0 = j == 0 ? 2e5 : 3e4;
    if (t <= 0.05)
        return f0;
    return t < 0.07 ? f0 * (0.07 - t) / 0.02 : 0.0;
}

typedef double (*force_fn)(int j, size_t k, double dt);

/* The physical model's quasi-static equilibrium under the constant load
 * f0 = fc(., 0): its own eigen-solution (dsygvd of K, M: 3 rigid-body
 * modes, 21 elastic), steady rigid acceleration a = Phi_R Phi_R^T f0 and
 * the elastic deflection sum_j phi_j phi_j^T f0 / lambda_j (no part along
 * the rigid modes).  Independent of the coupled modal formulation. */
static int phys_static(const model *md, force_fn fc, double dt, double *u0,
                       double *a0)
{
    static double V[NDOF * NDOF];
    double w[NDOF], f0[NDOF] = {0};
    f0[0] = fc(0, 0, dt);
    f0[1] = fc(1, 0, dt);
    if (sygv(NDOF, md->K, md->M, w, V))
        return -1;
    memset(u0, 0, NDOF * sizeof *u0);
    memset(a0, 0, NDOF * sizeof *a0);
    for (size_t j = 0; j < NDOF; j++) {
        const double *v = V + NDOF * j;
        double pf = v[0] * f0[0] + v[1] * f0[1];
        int rigid = j < 3;
        if (rigid != (w[j] < RIGID_REL * w[NDOF - 1]))
            return -2; /* not exactly 3 rigid-body modes */
        for (size_t i = 0; i < NDOF; i++) {
            if (rigid)
                a0[i] += v[i] * pf;
            else
                u0[i] += v[i] * pf / w[j];
        }
    }
    return 0;
}

/* reference quantities per sample, in this order */
enum { R_Q = 0, R_RI = NO, R_PH = NO + NI, R_QL = NO + NI + NOUT,
       NREF = NO + NI + NOUT + NLVD };

/* Newmark average acceleration on the physical model, nsub substeps per
 * sample, f linear within a sample interval; writes NREF x nt. */
static void newmark_phys(const model *md, double dt, size_t nt, int nsub,
                         force_fn fc, const double *u0, const double *a0,
                         double *R)
{
    double h = dt / nsub, Ke[NDOF * NDOF], u[NDOF] = {0}, v[NDOF] = {0},
           a[NDOF] = {0}, Mf[NDOF * NDOF];
    if (u0)
        memcpy(u, u0, sizeof u);
    gm_lapack_int n = NDOF, one = 1, ipiv[NDOF], ipm[NDOF], info;
    for (size_t k = 0; k < NDOF * NDOF; k++)
        Ke[k] = md->K[k] + 4 / (h * h) * md->M[k] + 2 / h * md->C[k];
    dgetrf_(&n, &n, Ke, &n, ipiv, &info);
    memcpy(Mf, md->M, sizeof Mf);
    dgetrf_(&n, &n, Mf, &n, ipm, &info);
    /* a0 = M^-1 f0 (at rest), or the static state's steady acceleration */
    if (a0)
        memcpy(a, a0, sizeof a);
    else {
        a[0] = fc(0, 0, dt);
        a[1] = fc(1, 0, dt);
        dgetrs_("N", &n, &one, Mf, &n, ipm, a, &n, &info, 1);
    }
    double E[2][NSCD];
    root_force_rows(E);
    for (size_t k = 0; k < nt; k++) {
        double *r = R + NREF * k;
        /* q_s = phi_s^T M_oo (u_o - phi_Ro u_i) */
        double du[NO];
        for (size_t i = 0; i < NO; i++) {
            du[i] = u[IFC + NI + i];
            for (size_t j = 0; j < NI; j++)
                du[i] -= md->phiRo[i + NO * j] * u[IFC + j];
        }
        for (size_t s = 0; s < NO; s++) {
            double q = 0;
            for (size_t i = 0; i < NO; i++)
                for (size_t j = 0; j < NO; j++)
                    q += md->phis[i + NO * s] * md->Moo[i + NO * j] * du[j];
            r[R_Q + s] = q;
        }
        for (size_t i = 0; i < NI; i++)
            r[R_RI + i] = a[IFC + i];
        for (int o = 0; o < 2; o++) {
            double f = 0;
            for (size_t d = 0; d < NSCD; d++)
                f += E[o][d] * u[IFC + d];
            r[R_PH + o] = f;
        }
        r[R_PH + 2] = a[IFC + NI + TIPV];
        r[R_PH + 3] = a[IFC + NI + TIPU];
        for (size_t l = 0; l < NLVD; l++) {
            double q = 0;
            for (size_t i = 0; i < NLVD; i++)
                for (size_t j = 0; j < NLVD; j++)
                    q += md->Phi[i + NLVD * l] * md->MLV0[i + NLVD * j] *
                         u[j];
            r[R_QL + l] = q;
        }
        if (k + 1 == nt)
            break;
        for (int s = 0; s < nsub; s++) {
            double tau = (double)(s + 1) / nsub, rhs[NDOF] = {0}, t1[NDOF],
                   t2[NDOF];
            for (int j = 0; j < 2; j++)
                rhs[j] = fc(j, k, dt) + (fc(j, k + 1, dt) - fc(j, k, dt)) * tau;
            for (size_t i = 0; i < NDOF; i++) {
                t1[i] = 4 / (h * h) * u[i] + 4 / h * v[i] + a[i];
                t2[i] = 2 / h * u[i] + v[i];
            }
            for (size_t j = 0; j < NDOF; j++)
                for (size_t i = 0; i < NDOF; i++)
                    rhs[i] += md->M[i + NDOF * j] * t1[j] +
                              md->C[i + NDOF * j] * t2[j];
            dgetrs_("N", &n, &one, Ke, &n, ipiv, rhs, &n, &info, 1);
            for (size_t i = 0; i < NDOF; i++) {
                double un = rhs[i];
                double an = 4 / (h * h) * (un - u[i]) - 4 / h * v[i] - a[i];
                v[i] = 2 / h * (un - u[i]) - v[i];
                a[i] = an;
                u[i] = un;
            }
        }
    }
}

/* start: GM_TR_START_REST with the lift-off forcing force_c, or
 * GM_TR_START_STATIC with the cut-off forcing force_cut from the physical
 * model's own quasi-static equilibrium (issue 15) */
static void test_coupled_case(const char *name, const double *M0, int start)
{
    force_fn fc = start == GM_TR_START_STATIC ? force_cut : force_c;
    static model md;
    int rc = build_model(&md, M0);
    CHECK(rc == 0, "coupled %s: model built (rc %d)", name, rc);
    if (rc)
        return;
    const double dt = 1e-3;
    const size_t nt = 600;
    /* the model's sanity: 3 rigid LV + M0 modes, first elastic mode */
    int nrig = 0;
    for (size_t l = 0; l < NLVD; l++)
        nrig += md.Omega[l] == 0.0;
    CHECK(nrig == 3, "coupled %s: LV + M0 has 3 rigid-body modes (got %d); "
          "first elastic %.3f Hz, SC fundamental %.3f Hz, SC top %.1f Hz",
          name, nrig, md.Omega[3] / (2 * PI), md.omega_s[0] / (2 * PI),
          md.omega_s[NO - 1] / (2 * PI));

    /* LV modal forcing F_l = Phi^T f (f at node 0: ux, uy) */
    double *F = malloc(NLVD * nt * sizeof *F);
    for (size_t k = 0; k < nt; k++)
        for (size_t l = 0; l < NLVD; l++)
            F[l + NLVD * k] = md.Phi[0 + NLVD * l] * fc(0, k, dt) +
                              md.Phi[1 + NLVD * l] * fc(1, k, dt);

    /* physical output maps in coupled coordinates {Q (18); q (6)} */
    const size_t N = NLVD + NO;
    double Cx[NOUT * (NLVD + NO)] = {0}, Ca[NOUT * (NLVD + NO)] = {0};
    double E[2][NSCD];
    root_force_rows(E);
    for (int o = 0; o < 2; o++) /* element force = E [0; phi_s] q */
        for (size_t s = 0; s < NO; s++) {
            double v = 0;
            for (size_t i = 0; i < NO; i++)
                v += E[o][NI + i] * md.phis[i + NO * s];
            Cx[o + NOUT * (NLVD + s)] = v;
        }
    /* tip absolute acceleration = phi_R,tip Psi Q'' + phi_s,tip q'' */
    size_t tip[2] = {TIPV, TIPU};
    for (int o = 0; o < 2; o++) {
        for (size_t l = 0; l < NLVD; l++) {
            double v = 0;
            for (size_t j = 0; j < NI; j++)
                v += md.phiRo[tip[o] + NO * j] * md.Psi[j + NI * l];
            Ca[2 + o + NOUT * l] = v;
        }
        for (size_t s = 0; s < NO; s++)
            Ca[2 + o + NOUT * (NLVD + s)] = md.phis[tip[o] + NO * s];
    }
    double pQ[NLVD], pq[NO], pRi[NI], py[NOUT], pqdd[NO], pQdd[NLVD];
    gm_tr_outputs phys = {.p = NOUT, .Cx = Cx, .Ca = Ca, .ldc = NOUT,
                          .peak_y = py};
    gm_tr_coupled cp = {.S = NO, .L = NLVD, .ni = NI,
                        .omega_s = md.omega_s, .xi_s = md.xis,
                        .m_si = md.msi, .ldmsi = NO, .M_ii = md.Mii,
                        .Omega_l = md.Omega, .xi_l = md.xiL, .Psi = md.Psi,
                        .ldpsi = NI, .M0 = md.M0, .start = start};
    gm_err e;
    gm_err_clear(&e);
    int st = gm_tr_coupled_run(&cp, dt, nt, F, NLVD, pQ, pq, pQdd, pqdd,
                               pRi, &phys, &e);
    /* what the same event gives when started from rest (gmss before issue
       15 had only that): kept to print how far off it is */
    double pRi_rest[NI], pq_rest[NO];
    if (start == GM_TR_START_STATIC) {
        gm_tr_coupled cr = cp;
        cr.start = GM_TR_START_REST;
        gm_err_clear(&e);
        int s3 = gm_tr_coupled_run(&cr, dt, nt, F, NLVD, NULL, pq_rest, NULL,
                                   NULL, pRi_rest, NULL, &e);
        CHECK(s3 == GMSS_OK, "coupled %s: from rest: status %d %s", name, s3,
              e.msg);
    }
    CHECK(st == GMSS_OK, "coupled %s: status %d %s", name, st, e.msg);
    (void)N;

    /* the modal (diagonalised) path against the dense Van Loan path on the
     * same coupled problem: every output */
    {
        double r[2][6][NLVD + NO];
        gm_tr_info inf[2];
        for (int q = 0; q < 2; q++) {
            gm_tr_outputs ph = {.p = NOUT, .Cx = Cx, .Ca = Ca, .ldc = NOUT,
                                .peak_y = r[q][5]};
            gm_err_clear(&e);
            int s2 = gm_tr_coupled_run_ex(&cp, dt, nt, F, NLVD, r[q][0],
                                          r[q][1], r[q][2], r[q][3], r[q][4],
                                          &ph, q ? GM_TR_MODAL : GM_TR_DENSE,
                                          &inf[q], &e);
            CHECK(s2 == GMSS_OK, "coupled %s: %s path status %d %s", name,
                  q ? "modal" : "dense", s2, e.msg);
        }
        size_t len[6] = {NLVD, NO, NLVD, NO, NI, NOUT};
        const char *nm[6] = {"Q", "q", "Q''", "q''", "R_i''", "physical"};
        double worst = 0;
        for (int o = 0; o < 6; o++) {
            double d = reldiff(r[1][o], r[0][o], len[o]);
            worst = fmax(worst, d);
            CHECK(d < 1e-10, "coupled %s: modal vs dense peaks of %s: %.3g",
                  name, nm[o], d);
        }
        CHECK(inf[1].method == GM_TR_MODAL && inf[1].nrigid == 3,
              "coupled %s: modal path split off the 3 rigid LV + M0 modes "
              "(%zu; rcond %.3g)",
              name, inf[1].nrigid, inf[1].rcond);
        /* the default entry point took the modal path and agrees */
        CHECK(reldiff(pq, r[1][1], NO) == 0.0 &&
                  reldiff(pRi, r[1][4], NI) == 0.0,
              "coupled %s: gm_tr_coupled_run (GM_TR_AUTO) = modal path",
              name);
        printf("# coupled %s: modal vs dense max rel. peak diff %.3g "
               "(rcond %.3g)\n",
               name, worst, inf[1].rcond);
        /* issue 20: the modal path computes only the rows of x and x''
         * whose peaks are asked for (x: Q and/or q, x'': Q'' and/or q'');
         * each subset against the dense path's full answer r[0] */
        for (int sub = 0; sub < 6; sub++) {
            /* sub 3..5: the same with the single-precision screen */
            gm_tr_method mth = sub < 3 ? GM_TR_MODAL : GM_TR_MODAL32;
            double s[5][NLVD + NO];
            double *ptr[5] = {NULL, NULL, NULL, NULL, NULL};
            if (sub % 3 == 0) /* q and Q'' only */
                ptr[1] = s[1], ptr[2] = s[2];
            else if (sub % 3 == 1) /* Q and q'' only */
                ptr[0] = s[0], ptr[3] = s[3];
            else /* R_i'' only: no x row, no x'' row */
                ptr[4] = s[4];
            gm_tr_info is;
            gm_err_clear(&e);
            int s5 = gm_tr_coupled_run_ex(&cp, dt, nt, F, NLVD, ptr[0],
                                          ptr[1], ptr[2], ptr[3], ptr[4],
                                          NULL, mth, &is, &e);
            CHECK(s5 == GMSS_OK && is.method == mth,
                  "coupled %s: subset %d status %d %s", name, sub, s5,
                  e.msg);
            double dsub = 0;
            for (int o = 0; o < 5; o++)
                if (ptr[o])
                    dsub = fmax(dsub, reldiff(s[o], r[0][o], len[o]));
            CHECK(dsub < 1e-10,
                  "coupled %s: modal path%s, only %s: peaks vs dense %.3g",
                  name, sub < 3 ? "" : " (single-precision screen)",
                  sub % 3 == 0 ? "q, Q''"
                  : sub % 3 == 1 ? "Q, q''"
                                 : "R_i''",
                  dsub);
        }
    }

    /* physical reference: Newmark at dt/16, dt/32, dt/64, from rest or
       from the physical model's own static equilibrium */
    double u0[NDOF], a0[NDOF];
    int stat = start == GM_TR_START_STATIC;
    if (stat) {
        int s4 = phys_static(&md, fc, dt, u0, a0);
        CHECK(s4 == 0, "coupled %s: physical static state (rc %d)", name, s4);
    }
    int subs[3] = {16, 32, 64};
    double *R[3];
    for (int r = 0; r < 3; r++) {
        R[r] = malloc(NREF * nt * sizeof *R[r]);
        newmark_phys(&md, dt, nt, subs[r], fc, stat ? u0 : NULL,
                     stat ? a0 : NULL, R[r]);
    }
    /* convergence: second order, differences fall ~4x per halving */
    double d1 = 0, d2 = 0, sc[NREF] = {0};
    for (size_t k = 0; k < NREF * nt; k++)
        sc[k % NREF] = fmax(sc[k % NREF], fabs(R[2][k]));
    for (size_t k = 0; k < NREF * nt; k++) {
        d1 = fmax(d1, fabs(R[0][k] - R[1][k]) / sc[k % NREF]);
        d2 = fmax(d2, fabs(R[1][k] - R[2][k]) / sc[k % NREF]);
    }
    CHECK(d1 / d2 > 3.5 && d1 / d2 < 4.5,
          "coupled %s: Newmark converges at 2nd order (relative history "
          "change %.3g -> %.3g, ratio %.3f)",
          name, d1, d2, d1 / d2);
    /* Richardson extrapolation of the histories, then peaks */
    double pk[NREF] = {0}, pk64[NREF] = {0};
    for (size_t k = 0; k < nt; k++)
        for (size_t i = 0; i < NREF; i++) {
            double y = (4 * R[2][i + NREF * k] - R[1][i + NREF * k]) / 3;
            pk[i] = fmax(pk[i], fabs(y));
            pk64[i] = fmax(pk64[i], fabs(R[2][i + NREF * k]));
        }
    double wq = 0, wR = 0, w64 = 0;
    for (size_t s = 0; s < NO; s++) {
        wq = fmax(wq, fabs(pq[s] - pk[R_Q + s]) / pk[R_Q + s]);
        w64 = fmax(w64, fabs(pq[s] - pk64[R_Q + s]) / pk64[R_Q + s]);
    }
    for (size_t i = 0; i < NI; i++)
        wR = fmax(wR, fabs(pRi[i] - pk[R_RI + i]) / pk[R_RI + i]);
    printf("# coupled %s: max rel. peak diff, q_s: %.3g (Newmark dt/64 "
           "alone %.3g), interface acc: %.3g\n",
           name, wq, w64, wR);
    for (size_t s = 0; s < NO; s++)
        CHECK_REL(pq[s], pk[R_Q + s], 1e-4,
                  "coupled %s: peak |q_%zu| (%.2f Hz) vs physical model", name,
                  s, md.omega_s[s] / (2 * PI));
    const char *in[3] = {"ux", "uy", "rz"};
    for (size_t i = 0; i < NI; i++)
        CHECK_REL(pRi[i], pk[R_RI + i], 1e-4,
                  "coupled %s: peak interface acceleration %s vs physical",
                  name, in[i]);
    const char *pn[NOUT] = {"SC root axial force", "SC root bending moment",
                            "SC tip absolute acc. uy",
                            "SC tip absolute acc. ux"};
    for (int o = 0; o < NOUT; o++)
        CHECK_REL(py[o], pk[R_PH + o], 1e-4, "coupled %s: peak %s vs physical",
                  name, pn[o]);
    /* the static start fixes no rigid-body position (the physical state has
       none along the whole structure's rigid modes, the coupled one none
       along the LV + M0 rigid modes): only the elastic Q_l compare */
    double wl = 0;
    for (size_t l = stat ? 3 : 0; l < NLVD; l++)
        wl = fmax(wl, fabs(pQ[l] - pk[R_QL + l]) / pk[R_QL + l]);
    CHECK(wl < 1e-4, "coupled %s: peaks of the %s Q_l vs physical "
          "(Phi^T M_LV0 u): max rel. diff %.3g",
          name, stat ? "15 elastic" : "all 18", wl);
    if (stat) {
        double rq = 0;
        for (size_t s = 0; s < NO; s++)
            rq = fmax(rq, pq_rest[s] / pk[R_Q + s]);
        printf("# coupled %s: started from rest instead (what gmss did "
               "before issue 15): peak interface acc. ux %.4g uy %.4g rz "
               "%.4g = %.3f %.3f %.3f x the physical static-start peaks; "
               "q_s up to %.3g x\n",
               name, pRi_rest[0], pRi_rest[1], pRi_rest[2],
               pRi_rest[0] / pk[R_RI], pRi_rest[1] / pk[R_RI + 1],
               pRi_rest[2] / pk[R_RI + 2], rq);
        CHECK(fabs(pRi_rest[0] / pk[R_RI] - 1) > 0.1,
              "coupled %s: the rest start is far from the physical "
              "static-start answer (ux %.3f x): the test can tell them apart",
              name, pRi_rest[0] / pk[R_RI]);
    }
    /* q'' peaks must be consistent with Qdd (not NULL-skipped) */
    CHECK(pqdd[0] > 0 && pQdd[3] > 0, "coupled %s: q'' and Q'' peaks filled",
          name);
    for (int r = 0; r < 3; r++)
        free(R[r]);
    free(F);
}

/* S = 0 and M0 = M_ii: the coupled mass matrix is I and every LV + M0 mode
 * is an independent SDOF; under step forcing each follows the closed form. */
static void test_coupled_decoupled(void)
{
    const double Om[3] = {0.0, 15.0, 40.0}, xl[3] = {0.0, 0.05, 0.02};
    const double Psi[6] = {0.1, 0.02, -0.05, 0.03, 0.2, 0.01};
    const double Mii[4] = {50, 5, 5, 20};
    const size_t nt = 400;
    const double dt = 0.004, amp[3] = {2.0, -3.0, 1.5};
    double *F = malloc(3 * nt * sizeof *F);
    for (size_t k = 0; k < nt; k++)
        for (int l = 0; l < 3; l++)
            F[l + 3 * k] = amp[l];
    gm_tr_coupled cp = {.S = 0, .L = 3, .ni = 2, .M_ii = Mii,
                        .Omega_l = Om, .xi_l = xl, .Psi = Psi, .ldpsi = 2,
                        .M0 = Mii};
    double pQ[3], pQdd[3], pRi[2];
    gm_err e;
    gm_err_clear(&e);
    int st = gm_tr_coupled_run(&cp, dt, nt, F, 3, pQ, NULL, pQdd, NULL, pRi,
                               NULL, &e);
    CHECK(st == GMSS_OK, "coupled S=0, M0=M_ii: status %d %s", st, e.msg);
    double T = dt * (double)(nt - 1);
    /* rigid mode: Q = a t^2 / 2, peak at the last sample */
    CHECK_REL(pQ[0], amp[0] * T * T / 2, 1e-12,
              "coupled S=0: rigid LV mode Q = F t^2/2");
    for (int l = 1; l < 3; l++) {
        double w = Om[l], pk = 0;
        for (size_t k = 0; k < nt; k++) {
            double x, v;
            sdof_exact(0, w, xl[l], w * w, amp[l], dt * (double)k, &x, &v);
            pk = fmax(pk, fabs(x));
        }
        CHECK_REL(pQ[l], pk, 1e-12,
                  "coupled S=0: elastic LV mode %d is the SDOF step response",
                  l);
        CHECK_REL(pQdd[l], fabs(amp[l]), 1e-12,
                  "coupled S=0: peak Q'' of mode %d = |F| (at t = 0)", l);
    }
    /* interface accelerations R_i'' = sum_l Psi_il Q_l'', Q_l'' from the
     * closed forms (rigid: F_0) */
    double pr[2] = {0, 0};
    for (size_t k = 0; k < nt; k++) {
        double qdd[3] = {amp[0], 0, 0};
        for (int l = 1; l < 3; l++) {
            double x, v, w = Om[l];
            sdof_exact(0, w, xl[l], w * w, amp[l], dt * (double)k, &x, &v);
            if (k == 0)
                v = 0;
            qdd[l] = amp[l] - 2 * xl[l] * w * v - w * w * x;
        }
        for (int i = 0; i < 2; i++) {
            double r = 0;
            for (int l = 0; l < 3; l++)
                r += Psi[i + 2 * l] * qdd[l];
            pr[i] = fmax(pr[i], fabs(r));
        }
    }
    for (int i = 0; i < 2; i++)
        CHECK_REL(pRi[i], pr[i], 1e-12,
                  "coupled S=0: peak interface acceleration %d = peak of "
                  "Psi Q'' from the closed forms",
                  i);
    free(F);
}

static void test_coupled(void)
{
    test_coupled_decoupled();
    double Z[9] = {0};
    /* M0 neither 0 nor the SC's rigid mass: the term Psi^T (M_ii - M0) Psi
     * is exercised with both signs of its entries */
    double M0[9] = {150, 0, 0, 0, 120, 0, 0, 0, 30};
    test_coupled_case("M0=0", Z, GM_TR_START_REST);
    test_coupled_case("M0=diag(150,120,30)", M0, GM_TR_START_REST);
    /* issue 15: engine cut-off from the quasi-static equilibrium */
    test_coupled_case("cut-off, M0=0", Z, GM_TR_START_STATIC);
    test_coupled_case("cut-off, M0=diag(150,120,30)", M0, GM_TR_START_STATIC);
}

/* ---------------------------------------------------------------------- */
/* e. modal (diagonalised) path against the dense Van Loan path            */

static double lcg(unsigned long long *s) /* uniform in [-1, 1) */
{
    *s = *s * 6364136223846793005ULL + 1442695040888963407ULL;
    return (double)(*s >> 11) / 4503599627370496.0 - 1.0;
}

/* largest |a_i - b_i| over the largest |b_i| */
static double reldiff(const double *a, const double *b, size_t n)
{
    double d = 0.0, s = 0.0;
    for (size_t i = 0; i < n; i++) {
        d = fmax(d, fabs(a[i] - b[i]));
        s = fmax(s, fabs(b[i]));
    }
    return s > 0 ? d / s : d;
}

enum { RN = 40, RM = 4, RP = 5, RNT = 900 };

/* Random M (SPD, full), K (SPD), C (Rayleigh + a non-proportional dashpot
 * + a skew, gyroscopic part: C unsymmetric), nr coordinates with zero K
 * and C rows and columns (rigid-body modal coordinates), B random. */
static void random_system(unsigned long long seed, size_t nr, double *M,
                          double *C, double *K, double *B)
{
    double G[RN * RN];
    for (size_t i = 0; i < RN * RN; i++)
        G[i] = lcg(&seed);
    for (size_t j = 0; j < RN; j++)
        for (size_t i = 0; i < RN; i++) {
            double m = 0, k = 0;
            for (size_t q = 0; q < RN; q++) {
                m += G[i + RN * q] * G[j + RN * q];
                k += G[q + RN * i] * G[q + RN * j];
            }
            M[i + RN * j] = 0.02 * m + (i == j ? 1.0 : 0.0);
            K[i + RN * j] = 3e3 * k + (i == j ? 1e4 : 0.0);
        }
    for (size_t j = 0; j < RN; j++)
        for (size_t i = 0; i < RN; i++)
            C[i + RN * j] = 0.5 * M[i + RN * j] + 2e-4 * K[i + RN * j] +
                            (i < j ? 3.0 : i > j ? -3.0 : 0.0) *
                                (double)((i + j) % 3 == 0);
    C[1 + RN * 1] += 20.0; /* dashpot between 1 and 2 */
    C[2 + RN * 2] += 20.0;
    C[1 + RN * 2] -= 20.0;
    C[2 + RN * 1] -= 20.0;
    for (size_t a = 0; a < nr; a++) {
        size_t j = 5 * a + 3; /* rigid coordinates 3, 8, 13, ... */
        for (size_t i = 0; i < RN; i++)
            C[i + RN * j] = C[j + RN * i] = K[i + RN * j] = K[j + RN * i] =
                0.0;
    }
    for (size_t i = 0; i < RN * RM; i++)
        B[i] = lcg(&seed);
}

static void compare_paths(const char *name, const gm_tr_system *sys,
                          double dt, size_t nt, const double *F,
                          const double *x0, const double *v0,
                          const double *Cx, const double *Cv,
                          const double *Ca, size_t p, size_t nrig_want,
                          double tol)
{
    size_t n = sys->n;
    double *pk[2][4];
    size_t *kx[2], *ky[2];
    double *hist[2];
    size_t hr[2] = {0, p - 1};
    gm_tr_info info[2];
    for (int q = 0; q < 2; q++) {
        for (int o = 0; o < 3; o++)
            pk[q][o] = calloc(n, sizeof(double));
        pk[q][3] = calloc(p, sizeof(double));
        kx[q] = calloc(n, sizeof(size_t));
        ky[q] = calloc(p, sizeof(size_t));
        hist[q] = calloc(2 * nt, sizeof(double));
        gm_tr_outputs out = {.peak_x = pk[q][0], .peak_v = pk[q][1],
                             .peak_a = pk[q][2], .peak_k_x = kx[q],
                             .p = p, .Cx = Cx, .Cv = Cv, .Ca = Ca,
                             .ldc = p, .peak_y = pk[q][3],
                             .peak_k_y = ky[q], .nh = 2, .hist_rows = hr,
                             .hist = hist[q], .ldh = 2};
        gm_err e;
        gm_err_clear(&e);
        int st = gm_tr_lti2_run_ex(sys, dt, nt, F, sys->m, x0, v0, &out,
                                   q ? GM_TR_MODAL : GM_TR_DENSE, &info[q],
                                   &e);
        CHECK(st == GMSS_OK, "%s: %s path status %d %s", name,
              q ? "modal" : "dense", st, e.msg);
    }
    CHECK(info[0].method == GM_TR_DENSE && info[1].method == GM_TR_MODAL &&
              info[1].nrigid == nrig_want,
          "%s: paths taken dense / modal, %zu rigid coordinates split off "
          "(want %zu), eigenvector rcond %.3g",
          name, info[1].nrigid, nrig_want, info[1].rcond);
    const char *what[4] = {"x", "x'", "x''", "y"};
    double worst = 0;
    for (int o = 0; o < 4; o++) {
        double d = reldiff(pk[1][o], pk[0][o], o < 3 ? n : p);
        worst = fmax(worst, d);
        CHECK(d < tol, "%s: modal vs dense peaks of %s: %.3g (< %.0e)", name,
              what[o], d, tol);
    }
    double dh = reldiff(hist[1], hist[0], 2 * nt);
    CHECK(dh < tol, "%s: modal vs dense output histories: %.3g", name, dh);
    int same_k = 1;
    for (size_t i = 0; i < n; i++) /* a peak index may move only on a tie */
        same_k &= kx[0][i] == kx[1][i] ||
                  fabs(pk[0][0][i] - pk[1][0][i]) < tol * pk[0][0][i];
    CHECK(same_k, "%s: sample indices of the x peaks agree", name);
    printf("# %s: modal vs dense max rel. diff peaks %.3g, histories %.3g; "
           "rcond %.3g\n",
           name, worst, dh, info[1].rcond);
    /* issue 20: the screened single-precision outputs (GM_TR_MODAL32, the
     * screen at any size) give the double-precision peaks of GM_TR_MODAL
     * (at this size: every product in double) up to summation order */
    {
        double *p64[4];
        size_t *k64 = calloc(n, sizeof(size_t));
        for (int o = 0; o < 3; o++)
            p64[o] = calloc(n, sizeof(double));
        p64[3] = calloc(p, sizeof(double));
        double *h64 = calloc(2 * nt, sizeof(double));
        gm_tr_outputs out = {.peak_x = p64[0], .peak_v = p64[1],
                             .peak_a = p64[2], .peak_k_x = k64, .p = p,
                             .Cx = Cx, .Cv = Cv, .Ca = Ca, .ldc = p,
                             .peak_y = p64[3], .nh = 2, .hist_rows = hr,
                             .hist = h64, .ldh = 2};
        gm_tr_info i64;
        gm_err e;
        gm_err_clear(&e);
        int st = gm_tr_lti2_run_ex(sys, dt, nt, F, sys->m, x0, v0, &out,
                                   GM_TR_MODAL32, &i64, &e);
        double d64 = 0.0;
        for (int o = 0; o < 4; o++)
            d64 = fmax(d64, reldiff(pk[1][o], p64[o], o < 3 ? n : p));
        int same = 1;
        for (size_t i = 0; i < n; i++)
            same &= kx[1][i] == k64[i] ||
                    fabs(pk[1][0][i] - p64[0][i]) < 1e-13 * p64[0][i];
        CHECK(st == GMSS_OK && i64.method == GM_TR_MODAL32 && d64 < 1e-13 &&
                  same,
              "%s: screened vs double modal outputs: peaks %.3g (< 1e-13), "
              "indices %s; %zu values recomputed, %zu rows x blocks by dgemm",
              name, d64, same ? "equal" : "DIFFER", i64.n_recomputed,
              i64.n_fallback);
        for (int o = 0; o < 4; o++)
            free(p64[o]);
        free(k64);
        free(h64);
    }
    for (int q = 0; q < 2; q++) {
        for (int o = 0; o < 4; o++)
            free(pk[q][o]);
        free(kx[q]);
        free(ky[q]);
        free(hist[q]);
    }
}

static void test_modal_random(void)
{
    static double M[RN * RN], C[RN * RN], K[RN * RN], B[RN * RM];
    static double F[RM * RNT], Cx[RP * RN], Cv[RP * RN], Ca[RP * RN];
    static double x0[RN], v0[RN];
    const double dt = 1e-3;
    for (int c = 0; c < 3; c++) {
        unsigned long long seed = 777 + 1000 * (unsigned long long)c;
        size_t nr = c == 0 ? 0 : c == 1 ? 3 : 7;
        random_system(seed, nr, M, C, K, B);
        for (size_t k = 0; k < RNT; k++)
            for (size_t j = 0; j < RM; j++) {
                double t = dt * (double)k;
                F[j + RM * k] = (j + 1.0) * 50.0 *
                                    (t < 0.03 ? t / 0.03 : 1.0) +
                                20.0 * sin(2 * PI * (7.0 + 9.0 * (double)j) * t);
            }
        for (size_t i = 0; i < RP * RN; i++) {
            Cx[i] = lcg(&seed);
            Cv[i] = 0.01 * lcg(&seed);
            Ca[i] = 1e-4 * lcg(&seed);
        }
        for (size_t i = 0; i < RN; i++) {
            x0[i] = c == 2 ? 1e-3 * lcg(&seed) : 0.0;
            v0[i] = c == 2 ? 0.1 * lcg(&seed) : 0.0;
        }
        gm_tr_system sys = {.n = RN, .m = RM, .M = M, .C = C, .K = K,
                            .ldm = RN, .B = B, .ldb = RN};
        char name[96];
        snprintf(name, sizeof name,
                 "random %d DOF, unsymmetric C, %zu rigid coordinates%s", RN,
                 nr, c == 2 ? ", from x0, v0" : "");
        compare_paths(name, &sys, dt, RNT, F, c == 2 ? x0 : NULL,
                      c == 2 ? v0 : NULL, Cx, Cv, Ca, RP, nr, 1e-9);
    }
}

/* Every coordinate rigid (K = C = 0, full M): the modal path is nothing
 * but the double integrators; M x'' = c t from x0, v0 has the closed form
 * x = x0 + v0 t + M^-1 c t^3 / 6. */
static void test_modal_all_rigid(void)
{
    const double M[4] = {2.0, 0.5, 0.5, 1.0}, K[4] = {0}, c[2] = {3.0, 1.0};
    const double x0[2] = {0.1, -0.2}, v0[2] = {1.0, 2.0}, dt = 0.01;
    const size_t nt = 300;
    double *F = malloc(2 * nt * sizeof *F), *H = malloc(2 * nt * sizeof *H);
    for (size_t k = 0; k < nt; k++)
        for (int j = 0; j < 2; j++)
            F[j + 2 * k] = c[j] * dt * (double)k;
    double Cx[4] = {1, 0, 0, 1}, py[2];
    size_t hr[2] = {0, 1};
    gm_tr_system sys = {.n = 2, .m = 2, .M = M, .K = K, .ldm = 2};
    gm_tr_outputs out = {.p = 2, .Cx = Cx, .ldc = 2, .peak_y = py, .nh = 2,
                         .hist_rows = hr, .hist = H, .ldh = 2};
    gm_tr_info info;
    gm_err e;
    gm_err_clear(&e);
    int st = gm_tr_lti2_run_ex(&sys, dt, nt, F, 2, x0, v0, &out,
                               GM_TR_AUTO, &info, &e);
    /* M^-1 c: det = 1.75 */
    double mc[2] = {(1.0 * c[0] - 0.5 * c[1]) / 1.75,
                    (-0.5 * c[0] + 2.0 * c[1]) / 1.75};
    double err = 0, sc = 0;
    for (size_t k = 0; k < nt; k++) {
        double t = dt * (double)k;
        for (int i = 0; i < 2; i++) {
            double x = x0[i] + v0[i] * t + mc[i] * t * t * t / 6.0;
            err = fmax(err, fabs(H[i + 2 * k] - x));
            sc = fmax(sc, fabs(x));
        }
    }
    CHECK(st == GMSS_OK && info.method == GM_TR_MODAL && info.nrigid == 2,
          "all-rigid 2-DOF: modal path, 2 rigid coordinates (status %d, "
          "method %d, nrigid %zu)",
          st, (int)info.method, info.nrigid);
    CHECK(err <= 1e-13 * sc,
          "all-rigid 2-DOF from x0, v0 under a ramp: x = x0 + v0 t + "
          "M^-1 c t^3/6 (max error %.3g of the peak)",
          err / sc);
    free(F);
    free(H);
}

/* Defective and nearly defective state matrices: GM_TR_AUTO falls back to
 * the dense path (and says why), GM_TR_MODAL refuses; the answer is still
 * exact (closed forms). */
static void test_modal_fallback(void)
{
    /* (1) critically damped SDOF: lambda = -w twice, one eigenvector.
     *     Step response x = (F/k) (1 - (1 + w t) e^{-w t}). */
    const double m = 1.0, k = 400.0, w = 20.0, c = 2.0 * w, dt = 2e-3;
    const size_t nt = 600;
    double *F = malloc(2 * nt * sizeof *F), *H = malloc(2 * nt * sizeof *H);
    for (size_t i = 0; i < nt; i++)
        F[i] = 5.0;
    double Cx1 = 1.0;
    size_t hr0 = 0;
    double px, py;
    gm_tr_system sys = {.n = 1, .m = 1, .M = &m, .C = &c, .K = &k, .ldm = 1};
    gm_tr_outputs out = {.peak_x = &px, .p = 1, .Cx = &Cx1, .ldc = 1,
                         .peak_y = &py, .nh = 1, .hist_rows = &hr0,
                         .hist = H, .ldh = 1};
    gm_tr_info info;
    gm_err e;
    gm_err_clear(&e);
    int st = gm_tr_lti2_run_ex(&sys, dt, nt, F, 1, NULL, NULL, &out,
                               GM_TR_AUTO, &info, &e);
    double eh = 0;
    for (size_t i = 0; i < nt; i++) {
        double t = dt * (double)i;
        double xw = 5.0 / k * (1.0 - (1.0 + w * t) * exp(-w * t));
        eh = fmax(eh, fabs(H[i] - xw));
    }
    CHECK(st == GMSS_OK && info.method == GM_TR_DENSE &&
              strstr(info.why_dense, "ill-conditioned"),
          "fallback: critically damped SDOF -> dense path (status %d, "
          "rcond %.3g: %s)",
          st, info.rcond, info.why_dense);
    CHECK(eh <= 1e-12 * 5.0 / k,
          "fallback: critically damped step response = closed form (max "
          "error %.3g of F/k)",
          eh / (5.0 / k));
    gm_err_clear(&e);
    st = gm_tr_lti2_run_ex(&sys, dt, nt, F, 1, NULL, NULL, &out,
                           GM_TR_MODAL, &info, &e);
    CHECK(st == GMSS_E_NUMERIC && strstr(e.msg, "modal path not applicable"),
          "fallback: forced modal path on a defective system -> "
          "GMSS_E_NUMERIC: %s",
          e.msg);

    /* (2) damping ratio 1 - 1e-13: two real roots 1e-6 w apart, nearly
     *     parallel eigenvectors (rcond ~ 1e-7): also the dense path. */
    double c2 = 2.0 * w * (1.0 - 1e-13);
    sys.C = &c2;
    gm_err_clear(&e);
    st = gm_tr_lti2_run_ex(&sys, dt, nt, F, 1, NULL, NULL, &out, GM_TR_AUTO,
                           &info, &e);
    CHECK(st == GMSS_OK && info.method == GM_TR_DENSE,
          "fallback: nearly critical damping (xi = 1 - 1e-13) -> dense path "
          "(rcond %.3g)",
          info.rcond);
    CHECK_REL(px, 5.0 / k * (1.0 - (1.0 + w * dt * (double)(nt - 1)) *
                                      exp(-w * dt * (double)(nt - 1))),
              1e-11, "fallback: nearly critical damping, peak = last sample "
              "of the closed form");

    /* (3) free-free 2-mass chain in physical coordinates: the rigid-body
     *     mode is not a coordinate, A has a Jordan block at 0 -> dense.
     *     x0 = F t^2/4 + F/(4 kk) (1 - cos(sqrt(2 kk) t)), x1 likewise. */
    const double kk = 900.0, Mi[4] = {1, 0, 0, 1},
                 Kf[4] = {kk, -kk, -kk, kk}, B2[2] = {1.0, 0.0};
    gm_tr_system s2 = {.n = 2, .m = 1, .M = Mi, .K = Kf, .ldm = 2, .B = B2,
                       .ldb = 2};
    double Cx2[4] = {1, 0, 0, 1}, py2[2];
    size_t hr2[2] = {0, 1};
    gm_tr_outputs o2 = {.p = 2, .Cx = Cx2, .ldc = 2, .peak_y = py2, .nh = 2,
                        .hist_rows = hr2, .hist = H, .ldh = 2};
    gm_err_clear(&e);
    st = gm_tr_lti2_run_ex(&s2, dt, nt, F, 1, NULL, NULL, &o2, GM_TR_AUTO,
                           &info, &e);
    double e2 = 0, sc = 0;
    for (size_t i = 0; i < nt; i++) {
        double t = dt * (double)i, X = 5.0 * t * t / 4.0,
               u = 5.0 / (2.0 * kk) * (1.0 - cos(sqrt(2.0 * kk) * t));
        e2 = fmax(e2, fmax(fabs(H[2 * i] - (X + u / 2)),
                           fabs(H[2 * i + 1] - (X - u / 2))));
        sc = fmax(sc, fabs(X + u / 2));
    }
    CHECK(st == GMSS_OK && info.method == GM_TR_DENSE && info.nrigid == 0,
          "fallback: free-free chain in physical coordinates -> dense path "
          "(rcond %.3g: %s)",
          info.rcond, info.why_dense);
    CHECK(e2 <= 1e-11 * sc,
          "fallback: free-free chain = closed form (max error %.3g of the "
          "peak)",
          e2 / sc);
    free(F);
    free(H);
}

/* ---------------------------------------------------------------------- */
/* d. bad input                                                            */

static void test_bad(void)
{
    gm_err e;
    double Mb[4] = {1.0, 0.0, 0.0, -1.0}, K[4] = {10, 0, 0, 10},
           Mg[4] = {1, 0, 0, 1}, F[8] = {0};
    gm_tr_system sys = {.n = 2, .m = 2, .M = Mb, .K = K, .ldm = 2};
    double px[2];
    gm_tr_outputs out = {.peak_x = px};
    gm_err_clear(&e);
    int st = gm_tr_lti2_run(&sys, 0.01, 4, F, 2, NULL, NULL, &out, &e);
    CHECK(st == GMSS_E_ARG && strstr(e.msg, "not positive definite") &&
              strstr(e.msg, "order 2"),
          "bad: indefinite M -> GMSS_E_ARG: %s", e.msg);
    sys.M = Mg;
    F[5] = NAN;
    gm_err_clear(&e);
    st = gm_tr_lti2_run(&sys, 0.01, 4, F, 2, NULL, NULL, &out, &e);
    CHECK(st == GMSS_E_ARG && strstr(e.msg, "signal 1") &&
              strstr(e.msg, "sample 2"),
          "bad: NaN forcing -> GMSS_E_ARG naming signal and sample: %s",
          e.msg);
    F[5] = 0;
    double dts[3] = {0.0, -1e-3, INFINITY};
    for (int i = 0; i < 3; i++) {
        gm_err_clear(&e);
        st = gm_tr_lti2_run(&sys, dts[i], 4, F, 2, NULL, NULL, &out, &e);
        CHECK(st == GMSS_E_ARG && strstr(e.msg, "dt"),
              "bad: dt = %g -> GMSS_E_ARG: %s", dts[i], e.msg);
    }
    double Ma[4] = {1, 0.5, 0.0, 1};
    sys.M = Ma;
    gm_err_clear(&e);
    st = gm_tr_lti2_run(&sys, 0.01, 4, F, 2, NULL, NULL, &out, &e);
    CHECK(st == GMSS_E_ARG && strstr(e.msg, "not symmetric"),
          "bad: non-symmetric M -> GMSS_E_ARG: %s", e.msg);
    sys.M = Mg;
    /* an unstable system (negative stiffness, huge growth) overflows */
    double Kn[4] = {-1e6, 0, 0, -1e6}, F1[2 * 400];
    for (int i = 0; i < 800; i++)
        F1[i] = 1.0;
    sys.K = Kn;
    gm_err_clear(&e);
    st = gm_tr_lti2_run(&sys, 0.1, 400, F1, 2, NULL, NULL, &out, &e);
    CHECK(st == GMSS_E_NUMERIC, "bad: exploding system -> GMSS_E_NUMERIC: %s",
          e.msg);
    sys.K = K;
    /* NaN in the matrix exponential input */
    double An[4] = {0, NAN, 1, 0}, En[4];
    gm_err_clear(&e);
    st = gm_tr_expm(2, An, 2, En, 2, &e);
    CHECK(st == GMSS_E_ARG && strstr(e.msg, "non-finite"),
          "bad: NaN in expm input -> GMSS_E_ARG: %s", e.msg);
    /* histories asked for a row that does not exist */
    size_t hr = 3;
    double Cx[2] = {1, 0}, H[4];
    gm_tr_outputs o2 = {.p = 1, .Cx = Cx, .ldc = 1, .nh = 1,
                        .hist_rows = &hr, .hist = H, .ldh = 1};
    gm_err_clear(&e);
    st = gm_tr_lti2_run(&sys, 0.01, 4, F, 2, NULL, NULL, &o2, &e);
    CHECK(st == GMSS_E_ARG && strstr(e.msg, "hist_rows"),
          "bad: history row out of range -> GMSS_E_ARG: %s", e.msg);

    /* coupled: M0 so large that 1 + M_l <= 0 (coupled mass indefinite) */
    double om = 10, xi = 0.02, msi = 1.0, Mii = 2.0, Om[2] = {0, 20},
           xl[2] = {0, 0.02}, Psi[2] = {0.5, 1.0}, M0 = 10.0, Fl[2 * 4] = {0};
    gm_tr_coupled cp = {.S = 1, .L = 2, .ni = 1, .omega_s = &om, .xi_s = &xi,
                        .m_si = &msi, .ldmsi = 1, .M_ii = &Mii, .Omega_l = Om,
                        .xi_l = xl, .Psi = Psi, .ldpsi = 1, .M0 = &M0};
    double pq;
    gm_err_clear(&e);
    st = gm_tr_coupled_run(&cp, 0.01, 4, Fl, 2, NULL, &pq, NULL, NULL, NULL,
                           NULL, &e);
    CHECK(st == GMSS_E_ARG && strstr(e.msg, "coupled") &&
              strstr(e.msg, "positive definite"),
          "bad: coupled with M0 >> M_ii -> GMSS_E_ARG: %s", e.msg);
    double omn = -1.0;
    cp.omega_s = &omn;
    cp.M0 = NULL;
    gm_err_clear(&e);
    st = gm_tr_coupled_run(&cp, 0.01, 4, Fl, 2, NULL, &pq, NULL, NULL, NULL,
                           NULL, &e);
    CHECK(st == GMSS_E_ARG && strstr(e.msg, "omega_s"),
          "bad: negative omega_s -> GMSS_E_ARG: %s", e.msg);
}

/* f. Issue 16: the interface force output (gm_tr_interface_force_map) on
 * one spacecraft mode on a rigid LV (one rigid-body mode, Psi = psi,
 * M0 = 0), a step of modal force F0 at the interface from rest.
 * Closed form (doc/bounds.md "Interface force"): with A = 1 + psi^2 M_ii,
 * B = 1 + psi^2 M_res (M_res = M_ii - m^2), omega_c^2 = omega^2 A / B,
 *   q(t)   = -(m psi F0 / (A omega^2)) (1 - cos omega_c t)
 *   Rdd(t) = psi (F0 + psi m omega^2 q) / B
 *   F_i(t) = F0 / psi - Rdd / psi^2       (momentum of the LV: its rigid
 *            mass at the interface is 1/psi^2, the applied force F0/psi)
 * The last line is the LV's own equation, not the spacecraft's
 * M_ii Rdd + m qdd the map encodes: an independent check.  Also checked
 * against M_ii Rdd + m qdd with qdd = -(m psi F0 / B) cos omega_c t. */
static void test_interface_force(void)
{
    const double psi = 0.05, Mii = 40.0, m = 3.0, om = 2 * PI * 7.0;
    const double F0 = 2.0, dt = 1e-3;
    const size_t nt = 2001;
    double Om = 0, xl = 0, xs = 0;
    gm_tr_coupled cp;
    memset(&cp, 0, sizeof cp);
    cp.S = 1;
    cp.L = 1;
    cp.ni = 1;
    cp.omega_s = &om;
    cp.xi_s = &xs;
    cp.m_si = &m;
    cp.ldmsi = 1;
    cp.M_ii = &Mii;
    cp.Omega_l = &Om;
    cp.xi_l = &xl;
    cp.Psi = &psi;
    cp.ldpsi = 1;
    double *F = malloc(nt * sizeof *F);
    for (size_t k = 0; k < nt; k++)
        F[k] = F0;
    double Ca[2] = {0, 0}, pk = 0, pRi = 0;
    gm_err e = {0};
    int st = gm_tr_interface_force_map(&cp, Ca, 1, 0, &e);
    CHECK(st == 0 && fabs(Ca[0] - Mii * psi) < 1e-15 && Ca[1] == m,
          "interface force map: [M_ii Psi, m_is] (%g %g; %s)", Ca[0], Ca[1],
          st ? e.msg : "ok");
    gm_tr_outputs out;
    memset(&out, 0, sizeof out);
    out.p = 1;
    out.Ca = Ca;
    out.ldc = 1;
    out.peak_y = &pk;
    st = gm_tr_coupled_run(&cp, dt, nt, F, 1, NULL, NULL, NULL, NULL, &pRi,
                           &out, &e);
    CHECK(st == 0, "interface force: coupled run (%s)", st ? e.msg : "ok");
    double A = 1 + psi * psi * Mii, B = 1 + psi * psi * (Mii - m * m);
    double wc = om * sqrt(A / B), want = 0, want2 = 0, wantR = 0;
    for (size_t k = 0; k < nt; k++) {
        double t = (double)k * dt, c = cos(wc * t);
        double q = -(m * psi * F0 / (A * om * om)) * (1 - c);
        double R = psi * (F0 + psi * m * om * om * q) / B;
        double qdd = -(m * psi * F0 / B) * c;
        want = fmax(want, fabs(F0 / psi - R / (psi * psi)));
        want2 = fmax(want2, fabs(Mii * R + m * qdd));
        wantR = fmax(wantR, fabs(R));
    }
    CHECK(fabs(pk - want) <= 1e-9 * want && fabs(want2 - want) <= 1e-9 * want
              && fabs(pRi - wantR) <= 1e-9 * wantR,
          "interface force, one SC mode on a rigid LV, step: peak %.12g, "
          "closed form from the LV's momentum %.12g (rel %.1e), from "
          "M_ii Rdd + m qdd %.12g; Rdd peak %.9g vs %.9g", pk, want,
          fabs(pk - want) / want, want2, pRi, wantR);
    /* the small-mass limit (m^2 psi^2 = 0.0225 here): the peak ->
       (M_res + 2 m^2) Rdd_0, Rdd_0 = psi F0 / A the rigid acceleration of
       the whole: the residual mass's load plus the mode's 2x overshoot
       (the undamped form of the bound of doc/bounds.md) */
    double lim = (Mii - m * m + 2 * m * m) * psi * F0 / A;
    CHECK(fabs(want - lim) < 0.02 * lim, "interface force near the small-"
          "mass limit (M_res + 2 m^2) Rdd_0: %.6g vs %.6g", want, lim);
    st = gm_tr_interface_force_map(&cp, Ca, 0, 0, &e);
    CHECK(st == GMSS_E_ARG, "interface force map: ldc too small refused "
          "(%s)", e.msg);
    free(F);
}

/* Session 13: the row skip of the modal path's outputs (core/peakscreen.h,
 * GM_PS_SKIP_ROUNDINGS): a row whose bound over a block of samples stays
 * below its peak so far is not formed.  A coupled system (3 rigid + 17
 * elastic LV modes, 15 spacecraft modes, 3 interface DOF) under a 40 ms
 * pulse and then a free decay over 8 blocks: the peaks with the skip
 * (GM_TR_MODAL: double products at this size; GM_TR_MODAL32: the
 * single-precision screen) against GM_TR_MODAL64 (every row of every
 * block formed in double) and the dense Van Loan path (independent). */
static void test_row_skip(void)
{
    enum { L = 20, S = 15, NI = 3 };
    double Om[L], xl[L], om[S], xs[S], Psi[NI * L], msi[S * NI];
    double Mii[NI * NI] = {0}, M0[NI * NI] = {0};
    unsigned long sd = 12345;
    for (size_t l = 0; l < L; l++) {
        Om[l] = l < 3 ? 0.0 : 2 * PI * (3.0 + 9.0 * (double)(l - 3));
        xl[l] = l < 3 ? 0.0 : 0.01;
        for (size_t i = 0; i < NI; i++) {
            sd = sd * 6364136223846793005UL + 1442695040888963407UL;
            Psi[i + NI * l] = 0.2 * ((double)(sd >> 11) / 9007199254740992.0 -
                                     0.5);
        }
    }
    for (size_t k = 0; k < S; k++) {
        om[k] = 2 * PI * (5.0 + 11.0 * (double)k);
        xs[k] = 0.02;
        for (size_t i = 0; i < NI; i++) {
            sd = sd * 6364136223846793005UL + 1442695040888963407UL;
            msi[k + S * i] = 0.5 * ((double)(sd >> 11) / 9007199254740992.0 -
                                    0.5);
        }
    }
    for (size_t i = 0; i < NI; i++) {
        Mii[i + NI * i] = 20.0 + 5.0 * (double)i;
        M0[i + NI * i] = 0.5 * Mii[i + NI * i];
    }
    Mii[1] = Mii[NI] = 1.0;
    const size_t nt = 2048;
    const double dt = 0.001;
    double *F = malloc(L * nt * sizeof *F);
    for (size_t k = 0; k < nt; k++)
        for (size_t l = 0; l < L; l++) {
            double t = dt * (double)k;
            F[l + L * k] = t < 0.04 ? (1.0 + 0.1 * (double)l) *
                                          sin(PI * t / 0.04)
                                    : 0.0;
        }
    gm_tr_coupled cp = {.S = S, .L = L, .ni = NI, .omega_s = om,
                        .xi_s = xs, .m_si = msi, .ldmsi = S, .M_ii = Mii,
                        .Omega_l = Om, .xi_l = xl, .Psi = Psi, .ldpsi = NI,
                        .M0 = M0};
    const gm_tr_method mth[4] = {GM_TR_MODAL64, GM_TR_MODAL, GM_TR_MODAL32,
                                 GM_TR_DENSE};
    const char *mname[4] = {"MODAL64", "MODAL", "MODAL32", "DENSE"};
    double pk[4][5][L + S];
    gm_tr_info inf[4];
    for (int q = 0; q < 4; q++) {
        gm_err e;
        gm_err_clear(&e);
        memset(&inf[q], 0, sizeof inf[q]);
        int st = gm_tr_coupled_run_ex(&cp, dt, nt, F, L, pk[q][0], pk[q][1],
                                      pk[q][2], pk[q][3], pk[q][4], NULL,
                                      mth[q], &inf[q], &e);
        CHECK(st == GMSS_OK, "row skip: %s status %d %s", mname[q], st,
              e.msg);
    }
    const size_t len[5] = {L, S, L, S, NI};
    double dsk = 0.0, dden = 0.0;
    for (int q = 1; q < 4; q++)
        for (int o = 0; o < 5; o++) {
            double d = reldiff(pk[q][o], pk[0][o], len[o]);
            if (q < 3)
                dsk = fmax(dsk, d);
            else
                dden = fmax(dden, d);
        }
    CHECK(dsk < 1e-13,
          "row skip: MODAL / MODAL32 peaks vs MODAL64 (no skip) %.3g "
          "(< 1e-13: summation order only)",
          dsk);
    CHECK(dden < 1e-10, "row skip: MODAL64 vs the dense path %.3g", dden);
    /* 5 output groups of (20 + 15 + 20 + 15 + 3) rows x 8 blocks; after
     * the pulse most rows decay below their peak */
    CHECK(inf[0].n_skipped == 0 && inf[1].n_skipped > 200 &&
              inf[2].n_skipped > 200,
          "row skip: rows x blocks skipped: MODAL64 %zu (0), MODAL %zu, "
          "MODAL32 %zu (> 200 of 584)",
          inf[0].n_skipped, inf[1].n_skipped, inf[2].n_skipped);
    printf("# row skip: skipped %zu / %zu of 584 rows x blocks, peaks vs "
           "no skip %.3g, vs dense %.3g\n",
           inf[1].n_skipped, inf[2].n_skipped, dsk, dden);
    free(F);
}

int main(void)
{
    test_expm();
    test_sdof();
    test_3dof();
    test_coupled();
    test_modal_random();
    test_modal_all_rigid();
    test_modal_fallback();
    test_bad();
    test_interface_force();
    test_row_skip();
    return check_done();
}
