/* run_bound.c — the bound cases and the bounds stage.  Split from run.c: the
 * run's state and the functions these files share are in run_priv.h. */
#include "run_priv.h"

#include "massive.h"

int run_make_cases(run_state *st, gm_err *e)
{
    static const struct {
        unsigned bit;
        gm_bound_form f;
    } forms[] = {{JOB_FORM_PAPER, GM_BFORM_PAPER},
                 {JOB_FORM_EXACT, GM_BFORM_EXACT},
                 {JOB_FORM_SRS_COUPLED, GM_BFORM_SRS_COUPLED}};
    static const struct {
        unsigned bit;
        gm_bound_comb r;
    } rules[] = {{JOB_COMBINE_ABS, GM_COMB_ABS},
                 {JOB_COMBINE_RSS, GM_COMB_RSS},
                 {JOB_COMBINE_WEIGHTED, GM_COMB_WEIGHTED},
                 {JOB_COMBINE_QS_RSS, GM_COMB_QSRSS}};
    static const struct {
        unsigned bit;
        gm_bound_comb r;
    } sc_rules[] = {{JOB_COMBINE_ABS, GM_COMB_ABS},
                    {JOB_COMBINE_RSS, GM_COMB_RSS},
                    {JOB_COMBINE_WEIGHTED, GM_COMB_WEIGHTED},
                    {JOB_COMBINE_CQC, GM_COMB_CQC},
                    {JOB_COMBINE_DSC, GM_COMB_DSC}};
    gm_bound_tune tune = st->c->tuning == JOB_TUNING_GLOBAL  ? GM_TUNE_GLOBAL
                         : st->c->tuning == JOB_TUNING_LOCAL ? GM_TUNE_LOCAL
                                                             : GM_TUNE_NONE;
    st->ncase = 0;
    for (size_t a = 0; a < 3; a++) {
        if (!(st->c->forms & forms[a].bit))
            continue;
        for (size_t b = 0; b < 4; b++) {
            if (!(st->c->combine_lv & rules[b].bit))
                continue;
            for (size_t d = 0; d < 5; d++) {
                if (!(st->c->combine_sc & sc_rules[d].bit))
                    continue;
                if (st->ncase >= GM_BOUND_MAX_CASES)
                    return gm_err_set(e, GMSS_E_LIMIT,
                                      "more than %d bound cases (forms x "
                                      "combination rules)",
                                      GM_BOUND_MAX_CASES);
                gm_bound_case *cs = &st->cases[st->ncase++];
                cs->form = forms[a].f;
                cs->tune = tune;
                cs->lv_rule = rules[b].r;
                cs->sc_rule = sc_rules[d].r;
            }
        }
    }
    if (st->ncase == 0)
        return gm_err_set(e, GMSS_E_ARG, "no bound case: [bounds] form, "
                          "combine_lv and combine_sc select nothing");
    return GMSS_OK;
}

/* [bounds] weights = FILE and weights_sc = FILE: the curves W(f_l / f_s)
 * and W_s(f_s) (run_execute and the bound stage of plugin/stages.c). */
int run_load_weights(run_state *st, gm_err *e)
{
    const gm_job *job = st->c;
    int s = GMSS_OK;
    if (job->weights_table)
        s = run_read_curve(job->weights_table, "[bounds] weights", "freq_ratio",
                           "weight", 0, &st->nwr, &st->wr_ratio, &st->wr_W, e);
    for (int k = 0; !s && k < st->nwr; k++)
        if (!(st->wr_W[k] >= 0))
            s = gm_err_set(e, GMSS_E_FORMAT,
                           "[bounds] weights: %s: row %d: weight %.9g must be "
                           ">= 0",
                           job->weights_table, k + 1, st->wr_W[k]);
    if (!s && job->weights_sc_table)
        s = run_read_curve(job->weights_sc_table, "[bounds] weights_sc",
                           "freq_hz", "weight", 0, &st->nws, &st->ws_f,
                           &st->ws_W, e);
    for (int k = 0; !s && k < st->nws; k++)
        if (!(st->ws_W[k] >= 0))
            s = gm_err_set(e, GMSS_E_FORMAT,
                           "[bounds] weights_sc: %s: row %d: weight %.9g must "
                           "be >= 0",
                           job->weights_sc_table, k + 1, st->ws_W[k]);
    return s;
}

/* v0 = interface: the physical interface accelerations of the composite
 * analysis, u_i(t) = phi_ic qdd_c(t), and the composite modes they belong
 * to; v0n fitted so that their synthesised spectrum envelopes the given
 * one [R-30] (core/v0fit), then omega1 v0l = sqrt(sum_c (V_cl omega_c
 * v0c)^2) with the composite rows of the recovery's V. */
static int v0_interface(run_state *st, double **w1v0_out, gm_err *e)
{
    const gm_job *c = st->c;
    int C = st->C, nt = st->nt, L = st->rec.L;
    double xs = c->srs_damping;
    if (c->srs_damping_spacecraft) {
        xs = st->xi_s[0];
        for (int q = 1; q < st->S; q++)
            if (st->xi_s[q] != xs)
                return gm_err_set(e, GMSS_E_ARG,
                                  "the spacecraft damping differs between "
                                  "modes (mode 1 %.6g, mode %d %.6g): give "
                                  "[srs] damping as a number",
                                  xs, q + 1, st->xi_s[q]);
    }
    int ni = st->ni;
    double *acc = gm_calloc_array((size_t)ni * nt, sizeof *acc);
    double *w1v0 = gm_calloc_array((size_t)L, sizeof *w1v0);
    if (!acc || !w1v0) {
        free(acc);
        free(w1v0);
        return gm_err_set(e, GMSS_E_NOMEM, "out of memory");
    }
    for (int k = 0; k < nt; k++)
        for (int q = 0; q < C; q++) {
            double a = st->qdd_c[q + (size_t)C * k];
            for (int i = 0; i < ni; i++)
                acc[i + (size_t)ni * k] +=
                    st->phi_ic_i[i + (size_t)ni * q] * a;
        }
    gm_v0fit_input in;
    memset(&in, 0, sizeof in);
    in.N = C;
    in.ni = ni;
    in.omega = st->omega_c;
    in.xi = st->xi_c;
    in.phi = st->phi_ic_i;
    in.nt = nt;
    in.dt = st->dt;
    in.acc = acc;
    in.xi_srs = xs;
    in.nthreads = st->threads;
    gm_v0fit f;
    int s = v0fit_run(&in, &f, e);
    free(acc);
    if (!s)
        s = v0fit_lv(C, st->omega_c, f.v0n, L, st->rec.V, st->rec.N, w1v0,
                     e);
    if (!s) {
        gm_logf(st->log, GMSS_LOG_INFO,
                "v0 = interface [R-30, R-31]: %d of %d composite modes "
                "fitted to the interface spectra (%d points, %.4g .. %.4g "
                "Hz, damping %.4g); rms log misfit %.3f before and %.3f "
                "after the envelope factor %.4f; synthesised / given "
                "spectrum %.4f .. %.4f",
                C - f.nfixed, C, ni * f.nfreq, f.f_hz[0],
                f.f_hz[f.nfreq - 1], xs, f.rms_log_ls, f.rms_log,
                f.envelope_scale, f.min_ratio, f.max_ratio);
        json_t *jv = run_js_obj(st, st->jev, "v0_interface");
        run_js_set(st, jv, "modes_fitted", json_integer(C - f.nfixed));
        run_js_set(st, jv, "rms_log_ls", run_js_num("%.4g", f.rms_log_ls));
        run_js_set(st, jv, "rms_log", run_js_num("%.4g", f.rms_log));
        run_js_set(st, jv, "envelope_scale",
                   run_js_num("%.6g", f.envelope_scale));
        run_js_set(st, jv, "min_ratio", run_js_num("%.6g", f.min_ratio));
        run_js_set(st, jv, "max_ratio", run_js_num("%.6g", f.max_ratio));
    }
    v0fit_free(&f);
    if (s) {
        free(w1v0);
        return s;
    }
    *w1v0_out = w1v0;
    return GMSS_OK;
}

/* The coupled LV + new spacecraft description of the verification
 * transient (method §9).  Om: [L] a copy of the recovered frequencies with
 * the rigid-body modes (below [recovery] rigid_threshold_hz) set to
 * exactly 0 (issue 15: the static state splits them off as the steady
 * acceleration; a rigid mode at 1e-4 rad/s would be a huge static
 * deflection instead). */
