/* massive.h — issue 16: the massive-mode floor of the spacecraft
 * modal coordinates q_s (doc/bounds.md "Massive-mode floor").
 *
 * The pair bounds and the base-drive floor (bound.h opts.base_floor) drive
 * each spacecraft mode by the interface acceleration of the LV loaded by
 * the rigid mass M0.  A high spacecraft mode carrying much of the
 * spacecraft's mass (the sample's mode 50, 746 Hz, 11 % of the T3 mass)
 * is driven by the COUPLED interface acceleration, which carries its own
 * feedback and that of the lower modes: both bounds stayed at 0.07 -
 * 0.25 of its exact coupled peak (doc/conservatism.md).
 *
 * The default rule (gm_massive_floor_exact, MF-3; doc/bounds.md): the peak
 * of q_s in the exact coupled transient of the LV + M0 modes and ALL the
 * spacecraft's modes, from the LV + M0 modal forcing, over the
 * spacecraft's frequencies x {1, 1 - detune, 1 + detune}.
 *
 * The measured alternative kept for the record (gm_massive_floor, MF-1):
 * for every spacecraft mode s, the coupled equations of the LV + M0 modes
 * with
 *   - the band B(s) = { s' : omega_s / beta <= omega_s' <= omega_s beta }
 *     of spacecraft modes kept as coordinates (s itself always),
 *   - the modes below the band (omega_s' < omega_s / beta) decoupled: at
 *     omega_s they move with their own resonance, not with the interface,
 *     and their effective mass m_is' m_s'i leaves the interface,
 *   - the modes above it rigid: their effective mass stays in
 *       M_ii(s) = M_ii - sum_{omega_s' < omega_s / beta} m_is' m_s'i
 *     (the spacecraft's apparent mass at omega_s, [R-7] with the lower
 *     modes released),
 * as the response y = x - {Q_u; 0} to the uncoupled LV + M0 interface
 * acceleration Rdd_u(t) = Psi Qdd_u(t) (the bound's own input, lv->Qdd):
 *   M y'' + C y' + K y = -[Psi^T (M_ii(s) - M0); m_B i] Rdd_u(t)   (MF-1)
 * with M, C, K those of gm_tr_coupled_build for (L + |B(s)|) coordinates;
 * the q_s of the coupled system is y_s (the uncoupled q is 0).
 *   Q_s,massive = max_t |y_s(t)|                                  (MF-2)
 * With every spacecraft mode in the band (beta = 0 here: "all") MF-1 is
 * the exact coupled transient of gmss verify, rewritten about the
 * uncoupled response (tests/test_bound.c checks it against
 * gm_tr_coupled_run from the modal forcing; the sampled Qdd_u, linear
 * between samples, costs ~ (omega dt)^2 / 12).  It does not bound the
 * sample's 746 Hz mode with any band that releases the lower modes
 * (0.095): their feedback is what drives it (doc/bounds.md).
 *
 * Initial state: at rest, or (start_static) the quasi-static state of
 * MF-1 under Rdd_u(0) (gm_tr_static_state), for an event that starts
 * loaded.
 *
 * Cost: MF-3 one coupled transient of L + S coordinates per alpha; MF-1
 * one of L + |B(s)| per mode (the modal path of gm_tr_lti2_run_ex); run
 * in parallel (OpenMP).
 */
#ifndef GM_MASSIVE_H
#define GM_MASSIVE_H
#include "bound.h"
#include "error.h"
#include "transient.h"

typedef struct gm_massive_opts {
    double beta;      /* band half-width ratio >= 1; 0 = every mode in the
                         band (the exact coupled transient) */
    int keep_lower;   /* 1: every mode below the band is kept too (the
                         band is [0, omega_s beta]) */
    double detune;    /* tuning envelope: the peak over the spacecraft's
                         frequencies x {1, 1 - detune, 1 + detune}; 0 =
                         nominal only */
    int start_static; /* 1: start from the quasi-static state under
                         Rdd_u(0); 0: at rest */
    int max_threads;  /* 0: OpenMP default, 1: serial, n: cap */
} gm_massive_opts;

/* Qm[s] (S) = MF-2 for every spacecraft mode.  lv->Qdd is the M0-loaded
 * LV's modal acceleration (bound.h gm_bound_lv).  Errors: GMSS_E_ARG (NULL,
 * sizes, beta < 1 and not 0, a coupled mass matrix not positive definite:
 * the m_si inconsistent with M_ii), GMSS_E_NUMERIC, GMSS_E_NOMEM; the
 * message names the spacecraft mode. */
int gm_massive_floor(const gm_bound_lv *lv, const gm_bound_sc *sc,
                     const gm_massive_opts *mo, double *Qm, gm_err *e);

