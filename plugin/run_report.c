/* run_report.c — the HTML report's content: units, result titles, CSV
 * tables, provenance, write_report.  Split from run.c: the run's state and
 * the functions these files share are in run_priv.h. */
#include "run_priv.h"

/* Report plots (issue 19): the SRS curves leave out what lies more than
 * REPORT_SRS_DECADES below their largest value (the old plot spanned 14
 * decades, all but 2 of them noise); the Q_sl heat maps' colours span
 * REPORT_QSL_DECADES below each case's largest pair bound; the interface
 * SRS stops at REPORT_SRS_MIN_SPC samples per cycle (the run warns about
 * sampling below 10). */
#define REPORT_SRS_DECADES 4
#define REPORT_SRS_FLOOR 1e-4
#define REPORT_QSL_DECADES 3.0
#define REPORT_SRS_MIN_SPC 10.0

/* ---- report (issue 19): units, result titles, CSV tables, provenance ---- */

/* The unit label of dimension d from [job] units, or "model units" when
 * the job does not state them (a label only: never a conversion). */
const char *run_ulab(const run_state *st, job_dim d)
{
    const char *u = job_unit(st->c->units, d);
    return u ? u : "model units";
}

/* Modal coordinates of unit-generalised-mass modes: q in mass^(1/2)
 * length, so Qdd in mass^(1/2) length / s^2 (method section 0). */
void run_modal_unit(const run_state *st, job_dim d, char *buf, size_t cap)
{
    const char *m = job_unit(st->c->units, JOB_DIM_MASS);
    if (!m)
        snprintf(buf, cap, "model units");
    else
        snprintf(buf, cap, "(%s)^(1/2) %s", m, job_unit(st->c->units, d));
}

/* "text (unit)" */
static void with_unit(char *buf, size_t cap, const char *text,
                      const char *unit)
{
    snprintf(buf, cap, "%s (%s)", text, unit);
}

/* TITLE of every result set: the job's title (core/bound.c writes "GMSS
 * BOUND <event>"); that event name moves to the front of the SUBTITLE,
 * e.g. "BOUND LIFTOFF: PAPER / LV RSS / SC RSS / TUNING GLOBAL 0.9000".
 * The LABEL stays whole (the punch writer keeps what its 61 columns hold
 * and writes the rest on comment lines). */
void run_result_titles(run_state *st)
{
    for (int k = 0; k < st->res.nset; k++) {
        gm_resultset *rs = &st->res.set[k];
        char ev[sizeof rs->title], sub[sizeof rs->subtitle];
        const char *t = rs->title;
        if (strncmp(t, "GMSS ", 5) == 0)
            t += 5;
        snprintf(ev, sizeof ev, "%s", t);
        snprintf(sub, sizeof sub, "%s", rs->subtitle);
        /* issue 17: the unit system at the end of every result set's
           SUBTITLE (OP2, punch and HDF5 carry it; the LABEL is full) */
        snprintf(rs->subtitle, sizeof rs->subtitle, "%s: %s / UNITS %s", ev,
                 sub, st->c->units == JOB_UNITS_UNSTATED
                          ? "NOT STATED" : job_units_name(st->c->units));
        snprintf(rs->title, sizeof rs->title, "%s", st->c->title);
    }
}

/* One report table also as CSV beside the report, "<basename>_<tag>.csv"
 * (RFC 4180 quoting), reserved and committed with the run's outputs;
 * *rel gets its file name for the report's link. */
static int table_csv(run_state *st, const char *tag, size_t ncol,
                     const char *const head[], size_t nrow,
                     report_cell_fn fn, void *user, char *rel, size_t relcap,
                     gm_err *e)
{
    char suffix[96], final[2 * GM_ERR_MSG_MAX], tmp[2 * GM_ERR_MSG_MAX];
    snprintf(suffix, sizeof suffix, "_%s.csv", tag);
    int s = run_out_path(st, suffix, final, sizeof final, e);
    if (!s)
        s = run_out_reserve(st, final, tmp, sizeof tmp, e);
    if (s)
        return s;
    const char *b = strrchr(final, '/');
    snprintf(rel, relcap, "%s", b ? b + 1 : final);
    gm_textout w;
    s = gm_textout_open(&w, tmp, e);
    if (s)
        return s;
    char buf[256];
    for (size_t i = 0; i <= nrow; i++)
        for (size_t j = 0; j < ncol; j++) {
            const char *v = buf;
            if (i == 0)
                v = head[j];
            else {
                buf[0] = '\0';
                int rc = fn(user, i - 1, j, buf, sizeof buf);
                if (rc != 0 && rc != REPORT_CELL_BAD) {
                    gm_textout_abort(&w);
                    return gm_err_set(e, GMSS_E_ARG, "%s: cell %zu, %zu",
                                      final, i - 1, j);
                }
            }
            fputc('"', w.fp);
            for (const char *p = v; *p; p++) {
                if (*p == '"')
                    fputc('"', w.fp);
                fputc(*p, w.fp);
            }
            fputs(j + 1 < ncol ? "\"," : "\"\n", w.fp);
        }
    return gm_textout_commit(&w, e);
}

