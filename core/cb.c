/* cb.c — Craig–Bampton spacecraft: the q-set eigen-solution, ω_s, m_si,
 * M_ii and the modal form of output transformation matrices (cb.h,
 * doc/craig-bampton.md). */
#include "cb.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "lapack.h"

#define TWO_PI 6.283185307179586476925286766559

/* " (grid G component C)" when the matrix carries DOF labels (DMIG). */
static const char *row_label(const gm_matrix *A, int32_t r, char *buf,
                             size_t cap)
{
    buf[0] = 0;
    if (A->row_grid && A->row_comp && r >= 0 && r < A->nrow)
        snprintf(buf, cap, " (grid %d component %d)", A->row_grid[r],
                 A->row_comp[r]);
    return buf;
}

static const char *nm(const char *s, const char *dflt)
{
    return s ? s : dflt;
}

/* A (n × n CSC) into the dense column-major D (zeroed by the caller):
 * duplicates add up; one stored triangle is mirrored; two are checked for
 * symmetry. */
static int densify(const gm_matrix *A, int32_t n, const char *name, double *D,
                   gm_err *e)
{
    if (A->nrow != n || A->ncol != n)
        return gm_err_set(e, GMSS_E_ARG,
                          "%s: matrix %s is %d x %d, the CB model has %d "
                          "rows (a square a-set matrix, b-set and q-set, is "
                          "needed)",
                          name, A->name, A->nrow, A->ncol, n);
    int lower = 0, upper = 0;
    char lb[64];
    for (int32_t c = 0; c < n; c++)
        for (int64_t p = A->colptr[c]; p < A->colptr[c + 1]; p++) {
            int32_t r = A->rowind[p];
            double v = A->val[p];
            if (r < 0 || r >= n)
                return gm_err_set(e, GMSS_E_FORMAT,
                                  "%s: matrix %s column %d: row index %d "
                                  "outside 1..%d",
                                  name, A->name, c + 1, r + 1, n);
            if (!isfinite(v))
                return gm_err_set(e, GMSS_E_FORMAT,
                                  "%s: matrix %s row %d%s column %d: value "
                                  "%g is not finite",
                                  name, A->name, r + 1,
                                  row_label(A, r, lb, sizeof lb), c + 1, v);
            D[r + (size_t)n * c] += v;
            lower |= r > c;
            upper |= r < c;
        }
    if (lower && upper) {
        double amax = 0;
        for (size_t k = 0; k < (size_t)n * n; k++)
            amax = fmax(amax, fabs(D[k]));
        for (int32_t c = 0; c < n; c++)
            for (int32_t r = c + 1; r < n; r++) {
                double a = D[r + (size_t)n * c], b = D[c + (size_t)n * r];
                if (fabs(a - b) > GM_CB_SYM_RTOL * amax)
                    return gm_err_set(
                        e, GMSS_E_FORMAT,
                        "%s: matrix %s is not symmetric: row %d%s column %d "
                        "holds %.9g but row %d column %d holds %.9g (largest "
                        "|entry| %.6g; a stiffness or mass matrix is "
                        "symmetric)",
                        name, A->name, r + 1, row_label(A, r, lb, sizeof lb),
                        c + 1, a, c + 1, r + 1, b, amax);
            }
    } else {
        for (int32_t c = 0; c < n; c++)
            for (int32_t r = c + 1; r < n; r++) {
                double *a = &D[r + (size_t)n * c], *b = &D[c + (size_t)n * r];
                if (lower)
                    *b = *a;
                else
                    *a = *b;
            }
    }
    return GMSS_OK;
}

void cb_free(gm_cb *cb)
{
    if (!cb)
        return;
    free(cb->idof_b);
    free(cb->idof_q);
    free(cb->lambda);
    free(cb->omega);
    free(cb->X);
    free(cb->m_si);
    free(cb->M_bb);
    free(cb->K_bb);
    free(cb->effmass_frac);
    memset(cb, 0, sizeof *cb);
}

/* dsygvd with its workspace query; A returns the eigenvectors when
 * jobz = "V".  Returns LAPACK's info (or -1000 out of memory). */
