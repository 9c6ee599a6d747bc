/* scmodal.h — spacecraft modal quantities (method.md §1).
 *
 * Two routes to what the bound (bound.h) needs from a spacecraft —
 * frequencies, damping, participation factors m_si, rigid mass M_ii,
 * effective masses, residual mass — and the static load transformation of
 * the truncation corrections:
 *
 *   modal tables   scm_effective_mass() on given m_si and M_ii;
 *   K and M        scm_compute() on the spacecraft's sparse stiffness and
 *                  mass (gm_matrix CSC, as the OP4 / OP2 / DMIG readers give
 *                  them), with SuiteSparse CHOLMOD:
 *
 *     phi_R    = -K_oo^-1 K_oi                  one factorisation, n_i solves
 *     compare  phi_R with the geometric rigid-body transformation (given DOF
 *              coordinates) and report the largest difference; a
 *              non-determinate interface is an error unless accepted
 *     M_ii     = [phi_R; I]^T M [phi_R; I]      (interface-DOF mass included)
 *              checked against OGPWG mass properties when given
 *     K_bb     = [phi_R; I]^T K [phi_R; I]      = K_ii + K_io phi_R, the
 *              Craig-Bampton boundary stiffness (Guyan condensation at the
 *              interface): 0 for a statically determinate interface, not
 *              for a redundant one (several grids, issue 17)
 *     m_si     = phi_s^T (M_oo phi_R + M_oi)    = phi_s^T M [phi_R; I]
 *     effective masses m_si^2 per direction, cumulative % of diag(M_ii)
 *              (seed 004 Table 12), M_res = M_ii - sum_s m_is m_si
 *     u_static = K_oo^-1 (M_oo phi_R + M_oi)    (same factorisation), the
 *              relative displacement under unit interface accelerations;
 *     LTM_static = C u_static through a user-given linear map (callback).
 *
 * Matrix storage.  K and M are n x n CSC.  Both triangles stored: they must
 * be symmetric (relative asymmetry <= GM_SCM_SYM_RTOL in the 1-norm, else
 * GMSS_E_ARG); only one triangle stored (NASTRAN form 6 DMIG often is): the
 * other is its mirror.  Duplicate entries add up (DMIG semantics).
 *
 * DOF numbering: 0 .. n-1 = matrix rows.  The o-set is every DOF not in
 * the interface list, ascending (idof_o).
 *
 * Ownership: scm_compute fills a gm_scmodal whose arrays it owns
 * (scm_free).  Inputs are never modified.  No global state: each call has
 * its own cholmod_common; CHOLMOD printing is switched off.
 */
#ifndef GM_SCMODAL_H
#define GM_SCMODAL_H

#include <stdint.h>

#include "error.h"
#include "modeset.h"

/* Largest interface accepted here (the bound itself takes <= 6; larger,
 * redundant interfaces are accepted so that they can be diagnosed). */
#define GM_SCM_MAX_NI 36
/* Largest matrix dimension. */
#define GM_SCM_MAX_N 50000000
/* Symmetry tolerance of fully stored K and M (1-norm of A - A^T over the
 * 1-norm of A): above it the matrix is not a stiffness / mass matrix. */
#define GM_SCM_SYM_RTOL 1e-10
/* phi_R against the geometric rigid-body transformation: a largest
 * difference above this fraction of the largest geometric entry marks the
 * interface as not statically determinate (rounding in a well-posed model
 * is ~1e-12; a redundant support gives O(1)). */
#define GM_SCM_DET_RTOL 1e-6
/* Modal mass of given modes: |phi_s^T M_oo phi_s - 1| above this is an
 * error (modes must be unit modal mass, method §0; float32 files carry
 * ~1e-7). */
#define GM_SCM_GENMASS_TOL 1e-4

/* A linear map from a full n-DOF displacement vector u (interface entries
 * 0) to p outputs (member loads ...): out[0..p-1].  Returns 0 or a
 * negative gmss_status (then e explains). */
typedef int (*gm_scm_map_fn)(void *user, int64_t n, const double *u,
                             int64_t p, double *out, gm_err *e);

