/* pair.c — pair bound Q_sl (method.md §4, §5, §5b); see pair.h.
 *
 * Read top to bottom: argument checks, the pair parameters, the paper
 * closed form [R-16 … R-22] and its simplified form [R-A5], the exact 2-DOF
 * impulse response and its peak, then Q_sl, v0, the rigid-body
 * case [R-D], the §5b coupling factor and the threaded batch.
 */
#include "pair.h"

#include <complex.h>
#include <float.h>
#include <limits.h>
#include <math.h>

#include "lapack.h"

#ifdef _OPENMP
#include <omp.h>
#endif

#ifndef M_PI
#define M_PI 3.14159265358979323846
#endif
#define PAIR_E 2.71828182845904523536 /* e of [R-28]/[R-29] */

/* Paper form, root tau_k of: the bracket (0, pi/rho_k) is scanned in
 * PAIR_TAU_SCAN steps for the first sign change of the stationarity function
 * (the smallest positive root), then an Illinois iteration narrows it until
 * its width is PAIR_TAU_RTOL of the bracket — the peak value is stationary
 * there, so it is then exact to rounding. */
#define PAIR_TAU_SCAN 64
#define PAIR_TAU_RTOL 1e-14
#define PAIR_TAU_MAXIT 200
/* The fast path (paper_tau_newton) iterates on the phase x = rho tau in
 * (0, pi): it takes a last Newton step once a step is below PAIR_TAU_XTOL
 * (absolute in x; the convergence is quadratic, so that step leaves an
 * error ~1e-24, below rounding; the rounding noise of the phase function
 * is ~1e-15, so a smaller tolerance would only chase it).  It gives up
 * after PAIR_TAU_NEWTON_MAXIT steps (then the scan above decides).  Arguments below PAIR_SMALL_ARG use the Taylor series of
 * atan, sin and cos (truncation below 1e-24 relative there). */
#define PAIR_TAU_XTOL 1e-12
#define PAIR_TAU_NEWTON_MAXIT 40
#define PAIR_SMALL_ARG 1e-2

/* Exact form: golden-section refinement of a candidate peak stops when the
 * bracket is PAIR_EXACT_GOLDEN_RTOL of the sample step wide; the value error
 * is then ~ (pi/12 * 1e-9)^2 / 2 relative, far below rounding of the rest.
 * The sampling recurrence is re-seeded from the direct formula every
 * PAIR_EXACT_RESYNC samples so that its rounding cannot accumulate. */
#define PAIR_EXACT_GOLDEN_RTOL 1e-9
/* Newton refinement (tried first): at most this many steps, stopping at a
 * step below the same PAIR_EXACT_GOLDEN_RTOL of the sample step (the
 * convergence is quadratic, so the peak time is then far more accurate than
 * golden section's bracket) */
#define PAIR_EXACT_NEWTON_MAXIT 12
#define PAIR_EXACT_RESYNC 4096
#define PAIR_EXACT_ENV_EVERY 4 /* samples between envelope (stop) checks */
/* Exact form's modes by factoring the quartic (exact_quartic_roots): Newton
 * steps at most (from the mu = 0 factors it takes 3-6 on the benchmark's
 * pairs; a stalled one, near a coalescence, falls back to dgeev), and the
 * backward error accepted, in ulps of each coefficient's terms (LAPACK's
 * dgeev attains a normwise backward error of a few ulps too). */
/* Candidate refinement by the Taylor series at the sampled maximum
 * (exact_refine_taylor): terms until the bound of the next is below
 * PAIR_TAYLOR_RTOL of the value there (1e-17: below the double rounding of
 * the value, 1.1e-16), at most PAIR_TAYLOR_MAXTERMS (with rho = max|p| h =
 * 2 pi/24 for light damping it takes ~14; a mode damped near critical
 * makes rho larger, and beyond the cap the direct formula is used).  At
 * most PAIR_EXACT_CANDIDATES candidates wait for refinement (a full list is
 * refined there and then). */
#define PAIR_TAYLOR_RTOL 1e-17
/* phi1(z) = 1 + z/2 below this |z| (next term z^2/6 < 1e-200; keeps
 * pair_cdiv's |z|^2 far from underflow) */
#define PAIR_PHI1_TINY 1e-100
#define PAIR_TAYLOR_NEWTON_RTOL 1e-10
#define PAIR_TAYLOR_MAXTERMS 40
#define PAIR_EXACT_CANDIDATES 32
#define PAIR_QUARTIC_MAXIT 30
#define PAIR_QUARTIC_STEP_TOL (4.0 * DBL_EPSILON)
#define PAIR_QUARTIC_BACKWARD_TOL 8.0

/* ---- argument checks ---------------------------------------------------- */

static int check_damping(const char *what, double xi, int positive,
                         gm_err *e)
{
    if (!isfinite(xi) || xi < 0.0 || xi >= 1.0 || (positive && xi == 0.0))
        return gm_err_set(e, GMSS_E_ARG,
                          "pair: damping %s = %.17g outside %s", what, xi,
                          positive ? "(0, 1)" : "[0, 1)");
    return GMSS_OK;
}

static int check_R_mu(const char *form, double R, double mu, int mu_pos,
                      gm_err *e)
{
    if (!isfinite(R) || R <= 0.0)
        return gm_err_set(e, GMSS_E_ARG,
                          "pair %s: frequency ratio R = %.17g must be finite "
                          "and > 0 (R = 0 is a rigid-body LV mode: use the "
                          "rigid-body bound [R-D])",
                          form, R);
    if (!isfinite(mu) || mu < 0.0 || (mu_pos && mu == 0.0))
        return gm_err_set(e, GMSS_E_ARG,
                          "pair %s: mass ratio mu = %.17g must be finite and "
                          "%s",
                          form, mu, mu_pos ? "> 0 (theta [R-16] is 0/0 at "
                                             "mu = 0; take mu -> 0+)"
                                           : ">= 0");
    return GMSS_OK;
}

/* ---- pair parameters [R-14]/[J-14] -------------------------------------- */

int pair_params_derive(double Omega_l, double xi_l, size_t n_i,
                       const double *Psi_il, const double *M_res,
                       const double *M0, const double *m_is, double omega_s,
                       double xi_s, gm_pair_params *out, gm_err *e)
{
    if (!Psi_il || !M_res || !m_is || !out)
        return gm_err_set(e, GMSS_E_ARG, "pair_params_derive: NULL argument");
    if (n_i < 1 || n_i > GM_PAIR_MAX_NI)
        return gm_err_set(e, GMSS_E_ARG,
                          "pair_params_derive: interface size n_i = %zu "
                          "outside 1..%d",
                          n_i, GM_PAIR_MAX_NI);
    if (!isfinite(Omega_l) || Omega_l < 0.0)
        return gm_err_set(e, GMSS_E_ARG,
                          "pair_params_derive: LV frequency Omega_l = %.17g "
                          "must be finite and >= 0",
                          Omega_l);
    if (!isfinite(omega_s) || omega_s <= 0.0)
        return gm_err_set(e, GMSS_E_ARG,
                          "pair_params_derive: spacecraft frequency omega_s "
                          "= %.17g must be finite and > 0",
                          omega_s);
    int st;
    if ((st = check_damping("xi_l", xi_l, 0, e)) ||
        (st = check_damping("xi_s", xi_s, 0, e)))
        return st;

    double M_l = 0.0, psi_m = 0.0;
    for (size_t a = 0; a < n_i; a++) {
        if (!isfinite(Psi_il[a]) || !isfinite(m_is[a]))
            return gm_err_set(e, GMSS_E_ARG,
                              "pair_params_derive: non-finite Psi_il[%zu] or "
                              "m_is[%zu]",
                              a, a);
        psi_m += Psi_il[a] * m_is[a];
        for (size_t b = 0; b < n_i; b++) {
            double d = M_res[a + b * n_i] - (M0 ? M0[a + b * n_i] : 0.0);
            if (!isfinite(d))
                return gm_err_set(e, GMSS_E_ARG,
                                  "pair_params_derive: non-finite "
                                  "M_res - M0 at (%zu, %zu)",
                                  a, b);
            M_l += Psi_il[a] * d * Psi_il[b];
        }
    }
    double onepM = 1.0 + M_l;
    if (!(onepM > 0.0))
        return gm_err_set(e, GMSS_E_ARG,
                          "pair_params_derive: 1 + M_l = %.17g <= 0 (M_l = "
                          "Psi^T (M_res - M0) Psi = %.17g): the residual "
                          "mass makes the corrected LV mode meaningless",
                          onepM, M_l);
    double s = sqrt(onepM);
    gm_pair_params p;
    p.M_l = M_l;
    p.m_sl = psi_m * psi_m;
    p.mu = p.m_sl / onepM;
    p.omega1 = Omega_l / s;
    p.xi1 = xi_l / s;
    p.omega2 = omega_s;
    p.xi2 = xi_s;
    p.R = p.omega1 / p.omega2;
    *out = p;
    return GMSS_OK;
}

/* ---- paper closed form [R-16 … R-22] ------------------------------------ */

/* Stationarity of (a - theta tau) e^{-beta tau} sin(rho tau): its derivative
 * times e^{beta tau}.  Its zeros in (0, pi/rho) are the roots of
 * tan(rho tau) = rho (a - theta tau) / (theta + beta (a - theta tau)),
 * written without the tangent's poles. */
static double paper_stationarity(double tau, double rho, double a,
                                 double theta, double beta)
{
    double f = a - theta * tau;
    return rho * f * cos(rho * tau) - (theta + beta * f) * sin(rho * tau);
}

/* Taylor series of atan t, sin d, cos d for |t|, |d| < PAIR_SMALL_ARG
 * (first omitted terms t^13/13, d^9/9!, d^10/10!: below 1e-24 relative). */
