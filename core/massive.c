/* massive.c — issue 16: the residual-mass coupled floor of q_s.  The
 * equations (MF-1, MF-2) and the reasons are in massive.h and
 * doc/bounds.md "Massive-mode floor". */
#include "massive.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "transient.h"

#ifdef _OPENMP
#include <omp.h>
#endif

static int nthreads(int cap)
{
#ifdef _OPENMP
    int n = omp_get_max_threads();
    if (cap > 0 && cap < n)
        n = cap;
    return n < 1 ? 1 : n;
#else
    (void)cap;
    return 1;
#endif
}

/* One spacecraft mode s: MF-1 over the band, its peak into *q. */
static int one_mode(const gm_bound_lv *lv, const gm_bound_sc *sc,
                    const gm_massive_opts *mo, const double *Rddu,
                    int32_t s, double alpha, double *Qm, gm_err *e)
{
    int32_t L = lv->L, S = sc->S, ni = lv->ni;
    double ws = sc->omega[s];
    double lo = mo->beta > 0 && !mo->keep_lower ? ws / mo->beta : -1;
    double hi = mo->beta > 0 ? ws * mo->beta : INFINITY;
    int32_t nb = 0;
    for (int32_t j = 0; j < S; j++)
        if (j == s || (sc->omega[j] >= lo && sc->omega[j] <= hi))
            nb++;
    size_t N = (size_t)L + (size_t)nb;
    int st = GMSS_OK;
    double *w = malloc((size_t)nb * sizeof *w);
    double *xs = malloc((size_t)nb * sizeof *xs);
    double *msi = malloc((size_t)nb * (size_t)ni * sizeof *msi);
    double *M = malloc(N * N * sizeof *M);
    double *C = malloc(N * N * sizeof *C);
    double *K = malloc(N * N * sizeof *K);
    double *B = malloc(N * (size_t)ni * sizeof *B);
    double *x0 = calloc(N, sizeof *x0);
    double *pk = calloc(N, sizeof *pk);
    double Ms[GM_PAIR_MAX_NI * GM_PAIR_MAX_NI];
    if (!w || !xs || !msi || !M || !C || !K || !B || !x0 || !pk) {
        st = gm_err_set(e, GMSS_E_NOMEM, "massive floor: out of memory");
        goto done;
    }
    /* the band's modes, s's index in it; M_ii(s) = M_ii - lower modes */
    memcpy(Ms, sc->M_ii, (size_t)ni * ni * sizeof *Ms);
    int32_t bs = -1, b = 0;
    for (int32_t j = 0; j < S; j++) {
        if (j == s || (sc->omega[j] >= lo && sc->omega[j] <= hi)) {
            if (j == s)
                bs = b;
            w[b] = alpha * sc->omega[j];
            xs[b] = sc->xi[j];
            for (int32_t a = 0; a < ni; a++)
                msi[b + (size_t)nb * a] = sc->m_si[j + (size_t)S * a];
            b++;
        } else if (sc->omega[j] < lo) {
            for (int32_t a = 0; a < ni; a++)
                for (int32_t c = 0; c < ni; c++)
                    Ms[a + ni * c] -= sc->m_si[j + (size_t)S * a] *
                                      sc->m_si[j + (size_t)S * c];
        }
    }
    /* the subtraction's rounding breaks the symmetry gm_tr_coupled_build
       checks: the symmetric part is M_ii(s) */
    for (int32_t a = 0; a < ni; a++)
        for (int32_t c = a + 1; c < ni; c++)
            Ms[a + ni * c] = Ms[c + ni * a] =
                0.5 * (Ms[a + ni * c] + Ms[c + ni * a]);
    gm_tr_coupled cp;
    memset(&cp, 0, sizeof cp);
    cp.S = (size_t)nb;
    cp.L = (size_t)L;
    cp.ni = (size_t)ni;
    cp.omega_s = w;
    cp.xi_s = xs;
    cp.m_si = msi;
    cp.ldmsi = (size_t)nb;
    cp.M_ii = Ms;
    cp.Omega_l = lv->Omega;
    cp.xi_l = lv->xi;
    cp.Psi = lv->Psi;
    cp.ldpsi = (size_t)ni;
    cp.M0 = lv->M0;
    if ((st = gm_tr_coupled_build(&cp, M, C, K, N, NULL, 0, e)))
        goto done;
    /* B = -[Psi^T (M_ii(s) - M0); m_Bi]  (MF-1) */
    for (int32_t a = 0; a < ni; a++) {
        for (int32_t l = 0; l < L; l++) {
            double v = 0;
            for (int32_t c = 0; c < ni; c++) {
                double dm = Ms[c + ni * a] - (lv->M0 ? lv->M0[c + ni * a] : 0);
                v += lv->Psi[c + (size_t)ni * l] * dm;
            }
            B[l + N * a] = -v;
        }
        for (int32_t j = 0; j < nb; j++)
            B[(size_t)L + j + N * a] = -msi[j + (size_t)nb * a];
    }
    gm_tr_system sys = {N, (size_t)ni, M, C, K, N, B, N};
    if (mo->start_static &&
        (st = gm_tr_static_state(&sys, Rddu, x0, NULL, e)))
        goto done;
    gm_tr_outputs out;
    memset(&out, 0, sizeof out);
    out.peak_x = pk;
    if ((st = gm_tr_lti2_run_ex(&sys, lv->dt, (size_t)lv->nt, Rddu,
                                (size_t)ni, x0, NULL, &out, GM_TR_AUTO, NULL,
                                e)))
        goto done;
    if (mo->beta > 0) {
        if (pk[(size_t)L + (size_t)bs] > Qm[s])
            Qm[s] = pk[(size_t)L + (size_t)bs];
    } else {
        for (int32_t j = 0; j < S; j++) /* every mode in the band */
            if (pk[(size_t)L + (size_t)j] > Qm[j])
                Qm[j] = pk[(size_t)L + (size_t)j];
    }
done:
    free(w);
    free(xs);
    free(msi);
    free(M);
    free(C);
    free(K);
    free(B);
    free(x0);
    free(pk);
    return st;
}