/* A report table and its CSV, linked under it. */
int run_table_and_csv(gm_report *r, run_state *st, const char *tag,
                      const char *caption, size_t ncol,
                      const char *const head[], size_t nrow,
                      report_cell_fn fn, void *user, gm_err *e)
{
    int s = report_table_fn(r, caption, ncol, head, nrow, fn, user, e);
    char rel[512];
    if (!s)
        s = table_csv(st, tag, ncol, head, nrow, fn, user, rel, sizeof rel,
                      e);
    if (!s) {
        const char *txt[1] = {rel}, *href[1] = {rel};
        s = report_links(r, "This table as CSV:", 1, txt, href, e);
    }
    return s;
}

/* cells of the provenance table */
typedef struct prov_rows {
    int n;
    char what[64][48];
    char path[64][256];
    char size[64][24];
    char sha[64][72];
} prov_rows;

static int prov_cell(void *user, size_t row, size_t col, char *buf,
                     size_t cap)
{
    const prov_rows *p = user;
    snprintf(buf, cap, "%s", col == 0 ? p->what[row] : col == 1
                                                         ? p->path[row]
                             : col == 2 ? p->size[row] : p->sha[row]);
    return 0;
}

static void prov_add(prov_rows *p, const char *what, const char *path)
{
    if (!path || p->n >= 64)
        return;
    int k = p->n++;
    snprintf(p->what[k], sizeof p->what[k], "%s", what);
    snprintf(p->path[k], sizeof p->path[k], "%s", path);
    long long n = 0;
    gm_err e;
    gm_err_clear(&e);
    if (report_sha256_file(path, p->sha[k], &n, &e) == GMSS_OK)
        snprintf(p->size[k], sizeof p->size[k], "%lld", n);
    else {
        snprintf(p->size[k], sizeof p->size[k], "-");
        snprintf(p->sha[k], sizeof p->sha[k], "not read: %.50s", e.msg);
    }
}

/* Provenance: gmss version, run date (UTC), host, the job file and every
 * input with its path, size and SHA-256 (so a signed-off page names
 * exactly the files behind its numbers). */
static int report_provenance(gm_report *r, const run_state *st, gm_err *e)
{
    const gm_job *c = st->c;
    char host[256] = "unknown", date[64] = "unknown", para[1024];
    if (gethostname(host, sizeof host) != 0)
        snprintf(host, sizeof host, "unknown");
    host[sizeof host - 1] = '\0';
    time_t now = time(NULL);
    struct tm tmv;
    if (gmtime_r(&now, &tmv))
        strftime(date, sizeof date, "%Y-%m-%d %H:%M:%S UTC", &tmv);
    snprintf(para, sizeof para, "Written by %s on %s, host %s. Units: %s "
             "([job] units; a label, never converted: method section 0).",
             GMSS_VERSION_STRING_RUN, date, host,
             job_units_name(c->units));
    int s = report_paragraph(r, para, e);
    prov_rows *p = calloc(1, sizeof *p);
    if (!p)
        return s ? s : gm_err_set(e, GMSS_E_NOMEM, "out of memory");
    prov_add(p, "job file", c->source);
    prov_add(p, "composite_modes", c->composite_modes);
    prov_add(p, "composite_table", c->composite_table);
    prov_add(p, "dummy_modes", c->dummy_modes);
    prov_add(p, "dummy_rigid_mass", c->dummy_rigid_mass);
    prov_add(p, "spacecraft_modes", c->spacecraft_modes);
    prov_add(p, "spacecraft_table", c->spacecraft_table);
    prov_add(p, "spacecraft_cb_k", c->spacecraft_cb_k);
    prov_add(p, "spacecraft_cb_m", c->spacecraft_cb_m);
    prov_add(p, "spacecraft_otm_disp", c->spacecraft_otm_disp);
    prov_add(p, "spacecraft_otm_force", c->spacecraft_otm_force);
    prov_add(p, "spacecraft_rigid_mass", c->spacecraft_rigid_mass);
    prov_add(p, "spacecraft_k", c->spacecraft_k);
    prov_add(p, "spacecraft_m", c->spacecraft_m);
    prov_add(p, "spacecraft_ltm", c->spacecraft_ltm);
    prov_add(p, "m0", c->m0_path);
    prov_add(p, "lv_damping", c->lv_damping_table);
    prov_add(p, "weights", c->weights_table);
    prov_add(p, "weights_sc", c->weights_sc_table);
    for (size_t ev = 0; ev < c->n_events; ev++) {
        char w[48];
        snprintf(w, sizeof w, "[event %.20s] qddot", c->events[ev].name);
        prov_add(p, w, c->events[ev].qddot);
        snprintf(w, sizeof w, "[event %.20s] q", c->events[ev].name);
        prov_add(p, w, c->events[ev].q);
        snprintf(w, sizeof w, "[event %.20s] qdot", c->events[ev].name);
        prov_add(p, w, c->events[ev].qdot);
        snprintf(w, sizeof w, "[event %.20s] initial_state",
                 c->events[ev].name);
        prov_add(p, w, c->events[ev].initial_state_path);
    }
    static const char *const head[4] = {"input", "path", "size (bytes)",
                                        "SHA-256"};
    if (!s)
        s = report_table_fn(r, "Inputs of the run", 4, head, (size_t)p->n,
                            prov_cell, p, e);
    free(p);
    return s;
}

