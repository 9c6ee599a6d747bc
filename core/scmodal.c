/* scmodal.c — spacecraft modal quantities from modal tables or from sparse
 * K and M (method.md §1); see scmodal.h.
 *
 * Read top to bottom: the effective-mass table, matrix storage checks and
 * the symmetric product y = M x, the CHOLMOD factorisation of K_oo and the
 * constraint modes [§1.1], the geometric rigid-body transformation and the
 * determinacy check, M_ii / OGPWG [§1.2], m_si [§1.3], the static load
 * transformation [§1.4], label helpers.
 */
#include "scmodal.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

#include <cholmod.h>

#include "lapack.h"

/* ======================================================================
 * Effective masses [J-9], residual mass
 * ====================================================================== */

int scm_effective_mass(int32_t S, int32_t ni, const double *m_si,
                       int64_t ldm, const double *M_ii, double *eff,
                       double *cum_pct, double *M_res, gm_err *e)
{
    if (S < 0 || ni < 1 || ni > GM_SCM_MAX_NI || ldm < S || !M_ii ||
        (S > 0 && !m_si))
        return gm_err_set(e, GMSS_E_ARG, "scmodal: effective mass: bad sizes "
                          "(S %d, ni %d, ld %lld)", S, ni, (long long)ldm);
    for (int32_t i = 0; i < ni; i++) {
        double Mi = M_ii[i + ni * i];
        if (!isfinite(Mi) || Mi < 0)
            return gm_err_set(e, GMSS_E_ARG, "scmodal: M_ii(%d,%d) = %.17g "
                              "must be finite and >= 0", i + 1, i + 1, Mi);
        double cum = 0;
        for (int32_t s = 0; s < S; s++) {
            double m = m_si[s + ldm * i];
            if (!isfinite(m))
                return gm_err_set(e, GMSS_E_ARG, "scmodal: m_si(mode %d, %d) "
                                  "not finite", s + 1, i + 1);
            cum += m * m;
            if (eff)
                eff[s + (int64_t)S * i] = m * m;
            if (cum_pct)
                cum_pct[s + (int64_t)S * i] = Mi > 0 ? 100 * cum / Mi : NAN;
        }
    }
    if (M_res)
        for (int32_t j = 0; j < ni; j++)
            for (int32_t i = 0; i < ni; i++) {
                double v = M_ii[i + ni * j];
                for (int32_t s = 0; s < S; s++)
                    v -= m_si[s + ldm * i] * m_si[s + ldm * j];
                M_res[i + ni * j] = v;
            }
    return GMSS_OK;
}

/* ======================================================================
 * Storage
 * ====================================================================== */

/* 1: both triangles stored, 0: one triangle (or diagonal) only. */
typedef struct symstore {
    int full;
} symstore;

static int check_matrix(const char *what, const gm_matrix *A, int32_t n,
                        symstore *ss, gm_err *e)
{
    if (!A || A->nrow != n || A->ncol != n || !A->colptr ||
        (A->nnz > 0 && (!A->rowind || !A->val)))
        return gm_err_set(e, GMSS_E_ARG, "scmodal: %s must be %d x %d CSC "
                          "(is %d x %d)", what, n, n, A ? A->nrow : 0,
                          A ? A->ncol : 0);
    if (A->colptr[0] != 0 || A->colptr[n] != A->nnz)
        return gm_err_set(e, GMSS_E_ARG, "scmodal: %s column pointers do not "
                          "span nnz %lld", what, (long long)A->nnz);
    int lower = 0, upper = 0;
    for (int32_t c = 0; c < n; c++) {
        if (A->colptr[c + 1] < A->colptr[c])
            return gm_err_set(e, GMSS_E_ARG, "scmodal: %s column %d pointer "
                              "decreases", what, c + 1);
        for (int64_t k = A->colptr[c]; k < A->colptr[c + 1]; k++) {
            int32_t r = A->rowind[k];
            if (r < 0 || r >= n)
                return gm_err_set(e, GMSS_E_ARG, "scmodal: %s entry %lld row "
                                  "%d out of range", what, (long long)k, r);
            if (!isfinite(A->val[k]))
                return gm_err_set(e, GMSS_E_ARG, "scmodal: %s entry (%d, %d) "
                                  "not finite", what, r + 1, c + 1);
            lower |= r > c;
            upper |= r < c;
        }
    }
    ss->full = lower && upper;
    return GMSS_OK;
}