static int sygvd(const char *jobz, int32_t n, double *A, double *B, double *w)
{
    gm_lapack_int itype = 1, nn = n, lwork = -1, liwork = -1, info = 0, iq;
    double wq;
    dsygvd_(&itype, jobz, "L", &nn, A, &nn, B, &nn, w, &wq, &lwork, &iq,
            &liwork, &info, 1, 1);
    if (info)
        return info;
    lwork = (gm_lapack_int)wq + 1;
    liwork = iq + 1;
    double *work = malloc((size_t)lwork * sizeof *work);
    gm_lapack_int *iwork = malloc((size_t)liwork * sizeof *iwork);
    if (!work || !iwork) {
        free(work);
        free(iwork);
        return -1000;
    }
    dsygvd_(&itype, jobz, "L", &nn, A, &nn, B, &nn, w, work, &lwork, iwork,
            &liwork, &info, 1, 1);
    free(work);
    free(iwork);
    return info;
}

int cb_compute(const gm_cb_input *in, gm_cb *out, gm_err *e)
{
    if (!out)
        return gm_err_set(e, GMSS_E_ARG, "cb_compute: NULL output");
    memset(out, 0, sizeof *out);
    if (!in || !in->K || !in->M || !in->idof_b)
        return gm_err_set(e, GMSS_E_ARG, "cb_compute: NULL argument");
    const char *kn = nm(in->kname, "K"), *mn = nm(in->mname, "M");
    int32_t n = in->K->nrow, nb = in->nb;
    if (n > GM_CB_MAX_N)
        return gm_err_set(e, GMSS_E_LIMIT,
                          "%s: a CB model of %d rows is above the %d this "
                          "dense solver accepts",
                          kn, n, GM_CB_MAX_N);
    if (n < 2 || nb < 1 || nb >= n)
        return gm_err_set(e, GMSS_E_ARG,
                          "%s: %d rows with %d b-set rows: a CB model needs "
                          "at least one b-set and one q-set row",
                          kn, n, nb);
    int s = GMSS_OK;
    double *K = NULL, *M = NULL, *Kq = NULL, *Mq = NULL, *Kb = NULL,
           *Mb = NULL, *wb = NULL;
    unsigned char *isb = NULL;
    char lb[64], lb2[64];
    int32_t nq = n - nb;
    K = gm_calloc_array((size_t)n * n, sizeof *K);
    M = gm_calloc_array((size_t)n * n, sizeof *M);
    isb = gm_calloc_array((size_t)n, 1);
    out->idof_b = gm_calloc_array((size_t)nb, sizeof *out->idof_b);
    out->idof_q = gm_calloc_array((size_t)nq, sizeof *out->idof_q);
    Kq = gm_calloc_array((size_t)nq * nq, sizeof *Kq);
    Mq = gm_calloc_array((size_t)nq * nq, sizeof *Mq);
    out->lambda = gm_calloc_array((size_t)nq, sizeof(double));
    out->omega = gm_calloc_array((size_t)nq, sizeof(double));
    out->m_si = gm_calloc_array((size_t)nq * nb, sizeof(double));
    out->M_bb = gm_calloc_array((size_t)nb * nb, sizeof(double));
    out->K_bb = gm_calloc_array((size_t)nb * nb, sizeof(double));
    out->effmass_frac = gm_calloc_array((size_t)nb, sizeof(double));
    Kb = gm_calloc_array((size_t)nb * nb, sizeof *Kb);
    Mb = gm_calloc_array((size_t)nb * nb, sizeof *Mb);
    wb = gm_calloc_array((size_t)nb, sizeof *wb);
    if (!K || !M || !isb || !out->idof_b || !out->idof_q || !Kq || !Mq ||
        !out->lambda || !out->omega || !out->m_si || !out->M_bb ||
        !out->K_bb || !out->effmass_frac || !Kb || !Mb || !wb) {
        s = gm_err_set(e, GMSS_E_NOMEM, "cb_compute: out of memory");
        goto done;
    }
    out->n = n;
    out->nb = nb;
    out->nq = nq;
    out->S = nq;
    for (int32_t i = 0; i < nb; i++) {
        int32_t r = in->idof_b[i];
        if (r < 0 || r >= n || isb[r]) {
            s = gm_err_set(e, GMSS_E_ARG,
                           "%s: b-set row %d %s (the model has rows 1..%d)",
                           kn, r + 1,
                           r < 0 || r >= n ? "is out of range"
                                           : "is given twice",
                           n);
            goto done;
        }
        isb[r] = 1;
        out->idof_b[i] = r;
    }
    for (int32_t r = 0, j = 0; r < n; r++)
        if (!isb[r])
            out->idof_q[j++] = r;
    if ((s = densify(in->K, n, kn, K, e)) || (s = densify(in->M, n, mn, M, e)))
        goto done;
    const int32_t *bq = out->idof_b, *qq = out->idof_q;
    /* the q-set blocks and the CB-form check */
    double kqmax = 0, kqoff = 0, mqdev = 0;
    for (int32_t c = 0; c < nq; c++)
        for (int32_t r = 0; r < nq; r++) {
            double k = K[qq[r] + (size_t)n * qq[c]];
            double m = M[qq[r] + (size_t)n * qq[c]];
            Kq[r + (size_t)nq * c] = k;
            Mq[r + (size_t)nq * c] = m;
            kqmax = fmax(kqmax, fabs(k));
            if (r != c)
                kqoff = fmax(kqoff, fabs(k));
            mqdev = fmax(mqdev, fabs(m - (r == c)));
        }
    if (!(kqmax > 0)) {
        s = gm_err_set(e, GMSS_E_FORMAT,
                       "%s: the q-set block K_qq (%d rows) is zero: no "
                       "fixed-interface stiffness (are the b-set rows "
                       "right?)",
                       kn, nq);
        goto done;
    }
    double kbq = 0;
    int32_t kbr = 0, kbc = 0;
    for (int32_t i = 0; i < nb; i++)
        for (int32_t j = 0; j < nq; j++) {
            double v = fabs(K[bq[i] + (size_t)n * qq[j]]);
            if (v > kbq) {
                kbq = v;
                kbr = bq[i];
                kbc = qq[j];
            }
        }
    out->kbq_rel = kbq / kqmax;
    if (out->kbq_rel > GM_CB_KBQ_RTOL) {
        s = gm_err_set(
            e, GMSS_E_FORMAT,
            "%s: not in Craig-Bampton form: K(%d%s, %d%s) = %.9g couples the "
            "b-set and the q-set (%.3g of the largest |K_qq|, above %g): "
            "the b-set rows given are not the model's boundary, or the "
            "matrix is not a CB reduction",
            kn, kbr + 1, row_label(in->K, kbr, lb, sizeof lb), kbc + 1,
            row_label(in->K, kbc, lb2, sizeof lb2),
            K[kbr + (size_t)n * kbc], out->kbq_rel, GM_CB_KBQ_RTOL);
        goto done;
    }
    out->mqq_dev = mqdev;
    out->kqq_offdiag = kqoff / kqmax;
    out->q_modal =
        mqdev <= GM_CB_MODAL_RTOL && out->kqq_offdiag <= GM_CB_MODAL_RTOL;
    /* K_qq x = λ M_qq x, Xᵀ M_qq X = I (method §1: the cantilevered modes
       of the reduced model) */
    int info = sygvd("V", nq, Kq, Mq, out->lambda);
    if (info == -1000) {
        s = gm_err_set(e, GMSS_E_NOMEM, "cb_compute: out of memory");
        goto done;
    }
    if (info > nq) {
        int32_t r = qq[info - nq - 1];
        s = gm_err_set(e, GMSS_E_FORMAT,
                       "%s: the q-set mass M_qq is not positive definite "
                       "(its leading minor of order %d, up to a-set row "
                       "%d%s, is not): a massless q-set coordinate has no "
                       "mode",
                       mn, info - nq, r + 1,
                       row_label(in->M, r, lb, sizeof lb));
        goto done;
    }
    if (info) {
        s = gm_err_set(e, GMSS_E_NUMERIC,
                       "%s, %s: the q-set eigen-solution (dsygvd) failed, "
                       "info %d",
                       kn, mn, info);
        goto done;
    }
    out->X = Kq;
    Kq = NULL;
    for (int32_t k = 0; k < nq; k++) {
        double l = out->lambda[k];
        if (!(l > 0)) {
            s = gm_err_set(e, GMSS_E_FORMAT,
                           "%s, %s: q-set eigenvalue %d is %.9g (rad/s)^2: "
                           "the model fixed at its b-set has a rigid-body "
                           "mode or a mechanism (cantilevered modes have "
                           "positive eigenvalues)",
                           kn, mn, k + 1, l);
            goto done;
        }
        out->omega[k] = sqrt(l);
        double *x = out->X + (size_t)nq * k, big = 0;
        for (int32_t j = 0; j < nq; j++)
            if (fabs(x[j]) > fabs(big))
                big = x[j];
        if (big < 0)
            for (int32_t j = 0; j < nq; j++)
                x[j] = -x[j];
    }
    /* m_si = Xᵀ M_qb, M_ii = M_bb (method §0) */
    for (int32_t i = 0; i < nb; i++) {
        for (int32_t k = 0; k < nq; k++) {
            const double *x = out->X + (size_t)nq * k;
            double a = 0;
            for (int32_t j = 0; j < nq; j++)
                a += x[j] * M[qq[j] + (size_t)n * bq[i]];
            out->m_si[k + (size_t)nq * i] = a;
        }
        for (int32_t j = 0; j < nb; j++) {
            out->M_bb[j + (size_t)nb * i] = M[bq[j] + (size_t)n * bq[i]];
            out->K_bb[j + (size_t)nb * i] = K[bq[j] + (size_t)n * bq[i]];
        }
    }
    for (int32_t i = 0; i < nb; i++) {
        double sum = 0, d = out->M_bb[i + (size_t)nb * i];
        for (int32_t k = 0; k < nq; k++)
            sum += out->m_si[k + (size_t)nq * i] * out->m_si[k + (size_t)nq * i];
        out->effmass_frac[i] = d > 0 ? sum / d : NAN;
    }
    /* the b-set's own free-free frequencies: 0 for a determinate b-set */
    double kbmax = 0;
    for (size_t k = 0; k < (size_t)nb * nb; k++)
        kbmax = fmax(kbmax, fabs(out->K_bb[k]));
    if (kbmax == 0) {
        out->kbb_hz = 0;
    } else {
        memcpy(Kb, out->K_bb, (size_t)nb * nb * sizeof *Kb);
        memcpy(Mb, out->M_bb, (size_t)nb * nb * sizeof *Mb);
        info = sygvd("N", nb, Kb, Mb, wb);
        if (info == -1000) {
            s = gm_err_set(e, GMSS_E_NOMEM, "cb_compute: out of memory");
            goto done;
        }
        double big = 0;
        for (int32_t k = 0; k < nb; k++)
            big = fmax(big, fabs(wb[k]));
        out->kbb_hz = info ? NAN : sqrt(big) / TWO_PI;
    }
done:
    free(K);
    free(M);
    free(isb);
    free(Kq);
    free(Mq);
    free(Kb);
    free(Mb);
    free(wb);
    if (s)
        cb_free(out);
    return s;
}

