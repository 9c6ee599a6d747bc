/* sample.h — the project's own sample problem (issue 3), built from physics.
 *
 * A self-consistent coupled-loads test case whose answers come from the
 * structural models themselves, never from the method under test:
 *
 *   LV        3-D free-free stick (stick.h), x = 0 (engine, bottom) ... 30 m
 *             (top = interface), four stages of different stiffness and mass,
 *             16 nodes / 96 DOF, about 56 t.
 *   dummy     a simple 3-D beam + tip mass cantilevered at the interface
 *             (one element: 6 cantilevered modes), about 1.6 t.
 *   new SC    a richer 3-D frame: central tube with three decks, two antenna
 *             booms, a top mast and a strut-mounted tank (10 o-set nodes,
 *             60 cantilevered modes); its beam elements' forces per mode are
 *             recovered as NASTRAN-CBAR-layout element forces.
 *   composite LV + elastic dummy, free-free (what the LV side delivers).
 *   event     thrust transient (ramp to a plateau + oscillation near the mode
 *             the thrust excites most + small lateral load) at the engine
 *             grid; composite modal histories from an exact modal solution.
 *   refs      direct eigen-solutions of LV + dummy rigid mass and LV alone
 *             (interface shapes), and the exact coupled transient of LV + new
 *             SC (peaks of q_s, member forces, interface accelerations).
 *
 * Both spacecraft are modelled with NO mass on the interface node (its
 * separation-ring mass is booked on the LV side), so the effective masses of
 * all their cantilevered modes sum exactly to their rigid mass M_ii and
 * Appendix C (method.md §2) sees exactly the dummy the composite carries.
 *
 * Units: SI (kg, m, s, N, rad).  DOF order per node T1 T2 T3 R1 R2 R3 in the
 * basic frame (x along the LV axis).  Mode shapes are unit modal mass.
 *
 * Ownership: sample_build fills a gm_sample whose every pointer it owns;
 * sample_free releases them.  On error the sample is left freed and zeroed.
 * No global state; thread-safe across distinct samples.
 */
#ifndef GM_SAMPLE_H
#define GM_SAMPLE_H

#include <stdint.h>

#include "error.h"
#include "modeset.h"
#include "stick.h"

/* Rigid-body mode threshold (method.md §4): modes below 0.01 Hz are rigid. */
#define GM_SAMPLE_RIGID_HZ 0.01
/* Every kept composite mode must have at least this many samples per period
 * (the SRS of method.md §3 warns below 10). */
#define GM_SAMPLE_MIN_SAMPLES_PER_PERIOD 10.0

