/* transient.h — exact transient verification solvers.  method.md §9.
 *
 * Two layers:
 *
 *   1. A general exact integrator for linear time-invariant second-order
 *      systems
 *          M x'' + C x' + K x = B f(t)                      (n DOF, m inputs)
 *      with f piecewise linear between samples t_k = k dt (first-order hold).
 *      State z = {x; x'} (2n), A = [0 I; -M^-1 K  -M^-1 C], Bz = [0; M^-1 B].
 *      The exact one-step map is
 *          z_{k+1} = Phi z_k + Gamma0 f_k + Gamma1 f_{k+1}
 *      with Phi = e^{A dt} and Gamma0, Gamma1 from one matrix exponential of
 *      the (2n+2m) block matrix (Van Loan 1978)
 *          exp( [A dt  Bz dt  0]     [Phi  H0  H1]
 *               [0     0      I]  =  [0    I   I ]
 *               [0     0      0] )   [0    0   I ]
 *      H0 = int_0^dt e^{As} ds Bz,  H1 = int_0^dt e^{A(dt-s)} Bz s/dt ds,
 *      Gamma1 = H1, Gamma0 = H0 - H1.  No step-size error: the only error is
 *      rounding (and the Pade error of the exponential, below 1 ulp of
 *      ||e^A||).  x'' is recovered from the equation of motion at each
 *      sample, x'' = M^-1 (B f - C x' - K x).
 *
 *   2. The coupled modal equations of a new spacecraft (S cantilevered modes)
 *      on the rigid-mass-loaded launch vehicle (L modes of LV + M0), exact
 *      interface coupling, no small-mass approximation [R-2 ... R-5], [R-8],
 *      [R-9] (not ).  Coordinates x = {Q_l (L); q_s (S)}:
 *          [I_L + Psi^T (M_ii - M0) Psi   Psi^T m_is] {Q''}
 *          [m_si Psi                      I_S       ] {q''}
 *        + diag(2 xi_l Omega_l, 2 xi_s omega_s) {Q'; q'}
 *        + diag(Omega_l^2, omega_s^2) {Q; q} = {F_l(t); 0}
 *      Derivation in doc/transient.md.  Interface acceleration R_i'' = Psi Q''.
 *
 * Conventions: column-major arrays with explicit leading dimensions; sizes
 * are size_t; every output array is owned by the caller; inputs are never
 * modified.  Time histories are "rows x nt": sample k of row r is at
 * [r + ld*k].  Working memory (O((n+m)^2) doubles: the exponential's
 * workspace and the discretised matrices) is allocated internally with
 * malloc and freed before return; GMSS_E_NOMEM if it cannot be had.
 * Nothing keeps global state; functions are thread-safe.  BLAS calls may use
 * OpenBLAS threads.
 *
 * Errors (gm_err, status returned):
 *   GMSS_E_ARG      NULL pointer where an array is required, a zero or
 *                   too-small dimension or leading dimension, dt <= 0 or not
 *                   finite, a non-finite entry in M, C, K, B, the forcing or
 *                   the initial state (message names the array, row, column
 *                   or sample), M not symmetric positive definite (message
 *                   gives the failing leading minor), 1 + M_l not positive.
 *   GMSS_E_LIMIT    a size above GM_TR_MAX_N.
 *   GMSS_E_NUMERIC  the Pade denominator is singular or the response became
 *                   non-finite (an unstable or absurdly stiff system).
 *   GMSS_E_NOMEM    allocation failed.
 */
#ifndef GM_TRANSIENT_H
#define GM_TRANSIENT_H

#include <stddef.h>

#include "error.h"

/* Largest number of DOF (n) and of inputs (m) accepted: the block
 * exponential is (2n + 2m)^2 doubles, 2n = 2m = 20000 is 12.8 GB.  */
#define GM_TR_MAX_N 10000

/* M and B enter through M^-1; M must be symmetric to this relative
 * tolerance (|M_ij - M_ji| <= tol * max|M|): a larger asymmetry is an input
 * error, not rounding. */
#define GM_TR_SYM_RTOL 1e-10

/* Number of time samples processed per block: the forcing terms
 * Gamma0 f_k + Gamma1 f_{k+1}, the accelerations and the output
 * combinations of a block are computed by dgemm over this many samples. */
#define GM_TR_BLOCK 256

/* ---------------------------------------------------------------------- */
/* Matrix exponential                                                      */

