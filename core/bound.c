/* bound.c — GMSS bounds (method.md §4-8, §10); see bound.h.
 *
 * Read top to bottom: small helpers (names, component classes, weights,
 * combination rules, threading and error plumbing), spectra (the v0 peak
 * [R-29] and the displacement spectra D_l), input checks, the LV-side
 * preparation [R-14], pair matrices [R-23]/[R-D]/§5b with tuning §6, the
 * combination over LV modes §7, responses and truncation corrections §8,
 * result sets and diagnostics §10.
 */
#include "bound.h"

#include <ctype.h>
#include <float.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "lapack.h"
#include "massive.h"
#include "trunc.h"
#include "srs.h"

#ifdef _OPENMP
#include <omp.h>
#endif

#ifndef M_PI
#define M_PI 3.14159265358979323846
#endif
#define TWO_PI (2.0 * M_PI)
#define BOUND_E 2.71828182845904523536 /* e of [R-29] */
/* Rows of element results processed together by one thread (the
 * accumulators of every case for a block stay in cache). */
#define BOUND_ROW_BLOCK GM_BOUND_ROW_BLOCK

/* Modal element force of mode s, row k (nrow = nitem * ncomp): the double
 * array, or the float one times its mode factor (gm_elemres_at without the
 * division; the same double bit for bit). */
static inline double er_val(const gm_elemres *r, size_t s, size_t nrow,
                            size_t k)
{
    if (r->value)
        return r->value[s * nrow + k];
    double v = (double)r->value32[s * nrow + k];
    return r->scale32 ? v * r->scale32[s] : v;
}

/* Whether block r's forces come from sc->elem_src (neither array held). */
static inline int er_streamed(const gm_elemres *r)
{
    return !r->value && !r->value32;
}

/* Mode s, row r0 + k of block r: from the block buffer Fb ([S][n] floats
 * of a streamed block, before scale32) or the held arrays; the same double
 * as er_val for the same float. */
static inline double blk_val(const gm_elemres *r, const float *Fb, size_t n,
                             size_t s, size_t nrow, size_t r0, size_t k)
{
    if (!Fb)
        return er_val(r, s, nrow, r0 + k);
    double v = (double)Fb[s * n + k];
    return r->scale32 ? v * r->scale32[s] : v;
}

/* ======================================================================
 * Names, component classes
 * ====================================================================== */

const char *bound_form_name(gm_bound_form f)
{
    switch (f) {
    case GM_BFORM_PAPER: return "paper";
    case GM_BFORM_EXACT: return "exact";
    case GM_BFORM_SRS_COUPLED: return "srs-coupled";
    }
    return "?";
}

const char *bound_tune_name(gm_bound_tune t)
{
    switch (t) {
    case GM_TUNE_NONE: return "none";
    case GM_TUNE_LOCAL: return "local";
    case GM_TUNE_GLOBAL: return "global";
    }
    return "?";
}

const char *bound_comb_name(gm_bound_comb c)
{
    switch (c) {
    case GM_COMB_ABS: return "ABS";
    case GM_COMB_RSS: return "RSS";
    case GM_COMB_WEIGHTED: return "WEIGHTED";
    case GM_COMB_QSRSS: return "QS+RSS";
    case GM_COMB_CQC: return "CQC";
    case GM_COMB_DSC: return "DSC";
    }
    return "?";
}

static int starts(const char *s, const char *p)
{
    return strncmp(s, p, strlen(p)) == 0;
}

int bound_comp_nonlinear(const char *comp)
{
    char n[GM_NAME_MAX + 1];
    size_t k = 0;
    for (const char *p = comp; p && *p && k < GM_NAME_MAX; p++)
        if (isalnum((unsigned char)*p))
            n[k++] = (char)toupper((unsigned char)*p);
    n[k] = 0;
    /* label columns: constant over modes, copied */
    if (!strcmp(n, "GRID") || !strcmp(n, "SD") || !strcmp(n, "EID") ||
        !strcmp(n, "NODE"))
        return 2;
    if (starts(n, "FD") && n[2]) {
        int digits = 1;
        for (const char *p = n + 2; *p; p++)
            digits &= isdigit((unsigned char)*p) != 0;
        if (digits)
            return 2;
    }
    static const char *const contains[] = {"MISES", "PRINC", "MAXSH", "OCTA",
                                           "EQUIV", "MARGIN"};
    static const char *const prefix[] = {"MAJOR", "MINOR", "ANGLE", "SMAX",
                                         "SMIN",  "MAXP",  "MINP",  "TMAX",
                                         "VM",    "OVM"};
    /* whole names: margins, and the MSC HDF5 layout's combined extremes
     * (CBAR MAXA/MINA/MAXB/MINB, CBEAM MAX/MIN, CROD margin MSA) */
    static const char *const equal[] = {"MS",   "MST",  "MSC",  "AMS",
                                        "TMS",  "MSA",  "MSB",  "MAX",
                                        "MIN",  "MAXA", "MAXB", "MINA",
                                        "MINB"};
    for (size_t i = 0; i < sizeof contains / sizeof *contains; i++)
        if (strstr(n, contains[i]))
            return 1;
    for (size_t i = 0; i < sizeof prefix / sizeof *prefix; i++)
        if (starts(n, prefix[i]))
            return 1;
    for (size_t i = 0; i < sizeof equal / sizeof *equal; i++)
        if (!strcmp(n, equal[i]))
            return 1;
    return 0;
}

int32_t bound_rigid_detect(int32_t L, const double *Omega, double rigid_hz,
                           int32_t *rigid)
{
    int32_t n = 0;
    for (int32_t l = 0; l < L; l++) {
        rigid[l] = Omega[l] < TWO_PI * rigid_hz; /* absolute, method §4 */
        n += rigid[l];
    }
    return n;
}

/* ======================================================================
 * Weights and combination rules (§7, §8)
 * ====================================================================== */

static int axis_locate(const char *what, int32_t n, const double *f,
                       double x, int32_t *j, double *t, gm_err *e)
{
    if (!(x >= f[0] && x <= f[n - 1]))
        return gm_err_set(e, GMSS_E_ARG,
                          "bound: weighting table %s axis covers %.6g .. "
                          "%.6g%s, %s %.6g%s is outside it",
                          what, f[0], f[n - 1], strchr(what, '/') ? "" : " Hz",
                          strchr(what, '/') ? "ratio" : "frequency", x,
                          strchr(what, '/') ? "" : " Hz");
    if (n == 1) {
        *j = 0;
        *t = 0;
        return GMSS_OK;
    }
    int32_t lo = 0, hi = n - 1;
    while (hi - lo > 1) {
        int32_t mid = lo + (hi - lo) / 2;
        if (f[mid] <= x)
            lo = mid;
        else
            hi = mid;
    }
    *j = lo;
    *t = (x - f[lo]) / (f[lo + 1] - f[lo]);
    return GMSS_OK;
}

static int weight_check(const char *who, const gm_bound_weight *w, gm_err *e)
{
    if (w->n1 == 0) {
        if (!isfinite(w->constant) || w->constant < 0)
            return gm_err_set(e, GMSS_E_ARG,
                              "bound: %s weight constant %.17g must be "
                              "finite and >= 0", who, w->constant);
        return GMSS_OK;
    }
    if (w->n1 < 0 || w->n2 < 0 || !w->f1_hz || !w->W ||
        (w->n2 > 0 && !w->f2_hz))
        return gm_err_set(e, GMSS_E_ARG, "bound: %s weighting table: bad "
                          "sizes (%d x %d) or NULL arrays", who, w->n1,
                          w->n2);
    for (int32_t i = 0; i < w->n1; i++)
        if (!isfinite(w->f1_hz[i]) || (i && w->f1_hz[i] <= w->f1_hz[i - 1]))
            return gm_err_set(e, GMSS_E_ARG, "bound: %s weighting table: "
                              "f_s axis not strictly increasing at entry "
                              "%d", who, i);
    for (int32_t i = 0; i < w->n2; i++)
        if (!isfinite(w->f2_hz[i]) || (i && w->f2_hz[i] <= w->f2_hz[i - 1]))
            return gm_err_set(e, GMSS_E_ARG, "bound: %s weighting table: "
                              "f_l axis not strictly increasing at entry "
                              "%d", who, i);
    size_t nw = (size_t)w->n1 * (size_t)(w->n2 ? w->n2 : 1);
    for (size_t i = 0; i < nw; i++)
        if (!isfinite(w->W[i]) || w->W[i] < 0)
            return gm_err_set(e, GMSS_E_ARG, "bound: %s weighting table: "
                              "W[%zu] = %.17g must be finite and >= 0", who,
                              i, w->W[i]);
    return GMSS_OK;
}

int bound_weight_eval(const gm_bound_weight *w, double f1_hz, double f2_hz,
                      double *W, gm_err *e)
{
    if (!w || !W)
        return gm_err_set(e, GMSS_E_ARG, "bound weight: NULL argument");
    if (w->n1 == 0) {
        *W = w->constant;
        return GMSS_OK;
    }
    int32_t i, j = 0;
    double t, u = 0;
    if (w->ratio) { /* W(f_l / f_s), one axis */
        double r = f2_hz / f1_hz;
        int st = axis_locate("f_l/f_s", w->n1, w->f1_hz, r, &i, &t, e);
        if (st)
            return gm_err_prefix(e, "f_l %.6g Hz / f_s %.6g Hz: ", f2_hz,
                                 f1_hz);
        *W = (1 - t) * w->W[i] + t * w->W[i + (w->n1 > 1)];
        return GMSS_OK;
    }
    int st = axis_locate("f_s", w->n1, w->f1_hz, f1_hz, &i, &t, e);
    if (!st && w->n2 > 0)
        st = axis_locate("f_l", w->n2, w->f2_hz, f2_hz, &j, &u, e);
    if (st)
        return st;
    int32_t i1 = i + (w->n1 > 1), j1 = j + (w->n2 > 1);
    if (w->n2 == 0) {
        *W = (1 - t) * w->W[i] + t * w->W[i1];
        return GMSS_OK;
    }
    const double *A = w->W;
    size_t n1 = (size_t)w->n1;
    *W = (1 - t) * (1 - u) * A[i + n1 * j] + t * (1 - u) * A[i1 + n1 * j] +
         (1 - t) * u * A[i + n1 * j1] + t * u * A[i1 + n1 * j1];
    return GMSS_OK;
}

double bound_combine(gm_bound_comb rule, size_t n, const double *q,
                     size_t inc, const double *wt, const int32_t *rigid)
{
    double s = 0, qs = 0;
    for (size_t k = 0; k < n; k++) {
        double v = q[k * inc];
        switch (rule) {
        case GM_COMB_ABS: /* [R-35] */
            s += fabs(v);
            break;
        case GM_COMB_RSS: /* [R-36] */
            s += v * v;
            break;
        case GM_COMB_WEIGHTED: /* [R-37] */
            v *= wt[k * inc];
            s += v * v;
            break;
        case GM_COMB_QSRSS: /* beyond the seed, §7 */
            if (rigid && rigid[k])
                qs += fabs(v);
            else
                s += v * v;
            break;
        case GM_COMB_CQC: /* over spacecraft modes only: */
        case GM_COMB_DSC: /*   bound_combine_corr */
            s += v * v;
            break;
        }
    }
    return rule == GM_COMB_ABS ? s : qs + sqrt(s);
}

/* Issue 16: correlated double sums over spacecraft modes (bound.h
 * GM_COMB_CQC / GM_COMB_DSC). */
double bound_rho_cqc(double wi, double xi, double wj, double xj)
{
    /* Der Kiureghian, A. (1981), "A response spectrum method for random
     * vibration analysis of MDF systems", Earthquake Eng. Struct. Dyn. 9,
     * eq. for rho_ij of white-noise input (the CQC coefficient). */
    if (wi == wj && xi == xj)
        return 1;
    double r = wj / wi;
    double num = 8 * sqrt(xi * xj) * (xi + r * xj) * r * sqrt(r);
    double den = (1 - r * r) * (1 - r * r) + 4 * xi * xj * r * (1 + r * r) +
                 4 * (xi * xi + xj * xj) * r * r;
    if (!(den > 0))
        return 1; /* r = 1 with both dampings 0: one frequency */
    double rho = num / den;
    return rho > 1 ? 1 : rho;
}

double bound_rho_dsc(double wi, double xi, double wj, double xj, double sd)
{
    /* Rosenblueth, E. and Elorduy, J. (1969), "Responses of linear systems
     * to certain transient disturbances", Proc. 4th WCEE: the double-sum
     * rule's rho = 1 / (1 + eps^2), the damping raised by 2 / (w sd) for a
     * motion of duration sd. */
    double wpi = wi * sqrt(1 - xi * xi), wpj = wj * sqrt(1 - xj * xj);
    double xpi = xi + 2 / (wi * sd), xpj = xj + 2 / (wj * sd);
    double eps = (wpi - wpj) / (xpi * wi + xpj * wj);
    return 1 / (1 + eps * eps);
}

double bound_combine_corr(size_t n, const double *r, const double *rho)
{
    double s = 0;
    for (size_t i = 0; i < n; i++) {
        double ai = fabs(r[i]);
        if (ai == 0)
            continue;
        s += ai * ai;
        const double *col = rho + n * i;
        double t = 0;
        for (size_t j = i + 1; j < n; j++)
            t += col[j] * fabs(r[j]);
        s += 2 * ai * t;
    }
    return sqrt(s);
}

/* The S x S correlation matrix of rule CQC or DSC for the spacecraft
 * modes (column-major, symmetric), or NULL out of memory. */
static double *corr_matrix(gm_bound_comb rule, int32_t S, const double *w,
                           const double *x, double sd)
{
    double *R = malloc((size_t)S * (size_t)S * sizeof *R);
    if (!R)
        return NULL;
    for (int32_t i = 0; i < S; i++) {
        R[i + (size_t)S * i] = 1;
        for (int32_t j = i + 1; j < S; j++) {
            double v = rule == GM_COMB_CQC
                           ? bound_rho_cqc(w[i], x[i], w[j], x[j])
                           : bound_rho_dsc(w[i], x[i], w[j], x[j], sd);
            R[i + (size_t)S * j] = R[j + (size_t)S * i] = v;
        }
    }
    return R;
}

/* ======================================================================
 * Threading and errors
 * ====================================================================== */

static int nthreads_of(int max_threads)
{
#ifdef _OPENMP
    int n = omp_get_max_threads();
    if (max_threads > 0 && max_threads < n)
        n = max_threads;
    return n < 1 ? 1 : n;
#else
    (void)max_threads;
    return 1;
#endif
}

/* First (lowest-index) failure of a parallel loop. */
typedef struct first_err {
    int64_t idx;
    gm_err err;
} first_err;

static void first_err_note(first_err *f, int64_t idx, const gm_err *le)
{
#ifdef _OPENMP
#pragma omp critical(gm_bound_err)
#endif
    {
        if (f->idx < 0 || idx < f->idx) {
            f->idx = idx;
            f->err = *le;
        }
    }
}

/* ======================================================================
 * Spectra
 * ====================================================================== */

/* Copy LV mode l's history into buf[nt] (contiguous for the SRS kernel). */
static void lv_signal(const gm_bound_lv *lv, int32_t l, double *buf)
{
    const double *p = lv->Qdd + (int64_t)l * lv->ld_mode;
    for (int64_t k = 0; k < lv->nt; k++)
        buf[k] = p[k * lv->ld_time];
}

int64_t bound_pad_samples(double pad_periods, double f_lowest_hz, double dt)
{
    if (!(pad_periods >= 0) || !isfinite(pad_periods))
        return GMSS_E_ARG;
    if (pad_periods == 0)
        return 0;
    /* ceil(pad_periods / (f dt)): gm_srs_default_pad of f / pad_periods */
    return gm_srs_default_pad(f_lowest_hz / pad_periods, dt);
}

/* One spectrum kind (GM_SRS_RELDISP or GM_SRS_PSEUDO) of signal buf at nf
 * points (f_hz[k], xi[k]); points sharing a damping go through one kernel
 * pass.  Padding: pad_periods periods of the group's lowest frequency (§3;
 * 1 for the D spectra, [srs] pad_periods for the v0 ones). */
static int srs_points(const double *buf, int64_t nt, double dt, int32_t nf,
                      const double *f_hz, const double *xi, int kind,
                      double pad_periods, double *out, int32_t *nunder,
                      gm_err *e)
{
    int32_t *idx = malloc((size_t)nf * sizeof *idx);
    double *ff = malloc((size_t)nf * sizeof *ff);
    double *oo = malloc((size_t)nf * sizeof *oo);
    char *done = calloc((size_t)nf, 1);
    int st = GMSS_OK;
    if (!idx || !ff || !oo || !done) {
        st = gm_err_set(e, GMSS_E_NOMEM, "bound: out of memory (spectra)");
        goto out;
    }
    for (int32_t j = 0; j < nf && !st; j++) {
        if (done[j])
            continue;
        int32_t n = 0;
        double fmin = f_hz[j];
        for (int32_t k = j; k < nf; k++)
            if (!done[k] && xi[k] == xi[j]) {
                done[k] = 1;
                idx[n] = k;
                ff[n++] = f_hz[k];
                fmin = fmin < f_hz[k] ? fmin : f_hz[k];
            }
        int64_t npad = bound_pad_samples(pad_periods, fmin, dt);
        if (npad < 0) {
            st = gm_err_set(e, (int)npad, "bound: spectrum padding of %.6g "
                            "periods of %.6g Hz at dt %.6g s", pad_periods,
                            fmin, dt);
            break;
        }
        int32_t nu = 0;
        st = gm_srs(buf, nt, dt, npad, ff, n, xi[j], kind,
                    kind == GM_SRS_RELDISP ? oo : NULL,
                    kind == GM_SRS_PSEUDO ? oo : NULL, NULL, NULL, &nu, e);
        if (nunder)
            *nunder += nu;
        for (int32_t k = 0; !st && k < n; k++)
            out[idx[k]] = oo[k];
    }
out:
    free(idx);
    free(ff);
    free(oo);
    free(done);
    return st;
}

static int32_t argmax(int32_t n, const double *v)
{
    int32_t j = 0;
    for (int32_t k = 1; k < n; k++)
        if (v[k] > v[j])
            j = k;
    return j;
}

int bound_v0_peak(const double *acc, int64_t nt, double dt, double Omega,
                  double xi, double lo, double hi, int32_t npts,
                  int32_t nrefine, double *A_peak, double *f_peak_hz,
                  int32_t *nunder, gm_err *e)
{
    return bound_v0_peak_pad(acc, nt, dt, Omega, xi, lo, hi, npts, nrefine,
                             1.0, A_peak, f_peak_hz, nunder, e);
}

int bound_v0_peak_pad(const double *acc, int64_t nt, double dt, double Omega,
                      double xi, double lo, double hi, int32_t npts,
                      int32_t nrefine, double pad_periods, double *A_peak,
                      double *f_peak_hz, int32_t *nunder, gm_err *e)
{
    if (!acc || !A_peak || !f_peak_hz || !(Omega > 0) || !isfinite(Omega) ||
        !(lo > 0) || !(hi > lo) || !isfinite(hi) || npts < 2 || nrefine < 0 ||
        !(pad_periods >= 0) || !isfinite(pad_periods))
        return gm_err_set(e, GMSS_E_ARG, "bound v0: bad argument (Omega "
                          "%.17g, grid %.6g..%.6g x Omega, %d points, "
                          "padding %.6g periods)",
                          Omega, lo, hi, npts, pad_periods);
    int32_t nmax = npts > GM_BOUND_V0_RPTS ? npts : GM_BOUND_V0_RPTS;
    double *f = malloc((size_t)nmax * sizeof *f);
    double *A = malloc((size_t)nmax * sizeof *A);
    int st = GMSS_OK;
    if (!f || !A) {
        st = gm_err_set(e, GMSS_E_NOMEM, "bound v0: out of memory");
        goto out;
    }
    double f0 = Omega / TWO_PI;
    int32_t n = npts;
    double flo = lo * f0, fhi = hi * f0, best = -1, fbest = f0;
    for (int32_t round = 0; round <= nrefine; round++) {
        if ((st = gm_srs_logspace(flo, fhi, n, f, e)))
            break;
        int32_t nu = 0;
        /* §3: zeros for pad_periods periods of the bracket's lowest
           frequency after the record, so the residual peak is caught */
        int64_t npad = bound_pad_samples(pad_periods, flo, dt);
        if (npad < 0) {
            st = gm_err_set(e, (int)npad, "bound v0: spectrum padding of "
                            "%.6g periods of %.6g Hz at dt %.6g s",
                            pad_periods, flo, dt);
            break;
        }
        st = gm_srs(acc, nt, dt, npad, f, n, xi, GM_SRS_PSEUDO, NULL, A,
                    NULL, NULL, &nu, e);
        if (st)
            break;
        if (nunder && round == 0)
            *nunder += nu;
        int32_t j = argmax(n, A);
        if (A[j] > best) {
            best = A[j];
            fbest = f[j];
        }
        /* next round: between the neighbours of the running maximum */
        double a = j > 0 ? f[j - 1] : f[0], b = j < n - 1 ? f[j + 1] : f[n - 1];
        if (fbest < a || fbest > b) { /* the maximum stayed elsewhere */
            a = fbest / (1 + 1e-3);
            b = fbest * (1 + 1e-3);
        }
        if (!(b > a * (1 + 1e-12)))
            break;
        flo = a;
        fhi = b;
        n = GM_BOUND_V0_RPTS;
    }
    if (!st) {
        *A_peak = best;
        *f_peak_hz = fbest;
    }
out:
    free(f);
    free(A);
    return st;
}

/* ======================================================================
 * Context
 * ====================================================================== */

