/* test_pair.c — pair bound Q_sl (core/pair.c) against independent
 * references: the published table of method.md §11, closed-form limits, an
 * independent fine-step RK4 integration of the 2-DOF system [B-1] written
 * here in its original (unreduced) mass-matrix form, and an analytic inverse
 * Laplace transform of the defective (double-root) case. */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "check.h"
#include "pair.h"

#define E_NUM 2.71828182845904523536

/* ---- independent reference: RK4 of [B-1] ---------------------------------
 * M x'' + C x' + K x = 0, M = [1+mu mu; mu mu], C = diag(2 xi1 w1,
 * 2 mu xi2 w2), K = diag(w1^2, mu w2^2), x1'(0) = v0.  M^-1 = [1 -1;
 * -1 (1+mu)/mu] for mu > 0.  For mu = 0 the second row reads x1'' + x2'' +
 * 2 xi2 w2 x2' + w2^2 x2 = 0 (row divided by mu) and x1 is a free SDOF. */
typedef struct ref_sys {
    double w1, w2, xi1, xi2, mu;
} ref_sys;

static void ref_rhs(const ref_sys *s, const double *y, double *d)
{
    double f1 = -2.0 * s->xi1 * s->w1 * y[2] - s->w1 * s->w1 * y[0];
    d[0] = y[2];
    d[1] = y[3];
    if (s->mu > 0.0) {
        double f2 = -2.0 * s->mu * s->xi2 * s->w2 * y[3] -
                    s->mu * s->w2 * s->w2 * y[1];
        d[2] = f1 - f2;
        d[3] = -f1 + (1.0 + s->mu) / s->mu * f2;
    } else {
        d[2] = f1;
        d[3] = -f1 - 2.0 * s->xi2 * s->w2 * y[3] - s->w2 * s->w2 * y[1];
    }
}

/* max |x2| over [0, t_end] by RK4 with 500 steps per period of
 * the fastest undamped mode, refined inside each step by the cubic Hermite
 * interpolant of (x2, x2') (interpolation error ~ dt^4/384). */
static double ref_peak(const ref_sys *s, double v0, double t_end,
                       double *t_at)
{
    double R = s->w1 / s->w2, mu = s->mu;
    double Om2 = 0.5 * sqrt((R + 1) * (R + 1) + mu) +
                 0.5 * sqrt((R - 1) * (R - 1) + mu);
    double wmax = fmax(Om2, fmax(R, 1.0)) * s->w2;
    double dt = 2.0 * 3.14159265358979 / (wmax * 500.0);
    long nsteps = (long)(t_end / dt) + 1;
    double y[4] = {0.0, 0.0, v0, 0.0}, k1[4], k2[4], k3[4], k4[4], tmp[4];
    double best = 0.0, tb = 0.0;
    for (long n = 0; n < nsteps; n++) {
        double f0 = y[1], d0 = y[3];
        ref_rhs(s, y, k1);
        for (int i = 0; i < 4; i++)
            tmp[i] = y[i] + 0.5 * dt * k1[i];
        ref_rhs(s, tmp, k2);
        for (int i = 0; i < 4; i++)
            tmp[i] = y[i] + 0.5 * dt * k2[i];
        ref_rhs(s, tmp, k3);
        for (int i = 0; i < 4; i++)
            tmp[i] = y[i] + dt * k3[i];
        ref_rhs(s, tmp, k4);
        for (int i = 0; i < 4; i++)
            y[i] += dt / 6.0 * (k1[i] + 2.0 * k2[i] + 2.0 * k3[i] + k4[i]);
        double f1 = y[1], d1 = y[3];
        if (fabs(f1) > best) {
            best = fabs(f1);
            tb = (n + 1) * dt;
        }
        if ((d0 > 0.0) != (d1 > 0.0)) { /* stationary point inside */
            double a = dt * d0;
            double b = 3.0 * (f1 - f0) - dt * (2.0 * d0 + d1);
            double c = 2.0 * (f0 - f1) + dt * (d0 + d1);
            double r[2];
            int nr = 0;
            if (fabs(c) < 1e-300) {
                if (b != 0.0)
                    r[nr++] = -a / (2.0 * b);
            } else {
                double disc = 4.0 * b * b - 12.0 * a * c;
                if (disc >= 0.0) {
                    double q = -0.5 * (2.0 * b + copysign(sqrt(disc), b));
                    r[nr++] = q / (3.0 * c);
                    if (q != 0.0)
                        r[nr++] = a / q;
                }
            }
            for (int j = 0; j < nr; j++) {
                double u = r[j];
                if (!(u >= 0.0 && u <= 1.0))
                    continue;
                double v = fabs(f0 + u * (a + u * (b + u * c)));
                if (v > best) {
                    best = v;
                    tb = (n + u) * dt;
                }
            }
        }
    }
    if (t_at)
        *t_at = tb;
    return best;
}

/* normalised reference peak (w2 = 1, v0 = 1) over 14 e-folds of the slowest
 * uncoupled decay (envelope e^-14 ~ 1e-6 of its start) */
static double ref_peak_norm(double R, double mu, double xi1, double xi2)
{
    ref_sys s = {R, 1.0, xi1, xi2, mu};
    double t_end = 14.0 / fmin(xi1 * R, xi2);
    return ref_peak(&s, 1.0, t_end, NULL);
}

/* ---- tests ----------------------------------------------------------------*/

static void test_table(void)
{
    /* method.md §11: w2 = 1, v0 = 1, xi1 = xi2 = 0.02, value = max|x2| */
    static const double tab[4][4] = {{1.00, 0.001, 8.4209, 8.4146},
                                     {0.80, 0.010, 2.7973, 2.8229},
                                     {1.00, 0.100, 2.6179, 2.6135},
                                     {1.25, 1.000, 1.1094, 1.1326}};
    for (int i = 0; i < 4; i++) {
        double pe = NAN, pp = NAN;
        gm_err e;
        int s1 = pair_peak_exact(tab[i][0], tab[i][1], 0.02, 0.02, &pe, NULL,
                                 &e);
        int s2 = pair_peak_paper(tab[i][0], tab[i][1], 0.02, 0.02, &pp, &e);
        CHECK(s1 == 0 && s2 == 0, "table R=%.2f mu=%.3f: both forms ok",
              tab[i][0], tab[i][1]);
        /* every printed digit: |got - table| <= half a unit of the 4th
         * decimal */
        CHECK_ABS(pe, tab[i][2], 0.5e-4, "table R=%.2f mu=%.3f exact",
                  tab[i][0], tab[i][1]);
        CHECK_ABS(pp, tab[i][3], 0.5e-4, "table R=%.2f mu=%.3f paper",
                  tab[i][0], tab[i][1]);
    }
}

