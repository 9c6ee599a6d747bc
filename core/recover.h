/* recover.h — Appendix C: recover the rigid-mass-loaded launch vehicle modes
 * from the composite (LV + elastic dummy spacecraft) modes.  method.md §2.
 *
 * Inputs (unit modal mass everywhere, column-major arrays):
 *   phi_ic   n_i x C    composite mode shapes at the interface DOFs
 *   omega_c  [C]        composite circular frequencies, rad/s (0 for the
 *                       rigid-body modes)
 *   omega_d  [S_d]      the dummy's cantilevered frequencies, rad/s (> 0)
 *   m_di     S_d x n_i  the dummy's participation factors phi_d^T M phi_R
 *   M_iid    n_i x n_i  the dummy's rigid mass about the interface
 *   M0       n_i x n_i  the rigid mass the recovered LV modes carry; NULL = 0
 *
 * The pencil (N = C + S_d coordinates q' = {q'_c; q'_d}) [C-9], [C-10]:
 *   Mt = [ I_C - phi_ci (M_iid - M0) phi_ic    -phi_ci m_id ]
 *        [ -m_di phi_ic                         -I_Sd        ]
 *   Kt = diag(omega_c^2, -omega_d^2)
 * and, for a multi-point interface with the boundary stiffnesses K_bbd,
 * K0 of gm_recover_input (issue 17),
 *   Kt_cc = diag(omega_c^2) - phi_ci (K_bbd - K0) phi_ic
 * (not diagonal then: gm_recovery.Kt_full).  The anti-resonances zeta_d
 * and the truncation estimates of steps 3 and 4 use the composite
 * receptance without that term (exact again when K_bbd = K0 = 0);
 * doc/recovery.md, "Multi-point interfaces".
 * is symmetric and indefinite; all N roots come from LAPACK dggev and are
 * classified (recover_modes; doc/recovery.md "Roots and their
 * classification" says why, with the campaign that checks it):
 *   1. negative-type units: every complex pair (dggev alphai != 0), every
 *      null-mass twin (two real roots with |g| < GM_RECOVER_G_TOL beside the
 *      same dummy frequency) and every other real root with g < 0.  The
 *      pencil's Mt has exactly S_d negative eigenvalues, so there are S_d
 *      units, one per dummy mode; any other count refuses the recovery.
 *      Infinite roots (beta = 0) are an error: Mt is singular;
 *   2. each unit goes to the dummy mode it is most attached to (attachment
 *      a_d = |v_d|^2 / |v^T Mt v|, = |d lambda / d omega_d^2|), greedily,
 *      largest first, one unit per dummy mode;
 *   3. a lone g < 0 root's partner is the g > 0 real root nearest (in
 *      lambda) to its dummy mode's anti-resonance zeta_d: the zero near
 *      omega_d^2 of m_d H_c(lambda) m_d^T, H_c = sum_c phi_ic phi_ci /
 *      (omega_c^2 - lambda) the kept composite modes' interface receptance
 *      (= omega_d^2 when no composite mode is missing).  The runner-up must
 *      be GM_RECOVER_MARGIN times farther, else the pair is ambiguous;
 *   4. the rest are the LV modes (L = C - S_d).  Each gets a truncation
 *      error estimate trunc_est (relative frequency): the first-order shift
 *      lambda^2 f^T R f / (2 lambda g), f = (M_iid - M0) u + m_id v_d, from
 *      the composite's missing residual flexibility R, fitted to the
 *      dummy's anti-resonances: (H_c(omega_d^2) + R) m_d^T = 0 for every
 *      dummy mode below half the top composite frequency (exact with every
 *      composite mode kept), the directions no such m_d spans from the
 *      composite modes above half the top frequency;
 *   5. GMSS_E_NUMERIC with the root table (message and out->root) names
 *      every root below f_trust = (top composite frequency) / 3 that is an
 *      ambiguous partner, an LV root with trunc_est > GM_RECOVER_TRUNC_TOL,
 *      or a complex pair farther than GM_RECOVER_CX_RTOL from its dummy
 *      frequency (an LV root that truncation made complex).
 *
 * Ownership: a gm_recovery owns every array in it (malloc'd); recover_free()
 * releases them.  Nothing here keeps global state; inputs are never
 * modified.  Time histories are column-major "n x nt": sample k of
 * coordinate j is at [j + n*k].
 */