typedef struct gm_scm_input {
    const gm_matrix *K, *M;     /* n x n each */
    int32_t ni;                 /* 1 .. GM_SCM_MAX_NI */
    const int32_t *idof_i;      /* [ni] interface DOFs (matrix rows) */
    /* optional geometry for the rigid-body check: DOF r belongs to a point
     * at dof_xyz[3r..3r+2] (basic frame) and is component dof_comp[r]
     * (1..6 = T1 T2 T3 R1 R2 R3; 0 = scalar, never moved rigidly);
     * ref_xyz = the point the rigid-body modes are taken about (the
     * interface point) */
    const double *dof_xyz;
    const int32_t *dof_comp;
    const double *ref_xyz;
    int32_t accept_nondeterminate; /* nonzero: report, do not fail */
    /* optional cantilevered modes phi_s: no x S column-major (ld ldphi),
     * rows in idof_o order, unit modal mass on M_oo */
    int32_t S;
    const double *phi_s;
    int64_t ldphi;
    /* optional OGPWG check: 6 x 6 rigid mass mo about gpwg_ref_xyz
     * (row-major as OGPWG holds it; needs ni = 6, interface components
     * 1..6 in order, and ref_xyz): mo moved to ref_xyz by scm_gpwg_move,
     * compared by scm_rigid_mass_diff */
    const double *gpwg_mo;
    const double *gpwg_ref_xyz;
    /* optional static load transformation map with p outputs */
    gm_scm_map_fn ltm_map;
    void *ltm_user;
    int64_t ltm_p;
} gm_scm_input;

typedef struct gm_scmodal {
    int32_t n, ni, no, S;
    int32_t *idof_o;        /* [no] */
    double *phi_R;          /* no x ni, -K_oo^-1 K_oi */
    double *phi_R_geo;      /* no x ni geometric one, NULL without geometry
                               or when it does not exist (ni != rank) */
    double rigid_diff;      /* max |phi_R - phi_R_geo|, NAN if n/a */
    double rigid_diff_rel;  /* over max |phi_R_geo|, NAN if n/a */
    int32_t nrb;            /* rigid-body motions the geometry allows (6 in
                               3-D, 3 planar), 0 without geometry */
    int32_t determinate;    /* 1 yes, 0 no (accepted), -1 not checked */
    double *M_ii;           /* ni x ni */
    double gpwg_diff_rel;   /* scm_rigid_mass_diff(M_ii, mo moved to the
                               interface point), NAN if n/a */
    double *m_si;           /* S x ni (ld S), NULL when S = 0 */
    double genmass_maxdev;  /* max |phi_s^T M_oo phi_s - 1| (diagonal) */
    double *eff;            /* S x ni effective masses m_si^2 [J-9] */
    double *eff_cum_pct;    /* S x ni cumulative % of diag(M_ii) */
    double *M_res;          /* ni x ni [R-7] (= M_ii when S = 0) */
    double *u_static;       /* no x ni */
    int64_t ltm_p;
    double *ltm_static;     /* p x ni column-major, NULL without a map */
    double *K_bb;           /* ni x ni boundary stiffness, symmetrised
                               ((A + A^T) / 2 of the product) */
} gm_scmodal;

/* Effective-mass table from modal data (either route):
 *   eff[s + S i]     = m_si^2,
 *   cum_pct[s + S i] = 100 sum_{k <= s} m_ki^2 / M_ii(i, i),
 *   M_res            = M_ii - sum_s m_is m_si         , [J-11]
 * m_si S x ni (ld ldm >= S), M_ii ni x ni; outputs caller-allocated (any may
 * be NULL); a direction with M_ii(i,i) = 0 gets NAN percentages.
 * Errors: GMSS_E_ARG (sizes, non-finite, M_ii(i,i) < 0). */
int scm_effective_mass(int32_t S, int32_t ni, const double *m_si,
                       int64_t ldm, const double *M_ii, double *eff,
                       double *cum_pct, double *M_res, gm_err *e);

