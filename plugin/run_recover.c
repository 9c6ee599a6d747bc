/* run_recover.c — the recovery stages: Appendix C recovery, the reference
 * check, the modal accelerations, and the recovery CSV outputs.  Split from
 * run.c: the run's state and the functions these files share are in
 * run_priv.h. */
#include "run_priv.h"

/* rcond of M~ below which a run warns about the recovered eigenvalues'
 * accuracy (1e-15 / rcond > 1e-7). */
#define RUN_RCOND_WARN 1e-8
/* Orthogonality residuals of the recovered modes (method §10: max
 * |V'M~V - I| and the relative off-diagonal of V'K~V) above which a run
 * warns: the bounds treat the LV modes as uncoupled, and a residual of
 * 1e-6 is already 1e5 times what the sample and the stick models give
 * (5.6e-13 and 3.6e-14 on the sample). */
#define RUN_ORTHO_WARN 1e-6

/* ---- stages ----------------------------------------------------------------- */

int run_stage_recover(run_state *st, gm_err *e)
{
    gm_recover_input in = {st->ni,      st->C,       st->Sd,
                           st->phi_ic_i, st->omega_c, st->omega_d,
                           st->m_di_i,   st->M_iid_i,
                           st->c->m0 == JOB_M0_ZERO ? NULL : st->M0_i};
    int s = recover_modes(&in, &st->rec, e);
    if (!s) {
        /* Psi of the chosen components for the core calls; st->rec.Psi
           becomes 6 x L, rows of components outside the interface zero
           (what the output stage writes) */
        int L = st->rec.L, ni = st->ni;
        st->Psi_i = st->rec.Psi;
        st->rec.Psi = gm_calloc_array((size_t)6 * L + 1, sizeof(double));
        if (!st->rec.Psi) {
            st->rec.Psi = st->Psi_i;
            st->Psi_i = NULL;
            return gm_err_set(e, GMSS_E_NOMEM, "out of memory");
        }
        for (int l = 0; l < L; l++)
            for (int a = 0; a < ni; a++)
                st->rec.Psi[st->icomp[a] + 6 * (size_t)l] =
                    st->Psi_i[a + (size_t)ni * l];
    }
    size_t need = recover_root_table(&st->rec, NULL, 0);
    char *tab = malloc(need + 1);
    if (tab) {
        recover_root_table(&st->rec, tab, need + 1);
        gm_logf(st->log, s ? GMSS_LOG_ERROR : GMSS_LOG_INFO,
                "Appendix C root table (%d roots):\n%s", st->rec.nroot, tab);
        free(tab);
    }
    if (s)
        return gm_err_prefix(e, "Appendix C recovery: ");
    int ncls[4] = {0, 0, 0, 0};
    for (int r = 0; r < st->rec.nroot; r++)
        if (st->rec.root[r].cls >= 0 && st->rec.root[r].cls < 4)
            ncls[st->rec.root[r].cls]++;
    gm_logf(st->log, GMSS_LOG_INFO,
            "recovered %d LV modes (M0 = %s); spurious roots: %d complex, %d "
            "null-mass, %d paired; orthogonality |V'MV-I| %.2e, "
            "|V'KV| off-diagonal %.2e",
            st->rec.L, job_m0_name(st->c->m0),
            ncls[1], ncls[2], ncls[3], st->rec.ortho_mass,
            st->rec.ortho_stiff);
    if (!(st->rec.ortho_mass <= RUN_ORTHO_WARN) ||
        !(st->rec.ortho_stiff <= RUN_ORTHO_WARN))
        gm_logf(st->log, GMSS_LOG_WARNING,
                "recovery: the recovered LV modes are not orthogonal: max "
                "|V'M~V - I| = %.2e, max off-diagonal |V'K~V| (relative) = "
                "%.2e, above %.0e (method §10): the bounds treat the LV "
                "modes as uncoupled", st->rec.ortho_mass,
                st->rec.ortho_stiff, RUN_ORTHO_WARN);
    /* accepted but ill-conditioned M~: say what accuracy to expect (the
     * measured bound of core/recover.h, GM_RECOVER_RCOND_MIN) */
    if (st->rec.rcond_Mt < RUN_RCOND_WARN)
        gm_logf(st->log, GMSS_LOG_WARNING,
                "recovery: M~ is ill-conditioned (rcond %.2e): recovered LV "
                "eigenvalues may be off by up to about %.1e relative "
                "(1e-15 / rcond); check the composite and dummy interface "
                "data", st->rec.rcond_Mt, 1e-15 / st->rec.rcond_Mt);
    run_jb_printf(&st->js,
                  "\"recovery\":{\"m0\":\"%s\",\"lv_modes\":%d,\"roots\":%d,"
                  "\"spurious_complex\":%d,\"spurious_null_mass\":%d,"
                  "\"spurious_paired\":%d,\"ortho_mass\":%.3e,"
                  "\"ortho_stiff\":%.3e,\"rcond_Mt\":%.3e,"
                  "\"first_elastic_hz\":[",
                  job_m0_name(st->c->m0), st->rec.L,
                  st->rec.nroot, ncls[1], ncls[2], ncls[3], st->rec.ortho_mass,
                  st->rec.ortho_stiff, st->rec.rcond_Mt);
    int shown = 0;
    for (int l = 0; l < st->rec.L && shown < 6; l++)
        if (st->rec.Omega[l] >= TWO_PI * RUN_RIGID_HZ)
            run_jb_printf(&st->js, "%s%.9g", shown++ ? "," : "",
                          st->rec.Omega[l] / TWO_PI);
    run_jb_printf(&st->js, "],\"root_table\":[");
    for (int q = 0; q < st->rec.nroot; q++) {
        const gm_root *rt = &st->rec.root[q];
        run_jb_printf(&st->js,
                      "%s{\"lambda_re\":%.12g,\"lambda_im\":%.12g,"
                      "\"freq_hz\":%.9g,\"g\":%.6g,\"class\":\"%s\","
                      "\"reason\":\"%s\",\"nearest_dummy_hz\":%.9g,"
                      "\"dummy\":%d,\"attach\":%.6g,\"zeta_hz\":%.9g,"
                      "\"margin\":%.6g,\"trunc_est\":%.6g,\"refuses\":%d}",
                      q ? "," : "", rt->lambda_re, rt->lambda_im, rt->freq_hz,
                      rt->g, recover_class_name(rt->cls), rt->reason,
                      rt->nearest_d_hz, rt->dummy + 1,
                      isfinite(rt->attach) ? rt->attach : -1,
                      isfinite(rt->zeta_hz) ? rt->zeta_hz : -1,
                      isfinite(rt->margin) ? rt->margin : -1,
                      isfinite(rt->trunc_est) ? rt->trunc_est : -1,
                      rt->problem);
    }
    run_jb_printf(&st->js, "]},");
    if (st->c->recovered_damping == JOB_RDAMP_ENERGY)
        return recover_damping_energy(&st->rec, st->xi_c, e);
    if (st->c->lv_damping_table) {
        double *f = NULL, *z = NULL;
        int n = 0;
        int s2 = run_read_curve(st->c->lv_damping_table, "[recovery] lv_damping",
                                "freq_hz", "zeta", 0, &n, &f, &z, e);
        for (int k = 0; !s2 && k < n; k++)
            if (!(z[k] >= 0 && z[k] < 1))
                s2 = gm_err_set(e, GMSS_E_FORMAT,
                                "[recovery] lv_damping: %s: row %d: zeta "
                                "%.9g outside [0, 1)",
                                st->c->lv_damping_table, k + 1, z[k]);
        if (!s2) {
            s2 = recover_damping_table(&st->rec, n, f, z, e);
            if (s2)
                gm_err_prefix(e, "[recovery] lv_damping: %s: ",
                              st->c->lv_damping_table);
        }
        if (!s2)
            gm_logf(st->log, GMSS_LOG_INFO,
                    "recovered-mode damping: table %s (%d rows, %.4g .. "
                    "%.4g Hz, linear, constant beyond its ends)",
                    st->c->lv_damping_table, n, f[0], f[n - 1]);
        free(f);
        free(z);
        return s2;
    }
    double f1 = 1.0, z1 = st->c->lv_damping;
    return recover_damping_table(&st->rec, 1, &f1, &z1, e);
}

