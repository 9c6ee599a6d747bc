/* gmss.c — the ABI layer: sessions, file handles, thread-local errors and
 * the plugin entry table.  Glue only: reading is io/, numerics core/. */
#include "gmss.h"

#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <strings.h>
#include <unistd.h>

#include "detect.h"
#include "error.h"
#include "modeset.h"
#include "csv.h"
#include "csv_write.h"
#include "h5msc_write.h"
#include "job.h"
#include "op2_write.h"
#include "outfile.h"
#include "punch_write.h"
#include "run.h"
#include "sample.h"
#include "sample_ini.h"
#include "sample_seed_ini.h"
#include "sample_write.h"
#include "sample_mp_write.h"

/* GMSS_PARAM_SAMPLE_VARIANT 8: the 4-grid multi-point problem
 * (io/sample_mp_write), after core/sample's variants. */
#define GMSS_SAMPLE_MULTIPOINT GM_SAMPLE_NVARIANT
#include "srs.h"
#include "stages.h"

#define STR_(x) #x
#define STR(x) STR_(x)

/* ---- errors ------------------------------------------------------------ */

static _Thread_local char last_error_[GM_ERR_MSG_MAX];

static gmss_status fail(gmss_status st, const char *fmt, ...)
{
    va_list ap;
    va_start(ap, fmt);
    vsnprintf(last_error_, sizeof last_error_, fmt, ap);
    va_end(ap);
    return st;
}

static gmss_status fail_err(const gm_err *e)
{
    snprintf(last_error_, sizeof last_error_, "%s", e->msg);
    return (gmss_status)(e->status ? e->status : GMSS_E_INTERNAL);
}

GMSS_API const char *gmss_last_error(void) { return last_error_; }

GMSS_API unsigned gmss_version(void) { return GMSS_VERSION_NUMBER; }

GMSS_API const char *gmss_version_string(void)
{
    return STR(GMSS_VERSION_MAJOR) "." STR(GMSS_VERSION_MINOR) "." STR(
        GMSS_VERSION_PATCH);
}

GMSS_API const char *gmss_status_name(gmss_status st)
{
    switch (st) {
    case GMSS_OK: return "GMSS_OK";
    case GMSS_E_ARG: return "GMSS_E_ARG";
    case GMSS_E_IO: return "GMSS_E_IO";
    case GMSS_E_FORMAT: return "GMSS_E_FORMAT";
    case GMSS_E_UNSUPPORTED: return "GMSS_E_UNSUPPORTED";
    case GMSS_E_NOMEM: return "GMSS_E_NOMEM";
    case GMSS_E_LIMIT: return "GMSS_E_LIMIT";
    case GMSS_E_NUMERIC: return "GMSS_E_NUMERIC";
    case GMSS_E_NOTFOUND: return "GMSS_E_NOTFOUND";
    case GMSS_E_STATE: return "GMSS_E_STATE";
    case GMSS_E_CANCELLED: return "GMSS_E_CANCELLED";
    case GMSS_E_INTERNAL: return "GMSS_E_INTERNAL";
    }
    return "unknown";
}

/* ---- sessions ---------------------------------------------------------- */

struct gmss_session {
    int64_t threads;
    int64_t log_level;
    int64_t verify;
    int64_t run_stop;
    int64_t sample_variant;
    gmss_log_fn log_fn;
    void *log_user;
    gmss_progress_fn progress_fn;
    void *progress_user;
    gm_read_opts read;
    char *summary; /* JSON of the last run (gmss_demo) */
    gm_outreg outreg; /* private directories of the running call
                         (io/outfile.h; gmss_session_interrupt) */
    /* [outputs] overrides of gmss_run_job (gmss_session_set_outputs) */
    char *out_dir, *out_basename;
    int out_force; /* -1: the job's */
};

struct gmss_file {
    gm_file f;
};

/* level filter between the library's gm_log and the host's callback */
static void session_log_bridge(void *user, int level, const char *msg)
{
    const gmss_session *s = user;
    if (s->log_fn && level <= s->log_level)
        s->log_fn(s->log_user, level, msg);
}

GMSS_API gmss_status gmss_session_create(gmss_session **out)
{
    if (!out)
        return fail(GMSS_E_ARG, "gmss_session_create: out is NULL");
    gmss_session *s = calloc(1, sizeof *s);
    if (!s)
        return fail(GMSS_E_NOMEM, "gmss_session_create: out of memory");
    s->threads = 0;
    s->log_level = GMSS_LOG_NOTICE;
    s->out_force = -1;
    gm_read_opts_default(&s->read);
    gm_outreg_init(&s->outreg);
    s->read.log.fn = session_log_bridge;
    s->read.log.user = s;
    *out = s;
    return GMSS_OK;
}

GMSS_API void gmss_session_destroy(gmss_session *s)
{
    if (!s)
        return;
    free(s->summary);
    gm_outreg_destroy(&s->outreg);
    free(s->out_dir);
    free(s->out_basename);
    free(s);
}

GMSS_API gmss_status gmss_session_interrupt(gmss_session *s)
{
    if (!s)
        return fail(GMSS_E_ARG, "gmss_session_interrupt: NULL session");
    gm_outreg_interrupt(&s->outreg);
    return GMSS_OK;
}

/* ---- calls that write files (issue #21) ------------------------------------
 * Each runs with the session's registry as this thread's current one, so
 * that gmss_session_interrupt (from another thread) can remove the
 * temporaries it makes; an interrupted call reports GMSS_E_CANCELLED. */

static gm_outreg *writing_begin(gmss_session *s)
{
    gm_outreg *prev = gm_outreg_enter(&s->outreg);
    if (prev != &s->outreg)
        gm_outreg_reset(&s->outreg); /* the outermost call of the session */
    return prev;
}

static gmss_status writing_end(gmss_session *s, gm_outreg *prev,
                               gmss_status st)
{
    gm_outreg_leave(prev);
    if (st && prev != &s->outreg) {
        pthread_mutex_lock(&s->outreg.mu);
        int intr = s->outreg.interrupted;
        pthread_mutex_unlock(&s->outreg.mu);
        if (intr) {
            char why[GM_ERR_MSG_MAX];
            snprintf(why, sizeof why, "%s", last_error_);
            return fail(GMSS_E_CANCELLED, "interrupted "
                        "(gmss_session_interrupt): the call's temporary "
                        "files are removed and none of its outputs was "
                        "written (%.600s)", why);
        }
    }
    return st;
}

typedef struct param_spec {
    gmss_param key;
    const char *name;
    int64_t lo, hi;
} param_spec;

static const param_spec params_[] = {
    {GMSS_PARAM_THREADS, "GMSS_PARAM_THREADS", 0, 1024},
    {GMSS_PARAM_LOG_LEVEL, "GMSS_PARAM_LOG_LEVEL", GMSS_LOG_ERROR,
     GMSS_LOG_DEBUG},
    {GMSS_PARAM_VERIFY, "GMSS_PARAM_VERIFY", 0, 1},
    {GMSS_PARAM_RUN_STOP, "GMSS_PARAM_RUN_STOP", 0, 3},
    {GMSS_PARAM_SAMPLE_VARIANT, "GMSS_PARAM_SAMPLE_VARIANT", 0,
     GMSS_SAMPLE_MULTIPOINT},
    {GMSS_PARAM_READ_SUBCASE, "GMSS_PARAM_READ_SUBCASE", 0, INT32_MAX},
    {GMSS_PARAM_READ_SHAPES, "GMSS_PARAM_READ_SHAPES", 0, 1},
    {GMSS_PARAM_READ_ELEMENTS, "GMSS_PARAM_READ_ELEMENTS", 0, 1},
    {GMSS_PARAM_READ_MATRICES, "GMSS_PARAM_READ_MATRICES", 0, 1},
    {GMSS_PARAM_READ_INVENTORY, "GMSS_PARAM_READ_INVENTORY", 0, 1},
};

static int64_t *param_slot(gmss_session *s, gmss_param key)
{
    switch (key) {
    case GMSS_PARAM_THREADS: return &s->threads;
    case GMSS_PARAM_LOG_LEVEL: return &s->log_level;
    case GMSS_PARAM_VERIFY: return &s->verify;
    case GMSS_PARAM_RUN_STOP: return &s->run_stop;
    case GMSS_PARAM_SAMPLE_VARIANT: return &s->sample_variant;
    default: break;
    }
    return NULL;
}

static int32_t *read_slot(gmss_session *s, gmss_param key)
{
    switch (key) {
    case GMSS_PARAM_READ_SUBCASE: return &s->read.subcase;
    case GMSS_PARAM_READ_SHAPES: return &s->read.want_shapes;
    case GMSS_PARAM_READ_ELEMENTS: return &s->read.want_elements;
    case GMSS_PARAM_READ_MATRICES: return &s->read.want_matrices;
    case GMSS_PARAM_READ_INVENTORY: return &s->read.inventory;
    default: break;
    }
    return NULL;
}

static const param_spec *find_param(gmss_param key)
{
    for (size_t i = 0; i < sizeof params_ / sizeof params_[0]; i++)
        if (params_[i].key == key)
            return &params_[i];
    return NULL;
}

GMSS_API gmss_status gmss_session_set_param(gmss_session *s, gmss_param key,
                                            int64_t value)
{
    if (!s)
        return fail(GMSS_E_ARG, "gmss_session_set_param: session is NULL");
    const param_spec *p = find_param(key);
    if (!p)
        return fail(GMSS_E_ARG, "gmss_session_set_param: unknown key %d",
                    (int)key);
    if (value < p->lo || value > p->hi)
        return fail(GMSS_E_ARG,
                    "gmss_session_set_param: %s = %lld out of range "
                    "[%lld, %lld]",
                    p->name, (long long)value, (long long)p->lo,
                    (long long)p->hi);
    int64_t *slot = param_slot(s, key);
    if (slot)
        *slot = value;
    else
        *read_slot(s, key) = (int32_t)value;
    return GMSS_OK;
}