/* Variants of the sample (issue 6: conservatism on more than one problem).
 * Every variant keeps the LV, the dummy, the composite and the event of the
 * default sample unchanged; only the new spacecraft differs:
 *   DEFAULT  the sample as documented in doc/sample.md.
 *   HEAVY    every new-SC mass and inertia (point masses, rhoA, rhoIx) AND
 *            every section stiffness (EA, EI, GJ) scaled by the same factor
 *            f, chosen so that the method §10 mass ratio
 *            ||M_ii,new||_F / ||M_RR||_F (M_RR: the LV's rigid mass about
 *            the interface) equals GM_SAMPLE_HEAVY_MASS_RATIO.  Frequencies
 *            and mode shapes' form are unchanged (K and M scale together);
 *            only the mass changes.
 *   TUNED    every new-SC section stiffness scaled by c^2 (masses kept), so
 *            that the SC mode with the largest axial (T1) effective mass
 *            lands at (1 + GM_SAMPLE_TUNED_OFFSET) x the LV + M0 mode
 *            (M0 = the dummy's rigid mass) the thrust oscillation drives:
 *            among elastic LV + M0 modes whose interface |Psi_T1| is at
 *            least 10 % of the largest, the one nearest osc_hz.
 *   CUTOFF   (issue 15) the default models with an event that does NOT
 *            start at rest: engine cut-off.  Up to GM_SAMPLE_CUTOFF_T the
 *            thrust (plateau `thrust`) and the steady side load T3
 *            (lat_amp/2 of it) have acted for a long time: the structure is
 *            in its quasi-static equilibrium (steady rigid-body
 *            acceleration, every elastic mode at its static deflection),
 *            which is the initial state of every modal history (composite
 *            and coupled reference alike: each mode starts at f(0)/omega^2,
 *            velocity 0).  Then the thrust falls to 0 over rise_time
 *            (half-cosine) with a shutdown oscillation of osc_amp at osc_hz
 *            (amplitude 4 osc_amp r (1 - r) of the plateau, r the remaining
 *            fraction) and a lateral T2 load lat_amp (1 - r) sin at lat_hz
 *            starting at the cut.  The histories start at t = 0 in the
 *            loaded state: q_c(0) = F_c(0)/omega_c^2 (elastic), qd_c(0) = 0,
 *            qdd_c(0) = the steady rigid-body acceleration (rigid modes).
 *   OFFSET   an asymmetric spacecraft: the +y antenna (grid 306) and its
 *            boom GM_SAMPLE_OFFSET_FACTOR times heavier and stiffer (its
 *            own frequency kept), which moves the centre of gravity about
 *            0.7 m off the axis (issue 16).
 *   INERTIA  every new-SC roll inertia (point masses' Ix, the tube's
 *            rhoIx) and the tube's torsion stiffness GJ scaled by the same
 *            factor, chosen so that the spacecraft's roll inertia about
 *            the interface, M_ii(R1,R1), is GM_SAMPLE_INERTIA_RATIO times
 *            the LV's, M_RR(R1,R1) (issue 16: a roll mode of such a
 *            spacecraft was under-bounded by every rule).
 *   RESONANT the event changes, not the spacecraft: the thrust and lateral
 *            oscillations sit exactly on LV + M0 (M0 = the dummy's rigid
 *            mass) modes: those nearest the default event's oscillation
 *            frequencies among the modes whose interface T1 (thrust) / T2
 *            (lateral) shape is at least 10 % of the largest, with
 *            GM_SAMPLE_RESONANT_OSC / _LAT of the plateau, sustained over
 *            the whole event (a forced resonance, not an impulse).
 *   TRUNCATED the default models; only the new spacecraft's modes as
 *            DELIVERED (sc_modes, sc_modes_tab: newsc_modes.*) are cut to
 *            the lowest GM_SAMPLE_TRUNCATED_FRACTION of them (12 of 60,
 *            up to 39.6 Hz), its rigid mass, LTM run and every reference
 *            (the physical coupled transient: all DOF) unchanged: a
 *            truncated spacecraft whose truncation corrections can be
 *            measured against the exact all-mode response (issue 16). */
typedef enum gm_sample_variant {
    GM_SAMPLE_DEFAULT = 0,
    GM_SAMPLE_HEAVY = 1,
    GM_SAMPLE_TUNED = 2,
    GM_SAMPLE_CUTOFF = 3,
    GM_SAMPLE_OFFSET = 4,
    GM_SAMPLE_INERTIA = 5,
    GM_SAMPLE_RESONANT = 6,
    GM_SAMPLE_TRUNCATED = 7
} gm_sample_variant;
#define GM_SAMPLE_NVARIANT 8
/* TRUNCATED: the fraction of the new spacecraft's modes delivered (rounded
 * up), the "20 % of its modes". */
#define GM_SAMPLE_TRUNCATED_FRACTION 0.2
/* Time of the engine cut-off of the CUTOFF variant, s. */
#define GM_SAMPLE_CUTOFF_T 0.1
#define GM_SAMPLE_HEAVY_MASS_RATIO 0.1
#define GM_SAMPLE_TUNED_OFFSET 0.01
#define GM_SAMPLE_OFFSET_FACTOR 20.0
#define GM_SAMPLE_INERTIA_RATIO 10.0
#define GM_SAMPLE_RESONANT_OSC 0.05
#define GM_SAMPLE_RESONANT_LAT 0.02

/* "default", "heavy", "tuned", "cutoff", "offset", "inertia", "resonant",
 * "truncated" (NULL for an unknown value). */
const char *sample_variant_name(int variant);
/* The variant of a name (case-insensitive), -1 if unknown. */
int sample_variant_parse(const char *name);