/* OTM rows per dense block of the modal product (a block of 2048 rows of
 * a 300-mode q-set is 4.9 MB) */
#define CB_OTM_BLOCK 2048

int cb_otm_modal(const gm_cb *cb, const gm_matrix *otm, const char *name,
                 double *modal, double *bnd, gm_err *e)
{
    if (!cb || !otm)
        return gm_err_set(e, GMSS_E_ARG, "cb_otm_modal: NULL argument");
    const char *on = nm(name, "OTM");
    int32_t n = cb->n, nq = cb->nq, nb = cb->nb, S = cb->S;
    if (otm->ncol != n)
        return gm_err_set(e, GMSS_E_FORMAT,
                          "%s: matrix %s has %d columns, the CB model %d "
                          "(b-set %d + q-set %d): an output transformation "
                          "matrix has one column per a-set row of K and M, "
                          "in their order",
                          on, otm->name, otm->ncol, n, nb, nq);
    int32_t p = otm->nrow;
    /* column -> q-set position or -(b-set position) - 1; every entry
       checked, and the columns' rows ascending (for the row blocks) */
    int32_t *where = gm_calloc_array((size_t)n, sizeof *where);
    int64_t *cur = gm_calloc_array((size_t)n, sizeof *cur);
    int32_t pb = p < CB_OTM_BLOCK ? (p > 0 ? p : 1) : CB_OTM_BLOCK;
    /* X a signed permutation (NASTRAN's modal q-set): mode of each q-set
       coordinate and its sign, no product needed */
    int32_t *qmode = gm_calloc_array((size_t)nq, sizeof *qmode);
    double *qsign = gm_calloc_array((size_t)nq, sizeof *qsign);
    int perm = qmode && qsign;
    for (int32_t k = 0; perm && k < S; k++) {
        int nz = 0;
        for (int32_t j = 0; j < nq; j++) {
            double v = cb->X[j + (size_t)nq * k];
            if (v == 0)
                continue;
            if ((v != 1 && v != -1) || nz++ || qsign[j] != 0) {
                perm = 0;
                break;
            }
            qmode[j] = k;
            qsign[j] = v;
        }
        perm &= nz == 1;
    }
    double *B = modal && !perm ? gm_calloc_array((size_t)pb * nq, sizeof *B)
                               : NULL;
    if (!where || !cur || !qmode || !qsign || (modal && !perm && !B)) {
        free(where);
        free(cur);
        free(B);
        free(qmode);
        free(qsign);
        return gm_err_set(e, GMSS_E_NOMEM, "cb_otm_modal: out of memory");
    }
    for (int32_t j = 0; j < nq; j++)
        where[cb->idof_q[j]] = j;
    for (int32_t i = 0; i < nb; i++)
        where[cb->idof_b[i]] = -i - 1;
    int s = GMSS_OK;
    /* full: every column holds every row once (a dense OTM, what OUTPUT4
       writes for MUG1 / MEF1): every output entry is then assigned once
       and the outputs need no zeroing pass first */
    int full = 1;
    for (int32_t c = 0; c < n && !s; c++) {
        cur[c] = otm->colptr[c];
        full &= otm->colptr[c + 1] - otm->colptr[c] == p;
        for (int64_t q = otm->colptr[c]; q < otm->colptr[c + 1]; q++) {
            int32_t r = otm->rowind[q];
            double v = otm->val[q];
            if (r < 0 || r >= p || !isfinite(v) ||
                (q > otm->colptr[c] && r < otm->rowind[q - 1])) {
                s = gm_err_set(e, GMSS_E_FORMAT,
                               "%s: matrix %s row %d column %d: %s %g", on,
                               otm->name, r + 1, c + 1,
                               r < 0 || r >= p ? "row outside the matrix"
                               : !isfinite(v)  ? "non-finite value"
                                               : "rows not ascending, value",
                               v);
                break;
            }
            full &= q == otm->colptr[c] || r > otm->rowind[q - 1];
        }
    }
    /* the product (dgemm, beta 0) writes every modal entry itself */
    if (modal && perm && !full)
        memset(modal, 0, (size_t)p * S * sizeof *modal);
    if (bnd && !full)
        memset(bnd, 0, (size_t)p * nb * sizeof *bnd);
    /* row blocks: B = OTM(r0.., q-set) dense, modal(r0.., :) = B X */
    /* without a product (X a signed permutation) one block: each
       column in one pass */
    const int32_t step = B ? pb : (p > 0 ? p : 1);
    for (int32_t r0 = 0; !s && r0 < p; r0 += step) {
        int32_t r1 = r0 + step < p ? r0 + step : p, m = r1 - r0;
        if (B)
            memset(B, 0, (size_t)pb * nq * sizeof *B);
        for (int32_t c = 0; c < n; c++) {
            int32_t w = where[c];
            int64_t q = cur[c], qe = otm->colptr[c + 1];
            for (; q < qe && otm->rowind[q] < r1; q++) {
                int32_t r = otm->rowind[q];
                if (w < 0) {
                    if (bnd && full)
                        bnd[r + (size_t)p * (-w - 1)] = otm->val[q];
                    else if (bnd)
                        bnd[r + (size_t)p * (-w - 1)] += otm->val[q];
                } else if (B) {
                    B[(r - r0) + (size_t)pb * w] += otm->val[q];
                } else if (modal && full) {
                    if (qsign[w] != 0) /* a q-set row no mode uses */
                        modal[r + (size_t)p * qmode[w]] = qsign[w] * otm->val[q];
                } else if (modal) {
                    modal[r + (size_t)p * qmode[w]] += qsign[w] * otm->val[q];
                }
            }
            cur[c] = q;
        }
        if (B && S > 0) {
            gm_lapack_int mm = m, nn = S, kk = nq, lda = pb, ldb = nq,
                          ldc = p;
            double one = 1, zero = 0;
            dgemm_("N", "N", &mm, &nn, &kk, &one, B, &lda, cb->X, &ldb, &zero,
                   modal + r0, &ldc, 1, 1);
        }
    }
    free(where);
    free(cur);
    free(B);
    free(qmode);
    free(qsign);
    return s;
}

