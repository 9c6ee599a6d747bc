/* run_outputs.c — the run's output paths, its output set (all outputs or
 * none), the HDF5 results and the outputs stage.  Split from run.c: the
 * run's state and the functions these files share are in run_priv.h. */
#include "run_priv.h"

/* The outputs of a run (issues #5, #21) are a gm_outset (io/outfile.h):
 * written into a private directory in the output folder and published
 * together by outs_commit, all or nothing even under SIGKILL. */

/* Refuse to replace an existing output unless the job says force, and a
 * symbolic link, directory or other non-regular file at an output name
 * always (io/outfile.h: never followed, never replaced). */
static int check_new(const run_state *st, const char *path, gm_err *e)
{
    return gm_out_check_target(path, st->c->force,
                               ": set [outputs] force = yes to replace it",
                               e);
}

int run_out_path(const run_state *st, const char *suffix, char *buf,
                 size_t cap, gm_err *e)
{
    int n = snprintf(buf, cap, "%s/%s%s", st->c->out_dir, st->c->basename,
                     suffix);
    if (n < 0 || (size_t)n >= cap)
        return gm_err_set(e, GMSS_E_LIMIT, "output path too long: %s/%s%s",
                          st->c->out_dir, st->c->basename, suffix);
    return GMSS_OK;
}

/* ---- the run's output set (issue #5: all outputs or none; #21: even under
 * SIGKILL) -------------------------------------------------------------------
 * Every output of a run (result files, report, CSV side outputs) is written
 * into the set's private directory OUT_DIR/.gmss-PID-XXXXXXXXXXXX/new/
 * (out_reserve); only when all are written does outs_commit publish them
 * (backups of replaced files, a journal, then the moves: gm_outset_commit).
 * A failure anywhere before that removes the directory (outs_discard) and
 * leaves the folder as it was; a process killed during the publication is
 * finished by the next run's tidy_outputs. */

/* Leftovers of gmss versions before the private directories, named after
 * this job's outputs: BASENAME*.run-PID-K (a reserved output),
 * BASENAME*.run-PID-K.part, BASENAME*.tmp-PID-N (a writer's temporary) of
 * a PID no longer running.  (BASENAME*.old-PID-K, a replaced file kept
 * during a commit, is left: it may be the only copy of an old output.) */
static int legacy_temporary(const char *name, const char *base, long *pid)
{
    size_t bl = strlen(base);
    if (strncmp(name, base, bl) != 0)
        return 0;
    for (const char *p = name + bl; (p = strchr(p, '.')) != NULL; p++) {
        const char *q = p + 1;
        if (strncmp(q, "run-", 4) == 0 || strncmp(q, "tmp-", 4) == 0)
            q += 4;
        else
            continue;
        char *end;
        long v = strtol(q, &end, 10);
        if (end == q || *end != '-' || v <= 0)
            continue;
        const char *k = end + 1;
        size_t nd = strspn(k, "0123456789");
        if (nd == 0 || (k[nd] && strcmp(k + nd, ".part") != 0))
            continue;
        *pid = v;
        return 1;
    }
    return 0;
}

/* Start of a run: finish or remove what dead gmss processes left in the
 * output folder (io/outfile.h gm_out_tidy: their private directories,
 * interrupted commits rolled forward or back), and the temporaries of
 * earlier versions (legacy_temporary).  Never a live process's files. */
void run_tidy_outputs(run_state *st)
{
    const char *dir = st->c->out_dir;
    /* what job_load tidied already, then anything since */
    for (const char *p = st->c->tidy_notes; p && *p;) {
        size_t n = strcspn(p, "\n");
        gm_logf(st->log, GMSS_LOG_NOTICE, "%.*s", (int)n, p);
        p += n + (p[n] == '\n');
    }
    gm_out_tidy(dir, st->log);
    DIR *d = opendir(dir);
    struct dirent *de;
    while (d && (de = readdir(d)) != NULL) {
        long pid;
        char p[2 * GM_ERR_MSG_MAX];
        struct stat sb;
        if (!legacy_temporary(de->d_name, st->c->basename, &pid) ||
            (kill((pid_t)pid, 0) == 0 || errno == EPERM) ||
            snprintf(p, sizeof p, "%s/%s", dir, de->d_name) >= (int)sizeof p ||
            lstat(p, &sb) != 0 || !S_ISREG(sb.st_mode) ||
            sb.st_uid != geteuid())
            continue;
        if (unlink(p) == 0)
            gm_logf(st->log, GMSS_LOG_NOTICE, "removed %s, a temporary file "
                    "of gmss process %ld, which is no longer running", p,
                    pid);
    }
    if (d)
        closedir(d);
}

