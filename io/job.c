/* job.c — the job file (see job.h and doc/job-file.md).
 *
 * libinih does the INI syntax; everything it cannot tell us is done here
 * through ini_parse_stream with our own line reader over the job text:
 *   - line numbers (Debian builds libinih without INI_HANDLER_LINENO, so
 *     the handler does not get them): the reader counts the lines it hands
 *     out, and inih calls the handler for a line before it reads the next;
 *   - section headers (inih calls the handler only for key = value lines,
 *     so an empty unknown section would go unnoticed): the reader
 *     classifies every header line itself;
 *   - lines longer than inih's buffer (inih would split them silently),
 *     indented lines (inih would take them as continuations of the previous
 *     value), NUL bytes, a UTF-8 byte-order mark.
 * The handler then checks each key against the table `keys` below and
 * stores its typed value; job_check() applies the cross-key rules.
 */
/* realpath() is XSI */
#ifndef _XOPEN_SOURCE
#define _XOPEN_SOURCE 700
#endif
#include "job.h"

#include <ctype.h>
#include <errno.h>
#include <limits.h>
#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <strings.h>

#include "pair.h" /* GM_PAIR_MAX_NI */
#include <sys/stat.h>
#include <unistd.h>

#include <ini.h>

#include "bytes.h" /* gm_open_regular */
#include "outfile.h" /* gm_out_tidy */
#include "csv.h" /* gm_text_number, gm_numloc */

/* ---- sections ------------------------------------------------------------ */

typedef enum sec_id {
    SEC_NONE = -1,
    SEC_JOB = 0, SEC_INPUTS, SEC_EVENT, SEC_RECOVERY, SEC_SRS, SEC_BOUNDS,
    SEC_OUTPUTS, SEC_COUNT
} sec_id;

static const char *const sec_names[SEC_COUNT] = {
    "job", "inputs", "event", "recovery", "srs", "bounds", "outputs"
};

/* ---- keys ------------------------------------------------------------------ */

typedef enum ktype {
    T_TEXT,          /* any non-empty text */
    T_INFILE,        /* an existing readable regular file */
    T_OUTDIR,        /* an existing writable directory */
    T_NAME,          /* a file base name: no '/', not "." or ".." */
    T_INT,           /* integer in [lo, hi] */
    T_REAL,          /* finite number in the range described by lo, hi, open */
    T_BOOL,          /* yes|no (also on|off, true|false) */
    T_ENUM,          /* one of names[] */
    T_SET,           /* comma list of names[], no repeats */
    T_COMPS,         /* interface components: digits 1..6, no repeats */
    T_M0,            /* zero | dummy | FILE */
    T_REAL_OR_FILE,  /* a number in range, or a FILE */
    T_REAL_OR_WORD,  /* names[0] (e.g. "spacecraft"), or a number in range */
    T_INTLIST,       /* comma list of 1..6 distinct integers in [lo, hi] */
    T_GRIDLIST       /* comma list of grid[:digits 1..6], ids in [lo, hi] */
} ktype;

/* open: bit 0 = lower bound excluded, bit 1 = upper bound excluded */
#define OPEN_LO 1
#define OPEN_HI 2

typedef struct keydef {
    job_key id;
    sec_id sec;
    const char *name;
    ktype type;
    double lo, hi;
    int open;
    const char *const *names;
} keydef;

static const char *const names_rdamp[] = {"table", "energy", NULL};
static const char *const names_route[] = {"forcing", "pencil", "approx1",
                                          "approx2", NULL};
static const char *const names_v0[] = {"srs", "rigid", "interface", NULL};
static const char *const names_gpwg[] = {"warn", "error", "off", NULL};
static const char *const names_iface_acc[] = {"j41", "peak", "max", NULL};
static const char *const names_elem_forces[] = {"auto", "memory", "stream",
                                                NULL};
static const char *const names_tuning[] = {"none", "local", "global", NULL};
static const char *const names_form[] = {"paper", "exact", "srs-coupled",
                                         NULL};
static const char *const names_clv[] = {"abs", "rss", "weighted", "qs+rss",
                                        NULL};
/* index = bit: JOB_COMBINE_CQC, JOB_COMBINE_DSC are bits 3, 4 of combine_sc */
static const char *const names_csc[] = {"abs", "rss", "weighted", "cqc",
                                        "dsc", NULL};
static const char *const names_sc[] = {"spacecraft", NULL};
static const char *const names_m0[] = {"zero", "dummy", "spacecraft",
                                       NULL};
static const char *const names_units[] = {"SI", "kg-mm-s", "lbf-in-s",
                                          NULL};
static const char *const names_resample[] = {"no", "cubic", NULL};

/* The order here is the order of job_print_effective. */
static const keydef keys[] = {
    {JOB_K_TITLE, SEC_JOB, "title", T_TEXT, 0, 0, 0, NULL},
    {JOB_K_UNITS, SEC_JOB, "units", T_ENUM, 0, 0, 0, names_units},
    /* issue 17 (units) */
    {JOB_K_WTMASS, SEC_JOB, "wtmass", T_REAL, 0, 1, OPEN_LO, NULL},

    {JOB_K_COMPOSITE_MODES, SEC_INPUTS, "composite_modes", T_INFILE, 0, 0, 0, NULL},
    {JOB_K_COMPOSITE_SUBCASE, SEC_INPUTS, "composite_subcase", T_INT, 0, 99999999, 0, NULL},
    {JOB_K_COMPOSITE_TABLE, SEC_INPUTS, "composite_table", T_INFILE, 0, 0, 0, NULL},
    {JOB_K_COMPOSITE_DAMPING, SEC_INPUTS, "composite_damping", T_REAL, 0, 1, OPEN_HI, NULL},
    {JOB_K_INTERFACE_GRID, SEC_INPUTS, "interface_grid", T_INT, 1, 999999999, 0, NULL},
    {JOB_K_INTERFACE_COMPONENTS, SEC_INPUTS, "interface_components", T_COMPS, 0, 0, 0, NULL},
    {JOB_K_INTERFACE_GRIDS, SEC_INPUTS, "interface_grids", T_GRIDLIST, 1, 999999999, 0, NULL},
    {JOB_K_DUMMY_BOUNDARY_STIFFNESS, SEC_INPUTS, "dummy_boundary_stiffness", T_INFILE, 0, 0, 0, NULL},
    {JOB_K_SPACECRAFT_BOUNDARY_STIFFNESS, SEC_INPUTS, "spacecraft_boundary_stiffness", T_INFILE, 0, 0, 0, NULL},
    {JOB_K_INTERFACE_RESULTANT_GRID, SEC_INPUTS, "interface_resultant_grid", T_INT, 1, 999999999, 0, NULL},
    {JOB_K_DUMMY_MODES, SEC_INPUTS, "dummy_modes", T_INFILE, 0, 0, 0, NULL},
    {JOB_K_DUMMY_RIGID_MASS, SEC_INPUTS, "dummy_rigid_mass", T_INFILE, 0, 0, 0, NULL},
    {JOB_K_DUMMY_DAMPING, SEC_INPUTS, "dummy_damping", T_REAL, 0, 1, OPEN_HI, NULL},
    {JOB_K_SPACECRAFT_MODES, SEC_INPUTS, "spacecraft_modes", T_INFILE, 0, 0, 0, NULL},
    {JOB_K_SPACECRAFT_SUBCASE, SEC_INPUTS, "spacecraft_subcase", T_INT, 0, 99999999, 0, NULL},
    {JOB_K_SPACECRAFT_TABLE, SEC_INPUTS, "spacecraft_table", T_INFILE, 0, 0, 0, NULL},
    {JOB_K_SPACECRAFT_RIGID_MASS, SEC_INPUTS, "spacecraft_rigid_mass", T_INFILE, 0, 0, 0, NULL},
    {JOB_K_SPACECRAFT_K, SEC_INPUTS, "spacecraft_k", T_INFILE, 0, 0, 0, NULL},
    {JOB_K_SPACECRAFT_M, SEC_INPUTS, "spacecraft_m", T_INFILE, 0, 0, 0, NULL},
    {JOB_K_SPACECRAFT_LTM, SEC_INPUTS, "spacecraft_ltm", T_INFILE, 0, 0, 0, NULL},
    {JOB_K_SPACECRAFT_LTM_SUBCASES, SEC_INPUTS, "spacecraft_ltm_subcases", T_INTLIST, 1, 99999999, 0, NULL},
    {JOB_K_SPACECRAFT_LTM_ACCEL, SEC_INPUTS, "spacecraft_ltm_accel", T_REAL, -1e30, 1e30, 0, NULL},
    {JOB_K_SPACECRAFT_CB_K, SEC_INPUTS, "spacecraft_cb_k", T_INFILE, 0, 0, 0, NULL},
    {JOB_K_SPACECRAFT_CB_M, SEC_INPUTS, "spacecraft_cb_m", T_INFILE, 0, 0, 0, NULL},
    {JOB_K_SPACECRAFT_CB_BSET, SEC_INPUTS, "spacecraft_cb_bset", T_TEXT, 0, 0, 0, NULL},
    {JOB_K_SPACECRAFT_OTM_DISP, SEC_INPUTS, "spacecraft_otm_disp", T_INFILE, 0, 0, 0, NULL},
    {JOB_K_SPACECRAFT_OTM_DISP_ROWS, SEC_INPUTS, "spacecraft_otm_disp_rows", T_INFILE, 0, 0, 0, NULL},
    {JOB_K_SPACECRAFT_OTM_FORCE, SEC_INPUTS, "spacecraft_otm_force", T_INFILE, 0, 0, 0, NULL},
    {JOB_K_SPACECRAFT_OTM_FORCE_ROWS, SEC_INPUTS, "spacecraft_otm_force_rows", T_INFILE, 0, 0, 0, NULL},
    {JOB_K_SPACECRAFT_OTM_ACCEL, SEC_INPUTS, "spacecraft_otm_accel", T_INFILE, 0, 0, 0, NULL},
    {JOB_K_SPACECRAFT_OTM_ACCEL_ROWS, SEC_INPUTS, "spacecraft_otm_accel_rows", T_INFILE, 0, 0, 0, NULL},
    {JOB_K_SPACECRAFT_CB_GEOMETRY, SEC_INPUTS, "spacecraft_cb_geometry", T_INFILE, 0, 0, 0, NULL},
    {JOB_K_SPACECRAFT_CB_KEEP_MODES, SEC_INPUTS, "spacecraft_cb_keep_modes", T_INT, 1, 1000000, 0, NULL},
    {JOB_K_SPACECRAFT_DAMPING, SEC_INPUTS, "spacecraft_damping", T_REAL_OR_FILE, 0, 1, OPEN_HI, NULL},
    {JOB_K_GPWG_CHECK, SEC_INPUTS, "gpwg_check", T_ENUM, 0, 0, 0, names_gpwg},
    /* issue 17 (histories) */
    {JOB_K_COMPOSITE_KEEP_MODES, SEC_INPUTS, "composite_keep_modes", T_INT, 1, 1000000, 0, NULL},
    {JOB_K_COMPOSITE_KEEP_BELOW_HZ, SEC_INPUTS, "composite_keep_below_hz", T_REAL, 0, 1e9, OPEN_LO, NULL},
    {JOB_K_HISTORY_RESAMPLE, SEC_INPUTS, "history_resample", T_ENUM, 0, 0, 0, names_resample},

    {JOB_K_M0, SEC_RECOVERY, "m0", T_M0, 0, 0, 0, names_m0},
    {JOB_K_RECOVERED_DAMPING, SEC_RECOVERY, "recovered_damping", T_ENUM, 0, 0, 0, names_rdamp},
    {JOB_K_LV_DAMPING, SEC_RECOVERY, "lv_damping", T_REAL_OR_FILE, 0, 1, OPEN_HI, NULL},
    {JOB_K_ROUTE, SEC_RECOVERY, "route", T_ENUM, 0, 0, 0, names_route},
    {JOB_K_RIGID_THRESHOLD_HZ, SEC_RECOVERY, "rigid_threshold_hz", T_REAL, 0, 10, OPEN_LO, NULL},

    {JOB_K_SRS_DAMPING, SEC_SRS, "damping", T_REAL_OR_WORD, 0, 1, OPEN_HI, names_sc},
    {JOB_K_SRS_POINTS, SEC_SRS, "points", T_INT, 50, 100000, 0, NULL},
    {JOB_K_SRS_PAD_PERIODS, SEC_SRS, "pad_periods", T_REAL, 0, 100, 0, NULL},

    {JOB_K_FORM, SEC_BOUNDS, "form", T_SET, 0, 0, 0, names_form},
    {JOB_K_V0, SEC_BOUNDS, "v0", T_ENUM, 0, 0, 0, names_v0},
    {JOB_K_TUNING, SEC_BOUNDS, "tuning", T_ENUM, 0, 0, 0, names_tuning},
    {JOB_K_ALPHA_MIN, SEC_BOUNDS, "alpha_min", T_REAL, 0, 10, OPEN_LO, NULL},
    {JOB_K_ALPHA_MAX, SEC_BOUNDS, "alpha_max", T_REAL, 0, 10, OPEN_LO, NULL},
    {JOB_K_ALPHA_STEP, SEC_BOUNDS, "alpha_step", T_REAL, 0, 1, OPEN_LO, NULL},
    {JOB_K_LOCAL_TOLERANCE, SEC_BOUNDS, "local_tolerance", T_REAL, 0, 1, OPEN_LO | OPEN_HI, NULL},
    {JOB_K_COMBINE_LV, SEC_BOUNDS, "combine_lv", T_SET, 0, 0, 0, names_clv},
    {JOB_K_COMBINE_SC, SEC_BOUNDS, "combine_sc", T_SET, 0, 0, 0, names_csc},
    {JOB_K_WEIGHTS, SEC_BOUNDS, "weights", T_REAL_OR_FILE, 0, 1e6, OPEN_LO, NULL},
    {JOB_K_WEIGHTS_SC, SEC_BOUNDS, "weights_sc", T_REAL_OR_FILE, 0, 1e6, OPEN_LO, NULL},
    {JOB_K_TRUNCATION, SEC_BOUNDS, "truncation", T_BOOL, 0, 0, 0, NULL},
    {JOB_K_INTERFACE_ACC, SEC_BOUNDS, "interface_acc", T_ENUM, 0, 0, 0, names_iface_acc},
    {JOB_K_BASE_FLOOR, SEC_BOUNDS, "base_floor", T_BOOL, 0, 0, 0, NULL},
    {JOB_K_MASSIVE_FLOOR, SEC_BOUNDS, "massive_floor", T_BOOL, 0, 0, 0, NULL},
    {JOB_K_RESPONSE_FLOOR, SEC_BOUNDS, "response_floor", T_BOOL, 0, 0, 0, NULL},
    {JOB_K_THREADS, SEC_BOUNDS, "threads", T_INT, 0, 1024, 0, NULL},

    {JOB_K_DIR, SEC_OUTPUTS, "dir", T_OUTDIR, 0, 0, 0, NULL},
    {JOB_K_BASENAME, SEC_OUTPUTS, "basename", T_NAME, 0, 0, 0, NULL},
    {JOB_K_OP2, SEC_OUTPUTS, "op2", T_BOOL, 0, 0, 0, NULL},
    {JOB_K_PUNCH, SEC_OUTPUTS, "punch", T_BOOL, 0, 0, 0, NULL},
    {JOB_K_HDF5, SEC_OUTPUTS, "hdf5", T_BOOL, 0, 0, 0, NULL},
    {JOB_K_HTML, SEC_OUTPUTS, "html", T_BOOL, 0, 0, 0, NULL},
    {JOB_K_FORCE, SEC_OUTPUTS, "force", T_BOOL, 0, 0, 0, NULL},
    {JOB_K_ELEMENT_FORCES, SEC_OUTPUTS, "element_forces", T_ENUM, 0, 0, 0, names_elem_forces},
};
#define NKEYS (sizeof keys / sizeof keys[0])

