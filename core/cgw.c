/* cgw.c — Chen-Garba-Wada reduced transient.  See cgw.h and
 * doc/verification.md (CGW section); method.md §9, seed 002 Eqs. 15-17, 20,
 * 29. */
#include "cgw.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "pair.h" /* GM_PAIR_MAX_NI */

static double *zalloc(size_t n)
{
    return n ? calloc(n, sizeof(double)) : NULL;
}

static int check_args(const gm_tr_coupled *cp, const gm_cgw_input *in,
                      const gm_cgw_outputs *out, gm_err *err)
{
    if (!cp || !in || !out)
        return gm_err_set(err, GMSS_E_ARG,
                          "cgw: NULL coupled description, input or outputs");
    if (cp->S == 0)
        return gm_err_set(err, GMSS_E_ARG,
                          "cgw: the payload has no modes (S = 0): nothing "
                          "to correct");
    if (cp->L == 0 || cp->ni == 0 || cp->ni > GM_PAIR_MAX_NI)
        return gm_err_set(err, GMSS_E_ARG,
                          "cgw: need L >= 1 LV modes and 1..%d interface DOF "
                          "(L = %zu, ni = %zu)",
                          GM_PAIR_MAX_NI, cp->L, cp->ni);
    if (cp->K_bb || cp->K0)
        return gm_err_set(err, GMSS_E_ARG,
                          "cgw: a boundary stiffness K_bb / K0 (multi-point "
                          "interface) is not in the CGW equations");
    size_t n = cp->L + cp->S +
               (out->peak_V2 || out->peak_V2dd ? cp->S : 0);
    if (n > GM_TR_MAX_N)
        return gm_err_set(err, GMSS_E_LIMIT,
                          "cgw: %zu coordinates (L + S, + S for the V2 "
                          "peaks) exceed the limit %d",
                          n, GM_TR_MAX_N);
    if (!isfinite(in->dt) || !(in->dt > 0.0))
        return gm_err_set(err, GMSS_E_ARG, "cgw: time step dt = %g (need > 0)",
                          in->dt);
    if (in->nt == 0)
        return gm_err_set(err, GMSS_E_ARG, "cgw: no samples (nt = 0)");
    if ((!in->Qdd_l) == (!in->yI_dd))
        return gm_err_set(err, GMSS_E_ARG,
                          "cgw: give exactly one of the LV modal "
                          "accelerations Qdd_l and the interface "
                          "accelerations yI_dd (%s given)",
                          in->Qdd_l ? "both" : "neither");
    if (in->Qdd_l && in->ldq < cp->L)
        return gm_err_set(err, GMSS_E_ARG,
                          "cgw: ldq = %zu below L = %zu", in->ldq, cp->L);
    if (in->yI_dd && in->ldy < cp->ni)
        return gm_err_set(err, GMSS_E_ARG,
                          "cgw: ldy = %zu below ni = %zu", in->ldy, cp->ni);
    if (out->xI_dd && out->ldx < cp->ni)
        return gm_err_set(err, GMSS_E_ARG,
                          "cgw: ldx = %zu below ni = %zu", out->ldx, cp->ni);
    if ((out->q || out->qdd) && out->ldqs < cp->S)
        return gm_err_set(err, GMSS_E_ARG,
                          "cgw: ldqs = %zu below S = %zu", out->ldqs, cp->S);
    if (out->p > 0) {
        if (out->ldd < out->p && (out->Dq || out->Da || out->Di))
            return gm_err_set(err, GMSS_E_ARG,
                              "cgw: ldd = %zu below p = %zu", out->ldd,
                              out->p);
        if (out->y && out->ldyo < out->p)
            return gm_err_set(err, GMSS_E_ARG,
                              "cgw: ldyo = %zu below p = %zu", out->ldyo,
                              out->p);
        if (out->p > GM_TR_MAX_N)
            return gm_err_set(err, GMSS_E_LIMIT,
                              "cgw: p = %zu outputs exceed the limit %d",
                              out->p, GM_TR_MAX_N);
    }
    /* the input history: every sample finite */
    const double *A = in->Qdd_l ? in->Qdd_l : in->yI_dd;
    size_t rows = in->Qdd_l ? cp->L : cp->ni;
    size_t ld = in->Qdd_l ? in->ldq : in->ldy;
    for (size_t k = 0; k < in->nt; k++)
        for (size_t r = 0; r < rows; r++)
            if (!isfinite(A[r + ld * k]))
                return gm_err_set(err, GMSS_E_ARG,
                                  "cgw: %s: non-finite value %g at row %zu, "
                                  "sample %zu (t = %g s)",
                                  in->Qdd_l ? "LV modal acceleration Qdd_l"
                                            : "interface acceleration yI_dd",
                                  A[r + ld * k], r, k, in->dt * (double)k);
    return GMSS_OK;
}

