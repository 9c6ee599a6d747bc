/* bound.h — generalized-modal-shock-spectra bounds on a new spacecraft's
 * modal coordinates, member loads, displacements and accelerations
 * (method.md §4 v0l, §5/§5b pair bounds, §6 tuning, §7 combination over LV
 * modes, §8 responses and truncation corrections, §10 diagnostics).
 *
 * Pipeline of bound_run():
 *   1. LV modes: rigid-body modes by an ABSOLUTE frequency threshold
 *      (default GM_BOUND_RIGID_HZ = 0.01 Hz, or the caller's flags), their
 *      count checked against the interface size n_i (6 in 3-D, 3 planar);
 *      1 + M_l, M_l = Psi_l^T (M_res - M0) Psi_l, per LV mode (<= 0 is an
 *      error naming the mode); omega1 = Omega_l/sqrt(1+M_l),
 *      xi1 = xi_l/sqrt(1+M_l).
 *   2. v0l of every elastic LV mode from the peak A^P_l of the pseudo-
 *      acceleration SRS of Qdd_l(t) over [v0_lo Omega_l, v0_hi Omega_l]
 *      (default [1/2, 2], >= GM_BOUND_V0_NPTS log points, then
 *      GM_BOUND_V0_REFINE rounds of GM_BOUND_V0_RPTS log points between
 *      the neighbours of the running maximum):
 *          omega1 v0l = e (xi1 + xi) A^P_l            [R-29]/[J-30a]
 *      The product omega1 v0l (the excitation level the spectrum gives) is
 *      held fixed under tuning: a tuned omega1 changes v0l, not A^P.
 *   3. Pair bounds Q_sl for every (s, l) in the case's form (pair.h):
 *        paper / exact    sqrt(m_sl)/(1+M_l) (v0l/omega_s) peak
 *        srs-coupled     §5b     sqrt(m_sl) D_l(omega_s, xi_s) C_sl
 *      D_l = relative-displacement SRS of Qdd_l at the spacecraft frequency
 *      and damping.  The rigid-body LV modes (R = 0) are ONE term per s in
 *      every form (method §5, Correction; [R-D] for one rigid mode):
 *          Q_s,rigid = D(omega_s, xi_s) of  sum_{rigid l} g_sl Qdd_l(t)
 *                    = m_si^T Rdd_i,rigid(t),   g_sl = Psi_l^T m_is,
 *      in the column of the first rigid mode (0 in the other rigid
 *      columns), so every rule of step 5 treats it as one term and nothing
 *      depends on the basis of the rigid-body subspace.  Their subspace
 *      must have I + Psi_R^T (M_res - M0) Psi_R positive definite (the
 *      basis-free form of 1 + M_l > 0).
 *      Degenerate elastic clusters (Omega and xi equal within
 *      opts.degen_rel, GM_BOUND_DEGEN_REL): spacecraft mode s couples only
 *      to the cluster's mode in the direction u_s = g_s / |g_s| (g_sl over
 *      the members), Psi_e = sum u_l Psi_l, Qdd_e(t) = sum u_l Qdd_l(t),
 *      m_sC = |g_s|^2; that mode's 1 + M, omega1, xi1, v0 (from the
 *      spectrum of Qdd_e), D spectra, tuning and weighting give the one
 *      term of (s, cluster), in the column of its first member (0 in the
 *      others) — the per-mode rule evaluated in the basis adapted to s, so
 *      invariant to rotations inside the cluster.  The cluster's block of
 *      I + Psi^T (M_res - M0) Psi must be positive definite.  With v0 given
 *      per mode (GM_V0_GIVEN) the cluster's omega1 v0 is sqrt(sum_l u_l^2
 *      (omega1 v0l)^2), which is not invariant (a warning says so).
 *   4. Tuning §6: none; local (for each s the elastic l with R nearest 1,
 *      if |R - 1| <= local_tol, is evaluated at R = 1); global (every
 *      elastic omega1 scaled by alpha = tune_lo, tune_lo + tune_step, ...,
 *      tune_hi; Qbar(alpha) = sqrt(sum_s sum_l Q_sl^2); the design alpha
 *      maximises Qbar).  Global keeps two S x L pair matrices (current and
 *      best) whatever the number of steps: memory does not grow with steps.
 *      In the srs-coupled form a tuned LV mode's spectrum is the time-scaled
 *      one: D_l^alpha(w) = D_l(w/alpha)/alpha^2 (its pseudo-acceleration
 *      spectrum shifts by alpha with unchanged peak, consistent with step 2).
 *   5. Combination over l (§7, per case): ABS sum|Q_sl|, RSS
 *      sqrt(sum Q_sl^2), WEIGHTED sqrt(sum (W(f_s, f_l) Q_sl)^2), QS+RSS
 *      sum_{rigid} |Q_sl| + sqrt(sum_{elastic} Q_sl^2), over the TERMS of
 *      step 3 (the rigid-body subspace one, each cluster one).  The rigid
 *      term is looked up in a weighting table at f_l = 0 Hz, a cluster's
 *      at its omega1 in the direction of s.
 *   6. Responses (§8, per case) combined over s by ABS, RSS or WEIGHTED
 *      (W(f_s), chosen independently of the rule over l):
 *        member loads  F_as = (C_ab phi_bs) Q_s from the per-mode element
 *                      results of the spacecraft modeset (every block, every
 *                      component that is linear in the modal coordinates);
 *        displacement  phi_bs Q_s;  acceleration  omega_s^2 phi_bs Q_s,
 *                      at every point of the modeset (or the listed grids).
 *      Truncation corrections [J-40], [J-43] (on by default when the data
 *      exist), with the interface acceleration bound [J-41]
 *          Rdd_i = || Psi_il omega1 v0l ||_l   (elastic l; the rigid l as
 *                  one term max_t |sum_{rigid l} Psi_il Qdd_l(t)|, which
 *                  does not depend on the rigid-body basis; a degenerate
 *                  cluster as one term |Psi_iC| omega1 v0 of its mode in
 *                  the direction Psi_iC / |Psi_iC|)
 *      (RSS over l, ABS when the case's LV rule is ABS), or, by
 *      opts.rdd_rule, the time-domain peak of the M0-loaded interface
 *      acceleration max_t |sum_l Psi_il Qdd_l(t)| or the larger of the two
 *      (gm_bound_rdd; a [J-41] value below that peak is a warning):
 *        acceleration  + || (phi_bR - sum_s phi_bs m_si) Rdd_i ||_i
 *                      (the bound is then the ABSOLUTE acceleration)
 *        member loads  + || (LTM_static - sum_s C_ab phi_bs m_si/omega_s^2)
 *                      Rdd_i ||_i
 *      (||.||_i over the interface components: RSS, ABS when the case's SC
 *      rule is ABS).  Both vanish when all modes are kept.
 *   7. One gm_resultset per case: displacement (GM_QTY_DISPLACEMENT) and
 *      acceleration (GM_QTY_ACCELERATION) grid results, element bounds in
 *      the spacecraft run's own layout with nmode = 1.
 *
 * Non-linear components.  Components whose value is not linear in the modal
 * coordinates get NO bound: their entries are written as NAN and their
 * names listed in the diagnostics.  Detection is by component name,
 * case-insensitive, after removing every non-alphanumeric character:
 *   contains  MISES, PRINC, MAXSH, OCTA, EQUIV, MARGIN
 *   starts    MAJOR, MINOR, ANGLE, SMAX, SMIN, MAXP, MINP, TMAX, VM, OVM
 *   equals    MS, MST, MSC, AMS, TMS
 * (von Mises, principal / major / minor stresses and their angle, max
 * shear, octahedral and equivalent stresses, margins of safety).  Label
 * components (equal GRID, SD, EID, NODE, or FD followed by digits: the
 * corner grid, station distance, fibre distance columns) are constant over
 * modes and are copied from mode 1 unchanged.
 *
 * Ownership: inputs are never modified and not retained.  gm_results and
 * gm_bound_diag are filled with malloc'd arrays the caller releases with
 * gm_results_free() and bound_diag_free().  No global state; thread-safe
 * across calls.  Work is threaded with OpenMP (LV modes for the spectra,
 * spacecraft modes for the pairs, row blocks for the element bounds),
 * capped by opts.max_threads.
 */