/* Relative asymmetry ||A - A^T||_1 / ||A||_1 of a fully stored matrix, by
 * CHOLMOD. */
static int asymmetry(const gm_matrix *A, cholmod_common *cm, double *rel,
                     gm_err *e)
{
    cholmod_triplet *T = cholmod_allocate_triplet(
        (size_t)A->nrow, (size_t)A->ncol, (size_t)(A->nnz ? A->nnz : 1), 0,
        CHOLMOD_REAL, cm);
    if (!T)
        return gm_err_set(e, GMSS_E_NOMEM, "scmodal: out of memory");
    int *ti = T->i, *tj = T->j;
    double *tx = T->x;
    for (int32_t c = 0; c < A->ncol; c++)
        for (int64_t k = A->colptr[c]; k < A->colptr[c + 1]; k++) {
            ti[T->nnz] = A->rowind[k];
            tj[T->nnz] = c;
            tx[T->nnz++] = A->val[k];
        }
    cholmod_sparse *S = cholmod_triplet_to_sparse(T, 0, cm);
    cholmod_free_triplet(&T, cm);
    cholmod_sparse *ST = S ? cholmod_transpose(S, 1, cm) : NULL;
    double one[2] = {1, 0}, mone[2] = {-1, 0};
    cholmod_sparse *D = ST ? cholmod_add(S, ST, one, mone, 1, 0, cm) : NULL;
    int st = GMSS_OK;
    if (!D)
        st = gm_err_set(e, GMSS_E_NOMEM, "scmodal: out of memory");
    else {
        double na = cholmod_norm_sparse(S, 1, cm);
        double nd = cholmod_norm_sparse(D, 1, cm);
        *rel = na > 0 ? nd / na : 0;
    }
    cholmod_free_sparse(&S, cm);
    cholmod_free_sparse(&ST, cm);
    cholmod_free_sparse(&D, cm);
    return st;
}

/* y (n x ncol, ld n) = A x (n x ncol, ld n) for symmetric A in either
 * storage (one triangle: mirror). */
static void sym_mult(const gm_matrix *A, const symstore *ss, int32_t ncol,
                     const double *x, double *y)
{
    size_t n = (size_t)A->nrow;
    memset(y, 0, n * (size_t)ncol * sizeof *y);
    for (int32_t j = 0; j < ncol; j++) {
        const double *xj = x + n * j;
        double *yj = y + n * j;
        for (int32_t c = 0; c < A->ncol; c++)
            for (int64_t k = A->colptr[c]; k < A->colptr[c + 1]; k++) {
                int32_t r = A->rowind[k];
                double v = A->val[k];
                yj[r] += v * xj[c];
                if (!ss->full && r != c)
                    yj[c] += v * xj[r];
            }
    }
}

/* ======================================================================
 * Geometric rigid-body transformation
 * ====================================================================== */

/* Rigid-body modes about ref (n x 6, ld n): column j < 3 translation e_j,
 * j >= 3 rotation e_{j-3}: u = t + theta x (r - ref), rotation = theta. */
static void rigid_geo(int32_t n, const double *xyz, const int32_t *comp,
                      const double *ref, double *G)
{
    for (int32_t r = 0; r < n; r++) {
        double d[3] = {xyz[3 * r] - ref[0], xyz[3 * r + 1] - ref[1],
                       xyz[3 * r + 2] - ref[2]};
        int c = comp[r];
        for (int j = 0; j < 6; j++) {
            double v = 0;
            if (c >= 1 && c <= 3) {
                int a = c - 1;
                if (j < 3)
                    v = a == j;
                else { /* (e_k x d)_a, k = j - 3 */
                    int k = j - 3;
                    double ek[3] = {k == 0, k == 1, k == 2};
                    double cr[3] = {ek[1] * d[2] - ek[2] * d[1],
                                    ek[2] * d[0] - ek[0] * d[2],
                                    ek[0] * d[1] - ek[1] * d[0]};
                    v = cr[a];
                }
            } else if (c >= 4 && c <= 6) {
                v = j >= 3 && (c - 4) == (j - 3);
            }
            G[r + (size_t)n * j] = v;
        }
    }
}

/* ======================================================================
 * Public
 * ====================================================================== */