/* Compare the recovered elastic frequencies with a reference table. */
int run_stage_reference(run_state *st, gm_err *e)
{
    const char *path = st->refs->lv_modes;
    gm_file tf;
    int s = run_read_table(path, "reference LV modes", &tf, e);
    if (s)
        return s;
    const gm_table *t = &tf.series[0];
    int jf;
    if ((s = run_need_col(t, path, "freq_hz", &jf, e))) {
        gm_file_free(&tf);
        return s;
    }
    double worst = 0;
    int worst_mode = 0, n = 0, l = 0;
    for (int32_t r = 0; r < t->nrow; r++) {
        double fr = t->data[(size_t)r * t->ncol + jf];
        if (fr < RUN_RIGID_HZ)
            continue;
        while (l < st->rec.L && st->rec.Omega[l] < TWO_PI * RUN_RIGID_HZ)
            l++;
        if (l >= st->rec.L)
            break;
        double err = fabs(st->rec.Omega[l] / TWO_PI - fr) / fr;
        if (err > worst) {
            worst = err;
            worst_mode = n + 1;
        }
        n++;
        l++;
    }
    gm_file_free(&tf);
    gm_logf(st->log, GMSS_LOG_INFO,
            "recovered vs direct eigen-solution (%s): %d elastic modes, "
            "largest relative frequency error %.3e (elastic mode %d)",
            path, n, worst, worst_mode);
    run_jb_printf(&st->js,
                  "\"reference\":{\"elastic_modes\":%d,\"max_rel_freq_error\":%.3e,"
                  "\"worst_elastic_mode\":%d},",
                  n, worst, worst_mode);
    return GMSS_OK;
}

