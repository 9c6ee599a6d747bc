/* recover.c — Appendix C recovery of the rigid-mass-loaded LV modes and the
 * modal-acceleration routes of method.md §2; see recover.h. */
#define _DEFAULT_SOURCE 1 /* madvise MADV_HUGEPAGE (recover_alloc_big) */
#include "recover.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/mman.h>

#include "lapack.h"
#include "modeset.h" /* gm_calloc_array */
#include "pair.h"    /* GM_PAIR_MAX_NI */

/* not in lapack.h */
double dlange_(const char *norm, const gm_lapack_int *m,
               const gm_lapack_int *n, const double *a,
               const gm_lapack_int *lda, double *work, size_t);
/* dggev3 (LAPACK >= 3.6.0): same job and arguments as dggev, blocked
 * Hessenberg-triangular reduction (dgghd3); from LAPACK 3.10 its QZ is the
 * multishift QZ with aggressive early deflation (dlaqz0). */
void dggev3_(const char *jobvl, const char *jobvr, const gm_lapack_int *n,
             double *a, const gm_lapack_int *lda, double *b,
             const gm_lapack_int *ldb, double *alphar, double *alphai,
             double *beta, double *vl, const gm_lapack_int *ldvl,
             double *vr, const gm_lapack_int *ldvr, double *work,
             const gm_lapack_int *lwork, gm_lapack_int *info, size_t,
             size_t);
void dgemv_(const char *trans, const gm_lapack_int *m, const gm_lapack_int *n,
            const double *alpha, const double *a, const gm_lapack_int *lda,
            const double *x, const gm_lapack_int *incx, const double *beta,
            double *y, const gm_lapack_int *incy, size_t);
void dsyrk_(const char *uplo, const char *trans, const gm_lapack_int *n,
            const gm_lapack_int *k, const double *alpha, const double *a,
            const gm_lapack_int *lda, const double *beta, double *c,
            const gm_lapack_int *ldc, size_t, size_t);
double dlansy_(const char *norm, const char *uplo, const gm_lapack_int *n,
               const double *a, const gm_lapack_int *lda, double *work,
               size_t, size_t);
void dpotri_(const char *uplo, const gm_lapack_int *n, double *a,
             const gm_lapack_int *lda, gm_lapack_int *info, size_t);
void dpocon_(const char *uplo, const gm_lapack_int *n, const double *a,
             const gm_lapack_int *lda, const double *anorm, double *rcond,
             double *work, gm_lapack_int *iwork, gm_lapack_int *info, size_t);

#define TWO_PI (2 * 3.14159265358979323846)

/* Symmetry of M_iid / M0 must hold to this fraction of their largest entry:
 * matrices read from files carry 6-8 significant digits. */
#define RECOVER_SYM_TOL 1e-6

/* LV roots closer than this (relative, or both below the rigid-body
 * threshold) are one repeated root: dggev returns vectors that span its
 * eigenspace but are not Mt-orthogonal (the composite's rigid-body modes,
 * lambda = 0 three or six times), so they are Mt-orthogonalised.  dggev's
 * roots of a well-conditioned pencil carry ~1e-12 relative error. */
#define RECOVER_CLUSTER_RTOL 1e-9

/* Largest |Im lambda| / |lambda| of a complex pair that is taken as a real
 * double root split by rounding (when its mass g says it is real; see
 * recover_modes).  sqrt(DBL_EPSILON): QZ perturbs a double root by about
 * sqrt(eps) at worst; the axisymmetric test model shows 2e-15. */
#define RECOVER_SPLIT_RTOL 1.5e-8

/* A composite mode whose (m_d phi_ic)^2 is below this fraction of the
 * largest is no pole of m_d H_c m_d^T (recover_zeta): the interface
 * participation of a mode with no interface motion is rounding (1e-16). */
#define RECOVER_ZETA_RESID 1e-24

/* A dummy mode's m_d adds a direction to the span the residual-flexibility
 * fit determines when it is independent of the others to this fraction. */
#define RECOVER_SPAN_RTOL 1e-6

/* Arrays of at least RECOVER_HUGE_MIN bytes are 2 MB aligned and advised as
 * transparent huge pages (issue 20).  A recovery touches five or six fresh
 * N x N arrays (Mt, Kt, A, B, VR, V: ~70 MB at N = 1200); on this virtual
 * machine a 4 KB page fault costs several us, and the faults were ~0.1 of
 * the 0.91 CPU-s of the N = 1200 recovery (doc/recovery.md, session 12).
 * Same arithmetic, so results are bit-identical.  Zeroed like calloc;
 * released with free(). */
#define RECOVER_HUGE_BYTES ((size_t)1 << 21)
#define RECOVER_HUGE_MIN (4 * RECOVER_HUGE_BYTES)
static double *recover_alloc_big(size_t n)
{
    if (n > SIZE_MAX / sizeof(double))
        return NULL;
    size_t bytes = n * sizeof(double);
    if (bytes < RECOVER_HUGE_MIN)
        return gm_calloc_array(n, sizeof(double));
    void *p = NULL;
    if (posix_memalign(&p, RECOVER_HUGE_BYTES, bytes) != 0)
        return NULL;
#ifdef MADV_HUGEPAGE
    (void)madvise(p, bytes & ~(RECOVER_HUGE_BYTES - 1),
                  MADV_HUGEPAGE); /* a hint only */
#endif
    memset(p, 0, bytes);
    return p;
}

static double *dup_array(const double *a, size_t n)
{
    double *p = gm_calloc_array(n ? n : 1, sizeof *p);
    if (p && a && n)
        memcpy(p, a, n * sizeof *p);
    return p;
}

void recover_free(gm_recovery *r)
{
    if (!r)
        return;
    free(r->Omega);
    free(r->V);
    free(r->Psi);
    free(r->xi);
    free(r->root);
    free(r->Mt);
    free(r->Kt);
    free(r->phi_ic);
    free(r->omega_c);
    free(r->omega_d);
    free(r->m_di);
    free(r->M_iid);
    free(r->M0);
    free(r->K_bbd);
    free(r->K0);
    memset(r, 0, sizeof *r);
}

const char *recover_class_name(int cls)
{
    switch (cls) {
    case GM_ROOT_LV: return "LV";
    case GM_ROOT_COMPLEX: return "complex";
    case GM_ROOT_NULLMASS: return "null-mass";
    case GM_ROOT_PAIRED: return "paired";
    default: return "?";
    }
}

/* ---- input checks and the pencil [C-9], [C-10] ------------------------ */

static int check_finite(const double *a, size_t n, const char *what,
                        gm_err *e)
{
    for (size_t k = 0; k < n; k++)
        if (!isfinite(a[k]))
            return gm_err_set(e, GMSS_E_ARG, "recover: %s entry %zu is %g",
                              what, k, a[k]);
    return GMSS_OK;
}

static int check_sym(const double *a, int n, const char *what, gm_err *e)
{
    double big = 0;
    for (int k = 0; k < n * n; k++)
        big = fmax(big, fabs(a[k]));
    for (int i = 0; i < n; i++)
        for (int j = 0; j < i; j++)
            if (fabs(a[i + n * j] - a[j + n * i]) > RECOVER_SYM_TOL * big)
                return gm_err_set(e, GMSS_E_ARG, "recover: %s not symmetric "
                                  "at (%d,%d): %g vs %g", what, i, j,
                                  a[i + n * j], a[j + n * i]);
    return GMSS_OK;
}

static int check_input(const gm_recover_input *in,
                       const gm_recover_boundary *bd, gm_err *e)
{
    const double *K_bbd = bd ? bd->K_bbd : NULL, *K0 = bd ? bd->K0 : NULL;
    if (!in)
        return gm_err_set(e, GMSS_E_ARG, "recover: NULL input");
    if (in->ni < 1 || in->ni > GM_PAIR_MAX_NI || in->C < 1 || in->Sd < 0)
        return gm_err_set(e, GMSS_E_ARG, "recover: dimensions n_i %d (1..%d), "
                          "C %d (>= 1), S_d %d (>= 0)", in->ni, GM_PAIR_MAX_NI,
                          in->C, in->Sd);
    if ((long)in->C + in->Sd > GM_RECOVER_MAX_N)
        return gm_err_set(e, GMSS_E_LIMIT, "recover: C + S_d = %ld above "
                          "GM_RECOVER_MAX_N %d", (long)in->C + in->Sd,
                          GM_RECOVER_MAX_N);
    if (!in->phi_ic || !in->omega_c || !in->M_iid ||
        (in->Sd > 0 && (!in->omega_d || !in->m_di)))
        return gm_err_set(e, GMSS_E_ARG, "recover: NULL input array");
    size_t ni = (size_t)in->ni, C = (size_t)in->C, Sd = (size_t)in->Sd;
    int rc;
    if ((rc = check_finite(in->phi_ic, ni * C, "phi_ic", e)) ||
        (rc = check_finite(in->omega_c, C, "omega_c", e)) ||
        (rc = check_finite(in->M_iid, ni * ni, "M_ii,d", e)) ||
        (Sd && (rc = check_finite(in->omega_d, Sd, "omega_d", e))) ||
        (Sd && (rc = check_finite(in->m_di, Sd * ni, "m_di", e))) ||
        (in->M0 && (rc = check_finite(in->M0, ni * ni, "M0", e))) ||
        (K_bbd && (rc = check_finite(K_bbd, ni * ni, "K_bb,d", e))) ||
        (K0 && (rc = check_finite(K0, ni * ni, "K0", e))))
        return rc;
    for (size_t c = 0; c < C; c++)
        if (in->omega_c[c] < 0)
            return gm_err_set(e, GMSS_E_ARG, "recover: omega_c[%zu] = %g < 0",
                              c, in->omega_c[c]);
    for (size_t d = 0; d < Sd; d++)
        if (!(in->omega_d[d] > 0))
            return gm_err_set(e, GMSS_E_ARG, "recover: omega_d[%zu] = %g "
                              "(cantilevered dummy modes are elastic, > 0)",
                              d, in->omega_d[d]);
    if ((rc = check_sym(in->M_iid, in->ni, "M_ii,d", e)) ||
        (in->M0 && (rc = check_sym(in->M0, in->ni, "M0", e))) ||
        (K_bbd && (rc = check_sym(K_bbd, in->ni, "K_bb,d", e))) ||
        (K0 && (rc = check_sym(K0, in->ni, "K0", e))))
        return rc;
    return GMSS_OK;
}

int recover_pencil_build(const gm_recover_input *in, double *Mt, double *Kt,
                         gm_err *e)
{
    return recover_pencil_build_ex(in, NULL, Mt, Kt, e);
}

int recover_pencil_build_ex(const gm_recover_input *in,
                            const gm_recover_boundary *bd, double *Mt,
                            double *Kt, gm_err *e)
{
    const double *K_bbd = bd ? bd->K_bbd : NULL, *K0 = bd ? bd->K0 : NULL;
    int rc = check_input(in, bd, e);
    if (rc)
        return rc;
    if (!Mt || !Kt)
        return gm_err_set(e, GMSS_E_ARG, "recover_pencil_build: NULL output");
    int ni = in->ni, C = in->C, Sd = in->Sd;
    size_t N = (size_t)C + Sd;
    memset(Mt, 0, N * N * sizeof *Mt);
    memset(Kt, 0, N * N * sizeof *Kt);
    double dM[GM_PAIR_MAX_NI * GM_PAIR_MAX_NI];
    for (int k = 0; k < ni * ni; k++)
        dM[k] = in->M_iid[k] - (in->M0 ? in->M0[k] : 0);
    /* t = dM phi_ic (ni x C), then Mt_cc = I - phi_ci t */
    double *t = gm_calloc_array((size_t)ni * C, sizeof *t);
    if (!t)
        return gm_err_set(e, GMSS_E_NOMEM, "recover_pencil_build: out of "
                          "memory");
    for (int c = 0; c < C; c++)
        for (int a = 0; a < ni; a++) {
            double s = 0;
            for (int b = 0; b < ni; b++)
                s += dM[a + ni * b] * in->phi_ic[b + (size_t)ni * c];
            t[a + (size_t)ni * c] = s;
        }
    for (int c2 = 0; c2 < C; c2++)
        for (int c1 = 0; c1 < C; c1++) {
            double s = 0;
            for (int a = 0; a < ni; a++)
                s += in->phi_ic[a + (size_t)ni * c1] * t[a + (size_t)ni * c2];
            Mt[c1 + N * c2] = (c1 == c2 ? 1.0 : 0.0) - s;
        }
    free(t);
    /* off-diagonal blocks -phi_ci m_id and -m_di phi_ic, and -I_Sd */
    for (int d = 0; d < Sd; d++) {
        for (int c = 0; c < C; c++) {
            double s = 0;
            for (int a = 0; a < ni; a++)
                s += in->m_di[d + (size_t)Sd * a] *
                     in->phi_ic[a + (size_t)ni * c];
            Mt[c + N * (C + d)] = -s;
            Mt[(C + d) + N * c] = -s;
        }
        Mt[(C + d) * (N + 1)] = -1;
    }
    for (int c = 0; c < C; c++)
        Kt[c * (N + 1)] = in->omega_c[c] * in->omega_c[c];
    for (int d = 0; d < Sd; d++)
        Kt[(C + d) * (N + 1)] = -in->omega_d[d] * in->omega_d[d];
    if (K_bbd || K0) {
        /* multi-point interface (issue 17): the dummy's boundary stiffness
         * out, K0 in: Kt_cc -= phi_ci (K_bb,d - K0) phi_ic */
        double dK[GM_PAIR_MAX_NI * GM_PAIR_MAX_NI];
        for (int k = 0; k < ni * ni; k++)
            dK[k] = (K_bbd ? K_bbd[k] : 0) - (K0 ? K0[k] : 0);
        double *t = gm_calloc_array((size_t)ni * C, sizeof *t);
        if (!t)
            return gm_err_set(e, GMSS_E_NOMEM, "recover_pencil_build: out "
                              "of memory");
        for (int c = 0; c < C; c++)
            for (int a = 0; a < ni; a++) {
                double s = 0;
                for (int b = 0; b < ni; b++)
                    s += dK[a + ni * b] * in->phi_ic[b + (size_t)ni * c];
                t[a + (size_t)ni * c] = s;
            }
        /* the rigid-body composite modes (omega_c = 0) move the interface
         * rigidly, which a boundary stiffness does not resist: their rows
         * and columns of the term are exactly 0 (computed, they would be
         * rounding that turns the zero roots into tiny complex pairs) */
        for (int c2 = 0; c2 < C; c2++)
            for (int c1 = 0; c1 < C; c1++) {
                if (in->omega_c[c1] == 0 || in->omega_c[c2] == 0)
                    continue;
                double s = 0;
                for (int a = 0; a < ni; a++)
                    s += in->phi_ic[a + (size_t)ni * c1] *
                         t[a + (size_t)ni * c2];
                Kt[c1 + N * c2] -= s;
            }
        free(t);
    }
    return GMSS_OK;
}

/* ---- solve and classify -------------------------------------------------- */

/* y = A x, A n x n column-major */
static void matvec(int n, const double *A, const double *x, double *y)
{
    for (int i = 0; i < n; i++)
        y[i] = 0;
    for (int j = 0; j < n; j++) {
        double xj = x[j];
        if (xj == 0)
            continue;
        const double *col = A + (size_t)n * j;
        for (int i = 0; i < n; i++)
            y[i] += col[i] * xj;
    }
}