static inline double pair_atan_series(double t)
{
    double t2 = t * t;
    return t * (1.0 - t2 * (1.0 / 3 - t2 * (1.0 / 5 - t2 * (1.0 / 7 -
                t2 * (1.0 / 9 - t2 * (1.0 / 11))))));
}

static inline void pair_sincos_series(double d, double *sd, double *cd)
{
    double d2 = d * d;
    *sd = d * (1.0 - d2 * (1.0 / 6 - d2 * (1.0 / 120 - d2 * (1.0 / 5040 -
               d2 * (1.0 / 362880)))));
    *cd = 1.0 - d2 * (1.0 / 2 - d2 * (1.0 / 24 - d2 * (1.0 / 720 -
                d2 * (1.0 / 40320 - d2 * (1.0 / 3628800)))));
}

/* Smallest positive root of by Newton's method on the phase.
 *
 * With x = rho tau, A(x) = rho a - theta x and B(x) = theta + beta a -
 * (beta theta / rho) x, the stationarity function is A cos x - B sin x
 * (paper_stationarity times nothing: same zeros).  (B, A) runs along a
 * straight line as x grows, so its angle psi(x) = atan2(A, B) is continuous
 * and psi'(x) = -theta^2 / (A^2 + B^2) <= 0; A(0) = rho a > 0 puts psi(0)
 * in (0, pi).  Hence G(x) = x - psi(x) is strictly increasing (G' = 1 +
 * theta^2/(A^2 + B^2) >= 1), G(0) < 0 < G(pi), and its one zero in (0, pi)
 * is the first zero of the stationarity function, i.e. the root the scan of
 * paper_tau_scan brackets.  Newton on G from x0 = psi(0), keeping the
 * bracket (lo, hi) with G(lo) < 0 < G(hi); (cos x, sin x) is carried along
 * by rotations, G = atan2(-(A c - B s), B c + A s) by its series near the
 * root, so an iteration costs no library call once the steps are small.
 * Returns 0 and x, sin x on convergence; 1 when it
 * did not converge in PAIR_TAU_NEWTON_MAXIT steps (the caller then falls
 * back to the scan). */
static int paper_tau_newton(double rho, double a, double theta, double beta,
                            double *x_out, double *sin_out)
{
    const double A0 = rho * a, B0 = theta + beta * a, kB = beta * theta / rho;
    const double r0 = sqrt(A0 * A0 + B0 * B0);
    if (!(r0 > 0.0) || !isfinite(r0))
        return 1;
    double x = atan2(A0, B0), c = B0 / r0, s = A0 / r0; /* x0 = psi(0) */
    double lo = 0.0, hi = M_PI;
    for (int it = 0; it < PAIR_TAU_NEWTON_MAXIT; it++) {
        double A = A0 - theta * x, B = B0 - kB * x;
        double f = A * c - B * s, g = B * c + A * s, r2 = A * A + B * B;
        if (!(r2 > 0.0))
            return 1;
        double G; /* x - psi(x), in (-pi, pi) */
        if (g > 0.0 && fabs(f) < PAIR_SMALL_ARG * g) {
            G = pair_atan_series(-f / g);
        } else {
            G = atan2(-f, g);
        }
        if (G < 0.0)
            lo = x;
        else if (G > 0.0)
            hi = x;
        else { /* on the root to the last bit */
            *x_out = x;
            *sin_out = s;
            return 0;
        }
        double dx = -G * r2 / (r2 + theta * theta), xn = x + dx;
        if (fabs(dx) <= PAIR_TAU_XTOL) { /* last step: error ~ dx^2 */
            *x_out = x + dx;
            *sin_out = s + c * dx;
            return 0;
        }
        if (!(xn > lo && xn < hi)) { /* safeguard: bisect */
            xn = 0.5 * (lo + hi);
            dx = xn - x;
            c = cos(xn);
            s = sin(xn);
        } else if (fabs(dx) < PAIR_SMALL_ARG) { /* rotate by dx */
            double sd, cd;
            pair_sincos_series(dx, &sd, &cd);
            double cn = c * cd - s * sd;
            s = s * cd + c * sd;
            c = cn;
        } else {
            c = cos(xn);
            s = sin(xn);
        }
        x = xn;
    }
    return 1;
}

/* Smallest positive root tau of in (0, pi/rho) by scan and Illinois
 * (the reference path, and the fallback of paper_tau_newton). */
static int paper_tau_scan(double rho, double a, double theta, double beta,
                     double *tau, int k, double R, double mu, gm_err *e)
{
    double top = M_PI / rho;
    double lo = 0.0, flo = paper_stationarity(0.0, rho, a, theta, beta);
    double hi = 0.0, fhi = flo;
    int found = 0;
    for (int j = 1; j <= PAIR_TAU_SCAN; j++) {
        hi = top * j / PAIR_TAU_SCAN;
        fhi = paper_stationarity(hi, rho, a, theta, beta);
        if ((flo > 0.0) != (fhi > 0.0)) {
            found = 1;
            break;
        }
        lo = hi;
        flo = fhi;
    }
    if (!found)
        return gm_err_set(e, GMSS_E_NUMERIC,
                          "pair paper: root tau_%d of [R-22] has no sign "
                          "change in (0, pi/rho_%d) at R = %.17g, mu = %.17g "
                          "(closed form does not apply)",
                          k, k, R, mu);
    /* Illinois (modified regula falsi): keeps the bracket, superlinear. */
    int side = 0;
    for (int it = 0; it < PAIR_TAU_MAXIT && hi - lo > PAIR_TAU_RTOL * top;
         it++) {
        double c = (lo * fhi - hi * flo) / (fhi - flo);
        if (!(c > lo && c < hi))
            c = 0.5 * (lo + hi);
        double fc = paper_stationarity(c, rho, a, theta, beta);
        if ((fc > 0.0) == (flo > 0.0)) {
            lo = c;
            flo = fc;
            if (side == -1)
                fhi *= 0.5;
            side = -1;
        } else {
            hi = c;
            fhi = fc;
            if (side == 1)
                flo *= 0.5;
            side = 1;
        }
    }
    *tau = 0.5 * (lo + hi);
    return GMSS_OK;
}

/* [R-16 … R-22] after the argument checks; scan != 0 takes the reference
 * root path (paper_tau_scan) for both roots, else paper_tau_newton with the
 * scan as its fallback.  The two give the same roots to rounding (tests). */
static int paper_peak(double R, double mu, double xi1, double xi2, int scan,
                      double *peak, gm_err *e)
{
    int st;
    double beta = 0.5 * (xi1 * R + (1.0 + mu) * xi2); /* */
    if (!(beta > 0.0))
        return gm_err_set(e, GMSS_E_ARG,
                          "pair paper: xi1 = xi2 = 0 (beta = 0): undamped "
                          "pair has no decaying peak");

    double Omega0 = 0.5 * sqrt((R + 1.0) * (R + 1.0) + mu); /* */
    double dOmega = sqrt((R - 1.0) * (R - 1.0) + mu);
    double Omega2 = Omega0 + 0.5 * dOmega;
    double Omega1 = R / Omega2; /* = Omega0 - dOmega/2 (Omega1 Omega2 = R),
                                   without its cancellation */
    /* u = 1 - Omega1^2 is the positive root of u^2 + (R^2 + mu - 1) u - mu
     * = 0 (from [B-4]); the stable root formula avoids 1 - Omega1^2's
     * cancellation near Omega1 = 1. */
    double b = R * R + mu - 1.0, disc = sqrt(b * b + 4.0 * mu);
    double u = b > 0.0 ? 2.0 * mu / (b + disc) : 0.5 * (disc - b);
    double O1_4 = Omega1 * Omega1 * Omega1 * Omega1;
    double theta = (xi1 * R * u * u + mu * xi2 * O1_4) / (u * u + mu) - beta;
    double xin = (Omega0 * beta + 0.5 * dOmega * theta) / R; /* */
    if (!(fabs(xin) < 1.0))
        return gm_err_set(e, GMSS_E_NUMERIC,
                          "pair paper: mean modal damping xi_n = %.17g not "
                          "in (-1, 1) at R = %.17g, mu = %.17g",
                          xin, R, mu);
    double sq = sqrt(1.0 - xin * xin);
    double rho1 = Omega0 * sq, rho2 = 0.5 * dOmega * sq; /* */
    double a1 = rho2 / rho1, a2 = rho1 / rho2;

    /* tau_k as the phase x_k = rho_k tau_k and sin x_k */
    double x1, x2, s1, s2;
    if (scan || paper_tau_newton(rho1, a1, theta, beta, &x1, &s1)) {
        double tau1;
        if ((st = paper_tau_scan(rho1, a1, theta, beta, &tau1, 1, R, mu, e)))
            return st;
        x1 = rho1 * tau1;
        s1 = sin(x1);
    }
    if (scan || paper_tau_newton(rho2, a2, theta, beta, &x2, &s2)) {
        double tau2;
        if ((st = paper_tau_scan(rho2, a2, theta, beta, &tau2, 2, R, mu, e)))
            return st;
        x2 = rho2 * tau2;
        s2 = sin(x2);
    }
    double tau1 = x1 / rho1, tau2 = x2 / rho2;
    /* with w2 = 1 */
    double D1 = (a1 - theta * tau1) * exp(-beta * tau1) * s1 / (2.0 * rho2);
    double D2 = (a2 - theta * tau2) * exp(-beta * tau2) * s2 / (2.0 * rho1);
    /* max|x2| = w1 v0 max(|D1max|, |D2max|), w1 = R for w2 = v0 = 1 */
    *peak = R * fmax(fabs(D1), fabs(D2));
    return GMSS_OK;
}