void run_coupled_desc(const run_state *st, double *Om, gm_tr_coupled *cp)
{
    const gm_recovery *r = &st->rec;
    for (int l = 0; l < r->L; l++)
        Om[l] = r->Omega[l] < TWO_PI * st->c->rigid_threshold_hz
                    ? 0.0 : r->Omega[l];
    memset(cp, 0, sizeof *cp);
    cp->S = (size_t)st->S;
    cp->L = (size_t)r->L;
    cp->ni = (size_t)st->ni;
    cp->omega_s = st->omega_s;
    cp->xi_s = st->xi_s;
    cp->m_si = st->m_si_i;
    cp->ldmsi = (size_t)st->S;
    cp->M_ii = st->M_ii_i;
    cp->Omega_l = Om;
    cp->xi_l = r->xi;
    cp->Psi = st->Psi_i;
    cp->ldpsi = (size_t)st->ni;
    cp->M0 = st->c->m0 == JOB_M0_ZERO ? NULL : st->M0_i;
    /* issue 17, a multi-point interface: Psi^T (K_bb - K0) Psi in K_QQ
       (0 with m0 = spacecraft; NULL with one grid) */
    cp->K_bb = st->K_bbs;
    cp->K0 = st->K0;
    cp->start = st->start == GM_START_STATIC ? GM_TR_START_STATIC
                                             : GM_TR_START_REST;
}

/* ---- issue 16: interface force and moment bounds (core/bound.h
 * bound_interface_force; doc/bounds.md "Interface force") -------------- */
static int run_iface_bounds(run_state *st, const gm_bound_sc *sc,
                            const gm_bound_opts *o, gm_err *e)
{
    const gm_bound_diag *d = &st->diag;
    int n = st->res.nset;
    double *p = realloc(st->iface, (size_t)n * RUN_IFACE_COLS * sizeof *p);
    if (!p)
        return gm_err_set(e, GMSS_E_NOMEM, "out of memory");
    st->iface = p;
    for (int r = st->niface; r < n; r++)
        for (int c = 0; c < RUN_IFACE_COLS; c++)
            p[(size_t)r * RUN_IFACE_COLS + c] = NAN;
    st->niface = n;
    for (int k = 0; k < d->ncase; k++) {
        double *row = p + (size_t)(n - d->ncase + k) * RUN_IFACE_COLS;
        double Rdd[RUN_MAX_NI], F[6], Fm[6], Fr[6];
        bound_case_rdd(d, o->rdd_rule, k, Rdd);
        gm_bound_opts ok = *o; /* DSC: the duration bound_run used */
        ok.dsc_duration = d->dsc_duration;
        /* issue 17: several grids, the resultant about if_ref_grid */
        int s = st->ngrid > 1
                    ? iface_resultant_bound(sc, &ok, d->cd[k].cs.sc_rule,
                                            d->cd[k].Q_s, d->M_res, st->T_if,
                                            Rdd, F, Fm, Fr, e)
                    : bound_interface_force(sc, &ok, d->cd[k].cs.sc_rule,
                                            d->cd[k].Q_s, d->M_res, Rdd, F,
                                            Fm, Fr, e);
        if (s)
            return gm_err_prefix(e, "bounds (event %s), case %d: ",
                                 st->ev->name, k + 1);
        row[0] = st->res.set[n - d->ncase + k].subcase;
        row[1] = (double)(st->ev - st->c->events);
        char lb[320];
        size_t nl = 0;
        lb[0] = '\0';
        for (int a = 0; a < run_iface_n(st); a++) {
            int q = run_iface_comp(st, a);
            row[RUN_IFACE_BOUND + q] = F[a];
            row[RUN_IFACE_MODAL + q] = Fm[a];
            row[RUN_IFACE_RES + q] = Fr[a];
            if (nl < sizeof lb)
                nl += (size_t)snprintf(lb + nl, sizeof lb - nl, "%s%s %.4g",
                                       a ? ", " : "", run_comp_names[q],
                                       F[a]);
        }
        char about[64] = "";
        if (st->ngrid > 1)
            snprintf(about, sizeof about, ", resultant about grid %d",
                     st->if_ref_grid);
        gm_logf(st->log, GMSS_LOG_INFO, "bounds, event %s, %s / LV %s / SC "
                "%s: interface force and moment%s (modal part + residual "
                "mass ||M_res Rdd_i||): %s", st->ev->name, about,
                bound_form_name(d->cd[k].cs.form),
                bound_comb_name(d->cd[k].cs.lv_rule),
                bound_comb_name(d->cd[k].cs.sc_rule), lb);
    }
    return GMSS_OK;
}

/* ---- issue 16: the response floor (doc/bounds.md "Response floor") ----
 * Every member load, displacement, acceleration and interface force bound
 * of this event's cases = max(rule bound, Y_r), Y the envelope RF-2 of the
 * massive-mode floor's transients (core/massive.h) over the output rows of
 * run_verify_maps.  Y at alpha = 1 is the exact coupled peak gmss verify
 * computes, so these items are >= 1 x verify BY CONSTRUCTION: verify
 * counts them (set_by_response_floor) and says so.  nr[4]: the items
 * raised per kind (members, displacements, accelerations, interface). */
static void resp_apply(run_state *st, size_t nm, int nr[4])
{
    const gm_modeset *m = st->scm;
    const double *Y = st->resp_Y;
    size_t ng = gm_modeset_has_shapes(m) ? (size_t)m->npoint * 6 : 0;
    int ncase = st->diag.ncase;
    nr[0] = nr[1] = nr[2] = nr[3] = 0;
    for (int k = 0; k < ncase; k++) {
        gm_resultset *rs = &st->res.set[st->res.nset - ncase + k];
        if (nm > 0 && rs->nelemres == m->nelemres) {
            size_t r = 0;
            for (int32_t b = 0; b < m->nelemres; b++) {
                const gm_elemres *er = &m->elemres[b];
                gm_elemres *bb = &rs->elemres[b];
                int same = bb->nitem == er->nitem && bb->ncomp == er->ncomp &&
                           bb->value;
                for (int64_t i = 0; i < er->nitem; i++)
                    for (int32_t c = 0; c < er->ncomp; c++) {
                        if (bound_comp_nonlinear(er->comp[c]) != 0)
                            continue;
                        double y = Y[r++];
                        double *v = same ? &bb->value[(size_t)i * bb->ncomp +
                                                      (size_t)c]
                                         : NULL;
                        if (v && isfinite(*v) && y > *v) {
                            *v = y;
                            nr[0]++;
                        }
                    }
            }
        }
        for (int32_t j = 0; ng > 0 && j < rs->ngridres; j++) {
            gm_gridres *g = &rs->gridres[j];
            int acc = g->quantity == GM_QTY_ACCELERATION;
            if (!acc && g->quantity != GM_QTY_DISPLACEMENT)
                continue;
            const double *y = Y + nm + (acc ? ng : 0);
            for (int32_t q = 0; q < g->npoint; q++) {
                int32_t pi = gm_modeset_point_index(m, g->point[q].id);
                if (pi < 0)
                    continue;
                for (int c = 0; c < 6; c++) {
                    double *v = &g->value[(size_t)q * 6 + (size_t)c];
                    double yy = y[(size_t)pi * 6 + (size_t)c];
                    if (isfinite(*v) && yy > *v) {
                        *v = yy;
                        nr[1 + acc]++;
                    }
                }
            }
        }
        for (int r = 0; st->iface && r < st->niface; r++) {
            double *row = st->iface + (size_t)r * RUN_IFACE_COLS;
            if ((int)row[0] != rs->subcase)
                continue;
            for (int a = 0; a < run_iface_n(st); a++) {
                double *v = &row[RUN_IFACE_BOUND + run_iface_comp(st, a)];
                double yy = Y[nm + 2 * ng + (size_t)a];
                if (isfinite(*v) && yy > *v) {
                    *v = yy;
                    nr[3]++;
                }
            }
        }
    }
}