static double dot(int n, const double *a, const double *b)
{
    double s = 0;
    for (int i = 0; i < n; i++)
        s += a[i] * b[i];
    return s;
}

/* 1-norm reciprocal condition number of Mt; *rcond = 0 if exactly singular */
/* rcond of Mt (1-norm, dgecon) from its LU, which is left in LU (N x N)
 * and ipiv for pencil_eig (issue 20: the standard form factored Mt a second
 * time, ~0.04 CPU-s at N = 1200).  A singular U gives rcond = 0. */
static int pencil_rcond(int N, const double *Mt, double *rcond, double *LU,
                        gm_lapack_int *ipiv, gm_err *e)
{
    size_t NN = (size_t)N * N;
    double *work = gm_calloc_array(4 * (size_t)N, sizeof *work);
    gm_lapack_int *iwork = gm_calloc_array((size_t)N, sizeof *iwork);
    int rc = GMSS_OK;
    if (!work || !iwork) {
        rc = gm_err_set(e, GMSS_E_NOMEM, "recover: out of memory (N %d)", N);
        goto done;
    }
    memcpy(LU, Mt, NN * sizeof(double));
    double anorm = dlange_("1", &N, &N, LU, &N, work, 1);
    gm_lapack_int info = 0;
    dgetrf_(&N, &N, LU, &N, ipiv, &info);
    if (info > 0) {
        *rcond = 0;
        goto done;
    }
    dgecon_("1", &N, LU, &N, &anorm, rcond, work, iwork, &info, 1);
done:
    free(work);
    free(iwork);
    return rc;
}

static int cmp_root_re(const void *a, const void *b)
{
    const gm_root *x = a, *y = b;
    if (x->lambda_re != y->lambda_re)
        return x->lambda_re < y->lambda_re ? -1 : 1;
    return (x->lambda_im > y->lambda_im) - (x->lambda_im < y->lambda_im);
}

size_t recover_root_table(const gm_recovery *r, char *buf, size_t n)
{
    size_t used = 0;
    char line[320];
    if (buf && n)
        buf[0] = '\0';
    if (!r)
        return 0;
    for (int k = -1; k < r->nroot; k++) {
        int m;
        if (k < 0) {
            m = snprintf(line, sizeof line, "root  lambda_re  lambda_im  "
                         "f_Hz  g  class  reason  nearest_dummy_Hz  dummy  "
                         "attach  zeta_Hz  margin  trunc_est  refuses\n");
        } else {
            const gm_root *p = &r->root[k];
            m = snprintf(line, sizeof line,
                         "%d %.9g %.3g %.6g %.3g %s %s %.6g %d %.3g %.6g "
                         "%.3g %.3g %s\n", k,
                         p->lambda_re, p->lambda_im, p->freq_hz, p->g,
                         recover_class_name(p->cls), p->reason,
                         p->nearest_d >= 0 ? p->nearest_d_hz : NAN,
                         p->dummy + 1, p->attach, p->zeta_hz, p->margin,
                         p->trunc_est, p->problem ? "yes" : "no");
        }
        if (m < 0)
            continue;
        if (buf && used + (size_t)m < n)
            memcpy(buf + used, line, (size_t)m + 1);
        else if (buf && used < n)
            buf[used] = '\0';
        used += (size_t)m;
    }
    return used;
}

/* Anti-resonance of dummy mode d (recover.h): zero of
 * h(lambda) = sum_c (m_d phi_ic)^2 / (omega_c^2 - lambda), increasing
 * between consecutive poles, in the pole interval around omega_d^2. */
/* s = m_d phi_c, the residue's root of composite mode c in h (recover_zeta) */
static double zeta_resid(const gm_recover_input *in, int d, int c)
{
    int ni = in->ni, Sd = in->Sd;
    double s = 0;
    for (int a = 0; a < ni; a++)
        s += in->m_di[d + (size_t)Sd * a] * in->phi_ic[a + (size_t)ni * c];
    return s;
}

double recover_zeta(const gm_recover_input *in, int d)
{
    int C = in->C;
    double L = in->omega_d[d] * in->omega_d[d], amax = 0;
    /* the squared residues s^2, computed once (the bisection below used to
     * recompute them every step: ~15 ms of the N = 1200 recovery, issue
     * 20); without the memory, computed as before, with the same values */
    double *s2 = malloc((size_t)(C > 0 ? C : 1) * sizeof *s2);
    for (int c = 0; c < C; c++) {
        double s = zeta_resid(in, d, c);
        if (s2)
            s2[c] = s * s;
        amax = fmax(amax, s * s);
    }
    if (amax == 0) {
        free(s2);
        return L;
    }
    double lo = -INFINITY, hi = INFINITY;
    for (int c = 0; c < C; c++) {
        double ss = s2 ? s2[c] : zeta_resid(in, d, c) * zeta_resid(in, d, c);
        if (ss <= RECOVER_ZETA_RESID * amax)
            continue; /* no residue: not a pole of h */
        double p = in->omega_c[c] * in->omega_c[c];
        if (p == L) {
            free(s2);
            return L; /* a composite mode exactly at omega_d: h has a pole,
                         not a zero, there; no measure of the violation */
        }
        if (p < L)
            lo = fmax(lo, p);
        else
            hi = fmin(hi, p);
    }
    if (!isfinite(lo) || !isfinite(hi)) {
        free(s2);
        return INFINITY; /* h has one sign beyond the outermost pole */
    }
    double x0 = lo, x1 = hi;
    for (int it = 0; it < 200 && x1 - x0 > 1e-15 * fmax(fabs(x1), 1e-300);
         it++) {
        double xm = 0.5 * (x0 + x1), h = 0;
        if (xm <= x0 || xm >= x1)
            break;
        for (int c = 0; c < C; c++) {
            double ss =
                s2 ? s2[c] : zeta_resid(in, d, c) * zeta_resid(in, d, c);
            if (ss <= RECOVER_ZETA_RESID * amax)
                continue;
            h += ss / (in->omega_c[c] * in->omega_c[c] - xm);
        }
        if (h < 0)
            x0 = xm;
        else
            x1 = xm;
    }
    free(s2);
    return 0.5 * (x0 + x1);
}

/* Classification (recover.h, steps 1-3) on r->root (sorted by Re lambda).
 * att[k * Sd + d]: attachment of sorted root k to dummy mode d; zeta[d]
 * the anti-resonances (rad/s)^2.  Returns the number of negative-type
 * units found (S_d when the classification could be made), or -1 when a
 * unit found no g > 0 partner. */
static int classify_roots(gm_recovery *r, const double *att,
                          const double *zeta, int *unit_a, int *unit_b,
                          int *unit_d)
{
    int N = r->nroot, Sd = r->Sd, nunit = 0;
    gm_root *rt = r->root;
    for (int k = 0; k < N; k++) {
        rt[k].partner = -1;
        rt[k].lv_index = -1;
        rt[k].dummy = -1;
        rt[k].margin = NAN;
        rt[k].trunc_est = NAN;
        rt[k].problem = 0;
        rt[k].trusted = rt[k].freq_hz < r->f_trust_hz;
        rt[k].attach = 0;
        rt[k].attach_d = -1;
        for (int d = 0; d < Sd; d++)
            if (att[(size_t)k * Sd + d] > rt[k].attach) {
                rt[k].attach = att[(size_t)k * Sd + d];
                rt[k].attach_d = d;
            }
        rt[k].zeta_hz = rt[k].attach_d >= 0
                            ? sqrt(zeta[rt[k].attach_d]) / TWO_PI : NAN;
        if (rt[k].lambda_im != 0) {
            rt[k].cls = GM_ROOT_COMPLEX;
            snprintf(rt[k].reason, sizeof rt[k].reason, "complex pair");
        } else {
            rt[k].cls = GM_ROOT_LV; /* provisional */
            rt[k].reason[0] = '\0';
        }
    }
    /* 1. units: complex pairs */
    for (int k = 0; k < N; k++)
        if (rt[k].cls == GM_ROOT_COMPLEX && rt[k].partner < 0) {
            /* the conjugate: dggev's two betas of a pair may differ in
             * the last bits, so the nearest conjugate, not an equal one */
            int j = N;
            double best = INFINITY,
                   mod = hypot(rt[k].lambda_re, rt[k].lambda_im);
            for (int q = k + 1; q < N; q++) {
                if (rt[q].cls != GM_ROOT_COMPLEX || rt[q].partner >= 0)
                    continue;
                double dd = hypot(rt[q].lambda_re - rt[k].lambda_re,
                                  rt[q].lambda_im + rt[k].lambda_im);
                if (dd < best && dd <= RECOVER_CLUSTER_RTOL * mod) {
                    best = dd;
                    j = q;
                }
            }
            if (j < N) {
                rt[k].partner = j;
                rt[j].partner = k;
            }
            unit_a[nunit] = k;
            unit_b[nunit++] = j < N ? j : -1;
        }
    /* null-mass twins: |g| < tol, two beside the same dummy frequency,
     * closest first (a dummy double root split by rounding; a lone
     * |g| < tol root is an LV root very close to a dummy root, e.g.
     * g = 9e-6 at 6e-6 from one at 3178.6 Hz in the N = 600 benchmark) */
    for (;;) {
        int bi = -1, bj = -1;
        double best = INFINITY;
        for (int k = 0; k < N; k++) {
            if (rt[k].cls != GM_ROOT_LV || fabs(rt[k].g) >= GM_RECOVER_G_TOL)
                continue;
            for (int j = k + 1; j < N; j++) {
                if (rt[j].cls != GM_ROOT_LV ||
                    fabs(rt[j].g) >= GM_RECOVER_G_TOL ||
                    rt[j].nearest_d != rt[k].nearest_d)
                    continue;
                double dd = fabs(rt[k].freq_hz - rt[j].freq_hz);
                if (dd < best) {
                    best = dd;
                    bi = k;
                    bj = j;
                }
                break;
            }
        }
        if (bi < 0)
            break;
        rt[bi].cls = rt[bj].cls = GM_ROOT_NULLMASS;
        rt[bi].partner = bj;
        rt[bj].partner = bi;
        unit_a[nunit] = bi;
        unit_b[nunit++] = bj;
    }
    /* lone negative-mass roots */
    for (int k = 0; k < N; k++)
        if (rt[k].cls == GM_ROOT_LV && rt[k].g < 0) {
            rt[k].cls = GM_ROOT_PAIRED;
            snprintf(rt[k].reason, sizeof rt[k].reason, "g<0, unassigned");
            unit_a[nunit] = k;
            unit_b[nunit++] = -1;
        }
    if (nunit != Sd)
        return nunit;
    /* 2. each unit to a dummy mode, one unit per mode, nearest first
     * (relative distance of Re lambda to omega_d^2; of the unit's nearer
     * root for twins).  The attachment is not used here: at a dummy double
     * root (every composite mode kept) the eigenvectors of the pair are an
     * arbitrary basis and |v_d|^2 / |v^T Mt v| of any mode can be large. */
    /* d_taken[d]: dummy mode d has a unit (was a scan of unit_d for every
     * (u, d): O(S_d^4), 0.2 CPU-s at S_d = 201; same greedy order) */
    char *d_taken = calloc((size_t)Sd + 1, 1);
    if (!d_taken)
        return -1;
    for (int u = 0; u < nunit; u++)
        unit_d[u] = -1;
    for (int step = 0; step < nunit; step++) {
        int bu = -1, bd = -1;
        double best = INFINITY;
        for (int u = 0; u < nunit; u++) {
            if (unit_d[u] >= 0)
                continue;
            for (int d = 0; d < Sd; d++) {
                if (d_taken[d])
                    continue;
                double w2 = r->omega_d[d] * r->omega_d[d];
                double c = fabs(rt[unit_a[u]].lambda_re - w2) / w2;
                if (unit_b[u] >= 0)
                    c = fmin(c, fabs(rt[unit_b[u]].lambda_re - w2) / w2);
                if (c < best) {
                    best = c;
                    bu = u;
                    bd = d;
                }
            }
        }
        unit_d[bu] = bd;
        d_taken[bd] = 1;
        rt[unit_a[bu]].dummy = bd;
        if (unit_b[bu] >= 0)
            rt[unit_b[bu]].dummy = bd;
    }
    free(d_taken);
    for (int u = 0; u < nunit; u++) {
        int a = unit_a[u], b = unit_b[u], d = unit_d[u];
        double fd = r->omega_d[d] / TWO_PI;
        if (rt[a].cls == GM_ROOT_COMPLEX) {
            for (int k = 0; k < 2; k++) {
                int q = k ? b : a;
                if (q < 0)
                    continue;
                snprintf(rt[q].reason, sizeof rt[q].reason,
                         "complex pair, dummy %d (%.5g Hz)", d + 1, fd);
                if (rt[q].freq_hz < 3 * r->f_trust_hz &&
                    fabs(rt[q].freq_hz - fd) > GM_RECOVER_CX_RTOL * fd) {
                    rt[q].problem = 1;
                    snprintf(rt[q].reason, sizeof rt[q].reason,
                             "complex, %.0f%% from dummy %d: LV?",
                             100 * fabs(rt[q].freq_hz / fd - 1), d + 1);
                }
            }
        } else if (rt[a].cls == GM_ROOT_NULLMASS) {
            snprintf(rt[a].reason, sizeof rt[a].reason, "|g| < %g, twin %d, "
                     "dummy %d", GM_RECOVER_G_TOL, b, d + 1);
            snprintf(rt[b].reason, sizeof rt[b].reason, "|g| < %g, twin %d, "
                     "dummy %d", GM_RECOVER_G_TOL, a, d + 1);
        }
    }
    /* 3. partners of the lone g < 0 roots: the g > 0 real root nearest
     * zeta_d, the unit with the nearest partner (relative) first */
    for (;;) {
        int bu = -1, bk = -1, bk2 = -1;
        double best = INFINITY, best2 = INFINITY;
        for (int u = 0; u < nunit; u++) {
            if (rt[unit_a[u]].cls != GM_ROOT_PAIRED ||
                rt[unit_a[u]].partner >= 0)
                continue;
            int d = unit_d[u];
            double ref = isfinite(zeta[d]) ? zeta[d]
                                           : r->omega_d[d] * r->omega_d[d];
            double d1 = INFINITY, d2 = INFINITY;
            int k1 = -1, k2 = -1;
            for (int k = 0; k < N; k++) {
                if (rt[k].cls != GM_ROOT_LV || !(rt[k].g > 0))
                    continue;
                double dist = fabs(rt[k].lambda_re - ref) / ref;
                if (dist < d1) {
                    d2 = d1, k2 = k1;
                    d1 = dist, k1 = k;
                } else if (dist < d2) {
                    d2 = dist, k2 = k;
                }
            }
            if (k1 < 0)
                return -1;
            if (d1 < best) {
                best = d1, best2 = d2;
                bu = u, bk = k1, bk2 = k2;
            }
        }
        if (bu < 0)
            break;
        int a = unit_a[bu], d = unit_d[bu];
        rt[a].partner = bk;
        rt[bk].partner = a;
        rt[bk].cls = GM_ROOT_PAIRED;
        rt[bk].dummy = d;
        rt[bk].margin = best > 0 ? best2 / best : INFINITY;
        snprintf(rt[a].reason, sizeof rt[a].reason, "g<0, dummy %d, pair of "
                 "%d", d + 1, bk);
        snprintf(rt[bk].reason, sizeof rt[bk].reason, "nearest zeta_%d, pair "
                 "of %d", d + 1, a);
        double fdd = r->omega_d[d] / TWO_PI;
        for (int h = 0; h < 2; h++) {
            int q = h ? bk : a;
            if (rt[q].freq_hz < GM_RECOVER_SPUR_FRAC * 3 * r->f_trust_hz &&
                fabs(rt[q].freq_hz - fdd) > GM_RECOVER_CX_RTOL * fdd) {
                rt[q].problem = 1;
                snprintf(rt[q].reason, sizeof rt[q].reason, "spurious? "
                         "%.0f%% from dummy %d: LV?",
                         100 * fabs(rt[q].freq_hz / fdd - 1), d + 1);
            }
        }
        if (!(rt[bk].margin >= GM_RECOVER_MARGIN) &&
            (rt[bk].trusted || (bk2 >= 0 && rt[bk2].trusted))) {
            rt[bk].problem = 1;
            snprintf(rt[bk].reason, sizeof rt[bk].reason, "ambiguous: "
                     "zeta_%d partner, margin %.2g vs %d", d + 1,
                     rt[bk].margin, bk2);
            if (bk2 >= 0) {
                rt[bk2].problem = 1;
                snprintf(rt[bk2].reason, sizeof rt[bk2].reason,
                         "ambiguous: zeta_%d partner? (%d)", d + 1, bk);
            }
        }
    }
    return nunit;
}