typedef struct bctx {
    const gm_bound_lv *lv;
    const gm_bound_sc *sc;
    const gm_bound_opts *o;
    int32_t L, S, ni;
    int nth;
    int32_t *rigid;   /* [L] */
    double *opM;      /* [L] 1 + M_l */
    double *omega1;   /* [L] Omega_l/sqrt(1 + M_l), 0 rigid */
    double *xi1;      /* [L] */
    double *w1v0;     /* [L] omega1 v0l; rigid: max |Qdd_l| */
    double *msl;      /* S x L, m_sl [s + S*l] */
    double *D;        /* S x L, D_l(omega_s, xi_s); rigid columns always,
                         every column when a case is srs-coupled */
    double *f_s;      /* [S] spacecraft frequencies, Hz */
    int32_t nunder;
    double xv;        /* damping of the v0 spectra */
    double dM[GM_PAIR_MAX_NI * GM_PAIR_MAX_NI]; /* M_res - M0 */
    /* The rigid-body LV modes are ONE subspace (method §5, Correction):
     * their one term per spacecraft mode s, Qrig[s] = D(omega_s, xi_s) of
     * m_si^T Rdd_i,rigid(t), sits in the column of the first rigid mode
     * rig0; the other rigid columns hold 0. */
    int32_t rig0;     /* -1: no rigid-body mode */
    double *Qrig;     /* [S] */
    /* Degenerate elastic clusters (equal Omega and xi within
     * opts.degen_rel): one term per (s, cluster), the cluster's mode in
     * the direction u_s = (Psi_l^T m_is)_l / sqrt(m_sC) (bound.h), in the
     * column of its head (lowest index); other members hold 0. */
    int32_t ncl;
    int32_t *cl_of;   /* [L] cluster of l, -1 none */
    int32_t *cl_mem;  /* [L] members grouped by cluster, ascending */
    int32_t *cl_start, *cl_n; /* [ncl] */
    double *cl_Om, *cl_xi;    /* [ncl] the members' mean Omega, xi */
    double *cl_opM, *cl_w1, *cl_xi1, *cl_w1v0; /* [ncl * S], [k*S + s] */
    double *cl_rdd;   /* [ncl * ni]: |Psi_iC| omega1 v0 of direction
                         Psi_iC/|Psi_iC| ([J-41] term of the cluster) */
    int cl_given_warn; /* v0 given per mode inside a cluster */
    int32_t case_k, ncase; /* the case being paired, of ncase (progress) */
} bctx;

/* Share of bound_run's progress before the pair loop (the v0 spectra) and
 * after it (the responses): the pair loop, where tuning spends its time,
 * gets the rest. */
#define BOUND_PROGRESS_PREP 0.1
#define BOUND_PROGRESS_RESP 0.9

/* Report progress (o->progress); GMSS_E_CANCELLED when the host stops. */
static int bound_progress(const bctx *c, const char *what, double f,
                          gm_err *e)
{
    if (c->o->progress && c->o->progress(c->o->progress_user, what, f))
        return gm_err_set(e, GMSS_E_CANCELLED, "bound: cancelled by the host "
                          "(%s)", what);
    return GMSS_OK;
}

/* Progress fraction of case k (of n) at fraction g of its pairing. */
static double bound_case_fraction(const bctx *c, double g)
{
    double n = c->ncase > 0 ? (double)c->ncase : 1.0;
    return BOUND_PROGRESS_PREP + (BOUND_PROGRESS_RESP - BOUND_PROGRESS_PREP) *
                                     ((double)c->case_k + g) / n;
}

static void ctx_free(bctx *c)
{
    free(c->rigid);
    free(c->opM);
    free(c->omega1);
    free(c->xi1);
    free(c->w1v0);
    free(c->msl);
    free(c->D);
    free(c->f_s);
    free(c->Qrig);
    free(c->cl_of);
    free(c->cl_mem);
    free(c->cl_start);
    free(c->cl_n);
    free(c->cl_Om);
    free(c->cl_xi);
    free(c->cl_opM);
    free(c->cl_w1);
    free(c->cl_xi1);
    free(c->cl_w1v0);
    free(c->cl_rdd);
}

/* Parameters of the term in column l for spacecraft mode s: a cluster
 * head's are those of its mode in the direction of s (per s). */
static int32_t cl_head_of(const bctx *c, int32_t l)
{
    int32_t k = c->cl_of ? c->cl_of[l] : -1;
    return k >= 0 ? c->cl_mem[c->cl_start[k]] : l;
}

static double par_opM(const bctx *c, int32_t s, int32_t l)
{
    int32_t k = c->cl_of ? c->cl_of[l] : -1;
    return k >= 0 ? c->cl_opM[(size_t)k * c->S + s] : c->opM[l];
}

static double par_w1(const bctx *c, int32_t s, int32_t l)
{
    int32_t k = c->cl_of ? c->cl_of[l] : -1;
    return k >= 0 ? c->cl_w1[(size_t)k * c->S + s] : c->omega1[l];
}

static double par_xi1(const bctx *c, int32_t s, int32_t l)
{
    int32_t k = c->cl_of ? c->cl_of[l] : -1;
    return k >= 0 ? c->cl_xi1[(size_t)k * c->S + s] : c->xi1[l];
}

static double par_w1v0(const bctx *c, int32_t s, int32_t l)
{
    int32_t k = c->cl_of ? c->cl_of[l] : -1;
    return k >= 0 ? c->cl_w1v0[(size_t)k * c->S + s] : c->w1v0[l];
}

/* Column l carries no term of its own: a rigid mode other than rig0, a
 * cluster member other than the head. */
static int col_lumped(const bctx *c, int32_t l)
{
    return c->rigid[l] ? l != c->rig0 : cl_head_of(c, l) != l;
}

/* Coefficients g_l = Psi_l^T m_is of spacecraft mode s (m_sl = g_l^2). */
static double g_sl(const bctx *c, int32_t s, int32_t l)
{
    const double *P = c->lv->Psi + (size_t)c->ni * l;
    double v = 0;
    for (int32_t i = 0; i < c->ni; i++)
        v += P[i] * c->sc->m_si[s + (size_t)c->S * i];
    return v;
}

/* buf[nt] = sum_j w[j] Qdd_{mem[j]}(t), j < n. */
static void lv_combo(const gm_bound_lv *lv, int32_t n, const int32_t *mem,
                     const double *w, double *buf)
{
    for (int64_t k = 0; k < lv->nt; k++)
        buf[k] = 0;
    for (int32_t j = 0; j < n; j++) {
        const double *p = lv->Qdd + (int64_t)mem[j] * lv->ld_mode;
        for (int64_t k = 0; k < lv->nt; k++)
            buf[k] += w[j] * p[k * lv->ld_time];
    }
}

/* Unit direction u[n] of spacecraft mode s in cluster k; returns
 * m_sC = sum_j g_j^2 (u undefined when 0). */
static double cl_dir(const bctx *c, int32_t k, int32_t s, double *u)
{
    int32_t n = c->cl_n[k];
    const int32_t *mem = c->cl_mem + c->cl_start[k];
    double m = 0;
    for (int32_t j = 0; j < n; j++) {
        u[j] = g_sl(c, s, mem[j]);
        m += u[j] * u[j];
    }
    double r = sqrt(m);
    for (int32_t j = 0; m > 0 && j < n; j++)
        u[j] /= r;
    return m;
}

/* The history of the term in column l for spacecraft mode s into buf
 * (a cluster head: its mode in the direction of s; u scratch [L]). */
static void term_signal(const bctx *c, int32_t s, int32_t l, double *u,
                        double *buf)
{
    int32_t k = c->cl_of ? c->cl_of[l] : -1;
    if (k < 0) {
        lv_signal(c->lv, l, buf);
        return;
    }
    if (!(cl_dir(c, k, s, u) > 0)) { /* s does not see the cluster */
        for (int64_t t = 0; t < c->lv->nt; t++)
            buf[t] = 0;
        return;
    }
    lv_combo(c->lv, c->cl_n[k], c->cl_mem + c->cl_start[k], u, buf);
}

/* ======================================================================
 * Input checks
 * ====================================================================== */

static int finite_all(const double *a, size_t n, size_t *bad)
{
    for (size_t k = 0; k < n; k++)
        if (!isfinite(a[k])) {
            *bad = k;
            return 0;
        }
    return 1;
}

static int check_inputs(const gm_bound_lv *lv, const gm_bound_sc *sc,
                        int32_t ncase, const gm_bound_case *cases,
                        const gm_bound_opts *o, gm_err *e)
{
    size_t bad;
    if (!lv || !sc || !cases)
        return gm_err_set(e, GMSS_E_ARG, "bound: NULL argument");
    if (ncase < 1 || ncase > GM_BOUND_MAX_CASES)
        return gm_err_set(e, GMSS_E_ARG, "bound: %d cases (1 .. %d)", ncase,
                          GM_BOUND_MAX_CASES);
    if (lv->ni < 1 || lv->ni > GM_PAIR_MAX_NI || lv->ni != sc->ni)
        return gm_err_set(e, GMSS_E_ARG, "bound: interface sizes LV %d, "
                          "spacecraft %d (both 1 .. %d and equal)", lv->ni,
                          sc->ni, GM_PAIR_MAX_NI);
    if (lv->L < 1 || sc->S < 1)
        return gm_err_set(e, GMSS_E_ARG, "bound: %d LV modes, %d spacecraft "
                          "modes (both >= 1)", lv->L, sc->S);
    if (lv->L > GM_BOUND_MAX_MODES || sc->S > GM_BOUND_MAX_MODES)
        return gm_err_set(e, GMSS_E_LIMIT, "bound: %d LV modes, %d "
                          "spacecraft modes (at most %d each)", lv->L, sc->S,
                          GM_BOUND_MAX_MODES);
    size_t L = (size_t)lv->L, S = (size_t)sc->S, ni = (size_t)lv->ni;
    if (!lv->Omega || !lv->xi || !lv->Psi || !lv->Qdd || !sc->omega ||
        !sc->xi || !sc->m_si || !sc->M_ii)
        return gm_err_set(e, GMSS_E_ARG, "bound: NULL input array");
    for (size_t l = 0; l < L; l++)
        if (!isfinite(lv->Omega[l]) || lv->Omega[l] < 0 ||
            !isfinite(lv->xi[l]) || lv->xi[l] < 0 || lv->xi[l] >= 1)
            return gm_err_set(e, GMSS_E_ARG, "bound: LV mode %zu: Omega "
                              "%.17g rad/s, xi %.17g (need Omega >= 0, 0 <= "
                              "xi < 1)", l + 1, lv->Omega[l], lv->xi[l]);
    for (size_t s = 0; s < S; s++)
        if (!isfinite(sc->omega[s]) || sc->omega[s] <= 0 ||
            !isfinite(sc->xi[s]) || sc->xi[s] < 0 || sc->xi[s] >= 1)
            return gm_err_set(e, GMSS_E_ARG, "bound: spacecraft mode %zu: "
                              "omega %.17g rad/s, xi %.17g (need omega > 0, "
                              "0 <= xi < 1)", s + 1, sc->omega[s],
                              sc->xi[s]);
    if (!finite_all(lv->Psi, ni * L, &bad))
        return gm_err_set(e, GMSS_E_ARG, "bound: Psi entry (%zu, LV mode "
                          "%zu) not finite", bad % ni + 1, bad / ni + 1);
    if (!finite_all(sc->m_si, S * ni, &bad))
        return gm_err_set(e, GMSS_E_ARG, "bound: m_si entry (mode %zu, %zu) "
                          "not finite", bad % S + 1, bad / S + 1);
    if (!finite_all(sc->M_ii, ni * ni, &bad) ||
        (lv->M0 && !finite_all(lv->M0, ni * ni, &bad)) ||
        (lv->M_RR && !finite_all(lv->M_RR, ni * ni, &bad)))
        return gm_err_set(e, GMSS_E_ARG, "bound: M_ii, M0 or M_RR entry %zu "
                          "not finite", bad);
    if (lv->nt < 2 || !isfinite(lv->dt) || lv->dt <= 0 || lv->ld_time < 1 ||
        lv->ld_mode < 0 ||
        (lv->ld_mode < lv->nt * lv->ld_time && lv->ld_mode < 1 && L > 1))
        return gm_err_set(e, GMSS_E_ARG, "bound: LV histories: %lld samples "
                          "at dt %.17g s, strides mode %lld time %lld",
                          (long long)lv->nt, lv->dt, (long long)lv->ld_mode,
                          (long long)lv->ld_time);
    for (int32_t c = 0; c < ncase; c++) {
        const gm_bound_case *k = &cases[c];
        if ((unsigned)k->form > GM_BFORM_SRS_COUPLED ||
            (unsigned)k->tune > GM_TUNE_GLOBAL ||
            (unsigned)k->lv_rule > GM_COMB_QSRSS ||
            (unsigned)k->sc_rule > GM_COMB_DSC ||
            k->sc_rule == GM_COMB_QSRSS)
            return gm_err_set(e, GMSS_E_ARG, "bound: case %d: form %d, "
                              "tuning %d, LV rule %d, spacecraft rule %d "
                              "(QS+RSS applies over LV modes only, CQC and "
                              "DSC over spacecraft modes only)", c + 1,
                              (int)k->form, (int)k->tune, (int)k->lv_rule,
                              (int)k->sc_rule);
        if ((k->sc_rule == GM_COMB_CQC || k->sc_rule == GM_COMB_DSC) &&
            sc->S > GM_BOUND_CORR_MAX_MODES)
            return gm_err_set(e, GMSS_E_LIMIT, "bound: case %d: %s over %d "
                              "spacecraft modes: at most %d (an S x S "
                              "correlation matrix)", c + 1,
                              bound_comb_name(k->sc_rule), (int)sc->S,
                              GM_BOUND_CORR_MAX_MODES);
    }
    int st;
    if ((st = weight_check("LV", &o->w_lv, e)) ||
        (st = weight_check("spacecraft", &o->w_sc, e)))
        return st;
    if (o->w_sc.n1 > 0 && o->w_sc.n2 > 0)
        return gm_err_set(e, GMSS_E_ARG, "bound: the spacecraft weighting "
                          "depends on f_s only (n2 must be 0)");
    if (o->v0_rule != GM_V0_BAND && o->v0_rule != GM_V0_AT_OMEGA &&
        o->v0_rule != GM_V0_GIVEN)
        return gm_err_set(e, GMSS_E_ARG, "bound: v0 rule %d unknown",
                          (int)o->v0_rule);
    if ((unsigned)o->rdd_rule > GM_RDD_MAX)
        return gm_err_set(e, GMSS_E_ARG, "bound: interface acceleration "
                          "rule %d unknown", (int)o->rdd_rule);
    if (o->v0_rule == GM_V0_GIVEN && !o->w1v0_given)
        return gm_err_set(e, GMSS_E_ARG, "bound: v0 rule GIVEN without the "
                          "omega1 v0l values (w1v0_given)");
    if (o->w_sc.ratio)
        return gm_err_set(e, GMSS_E_ARG, "bound: a weighting table over the "
                          "frequency ratio f_l/f_s applies over LV modes "
                          "only, not to the combination over spacecraft "
                          "modes");
    if (o->w_lv.ratio && o->w_lv.n2 != 0)
        return gm_err_set(e, GMSS_E_ARG, "bound: a frequency-ratio weighting "
                          "table has one axis (n2 must be 0)");
    if (!(o->rigid_hz >= 0) || !isfinite(o->rigid_hz) || o->v0_npts < 50 ||
        !(o->v0_lo > 0) || !(o->v0_hi > o->v0_lo) || !isfinite(o->v0_hi) ||
        !(o->local_tol >= 0) || !isfinite(o->local_tol) ||
        !(o->v0_pad_periods >= 0) || !isfinite(o->v0_pad_periods) ||
        !(o->degen_rel >= 0 && o->degen_rel <= GM_BOUND_DEGEN_MAX))
        return gm_err_set(e, GMSS_E_ARG, "bound: options: rigid_hz %.6g, "
                          "v0 grid %.6g..%.6g x Omega with %d points (>= "
                          "50), local_tol %.6g, v0 padding %.6g periods "
                          "(>= 0), degenerate tolerance %.6g (0 .. %.6g)",
                          o->rigid_hz, o->v0_lo, o->v0_hi, o->v0_npts,
                          o->local_tol, o->v0_pad_periods, o->degen_rel,
                          GM_BOUND_DEGEN_MAX);
    if (!(o->dsc_duration >= 0) || !isfinite(o->dsc_duration))
        return gm_err_set(e, GMSS_E_ARG, "bound: options: DSC duration "
                          "%.6g s (finite, >= 0; 0 = the record)",
                          o->dsc_duration);
    return GMSS_OK;
}

/* Number of global tuning steps, or an error. */
static int tune_steps(const gm_bound_opts *o, int32_t *n, gm_err *e)
{
    double lo = o->tune_lo, hi = o->tune_hi, st = o->tune_step;
    if (!(lo > 0) || !(hi >= lo) || !isfinite(hi) || !(st > 0) ||
        !isfinite(st))
        return gm_err_set(e, GMSS_E_ARG, "bound: global tuning range %.6g .. "
                          "%.6g step %.6g (need 0 < lo <= hi, step > 0)", lo,
                          hi, st);
    double k = floor((hi - lo) / st + 1e-9);
    if (k + 1 > GM_BOUND_MAX_TUNE_STEPS)
        return gm_err_set(e, GMSS_E_ARG, "bound: global tuning %.6g .. %.6g "
                          "step %.6g gives %.0f steps (at most %d)", lo, hi,
                          st, k + 1, GM_BOUND_MAX_TUNE_STEPS);
    *n = (int32_t)k + 1;
    return GMSS_OK;
}

/* ======================================================================
 * LV side [R-14], v0 [R-29], spectra D_l
 * ====================================================================== */

/* Cholesky test: nonzero when the n x n symmetric A (column-major, lower
 * triangle used, overwritten) is positive definite. */
static int chol_pd(int32_t n, double *A)
{
    for (int32_t j = 0; j < n; j++) {
        double d = A[j + (size_t)n * j];
        for (int32_t k = 0; k < j; k++)
            d -= A[j + (size_t)n * k] * A[j + (size_t)n * k];
        if (!(d > 0))
            return 0;
        d = sqrt(d);
        A[j + (size_t)n * j] = d;
        for (int32_t i = j + 1; i < n; i++) {
            double v = A[i + (size_t)n * j];
            for (int32_t k = 0; k < j; k++)
                v -= A[i + (size_t)n * k] * A[j + (size_t)n * k];
            A[i + (size_t)n * j] = v / d;
        }
    }
    return 1;
}

/* "a, b, c" of the n LV modes mem[] (1-based, at most 8 listed). */
static void mode_list(int32_t n, const int32_t *mem, char *buf, size_t cap)
{
    size_t k = 0;
    buf[0] = 0;
    for (int32_t j = 0; j < n && k + 16 < cap; j++) {
        if (j == 8) {
            snprintf(buf + k, cap - k, ", ...");
            break;
        }
        k += (size_t)snprintf(buf + k, cap - k, "%s%d", j ? ", " : "",
                              mem[j] + 1);
    }
}

/* The subspace of the n LV modes mem[] must carry a positive definite
 * I + Psi^T (M_res - M0) Psi (its diagonal in every basis is 1 + M_l
 * [R-14]; a basis-independent form of the per-mode test 1 + M_l > 0). */
static int block_check(const bctx *c, int32_t n, const int32_t *mem,
                       const char *what, gm_err *e)
{
    int32_t ni = c->ni;
    double *B = malloc((size_t)n * (size_t)n * sizeof *B);
    if (!B)
        return gm_err_set(e, GMSS_E_NOMEM, "bound: out of memory");
    for (int32_t a = 0; a < n; a++)
        for (int32_t b = 0; b < n; b++) {
            const double *P = c->lv->Psi + (size_t)ni * mem[a];
            const double *Q = c->lv->Psi + (size_t)ni * mem[b];
            double v = a == b;
            for (int32_t j = 0; j < ni; j++)
                for (int32_t i = 0; i < ni; i++)
                    v += P[i] * c->dM[i + ni * j] * Q[j];
            B[a + (size_t)n * b] = v;
        }
    int ok = chol_pd(n, B);
    free(B);
    if (ok)
        return GMSS_OK;
    char ml[128];
    mode_list(n, mem, ml, sizeof ml);
    return gm_err_set(e, GMSS_E_ARG, "bound: %s (LV modes %s): I + Psi^T "
                      "(M_res - M0) Psi is not positive definite, so some "
                      "mode of the subspace has 1 + M_l <= 0 (M0 larger "
                      "than the mass the spacecraft puts on these modes?)",
                      what, ml);
}

/* Degenerate elastic clusters: elastic LV modes whose Omega agree within
 * degen_rel of the cluster's lowest and whose xi agree within degen_rel of
 * the larger (method §5, Correction; bound.h). */