GMSS_API gmss_status gmss_session_get_param(const gmss_session *s,
                                            gmss_param key, int64_t *value)
{
    if (!s || !value)
        return fail(GMSS_E_ARG, "gmss_session_get_param: NULL argument");
    if (!find_param(key))
        return fail(GMSS_E_ARG, "gmss_session_get_param: unknown key %d",
                    (int)key);
    gmss_session *ms = (gmss_session *)s; /* slots are only read here */
    int64_t *slot = param_slot(ms, key);
    *value = slot ? *slot : (int64_t)*read_slot(ms, key);
    return GMSS_OK;
}

GMSS_API gmss_status gmss_session_set_log(gmss_session *s, gmss_log_fn fn,
                                          void *user)
{
    if (!s)
        return fail(GMSS_E_ARG, "gmss_session_set_log: session is NULL");
    s->log_fn = fn;
    s->log_user = user;
    return GMSS_OK;
}

GMSS_API gmss_status gmss_session_set_progress(gmss_session *s,
                                               gmss_progress_fn fn,
                                               void *user)
{
    if (!s)
        return fail(GMSS_E_ARG, "gmss_session_set_progress: session is NULL");
    s->progress_fn = fn;
    s->progress_user = user;
    return GMSS_OK;
}

/* ---- files ---------------------------------------------------------------- */

/* Element blocks whose values are float-stored (gm_elemres.value32, as
 * gm_elemres_narrow leaves a 32-bit OP2's forces) made double: the
 * pointer getters (gmss_elemres_values, gmss_resultset_elem) hand out
 * const double *, which must never be NULL for a block that has values.
 * No reader narrows today (gmss run does, on its own copy); this keeps the
 * getters right if one does.  GMSS_E_NOMEM (the block unchanged). */
static int elemres_widen(gm_elemres *r, gm_err *e)
{
    if (r->value || !r->value32)
        return GMSS_OK;
    size_t n = (size_t)r->nmode * (size_t)r->nitem * (size_t)r->ncomp;
    double *v = gm_calloc_array(n ? n : 1, sizeof *v);
    if (!v)
        return gm_err_set(e, GMSS_E_NOMEM, "element results %s %s: out of "
                          "memory for %zu values", r->table, r->etype, n);
    for (size_t i = 0; i < n; i++)
        v[i] = gm_elemres_at(r, i);
    free(r->value32);
    free(r->scale32);
    r->value32 = NULL;
    r->scale32 = NULL;
    r->value = v;
    return GMSS_OK;
}

static int file_widen_elems(gm_file *f, gm_err *e)
{
    for (int32_t s = 0; s < f->nset; s++)
        for (int32_t b = 0; b < f->set[s].nelemres; b++)
            if (elemres_widen(&f->set[s].elemres[b], e))
                return e->status;
    for (int32_t s = 0; f->results && s < f->results->nset; s++)
        for (int32_t b = 0; b < f->results->set[s].nelemres; b++)
            if (elemres_widen(&f->results->set[s].elemres[b], e))
                return e->status;
    return GMSS_OK;
}

/* A block with values but no double array (float-stored, not widened):
 * the pointer getters refuse it rather than return NULL as the values. */
static gmss_status need_double_values(const gm_elemres *r, const char *fn)
{
    if (r->value || (size_t)r->nitem * (size_t)r->ncomp == 0 || r->nmode == 0)
        return GMSS_OK;
    return fail(GMSS_E_UNSUPPORTED, "%s: %s %s: values held as floats; "
                "read them with the _copy getter", fn, r->table, r->etype);
}

GMSS_API gmss_status gmss_file_read(gmss_session *s, const char *path,
                                    gmss_file **out)
{
    if (out)
        *out = NULL;
    if (!s || !path || !out)
        return fail(GMSS_E_ARG, "gmss_file_read: NULL argument");
    gmss_file *h = calloc(1, sizeof *h);
    if (!h)
        return fail(GMSS_E_NOMEM, "gmss_file_read: out of memory");
    if (s->progress_fn && s->progress_fn(s->progress_user, "read", 0.0)) {
        free(h);
        return fail(GMSS_E_CANCELLED, "%s: reading cancelled by the host",
                    path);
    }
    gm_err e;
    gm_err_clear(&e);
    gm_read_opts ro = s->read;
    ro.want_results = 1; /* result sets too (gmss_resultset_*) */
    ro.threads = (int32_t)s->threads; /* the session's thread cap */
    int st = gm_read_any(path, &ro, &h->f, &e);
    if (!st && (st = file_widen_elems(&h->f, &e)))
        gm_file_free(&h->f);
    if (st) {
        free(h);
        return fail_err(&e);
    }
    if (s->progress_fn && s->progress_fn(s->progress_user, "read", 1.0)) {
        gm_file_free(&h->f);
        free(h);
        return fail(GMSS_E_CANCELLED, "%s: reading cancelled by the host",
                    path);
    }
    *out = h;
    return GMSS_OK;
}

GMSS_API void gmss_file_destroy(gmss_file *h)
{
    if (!h)
        return;
    gm_file_free(&h->f);
    free(h);
}

#define NEED(cond, fn)                                                        \
    do {                                                                      \
        if (!(cond))                                                          \
            return fail(GMSS_E_ARG, "%s: NULL argument", fn);                 \
    } while (0)

GMSS_API gmss_status gmss_file_format(const gmss_file *h, const char **format,
                                      const char **variant, int *big_endian,
                                      int *word_bytes)
{
    NEED(h, "gmss_file_format");
    if (format)
        *format = h->f.format;
    if (variant)
        *variant = h->f.variant;
    if (big_endian)
        *big_endian = h->f.big_endian;
    if (word_bytes)
        *word_bytes = h->f.word_bytes;
    return GMSS_OK;
}

GMSS_API gmss_status gmss_file_table_count(const gmss_file *h, size_t *n)
{
    NEED(h && n, "gmss_file_table_count");
    *n = (size_t)h->f.ntable;
    return GMSS_OK;
}

static gmss_status index_check(size_t idx, int32_t n, const char *fn,
                               const char *what)
{
    if (idx >= (size_t)(n < 0 ? 0 : n))
        return fail(GMSS_E_ARG, "%s: %s index %zu out of range (%d present)",
                    fn, what, idx, (int)n);
    return GMSS_OK;
}

GMSS_API gmss_status gmss_file_table(const gmss_file *h, size_t idx,
                                     const char **name, int64_t *offset,
                                     int64_t *size, const char **what)
{
    NEED(h, "gmss_file_table");
    gmss_status st = index_check(idx, h->f.ntable, "gmss_file_table", "table");
    if (st)
        return st;
    const gm_table_info *t = &h->f.table[idx];
    if (name)
        *name = t->name;
    if (offset)
        *offset = t->offset;
    if (size)
        *size = t->size;
    if (what)
        *what = t->what;
    return GMSS_OK;
}

GMSS_API gmss_status gmss_file_notice_count(const gmss_file *h, size_t *n)
{
    NEED(h && n, "gmss_file_notice_count");
    *n = (size_t)h->f.nnotice;
    return GMSS_OK;
}

GMSS_API gmss_status gmss_file_notice(const gmss_file *h, size_t idx,
                                      const char **text)
{
    NEED(h && text, "gmss_file_notice");
    gmss_status st =
        index_check(idx, h->f.nnotice, "gmss_file_notice", "notice");
    if (st)
        return st;
    *text = h->f.notice[idx];
    return GMSS_OK;
}

GMSS_API gmss_status gmss_file_subcase_count(const gmss_file *h, size_t *n)
{
    NEED(h && n, "gmss_file_subcase_count");
    *n = (size_t)h->f.nset;
    return GMSS_OK;
}

GMSS_API gmss_status gmss_file_subcase_id(const gmss_file *h, size_t idx,
                                          int32_t *subcase)
{
    NEED(h && subcase, "gmss_file_subcase_id");
    gmss_status st =
        index_check(idx, h->f.nset, "gmss_file_subcase_id", "subcase");
    if (st)
        return st;
    *subcase = h->f.set[idx].subcase;
    return GMSS_OK;
}

/* subcase 0 = the first set */
static gmss_status get_set(const gmss_file *h, int32_t subcase,
                           const gm_modeset **out, const char *fn)
{
    if (!h)
        return fail(GMSS_E_ARG, "%s: file is NULL", fn);
    if (h->f.nset == 0)
        return fail(GMSS_E_NOTFOUND, "%s: %s holds no modes", fn, h->f.path);
    const gm_modeset *m =
        subcase == 0 ? &h->f.set[0] : gm_file_find_set(&h->f, subcase);
    if (!m) {
        char list[256] = "";
        size_t len = 0;
        for (int32_t i = 0; i < h->f.nset && len + 16 < sizeof list; i++)
            len += (size_t)snprintf(list + len, sizeof list - len, "%s%d",
                                    i ? ", " : "", h->f.set[i].subcase);
        return fail(GMSS_E_NOTFOUND, "%s: %s has no subcase %d (subcases: %s)",
                    fn, h->f.path, subcase, list);
    }
    *out = m;
    return GMSS_OK;
}

/* Complex eigenvectors (the OP2 reader keeps their real parts, for the
 * inventory) are not real modes: refused where real modes are meant — the
 * mode list and convert (issue 19: a conjugate pair became two identical
 * real modes, 1.2338 Hz twice, written out as real modes). */
static gmss_status refuse_complex(const gm_modeset *m, const char *path,
                                  const char *fn)
{
    if (!m->complex_part)
        return GMSS_OK;
    return fail(GMSS_E_UNSUPPORTED, "%s: %s subcase %d holds complex "
                "eigenvectors (only their real parts were read; a conjugate "
                "pair would be two identical real modes); gmss lists and "
                "writes real normal modes only (SOL 103)", fn, path,
                (int)m->subcase);
}

GMSS_API gmss_status gmss_modes_title(const gmss_file *h, int32_t subcase,
                                      const char **title)
{
    const gm_modeset *m;
    gmss_status st = get_set(h, subcase, &m, "gmss_modes_title");
    if (st)
        return st;
    NEED(title, "gmss_modes_title");
    *title = m->title;
    return GMSS_OK;
}

