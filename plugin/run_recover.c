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
    /* issue 17: a multi-point interface with the boundary stiffnesses
       (generalised [C-10], doc/recovery.md "Multi-point interfaces") */
    gm_recover_boundary bd = {.K_bbd = st->K_bbd, .K0 = st->K0};
    int s = st->ngrid > 1 ? recover_modes_ex(&in, &bd, &st->rec, e)
                          : recover_modes(&in, &st->rec, e);
    if (!s) {
        /* Psi of the chosen components for the core calls; st->rec.Psi
           becomes n6 x L (6 x L with one grid), rows of components
           outside the interface zero (what the output stage writes) */
        int L = st->rec.L, ni = st->ni, n6 = st->n6;
        st->Psi_i = st->rec.Psi;
        st->rec.Psi = gm_calloc_array((size_t)n6 * L + 1, sizeof(double));
        if (!st->rec.Psi) {
            st->rec.Psi = st->Psi_i;
            st->Psi_i = NULL;
            return gm_err_set(e, GMSS_E_NOMEM, "out of memory");
        }
        for (int l = 0; l < L; l++)
            for (int a = 0; a < ni; a++)
                st->rec.Psi[st->icomp[a] + (size_t)n6 * l] =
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
    json_t *jr = run_js_obj(st, st->js, "recovery");
    run_js_set(st, jr, "m0", run_js_str(job_m0_name(st->c->m0)));
    run_js_set(st, jr, "lv_modes", json_integer(st->rec.L));
    if (st->ngrid > 1) { /* issue 17: a multi-point interface */
        char dn[32];
        json_t *ji = run_js_obj(st, jr, "interface");
        json_t *jg = run_js_arr(st, ji, "grids");
        for (int g = 0; g < st->c->n_interface_grids; g++)
            run_js_add(st, jg, json_integer(st->c->interface_grid_ids[g]));
        json_t *jd = run_js_arr(st, ji, "dofs");
        for (int a = 0; a < st->ni; a++)
            run_js_add(st, jd, run_js_str(run_dof_name(st, a, dn, sizeof dn)));
        run_js_set(st, ji, "n_i", json_integer(st->ni));
        run_js_set(st, ji, "K0",
                   run_js_str(!st->K0                ? "0"
                              : st->K0 == st->K_bbs ? "spacecraft K_bb"
                                                    : "dummy K_bb,d"));
    }
    run_js_set(st, jr, "roots", json_integer(st->rec.nroot));
    run_js_set(st, jr, "spurious_complex", json_integer(ncls[1]));
    run_js_set(st, jr, "spurious_null_mass", json_integer(ncls[2]));
    run_js_set(st, jr, "spurious_paired", json_integer(ncls[3]));
    run_js_set(st, jr, "ortho_mass", run_js_num("%.3e", st->rec.ortho_mass));
    run_js_set(st, jr, "ortho_stiff",
               run_js_num("%.3e", st->rec.ortho_stiff));
    run_js_set(st, jr, "rcond_Mt", run_js_num("%.3e", st->rec.rcond_Mt));
    json_t *jf = run_js_arr(st, jr, "first_elastic_hz");
    int shown = 0;
    for (int l = 0; l < st->rec.L && shown < 6; l++)
        if (st->rec.Omega[l] >= TWO_PI * RUN_RIGID_HZ) {
            run_js_add(st, jf, run_js_num("%.9g", st->rec.Omega[l] / TWO_PI));
            shown++;
        }
    json_t *jt = run_js_arr(st, jr, "root_table");
    for (int q = 0; q < st->rec.nroot; q++) {
        const gm_root *rt = &st->rec.root[q];
        json_t *o = run_js_add_obj(st, jt);
        run_js_set(st, o, "lambda_re", run_js_num("%.12g", rt->lambda_re));
        run_js_set(st, o, "lambda_im", run_js_num("%.12g", rt->lambda_im));
        run_js_set(st, o, "freq_hz", run_js_num("%.9g", rt->freq_hz));
        run_js_set(st, o, "g", run_js_num("%.6g", rt->g));
        run_js_set(st, o, "class", run_js_str(recover_class_name(rt->cls)));
        run_js_set(st, o, "reason", run_js_str(rt->reason));
        run_js_set(st, o, "nearest_dummy_hz",
                   run_js_num("%.9g", rt->nearest_d_hz));
        run_js_set(st, o, "dummy", json_integer(rt->dummy + 1));
        run_js_set(st, o, "attach",
                   run_js_num("%.6g", isfinite(rt->attach) ? rt->attach : -1));
        run_js_set(st, o, "zeta_hz",
                   run_js_num("%.9g",
                              isfinite(rt->zeta_hz) ? rt->zeta_hz : -1));
        run_js_set(st, o, "margin",
                   run_js_num("%.6g", isfinite(rt->margin) ? rt->margin : -1));
        run_js_set(st, o, "trunc_est",
                   run_js_num("%.6g",
                              isfinite(rt->trunc_est) ? rt->trunc_est : -1));
        run_js_set(st, o, "refuses", json_integer(rt->problem));
    }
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
    json_t *jr = run_js_obj(st, st->js, "reference");
    run_js_set(st, jr, "elastic_modes", json_integer(n));
    run_js_set(st, jr, "max_rel_freq_error", run_js_num("%.3e", worst));
    run_js_set(st, jr, "worst_elastic_mode", json_integer(worst_mode));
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
            run_js_set(st, st->jev, "route_vs_forcing_max_peak_diff",
                       run_js_num("%.4g", worst));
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
    json_t *ja = run_js_obj(st, st->jev, "accelerations");
    run_js_set(st, ja, "route", run_js_str(route));
    run_js_set(st, ja, "samples", json_integer(nt));
    run_js_set(st, ja, "dt", run_js_num("%.9g", st->dt));
    run_js_set(st, ja, "max_abs", run_js_num("%.6g", peak));
    return GMSS_OK;
}