int gm_cgw_run(const gm_tr_coupled *cp, const gm_cgw_input *in,
               const gm_cgw_outputs *out, gm_err *err)
{
    int st = check_args(cp, in, out, err);
    if (st)
        return st;
    const size_t S = cp->S, L = cp->L, ni = cp->ni, nt = in->nt;
    const size_t N = L + S;
    /* x = {W1 (L); U2 = q_s (S); V2 (S), only when its peaks are asked} */
    const int want_v2 = out->peak_V2 || out->peak_V2dd;
    const size_t n = N + (want_v2 ? S : 0);
    const size_t oW1 = 0, oU2 = L, oV2 = N;
    const size_t p = out->p;
    const size_t rI = 0, rq = ni, rqa = ni + S, rp = ni + 2 * S;
    const size_t ptot = ni + 2 * S + p;

    /* which output rows are kept as histories */
    size_t nh = ni + (out->q ? S : 0) + (out->qdd ? S : 0) + p;
    size_t *hrow = calloc(nh, sizeof *hrow);
    size_t hq = 0, hqa = 0, hp = 0, h = 0;
    double *Mc = zalloc(N * N), *Dc = zalloc(N * N), *Kc = zalloc(N * N);
    double *M = zalloc(n * n), *C = zalloc(n * n), *K = zalloc(n * n),
           *B = zalloc(n * ni);
    double *Cx = zalloc(ptot * n), *Ca = zalloc(ptot * n);
    double *py = zalloc(ptot), *px = zalloc(n), *pa = zalloc(n);
    double *H = zalloc(nh * nt);
    double *yI = NULL;
    if (in->Qdd_l)
        yI = zalloc(ni * nt);
    if (!hrow || !Mc || !Dc || !Kc || !M || !C || !K || !B || !Cx || !Ca ||
        !py || !px || !pa || !H || (in->Qdd_l && !yI)) {
        st = gm_err_set(err, GMSS_E_NOMEM,
                        "cgw: cannot allocate the n = %zu system and its "
                        "%zu x %zu histories",
                        n, nh, nt);
        goto done;
    }
    /* the coupled matrices of [CGW-29] (= core/transient's system):
       validates the whole description */
    st = gm_tr_coupled_build(cp, Mc, Dc, Kc, N, NULL, 0, err);
    if (st) {
        gm_err_prefix(err, "cgw: ");
        goto done;
    }

    /* rigid-payload interface acceleration y_I'' = Psi V1'' (ni x nt) */
    const double *yIp = in->yI_dd;
    size_t ldy = in->ldy;
    if (in->Qdd_l) {
        for (size_t k = 0; k < nt; k++)
            for (size_t l = 0; l < L; l++) {
                double a = in->Qdd_l[l + in->ldq * k];
                if (a == 0.0)
                    continue;
                for (size_t i = 0; i < ni; i++)
                    yI[i + ni * k] += cp->Psi[i + cp->ldpsi * l] * a;
            }
        yIp = yI;
        ldy = ni;
    }

    /* ---- the system of cgw.h: M = blockdiag(Mc, I_S) ------------------- */
    for (size_t a = 0; a < N; a++)
        for (size_t b = 0; b < N; b++) {
            M[a + n * b] = Mc[a + N * b];
            C[a + n * b] = Dc[a + N * b];
            K[a + n * b] = Kc[a + N * b];
        }
    for (size_t s = 0; want_v2 && s < S; s++) /* [CGW-15] on its own */
        for (size_t s2 = 0; s2 < S; s2++) {
            M[(oV2 + s) + n * (oV2 + s2)] = s == s2 ? 1.0 : 0.0;
            C[(oV2 + s) + n * (oV2 + s2)] = Dc[(L + s) + N * (L + s2)];
            K[(oV2 + s) + n * (oV2 + s2)] = Kc[(L + s) + N * (L + s2)];
        }
    /* input y_I'': W1 rows -Psi^T dM (dM = M_ii - M0), U2 and V2 rows
       -m_si ([CGW-29] with [CGW-15] substituted, cgw.h) */
    for (size_t i = 0; i < ni; i++) {
        for (size_t l = 0; l < L; l++) {
            double b = 0.0;
            for (size_t j = 0; j < ni; j++) {
                double dM = cp->M_ii[j + ni * i] -
                            (cp->M0 ? cp->M0[j + ni * i] : 0.0);
                b -= cp->Psi[j + cp->ldpsi * l] * dM;
            }
            B[(oW1 + l) + n * i] = b;
        }
        for (size_t s = 0; s < S; s++) {
            B[(oU2 + s) + n * i] = -cp->m_si[s + cp->ldmsi * i];
            if (want_v2)
                B[(oV2 + s) + n * i] = -cp->m_si[s + cp->ldmsi * i];
        }
    }

    /* ---- output rows --------------------------------------------------- */
    for (size_t l = 0; l < L; l++) /* Psi W1'' [CGW-20] */
        for (size_t i = 0; i < ni; i++)
            Ca[(rI + i) + ptot * (oW1 + l)] = cp->Psi[i + cp->ldpsi * l];
    for (size_t s = 0; s < S; s++) { /* q = U2 = V2 + W2 [CGW-17] */
        Cx[(rq + s) + ptot * (oU2 + s)] = 1.0;
        Ca[(rqa + s) + ptot * (oU2 + s)] = 1.0;
    }
    for (size_t r = 0; r < p; r++) {
        for (size_t s = 0; s < S; s++) {
            double dq = out->Dq ? out->Dq[r + out->ldd * s] : 0.0;
            double da = out->Da ? out->Da[r + out->ldd * s] : 0.0;
            Cx[(rp + r) + ptot * (oU2 + s)] = dq;
            Ca[(rp + r) + ptot * (oU2 + s)] = da;
        }
        for (size_t l = 0; l < L && out->Di; l++) {
            double v = 0.0;
            for (size_t i = 0; i < ni; i++)
                v += out->Di[r + out->ldd * i] * cp->Psi[i + cp->ldpsi * l];
            Ca[(rp + r) + ptot * (oW1 + l)] = v;
        }
    }
    for (size_t i = 0; i < ni; i++)
        hrow[h++] = rI + i;
    if (out->q) {
        hq = h;
        for (size_t s = 0; s < S; s++)
            hrow[h++] = rq + s;
    }
    if (out->qdd) {
        hqa = h;
        for (size_t s = 0; s < S; s++)
            hrow[h++] = rqa + s;
    }
    hp = h;
    for (size_t r = 0; r < p; r++)
        hrow[h++] = rp + r;

    gm_tr_system sys = {.n = n, .m = ni, .M = M, .C = C, .K = K, .ldm = n,
                        .B = B, .ldb = n};
    gm_tr_outputs o = {.peak_x = px, .peak_a = pa, .p = ptot, .Cx = Cx,
                       .Ca = Ca, .ldc = ptot, .peak_y = py, .nh = nh,
                       .hist_rows = hrow, .hist = H, .ldh = nh};
    st = gm_tr_lti2_run(&sys, in->dt, nt, yIp, ldy, NULL, NULL, &o, err);
    if (st) {
        gm_err_prefix(err, "cgw (L = %zu, S = %zu): ", L, S);
        goto done;
    }

    /* ---- results ------------------------------------------------------- */
    for (size_t i = 0; i < ni; i++) {
        double pk = 0.0, pky = 0.0;
        for (size_t k = 0; k < nt; k++) {
            double y = yIp[i + ldy * k];
            double x = y + H[(rI + i) + nh * k]; /* [CGW-20] */
            pk = fmax(pk, fabs(x));
            pky = fmax(pky, fabs(y));
            if (out->xI_dd)
                out->xI_dd[i + out->ldx * k] = x;
        }
        if (out->peak_xI_dd)
            out->peak_xI_dd[i] = pk;
        if (out->peak_yI_dd)
            out->peak_yI_dd[i] = pky;
    }
    for (size_t s = 0; s < S; s++) {
        if (out->peak_q)
            out->peak_q[s] = py[rq + s];
        if (out->peak_qdd)
            out->peak_qdd[s] = py[rqa + s];
        if (out->peak_V2)
            out->peak_V2[s] = px[oV2 + s];
        if (out->peak_V2dd)
            out->peak_V2dd[s] = pa[oV2 + s];
    }
    for (size_t k = 0; k < nt; k++)
        for (size_t s = 0; s < S; s++) {
            if (out->q)
                out->q[s + out->ldqs * k] = H[(hq + s) + nh * k];
            if (out->qdd)
                out->qdd[s + out->ldqs * k] = H[(hqa + s) + nh * k];
        }
    for (size_t r = 0; r < p; r++) {
        double pk = 0.0;
        for (size_t k = 0; k < nt; k++) {
            double y = H[(hp + r) + nh * k];
            for (size_t i = 0; i < ni && out->Di; i++) /* phi_bR yI'' */
                y += out->Di[r + out->ldd * i] * yIp[i + ldy * k];
            pk = fmax(pk, fabs(y));
            if (out->y)
                out->y[r + out->ldyo * k] = y;
        }
        if (out->peak_y)
            out->peak_y[r] = pk;
    }
    for (size_t i = 0; i < ni && out->peak_xI_dd; i++)
        if (!isfinite(out->peak_xI_dd[i])) {
            st = gm_err_set(err, GMSS_E_NUMERIC,
                            "cgw: the corrected interface acceleration %zu "
                            "became non-finite",
                            i);
            break;
        }
done:
    free(hrow);
    free(Mc);
    free(Dc);
    free(Kc);
    free(M);
    free(C);
    free(K);
    free(B);
    free(Cx);
    free(Ca);
    free(py);
    free(px);
    free(pa);
    free(H);
    free(yI);
    return st;
}