static void test_limit(void)
{
    /* mu -> 0, R = 1: D_max -> 1/(e w^2 (xi1 + xi2)), i.e. with the
     * normalisation max|x2| = w1 v0 D_max (w = 1): 1/(e (xi1 + xi2)). */
    double xi = 0.02, lim = 1.0 / (E_NUM * 2.0 * xi), prev = INFINITY;
    for (int k = 0; k < 3; k++) {
        double mu = pow(10.0, -6.0 - 2.0 * k), pp;
        pair_peak_paper(1.0, mu, xi, xi, &pp, NULL);
        double err = fabs(pp / lim - 1.0);
        CHECK(err < prev && err < 2.0 * sqrt(mu),
              "paper -> 1/(e(xi1+xi2)) as mu -> 0: mu = %g, rel err %.3g",
              mu, err);
        prev = err;
    }
    double pp;
    pair_peak_paper(1.0, 1e-12, 0.01, 0.03, &pp, NULL);
    CHECK_REL(pp, 1.0 / (E_NUM * 0.04), 1e-5,
              "paper limit depends on xi1 + xi2 only (0.01/0.03)");
    /* the exact peak approaches it as the damping goes to 0 (the limit is
     * the paper's approximation; the exact mu = 0 peak differs by O(xi^2)) */
    for (int k = 0; k < 3; k++) {
        double x = (k == 0) ? 0.02 : (k == 1) ? 0.005 : 0.001, pe;
        gm_err e;
        int st = pair_peak_exact(1.0, 0.0, x, x, &pe, NULL, &e);
        double err = fabs(pe * E_NUM * 2.0 * x - 1.0);
        CHECK(st == 0 && err <= 5.0 * x * x,
              "exact mu = 0, R = 1, xi = %g: rel. distance to the limit "
              "%.3g <= 5 xi^2",
              x, err);
    }
    /* mu -> 0 is continuous onto the mu = 0 branch */
    double p0, p1;
    pair_peak_exact(1.0, 0.0, 0.02, 0.02, &p0, NULL, NULL);
    pair_peak_exact(1.0, 1e-10, 0.02, 0.02, &p1, NULL, NULL);
    CHECK_REL(p1, p0, 1e-4, "exact(mu = 1e-10) -> exact(mu = 0)");
    /* A5 at R = 1, mu = 0 is the limit itself */
    double a5;
    pair_peak_a5(1.0, 0.0, 0.015, 0.025, &a5, NULL);
    CHECK_REL(a5, 1.0 / (E_NUM * 0.04), 1e-14, "A5 limit at R=1, mu=0");
}

static void test_against_rk4(void)
{
    static const double cases[][4] = {
        {1.00, 0.001, 0.02, 0.02}, {0.80, 0.010, 0.02, 0.02},
        {1.25, 1.000, 0.02, 0.02}, {0.30, 0.050, 0.03, 0.02},
        {3.00, 0.200, 0.05, 0.01}, {1.00, 1.000, 0.01, 0.05},
        {1.00, 0.0016, 0.01, 0.05}, {2.00, 1e-4, 0.02, 0.02},
        {0.50, 1.000, 0.02, 0.02}, {1.00, 0.0, 0.02, 0.02},
        {0.70, 0.0, 0.03, 0.01},   {1.00, 0.001, 0.03, 0.01},
    };
    for (size_t i = 0; i < sizeof cases / sizeof cases[0]; i++) {
        const double *c = cases[i];
        double pe = NAN;
        gm_err e;
        int st = pair_peak_exact(c[0], c[1], c[2], c[3], &pe, NULL, &e);
        double ref = ref_peak_norm(c[0], c[1], c[2], c[3]);
        CHECK(st == 0, "exact ok R=%g mu=%g xi=%g/%g", c[0], c[1], c[2],
              c[3]);
        CHECK_REL(pe, ref, 1e-6, "exact vs RK4 R=%g mu=%g xi=%g/%g", c[0],
                  c[1], c[2], c[3]);
    }
}

/* R = 1, mu = 0, xi1 = xi2 = z: X2 = (2 z s + 1)/P(s)^2, P = s^2 + 2 z s + 1,
 * a defective double root.  With wd = sqrt(1 - z^2):
 *   L^-1[1/P^2]       = e^{-zt} (sin wd t - wd t cos wd t) / (2 wd^3)
 *   L^-1[(s+z)/P^2]   = t e^{-zt} sin(wd t) / (2 wd)
 * so x2 = 2 z L^-1[(s+z)/P^2] + (1 - 2 z^2) L^-1[1/P^2]. */
static void test_defective(void)
{
    double z = 0.02, wd = sqrt(1.0 - z * z);
    double tau[6] = {0.0, 0.7, 3.1, 25.0, 49.9, 180.0}, x2[6];
    gm_err e;
    int st = pair_exact_response(1.0, 0.0, z, z, 6, tau, x2, &e);
    CHECK(st == 0, "defective response ok");
    double worst = 0.0, scale = 1.0 / (2.0 * E_NUM * z);
    for (int k = 0; k < 6; k++) {
        double t = tau[k], ez = exp(-z * t);
        double g = ez * (sin(wd * t) - wd * t * cos(wd * t)) /
                   (2.0 * wd * wd * wd);
        double f = t * ez * sin(wd * t) / (2.0 * wd);
        double want = 2.0 * z * f + (1.0 - 2.0 * z * z) * g;
        worst = fmax(worst, fabs(x2[k] - want) / scale);
    }
    CHECK(worst < 1e-10,
          "exact x2(t) at the double root equals the analytic inverse "
          "Laplace transform (worst %.3g of the peak)",
          worst);
}