GMSS_API gmss_status gmss_modes_count(const gmss_file *h, int32_t subcase,
                                      size_t *n)
{
    const gm_modeset *m;
    gmss_status st = get_set(h, subcase, &m, "gmss_modes_count");
    if (!st)
        st = refuse_complex(m, h->f.path, "gmss_modes_count");
    if (st)
        return st;
    NEED(n, "gmss_modes_count");
    *n = (size_t)m->nmode;
    return GMSS_OK;
}

GMSS_API gmss_status gmss_modes_get(const gmss_file *h, int32_t subcase,
                                    size_t cap, int32_t *id,
                                    double *eigenvalue, double *radians,
                                    double *cycles, double *genmass)
{
    const gm_modeset *m;
    gmss_status st = get_set(h, subcase, &m, "gmss_modes_get");
    if (!st)
        st = refuse_complex(m, h->f.path, "gmss_modes_get");
    if (st)
        return st;
    size_t n = (size_t)m->nmode < cap ? (size_t)m->nmode : cap;
    for (size_t k = 0; k < n; k++) {
        const gm_mode *md = &m->mode[k];
        if (id)
            id[k] = md->id;
        if (eigenvalue)
            eigenvalue[k] = md->eigenvalue;
        if (radians)
            radians[k] = md->radians;
        if (cycles)
            cycles[k] = md->cycles;
        if (genmass)
            genmass[k] = md->genmass;
    }
    return GMSS_OK;
}

GMSS_API gmss_status gmss_points_count(const gmss_file *h, int32_t subcase,
                                       size_t *n)
{
    const gm_modeset *m;
    gmss_status st = get_set(h, subcase, &m, "gmss_points_count");
    if (st)
        return st;
    NEED(n, "gmss_points_count");
    *n = (size_t)m->npoint;
    return GMSS_OK;
}

GMSS_API gmss_status gmss_points_get(const gmss_file *h, int32_t subcase,
                                     size_t cap, int32_t *id, int32_t *kind,
                                     int32_t *cd)
{
    const gm_modeset *m;
    gmss_status st = get_set(h, subcase, &m, "gmss_points_get");
    if (st)
        return st;
    size_t n = (size_t)m->npoint < cap ? (size_t)m->npoint : cap;
    for (size_t k = 0; k < n; k++) {
        if (id)
            id[k] = m->point[k].id;
        if (kind)
            kind[k] = m->point[k].kind;
        if (cd)
            cd[k] = m->point[k].cd;
    }
    return GMSS_OK;
}

GMSS_API gmss_status gmss_shape_get(const gmss_file *h, int32_t subcase,
                                    int32_t mode_id, int32_t point_id,
                                    double out[6])
{
    const gm_modeset *m;
    gmss_status st = get_set(h, subcase, &m, "gmss_shape_get");
    if (st)
        return st;
    NEED(out, "gmss_shape_get");
    if (!gm_modeset_has_shapes(m))
        return fail(GMSS_E_NOTFOUND,
                    "gmss_shape_get: %s subcase %d has no mode shapes "
                    "(or they were not loaded)",
                    h->f.path, m->subcase);
    int32_t k = -1;
    for (int32_t i = 0; i < m->nmode; i++)
        if (m->mode[i].id == mode_id) {
            k = i;
            break;
        }
    if (k < 0)
        return fail(GMSS_E_NOTFOUND,
                    "gmss_shape_get: %s subcase %d has no mode %d "
                    "(modes %d..%d)",
                    h->f.path, m->subcase, mode_id,
                    m->nmode ? m->mode[0].id : 0,
                    m->nmode ? m->mode[m->nmode - 1].id : 0);
    int32_t p = gm_modeset_point_index(m, point_id);
    if (p < 0)
        return fail(GMSS_E_NOTFOUND,
                    "gmss_shape_get: %s subcase %d has no point %d", h->f.path,
                    m->subcase, point_id);
    gm_shape_copy(m, ((size_t)k * (size_t)m->npoint + (size_t)p) * 6, 6, out);
    return GMSS_OK;
}

/* ---- element results ---------------------------------------------------- */

GMSS_API gmss_status gmss_elemres_count(const gmss_file *h, int32_t subcase,
                                        size_t *n)
{
    const gm_modeset *m;
    gmss_status st = get_set(h, subcase, &m, "gmss_elemres_count");
    if (st)
        return st;
    NEED(n, "gmss_elemres_count");
    *n = (size_t)m->nelemres;
    return GMSS_OK;
}

static gmss_status get_block(const gmss_file *h, int32_t subcase, size_t idx,
                             const gm_elemres **out, const char *fn)
{
    const gm_modeset *m;
    gmss_status st = get_set(h, subcase, &m, fn);
    if (st)
        return st;
    st = index_check(idx, m->nelemres, fn, "element-result block");
    if (st)
        return st;
    *out = &m->elemres[idx];
    return GMSS_OK;
}

GMSS_API gmss_status gmss_elemres_info(const gmss_file *h, int32_t subcase,
                                       size_t idx, const char **table,
                                       const char **etype, int32_t *kind,
                                       int32_t *ncomp, int64_t *nitem)
{
    const gm_elemres *r;
    gmss_status st = get_block(h, subcase, idx, &r, "gmss_elemres_info");
    if (st)
        return st;
    if (table)
        *table = r->table;
    if (etype)
        *etype = r->etype;
    if (kind)
        *kind = r->kind;
    if (ncomp)
        *ncomp = r->ncomp;
    if (nitem)
        *nitem = r->nitem;
    return GMSS_OK;
}

GMSS_API gmss_status gmss_elemres_component(const gmss_file *h,
                                            int32_t subcase, size_t idx,
                                            int32_t comp, const char **name)
{
    const gm_elemres *r;
    gmss_status st = get_block(h, subcase, idx, &r, "gmss_elemres_component");
    if (st)
        return st;
    NEED(name, "gmss_elemres_component");
    if (comp < 0 || comp >= r->ncomp)
        return fail(GMSS_E_ARG,
                    "gmss_elemres_component: component %d out of range "
                    "(%d present)",
                    comp, r->ncomp);
    *name = r->comp[comp];
    return GMSS_OK;
}

GMSS_API gmss_status gmss_elemres_values(const gmss_file *h, int32_t subcase,
                                         size_t idx, size_t mode_index,
                                         const int32_t **eid,
                                         const int32_t **sub,
                                         const double **values)
{
    const gm_elemres *r;
    gmss_status st = get_block(h, subcase, idx, &r, "gmss_elemres_values");
    if (st)
        return st;
    st = index_check(mode_index, r->nmode, "gmss_elemres_values", "mode");
    if (st)
        return st;
    if (eid)
        *eid = r->eid;
    if (sub)
        *sub = r->sub;
    if (values && (st = need_double_values(r, "gmss_elemres_values")))
        return st;
    if (values)
        *values = r->value ? r->value + mode_index * (size_t)r->nitem
                                            * (size_t)r->ncomp
                           : NULL;
    return GMSS_OK;
}

/* ---- result sets ------------------------------------------------------------ */

static gmss_status get_rset(const gmss_file *h, size_t idx,
                            const gm_resultset **out, const char *fn)
{
    if (!h)
        return fail(GMSS_E_ARG, "%s: file is NULL", fn);
    int32_t n = h->f.results ? h->f.results->nset : 0;
    gmss_status st = index_check(idx, n, fn, "result set");
    if (st)
        return st;
    *out = &h->f.results->set[idx];
    return GMSS_OK;
}

GMSS_API gmss_status gmss_resultset_count(const gmss_file *h, size_t *n)
{
    NEED(h && n, "gmss_resultset_count");
    *n = h->f.results ? (size_t)h->f.results->nset : 0;
    return GMSS_OK;
}

GMSS_API gmss_status gmss_resultset_info(const gmss_file *h, size_t idx,
                                         int32_t *subcase, const char **title,
                                         const char **subtitle,
                                         const char **label, size_t *ngrid,
                                         size_t *nelem)
{
    const gm_resultset *r = NULL;
    gmss_status st = get_rset(h, idx, &r, "gmss_resultset_info");
    if (st)
        return st;
    if (subcase)
        *subcase = r->subcase;
    if (title)
        *title = r->title;
    if (subtitle)
        *subtitle = r->subtitle;
    if (label)
        *label = r->label;
    if (ngrid)
        *ngrid = (size_t)r->ngridres;
    if (nelem)
        *nelem = (size_t)r->nelemres;
    return GMSS_OK;
}

GMSS_API gmss_status gmss_resultset_grid(const gmss_file *h, size_t idx,
                                         size_t g, int32_t *quantity,
                                         size_t *npoint, const double **values)
{
    const gm_resultset *r = NULL;
    gmss_status st = get_rset(h, idx, &r, "gmss_resultset_grid");
    if (!st)
        st = index_check(g, r->ngridres, "gmss_resultset_grid",
                         "grid quantity");
    if (st)
        return st;
    const gm_gridres *gr = &r->gridres[g];
    if (quantity)
        *quantity = gr->quantity;
    if (npoint)
        *npoint = (size_t)gr->npoint;
    if (values)
        *values = gr->value;
    return GMSS_OK;
}

GMSS_API gmss_status gmss_resultset_grid_points(const gmss_file *h,
                                                size_t idx, size_t g,
                                                size_t cap, int32_t *id,
                                                int32_t *kind)
{
    const gm_resultset *r = NULL;
    gmss_status st = get_rset(h, idx, &r, "gmss_resultset_grid_points");
    if (!st)
        st = index_check(g, r->ngridres, "gmss_resultset_grid_points",
                         "grid quantity");
    if (st)
        return st;
    const gm_gridres *gr = &r->gridres[g];
    if (cap < (size_t)gr->npoint)
        return fail(GMSS_E_ARG, "gmss_resultset_grid_points: cap %zu < %d "
                    "points", cap, gr->npoint);
    for (int32_t i = 0; i < gr->npoint; i++) {
        if (id)
            id[i] = gr->point[i].id;
        if (kind)
            kind[i] = gr->point[i].kind;
    }
    return GMSS_OK;
}