/* cells of the "largest bounds" table: the largest Q_s per case */
typedef struct case_rows {
    const run_state *st;
} case_rows;

static int case_cell(void *user, size_t row, size_t col, char *buf,
                     size_t cap)
{
    const run_state *st = ((const case_rows *)user)->st;
    const gm_bound_case_diag *cd = &st->diag.cd[row];
    int S = st->S, smax = 0;
    for (int q = 1; q < S; q++)
        if (cd->Q_s[q] > cd->Q_s[smax])
            smax = q;
    switch (col) {
    case 0:
        snprintf(buf, cap, "%s", bound_form_name(cd->cs.form));
        break;
    case 1:
        snprintf(buf, cap, "%s", bound_comb_name(cd->cs.lv_rule));
        break;
    case 2:
        snprintf(buf, cap, "%s", bound_comb_name(cd->cs.sc_rule));
        break;
    case 3:
        snprintf(buf, cap, "%s %.4g", bound_tune_name(cd->cs.tune),
                 cd->alpha);
        break;
    case 4:
        snprintf(buf, cap, "%d (%.4g Hz)", smax + 1,
                 st->omega_s[smax] / TWO_PI);
        break;
    case 5:
        snprintf(buf, cap, "%.5g", cd->Q_s[smax]);
        break;
    default:
        run_dominant_lv_text(st, cd, smax, "LV mode ", buf, cap);
    }
    return 0;
}