#ifndef GM_RECOVER_H
#define GM_RECOVER_H

#include "error.h"

/* |g| below this (g = v^T Mt v, ||v||_2 = 1) marks a null-mass spurious
 * root.  Mt is dimensionless (unit modal masses), so g is an absolute
 * number: an LV root has g = 1/||v||^2 with v Mt-normalised.  In the checked
 * model of method.md §11 the smallest LV g is 7e-3 (an LV mode at 176.9 Hz
 * beside a dummy root at 177.6 Hz) and the largest null-mass |g| of the
 * dummy's repeated roots is 1.3e-6 (all composite modes kept); 1e-4 sits
 * about two decades from both. */
#define GM_RECOVER_G_TOL 1e-4

/* Step 3 of the classification: the partner of a g < 0 root must be this
 * many times nearer (in lambda) to the anti-resonance zeta_d than the next
 * g > 0 root, else the pair is ambiguous.  The truncation campaign
 * (tests/test_recover.c) has no wrong acceptance with it. */
#define GM_RECOVER_MARGIN 2.0

/* Largest truncation error estimate (relative frequency) of an accepted LV
 * root below f_trust: half the 2 % the campaign requires, because the
 * estimate is first order (measured: within a factor 1.5 of the real error
 * where it is below 2 %). */
#define GM_RECOVER_TRUNC_TOL 0.01

/* Roots below this fraction of the top composite frequency must be right
 * (issue 15: the band where a truncated delivery is meant to be used). */
#define GM_RECOVER_TRUST_FRAC (1.0 / 3.0)

/* A spurious complex pair sits beside its dummy frequency: 0.05 .. 3.1 %
 * away in the campaign and the method.md §11 model; LV roots that
 * truncation made complex were 11 .. 55 % away.  Below f_trust a complex
 * pair farther than this (relative) from its dummy mode refuses. */
#define GM_RECOVER_CX_RTOL 0.10

/* ... and that check covers the complex pairs below the top composite
 * frequency and the real spurious roots below this fraction of it, not
 * only those below f_trust: an LV root lost
 * below f_trust (complex, or taken as spurious) is replaced by one from
 * above it, so the lost root itself is the evidence (campaign: complex
 * pairs at 3.93 Hz, 15 % from a 4.62 Hz dummy, top composite 13 Hz). */
#define GM_RECOVER_SPUR_FRAC 0.5

/* Reciprocal condition number of Mt (1-norm, LU) below which Mt is called
 * singular (GMSS_E_NUMERIC naming rcond).  1e3 x DBL_EPSILON.  Above it the
 * finite roots lose digits like DBL_EPSILON / rcond: measured on two hand
 * models driven to a singular Mt (tests/test_recover.c, robustness), the
 * recovered lambda is within max(1e-12, 1e-15 / rcond) of the direct one
 * (2.3e-6 at rcond 2.7e-11), or the |g| classification fails with the
 * root table and rcond in the message.  A limit of 1e-9 was tried and
 * reverted: fine planar stick pencils (N = 600, 1200) have rcond 5e-10 and
 * 6e-12 and recover correctly. */
#define GM_RECOVER_RCOND_MIN 2.2e-13

/* Rigid-body threshold (method.md §4): a frequency below 0.01 Hz is a
 * rigid-body mode (omega below this in rad/s). */
#define GM_RECOVER_RIGID_OMEGA (2 * 3.14159265358979323846 * 0.01)

/* An approximate solution whose peak |Qdd_l| differs from the forcing route
 * by more than this fraction is reported as a warning (method.md §2). */
#define GM_RECOVER_APPROX_WARN 0.10

/* Largest pencil recover_modes accepts (dense N^2 matrices, O(N^3) QZ). */
#define GM_RECOVER_MAX_N 20000