GMSS_API gmss_status gmss_resultset_elem(const gmss_file *h, size_t idx,
                                         size_t b, const char **table,
                                         const char **etype, int32_t *kind,
                                         int32_t *ncomp, int64_t *nitem,
                                         const int32_t **eid,
                                         const int32_t **sub,
                                         const double **values)
{
    const gm_resultset *r = NULL;
    gmss_status st = get_rset(h, idx, &r, "gmss_resultset_elem");
    if (!st)
        st = index_check(b, r->nelemres, "gmss_resultset_elem",
                         "element-result block");
    if (st)
        return st;
    const gm_elemres *er = &r->elemres[b];
    if (values && (st = need_double_values(er, "gmss_resultset_elem")))
        return st;
    if (table)
        *table = er->table;
    if (etype)
        *etype = er->etype;
    if (kind)
        *kind = er->kind;
    if (ncomp)
        *ncomp = er->ncomp;
    if (nitem)
        *nitem = er->nitem;
    if (eid)
        *eid = er->eid;
    if (sub)
        *sub = er->sub;
    if (values)
        *values = er->value;
    return GMSS_OK;
}

GMSS_API gmss_status gmss_resultset_elem_component(const gmss_file *h,
                                                   size_t idx, size_t b,
                                                   int32_t comp,
                                                   const char **name)
{
    const gm_resultset *r = NULL;
    gmss_status st = get_rset(h, idx, &r, "gmss_resultset_elem_component");
    if (!st)
        st = index_check(b, r->nelemres, "gmss_resultset_elem_component",
                         "element-result block");
    if (st)
        return st;
    NEED(name, "gmss_resultset_elem_component");
    const gm_elemres *er = &r->elemres[b];
    if (comp < 0 || comp >= er->ncomp)
        return fail(GMSS_E_ARG, "gmss_resultset_elem_component: component %d "
                    "out of range (%d present)", comp, er->ncomp);
    *name = er->comp[comp];
    return GMSS_OK;
}

/* ---- bulk getters (caller buffers, issue 18) ------------------------------ */

/* A caller's array of cap elements must hold need: GMSS_E_ARG otherwise. */
static gmss_status cap_check(size_t cap, size_t need, const char *fn,
                             const char *what)
{
    if (cap < need)
        return fail(GMSS_E_ARG, "%s: %s holds %zu elements, the block needs "
                    "%zu", fn, what, cap, need);
    return GMSS_OK;
}

GMSS_API gmss_status gmss_shapes_copy(const gmss_file *h, int32_t subcase,
                                      size_t mode_first, size_t mode_count,
                                      size_t cap, double *out)
{
    static const char fn[] = "gmss_shapes_copy";
    const gm_modeset *m;
    gmss_status st = get_set(h, subcase, &m, fn);
    if (st)
        return st;
    size_t nmode = (size_t)m->nmode;
    if (mode_first > nmode || mode_count > nmode - mode_first)
        return fail(GMSS_E_ARG, "%s: %s subcase %d: modes at positions %zu "
                    "+ %zu beyond its %zu modes", fn, h->f.path, m->subcase,
                    mode_first, mode_count, nmode);
    if (!gm_modeset_has_shapes(m))
        return fail(GMSS_E_NOTFOUND, "%s: %s subcase %d has no mode shapes "
                    "(or they were not loaded)", fn, h->f.path, m->subcase);
    if (mode_count == 0)
        return GMSS_OK;
    NEED(out, fn);
    /* nmode * npoint * 6 values are held in memory: the product fits */
    size_t per_mode = (size_t)m->npoint * 6;
    st = cap_check(cap, mode_count * per_mode, fn, "out");
    if (st)
        return st;
    gm_shape_copy(m, mode_first * per_mode, mode_count * per_mode, out);
    return GMSS_OK;
}

GMSS_API gmss_status gmss_shape_point_copy(const gmss_file *h,
                                           int32_t subcase, int32_t point_id,
                                           size_t cap, double *out)
{
    static const char fn[] = "gmss_shape_point_copy";
    const gm_modeset *m;
    gmss_status st = get_set(h, subcase, &m, fn);
    if (st)
        return st;
    NEED(out, fn);
    if (!gm_modeset_has_shapes(m))
        return fail(GMSS_E_NOTFOUND, "%s: %s subcase %d has no mode shapes "
                    "(or they were not loaded)", fn, h->f.path, m->subcase);
    int32_t p = gm_modeset_point_index(m, point_id);
    if (p < 0)
        return fail(GMSS_E_NOTFOUND, "%s: %s subcase %d has no point %d", fn,
                    h->f.path, m->subcase, point_id);
    size_t per_mode = (size_t)m->npoint * 6;
    st = cap_check(cap, (size_t)m->nmode * 6, fn, "out");
    if (st)
        return st;
    for (int32_t k = 0; k < m->nmode; k++)
        gm_shape_copy(m, (size_t)k * per_mode + (size_t)p * 6, 6,
                      out + (size_t)k * 6);
    return GMSS_OK;
}

/* eid / sub / values of one gm_elemres block with nmode modes */
static gmss_status elem_block_copy(const gm_elemres *r, size_t nmode,
                                   size_t item_cap, int32_t *eid,
                                   int32_t *sub, size_t value_cap,
                                   double *values, const char *fn)
{
    size_t nitem = (size_t)r->nitem;
    size_t nval = nmode * nitem * (size_t)r->ncomp;
    gmss_status st = GMSS_OK;
    if (eid)
        st = cap_check(item_cap, nitem, fn, "eid");
    if (!st && sub)
        st = cap_check(item_cap, nitem, fn, "sub");
    if (!st && values)
        st = cap_check(value_cap, nval, fn, "values");
    if (st)
        return st;
    if (eid && nitem)
        memcpy(eid, r->eid, nitem * sizeof *eid);
    if (sub && nitem)
        memcpy(sub, r->sub, nitem * sizeof *sub);
    if (values && nval && r->value)
        memcpy(values, r->value, nval * sizeof *values);
    else if (values && nval) /* float-stored: each value widened */
        for (size_t i = 0; i < nval; i++)
            values[i] = gm_elemres_at(r, i);
    return GMSS_OK;
}

GMSS_API gmss_status gmss_elemres_copy(const gmss_file *h, int32_t subcase,
                                       size_t idx, size_t item_cap,
                                       int32_t *eid, int32_t *sub,
                                       size_t value_cap, double *values)
{
    static const char fn[] = "gmss_elemres_copy";
    const gm_elemres *r;
    gmss_status st = get_block(h, subcase, idx, &r, fn);
    if (st)
        return st;
    return elem_block_copy(r, (size_t)r->nmode, item_cap, eid, sub,
                           value_cap, values, fn);
}

GMSS_API gmss_status gmss_resultset_grid_copy(const gmss_file *h, size_t idx,
                                              size_t g, size_t point_cap,
                                              int32_t *id, int32_t *kind,
                                              size_t value_cap,
                                              double *values)
{
    static const char fn[] = "gmss_resultset_grid_copy";
    const gm_resultset *r = NULL;
    gmss_status st = get_rset(h, idx, &r, fn);
    if (!st)
        st = index_check(g, r->ngridres, fn, "grid quantity");
    if (st)
        return st;
    const gm_gridres *gr = &r->gridres[g];
    size_t np = (size_t)gr->npoint;
    if (id)
        st = cap_check(point_cap, np, fn, "id");
    if (!st && kind)
        st = cap_check(point_cap, np, fn, "kind");
    if (!st && values)
        st = cap_check(value_cap, np * 6, fn, "values");
    if (st)
        return st;
    for (size_t i = 0; i < np; i++) {
        if (id)
            id[i] = gr->point[i].id;
        if (kind)
            kind[i] = gr->point[i].kind;
    }
    if (values && np)
        memcpy(values, gr->value, np * 6 * sizeof *values);
    return GMSS_OK;
}

GMSS_API gmss_status gmss_resultset_elem_copy(const gmss_file *h, size_t idx,
                                              size_t b, size_t item_cap,
                                              int32_t *eid, int32_t *sub,
                                              size_t value_cap,
                                              double *values)
{
    static const char fn[] = "gmss_resultset_elem_copy";
    const gm_resultset *r = NULL;
    gmss_status st = get_rset(h, idx, &r, fn);
    if (!st)
        st = index_check(b, r->nelemres, fn, "element-result block");
    if (st)
        return st;
    /* a result set's element blocks hold one "mode": the bound */
    return elem_block_copy(&r->elemres[b], 1, item_cap, eid, sub, value_cap,
                           values, fn);
}

/* ---- geometry, mass, matrices, series ------------------------------------ */

GMSS_API gmss_status gmss_grid_count(const gmss_file *h, size_t *n)
{
    NEED(h && n, "gmss_grid_count");
    *n = (size_t)h->f.ngrid;
    return GMSS_OK;
}

GMSS_API gmss_status gmss_grid_get(const gmss_file *h, size_t idx,
                                   int32_t *id, int32_t *cp, int32_t *cd,
                                   double x[3])
{
    NEED(h, "gmss_grid_get");
    gmss_status st = index_check(idx, h->f.ngrid, "gmss_grid_get", "grid");
    if (st)
        return st;
    const gm_grid *g = &h->f.grid[idx];
    if (id)
        *id = g->id;
    if (cp)
        *cp = g->cp;
    if (cd)
        *cd = g->cd;
    if (x)
        memcpy(x, g->x, sizeof g->x);
    return GMSS_OK;
}

GMSS_API gmss_status gmss_gpwg_get(const gmss_file *h, double mo[36],
                                   int32_t *ref_point)
{
    NEED(h, "gmss_gpwg_get");
    if (!h->f.gpwg.present)
        return fail(GMSS_E_NOTFOUND,
                    "gmss_gpwg_get: %s has no grid point weight generator "
                    "output (OGPWG)",
                    h->f.path);
    if (mo)
        memcpy(mo, h->f.gpwg.mo, sizeof h->f.gpwg.mo);
    if (ref_point)
        *ref_point = h->f.gpwg.ref_point;
    return GMSS_OK;
}