static double q_of(double R, double mu)
{
    return sqrt((R - 1) * (R - 1) + mu) / sqrt((R + 1) * (R + 1) + mu);
}

static void test_paper_region(void)
{
    /* method §5 claims the paper form within about 2 % of exact over
     * R in [0.8, 1.25], mu in [0.001, 1], xi = 0.02.  Measured (see
     * doc/pair-bounds.md): true near R = 1 and for small mu, false where the
     * beat/centre ratio q = rho2/rho1 = dOmega/(2 Omega0) exceeds ~0.15, where
     * the paper form over-predicts by up to 12 % (never under-predicts more
     * than 0.3 %).  Test what holds (fine grid: 2.0 % where q < 0.15); pin
     * the over-prediction. */
    double worst_hi = 0.0, worst_lo = 0.0, worst_q = 0.0;
    int n = 0;
    for (int i = 0; i <= 9; i++) {
        double R = 0.8 * pow(1.25 / 0.8, i / 9.0);
        for (int j = 0; j <= 6; j++) {
            double mu = 1e-3 * pow(1e3, j / 6.0), pe, pp;
            pair_peak_exact(R, mu, 0.02, 0.02, &pe, NULL, NULL);
            pair_peak_paper(R, mu, 0.02, 0.02, &pp, NULL);
            double r = pp / pe - 1.0;
            worst_hi = fmax(worst_hi, r);
            worst_lo = fmin(worst_lo, r);
            if (q_of(R, mu) < 0.15)
                worst_q = fmax(worst_q, fabs(r));
            n++;
        }
    }
    CHECK(worst_q <= 0.025,
          "paper within 2.5 %% of exact where q < 0.15 in R [0.8,1.25] x mu "
          "[1e-3,1], xi 0.02 (worst %.4f)",
          worst_q);
    CHECK(worst_lo >= -0.005 && worst_hi <= 0.13,
          "paper/exact - 1 in [-0.5 %%, +13 %%] on that region (%d pts: "
          "%.4f .. %.4f)",
          n, worst_lo, worst_hi);
    /* the claim's counter-example, against the independent RK4 */
    double pp, ref = ref_peak_norm(0.8, 0.3, 0.02, 0.02);
    pair_peak_paper(0.8, 0.3, 0.02, 0.02, &pp, NULL);
    CHECK(pp / ref - 1.0 > 0.09 && pp / ref - 1.0 < 0.11,
          "counter-example to the 2 %% claim: R=0.8 mu=0.3 paper/RK4 - 1 = "
          "%.4f",
          pp / ref - 1.0);
}

static void test_validity_grid(void)
{
    /* the issue's grid, coarse: R in [0.5, 2], mu in [1e-4, 1], xi in
     * {0.005, 0.02, 0.05}, xi1 = xi2.  Full grid: bench_pair --grid.  Holds:
     * within 3 % wherever q < 0.15 (checked) ; beyond that the paper form
     * over-predicts up to ~15 % and under-predicts at most ~1.4 %. */
    static const double xis[3] = {0.005, 0.02, 0.05};
    for (int x = 0; x < 3; x++) {
        double wq = 0.0, lo = 0.0, hi = 0.0;
        for (int i = 0; i <= 12; i++) {
            double R = 0.5 * pow(4.0, i / 12.0);
            for (int j = 0; j <= 8; j++) {
                double mu = 1e-4 * pow(1e4, j / 8.0), pe, pp;
                gm_err e;
                if (pair_peak_exact(R, mu, xis[x], xis[x], &pe, NULL, &e) ||
                    pair_peak_paper(R, mu, xis[x], xis[x], &pp, &e)) {
                    CHECK(0, "grid point R=%g mu=%g: %s", R, mu, e.msg);
                    continue;
                }
                double r = pp / pe - 1.0;
                lo = fmin(lo, r);
                hi = fmax(hi, r);
                if (q_of(R, mu) < 0.15)
                    wq = fmax(wq, fabs(r));
            }
        }
        CHECK(wq <= 0.03, "grid xi=%g: paper within 3 %% where q < 0.15 "
                          "(worst %.4f)", xis[x], wq);
        CHECK(lo >= -0.02 && hi <= 0.16,
              "grid xi=%g: paper/exact - 1 in [-2 %%, +16 %%] (%.4f .. %.4f)",
              xis[x], lo, hi);
    }
    /* the seed's own analog region (Appendix A: f1 = 50 Hz, f2 = 40..60 Hz,
     * xi1 + xi2 = 0.04): unequal damping at small mu is where the paper form
     * under-predicts (xi1 = 0.03, xi2 = 0.01, mu = 0.001, R = 1: -3.4 %,
     * confirmed by RK4 here) */
    double pp, ref = ref_peak_norm(1.0, 0.001, 0.03, 0.01);
    pair_peak_paper(1.0, 0.001, 0.03, 0.01, &pp, NULL);
    CHECK(pp / ref - 1.0 < -0.03 && pp / ref - 1.0 > -0.04,
          "seed region counter-example xi 0.03/0.01 mu 0.001 R 1: "
          "paper/RK4 - 1 = %.4f",
          pp / ref - 1.0);
}