typedef struct gm_recover_input {
    int ni, C, Sd;
    const double *phi_ic;   /* ni x C */
    const double *omega_c;  /* [C] rad/s */
    const double *omega_d;  /* [Sd] rad/s */
    const double *m_di;     /* Sd x ni */
    const double *M_iid;    /* ni x ni */
    const double *M0;       /* ni x ni, or NULL for 0 */
} gm_recover_input;

/* Multi-point interfaces (issue 17; recover_modes_ex; NULL or both NULL
 * = 0, the statically determinate case of the paper, where they vanish):
 *   K_bbd  ni x ni the dummy's boundary stiffness, the Craig-Bampton
 *          reduction K_ii + K_io phi_R (phi_R = -K_oo^-1 K_oi) of its
 *          K to the interface DOFs.  Zero when phi_R are rigid-body
 *          motions (n_i <= 6, determinate); for a redundant interface
 *          (n_i > 6, several grids) the dummy stiffens the interface
 *          by it and the recovery must remove it like M_ii,d;
 *   K0     ni x ni the boundary stiffness the recovered LV modes
 *          carry (the new spacecraft's K_bb with M0 = its M_ii: the LV
 *          loaded by the spacecraft's static condensation). */
typedef struct gm_recover_boundary {
    const double *K_bbd;
    const double *K0;
} gm_recover_boundary;

/* root classes */
enum {
    GM_ROOT_LV = 0,        /* a recovered LV mode */
    GM_ROOT_COMPLEX = 1,   /* spurious: complex-conjugate pair */
    GM_ROOT_NULLMASS = 2,  /* spurious: |g| < GM_RECOVER_G_TOL */
    GM_ROOT_PAIRED = 3     /* spurious: g < 0 root or its g > 0 partner */
};

typedef struct gm_root {
    double lambda_re, lambda_im; /* root of Kt v = lambda Mt v */
    double freq_hz;       /* sqrt(|lambda|)/2pi (real part of sqrt for
                             complex), for reading the table */
    double g;             /* v^T Mt v, ||v||_2 = 1 (v^H Mt v if complex) */
    int cls;              /* GM_ROOT_* */
    int partner;          /* root index of the pair partner, -1 if none */
    int lv_index;         /* 0..L-1 for LV roots, -1 otherwise */
    int nearest_d;        /* index of the nearest omega_d, -1 if S_d = 0 */
    double nearest_d_hz;  /* that dummy frequency in Hz */
    char reason[48];      /* short text: "complex pair", "|g| < tol", ... */
    /* evidence of the classification (method.md §2 correction, issue 15) */
    int dummy;            /* dummy mode the root is attached to as spurious,
                             -1 for LV roots */
    double attach;        /* largest |v_d|^2 / |v^T Mt v| over dummy modes
                             (|d lambda / d omega_d^2|): 1 for a pure
                             negative-dummy root, small for an LV root */
    int attach_d;         /* the dummy mode of that largest attachment */
    double zeta_hz;       /* anti-resonance of that dummy mode (Hz; inf if
                             none), equal to its frequency when no
                             composite mode is missing */
    double margin;        /* g > 0 partner: runner-up / chosen distance to
                             zeta (>= GM_RECOVER_MARGIN or ambiguous);
                             NAN otherwise */
    double trunc_est;     /* LV roots: estimated truncation error, relative
                             frequency (step 4); NAN otherwise */
    int trusted;          /* 1 if below f_trust (must be right or refused) */
    int problem;          /* 1 if this root refused the recovery */
} gm_root;

/* damping rules for the recovered modes */
enum { GM_DAMP_NONE = 0, GM_DAMP_TABLE = 1, GM_DAMP_ENERGY = 2 };

