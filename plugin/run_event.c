/* run_event.c — an event's inputs: its modal histories and its initial state
 * (issue 15).  Split from run.c: the run's state and the functions these
 * files share are in run_priv.h. */
#include "run_priv.h"

/* One history file into C x nt column-major (time column stripped). */
int run_load_history(run_state *st, const char *path, const char *what,
                     double **out, gm_err *e)
{
    gm_file tf;
    int s = run_read_table(path, what, &tf, e);
    if (s)
        return s;
    const gm_table *t = &tf.series[0];
    if (t->ncol < 1 || strcasecmp(t->colname[0], "time") != 0) {
        gm_file_free(&tf);
        return gm_err_set(e, GMSS_E_FORMAT,
                          "%s: %s: the first column must be 'time'", what,
                          path);
    }
    if (t->ncol - 1 != st->C) {
        s = gm_err_set(e, GMSS_E_FORMAT,
                       "%s: %s has %d modal columns but the composite has %d "
                       "modes",
                       what, path, t->ncol - 1, st->C);
        gm_file_free(&tf);
        return s;
    }
    if (t->nrow < 2) {
        gm_file_free(&tf);
        return gm_err_set(e, GMSS_E_FORMAT, "%s: %s has fewer than 2 samples",
                          what, path);
    }
    if ((s = gm_csv_check_uniform_time(t, GM_CSV_DT_RTOL, e))) {
        gm_file_free(&tf);
        return gm_err_prefix(e, "%s: %s: ", what, path);
    }
    double dt = (t->data[(size_t)(t->nrow - 1) * t->ncol] - t->data[0]) /
                (t->nrow - 1);
    if (st->nt == 0) {
        st->nt = t->nrow;
        st->dt = dt;
    } else if (st->nt != t->nrow || fabs(st->dt - dt) > 1e-9 * dt) {
        s = gm_err_set(e, GMSS_E_FORMAT,
                       "%s: %s has %d samples at dt %.9g, the accelerations "
                       "%d at %.9g",
                       what, path, t->nrow, dt, st->nt, st->dt);
        gm_file_free(&tf);
        return s;
    }
    int C = st->C, nt = st->nt;
    double *a = gm_calloc_array((size_t)C * nt, sizeof(double));
    if (!a) {
        gm_file_free(&tf);
        return gm_err_set(e, GMSS_E_NOMEM, "out of memory (%d x %d history)",
                          C, nt);
    }
    for (int k = 0; k < nt; k++)
        for (int cc = 0; cc < C; cc++)
            a[cc + (size_t)C * k] = t->data[(size_t)k * t->ncol + 1 + cc];
    gm_file_free(&tf);
    *out = a;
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
    int C = st->C;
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
            q0[(int)m - 1] = row[jq];
            qd0[(int)m - 1] = row[jv];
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
    run_jb_printf(&st->js, "\"initial_state\":{\"rule\":\"%s\",\"state\":\"%s\","
                  "\"source\":\"%s\",\"rigid_qdd0_max\":%.6g,"
                  "\"rigid_qdd0_mode\":%d,\"elastic_q0_max\":%.6g,"
                  "\"elastic_qd0_max\":%.6g,\"elastic_qdd0_max\":%.6g},",
                  job_initial_state_name(ev->initial_state),
                  recover_start_name(st->start), src, k->aR0, k->aR0_mode + 1,
                  k->uE0, k->vE0, k->aE0);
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
