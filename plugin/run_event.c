/* run_event.c — an event's inputs: its modal histories and its initial state
 * (issue 15).  Split from run.c: the run's state and the functions these
 * files share are in run_priv.h. */
#include "run_priv.h"

#include "history.h"
#include "resample.h"

/* One history file into C x nt column-major (io/history.h: CSV, OP4,
 * .mat; issue 17), the kept composite modes only. */
int run_load_history(run_state *st, const char *path, const char *what,
                        double **out, gm_err *e)
{
    const gm_job_event *ev = st->ev;
    char wb[160];
    snprintf(wb, sizeof wb, "%s", what);
    const char *var = out == &st->qdd_c ? ev->qddot_var
                      : out == &st->qd_c ? ev->qdot_var : ev->q_var;
    gm_history_spec sp = {path, wb, var[0] ? var : NULL,
                          ev->time_var[0] ? ev->time_var : NULL,
                          ev->sample_rate, st->C_file ? st->C_file : st->C};
    gm_read_opts o;
    gm_read_opts_default(&o);
    o.log = *st->log;
    gm_history h;
    int s = gm_history_read(&sp, &o, &h, e);
    if (!s && st->keep_c)
        s = gm_history_keep(&h, st->keep_c, st->C, e);
    if (s) {
        gm_history_free(&h);
        return s;
    }
    if (st->nt == 0) {
        st->nt = h.nt;
        st->dt = h.dt;
    } else if (st->nt != h.nt || fabs(st->dt - h.dt) > 1e-9 * h.dt) {
        s = gm_err_set(e, GMSS_E_FORMAT,
                       "%s: %s has %d samples at dt %.9g, the accelerations "
                       "%d at %.9g",
                       what, path, h.nt, h.dt, st->nt, st->dt);
        gm_history_free(&h);
        return s;
    }
    if (strcmp(h.format, "csv") != 0)
        gm_logf(st->log, GMSS_LOG_INFO, "%s: %s (%s '%s', time from %s): %d "
                "modes x %d samples at dt %.9g s", what, path, h.format,
                h.var, h.time_src, h.nmode, h.nt, h.dt);
    *out = h.x;
    h.x = NULL;
    return GMSS_OK;
}

/* [inputs] history_resample (issue 17, core/resample.h): the event's
 * histories at dt / r so the highest spectrum frequency -- the top 2 Omega_l
 * of the v0 bands, the spacecraft frequencies (over alpha_min under global
 * tuning), the composite ones with v0 = interface -- gets GM_SRS_MIN_PPC
 * samples per cycle. */