static const char *const event_keys[] = {"qddot", "q", "qdot",
                                         "initial_state", "qddot_var",
                                         "q_var", "qdot_var", "time_var",
                                         "sample_rate", NULL};
#define NEVKEYS 9

/* Output files: job key, extension. */
static const struct { job_key id; const char *ext; } outputs[] = {
    {JOB_K_OP2, "op2"}, {JOB_K_PUNCH, "pch"}, {JOB_K_HDF5, "h5"},
    {JOB_K_HTML, "html"},
};

/* ---- parse context ------------------------------------------------------- */

typedef struct job_ctx {
    gm_job *job;
    gm_err *e;
    const char *text;          /* the job text */
    size_t len, pos;
    int lineno;                /* line last handed to inih */
    sec_id cur_sec;
    gm_job_event *cur_event;
    int sec_line[SEC_COUNT];   /* first header line of each section */
    int event_line[NEVKEYS * JOB_MAX_EVENTS]; /* per event: the line of
                                                 each of event_keys */
    const gm_job_overrides *ov; /* [outputs] overrides, NULL none */
    int options_only;          /* job_parse_options: [recovery], [srs],
                                  [bounds] only; 1 without, 2 with their
                                  cross-key checks (check_options), 4
                                  without the recovered damping's */
} job_ctx;

static int ctx_fail(job_ctx *c, int status, const char *key, const char *fmt,
                    ...)
#if defined(__GNUC__)
    __attribute__((format(printf, 4, 5)))
#endif
    ;

/* Record the first error: "FILE:LINE: [section] key: message". */
static int ctx_fail(job_ctx *c, int status, const char *key, const char *fmt,
                    ...)
{
    if (c->e && c->e->status != GMSS_OK)
        return c->e->status;
    char msg[GM_ERR_MSG_MAX];
    va_list ap;
    va_start(ap, fmt);
    vsnprintf(msg, sizeof msg, fmt, ap);
    va_end(ap);
    char where[128] = "";
    if (c->cur_sec == SEC_EVENT && c->cur_event)
        snprintf(where, sizeof where, "[event %s] ", c->cur_event->name);
    else if (c->cur_sec != SEC_NONE)
        snprintf(where, sizeof where, "[%s] ", sec_names[c->cur_sec]);
    gm_err_set(c->e, status, "%s:%d: %s%s%s%s", c->job->source, c->lineno,
               where, key ? key : "", key ? ": " : "", msg);
    return status;
}

static int ctx_failed(const job_ctx *c)
{
    return c->e->status != GMSS_OK;
}

/* ---- small helpers -------------------------------------------------------- */

static char *dup_str(const char *s)
{
    size_t n = strlen(s) + 1;
    char *d = malloc(n);
    if (d)
        memcpy(d, s, n);
    return d;
}

static int name_index(const char *const *names, const char *s, size_t n)
{
    for (int i = 0; names[i]; i++)
        if (strlen(names[i]) == n && memcmp(names[i], s, n) == 0)
            return i;
    return -1;
}

static void names_list(const char *const *names, char *buf, size_t cap)
{
    size_t used = 0;
    buf[0] = '\0';
    for (int i = 0; names[i] && used < cap; i++) {
        int k = snprintf(buf + used, cap - used, "%s%s", i ? ", " : "",
                         names[i]);
        if (k < 0)
            break;
        used += (size_t)k;
    }
}

/* Strict integer: optional sign, decimal digits only. */
static int parse_long(const char *s, long long *out)
{
    const char *p = s;
    if (*p == '+' || *p == '-')
        p++;
    if (!*p)
        return -1;
    for (const char *q = p; *q; q++)
        if (!isdigit((unsigned char)*q))
            return -1;
    errno = 0;
    char *end = NULL;
    long long v = strtoll(s, &end, 10);
    if (errno == ERANGE || *end)
        return -1;
    *out = v;
    return 0;
}

static int parse_real(const char *s, double *out)
{
    return gm_text_number(s, strlen(s), 0, out) == 0 ? 0 : -1;
}

static int in_range(const keydef *k, double v)
{
    if ((k->open & OPEN_LO) ? !(v > k->lo) : !(v >= k->lo))
        return 0;
    if ((k->open & OPEN_HI) ? !(v < k->hi) : !(v <= k->hi))
        return 0;
    return 1;
}

static void range_text(const keydef *k, char *buf, size_t cap)
{
    snprintf(buf, cap, "%c%.10g, %.10g%c", (k->open & OPEN_LO) ? '(' : '[',
             k->lo, k->hi, (k->open & OPEN_HI) ? ')' : ']');
}

/* Resolve value against the job's base directory into a new string. */
static char *resolve_path(const gm_job *job, const char *v)
{
    if (v[0] == '/')
        return dup_str(v);
    size_t nb = strlen(job->base_dir), nv = strlen(v);
    int slash = nb > 0 && job->base_dir[nb - 1] == '/';
    char *p = malloc(nb + nv + 2);
    if (!p)
        return NULL;
    memcpy(p, job->base_dir, nb);
    if (!slash)
        p[nb++] = '/';
    memcpy(p + nb, v, nv + 1);
    return p;
}

/* ---- values ---------------------------------------------------------------- */

/* Whether the job value v names an existing file (resolved as set_path
 * does); a value that is neither a number nor a file gets its own message. */
static int path_exists(const gm_job *job, const char *v)
{
    char *p = resolve_path(job, v);
    if (!p)
        return 1; /* out of memory: let set_path report it */
    struct stat st;
    int ok = stat(p, &st) == 0;
    free(p);
    return ok;
}

/* Check that path is an existing, readable regular file. */
static int check_infile(job_ctx *c, const char *key, const char *path)
{
    struct stat st;
    if (stat(path, &st) != 0)
        return ctx_fail(c, GMSS_E_IO, key, "input file %s: %s", path,
                        strerror(errno));
    if (!S_ISREG(st.st_mode))
        return ctx_fail(c, GMSS_E_IO, key, "input %s is not a regular file",
                        path);
    if (access(path, R_OK) != 0)
        return ctx_fail(c, GMSS_E_IO, key, "input file %s: %s", path,
                        strerror(errno));
    return GMSS_OK;
}

static int check_outdir(job_ctx *c, const char *key, const char *path)
{
    struct stat st;
    if (stat(path, &st) != 0)
        return ctx_fail(c, GMSS_E_IO, key, "output directory %s: %s "
                        "(gmss does not create it)", path, strerror(errno));
    if (!S_ISDIR(st.st_mode))
        return ctx_fail(c, GMSS_E_IO, key, "output %s is not a directory",
                        path);
    if (access(path, W_OK | X_OK) != 0)
        return ctx_fail(c, GMSS_E_IO, key, "output directory %s is not "
                        "writable: %s", path, strerror(errno));
    return GMSS_OK;
}

/* Store a freshly allocated string into *slot (freeing an old one). */
static int set_str(job_ctx *c, char **slot, char *s)
{
    if (!s)
        return ctx_fail(c, GMSS_E_NOMEM, NULL, "out of memory");
    free(*slot);
    *slot = s;
    return GMSS_OK;
}

static int set_path(job_ctx *c, const char *key, char **slot, const char *v,
                    int check)
{
    char *p = resolve_path(c->job, v);
    if (!p)
        return ctx_fail(c, GMSS_E_NOMEM, NULL, "out of memory");
    int rc = check ? check_infile(c, key, p) : GMSS_OK;
    if (rc != GMSS_OK) {
        free(p);
        return rc;
    }
    return set_str(c, slot, p);
}

/* The next item of the comma-separated list at *p, blanks trimmed: its
 * start, and its length in *len; *p moves past the comma, or to NULL after
 * the last item. */
static const char *list_next(const char **p, size_t *len)
{
    const char *s = *p;
    while (*s == ' ' || *s == '\t')
        s++;
    const char *q = s;
    while (*q && *q != ',')
        q++;
    const char *r = q;
    while (r > s && (r[-1] == ' ' || r[-1] == '\t'))
        r--;
    *len = (size_t)(r - s);
    *p = *q ? q + 1 : NULL;
    return s;
}

/* An integer value of key k within its range, or a clear error. */
static int parse_int_key(job_ctx *c, const keydef *k, const char *v,
                         long long *out)
{
    char buf[160];
    if (parse_long(v, out) != 0)
        return ctx_fail(c, GMSS_E_FORMAT, k->name, "'%s' is not an integer",
                        v);
    if (!in_range(k, (double)*out)) {
        range_text(k, buf, sizeof buf);
        return ctx_fail(c, GMSS_E_ARG, k->name, "%lld is outside %s", *out,
                        buf);
    }
    return GMSS_OK;
}

static int parse_set(job_ctx *c, const keydef *k, const char *v,
                     unsigned *out)
{
    unsigned set = 0;
    char known[160];
    for (const char *p = v; p;) {
        size_t n;
        const char *s = list_next(&p, &n);
        if (n == 0)
            return ctx_fail(c, GMSS_E_FORMAT, k->name, "empty item in the "
                            "list '%s'", v);
        int i = name_index(k->names, s, n);
        if (i < 0) {
            names_list(k->names, known, sizeof known);
            return ctx_fail(c, GMSS_E_FORMAT, k->name, "'%.*s' is not one "
                            "of %s", (int)n, s, known);
        }
        if (set & (1u << i))
            return ctx_fail(c, GMSS_E_FORMAT, k->name, "'%s' is listed "
                            "twice", k->names[i]);
        set |= 1u << i;
    }
    *out = set;
    return GMSS_OK;
}

static int parse_bool(const char *v, int *out)
{
    static const char *const yes[] = {"yes", "on", "true", NULL};
    static const char *const no[] = {"no", "off", "false", NULL};
    if (name_index(yes, v, strlen(v)) >= 0) {
        *out = 1;
        return 0;
    }
    if (name_index(no, v, strlen(v)) >= 0) {
        *out = 0;
        return 0;
    }
    return -1;
}

/* The first control character (below 0x20, or DEL) of s, or NULL: an
 * output name with one would put terminal escapes into listings and
 * messages (issue #21). */
static const char *control_char(const char *s)
{
    for (; *s; s++)
        if ((unsigned char)*s < 0x20 || (unsigned char)*s == 0x7f)
            return s;
    return NULL;
}

