/* stages.c — the analysis as stages in the ABI (gmss.h, issue 18 item 1):
 * objects built from a host's arrays or from a job's deliveries, and the
 * stages recover, accelerations, srs and bound on them.  Glue only: every
 * stage fills a run_state (plugin/run_priv.h) from its objects and calls
 * the very functions gmss_run_job's runner calls (run_pack_interface,
 * run_stage_recover, run_event_initial_state, run_stage_accel, run_srs_v0,
 * run_make_cases, run_load_weights, run_stage_bound), so both give the same
 * numbers.  doc/stages.md describes the objects and the rules. */
#include "run_priv.h"
#include "stages.h"
#include "cbread.h"

#include <ctype.h>
#include <stdatomic.h>

/* ---- reference counts ------------------------------------------------------
 * Every object starts with one reference (the caller's); a result holds one
 * on each object it was computed from, so the caller may destroy objects in
 * any order. */
typedef struct stg_ref {
    atomic_int n;
} stg_ref;

static void ref_init(stg_ref *r) { atomic_init(&r->n, 1); }
static void ref_take(const stg_ref *r)
{
    atomic_fetch_add((atomic_int *)&r->n, 1);
}
/* 1 when the last reference went */
static int ref_drop(stg_ref *r) { return atomic_fetch_sub(&r->n, 1) == 1; }

/* ---- objects ---------------------------------------------------------------- */

struct gmss_options {
    char *text; /* every key set, "section.key = value" a line */
};

struct gmss_lvmodes {
    stg_ref ref;
    int C, Sd;
    double *omega_c, *xi_c, *phi_ic; /* phi_ic 6 x C (run_state layout) */
    double *omega_d, *xi_d, *m_di;   /* m_di Sd x 6 column-major */
    double M_iid[36], M0[36];        /* column-major */
    int m0_kind;   /* JOB_M0_FILE: M0 held; else the m0 a job chose */
    unsigned comps;
};

struct gmss_history {
    stg_ref ref;
    int nt, C;
    double dt;
    double *qdd, *qd, *q; /* C x nt (qdd[q + C k]) */
    gm_job job;           /* from a job: owns the event's strings */
    gm_job_event ev;      /* name, initial_state, paths for messages */
};

struct gmss_spacecraft {
    stg_ref ref;
    run_state st; /* S, omega_s, xi_s, m_si (S x 6), M_ii; from a job also
                     scf / scm, phi_R_pt, ltm_i, dtm_i */
    gm_job job;   /* from a job (NULL members otherwise) */
    unsigned comps; /* 0: any (from arrays) */
    int cb;         /* a Craig-Bampton model from arrays: rows and
                       truncation data its own */
    int trunc;      /* gmss_spacecraft_set_truncation was called */
};

struct gmss_recovery {
    stg_ref ref;
    gmss_lvmodes *lv;
    gm_recovery rec; /* rec.Psi 6 x L */
    double *Psi_i;   /* ni x L */
    int ni, icomp[6];
    double M0_i[36];
    int m0;          /* the effective job_m0 */
    double rigid_threshold_hz;
};

struct gmss_accels {
    stg_ref ref;
    gmss_recovery *r;
    gmss_history *h;
    int nt, start;
    double dt;
    double *F_c, *Qdd; /* C x nt, L x nt */
};

struct gmss_spectra {
    stg_ref ref;
    gm_table tv; /* the v0 table */
};

struct gmss_bounds {
    stg_ref ref;
    gm_results res;
    gm_bound_diag diag;
    double *iface;
    int niface, ni, icomp[6];
    double *resp_Y;  /* [resp_p] the response floor's envelope of every
                        verify output row (run_bound.c), NULL without one:
                        gmss_verify flags the bounds it set */
    size_t resp_p;
    /* what gmss_verify integrates again: the inputs (references) and the
       options the bound ran with */
    gmss_accels *a;
    gmss_spacecraft *sc;
    gmss_options opts;
};

/* gmss_verify's result: the exact coupled transient's peaks (run_vpeaks)
 * and, per case of the bound, bound / exact peak */
struct gmss_verification {
    stg_ref ref;
    gmss_bounds *b;
    int S, ncase;
    double *peak_q;        /* [S] */
    double peak_acc[6];    /* interface accelerations T1..R3, 0 outside */
    size_t nrow, nmem;     /* output rows (run_vpeaks vp, vnm) */
    double *peak;          /* [nrow] */
    int32_t *kind, *id, *sub, *blk, *comp; /* [nrow] row labels */
    double *qs_ratio;      /* [ncase][S] */
    double *bound, *ratio; /* [ncase][nrow] */
    int32_t *by_resp;      /* [ncase][nrow] 1: the bound is the response
                              floor (>= 1 x the peak by construction) */
    int32_t *by_massive;   /* [ncase][S] 1: Q_s is the massive-mode floor */
};

/* ---- helpers ------------------------------------------------------------------ */

static double *dup_doubles(const double *x, size_t n)
{
    double *p = gm_calloc_array(n ? n : 1, sizeof *p);
    if (p && x && n)
        memcpy(p, x, n * sizeof *p);
    return p;
}

/* 6 x 6 row-major <-> column-major */
static void transpose6(const double *in, double *out)
{
    for (int i = 0; i < 6; i++)
        for (int j = 0; j < 6; j++)
            out[i + 6 * j] = in[6 * i + j];
}

static int all_finite(const double *x, size_t n, size_t *bad)
{
    for (size_t k = 0; k < n; k++)
        if (!isfinite(x[k])) {
            *bad = k;
            return 0;
        }
    return 1;
}

/* A caller's 6 x 6 rigid mass M (row-major, finite): symmetric and
 * positive semi-definite as a job's rigid-mass table must be
 * (run_check_rigid_mass), else GMSS_E_ARG naming fn and the array. */
static int rigid_mass_arg(const char *fn, const char *name, const double *M)
{
    double Mc[36];
    for (int i = 0; i < 6; i++)
        for (int j = 0; j < 6; j++)
            Mc[i + 6 * j] = M[6 * i + j];
    gm_err e;
    gm_err_clear(&e);
    char what[96];
    snprintf(what, sizeof what, "%s: %s", fn, name);
    if (run_check_rigid_mass(what, "the caller's array", 6, Mc, &e) == 0)
        return GMSS_OK;
    stg_fail_err(&e);
    return GMSS_E_ARG;
}

/* "123456" (the job's interface_components) -> bit c-1 per component */
static int parse_components(const char *s, unsigned *out)
{
    unsigned m = 0;
    if (!s) {
        *out = 0x3f;
        return GMSS_OK;
    }
    if (!*s)
        return stg_fail(GMSS_E_ARG, "components: empty (give e.g. "
                        "\"123456\")");
    for (const char *p = s; *p; p++) {
        if (*p < '1' || *p > '6')
            return stg_fail(GMSS_E_ARG, "components \"%s\": '%c' is not a "
                            "component 1..6", s, *p);
        unsigned b = 1u << (*p - '1');
        if (m & b)
            return stg_fail(GMSS_E_ARG, "components \"%s\": component %c "
                            "twice", s, *p);
        m |= b;
    }
    *out = m;
    return GMSS_OK;
}

static void set_comps(run_state *st, unsigned comps)
{
    /* one interface grid: 6-component storage (run_interface_dofs) */
    st->ngrid = 1;
    st->n6 = 6;
    st->ni = 0;
    for (int q = 0; q < 6; q++)
        if (comps & (1u << q)) {
            st->dof_comp[st->ni] = q;
            st->icomp[st->ni++] = q;
        }
}

static char *options_text(const char *lines, char **out_ini);

/* The options a stage runs with: o's keys (the defaults when o is NULL)
 * parsed and checked as a job file's [recovery], [srs] and [bounds] into
 * *job (job_free by the caller); NULL after an error. */
static const gm_job *stage_options_(const gmss_options *o, int recovery,
                                    gm_job *job, gm_err *e)
{
    memset(job, 0, sizeof *job);
    char *ini = NULL;
    if (!options_text(o ? o->text : "", &ini)) {
        gm_err_set(e, GMSS_E_NOMEM, "out of memory");
        return NULL;
    }
    /* the stages after the recovery: its damping rule is the recovery's
       (recovered_damping = table needs lv_damping) */
    int s = job_parse_options(ini, "stage options", NULL, recovery ? 1 : 2,
                              job, e);
    free(ini);
    return s ? NULL : job;
}

/* A throw-away summary object for the stages' JSON keys (the runner's
 * stages write them; a host reads the numbers through the getters). */
static void state_begin(run_state *st, const gm_job *job, gm_log *log,
                        gmss_session *s)
{
    memset(st, 0, sizeof *st);
    st->c = job;
    *log = stg_session_log(s);
    st->log = log;
    /* as run_execute: the session's GMSS_PARAM_THREADS, else the
       options' [bounds] threads */
    int th = stg_session_threads(s);
    st->threads = th > 0 ? th : job->threads;
    st->js = json_object();
    st->jev = json_object();
    if (!st->js || !st->jev)
        st->js_fail = 1;
}

static void state_end_json(run_state *st)
{
    json_decref(st->js);
    json_decref(st->jev);
    st->js = st->jev = NULL;
}

/* What every stage entry point holds while it runs: the error, the parsed
 * options (opts, job_free'd by stage_end), the job the run_state points at
 * (a shallow copy of opts a stage may adjust: gmss_recover's m0), the
 * run_state and the session's log. */
typedef struct stage_ctx {
    gm_err e;
    gm_job opts;
    gm_job job;
    run_state st;
    gm_log log;
} stage_ctx;

static void stage_state_free(run_state *st);

/* The prologue of every stage: fn's n arguments arg[] (named name[], in
 * the order the message names the first NULL one) must not be NULL; the
 * options parsed (recovery: the gmss_recover rules, checks = 1 of
 * job_parse_options) and x->st begun on them.  Not GMSS_OK: the status,
 * the thread's last error set, nothing to free. */
static gmss_status stage_begin(stage_ctx *x, const char *fn,
                               const void *const *arg,
                               const char *const *name, int n,
                               gmss_session *s, const gmss_options *o,
                               int recovery)
{
    for (int k = 0; k < n; k++)
        if (!arg[k])
            return stg_fail(GMSS_E_ARG, "%s: NULL %s", fn, name[k]);
    gm_err_clear(&x->e);
    if (!stage_options_(o, recovery, &x->opts, &x->e))
        return stg_fail_err(&x->e);
    x->job = x->opts;
    state_begin(&x->st, &x->job, &x->log, s);
    return GMSS_OK;
}

/* The epilogue: frees what stage_begin and stage_state made (a stage frees
 * what it made itself and no result took first); rc nonzero: x->e becomes
 * the thread's last error. */
static gmss_status stage_end(stage_ctx *x, int rc)
{
    stage_state_free(&x->st);
    job_free(&x->opts);
    return rc ? stg_fail_err(&x->e) : GMSS_OK;
}

/* ---- options ------------------------------------------------------------------ */

GMSS_API gmss_status gmss_options_create(gmss_options **out)
{
    if (!out)
        return stg_fail(GMSS_E_ARG, "gmss_options_create: NULL out");
    gmss_options *o = calloc(1, sizeof *o);
    if (!o || !(o->text = calloc(1, 1))) {
        free(o);
        return stg_fail(GMSS_E_NOMEM, "gmss_options_create: out of memory");
    }
    *out = o;
    return GMSS_OK;
}

GMSS_API void gmss_options_destroy(gmss_options *o)
{
    if (!o)
        return;
    free(o->text);
    free(o);
}

/* The text with every line "section.key = ..." of `key` in `section`
 * removed (a key set again takes its new value), then the set rebuilt as
 * INI: one header per section, keys in the order first set. */
static char *options_text(const char *lines, char **out_ini)
{
    static const char *const secs[3] = {"recovery", "srs", "bounds"};
    size_t cap = strlen(lines) + 64;
    char *ini = malloc(cap);
    if (!ini)
        return NULL;
    size_t n = 0;
    ini[0] = '\0';
    for (int k = 0; k < 3; k++) {
        size_t sl = strlen(secs[k]);
        int head = 0;
        for (const char *p = lines; *p;) {
            const char *eol = strchr(p, '\n');
            size_t len = eol ? (size_t)(eol - p) : strlen(p);
            if (len > sl && memcmp(p, secs[k], sl) == 0 && p[sl] == '.') {
                if (!head)
                    n += (size_t)snprintf(ini + n, cap - n, "[%s]\n", secs[k]);
                head = 1;
                n += (size_t)snprintf(ini + n, cap - n, "%.*s\n",
                                      (int)(len - sl - 1), p + sl + 1);
            }
            p += len + (eol ? 1 : 0);
        }
    }
    *out_ini = ini;
    return ini;
}

GMSS_API gmss_status gmss_options_set(gmss_options *o, const char *section,
                                      const char *key, const char *value)
{
    if (!o || !section || !key || !value)
        return stg_fail(GMSS_E_ARG, "gmss_options_set: NULL %s",
                        !o ? "options" : !section ? "section"
                                       : !key     ? "key"
                                                  : "value");
    if (strcmp(section, "recovery") && strcmp(section, "srs") &&
        strcmp(section, "bounds"))
        return stg_fail(GMSS_E_ARG, "gmss_options_set: section '%s': stage "
                        "options are the keys of [recovery], [srs] and "
                        "[bounds]", section);
    for (const char *p = key; *p; p++)
        if (!(*p == '_' || (*p >= 'a' && *p <= 'z') || (*p >= '0' && *p <= '9')))
            return stg_fail(GMSS_E_ARG, "gmss_options_set: [%s] key '%s' is "
                            "not a key name", section, key);
    if (!*key || strpbrk(value, "\n\r;#"))
        return stg_fail(GMSS_E_ARG, "gmss_options_set: [%s] %s: %s", section,
                        key, *key ? "the value holds a line break or a "
                        "comment character" : "empty key");
    /* the lines without this key, then the key's new line */
    size_t sl = strlen(section), kl = strlen(key);
    size_t cap = strlen(o->text) + sl + kl + strlen(value) + 8;
    char *lines = malloc(cap);
    if (!lines)
        return stg_fail(GMSS_E_NOMEM, "gmss_options_set: out of memory");
    size_t n = 0;
    for (const char *p = o->text; *p;) {
        const char *eol = strchr(p, '\n');
        size_t len = eol ? (size_t)(eol - p) : strlen(p);
        int same = len > sl + kl + 1 && memcmp(p, section, sl) == 0 &&
                   p[sl] == '.' && memcmp(p + sl + 1, key, kl) == 0 &&
                   p[sl + 1 + kl] == ' ';
        if (!same) {
            memcpy(lines + n, p, len);
            n += len;
            lines[n++] = '\n';
        }
        p += len + (eol ? 1 : 0);
    }
    snprintf(lines + n, cap - n, "%s.%s = %s\n", section, key, value);
    char *ini = NULL;
    if (!options_text(lines, &ini)) {
        free(lines);
        return stg_fail(GMSS_E_NOMEM, "gmss_options_set: out of memory");
    }
    gm_job job;
    gm_err e;
    gm_err_clear(&e);
    int s = job_parse_options(ini, "stage options", NULL, 0, &job, &e);
    free(ini);
    job_free(&job);
    if (s) {
        free(lines);
        return stg_fail_err(&e);
    }
    free(o->text);
    o->text = lines;
    return GMSS_OK;
}