static void js_iface(run_state *st, json_t *jcase, const double *row)
{
    static const char *const nm[3] = {"interface_force",
                                      "interface_force_modal",
                                      "interface_force_residual"};
    static const int col[3] = {RUN_IFACE_BOUND, RUN_IFACE_MODAL,
                               RUN_IFACE_RES};
    for (int q = 0; q < 3; q++)
        run_js_set(st, jcase, nm[q], run_js_nums("%.6g", row + col[q], 6));
    if (st->ngrid > 1) /* issue 17: the resultant about this grid */
        run_js_set(st, jcase, "interface_force_about_grid",
                   json_integer(st->if_ref_grid));
}

/* Issue 15, an event that starts in a quasi-static state: the exact static
 * response of the coupled system under the initial loads F_l(0) added to
 * every case's bounds (core/bound.c bound_add_static; doc/bounds.md). */
/* ---- issue 16, session 12: the expected over-prediction (doc/bounds.md
 * "Expected conservatism") ----
 * After resp_apply: per case, bound / Y over the member loads (Y the
 * response floor's coupled-transient envelope, >= verify's exact peak, so
 * the median is a lower estimate of verify's), and the massive mode that
 * carries it (core/bound.c gm_bound_overpred_eval).  Above
 * GM_BOUND_MEDIAN_WARN a warning with the figures; in the summary JSON
 * always (event key "expected_conservatism"). */
static int overpred_report(run_state *st, const gm_bound_sc *sc, size_t nm,
                           const gm_tr_coupled *cp, const double *F,
                           gm_err *e)
{
    const gm_modeset *m = st->scm;
    const gm_bound_diag *d = &st->diag;
    if (!st->resp_Y || nm == 0 || !m)
        return GMSS_OK;
    double *ratio = gm_calloc_array(nm, sizeof(double));
    if (!ratio)
        return gm_err_set(e, GMSS_E_NOMEM, "out of memory");
    json_t *ja = run_js_arr(st, st->jev, "expected_conservatism");
    int32_t fq_s = -1; /* the mode of fq_val (session 13, PT-1) */
    double fq_val = NAN;
    for (int k = 0; k < d->ncase; k++) {
        gm_resultset *rs = &st->res.set[st->res.nset - d->ncase + k];
        size_t r = 0, n = 0;
        for (int32_t b = 0; rs->nelemres == m->nelemres && b < m->nelemres;
             b++) {
            const gm_elemres *er = &m->elemres[b];
            const gm_elemres *bb = &rs->elemres[b];
            int same = bb->nitem == er->nitem && bb->ncomp == er->ncomp &&
                       bb->value;
            for (int64_t i = 0; i < er->nitem; i++)
                for (int32_t c = 0; c < er->ncomp; c++) {
                    if (bound_comp_nonlinear(er->comp[c]) != 0)
                        continue;
                    double y = r < nm ? st->resp_Y[r] : 0;
                    r++;
                    double v = same ? bb->value[(size_t)i * bb->ncomp +
                                                (size_t)c]
                                    : NAN;
                    if (isfinite(v) && y > 0 && n < nm)
                        ratio[n++] = v / y;
                }
        }
        gm_bound_overpred o;
        int s = gm_bound_overpred_eval(d, k, sc, ratio, n, &o, e);
        if (s) {
            free(ratio);
            return s;
        }
        const gm_bound_case *cs = &d->cd[k].cs;
        char dn[32] = "", term[96] = "";
        if (o.s_dir >= 0)
            run_dof_name(st, o.s_dir, dn, sizeof dn);
        if (o.l >= 0 && o.l_rigid)
            snprintf(term, sizeof term, "the LV's rigid-body term");
        else if (o.l >= 0) {
            double R = o.f_l_hz > 0 ? o.f_s_hz / o.f_l_hz : NAN;
            /* within the method's tuning range (§6): a tuned pair */
            int tuned = R >= GM_BOUND_TUNE_LO && R <= GM_BOUND_TUNE_HI;
            snprintf(term, sizeof term, "LV + M0 mode %d (%.4g Hz, f_s / "
                     "f_l = %.3f%s)", (int)o.l + 1, o.f_l_hz, R,
                     tuned ? ", a tuned pair" : "");
        }
        int warn = o.nitem > 0 && o.median > GM_BOUND_MEDIAN_WARN;
        /* issue 16, session 13: that term's parts (core/bound.c
           gm_bound_pair_terms_eval PT-1; doc/conservatism.md "Per-term
           measurement") */
        gm_bound_pair_terms pt = {NAN, NAN, NAN, NAN, NAN, NAN, NAN, 0};
        if (o.s >= 0 && o.l >= 0 && cp && F) {
            gm_err pe = {0};
            if (gm_bound_pair_terms_eval(d, k, sc, cp, F, cp->L, st->dt,
                                         (size_t)st->nt, o.s, o.l, &pt,
                                         &pe))
                gm_logf(st->log, GMSS_LOG_NOTICE, "bound: event %s: no "
                        "per-term measurement of the expected "
                        "conservatism: %s", st->ev->name, pe.msg);
        }
        /* every term of mode o.s forced alone, combined QS+RSS (the
           rigid-body subspace's term in absolute value + the RSS of the
           elastic ones): would pairs under their own forcing bound it? */
        /* Q_forced depends on (s, l) only, not on the case: computed once
           per mode (the cases of a job mostly name the same one) */
        if (o.s >= 0 && o.s != fq_s && cp && F && d->is_rigid) {
            double fq_rig = 0, fq_el = 0;
            int ok = 1;
            for (int32_t l = 0; ok && l < d->L; l++) {
                if (d->is_rigid[l] ? l != d->rigid_col
                                   : (d->term_col && d->term_col[l] != l))
                    continue; /* carried by another column's term */
                gm_bound_pair_terms pl;
                gm_err pe = {0};
                if (gm_bound_pair_terms_eval(d, k, sc, cp, F, cp->L, st->dt,
                                             (size_t)st->nt, o.s, l, &pl,
                                             &pe) ||
                    !isfinite(pl.Q_forced)) {
                    ok = 0;
                    break;
                }
                if (d->is_rigid[l])
                    fq_rig += pl.Q_forced;
                else
                    fq_el += pl.Q_forced * pl.Q_forced;
            }
            fq_s = o.s;
            fq_val = ok ? fq_rig + sqrt(fq_el) : NAN;
        }
        double fq = o.s >= 0 && o.s == fq_s ? fq_val : NAN;
        json_t *jo = run_js_add_obj(st, ja);
        run_js_set(st, jo, "form", run_js_str(bound_form_name(cs->form)));
        run_js_set(st, jo, "lv", run_js_str(bound_comb_name(cs->lv_rule)));
        run_js_set(st, jo, "sc", run_js_str(bound_comb_name(cs->sc_rule)));
        run_js_set(st, jo, "members", json_integer(o.nitem));
        run_js_set(st, jo, "member_median_over_floor",
                   o.nitem > 0 ? run_js_num("%.4g", o.median) : json_null());
        run_js_set(st, jo, "warn_above", run_js_num("%.3g",
                                                    GM_BOUND_MEDIAN_WARN));
        run_js_set(st, jo, "warned", json_boolean(warn));
        if (o.s >= 0) {
            run_js_set(st, jo, "mode", json_integer(o.s + 1));
            run_js_set(st, jo, "mode_hz", run_js_num("%.6g", o.f_s_hz));
            run_js_set(st, jo, "mode_share", run_js_num("%.4g", o.s_share));
            run_js_set(st, jo, "mode_dir", run_js_str(dn));
            run_js_set(st, jo, "mode_Q_over_peak",
                       run_js_num("%.4g", o.s_ratio));
            run_js_set(st, jo, "lv_term", o.l >= 0 ? json_integer(o.l + 1)
                                                   : json_null());
            run_js_set(st, jo, "lv_hz", run_js_num("%.6g", o.f_l_hz));
            run_js_set(st, jo, "lv_share", run_js_num("%.4g", o.l_frac));
            const double *pv[9] = {&st->diag.cd[k].Q_s[o.s],
                                   st->diag.Q_massive ? &st->diag.Q_massive[o.s]
                                                      : NULL,
                                   &pt.Q_case, &pt.Q_paper, &pt.Q_exact,
                                   &pt.Q_forced, &pt.R, &pt.mu,
                                   &pt.f_peak_hz};
            static const char *const pn[9] = {
                "mode_Q", "mode_Q_massive", "lv_term_Q", "lv_term_Q_paper",
                "lv_term_Q_exact", "lv_term_Q_forced", "lv_term_R",
                "lv_term_mu", "lv_term_f_peak_hz"};
            run_js_set(st, jo, "mode_Q_forced_qsrss",
                       isfinite(fq) ? run_js_num("%.6g", fq) : json_null());
            for (int q = 0; q < 9; q++)
                run_js_set(st, jo, pn[q], pv[q] && isfinite(*pv[q])
                                              ? run_js_num("%.6g", *pv[q])
                                              : json_null());
        }
        if (!warn)
            continue;
        char why[1024] = "";
        if (o.s >= 0)
            snprintf(why, sizeof why, "; most of it is spacecraft mode %d "
                     "(%.4g Hz, %.0f %% of the %s mass), whose Q_s is "
                     "%.3g x its coupled-transient peak, %.0f %% of Q_s^2 "
                     "from %s", (int)o.s + 1, o.f_s_hz, 100 * o.s_share, dn,
                     o.s_ratio, 100 * o.l_frac, term[0] ? term : "-");
        /* session 13: where that term's excess is (PT-1) */
        size_t wl = strlen(why);
        if (o.s >= 0 && isfinite(pt.Q_forced) && pt.Q_forced > 0 &&
            pt.Q_case > pt.Q_forced && wl < sizeof why)
            snprintf(why + wl, sizeof why - wl, "; that term's pair alone, "
                     "driven by its own LV + M0 forcing, peaks %.3g x lower "
                     "(alone it is no bound): the excess is in %s, not in "
                     "the pair form (doc/conservatism.md \"Per-term "
                     "measurement\")", pt.Q_case / pt.Q_forced,
                     o.l_rigid ? "[R-D]'s spectrum of the M0-loaded "
                                 "rigid-body motion"
                               : "[R-29]'s impulse picture, v0 from the "
                                 "spectrum peak");
        gm_logf(st->log, GMSS_LOG_WARNING, "bound: event %s, %s / LV %s / "
                "SC %s: the member-load bounds are expected to be "
                "conservative by ~%.2g x (median over %d member loads of "
                "bound / the response floor's coupled-transient envelope, "
                "which gmss verify's exact peak can only lower; above "
                "%.2g)%s. They are bounds, not estimates of the loads "
                "(doc/conservatism.md \"Expected conservatism\")",
                st->ev->name, bound_form_name(cs->form),
                bound_comb_name(cs->lv_rule), bound_comb_name(cs->sc_rule),
                o.median, (int)o.nitem, GM_BOUND_MEDIAN_WARN, why);
    }
    free(ratio);
    return GMSS_OK;
}

