/* cb.h — a Craig–Bampton (CB) spacecraft as NASTRAN delivers it
 * (issue 17 item 1; doc/craig-bampton.md).
 *
 * Input: the CB stiffness and mass (KAA/MAA, KXX/MXX; n = n_b + n_q rows,
 * the a-set) with the boundary (b-set) rows named by the caller, every
 * other row a q-set coordinate (fixed-interface modes, residual vectors).
 * In CB form
 *
 *     K = [ K_bb   0   ]      M = [ M_bb  M_bq ]      u = Φ_b u_b + Φ_q q
 *         [ 0     K_qq ]          [ M_qb  M_qq ]
 *
 * with Φ_b the constraint modes (the rigid-body modes φ_R about the
 * interface for a statically determinate b-set: then K_bb = 0).  What the
 * method needs (method.md §0, §1):
 *
 *   q-set eigen-solution  K_qq x = λ M_qq x,  Xᵀ M_qq X = I  (dsygvd): the
 *                         cantilevered (fixed-interface) modes of the
 *                         reduced model.  When the q-set is already modal
 *                         (M_qq = I, K_qq diagonal: NASTRAN's modal q-set)
 *                         X is the identity up to order; residual vectors
 *                         (RESVEC) in the q-set are not eigenmodes, and
 *                         this solve makes them modes of the reduced model;
 *   ω_s                   = sqrt(λ_s) (every λ must be positive: a
 *                         cantilevered model has no rigid-body mode);
 *   m_si                  = Xᵀ M_qb  (S × n_b): φ_sᵀ M φ_R of the modes;
 *   M_ii                  = M_bb     (n_b × n_b): φ_Rᵀ M φ_R.
 *
 * Output transformation matrices (OTMs: MUG1, MEF1, pyYeti DTM / LTM /
 * ATM, each p × n with the columns in the a-set order of K and M):
 * cb_otm_modal gives OTM_q X (p × S, the item per unit modal coordinate
 * of each mode: φ_bs for displacements, C φ_s for element forces) and
 * OTM_b (p × n_b, the item per unit boundary motion: φ_R at the outputs).
 *
 * Storage: dense column-major everywhere (n ≤ GM_CB_MAX_N).  K and M are
 * gm_matrix CSC as the OP4 / DMIG readers give them; both triangles
 * stored: they must be symmetric (GM_CB_SYM_RTOL); one triangle only
 * (DMIG form 6): the other is its mirror; duplicate entries add up.
 * Inputs are never modified.  No global state.
 */
#ifndef GM_CB_H
#define GM_CB_H

#include <stdint.h>

#include "error.h"
#include "modeset.h"

/* Largest a-set accepted: the matrices are held dense (2 n² doubles,
 * 400 MB at the limit); a CB model of 300 modes on a 4-grid interface has
 * n = 324. */
#define GM_CB_MAX_N 5000
/* Symmetry of fully stored K and M: largest |A_rc − A_cr| over the largest
 * |A| above this is an error (NASTRAN writes symmetric matrices exactly;
 * 16-digit text ~1e-16). */
#define GM_CB_SYM_RTOL 1e-10
/* CB form: a stiffness term between a b-set and a q-set row larger than
 * this fraction of the largest |K_qq| means the rows are not a CB
 * partition (wrong b-set rows, or not a CB model).  NASTRAN's KAA has
 * exact zeros there; 1e-8 leaves room for 8-digit text OP4. */
#define GM_CB_KBQ_RTOL 1e-8
/* q-set already modal: |M_qq − I| and the off-diagonal |K_qq| below this
 * (relative to 1 and to max |K_qq|) — reported only; the eigen-solution is
 * done either way. */
#define GM_CB_MODAL_RTOL 1e-10

typedef struct gm_cb_input {
    const gm_matrix *K, *M;   /* n × n each, a-set order */
    int32_t nb;               /* 1 .. n − 1 */
    const int32_t *idof_b;    /* [nb] b-set rows (0-based), in the order
                                 m_si / M_ii columns are wanted */
    const char *kname, *mname;/* for messages (file and matrix), may be
                                 NULL */
} gm_cb_input;