/* ---- LV mode sets ---------------------------------------------------------- */

static void lvmodes_free(gmss_lvmodes *lv)
{
    free(lv->omega_c);
    free(lv->xi_c);
    free(lv->phi_ic);
    free(lv->omega_d);
    free(lv->xi_d);
    free(lv->m_di);
    free(lv);
}

GMSS_API void gmss_lvmodes_destroy(gmss_lvmodes *lv)
{
    if (lv && ref_drop(&lv->ref))
        lvmodes_free(lv);
}

GMSS_API gmss_status gmss_lvmodes_create(
    size_t C, const double *omega_c, const double *xi_c,
    const double *phi_ic, size_t Sd, const double *omega_d,
    const double *xi_d, const double *m_di, const double *M_iid,
    const double *M0, const char *components, gmss_lvmodes **out)
{
    if (!out || !omega_c || !xi_c || !phi_ic || !omega_d || !xi_d || !m_di ||
        !M_iid)
        return stg_fail(GMSS_E_ARG, "gmss_lvmodes_create: NULL argument "
                        "(only M0 and components may be NULL)");
    if (C < 1 || Sd < 1 || C > INT32_MAX / 6 || Sd > INT32_MAX / 6)
        return stg_fail(GMSS_E_ARG, "gmss_lvmodes_create: %zu composite and "
                        "%zu dummy modes (need 1 .. %d of each)", C, Sd,
                        INT32_MAX / 6);
    size_t bad;
    for (size_t k = 0; k < C; k++)
        if (!(omega_c[k] >= 0) || !isfinite(omega_c[k]) ||
            !(xi_c[k] >= 0 && xi_c[k] < 1))
            return stg_fail(GMSS_E_ARG, "gmss_lvmodes_create: composite mode "
                            "%zu: omega_c %.9g rad/s, xi_c %.9g (need "
                            "omega >= 0 finite, 0 <= xi < 1)", k + 1,
                            omega_c[k], xi_c[k]);
    for (size_t k = 0; k < Sd; k++)
        if (!(omega_d[k] > 0) || !isfinite(omega_d[k]) ||
            !(xi_d[k] >= 0 && xi_d[k] < 1))
            return stg_fail(GMSS_E_ARG, "gmss_lvmodes_create: dummy mode %zu: "
                            "omega_d %.9g rad/s, xi_d %.9g (need omega > 0 "
                            "finite, 0 <= xi < 1)", k + 1, omega_d[k],
                            xi_d[k]);
    if (!all_finite(phi_ic, 6 * C, &bad))
        return stg_fail(GMSS_E_ARG, "gmss_lvmodes_create: phi_ic[%zu][%zu] "
                        "= %g", bad / 6, bad % 6, phi_ic[bad]);
    if (!all_finite(m_di, 6 * Sd, &bad))
        return stg_fail(GMSS_E_ARG, "gmss_lvmodes_create: m_di[%zu][%zu] = "
                        "%g", bad / 6, bad % 6, m_di[bad]);
    if (!all_finite(M_iid, 36, &bad))
        return stg_fail(GMSS_E_ARG, "gmss_lvmodes_create: M_iid[%zu][%zu] = "
                        "%g", bad / 6, bad % 6, M_iid[bad]);
    if (M0 && !all_finite(M0, 36, &bad))
        return stg_fail(GMSS_E_ARG, "gmss_lvmodes_create: M0[%zu][%zu] = %g",
                        bad / 6, bad % 6, M0[bad]);
    unsigned comps = 0;
    if (parse_components(components, &comps))
        return GMSS_E_ARG;
    /* session 11: M_ii,d and M0 are rigid masses (symmetric, positive
       semi-definite), as the job's tables are checked */
    if (rigid_mass_arg("gmss_lvmodes_create", "M_iid", M_iid) ||
        (M0 && rigid_mass_arg("gmss_lvmodes_create", "M0", M0)))
        return GMSS_E_ARG;
    gmss_lvmodes *lv = calloc(1, sizeof *lv);
    if (!lv)
        return stg_fail(GMSS_E_NOMEM, "gmss_lvmodes_create: out of memory");
    ref_init(&lv->ref);
    lv->C = (int)C;
    lv->Sd = (int)Sd;
    lv->comps = comps;
    lv->omega_c = dup_doubles(omega_c, C);
    lv->xi_c = dup_doubles(xi_c, C);
    lv->phi_ic = dup_doubles(phi_ic, 6 * C); /* [C][6] = 6 x C col-major */
    lv->omega_d = dup_doubles(omega_d, Sd);
    lv->xi_d = dup_doubles(xi_d, Sd);
    lv->m_di = gm_calloc_array(6 * Sd, sizeof(double));
    if (!lv->omega_c || !lv->xi_c || !lv->phi_ic || !lv->omega_d ||
        !lv->xi_d || !lv->m_di) {
        lvmodes_free(lv);
        return stg_fail(GMSS_E_NOMEM, "gmss_lvmodes_create: out of memory");
    }
    for (size_t d = 0; d < Sd; d++)
        for (int i = 0; i < 6; i++)
            lv->m_di[d + Sd * (size_t)i] = m_di[6 * d + (size_t)i];
    transpose6(M_iid, lv->M_iid);
    if (M0) {
        transpose6(M0, lv->M0);
        lv->m0_kind = JOB_M0_FILE;
    } else
        lv->m0_kind = -1; /* the options decide */
    *out = lv;
    return GMSS_OK;
}

/* A job's [inputs] and its interface components into st (a run's state,
 * the runner's readers), or an error message. */
static int job_state(gmss_session *s, const char *job_path, gm_job *job,
                     run_state *st, gm_log *log, gm_err *e)
{
    int r = job_load(job_path, job, e);
    if (r)
        return r;
    if (job->n_interface_grids > 1)
        return gm_err_set(e, GMSS_E_UNSUPPORTED, "%s: interface_grids: the "
                          "stage objects take one interface grid (6 x 6 "
                          "masses); a multi-point interface (%d grids) runs "
                          "through gmss_run_job", job->source,
                          job->n_interface_grids);
    state_begin(st, job, log, s);
    set_comps(st, job->interface_components);
    if (st->ni < 1)
        return gm_err_set(e, GMSS_E_ARG, "%s: interface_components: none",
                          job->source);
    return GMSS_OK;
}

/* The arrays of a run_state the stages' objects take over are freed by
 * their objects; this frees the rest a reader may have left. */
static void state_free_loaded(run_state *st)
{
    free(st->keep_c);
    free(st->phi_ic);
    free(st->omega_c);
    free(st->xi_c);
    free(st->omega_d);
    free(st->xi_d);
    free(st->m_di);
    free(st->qdd_c);
    free(st->qd_c);
    free(st->q_c);
    free(st->omega_s);
    free(st->xi_s);
    free(st->m_si);
    free(st->phi_R_pt);
    free(st->phi_R_i);
    free(st->m_si_i);
    run_ltm_free(st);
    gm_file_free(&st->scf);
    for (int w = 0; w < st->nwarn; w++)
        free(st->warn[w]);
    free(st->warn);
    state_end_json(st);
}

GMSS_API gmss_status gmss_lvmodes_from_job(gmss_session *s,
                                           const char *job_path,
                                           gmss_lvmodes **out)
{
    if (!out || !job_path)
        return stg_fail(GMSS_E_ARG, "gmss_lvmodes_from_job: NULL %s",
                        out ? "job_path" : "out");
    gm_job job;
    run_state st;
    gm_log log;
    gm_err e;
    gm_err_clear(&e);
    memset(&st, 0, sizeof st);
    int r = job_state(s, job_path, &job, &st, &log, &e);
    if (!r)
        r = run_load_composite(&st, &e);
    if (!r)
        r = run_load_dummy(&st, &e);
    if (!r && job.m0 == JOB_M0_FILE)
        r = run_load_m0(&st, &e);
    gmss_lvmodes *lv = r ? NULL : calloc(1, sizeof *lv);
    if (!r && !lv)
        r = gm_err_set(&e, GMSS_E_NOMEM, "out of memory");
    if (!r) {
        ref_init(&lv->ref);
        lv->C = st.C;
        lv->Sd = st.Sd;
        lv->omega_c = st.omega_c;
        lv->xi_c = st.xi_c;
        lv->phi_ic = st.phi_ic;
        lv->omega_d = st.omega_d;
        lv->xi_d = st.xi_d;
        lv->m_di = st.m_di;
        st.omega_c = st.xi_c = st.phi_ic = NULL;
        st.omega_d = st.xi_d = st.m_di = NULL;
        memcpy(lv->M_iid, st.M_iid, sizeof lv->M_iid);
        memcpy(lv->M0, st.M0, sizeof lv->M0);
        lv->m0_kind = (int)job.m0;
        lv->comps = job.interface_components;
        *out = lv;
    }
    state_free_loaded(&st);
    job_free(&job);
    return r ? stg_fail_err(&e) : GMSS_OK;
}

GMSS_API gmss_status gmss_lvmodes_info(const gmss_lvmodes *lv, size_t *C,
                                       size_t *Sd, int *has_m0,
                                       unsigned *components)
{
    if (!lv)
        return stg_fail(GMSS_E_ARG, "gmss_lvmodes_info: NULL mode set");
    if (C)
        *C = (size_t)lv->C;
    if (Sd)
        *Sd = (size_t)lv->Sd;
    if (has_m0)
        *has_m0 = lv->m0_kind == JOB_M0_FILE;
    if (components)
        *components = lv->comps;
    return GMSS_OK;
}

static int cap_check(const char *fn, const char *what, size_t cap,
                     size_t need)
{
    if (cap < need)
        return stg_fail(GMSS_E_ARG, "%s: %s needs %zu doubles, capacity %zu",
                        fn, what, need, cap);
    return GMSS_OK;
}

GMSS_API gmss_status gmss_lvmodes_copy(const gmss_lvmodes *lv, size_t cap_c,
                                       double *omega_c, double *xi_c,
                                       double *phi_ic, size_t cap_d,
                                       double *omega_d, double *xi_d,
                                       double *m_di, double *M_iid,
                                       double *M0)
{
    static const char fn[] = "gmss_lvmodes_copy";
    if (!lv)
        return stg_fail(GMSS_E_ARG, "%s: NULL mode set", fn);
    size_t C = (size_t)lv->C, Sd = (size_t)lv->Sd;
    if (((omega_c || xi_c) && cap_check(fn, "omega_c / xi_c", cap_c, C)) ||
        (phi_ic && cap_check(fn, "phi_ic", cap_c, 6 * C)) ||
        ((omega_d || xi_d) && cap_check(fn, "omega_d / xi_d", cap_d, Sd)) ||
        (m_di && cap_check(fn, "m_di", cap_d, 6 * Sd)))
        return GMSS_E_ARG;
    if (omega_c)
        memcpy(omega_c, lv->omega_c, C * sizeof *omega_c);
    if (xi_c)
        memcpy(xi_c, lv->xi_c, C * sizeof *xi_c);
    if (phi_ic)
        memcpy(phi_ic, lv->phi_ic, 6 * C * sizeof *phi_ic);
    if (omega_d)
        memcpy(omega_d, lv->omega_d, Sd * sizeof *omega_d);
    if (xi_d)
        memcpy(xi_d, lv->xi_d, Sd * sizeof *xi_d);
    for (size_t d = 0; m_di && d < Sd; d++)
        for (int i = 0; i < 6; i++)
            m_di[6 * d + (size_t)i] = lv->m_di[d + Sd * (size_t)i];
    if (M_iid)
        transpose6(lv->M_iid, M_iid);
    if (M0) {
        if (lv->m0_kind == JOB_M0_FILE)
            transpose6(lv->M0, M0);
        else
            memset(M0, 0, 36 * sizeof *M0);
    }
    return GMSS_OK;
}

/* ---- histories ----------------------------------------------------------------- */

static void history_free(gmss_history *h)
{
    free(h->qdd);
    free(h->qd);
    free(h->q);
    job_free(&h->job);
    free(h);
}

GMSS_API void gmss_history_destroy(gmss_history *h)
{
    if (h && ref_drop(&h->ref))
        history_free(h);
}

/* the paths messages name for a history from arrays */
static char hist_qdd_name[] = "the qdd array", hist_qd_name[] = "the qd array",
            hist_q_name[] = "the q array";

GMSS_API gmss_status gmss_history_create(const char *name, size_t nt,
                                         size_t nmode, double dt,
                                         const double *qdd, const double *qd,
                                         const double *q,
                                         gmss_history **out)
{
    static const char fn[] = "gmss_history_create";
    if (!out || !qdd)
        return stg_fail(GMSS_E_ARG, "%s: NULL %s", fn, out ? "qdd" : "out");
    if ((!qd) != (!q))
        return stg_fail(GMSS_E_ARG, "%s: give both the modal displacements "
                        "q and velocities qd, or neither", fn);
    if (nt < 2 || nmode < 1 || nt > INT32_MAX || nmode > INT32_MAX ||
        nt > SIZE_MAX / sizeof(double) / nmode)
        return stg_fail(GMSS_E_ARG, "%s: %zu samples of %zu modes (need >= 2 "
                        "samples, >= 1 mode)", fn, nt, nmode);
    if (!(dt > 0) || !isfinite(dt))
        return stg_fail(GMSS_E_ARG, "%s: dt %.9g s (need > 0, finite)", fn,
                        dt);
    const char *nm = name ? name : "event";
    if (!*nm || strlen(nm) > JOB_EVENT_NAME_MAX)
        return stg_fail(GMSS_E_ARG, "%s: name \"%s\": 1 .. %d characters",
                        fn, nm, JOB_EVENT_NAME_MAX);
    size_t n = nt * nmode, bad;
    const double *arr[3] = {qdd, qd, q};
    static const char *const an[3] = {"qdd", "qd", "q"};
    for (int k = 0; k < 3; k++)
        if (arr[k] && !all_finite(arr[k], n, &bad))
            return stg_fail(GMSS_E_ARG, "%s: %s[%zu][%zu] = %g (sample %zu, "
                            "mode %zu)", fn, an[k], bad / nmode, bad % nmode,
                            arr[k][bad], bad / nmode + 1, bad % nmode + 1);
    gmss_history *h = calloc(1, sizeof *h);
    if (!h)
        return stg_fail(GMSS_E_NOMEM, "%s: out of memory", fn);
    ref_init(&h->ref);
    h->nt = (int)nt;
    h->C = (int)nmode;
    h->dt = dt;
    h->qdd = dup_doubles(qdd, n);
    h->qd = qd ? dup_doubles(qd, n) : NULL;
    h->q = q ? dup_doubles(q, n) : NULL;
    if (!h->qdd || (qd && !h->qd) || (q && !h->q)) {
        history_free(h);
        return stg_fail(GMSS_E_NOMEM, "%s: out of memory", fn);
    }
    snprintf(h->ev.name, sizeof h->ev.name, "%s", nm);
    h->ev.qddot = hist_qdd_name;
    h->ev.qdot = qd ? hist_qd_name : NULL;
    h->ev.q = q ? hist_q_name : NULL;
    h->ev.initial_state = JOB_INIT_AUTO;
    *out = h;
    return GMSS_OK;
}

