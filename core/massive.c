/* massive.c — issue 16: the residual-mass coupled floor of q_s.  The
 * equations (MF-1, MF-2) and the reasons are in massive.h and
 * doc/bounds.md "Massive-mode floor". */
#include "massive.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "lapack.h"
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

/* MF-4 (issue 16, session 12; massive.h, doc/verification.md "Two damping
 * conventions"): the coupled transient of cp with SYSTEM-mode damping.
 * The undamped coupled modes K y_k = w_k^2 M y_k (M, K of
 * gm_tr_coupled_build, y_k^T M y_k = 1) each get the modal-strain-energy
 * average of the component ratios
 *   zeta_k = sum_j xi_j K_jj y_jk^2 / sum_j K_jj y_jk^2            (MF-4)
 * (xi_j = xi_l of LV + M0 mode j, xi_s of spacecraft mode j; uniform
 * ratios give zeta_k = xi exactly), and the damping matrix is the
 * classical C = M Y diag(2 zeta_k w_k) Y^T M.  The rows and columns of the
 * rigid-body coordinates (K row exactly 0) are set to exactly 0: in exact
 * arithmetic they are (a rigid LV coordinate with q = 0 is a coupled
 * rigid-body mode), and the modal path of gm_tr_lti2_run_ex splits them off
 * only when they are.  Same forcing, start, outputs as the component run:
 * pq [S] the peaks of |q_s|, ph (may be NULL) the caller's output rows. */