int scm_rigid_point(const double xyz[3], const double ref[3], int32_t ni,
                    const int32_t *comp, double *G, gm_err *e)
{
    if (!xyz || !ref || !comp || !G || ni < 1 || ni > 6)
        return gm_err_set(e, GMSS_E_ARG, "scmodal: rigid point: NULL "
                          "argument or ni %d outside 1..6", ni);
    for (int k = 0; k < 3; k++)
        if (!isfinite(xyz[k]) || !isfinite(ref[k]))
            return gm_err_set(e, GMSS_E_ARG, "scmodal: rigid point: "
                              "coordinate %d not finite (%g, ref %g)", k + 1,
                              xyz[k], ref[k]);
    for (int32_t a = 0; a < ni; a++)
        if (comp[a] < 1 || comp[a] > 6)
            return gm_err_set(e, GMSS_E_ARG, "scmodal: rigid point: "
                              "interface component %d outside 1..6", comp[a]);
    /* the point's six DOFs as rows of rigid_geo (n = 6, all at xyz) */
    double x6[18], G6[36];
    int32_t c6[6];
    for (int k = 0; k < 6; k++) {
        memcpy(x6 + 3 * k, xyz, 3 * sizeof *x6);
        c6[k] = k + 1;
    }
    rigid_geo(6, x6, c6, ref, G6);
    for (int k = 0; k < 6; k++)
        for (int32_t a = 0; a < ni; a++)
            G[k * ni + a] = G6[k + 6 * (comp[a] - 1)];
    return GMSS_OK;
}

void scm_free(gm_scmodal *m)
{
    if (!m)
        return;
    free(m->idof_o);
    free(m->phi_R);
    free(m->phi_R_geo);
    free(m->M_ii);
    free(m->m_si);
    free(m->eff);
    free(m->eff_cum_pct);
    free(m->M_res);
    free(m->u_static);
    free(m->ltm_static);
    free(m->K_bb);
    memset(m, 0, sizeof *m);
}

static double maxabs(size_t n, const double *a)
{
    double m = 0;
    for (size_t k = 0; k < n; k++)
        m = fmax(m, fabs(a[k]));
    return m;
}