GMSS_API gmss_status gmss_matrix_count(const gmss_file *h, size_t *n)
{
    NEED(h && n, "gmss_matrix_count");
    *n = (size_t)h->f.nmatrix;
    return GMSS_OK;
}

GMSS_API gmss_status gmss_matrix_info(const gmss_file *h, size_t idx,
                                      const char **name, int32_t *nrow,
                                      int32_t *ncol, int64_t *nnz,
                                      int32_t *form)
{
    NEED(h, "gmss_matrix_info");
    gmss_status st =
        index_check(idx, h->f.nmatrix, "gmss_matrix_info", "matrix");
    if (st)
        return st;
    const gm_matrix *a = &h->f.matrix[idx];
    if (name)
        *name = a->name;
    if (nrow)
        *nrow = a->nrow;
    if (ncol)
        *ncol = a->ncol;
    if (nnz)
        *nnz = a->nnz;
    if (form)
        *form = a->form;
    return GMSS_OK;
}

GMSS_API gmss_status gmss_matrix_csc(const gmss_file *h, size_t idx,
                                     const int64_t **colptr,
                                     const int32_t **rowind,
                                     const double **val)
{
    NEED(h, "gmss_matrix_csc");
    gmss_status st =
        index_check(idx, h->f.nmatrix, "gmss_matrix_csc", "matrix");
    if (st)
        return st;
    const gm_matrix *a = &h->f.matrix[idx];
    /* the arrays go to the host as they are: never malformed ones (issue
     * 21: a reader once accepted row indices -2 and -1) */
    int64_t bad = a->colptr && (a->colptr[0] != 0
                                || a->colptr[a->ncol] != a->nnz) ? 0 : -1;
    for (int32_t j = 0; bad < 0 && a->colptr && j < a->ncol; j++)
        if (a->colptr[j + 1] < a->colptr[j])
            bad = a->colptr[j];
    for (int64_t k = 0; bad < 0 && a->rowind && k < a->nnz; k++)
        if (a->rowind[k] < 0 || a->rowind[k] >= a->nrow)
            bad = k;
    if (bad >= 0)
        return fail(GMSS_E_INTERNAL, "gmss_matrix_csc: matrix %s (%d x %d, "
                    "%lld entries) is not well-formed CSC near entry %lld: "
                    "a reader bug, please report it with the file", a->name,
                    (int)a->nrow, (int)a->ncol, (long long)a->nnz,
                    (long long)bad);
    if (colptr)
        *colptr = a->colptr;
    if (rowind)
        *rowind = a->rowind;
    if (val)
        *val = a->val;
    return GMSS_OK;
}

GMSS_API gmss_status gmss_series_count(const gmss_file *h, size_t *n)
{
    NEED(h && n, "gmss_series_count");
    *n = (size_t)h->f.nseries;
    return GMSS_OK;
}

GMSS_API gmss_status gmss_series_get(const gmss_file *h, size_t idx,
                                     const char **name, int32_t *nrow,
                                     int32_t *ncol, const double **data)
{
    NEED(h, "gmss_series_get");
    gmss_status st =
        index_check(idx, h->f.nseries, "gmss_series_get", "table");
    if (st)
        return st;
    const gm_table *t = &h->f.series[idx];
    if (name)
        *name = t->name;
    if (nrow)
        *nrow = t->nrow;
    if (ncol)
        *ncol = t->ncol;
    if (data)
        *data = t->data;
    return GMSS_OK;
}

GMSS_API gmss_status gmss_series_column(const gmss_file *h, size_t idx,
                                        int32_t col, const char **name)
{
    NEED(h && name, "gmss_series_column");
    gmss_status st =
        index_check(idx, h->f.nseries, "gmss_series_column", "table");
    if (st)
        return st;
    const gm_table *t = &h->f.series[idx];
    if (col < 0 || col >= t->ncol)
        return fail(GMSS_E_ARG,
                    "gmss_series_column: column %d out of range (%d present)",
                    col, t->ncol);
    *name = t->colname[col];
    return GMSS_OK;
}

/* ---- the analysis chain ----------------------------------------------------- */

static gm_log session_log(gmss_session *s)
{
    gm_log l = {session_log_bridge, s};
    return l;
}

static int run_progress_bridge(void *user, const char *stage, double f)
{
    gmss_session *s = user;
    return s->progress_fn ? s->progress_fn(s->progress_user, stage, f) : 0;
}

static gmss_status sample_write_impl(gmss_session *s, const char *dir)
{
    if (!s || !dir)
        return fail(GMSS_E_ARG, "gmss_sample_write: NULL argument");
    if (s->progress_fn && s->progress_fn(s->progress_user, "sample", 0.0))
        return fail(GMSS_E_CANCELLED, "sample writing cancelled by the host");
    if (s->sample_variant == GMSS_SAMPLE_MULTIPOINT) { /* issue 17 */
        gm_err me;
        gm_err_clear(&me);
        if (gm_mp_demo_write(dir, &me))
            return fail_err(&me);
        gm_log ml = session_log(s);
        gm_logf(&ml, GMSS_LOG_INFO, "sample problem (multipoint variant: "
                "4-grid interface, n_i 24) written into %s", dir);
        return GMSS_OK;
    }
    gm_sample_opts o;
    sample_opts_default(&o);
    o.variant = (int)s->sample_variant;
    gm_sample smp;
    gm_err e;
    gm_err_clear(&e);
    int st = sample_build(&o, &smp, &e);
    if (st)
        return fail_err(&e);
    st = sample_write(&smp, dir, &e);
    double smp_mass = smp.sc_mass_scale, smp_stiff = smp.sc_stiff_scale,
           smp_ratio = smp.mass_ratio;
    sample_free(&smp);
    if (st)
        return fail_err(&e);
    gm_log l = session_log(s);
    gm_logf(&l, GMSS_LOG_INFO, "sample problem (%s variant: new-SC mass x "
            "%.6g, stiffness x %.6g, mass ratio %.4g) written into %s",
            sample_variant_name(o.variant), smp_mass, smp_stiff, smp_ratio,
            dir);
    if (s->progress_fn && s->progress_fn(s->progress_user, "sample", 1.0))
        return fail(GMSS_E_CANCELLED, "sample writing cancelled by the host");
    return GMSS_OK;
}

GMSS_API gmss_status gmss_sample_write(gmss_session *s, const char *dir)
{
    if (!s)
        return sample_write_impl(s, dir);
    gm_outreg *prev = writing_begin(s);
    return writing_end(s, prev, sample_write_impl(s, dir));
}

/* Run a loaded job with the session's callbacks; keeps the summary. */
static gmss_status session_run(gmss_session *s, const gm_job *job,
                               const gm_run_refs *refs, int verify, int stop,
                               const char **summary_json)
{
    gm_log l = session_log(s);
    gm_err e;
    gm_err_clear(&e);
    free(s->summary);
    s->summary = NULL;
    int r = run_execute(job, refs, (int)s->threads, verify, stop, &l,
                        run_progress_bridge, s, &s->summary, &e);
    if (summary_json)
        *summary_json = s->summary;
    if (r)
        return fail_err(&e);
    return GMSS_OK;
}

static gmss_status run_job_impl(gmss_session *s, const char *job_path,
                                const char **summary_json)
{
    if (summary_json)
        *summary_json = NULL;
    if (!s || !job_path)
        return fail(GMSS_E_ARG, "gmss_run_job: NULL argument");
    gm_job job;
    gm_err e;
    gm_err_clear(&e);
    gm_job_overrides ov = {s->out_dir, s->out_basename, s->out_force};
    if (job_load_overrides(job_path, &ov, &job, &e))
        return fail_err(&e);
    gm_log l = session_log(s);
    size_t need = job_print_effective(&job, NULL, 0);
    char *txt = malloc(need + 1);
    if (txt) {
        job_print_effective(&job, txt, need + 1);
        gm_logf(&l, GMSS_LOG_INFO, "effective job (%s):\n%s", job_path, txt);
        free(txt);
    }
    gmss_status st = session_run(s, &job, NULL, (int)s->verify,
                                 (int)s->run_stop, summary_json);
    job_free(&job);
    return st;
}

GMSS_API gmss_status gmss_run_job(gmss_session *s, const char *job_path,
                                  const char **summary_json)
{
    if (!s)
        return run_job_impl(s, job_path, summary_json);
    gm_outreg *prev = writing_begin(s);
    return writing_end(s, prev, run_job_impl(s, job_path, summary_json));
}

/* The multi-point demo: its sample.ini is written with its files
 * (io/sample_mp_write); verified without the default sample's reference
 * files (the physical resultant peaks are a file for the analyst). */
static gmss_status demo_mp(gmss_session *s, const char *dir,
                           const char **summary_json)
{
    char path[4096];
    int n = snprintf(path, sizeof path, "%s/sample.ini", dir);
    if (n < 0 || (size_t)n >= sizeof path)
        return fail(GMSS_E_ARG, "gmss_demo: directory name too long");
    gm_err e;
    gm_err_clear(&e);
    gm_job job;
    if (job_load(path, &job, &e))
        return fail_err(&e);
    gmss_status st = session_run(s, &job, NULL, 1, GM_RUN_ALL, summary_json);
    job_free(&job);
    return st;
}