typedef struct gm_recovery {
    int ni, C, Sd, N;     /* N = C + Sd */
    int L;                /* number of LV modes (C - Sd on success) */
    double *Omega;        /* [L] rad/s ascending (0 for rigid-body) */
    double *V;            /* N x L, v^T Mt v = 1 */
    double *Psi;          /* ni x L interface shapes phi_ic V_c [C-11] */
    double *xi;           /* [L] damping of recovered modes, set by
                             recover_damping_*; NULL before */
    int damping_rule;     /* GM_DAMP_* used for xi */
    double ortho_mass;    /* max |V^T Mt V - I| (all entries) */
    double ortho_stiff;   /* max off-diagonal |V^T Kt V| / max(Omega^2) */
    int nroot;            /* N */
    gm_root *root;        /* [N] in dggev order sorted by Re(lambda) */
    /* the pencil and copies of the inputs the transient routes need */
    double *Mt, *Kt;      /* N x N */
    double *phi_ic, *omega_c, *omega_d, *m_di, *M_iid, *M0; /* copies */
    double *K_bbd, *K0;   /* copies, NULL when not given */
    int Kt_full;          /* 1: Kt has the K_bbd - K0 block (not diagonal) */
    double rcond_Mt;      /* reciprocal 1-norm condition estimate of Mt
                             (LU, dgecon); set whenever Mt was built */
    double f_trust_hz;    /* GM_RECOVER_TRUST_FRAC x top composite Hz */
    double trunc_est_max; /* largest trunc_est of the LV roots below
                             f_trust */
    int n_untrusted_flag; /* LV roots above f_trust with trunc_est above
                             GM_RECOVER_TRUNC_TOL (reported, not refused) */
} gm_recovery;

/* Build Mt and Kt (caller-allocated N x N each, N = C + Sd) exactly as
 * [C-9], [C-10] / method.md §2.  Errors: GMSS_E_ARG (dimensions < 0, ni not
 * 1..GM_PAIR_MAX_NI, NULL arrays, non-finite entries, negative omega, M_iid
 * or M0 not symmetric). */
int recover_pencil_build(const gm_recover_input *in, double *Mt, double *Kt,
                         gm_err *e);
/* ... with the boundary stiffnesses (bd may be NULL). */
int recover_pencil_build_ex(const gm_recover_input *in,
                            const gm_recover_boundary *bd, double *Mt,
                            double *Kt, gm_err *e);

/* Build, solve (dggev), classify, normalise, and fill `out` (see the file
 * comment).  On GMSS_E_NUMERIC from classification, out->root/out->nroot
 * still hold the full root table (L = 0, no modes) so the caller can print
 * it; call recover_free() in every case.  Other errors: GMSS_E_ARG (as
 * recover_pencil_build, or Sd > C), GMSS_E_LIMIT (N above
 * GM_RECOVER_MAX_N), GMSS_E_NUMERIC (Mt singular, dggev failure, an LV
 * root with negative lambda below -GM_RECOVER_RIGID_OMEGA^2),
 * GMSS_E_NOMEM. */
int recover_modes(const gm_recover_input *in, gm_recovery *out, gm_err *e);

/* recover_modes with the boundary stiffnesses of a multi-point interface
 * (bd may be NULL: recover_modes).  Same outputs and errors, plus
 * GMSS_E_ARG for a non-finite or non-symmetric K_bbd / K0. */
int recover_modes_ex(const gm_recover_input *in,
                     const gm_recover_boundary *bd, gm_recovery *out,
                     gm_err *e);

/* Release every array of r and zero it (r may be NULL). */
void recover_free(gm_recovery *r);

/* Text of the root table into buf (always NUL-terminated, truncated to n):
 * one line per root: index, lambda re/im, f Hz, g, class, reason, nearest
 * dummy frequency.  Returns the length the full table needs (like
 * snprintf). */
size_t recover_root_table(const gm_recovery *r, char *buf, size_t n);

/* Anti-resonance zeta_d (rad/s)^2 of dummy mode d: the zero of
 * h(lambda) = sum_c (m_d phi_ic)^2 / (omega_c^2 - lambda) between the poles
 * around omega_d^2 (INFINITY if h has none there, omega_d^2 if m_d phi_ic
 * vanishes for every kept mode).  Exposed for the tests. */
double recover_zeta(const gm_recover_input *in, int d);