int scm_compute(const gm_scm_input *in, gm_scmodal *out, gm_err *e)
{
    if (!out)
        return gm_err_set(e, GMSS_E_ARG, "scmodal: NULL output");
    memset(out, 0, sizeof *out);
    out->rigid_diff = out->rigid_diff_rel = out->gpwg_diff_rel = NAN;
    out->determinate = -1;
    if (!in || !in->K || !in->M || !in->idof_i)
        return gm_err_set(e, GMSS_E_ARG, "scmodal: NULL input");
    int32_t n = in->K->nrow, ni = in->ni;
    if (n < 1 || n > GM_SCM_MAX_N)
        return gm_err_set(e, n < 1 ? GMSS_E_ARG : GMSS_E_LIMIT,
                          "scmodal: matrix dimension %d (1 .. %d)", n,
                          GM_SCM_MAX_N);
    if (ni < 1 || ni > GM_SCM_MAX_NI || ni >= n)
        return gm_err_set(e, GMSS_E_ARG, "scmodal: %d interface DOFs (1 .. "
                          "%d, fewer than the %d DOFs)", ni, GM_SCM_MAX_NI,
                          n);
    symstore sk, sm;
    int st;
    if ((st = check_matrix("K", in->K, n, &sk, e)) ||
        (st = check_matrix("M", in->M, n, &sm, e)))
        return st;
    if (in->S < 0 || (in->S > 0 && (!in->phi_s || in->ldphi < n - ni)))
        return gm_err_set(e, GMSS_E_ARG, "scmodal: %d modes with leading "
                          "dimension %lld (need >= %d)", in->S,
                          (long long)in->ldphi, n - ni);

    /* partition: interface i, others o ascending */
    int32_t *where = malloc((size_t)n * sizeof *where); /* o index or -1-i */
    int32_t no = n - ni;
    out->n = n;
    out->ni = ni;
    out->no = no;
    out->S = in->S;
    out->idof_o = malloc((size_t)no * sizeof *out->idof_o);
    if (!where || !out->idof_o) {
        free(where);
        return gm_err_set(e, GMSS_E_NOMEM, "scmodal: out of memory");
    }
    for (int32_t r = 0; r < n; r++)
        where[r] = 0;
    for (int32_t a = 0; a < ni; a++) {
        int32_t r = in->idof_i[a];
        if (r < 0 || r >= n || where[r]) {
            free(where);
            return gm_err_set(e, GMSS_E_ARG, "scmodal: interface DOF %d (row "
                              "%d) %s", a + 1, r,
                              r < 0 || r >= n ? "out of range" : "repeated");
        }
        where[r] = -1 - a;
    }
    for (int32_t r = 0, k = 0; r < n; r++)
        if (!where[r]) {
            where[r] = k;
            out->idof_o[k++] = r;
        }

    cholmod_common cm;
    cholmod_start(&cm);
    cm.print = 0; /* the library never prints */
    cm.error_handler = NULL;
    cholmod_triplet *T = NULL;
    cholmod_sparse *Koo = NULL;
    cholmod_factor *Lf = NULL;
    cholmod_dense *B = NULL, *X = NULL;
    double *Phi = NULL, *Y = NULL;

    /* symmetry of fully stored matrices */
    const gm_matrix *mats[2] = {in->K, in->M};
    const symstore *sss[2] = {&sk, &sm};
    for (int q = 0; q < 2; q++)
        if (sss[q]->full) {
            double rel = 0;
            if ((st = asymmetry(mats[q], &cm, &rel, e)))
                goto done;
            if (rel > GM_SCM_SYM_RTOL) {
                st = gm_err_set(e, GMSS_E_ARG, "scmodal: %s is not symmetric "
                                "(||A - A^T||_1 / ||A||_1 = %.3g)",
                                q ? "M" : "K", rel);
                goto done;
            }
        }

    /* K_oo (lower triangle) and B = -K_oi, dense no x ni */
    const gm_matrix *K = in->K;
    T = cholmod_allocate_triplet((size_t)no, (size_t)no,
                                 (size_t)(K->nnz ? K->nnz : 1), -1,
                                 CHOLMOD_REAL, &cm);
    B = cholmod_zeros((size_t)no, (size_t)ni, CHOLMOD_REAL, &cm);
    if (!T || !B) {
        st = gm_err_set(e, GMSS_E_NOMEM, "scmodal: out of memory (K_oo)");
        goto done;
    }
    {
        int *ti = T->i, *tj = T->j;
        double *tx = T->x, *bx = B->x;
        for (int32_t c = 0; c < n; c++)
            for (int64_t k = K->colptr[c]; k < K->colptr[c + 1]; k++) {
                int32_t r = K->rowind[k];
                double v = K->val[k];
                int32_t wr = where[r], wc = where[c];
                /* entries seen as (r, c) and, for one-triangle storage,
                 * mirrored (c, r) */
                if (wr >= 0 && wc >= 0) {
                    /* K_oo: its lower triangle once (full storage: the
                     * stored lower entry; one triangle: the mirror too) */
                    if (wr >= wc || !sk.full) {
                        ti[T->nnz] = wr >= wc ? wr : wc;
                        tj[T->nnz] = wr >= wc ? wc : wr;
                        tx[T->nnz++] = v;
                    }
                    continue;
                }
                /* -K_oi from (r, c) and, for one-triangle storage, its
                 * mirror (c, r) */
                if (wr >= 0 && wc < 0)
                    bx[wr + (size_t)no * (size_t)(-1 - wc)] -= v;
                if (!sk.full && r != c && wc >= 0 && wr < 0)
                    bx[wc + (size_t)no * (size_t)(-1 - wr)] -= v;
            }
    }
    Koo = cholmod_triplet_to_sparse(T, 0, &cm);
    cholmod_free_triplet(&T, &cm);
    if (!Koo) {
        st = gm_err_set(e, GMSS_E_NOMEM, "scmodal: out of memory (K_oo)");
        goto done;
    }
    Lf = cholmod_analyze(Koo, &cm);
    if (!Lf || !cholmod_factorize(Koo, Lf, &cm)) {
        st = gm_err_set(e, GMSS_E_NOMEM, "scmodal: CHOLMOD analyse/factorise "
                        "failed (status %d)", cm.status);
        goto done;
    }
    if (cm.status == CHOLMOD_NOT_POSDEF || Lf->minor < (size_t)no) {
        int32_t col = Lf->minor < (size_t)no ? (int32_t)Lf->minor : 0;
        int32_t *perm = Lf->Perm;
        int32_t od = perm ? perm[col] : col;
        st = gm_err_set(e, GMSS_E_NUMERIC, "scmodal: K_oo is not positive "
                        "definite (CHOLMOD pivot %d of %d, DOF row %d): the "
                        "interface DOFs do not restrain the spacecraft",
                        col + 1, no, out->idof_o[od]);
        goto done;
    }
    /* phi_R = -K_oo^-1 K_oi  [§1.1] */
    X = cholmod_solve(CHOLMOD_A, Lf, B, &cm);
    if (!X) {
        st = gm_err_set(e, GMSS_E_NOMEM, "scmodal: CHOLMOD solve failed");
        goto done;
    }
    out->phi_R = malloc((size_t)no * ni * sizeof *out->phi_R);
    if (!out->phi_R) {
        st = gm_err_set(e, GMSS_E_NOMEM, "scmodal: out of memory");
        goto done;
    }
    memcpy(out->phi_R, X->x, (size_t)no * ni * sizeof *out->phi_R);
    cholmod_free_dense(&X, &cm);

    /* geometric rigid-body transformation and determinacy */
    if (in->dof_xyz && in->dof_comp && in->ref_xyz) {
        double *G = malloc((size_t)n * 6 * sizeof *G);
        if (!G) {
            st = gm_err_set(e, GMSS_E_NOMEM, "scmodal: out of memory");
            goto done;
        }
        rigid_geo(n, in->dof_xyz, in->dof_comp, in->ref_xyz, G);
        int keep[6], nrb = 0;
        for (int j = 0; j < 6; j++)
            if (maxabs((size_t)n, G + (size_t)n * j) > 0)
                keep[nrb++] = j;
        out->nrb = nrb;
        const char *why = NULL;
        char whybuf[160];
        if (ni != nrb) {
            snprintf(whybuf, sizeof whybuf, "%d interface DOFs for %d "
                     "rigid-body motions (%s)", ni, nrb,
                     ni > nrb ? "redundant" : "too few");
            why = whybuf;
        } else {
            /* X = G_i^-1, phi_R_geo = G_o X */
            double Gi[36], Xi[36];
            gm_lapack_int nn = nrb, ip[6], info;
            for (int a = 0; a < ni; a++)
                for (int j = 0; j < nrb; j++)
                    Gi[a + nrb * j] = G[in->idof_i[a] + (size_t)n * keep[j]];
            for (int k = 0; k < nrb * nrb; k++)
                Xi[k] = (k % (nrb + 1)) == 0;
            dgesv_(&nn, &nn, Gi, &nn, ip, Xi, &nn, &info);
            if (info) {
                why = "the interface DOFs do not fix the rigid-body motions "
                      "(singular)";
            } else {
                out->phi_R_geo = malloc((size_t)no * ni * sizeof(double));
                if (!out->phi_R_geo) {
                    free(G);
                    st = gm_err_set(e, GMSS_E_NOMEM, "scmodal: out of memory");
                    goto done;
                }
                double dmax = 0, gmax = 0;
                int32_t wr = 0, wc = 0;
                for (int32_t a = 0; a < ni; a++)
                    for (int32_t o = 0; o < no; o++) {
                        double v = 0;
                        for (int j = 0; j < nrb; j++)
                            v += G[out->idof_o[o] + (size_t)n * keep[j]] *
                                 Xi[j + nrb * a];
                        out->phi_R_geo[o + (size_t)no * a] = v;
                        double dv = fabs(v - out->phi_R[o + (size_t)no * a]);
                        gmax = fmax(gmax, fabs(v));
                        if (dv > dmax) {
                            dmax = dv;
                            wr = out->idof_o[o];
                            wc = a;
                        }
                    }
                out->rigid_diff = dmax;
                out->rigid_diff_rel = gmax > 0 ? dmax / gmax : dmax;
                if (out->rigid_diff_rel > GM_SCM_DET_RTOL) {
                    snprintf(whybuf, sizeof whybuf, "phi_R differs from the "
                             "geometric rigid-body transformation by %.3g "
                             "(%.3g relative) at DOF row %d, interface DOF "
                             "%d", dmax, out->rigid_diff_rel, wr, wc + 1);
                    why = whybuf;
                }
            }
        }
        free(G);
        out->determinate = why == NULL;
        if (why && !in->accept_nondeterminate) {
            st = gm_err_set(e, GMSS_E_ARG, "scmodal: interface is not "
                            "statically determinate: %s", why);
            goto done;
        }
    }

    /* M_ii = [phi_R; I]^T M [phi_R; I]  [§1.2] */
    Phi = calloc((size_t)n * ni, sizeof *Phi);
    Y = malloc((size_t)n * ni * sizeof *Y);
    out->M_ii = calloc((size_t)ni * ni, sizeof *out->M_ii);
    out->M_res = calloc((size_t)ni * ni, sizeof *out->M_res);
    if (!Phi || !Y || !out->M_ii || !out->M_res) {
        st = gm_err_set(e, GMSS_E_NOMEM, "scmodal: out of memory");
        goto done;
    }
    for (int32_t a = 0; a < ni; a++) {
        for (int32_t o = 0; o < no; o++)
            Phi[out->idof_o[o] + (size_t)n * a] = out->phi_R[o + (size_t)no * a];
        Phi[in->idof_i[a] + (size_t)n * a] = 1;
    }
    sym_mult(in->M, &sm, ni, Phi, Y); /* Y = M [phi_R; I] */
    for (int32_t b = 0; b < ni; b++)
        for (int32_t a = 0; a < ni; a++) {
            double v = 0;
            for (int32_t r = 0; r < n; r++)
                v += Phi[r + (size_t)n * a] * Y[r + (size_t)n * b];
            out->M_ii[a + ni * b] = v;
        }
    /* K_bb = [phi_R; I]^T K [phi_R; I] = K_ii + K_io phi_R (the K_oo
       phi_R + K_oi term is 0 by the solve): the Craig-Bampton boundary
       stiffness, issue 17 (doc/recovery.md "Multi-point interfaces") */
    {
        double *YK = malloc((size_t)n * ni * sizeof *YK);
        out->K_bb = calloc((size_t)ni * ni, sizeof *out->K_bb);
        if (!YK || !out->K_bb) {
            free(YK);
            st = gm_err_set(e, GMSS_E_NOMEM, "scmodal: out of memory");
            goto done;
        }
        sym_mult(in->K, &sk, ni, Phi, YK);
        for (int32_t b = 0; b < ni; b++)
            for (int32_t a = 0; a < ni; a++) {
                double v = 0;
                for (int32_t r = 0; r < n; r++)
                    v += Phi[r + (size_t)n * a] * YK[r + (size_t)n * b];
                out->K_bb[a + ni * b] = v;
            }
        for (int32_t b = 0; b < ni; b++)
            for (int32_t a = 0; a < b; a++) {
                double v = 0.5 * (out->K_bb[a + ni * b] + out->K_bb[b + ni * a]);
                out->K_bb[a + ni * b] = out->K_bb[b + ni * a] = v;
            }
        free(YK);
    }
    if (in->gpwg_mo) {
        int ok = ni == 6 && in->dof_comp && in->ref_xyz && in->gpwg_ref_xyz;
        for (int a = 0; ok && a < 6; a++)
            ok = in->dof_comp[in->idof_i[a]] == a + 1;
        if (!ok) {
            st = gm_err_set(e, GMSS_E_ARG, "scmodal: the OGPWG check needs a "
                            "6-DOF interface (components 1..6 in order), "
                            "DOF geometry and both reference points");
            goto done;
        }
        double Mg[36];
        scm_gpwg_move(in->gpwg_mo, in->gpwg_ref_xyz, in->ref_xyz, Mg);
        out->gpwg_diff_rel = scm_rigid_mass_diff(out->M_ii, Mg, NULL, NULL);
    }

    /* m_si = phi_s^T (M [phi_R; I])_o  [§1.3]; modal mass check */
    int32_t S = in->S;
    if (S > 0) {
        out->m_si = calloc((size_t)S * ni, sizeof *out->m_si);
        out->eff = calloc((size_t)S * ni, sizeof *out->eff);
        out->eff_cum_pct = calloc((size_t)S * ni, sizeof *out->eff_cum_pct);
        double *pf = calloc((size_t)n, sizeof *pf), *mf = malloc((size_t)n * sizeof *mf);
        if (!out->m_si || !out->eff || !out->eff_cum_pct || !pf || !mf) {
            free(pf);
            free(mf);
            st = gm_err_set(e, GMSS_E_NOMEM, "scmodal: out of memory");
            goto done;
        }
        double dev = 0;
        for (int32_t s = 0; s < S && !st; s++) {
            const double *ph = in->phi_s + in->ldphi * s;
            for (int32_t o = 0; o < no; o++) {
                if (!isfinite(ph[o])) {
                    st = gm_err_set(e, GMSS_E_ARG, "scmodal: mode %d shape "
                                    "not finite at o-set row %d", s + 1, o);
                    break;
                }
                pf[out->idof_o[o]] = ph[o];
            }
            if (st)
                break;
            sym_mult(in->M, &sm, 1, pf, mf);
            double g = 0;
            for (int32_t o = 0; o < no; o++)
                g += ph[o] * mf[out->idof_o[o]];
            dev = fmax(dev, fabs(g - 1));
            if (fabs(g - 1) > GM_SCM_GENMASS_TOL)
                st = gm_err_set(e, GMSS_E_ARG, "scmodal: mode %d has modal "
                                "mass %.9g, not 1 (rescale with the file's "
                                "generalised mass)", s + 1, g);
            for (int32_t a = 0; a < ni; a++) {
                double v = 0;
                for (int32_t o = 0; o < no; o++)
                    v += ph[o] * Y[out->idof_o[o] + (size_t)n * a];
                out->m_si[s + (size_t)S * a] = v;
            }
        }
        free(pf);
        free(mf);
        out->genmass_maxdev = dev;
        if (st)
            goto done;
    }
    if ((st = scm_effective_mass(S, ni, out->m_si, S, out->M_ii, out->eff,
                                 out->eff_cum_pct, out->M_res, e)))
        goto done;

    /* u_static = K_oo^-1 (M [phi_R; I])_o  [§1.4], same factorisation */
    {
        double *bx = B->x;
        for (int32_t a = 0; a < ni; a++)
            for (int32_t o = 0; o < no; o++)
                bx[o + (size_t)no * a] = Y[out->idof_o[o] + (size_t)n * a];
        X = cholmod_solve(CHOLMOD_A, Lf, B, &cm);
        out->u_static = malloc((size_t)no * ni * sizeof *out->u_static);
        if (!X || !out->u_static) {
            st = gm_err_set(e, GMSS_E_NOMEM, "scmodal: out of memory");
            goto done;
        }
        memcpy(out->u_static, X->x, (size_t)no * ni * sizeof(double));
    }
    if (in->ltm_map) {
        int64_t p = in->ltm_p;
        out->ltm_p = p;
        out->ltm_static = gm_calloc_array((size_t)(p > 0 ? p : 1) * ni,
                                          sizeof *out->ltm_static);
        if (p < 1 || !out->ltm_static) {
            st = gm_err_set(e, p < 1 ? GMSS_E_ARG : GMSS_E_NOMEM,
                            "scmodal: static load map with %lld outputs",
                            (long long)p);
            goto done;
        }
        for (int32_t a = 0; a < ni && !st; a++) {
            double *u = Phi; /* reuse: full vector, interface entries 0 */
            memset(u, 0, (size_t)n * sizeof *u);
            for (int32_t o = 0; o < no; o++)
                u[out->idof_o[o]] = out->u_static[o + (size_t)no * a];
            st = in->ltm_map(in->ltm_user, n, u, p,
                             out->ltm_static + (size_t)p * a, e);
            if (st)
                gm_err_prefix(e, "scmodal: static load map, interface DOF "
                              "%d: ", a + 1);
        }
    }

done:
    cholmod_free_triplet(&T, &cm);
    cholmod_free_sparse(&Koo, &cm);
    cholmod_free_factor(&Lf, &cm);
    cholmod_free_dense(&B, &cm);
    cholmod_free_dense(&X, &cm);
    cholmod_finish(&cm);
    free(where);
    free(Phi);
    free(Y);
    return st;
}