static gmss_status demo_impl(gmss_session *s, const char *dir,
                             const char **summary_json)
{
    if (summary_json)
        *summary_json = NULL;
    if (!s || !dir)
        return fail(GMSS_E_ARG, "gmss_demo: NULL argument");
    gmss_status st = gmss_sample_write(s, dir);
    if (st)
        return st;
    if (s->sample_variant == GMSS_SAMPLE_MULTIPOINT)
        return demo_mp(s, dir, summary_json);
    /* the job file of the sample (samples/sample.ini, built in) */
    char path[4096];
    int n = snprintf(path, sizeof path, "%s/sample.ini", dir);
    if (n < 0 || (size_t)n >= sizeof path)
        return fail(GMSS_E_ARG, "gmss_demo: directory name too long");
    gm_textout w;
    gm_err e;
    gm_err_clear(&e);
    if (gm_textout_open(&w, path, &e))
        return fail_err(&e);
    fputs(gm_sample_ini, w.fp);
    if (gm_textout_commit(&w, &e))
        return fail_err(&e);
    /* issue 16: the seed's rules beside it (samples/sample_seed.ini) */
    char sp[4096];
    n = snprintf(sp, sizeof sp, "%s/sample_seed.ini", dir);
    if (n < 0 || (size_t)n >= sizeof sp)
        return fail(GMSS_E_ARG, "gmss_demo: directory name too long");
    if (gm_textout_open(&w, sp, &e))
        return fail_err(&e);
    fputs(gm_sample_seed_ini, w.fp);
    if (gm_textout_commit(&w, &e))
        return fail_err(&e);
    gm_job job;
    if (job_load(path, &job, &e))
        return fail_err(&e);
    char lv[4200], qs[4200];
    snprintf(lv, sizeof lv, "%s/ref_lv_m0_dummy.csv", dir);
    snprintf(qs, sizeof qs, "%s/ref_coupled_qs_peaks.csv", dir);
    gm_run_refs refs = {lv, qs};
    st = session_run(s, &job, &refs, 1, GM_RUN_ALL, summary_json);
    job_free(&job);
    return st;
}

GMSS_API gmss_status gmss_demo(gmss_session *s, const char *dir,
                               const char **summary_json)
{
    if (!s)
        return demo_impl(s, dir, summary_json);
    gm_outreg *prev = writing_begin(s);
    return writing_end(s, prev, demo_impl(s, dir, summary_json));
}

/* ---- conversion ------------------------------------------------------------ */

static int ends_with(const char *s, const char *suffix)
{
    size_t n = strlen(s), k = strlen(suffix);
    return n >= k && strcasecmp(s + n - k, suffix) == 0;
}

/* Element results read from MSC HDF5 hold one item per element with MSC's
 * fields (gm_elem_map "h5 form"); the OP2 and punch layouts need one item
 * per sub-row with the OP2 components.  Rewrite r in that form: values
 * through gm_elem_map_value, NaN for the OP2 components MSC's compound has
 * no field for (plate-stress angle, principal, von Mises: components
 * without a bound, which the writers write as NaN).  Results already in
 * OP2 form, or without a layout (the writer then names them), are left. */
static int elem_to_op2_form(gm_elemres *r, gm_err *e)
{
    gm_elem_map m;
    gm_err ignore;
    if (gm_elem_map_make(r, &m, &ignore) || !m.h5_form)
        return GMSS_OK;
    const gm_elem_layout *L = m.L;
    gm_elemres o;
    memset(&o, 0, sizeof o);
    snprintf(o.table, sizeof o.table, "%s",
             r->kind == GM_RES_FORCE ? "OEF1X"
             : r->kind == GM_RES_STRESS ? "OES1X1" : "OSTR1X");
    snprintf(o.etype, sizeof o.etype, "%s", r->etype);
    o.etype_code = r->etype_code;
    o.kind = r->kind;
    o.ncomp = L->ncomp;
    o.nitem = m.nel * L->nsub;
    o.nmode = r->nmode;
    o.comp = calloc((size_t)o.ncomp, sizeof *o.comp);
    o.eid = calloc((size_t)o.nitem + 1, sizeof *o.eid);
    o.sub = calloc((size_t)o.nitem + 1, sizeof *o.sub);
    o.value = calloc((size_t)o.nmode * (size_t)o.nitem * (size_t)o.ncomp + 1,
                     sizeof *o.value);
    if (!o.comp || !o.eid || !o.sub || !o.value) {
        gm_elemres_free(&o);
        return gm_err_set(e, GMSS_E_NOMEM, "out of memory");
    }
    for (int32_t c = 0; c < o.ncomp; c++)
        gm_elem_word(L->op2_comps, c, o.comp[c], sizeof o.comp[c]);
    size_t per = (size_t)o.nitem * (size_t)o.ncomp;
    for (int64_t el = 0; el < m.nel; el++)
        for (int32_t sr = 0; sr < L->nsub; sr++) {
            int64_t i = el * L->nsub + sr;
            o.eid[i] = gm_elem_map_eid(&m, r, el);
            o.sub[i] = sr;
            for (int32_t k = 0; k < o.nmode; k++)
                for (int32_t c = 0; c < o.ncomp; c++)
                    o.value[(size_t)k * per + (size_t)i * (size_t)o.ncomp +
                            (size_t)c] =
                        gm_elem_map_value(&m, r, k, el, sr, c);
        }
    gm_elemres_free(r);
    *r = o;
    return GMSS_OK;
}

/* The result sets of a file (the bounds gmss writes: static subcases)
 * into out: one subcase per set, titles kept (op2_write.h, h5msc_write.h, punch_write.h). */
static gmss_status convert_results(gmss_session *s, gm_file *f,
                                   const char *in, const char *out, int to,
                                   int force, const gm_log *l)
{
    gm_err e;
    gm_err_clear(&e);
    gm_results *r = f->results;
    for (int32_t k = 0; to != 1 && k < r->nset; k++)
        for (int32_t j = 0; j < r->set[k].nelemres; j++)
            if (elem_to_op2_form(&r->set[k].elemres[j], &e))
                return fail_err(&e);
    if (to == 0) {
        gm_op2_write_opts o;
        op2_write_opts_default(&o);
        o.force = force;
        o.skip_unsupported = 1;
        o.log = *l;
        if (op2_write_results(out, r, &o, &e))
            return fail_err(&e);
    } else if (to == 1) {
        gm_h5_write_opts o;
        h5msc_write_opts_default(&o);
        o.force = force;
        o.log = *l;
        if (h5msc_write_results(out, r, &o, &e))
            return fail_err(&e);
    } else {
        if (!force && access(out, F_OK) == 0)
            return fail(GMSS_E_IO, "gmss_convert: %s exists (use force to "
                        "replace it)", out);
        gm_punch_write_opts o;
        punch_write_opts_default(&o);
        if (punch_write_results(r, out, &o, &e))
            return fail_err(&e);
    }
    (void)s;
    gm_logf(l, GMSS_LOG_INFO, "converted %s (%s, %d result sets) to %s", in,
            f->format, (int)r->nset, out);
    return GMSS_OK;
}

static gmss_status convert_impl(gmss_session *s, const char *in,
                                const char *out, int force)
{
    if (!s || !in || !out)
        return fail(GMSS_E_ARG, "gmss_convert: NULL argument");
    enum { TO_OP2, TO_H5, TO_PCH } to;
    if (ends_with(out, ".op2"))
        to = TO_OP2;
    else if (ends_with(out, ".h5") || ends_with(out, ".hdf5"))
        to = TO_H5;
    else if (ends_with(out, ".pch") || ends_with(out, ".punch"))
        to = TO_PCH;
    else
        return fail(GMSS_E_ARG,
                    "gmss_convert: %s: the output format is named by its "
                    "extension: .op2, .h5 (.hdf5) or .pch (.punch)",
                    out);
    if (strcmp(in, out) == 0)
        return fail(GMSS_E_ARG, "gmss_convert: %s: input and output are the "
                    "same file (inputs are never modified)", in);
    gm_err e;
    gm_err_clear(&e);
    gm_file f;
    /* result sets too: a file of bounds converts as result sets */
    gm_read_opts ro = s->read;
    ro.want_results = 1;
    ro.threads = (int32_t)s->threads;
    if (gm_read_any(in, &ro, &f, &e))
        return fail_err(&e);
    gmss_status st = GMSS_OK;
    gm_log l = session_log(s);
    int nres = f.results ? (int)f.results->nset : 0;
    if (f.nset == 0 && nres == 0) {
        st = fail(GMSS_E_NOTFOUND, "gmss_convert: %s holds no modes and no "
                  "result sets to convert", in);
    } else if (f.nset == 0) {
        st = convert_results(s, &f, in, out, (int)to, force, &l);
        gm_file_free(&f);
        return st;
    }
    for (int32_t i = 0; !st && i < f.nset; i++)
        st = refuse_complex(&f.set[i], in, "gmss_convert");
    if (st) {
        /* refused */
    } else if (nres > 0) {
        gm_logf(&l, GMSS_LOG_NOTICE, "gmss_convert: %s holds %d mode sets "
                "and %d result sets; the mode sets are converted, the result "
                "sets left out (a file is written with one or the other)",
                in, (int)f.nset, nres);
    }
    if (st) {
        /* nothing to convert */
    } else if (to == TO_OP2) {
        gm_op2_write_opts o;
        op2_write_opts_default(&o);
        o.force = force;
        o.skip_unsupported = 1;
        o.log = l;
        if (op2_write_modesets(out, f.set, f.nset, f.grid, f.ngrid, &o, &e))
            st = fail_err(&e);
    } else if (to == TO_H5) {
        gm_h5_write_opts o;
        h5msc_write_opts_default(&o);
        o.force = force;
        o.log = l;
        if (h5msc_write_modesets(out, f.set, f.nset, f.grid, f.ngrid, &o, &e))
            st = fail_err(&e);
    } else {
        if (f.nset != 1)
            st = fail(GMSS_E_UNSUPPORTED,
                      "gmss_convert: %s holds %d subcases; a punch file is "
                      "written for one (choose it with GMSS_PARAM_READ_"
                      "SUBCASE / --subcase)",
                      in, (int)f.nset);
        else if (!force && access(out, F_OK) == 0)
            st = fail(GMSS_E_IO, "gmss_convert: %s exists (use force to "
                      "replace it)", out);
        else {
            gm_punch_write_opts o;
            memset(&o, 0, sizeof o);
            o.shapes = 1;
            o.elements = 1;
            if (punch_write_modeset(&f.set[0], out, &o, &e))
                st = fail_err(&e);
        }
    }
    if (!st)
        gm_logf(&l, GMSS_LOG_INFO, "converted %s (%s, %d subcases) to %s", in,
                f.format, (int)f.nset, out);
    gm_file_free(&f);
    return st;
}