/* Parse and store one key of the main table. */
static int store_key(job_ctx *c, const keydef *k, const char *v)
{
    gm_job *j = c->job;
    char buf[160];
    long long iv = 0;
    double dv = 0;
    int bv = 0, ev = 0;
    unsigned sv = 0;
    int is_number = 0;

    switch (k->type) {
    case T_TEXT:
        break;
    case T_INFILE:
        break; /* set_path below */
    case T_OUTDIR:
        break;
    case T_NAME: {
        if (strchr(v, '/') || strcmp(v, ".") == 0 || strcmp(v, "..") == 0)
            return ctx_fail(c, GMSS_E_FORMAT, k->name, "'%s' must be a "
                            "plain file name (no '/'), not a path", v);
        const char *cc = control_char(v);
        if (cc)
            return ctx_fail(c, GMSS_E_FORMAT, k->name, "contains the control "
                            "character 0x%02x at character %d: an output "
                            "name is printable text", (unsigned char)*cc,
                            (int)(cc - v) + 1);
        break;
    }
    case T_INT: {
        int rc = parse_int_key(c, k, v, &iv);
        if (rc)
            return rc;
        break;
    }
    case T_REAL:
        if (parse_real(v, &dv) != 0)
            return ctx_fail(c, GMSS_E_FORMAT, k->name, "'%s' is not a "
                            "finite number", v);
        if (!in_range(k, dv)) {
            range_text(k, buf, sizeof buf);
            return ctx_fail(c, GMSS_E_ARG, k->name, "%.10g is outside %s",
                            dv, buf);
        }
        break;
    case T_BOOL:
        if (parse_bool(v, &bv) != 0)
            return ctx_fail(c, GMSS_E_FORMAT, k->name, "'%s' is not yes or "
                            "no", v);
        break;
    case T_ENUM:
        ev = name_index(k->names, v, strlen(v));
        if (ev < 0) {
            names_list(k->names, buf, sizeof buf);
            return ctx_fail(c, GMSS_E_FORMAT, k->name, "'%s' is not one of "
                            "%s", v, buf);
        }
        break;
    case T_SET:
        if (parse_set(c, k, v, &sv) != GMSS_OK)
            return c->e->status;
        break;
    case T_COMPS:
        for (const char *p = v; *p; p++) {
            if (*p < '1' || *p > '6')
                return ctx_fail(c, GMSS_E_FORMAT, k->name, "'%s': components "
                                "are digits 1..6 (e.g. 123456)", v);
            if (sv & (1u << (*p - '1')))
                return ctx_fail(c, GMSS_E_FORMAT, k->name, "'%s': component "
                                "%c is listed twice", v, *p);
            sv |= 1u << (*p - '1');
        }
        break;
    case T_M0:
        ev = name_index(k->names, v, strlen(v));
        break;
    case T_REAL_OR_FILE:
        is_number = parse_real(v, &dv) == 0;
        if (is_number && !in_range(k, dv)) {
            range_text(k, buf, sizeof buf);
            return ctx_fail(c, GMSS_E_ARG, k->name, "%.10g is outside %s",
                            dv, buf);
        }
        break;
    case T_INTLIST: {
        int *dst = j->ltm_subcases, n = 0;
        for (const char *p = v; p;) {
            size_t len;
            const char *s = list_next(&p, &len);
            char item[32];
            if (len == 0 || len >= sizeof item)
                return ctx_fail(c, GMSS_E_FORMAT, k->name, "'%s': %s item "
                                "in the list", v, len == 0 ? "empty" : "a long");
            memcpy(item, s, len);
            item[len] = '\0';
            int rc = parse_int_key(c, k, item, &iv);
            if (rc)
                return rc;
            if (n >= JOB_MAX_INTERFACE_GRIDS)
                return ctx_fail(c, GMSS_E_ARG, k->name, "'%s': more than %d "
                                "subcases (one per interface DOF)", v,
                                JOB_MAX_INTERFACE_GRIDS);
            for (int a = 0; a < n; a++)
                if (dst[a] == (int)iv)
                    return ctx_fail(c, GMSS_E_ARG, k->name, "subcase %lld "
                                    "is listed twice", iv);
            dst[n++] = (int)iv;
        }
        j->n_ltm_subcases = n;
        break;
    }
    case T_GRIDLIST: {
        /* G[:comps], ...: comps 0 = interface_components (job_check) */
        int n = 0;
        for (const char *p = v; p;) {
            size_t len;
            const char *s = list_next(&p, &len);
            char item[48];
            if (len == 0 || len >= sizeof item)
                return ctx_fail(c, GMSS_E_FORMAT, k->name, "'%s': %s item "
                                "in the list", v, len == 0 ? "empty" : "a long");
            memcpy(item, s, len);
            item[len] = '\0';
            unsigned comps = 0;
            char *colon = strchr(item, ':');
            if (colon) {
                *colon = '\0';
                const char *d = colon + 1;
                while (*d == ' ' || *d == '\t')
                    d++;
                if (!*d)
                    return ctx_fail(c, GMSS_E_FORMAT, k->name, "'%s': grid "
                                    "%s has ':' but no components", v, item);
                for (; *d; d++) {
                    if (*d == ' ' || *d == '\t')
                        continue;
                    if (*d < '1' || *d > '6')
                        return ctx_fail(c, GMSS_E_FORMAT, k->name, "'%s': "
                                        "grid %s: components are digits "
                                        "1..6 (e.g. 101:123)", v, item);
                    if (comps & (1u << (*d - '1')))
                        return ctx_fail(c, GMSS_E_FORMAT, k->name, "'%s': "
                                        "grid %s: component %c is listed "
                                        "twice", v, item, *d);
                    comps |= 1u << (*d - '1');
                }
                for (char *t = colon - 1; t >= item && (*t == ' ' ||
                                                        *t == '\t'); t--)
                    *t = '\0';
            }
            int rc = parse_int_key(c, k, item, &iv);
            if (rc)
                return rc;
            if (n >= JOB_MAX_INTERFACE_GRIDS)
                return ctx_fail(c, GMSS_E_LIMIT, k->name, "'%s': more than "
                                "%d grids", v, JOB_MAX_INTERFACE_GRIDS);
            for (int a = 0; a < n; a++)
                if (j->interface_grid_ids[a] == (int)iv)
                    return ctx_fail(c, GMSS_E_ARG, k->name, "grid %lld is "
                                    "listed twice", iv);
            j->interface_grid_ids[n] = (int)iv;
            j->interface_grid_comps[n++] = comps;
        }
        j->n_interface_grids = n;
        break;
    }
    case T_REAL_OR_WORD:
        ev = name_index(k->names, v, strlen(v));
        if (ev < 0) {
            if (parse_real(v, &dv) != 0)
                return ctx_fail(c, GMSS_E_FORMAT, k->name, "'%s' is neither "
                                "'%s' nor a number", v, k->names[0]);
            if (!in_range(k, dv)) {
                range_text(k, buf, sizeof buf);
                return ctx_fail(c, GMSS_E_ARG, k->name, "%.10g is outside "
                                "%s", dv, buf);
            }
        }
        break;
    }

    switch (k->id) {
    case JOB_K_TITLE: return set_str(c, &j->title, dup_str(v));
    case JOB_K_UNITS: j->units = (job_units)ev; break;
    case JOB_K_COMPOSITE_KEEP_MODES: j->composite_keep_modes = (int)iv; break;
    case JOB_K_SPACECRAFT_CB_KEEP_MODES: j->spacecraft_cb_keep_modes = (int)iv; break;
    case JOB_K_COMPOSITE_KEEP_BELOW_HZ: j->composite_keep_below_hz = dv; break;
    case JOB_K_HISTORY_RESAMPLE: j->history_resample = (job_resample)ev; break;
    case JOB_K_WTMASS: j->wtmass = dv; j->wtmass_given = 1; break;
    case JOB_K_COMPOSITE_MODES: return set_path(c, k->name, &j->composite_modes, v, 1);
    case JOB_K_COMPOSITE_SUBCASE: j->composite_subcase = (int)iv; break;
    case JOB_K_COMPOSITE_TABLE: return set_path(c, k->name, &j->composite_table, v, 1);
    case JOB_K_COMPOSITE_DAMPING: j->composite_damping = dv; break;
    case JOB_K_INTERFACE_GRID: j->interface_grid = (int)iv; break;
    case JOB_K_INTERFACE_RESULTANT_GRID: j->interface_resultant_grid = (int)iv; break;
    case JOB_K_INTERFACE_COMPONENTS:
        j->interface_components = sv;
        j->n_interface = (int)strlen(v);
        break;
    case JOB_K_INTERFACE_GRIDS: break; /* stored above */
    case JOB_K_DUMMY_MODES: return set_path(c, k->name, &j->dummy_modes, v, 1);
    case JOB_K_DUMMY_RIGID_MASS: return set_path(c, k->name, &j->dummy_rigid_mass, v, 1);
    case JOB_K_DUMMY_BOUNDARY_STIFFNESS: return set_path(c, k->name, &j->dummy_boundary_stiffness, v, 1);
    case JOB_K_SPACECRAFT_BOUNDARY_STIFFNESS: return set_path(c, k->name, &j->spacecraft_boundary_stiffness, v, 1);
    case JOB_K_DUMMY_DAMPING: j->dummy_damping = dv; break;
    case JOB_K_SPACECRAFT_MODES: return set_path(c, k->name, &j->spacecraft_modes, v, 1);
    case JOB_K_SPACECRAFT_SUBCASE: j->spacecraft_subcase = (int)iv; break;
    case JOB_K_SPACECRAFT_TABLE: return set_path(c, k->name, &j->spacecraft_table, v, 1);
    case JOB_K_SPACECRAFT_RIGID_MASS: return set_path(c, k->name, &j->spacecraft_rigid_mass, v, 1);
    case JOB_K_SPACECRAFT_K: return set_path(c, k->name, &j->spacecraft_k, v, 1);
    case JOB_K_SPACECRAFT_M: return set_path(c, k->name, &j->spacecraft_m, v, 1);
    case JOB_K_SPACECRAFT_LTM: return set_path(c, k->name, &j->spacecraft_ltm, v, 1);
    case JOB_K_SPACECRAFT_LTM_SUBCASES: break; /* stored above */
    case JOB_K_SPACECRAFT_LTM_ACCEL:
        if (dv == 0)
            return ctx_fail(c, GMSS_E_ARG, k->name, "must not be 0 (the "
                            "interface acceleration each LTM subcase stands "
                            "for)");
        j->ltm_accel = dv;
        break;
    case JOB_K_SPACECRAFT_CB_K: return set_path(c, k->name, &j->spacecraft_cb_k, v, 1);
    case JOB_K_SPACECRAFT_CB_M: return set_path(c, k->name, &j->spacecraft_cb_m, v, 1);
    case JOB_K_SPACECRAFT_CB_BSET: return set_str(c, &j->spacecraft_cb_bset, dup_str(v));
    case JOB_K_SPACECRAFT_OTM_DISP: return set_path(c, k->name, &j->spacecraft_otm_disp, v, 1);
    case JOB_K_SPACECRAFT_OTM_DISP_ROWS: return set_path(c, k->name, &j->spacecraft_otm_disp_rows, v, 1);
    case JOB_K_SPACECRAFT_OTM_FORCE: return set_path(c, k->name, &j->spacecraft_otm_force, v, 1);
    case JOB_K_SPACECRAFT_OTM_FORCE_ROWS: return set_path(c, k->name, &j->spacecraft_otm_force_rows, v, 1);
    case JOB_K_SPACECRAFT_OTM_ACCEL: return set_path(c, k->name, &j->spacecraft_otm_accel, v, 1);
    case JOB_K_SPACECRAFT_OTM_ACCEL_ROWS: return set_path(c, k->name, &j->spacecraft_otm_accel_rows, v, 1);
    case JOB_K_SPACECRAFT_CB_GEOMETRY: return set_path(c, k->name, &j->spacecraft_cb_geometry, v, 1);
    case JOB_K_SPACECRAFT_DAMPING:
        /* issue 17: one ratio, or a CSV freq_hz,zeta evaluated at f_s */
        if (is_number) {
            j->spacecraft_damping = dv;
            free(j->spacecraft_damping_table);
            j->spacecraft_damping_table = NULL;
            break;
        }
        if (!path_exists(j, v))
            return ctx_fail(c, GMSS_E_FORMAT, k->name, "'%s' is neither a "
                            "damping ratio (a fraction of critical, e.g. "
                            "0.01 for 1 %%) nor an existing CSV table "
                            "freq_hz,zeta", v);
        j->spacecraft_damping = -1;
        return set_path(c, k->name, &j->spacecraft_damping_table, v, 1);
    case JOB_K_M0:
        if (ev >= 0) {
            j->m0 = ev == 0   ? JOB_M0_ZERO
                    : ev == 1 ? JOB_M0_DUMMY
                              : JOB_M0_SPACECRAFT;
            free(j->m0_path);
            j->m0_path = NULL;
            break;
        }
        j->m0 = JOB_M0_FILE;
        return set_path(c, k->name, &j->m0_path, v, 1);
    case JOB_K_RECOVERED_DAMPING: j->recovered_damping = (job_recovered_damping)ev; break;
    case JOB_K_LV_DAMPING:
        if (is_number && dv == 0)
            return ctx_fail(c, GMSS_E_ARG, k->name, "0 is outside (0, 1): "
                            "the pair bounds need damped LV modes (xi1 > 0, "
                            "method section 5); give the damping ratio of "
                            "the recovered modes");
        if (is_number) {
            j->lv_damping = dv;
            break;
        }
        if (!path_exists(j, v)) {
            /* neither a number nor a file: say what is expected rather
               than "No such file" for a value such as "1%" */
            double pct;
            size_t n = strlen(v);
            char num[64];
            if (n > 1 && n < sizeof num && v[n - 1] == '%') {
                memcpy(num, v, n - 1);
                num[n - 1] = '\0';
                if (parse_real(num, &pct) == 0)
                    return ctx_fail(c, GMSS_E_FORMAT, k->name, "'%s' is not "
                                    "a damping ratio: write the fraction of "
                                    "critical damping, %.10g for %s, or the "
                                    "path of a CSV table freq_hz,zeta", v,
                                    pct / 100, v);
            }
            return ctx_fail(c, GMSS_E_FORMAT, k->name, "'%s' is neither a "
                            "damping ratio (a fraction of critical, e.g. "
                            "0.01 for 1 %%) nor an existing CSV table "
                            "freq_hz,zeta", v);
        }
        j->lv_damping = -1;
        return set_path(c, k->name, &j->lv_damping_table, v, 1);
    case JOB_K_ROUTE: j->route = (job_route)ev; break;
    case JOB_K_RIGID_THRESHOLD_HZ: j->rigid_threshold_hz = dv; break;
    case JOB_K_SRS_DAMPING:
        j->srs_damping_spacecraft = ev == 0;
        j->srs_damping = ev == 0 ? 0 : dv;
        break;
    case JOB_K_SRS_POINTS: j->srs_points = (int)iv; break;
    case JOB_K_SRS_PAD_PERIODS: j->srs_pad_periods = dv; break;
    case JOB_K_FORM: j->forms = sv; break;
    case JOB_K_V0: j->v0 = (job_v0)ev; break;
    case JOB_K_TUNING: j->tuning = (job_tuning)ev; break;
    case JOB_K_ALPHA_MIN: j->alpha_min = dv; break;
    case JOB_K_ALPHA_MAX: j->alpha_max = dv; break;
    case JOB_K_ALPHA_STEP: j->alpha_step = dv; break;
    case JOB_K_LOCAL_TOLERANCE: j->local_tolerance = dv; break;
    case JOB_K_COMBINE_LV: j->combine_lv = sv; break;
    case JOB_K_COMBINE_SC: j->combine_sc = sv; break;
    case JOB_K_WEIGHTS:
        if (is_number) {
            j->weight = dv;
            break;
        }
        j->weight = -1;
        return set_path(c, k->name, &j->weights_table, v, 1);
    case JOB_K_WEIGHTS_SC:
        if (is_number) {
            j->weight_sc = dv;
            break;
        }
        j->weight_sc = -1;
        return set_path(c, k->name, &j->weights_sc_table, v, 1);
    case JOB_K_TRUNCATION: j->truncation = bv; break;
    case JOB_K_INTERFACE_ACC: j->interface_acc = (job_iface_acc)ev; break;
    case JOB_K_BASE_FLOOR: j->base_floor = bv; break;
    case JOB_K_MASSIVE_FLOOR: j->massive_floor = bv; break;
    case JOB_K_RESPONSE_FLOOR: j->response_floor = bv; break;
    case JOB_K_GPWG_CHECK: j->gpwg_check = (job_gpwg_check)ev; break;
    case JOB_K_THREADS: j->threads = (int)iv; break;
    case JOB_K_DIR: {
        char *p = resolve_path(j, v);
        if (!p)
            return ctx_fail(c, GMSS_E_NOMEM, NULL, "out of memory");
        if (check_outdir(c, k->name, p) != GMSS_OK) {
            free(p);
            return c->e->status;
        }
        return set_str(c, &j->out_dir, p);
    }
    case JOB_K_BASENAME: return set_str(c, &j->basename, dup_str(v));
    case JOB_K_OP2: j->op2 = bv; break;
    case JOB_K_PUNCH: j->punch = bv; break;
    case JOB_K_HDF5: j->hdf5 = bv; break;
    case JOB_K_HTML: j->html = bv; break;
    case JOB_K_FORCE: j->force = bv; break;
    case JOB_K_ELEMENT_FORCES:
        j->element_forces = (job_elem_forces)ev;
        break;
    case JOB_K_COUNT: break;
    }
    return GMSS_OK;
}

/* ---- the inih callback --------------------------------------------------- */