GMSS_API gmss_status gmss_history_from_job(gmss_session *s,
                                           const char *job_path,
                                           size_t event, gmss_history **out)
{
    if (!out || !job_path)
        return stg_fail(GMSS_E_ARG, "gmss_history_from_job: NULL %s",
                        out ? "job_path" : "out");
    gmss_history *h = calloc(1, sizeof *h);
    if (!h)
        return stg_fail(GMSS_E_NOMEM, "out of memory");
    ref_init(&h->ref);
    run_state st;
    gm_log log;
    gm_err e;
    gm_err_clear(&e);
    memset(&st, 0, sizeof st);
    int r = job_state(s, job_path, &h->job, &st, &log, &e);
    if (!r && event >= h->job.n_events)
        r = gm_err_set(&e, GMSS_E_NOTFOUND, "%s: event %zu: the job has %zu "
                       "events", job_path, event, h->job.n_events);
    if (!r && h->job.history_resample != JOB_RESAMPLE_NO)
        r = gm_err_set(&e, GMSS_E_UNSUPPORTED, "%s: [inputs] "
                       "history_resample: the stages take histories as "
                       "delivered (resample them first)", job_path);
    /* the composite's mode count and kept modes, as the runner */
    if (!r)
        r = run_load_composite(&st, &e);
    if (!r) {
        st.ev = &h->job.events[event];
        r = run_load_history(&st, st.ev->qddot, "event accelerations",
                             &st.qdd_c, &e);
    }
    if (!r && st.ev->qdot)
        r = run_load_history(&st, st.ev->qdot, "event velocities", &st.qd_c,
                             &e);
    if (!r && st.ev->q)
        r = run_load_history(&st, st.ev->q, "event displacements", &st.q_c,
                             &e);
    if (!r && (!st.qd_c) != (!st.q_c))
        r = gm_err_set(&e, GMSS_E_ARG, "event %s: give both the modal "
                       "displacements and velocities, or neither",
                       st.ev->name);
    if (!r) {
        h->nt = st.nt;
        h->dt = st.dt;
        h->C = st.C;
        h->qdd = st.qdd_c;
        h->qd = st.qd_c;
        h->q = st.q_c;
        st.qdd_c = st.qd_c = st.q_c = NULL;
        h->ev = *st.ev; /* its strings stay the job's */
        *out = h;
    }
    state_free_loaded(&st);
    if (r) {
        history_free(h);
        return stg_fail_err(&e);
    }
    return GMSS_OK;
}

GMSS_API gmss_status gmss_history_set_initial_state(gmss_history *h,
                                                    const char *value)
{
    if (!h || !value)
        return stg_fail(GMSS_E_ARG, "gmss_history_set_initial_state: NULL %s",
                        h ? "value" : "history");
    static const job_initial_state v[3] = {JOB_INIT_AUTO, JOB_INIT_REST,
                                           JOB_INIT_FIRST_SAMPLE};
    for (int k = 0; k < 3; k++)
        if (strcmp(value, job_initial_state_name(v[k])) == 0) {
            if (v[k] == JOB_INIT_FIRST_SAMPLE && (!h->q || !h->qd))
                return stg_fail(GMSS_E_ARG, "history %s: initial_state = "
                                "first-sample needs q and qd", h->ev.name);
            h->ev.initial_state = v[k];
            return GMSS_OK;
        }
    return stg_fail(GMSS_E_ARG, "history %s: initial_state '%s' (known: "
                    "auto, rest, first-sample)", h->ev.name, value);
}

GMSS_API gmss_status gmss_history_info(const gmss_history *h, size_t *nt,
                                       size_t *nmode, double *dt,
                                       const char **name)
{
    if (!h)
        return stg_fail(GMSS_E_ARG, "gmss_history_info: NULL history");
    if (nt)
        *nt = (size_t)h->nt;
    if (nmode)
        *nmode = (size_t)h->C;
    if (dt)
        *dt = h->dt;
    if (name)
        *name = h->ev.name;
    return GMSS_OK;
}

GMSS_API gmss_status gmss_history_copy(const gmss_history *h, size_t cap,
                                       double *qdd, double *qd, double *q)
{
    static const char fn[] = "gmss_history_copy";
    if (!h)
        return stg_fail(GMSS_E_ARG, "%s: NULL history", fn);
    size_t n = (size_t)h->nt * (size_t)h->C;
    if ((qdd || qd || q) && cap_check(fn, "each array", cap, n))
        return GMSS_E_ARG;
    if ((qd && !h->qd) || (q && !h->q))
        return stg_fail(GMSS_E_NOTFOUND, "%s: history %s holds no %s", fn,
                        h->ev.name, qd && !h->qd ? "qd" : "q");
    if (qdd)
        memcpy(qdd, h->qdd, n * sizeof *qdd);
    if (qd)
        memcpy(qd, h->qd, n * sizeof *qd);
    if (q)
        memcpy(q, h->q, n * sizeof *q);
    return GMSS_OK;
}

/* ---- spacecraft ---------------------------------------------------------------- */

static void spacecraft_free(gmss_spacecraft *sc)
{
    state_free_loaded(&sc->st);
    job_free(&sc->job);
    free(sc);
}

GMSS_API void gmss_spacecraft_destroy(gmss_spacecraft *sc)
{
    if (sc && ref_drop(&sc->ref))
        spacecraft_free(sc);
}

GMSS_API gmss_status gmss_spacecraft_create(size_t S, const double *omega_s,
                                            const double *xi_s,
                                            const double *m_si,
                                            const double *M_ii,
                                            gmss_spacecraft **out)
{
    static const char fn[] = "gmss_spacecraft_create";
    if (!out || !omega_s || !xi_s || !m_si || !M_ii)
        return stg_fail(GMSS_E_ARG, "%s: NULL argument", fn);
    if (S < 1 || S > INT32_MAX / 6)
        return stg_fail(GMSS_E_ARG, "%s: %zu modes (need 1 .. %d)", fn, S,
                        INT32_MAX / 6);
    size_t bad;
    for (size_t k = 0; k < S; k++)
        if (!(omega_s[k] > 0) || !isfinite(omega_s[k]) ||
            !(xi_s[k] >= 0 && xi_s[k] < 1))
            return stg_fail(GMSS_E_ARG, "%s: mode %zu: omega_s %.9g rad/s, "
                            "xi_s %.9g (need omega > 0 finite, 0 <= xi < 1)",
                            fn, k + 1, omega_s[k], xi_s[k]);
    if (!all_finite(m_si, 6 * S, &bad))
        return stg_fail(GMSS_E_ARG, "%s: m_si[%zu][%zu] = %g", fn, bad / 6,
                        bad % 6, m_si[bad]);
    if (!all_finite(M_ii, 36, &bad))
        return stg_fail(GMSS_E_ARG, "%s: M_ii[%zu][%zu] = %g", fn, bad / 6,
                        bad % 6, M_ii[bad]);
    if (rigid_mass_arg(fn, "M_ii", M_ii))
        return GMSS_E_ARG;
    gmss_spacecraft *sc = calloc(1, sizeof *sc);
    if (!sc)
        return stg_fail(GMSS_E_NOMEM, "%s: out of memory", fn);
    ref_init(&sc->ref);
    sc->st.S = (int)S;
    sc->st.omega_s = dup_doubles(omega_s, S);
    sc->st.xi_s = dup_doubles(xi_s, S);
    sc->st.m_si = gm_calloc_array(6 * S, sizeof(double));
    if (!sc->st.omega_s || !sc->st.xi_s || !sc->st.m_si) {
        spacecraft_free(sc);
        return stg_fail(GMSS_E_NOMEM, "%s: out of memory", fn);
    }
    for (size_t k = 0; k < S; k++)
        for (int i = 0; i < 6; i++)
            sc->st.m_si[k + S * (size_t)i] = m_si[6 * k + (size_t)i];
    transpose6(M_ii, sc->st.M_ii);
    *out = sc;
    return GMSS_OK;
}

GMSS_API gmss_status gmss_spacecraft_from_job(gmss_session *s,
                                              const char *job_path,
                                              gmss_spacecraft **out)
{
    if (!out || !job_path)
        return stg_fail(GMSS_E_ARG, "gmss_spacecraft_from_job: NULL %s",
                        out ? "job_path" : "out");
    gmss_spacecraft *sc = calloc(1, sizeof *sc);
    if (!sc)
        return stg_fail(GMSS_E_NOMEM, "out of memory");
    ref_init(&sc->ref);
    gm_log log;
    gm_err e;
    gm_err_clear(&e);
    run_state *st = &sc->st;
    int r = job_state(s, job_path, &sc->job, st, &log, &e);
    /* the composite first, as the runner: the spacecraft's interface grid
       is checked against its output system */
    if (!r)
        r = run_load_composite(st, &e);
    st->elem_hold = 1; /* issue 20: its getters read held element forces */
    if (!r)
        r = run_load_spacecraft(st, &e);
    /* the LV side is not the spacecraft's */
    free(st->keep_c);
    free(st->phi_ic);
    free(st->omega_c);
    free(st->xi_c);
    st->keep_c = NULL;
    st->phi_ic = st->omega_c = st->xi_c = NULL;
    st->C = st->C_file = 0;
    state_end_json(st);
    st->log = NULL; /* the session's log lived on this stack */
    st->c = NULL;
    if (r) {
        spacecraft_free(sc);
        return stg_fail_err(&e);
    }
    sc->comps = sc->job.interface_components;
    *out = sc;
    return GMSS_OK;
}

GMSS_API gmss_status gmss_spacecraft_info(const gmss_spacecraft *sc,
                                          size_t *S, int *has_shapes)
{
    if (!sc)
        return stg_fail(GMSS_E_ARG, "gmss_spacecraft_info: NULL spacecraft");
    if (S)
        *S = (size_t)sc->st.S;
    if (has_shapes)
        *has_shapes = sc->st.scm != NULL;
    return GMSS_OK;
}

GMSS_API gmss_status gmss_spacecraft_copy(const gmss_spacecraft *sc,
                                          size_t cap, double *omega_s,
                                          double *xi_s, double *m_si,
                                          double *M_ii)
{
    static const char fn[] = "gmss_spacecraft_copy";
    if (!sc)
        return stg_fail(GMSS_E_ARG, "%s: NULL spacecraft", fn);
    size_t S = (size_t)sc->st.S;
    if (((omega_s || xi_s) && cap_check(fn, "omega_s / xi_s", cap, S)) ||
        (m_si && cap_check(fn, "m_si", cap, 6 * S)))
        return GMSS_E_ARG;
    if (omega_s)
        memcpy(omega_s, sc->st.omega_s, S * sizeof *omega_s);
    if (xi_s)
        memcpy(xi_s, sc->st.xi_s, S * sizeof *xi_s);
    for (size_t k = 0; m_si && k < S; k++)
        for (int i = 0; i < 6; i++)
            m_si[6 * k + (size_t)i] = sc->st.m_si[k + S * (size_t)i];
    if (M_ii)
        transpose6(sc->st.M_ii, M_ii);
    return GMSS_OK;
}

/* ---- the state of one stage ------------------------------------------------- */

/* st gets the LV mode set's arrays (copies of those run_pack_interface
 * compacts), the spacecraft's (borrowed; sc NULL: none) and the packed
 * interface rows, exactly as run_execute has them before its stages. */
static int stage_state(run_state *st, const gmss_lvmodes *lv,
                       const gmss_spacecraft *sc, gm_err *e)
{
    set_comps(st, lv->comps);
    st->C = lv->C;
    st->Sd = lv->Sd;
    st->omega_c = lv->omega_c; /* read only */
    st->xi_c = lv->xi_c;
    st->phi_ic = lv->phi_ic;
    st->omega_d = dup_doubles(lv->omega_d, (size_t)lv->Sd);
    st->xi_d = dup_doubles(lv->xi_d, (size_t)lv->Sd);
    st->m_di = dup_doubles(lv->m_di, 6 * (size_t)lv->Sd);
    if (!st->omega_d || !st->xi_d || !st->m_di)
        return gm_err_set(e, GMSS_E_NOMEM, "out of memory");
    memcpy(st->M_iid, lv->M_iid, sizeof lv->M_iid); /* 6 x 6 */
    if (lv->m0_kind == JOB_M0_FILE)
        memcpy(st->M0, lv->M0, sizeof lv->M0);
    else
        memcpy(st->M0, lv->M_iid, sizeof lv->M_iid); /* m0 = dummy */
    if (sc) {
        if (sc->comps && sc->comps != lv->comps)
            return gm_err_set(e, GMSS_E_ARG, "the spacecraft was read for "
                              "interface components %#x, the LV mode set "
                              "has %#x (bit c-1 for component c): give both "
                              "the same", sc->comps, lv->comps);
        const run_state *ss = &sc->st;
        st->S = ss->S;
        st->omega_s = ss->omega_s;
        st->xi_s = ss->xi_s;
        st->m_si = ss->m_si;
        memcpy(st->M_ii, ss->M_ii, 36 * sizeof *st->M_ii); /* 6 x 6 */
        st->scf = ss->scf; /* borrowed: never freed here */
        st->scm = ss->scm;
        st->phi_R_pt = ss->phi_R_pt;
        st->phi_R_src = ss->phi_R_src;
        st->ltm_i = ss->ltm_i;
        st->ltm_nblk = ss->ltm_nblk;
        st->dtm_i = ss->dtm_i;
    }
    return run_pack_interface(st, sc != NULL, e);
}

/* what stage_state and the stage made that no result took */
static void stage_state_free(run_state *st)
{
    free(st->omega_d);
    free(st->xi_d);
    free(st->m_di);
    free(st->phi_ic_i);
    free(st->m_di_i);
    free(st->m_si_i);
    free(st->phi_R_i);
    free(st->wr_ratio);
    free(st->wr_W);
    free(st->ws_f);
    free(st->ws_W);
    free(st->resp_Y); /* the response floor's envelope (run_bound.c) */
    for (int w = 0; w < st->nwarn; w++)
        free(st->warn[w]);
    free(st->warn);
    state_end_json(st);
}

/* [recovery] m0 of a stage: an M0 the mode set holds, else the options'
 * when given, else the mode set's job's choice, else dummy. */
static int effective_m0(const gmss_lvmodes *lv, const gm_job *o, int *m0,
                        gm_err *e)
{
    if (lv->m0_kind == JOB_M0_FILE) {
        if (o->line[JOB_K_M0])
            return gm_err_set(e, GMSS_E_ARG, "[recovery] m0 = %s: the LV "
                              "mode set holds its own M0 (given at its "
                              "creation): give one or the other",
                              job_m0_name(o->m0));
        *m0 = JOB_M0_FILE;
    } else if (o->line[JOB_K_M0] || lv->m0_kind < 0)
        *m0 = (int)o->m0;
    else
        *m0 = lv->m0_kind;
    return GMSS_OK;
}

/* ---- recover -------------------------------------------------------------------- */

static void recovery_free(gmss_recovery *r)
{
    recover_free(&r->rec);
    free(r->Psi_i);
    gmss_lvmodes_destroy(r->lv);
    free(r);
}

GMSS_API void gmss_recovery_destroy(gmss_recovery *r)
{
    if (r && ref_drop(&r->ref))
        recovery_free(r);
}