/* ---- issue 16, session 13: no response floor (doc/bounds.md "Without
 * the response floor") ----
 * Without the response floor nothing raises the member-load,
 * displacement, acceleration and interface-force bounds to the coupled
 * envelope, and the expected-conservatism estimate (overpred_report) has
 * no envelope to divide by: the run knows nothing about these items.
 * Measured (gmss verify on the generated problems, doc/conservatism.md
 * "Without the response floor"): with the massive-mode floor and ABS over
 * spacecraft modes every such item was >= 1 (smallest NORESP_ABS_MIN);
 * with RSS, CQC or DSC over spacecraft modes, or without the massive-mode
 * floor, items fell below 1 on every problem, and a multi-point
 * interface's resultant force to ~0.49 of its exact peak.  So those cases
 * warn with the figures; the others get an info line.  The summary says
 * which cases, always (event key "no_response_floor"). */
/* The measured figures (session 13; gmss verify of the default job with
 * response_floor = off, forms paper and srs-coupled, LV QS+RSS, SC RSS and
 * ABS, on the problems default, tuned, offset, inertia, resonant, cutoff,
 * heavy; the multi-point demo with LV ABS / RSS / QS+RSS): the smallest
 * bound / exact coupled peak.  NORESP_ABS_MIN: massive floor on, ABS over
 * spacecraft modes, members / displacements / interface forces (relative
 * accelerations 0.54 on offset and 0.64 on cutoff, which have their
 * centre-of-gravity and loaded-start warnings).
 * NORESP_MP_MIN: the 4-grid resultant with RSS over spacecraft modes and
 * the massive floor (0.4864), NORESP_MP_MIN_NOMASSIVE without it (0.3841). */
#define NORESP_ABS_MIN 1.06
#define NORESP_MP_MIN 0.486
#define NORESP_MP_MIN_NOMASSIVE 0.384
#define NORESP_FIG_MASSIVE                                                   \
    "members down to 0.715, displacements 0.715, interface forces 0.715, "  \
    "relative accelerations 0.165 of gmss verify's exact peaks on 7 "       \
    "problems (the default paper / QS+RSS / RSS on the sample itself: "     \
    "accelerations 0.459, displacements 0.985)"
#define NORESP_FIG_NOMASSIVE                                                 \
    "members down to 0.257, displacements 0.216, relative accelerations "   \
    "0.150, interface forces 0.676 of gmss verify's exact peaks on 7 "      \
    "problems, with ABS over spacecraft modes too (members 0.521)"
static void noresp_report(run_state *st, const gm_bound_sc *sc)
{
    const gm_job *c = st->c;
    const gm_bound_diag *d = &st->diag;
    int members = st->scm && st->scm->nelemres > 0;
    int grids = sc->modes && gm_modeset_has_shapes(sc->modes);
    int iface = st->iface && st->niface > 0;
    if (!members && !grids && !iface)
        return;
    const char *why = !c->massive_floor    ? "massive_floor = off"
                      : !c->response_floor ? "response_floor = off"
                                           : "no spacecraft modes file";
    char lst[256] = "";
    size_t nl = 0;
    int nw = 0;
    for (int k = 0; k < d->ncase; k++) {
        const gm_bound_case *cs = &d->cd[k].cs;
        if (c->massive_floor && cs->sc_rule == GM_COMB_ABS)
            continue;
        if (nw++ < 3 && nl < sizeof lst)
            nl += (size_t)snprintf(lst + nl, sizeof lst - nl, "%s%s / LV "
                                   "%s / SC %s", nl ? ", " : "",
                                   bound_form_name(cs->form),
                                   bound_comb_name(cs->lv_rule),
                                   bound_comb_name(cs->sc_rule));
    }
    if (nw > 3 && nl < sizeof lst)
        snprintf(lst + nl, sizeof lst - nl, ", ...");
    char kinds[96];
    snprintf(kinds, sizeof kinds, "%s%s%s%s%s",
             members ? "member-load" : "",
             members && (grids || iface) ? ", " : "",
             grids ? "displacement, acceleration" : "",
             grids && iface ? ", " : "",
             iface ? (st->ngrid > 1 ? "resultant interface-force"
                                    : "interface-force") : "");
    json_t *jn = run_js_obj(st, st->jev, "no_response_floor");
    run_js_set(st, jn, "reason", run_js_str(why));
    run_js_set(st, jn, "cases", json_integer(d->ncase));
    run_js_set(st, jn, "cases_warned", json_integer(nw));
    run_js_set(st, jn, "expected_conservatism", json_null());
    if (nw == 0) {
        gm_logf(st->log, GMSS_LOG_INFO, "bounds, event %s: no response "
                "floor (%s): the %s bounds are the combination rule's "
                "alone and the run has no estimate of their conservatism; "
                "with the massive-mode floor and ABS over spacecraft modes "
                "members, displacements and interface forces were measured "
                ">= %.3g x gmss verify's exact peaks on 7 problems, "
                "relative accelerations down to 0.54 (offset, 0.64 cutoff: "
                "their centre-of-gravity and loaded-start warnings) "
                "(doc/conservatism.md \"Without the response floor\")",
                st->ev->name, why, kinds, NORESP_ABS_MIN);
        return;
    }
    char mp[192] = "";
    if (iface && st->ngrid > 1)
        snprintf(mp, sizeof mp, "; this %d-grid interface's resultant "
                 "force and moment: down to %.3g (gmss demo --variant "
                 "multipoint, SC RSS; %.3g without the massive floor)",
                 st->ngrid, NORESP_MP_MIN, NORESP_MP_MIN_NOMASSIVE);
    gm_logf(st->log, GMSS_LOG_WARNING, "bound: event %s: no response "
            "floor (%s): the %s bounds of %d of %d cases (%s) are the "
            "combination rule's alone, not guaranteed bounds, and the run "
            "has no estimate of their conservatism (expected_conservatism "
            "needs the floor); measured without it: %s%s "
            "(doc/conservatism.md \"Without the response floor\")",
            st->ev->name, why, kinds, nw, d->ncase, lst,
            c->massive_floor ? NORESP_FIG_MASSIVE : NORESP_FIG_NOMASSIVE,
            mp);
}