/* Step 4: truncation error estimate of every LV root (recover.h).  R, the
 * composite's missing interface residual flexibility, is fitted to
 * (H_c(omega_d^2) + R) m_d^T = 0 over the dummy modes below half the top
 * composite frequency (least squares, minimum norm, projected on PSD);
 * the interface directions those m_d do not span get the flexibility of
 * the kept composite modes above half the top frequency.  Then
 * trunc_est = |lambda^2 f^T R f / (v^T Mt v)| / (2 lambda). */
/* Workspace of trunc_estimates for n_i = ni (nu = ni (ni + 1) / 2 unknowns
 * of the symmetric R): AtA nu x nu, Atb, row, ev, x [nu], the dsyev work
 * 64 nu, R and B ni x ni.  On the heap: nu^2 is 441 doubles at n_i = 6 but
 * 443556 at GM_PAIR_MAX_NI = 36. */
static size_t trunc_ws_size(int ni)
{
    size_t nu = (size_t)ni * (ni + 1) / 2;
    return nu * nu + 4 * nu + 64 * nu + 2 * (size_t)ni * ni;
}

static int trunc_estimates_ws(const gm_recover_input *in, gm_recovery *r,
                              const double *VR, const double *MVR,
                              const int *col, double *ws, gm_err *e)
{
    int ni = in->ni, C = in->C, Sd = in->Sd, N = C + Sd, nu = ni * (ni + 1) / 2;
    double wmax = 0;
    for (int c = 0; c < C; c++)
        wmax = fmax(wmax, in->omega_c[c]);
    /* ws is zeroed (calloc) */
    double *AtA = ws, *Atb = AtA + (size_t)nu * nu, *row = Atb + nu,
           *ev = row + nu, *x = ev + nu, *wk = x + nu, *R = wk + 64 * nu,
           *B = R + ni * ni;
    int nb = 0;
    for (int d = 0; d < Sd; d++) {
        double L = in->omega_d[d] * in->omega_d[d], md[GM_PAIR_MAX_NI],
               rhs[GM_PAIR_MAX_NI] = {0};
        if (!(in->omega_d[d] <= wmax / 2))
            continue;
        int skip = 0;
        for (int a = 0; a < ni; a++)
            md[a] = in->m_di[d + (size_t)Sd * a];
        for (int c = 0; c < C && !skip; c++) {
            double den = in->omega_c[c] * in->omega_c[c] - L, s = 0;
            if (den == 0) {
                skip = 1;
                break;
            }
            for (int a = 0; a < ni; a++)
                s += in->phi_ic[a + (size_t)ni * c] * md[a];
            for (int a = 0; a < ni; a++)
                rhs[a] -= in->phi_ic[a + (size_t)ni * c] * s / den;
        }
        if (skip)
            continue;
        for (int a = 0; a < ni; a++) {
            for (int p = 0, j = 0; p < ni; p++)
                for (int q = p; q < ni; q++, j++)
                    row[j] = (p == a ? md[q] : 0) +
                             (q == a && p != q ? md[p] : 0);
            /* row has at most n_i nonzeros (those of R's row / column a):
             * only they add to AtA (the skipped products are exact zeros,
             * so the sums are the same to the bit) */
            int nz[GM_PAIR_MAX_NI], nnz = 0;
            for (int i = 0; i < nu; i++)
                if (row[i] != 0)
                    nz[nnz++] = i;
            for (int ii = 0; ii < nnz; ii++) {
                int i = nz[ii];
                Atb[i] += row[i] * rhs[a];
                for (int jj = 0; jj < nnz; jj++)
                    AtA[i + nu * nz[jj]] += row[i] * row[nz[jj]];
            }
        }
        /* orthonormal basis of span{m_d}: modified Gram-Schmidt */
        double nrm0 = sqrt(dot(ni, md, md));
        for (int b = 0; b < nb; b++) {
            double c = dot(ni, md, B + ni * b);
            for (int a = 0; a < ni; a++)
                md[a] -= c * B[a + ni * b];
        }
        double nrm = sqrt(dot(ni, md, md));
        if (nb < ni && nrm > RECOVER_SPAN_RTOL * nrm0) {
            for (int a = 0; a < ni; a++)
                B[a + ni * nb] = md[a] / nrm;
            nb++;
        }
    }
    /* minimum-norm least squares through the eigen-decomposition of AtA */
    gm_lapack_int n_ = nu, lw = 64 * nu, info = 0;
    dsyev_("V", "L", &n_, AtA, &n_, ev, wk, &lw, &info, 1, 1);
    if (info)
        return gm_err_set(e, GMSS_E_NUMERIC, "recover: residual flexibility "
                          "fit: dsyev info %d", (int)info);
    for (int k = 0; k < nu; k++) {
        if (!(ev[k] > 1e-12 * ev[nu - 1]))
            continue;
        double c = dot(nu, AtA + nu * k, Atb) / ev[k];
        for (int i = 0; i < nu; i++)
            x[i] += c * AtA[i + nu * k];
    }
    for (int p = 0, j = 0; p < ni; p++)
        for (int q = p; q < ni; q++, j++)
            R[p + ni * q] = R[q + ni * p] = x[j];
    /* positive semi-definite part (a flexibility) */
    n_ = ni;
    dsyev_("V", "L", &n_, R, &n_, ev, wk, &lw, &info, 1, 1);
    if (info)
        return gm_err_set(e, GMSS_E_NUMERIC, "recover: residual flexibility "
                          "fit: dsyev info %d", (int)info);
    double Rp[GM_PAIR_MAX_NI * GM_PAIR_MAX_NI] = {0},
           Rb[GM_PAIR_MAX_NI * GM_PAIR_MAX_NI] = {0};
    for (int k = 0; k < ni; k++)
        for (int a = 0; a < ni; a++)
            for (int b = 0; b < ni; b++)
                Rp[a + ni * b] += fmax(ev[k], 0) * R[a + ni * k] *
                                  R[b + ni * k];
    /* directions no m_d spans: the top half-band of the kept modes,
     * projected by Q = I - B B^T */
    for (int c = 0; c < C; c++) {
        if (!(in->omega_c[c] > wmax / 2))
            continue;
        double w2 = in->omega_c[c] * in->omega_c[c], q[GM_PAIR_MAX_NI];
        for (int a = 0; a < ni; a++)
            q[a] = in->phi_ic[a + (size_t)ni * c];
        for (int b = 0; b < nb; b++) {
            double s = dot(ni, q, B + ni * b);
            for (int a = 0; a < ni; a++)
                q[a] -= s * B[a + ni * b];
        }
        for (int a = 0; a < ni; a++)
            for (int b = 0; b < ni; b++)
                Rb[a + ni * b] += q[a] * q[b] / w2;
    }
    for (int k = 0; k < ni * ni; k++)
        Rp[k] += Rb[k];
    double dM[GM_PAIR_MAX_NI * GM_PAIR_MAX_NI];
    for (int k = 0; k < ni * ni; k++)
        dM[k] = in->M_iid[k] - (in->M0 ? in->M0[k] : 0);
    r->trunc_est_max = 0;
    r->n_untrusted_flag = 0;
    for (int k = 0; k < r->nroot; k++) {
        gm_root *p = &r->root[k];
        if (p->cls != GM_ROOT_LV || col[k] < 0)
            continue;
        double lam = p->lambda_re;
        if (!(lam > GM_RECOVER_RIGID_OMEGA * GM_RECOVER_RIGID_OMEGA)) {
            p->trunc_est = 0;
            continue;
        }
        const double *v = VR + (size_t)N * col[k];
        double g = dot(N, v, MVR + (size_t)N * col[k]), u[GM_PAIR_MAX_NI],
               f[GM_PAIR_MAX_NI];
        for (int a = 0; a < ni; a++) {
            u[a] = 0;
            for (int c = 0; c < C; c++)
                u[a] += in->phi_ic[a + (size_t)ni * c] * v[c];
        }
        for (int a = 0; a < ni; a++) {
            f[a] = 0;
            for (int b = 0; b < ni; b++)
                f[a] += dM[a + ni * b] * u[b];
            for (int d = 0; d < Sd; d++)
                f[a] += in->m_di[d + (size_t)Sd * a] * v[C + d];
        }
        double fRf = 0;
        for (int a = 0; a < ni; a++)
            for (int b = 0; b < ni; b++)
                fRf += f[a] * Rp[a + ni * b] * f[b];
        p->trunc_est = fabs(lam * lam * fRf / g) / (2 * lam);
        if (p->trusted) {
            r->trunc_est_max = fmax(r->trunc_est_max, p->trunc_est);
            if (p->trunc_est > GM_RECOVER_TRUNC_TOL)
                p->problem = 1;
        } else if (p->trunc_est > GM_RECOVER_TRUNC_TOL) {
            r->n_untrusted_flag++;
        }
    }
    return GMSS_OK;
}

static int trunc_estimates(const gm_recover_input *in, gm_recovery *r,
                           const double *VR, const double *MVR,
                           const int *col, gm_err *e)
{
    double *ws = gm_calloc_array(trunc_ws_size(in->ni), sizeof *ws);
    if (!ws)
        return gm_err_set(e, GMSS_E_NOMEM, "recover: residual flexibility "
                          "fit: out of memory (n_i %d)", in->ni);
    int rc = trunc_estimates_ws(in, r, VR, MVR, col, ws, e);
    free(ws);
    return rc;
}

/* ---- canonical basis of repeated LV modes (issue 15) -----------------------
 * Inside the rigid-body subspace, and inside a cluster of repeated elastic
 * roots, the eigensolver's basis is arbitrary (the sample's changed with
 * OPENBLAS_NUM_THREADS), and so is the sign of every other mode.  The bound does not depend on it (bound.h), but
 * every output that lists LV modes does (interface shapes, 1 + M_l, the
 * recovered-modes table).  canon_block rotates such a block of n modes by
 * the orthogonal Q of a QR factorisation of Psi_B^T (n x ni, Householder,
 * in interface-component order, a column skipped when what is left of it
 * is below RECOVER_CANON_RTOL of |Psi_B|, each pivot made positive):
 * Psi_B Q is then lower trapezoidal with a positive pivot in each column —
 * a function of the subspace only, whatever basis it came in (a single
 * mode: the sign that makes its first significant component positive).
 * V_B is rotated alike, so V^T Mt V and V^T Kt V keep their form. */
#define RECOVER_CANON_RTOL 1e-8

static void canon_block(gm_recovery *out, size_t sni, int l0, int n)
{
    int ni = out->ni, N = out->N;
    /* A = Psi_B^T, n x ni (ld n) */
    double A[6 * GM_PAIR_MAX_NI], Q[6 * 6], nrm = 0;
    if (n < 1 || n > 6) /* larger clusters: left as solved (rare) */
        return;
    for (int j = 0; j < ni; j++)
        for (int k = 0; k < n; k++) {
            A[k + n * j] = out->Psi[j + sni * (size_t)(l0 + k)];
            nrm += A[k + n * j] * A[k + n * j];
        }
    nrm = sqrt(nrm);
    if (!(nrm > 0))
        return;
    for (int a = 0; a < n * n; a++)
        Q[a] = a % (n + 1) == 0;
    for (int j = 0, k = 0; j < ni && k < n; j++) {
        double x2 = 0;
        for (int i = k; i < n; i++)
            x2 += A[i + n * j] * A[i + n * j];
        double xn = sqrt(x2);
        if (!(xn > RECOVER_CANON_RTOL * nrm))
            continue; /* this component has no (more) rank here */
        /* Householder H = I - 2 v v^T / v^T v with H x = -sign(x_k)|x| e_k */
        double v[6], al = A[k + n * j] >= 0 ? -xn : xn, vv = 0;
        for (int i = 0; i < n; i++)
            v[i] = i < k ? 0 : A[i + n * j];
        v[k] -= al;
        for (int i = k; i < n; i++)
            vv += v[i] * v[i];
        if (vv > 0) {
            for (int c = 0; c < ni; c++) { /* A <- H A */
                double d = 0;
                for (int i = k; i < n; i++)
                    d += v[i] * A[i + n * c];
                d *= 2 / vv;
                for (int i = k; i < n; i++)
                    A[i + n * c] -= d * v[i];
            }
            for (int r = 0; r < n; r++) { /* Q <- Q H */
                double d = 0;
                for (int i = k; i < n; i++)
                    d += Q[r + n * i] * v[i];
                d *= 2 / vv;
                for (int i = k; i < n; i++)
                    Q[r + n * i] -= d * v[i];
            }
        }
        if (A[k + n * j] < 0) /* positive pivot: flip row k / column k */
            for (int r = 0; r < n; r++)
                Q[r + n * k] = -Q[r + n * k];
        k++;
    }
    /* V_B <- V_B Q, Psi_B <- Psi_B Q */
    double *tmp = malloc((size_t)N * n * sizeof *tmp);
    if (!tmp)
        return; /* out of memory: the basis stays as solved (still valid) */
    for (int c = 0; c < n; c++)
        for (int i = 0; i < N; i++) {
            double s = 0;
            for (int k = 0; k < n; k++)
                s += out->V[i + (size_t)N * (l0 + k)] * Q[k + n * c];
            tmp[i + (size_t)N * c] = s;
        }
    memcpy(out->V + (size_t)N * l0, tmp, (size_t)N * n * sizeof *tmp);
    for (int c = 0; c < n; c++)
        for (int j = 0; j < ni; j++) {
            double s = 0;
            for (int k = 0; k < n; k++)
                s += out->Psi[j + sni * (size_t)(l0 + k)] * Q[k + n * c];
            tmp[j + (size_t)ni * c] = s;
        }
    for (int c = 0; c < n; c++)
        for (int j = 0; j < ni; j++)
            out->Psi[j + sni * (size_t)(l0 + c)] = tmp[j + (size_t)ni * c];
    free(tmp);
}