static int sysdamp_run(const gm_tr_coupled *cp, double dt, size_t nt,
                       const double *F, const gm_tr_outputs *ph, double *pq,
                       gm_err *e)
{
    size_t L = cp->L, S = cp->S, N = L + S;
    if (N > (size_t)GM_TR_MAX_N)
        return gm_err_set(e, GMSS_E_LIMIT, "system-mode damping: %zu "
                          "coupled coordinates (limit %d)", N, GM_TR_MAX_N);
    double *M = calloc(N * N, sizeof *M), *K = calloc(N * N, sizeof *K),
           *C = calloc(N * N, sizeof *C), *B = calloc(N * L, sizeof *B),
           *Y = calloc(N * N, sizeof *Y), *Mw = calloc(N * N, sizeof *Mw),
           *G = calloc(N * N, sizeof *G), *lam = calloc(N, sizeof *lam),
           *xi = calloc(N, sizeof *xi), *px = calloc(N, sizeof *px),
           *x0 = NULL, *work = NULL;
    gm_lapack_int *iwork = NULL;
    int st = GMSS_OK;
    if (!M || !K || !C || !B || !Y || !Mw || !G || !lam || !xi || !px) {
        st = gm_err_set(e, GMSS_E_NOMEM, "system-mode damping: out of "
                        "memory (N = %zu)", N);
        goto done;
    }
    st = gm_tr_coupled_build(cp, M, NULL, K, N, B, N, e);
    if (st)
        goto done;
    for (size_t j = 0; j < N; j++)
        xi[j] = j < L ? cp->xi_l[j] : cp->xi_s[j - L];
    memcpy(Y, K, N * N * sizeof *Y);
    memcpy(Mw, M, N * N * sizeof *Mw);
    gm_lapack_int n = (gm_lapack_int)N, one = 1, info = 0, lw = -1,
                  liw = -1, iwq = 0;
    double wq = 0;
    dsygvd_(&one, "V", "U", &n, Y, &n, Mw, &n, lam, &wq, &lw, &iwq, &liw,
            &info, 1, 1);
    lw = (gm_lapack_int)wq + 1;
    liw = iwq + 1;
    work = malloc((size_t)lw * sizeof *work);
    iwork = malloc((size_t)liw * sizeof *iwork);
    if (!work || !iwork) {
        st = gm_err_set(e, GMSS_E_NOMEM, "system-mode damping: out of "
                        "memory (eigen workspace)");
        goto done;
    }
    if (info == 0)
        dsygvd_(&one, "V", "U", &n, Y, &n, Mw, &n, lam, work, &lw, iwork,
                &liw, &info, 1, 1);
    if (info != 0) {
        st = gm_err_set(e, GMSS_E_NUMERIC, "system-mode damping: the "
                        "undamped coupled modes (dsygvd info %d)", (int)info);
        goto done;
    }
    /* the scratch of the eigen-solution first: the transient below needs
       O(N^2) of its own */
    free(Mw);
    free(work);
    free(iwork);
    Mw = work = NULL;
    iwork = NULL;
    /* G = M Y diag(sqrt(2 zeta_k w_k)): C = G G^T (MF-4) */
    {
        double a1 = 1, b0 = 0;
        dgemm_("N", "N", &n, &n, &n, &a1, M, &n, Y, &n, &b0, G, &n, 1, 1);
        for (size_t k = 0; k < N; k++) {
            const double *y = Y + N * k;
            double en = 0, ex = 0;
            for (size_t j = 0; j < N; j++) {
                double ej = K[j + N * j] * y[j] * y[j];
                en += ej;
                ex += xi[j] * ej;
            }
            double w = sqrt(fmax(lam[k], 0)),
                   zeta = en > 0 ? ex / en : 0,
                   sc = sqrt(2 * zeta * w);
            for (size_t j = 0; j < N; j++)
                G[j + N * k] *= sc;
        }
        dgemm_("N", "T", &n, &n, &n, &a1, G, &n, G, &n, &b0, C, &n, 1, 1);
    }
    free(G);
    free(Y);
    G = Y = NULL;
    for (size_t j = 0; j < N; j++) {
        int rigid = 1;
        for (size_t i = 0; i < N && rigid; i++)
            rigid = K[i + N * j] == 0;
        if (rigid)
            for (size_t i = 0; i < N; i++)
                C[i + N * j] = C[j + N * i] = 0;
    }
    for (size_t j = 0; j < N; j++) /* exactly symmetric */
        for (size_t i = j + 1; i < N; i++)
            C[i + N * j] = C[j + N * i] =
                0.5 * (C[i + N * j] + C[j + N * i]);
    gm_tr_system sys = {.n = N, .m = L, .M = M, .C = C, .K = K, .ldm = N,
                        .B = B, .ldb = N};
    if (cp->start == GM_TR_START_STATIC) {
        if (!(x0 = calloc(N, sizeof *x0))) {
            st = gm_err_set(e, GMSS_E_NOMEM, "system-mode damping: out of "
                            "memory");
            goto done;
        }
        st = gm_tr_static_state(&sys, F, x0, NULL, e);
        if (st)
            goto done;
    }
    gm_tr_outputs o;
    if (ph)
        o = *ph;
    else
        memset(&o, 0, sizeof o);
    o.peak_x = px;
    st = gm_tr_lti2_run(&sys, dt, nt, F, L, x0, NULL, &o, e);
    if (!st)
        for (size_t s = 0; s < S; s++)
            pq[s] = px[L + s];
done:
    if (st)
        gm_err_prefix(e, "system-mode damping: ");
    free(M);
    free(K);
    free(C);
    free(B);
    free(Y);
    free(Mw);
    free(G);
    free(lam);
    free(xi);
    free(px);
    free(x0);
    free(work);
    free(iwork);
    return st;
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
    int st = gm_massive_floor_exact_conv(cp, dt, nt, F, detune,
                                         max_threads, map,
                                         GM_MASSIVE_DAMP_BOTH, Qm, Ym, NULL,
                                         e);
    if (st)
        return st;
    /* MF-5: the rounding margin (massive.h GM_MASSIVE_FLOOR_ROUND) */
    for (size_t s = 0; s < cp->S; s++)
        Qm[s] *= 1 + GM_MASSIVE_FLOOR_ROUND;
    for (size_t r = 0; map && r < map->p; r++)
        Ym[r] *= 1 + GM_MASSIVE_FLOOR_ROUND;
    return GMSS_OK;
}