/* Fixed model sizes (the sample is one problem, not a family). */
#define GM_SAMPLE_LV_NODES 16
#define GM_SAMPLE_SC_NODES 11          /* new SC, interface node included */
#define GM_SAMPLE_SC_ELEMS 10
#define GM_SAMPLE_MAX_PMASS 40

/* Grid ids in the written files. */
#define GM_SAMPLE_LV_GRID0 101         /* LV node k is grid 101 + k */
#define GM_SAMPLE_DUMMY_TIP_GRID 201
#define GM_SAMPLE_SC_GRID0 301         /* new SC node k >= 1 is grid 300 + k */
#define GM_SAMPLE_SC_EID0 3001         /* new SC element j is CBAR 3001 + j */

typedef struct gm_sample_opts {
    double dt;          /* time step, s (default 2e-4: 10 samples per period
                           up to 500 Hz; the composite's top mode is below) */
    double duration;    /* event length, s (default 1.0) */
    double zeta;        /* modal damping ratio of every mode of every model
                           (composite, dummy, new SC, coupled) (0.01) */
    double thrust;      /* thrust plateau, N (8e5) */
    double rise_time;   /* thrust rise (half-cosine 0 -> plateau), s (0.08) */
    double osc_amp;     /* thrust oscillation, fraction of plateau (0.03) */
    double osc_hz;      /* its frequency; 0 = auto: 0.98 x the elastic
                           composite mode with the largest product of
                           engine T1 and interface T1 motion */
    double lat_amp;     /* lateral oscillating load T2, fraction (0.01);
                           a steady T3 side load of lat_amp/2 goes with it */
    double lat_hz;      /* its frequency; 0 = auto: 1.02 x the elastic
                           composite mode with the largest product of
                           engine T2 and interface T2 motion */
    int variant;        /* gm_sample_variant (GM_SAMPLE_DEFAULT) */
} gm_sample_opts;

/* Fill o with the defaults above. */
void sample_opts_default(gm_sample_opts *o);

/* A lumped mass at a node: m on the three translations, Ix Iy Iz on the
 * rotations about the basic axes. */
typedef struct gm_sample_pmass {
    int node;
    double m, Ix, Iy, Iz;
} gm_sample_pmass;

/* A 3-D beam element of the new spacecraft between nodes a and b.  Local
 * frame: e1 along a->b, e3 = e1 x vref / |.|, e2 = e3 x e1; R holds e1, e2,
 * e3 as rows (u_local = R u_basic).  Section fields as gm_beam_section, EIz
 * in plane 1 (e1-e2), EIy in plane 2 (e1-e3). */
typedef struct gm_sample_elem {
    int32_t eid;
    int a, b;
    gm_beam_section sec;
    double vref[3];
    double L;          /* length (filled by sample_build) */
    double R[9];       /* row-major 3x3 (filled by sample_build) */
} gm_sample_elem;