static int paper_check(double R, double mu, double xi1, double xi2,
                       const double *peak, gm_err *e)
{
    int st;
    if (!peak)
        return gm_err_set(e, GMSS_E_ARG, "pair paper: NULL output");
    if ((st = check_R_mu("paper", R, mu, 1, e)) ||
        (st = check_damping("xi1", xi1, 0, e)) ||
        (st = check_damping("xi2", xi2, 0, e)))
        return st;
    return GMSS_OK;
}

/* ---- paper form over many pairs (issue 20) ------------------------------
 *
 * paper_block evaluates up to PAIR_BLOCK pairs with the arithmetic of
 * paper_peak and paper_tau_newton laid out as loops over the pairs
 * (structure of arrays), so the compiler can vectorise them and the
 * divisions of independent pairs overlap: the pair parameters, then the
 * library atan2 of the starting phase, then PAIR_BLOCK_NEWTON Newton steps
 * with the series forms only (no branch, no library call), then exp.  A lane
 * whose input is outside the closed form's domain, whose steps are not all
 * small (PAIR_SMALL_ARG) or whose last step is not below PAIR_TAU_XTOL is
 * flagged in bad[] and left to paper_peak (full checks, bracketed Newton,
 * the scan, the error message): in the benchmark's pair set 4 % of the
 * lanes.  Every pair goes through here, one at a time or in blocks, so a
 * pair's value does not depend on the batch it is in. */
#define PAIR_BLOCK 64
#define PAIR_BLOCK_NEWTON 3
/* The block's series forms take arguments up to 3e-2 (the scalar path's
 * PAIR_SMALL_ARG is 1e-2): first omitted terms t^13/13 of atan and d^11/11!
 * of sin are below 4e-20 relative there.  With 1e-2, 7.7 % of the
 * benchmark's lanes (all at xi = 0.05, where theta moves the root furthest
 * from x0) failed the first step's test and went to the scalar path, ~20 %
 * of the batch's time; with 3e-2 none do, and 3 steps still end below
 * PAIR_TAU_XTOL. */
#define PAIR_BLOCK_SMALL_ARG 3e-2

#ifdef _OPENMP
#define PAIR_SIMD _Pragma("omp simd")
#else
#define PAIR_SIMD
#endif
/* The Newton loop is also built for AVX2 and AVX-512 and picked at load
 * time (4 or 8 lanes instead of SSE2's 2).  The same operations in the
 * same order in every clone: ISO C mode compiles with -ffp-contract=off,
 * so no clone fuses a multiply-add, and every clone gives the same bits. */
/* Not under ThreadSanitizer: the clones' ifunc resolver runs while the
 * loader relocates, before TSan's runtime is up, and the instrumented
 * resolver crashes there (a TSan test_op2, which links core/pair.c for
 * the streamed-bound tests, died with SIGSEGV in
 * paper_block_newton[resolver] before main, session 13). */
#if defined(__GNUC__) && !defined(__clang__) && defined(__x86_64__) &&      \
    defined(__linux__) && !defined(__SANITIZE_THREAD__)
#define PAIR_CLONES                                                          \
    __attribute__((target_clones("avx512f", "avx2", "default")))
#else
#define PAIR_CLONES
#endif


/* atan2(y, x) for y > 0, branch-free so that it vectorises (issue 20: the
 * library atan2 of the starting phase was 21 % of the paper batch).  With
 * t = min(y, |x|)/max(y, |x|) in [0, 1], reduced to |w| <= tan(pi/8) by
 * atan t = pi/4 + atan((t - 1)/(t + 1)) above tan(pi/8), atan w = w +
 * w z g(z), z = w^2, g a degree-11 polynomial: the Chebyshev fit of
 * (atan w - w)/(w z) on z in [0, tan^2(pi/8)] (mpmath.chebyfit at 40
 * digits, fit error 1.2e-18), then pi/2 - r for y > |x| and pi - r for
 * x < 0.  Within 2.0 ulp of glibc's atan2 on 2e7 random arguments; the
 * Newton steps after it are what make the root exact, and (cos x0, sin x0)
 * are taken from (B0, A0) directly, so the 2 ulp only move the start. */
static const double pair_atan_g[12] = {
    1.62857568552210279e-02, -3.45705619814277443e-02, 4.55159322062654928e-02,
    -5.23045427065024424e-02, 5.87892899783477516e-02, -6.66642488573825492e-02,
    7.69229637503214270e-02, -9.09090875350087729e-02, 1.11111111051554468e-01,
    -1.42857142856598285e-01, 1.99999999999998040e-01, -3.33333333333333315e-01};

static inline double pair_atan2_pos(double y, double x)
{
    const double tan_pi8 = 0.41421356237309504880;
    double ax = fabs(x);
    int swap = y > ax;
    double num = swap ? ax : y, den = swap ? y : ax;
    double t = num / den;
    int red = t > tan_pi8;
    double w = red ? (t - 1.0) / (t + 1.0) : t, off = red ? M_PI / 4 : 0.0;
    double z = w * w, g = pair_atan_g[0];
    for (int k = 1; k < 12; k++)
        g = g * z + pair_atan_g[k];
    double r = off + (w + w * (z * g));
    r = swap ? M_PI / 2 - r : r;
    return x < 0.0 ? M_PI - r : r;
}

PAIR_CLONES
static void paper_block_atan2(int n, const double *A0, const double *B0,
                              double *x)
{
    PAIR_SIMD
    for (int k = 0; k < n; k++)
        x[k] = pair_atan2_pos(A0[k], B0[k]);
}

/* PAIR_BLOCK_NEWTON Newton steps of paper_tau_newton for n lanes of one
 * root, series forms only; x in: the phase x0, out: tau. */
PAIR_CLONES
static void paper_block_newton(int n, const double *theta, const double *beta,
                               const double *rho, const double *A0,
                               const double *B0, double *x, double *c,
                               double *sn, double *ok)
{
    PAIR_SIMD
    for (int k = 0; k < n; k++) {
        double th = theta[k], rh = rho[k];
        double kB = beta[k] * th / rh;
        double xk = x[k], ck = c[k], sk = sn[k], dx = 0.0;
        double good = ok[k]; /* 1 or 0: a double flag vectorises */
#pragma GCC unroll 4
        for (int it = 0; it < PAIR_BLOCK_NEWTON; it++) {
            double A = A0[k] - th * xk, B = B0[k] - kB * xk;
            double f = A * ck - B * sk, g = B * ck + A * sk;
            double r2 = A * A + B * B;
            good = g > 0.0 ? good : 0.0;
            good = fabs(f) < PAIR_BLOCK_SMALL_ARG * g ? good : 0.0;
            double t = -f / g;
            dx = -pair_atan_series(t) * r2 / (r2 + th * th);
            good = fabs(dx) < PAIR_BLOCK_SMALL_ARG ? good : 0.0;
            double sd, cd;
            pair_sincos_series(dx, &sd, &cd);
            double cn = ck * cd - sk * sd;
            sk = sk * cd + ck * sd;
            ck = cn;
            xk += dx;
        }
        good = fabs(dx) <= PAIR_TAU_XTOL ? good : 0.0;
        good = xk > 0.0 ? good : 0.0;
        good = xk < M_PI ? good : 0.0;
        x[k] = xk / rh; /* tau */
        sn[k] = sk;
        ok[k] = good;
    }
}

static void paper_block(int n, const double *R, const double *mu,
                        const double *xi1, const double *xi2, double *peak,
                        double *bad)
{
    double beta[PAIR_BLOCK], theta[PAIR_BLOCK], rho1[PAIR_BLOCK],
        rho2[PAIR_BLOCK], A0[2 * PAIR_BLOCK], B0[2 * PAIR_BLOCK],
        x[2 * PAIR_BLOCK], c[2 * PAIR_BLOCK], sn[2 * PAIR_BLOCK],
        ex[2 * PAIR_BLOCK];
    double ok[2 * PAIR_BLOCK]; /* per root: lane k root 1, k + n root 2 */
    if (n < 1 || n > PAIR_BLOCK)
        return;
    for (int k = 0; k < n; k++) { /* sqrt's errno path: not vectorised */
        double Rk = R[k], m = mu[k], z1 = xi1[k], z2 = xi2[k];
        /* the domain of pair_peak_paper (NaN fails every comparison);
         * outside it harmless values, the lane goes to paper_peak */
        int in = (Rk > 0.0) & (Rk <= DBL_MAX) & (m > 0.0) & (m <= DBL_MAX) &
                 (z1 >= 0.0) & (z1 < 1.0) & (z2 >= 0.0) & (z2 < 1.0);
        Rk = in ? Rk : 1.0;
        m = in ? m : 0.5;
        z1 = in ? z1 : 0.01;
        z2 = in ? z2 : 0.01;
        double bt = 0.5 * (z1 * Rk + (1.0 + m) * z2); /* */
        double Omega0 = 0.5 * sqrt((Rk + 1.0) * (Rk + 1.0) + m);
        double dOmega = sqrt((Rk - 1.0) * (Rk - 1.0) + m);
        double Omega1 = Rk / (Omega0 + 0.5 * dOmega);
        double b = Rk * Rk + m - 1.0, disc = sqrt(b * b + 4.0 * m);
        double u = b > 0.0 ? 2.0 * m / (b + disc) : 0.5 * (disc - b);
        double O1_4 = Omega1 * Omega1 * Omega1 * Omega1;
        double th = (z1 * Rk * u * u + m * z2 * O1_4) / (u * u + m) - bt;
        double xin = (Omega0 * bt + 0.5 * dOmega * th) / Rk; /* */
        in &= (bt > 0.0) & (fabs(xin) < 1.0);
        double sq = sqrt(fabs(1.0 - xin * xin));
        double r1 = Omega0 * sq, r2 = 0.5 * dOmega * sq; /* [R-18/19] */
        double a1 = r2 / r1, a2 = r1 / r2;
        double A1 = r1 * a1, B1 = th + bt * a1, A2 = r2 * a2,
               B2 = th + bt * a2;
        double n1 = sqrt(A1 * A1 + B1 * B1), n2 = sqrt(A2 * A2 + B2 * B2);
        in &= (n1 > 0.0) & (n1 <= DBL_MAX) & (n2 > 0.0) & (n2 <= DBL_MAX);
        beta[k] = bt;
        theta[k] = th;
        rho1[k] = r1;
        rho2[k] = r2;
        A0[k] = A1;
        B0[k] = B1;
        c[k] = B1 / n1;
        sn[k] = A1 / n1;
        A0[k + n] = A2;
        B0[k + n] = B2;
        c[k + n] = B2 / n2;
        sn[k + n] = A2 / n2;
        ok[k] = ok[k + n] = in ? 1.0 : 0.0;
    }
    paper_block_atan2(2 * n, A0, B0, x); /* x0 = psi(0) */
    for (int q = 0; q < 2; q++)
        paper_block_newton(n, theta, beta, q ? rho2 : rho1, A0 + q * n,
                           B0 + q * n, x + q * n, c + q * n, sn + q * n,
                           ok + q * n);
    for (int k = 0; k < n; k++) {
        ex[k] = exp(-beta[k] * x[k]);
        ex[k + n] = exp(-beta[k] * x[k + n]);
    }
    PAIR_SIMD
    for (int k = 0; k < n; k++) {
        /* with w2 = 1, [R-20] */
        double a1 = rho2[k] / rho1[k], a2 = rho1[k] / rho2[k];
        double D1 = fabs((a1 - theta[k] * x[k]) * ex[k] * sn[k] /
                         (2.0 * rho2[k]));
        double D2 = fabs((a2 - theta[k] * x[k + n]) * ex[k + n] * sn[k + n] /
                         (2.0 * rho1[k]));
        peak[k] = R[k] * (D1 > D2 ? D1 : D2);
        bad[k] = 1.0 - ok[k] * ok[k + n];
    }
}

