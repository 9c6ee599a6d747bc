/* pair.h — the pair bound Q_sl of one new-spacecraft mode s and one
 * rigid-mass-loaded launch-vehicle mode l (method.md §4, §5, §5b).
 *
 * The idealised 2-DOF system [R-13]/[B-1], impulse on mass 1 given as the
 * initial velocity x1'(0) = v0l, x(0) = x2'(0) = 0 [B-14]:
 *
 *   [1+mu  mu][x1'']   [2 xi1 w1      0    ][x1']   [w1^2    0   ][x1]
 *   [ mu   mu][x2''] + [  0    2 mu xi2 w2 ][x2'] + [ 0   mu w2^2][x2] = 0
 *
 * and Q_sl = sqrt(m_sl)/(1 + M_l) * max_t |x2(t)|  .
 *
 * Normalisation used by every peak function here (the one of method §11):
 * time tau = w2 t and x = (v0/w2) y(tau), so the peak functions return
 *
 *   peak(R, mu, xi1, xi2) = max |x2| for w2 = 1, v0 = 1  (hence w1 = R),
 *
 * and for any other pair  max|x2| = (v0 / w2) * peak.  In the paper's terms
 * [R-20 … R-22], peak = R * max(|D1max|, |D2max|) evaluated with w2 = 1,
 * since max|x2| = w1 v0 max(|D1max|, |D2max|) and D carries 1/w2^2.
 *
 * Two ways to get the peak (method §5):
 *   GM_PAIR_PAPER  the closed form [R-16 … R-22] (default of the method);
 *   GM_PAIR_EXACT  the peak of the exact impulse response of the 2-DOF system
 *                  (non-proportional damping: complex modes, closed-form
 *                  modal superposition, bracketed peak search) — the
 *                  "analog computer" of Appendix A.
 *
 * Every function is pure (no global state, no allocation unless stated),
 * thread-safe, and reports bad input through gm_err with a negative
 * gmss_status and a message naming the offending value.  Outputs are written
 * only on success.
 */
#ifndef GM_PAIR_H
#define GM_PAIR_H

#include <stddef.h>

#include "error.h"

/* Largest interface set n_i (issue 17: several interface grids, any
 * component subset per grid; n_i = the sum of their components).  The
 * method's equations hold for any n_i; 36 = six grids of six components
 * (or twelve of three), the same limit as scmodal's GM_SCM_MAX_NI, so
 * every interface scm_compute can reduce can be bounded.  Every core
 * module taking n_i (recover, bound, pair, transient, cgw, v0fit) accepts
 * 1 .. GM_PAIR_MAX_NI. */
#define GM_PAIR_MAX_NI 36

/* Exact peak search: samples per period of the fastest damped mode.  With
 * 24 samples the sample nearest a local peak sits within pi/24 of it in
 * phase, so it reads at least cos(pi/24) = 0.991 of the peak; every sampled
 * local maximum above PAIR_EXACT_CANDIDATE_RATIO of the largest sample and
 * of the best refined peak is refined (0.95: six times the sinusoid's
 * worst-case sampling loss, covering
 * the sharper tops of two-frequency signals). */
#define PAIR_EXACT_SAMPLES_PER_PERIOD 24
#define PAIR_EXACT_CANDIDATE_RATIO 0.95
/* Hard cap on samples of one exact search (GMSS_E_LIMIT beyond): reached
 * only for damping far below structural values (xi ~ 1e-6). */
#define PAIR_EXACT_MAX_SAMPLES 100000000L

typedef enum gm_pair_form {
    GM_PAIR_PAPER = 0, /* closed form [R-16 … R-22] */
    GM_PAIR_EXACT = 1  /* exact 2-DOF impulse-response peak */
} gm_pair_form;

/* The derived parameters of one (s, l) pair, method §5. */
typedef struct gm_pair_params {
    double M_l;    /* Psi_li^T (M_res - M0) Psi_il                        */
    double m_sl;   /* (Psi_li^T m_is)^2                                   */
    double mu;     /* m_sl / (1 + M_l)                                    */
    double omega1; /* Omega_l / sqrt(1 + M_l)  (rad/s; 0 for rigid modes) */
    double xi1;    /* xi_l / sqrt(1 + M_l)                                */
    double omega2; /* omega_s                                             */
    double xi2;    /* xi_s                                                */
    double R;      /* omega1 / omega2                                     */
} gm_pair_params;