static int on_event_key(job_ctx *c, const char *name, const char *value)
{
    gm_job_event *ev = c->cur_event;
    int i = name_index(event_keys, name, strlen(name));
    if (i < 0) {
        char known[80];
        names_list(event_keys, known, sizeof known);
        return ctx_fail(c, GMSS_E_FORMAT, name, "unknown key in an event "
                        "section (known: %s)", known);
    }
    int *line = &c->event_line[NEVKEYS * (size_t)(ev - c->job->events) +
                               (size_t)i];
    if (*line)
        return ctx_fail(c, GMSS_E_FORMAT, name, "given twice (first at line "
                        "%d)", *line);
    *line = c->lineno;
    if (i == 3) { /* initial_state = auto | rest | first-sample | FILE */
        ev->initial_state_line = c->lineno;
        if (strcasecmp(value, "auto") == 0)
            ev->initial_state = JOB_INIT_AUTO;
        else if (strcasecmp(value, "rest") == 0)
            ev->initial_state = JOB_INIT_REST;
        else if (strcasecmp(value, "first-sample") == 0)
            ev->initial_state = JOB_INIT_FIRST_SAMPLE;
        else {
            ev->initial_state = JOB_INIT_FILE;
            return set_path(c, name, &ev->initial_state_path, value, 1);
        }
        return GMSS_OK;
    }
    if (i >= 4 && i <= 7) { /* issue 17: *_var, time_var */
        char *dst = i == 4 ? ev->qddot_var : i == 5 ? ev->q_var
                  : i == 6 ? ev->qdot_var : ev->time_var;
        size_t n = strlen(value);
        int ok = n >= 1 && n <= JOB_VAR_NAME_MAX && isalpha((unsigned char)value[0]);
        for (size_t k = 0; ok && k < n; k++)
            ok = isalnum((unsigned char)value[k]) || value[k] == '_';
        if (!ok)
            return ctx_fail(c, GMSS_E_FORMAT, name, "'%s' is not a matrix or "
                            "variable name (1..%d letters, digits and _, a "
                            "letter first)", value, JOB_VAR_NAME_MAX);
        memcpy(dst, value, n + 1);
        return GMSS_OK;
    }
    if (i == 8) { /* sample_rate, Hz */
        double r;
        if (parse_real(value, &r) != 0)
            return ctx_fail(c, GMSS_E_FORMAT, name, "'%s' is not a number "
                            "(samples per second, Hz)", value);
        if (!(r > 0) || r > 1e9)
            return ctx_fail(c, GMSS_E_ARG, name, "%.10g is outside (0, 1e9] "
                            "Hz", r);
        ev->sample_rate = r;
        return GMSS_OK;
    }
    char **slot = i == 0 ? &ev->qddot : i == 1 ? &ev->q : &ev->qdot;
    return set_path(c, name, slot, value, 1);
}

static int on_key(void *user, const char *section, const char *name,
                  const char *value)
{
    job_ctx *c = user;
    (void)section; /* the reader tracks sections itself (see top) */
    if (ctx_failed(c))
        return 1; /* keep the first error; the reader stops the parse */
    if (c->cur_sec == SEC_NONE) {
        ctx_fail(c, GMSS_E_FORMAT, NULL, "not a job file: '%s' comes "
                 "before any [section] header (a job file is INI text "
                 "whose first entry is a section such as [inputs]; "
                 "doc/job-file.md)", name);
        return 0;
    }
    if (!value || !*value) {
        ctx_fail(c, GMSS_E_FORMAT, name, "empty value");
        return 0;
    }
    if (c->cur_sec == SEC_EVENT)
        return on_event_key(c, name, value) == GMSS_OK;

    for (size_t i = 0; i < NKEYS; i++) {
        if (keys[i].sec != c->cur_sec || strcmp(keys[i].name, name) != 0)
            continue;
        int *line = &c->job->line[keys[i].id];
        if (*line) {
            ctx_fail(c, GMSS_E_FORMAT, name, "given twice (first at line %d)",
                     *line);
            return 0;
        }
        *line = c->lineno;
        return store_key(c, &keys[i], value) == GMSS_OK;
    }
    char known[512];
    size_t used = 0;
    known[0] = '\0';
    for (size_t i = 0; i < NKEYS && used < sizeof known; i++)
        if (keys[i].sec == c->cur_sec) {
            int k = snprintf(known + used, sizeof known - used, "%s%s",
                             used ? ", " : "", keys[i].name);
            if (k > 0)
                used += (size_t)k;
        }
    ctx_fail(c, GMSS_E_FORMAT, name, "unknown key (known in [%s]: %s)",
             sec_names[c->cur_sec], known);
    return 0;
}

/* ---- section headers (seen by the reader) -------------------------------- */

static int valid_event_name(const char *s, size_t n)
{
    if (n == 0 || n > JOB_EVENT_NAME_MAX)
        return 0;
    for (size_t i = 0; i < n; i++)
        if (!(isalnum((unsigned char)s[i]) || s[i] == '_' || s[i] == '-' ||
              s[i] == '.'))
            return 0;
    return 1;
}

/* line[0] == '[': classify the header, make it current. */
static int on_header(job_ctx *c, const char *line, size_t n)
{
    const char *close = memchr(line, ']', n);
    if (!close)
        return GMSS_OK; /* inih reports the syntax error */
    for (const char *p = close + 1; p < line + n; p++) {
        if (*p == ';')
            break;
        if (*p != ' ' && *p != '\t') {
            c->cur_sec = SEC_NONE;
            return ctx_fail(c, GMSS_E_FORMAT, NULL, "text after the section "
                            "header '%.*s'", (int)(close + 1 - line), line);
        }
    }
    const char *s = line + 1, *t = close;
    while (s < t && (*s == ' ' || *s == '\t'))
        s++;
    while (t > s && (t[-1] == ' ' || t[-1] == '\t'))
        t--;
    size_t len = (size_t)(t - s);
    sec_id id = SEC_NONE;
    for (int i = 0; i < SEC_COUNT; i++)
        if (i != SEC_EVENT && strlen(sec_names[i]) == len &&
            memcmp(sec_names[i], s, len) == 0)
            id = (sec_id)i;
    c->cur_sec = SEC_NONE;
    c->cur_event = NULL;
    if (id == SEC_NONE && len >= 5 && memcmp(s, "event", 5) == 0 &&
        (len == 5 || s[5] == ' ' || s[5] == '\t')) {
        if (c->options_only)
            return ctx_fail(c, GMSS_E_ARG, NULL, "'[%.*s]': stage options "
                            "are the keys of [recovery], [srs] and [bounds] "
                            "only (a history is a gmss_history)", (int)len,
                            s);
        const char *nm = s + 5;
        while (nm < t && (*nm == ' ' || *nm == '\t'))
            nm++;
        size_t nlen = (size_t)(t - nm);
        if (!valid_event_name(nm, nlen))
            return ctx_fail(c, GMSS_E_FORMAT, NULL, "'[%.*s]': an event "
                            "section is [event NAME], NAME 1..%d characters "
                            "of letters, digits, '_', '-', '.'", (int)len, s,
                            JOB_EVENT_NAME_MAX);
        gm_job *j = c->job;
        for (size_t i = 0; i < j->n_events; i++)
            if (strlen(j->events[i].name) == nlen &&
                memcmp(j->events[i].name, nm, nlen) == 0)
                return ctx_fail(c, GMSS_E_FORMAT, NULL, "[event %s] appears "
                                "twice (first at line %d)", j->events[i].name,
                                j->events[i].line);
            else if (strlen(j->events[i].name) == nlen &&
                     strncasecmp(j->events[i].name, nm, nlen) == 0)
                return ctx_fail(c, GMSS_E_FORMAT, NULL, "[event %.*s] and "
                                "[event %s] (line %d) differ only in case: "
                                "their output files would be one file on a "
                                "case-insensitive file system", (int)nlen,
                                nm, j->events[i].name, j->events[i].line);
        if (j->n_events >= JOB_MAX_EVENTS)
            return ctx_fail(c, GMSS_E_LIMIT, NULL, "more than %d event "
                            "sections", JOB_MAX_EVENTS);
        gm_job_event *ev = &j->events[j->n_events++];
        memset(ev, 0, sizeof *ev);
        memcpy(ev->name, nm, nlen);
        ev->name[nlen] = '\0';
        ev->line = c->lineno;
        if (!c->sec_line[SEC_EVENT])
            c->sec_line[SEC_EVENT] = c->lineno;
        c->cur_sec = SEC_EVENT;
        c->cur_event = ev;
        return GMSS_OK;
    }
    if (id == SEC_NONE)
        return ctx_fail(c, GMSS_E_FORMAT, NULL, "unknown section '[%.*s]' "
                        "(known: [job], [inputs], [event NAME], [recovery], "
                        "[srs], [bounds], [outputs])", (int)len, s);
    if (c->sec_line[id])
        return ctx_fail(c, GMSS_E_FORMAT, NULL, "section [%s] appears twice "
                        "(first at line %d)", sec_names[id], c->sec_line[id]);
    if (c->options_only && id != SEC_RECOVERY && id != SEC_SRS &&
        id != SEC_BOUNDS)
        return ctx_fail(c, GMSS_E_ARG, NULL, "section [%s]: stage options "
                        "are the keys of [recovery], [srs] and [bounds] "
                        "only", sec_names[id]);
    c->sec_line[id] = c->lineno;
    c->cur_sec = id;
    return GMSS_OK;
}

/* ---- the line reader handed to ini_parse_stream ---------------------------- */

static char *read_line(char *str, int num, void *stream)
{
    job_ctx *c = stream;
    if (ctx_failed(c) || c->pos >= c->len || num < 3)
        return NULL;
    if (c->pos == 0 && c->len >= 3 && memcmp(c->text, "\xEF\xBB\xBF", 3) == 0)
        c->pos = 3; /* UTF-8 byte-order mark */
    const char *line = c->text + c->pos;
    const char *nl = memchr(line, '\n', c->len - c->pos);
    size_t n = nl ? (size_t)(nl - line) : c->len - c->pos;
    c->pos += n + (nl ? 1 : 0);
    c->lineno++;
    if (n > 0 && line[n - 1] == '\r')
        n--;
    if (memchr(line, '\0', n)) {
        ctx_fail(c, GMSS_E_FORMAT, NULL, "not a job file: a NUL byte in "
                 "the line (a binary file; a job file is INI text, "
                 "doc/job-file.md)");
        return NULL;
    }
    size_t max = (size_t)num - 3 < JOB_MAX_LINE ? (size_t)num - 3
                                                 : JOB_MAX_LINE;
    if (n > max) {
        ctx_fail(c, GMSS_E_LIMIT, NULL, "line is %zu characters long, more "
                 "than the %zu libinih reads (use a shorter or relative "
                 "path)", n, max);
        return NULL;
    }
    size_t b = 0;
    while (b < n && (line[b] == ' ' || line[b] == '\t'))
        b++;
    if (b < n && b > 0 && line[b] != ';' && line[b] != '#') {
        ctx_fail(c, GMSS_E_FORMAT, NULL, "indented line: lines must start "
                 "in column 1 (libinih would read this as a continuation "
                 "of the previous value)");
        return NULL;
    }
    if (b == 0 && n > 0 && line[0] == '[' && on_header(c, line, n) != GMSS_OK)
        return NULL;
    memcpy(str, line, n);
    str[n] = '\n';
    str[n + 1] = '\0';
    return str;
}

/* ---- defaults, cross-key checks ---------------------------------------- */

static void job_defaults(gm_job *j)
{
    j->composite_damping = -1;
    j->spacecraft_damping = -1;
    j->spacecraft_damping_table = NULL;
    j->dummy_damping = -1;
    j->interface_components = 0x3f;
    j->n_interface = 6;
    j->m0 = JOB_M0_DUMMY;
    j->recovered_damping = JOB_RDAMP_TABLE;
    j->lv_damping = -1;
    j->route = JOB_ROUTE_FORCING;
    j->rigid_threshold_hz = 0.01;
    j->srs_damping_spacecraft = 1;
    j->srs_points = 50;
    j->srs_pad_periods = 1;
    j->forms = JOB_FORM_PAPER;
    j->v0 = JOB_V0_SRS;
    j->tuning = JOB_TUNING_NONE;
    j->alpha_min = 0.9;
    j->alpha_max = 1.1;
    j->alpha_step = 0.005;
    j->local_tolerance = 0.10;
    /* the recommended analysis (issue 16, session 12, doc/conservatism.md
       "The recommended analysis, session 12"): QS+RSS over LV modes (the
       rigid-body term in absolute value plus the RSS of the elastic
       terms), RSS over spacecraft modes, the massive-mode and response
       floors.  On 7 problems 0 items below 1 x verify and every member
       load, massive-mode q_s and interface acceleration >= 1 x the
       physical model's peaks (members >= 1.014); member-load medians 1.95
       default, 2.0 inertia, 2.11 offset, 2.44 cutoff (ABS over l, session
       11: 2.18, 2.21, 2.56, 2.73).  ABS over l was kept in session 11 for
       q_s of massive modes against the physical model (RSS over l: the
       sample's mode 6 at 0.991); with the floors under both damping
       conventions (core/massive.h MF-4) every rule over l is at >= 1 there. */
    j->combine_lv = JOB_COMBINE_QS_RSS;
    j->combine_sc = JOB_COMBINE_RSS;
    j->weight = -1;
    j->weight_sc = -1;
    j->truncation = 1;
    j->interface_acc = JOB_IFACE_ACC_MAX;
    j->base_floor = 0; /* issue 16, session 11: off in the recommended
                          analysis: with the response floor it only raised
                          the member-load medians (paper ABS / RSS: 2.16 ->
                          2.62 default, 5.94 -> 9.53 tuned, 19.3 -> 61.3
                          heavy); it stays available by name */
    j->massive_floor = 1; /* issue 16: measured to bound q_s of every mode
                             with >= 0.5 % of the mass on 7 problems
                             (doc/conservatism.md "Massive-mode floor") */
    j->response_floor = 1; /* issue 16, session 11: doc/bounds.md
                              "Response floor" (>= verify by construction;
                              the physical model is the evidence) */
    j->ltm_accel = 1;
    j->gpwg_check = JOB_GPWG_WARN;
    j->units = JOB_UNITS_UNSTATED;
    j->wtmass = 1;
    j->threads = 0;
    j->op2 = 1;
    j->punch = 0;
    j->hdf5 = 1;
    j->html = 1;
    j->force = 0;
}

/* An error attached to key k's line (or its section's header line). */
static int key_fail(job_ctx *c, job_key k, int status, const char *fmt, ...)
#if defined(__GNUC__)
    __attribute__((format(printf, 4, 5)))
#endif
    ;