/* Everything of the file comment.  out is overwritten (scm_free it in
 * every case).  Errors: GMSS_E_ARG (NULL, sizes, K/M not square or of
 * different size, non-finite or asymmetric entries, repeated or
 * out-of-range interface DOFs, a non-determinate interface unless
 * accepted — the message gives the largest difference and where —, modes
 * not unit modal mass, OGPWG check asked with an unsuitable interface),
 * GMSS_E_NUMERIC (K_oo not positive definite: the interface does not
 * restrain the spacecraft; the message names the failing column's DOF),
 * GMSS_E_LIMIT, GMSS_E_NOMEM, and the map's own errors. */
int scm_compute(const gm_scm_input *in, gm_scmodal *out, gm_err *e);

/* Release every array of m and zero it (NULL fine). */
void scm_free(gm_scmodal *m);

/* DOF labels: the rows of a labelled matrix (row_grid/row_comp, DMIG)
 * belonging to grid `grid`, components 1..6 in ascending order, into
 * idof[0..*ni-1] (caller-allocated, 6).  Errors: GMSS_E_ARG (no labels),
 * GMSS_E_NOTFOUND (grid absent). */
int scm_grid_dofs(const gm_matrix *A, int32_t grid, int32_t *idof,
                  int32_t *ni, gm_err *e);

/* DOF geometry from labels and grid coordinates (cp must be 0, basic):
 * dof_xyz[3r..] and dof_comp[r] for every row r (caller-allocated n*3 and
 * n).  Scalar points (component 0) get comp 0.  Errors: GMSS_E_ARG (no
 * labels), GMSS_E_NOTFOUND (a labelled grid missing from grids),
 * GMSS_E_UNSUPPORTED (a grid in a non-basic system). */
int scm_dof_geometry(const gm_matrix *A, const gm_grid *grids, int32_t ngrid,
                     double *dof_xyz, int32_t *dof_comp, gm_err *e);

/* Geometric rigid-body transformation of one point (method §1.1, the
 * statically determinate case): the motion T1..R3 (basic frame) of a grid
 * point at xyz for a unit motion of each of the ni interface components
 * comp[0..ni-1] (1..6 = T1 T2 T3 R1 R2 R3, basic frame) of the point ref,
 * every other interface component held at zero:
 *     translation u = t + theta x (xyz - ref),   rotation = theta.
 * G[k * ni + a] (row-major 6 x ni: row k = point component T1..R3, column
 * a = interface component comp[a]) — the layout of gm_bound_sc.phi_R_pt.
 * Errors: GMSS_E_ARG (NULL, ni outside 1..6, a component outside 1..6,
 * non-finite coordinates). */
int scm_rigid_point(const double xyz[3], const double ref[3], int32_t ni,
                    const int32_t *comp, double *G, gm_err *e);

/* The grid point weight generator's rigid-body mass matrix moved to
 * another point (method §1.2): mo (6 x 6, ROW-major as OGPWG holds it,
 * basic frame, about the reference point at ref_xyz) -> M_p (6 x 6
 * column-major) about p_xyz, same axes:
 *     M_p = T^T MO T,   T = [I  -[d]x; 0  I],   d = ref_xyz - p_xyz,
 * T the motion of the reference point for a unit rigid motion of p
 * (translation t + theta x d).  The rule holds for the whole body's rigid
 * mass whatever the points; the axes stay the basic ones (M_ii in the
 * interface grid's output system must be basic too). */
void scm_gpwg_move(const double mo[36], const double ref_xyz[3],
                   const double p_xyz[3], double M_p[36]);

/* Largest difference between two 6 x 6 rigid mass matrices (column-major),
 * each entry relative to the reference's diagonal:
 *     max_ab |A_ab - B_ab| / sqrt(|B_aa| |B_bb|)
 * (dimensionless: translations and rotations in their own units; a zero
 * diagonal falls back to max |B|).  *ia, *ib (may be NULL) get the entry
 * (0-based row, column).  Returns NAN for NULL arguments. */
double scm_rigid_mass_diff(const double A[36], const double B[36],
                           int32_t *ia, int32_t *ib);

/* A ready-made gm_scm_map_fn: user = a const gm_matrix * C (p x n CSC),
 * out = C u. */
int scm_map_csc(void *user, int64_t n, const double *u, int64_t p,
                double *out, gm_err *e);

#endif