/* Every rigid-body block and repeated-root cluster (the grouping of the
 * Mt-orthogonalisation above) into its canonical basis. */
static void canon_basis(gm_recovery *out, size_t sni)
{
    int L = out->L;
    for (int l0 = 0; l0 < L;) {
        int l1 = l0 + 1;
        double la = out->Omega[l0] * out->Omega[l0];
        while (l1 < L) {
            double lb = out->Omega[l1] * out->Omega[l1];
            int rigid = out->Omega[l0] < GM_RECOVER_RIGID_OMEGA &&
                        out->Omega[l1] < GM_RECOVER_RIGID_OMEGA;
            if (!rigid && fabs(lb - la) > RECOVER_CLUSTER_RTOL * lb)
                break;
            l1++;
        }
        canon_block(out, sni, l0, l1 - l0);
        l0 = l1;
    }
}

/* Y = Mt X for ncol columns (X, Y: N x ncol, leading dimension N) from
 * Mt's structure (method §2, recover_pencil_build):
 *   Mt = [ I - phi_ci dM phi_ic   -phi_ci m_id ]     dM = M_iid - M0,
 *        [ -m_di phi_ic              -I_Sd     ]
 * i.e. W = phi_ic X_c, Z = dM W + m_id X_d, Y_c = X_c - phi_ci Z,
 * Y_d = -m_di W - X_d: O(N n_i) a column instead of O(N^2) (issue 20: the
 * product M~ VR was 3.5 GFlop at N = 1200).  Same product to rounding
 * (the dense Mt is built from the same terms).  Returns 1 when out of
 * memory (nothing written). */
static int mt_apply(const gm_recover_input *in, int ncol, const double *X,
                    double *Y)
{
    gm_lapack_int ni = in->ni, C = in->C, Sd = in->Sd, N = C + Sd,
                  nc = ncol;
    if (ncol <= 0)
        return 0;
    double dM[GM_PAIR_MAX_NI * GM_PAIR_MAX_NI]; /* n_i up to 36 */
    for (int k = 0; k < ni * ni; k++)
        dM[k] = in->M_iid[k] - (in->M0 ? in->M0[k] : 0);
    double *W = gm_calloc_array((size_t)ni * ncol, sizeof *W);
    double *Z = gm_calloc_array((size_t)ni * ncol, sizeof *Z);
    if (!W || !Z) {
        free(W);
        free(Z);
        return 1;
    }
    const double one = 1, zero = 0, mone = -1;
    dgemm_("N", "N", &ni, &nc, &C, &one, in->phi_ic, &ni, X, &N, &zero, W,
           &ni, 1, 1);
    dgemm_("N", "N", &ni, &nc, &ni, &one, dM, &ni, W, &ni, &zero, Z, &ni, 1,
           1);
    if (Sd > 0)
        dgemm_("T", "N", &ni, &nc, &Sd, &one, in->m_di, &Sd, X + C, &N, &one,
               Z, &ni, 1, 1);
    for (size_t j = 0; j < (size_t)ncol; j++)
        for (size_t i = 0; i < (size_t)N; i++)
            Y[i + (size_t)N * j] = (i < (size_t)C ? 1 : -1) *
                                   X[i + (size_t)N * j];
    dgemm_("T", "N", &C, &nc, &ni, &mone, in->phi_ic, &ni, Z, &ni, &one, Y,
           &N, 1, 1);
    if (Sd > 0)
        dgemm_("N", "N", &Sd, &nc, &ni, &mone, in->m_di, &Sd, W, &ni, &one,
               Y + C, &N, 1, 1);
    free(W);
    free(Z);
    return 0;
}

/* A backward error of a Ritz pair (x, theta) of the pencil,
 * |Kt x - theta Mt x| / ((|Kt| + |theta| |Mt|) |x|) (2-norm of the residual,
 * 1-norms of the matrices), at most this is an eigenpair to the accuracy of
 * the eigen-solution itself (LAPACK's backward errors are ~1e-15; the
 * rigid double root of the robustness test gives 1e-17). */
#define RECOVER_RITZ_RTOL 1e-11

/* Rayleigh-Ritz of Kt v = lambda Mt v (Kt diagonal) on span(re, im), the
 * two vectors of a complex pair whose mass g says it is real: when
 * V^T Mt V is positive definite and both Ritz pairs have a backward error
 * <= RECOVER_RITZ_RTOL, re, im and Mre, Mim are replaced by the Ritz
 * vectors x1, x2 and Mt x1, Mt x2, *l1, *l2 by the Ritz values, and 1 is
 * returned; else nothing changes and 0 is returned (a genuine complex
 * pair has v^H Mt v = 0: the projected mass is indefinite). */
/* (Kt x)_i: Kt diagonal, or a full matrix (full: multi-point, K_bb). */
static double kt_row(int N, const double *Kt, int full, size_t i,
                     const double *x)
{
    if (!full)
        return Kt[i * ((size_t)N + 1)] * x[i];
    double v = 0;
    for (size_t k = 0; k < (size_t)N; k++)
        v += Kt[i + (size_t)N * k] * x[k];
    return v;
}

static int split_ritz(int N, const double *Kt, int full, double knorm,
                      double mnorm, double *re, double *im, double *Mre,
                      double *Mim, double *l1, double *l2)
{
    double m00 = dot(N, re, Mre), m11 = dot(N, im, Mim),
           m01 = 0.5 * (dot(N, re, Mim) + dot(N, im, Mre));
    double *Kre = malloc(2 * (size_t)N * sizeof *Kre);
    if (!Kre)
        return 0; /* not split: the pair stays complex (refused later) */
    double *Kim = Kre + N;
    for (size_t i = 0; i < (size_t)N; i++) {
        Kre[i] = kt_row(N, Kt, full, i, re);
        Kim[i] = kt_row(N, Kt, full, i, im);
    }
    double k00 = dot(N, re, Kre), k11 = dot(N, im, Kim),
           k01 = 0.5 * (dot(N, re, Kim) + dot(N, im, Kre));
    double dm = m00 * m11 - m01 * m01;
    if (!(m00 > 0 && dm > 0)) {
        free(Kre);
        return 0;
    }
    /* det(Kp - theta Mp) = dm theta^2 + b theta + dk = 0, real roots for a
     * definite Mp; the stable quadratic formula */
    double b = -(k00 * m11 + k11 * m00 - 2 * k01 * m01);
    double dk = k00 * k11 - k01 * k01;
    double disc = b * b - 4 * dm * dk;
    if (!(disc >= 0))
        disc = 0;
    double q = -0.5 * (b + copysign(sqrt(disc), b));
    double th[2];
    th[0] = q / dm;
    th[1] = q != 0 ? dk / q : th[0];
    double y[2][2];
    for (int r = 0; r < 2; r++) {
        /* (Kp - th Mp) y = 0: y from the row of larger norm */
        double a0 = k00 - th[r] * m00, a1 = k01 - th[r] * m01,
               c0 = k01 - th[r] * m01, c1 = k11 - th[r] * m11;
        if (hypot(a0, a1) >= hypot(c0, c1)) {
            y[r][0] = -a1;
            y[r][1] = a0;
        } else {
            y[r][0] = -c1;
            y[r][1] = c0;
        }
        if (y[r][0] == 0 && y[r][1] == 0) { /* Kp = th Mp: any basis */
            y[r][0] = r == 0;
            y[r][1] = r == 1;
        }
    }
    /* the residual of each Ritz pair, then the replacement */
    for (int r = 0; r < 2; r++) {
        double rr = 0, xx = 0;
        for (int i = 0; i < N; i++) {
            double x = y[r][0] * re[i] + y[r][1] * im[i];
            double mx = y[r][0] * Mre[i] + y[r][1] * Mim[i];
            double kx = y[r][0] * Kre[i] + y[r][1] * Kim[i];
            double res = kx - th[r] * mx;
            rr += res * res;
            xx += x * x;
        }
        if (!(sqrt(rr) <= RECOVER_RITZ_RTOL * (knorm + fabs(th[r]) * mnorm) *
                              sqrt(xx))) {
            free(Kre);
            return 0;
        }
    }
    free(Kre);
    for (int i = 0; i < N; i++) {
        double x0 = y[0][0] * re[i] + y[0][1] * im[i];
        double x1 = y[1][0] * re[i] + y[1][1] * im[i];
        double mx0 = y[0][0] * Mre[i] + y[0][1] * Mim[i];
        double mx1 = y[1][0] * Mre[i] + y[1][1] * Mim[i];
        re[i] = x0;
        im[i] = x1;
        Mre[i] = mx0;
        Mim[i] = mx1;
    }
    *l1 = th[0];
    *l2 = th[1];
    return 1;
}

/* A Schur-complement inverse of Mt is kept only when the Cholesky factor
 * of S = Mt_cc + Mt_cd Mt_dc is this well conditioned relative to Mt
 * (rcond(S) >= RECOVER_SCHUR_RCOND_FRAC rcond(Mt), 1-norm; rcond(S) is
 * dpocon's estimate): S^-1 is the C x C block of Mt^-1, so ||S^-1|| <=
 * ||Mt^-1||, and only a large ||Mt_cd||^2 in ||S|| can make S worse
 * conditioned than Mt; there the LU solve is used as before.  1/10: one
 * decade of slack for the estimator. */
#define RECOVER_SCHUR_RCOND_FRAC 0.1

/* Mt^-1 from the block structure of Mt [C-9] (issue 20, session 13):
 *     Mt = [ Mcc  Bm ]      Mt^-1 = [ S^-1       S^-1 Bm        ]
 *          [ Bm^T -I ],             [ Bm^T S^-1  Bm^T S^-1 Bm - I ],
 * S = Mcc + Bm Bm^T (C x C, symmetric: the Schur complement of the exact
 * -I dummy block; with every dummy mode kept and M0 = 0 it is I to
 * rounding).  One Cholesky of S (C^3/3) and its inverse (dpotri, 2C^3/3)
 * replace the LU of Mt (2N^3/3) and the N triangular solves on Kt
 * (dgetrs, 2N^3): at N = 1200 0.028 + 0.073 -> ~0.04 CPU-s.  With the
 * inverse explicit, *rcond is the exact 1-norm reciprocal condition
 * 1 / (||Mt||_1 ||Mt^-1||_1) (dgecon's is an estimate from below of
 * ||Mt^-1||, i.e. an rcond from above: the exact one never accepts what
 * the estimate refused).  S is positive definite whenever the LV + M0
 * mass in composite coordinates is; if dpotrf fails, S is worse
 * conditioned than RECOVER_SCHUR_RCOND_FRAC allows, or the dummy block is
 * not exactly -I, 0 is returned (A is then only work space) and the
 * caller takes the LU.  Everything in place in A (N x N, lda N). */
static int mt_inv_schur(const gm_recover_input *in, const double *Mt,
                        double *A, double *rcond)
{
    gm_lapack_int C = in->C, N = in->C + in->Sd, ni = in->ni;
    gm_lapack_int Sd = N - C, info = 0;
    size_t n = (size_t)N;
    if (C < 1)
        return 0;
    for (gm_lapack_int j = C; j < N; j++)
        for (gm_lapack_int i = C; i < N; i++)
            if (Mt[i + n * j] != (i == j ? -1.0 : 0.0))
                return 0;
    const double one = 1, zero = 0;
    for (gm_lapack_int j = 0; j < C; j++)
        memcpy(A + n * j + j, Mt + n * j + j, (size_t)(C - j) * sizeof(double));
    /* Bm = -phi_ci m_id has rank <= n_i: its products through the factors
     * (O(C^2 n_i)), not as C x S_d dense GEMMs (issue 20: 0.015 CPU-s at
     * N = 1200); the same matrices to rounding */
    const double *phi = in->phi_ic, *mdi = in->m_di; /* ni x C, Sd x ni */
    double *work = gm_calloc_array(3 * (size_t)N, sizeof *work);
    gm_lapack_int *iwork = gm_calloc_array((size_t)C, sizeof *iwork);
    double *T = gm_calloc_array((size_t)ni * N + 2 * (size_t)ni * ni,
                                sizeof *T);
    int ok = 0;
    if (!work || !iwork || !T)
        goto done;
    double *G = T + (size_t)ni * N, *Q = G + (size_t)ni * ni;
    if (Sd > 0) {
        /* S += phi_ci (m_id m_di) phi_ic: G = m_di^T m_di, T = G phi_ic */
        dgemm_("T", "N", &ni, &ni, &Sd, &one, mdi, &Sd, mdi, &Sd, &zero, G,
               &ni, 1, 1);
        dgemm_("N", "N", &ni, &C, &ni, &one, G, &ni, phi, &ni, &zero, T, &ni,
               1, 1);
        dgemm_("T", "N", &C, &C, &ni, &one, phi, &ni, T, &ni, &one, A, &N, 1,
               1);
    }
    double anorm = dlansy_("1", "L", &C, A, &N, work, 1, 1), rcs = 0;
    dpotrf_("L", &C, A, &N, &info, 1);
    if (info != 0)
        goto done;
    dpocon_("L", &C, A, &N, &anorm, &rcs, work, iwork, &info, 1);
    if (info != 0 || !(rcs > 0))
        goto done;
    dpotri_("L", &C, A, &N, &info, 1);
    if (info != 0)
        goto done;
    for (gm_lapack_int j = 0; j < C; j++)
        for (gm_lapack_int i = j + 1; i < C; i++)
            A[j + n * i] = A[i + n * j];
    if (Sd > 0) {
        double *X = A + n * C;       /* S^-1 Bm, C x Sd */
        double *Y = A + n * C + C;   /* Bm^T S^-1 Bm - I, Sd x Sd */
        const double mone = -1;
        /* P = S^-1 phi_ci (C x ni, in T), X = -P m_id */
        dgemm_("N", "T", &C, &ni, &C, &one, A, &N, phi, &ni, &zero, T, &C, 1,
               1);
        dgemm_("N", "T", &C, &Sd, &ni, &mone, T, &C, mdi, &Sd, &zero, X, &N,
               1, 1);
        /* Y = m_di (phi_ic P) m_id - I: Q = phi_ic P, then (m_di Q) m_id,
         * with m_di Q in P's place (T, Sd x ni) */
        dgemm_("N", "N", &ni, &ni, &C, &one, phi, &ni, T, &C, &zero, Q, &ni,
               1, 1);
        dgemm_("N", "N", &Sd, &ni, &ni, &one, mdi, &Sd, Q, &ni, &zero, T, &Sd,
               1, 1);
        dgemm_("N", "T", &Sd, &Sd, &ni, &one, T, &Sd, mdi, &Sd, &zero, Y, &N,
               1, 1);
        for (gm_lapack_int d = 0; d < Sd; d++)
            Y[d + n * d] -= 1;
        for (gm_lapack_int c = 0; c < C; c++)
            for (gm_lapack_int d = 0; d < Sd; d++)
                A[(C + d) + n * c] = X[c + n * d];
    }
    double mnorm = dlange_("1", &N, &N, Mt, &N, work, 1), inorm = 0;
    for (size_t j = 0; j < n; j++) {
        double cs = 0;
        for (size_t i = 0; i < n; i++)
            cs += fabs(A[i + n * j]);
        inorm = fmax(inorm, cs);
    }
    double rc_exact = mnorm > 0 && inorm > 0 && isfinite(inorm)
                          ? 1 / (mnorm * inorm) : 0;
    if (!(rcs >= RECOVER_SCHUR_RCOND_FRAC * rc_exact) || !(rc_exact > 0))
        goto done;
    *rcond = rc_exact;
    ok = 1;
done:
    free(work);
    free(iwork);
    free(T);
    return ok;
}