/* pairs [k0, k1) of the paper form: blocks, the flagged lanes by paper_peak.
 * Returns the first failing index (k1 if none), its status/message in e. */
static size_t paper_range(size_t k0, size_t k1, const double *R,
                          const double *mu, const double *xi1,
                          const double *xi2, double *peak, gm_err *e)
{
    double bad[PAIR_BLOCK];
    for (size_t k = k0; k < k1; k += PAIR_BLOCK) {
        int m = k1 - k < PAIR_BLOCK ? (int)(k1 - k) : PAIR_BLOCK;
        paper_block(m, R + k, mu + k, xi1 + k, xi2 + k, peak + k, bad);
        for (int j = 0; j < m; j++) {
            if (bad[j] == 0.0)
                continue;
            size_t q = k + (size_t)j;
            int st = paper_check(R[q], mu[q], xi1[q], xi2[q], peak + q, e);
            if (!st)
                st = paper_peak(R[q], mu[q], xi1[q], xi2[q], 0, peak + q, e);
            if (st)
                return q;
        }
    }
    return k1;
}

int pair_peak_paper(double R, double mu, double xi1, double xi2, double *peak,
                    gm_err *e)
{
    if (!peak)
        return gm_err_set(e, GMSS_E_ARG, "pair paper: NULL output");
    double v;
    gm_err le;
    gm_err_clear(&le);
    if (paper_range(0, 1, &R, &mu, &xi1, &xi2, &v, &le) == 0) {
        if (e)
            *e = le;
        return le.status;
    }
    *peak = v;
    return GMSS_OK;
}

int pair_peak_paper_scan(double R, double mu, double xi1, double xi2,
                         double *peak, gm_err *e)
{
    int st = paper_check(R, mu, xi1, xi2, peak, e);
    return st ? st : paper_peak(R, mu, xi1, xi2, 1, peak, e);
}

/* ---- simplified closed form [R-A5] -------------------------------------- */

int pair_peak_a5(double R, double mu, double xi1, double xi2, double *peak,
                 gm_err *e)
{
    int st;
    if (!peak)
        return gm_err_set(e, GMSS_E_ARG, "pair A5: NULL output");
    if ((st = check_R_mu("A5", R, mu, 0, e)) ||
        (st = check_damping("xi1", xi1, 0, e)) ||
        (st = check_damping("xi2", xi2, 0, e)))
        return st;
    double two_beta = xi1 * R + (1.0 + mu) * xi2;
    if (!(two_beta > 0.0))
        return gm_err_set(e, GMSS_E_ARG,
                          "pair A5: xi1 = xi2 = 0: undamped pair has no "
                          "decaying peak");
    /* The OCR prints dOmega = sqrt(mu + (1 - R^2)); the beat frequency of
     * [R-16]/[B-6] is sqrt((R-1)^2 + mu), which is what [R-A5] follows from
     * (D2max of with theta = 0, rho2 = dOmega/2, tan(rho2 tau) =
     * rho2/beta). */
    double dOmega = sqrt((R - 1.0) * (R - 1.0) + mu);
    /* exponent alpha (2 beta/dOmega) with alpha = atan(dOmega/(2 beta)); at
     * dOmega -> 0 it tends to 1 */
    double x = dOmega / two_beta;
    double expo = x > 0.0 ? atan(x) / x : 1.0;
    *peak = R * exp(-expo) / sqrt(dOmega * dOmega + two_beta * two_beta);
    return GMSS_OK;
}

/* ---- exact 2-DOF impulse response [R-13]/[B-1], [B-14] ------------------ *
 *
 * With w2 = 1, w1 = R and the second row of [B-1] divided by mu (which also
 * makes mu = 0 the clean limit), the Laplace transform with x(0) = 0,
 * x'(0) = (1, 0) is
 *     X2(s) = N(s) / D(s),  N(s) = 2 xi1 R s + R^2,
 *     D(s)  = (s^2 + 2 xi1 R s + R^2)(s^2 + 2 xi2 s + 1) + mu s^2 (2 xi2 s + 1)
 * (D is [B-3]).  For two underdamped complex pairs p1, p2 (Im > 0) and their
 * conjugates, x2(t) = 2 Re g[p1, p2] with g(s) = h(s) e^{st},
 * h(s) = N(s) / ((s - conj p1)(s - conj p2)), and the divided difference
 *     g[p1, p2] = h(p1) E12(t) + h[p1, p2] e^{p2 t},
 *     E12(t)    = (e^{p1 t} - e^{p2 t}) / (p1 - p2) = e^{p2 t} t phi1((p1-p2) t),
 *     h[p1, p2] = (a (pi - p1 p2) + b (sig - p1 - p2)) / (Q(p1) Q(p2)),
 * a = 2 xi1 R, b = R^2, sig = conj(p1 + p2), pi = conj(p1 p2),
 * Q(s) = (s - conj p1)(s - conj p2), phi1(z) = (e^z - 1)/z.  This is the
 * residue (modal) superposition x2 = 2 Re(c1 e^{p1 t} + c2 e^{p2 t}) with
 * c1 = h(p1)/(p1 - p2), c2 = -h(p2)/(p1 - p2), rewritten so that nothing is
 * divided by p1 - p2: it stays exact when the two modes coalesce (R = 1,
 * mu = 0, xi1 = xi2 is a defective double root; non-proportional damping has
 * such exceptional points at mu > 0 too).  The roots come from dgeev on the
 * 4 x 4 state matrix (backward stable for every parameter set; near a
 * coalescence the individual roots carry sqrt(eps) errors but their sum and
 * product, all the symmetric formula above depends on, stay accurate). */

typedef struct exact_sys {
    double complex p1, p2, d; /* upper modes, d = p1 - p2 */
    double complex h1, h12;   /* h(p1), h[p1, p2] */
    double complex c1, c2;    /* residues (only when |d| > 0) */
    double a1, a2;            /* Re p1, Re p2 (< 0) */
    double wfast;             /* max Im p */
    /* moduli for the stop rule (exact_envelope), once per pair */
    double ah1, ah12, ac1, ac2, dabs, alpha;
    double r1, r2; /* |p1|, |p2| */
} exact_sys;

/* |z| for the bounds of the stop rule and the Taylor series (hypot's care
 * for overflow is not needed at these magnitudes and cost ~8 % of a pair) */
static inline double pair_mag(double complex z)
{
    return sqrt(creal(z) * creal(z) + cimag(z) * cimag(z));
}

/* x / y as x conj(y) / |y|^2 (C's division scales against overflow, a
 * library call; the moduli here are far from the range's ends) */
static inline double complex pair_cdiv(double complex x, double complex y)
{
    double yr = creal(y), yi = cimag(y), inv = 1.0 / (yr * yr + yi * yi);
    double xr = creal(x), xi = cimag(x);
    return (xr * yr + xi * yi) * inv + I * ((xi * yr - xr * yi) * inv);
}

/* (e^z - 1)/z without cancellation; e^z - 1 = expm1(x) cos y - 2 sin^2(y/2)
 * + i e^x sin y for z = x + iy. */
static double complex phi1(double complex z)
{
    double x = creal(z), y = cimag(z);
    if (fabs(x) + fabs(y) < PAIR_PHI1_TINY) /* (e^z - 1)/z = 1 + z/2 + ... */
        return 1.0 + 0.5 * z;
    double s = sin(0.5 * y);
    double complex em1 =
        (expm1(x) * cos(y) - 2.0 * s * s) + I * (exp(x) * sin(y));
    return pair_cdiv(em1, z);
}