/* Derive the pair parameters of method §5 [R-14]/[J-14].
 *   Omega_l  LV mode frequency (rad/s), finite, >= 0 (0: rigid-body mode,
 *            then omega1 = R = 0);
 *   xi_l     LV mode damping, finite, in [0, 1);
 *   n_i      interface size, 1 .. GM_PAIR_MAX_NI;
 *   Psi_il   n_i interface shape of mode l (unit modal mass);
 *   M_res    n_i x n_i residual mass of the new spacecraft (column-major);
 *   M0       n_i x n_i rigid mass already in the LV modes (column-major), or
 *            NULL for M0 = 0;
 *   m_is     n_i modal participation factors of spacecraft mode s;
 *   omega_s  spacecraft mode frequency (rad/s), finite, > 0;
 *   xi_s     spacecraft mode damping, finite, in [0, 1);
 *   out      written on success.
 * Errors: GMSS_E_ARG for NULL pointers, n_i out of range, non-finite
 * entries, negative or >= 1 damping, Omega_l < 0, omega_s <= 0, and
 * 1 + M_l <= 0 (the message gives the value of 1 + M_l).  No allocation. */
int pair_params_derive(double Omega_l, double xi_l, size_t n_i,
                       const double *Psi_il, const double *M_res,
                       const double *M0, const double *m_is, double omega_s,
                       double xi_s, gm_pair_params *out, gm_err *e);

/* Paper closed form [R-16 … R-22]: *peak = max|x2| for w2 = 1, v0 = 1 (see
 * the normalisation above).  R > 0 and mu > 0 finite (the closed form's theta
 * is 0/0 at mu = 0 — take mu -> 0+; a pair with m_sl = 0 has Q_sl = 0 and is
 * handled by pair_q_sl without calling this), xi1, xi2 finite in [0, 1) with
 * xi1 + xi2 > 0.  The transcendental root tau_k is solved on its
 * bracket (0, pi/rho_k) by a scan for the first sign change and a safeguarded
 * Illinois iteration.  Errors: GMSS_E_ARG on bad input, GMSS_E_NUMERIC when a
 * root tau_k has no sign change in (0, pi/rho_k) (the closed form does not
 * apply; the message names R, mu and k). */
int pair_peak_paper(double R, double mu, double xi1, double xi2, double *peak,
                    gm_err *e);

/* The same closed form with the reference root path: every tau_k by the
 * PAIR_TAU_SCAN-step scan and Illinois iteration (the only path before
 * issue 20).  pair_peak_paper solves by a safeguarded Newton
 * iteration on the phase instead (about 20 times fewer library calls; the
 * scan stays as its fallback); both give the same peak to rounding (tests,
 * doc/pair-bounds.md).  For tests and the benchmark. */
int pair_peak_paper_scan(double R, double mu, double xi1, double xi2,
                         double *peak, gm_err *e);

/* Simplified closed form [R-A5] (theta = 0, xi_n dropped from the damped
 * frequencies, only the beat term D2):
 *   *peak = R exp(-alpha 2 beta / dOmega) / sqrt(dOmega^2 + 4 beta^2),
 *   dOmega = sqrt((R-1)^2 + mu), 2 beta = xi1 R + (1+mu) xi2,
 *   alpha = atan(dOmega / (2 beta)),
 * same normalisation as pair_peak_paper (the seed's a_m = w2^2 Dmax divided by
 * w2 F0, w2 = 1).  At dOmega = 0 it takes its limit R / (2 beta e).
 * R > 0, mu >= 0, xi as for pair_peak_paper.  Errors: GMSS_E_ARG. */
int pair_peak_a5(double R, double mu, double xi1, double xi2, double *peak,
                 gm_err *e);

/* Exact 2-DOF impulse-response peak: *peak = max_t |x2(t)| for w2 = 1,
 * v0 = 1; *t_peak (may be NULL) = the time tau of that peak.  R > 0,
 * mu >= 0 (mu = 0 is the clean limit: x2 is then the SDOF (1, xi2) driven by
 * the base acceleration -x1'' of the free decay of x1), xi1, xi2 finite in
 * (0, 1) (both > 0 so the response decays and its peak exists).  The complex
 * modes come from factoring the characteristic quartic into two real
 * quadratics (Newton, accepted at a backward error of a few ulps), else from
 * LAPACK dgeev on the 4 x 4 state matrix; x2(t) is the closed-form modal
 * superposition written as a divided difference so that it stays exact when
 * two modes coalesce; the peak is found by sampling
 * PAIR_EXACT_SAMPLES_PER_PERIOD points per shortest period until a rigorous
 * envelope of |x2| drops below the largest value found, the candidate
 * samples then refined by Newton on their Taylor series (doc/pair-bounds.md).
 * Errors: GMSS_E_ARG on bad input,
 * GMSS_E_NUMERIC when dgeev fails or the modes are not two underdamped
 * complex pairs, GMSS_E_LIMIT when the search would exceed
 * PAIR_EXACT_MAX_SAMPLES samples. */