static int key_fail(job_ctx *c, job_key k, int status, const char *fmt, ...)
{
    const keydef *d = NULL;
    for (size_t i = 0; i < NKEYS; i++)
        if (keys[i].id == k)
            d = &keys[i];
    char msg[GM_ERR_MSG_MAX];
    va_list ap;
    va_start(ap, fmt);
    vsnprintf(msg, sizeof msg, fmt, ap);
    va_end(ap);
    c->lineno = c->job->line[k] ? c->job->line[k] : c->sec_line[d->sec];
    c->cur_sec = d->sec;
    c->cur_event = NULL;
    return ctx_fail(c, status, d->name, "%s", msg);
}

static int require(job_ctx *c, job_key k, const char *what)
{
    if (c->job->line[k])
        return GMSS_OK;
    return key_fail(c, k, GMSS_E_FORMAT, "required key missing (%s)", what);
}

/* gm_log sink of job_load's gm_out_tidy: the notices kept in the job. */
static void tidy_note(void *user, int level, const char *msg)
{
    (void)level;
    gm_job *j = user;
    size_t have = j->tidy_notes ? strlen(j->tidy_notes) : 0;
    size_t n = strlen(msg);
    char *p = realloc(j->tidy_notes, have + n + 2);
    if (!p)
        return;
    memcpy(p + have, msg, n);
    p[have + n] = '\n';
    p[have + n + 1] = '\0';
    j->tidy_notes = p;
}

/* The [outputs] overrides (gmss run --outdir, --basename, --force) over
 * the file's values, before the checks of the directory and of existing
 * outputs that follow in job_check.  Their errors name the override, not a
 * line of the file. */
static int apply_overrides(job_ctx *c)
{
    const gm_job_overrides *ov = c->ov;
    gm_job *j = c->job;
    if (ov->basename) {
        const char *b = ov->basename;
        if (!*b || strchr(b, '/') || strcmp(b, ".") == 0 ||
            strcmp(b, "..") == 0)
            return gm_err_set(c->e, GMSS_E_ARG, "basename override '%s' "
                              "(--basename) must be a plain file name (no "
                              "'/'), not a path", b);
        if (set_str(c, &j->basename, dup_str(b)) != GMSS_OK)
            return c->e->status;
    }
    if (ov->out_dir) {
        const char *d = ov->out_dir;
        struct stat st;
        if (!*d)
            return gm_err_set(c->e, GMSS_E_ARG, "output directory override "
                              "(--outdir) is empty");
        if (stat(d, &st) != 0)
            return gm_err_set(c->e, GMSS_E_IO, "output directory %s "
                              "(--outdir): %s (gmss does not create it)", d,
                              strerror(errno));
        if (!S_ISDIR(st.st_mode))
            return gm_err_set(c->e, GMSS_E_IO, "output directory %s "
                              "(--outdir) is not a directory", d);
        if (access(d, W_OK | X_OK) != 0)
            return gm_err_set(c->e, GMSS_E_IO, "output directory %s "
                              "(--outdir) is not writable: %s", d,
                              strerror(errno));
        if (set_str(c, &j->out_dir, dup_str(d)) != GMSS_OK)
            return c->e->status;
    }
    if (ov->force >= 0)
        j->force = ov->force != 0;
    return GMSS_OK;
}

/* The cross-key checks of [recovery] and [bounds] (also those of the
 * stage options, job_parse_options). */
static int check_options(job_ctx *c)
{
    gm_job *j = c->job;
    const int *L = j->line;

    /* recovery (not for a stage after the recovery, job_parse_options
       checks = 2: its damping is the recovery's) */
    if (c->options_only == 4)
        ;
    else if (j->recovered_damping == JOB_RDAMP_TABLE && !L[JOB_K_LV_DAMPING])
        return key_fail(c, L[JOB_K_RECOVERED_DAMPING] ? JOB_K_RECOVERED_DAMPING
                                                      : JOB_K_LV_DAMPING,
                        GMSS_E_FORMAT, "recovered_damping = table needs "
                        "lv_damping (a damping ratio or a CSV table)");
    else if (j->recovered_damping == JOB_RDAMP_ENERGY && L[JOB_K_LV_DAMPING])
        return key_fail(c, JOB_K_LV_DAMPING, GMSS_E_ARG, "not used with "
                        "recovered_damping = energy (line %d)",
                        L[JOB_K_RECOVERED_DAMPING]);

    /* bounds */
    if ((j->forms & JOB_FORM_SRS_COUPLED) && !(j->forms & JOB_FORM_PAPER))
        return key_fail(c, JOB_K_FORM, GMSS_E_ARG, "srs-coupled is reported "
                        "beside the paper form, never instead of it (method "
                        "5b): list paper too");
    static const job_key alpha_keys[] = {JOB_K_ALPHA_MIN, JOB_K_ALPHA_MAX,
                                         JOB_K_ALPHA_STEP};
    for (size_t i = 0; i < 3; i++)
        if (j->tuning != JOB_TUNING_GLOBAL && L[alpha_keys[i]])
            return key_fail(c, alpha_keys[i], GMSS_E_ARG, "applies only to "
                            "tuning = global, not tuning = %s",
                            job_tuning_name(j->tuning));
    if (j->tuning != JOB_TUNING_LOCAL && L[JOB_K_LOCAL_TOLERANCE])
        return key_fail(c, JOB_K_LOCAL_TOLERANCE, GMSS_E_ARG, "applies only "
                        "to tuning = local, not tuning = %s",
                        job_tuning_name(j->tuning));
    if (j->tuning == JOB_TUNING_GLOBAL) {
        if (!(j->alpha_min < j->alpha_max))
            return key_fail(c, L[JOB_K_ALPHA_MAX] ? JOB_K_ALPHA_MAX
                                                  : JOB_K_ALPHA_MIN,
                            GMSS_E_ARG, "alpha_min %.10g must be below "
                            "alpha_max %.10g", j->alpha_min, j->alpha_max);
        double steps = (j->alpha_max - j->alpha_min) / j->alpha_step + 1;
        if (steps > JOB_MAX_ALPHA_STEPS)
            return key_fail(c, JOB_K_ALPHA_STEP, GMSS_E_LIMIT, "%.10g gives "
                            "%.0f tuning factors, more than %d",
                            j->alpha_step, floor(steps), JOB_MAX_ALPHA_STEPS);
        if (j->alpha_step > j->alpha_max - j->alpha_min)
            return key_fail(c, JOB_K_ALPHA_STEP, GMSS_E_ARG, "%.10g is larger "
                            "than the range alpha_max - alpha_min = %.10g",
                            j->alpha_step, j->alpha_max - j->alpha_min);
    }
    /* weights: W_l over LV modes [R-37] (a constant, or a table of
       f_l / f_s) and, when weights_sc is not given and weights is a
       constant, W_s over spacecraft modes too; weights_sc: W_s(f_s)
       [R-40] (a constant or a table of f_s) */
    int lv_w = (j->combine_lv & JOB_COMBINE_WEIGHTED) != 0;
    int sc_w = (j->combine_sc & JOB_COMBINE_WEIGHTED) != 0;
    if (lv_w && !L[JOB_K_WEIGHTS])
        return key_fail(c, JOB_K_COMBINE_LV, GMSS_E_ARG, "'weighted' needs "
                        "weights (a constant or a CSV table freq_ratio, "
                        "weight) in [bounds]");
    if (sc_w && !L[JOB_K_WEIGHTS_SC] && j->weights_table)
        return key_fail(c, JOB_K_COMBINE_SC, GMSS_E_ARG, "'weighted': the "
                        "table of weights (line %d) is W_l(f_l / f_s) over LV "
                        "modes [R-37], which has no meaning over spacecraft "
                        "modes; give weights_sc (a constant, or a CSV table "
                        "freq_hz, weight: W_s(f_s) [R-40])",
                        L[JOB_K_WEIGHTS]);
    if (sc_w && !L[JOB_K_WEIGHTS_SC] && !L[JOB_K_WEIGHTS])
        return key_fail(c, JOB_K_COMBINE_SC, GMSS_E_ARG, "'weighted' needs "
                        "weights_sc (a constant or a CSV table freq_hz, "
                        "weight) or a constant weights in [bounds]");
    if (L[JOB_K_WEIGHTS] && !lv_w && !(sc_w && !L[JOB_K_WEIGHTS_SC]))
        return key_fail(c, JOB_K_WEIGHTS, GMSS_E_ARG, "not used: %s",
                        sc_w ? "combine_lv does not list 'weighted' and "
                               "weights_sc gives the weighting over "
                               "spacecraft modes"
                             : "neither combine_lv nor combine_sc lists "
                               "'weighted'");
    if (L[JOB_K_WEIGHTS_SC] && !sc_w)
        return key_fail(c, JOB_K_WEIGHTS_SC, GMSS_E_ARG, "not used: "
                        "combine_sc does not list 'weighted'");
    return GMSS_OK;
}

/* issue 17: a multi-point interface (interface_grids with more than one
 * grid; doc/job-file.md "Multi-point interfaces").  The runner takes it
 * through the modal-table route: composite shapes at every grid, the
 * dummy's and the spacecraft's tables with one participation column per
 * interface DOF, n_i x n_i rigid masses and the boundary stiffnesses
 * K_bb of both.  What it does not take is refused here, by key. */
static int job_check_multipoint(job_ctx *c)
{
    gm_job *j = c->job;
    const int *L = j->line;
    static const job_key mp_only[] = {JOB_K_DUMMY_BOUNDARY_STIFFNESS,
                                      JOB_K_SPACECRAFT_BOUNDARY_STIFFNESS};
    if (j->n_interface_grids <= 1) {
        for (size_t i = 0; i < 2; i++)
            if (L[mp_only[i]])
                return key_fail(c, mp_only[i], GMSS_E_ARG, "applies only to "
                                "a multi-point interface (interface_grids "
                                "with several grids): one grid is statically "
                                "determinate and its K_bb is 0");
        if (L[JOB_K_SPACECRAFT_CB_GEOMETRY])
            return key_fail(c, JOB_K_SPACECRAFT_CB_GEOMETRY, GMSS_E_ARG,
                            "applies only to a multi-point interface "
                            "(interface_grids with several grids): the "
                            "resultant interface force needs the grids' "
                            "positions");
        if (L[JOB_K_INTERFACE_RESULTANT_GRID])
            return key_fail(c, JOB_K_INTERFACE_RESULTANT_GRID, GMSS_E_ARG,
                            "applies only to a multi-point interface "
                            "(interface_grids with several grids): one "
                            "grid's interface force is taken at that grid");
        if (j->m0 == JOB_M0_SPACECRAFT)
            return key_fail(c, JOB_K_M0, GMSS_E_ARG, "spacecraft applies "
                            "only to a multi-point interface (interface_grids "
                            "with several grids)");
        return GMSS_OK;
    }
    /* session 13: an LTM run of a multi-point interface has one static
       subcase per interface DOF (loads -M [phi_R; I] e_j, doc/recovery.md
       "LTM_static with several grids"); by default 1 .. n_i in the order
       of interface_grids */
    if (L[JOB_K_SPACECRAFT_LTM_SUBCASES] &&
        j->n_ltm_subcases != j->n_interface)
        return key_fail(c, JOB_K_SPACECRAFT_LTM_SUBCASES, GMSS_E_ARG,
                        "%d subcases for %d interface DOFs (give one per "
                        "DOF of interface_grids, in its order)",
                        j->n_ltm_subcases, j->n_interface);
    if (L[JOB_K_SPACECRAFT_LTM] && !L[JOB_K_SPACECRAFT_LTM_SUBCASES])
        for (int a = 0; a < j->n_interface && a < JOB_MAX_INTERFACE_GRIDS; a++)
            j->ltm_subcases[a] = a + 1;
    /* the K/M route (issue 17): M_ii, m_si, K_bb and phi_R at every point
       come from the matrices; the tables, when given, are compared */
    int km = L[JOB_K_SPACECRAFT_K] && L[JOB_K_SPACECRAFT_M];
    /* session 13: a Craig-Bampton spacecraft gives them from its CB
       matrices (K_bb, M_bb, M_qb: doc/craig-bampton.md) */
    int cb = L[JOB_K_SPACECRAFT_CB_K] != 0;
    km = km || cb;
    if (require(c, JOB_K_DUMMY_BOUNDARY_STIFFNESS, "a multi-point interface "
                "needs the dummy's boundary stiffness K_bb,d = K_ii + K_io "
                "phi_R (n_i x n_i)") ||
        (!km && require(c, JOB_K_SPACECRAFT_BOUNDARY_STIFFNESS, "a "
                        "multi-point interface needs the new spacecraft's "
                        "boundary stiffness K_bb = K_ii + K_io phi_R (n_i x "
                        "n_i), or spacecraft_k / spacecraft_m")) ||
        (!km && require(c, JOB_K_SPACECRAFT_RIGID_MASS, "a multi-point "
                        "interface needs the new spacecraft's n_i x n_i "
                        "M_ii, or spacecraft_k / spacecraft_m")) ||
        (!cb && require(c, JOB_K_SPACECRAFT_TABLE, "a multi-point interface takes "
                "the new spacecraft's modal table (mode, freq_hz, zeta; "
                "m_GRID_COMP columns unless spacecraft_k / spacecraft_m give "
                "them)")))
        return c->e->status;
    if (!L[JOB_K_M0])
        j->m0 = JOB_M0_SPACECRAFT;
    /* m0 = FILE (issue 17): an n_i x n_i M0, K0 = 0 (run_load_m0) */
    /* the resultant interface force about the first grid by default */
    if (!L[JOB_K_INTERFACE_RESULTANT_GRID])
        j->interface_resultant_grid = j->interface_grid_ids[0];
    /* session 13: with an LTM run the table route has DTM_static (the
       displacement correction) and LTM_static (member loads); the
       acceleration correction still needs phi_R (K and M) */
    int ltm = L[JOB_K_SPACECRAFT_LTM] != 0;
    if (!km && !ltm && L[JOB_K_TRUNCATION] && j->truncation)
        return key_fail(c, JOB_K_TRUNCATION, GMSS_E_ARG, "on needs the new "
                        "spacecraft's constraint modes phi_R at every point "
                        "or its LTM run, which the table route of a "
                        "multi-point interface does not have: give "
                        "spacecraft_k / spacecraft_m or spacecraft_ltm, or "
                        "set truncation = off");
    if (!km && !ltm)
        j->truncation = 0;
    if (L[JOB_K_GPWG_CHECK] && j->gpwg_check != JOB_GPWG_OFF)
        return key_fail(c, JOB_K_GPWG_CHECK, GMSS_E_ARG, "the OGPWG check "
                        "compares a 6 x 6 mass about one grid; a multi-point "
                        "interface has none: set gpwg_check = off");
    j->gpwg_check = JOB_GPWG_OFF;
    return GMSS_OK;
}