typedef struct gm_cb {
    int32_t n, nb, nq, S;     /* S = nq: every q-set coordinate is a mode
                                 (S < nq after cb_keep_modes) */
    int32_t *idof_b;          /* [nb] copy of the input */
    int32_t *idof_q;          /* [nq] the other rows, ascending */
    double *lambda;           /* [S] ascending, (rad/s)² */
    double *omega;            /* [S] rad/s */
    double *X;                /* nq × S column-major, Xᵀ M_qq X = I; each
                                 column's largest-magnitude entry positive */
    double *m_si;             /* S × nb column-major: m_si[s + S*i] */
    double *M_bb;             /* nb × nb column-major (= M_ii) */
    double *K_bb;             /* nb × nb column-major */
    double kbq_rel;           /* max |K_bq| / max |K_qq| */
    double kbb_hz;            /* largest free-free "rigid-body" frequency
                                 of the b-set, sqrt(|eig(K_bb, M_bb)|)/2π,
                                 Hz (0 for a determinate b-set: K_bb = 0);
                                 NAN when M_bb is not positive definite */
    double mqq_dev;           /* max |M_qq − I| */
    double kqq_offdiag;       /* max off-diagonal |K_qq| / max |K_qq| */
    int32_t q_modal;          /* 1 when both are below GM_CB_MODAL_RTOL */
    double *effmass_frac;     /* [nb] Σ_s m_si² / M_bb(i,i) (≤ 1 for a
                                 positive definite M; 1 when the q-set is
                                 complete) */
} gm_cb;

/* The q-set eigen-solution and the modal quantities above.  Errors:
 * GMSS_E_ARG (NULL, sizes, a b-set row out of range or repeated, a
 * non-square or mismatched matrix), GMSS_E_LIMIT (n > GM_CB_MAX_N),
 * GMSS_E_FORMAT (non-finite entry, asymmetric matrix — naming the
 * matrix, the row and column and both values —, a stiffness term
 * coupling the b-set and the q-set above GM_CB_KBQ_RTOL — naming the
 * rows —, M_qq not positive definite, a q-set eigenvalue ≤ 0 — naming the
 * mode and its value), GMSS_E_NUMERIC (LAPACK failed), GMSS_E_NOMEM.  On
 * failure out is left freed and zeroed. */
int cb_compute(const gm_cb_input *in, gm_cb *out, gm_err *e);

/* An OTM (p × n, columns the a-set of cb) split into its modal and
 * boundary parts: modal[r + p*s] = Σ_j OTM(r, idof_q[j]) X(j, s) (p × S)
 * and bnd[r + p*i] = OTM(r, idof_b[i]) (p × nb); either may be NULL.
 * name is for messages.  Errors: GMSS_E_FORMAT (column count ≠ n, a
 * non-finite entry: row and column named), GMSS_E_NOMEM. */
int cb_otm_modal(const gm_cb *cb, const gm_matrix *otm, const char *name,
                 double *modal, double *bnd, gm_err *e);

/* The same for a dense OTM (*otm: p × ncol column-major, as
 * gm_op4_read_dense gives it; entries checked finite by the reader): bnd
 * (p × nb, may be NULL) is filled first, then *otm becomes the modal part
 * p × S (its first p·S values): in place when X is a signed permutation
 * (NASTRAN's modal q-set: columns moved and signed, no product, no second
 * array), else a new array OTM_q X (dgemm in row blocks) and the old one
 * freed.  mname names the matrix in messages.  Errors: GMSS_E_FORMAT
 * (ncol ≠ n), GMSS_E_ARG, GMSS_E_NOMEM (*otm then unchanged). */
int cb_otm_modal_dense(const gm_cb *cb, double **otm, int32_t p,
                       int32_t ncol, const char *name, const char *mname,
                       double *bnd, gm_err *e);

/* The OTM's static response to unit boundary accelerations (method §1.4):
 * stat[r + p*i] = Σ_s modal[r + p*s] m_si[s, i] / λ_s over all S modes
 * (modal from cb_otm_modal, p × S): OTM_q K_qq⁻¹ M_qb, the reduced model's
 * LTM_static / DTM_static (sign of Σ_s C φ_s m_si / ω_s²).  Call it before
 * cb_keep_modes.  Errors: GMSS_E_ARG, GMSS_E_NOMEM. */
int cb_otm_static(const gm_cb *cb, const double *modal, int32_t p,
                  double *stat, gm_err *e);

/* Keep the `keep` lowest modes: S becomes keep (≤ nq), m_si is repacked
 * S × nb, effmass_frac is over the kept modes.  keep ≥ S: no change.
 * Errors: GMSS_E_ARG (keep < 1). */
int cb_keep_modes(gm_cb *cb, int32_t keep, gm_err *e);

void cb_free(gm_cb *cb);

#endif