/* Reserve the output final (a path from out_path) and copy to tmp the name
 * the writer writes (inside the set's private directory; writers' force =
 * 1: nothing there but what they write). */
int run_out_reserve(run_state *st, const char *final, char *tmp,
                    size_t cap, gm_err *e)
{
    if (!st->have_outs) {
        gm_outset_init(&st->outs, st->c->out_dir, st->c->force);
        st->have_outs = 1;
    }
    return gm_outset_reserve(&st->outs, final, tmp, cap, e);
}

/* Remove every temporary of the run (a stage failed); finals untouched. */
void run_outs_discard(run_state *st)
{
    if (st->have_outs)
        gm_outset_discard(&st->outs);
    st->have_outs = 0;
}

/* Publish the whole set (gm_outset_commit): on failure nothing of it is on
 * a final name and every file it would have replaced is as it was. */
int run_outs_commit(run_state *st, gm_err *e)
{
    if (!st->have_outs)
        return GMSS_OK;
    int s = gm_outset_commit(&st->outs, st->log, e);
    st->have_outs = 0;
    return s;
}

/* Every output this run would write, checked before any work: a link,
 * directory or non-regular file at its name always refused, an existing
 * file without force (the result files are checked already when the job
 * is read). */
int run_outs_check_planned(run_state *st, int stop, gm_err *e)
{
    const gm_job *c = st->c;
    char path[2 * GM_ERR_MSG_MAX], suffix[160];
    int s = run_out_path(st, "_recovered_modes.csv", path, sizeof path, e);
    if (!s)
        s = check_new(st, path, e);
    static const char *const ev_out[3] = {"qddot", "srs", "v0"};
    for (size_t ev = 0; !s && ev < c->n_events; ev++)
        for (int k = 0; !s && k < (stop == GM_RUN_TO_SRS ? 3 : 1); k++) {
            snprintf(suffix, sizeof suffix, "_%s_%s.csv", c->events[ev].name,
                     ev_out[k]);
            s = run_out_path(st, suffix, path, sizeof path, e);
            if (!s)
                s = check_new(st, path, e);
        }
    static const char *const res_ext[4] = {".op2", ".h5", ".pch", ".html"};
    int on[4] = {c->op2, c->hdf5, c->punch, c->html};
    for (int k = 0; !s && stop == GM_RUN_ALL && k < 4; k++)
        if (on[k]) {
            s = run_out_path(st, res_ext[k], path, sizeof path, e);
            if (!s)
                s = check_new(st, path, e);
        }
    return s;
}