int gm_massive_floor(const gm_bound_lv *lv, const gm_bound_sc *sc,
                     const gm_massive_opts *mo, double *Qm, gm_err *e)
{
    if (!lv || !sc || !mo || !Qm || !lv->Qdd || !lv->Psi || !lv->Omega ||
        !lv->xi || !sc->omega || !sc->xi || !sc->m_si || !sc->M_ii)
        return gm_err_set(e, GMSS_E_ARG, "massive floor: NULL argument");
    if (lv->L < 1 || sc->S < 1 || lv->ni < 1 || lv->ni > GM_PAIR_MAX_NI ||
        sc->ni != lv->ni || lv->nt < 2 || !(lv->dt > 0))
        return gm_err_set(e, GMSS_E_ARG, "massive floor: bad sizes (L %d, "
                          "S %d, ni %d / %d, nt %lld, dt %g)", lv->L, sc->S,
                          lv->ni, sc->ni, (long long)lv->nt, lv->dt);
    if (!(mo->beta == 0 || mo->beta >= 1))
        return gm_err_set(e, GMSS_E_ARG, "massive floor: band ratio beta "
                          "%g (>= 1, or 0 for every mode)", mo->beta);
    int32_t L = lv->L, S = sc->S, ni = lv->ni;
    int64_t nt = lv->nt;
    /* Rdd_u(t) = Psi Qdd_u(t), ni x nt (ld ni) */
    double *Rddu = calloc((size_t)ni * (size_t)nt, sizeof *Rddu);
    if (!Rddu)
        return gm_err_set(e, GMSS_E_NOMEM, "massive floor: out of memory "
                          "(%d x %lld interface acceleration)", ni,
                          (long long)nt);
    for (int32_t l = 0; l < L; l++) {
        const double *p = lv->Qdd + (int64_t)l * lv->ld_mode;
        for (int64_t k = 0; k < nt; k++) {
            double qd = p[k * lv->ld_time];
            if (qd == 0)
                continue;
            for (int32_t a = 0; a < ni; a++)
                Rddu[a + (size_t)ni * k] += lv->Psi[a + (size_t)ni * l] * qd;
        }
    }
    /* the tuning envelope: every spacecraft frequency x alpha_k */
    double alpha[3] = {1.0, 1.0 - mo->detune, 1.0 + mo->detune};
    int32_t na = mo->detune > 0 ? 3 : 1;
    /* beta = 0: one system with every mode per alpha, run over alpha */
    int32_t nrun = mo->beta > 0 ? S * na : na;
    double *Qk = calloc((size_t)S * (size_t)na, sizeof *Qk);
    if (!Qk) {
        free(Rddu);
        return gm_err_set(e, GMSS_E_NOMEM, "massive floor: out of memory");
    }
    int32_t bad = -1;
    gm_err fe;
    gm_err_clear(&fe);
#ifdef _OPENMP
#pragma omp parallel for schedule(dynamic, 1) num_threads(nthreads(mo->max_threads))
#endif
    for (int32_t r = 0; r < nrun; r++) {
        int32_t s = mo->beta > 0 ? r / na : 0, k = r % na;
        gm_err le;
        gm_err_clear(&le);
        if (one_mode(lv, sc, mo, Rddu, s, alpha[k], Qk + (size_t)S * k,
                     &le)) {
            gm_err_prefix(&le, "massive floor, spacecraft mode %d (%.4g Hz): ",
                          s + 1, sc->omega[s] / 6.283185307179586);
#ifdef _OPENMP
#pragma omp critical(gm_massive_err)
#endif
            {
                if (bad < 0 || r < bad) {
                    bad = r;
                    fe = le;
                }
            }
        }
    }
    for (int32_t s = 0; s < S; s++) {
        Qm[s] = 0;
        for (int32_t k = 0; k < na; k++)
            if (Qk[s + (size_t)S * k] > Qm[s])
                Qm[s] = Qk[s + (size_t)S * k];
    }
    free(Qk);
    free(Rddu);
    if (bad >= 0) {
        if (e)
            *e = fe;
        return fe.status;
    }
    return GMSS_OK;
}

