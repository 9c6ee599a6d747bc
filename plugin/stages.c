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
#define stage_options(o, job, e) stage_options_(o, 0, job, e)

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
    if (!out || !lv)
        return stg_fail(GMSS_E_ARG, "gmss_recover: NULL %s",
                        out ? "LV mode set" : "out");
    gm_err e;
    gm_err_clear(&e);
    gm_job tmp;
    const gm_job *o = stage_options_(opts, 1, &tmp, &e);
    if (!o)
        return stg_fail_err(&e);
    gm_job job = *o; /* shallow: m0 is the stage's own */
    int m0 = 0, r = effective_m0(lv, o, &m0, &e);
    job.m0 = (job_m0)m0;
    run_state st;
    gm_log log;
    state_begin(&st, &job, &log, s);
    if (!r)
        r = stage_state(&st, lv, NULL, &e);
    if (!r)
        r = run_stage_recover(&st, &e);
    gmss_recovery *rc = r ? NULL : calloc(1, sizeof *rc);
    if (!r && !rc)
        r = gm_err_set(&e, GMSS_E_NOMEM, "out of memory");
    if (!r) {
        ref_init(&rc->ref);
        rc->rec = st.rec;
        rc->Psi_i = st.Psi_i;
        memset(&st.rec, 0, sizeof st.rec);
        st.Psi_i = NULL;
        rc->ni = st.ni;
        memcpy(rc->icomp, st.icomp, sizeof rc->icomp);
        memcpy(rc->M0_i, st.M0_i, sizeof rc->M0_i);
        rc->m0 = m0;
        rc->rigid_threshold_hz = o->rigid_threshold_hz;
        ref_take(&lv->ref);
        rc->lv = (gmss_lvmodes *)lv;
        *out = rc;
    }
    recover_free(&st.rec);
    free(st.Psi_i);
    stage_state_free(&st);
    job_free(&tmp);
    return r ? stg_fail_err(&e) : GMSS_OK;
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
    if (!out || !r || !h)
        return stg_fail(GMSS_E_ARG, "gmss_accelerations: NULL %s",
                        !out ? "out" : !r ? "recovery" : "history");
    if (h->C != r->lv->C)
        return stg_fail(GMSS_E_ARG, "gmss_accelerations: history %s has %d "
                        "modes, the LV mode set %d composite modes",
                        h->ev.name, h->C, r->lv->C);
    if (h->ev.initial_state == JOB_INIT_FILE)
        return stg_fail(GMSS_E_UNSUPPORTED, "gmss_accelerations: history %s: "
                        "initial_state = file is not taken by the stages: "
                        "give q and qd (their first samples)", h->ev.name);
    gm_err e;
    gm_err_clear(&e);
    gm_job tmp;
    const gm_job *o = stage_options(opts, &tmp, &e);
    if (!o)
        return stg_fail_err(&e);
    gm_job job = *o;
    run_state st;
    gm_log log;
    state_begin(&st, &job, &log, s);
    int rc = recovered_state(&st, &job, r, NULL, &e);
    st.ev = &h->ev;
    st.nt = h->nt;
    st.dt = h->dt;
    st.qdd_c = h->qdd;
    st.qd_c = h->qd;
    st.q_c = h->q;
    if (!rc)
        rc = run_event_initial_state(&st, &e); /* issue 15 */
    if (!rc)
        rc = run_stage_accel(&st, &e);
    gmss_accels *a = rc ? NULL : calloc(1, sizeof *a);
    if (!rc && !a)
        rc = gm_err_set(&e, GMSS_E_NOMEM, "out of memory");
    if (!rc) {
        ref_init(&a->ref);
        a->nt = st.nt;
        a->dt = st.dt;
        a->start = st.start;
        a->F_c = st.F_c;
        a->Qdd = st.Qdd;
        st.F_c = st.Qdd = NULL;
        ref_take(&r->ref);
        a->r = (gmss_recovery *)r;
        ref_take(&h->ref);
        a->h = (gmss_history *)h;
        *out = a;
    }
    free(st.F_c);
    free(st.Qdd);
    stage_state_free(&st);
    job_free(&tmp);
    return rc ? stg_fail_err(&e) : GMSS_OK;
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
    if (!out || !a || !sc)
        return stg_fail(GMSS_E_ARG, "gmss_srs: NULL %s",
                        !out ? "out" : !a ? "accelerations" : "spacecraft");
    gm_err e;
    gm_err_clear(&e);
    gm_job tmp;
    const gm_job *o = stage_options(opts, &tmp, &e);
    if (!o)
        return stg_fail_err(&e);
    gm_job job = *o;
    run_state st;
    gm_log log;
    state_begin(&st, &job, &log, s);
    gm_table tv, tc;
    memset(&tv, 0, sizeof tv);
    memset(&tc, 0, sizeof tc);
    int nrig = 0;
    int32_t nunder = 0;
    double xv = 0, Amax = 0;
    int rc = accel_state(&st, &job, a, sc, &e);
    if (!rc)
        rc = run_srs_v0(&st, &tv, &tc, &nrig, &xv, &Amax, &nunder, &e);
    gm_table_free(&tc);
    gmss_spectra *sp = rc ? NULL : calloc(1, sizeof *sp);
    if (!rc && !sp)
        rc = gm_err_set(&e, GMSS_E_NOMEM, "out of memory");
    if (!rc) {
        ref_init(&sp->ref);
        sp->tv = tv;
        memset(&tv, 0, sizeof tv);
        *out = sp;
    }
    gm_table_free(&tv);
    stage_state_free(&st);
    job_free(&tmp);
    return rc ? stg_fail_err(&e) : GMSS_OK;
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
        free(b);
    }
}

GMSS_API gmss_status gmss_bound(gmss_session *s, const gmss_accels *a,
                                const gmss_spacecraft *sc,
                                const gmss_options *opts, gmss_bounds **out)
{
    if (!out || !a || !sc)
        return stg_fail(GMSS_E_ARG, "gmss_bound: NULL %s",
                        !out ? "out" : !a ? "accelerations" : "spacecraft");
    gm_err e;
    gm_err_clear(&e);
    gm_job tmp;
    const gm_job *o = stage_options(opts, &tmp, &e);
    if (!o)
        return stg_fail_err(&e);
    gm_job job = *o;
    run_state st;
    gm_log log;
    state_begin(&st, &job, &log, s);
    int rc = accel_state(&st, &job, a, sc, &e);
    if (!rc)
        rc = run_load_weights(&st, &e);
    if (!rc)
        rc = run_make_cases(&st, &e);
    if (!rc)
        rc = run_stage_bound(&st, &e);
    gmss_bounds *b = rc ? NULL : calloc(1, sizeof *b);
    if (!rc && !b)
        rc = gm_err_set(&e, GMSS_E_NOMEM, "out of memory");
    if (!rc) {
        ref_init(&b->ref);
        b->res = st.res;
        b->diag = st.diag;
        b->iface = st.iface;
        b->niface = st.niface;
        b->ni = st.ni;
        memcpy(b->icomp, st.icomp, sizeof b->icomp);
        memset(&st.res, 0, sizeof st.res);
        memset(&st.diag, 0, sizeof st.diag);
        st.iface = NULL;
        *out = b;
    }
    gm_results_free(&st.res);
    bound_diag_free(&st.diag);
    free(st.iface);
    stage_state_free(&st);
    job_free(&tmp);
    return rc ? stg_fail_err(&e) : GMSS_OK;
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