GMSS_API gmss_status gmss_convert(gmss_session *s, const char *in,
                                  const char *out, int force)
{
    if (!s)
        return convert_impl(s, in, out, force);
    gm_outreg *prev = writing_begin(s);
    return writing_end(s, prev, convert_impl(s, in, out, force));
}

/* ---- shock response spectra of a time-history CSV --------------------------- */

/* Line number (1-based) of the header of a CSV file: the first line that
 * is neither blank nor a '#' comment (the rule of io/csv.c); 0 unknown. */
static int csv_header_line(const char *path)
{
    FILE *fp = fopen(path, "r");
    if (!fp)
        return 0;
    char buf[4096];
    int line = 0, found = 0;
    int at_start = 1;
    while (!found && fgets(buf, sizeof buf, fp)) {
        if (at_start) {
            line++;
            const char *q = buf;
            while (*q == ' ' || *q == '\t' || *q == '\r')
                q++;
            if (*q && *q != '\n' && *q != '#')
                found = 1;
        }
        at_start = strchr(buf, '\n') != NULL; /* a long line continues */
    }
    fclose(fp);
    return found ? line : 0;
}

static gmss_status srs_csv_impl(gmss_session *s, const char *in,
                                const char *out, const gmss_srs_spec *spec)
{
    if (!s || !in || !out || !spec)
        return fail(GMSS_E_ARG, "gmss_srs_csv: NULL argument");
    if (spec->struct_size < sizeof(gmss_srs_spec))
        return fail(GMSS_E_ARG, "gmss_srs_csv: spec->struct_size %zu is "
                    "smaller than this library's gmss_srs_spec (%zu)",
                    spec->struct_size, sizeof(gmss_srs_spec));
    int kinds;
    const char *tname;
    switch (spec->type) {
    case GMSS_SRS_PSEUDO: kinds = GM_SRS_PSEUDO, tname = "pseudo"; break;
    case GMSS_SRS_ABSACC: kinds = GM_SRS_ABSACC, tname = "abs"; break;
    case GMSS_SRS_RELDISP: kinds = GM_SRS_RELDISP, tname = "rel"; break;
    default:
        return fail(GMSS_E_ARG, "gmss_srs_csv: type %d is not one of "
                    "GMSS_SRS_PSEUDO (0), GMSS_SRS_ABSACC (1), "
                    "GMSS_SRS_RELDISP (2)", spec->type);
    }
    double z = spec->damping;
    if (!(z >= 0 && z < 1))
        return fail(GMSS_E_ARG, "gmss_srs_csv: damping %.17g is outside "
                    "[0, 1)", z);
    double flo = spec->fmin_hz, fhi = spec->fmax_hz;
    if (!(flo > 0) || !isfinite(flo) || !(fhi >= flo) || !isfinite(fhi))
        return fail(GMSS_E_ARG, "gmss_srs_csv: frequency range %.17g .. "
                    "%.17g Hz (need 0 < fmin <= fmax, finite)", flo, fhi);
    int32_t nf;
    if (spec->npoints > 0) {
        if (spec->npoints > GMSS_SRS_MAX_FREQ)
            return fail(GMSS_E_LIMIT, "gmss_srs_csv: %d frequencies, more "
                        "than %d", spec->npoints, GMSS_SRS_MAX_FREQ);
        if (spec->npoints == 1 && fhi != flo)
            return fail(GMSS_E_ARG, "gmss_srs_csv: one frequency needs "
                        "fmin == fmax (%.17g, %.17g)", flo, fhi);
        if (spec->npoints > 1 && fhi == flo)
            return fail(GMSS_E_ARG, "gmss_srs_csv: %d frequencies over an "
                        "empty range (fmin == fmax = %.17g Hz)",
                        spec->npoints, flo);
        nf = spec->npoints;
    } else if (spec->npoints == 0 && spec->octave > 0 &&
               spec->octave <= GMSS_SRS_MAX_OCTAVE) {
        /* fmin 2^(k/K) <= fmax; 1e-9 keeps an fmax on the grid */
        double n = floor(spec->octave * log2(fhi / flo) + 1e-9) + 1;
        if (n > GMSS_SRS_MAX_FREQ)
            return fail(GMSS_E_LIMIT, "gmss_srs_csv: 1/%d octave from %.6g "
                        "to %.6g Hz gives %.0f frequencies, more than %d",
                        spec->octave, flo, fhi, n, GMSS_SRS_MAX_FREQ);
        nf = (int32_t)n;
    } else
        return fail(GMSS_E_ARG, "gmss_srs_csv: give npoints > 0, or "
                    "npoints = 0 and octave in 1..%d (npoints %d, octave "
                    "%d)", GMSS_SRS_MAX_OCTAVE, spec->npoints, spec->octave);
    if (strcmp(in, out) == 0)
        return fail(GMSS_E_ARG, "gmss_srs_csv: %s: input and output are the "
                    "same file (inputs are never modified)", in);
    if (!spec->force && access(out, F_OK) == 0)
        return fail(GMSS_E_IO, "gmss_srs_csv: %s exists (use force to "
                    "replace it)", out);

    gm_err e;
    gm_err_clear(&e);
    gm_file f;
    gm_read_opts ro = s->read;
    if (gm_csv_read(in, &ro, &f, &e))
        return fail_err(&e);
    gmss_status st = GMSS_OK;
    const gm_table *t = f.nseries == 1 ? &f.series[0] : NULL;
    int hl = csv_header_line(in);
    double *acc = NULL, *fr = NULL, *res = NULL;
    gm_table o;
    memset(&o, 0, sizeof o);
    if (!t) {
        st = fail(GMSS_E_FORMAT, "%s: not one table", in);
        goto done;
    }
    if (strcasecmp(t->colname[0], "time") != 0) {
        st = fail(GMSS_E_FORMAT, "%s: line %d, column 1 ('%s'): the first "
                  "column of a time history must be 'time' "
                  "(doc/formats-text.md)", in, hl, t->colname[0]);
        goto done;
    }
    if (t->ncol < 2) {
        st = fail(GMSS_E_FORMAT, "%s: line %d: only the 'time' column: no "
                  "signal column (column 2 missing) to compute a spectrum "
                  "of", in, hl);
        goto done;
    }
    if (t->nrow < 2) {
        st = fail(GMSS_E_FORMAT, "%s: %d sample(s): a time step needs at "
                  "least 2", in, t->nrow);
        goto done;
    }
    /* io/csv.c has checked the step is uniform (GM_CSV_DT_RTOL) */
    int64_t nt = t->nrow;
    int32_t nsig = t->ncol - 1;
    double dt = (t->data[(size_t)(nt - 1) * t->ncol] - t->data[0]) /
                (double)(nt - 1);
    int64_t npad = 0;
    if (spec->pad) {
        npad = gm_srs_default_pad(flo, dt);
        if (npad < 0) {
            st = fail((gmss_status)npad, "%s: padding one period of %.6g Hz "
                      "at dt %.6g s is too long", in, flo, dt);
            goto done;
        }
    }
    acc = malloc((size_t)nsig * (size_t)nt * sizeof *acc);
    fr = malloc((size_t)nf * sizeof *fr);
    res = malloc((size_t)nsig * (size_t)nf * sizeof *res);
    o.ncol = nsig + 1;
    o.nrow = nf;
    o.colname = calloc((size_t)o.ncol, sizeof *o.colname);
    o.data = malloc((size_t)nf * (size_t)o.ncol * sizeof *o.data);
    if (!acc || !fr || !res || !o.colname || !o.data) {
        st = fail(GMSS_E_NOMEM, "%s: out of memory (%d signals x %lld "
                  "samples)", in, nsig, (long long)nt);
        goto done;
    }
    for (int32_t c = 0; c < nsig; c++)
        for (int64_t k = 0; k < nt; k++)
            acc[(size_t)c * nt + k] = t->data[(size_t)k * t->ncol + 1 + c];
    if (spec->npoints > 0) {
        if (gm_srs_logspace(flo, fhi, nf, fr, &e)) {
            st = fail_err(&e);
            goto done;
        }
    } else {
        for (int32_t j = 0; j < nf; j++)
            fr[j] = flo * exp2((double)j / spec->octave);
    }
    int32_t nunder = 0;
    double *outp[3] = {NULL, NULL, NULL};
    outp[kinds == GM_SRS_RELDISP ? 0 : kinds == GM_SRS_PSEUDO ? 1 : 2] = res;
    if (gm_srs_batch(acc, nt, nsig, nt, dt, npad, fr, nf, z, kinds, outp[0],
                     outp[1], outp[2], nf, NULL, &nunder, (int)s->threads,
                     &e)) {
        gm_err_prefix(&e, "%s: ", in);
        st = fail_err(&e);
        goto done;
    }
    gm_log l = session_log(s);
    if (nunder)
        gm_logf(&l, GMSS_LOG_WARNING, "%s: %d of %d frequencies have fewer "
                "than %d samples per cycle at dt %.6g s (above %.6g Hz): the "
                "peak between samples can be missed; resample the input",
                in, nunder, nf, GM_SRS_MIN_PPC, dt,
                1.0 / (GM_SRS_MIN_PPC * dt));
    snprintf(o.colname[0], sizeof o.colname[0], "freq_hz");
    for (int32_t c = 0; c < nsig; c++)
        snprintf(o.colname[c + 1], sizeof o.colname[c + 1], "%s",
                 t->colname[c + 1]);
    for (int32_t j = 0; j < nf; j++) {
        double *row = o.data + (size_t)j * o.ncol;
        row[0] = fr[j];
        for (int32_t c = 0; c < nsig; c++)
            row[c + 1] = res[(size_t)c * nf + j];
    }
    char comment[1400];
    snprintf(comment, sizeof comment,
             "gmss srs: %s shock response spectra of %s\n"
             "damping %.9g (Q = %.9g), %lld samples at dt %.9g s + %lld zero "
             "samples of padding, %d frequencies %.9g .. %.9g Hz\n"
             "columns: freq_hz, then one spectrum per input column (%s)",
             tname, in, z, z > 0 ? 0.5 / z : INFINITY, (long long)nt, dt,
             (long long)npad, nf, fr[0], fr[nf - 1],
             kinds == GM_SRS_RELDISP ? "max |z|, input units x s^2"
             : kinds == GM_SRS_PSEUDO ? "w^2 max |z|, input units"
                                      : "max |z'' + u''|, input units");
    if (csv_write_table(&o, out, comment, &e)) {
        st = fail_err(&e);
        goto done;
    }
    gm_logf(&l, GMSS_LOG_INFO, "%s SRS of %d columns of %s (%d frequencies, "
            "damping %.4g) written to %s", tname, nsig, in, nf, z, out);
done:
    free(acc);
    free(fr);
    free(res);
    gm_table_free(&o);
    gm_file_free(&f);
    return st;
}