static int write_h5(run_state *st, const char *path, gm_err *e)
{
    const gm_bound_diag *d = &st->diag;
    int L = st->rec.L, S = st->S;
    int64_t dimL[1] = {L}, dimPsi[2] = {L, 6}, dimQ[2] = {L, S};
    int64_t dimS[1] = {S};
    double *psiT = gm_calloc_array((size_t)L * 6, sizeof(double));
    int na = 0;
    gm_h5_array a[8 + 2 * GM_BOUND_MAX_CASES + 2];
    char qname[GM_BOUND_MAX_CASES][64], sname[GM_BOUND_MAX_CASES][64];
    double *qT[GM_BOUND_MAX_CASES];
    memset(qT, 0, sizeof qT);
    if (!psiT)
        return gm_err_set(e, GMSS_E_NOMEM, "out of memory");
    for (int l = 0; l < L; l++)
        for (int i = 0; i < 6; i++)
            psiT[(size_t)l * 6 + i] = st->rec.Psi[i + (size_t)6 * l];
    double *fhz = gm_calloc_array((size_t)L, sizeof(double));
    if (!fhz) {
        free(psiT);
        return gm_err_set(e, GMSS_E_NOMEM, "out of memory");
    }
    for (int l = 0; l < L; l++)
        fhz[l] = st->rec.Omega[l] / TWO_PI;
    a[na++] = (gm_h5_array){"/GMSS/RECOVERY/FREQUENCY", 1, dimL, fhz, "Hz",
                            "recovered LV + M0 frequencies", 0, NULL, NULL};
    a[na++] = (gm_h5_array){"/GMSS/RECOVERY/DAMPING", 1, dimL, st->rec.xi,
                            "1", "damping of the recovered modes", 0, NULL,
                            NULL};
    a[na++] = (gm_h5_array){"/GMSS/RECOVERY/PSI", 2, dimPsi, psiT, "1",
                            "interface shapes Psi_il [C-11], row = LV mode, "
                            "columns T1..R3",
                            0, NULL, NULL};
    char u_acc[64], u_vel[64]; /* [job] units, a label (issue 19) */
    run_modal_unit(st, JOB_DIM_ACCELERATION, u_acc, sizeof u_acc);
    run_modal_unit(st, JOB_DIM_VELOCITY, u_vel, sizeof u_vel);
    a[na++] = (gm_h5_array){"/GMSS/V0/A_PEAK", 1, dimL, d->A_peak, u_acc,
                            "peak of the SRS of Qdd_l used for v0 [R-29]", 0,
                            NULL, NULL};
    a[na++] = (gm_h5_array){"/GMSS/V0/F_PEAK", 1, dimL, d->f_peak_hz, "Hz",
                            "frequency of that peak", 0, NULL, NULL};
    a[na++] = (gm_h5_array){"/GMSS/V0/V0", 1, dimL, d->v0, u_vel,
                            "initial modal velocity v0l", 0, NULL, NULL};
    a[na++] = (gm_h5_array){"/GMSS/BOUND/ONE_PLUS_ML", 1, dimL, d->one_plus_Ml,
                            "1", "1 + M_l per LV mode (section 5)", 0, NULL,
                            NULL};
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
    double *vsumv = NULL, *vworst = NULL;
    int64_t dimVS[2] = {st->nvs, 10}, dimVW[3] = {st->nvs, VERIFY_NWORST, 6};
    if (!s && st->nvs > 0) {
        vsumv = gm_calloc_array((size_t)st->nvs * 10, sizeof(double));
        vworst = gm_calloc_array((size_t)st->nvs * VERIFY_NWORST * 6,
                                 sizeof(double));
        if (!vsumv || !vworst)
            s = gm_err_set(e, GMSS_E_NOMEM, "out of memory");
    }
    if (!s && st->nvs > 0) {
        for (int j = 0; j < st->nvs; j++) {
            const vsum *v = &st->vs[j];
            double row[10] = {v->event + 1, v->subcase, v->kind, v->n,
                              v->below, v->negligible, v->min, v->median,
                              v->max, v->alpha};
            memcpy(vsumv + (size_t)j * 10, row, sizeof row);
            for (int w = 0; w < VERIFY_NWORST; w++) {
                double *o = vworst + ((size_t)j * VERIFY_NWORST + w) * 6;
                const vitem *it = &v->worst[w];
                if (w >= v->nworst) {
                    for (int c = 0; c < 6; c++)
                        o[c] = NAN;
                    continue;
                }
                o[0] = it->id;
                o[1] = it->sub;
                o[2] = v->kind == VK_QS ? 0 : it->comp + 1;
                o[3] = it->bound;
                o[4] = it->peak;
                o[5] = it->ratio;
            }
        }
        a[na++] = (gm_h5_array){
            "/GMSS/VERIFY/SUMMARY", 2, dimVS, vsumv, "1",
            "bound / exact coupled-transient peak per event, bound case and "
            "quantity; columns: event (1-based), subcase, kind (0 q_s, 1 "
            "member-load components, 2 grid displacements, 3 grid "
            "accelerations relative to the interface), items compared, "
            "items below 1, items with a negligible exact peak, min, median "
            "(upper for even counts), max, design alpha",
            0, NULL, NULL};
        a[na++] = (gm_h5_array){
            "/GMSS/VERIFY/WORST", 3, dimVW, vworst, "1",
            "the 20 lowest ratios of each SUMMARY row (NaN padded): id "
            "(spacecraft mode id, element id or grid id), sub-location, "
            "component (1-based: element result column or T1..R3; 0 for "
            "q_s), bound, exact peak, ratio",
            0, NULL, NULL};
    }
    if (!s) {
        size_t need = job_print_effective(st->c, NULL, 0);
        char *jobtxt = malloc(need + 1);
        if (!jobtxt)
            s = gm_err_set(e, GMSS_E_NOMEM, "out of memory");
        else {
            job_print_effective(st->c, jobtxt, need + 1);
            gm_h5_text tx[2] = {
                {"/GMSS/JOB", jobtxt, "effective job file of the run"},
                {"/GMSS/VERSION", GMSS_VERSION_STRING_RUN,
                 "gmss version that wrote this file"}};
            gm_h5_write_opts o;
            h5msc_write_opts_default(&o);
            o.force = 1; /* onto the run's reserved temporary */
            o.gmss = a;
            o.ngmss = na;
            o.text = tx;
            o.ntext = 2;
            o.log = *st->log;
            s = h5msc_write_results(path, &st->res, &o, e);
            free(jobtxt);
        }
    }
    for (int k = 0; k < d->ncase; k++)
        free(qT[k]);
    free(vsumv);
    free(vworst);
    free(psiT);
    free(fhz);
    return s;
}