int run_stage_accel(run_state *st, gm_err *e)
{
    const gm_recovery *r = &st->rec;
    int C = st->C, L = r->L, nt = st->nt;
    st->F_c = gm_calloc_array((size_t)C * nt, sizeof(double));
    st->Qdd = gm_calloc_array((size_t)L * nt, sizeof(double));
    if (!st->F_c || !st->Qdd)
        return gm_err_set(e, GMSS_E_NOMEM, "out of memory (forcing %d x %d)",
                          C, nt);
    int s = recover_composite_forcing(C, nt, st->dt, st->omega_c, st->xi_c,
                                      st->qdd_c, st->qd_c, st->q_c, st->F_c,
                                      st->log, e);
    if (s)
        return gm_err_prefix(e, "composite modal forcing [C-1]: ");
    /* issue 15: the recovered modes from the event's initial state */
    s = recover_accel_forcing_start(r, nt, st->dt, st->F_c, st->start,
                                    st->Qdd, e);
    if (s)
        return gm_err_prefix(e, "forcing route: ");
    const char *route = "forcing";
    if (st->c->route != JOB_ROUTE_FORCING) {
        double *A = gm_calloc_array((size_t)L * nt, sizeof(double));
        double *diff = gm_calloc_array((size_t)L, sizeof(double));
        if (!A || !diff) {
            free(A);
            free(diff);
            return gm_err_set(e, GMSS_E_NOMEM, "out of memory");
        }
        if (st->c->route == JOB_ROUTE_PENCIL) {
            route = "pencil";
            s = recover_accel_pencil_start(r, nt, st->dt, st->F_c, st->start,
                                           A, e);
        } else if (st->c->route == JOB_ROUTE_APPROX1) {
            route = "approx1";
            s = recover_accel_approx1_start(r, st->xi_d, nt, st->dt,
                                            st->qdd_c, st->start, A, e);
        } else {
            route = "approx2";
            s = recover_accel_approx2_start(r, st->xi_d, nt, st->dt,
                                            st->qdd_c, st->start, A, e);
        }
        if (!s) {
            double worst = recover_accel_compare(L, nt, A, st->Qdd, diff,
                                                 st->log, route);
            gm_logf(st->log, GMSS_LOG_INFO,
                    "route %s: largest peak difference from the forcing "
                    "route %.1f %%",
                    route, 100 * worst);
            run_jb_printf(&st->js, "\"route_vs_forcing_max_peak_diff\":%.4g,",
                          worst);
            memcpy(st->Qdd, A, (size_t)L * nt * sizeof(double));
        }
        free(A);
        free(diff);
        if (s)
            return gm_err_prefix(e, "route %s: ", route);
    }
    double peak = 0;
    for (size_t j = 0; j < (size_t)L * nt; j++)
        peak = fmax(peak, fabs(st->Qdd[j]));
    gm_logf(st->log, GMSS_LOG_INFO,
            "modal accelerations of %d recovered modes by the %s route, %d "
            "samples at dt %.4g s; largest |Qdd| %.4g",
            L, route, nt, st->dt, peak);
    run_jb_printf(&st->js,
                  "\"accelerations\":{\"route\":\"%s\",\"samples\":%d,\"dt\":%.9g,"
                  "\"max_abs\":%.6g},",
                  route, nt, st->dt, peak);
    return GMSS_OK;
}


