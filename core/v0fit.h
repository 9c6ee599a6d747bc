/* v0fit.h — initial modal velocities of the LV modes from physical
 * interface time histories: the fallback of method.md §4 [R-30 … R-31].
 *
 * Given the accelerations of n_i interface DOFs (from an analysis with
 * another or a dummy spacecraft, or flight data) and the modes n = 1..N of
 * the structure those histories belong to (interface shapes phi_n,
 * frequencies omega_n, damping xi_n — for gmss the composite modes), each
 * elastic mode is given an initial velocity v0n and the interface
 * acceleration synthesised:
 *
 *   Rdd_i(t) = - sum_n omega_n v0n phi_in e^{-xi_n omega_n t}
 *                        (a_n sin omega_dn t + b_n cos omega_dn t),
 *   a_n = (1 - 2 xi_n^2)/sqrt(1 - xi_n^2),  b_n = 2 xi_n,
 *   omega_dn = omega_n sqrt(1 - xi_n^2)
 *
 * (the acceleration of a unit-mass SDOF released from rest with velocity
 * v0n).  v0n >= 0 is chosen so that the pseudo-acceleration SRS of the
 * synthesised Rdd_i envelopes the SRS of the given history at every
 * frequency of the grid and every DOF:
 *
 *   1. least squares on the log spectra: minimise
 *        sum_{i,k} (log S_syn,i(f_k; v0) - log S_i(f_k))^2
 *      over theta_n = log v0n^2 by Levenberg–Marquardt.  The Jacobian is
 *      that of the uncorrelated-mode model S_mod,ik^2 = sum_n v0n^2 A_ink^2
 *      (A_ink = SRS of phi_in times mode n's unit response at f_k); the
 *      residual is first the model's (to convergence), then the TRUE one
 *      (the SRS of the superposed synthesised history), a step kept only
 *      when the true misfit falls.  The relative signs of the modes in the
 *      superposition matter to the true spectrum: after the first true fit
 *      each mode's sign (mode 1 stays +) is flipped in turn and a flip that
 *      lowers the misfit kept (two passes), then the amplitudes refitted.
 *      Finally points below the given spectrum get a one-sided penalty
 *      (weight 1 + rho, rho = 10, 100, 1000) that pushes the fit up to an
 *      envelope;
 *   2. the envelope enforced exactly: every v0n scaled by
 *        max_{i,k} S_i(f_k) / S_syn,i(f_k)   (the SRS is homogeneous of
 *      degree 1 in v0), so S_syn >= S everywhere with equality at >= 1
 *      point.  The factor is reported (1 = the fit already enveloped).
 *
 * Then, a bound since the signs of v0n are not retained:
 *
 *   omega_1 v0l = sqrt( sum_n (V_ln omega_n v0n)^2 )
 *
 * with V_ln the composite rows of the Appendix C transformation (recover.h
 * gm_recovery.V).  The bound (bound.h, GM_V0_GIVEN) takes omega_1 v0l.
 *
 * Modes below GM_V0FIT_RIGID_HZ (rigid-body: no free decay), with a zero
 * interface shape, or whose frequency lies outside the spectrum grid are
 * not fitted (v0n = 0; counted in nfixed).  Grid points where the given
 * spectrum is 0 are skipped (and counted).
 *
 * Ownership: v0fit_run fills a gm_v0fit whose arrays it owns (v0fit_free).
 * No global state.
 */
#ifndef GM_V0FIT_H
#define GM_V0FIT_H

#include <stdint.h>

#include "error.h"

/* Modes below this frequency are rigid-body modes (absolute, method §4). */
#define GM_V0FIT_RIGID_HZ 0.01
/* Default spectrum grid points and the largest accepted. */
#define GM_V0FIT_NFREQ 100
#define GM_V0FIT_MAX_NFREQ 10000
#define GM_V0FIT_MAX_MODES 5000
/* Iterations: model-residual LM steps, then true-residual LM steps. */
#define GM_V0FIT_MODEL_ITER 200
#define GM_V0FIT_TRUE_ITER 30