static int exact_check(double R, double mu, double xi1, double xi2,
                       gm_err *e)
{
    int st;
    if ((st = check_R_mu("exact", R, mu, 0, e)) ||
        (st = check_damping("xi1", xi1, 1, e)) ||
        (st = check_damping("xi2", xi2, 1, e)))
        return st;
    return GMSS_OK;
}

/* The characteristic polynomial D(s) of [B-3] (see above) as
 * s^4 + C3 s^3 + C2 s^2 + C1 s + C0, with a = 2 xi1 R, b = R^2, c = 2 xi2:
 * D = (s^2 + a s + b)(s^2 + c s + 1) + mu s^2 (c s + 1). */
typedef struct exact_quartic {
    double C3, C2, C1, C0;
} exact_quartic;

static exact_quartic exact_charpoly(double R, double mu, double xi1,
                                    double xi2)
{
    double a = 2.0 * xi1 * R, b = R * R, c = 2.0 * xi2;
    exact_quartic q = {a + c * (1.0 + mu), b + 1.0 + a * c + mu, a + b * c,
                       b};
    return q;
}

/* The two underdamped pairs as the real quadratic factors
 * D = (s^2 + b1 s + c1)(s^2 + b2 s + c2) (issue 20: dgeev on the 4 x 4
 * state matrix was ~35 % of an exact pair's time).  Newton on the two
 * unknowns (b1, c1) with b2 = C3 - b1, c2 = C0/c1, from the uncoupled
 * factors (mu = 0: s^2 + 2 xi1 R s + R^2 and s^2 + 2 xi2 s + 1, exact
 * there).  Accepted only when every coefficient of the product equals D's
 * to PAIR_QUARTIC_BACKWARD_TOL ulps of its terms' magnitudes (a backward
 * error as small as dgeev's) and both factors have complex roots with
 * Re < 0; else returns 1 and the caller uses dgeev.  Near a coalescence of
 * the two pairs the Jacobian is singular, Newton stalls and dgeev decides. */
static int exact_quartic_roots(double R, double mu, double xi1, double xi2,
                               double complex *p1, double complex *p2)
{
    exact_quartic q = exact_charpoly(R, mu, xi1, xi2);
    double b1 = 2.0 * xi1 * R, c1 = R * R;
    if (mu != 0.0) {
        /* start: the undamped coupled frequencies, w^4 - (R^2 + 1 + mu) w^2
         * + R^2 = 0 (apart by >= sqrt(mu) even at R = 1, where the mu = 0
         * factors coincide and the Jacobian is singular), and b1, b2 from
         * b1 + b2 = C3, c2 b1 + c1 b2 = C1 */
        double sw = R * R + 1.0 + mu;
        double disc = sqrt(fmax(0.0, (sw - 2.0 * R) * (sw + 2.0 * R)));
        double w2hi = 0.5 * (sw + disc), w2lo = R * R / w2hi;
        c1 = R >= 1.0 ? w2hi : w2lo; /* the branch of the x1 mode */
        double c2 = R >= 1.0 ? w2lo : w2hi;
        b1 = (q.C1 - c1 * q.C3) / (c2 - c1);
        if (!(b1 > 0.0 && b1 < q.C3))
            b1 = 0.5 * q.C3;
        for (int it = 0; it < PAIR_QUARTIC_MAXIT; it++) {
            double b2 = q.C3 - b1;
            c2 = q.C0 / c1;
            double F1 = c1 + c2 + b1 * b2 - q.C2;
            double F2 = b1 * c2 + b2 * c1 - q.C1;
            double J11 = b2 - b1, J12 = 1.0 - c2 / c1;
            double J21 = c2 - c1, J22 = b2 - b1 * c2 / c1;
            double det = J11 * J22 - J12 * J21;
            if (!(fabs(det) > 0.0) || !isfinite(det))
                return 1;
            double db = (F1 * J22 - F2 * J12) / det;
            double dc = (J11 * F2 - J21 * F1) / det;
            b1 -= db;
            c1 -= dc;
            if (!(c1 > 0.0) || !isfinite(b1))
                return 1;
            if (fabs(db) <= PAIR_QUARTIC_STEP_TOL * fabs(b1) &&
                fabs(dc) <= PAIR_QUARTIC_STEP_TOL * c1)
                break; /* the backward check below decides */
        }
    }
    double b2 = q.C3 - b1, c2 = q.C0 / c1;
    /* backward error of the factorisation, coefficient by coefficient */
    const double tol = PAIR_QUARTIC_BACKWARD_TOL * DBL_EPSILON;
    if (fabs(c1 + c2 + b1 * b2 - q.C2) >
            tol * (c1 + c2 + fabs(b1 * b2) + fabs(q.C2)) ||
        fabs(b1 * c2 + b2 * c1 - q.C1) >
            tol * (fabs(b1 * c2) + fabs(b2 * c1) + fabs(q.C1)) ||
        fabs(c1 * c2 - q.C0) > tol * fabs(q.C0))
        return 1;
    double w1 = c1 - 0.25 * b1 * b1, w2 = c2 - 0.25 * b2 * b2;
    if (!(b1 > 0.0 && b2 > 0.0 && w1 > 0.0 && w2 > 0.0))
        return 1;
    *p1 = -0.5 * b1 + I * sqrt(w1);
    *p2 = -0.5 * b2 + I * sqrt(w2);
    return 0;
}

static int exact_modes_dgeev(double R, double mu, double xi1, double xi2,
                             double complex *p1, double complex *p2,
                             gm_err *e)
{
    /* state y = (x1, x2, x1', x2'), y' = A y, column-major */
    double A[16] = {0};
    A[0 + 4 * 2] = 1.0;
    A[1 + 4 * 3] = 1.0;
    A[2 + 4 * 0] = -R * R;
    A[2 + 4 * 1] = mu;
    A[2 + 4 * 2] = -2.0 * xi1 * R;
    A[2 + 4 * 3] = 2.0 * mu * xi2;
    A[3 + 4 * 0] = R * R;
    A[3 + 4 * 1] = -(1.0 + mu);
    A[3 + 4 * 2] = 2.0 * xi1 * R;
    A[3 + 4 * 3] = -2.0 * (1.0 + mu) * xi2;
    gm_lapack_int n = 4, ld = 4, ldv = 1, lwork = 64, info = 0;
    double wr[4], wi[4], vdum[1], work[64];
    dgeev_("N", "N", &n, A, &ld, wr, wi, vdum, &ldv, vdum, &ldv, work, &lwork,
           &info, 1, 1);
    if (info != 0)
        return gm_err_set(e, GMSS_E_NUMERIC,
                          "pair exact: dgeev info = %d on the 4 x 4 state "
                          "matrix at R = %.17g, mu = %.17g",
                          (int)info, R, mu);
    double complex up[2];
    int nup = 0;
    for (int k = 0; k < 4; k++) {
        if (!(wr[k] < 0.0))
            return gm_err_set(e, GMSS_E_NUMERIC,
                              "pair exact: mode %d not decaying (Re p = "
                              "%.17g) at R = %.17g, mu = %.17g",
                              k, wr[k], R, mu);
        if (wi[k] > 0.0 && nup < 2)
            up[nup++] = wr[k] + I * wi[k];
        else if (wi[k] > 0.0)
            nup++;
    }
    if (nup != 2)
        return gm_err_set(e, GMSS_E_NUMERIC,
                          "pair exact: %d underdamped mode pairs (need 2) at "
                          "R = %.17g, mu = %.17g, xi1 = %.17g, xi2 = %.17g",
                          nup, R, mu, xi1, xi2);
    *p1 = up[0];
    *p2 = up[1];
    return GMSS_OK;
}

static int exact_modes(double R, double mu, double xi1, double xi2,
                       exact_sys *s, gm_err *e)
{
    double complex up[2];
    if (exact_quartic_roots(R, mu, xi1, xi2, &up[0], &up[1])) {
        int st = exact_modes_dgeev(R, mu, xi1, xi2, &up[0], &up[1], e);
        if (st)
            return st;
    }
    /* p2 the slower-decaying mode, so Re (p1 - p2) <= 0: E12 = e^{p2 t} t
     * phi1((p1 - p2) t) then never overflows in phi1 (with the faster
     * mode as p2, e^{p2 t} underflows to 0 while phi1 overflows: NaN at
     * mu = 1e4, R = 0.05, where the quartic returns that order) */
    if (creal(up[0]) > creal(up[1])) {
        double complex tmp = up[0];
        up[0] = up[1];
        up[1] = tmp;
    }
    s->p1 = up[0];
    s->p2 = up[1];
    s->d = s->p1 - s->p2;
    double a = 2.0 * xi1 * R, b = R * R;
    double complex sig = conj(s->p1 + s->p2), pi = conj(s->p1 * s->p2);
    double complex Q1 = (s->p1 - conj(s->p1)) * (s->p1 - conj(s->p2));
    double complex Q2 = (s->p2 - conj(s->p1)) * (s->p2 - conj(s->p2));
    s->h1 = pair_cdiv(a * s->p1 + b, Q1);
    s->h12 = pair_cdiv(a * (pi - s->p1 * s->p2) + b * (sig - s->p1 - s->p2),
                       Q1 * Q2);
    if (cabs(s->d) > 0.0) {
        s->c1 = pair_cdiv(s->h1, s->d);
        s->c2 = -pair_cdiv(pair_cdiv(a * s->p2 + b, Q2), s->d);
    } else {
        s->c1 = s->c2 = 0.0;
    }
    s->a1 = creal(s->p1);
    s->a2 = creal(s->p2);
    s->wfast = fmax(cimag(s->p1), cimag(s->p2));
    s->ah1 = pair_mag(s->h1);
    s->ah12 = pair_mag(s->h12);
    s->ac1 = pair_mag(s->c1);
    s->ac2 = pair_mag(s->c2);
    s->dabs = cabs(s->d);
    s->alpha = fmax(s->a1, s->a2);
    s->r1 = pair_mag(s->p1);
    s->r2 = pair_mag(s->p2);
    return GMSS_OK;
}

