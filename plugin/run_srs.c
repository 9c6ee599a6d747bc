/* run_srs.c — the srs stage (gmss srs).  Split from run.c: the run's state
 * and the functions these files share are in run_priv.h. */
#include "run_priv.h"

/* ======================================================================
 * The srs stage (gmss srs JOB.ini, GM_RUN_TO_SRS): the modal shock spectra
 * of the recovered Qdd_l(t) that give v0l (method §3, §4), written as CSV,
 * and the run stops there.  The numbers are the ones run_stage_bound uses:
 * the same grid [1/2, 2] Omega_l with [srs] points log points, the same
 * padding ([srs] pad_periods periods of the band's lowest frequency),
 * bound_v0_peak_pad's refined peak and pair_params_derive's omega1, xi1
 * [R-14].
 * ====================================================================== */

/* One event: BASENAME_EVENT_srs.csv (mode, freq_hz, pseudo_acc: the coarse
 * band of every elastic LV mode) and BASENAME_EVENT_v0.csv (one row per
 * LV mode). */
int run_srs_v0(run_state *st, gm_table *tv_out, gm_table *tc_out,
               int *nrig_out, double *xv_out, double *Amax_out,
               int32_t *nunder_out, gm_err *e)
{
    const gm_job *c = st->c;
    const gm_recovery *r = &st->rec;
    int L = r->L, S = st->S, nt = st->nt;
    int npts = c->srs_points;
    if (S < 1)
        return gm_err_set(e, GMSS_E_ARG, "srs: the spacecraft has no modes");
    /* the v0 damping: one ratio, or the spacecraft's (uniform) xi_s */
    double xv = c->srs_damping;
    if (c->srs_damping_spacecraft) {
        xv = st->xi_s[0];
        for (int q = 1; q < S; q++)
            if (st->xi_s[q] != xv)
                return gm_err_set(e, GMSS_E_ARG,
                                  "srs: spacecraft damping differs between "
                                  "modes (mode 1 %.6g, mode %d %.6g): give "
                                  "[srs] damping = a number",
                                  xv, q + 1, st->xi_s[q]);
    }
    /* residual mass: M_res = M_ii - sum_s m_si m_si^T */
    int ni = st->ni;
    double Mres[RUN_MAX_NI2], m_is[RUN_MAX_NI]; /* n_i <= RUN_MAX_NI (issue 17) */
    for (int j = 0; j < ni; j++)
        for (int i = 0; i < ni; i++) {
            double v = st->M_ii_i[i + ni * j];
            for (int q = 0; q < S; q++)
                v -= st->m_si_i[q + (size_t)S * i] *
                     st->m_si_i[q + (size_t)S * j];
            Mres[i + ni * j] = v;
        }
    for (int i = 0; i < ni; i++)
        m_is[i] = st->m_si_i[(size_t)S * i]; /* spacecraft mode 1: R unused */
    const double *M0 = c->m0 == JOB_M0_ZERO ? NULL : st->M0_i;

    int32_t *rigid = gm_calloc_array((size_t)L, sizeof *rigid);
    double *h = gm_calloc_array((size_t)nt, sizeof *h);
    double *f = gm_calloc_array((size_t)npts, sizeof *f);
    double *a = gm_calloc_array((size_t)npts, sizeof *a);
    gm_table tc, tv;
    memset(&tc, 0, sizeof tc);
    memset(&tv, 0, sizeof tv);
    int s = GMSS_OK;
    if (!rigid || !h || !f || !a) {
        s = gm_err_set(e, GMSS_E_NOMEM, "srs: out of memory");
        goto done;
    }
    int nrig = bound_rigid_detect(L, r->Omega, c->rigid_threshold_hz, rigid);
    enum { NV = 11 };
    static const char *const vhead[NV] = {
        "mode", "freq_hz", "rigid", "one_plus_M_l", "omega1_hz", "xi1",
        "srs_damping", "A_peak", "f_peak_hz", "omega1_v0", "v0"};
    tv.ncol = NV;
    tv.nrow = L;
    tv.colname = gm_calloc_array(NV, sizeof *tv.colname);
    tv.data = gm_calloc_array((size_t)L * NV, sizeof(double));
    tc.ncol = 3;
    tc.nrow = (L - nrig) * npts;
    tc.colname = gm_calloc_array(3, sizeof *tc.colname);
    tc.data = gm_calloc_array((size_t)(tc.nrow > 0 ? tc.nrow : 1) * 3,
                              sizeof(double));
    if (!tv.colname || !tv.data || !tc.colname || !tc.data) {
        s = gm_err_set(e, GMSS_E_NOMEM, "srs: out of memory");
        goto done;
    }
    for (int j = 0; j < NV; j++)
        snprintf(tv.colname[j], sizeof tv.colname[j], "%s", vhead[j]);
    snprintf(tc.colname[0], sizeof tc.colname[0], "mode");
    snprintf(tc.colname[1], sizeof tc.colname[1], "freq_hz");
    snprintf(tc.colname[2], sizeof tc.colname[2], "pseudo_acc");
    int32_t nunder = 0;
    double Amax = 0;
    int64_t crow = 0;
    for (int l = 0; l < L && !s; l++) {
        if ((s = run_span_progress(st, "LV modes", (double)l / L, e)))
            break;
        for (int k = 0; k < nt; k++)
            h[k] = st->Qdd[l + (size_t)L * k];
        double *row = tv.data + (size_t)l * NV;
        gm_pair_params pp;
        s = pair_params_derive(rigid[l] ? 0.0 : r->Omega[l], r->xi[l],
                               (size_t)ni, st->Psi_i + (size_t)ni * l, Mres,
                               M0, m_is,
                               st->omega_s[0], st->xi_s[0], &pp, e);
        if (s)
            break;
        row[0] = l + 1;
        row[1] = r->Omega[l] / TWO_PI;
        row[2] = rigid[l] ? 1 : 0;
        row[3] = 1 + pp.M_l;
        row[4] = pp.omega1 / TWO_PI;
        row[5] = pp.xi1;
        row[6] = xv;
        if (rigid[l]) {
            /* rigid-body modes do not use v0 (their pair bound is [R-D]);
               omega1_v0 holds max |Qdd_l| as in the bounds' diagnostics */
            double m = 0;
            for (int k = 0; k < nt; k++)
                m = fmax(m, fabs(h[k]));
            row[9] = m;
            continue;
        }
        /* the coarse band (stage 1 of bound_v0_peak), then the refined
           peak bound_run uses */
        double f0 = r->Omega[l] / TWO_PI;
        int64_t npad = bound_pad_samples(c->srs_pad_periods, 0.5 * f0,
                                         st->dt);
        s = npad < 0 ? gm_err_set(e, (int)npad, "srs: padding of %.6g "
                                  "periods of %.6g Hz at dt %.6g s",
                                  c->srs_pad_periods, 0.5 * f0, st->dt)
                     : gm_srs_logspace(0.5 * f0, 2.0 * f0, npts, f, e);
        if (!s)
            s = gm_srs(h, nt, st->dt, npad, f, npts, xv, GM_SRS_PSEUDO, NULL,
                       a, NULL, NULL, NULL, e);
        double A = 0, fp = 0, v0 = 0;
        if (!s)
            s = bound_v0_peak_pad(h, nt, st->dt, r->Omega[l], xv, 0.5, 2.0,
                                  npts, GM_BOUND_V0_REFINE,
                                  c->srs_pad_periods, &A, &fp, &nunder, e);
        if (!s)
            s = pair_v0(pp.omega1, pp.xi1, xv, A, &v0, e); /* */
        if (s) {
            gm_err_prefix(e, "srs: LV mode %d (%.6g Hz): ", l + 1, f0);
            break;
        }
        for (int j = 0; j < npts; j++, crow++) {
            double *cr = tc.data + (size_t)crow * 3;
            cr[0] = l + 1;
            cr[1] = f[j];
            cr[2] = a[j];
        }
        row[7] = A;
        row[8] = fp;
        row[9] = pp.omega1 * v0;
        row[10] = v0;
        Amax = fmax(Amax, A);
    }
    if (s)
        goto done;
    if (nunder)
        gm_logf(st->log, GMSS_LOG_WARNING,
                "srs: %d spectrum points have fewer than %d samples per "
                "cycle (dt %.6g s): resample the LV histories",
                nunder, GM_SRS_MIN_PPC, st->dt);
    *tv_out = tv;
    *tc_out = tc;
    memset(&tv, 0, sizeof tv);
    memset(&tc, 0, sizeof tc);
    *nrig_out = nrig;
    *xv_out = xv;
    *Amax_out = Amax;
    *nunder_out = nunder;
done:
    free(rigid);
    free(h);
    free(f);
    free(a);
    gm_table_free(&tc);
    gm_table_free(&tv);
    return s;
}