static int job_check(job_ctx *c)
{
    gm_job *j = c->job;
    const int *L = j->line;

    if (L[JOB_K_INTERFACE_GRID] && L[JOB_K_INTERFACE_GRIDS])
        return key_fail(c, JOB_K_INTERFACE_GRIDS, GMSS_E_ARG, "contradicts "
                        "interface_grid (line %d): give the interface as "
                        "one or the other", L[JOB_K_INTERFACE_GRID]);
    if (L[JOB_K_INTERFACE_GRIDS]) {
        /* grids without ':comps' take interface_components; n_i = the sum */
        int ni = 0;
        for (int g = 0; g < j->n_interface_grids; g++) {
            if (!j->interface_grid_comps[g])
                j->interface_grid_comps[g] = j->interface_components;
            for (int q = 0; q < 6; q++)
                ni += (j->interface_grid_comps[g] >> q) & 1u;
        }
        if (ni > GM_PAIR_MAX_NI)
            return key_fail(c, JOB_K_INTERFACE_GRIDS, GMSS_E_LIMIT, "%d "
                            "grids with n_i = %d interface DOFs, at most %d",
                            j->n_interface_grids, ni, GM_PAIR_MAX_NI);
        j->interface_grid = j->interface_grid_ids[0];
        j->n_interface = ni;
        if (j->n_interface_grids == 1)
            /* one grid: exactly interface_grid + interface_components */
            j->interface_components = j->interface_grid_comps[0];
    }
    if (require(c, JOB_K_COMPOSITE_MODES, "the composite LV + dummy modes") ||
        (!L[JOB_K_INTERFACE_GRIDS] &&
         require(c, JOB_K_INTERFACE_GRID, "the interface grid id")) ||
        require(c, JOB_K_DUMMY_MODES, "the dummy's modal table"))
        return c->e->status;
    /* the Craig-Bampton route (doc/craig-bampton.md) replaces the modes
       file, its table and the rigid mass */
    int cb = L[JOB_K_SPACECRAFT_CB_K] || L[JOB_K_SPACECRAFT_CB_M];
    static const job_key cb_only[] = {
        JOB_K_SPACECRAFT_CB_BSET, JOB_K_SPACECRAFT_OTM_DISP,
        JOB_K_SPACECRAFT_OTM_DISP_ROWS, JOB_K_SPACECRAFT_OTM_FORCE,
        JOB_K_SPACECRAFT_OTM_FORCE_ROWS, JOB_K_SPACECRAFT_CB_KEEP_MODES,
        JOB_K_SPACECRAFT_OTM_ACCEL, JOB_K_SPACECRAFT_OTM_ACCEL_ROWS,
        JOB_K_SPACECRAFT_CB_GEOMETRY};
    static const job_key not_cb[] = {
        JOB_K_SPACECRAFT_MODES, JOB_K_SPACECRAFT_SUBCASE, JOB_K_SPACECRAFT_K,
        JOB_K_SPACECRAFT_M, JOB_K_SPACECRAFT_LTM};
    if (!cb) {
        for (size_t i = 0; i < sizeof cb_only / sizeof cb_only[0]; i++)
            if (L[cb_only[i]])
                return key_fail(c, cb_only[i], GMSS_E_ARG, "applies only "
                                "to a Craig-Bampton spacecraft "
                                "(spacecraft_cb_k, spacecraft_cb_m)");
    } else {
        if (!L[JOB_K_SPACECRAFT_CB_K] || !L[JOB_K_SPACECRAFT_CB_M])
            return key_fail(c, L[JOB_K_SPACECRAFT_CB_K]
                                   ? JOB_K_SPACECRAFT_CB_K
                                   : JOB_K_SPACECRAFT_CB_M,
                            GMSS_E_ARG, "spacecraft_cb_k and "
                            "spacecraft_cb_m go together");
        for (size_t i = 0; i < sizeof not_cb / sizeof not_cb[0]; i++)
            if (L[not_cb[i]])
                return key_fail(c, not_cb[i], GMSS_E_ARG, "does not apply "
                                "to a Craig-Bampton spacecraft (its modes, "
                                "masses and recovery come from "
                                "spacecraft_cb_k, spacecraft_cb_m and the "
                                "OTMs)");
        if (require(c, JOB_K_SPACECRAFT_OTM_DISP, "the CB spacecraft's "
                    "displacement OTM (MUG1 / DTM)") ||
            require(c, JOB_K_SPACECRAFT_OTM_DISP_ROWS, "the row labels of "
                    "spacecraft_otm_disp (CSV grid,component)"))
            return c->e->status;
        if (!!L[JOB_K_SPACECRAFT_OTM_FORCE] !=
            !!L[JOB_K_SPACECRAFT_OTM_FORCE_ROWS])
            return key_fail(c, L[JOB_K_SPACECRAFT_OTM_FORCE]
                                   ? JOB_K_SPACECRAFT_OTM_FORCE
                                   : JOB_K_SPACECRAFT_OTM_FORCE_ROWS,
                            GMSS_E_ARG, "spacecraft_otm_force and "
                            "spacecraft_otm_force_rows go together");
        if (!!L[JOB_K_SPACECRAFT_OTM_ACCEL] !=
            !!L[JOB_K_SPACECRAFT_OTM_ACCEL_ROWS])
            return key_fail(c, L[JOB_K_SPACECRAFT_OTM_ACCEL]
                                   ? JOB_K_SPACECRAFT_OTM_ACCEL
                                   : JOB_K_SPACECRAFT_OTM_ACCEL_ROWS,
                            GMSS_E_ARG, "spacecraft_otm_accel and "
                            "spacecraft_otm_accel_rows go together");
        if (!!L[JOB_K_SPACECRAFT_TABLE] == !!L[JOB_K_SPACECRAFT_DAMPING])
            return key_fail(c, L[JOB_K_SPACECRAFT_TABLE]
                                   ? JOB_K_SPACECRAFT_DAMPING
                                   : JOB_K_SPACECRAFT_TABLE,
                            L[JOB_K_SPACECRAFT_TABLE] ? GMSS_E_ARG
                                                      : GMSS_E_FORMAT,
                            "a Craig-Bampton spacecraft takes its damping "
                            "from exactly one of spacecraft_table (its zeta "
                            "column) and spacecraft_damping");
    }
    if (!cb &&
        require(c, JOB_K_SPACECRAFT_MODES, "the new spacecraft's modes"))
        return c->e->status;
    /* issue 17 item 3: the modal table is one route; without it the
       frequencies and generalized masses come from the modes file (LAMA),
       m_si from its MEFFMASS (MPFACS) or from spacecraft_k / _m, M_ii from
       spacecraft_rigid_mass, MEFFMASS RBMASSS, the OGPWG or K / M (the
       run says which, doc/job-file.md "Tables from NASTRAN output"), and
       the damping from spacecraft_damping */
    if (!cb && !!L[JOB_K_SPACECRAFT_TABLE] == !!L[JOB_K_SPACECRAFT_DAMPING])
        return key_fail(c, L[JOB_K_SPACECRAFT_TABLE]
                               ? JOB_K_SPACECRAFT_DAMPING
                               : JOB_K_SPACECRAFT_TABLE,
                        L[JOB_K_SPACECRAFT_TABLE] ? GMSS_E_ARG
                                                  : GMSS_E_FORMAT,
                        L[JOB_K_SPACECRAFT_TABLE]
                            ? "the spacecraft's damping comes from exactly "
                              "one of spacecraft_table (its zeta column) "
                              "and spacecraft_damping"
                            : "required key missing (the new spacecraft's "
                              "modal table, or spacecraft_damping with the "
                              "frequencies, generalized masses and MEFFMASS "
                              "of a NASTRAN modes file)");
    if (!!L[JOB_K_SPACECRAFT_K] != !!L[JOB_K_SPACECRAFT_M]) {
        job_key k = L[JOB_K_SPACECRAFT_K] ? JOB_K_SPACECRAFT_K
                                          : JOB_K_SPACECRAFT_M;
        return key_fail(c, k, GMSS_E_ARG, "spacecraft_k and spacecraft_m "
                        "go together");
    }
    static const job_key ltm_keys[] = {JOB_K_SPACECRAFT_LTM_SUBCASES,
                                       JOB_K_SPACECRAFT_LTM_ACCEL};
    for (size_t i = 0; i < 2; i++)
        if (L[ltm_keys[i]] && !L[JOB_K_SPACECRAFT_LTM])
            return key_fail(c, ltm_keys[i], GMSS_E_ARG, "applies only with "
                            "spacecraft_ltm (the static LTM file)");
    if (L[JOB_K_SPACECRAFT_LTM_SUBCASES] && j->n_interface_grids <= 1 &&
        j->n_ltm_subcases != j->n_interface)
        return key_fail(c, JOB_K_SPACECRAFT_LTM_SUBCASES, GMSS_E_ARG,
                        "%d subcases for %d interface components (give one "
                        "per component of interface_components, in "
                        "ascending component order T1 .. R3)", j->n_ltm_subcases, j->n_interface);
    if (!L[JOB_K_SPACECRAFT_LTM_SUBCASES]) {
        int n = 0;
        for (int q = 0; q < 6; q++)
            if (j->interface_components & (1u << q))
                j->ltm_subcases[n++] = q + 1;
    }
    if (L[JOB_K_COMPOSITE_TABLE] && L[JOB_K_COMPOSITE_DAMPING])
        return key_fail(c, JOB_K_COMPOSITE_DAMPING, GMSS_E_ARG, "contradicts "
                        "composite_table (line %d), whose zeta column gives "
                        "the composite damping", L[JOB_K_COMPOSITE_TABLE]);
    if (!L[JOB_K_COMPOSITE_TABLE] && !L[JOB_K_COMPOSITE_DAMPING])
        return key_fail(c, JOB_K_COMPOSITE_TABLE, GMSS_E_FORMAT, "required "
                        "key missing: the composite modal damping comes from "
                        "composite_table or composite_damping");
    if (j->n_events == 0) {
        c->lineno = 0;
        c->cur_sec = SEC_NONE;
        return ctx_fail(c, GMSS_E_FORMAT, NULL, "no [event NAME] section: a "
                        "job needs at least one event");
    }
    if (!L[JOB_K_BASENAME] && control_char(j->basename)) {
        c->lineno = 0;
        c->cur_sec = SEC_NONE;
        return ctx_fail(c, GMSS_E_FORMAT, NULL, "the default [outputs] "
                        "basename (the job file's name) contains a control "
                        "character: set basename");
    }
    for (size_t i = 0; i < j->n_events; i++)
        if (!j->events[i].qddot) {
            c->lineno = j->events[i].line;
            c->cur_sec = SEC_EVENT;
            c->cur_event = &j->events[i];
            return ctx_fail(c, GMSS_E_FORMAT, "qddot", "required key missing "
                            "(the composite modal accelerations)");
        }
    for (size_t i = 0; i < j->n_events; i++) { /* issue 15 */
        gm_job_event *x = &j->events[i];
        c->lineno = x->initial_state_line;
        c->cur_sec = SEC_EVENT;
        c->cur_event = x;
        if (x->initial_state == JOB_INIT_FIRST_SAMPLE && (!x->q || !x->qdot))
            return ctx_fail(c, GMSS_E_FORMAT, "initial_state", "first-sample "
                            "needs both q and qdot (their first samples are "
                            "the initial state)");
        if (x->initial_state == JOB_INIT_FILE && (x->q || x->qdot))
            return ctx_fail(c, GMSS_E_ARG, "initial_state", "a file is for "
                            "histories of qddot alone: with q and qdot given "
                            "the initial state is their first samples "
                            "(initial_state = first-sample or auto)");
        /* issue 17: a variable name needs its history */
        size_t base = NEVKEYS * i;
        if (x->q_var[0] && !x->q) {
            c->lineno = c->event_line[base + 5];
            return ctx_fail(c, GMSS_E_ARG, "q_var", "names a variable of the "
                            "q history, but the event gives no q");
        }
        if (x->qdot_var[0] && !x->qdot) {
            c->lineno = c->event_line[base + 6];
            return ctx_fail(c, GMSS_E_ARG, "qdot_var", "names a variable of "
                            "the qdot history, but the event gives no qdot");
        }
    }
    /* issue 17 (units): an LTM acceleration that is 1 g of another unit
       system than the declared one */
    if (j->units != JOB_UNITS_UNSTATED && L[JOB_K_SPACECRAFT_LTM_ACCEL])
        for (int u = JOB_UNITS_SI; u <= JOB_UNITS_LBF_IN_S; u++) {
            double g = job_units_g((job_units)u), a = fabs(j->ltm_accel);
            if (u != (int)j->units && fabs(a - g) <= 1e-3 * g)
                return key_fail(c, JOB_K_SPACECRAFT_LTM_ACCEL, GMSS_E_ARG,
                                "%.10g is 1 g in %s (%.10g), but [job] units "
                                "= %s, where 1 g is %.10g: the LTM run and "
                                "the declared units disagree",
                                j->ltm_accel, names_units[u], g,
                                names_units[j->units],
                                job_units_g(j->units));
        }
    if (L[JOB_K_COMPOSITE_KEEP_MODES] && L[JOB_K_COMPOSITE_KEEP_BELOW_HZ])
        return key_fail(c, JOB_K_COMPOSITE_KEEP_BELOW_HZ, GMSS_E_ARG,
                        "give composite_keep_modes (line %d) or "
                        "composite_keep_below_hz, not both",
                        L[JOB_K_COMPOSITE_KEEP_MODES]);

    if (job_check_multipoint(c))
        return c->e->status;
    if (check_options(c) != GMSS_OK)
        return c->e->status;

    /* outputs */
    if (c->ov && apply_overrides(c) != GMSS_OK)
        return c->e->status;
    if (!j->op2 && !j->punch && !j->hdf5 && !j->html) {
        job_key k = L[JOB_K_OP2] ? JOB_K_OP2 : L[JOB_K_PUNCH] ? JOB_K_PUNCH
                  : L[JOB_K_HDF5] ? JOB_K_HDF5 : JOB_K_HTML;
        return key_fail(c, k, GMSS_E_ARG, "every output (op2, punch, hdf5, "
                        "html) is off: nothing would be written");
    }
    if (!j->out_dir) {
        char *p = dup_str(j->base_dir);
        if (set_str(c, &j->out_dir, p) != GMSS_OK)
            return c->e->status;
        if (check_outdir(c, "dir", j->out_dir) != GMSS_OK) {
            gm_err_prefix(c->e, "(default) ");
            return c->e->status;
        }
    }
    /* what a gmss process killed in the folder left is finished first
       (io/outfile.h: an interrupted commit rolled forward or back), so the
       check below sees whole sets only */
    gm_log notes = {tidy_note, j};
    gm_out_tidy(j->out_dir, &notes);
    if (!j->force) {
        char path[PATH_MAX + 64];
        for (size_t i = 0; i < sizeof outputs / sizeof outputs[0]; i++) {
            int on = outputs[i].id == JOB_K_OP2 ? j->op2
                   : outputs[i].id == JOB_K_PUNCH ? j->punch
                   : outputs[i].id == JOB_K_HDF5 ? j->hdf5 : j->html;
            if (!on)
                continue;
            if (job_output_path(j, outputs[i].ext, path, sizeof path, c->e))
                return c->e->status;
            struct stat st;
            if (stat(path, &st) == 0)
                return key_fail(c, JOB_K_FORCE, GMSS_E_IO, "output %s exists; "
                                "set force = yes to replace it", path);
        }
    }
    return GMSS_OK;
}