static int bound_static_part(run_state *st, gm_bound_sc *sc, gm_err *e)
{
    const gm_recovery *r = &st->rec;
    int L = r->L, S = st->S, ni = st->ni;
    size_t N = (size_t)L + (size_t)S;
    double *Fl0 = gm_calloc_array((size_t)L, sizeof(double));
    double *Om = gm_calloc_array((size_t)L, sizeof(double));
    double *x0 = gm_calloc_array(N, sizeof(double));
    double *a0 = gm_calloc_array(N, sizeof(double));
    int s = GMSS_OK;
    if (!Fl0 || !Om || !x0 || !a0)
        s = gm_err_set(e, GMSS_E_NOMEM, "out of memory");
    gm_tr_coupled cp;
    double Rdd0[RUN_MAX_NI] = {0};
    if (!s) {
        recover_forcing(r, 1, st->F_c, Fl0); /* F_l(0) */
        run_coupled_desc(st, Om, &cp);
        s = gm_tr_coupled_static(&cp, Fl0, x0, a0, e);
    }
    for (int i = 0; !s && i < ni; i++)
        for (int l = 0; l < L; l++)
            Rdd0[i] += st->Psi_i[i + (size_t)ni * l] * a0[l];
    double qmax = 0, mmax = 0;
    for (int q = 0; !s && q < S; q++)
        qmax = fmax(qmax, fabs(x0[L + q]));
    const gm_bound_diag *d = &st->diag;
    for (int k = 0; !s && k < d->ncase; k++) {
        gm_resultset *rs = st->res.nset >= d->ncase
                               ? &st->res.set[st->res.nset - d->ncase + k]
                               : NULL;
        double am = 0;
        s = bound_add_static(sc, st->c->truncation, x0 + L, Rdd0, rs,
                             &d->cd[k], &am, e);
        mmax = fmax(mmax, am);
        /* issue 16: the static interface force M_ii Rdd0 (exact) */
        int ir = st->res.nset - d->ncase + k;
        if (!s && st->iface && ir >= 0 && ir < st->niface) {
            double *row = st->iface + (size_t)ir * RUN_IFACE_COLS,
                   F[RUN_MAX_NI];
            int nf = run_iface_n(st);
            for (int a = 0; a < nf; a++)
                F[a] = row[RUN_IFACE_BOUND + run_iface_comp(st, a)];
            if (st->ngrid > 1) /* issue 17: the resultant's, T^T M_ii Rdd0 */
                iface_resultant_add_static(ni, st->M_ii_i, st->T_if, Rdd0, F);
            else
                bound_interface_add_static(ni, st->M_ii_i, Rdd0, F);
            for (int a = 0; a < nf; a++)
                row[RUN_IFACE_BOUND + run_iface_comp(st, a)] = F[a];
        }
    }
    if (!s) {
        char lb[1024], dn[32];
        size_t n = 0;
        for (int a = 0; a < ni && n < sizeof lb; a++)
            n += (size_t)snprintf(lb + n, sizeof lb - n, "%s%s %.4g",
                                  a ? ", " : "",
                                  run_dof_name(st, a, dn, sizeof dn), Rdd0[a]);
        gm_logf(st->log, GMSS_LOG_INFO, "bounds, event %s: static part of "
                "the initial state added (|static| + dynamic bound of the "
                "change from it): steady interface acceleration %s; largest "
                "|q_s| %.4g, largest member load %.4g", st->ev->name, lb,
                qmax, mmax);
        json_t *jp = run_js_obj(st, st->jev, "static_part");
        run_js_set(st, jp, "interface_acc", run_js_nums("%.6g", Rdd0, ni));
        run_js_set(st, jp, "q_s_max", run_js_num("%.6g", qmax));
        run_js_set(st, jp, "member_max", run_js_num("%.6g", mmax));
        /* issue 16: relative accelerations of an event that starts loaded.
           The relative-acceleration bound is the pseudo-acceleration
           sum_s omega_s^2 |phi_s| Q_s (core/bound.c); the relative
           acceleration is sum_s phi_s qdd_s with qdd_s = -(omega_s^2 q_s +
           2 xi_s omega_s qd_s) - m_si Rdd_i(t): the interface term
           sum_s phi_s m_si Rdd_i(t) is not in the bound.  Released from a
           loaded state the coupled interface acceleration is large (the
           sample's cut-off: grid 306 T3 exact 3.76, its pseudo-accelerations
           with the exact q_s peaks at most 1.76, the interface term up to
           4.69; the bound 2.14, 0.57 of the exact peak, doc/conservatism.md)
           and the M0-loaded interface acceleration the run has does not
           bound it (T3 0.31 vs the coupled 1.58), so this is a warning, not
           a correction.  Absolute accelerations (rigid-body data,
           truncation on) add phi_R Rdd_i and bounded on the cut-off. */
        int absacc = st->c->truncation && sc->phi_R_pt;
        /* with the response floor these bounds are >= the coupled
           transient envelope (resp_apply): no warning */
        if (!absacc && !st->resp_Y && sc->modes &&
            gm_modeset_has_shapes(sc->modes)) {
            int amax = 0;
            for (int a = 1; a < ni; a++)
                if (fabs(Rdd0[a]) > fabs(Rdd0[amax]))
                    amax = a;
            gm_logf(st->log, GMSS_LOG_WARNING, "bound: event %s starts in "
                    "a quasi-static state (steady interface acceleration "
                    "%s %.4g at t = 0) and the acceleration bounds are "
                    "relative to the interface: they omit the interface "
                    "term sum_s phi_s m_si Rdd_i(t), which the release of "
                    "the initial load drives; on such an event they were "
                    "measured below the exact coupled peaks (0.57 at grid "
                    "306 T3 on the sample's cut-off with the recommended "
                    "analysis, doc/conservatism.md): the relative-"
                    "acceleration bounds of this event are not guaranteed "
                    "bounds; give the rigid-body data for absolute "
                    "accelerations, or run gmss verify", st->ev->name,
                    run_dof_name(st, amax, dn, sizeof dn), Rdd0[amax]);
        }
    }
    free(Fl0);
    free(Om);
    free(x0);
    free(a0);
    if (s)
        return gm_err_prefix(e, "bounds (event %s): static part of the "
                             "initial state: ", st->ev->name);
    return GMSS_OK;
}

/* ---- issue 16, session 13: a damping that is neither convention
 * (doc/verification.md "Neither convention") ----
 * The massive-mode and response floors envelope the coupled transient
 * under component-mode and system-mode (MF-4, strain-energy weights)
 * damping; with one ratio on every mode both are that ratio on every
 * coupled mode, as any other convention.  With ratios that differ (a
 * table by frequency, LV and spacecraft apart) a CLA damped otherwise is
 * outside the envelope: measured (tests/test_physref.c part 3, exact LV +
 * M0 modes) floors / peaks down to 0.981 (q_s) and 0.976 (interface
 * accelerations) for kinetic-energy weights with LV 1 % / spacecraft 3 %
 * on offset, 0.993 for a 1 % -> 3 % frequency table on the system modes.
 * A spread below GM_MASSIVE_FLOOR_ROUND cannot move a peak (at most
 * proportional to 1 / xi) by more than the floors' own margin. */