GMSS_API gmss_status gmss_recover(gmss_session *s, const gmss_lvmodes *lv,
                                  const gmss_options *opts,
                                  gmss_recovery **out)
{
    stage_ctx x;
    const void *arg[] = {out, lv};
    static const char *const nm[] = {"out", "LV mode set"};
    gmss_status b = stage_begin(&x, "gmss_recover", arg, nm, 2, s, opts, 1);
    if (b)
        return b;
    run_state *st = &x.st;
    /* x.job is a shallow copy of the options: m0 is the stage's own */
    int m0 = 0, r = effective_m0(lv, &x.opts, &m0, &x.e);
    x.job.m0 = (job_m0)m0;
    if (!r)
        r = stage_state(st, lv, NULL, &x.e);
    if (!r)
        r = run_stage_recover(st, &x.e);
    gmss_recovery *rc = r ? NULL : calloc(1, sizeof *rc);
    if (!r && !rc)
        r = gm_err_set(&x.e, GMSS_E_NOMEM, "out of memory");
    if (!r) {
        ref_init(&rc->ref);
        rc->rec = st->rec;
        rc->Psi_i = st->Psi_i;
        memset(&st->rec, 0, sizeof st->rec);
        st->Psi_i = NULL;
        rc->ni = st->ni;
        memcpy(rc->icomp, st->icomp, sizeof rc->icomp);
        memcpy(rc->M0_i, st->M0_i, sizeof rc->M0_i);
        rc->m0 = m0;
        rc->rigid_threshold_hz = x.opts.rigid_threshold_hz;
        ref_take(&lv->ref);
        rc->lv = (gmss_lvmodes *)lv;
        *out = rc;
    }
    recover_free(&st->rec);
    free(st->Psi_i);
    return stage_end(&x, r);
}

GMSS_API gmss_status gmss_recovery_info(const gmss_recovery *r, size_t *L,
                                        size_t *nroot, double *ortho_mass,
                                        double *ortho_stiff)
{
    if (!r)
        return stg_fail(GMSS_E_ARG, "gmss_recovery_info: NULL recovery");
    if (L)
        *L = (size_t)r->rec.L;
    if (nroot)
        *nroot = (size_t)r->rec.nroot;
    if (ortho_mass)
        *ortho_mass = r->rec.ortho_mass;
    if (ortho_stiff)
        *ortho_stiff = r->rec.ortho_stiff;
    return GMSS_OK;
}

GMSS_API gmss_status gmss_recovery_copy(const gmss_recovery *r, size_t cap,
                                        double *Omega, double *xi,
                                        double *Psi)
{
    static const char fn[] = "gmss_recovery_copy";
    if (!r)
        return stg_fail(GMSS_E_ARG, "%s: NULL recovery", fn);
    size_t L = (size_t)r->rec.L;
    if (((Omega || xi) && cap_check(fn, "Omega / xi", cap, L)) ||
        (Psi && cap_check(fn, "Psi", cap, 6 * L)))
        return GMSS_E_ARG;
    if (Omega)
        memcpy(Omega, r->rec.Omega, L * sizeof *Omega);
    for (size_t l = 0; xi && l < L; l++)
        xi[l] = r->rec.xi ? r->rec.xi[l] : 0;
    if (Psi)
        memcpy(Psi, r->rec.Psi, 6 * L * sizeof *Psi); /* 6 x L = [L][6] */
    return GMSS_OK;
}

/* The state of a stage after the recovery: the LV's arrays, the recovery
 * (borrowed: never recover_free'd here) and the effective m0. */
static int recovered_state(run_state *st, gm_job *job,
                           const gmss_recovery *r,
                           const gmss_spacecraft *sc, gm_err *e)
{
    job->m0 = (job_m0)r->m0;
    int s = stage_state(st, r->lv, sc, e);
    if (s)
        return s;
    st->rec = r->rec;
    st->Psi_i = r->Psi_i;
    return GMSS_OK;
}

/* ---- modal accelerations ---------------------------------------------------- */

static void accels_free(gmss_accels *a)
{
    free(a->F_c);
    free(a->Qdd);
    gmss_recovery_destroy(a->r);
    gmss_history_destroy(a->h);
    free(a);
}

GMSS_API void gmss_accels_destroy(gmss_accels *a)
{
    if (a && ref_drop(&a->ref))
        accels_free(a);
}

GMSS_API gmss_status gmss_accelerations(gmss_session *s,
                                        const gmss_recovery *r,
                                        const gmss_history *h,
                                        const gmss_options *opts,
                                        gmss_accels **out)
{
    stage_ctx x;
    const void *arg[] = {out, r, h};
    static const char *const nm[] = {"out", "recovery", "history"};
    gmss_status b =
        stage_begin(&x, "gmss_accelerations", arg, nm, 3, s, opts, 0);
    if (b)
        return b;
    run_state *st = &x.st;
    int rc = GMSS_OK;
    if (h->C != r->lv->C)
        rc = gm_err_set(&x.e, GMSS_E_ARG, "gmss_accelerations: history %s "
                        "has %d modes, the LV mode set %d composite modes",
                        h->ev.name, h->C, r->lv->C);
    else if (h->ev.initial_state == JOB_INIT_FILE)
        rc = gm_err_set(&x.e, GMSS_E_UNSUPPORTED, "gmss_accelerations: "
                        "history %s: initial_state = file is not taken by "
                        "the stages: give q and qd (their first samples)",
                        h->ev.name);
    if (!rc)
        rc = recovered_state(st, &x.job, r, NULL, &x.e);
    st->ev = &h->ev;
    st->nt = h->nt;
    st->dt = h->dt;
    st->qdd_c = h->qdd;
    st->qd_c = h->qd;
    st->q_c = h->q;
    if (!rc)
        rc = run_event_initial_state(st, &x.e); /* issue 15 */
    if (!rc)
        rc = run_stage_accel(st, &x.e);
    gmss_accels *a = rc ? NULL : calloc(1, sizeof *a);
    if (!rc && !a)
        rc = gm_err_set(&x.e, GMSS_E_NOMEM, "out of memory");
    if (!rc) {
        ref_init(&a->ref);
        a->nt = st->nt;
        a->dt = st->dt;
        a->start = st->start;
        a->F_c = st->F_c;
        a->Qdd = st->Qdd;
        st->F_c = st->Qdd = NULL;
        ref_take(&r->ref);
        a->r = (gmss_recovery *)r;
        ref_take(&h->ref);
        a->h = (gmss_history *)h;
        *out = a;
    }
    free(st->F_c);
    free(st->Qdd);
    return stage_end(&x, rc);
}

GMSS_API gmss_status gmss_accels_info(const gmss_accels *a, size_t *nt,
                                      size_t *L, double *dt, int *start)
{
    if (!a)
        return stg_fail(GMSS_E_ARG, "gmss_accels_info: NULL accelerations");
    if (nt)
        *nt = (size_t)a->nt;
    if (L)
        *L = (size_t)a->r->rec.L;
    if (dt)
        *dt = a->dt;
    if (start)
        *start = a->start == GM_START_STATIC;
    return GMSS_OK;
}

GMSS_API gmss_status gmss_accels_copy(const gmss_accels *a, size_t cap,
                                      double *Qdd)
{
    static const char fn[] = "gmss_accels_copy";
    if (!a || !Qdd)
        return stg_fail(GMSS_E_ARG, "%s: NULL %s", fn,
                        a ? "Qdd" : "accelerations");
    size_t n = (size_t)a->nt * (size_t)a->r->rec.L;
    if (cap_check(fn, "Qdd", cap, n))
        return GMSS_E_ARG;
    memcpy(Qdd, a->Qdd, n * sizeof *Qdd); /* L x nt = [nt][L] */
    return GMSS_OK;
}

/* the state of a stage on accelerations: the event's too */
static int accel_state(run_state *st, gm_job *job, const gmss_accels *a,
                       const gmss_spacecraft *sc, gm_err *e)
{
    int s = recovered_state(st, job, a->r, sc, e);
    st->ev = &a->h->ev;
    st->nt = a->nt;
    st->dt = a->dt;
    st->qdd_c = a->h->qdd;
    st->qd_c = a->h->qd;
    st->q_c = a->h->q;
    st->start = a->start;
    st->F_c = a->F_c;
    st->Qdd = a->Qdd;
    return s;
}

/* ---- spectra (v0) --------------------------------------------------------------- */

GMSS_API void gmss_spectra_destroy(gmss_spectra *sp)
{
    if (sp && ref_drop(&sp->ref)) {
        gm_table_free(&sp->tv);
        free(sp);
    }
}

GMSS_API gmss_status gmss_srs(gmss_session *s, const gmss_accels *a,
                              const gmss_spacecraft *sc,
                              const gmss_options *opts, gmss_spectra **out)
{
    stage_ctx x;
    const void *arg[] = {out, a, sc};
    static const char *const nm[] = {"out", "accelerations", "spacecraft"};
    gmss_status b = stage_begin(&x, "gmss_srs", arg, nm, 3, s, opts, 0);
    if (b)
        return b;
    run_state *st = &x.st;
    gm_table tv, tc;
    memset(&tv, 0, sizeof tv);
    memset(&tc, 0, sizeof tc);
    int nrig = 0;
    int32_t nunder = 0;
    double xv = 0, Amax = 0;
    int rc = accel_state(st, &x.job, a, sc, &x.e);
    if (!rc)
        rc = run_srs_v0(st, &tv, &tc, &nrig, &xv, &Amax, &nunder, &x.e);
    gm_table_free(&tc);
    gmss_spectra *sp = rc ? NULL : calloc(1, sizeof *sp);
    if (!rc && !sp)
        rc = gm_err_set(&x.e, GMSS_E_NOMEM, "out of memory");
    if (!rc) {
        ref_init(&sp->ref);
        sp->tv = tv;
        memset(&tv, 0, sizeof tv);
        *out = sp;
    }
    gm_table_free(&tv);
    return stage_end(&x, rc);
}

GMSS_API gmss_status gmss_spectra_info(const gmss_spectra *sp, size_t *nrow,
                                       size_t *ncol)
{
    if (!sp)
        return stg_fail(GMSS_E_ARG, "gmss_spectra_info: NULL spectra");
    if (nrow)
        *nrow = (size_t)sp->tv.nrow;
    if (ncol)
        *ncol = (size_t)sp->tv.ncol;
    return GMSS_OK;
}

GMSS_API gmss_status gmss_spectra_column(const gmss_spectra *sp, size_t j,
                                         const char **name)
{
    if (!sp || !name)
        return stg_fail(GMSS_E_ARG, "gmss_spectra_column: NULL %s",
                        sp ? "name" : "spectra");
    if (j >= (size_t)sp->tv.ncol)
        return stg_fail(GMSS_E_ARG, "gmss_spectra_column: column %zu of %d",
                        j, sp->tv.ncol);
    *name = sp->tv.colname[j];
    return GMSS_OK;
}

GMSS_API gmss_status gmss_spectra_copy(const gmss_spectra *sp, size_t cap,
                                       double *table)
{
    static const char fn[] = "gmss_spectra_copy";
    if (!sp || !table)
        return stg_fail(GMSS_E_ARG, "%s: NULL %s", fn,
                        sp ? "table" : "spectra");
    size_t n = (size_t)sp->tv.nrow * (size_t)sp->tv.ncol;
    if (cap_check(fn, "the table", cap, n))
        return GMSS_E_ARG;
    memcpy(table, sp->tv.data, n * sizeof *table);
    return GMSS_OK;
}

/* ---- bounds ---------------------------------------------------------------------- */

GMSS_API void gmss_bounds_destroy(gmss_bounds *b)
{
    if (b && ref_drop(&b->ref)) {
        gm_results_free(&b->res);
        bound_diag_free(&b->diag);
        free(b->iface);
        free(b->resp_Y);
        free(b->opts.text);
        gmss_accels_destroy(b->a);
        gmss_spacecraft_destroy(b->sc);
        free(b);
    }
}

GMSS_API gmss_status gmss_bound(gmss_session *s, const gmss_accels *a,
                                const gmss_spacecraft *sc,
                                const gmss_options *opts, gmss_bounds **out)
{
    stage_ctx x;
    const void *arg[] = {out, a, sc};
    static const char *const nm[] = {"out", "accelerations", "spacecraft"};
    gmss_status b = stage_begin(&x, "gmss_bound", arg, nm, 3, s, opts, 0);
    if (b)
        return b;
    run_state *st = &x.st;
    int rc = accel_state(st, &x.job, a, sc, &x.e);
    /* as the runner's reader says it of a modes file without geometry
       (run_spacecraft.c spacecraft_rigid_geometry) */
    if (!rc && !sc->job.source && sc->st.scm && x.job.truncation &&
        !sc->st.phi_R_pt && !sc->st.ltm_i && !sc->st.dtm_i)
        gm_logf(st->log, GMSS_LOG_INFO,
                "truncation data: none (a spacecraft from arrays carries no "
                "LTM_static, DTM_static or rigid-body geometry): the bounds "
                "are relative accelerations and member loads without the "
                "corrections of method §8");
    if (!rc)
        rc = run_load_weights(st, &x.e);
    if (!rc)
        rc = run_make_cases(st, &x.e);
    if (!rc)
        rc = run_stage_bound(st, &x.e);
    gmss_bounds *bd = rc ? NULL : calloc(1, sizeof *bd);
    char *otext = rc ? NULL : strdup(opts ? opts->text : "");
    if (!rc && (!bd || !otext)) {
        free(bd);
        free(otext);
        rc = gm_err_set(&x.e, GMSS_E_NOMEM, "out of memory");
    }
    if (!rc)
        bd->opts.text = otext;
    if (!rc) {
        ref_init(&bd->ref);
        bd->res = st->res;
        bd->diag = st->diag;
        bd->iface = st->iface;
        bd->niface = st->niface;
        bd->ni = st->ni;
        memcpy(bd->icomp, st->icomp, sizeof bd->icomp);
        bd->resp_Y = st->resp_Y; /* kept for gmss_verify's flags */
        bd->resp_p = st->resp_Y ? st->resp_p : 0;
        st->resp_Y = NULL;
        memset(&st->res, 0, sizeof st->res);
        memset(&st->diag, 0, sizeof st->diag);
        st->iface = NULL;
        ref_take(&a->ref);
        bd->a = (gmss_accels *)a;
        ref_take(&sc->ref);
        bd->sc = (gmss_spacecraft *)sc;
        *out = bd;
    }
    gm_results_free(&st->res);
    bound_diag_free(&st->diag);
    free(st->iface);
    return stage_end(&x, rc);
}

GMSS_API gmss_status gmss_bounds_info(const gmss_bounds *b, size_t *ncase,
                                      size_t *S, size_t *L)
{
    if (!b)
        return stg_fail(GMSS_E_ARG, "gmss_bounds_info: NULL bounds");
    if (ncase)
        *ncase = (size_t)b->diag.ncase;
    if (S)
        *S = (size_t)b->diag.S;
    if (L)
        *L = (size_t)b->diag.L;
    return GMSS_OK;
}

static int case_check(const char *fn, const gmss_bounds *b, size_t k)
{
    if (!b)
        return stg_fail(GMSS_E_ARG, "%s: NULL bounds", fn);
    if (k >= (size_t)b->diag.ncase)
        return stg_fail(GMSS_E_ARG, "%s: case %zu of %d (0-based)", fn, k,
                        b->diag.ncase);
    return GMSS_OK;
}

