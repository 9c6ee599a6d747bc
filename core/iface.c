/* iface.c — the resultant interface force and moment of a multi-point
 * interface (see iface.h). */
#include "iface.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "pair.h"
#include "scmodal.h"

int iface_rigid_transform(int32_t ni, const double *xyz, const int *comp,
                          const double ref[3], double *T, gm_err *e)
{
    if (!xyz || !comp || !ref || !T || ni < 1 || ni > GM_PAIR_MAX_NI)
        return gm_err_set(e, GMSS_E_ARG, "interface resultant: NULL "
                          "argument or n_i %d outside 1..%d", (int)ni,
                          GM_PAIR_MAX_NI);
    static const int32_t all6[6] = {1, 2, 3, 4, 5, 6};
    for (int32_t a = 0; a < ni; a++) {
        if (comp[a] < 0 || comp[a] > 5)
            return gm_err_set(e, GMSS_E_ARG, "interface resultant: DOF %d "
                              "has component %d (0..5)", (int)a + 1,
                              comp[a]);
        double G[36];
        int s = scm_rigid_point(xyz + 3 * (size_t)a, ref, 6, all6, G, e);
        if (s)
            return gm_err_prefix(e, "interface resultant, DOF %d: ",
                                 (int)a + 1);
        for (int j = 0; j < 6; j++) /* G row-major 6 x 6: row = comp */
            T[a + (size_t)ni * j] = G[comp[a] * 6 + j];
    }
    return GMSS_OK;
}

int iface_resultant_bound(const gm_bound_sc *sc, const gm_bound_opts *o,
                          gm_bound_comb sc_rule, const double *Q_s,
                          const double *M_res, const double *T,
                          const double *Rdd, double *F, double *F_modal,
                          double *F_res, gm_err *e)
{
    if (!sc || !T || !M_res || !Rdd || !F || !sc->m_si || sc->S < 0 ||
        sc->ni < 1 || sc->ni > GM_PAIR_MAX_NI)
        return gm_err_set(e, GMSS_E_ARG, "interface resultant bound: NULL "
                          "argument or bad sizes");
    int32_t S = sc->S, ni = sc->ni;
    for (size_t k = 0; k < (size_t)ni * 6; k++)
        if (!isfinite(T[k]))
            return gm_err_set(e, GMSS_E_ARG, "interface resultant bound: "
                              "T(%d,%d) = %g", (int)(k % (size_t)ni) + 1,
                              (int)(k / (size_t)ni) + 1, T[k]);
    /* T^T m_is: S x 6 (column j = resultant component j) */
    double *mT = malloc(((size_t)S * 6 + 1) * sizeof *mT);
    if (!mT)
        return gm_err_set(e, GMSS_E_NOMEM, "interface resultant bound: out "
                          "of memory (%d modes)", (int)S);
    for (int32_t s = 0; s < S; s++)
        for (int j = 0; j < 6; j++) {
            double v = 0;
            for (int32_t a = 0; a < ni; a++)
                v += T[a + (size_t)ni * j] * sc->m_si[s + (size_t)S * a];
            mT[s + (size_t)S * j] = v;
        }
    /* the modal part: bound_interface_force on the six resultant
       components, with no residual mass (M_res 0, Rdd 0: its residual
       term is 0) */
    gm_bound_sc s6 = *sc;
    s6.ni = 6;
    s6.m_si = mT;
    s6.M_ii = NULL;
    double Z[36] = {0}, z6[6] = {0}, Fm[6];
    int st = bound_interface_force(&s6, o, sc_rule, Q_s, Z, z6, Fm, NULL,
                                   NULL, e);
    free(mT);
    if (st)
        return gm_err_prefix(e, "interface resultant: ");
    /* the residual-mass part || (T^T M_res)_jb Rdd_b ||_b, RSS over b (ABS
       with an ABS rule), as bound_interface_force's */
    int absr = sc_rule == GM_COMB_ABS;
    for (int j = 0; j < 6; j++) {
        double r = 0;
        for (int32_t b = 0; b < ni; b++) {
            double tm = 0;
            for (int32_t a = 0; a < ni; a++)
                tm += T[a + (size_t)ni * j] * M_res[a + (size_t)ni * b];
            double v = tm * Rdd[b];
            if (!isfinite(v))
                return gm_err_set(e, GMSS_E_ARG, "interface resultant "
                                  "bound: (T^T M_res)(%d,%d) Rdd(%d) = %g",
                                  j + 1, (int)b + 1, (int)b + 1, v);
            r += absr ? fabs(v) : v * v;
        }
        double res = absr ? r : sqrt(r);
        F[j] = Fm[j] + res;
        if (F_modal)
            F_modal[j] = Fm[j];
        if (F_res)
            F_res[j] = res;
    }
    return GMSS_OK;
}

int iface_resultant_map(const gm_tr_coupled *cp, const double *T, double *Ca,
                        size_t ldc, size_t r0, gm_err *e)
{
    if (!cp || !T || !Ca || !cp->M_ii || !cp->Psi ||
        (cp->S > 0 && !cp->m_si) || cp->ni < 1 ||
        cp->ni > GM_PAIR_MAX_NI || ldc < r0 + 6 || cp->ldpsi < cp->ni ||
        (cp->S > 0 && cp->ldmsi < cp->S))
        return gm_err_set(e, GMSS_E_ARG, "interface resultant map: NULL "
                          "argument or bad sizes (ni %zu, ldc %zu, row %zu)",
                          cp ? cp->ni : 0, ldc, r0);
    size_t L = cp->L, S = cp->S, ni = cp->ni;
    double TM[6 * GM_PAIR_MAX_NI]; /* T^T M_ii, 6 x ni */
    for (int j = 0; j < 6; j++)
        for (size_t b = 0; b < ni; b++) {
            double v = 0;
            for (size_t a = 0; a < ni; a++)
                v += T[a + ni * j] * cp->M_ii[a + ni * b];
            TM[j + 6 * b] = v;
        }
    for (int j = 0; j < 6; j++) {
        for (size_t l = 0; l < L; l++) {
            double v = 0;
            for (size_t b = 0; b < ni; b++)
                v += TM[j + 6 * b] * cp->Psi[b + cp->ldpsi * l];
            Ca[r0 + j + ldc * l] = v;
        }
        for (size_t s = 0; s < S; s++) {
            double v = 0;
            for (size_t a = 0; a < ni; a++)
                v += T[a + ni * j] * cp->m_si[s + cp->ldmsi * a];
            Ca[r0 + j + ldc * (L + s)] = v;
        }
    }
    return GMSS_OK;
}

void iface_resultant_add_static(int32_t ni, const double *M_ii,
                                const double *T, const double *Rdd0,
                                double *F)
{
    for (int j = 0; j < 6; j++) {
        double v = 0;
        for (int32_t a = 0; a < ni; a++) {
            double f = 0; /* (M_ii Rdd0)_a, the static force at DOF a */
            for (int32_t b = 0; b < ni; b++)
                f += M_ii[a + (size_t)ni * b] * Rdd0[b];
            v += T[a + (size_t)ni * j] * f;
        }
        F[j] += fabs(v);
    }
}
