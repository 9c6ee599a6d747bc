/* v0fit.c — v0n from physical interface histories, v0l by;
 * see v0fit.h.
 *
 * Read top to bottom: the unit free-decay acceleration and the synthesised
 * history, spectra of DOF histories, the Levenberg–Marquardt fit on
 * the log spectra, the envelope scaling, [R-31].
 */
#include "v0fit.h"

#include <float.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "lapack.h"
#include "modeset.h"
#include "pair.h" /* GM_PAIR_MAX_NI */
#include "srs.h"

#define TWO_PI 6.283185307179586476925

/* ======================================================================
 * [R-30]
 * ====================================================================== */

/* Acceleration of a unit-mass SDOF (w, xi) released from rest with unit
 * velocity:  -w e^{-xi w t} (a sin wd t + b cos wd t) . */
static double unit_acc(double w, double xi, double t)
{
    double s = sqrt(1 - xi * xi), wd = w * s;
    double a = (1 - 2 * xi * xi) / s, b = 2 * xi;
    return -w * exp(-xi * w * t) * (a * sin(wd * t) + b * cos(wd * t));
}

void v0fit_synth(int32_t N, int32_t ni, const double *omega,
                 const double *xi, const double *phi, const double *v0n,
                 int64_t nt, double dt, double *out)
{
    memset(out, 0, (size_t)ni * (size_t)nt * sizeof *out);
    for (int32_t n = 0; n < N; n++) {
        if (v0n[n] == 0 || omega[n] < TWO_PI * GM_V0FIT_RIGID_HZ)
            continue;
        const double *p = phi + (size_t)ni * n;
        for (int64_t k = 0; k < nt; k++) {
            double g = v0n[n] * unit_acc(omega[n], xi[n], (double)k * dt);
            for (int32_t i = 0; i < ni; i++)
                out[i + (size_t)ni * k] += p[i] * g;
        }
    }
}

int v0fit_lv(int32_t N, const double *omega, const double *v0n, int32_t L,
             const double *V, int64_t ldv, double *w1v0, gm_err *e)
{
    if (N < 1 || L < 0 || ldv < N || !omega || !v0n || !w1v0 ||
        (L > 0 && !V))
        return gm_err_set(e, GMSS_E_ARG, "v0fit: [R-31]: bad arguments (N %d,"
                          " L %d, ldv %lld)", N, L, (long long)ldv);
    for (int32_t l = 0; l < L; l++) {
        double s = 0;
        for (int32_t n = 0; n < N; n++) {
            double v = V[n + (size_t)ldv * l] * omega[n] * v0n[n];
            s += v * v;
        }
        w1v0[l] = sqrt(s); /* */
    }
    return GMSS_OK;
}

/* ======================================================================
 * Spectra
 * ====================================================================== */

typedef struct fitctx {
    const gm_v0fit_input *in;
    int32_t N, ni, K, M;     /* M fitted modes */
    int32_t *mode;           /* [M] mode index of fitted mode m */
    const double *f;         /* [K] */
    int64_t npad;
    int32_t P;               /* used points */
    int32_t *pt;             /* [P] point index i + ni*k */
    double *logS;            /* [P] log of the given spectrum */
    double *A2;              /* P x M, A_pm^2 (model) */
    double *hist;            /* ni x nt work, [i*nt + k] (SRS layout) */
    double *syn;             /* ni x nt work, [i + ni*k] */
    double *Strue;           /* ni x K */
    double *v0all;           /* [N] */
    double *sg;              /* [M] sign of fitted mode m (+1 / -1) */
    double *G;               /* M x nt unit responses, NULL when too big */
    int32_t nunder;
} fitctx;

/* Pseudo-acceleration SRS of ni histories h[i*nt + k] into out[i + ni*k]. */
static int spectra(fitctx *c, const double *h, int32_t nsig, double *out,
                   gm_err *e)
{
    double *tmp = gm_calloc_array((size_t)nsig * (size_t)c->K, sizeof *tmp);
    if (!tmp)
        return gm_err_set(e, GMSS_E_NOMEM, "v0fit: out of memory (spectra)");
    int32_t nu = 0;
    int st = gm_srs_batch(h, c->in->nt, nsig, c->in->nt, c->in->dt, c->npad,
                          c->f, c->K, c->in->xi_srs, GM_SRS_PSEUDO, NULL, tmp,
                          NULL, c->K, NULL, &nu, c->in->nthreads, e);
    c->nunder = nu;
    for (int32_t s = 0; !st && s < nsig; s++)
        for (int32_t k = 0; k < c->K; k++)
            out[s + (size_t)nsig * k] = tmp[(size_t)s * c->K + k];
    free(tmp);
    return st;
}