GMSS_API gmss_status gmss_srs_csv(gmss_session *s, const char *in,
                                  const char *out, const gmss_srs_spec *spec)
{
    if (!s)
        return srs_csv_impl(s, in, out, spec);
    gm_outreg *prev = writing_begin(s);
    return writing_end(s, prev, srs_csv_impl(s, in, out, spec));
}

/* ---- overrides of a job's [outputs] ---------------------------------------- */

static int dup_opt(const char *v, char **out)
{
    *out = NULL;
    if (!v)
        return 0;
    size_t n = strlen(v) + 1;
    if (!(*out = malloc(n)))
        return -1;
    memcpy(*out, v, n);
    return 0;
}

GMSS_API gmss_status gmss_session_set_outputs(gmss_session *s,
                                              const char *dir,
                                              const char *basename, int force)
{
    if (!s)
        return fail(GMSS_E_ARG, "session is NULL");
    if (force < -1 || force > 1)
        return fail(GMSS_E_ARG, "output force %d: use -1 (the job's), 0 or "
                    "1", force);
    if (dir && !*dir)
        return fail(GMSS_E_ARG, "output directory override is empty");
    if (basename && (!*basename || strchr(basename, '/') ||
                     strcmp(basename, ".") == 0 ||
                     strcmp(basename, "..") == 0))
        return fail(GMSS_E_ARG, "basename '%s' must be a plain file name "
                    "(no '/'), not a path", basename);
    char *d, *b;
    if (dup_opt(dir, &d))
        return fail(GMSS_E_NOMEM, "out of memory");
    if (dup_opt(basename, &b)) {
        free(d);
        return fail(GMSS_E_NOMEM, "out of memory");
    }
    free(s->out_dir);
    free(s->out_basename);
    s->out_dir = d;
    s->out_basename = b;
    s->out_force = force;
    return GMSS_OK;
}

/* ---- the entry table ------------------------------------------------------ */

/* ---- for plugin/stages.c (stages.h) ------------------------------------------ */

gmss_status stg_fail_err(const gm_err *e) { return fail_err(e); }

gmss_status stg_fail(gmss_status st, const char *fmt, ...)
{
    va_list ap;
    va_start(ap, fmt);
    vsnprintf(last_error_, sizeof last_error_, fmt, ap);
    va_end(ap);
    return st;
}

gm_log stg_session_log(gmss_session *s)
{
    if (!s) {
        gm_log none = {NULL, NULL};
        return none;
    }
    return session_log(s);
}

int stg_session_threads(const gmss_session *s)
{
    return s ? (int)s->threads : -1;
}

static const gmss_api api_ = {
    .struct_size = sizeof(gmss_api),
    .abi_version = GMSS_ABI_VERSION,
    .version = gmss_version,
    .version_string = gmss_version_string,
    .status_name = gmss_status_name,
    .last_error = gmss_last_error,
    .session_create = gmss_session_create,
    .session_destroy = gmss_session_destroy,
    .session_set_param = gmss_session_set_param,
    .session_get_param = gmss_session_get_param,
    .session_set_log = gmss_session_set_log,
    .session_set_progress = gmss_session_set_progress,
    .file_read = gmss_file_read,
    .file_destroy = gmss_file_destroy,
    .file_format = gmss_file_format,
    .file_table_count = gmss_file_table_count,
    .file_table = gmss_file_table,
    .file_notice_count = gmss_file_notice_count,
    .file_notice = gmss_file_notice,
    .file_subcase_count = gmss_file_subcase_count,
    .file_subcase_id = gmss_file_subcase_id,
    .modes_title = gmss_modes_title,
    .modes_count = gmss_modes_count,
    .modes_get = gmss_modes_get,
    .points_count = gmss_points_count,
    .points_get = gmss_points_get,
    .shape_get = gmss_shape_get,
    .elemres_count = gmss_elemres_count,
    .elemres_info = gmss_elemres_info,
    .elemres_component = gmss_elemres_component,
    .elemres_values = gmss_elemres_values,
    .grid_count = gmss_grid_count,
    .grid_get = gmss_grid_get,
    .gpwg_get = gmss_gpwg_get,
    .matrix_count = gmss_matrix_count,
    .matrix_info = gmss_matrix_info,
    .matrix_csc = gmss_matrix_csc,
    .series_count = gmss_series_count,
    .series_get = gmss_series_get,
    .series_column = gmss_series_column,
    .sample_write = gmss_sample_write,
    .demo = gmss_demo,
    .run_job = gmss_run_job,
    .convert = gmss_convert,
    .srs_csv = gmss_srs_csv,
    .resultset_count = gmss_resultset_count,
    .resultset_info = gmss_resultset_info,
    .resultset_grid = gmss_resultset_grid,
    .resultset_grid_points = gmss_resultset_grid_points,
    .resultset_elem = gmss_resultset_elem,
    .resultset_elem_component = gmss_resultset_elem_component,
    .session_interrupt = gmss_session_interrupt,
    .session_set_outputs = gmss_session_set_outputs,
    .shapes_copy = gmss_shapes_copy,
    .shape_point_copy = gmss_shape_point_copy,
    .elemres_copy = gmss_elemres_copy,
    .resultset_grid_copy = gmss_resultset_grid_copy,
    .resultset_elem_copy = gmss_resultset_elem_copy,    .options_create = gmss_options_create,
    .options_destroy = gmss_options_destroy,
    .options_set = gmss_options_set,
    .lvmodes_create = gmss_lvmodes_create,
    .lvmodes_from_job = gmss_lvmodes_from_job,
    .lvmodes_destroy = gmss_lvmodes_destroy,
    .lvmodes_info = gmss_lvmodes_info,
    .lvmodes_copy = gmss_lvmodes_copy,
    .history_create = gmss_history_create,
    .history_from_job = gmss_history_from_job,
    .history_destroy = gmss_history_destroy,
    .history_set_initial_state = gmss_history_set_initial_state,
    .history_info = gmss_history_info,
    .history_copy = gmss_history_copy,
    .spacecraft_create = gmss_spacecraft_create,
    .spacecraft_from_job = gmss_spacecraft_from_job,
    .spacecraft_destroy = gmss_spacecraft_destroy,
    .spacecraft_info = gmss_spacecraft_info,
    .spacecraft_copy = gmss_spacecraft_copy,
    .recover = gmss_recover,
    .recovery_destroy = gmss_recovery_destroy,
    .recovery_info = gmss_recovery_info,
    .recovery_copy = gmss_recovery_copy,
    .accelerations = gmss_accelerations,
    .accels_destroy = gmss_accels_destroy,
    .accels_info = gmss_accels_info,
    .accels_copy = gmss_accels_copy,
    .srs = gmss_srs,
    .spectra_destroy = gmss_spectra_destroy,
    .spectra_info = gmss_spectra_info,
    .spectra_column = gmss_spectra_column,
    .spectra_copy = gmss_spectra_copy,
    .bound = gmss_bound,
    .bounds_destroy = gmss_bounds_destroy,
    .bounds_info = gmss_bounds_info,
    .bounds_case = gmss_bounds_case,
    .bounds_qs_copy = gmss_bounds_qs_copy,
    .bounds_iface_copy = gmss_bounds_iface_copy,
    .bounds_resultset = gmss_bounds_resultset,
    .bounds_grid_info = gmss_bounds_grid_info,
    .bounds_grid_copy = gmss_bounds_grid_copy,
    .bounds_elem_info = gmss_bounds_elem_info,
    .bounds_elem_component = gmss_bounds_elem_component,
    .bounds_elem_copy = gmss_bounds_elem_copy,
    .verify = gmss_verify,
    .verification_destroy = gmss_verification_destroy,
    .verification_info = gmss_verification_info,
    .verification_peaks_copy = gmss_verification_peaks_copy,
    .verification_qs_ratio_copy = gmss_verification_qs_ratio_copy,
    .verification_rows_copy = gmss_verification_rows_copy,
    .verification_row_label = gmss_verification_row_label,
    .verification_rows_case_copy = gmss_verification_rows_case_copy,
    .spacecraft_set_shapes = gmss_spacecraft_set_shapes,
    .spacecraft_add_elements = gmss_spacecraft_add_elements,
    .spacecraft_rows_info = gmss_spacecraft_rows_info,
    .spacecraft_shapes_copy = gmss_spacecraft_shapes_copy,
    .spacecraft_elem_info = gmss_spacecraft_elem_info,
    .spacecraft_elem_component = gmss_spacecraft_elem_component,
    .spacecraft_elem_copy = gmss_spacecraft_elem_copy,
    /* session 12 (stages3) */
    .spacecraft_create_cb = gmss_spacecraft_create_cb,
    .spacecraft_set_truncation = gmss_spacecraft_set_truncation,
    .spacecraft_set_ltm_static = gmss_spacecraft_set_ltm_static,
    .spacecraft_truncation_info = gmss_spacecraft_truncation_info,
    .spacecraft_truncation_copy = gmss_spacecraft_truncation_copy,
    .spacecraft_ltm_static_copy = gmss_spacecraft_ltm_static_copy,
    .verification_floors_copy = gmss_verification_floors_copy,
};

GMSS_API const gmss_api *gmss_plugin_entry(void) { return &api_; }