/* ======================================================================
 * Labels, maps
 * ====================================================================== */

int scm_grid_dofs(const gm_matrix *A, int32_t grid, int32_t *idof,
                  int32_t *ni, gm_err *e)
{
    if (!A || !idof || !ni || !A->row_grid || !A->row_comp)
        return gm_err_set(e, GMSS_E_ARG, "scmodal: matrix %s has no DOF "
                          "labels", A ? A->name : "(null)");
    *ni = 0;
    for (int c = 1; c <= 6; c++)
        for (int32_t r = 0; r < A->nrow; r++)
            if (A->row_grid[r] == grid && A->row_comp[r] == c) {
                idof[(*ni)++] = r;
                break;
            }
    if (*ni == 0)
        return gm_err_set(e, GMSS_E_NOTFOUND, "scmodal: grid %d has no rows "
                          "in matrix %s", grid, A->name);
    return GMSS_OK;
}

int scm_dof_geometry(const gm_matrix *A, const gm_grid *grids, int32_t ngrid,
                     double *dof_xyz, int32_t *dof_comp, gm_err *e)
{
    if (!A || !A->row_grid || !A->row_comp || !dof_xyz || !dof_comp ||
        (ngrid > 0 && !grids))
        return gm_err_set(e, GMSS_E_ARG, "scmodal: DOF geometry needs a "
                          "labelled matrix and grids");
    for (int32_t r = 0; r < A->nrow; r++) {
        int32_t g = A->row_grid[r], c = A->row_comp[r];
        const gm_grid *gp = NULL;
        for (int32_t k = 0; k < ngrid && !gp; k++)
            if (grids[k].id == g)
                gp = &grids[k];
        if (c == 0) { /* scalar point */
            dof_comp[r] = 0;
            dof_xyz[3 * r] = dof_xyz[3 * r + 1] = dof_xyz[3 * r + 2] = 0;
            continue;
        }
        if (!gp)
            return gm_err_set(e, GMSS_E_NOTFOUND, "scmodal: matrix %s row %d: "
                              "grid %d not in the geometry", A->name, r + 1,
                              g);
        if (gp->cp != 0 || gp->cd != 0)
            return gm_err_set(e, GMSS_E_UNSUPPORTED, "scmodal: grid %d uses "
                              "coordinate systems cp %d / cd %d; only the "
                              "basic system is supported", g, gp->cp, gp->cd);
        if (c < 1 || c > 6)
            return gm_err_set(e, GMSS_E_ARG, "scmodal: matrix %s row %d: "
                              "component %d", A->name, r + 1, c);
        dof_comp[r] = c;
        memcpy(dof_xyz + 3 * r, gp->x, 3 * sizeof *dof_xyz);
    }
    return GMSS_OK;
}