/* The true spectrum of the synthesised history for v0 = sqrt(e^theta). */
static int true_spectrum(fitctx *c, const double *theta, gm_err *e)
{
    const gm_v0fit_input *in = c->in;
    memset(c->v0all, 0, (size_t)c->N * sizeof *c->v0all);
    for (int32_t m = 0; m < c->M; m++)
        c->v0all[c->mode[m]] = c->sg[m] * sqrt(exp(theta[m]));
    if (c->G) { /* the stored unit responses */
        memset(c->syn, 0, (size_t)c->ni * (size_t)in->nt * sizeof *c->syn);
        for (int32_t m = 0; m < c->M; m++) {
            int32_t n = c->mode[m];
            const double *p = in->phi + (size_t)c->ni * n;
            const double *gm = c->G + (size_t)m * in->nt;
            double v = c->v0all[n];
            for (int64_t k = 0; k < in->nt; k++)
                for (int32_t i = 0; i < c->ni; i++)
                    c->syn[i + (size_t)c->ni * k] += p[i] * v * gm[k];
        }
    } else {
        v0fit_synth(c->N, c->ni, in->omega, in->xi, in->phi, c->v0all,
                    in->nt, in->dt, c->syn);
    }
    for (int32_t i = 0; i < c->ni; i++)
        for (int64_t k = 0; k < in->nt; k++)
            c->hist[(size_t)i * in->nt + k] = c->syn[i + (size_t)c->ni * k];
    return spectra(c, c->hist, c->ni, c->Strue, e);
}

/* ======================================================================
 * Levenberg–Marquardt on the log spectra
 * ====================================================================== */

/* Model spectrum squared at point p, and residuals / Jacobian. */
static void model_eval(const fitctx *c, const double *theta, double *r,
                       double *J, const double *Strue)
{
    for (int32_t p = 0; p < c->P; p++) {
        const double *a = c->A2 + (size_t)p * c->M;
        double s2 = 0;
        for (int32_t m = 0; m < c->M; m++)
            s2 += exp(theta[m]) * a[m];
        double ls = Strue ? log(fmax(Strue[c->pt[p]], DBL_MIN))
                          : 0.5 * log(fmax(s2, DBL_MIN));
        r[p] = ls - c->logS[p];
        if (J)
            for (int32_t m = 0; m < c->M; m++)
                J[(size_t)p * c->M + m] =
                    s2 > 0 ? 0.5 * exp(theta[m]) * a[m] / s2 : 0;
    }
}

/* Misfit with points below the given spectrum weighted 1 + rho. */
static double pen_cost(int32_t P, const double *r, double rho)
{
    double s = 0;
    for (int32_t p = 0; p < P; p++)
        s += r[p] * r[p] * (r[p] < 0 ? 1 + rho : 1);
    return s;
}

static double cost(int32_t P, const double *r)
{
    double s = 0;
    for (int32_t p = 0; p < P; p++)
        s += r[p] * r[p];
    return s;
}

/* One damped Gauss–Newton step: (J'J + lam diag(J'J) + eps I) d = -J'r. */
static int lm_step(const fitctx *c, const double *J, const double *r,
                   double lam, double *H, double *g, gm_lapack_int *ipiv,
                   double *d)
{
    int32_t M = c->M, P = c->P;
    memset(H, 0, (size_t)M * M * sizeof *H);
    memset(g, 0, (size_t)M * sizeof *g);
    for (int32_t p = 0; p < P; p++) {
        const double *j = J + (size_t)p * M;
        for (int32_t a = 0; a < M; a++) {
            if (j[a] == 0)
                continue;
            g[a] += j[a] * r[p];
            for (int32_t b = 0; b <= a; b++)
                H[a + (size_t)M * b] += j[a] * j[b];
        }
    }
    double dmax = 0;
    for (int32_t a = 0; a < M; a++)
        dmax = fmax(dmax, H[a + (size_t)M * a]);
    for (int32_t a = 0; a < M; a++) {
        for (int32_t b = 0; b < a; b++)
            H[b + (size_t)M * a] = H[a + (size_t)M * b];
        H[a + (size_t)M * a] += lam * H[a + (size_t)M * a] +
                                1e-10 * fmax(dmax, 1e-300) + 1e-300;
        d[a] = -g[a];
    }
    gm_lapack_int n = M, one = 1, info = 0;
    dgesv_(&n, &one, H, &n, ipiv, d, &n, &info);
    return info == 0 ? 0 : -1;
}