/* ---- entry points ------------------------------------------------------------ */

/* The text after the last '/', without its extension. */
static char *stem_of(const char *name)
{
    const char *b = strrchr(name, '/');
    b = b ? b + 1 : name;
    const char *dot = strrchr(b, '.');
    size_t n = dot && dot != b ? (size_t)(dot - b) : strlen(b);
    if (n == 0) {
        b = "gmss";
        n = 4;
    }
    char *s = malloc(n + 1);
    if (s) {
        memcpy(s, b, n);
        s[n] = '\0';
    }
    return s;
}

static int parse_text(const char *text, size_t len, gm_job *job,
                      const gm_job_overrides *ov, int options_only,
                      gm_err *e)
{
    job_ctx c;
    memset(&c, 0, sizeof c);
    c.ov = ov;
    c.options_only = options_only;
    c.job = job;
    c.e = e;
    c.text = text;
    c.len = len;
    c.cur_sec = SEC_NONE;

    gm_numloc nl;
    if (gm_numloc_begin(&nl, e) != GMSS_OK)
        return e->status;
    int rc = ini_parse_stream(read_line, &c, on_key, &c);
    if (!ctx_failed(&c) && rc != 0) {
        if (rc == -2)
            ctx_fail(&c, GMSS_E_NOMEM, NULL, "out of memory (libinih)");
        else {
            /* a syntax error inih found: quote the line */
            c.lineno = rc > 0 ? rc : 0;
            c.cur_sec = SEC_NONE;
            const char *p = text;
            for (int k = 1; k < rc && p; k++) {
                p = memchr(p, '\n', len - (size_t)(p - text));
                if (p)
                    p++;
            }
            int n = 0;
            if (p)
                while (p + n < text + len && p[n] != '\n' && p[n] != '\r' &&
                       n < 80)
                    n++;
            ctx_fail(&c, GMSS_E_FORMAT, NULL, "syntax error: expected "
                     "'[section]' or 'key = value', got '%.*s'", n,
                     p ? p : "");
        }
    }
    if (!ctx_failed(&c))
        (void)(options_only == 1 ? GMSS_OK
               : options_only ? check_options(&c) : job_check(&c));
    gm_numloc_end(&nl);
    if (ctx_failed(&c))
        return e->status;

    if (!job->title) {
        const char *b = strrchr(job->source, '/');
        if (!(job->title = dup_str(b ? b + 1 : job->source)))
            return gm_err_set(e, GMSS_E_NOMEM, "out of memory");
    }
    return GMSS_OK;
}

/* Set up job: zero, defaults, source name and absolute base directory. */
static int job_begin(gm_job *job, const char *name, const char *dir,
                     gm_err *e)
{
    memset(job, 0, sizeof *job);
    job_defaults(job);
    job->source = dup_str(name);
    job->base_dir = realpath(dir, NULL);
    job->basename = job->source ? stem_of(job->source) : NULL;
    if (!job->source || !job->basename)
        return gm_err_set(e, GMSS_E_NOMEM, "out of memory");
    if (!job->base_dir)
        return gm_err_set(e, GMSS_E_IO, "%s: directory %s: %s", name, dir,
                          strerror(errno));
    job->events = calloc(JOB_MAX_EVENTS, sizeof *job->events);
    if (!job->events)
        return gm_err_set(e, GMSS_E_NOMEM, "out of memory");
    return GMSS_OK;
}

int job_parse_string(const char *text, const char *name, const char *base_dir,
                     gm_job *job, gm_err *e)
{
    if (!job)
        return gm_err_set(e, GMSS_E_ARG, "job_parse_string: NULL job");
    memset(job, 0, sizeof *job);
    if (!text || !name)
        return gm_err_set(e, GMSS_E_ARG, "job_parse_string: NULL %s",
                          text ? "name" : "text");
    gm_err local;
    gm_err_clear(&local);
    if (!e)
        e = &local;
    gm_err_clear(e);
    int rc = job_begin(job, name, base_dir ? base_dir : ".", e);
    if (rc == GMSS_OK)
        rc = parse_text(text, strlen(text), job, NULL, 0, e);
    if (rc != GMSS_OK)
        job_free(job);
    return rc;
}

int job_parse_options(const char *text, const char *name,
                      const char *base_dir, int checks, gm_job *job,
                      gm_err *e)
{
    if (!job)
        return gm_err_set(e, GMSS_E_ARG, "job_parse_options: NULL job");
    memset(job, 0, sizeof *job);
    if (!text || !name)
        return gm_err_set(e, GMSS_E_ARG, "job_parse_options: NULL %s",
                          text ? "name" : "text");
    gm_err local;
    gm_err_clear(&local);
    if (!e)
        e = &local;
    gm_err_clear(e);
    int rc = job_begin(job, name, base_dir ? base_dir : ".", e);
    if (rc == GMSS_OK)
        rc = parse_text(text, strlen(text), job, NULL,
                        checks == 2 ? 4 : checks ? 2 : 1, e);
    if (rc != GMSS_OK)
        job_free(job);
    return rc;
}

int job_load(const char *path, gm_job *job, gm_err *e)
{
    return job_load_overrides(path, NULL, job, e);
}

int job_load_overrides(const char *path, const gm_job_overrides *ov,
                       gm_job *job, gm_err *e)
{
    if (!job)
        return gm_err_set(e, GMSS_E_ARG, "job_load: NULL job");
    memset(job, 0, sizeof *job);
    if (!path)
        return gm_err_set(e, GMSS_E_ARG, "job_load: NULL path");
    gm_err local;
    gm_err_clear(&local);
    if (!e)
        e = &local;
    gm_err_clear(e);

    /* checked before any read can block (a FIFO job file) */
    struct stat st;
    int fd = gm_open_regular(path, &st, e);
    FILE *fp = fd >= 0 ? fdopen(fd, "rb") : NULL;
    if (!fp) {
        if (fd >= 0) {
            close(fd);
            return gm_err_set(e, GMSS_E_NOMEM, "%s: out of memory", path);
        }
        return GMSS_E_IO;
    }
    if (st.st_size > JOB_MAX_BYTES) {
        fclose(fp);
        return gm_err_set(e, GMSS_E_LIMIT, "%s: %lld bytes; a job file is at "
                          "most %d bytes", path, (long long)st.st_size,
                          JOB_MAX_BYTES);
    }
    size_t size = (size_t)st.st_size;
    char *text = malloc(size + 1);
    if (!text) {
        fclose(fp);
        return gm_err_set(e, GMSS_E_NOMEM, "%s: out of memory", path);
    }
    size_t got = fread(text, 1, size, fp);
    int rerr = ferror(fp);
    fclose(fp);
    if (rerr || got != size) {
        free(text);
        return gm_err_set(e, GMSS_E_IO, "%s: read error", path);
    }
    text[size] = '\0';

    char dir[PATH_MAX];
    const char *slash = strrchr(path, '/');
    if (!slash)
        snprintf(dir, sizeof dir, ".");
    else if (slash == path)
        snprintf(dir, sizeof dir, "/");
    else
        snprintf(dir, sizeof dir, "%.*s", (int)(slash - path), path);

    int rc = job_begin(job, path, dir, e);
    if (rc == GMSS_OK)
        rc = parse_text(text, size, job, ov, 0, e);
    free(text);
    if (rc != GMSS_OK)
        job_free(job);
    return rc;
}

void job_free(gm_job *job)
{
    if (!job)
        return;
    char **strs[] = {
        &job->source, &job->base_dir, &job->title, &job->composite_modes,
        &job->composite_table, &job->dummy_modes, &job->dummy_rigid_mass,
        &job->dummy_boundary_stiffness, &job->spacecraft_boundary_stiffness,
        &job->spacecraft_modes, &job->spacecraft_table,
        &job->spacecraft_rigid_mass, &job->spacecraft_k, &job->spacecraft_m,
        &job->spacecraft_ltm, &job->spacecraft_cb_k, &job->spacecraft_cb_m,
        &job->spacecraft_cb_bset, &job->spacecraft_otm_disp,
        &job->spacecraft_otm_disp_rows, &job->spacecraft_otm_force,
        &job->spacecraft_otm_force_rows, &job->spacecraft_otm_accel,
        &job->spacecraft_otm_accel_rows, &job->spacecraft_cb_geometry,
        &job->m0_path, &job->lv_damping_table, &job->weights_table,
        &job->spacecraft_damping_table,
        &job->weights_sc_table,
        &job->out_dir, &job->basename, &job->tidy_notes,
    };
    for (size_t i = 0; i < sizeof strs / sizeof strs[0]; i++)
        free(*strs[i]);
    if (job->events)
        for (size_t i = 0; i < job->n_events; i++) {
            free(job->events[i].qddot);
            free(job->events[i].q);
            free(job->events[i].qdot);
            free(job->events[i].initial_state_path);
        }
    free(job->events);
    memset(job, 0, sizeof *job);
}

int job_output_path(const gm_job *job, const char *ext, char *buf, size_t cap,
                    gm_err *e)
{
    if (!job || !ext || !buf || !job->out_dir || !job->basename)
        return gm_err_set(e, GMSS_E_ARG, "job_output_path: NULL argument");
    size_t nd = strlen(job->out_dir);
    int slash = nd > 0 && job->out_dir[nd - 1] == '/';
    int n = snprintf(buf, cap, "%s%s%s.%s", job->out_dir, slash ? "" : "/",
                     job->basename, ext);
    if (n < 0 || (size_t)n >= cap)
        return gm_err_set(e, GMSS_E_LIMIT, "%s: output path for .%s longer "
                          "than %zu characters", job->source, ext, cap);
    return GMSS_OK;
}

/* ---- names ------------------------------------------------------------------ */

const char *job_m0_name(job_m0 v)
{
    return v == JOB_M0_ZERO         ? "zero"
           : v == JOB_M0_DUMMY      ? "dummy"
           : v == JOB_M0_SPACECRAFT ? "spacecraft"
                                    : "file";
}

const char *job_route_name(job_route v)
{
    return (unsigned)v < 4 ? names_route[v] : "?";
}

const char *job_v0_name(job_v0 v)
{
    return (unsigned)v < 3 ? names_v0[v] : "?";
}

const char *job_tuning_name(job_tuning v)
{
    return (unsigned)v < 3 ? names_tuning[v] : "?";
}

/* ---- effective settings ---------------------------------------------------- */

typedef struct outbuf {
    char *buf;
    size_t cap, len;
} outbuf;

static void out_printf(outbuf *o, const char *fmt, ...)
#if defined(__GNUC__)
    __attribute__((format(printf, 2, 3)))
#endif
    ;
static void out_printf(outbuf *o, const char *fmt, ...)
{
    va_list ap;
    va_start(ap, fmt);
    char *dst = o->len < o->cap ? o->buf + o->len : NULL;
    size_t room = o->len < o->cap ? o->cap - o->len : 0;
    int n = vsnprintf(dst, room, fmt, ap);
    va_end(ap);
    if (n > 0)
        o->len += (size_t)n;
}

/* Shortest "%.*g" that reads back as the same double. */
static void fmt_real(char *buf, size_t cap, double v)
{
    for (int p = 6; p <= 17; p++) {
        snprintf(buf, cap, "%.*g", p, v);
        if (strtod(buf, NULL) == v)
            return;
    }
}

static void fmt_set(char *buf, size_t cap, unsigned set,
                    const char *const *names)
{
    size_t used = 0;
    buf[0] = '\0';
    for (int i = 0; names[i]; i++)
        if (set & (1u << i)) {
            int k = snprintf(buf + used, cap - used, "%s%s", used ? "," : "",
                             names[i]);
            if (k > 0 && (size_t)k < cap - used)
                used += (size_t)k;
        }
}

/* Value text of key k; returns NULL when the key holds no value (an
 * optional input not given). */