/* Name of a class ("LV", "complex", "null-mass", "paired"). */
const char *recover_class_name(int cls);

/* Damping of the recovered modes from a table of critical damping ratios
 * xi_tab at ntab >= 1 frequencies f_hz (strictly increasing), linear in f,
 * constant beyond the ends, evaluated at Omega_l.  Sets r->xi and
 * r->damping_rule = GM_DAMP_TABLE.  Errors: GMSS_E_ARG, GMSS_E_NOMEM. */
int recover_damping_table(gm_recovery *r, int ntab, const double *f_hz,
                          const double *xi_tab, gm_err *e);

/* Energy-weighted map (method.md §2) from composite damping xi_c [C]:
 *   xi_l = sum_c V_cl^2 xi_c omega_c / (Omega_l sum_c V_cl^2);
 * rigid-body recovered modes (Omega_l < GM_RECOVER_RIGID_OMEGA) get 0.
 * Sets r->xi, r->damping_rule = GM_DAMP_ENERGY.  Errors as above. */
int recover_damping_energy(gm_recovery *r, const double *xi_c, gm_err *e);

/* Forcing transform: F_l = V_L,c^T F_c for nt samples
 * (F_c C x nt in, F_l L x nt out, caller-allocated). */
void recover_forcing(const gm_recovery *r, int nt, const double *F_c,
                     double *F_l);

/* Exact (ramp-invariant, first-order-hold) response of one mode
 *   qdd + 2 xi omega qd + omega^2 q = f(t),  f piecewise linear between
 * the nt samples f[0..nt-1] at step dt, from the initial state (q0, qd0).
 * Any of q, qd, qdd (each [nt], caller-allocated) may be NULL.  omega >= 0
 * (omega = 0 integrates twice exactly), xi >= 0.  Errors: GMSS_E_ARG. */
int recover_sdof_ramp(double omega, double xi, double dt, int nt,
                      const double *f, double q0, double qd0, double *q,
                      double *qd, double *qdd, gm_err *e);

/* Composite modal forcing [C-1]:
 *   F_c = qdd_c + 2 xi_c omega_c qd_c + omega_c^2 q_c
 * (rigid rows: F_c = qdd_c).  qd_c and q_c (C x nt) may be NULL: they are
 * then the exact integrals from rest of piecewise-linear qdd_c
 *   qd_{n+1} = qd_n + dt (a_n + a_{n+1})/2,
 *   q_{n+1}  = q_n + dt qd_n + dt^2 (2 a_n + a_{n+1})/6
 * and a notice that a non-rest initial state must be supplied goes to log
 * (may be NULL).  Passing only one of qd_c / q_c is GMSS_E_ARG.  F_c is
 * C x nt, caller-allocated.  Errors: GMSS_E_ARG (sizes, dt <= 0, NaN). */
int recover_composite_forcing(int C, int nt, double dt, const double *omega_c,
                              const double *xi_c, const double *qdd_c,
                              const double *qd_c, const double *q_c,
                              double *F_c, const gm_log *log, gm_err *e);

/* Forcing route (method.md §2 default): F_l = V_L^T {F_c; 0}, then each
 * recovered mode integrated exactly from rest with r->xi; Qdd (L x nt,
 * caller-allocated) receives the modal accelerations Qdd_l.
 * Errors: GMSS_E_ARG (r->xi not set, sizes), GMSS_E_NOMEM. */
int recover_accel_forcing(const gm_recovery *r, int nt, double dt,
                          const double *F_c, double *Qdd, gm_err *e);

/* Exact pencil transient [C-14], a cross-check of the forcing route:
 *   Mt q'' + Ct q' + Kt q = {F_c; 0},  Ct = Mt V_L diag(2 xi_l Omega_l)
 * V_L^T Mt (damps the LV modes only), integrated from rest in the pencil's
 * own coordinates by the average-acceleration Newmark scheme (second order:
 * relative error about (Omega dt)^2/12), then Qdd = V_L^T Mt q''.
 * Errors: GMSS_E_ARG, GMSS_E_NUMERIC (singular step matrix), GMSS_E_NOMEM. */