/* Static response of an OTM to unit boundary accelerations (method §1.4,
 * the mode-acceleration form of §8): the reduced model's q-set static
 * solution under the inertial loads of the b-set accelerating,
 * q_static = K_qq⁻¹ M_qb = X Λ⁻¹ Xᵀ M_qb = X Λ⁻¹ m_si, so
 * stat = OTM_q q_static = modal Λ⁻¹ m_si over every mode (p × nb), the sign
 * of Σ_s C φ_s m_si / ω_s² (doc/bounds.md, "Member-load truncation
 * correction in the run"). */
int cb_otm_static(const gm_cb *cb, const double *modal, int32_t p,
                  double *stat, gm_err *e)
{
    if (!cb || !modal || !stat || p < 0)
        return gm_err_set(e, GMSS_E_ARG, "cb_otm_static: bad arguments");
    int32_t S = cb->S, nb = cb->nb;
    if (p == 0 || nb == 0)
        return GMSS_OK;
    double *W = gm_calloc_array((size_t)S * nb + 1, sizeof *W);
    if (!W)
        return gm_err_set(e, GMSS_E_NOMEM, "out of memory");
    for (int32_t i = 0; i < nb; i++)
        for (int32_t k = 0; k < S; k++)
            W[k + (size_t)S * i] = cb->m_si[k + (size_t)S * i] / cb->lambda[k];
    if (S == 0) {
        memset(stat, 0, (size_t)p * nb * sizeof *stat);
    } else {
        gm_lapack_int mm = p, nn = nb, kk = S, lda = p, ldb = S, ldc = p;
        double one = 1, zero = 0;
        dgemm_("N", "N", &mm, &nn, &kk, &one, modal, &lda, W, &ldb, &zero,
               stat, &ldc, 1, 1);
    }
    free(W);
    return GMSS_OK;
}