static int cl_detect(bctx *c, gm_err *e)
{
    int32_t L = c->L, S = c->S, ni = c->ni;
    double tol = c->o->degen_rel;
    const double *Om = c->lv->Omega, *xi = c->lv->xi;
    c->ncl = 0;
    if (!(tol > 0))
        return GMSS_OK;
    int32_t *ord = malloc((size_t)L * sizeof *ord), n = 0;
    c->cl_of = malloc((size_t)L * sizeof *c->cl_of);
    c->cl_mem = malloc((size_t)L * sizeof *c->cl_mem);
    if (!ord || !c->cl_of || !c->cl_mem) {
        free(ord);
        return gm_err_set(e, GMSS_E_NOMEM, "bound: out of memory");
    }
    for (int32_t l = 0; l < L; l++) {
        c->cl_of[l] = -1;
        if (!c->rigid[l])
            ord[n++] = l;
    }
    /* insertion sort by (Omega, index): LV modes come nearly sorted */
    for (int32_t a = 1; a < n; a++) {
        int32_t v = ord[a], b = a;
        while (b > 0 && (Om[ord[b - 1]] > Om[v] ||
                         (Om[ord[b - 1]] == Om[v] && ord[b - 1] > v))) {
            ord[b] = ord[b - 1];
            b--;
        }
        ord[b] = v;
    }
    int32_t nmem = 0, ncl = 0;
    for (int32_t a = 0; a < n;) {
        int32_t b = a + 1;
        while (b < n && Om[ord[b]] - Om[ord[a]] <= tol * Om[ord[a]] &&
               fabs(xi[ord[b]] - xi[ord[a]]) <=
                   tol * fmax(xi[ord[a]], xi[ord[b]]))
            b++;
        if (b - a > 1) {
            /* members ascending by index (the head carries the term) */
            for (int32_t j = a; j < b; j++) {
                int32_t v = ord[j], q = nmem + (j - a);
                while (q > nmem && c->cl_mem[q - 1] > v) {
                    c->cl_mem[q] = c->cl_mem[q - 1];
                    q--;
                }
                c->cl_mem[q] = v;
                c->cl_of[v] = ncl;
            }
            nmem += b - a;
            ncl++;
        }
        a = b;
    }
    free(ord);
    c->ncl = ncl;
    if (!ncl)
        return GMSS_OK;
    c->cl_start = calloc((size_t)ncl, sizeof *c->cl_start);
    c->cl_n = calloc((size_t)ncl, sizeof *c->cl_n);
    c->cl_Om = calloc((size_t)ncl, sizeof *c->cl_Om);
    c->cl_xi = calloc((size_t)ncl, sizeof *c->cl_xi);
    c->cl_opM = gm_calloc_array((size_t)ncl * S, sizeof(double));
    c->cl_w1 = gm_calloc_array((size_t)ncl * S, sizeof(double));
    c->cl_xi1 = gm_calloc_array((size_t)ncl * S, sizeof(double));
    c->cl_w1v0 = gm_calloc_array((size_t)ncl * S, sizeof(double));
    c->cl_rdd = gm_calloc_array((size_t)ncl * ni, sizeof(double));
    if (!c->cl_start || !c->cl_n || !c->cl_Om || !c->cl_xi || !c->cl_opM ||
        !c->cl_w1 || !c->cl_xi1 || !c->cl_w1v0 || !c->cl_rdd)
        return gm_err_set(e, GMSS_E_NOMEM, "bound: out of memory");
    for (int32_t j = 0, k = -1; j < nmem; j++) {
        int32_t l = c->cl_mem[j];
        if (c->cl_of[l] != k) {
            k = c->cl_of[l];
            c->cl_start[k] = j;
        }
        c->cl_n[k]++;
        c->cl_Om[k] += Om[l];
        c->cl_xi[k] += xi[l];
    }
    for (int32_t k = 0; k < ncl; k++) {
        c->cl_Om[k] /= c->cl_n[k];
        c->cl_xi[k] /= c->cl_n[k];
        gm_logf(&c->o->log, GMSS_LOG_INFO, "bound: LV modes %d .. (%d "
                "modes at %.6g Hz) are degenerate (Omega and xi equal within "
                "%.3g): one term per spacecraft mode", c->cl_mem[c->cl_start[k]]
                + 1, c->cl_n[k], c->cl_Om[k] / TWO_PI, tol);
    }
    return GMSS_OK;
}

/* Cluster k's mode in the unit direction u over its members (method §5,
 * Correction): Psi_e = sum_j u_j Psi_j, 1 + M_e = Psi_e^T (M_res - M0)
 * Psi_e + 1, omega1, xi1 [R-14], its history sum_j u_j Qdd_j(t) into buf
 * and omega1 v0 of that history [R-29] by the options' v0 rule. */
static int eff_mode(const bctx *c, int32_t k, const double *u, double *buf,
                    double *opM, double *w1, double *xi1, double *w1v0,
                    int32_t *nunder, gm_err *e)
{
    int32_t n = c->cl_n[k], ni = c->ni;
    const int32_t *mem = c->cl_mem + c->cl_start[k];
    const gm_bound_opts *o = c->o;
    double P[GM_PAIR_MAX_NI] = {0}, Ml = 0;
    for (int32_t j = 0; j < n; j++)
        for (int32_t i = 0; i < ni; i++)
            P[i] += u[j] * c->lv->Psi[i + (size_t)ni * mem[j]];
    for (int32_t j = 0; j < ni; j++)
        for (int32_t i = 0; i < ni; i++)
            Ml += P[i] * c->dM[i + ni * j] * P[j];
    *opM = 1 + Ml; /* > 0: the cluster's block is positive definite */
    double r = sqrt(*opM);
    *w1 = c->cl_Om[k] / r;
    *xi1 = c->cl_xi[k] / r;
    if (!(*xi1 < 1))
        return gm_err_set(e, GMSS_E_ARG, "bound: degenerate LV modes %d .. "
                          "(%.6g Hz): corrected damping xi1 = %.6g >= 1 (1 "
                          "+ M = %.6g in the direction of a spacecraft mode "
                          "or interface component): M0 nearly cancels the "
                          "spacecraft's residual mass", mem[0] + 1,
                          c->cl_Om[k] / TWO_PI, *xi1, *opM);
    if (o->v0_rule == GM_V0_GIVEN) { /* per-mode values: see bound.h */
        double v = 0;
        for (int32_t j = 0; j < n; j++)
            v += u[j] * u[j] * o->w1v0_given[mem[j]] * o->w1v0_given[mem[j]];
        *w1v0 = sqrt(v);
        return GMSS_OK;
    }
    lv_combo(c->lv, n, mem, u, buf);
    double A = 0, f = c->cl_Om[k] / TWO_PI, xv = c->xv;
    int st;
    if (o->v0_rule == GM_V0_AT_OMEGA)
        st = srs_points(buf, c->lv->nt, c->lv->dt, 1, &f, &xv, GM_SRS_PSEUDO,
                        o->v0_pad_periods, &A, nunder, e);
    else
        st = bound_v0_peak_pad(buf, c->lv->nt, c->lv->dt, c->cl_Om[k], xv,
                               o->v0_lo, o->v0_hi, o->v0_npts,
                               GM_BOUND_V0_REFINE, o->v0_pad_periods, &A, &f,
                               nunder, e);
    if (!st)
        *w1v0 = BOUND_E * (*xi1 + xv) * A; /* [R-29] */
    return st;
}

static int prepare(bctx *c, int any_srs, gm_bound_diag *d, gm_err *e)
{
    const gm_bound_lv *lv = c->lv;
    const gm_bound_sc *sc = c->sc;
    const gm_bound_opts *o = c->o;
    int32_t L = c->L, S = c->S, ni = c->ni;
    size_t SL = (size_t)S * (size_t)L;
    c->rigid = calloc((size_t)L, sizeof *c->rigid);
    c->opM = calloc((size_t)L, sizeof *c->opM);
    c->omega1 = calloc((size_t)L, sizeof *c->omega1);
    c->xi1 = calloc((size_t)L, sizeof *c->xi1);
    c->w1v0 = calloc((size_t)L, sizeof *c->w1v0);
    c->msl = gm_calloc_array(SL, sizeof *c->msl);
    c->D = gm_calloc_array(SL, sizeof *c->D);
    c->f_s = calloc((size_t)S, sizeof *c->f_s);
    c->Qrig = calloc((size_t)S, sizeof *c->Qrig);
    if (!c->rigid || !c->opM || !c->omega1 || !c->xi1 || !c->w1v0 ||
        !c->msl || !c->D || !c->f_s || !c->Qrig)
        return gm_err_set(e, GMSS_E_NOMEM, "bound: out of memory (%d x %d "
                          "pairs)", S, L);
    for (int32_t s = 0; s < S; s++)
        c->f_s[s] = sc->omega[s] / TWO_PI;

    /* rigid-body modes: flags or the absolute threshold (method §4) */
    int32_t nrig = 0;
    if (lv->rigid)
        for (int32_t l = 0; l < L; l++)
            nrig += (c->rigid[l] = lv->rigid[l] != 0);
    else
        nrig = bound_rigid_detect(L, lv->Omega, o->rigid_hz, c->rigid);
    /* default: n_i, at most 6 (a body in 3-D has 6 rigid-body motions; a
     * multi-point interface of n_i > 6 DOFs still has 6) */
    int32_t want = o->rigid_expected >= 0 ? o->rigid_expected
                   : ni < GM_BOUND_RIGID_MAX ? ni
                                             : GM_BOUND_RIGID_MAX;
    if (nrig != want) {
        if (o->rigid_strict)
            return gm_err_set(e, GMSS_E_ARG, "bound: %d rigid-body LV modes "
                              "(below %.6g Hz%s), expected %d for a %d-DOF "
                              "interface", nrig, o->rigid_hz,
                              lv->rigid ? ", or flagged" : "", want, ni);
        gm_logf(&o->log, GMSS_LOG_WARNING, "bound: %d rigid-body LV modes, "
                "expected %d", nrig, want);
    }
    c->rig0 = -1;
    for (int32_t l = 0; l < L; l++) {
        if (c->rigid[l] && c->rig0 < 0)
            c->rig0 = l;
        if (c->rigid[l] && lv->Omega[l] >= TWO_PI * 1.0)
            gm_logf(&o->log, GMSS_LOG_WARNING, "bound: LV mode %d flagged "
                    "rigid at %.6g Hz", l + 1, lv->Omega[l] / TWO_PI);
    }

    /* residual mass [R-7] and 1 + M_l [R-14] */
    double Mres[GM_PAIR_MAX_NI * GM_PAIR_MAX_NI];
    double *dM = c->dM;
    for (int32_t j = 0; j < ni; j++)
        for (int32_t i = 0; i < ni; i++) {
            double v = sc->M_ii[i + ni * j];
            for (int32_t s = 0; s < S; s++)
                v -= sc->m_si[s + (size_t)S * i] * sc->m_si[s + (size_t)S * j];
            Mres[i + ni * j] = v;
            dM[i + ni * j] = v - (lv->M0 ? lv->M0[i + ni * j] : 0);
        }
    if (d)
        memcpy(d->M_res, Mres, sizeof(double) * (size_t)(ni * ni));
    int st0 = cl_detect(c, e);
    if (st0)
        return st0;
    for (int32_t l = 0; l < L; l++) {
        const double *P = lv->Psi + (size_t)ni * l;
        double Ml = 0;
        for (int32_t j = 0; j < ni; j++)
            for (int32_t i = 0; i < ni; i++)
                Ml += P[i] * dM[i + ni * j] * P[j];
        c->opM[l] = 1 + Ml;
        /* rigid modes and cluster members: their subspace is tested as a
         * whole below (a per-mode test would depend on the basis) */
        int sub = c->rigid[l] || (c->cl_of && c->cl_of[l] >= 0);
        if (!sub && !(c->opM[l] > 0))
            return gm_err_set(e, GMSS_E_ARG, "bound: LV mode %d (%.6g Hz): "
                              "1 + M_l = %.17g <= 0 (M_l = Psi^T (M_res - "
                              "M0) Psi; M0 larger than the mass the "
                              "spacecraft puts on this mode?)", l + 1,
                              lv->Omega[l] / TWO_PI, c->opM[l]);
        double r = sqrt(fmax(c->opM[l], 0));
        c->omega1[l] = c->rigid[l] ? 0 : lv->Omega[l] / r;
        c->xi1[l] = lv->xi[l] / r;
        /* 1 + M_l -> 0+ drives xi1 = xi_l / sqrt(1 + M_l) [R-14] past
         * critical: the 2-DOF idealisation of §5 has no underdamped LV
         * mode left (doc/bad-inputs.md, numerical robustness) */
        if (!sub && !(c->xi1[l] < 1))
            return gm_err_set(e, GMSS_E_ARG, "bound: LV mode %d (%.6g Hz): "
                              "corrected damping xi1 = xi_l/sqrt(1 + M_l) = "
                              "%.6g >= 1 (1 + M_l = %.6g): M0 nearly cancels "
                              "the spacecraft's residual mass on this mode",
                              l + 1, lv->Omega[l] / TWO_PI, c->xi1[l],
                              c->opM[l]);
        for (int32_t s = 0; s < S; s++) {
            double v = g_sl(c, s, l);
            c->msl[s + (size_t)S * l] = v * v; /* (Psi^T m_is)^2 */
        }
    }
    if (nrig > 0) {
        int32_t *rl = malloc((size_t)nrig * sizeof *rl), n = 0;
        if (!rl)
            return gm_err_set(e, GMSS_E_NOMEM, "bound: out of memory");
        for (int32_t l = 0; l < L; l++)
            if (c->rigid[l])
                rl[n++] = l;
        st0 = block_check(c, nrig, rl, "the rigid-body subspace", e);
        free(rl);
        if (st0)
            return st0;
    }
    for (int32_t k = 0; k < c->ncl; k++)
        if ((st0 = block_check(c, c->cl_n[k], c->cl_mem + c->cl_start[k],
                               "a degenerate cluster", e)))
            return st0;

    /* damping of the v0 spectra */
    double xv = o->xi_v0;
    if (xv < 0) {
        xv = sc->xi[0];
        for (int32_t s = 1; s < S; s++)
            if (sc->xi[s] != xv)
                return gm_err_set(e, GMSS_E_ARG, "bound: spacecraft damping "
                                  "differs between modes (mode 1 %.6g, mode "
                                  "%d %.6g): give xi_v0 for the v0 spectra",
                                  xv, s + 1, sc->xi[s]);
    } else if (!(xv < 1) || !isfinite(xv)) {
        return gm_err_set(e, GMSS_E_ARG, "bound: xi_v0 = %.17g outside "
                          "[0, 1)", xv);
    }
    c->xv = xv;
    if (d)
        d->xi_v0 = xv;

    if (o->v0_rule == GM_V0_GIVEN)
        for (int32_t l = 0; l < L; l++)
            if (!c->rigid[l] &&
                !(o->w1v0_given[l] >= 0 && isfinite(o->w1v0_given[l])))
                return gm_err_set(e, GMSS_E_ARG, "bound: LV mode %d: given "
                                  "omega1 v0l = %.17g must be finite and >= "
                                  "0", l + 1, o->w1v0_given[l]);
    if (o->v0_rule == GM_V0_GIVEN && c->ncl > 0)
        gm_logf(&o->log, GMSS_LOG_WARNING, "bound: v0 given per LV mode "
                "(interface-history fallback) inside %d degenerate "
                "cluster(s): their term uses sqrt(sum_l u_l^2 (omega1 "
                "v0l)^2), which depends on the basis the modes were "
                "delivered in", c->ncl);
    /* v0l per elastic LV mode (cluster members: their delivered-basis
     * values, for the diagnostics only); spectra D_l at every spacecraft
     * frequency for srs-coupled (elastic l outside clusters) */
    double *Apk = d ? d->A_peak : NULL, *fpk = d ? d->f_peak_hz : NULL;
    first_err fe = {-1, {0, {0}}};
    int32_t nunder = 0;
#ifdef _OPENMP
#pragma omp parallel num_threads(c->nth) reduction(+ : nunder)
#endif
    {
        double *buf = malloc((size_t)lv->nt * sizeof *buf);
        double *out = malloc((size_t)S * sizeof *out);
        gm_err le;
        gm_err_clear(&le);
        if (!buf || !out)
            gm_err_set(&le, GMSS_E_NOMEM, "bound: out of memory (spectra)");
        if (le.status)
            first_err_note(&fe, -1, &le);
#ifdef _OPENMP
#pragma omp for schedule(dynamic)
#endif
        for (int32_t l = 0; l < L; l++) {
            if (le.status || c->rigid[l])
                continue; /* rigid: no v0 (w1v0 = 0), one term below */
            lv_signal(lv, l, buf);
            int st = GMSS_OK;
            if (o->v0_rule == GM_V0_GIVEN) {
                c->w1v0[l] = o->w1v0_given[l]; /* [R-31] by the caller */
                if (Apk) { /* no spectrum peak on this route */
                    Apk[l] = 0;
                    fpk[l] = 0;
                }
            } else {
                double A = 0, f = lv->Omega[l] / TWO_PI;
                if (o->v0_rule == GM_V0_AT_OMEGA) /* no band search */
                    st = srs_points(buf, lv->nt, lv->dt, 1, &f, &xv,
                                    GM_SRS_PSEUDO, o->v0_pad_periods, &A,
                                    &nunder, &le);
                else
                    st = bound_v0_peak_pad(buf, lv->nt, lv->dt, lv->Omega[l],
                                           xv, o->v0_lo, o->v0_hi, o->v0_npts,
                                           GM_BOUND_V0_REFINE,
                                           o->v0_pad_periods, &A, &f, &nunder,
                                           &le);
                if (!st) {
                    c->w1v0[l] = BOUND_E * (c->xi1[l] + xv) * A; /* [R-29] */
                    if (Apk) {
                        Apk[l] = A;
                        fpk[l] = f;
                    }
                }
            }
            if (!st && any_srs && !(c->cl_of && c->cl_of[l] >= 0)) {
                st = srs_points(buf, lv->nt, lv->dt, S, c->f_s, sc->xi,
                                GM_SRS_RELDISP, 1.0, out, &nunder, &le);
                for (int32_t s = 0; !st && s < S; s++)
                    c->D[s + (size_t)S * l] = out[s];
            }
            if (st) {
                gm_err_prefix(&le, "bound: LV mode %d: ", l + 1);
                first_err_note(&fe, l, &le);
            }
        }
        free(buf);
        free(out);
    }
    if (fe.err.status) {
        if (e)
            *e = fe.err;
        return fe.err.status;
    }

    /* One term per subspace (method §5, Correction):
     *   job s < S            the rigid-body term of spacecraft mode s,
     *                        D(omega_s, xi_s) of sum_{rigid l} g_sl Qdd_l(t)
     *                        = m_si^T Rdd_i,rigid(t);
     *   next ncl * S jobs    cluster k's mode in the direction of s;
     *   next ncl * ni jobs   cluster k's [J-41] term of interface
     *                        component i. */
    int32_t *rl = calloc((size_t)(nrig > 0 ? nrig : 1), sizeof *rl);
    if (!rl)
        return gm_err_set(e, GMSS_E_NOMEM, "bound: out of memory");
    for (int32_t l = 0, n = 0; l < L; l++)
        if (c->rigid[l])
            rl[n++] = l;
    int64_t nj = (int64_t)S * (nrig > 0) + (int64_t)c->ncl * (S + ni);
#ifdef _OPENMP
#pragma omp parallel num_threads(c->nth) reduction(+ : nunder)
#endif
    {
        double *buf = malloc((size_t)lv->nt * sizeof *buf);
        double *u = malloc((size_t)L * sizeof *u);
        gm_err le;
        gm_err_clear(&le);
        if (!buf || !u) {
            gm_err_set(&le, GMSS_E_NOMEM, "bound: out of memory (spectra)");
            first_err_note(&fe, -1, &le);
        }
#ifdef _OPENMP
#pragma omp for schedule(dynamic)
#endif
        for (int64_t j = 0; j < nj; j++) {
            if (le.status)
                continue;
            int st = GMSS_OK;
            int64_t q = j - (nrig > 0 ? S : 0);
            if (q < 0) { /* the rigid-body term of s = j */
                int32_t s = (int32_t)j;
                for (int32_t r = 0; r < nrig; r++)
                    u[r] = g_sl(c, s, rl[r]);
                lv_combo(lv, nrig, rl, u, buf);
                st = srs_points(buf, lv->nt, lv->dt, 1, &c->f_s[s],
                                &sc->xi[s], GM_SRS_RELDISP, 1.0, &c->Qrig[s],
                                &nunder, &le);
                if (st)
                    gm_err_prefix(&le, "bound: rigid-body term of spacecraft "
                                  "mode %d: ", s + 1);
            } else if (q < (int64_t)c->ncl * S) { /* cluster k, mode s */
                int32_t k = (int32_t)(q / S), s = (int32_t)(q % S);
                const int32_t *mem = c->cl_mem + c->cl_start[k];
                double m = cl_dir(c, k, s, u);
                size_t ks = (size_t)k * S + s;
                for (int32_t a = 0; a < c->cl_n[k]; a++)
                    c->msl[s + (size_t)S * mem[a]] = a ? 0 : m;
                if (m > 0) {
                    st = eff_mode(c, k, u, buf, &c->cl_opM[ks], &c->cl_w1[ks],
                                  &c->cl_xi1[ks], &c->cl_w1v0[ks], &nunder,
                                  &le);
                    if (!st && any_srs) {
                        if (o->v0_rule == GM_V0_GIVEN) /* no history yet */
                            lv_combo(lv, c->cl_n[k], mem, u, buf);
                        st = srs_points(buf, lv->nt, lv->dt, 1, &c->f_s[s],
                                        &sc->xi[s], GM_SRS_RELDISP, 1.0,
                                        &c->D[s + (size_t)S * mem[0]],
                                        &nunder, &le);
                    }
                } else { /* s does not see the cluster: Q = 0; the
                            direction-free 1 + mean_l M_l for tuning */
                    double t = 0;
                    for (int32_t a = 0; a < c->cl_n[k]; a++)
                        t += c->opM[mem[a]];
                    t /= c->cl_n[k];
                    c->cl_opM[ks] = t;
                    c->cl_w1[ks] = c->cl_Om[k] / sqrt(t);
                    c->cl_xi1[ks] = c->cl_xi[k] / sqrt(t);
                    c->cl_w1v0[ks] = 0;
                }
                if (st)
                    gm_err_prefix(&le, "bound: spacecraft mode %d: ", s + 1);
            } else { /* cluster k, interface component i: [J-41] term */
                q -= (int64_t)c->ncl * S;
                int32_t k = (int32_t)(q / ni), i = (int32_t)(q % ni);
                const int32_t *mem = c->cl_mem + c->cl_start[k];
                double nw = 0, opM, w1, x1, wv = 0;
                for (int32_t a = 0; a < c->cl_n[k]; a++) {
                    u[a] = lv->Psi[i + (size_t)ni * mem[a]];
                    nw += u[a] * u[a];
                }
                nw = sqrt(nw);
                for (int32_t a = 0; nw > 0 && a < c->cl_n[k]; a++)
                    u[a] /= nw;
                if (nw > 0)
                    st = eff_mode(c, k, u, buf, &opM, &w1, &x1, &wv, &nunder,
                                  &le);
                c->cl_rdd[(size_t)k * ni + i] = nw * wv; /* [J-41] */
                if (st)
                    gm_err_prefix(&le, "bound: interface component %d: ",
                                  i + 1);
            }
            if (st)
                first_err_note(&fe, L + j, &le);
        }
        free(buf);
        free(u);
    }
    free(rl);
    if (fe.err.status) {
        if (e)
            *e = fe.err;
        return fe.err.status;
    }
    c->nunder = nunder;
    if (nunder)
        gm_logf(&o->log, GMSS_LOG_WARNING, "bound: %d spectrum points have "
                "fewer than %d samples per cycle (dt %.6g s): resample the "
                "LV histories", nunder, GM_SRS_MIN_PPC, lv->dt);
    return GMSS_OK;
}