static void exact_terms(const exact_sys *s, double t, double complex *E2,
                        double complex *E12)
{
    *E2 = cexp(s->p2 * t);
    *E12 = *E2 * t * phi1(s->d * t);
}

static double exact_x2(const exact_sys *s, double t)
{
    double complex E2, E12;
    exact_terms(s, t, &E2, &E12);
    return 2.0 * creal(s->h1 * E12 + s->h12 * E2);
}

/* Upper bound of |x2(t')| over all t' >= t (non-increasing in t):
 * |E12(t)| <= t e^{alpha t} (alpha = max Re p; the integral form of the
 * divided difference) and <= (e^{a1 t} + e^{a2 t})/|p1 - p2|; the residue
 * form gives 2(|c1| e^{a1 t} + |c2| e^{a2 t}).  The smallest applies. */
static double exact_envelope(const exact_sys *s, double t, double e1,
                             double e2)
{
    /* e1 = e^{a1 t}, e2 = e^{a2 t}; alpha = max(a1, a2), so e^{alpha t} =
     * max(e1, e2) for t >= -1/alpha and t e^{alpha t} peaks at -1/alpha */
    double b12 = t >= -1.0 / s->alpha ? t * (e1 > e2 ? e1 : e2)
                                      : -1.0 / (s->alpha * PAIR_E);
    if (s->dabs > 0.0) {
        double b = (e1 + e2) / s->dabs;
        b12 = b < b12 ? b : b12;
    }
    double env = 2.0 * (s->ah1 * b12 + s->ah12 * e2);
    if (s->dabs > 0.0) {
        double r = 2.0 * (s->ac1 * e1 + s->ac2 * e2);
        env = r < env ? r : env;
    }
    return env; /* finite inputs: the ternaries are fmin/fmax */
}

/* x2, x2' and x2'' at t: with E12' = E2 + p1 E12 and E12'' = p2 E2 + p1 E12'
 * (from E12 = (e^{p1 t} - e^{p2 t})/(p1 - p2), without dividing by it). */
static void exact_x2_d(const exact_sys *s, double t, double *x, double *dx,
                       double *ddx)
{
    double complex E2, E12;
    exact_terms(s, t, &E2, &E12);
    double complex d1 = E2 + s->p1 * E12;
    double complex d2 = s->p2 * E2 + s->p1 * d1;
    *x = 2.0 * creal(s->h1 * E12 + s->h12 * E2);
    *dx = 2.0 * creal(s->h1 * d1 + s->h12 * s->p2 * E2);
    *ddx = 2.0 * creal(s->h1 * d2 + s->h12 * s->p2 * s->p2 * E2);
}

/* Newton on x2'(t) = 0 in (lo, hi) from the vertex of the parabola through
 * the three samples f0, f1, f2 at lo, (lo + hi)/2, hi (issue 20: 3-5
 * evaluations where golden section needs ~45).  Returns 0 and the peak
 * |x2| at *t_at when a step below tol was reached inside the bracket with
 * x2'' of the sign of a maximum of |x2|; 1 otherwise (the caller then
 * uses golden section). */
static int exact_refine_newton(const exact_sys *s, double lo, double hi,
                               double f0, double f1, double f2, double tol,
                               double *v, double *t_at)
{
    double h = 0.5 * (hi - lo), den = f0 - 2.0 * f1 + f2;
    double t = lo + h;
    if (den < 0.0) { /* |x2| samples: a maximum at the vertex */
        double off = 0.5 * h * (f0 - f2) / den;
        if (fabs(off) < h)
            t += off;
    }
    for (int it = 0; it < PAIR_EXACT_NEWTON_MAXIT; it++) {
        double x, dx, ddx;
        exact_x2_d(s, t, &x, &dx, &ddx);
        /* a maximum of |x2|: x2'' opposite to x2 */
        if (!(x * ddx < 0.0))
            return 1;
        double step = -dx / ddx, tn = t + step;
        if (!(tn > lo && tn < hi))
            return 1;
        t = tn;
        if (fabs(step) <= tol) {
            *v = fabs(exact_x2(s, t));
            *t_at = t;
            return 0;
        }
    }
    return 1;
}

/* Golden-section maximisation of |x2| on [lo, hi]. */
static double exact_refine(const exact_sys *s, double lo, double hi,
                           double tol, double *t_at)
{
    const double g = 0.61803398874989484820; /* (sqrt 5 - 1)/2 */
    double c = hi - g * (hi - lo), d = lo + g * (hi - lo);
    double fc = fabs(exact_x2(s, c)), fd = fabs(exact_x2(s, d));
    while (hi - lo > tol) {
        if (fc >= fd) {
            hi = d;
            d = c;
            fd = fc;
            c = hi - g * (hi - lo);
            fc = fabs(exact_x2(s, c));
        } else {
            lo = c;
            c = d;
            fc = fd;
            d = lo + g * (hi - lo);
            fd = fabs(exact_x2(s, d));
        }
    }
    if (fc >= fd) {
        *t_at = c;
        return fc;
    }
    *t_at = d;
    return fd;
}

/* Refinement of a candidate by its Taylor series (issue 20: the direct
 * formula costs a cexp, a phi1 and a complex division an evaluation, and
 * Newton took ~3.5 of them a candidate).  At t0 (the sampled maximum, its
 * bracket [t0 - h, t0 + h]) with U = h1 E12(t0), V = h1 E2(t0),
 * W = h12 E2(t0), and u = (t - t0)/h in [-1, 1]:
 *     x2(t0 + u h) = sum_k c_k u^k,
 *     c_k = 2 Re(A_k U + G_k V + B_k W),  A_k = (p1 h)^k/k!,
 *     B_k = (p2 h)^k/k!,  G_k = h^k e_k/k!,  e_k = (p1^k - p2^k)/(p1 - p2)
 * (x2^(k) = 2 Re(h1 E12^(k) + h12 p2^k E2) and E12^(k) = p1^k E12 + e_k E2,
 * from E12' = E2 + p1 E12; e_{k+1} = p1 e_k + p2^k divides by nothing).
 * Terms are added until the bound 2 rho^k/k! (|U| + |W| + k |V|/r) of
 * |c_k| (r = max|p|, rho = r h) is below PAIR_TAYLOR_RTOL |c_0| with
 * k >= 2 rho (the tail then at most doubles it); the series is cut at
 * PAIR_TAYLOR_MAXTERMS (then 1: the caller uses the direct formula).  Then
 * Newton on P'(u) = 0 from the parabola's vertex, as exact_refine_newton,
 * on the series cut where its terms are below PAIR_TAYLOR_NEWTON_RTOL (the
 * root then moves by ~1e-9 of h, and |x2| at a maximum by its square: far
 * below rounding; the value is the full series'):
 * a step below tol / h inside (-1, 1) with P P'' < 0 (a maximum of |x2|),
 * else 1. */
/* 1/k for the Taylor recurrences (no division in their loop) */
static const double pair_inv_int[PAIR_TAYLOR_MAXTERMS + 1] = {
    0.0,      1.0,      1.0 / 2,  1.0 / 3,  1.0 / 4,  1.0 / 5,  1.0 / 6,
    1.0 / 7,  1.0 / 8,  1.0 / 9,  1.0 / 10, 1.0 / 11, 1.0 / 12, 1.0 / 13,
    1.0 / 14, 1.0 / 15, 1.0 / 16, 1.0 / 17, 1.0 / 18, 1.0 / 19, 1.0 / 20,
    1.0 / 21, 1.0 / 22, 1.0 / 23, 1.0 / 24, 1.0 / 25, 1.0 / 26, 1.0 / 27,
    1.0 / 28, 1.0 / 29, 1.0 / 30, 1.0 / 31, 1.0 / 32, 1.0 / 33, 1.0 / 34,
    1.0 / 35, 1.0 / 36, 1.0 / 37, 1.0 / 38, 1.0 / 39, 1.0 / 40};