/* One event: the tables of run_srs_v0 written as CSV. */
int run_stage_srs(run_state *st, gm_err *e)
{
    const gm_job *c = st->c;
    int L = st->rec.L, npts = c->srs_points, nrig = 0;
    int32_t nunder = 0;
    double xv = 0, Amax = 0;
    gm_table tc, tv;
    int s = run_srs_v0(st, &tv, &tc, &nrig, &xv, &Amax, &nunder, e);
    if (s)
        return s;
    char pc[2 * GM_ERR_MSG_MAX], pv[2 * GM_ERR_MSG_MAX], suffix[96];
    snprintf(suffix, sizeof suffix, "_%s_srs.csv", st->ev->name);
    s = run_out_path(st, suffix, pc, sizeof pc, e);
    snprintf(suffix, sizeof suffix, "_%s_v0.csv", st->ev->name);
    if (!s)
        s = run_out_path(st, suffix, pv, sizeof pv, e);
    char tpc[2 * GM_ERR_MSG_MAX], tpv[2 * GM_ERR_MSG_MAX];
    if (!s && tc.nrow > 0)
        s = run_out_reserve(st, pc, tpc, sizeof tpc, e);
    if (!s)
        s = run_out_reserve(st, pv, tpv, sizeof tpv, e);
    char comment[512];
    snprintf(comment, sizeof comment,
             "gmss srs: pseudo-acceleration SRS of the recovered modal "
             "accelerations Qdd_l, event %s\n"
             "damping %.6g, %d log points over [Omega_l/2, 2 Omega_l] per "
             "elastic LV mode, zero padding of %.6g periods of Omega_l/2 "
             "([srs] pad_periods)\n"
             "columns: mode (LV mode l), freq_hz (oscillator), pseudo_acc "
             "(w^2 max|z|, units of Qdd)",
             st->ev->name, xv, npts, c->srs_pad_periods);
    if (!s && tc.nrow > 0 && (s = csv_write_table(&tc, tpc, comment, e)))
        gm_err_prefix(e, "%s: ", pc);
    snprintf(comment, sizeof comment,
             "gmss srs: v0 per LV mode [R-29] omega1 v0 = e (xi1 + xi) "
             "A_peak, event %s\n"
             "A_peak, f_peak_hz: refined peak of the SRS over [Omega_l/2, "
             "2 Omega_l]; omega1 = Omega_l/sqrt(1 + M_l), xi1 = "
             "xi_l/sqrt(1 + M_l) [R-14]\n"
             "rigid = 1: a rigid-body mode (no v0; omega1_v0 = max|Qdd_l|)",
             st->ev->name);
    if (!s && (s = csv_write_table(&tv, tpv, comment, e)))
        gm_err_prefix(e, "%s: ", pv);
    if (s)
        goto done; /* the run's temporaries go in outs_discard */
    gm_logf(st->log, GMSS_LOG_INFO,
            "srs, event %s: %d elastic LV modes (%d rigid), damping %.4g, "
            "largest A_peak %.6g; %s and %s written when the run ends",
            st->ev->name, L - nrig, nrig, xv, Amax, pc, pv);
    json_t *js = run_js_obj(st, st->jev, "srs");
    run_js_set(st, js, "damping", run_js_num("%.9g", xv));
    run_js_set(st, js, "points", json_integer(npts));
    run_js_set(st, js, "elastic", json_integer(L - nrig));
    run_js_set(st, js, "rigid", json_integer(nrig));
    run_js_set(st, js, "max_A_peak", run_js_num("%.9g", Amax));
    run_js_set(st, js, "under_sampled", json_integer((int)nunder));
    run_js_set(st, js, "srs_curves", run_js_str(tc.nrow > 0 ? pc : ""));
    run_js_set(st, js, "srs_v0", run_js_str(pv));
done:
    gm_table_free(&tc);
    gm_table_free(&tv);
    return s;
}