static void damping_report(run_state *st)
{
    const gm_recovery *r = &st->rec;
    double lmin = INFINITY, lmax = 0, smin = INFINITY, smax = 0;
    for (int l = 0; l < r->L; l++)
        if (r->Omega[l] >= TWO_PI * st->c->rigid_threshold_hz) {
            lmin = fmin(lmin, r->xi[l]);
            lmax = fmax(lmax, r->xi[l]);
        }
    for (int q = 0; q < st->S; q++) {
        smin = fmin(smin, st->xi_s[q]);
        smax = fmax(smax, st->xi_s[q]);
    }
    double lo = fmin(lmin, smin), hi = fmax(lmax, smax);
    int uniform = !(hi > lo * (1 + GM_MASSIVE_FLOOR_ROUND));
    json_t *jd = run_js_obj(st, st->jev, "damping");
    run_js_set(st, jd, "lv_min", run_js_num("%.6g", lmin));
    run_js_set(st, jd, "lv_max", run_js_num("%.6g", lmax));
    run_js_set(st, jd, "sc_min", run_js_num("%.6g", smin));
    run_js_set(st, jd, "sc_max", run_js_num("%.6g", smax));
    run_js_set(st, jd, "uniform", json_boolean(uniform));
    if (uniform || !isfinite(lo))
        return;
    gm_logf(st->log, GMSS_LOG_WARNING, "bound: event %s: the damping is "
            "not one ratio (LV + M0 modes %.4g .. %.4g, spacecraft modes "
            "%.4g .. %.4g): the massive-mode and response floors envelope "
            "the component-mode and system-mode (strain-energy) damping "
            "conventions, which agree only for one ratio; a coupled "
            "analysis damped otherwise was measured above the floors (q_s "
            "0.981, interface accelerations 0.976 of their peaks with "
            "kinetic-energy weights, LV 1 %% / spacecraft 3 %%, on the "
            "offset problem; 0.993 with a 1 %% -> 3 %% frequency table on "
            "the system modes): the items the floors set are bounds under "
            "those two conventions only (doc/verification.md \"Neither "
            "convention\")", st->ev->name, lmin, lmax, smin, smax);
}