int gm_massive_floor_exact_conv(const gm_tr_coupled *cp, double dt,
                                int64_t nt, const double *F, double detune,
                                int max_threads, const gm_massive_map *map,
                                int conv, double *Qm, double *Ym,
                                gm_massive_info *info, gm_err *e)
{
    if (!cp || !F || !Qm || !cp->omega_s || cp->S < 1 || nt < 1)
        return gm_err_set(e, GMSS_E_ARG, "massive floor: NULL argument or "
                          "no spacecraft mode");
    if (!(detune >= 0 && detune < 1))
        return gm_err_set(e, GMSS_E_ARG, "massive floor: detune %g (0 .. 1)",
                          detune);
    if (conv < GM_MASSIVE_DAMP_COMPONENT || conv > GM_MASSIVE_DAMP_BOTH)
        return gm_err_set(e, GMSS_E_ARG, "massive floor: damping "
                          "convention %d (1 component, 2 system, 3 both)",
                          conv);
    size_t p = map ? map->p : 0;
    if (map && (!Ym || (p > 0 && (map->ldc < p || (!map->Cx && !map->Ca)))))
        return gm_err_set(e, GMSS_E_ARG, "response floor: bad output map "
                          "(%zu rows, ld %zu)", p, map->ldc);
    size_t S = cp->S;
    double alpha[3] = {1.0, 1.0 - detune, 1.0 + detune};
    int na = detune > 0 ? 3 : 1;
    /* runs k = 0 .. na-1 component damping (gmss verify's), na .. 2na-1
       system-mode damping (MF-4), each for alpha[k % na] */
    int nrun = 2 * na;
    double *w = malloc((size_t)nrun * S * sizeof *w);
    double *pk = calloc((size_t)nrun * S, sizeof *pk);
    /* RF-1: the peaks of the output rows y = Cx x + Ca x'' per run */
    double *py = p > 0 ? calloc((size_t)nrun * p, sizeof *py) : NULL;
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
    for (int k = 0; k < nrun; k++) {
        int sys = k >= na;
        if (!(conv & (sys ? GM_MASSIVE_DAMP_SYSTEM
                          : GM_MASSIVE_DAMP_COMPONENT)))
            continue;
        double a = alpha[k % na];
        gm_tr_coupled ck = *cp;
        double *wk = w + S * (size_t)k;
        for (size_t s = 0; s < S; s++)
            wk[s] = a * cp->omega_s[s];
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
        int rc = sys ? sysdamp_run(&ck, dt, (size_t)nt, F,
                                   p > 0 ? &ph : NULL, pk + S * (size_t)k,
                                   &le)
                     : gm_tr_coupled_run(&ck, dt, (size_t)nt, F, cp->L, NULL,
                                         pk + S * (size_t)k, NULL, NULL,
                                         NULL, p > 0 ? &ph : NULL, &le);
        if (rc) {
            gm_err_prefix(&le, "massive floor, spacecraft frequencies x "
                          "%.4g: ", a);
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
    if (info) {
        memset(info, 0, sizeof *info);
        info->q_raise = info->y_raise = 1;
        info->q_worst = info->y_worst = -1;
    }
    for (size_t s = 0; s < S; s++) {
        double c = 0, y = 0; /* component, system-mode envelopes */
        for (int k = 0; k < nrun; k++) {
            double v = pk[s + S * (size_t)k];
            if (k < na)
                c = fmax(c, v);
            else
                y = fmax(y, v);
        }
        Qm[s] = fmax(c, y);
        if (info && conv == GM_MASSIVE_DAMP_BOTH && c > 0 &&
            Qm[s] / c > info->q_raise) {
            info->q_raise = Qm[s] / c;
            info->q_worst = (long)s;
        }
    }
    for (size_t r = 0; r < p; r++) { /* RF-2: the envelope over the runs */
        double c = 0, y = 0;
        for (int k = 0; k < nrun; k++) {
            double v = py[r + p * (size_t)k];
            if (k < na)
                c = fmax(c, v);
            else
                y = fmax(y, v);
        }
        Ym[r] = fmax(c, y);
        if (info && conv == GM_MASSIVE_DAMP_BOTH && c > 0 &&
            Ym[r] / c > info->y_raise) {
            info->y_raise = Ym[r] / c;
            info->y_worst = (long)r;
        }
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