#ifndef GM_BOUND_H
#define GM_BOUND_H

#include <stddef.h>
#include <stdint.h>

#include "error.h"
#include "modeset.h"
#include "pair.h"

/* Rigid-body LV modes: below this frequency (Hz), method.md §4.  Absolute on
 * purpose (never relative to the largest eigenvalue). */
#define GM_BOUND_RIGID_HZ 0.01
/* Degenerate elastic LV modes (method §5, Correction): modes whose Omega
 * agree within this fraction of the cluster's lowest, and whose xi within
 * this fraction of the larger, form one cluster whose basis is as
 * arbitrary as the rigid-body one.  1e-6: far above the split an
 * eigensolver leaves between modes equal by symmetry (1e-13 .. 1e-9
 * relative in the sample and peer data), far below any split a model
 * means (the sample LV's lateral pairs are 2 % apart).  Accepted range of
 * opts.degen_rel: 0 (no clusters) .. GM_BOUND_DEGEN_MAX. */
#define GM_BOUND_DEGEN_REL 1e-6

/* Massive-mode floor (massive.h gm_massive_floor_exact, job [bounds]
 * massive_floor): the tuning envelope of the exact coupled transient, the
 * spacecraft's frequencies x {1, 1 - d, 1 + d}.  d = 0.1 is the method's
 * own tuning range (GM_BOUND_TUNE_LO .. GM_BOUND_TUNE_HI).  Measured
 * (doc/conservatism.md "Massive-mode floor"): the nominal transient alone
 * (d = 0) leaves the sample's modes 35 and 36 at 0.977 of the sample's
 * physical-model transient (the recovered LV's damping and truncation,
 * doc/verification.md); d = 0.1 lifts every mode with >= 0.5 % of the
 * mass to >= 1.007 of it. */
#define GM_BOUND_MASSIVE_DETUNE 0.1
/* The share of the spacecraft's mass in some direction, max_i m_si^2 /
 * M_ii(i,i), from which a mode counts as massive (issue 16's goal: q_s of
 * every such mode bounded); without the massive-mode floor the run warns
 * about them. */
#define GM_BOUND_MASSIVE_SHARE 0.005
#define GM_BOUND_DEGEN_MAX 1e-2

/* Rigid-body motions of a body in 3-D: the default count of rigid-body LV
 * modes is n_i up to this (a multi-point interface of n_i > 6 DOFs moves
 * rigidly in 6 combinations of them, issue 17). */
#define GM_BOUND_RIGID_MAX 6

/* v0 spectrum: coarse log points over [lo, hi] Omega_l (method: >= 50), then
 * refinement rounds of GM_BOUND_V0_RPTS points between the neighbours of
 * the maximum (each round narrows the bracket by (RPTS-1)/2 = 8x). */
#define GM_BOUND_V0_NPTS 50
#define GM_BOUND_V0_REFINE 4
#define GM_BOUND_V0_RPTS 17
/* Tuning defaults (§6) and the largest number of global steps accepted. */
#define GM_BOUND_TUNE_LO 0.9
#define GM_BOUND_TUNE_HI 1.1
#define GM_BOUND_TUNE_STEP 0.005
#define GM_BOUND_LOCAL_TOL 0.10
#define GM_BOUND_MAX_TUNE_STEPS 100001
/* §10 warnings: effective-mass sum per direction below this fraction of
 * diag(M_ii); mass ratio ||M_ii,new||_F / ||M_RR||_F above this.
 * The mass-ratio limit is measured (issue 16, doc/conservatism.md): the
 * recommended analysis bounded every member load and displacement up to
 * a ratio of 0.0238 (the sample's inertia variant) and did not at 0.1
 * (the heavy variant: displacements down to 0.73 of the exact coupled
 * peaks, 0.36 without the base-drive floor); 0.05 is about the geometric mean of the two,
 * sqrt(0.0238 x 0.1) = 0.049.  Between them nothing is measured. */
#define GM_BOUND_EFFMASS_WARN 0.90
#define GM_BOUND_MASS_RATIO_WARN 0.05
/* Issue 16: the spacecraft's centre of gravity off its axis.  From M_ii
 * (6-component interface) the CG r = (M(T2,R3), -M(T1,R3), M(T1,R2)) / m
 * about the interface; its height h = the largest |r_k| (the axis the
 * spacecraft stands on), its offset d = the distance of r from that
 * axis.  d / h above this is a warning: measured, the relative-
 * acceleration bounds fell to 0.63 of the exact coupled peaks at
 * d / h = 0.30 (the sample's offset variant, 0.69 m at 2.28 m) and were
 * bounds at 0.019 (the sample, 0.042 m at 2.21 m); 0.075 is about the
 * geometric mean, sqrt(0.019 x 0.30) = 0.076.  Nothing is measured
 * between. */