/* Recovered modes (once) and each event's modal accelerations as CSV. */
int run_stage_write_recovery(run_state *st, int first_event, gm_err *e)
{
    const gm_recovery *r = &st->rec;
    int L = r->L, nt = st->nt;
    char path[2 * GM_ERR_MSG_MAX], final[2 * GM_ERR_MSG_MAX];
    gm_table t;
    int s;
    if (first_event) {
        memset(&t, 0, sizeof t);
        t.ncol = 9;
        t.nrow = L;
        t.colname = gm_calloc_array(9, sizeof *t.colname);
        t.data = gm_calloc_array((size_t)L * 9, sizeof(double));
        if (!t.colname || !t.data) {
            gm_table_free(&t);
            return gm_err_set(e, GMSS_E_NOMEM, "out of memory");
        }
        static const char *const head[3] = {"mode", "freq_hz", "zeta"};
        for (int j = 0; j < 3; j++)
            snprintf(t.colname[j], sizeof t.colname[j], "%s", head[j]);
        for (int i = 0; i < 6; i++)
            snprintf(t.colname[3 + i], sizeof t.colname[3 + i], "psi_%s",
                     run_comp_names[i]);
        for (int l = 0; l < L; l++) {
            double *row = t.data + (size_t)l * 9;
            row[0] = l + 1;
            row[1] = r->Omega[l] / TWO_PI;
            row[2] = r->xi ? r->xi[l] : 0;
            for (int i = 0; i < 6; i++)
                row[3 + i] = r->Psi[i + (size_t)6 * l];
        }
        s = run_out_path(st, "_recovered_modes.csv", final, sizeof final, e);
        if (!s)
            s = run_out_reserve(st, final, path, sizeof path, e);
        if (!s)
            s = csv_write_table(&t, path,
                                "gmss: LV modes loaded by M0, recovered by "
                                "Appendix C; psi = interface shapes [C-11]",
                                e);
        if (s)
            gm_err_prefix(e, "%s: ", final);
        gm_table_free(&t);
        if (s)
            return s;
    }
    memset(&t, 0, sizeof t);
    t.ncol = L + 1;
    t.nrow = nt;
    t.colname = gm_calloc_array((size_t)L + 1, sizeof *t.colname);
    t.data = gm_calloc_array((size_t)nt * (L + 1), sizeof(double));
    if (!t.colname || !t.data) {
        gm_table_free(&t);
        return gm_err_set(e, GMSS_E_NOMEM, "out of memory");
    }
    snprintf(t.colname[0], sizeof t.colname[0], "time");
    for (int l = 0; l < L; l++)
        snprintf(t.colname[l + 1], sizeof t.colname[l + 1], "Qdd_%d", l + 1);
    for (int k = 0; k < nt; k++) {
        double *row = t.data + (size_t)k * (L + 1);
        row[0] = k * st->dt;
        for (int l = 0; l < L; l++)
            row[l + 1] = st->Qdd[l + (size_t)L * k];
    }
    char suffix[96];
    snprintf(suffix, sizeof suffix, "_%s_qddot.csv", st->ev->name);
    s = run_out_path(st, suffix, final, sizeof final, e);
    if (!s)
        s = run_out_reserve(st, final, path, sizeof path, e);
    if (!s)
        s = csv_write_table(&t, path,
                            "gmss: modal accelerations of the recovered LV "
                            "modes",
                            e);
    if (s)
        gm_err_prefix(e, "%s: ", final);
    gm_table_free(&t);
    return s;
}