/* The default rule (beta = 0 with the forcing): Qm[s] = max over alpha in
 * {1, 1 - detune, 1 + detune} of the peak |q_s| of the exact coupled
 * transient gm_tr_coupled_run(cp with omega_s x alpha, F) — the system and
 * forcing gmss verify integrates (cp and F exactly as it builds them, so
 * that alpha = 1 is the same computation).  cp->S == S, F: L x nt (ld L)
 * the LV + M0 modal forcing.  Errors: as gm_tr_coupled_run, the
 * message naming alpha. */
int gm_massive_floor_exact(const gm_tr_coupled *cp, double dt, int64_t nt,
                           const double *F, double detune, int max_threads,
                           double *Qm, gm_err *e);

/* The response floor (issue 16, doc/bounds.md "Response floor"): the same
 * coupled transients as gm_massive_floor_exact, recording besides q_s the
 * peaks of p linear outputs of the coupled coordinates x = {Q; q}
 *   y_r(t) = Cx(r,:) x(t) + Ca(r,:) x''(t)                       (RF-1)
 * (member loads, displacements, accelerations, interface forces: the maps
 * gmss verify builds), and their envelope over alpha
 *   Y_r = max_alpha max_t |y_r(t)|                                (RF-2)
 * Cx, Ca p x (L + S) (ld ldc >= p), either may be NULL. */
typedef struct gm_massive_map {
    size_t p;
    const double *Cx, *Ca;
    size_t ldc;
} gm_massive_map;

/* gm_massive_floor_exact, plus (map not NULL) Ym[p] = RF-2.  Errors: as
 * gm_massive_floor_exact; GMSS_E_ARG for a bad map.  Since session 12 the
 * envelope is over BOTH damping conventions (gm_massive_floor_exact_conv
 * with GM_MASSIVE_DAMP_BOTH), so gm_massive_floor_exact too, and every
 * Qm and Ym is raised by the relative margin GM_MASSIVE_FLOOR_ROUND
 * (MF-5): a floor that reproduces a peak exactly is then >= it and not a
 * coin toss of the last digits. */
/* MF-5: the floors are exact transients of the recovered system; on the
 * sample's problems the system-mode run reproduces the physical model's
 * peaks to 1.9e-7 with the exact LV + M0 modes (tests/test_physref.c) and
 * the recovered modal accelerations carry 1.4e-9 (doc/recovery.md), while
 * the floor equal to the physical peak came out at 0.999999998 of it
 * (inertia, bench/physref.py).  1e-6 covers both with a factor 5 and
 * moves no load by a figure an analyst reads. */
#define GM_MASSIVE_FLOOR_ROUND 1e-6
int gm_massive_floor_exact_ex(const gm_tr_coupled *cp, double dt, int64_t nt,
                              const double *F, double detune, int max_threads,
                              const gm_massive_map *map, double *Qm,
                              double *Ym, gm_err *e);

/* Issue 16, session 12: the two damping conventions of a coupled system
 * built from damped component modes (doc/verification.md "Two damping
 * conventions").  COMPONENT: each LV + M0 and spacecraft mode keeps its
 * own ratio, C = diag(2 xi_l Omega_l, 2 xi_s omega_s) in x = {Q; q} (what
 * gmss verify integrates; non-classical).  SYSTEM (MF-4): every undamped
 * coupled mode k gets the modal-strain-energy average of the component
 * ratios,
 *   zeta_k = sum_j xi_j K_jj y_jk^2 / sum_j K_jj y_jk^2,
 *   C = M Y diag(2 zeta_k w_k) Y^T M        (classical damping)
 * — with one ratio everywhere, that ratio on every coupled mode, as a
 * coupled loads analysis in system modes (and the sample generator's
 * physical model) damps them.  Measured (doc/verification.md): on the
 * sample's problems the two differ by up to 7 % in the peaks of q_s and
 * 3 % in those of the interface acceleration (component / system-mode
 * peaks 0.928 .. 1.026 and 0.968 .. 1.017), in either direction; the
 * floors take the larger of the two.
 * conv: GM_MASSIVE_DAMP_COMPONENT, _SYSTEM or _BOTH (the envelope over
 * both).  info (may be NULL): with _BOTH, how much the system-mode runs
 * raised the component envelope at most (q_raise over q_s, y_raise over
 * the map's rows, >= 1) and where (q_worst, y_worst: 0-based, -1 none). */
enum { GM_MASSIVE_DAMP_COMPONENT = 1, GM_MASSIVE_DAMP_SYSTEM = 2,
       GM_MASSIVE_DAMP_BOTH = 3 };
typedef struct gm_massive_info {
    double q_raise, y_raise;
    long q_worst, y_worst;
} gm_massive_info;
int gm_massive_floor_exact_conv(const gm_tr_coupled *cp, double dt,
                                int64_t nt, const double *F, double detune,
                                int max_threads, const gm_massive_map *map,
                                int conv, double *Qm, double *Ym,
                                gm_massive_info *info, gm_err *e);

#endif