#define GM_BOUND_CG_OFFSET_WARN 0.075
/* M_RR from the rigid-body LV modes: a Cholesky pivot of Psi_R Psi_R^T
 * below this fraction of its largest diagonal means the rigid-body modes do
 * not move some interface component (the ratio is then not computed). */
#define GM_BOUND_RIGID_PIVOT 1e-12
/* Dominant pairs kept per spacecraft mode in the diagnostics. */
#define GM_BOUND_NDOM 3
/* Largest sizes accepted (dense S x L pair matrices). */
#define GM_BOUND_MAX_MODES 100000
#define GM_BOUND_MAX_CASES 64

typedef enum gm_bound_form {
    GM_BFORM_PAPER = 0,       /* §5 closed form [R-16 … R-22] */
    GM_BFORM_EXACT = 1,       /* §5 exact 2-DOF impulse-response peak */
    GM_BFORM_SRS_COUPLED = 2  /* §5b spectrum at omega_s x coupling factor */
} gm_bound_form;

typedef enum gm_bound_tune {
    GM_TUNE_NONE = 0,
    GM_TUNE_LOCAL = 1,
    GM_TUNE_GLOBAL = 2
} gm_bound_tune;

typedef enum gm_bound_comb {
    GM_COMB_ABS = 0,
    GM_COMB_RSS = 1,
    GM_COMB_WEIGHTED = 2,
    GM_COMB_QSRSS = 3,  /* over LV modes only */
    /* Correlated double sums over spacecraft modes only (issue 16):
     *     R = sqrt( sum_i sum_j rho_ij |r_i| |r_j| )
     * r_i the mode-i term of the response (F_as Q_s, phi_bs Q_s, ...),
     * rho_ii = 1; rho_ij = 0 gives RSS, 1 gives ABS.  The terms enter in
     * absolute value: Q_s are bounds without a sign (the phase of q_s at
     * its peak is not known), and every rho_ij >= 0 here, so R lies
     * between RSS and ABS (doc/bounds.md, "CQC and double sum"). */
    GM_COMB_CQC = 4,    /* Der Kiureghian's rho (bound_rho_cqc) */
    GM_COMB_DSC = 5     /* Rosenblueth's double sum, event duration
                           (bound_rho_dsc) */
} gm_bound_comb;

/* Largest spacecraft mode count for CQC / DSC: the S x S correlation
 * matrix is held per rule (4096^2 doubles = 128 MiB) and every bounded
 * item costs S^2 operations. */
#define GM_BOUND_CORR_MAX_MODES 4096

/* A weighting W.  n1 == 0: the constant `constant`.  Otherwise a table,
 * bilinear in frequency, axis 1 = spacecraft frequency f_s (Hz), axis 2 =
 * LV frequency f_l (Hz) (n2 == 0: W depends on f_s only, the form used for
 * the combination over s).  Axes strictly increasing, W[i + n1*j] finite
 * and >= 0.  A frequency outside an axis is an error (no extrapolation). */
typedef struct gm_bound_weight {
    double constant;
    int32_t n1, n2;
    const double *f1_hz, *f2_hz;
    const double *W;
    int32_t ratio;          /* nonzero: axis 1 is the frequency RATIO
                               f_l / f_s (n2 must be 0; the job file's
                               `weights = FILE` form, for the rule over LV
                               modes only); rigid LV modes look up ratio 0 */
} gm_bound_weight;

/* How v0l of an elastic LV mode is obtained (step 2 of the pipeline). */
typedef enum gm_bound_v0 {
    GM_V0_BAND = 0,     /* peak of the pseudo-acceleration SRS over the band
                           [v0_lo, v0_hi] Omega_l  [R-29] (default) */
    GM_V0_AT_OMEGA = 1, /* the pseudo-acceleration SRS at Omega_l itself,
                           no band search: omega1 v0l = e (xi1+xi) A_l(Omega_l)
                           (job file v0 = rigid) */
    GM_V0_GIVEN = 2     /* omega1 v0l given by the caller (w1v0_given), e.g.
                           the fallback from physical interface histories
                           [R-30, R-31] (v0fit.h) */
} gm_bound_v0;

/* The interface acceleration Rdd_i that multiplies the truncation residuals
 * of step 6 (job [bounds] interface_acc).  Both values are always computed
 * and reported in the diagnostics; this chooses the one used.
 *   J41   || Psi_il omega1 v0l ||_l  [J-41] (the rigid l as one term,
 *         max_t |sum_{rigid l} Psi_il Qdd_l(t)|),
 *         RSS over l, ABS when the case's LV rule is ABS: the equivalent-
 *         impulse excitation level of each LV mode, combined (default);
 *   PEAK  max_t | sum_l Psi_il Qdd_l(t) |: the peak interface acceleration
 *         of the LV loaded by the RIGID mass M0 (method §2's recovered
 *         modes and modal accelerations), the same for every case.  Not the
 *         coupled system's interface acceleration: the new spacecraft's
 *         dynamic feedback (CGW's Psi W1'', cgw.h) is not in it;
 *   MAX   the larger of the two, per interface component and case. */
typedef enum gm_bound_rdd {
    GM_RDD_J41 = 0,
    GM_RDD_PEAK = 1,
    GM_RDD_MAX = 2
} gm_bound_rdd;

/* The launch vehicle side: L modes of the LV loaded by M0. */
typedef struct gm_bound_lv {
    int32_t L, ni;          /* ni = 1 .. GM_PAIR_MAX_NI */
    const double *Omega;    /* [L] rad/s, >= 0 */
    const double *xi;       /* [L] in [0, 1) */
    const double *Psi;      /* ni x L column-major (ld ni), interface shapes */
    const double *M0;       /* ni x ni rigid mass in the LV modes; NULL = 0 */
    const int32_t *rigid;   /* [L] optional: nonzero = rigid-body mode (then
                               used instead of the frequency threshold) */
    int64_t nt;             /* samples of the modal accelerations (>= 2) */
    double dt;              /* s */
    const double *Qdd;      /* Qdd_l(k dt) = Qdd[l*ld_mode + k*ld_time] */
    int64_t ld_mode, ld_time;
    const double *M_RR;     /* ni x ni LV rigid mass about i, optional (the
                               §10 mass ratio; NULL: derived from the
                               rigid-body LV modes, gm_bound_diag.M_RR) */
} gm_bound_lv;

/* A row-block source of modal element forces (issue 20: a spacecraft
 * whose forces do not fit in memory).  The member bound asks for rows
 * [r0, r0 + n) of elemres block b for every mode, as the file's floats:
 * dst[s * n + k] = mode s, row r0 + k (row = item * ncomp + comp), before
 * the block's scale32 factor, i.e. exactly what value32 would hold
 * (n <= GM_BOUND_ROW_BLOCK).  Called from the bound's threads at once: it
 * must be thread-safe.  Nonzero = error, e set (file, record, offset).
 * io/elemsrc.h reads such blocks from an OP2 without holding the forces. */