static int exact_refine_taylor(const exact_sys *s, double t0, double h,
                               double f0, double f1, double f2, double tol,
                               double *v, double *t_at)
{
    double complex E2, E12;
    exact_terms(s, t0, &E2, &E12);
    double complex U = s->h1 * E12, V = s->h1 * E2, W = s->h12 * E2;
    const double Ur = creal(U), Ui = cimag(U), Vr = creal(V), Vi = cimag(V);
    const double Wr = creal(W), Wi = cimag(W);
    const double P1r = creal(s->p1) * h, P1i = cimag(s->p1) * h;
    const double P2r = creal(s->p2) * h, P2i = cimag(s->p2) * h;
    double r = fmax(s->r1, s->r2), rho = r * h;
    const double aUW = pair_mag(U) + pair_mag(W), aVr = pair_mag(V) / r;
    double c[PAIR_TAYLOR_MAXTERMS];
    /* A, B, G of the comment above, as real pairs */
    double Ar = 1.0, Ai = 0.0, Br = 1.0, Bi = 0.0, Gr = 0.0, Gi = 0.0;
    double bound = 1.0; /* rho^k / k! */
    int K = 0, KN = 0;
    for (int k = 0;; k++) {
        if (k == PAIR_TAYLOR_MAXTERMS)
            return 1;
        c[k] = 2.0 * (Ar * Ur - Ai * Ui + Gr * Vr - Gi * Vi + Br * Wr -
                      Bi * Wi);
        K = k + 1;
        double ck_bound = 2.0 * bound * (aUW + k * aVr);
        if (KN == 0 && k > 0 && k >= 2.0 * rho &&
            ck_bound <= PAIR_TAYLOR_NEWTON_RTOL * fabs(c[0]))
            KN = K;
        if (k > 0 && k >= 2.0 * rho &&
            ck_bound <= PAIR_TAYLOR_RTOL * fabs(c[0]))
            break;
        double inv = pair_inv_int[k + 1];
        double gr = (P1r * Gr - P1i * Gi + Br * h) * inv;
        double gi = (P1r * Gi + P1i * Gr + Bi * h) * inv;
        double ar = (Ar * P1r - Ai * P1i) * inv;
        double ai = (Ar * P1i + Ai * P1r) * inv;
        double br = (Br * P2r - Bi * P2i) * inv;
        double bi = (Br * P2i + Bi * P2r) * inv;
        Gr = gr, Gi = gi, Ar = ar, Ai = ai, Br = br, Bi = bi;
        bound *= rho * inv;
    }
    double den = f0 - 2.0 * f1 + f2, u = 0.0;
    if (den < 0.0) { /* |x2| samples at u = -1, 0, 1: the vertex */
        double off = 0.5 * (f0 - f2) / den;
        if (fabs(off) < 1.0)
            u = off;
    }
    const double utol = tol / h;
    for (int it = 0; it < PAIR_EXACT_NEWTON_MAXIT; it++) {
        double x = c[KN - 1], dx = 0.0, ddx = 0.0;
        for (int k = KN - 2; k >= 0; k--) { /* Horner, with derivatives */
            ddx = ddx * u + 2.0 * dx;
            dx = dx * u + x;
            x = x * u + c[k];
        }
        if (!(x * ddx < 0.0))
            return 1;
        double step = -dx / ddx, un = u + step;
        if (!(un > -1.0 && un < 1.0))
            return 1;
        u = un;
        if (fabs(step) <= utol) {
            double xv = c[K - 1];
            for (int k = K - 2; k >= 0; k--)
                xv = xv * u + c[k];
            *v = fabs(xv);
            *t_at = t0 + u * h;
            return 0;
        }
    }
    return 1;
}

/* One candidate: the sampled local maximum f1 at t0 = n h, its neighbours
 * f0, f2; the refined peak into *v, *ta (never below f1). */
static void exact_refine_one(const exact_sys *s, double t0, double h,
                             double f0, double f1, double f2, double tol,
                             double *v, double *ta)
{
    if (exact_refine_taylor(s, t0, h, f0, f1, f2, tol, v, ta) &&
        exact_refine_newton(s, t0 - h, t0 + h, f0, f1, f2, tol, v, ta))
        *v = exact_refine(s, t0 - h, t0 + h, tol, ta);
    if (f1 > *v) { /* cannot happen for a unimodal bracket */
        *v = f1;
        *ta = t0;
    }
}

/* The sampled local maxima that may hold the peak: those within
 * PAIR_EXACT_CANDIDATE_RATIO of the largest sample so far, refined once
 * the search has ended, largest first, each only while its sample is
 * within the ratio of the best refined peak (issue 20: the beat's rising
 * lobes were each refined as they came, ~3.4 a pair).  A full list is
 * refined there and then (the peak is the largest refined value either
 * way). */
typedef struct exact_cands {
    int n;
    double f0[PAIR_EXACT_CANDIDATES], f1[PAIR_EXACT_CANDIDATES],
        f2[PAIR_EXACT_CANDIDATES], t0[PAIR_EXACT_CANDIDATES];
} exact_cands;

static void exact_cands_flush(const exact_sys *s, exact_cands *c, double h,
                              double tol, double *best, double *t_best)
{
    while (c->n > 0) {
        int m = 0;
        for (int i = 1; i < c->n; i++)
            if (c->f1[i] > c->f1[m])
                m = i;
        if (c->f1[m] >= PAIR_EXACT_CANDIDATE_RATIO * *best) {
            double v, ta;
            exact_refine_one(s, c->t0[m], h, c->f0[m], c->f1[m], c->f2[m],
                             tol, &v, &ta);
            if (v > *best) {
                *best = v;
                *t_best = ta;
            }
        }
        c->n--;
        c->f0[m] = c->f0[c->n];
        c->f1[m] = c->f1[c->n];
        c->f2[m] = c->f2[c->n];
        c->t0[m] = c->t0[c->n];
    }
}

static int exact_search(const exact_sys *s, double R, double mu,
                        double *peak, double *t_peak, gm_err *e)
{
    const double h = 2.0 * M_PI / (PAIR_EXACT_SAMPLES_PER_PERIOD * s->wfast);
    const double tol = PAIR_EXACT_GOLDEN_RTOL * h;
    const double complex z1 = cexp(s->p1 * h), z2 = cexp(s->p2 * h);
    const double q1 = exp(s->a1 * h), q2 = exp(s->a2 * h);
    const double complex E12h = z2 * h * phi1(s->d * h); /* E12(h) */

    exact_cands cand;
    cand.n = 0;
    double best = 0.0, t_best = 0.0; /* best refined peak */
    double smax = 0.0;               /* largest sample (a lower bound) */
    /* E2 = e^{p2 t}, E12 at t = 0, and the constants, as real pairs */
    double e2r = 1.0, e2i = 0.0, e12r = 0.0, e12i = 0.0;
    const double z1r = creal(z1), z1i = cimag(z1);
    const double z2r = creal(z2), z2i = cimag(z2);
    const double hr = creal(E12h), hi = cimag(E12h);
    const double h1r = creal(s->h1), h1i = cimag(s->h1);
    const double h12r = creal(s->h12), h12i = cimag(s->h12);
    double en1 = 1.0 / (q1 * q1), en2 = 1.0 / (q2 * q2); /* e^{a (t-2h)} */
    double xm2 = 0.0, xm1 = 0.0;       /* |x2| at t_{n-2}, t_{n-1} */
    for (long n = 1;; n++) {
        if (n > PAIR_EXACT_MAX_SAMPLES)
            return gm_err_set(e, GMSS_E_LIMIT,
                              "pair exact: peak search exceeded %ld samples "
                              "at R = %.17g, mu = %.17g (damping too small)",
                              (long)PAIR_EXACT_MAX_SAMPLES, R, mu);
        double t = n * h;
        if (n % PAIR_EXACT_RESYNC == 0) {
            double complex E2c, E12c;
            exact_terms(s, t, &E2c, &E12c);
            e2r = creal(E2c), e2i = cimag(E2c);
            e12r = creal(E12c), e12i = cimag(E12c);
            en1 = exp(s->a1 * (t - 2.0 * h));
            en2 = exp(s->a2 * (t - 2.0 * h));
        } else {
            /* E12(t + h) = z1 E12 + E2 E12(h), E2(t + h) = z2 E2, in real
             * arithmetic (C's complex product checks for NaN/Inf: 2x) */
            double nr = z1r * e12r - z1i * e12i + e2r * hr - e2i * hi;
            double ni = z1r * e12i + z1i * e12r + e2r * hi + e2i * hr;
            double mr = z2r * e2r - z2i * e2i, mi = z2r * e2i + z2i * e2r;
            e12r = nr, e12i = ni, e2r = mr, e2i = mi;
            en1 *= q1;
            en2 *= q2;
        }
        double xn = fabs(2.0 * (h1r * e12r - h1i * e12i + h12r * e2r -
                                h12i * e2i));
        /* sampled local maximum at t_{n-1} */
        if (n >= 2 && xm1 >= xm2 && xm1 >= xn &&
            xm1 >= PAIR_EXACT_CANDIDATE_RATIO * (smax > best ? smax : best)) {
            if (xm1 > smax) {
                smax = xm1;
                int k = 0; /* drop the candidates now out of the ratio */
                for (int i = 0; i < cand.n; i++)
                    if (cand.f1[i] >= PAIR_EXACT_CANDIDATE_RATIO * smax) {
                        cand.f0[k] = cand.f0[i];
                        cand.f1[k] = cand.f1[i];
                        cand.f2[k] = cand.f2[i];
                        cand.t0[k] = cand.t0[i];
                        k++;
                    }
                cand.n = k;
            }
            if (cand.n == PAIR_EXACT_CANDIDATES)
                exact_cands_flush(s, &cand, h, tol, &best, &t_best);
            cand.f0[cand.n] = xm2;
            cand.f1[cand.n] = xm1;
            cand.f2[cand.n] = xn;
            cand.t0[cand.n] = t - h;
            cand.n++;
        }
        xm2 = xm1;
        xm1 = xn;
        /* no later |x2| can exceed the peak once the envelope from t_{n-2}
         * on is below a value |x2| takes (every local maximum before
         * t_{n-2} has been seen): the largest sample or refined peak */
        double lower = smax > best ? smax : best;
        if (n % PAIR_EXACT_ENV_EVERY == 0 && lower > 0.0 &&
            exact_envelope(s, t - 2.0 * h, en1, en2) <= lower)
            break;
    }
    exact_cands_flush(s, &cand, h, tol, &best, &t_best);
    *peak = best;
    if (t_peak)
        *t_peak = t_best;
    return GMSS_OK;
}

int pair_peak_exact(double R, double mu, double xi1, double xi2, double *peak,
                    double *t_peak, gm_err *e)
{
    int st;
    if (!peak)
        return gm_err_set(e, GMSS_E_ARG, "pair exact: NULL output");
    if ((st = exact_check(R, mu, xi1, xi2, e)))
        return st;
    exact_sys s;
    if ((st = exact_modes(R, mu, xi1, xi2, &s, e)))
        return st;
    return exact_search(&s, R, mu, peak, t_peak, e);
}