typedef struct gm_sample {
    gm_sample_opts opts;          /* as used (auto frequencies filled in) */

    /* ---- inputs of the models (so tests can hand-sum them) ---------- */
    double lv_x[GM_SAMPLE_LV_NODES];
    gm_beam_section lv_sec[GM_SAMPLE_LV_NODES - 1];
    int lv_npm;
    gm_sample_pmass lv_pm[GM_SAMPLE_MAX_PMASS];
    int lv_engine_node, lv_iface_node;      /* 0 and 15 */
    double iface_xyz[3];                    /* (30, 0, 0) */
    double dummy_x[2];                      /* interface, tip */
    gm_beam_section dummy_sec;
    gm_sample_pmass dummy_tip;              /* node 1 */
    double sc_xyz[GM_SAMPLE_SC_NODES][3];   /* node 0 = interface */
    gm_sample_elem sc_elem[GM_SAMPLE_SC_ELEMS];
    int sc_npm;
    gm_sample_pmass sc_pm[GM_SAMPLE_MAX_PMASS];

    /* ---- models ------------------------------------------------------ */
    gm_stick lv;          /* LV alone, free-free */
    gm_stick dummy;       /* dummy, interface node massless */
    gm_stick newsc;       /* new SC frame (x = node x; K, M dense), node 0
                             massless */
    gm_stick composite;   /* lv then dummy tip (stick_attach) */
    gm_stick coupled;     /* lv then new SC nodes 1.. (stick_attach) */
    int coupled_sc_node[GM_SAMPLE_SC_NODES]; /* new SC node -> coupled node */
    double lv_Mrr[36];    /* LV rigid mass about the interface, phi_R^T M phi_R */

    /* ---- composite modes: C = composite.ndof, all kept ---------------- */
    int ncomp;
    int comp_nrigid;      /* 6 */
    double *comp_lambda;  /* [C] (rad/s)^2 ascending */
    double *comp_phi;     /* composite.ndof x C column-major, unit modal mass */
    double *comp_zeta;    /* [C] */
    gm_modeset comp_modes;/* shapes at the LV grids 101..116 (interface 116) */

    /* ---- spacecraft cantilevered data (interface DOFs = node 0) -------- */
    gm_cantilever dummy_cant;   /* all 6 modes */
    gm_cantilever sc_cant;      /* all 60 modes */
    gm_modeset sc_modes;        /* shapes at grids 116, 301..310 + CBAR
                                   element forces per mode (elemres[0]) */
    gm_results sc_ltm;          /* the LTM run of the new SC (method §1.4):
                                   6 static result sets, subcase j (1..6 =
                                   T1..R3) under the inertial loads
                                   -(M_oo phi_R + M_oi) e_j of a unit
                                   interface acceleration in +j (K_oo
                                   solve, not the modes): displacements at
                                   116, 301..310 and the CBAR forces, the
                                   layout of sc_modes */

    /* ---- event and composite modal response (tables: column 0 "time") */
    gm_table event_force;    /* time, F_T1, F_T2, F_T3 at the engine grid */
    gm_table event_qddot;    /* time, qdd_1 .. qdd_C */
    gm_table event_q;        /* time, q_1 .. q_C */
    gm_table event_qdot;     /* time, qd_1 .. qd_C */

    /* ---- tables for the analyst (see samples/README.md) ------------- */
    gm_table comp_summary;   /* mode, freq_hz, eigenvalue, genmass, zeta */
    gm_table dummy_modes;    /* mode, freq_hz, eigenvalue, zeta, m_T1..m_R3 */
    gm_table dummy_mass;     /* 6 x 6 M_ii about the interface */
    gm_table sc_modes_tab;   /* as dummy_modes, new SC */
    gm_table sc_mass;        /* 6 x 6 */

    /* ---- references ----------------------------------------------------- */
    gm_table ref_lv_m0_dummy; /* mode, freq_hz, eigenvalue, phi_T1..phi_R3 */
    gm_table ref_lv_m0_zero;  /* same, M0 = 0 (LV alone) */
    gm_table ref_qs_peaks;    /* mode, freq_hz, peak_abs_q, time_of_peak */
    gm_table ref_member_peaks;/* eid, peak |BM1A| ... |TRQ| (8) */
    gm_table ref_iface_accel; /* comp (1..6), peak_abs_accel, time_of_peak */

    /* ---- the variant (opts.variant) ------------------------------------ */
    double sc_mass_scale;     /* factor on every new-SC mass (1 default) */
    double sc_stiff_scale;    /* factor on every new-SC section stiffness */
    double sc_roll_scale;     /* INERTIA: factor on the roll inertias and the
                                 tube's GJ (1 otherwise) */
    double mass_ratio;        /* ||sc M_ii||_F / ||lv_Mrr||_F (every variant) */
    int sc_nkept;             /* new-SC modes in sc_modes / sc_modes_tab
                                 (TRUNCATED: the lowest 20 %; else all) */
    int tuned_sc_mode;        /* TUNED: 1-based SC mode placed (0 otherwise) */
    int tuned_lv_mode;        /* TUNED: 1-based row of ref_lv_m0_dummy */
    double tuned_sc_hz, tuned_lv_hz; /* their frequencies after tuning */

    double build_seconds;     /* wall time of sample_build (CLOCK_MONOTONIC) */

    /* ---- the new spacecraft's grid point weight generator output ------- */
    gm_gpwg sc_gpwg;          /* about the basic origin (reference point 0),
                                 by sample_gpwg: what a NASTRAN run of the
                                 frame with PARAM,GRDPNT,0 prints (OGPWG) */
} gm_sample;