/* ======================================================================
 * The fit
 * ====================================================================== */

void v0fit_free(gm_v0fit *f)
{
    if (!f)
        return;
    free(f->v0n);
    free(f->fitted);
    free(f->sign);
    free(f->f_hz);
    free(f->S_given);
    free(f->S_syn);
    memset(f, 0, sizeof *f);
}

static int check_input(const gm_v0fit_input *in, gm_err *e)
{
    if (!in || !in->omega || !in->xi || !in->phi || !in->acc)
        return gm_err_set(e, GMSS_E_ARG, "v0fit: NULL argument");
    if (in->N < 1 || in->ni < 1 || in->ni > GM_PAIR_MAX_NI || in->nt < 2 ||
        !(in->dt > 0) || !isfinite(in->dt) || in->nfreq < 0 ||
        in->nfreq == 1 || in->nfreq > GM_V0FIT_MAX_NFREQ)
        return gm_err_set(e, GMSS_E_ARG, "v0fit: bad sizes (N %d, n_i %d, "
                          "%lld samples at dt %.6g, %d frequencies)", in->N,
                          in->ni, (long long)in->nt, in->dt, in->nfreq);
    if (in->N > GM_V0FIT_MAX_MODES)
        return gm_err_set(e, GMSS_E_LIMIT, "v0fit: %d modes, at most %d",
                          in->N, GM_V0FIT_MAX_MODES);
    if (!(in->xi_srs >= 0 && in->xi_srs < 1))
        return gm_err_set(e, GMSS_E_ARG, "v0fit: spectrum damping %.17g "
                          "outside [0, 1)", in->xi_srs);
    if (!(in->f_lo >= 0) || !(in->f_hi >= 0) || !isfinite(in->f_hi) ||
        ((in->f_lo > 0 || in->f_hi > 0) && !(in->f_hi > in->f_lo)))
        return gm_err_set(e, GMSS_E_ARG, "v0fit: frequency range %.6g .. "
                          "%.6g Hz", in->f_lo, in->f_hi);
    for (int32_t n = 0; n < in->N; n++) {
        if (!(in->omega[n] >= 0) || !isfinite(in->omega[n]) ||
            !(in->xi[n] >= 0 && in->xi[n] < 1))
            return gm_err_set(e, GMSS_E_ARG, "v0fit: mode %d: omega %.17g, "
                              "xi %.17g (need omega >= 0 finite, 0 <= xi < "
                              "1)", n + 1, in->omega[n], in->xi[n]);
        for (int32_t i = 0; i < in->ni; i++)
            if (!isfinite(in->phi[i + (size_t)in->ni * n]))
                return gm_err_set(e, GMSS_E_ARG, "v0fit: mode %d: interface "
                                  "shape DOF %d is not finite", n + 1, i + 1);
    }
    for (int64_t k = 0; k < in->nt; k++)
        for (int32_t i = 0; i < in->ni; i++)
            if (!isfinite(in->acc[i + (size_t)in->ni * k]))
                return gm_err_set(e, GMSS_E_ARG, "v0fit: interface history "
                                  "DOF %d, sample %lld (t = %.6g s) is not "
                                  "finite", i + 1, (long long)k,
                                  (double)k * in->dt);
    return GMSS_OK;
}