/* E = e^A for a general n x n matrix A (lda >= n), E n x n (lde >= n), by
 * scaling and squaring with the [13/13] Pade approximant (Higham 2005,
 * "The scaling and squaring method for the matrix exponential revisited",
 * Algorithm 2.3 with m = 13 always), after a diagonal power-of-two
 * balancing Ab = D^-1 A D (LAPACK dgebal, job 'S'; used only when it lowers
 * the 1-norm): s = max(0, ceil(log2(||Ab||_1 / theta_13))),
 * R = q13(Ab/2^s)^-1 p13(Ab/2^s) by LAPACK dgesv, E = D R^(2^s) D^-1.
 * Workspace: 7 n^2 + n doubles allocated internally.
 * Errors: GMSS_E_ARG (NULL, n = 0, lda/lde < n, non-finite entry),
 * GMSS_E_LIMIT (n > 4 GM_TR_MAX_N), GMSS_E_NUMERIC (singular Pade
 * denominator), GMSS_E_NOMEM. */
int gm_tr_expm(size_t n, const double *A, size_t lda, double *E, size_t lde,
               gm_err *err);

/* First-order-hold discretisation of the first-order system
 * z' = A z + Bz u(t), z of size N, u of size m, u linear between samples dt
 * apart (Van Loan's block exponential, see the top of this file):
 *   Phi     N x N (ldphi >= N)   = e^{A dt}
 *   Gamma0  N x m (ldg >= N)     multiplies u_k
 *   Gamma1  N x m (ldg >= N)     multiplies u_{k+1}
 * so that z_{k+1} = Phi z_k + Gamma0 u_k + Gamma1 u_{k+1} exactly.
 * m >= 1.
 * Errors: as gm_tr_expm, plus GMSS_E_ARG for dt <= 0 or non-finite. */
int gm_tr_foh(size_t N, size_t m, const double *A, size_t lda,
              const double *Bz, size_t ldb, double dt, double *Phi,
              size_t ldphi, double *Gamma0, double *Gamma1, size_t ldg,
              gm_err *err);

/* ---------------------------------------------------------------------- */
/* General second-order LTI system                                         */

/* M x'' + C x' + K x = B f(t).  M, C, K are n x n with leading dimension
 * ldm (M symmetric positive definite; C and K general, need not be
 * symmetric); B is n x m (m >= 1) with leading dimension ldb.  C = NULL
 * means no damping; B = NULL means B = I (then m must equal n). */
typedef struct gm_tr_system {
    size_t n, m;
    const double *M, *C, *K;
    size_t ldm;
    const double *B;
    size_t ldb;
} gm_tr_system;

/* What to record.  Every pointer may be NULL to skip that output; all arrays
 * are caller-owned.  Peaks are max over the samples k = 0..nt-1 of the
 * absolute value (the initial state counts as sample 0).
 *
 *   peak_x, peak_v, peak_a   [n]  peaks of |x_j|, |x'_j|, |x''_j|
 *   peak_k_x                 [n]  (optional) sample index of peak_x
 *
 *   Output combinations y = Cx x + Cv x' + Ca x'' (p rows; Cx, Cv, Ca are
 *   p x n with leading dimension ldc, any of them NULL = zero):
 *   p, Cx, Cv, Ca, ldc
 *   peak_y                   [p]  peaks of |y_r|
 *   peak_k_y                 [p]  (optional) sample index of peak_y
 *   nh, hist_rows            histories of the outputs y_{hist_rows[h]},
 *                            h = 0..nh-1 (each < p)
 *   hist, ldh                nh x nt (ldh >= nh): y_{hist_rows[h]}(t_k) at
 *                            hist[h + ldh*k]
 */
typedef struct gm_tr_outputs {
    double *peak_x, *peak_v, *peak_a;
    size_t *peak_k_x;
    size_t p;
    const double *Cx, *Cv, *Ca;
    size_t ldc;
    double *peak_y;
    size_t *peak_k_y;
    size_t nh;
    const size_t *hist_rows;
    double *hist;
    size_t ldh;
} gm_tr_outputs;

/* Integrate sys exactly for nt >= 1 samples of the forcing F (m x nt,
 * ldf >= m: f_j(t_k) at F[j + ldf*k]), piecewise linear between samples,
 * from the initial state x0, v0 ([n] each; NULL = rest), recording *out.
 *
 * Method (GM_TR_AUTO: this is the GM_TR_DENSE path, used when the
 * modal path of gm_tr_lti2_run_ex is not applicable): gm_tr_foh on the
 * state-space form; then the time loop runs in
 * blocks of GM_TR_BLOCK samples: for a block, the forcing terms
 * Gamma0 f_k + Gamma1 f_{k+1} of all its steps are two dgemm calls, the
 * recursion z_{k+1} = Phi z_k + g_k is one dgemv per step (sequential in k;
 * it dominates: 4 n^2 multiply-adds per step), and the accelerations
 * [-M^-1 K, -M^-1 C] z + M^-1 B f and the outputs y = Dz z + Df f of the
 * whole block are one dgemm each.  Memory: O(n^2 + n m + p n) plus
 * (2n + n + p) GM_TR_BLOCK doubles, independent of nt.
 * Errors: see the top of the file. */