/* The eigen-solution of Kt v = lambda Mt v, all N roots and right vectors,
 * into ar, ai, be (lambda = (ar + i ai) / be, dggev's convention) and VR
 * (dggev's layout: a complex pair (j, j+1) is VR_j +- i VR_{j+1}).
 *
 * Kt is diagonal [C-10] (full for a multi-point interface with its
 * boundary stiffness: copied whole) and Mt well conditioned (rcond(Mt) >=
 * GM_RECOVER_RCOND_MIN is checked before), so the pencil is the standard
 * problem  (Mt^-1 Kt) v = lambda v  with the same roots and vectors.  With
 * have_inv, A holds Mt^-1 from mt_inv_schur (the Schur complement of the
 * -I dummy block; diagonal Kt only) and becomes Mt^-1 Kt by a column
 * scaling; otherwise B, ipiv hold the LU of Mt (dgetrf) and A = Mt^-1 Kt
 * comes from N triangular solves (dgetrs).  Then dgeev (balancing,
 * Hessenberg QR) in place of QZ, about 4x less work than dggev3 (issue 20;
 * doc/recovery.md).  The pencil is indefinite (Kt has -omega_d^2, Mt has
 * -I on the dummy block; complex pairs are genuine), so no symmetric
 * reduction applies.  The roots' rounding is that of QZ on the pencil
 * (eps |Kt| / |g| times cond(Mt) <= 1/GM_RECOVER_RCOND_MIN), checked
 * against dggev3 and against the direct eigen-solutions of
 * tests/test_recover.c.  If dgetrf or dgeev fails, dggev3 on the pencil
 * (QZ) decides, and *qz says so.  A and B are N x N work arrays. */
static int pencil_eig(gm_lapack_int N, int have_inv, const double *Mt,
                      const double *Kt, double *A, double *B,
                      const gm_lapack_int *ipiv,
                      double *ar, double *ai, double *be, double *VR, int *qz,
                      gm_err *e)
{
    size_t NN = (size_t)N * N;
    gm_lapack_int info = 0, lwork = -1, one_i = 1;
    double wq = 0, dummy = 0, *work = NULL;
    *qz = 0;
    /* without have_inv, B, ipiv: the LU of Mt from pencil_rcond
       (nonsingular, or the pencil was refused before).  The whole Kt:
       diagonal [C-10] (zeros off it), or full for a multi-point interface
       (the boundary stiffness term; never have_inv) */
    if (have_inv) { /* A = Mt^-1 (mt_inv_schur): column j times Kt_jj */
        for (gm_lapack_int j = 0; j < N; j++) {
            double k = Kt[j * ((size_t)N + 1)], *a = A + (size_t)N * j;
            for (gm_lapack_int i = 0; i < N; i++)
                a[i] *= k;
        }
    } else {
        memcpy(A, Kt, NN * sizeof(double));
        dgetrs_("N", &N, &N, B, &N, ipiv, A, &N, &info, 1);
    }
    if (info == 0) {
        dgeev_("N", "V", &N, A, &N, ar, ai, &dummy, &one_i, VR, &N, &wq,
               &lwork, &info, 1, 1);
        lwork = (gm_lapack_int)wq + 1;
        work = info == 0 ? gm_calloc_array((size_t)lwork, sizeof(double))
                         : NULL;
        if (!work)
            return gm_err_set(e, GMSS_E_NOMEM, "recover: dgeev workspace of "
                              "%ld doubles (info %d)", (long)lwork,
                              (int)info);
        dgeev_("N", "V", &N, A, &N, ar, ai, &dummy, &one_i, VR, &N, work,
               &lwork, &info, 1, 1);
        free(work);
        work = NULL;
        if (info == 0) {
            for (gm_lapack_int j = 0; j < N; j++)
                be[j] = 1;
            return GMSS_OK;
        }
    }
    /* fallback: QZ on the pencil (dggev3 overwrites A = Kt, B = Mt) */
    *qz = 1;
    memcpy(A, Kt, NN * sizeof(double));
    memcpy(B, Mt, NN * sizeof(double));
    lwork = -1;
    info = 0;
    dggev3_("N", "V", &N, A, &N, B, &N, ar, ai, be, &dummy, &one_i, VR, &N,
            &wq, &lwork, &info, 1, 1);
    lwork = (gm_lapack_int)wq + 1;
    work = info == 0 ? gm_calloc_array((size_t)lwork, sizeof(double)) : NULL;
    if (!work)
        return gm_err_set(e, GMSS_E_NOMEM, "recover: dggev3 workspace of %ld "
                          "doubles (info %d)", (long)lwork, (int)info);
    dggev3_("N", "V", &N, A, &N, B, &N, ar, ai, be, &dummy, &one_i, VR, &N,
            work, &lwork, &info, 1, 1);
    free(work);
    if (info != 0)
        return gm_err_set(e, GMSS_E_NUMERIC, "recover: dggev3 failed (info "
                          "%d: QZ iteration did not converge)", (int)info);
    return GMSS_OK;
}

int recover_modes(const gm_recover_input *in, gm_recovery *out, gm_err *e)
{
    return recover_modes_ex(in, NULL, out, e);
}