/* D_l^alpha(omega_s) = D_l(omega_s/alpha)/alpha^2 for every elastic l and
 * every s into Da (S x L; rigid columns copied from c->D). */
static int spectra_tuned(const bctx *c, double alpha, double *Da, gm_err *e)
{
    int32_t L = c->L, S = c->S;
    first_err fe = {-1, {0, {0}}};
#ifdef _OPENMP
#pragma omp parallel num_threads(c->nth)
#endif
    {
        double *buf = malloc((size_t)c->lv->nt * sizeof *buf);
        double *fs = malloc((size_t)S * sizeof *fs);
        double *u = malloc((size_t)L * sizeof *u);
        gm_err le;
        gm_err_clear(&le);
        if (!buf || !fs || !u) {
            gm_err_set(&le, GMSS_E_NOMEM, "bound: out of memory (spectra)");
            first_err_note(&fe, -1, &le);
        }
#ifdef _OPENMP
#pragma omp for schedule(dynamic)
#endif
        for (int32_t l = 0; l < L; l++) {
            double *col = Da + (size_t)S * l;
            if (le.status)
                continue;
            if (c->rigid[l] || col_lumped(c, l)) { /* no D of its own */
                memset(col, 0, (size_t)S * sizeof *col);
                continue;
            }
            for (int32_t s = 0; s < S; s++)
                fs[s] = c->f_s[s] / alpha;
            int st = GMSS_OK;
            if (c->cl_of && c->cl_of[l] >= 0) /* head: per-s history */
                for (int32_t s = 0; s < S && !st; s++) {
                    term_signal(c, s, l, u, buf);
                    st = srs_points(buf, c->lv->nt, c->lv->dt, 1, &fs[s],
                                    &c->sc->xi[s], GM_SRS_RELDISP, 1.0,
                                    &col[s], NULL, &le);
                }
            else {
                lv_signal(c->lv, l, buf);
                st = srs_points(buf, c->lv->nt, c->lv->dt, S, fs, c->sc->xi,
                                GM_SRS_RELDISP, 1.0, col, NULL, &le);
            }
            if (st) {
                gm_err_prefix(&le, "bound: LV mode %d, alpha %.6g: ", l + 1,
                              alpha);
                first_err_note(&fe, l, &le);
                continue;
            }
            for (int32_t s = 0; s < S; s++)
                col[s] /= alpha * alpha;
        }
        free(buf);
        free(fs);
        free(u);
    }
    if (fe.err.status) {
        if (e)
            *e = fe.err;
        return fe.err.status;
    }
    return GMSS_OK;
}

/* ======================================================================
 * Pair matrices [R-23], [R-D], §5b, tuning §6
 * ====================================================================== */

/* Q_sl of one pair: elastic l with omega1 scaled by a, spectrum value Dl
 * (srs-coupled: D at the scaled frequency; rigid: D_l(omega_s)). */
static int pair_one(const bctx *c, gm_bound_form form, int32_t s, int32_t l,
                    double a, double Dl, double *Q, gm_err *e)
{
    double msl = c->msl[s + (size_t)c->S * l];
    if (c->rigid[l]) { /* [R-D], the rigid-body subspace as one term */
        *Q = l == c->rig0 ? c->Qrig[s] : 0;
        return GMSS_OK;
    }
    if (col_lumped(c, l)) { /* carried by its cluster's head */
        *Q = 0;
        return GMSS_OK;
    }
    double opM = par_opM(c, s, l);
    gm_pair_params p;
    p.M_l = opM - 1;
    p.m_sl = msl;
    p.mu = msl / opM;
    p.omega1 = a * par_w1(c, s, l);
    p.xi1 = par_xi1(c, s, l);
    p.omega2 = c->sc->omega[s];
    p.xi2 = c->sc->xi[s];
    p.R = p.omega1 / p.omega2;
    if (form == GM_BFORM_SRS_COUPLED)
        return pair_q_sl_srs_coupled(&p, Dl, Q, e); /* §5b */
    /* omega1 v0l held fixed under tuning (bound.h step 2) */
    return pair_q_sl(&p, par_w1v0(c, s, l) / p.omega1, (gm_pair_form)form,
                     Q, e);
}

/* Row s of Q for the paper form in one pair_peak_batch call (issue 20:
 * its vectorised blocks instead of one pair at a time), with pair_one's
 * arithmetic in pair_one's order, so the same bits.  w holds 6 L doubles
 * and L ints.  Returns 1, with Q's row unspecified, when any pair of the
 * row fails a check or the batch fails: the caller then runs pair_one on
 * the row, which gives the message. */
static int pairs_row_paper(const bctx *c, int32_t s, double alpha,
                           const int32_t *local_l, double *Q, double *w,
                           int32_t *idx)
{
    int32_t L = c->L, S = c->S, n = 0;
    double *R = w, *mu = w + L, *x1 = w + 2 * (size_t)L,
           *x2 = w + 3 * (size_t)L, *coef = w + 4 * (size_t)L,
           *pk = w + 5 * (size_t)L;
    double omega2 = c->sc->omega[s], xi2 = c->sc->xi[s];
    for (int32_t l = 0; l < L; l++) {
        size_t k = s + (size_t)S * l;
        if (c->rigid[l]) { /* [R-D], the rigid-body subspace as one term */
            Q[k] = l == c->rig0 ? c->Qrig[s] : 0;
            continue;
        }
        if (col_lumped(c, l)) {
            Q[k] = 0;
            continue;
        }
        double a = alpha;
        if (local_l && local_l[s] == l)
            a = c->sc->omega[s] / par_w1(c, s, l); /* R = 1 */
        double msl = c->msl[k], opM = par_opM(c, s, l);
        double M_l = opM - 1, omega1 = a * par_w1(c, s, l);
        double v0 = par_w1v0(c, s, l) / omega1;
        /* pair_q_sl's checks; anything else is pair_one's to report */
        if (!isfinite(msl) || msl < 0.0 || !isfinite(M_l) ||
            !(1.0 + M_l > 0.0) || !isfinite(omega2) || omega2 <= 0.0 ||
            !isfinite(v0) || v0 < 0.0)
            return 1;
        if (msl == 0.0) { /* mode s does not see mode l */
            Q[k] = 0.0;
            continue;
        }
        idx[n] = l;
        R[n] = omega1 / omega2;
        mu[n] = msl / opM;
        x1[n] = par_xi1(c, s, l);
        x2[n] = xi2;
        /* [R-23]: sqrt(m_sl)/(1 + M_l) (v0/w2) peak, pair_q_sl's order */
        coef[n] = sqrt(msl) / (1.0 + M_l) * (v0 / omega2);
        n++;
    }
    if (n > 0 && pair_peak_batch(GM_PAIR_PAPER, (size_t)n, R, mu, x1, x2, 1,
                                 pk, NULL) != GMSS_OK)
        return 1;
    for (int32_t j = 0; j < n; j++)
        Q[s + (size_t)S * idx[j]] = coef[j] * pk[j];
    return 0;
}

/* Q (S x L) for one form at global scale alpha; Da the srs-coupled spectra
 * at that alpha (NULL: c->D); local_l/Dloc the local tuning (NULL: none). */
static int pairs_fill(const bctx *c, gm_bound_form form, double alpha,
                      const double *Da, const int32_t *local_l,
                      const double *Dloc, double *Q, gm_err *e)
{
    int32_t L = c->L, S = c->S;
    const double *D = Da ? Da : c->D;
    first_err fe = {-1, {0, {0}}};
#ifdef _OPENMP
#pragma omp parallel num_threads(c->nth)
#endif
    {
        /* per-thread work rows of the batched paper form (NULL: one pair
         * at a time, as for the other forms) */
        double *w = form == GM_BFORM_PAPER
                        ? malloc(6 * (size_t)L * sizeof *w + 1)
                        : NULL;
        int32_t *idx = w ? malloc((size_t)L * sizeof *idx + 1) : NULL;
#ifdef _OPENMP
#pragma omp for schedule(dynamic, 4)
#endif
        for (int32_t s = 0; s < S; s++) {
            if (w && idx && !pairs_row_paper(c, s, alpha, local_l, Q, w, idx))
                continue;
            gm_err le;
            gm_err_clear(&le);
            for (int32_t l = 0; l < L; l++) {
                size_t k = s + (size_t)S * l;
                double a = alpha, Dl = c->rigid[l] ? c->D[k] : D[k];
                if (local_l && local_l[s] == l) {
                    a = c->sc->omega[s] / par_w1(c, s, l); /* R = 1 */
                    Dl = Dloc ? Dloc[s] : 0;
                }
                if (pair_one(c, form, s, l, a, Dl, &Q[k], &le)) {
                    gm_err_prefix(&le, "bound: pair (spacecraft mode %d, LV "
                                  "mode %d): ", s + 1, l + 1);
                    first_err_note(&fe, s, &le);
                    break;
                }
            }
        }
        free(w);
        free(idx);
    }
    if (fe.err.status) {
        if (e)
            *e = fe.err;
        return fe.err.status;
    }
    return GMSS_OK;
}

static double sumsq(size_t n, const double *v)
{
    double s = 0;
    for (size_t k = 0; k < n; k++)
        s += v[k] * v[k];
    return s;
}

/* Local tuning: the elastic l with R nearest 1 within tol, per s. */
static int local_pick(const bctx *c, gm_bound_form form, int32_t *local_l,
                      double *Dloc, gm_err *e)
{
    int32_t L = c->L, S = c->S;
    for (int32_t s = 0; s < S; s++) {
        local_l[s] = -1;
        double best = INFINITY;
        for (int32_t l = 0; l < L; l++) {
            if (c->rigid[l] || col_lumped(c, l))
                continue;
            double R = par_w1(c, s, l) / c->sc->omega[s];
            if (fabs(R - 1) <= c->o->local_tol && fabs(log(R)) < best) {
                best = fabs(log(R));
                local_l[s] = l;
            }
        }
    }
    if (form != GM_BFORM_SRS_COUPLED)
        return GMSS_OK;
    /* D_l^a(omega_s) with a = omega_s/omega1: D_l(omega1)/a^2 */
    first_err fe = {-1, {0, {0}}};
#ifdef _OPENMP
#pragma omp parallel num_threads(c->nth)
#endif
    {
        double *buf = malloc((size_t)c->lv->nt * sizeof *buf);
        double *u = malloc((size_t)L * sizeof *u);
        gm_err le;
        gm_err_clear(&le);
        if (!buf || !u) {
            gm_err_set(&le, GMSS_E_NOMEM, "bound: out of memory");
            first_err_note(&fe, -1, &le);
        }
#ifdef _OPENMP
#pragma omp for schedule(dynamic)
#endif
        for (int32_t s = 0; s < S; s++) {
            int32_t l = local_l[s];
            Dloc[s] = 0;
            if (l < 0 || le.status)
                continue;
            term_signal(c, s, l, u, buf);
            double w1 = par_w1(c, s, l);
            double f = w1 / TWO_PI, a = c->sc->omega[s] / w1;
            if (srs_points(buf, c->lv->nt, c->lv->dt, 1, &f, &c->sc->xi[s],
                           GM_SRS_RELDISP, 1.0, &Dloc[s], NULL, &le)) {
                first_err_note(&fe, s, &le);
                continue;
            }
            Dloc[s] /= a * a;
        }
        free(buf);
        free(u);
    }
    if (fe.err.status) {
        if (e)
            *e = fe.err;
        return fe.err.status;
    }
    return GMSS_OK;
}

/* The pair matrix of one case (form x tuning) into cd. */
static int case_pairs(const bctx *c, gm_bound_case_diag *cd, gm_err *e)
{
    int32_t L = c->L, S = c->S;
    size_t SL = (size_t)S * (size_t)L;
    gm_bound_form form = cd->cs.form;
    int st = GMSS_OK;
    cd->alpha = 1.0;
    cd->Q_sl = gm_calloc_array(SL, sizeof *cd->Q_sl);
    if (!cd->Q_sl)
        return gm_err_set(e, GMSS_E_NOMEM, "bound: out of memory");
    if (cd->cs.tune == GM_TUNE_NONE)
        return pairs_fill(c, form, 1.0, NULL, NULL, NULL, cd->Q_sl, e);
    if (cd->cs.tune == GM_TUNE_LOCAL) {
        double *Dloc = calloc((size_t)S, sizeof *Dloc);
        cd->local_l = calloc((size_t)S, sizeof *cd->local_l);
        if (!Dloc || !cd->local_l)
            st = gm_err_set(e, GMSS_E_NOMEM, "bound: out of memory");
        if (!st)
            st = local_pick(c, form, cd->local_l, Dloc, e);
        if (!st)
            st = pairs_fill(c, form, 1.0, NULL, cd->local_l, Dloc, cd->Q_sl,
                            e);
        free(Dloc);
        return st;
    }
    /* global: stream over alpha keeping only the best matrix */
    int32_t n;
    if ((st = tune_steps(c->o, &n, e)))
        return st;
    cd->curve_alpha = calloc((size_t)n, sizeof *cd->curve_alpha);
    cd->curve_qbar = calloc((size_t)n, sizeof *cd->curve_qbar);
    double *Qt = gm_calloc_array(SL, sizeof *Qt);
    double *Da = form == GM_BFORM_SRS_COUPLED
                     ? gm_calloc_array(SL, sizeof *Da) : NULL;
    if (!cd->curve_alpha || !cd->curve_qbar || !Qt ||
        (form == GM_BFORM_SRS_COUPLED && !Da)) {
        free(Qt);
        free(Da);
        return gm_err_set(e, GMSS_E_NOMEM, "bound: out of memory (tuning)");
    }
    cd->ncurve = n;
    double best = -1;
    for (int32_t k = 0; k < n && !st; k++) {
        double alpha = c->o->tune_lo + k * c->o->tune_step;
        if (Da)
            st = spectra_tuned(c, alpha, Da, e);
        if (!st)
            st = pairs_fill(c, form, alpha, Da, NULL, NULL, Qt, e);
        if (st)
            break;
        double qb = sqrt(sumsq(SL, Qt));
        char what[48];
        snprintf(what, sizeof what, "tuning, case %d of %d", c->case_k + 1,
                 c->ncase);
        st = bound_progress(c, what, bound_case_fraction(c, (k + 1.0) / n),
                            e);
        if (st)
            break;
        cd->curve_alpha[k] = alpha;
        cd->curve_qbar[k] = qb;
        if (qb > best) { /* keep it: swap current and best */
            best = qb;
            cd->alpha = alpha;
            double *t = cd->Q_sl;
            cd->Q_sl = Qt;
            Qt = t;
        }
    }
    free(Qt);
    free(Da);
    return st;
}

/* ======================================================================
 * Combination over LV modes §7, dominant pairs §10
 * ====================================================================== */

static int case_combine(const bctx *c, gm_bound_case_diag *cd, gm_err *e)
{
    int32_t L = c->L, S = c->S;
    cd->Q_s = calloc((size_t)S, sizeof *cd->Q_s);
    cd->dom_l = calloc((size_t)S * GM_BOUND_NDOM, sizeof *cd->dom_l);
    cd->dom_frac = calloc((size_t)S * GM_BOUND_NDOM, sizeof *cd->dom_frac);
    double *row = calloc((size_t)L, sizeof *row);
    double *wt = calloc((size_t)L, sizeof *wt);
    int st = GMSS_OK;
    if (!cd->Q_s || !cd->dom_l || !cd->dom_frac || !row || !wt)
        st = gm_err_set(e, GMSS_E_NOMEM, "bound: out of memory");
    for (int32_t s = 0; s < S && !st; s++) {
        for (int32_t l = 0; l < L; l++)
            row[l] = cd->Q_sl[s + (size_t)S * l];
        if (cd->cs.lv_rule == GM_COMB_WEIGHTED)
            for (int32_t l = 0; l < L && !st; l++) {
                double fl = 0;
                if (!c->rigid[l]) { /* rigid: f_l = 0 (one term) */
                    double a = cd->alpha, w1 = par_w1(c, s, l);
                    if (cd->local_l && cd->local_l[s] == l)
                        a = c->sc->omega[s] / w1;
                    fl = a * w1 / TWO_PI;
                }
                st = bound_weight_eval(&c->o->w_lv, c->f_s[s], fl, &wt[l], e);
                if (st)
                    gm_err_prefix(e, "bound: LV weighting, spacecraft mode "
                                  "%d, LV mode %d: ", s + 1, l + 1);
            }
        if (st)
            break;
        cd->Q_s[s] = bound_combine(cd->cs.lv_rule, (size_t)L, row, 1, wt,
                                   c->rigid);
        /* dominant pairs by share of sum_l Q_sl^2 */
        double tot = sumsq((size_t)L, row);
        for (int k = 0; k < GM_BOUND_NDOM; k++) {
            int32_t jb = -1;
            for (int32_t l = 0; l < L; l++) {
                int used = 0;
                for (int q = 0; q < k; q++)
                    used |= cd->dom_l[s * GM_BOUND_NDOM + q] == l;
                if (!used && row[l] != 0 &&
                    (jb < 0 || fabs(row[l]) > fabs(row[jb])))
                    jb = l;
            }
            cd->dom_l[s * GM_BOUND_NDOM + k] = jb;
            cd->dom_frac[s * GM_BOUND_NDOM + k] =
                jb >= 0 && tot > 0 ? row[jb] * row[jb] / tot : 0;
        }
    }
    free(row);
    free(wt);
    return st;
}

/* ======================================================================
 * Responses §8
 * ====================================================================== */

/* Per-mode multipliers for the combination over s: q[s] = W_s Q_s for
 * WEIGHTED (then RSS), Q_s otherwise; *abs_rule set for ABS. */
static int sc_multipliers(const bctx *c, const gm_bound_case_diag *cd,
                          double *q, int *abs_rule, gm_err *e)
{
    *abs_rule = cd->cs.sc_rule == GM_COMB_ABS;
    for (int32_t s = 0; s < c->S; s++) {
        double W = 1;
        if (cd->cs.sc_rule == GM_COMB_WEIGHTED) {
            int st = bound_weight_eval(&c->o->w_sc, c->f_s[s], 0, &W, e);
            if (st)
                return gm_err_prefix(e, "bound: spacecraft weighting, mode "
                                     "%d: ", s + 1);
        }
        q[s] = W * cd->Q_s[s];
    }
    return GMSS_OK;
}

/* ||r_i Rdd_i||_i, ABS or RSS. */
static double trunc_term(int32_t ni, const double *r, size_t inc,
                         const double *Rdd, int abs_rule)
{
    double s = 0;
    for (int32_t i = 0; i < ni; i++) {
        double v = r[i * inc] * Rdd[i];
        s += abs_rule ? fabs(v) : v * v;
    }
    return abs_rule ? s : sqrt(s);
}

static int copy_points(gm_gridres *g, int32_t quantity, int32_t np,
                       const gm_point *pts, gm_err *e)
{
    g->quantity = quantity;
    g->npoint = np;
    g->point = gm_calloc_array((size_t)np, sizeof *g->point);
    g->value = gm_calloc_array((size_t)np * 6, sizeof *g->value);
    if (!g->point || !g->value)
        return gm_err_set(e, GMSS_E_NOMEM, "bound: out of memory (grids)");
    memcpy(g->point, pts, (size_t)np * sizeof *pts);
    return GMSS_OK;
}

/* Response checks and the selected points (idx into modes->point). */
static int check_responses(const bctx *c, int32_t *np_out, int32_t **pidx,
                           gm_err *e)
{
    const gm_bound_sc *sc = c->sc;
    const gm_bound_opts *o = c->o;
    const gm_modeset *m = sc->modes;
    *np_out = 0;
    *pidx = NULL;
    if ((o->want_members || o->want_grids) && m && m->nmode != c->S)
        return gm_err_set(e, GMSS_E_ARG, "bound: spacecraft modeset has %d "
                          "modes, the bound %d", m->nmode, c->S);
    if (o->want_members) {
        if (!m || m->nelemres < 1)
            return gm_err_set(e, GMSS_E_ARG, "bound: member bounds asked "
                              "but the spacecraft modes carry no element "
                              "results");
        for (int32_t b = 0; b < m->nelemres; b++) {
            const gm_elemres *r = &m->elemres[b];
            int strm = er_streamed(r) && sc->elem_src &&
                       sc->elem_src->rows;
            if (r->nmode != c->S || (er_streamed(r) && !strm) ||
                r->nitem < 0 ||
                r->ncomp < 1)
                return gm_err_set(e, GMSS_E_ARG, "bound: element results "
                                  "%s %s: forces for %d modes, spacecraft "
                                  "mode %d has no member forces", r->table,
                                  r->etype, r->nmode,
                                  (r->nmode < c->S ? r->nmode : 0) + 1);
            /* a streamed block is checked a row block at a time as it
               is read (elem_bounds) */
            size_t nrow = strm ? 0 : (size_t)r->nitem * (size_t)r->ncomp;
            for (int32_t s = 0; s < c->S; s++)
                for (size_t k = 0; k < nrow; k++)
                    if (!isfinite(er_val(r, (size_t)s, nrow, k)) &&
                        !bound_comp_nonlinear(r->comp[k % r->ncomp]))
                        return gm_err_set(e, GMSS_E_ARG, "bound: element "
                                          "results %s %s: spacecraft mode "
                                          "%d has no member force for "
                                          "element %d component %s (NaN)",
                                          r->table, r->etype, s + 1,
                                          r->eid[k / r->ncomp],
                                          r->comp[k % r->ncomp]);
        }
    }
    if (o->want_grids) {
        if (!m || !gm_modeset_has_shapes(m) || m->npoint < 1)
            return gm_err_set(e, GMSS_E_ARG, "bound: grid bounds asked but "
                              "the spacecraft modes carry no shapes");
        int32_t np = o->grid_ids ? o->ngrid_ids : m->npoint;
        if (np < 1)
            return gm_err_set(e, GMSS_E_ARG, "bound: empty grid list");
        int32_t *ix = calloc((size_t)np, sizeof *ix);
        if (!ix)
            return gm_err_set(e, GMSS_E_NOMEM, "bound: out of memory");
        for (int32_t p = 0; p < np; p++) {
            ix[p] = o->grid_ids ? gm_modeset_point_index(m, o->grid_ids[p])
                                : p;
            if (ix[p] < 0) {
                free(ix);
                return gm_err_set(e, GMSS_E_ARG, "bound: grid %d is not in "
                                  "the spacecraft mode shapes (%d points, "
                                  "ids %d .. %d)", o->grid_ids[p],
                                  m->npoint, m->point[0].id,
                                  m->point[m->npoint - 1].id);
            }
        }
        size_t n6 = (size_t)m->nmode * (size_t)m->npoint * 6;
        size_t bad = gm_shape_nonfinite(m);
        if (bad < n6) {
            free(ix);
            return gm_err_set(e, GMSS_E_ARG, "bound: spacecraft mode %zu: "
                              "shape not finite at point %d", bad / ((size_t)
                              m->npoint * 6) + 1, m->point[(bad / 6) %
                              (size_t)m->npoint].id);
        }
        *np_out = np;
        *pidx = ix;
    }
    return GMSS_OK;
}