#define GM_BOUND_ROW_BLOCK 2048
typedef struct gm_elem_source {
    int (*rows)(void *ctx, int32_t b, size_t r0, size_t n, float *dst,
                gm_err *e);
    void *ctx;
} gm_elem_source;

/* The new spacecraft: S cantilevered modes. */
typedef struct gm_bound_sc {
    int32_t S, ni;
    const double *omega;    /* [S] rad/s, > 0 */
    const double *xi;       /* [S] in [0, 1) */
    const double *m_si;     /* S x ni column-major (ld S), phi_s^T M phi_R */
    const double *M_ii;     /* ni x ni rigid mass about i */
    /* optional: mode k of `modes` is spacecraft mode s = k (nmode == S);
     * shapes for the grid bounds, elemres for the member bounds. */
    const gm_modeset *modes;
    /* optional truncation data (§8):
     *   phi_R_pt  [npoint][6][ni] (row-major) rigid-body motion of each
     *             point of `modes` for unit interface motions (scmodal /
     *             the geometric transformation);
     *   ltm_static[b] for elemres block b: (nitem*ncomp) x ni column-major
     *             (ld nitem*ncomp), row = item*ncomp + comp, the member
     *             results under unit interface accelerations (§1.4),
     *             C_ab K_oo^-1 M phi_R: the sign of sum_s C phi_s m_si /
     *             omega_s^2 (gmss run: [inputs] spacecraft_ltm, built by
     *             plugin/run.c from a static LTM run);
     *             NULL array or NULL entry = none for that block. */
    const double *phi_R_pt;
    const double *const *ltm_static;
    /* optional (issue 16): dtm_static [npoint][6][ni] (row-major, the
     * layout of phi_R_pt) the static displacements of every point of
     * `modes` under unit interface accelerations (§1.4 u_static =
     * K_oo^-1 M phi_R, the sign of sum_s phi_s m_si / omega_s^2; gmss run:
     * the displacements of the [inputs] spacecraft_ltm run).  With
     * opts.truncation the displacement bound gets
     *     + || (dtm_static - sum_s phi_bs m_si / omega_s^2) Rdd_i ||_i
     * (the truncated modes' quasi-static displacement).  NULL = none. */
    const double *dtm_static;
    /* optional geometry copied into gm_results for viewers */
    const gm_grid *grid;
    int32_t ngrid;
    /* optional (issue 20): element blocks of `modes` with neither value
     * nor value32 (metadata, eid / sub / comp and scale32 only) are read
     * a row block at a time through elem_src; the results are those of
     * the same floats held in value32, bit for bit.  Not with a static
     * part (bound_add_static refuses streamed blocks).  NULL = none. */
    const gm_elem_source *elem_src;
} gm_bound_sc;

/* One bound case = one result set. */
typedef struct gm_bound_case {
    gm_bound_form form;
    gm_bound_tune tune;
    gm_bound_comb lv_rule;  /* ABS, RSS, WEIGHTED, QSRSS */
    gm_bound_comb sc_rule;  /* ABS, RSS, WEIGHTED */
} gm_bound_case;

typedef struct gm_bound_opts {
    double rigid_hz;          /* GM_BOUND_RIGID_HZ */
    int32_t rigid_expected;   /* -1 (default): min(ni, GM_BOUND_RIGID_MAX) */
    int32_t rigid_strict;     /* 1 (default): count mismatch is an error;
                                 0: a warning through log */
    double xi_v0;             /* SRS damping of the v0 spectra; < 0
                                 (default): the spacecraft damping, which
                                 must then be the same for every mode */
    int32_t v0_npts;          /* GM_BOUND_V0_NPTS (>= 50) */
    double v0_lo, v0_hi;      /* 0.5, 2.0 (fractions of Omega_l) */
    double tune_lo, tune_hi, tune_step;   /* 0.9, 1.1, 0.005 */
    double local_tol;         /* 0.10 */
    gm_bound_weight w_lv;     /* for lv_rule WEIGHTED (2-D or f_s only) */
    gm_bound_weight w_sc;     /* for sc_rule WEIGHTED (f_s only) */
    int32_t want_members;     /* 1 (default): member bounds (needs elemres
                                 on every mode) */
    int32_t want_grids;       /* 1 (default): grid bounds (needs shapes) */
    int32_t truncation;       /* 1 (default): corrections when data exist */
    const int32_t *grid_ids;  /* grids to bound; NULL = every point */
    int32_t ngrid_ids;
    int32_t subcase0;         /* first subcase number (default 1) */
    const char *event;        /* title "GMSS BOUND <event>"; NULL: none */
    int max_threads;          /* 0: OpenMP default, 1: serial, n: cap */
    gm_log log;               /* warnings (§10) */
    gm_bound_v0 v0_rule;      /* GM_V0_BAND (default) */
    const double *w1v0_given; /* [L] omega1 v0l for GM_V0_GIVEN (finite,
                                 >= 0; entries of rigid modes ignored) */
    double v0_pad_periods;    /* zeros after the record for the v0 spectra,
                                 in periods of the lowest frequency of each
                                 spectrum's grid (§3 residual peak; job
                                 [srs] pad_periods): 1 (default); 0 none.
                                 The D spectra always pad one period. */
    gm_bound_rdd rdd_rule;    /* interface acceleration of the truncation
                                 corrections: GM_RDD_J41 (default) */
    double degen_rel;         /* GM_BOUND_DEGEN_REL; 0: no degenerate
                                 clusters (every elastic mode its own
                                 term) */
    /* Progress of bound_run (NULL: none, the default): `what` names the
       step ("spectra", "pairs", "tuning, case K of N", "responses"), `fraction` in
       [0, 1] is of the whole call, reported between steps and after each
       alpha of a global tuning; nonzero return cancels (GMSS_E_CANCELLED).
       Called on the calling thread, outside parallel regions. */
    int (*progress)(void *user, const char *what, double fraction);
    void *progress_user;
    /* Base-drive floor (issue 16; job [bounds] base_floor): nonzero =
       after the combination over l, every case's
           Q_s = max(Q_s, Q_s,floor),
           Q_s,floor = D(omega_s, xi_s) of m_si^T Rdd_i(t),
       Rdd_i(t) = sum_l Psi_il Qdd_l(t) the interface acceleration of the
       LV loaded by M0 (every LV mode, rigid and elastic): the peak of
       q_s driven as a base-excited oscillator by that acceleration
       (CGW-15, the uncoupled base drive).  0 (default): no floor. */
    int32_t base_floor;
    /* DSC (GM_COMB_DSC): the duration s of the strong motion in
       Rosenblueth's xi'_i = xi_i + 2 / (omega_i s), seconds; 0 (default):
       the LV record's length (nt - 1) dt (diag.dsc_duration holds the
       value used).  Finite, >= 0. */
    double dsc_duration;
    /* Massive-mode floor (issue 16; job [bounds] massive_floor, massive.h
       MF-1/MF-2): nonzero = after the combination over l (and the
       base-drive floor), every case's Q_s = max(Q_s, Q_s,massive), the
       peak of q_s in the coupled equations of the LV + M0 modes with the
       spacecraft modes of the band [omega_s / beta, omega_s beta] kept,
       those below released, those above rigid.  massive_beta: beta (>= 1;
       0 = every mode, the exact coupled transient).  massive_start_static:
       start from the quasi-static state under the first sample (an event
       that starts loaded). */
    int32_t massive_floor;
    double massive_beta;
    int32_t massive_keep_lower;
    double massive_detune;
    /* the exact system and forcing of gmss verify (massive.h
       gm_massive_floor_exact; NULL: the Qdd form MF-1 with massive_beta) */
    const struct gm_tr_coupled *massive_cp;
    const double *massive_F;
    int32_t massive_start_static;
    /* Response floor (issue 16; job [bounds] response_floor, massive.h
       gm_massive_floor_exact_ex RF-1/RF-2): with massive_cp and
       massive_map (not NULL), the massive-mode floor's transients also
       record the peaks of massive_map's outputs; their envelope over the
       detuning goes to massive_Y[massive_map->p] (caller's memory).  The
       caller applies it (max(rule bound, envelope)). */
    const struct gm_massive_map *massive_map;
    double *massive_Y;
    /* 1: the caller bounds the interface force's residual-mass term with
       bound_case_rdd (the runner does, run_bound.c), so the dynamic
       residual (diag Rdd_dyn) is computed even when the spacecraft has no
       truncation data; 0: it is computed only when phi_R_pt, dtm_static
       or ltm_static are given, the only terms of gm_bound_run that use
       it (0 otherwise, with the same bounds). */
    int32_t iface_residual;
} gm_bound_opts;