int recover_modes_ex(const gm_recover_input *in,
                     const gm_recover_boundary *bd, gm_recovery *out,
                     gm_err *e)
{
    const double *K_bbd = bd ? bd->K_bbd : NULL, *K0 = bd ? bd->K0 : NULL;
    if (!out)
        return gm_err_set(e, GMSS_E_ARG, "recover_modes: NULL output");
    memset(out, 0, sizeof *out);
    if (in && in->Sd > in->C) /* before any array is read */
        return gm_err_set(e, GMSS_E_ARG, "recover: S_d %d > C %d: cannot "
                          "recover L = C - S_d modes", in->Sd, in->C);
    int rc = check_input(in, bd, e);
    if (rc)
        return rc;
    int ni = in->ni, C = in->C, Sd = in->Sd, N = C + Sd;
    size_t NN = (size_t)N * N, sni = (size_t)ni;
    out->ni = ni;
    out->C = C;
    out->Sd = Sd;
    out->N = N;
    out->Mt = recover_alloc_big(NN);
    out->Kt = recover_alloc_big(NN);
    out->phi_ic = dup_array(in->phi_ic, sni * C);
    out->omega_c = dup_array(in->omega_c, (size_t)C);
    out->omega_d = dup_array(in->omega_d, (size_t)Sd);
    out->m_di = dup_array(in->m_di, (size_t)Sd * sni);
    out->M_iid = dup_array(in->M_iid, sni * sni);
    out->M0 = dup_array(in->M0, sni * sni); /* zeros when NULL */
    out->Kt_full = K_bbd || K0;
    if (K_bbd)
        out->K_bbd = dup_array(K_bbd, sni * sni);
    if (K0)
        out->K0 = dup_array(K0, sni * sni);
    out->root = gm_calloc_array((size_t)N, sizeof *out->root);
    double *A = recover_alloc_big(NN);
    double *B = recover_alloc_big(NN);
    double *VR = recover_alloc_big(NN);
    double *ar = gm_calloc_array((size_t)N, sizeof(double));
    double *ai = gm_calloc_array((size_t)N, sizeof(double));
    double *be = gm_calloc_array((size_t)N, sizeof(double));
    int *col = gm_calloc_array((size_t)N, sizeof(int));
    double *work = NULL, *MV = NULL, *attc = NULL, *atts = NULL,
           *zeta = NULL;
    int *units = NULL;
    gm_lapack_int *ipiv = NULL;
    if (!out->Mt || !out->Kt || !out->phi_ic || !out->omega_c ||
        !out->omega_d || !out->m_di || !out->M_iid || !out->M0 ||
        (K_bbd && !out->K_bbd) || (K0 && !out->K0) || !out->root || !A || !B || !VR || !ar || !ai || !be || !col) {
        rc = gm_err_set(e, GMSS_E_NOMEM, "recover: out of memory (N %d)", N);
        goto done;
    }
    rc = recover_pencil_build_ex(in, bd, out->Mt, out->Kt, e);
    if (rc)
        goto done;
    double rcond = 0;
    ipiv = gm_calloc_array((size_t)N, sizeof *ipiv);
    if (!ipiv) {
        rc = gm_err_set(e, GMSS_E_NOMEM, "recover: out of memory (N %d)", N);
        goto done;
    }
    /* Mt^-1 and the exact rcond from the -I dummy block (a diagonal Kt
     * only: A then becomes Mt^-1 Kt by a column scaling), else the LU of
     * Mt and dgecon's estimate */
    int have_inv = !out->Kt_full && mt_inv_schur(in, out->Mt, A, &rcond);
    if (!have_inv) {
        rc = pencil_rcond(N, out->Mt, &rcond, B, ipiv, e);
        if (rc)
            goto done;
    }
    out->rcond_Mt = rcond;
    if (!(rcond >= GM_RECOVER_RCOND_MIN)) {
        rc = gm_err_set(e, GMSS_E_NUMERIC, "recover: Mtilde is singular "
                        "or ill-conditioned (rcond %.3g < %.3g): the "
                        "retained mass M0 cancels the composite's mass in "
                        "some interface direction, the dummy dwarfs the LV, "
                        "or phi_ic / m_di are inconsistent", rcond,
                        GM_RECOVER_RCOND_MIN);
        goto done;
    }
    /* Kt v = lambda Mt v (A, B are work space here, free afterwards) */
    int used_qz = 0;
    rc = pencil_eig(N, have_inv, out->Mt, out->Kt, A, B, ipiv, ar, ai, be,
                    VR, &used_qz, e);
    if (rc)
        goto done;
    /* MVR = Mt VR in one product (A is free again): every g below and the
     * normalisation reuse its columns */
    const double one = 1, zero = 0;
    double *MVR = A;
    if (mt_apply(in, N, VR, MVR)) {
        rc = gm_err_set(e, GMSS_E_NOMEM, "recover: out of memory (N %d)", N);
        goto done;
    }
    /* A repeated real root (an exactly repeated LV pair of an axisymmetric
     * model) can come out of QZ as a complex pair with a rounding-size
     * imaginary part.  A truly complex root of the real symmetric pencil
     * has v^H Mt v = 0 exactly (v^H Kt v = lambda v^H Mt v with both sides
     * real), so a pair with Re(v^H Mt v) >= GM_RECOVER_G_TOL and
     * |Im lambda| <= RECOVER_SPLIT_RTOL |lambda| is a real double root:
     * its real and imaginary vectors both lie in the real eigenspace (to
     * the size of Im lambda) and are taken as two real roots.  The
     * standard form (pencil_eig) splits a double root near 0 by more than
     * QZ does (its rounding is eps |Mt^-1 Kt| absolute: the robustness
     * test's two rigid roots at lambda 1e-6 came out 6.8e-11 apart, above
     * RECOVER_SPLIT_RTOL's 5.9e-11); such a pair, g >= GM_RECOVER_G_TOL,
     * is tested by split_ritz: two real roots when the pencil restricted
     * to span(re, im) is definite and both Ritz pairs are eigenpairs to
     * RECOVER_RITZ_RTOL. */
    double knorm = 0, mnorm = 0;
    for (int i = 0; i < N; i++) {
        double cs = 0;
        for (int k = 0; k < N; k++)
            cs += fabs(out->Mt[k + (size_t)N * i]);
        mnorm = fmax(mnorm, cs);
        knorm = fmax(knorm, fabs(out->Kt[i * ((size_t)N + 1)]));
    }
    for (int j = 0; j + 1 < N; j++) {
        if (!(ai[j] > 0) || be[j] == 0)
            continue;
        double lr = ar[j] / be[j], li = ai[j] / be[j];
        double *re = VR + (size_t)N * j, *im = re + N;
        double *Mre = MVR + (size_t)N * j, *Mim = Mre + N;
        double g = (dot(N, re, Mre) + dot(N, im, Mim)) /
                   (dot(N, re, re) + dot(N, im, im));
        if (g >= GM_RECOVER_G_TOL &&
            fabs(li) <= RECOVER_SPLIT_RTOL *
                            fmax(fabs(lr), GM_RECOVER_RIGID_OMEGA *
                                               GM_RECOVER_RIGID_OMEGA)) {
            ai[j] = ai[j + 1] = 0;
            ar[j + 1] = ar[j];
            be[j + 1] = be[j];
        } else if (g >= GM_RECOVER_G_TOL && !used_qz &&
                   split_ritz(N, out->Kt, out->Kt_full, knorm, mnorm, re, im,
                              Mre, Mim, &ar[j], &ar[j + 1])) {
            ai[j] = ai[j + 1] = 0;
        }
        j++;
    }
    /* attachment of every root to every dummy mode, |v_d|^2 / |v^T Mt v|
     * (unconjugated for complex roots: the first-order sensitivity
     * |d lambda / d omega_d^2| of a root of the symmetric pencil) */
    attc = gm_calloc_array((size_t)N * (Sd ? Sd : 1), sizeof(double));
    atts = gm_calloc_array((size_t)N * (Sd ? Sd : 1), sizeof(double));
    zeta = gm_calloc_array((size_t)(Sd ? Sd : 1), sizeof(double));
    units = gm_calloc_array(3 * (size_t)N + 3, sizeof(int));
    if (!attc || !atts || !zeta || !units) {
        rc = gm_err_set(e, GMSS_E_NOMEM, "recover: out of memory (N %d)", N);
        goto done;
    }
    for (int j = 0; j < N; j++) {
        int cx = ai[j] != 0, j0 = ai[j] > 0 ? j : j - 1;
        const double *re = VR + (size_t)N * (cx ? j0 : j);
        const double *Mre = MVR + (size_t)N * (cx ? j0 : j);
        double gu = dot(N, re, Mre);
        if (cx) {
            const double *im = re + N, *Mim = Mre + N;
            gu = hypot(gu - dot(N, im, Mim), 2 * dot(N, re, Mim));
        }
        for (int d = 0; d < Sd; d++) {
            double vd2 = re[C + d] * re[C + d];
            if (cx)
                vd2 += re[N + C + d] * re[N + C + d];
            attc[(size_t)j * Sd + d] = gu > 0 ? vd2 / fabs(gu) : INFINITY;
        }
    }
    /* roots, their signed generalised masses g = v^T Mt v / v^T v */
    for (int j = 0; j < N; j++) {
        gm_root *p = &out->root[j];
        if (be[j] == 0) {
            rc = gm_err_set(e, GMSS_E_NUMERIC, "recover: infinite root %d "
                            "(dggev3 beta = 0): Mtilde is singular", j);
            goto done;
        }
        p->lambda_re = ar[j] / be[j];
        p->lambda_im = ai[j] / be[j];
        double g = 0;
        if (ai[j] == 0) {
            const double *vj = VR + (size_t)N * j;
            g = dot(N, vj, MVR + (size_t)N * j) / dot(N, vj, vj);
            col[j] = j;
        } else {
            /* pair (j, j+1): v = VR_j +- i VR_{j+1}; g = v^H Mt v / v^H v */
            int j0 = ai[j] > 0 ? j : j - 1;
            const double *re = VR + (size_t)N * j0, *im = re + N;
            const double *Mre = MVR + (size_t)N * j0, *Mim = Mre + N;
            g = (dot(N, re, Mre) + dot(N, im, Mim)) /
                (dot(N, re, re) + dot(N, im, im));
            col[j] = -1;
        }
        p->g = g;
        double lr = p->lambda_re, li = p->lambda_im;
        /* f = Re sqrt(lambda) / 2pi  (|lambda|^1/2 for negative reals) */
        double mod = hypot(lr, li);
        p->freq_hz = (li == 0 ? sqrt(fabs(lr)) : sqrt((mod + lr) / 2)) /
                     TWO_PI;
        p->nearest_d = -1;
        for (int d = 0; d < Sd; d++) {
            double fd = in->omega_d[d] / TWO_PI;
            if (p->nearest_d < 0 ||
                fabs(fd - p->freq_hz) < fabs(p->nearest_d_hz - p->freq_hz)) {
                p->nearest_d = d;
                p->nearest_d_hz = fd;
            }
        }
        p->partner = j; /* carry the dggev column through the sort */
    }
    out->nroot = N;
    qsort(out->root, (size_t)N, sizeof *out->root, cmp_root_re);
    for (int k = 0; k < N; k++) {
        int j = out->root[k].partner;
        col[k] = ai[j] == 0 ? j : -1; /* reuse: dggev column of root k */
        memcpy(atts + (size_t)k * Sd, attc + (size_t)j * Sd,
               (size_t)Sd * sizeof(double));
    }
    double wcmax = 0;
    for (int c = 0; c < C; c++)
        wcmax = fmax(wcmax, in->omega_c[c]);
    out->f_trust_hz = GM_RECOVER_TRUST_FRAC * wcmax / TWO_PI;
    for (int d = 0; d < Sd; d++)
        zeta[d] = recover_zeta(in, d);
    int nunit = classify_roots(out, atts, zeta, units, units + N,
                               units + 2 * N);
    int L = 0;
    for (int k = 0; k < N; k++)
        if (out->root[k].cls == GM_ROOT_LV)
            L++;
    if (nunit != Sd || L != C - Sd) {
        char tab[600];
        recover_root_table(out, tab, sizeof tab);
        rc = gm_err_set(e, GMSS_E_NUMERIC, "recover: %d negative-type roots "
                        "(complex pairs, null-mass twins, g < 0), expected "
                        "S_d = %d (one per dummy mode); %d LV roots, "
                        "expected C - S_d = %d (rcond(Mtilde) %.3g): the "
                        "roots cannot be classified; full root table in the "
                        "diagnostics (recover_root_table). Start: %s",
                        nunit < 0 ? -1 : nunit, Sd, L, C - Sd, rcond, tab);
        goto done;
    }
    rc = trunc_estimates(in, out, VR, MVR, col, e);
    if (rc)
        goto done;
    {
        /* step 5: refuse, naming every root below f_trust that is not
         * classified with confidence or not accurate enough */
        char list[GM_ERR_MSG_MAX];
        size_t used = 0;
        int nprob = 0;
        list[0] = '\0';
        for (int k = 0; k < N; k++) {
            const gm_root *p = &out->root[k];
            if (!p->problem)
                continue;
            nprob++;
            if (used + 120 < sizeof list) {
                int m = p->cls == GM_ROOT_LV &&
                                strncmp(p->reason, "ambiguous", 9) != 0
                            ? snprintf(list + used, sizeof list - used,
                                       "%sroot %d %.5g Hz (LV, estimated "
                                       "truncation error %.2g %%)",
                                       nprob > 1 ? "; " : "", k,
                                       p->freq_hz, 100 * p->trunc_est)
                            : snprintf(list + used, sizeof list - used,
                                       "%sroot %d %.5g Hz (%s)",
                                       nprob > 1 ? "; " : "", k, p->freq_hz,
                                       p->reason);
                if (m > 0)
                    used += (size_t)m;
            }
        }
        if (nprob) {
            rc = gm_err_set(e, GMSS_E_NUMERIC, "recover: %d root(s) below "
                            "f_trust = %.4g Hz (1/3 of the top composite "
                            "frequency) cannot be recovered with confidence "
                            "from the composite modes kept (truncation error "
                            "estimate above %.3g %%, an ambiguous spurious "
                            "pair, or an LV root made complex); keep more "
                            "composite modes, or see the root table: %s",
                            nprob, out->f_trust_hz,
                            100 * GM_RECOVER_TRUNC_TOL, list);
            goto done;
        }
    }
    out->L = L;
    out->Omega = gm_calloc_array((size_t)L + 1, sizeof(double));
    out->V = recover_alloc_big((size_t)N * L + 1);
    out->Psi = gm_calloc_array(sni * L + 1, sizeof(double));
    MV = gm_calloc_array((size_t)N * L + 1, sizeof(double));
    if (!out->Omega || !out->V || !out->Psi || !MV) {
        rc = gm_err_set(e, GMSS_E_NOMEM, "recover: out of memory (L %d)", L);
        goto done;
    }
    /* normalise v^T Mt v = 1; Omega = sqrt(lambda).  MV_l = Mt v_l is the
     * column of MVR scaled alike. */
    for (int k = 0, l = 0; k < N; k++) {
        gm_root *p = &out->root[k];
        if (p->cls != GM_ROOT_LV)
            continue;
        if (p->lambda_re < -GM_RECOVER_RIGID_OMEGA * GM_RECOVER_RIGID_OMEGA) {
            rc = gm_err_set(e, GMSS_E_NUMERIC, "recover: LV root %d has "
                            "lambda %.6g < 0 beyond the rigid-body threshold "
                            "(%.3g Hz)", k, p->lambda_re,
                            GM_RECOVER_RIGID_OMEGA / TWO_PI);
            goto done;
        }
        p->lv_index = l;
        snprintf(p->reason, sizeof p->reason, "LV mode %d", l + 1);
        double *vl = out->V + (size_t)N * l, *mvl = MV + (size_t)N * l;
        const double *vr = VR + (size_t)N * col[k];
        const double *mvr = MVR + (size_t)N * col[k];
        double s = 1 / sqrt(dot(N, vr, mvr));
        for (int i = 0; i < N; i++) {
            vl[i] = s * vr[i];
            mvl[i] = s * mvr[i];
        }
        out->Omega[l] = sqrt(fmax(p->lambda_re, 0));
        l++;
    }
    /* Mt-orthogonalise within clusters of repeated roots (modified
     * Gram-Schmidt in the Mt inner product, which is positive on LV modes) */
    for (int l = 1; l < L; l++) {
        double *vl = out->V + (size_t)N * l, *mvl = MV + (size_t)N * l;
        double la = out->Omega[l] * out->Omega[l];
        int changed = 0;
        for (int m = l - 1; m >= 0; m--) {
            double lb = out->Omega[m] * out->Omega[m];
            int rigid = out->Omega[l] < GM_RECOVER_RIGID_OMEGA &&
                        out->Omega[m] < GM_RECOVER_RIGID_OMEGA;
            if (!rigid && fabs(la - lb) > RECOVER_CLUSTER_RTOL * la)
                break;
            const double *vm = out->V + (size_t)N * m;
            double c = dot(N, vl, MV + (size_t)N * m);
            for (int i = 0; i < N; i++)
                vl[i] -= c * vm[i];
            changed = 1;
        }
        if (changed) {
            matvec(N, out->Mt, vl, mvl);
            double g = dot(N, vl, mvl);
            if (!(g > 0)) {
                rc = gm_err_set(e, GMSS_E_NUMERIC, "recover: repeated LV "
                                "root at %.6g Hz: Mt not positive on its "
                                "eigenspace (g %.3g)",
                                out->Omega[l] / TWO_PI, g);
                goto done;
            }
            double s = 1 / sqrt(g);
            for (int i = 0; i < N; i++) {
                vl[i] *= s;
                mvl[i] *= s;
            }
        }
    }
    /* interface shapes Psi_il = phi_ic V_L,c  [C-11] */
    for (int l = 0; l < L; l++)
        for (int a = 0; a < ni; a++) {
            double s = 0;
            for (int c = 0; c < C; c++)
                s += in->phi_ic[a + sni * c] * out->V[c + (size_t)N * l];
            out->Psi[a + sni * l] = s;
        }
    canon_basis(out, sni); /* issue 15: a basis-free listing */
    /* orthogonality residuals (seed 004's orthogonality table): V^T Mt V
     * and V^T Kt V as products (Mt V recomputed, not the MV the
     * normalisation carried; Kt is diagonal [C-10]), into G = B, free
     * since dggev3 (L <= N) */
    double lmax = 0;
    for (int l = 0; l < L; l++)
        lmax = fmax(lmax, out->Omega[l] * out->Omega[l]);
    double *G = B;
    for (int pass = 0; pass < 2; pass++) {
        if (pass == 0) {
            if (mt_apply(in, L, out->V, MV)) {
                rc = gm_err_set(e, GMSS_E_NOMEM, "recover: out of memory "
                                "(L %d)", L);
                goto done;
            }
        } else if (out->Kt_full) /* multi-point: Kt not diagonal */
            dgemm_("N", "N", &N, &L, &N, &one, out->Kt, &N, out->V, &N,
                   &zero, MV, &N, 1, 1);
        else
            for (int l = 0; l < L; l++)
                for (int i = 0; i < N; i++)
                    MV[i + (size_t)N * l] = out->Kt[i * ((size_t)N + 1)] *
                                            out->V[i + (size_t)N * l];
        dgemm_("T", "N", &L, &L, &N, &one, out->V, &N, MV, &N, &zero, G, &L,
               1, 1);
        double worst = 0;
        for (int b = 0; b < L; b++)
            for (int a = 0; a < L; a++) {
                double s = G[a + (size_t)L * b];
                if (pass == 0)
                    worst = fmax(worst, fabs(s - (a == b ? 1.0 : 0.0)));
                else if (a != b)
                    worst = fmax(worst, fabs(s));
            }
        if (pass == 0)
            out->ortho_mass = worst;
        else
            out->ortho_stiff = lmax > 0 ? worst / lmax : worst;
    }
done:
    free(A);
    free(B);
    free(VR);
    free(ar);
    free(ai);
    free(be);
    free(col);
    free(work);
    free(MV);
    free(attc);
    free(atts);
    free(zeta);
    free(units);
    free(ipiv);
    if (rc) {
        /* keep the root table for the diagnostics, drop the rest */
        gm_root *root = out->root;
        int nroot = out->nroot;
        double rcond_Mt = out->rcond_Mt, ft = out->f_trust_hz,
               tm = out->trunc_est_max;
        out->root = NULL;
        recover_free(out);
        out->root = root;
        out->nroot = nroot;
        out->rcond_Mt = rcond_Mt;
        out->f_trust_hz = ft;
        out->trunc_est_max = tm;
        out->ni = ni;
        out->C = C;
        out->Sd = Sd;
        out->N = N;
    }
    return rc;
}

/* ---- damping of the recovered modes -------------------------------------- */

static int set_xi(gm_recovery *r, gm_err *e)
{
    if (!r || r->L < 1 || !r->Omega)
        return gm_err_set(e, GMSS_E_ARG, "recover damping: no recovered "
                          "modes");
    if (!r->xi) {
        r->xi = gm_calloc_array((size_t)r->L, sizeof *r->xi);
        if (!r->xi)
            return gm_err_set(e, GMSS_E_NOMEM, "recover damping: out of "
                              "memory");
    }
    return GMSS_OK;
}

int recover_damping_table(gm_recovery *r, int ntab, const double *f_hz,
                          const double *xi_tab, gm_err *e)
{
    if (ntab < 1 || !f_hz || !xi_tab)
        return gm_err_set(e, GMSS_E_ARG, "recover_damping_table: empty "
                          "table");
    for (int k = 0; k < ntab; k++) {
        if (!isfinite(f_hz[k]) || !isfinite(xi_tab[k]) || xi_tab[k] < 0)
            return gm_err_set(e, GMSS_E_ARG, "recover_damping_table: entry "
                              "%d (f %g, xi %g) not finite or xi < 0", k,
                              f_hz[k], xi_tab[k]);
        if (k > 0 && !(f_hz[k] > f_hz[k - 1]))
            return gm_err_set(e, GMSS_E_ARG, "recover_damping_table: "
                              "frequencies not increasing at entry %d", k);
    }
    int rc = set_xi(r, e);
    if (rc)
        return rc;
    for (int l = 0; l < r->L; l++) {
        double f = r->Omega[l] / TWO_PI, x;
        if (f <= f_hz[0])
            x = xi_tab[0];
        else if (f >= f_hz[ntab - 1])
            x = xi_tab[ntab - 1];
        else {
            int k = 1;
            while (f_hz[k] < f)
                k++;
            double t = (f - f_hz[k - 1]) / (f_hz[k] - f_hz[k - 1]);
            x = xi_tab[k - 1] + t * (xi_tab[k] - xi_tab[k - 1]);
        }
        r->xi[l] = x;
    }
    r->damping_rule = GM_DAMP_TABLE;
    return GMSS_OK;
}

int recover_damping_energy(gm_recovery *r, const double *xi_c, gm_err *e)
{
    if (!xi_c)
        return gm_err_set(e, GMSS_E_ARG, "recover_damping_energy: NULL xi_c");
    int rc = set_xi(r, e);
    if (rc)
        return rc;
    if ((rc = check_finite(xi_c, (size_t)r->C, "xi_c", e)))
        return rc;
    for (int l = 0; l < r->L; l++) {
        const double *v = r->V + (size_t)r->N * l;
        double num = 0, den = 0;
        for (int c = 0; c < r->C; c++) {
            num += v[c] * v[c] * xi_c[c] * r->omega_c[c];
            den += v[c] * v[c];
        }
        double Om = r->Omega[l];
        r->xi[l] = (Om < GM_RECOVER_RIGID_OMEGA || den == 0) ? 0
                                                             : num / (Om * den);
    }
    r->damping_rule = GM_DAMP_ENERGY;
    return GMSS_OK;
}

/* ---- modal forcing and exact SDOF integration ---------------------------- */

void recover_forcing(const gm_recovery *r, int nt, const double *F_c,
                     double *F_l)
{
    const double one = 1, zero = 0;
    int L = r->L, N = r->N, C = r->C;
    if (L < 1 || nt < 1)
        return;
    /* F_l = V_c^T F_c: V_c is the first C rows of V (leading dim N) [R-24] */
    dgemm_("T", "N", &L, &nt, &C, &one, r->V, &N, F_c, &C, &zero, F_l, &L, 1,
           1);
}

/* exp(Z) for a 4x4 row-major Z: scaling and squaring with an 18-term
 * Taylor series after scaling ||Z||_inf below 1/2 (truncation < 1e-22). */