GMSS_API gmss_status gmss_bounds_case(const gmss_bounds *b, size_t k,
                                      const char **form, const char **lv,
                                      const char **sc, const char **tuning,
                                      double *alpha)
{
    if (case_check("gmss_bounds_case", b, k))
        return GMSS_E_ARG;
    const gm_bound_case_diag *cd = &b->diag.cd[k];
    if (form)
        *form = bound_form_name(cd->cs.form);
    if (lv)
        *lv = bound_comb_name(cd->cs.lv_rule);
    if (sc)
        *sc = bound_comb_name(cd->cs.sc_rule);
    if (tuning)
        *tuning = bound_tune_name(cd->cs.tune);
    if (alpha)
        *alpha = cd->alpha;
    return GMSS_OK;
}

GMSS_API gmss_status gmss_bounds_qs_copy(const gmss_bounds *b, size_t k,
                                         size_t cap, double *Q_s)
{
    static const char fn[] = "gmss_bounds_qs_copy";
    if (case_check(fn, b, k))
        return GMSS_E_ARG;
    if (!Q_s)
        return stg_fail(GMSS_E_ARG, "%s: NULL Q_s", fn);
    if (cap_check(fn, "Q_s", cap, (size_t)b->diag.S))
        return GMSS_E_ARG;
    memcpy(Q_s, b->diag.cd[k].Q_s, (size_t)b->diag.S * sizeof *Q_s);
    return GMSS_OK;
}

GMSS_API gmss_status gmss_bounds_iface_copy(const gmss_bounds *b, size_t k,
                                            double F[6], double F_modal[6],
                                            double F_res[6])
{
    static const char fn[] = "gmss_bounds_iface_copy";
    if (case_check(fn, b, k))
        return GMSS_E_ARG;
    if (!b->iface || (int)k >= b->niface)
        return stg_fail(GMSS_E_NOTFOUND, "%s: no interface force bound of "
                        "case %zu", fn, k);
    const double *row = b->iface + k * RUN_IFACE_COLS;
    for (int c = 0; c < 6; c++) {
        if (F)
            F[c] = row[RUN_IFACE_BOUND + c];
        if (F_modal)
            F_modal[c] = row[RUN_IFACE_MODAL + c];
        if (F_res)
            F_res[c] = row[RUN_IFACE_RES + c];
    }
    return GMSS_OK;
}

/* ---- result sets of the bounds: member loads and grid responses --------- */

/* the result set of case k (the bound's sets are its cases, in order) */
static const gm_resultset *bounds_set(const char *fn, const gmss_bounds *b,
                                      size_t k, gmss_status *st)
{
    *st = GMSS_E_ARG;
    if (case_check(fn, b, k))
        return NULL;
    int n = b->res.nset, nc = b->diag.ncase;
    if (n < nc) {
        *st = stg_fail(GMSS_E_NOTFOUND, "%s: no result set of case %zu", fn,
                       k);
        return NULL;
    }
    *st = GMSS_OK;
    return &b->res.set[n - nc + (int)k];
}

GMSS_API gmss_status gmss_bounds_resultset(const gmss_bounds *b, size_t k,
                                           int32_t *subcase, size_t *ngrid,
                                           size_t *nelem)
{
    gmss_status st;
    const gm_resultset *rs = bounds_set("gmss_bounds_resultset", b, k, &st);
    if (!rs)
        return st;
    if (subcase)
        *subcase = rs->subcase;
    if (ngrid)
        *ngrid = (size_t)rs->ngridres;
    if (nelem)
        *nelem = (size_t)rs->nelemres;
    return GMSS_OK;
}

static const gm_gridres *bounds_grid(const char *fn, const gmss_bounds *b,
                                     size_t k, size_t g, gmss_status *st)
{
    const gm_resultset *rs = bounds_set(fn, b, k, st);
    if (!rs)
        return NULL;
    *st = GMSS_E_ARG;
    if (g >= (size_t)rs->ngridres) {
        stg_fail(GMSS_E_ARG, "%s: grid quantity %zu of %d (case %zu)", fn, g,
                 rs->ngridres, k);
        return NULL;
    }
    *st = GMSS_OK;
    return &rs->gridres[g];
}

GMSS_API gmss_status gmss_bounds_grid_info(const gmss_bounds *b, size_t k,
                                           size_t g, int32_t *quantity,
                                           size_t *npoint)
{
    gmss_status st;
    const gm_gridres *gr = bounds_grid("gmss_bounds_grid_info", b, k, g, &st);
    if (!gr)
        return st;
    if (quantity)
        *quantity = gr->quantity;
    if (npoint)
        *npoint = (size_t)gr->npoint;
    return GMSS_OK;
}

GMSS_API gmss_status gmss_bounds_grid_copy(const gmss_bounds *b, size_t k,
                                           size_t g, size_t point_cap,
                                           int32_t *id, size_t value_cap,
                                           double *values)
{
    static const char fn[] = "gmss_bounds_grid_copy";
    gmss_status st;
    const gm_gridres *gr = bounds_grid(fn, b, k, g, &st);
    if (!gr)
        return st;
    size_t np = (size_t)gr->npoint;
    if (id && point_cap < np)
        return stg_fail(GMSS_E_ARG, "%s: id needs %zu entries, capacity %zu",
                        fn, np, point_cap);
    if (values && cap_check(fn, "values", value_cap, 6 * np))
        return GMSS_E_ARG;
    for (size_t j = 0; id && j < np; j++)
        id[j] = gr->point[j].id;
    if (values)
        memcpy(values, gr->value, 6 * np * sizeof *values);
    return GMSS_OK;
}

static const gm_elemres *bounds_elem(const char *fn, const gmss_bounds *b,
                                     size_t k, size_t blk, gmss_status *st)
{
    const gm_resultset *rs = bounds_set(fn, b, k, st);
    if (!rs)
        return NULL;
    *st = GMSS_E_ARG;
    if (blk >= (size_t)rs->nelemres) {
        stg_fail(GMSS_E_ARG, "%s: element block %zu of %d (case %zu)", fn,
                 blk, rs->nelemres, k);
        return NULL;
    }
    *st = GMSS_OK;
    return &rs->elemres[blk];
}

GMSS_API gmss_status gmss_bounds_elem_info(const gmss_bounds *b, size_t k,
                                           size_t blk, const char **etype,
                                           int32_t *ncomp, int64_t *nitem)
{
    gmss_status st;
    const gm_elemres *er = bounds_elem("gmss_bounds_elem_info", b, k, blk,
                                       &st);
    if (!er)
        return st;
    if (etype)
        *etype = er->etype;
    if (ncomp)
        *ncomp = er->ncomp;
    if (nitem)
        *nitem = er->nitem;
    return GMSS_OK;
}

GMSS_API gmss_status gmss_bounds_elem_component(const gmss_bounds *b,
                                                size_t k, size_t blk,
                                                int32_t comp,
                                                const char **name)
{
    static const char fn[] = "gmss_bounds_elem_component";
    gmss_status st;
    const gm_elemres *er = bounds_elem(fn, b, k, blk, &st);
    if (!er)
        return st;
    if (!name)
        return stg_fail(GMSS_E_ARG, "%s: NULL name", fn);
    if (comp < 0 || comp >= er->ncomp)
        return stg_fail(GMSS_E_ARG, "%s: component %d of %d", fn, (int)comp,
                        (int)er->ncomp);
    *name = er->comp[comp];
    return GMSS_OK;
}

GMSS_API gmss_status gmss_bounds_elem_copy(const gmss_bounds *b, size_t k,
                                           size_t blk, size_t item_cap,
                                           int32_t *eid, int32_t *sub,
                                           size_t value_cap, double *values)
{
    static const char fn[] = "gmss_bounds_elem_copy";
    gmss_status st;
    const gm_elemres *er = bounds_elem(fn, b, k, blk, &st);
    if (!er)
        return st;
    size_t ni = (size_t)er->nitem, nv = ni * (size_t)er->ncomp;
    if ((eid || sub) && item_cap < ni)
        return stg_fail(GMSS_E_ARG, "%s: eid / sub need %zu entries, "
                        "capacity %zu", fn, ni, item_cap);
    if (values && cap_check(fn, "values", value_cap, nv))
        return GMSS_E_ARG;
    if (eid)
        memcpy(eid, er->eid, ni * sizeof *eid);
    if (sub)
        memcpy(sub, er->sub, ni * sizeof *sub);
    for (size_t j = 0; values && j < nv; j++)
        values[j] = gm_elemres_at(er, j); /* nmode = 1: one bound a row */
    return GMSS_OK;
}

/* ---- verify: the exact coupled transient ---------------------------------- */

static void verification_free(gmss_verification *v)
{
    free(v->peak_q);
    free(v->peak);
    free(v->kind);
    free(v->id);
    free(v->sub);
    free(v->blk);
    free(v->comp);
    free(v->qs_ratio);
    free(v->bound);
    free(v->ratio);
    free(v->by_resp);
    free(v->by_massive);
    gmss_bounds_destroy(v->b);
    free(v);
}

GMSS_API void gmss_verification_destroy(gmss_verification *v)
{
    if (v && ref_drop(&v->ref))
        verification_free(v);
}

/* Which bounds are a floor of this same coupled transient (session 12):
 * a row whose bound is at or below the response floor's envelope
 * (resp_Y, run_bound.c resp_apply raised it to that envelope), a mode whose
 * Q_s is at or below the massive-mode floor (diag.Q_massive): their ratios
 * are >= 1 by construction, no independent check.  The tests are
 * run_verify.c's (verify_case_items, verify_qs), which count the same
 * items into the job's JSON (set_by_response_floor, set_by_massive_floor)
 * over the rows it compares. */
static int verification_floors(gmss_verification *v, gm_err *e)
{
    size_t nr = v->nrow, nc = (size_t)v->ncase, S = (size_t)v->S;
    const gmss_bounds *bd = v->b;
    v->by_resp = gm_calloc_array(nr * nc > 0 ? nr * nc : 1, sizeof *v->by_resp);
    v->by_massive = gm_calloc_array(S * nc > 0 ? S * nc : 1,
                                    sizeof *v->by_massive);
    if (!v->by_resp || !v->by_massive)
        return gm_err_set(e, GMSS_E_NOMEM, "out of memory");
    if (bd->resp_Y && bd->resp_p != nr)
        return gm_err_set(e, GMSS_E_INTERNAL, "gmss_verify: the response "
                          "floor of the bound has %zu rows, the "
                          "verification %zu", bd->resp_p, nr);
    for (size_t k = 0; k < nc; k++) {
        const double *bo = v->bound + k * nr;
        for (size_t j = 0; bd->resp_Y && j < nr; j++)
            v->by_resp[k * nr + j] = isfinite(bo[j]) && bo[j] <= bd->resp_Y[j];
        const double *Qm = bd->diag.Q_massive, *Qs = bd->diag.cd[k].Q_s;
        for (size_t q = 0; Qm && q < S; q++)
            v->by_massive[k * S + q] = Qs[q] <= Qm[q];
    }
    return GMSS_OK;
}

/* The labels of the output rows of run_verify_transient (verify_maps'
 * order) and, per case, the bound of every row: the case's result set as
 * run_verify.c's verify_case_items pairs them (NaN where there is none). */
static int verification_rows(gmss_verification *v, const run_state *st,
                             gm_err *e)
{
    size_t nr = v->nrow, nc = (size_t)v->ncase;
    const gm_modeset *m = st->scm;
    size_t ng = m && gm_modeset_has_shapes(m) ? (size_t)m->npoint * 6 : 0;
    size_t nif = (size_t)st->ni;
    v->kind = gm_calloc_array(nr ? nr : 1, sizeof *v->kind);
    v->id = gm_calloc_array(nr ? nr : 1, sizeof *v->id);
    v->sub = gm_calloc_array(nr ? nr : 1, sizeof *v->sub);
    v->blk = gm_calloc_array(nr ? nr : 1, sizeof *v->blk);
    v->comp = gm_calloc_array(nr ? nr : 1, sizeof *v->comp);
    v->bound = gm_calloc_array(nr * nc > 0 ? nr * nc : 1, sizeof *v->bound);
    v->ratio = gm_calloc_array(nr * nc > 0 ? nr * nc : 1, sizeof *v->ratio);
    if (!v->kind || !v->id || !v->sub || !v->blk || !v->comp || !v->bound ||
        !v->ratio)
        return gm_err_set(e, GMSS_E_NOMEM, "out of memory");
    if (nr == 0)
        return GMSS_OK;
    if (v->nmem + 2 * ng + nif != nr)
        return gm_err_set(e, GMSS_E_INTERNAL, "gmss_verify: %zu output rows, "
                          "expected %zu members + 2 x %zu grid + %zu "
                          "interface rows", nr, v->nmem, ng, nif);
    size_t r = 0;
    for (int32_t b = 0; m && b < m->nelemres; b++) {
        const gm_elemres *er = &m->elemres[b];
        for (int64_t i = 0; i < er->nitem; i++)
            for (int32_t c = 0; c < er->ncomp; c++) {
                if (bound_comp_nonlinear(er->comp[c]) != 0)
                    continue;
                v->kind[r] = GMSS_ITEM_MEMBER;
                v->id[r] = er->eid[i];
                v->sub[r] = er->sub[i];
                v->blk[r] = b;
                v->comp[r] = c;
                r++;
            }
    }
    for (int q = 0; q < 2; q++)
        for (size_t j = 0; j < ng; j++, r++) {
            v->kind[r] = q ? GMSS_ITEM_ACCELERATION : GMSS_ITEM_DISPLACEMENT;
            v->id[r] = m->point[j / 6].id;
            v->comp[r] = (int32_t)(j % 6);
            v->blk[r] = -1;
        }
    for (size_t a = 0; a < nif; a++, r++) {
        v->kind[r] = GMSS_ITEM_INTERFACE_FORCE;
        v->comp[r] = st->icomp[a];
        v->blk[r] = -1;
    }
    const gmss_bounds *bd = v->b;
    for (size_t k = 0; k < nc; k++) {
        double *bo = v->bound + k * nr, *ra = v->ratio + k * nr;
        for (size_t j = 0; j < nr; j++)
            bo[j] = NAN;
        const gm_resultset *rs =
            bd->res.nset >= bd->diag.ncase
                ? &bd->res.set[bd->res.nset - bd->diag.ncase + (int)k]
                : NULL;
        /* members: the bound blocks in the modeset's block order */
        r = 0;
        for (int32_t b = 0; m && b < m->nelemres; b++) {
            const gm_elemres *er = &m->elemres[b];
            const gm_elemres *bb =
                rs && rs->nelemres == m->nelemres ? &rs->elemres[b] : NULL;
            int same = bb && bb->nitem == er->nitem && bb->ncomp == er->ncomp;
            for (int64_t i = 0; i < er->nitem; i++)
                for (int32_t c = 0; c < er->ncomp; c++) {
                    if (bound_comp_nonlinear(er->comp[c]) != 0)
                        continue;
                    if (same)
                        bo[r] = gm_elemres_at(bb, (size_t)i * (size_t)bb->ncomp
                                                      + (size_t)c);
                    r++;
                }
        }
        /* grid displacements and accelerations */
        for (int q = 0; rs && q < 2 && ng > 0; q++) {
            int qty = q ? GM_QTY_ACCELERATION : GM_QTY_DISPLACEMENT;
            const gm_gridres *g = NULL;
            for (int32_t j = 0; j < rs->ngridres; j++)
                if (rs->gridres[j].quantity == qty)
                    g = &rs->gridres[j];
            for (int32_t j = 0; g && j < g->npoint; j++) {
                int32_t pi = gm_modeset_point_index(m, g->point[j].id);
                if (pi < 0)
                    continue;
                for (int c = 0; c < 6; c++)
                    bo[v->nmem + (q ? ng : 0) + (size_t)pi * 6 + (size_t)c] =
                        g->value[(size_t)j * 6 + (size_t)c];
            }
        }
        /* interface force components */
        const double *row = NULL;
        for (int i = 0; rs && bd->iface && i < bd->niface; i++)
            if ((int)bd->iface[(size_t)i * RUN_IFACE_COLS] == rs->subcase)
                row = bd->iface + (size_t)i * RUN_IFACE_COLS;
        for (size_t a = 0; row && a < nif; a++)
            bo[v->nmem + 2 * ng + a] = row[RUN_IFACE_BOUND + st->icomp[a]];
        for (size_t j = 0; j < nr; j++)
            ra[j] = isfinite(bo[j]) && v->peak[j] > 0 ? bo[j] / v->peak[j]
                                                      : NAN;
    }
    return verification_floors(v, e);
}