/* Grid bounds of every case into sets[c]. */
static int grid_bounds(const bctx *c, int32_t ncase, gm_bound_case_diag *cd,
                       const double *qm, const int *absr,
                       const double *const *rho,
                       const double (*Rdd)[GM_PAIR_MAX_NI],
                       const double (*Rif)[GM_PAIR_MAX_NI], int32_t np,
                       const int32_t *pidx, gm_resultset *sets, gm_err *e)
{
    const gm_modeset *m = c->sc->modes;
    int32_t S = c->S, ni = c->ni;
    size_t NP = (size_t)m->npoint;
    int trunc = c->o->truncation && c->sc->phi_R_pt;
    int trunc_d = c->o->truncation && c->sc->dtm_static;
    /* truncation residual G[p][k][i] = phi_R - sum_s phi_s m_si [J-40] */
    double *G = NULL;
    /* displacement residual H[p][k][i] = DTM_static - sum_s phi_s m_si /
       omega_s^2 (issue 16; the displacement form of the member-load term
       of method §8) */
    double *H = NULL;
    gm_point *pts = calloc((size_t)np, sizeof *pts);
    /* CQC / DSC: the per-mode terms of one DOF (displacement, acceleration) */
    double *xd = malloc(2 * (size_t)S * sizeof *xd), *xa = xd + S;
    if (!pts || !xd) {
        free(pts);
        free(xd);
        return gm_err_set(e, GMSS_E_NOMEM, "bound: out of memory");
    }
    for (int32_t p = 0; p < np; p++)
        pts[p] = m->point[pidx[p]];
    if (trunc_d) {
        H = calloc((size_t)np * 6 * ni, sizeof *H);
        if (!H) {
            free(pts);
            free(xd);
            return gm_err_set(e, GMSS_E_NOMEM, "bound: out of memory");
        }
        for (int32_t p = 0; p < np; p++)
            for (int k = 0; k < 6; k++)
                for (int32_t i = 0; i < ni; i++) {
                    size_t pk = (size_t)pidx[p] * 6 + k;
                    double v = c->sc->dtm_static[pk * ni + i];
                    for (int32_t s = 0; s < S; s++)
                        v -= gm_shape_at(m, s * NP * 6 + pk) *
                             c->sc->m_si[s + (size_t)S * i] /
                             (c->sc->omega[s] * c->sc->omega[s]);
                    H[((size_t)p * 6 + k) * ni + i] = v;
                }
    }
    if (trunc) {
        G = calloc((size_t)np * 6 * ni, sizeof *G);
        if (!G) {
            free(pts);
            free(xd);
            free(H);
            return gm_err_set(e, GMSS_E_NOMEM, "bound: out of memory");
        }
        for (int32_t p = 0; p < np; p++)
            for (int k = 0; k < 6; k++)
                for (int32_t i = 0; i < ni; i++) {
                    size_t pk = (size_t)pidx[p] * 6 + k;
                    double v = c->sc->phi_R_pt[pk * ni + i];
                    for (int32_t s = 0; s < S; s++)
                        v -= gm_shape_at(m, s * NP * 6 + pk) *
                             c->sc->m_si[s + (size_t)S * i];
                    G[((size_t)p * 6 + k) * ni + i] = v;
                }
    }
    int st = GMSS_OK;
    for (int32_t cc = 0; cc < ncase && !st; cc++) {
        /* add both first: adding reallocates the set's gridres array */
        if (!gm_resultset_add_gridres(&sets[cc], e) ||
            !gm_resultset_add_gridres(&sets[cc], e)) {
            st = GMSS_E_NOMEM;
            break;
        }
        gm_gridres *gd = &sets[cc].gridres[sets[cc].ngridres - 2];
        gm_gridres *ga = &sets[cc].gridres[sets[cc].ngridres - 1];
        if ((st = copy_points(gd, GM_QTY_DISPLACEMENT, np, pts, e)) ||
            (st = copy_points(ga, GM_QTY_ACCELERATION, np, pts, e)))
            break;
        const double *q = qm + (size_t)S * cc;
        double amax = 0, tmax = 0, dmax = 0, hmax = 0;
        for (int32_t p = 0; p < np; p++)
            for (int k = 0; k < 6; k++) {
                size_t pk = (size_t)pidx[p] * 6 + k;
                double sd = 0, sa = 0;
                int oset = 0; /* some mode moves it: not an interface DOF */
                for (int32_t s = 0; s < S; s++) {
                    double ph = gm_shape_at(m, s * NP * 6 + pk);
                    oset |= ph != 0;
                    ph *= q[s];
                    double w2 = c->sc->omega[s] * c->sc->omega[s];
                    if (rho[cc]) {
                        xd[s] = ph;
                        xa[s] = w2 * ph;
                    } else if (absr[cc]) {
                        sd += fabs(ph);
                        sa += fabs(w2 * ph);
                    } else {
                        sd += ph * ph;
                        sa += w2 * w2 * ph * ph;
                    }
                }
                if (rho[cc]) {
                    sd = bound_combine_corr((size_t)S, xd, rho[cc]);
                    sa = bound_combine_corr((size_t)S, xa, rho[cc]);
                } else if (!absr[cc]) {
                    sd = sqrt(sd);
                    sa = sqrt(sa);
                }
                double t = 0;
                if (trunc) /* Rif at interface DOFs: Rdd_i itself, not the
                              dynamic residual's (bound_case_rdd) */
                    t = trunc_term(ni, G + ((size_t)p * 6 + k) * ni, 1,
                                   oset ? Rdd[cc] : Rif[cc], absr[cc]);
                double h = 0;
                if (trunc_d)
                    h = trunc_term(ni, H + ((size_t)p * 6 + k) * ni, 1,
                                   Rdd[cc], absr[cc]);
                gd->value[(size_t)p * 6 + k] = sd + h;
                ga->value[(size_t)p * 6 + k] = sa + t;
                amax = fmax(amax, sa + t);
                dmax = fmax(dmax, sd + h);
                hmax = fmax(hmax, h);
                if (oset) /* at interface DOFs the term is Rdd_i itself */
                    tmax = fmax(tmax, t);
            }
        cd[cc].trunc_acc_max = tmax;
        cd[cc].trunc_acc_rel = amax > 0 ? tmax / amax : 0;
        cd[cc].trunc_disp_max = hmax;
        cd[cc].trunc_disp_rel = dmax > 0 ? hmax / dmax : 0;
    }
    free(G);
    free(H);
    free(pts);
    free(xd);
    return st;
}

/* Element bounds of one elemres block for every case. */
static int elem_bounds(const bctx *c, int32_t b, int32_t ncase,
                       gm_bound_case_diag *cd, const double *qm,
                       const int *absr, const double *const *rho,
                       const double (*Rdd)[GM_PAIR_MAX_NI],
                       gm_resultset *sets, gm_err *e)
{
    const gm_elemres *r = &c->sc->modes->elemres[b];
    int32_t S = c->S, ni = c->ni, nc = r->ncomp;
    size_t nrow = (size_t)r->nitem * (size_t)nc;
    const double *ltm = c->o->truncation && c->sc->ltm_static
                            ? c->sc->ltm_static[b] : NULL;
    int st = GMSS_OK;
    char *cls = calloc((size_t)nc, 1);
    double *Gm = NULL; /* S x ni: m_si / omega_s^2 */
    gm_elemres **outs = calloc((size_t)ncase, sizeof *outs);
    if (!cls || !outs) {
        st = gm_err_set(e, GMSS_E_NOMEM, "bound: out of memory");
        goto out;
    }
    for (int32_t k = 0; k < nc; k++)
        cls[k] = (char)bound_comp_nonlinear(r->comp[k]);
    if (ltm && nrow > 0) {
        /* Rl = LTM_static - F diag(1/omega^2) m_si  [J-43], a row block
         * at a time in the loop below (no nrow x ni copy: the element
         * forces are the memory, see doc/bounds.md) */
        Gm = gm_calloc_array((size_t)S * (size_t)ni, sizeof *Gm);
        if (!Gm) {
            st = gm_err_set(e, GMSS_E_NOMEM, "bound: truncation data for "
                            "%s %s (%zu rows)", r->table, r->etype, nrow);
            goto out;
        }
        for (int32_t i = 0; i < ni; i++)
            for (int32_t s = 0; s < S; s++)
                Gm[s + (size_t)S * i] = c->sc->m_si[s + (size_t)S * i] /
                                        (c->sc->omega[s] * c->sc->omega[s]);
    }
    for (int32_t cc = 0; cc < ncase; cc++) {
        gm_elemres *o = gm_resultset_add_elemres(&sets[cc], e);
        if (!o) {
            st = GMSS_E_NOMEM;
            goto out;
        }
        outs[cc] = o;
        memcpy(o->table, r->table, sizeof o->table);
        memcpy(o->etype, r->etype, sizeof o->etype);
        o->etype_code = r->etype_code;
        o->kind = r->kind;
        o->ncomp = nc;
        o->nitem = r->nitem;
        o->nmode = 1;
        o->comp = gm_calloc_array((size_t)nc, sizeof *o->comp);
        o->eid = gm_calloc_array((size_t)(r->nitem ? r->nitem : 1),
                                 sizeof *o->eid);
        o->sub = gm_calloc_array((size_t)(r->nitem ? r->nitem : 1),
                                 sizeof *o->sub);
        o->value = gm_calloc_array(nrow ? nrow : 1, sizeof *o->value);
        if (!o->comp || !o->eid || !o->sub || !o->value) {
            st = gm_err_set(e, GMSS_E_NOMEM, "bound: out of memory (%zu "
                            "element rows)", nrow);
            goto out;
        }
        memcpy(o->comp, r->comp, (size_t)nc * sizeof *o->comp);
        if (r->nitem) {
            memcpy(o->eid, r->eid, (size_t)r->nitem * sizeof *o->eid);
            if (r->sub)
                memcpy(o->sub, r->sub, (size_t)r->nitem * sizeof *o->sub);
        }
    }
    double *tmax = calloc((size_t)ncase, sizeof *tmax);
    double *vmax = calloc((size_t)ncase, sizeof *vmax);
    if (!tmax || !vmax) {
        free(tmax);
        free(vmax);
        st = gm_err_set(e, GMSS_E_NOMEM, "bound: out of memory");
        goto out;
    }
    size_t nblk = (nrow + BOUND_ROW_BLOCK - 1) / BOUND_ROW_BLOCK;
    int nomem = 0;
    /* streamed forces (issue 20): each thread reads its block's rows of
       every mode into Fb ([S][n] floats, as value32 would hold them) */
    const gm_elem_source *src = er_streamed(r) ? c->sc->elem_src : NULL;
    int srcfail = 0;
    gm_err srcerr;
    gm_err_clear(&srcerr);
#ifdef _OPENMP
#pragma omp parallel num_threads(c->nth)
#endif
    {
        double *acc = malloc((size_t)ncase * BOUND_ROW_BLOCK * sizeof *acc);
        double *tl = calloc((size_t)ncase * 2, sizeof *tl);
        double *xr = malloc((size_t)S * sizeof *xr); /* CQC / DSC terms */
        double *Rl = Gm ? malloc((size_t)BOUND_ROW_BLOCK * (size_t)ni *
                                 sizeof *Rl)
                        : NULL;
        float *Fb = src ? gm_calloc_array((size_t)S * BOUND_ROW_BLOCK,
                                          sizeof *Fb)
                        : NULL;
        if (!acc || !tl || !xr || (Gm && !Rl) || (src && !Fb)) {
#ifdef _OPENMP
#pragma omp atomic write
#endif
            nomem = 1;
        }
#ifdef _OPENMP
#pragma omp for schedule(dynamic)
#endif
        for (size_t bk = 0; bk < nblk; bk++) {
            if (!acc || !tl || !xr || (Gm && !Rl) || (src && !Fb))
                continue;
            int failed;
#ifdef _OPENMP
#pragma omp atomic read
#endif
            failed = srcfail;
            if (failed)
                continue;
            size_t r0 = bk * BOUND_ROW_BLOCK;
            size_t n = nrow - r0 < BOUND_ROW_BLOCK ? nrow - r0
                                                   : BOUND_ROW_BLOCK;
            if (src) {
                gm_err te;
                gm_err_clear(&te);
                int rs = src->rows(src->ctx, b, r0, n, Fb, &te);
                /* the held route's check (check_responses), per block */
                for (int32_t s = 0; !rs && s < S; s++)
                    for (size_t k = 0; !rs && k < n; k++)
                        if (!isfinite(Fb[(size_t)s * n + k]) &&
                            !bound_comp_nonlinear(r->comp[(r0 + k) % (size_t)nc]))
                            rs = gm_err_set(&te, GMSS_E_ARG, "bound: element "
                                            "results %s %s: spacecraft mode "
                                            "%d has no member force for "
                                            "element %d component %s (NaN)",
                                            r->table, r->etype, s + 1,
                                            r->eid[(r0 + k) / (size_t)nc],
                                            r->comp[(r0 + k) % (size_t)nc]);
                if (rs) {
#ifdef _OPENMP
#pragma omp critical(gm_bound_srcerr)
#endif
                    {
                        if (!srcerr.status) { /* the first error */
                            srcerr = te;
                            if (!srcerr.status)
                                srcerr.status = rs;
                        }
#ifdef _OPENMP
#pragma omp atomic write
#endif
                        srcfail = 1;
                    }
                    continue;
                }
            }
            memset(acc, 0, (size_t)ncase * BOUND_ROW_BLOCK * sizeof *acc);
            if (Rl) { /* this block's rows of Rl, n x ni (ld n) [J-43] */
                for (int32_t i = 0; i < ni; i++)
                    memcpy(Rl + n * (size_t)i, ltm + r0 + nrow * (size_t)i,
                           n * sizeof *Rl);
                for (int32_t s = 0; s < S; s++)
                    for (int32_t i = 0; i < ni; i++) {
                        double g = Gm[s + (size_t)S * i];
                        double *R = Rl + n * (size_t)i;
                        if (r->value) {
                            const double *F = r->value + (size_t)s * nrow + r0;
                            for (size_t k = 0; k < n; k++)
                                R[k] -= F[k] * g;
                        } else {
                            const float *F = Fb ? Fb + (size_t)s * n
                                                : r->value32 +
                                                      (size_t)s * nrow + r0;
                            double f = r->scale32 ? r->scale32[s] : 1.0;
                            for (size_t k = 0; k < n; k++)
                                R[k] -= ((double)F[k] * f) * g;
                        }
                    }
            }
            for (int32_t s = 0; s < S; s++) {
                if (!r->value) { /* float forces times the mode factor */
                    const float *F = Fb ? Fb + (size_t)s * n
                                        : r->value32 + (size_t)s * nrow + r0;
                    double f = r->scale32 ? r->scale32[s] : 1.0;
                    for (int32_t cc = 0; cc < ncase; cc++) {
                        double q = qm[(size_t)S * cc + s];
                        double *a = acc + (size_t)cc * BOUND_ROW_BLOCK;
                        if (rho[cc]) {
                            continue; /* per row below */
                        } else if (absr[cc]) {
                            double qa = fabs(q);
                            for (size_t k = 0; k < n; k++)
                                a[k] += fabs((double)F[k] * f) * qa;
                        } else {
                            for (size_t k = 0; k < n; k++) {
                                double v = ((double)F[k] * f) * q;
                                a[k] += v * v;
                            }
                        }
                    }
                    continue;
                }
                const double *F = r->value + (size_t)s * nrow + r0;
                for (int32_t cc = 0; cc < ncase; cc++) {
                    double q = qm[(size_t)S * cc + s];
                    double *a = acc + (size_t)cc * BOUND_ROW_BLOCK;
                    if (rho[cc]) {
                        continue; /* per row below */
                    } else if (absr[cc]) {
                        double qa = fabs(q);
                        for (size_t k = 0; k < n; k++)
                            a[k] += fabs(F[k]) * qa;
                    } else {
                        for (size_t k = 0; k < n; k++) {
                            double v = F[k] * q;
                            a[k] += v * v;
                        }
                    }
                }
            }
            for (int32_t cc = 0; cc < ncase; cc++) {
                double *a = acc + (size_t)cc * BOUND_ROW_BLOCK;
                double *ov = outs[cc]->value + r0;
                for (size_t k = 0; k < n; k++) {
                    size_t row = r0 + k;
                    int cl = cls[row % (size_t)nc];
                    if (cl == 1) {
                        ov[k] = NAN; /* not linear in q: no bound */
                        continue;
                    }
                    if (cl == 2) {
                        ov[k] = blk_val(r, Fb, n, 0, nrow, r0, k); /* label:
                                                                  mode 1 */
                        continue;
                    }
                    double v;
                    if (rho[cc]) {
                        for (int32_t s = 0; s < S; s++)
                            xr[s] = blk_val(r, Fb, n, (size_t)s, nrow, r0,
                                            k) *
                                    qm[(size_t)S * cc + s];
                        v = bound_combine_corr((size_t)S, xr, rho[cc]);
                    } else {
                        v = absr[cc] ? a[k] : sqrt(a[k]);
                    }
                    if (Rl) {
                        double t = trunc_term(ni, Rl + k, n, Rdd[cc],
                                              absr[cc]);
                        v += t;
                        tl[2 * cc] = fmax(tl[2 * cc], t);
                    }
                    tl[2 * cc + 1] = fmax(tl[2 * cc + 1], v);
                    ov[k] = v;
                }
            }
        }
#ifdef _OPENMP
#pragma omp critical(gm_bound_tmax)
#endif
        if (tl)
            for (int32_t cc = 0; cc < ncase; cc++) {
                tmax[cc] = fmax(tmax[cc], tl[2 * cc]);
                vmax[cc] = fmax(vmax[cc], tl[2 * cc + 1]);
            }
        free(acc);
        free(tl);
        free(xr);
        free(Rl);
        free(Fb);
    }
    for (int32_t cc = 0; cc < ncase; cc++) {
        cd[cc].trunc_load_max = fmax(cd[cc].trunc_load_max, tmax[cc]);
        double rel = vmax[cc] > 0 ? tmax[cc] / vmax[cc] : 0;
        cd[cc].trunc_load_rel = fmax(cd[cc].trunc_load_rel, rel);
    }
    free(tmax);
    free(vmax);
    if (nomem)
        st = gm_err_set(e, GMSS_E_NOMEM, "bound: out of memory (element "
                        "bounds)");
    else if (srcfail) {
        if (e)
            *e = srcerr;
        st = srcerr.status;
    }
out:
    free(cls);
    free(Gm);
    free(outs);
    return st;
}

/* ======================================================================
 * Diagnostics §10
 * ====================================================================== */

void bound_diag_free(gm_bound_diag *d)
{
    if (!d)
        return;
    free(d->is_rigid);
    free(d->one_plus_Ml);
    free(d->omega1);
    free(d->xi1);
    free(d->A_peak);
    free(d->f_peak_hz);
    free(d->w1v0);
    free(d->v0);
    free(d->eff_cum_pct);
    free(d->term_col);
    free(d->skipped);
    free(d->Q_floor);
    free(d->Q_massive);
    for (int32_t c = 0; c < d->ncase && d->cd; c++) {
        gm_bound_case_diag *k = &d->cd[c];
        free(k->Q_sl);
        free(k->Q_s);
        free(k->local_l);
        free(k->dom_l);
        free(k->dom_frac);
        free(k->curve_alpha);
        free(k->curve_qbar);
    }
    free(d->cd);
    memset(d, 0, sizeof *d);
}