/* Per-case diagnostics. */
typedef struct gm_bound_case_diag {
    gm_bound_case cs;
    double alpha;             /* design alpha (1 unless global tuning) */
    double *Q_sl;             /* S x L, [s + S*l], at the design alpha; the
                                 rigid-body subspace's one term in column
                                 diag.rigid_col (0 in the other rigid
                                 columns), a degenerate cluster's in its
                                 head's column (0 in the other members'):
                                 every rule applied to a row is then the
                                 rule over the terms */
    double *Q_s;              /* [S] combined over l */
    int32_t *local_l;         /* [S] LV mode tuned to R = 1 (-1 none);
                                 NULL unless local tuning */
    int32_t *dom_l;           /* [S*GM_BOUND_NDOM] dominant column l (-1
                                 unused): rigid_col = the rigid-body
                                 subspace, a cluster head = its cluster */
    double *dom_frac;         /* [S*GM_BOUND_NDOM] Q_sl^2 / sum_l Q_sl^2 */
    int32_t ncurve;           /* global tuning: Qbar(alpha) curve */
    double *curve_alpha, *curve_qbar;
    double trunc_acc_max;     /* largest acceleration correction term
                                 over DOFs some mode moves (at interface
                                 DOFs the term is the interface
                                 acceleration Rdd_i itself, not a
                                 truncation effect) */
    double trunc_load_max;    /* largest member-load correction term */
    double trunc_acc_rel;     /* the same relative to the largest bound of */
    double trunc_load_rel;    /*   its kind (0 when no bound) */
    int32_t nfloor;           /* spacecraft modes whose Q_s the base-drive
                                 floor raised (opts.base_floor) */
    int32_t nmassive;         /* spacecraft modes whose Q_s the massive-mode
                                 floor raised (opts.massive_floor) */
    double trunc_disp_max;    /* largest displacement correction term
                                 (sc->dtm_static), and relative to the */
    double trunc_disp_rel;    /*   largest displacement bound */
} gm_bound_case_diag;