int pair_exact_response(double R, double mu, double xi1, double xi2,
                        size_t n, const double *tau, double *x2, gm_err *e)
{
    int st;
    if (n > 0 && (!tau || !x2))
        return gm_err_set(e, GMSS_E_ARG, "pair exact response: NULL array");
    if ((st = exact_check(R, mu, xi1, xi2, e)))
        return st;
    for (size_t k = 0; k < n; k++)
        if (!isfinite(tau[k]) || tau[k] < 0.0)
            return gm_err_set(e, GMSS_E_ARG,
                              "pair exact response: tau[%zu] = %.17g must be "
                              "finite and >= 0",
                              k, tau[k]);
    exact_sys s;
    if ((st = exact_modes(R, mu, xi1, xi2, &s, e)))
        return st;
    for (size_t k = 0; k < n; k++)
        x2[k] = exact_x2(&s, tau[k]);
    return GMSS_OK;
}

int pair_peak(gm_pair_form form, double R, double mu, double xi1, double xi2,
              double *peak, gm_err *e)
{
    switch (form) {
    case GM_PAIR_PAPER:
        return pair_peak_paper(R, mu, xi1, xi2, peak, e);
    case GM_PAIR_EXACT:
        return pair_peak_exact(R, mu, xi1, xi2, peak, NULL, e);
    }
    return gm_err_set(e, GMSS_E_ARG, "pair: unknown form %d", (int)form);
}

/* ---- v0, Q_sl, rigid-body [R-D], §5b ---------------------- */

int pair_v0(double omega1, double xi1, double xi, double A_peak, double *v0,
            gm_err *e)
{
    int st;
    if (!v0)
        return gm_err_set(e, GMSS_E_ARG, "pair v0: NULL output");
    if (!isfinite(omega1) || omega1 <= 0.0)
        return gm_err_set(e, GMSS_E_ARG,
                          "pair v0: omega1 = %.17g must be finite and > 0 "
                          "(rigid-body LV modes use the bound [R-D], not v0)",
                          omega1);
    if ((st = check_damping("xi1", xi1, 0, e)) ||
        (st = check_damping("xi", xi, 0, e)))
        return st;
    if (!isfinite(A_peak) || A_peak < 0.0)
        return gm_err_set(e, GMSS_E_ARG,
                          "pair v0: SRS peak A_peak = %.17g must be finite "
                          "and >= 0",
                          A_peak);
    *v0 = PAIR_E * (xi1 + xi) * A_peak / omega1; /* [R-29]/[J-30a] */
    return GMSS_OK;
}

static int check_params(const char *what, const gm_pair_params *p,
                        gm_err *e)
{
    if (!p)
        return gm_err_set(e, GMSS_E_ARG, "%s: NULL pair parameters", what);
    if (!isfinite(p->m_sl) || p->m_sl < 0.0 || !isfinite(p->M_l) ||
        !(1.0 + p->M_l > 0.0) || !isfinite(p->omega2) || p->omega2 <= 0.0)
        return gm_err_set(e, GMSS_E_ARG,
                          "%s: bad pair parameters (m_sl = %.17g, 1 + M_l = "
                          "%.17g, omega2 = %.17g)",
                          what, p->m_sl, 1.0 + p->M_l, p->omega2);
    return GMSS_OK;
}

int pair_q_sl(const gm_pair_params *p, double v0, gm_pair_form form,
              double *Q, gm_err *e)
{
    int st;
    if (!Q)
        return gm_err_set(e, GMSS_E_ARG, "pair Q_sl: NULL output");
    if ((st = check_params("pair Q_sl", p, e)))
        return st;
    if (!isfinite(v0) || v0 < 0.0)
        return gm_err_set(e, GMSS_E_ARG,
                          "pair Q_sl: v0 = %.17g must be finite and >= 0",
                          v0);
    if (p->m_sl == 0.0) { /* mode s does not see mode l */
        *Q = 0.0;
        return GMSS_OK;
    }
    double peak;
    if ((st = pair_peak(form, p->R, p->mu, p->xi1, p->xi2, &peak, e)))
        return st;
    /* Q_sl = sqrt(m_sl)/(1 + M_l) max|x2|, max|x2| = (v0/w2) peak */
    *Q = sqrt(p->m_sl) / (1.0 + p->M_l) * (v0 / p->omega2) * peak;
    return GMSS_OK;
}

int pair_q_sl_rigid(double m_sl, double D_l, double *Q, gm_err *e)
{
    if (!Q)
        return gm_err_set(e, GMSS_E_ARG, "pair rigid: NULL output");
    if (!isfinite(m_sl) || m_sl < 0.0 || !isfinite(D_l) || D_l < 0.0)
        return gm_err_set(e, GMSS_E_ARG,
                          "pair rigid: m_sl = %.17g and D_l = %.17g must be "
                          "finite and >= 0",
                          m_sl, D_l);
    *Q = sqrt(m_sl) * D_l; /* [R-D] */
    return GMSS_OK;
}

int pair_coupling_factor(double R, double mu, double xi1, double xi2,
                         double *C, gm_err *e)
{
    int st;
    if (!C)
        return gm_err_set(e, GMSS_E_ARG, "pair coupling: NULL output");
    if (R == 0.0 && isfinite(mu) && mu >= 0.0) { /* rigid-body LV mode */
        if ((st = check_damping("xi1", xi1, 0, e)) ||
            (st = check_damping("xi2", xi2, 0, e)))
            return st;
        *C = 1.0;
        return GMSS_OK;
    }
    double pk, p0;
    if ((st = pair_peak_exact(R, mu, xi1, xi2, &pk, NULL, e)) ||
        (st = pair_peak_exact(R, 0.0, xi1, xi2, &p0, NULL, e)))
        return st;
    *C = fmin(1.0, pk / p0); /* [R-A6], exactly */
    return GMSS_OK;
}

int pair_q_sl_srs_coupled(const gm_pair_params *p, double D_l, double *Q,
                          gm_err *e)
{
    int st;
    if (!Q)
        return gm_err_set(e, GMSS_E_ARG, "pair srs-coupled: NULL output");
    if ((st = check_params("pair srs-coupled", p, e)))
        return st;
    if (!isfinite(D_l) || D_l < 0.0)
        return gm_err_set(e, GMSS_E_ARG,
                          "pair srs-coupled: D_l = %.17g must be finite and "
                          ">= 0",
                          D_l);
    if (p->m_sl == 0.0) {
        *Q = 0.0;
        return GMSS_OK;
    }
    double C;
    if ((st = pair_coupling_factor(p->R, p->mu, p->xi1, p->xi2, &C, e)))
        return st;
    *Q = sqrt(p->m_sl) * D_l * C;
    return GMSS_OK;
}

/* ---- batch ---------------------------------------------------------------*/

int pair_peak_batch(gm_pair_form form, size_t n, const double *R,
                    const double *mu, const double *xi1, const double *xi2,
                    int max_threads, double *peak, gm_err *e)
{
    if (n == 0)
        return GMSS_OK;
    if (!R || !mu || !xi1 || !xi2 || !peak)
        return gm_err_set(e, GMSS_E_ARG, "pair batch: NULL array");
    if (form != GM_PAIR_PAPER && form != GM_PAIR_EXACT)
        return gm_err_set(e, GMSS_E_ARG, "pair batch: unknown form %d",
                          (int)form);
    if (n > (size_t)LLONG_MAX)
        return gm_err_set(e, GMSS_E_LIMIT, "pair batch: n = %zu too large",
                          n);
    long long nn = (long long)n, first_bad = nn;
#ifdef _OPENMP
    int nt = max_threads > 0 ? max_threads : omp_get_max_threads();
#else
    int nt = 1;
    (void)max_threads;
#endif
    if (form == GM_PAIR_PAPER) {
        /* contiguous ranges of whole blocks, one per thread: no shared
         * counter, and threads write disjoint cache lines except at the
         * range ends; each stops at its first failure */
        long long nb = (nn + PAIR_BLOCK - 1) / PAIR_BLOCK;
        if (nt > nb)
            nt = (int)nb;
#ifdef _OPENMP
#pragma omp parallel num_threads(nt) reduction(min : first_bad) if (nt > 1)
#endif
        {
#ifdef _OPENMP
            long long t = omp_get_thread_num(), T = omp_get_num_threads();
#else
            long long t = 0, T = 1;
#endif
            size_t k0 = (size_t)(nb * t / T) * PAIR_BLOCK;
            size_t k1 = (size_t)(nb * (t + 1) / T) * PAIR_BLOCK;
            if (k1 > n)
                k1 = n;
            gm_err le;
            size_t kb = k0 < k1 ? paper_range(k0, k1, R, mu, xi1, xi2, peak,
                                              &le)
                                : k1;
            if (kb < k1)
                first_bad = (long long)kb;
        }
    } else {
        /* the exact search's cost varies from pair to pair: dynamic, in
         * chunks of 16 (two cache lines of peak[] per chunk) */
#ifdef _OPENMP
#pragma omp parallel for schedule(dynamic, 16) num_threads(nt)               \
    reduction(min : first_bad) if (nt > 1)
#endif
        for (long long k = 0; k < nn; k++) {
            if (pair_peak_exact(R[k], mu[k], xi1[k], xi2[k], &peak[k], NULL,
                                NULL) != GMSS_OK &&
                k < first_bad)
                first_bad = k;
        }
    }
    if (first_bad < nn) { /* the lowest failing pair, again, for its message */
        size_t k = (size_t)first_bad;
        double dummy;
        int st = pair_peak(form, R[k], mu[k], xi1[k], xi2[k], &dummy, e);
        if (st == GMSS_OK) /* deterministic: cannot happen */
            st = gm_err_set(e, GMSS_E_INTERNAL, "pair batch: pair %zu", k);
        gm_err_prefix(e, "pair %zu: ", k);
        return st;
    }
    return GMSS_OK;
}