int recover_accel_pencil(const gm_recovery *r, int nt, double dt,
                         const double *F_c, double *Qdd, gm_err *e);

/* Approximate solution 1 [C-18 .. C-20]: dummy SDOFs (damping xi_d [Sd])
 *   qdd'_d + 2 xi_d omega_d qd'_d + omega_d^2 q'_d = -m_di phi_ic qdd_c
 * integrated exactly from rest, then Qdd = V_L^T {qdd_c; -qdd'_d -
 * m_di phi_ic qdd_c}.  qdd_c C x nt; Qdd L x nt.  Errors: GMSS_E_ARG,
 * GMSS_E_NOMEM. */
int recover_accel_approx1(const gm_recovery *r, const double *xi_d, int nt,
                          double dt, const double *qdd_c, double *Qdd,
                          gm_err *e);

/* Approximate solution 2 [C-21 .. C-24]: qdd'_cE = qdd_cE for elastic
 * composite modes; rigid-body composite rows (omega_c <
 * GM_RECOVER_RIGID_OMEGA) from
 *   (I - phi_cRi dM phi_icR) qdd'_cR = qdd_cR + phi_cRi m_id qdd'_d
 *                                      + phi_cRi dM phi_icE qdd_cE,
 * dM = M_iid - M0, qdd'_d from [C-19] as in solution 1, then
 * Qdd = V_L^T Mt qdd'.  Errors: as solution 1, GMSS_E_NUMERIC (singular
 * rigid block). */
int recover_accel_approx2(const gm_recovery *r, const double *xi_d, int nt,
                          double dt, const double *qdd_c, double *Qdd,
                          gm_err *e);

/* Per-mode peak difference of an approximate route from the reference
 * (forcing) route: diff[l] = |max_t |A_l| - max_t |R_l|| / max_t |R_l|
 * (0 when both are 0).  Logs a GMSS_LOG_WARNING naming every mode above
 * GM_RECOVER_APPROX_WARN.  Returns the largest diff. */
double recover_accel_compare(int L, int nt, const double *Qdd_approx,
                             const double *Qdd_ref, double *diff,
                             const gm_log *log, const char *route);

/* ---- initial state of an event (issue 15) -------------------------------
 *
 * Real events begin from a loaded state (engine cut-off: steady thrust, a
 * steady rigid-body acceleration, the elastic modes at their static
 * deflection).  The composite state at t = 0 (q_c, qd_c, qdd_c of every
 * composite mode) is classified, against the scale of the history itself,
 * into
 *   GM_START_REST    elastic q_c(0) = qd_c(0) = 0: the structure at rest;
 *                    a non-zero qdd_c(0) is a load applied suddenly at 0;
 *   GM_START_STATIC  elastic qd_c(0) = qdd_c(0) = 0 with an initial load
 *                    (a rigid-body acceleration or an elastic deflection):
 *                    the quasi-static equilibrium of a steady load;
 *   GM_START_MOVING  anything else (elastic velocities, or a deflection
 *                    not in equilibrium): no recovered initial state
 *                    follows from it, the run refuses it;
 *   GM_START_UNKNOWN only qdd_c is known and qdd_c(0) is not zero: rest
 *                    under a sudden load and a loaded state cannot be
 *                    told apart, the initial state must be delivered.
 * Rigid-body composite modes (omega_c < GM_RECOVER_RIGID_OMEGA) enter
 * through qdd_c(0) only (their q and qd are the flight path, irrelevant to
 * every acceleration).  "= 0" means at most GM_RECOVER_REST_RTOL times the
 * largest |value| of the same quantity over the history (all modes for
 * qdd; elastic modes for q and qd). */

/* 1e-4 of the history's scale: a printed history (6-7 significant digits)
 * has rounding near 1e-6 of its peak, two decades below; a departure of
 * 1e-4 moves the peaks of the responses by about that fraction. */
#define GM_RECOVER_REST_RTOL 1e-4

enum {
    GM_START_REST = 0,
    GM_START_STATIC = 1,
    GM_START_MOVING = 2,
    GM_START_UNKNOWN = 3
};