int v0fit_run(const gm_v0fit_input *in, gm_v0fit *out, gm_err *e)
{
    if (!out)
        return gm_err_set(e, GMSS_E_ARG, "v0fit: NULL argument");
    memset(out, 0, sizeof *out);
    int st = check_input(in, e);
    if (st)
        return st;
    int32_t N = in->N, ni = in->ni;
    int32_t K = in->nfreq ? in->nfreq : GM_V0FIT_NFREQ;
    fitctx c;
    memset(&c, 0, sizeof c);
    c.in = in;
    c.N = N;
    c.ni = ni;
    c.K = K;
    double *theta = NULL, *r = NULL, *J = NULL, *H = NULL, *g = NULL,
           *d = NULL, *tn = NULL, *rn = NULL, *unit = NULL, *Su = NULL;
    gm_lapack_int *ipiv = NULL;

    /* frequency grid */
    double fmode_lo = INFINITY, fmode_hi = 0;
    for (int32_t n = 0; n < N; n++)
        if (in->omega[n] >= TWO_PI * GM_V0FIT_RIGID_HZ) {
            fmode_lo = fmode_lo < in->omega[n] / TWO_PI ? fmode_lo : in->omega[n] / TWO_PI;
            fmode_hi = fmode_hi > in->omega[n] / TWO_PI ? fmode_hi : in->omega[n] / TWO_PI;
        }
    if (!(fmode_hi > 0))
        return gm_err_set(e, GMSS_E_ARG, "v0fit: no elastic mode (all %d "
                          "modes below %.6g Hz): nothing to fit [R-30]", N,
                          GM_V0FIT_RIGID_HZ);
    double flo = in->f_lo, fhi = in->f_hi;
    if (!(flo > 0 || fhi > 0)) {
        flo = 0.5 * fmode_lo;
        fhi = fmin(2 * fmode_hi, 1 / (10 * in->dt));
        if (!(fhi > flo))
            return gm_err_set(e, GMSS_E_ARG, "v0fit: the lowest elastic mode "
                              "(%.6g Hz) is above the sampling limit %.6g Hz "
                              "(10 samples per cycle at dt %.6g s)", fmode_lo,
                              1 / (10 * in->dt), in->dt);
    }
    out->N = N;
    out->ni = ni;
    out->nfreq = K;
    out->v0n = calloc((size_t)N, sizeof *out->v0n);
    out->fitted = calloc((size_t)N, sizeof *out->fitted);
    out->sign = calloc((size_t)N, sizeof *out->sign);
    out->f_hz = calloc((size_t)K, sizeof *out->f_hz);
    out->S_given = gm_calloc_array((size_t)ni * K, sizeof *out->S_given);
    out->S_syn = gm_calloc_array((size_t)ni * K, sizeof *out->S_syn);
    c.mode = calloc((size_t)N, sizeof *c.mode);
    c.pt = gm_calloc_array((size_t)ni * K, sizeof *c.pt);
    c.logS = gm_calloc_array((size_t)ni * K, sizeof *c.logS);
    c.hist = gm_calloc_array((size_t)ni * (size_t)in->nt, sizeof *c.hist);
    c.syn = gm_calloc_array((size_t)ni * (size_t)in->nt, sizeof *c.syn);
    c.Strue = gm_calloc_array((size_t)ni * K, sizeof *c.Strue);
    c.v0all = calloc((size_t)N, sizeof *c.v0all);
    if (!out->v0n || !out->fitted || !out->sign || !out->f_hz || !out->S_given ||
        !out->S_syn || !c.mode || !c.pt || !c.logS || !c.hist || !c.syn ||
        !c.Strue || !c.v0all) {
        st = gm_err_set(e, GMSS_E_NOMEM, "v0fit: out of memory");
        goto done;
    }
    if ((st = gm_srs_logspace(flo, fhi, K, out->f_hz, e)))
        goto done;
    c.f = out->f_hz;
    c.npad = gm_srs_default_pad(flo, in->dt);
    if (c.npad < 0) {
        st = gm_err_set(e, (int)c.npad, "v0fit: spectrum padding for %.6g Hz "
                        "at dt %.6g s", flo, in->dt);
        goto done;
    }

    /* the given spectra */
    for (int32_t i = 0; i < ni; i++)
        for (int64_t k = 0; k < in->nt; k++)
            c.hist[(size_t)i * in->nt + k] = in->acc[i + (size_t)ni * k];
    if ((st = spectra(&c, c.hist, ni, out->S_given, e)))
        goto done;
    out->nunder = c.nunder;
    for (int32_t p = 0; p < ni * K; p++) {
        if (out->S_given[p] > 0 && isfinite(out->S_given[p])) {
            c.logS[c.P] = log(out->S_given[p]);
            c.pt[c.P++] = p;
        } else {
            out->nskipped++;
        }
    }
    if (c.P == 0) {
        st = gm_err_set(e, GMSS_E_ARG, "v0fit: the given interface "
                        "accelerations have a zero spectrum at every one of "
                        "the %d frequencies %.6g .. %.6g Hz: nothing to "
                        "envelope", K, flo, fhi);
        goto done;
    }

    /* fitted modes: elastic, on the grid, with an interface shape */
    for (int32_t n = 0; n < N; n++) {
        double fn = in->omega[n] / TWO_PI, pm = 0;
        for (int32_t i = 0; i < ni; i++)
            pm = fmax(pm, fabs(in->phi[i + (size_t)ni * n]));
        if (in->omega[n] >= TWO_PI * GM_V0FIT_RIGID_HZ && fn >= flo &&
            fn <= fhi && pm > 0) {
            c.mode[c.M++] = n;
            out->fitted[n] = 1;
        }
    }
    out->nfixed = N - c.M;
    if (c.M == 0) {
        st = gm_err_set(e, GMSS_E_ARG, "v0fit: no mode can be fitted: none "
                        "is elastic with a nonzero interface shape inside "
                        "%.6g .. %.6g Hz", flo, fhi);
        goto done;
    }

    /* unit spectra A_ink = |phi_in| SRS(unit response of mode n)(f_k),
     * modes in chunks of 64 signals */
    int32_t M = c.M, P = c.P;
    c.A2 = gm_calloc_array((size_t)P * M, sizeof *c.A2);
    Su = gm_calloc_array((size_t)64 * K, sizeof *Su);
    unit = gm_calloc_array((size_t)64 * (size_t)in->nt, sizeof *unit);
    if (!c.A2 || !Su || !unit) {
        st = gm_err_set(e, GMSS_E_NOMEM, "v0fit: out of memory (%d modes x "
                        "%d points)", M, P);
        goto done;
    }
    for (int32_t m0 = 0; m0 < M && !st; m0 += 64) {
        int32_t nb = M - m0 < 64 ? M - m0 : 64;
        for (int32_t b = 0; b < nb; b++) {
            int32_t n = c.mode[m0 + b];
            for (int64_t k = 0; k < in->nt; k++)
                unit[(size_t)b * in->nt + k] =
                    unit_acc(in->omega[n], in->xi[n], (double)k * in->dt);
        }
        if ((st = spectra(&c, unit, nb, Su, e)))
            break;
        for (int32_t b = 0; b < nb; b++) {
            int32_t n = c.mode[m0 + b];
            for (int32_t p = 0; p < P; p++) {
                int32_t i = c.pt[p] % ni, k = c.pt[p] / ni;
                double a = fabs(in->phi[i + (size_t)ni * n]) *
                           Su[b + (size_t)nb * k];
                c.A2[(size_t)p * M + m0 + b] = a * a;
            }
        }
    }
    if (st)
        goto done;
    /* unit responses kept for the true spectra when they fit 256 MiB */
    if ((double)M * (double)in->nt <= 32.0 * 1024 * 1024 &&
        (c.G = gm_calloc_array((size_t)M * (size_t)in->nt, sizeof *c.G)))
        for (int32_t m = 0; m < M; m++)
            for (int64_t k = 0; k < in->nt; k++)
                c.G[(size_t)m * in->nt + k] = unit_acc(
                    in->omega[c.mode[m]], in->xi[c.mode[m]], (double)k * in->dt);
    for (int32_t p = 0; p < P; p++) {
        double s = 0;
        for (int32_t m = 0; m < M; m++)
            s += c.A2[(size_t)p * M + m];
        if (!(s > 0)) {
            int32_t i = c.pt[p] % ni, k = c.pt[p] / ni;
            st = gm_err_set(e, GMSS_E_NUMERIC, "v0fit: interface DOF %d: no "
                            "fitted mode moves it, but its given spectrum at "
                            "%.6g Hz is %.6g: no v0n envelopes it", i + 1,
                            out->f_hz[k], out->S_given[c.pt[p]]);
            goto done;
        }
    }

    c.sg = malloc((size_t)M * sizeof *c.sg);
    theta = calloc((size_t)M, sizeof *theta);
    tn = calloc((size_t)M, sizeof *tn);
    d = calloc((size_t)M, sizeof *d);
    g = calloc((size_t)M, sizeof *g);
    ipiv = calloc((size_t)M, sizeof *ipiv);
    H = gm_calloc_array((size_t)M * M, sizeof *H);
    r = calloc((size_t)P, sizeof *r);
    rn = calloc((size_t)P, sizeof *rn);
    J = gm_calloc_array((size_t)P * M, sizeof *J);
    if (!c.sg || !theta || !tn || !d || !g || !ipiv || !H || !r || !rn ||
        !J) {
        st = gm_err_set(e, GMSS_E_NOMEM, "v0fit: out of memory (fit)");
        goto done;
    }
    /* start: each mode alone matches the given spectrum at the grid point
     * nearest its frequency, on the DOF it moves most */
    double tmax = -INFINITY;
    for (int32_t m = 0; m < M; m++)
        c.sg[m] = 1;
    for (int32_t m = 0; m < M; m++) {
        int32_t n = c.mode[m], kb = 0, ib = 0;
        double fn = in->omega[n] / TWO_PI;
        for (int32_t k = 1; k < K; k++)
            if (fabs(log(out->f_hz[k] / fn)) < fabs(log(out->f_hz[kb] / fn)))
                kb = k;
        for (int32_t i = 1; i < ni; i++)
            if (fabs(in->phi[i + (size_t)ni * n]) >
                fabs(in->phi[ib + (size_t)ni * n]))
                ib = i;
        double a2 = 0, s = out->S_given[ib + (size_t)ni * kb];
        for (int32_t p = 0; p < P; p++)
            if (c.pt[p] == ib + ni * kb)
                a2 = c.A2[(size_t)p * M + m];
        theta[m] = a2 > 0 && s > 0 ? log(s * s / a2) : 0;
        tmax = fmax(tmax, theta[m]);
    }
    /* modes the data do not see drift down; keep them above e^-80 of the
     * largest start (v0 ratio ~4e-18: numerically absent) */
    double tfloor = tmax - 80;
    for (int32_t m = 0; m < M; m++)
        theta[m] = fmax(theta[m], tfloor);

    /* step 1a: model residual to convergence */
    double lam = 1e-3;
    model_eval(&c, theta, r, J, NULL);
    double f0 = cost(P, r);
    for (int it = 0; it < GM_V0FIT_MODEL_ITER; it++) {
        out->iters_model = it + 1;
        if (lm_step(&c, J, r, lam, H, g, ipiv, d)) {
            lam *= 10;
            continue;
        }
        for (int32_t m = 0; m < M; m++)
            tn[m] = fmax(theta[m] + fmax(fmin(d[m], 20), -20), tfloor);
        model_eval(&c, tn, rn, NULL, NULL);
        double f1 = cost(P, rn);
        if (f1 < f0) {
            double rel = (f0 - f1) / fmax(f0, 1e-300);
            memcpy(theta, tn, (size_t)M * sizeof *theta);
            model_eval(&c, theta, r, J, NULL);
            f0 = f1;
            lam = fmax(lam / 3, 1e-9);
            if (rel < 1e-10)
                break;
        } else {
            lam *= 4;
            if (lam > 1e12)
                break;
        }
    }
    /* step 1b: true residual (SRS of the superposed history), model
     * Jacobian, a step kept only when the true misfit falls; then the
     * envelope pushed in by a one-sided penalty on points below the given
     * spectrum (weight 1 + rho, rho = 0, 10, 100, 1000) so that step 2's
     * single factor has little left to do */
    double f_ls = 0;
    if ((st = true_spectrum(&c, theta, e)))
        goto done;
    model_eval(&c, theta, r, NULL, c.Strue);
    static const double rhos[4] = {0, 10, 100, 1000};
    int signs_done = 0;
    for (int ph = 0; ph < 4; ph++) {
        double rho = rhos[ph], wlo = sqrt(1 + rho);
        f0 = pen_cost(P, r, rho);
        lam = 1e-2;
        for (int it = 0; it < GM_V0FIT_TRUE_ITER; it++) {
            out->iters_true++;
            model_eval(&c, theta, rn, J, NULL); /* Jacobian only */
            for (int32_t p = 0; p < P; p++) /* penalised rows */
                if (r[p] < 0 && rho > 0) {
                    rn[p] = r[p] * wlo;
                    for (int32_t m = 0; m < M; m++)
                        J[(size_t)p * M + m] *= wlo;
                } else {
                    rn[p] = r[p];
                }
            if (lm_step(&c, J, rn, lam, H, g, ipiv, d)) {
                lam *= 10;
                continue;
            }
            for (int32_t m = 0; m < M; m++)
                tn[m] = fmax(theta[m] + fmax(fmin(d[m], 20), -20), tfloor);
            if ((st = true_spectrum(&c, tn, e)))
                goto done;
            model_eval(&c, tn, rn, NULL, c.Strue);
            double f1 = pen_cost(P, rn, rho);
            if (f1 < f0) {
                double rel = (f0 - f1) / fmax(f0, 1e-300);
                memcpy(theta, tn, (size_t)M * sizeof *theta);
                memcpy(r, rn, (size_t)P * sizeof *r);
                f0 = f1;
                lam = fmax(lam / 3, 1e-9);
                if (rel < 1e-8)
                    break;
            } else {
                lam *= 4;
                if (lam > 1e8)
                    break;
            }
        }
        if (ph == 0 && !signs_done) {
            /* relative signs of the modes (the superposition depends on
             * them; the SRS does not see a global sign, so mode 1 stays
             * +): flip one at a time, keep a flip that lowers the true
             * misfit, then fit the amplitudes again */
            int changed = 0;
            for (int pass = 0; pass < 2; pass++) {
                int any = 0;
                for (int32_t m = 1; m < M; m++) {
                    c.sg[m] = -c.sg[m];
                    if ((st = true_spectrum(&c, theta, e)))
                        goto done;
                    model_eval(&c, theta, rn, NULL, c.Strue);
                    double f1 = cost(P, rn);
                    out->iters_true++;
                    if (f1 < f0 * (1 - 1e-9)) {
                        f0 = f1;
                        memcpy(r, rn, (size_t)P * sizeof *r);
                        any = changed = 1;
                    } else {
                        c.sg[m] = -c.sg[m];
                    }
                }
                if (!any)
                    break;
            }
            signs_done = 1;
            if (changed) {
                ph--; /* the amplitudes again, signs fixed */
                continue;
            }
        }
        if (ph == 0)
            f_ls = cost(P, r);
    }
    f0 = f_ls;
    out->rms_log_ls = sqrt(f0 / P);

    /* step 2: the envelope enforced by one scale factor (the SRS is
     * homogeneous of degree 1 in v0) */
    if ((st = true_spectrum(&c, theta, e)))
        goto done;
    double scale = 0;
    for (int32_t p = 0; p < P; p++) {
        int32_t q = c.pt[p];
        if (!(c.Strue[q] > 0)) {
            st = gm_err_set(e, GMSS_E_NUMERIC, "v0fit: interface DOF %d: the "
                            "synthesised spectrum is 0 at %.6g Hz where the "
                            "given one is %.6g", q % ni + 1,
                            out->f_hz[q / ni], out->S_given[q]);
            goto done;
        }
        scale = fmax(scale, out->S_given[q] / c.Strue[q]);
    }
    out->envelope_scale = scale;
    for (int32_t m = 0; m < M; m++)
    {
        out->v0n[c.mode[m]] = scale * sqrt(exp(theta[m]));
        out->sign[c.mode[m]] = (int32_t)c.sg[m];
    }
    double s2 = 0, rmin = INFINITY, rmax = 0;
    for (int32_t q = 0; q < ni * K; q++)
        out->S_syn[q] = scale * c.Strue[q];
    for (int32_t p = 0; p < P; p++) {
        int32_t q = c.pt[p];
        double ratio = out->S_syn[q] / out->S_given[q];
        rmin = fmin(rmin, ratio);
        rmax = fmax(rmax, ratio);
        s2 += log(ratio) * log(ratio);
    }
    out->rms_log = sqrt(s2 / P);
    out->min_ratio = rmin;
    out->max_ratio = rmax;
done:
    free(theta);
    free(tn);
    free(d);
    free(g);
    free(ipiv);
    free(H);
    free(r);
    free(rn);
    free(J);
    free(unit);
    free(Su);
    free(c.A2);
    free(c.mode);
    free(c.pt);
    free(c.logS);
    free(c.hist);
    free(c.syn);
    free(c.Strue);
    free(c.v0all);
    free(c.sg);
    free(c.G);
    if (st)
        v0fit_free(out);
    return st;
}