static const char *value_text(const gm_job *j, job_key k, char *b, size_t cap)
{
    switch (k) {
    case JOB_K_TITLE: return j->title;
    case JOB_K_UNITS:
        return j->units == JOB_UNITS_UNSTATED ? NULL : names_units[j->units];
    case JOB_K_COMPOSITE_MODES: return j->composite_modes;
    case JOB_K_COMPOSITE_SUBCASE: snprintf(b, cap, "%d", j->composite_subcase); return b;
    case JOB_K_COMPOSITE_TABLE: return j->composite_table;
    case JOB_K_COMPOSITE_DAMPING:
        if (j->composite_damping < 0)
            return NULL;
        fmt_real(b, cap, j->composite_damping);
        return b;
    case JOB_K_INTERFACE_RESULTANT_GRID:
        if (j->n_interface_grids <= 1)
            return NULL;
        snprintf(b, cap, "%d", j->interface_resultant_grid);
        return b;
    case JOB_K_INTERFACE_GRID:
        if (j->n_interface_grids > 0)
            return NULL; /* given as interface_grids */
        snprintf(b, cap, "%d", j->interface_grid);
        return b;
    case JOB_K_INTERFACE_GRIDS: {
        if (j->n_interface_grids == 0)
            return NULL;
        size_t n = 0;
        b[0] = '\0';
        for (int g = 0; g < j->n_interface_grids && n + 16 < cap; g++) {
            int w = snprintf(b + n, cap - n, "%s%d:", g ? ", " : "",
                             j->interface_grid_ids[g]);
            if (w < 0 || (size_t)w >= cap - n)
                break;
            n += (size_t)w;
            for (int q = 0; q < 6 && n + 1 < cap; q++)
                if (j->interface_grid_comps[g] & (1u << q))
                    b[n++] = (char)('1' + q);
            b[n] = '\0';
        }
        return b;
    }
    case JOB_K_INTERFACE_COMPONENTS: {
        size_t n = 0;
        for (int i = 0; i < 6 && n + 1 < cap; i++)
            if (j->interface_components & (1u << i))
                b[n++] = (char)('1' + i);
        b[n] = '\0';
        return b;
    }
    case JOB_K_DUMMY_MODES: return j->dummy_modes;
    case JOB_K_DUMMY_RIGID_MASS: return j->dummy_rigid_mass;
    case JOB_K_DUMMY_BOUNDARY_STIFFNESS: return j->dummy_boundary_stiffness;
    case JOB_K_SPACECRAFT_BOUNDARY_STIFFNESS: return j->spacecraft_boundary_stiffness;
    case JOB_K_DUMMY_DAMPING:
        if (j->dummy_damping < 0)
            return NULL;
        fmt_real(b, cap, j->dummy_damping);
        return b;
    case JOB_K_SPACECRAFT_MODES: return j->spacecraft_modes;
    case JOB_K_SPACECRAFT_SUBCASE: snprintf(b, cap, "%d", j->spacecraft_subcase); return b;
    case JOB_K_SPACECRAFT_TABLE: return j->spacecraft_table;
    case JOB_K_SPACECRAFT_RIGID_MASS: return j->spacecraft_rigid_mass;
    case JOB_K_SPACECRAFT_K: return j->spacecraft_k;
    case JOB_K_SPACECRAFT_M: return j->spacecraft_m;
    case JOB_K_SPACECRAFT_LTM: return j->spacecraft_ltm;
    case JOB_K_SPACECRAFT_LTM_SUBCASES: {
        size_t n = 0;
        b[0] = '\0';
        for (int a = 0; a < j->n_interface && a < JOB_MAX_INTERFACE_GRIDS && n < cap; a++) {
            int w = snprintf(b + n, cap - n, "%s%d", a ? "," : "",
                             j->ltm_subcases[a]);
            if (w > 0)
                n += (size_t)w;
        }
        return b;
    }
    case JOB_K_SPACECRAFT_LTM_ACCEL: fmt_real(b, cap, j->ltm_accel); return b;
    case JOB_K_SPACECRAFT_CB_K: return j->spacecraft_cb_k;
    case JOB_K_SPACECRAFT_CB_M: return j->spacecraft_cb_m;
    case JOB_K_SPACECRAFT_CB_BSET: return j->spacecraft_cb_bset;
    case JOB_K_SPACECRAFT_OTM_DISP: return j->spacecraft_otm_disp;
    case JOB_K_SPACECRAFT_OTM_DISP_ROWS: return j->spacecraft_otm_disp_rows;
    case JOB_K_SPACECRAFT_OTM_FORCE: return j->spacecraft_otm_force;
    case JOB_K_SPACECRAFT_OTM_FORCE_ROWS: return j->spacecraft_otm_force_rows;
    case JOB_K_SPACECRAFT_OTM_ACCEL: return j->spacecraft_otm_accel;
    case JOB_K_SPACECRAFT_OTM_ACCEL_ROWS: return j->spacecraft_otm_accel_rows;
    case JOB_K_SPACECRAFT_CB_GEOMETRY: return j->spacecraft_cb_geometry;
    case JOB_K_SPACECRAFT_DAMPING:
        if (j->spacecraft_damping_table)
            return j->spacecraft_damping_table;
        if (j->spacecraft_damping < 0)
            return NULL;
        fmt_real(b, cap, j->spacecraft_damping);
        return b;
    case JOB_K_M0: return j->m0 == JOB_M0_FILE ? j->m0_path : job_m0_name(j->m0);
    case JOB_K_RECOVERED_DAMPING: return names_rdamp[j->recovered_damping];
    case JOB_K_LV_DAMPING:
        if (j->lv_damping_table)
            return j->lv_damping_table;
        if (j->lv_damping < 0)
            return NULL;
        fmt_real(b, cap, j->lv_damping);
        return b;
    case JOB_K_ROUTE: return job_route_name(j->route);
    case JOB_K_RIGID_THRESHOLD_HZ: fmt_real(b, cap, j->rigid_threshold_hz); return b;
    case JOB_K_SRS_DAMPING:
        if (j->srs_damping_spacecraft)
            return "spacecraft";
        fmt_real(b, cap, j->srs_damping);
        return b;
    case JOB_K_SRS_POINTS: snprintf(b, cap, "%d", j->srs_points); return b;
    case JOB_K_SRS_PAD_PERIODS: fmt_real(b, cap, j->srs_pad_periods); return b;
    case JOB_K_FORM: fmt_set(b, cap, j->forms, names_form); return b;
    case JOB_K_V0: return job_v0_name(j->v0);
    case JOB_K_TUNING: return job_tuning_name(j->tuning);
    case JOB_K_ALPHA_MIN: fmt_real(b, cap, j->alpha_min); return b;
    case JOB_K_ALPHA_MAX: fmt_real(b, cap, j->alpha_max); return b;
    case JOB_K_ALPHA_STEP: fmt_real(b, cap, j->alpha_step); return b;
    case JOB_K_LOCAL_TOLERANCE: fmt_real(b, cap, j->local_tolerance); return b;
    case JOB_K_COMBINE_LV: fmt_set(b, cap, j->combine_lv, names_clv); return b;
    case JOB_K_COMBINE_SC: fmt_set(b, cap, j->combine_sc, names_csc); return b;
    case JOB_K_WEIGHTS:
        if (j->weights_table)
            return j->weights_table;
        if (j->weight < 0)
            return NULL;
        fmt_real(b, cap, j->weight);
        return b;
    case JOB_K_WEIGHTS_SC:
        if (j->weights_sc_table)
            return j->weights_sc_table;
        if (j->weight_sc < 0)
            return NULL;
        fmt_real(b, cap, j->weight_sc);
        return b;
    case JOB_K_TRUNCATION: return j->truncation ? "on" : "off";
    case JOB_K_INTERFACE_ACC: return names_iface_acc[j->interface_acc];
    case JOB_K_BASE_FLOOR: return j->base_floor ? "on" : "off";
    case JOB_K_MASSIVE_FLOOR: return j->massive_floor ? "on" : "off";
    case JOB_K_RESPONSE_FLOOR: return j->response_floor ? "on" : "off";
    case JOB_K_GPWG_CHECK: return names_gpwg[j->gpwg_check];
    case JOB_K_SPACECRAFT_CB_KEEP_MODES:
        if (!j->spacecraft_cb_keep_modes)
            return NULL;
        snprintf(b, cap, "%d", j->spacecraft_cb_keep_modes);
        return b;
    case JOB_K_COMPOSITE_KEEP_MODES:
        if (!j->composite_keep_modes)
            return NULL;
        snprintf(b, cap, "%d", j->composite_keep_modes);
        return b;
    case JOB_K_COMPOSITE_KEEP_BELOW_HZ:
        if (!(j->composite_keep_below_hz > 0))
            return NULL;
        fmt_real(b, cap, j->composite_keep_below_hz);
        return b;
    case JOB_K_HISTORY_RESAMPLE: return names_resample[j->history_resample];
    case JOB_K_WTMASS: fmt_real(b, cap, j->wtmass); return b;
    case JOB_K_THREADS: snprintf(b, cap, "%d", j->threads); return b;
    case JOB_K_DIR: return j->out_dir;
    case JOB_K_BASENAME: return j->basename;
    case JOB_K_OP2: return j->op2 ? "yes" : "no";
    case JOB_K_PUNCH: return j->punch ? "yes" : "no";
    case JOB_K_HDF5: return j->hdf5 ? "yes" : "no";
    case JOB_K_HTML: return j->html ? "yes" : "no";
    case JOB_K_FORCE: return j->force ? "yes" : "no";
    case JOB_K_ELEMENT_FORCES: return names_elem_forces[j->element_forces];
    case JOB_K_COUNT: break;
    }
    return NULL;
}

/* Why key k does not apply to these settings, or NULL when it does. */
static const char *unused_reason(const gm_job *j, job_key k, char *b,
                                 size_t cap)
{
    switch (k) {
    case JOB_K_ALPHA_MIN: case JOB_K_ALPHA_MAX: case JOB_K_ALPHA_STEP:
        if (j->tuning == JOB_TUNING_GLOBAL)
            return NULL;
        snprintf(b, cap, "not used: tuning = %s", job_tuning_name(j->tuning));
        return b;
    case JOB_K_LOCAL_TOLERANCE:
        if (j->tuning == JOB_TUNING_LOCAL)
            return NULL;
        snprintf(b, cap, "not used: tuning = %s", job_tuning_name(j->tuning));
        return b;
    case JOB_K_LV_DAMPING:
        return j->recovered_damping == JOB_RDAMP_ENERGY
                   ? "not used: recovered_damping = energy" : NULL;
    case JOB_K_COMPOSITE_DAMPING:
        return j->composite_table ? "not used: composite_table gives zeta"
                                  : NULL;
    case JOB_K_WEIGHTS:
        return ((j->combine_lv | j->combine_sc) & JOB_COMBINE_WEIGHTED)
                   ? NULL : "not used: no 'weighted' combination";
    case JOB_K_WEIGHTS_SC:
        return (j->combine_sc & JOB_COMBINE_WEIGHTED)
                   ? NULL : "not used: combine_sc is not 'weighted'";
    case JOB_K_INTERFACE_ACC:
        return j->truncation ? NULL : "not used: truncation = off";
    case JOB_K_SPACECRAFT_LTM_SUBCASES: case JOB_K_SPACECRAFT_LTM_ACCEL:
        return j->spacecraft_ltm ? NULL : "not used: no spacecraft_ltm";
    default:
        return NULL;
    }
}

static const char *sec_title(sec_id s)
{
    return sec_names[s];
}

size_t job_print_effective(const gm_job *job, char *buf, size_t cap)
{
    outbuf o = {buf, cap, 0};
    if (buf && cap)
        buf[0] = '\0';
    if (!job)
        return 0;
    gm_numloc nl;
    gm_err e;
    int have_loc = gm_numloc_begin(&nl, &e) == GMSS_OK;

    out_printf(&o, "; gmss job, effective settings (from %s)\n",
               job->source ? job->source : "?");
    sec_id cur = SEC_NONE;
    char vb[PATH_MAX], rb[128];
    for (size_t i = 0; i < NKEYS; i++) {
        const keydef *k = &keys[i];
        if (k->sec != cur) {
            if (cur == SEC_INPUTS) {
                for (size_t ev = 0; ev < job->n_events; ev++) {
                    const gm_job_event *x = &job->events[ev];
                    out_printf(&o, "\n[event %s]\n", x->name);
                    out_printf(&o, "qddot = %s\n", x->qddot ? x->qddot : "?");
                    if (x->q)
                        out_printf(&o, "q = %s\n", x->q);
                    else
                        out_printf(&o, "; q = (none) (default)\n");
                    if (x->qdot)
                        out_printf(&o, "qdot = %s\n", x->qdot);
                    else
                        out_printf(&o, "; qdot = (none) (default)\n");
                    if (x->initial_state == JOB_INIT_FILE)
                        out_printf(&o, "initial_state = %s\n",
                                   x->initial_state_path);
                    else
                        out_printf(&o, "initial_state = %s%s\n",
                                   job_initial_state_name(x->initial_state),
                                   x->initial_state_line ? ""
                                                         : " ; (default)");
                    /* issue 17 */
                    const char *vn[4] = {"qddot_var", "q_var", "qdot_var",
                                         "time_var"};
                    const char *vv[4] = {x->qddot_var, x->q_var, x->qdot_var,
                                         x->time_var};
                    for (int a = 0; a < 4; a++)
                        if (vv[a][0])
                            out_printf(&o, "%s = %s\n", vn[a], vv[a]);
                        else
                            out_printf(&o, "; %s = (none) (default)\n",
                                       vn[a]);
                    if (x->sample_rate > 0) {
                        char rb2[64];
                        fmt_real(rb2, sizeof rb2, x->sample_rate);
                        out_printf(&o, "sample_rate = %s\n", rb2);
                    } else
                        out_printf(&o, "; sample_rate = (none) (default: "
                                   "the file's time)\n");
                }
            }
            cur = k->sec;
            out_printf(&o, "\n[%s]\n", sec_title(cur));
        }
        const char *v = value_text(job, k->id, vb, sizeof vb);
        const char *why = unused_reason(job, k->id, rb, sizeof rb);
        int dflt = job->line[k->id] == 0;
        if (!v)
            out_printf(&o, "; %s = (none)%s\n", k->name,
                       dflt ? " (default)" : "");
        else if (why)
            out_printf(&o, "; %s = %s (%s%s)\n", k->name, v,
                       dflt ? "default; " : "", why);
        else
            out_printf(&o, "%s = %s%s\n", k->name, v,
                       dflt ? " ; (default)" : "");
    }
    if (have_loc)
        gm_numloc_end(&nl);
    return o.len;
}

double job_units_g(job_units u)
{
    /* 9.80665 m/s^2 exactly; 386.0886 in/s^2 = 9.80665 / 0.0254 */
    switch (u) {
    case JOB_UNITS_SI: return 9.80665;
    case JOB_UNITS_KG_MM_S: return 9806.65;
    case JOB_UNITS_LBF_IN_S: return 9.80665 / 0.0254;
    default: return 0;
    }
}

const char *job_units_name(job_units u)
{
    if (u < JOB_UNITS_SI || u > JOB_UNITS_LBF_IN_S)
        return "model units, not stated";
    return names_units[u];
}

const char *job_unit(job_units u, job_dim d)
{
    /* rows: SI, kg-mm-s, lbf-in-s; columns: job_dim.  kg-mm-s: the force
     * unit is kg mm / s^2 = 1e-3 N, the stress unit mN / mm^2 = kPa;
     * lbf-in-s: the mass unit is lbf s^2 / in */
    static const char *const tab[3][8] = {
        {"m", "m/s", "m/s^2", "N", "N m", "Pa", "kg", "kg m^2"},
        {"mm", "mm/s", "mm/s^2", "mN", "mN mm", "kPa", "kg", "kg mm^2"},
        {"in", "in/s", "in/s^2", "lbf", "lbf in", "psi", "lbf s^2/in",
         "lbf s^2 in"}};
    if (u < JOB_UNITS_SI || u > JOB_UNITS_LBF_IN_S || (int)d < 0 ||
        (int)d >= 8)
        return NULL;
    return tab[u][d];
}

const char *job_initial_state_name(job_initial_state v)
{
    switch (v) {
    case JOB_INIT_AUTO: return "auto";
    case JOB_INIT_REST: return "rest";
    case JOB_INIT_FIRST_SAMPLE: return "first-sample";
    case JOB_INIT_FILE: return "file";
    }
    return "?";
}