GMSS_API gmss_status gmss_verify(gmss_session *s, const gmss_bounds *b,
                                 gmss_verification **out)
{
    stage_ctx x;
    const void *arg[] = {out, b};
    static const char *const nm[] = {"out", "bounds"};
    gmss_status bs =
        stage_begin(&x, "gmss_verify", arg, nm, 2, s, b ? &b->opts : NULL, 0);
    if (bs)
        return bs;
    run_state *st = &x.st;
    int rc = accel_state(st, &x.job, b->a, b->sc, &x.e);
    /* the bound's results, borrowed (run_stage_verify's inputs) */
    st->diag = b->diag;
    st->iface = b->iface;
    st->niface = b->niface;
    run_vpeaks vk;
    memset(&vk, 0, sizeof vk);
    if (!rc)
        rc = run_verify_transient(st, &vk, &x.e);
    gmss_verification *v = rc ? NULL : calloc(1, sizeof *v);
    if (!rc && !v)
        rc = gm_err_set(&x.e, GMSS_E_NOMEM, "out of memory");
    if (!rc) {
        ref_init(&v->ref);
        ref_take(&b->ref);
        v->b = (gmss_bounds *)b;
        v->S = st->S;
        v->ncase = b->diag.ncase;
        v->peak_q = vk.peak_q;
        vk.peak_q = NULL;
        for (int a = 0; a < st->ni; a++) /* T1..R3, zero outside i */
            v->peak_acc[st->icomp[a]] = vk.peak_ni[a];
        v->nrow = vk.vp;
        v->nmem = vk.vnm;
        v->peak = vk.vpeak;
        vk.vpeak = NULL;
        size_t S = (size_t)v->S, nc = (size_t)v->ncase;
        v->qs_ratio = gm_calloc_array(S * nc > 0 ? S * nc : 1, sizeof(double));
        if (!v->qs_ratio)
            rc = gm_err_set(&x.e, GMSS_E_NOMEM, "out of memory");
        /* bound / exact peak as run_stage_verify divides them (a mode the
           transient does not move, peak 0: NaN, not compared there) */
        for (size_t k = 0; !rc && k < nc; k++)
            for (size_t q = 0; q < S; q++)
                v->qs_ratio[k * S + q] =
                    v->peak_q[q] > 0 ? b->diag.cd[k].Q_s[q] / v->peak_q[q]
                                     : NAN;
        if (!rc)
            rc = verification_rows(v, st, &x.e);
        if (rc) {
            verification_free(v);
            v = NULL;
        } else
            *out = v;
    }
    run_vpeaks_free(&vk);
    memset(&st->diag, 0, sizeof st->diag);
    st->iface = NULL;
    return stage_end(&x, rc);
}

GMSS_API gmss_status gmss_verification_info(const gmss_verification *v,
                                            size_t *S, size_t *nrow,
                                            size_t *ncase)
{
    if (!v)
        return stg_fail(GMSS_E_ARG, "gmss_verification_info: NULL "
                        "verification");
    if (S)
        *S = (size_t)v->S;
    if (nrow)
        *nrow = v->nrow;
    if (ncase)
        *ncase = (size_t)v->ncase;
    return GMSS_OK;
}

GMSS_API gmss_status gmss_verification_peaks_copy(const gmss_verification *v,
                                                  size_t cap, double *peak_q,
                                                  double iface_accel[6])
{
    static const char fn[] = "gmss_verification_peaks_copy";
    if (!v)
        return stg_fail(GMSS_E_ARG, "%s: NULL verification", fn);
    if (peak_q && cap_check(fn, "peak_q", cap, (size_t)v->S))
        return GMSS_E_ARG;
    if (peak_q)
        memcpy(peak_q, v->peak_q, (size_t)v->S * sizeof *peak_q);
    if (iface_accel)
        memcpy(iface_accel, v->peak_acc, sizeof v->peak_acc);
    return GMSS_OK;
}

GMSS_API gmss_status gmss_verification_qs_ratio_copy(
    const gmss_verification *v, size_t k, size_t cap, double *ratio)
{
    static const char fn[] = "gmss_verification_qs_ratio_copy";
    if (!v || !ratio)
        return stg_fail(GMSS_E_ARG, "%s: NULL %s", fn,
                        v ? "ratio" : "verification");
    if (k >= (size_t)v->ncase)
        return stg_fail(GMSS_E_ARG, "%s: case %zu of %d (0-based)", fn, k,
                        v->ncase);
    if (cap_check(fn, "ratio", cap, (size_t)v->S))
        return GMSS_E_ARG;
    memcpy(ratio, v->qs_ratio + k * (size_t)v->S,
           (size_t)v->S * sizeof *ratio);
    return GMSS_OK;
}

GMSS_API gmss_status gmss_verification_rows_copy(const gmss_verification *v,
                                                 size_t cap, int32_t *kind,
                                                 int32_t *id, int32_t *sub,
                                                 double *peak)
{
    static const char fn[] = "gmss_verification_rows_copy";
    if (!v)
        return stg_fail(GMSS_E_ARG, "%s: NULL verification", fn);
    if ((kind || id || sub || peak) && cap < v->nrow)
        return stg_fail(GMSS_E_ARG, "%s: each array needs %zu entries, "
                        "capacity %zu", fn, v->nrow, cap);
    size_t n = v->nrow;
    if (kind && n)
        memcpy(kind, v->kind, n * sizeof *kind);
    if (id && n)
        memcpy(id, v->id, n * sizeof *id);
    if (sub && n)
        memcpy(sub, v->sub, n * sizeof *sub);
    if (peak && n)
        memcpy(peak, v->peak, n * sizeof *peak);
    return GMSS_OK;
}

GMSS_API gmss_status gmss_verification_row_label(const gmss_verification *v,
                                                 size_t j, const char **etype,
                                                 const char **component)
{
    static const char fn[] = "gmss_verification_row_label";
    if (!v)
        return stg_fail(GMSS_E_ARG, "%s: NULL verification", fn);
    if (j >= v->nrow)
        return stg_fail(GMSS_E_ARG, "%s: row %zu of %zu", fn, j, v->nrow);
    const gm_modeset *m = v->b->sc->st.scm;
    if (v->kind[j] == GMSS_ITEM_MEMBER) {
        const gm_elemres *er = &m->elemres[v->blk[j]];
        if (etype)
            *etype = er->etype;
        if (component)
            *component = er->comp[v->comp[j]];
    } else {
        if (etype)
            *etype = "";
        if (component)
            *component = run_comp_names[v->comp[j]];
    }
    return GMSS_OK;
}

GMSS_API gmss_status gmss_verification_rows_case_copy(
    const gmss_verification *v, size_t k, size_t cap, double *bound,
    double *ratio)
{
    static const char fn[] = "gmss_verification_rows_case_copy";
    if (!v)
        return stg_fail(GMSS_E_ARG, "%s: NULL verification", fn);
    if (k >= (size_t)v->ncase)
        return stg_fail(GMSS_E_ARG, "%s: case %zu of %d (0-based)", fn, k,
                        v->ncase);
    size_t n = v->nrow;
    if ((bound || ratio) && cap < n)
        return stg_fail(GMSS_E_ARG, "%s: each array needs %zu doubles, "
                        "capacity %zu", fn, n, cap);
    if (bound && n)
        memcpy(bound, v->bound + k * n, n * sizeof *bound);
    if (ratio && n)
        memcpy(ratio, v->ratio + k * n, n * sizeof *ratio);
    return GMSS_OK;
}

GMSS_API gmss_status gmss_verification_floors_copy(
    const gmss_verification *v, size_t k, size_t row_cap,
    int32_t *by_response_floor, size_t mode_cap, int32_t *by_massive_floor)
{
    static const char fn[] = "gmss_verification_floors_copy";
    if (!v)
        return stg_fail(GMSS_E_ARG, "%s: NULL verification", fn);
    if (k >= (size_t)v->ncase)
        return stg_fail(GMSS_E_ARG, "%s: case %zu of %d (0-based)", fn, k,
                        v->ncase);
    size_t n = v->nrow, S = (size_t)v->S;
    if (by_response_floor && row_cap < n)
        return stg_fail(GMSS_E_ARG, "%s: by_response_floor needs %zu "
                        "entries, capacity %zu", fn, n, row_cap);
    if (by_massive_floor && mode_cap < S)
        return stg_fail(GMSS_E_ARG, "%s: by_massive_floor needs %zu "
                        "entries, capacity %zu", fn, S, mode_cap);
    if (by_response_floor && n)
        memcpy(by_response_floor, v->by_resp + k * n,
               n * sizeof *by_response_floor);
    if (by_massive_floor && S)
        memcpy(by_massive_floor, v->by_massive + k * S,
               S * sizeof *by_massive_floor);
    return GMSS_OK;
}

/* ---- recovery rows of a spacecraft: shapes at grids, element forces ------- */

/* st->ltm_i with n entries (new ones NULL: no LTM_static for the block) */
static int ltm_grow(run_state *st, int n, gm_err *e)
{
    if (st->ltm_i && st->ltm_nalloc >= n)
        return GMSS_OK;
    double **g = realloc(st->ltm_i, ((size_t)n + 1) * sizeof *g);
    if (!g)
        return gm_err_set(e, GMSS_E_NOMEM, "out of memory");
    for (int b = st->ltm_i ? st->ltm_nalloc : 0; b <= n; b++)
        g[b] = NULL;
    st->ltm_i = g;
    st->ltm_nalloc = n;
    return GMSS_OK;
}

/* The spacecraft's modeset (arrays): created on first use, modes 1..S
 * with the spacecraft's frequencies, unit generalized mass (the rows are
 * given at unit modal mass, the normalisation of m_si). */
static gm_modeset *sc_modeset(gmss_spacecraft *sc, gm_err *e)
{
    run_state *st = &sc->st;
    if (st->scm)
        return st->scm;
    gm_modeset *m = gm_file_add_set(&st->scf, e);
    if (!m)
        return NULL;
    m->subcase = 1;
    snprintf(m->source_table, sizeof m->source_table, "ARRAYS");
    m->mode = gm_calloc_array((size_t)st->S, sizeof *m->mode);
    if (!m->mode) {
        gm_err_set(e, GMSS_E_NOMEM, "out of memory");
        return NULL;
    }
    m->nmode = st->S;
    for (int k = 0; k < st->S; k++) {
        double w = st->omega_s[k];
        m->mode[k] = (gm_mode){k + 1, k + 1, w * w, w, w / TWO_PI, 1.0,
                               w * w};
    }
    st->scm = m;
    return m;
}

/* rows may be added to a spacecraft from arrays that no result holds */
static int sc_rows_check(const char *fn, const gmss_spacecraft *sc)
{
    if (!sc)
        return stg_fail(GMSS_E_ARG, "%s: NULL spacecraft", fn);
    if (sc->job.source)
        return stg_fail(GMSS_E_ARG, "%s: the spacecraft was read from %s, "
                        "with its own shapes and element results", fn,
                        sc->job.source);
    if (sc->cb)
        return stg_fail(GMSS_E_ARG, "%s: a Craig-Bampton spacecraft has its "
                        "rows and truncation data from its OTMs", fn);
    if (atomic_load((atomic_int *)&sc->ref.n) > 1)
        return stg_fail(GMSS_E_ARG, "%s: a result computed from this "
                        "spacecraft holds it: add rows before the stages "
                        "use it", fn);
    return GMSS_OK;
}

GMSS_API gmss_status gmss_spacecraft_set_shapes(gmss_spacecraft *sc,
                                                size_t npoint,
                                                const int32_t *grid,
                                                const double *shapes)
{
    static const char fn[] = "gmss_spacecraft_set_shapes";
    if (sc_rows_check(fn, sc))
        return GMSS_E_ARG;
    if (!grid || !shapes)
        return stg_fail(GMSS_E_ARG, "%s: NULL %s", fn,
                        grid ? "shapes" : "grid");
    if (npoint < 1 || npoint > GM_MAX_POINTS)
        return stg_fail(GMSS_E_ARG, "%s: %zu points (need 1 .. %d)", fn,
                        npoint, GM_MAX_POINTS);
    if (sc->st.scm && gm_modeset_has_shapes(sc->st.scm))
        return stg_fail(GMSS_E_ARG, "%s: the spacecraft has its shapes "
                        "already", fn);
    for (size_t j = 0; j < npoint; j++)
        if (grid[j] < 1 || (j > 0 && grid[j] <= grid[j - 1]))
            return stg_fail(GMSS_E_ARG, "%s: grid[%zu] = %d (ids > 0, "
                            "strictly ascending)", fn, j, (int)grid[j]);
    size_t S = (size_t)sc->st.S, n = S * npoint * 6, bad;
    if (!all_finite(shapes, n, &bad))
        return stg_fail(GMSS_E_ARG, "%s: shapes[%zu][%zu][%zu] = %g (mode "
                        "%zu, grid %d)", fn, bad / (6 * npoint),
                        bad / 6 % npoint, bad % 6, shapes[bad],
                        bad / (6 * npoint) + 1, (int)grid[bad / 6 % npoint]);
    gm_err e;
    gm_err_clear(&e);
    gm_modeset *m = sc_modeset(sc, &e);
    if (!m)
        return stg_fail_err(&e);
    gm_point *pt = gm_calloc_array(npoint, sizeof *pt);
    double *sh = dup_doubles(shapes, n);
    if (!pt || !sh) {
        free(pt);
        free(sh);
        return stg_fail(GMSS_E_NOMEM, "%s: out of memory", fn);
    }
    for (size_t j = 0; j < npoint; j++)
        pt[j] = (gm_point){grid[j], GM_POINT_GRID, 0};
    m->point = pt;
    m->npoint = (int32_t)npoint;
    m->shape = sh;
    return GMSS_OK;
}