int gm_massive_floor_exact(const gm_tr_coupled *cp, double dt, int64_t nt,
                           const double *F, double detune, int max_threads,
                           double *Qm, gm_err *e)
{
    return gm_massive_floor_exact_ex(cp, dt, nt, F, detune, max_threads,
                                     NULL, Qm, NULL, e);
}

int gm_massive_floor_exact_ex(const gm_tr_coupled *cp, double dt, int64_t nt,
                              const double *F, double detune, int max_threads,
                              const gm_massive_map *map, double *Qm,
                              double *Ym, gm_err *e)
{
    if (!cp || !F || !Qm || !cp->omega_s || cp->S < 1 || nt < 1)
        return gm_err_set(e, GMSS_E_ARG, "massive floor: NULL argument or "
                          "no spacecraft mode");
    if (!(detune >= 0 && detune < 1))
        return gm_err_set(e, GMSS_E_ARG, "massive floor: detune %g (0 .. 1)",
                          detune);
    size_t p = map ? map->p : 0;
    if (map && (!Ym || (p > 0 && (map->ldc < p || (!map->Cx && !map->Ca)))))
        return gm_err_set(e, GMSS_E_ARG, "response floor: bad output map "
                          "(%zu rows, ld %zu)", p, map->ldc);
    size_t S = cp->S;
    double alpha[3] = {1.0, 1.0 - detune, 1.0 + detune};
    int na = detune > 0 ? 3 : 1;
    double *w = malloc((size_t)na * S * sizeof *w);
    double *pk = calloc((size_t)na * S, sizeof *pk);
    /* RF-1: the peaks of the output rows y = Cx x + Ca x'' per alpha */
    double *py = p > 0 ? calloc((size_t)na * p, sizeof *py) : NULL;
    if (!w || !pk || (p > 0 && !py)) {
        free(w);
        free(pk);
        free(py);
        return gm_err_set(e, GMSS_E_NOMEM, "massive floor: out of memory");
    }
    int bad = -1;
    gm_err fe;
    gm_err_clear(&fe);
#ifdef _OPENMP
#pragma omp parallel for schedule(dynamic, 1) num_threads(nthreads(max_threads))
#endif
    for (int k = 0; k < na; k++) {
        gm_tr_coupled ck = *cp;
        double *wk = w + S * (size_t)k;
        for (size_t s = 0; s < S; s++)
            wk[s] = alpha[k] * cp->omega_s[s];
        ck.omega_s = wk;
        gm_tr_outputs ph;
        memset(&ph, 0, sizeof ph);
        if (p > 0) {
            ph.p = p;
            ph.Cx = map->Cx;
            ph.Ca = map->Ca;
            ph.ldc = map->ldc;
            ph.peak_y = py + p * (size_t)k;
        }
        gm_err le;
        gm_err_clear(&le);
        if (gm_tr_coupled_run(&ck, dt, (size_t)nt, F, cp->L, NULL,
                              pk + S * (size_t)k, NULL, NULL, NULL,
                              p > 0 ? &ph : NULL, &le)) {
            gm_err_prefix(&le, "massive floor, spacecraft frequencies x "
                          "%.4g: ", alpha[k]);
#ifdef _OPENMP
#pragma omp critical(gm_massive_err)
#endif
            {
                if (bad < 0 || k < bad) {
                    bad = k;
                    fe = le;
                }
            }
        }
    }
    for (size_t s = 0; s < S; s++) {
        Qm[s] = 0;
        for (int k = 0; k < na; k++)
            if (pk[s + S * (size_t)k] > Qm[s])
                Qm[s] = pk[s + S * (size_t)k];
    }
    for (size_t r = 0; r < p; r++) { /* RF-2: the envelope over alpha */
        Ym[r] = 0;
        for (int k = 0; k < na; k++)
            if (py[r + p * (size_t)k] > Ym[r])
                Ym[r] = py[r + p * (size_t)k];
    }
    free(w);
    free(pk);
    free(py);
    if (bad >= 0) {
        if (e)
            *e = fe;
        return fe.status;
    }
    return GMSS_OK;
}