/* Keep the lowest `keep` modes (the run's spacecraft_cb_keep_modes): S,
 * m_si (repacked S × nb) and effmass_frac (over the kept modes); lambda,
 * omega and X keep their first `keep` entries / columns. */
int cb_keep_modes(gm_cb *cb, int32_t keep, gm_err *e)
{
    if (!cb || keep < 1)
        return gm_err_set(e, GMSS_E_ARG, "cb_keep_modes: keep %d", keep);
    int32_t S = cb->S, nb = cb->nb;
    if (keep >= S)
        return GMSS_OK;
    /* column i moves from k + S i to k + keep i: ascending i, each
       destination at or before its source */
    for (int32_t i = 0; i < nb; i++)
        memmove(cb->m_si + (size_t)keep * i, cb->m_si + (size_t)S * i,
                (size_t)keep * sizeof *cb->m_si);
    cb->S = keep;
    for (int32_t i = 0; i < nb; i++) {
        double sum = 0, d = cb->M_bb[i + (size_t)nb * i];
        for (int32_t k = 0; k < keep; k++)
            sum += cb->m_si[k + (size_t)keep * i] * cb->m_si[k + (size_t)keep * i];
        cb->effmass_frac[i] = d > 0 ? sum / d : NAN;
    }
    return GMSS_OK;
}