typedef struct gm_bound_diag {
    int32_t L, S, ni;
    int32_t nrigid;
    int32_t *is_rigid;        /* [L] */
    double *one_plus_Ml;      /* [L] 1 + M_l */
    double *omega1, *xi1;     /* [L] corrected LV frequency and damping */
    double *A_peak;           /* [L] v0 spectrum peak A^P_l (0 rigid) */
    double *f_peak_hz;        /* [L] its frequency */
    double *w1v0;             /* [L] omega1 v0l (0 for rigid modes) */
    double *v0;               /* [L] v0l (0 for rigid modes) */
    double xi_v0;             /* damping used for the v0 spectra */
    int32_t nunder;           /* spectrum points with < 10 samples/cycle */
    double mass_ratio;        /* ||M_ii||_F / ||M_RR||_F, NAN if no M_RR */
    double M_RR[GM_PAIR_MAX_NI * GM_PAIR_MAX_NI]; /* ni x ni the M_RR used:
                                 the caller's (M_RR_src 1), else the LV's
                                 own rigid mass about i from its rigid-body
                                 modes, (Psi_R Psi_R^T)^-1 - M0 (src 2) */
    int32_t M_RR_src;         /* 0 none (mass_ratio NAN, a warning), 1, 2 */
    double eff_frac[GM_PAIR_MAX_NI];  /* sum_s m_si^2 / M_ii(i,i) */
    double *eff_cum_pct;      /* S x ni [s + S*i] cumulative % (Table 12) */
    double M_res[GM_PAIR_MAX_NI * GM_PAIR_MAX_NI]; /* */
    double Rdd_rss[GM_PAIR_MAX_NI], Rdd_abs[GM_PAIR_MAX_NI]; /* [J-41]
                                 (rigid modes as one basis-invariant term) */
    double Rdd_peak[GM_PAIR_MAX_NI];  /* max_t |sum_l Psi_il Qdd_l(t)|: the
                                 M0-loaded LV's interface acceleration */
    double Rdd_peak_t[GM_PAIR_MAX_NI];/* its time, s */
    double Rdd_dyn[GM_PAIR_MAX_NI];   /* max over oscillators f >= f_S (the
                                 highest kept spacecraft frequency) of the
                                 pseudo-acceleration spectrum of that
                                 Rdd_i(t), damping Rdd_dyn_xi: what a mode
                                 left out can see, dynamically (doc/bounds.md
                                 "Truncated spacecraft: dynamic residual");
                                 0 when not computed */
    double Rdd_dyn_f[GM_PAIR_MAX_NI]; /* the oscillator frequency of it, Hz */
    double Rdd_dyn_xi;        /* the damping used: min xi_s of the kept modes */
    double Rdd_dyn_f0;        /* f_S, Hz: the lowest oscillator of the scan */
    int32_t Rdd_below;        /* bit i set: the smallest [J-41] value a
                                 case uses in component i (Rdd_rss when a
                                 case combines over l by another rule than
                                 ABS, else Rdd_abs) is below Rdd_peak[i]
                                 (a warning through log names both); bits
                                 0 .. 30 only, Rdd_below_i for every i */
    uint8_t Rdd_below_i[GM_PAIR_MAX_NI]; /* 1: as a bit of Rdd_below, for
                                 each of the ni components */
    int32_t nskipped;         /* non-linear components given no bound */
    char (*skipped)[2 * GM_NAME_MAX]; /* "CQUAD4 VONMISES1" ... */
    int32_t ncase;
    gm_bound_case_diag *cd;   /* [ncase] */
    int32_t rigid_col;        /* column carrying the rigid-body term (the
                                 first rigid mode), -1 none */
    int32_t ncluster;         /* degenerate elastic clusters */
    int32_t *term_col;        /* [L] the column carrying mode l's term:
                                 rigid_col for rigid modes, the cluster
                                 head for cluster members, else l.  The
                                 per-mode entries above (1 + M_l, omega1,
                                 xi1, A_peak, w1v0, v0) of rigid modes and
                                 cluster members describe the delivered
                                 basis and are not used by the bound */
    double *Q_floor;          /* [S] the base-drive floor Q_s,floor
                                 (opts.base_floor), NULL without it */
    double *Q_massive;        /* [S] the massive-mode floor Q_s,massive
                                 (opts.massive_floor), NULL without it */
    double cg_offset, cg_height; /* GM_BOUND_CG_OFFSET_WARN's d and h, m
                                 (NAN unless n_i = 6 and M_ii(T1,T1) > 0) */
    double dsc_duration;      /* s of the DSC rule actually used (opts
                                 value, or the record length) */
    /* issue 16, session 13 (core/trunc.h TC-2): the coupled dynamic
       residual, computed only for a truncated spacecraft (the kept modes'
       effective mass below GM_BOUND_EFFMASS_WARN of M_ii in some
       direction) with the massive-mode floor's coupled system
       (opts.massive_cp, massive_F); 0 otherwise.  bound_case_rdd takes
       max(rule, Rdd_dyn, Rdd_cdyn) */
    double Rdd_cdyn[GM_PAIR_MAX_NI];
    double Rdd_cdyn_f[GM_PAIR_MAX_NI];     /* its oscillator, Hz */
    double Rdd_cdyn_alpha[GM_PAIR_MAX_NI]; /* its spacecraft-frequency
                                              scale alpha */
    int32_t Rdd_cdyn_on;      /* 1: computed */
} gm_bound_diag;

/* Defaults above into o. */
void bound_opts_default(gm_bound_opts *o);

/* Release every array of d and zero it (NULL fine). */
void bound_diag_free(gm_bound_diag *d);

/* Text names ("paper", "exact", "srs-coupled"; "none", "local", "global";
 * "ABS", "RSS", "WEIGHTED", "QS+RSS"). */
const char *bound_form_name(gm_bound_form f);
const char *bound_tune_name(gm_bound_tune t);
const char *bound_comb_name(gm_bound_comb c);

/* Nonzero when component name `comp` is not linear in the modal
 * coordinates (see the list above); 2 for a label column (copied). */
int bound_comp_nonlinear(const char *comp);

/* Rigid-body LV modes by the absolute threshold: rigid[l] = Omega[l] <
 * 2 pi rigid_hz.  Returns the count.  No errors (rigid_hz <= 0: none). */
int32_t bound_rigid_detect(int32_t L, const double *Omega, double rigid_hz,
                           int32_t *rigid);

/* W at (f1, f2) (f2 ignored when w->n2 == 0).  Errors: GMSS_E_ARG for a
 * malformed table or a frequency outside it (message names both). */
int bound_weight_eval(const gm_bound_weight *w, double f1_hz, double f2_hz,
                      double *W, gm_err *e);

/* Combination of n values q[k] (stride inc) by rule: ABS, RSS, QSRSS
 * (rigid[k] nonzero = quasi-static part; rigid may be NULL = all elastic),
 * WEIGHTED with weights wt[k] (stride inc; required for WEIGHTED only). */
double bound_combine(gm_bound_comb rule, size_t n, const double *q,
                     size_t inc, const double *wt, const int32_t *rigid);

/* Modal correlation coefficients of the correlated rules (issue 16), for
 * modes i, j of circular frequencies w (> 0) and dampings x (>= 0):
 * CQC, Der Kiureghian (1981), r = wj / wi:
 *   rho = 8 sqrt(xi xj) (xi + r xj) r^(3/2) /
 *         ((1 - r^2)^2 + 4 xi xj r (1 + r^2) + 4 (xi^2 + xj^2) r^2)
 *   (1 for equal w and x, also when both dampings are 0);
 * DSC, Rosenblueth & Elorduy (1969), event duration sd > 0:
 *   rho = 1 / (1 + eps^2),  eps = (w'i - w'j) / (x'i wi + x'j wj),
 *   w' = w sqrt(1 - x^2),  x' = x + 2 / (w sd).
 * Both are in [0, 1] and symmetric in (i, j). */
double bound_rho_cqc(double wi, double xi, double wj, double xj);
double bound_rho_dsc(double wi, double xi, double wj, double xj, double sd);

/* sqrt( sum_i sum_j rho[i + n j] |r_i| |r_j| ) over n terms r (stride 1),
 * rho n x n symmetric with unit diagonal. */
double bound_combine_corr(size_t n, const double *r, const double *rho);

/* v0 spectrum peak of one modal acceleration history (step 2 above):
 * acc[nt] at dt, LV mode frequency Omega (rad/s, > 0), damping xi, grid
 * [lo, hi] Omega with npts >= 2 log points and nrefine rounds.  *A_peak,
 * *f_peak_hz the peak pseudo-acceleration and its frequency; *nunder
 * (may be NULL) += points with fewer than 10 samples per cycle.
 * Errors: as gm_srs, GMSS_E_NOMEM. */