GMSS_API gmss_status gmss_spacecraft_add_elements(
    gmss_spacecraft *sc, const char *etype, size_t ncomp,
    const char *const *comp, size_t nitem, const int32_t *eid,
    const int32_t *sub, const double *values)
{
    static const char fn[] = "gmss_spacecraft_add_elements";
    if (sc_rows_check(fn, sc))
        return GMSS_E_ARG;
    if (!etype || !comp || !eid || !values)
        return stg_fail(GMSS_E_ARG, "%s: NULL %s", fn,
                        !etype ? "etype" : !comp ? "comp"
                                       : !eid    ? "eid"
                                                 : "values");
    if (!*etype || strlen(etype) >= GM_NAME_MAX)
        return stg_fail(GMSS_E_ARG, "%s: element type \"%s\": 1 .. %d "
                        "characters", fn, etype, GM_NAME_MAX - 1);
    if (ncomp < 1 || ncomp > GM_MAX_COMPS || nitem < 1 ||
        nitem > (size_t)INT32_MAX)
        return stg_fail(GMSS_E_ARG, "%s: %s: %zu components, %zu rows (need "
                        "1 .. %d components, >= 1 row)", fn, etype, ncomp,
                        nitem, GM_MAX_COMPS);
    for (size_t c = 0; c < ncomp; c++)
        if (!comp[c] || !*comp[c] || strlen(comp[c]) >= GM_NAME_MAX)
            return stg_fail(GMSS_E_ARG, "%s: %s: component %zu name \"%s\" "
                            "(1 .. %d characters)", fn, etype, c,
                            comp[c] ? comp[c] : "(NULL)", GM_NAME_MAX - 1);
    size_t S = (size_t)sc->st.S;
    if (S > SIZE_MAX / sizeof(double) / nitem / ncomp)
        return stg_fail(GMSS_E_ARG, "%s: %s: %zu x %zu x %zu values", fn,
                        etype, S, nitem, ncomp);
    size_t n = S * nitem * ncomp, bad;
    if (!all_finite(values, n, &bad))
        return stg_fail(GMSS_E_ARG, "%s: %s: values[%zu][%zu][%zu] = %g "
                        "(mode %zu, element %d)", fn, etype,
                        bad / (nitem * ncomp), bad / ncomp % nitem,
                        bad % ncomp, values[bad], bad / (nitem * ncomp) + 1,
                        (int)eid[bad / ncomp % nitem]);
    gm_err e;
    gm_err_clear(&e);
    gm_modeset *m = sc_modeset(sc, &e);
    gm_elemres *er = m ? gm_modeset_add_elemres(m, &e) : NULL;
    if (!er)
        return stg_fail_err(&e);
    /* a block LTM_static may come for (gmss_spacecraft_set_ltm_static):
       the LTM table has one entry a block */
    if (sc->st.ltm_i && ltm_grow(&sc->st, m->nelemres, &e)) {
        gm_elemres_free(er);
        m->nelemres--;
        return stg_fail_err(&e);
    }
    snprintf(er->table, sizeof er->table, "ARRAYS");
    snprintf(er->etype, sizeof er->etype, "%s", etype);
    er->kind = GM_RES_FORCE;
    er->ncomp = (int32_t)ncomp;
    er->nitem = (int64_t)nitem;
    er->nmode = (int32_t)S;
    er->comp = gm_calloc_array(ncomp, sizeof *er->comp);
    er->eid = gm_calloc_array(nitem, sizeof *er->eid);
    er->sub = gm_calloc_array(nitem, sizeof *er->sub);
    er->value = dup_doubles(values, n);
    if (!er->comp || !er->eid || !er->sub || !er->value) {
        gm_elemres_free(er);
        m->nelemres--;
        return stg_fail(GMSS_E_NOMEM, "%s: out of memory", fn);
    }
    for (size_t c = 0; c < ncomp; c++)
        snprintf(er->comp[c], GM_NAME_MAX, "%s", comp[c]);
    memcpy(er->eid, eid, nitem * sizeof *eid);
    if (sub)
        memcpy(er->sub, sub, nitem * sizeof *sub);
    return GMSS_OK;
}

GMSS_API gmss_status gmss_spacecraft_rows_info(const gmss_spacecraft *sc,
                                               size_t *npoint, size_t *nelem)
{
    if (!sc)
        return stg_fail(GMSS_E_ARG, "gmss_spacecraft_rows_info: NULL "
                        "spacecraft");
    const gm_modeset *m = sc->st.scm;
    if (npoint)
        *npoint = m && gm_modeset_has_shapes(m) ? (size_t)m->npoint : 0;
    if (nelem)
        *nelem = m ? (size_t)m->nelemres : 0;
    return GMSS_OK;
}

GMSS_API gmss_status gmss_spacecraft_shapes_copy(const gmss_spacecraft *sc,
                                                 size_t point_cap,
                                                 int32_t *grid,
                                                 size_t value_cap,
                                                 double *shapes)
{
    static const char fn[] = "gmss_spacecraft_shapes_copy";
    if (!sc)
        return stg_fail(GMSS_E_ARG, "%s: NULL spacecraft", fn);
    const gm_modeset *m = sc->st.scm;
    if (!m || !gm_modeset_has_shapes(m))
        return stg_fail(GMSS_E_NOTFOUND, "%s: the spacecraft has no shapes",
                        fn);
    size_t np = (size_t)m->npoint, n = (size_t)sc->st.S * np * 6;
    if (grid && point_cap < np)
        return stg_fail(GMSS_E_ARG, "%s: grid needs %zu entries, capacity "
                        "%zu", fn, np, point_cap);
    if (shapes && cap_check(fn, "shapes", value_cap, n))
        return GMSS_E_ARG;
    for (size_t j = 0; grid && j < np; j++)
        grid[j] = m->point[j].id;
    if (shapes)
        gm_shape_copy(m, 0, n, shapes);
    return GMSS_OK;
}

static const gm_elemres *sc_elem(const char *fn, const gmss_spacecraft *sc,
                                 size_t blk)
{
    if (!sc) {
        stg_fail(GMSS_E_ARG, "%s: NULL spacecraft", fn);
        return NULL;
    }
    const gm_modeset *m = sc->st.scm;
    int n = m ? m->nelemres : 0;
    if (blk >= (size_t)n) {
        stg_fail(GMSS_E_ARG, "%s: element block %zu of %d", fn, blk, n);
        return NULL;
    }
    return &m->elemres[blk];
}

GMSS_API gmss_status gmss_spacecraft_elem_info(const gmss_spacecraft *sc,
                                               size_t blk, const char **etype,
                                               int32_t *ncomp, int64_t *nitem)
{
    const gm_elemres *er = sc_elem("gmss_spacecraft_elem_info", sc, blk);
    if (!er)
        return GMSS_E_ARG;
    if (etype)
        *etype = er->etype;
    if (ncomp)
        *ncomp = er->ncomp;
    if (nitem)
        *nitem = er->nitem;
    return GMSS_OK;
}

GMSS_API gmss_status gmss_spacecraft_elem_component(
    const gmss_spacecraft *sc, size_t blk, int32_t comp, const char **name)
{
    static const char fn[] = "gmss_spacecraft_elem_component";
    const gm_elemres *er = sc_elem(fn, sc, blk);
    if (!er)
        return GMSS_E_ARG;
    if (!name || comp < 0 || comp >= er->ncomp)
        return stg_fail(GMSS_E_ARG, "%s: %s component %d of %d", fn,
                        name ? "" : "NULL name,", (int)comp, (int)er->ncomp);
    *name = er->comp[comp];
    return GMSS_OK;
}

GMSS_API gmss_status gmss_spacecraft_elem_copy(const gmss_spacecraft *sc,
                                               size_t blk, size_t item_cap,
                                               int32_t *eid, int32_t *sub,
                                               size_t value_cap,
                                               double *values)
{
    static const char fn[] = "gmss_spacecraft_elem_copy";
    const gm_elemres *er = sc_elem(fn, sc, blk);
    if (!er)
        return GMSS_E_ARG;
    size_t ni = (size_t)er->nitem;
    size_t nv = (size_t)sc->st.S * ni * (size_t)er->ncomp;
    if ((eid || sub) && item_cap < ni)
        return stg_fail(GMSS_E_ARG, "%s: eid / sub need %zu entries, "
                        "capacity %zu", fn, ni, item_cap);
    if (values && cap_check(fn, "values", value_cap, nv))
        return GMSS_E_ARG;
    if (eid)
        memcpy(eid, er->eid, ni * sizeof *eid);
    if (sub)
        memcpy(sub, er->sub, ni * sizeof *sub);
    for (size_t j = 0; values && j < nv; j++)
        values[j] = gm_elemres_at(er, j);
    return GMSS_OK;
}

/* ---- session 12: a Craig-Bampton spacecraft from arrays ------------------ */

static unsigned popcount6(unsigned m)
{
    unsigned n = 0;
    for (int q = 0; q < 6; q++)
        n += (m >> q) & 1u;
    return n;
}

/* A row-major [n][n] caller array as the CSC matrix the readers give
 * (its nonzeros; cb_compute densifies them again, adding to zero, so the
 * dense matrix is the caller's value for value). */
static int csc_from_rows(const char *name, size_t n, const double *A,
                         gm_matrix *out, gm_err *e)
{
    memset(out, 0, sizeof *out);
    snprintf(out->name, sizeof out->name, "%s", name);
    out->nrow = out->ncol = (int32_t)n;
    out->form = 6;
    out->precision = 8;
    size_t nnz = 0;
    for (size_t k = 0; k < n * n; k++)
        nnz += A[k] != 0;
    out->colptr = gm_calloc_array(n + 1, sizeof *out->colptr);
    out->rowind = gm_calloc_array(nnz + 1, sizeof *out->rowind);
    out->val = gm_calloc_array(nnz + 1, sizeof *out->val);
    if (!out->colptr || !out->rowind || !out->val)
        return gm_err_set(e, GMSS_E_NOMEM, "out of memory");
    size_t q = 0;
    for (size_t c = 0; c < n; c++) {
        out->colptr[c] = (int64_t)q;
        for (size_t r = 0; r < n; r++)
            if (A[r * n + c] != 0) {
                out->rowind[q] = (int32_t)r;
                out->val[q++] = A[r * n + c];
            }
    }
    out->colptr[n] = (int64_t)q;
    out->nnz = (int64_t)q;
    return GMSS_OK;
}

/* One OTM of a gmss_cb_spec: [p][n] row-major into the p x n column-major
 * array gm_cb_assemble takes, its labels checked as read_labels checks a
 * label file's (ids 1..999999999, components 0..6; element types and
 * component names 1..GM_NAME_MAX-1 characters, types upper case). */
static int cb_otm_arg(const char *fn, const char *what, size_t p, size_t n,
                      const double *v, const int32_t *id, const int32_t *comp,
                      const char *const *type, const char *const *cname,
                      gm_cb_otm *o, gm_err *e)
{
    memset(o, 0, sizeof *o);
    if (!v || !id || (type ? !cname : !comp))
        return gm_err_set(e, GMSS_E_ARG, "%s: the %s OTM: NULL values or "
                          "row labels", fn, what);
    if (p > (size_t)INT32_MAX || p > SIZE_MAX / sizeof(double) / n)
        return gm_err_set(e, GMSS_E_ARG, "%s: the %s OTM: %zu rows", fn,
                          what, p);
    size_t bad;
    if (!all_finite(v, p * n, &bad))
        return gm_err_set(e, GMSS_E_FORMAT, "%s: the %s OTM: row %zu column "
                          "%zu = %g is not finite", fn, what, bad / n + 1,
                          bad % n + 1, v[bad]);
    o->p = (int32_t)p;
    o->ncol = (int32_t)n;
    o->prec = 8;
    o->val = gm_calloc_array(p * n + 1, sizeof *o->val);
    o->id = gm_calloc_array(p + 1, sizeof *o->id);
    o->comp = gm_calloc_array(p + 1, sizeof *o->comp);
    if (type) {
        o->type = gm_calloc_array(p + 1, sizeof *o->type);
        o->cname = gm_calloc_array(p + 1, sizeof *o->cname);
    }
    if (!o->val || !o->id || !o->comp || (type && (!o->type || !o->cname)))
        return gm_err_set(e, GMSS_E_NOMEM, "out of memory");
    for (size_t r = 0; r < p; r++)
        for (size_t c = 0; c < n; c++)
            o->val[r + p * c] = v[r * n + c];
    for (size_t r = 0; r < p; r++) {
        if (id[r] < 1 || id[r] > 999999999)
            return gm_err_set(e, GMSS_E_ARG, "%s: the %s OTM: row %zu: %s "
                              "id %d (1 .. 999999999)", fn, what, r + 1,
                              type ? "element" : "grid", (int)id[r]);
        o->id[r] = id[r];
        if (!type) {
            if (comp[r] < 0 || comp[r] > 6)
                return gm_err_set(e, GMSS_E_ARG, "%s: the %s OTM: row %zu: "
                                  "grid %d component %d (0 .. 6)", fn, what,
                                  r + 1, (int)id[r], (int)comp[r]);
            o->comp[r] = comp[r];
            continue;
        }
        if (!type[r] || !*type[r] || strlen(type[r]) >= GM_NAME_MAX ||
            !cname[r] || !*cname[r] || strlen(cname[r]) >= GM_NAME_MAX)
            return gm_err_set(e, GMSS_E_ARG, "%s: the %s OTM: row %zu "
                              "(element %d): element type and component "
                              "must be 1..%d characters", fn, what, r + 1,
                              (int)id[r], GM_NAME_MAX - 1);
        snprintf(o->type[r], GM_NAME_MAX, "%s", type[r]);
        for (char *c = o->type[r]; *c; c++)
            *c = (char)toupper((unsigned char)*c);
        snprintf(o->cname[r], GM_NAME_MAX, "%s", cname[r]);
    }
    return GMSS_OK;
}