static void expm4(const double Z[4][4], double E[4][4])
{
    double nrm = 0;
    for (int i = 0; i < 4; i++) {
        double s = 0;
        for (int j = 0; j < 4; j++)
            s += fabs(Z[i][j]);
        nrm = fmax(nrm, s);
    }
    int sq = 0;
    while (nrm > 0.5 && sq < 60) {
        nrm /= 2;
        sq++;
    }
    double sc = ldexp(1.0, -sq), A[4][4], T[4][4], U[4][4];
    for (int i = 0; i < 4; i++)
        for (int j = 0; j < 4; j++) {
            A[i][j] = Z[i][j] * sc;
            T[i][j] = E[i][j] = (i == j);
        }
    for (int k = 1; k <= 18; k++) {
        for (int i = 0; i < 4; i++)
            for (int j = 0; j < 4; j++) {
                double s = 0;
                for (int m = 0; m < 4; m++)
                    s += T[i][m] * A[m][j];
                U[i][j] = s / k;
            }
        for (int i = 0; i < 4; i++)
            for (int j = 0; j < 4; j++) {
                T[i][j] = U[i][j];
                E[i][j] += U[i][j];
            }
    }
    for (int s = 0; s < sq; s++) {
        for (int i = 0; i < 4; i++)
            for (int j = 0; j < 4; j++) {
                double t = 0;
                for (int m = 0; m < 4; m++)
                    t += E[i][m] * E[m][j];
                U[i][j] = t;
            }
        memcpy(E, U, sizeof U);
    }
}

int recover_sdof_ramp(double omega, double xi, double dt, int nt,
                      const double *f, double q0, double qd0, double *q,
                      double *qd, double *qdd, gm_err *e)
{
    if (nt < 1 || !f || !(dt > 0) || !isfinite(dt) || !(omega >= 0) ||
        !isfinite(omega) || !(xi >= 0) || !isfinite(xi) || !isfinite(q0) ||
        !isfinite(qd0))
        return gm_err_set(e, GMSS_E_ARG, "recover_sdof_ramp: bad arguments "
                          "(omega %g, xi %g, dt %g, nt %d)", omega, xi, dt,
                          nt);
    /* State [q, qd, f, df] over one step in normalised time s = t/dt with
     * f(s) = f_n + df s: exp of this 4x4 is the exact first-order-hold
     * (ramp-invariant) discretisation, valid for any omega >= 0, xi >= 0. */
    double Z[4][4] = {{0, dt, 0, 0},
                      {-omega * omega * dt, -2 * xi * omega * dt, dt, 0},
                      {0, 0, 0, 1},
                      {0, 0, 0, 0}};
    double E[4][4];
    expm4(Z, E);
    double x0 = q0, x1 = qd0;
    for (int n = 0; n < nt; n++) {
        if (!isfinite(f[n]))
            return gm_err_set(e, GMSS_E_ARG, "recover_sdof_ramp: forcing "
                              "sample %d is %g", n, f[n]);
        if (q)
            q[n] = x0;
        if (qd)
            qd[n] = x1;
        if (qdd)
            qdd[n] = f[n] - 2 * xi * omega * x1 - omega * omega * x0;
        if (n + 1 < nt) {
            double df = f[n + 1] - f[n];
            double y0 = E[0][0] * x0 + E[0][1] * x1 + E[0][2] * f[n] +
                        E[0][3] * df;
            double y1 = E[1][0] * x0 + E[1][1] * x1 + E[1][2] * f[n] +
                        E[1][3] * df;
            x0 = y0;
            x1 = y1;
        }
    }
    return GMSS_OK;
}

int recover_composite_forcing(int C, int nt, double dt, const double *omega_c,
                              const double *xi_c, const double *qdd_c,
                              const double *qd_c, const double *q_c,
                              double *F_c, const gm_log *log, gm_err *e)
{
    return recover_composite_forcing_from(C, nt, dt, omega_c, xi_c, qdd_c,
                                          qd_c, q_c, NULL, NULL, F_c, log, e);
}

int recover_composite_forcing_from(int C, int nt, double dt,
                                   const double *omega_c, const double *xi_c,
                                   const double *qdd_c, const double *qd_c,
                                   const double *q_c, const double *q0,
                                   const double *qd0, double *F_c,
                                   const gm_log *log, gm_err *e)
{
    if (C < 1 || nt < 1 || !(dt > 0) || !isfinite(dt) || !omega_c || !xi_c ||
        !qdd_c || !F_c)
        return gm_err_set(e, GMSS_E_ARG, "recover_composite_forcing: bad "
                          "arguments (C %d, nt %d, dt %g)", C, nt, dt);
    if ((qd_c == NULL) != (q_c == NULL))
        return gm_err_set(e, GMSS_E_ARG, "recover_composite_forcing: give "
                          "both q_c and qd_c, or neither");
    size_t n = (size_t)C * nt;
    int rc;
    if ((rc = check_finite(qdd_c, n, "qdd_c", e)) ||
        (qd_c && (rc = check_finite(qd_c, n, "qd_c", e))) ||
        (q_c && (rc = check_finite(q_c, n, "q_c", e))) ||
        (!q_c && q0 && (rc = check_finite(q0, (size_t)C, "q0", e))) ||
        (!q_c && qd0 && (rc = check_finite(qd0, (size_t)C, "qd0", e))))
        return rc;
    if (!q_c && !q0 && !qd0)
        gm_logf(log, GMSS_LOG_NOTICE, "composite q_c, qd_c integrated from "
                "rest from piecewise-linear qdd_c; a non-rest initial state "
                "must be supplied as q_c, qd_c");
    for (int c = 0; c < C; c++) {
        double w = omega_c[c], z = xi_c[c];
        int rigid = w < GM_RECOVER_RIGID_OMEGA;
        /* integrated state when not delivered, from (q0, qd0) */
        double v = qd0 ? qd0[c] : 0, u = q0 ? q0[c] : 0;
        for (int k = 0; k < nt; k++) {
            size_t ix = (size_t)c + (size_t)C * k;
            double a = qdd_c[ix];
            if (q_c) {
                v = qd_c[ix];
                u = q_c[ix];
            } else if (k > 0) {
                double ap = qdd_c[ix - C];
                u = u + dt * v + dt * dt * (2 * ap + a) / 6;
                v = v + dt * (ap + a) / 2;
            }
            /* [C-1] */
            F_c[ix] = rigid ? a : a + 2 * z * w * v + w * w * u;
        }
    }
    return GMSS_OK;
}

int recover_accel_forcing(const gm_recovery *r, int nt, double dt,
                          const double *F_c, double *Qdd, gm_err *e)
{
    return recover_accel_forcing_start(r, nt, dt, F_c, GM_START_REST, Qdd, e);
}

/* Initial state of recovered mode l for a start kind (issue 15): rest, or
 * the static deflection of an elastic mode under its initial forcing f0
 * (rigid modes start at 0 and carry Qdd_l(0) = f0). */
static double start_Q0(const gm_recovery *r, int l, double f0, int start)
{
    double w = r->Omega[l];
    if (start != GM_START_STATIC || w < GM_RECOVER_RIGID_OMEGA)
        return 0.0;
    return f0 / (w * w);
}

static int check_start(int start, const char *who, gm_err *e)
{
    if (start != GM_START_REST && start != GM_START_STATIC)
        return gm_err_set(e, GMSS_E_ARG, "%s: initial state %d is neither "
                          "rest nor static", who, start);
    return GMSS_OK;
}

int recover_accel_forcing_start(const gm_recovery *r, int nt, double dt,
                                const double *F_c, int start, double *Qdd,
                                gm_err *e)
{
    if (check_start(start, "recover_accel_forcing", e))
        return GMSS_E_ARG;
    if (!r || r->L < 1 || !r->xi || nt < 1 || !F_c || !Qdd)
        return gm_err_set(e, GMSS_E_ARG, "recover_accel_forcing: no modes, "
                          "damping not set (recover_damping_*) or bad "
                          "arguments");
    int L = r->L;
    double *Fl = gm_calloc_array((size_t)L * nt, sizeof *Fl);
    double *f = gm_calloc_array((size_t)nt, sizeof *f);
    double *a = gm_calloc_array((size_t)nt, sizeof *a);
    int rc = GMSS_OK;
    if (!Fl || !f || !a) {
        rc = gm_err_set(e, GMSS_E_NOMEM, "recover_accel_forcing: out of "
                        "memory");
        goto done;
    }
    recover_forcing(r, nt, F_c, Fl);
    for (int l = 0; l < L; l++) {
        for (int k = 0; k < nt; k++)
            f[k] = Fl[l + (size_t)L * k];
        rc = recover_sdof_ramp(r->Omega[l], r->xi[l], dt, nt, f,
                               start_Q0(r, l, f[0], start), 0, NULL, NULL, a,
                               e);
        if (rc) {
            gm_err_prefix(e, "recovered mode %d: ", l + 1);
            goto done;
        }
        for (int k = 0; k < nt; k++)
            Qdd[l + (size_t)L * k] = a[k];
    }
done:
    free(Fl);
    free(f);
    free(a);
    return rc;
}

/* ---- [C-14] exact pencil transient (Newmark cross-check) ----------------- */

int recover_accel_pencil(const gm_recovery *r, int nt, double dt,
                         const double *F_c, double *Qdd, gm_err *e)
{
    return recover_accel_pencil_start(r, nt, dt, F_c, GM_START_REST, Qdd, e);
}

int recover_accel_pencil_start(const gm_recovery *r, int nt, double dt,
                               const double *F_c, int start, double *Qdd,
                               gm_err *e)
{
    if (check_start(start, "recover_accel_pencil", e))
        return GMSS_E_ARG;
    if (!r || r->L < 1 || !r->xi || nt < 1 || !(dt > 0) || !F_c || !Qdd)
        return gm_err_set(e, GMSS_E_ARG, "recover_accel_pencil: no modes, "
                          "damping not set or bad arguments");
    int N = r->N, L = r->L, C = r->C;
    size_t NN = (size_t)N * N;
    double *W = gm_calloc_array((size_t)N * L, sizeof(double));
    double *Ct = gm_calloc_array(NN, sizeof(double));
    double *S = gm_calloc_array(NN, sizeof(double));
    double *M0f = gm_calloc_array(NN, sizeof(double));
    double *u = gm_calloc_array(7 * (size_t)N, sizeof(double));
    gm_lapack_int *ipiv = gm_calloc_array((size_t)N, sizeof *ipiv);
    gm_lapack_int *ipm = gm_calloc_array((size_t)N, sizeof *ipm);
    int rc = GMSS_OK;
    if (!W || !Ct || !S || !M0f || !u || !ipiv || !ipm) {
        rc = gm_err_set(e, GMSS_E_NOMEM, "recover_accel_pencil: out of "
                        "memory");
        goto done;
    }
    double *v = u + N, *a = v + N, *rhs = a + N, *t1 = rhs + N,
           *t2 = t1 + N, *fn = t2 + N;
    const double one = 1, zero = 0;
    /* W = Mt V;  Ct = W diag(2 xi Omega) W^T */
    dgemm_("N", "N", &N, &L, &N, &one, r->Mt, &N, r->V, &N, &zero, W, &N, 1,
           1);
    for (int l = 0; l < L; l++) {
        double c = 2 * r->xi[l] * r->Omega[l];
        if (c == 0)
            continue;
        const double *w = W + (size_t)N * l;
        for (int j = 0; j < N; j++)
            for (int i = 0; i < N; i++)
                Ct[i + (size_t)N * j] += c * w[i] * w[j];
    }
    /* step matrix S = Mt + dt/2 Ct + dt^2/4 Kt */
    for (size_t k = 0; k < NN; k++)
        S[k] = r->Mt[k] + dt / 2 * Ct[k] + dt * dt / 4 * r->Kt[k];
    memcpy(M0f, r->Mt, NN * sizeof(double));
    gm_lapack_int info = 0, nrhs = 1;
    dgetrf_(&N, &N, S, &N, ipiv, &info);
    if (info == 0)
        dgetrf_(&N, &N, M0f, &N, ipm, &info);
    if (info != 0) {
        rc = gm_err_set(e, GMSS_E_NUMERIC, "recover_accel_pencil: singular "
                        "Newmark step matrix (dgetrf info %d)", (int)info);
        goto done;
    }
    /* rest, or (static start, issue 15) q'(0) = V_L Q(0) with the
     * recovered modes' static deflections Q_l(0) = F_l(0) / Omega_l^2;
     * then a_0 = Mt^-1 ({F_c(0); 0} - Kt q'(0)) */
    for (int i = 0; i < N; i++)
        u[i] = v[i] = a[i] = fn[i] = 0;
    if (start == GM_START_STATIC)
        for (int l = 0; l < L; l++) {
            double f0 = 0;
            for (int c = 0; c < C; c++)
                f0 += r->V[c + (size_t)N * l] * F_c[c]; /* [R-24] */
            double q0 = start_Q0(r, l, f0, start);
            for (int i = 0; i < N; i++)
                u[i] += r->V[i + (size_t)N * l] * q0;
        }
    memcpy(a, F_c, (size_t)C * sizeof(double));
    if (r->Kt_full) { /* multi-point: Kt not diagonal */
        matvec(N, r->Kt, u, rhs);
        for (int i = 0; i < N; i++)
            a[i] -= rhs[i];
    } else {
        for (int i = 0; i < N; i++)
            a[i] -= r->Kt[i * ((size_t)N + 1)] * u[i]; /* Kt is diagonal */
    }
    dgetrs_("N", &N, &nrhs, M0f, &N, ipm, a, &N, &info, 1);
    for (int k = 0;; k++) {
        for (int l = 0; l < L; l++) /* Qdd = V^T Mt q'' = W^T a  [C-14] */
            Qdd[l + (size_t)L * k] = dot(N, W + (size_t)N * l, a);
        if (k + 1 >= nt)
            break;
        /* predictors, then S a_{n+1} = f - Ct v* - Kt u* */
        for (int i = 0; i < N; i++) {
            t1[i] = v[i] + dt / 2 * a[i];                    /* v* */
            t2[i] = u[i] + dt * v[i] + dt * dt / 4 * a[i];   /* u* */
        }
        matvec(N, Ct, t1, rhs);
        if (r->Kt_full) { /* multi-point: Kt not diagonal */
            for (int i = 0; i < N; i++)
                fn[i] = (i < C ? F_c[i + (size_t)C * (k + 1)] : 0) - rhs[i];
            matvec(N, r->Kt, t2, rhs);
            for (int i = 0; i < N; i++)
                fn[i] -= rhs[i];
        } else {
            for (int i = 0; i < N; i++)
                fn[i] = (i < C ? F_c[i + (size_t)C * (k + 1)] : 0) - rhs[i] -
                        r->Kt[i * ((size_t)N + 1)] * t2[i]; /* diagonal */
        }
        dgetrs_("N", &N, &nrhs, S, &N, ipiv, fn, &N, &info, 1);
        for (int i = 0; i < N; i++) {
            u[i] = t2[i] + dt * dt / 4 * fn[i];
            v[i] = t1[i] + dt / 2 * fn[i];
            a[i] = fn[i];
        }
    }
done:
    free(W);
    free(Ct);
    free(S);
    free(M0f);
    free(u);
    free(ipiv);
    free(ipm);
    return rc;
}