typedef struct gm_v0fit_input {
    int32_t N;            /* modes of the structure the histories belong to */
    int32_t ni;           /* interface DOFs with histories, 1 ..
                             GM_PAIR_MAX_NI (pair.h) */
    const double *omega;  /* [N] rad/s, >= 0 */
    const double *xi;     /* [N] in [0, 1) */
    const double *phi;    /* ni x N (ld ni): interface shapes phi_in */
    int64_t nt;           /* samples of the histories (>= 2) */
    double dt;            /* s */
    const double *acc;    /* given accelerations, DOF i sample k at
                             acc[i + ni*k] */
    double xi_srs;        /* damping of the spectra, [0, 1) */
    int32_t nfreq;        /* grid points (0: GM_V0FIT_NFREQ), log-spaced */
    double f_lo, f_hi;    /* Hz; 0: automatic = [f_min/2, min(2 f_max,
                             1/(10 dt))] over the elastic modes */
    int nthreads;         /* SRS threads (0 = OpenMP default, 1 serial) */
} gm_v0fit_input;

typedef struct gm_v0fit {
    int32_t N, ni, nfreq;
    double *v0n;          /* [N] >= 0, 0 for modes not fitted */
    int32_t *fitted;      /* [N] 1 fitted, 0 not (rigid, no shape, off grid) */
    int32_t *sign;        /* [N] relative sign of mode n in the synthesised
                             history (+1 / -1; 0 not fitted); does
                             not use it */
    int32_t nfixed;       /* modes not fitted */
    double *f_hz;         /* [nfreq] */
    double *S_given;      /* ni x nfreq [i + ni*k] SRS of the given history */
    double *S_syn;        /* ni x nfreq SRS of the synthesised history with
                             the final v0n (>= S_given) */
    double envelope_scale;/* factor of step 2 (>= 1 when the LS fit was
                             below the given spectrum somewhere) */
    double rms_log_ls;    /* RMS of log(S_syn/S_given) after step 1 */
    double rms_log;       /* the same after step 2 */
    double min_ratio;     /* min S_syn/S_given over used points (~1) */
    double max_ratio;     /* max S_syn/S_given (how conservative) */
    int32_t nskipped;     /* grid points skipped (given spectrum 0) */
    int32_t iters_model, iters_true;
    int32_t nunder;       /* spectrum points with < 10 samples per cycle */
} gm_v0fit;

/* Steps 1 and 2 above.  out is overwritten (v0fit_free it in every case).
 * Errors: GMSS_E_ARG — NULL, sizes (N < 1, ni not 1..GM_PAIR_MAX_NI,
 * nt < 2, dt <= 0, nfreq > GM_V0FIT_MAX_NFREQ, f_lo >= f_hi), non-finite
 * or out-of-range
 * omega / xi / phi / xi_srs, a non-finite history sample (names the DOF
 * and the sample), no mode that can be fitted, a given spectrum that is
 * 0 at every grid point (nothing to envelope); GMSS_E_LIMIT (N above
 * GM_V0FIT_MAX_MODES); GMSS_E_NUMERIC (the synthesised spectrum is 0
 * where the given one is not, so no scaling envelopes it — names the DOF
 * and the frequency); errors of srs.h; GMSS_E_NOMEM. */
int v0fit_run(const gm_v0fit_input *in, gm_v0fit *out, gm_err *e);

/* Release every array of f and zero it (NULL fine). */
void v0fit_free(gm_v0fit *f);

/* the synthesised interface acceleration out[i + ni*k] of N modes
 * with initial velocities v0n.  No errors (the caller checks sizes). */
void v0fit_synth(int32_t N, int32_t ni, const double *omega,
                 const double *xi, const double *phi, const double *v0n,
                 int64_t nt, double dt, double *out);

/* w1v0[l] = sqrt(sum_n (V[n + ldv*l] omega_n v0n)^2), l = 0..L-1,
 * n = 0..N-1 (V's first N rows: the composite rows).  Errors: GMSS_E_ARG
 * (NULL, sizes, ldv < N). */
int v0fit_lv(int32_t N, const double *omega, const double *v0n, int32_t L,
             const double *V, int64_t ldv, double *w1v0, gm_err *e);

#endif