GMSS_API gmss_status gmss_spacecraft_create_cb(const gmss_cb_spec *sp,
                                               gmss_spacecraft **out)
{
    static const char fn[] = "gmss_spacecraft_create_cb";
    if (!sp || !out)
        return stg_fail(GMSS_E_ARG, "%s: NULL %s", fn, sp ? "out" : "spec");
    if (sp->struct_size < sizeof(gmss_cb_spec))
        return stg_fail(GMSS_E_ARG, "%s: spec->struct_size %zu is less "
                        "than sizeof(gmss_cb_spec) %zu", fn, sp->struct_size,
                        sizeof(gmss_cb_spec));
    if (!sp->K || !sp->M || !sp->bset)
        return stg_fail(GMSS_E_ARG, "%s: NULL %s", fn,
                        !sp->K ? "K" : !sp->M ? "M" : "bset");
    if (sp->nb != 6)
        return stg_fail(GMSS_E_ARG, "%s: a b-set of %zu rows: the interface "
                        "is one grid, its 6 DOFs T1..R3", fn, sp->nb);
    if (sp->n <= sp->nb || sp->n > GM_CB_MAX_N)
        return stg_fail(sp->n > GM_CB_MAX_N ? GMSS_E_LIMIT : GMSS_E_ARG,
                        "%s: n = %zu a-set rows (need %zu .. %d: the b-set "
                        "and at least one q-set row)", fn, sp->n, sp->nb + 1,
                        GM_CB_MAX_N);
    if (sp->ndisp < 1 || !sp->disp_otm)
        return stg_fail(GMSS_E_ARG, "%s: the displacement OTM is required "
                        "(ndisp %zu)", fn, sp->ndisp);
    unsigned comps;
    if (parse_components(sp->components, &comps))
        return GMSS_E_ARG;
    size_t n = sp->n, nq = n - sp->nb;
    size_t S = sp->keep_modes > 0 && sp->keep_modes < nq ? sp->keep_modes
                                                         : nq;
    for (size_t k = 0; k < S; k++) {
        double z = sp->xi_s ? sp->xi_s[k] : sp->zeta;
        if (!(z >= 0 && z < 1))
            return stg_fail(GMSS_E_ARG, "%s: %s%zu] = %.9g (need 0 <= xi "
                            "< 1)", fn, sp->xi_s ? "xi_s[" : "zeta (mode [",
                            k, z);
        if (!sp->xi_s)
            break;
    }
    gm_err e;
    gm_err_clear(&e);
    gm_matrix K, M;
    gm_cb_otm d, a, l;
    memset(&K, 0, sizeof K);
    memset(&M, 0, sizeof M);
    memset(&d, 0, sizeof d);
    memset(&a, 0, sizeof a);
    memset(&l, 0, sizeof l);
    gm_cb_model cm;
    memset(&cm, 0, sizeof cm);
    gm_file_init(&cm.modes);
    int32_t rows[6];
    int rc = csc_from_rows("K", n, sp->K, &K, &e);
    if (!rc)
        rc = csc_from_rows("M", n, sp->M, &M, &e);
    if (!rc)
        rc = cb_otm_arg(fn, "displacement", sp->ndisp, n, sp->disp_otm,
                        sp->disp_grid, sp->disp_comp, NULL, NULL, &d, &e);
    if (!rc && sp->naccel)
        rc = cb_otm_arg(fn, "acceleration", sp->naccel, n, sp->accel_otm,
                        sp->accel_grid, sp->accel_comp, NULL, NULL, &a, &e);
    if (!rc && sp->nforce)
        rc = cb_otm_arg(fn, "element force", sp->nforce, n, sp->force_otm,
                        sp->force_eid, NULL, sp->force_type, sp->force_comp,
                        &l, &e);
    d.path = "gmss_cb_spec disp_otm";
    d.rows_name = "gmss_cb_spec disp_grid / disp_comp";
    snprintf(d.name, sizeof d.name, "MUG1");
    a.path = "gmss_cb_spec accel_otm";
    a.rows_name = "gmss_cb_spec accel_grid / accel_comp";
    snprintf(a.name, sizeof a.name, "ATM");
    l.path = "gmss_cb_spec force_otm";
    l.rows_name = "gmss_cb_spec force_eid / force_type / force_comp";
    snprintf(l.name, sizeof l.name, "MEF1");
    for (int i = 0; i < 6; i++)
        rows[i] = sp->bset[i] >= 0 && (size_t)sp->bset[i] < n
                      ? sp->bset[i]
                      : -1;
    for (int i = 0; !rc && i < 6; i++)
        if (rows[i] < 0)
            rc = gm_err_set(&e, GMSS_E_ARG, "%s: bset[%d] = %d (rows "
                            "0 .. %zu)", fn, i, (int)sp->bset[i], n - 1);
    if (!rc) {
        cm.b_grid = gm_calloc_array(n, sizeof *cm.b_grid);
        cm.b_comp = gm_calloc_array(n, sizeof *cm.b_comp);
        if (!cm.b_grid || !cm.b_comp)
            rc = gm_err_set(&e, GMSS_E_NOMEM, "out of memory");
        for (int i = 0; !rc && i < 6; i++)
            cm.b_comp[i] = i + 1;
        snprintf(cm.kname, sizeof cm.kname, "K");
        snprintf(cm.mname, sizeof cm.mname, "M");
    }
    if (!rc) {
        gm_cb_input in = {&K, &M, 6, rows, "gmss_cb_spec K",
                          "gmss_cb_spec M"};
        rc = gm_cb_assemble(&in, &d, sp->naccel ? &a : NULL,
                            sp->nforce ? &l : NULL, (int32_t)sp->keep_modes,
                            &cm, &e);
    }
    /* the run's checks of a CB spacecraft (run_spacecraft.c spacecraft_cb) */
    if (!rc) {
        double f1 = cm.cb.omega[0] / TWO_PI;
        if (!(cm.cb.kbb_hz <= RUN_CB_KBB_RATIO * f1))
            rc = gm_err_set(&e, GMSS_E_FORMAT,
                            "%s: the b-set is not a statically determinate "
                            "interface: %s %.6g Hz (the lowest CB mode is "
                            "%.6g Hz)", fn,
                            isnan(cm.cb.kbb_hz)
                                ? "M_bb is not positive definite"
                                : "K_bb is not zero: free-free b-set "
                                  "frequencies up to",
                            cm.cb.kbb_hz, f1);
    }
    gmss_spacecraft *sc = rc ? NULL : calloc(1, sizeof *sc);
    if (!rc && !sc)
        rc = gm_err_set(&e, GMSS_E_NOMEM, "out of memory");
    if (!rc) {
        ref_init(&sc->ref);
        sc->cb = 1;
        sc->comps = comps;
        run_state *st = &sc->st;
        set_comps(st, comps);
        st->scf = cm.modes;
        gm_file_init(&cm.modes);
        st->scm = &st->scf.set[0];
        int32_t Sk = cm.cb.S;
        st->S = Sk;
        st->omega_s = gm_calloc_array((size_t)Sk, sizeof(double));
        st->xi_s = gm_calloc_array((size_t)Sk, sizeof(double));
        st->m_si = gm_calloc_array((size_t)Sk * 6, sizeof(double));
        if (!st->omega_s || !st->xi_s || !st->m_si)
            rc = gm_err_set(&e, GMSS_E_NOMEM, "out of memory");
        for (int32_t k = 0; !rc && k < Sk; k++) {
            st->omega_s[k] = cm.cb.omega[k];
            st->xi_s[k] = sp->xi_s ? sp->xi_s[k] : sp->zeta;
            for (int i = 0; i < 6; i++)
                st->m_si[k + (size_t)Sk * i] = cm.cb.m_si[k + (size_t)Sk * i];
        }
        for (int i = 0; !rc && i < 36; i++)
            st->M_ii[i] = cm.cb.M_bb[i];
        if (!rc) {
            st->phi_R_pt = cm.phi_R_pt;
            cm.phi_R_pt = NULL;
            st->phi_R_src = "CB arrays";
            rc = run_spacecraft_cb_static(st, &cm, &e);
        }
        if (rc) {
            spacecraft_free(sc);
            sc = NULL;
        }
    }
    gm_matrix_free(&K);
    gm_matrix_free(&M);
    cb_otm_free(&d);
    cb_otm_free(&a);
    cb_otm_free(&l);
    gm_cb_model_free(&cm);
    if (rc)
        return stg_fail_err(&e);
    *out = sc;
    return GMSS_OK;
}

/* ---- session 12: truncation data of a spacecraft from arrays ------------- */

GMSS_API gmss_status gmss_spacecraft_set_truncation(gmss_spacecraft *sc,
                                                    const char *components,
                                                    const double *phi_R,
                                                    const double *dtm_static)
{
    static const char fn[] = "gmss_spacecraft_set_truncation";
    if (sc_rows_check(fn, sc))
        return GMSS_E_ARG;
    if (sc->trunc)
        return stg_fail(GMSS_E_ARG, "%s: the spacecraft has its truncation "
                        "data already", fn);
    const gm_modeset *m = sc->st.scm;
    if (!m || !gm_modeset_has_shapes(m))
        return stg_fail(GMSS_E_ARG, "%s: give the shapes first "
                        "(gmss_spacecraft_set_shapes: the points the "
                        "truncation data are at)", fn);
    unsigned comps;
    if (parse_components(components, &comps))
        return GMSS_E_ARG;
    size_t np = (size_t)m->npoint, ni = popcount6(comps), bad;
    if (phi_R && !all_finite(phi_R, np * 36, &bad))
        return stg_fail(GMSS_E_ARG, "%s: phi_R[%zu][%zu][%zu] = %g (grid "
                        "%d)", fn, bad / 36, bad / 6 % 6, bad % 6, phi_R[bad],
                        (int)m->point[bad / 36].id);
    if (dtm_static && !all_finite(dtm_static, np * 6 * ni, &bad))
        return stg_fail(GMSS_E_ARG, "%s: dtm_static[%zu][%zu][%zu] = %g "
                        "(grid %d)", fn, bad / (6 * ni), bad / ni % 6,
                        bad % ni, dtm_static[bad],
                        (int)m->point[bad / (6 * ni)].id);
    double *pr = phi_R ? dup_doubles(phi_R, np * 36) : NULL;
    double *dt = dtm_static ? dup_doubles(dtm_static, np * 6 * ni) : NULL;
    if ((phi_R && !pr) || (dtm_static && !dt)) {
        free(pr);
        free(dt);
        return stg_fail(GMSS_E_NOMEM, "%s: out of memory", fn);
    }
    sc->st.phi_R_pt = pr;
    sc->st.phi_R_src = pr ? "arrays" : NULL;
    sc->st.dtm_i = dt;
    sc->comps = comps;
    set_comps(&sc->st, comps);
    sc->trunc = 1;
    return GMSS_OK;
}

GMSS_API gmss_status gmss_spacecraft_set_ltm_static(gmss_spacecraft *sc,
                                                    size_t blk,
                                                    const double *ltm_static)
{
    static const char fn[] = "gmss_spacecraft_set_ltm_static";
    if (sc_rows_check(fn, sc))
        return GMSS_E_ARG;
    if (!sc->trunc)
        return stg_fail(GMSS_E_ARG, "%s: call gmss_spacecraft_set_truncation "
                        "first (the interface components of LTM_static)",
                        fn);
    if (!ltm_static)
        return stg_fail(GMSS_E_ARG, "%s: NULL ltm_static", fn);
    gm_modeset *m = sc->st.scm;
    int nb = m ? m->nelemres : 0;
    if (blk >= (size_t)nb)
        return stg_fail(GMSS_E_ARG, "%s: element block %zu of %d (add the "
                        "elements first)", fn, blk, nb);
    run_state *st = &sc->st;
    if (st->ltm_i && blk < (size_t)st->ltm_nalloc && st->ltm_i[blk])
        return stg_fail(GMSS_E_ARG, "%s: element block %zu has its "
                        "LTM_static already", fn, blk);
    const gm_elemres *er = &m->elemres[blk];
    size_t nrow = (size_t)er->nitem * (size_t)er->ncomp;
    size_t ni = (size_t)st->ni, n = nrow * ni, bad;
    if (!all_finite(ltm_static, n, &bad))
        return stg_fail(GMSS_E_ARG, "%s: block %zu (%s): ltm_static[%zu][%zu]"
                        "[%zu] = %g (element %d)", fn, blk, er->etype,
                        bad / nrow, bad % nrow / (size_t)er->ncomp,
                        bad % (size_t)er->ncomp, ltm_static[bad],
                        (int)er->eid[bad % nrow / (size_t)er->ncomp]);
    gm_err e;
    gm_err_clear(&e);
    if (ltm_grow(st, nb, &e))
        return stg_fail_err(&e);
    /* [ni][nitem][ncomp] is the runner's (nitem*ncomp) x ni column-major */
    st->ltm_i[blk] = dup_doubles(ltm_static, n);
    if (!st->ltm_i[blk])
        return stg_fail(GMSS_E_NOMEM, "%s: out of memory", fn);
    int have = 0;
    for (int b = 0; b < st->ltm_nalloc; b++)
        have += st->ltm_i[b] != NULL;
    st->ltm_nblk = have;
    st->ltm_nmiss = nb - have;
    return GMSS_OK;
}

/* interface components of a spacecraft's truncation data: its job's, its
 * CB spec's or set_truncation's (0: none) */
static size_t sc_trunc_ni(const gmss_spacecraft *sc)
{
    if (sc->job.source || sc->cb || sc->trunc)
        return (size_t)sc->st.ni;
    return 0;
}

GMSS_API gmss_status gmss_spacecraft_truncation_info(
    const gmss_spacecraft *sc, int *has_phi_R, int *has_dtm, size_t *nltm,
    size_t *ni)
{
    if (!sc)
        return stg_fail(GMSS_E_ARG, "gmss_spacecraft_truncation_info: NULL "
                        "spacecraft");
    const run_state *st = &sc->st;
    size_t have = 0;
    for (int b = 0; st->ltm_i && b < st->ltm_nalloc; b++)
        have += st->ltm_i[b] != NULL;
    if (has_phi_R)
        *has_phi_R = st->phi_R_pt != NULL && st->scm != NULL;
    if (has_dtm)
        *has_dtm = st->dtm_i != NULL && st->scm != NULL;
    if (nltm)
        *nltm = have;
    if (ni)
        *ni = sc_trunc_ni(sc);
    return GMSS_OK;
}

GMSS_API gmss_status gmss_spacecraft_truncation_copy(
    const gmss_spacecraft *sc, size_t phi_cap, double *phi_R, size_t dtm_cap,
    double *dtm_static)
{
    static const char fn[] = "gmss_spacecraft_truncation_copy";
    if (!sc)
        return stg_fail(GMSS_E_ARG, "%s: NULL spacecraft", fn);
    const run_state *st = &sc->st;
    size_t np = st->scm ? (size_t)st->scm->npoint : 0,
           ni = sc_trunc_ni(sc);
    if ((phi_R && (!st->phi_R_pt || !np)) ||
        (dtm_static && (!st->dtm_i || !np)))
        return stg_fail(GMSS_E_NOTFOUND, "%s: the spacecraft holds no %s", fn,
                        phi_R && (!st->phi_R_pt || !np) ? "phi_R"
                                                        : "DTM_static");
    if (st->ngrid > 1)
        return stg_fail(GMSS_E_ARG, "%s: a multi-point interface's "
                        "truncation data are not in this layout", fn);
    if ((phi_R && cap_check(fn, "phi_R", phi_cap, np * 36)) ||
        (dtm_static && cap_check(fn, "dtm_static", dtm_cap, np * 6 * ni)))
        return GMSS_E_ARG;
    if (phi_R)
        memcpy(phi_R, st->phi_R_pt, np * 36 * sizeof *phi_R);
    if (dtm_static)
        memcpy(dtm_static, st->dtm_i, np * 6 * ni * sizeof *dtm_static);
    return GMSS_OK;
}

GMSS_API gmss_status gmss_spacecraft_ltm_static_copy(
    const gmss_spacecraft *sc, size_t blk, size_t cap, double *ltm_static)
{
    static const char fn[] = "gmss_spacecraft_ltm_static_copy";
    const gm_elemres *er = sc_elem(fn, sc, blk);
    if (!er)
        return GMSS_E_ARG;
    const run_state *st = &sc->st;
    if (!st->ltm_i || blk >= (size_t)st->ltm_nalloc || !st->ltm_i[blk])
        return stg_fail(GMSS_E_NOTFOUND, "%s: element block %zu (%s) has no "
                        "LTM_static", fn, blk, er->etype);
    size_t n = (size_t)er->nitem * (size_t)er->ncomp * sc_trunc_ni(sc);
    if (!ltm_static)
        return stg_fail(GMSS_E_ARG, "%s: NULL ltm_static", fn);
    if (cap_check(fn, "ltm_static", cap, n))
        return GMSS_E_ARG;
    memcpy(ltm_static, st->ltm_i[blk], n * sizeof *ltm_static);
    return GMSS_OK;
}