typedef struct gm_start_check {
    int kind;              /* GM_START_* */
    int have_state;        /* q_c and qd_c known at t = 0 */
    /* scales: largest |qdd_c| (all modes), |qd_c|, |q_c| (elastic modes)
       over every sample */
    double scale_a, scale_v, scale_q;
    /* largest first-sample values and their composite mode (0-based; -1
       when none): all modes' qdd, the rigid modes' qdd, the elastic modes'
       qdd, qd and q */
    double a0, aR0, aE0, vE0, uE0;
    int a0_mode, aR0_mode, aE0_mode, vE0_mode, uE0_mode;
} gm_start_check;

/* Classify the state at t = 0 of the composite histories (C x nt each;
 * qd_c, q_c may be NULL: only qdd_c known, have_state = 0).  Errors:
 * GMSS_E_ARG (sizes, NULL qdd_c or omega_c, only one of qd_c / q_c). */
int recover_start_check(int C, int nt, const double *omega_c,
                        const double *qdd_c, const double *qd_c,
                        const double *q_c, gm_start_check *out, gm_err *e);

/* Name of a start kind ("rest", "static", "moving", "unknown"). */
const char *recover_start_name(int kind);

/* recover_composite_forcing with the initial state of the integrals: when
 * q_c and qd_c are NULL they are integrated from q0, qd0 ([C] each; NULL =
 * rest) instead of from rest, and no notice is logged when q0 is given.
 * q0 / qd0 are ignored when q_c, qd_c are delivered. */
int recover_composite_forcing_from(int C, int nt, double dt,
                                   const double *omega_c, const double *xi_c,
                                   const double *qdd_c, const double *qd_c,
                                   const double *q_c, const double *q0,
                                   const double *qd0, double *F_c,
                                   const gm_log *log, gm_err *e);

/* The exact integrals of piecewise-linear qdd_c (C x nt) from the initial
 * state q0, qd0 ([C] each, NULL = 0), the formulas of
 * recover_composite_forcing: qd_c, q_c (C x nt, caller-allocated).
 * Errors: GMSS_E_ARG (sizes, NULL, non-finite values). */
int recover_integrate_composite(int C, int nt, double dt, const double *qdd_c,
                                const double *q0, const double *qd0,
                                double *qd_c, double *q_c, gm_err *e);

/* The forcing route from an initial state: start = GM_START_REST
 * (recover_accel_forcing: every recovered mode from rest) or
 * GM_START_STATIC (each elastic recovered mode from its static deflection
 * under the initial forcing, Q_l(0) = F_l(0) / Omega_l^2, Qd_l(0) = 0, so
 * Qdd_l(0) = 0; rigid modes carry Qdd_l(0) = F_l(0), the initial
 * rigid-body acceleration).  Errors: as recover_accel_forcing, GMSS_E_ARG
 * for another start. */
int recover_accel_forcing_start(const gm_recovery *r, int nt, double dt,
                                const double *F_c, int start, double *Qdd,
                                gm_err *e);

/* The pencil transient [C-14] from an initial state: GM_START_STATIC
 * starts the pencil coordinates at q' = V_L Q(0) (the recovered modes'
 * static state above), q'' from the equation of motion. */
int recover_accel_pencil_start(const gm_recovery *r, int nt, double dt,
                               const double *F_c, int start, double *Qdd,
                               gm_err *e);

/* Approximate solutions 1 and 2 from an initial state: GM_START_STATIC
 * starts every dummy SDOF of [C-19] in static equilibrium with its initial
 * drive, q'_d(0) = -m_di phi_ic qdd_c(0) / omega_d^2, qd'_d(0) = 0. */
int recover_accel_approx1_start(const gm_recovery *r, const double *xi_d,
                                int nt, double dt, const double *qdd_c,
                                int start, double *Qdd, gm_err *e);
int recover_accel_approx2_start(const gm_recovery *r, const double *xi_d,
                                int nt, double dt, const double *qdd_c,
                                int start, double *Qdd, gm_err *e);

#endif