/* ---- approximate solutions 1 and 2 [C-18 .. C-24] ----------------------- */

/* qdd'_d of [C-19] for every dummy mode (Sd x nt) and the interface drive
 * drv = -m_di phi_ic qdd_c (Sd x nt). */
static int dummy_response(const gm_recovery *r, const double *xi_d, int nt,
                          double dt, const double *qdd_c, int start,
                          double *qdd_d, double *drv, gm_err *e)
{
    int Sd = r->Sd, C = r->C, ni = r->ni;
    double *f = gm_calloc_array((size_t)nt, sizeof *f);
    double *a = gm_calloc_array((size_t)nt, sizeof *a);
    if (!f || !a) {
        free(f);
        free(a);
        return gm_err_set(e, GMSS_E_NOMEM, "recover: out of memory");
    }
    int rc = GMSS_OK;
    for (int k = 0; k < nt; k++) {
        double ui[GM_PAIR_MAX_NI];
        for (int i = 0; i < ni; i++) { /* interface accel phi_ic qdd_c */
            double s = 0;
            for (int c = 0; c < C; c++)
                s += r->phi_ic[i + (size_t)ni * c] * qdd_c[c + (size_t)C * k];
            ui[i] = s;
        }
        for (int d = 0; d < Sd; d++) {
            double s = 0;
            for (int i = 0; i < ni; i++)
                s += r->m_di[d + (size_t)Sd * i] * ui[i];
            drv[d + (size_t)Sd * k] = -s;
        }
    }
    for (int d = 0; d < Sd && !rc; d++) {
        for (int k = 0; k < nt; k++)
            f[k] = drv[d + (size_t)Sd * k];
        /* [C-19], from rest or (issue 15) from the static equilibrium
           with the initial drive */
        double w = r->omega_d[d];
        double q0 = start == GM_START_STATIC ? f[0] / (w * w) : 0.0;
        rc = recover_sdof_ramp(w, xi_d[d], dt, nt, f, q0, 0, NULL, NULL, a,
                               e);
        for (int k = 0; k < nt && !rc; k++)
            qdd_d[d + (size_t)Sd * k] = a[k];
    }
    free(f);
    free(a);
    return rc;
}

static int approx_args(const gm_recovery *r, const double *xi_d, int nt,
                       double dt, const double *qdd_c, double *Qdd, gm_err *e)
{
    if (!r || r->L < 1 || nt < 1 || !(dt > 0) || !qdd_c || !Qdd ||
        (r->Sd > 0 && !xi_d))
        return gm_err_set(e, GMSS_E_ARG, "recover approximate solution: bad "
                          "arguments (no modes, NULL array, dt %g)", dt);
    for (int d = 0; d < r->Sd; d++)
        if (!(xi_d[d] >= 0) || !isfinite(xi_d[d]))
            return gm_err_set(e, GMSS_E_ARG, "recover: xi_d[%d] = %g", d,
                              xi_d[d]);
    return check_finite(qdd_c, (size_t)r->C * nt, "qdd_c", e);
}

int recover_accel_approx1(const gm_recovery *r, const double *xi_d, int nt,
                          double dt, const double *qdd_c, double *Qdd,
                          gm_err *e)
{
    return recover_accel_approx1_start(r, xi_d, nt, dt, qdd_c, GM_START_REST,
                                       Qdd, e);
}

int recover_accel_approx1_start(const gm_recovery *r, const double *xi_d,
                                int nt, double dt, const double *qdd_c,
                                int start, double *Qdd, gm_err *e)
{
    if (check_start(start, "recover approximate solution 1", e))
        return GMSS_E_ARG;
    int rc = approx_args(r, xi_d, nt, dt, qdd_c, Qdd, e);
    if (rc)
        return rc;
    int Sd = r->Sd, C = r->C, N = r->N, L = r->L;
    size_t nd = (size_t)Sd * nt + 1;
    double *qdd_d = gm_calloc_array(nd, sizeof(double));
    double *y = gm_calloc_array(nd, sizeof(double));
    if (!qdd_d || !y) {
        rc = gm_err_set(e, GMSS_E_NOMEM, "recover: out of memory");
        goto done;
    }
    rc = dummy_response(r, xi_d, nt, dt, qdd_c, start, qdd_d, y, e);
    if (rc)
        goto done;
    for (size_t k = 0; k + 1 < nd; k++)
        y[k] = -qdd_d[k] + y[k]; /* -qdd'_d - m_di phi_ic qdd_c   [C-20] */
    const double one = 1, zero = 0;
    /* Qdd = V_c^T qdd_c + V_d^T y */
    dgemm_("T", "N", &L, &nt, &C, &one, r->V, &N, qdd_c, &C, &zero, Qdd, &L,
           1, 1);
    if (Sd > 0)
        dgemm_("T", "N", &L, &nt, &Sd, &one, r->V + C, &N, y, &Sd, &one, Qdd,
               &L, 1, 1);
done:
    free(qdd_d);
    free(y);
    return rc;
}

int recover_accel_approx2(const gm_recovery *r, const double *xi_d, int nt,
                          double dt, const double *qdd_c, double *Qdd,
                          gm_err *e)
{
    return recover_accel_approx2_start(r, xi_d, nt, dt, qdd_c, GM_START_REST,
                                       Qdd, e);
}

int recover_accel_approx2_start(const gm_recovery *r, const double *xi_d,
                                int nt, double dt, const double *qdd_c,
                                int start, double *Qdd, gm_err *e)
{
    if (check_start(start, "recover approximate solution 2", e))
        return GMSS_E_ARG;
    int rc = approx_args(r, xi_d, nt, dt, qdd_c, Qdd, e);
    if (rc)
        return rc;
    int Sd = r->Sd, C = r->C, N = r->N, L = r->L, nR = 0;
    size_t nd = (size_t)Sd * nt + 1;
    double *qdd_d = gm_calloc_array(nd, sizeof(double));
    double *drv = gm_calloc_array(nd, sizeof(double));
    double *qp = gm_calloc_array((size_t)N * nt, sizeof(double));
    double *W = gm_calloc_array((size_t)N * L, sizeof(double));
    int *R = gm_calloc_array((size_t)C, sizeof(int));
    double *MRR = gm_calloc_array(36 + (size_t)C * C, sizeof(double));
    double *rhs = gm_calloc_array((size_t)C * nt + 1, sizeof(double));
    gm_lapack_int *ipiv = gm_calloc_array((size_t)C, sizeof *ipiv);
    if (!qdd_d || !drv || !qp || !W || !R || !MRR || !rhs || !ipiv) {
        rc = gm_err_set(e, GMSS_E_NOMEM, "recover: out of memory");
        goto done;
    }
    rc = dummy_response(r, xi_d, nt, dt, qdd_c, start, qdd_d, drv, e);
    if (rc)
        goto done;
    for (int c = 0; c < C; c++)
        if (r->omega_c[c] < GM_RECOVER_RIGID_OMEGA)
            R[nR++] = c;
    /* qdd' = {qdd_c (elastic rows as delivered); qdd'_d} */
    for (int k = 0; k < nt; k++) {
        memcpy(qp + (size_t)N * k, qdd_c + (size_t)C * k,
               (size_t)C * sizeof(double));
        if (Sd > 0)
            memcpy(qp + (size_t)N * k + C, qdd_d + (size_t)Sd * k,
                   (size_t)Sd * sizeof(double));
    }
    if (nR > 0) {
        /* Mt_RR qdd'_cR = qdd_cR - Mt_RE qdd_cE - Mt_Rd qdd'_d
         * (the rigid rows of the first block row, [C-21 .. C-23]) */
        for (int b = 0; b < nR; b++)
            for (int a = 0; a < nR; a++)
                MRR[a + (size_t)nR * b] = r->Mt[R[a] + (size_t)N * R[b]];
        for (int k = 0; k < nt; k++) {
            const double *x = qp + (size_t)N * k;
            for (int a = 0; a < nR; a++) {
                double s = qdd_c[R[a] + (size_t)C * k];
                for (int j = 0; j < N; j++) {
                    int isR = 0;
                    for (int b = 0; b < nR && !isR; b++)
                        isR = R[b] == j;
                    if (!isR)
                        s -= r->Mt[R[a] + (size_t)N * j] * x[j];
                }
                rhs[a + (size_t)nR * k] = s;
            }
        }
        gm_lapack_int info = 0, nrhs = nt;
        dgesv_(&nR, &nrhs, MRR, &nR, ipiv, rhs, &nR, &info);
        if (info != 0) {
            rc = gm_err_set(e, GMSS_E_NUMERIC, "recover approximate solution "
                            "2: rigid block I - phi_cRi dM phi_icR singular "
                            "(dgesv info %d)", (int)info);
            goto done;
        }
        for (int k = 0; k < nt; k++)
            for (int a = 0; a < nR; a++)
                qp[R[a] + (size_t)N * k] = rhs[a + (size_t)nR * k];
    }
    /* Qdd = V^T Mt qdd'  [C-24] */
    const double one = 1, zero = 0;
    dgemm_("N", "N", &N, &L, &N, &one, r->Mt, &N, r->V, &N, &zero, W, &N, 1,
           1);
    dgemm_("T", "N", &L, &nt, &N, &one, W, &N, qp, &N, &zero, Qdd, &L, 1, 1);
done:
    free(qdd_d);
    free(drv);
    free(qp);
    free(W);
    free(R);
    free(MRR);
    free(rhs);
    free(ipiv);
    return rc;
}

double recover_accel_compare(int L, int nt, const double *Qdd_approx,
                             const double *Qdd_ref, double *diff,
                             const gm_log *log, const char *route)
{
    double worst = 0;
    for (int l = 0; l < L; l++) {
        double pa = 0, pr = 0;
        for (int k = 0; k < nt; k++) {
            pa = fmax(pa, fabs(Qdd_approx[l + (size_t)L * k]));
            pr = fmax(pr, fabs(Qdd_ref[l + (size_t)L * k]));
        }
        double d = pr > 0 ? fabs(pa - pr) / pr : (pa > 0 ? INFINITY : 0);
        if (diff)
            diff[l] = d;
        worst = fmax(worst, d);
        if (d > GM_RECOVER_APPROX_WARN)
            gm_logf(log, GMSS_LOG_WARNING, "%s: recovered mode %d peak "
                    "|Qdd| differs from the forcing route by %.1f %% "
                    "(> %.0f %%)", route ? route : "approximate solution",
                    l + 1, 100 * d, 100 * GM_RECOVER_APPROX_WARN);
    }
    return worst;
}

/* ---- initial state of an event (issue 15) -------------------------------- */

const char *recover_start_name(int kind)
{
    switch (kind) {
    case GM_START_REST: return "rest";
    case GM_START_STATIC: return "static";
    case GM_START_MOVING: return "moving";
    case GM_START_UNKNOWN: return "unknown";
    }
    return "?";
}

/* value <= GM_RECOVER_REST_RTOL x scale (a zero scale: only an exact 0) */
static int negligible(double v, double scale)
{
    return fabs(v) <= GM_RECOVER_REST_RTOL * scale;
}

int recover_start_check(int C, int nt, const double *omega_c,
                        const double *qdd_c, const double *qd_c,
                        const double *q_c, gm_start_check *out, gm_err *e)
{
    if (!out || C < 1 || nt < 1 || !omega_c || !qdd_c ||
        (qd_c == NULL) != (q_c == NULL))
        return gm_err_set(e, GMSS_E_ARG, "recover_start_check: bad "
                          "arguments (C %d, nt %d; give both q_c and qd_c, "
                          "or neither)", C, nt);
    gm_start_check o;
    memset(&o, 0, sizeof o);
    o.have_state = q_c != NULL;
    o.a0_mode = o.aR0_mode = o.aE0_mode = o.vE0_mode = o.uE0_mode = -1;
    for (int c = 0; c < C; c++) {
        int rigid = omega_c[c] < GM_RECOVER_RIGID_OMEGA;
        for (int k = 0; k < nt; k++) {
            size_t ix = (size_t)c + (size_t)C * k;
            o.scale_a = fmax(o.scale_a, fabs(qdd_c[ix]));
            if (q_c && !rigid) {
                o.scale_v = fmax(o.scale_v, fabs(qd_c[ix]));
                o.scale_q = fmax(o.scale_q, fabs(q_c[ix]));
            }
        }
        double a = fabs(qdd_c[c]);
        if (a > o.a0 || o.a0_mode < 0)
            o.a0 = a, o.a0_mode = c;
        if (rigid && (a > o.aR0 || o.aR0_mode < 0))
            o.aR0 = a, o.aR0_mode = c;
        if (!rigid && (a > o.aE0 || o.aE0_mode < 0))
            o.aE0 = a, o.aE0_mode = c;
        if (!rigid && q_c) {
            if (fabs(qd_c[c]) > o.vE0 || o.vE0_mode < 0)
                o.vE0 = fabs(qd_c[c]), o.vE0_mode = c;
            if (fabs(q_c[c]) > o.uE0 || o.uE0_mode < 0)
                o.uE0 = fabs(q_c[c]), o.uE0_mode = c;
        }
    }
    int a_zero = negligible(o.a0, o.scale_a);
    int aE_zero = negligible(o.aE0, o.scale_a);
    int aR_zero = negligible(o.aR0, o.scale_a);
    if (!o.have_state)
        o.kind = a_zero ? GM_START_REST : GM_START_UNKNOWN;
    else {
        int v_zero = negligible(o.vE0, o.scale_v);
        int u_zero = negligible(o.uE0, o.scale_q);
        if (!v_zero)
            o.kind = GM_START_MOVING;
        else if (aE_zero && !(u_zero && aR_zero))
            o.kind = GM_START_STATIC; /* loaded, in equilibrium */
        else if (u_zero)
            o.kind = GM_START_REST;   /* (a sudden load when qdd(0) != 0) */
        else
            o.kind = GM_START_MOVING; /* deflected, not in equilibrium */
    }
    *out = o;
    return GMSS_OK;
}

int recover_integrate_composite(int C, int nt, double dt, const double *qdd_c,
                                const double *q0, const double *qd0,
                                double *qd_c, double *q_c, gm_err *e)
{
    if (C < 1 || nt < 1 || !(dt > 0) || !isfinite(dt) || !qdd_c || !qd_c ||
        !q_c)
        return gm_err_set(e, GMSS_E_ARG, "recover_integrate_composite: bad "
                          "arguments (C %d, nt %d, dt %g)", C, nt, dt);
    int rc;
    if ((rc = check_finite(qdd_c, (size_t)C * nt, "qdd_c", e)) ||
        (q0 && (rc = check_finite(q0, (size_t)C, "q0", e))) ||
        (qd0 && (rc = check_finite(qd0, (size_t)C, "qd0", e))))
        return rc;
    for (int c = 0; c < C; c++) {
        double v = qd0 ? qd0[c] : 0, u = q0 ? q0[c] : 0;
        for (int k = 0; k < nt; k++) {
            size_t ix = (size_t)c + (size_t)C * k;
            if (k > 0) {
                double ap = qdd_c[ix - C], a = qdd_c[ix];
                u = u + dt * v + dt * dt * (2 * ap + a) / 6;
                v = v + dt * (ap + a) / 2;
            }
            qd_c[ix] = v;
            q_c[ix] = u;
        }
    }
    return GMSS_OK;
}