static int diag_alloc(gm_bound_diag *d, int32_t L, int32_t S, int32_t ni,
                      int32_t ncase, gm_err *e)
{
    memset(d, 0, sizeof *d);
    d->L = L;
    d->S = S;
    d->ni = ni;
    d->ncase = ncase;
    d->is_rigid = calloc((size_t)L, sizeof *d->is_rigid);
    d->one_plus_Ml = calloc((size_t)L, sizeof *d->one_plus_Ml);
    d->omega1 = calloc((size_t)L, sizeof *d->omega1);
    d->xi1 = calloc((size_t)L, sizeof *d->xi1);
    d->A_peak = calloc((size_t)L, sizeof *d->A_peak);
    d->f_peak_hz = calloc((size_t)L, sizeof *d->f_peak_hz);
    d->w1v0 = calloc((size_t)L, sizeof *d->w1v0);
    d->v0 = calloc((size_t)L, sizeof *d->v0);
    d->eff_cum_pct = calloc((size_t)S * ni, sizeof *d->eff_cum_pct);
    d->term_col = calloc((size_t)L, sizeof *d->term_col);
    d->cd = calloc((size_t)ncase, sizeof *d->cd);
    d->rigid_col = -1;
    if (!d->is_rigid || !d->one_plus_Ml || !d->omega1 || !d->xi1 ||
        !d->A_peak || !d->f_peak_hz || !d->w1v0 || !d->v0 ||
        !d->eff_cum_pct || !d->term_col || !d->cd)
        return gm_err_set(e, GMSS_E_NOMEM, "bound: out of memory (diag)");
    return GMSS_OK;
}

static double frob(int32_t n, const double *A)
{
    return sqrt(sumsq((size_t)n * (size_t)n, A));
}

/* The interface acceleration of the LV loaded by the rigid mass M0,
 * Rdd_i(t) = sum_l Psi_il Qdd_l(t) (method §2's recovered modes), and its
 * peak max_t |Rdd_i(t)| over the samples with the time of the peak (the
 * first sample holding it).  only (may be NULL = every mode): the modes
 * l with only[l] nonzero. */
static void rdd_peak(const gm_bound_lv *lv, const int32_t *only, double *pk,
                     double *tk)
{
    int32_t ni = lv->ni, L = lv->L;
    for (int32_t i = 0; i < ni; i++)
        pk[i] = tk[i] = 0;
    for (int64_t k = 0; k < lv->nt; k++) {
        double a[GM_PAIR_MAX_NI] = {0};
        for (int32_t l = 0; l < L; l++) {
            if (only && !only[l])
                continue;
            double q = lv->Qdd[(int64_t)l * lv->ld_mode + k * lv->ld_time];
            const double *P = lv->Psi + (size_t)ni * l;
            for (int32_t i = 0; i < ni; i++)
                a[i] += P[i] * q;
        }
        for (int32_t i = 0; i < ni; i++)
            if (fabs(a[i]) > pk[i]) {
                pk[i] = fabs(a[i]);
                tk[i] = (double)k * lv->dt;
            }
    }
}

/* Truncated spacecraft: the dynamic residual (doc/bounds.md "Truncated
 * spacecraft: dynamic residual").  The truncation corrections of method §8
 * treat every mode left out as quasi-static, q_s = -m_si Rdd_i / omega_s^2;
 * a mode left out responds as an oscillator driven by -m_si Rdd_i(t), whose
 * peak is m_si D(omega_s) = m_si A(omega_s) / omega_s^2 (A the pseudo-
 * acceleration spectrum of Rdd_i(t)).  Every mode left out lies above the
 * highest kept one (the kept modes are the lowest), so the largest A over
 * f >= f_S is what any of them can see; the residuals are multiplied by it
 * instead of the peak (bound_case_rdd takes the larger).  Rdd_i(t) is the
 * M0-loaded interface acceleration sum_l Psi_il Qdd_l(t) (rdd_peak's); the
 * damping the smallest of the kept modes' (the modes left out have none
 * given).  The scan runs from f_S to the Nyquist frequency, log-spaced. */
#define RDD_DYN_XI_MIN 1e-3   /* step floor: an undamped spacecraft still
                                 gets a finite grid (RDD_DYN_MAX_FREQ) */
#define RDD_DYN_STEP 0.2      /* frequency step / f = 0.2 xi: the half-power
                                 band of a peak is 2 xi f wide, so a peak
                                 lies within 0.1 xi f of a point, where the
                                 oscillator's amplification is within 0.5 %
                                 of its peak (1 / sqrt(1 + 0.1^2)) */
#define RDD_DYN_MAX_FREQ 8000 /* points of the scan, at most */
static int rdd_dyn_compute(const bctx *c, gm_bound_diag *d, gm_err *e)
{
    const gm_bound_lv *lv = c->lv;
    const gm_bound_sc *sc = c->sc;
    int32_t ni = c->ni, L = c->L, S = c->S;
    for (int32_t i = 0; i < ni; i++)
        d->Rdd_dyn[i] = d->Rdd_dyn_f[i] = 0;
    d->Rdd_dyn_xi = d->Rdd_dyn_f0 = 0;
    if (S < 1 || lv->nt < 2 || !(lv->dt > 0))
        return GMSS_OK;
    double wmax = 0, xi = 1;
    for (int32_t s = 0; s < S; s++) {
        wmax = fmax(wmax, sc->omega[s]);
        xi = fmin(xi, sc->xi[s]);
    }
    double f0 = wmax / (2 * M_PI), fN = 0.5 / lv->dt;
    d->Rdd_dyn_xi = xi;
    d->Rdd_dyn_f0 = f0;
    if (!(f0 > 0) || f0 >= fN)
        return GMSS_OK; /* no oscillator above the kept modes to scan */
    double step = RDD_DYN_STEP * fmax(xi, RDD_DYN_XI_MIN);
    double nf = ceil(log(fN / f0) / log1p(step)) + 1;
    int32_t nfreq = nf > RDD_DYN_MAX_FREQ ? RDD_DYN_MAX_FREQ : (int32_t)nf;
    int64_t nt = lv->nt;
    int64_t npad = gm_srs_default_pad(f0, lv->dt);
    if (npad < 0)
        return gm_err_set(e, (int)npad, "bound: dynamic residual: padding "
                          "for %g Hz at dt %g s", f0, lv->dt);
    double *a = gm_calloc_array((size_t)ni * (size_t)nt, sizeof *a);
    double *fr = gm_calloc_array((size_t)nfreq, sizeof *fr);
    double *A = gm_calloc_array((size_t)ni * (size_t)nfreq, sizeof *A);
    int st = GMSS_OK;
    if (!a || !fr || !A) {
        st = gm_err_set(e, GMSS_E_NOMEM, "bound: out of memory (dynamic "
                        "residual, %d x %lld samples)", (int)ni,
                        (long long)nt);
        goto out;
    }
    for (int64_t k = 0; k < nt; k++)
        for (int32_t l = 0; l < L; l++) {
            double q = lv->Qdd[(int64_t)l * lv->ld_mode + k * lv->ld_time];
            const double *P = lv->Psi + (size_t)ni * l;
            for (int32_t i = 0; i < ni; i++)
                a[(size_t)i * (size_t)nt + (size_t)k] += P[i] * q;
        }
    for (int32_t j = 0; j < nfreq; j++)
        fr[j] = fmin(f0 * exp((double)j * log(fN / f0) /
                              (double)(nfreq > 1 ? nfreq - 1 : 1)), fN);
    st = gm_srs_batch(a, nt, ni, nt, lv->dt, npad, fr, nfreq, xi,
                      GM_SRS_PSEUDO, NULL, A, NULL, nfreq, NULL, NULL, 1, e);
    if (st) {
        gm_err_prefix(e, "bound: dynamic residual: ");
        goto out;
    }
    for (int32_t i = 0; i < ni; i++)
        for (int32_t j = 0; j < nfreq; j++)
            if (A[(size_t)i * nfreq + j] > d->Rdd_dyn[i]) {
                d->Rdd_dyn[i] = A[(size_t)i * nfreq + j];
                d->Rdd_dyn_f[i] = fr[j];
            }
out:
    free(a);
    free(fr);
    free(A);
    return st;
}

/* Issue 16, session 13: the coupled dynamic residual (core/trunc.h TC-2)
 * of a truncated spacecraft, from the massive-mode floor's coupled system;
 * the scan's grid and damping as rdd_dyn_compute's.  Only when some
 * direction's kept effective mass is below GM_BOUND_EFFMASS_WARN of M_ii
 * (the truncation warning's test): a spacecraft with every mode kept has
 * residuals of rounding size, and its bounds stay bit-identical. */
static int rdd_cdyn_compute(const bctx *c, gm_bound_diag *d, gm_err *e)
{
    const gm_bound_opts *o = c->o;
    const gm_bound_sc *sc = c->sc;
    int trunc = 0;
    for (int32_t i = 0; i < c->ni; i++)
        trunc |= d->eff_frac[i] < GM_BOUND_EFFMASS_WARN;
    if (!trunc || !o->massive_cp || !o->massive_F || c->S < 1 ||
        !(o->iface_residual || sc->ltm_static || sc->phi_R_pt ||
          sc->dtm_static) ||
        !(d->Rdd_dyn_f0 > 0))
        return GMSS_OK;
    int st = gm_trunc_coupled_dyn(
        o->massive_cp, c->lv->dt, c->lv->nt, o->massive_F, o->massive_detune,
        d->Rdd_dyn_f0, d->Rdd_dyn_xi,
        RDD_DYN_STEP * fmax(d->Rdd_dyn_xi, RDD_DYN_XI_MIN), RDD_DYN_MAX_FREQ,
        c->nth, d->Rdd_cdyn, d->Rdd_cdyn_f, d->Rdd_cdyn_alpha, e);
    if (st)
        return gm_err_prefix(e, "bound: ");
    d->Rdd_cdyn_on = 1;
    for (int32_t i = 0; i < c->ni; i++)
        gm_logf(&o->log, GMSS_LOG_INFO, "bound: truncated spacecraft: "
                "interface component %d: coupled dynamic residual %g at "
                "%.4g Hz (spacecraft frequencies x %.3g), M0-loaded %g at "
                "%.4g Hz", (int)i + 1, d->Rdd_cdyn[i], d->Rdd_cdyn_f[i],
                d->Rdd_cdyn_alpha[i], d->Rdd_dyn[i], d->Rdd_dyn_f[i]);
    return GMSS_OK;
}

/* Rdd_i of the truncation corrections for one case, by opts.rdd_rule. */
static void rdd_of_case(const gm_bound_diag *d, gm_bound_rdd rule,
                        gm_bound_comb lv_rule, double *out)
{
    const double *j = lv_rule == GM_COMB_ABS ? d->Rdd_abs : d->Rdd_rss;
    for (int32_t i = 0; i < d->ni; i++)
        out[i] = rule == GM_RDD_PEAK  ? d->Rdd_peak[i]
                 : rule == GM_RDD_MAX ? fmax(j[i], d->Rdd_peak[i])
                                      : j[i];
}

/* Warn where the smallest [J-41] value a case uses falls below the peak of
 * the M0-loaded interface acceleration (bits in d->Rdd_below). */
static void rdd_warn(gm_bound_diag *d, int32_t ncase,
                     const gm_bound_case *cases, gm_bound_rdd rule,
                     int used, const gm_log *log)
{
    static const char *const cn[6] = {"T1", "T2", "T3", "R1", "R2", "R3"};
    int any_rss = 0;
    for (int32_t k = 0; k < ncase; k++)
        any_rss |= cases[k].lv_rule != GM_COMB_ABS;
    const double *j = any_rss ? d->Rdd_rss : d->Rdd_abs;
    d->Rdd_below = 0;
    memset(d->Rdd_below_i, 0, sizeof d->Rdd_below_i);
    for (int32_t i = 0; i < d->ni; i++) {
        if (!(j[i] < d->Rdd_peak[i]))
            continue;
        d->Rdd_below_i[i] = 1;
        if (i < 31)
            d->Rdd_below |= (int32_t)1 << i;
        gm_logf(log, used ? GMSS_LOG_WARNING : GMSS_LOG_INFO,
                "bound: interface acceleration component %d%s%s: the "
                "[J-41] bound ||Psi_il omega1 v0l||_l (%s over l) = %.6g is "
                "below the peak of the M0-loaded interface acceleration "
                "max_t|sum_l Psi_il Qdd_l(t)| = %.6g (t = %.6g s); %s",
                i + 1, d->ni == 6 ? " " : "", d->ni == 6 ? cn[i] : "",
                any_rss ? "RSS" : "ABS", j[i], d->Rdd_peak[i],
                d->Rdd_peak_t[i],
                !used ? "not used (no truncation correction)"
                : rule == GM_RDD_PEAK ? "the truncation corrections use "
                                        "the peak"
                : rule == GM_RDD_MAX ? "the truncation corrections use "
                                       "the larger, the peak"
                                     : "the truncation corrections use "
                                       "the [J-41] value");
    }
}

/* The LV's own rigid-body mass about the interface (method §10, [R-10])
 * from its rigid-body modes: nr modes of unit modal mass moving the
 * interface by Psi_R (ni x nr) carry, at the interface, the apparent rigid
 * mass (Psi_R Psi_R^T)^-1 (the rigid-body part of the interface
 * receptance is -Psi_R Psi_R^T / omega^2).  It does not depend on the basis
 * of the rigid-body subspace.  The LV modes are those of the LV loaded by
 * M0, so the LV alone is M_RR = (Psi_R Psi_R^T)^-1 - M0.  Returns 0, or -1
 * when Psi_R Psi_R^T is not positive definite (fewer rigid-body modes than
 * interface components, or modes that do not move some component). */
static int lv_rigid_mass(const bctx *c, double M_RR[GM_PAIR_MAX_NI *
                                                    GM_PAIR_MAX_NI])
{
    int32_t ni = c->ni, L = c->L;
    double A[GM_PAIR_MAX_NI * GM_PAIR_MAX_NI] = {0};
    for (int32_t l = 0; l < L; l++) {
        if (!c->rigid[l])
            continue;
        const double *p = c->lv->Psi + (size_t)ni * l;
        for (int32_t j = 0; j < ni; j++)
            for (int32_t i = 0; i < ni; i++)
                A[i + ni * j] += p[i] * p[j];
    }
    /* Cholesky A = R^T R (upper R in place), pivots relative to the
     * largest diagonal: a pivot below GM_BOUND_RIGID_PIVOT of it is a
     * direction the rigid-body modes do not move */
    double dmax = 0;
    for (int32_t i = 0; i < ni; i++)
        dmax = fmax(dmax, A[i + ni * i]);
    if (!(dmax > 0))
        return -1;
    for (int32_t j = 0; j < ni; j++) {
        for (int32_t k = 0; k < j; k++) {
            double s = A[k + ni * j];
            for (int32_t m = 0; m < k; m++)
                s -= A[m + ni * k] * A[m + ni * j];
            A[k + ni * j] = s / A[k + ni * k];
        }
        double dj = A[j + ni * j];
        for (int32_t m = 0; m < j; m++)
            dj -= A[m + ni * j] * A[m + ni * j];
        if (!(dj > GM_BOUND_RIGID_PIVOT * dmax))
            return -1;
        A[j + ni * j] = sqrt(dj);
    }
    /* M_RR = A^-1 = R^-1 R^-T, column by column: solve R^T y = e_j, R x = y */
    for (int32_t j = 0; j < ni; j++) {
        double x[GM_PAIR_MAX_NI];
        for (int32_t i = 0; i < ni; i++) {
            double s = i == j;
            for (int32_t m = 0; m < i; m++)
                s -= A[m + ni * i] * x[m];
            x[i] = s / A[i + ni * i];
        }
        for (int32_t i = ni - 1; i >= 0; i--) {
            double s = x[i];
            for (int32_t m = i + 1; m < ni; m++)
                s -= A[i + ni * m] * x[m];
            x[i] = s / A[i + ni * i];
        }
        for (int32_t i = 0; i < ni; i++)
            M_RR[i + ni * j] = x[i] - (c->lv->M0 ? c->lv->M0[i + ni * j] : 0);
    }
    return 0;
}

static void diag_fill(const bctx *c, gm_bound_diag *d)
{
    int32_t L = c->L, S = c->S, ni = c->ni;
    const gm_bound_sc *sc = c->sc;
    d->nunder = c->nunder;
    d->nrigid = 0;
    for (int32_t l = 0; l < L; l++) {
        d->is_rigid[l] = c->rigid[l];
        d->nrigid += c->rigid[l];
        d->one_plus_Ml[l] = c->opM[l];
        d->omega1[l] = c->omega1[l];
        d->xi1[l] = c->xi1[l];
        d->w1v0[l] = c->w1v0[l];
        d->v0[l] = c->rigid[l] ? 0 : c->w1v0[l] / c->omega1[l];
        d->term_col[l] = c->rigid[l] ? c->rig0 : cl_head_of(c, l);
    }
    d->rigid_col = c->rig0;
    d->ncluster = c->ncl;
    /* the §10 mass ratio: the caller's M_RR, else the LV's own rigid mass
     * from its rigid-body modes (every run has them) */
    d->M_RR_src = 0;
    if (c->lv->M_RR) {
        memcpy(d->M_RR, c->lv->M_RR, sizeof(double) * (size_t)(ni * ni));
        d->M_RR_src = 1;
    } else if (lv_rigid_mass(c, d->M_RR) == 0) {
        d->M_RR_src = 2;
    }
    d->mass_ratio = d->M_RR_src ? frob(ni, sc->M_ii) / frob(ni, d->M_RR)
                                : NAN;
    for (int32_t i = 0; i < ni; i++) {
        double cum = 0, Mi = sc->M_ii[i + ni * i];
        for (int32_t s = 0; s < S; s++) {
            double m = sc->m_si[s + (size_t)S * i];
            cum += m * m; /* diagonal of m_is m_si [J-9] */
            d->eff_cum_pct[s + (size_t)S * i] = Mi > 0 ? 100 * cum / Mi : NAN;
        }
        d->eff_frac[i] = Mi > 0 ? cum / Mi : NAN;
    }
    /* [J-41] ||Psi_il omega1 v0l||_l over the elastic modes; the rigid-body
     * modes enter as ONE term, the peak of their summed interface
     * acceleration max_t |sum_{rigid l} Psi_il Qdd_l(t)|: invariant to the
     * basis the eigensolver picks inside the rigid-body subspace (per-mode
     * terms Psi_il max|Qdd_l| are not) */
    double rpk[GM_PAIR_MAX_NI], rtk[GM_PAIR_MAX_NI];
    rdd_peak(c->lv, c->rigid, rpk, rtk);
    for (int32_t i = 0; i < ni; i++) {
        double ra = rpk[i], rr = rpk[i] * rpk[i];
        for (int32_t l = 0; l < L; l++) {
            if (c->rigid[l] || (c->cl_of && c->cl_of[l] >= 0))
                continue;
            double v = c->lv->Psi[i + (size_t)ni * l] * c->w1v0[l]; /* [J-41] */
            ra += fabs(v);
            rr += v * v;
        }
        for (int32_t k = 0; k < c->ncl; k++) { /* one term per cluster */
            double v = c->cl_rdd[(size_t)k * ni + i];
            ra += fabs(v);
            rr += v * v;
        }
        d->Rdd_abs[i] = ra;
        d->Rdd_rss[i] = sqrt(rr);
    }
    rdd_peak(c->lv, NULL, d->Rdd_peak, d->Rdd_peak_t);
}

static void diag_warn(const gm_bound_diag *d, const gm_log *log)
{
    if (!d->M_RR_src)
        gm_logf(log, GMSS_LOG_WARNING, "bound: the mass ratio "
                "||M_ii||/||M_RR|| of method §10 [R-10] could not be "
                "computed: the %d rigid-body LV modes do not move every one "
                "of the %d interface components (give M_RR)", d->nrigid,
                d->ni);
    if (d->mass_ratio > GM_BOUND_MASS_RATIO_WARN)
        gm_logf(log, GMSS_LOG_WARNING, "bound: mass ratio ||M_ii||/||M_RR|| "
                "= %.3g above %.2g: beyond the small-mass assumption [R-10] "
                "and the range where the bounds were measured to bound "
                "(every member load and displacement bounded up to 0.0238; "
                "at 0.1 displacements fell to 0.73 and q_s to 0.55 of the "
                "exact coupled peaks with the recommended analysis, member "
                "loads to 0.95 without the base-drive floor, "
                "doc/conservatism.md): these numbers are not guaranteed "
                "bounds, run gmss verify",
                d->mass_ratio, GM_BOUND_MASS_RATIO_WARN);
    int32_t nlow = 0, ilow = 0;
    for (int32_t i = 0; i < d->ni; i++)
        if (d->eff_frac[i] < GM_BOUND_EFFMASS_WARN) {
            gm_logf(log, GMSS_LOG_WARNING, "bound: effective mass of the "
                    "kept spacecraft modes in interface direction %d is "
                    "%.1f %% of M_ii (below %.0f %%)", i + 1,
                    100 * d->eff_frac[i], 100 * GM_BOUND_EFFMASS_WARN);
            if (!nlow++ || d->eff_frac[i] < d->eff_frac[ilow])
                ilow = i;
        }
    /* Issue 16: what a truncated spacecraft's bounds do not guarantee, with
       the figures measured on `gmss demo --variant truncated` against the
       all-mode exact coupled peaks (doc/conservatism.md, "truncated") */
    if (nlow)
        gm_logf(log, GMSS_LOG_WARNING, "bound: truncated spacecraft (the "
                "kept modes carry %.1f %% of M_ii in direction %d, below "
                "%.0f %% in %d direction(s)): the truncation corrections "
                "scale one residual vector per interface direction by the "
                "spectrum above the highest kept mode, so modes left out "
                "near the event's frequencies whose static terms cancel in "
                "it, and the interface motion they feed back, are not "
                "bounded: MEMBER LOADS, DISPLACEMENTS, ACCELERATIONS, "
                "INTERFACE FORCES and q_s here are not guaranteed bounds. "
                "Measured on the sample cut to its 12 lowest of 60 modes "
                "(LTM run given, the default analysis) over the all-mode "
                "exact peaks: members to 0.18 "
                "(2 of 80 below 1), accelerations 0.16 (6 of 66), q_s "
                "0.755, displacements 1.08, interface forces 2.76; with m0 "
                "= the dummy's plus the residual mass (M_ii - sum kept "
                "m_is m_si) as a table: members 0.34 (1 of 80), "
                "accelerations 0.26 (3 of 66), q_s 1.49, member median "
                "3.1 -> 5.6 (doc/bounds.md). Deliver the modes up to the "
                "event's frequencies, or check against the full model",
                100 * d->eff_frac[ilow], ilow + 1,
                100 * GM_BOUND_EFFMASS_WARN, nlow);
}