/* Build the whole sample.  o may be NULL (defaults).  out is overwritten.
 * Errors: GMSS_E_ARG (non-finite or non-positive dt, duration, thrust,
 * rise_time; negative amplitudes; zeta outside [0, 1); a kept composite mode
 * with fewer than GM_SAMPLE_MIN_SAMPLES_PER_PERIOD samples per period — the
 * message names the mode and the largest dt allowed; more than 2e6 samples;
 * an unknown variant), GMSS_E_NUMERIC (an eigen-solution failed, or a
 * free-free model did not come out with exactly 6 rigid-body modes),
 * GMSS_E_NOMEM. */
int sample_build(const gm_sample_opts *o, gm_sample *out, gm_err *e);

/* The grid point weight generator of the new spacecraft frame (what
 * NASTRAN's GPWG computes), by summation over its nodes: each node n at
 * sc_xyz[n] with its 6 x 6 mass block M_n of newsc.M (the frame's mass is
 * node-lumped: no terms between nodes) contributes D_n^T M_n D_n, D_n =
 * [I -[d_n x]; 0 I] the rigid motion of the node for a unit motion of the
 * reference point, d_n = sc_xyz[n] - ref_xyz:  MO = sum_n D_n^T M_n D_n
 * (basic frame, row-major = column-major: symmetric).  Then, as NASTRAN:
 * S = I (the translational mass is isotropic), mass[k] = MO(k,k), the
 * centre of gravity relative to the reference point per direction (X: 0,
 * -MO(0,5)/m, MO(0,4)/m; Y: MO(1,5)/m, 0, -MO(1,3)/m; Z: -MO(2,4)/m,
 * MO(2,3)/m, 0), I(S) = the inertia tensor about the centre of gravity
 * (MO's rotational block less m (|c|^2 I - c c^T)), I(Q) its eigenvalues
 * ascending and Q its eigenvectors (columns, row-major 3 x 3).  Not from
 * the cantilever's M_ii: the comparison with it is a test.  ref_point goes
 * into g->ref_point (0 = the basic origin).  Errors: GMSS_E_ARG (NULL, a
 * mass term between two nodes), GMSS_E_NUMERIC (the 3 x 3 eigen-solution
 * failed). */
int sample_gpwg(const gm_sample *s, const double ref_xyz[3],
                int32_t ref_point, gm_gpwg *g, gm_err *e);

/* Release everything sample_build allocated and zero s (NULL is fine). */
void sample_free(gm_sample *s);

/* Exact response of one modal SDOF  qdd + 2 zeta omega qd + omega^2 q = f(t)
 * from rest, f piecewise linear between samples f[k] at t = k dt (first-
 * order hold; no step-size error).  omega < 2 pi GM_SAMPLE_RIGID_HZ is a
 * rigid-body mode: qdd = f.  q, qd, qdd: caller-allocated [nt] each, written
 * with stride `stride` (element k at [k*stride]).  No errors (the caller
 * checks omega >= 0, 0 <= zeta < 1, dt > 0). */
void sample_sdof_foh(double omega, double zeta, double dt, long nt,
                     const double *f, long fstride, double *q, double *qd,
                     double *qdd, long stride);

/* sample_sdof_foh from the initial state (x0, v0) instead of rest. */
void sample_sdof_foh_from(double omega, double zeta, double dt, long nt,
                          const double *f, long fstride, double x0,
                          double v0, double *q, double *qd, double *qdd,
                          long stride);

/* The 8 CBAR-layout force components of one element for element-end
 * displacements ue (12, basic frame: node a T1..R3 then node b), see
 * doc/sample.md for the sign convention:
 *   out = {BM1A, BM2A, BM1B, BM2B, TS1, TS2, AF, TRQ}. */
void sample_cbar_force(const gm_sample_elem *el, const double *ue,
                       double *out);

#endif