int run_resample_event(run_state *st, gm_err *e)
{
    const gm_job *c = st->c;
    if (c->history_resample != JOB_RESAMPLE_CUBIC)
        return GMSS_OK;
    double fmax = 0;
    for (int l = 0; l < st->rec.L; l++)
        fmax = fmax > 2 * st->rec.Omega[l] ? fmax : 2 * st->rec.Omega[l];
    double a = c->tuning == JOB_TUNING_GLOBAL ? c->alpha_min : 1;
    for (int k = 0; k < st->S && st->omega_s; k++)
        fmax = fmax > st->omega_s[k] / a ? fmax : st->omega_s[k] / a;
    for (int k = 0; c->v0 == JOB_V0_INTERFACE && k < st->C; k++)
        fmax = fmax > 2 * st->omega_c[k] ? fmax : 2 * st->omega_c[k];
    fmax /= TWO_PI;
    if (!(fmax > 0))
        return GMSS_OK;
    int32_t r = 1;
    int s = gm_resample_factor(st->dt, fmax, GM_SRS_MIN_PPC, &r, e);
    if (s)
        return gm_err_prefix(e, "event %s: history_resample: ", st->ev->name);
    if (r == 1) {
        gm_logf(st->log, GMSS_LOG_INFO, "event %s: history_resample: dt %.9g "
                "s already gives %.3g samples per cycle at %.6g Hz: not "
                "resampled", st->ev->name, st->dt, 1 / (st->dt * fmax), fmax);
        return GMSS_OK;
    }
    int64_t n2 = gm_resample_length(st->nt, r);
    if (n2 > INT32_MAX)
        return gm_err_set(e, GMSS_E_LIMIT, "event %s: history_resample: %lld "
                          "samples", st->ev->name, (long long)n2);
    double **h[3] = {&st->qdd_c, &st->qd_c, &st->q_c};
    for (int i = 0; i < 3; i++) {
        if (!*h[i])
            continue;
        double *y = gm_calloc_array((size_t)st->C * (size_t)n2,
                                    sizeof(double));
        if (!y)
            return gm_err_set(e, GMSS_E_NOMEM, "out of memory (%d x %lld "
                              "resampled history)", st->C, (long long)n2);
        if ((s = gm_resample_cubic(st->C, st->nt, *h[i], r, y, e))) {
            free(y);
            return gm_err_prefix(e, "event %s: ", st->ev->name);
        }
        free(*h[i]);
        *h[i] = y;
    }
    double wh = TWO_PI * fmax * st->dt;
    double eb = gm_resample_err_bound(wh);
    if (eb > GM_RESAMPLE_WARN_ERR)
        gm_logf(st->log, GMSS_LOG_WARNING, "event %s: history_resample: the "
                "delivered step %.9g s gives %.3g samples per cycle at the "
                "highest spectrum frequency %.6g Hz: history content near "
                "that frequency is interpolated with an error up to %.2g of "
                "its amplitude (core/resample.h); deliver the histories at a "
                "finer step if they carry content there", st->ev->name,
                st->dt, 1 / (st->dt * fmax), fmax, eb);
    gm_logf(st->log, GMSS_LOG_INFO, "event %s: history_resample = cubic: dt "
            "%.9g s -> %.9g s (x %d, %d -> %lld samples) for %d samples per "
            "cycle at %.6g Hz; spline error at that frequency <= %.2g of its "
            "amplitude on the delivered step (core/resample.h)",
            st->ev->name, st->dt, st->dt / r, r, st->nt, (long long)n2,
            GM_SRS_MIN_PPC, fmax, eb);
    json_t *jr = run_js_obj(st, st->jev, "resampled");
    run_js_set(st, jr, "factor", json_integer(r));
    run_js_set(st, jr, "dt_in", run_js_num("%.9g", st->dt));
    run_js_set(st, jr, "dt", run_js_num("%.9g", st->dt / r));
    run_js_set(st, jr, "f_max_hz", run_js_num("%.9g", fmax));
    st->nt = (int)n2;
    st->dt /= r;
    return GMSS_OK;
}

/* [event] initial_state = FILE: CSV mode, q0, qd0 for the C composite
 * modes (each mode once). */
static int read_initial_file(run_state *st, const char *path, double *q0,
                             double *qd0, gm_err *e)
{
    const char *what = "[event] initial_state";
    gm_file tf;
    int s = run_read_table(path, what, &tf, e);
    if (s)
        return s;
    const gm_table *t = &tf.series[0];
    int jm, jq, jv;
    if ((s = run_need_col(t, path, "mode", &jm, e)) ||
        (s = run_need_col(t, path, "q0", &jq, e)) ||
        (s = run_need_col(t, path, "qd0", &jv, e))) {
        gm_file_free(&tf);
        return gm_err_prefix(e, "%s: ", what);
    }
    int C = st->C_file ? st->C_file : st->C; /* issue 17: file modes */
    char *seen = gm_calloc_array((size_t)C + 1, 1);
    if (!seen) {
        gm_file_free(&tf);
        return gm_err_set(e, GMSS_E_NOMEM, "out of memory");
    }
    for (int k = 0; !s && k < t->nrow; k++) {
        const double *row = t->data + (size_t)k * t->ncol;
        double m = row[jm];
        if (!(m >= 1 && m <= C && m == floor(m)))
            s = gm_err_set(e, GMSS_E_FORMAT, "%s: %s row %d: mode %g is not "
                           "a composite mode 1..%d", what, path, k + 1, m, C);
        else if (seen[(int)m])
            s = gm_err_set(e, GMSS_E_FORMAT, "%s: %s row %d: mode %d given "
                           "twice", what, path, k + 1, (int)m);
        else if (!isfinite(row[jq]) || !isfinite(row[jv]))
            s = gm_err_set(e, GMSS_E_FORMAT, "%s: %s row %d (mode %d): q0 "
                           "%g, qd0 %g not finite", what, path, k + 1,
                           (int)m, row[jq], row[jv]);
        else {
            seen[(int)m] = 1;
            int i = (int)m - 1; /* its index among the kept modes */
            if (st->keep_c) {
                int j = 0;
                while (j < st->C && st->keep_c[j] != i)
                    j++;
                i = j < st->C ? j : -1;
            }
            if (i >= 0) {
                q0[i] = row[jq];
                qd0[i] = row[jv];
            }
        }
    }
    for (int c = 1; !s && c <= C; c++)
        if (!seen[c])
            s = gm_err_set(e, GMSS_E_FORMAT, "%s: %s has no row for "
                           "composite mode %d (every one of the %d modes is "
                           "needed)", what, path, c, C);
    free(seen);
    gm_file_free(&tf);
    return s;
}