int pair_peak_exact(double R, double mu, double xi1, double xi2, double *peak,
                    double *t_peak, gm_err *e);

/* Either form, by `form`. */
int pair_peak(gm_pair_form form, double R, double mu, double xi1, double xi2,
              double *peak, gm_err *e);

/* Value x2(tau) of the exact impulse response (w2 = 1, v0 = 1) at n times
 * tau[0..n-1] >= 0 into x2[0..n-1]; same arguments and errors as
 * pair_peak_exact.  For plots and checks. */
int pair_exact_response(double R, double mu, double xi1, double xi2,
                        size_t n, const double *tau, double *x2, gm_err *e);

/* Initial modal velocity from the SRS peak [R-29]/[J-30a]:
 *   omega1 v0l = e (xi1 + xi) A_peak,   *v0 = e (xi1 + xi) A_peak / omega1.
 * omega1 > 0 (rigid-body modes do not use v0l), xi1, xi in [0, 1),
 * A_peak >= 0, all finite.  Errors: GMSS_E_ARG. */
int pair_v0(double omega1, double xi1, double xi, double A_peak, double *v0,
            gm_err *e);

/* Elastic pair bound: *Q = sqrt(m_sl)/(1 + M_l) * (v0/omega2) * peak,
 * peak from `form` at (R, mu, xi1, xi2) of p.  p->R > 0 (rigid modes: use
 * pair_q_sl_rigid), v0 >= 0 finite.  m_sl = 0 gives *Q = 0 without a peak
 * evaluation.  Errors: those of the peak function, GMSS_E_ARG. */
int pair_q_sl(const gm_pair_params *p, double v0, gm_pair_form form,
              double *Q, gm_err *e);

/* Rigid-body LV mode (R = 0) [R-D1 … D-8]: *Q = sqrt(m_sl) * D_l, where D_l
 * is the relative-displacement SRS of Qdd_l(t) at (omega_s, xi_s), supplied
 * by the caller (the (1 + M_l) factors cancel).  m_sl >= 0, D_l >= 0, finite.
 * Errors: GMSS_E_ARG.
 * For ONE rigid-body mode only: with several, taken one at a time, the
 * terms depend on the basis of the rigid-body subspace (method §5,
 * Correction).  bound.c therefore does not call this: it computes the
 * subspace's one term, the SRS of sum_{rigid l} (Psi_l^T m_is) Qdd_l(t),
 * which equals this function's value when there is one rigid mode. */
int pair_q_sl_rigid(double m_sl, double D_l, double *Q, gm_err *e);

/* Coupling factor of method §5b (Appendix A's reduction factor [R-A6],
 * computed exactly):
 *   *C = min(1, peak_exact(R, mu) / peak_exact(R, 0)),
 * where mu -> 0 is the analytic limit mu = 0 of pair_peak_exact (x1 decays
 * freely, x2 is the SDOF base-driven by it).  R >= 0; R = 0 (rigid-body LV
 * mode) gives C = 1.  Other arguments as pair_peak_exact. */
int pair_coupling_factor(double R, double mu, double xi1, double xi2,
                         double *C, gm_err *e);

/* srs-coupled pair form of method §5b:
 *   *Q = sqrt(m_sl) * D_l * C_sl,  C_sl = pair_coupling_factor(p)
 * (C_sl = 1 for R = 0, where this is pair_q_sl_rigid).  D_l >= 0 is the
 * relative-displacement SRS of Qdd_l(t) at (omega_s, xi_s).  m_sl = 0 gives
 * *Q = 0.  Errors: as pair_coupling_factor, GMSS_E_ARG. */
int pair_q_sl_srs_coupled(const gm_pair_params *p, double D_l, double *Q,
                          gm_err *e);

/* Batch of n normalised peaks: peak[k] = pair_peak(form, R[k], mu[k],
 * xi1[k], xi2[k]) for k < n, threaded with OpenMP over k when available,
 * using at most max_threads threads (<= 0: the OpenMP default; 1: serial).
 * Arrays are caller-owned, length n; peak[] is fully written on success.
 * On failure the status and message are those of the lowest failing index k
 * (the message starts with "pair k: "), and peak[] is unspecified.  No
 * allocation.  Errors: as pair_peak, GMSS_E_ARG for NULL arrays. */
int pair_peak_batch(gm_pair_form form, size_t n, const double *R,
                    const double *mu, const double *xi1, const double *xi2,
                    int max_threads, double *peak, gm_err *e);

#endif
