/* meff.h — NASTRAN modal effective mass output (MEFFMASS) from a file's
 * matrices, and the participation factors moved to the interface grid.
 *
 * MEFFMASS(...) in the case control of a SOL 103 writes DMAP matrices that
 * PARAM,POST / OUTPUT2 put in the OP2 like any other matrix; io/op2.c reads
 * them as matrices (gm_file.matrix, with gm_read_opts.want_matrices).  The
 * ones gmss uses (doc/formats-op2.md, "MEFFMASS"):
 *
 *   MPFACS   6 x N  modal participation factors Gamma_s = phi_s^T M D /
 *                   m_s (D the rigid-body vectors about the reference
 *                   point, m_s the generalized mass of the file's shape)
 *   MEFMASS  6 x N  modal effective masses Gamma_s^2 m_s
 *   RBMASSS  6 x 6  the rigid-body mass D^T M D about the reference point
 *
 * Rows are T1..R3 of the basic system.  NX writes a table "MEFF" too (N x 6
 * in the peer file femap_exhaust/modal_example.op2, every entry positive):
 * its quantity (effective mass or weight) is not stated in the file, so it
 * is not used (it is in the inventory and the peer check reads it).
 *
 * For a unit-mass shape phi_s / sqrt(m_s) the participation factor about
 * the reference point is m_si = Gamma_s sqrt(m_s) [method.md §1, J-9:
 * m_si = phi_s^T M phi_R]; about another point p (the interface grid)
 * m_si(p) = T^T m_si(ref), T = [I -[d]x; 0 I], d = ref - p (the rigid
 * motion of the reference point for a unit rigid motion of p, the same T
 * as scm_gpwg_move), and M_ii(p) = T^T RBMASSS T.
 */
#ifndef GM_MEFF_H
#define GM_MEFF_H

#include <stdint.h>

#include "modeset.h"

typedef struct gm_meff {
    int32_t nmode;        /* modes (columns of MPFACS / MEFMASS) */
    double *mpf;          /* MPFACS [6 * nmode], mpf[i + 6 k], or NULL */
    double *eff;          /* MEFMASS [6 * nmode], or NULL */
    int32_t have_rbmass;
    double rbmass[36];    /* RBMASSS, column-major */
} gm_meff;

/* The MEFFMASS matrices of f (read from path, named in errors) for a mode
 * set of nmode modes.  A matrix that is present with another shape than
 * 6 x nmode (MPFACS, MEFMASS) or 6 x 6 (RBMASSS), or a non-symmetric
 * RBMASSS (beyond GM_MEFF_SYM_TOL of its largest entry), is GMSS_E_FORMAT
 * naming the file, the matrix and both shapes / entries.  None present:
 * GMSS_OK with every pointer NULL.  The caller frees with gm_meff_free. */
#define GM_MEFF_SYM_TOL 1e-6 /* float32 matrices carry ~7 digits */
int gm_meff_get(const gm_file *f, const char *path, int32_t nmode,
                gm_meff *out, gm_err *e);
void gm_meff_free(gm_meff *m);

/* T of the header for reference point ref_xyz and point p_xyz (6 x 6,
 * column-major). */
void gm_meff_transform(const double ref_xyz[3], const double p_xyz[3],
                       double T[36]);

/* The MEFFMASS reference point of file f (read from path): PARAM,GRDPNT.
 * From the OP2's PVT0 when it has one (GRDPNT > 0 a grid, 0 or -1 / not
 * set: the basic origin, NASTRAN's default), else the OGPWG's reference
 * point (the weight generator runs about GRDPNT), else unknown: *ref 0,
 * *known 0 (the caller warns).  *ref 0 = the basic origin.  A PVT0 GRDPNT
 * the OGPWG contradicts, GRDPNT < -1 or a negative OGPWG point:
 * GMSS_E_FORMAT naming the file and both points. */
int gm_meff_ref_point(const gm_file *f, const char *path, int32_t *ref,
                      int *known, gm_err *e);

/* T from the MEFFMASS reference point of file f (gm_meff_ref_point; a
 * warning to log when it is not stated) to grid `grid`.  The reference
 * point the grid itself: T = I.  Else needs the grid (and a reference
 * grid) in f's geometry in the basic system.  When m has the grid, its
 * output system must be basic (MEFFMASS rows are basic T1..R3).  Else
 * GMSS_E_FORMAT naming path, the reference point, the grid and what is
 * missing. */
int gm_meff_to_grid(const gm_file *f, const gm_modeset *m, const char *path,
                    int32_t grid, double T[36], const gm_log *log, gm_err *e);

/* out (6) = T^T in (6): participation factors about p from those about
 * the reference point. */
void gm_meff_move_mpf(const double T[36], const double in[6], double out[6]);

/* out (6 x 6 column-major) = T^T A T, A column-major. */
void gm_meff_move_mass(const double T[36], const double A[36], double out[36]);

#endif