/* Issue 15: the initial state of the event, decided from the job's
 * [event] initial_state and the histories (recover_start_check), or an
 * error naming the file, the column and the value.  Sets st->start. */
int run_event_initial_state(run_state *st, gm_err *e)
{
    const gm_job_event *ev = st->ev;
    int C = st->C, nt = st->nt, s = GMSS_OK;
    const char *src = "the delivered q, qdot";
    if (ev->initial_state == JOB_INIT_FILE) {
        /* q0, qd0 from the file; q_c, qd_c become the exact integrals of
           qdd_c from them, as if delivered */
        double *q0 = gm_calloc_array((size_t)C, sizeof(double));
        double *qd0 = gm_calloc_array((size_t)C, sizeof(double));
        st->q_c = gm_calloc_array((size_t)C * nt, sizeof(double));
        st->qd_c = gm_calloc_array((size_t)C * nt, sizeof(double));
        if (!q0 || !qd0 || !st->q_c || !st->qd_c)
            s = gm_err_set(e, GMSS_E_NOMEM, "out of memory");
        if (!s)
            s = read_initial_file(st, ev->initial_state_path, q0, qd0, e);
        if (!s)
            s = recover_integrate_composite(C, nt, st->dt, st->qdd_c, q0, qd0,
                                            st->qd_c, st->q_c, e);
        free(q0);
        free(qd0);
        if (s)
            return gm_err_prefix(e, "event %s: ", ev->name);
        src = "initial_state file (q, qd integrated from it)";
    } else if (!st->q_c)
        src = "qddot alone";
    gm_start_check *k = &st->start_chk;
    s = recover_start_check(C, nt, st->omega_c, st->qdd_c, st->qd_c, st->q_c,
                            k, e);
    if (s)
        return gm_err_prefix(e, "event %s: ", ev->name);
    const char *qf = ev->q ? ev->q : ev->initial_state_path;
    const char *vf = ev->qdot ? ev->qdot : ev->initial_state_path;
    double tol = GM_RECOVER_REST_RTOL;
    if (ev->initial_state == JOB_INIT_REST) {
        /* declared: the state must be rest; a qdd(0) is a sudden load */
        if (k->have_state && k->uE0 > tol * k->scale_q)
            return gm_err_set(e, GMSS_E_FORMAT, "event %s: initial_state = "
                              "rest, but %s starts at q = %.6g in column %d "
                              "(composite mode %d), %.3g x its largest |q| "
                              "%.6g: the history does not start at rest",
                              ev->name, qf, k->uE0, k->uE0_mode + 2,
                              k->uE0_mode + 1, k->uE0 / k->scale_q,
                              k->scale_q);
        if (k->have_state && k->vE0 > tol * k->scale_v)
            return gm_err_set(e, GMSS_E_FORMAT, "event %s: initial_state = "
                              "rest, but %s starts at qd = %.6g in column %d "
                              "(composite mode %d), %.3g x its largest |qd| "
                              "%.6g: the history does not start at rest",
                              ev->name, vf, k->vE0, k->vE0_mode + 2,
                              k->vE0_mode + 1, k->vE0 / k->scale_v,
                              k->scale_v);
        if (k->a0 > tol * k->scale_a)
            gm_logf(st->log, GMSS_LOG_WARNING, "event %s: initial_state = "
                    "rest with qdd(0) = %.6g in column %d of %s (composite "
                    "mode %d; %.3g x the largest |qdd| %.6g): taken as a "
                    "load applied suddenly at t = 0 on the structure at "
                    "rest; if the event starts from a steady load (e.g. "
                    "engine cut-off), give its initial state (q and qdot, "
                    "or initial_state = FILE): from rest the response to "
                    "the steady part is a step response",
                    ev->name, k->a0, k->a0_mode + 2, ev->qddot,
                    k->a0_mode + 1, k->a0 / k->scale_a, k->scale_a);
        st->start = GM_START_REST;
        src = "declared (initial_state = rest)";
    } else if (k->kind == GM_START_UNKNOWN)
        return gm_err_set(e, GMSS_E_FORMAT, "event %s: %s does not start at "
                          "rest: column %d (composite mode %d) has qdd(0) = "
                          "%.6g, %.3g x the history's largest |qdd| %.6g; "
                          "from the accelerations alone a steady load at "
                          "t = 0 (engine cut-off) and a load applied "
                          "suddenly cannot be told apart: give the modal "
                          "displacements and velocities (q, qdot: their "
                          "first samples are the initial state), or "
                          "initial_state = FILE (mode, q0, qd0), or "
                          "initial_state = rest for a load applied suddenly "
                          "at t = 0 (doc/job-file.md)",
                          ev->name, ev->qddot, k->a0_mode + 2,
                          k->a0_mode + 1, k->a0, k->a0 / k->scale_a,
                          k->scale_a);
    else if (k->kind == GM_START_MOVING) {
        int vel = k->vE0 > tol * k->scale_v;
        return gm_err_set(e, GMSS_E_FORMAT, "event %s: the initial state is "
                          "neither rest nor a static equilibrium: %s column "
                          "%d (composite mode %d) starts at %s = %.6g (%.3g x "
                          "its largest |%s| %.6g)%s; gmss handles events "
                          "that start at rest or from a steady "
                          "(quasi-static) load: start the history where the "
                          "structure is quiescent",
                          ev->name, vel ? vf : ev->qddot,
                          (vel ? k->vE0_mode : k->aE0_mode) + 2,
                          (vel ? k->vE0_mode : k->aE0_mode) + 1,
                          vel ? "qd" : "qdd", vel ? k->vE0 : k->aE0,
                          vel ? k->vE0 / k->scale_v : k->aE0 / k->scale_a,
                          vel ? "qd" : "qdd", vel ? k->scale_v : k->scale_a,
                          vel ? "" : " with the elastic modes deflected");
    } else
        st->start = k->kind;
    const char *what = st->start == GM_START_STATIC
                           ? "quasi-static equilibrium under the initial "
                             "loads (steady acceleration, elastic modes at "
                             "their static deflection)"
                       : k->a0 > tol * k->scale_a
                           ? "rest, loads applied suddenly at t = 0"
                           : "rest";
    gm_logf(st->log, GMSS_LOG_INFO, "event %s: initial state %s (%s): "
            "largest rigid-body qdd(0) %.6g (composite mode %d), elastic "
            "q(0) %.4g, qd(0) %.3g, qdd(0) %.3g", ev->name, what, src,
            k->aR0, k->aR0_mode + 1, k->uE0, k->vE0, k->aE0);
    json_t *js = run_js_obj(st, st->jev, "initial_state");
    run_js_set(st, js, "rule",
               run_js_str(job_initial_state_name(ev->initial_state)));
    run_js_set(st, js, "state", run_js_str(recover_start_name(st->start)));
    run_js_set(st, js, "source", run_js_str(src));
    run_js_set(st, js, "rigid_qdd0_max", run_js_num("%.6g", k->aR0));
    run_js_set(st, js, "rigid_qdd0_mode", json_integer(k->aR0_mode + 1));
    run_js_set(st, js, "elastic_q0_max", run_js_num("%.6g", k->uE0));
    run_js_set(st, js, "elastic_qd0_max", run_js_num("%.6g", k->vE0));
    run_js_set(st, js, "elastic_qdd0_max", run_js_num("%.6g", k->aE0));
    if (st->start_len < sizeof st->start_text) {
        int n = snprintf(st->start_text + st->start_len,
                         sizeof st->start_text - st->start_len,
                         "%sevent %s: %s (%s; largest rigid-body qdd(0) "
                         "%.4g)", st->start_len ? "; " : "", ev->name, what,
                         src, k->aR0);
        if (n > 0)
            st->start_len += (size_t)n;
    }
    return GMSS_OK;
}