int bound_v0_peak(const double *acc, int64_t nt, double dt, double Omega,
                  double xi, double lo, double hi, int32_t npts,
                  int32_t nrefine, double *A_peak, double *f_peak_hz,
                  int32_t *nunder, gm_err *e);

/* bound_v0_peak with the zero padding of every spectrum pass chosen:
 * pad_periods (finite, >= 0; 0 none) periods of the lowest frequency of
 * the pass's grid (method §3: the residual, free-decay peak).
 * bound_v0_peak is this with pad_periods = 1.  Errors: as bound_v0_peak;
 * GMSS_E_ARG for a bad pad_periods, GMSS_E_LIMIT when the padding exceeds
 * GM_SRS_MAX_SAMPLES. */
int bound_v0_peak_pad(const double *acc, int64_t nt, double dt, double Omega,
                      double xi, double lo, double hi, int32_t npts,
                      int32_t nrefine, double pad_periods, double *A_peak,
                      double *f_peak_hz, int32_t *nunder, gm_err *e);

/* Zero samples for pad_periods periods of f_lowest_hz at dt:
 * ceil(pad_periods / (f_lowest_hz dt)), 0 when pad_periods = 0.  Returns
 * GMSS_E_ARG (< 0) for a negative or non-finite pad_periods or a bad f /
 * dt, GMSS_E_LIMIT above GM_SRS_MAX_SAMPLES. */
int64_t bound_pad_samples(double pad_periods, double f_lowest_hz, double dt);

/* The whole bound (see the top of the file).  ncase 1..GM_BOUND_MAX_CASES
 * cases; out receives one result set per case, subcases subcase0,
 * subcase0+1, ... (appended to whatever out already holds; the grid
 * geometry is copied once when out has none); diag (may be NULL) the
 * diagnostics.  o NULL = defaults.  On error out and diag are left as they
 * were before the call (diag zeroed).
 * Errors: GMSS_E_ARG — NULL or inconsistent sizes, non-finite input, ni
 *   mismatch, 1 + M_l <= 0 (names the LV mode and the value), or so small
 *   that an elastic mode's xi1 = xi_l/sqrt(1 + M_l) >= 1 (names both),
 *   rigid count != expected (strict), non-uniform spacecraft damping with xi_v0 < 0,
 *   a weighting table that does not cover a frequency, WEIGHTED without a
 *   table, QSRSS as a spacecraft rule, tuning range empty or too fine,
 *   want_members with a spacecraft mode that has no member forces (an
 *   elemres block whose nmode != S, a NaN force), want_grids without
 *   shapes, a listed grid missing from the shapes, truncation data of the
 *   wrong size;
 * GMSS_E_LIMIT — sizes above GM_BOUND_MAX_*; errors of pair.h / srs.h with
 * the (s, l) pair or LV mode prefixed; GMSS_E_NOMEM. */
int bound_run(const gm_bound_lv *lv, const gm_bound_sc *sc, int32_t ncase,
              const gm_bound_case *cases, const gm_bound_opts *o,
              gm_results *out, gm_bound_diag *diag, gm_err *e);

/* ---- issue 16: the interface force and moment as bounded items --------
 *
 * The force F_i(t) the launch vehicle exerts on the spacecraft at the
 * interface (n_i components in the interface frame; the spacecraft exerts
 * -F_i(t) on the LV, same peak):
 *     F_i = M_ii Rdd_i + sum_s m_is qdd_s                 (Newton, [R-4])
 * The spacecraft's modal equation qdd_s + 2 xi_s omega_s qd_s +
 * omega_s^2 q_s = -m_si Rdd_i removes qdd_s and with it the cancellation
 * between the two terms (a spacecraft mode's own mass m_is m_si is in
 * both):
 *     F_i = M_res Rdd_i - sum_s m_is (omega_s^2 q_s + 2 xi_s omega_s qd_s)
 * M_res = M_ii - sum_s m_is m_si.  The bound, per component a:
 *     F_a <= C_s( |m_as| omega_s^2 sqrt(1 + 4 xi_s^2) W_s Q_s )
 *            + || M_res,ab Rdd_b ||_b
 * C_s the case's rule over spacecraft modes (ABS, RSS, WEIGHTED with W_s
 * = W(f_s)), ||.||_b RSS (ABS when the SC rule is ABS) with the case's
 * Rdd_i of the truncation corrections (opts.rdd_rule).  sqrt(1 + 4 xi^2)
 * is the amplitude of omega^2 q + 2 xi omega qd for a harmonic q of
 * amplitude Q_s.  The residual part is present whether or not truncation
 * corrections are on (it is the rigidly carried mass of the modes left
 * out; 0 when every mode is kept).
 *   Q_s   [S]  the case's Q_s BEFORE any static part (bound_add_static
 *              adds |q_s0| to cd->Q_s: call this first)
 *   Rdd   [ni] the case's interface acceleration (bound_case_rdd)
 *   F, F_modal, F_res [ni] the bound and its two parts (F_modal, F_res may
 *              be NULL).
 * Errors: GMSS_E_ARG (NULL, sizes, non-finite input, a weight table that
 * does not cover f_s). */
int bound_interface_force(const gm_bound_sc *sc, const gm_bound_opts *o,
                          gm_bound_comb sc_rule, const double *Q_s,
                          const double *M_res, const double *Rdd, double *F,
                          double *F_modal, double *F_res, gm_err *e);

/* The interface acceleration Rdd_i [ni] bound_run used for case k's
 * truncation corrections: opts.rdd_rule over d's [J-41] values and the
 * M0-loaded peak, raised to d->Rdd_dyn (the modes left out respond
 * dynamically, doc/bounds.md "Truncated spacecraft: dynamic residual"). */
void bound_case_rdd(const gm_bound_diag *d, gm_bound_rdd rule, int32_t k,
                    double *Rdd);

/* The static part of the interface force of an event that starts loaded:
 * F[a] += |(M_ii Rdd0)_a| (the quasi-static state has qdd_s = 0, so F_i0 =
 * M_ii Rdd0 exactly, the truncated modes included). */
void bound_interface_add_static(int32_t ni, const double *M_ii,
                                const double *Rdd0, double *F);