static void test_a5(void)
{
    /* [R-A5] re-derived: D2max of [R-21] with theta = 0, xi_n dropped.  The
     * seed calls it "an excellent estimate of the peak" (Fig. A-5): holds to
     * 2 % where the beat/centre ratio q < 0.1, for xi 0.005..0.05. */
    static const double xis[3] = {0.005, 0.02, 0.05};
    double worst = 0.0;
    for (int x = 0; x < 3; x++)
        for (int i = 0; i <= 12; i++) {
            double R = 0.8 * pow(1.25 / 0.8, i / 12.0);
            for (int j = 0; j <= 8; j++) {
                double mu = 1e-4 * pow(1e4, j / 8.0), pe, pa;
                if (q_of(R, mu) >= 0.1)
                    continue;
                pair_peak_exact(R, mu, xis[x], xis[x], &pe, NULL, NULL);
                pair_peak_a5(R, mu, xis[x], xis[x], &pa, NULL);
                worst = fmax(worst, fabs(pa / pe - 1.0));
            }
        }
    CHECK(worst <= 0.02, "A5 within 2 %% of exact where q < 0.1 (worst %.4f)",
          worst);
    /* an explicit value: R = 1, mu = 0.01, xi = 0.02: dOmega = 0.1,
     * 2 beta = 0.0402, alpha = atan(0.1/0.0402) */
    double a5, dO = 0.1, tb = 0.02 + 1.01 * 0.02, al = atan(dO / tb);
    pair_peak_a5(1.0, 0.01, 0.02, 0.02, &a5, NULL);
    CHECK_REL(a5, exp(-al * tb / dO) / sqrt(dO * dO + tb * tb), 1e-14,
              "A5 value at R=1 mu=0.01");
    /* [R-A7]: C = A5(mu)/A5(mu=0) at R = 1, "a very good estimate of C"
     * (Fig. A-6): against the exact coupling factor */
    double wc = 0.0;
    for (int j = 0; j < 4; j++) {
        double mu = pow(10.0, -3.0 + j), C, a, a0;
        pair_coupling_factor(1.0, mu, 0.02, 0.02, &C, NULL);
        pair_peak_a5(1.0, mu, 0.02, 0.02, &a, NULL);
        pair_peak_a5(1.0, 0.0, 0.02, 0.02, &a0, NULL);
        wc = fmax(wc, fabs((a / a0) / C - 1.0));
    }
    CHECK(wc <= 0.03, "A7 within 3 %% of the exact C at R = 1 (worst %.4f)",
          wc);
}

static void test_params_and_q(void)
{
    /* hand example, n_i = 2 */
    double Psi[2] = {1.0, 2.0};
    double Mres[4] = {3.0, 0.5, 0.5, 1.0}, M0[4] = {1.0, 0.0, 0.0, 0.5};
    double mis[2] = {0.3, -0.1};
    gm_pair_params p;
    gm_err e;
    int st = pair_params_derive(50.0, 0.03, 2, Psi, Mres, M0, mis, 45.0, 0.02,
                                &p, &e);
    CHECK(st == 0, "params derive ok");
    CHECK_REL(p.M_l, 6.0, 1e-15, "M_l = Psi^T (M_res - M0) Psi");
    CHECK_REL(p.m_sl, 0.01, 1e-12, "m_sl = (Psi^T m_is)^2");
    CHECK_REL(p.mu, 0.01 / 7.0, 1e-12, "mu = m_sl/(1+M_l)");
    CHECK_REL(p.omega1, 50.0 / sqrt(7.0), 1e-15, "omega1");
    CHECK_REL(p.xi1, 0.03 / sqrt(7.0), 1e-15, "xi1");
    CHECK_REL(p.R, 50.0 / sqrt(7.0) / 45.0, 1e-15, "R");
    CHECK(p.omega2 == 45.0 && p.xi2 == 0.02, "omega2, xi2");
    st = pair_params_derive(50.0, 0.03, 2, Psi, Mres, NULL, mis, 45.0, 0.02,
                            &p, &e);
    CHECK(st == 0 && fabs(p.M_l - 9.0) < 1e-14, "M0 = NULL is zero");

    /* Q_sl [R-23] in physical units against RK4 of the dimensional [B-1] */
    double Psi1 = 1.3, Mr = 0.2, M01 = 0.05, m1 = 0.4;
    st = pair_params_derive(40.0, 0.015, 1, &Psi1, &Mr, &M01, &m1, 37.0, 0.02,
                            &p, &e);
    double v0 = 0.3, Q = NAN, tpk;
    int st2 = pair_q_sl(&p, v0, GM_PAIR_EXACT, &Q, &e);
    ref_sys rs = {p.omega1, p.omega2, p.xi1, p.xi2, p.mu};
    double ref = sqrt(p.m_sl) / (1.0 + p.M_l) *
                 ref_peak(&rs, v0, 14.0 / (p.omega2 * fmin(p.xi1 * p.R,
                                                           p.xi2)),
                          &tpk);
    CHECK(st == 0 && st2 == 0, "dimensional pair ok");
    CHECK_REL(Q, ref, 1e-6, "Q_sl exact = sqrt(m_sl)/(1+M_l) max|x2| (RK4, "
                            "w1=%.3f w2=37 v0=0.3)", p.omega1);
    double Qp, pk, pe;
    pair_q_sl(&p, v0, GM_PAIR_PAPER, &Qp, NULL);
    pair_peak_paper(p.R, p.mu, p.xi1, p.xi2, &pk, NULL);
    pair_peak_exact(p.R, p.mu, p.xi1, p.xi2, &pe, NULL, NULL);
    CHECK_REL(Qp / Q, pk / pe, 1e-12, "Q_sl paper scales like exact");
    gm_pair_params p0 = p;
    p0.m_sl = 0.0;
    p0.mu = 0.0;
    CHECK(pair_q_sl(&p0, v0, GM_PAIR_PAPER, &Q, NULL) == 0 && Q == 0.0,
          "m_sl = 0 gives Q_sl = 0");

    /* v0 [R-29] and the §4 limit it comes from: at R = 1, mu -> 0 the paper
     * peak driven by v0 equals the SRS peak D^P = A^P / w^2 */
    double w = 30.0, A = 5.0, xi = 0.02;
    st = pair_v0(w, xi, xi, A, &v0, &e);
    CHECK(st == 0, "v0 ok");
    CHECK_REL(w * v0, E_NUM * 2.0 * xi * A, 1e-15, "w1 v0 = e (xi1+xi) A^P");
    pair_peak_paper(1.0, 1e-12, xi, xi, &pk, NULL);
    CHECK_REL(v0 / w * pk, A / (w * w), 1e-5,
              "v0 reproduces D^P = A^P/w^2 at R = 1, mu -> 0");

    /* rigid-body mode R = 0 [R-D] and srs-coupled */
    CHECK(pair_q_sl_rigid(0.25, 0.8, &Q, NULL) == 0 && Q == 0.5 * 0.8,
          "rigid Q_sl = sqrt(m_sl) D_l");
    st = pair_params_derive(0.0, 0.0, 1, &Psi1, &Mr, &M01, &m1, 37.0, 0.02,
                            &p, &e);
    CHECK(st == 0 && p.R == 0.0 && p.omega1 == 0.0, "rigid LV mode: R = 0");
    double Qr, Qc;
    pair_q_sl_rigid(p.m_sl, 0.8, &Qr, NULL);
    st = pair_q_sl_srs_coupled(&p, 0.8, &Qc, &e);
    CHECK(st == 0 && Qc == Qr, "srs-coupled at R = 0 is the rigid bound");
    st = pair_q_sl(&p, 1.0, GM_PAIR_PAPER, &Q, &e);
    CHECK(st == GMSS_E_ARG && strstr(e.msg, "rigid") != NULL,
          "elastic Q_sl refuses R = 0: %s", e.msg);

    /* coupling factor against RK4 peaks */
    double C;
    st = pair_coupling_factor(1.0, 0.001, 0.02, 0.02, &C, &e);
    double r1 = ref_peak_norm(1.0, 0.001, 0.02, 0.02);
    double r0 = ref_peak_norm(1.0, 0.0, 0.02, 0.02);
    CHECK(st == 0, "coupling ok");
    CHECK_REL(C, r1 / r0, 2e-6, "C_sl(1, 0.001) = peak(mu)/peak(0) (RK4)");
    pair_coupling_factor(0.0, 0.3, 0.02, 0.02, &C, NULL);
    CHECK(C == 1.0, "C_sl = 1 for a rigid-body LV mode");
    int capped = 1;
    for (int i = 0; i < 5; i++) {
        pair_coupling_factor(0.5 + 0.4 * i, 0.05, 0.02, 0.02, &C, NULL);
        capped &= (C > 0.0 && C <= 1.0);
    }
    CHECK(capped, "0 < C_sl <= 1");
    st = pair_params_derive(40.0, 0.015, 1, &Psi1, &Mr, &M01, &m1, 37.0,
                            0.02, &p, &e);
    pair_coupling_factor(p.R, p.mu, p.xi1, p.xi2, &C, NULL);
    pair_q_sl_srs_coupled(&p, 0.8, &Qc, NULL);
    CHECK_REL(Qc, sqrt(p.m_sl) * 0.8 * C, 1e-15,
              "srs-coupled Q = sqrt(m_sl) D_l C_sl");
}