int gm_tr_lti2_run(const gm_tr_system *sys, double dt, size_t nt,
                   const double *F, size_t ldf, const double *x0,
                   const double *v0, const gm_tr_outputs *out, gm_err *err);

/* Which exact integrator gm_tr_lti2_run_ex / gm_tr_coupled_run_ex use.
 *
 *   GM_TR_DENSE  the dense Van Loan recursion above (O(n^2) memory traffic
 *                per step; always applicable).
 *   GM_TR_MODAL  the diagonalised recursion (doc/transient.md §1b):
 *                coordinates j whose rows and columns of K and C are exactly
 *                zero (rigid-body modal coordinates) are split off as exact
 *                double integrators a'' = (M_rr^-1 B_r) f after an
 *                M-orthogonal change of the other coordinates; the remaining
 *                first-order state matrix is balanced (dgebal 'S'),
 *                diagonalised (dgeev) and each (complex) mode eta_j' =
 *                lambda_j eta_j + u_j(t) advances by its own scalar FOH map
 *                eta_{k+1} = e^{lambda dt} eta_k + g0_j u_k + g1_j u_{k+1}
 *                (O(n) per step).  The forcing projection and every output
 *                (x, x', y, and x'' = T_v w' from the modal rates w') are
 *                dgemm over blocks of GM_TR_BLOCK samples.  Not applicable (GMSS_E_NUMERIC when forced) when
 *                dgeev fails or the eigenvector matrix has a reciprocal
 *                1-norm condition number (dgetrf + dgecon) below
 *                GM_TR_EIG_RCOND_MIN: a defective or nearly defective
 *                system (critical damping, a repeated root with one
 *                eigenvector, a rigid-body mode not on a coordinate).
 *   GM_TR_AUTO   GM_TR_MODAL when applicable, else GM_TR_DENSE.
 *   GM_TR_MODAL64  GM_TR_MODAL with every output product in double
 *                precision.  (Issue 20: GM_TR_MODAL and GM_TR_AUTO form the
 *                peaks of x, x'' and y, when no history of y is asked for,
 *                in single precision screened by a rigorous error bound
 *                and recompute in double the samples that can hold a peak,
 *                core/peakscreen.h: the same double-precision peaks up to
 *                the rounding of the summation order; only when the state
 *                has 2n >= GM_TR_SCREEN_MIN_N2 rows, below which the
 *                screen's per-value work costs more than it saves.)
 *   GM_TR_MODAL32  GM_TR_MODAL with the screen at every size (tests).
 * gm_tr_lti2_run and gm_tr_coupled_run use GM_TR_AUTO. */
typedef enum gm_tr_method {
    GM_TR_AUTO = 0,
    GM_TR_DENSE = 1,
    GM_TR_MODAL = 2,
    GM_TR_MODAL64 = 3,
    GM_TR_MODAL32 = 4
} gm_tr_method;

/* Smallest state size 2n at which GM_TR_AUTO / GM_TR_MODAL screen the
 * output peaks in single precision (bench_transient, session 12: at
 * 2n = 400 the screen was 16 % slower than double, at 2n = 2000 faster).
 * Session 13: at every size GM_TR_AUTO / GM_TR_MODAL first skip the rows
 * of a block whose double-precision bound stays below their peak so far
 * (core/peakscreen.h, row skip); below this size the rows left are formed
 * in double, from it on through the single-precision screen.
 * GM_TR_MODAL64 forms every row of every block in double (no skip). */
#define GM_TR_SCREEN_MIN_N2 1000

/* Below this reciprocal condition number of the (balanced, unit-column)
 * eigenvector matrix the modal path is refused: its rounding error grows
 * like eps / rcond, so 1e-6 keeps it near 1e-10 relative. */
#define GM_TR_EIG_RCOND_MIN 1e-6