int run_write_report(run_state *st, const char *path, gm_err *e)
{
    gm_report *r;
    /* force: path is the run's reserved temporary (out_reserve) */
    int s = report_open(path, st->c->title, 1, &r, e);
    if (s)
        return s;
    const gm_bound_diag *d = &st->diag;
    char buf[1024];
    size_t need = job_print_effective(st->c, NULL, 0);
    char *jobtxt = malloc(need + 1);
    if (!jobtxt) {
        report_discard(r);
        return gm_err_set(e, GMSS_E_NOMEM, "out of memory");
    }
    job_print_effective(st->c, jobtxt, need + 1);
    for (int w = 0; w < st->nwarn && !s; w++)
        s = report_warning(r, st->warn[w], e);
    if (!s)
        s = report_section(r, "Inputs and options", e);
    if (!s) {
        /* the effective job, one table row per line (keeps its layout) */
        size_t nl = 1;
        for (const char *q = jobtxt; *q; q++)
            nl += *q == '\n';
        const char **rows = gm_calloc_array(nl, sizeof *rows);
        if (!rows)
            s = gm_err_set(e, GMSS_E_NOMEM, "out of memory");
        size_t k = 0;
        for (char *q = jobtxt; rows && q && *q && k < nl;) {
            char *nlp = strchr(q, '\n');
            if (nlp)
                *nlp = '\0';
            if (*q)
                rows[k++] = q;
            q = nlp ? nlp + 1 : NULL;
        }
        static const char *const head[1] = {
            "effective job file (defaults marked)"};
        if (!s)
            s = report_table(r, NULL, 1, head, k, rows, e);
        free(rows);
    }
    free(jobtxt);
    if (!s)
        s = report_provenance(r, st, e);

    /* recovery */
    if (!s)
        s = report_section(r, "Appendix C recovery", e);
    if (!s) {
        int ncls[4] = {0, 0, 0, 0};
        for (int q = 0; q < st->rec.nroot; q++)
            if (st->rec.root[q].cls >= 0 && st->rec.root[q].cls < 4)
                ncls[st->rec.root[q].cls]++;
        snprintf(buf, sizeof buf,
                 "%d composite modes and %d dummy modes give %d roots: %d LV "
                 "modes loaded by M0 = %s, %d complex spurious, %d null-mass "
                 "spurious, %d paired spurious. Orthogonality: max |V'MV - I| "
                 "= %.2e, max off-diagonal |V'KV| = %.2e.",
                 st->C, st->Sd, st->rec.nroot, st->rec.L,
                 job_m0_name(st->c->m0), ncls[1], ncls[2], ncls[3],
                 st->rec.ortho_mass, st->rec.ortho_stiff);
        s = report_paragraph(r, buf, e);
    }
    if (!s && st->start_len > 0) { /* issue 15: the initial state used */
        char ib[2200];
        snprintf(ib, sizeof ib, "Initial state of the events: %s. From a "
                 "quasi-static state the bounds are the exact static "
                 "response under the initial loads plus the bound of the "
                 "change from it (doc/bounds.md), and the verification "
                 "transient starts in the coupled static equilibrium.",
                 st->start_text);
        s = report_paragraph(r, ib, e);
    }
    if (!s) {
        static const char *const head[6] = {"root", "frequency Hz", "g",
                                            "class", "reason",
                                            "nearest dummy Hz"};
        int n = st->rec.nroot;
        char **cells = gm_calloc_array((size_t)n * 6, sizeof(char *));
        char *store = gm_calloc_array((size_t)n * 6, 64);
        if (!cells || !store)
            s = gm_err_set(e, GMSS_E_NOMEM, "out of memory");
        for (int q = 0; !s && q < n; q++) {
            const gm_root *rt = &st->rec.root[q];
            char *c0 = store + (size_t)q * 6 * 64;
            snprintf(c0, 64, "%d", q + 1);
            snprintf(c0 + 64, 64, "%.6g%s", rt->freq_hz,
                     rt->lambda_im != 0 ? " (complex)" : "");
            snprintf(c0 + 128, 64, "%.3g", rt->g);
            snprintf(c0 + 192, 64, "%s", recover_class_name(rt->cls));
            snprintf(c0 + 256, 64, "%s", rt->reason);
            snprintf(c0 + 320, 64, "%.6g", rt->nearest_d_hz);
            for (int j = 0; j < 6; j++)
                cells[(size_t)q * 6 + j] = c0 + j * 64;
        }
        if (!s)
            s = report_table(r, "Root classification", 6, head, (size_t)n,
                             (const char *const *)cells, e);
        free(cells);
        free(store);
    }

    /* spacecraft masses */
    if (!s)
        s = report_section(r, "New spacecraft: mass and effective mass", e);
    if (!s) {
        char mh[96];
        snprintf(mh, sizeof mh, "M_ii (%s; %s for R1..R3)",
                 run_ulab(st, JOB_DIM_MASS), run_ulab(st, JOB_DIM_INERTIA));
        const char *const head[3] = {"direction", mh,
                                     "effective mass, all modes %"};
        /* issue 17: one row per stored interface DOF (T1..R3 with one
           grid, the n_i DOFs of a multi-point interface) */
        int n6 = st->n6;
        char store[RUN_MAX_NI][3][48];
        const char *cells[3 * RUN_MAX_NI];
        /* eff_frac is per interface component a (ni of them), T1..R3 =
           st->icomp[a]: the components not in the interface have none */
        for (int i = 0; i < n6; i++) {
            int a = -1;
            for (int q = 0; q < d->ni; q++)
                if (st->icomp[q] == i)
                    a = q;
            char dn[32];
            snprintf(store[i][0], 48, "%s",
                     st->ngrid > 1 ? run_dof_name(st, i, dn, sizeof dn)
                                   : run_comp_names[i]);
            snprintf(store[i][1], 48, "%.6g", st->M_ii[i + n6 * i]);
            if (a >= 0)
                snprintf(store[i][2], 48, "%.2f", 100 * d->eff_frac[a]);
            else
                snprintf(store[i][2], 48, "not in the interface");
            for (int j = 0; j < 3; j++)
                cells[i * 3 + j] = store[i][j];
        }
        s = report_table(r, "Rigid mass about the interface and the sum of "
                            "the modal effective masses",
                         3, head, n6, cells, e);
    }
    if (!s) {
        if (d->M_RR_src)
            snprintf(buf, sizeof buf,
                     "Mass ratio ||M_ii||_F / ||M_RR||_F = %.4g (method §10, "
                     "assumption [R-10]; warning above %.2g), M_RR the "
                     "launch vehicle's own rigid mass about the interface "
                     "from its %d rigid-body modes%s.",
                     d->mass_ratio, GM_BOUND_MASS_RATIO_WARN, d->nrigid,
                     d->mass_ratio > GM_BOUND_MASS_RATIO_WARN
                         ? ": ABOVE the limit, the bounds' small-mass "
                           "assumption is strained"
                         : "");
        else
            snprintf(buf, sizeof buf,
                     "Mass ratio (method §10): not computed, the %d "
                     "rigid-body LV modes do not move every interface "
                     "component.", d->nrigid);
        s = report_paragraph(r, buf, e);
    }

    /* v0 spectra of the first elastic LV modes */
    if (!s)
        s = report_section(r, "Shock spectra of the recovered modal "
                              "accelerations and v0",
                           e);
    /* v0 spectra of the governing LV modes (issue 19): the dominant LV
       modes of each case's largest spacecraft bound (method section 10,
       share of Q_s^2), largest share first, then the modes with the
       largest pair bounds; each over [Omega_l/2, 2 Omega_l] */
    if (!s) {
        enum { NPLOT = 6, NF = 120 };
        report_series ser[NPLOT + 1];
        report_marker mk[NPLOT];
        char names[NPLOT][64], mlab[NPLOT][48];
        int pick[NPLOT];
        double pshare[NPLOT];
        int npick = 0, L = st->rec.L;
        for (int k = 0; k < d->ncase; k++) {
            const gm_bound_case_diag *cd = &d->cd[k];
            int smax = 0;
            for (int q = 1; q < st->S; q++)
                if (cd->Q_s[q] > cd->Q_s[smax])
                    smax = q;
            for (int j = 0; cd->dom_l && j < GM_BOUND_NDOM; j++) {
                int l = cd->dom_l[smax * GM_BOUND_NDOM + j];
                double f = cd->dom_frac[smax * GM_BOUND_NDOM + j];
                if (l < 0 || l >= L || d->is_rigid[l])
                    continue;
                int have = -1;
                for (int q = 0; q < npick; q++)
                    if (pick[q] == l)
                        have = q;
                if (have >= 0) {
                    pshare[have] = fmax(pshare[have], f);
                    continue;
                }
                if (npick < NPLOT) {
                    pick[npick] = l;
                    pshare[npick++] = f;
                }
            }
        }
        /* then by the largest Q_sl over the cases and s */
        while (npick < NPLOT && d->ncase > 0) {
            int best = -1;
            double bq = 0;
            for (int l = 0; l < L; l++) {
                int have = d->is_rigid[l];
                for (int q = 0; q < npick && !have; q++)
                    have = pick[q] == l;
                if (have)
                    continue;
                double m = 0;
                for (int k = 0; k < d->ncase; k++)
                    for (int q = 0; q < st->S; q++)
                        m = fmax(m, d->cd[k].Q_sl[q + (size_t)st->S * l]);
                if (m > bq) {
                    bq = m;
                    best = l;
                }
            }
            if (best < 0)
                break;
            pick[npick] = best;
            pshare[npick++] = 0;
        }
        /* largest share first */
        for (int a = 1; a < npick; a++)
            for (int b2 = a; b2 > 0 && pshare[b2] > pshare[b2 - 1]; b2--) {
                int tl = pick[b2];
                double tf = pshare[b2];
                pick[b2] = pick[b2 - 1];
                pshare[b2] = pshare[b2 - 1];
                pick[b2 - 1] = tl;
                pshare[b2 - 1] = tf;
            }
        double *fx = gm_calloc_array((size_t)NPLOT * NF, sizeof(double));
        double *ay = gm_calloc_array((size_t)NPLOT * NF, sizeof(double));
        int np = 0;
        double xi = d->xi_v0 > 0 ? d->xi_v0 : 0.01;
        double ymax = 0;
        for (int q = 0; !s && fx && ay && q < npick; q++) {
            int l = pick[q];
            double f0 = st->rec.Omega[l] / TWO_PI;
            double *f = fx + (size_t)np * NF, *a = ay + (size_t)np * NF;
            s = gm_srs_logspace(f0 / 2, 2 * f0, NF, f, e);
            int32_t nunder = 0;
            if (s)
                break;
            /* the history of mode l is strided in Qdd: copy it */
            double *h = gm_calloc_array((size_t)st->nt, sizeof(double));
            if (!h) {
                s = gm_err_set(e, GMSS_E_NOMEM, "out of memory");
                break;
            }
            for (int k = 0; k < st->nt; k++)
                h[k] = st->Qdd[l + (size_t)st->rec.L * k];
            /* the padding of the run's v0 spectra ([srs] pad_periods), so
               the A^P markers sit on their curves */
            int64_t npad = bound_pad_samples(st->c->srs_pad_periods, f0 / 2,
                                             st->dt);
            s = npad < 0 ? gm_err_set(e, (int)npad, "report: v0 spectrum "
                                      "padding for %.6g Hz", f0 / 2)
                         : gm_srs(h, st->nt, st->dt, npad, f, NF, xi,
                                  GM_SRS_PSEUDO, NULL, a, NULL, NULL,
                                  &nunder, e);
            free(h);
            if (s)
                break;
            for (int k = 0; k < NF; k++)
                ymax = fmax(ymax, a[k]);
            ymax = fmax(ymax, d->A_peak[l]);
            if (pshare[q] > 0)
                snprintf(names[np], sizeof names[np], "LV %d, %.3g Hz, "
                         "%.0f %%", l + 1, f0, 100 * pshare[q]);
            else
                snprintf(names[np], sizeof names[np], "LV mode %d (%.3g Hz)",
                         l + 1, f0);
            snprintf(mlab[np], sizeof mlab[np], "A^P mode %d", l + 1);
            ser[np] = (report_series){names[np], NF, f, a};
            mk[np] = (report_marker){d->f_peak_hz[l], d->A_peak[l], mlab[np]};
            np++;
        }
        if (!fx || !ay)
            s = gm_err_set(e, GMSS_E_NOMEM, "out of memory");
        /* a sane range: the spectra's parts more than REPORT_SRS_DECADES
           below the largest value are left out of the plot */
        for (int q = 0; !s && q < np; q++)
            for (int k = 0; k < NF; k++)
                if (ay[(size_t)q * NF + k] < ymax * REPORT_SRS_FLOOR)
                    ay[(size_t)q * NF + k] = NAN;
        char ttl[160], yl[96], mu[64];
        run_modal_unit(st, JOB_DIM_ACCELERATION, mu, sizeof mu);
        snprintf(ttl, sizeof ttl, "Pseudo-acceleration SRS of Qdd_l over "
                 "[Omega_l/2, 2 Omega_l], damping %.3g (Q = %.3g)", xi,
                 1 / (2 * xi));
        with_unit(yl, sizeof yl, "pseudo-acceleration", mu);
        if (!s && np > 0) {
            report_plot p = {ttl, "frequency (Hz)", yl, 1, 1, (size_t)np,
                             ser, (size_t)np, mk,
                             "peaks used for v0 [R-29]"};
            s = report_lineplot(r, &p, e);
        }
        if (!s) {
            snprintf(buf, sizeof buf, "The %d LV modes that govern the "
                     "bounds: the dominant LV modes (the legend's %% is the "
                     "share of a largest Q_s^2, method section 10) of each "
                     "case's largest spacecraft bound Q_s, then the modes with the largest pair bounds "
                     "Q_sl. Damping %.3g, Q = 1/(2 damping) = %.3g. Values "
                     "more than %d decades below the largest are not "
                     "drawn.", np, xi, 1 / (2 * xi), REPORT_SRS_DECADES);
            s = report_paragraph(r, buf, e);
        }
        /* the interface acceleration sum_l Psi_il Qdd_l(t) and its SRS
           per interface component, over the recovered modes' band */
        double flo = INFINITY, fhi = 0;
        for (int l = 0; l < L; l++)
            if (!d->is_rigid[l]) {
                flo = fmin(flo, st->rec.Omega[l] / TWO_PI / 2);
                fhi = fmax(fhi, 2 * st->rec.Omega[l] / TWO_PI);
            }
        fhi = fmin(fhi, 1 / (REPORT_SRS_MIN_SPC * st->dt));
        double *ia = NULL, *iy = NULL, *ifx = NULL;
        report_series iser[RUN_MAX_NI];
        char inames[RUN_MAX_NI][32];
        int ni = 0;
        if (!s && isfinite(flo) && fhi > flo && st->nt > 1) {
            ia = gm_calloc_array((size_t)st->nt, sizeof(double));
            iy = gm_calloc_array((size_t)RUN_MAX_NI * NF, sizeof(double));
            ifx = gm_calloc_array((size_t)NF, sizeof(double));
            if (!ia || !iy || !ifx)
                s = gm_err_set(e, GMSS_E_NOMEM, "out of memory");
            if (!s)
                s = gm_srs_logspace(flo, fhi, NF, ifx, e);
            int64_t npad = s ? 0 : bound_pad_samples(st->c->srs_pad_periods,
                                                     flo, st->dt);
            if (!s && npad < 0)
                s = gm_err_set(e, (int)npad, "report: interface SRS padding "
                               "for %.6g Hz", flo);
            for (int a = 0; !s && a < d->ni; a++) {
                int i = st->icomp[a];
                for (int k = 0; k < st->nt; k++) {
                    double acc = 0;
                    for (int l = 0; l < L; l++)
                        acc += st->rec.Psi[i + (size_t)st->n6 * l] *
                               st->Qdd[l + (size_t)L * k];
                    ia[k] = acc;
                }
                int32_t nunder = 0;
                s = gm_srs(ia, st->nt, st->dt, npad, ifx, NF, xi,
                           GM_SRS_PSEUDO, NULL, iy + (size_t)ni * NF, NULL,
                           NULL, &nunder, e);
                if (s)
                    break;
                char dn[32];
                snprintf(inames[ni], sizeof inames[ni], "%s",
                         run_dof_name(st, a, dn, sizeof dn));
                iser[ni] = (report_series){inames[ni], NF, ifx,
                                           iy + (size_t)ni * NF};
                ni++;
            }
            double imax = 0;
            for (int k = 0; k < ni * NF; k++)
                imax = fmax(imax, iy[k]);
            for (int k = 0; k < ni * NF; k++)
                if (iy[k] < imax * REPORT_SRS_FLOOR)
                    iy[k] = NAN;
            if (!s && ni > 0) {
                char it[160], iyl[96];
                snprintf(it, sizeof it, "Pseudo-acceleration SRS of the "
                         "interface acceleration sum_l Psi_il Qdd_l(t), "
                         "damping %.3g (Q = %.3g)", xi, 1 / (2 * xi));
                snprintf(iyl, sizeof iyl, "pseudo-acceleration (%s; %s for "
                         "R1..R3)", run_ulab(st, JOB_DIM_ACCELERATION),
                         st->c->units == JOB_UNITS_UNSTATED ? "model units"
                                                             : "rad/s^2");
                report_plot p = {it, "frequency (Hz)", iyl, 1, 1,
                                 (size_t)ni, iser, 0, NULL, NULL};
                s = report_lineplot(r, &p, e);
            }
        }
        free(ia);
        free(iy);
        free(ifx);
        free(fx);
        free(ay);
    }

    /* Q_sl heat map and the largest bounds */
    if (!s && d->ncase > 0) {
        s = report_section(r, "Pair bounds and the bounds per case", e);
        /* the largest bound per case, then per case its Q_sl heat map
           and its tuning curve (issue 19) */
        if (!s) {
            char qh[96];
            char mq[64];
            run_modal_unit(st, JOB_DIM_LENGTH, mq, sizeof mq);
            snprintf(qh, sizeof qh, "Q_s (%s)", mq);
            const char *const head[7] = {
                "form", "LV rule", "SC rule", "tuning, alpha",
                "largest Q_s: mode", qh, "dominant pair"};
            case_rows cr = {st};
            s = run_table_and_csv(r, st, "largest_modal_bounds",
                                  "Largest modal bound per case", 7, head,
                                  (size_t)d->ncase, case_cell, &cr, e);
        }
        /* columns: the LV terms of the bound (the rigid-body subspace and
           each degenerate cluster one term, in the column term_col gives;
           the columns it lumps hold 0 and are left out) */
        int S = st->S, L = st->rec.L, T = 0;
        char **rl = gm_calloc_array((size_t)S, sizeof(char *));
        char **cl = gm_calloc_array((size_t)L, sizeof(char *));
        char *lstore = gm_calloc_array((size_t)(S + L), 64);
        double *v = gm_calloc_array((size_t)S * L, sizeof(double));
        int *tcol = gm_calloc_array((size_t)L, sizeof *tcol);
        if (!s && (!rl || !cl || !lstore || !v || !tcol))
            s = gm_err_set(e, GMSS_E_NOMEM, "out of memory");
        for (int q = 0; !s && q < S; q++) {
            rl[q] = lstore + (size_t)q * 64;
            snprintf(rl[q], 64, "%.3g Hz", st->omega_s[q] / TWO_PI);
        }
        for (int l = 0; !s && l < L; l++)
            if (d->term_col[l] == l) {
                cl[T] = lstore + (size_t)(S + T) * 64;
                run_lv_term_name(st, l, "LV ", cl[T], 64);
                tcol[T++] = l;
            }
        for (int k = 0; !s && k < d->ncase; k++) {
            const gm_bound_case_diag *cd = &d->cd[k];
            char cname[160];
            snprintf(cname, sizeof cname, "case %d: %s / LV %s / SC %s / "
                     "tuning %s alpha %.4g", k + 1,
                     bound_form_name(cd->cs.form),
                     bound_comb_name(cd->cs.lv_rule),
                     bound_comb_name(cd->cs.sc_rule),
                     bound_tune_name(cd->cs.tune), cd->alpha);
            /* repeated form / LV rule: the same Q_sl, one map each */
            int same = -1;
            for (int q = 0; q < k && same < 0; q++)
                if (d->cd[q].cs.form == cd->cs.form &&
                    d->cd[q].cs.lv_rule == cd->cs.lv_rule &&
                    d->cd[q].alpha == cd->alpha &&
                    memcmp(d->cd[q].Q_sl, cd->Q_sl,
                           (size_t)S * L * sizeof(double)) == 0)
                    same = q;
            if (same >= 0) {
                snprintf(buf, sizeof buf, "Q_sl of %s: the same as case %d "
                         "(same form, LV rule and alpha).", cname, same + 1);
                s = report_paragraph(r, buf, e);
            } else {
                snprintf(buf, sizeof buf, "Q_sl, %s (spacecraft modes as "
                         "rows, LV terms as columns: the rigid-body subspace "
                         "and each degenerate cluster one term)", cname);
                /* row-major S x T from the column-major diag matrix */
                for (int q = 0; q < S; q++)
                    for (int j = 0; j < T; j++)
                        v[(size_t)q * T + j] =
                            cd->Q_sl[q + (size_t)S * tcol[j]];
                s = report_heatmap_clip(r, buf, (size_t)S, (size_t)T,
                                        (const char *const *)rl,
                                        (const char *const *)cl, v, 1,
                                        REPORT_QSL_DECADES,
                                        "spacecraft mode s (Hz)",
                                        "LV term l (Hz)", e);
            }
            if (!s && cd->ncurve > 1) {
                /* the tuning curve, its design alpha marked */
                report_series ser = {"Qbar(alpha)", (size_t)cd->ncurve,
                                     cd->curve_alpha, cd->curve_qbar};
                int kb = 0;
                for (int q = 1; q < cd->ncurve; q++)
                    if (fabs(cd->curve_alpha[q] - cd->alpha) <
                        fabs(cd->curve_alpha[kb] - cd->alpha))
                        kb = q;
                char ml[64], pt[200];
                snprintf(ml, sizeof ml, "design alpha %.4g", cd->alpha);
                report_marker mk = {cd->alpha, cd->curve_qbar[kb], ml};
                snprintf(pt, sizeof pt, "Global tuning curve, %s", cname);
                report_plot p = {pt, "alpha (1)",
                                 "Qbar = sqrt(sum Q_sl^2) (1)", 0, 0, 1,
                                 &ser, 1, &mk, "governing alpha"};
                s = report_lineplot(r, &p, e);
                /* on the edge of the range: the optimum may lie outside */
                double a0 = cd->curve_alpha[0];
                double a1 = cd->curve_alpha[cd->ncurve - 1];
                double step = fabs(cd->curve_alpha[1] - cd->curve_alpha[0]);
                if (!s && (fabs(cd->alpha - a0) <= 0.5 * step ||
                           fabs(cd->alpha - a1) <= 0.5 * step)) {
                    snprintf(buf, sizeof buf, "%s: the governing alpha %.4g "
                             "is on the edge of the tuning range [%.4g, "
                             "%.4g]: the worst tuning may lie outside it "
                             "(widen [bounds] alpha_min / alpha_max)",
                             cname, cd->alpha, fmin(a0, a1), fmax(a0, a1));
                    s = report_warning(r, buf, e);
                }
            }
        }
        free(rl);
        free(cl);
        free(lstore);
        free(v);
        free(tcol);
    }
    if (!s && d->ncase > 0)
        s = run_report_top_responses(r, st, e);
    if (!s) /* issue 16 */
        s = run_report_interface(r, st, e);
    /* issue 6: conservatism of every bounded quantity (gmss verify) */
    if (!s && st->nvs > 0)
        s = run_report_conservatism(r, st, e);
    if (s) {
        report_discard(r);
        return s;
    }
    return report_close(r, e);
}