/* ---- issue 15: the static part of an event that starts loaded ----------
 *
 * An event that starts in a quasi-static equilibrium (engine cut-off from a
 * steady thrust) is bounded in two parts: bound_run on the CHANGE from the
 * initial state (Qdd_l(t) - Qdd_l(0): the impulse idealisation of v0 and
 * the spectra assume a start from rest), plus the exact static response
 * of the coupled system under the initial loads, added in absolute value
 * (|static + dynamic| <= |static| + dynamic bound).  This step adds it to
 * one case's results; it is separate from bound_run and changes nothing
 * when q_s0 and Rdd0 are zero.
 *   q_s0  [S]   the spacecraft's static modal coordinates (the coupled
 *               quasi-static state, transient.h gm_tr_coupled_static)
 *   Rdd0  [ni]  the steady interface acceleration of that state
 * Adds, per item:
 *   Q_s                    |q_s0|                         (cd->Q_s)
 *   member loads (block b) |sum_s (C_ab phi_bs) q_s0|, or with the
 *                          truncation data of block b (opts truncation on,
 *                          sc->ltm_static[b]) the full static load
 *                          |LTM_static Rdd0| (the truncated modes' quasi-
 *                          static part included; LTM_static has the sign
 *                          of sum_s C phi_s m_si / omega_s^2 and
 *                          q_s0 = -m_si Rdd0 / omega_s^2)
 *   displacements          |sum_s phi_bs q_s0|
 *   accelerations          the steady absolute acceleration
 *                          |phi_bR Rdd0| when the acceleration bound is
 *                          absolute (truncation on and sc->phi_R_pt), else
 *                          nothing (the static relative acceleration is 0)
 * Non-linear (NAN) and label components are left as they are.  *added_max
 * (may be NULL) receives the largest value added to a member load.
 * Errors: GMSS_E_ARG (NULL, sizes, a result block that matches no block of
 * sc->modes, non-finite q_s0 or Rdd0). */
int bound_add_static(const gm_bound_sc *sc, int truncation,
                     const double *q_s0, const double *Rdd0,
                     gm_resultset *rs, gm_bound_case_diag *cd,
                     double *added_max, gm_err *e);

/* ---- issue 16, session 12: the expected over-prediction (doc/bounds.md
 * "Expected conservatism") ----
 * With the response floor the run holds, per item, the envelope Y of the
 * coupled transient of the recovered LV + M0 and every spacecraft mode
 * (core/massive.h RF-2; >= the exact coupled peak gmss verify computes).
 * bound / Y over the member loads estimates bound / exact peak from below:
 * its median is what gmss verify would measure, before verify is run.
 * GM_BOUND_MEDIAN_WARN: the member-load median above which the run warns
 * that the bounds are that conservative (issue 16's goal, 2.5).  Measured
 * on bench/conservatism.py's problems with the job defaults (paper, QS+RSS,
 * RSS, floors; median over Y / median over verify): default, offset,
 * cutoff and inertia below it, tuned, resonant and heavy above it
 * (doc/conservatism.md "Expected conservatism"). */
#define GM_BOUND_MEDIAN_WARN 2.5

typedef struct gm_bound_overpred {
    double median;    /* median over the items of bound / Y (NAN: none) */
    int32_t nitem;    /* items with Y > 0 */
    int32_t s;        /* the massive mode (mass share >= GM_BOUND_MASSIVE_
                         SHARE) with the largest share x Q_s / Q_s,massive:
                         the one that carries the over-prediction; -1 none
                         (no massive-mode floor) */
    double s_ratio;   /* its Q_s / Q_s,massive (the floor = its coupled-
                         transient peak envelope) */
    double s_share;   /* its largest m_si^2 / M_ii(i,i) */
    int32_t s_dir;    /* that direction i (0-based) */
    double f_s_hz;    /* its frequency */
    int32_t l;        /* its dominant LV term (column, diag.dom_l); -1 */
    int32_t l_rigid;  /* 1: l is the rigid-body subspace's term */
    double l_frac;    /* Q_sl^2 / sum_l Q_sl^2 of that term */
    double f_l_hz;    /* its corrected frequency omega1_l / 2 pi (0 rigid) */
} gm_bound_overpred;

/* The expected over-prediction of case k of d: the median of ratio[0..n)
 * (bound / Y per item, finite, > 0; sorted in place) and the massive mode
 * that carries it, with its dominant LV term.  sc gives the frequencies and
 * m_si, M_ii.  Errors: GMSS_E_ARG (NULL, k out of range). */
int gm_bound_overpred_eval(const gm_bound_diag *d, int32_t k,
                           const gm_bound_sc *sc, double *ratio, size_t n,
                           gm_bound_overpred *o, gm_err *e);


/* ---- issue 16, session 13: where the dominant term's over-prediction
 * comes from (doc/conservatism.md "Per-term measurement") ----
 * For spacecraft mode s and its LV term l (an elastic column, or the
 * rigid-body subspace's column d->rigid_col) of case k:
 *   Q_case    Q_sl of the case (its form, at its design alpha);
 *   Q_paper, Q_exact  in the paper and the exact (impulse) forms
 *             from the same pair parameters and v0 (elastic l only;
 *             NAN for the rigid-body term and for a degenerate cluster's
 *             head, whose parameters are the cluster's);
 *   Q_forced  max_t |q_s(t)| of the pair ALONE driven by the LV + M0
 *             modal forcing F_l(t) itself instead of v0: the coupled
 *             equations of transient.h with LV mode l (or every rigid-body
 *             mode) and spacecraft mode s only, the spacecraft's rigid
 *             mass the residual mass plus mode s's, M_res + m_is m_si
 *             ([R-7]: the pair's own system, [R-14]), component-mode
 *             damping, cp's initial state (PT-1);
 *   R, mu, v0 the pair parameters (elastic l; NAN rigid);
 *   f_peak_hz the frequency of l's v0 spectrum peak A^P_l (0 rigid).
 * So Q_case / Q_forced is what the impulse picture (v0 from the spectrum
 * peak, [R-29]) adds over the pair's own forced response, Q_forced /
 * (the coupled peak of q_s) what the pair's isolation adds.  cp: the
 * coupled system of gmss verify (L + S), F: its forcing, L x nt (ld ldf).
 * A multi-point interface (cp->K_bb) gives Q_forced = NAN.
 * Errors: GMSS_E_ARG (NULL, s, l or k out of range), the transient's. */
typedef struct gm_bound_pair_terms {
    double Q_case, Q_paper, Q_exact, Q_forced;
    double R, mu, v0, f_peak_hz;
} gm_bound_pair_terms;

int gm_bound_pair_terms_eval(const gm_bound_diag *d, int32_t k,
                             const gm_bound_sc *sc,
                             const struct gm_tr_coupled *cp,
                             const double *F, size_t ldf, double dt,
                             size_t nt, int32_t s, int32_t l,
                             gm_bound_pair_terms *o, gm_err *e);

#endif
