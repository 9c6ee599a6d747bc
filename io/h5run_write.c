/* h5run_write.c — the HDF5 result file of a run; see h5run_write.h. */
#include "h5run_write.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "h5msc_write.h"

#define H5RUN_TWO_PI 6.283185307179586476925

int h5run_write(const char *path, const gm_h5run *in, gm_err *e)
{
    const gm_bound_diag *d = in->diag;
    const gm_recovery *rec = in->rec;
    int L = rec->L, S = in->S;
    /* issue 17: rows of rec->Psi (6, or n_i of a multi-point interface) */
    int np = in->npsi > 0 ? in->npsi : 6;
    int64_t dimL[1] = {L}, dimPsi[2] = {L, np}, dimQ[2] = {L, S};
    int64_t dimS[1] = {S};
    double *psiT = gm_calloc_array((size_t)L * np + 1, sizeof(double));
    int na = 0;
    gm_h5_array a[8 + 2 * GM_BOUND_MAX_CASES + 2 + 1];
    char qname[GM_BOUND_MAX_CASES][64], sname[GM_BOUND_MAX_CASES][64];
    double *qT[GM_BOUND_MAX_CASES];
    memset(qT, 0, sizeof qT);
    if (!psiT)
        return gm_err_set(e, GMSS_E_NOMEM, "out of memory");
    for (int l = 0; l < L; l++)
        for (int i = 0; i < np; i++)
            psiT[(size_t)l * np + i] = rec->Psi[i + (size_t)np * l];
    double *fhz = gm_calloc_array((size_t)L, sizeof(double));
    if (!fhz) {
        free(psiT);
        return gm_err_set(e, GMSS_E_NOMEM, "out of memory");
    }
    for (int l = 0; l < L; l++)
        fhz[l] = rec->Omega[l] / H5RUN_TWO_PI;
    a[na++] = (gm_h5_array){"/GMSS/RECOVERY/FREQUENCY", 1, dimL, fhz, "Hz",
                            "recovered LV + M0 frequencies", 0, NULL, NULL};
    a[na++] = (gm_h5_array){"/GMSS/RECOVERY/DAMPING", 1, dimL, rec->xi,
                            "1", "damping of the recovered modes", 0, NULL,
                            NULL};
    a[na++] = (gm_h5_array){"/GMSS/RECOVERY/PSI", 2, dimPsi, psiT, "1",
                            np == 6 && !in->multipoint
                                ? "interface shapes Psi_il [C-11], row = LV "
                                  "mode, columns T1..R3"
                                : "interface shapes Psi_il [C-11], row = LV "
                                  "mode, columns the interface DOFs in "
                                  "interface_grids order (multi-point)",
                            0, NULL, NULL};
    a[na++] = (gm_h5_array){"/GMSS/V0/A_PEAK", 1, dimL, d->A_peak,
                            in->unit_acc,
                            "peak of the SRS of Qdd_l used for v0 [R-29]", 0,
                            NULL, NULL};
    a[na++] = (gm_h5_array){"/GMSS/V0/F_PEAK", 1, dimL, d->f_peak_hz, "Hz",
                            "frequency of that peak", 0, NULL, NULL};
    a[na++] = (gm_h5_array){"/GMSS/V0/V0", 1, dimL, d->v0, in->unit_vel,
                            "initial modal velocity v0l", 0, NULL, NULL};
    a[na++] = (gm_h5_array){"/GMSS/BOUND/ONE_PLUS_ML", 1, dimL, d->one_plus_Ml,
                            "1", "1 + M_l per LV mode (section 5)", 0, NULL,
                            NULL};
    /* issue 16: interface force and moment bounds, every result set */
    int64_t dimIF[2] = {in->niface, in->ncol_iface};
    if (in->iface && in->niface > 0)
        a[na++] = (gm_h5_array){
            "/GMSS/BOUND/INTERFACE_FORCE", 2, dimIF, in->iface,
            "model force (T1..T3), force x length (R1..R3)",
            "bound of the force and moment the spacecraft exerts on the LV "
            "at the interface (the negative of M_ii Rdd_i + sum_s m_is "
            "qdd_s, same peak), one row per bound result set; columns: "
            "subcase, event (0-based), bound T1..R3, its modal part "
            "C_s(|m_is| omega_s^2 sqrt(1+4 xi_s^2) Q_s) T1..R3, its "
            "residual-mass part ||M_res Rdd_i|| T1..R3 (NaN outside "
            "interface_components); the static part of an event that "
            "starts loaded, |M_ii Rdd0|, is in the bound only",
            0, NULL, NULL};
    int s = GMSS_OK;
    for (int k = 0; k < d->ncase && !s; k++) {
        const gm_bound_case_diag *cd = &d->cd[k];
        snprintf(qname[k], sizeof qname[k], "/GMSS/BOUND/CASE%d/Q_SL", k + 1);
        snprintf(sname[k], sizeof sname[k], "/GMSS/BOUND/CASE%d/Q_S", k + 1);
        qT[k] = gm_calloc_array((size_t)L * S, sizeof(double));
        if (!qT[k]) {
            s = gm_err_set(e, GMSS_E_NOMEM, "out of memory");
            break;
        }
        for (int l = 0; l < L; l++)
            for (int q = 0; q < S; q++)
                qT[k][(size_t)l * S + q] = cd->Q_sl[q + (size_t)S * l];
        a[na++] = (gm_h5_array){qname[k], 2, dimQ, qT[k], "1",
                                "pair bounds Q_sl, row = LV mode l, column = "
                                "spacecraft mode s, at the design alpha; the "
                                "rigid-body modes are one term (the SRS of "
                                "m_si^T Rdd_i,rigid(t)) in the row of the "
                                "first rigid mode, 0 in the other rigid "
                                "rows; a degenerate cluster's one term in "
                                "the row of its first mode, 0 in the others",
                                0, NULL, NULL};
        a[na++] = (gm_h5_array){sname[k], 1, dimS, cd->Q_s, "1",
                                "bound of each spacecraft modal coordinate",
                                0, NULL, NULL};
    }
    /* issue 6: conservatism of every bounded quantity (gmss verify) */
    int64_t dimVS[2] = {in->nvs, GM_H5RUN_VS_COLS},
            dimVW[3] = {in->nvs, in->nworst, GM_H5RUN_VW_COLS};
    if (!s && in->nvs > 0) {
        a[na++] = (gm_h5_array){
            "/GMSS/VERIFY/SUMMARY", 2, dimVS, in->vsum, "1",
            "bound / exact coupled-transient peak per event, bound case and "
            "quantity; columns: event (1-based), subcase, kind (0 q_s, 1 "
            "member-load components, 2 grid displacements, 3 grid "
            "accelerations relative to the interface, 4 interface force "
            "and moment components), items compared, "
            "items below 1, items with a negligible exact peak, min, median "
            "(upper for even counts), max, design alpha",
            0, NULL, NULL};
        a[na++] = (gm_h5_array){
            "/GMSS/VERIFY/WORST", 3, dimVW, in->vworst, "1",
            "the 20 lowest ratios of each SUMMARY row (NaN padded): id "
            "(spacecraft mode id, element id or grid id), sub-location, "
            "component (1-based: element result column or T1..R3; 0 for "
            "q_s), bound, exact peak, ratio",
            0, NULL, NULL};
    }
    if (!s) {
        gm_h5_text tx[2] = {
            {"/GMSS/JOB", in->job_text, "effective job file of the run"},
            {"/GMSS/VERSION", in->version,
             "gmss version that wrote this file"}};
        gm_h5_write_opts o;
        h5msc_write_opts_default(&o);
        o.force = 1; /* onto the run's reserved temporary */
        o.gmss = a;
        o.ngmss = na;
        o.text = tx;
        o.ntext = 2;
        o.log = in->log;
        s = h5msc_write_results(path, in->res, &o, e);
    }
    for (int k = 0; k < d->ncase; k++)
        free(qT[k]);
    free(psiT);
    free(fhz);
    return s;
}