static void test_bad_input(void)
{
    gm_err e;
    gm_pair_params p;
    double Psi = 1.0, Mr = -1.5, m = 0.3, out = 42.0;
    int st = pair_params_derive(10.0, 0.02, 1, &Psi, &Mr, NULL, &m, 5.0,
                                0.02, &p, &e);
    CHECK(st == GMSS_E_ARG && strstr(e.msg, "1 + M_l = -0.5") != NULL,
          "1 + M_l <= 0 rejected, names it: %s", e.msg);
    Mr = -1.0;
    st = pair_params_derive(10.0, 0.02, 1, &Psi, &Mr, NULL, &m, 5.0, 0.02,
                            &p, &e);
    CHECK(st == GMSS_E_ARG, "1 + M_l = 0 rejected");
    Mr = 0.1;
    st = pair_params_derive(10.0, -0.01, 1, &Psi, &Mr, NULL, &m, 5.0, 0.02,
                            &p, &e);
    CHECK(st == GMSS_E_ARG && strstr(e.msg, "xi_l") != NULL,
          "negative LV damping: %s", e.msg);
    st = pair_params_derive(10.0, 0.01, 1, &Psi, &Mr, NULL, &m, 5.0, -0.02,
                            &p, &e);
    CHECK(st == GMSS_E_ARG && strstr(e.msg, "xi_s") != NULL,
          "negative spacecraft damping: %s", e.msg);
    st = pair_params_derive(10.0, 0.01, 1, &Psi, &Mr, NULL, &m, 0.0, 0.02,
                            &p, &e);
    CHECK(st == GMSS_E_ARG && strstr(e.msg, "omega_s") != NULL,
          "omega_s = 0: %s", e.msg);
    st = pair_params_derive(10.0, 0.01, 1, &Psi, &Mr, NULL, &m, -5.0, 0.02,
                            &p, &e);
    CHECK(st == GMSS_E_ARG, "omega_s < 0");
    st = pair_params_derive(-1.0, 0.01, 1, &Psi, &Mr, NULL, &m, 5.0, 0.02,
                            &p, &e);
    CHECK(st == GMSS_E_ARG && strstr(e.msg, "Omega_l") != NULL,
          "Omega_l < 0: %s", e.msg);
    st = pair_params_derive(10.0, 0.01, GM_PAIR_MAX_NI + 1, &Psi, &Mr, NULL,
                            &m, 5.0, 0.02, &p, &e);
    CHECK(st == GMSS_E_ARG, "n_i = GM_PAIR_MAX_NI + 1 = %d refused",
          GM_PAIR_MAX_NI + 1);
    st = pair_peak_exact(1.0, 0.1, -0.02, 0.02, &out, NULL, &e);
    CHECK(st == GMSS_E_ARG && out == 42.0 && strstr(e.msg, "xi1") != NULL,
          "exact: negative xi1, output untouched: %s", e.msg);
    st = pair_peak_exact(1.0, 0.1, 0.02, 0.0, &out, NULL, &e);
    CHECK(st == GMSS_E_ARG, "exact: xi2 = 0 (no decay) rejected");
    st = pair_peak_paper(1.0, 0.1, 0.02, -1e-3, &out, &e);
    CHECK(st == GMSS_E_ARG && strstr(e.msg, "xi2") != NULL,
          "paper: negative xi2: %s", e.msg);
    st = pair_peak_paper(1.0, 0.0, 0.02, 0.02, &out, &e);
    CHECK(st == GMSS_E_ARG, "paper: mu = 0 rejected (theta 0/0): %s", e.msg);
    st = pair_peak_paper(-1.0, 0.1, 0.02, 0.02, &out, &e);
    CHECK(st == GMSS_E_ARG, "paper: R < 0");
    st = pair_peak_exact(0.0, 0.1, 0.02, 0.02, &out, NULL, &e);
    CHECK(st == GMSS_E_ARG, "exact: R = 0 (rigid) rejected: %s", e.msg);
    st = pair_peak_exact(NAN, 0.1, 0.02, 0.02, &out, NULL, &e);
    CHECK(st == GMSS_E_ARG, "exact: R = NaN");
    st = pair_peak_exact(1.0, -0.1, 0.02, 0.02, &out, NULL, &e);
    CHECK(st == GMSS_E_ARG, "exact: mu < 0");
    st = pair_peak_exact(1.0, 0.1, 0.02, 1.5, &out, NULL, &e);
    CHECK(st == GMSS_E_ARG, "exact: xi >= 1");
    st = pair_v0(0.0, 0.02, 0.02, 1.0, &out, &e);
    CHECK(st == GMSS_E_ARG, "v0: omega1 = 0: %s", e.msg);
    st = pair_v0(-3.0, 0.02, 0.02, 1.0, &out, &e);
    CHECK(st == GMSS_E_ARG, "v0: omega1 < 0");
    st = pair_v0(3.0, 0.02, -0.02, 1.0, &out, &e);
    CHECK(st == GMSS_E_ARG, "v0: negative xi");
    st = pair_q_sl_rigid(-1.0, 1.0, &out, &e);
    CHECK(st == GMSS_E_ARG, "rigid: m_sl < 0");
    CHECK(out == 42.0, "no output written on any failure");
}

