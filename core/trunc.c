/* core/trunc — the coupled dynamic residual of a truncated spacecraft
 * (trunc.h; doc/bounds.md "Truncated spacecraft: the coupled dynamic
 * residual"). */
#include "trunc.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "pair.h"
#include "srs.h"

#ifndef M_PI
#define M_PI 3.14159265358979323846
#endif

int gm_trunc_coupled_dyn(const gm_tr_coupled *cp, double dt, int64_t nt,
                         const double *F, double detune, double f0_hz,
                         double xi, double step, int32_t nfreq_max,
                         int max_threads, double *A, double *A_hz,
                         double *A_alpha, gm_err *e)
{
    if (!cp || !F || !A || !A_hz || !A_alpha || !cp->Psi || cp->ni < 1 ||
        cp->ni > GM_PAIR_MAX_NI || cp->L < 1 || nt < 2 || !(dt > 0) ||
        !(detune >= 0 && detune < 1) || !(step > 0) || nfreq_max < 2)
        return gm_err_set(e, GMSS_E_ARG, "truncation, coupled dynamic "
                          "residual: NULL argument or bad sizes");
    size_t ni = cp->ni, L = cp->L, S = cp->S, n = L + S;
    for (size_t i = 0; i < ni; i++)
        A[i] = A_hz[i] = A_alpha[i] = 0;
    double fN = 0.5 / dt;
    if (!(f0_hz > 0) || f0_hz >= fN)
        return GMSS_OK; /* nothing above the kept modes to scan */
    double nf = ceil(log(fN / f0_hz) / log1p(step)) + 1;
    int32_t nfreq = nf > nfreq_max ? nfreq_max : (int32_t)nf;
    int64_t npad = gm_srs_default_pad(f0_hz, dt);
    if (npad < 0)
        return gm_err_set(e, (int)npad, "truncation, coupled dynamic "
                          "residual: padding for %g Hz at dt %g s", f0_hz, dt);
    /* TC-1: the output rows y_i = (Psi Q'')_i, Ca = [Psi, 0] (ni x n) */
    double *Ca = calloc(ni * n, sizeof *Ca);
    size_t *rows = malloc(ni * sizeof *rows);
    double *h = malloc(ni * (size_t)nt * sizeof *h);  /* ni x nt, ld ni */
    double *a = malloc(ni * (size_t)nt * sizeof *a);  /* nt per signal */
    double *w = malloc((S ? S : 1) * sizeof *w);
    double *fr = malloc((size_t)nfreq * sizeof *fr);
    double *P = malloc(ni * (size_t)nfreq * sizeof *P);
    int st = GMSS_OK;
    if (!Ca || !rows || !h || !a || !w || !fr || !P) {
        st = gm_err_set(e, GMSS_E_NOMEM, "truncation, coupled dynamic "
                        "residual: out of memory (%zu x %lld samples)", ni,
                        (long long)nt);
        goto out;
    }
    for (size_t l = 0; l < L; l++)
        for (size_t i = 0; i < ni; i++)
            Ca[i + ni * l] = cp->Psi[i + cp->ldpsi * l];
    for (size_t i = 0; i < ni; i++)
        rows[i] = i;
    for (int32_t j = 0; j < nfreq; j++)
        fr[j] = fmin(f0_hz * exp((double)j * log(fN / f0_hz) /
                                 (double)(nfreq - 1)), fN);
    double alpha[3] = {1.0, 1.0 - detune, 1.0 + detune};
    int na = detune > 0 ? 3 : 1;
    for (int k = 0; k < na && !st; k++) {
        gm_tr_coupled ck = *cp;
        for (size_t s = 0; s < S; s++)
            w[s] = alpha[k] * cp->omega_s[s];
        if (S)
            ck.omega_s = w;
        gm_tr_outputs o;
        memset(&o, 0, sizeof o);
        o.p = ni;
        o.Ca = Ca;
        o.ldc = ni;
        o.nh = ni;
        o.hist_rows = rows;
        o.hist = h;
        o.ldh = ni;
        st = gm_tr_coupled_run(&ck, dt, (size_t)nt, F, L, NULL, NULL, NULL,
                               NULL, NULL, &o, e);
        if (st) {
            gm_err_prefix(e, "truncation, coupled dynamic residual, "
                          "spacecraft frequencies x %.4g: ", alpha[k]);
            break;
        }
        /* an event that starts loaded: the change from the initial state,
           as the bound's dynamic part (run_bound.c dQdd) */
        int dyn_only = cp->start == GM_TR_START_STATIC;
        for (int64_t t = 0; t < nt; t++)
            for (size_t i = 0; i < ni; i++)
                a[i * (size_t)nt + (size_t)t] =
                    h[i + ni * (size_t)t] - (dyn_only ? h[i] : 0.0);
        st = gm_srs_batch(a, nt, (int64_t)ni, nt, dt, npad, fr, nfreq, xi,
                          GM_SRS_PSEUDO, NULL, P, NULL, nfreq, NULL, NULL,
                          max_threads, e);
        if (st) {
            gm_err_prefix(e, "truncation, coupled dynamic residual: ");
            break;
        }
        for (size_t i = 0; i < ni; i++)
            for (int32_t j = 0; j < nfreq; j++)
                if (P[i * (size_t)nfreq + (size_t)j] > A[i]) {
                    A[i] = P[i * (size_t)nfreq + (size_t)j];
                    A_hz[i] = fr[j];
                    A_alpha[i] = alpha[k];
                }
    }
out:
    free(Ca);
    free(rows);
    free(h);
    free(a);
    free(w);
    free(fr);
    free(P);
    return st;
}