/* Table t as the CSV output BASENAME<suffix> (onto its reserved
 * temporary: it moves onto its name with the others in outs_commit);
 * errors prefixed with the output's name. */
static int write_csv_output(run_state *st, const char *suffix,
                            const gm_table *t, const char *comment, gm_err *e)
{
    char path[2 * GM_ERR_MSG_MAX], final[2 * GM_ERR_MSG_MAX];
    int s = run_out_path(st, suffix, final, sizeof final, e);
    if (!s)
        s = run_out_reserve(st, final, path, sizeof path, e);
    if (!s)
        s = csv_write_table(t, path, comment, e);
    if (s)
        gm_err_prefix(e, "%s: ", final);
    return s;
}

/* Recovered modes (once) and each event's modal accelerations as CSV. */
int run_stage_write_recovery(run_state *st, int first_event, gm_err *e)
{
    const gm_recovery *r = &st->rec;
    int L = r->L, nt = st->nt;
    gm_table t;
    int s;
    if (first_event) {
        /* psi_T1 .. psi_R3 (one grid) or psi_117_T1 ... (issue 17, a
           multi-point interface: the n_i DOFs in interface_grids order) */
        int n6 = st->n6, nc = 3 + n6;
        memset(&t, 0, sizeof t);
        t.ncol = nc;
        t.nrow = L;
        t.colname = gm_calloc_array((size_t)nc, sizeof *t.colname);
        t.data = gm_calloc_array((size_t)L * nc, sizeof(double));
        if (!t.colname || !t.data) {
            gm_table_free(&t);
            return gm_err_set(e, GMSS_E_NOMEM, "out of memory");
        }
        static const char *const head[3] = {"mode", "freq_hz", "zeta"};
        for (int j = 0; j < 3; j++)
            snprintf(t.colname[j], sizeof t.colname[j], "%s", head[j]);
        for (int i = 0; i < n6; i++) {
            char dn[32];
            snprintf(t.colname[3 + i], sizeof t.colname[3 + i], "psi_%s",
                     st->ngrid > 1 ? run_dof_name(st, i, dn, sizeof dn)
                                   : run_comp_names[i]);
        }
        for (int l = 0; l < L; l++) {
            double *row = t.data + (size_t)l * nc;
            row[0] = l + 1;
            row[1] = r->Omega[l] / TWO_PI;
            row[2] = r->xi ? r->xi[l] : 0;
            for (int i = 0; i < n6; i++)
                row[3 + i] = r->Psi[i + (size_t)n6 * l];
        }
        s = write_csv_output(st, "_recovered_modes.csv", &t,
                             "gmss: LV modes loaded by M0, recovered by "
                             "Appendix C; psi = interface shapes [C-11]",
                             e);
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
    s = write_csv_output(st, suffix, &t,
                         "gmss: modal accelerations of the recovered LV "
                         "modes",
                         e);
    gm_table_free(&t);
    return s;
}
