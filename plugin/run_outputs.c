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

/* The HDF5 result file (io/h5run_write.h): the run's recovery, v0, bounds
 * and verification tables and its effective job, onto path (the reserved
 * temporary). */
static int write_h5(run_state *st, const char *path, gm_err *e)
{
    gm_h5run in;
    memset(&in, 0, sizeof in);
    in.rec = &st->rec;
    in.npsi = st->n6; /* issue 17 */
    in.multipoint = st->ngrid > 1;
    in.diag = &st->diag;
    in.S = st->S;
    char u_acc[64], u_vel[64]; /* [job] units, a label (issue 19) */
    run_modal_unit(st, JOB_DIM_ACCELERATION, u_acc, sizeof u_acc);
    run_modal_unit(st, JOB_DIM_VELOCITY, u_vel, sizeof u_vel);
    in.unit_acc = u_acc;
    in.unit_vel = u_vel;
    in.version = GMSS_VERSION_STRING_RUN;
    in.res = &st->res;
    in.niface = st->niface; /* issue 16 */
    in.ncol_iface = RUN_IFACE_COLS;
    in.iface = st->iface;
    in.log = *st->log;
    int s = GMSS_OK;
    /* issue 6: conservatism of every bounded quantity (gmss verify) */
    double *vsumv = NULL, *vworst = NULL;
    if (st->nvs > 0) {
        vsumv = gm_calloc_array((size_t)st->nvs * GM_H5RUN_VS_COLS,
                                sizeof(double));
        vworst = gm_calloc_array((size_t)st->nvs * VERIFY_NWORST *
                                     GM_H5RUN_VW_COLS,
                                 sizeof(double));
        if (!vsumv || !vworst)
            s = gm_err_set(e, GMSS_E_NOMEM, "out of memory");
    }
    for (int j = 0; !s && j < st->nvs; j++) {
        const vsum *v = &st->vs[j];
        double row[GM_H5RUN_VS_COLS] = {v->event + 1, v->subcase, v->kind,
                                        v->n, v->below, v->negligible,
                                        v->min, v->median, v->max, v->alpha};
        memcpy(vsumv + (size_t)j * GM_H5RUN_VS_COLS, row, sizeof row);
        for (int w = 0; w < VERIFY_NWORST; w++) {
            double *o =
                vworst + ((size_t)j * VERIFY_NWORST + w) * GM_H5RUN_VW_COLS;
            const vitem *it = &v->worst[w];
            if (w >= v->nworst) {
                for (int c = 0; c < GM_H5RUN_VW_COLS; c++)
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
    in.nvs = st->nvs;
    in.nworst = VERIFY_NWORST;
    in.vsum = vsumv;
    in.vworst = vworst;
    char *jobtxt = NULL;
    if (!s) {
        size_t need = job_print_effective(st->c, NULL, 0);
        jobtxt = malloc(need + 1);
        if (!jobtxt)
            s = gm_err_set(e, GMSS_E_NOMEM, "out of memory");
        else
            job_print_effective(st->c, jobtxt, need + 1);
    }
    in.job_text = jobtxt;
    if (!s)
        s = h5run_write(path, &in, e);
    free(jobtxt);
    free(vsumv);
    free(vworst);
    return s;
}

/* Issue 16: the interface force and moment bounds (run_state.iface) as a
 * result-set grid quantity GM_QTY_SPCFORCE at the interface grid, for the
 * OP2 (OQG1) and punch ($SPCF) writers: a shallow copy of st->res whose
 * sets each get one more gm_gridres (the bound case's row of st->iface, the
 * same numbers as /GMSS/BOUND/INTERFACE_FORCE of the HDF5 output).  Only
 * with one interface grid and all six components bounded (a row with a NaN
 * component is left out with a warning: no value is written as a bound it
 * is not).  iface_results_free releases what this allocated, never the
 * data shared with st->res. */
typedef struct iface_out {
    gm_results res;     /* shallow: set[] new, gridres[] new per set */
    gm_point *pt;       /* [nset] */
    double *val;        /* [nset * 6] */
    int own;            /* 0: res is st->res itself (nothing added) */
    int nadded;
} iface_out;

static void iface_results_free(iface_out *io)
{
    for (int32_t s = 0; io->own && s < io->res.nset; s++)
        free(io->res.set[s].gridres);
    if (io->own)
        free(io->res.set);
    free(io->pt);
    free(io->val);
    memset(io, 0, sizeof *io);
}

static int iface_results(run_state *st, iface_out *io, gm_err *e)
{
    memset(io, 0, sizeof *io);
    const gm_results *r = &st->res;
    io->res = *r; /* st->res itself until the sets are copied */
    if (r->nset == 0 || !st->iface || st->niface == 0)
        return GMSS_OK;
    /* issue 17: several grids, the resultant about if_ref_grid (run_bound.c) */
    int32_t gref = st->ngrid > 1 ? st->if_ref_grid : st->c->interface_grid;
    io->res.set = calloc((size_t)r->nset, sizeof *io->res.set);
    io->own = 1;
    io->pt = calloc((size_t)r->nset, sizeof *io->pt);
    io->val = calloc((size_t)r->nset * 6, sizeof *io->val);
    if (!io->res.set || !io->pt || !io->val) {
        io->res.nset = 0;
        return gm_err_set(e, GMSS_E_NOMEM, "out of memory");
    }
    for (int32_t s = 0; s < r->nset; s++) {
        gm_resultset *rs = &io->res.set[s];
        *rs = r->set[s];
        rs->gridres = NULL;
        const double *row = NULL;
        for (int k = 0; k < st->niface && !row; k++)
            if (st->iface[(size_t)k * RUN_IFACE_COLS] == r->set[s].subcase)
                row = st->iface + (size_t)k * RUN_IFACE_COLS;
        int ok = row != NULL;
        for (int c = 0; ok && c < 6; c++)
            ok = isfinite(row[RUN_IFACE_BOUND + c]);
        rs->gridres = calloc((size_t)r->set[s].ngridres + 1,
                             sizeof *rs->gridres);
        if (!rs->gridres) {
            io->res.nset = s; /* the sets before this one own theirs */
            return gm_err_set(e, GMSS_E_NOMEM, "out of memory");
        }
        if (r->set[s].ngridres)
            memcpy(rs->gridres, r->set[s].gridres,
                   (size_t)r->set[s].ngridres * sizeof *rs->gridres);
        if (!ok) {
            if (row)
                gm_logf(st->log, GMSS_LOG_WARNING, "outputs: subcase %d: "
                        "the interface force bounds are not in the OP2 / "
                        "punch output (not every component T1..R3 of grid "
                        "%d is bounded: interface_components); the HDF5 "
                        "output has them", (int)r->set[s].subcase,
                        (int)gref);
            continue;
        }
        io->pt[s].id = gref;
        io->pt[s].kind = GM_POINT_GRID;
        io->pt[s].cd = -1;
        memcpy(io->val + (size_t)s * 6, row + RUN_IFACE_BOUND,
               6 * sizeof(double));
        gm_gridres *g = &rs->gridres[rs->ngridres++];
        g->quantity = GM_QTY_SPCFORCE;
        g->npoint = 1;
        g->point = &io->pt[s];
        g->value = io->val + (size_t)s * 6;
        io->nadded++;
    }
    return GMSS_OK;
}

/* One entry {"key":"path"} of the summary's output list (the final name:
 * the file is there when the run ends with status ok). */
static void output_listed(run_state *st, const char *key, const char *path,
                          json_t *list)
{
    run_js_set(st, run_js_add_obj(st, list), key, run_js_str(path));
}

/* The result files and the report, each onto its reserved temporary; they
 * and the CSV side outputs move onto their names in outs_commit. */
static int run_stage_files(run_state *st, const iface_out *io, json_t *list,
                           gm_err *e);

int run_stage_outputs(run_state *st, gm_err *e)
{
    int s;
    json_t *list = run_js_arr(st, st->js, "outputs");
    run_result_titles(st); /* issue 19: the job's title in every result file */
    iface_out io; /* issue 16: the interface force bounds, OP2 and punch */
    memset(&io, 0, sizeof io);
    s = st->c->op2 || st->c->punch ? iface_results(st, &io, e) : GMSS_OK;
    if (!s)
        s = run_stage_files(st, &io, list, e);
    iface_results_free(&io);
    return s;
}

/* The result files and the report (run_stage_outputs); io: the result sets
 * with the interface force bounds for OP2 and punch. */
static int run_stage_files(run_state *st, const iface_out *io, json_t *list,
                           gm_err *e)
{
    char path[2 * GM_ERR_MSG_MAX], final[2 * GM_ERR_MSG_MAX];
    int s = GMSS_OK;
    if (st->c->op2) {
        gm_op2_write_opts o;
        op2_write_opts_default(&o);
        o.force = 1; /* onto the reserved temporary */
        o.log = *st->log;
        s = run_out_path(st, ".op2", final, sizeof final, e);
        if (!s)
            s = run_out_reserve(st, final, path, sizeof path, e);
        if (!s)
            s = op2_write_results(path, &io->res, &o, e);
        if (s)
            return gm_err_prefix(e, "OP2 output %s: ", final);
        output_listed(st, "op2", final, list);
    }
    if (st->c->hdf5) {
        s = run_out_path(st, ".h5", final, sizeof final, e);
        if (!s)
            s = run_out_reserve(st, final, path, sizeof path, e);
        if (!s)
            s = write_h5(st, path, e);
        if (s)
            return gm_err_prefix(e, "HDF5 output %s: ", final);
        output_listed(st, "hdf5", final, list);
    }
    if (st->c->punch) {
        s = run_out_path(st, ".pch", final, sizeof final, e);
        if (!s)
            s = run_out_reserve(st, final, path, sizeof path, e);
        gm_punch_write_opts po;
        punch_write_opts_default(&po);
        po.log = *st->log; /* issue 19: blocks left out are warned about */
        if (!s)
            s = punch_write_results(&io->res, path, &po, e);
        if (s)
            return gm_err_prefix(e, "punch output %s: ", final);
        output_listed(st, "punch", final, list);
    }
    if (st->c->html) {
        s = run_out_path(st, ".html", final, sizeof final, e);
        if (!s)
            s = run_out_reserve(st, final, path, sizeof path, e);
        if (!s)
            s = run_write_report(st, path, e);
        if (s)
            return gm_err_prefix(e, "HTML report %s: ", final);
        output_listed(st, "html", final, list);
    }
    return GMSS_OK;
}