/* X a signed permutation (NASTRAN's modal q-set): src[s] the q-set
 * position of mode s and sg[s] its sign; 0 when X is not one. */
static int x_signed_perm(const gm_cb *cb, int32_t *src, double *sg)
{
    int32_t nq = cb->nq, S = cb->S;
    for (int32_t k = 0; k < S; k++) {
        int nz = 0;
        for (int32_t j = 0; j < nq; j++) {
            double v = cb->X[j + (size_t)nq * k];
            if (v == 0)
                continue;
            if ((v != 1 && v != -1) || nz++)
                return 0;
            src[k] = j;
            sg[k] = v;
        }
        if (nz != 1)
            return 0;
    }
    return 1;
}

int cb_otm_modal_dense(const gm_cb *cb, double **otm, int32_t p,
                       int32_t ncol, const char *name, const char *mname,
                       double *bnd, gm_err *e)
{
    if (!cb || !otm || !*otm || p < 0)
        return gm_err_set(e, GMSS_E_ARG, "cb_otm_modal_dense: bad arguments");
    const char *on = nm(name, "OTM");
    int32_t n = cb->n, nq = cb->nq, nb = cb->nb, S = cb->S;
    if (ncol != n)
        return gm_err_set(e, GMSS_E_FORMAT,
                          "%s: matrix %s has %d columns, the CB model %d "
                          "(b-set %d + q-set %d): an output transformation "
                          "matrix has one column per a-set row of K and M, "
                          "in their order",
                          on, nm(mname, "?"), ncol, n, nb, nq);
    double *A = *otm;
    size_t pp = (size_t)p;
    for (int32_t i = 0; bnd && i < nb; i++)
        memcpy(bnd + pp * i, A + pp * cb->idof_b[i], pp * sizeof *A);
    int32_t *src = gm_calloc_array((size_t)S + 1, sizeof *src);
    double *sg = gm_calloc_array((size_t)S + 1, sizeof *sg);
    if (!src || !sg) {
        free(src);
        free(sg);
        return gm_err_set(e, GMSS_E_NOMEM, "cb_otm_modal_dense: out of memory");
    }
    int s = GMSS_OK;
    if (x_signed_perm(cb, src, sg)) {
        /* in place: column s <- sg[s] * column idof_q[src[s]].  A column
           is overwritten only once no later move reads it: a move whose
           destination nobody still needs goes first (chains), the rest
           are cycles, done through one saved column */
        int32_t *from = gm_calloc_array((size_t)S + 1, sizeof *from);
        int32_t *need = gm_calloc_array((size_t)n + 1, sizeof *need);
        unsigned char *done = gm_calloc_array((size_t)S + 1, 1);
        double *tmp = gm_calloc_array(pp + 1, sizeof *tmp);
        if (!from || !need || !done || !tmp)
            s = gm_err_set(e, GMSS_E_NOMEM, "cb_otm_modal_dense: out of memory");
        for (int32_t k = 0; !s && k < S; k++) {
            from[k] = cb->idof_q[src[k]];
            if (from[k] != k)
                need[from[k]]++;
        }
        for (int32_t k0 = 0; !s && k0 < S; k0++) {
            /* follow the chain from a destination no pending move reads */
            for (int32_t k = k0; k < S && !done[k] && need[k] == 0;) {
                double *d = A + pp * k;
                const double *a = A + pp * from[k];
                for (size_t r = 0; r < pp; r++)
                    d[r] = sg[k] * a[r];
                done[k] = 1;
                int32_t c = from[k];
                if (c != k)
                    need[c]--;
                k = c; /* its column is free now, if it is a destination */
            }
        }
        for (int32_t k0 = 0; !s && k0 < S; k0++) {
            if (done[k0])
                continue;
            /* a cycle k0 <- from[k0] <- ... <- k0: save k0's column */
            memcpy(tmp, A + pp * k0, pp * sizeof *tmp);
            int32_t k = k0;
            for (;;) {
                double *d = A + pp * k;
                int32_t c = from[k];
                const double *a = c == k0 ? tmp : A + pp * c;
                for (size_t r = 0; r < pp; r++)
                    d[r] = sg[k] * a[r];
                done[k] = 1;
                if (c == k0)
                    break;
                k = c;
            }
        }
        free(from);
        free(need);
        free(done);
        free(tmp);
    } else if (S > 0 && p > 0) {
        /* modal = OTM_q X, row blocks of the q-set columns (dgemm) */
        double *modal = gm_calloc_array(pp * S, sizeof *modal);
        int32_t pb = p < CB_OTM_BLOCK ? p : CB_OTM_BLOCK;
        double *B = gm_calloc_array((size_t)pb * nq, sizeof *B);
        if (!modal || !B) {
            free(modal);
            s = gm_err_set(e, GMSS_E_NOMEM, "cb_otm_modal_dense: out of memory");
        }
        for (int32_t r0 = 0; !s && r0 < p; r0 += pb) {
            int32_t m = r0 + pb < p ? pb : p - r0;
            for (int32_t j = 0; j < nq; j++)
                memcpy(B + (size_t)pb * j, A + pp * cb->idof_q[j] + r0,
                       (size_t)m * sizeof *B);
            gm_lapack_int mm = m, nn = S, kk = nq, lda = pb, ldb = nq,
                          ldc = p;
            double one = 1, zero = 0;
            dgemm_("N", "N", &mm, &nn, &kk, &one, B, &lda, cb->X, &ldb, &zero,
                   modal + r0, &ldc, 1, 1);
        }
        free(B);
        if (!s) {
            free(A);
            *otm = modal;
        }
    }
    free(src);
    free(sg);
    return s;
}
