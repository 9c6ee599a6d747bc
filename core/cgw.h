/* cgw.h — Chen-Garba-Wada reduced transient: payload responses and corrected
 * interface accelerations from the rigid-payload launch-vehicle solution.
 * method.md §9; seed 002 (Chen, Garba & Wada 1978), Eqs. 15-17, 20, 29;
 * cleaned statement and OCR notes in doc/verification.md (CGW section).
 *
 * Data (unit modal mass in both substructures, as core/transient.h):
 *   LV side   L modes of the launch vehicle loaded by a rigid mass M0 at the
 *             interface (Appendix C's output): Omega_l, xi_l, interface
 *             shapes Psi (ni x L), and the rigid-payload solution: either the
 *             modal accelerations V1''(t) = Qdd_l (L x nt) or directly the
 *             interface accelerations y_I''(t) = Psi V1'' (ni x nt).
 *   payload   S cantilevered modes: omega_s, xi_s, participation factors
 *             m_si = phi_s^T M phi_R (S x ni), rigid mass M_ii about i.
 *
 * Equations (x_I interface motion, dM = M_ii - M0, m_is = m_si^T):
 *   [CGW-15]  V2'' + 2 xi_s omega_s V2' + omega_s^2 V2 = -m_si y_I''
 *             (the payload driven by the rigid-payload interface
 *             acceleration: the classical "base-drive" answer)
 *   [CGW-29]  Mc W'' + D W' + Kd W = { -Psi^T m_is V2'' - Psi^T dM y_I'' ; 0 }
 *             Mc = [I_L + Psi^T dM Psi   Psi^T m_is]   D  = diag(2 xi_l Omega_l,
 *                  [m_si Psi             I_S       ]          2 xi_s omega_s)
 *             Kd = diag(Omega_l^2, omega_s^2),  W = {W1 (L); W2 (S)}
 *   [CGW-17]  U1 = V1 + W1,  U2 = V2 + W2  (payload modal coordinates
 *             q_s = U2; member loads P = LTM q_s [CGW-19])
 *   [CGW-20]  x_I'' = y_I'' + Psi W1''  (corrected interface acceleration)
 * With M0 = M_ii (the LV solution carries the payload's own rigid mass, the
 * seed's case) dM = 0 and this is the seed's Eq. 29 (statically determinate
 * interface).  M0 != M_ii is this project's exact extension: the difference
 * term Psi^T dM (Psi V1'' + Psi W1'') is kept in Mc and on the right-hand
 * side instead of the seed's perturbation update of the LV modes
 * (Eqs. 30-40, not implemented).  U = V + W then solves the coupled
 * equations of core/transient.h exactly: the method adds no approximation
 * beyond modal truncation and the sampling of y_I''.
 *
 * Integration: Eqs. 15 and 29 are solved in the variables W1 and
 * U2 = V2 + W2 (= q_s).  Adding [CGW-15] to the second block row of
 * [CGW-29] and using Mc's first block row, the pair becomes
 *   Mc {W1''; U2''} + D {W1'; U2'} + Kd {W1; U2} = {-Psi^T dM; -m_si} y_I''
 * (same symmetric Mc, diagonal D and Kd; the only input is y_I''), and V2
 * (needed only for its own peaks) is [CGW-15] on its own.  One linear
 * time-invariant system in x = {W1 (L); U2 (S); V2 (S, only when its peaks
 * are asked)} is integrated by core/transient.h's exact first-order-hold
 * solver (gm_tr_lti2_run: exact for y_I'' piecewise linear between
 * samples; the LV rigid-body modes are rigid coordinates there).  The seed
 * instead diagonalised Eq. 29 (classical coupled modes); the state-space
 * route needs no damping assumption on the coupled modes.  All coordinates
 * start from rest (the seed's remark on initial conditions: a non-rest
 * start is not supported).
 *
 * Conventions: column-major arrays, sizes size_t, time histories
 * "rows x nt" (sample k of row r at [r + ld*k]); every output array is
 * owned by the caller; inputs are never modified; no global state,
 * thread-safe (BLAS may use OpenBLAS threads).  Working memory: the
 * transient solver's O(n^2) matrices plus one history buffer of
 * (ni + hist rows) x nt doubles (hist rows: S for each of q / qdd the
 * caller asks as histories, p for physical outputs), and ni x nt for
 * y_I'' when it is given through Qdd_l.
 *
 * Errors (gm_err, status returned):
 *   GMSS_E_ARG      NULL description or arrays, bad sizes or leading
 *                   dimensions, nt = 0, dt <= 0 or not finite, both or
 *                   neither of Qdd_l / yI_dd given, a non-finite sample of
 *                   the input (message names row and sample), inputs the
 *                   coupled description refuses (core/transient.h:
 *                   gm_tr_coupled_build), Mc not positive definite.
 *   GMSS_E_LIMIT    L + S (+ S when the V2 peaks are asked) above
 *                   GM_TR_MAX_N.
 *   GMSS_E_NUMERIC  the response became non-finite.
 *   GMSS_E_NOMEM    allocation failed.
 */
