/* run.c — see run.h.  The job runner's driver: run_execute reads the LV
 * side's deliveries (composite modes, dummy tables, event histories) and the
 * new spacecraft's modes, runs the Appendix C recovery, the modal
 * acceleration recovery and the bounds, and writes the result sets and the
 * report, through the stages in plugin/run_*.c (their shared state and
 * functions: run_priv.h; the layout: doc/layout.md). */
#include "run_priv.h"

static int stage(run_state *st, const char *name, double f, gm_err *e)
{
    gm_logf(st->log, GMSS_LOG_INFO, "%s (%.0f %%)", name, 100 * f);
    if (st->progress && st->progress(st->progress_user, name, f))
        return gm_err_set(e, GMSS_E_CANCELLED, "run cancelled by the host "
                          "during '%s'", name);
    return GMSS_OK;
}

/* A stage that reports progress within itself: `name` (logged as stage()
 * does) spans [lo, hi) of the whole run's fraction. */
static int stage_span(run_state *st, const char *name, double lo, double hi,
                      gm_err *e)
{
    st->span_name = name;
    st->span_lo = lo;
    st->span_hi = hi;
    return stage(st, name, lo, e);
}

/* Progress at fraction g in [0, 1] of the current span, the step `what`
 * (NULL: none) named after the stage ("bounds: tuning"); not logged (a
 * tuning loop reports hundreds of these). */
int run_span_progress(run_state *st, const char *what, double g, gm_err *e)
{
    if (!st->progress || !st->span_name)
        return GMSS_OK;
    if (what)
        snprintf(st->span_text, sizeof st->span_text, "%s: %s",
                 st->span_name, what);
    else
        snprintf(st->span_text, sizeof st->span_text, "%s", st->span_name);
    g = g < 0 ? 0 : g > 1 ? 1 : g;
    double f = st->span_lo + (st->span_hi - st->span_lo) * g;
    if (st->progress(st->progress_user, st->span_text, f))
        return gm_err_set(e, GMSS_E_CANCELLED, "run cancelled by the host "
                          "during '%s'", st->span_text);
    return GMSS_OK;
}

/* bound_run's progress into the span of the bounds stage. */
int run_bound_progress_bridge(void *user, const char *what, double f)
{
    gm_err ignored;
    gm_err_clear(&ignored);
    return run_span_progress(user, what, f, &ignored) != GMSS_OK;
}

static void state_free_event(run_state *st)
{
    free(st->qdd_c);
    free(st->qd_c);
    free(st->q_c);
    free(st->F_c);
    free(st->Qdd);
    st->qdd_c = st->qd_c = st->q_c = st->F_c = st->Qdd = NULL;
    st->nt = 0;
}

static void state_free(run_state *st)
{
    state_free_event(st);
    free(st->keep_c);
    free(st->phi_ic);
    free(st->omega_c);
    free(st->xi_c);
    free(st->omega_d);
    free(st->xi_d);
    free(st->m_di);
    free(st->omega_s);
    free(st->xi_s);
    free(st->m_si);
    free(st->phi_R_pt);
    free(st->phi_ic_i);
    free(st->m_di_i);
    free(st->m_si_i);
    free(st->Psi_i);
    free(st->phi_R_i);
    free(st->K_bbd);
    free(st->K_bbs);
    free(st->iface);
    run_ltm_free(st);
    free(st->ref_qs);
    free(st->resp_Y);
    for (int j = 0; j < st->nvs; j++)
        free(st->vs[j].all);
    free(st->vs);
    free(st->wr_ratio);
    free(st->wr_W);
    free(st->ws_f);
    free(st->ws_W);
    recover_free(&st->rec);
    run_elem_close(st); /* issue 20 */
    gm_file_free(&st->scf);
    gm_results_free(&st->res);
    bound_diag_free(&st->diag);
    for (int w = 0; w < st->nwarn; w++)
        free(st->warn[w]);
    free(st->warn);
}