/* One entry {"key":"path"} of the summary's output list (the final name:
 * the file is there when the run ends with status ok). */
static void output_listed(run_state *st, const char *key, const char *path,
                          int *n)
{
    run_jb_printf(&st->js, "%s{", (*n)++ ? "," : "");
    run_jb_str(&st->js, key, path);
    st->js.n--; /* drop the trailing comma jb_str wrote */
    run_jb_printf(&st->js, "}");
}

/* The result files and the report, each onto its reserved temporary; they
 * and the CSV side outputs move onto their names in outs_commit. */
int run_stage_outputs(run_state *st, gm_err *e)
{
    char path[2 * GM_ERR_MSG_MAX], final[2 * GM_ERR_MSG_MAX];
    int s = GMSS_OK;
    run_jb_printf(&st->js, "\"outputs\":[");
    int n = 0;
    run_result_titles(st); /* issue 19: the job's title in every result file */
    if (st->c->op2) {
        gm_op2_write_opts o;
        op2_write_opts_default(&o);
        o.force = 1; /* onto the reserved temporary */
        o.log = *st->log;
        s = run_out_path(st, ".op2", final, sizeof final, e);
        if (!s)
            s = run_out_reserve(st, final, path, sizeof path, e);
        if (!s)
            s = op2_write_results(path, &st->res, &o, e);
        if (s)
            return gm_err_prefix(e, "OP2 output %s: ", final);
        output_listed(st, "op2", final, &n);
    }
    if (st->c->hdf5) {
        s = run_out_path(st, ".h5", final, sizeof final, e);
        if (!s)
            s = run_out_reserve(st, final, path, sizeof path, e);
        if (!s)
            s = write_h5(st, path, e);
        if (s)
            return gm_err_prefix(e, "HDF5 output %s: ", final);
        output_listed(st, "hdf5", final, &n);
    }
    if (st->c->punch) {
        s = run_out_path(st, ".pch", final, sizeof final, e);
        if (!s)
            s = run_out_reserve(st, final, path, sizeof path, e);
        gm_punch_write_opts po;
        punch_write_opts_default(&po);
        po.log = *st->log; /* issue 19: blocks left out are warned about */
        if (!s)
            s = punch_write_results(&st->res, path, &po, e);
        if (s)
            return gm_err_prefix(e, "punch output %s: ", final);
        output_listed(st, "punch", final, &n);
    }
    if (st->c->html) {
        s = run_out_path(st, ".html", final, sizeof final, e);
        if (!s)
            s = run_out_reserve(st, final, path, sizeof path, e);
        if (!s)
            s = run_write_report(st, path, e);
        if (s)
            return gm_err_prefix(e, "HTML report %s: ", final);
        output_listed(st, "html", final, &n);
    }
    run_jb_printf(&st->js, "],");
    return GMSS_OK;
}