#ifndef GM_CGW_H
#define GM_CGW_H

#include <stddef.h>

#include "error.h"
#include "transient.h"

/* The rigid-payload LV solution (the seed's "data provided by the launch
 * vehicle organisation").  Exactly one of Qdd_l, yI_dd is non-NULL. */
typedef struct gm_cgw_input {
    double dt;            /* sample interval, s (> 0) */
    size_t nt;            /* samples (>= 1), t_k = k dt, from rest */
    const double *Qdd_l;  /* L x nt (ldq >= L): modal accelerations V1'' of
                             the LV + M0 modes (core/recover's forcing
                             route), or NULL */
    size_t ldq;
    const double *yI_dd;  /* ni x nt (ldy >= ni): the rigid-payload
                             interface accelerations y_I'', or NULL */
    size_t ldy;
} gm_cgw_input;

/* What to record.  Every pointer may be NULL to skip it.  Peaks are the max
 * over samples k = 0..nt-1 of the absolute value.
 *   xI_dd        ni x nt (ldx >= ni)  corrected interface accelerations
 *                                     [CGW-20]
 *   peak_xI_dd   [ni]                 their peaks
 *   peak_yI_dd   [ni]                 peaks of the rigid-payload interface
 *                                     accelerations y_I'' (the input)
 *   q, qdd       S x nt (ldqs >= S)   payload modal coordinates and
 *                                     accelerations q_s = V2 + W2 [CGW-17]
 *   peak_q, peak_qdd        [S]       their peaks
 *   peak_V2, peak_V2dd      [S]       peaks of V2, V2'' alone [CGW-15]
 *                                     (the uncorrected base-drive answer)
 *   physical outputs y = Dq q + Da qdd + Di xI_dd, p rows: Dq, Da p x S,
 *   Di p x ni, leading dimension ldd >= p, any of them NULL = 0
 *   (member loads: Dq = C_ab phi_bs; absolute accelerations:
 *   Da = phi_bs, Di = phi_bR):
 *   y            p x nt (ldyo >= p)   their histories
 *   peak_y       [p]                  their peaks                        */
typedef struct gm_cgw_outputs {
    double *xI_dd;
    size_t ldx;
    double *peak_xI_dd, *peak_yI_dd;
    double *q, *qdd;
    size_t ldqs;
    double *peak_q, *peak_qdd, *peak_V2, *peak_V2dd;
    size_t p;
    const double *Dq, *Da, *Di;
    size_t ldd;
    double *y;
    size_t ldyo;
    double *peak_y;
} gm_cgw_outputs;

/* Run the reduced transient for the coupled description cp (the same
 * struct the exact coupled solver takes; S >= 1) on the rigid-payload LV
 * solution *in, recording *out.  See the top of the file. */
int gm_cgw_run(const gm_tr_coupled *cp, const gm_cgw_input *in,
               const gm_cgw_outputs *out, gm_err *err);

#endif