static void test_batch(void)
{
    enum { N = 48 };
    double R[N], mu[N], x1[N], x2[N], pk1[N], pk2[N], ref;
    for (int k = 0; k < N; k++) {
        R[k] = 0.5 + 1.5 * k / (N - 1.0);
        mu[k] = pow(10.0, -4.0 + 4.0 * ((k * 7) % N) / (N - 1.0));
        x1[k] = 0.01 + 0.002 * (k % 5);
        x2[k] = 0.01 + 0.003 * (k % 3);
    }
    for (int f = 0; f < 2; f++) {
        gm_pair_form form = f ? GM_PAIR_EXACT : GM_PAIR_PAPER;
        gm_err e;
        int s1 = pair_peak_batch(form, N, R, mu, x1, x2, 1, pk1, &e);
        int s2 = pair_peak_batch(form, N, R, mu, x1, x2, 2, pk2, &e);
        int same = s1 == 0 && s2 == 0;
        for (int k = 0; k < N && same; k++) {
            pair_peak(form, R[k], mu[k], x1[k], x2[k], &ref, NULL);
            same = pk1[k] == ref && pk2[k] == ref;
        }
        CHECK(same, "batch %s: 1 and 2 threads equal single calls",
              f ? "exact" : "paper");
        double keep = x1[37], keep2 = x1[41];
        x1[37] = -0.1;
        x1[41] = -0.2;
        int s3 = pair_peak_batch(form, N, R, mu, x1, x2, 2, pk2, &e);
        CHECK(s3 == GMSS_E_ARG && strncmp(e.msg, "pair 37: ", 9) == 0,
              "batch %s reports the lowest bad pair: %s",
              f ? "exact" : "paper", e.msg);
        x1[37] = keep;
        x1[41] = keep2;
    }
}


/* ---- robustness (issue #7) -------------------------------------------------
 * Extremely light spacecraft (mu down to 1e-14): the paper form tends to the
 * mu -> 0 limit of §5, max|x2| = R/(e (xi1 + xi2)) at R = 1 (D_max =
 * 1/(e w^2 (xi1 + xi2))), to 1e-6 at mu = 1e-14 and within 2 sqrt(mu) at
 * mu = 1e-9; the exact form is continuous onto its mu = 0 branch.
 * Extremely heavy spacecraft (mu = 1 .. 1e4, beyond the small-mass
 * assumption [R-10]): both forms finite and positive; the exact peak equals
 * the independent RK4 of [B-1]; the paper form is reported, not trusted
 * (its distance from the exact peak is printed). */
static void test_robust(void)
{
    const double xi = 0.02, lim = 1.0 / (E_NUM * 2.0 * xi);
    double pp, pe, p0;
    gm_err e = {0};
    int st = pair_peak_paper(1.0, 1e-14, xi, xi, &pp, &e);
    CHECK(st == 0 && fabs(pp / lim - 1) < 1e-6, "robustness: paper, mu = "
          "1e-14: max|x2| = 1/(e (xi1+xi2)) to 1e-6 (rel %.2e)",
          fabs(pp / lim - 1));
    st = pair_peak_paper(1.0, 1e-9, xi, xi, &pp, &e);
    CHECK(st == 0 && fabs(pp / lim - 1) < 2 * sqrt(1e-9), "robustness: "
          "paper, mu = 1e-9: within 2 sqrt(mu) of the limit (rel %.2e)",
          fabs(pp / lim - 1));
    st = pair_peak_exact(1.0, 1e-9, xi, xi, &pe, NULL, &e);
    pair_peak_exact(1.0, 0.0, xi, xi, &p0, NULL, NULL);
    CHECK(st == 0 && fabs(pe / p0 - 1) < 1e-4, "robustness: exact, mu = "
          "1e-9 -> exact mu = 0 (rel %.2e)", fabs(pe / p0 - 1));
    /* off tuning (R = 0.5, 2) the light pair is finite and positive too */
    for (int k = 0; k < 2; k++) {
        double R = k ? 2.0 : 0.5;
        int s1 = pair_peak_paper(R, 1e-9, xi, xi, &pp, &e);
        int s2 = pair_peak_exact(R, 1e-9, xi, xi, &pe, NULL, &e);
        double ref = ref_peak_norm(R, 1e-9, xi, xi);
        CHECK(s1 == 0 && s2 == 0 && isfinite(pp) && pp > 0 &&
              fabs(pe / ref - 1) < 1e-3, "robustness: mu = 1e-9, R = %g: "
              "paper %.6g finite, exact %.6g = RK4 %.6g", R, pp, pe, ref);
    }
    /* heavy */
    const double mus[3] = {1.0, 10.0, 100.0};
    const double Rs[3] = {0.5, 1.0, 2.0};
    for (int i = 0; i < 3; i++)
        for (int j = 0; j < 3; j++) {
            double R = Rs[j], mu = mus[i];
            int s1 = pair_peak_paper(R, mu, xi, xi, &pp, &e);
            char m1[256];
            snprintf(m1, sizeof m1, "%s", s1 ? e.msg : "");
            int s2 = pair_peak_exact(R, mu, xi, xi, &pe, NULL, &e);
            double ref = ref_peak_norm(R, mu, xi, xi);
            printf("# heavy pair R %g mu %g: paper %.6g (rc %d %s) exact "
                   "%.6g RK4 %.6g\n", R, mu, pp, s1, m1, pe, ref);
            CHECK((s1 == 0 && isfinite(pp) && pp > 0) ||
                  (s1 == GMSS_E_NUMERIC && strstr(m1, "mu") != NULL),
                  "robustness: heavy mu = %g, R = %g: paper finite or a "
                  "named GMSS_E_NUMERIC", mu, R);
            CHECK(s2 == 0 && fabs(pe / ref - 1) < 1e-3, "robustness: heavy "
                  "mu = %g, R = %g: exact %.6g = RK4 %.6g", mu, R, pe, ref);
        }
    /* mu = 1e4 with xi2 = 0.02: the light LV mass on the spacecraft's
     * spring-damper is overdamped (local damping xi2 sqrt(mu) = 2 > 1), so
     * the impulse idealisation has no two underdamped modes: both forms
     * return a named GMSS_E_NUMERIC, never a number */
    {
        int s1 = pair_peak_paper(1.0, 1e4, xi, xi, &pp, &e);
        CHECK(s1 == GMSS_E_NUMERIC && strstr(e.msg, "mu = 10000"),
              "robustness: mu = 1e4, paper: GMSS_E_NUMERIC (%s)", e.msg);
        int s2 = pair_peak_exact(1.0, 1e4, xi, xi, &pe, NULL, &e);
        CHECK(s2 == GMSS_E_NUMERIC && strstr(e.msg, "underdamped"),
              "robustness: mu = 1e4, exact: GMSS_E_NUMERIC (%s)", e.msg);
    }
}