/* What a run did (filled when the pointer is not NULL). */
typedef struct gm_tr_info {
    gm_tr_method method; /* GM_TR_DENSE or GM_TR_MODAL: the path taken */
    double rcond;        /* eigenvector matrix reciprocal condition (1-norm
                            estimate); 0 if not computed, 1 if no elastic
                            coordinate */
    size_t nrigid;       /* coordinates split off as double integrators */
    char why_dense[160]; /* GM_TR_AUTO fell back: the reason, else "" */
    /* modal path, screened outputs (core/peakscreen.h): values recomputed
     * in double, and blocks of output rows formed by dgemm instead */
    size_t n_recomputed, n_fallback;
    size_t n_skipped; /* rows x blocks not formed: their bound stayed below
                         the peak (peakscreen.h, row skip) */
} gm_tr_info;

/* gm_tr_lti2_run with a choice of integrator (see gm_tr_method) and an
 * optional report *info.  Same arguments, outputs and errors; plus
 * GMSS_E_NUMERIC when GM_TR_MODAL is forced and not applicable.
 * Memory, modal path: O(n^2 + n m + p n) (the transformation, the output
 * maps composed with it) plus (2n + 2n + 2n + n + p) GM_TR_BLOCK doubles. */
int gm_tr_lti2_run_ex(const gm_tr_system *sys, double dt, size_t nt,
                      const double *F, size_t ldf, const double *x0,
                      const double *v0, const gm_tr_outputs *out,
                      gm_tr_method method, gm_tr_info *info, gm_err *err);

/* ---------------------------------------------------------------------- */
/* Coupled spacecraft / launch-vehicle modal equations                     */

/* Inputs (unit modal mass in both substructures):
 *   S, omega_s [S] (rad/s, > 0), xi_s [S]      new spacecraft's cantilevered
 *                                              modes
 *   ni (1..GM_PAIR_MAX_NI = 36)                interface DOFs (pair.h)
 *   m_si  S x ni (ldmsi >= S)                  participation factors
 *                                              phi_s^T M phi_R
 *   M_ii  ni x ni (ld ni)                      spacecraft rigid mass about i
 *   L, Omega_l [L] (rad/s, >= 0), xi_l [L]     modes of the LV loaded by M0
 *   Psi   ni x L (ldpsi >= ni)                 their interface shapes
 *   M0    ni x ni (ld ni), NULL = 0            the rigid mass in those modes
 * S = 0 is allowed (the LV + M0 alone, plus the spacecraft's rigid mass
 * M_ii - M0 at the interface). */
typedef struct gm_tr_coupled {
    size_t S, L, ni;
    const double *omega_s, *xi_s;
    const double *m_si;
    size_t ldmsi;
    const double *M_ii;
    const double *Omega_l, *xi_l;
    const double *Psi;
    size_t ldpsi;
    const double *M0;
    int start;   /* initial state (issue 15): GM_TR_START_REST (0, the
                    default of a zeroed struct) or GM_TR_START_STATIC: the
                    quasi-static equilibrium under the first forcing sample
                    F(:, 0) (gm_tr_coupled_static) */
    /* Multi-point interface (issue 17; NULL = 0, the determinate case):
     * K_bb ni x ni the spacecraft's Craig-Bampton boundary stiffness
     * K_ii + K_io phi_R, K0 ni x ni the boundary stiffness already in the
     * LV modes (recover_modes_ex's K0).  K_QQ gains
     * Psi^T (K_bb - K0) Psi, its rows and columns of rigid-body LV modes
     * (Omega_l = 0) exactly 0 (a boundary stiffness does not resist a
     * rigid motion).  gm_cgw_run refuses them. */
    const double *K_bb;
    const double *K0;
} gm_tr_coupled;

/* gm_tr_coupled.start */
enum { GM_TR_START_REST = 0, GM_TR_START_STATIC = 1 };

/* Assemble the coupled matrices of the equations at the top of this file
 * in coordinates x = {Q_l; q_s} (N = L + S): M, C, K are N x N (ld >= N),
 * B is N x L (ldb >= N) = [I_L; 0].  Any of C, K, B may be NULL to skip.
 * Errors: GMSS_E_ARG for bad sizes, non-finite or negative frequencies,
 * xi < 0, a non-symmetric M_ii or M0. */
int gm_tr_coupled_build(const gm_tr_coupled *cp, double *M, double *C,
                        double *K, size_t ld, double *B, size_t ldb,
                        gm_err *err);

/* Quasi-static equilibrium of sys under the constant forcing f0 [m]
 * (issue 15: an event that starts from a steady load).  The coordinates J
 * whose rows and columns of K and C are exactly zero (rigid-body modal
 * coordinates) take the steady acceleration, the others a constant
 * deflection:
 *   M_JJ a_J = B_J f0,   K_FF x_F = B_F f0 - M_FJ a_J,
 *   x_J = 0, x' = 0, x''_F = 0
 * (the pseudo-static solution: every elastic coordinate in equilibrium with
 * the load and the inertia of the steady acceleration).  x0, a0 [n]
 * (a0 may be NULL).  Errors: GMSS_E_ARG (as gm_tr_lti2_run), GMSS_E_NUMERIC
 * (M_JJ or K_FF singular: no static equilibrium, e.g. a rigid-body mode not
 * on a coordinate), GMSS_E_NOMEM. */