/* Skipped (non-linear) component names, "ETYPE COMP", unique. */
static int diag_skipped(const gm_modeset *m, gm_bound_diag *d, gm_err *e)
{
    for (int32_t b = 0; m && b < m->nelemres; b++) {
        const gm_elemres *r = &m->elemres[b];
        for (int32_t k = 0; k < r->ncomp; k++) {
            if (bound_comp_nonlinear(r->comp[k]) != 1)
                continue;
            char name[2 * GM_NAME_MAX];
            snprintf(name, sizeof name, "%s %s", r->etype, r->comp[k]);
            int seen = 0;
            for (int32_t j = 0; j < d->nskipped && !seen; j++)
                seen = !strcmp(d->skipped[j], name);
            if (seen)
                continue;
            void *p = realloc(d->skipped,
                              (size_t)(d->nskipped + 1) * sizeof *d->skipped);
            if (!p)
                return gm_err_set(e, GMSS_E_NOMEM, "bound: out of memory");
            d->skipped = p;
            memcpy(d->skipped[d->nskipped++], name, sizeof name);
        }
    }
    return GMSS_OK;
}

/* ======================================================================
 * Public
 * ====================================================================== */

void bound_opts_default(gm_bound_opts *o)
{
    memset(o, 0, sizeof *o);
    o->rigid_hz = GM_BOUND_RIGID_HZ;
    o->rigid_expected = -1;
    o->rigid_strict = 1;
    o->xi_v0 = -1;
    o->v0_npts = GM_BOUND_V0_NPTS;
    o->v0_lo = 0.5;
    o->v0_hi = 2.0;
    o->v0_pad_periods = 1.0;
    o->tune_lo = GM_BOUND_TUNE_LO;
    o->tune_hi = GM_BOUND_TUNE_HI;
    o->tune_step = GM_BOUND_TUNE_STEP;
    o->local_tol = GM_BOUND_LOCAL_TOL;
    o->w_lv.constant = 1;
    o->w_sc.constant = 1;
    o->want_members = 1;
    o->want_grids = 1;
    o->truncation = 1;
    o->subcase0 = 1;
    o->degen_rel = GM_BOUND_DEGEN_REL;
}

static void set_titles(const bctx *c, const gm_bound_case_diag *cd,
                       int trunc_acc, gm_resultset *rs, int32_t subcase)
{
    const gm_bound_case *k = &cd->cs;
    const char *ev = c->o->event;
    rs->subcase = subcase;
    snprintf(rs->title, sizeof rs->title, "GMSS BOUND%s%s", ev ? " " : "",
             ev ? ev : "");
    char tun[48];
    if (k->tune == GM_TUNE_GLOBAL)
        snprintf(tun, sizeof tun, "GLOBAL %.4f", cd->alpha);
    else if (k->tune == GM_TUNE_LOCAL)
        snprintf(tun, sizeof tun, "LOCAL %.0f%%", 100 * c->o->local_tol);
    else
        snprintf(tun, sizeof tun, "NONE");
    char form[16];
    snprintf(form, sizeof form, "%s", bound_form_name(k->form));
    for (char *p = form; *p; p++)
        *p = (char)toupper((unsigned char)*p);
    snprintf(rs->subtitle, sizeof rs->subtitle, "%s / LV %s / SC %s / "
             "TUNING %s", form, bound_comb_name(k->lv_rule),
             bound_comb_name(k->sc_rule), tun);
    snprintf(rs->label, sizeof rs->label, "pair form %s, LV modes %s, SC "
             "modes %s, tuning %s alpha %.4f; acceleration %s",
             bound_form_name(k->form), bound_comb_name(k->lv_rule),
             bound_comb_name(k->sc_rule), bound_tune_name(k->tune),
             cd->alpha, trunc_acc ? "absolute (with truncation correction)"
                                  : "relative to the interface");
}

/* ======================================================================
 * Issue 16: the base-drive floor (bound.h opts.base_floor).  New functions
 * only; bound_run calls floor_compute once after prepare() and
 * floor_apply after each case's combination over l.
 * ====================================================================== */

/* Qf[s] = D(omega_s, xi_s) of a_s(t) = sum_l g_sl Qdd_l(t), g_sl =
 * Psi_l^T m_is: the relative-displacement SRS of m_si^T Rdd_i(t), the
 * M0-loaded LV's interface acceleration projected on mode s (CGW-15). */
static int floor_compute(const bctx *c, double *Qf, int32_t *nunder,
                         gm_err *e)
{
    int32_t L = c->L, S = c->S;
    int64_t nt = c->lv->nt;
    first_err fe = {-1, {0, {0}}};
    int32_t nu = 0;
#ifdef _OPENMP
#pragma omp parallel num_threads(c->nth) reduction(+ : nu)
#endif
    {
        double *buf = malloc((size_t)nt * sizeof *buf);
        double *g = malloc((size_t)L * sizeof *g);
        gm_err le;
        gm_err_clear(&le);
        if (!buf || !g) {
            gm_err_set(&le, GMSS_E_NOMEM, "bound: out of memory (base-drive "
                       "floor)");
            first_err_note(&fe, 0, &le);
        }
#ifdef _OPENMP
#pragma omp for schedule(dynamic, 1)
#endif
        for (int32_t s = 0; s < S; s++) {
            if (!buf || !g)
                continue;
            for (int32_t l = 0; l < L; l++)
                g[l] = g_sl(c, s, l);
            for (int64_t k = 0; k < nt; k++)
                buf[k] = 0;
            for (int32_t l = 0; l < L; l++) {
                if (g[l] == 0)
                    continue;
                const double *p = c->lv->Qdd + (int64_t)l * c->lv->ld_mode;
                for (int64_t k = 0; k < nt; k++)
                    buf[k] += g[l] * p[k * c->lv->ld_time];
            }
            int32_t n1 = 0;
            if (srs_points(buf, nt, c->lv->dt, 1, &c->f_s[s], &c->sc->xi[s],
                           GM_SRS_RELDISP, 1.0, &Qf[s], &n1, &le)) {
                gm_err_prefix(&le, "bound: base-drive floor, spacecraft mode "
                              "%d: ", s + 1);
                first_err_note(&fe, s, &le);
            }
            nu += n1;
        }
        free(buf);
        free(g);
    }
    *nunder += nu;
    if (fe.err.status) {
        if (e)
            *e = fe.err;
        return fe.err.status;
    }
    return GMSS_OK;
}

/* The CG offset of the spacecraft from its axis (bound.h
 * GM_BOUND_CG_OFFSET_WARN) into d, and its warning. */
static void cg_warn(const gm_bound_sc *sc, gm_bound_diag *d,
                    const gm_log *log)
{
    d->cg_offset = d->cg_height = NAN;
    const double *M = sc->M_ii;
    if (sc->ni != 6 || !(M[0] > 0))
        return;
    double m = M[0];
    /* M(T_a, R_b) = m [[0, z, -y], [-z, 0, x], [y, -x, 0]] (column-major,
       M[a + 6 b]) */
    double r[3] = {M[1 + 6 * 5] / m, -M[0 + 6 * 5] / m, M[0 + 6 * 4] / m};
    int k = 0;
    for (int j = 1; j < 3; j++)
        if (fabs(r[j]) > fabs(r[k]))
            k = j;
    double h = fabs(r[k]), dd = 0;
    for (int j = 0; j < 3; j++)
        if (j != k)
            dd += r[j] * r[j];
    d->cg_height = h;
    d->cg_offset = sqrt(dd);
    if (h > 0 && d->cg_offset > GM_BOUND_CG_OFFSET_WARN * h)
        gm_logf(log, GMSS_LOG_WARNING, "bound: the spacecraft's centre of "
                "gravity is %.3g off its axis at a height of %.3g (ratio "
                "%.3g above %.3g, from M_ii): on such a spacecraft the "
                "relative-acceleration bounds were measured below the exact "
                "coupled peaks (0.63 at a ratio of 0.30, doc/conservatism.md)"
                ": the acceleration bounds of this run are not guaranteed "
                "bounds, run gmss verify", d->cg_offset, h,
                d->cg_offset / h, GM_BOUND_CG_OFFSET_WARN);
}

/* Q_s = max(Q_s, Qf[s]) for one case; counts the modes raised. */
static void floor_apply(int32_t S, const double *Qf, gm_bound_case_diag *cd)
{
    cd->nfloor = 0;
    for (int32_t s = 0; s < S; s++)
        if (Qf[s] > cd->Q_s[s]) {
            cd->Q_s[s] = Qf[s];
            cd->nfloor++;
        }
}

/* The massive-mode floor (massive.h MF-1/MF-2, opts.massive_floor) into
 * d->Q_massive; a line per mode in the log at debug level. */
static int massive_compute(const bctx *c, gm_bound_diag *d, gm_err *e)
{
    int32_t S = c->S;
    d->Q_massive = calloc((size_t)S, sizeof *d->Q_massive);
    if (!d->Q_massive)
        return gm_err_set(e, GMSS_E_NOMEM, "bound: out of memory (massive-"
                          "mode floor)");
    const gm_tr_coupled *cp = c->o->massive_cp;
    if (cp && (cp->S != (size_t)S || cp->L != (size_t)c->L ||
               cp->ni != (size_t)c->ni))
        return gm_err_set(e, GMSS_E_ARG, "bound: massive-mode floor: the "
                          "coupled system has %zu LV x %zu spacecraft modes "
                          "x %zu interface DOFs, the bound %d x %d x %d",
                          cp->L, cp->S, cp->ni, c->L, S, c->ni);
    gm_massive_opts mo = {c->o->massive_beta, c->o->massive_keep_lower,
                          c->o->massive_detune, c->o->massive_start_static,
                          c->nth};
    int st = c->o->massive_cp && c->o->massive_F
                 ? gm_massive_floor_exact_ex(c->o->massive_cp, c->lv->dt,
                                             c->lv->nt, c->o->massive_F,
                                             c->o->massive_detune, c->nth,
                                             c->o->massive_map, d->Q_massive,
                                             c->o->massive_Y, e)
                 : gm_massive_floor(c->lv, c->sc, &mo, d->Q_massive, e);
    if (st)
        gm_err_prefix(e, "bound: ");
    return st;
}

/* Without the massive-mode floor: a warning naming how many modes carry
 * >= GM_BOUND_MASSIVE_SHARE of the spacecraft's mass in some direction
 * (max_i m_si^2 / M_ii(i,i)), whose q_s bounds were measured far below
 * their exact coupled peaks without it. */
static void massive_warn(const gm_bound_sc *sc, const gm_log *log)
{
    int32_t n = 0, worst = -1;
    double wshare = 0;
    for (int32_t s = 0; s < sc->S; s++) {
        double sh = 0;
        for (int32_t i = 0; i < sc->ni; i++) {
            double Mi = sc->M_ii[i + sc->ni * i];
            double m = sc->m_si[s + (size_t)sc->S * i];
            if (Mi > 0)
                sh = fmax(sh, m * m / Mi);
        }
        if (sh >= GM_BOUND_MASSIVE_SHARE) {
            n++;
            if (sh > wshare) {
                wshare = sh;
                worst = s;
            }
        }
    }
    if (n > 0)
        gm_logf(log, GMSS_LOG_WARNING, "bound: massive_floor = off: the q_s "
                "bounds of the %d spacecraft modes with >= %.3g %% of the "
                "spacecraft's mass in some direction (the largest mode %d, "
                "%.1f %%) are not guaranteed bounds (measured down to 0.027 "
                "of their exact coupled peaks without the massive-mode "
                "floor, doc/conservatism.md)", n,
                100 * GM_BOUND_MASSIVE_SHARE, worst + 1, 100 * wshare);
}

/* Q_s = max(Q_s, Qm[s]) for one case; counts the modes raised. */
static void massive_apply(int32_t S, const double *Qm, gm_bound_case_diag *cd)
{
    cd->nmassive = 0;
    for (int32_t s = 0; s < S; s++)
        if (Qm[s] > cd->Q_s[s]) {
            cd->Q_s[s] = Qm[s];
            cd->nmassive++;
        }
}

int bound_run(const gm_bound_lv *lv, const gm_bound_sc *sc, int32_t ncase,
              const gm_bound_case *cases, const gm_bound_opts *o_in,
              gm_results *out, gm_bound_diag *diag, gm_err *e)
{
    gm_bound_opts od;
    if (!o_in) {
        bound_opts_default(&od);
        o_in = &od;
    }
    if (diag)
        memset(diag, 0, sizeof *diag);
    int st = check_inputs(lv, sc, ncase, cases, o_in, e);
    if (st)
        return st;
    if (!out)
        return gm_err_set(e, GMSS_E_ARG, "bound: NULL output");
    if (sc->ltm_static || sc->phi_R_pt || sc->dtm_static) {
        if (!sc->modes)
            return gm_err_set(e, GMSS_E_ARG, "bound: truncation data "
                              "without the spacecraft modeset");
    }
    for (int32_t c = 0; c < ncase; c++)
        if (cases[c].tune == GM_TUNE_GLOBAL) {
            int32_t n;
            if ((st = tune_steps(o_in, &n, e)))
                return st;
        }

    bctx c;
    memset(&c, 0, sizeof c);
    c.lv = lv;
    c.sc = sc;
    c.o = o_in;
    c.L = lv->L;
    c.S = sc->S;
    c.ni = lv->ni;
    c.nth = nthreads_of(o_in->max_threads);
    int32_t S = c.S;

    gm_bound_diag d;
    gm_results res;
    memset(&res, 0, sizeof res);
    int32_t np = 0, *pidx = NULL;
    double *qm = NULL;
    int *absr = NULL;
    double **rho = NULL, *rho_cqc = NULL, *rho_dsc = NULL;
    double(*Rdd)[GM_PAIR_MAX_NI] = NULL;
    double(*Rif)[GM_PAIR_MAX_NI] = NULL; /* Rdd_i at interface DOFs */
    if ((st = diag_alloc(&d, c.L, S, c.ni, ncase, e)))
        goto fail;
    if ((st = check_responses(&c, &np, &pidx, e)))
        goto fail;
    int any_srs = 0;
    for (int32_t k = 0; k < ncase; k++)
        any_srs |= cases[k].form == GM_BFORM_SRS_COUPLED;
    c.ncase = ncase;
    if ((st = bound_progress(&c, "spectra", 0.0, e)) ||
        (st = prepare(&c, any_srs, &d, e)))
        goto fail;
    diag_fill(&c, &d);
    /* the dynamic residual's scan (an SRS over up to RDD_DYN_MAX_FREQ
       frequencies) only where a term uses it (bound.h iface_residual) */
    if ((o_in->iface_residual || sc->ltm_static || sc->phi_R_pt ||
         sc->dtm_static) &&
        (st = rdd_dyn_compute(&c, &d, e)))
        goto fail;
    diag_warn(&d, &o_in->log);
    cg_warn(sc, &d, &o_in->log);
    if (o_in->base_floor) {
        int32_t nu = 0;
        d.Q_floor = calloc((size_t)S, sizeof *d.Q_floor);
        if (!d.Q_floor) {
            st = gm_err_set(e, GMSS_E_NOMEM, "bound: out of memory");
            goto fail;
        }
        if ((st = floor_compute(&c, d.Q_floor, &nu, e)))
            goto fail;
    }
    if (o_in->massive_floor && (st = massive_compute(&c, &d, e)))
        goto fail;
    if ((st = rdd_cdyn_compute(&c, &d, e)))
        goto fail;
    if (!o_in->massive_floor)
        massive_warn(sc, &o_in->log);
    rdd_warn(&d, ncase, cases, o_in->rdd_rule,
             o_in->truncation &&
                 ((o_in->want_grids && sc->phi_R_pt) ||
                  (o_in->want_members && sc->ltm_static)),
             &o_in->log);

    /* pairs, tuning, combination per case; identical (form, tuning) reuse
     * the pair matrix of the first such case */
    for (int32_t k = 0; k < ncase && !st; k++) {
        gm_bound_case_diag *cd = &d.cd[k];
        cd->cs = cases[k];
        c.case_k = k;
        if ((st = bound_progress(&c, "pairs", bound_case_fraction(&c, 0), e)))
            break;
        int32_t same = -1;
        for (int32_t j = 0; j < k && same < 0; j++)
            if (cases[j].form == cases[k].form &&
                cases[j].tune == cases[k].tune)
                same = j;
        if (same >= 0) {
            const gm_bound_case_diag *sd = &d.cd[same];
            size_t SL = (size_t)S * (size_t)c.L;
            cd->alpha = sd->alpha;
            cd->Q_sl = gm_calloc_array(SL, sizeof *cd->Q_sl);
            if (sd->local_l)
                cd->local_l = calloc((size_t)S, sizeof *cd->local_l);
            if (sd->ncurve) {
                cd->curve_alpha = calloc((size_t)sd->ncurve, sizeof(double));
                cd->curve_qbar = calloc((size_t)sd->ncurve, sizeof(double));
            }
            if (!cd->Q_sl || (sd->local_l && !cd->local_l) ||
                (sd->ncurve && (!cd->curve_alpha || !cd->curve_qbar))) {
                st = gm_err_set(e, GMSS_E_NOMEM, "bound: out of memory");
                break;
            }
            memcpy(cd->Q_sl, sd->Q_sl, SL * sizeof *cd->Q_sl);
            if (sd->local_l)
                memcpy(cd->local_l, sd->local_l, (size_t)S * sizeof(int32_t));
            if (sd->ncurve) {
                cd->ncurve = sd->ncurve;
                memcpy(cd->curve_alpha, sd->curve_alpha,
                       (size_t)sd->ncurve * sizeof(double));
                memcpy(cd->curve_qbar, sd->curve_qbar,
                       (size_t)sd->ncurve * sizeof(double));
            }
        } else {
            st = case_pairs(&c, cd, e);
        }
        if (!st)
            st = case_combine(&c, cd, e);
        if (!st && d.Q_floor)
            floor_apply(S, d.Q_floor, cd);
        if (!st && d.Q_massive) {
            massive_apply(S, d.Q_massive, cd);
            gm_logf(&o_in->log, GMSS_LOG_INFO, "bound: case %d (%s): the "
                    "massive-mode floor (the exact coupled transient, "
                    "spacecraft frequencies x 1, %.3g, %.3g) raised %d of "
                    "%d modes", k + 1, bound_form_name(cd->cs.form),
                    1 - o_in->massive_detune, 1 + o_in->massive_detune,
                    cd->nmassive, S);
        }
        if (!st && cd->cs.tune == GM_TUNE_GLOBAL)
            gm_logf(&o_in->log, GMSS_LOG_INFO, "bound: case %d (%s): global "
                    "tuning design alpha %.4f", k + 1,
                    bound_form_name(cd->cs.form), cd->alpha);
    }
    if (st)
        goto fail;

    /* responses */
    if ((st = bound_progress(&c, "responses", BOUND_PROGRESS_RESP, e)))
        goto fail;
    qm = gm_calloc_array((size_t)S * ncase, sizeof *qm);
    absr = calloc((size_t)ncase, sizeof *absr);
    Rdd = calloc((size_t)ncase, sizeof *Rdd);
    Rif = calloc((size_t)ncase, sizeof *Rif);
    rho = calloc((size_t)ncase, sizeof *rho);
    if (!qm || !absr || !Rdd || !Rif || !rho) {
        st = gm_err_set(e, GMSS_E_NOMEM, "bound: out of memory");
        goto fail;
    }
    /* CQC / DSC over spacecraft modes: one S x S matrix per rule */
    d.dsc_duration = o_in->dsc_duration > 0 ? o_in->dsc_duration
                                            : (double)(lv->nt - 1) * lv->dt;
    for (int32_t k = 0; k < ncase; k++) {
        gm_bound_comb r = d.cd[k].cs.sc_rule;
        double **R = r == GM_COMB_CQC ? &rho_cqc
                     : r == GM_COMB_DSC ? &rho_dsc : NULL;
        if (!R)
            continue;
        if (!*R &&
            !(*R = corr_matrix(r, S, sc->omega, sc->xi, d.dsc_duration))) {
            st = gm_err_set(e, GMSS_E_NOMEM, "bound: out of memory (%s "
                            "correlation matrix of %d modes)",
                            bound_comb_name(r), (int)S);
            goto fail;
        }
        rho[k] = *R;
    }
    for (int32_t k = 0; k < ncase && !st; k++) {
        st = sc_multipliers(&c, &d.cd[k], qm + (size_t)S * k, &absr[k], e);
        rdd_of_case(&d, o_in->rdd_rule, d.cd[k].cs.lv_rule, Rif[k]);
        bound_case_rdd(&d, o_in->rdd_rule, k, Rdd[k]); /* + dynamic */
    }
    if (st)
        goto fail;
    for (int32_t k = 0; k < ncase; k++)
        if (!gm_results_add_set(&res, e)) {
            st = GMSS_E_NOMEM;
            goto fail;
        }
    if (o_in->want_grids &&
        (st = grid_bounds(&c, ncase, d.cd, qm, absr,
                          (const double *const *)rho,
                          (const double(*)[GM_PAIR_MAX_NI])Rdd,
                          (const double(*)[GM_PAIR_MAX_NI])Rif, np, pidx,
                          res.set, e)))
        goto fail;
    if (o_in->want_members) {
        for (int32_t b = 0; b < sc->modes->nelemres && !st; b++)
            st = elem_bounds(&c, b, ncase, d.cd, qm, absr,
                             (const double *const *)rho,
                             (const double(*)[GM_PAIR_MAX_NI])Rdd, res.set,
                             e);
        if (!st)
            st = diag_skipped(sc->modes, &d, e);
        if (st)
            goto fail;
        if (d.nskipped)
            gm_logf(&o_in->log, GMSS_LOG_NOTICE, "bound: %d non-linear "
                    "element components (von Mises, principal, margins ...) "
                    "get no bound (written as NaN), e.g. %s", d.nskipped,
                    d.skipped[0]);
    }
    int trunc_acc = o_in->want_grids && o_in->truncation && sc->phi_R_pt;
    for (int32_t k = 0; k < ncase; k++)
        set_titles(&c, &d.cd[k], trunc_acc, &res.set[k],
                   o_in->subcase0 + out->nset + k);

    /* commit: append the sets to out, geometry once */
    {
        if (sc->grid && sc->ngrid > 0 && out->ngrid == 0) {
            out->grid = gm_calloc_array((size_t)sc->ngrid, sizeof *out->grid);
            if (!out->grid) {
                st = gm_err_set(e, GMSS_E_NOMEM, "bound: out of memory");
                goto fail;
            }
            memcpy(out->grid, sc->grid, (size_t)sc->ngrid * sizeof *sc->grid);
            out->ngrid = sc->ngrid;
        }
        gm_resultset *p = realloc(out->set, (size_t)(out->nset + ncase) *
                                                sizeof *out->set);
        if (!p) {
            st = gm_err_set(e, GMSS_E_NOMEM, "bound: out of memory");
            goto fail;
        }
        out->set = p;
        memcpy(out->set + out->nset, res.set, (size_t)ncase * sizeof *p);
        out->nset += ncase;
        free(res.set);
        res.set = NULL;
        res.nset = 0;
    }
    free(pidx);
    free(qm);
    free(absr);
    free(Rdd);
    free(Rif);
    free(rho);
    free(rho_cqc);
    free(rho_dsc);
    ctx_free(&c);
    if (diag)
        *diag = d;
    else
        bound_diag_free(&d);
    return GMSS_OK;

fail:
    free(pidx);
    free(qm);
    free(absr);
    free(Rdd);
    free(Rif);
    free(rho);
    free(rho_cqc);
    free(rho_dsc);
    ctx_free(&c);
    bound_diag_free(&d);
    gm_results_free(&res);
    return st;
}