/* ---- issue 20: the Newton root path against the scan --------------------
 * pair_peak_paper (phase Newton, vectorised over blocks) against
 * pair_peak_paper_scan (the 64-step scan and Illinois iteration, an
 * independent root finder of the same [R-22]) on a wide grid: R 0.01 … 100,
 * mu 1e-10 … 10, unequal and zero dampings.  Same status everywhere, same
 * peak to PAIR_NEWTON_SCAN_RTOL (a few ulps: both roots are exact to
 * rounding and the peak is stationary in tau); batch == single calls. */
#define PAIR_NEWTON_SCAN_RTOL 1e-14

static void test_newton_vs_scan(void)
{
    static const double xs[][2] = {{0.02, 0.02}, {0.0005, 0.05},
                                   {0.3, 0.0},   {0.0, 0.1},
                                   {0.05, 0.05}, {0.9, 0.9}};
    enum { NMAX = 8000 };
    static double R[NMAX], mu[NMAX], x1[NMAX], x2[NMAX], pb[NMAX];
    int n = 0, nstat = 0, nok = 0;
    double worst = 0, wR = 0, wmu = 0;
    for (double r = 0.01; r < 100; r *= 1.12)
        for (double m = 1e-10; m <= 10; m *= 2.2)
            for (int x = 0; x < 6; x++) {
                double pn, ps;
                gm_err en, es;
                int sn = pair_peak_paper(r, m, xs[x][0], xs[x][1], &pn, &en);
                int ss = pair_peak_paper_scan(r, m, xs[x][0], xs[x][1], &ps,
                                              &es);
                if (sn != ss) {
                    nstat++;
                    continue;
                }
                if (sn)
                    continue;
                nok++;
                double d = fabs(pn / ps - 1);
                if (d > worst) {
                    worst = d;
                    wR = r;
                    wmu = m;
                }
                if (n < NMAX) {
                    R[n] = r;
                    mu[n] = m;
                    x1[n] = xs[x][0];
                    x2[n] = xs[x][1];
                    n++;
                }
            }
    CHECK(nstat == 0 && nok > 10000,
          "paper Newton vs scan: same status on the wide grid (%d "
          "differ, %d evaluated)", nstat, nok);
    CHECK(worst <= PAIR_NEWTON_SCAN_RTOL,
          "paper Newton vs scan: max rel diff %.3g <= %g (at R %g mu %g)",
          worst, PAIR_NEWTON_SCAN_RTOL, wR, wmu);
    int same = pair_peak_batch(GM_PAIR_PAPER, (size_t)n, R, mu, x1, x2, 2, pb,
                               NULL) == 0;
    for (int k = 0; k < n && same; k++) {
        double v;
        same = pair_peak_paper(R[k], mu[k], x1[k], x2[k], &v, NULL) == 0 &&
               v == pb[k];
    }
    CHECK(same, "paper batch of %d (blocks, 2 threads) == single calls", n);
}

/* ---- issue 20, session 11: the exact search's fast paths -----------------
 * pair_peak_exact now factors the quartic instead of calling dgeev, defers
 * and refines candidates by a Taylor series at the sampled maximum, and
 * tracks the stop rule's exponentials by recurrence.  Checked here against
 * what none of that uses: the direct closed form (pair_exact_response, one
 * cexp per time) evaluated (a) at the returned t_peak — the value must be
 * the peak to rounding and a maximum of |x2| — and (b) densely, 64 points
 * per period of the fastest mode, out to 20 e-folds of the slowest mode's
 * decay (at most PAIR_DENSE_T_MAX): no sample may exceed the peak (the stop rule missed nothing) and
 * the best sample is within the sampling loss cos(pi/64) of it.  The roots
 * themselves are checked against the RK4 of [B-1] above (test_against_rk4,
 * test_robust), which uses neither.  The grid includes mu = 0 (uncoupled
 * factors, no Newton), R = 1 with mu = 1e-10 (near the coalescence), unequal
 * dampings, and mu = 1e4 at R = 0.05 (a slow mode with Re p = -2.5e-8 and a
 * fast one at -50: with the fast mode as p2 the closed form was NaN). */