int run_stage_bound(run_state *st, gm_err *e)
{
    const gm_job *c = st->c;
    /* issue 17: the bound's coupled equations [R-2 .. R-9] hold for LV
       modes that carry the new spacecraft's M_ii and K_bb; other LV modes
       would need Psi^T (K_bb - K0) Psi, which the bound does not have */
    if (st->ngrid > 1 && c->m0 != JOB_M0_SPACECRAFT)
        return gm_err_set(e, GMSS_E_ARG, "bounds (event %s): a multi-point "
                          "interface (%d grids) is bounded from LV modes "
                          "loaded by the new spacecraft's M_ii and boundary "
                          "stiffness K_bb ([recovery] m0 = spacecraft, the "
                          "default there), not m0 = %s", st->ev->name,
                          st->ngrid, job_m0_name(c->m0));
    gm_bound_lv lv;
    memset(&lv, 0, sizeof lv);
    lv.L = st->rec.L;
    lv.ni = st->ni;
    lv.Omega = st->rec.Omega;
    lv.xi = st->rec.xi;
    lv.Psi = st->Psi_i;
    lv.M0 = c->m0 == JOB_M0_ZERO ? NULL : st->M0_i;
    lv.nt = st->nt;
    lv.dt = st->dt;
    lv.Qdd = st->Qdd;
    lv.ld_mode = 1;
    lv.ld_time = st->rec.L;
    /* issue 15: from a quasi-static start the dynamic bound acts on the
       change from the initial state, Qdd_l(t) - Qdd_l(0) (the impulse
       idealisation of v0 and the spectra start from rest); the static
       part is added after bound_run (bound_static_part) */
    double *dQdd = NULL;
    if (st->start == GM_START_STATIC && st->elem_streamed &&
        c->element_forces == JOB_ELEM_AUTO) { /* issue 20 */
        gm_logf(st->log, GMSS_LOG_NOTICE, "bounds (event %s): the event "
                "starts from a quasi-static state: its static member loads "
                "need the spacecraft's element forces held; element_forces "
                "= auto: %s's are read into memory now (floats)",
                st->ev->name, c->spacecraft_modes);
        int s0 = run_elem_hold(st, e);
        if (s0)
            return gm_err_prefix(e, "bounds (event %s): ", st->ev->name);
    }
    if (st->start == GM_START_STATIC && st->elem_streamed)
        return gm_err_set(e, GMSS_E_UNSUPPORTED, "bounds (event %s): the "
                          "event starts from a quasi-static state: its "
                          "static member loads need the spacecraft's "
                          "element forces held, and they are streamed from "
                          "%s ([outputs] element_forces = %s): set "
                          "element_forces = memory", st->ev->name,
                          c->spacecraft_modes,
                          c->element_forces == JOB_ELEM_STREAM ? "stream"
                                                               : "auto");
    if (st->start == GM_START_STATIC) {
        size_t L = (size_t)st->rec.L, n = L * (size_t)st->nt;
        if (!(dQdd = gm_calloc_array(n, sizeof(double))))
            return gm_err_set(e, GMSS_E_NOMEM, "out of memory");
        for (size_t j = 0; j < n; j++)
            dQdd[j] = st->Qdd[j] - st->Qdd[j % L];
        lv.Qdd = dQdd;
    }
    gm_bound_sc sc;
    memset(&sc, 0, sizeof sc);
    sc.S = st->S;
    sc.ni = st->ni;
    sc.omega = st->omega_s;
    sc.xi = st->xi_s;
    sc.m_si = st->m_si_i;
    sc.M_ii = st->M_ii_i;
    sc.modes = st->scm;
    sc.elem_src = st->elem_streamed ? &st->elem_src : NULL; /* issue 20 */
    sc.phi_R_pt = st->phi_R_i;
    sc.ltm_static = (const double *const *)st->ltm_i;
    sc.dtm_static = st->dtm_i;
    sc.grid = st->scf.grid;
    sc.ngrid = st->scf.ngrid;
    gm_bound_opts o;
    bound_opts_default(&o);
    o.rigid_hz = c->rigid_threshold_hz;
    if (st->ni < 6 || st->ngrid > 1) {
        /* a component subset of a 3-D interface: the LV still has the
           composite's rigid-body modes (the recovery keeps their number),
           not ni of them */
        int nrc = 0;
        for (int k = 0; k < st->C; k++)
            nrc += st->omega_c[k] < TWO_PI * c->rigid_threshold_hz;
        o.rigid_expected = nrc;
    }
    o.xi_v0 = c->srs_damping_spacecraft ? -1.0 : c->srs_damping;
    o.v0_npts = c->srs_points;
    o.v0_pad_periods = c->srs_pad_periods; /* [srs] pad_periods, §3 */
    o.tune_lo = c->alpha_min;
    o.tune_hi = c->alpha_max;
    o.tune_step = c->alpha_step;
    o.local_tol = c->local_tolerance;
    if (c->weight >= 0) {
        o.w_lv.constant = c->weight;
        o.w_sc.constant = c->weight;
    } else if (st->nwr > 0) { /* W(f_l / f_s), over LV modes only */
        o.w_lv.n1 = st->nwr;
        o.w_lv.f1_hz = st->wr_ratio;
        o.w_lv.W = st->wr_W;
        o.w_lv.ratio = 1;
    }
    /* W_s(f_s) over spacecraft modes: weights_sc, else the constant
       weights */
    if (c->weight_sc >= 0) {
        o.w_sc.constant = c->weight_sc;
    } else if (st->nws > 0) {
        o.w_sc.constant = 0;
        o.w_sc.n1 = st->nws;
        o.w_sc.f1_hz = st->ws_f;
        o.w_sc.W = st->ws_W;
    }
    if (c->v0 == JOB_V0_RIGID)
        o.v0_rule = GM_V0_AT_OMEGA;
    double *w1v0 = NULL;
    if (c->v0 == JOB_V0_INTERFACE) {
        int s0 = v0_interface(st, &w1v0, e);
        if (s0) {
            free(dQdd);
            return gm_err_prefix(e, "bounds (event %s): v0 = interface "
                                 "[R-30, R-31]: ", st->ev->name);
        }
        o.v0_rule = GM_V0_GIVEN;
        o.w1v0_given = w1v0;
    }
    /* a spacecraft from arrays (plugin/stages.c) has no modes file: its
       modal bounds only */
    o.want_members = st->scm && st->scm->nelemres > 0;
    if (!st->scm)
        o.want_grids = 0;
    o.truncation = c->truncation;
    o.iface_residual = 1; /* run_interface_force uses bound_case_rdd */
    o.rdd_rule = c->interface_acc == JOB_IFACE_ACC_PEAK  ? GM_RDD_PEAK
                 : c->interface_acc == JOB_IFACE_ACC_MAX ? GM_RDD_MAX
                                                         : GM_RDD_J41;
    o.base_floor = c->base_floor;
    o.massive_floor = c->massive_floor;
    o.massive_detune = GM_BOUND_MASSIVE_DETUNE;
    o.subcase0 = st->res.nset + 1;
    o.event = st->ev->name;
    o.max_threads = st->threads;
    o.log = *st->log;
    o.progress = run_bound_progress_bridge;
    o.progress_user = st;
    /* issue 16: the massive-mode floor integrates the coupled system of
       gmss verify (run_verify.c run_stage_verify: the same cp and F_l) */
    gm_tr_coupled mcp;
    double *mF = NULL, *mOm = NULL;
    if (o.massive_floor) {
        size_t L = (size_t)st->rec.L;
        mF = gm_calloc_array(L * (size_t)st->nt, sizeof(double));
        mOm = gm_calloc_array(L, sizeof(double));
        if (!mF || !mOm) {
            free(mF);
            free(mOm);
            free(w1v0);
            free(dQdd);
            return gm_err_set(e, GMSS_E_NOMEM, "out of memory");
        }
        recover_forcing(&st->rec, st->nt, st->F_c, mF); /* */
        run_coupled_desc(st, mOm, &mcp);
        if (st->start != GM_START_STATIC)
            mcp.Omega_l = st->rec.Omega; /* as run_stage_verify */
        o.massive_cp = &mcp;
        o.massive_F = mF;
    }
    /* issue 16: the response floor records the verify maps' outputs in
       the same transients (resp_apply) */
    size_t rnm = 0;
    double *rCx = NULL, *rCa = NULL;
    gm_massive_map rmap;
    free(st->resp_Y);
    st->resp_Y = NULL;
    st->resp_p = 0;
    if (c->response_floor && !o.massive_floor)
        gm_logf(st->log, GMSS_LOG_NOTICE, "bounds, event %s: no response "
                "floor: it records the massive-mode floor's transients, and "
                "massive_floor = off", st->ev->name);
    if (c->response_floor && o.massive_floor && st->scm) {
        size_t rp = 0;
        int s0 = run_verify_maps(st, &rp, &rnm, &rCx, &rCa, e);
        if (!s0 && rp > 0 &&
            !(st->resp_Y = gm_calloc_array(rp, sizeof(double))))
            s0 = gm_err_set(e, GMSS_E_NOMEM, "out of memory (response "
                            "floor, %zu rows)", rp);
        if (s0) {
            free(rCx);
            free(rCa);
            free(mF);
            free(mOm);
            free(w1v0);
            free(dQdd);
            return gm_err_prefix(e, "bounds (event %s): response floor: ",
                                 st->ev->name);
        }
        if (rp == 0)
            gm_logf(st->log, GMSS_LOG_WARNING, "bounds, event %s: "
                    "response_floor = on: the output map of the member "
                    "loads and grid responses is too large (or empty): no "
                    "response floor, so their bounds are the combination "
                    "rule's alone (RSS over spacecraft modes, the default, "
                    "was measured below the exact peaks without it, "
                    "doc/conservatism.md)", st->ev->name);
        st->resp_p = rp;
        rmap = (gm_massive_map){rp, rCx, rCa, rp};
        if (rp > 0) {
            o.massive_map = &rmap;
            o.massive_Y = st->resp_Y;
        }
    }
    bound_diag_free(&st->diag);
    int s = bound_run(&lv, &sc, st->ncase, st->cases, &o, &st->res,
                      &st->diag, e);
    /* mF, mOm (mcp) live on to overpred_report's per-term measurement */
    free(w1v0);
    free(dQdd);
    free(rCx);
    free(rCa);
    if (s && st->nwr > 0 && strstr(e->msg, "f_l/f_s"))
        gm_err_prefix(e, "[bounds] weights: table %s: ", c->weights_table);
    else if (s && st->nws > 0 && strstr(e->msg, "weight"))
        gm_err_prefix(e, "[bounds] weights_sc: table %s: ",
                      c->weights_sc_table);
    if (s) {
        free(mF);
        free(mOm);
        return gm_err_prefix(e, "bounds (event %s): ", st->ev->name);
    }
    if (o.massive_floor)
        damping_report(st); /* issue 16: neither damping convention */
    /* issue 16: interface force bounds from the dynamic Q_s, before the
       static part adds |q_s0| to Q_s */
    if (st->ngrid > 1 && !st->have_T_if) {
        /* issue 17: the force per grid of a redundant interface is not
           M_ii Rdd_i of a rigid body (its K_bb u_b term is not bounded);
           its resultant needs the grids' positions (run_spacecraft.c
           spacecraft_iface_resultant said why there are none) */
        gm_logf(st->log, GMSS_LOG_NOTICE, "bounds, event %s: no interface "
                "force bounds for the multi-point interface (%d grids): no "
                "grid geometry for its resultant", st->ev->name, st->ngrid);
    } else if ((s = run_iface_bounds(st, &sc, &o, e)) ||
               (st->start == GM_START_STATIC &&
                (s = bound_static_part(st, &sc, e)))) {
        free(mF);
        free(mOm);
        return s;
    }
    const gm_bound_diag *d = &st->diag;
    if (st->resp_Y) {
        int nr[4];
        resp_apply(st, rnm, nr);
        gm_logf(st->log, GMSS_LOG_INFO, "bounds, event %s: the response "
                "floor (the massive-mode floor's coupled transients, "
                "spacecraft frequencies x 1, %.3g, %.3g) raised %d member "
                "loads, %d displacements, %d accelerations, %d interface "
                "forces over %d cases; those items are the exact coupled "
                "peaks gmss verify compares with (>= 1 x verify by "
                "construction)", st->ev->name, 1 - o.massive_detune,
                1 + o.massive_detune, nr[0], nr[1], nr[2], nr[3], d->ncase);
        json_t *jr = run_js_obj(st, st->jev, "response_floor");
        run_js_set(st, jr, "members", json_integer(nr[0]));
        run_js_set(st, jr, "displacements", json_integer(nr[1]));
        run_js_set(st, jr, "accelerations", json_integer(nr[2]));
        run_js_set(st, jr, "interface_force", json_integer(nr[3]));
        s = overpred_report(st, &sc, rnm, o.massive_cp, mF, e);
        if (s) {
            free(mF);
            free(mOm);
            return gm_err_prefix(e, "bounds (event %s): ", st->ev->name);
        }
    } else if (!(c->response_floor && o.massive_floor && st->scm))
        noresp_report(st, &sc); /* (rp == 0 warned above) */
    free(mF);
    free(mOm);
    /* The absolute accelerations of the interface grid itself are the
       interface acceleration the truncation term carries (core/bound.c:
       at interface DOFs the term is Rdd_i), the M0-loaded LV's, not the
       coupled one: measured far below the exact coupled peaks on every
       problem of doc/conservatism.md (3.4e-9 in R1, 0.023 in R2, 0.055 in
       T3 on the sample; the coupled T3 peak is 18 x the M0-loaded one).
       The method has no bound of the coupled interface acceleration, so
       this is a warning, not a correction.  With the response floor
       (above) they are the envelope of the coupled transient: no warning
       (measured 1.01 - 1.91 x the sample's physical-model peaks,
       doc/conservatism.md). */
    /* issue 17: with several grids (K/M route) the same holds for each
       (a warning per grid) */
    for (int32_t p = 0; !st->resp_Y && c->truncation && sc.phi_R_pt && st->scm &&
                        p < st->scm->npoint; p++) {
        int isg = st->ngrid == 1 && st->scm->point[p].id == c->interface_grid;
        for (int a = 0; st->ngrid > 1 && a < st->ni; a++)
            isg |= st->scm->point[p].id == st->dof_grid[a];
        if (isg) {
            gm_logf(st->log, GMSS_LOG_WARNING, "bound: event %s: the "
                    "absolute-acceleration bounds of the interface grid "
                    "%d are the M0-loaded LV's interface acceleration, "
                    "not the coupled one, which the method does not "
                    "bound: they are not bounds (measured down to "
                    "3.4e-9 of the exact coupled peaks, 0.055 in T3, on "
                    "the sample; doc/conservatism.md); the other "
                    "grids' absolute accelerations carry the same term "
                    "phi_R Rdd_i (measured bounded on those problems "
                    "except a truncated spacecraft)", st->ev->name,
                    (int)st->scm->point[p].id);
            if (st->ngrid == 1)
                break;
        }
    }
    gm_logf(st->log, GMSS_LOG_INFO,
            "bounds, event %s: %d cases, %d LV modes (%d rigid) x %d "
            "spacecraft modes, %d interface components; effective mass "
            "%.1f %% (first) .. %.1f %% (last component)",
            st->ev->name, st->ncase, d->L, d->nrigid, d->S, d->ni,
            100 * d->eff_frac[0], 100 * d->eff_frac[d->ni - 1]);
    /* the interface acceleration of the truncation corrections (method
       §8): the [J-41] values and the peak of the M0-loaded interface
       acceleration sum_l Psi_il Qdd_l(t), per interface component */
    {
        char dn[32];
        static const char *const rn[3] = {"j41", "peak", "max"};
        const double *ar[4] = {d->Rdd_rss, d->Rdd_abs, d->Rdd_peak,
                               d->Rdd_peak_t};
        static const char *const an[4] = {"j41_rss", "j41_abs", "peak_m0",
                                          "peak_m0_time"};
        json_t *ji = run_js_obj(st, st->jev, "interface_acc");
        run_js_set(st, ji, "rule", run_js_str(rn[c->interface_acc]));
        json_t *jc = run_js_arr(st, ji, "components");
        for (int a = 0; a < d->ni; a++)
            run_js_add(st, jc, run_js_str(run_dof_name(st, a, dn, sizeof dn)));
        for (int q = 0; q < 4; q++)
            run_js_set(st, ji, an[q], run_js_nums("%.6g", ar[q], d->ni));
        /* the dynamic residual's (core/bound.c rdd_dyn_compute): the
           truncation residuals use max(rule, dyn) */
        run_js_set(st, ji, "dyn", run_js_nums("%.6g", d->Rdd_dyn, d->ni));
        run_js_set(st, ji, "dyn_hz", run_js_nums("%.6g", d->Rdd_dyn_f, d->ni));
        run_js_set(st, ji, "dyn_from_hz", run_js_num("%.6g", d->Rdd_dyn_f0));
        run_js_set(st, ji, "dyn_xi", run_js_num("%.6g", d->Rdd_dyn_xi));
        /* issue 16, session 13: a truncated spacecraft's coupled dynamic
           residual (core/trunc.h TC-2), max'ed in too */
        if (d->Rdd_cdyn_on) {
            run_js_set(st, ji, "dyn_coupled",
                       run_js_nums("%.6g", d->Rdd_cdyn, d->ni));
            run_js_set(st, ji, "dyn_coupled_hz",
                       run_js_nums("%.6g", d->Rdd_cdyn_f, d->ni));
            run_js_set(st, ji, "dyn_coupled_alpha",
                       run_js_nums("%.6g", d->Rdd_cdyn_alpha, d->ni));
        }
        json_t *jb = run_js_arr(st, ji, "j41_below_peak");
        for (int a = 0; a < d->ni; a++)
            if (d->Rdd_below_i[a])
                run_js_add(st, jb,
                           run_js_str(run_dof_name(st, a, dn, sizeof dn)));
        char lb[2048];
        size_t n = 0;
        for (int a = 0; a < d->ni && n < sizeof lb; a++)
            n += (size_t)snprintf(lb + n, sizeof lb - n, "%s%s %.4g / %.4g",
                                  a ? ", " : "",
                                  run_dof_name(st, a, dn, sizeof dn),
                                  d->Rdd_rss[a], d->Rdd_peak[a]);
        gm_logf(st->log, GMSS_LOG_INFO,
                "bounds, event %s: interface acceleration of the truncation "
                "corrections: interface_acc = %s; [J-41] RSS / peak of the "
                "M0-loaded interface acceleration: %s", st->ev->name,
                rn[c->interface_acc], lb);
    }
    /* method §10: the mass ratio, from the LV's rigid-body modes */
    if (d->M_RR_src)
        gm_logf(st->log, GMSS_LOG_INFO, "bounds, event %s: mass ratio "
                "||M_ii||_F / ||M_RR||_F = %.4g (warning above %.2g; M_RR "
                "the LV's rigid mass about the interface from its %d "
                "rigid-body modes)", st->ev->name, d->mass_ratio,
                GM_BOUND_MASS_RATIO_WARN, d->nrigid);
    if (d->M_RR_src)
        run_js_set(st, st->jev, "mass_ratio",
                   run_js_num("%.6g", d->mass_ratio));
    else
        run_js_set(st, st->jev, "mass_ratio", json_null());
    run_js_set(st, st->jev, "lv_rigid", json_integer(d->nrigid));
    json_t *jcases = run_js_arr(st, st->jev, "cases");
    for (int k = 0; k < d->ncase; k++) {
        const gm_bound_case_diag *cd = &d->cd[k];
        double qmax = 0;
        for (int q = 0; q < d->S; q++)
            qmax = fmax(qmax, cd->Q_s[q]);
        json_t *jk = run_js_add_obj(st, jcases);
        run_js_set(st, jk, "form", run_js_str(bound_form_name(cd->cs.form)));
        run_js_set(st, jk, "lv", run_js_str(bound_comb_name(cd->cs.lv_rule)));
        run_js_set(st, jk, "sc", run_js_str(bound_comb_name(cd->cs.sc_rule)));
        run_js_set(st, jk, "tuning", run_js_str(bound_tune_name(cd->cs.tune)));
        run_js_set(st, jk, "alpha", run_js_num("%.6g", cd->alpha));
        run_js_set(st, jk, "max_Q_s", run_js_num("%.6g", qmax));
        run_js_set(st, jk, "trunc_acc_max",
                   run_js_num("%.6g", cd->trunc_acc_max));
        run_js_set(st, jk, "trunc_acc_rel",
                   run_js_num("%.6g", cd->trunc_acc_rel));
        run_js_set(st, jk, "trunc_load_max",
                   run_js_num("%.6g", cd->trunc_load_max));
        run_js_set(st, jk, "trunc_load_rel",
                   run_js_num("%.6g", cd->trunc_load_rel));
        run_js_set(st, jk, "trunc_disp_max",
                   run_js_num("%.6g", cd->trunc_disp_max));
        run_js_set(st, jk, "trunc_disp_rel",
                   run_js_num("%.6g", cd->trunc_disp_rel));
        {
            int ir = st->res.nset - d->ncase + k;
            if (st->iface && ir >= 0 && ir < st->niface)
                js_iface(st, jk, st->iface + (size_t)ir * RUN_IFACE_COLS);
        }
        run_js_set(st, jk, "Q_s", run_js_nums("%.9g", cd->Q_s, d->S));
        run_js_set(st, jk, "floor_raised",
                   json_integer(d->Q_floor ? cd->nfloor : 0));
        run_js_set(st, jk, "massive_raised",
                   json_integer(d->Q_massive ? cd->nmassive : 0));
        if (st->ref_qs) {
            /* conservatism: bound / exact coupled-transient peak of q_s */
            double *ratio = gm_calloc_array((size_t)d->S, sizeof(double));
            int n = 0;
            for (int q = 0; ratio && q < d->S; q++)
                if (st->ref_qs[q] > 0)
                    ratio[n++] = cd->Q_s[q] / st->ref_qs[q];
            if (n > 0) {
                /* sort for min / median / max */
                for (int a = 1; a < n; a++)
                    for (int b = a; b > 0 && ratio[b] < ratio[b - 1]; b--) {
                        double tmp = ratio[b];
                        ratio[b] = ratio[b - 1];
                        ratio[b - 1] = tmp;
                    }
                int below = 0;
                for (int a = 0; a < n; a++)
                    below += ratio[a] < 1.0;
                json_t *jr = run_js_obj(st, jk, "ratio_to_transient");
                run_js_set(st, jr, "min", run_js_num("%.4g", ratio[0]));
                run_js_set(st, jr, "median", run_js_num("%.4g", ratio[n / 2]));
                run_js_set(st, jr, "max", run_js_num("%.4g", ratio[n - 1]));
                run_js_set(st, jr, "below_1", json_integer(below));
                run_js_set(st, jr, "modes", json_integer(n));
                gm_logf(st->log, GMSS_LOG_INFO,
                        "  %s / LV %s / SC %s: bound / exact transient peak "
                        "of q_s: min %.3g, median %.3g, max %.3g; %d of %d "
                        "modes below 1",
                        bound_form_name(cd->cs.form),
                        bound_comb_name(cd->cs.lv_rule),
                        bound_comb_name(cd->cs.sc_rule), ratio[0],
                        ratio[n / 2], ratio[n - 1], below, n);
            }
            free(ratio);
        }
    }
    return GMSS_OK;
}