/* log bridge: forward, and keep warnings for the report */
static void run_log(void *user, int level, const char *msg)
{
    run_state *st = user;
    if (st->host_log && st->host_log->fn)
        st->host_log->fn(st->host_log->user, level, msg);
    if (level <= GMSS_LOG_WARNING && st->nwarn < 200) {
        char **p = realloc(st->warn, (size_t)(st->nwarn + 1) * sizeof *p);
        if (!p)
            return;
        st->warn = p;
        size_t n = strlen(msg) + 1;
        st->warn[st->nwarn] = malloc(n);
        if (st->warn[st->nwarn]) {
            memcpy(st->warn[st->nwarn], msg, n);
            st->nwarn++;
        }
    }
}

int run_execute(const gm_job *job, const gm_run_refs *refs, int threads,
                int verify, int stop, const gm_log *log,
                gm_run_progress_fn progress, void *progress_user,
                char **summary_json, gm_err *e)
{
    if (summary_json)
        *summary_json = NULL;
    static const gm_run_refs no_refs = {NULL, NULL};
    run_state st;
    memset(&st, 0, sizeof st);
    st.c = job;
    st.refs = refs ? refs : &no_refs;
    st.threads = threads ? threads : job->threads;
    st.verify = verify;
    st.host_log = log;
    gm_log bridge = {run_log, &st};
    st.log = &bridge;
    st.progress = progress;
    st.progress_user = progress_user;
    st.js = json_object();
    if (!st.js)
        st.js_fail = 1;
    run_js_set(&st, st.js, "job", run_js_str(job->source));
    run_js_set(&st, st.js, "title", run_js_str(job->title));
    run_js_set(&st, st.js, "units", run_js_str(job_units_name(job->units))); /* issue 17 */

    run_interface_dofs(&st); /* issue 17: one grid or several */
    int s = GMSS_OK;
    if (st.ni < 1)
        s = gm_err_set(e, GMSS_E_ARG, "%s: interface_components: none",
                       job->source);
    if (!s)
        run_tidy_outputs(&st);
    if (!s)
        s = run_outs_check_planned(&st, stop, e);
    if (!s)
        s = stage(&st, "read", 0.0, e);
    if (!s)
        s = run_load_composite(&st, e);
    if (!s)
        s = run_load_dummy(&st, e);
    if (!s && job->m0 == JOB_M0_DUMMY)
        memcpy(st.M0, st.M_iid, sizeof st.M0);
    if (!s && job->m0 == JOB_M0_FILE)
        s = run_load_m0(&st, e);
    int bounds = stop != GM_RUN_TO_RECOVERY && stop != GM_RUN_TO_SRS;
    /* m0 = spacecraft (a multi-point interface): the recovery needs it */
    int with_sc = bounds || stop == GM_RUN_TO_SRS ||
                  job->m0 == JOB_M0_SPACECRAFT;
    if (!s && with_sc)
        s = run_load_spacecraft(&st, e);
    if (!s && bounds && st.refs->qs_peaks)
        s = run_load_ref_qs(&st, e);
    if (!s && bounds)
        s = run_load_weights(&st, e);
    if (!s && bounds)
        s = run_make_cases(&st, e);
    if (!s)
        s = run_pack_interface(&st, with_sc, e);
    if (!s)
        s = stage(&st, "recover", 0.1, e);
    if (!s)
        s = run_stage_recover(&st, e);
    if (!s && st.refs->lv_modes)
        s = run_stage_reference(&st, e);
    json_t *jevents = NULL;
    if (!s)
        jevents = run_js_arr(&st, st.js, "events");
    for (size_t ev = 0; !s && ev < job->n_events; ev++) {
        st.ev = &job->events[ev];
        double f0 = 0.2 + 0.6 * (double)ev / (double)job->n_events;
        s = stage(&st, "accelerations", f0, e);
        if (!s)
            s = run_load_history(&st, st.ev->qddot, "event accelerations",
                                 &st.qdd_c, e);
        if (!s && st.ev->qdot)
            s = run_load_history(&st, st.ev->qdot, "event velocities", &st.qd_c,
                                 e);
        if (!s && st.ev->q)
            s = run_load_history(&st, st.ev->q, "event displacements", &st.q_c,
                                 e);
        if (!s && (!st.qd_c) != (!st.q_c))
            s = gm_err_set(e, GMSS_E_ARG,
                           "event %s: give both the modal displacements and "
                           "velocities, or neither (they are then integrated "
                           "exactly from the initial state)",
                           st.ev->name);
        if (!s) {
            st.jev = run_js_add_obj(&st, jevents);
            run_js_set(&st, st.jev, "event", run_js_str(st.ev->name));
            s = run_resample_event(&st, e); /* issue 17 */
            if (!s)
                s = run_event_initial_state(&st, e); /* issue 15 */
        }
        if (!s)
            s = run_stage_accel(&st, e);
        if (!s)
            s = run_stage_write_recovery(&st, ev == 0, e);
        /* the event's share of the run, 0.6 / n_events from f0: the
           spectra or bounds from its middle, the verification from 5/6 */
        double fe = 0.6 / (double)job->n_events;
        if (!s && stop == GM_RUN_TO_SRS)
            s = stage_span(&st, "srs", f0 + fe / 2, f0 + fe, e);
        if (!s && stop == GM_RUN_TO_SRS)
            s = run_stage_srs(&st, e);
        if (!s && bounds)
            s = stage_span(&st, "bounds", f0 + fe / 2,
                           f0 + fe * (st.verify ? 5.0 / 6 : 1), e);
        if (!s && bounds)
            s = run_stage_bound(&st, e);
        if (!s && bounds && st.verify) {
            s = stage_span(&st, "verify", f0 + fe * 5 / 6, f0 + fe, e);
            if (!s)
                s = run_stage_verify(&st, e);
        }
        st.span_name = NULL;
        st.jev = NULL;
        /* the last event's histories stay for the report's spectra */
        if (ev + 1 < job->n_events)
            state_free_event(&st);
    }
    if (!s && stop == GM_RUN_ALL)
        s = stage(&st, "write", 0.9, e);
    if (!s && stop == GM_RUN_ALL)
        s = run_stage_outputs(&st, e);
    /* the host's last chance to cancel comes before the outputs move into
       place: a cancelled run leaves none */
    if (!s)
        s = stage(&st, "done", 1.0, e);
    /* the names every output will have, for the summary once they are
       in place (outs_commit forgets the set) */
    json_t *written = s ? NULL : json_array();
    for (size_t k = 0; written && st.have_outs && k < st.outs.n; k++)
        if (json_array_append_new(written,
                                  run_js_str(st.outs.item[k].final))) {
            json_decref(written); /* no memory: the list is left out */
            written = NULL;
        }
    /* issue #5: all of the run's outputs appear together, or none */
    if (!s)
        s = run_outs_commit(&st, e);
    else
        run_outs_discard(&st);
    if (s) {
        /* a stage failed part way: its keys may be half there, so
           scripts get a small summary naming the error instead */
        json_decref(st.js);
        st.js = json_object();
        st.js_fail = !st.js;
        run_js_set(&st, st.js, "job", run_js_str(job->source));
        run_js_set(&st, st.js, "status_code", json_integer(s));
        run_js_set(&st, st.js, "error",
                   run_js_str(e && e->msg[0] ? e->msg : ""));
    }
    /* every output in place (issue 19) and every warning, in order
       (issue 15; the count stays "warnings") */
    if (!s && written)
        run_js_set(&st, st.js, "written", written);
    else
        json_decref(written);
    json_t *wl = run_js_arr(&st, st.js, "warning_list");
    for (int w = 0; w < st.nwarn; w++)
        run_js_add(&st, wl, run_js_str(st.warn[w]));
    run_js_set(&st, st.js, "warnings", json_integer(st.nwarn));
    run_js_set(&st, st.js, "status", run_js_str(s ? "failed" : "ok"));
    if (summary_json)
        *summary_json = run_js_dump(&st);
    json_decref(st.js);
    state_free(&st);
    return s;
}