/* ======================================================================
 * Issue 15: the static part of an event that starts from a quasi-static
 * state (bound.h bound_add_static).  A separate step after bound_run: it
 * reads nothing bound_run computes except the result set it adds to.
 * ====================================================================== */

int bound_add_static(const gm_bound_sc *sc, int truncation,
                     const double *q_s0, const double *Rdd0,
                     gm_resultset *rs, gm_bound_case_diag *cd,
                     double *added_max, gm_err *e)
{
    if (added_max)
        *added_max = 0;
    if (!sc || !q_s0 || !Rdd0 || !cd || !cd->Q_s || sc->S < 1 ||
        sc->ni < 1 || sc->ni > GM_PAIR_MAX_NI)
        return gm_err_set(e, GMSS_E_ARG, "bound static part: NULL argument "
                          "or bad sizes");
    int32_t S = sc->S, ni = sc->ni;
    for (int32_t q = 0; q < S; q++)
        if (!isfinite(q_s0[q]))
            return gm_err_set(e, GMSS_E_ARG, "bound static part: q_s0[%d] = "
                              "%g", q, q_s0[q]);
    for (int32_t i = 0; i < ni; i++)
        if (!isfinite(Rdd0[i]))
            return gm_err_set(e, GMSS_E_ARG, "bound static part: Rdd0[%d] = "
                              "%g", i, Rdd0[i]);
    for (int32_t q = 0; q < S; q++) /* Q_s */
        cd->Q_s[q] += fabs(q_s0[q]);
    const gm_modeset *m = sc->modes;
    if (!rs || !m)
        return GMSS_OK;
    /* member loads: block j of the result set is the spacecraft run's block
       of the same table, element type and size, in order */
    int32_t b = 0;
    double amax = 0;
    for (int32_t j = 0; j < rs->nelemres; j++) {
        gm_elemres *o = &rs->elemres[j];
        while (b < m->nelemres &&
               !(strcmp(m->elemres[b].table, o->table) == 0 &&
                 strcmp(m->elemres[b].etype, o->etype) == 0 &&
                 m->elemres[b].nitem == o->nitem &&
                 m->elemres[b].ncomp == o->ncomp))
            b++;
        if (b >= m->nelemres)
            return gm_err_set(e, GMSS_E_ARG, "bound static part: result "
                              "block %s %s matches no block of the "
                              "spacecraft modes", o->table, o->etype);
        const gm_elemres *r = &m->elemres[b];
        if (er_streamed(r))
            return gm_err_set(e, GMSS_E_UNSUPPORTED, "bound static part: "
                              "element results %s %s are streamed "
                              "(gm_bound_sc.elem_src): the static part "
                              "needs them held", r->table, r->etype);
        const double *ltm = truncation && sc->ltm_static
                                ? sc->ltm_static[b] : NULL;
        size_t nrow = (size_t)r->nitem * (size_t)r->ncomp;
        for (size_t row = 0; row < nrow; row++) {
            int cls = bound_comp_nonlinear(r->comp[row % (size_t)r->ncomp]);
            if (cls || !isfinite(o->value[row]))
                continue; /* no bound (NAN) or a label column */
            double v = 0;
            if (ltm) /* static member load -LTM_static Rdd0 (§1.4) */
                for (int32_t i = 0; i < ni; i++)
                    v -= ltm[row + nrow * (size_t)i] * Rdd0[i];
            else
                for (int32_t q = 0; q < S; q++)
                    v += er_val(r, (size_t)q, nrow, row) * q_s0[q];
            o->value[row] += fabs(v);
            amax = fmax(amax, fabs(v));
        }
        b++;
    }
    if (added_max)
        *added_max = amax;
    /* grid results */
    size_t NP = (size_t)m->npoint;
    int absacc = truncation && sc->phi_R_pt;
    for (int32_t j = 0; j < rs->ngridres; j++) {
        gm_gridres *g = &rs->gridres[j];
        int disp = g->quantity == GM_QTY_DISPLACEMENT;
        if (!disp && !(g->quantity == GM_QTY_ACCELERATION && absacc))
            continue;
        if (disp && !gm_modeset_has_shapes(m))
            continue;
        for (int32_t p = 0; p < g->npoint; p++) {
            int32_t pm = gm_modeset_point_index(m, g->point[p].id);
            if (pm < 0)
                return gm_err_set(e, GMSS_E_ARG, "bound static part: grid "
                                  "%d is not a point of the spacecraft "
                                  "modes", g->point[p].id);
            for (int k = 0; k < 6; k++) {
                size_t pk = (size_t)pm * 6 + k;
                double v = 0;
                if (disp && truncation && sc->dtm_static)
                    /* the full static displacement -DTM_static Rdd0, the
                       truncated modes' quasi-static part included */
                    for (int32_t i = 0; i < ni; i++)
                        v -= sc->dtm_static[pk * (size_t)ni + i] * Rdd0[i];
                else if (disp)
                    for (int32_t q = 0; q < S; q++)
                        v += gm_shape_at(m, (size_t)q * NP * 6 + pk) *
                             q_s0[q];
                else /* the steady absolute acceleration phi_R Rdd0 */
                    for (int32_t i = 0; i < ni; i++)
                        v += sc->phi_R_pt[pk * (size_t)ni + i] * Rdd0[i];
                g->value[(size_t)p * 6 + k] += fabs(v);
            }
        }
    }
    return GMSS_OK;
}

/* ======================================================================
 * Issue 16: the interface force and moment as bounded items (bound.h
 * bound_interface_force; derivation in doc/bounds.md).
 * ====================================================================== */

void bound_case_rdd(const gm_bound_diag *d, gm_bound_rdd rule, int32_t k,
                    double *Rdd)
{
    rdd_of_case(d, rule, d->cd[k].cs.lv_rule, Rdd);
    for (int32_t i = 0; i < d->ni; i++) /* the dynamic residual, M0-loaded
                                           and (truncated) coupled */
        Rdd[i] = fmax(Rdd[i], fmax(d->Rdd_dyn[i], d->Rdd_cdyn[i]));
}

int bound_interface_force(const gm_bound_sc *sc, const gm_bound_opts *o,
                          gm_bound_comb sc_rule, const double *Q_s,
                          const double *M_res, const double *Rdd, double *F,
                          double *F_modal, double *F_res, gm_err *e)
{
    if (!sc || !Q_s || !M_res || !Rdd || !F || !sc->omega || !sc->m_si ||
        sc->S < 0 || sc->ni < 1 || sc->ni > GM_PAIR_MAX_NI)
        return gm_err_set(e, GMSS_E_ARG, "bound interface force: NULL "
                          "argument or bad sizes");
    int corr = sc_rule == GM_COMB_CQC || sc_rule == GM_COMB_DSC;
    if (sc_rule != GM_COMB_ABS && sc_rule != GM_COMB_RSS &&
        sc_rule != GM_COMB_WEIGHTED && !corr)
        return gm_err_set(e, GMSS_E_ARG, "bound interface force: rule %s "
                          "over spacecraft modes", bound_comb_name(sc_rule));
    if (sc_rule == GM_COMB_DSC && !(o && o->dsc_duration > 0 &&
                                    isfinite(o->dsc_duration)))
        return gm_err_set(e, GMSS_E_ARG, "bound interface force: DSC needs "
                          "the event duration (opts.dsc_duration > 0, "
                          "diag.dsc_duration of the bound run)");
    int32_t S = sc->S, ni = sc->ni;
    if (corr && S > GM_BOUND_CORR_MAX_MODES)
        return gm_err_set(e, GMSS_E_LIMIT, "bound interface force: %s over "
                          "%d spacecraft modes: at most %d",
                          bound_comb_name(sc_rule), (int)S,
                          GM_BOUND_CORR_MAX_MODES);
    int absr = sc_rule == GM_COMB_ABS;
    double *rho = NULL, *term = NULL;
    if (corr && S > 0) {
        rho = corr_matrix(sc_rule, S, sc->omega, sc->xi, o ? o->dsc_duration
                                                           : 0);
        term = malloc((size_t)S * ni * sizeof *term);
        if (!rho || !term) {
            free(rho);
            free(term);
            return gm_err_set(e, GMSS_E_NOMEM, "bound interface force: out "
                              "of memory (%s, %d modes)",
                              bound_comb_name(sc_rule), (int)S);
        }
    }
    int st = GMSS_OK;
    for (int32_t i = 0; i < ni && !st; i++) {
        if (!isfinite(Rdd[i]))
            st = gm_err_set(e, GMSS_E_ARG, "bound interface force: "
                            "Rdd[%d] = %g", i, Rdd[i]);
        for (int32_t j = 0; j < ni && !st; j++)
            if (!isfinite(M_res[i + ni * j]))
                st = gm_err_set(e, GMSS_E_ARG, "bound interface force: "
                                "M_res(%d,%d) = %g", i + 1, j + 1,
                                M_res[i + ni * j]);
    }
    double fm[GM_PAIR_MAX_NI] = {0};
    for (int32_t s = 0; s < S && !st; s++) {
        double W = 1;
        if (sc_rule == GM_COMB_WEIGHTED) {
            if (!o) {
                st = gm_err_set(e, GMSS_E_ARG, "bound interface force: "
                                "WEIGHTED without options");
                break;
            }
            st = bound_weight_eval(&o->w_sc, sc->omega[s] / TWO_PI, 0, &W,
                                   e);
            if (st) {
                gm_err_prefix(e, "bound interface force: spacecraft "
                              "weighting, mode %d: ", s + 1);
                break;
            }
        }
        double w = sc->omega[s], x = sc->xi ? sc->xi[s] : 0;
        if (!isfinite(Q_s[s]) || !(w > 0) || !isfinite(w)) {
            st = gm_err_set(e, GMSS_E_ARG, "bound interface force: "
                            "spacecraft mode %d: Q_s %g, omega %g", s + 1,
                            Q_s[s], w);
            break;
        }
        /* |omega^2 q + 2 xi omega qd| for a harmonic q of amplitude Q_s */
        double amp = w * w * sqrt(1 + 4 * x * x) * W * Q_s[s];
        for (int32_t a = 0; a < ni; a++) {
            double v = sc->m_si[s + (size_t)S * a] * amp;
            if (term)
                term[s + (size_t)S * a] = v;
            else
                fm[a] += absr ? fabs(v) : v * v;
        }
    }
    if (st) {
        free(rho);
        free(term);
        return st;
    }
    for (int32_t a = 0; a < ni; a++) {
        double mod = term ? bound_combine_corr((size_t)S, term + (size_t)S * a,
                                               rho)
                     : absr ? fm[a] : sqrt(fm[a]);
        /* || M_res,ab Rdd_b ||_b: row a of M_res (symmetric) */
        double res = trunc_term(ni, M_res + a, (size_t)ni, Rdd, absr);
        F[a] = mod + res;
        if (F_modal)
            F_modal[a] = mod;
        if (F_res)
            F_res[a] = res;
    }
    free(rho);
    free(term);
    return GMSS_OK;
}

void bound_interface_add_static(int32_t ni, const double *M_ii,
                                const double *Rdd0, double *F)
{
    for (int32_t a = 0; a < ni; a++) {
        double v = 0;
        for (int32_t b = 0; b < ni; b++)
            v += M_ii[a + (size_t)ni * b] * Rdd0[b];
        F[a] += fabs(v);
    }
}

/* ---- issue 16, session 12: the expected over-prediction ---- */

static int cmp_double(const void *a, const void *b)
{
    double x = *(const double *)a, y = *(const double *)b;
    return (x > y) - (x < y);
}

int gm_bound_overpred_eval(const gm_bound_diag *d, int32_t k,
                           const gm_bound_sc *sc, double *ratio, size_t n,
                           gm_bound_overpred *o, gm_err *e)
{
    if (!d || !sc || !o || (n > 0 && !ratio) || k < 0 || k >= d->ncase ||
        sc->S != d->S || sc->ni != d->ni)
        return gm_err_set(e, GMSS_E_ARG, "bound: over-prediction: bad "
                          "arguments (case %d of %d)", (int)k,
                          d ? (int)d->ncase : 0);
    memset(o, 0, sizeof *o);
    o->median = NAN;
    o->s = o->l = o->s_dir = -1;
    o->nitem = (int32_t)n;
    if (n > 0) {
        qsort(ratio, n, sizeof *ratio, cmp_double);
        /* the median as the bench and verify report it: element n / 2 */
        o->median = ratio[n / 2];
    }
    const gm_bound_case_diag *cd = &d->cd[k];
    if (!d->Q_massive || !cd->Q_s)
        return GMSS_OK;
    double best = 0;
    for (int32_t s = 0; s < d->S; s++) {
        double qm = d->Q_massive[s];
        if (!(qm > 0))
            continue;
        double share = 0;
        int32_t dir = -1;
        for (int32_t i = 0; i < d->ni; i++) {
            double Mii = sc->M_ii[(size_t)i * d->ni + i];
            double m = sc->m_si[(size_t)i * d->S + s];
            if (Mii > 0 && m * m / Mii > share) {
                share = m * m / Mii;
                dir = i;
            }
        }
        if (share < GM_BOUND_MASSIVE_SHARE)
            continue;
        double r = cd->Q_s[s] / qm;
        if (share * r > best) {
            best = share * r;
            o->s = s;
            o->s_ratio = r;
            o->s_share = share;
            o->s_dir = dir;
            o->f_s_hz = sc->omega[s] / (2 * M_PI);
        }
    }
    if (o->s >= 0 && cd->dom_l && cd->dom_frac) {
        int32_t l = cd->dom_l[(size_t)o->s * GM_BOUND_NDOM];
        if (l >= 0 && l < d->L) {
            o->l = l;
            o->l_frac = cd->dom_frac[(size_t)o->s * GM_BOUND_NDOM];
            o->l_rigid = l == d->rigid_col;
            o->f_l_hz = o->l_rigid ? 0 : d->omega1[l] / (2 * M_PI);
        }
    }
    return GMSS_OK;
}

/* ---- issue 16, session 13: the dominant term, per part (bound.h
 * gm_bound_pair_terms_eval; doc/conservatism.md "Per-term measurement") */

int gm_bound_pair_terms_eval(const gm_bound_diag *d, int32_t k,
                             const gm_bound_sc *sc,
                             const struct gm_tr_coupled *cp,
                             const double *F, size_t ldf, double dt,
                             size_t nt, int32_t s, int32_t l,
                             gm_bound_pair_terms *o, gm_err *e)
{
    if (!d || !sc || !cp || !F || !o || k < 0 || k >= d->ncase || s < 0 ||
        s >= d->S || l < 0 || l >= d->L || sc->S != d->S ||
        sc->ni != d->ni || cp->L != (size_t)d->L || cp->S != (size_t)d->S ||
        cp->ni != (size_t)d->ni || ldf < cp->L || nt < 2 || !(dt > 0) ||
        !d->is_rigid || !d->cd[k].Q_sl)
        return gm_err_set(e, GMSS_E_ARG, "bound: pair terms: bad arguments "
                          "(case %d, mode %d, LV term %d)", (int)k,
                          (int)s + 1, (int)l + 1);
    const int32_t S = d->S, L = d->L, ni = d->ni;
    const gm_bound_case_diag *cd = &d->cd[k];
    int rigid = d->is_rigid[l] != 0;
    o->Q_case = cd->Q_sl[s + (size_t)S * l];
    o->Q_paper = o->Q_exact = o->Q_forced = NAN;
    o->R = o->mu = o->v0 = NAN;
    o->f_peak_hz = 0;
    /* m_is and Psi_l^T m_is */
    double m_is[GM_PAIR_MAX_NI];
    for (int32_t i = 0; i < ni; i++)
        m_is[i] = sc->m_si[s + (size_t)S * i];
    if (!rigid && d->one_plus_Ml && d->omega1 && d->xi1 && d->w1v0) {
        double g = 0;
        for (int32_t i = 0; i < ni; i++)
            g += cp->Psi[(size_t)i + cp->ldpsi * l] * m_is[i];
        gm_pair_params p;
        double opM = d->one_plus_Ml[l];
        p.M_l = opM - 1;
        p.m_sl = g * g;
        p.mu = p.m_sl / opM;
        p.omega1 = d->omega1[l];
        p.xi1 = d->xi1[l];
        p.omega2 = sc->omega[s];
        p.xi2 = sc->xi[s];
        p.R = p.omega1 / p.omega2;
        o->R = p.R;
        o->mu = p.mu;
        o->v0 = p.omega1 > 0 ? d->w1v0[l] / p.omega1 : NAN;
        o->f_peak_hz = d->f_peak_hz ? d->f_peak_hz[l] : 0;
        double qp, qe;
        if (isfinite(o->v0) &&
            pair_q_sl(&p, o->v0, GM_PAIR_PAPER, &qp, NULL) == GMSS_OK &&
            pair_q_sl(&p, o->v0, GM_PAIR_EXACT, &qe, NULL) == GMSS_OK) {
            /* a cluster head's Q_sl uses the cluster's parameters: these
               are then not its parts (PT-1 needs one mode) */
            double tol = 1e-9 * fmax(fabs(o->Q_case), DBL_MIN);
            int same = cd->cs.form == GM_BFORM_PAPER
                           ? fabs(qp - o->Q_case) <= tol
                       : cd->cs.form == GM_BFORM_EXACT
                           ? fabs(qe - o->Q_case) <= tol
                           : 1;
            if (same) {
                o->Q_paper = qp;
                o->Q_exact = qe;
            }
        }
    }
    if (cp->K_bb)
        return GMSS_OK; /* multi-point interface: no one-mode residual */
    /* PT-1: the pair alone under F_l(t) */
    int32_t n = 0;
    int32_t *cols = gm_calloc_array((size_t)L, sizeof *cols);
    if (!cols)
        return gm_err_set(e, GMSS_E_NOMEM, "out of memory");
    for (int32_t j = 0; j < L; j++)
        if (rigid ? d->is_rigid[j] != 0 : j == l)
            cols[n++] = j;
    double *Fs = gm_calloc_array((size_t)n * nt, sizeof(double));
    double *Psi = gm_calloc_array((size_t)n * ni, sizeof(double));
    double *Om = gm_calloc_array((size_t)n, sizeof(double));
    double *xl = gm_calloc_array((size_t)n, sizeof(double));
    int st = GMSS_OK;
    if (!Fs || !Psi || !Om || !xl)
        st = gm_err_set(e, GMSS_E_NOMEM, "out of memory");
    if (!st) {
        for (int32_t j = 0; j < n; j++) {
            int32_t c = cols[j];
            Om[j] = cp->Omega_l[c];
            xl[j] = cp->xi_l[c];
            for (int32_t i = 0; i < ni; i++)
                Psi[(size_t)i + (size_t)ni * j] =
                    cp->Psi[(size_t)i + cp->ldpsi * c];
            for (size_t t = 0; t < nt; t++)
                Fs[(size_t)j + (size_t)n * t] = F[(size_t)c + ldf * t];
        }
        double Mii[GM_PAIR_MAX_NI * GM_PAIR_MAX_NI];
        for (int32_t a = 0; a < ni; a++)
            for (int32_t b = 0; b < ni; b++)
                Mii[a + (size_t)ni * b] =
                    d->M_res[a + (size_t)ni * b] + m_is[a] * m_is[b];
        gm_tr_coupled sub = {0};
        sub.S = 1;
        sub.L = (size_t)n;
        sub.ni = (size_t)ni;
        sub.omega_s = &sc->omega[s];
        sub.xi_s = &sc->xi[s];
        sub.m_si = m_is;
        sub.ldmsi = 1;
        sub.M_ii = Mii;
        sub.Omega_l = Om;
        sub.xi_l = xl;
        sub.Psi = Psi;
        sub.ldpsi = (size_t)ni;
        sub.M0 = cp->M0;
        sub.start = cp->start;
        double pq = 0;
        st = gm_tr_coupled_run(&sub, dt, nt, Fs, (size_t)n, NULL, &pq, NULL,
                               NULL, NULL, NULL, e);
        if (!st)
            o->Q_forced = pq;
        else
            gm_err_prefix(e, "bound: pair terms, mode %d with LV term %d "
                          "alone: ", (int)s + 1, (int)l + 1);
    }
    free(cols);
    free(Fs);
    free(Psi);
    free(Om);
    free(xl);
    return st;
}