int gm_tr_static_state(const gm_tr_system *sys, const double *f0,
                       double *x0, double *a0, gm_err *err);

/* The quasi-static state of the coupled system (gm_tr_coupled_build's
 * matrices) under the LV modal forcing F0 [L]: x0 = {Q; q}, a0 = {Q''; q''}
 * ([L + S] each, a0 may be NULL).  The spacecraft's static coordinates are
 * q_s = -m_si R''_i / omega_s^2 with R''_i = Psi Q'' the steady interface
 * acceleration.  Errors: as gm_tr_coupled_build and gm_tr_static_state. */
int gm_tr_coupled_static(const gm_tr_coupled *cp, const double *F0,
                         double *x0, double *a0, gm_err *err);

/* Exact transient of the coupled system forced by the LV modal forcing
 * F_l(t) (F: L x nt, ldf >= L), from rest or (cp->start) from the
 * quasi-static equilibrium under F(:, 0).  Records (each may be NULL):
 *   peak_Q  [L]   peaks of |Q_l|      peak_q [S]  peaks of |q_s|
 *   peak_Qdd [L]  peaks of |Q_l''|    peak_qdd [S] peaks of |q_s''|
 *   peak_Ri [ni]  peaks of the interface accelerations |(Psi Q'')_i|
 * and the caller's outputs *phys (may be NULL) in the coupled coordinates
 * x = {Q; q}: its Cx, Cv, Ca are p x (L+S) maps (e.g. member loads
 * LTM_s q_s: Cx = [0, C_ab phi_bs]; absolute accelerations
 * phi_R Psi Q'' + phi_s q'': Ca = [phi_R Psi, phi_s]); phys->peak_x/v/a
 * (length L+S) are honoured too.
 * Errors: as gm_tr_coupled_build and gm_tr_lti2_run (the coupled mass
 * matrix not positive definite means M_ii - M0 or the m_si are
 * inconsistent: reported as GMSS_E_ARG). */
int gm_tr_coupled_run(const gm_tr_coupled *cp, double dt, size_t nt,
                      const double *F, size_t ldf, double *peak_Q,
                      double *peak_q, double *peak_Qdd, double *peak_qdd,
                      double *peak_Ri, const gm_tr_outputs *phys,
                      gm_err *err);

/* gm_tr_coupled_run with a choice of integrator and an optional report
 * (see gm_tr_lti2_run_ex).  The LV rigid-body modes (Omega_l = 0) are
 * exactly the coordinates the modal path splits off.  The modal path forms
 * only the rows of x = {Q; q} and x'' whose peaks are asked for (a NULL
 * peak_Q / peak_q / peak_Qdd / peak_qdd skips its rows unless phys asks
 * for peak_x, peak_k_x or peak_a of all coordinates). */
int gm_tr_coupled_run_ex(const gm_tr_coupled *cp, double dt, size_t nt,
                         const double *F, size_t ldf, double *peak_Q,
                         double *peak_q, double *peak_Qdd, double *peak_qdd,
                         double *peak_Ri, const gm_tr_outputs *phys,
                         gm_tr_method method, gm_tr_info *info, gm_err *err);

/* Issue 16: the interface force as an output of the coupled run.  The
 * force the launch vehicle exerts on the spacecraft at the interface (n_i
 * components in the interface frame; the spacecraft exerts its negative
 * on the LV) is Newton's law for the spacecraft,
 *     F_i(t) = M_ii Rdd_i(t) + sum_s m_is qdd_s(t),   Rdd_i = Psi Q''
 * ([R-4]; doc/bounds.md "Interface force"), linear in the accelerations
 * of the coupled coordinates x = {Q; q}: rows r0 .. r0 + ni - 1 of the
 * output map Ca (p x (L + S), ldc >= r0 + ni) are set to
 *     Ca(r0 + a, l)     = (M_ii Psi)_{a l}
 *     Ca(r0 + a, L + s) = m_si(s, a)
 * (every other entry of those rows is left alone: the caller zeroes Ca).
 * Errors: GMSS_E_ARG (NULL, ldc too small, bad sizes). */
int gm_tr_interface_force_map(const gm_tr_coupled *cp, double *Ca,
                              size_t ldc, size_t r0, gm_err *err);

#endif