int scm_map_csc(void *user, int64_t n, const double *u, int64_t p,
                double *out, gm_err *e)
{
    const gm_matrix *C = user;
    if (!C || C->ncol != n || C->nrow != p)
        return gm_err_set(e, GMSS_E_ARG, "scmodal: map matrix is %d x %d, "
                          "need %lld x %lld", C ? C->nrow : 0,
                          C ? C->ncol : 0, (long long)p, (long long)n);
    memset(out, 0, (size_t)p * sizeof *out);
    for (int32_t c = 0; c < C->ncol; c++)
        for (int64_t k = C->colptr[c]; k < C->colptr[c + 1]; k++)
            out[C->rowind[k]] += C->val[k] * u[c];
    return GMSS_OK;
}

void scm_gpwg_move(const double mo[36], const double ref_xyz[3],
                   const double p_xyz[3], double M_p[36])
{
    double d[3], T[36] = {0}, MT[36];
    for (int k = 0; k < 3; k++)
        d[k] = ref_xyz[k] - p_xyz[k];
    for (int k = 0; k < 6; k++)
        T[k + 6 * k] = 1;
    /* theta x d = -[d]x theta, column-major T[row + 6 col] */
    T[0 + 6 * 4] = d[2];
    T[0 + 6 * 5] = -d[1];
    T[1 + 6 * 3] = -d[2];
    T[1 + 6 * 5] = d[0];
    T[2 + 6 * 3] = d[1];
    T[2 + 6 * 4] = -d[0];
    for (int b = 0; b < 6; b++) /* MO T, MO(a,k) = mo[6a + k] */
        for (int a = 0; a < 6; a++) {
            double v = 0;
            for (int k = 0; k < 6; k++)
                v += mo[6 * a + k] * T[k + 6 * b];
            MT[a + 6 * b] = v;
        }
    for (int b = 0; b < 6; b++)
        for (int a = 0; a < 6; a++) {
            double v = 0;
            for (int k = 0; k < 6; k++)
                v += T[k + 6 * a] * MT[k + 6 * b];
            M_p[a + 6 * b] = v;
        }
}

double scm_rigid_mass_diff(const double A[36], const double B[36],
                           int32_t *ia, int32_t *ib)
{
    if (!A || !B)
        return NAN;
    double big = 0, worst = -1;
    for (int k = 0; k < 36; k++)
        big = fmax(big, fabs(B[k]));
    int wa = 0, wb = 0;
    for (int b = 0; b < 6; b++)
        for (int a = 0; a < 6; a++) {
            double s = sqrt(fabs(B[7 * a]) * fabs(B[7 * b]));
            if (!(s > 0))
                s = big > 0 ? big : 1;
            double r = fabs(A[a + 6 * b] - B[a + 6 * b]) / s;
            if (!(r <= worst)) { /* NaN counts as worst */
                worst = r;
                wa = a;
                wb = b;
            }
        }
    if (ia)
        *ia = wa;
    if (ib)
        *ib = wb;
    return worst;
}