#define PAIR_EXACT_TPEAK_RTOL 1e-13 /* value at t_peak: rounding of x2 */
/* horizon cap of the dense scan (time 2 pi = one spacecraft period): the
 * lightest damping here decays 20 e-folds by ~1e3 except at mu = 10 with
 * xi2 = 0.005 (it then covers 2.6 e-folds, ~7 % left of the envelope, still
 * far past every peak the search returns) */
#define PAIR_DENSE_T_MAX 1500.0
/* and of its samples (test time; at R = 20 the horizon is then ~130, 180
 * of the stiff mode's periods and 20 of the spacecraft's) */
#define PAIR_DENSE_MAX_SAMPLES 30000L

static double dense_max(double R, double mu, double xi1, double xi2,
                        double t_end)
{
    enum { NB = 4096 };
    double tau[NB], x[NB], wmax = fmax(1.0, R) * sqrt(1.0 + mu) * 1.2;
    double dt = 2.0 * 3.14159265358979 / (64.0 * wmax), best = 0.0;
    long n = (long)(t_end / dt) + 1;
    if (n > PAIR_DENSE_MAX_SAMPLES)
        n = PAIR_DENSE_MAX_SAMPLES;
    for (long k0 = 0; k0 < n; k0 += NB) {
        int m = (int)(n - k0 < NB ? n - k0 : NB);
        for (int i = 0; i < m; i++)
            tau[i] = (k0 + i) * dt;
        if (pair_exact_response(R, mu, xi1, xi2, (size_t)m, tau, x, NULL))
            return NAN;
        for (int i = 0; i < m; i++)
            best = fmax(best, fabs(x[i]));
    }
    return best;
}

static void test_exact_fast(void)
{
    static const double Rs[] = {0.05, 0.3, 0.8, 0.97, 1.0, 1.03, 1.25, 3.0,
                                20.0};
    static const double mus[] = {0.0, 1e-10, 1e-4, 0.01, 0.3, 1.0, 10.0};
    static const double xs[][2] = {{0.02, 0.02}, {0.005, 0.05}, {0.1, 0.01}};
    int n = 0, bad_val = 0, bad_max = 0, bad_dense = 0, bad_st = 0;
    double worst_val = 0, worst_dense = 0, worst_loss = 0;
    for (size_t i = 0; i < sizeof Rs / sizeof Rs[0]; i++)
        for (size_t j = 0; j < sizeof mus / sizeof mus[0]; j++)
            for (size_t x = 0; x < sizeof xs / sizeof xs[0]; x++) {
                double R = Rs[i], mu = mus[j], x1 = xs[x][0], x2 = xs[x][1];
                double pk, tp;
                gm_err e;
                if (pair_peak_exact(R, mu, x1, x2, &pk, &tp, &e)) {
                    bad_st++;
                    printf("# exact fast R %g mu %g xi %g/%g: %s\n", R, mu,
                           x1, x2, e.msg);
                    continue;
                }
                n++;
                double tt[3] = {tp, tp * (1 - 1e-6), tp * (1 + 1e-6)}, v[3];
                pair_exact_response(R, mu, x1, x2, 3, tt, v, NULL);
                double dv = fabs(fabs(v[0]) / pk - 1);
                worst_val = fmax(worst_val, dv);
                if (dv > PAIR_EXACT_TPEAK_RTOL)
                    bad_val++;
                if (fabs(v[1]) > pk * (1 + PAIR_EXACT_TPEAK_RTOL) ||
                    fabs(v[2]) > pk * (1 + PAIR_EXACT_TPEAK_RTOL))
                    bad_max++;
                /* under valgrind every 4th point gets the dense scan (the
                 * same code paths; the scan is 97 % of this test's time) */
                if (check_under_valgrind() && n % 4 != 1)
                    continue;
                double t_end = 20.0 / fmin(x1 * R, x2 / (1.0 + mu));
                if (t_end > PAIR_DENSE_T_MAX)
                    t_end = PAIR_DENSE_T_MAX;
                double dm = dense_max(R, mu, x1, x2, fmax(t_end, 2 * tp));
                double over = dm / pk - 1;
                worst_dense = fmax(worst_dense, over);
                worst_loss = fmin(worst_loss, over);
                if (!(over <= PAIR_EXACT_TPEAK_RTOL) ||
                    !(over >= cos(3.14159265358979 / 64) - 1 - 1e-3))
                    bad_dense++;
            }
    {
        double pk, tp;
        gm_err e;
        int st = pair_peak_exact(0.05, 1e4, 0.005, 0.005, &pk, &tp, &e);
        CHECK(st == 0 && isfinite(pk) && pk > 0,
              "exact at R = 0.05, mu = 1e4 (slow mode Re p = -2.5e-8): ok, "
              "peak %.6g at %.6g%s%s", pk, tp, st ? ": " : "",
              st ? e.msg : "");
        double tt = tp, v = NAN;
        pair_exact_response(0.05, 1e4, 0.005, 0.005, 1, &tt, &v, NULL);
        CHECK_REL(fabs(v), pk, PAIR_EXACT_TPEAK_RTOL,
                  "exact at R = 0.05, mu = 1e4: x2(t_peak) = peak");
    }
    CHECK(bad_st == 0 && n > 150, "exact fast: %d grid points ok, %d "
          "failed", n, bad_st);
    CHECK(bad_val == 0, "exact fast: |x2(t_peak)| = peak to %g (worst "
          "%.3g, %d beyond)", PAIR_EXACT_TPEAK_RTOL, worst_val, bad_val);
    CHECK(bad_max == 0, "exact fast: t_peak is a maximum of |x2| (%d not)",
          bad_max);
    CHECK(bad_dense == 0, "exact fast: dense direct samples out to 20 "
          "e-folds never above the peak (worst %+.3g) and within the "
          "sampling loss of it (worst %+.3g); %d beyond", worst_dense,
          worst_loss, bad_dense);
}

int main(void)
{
    test_table();
    test_limit();
    test_against_rk4();
    test_defective();
    test_paper_region();
    test_validity_grid();
    test_a5();
    test_params_and_q();
    test_bad_input();
    test_batch();
    test_newton_vs_scan();
    test_robust();
    test_exact_fast();
    return check_done();
}
