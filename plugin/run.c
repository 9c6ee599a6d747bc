/* run.c — see run.h.  Reads the LV side's deliveries (composite modes,
 * dummy tables, event histories) and the new spacecraft's modes, runs the
 * Appendix C recovery, the modal acceleration recovery and the bounds, and
 * writes the result sets and the report. */
#include "run.h"

#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <strings.h>
#include <errno.h>
#include <dirent.h>
#include <fcntl.h>
#include <signal.h>
#include <sys/stat.h>
#include <time.h>
#include <unistd.h>

#include <hdf5.h>

#include "bound.h"
#include "cgw.h"
#include "csv.h"
#include "csv_write.h"
#include "detect.h"
#include "h5msc_write.h"
#include "history.h"
#include "modeset.h"
#include "op2_write.h"
#include "outfile.h"
#include "punch_write.h"
#include "recover.h"
#include "report.h"
#include "resample.h"
#include "scmodal.h"
#include "srs.h"
#include "transient.h"
#include "v0fit.h"

#define TWO_PI 6.283185307179586476925
#define RUN_STR_(x) #x
#define RUN_STR(x) RUN_STR_(x)
#define GMSS_VERSION_STRING_RUN                                               \
    "gmss " RUN_STR(GMSS_VERSION_MAJOR) "." RUN_STR(GMSS_VERSION_MINOR) "."   \
        RUN_STR(GMSS_VERSION_PATCH)
/* Modes below this frequency are rigid-body modes (method §4: an absolute
 * threshold, never one relative to the largest eigenvalue). */
#define RUN_RIGID_HZ 0.01


/* ---- a growing JSON text ------------------------------------------------- */

typedef struct jbuf {
    char *s;
    size_t n, cap;
    int fail;
} jbuf;

static void jb_printf(jbuf *b, const char *fmt, ...)
{
    if (b->fail)
        return;
    for (;;) {
        va_list ap;
        va_start(ap, fmt);
        size_t room = b->cap - b->n;
        int k = b->cap ? vsnprintf(b->s + b->n, room, fmt, ap) : -2;
        va_end(ap);
        if (k >= 0 && (size_t)k < room) {
            b->n += (size_t)k;
            return;
        }
        size_t need = b->cap * 2 + (k > 0 ? (size_t)k : 0) + 256;
        char *p = realloc(b->s, need);
        if (!p) {
            b->fail = 1;
            return;
        }
        b->s = p;
        b->cap = need;
        if (b->n == 0)
            b->s[0] = '\0';
    }
}

/* A JSON string value alone (no key, no comma): quotes, backslashes and
 * control characters escaped. */
static void jb_strval(jbuf *b, const char *v)
{
    jb_printf(b, "\"");
    for (const char *p = v; *p; p++) {
        if (*p == '"' || *p == '\\')
            jb_printf(b, "\\%c", *p);
        else if ((unsigned char)*p < 0x20)
            jb_printf(b, "\\u%04x", (unsigned char)*p);
        else
            jb_printf(b, "%c", *p);
    }
    jb_printf(b, "\"");
}

/* "key":"value", with the value escaped as jb_strval does. */
static void jb_str(jbuf *b, const char *key, const char *v)
{
    jb_printf(b, "\"%s\":", key);
    jb_strval(b, v);
    jb_printf(b, ",");
}

/* The outputs of a run (issues #5, #21) are a gm_outset (io/outfile.h):
 * written into a private directory in the output folder and published
 * together by outs_commit, all or nothing even under SIGKILL. */

/* ---- reading helpers ------------------------------------------------------- */

typedef struct run_state {
    const gm_job *c;
    const gm_run_refs *refs;
    int threads;
    int verify;
    const gm_job_event *ev;
    const gm_log *log;
    gm_run_progress_fn progress;
    void *progress_user;
    jbuf js;

    /* interface: ni components (interface_components), icomp[a] = 0-based
       component (T1..R3) of interface DOF a.  Everything read is kept in
       6-component storage; the *_i copies hold the chosen components only
       (ni rows / columns) for the core calls (pack_interface) */
    int ni;
    int icomp[6];
    double *phi_ic_i, *m_di_i, *m_si_i, *Psi_i, *phi_R_i;
    double M_iid_i[36], M0_i[36], M_ii_i[36];
    /* composite */
    int C;
    /* issue 17: C_file modes in the composite file, keep_c[k] the file
       index of kept mode k (composite_keep_*; NULL: all kept) */
    int C_file;
    int32_t *keep_c;
    double *phi_ic; /* 6 x C */
    double *omega_c, *xi_c;
    /* dummy */
    int Sd;
    double *omega_d, *xi_d, *m_di; /* m_di Sd x 6 */
    double M_iid[36];
    double M0[36];
    /* event */
    int nt;
    double dt;
    double *qdd_c, *qd_c, *q_c; /* C x nt */
    /* initial state of the event (issue 15): GM_START_REST or
       GM_START_STATIC, the check behind it, and a line per event for the
       report */
    int start;
    gm_start_check start_chk;
    char start_text[2048];
    size_t start_len;
    /* products */
    gm_recovery rec;
    double *F_c, *Qdd; /* C x nt, L x nt */
    /* new spacecraft */
    gm_file scf;
    gm_modeset *scm;   /* into scf */
    int S;
    double *omega_s, *xi_s, *m_si; /* m_si S x 6 */
    double M_ii[36];
    int have_tab_mpf, have_tab_mass; /* the tables' m_si / M_ii were read */
    int iface_cd_comp;     /* output system of the interface grid in the
                              composite modes file (-1 unknown) */
    /* truncation data (method §8): the rigid-body motion of every point of
       scm for unit motions of the six interface components,
       [point][k = T1..R3][i = T1..R3] row-major; NULL = none */
    double *phi_R_pt;
    const char *phi_R_src;  /* "K/M", "geometry" or NULL */
    /* LTM_static per element-result block of scm ([inputs] spacecraft_ltm,
       method §1.4): (nitem*ncomp) x ni column-major, NULL = none */
    double **ltm_i;
    int ltm_nalloc, ltm_nblk, ltm_nmiss;
    /* bounds over all events */
    gm_results res;
    gm_bound_diag diag;   /* of the last event */
    int ndiag_cases;
    gm_bound_case cases[GM_BOUND_MAX_CASES];
    int ncase;
    double *ref_qs;        /* [S] reference peaks, NULL none */
    /* verification: conservatism summaries (event x case x kind) */
    struct vsum *vs;
    int nvs;
    /* [bounds] weights = FILE: W(f_l / f_s) over LV modes */
    int nwr;
    double *wr_ratio, *wr_W;
    /* [bounds] weights_sc = FILE: W_s(f_s) over spacecraft modes [R-40] */
    int nws;
    double *ws_f, *ws_W;
    /* warnings for the report */
    char **warn;
    int nwarn;
    const gm_log *host_log;
    /* outputs written so far, in the set's private directory */
    gm_outset outs;
    int have_outs;
    /* progress within the current stage: its name and the range of the
       whole run's fraction it spans (stage_span) */
    const char *span_name;
    double span_lo, span_hi;
    char span_text[64];
} run_state;

/* rcond of M~ below which a run warns about the recovered eigenvalues'
 * accuracy (1e-15 / rcond > 1e-7). */
#define RUN_RCOND_WARN 1e-8
/* Orthogonality residuals of the recovered modes (method §10: max
 * |V'M~V - I| and the relative off-diagonal of V'K~V) above which a run
 * warns: the bounds treat the LV modes as uncoupled, and a residual of
 * 1e-6 is already 1e5 times what the sample and the stick models give
 * (5.6e-13 and 3.6e-14 on the sample). */
#define RUN_ORTHO_WARN 1e-6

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
static int span_progress(run_state *st, const char *what, double g, gm_err *e)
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
static int bound_progress_bridge(void *user, const char *what, double f)
{
    gm_err ignored;
    gm_err_clear(&ignored);
    return span_progress(user, what, f, &ignored) != GMSS_OK;
}

/* Complex eigenvectors (the reader kept their real parts) are not the
 * normal modes the method needs: GMSS_E_FORMAT naming what and path. */
static int need_real_modes(const gm_modeset *m, const char *what,
                           const char *path, gm_err *e)
{
    if (!m->complex_part)
        return GMSS_OK;
    return gm_err_set(e, GMSS_E_FORMAT, "%s: %s subcase %d holds complex "
                      "eigenvectors (only their real parts were read); the "
                      "method needs real normal modes (SOL 103)", what, path,
                      (int)m->subcase);
}

/* Read a CSV table (one gm_table) from path. */
static int read_table(const char *path, const char *what, gm_file *f,
                      gm_err *e)
{
    gm_read_opts o;
    gm_read_opts_default(&o);
    int s = gm_csv_read(path, &o, f, e);
    if (s)
        return gm_err_prefix(e, "%s: ", what);
    if (f->nseries != 1 || f->series[0].nrow < 1) {
        gm_file_free(f);
        return gm_err_set(e, GMSS_E_FORMAT, "%s: %s holds no table rows",
                          what, path);
    }
    return GMSS_OK;
}

static int col_index(const gm_table *t, const char *name)
{
    for (int32_t j = 0; j < t->ncol; j++)
        if (strcasecmp(t->colname[j], name) == 0)
            return j;
    return -1;
}

static int need_col(const gm_table *t, const char *path, const char *name,
                    int *out, gm_err *e)
{
    *out = col_index(t, name);
    if (*out < 0)
        return gm_err_set(e, GMSS_E_FORMAT,
                          "%s: no column '%s' (columns: %s%s%s ...)", path,
                          name, t->ncol > 0 ? t->colname[0] : "",
                          t->ncol > 1 ? ", " : "",
                          t->ncol > 1 ? t->colname[1] : "");
    return GMSS_OK;
}

static const char *const comp_names[6] = {"T1", "T2", "T3", "R1", "R2", "R3"};

/* A 6 x 6 rigid-mass table (rows and the last 6 columns T1..R3) into M
 * (column-major). */
static int read_rigid_mass(const char *path, const char *what, double M[36],
                           gm_err *e)
{
    gm_file tf;
    int s = read_table(path, what, &tf, e);
    if (s)
        return s;
    const gm_table *t = &tf.series[0];
    if (t->nrow != 6 || t->ncol < 6)
        s = gm_err_set(e, GMSS_E_FORMAT,
                       "%s: the rigid mass must be 6 rows x 6 columns "
                       "(T1..R3), found %d x %d",
                       path, t->nrow, t->ncol);
    for (int r = 0; !s && r < 6; r++)
        for (int q = 0; q < 6; q++)
            M[r + 6 * q] =
                t->data[(size_t)r * t->ncol + (size_t)(t->ncol - 6 + q)];
    gm_file_free(&tf);
    return s;
}

/* The participation-factor columns m_T1 .. m_R3 of a modal table. */
static int need_mpf_cols(const gm_table *t, const char *path, int jm[6],
                         gm_err *e)
{
    int s = GMSS_OK;
    for (int i = 0; i < 6 && !s; i++) {
        char nm[8];
        snprintf(nm, sizeof nm, "m_%s", comp_names[i]);
        s = need_col(t, path, nm, &jm[i], e);
    }
    return s;
}

/* A two-column curve (x strictly increasing, both finite) from the CSV at
 * path, columns xname and yname: *x, *y malloc'd [*n].  x_min: smallest x
 * allowed. */
static int read_curve(const char *path, const char *what, const char *xname,
                      const char *yname, double x_min, int *n, double **x,
                      double **y, gm_err *e)
{
    gm_file tf;
    *x = *y = NULL;
    *n = 0;
    int s = read_table(path, what, &tf, e);
    if (s)
        return s;
    const gm_table *t = &tf.series[0];
    int jx, jy;
    if ((s = need_col(t, path, xname, &jx, e)) ||
        (s = need_col(t, path, yname, &jy, e))) {
        gm_file_free(&tf);
        return gm_err_prefix(e, "%s: ", what);
    }
    double *a = gm_calloc_array((size_t)t->nrow, sizeof *a);
    double *b = gm_calloc_array((size_t)t->nrow, sizeof *b);
    if (!a || !b)
        s = gm_err_set(e, GMSS_E_NOMEM, "out of memory");
    for (int32_t r = 0; !s && r < t->nrow; r++) {
        a[r] = t->data[(size_t)r * t->ncol + jx];
        b[r] = t->data[(size_t)r * t->ncol + jy];
        if (!isfinite(a[r]) || !isfinite(b[r]) || a[r] < x_min ||
            (r && !(a[r] > a[r - 1])))
            s = gm_err_set(e, GMSS_E_FORMAT,
                           "%s: %s: row %d: %s = %.9g, %s = %.9g (%s must be "
                           ">= %g and strictly increasing, both finite)",
                           what, path, r + 1, xname, a[r], yname, b[r],
                           xname, x_min);
    }
    if (!s) {
        *n = t->nrow;
        *x = a;
        *y = b;
    } else {
        free(a);
        free(b);
    }
    gm_file_free(&tf);
    return s;
}

/* ---- inputs ------------------------------------------------------------------ */

static int keep_composite(run_state *st, gm_err *e); /* issue 17 */

static int load_composite(run_state *st, gm_err *e)
{
    const gm_job *c = st->c;
    gm_read_opts o;
    gm_read_opts_default(&o);
    o.want_elements = 0;
    o.want_matrices = 0;
    o.subcase = c->composite_subcase;
    o.log = *st->log;
    o.threads = st->threads;
    gm_file f, tf;
    gm_file_init(&tf);
    double *gmass = NULL, *lam = NULL;
    int s = gm_read_any(c->composite_modes, &o, &f, e);
    if (s)
        return gm_err_prefix(e, "composite modes: ");
    const gm_modeset *m = c->composite_subcase
                              ? gm_file_find_set(&f, c->composite_subcase)
                              : (f.nset ? &f.set[0] : NULL);
    if (!m || m->nmode < 1 || !gm_modeset_has_shapes(m)) {
        s = gm_err_set(e, GMSS_E_FORMAT,
                       "composite modes: %s holds no mode shapes%s",
                       c->composite_modes,
                       c->composite_subcase ? " in that subcase" : "");
        goto done;
    }
    if ((s = need_real_modes(m, "composite modes", c->composite_modes, e)))
        goto done;
    int p = gm_modeset_point_index(m, c->interface_grid);
    if (p < 0) {
        s = gm_err_set(e, GMSS_E_FORMAT,
                       "composite modes: %s has no shape at the interface "
                       "grid %d",
                       c->composite_modes, c->interface_grid);
        goto done;
    }
    int C = m->nmode;
    st->C = C;
    st->iface_cd_comp = m->point[p].cd;
    st->phi_ic = gm_calloc_array((size_t)6 * C, sizeof(double));
    st->omega_c = gm_calloc_array((size_t)C, sizeof(double));
    st->xi_c = gm_calloc_array((size_t)C, sizeof(double));
    gmass = gm_calloc_array((size_t)C, sizeof(double));
    lam = gm_calloc_array((size_t)C, sizeof(double));
    if (!st->phi_ic || !st->omega_c || !st->xi_c || !gmass || !lam) {
        s = gm_err_set(e, GMSS_E_NOMEM, "out of memory");
        goto done;
    }
    for (int k = 0; k < C; k++) {
        gmass[k] = m->mode[k].genmass;
        lam[k] = m->mode[k].eigenvalue;
        st->xi_c[k] = c->composite_damping;
    }
    /* generalised masses, damping and full-precision eigenvalues from the
       summary table, matched by mode id */
    int have_zeta = 0;
    if (c->composite_table) {
        if ((s = read_table(c->composite_table, "composite summary", &tf,
                            e)))
            goto done;
        const gm_table *t = &tf.series[0];
        int jm, jg;
        int jz = col_index(t, "zeta");
        int je = col_index(t, "eigenvalue");
        if ((s = need_col(t, c->composite_table, "mode", &jm, e)) ||
            (s = need_col(t, c->composite_table, "genmass", &jg, e)))
            goto done;
        for (int k = 0; k < C; k++) {
            const double *row = NULL;
            for (int32_t r = 0; r < t->nrow && !row; r++)
                if ((int)t->data[(size_t)r * t->ncol + jm] == m->mode[k].id)
                    row = t->data + (size_t)r * t->ncol;
            if (!row) {
                s = gm_err_set(e, GMSS_E_FORMAT,
                               "%s: no row for composite mode %d",
                               c->composite_table, m->mode[k].id);
                goto done;
            }
            double g = row[jg];
            if (!isnan(gmass[k]) &&
                fabs(gmass[k] - g) > 1e-6 * fmax(1.0, fabs(g))) {
                s = gm_err_set(e, GMSS_E_FORMAT,
                               "composite mode %d: generalized mass %.9g in "
                               "%s but %.9g in %s",
                               m->mode[k].id, gmass[k], c->composite_modes, g,
                               c->composite_table);
                goto done;
            }
            gmass[k] = g;
            /* the table's eigenvalue (full precision) replaces the mode
               file's printed one when they agree to the printed digits;
               anything else means mismatched files */
            if (je >= 0) {
                double lt = row[je];
                if (fabs(lt - lam[k]) > 1e-6 * fmax(fabs(lt), 1e-6)) {
                    s = gm_err_set(e, GMSS_E_FORMAT,
                                   "composite mode %d: eigenvalue %.9g in %s "
                                   "but %.9g in %s",
                                   m->mode[k].id, lam[k], c->composite_modes,
                                   lt, c->composite_table);
                    goto done;
                }
                lam[k] = lt;
            }
            if (jz >= 0)
                st->xi_c[k] = row[jz];
        }
        have_zeta = jz >= 0;
    }
    if (!have_zeta && !(c->composite_damping >= 0)) {
        s = gm_err_set(e, GMSS_E_ARG,
                       "composite modal damping: neither a zeta column in "
                       "the composite table nor composite_damping is given");
        goto done;
    }
    for (int k = 0; k < C; k++) {
        if (isnan(gmass[k]) || !(gmass[k] > 0)) {
            s = gm_err_set(
                e, GMSS_E_FORMAT,
                "composite mode %d: generalized mass %s (%s carries none; "
                "name a summary table with a genmass column: shapes are "
                "never assumed to be unit-mass)",
                m->mode[k].id, isnan(gmass[k]) ? "missing" : "not positive",
                c->composite_modes);
            goto done;
        }
        double sc = 1.0 / sqrt(gmass[k]);
        double sh[6];
        gm_shape_copy(m, ((size_t)k * m->npoint + (size_t)p) * 6, 6, sh);
        for (int i = 0; i < 6; i++)
            st->phi_ic[i + 6 * (size_t)k] = sh[i] * sc;
        st->omega_c[k] = lam[k] > 0 ? sqrt(lam[k]) : 0.0;
        if (st->omega_c[k] < TWO_PI * RUN_RIGID_HZ)
            st->omega_c[k] = 0.0;
    }
    gm_logf(st->log, GMSS_LOG_INFO,
            "composite: %d modes from %s (%s), interface grid %d", C,
            c->composite_modes, f.format, c->interface_grid);
    jb_printf(&st->js, "\"composite_modes\":%d,", C);
    s = keep_composite(st, e); /* issue 17 */
done:
    free(lam);
    free(gmass);
    gm_file_free(&tf);
    gm_file_free(&f);
    return s;
}

static int load_dummy(run_state *st, gm_err *e)
{
    const gm_job *c = st->c;
    gm_file tf;
    int s = read_table(c->dummy_modes, "dummy modes", &tf, e);
    if (s)
        return s;
    const gm_table *t = &tf.series[0];
    int jf, jz, jm[6];
    s = need_col(t, c->dummy_modes, "freq_hz", &jf, e);
    if (!s)
        s = need_col(t, c->dummy_modes, "zeta", &jz, e);
    if (!s)
        s = need_mpf_cols(t, c->dummy_modes, jm, e);
    if (s) {
        gm_file_free(&tf);
        return s;
    }
    int Sd = t->nrow;
    st->Sd = Sd;
    st->omega_d = gm_calloc_array((size_t)Sd, sizeof(double));
    st->xi_d = gm_calloc_array((size_t)Sd, sizeof(double));
    st->m_di = gm_calloc_array((size_t)Sd * 6, sizeof(double));
    if (!st->omega_d || !st->xi_d || !st->m_di) {
        gm_file_free(&tf);
        return gm_err_set(e, GMSS_E_NOMEM, "out of memory");
    }
    for (int d = 0; d < Sd; d++) {
        const double *row = t->data + (size_t)d * t->ncol;
        if (!(row[jf] > 0)) {
            gm_file_free(&tf);
            return gm_err_set(e, GMSS_E_FORMAT,
                              "%s: row %d: dummy frequency %g Hz must be "
                              "positive (cantilevered modes)",
                              c->dummy_modes, d + 1, row[jf]);
        }
        st->omega_d[d] = TWO_PI * row[jf];
        st->xi_d[d] = row[jz];
        for (int i = 0; i < 6; i++)
            st->m_di[d + (size_t)Sd * i] = row[jm[i]];
    }
    gm_file_free(&tf);

    s = read_rigid_mass(c->dummy_rigid_mass, "dummy rigid mass", st->M_iid,
                        e);
    if (s)
        return s;
    gm_logf(st->log, GMSS_LOG_INFO,
            "dummy: %d cantilevered modes, rigid mass %.6g", Sd, st->M_iid[0]);
    jb_printf(&st->js, "\"dummy_modes\":%d,\"dummy_mass\":%.9g,", Sd,
              st->M_iid[0]);
    return GMSS_OK;
}

/* One history file into C x nt column-major (io/history.h: CSV, OP4,
 * .mat; issue 17), the kept composite modes only. */
static int load_history(run_state *st, const char *path, const char *what,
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
static int resample_event(run_state *st, gm_err *e)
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
    jb_printf(&st->js, "\"resampled\":{\"factor\":%d,\"dt_in\":%.9g,"
              "\"dt\":%.9g,\"f_max_hz\":%.9g},", r, st->dt, st->dt / r,
              fmax);
    st->nt = (int)n2;
    st->dt /= r;
    return GMSS_OK;
}

/* [inputs] composite_keep_modes / composite_keep_below_hz (issue 17): keep
 * the lowest N composite modes by frequency, or those below a frequency,
 * in file order; the histories keep the same rows (load_history). */
static int keep_composite(run_state *st, gm_err *e)
{
    const gm_job *c = st->c;
    int C = st->C, n = 0;
    if (!c->composite_keep_modes && !(c->composite_keep_below_hz > 0))
        return GMSS_OK;
    int32_t *keep = gm_calloc_array((size_t)C, sizeof(int32_t));
    if (!keep)
        return gm_err_set(e, GMSS_E_NOMEM, "out of memory");
    for (int k = 0; k < C; k++) {
        int in;
        if (c->composite_keep_modes) {
            int below = 0; /* modes strictly lower, ties by file order */
            for (int j = 0; j < C; j++)
                below += st->omega_c[j] < st->omega_c[k] ||
                         (st->omega_c[j] == st->omega_c[k] && j < k);
            in = below < c->composite_keep_modes;
        } else
            in = st->omega_c[k] / TWO_PI < c->composite_keep_below_hz;
        if (in)
            keep[n++] = k;
    }
    if (n == 0) {
        free(keep);
        return gm_err_set(e, GMSS_E_ARG, "[inputs] composite_keep_below_hz "
                          "= %.6g Hz keeps none of the %d composite modes "
                          "(the lowest is %.6g Hz)", c->composite_keep_below_hz,
                          C, st->omega_c[0] / TWO_PI);
    }
    if (n == C) {
        gm_logf(st->log, GMSS_LOG_INFO, "composite: all %d modes kept", C);
        free(keep);
        return GMSS_OK;
    }
    for (int i = 0; i < n; i++) {
        int k = keep[i];
        memmove(st->phi_ic + 6 * (size_t)i, st->phi_ic + 6 * (size_t)k,
                6 * sizeof(double));
        st->omega_c[i] = st->omega_c[k];
        st->xi_c[i] = st->xi_c[k];
    }
    st->C_file = C;
    st->C = n;
    st->keep_c = keep;
    gm_logf(st->log, GMSS_LOG_INFO, "composite: %d of %d modes kept (%s), up "
            "to %.6g Hz; the histories keep the same rows", n, C,
            c->composite_keep_modes ? "composite_keep_modes"
                                    : "composite_keep_below_hz",
            st->omega_c[n - 1] / TWO_PI);
    jb_printf(&st->js, "\"composite_modes_kept\":%d,", n);
    return GMSS_OK;
}

/* [event] initial_state = FILE: CSV mode, q0, qd0 for the C composite
 * modes (each mode once). */
static int read_initial_file(run_state *st, const char *path, double *q0,
                             double *qd0, gm_err *e)
{
    const char *what = "[event] initial_state";
    gm_file tf;
    int s = read_table(path, what, &tf, e);
    if (s)
        return s;
    const gm_table *t = &tf.series[0];
    int jm, jq, jv;
    if ((s = need_col(t, path, "mode", &jm, e)) ||
        (s = need_col(t, path, "q0", &jq, e)) ||
        (s = need_col(t, path, "qd0", &jv, e))) {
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
static int event_initial_state(run_state *st, gm_err *e)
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
    jb_printf(&st->js, "\"initial_state\":{\"rule\":\"%s\",\"state\":\"%s\","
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

/* [recovery] m0 = FILE: an n_i x n_i rigid mass (layout of
 * dummy_rigid_mass), symmetric and with a non-negative diagonal. */
static int load_m0(run_state *st, gm_err *e)
{
    const char *path = st->c->m0_path;
    int s = read_rigid_mass(path, "[recovery] m0", st->M0, e);
    if (s)
        return s;
    double big = 0;
    for (int k = 0; k < 36; k++) {
        if (!isfinite(st->M0[k]))
            return gm_err_set(e, GMSS_E_FORMAT,
                              "[recovery] m0: %s: row %d column %d is not "
                              "finite",
                              path, k % 6 + 1, k / 6 + 1);
        big = fmax(big, fabs(st->M0[k]));
    }
    for (int i = 0; i < 6; i++) {
        if (st->M0[i + 6 * i] < 0)
            return gm_err_set(e, GMSS_E_FORMAT,
                              "[recovery] m0: %s: diagonal %s = %.9g is "
                              "negative",
                              path, comp_names[i], st->M0[i + 6 * i]);
        for (int j = 0; j < i; j++)
            if (fabs(st->M0[i + 6 * j] - st->M0[j + 6 * i]) > 1e-9 * big)
                return gm_err_set(e, GMSS_E_FORMAT,
                                  "[recovery] m0: %s: not symmetric: (%s, %s) "
                                  "= %.9g but (%s, %s) = %.9g",
                                  path, comp_names[i], comp_names[j],
                                  st->M0[i + 6 * j], comp_names[j],
                                  comp_names[i], st->M0[j + 6 * i]);
    }
    gm_logf(st->log, GMSS_LOG_INFO, "M0 from %s: mass %.6g", path, st->M0[0]);
    return GMSS_OK;
}

/* ---- the interface components ---------------------------------------------- */

/* Effective-mass fraction m_di^2 / M_ii,d(i,i) below which a dummy mode
 * counts as not coupled to the chosen interface components. */
#define RUN_DUMMY_UNCOUPLED 1e-12

/* ni x ni block of the chosen components of a 6 x 6 matrix. */
static void pack_sq(const run_state *st, const double *A, double *out)
{
    for (int a = 0; a < st->ni; a++)
        for (int b = 0; b < st->ni; b++)
            out[a + st->ni * b] = A[st->icomp[a] + 6 * st->icomp[b]];
}

/* n x ni columns of the chosen components of an n x 6 matrix (malloc'd). */
static double *pack_cols(const run_state *st, const double *A, size_t n)
{
    double *out = gm_calloc_array(n * (size_t)st->ni + 1, sizeof *out);
    for (int a = 0; out && a < st->ni; a++)
        memcpy(out + n * (size_t)a, A + n * (size_t)st->icomp[a],
               n * sizeof *out);
    return out;
}

/* ni x n rows of the chosen components of a 6 x n matrix (malloc'd). */
static double *pack_rows(const run_state *st, const double *A, size_t n)
{
    double *out = gm_calloc_array(n * (size_t)st->ni + 1, sizeof *out);
    for (size_t c = 0; out && c < n; c++)
        for (int a = 0; a < st->ni; a++)
            out[(size_t)a + (size_t)st->ni * c] = A[st->icomp[a] + 6 * c];
    return out;
}

/* interface_components other than 123456: the dummy modes without
 * participation in the chosen components (effective-mass fraction below
 * RUN_DUMMY_UNCOUPLED in each of them: modes of the decoupled directions)
 * are left out of the recovery — in the Appendix C pencil each would be a
 * root at exactly omega_d with the eigenvector of q'_d alone (g = -1), a
 * known spurious root that the classification would pair with, and so
 * remove, a true LV root.  Then the chosen components of every interface
 * quantity into the *_i copies. */
static int pack_interface(run_state *st, int with_sc, gm_err *e)
{
    int ni = st->ni;
    if (ni < 6) {
        int keep = 0;
        for (int d = 0; d < st->Sd; d++) {
            double fmax_ = 0;
            for (int a = 0; a < ni; a++) {
                int i = st->icomp[a];
                double mi = st->m_di[d + (size_t)st->Sd * i];
                double Mii = st->M_iid[i + 6 * i];
                fmax_ = fmax(fmax_, Mii > 0 ? mi * mi / Mii
                                            : (mi != 0 ? INFINITY : 0));
            }
            if (fmax_ < RUN_DUMMY_UNCOUPLED) {
                gm_logf(st->log, GMSS_LOG_NOTICE,
                        "dummy mode %d (%.6g Hz) has no participation in "
                        "the interface components (largest effective-mass "
                        "fraction %.3g): left out of the recovery",
                        d + 1, st->omega_d[d] / TWO_PI, fmax_);
                continue;
            }
            st->omega_d[keep] = st->omega_d[d];
            st->xi_d[keep] = st->xi_d[d];
            for (int i = 0; i < 6; i++)
                st->m_di[keep + (size_t)st->Sd * i] =
                    st->m_di[d + (size_t)st->Sd * i];
            keep++;
        }
        if (keep < st->Sd) {
            /* compact the columns to the new leading dimension */
            for (int i = 1; i < 6; i++)
                memmove(st->m_di + (size_t)keep * i,
                        st->m_di + (size_t)st->Sd * i,
                        (size_t)keep * sizeof *st->m_di);
            jb_printf(&st->js, "\"dummy_modes_uncoupled\":%d,",
                      st->Sd - keep);
            st->Sd = keep;
        }
    }
    st->phi_ic_i = pack_rows(st, st->phi_ic, (size_t)st->C);
    st->m_di_i = pack_cols(st, st->m_di, (size_t)st->Sd);
    if (!st->phi_ic_i || !st->m_di_i)
        return gm_err_set(e, GMSS_E_NOMEM, "out of memory");
    pack_sq(st, st->M_iid, st->M_iid_i);
    pack_sq(st, st->M0, st->M0_i);
    if (with_sc) {
        pack_sq(st, st->M_ii, st->M_ii_i);
        st->m_si_i = pack_cols(st, st->m_si, (size_t)st->S);
        if (!st->m_si_i)
            return gm_err_set(e, GMSS_E_NOMEM, "out of memory");
        if (st->phi_R_pt) {
            size_t np = (size_t)st->scm->npoint;
            st->phi_R_i = gm_calloc_array(np * 6 * (size_t)ni, sizeof(double));
            if (!st->phi_R_i)
                return gm_err_set(e, GMSS_E_NOMEM, "out of memory");
            for (size_t pk = 0; pk < np * 6; pk++)
                for (int a = 0; a < ni; a++)
                    st->phi_R_i[pk * (size_t)ni + (size_t)a] =
                        st->phi_R_pt[pk * 6 + (size_t)st->icomp[a]];
        }
    }
    return GMSS_OK;
}

/* ---- stages ----------------------------------------------------------------- */

static int stage_recover(run_state *st, gm_err *e)
{
    gm_recover_input in = {st->ni,      st->C,       st->Sd,
                           st->phi_ic_i, st->omega_c, st->omega_d,
                           st->m_di_i,   st->M_iid_i,
                           st->c->m0 == JOB_M0_ZERO ? NULL : st->M0_i};
    int s = recover_modes(&in, &st->rec, e);
    if (!s) {
        /* Psi of the chosen components for the core calls; st->rec.Psi
           becomes 6 x L, rows of components outside the interface zero
           (what the output stage writes) */
        int L = st->rec.L, ni = st->ni;
        st->Psi_i = st->rec.Psi;
        st->rec.Psi = gm_calloc_array((size_t)6 * L + 1, sizeof(double));
        if (!st->rec.Psi) {
            st->rec.Psi = st->Psi_i;
            st->Psi_i = NULL;
            return gm_err_set(e, GMSS_E_NOMEM, "out of memory");
        }
        for (int l = 0; l < L; l++)
            for (int a = 0; a < ni; a++)
                st->rec.Psi[st->icomp[a] + 6 * (size_t)l] =
                    st->Psi_i[a + (size_t)ni * l];
    }
    size_t need = recover_root_table(&st->rec, NULL, 0);
    char *tab = malloc(need + 1);
    if (tab) {
        recover_root_table(&st->rec, tab, need + 1);
        gm_logf(st->log, s ? GMSS_LOG_ERROR : GMSS_LOG_INFO,
                "Appendix C root table (%d roots):\n%s", st->rec.nroot, tab);
        free(tab);
    }
    if (s)
        return gm_err_prefix(e, "Appendix C recovery: ");
    int ncls[4] = {0, 0, 0, 0};
    for (int r = 0; r < st->rec.nroot; r++)
        if (st->rec.root[r].cls >= 0 && st->rec.root[r].cls < 4)
            ncls[st->rec.root[r].cls]++;
    gm_logf(st->log, GMSS_LOG_INFO,
            "recovered %d LV modes (M0 = %s); spurious roots: %d complex, %d "
            "null-mass, %d paired; orthogonality |V'MV-I| %.2e, "
            "|V'KV| off-diagonal %.2e",
            st->rec.L, job_m0_name(st->c->m0),
            ncls[1], ncls[2], ncls[3], st->rec.ortho_mass,
            st->rec.ortho_stiff);
    if (!(st->rec.ortho_mass <= RUN_ORTHO_WARN) ||
        !(st->rec.ortho_stiff <= RUN_ORTHO_WARN))
        gm_logf(st->log, GMSS_LOG_WARNING,
                "recovery: the recovered LV modes are not orthogonal: max "
                "|V'M~V - I| = %.2e, max off-diagonal |V'K~V| (relative) = "
                "%.2e, above %.0e (method §10): the bounds treat the LV "
                "modes as uncoupled", st->rec.ortho_mass,
                st->rec.ortho_stiff, RUN_ORTHO_WARN);
    /* accepted but ill-conditioned M~: say what accuracy to expect (the
     * measured bound of core/recover.h, GM_RECOVER_RCOND_MIN) */
    if (st->rec.rcond_Mt < RUN_RCOND_WARN)
        gm_logf(st->log, GMSS_LOG_WARNING,
                "recovery: M~ is ill-conditioned (rcond %.2e): recovered LV "
                "eigenvalues may be off by up to about %.1e relative "
                "(1e-15 / rcond); check the composite and dummy interface "
                "data", st->rec.rcond_Mt, 1e-15 / st->rec.rcond_Mt);
    jb_printf(&st->js,
              "\"recovery\":{\"m0\":\"%s\",\"lv_modes\":%d,\"roots\":%d,"
              "\"spurious_complex\":%d,\"spurious_null_mass\":%d,"
              "\"spurious_paired\":%d,\"ortho_mass\":%.3e,"
              "\"ortho_stiff\":%.3e,\"rcond_Mt\":%.3e,"
              "\"first_elastic_hz\":[",
              job_m0_name(st->c->m0), st->rec.L,
              st->rec.nroot, ncls[1], ncls[2], ncls[3], st->rec.ortho_mass,
              st->rec.ortho_stiff, st->rec.rcond_Mt);
    int shown = 0;
    for (int l = 0; l < st->rec.L && shown < 6; l++)
        if (st->rec.Omega[l] >= TWO_PI * RUN_RIGID_HZ)
            jb_printf(&st->js, "%s%.9g", shown++ ? "," : "",
                      st->rec.Omega[l] / TWO_PI);
    jb_printf(&st->js, "],\"root_table\":[");
    for (int q = 0; q < st->rec.nroot; q++) {
        const gm_root *rt = &st->rec.root[q];
        jb_printf(&st->js,
                  "%s{\"lambda_re\":%.12g,\"lambda_im\":%.12g,"
                  "\"freq_hz\":%.9g,\"g\":%.6g,\"class\":\"%s\","
                  "\"reason\":\"%s\",\"nearest_dummy_hz\":%.9g,"
                  "\"dummy\":%d,\"attach\":%.6g,\"zeta_hz\":%.9g,"
                  "\"margin\":%.6g,\"trunc_est\":%.6g,\"refuses\":%d}",
                  q ? "," : "", rt->lambda_re, rt->lambda_im, rt->freq_hz,
                  rt->g, recover_class_name(rt->cls), rt->reason,
                  rt->nearest_d_hz, rt->dummy + 1,
                  isfinite(rt->attach) ? rt->attach : -1,
                  isfinite(rt->zeta_hz) ? rt->zeta_hz : -1,
                  isfinite(rt->margin) ? rt->margin : -1,
                  isfinite(rt->trunc_est) ? rt->trunc_est : -1,
                  rt->problem);
    }
    jb_printf(&st->js, "]},");
    if (st->c->recovered_damping == JOB_RDAMP_ENERGY)
        return recover_damping_energy(&st->rec, st->xi_c, e);
    if (st->c->lv_damping_table) {
        double *f = NULL, *z = NULL;
        int n = 0;
        int s2 = read_curve(st->c->lv_damping_table, "[recovery] lv_damping",
                            "freq_hz", "zeta", 0, &n, &f, &z, e);
        for (int k = 0; !s2 && k < n; k++)
            if (!(z[k] >= 0 && z[k] < 1))
                s2 = gm_err_set(e, GMSS_E_FORMAT,
                                "[recovery] lv_damping: %s: row %d: zeta "
                                "%.9g outside [0, 1)",
                                st->c->lv_damping_table, k + 1, z[k]);
        if (!s2) {
            s2 = recover_damping_table(&st->rec, n, f, z, e);
            if (s2)
                gm_err_prefix(e, "[recovery] lv_damping: %s: ",
                              st->c->lv_damping_table);
        }
        if (!s2)
            gm_logf(st->log, GMSS_LOG_INFO,
                    "recovered-mode damping: table %s (%d rows, %.4g .. "
                    "%.4g Hz, linear, constant beyond its ends)",
                    st->c->lv_damping_table, n, f[0], f[n - 1]);
        free(f);
        free(z);
        return s2;
    }
    double f1 = 1.0, z1 = st->c->lv_damping;
    return recover_damping_table(&st->rec, 1, &f1, &z1, e);
}

/* Compare the recovered elastic frequencies with a reference table. */
static int stage_reference(run_state *st, gm_err *e)
{
    const char *path = st->refs->lv_modes;
    gm_file tf;
    int s = read_table(path, "reference LV modes", &tf, e);
    if (s)
        return s;
    const gm_table *t = &tf.series[0];
    int jf;
    if ((s = need_col(t, path, "freq_hz", &jf, e))) {
        gm_file_free(&tf);
        return s;
    }
    double worst = 0;
    int worst_mode = 0, n = 0, l = 0;
    for (int32_t r = 0; r < t->nrow; r++) {
        double fr = t->data[(size_t)r * t->ncol + jf];
        if (fr < RUN_RIGID_HZ)
            continue;
        while (l < st->rec.L && st->rec.Omega[l] < TWO_PI * RUN_RIGID_HZ)
            l++;
        if (l >= st->rec.L)
            break;
        double err = fabs(st->rec.Omega[l] / TWO_PI - fr) / fr;
        if (err > worst) {
            worst = err;
            worst_mode = n + 1;
        }
        n++;
        l++;
    }
    gm_file_free(&tf);
    gm_logf(st->log, GMSS_LOG_INFO,
            "recovered vs direct eigen-solution (%s): %d elastic modes, "
            "largest relative frequency error %.3e (elastic mode %d)",
            path, n, worst, worst_mode);
    jb_printf(&st->js,
              "\"reference\":{\"elastic_modes\":%d,\"max_rel_freq_error\":%.3e,"
              "\"worst_elastic_mode\":%d},",
              n, worst, worst_mode);
    return GMSS_OK;
}

static int stage_accel(run_state *st, gm_err *e)
{
    const gm_recovery *r = &st->rec;
    int C = st->C, L = r->L, nt = st->nt;
    st->F_c = gm_calloc_array((size_t)C * nt, sizeof(double));
    st->Qdd = gm_calloc_array((size_t)L * nt, sizeof(double));
    if (!st->F_c || !st->Qdd)
        return gm_err_set(e, GMSS_E_NOMEM, "out of memory (forcing %d x %d)",
                          C, nt);
    int s = recover_composite_forcing(C, nt, st->dt, st->omega_c, st->xi_c,
                                      st->qdd_c, st->qd_c, st->q_c, st->F_c,
                                      st->log, e);
    if (s)
        return gm_err_prefix(e, "composite modal forcing [C-1]: ");
    /* issue 15: the recovered modes from the event's initial state */
    s = recover_accel_forcing_start(r, nt, st->dt, st->F_c, st->start,
                                    st->Qdd, e);
    if (s)
        return gm_err_prefix(e, "forcing route: ");
    const char *route = "forcing";
    if (st->c->route != JOB_ROUTE_FORCING) {
        double *A = gm_calloc_array((size_t)L * nt, sizeof(double));
        double *diff = gm_calloc_array((size_t)L, sizeof(double));
        if (!A || !diff) {
            free(A);
            free(diff);
            return gm_err_set(e, GMSS_E_NOMEM, "out of memory");
        }
        if (st->c->route == JOB_ROUTE_PENCIL) {
            route = "pencil";
            s = recover_accel_pencil_start(r, nt, st->dt, st->F_c, st->start,
                                           A, e);
        } else if (st->c->route == JOB_ROUTE_APPROX1) {
            route = "approx1";
            s = recover_accel_approx1_start(r, st->xi_d, nt, st->dt,
                                            st->qdd_c, st->start, A, e);
        } else {
            route = "approx2";
            s = recover_accel_approx2_start(r, st->xi_d, nt, st->dt,
                                            st->qdd_c, st->start, A, e);
        }
        if (!s) {
            double worst = recover_accel_compare(L, nt, A, st->Qdd, diff,
                                                 st->log, route);
            gm_logf(st->log, GMSS_LOG_INFO,
                    "route %s: largest peak difference from the forcing "
                    "route %.1f %%",
                    route, 100 * worst);
            jb_printf(&st->js, "\"route_vs_forcing_max_peak_diff\":%.4g,",
                      worst);
            memcpy(st->Qdd, A, (size_t)L * nt * sizeof(double));
        }
        free(A);
        free(diff);
        if (s)
            return gm_err_prefix(e, "route %s: ", route);
    }
    double peak = 0;
    for (size_t j = 0; j < (size_t)L * nt; j++)
        peak = fmax(peak, fabs(st->Qdd[j]));
    gm_logf(st->log, GMSS_LOG_INFO,
            "modal accelerations of %d recovered modes by the %s route, %d "
            "samples at dt %.4g s; largest |Qdd| %.4g",
            L, route, nt, st->dt, peak);
    jb_printf(&st->js,
              "\"accelerations\":{\"route\":\"%s\",\"samples\":%d,\"dt\":%.9g,"
              "\"max_abs\":%.6g},",
              route, nt, st->dt, peak);
    return GMSS_OK;
}

/* Refuse to replace an existing output unless the job says force, and a
 * symbolic link, directory or other non-regular file at an output name
 * always (io/outfile.h: never followed, never replaced). */
static int check_new(const run_state *st, const char *path, gm_err *e)
{
    return gm_out_check_target(path, st->c->force,
                               ": set [outputs] force = yes to replace it",
                               e);
}

static int out_path(const run_state *st, const char *suffix, char *buf,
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
static void tidy_outputs(run_state *st)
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
static int out_reserve(run_state *st, const char *final, char *tmp,
                       size_t cap, gm_err *e)
{
    if (!st->have_outs) {
        gm_outset_init(&st->outs, st->c->out_dir, st->c->force);
        st->have_outs = 1;
    }
    return gm_outset_reserve(&st->outs, final, tmp, cap, e);
}

/* Remove every temporary of the run (a stage failed); finals untouched. */
static void outs_discard(run_state *st)
{
    if (st->have_outs)
        gm_outset_discard(&st->outs);
    st->have_outs = 0;
}

/* Publish the whole set (gm_outset_commit): on failure nothing of it is on
 * a final name and every file it would have replaced is as it was. */
static int outs_commit(run_state *st, gm_err *e)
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
static int outs_check_planned(run_state *st, int stop, gm_err *e)
{
    const gm_job *c = st->c;
    char path[2 * GM_ERR_MSG_MAX], suffix[160];
    int s = out_path(st, "_recovered_modes.csv", path, sizeof path, e);
    if (!s)
        s = check_new(st, path, e);
    static const char *const ev_out[3] = {"qddot", "srs", "v0"};
    for (size_t ev = 0; !s && ev < c->n_events; ev++)
        for (int k = 0; !s && k < (stop == GM_RUN_TO_SRS ? 3 : 1); k++) {
            snprintf(suffix, sizeof suffix, "_%s_%s.csv", c->events[ev].name,
                     ev_out[k]);
            s = out_path(st, suffix, path, sizeof path, e);
            if (!s)
                s = check_new(st, path, e);
        }
    static const char *const res_ext[4] = {".op2", ".h5", ".pch", ".html"};
    int on[4] = {c->op2, c->hdf5, c->punch, c->html};
    for (int k = 0; !s && stop == GM_RUN_ALL && k < 4; k++)
        if (on[k]) {
            s = out_path(st, res_ext[k], path, sizeof path, e);
            if (!s)
                s = check_new(st, path, e);
        }
    return s;
}

/* Recovered modes (once) and each event's modal accelerations as CSV. */
static int stage_write_recovery(run_state *st, int first_event, gm_err *e)
{
    const gm_recovery *r = &st->rec;
    int L = r->L, nt = st->nt;
    char path[2 * GM_ERR_MSG_MAX], final[2 * GM_ERR_MSG_MAX];
    gm_table t;
    int s;
    if (first_event) {
        memset(&t, 0, sizeof t);
        t.ncol = 9;
        t.nrow = L;
        t.colname = gm_calloc_array(9, sizeof *t.colname);
        t.data = gm_calloc_array((size_t)L * 9, sizeof(double));
        if (!t.colname || !t.data) {
            gm_table_free(&t);
            return gm_err_set(e, GMSS_E_NOMEM, "out of memory");
        }
        static const char *const head[3] = {"mode", "freq_hz", "zeta"};
        for (int j = 0; j < 3; j++)
            snprintf(t.colname[j], sizeof t.colname[j], "%s", head[j]);
        for (int i = 0; i < 6; i++)
            snprintf(t.colname[3 + i], sizeof t.colname[3 + i], "psi_%s",
                     comp_names[i]);
        for (int l = 0; l < L; l++) {
            double *row = t.data + (size_t)l * 9;
            row[0] = l + 1;
            row[1] = r->Omega[l] / TWO_PI;
            row[2] = r->xi ? r->xi[l] : 0;
            for (int i = 0; i < 6; i++)
                row[3 + i] = r->Psi[i + (size_t)6 * l];
        }
        s = out_path(st, "_recovered_modes.csv", final, sizeof final, e);
        if (!s)
            s = out_reserve(st, final, path, sizeof path, e);
        if (!s)
            s = csv_write_table(&t, path,
                                "gmss: LV modes loaded by M0, recovered by "
                                "Appendix C; psi = interface shapes [C-11]",
                                e);
        if (s)
            gm_err_prefix(e, "%s: ", final);
        gm_table_free(&t);
        if (s)
            return s;
    }
    memset(&t, 0, sizeof t);
    t.ncol = L + 1;
    t.nrow = nt;
    t.colname = gm_calloc_array((size_t)L + 1, sizeof *t.colname);
    t.data = gm_calloc_array((size_t)nt * (L + 1), sizeof(double));
    if (!t.colname || !t.data) {
        gm_table_free(&t);
        return gm_err_set(e, GMSS_E_NOMEM, "out of memory");
    }
    snprintf(t.colname[0], sizeof t.colname[0], "time");
    for (int l = 0; l < L; l++)
        snprintf(t.colname[l + 1], sizeof t.colname[l + 1], "Qdd_%d", l + 1);
    for (int k = 0; k < nt; k++) {
        double *row = t.data + (size_t)k * (L + 1);
        row[0] = k * st->dt;
        for (int l = 0; l < L; l++)
            row[l + 1] = st->Qdd[l + (size_t)L * k];
    }
    char suffix[96];
    snprintf(suffix, sizeof suffix, "_%s_qddot.csv", st->ev->name);
    s = out_path(st, suffix, final, sizeof final, e);
    if (!s)
        s = out_reserve(st, final, path, sizeof path, e);
    if (!s)
        s = csv_write_table(&t, path,
                            "gmss: modal accelerations of the recovered LV "
                            "modes",
                            e);
    if (s)
        gm_err_prefix(e, "%s: ", final);
    gm_table_free(&t);
    return s;
}

/* ======================================================================
 * The srs stage (gmss srs JOB.ini, GM_RUN_TO_SRS): the modal shock spectra
 * of the recovered Qdd_l(t) that give v0l (method §3, §4), written as CSV,
 * and the run stops there.  The numbers are the ones stage_bound uses:
 * the same grid [1/2, 2] Omega_l with [srs] points log points, the same
 * padding ([srs] pad_periods periods of the band's lowest frequency),
 * bound_v0_peak_pad's refined peak and pair_params_derive's omega1, xi1
 * [R-14].
 * ====================================================================== */

/* One event: BASENAME_EVENT_srs.csv (mode, freq_hz, pseudo_acc: the coarse
 * band of every elastic LV mode) and BASENAME_EVENT_v0.csv (one row per
 * LV mode). */
static int stage_srs(run_state *st, gm_err *e)
{
    const gm_job *c = st->c;
    const gm_recovery *r = &st->rec;
    int L = r->L, S = st->S, nt = st->nt;
    int npts = c->srs_points;
    if (S < 1)
        return gm_err_set(e, GMSS_E_ARG, "srs: the spacecraft has no modes");
    /* the v0 damping: one ratio, or the spacecraft's (uniform) xi_s */
    double xv = c->srs_damping;
    if (c->srs_damping_spacecraft) {
        xv = st->xi_s[0];
        for (int q = 1; q < S; q++)
            if (st->xi_s[q] != xv)
                return gm_err_set(e, GMSS_E_ARG,
                                  "srs: spacecraft damping differs between "
                                  "modes (mode 1 %.6g, mode %d %.6g): give "
                                  "[srs] damping = a number",
                                  xv, q + 1, st->xi_s[q]);
    }
    /* residual mass [R-7]: M_res = M_ii - sum_s m_si m_si^T */
    int ni = st->ni;
    double Mres[36], m_is[6];
    for (int j = 0; j < ni; j++)
        for (int i = 0; i < ni; i++) {
            double v = st->M_ii_i[i + ni * j];
            for (int q = 0; q < S; q++)
                v -= st->m_si_i[q + (size_t)S * i] *
                     st->m_si_i[q + (size_t)S * j];
            Mres[i + ni * j] = v;
        }
    for (int i = 0; i < ni; i++)
        m_is[i] = st->m_si_i[(size_t)S * i]; /* spacecraft mode 1: R unused */
    const double *M0 = c->m0 == JOB_M0_ZERO ? NULL : st->M0_i;

    int32_t *rigid = gm_calloc_array((size_t)L, sizeof *rigid);
    double *h = gm_calloc_array((size_t)nt, sizeof *h);
    double *f = gm_calloc_array((size_t)npts, sizeof *f);
    double *a = gm_calloc_array((size_t)npts, sizeof *a);
    gm_table tc, tv;
    memset(&tc, 0, sizeof tc);
    memset(&tv, 0, sizeof tv);
    int s = GMSS_OK;
    if (!rigid || !h || !f || !a) {
        s = gm_err_set(e, GMSS_E_NOMEM, "srs: out of memory");
        goto done;
    }
    int nrig = bound_rigid_detect(L, r->Omega, c->rigid_threshold_hz, rigid);
    enum { NV = 11 };
    static const char *const vhead[NV] = {
        "mode", "freq_hz", "rigid", "one_plus_M_l", "omega1_hz", "xi1",
        "srs_damping", "A_peak", "f_peak_hz", "omega1_v0", "v0"};
    tv.ncol = NV;
    tv.nrow = L;
    tv.colname = gm_calloc_array(NV, sizeof *tv.colname);
    tv.data = gm_calloc_array((size_t)L * NV, sizeof(double));
    tc.ncol = 3;
    tc.nrow = (L - nrig) * npts;
    tc.colname = gm_calloc_array(3, sizeof *tc.colname);
    tc.data = gm_calloc_array((size_t)(tc.nrow > 0 ? tc.nrow : 1) * 3,
                              sizeof(double));
    if (!tv.colname || !tv.data || !tc.colname || !tc.data) {
        s = gm_err_set(e, GMSS_E_NOMEM, "srs: out of memory");
        goto done;
    }
    for (int j = 0; j < NV; j++)
        snprintf(tv.colname[j], sizeof tv.colname[j], "%s", vhead[j]);
    snprintf(tc.colname[0], sizeof tc.colname[0], "mode");
    snprintf(tc.colname[1], sizeof tc.colname[1], "freq_hz");
    snprintf(tc.colname[2], sizeof tc.colname[2], "pseudo_acc");
    int32_t nunder = 0;
    double Amax = 0;
    int64_t crow = 0;
    for (int l = 0; l < L && !s; l++) {
        if ((s = span_progress(st, "LV modes", (double)l / L, e)))
            break;
        for (int k = 0; k < nt; k++)
            h[k] = st->Qdd[l + (size_t)L * k];
        double *row = tv.data + (size_t)l * NV;
        gm_pair_params pp;
        s = pair_params_derive(rigid[l] ? 0.0 : r->Omega[l], r->xi[l],
                               (size_t)ni, st->Psi_i + (size_t)ni * l, Mres,
                               M0, m_is,
                               st->omega_s[0], st->xi_s[0], &pp, e);
        if (s)
            break;
        row[0] = l + 1;
        row[1] = r->Omega[l] / TWO_PI;
        row[2] = rigid[l] ? 1 : 0;
        row[3] = 1 + pp.M_l;
        row[4] = pp.omega1 / TWO_PI;
        row[5] = pp.xi1;
        row[6] = xv;
        if (rigid[l]) {
            /* rigid-body modes do not use v0 (their pair bound is [R-D]);
               omega1_v0 holds max |Qdd_l| as in the bounds' diagnostics */
            double m = 0;
            for (int k = 0; k < nt; k++)
                m = fmax(m, fabs(h[k]));
            row[9] = m;
            continue;
        }
        /* the coarse band (stage 1 of bound_v0_peak), then the refined
           peak bound_run uses */
        double f0 = r->Omega[l] / TWO_PI;
        int64_t npad = bound_pad_samples(c->srs_pad_periods, 0.5 * f0,
                                         st->dt);
        s = npad < 0 ? gm_err_set(e, (int)npad, "srs: padding of %.6g "
                                  "periods of %.6g Hz at dt %.6g s",
                                  c->srs_pad_periods, 0.5 * f0, st->dt)
                     : gm_srs_logspace(0.5 * f0, 2.0 * f0, npts, f, e);
        if (!s)
            s = gm_srs(h, nt, st->dt, npad, f, npts, xv, GM_SRS_PSEUDO, NULL,
                       a, NULL, NULL, NULL, e);
        double A = 0, fp = 0, v0 = 0;
        if (!s)
            s = bound_v0_peak_pad(h, nt, st->dt, r->Omega[l], xv, 0.5, 2.0,
                                  npts, GM_BOUND_V0_REFINE,
                                  c->srs_pad_periods, &A, &fp, &nunder, e);
        if (!s)
            s = pair_v0(pp.omega1, pp.xi1, xv, A, &v0, e); /* [R-29] */
        if (s) {
            gm_err_prefix(e, "srs: LV mode %d (%.6g Hz): ", l + 1, f0);
            break;
        }
        for (int j = 0; j < npts; j++, crow++) {
            double *cr = tc.data + (size_t)crow * 3;
            cr[0] = l + 1;
            cr[1] = f[j];
            cr[2] = a[j];
        }
        row[7] = A;
        row[8] = fp;
        row[9] = pp.omega1 * v0;
        row[10] = v0;
        Amax = fmax(Amax, A);
    }
    if (s)
        goto done;
    if (nunder)
        gm_logf(st->log, GMSS_LOG_WARNING,
                "srs: %d spectrum points have fewer than %d samples per "
                "cycle (dt %.6g s): resample the LV histories",
                nunder, GM_SRS_MIN_PPC, st->dt);
    char pc[2 * GM_ERR_MSG_MAX], pv[2 * GM_ERR_MSG_MAX], suffix[96];
    snprintf(suffix, sizeof suffix, "_%s_srs.csv", st->ev->name);
    s = out_path(st, suffix, pc, sizeof pc, e);
    snprintf(suffix, sizeof suffix, "_%s_v0.csv", st->ev->name);
    if (!s)
        s = out_path(st, suffix, pv, sizeof pv, e);
    char tpc[2 * GM_ERR_MSG_MAX], tpv[2 * GM_ERR_MSG_MAX];
    if (!s && tc.nrow > 0)
        s = out_reserve(st, pc, tpc, sizeof tpc, e);
    if (!s)
        s = out_reserve(st, pv, tpv, sizeof tpv, e);
    char comment[512];
    snprintf(comment, sizeof comment,
             "gmss srs: pseudo-acceleration SRS of the recovered modal "
             "accelerations Qdd_l, event %s\n"
             "damping %.6g, %d log points over [Omega_l/2, 2 Omega_l] per "
             "elastic LV mode, zero padding of %.6g periods of Omega_l/2 "
             "([srs] pad_periods)\n"
             "columns: mode (LV mode l), freq_hz (oscillator), pseudo_acc "
             "(w^2 max|z|, units of Qdd)",
             st->ev->name, xv, npts, c->srs_pad_periods);
    if (!s && tc.nrow > 0 && (s = csv_write_table(&tc, tpc, comment, e)))
        gm_err_prefix(e, "%s: ", pc);
    snprintf(comment, sizeof comment,
             "gmss srs: v0 per LV mode [R-29] omega1 v0 = e (xi1 + xi) "
             "A_peak, event %s\n"
             "A_peak, f_peak_hz: refined peak of the SRS over [Omega_l/2, "
             "2 Omega_l]; omega1 = Omega_l/sqrt(1 + M_l), xi1 = "
             "xi_l/sqrt(1 + M_l) [R-14]\n"
             "rigid = 1: a rigid-body mode (no v0; omega1_v0 = max|Qdd_l|)",
             st->ev->name);
    if (!s && (s = csv_write_table(&tv, tpv, comment, e)))
        gm_err_prefix(e, "%s: ", pv);
    if (s)
        goto done; /* the run's temporaries go in outs_discard */
    gm_logf(st->log, GMSS_LOG_INFO,
            "srs, event %s: %d elastic LV modes (%d rigid), damping %.4g, "
            "largest A_peak %.6g; %s and %s written when the run ends",
            st->ev->name, L - nrig, nrig, xv, Amax, pc, pv);
    jb_printf(&st->js,
              "\"srs\":{\"damping\":%.9g,\"points\":%d,\"elastic\":%d,"
              "\"rigid\":%d,\"max_A_peak\":%.9g,\"under_sampled\":%d,",
              xv, npts, L - nrig, nrig, Amax, (int)nunder);
    jb_str(&st->js, "srs_curves", tc.nrow > 0 ? pc : "");
    jb_str(&st->js, "srs_v0", pv);
    st->js.n--; /* drop the comma jb_str wrote */
    jb_printf(&st->js, "},");
done:
    free(rigid);
    free(h);
    free(f);
    free(a);
    gm_table_free(&tc);
    gm_table_free(&tv);
    return s;
}

/* ---- the new spacecraft ---------------------------------------------------- */

/* The one matrix of a K or M file (or the only one whose name starts
 * with `letter`). */
static int read_km(const char *path, const char *what, char letter,
                   gm_file *f, const gm_matrix **out, gm_err *e)
{
    gm_read_opts o;
    gm_read_opts_default(&o);
    o.want_shapes = 0;
    o.want_elements = 0;
    int s = gm_read_any(path, &o, f, e);
    if (s)
        return gm_err_prefix(e, "%s: ", what);
    const gm_matrix *a = f->nmatrix == 1 ? &f->matrix[0] : NULL;
    for (int32_t k = 0; !a && k < f->nmatrix; k++)
        if (f->matrix[k].name[0] == letter) {
            if (a) {
                a = NULL;
                break;
            }
            a = &f->matrix[k];
        }
    if (!a)
        return gm_err_set(e, GMSS_E_FORMAT,
                          "%s: %s holds %d matrices (%s%s%s...): give a file "
                          "with one, or one whose name starts with %c",
                          what, path, f->nmatrix,
                          f->nmatrix > 0 ? f->matrix[0].name : "",
                          f->nmatrix > 1 ? ", " : "",
                          f->nmatrix > 1 ? f->matrix[1].name : "", letter);
    if (a->nrow != a->ncol || a->nrow < 7)
        return gm_err_set(e, GMSS_E_FORMAT,
                          "%s: %s: matrix %s is %d x %d (a square spacecraft "
                          "matrix with more DOFs than the interface is "
                          "needed)",
                          what, path, a->name, a->nrow, a->ncol);
    *out = a;
    return GMSS_OK;
}

/* spacecraft_k / spacecraft_m: phi_R, M_ii and m_si from the matrices
 * (core/scmodal, CHOLMOD) with the mode shapes of the modes file (unit
 * modal mass by now) on the o-set; replace the tables' values, compared
 * with them when the tables give them.  DOF rows: the matrices' own labels
 * (punch DMIG), or — OP4 and OP2 matrices carry none — the modes file's
 * points in order, T1..R3 each. */
static int spacecraft_km(run_state *st, const gm_modeset *m, gm_err *e)
{
    const gm_job *c = st->c;
    gm_file fk, fm;
    gm_file_init(&fk);
    gm_file_init(&fm);
    const gm_matrix *K = NULL, *M = NULL;
    int32_t *pt = NULL, *cp = NULL, *dcomp = NULL;
    double *phi = NULL, *xyz = NULL;
    gm_scmodal out;
    memset(&out, 0, sizeof out);
    int s = read_km(c->spacecraft_k, "spacecraft_k", 'K', &fk, &K, e);
    if (!s)
        s = read_km(c->spacecraft_m, "spacecraft_m", 'M', &fm, &M, e);
    if (s)
        goto done;
    int n = K->nrow, S = st->S;
    if (M->nrow != n) {
        s = gm_err_set(e, GMSS_E_FORMAT,
                       "K (%s, %d DOFs) and M (%s, %d DOFs) differ in size",
                       c->spacecraft_k, n, c->spacecraft_m, M->nrow);
        goto done;
    }
    pt = gm_calloc_array((size_t)n, sizeof *pt);
    cp = gm_calloc_array((size_t)n, sizeof *cp);
    if (!pt || !cp) {
        s = gm_err_set(e, GMSS_E_NOMEM, "out of memory");
        goto done;
    }
    const gm_matrix *lab = K->row_grid ? K : (M->row_grid ? M : NULL);
    if (lab) {
        for (int r = 0; r < n; r++) {
            int gp = gm_modeset_point_index(m, lab->row_grid[r]);
            int q = lab->row_comp[r];
            if (gp < 0) {
                s = gm_err_set(e, GMSS_E_FORMAT,
                               "%s: matrix row %d is grid %d, which is "
                               "missing from the shapes in %s",
                               lab == K ? c->spacecraft_k : c->spacecraft_m,
                               r + 1, lab->row_grid[r], c->spacecraft_modes);
                goto done;
            }
            if (q < 1 || q > 6) {
                s = gm_err_set(e, GMSS_E_FORMAT,
                               "%s: matrix row %d: grid %d component %d (only "
                               "grid components 1..6 are supported)",
                               lab == K ? c->spacecraft_k : c->spacecraft_m,
                               r + 1, lab->row_grid[r], q);
                goto done;
            }
            pt[r] = gp;
            cp[r] = q - 1;
        }
    } else {
        if (n != 6 * m->npoint) {
            s = gm_err_set(e, GMSS_E_FORMAT,
                           "%s holds %d DOFs without DOF labels, but the "
                           "shapes in %s have %d points (%d DOFs): an "
                           "unlabelled matrix's rows must be the modes "
                           "file's points in order, T1..R3 each",
                           c->spacecraft_k, n, c->spacecraft_modes,
                           m->npoint, 6 * m->npoint);
            goto done;
        }
        for (int r = 0; r < n; r++) {
            pt[r] = r / 6;
            cp[r] = r % 6;
        }
    }
    int32_t idof_i[6];
    int ni = 0, pi = gm_modeset_point_index(m, c->interface_grid);
    for (int q = 0; q < 6; q++)
        for (int r = 0; r < n; r++)
            if (pt[r] == pi && cp[r] == q)
                idof_i[ni++] = r;
    if (pi < 0 || ni != 6) {
        s = gm_err_set(e, GMSS_E_FORMAT,
                       "the matrices have %d of the 6 DOFs of the interface "
                       "grid %d%s",
                       ni, c->interface_grid,
                       pi < 0 ? " (the grid is missing from the shapes)" : "");
        goto done;
    }
    /* o-set shapes, ascending DOF order (scmodal's idof_o) */
    int no = n - 6;
    phi = gm_calloc_array((size_t)no * S, sizeof *phi);
    if (!phi) {
        s = gm_err_set(e, GMSS_E_NOMEM, "out of memory");
        goto done;
    }
    for (int k = 0; k < S; k++) {
        int o = 0;
        for (int r = 0; r < n; r++) {
            int isi = 0;
            for (int q = 0; q < 6; q++)
                isi |= idof_i[q] == r;
            if (isi)
                continue;
            phi[o++ + (size_t)no * k] = gm_shape_at(
                m, ((size_t)k * m->npoint + (size_t)pt[r]) * 6 + (size_t)cp[r]);
        }
    }
    /* geometry for the determinacy check when the modes file has grids in
       the basic system */
    double ref[3] = {0, 0, 0};
    int geo = st->scf.ngrid > 0;
    xyz = gm_calloc_array((size_t)n * 3, sizeof *xyz);
    dcomp = gm_calloc_array((size_t)n, sizeof *dcomp);
    for (int r = 0; geo && xyz && dcomp && r < n; r++) {
        const gm_grid *g = NULL;
        for (int32_t q = 0; q < st->scf.ngrid && !g; q++)
            if (st->scf.grid[q].id == m->point[pt[r]].id)
                g = &st->scf.grid[q];
        if (!g || g->cp != 0) {
            geo = 0;
            break;
        }
        memcpy(xyz + 3 * (size_t)r, g->x, sizeof g->x);
        dcomp[r] = cp[r] + 1;
        if (pt[r] == pi)
            memcpy(ref, g->x, sizeof ref);
    }
    gm_scm_input in;
    memset(&in, 0, sizeof in);
    in.K = K;
    in.M = M;
    in.ni = 6;
    in.idof_i = idof_i;
    if (geo && xyz && dcomp) {
        in.dof_xyz = xyz;
        in.dof_comp = dcomp;
        in.ref_xyz = ref;
    }
    in.S = S;
    in.phi_s = phi;
    in.ldphi = no;
    if ((s = scm_compute(&in, &out, e))) {
        gm_err_prefix(e, "K %s, M %s, shapes %s: ", c->spacecraft_k,
                      c->spacecraft_m, c->spacecraft_modes);
        goto done;
    }
    /* compare with the tables, then replace */
    double dM = 0, Mbig = 0, dm = 0, mbig = 0;
    for (int k = 0; k < 36; k++) {
        dM = fmax(dM, fabs(out.M_ii[k] - st->M_ii[k]));
        Mbig = fmax(Mbig, fabs(out.M_ii[k]));
    }
    for (size_t k = 0; k < (size_t)S * 6; k++) {
        dm = fmax(dm, fabs(out.m_si[k] - st->m_si[k]));
        mbig = fmax(mbig, fabs(out.m_si[k]));
    }
    double rM = st->have_tab_mass ? dM / fmax(Mbig, 1e-300) : NAN;
    double rm = st->have_tab_mpf ? dm / fmax(mbig, 1e-300) : NAN;
    if (st->have_tab_mass && st->M_ii[0] > 0 &&
        fabs(out.M_ii[0] / st->M_ii[0] - 1) > 1e-3) {
        s = gm_err_set(e, GMSS_E_ARG,
                       "the mass from K and M (%.9g, %s) and from %s (%.9g) "
                       "differ by a factor %.6g: the decks do not match "
                       "(units or models)",
                       out.M_ii[0], c->spacecraft_m, c->spacecraft_rigid_mass,
                       st->M_ii[0], out.M_ii[0] / st->M_ii[0]);
        goto done;
    }
    memcpy(st->M_ii, out.M_ii, sizeof st->M_ii);
    memcpy(st->m_si, out.m_si, (size_t)S * 6 * sizeof *st->m_si);
    /* phi_R = -K_oo^-1 K_oi per point for the truncation corrections
       (method §1.1, §8): interface DOFs the identity; a point of the
       shapes with DOFs the matrices lack gets none (then the geometry is
       tried) */
    free(st->phi_R_pt);
    st->phi_R_pt = gm_calloc_array((size_t)m->npoint * 36, sizeof(double));
    unsigned char *got = gm_calloc_array((size_t)m->npoint * 6, 1);
    if (!st->phi_R_pt || !got) {
        free(got);
        s = gm_err_set(e, GMSS_E_NOMEM, "out of memory");
        goto done;
    }
    for (int q = 0; q < 6; q++) {
        st->phi_R_pt[((size_t)pi * 6 + q) * 6 + q] = 1;
        got[(size_t)pi * 6 + q] = 1;
    }
    for (int o = 0; o < out.no; o++) {
        int r = out.idof_o[o];
        for (int a = 0; a < 6; a++)
            st->phi_R_pt[((size_t)pt[r] * 6 + cp[r]) * 6 + a] =
                out.phi_R[o + (size_t)out.no * a];
        got[(size_t)pt[r] * 6 + cp[r]] = 1;
    }
    for (size_t k = 0; k < (size_t)m->npoint * 6; k++)
        if (!got[k] && m->point[k / 6].kind == GM_POINT_GRID) {
            gm_logf(st->log, GMSS_LOG_INFO,
                    "truncation data: grid %d component %s is not in the "
                    "matrices: phi_R from K and M not used",
                    m->point[k / 6].id, comp_names[k % 6]);
            free(st->phi_R_pt);
            st->phi_R_pt = NULL;
            break;
        }
    free(got);
    if (st->phi_R_pt)
        st->phi_R_src = "K/M";
    gm_logf(st->log, GMSS_LOG_INFO,
            "spacecraft from K and M (%s, %s; %d DOFs, %s): mass %.9g; "
            "interface %s (phi_R vs geometric %.3g relative); largest "
            "|phi_s' M phi_s - 1| %.3g; vs the tables: M_ii %.3g, m_si %.3g "
            "relative",
            c->spacecraft_k, c->spacecraft_m, n,
            lab ? "DOF labels of the matrix" : "rows = the modes file's points",
            out.M_ii[0],
            out.determinate == 1   ? "statically determinate"
            : out.determinate == 0 ? "NOT determinate (accepted)"
                                   : "not checked (no basic-system grids)",
            out.rigid_diff_rel, out.genmass_maxdev, rM, rm);
    jb_printf(&st->js,
              "\"spacecraft_km\":{\"dofs\":%d,\"mass\":%.12g,"
              "\"determinate\":%d,\"genmass_maxdev\":%.3e,"
              "\"M_ii_vs_table\":%.3e,\"m_si_vs_table\":%.3e},",
              n, out.M_ii[0], out.determinate, out.genmass_maxdev,
              isnan(rM) ? -1.0 : rM, isnan(rm) ? -1.0 : rm);
done:
    scm_free(&out);
    free(pt);
    free(cp);
    free(dcomp);
    free(phi);
    free(xyz);
    gm_file_free(&fk);
    gm_file_free(&fm);
    return s;
}

static int grid_id_cmp(const void *a, const void *b)
{
    int32_t x = ((const gm_grid *)a)->id, y = ((const gm_grid *)b)->id;
    return (x > y) - (x < y);
}

/* The geometric rigid-body transformation about the interface grid
 * (method §1.1) of every point of the spacecraft shapes, from the grid
 * geometry of the spacecraft file (OP2 GEOM1 / BGPDT, HDF5 GRID), for the
 * truncation corrections of method §8.  Needs every grid of the shapes in
 * the geometry, in the basic system (cp 0) and with its shapes in the basic
 * system (cd 0); otherwise there are no truncation data and the log says
 * which grid stopped it.  Scalar points do not move rigidly (zero rows). */
static int spacecraft_rigid_geometry(run_state *st, const gm_modeset *m,
                                     gm_err *e)
{
    const char *why = NULL;
    char whybuf[200];
    int32_t ng = st->scf.ngrid;
    if (ng < 1) {
        gm_logf(st->log, GMSS_LOG_INFO,
                "truncation data: none (%s carries no grid geometry and no "
                "K / M was given): the bounds are relative accelerations "
                "and member loads without the corrections of method §8",
                st->c->spacecraft_modes);
        return GMSS_OK;
    }
    gm_grid *g = gm_calloc_array((size_t)ng, sizeof *g);
    double *phi = gm_calloc_array((size_t)m->npoint * 36, sizeof *phi);
    if (!g || !phi) {
        free(g);
        free(phi);
        return gm_err_set(e, GMSS_E_NOMEM, "out of memory");
    }
    memcpy(g, st->scf.grid, (size_t)ng * sizeof *g);
    qsort(g, (size_t)ng, sizeof *g, grid_id_cmp);
    gm_grid key;
    memset(&key, 0, sizeof key);
    key.id = st->c->interface_grid;
    const gm_grid *gi = bsearch(&key, g, (size_t)ng, sizeof *g, grid_id_cmp);
    if (!gi) {
        snprintf(whybuf, sizeof whybuf, "the interface grid %d is not in "
                 "the geometry", key.id);
        why = whybuf;
    } else if (gi->cp != 0) {
        snprintf(whybuf, sizeof whybuf, "the interface grid %d is given in "
                 "coordinate system %d, not the basic system", gi->id,
                 gi->cp);
        why = whybuf;
    }
    static const int32_t all6[6] = {1, 2, 3, 4, 5, 6};
    for (int32_t p = 0; !why && p < m->npoint; p++) {
        if (m->point[p].kind != GM_POINT_GRID)
            continue;
        key.id = m->point[p].id;
        const gm_grid *gp =
            bsearch(&key, g, (size_t)ng, sizeof *g, grid_id_cmp);
        int cd = gp ? (m->point[p].cd >= 0 ? m->point[p].cd : gp->cd) : 0;
        if (!gp)
            snprintf(whybuf, sizeof whybuf, "grid %d of the shapes is not in "
                     "the geometry", key.id);
        else if (gp->cp != 0 || cd != 0)
            snprintf(whybuf, sizeof whybuf, "grid %d uses coordinate "
                     "systems cp %d / cd %d (only the basic system is "
                     "supported)", key.id, gp->cp, cd);
        if (!gp || gp->cp != 0 || cd != 0) {
            why = whybuf;
            break;
        }
        gm_err e2;
        gm_err_clear(&e2);
        if (scm_rigid_point(gp->x, gi->x, 6, all6, phi + (size_t)p * 36,
                            &e2)) {
            snprintf(whybuf, sizeof whybuf, "grid %d: %s", key.id, e2.msg);
            why = whybuf;
        }
    }
    free(g);
    if (why) {
        free(phi);
        gm_logf(st->log, GMSS_LOG_WARNING,
                "truncation data: none from the geometry of %s: %s; the "
                "bounds are relative accelerations and member loads without "
                "the corrections of method §8",
                st->c->spacecraft_modes, why);
        return GMSS_OK;
    }
    st->phi_R_pt = phi;
    st->phi_R_src = "geometry";
    gm_logf(st->log, GMSS_LOG_INFO,
            "truncation data: geometric phi_R about grid %d at %d points "
            "(grid geometry of %s)",
            st->c->interface_grid, m->npoint, st->c->spacecraft_modes);
    return GMSS_OK;
}

static void ltm_free(run_state *st)
{
    for (int b = 0; st->ltm_i && b < st->ltm_nalloc; b++)
        free(st->ltm_i[b]);
    free(st->ltm_i);
    st->ltm_i = NULL;
    st->ltm_nalloc = 0;
}

/* ---- LTM_static from a static run (method §1.4, §8) ---------------------- */

/* Every component name of r is V1..Vn (punch: the format names none). */
static int comps_generic(const gm_elemres *r)
{
    for (int32_t k = 0; k < r->ncomp; k++) {
        char want[16];
        snprintf(want, sizeof want, "V%d", k + 1);
        if (strcasecmp(r->comp[k], want) != 0)
            return 0;
    }
    return 1;
}

/* Same element type name, also when one reader prefixes the punched name
 * with C (punch modal "BAR", static "CBAR") and the other does not. */
static int etype_same(const char *a, const char *b)
{
    if (strcasecmp(a, b) == 0)
        return 1;
    if ((a[0] == 'C' || a[0] == 'c') && strcasecmp(a + 1, b) == 0)
        return 1;
    return (b[0] == 'C' || b[0] == 'c') && strcasecmp(a, b + 1) == 0;
}

/* The block of rs with the kind and element type of modal block r. */
static const gm_elemres *ltm_find_block(const gm_resultset *rs,
                                        const gm_elemres *r)
{
    for (int32_t b = 0; b < rs->nelemres; b++) {
        const gm_elemres *x = &rs->elemres[b];
        if (x->kind != r->kind || !etype_same(x->etype, r->etype))
            continue;
        if (x->etype_code && r->etype_code && x->etype_code != r->etype_code)
            continue;
        return x;
    }
    return NULL;
}

typedef struct ltm_key {
    int32_t eid, sub;
    int64_t item;
} ltm_key;

static int ltm_key_cmp(const void *a, const void *b)
{
    const ltm_key *x = a, *y = b;
    if (x->eid != y->eid)
        return (x->eid > y->eid) - (x->eid < y->eid);
    return (x->sub > y->sub) - (x->sub < y->sub);
}

/* One static subcase's block x into column a of ltm (rows of modal block r:
 * item * ncomp + comp, ld nrow), as LTM_static = -(file) / accel. */
static int ltm_fill(const run_state *st, const gm_elemres *r,
                    const gm_elemres *x, int32_t subcase, int a, double *ltm,
                    gm_err *e)
{
    const char *path = st->c->spacecraft_ltm;
    size_t nrow = (size_t)r->nitem * (size_t)r->ncomp;
    int32_t *cmap = gm_calloc_array((size_t)r->ncomp + 1, sizeof *cmap);
    ltm_key *keys = gm_calloc_array((size_t)x->nitem + 1, sizeof *keys);
    if (!cmap || !keys) {
        free(cmap);
        free(keys);
        return gm_err_set(e, GMSS_E_NOMEM, "out of memory");
    }
    int s = GMSS_OK;
    int generic = r->ncomp == x->ncomp && (comps_generic(r) || comps_generic(x));
    for (int32_t k = 0; k < r->ncomp && !s; k++) {
        cmap[k] = -1;
        if (bound_comp_nonlinear(r->comp[k]) != 0)
            continue; /* no bound, no correction */
        if (generic)
            cmap[k] = k;
        for (int32_t j = 0; j < x->ncomp && cmap[k] < 0; j++)
            if (strcasecmp(r->comp[k], x->comp[j]) == 0)
                cmap[k] = j;
        if (cmap[k] < 0)
            s = gm_err_set(e, GMSS_E_FORMAT,
                           "spacecraft_ltm: %s: subcase %d: %s %s has no "
                           "component '%s' (the modal results of %s have it; "
                           "the static ones have %d components, the first "
                           "'%s'): the two runs must request the same element "
                           "output",
                           path, subcase, r->etype, r->table, r->comp[k],
                           st->c->spacecraft_modes, x->ncomp,
                           x->ncomp ? x->comp[0] : "");
    }
    for (int64_t i = 0; i < x->nitem; i++)
        keys[i] = (ltm_key){x->eid[i], x->sub ? x->sub[i] : 0, i};
    qsort(keys, (size_t)x->nitem, sizeof *keys, ltm_key_cmp);
    for (int64_t i = 0; !s && i + 1 < x->nitem; i++)
        if (!ltm_key_cmp(&keys[i], &keys[i + 1]))
            s = gm_err_set(e, GMSS_E_FORMAT,
                           "spacecraft_ltm: %s: subcase %d: %s element %d "
                           "(sub-location %d) appears twice",
                           path, subcase, x->etype, keys[i].eid, keys[i].sub);
    double sc = -1.0 / st->c->ltm_accel; /* inertial loads -M phi_R a */
    for (int64_t i = 0; !s && i < r->nitem; i++) {
        ltm_key q = {r->eid[i], r->sub ? r->sub[i] : 0, 0};
        const ltm_key *h = bsearch(&q, keys, (size_t)x->nitem, sizeof *keys,
                                   ltm_key_cmp);
        if (!h) {
            s = gm_err_set(e, GMSS_E_FORMAT,
                           "spacecraft_ltm: %s: subcase %d: %s element %d "
                           "(sub-location %d) of the modal results in %s is "
                           "not in the static results",
                           path, subcase, r->etype, q.eid, q.sub,
                           st->c->spacecraft_modes);
            break;
        }
        for (int32_t k = 0; k < r->ncomp; k++) {
            if (cmap[k] < 0)
                continue;
            double v = x->value[(size_t)h->item * (size_t)x->ncomp +
                                (size_t)cmap[k]];
            if (!isfinite(v)) {
                s = gm_err_set(e, GMSS_E_NUMERIC,
                               "spacecraft_ltm: %s: subcase %d: %s element "
                               "%d component %s is %g (a static result must "
                               "be finite)",
                               path, subcase, r->etype, q.eid, r->comp[k], v);
                break;
            }
            ltm[(size_t)i * (size_t)r->ncomp + (size_t)k + nrow * (size_t)a] =
                sc * v;
        }
    }
    free(cmap);
    free(keys);
    return s;
}

/* [inputs] spacecraft_ltm: the static element results of the cantilevered
 * spacecraft under unit interface accelerations (a SOL 101 run, one static
 * subcase per interface component, the subcases of spacecraft_ltm_subcases)
 * matched to the modal element results of m by element type and kind,
 * element id and sub-location, component name (punch's V1..Vn by
 * position).  The file holds the response to the inertial loads
 * -M phi_R a of an interface acceleration a = spacecraft_ltm_accel in +
 * direction, so LTM_static = C_ab K_oo^-1 M phi_R (method §1.4, the sign of
 * sum_s C_ab phi_bs m_si / omega_s^2 in [J-43]) = -(file) / a.  A modal
 * block that no subcase has gets no correction (a warning); one some
 * subcases have and others not, a missing element, component or subcase
 * are errors naming the file, subcase and element. */
static int spacecraft_ltm(run_state *st, const gm_modeset *m, gm_err *e)
{
    const gm_job *c = st->c;
    gm_file f;
    gm_file_init(&f);
    gm_read_opts o;
    gm_read_opts_default(&o);
    o.want_results = 1;
    o.want_shapes = 0;
    o.want_matrices = 0;
    o.log = *st->log;
    o.threads = st->threads;
    int s = gm_read_any(c->spacecraft_ltm, &o, &f, e);
    if (s)
        return gm_err_prefix(e, "spacecraft_ltm: ");
    const gm_results *res = f.results;
    if (!res || res->nset < 1) {
        s = gm_err_set(e, GMSS_E_FORMAT,
                       "spacecraft_ltm: %s holds no static subcases (the "
                       "element results of a SOL 101 run under unit "
                       "interface accelerations, one subcase per interface "
                       "component)", c->spacecraft_ltm);
        gm_file_free(&f);
        return s;
    }
    const gm_resultset *rs[6];
    char have[160];
    size_t nh = 0;
    have[0] = '\0';
    for (int32_t k = 0; k < res->nset && nh + 16 < sizeof have; k++)
        nh += (size_t)snprintf(have + nh, sizeof have - nh, "%s%d",
                               k ? ", " : "", res->set[k].subcase);
    for (int a = 0; a < st->ni && !s; a++) {
        rs[a] = gm_results_find_set(res, c->ltm_subcases[a]);
        if (!rs[a])
            s = gm_err_set(e, GMSS_E_FORMAT,
                           "spacecraft_ltm: %s: no static subcase %d (for "
                           "interface component %s; the file's subcases: %s)",
                           c->spacecraft_ltm, c->ltm_subcases[a],
                           comp_names[st->icomp[a]], have);
    }
    int nb = m->nelemres, nmiss = 0;
    st->ltm_i = s ? NULL : gm_calloc_array((size_t)nb + 1, sizeof *st->ltm_i);
    if (!s && !st->ltm_i)
        s = gm_err_set(e, GMSS_E_NOMEM, "out of memory");
    st->ltm_nalloc = st->ltm_i ? nb : 0;
    for (int b = 0; b < nb && !s; b++) {
        const gm_elemres *r = &m->elemres[b];
        const gm_elemres *x0 = ltm_find_block(rs[0], r);
        for (int a = 1; a < st->ni && !s; a++)
            if (!ltm_find_block(rs[a], r) != !x0)
                s = gm_err_set(e, GMSS_E_FORMAT,
                               "spacecraft_ltm: %s: %s %s (%s) is in static "
                               "subcase %d but not in subcase %d",
                               c->spacecraft_ltm, r->etype, r->table,
                               r->kind == GM_RES_FORCE ? "forces"
                               : r->kind == GM_RES_STRESS ? "stresses"
                                                          : "strains",
                               x0 ? c->ltm_subcases[0] : c->ltm_subcases[a],
                               x0 ? c->ltm_subcases[a] : c->ltm_subcases[0]);
        if (s)
            break;
        if (!x0) {
            nmiss++;
            gm_logf(st->log, GMSS_LOG_WARNING,
                    "spacecraft_ltm: %s has no %s %s of the modal results "
                    "(%s): that block's member-load bounds carry no LTM "
                    "truncation correction",
                    c->spacecraft_ltm, r->etype,
                    r->kind == GM_RES_FORCE ? "forces"
                    : r->kind == GM_RES_STRESS ? "stresses" : "strains",
                    r->table);
            continue;
        }
        size_t nrow = (size_t)r->nitem * (size_t)r->ncomp;
        st->ltm_i[b] = gm_calloc_array(nrow * (size_t)st->ni + 1,
                                       sizeof(double));
        if (!st->ltm_i[b]) {
            s = gm_err_set(e, GMSS_E_NOMEM, "out of memory");
            break;
        }
        for (int a = 0; a < st->ni && !s; a++)
            s = ltm_fill(st, r, ltm_find_block(rs[a], r),
                         c->ltm_subcases[a], a, st->ltm_i[b], e);
    }
    /* the same model: grids both files place (OP2 GEOM1 / BGPDT, HDF5
       GRID) at the same point in the same system */
    double ext = 0;
    for (int32_t q = 0; q < st->scf.ngrid; q++)
        for (int k = 0; k < 3; k++)
            ext = fmax(ext, fabs(st->scf.grid[q].x[k]));
    for (int32_t g = 0; g < f.ngrid && !s; g++) {
        const gm_grid *a = &f.grid[g];
        for (int32_t q = 0; q < st->scf.ngrid && !s; q++) {
            const gm_grid *b = &st->scf.grid[q];
            if (b->id != a->id)
                continue;
            double d = 0;
            for (int k = 0; k < 3; k++)
                d = fmax(d, fabs(a->x[k] - b->x[k]));
            if (a->cp != b->cp || d > 1e-6 * fmax(ext, 1e-300))
                s = gm_err_set(e, GMSS_E_FORMAT,
                               "spacecraft_ltm: %s: grid %d is at (%.9g, "
                               "%.9g, %.9g) in system %d, but at (%.9g, "
                               "%.9g, %.9g) in system %d in %s: the LTM run "
                               "and the modal run are not the same model",
                               c->spacecraft_ltm, a->id, a->x[0], a->x[1],
                               a->x[2], a->cp, b->x[0], b->x[1], b->x[2],
                               b->cp, c->spacecraft_modes);
        }
    }
    /* the interface is fixed in a cantilevered static run: a moving
       interface grid means a different (free or differently supported)
       model */
    for (int a = 0; a < st->ni && !s; a++)
        for (int32_t g = 0; g < rs[a]->ngridres && !s; g++) {
            const gm_gridres *gr = &rs[a]->gridres[g];
            if (gr->quantity != GM_QTY_DISPLACEMENT)
                continue;
            for (int32_t p = 0; p < gr->npoint; p++)
                if (gr->point[p].id == c->interface_grid)
                    for (int q = 0; q < 6; q++)
                        if (gr->value[(size_t)p * 6 + q] != 0)
                            s = gm_err_set(
                                e, GMSS_E_FORMAT,
                                "spacecraft_ltm: %s: subcase %d: the "
                                "interface grid %d moves (%s = %g): the LTM "
                                "run must be cantilevered at the interface",
                                c->spacecraft_ltm, rs[a]->subcase,
                                c->interface_grid, comp_names[q],
                                gr->value[(size_t)p * 6 + q]);
        }
    if (!s) {
        st->ltm_nblk = nb - nmiss;
        st->ltm_nmiss = nmiss;
        char used[96];
        size_t nu = 0;
        used[0] = '\0';
        for (int a = 0; a < st->ni && nu + 16 < sizeof used; a++)
            nu += (size_t)snprintf(used + nu, sizeof used - nu, "%s%d",
                                   a ? "," : "", c->ltm_subcases[a]);
        gm_logf(st->log, GMSS_LOG_INFO,
                "truncation data: LTM_static from %s (static subcases %s for "
                "the interface components, each the response to the "
                "inertial loads of an interface acceleration %.6g): %d of %d "
                "element-result blocks", c->spacecraft_ltm, used,
                c->ltm_accel, nb - nmiss, nb);
    }
    gm_file_free(&f);
    if (s)
        ltm_free(st);
    return s;
}

/* Largest normalised difference accepted between the spacecraft's M_ii
 * and the modes file's grid point weight generator (OGPWG) moved to the
 * interface (core/scmodal scm_rigid_mass_diff: each entry over the root of
 * its two diagonal terms), the same 0.1 % the run allows between the K/M
 * mass and the table's. */
#define RUN_GPWG_TOL 1e-3

/* Method §1.2: M_ii must equal the mass properties about i; the modes
 * file's OGPWG (MO about its reference point, basic frame) is moved to the
 * interface grid, M_i = T^T MO T (scm_gpwg_move), and compared with the
 * M_ii the run uses (from K and M, else spacecraft_rigid_mass).  Needs the
 * interface grid (and the reference grid unless it is 0, the basic
 * origin) in the file's geometry with cp 0, and the interface grid's
 * shapes in cd 0 (MO is in the basic frame); otherwise a notice says why
 * it was not checked.  Above RUN_GPWG_TOL: a warning, or with
 * gpwg_check = error an error. */
static int spacecraft_gpwg(run_state *st, const gm_modeset *m, gm_err *e)
{
    const gm_job *c = st->c;
    const gm_gpwg *g = &st->scf.gpwg;
    if (c->gpwg_check == JOB_GPWG_OFF || !g->present) {
        jb_printf(&st->js, "\"gpwg\":{\"present\":%d,\"checked\":0},",
                  g->present ? 1 : 0);
        if (g->present)
            gm_logf(st->log, GMSS_LOG_INFO, "OGPWG of %s not compared with "
                    "M_ii (gpwg_check = off)", c->spacecraft_modes);
        return GMSS_OK;
    }
    const gm_grid *gi = NULL, *gr = NULL;
    for (int32_t k = 0; k < st->scf.ngrid; k++) {
        if (st->scf.grid[k].id == c->interface_grid)
            gi = &st->scf.grid[k];
        if (g->ref_point > 0 && st->scf.grid[k].id == g->ref_point)
            gr = &st->scf.grid[k];
    }
    int pi = gm_modeset_point_index(m, c->interface_grid);
    char why[256] = "";
    if (!gi)
        snprintf(why, sizeof why, "the interface grid %d is not in its "
                 "geometry", c->interface_grid);
    else if (g->ref_point > 0 && !gr)
        snprintf(why, sizeof why, "its reference point, grid %d, is not in "
                 "its geometry", (int)g->ref_point);
    else if (gi->cp != 0 || (gr && gr->cp != 0))
        snprintf(why, sizeof why, "grid %d is given in coordinate system "
                 "%d, not the basic system", gi->cp ? gi->id : gr->id,
                 gi->cp ? gi->cp : gr->cp);
    else if (g->ref_point < 0)
        snprintf(why, sizeof why, "reference point %d", (int)g->ref_point);
    else if (pi >= 0 && m->point[pi].cd > 0)
        snprintf(why, sizeof why, "the interface grid's output system is "
                 "%d, MO is in the basic frame", m->point[pi].cd);
    if (why[0]) {
        gm_logf(st->log, GMSS_LOG_NOTICE, "OGPWG of %s (reference point %d) "
                "not compared with M_ii: %s", c->spacecraft_modes,
                (int)g->ref_point, why);
        jb_printf(&st->js, "\"gpwg\":{\"present\":1,\"checked\":0,"
                  "\"reference_point\":%d},", (int)g->ref_point);
        return GMSS_OK;
    }
    const double origin[3] = {0, 0, 0};
    double Mg[36];
    scm_gpwg_move(g->mo, gr ? gr->x : origin, gi->x, Mg);
    /* issue 17: OGPWG is in the deck's input (weight) units; PARAM,WTMASS
       scales the mass the modes see ([job] wtmass) */
    for (int k = 0; k < 36; k++)
        Mg[k] *= c->wtmass;
    int32_t ia = 0, ib = 0;
    double d = scm_rigid_mass_diff(st->M_ii, Mg, &ia, &ib);
    int km = c->spacecraft_k && c->spacecraft_m;
    const char *src = km ? c->spacecraft_m : c->spacecraft_rigid_mass;
    double a = st->M_ii[ia + 6 * ib], b = Mg[ia + 6 * ib];
    gm_logf(st->log, GMSS_LOG_INFO,
            "OGPWG of %s (reference point %d) moved to the interface grid "
            "%d: mass %.9g; largest difference from M_ii (%s%s) %.3g of "
            "the diagonal at %s,%s (M_ii %.9g, OGPWG %.9g; tolerance %g)",
            c->spacecraft_modes, (int)g->ref_point, c->interface_grid, Mg[0],
            km ? "from K and M, " : "", src, d, comp_names[ia],
            comp_names[ib], a, b, RUN_GPWG_TOL);
    jb_printf(&st->js,
              "\"gpwg\":{\"present\":1,\"checked\":1,"
              "\"reference_point\":%d,\"M_ii_from\":\"%s\","
              "\"mass\":%.9g,\"max_rel_diff\":%.3e,\"entry\":[\"%s\","
              "\"%s\"],\"M_ii_entry\":%.9g,\"ogpwg_entry\":%.9g,"
              "\"tolerance\":%g},",
              (int)g->ref_point, km ? "K/M" : "table", Mg[0], d,
              comp_names[ia], comp_names[ib], a, b, RUN_GPWG_TOL);
    if (!(d <= RUN_GPWG_TOL)) {
        /* issue 17: a mass ratio of 1 / g of a unit system is a WTMASS */
        double ratio = st->M_ii[0] / Mg[0];
        for (int u = JOB_UNITS_SI; u <= JOB_UNITS_LBF_IN_S && Mg[0] > 0;
             u++) {
            double w = 1 / job_units_g((job_units)u);
            if (fabs(ratio - w) <= 1e-3 * w)
                gm_logf(st->log, GMSS_LOG_WARNING, "M_ii / OGPWG mass = "
                        "%.6g = 1 / %.7g (1 g in %s): the deck's masses are "
                        "weights scaled by PARAM,WTMASS; give [job] wtmass "
                        "= %.6g (now %g) so that the OGPWG is compared in "
                        "mass units", ratio * c->wtmass,
                        job_units_g((job_units)u), job_units_name(u),
                        ratio * c->wtmass, c->wtmass);
        }
        if (c->gpwg_check == JOB_GPWG_ERROR)
            return gm_err_set(e, GMSS_E_ARG,
                              "[inputs] gpwg_check = error: the spacecraft's "
                              "M_ii (%s) differs from the grid point weight "
                              "generator of %s (OGPWG, reference point %d, "
                              "moved to grid %d) by %.3g of the diagonal at "
                              "%s,%s: M_ii %.9g, OGPWG %.9g (tolerance %g; "
                              "mass %.9g vs %.9g)",
                              src, c->spacecraft_modes, (int)g->ref_point,
                              c->interface_grid, d, comp_names[ia],
                              comp_names[ib], a, b, RUN_GPWG_TOL, st->M_ii[0],
                              Mg[0]);
        gm_logf(st->log, GMSS_LOG_WARNING,
                "the spacecraft's M_ii (%s) differs from the grid point "
                "weight generator of %s (OGPWG, reference point %d, moved to "
                "grid %d) by %.3g of the diagonal at %s,%s: M_ii %.9g, "
                "OGPWG %.9g (tolerance %g; mass %.9g vs %.9g): the decks may "
                "not match",
                src, c->spacecraft_modes, (int)g->ref_point,
                c->interface_grid, d, comp_names[ia], comp_names[ib], a, b,
                RUN_GPWG_TOL, st->M_ii[0], Mg[0]);
    }
    return GMSS_OK;
}

static int load_spacecraft(run_state *st, gm_err *e)
{
    const gm_job *c = st->c;
    gm_read_opts o;
    gm_read_opts_default(&o);
    o.want_matrices = 0;
    o.subcase = c->spacecraft_subcase;
    o.log = *st->log;
    o.threads = st->threads;
    int s = gm_read_any(c->spacecraft_modes, &o, &st->scf, e);
    if (s)
        return gm_err_prefix(e, "spacecraft modes: ");
    gm_modeset *m = c->spacecraft_subcase
                        ? gm_file_find_set(&st->scf, c->spacecraft_subcase)
                        : (st->scf.nset ? &st->scf.set[0] : NULL);
    if (!m || m->nmode < 1 || !gm_modeset_has_shapes(m))
        return gm_err_set(e, GMSS_E_FORMAT,
                          "spacecraft modes: %s holds no mode shapes",
                          c->spacecraft_modes);
    if ((s = need_real_modes(m, "spacecraft modes", c->spacecraft_modes, e)))
        return s;
    /* scaled to unit modal mass in place below: double precision */
    if (gm_modeset_widen(m, e))
        return gm_err_prefix(e, "spacecraft modes: ");
    st->scm = m;
    int S = m->nmode;
    st->S = S;
    st->omega_s = gm_calloc_array((size_t)S, sizeof(double));
    st->xi_s = gm_calloc_array((size_t)S, sizeof(double));
    st->m_si = gm_calloc_array((size_t)S * 6, sizeof(double));
    if (!st->omega_s || !st->xi_s || !st->m_si)
        return gm_err_set(e, GMSS_E_NOMEM, "out of memory");

    gm_file tf;
    if ((s = read_table(c->spacecraft_table, "spacecraft table", &tf, e)))
        return s;
    const gm_table *t = &tf.series[0];
    int jm, jf, jz, jmi[6];
    int jg = col_index(t, "genmass");
    s = need_col(t, c->spacecraft_table, "mode", &jm, e);
    if (!s)
        s = need_col(t, c->spacecraft_table, "freq_hz", &jf, e);
    if (!s)
        s = need_col(t, c->spacecraft_table, "zeta", &jz, e);
    /* with K and M the participation factors come from them (method
       §1); the table's, when present, are compared */
    int km = c->spacecraft_k && c->spacecraft_m;
    st->have_tab_mpf = 0;
    if (!s && (!km || col_index(t, "m_T1") >= 0)) {
        s = need_mpf_cols(t, c->spacecraft_table, jmi, e);
        st->have_tab_mpf = !s;
    }
    for (int k = 0; k < S && !s; k++) {
        const double *row = NULL;
        for (int32_t r = 0; r < t->nrow && !row; r++)
            if ((int)t->data[(size_t)r * t->ncol + jm] == m->mode[k].id)
                row = t->data + (size_t)r * t->ncol;
        if (!row) {
            s = gm_err_set(e, GMSS_E_FORMAT,
                           "%s: no row for spacecraft mode %d",
                           c->spacecraft_table, m->mode[k].id);
            break;
        }
        double g = !isnan(m->mode[k].genmass) ? m->mode[k].genmass
                   : jg >= 0                   ? row[jg]
                                               : NAN;
        if (isnan(g) || !(g > 0)) {
            s = gm_err_set(e, GMSS_E_FORMAT,
                           "spacecraft mode %d: generalized mass %s (neither "
                           "%s nor %s gives one: shapes are never assumed "
                           "unit-mass)",
                           m->mode[k].id, isnan(g) ? "missing" : "not positive",
                           c->spacecraft_modes, c->spacecraft_table);
            break;
        }
        double f = row[jf];
        if (!(f > 0)) {
            s = gm_err_set(e, GMSS_E_FORMAT,
                           "%s: spacecraft mode %d frequency %g Hz must be "
                           "positive (cantilevered modes)",
                           c->spacecraft_table, m->mode[k].id, f);
            break;
        }
        double fm = m->mode[k].cycles;
        if (fm > 0 && fabs(fm - f) > 1e-5 * f) {
            s = gm_err_set(e, GMSS_E_FORMAT,
                           "spacecraft mode %d: %.9g Hz in %s but %.9g Hz in "
                           "%s",
                           m->mode[k].id, fm, c->spacecraft_modes, f,
                           c->spacecraft_table);
            break;
        }
        st->omega_s[k] = TWO_PI * f;
        st->xi_s[k] = row[jz];
        for (int i = 0; i < 6; i++)
            st->m_si[k + (size_t)S * i] = st->have_tab_mpf ? row[jmi[i]] : 0;
        /* unit modal mass: shapes and modal member forces scale together */
        if (fabs(g - 1.0) > 0) {
            double sc = 1.0 / sqrt(g);
            double *sh = m->shape + (size_t)k * m->npoint * 6;
            for (size_t j = 0; j < (size_t)m->npoint * 6; j++)
                sh[j] *= sc;
            for (int32_t b = 0; b < m->nelemres; b++) {
                gm_elemres *er = &m->elemres[b];
                double *v = er->value + (size_t)k * er->nitem * er->ncomp;
                for (size_t j = 0; j < (size_t)er->nitem * er->ncomp; j++)
                    v[j] *= sc;
            }
        }
    }
    gm_file_free(&tf);
    if (s)
        return s;
    st->have_tab_mass = c->spacecraft_rigid_mass != NULL;
    if (st->have_tab_mass &&
        (s = read_rigid_mass(c->spacecraft_rigid_mass,
                             "spacecraft rigid mass", st->M_ii, e)))
        return s;
    /* coordinate systems of the interface grid in the two decks (what the
       files say; -1 = the format does not say) */
    int pi = gm_modeset_point_index(m, c->interface_grid);
    if (pi >= 0 && m->point[pi].cd >= 0 && st->iface_cd_comp >= 0 &&
        m->point[pi].cd != st->iface_cd_comp)
        return gm_err_set(e, GMSS_E_FORMAT,
                          "interface grid %d: output coordinate system %d in "
                          "%s but %d in %s: the decks do not match (give both "
                          "in the same system)",
                          c->interface_grid, m->point[pi].cd,
                          c->spacecraft_modes, st->iface_cd_comp,
                          c->composite_modes);
    if (km && (s = spacecraft_km(st, m, e)))
        return gm_err_prefix(e, "spacecraft from K and M (method §1): ");
    if (!st->phi_R_pt && (s = spacecraft_rigid_geometry(st, m, e)))
        return s;
    if (c->spacecraft_ltm && (s = spacecraft_ltm(st, m, e)))
        return s;
    if ((s = spacecraft_gpwg(st, m, e)))
        return s;
    jb_printf(&st->js, "\"truncation_data\":{\"phi_R\":\"%s\",",
              st->phi_R_src ? st->phi_R_src : "none");
    if (st->ltm_i) {
        jb_str(&st->js, "ltm_static", c->spacecraft_ltm);
        jb_printf(&st->js, "\"ltm_subcases\":[");
        for (int a = 0; a < st->ni; a++)
            jb_printf(&st->js, "%s%d", a ? "," : "", c->ltm_subcases[a]);
        jb_printf(&st->js, "],\"ltm_accel\":%.9g,\"ltm_blocks\":%d,"
                  "\"ltm_blocks_missing\":%d},",
                  c->ltm_accel, st->ltm_nblk, st->ltm_nmiss);
    } else {
        jb_printf(&st->js, "\"ltm_static\":\"none\"},");
    }
    int nblk = m->nelemres;
    gm_logf(st->log, GMSS_LOG_INFO,
            "new spacecraft: %d cantilevered modes (%.4g .. %.4g Hz), %d "
            "points, %d element-result blocks, mass %.6g",
            S, st->omega_s[0] / TWO_PI, st->omega_s[S - 1] / TWO_PI,
            m->npoint, nblk, st->M_ii[0]);
    jb_printf(&st->js,
              "\"spacecraft\":{\"modes\":%d,\"points\":%d,\"element_blocks\":"
              "%d,\"mass\":%.9g},",
              S, m->npoint, nblk, st->M_ii[0]);
    return GMSS_OK;
}

/* Bound cases: forms x LV rules x SC rules, the job's tuning. */
static int make_cases(run_state *st, gm_err *e)
{
    static const struct {
        unsigned bit;
        gm_bound_form f;
    } forms[] = {{JOB_FORM_PAPER, GM_BFORM_PAPER},
                 {JOB_FORM_EXACT, GM_BFORM_EXACT},
                 {JOB_FORM_SRS_COUPLED, GM_BFORM_SRS_COUPLED}};
    static const struct {
        unsigned bit;
        gm_bound_comb r;
    } rules[] = {{JOB_COMBINE_ABS, GM_COMB_ABS},
                 {JOB_COMBINE_RSS, GM_COMB_RSS},
                 {JOB_COMBINE_WEIGHTED, GM_COMB_WEIGHTED},
                 {JOB_COMBINE_QS_RSS, GM_COMB_QSRSS}};
    gm_bound_tune tune = st->c->tuning == JOB_TUNING_GLOBAL  ? GM_TUNE_GLOBAL
                         : st->c->tuning == JOB_TUNING_LOCAL ? GM_TUNE_LOCAL
                                                             : GM_TUNE_NONE;
    st->ncase = 0;
    for (size_t a = 0; a < 3; a++) {
        if (!(st->c->forms & forms[a].bit))
            continue;
        for (size_t b = 0; b < 4; b++) {
            if (!(st->c->combine_lv & rules[b].bit))
                continue;
            for (size_t d = 0; d < 3; d++) {
                if (!(st->c->combine_sc & rules[d].bit))
                    continue;
                if (st->ncase >= GM_BOUND_MAX_CASES)
                    return gm_err_set(e, GMSS_E_LIMIT,
                                      "more than %d bound cases (forms x "
                                      "combination rules)",
                                      GM_BOUND_MAX_CASES);
                gm_bound_case *cs = &st->cases[st->ncase++];
                cs->form = forms[a].f;
                cs->tune = tune;
                cs->lv_rule = rules[b].r;
                cs->sc_rule = rules[d].r;
            }
        }
    }
    if (st->ncase == 0)
        return gm_err_set(e, GMSS_E_ARG, "no bound case: [bounds] form, "
                          "combine_lv and combine_sc select nothing");
    return GMSS_OK;
}

/* v0 = interface: the physical interface accelerations of the composite
 * analysis, u_i(t) = phi_ic qdd_c(t), and the composite modes they belong
 * to; v0n fitted so that their synthesised spectrum envelopes the given
 * one [R-30] (core/v0fit), then omega1 v0l = sqrt(sum_c (V_cl omega_c
 * v0c)^2) [R-31] with the composite rows of the recovery's V. */
static int v0_interface(run_state *st, double **w1v0_out, gm_err *e)
{
    const gm_job *c = st->c;
    int C = st->C, nt = st->nt, L = st->rec.L;
    double xs = c->srs_damping;
    if (c->srs_damping_spacecraft) {
        xs = st->xi_s[0];
        for (int q = 1; q < st->S; q++)
            if (st->xi_s[q] != xs)
                return gm_err_set(e, GMSS_E_ARG,
                                  "the spacecraft damping differs between "
                                  "modes (mode 1 %.6g, mode %d %.6g): give "
                                  "[srs] damping as a number",
                                  xs, q + 1, st->xi_s[q]);
    }
    int ni = st->ni;
    double *acc = gm_calloc_array((size_t)ni * nt, sizeof *acc);
    double *w1v0 = gm_calloc_array((size_t)L, sizeof *w1v0);
    if (!acc || !w1v0) {
        free(acc);
        free(w1v0);
        return gm_err_set(e, GMSS_E_NOMEM, "out of memory");
    }
    for (int k = 0; k < nt; k++)
        for (int q = 0; q < C; q++) {
            double a = st->qdd_c[q + (size_t)C * k];
            for (int i = 0; i < ni; i++)
                acc[i + (size_t)ni * k] +=
                    st->phi_ic_i[i + (size_t)ni * q] * a;
        }
    gm_v0fit_input in;
    memset(&in, 0, sizeof in);
    in.N = C;
    in.ni = ni;
    in.omega = st->omega_c;
    in.xi = st->xi_c;
    in.phi = st->phi_ic_i;
    in.nt = nt;
    in.dt = st->dt;
    in.acc = acc;
    in.xi_srs = xs;
    in.nthreads = st->threads;
    gm_v0fit f;
    int s = v0fit_run(&in, &f, e);
    free(acc);
    if (!s)
        s = v0fit_lv(C, st->omega_c, f.v0n, L, st->rec.V, st->rec.N, w1v0,
                     e);
    if (!s) {
        gm_logf(st->log, GMSS_LOG_INFO,
                "v0 = interface [R-30, R-31]: %d of %d composite modes "
                "fitted to the interface spectra (%d points, %.4g .. %.4g "
                "Hz, damping %.4g); rms log misfit %.3f before and %.3f "
                "after the envelope factor %.4f; synthesised / given "
                "spectrum %.4f .. %.4f",
                C - f.nfixed, C, ni * f.nfreq, f.f_hz[0],
                f.f_hz[f.nfreq - 1], xs, f.rms_log_ls, f.rms_log,
                f.envelope_scale, f.min_ratio, f.max_ratio);
        jb_printf(&st->js,
                  "\"v0_interface\":{\"modes_fitted\":%d,\"rms_log_ls\":"
                  "%.4g,\"rms_log\":%.4g,\"envelope_scale\":%.6g,"
                  "\"min_ratio\":%.6g,\"max_ratio\":%.6g},",
                  C - f.nfixed, f.rms_log_ls, f.rms_log, f.envelope_scale,
                  f.min_ratio, f.max_ratio);
    }
    v0fit_free(&f);
    if (s) {
        free(w1v0);
        return s;
    }
    *w1v0_out = w1v0;
    return GMSS_OK;
}

/* The coupled LV + new spacecraft description of the verification
 * transient (method §9).  Om: [L] a copy of the recovered frequencies with
 * the rigid-body modes (below [recovery] rigid_threshold_hz) set to
 * exactly 0 (issue 15: the static state splits them off as the steady
 * acceleration; a rigid mode at 1e-4 rad/s would be a huge static
 * deflection instead). */
static void coupled_desc(const run_state *st, double *Om, gm_tr_coupled *cp)
{
    const gm_recovery *r = &st->rec;
    for (int l = 0; l < r->L; l++)
        Om[l] = r->Omega[l] < TWO_PI * st->c->rigid_threshold_hz
                    ? 0.0 : r->Omega[l];
    memset(cp, 0, sizeof *cp);
    cp->S = (size_t)st->S;
    cp->L = (size_t)r->L;
    cp->ni = (size_t)st->ni;
    cp->omega_s = st->omega_s;
    cp->xi_s = st->xi_s;
    cp->m_si = st->m_si_i;
    cp->ldmsi = (size_t)st->S;
    cp->M_ii = st->M_ii_i;
    cp->Omega_l = Om;
    cp->xi_l = r->xi;
    cp->Psi = st->Psi_i;
    cp->ldpsi = (size_t)st->ni;
    cp->M0 = st->c->m0 == JOB_M0_ZERO ? NULL : st->M0_i;
    cp->start = st->start == GM_START_STATIC ? GM_TR_START_STATIC
                                             : GM_TR_START_REST;
}

/* Issue 15, an event that starts in a quasi-static state: the exact static
 * response of the coupled system under the initial loads F_l(0) added to
 * every case's bounds (core/bound.c bound_add_static; doc/bounds.md). */
static int bound_static_part(run_state *st, gm_bound_sc *sc, gm_err *e)
{
    const gm_recovery *r = &st->rec;
    int L = r->L, S = st->S, ni = st->ni;
    size_t N = (size_t)L + (size_t)S;
    double *Fl0 = gm_calloc_array((size_t)L, sizeof(double));
    double *Om = gm_calloc_array((size_t)L, sizeof(double));
    double *x0 = gm_calloc_array(N, sizeof(double));
    double *a0 = gm_calloc_array(N, sizeof(double));
    int s = GMSS_OK;
    if (!Fl0 || !Om || !x0 || !a0)
        s = gm_err_set(e, GMSS_E_NOMEM, "out of memory");
    gm_tr_coupled cp;
    double Rdd0[6] = {0, 0, 0, 0, 0, 0};
    if (!s) {
        recover_forcing(r, 1, st->F_c, Fl0); /* F_l(0) [R-24] */
        coupled_desc(st, Om, &cp);
        s = gm_tr_coupled_static(&cp, Fl0, x0, a0, e);
    }
    for (int i = 0; !s && i < ni; i++)
        for (int l = 0; l < L; l++)
            Rdd0[i] += st->Psi_i[i + (size_t)ni * l] * a0[l];
    double qmax = 0, mmax = 0;
    for (int q = 0; !s && q < S; q++)
        qmax = fmax(qmax, fabs(x0[L + q]));
    const gm_bound_diag *d = &st->diag;
    for (int k = 0; !s && k < d->ncase; k++) {
        gm_resultset *rs = st->res.nset >= d->ncase
                               ? &st->res.set[st->res.nset - d->ncase + k]
                               : NULL;
        double am = 0;
        s = bound_add_static(sc, st->c->truncation, x0 + L, Rdd0, rs,
                             &d->cd[k], &am, e);
        mmax = fmax(mmax, am);
    }
    if (!s) {
        char lb[256];
        size_t n = 0;
        for (int a = 0; a < ni && n < sizeof lb; a++)
            n += (size_t)snprintf(lb + n, sizeof lb - n, "%s%s %.4g",
                                  a ? ", " : "", comp_names[st->icomp[a]],
                                  Rdd0[a]);
        gm_logf(st->log, GMSS_LOG_INFO, "bounds, event %s: static part of "
                "the initial state added (|static| + dynamic bound of the "
                "change from it): steady interface acceleration %s; largest "
                "|q_s| %.4g, largest member load %.4g", st->ev->name, lb,
                qmax, mmax);
        jb_printf(&st->js, "\"static_part\":{\"interface_acc\":[");
        for (int a = 0; a < ni; a++)
            jb_printf(&st->js, "%s%.6g", a ? "," : "", Rdd0[a]);
        jb_printf(&st->js, "],\"q_s_max\":%.6g,\"member_max\":%.6g},",
                  qmax, mmax);
    }
    free(Fl0);
    free(Om);
    free(x0);
    free(a0);
    if (s)
        return gm_err_prefix(e, "bounds (event %s): static part of the "
                             "initial state: ", st->ev->name);
    return GMSS_OK;
}

static int stage_bound(run_state *st, gm_err *e)
{
    const gm_job *c = st->c;
    gm_bound_lv lv;
    memset(&lv, 0, sizeof lv);
    lv.L = st->rec.L;
    lv.ni = st->ni;
    lv.Omega = st->rec.Omega;
    lv.xi = st->rec.xi;
    lv.Psi = st->Psi_i;
    lv.M0 = c->m0 == JOB_M0_ZERO ? NULL : st->M0_i;
    lv.nt = st->nt;
    lv.dt = st->dt;
    lv.Qdd = st->Qdd;
    lv.ld_mode = 1;
    lv.ld_time = st->rec.L;
    /* issue 15: from a quasi-static start the dynamic bound acts on the
       change from the initial state, Qdd_l(t) - Qdd_l(0) (the impulse
       idealisation of v0 and the spectra start from rest); the static
       part is added after bound_run (bound_static_part) */
    double *dQdd = NULL;
    if (st->start == GM_START_STATIC) {
        size_t L = (size_t)st->rec.L, n = L * (size_t)st->nt;
        if (!(dQdd = gm_calloc_array(n, sizeof(double))))
            return gm_err_set(e, GMSS_E_NOMEM, "out of memory");
        for (size_t j = 0; j < n; j++)
            dQdd[j] = st->Qdd[j] - st->Qdd[j % L];
        lv.Qdd = dQdd;
    }
    gm_bound_sc sc;
    memset(&sc, 0, sizeof sc);
    sc.S = st->S;
    sc.ni = st->ni;
    sc.omega = st->omega_s;
    sc.xi = st->xi_s;
    sc.m_si = st->m_si_i;
    sc.M_ii = st->M_ii_i;
    sc.modes = st->scm;
    sc.phi_R_pt = st->phi_R_i;
    sc.ltm_static = (const double *const *)st->ltm_i;
    sc.grid = st->scf.grid;
    sc.ngrid = st->scf.ngrid;
    gm_bound_opts o;
    bound_opts_default(&o);
    o.rigid_hz = c->rigid_threshold_hz;
    if (st->ni < 6) {
        /* a component subset of a 3-D interface: the LV still has the
           composite's rigid-body modes (the recovery keeps their number),
           not ni of them */
        int nrc = 0;
        for (int k = 0; k < st->C; k++)
            nrc += st->omega_c[k] < TWO_PI * c->rigid_threshold_hz;
        o.rigid_expected = nrc;
    }
    o.xi_v0 = c->srs_damping_spacecraft ? -1.0 : c->srs_damping;
    o.v0_npts = c->srs_points;
    o.v0_pad_periods = c->srs_pad_periods; /* [srs] pad_periods, §3 */
    o.tune_lo = c->alpha_min;
    o.tune_hi = c->alpha_max;
    o.tune_step = c->alpha_step;
    o.local_tol = c->local_tolerance;
    if (c->weight >= 0) {
        o.w_lv.constant = c->weight;
        o.w_sc.constant = c->weight;
    } else if (st->nwr > 0) { /* W(f_l / f_s), over LV modes only */
        o.w_lv.n1 = st->nwr;
        o.w_lv.f1_hz = st->wr_ratio;
        o.w_lv.W = st->wr_W;
        o.w_lv.ratio = 1;
    }
    /* W_s(f_s) over spacecraft modes [R-40]: weights_sc, else the constant
       weights */
    if (c->weight_sc >= 0) {
        o.w_sc.constant = c->weight_sc;
    } else if (st->nws > 0) {
        o.w_sc.constant = 0;
        o.w_sc.n1 = st->nws;
        o.w_sc.f1_hz = st->ws_f;
        o.w_sc.W = st->ws_W;
    }
    if (c->v0 == JOB_V0_RIGID)
        o.v0_rule = GM_V0_AT_OMEGA;
    double *w1v0 = NULL;
    if (c->v0 == JOB_V0_INTERFACE) {
        int s0 = v0_interface(st, &w1v0, e);
        if (s0) {
            free(dQdd);
            return gm_err_prefix(e, "bounds (event %s): v0 = interface "
                                 "[R-30, R-31]: ", st->ev->name);
        }
        o.v0_rule = GM_V0_GIVEN;
        o.w1v0_given = w1v0;
    }
    o.want_members = st->scm->nelemres > 0;
    o.truncation = c->truncation;
    o.rdd_rule = c->interface_acc == JOB_IFACE_ACC_PEAK  ? GM_RDD_PEAK
                 : c->interface_acc == JOB_IFACE_ACC_MAX ? GM_RDD_MAX
                                                         : GM_RDD_J41;
    o.subcase0 = st->res.nset + 1;
    o.event = st->ev->name;
    o.max_threads = st->threads;
    o.log = *st->log;
    o.progress = bound_progress_bridge;
    o.progress_user = st;
    bound_diag_free(&st->diag);
    int s = bound_run(&lv, &sc, st->ncase, st->cases, &o, &st->res,
                      &st->diag, e);
    free(w1v0);
    free(dQdd);
    if (s && st->nwr > 0 && strstr(e->msg, "f_l/f_s"))
        gm_err_prefix(e, "[bounds] weights: table %s: ", c->weights_table);
    else if (s && st->nws > 0 && strstr(e->msg, "weight"))
        gm_err_prefix(e, "[bounds] weights_sc: table %s: ",
                      c->weights_sc_table);
    if (s)
        return gm_err_prefix(e, "bounds (event %s): ", st->ev->name);
    if (st->start == GM_START_STATIC && (s = bound_static_part(st, &sc, e)))
        return s;
    const gm_bound_diag *d = &st->diag;
    gm_logf(st->log, GMSS_LOG_INFO,
            "bounds, event %s: %d cases, %d LV modes (%d rigid) x %d "
            "spacecraft modes, %d interface components; effective mass "
            "%.1f %% (first) .. %.1f %% (last component)",
            st->ev->name, st->ncase, d->L, d->nrigid, d->S, d->ni,
            100 * d->eff_frac[0], 100 * d->eff_frac[d->ni - 1]);
    /* the interface acceleration of the truncation corrections (method
       §8): the [J-41] values and the peak of the M0-loaded interface
       acceleration sum_l Psi_il Qdd_l(t), per interface component */
    {
        static const char *const cn[6] = {"T1", "T2", "T3", "R1", "R2", "R3"};
        static const char *const rn[3] = {"j41", "peak", "max"};
        const double *ar[4] = {d->Rdd_rss, d->Rdd_abs, d->Rdd_peak,
                               d->Rdd_peak_t};
        static const char *const an[4] = {"j41_rss", "j41_abs", "peak_m0",
                                          "peak_m0_time"};
        jb_printf(&st->js, "\"interface_acc\":{\"rule\":\"%s\","
                  "\"components\":[", rn[c->interface_acc]);
        for (int a = 0; a < d->ni; a++)
            jb_printf(&st->js, "%s\"%s\"", a ? "," : "", cn[st->icomp[a]]);
        jb_printf(&st->js, "]");
        for (int q = 0; q < 4; q++) {
            jb_printf(&st->js, ",\"%s\":[", an[q]);
            for (int a = 0; a < d->ni; a++)
                jb_printf(&st->js, "%s%.6g", a ? "," : "", ar[q][a]);
            jb_printf(&st->js, "]");
        }
        jb_printf(&st->js, ",\"j41_below_peak\":[");
        for (int a = 0, n = 0; a < d->ni; a++)
            if (d->Rdd_below & (1 << a))
                jb_printf(&st->js, "%s\"%s\"", n++ ? "," : "",
                          cn[st->icomp[a]]);
        jb_printf(&st->js, "]},");
        char lb[512];
        size_t n = 0;
        for (int a = 0; a < d->ni && n < sizeof lb; a++)
            n += (size_t)snprintf(lb + n, sizeof lb - n, "%s%s %.4g / %.4g",
                                  a ? ", " : "", cn[st->icomp[a]],
                                  d->Rdd_rss[a], d->Rdd_peak[a]);
        gm_logf(st->log, GMSS_LOG_INFO,
                "bounds, event %s: interface acceleration of the truncation "
                "corrections: interface_acc = %s; [J-41] RSS / peak of the "
                "M0-loaded interface acceleration: %s", st->ev->name,
                rn[c->interface_acc], lb);
    }
    /* method §10 [R-10]: the mass ratio, from the LV's rigid-body modes */
    if (d->M_RR_src)
        gm_logf(st->log, GMSS_LOG_INFO, "bounds, event %s: mass ratio "
                "||M_ii||_F / ||M_RR||_F = %.4g (warning above %.2g; M_RR "
                "the LV's rigid mass about the interface from its %d "
                "rigid-body modes)", st->ev->name, d->mass_ratio,
                GM_BOUND_MASS_RATIO_WARN, d->nrigid);
    if (d->M_RR_src)
        jb_printf(&st->js, "\"mass_ratio\":%.6g,", d->mass_ratio);
    else
        jb_printf(&st->js, "\"mass_ratio\":null,");
    jb_printf(&st->js, "\"lv_rigid\":%d,\"cases\":[", d->nrigid);
    for (int k = 0; k < d->ncase; k++) {
        const gm_bound_case_diag *cd = &d->cd[k];
        double qmax = 0;
        for (int q = 0; q < d->S; q++)
            qmax = fmax(qmax, cd->Q_s[q]);
        jb_printf(&st->js,
                  "%s{\"form\":\"%s\",\"lv\":\"%s\",\"sc\":\"%s\","
                  "\"tuning\":\"%s\",\"alpha\":%.6g,\"max_Q_s\":%.6g,"
                  "\"trunc_acc_max\":%.6g,\"trunc_acc_rel\":%.6g,"
                  "\"trunc_load_max\":%.6g,\"trunc_load_rel\":%.6g,"
                  "\"Q_s\":[",
                  k ? "," : "", bound_form_name(cd->cs.form),
                  bound_comb_name(cd->cs.lv_rule),
                  bound_comb_name(cd->cs.sc_rule),
                  bound_tune_name(cd->cs.tune), cd->alpha, qmax,
                  cd->trunc_acc_max, cd->trunc_acc_rel, cd->trunc_load_max,
                  cd->trunc_load_rel);
        for (int q = 0; q < d->S; q++)
            jb_printf(&st->js, "%s%.9g", q ? "," : "", cd->Q_s[q]);
        jb_printf(&st->js, "]");
        if (st->ref_qs) {
            /* conservatism: bound / exact coupled-transient peak of q_s */
            double *ratio = gm_calloc_array((size_t)d->S, sizeof(double));
            int n = 0;
            for (int q = 0; ratio && q < d->S; q++)
                if (st->ref_qs[q] > 0)
                    ratio[n++] = cd->Q_s[q] / st->ref_qs[q];
            if (n > 0) {
                /* sort for min / median / max */
                for (int a = 1; a < n; a++)
                    for (int b = a; b > 0 && ratio[b] < ratio[b - 1]; b--) {
                        double tmp = ratio[b];
                        ratio[b] = ratio[b - 1];
                        ratio[b - 1] = tmp;
                    }
                int below = 0;
                for (int a = 0; a < n; a++)
                    below += ratio[a] < 1.0;
                jb_printf(&st->js,
                          ",\"ratio_to_transient\":{\"min\":%.4g,"
                          "\"median\":%.4g,\"max\":%.4g,\"below_1\":%d,"
                          "\"modes\":%d}",
                          ratio[0], ratio[n / 2], ratio[n - 1], below, n);
                gm_logf(st->log, GMSS_LOG_INFO,
                        "  %s / LV %s / SC %s: bound / exact transient peak "
                        "of q_s: min %.3g, median %.3g, max %.3g; %d of %d "
                        "modes below 1",
                        bound_form_name(cd->cs.form),
                        bound_comb_name(cd->cs.lv_rule),
                        bound_comb_name(cd->cs.sc_rule), ratio[0],
                        ratio[n / 2], ratio[n - 1], below, n);
            }
            free(ratio);
        }
        jb_printf(&st->js, "}");
    }
    jb_printf(&st->js, "],");
    return GMSS_OK;
}

static int load_ref_qs(run_state *st, gm_err *e)
{
    gm_file tf;
    int s = read_table(st->refs->qs_peaks, "reference q_s peaks", &tf, e);
    if (s)
        return s;
    const gm_table *t = &tf.series[0];
    int jm, jp;
    s = need_col(t, st->refs->qs_peaks, "mode", &jm, e);
    if (!s)
        s = need_col(t, st->refs->qs_peaks, "peak_abs_q", &jp, e);
    if (!s) {
        st->ref_qs = gm_calloc_array((size_t)st->S, sizeof(double));
        if (!st->ref_qs)
            s = gm_err_set(e, GMSS_E_NOMEM, "out of memory");
    }
    for (int k = 0; !s && k < st->S; k++)
        for (int32_t r = 0; r < t->nrow; r++)
            if ((int)t->data[(size_t)r * t->ncol + jm] == st->scm->mode[k].id)
                st->ref_qs[k] = t->data[(size_t)r * t->ncol + jp];
    gm_file_free(&tf);
    return s;
}


/* ---- verification: Chen-Garba-Wada reduced transient (method §9) -------- */

/* The CGW corrected interface accelerations from the recovered LV modes'
 * rigid-payload solution st->Qdd (core/cgw), logged and put in the verify
 * summary beside the exact coupled peaks peak_exact (same description cp). */
static int verify_cgw(run_state *st, const gm_tr_coupled *cp,
                      const double *peak_exact, gm_err *e)
{
    double pc[6] = {0, 0, 0, 0, 0, 0}, py[6] = {0, 0, 0, 0, 0, 0};
    double pcn[6] = {0, 0, 0, 0, 0, 0}, pyn[6] = {0, 0, 0, 0, 0, 0};
    gm_cgw_input in = {.dt = st->dt, .nt = (size_t)st->nt, .Qdd_l = st->Qdd,
                       .ldq = (size_t)st->rec.L};
    gm_cgw_outputs out = {.peak_xI_dd = pcn, .peak_yI_dd = pyn};
    int s = gm_cgw_run(cp, &in, &out, e);
    if (s)
        return gm_err_prefix(e, "CGW reduced transient (event %s): ",
                             st->ev->name);
    for (int a = 0; a < st->ni; a++) { /* 6 components, zero outside i */
        pc[st->icomp[a]] = pcn[a];
        py[st->icomp[a]] = pyn[a];
    }
    double worst = 0;
    for (int i = 0; i < 6; i++)
        if (peak_exact[i] > 0)
            worst = fmax(worst, fabs(pc[i] - peak_exact[i]) / peak_exact[i]);
    gm_logf(st->log, GMSS_LOG_INFO,
            "CGW reduced transient: interface acceleration peaks T1..R3 "
            "%.4g %.4g %.4g %.4g %.4g %.4g (largest difference from the "
            "exact coupled peaks %.2g %%; rigid-payload %.4g %.4g %.4g %.4g "
            "%.4g %.4g)",
            pc[0], pc[1], pc[2], pc[3], pc[4], pc[5], 100 * worst, py[0],
            py[1], py[2], py[3], py[4], py[5]);
    jb_printf(&st->js, "\"cgw\":{\"interface_accel_peak\":[");
    for (int i = 0; i < 6; i++)
        jb_printf(&st->js, "%s%.6g", i ? "," : "", pc[i]);
    jb_printf(&st->js, "],\"rigid_payload_interface_accel_peak\":[");
    for (int i = 0; i < 6; i++)
        jb_printf(&st->js, "%s%.6g", i ? "," : "", py[i]);
    jb_printf(&st->js, "],\"max_rel_diff_from_exact\":%.4g},", worst);
    return GMSS_OK;
}

/* ---- verification: exact coupled transient (method §9) ------------------ */

typedef struct ratio_item {
    double r;
    int s;
} ratio_item;

static int ratio_cmp(const void *a, const void *b)
{
    double x = ((const ratio_item *)a)->r, y = ((const ratio_item *)b)->r;
    return (x > y) - (x < y);
}

/* ---- conservatism per bounded quantity (issue 6) --------------------------
 * Every bounded item of a case (spacecraft modal coordinate, member-load
 * component, grid displacement and acceleration component) against the
 * peak of the same quantity in the exact coupled transient:
 *   q_s                      max_t |q_s(t)|
 *   member load (C_ab phi_bs) sum_s (C_ab phi_bs) q_s(t)   (kept modes;
 *                            with LTM_static and truncation on, minus
 *                            (LTM_static - sum_s C phi_s m_si/omega_s^2)
 *                            Psi Q''(t): the truncated modes' quasi-static
 *                            part, the quantity the corrected bound bounds)
 *   displacement             sum_s phi_bs q_s(t)           (relative to i)
 *   acceleration             sum_s phi_bs q_s''(t)         (relative to i:
 *                            the bound's own quantity when the run has no
 *                            truncation data, method §8); with them
 *                            (truncation on) the absolute acceleration
 *                            phi_bR Psi_il Q_l''(t) + sum_s phi_bs q_s''(t),
 *                            the quantity the corrected bound bounds
 * Items with no bound (NaN: non-linear components; label columns) are not
 * counted; an item whose exact peak is below VERIFY_NEGLIGIBLE x the largest
 * peak of its kind and component is counted as negligible, not as a ratio. */
enum { VK_QS = 0, VK_MEMBER = 1, VK_DISP = 2, VK_ACCEL = 3, VK_N = 4 };
static const char *const vk_name[VK_N] = {"q_s", "members", "displacements",
                                          "accelerations"};
#define VERIFY_NWORST 20
#define VERIFY_NEGLIGIBLE 1e-9
/* Largest output map p x (L + S) doubles the run builds (two of them). */
#define VERIFY_MAX_MAP 50000000.0

typedef struct vitem {
    double bound, peak, ratio;
    int32_t id, sub;   /* mode id / eid (sub) / grid id */
    int blk, comp;     /* element block, component index */
} vitem;

typedef struct vsum {
    int event, subcase, kind;
    gm_bound_case cs;
    double alpha;
    int n, below, negligible;
    double min, median, max;
    int nworst;
    vitem worst[VERIFY_NWORST];
} vsum;

static int vitem_cmp(const void *a, const void *b)
{
    double x = ((const vitem *)a)->ratio, y = ((const vitem *)b)->ratio;
    return (x > y) - (x < y);
}

/* Item label for the report and the JSON ("CBAR 3001 BM1A", "301 T2",
 * "mode 13"). */
static void vitem_label(const run_state *st, int kind, const vitem *it,
                        char *buf, size_t cap)
{
    if (kind == VK_QS)
        snprintf(buf, cap, "mode %d (%.4g Hz)", (int)it->id,
                 st->omega_s[it->blk] / TWO_PI);
    else if (kind == VK_MEMBER) {
        const gm_elemres *er = &st->scm->elemres[it->blk];
        if (it->sub)
            snprintf(buf, cap, "%s %d/%d %s", er->etype, (int)it->id,
                     (int)it->sub, er->comp[it->comp]);
        else
            snprintf(buf, cap, "%s %d %s", er->etype, (int)it->id,
                     er->comp[it->comp]);
    } else
        snprintf(buf, cap, "grid %d %s", (int)it->id, comp_names[it->comp]);
}

/* Summarise n items (sorted here) into a new vsum entry and its JSON. */
static int vsum_add(run_state *st, int ev, const gm_bound_case_diag *cd,
                    int subcase, int kind, vitem *it, int n, int negligible,
                    gm_err *e)
{
    vsum *p = realloc(st->vs, (size_t)(st->nvs + 1) * sizeof *p);
    if (!p)
        return gm_err_set(e, GMSS_E_NOMEM, "out of memory");
    st->vs = p;
    vsum *v = &st->vs[st->nvs++];
    memset(v, 0, sizeof *v);
    v->event = ev;
    v->subcase = subcase;
    v->kind = kind;
    v->cs = cd->cs;
    v->alpha = cd->alpha;
    v->n = n;
    v->negligible = negligible;
    v->min = v->median = v->max = NAN;
    qsort(it, (size_t)n, sizeof *it, vitem_cmp);
    for (int a = 0; a < n; a++)
        v->below += it[a].ratio < 1.0;
    if (n > 0) {
        v->min = it[0].ratio;
        v->median = it[n / 2].ratio; /* upper median for even n, as the
                                        q_s summary has always given it */
        v->max = it[n - 1].ratio;
    }
    v->nworst = n < VERIFY_NWORST ? n : VERIFY_NWORST;
    memcpy(v->worst, it, (size_t)v->nworst * sizeof *it);
    if (kind == VK_QS)
        return GMSS_OK; /* its JSON keeps the layout of the first version */
    jb_printf(&st->js, ",\"%s\":{\"items\":%d,\"below_1\":%d,"
              "\"negligible\":%d", vk_name[kind], n, v->below, negligible);
    if (n > 0) {
        jb_printf(&st->js, ",\"min\":%.4g,\"median\":%.4g,\"max\":%.4g,"
                  "\"worst\":[", v->min, v->median, v->max);
        for (int a = 0; a < v->nworst; a++) {
            char lab[96];
            vitem_label(st, kind, &it[a], lab, sizeof lab);
            jb_printf(&st->js, "%s{\"item\":\"%s\",\"bound\":%.6g,"
                      "\"peak\":%.6g,\"ratio\":%.4g}", a ? "," : "", lab,
                      it[a].bound, it[a].peak, it[a].ratio);
        }
        jb_printf(&st->js, "]");
    }
    jb_printf(&st->js, "}");
    return GMSS_OK;
}

/* The output rows of the exact transient: member-load components (linear
 * ones), then displacement and acceleration components of every point of
 * the spacecraft modeset.  Returns the row count; *Cx, *Ca p x (L+S)
 * (ld p), allocated here (NULL and 0 rows when the map would exceed
 * VERIFY_MAX_MAP: the caller warns). */
static int verify_maps(const run_state *st, size_t *p_out, size_t *nmem,
                       double **Cx, double **Ca, gm_err *e)
{
    const gm_modeset *m = st->scm;
    size_t L = (size_t)st->rec.L, S = (size_t)st->S, N = L + S;
    size_t nm = 0;
    for (int32_t b = 0; b < m->nelemres; b++)
        for (int32_t c = 0; c < m->elemres[b].ncomp; c++)
            if (bound_comp_nonlinear(m->elemres[b].comp[c]) == 0)
                nm += (size_t)m->elemres[b].nitem;
    size_t ng = gm_modeset_has_shapes(m) ? (size_t)m->npoint * 6 : 0;
    size_t p = nm + 2 * ng;
    *p_out = 0;
    *nmem = nm;
    *Cx = *Ca = NULL;
    if (p == 0 || (double)p * (double)N > VERIFY_MAX_MAP)
        return GMSS_OK;
    *Cx = gm_calloc_array(p * N, sizeof(double));
    *Ca = gm_calloc_array(p * N, sizeof(double));
    if (!*Cx || !*Ca) {
        free(*Cx);
        free(*Ca);
        *Cx = *Ca = NULL;
        return gm_err_set(e, GMSS_E_NOMEM, "verification: out of memory for "
                          "the %zu x %zu output maps", p, N);
    }
    size_t r = 0, ni = (size_t)st->ni;
    for (int32_t b = 0; b < m->nelemres; b++) {
        const gm_elemres *er = &m->elemres[b];
        size_t nrow = (size_t)er->nitem * (size_t)er->ncomp;
        const double *ltm =
            st->c->truncation && st->ltm_i ? st->ltm_i[b] : NULL;
        for (int64_t i = 0; i < er->nitem; i++)
            for (int32_t c = 0; c < er->ncomp; c++) {
                if (bound_comp_nonlinear(er->comp[c]) != 0)
                    continue;
                size_t row = (size_t)i * (size_t)er->ncomp + (size_t)c;
                for (size_t q = 0; q < S; q++) /* modal member force */
                    (*Cx)[r + p * (L + q)] = er->value[q * nrow + row];
                /* with LTM_static the quasi-static part of the truncated
                   modes (mode acceleration): q_s'' + omega_s^2 q_s =
                   -m_si R_i'' gives -(LTM_static - sum_s C phi_s m_si /
                   omega_s^2) R_i'', R_i'' = Psi Q'' — the quantity the
                   corrected bound bounds (method §8) */
                for (size_t a = 0; ltm && a < ni; a++) {
                    double rl = ltm[row + nrow * a];
                    for (size_t q = 0; q < S; q++)
                        rl -= er->value[q * nrow + row] *
                              st->m_si_i[q + S * a] /
                              (st->omega_s[q] * st->omega_s[q]);
                    for (size_t l = 0; l < L; l++)
                        (*Ca)[r + p * l] -= rl * st->Psi_i[a + ni * l];
                }
                r++;
            }
    }
    int absacc = st->c->truncation && st->phi_R_pt;
    for (size_t k = 0; k < ng; k++) {
        for (size_t q = 0; q < S; q++) {
            double ph = gm_shape_at(m, q * ng + k);
            (*Cx)[nm + k + p * (L + q)] = ph;       /* displacement */
            (*Ca)[nm + ng + k + p * (L + q)] = ph;  /* acceleration */
        }
        /* rigid-body part of the absolute acceleration: phi_bR u_i'' with
           u_i'' = Psi Q'' (Psi 6 x L, zero rows outside the interface) */
        for (size_t l = 0; absacc && l < L; l++) {
            double v = 0;
            for (int i = 0; i < 6; i++)
                v += st->phi_R_pt[k * 6 + (size_t)i] *
                     st->rec.Psi[(size_t)i + 6 * l];
            (*Ca)[nm + ng + k + p * l] = v;
        }
    }
    *p_out = p;
    return GMSS_OK;
}

/* Items of one case against the transient's peaks; JSON and vsum entries. */
static int verify_case_items(run_state *st, int ev, int k,
                             const gm_resultset *rs, size_t p, size_t nm,
                             const double *peak_y, gm_err *e)
{
    const gm_modeset *m = st->scm;
    const gm_bound_case_diag *cd = &st->diag.cd[k];
    size_t ng = (p - nm) / 2;
    vitem *it = gm_calloc_array(p > 0 ? p : 1, sizeof *it);
    double *gmax = gm_calloc_array(GM_MAX_COMPS, sizeof(double));
    if (!it || !gmax) {
        free(it);
        free(gmax);
        return gm_err_set(e, GMSS_E_NOMEM, "out of memory");
    }
    int s = GMSS_OK;
    /* member loads: rows in verify_maps order; bound blocks in the
       modeset's block order (bound.h) */
    if (nm > 0 && rs->nelemres == m->nelemres) {
        size_t r = 0;
        int n = 0, negl = 0;
        for (int32_t b = 0; b < m->nelemres; b++) {
            const gm_elemres *er = &m->elemres[b], *bb = &rs->elemres[b];
            int same = bb->nitem == er->nitem && bb->ncomp == er->ncomp;
            /* per component maxima of the peaks */
            for (int32_t c = 0; c < er->ncomp; c++)
                gmax[c] = 0;
            size_t r0 = r;
            for (int64_t i = 0; i < er->nitem; i++)
                for (int32_t c = 0; c < er->ncomp; c++)
                    if (bound_comp_nonlinear(er->comp[c]) == 0) {
                        gmax[c] = fmax(gmax[c], peak_y[r0]);
                        r0++;
                    }
            for (int64_t i = 0; i < er->nitem; i++)
                for (int32_t c = 0; c < er->ncomp; c++) {
                    if (bound_comp_nonlinear(er->comp[c]) != 0)
                        continue;
                    double pk = peak_y[r++];
                    double bd = same ? bb->value[(size_t)i * bb->ncomp + c]
                                     : NAN;
                    if (!isfinite(bd))
                        continue;
                    if (!(pk > VERIFY_NEGLIGIBLE * gmax[c])) {
                        negl++;
                        continue;
                    }
                    it[n++] = (vitem){bd, pk, bd / pk, er->eid[i],
                                      er->sub[i], b, c};
                }
        }
        s = vsum_add(st, ev, cd, rs->subcase, VK_MEMBER, it, n, negl, e);
    }
    /* grid displacements and accelerations */
    for (int kind = VK_DISP; !s && kind <= VK_ACCEL && ng > 0; kind++) {
        int qty = kind == VK_DISP ? GM_QTY_DISPLACEMENT : GM_QTY_ACCELERATION;
        const gm_gridres *g = NULL;
        for (int32_t j = 0; j < rs->ngridres; j++)
            if (rs->gridres[j].quantity == qty)
                g = &rs->gridres[j];
        if (!g)
            continue;
        const double *pk = peak_y + nm + (kind == VK_ACCEL ? ng : 0);
        double cmax[6] = {0, 0, 0, 0, 0, 0};
        for (size_t q = 0; q < ng; q++)
            cmax[q % 6] = fmax(cmax[q % 6], pk[q]);
        int n = 0, negl = 0;
        for (int32_t j = 0; j < g->npoint; j++) {
            int32_t pi = gm_modeset_point_index(m, g->point[j].id);
            if (pi < 0)
                continue;
            for (int c = 0; c < 6; c++) {
                double bd = g->value[(size_t)j * 6 + c];
                double y = pk[(size_t)pi * 6 + c];
                if (!isfinite(bd))
                    continue;
                if (!(y > VERIFY_NEGLIGIBLE * cmax[c])) {
                    negl++;
                    continue;
                }
                it[n++] = (vitem){bd, y, bd / y, g->point[j].id, 0, 0, c};
            }
        }
        s = vsum_add(st, ev, cd, rs->subcase, kind, it, n, negl, e);
    }
    free(it);
    free(gmax);
    return s;
}

static int stage_verify(run_state *st, gm_err *e)
{
    const gm_recovery *r = &st->rec;
    int L = r->L, S = st->S, nt = st->nt;
    double *F_l = gm_calloc_array((size_t)L * nt, sizeof(double));
    double *peak_q = gm_calloc_array((size_t)S, sizeof(double));
    double peak_Ri[6] = {0, 0, 0, 0, 0, 0}, peak_ni[6] = {0, 0, 0, 0, 0, 0};
    ratio_item *it = gm_calloc_array((size_t)S, sizeof(ratio_item));
    if (!F_l || !peak_q || !it) {
        free(F_l);
        free(peak_q);
        free(it);
        return gm_err_set(e, GMSS_E_NOMEM, "out of memory");
    }
    recover_forcing(r, nt, st->F_c, F_l); /* [R-24] */
    /* conservatism of member loads, displacements, accelerations (issue 6):
       their exact peaks through output maps of the coupled coordinates */
    size_t vp = 0, vnm = 0;
    double *vCx = NULL, *vCa = NULL, *vpeak = NULL;
    int s = verify_maps(st, &vp, &vnm, &vCx, &vCa, e);
    if (!s && vp > 0 && !(vpeak = gm_calloc_array(vp, sizeof(double))))
        s = gm_err_set(e, GMSS_E_NOMEM, "out of memory");
    if (s) {
        free(F_l);
        free(peak_q);
        free(it);
        free(vCx);
        free(vCa);
        return s;
    }
    if (vp == 0 && (st->scm->nelemres > 0 || gm_modeset_has_shapes(st->scm)))
        gm_logf(st->log, GMSS_LOG_WARNING,
                "verification: member loads and grid responses not compared "
                "(the output map would exceed %.0f values); q_s only",
                VERIFY_MAX_MAP);
    gm_tr_outputs phys;
    memset(&phys, 0, sizeof phys);
    phys.p = vp;
    phys.Cx = vCx;
    phys.Ca = vCa;
    phys.ldc = vp;
    phys.peak_y = vpeak;
    gm_tr_coupled cp;
    memset(&cp, 0, sizeof cp);
    cp.S = (size_t)S;
    cp.L = (size_t)L;
    cp.ni = (size_t)st->ni;
    cp.omega_s = st->omega_s;
    cp.xi_s = st->xi_s;
    cp.m_si = st->m_si_i;
    cp.ldmsi = (size_t)S;
    cp.M_ii = st->M_ii_i;
    cp.Omega_l = r->Omega;
    cp.xi_l = r->xi;
    cp.Psi = st->Psi_i;
    cp.ldpsi = (size_t)st->ni;
    cp.M0 = st->c->m0 == JOB_M0_ZERO ? NULL : st->M0_i;
    s = span_progress(st, "exact coupled transient", 0.0, e);
    /* issue 15: a quasi-static start begins in the coupled system's static
       equilibrium under F_l(0), the new spacecraft included */
    double *Om0 = NULL;
    if (!s && st->start == GM_START_STATIC) {
        if (!(Om0 = gm_calloc_array((size_t)L, sizeof(double))))
            s = gm_err_set(e, GMSS_E_NOMEM, "out of memory");
        else
            coupled_desc(st, Om0, &cp);
    }
    if (!s)
        s = gm_tr_coupled_run(&cp, st->dt, (size_t)nt, F_l, (size_t)L, NULL,
                              peak_q, NULL, NULL, peak_ni, vp ? &phys : NULL,
                              e);
    for (int a = 0; a < st->ni; a++) /* 6 components, zero outside i */
        peak_Ri[st->icomp[a]] = peak_ni[a];
    free(F_l);
    free(vCx);
    free(vCa);
    if (s) {
        free(peak_q);
        free(it);
        free(vpeak);
        free(Om0);
        return gm_err_prefix(e, "verification transient (event %s): ",
                             st->ev->name);
    }
    int ev_index = (int)(st->ev - st->c->events);
    gm_logf(st->log, GMSS_LOG_INFO,
            "exact coupled transient (%d LV + %d spacecraft modes, %d "
            "steps, from %s): interface acceleration peaks T1..R3 %.4g "
            "%.4g %.4g %.4g %.4g %.4g",
            L, S, nt,
            st->start == GM_START_STATIC
                ? "the static equilibrium under the initial loads"
                : "rest",
            peak_Ri[0], peak_Ri[1], peak_Ri[2], peak_Ri[3],
            peak_Ri[4], peak_Ri[5]);
    jb_printf(&st->js, "\"verify\":{\"start\":\"%s\","
              "\"interface_accel_peak\":[",
              recover_start_name(st->start));
    for (int i = 0; i < 6; i++)
        jb_printf(&st->js, "%s%.6g", i ? "," : "", peak_Ri[i]);
    jb_printf(&st->js, "],");
    if (st->start == GM_START_STATIC)
        gm_logf(st->log, GMSS_LOG_WARNING, "event %s: the Chen-Garba-Wada "
                "reduced transient (core/cgw) starts from rest: for this "
                "event, which starts from a quasi-static state, its "
                "interface accelerations are not comparable (the exact "
                "coupled transient above starts in the static equilibrium)",
                st->ev->name);
    s = span_progress(st, "reduced transient (CGW)", 0.6, e);
    if (!s)
        s = verify_cgw(st, &cp, peak_Ri, e);
    free(Om0); /* cp.Omega_l of a static start: used up to here */
    if (s) {
        free(peak_q);
        free(it);
        free(vpeak);
        return s;
    }
    jb_printf(&st->js, "\"cases\":[");
    const gm_bound_diag *d = &st->diag;
    for (int k = 0; k < d->ncase; k++) {
        const gm_bound_case_diag *cd = &d->cd[k];
        int n = 0;
        span_progress(st, "comparing", 0.8 + 0.2 * k / d->ncase, e);
        for (int q = 0; q < S; q++)
            if (peak_q[q] > 0) {
                it[n].r = cd->Q_s[q] / peak_q[q];
                it[n].s = q;
                n++;
            }
        qsort(it, (size_t)n, sizeof *it, ratio_cmp);
        int below = 0;
        for (int a = 0; a < n; a++)
            below += it[a].r < 1.0;
        jb_printf(&st->js,
                  "%s{\"form\":\"%s\",\"lv\":\"%s\",\"sc\":\"%s\","
                  "\"tuning\":\"%s\",\"modes\":%d,\"below_1\":%d",
                  k ? "," : "", bound_form_name(cd->cs.form),
                  bound_comb_name(cd->cs.lv_rule),
                  bound_comb_name(cd->cs.sc_rule),
                  bound_tune_name(cd->cs.tune), n, below);
        if (n > 0) {
            jb_printf(&st->js,
                      ",\"min\":%.4g,\"median\":%.4g,\"max\":%.4g,"
                      "\"worst\":[",
                      it[0].r, it[n / 2].r, it[n - 1].r);
            for (int a = 0; a < n && a < 20; a++)
                jb_printf(&st->js, "%s{\"mode\":%d,\"hz\":%.6g,\"ratio\":%.4g}",
                          a ? "," : "", st->scm->mode[it[a].s].id,
                          st->omega_s[it[a].s] / TWO_PI, it[a].r);
            jb_printf(&st->js, "]");
            gm_logf(st->log, GMSS_LOG_INFO,
                    "  verify %s / LV %s / SC %s: bound / exact coupled "
                    "transient peak of q_s: min %.3g (mode %d), median "
                    "%.3g, max %.3g; %d of %d modes below 1",
                    bound_form_name(cd->cs.form),
                    bound_comb_name(cd->cs.lv_rule),
                    bound_comb_name(cd->cs.sc_rule), it[0].r,
                    st->scm->mode[it[0].s].id, it[n / 2].r, it[n - 1].r,
                    below, n);
        }
        /* issue 6: every bounded quantity of the case */
        const gm_resultset *rs =
            st->res.nset >= d->ncase ? &st->res.set[st->res.nset - d->ncase + k]
                                     : NULL;
        int j0 = st->nvs;
        vitem *vq = gm_calloc_array((size_t)S, sizeof *vq);
        if (!vq)
            s = gm_err_set(e, GMSS_E_NOMEM, "out of memory");
        for (int a = 0; !s && a < n; a++)
            vq[a] = (vitem){cd->Q_s[it[a].s], peak_q[it[a].s], it[a].r,
                            st->scm->mode[it[a].s].id, 0, it[a].s, 0};
        if (!s)
            s = vsum_add(st, ev_index, cd, rs ? rs->subcase : 0, VK_QS, vq,
                         n, S - n, e);
        free(vq);
        if (!s && rs && vp > 0)
            s = verify_case_items(st, ev_index, k, rs, vp, vnm, vpeak, e);
        if (!s)
            for (int j = j0; j < st->nvs; j++)
                if (st->vs[j].kind != VK_QS && st->vs[j].n > 0)
                    gm_logf(st->log, GMSS_LOG_INFO,
                            "  verify %s / LV %s / SC %s: %s: min %.3g, "
                            "median %.3g, max %.3g; %d of %d below 1",
                            bound_form_name(cd->cs.form),
                            bound_comb_name(cd->cs.lv_rule),
                            bound_comb_name(cd->cs.sc_rule),
                            vk_name[st->vs[j].kind], st->vs[j].min,
                            st->vs[j].median, st->vs[j].max, st->vs[j].below,
                            st->vs[j].n);
        jb_printf(&st->js, "}");
        if (s)
            break;
    }
    jb_printf(&st->js, "]},");
    free(peak_q);
    free(it);
    free(vpeak);
    return s;
}

/* ---- outputs ------------------------------------------------------------------ */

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
static const char *ulab(const run_state *st, job_dim d)
{
    const char *u = job_unit(st->c->units, d);
    return u ? u : "model units";
}

/* Modal coordinates of unit-generalised-mass modes: q in mass^(1/2)
 * length, so Qdd in mass^(1/2) length / s^2 (method section 0). */
static void modal_unit(const run_state *st, job_dim d, char *buf, size_t cap)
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
static void result_titles(run_state *st)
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
    int s = out_path(st, suffix, final, sizeof final, e);
    if (!s)
        s = out_reserve(st, final, tmp, sizeof tmp, e);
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
static int table_and_csv(gm_report *r, run_state *st, const char *tag,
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
    modal_unit(st, JOB_DIM_ACCELERATION, u_acc, sizeof u_acc);
    modal_unit(st, JOB_DIM_VELOCITY, u_vel, sizeof u_vel);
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

/* Name of the term in pair-matrix column l (bound.h: the rigid-body
 * subspace and each degenerate cluster are one term): "rigid body",
 * "<prefix>7+8 (4.29 Hz, degenerate)" or "<prefix>l (f Hz)". */
static void lv_term_name(const run_state *st, int l, const char *prefix,
                         char *buf, size_t cap)
{
    const gm_bound_diag *d = &st->diag;
    if (l == d->rigid_col) {
        snprintf(buf, cap, "rigid body");
        return;
    }
    int n = 0;
    size_t k = (size_t)snprintf(buf, cap, "%s", prefix);
    for (int j = 0; j < d->L && k < cap; j++)
        if (d->term_col[j] == l)
            k += (size_t)snprintf(buf + k, cap - k, "%s%d", n++ ? "+" : "",
                                  j + 1);
    if (k < cap)
        snprintf(buf + k, cap - k, " (%.4g Hz%s)", st->rec.Omega[l] / TWO_PI,
                 n > 1 ? ", degenerate" : "");
}

/* "<prefix>l (f Hz), share %" of spacecraft mode s's dominant LV term
 * (§10; "rigid body, share %" for the rigid-body subspace), or "-" when
 * s < 0 or it has none. */
static void dominant_lv_text(const run_state *st,
                             const gm_bound_case_diag *cd, int s,
                             const char *prefix, char *buf, size_t cap)
{
    int l = s >= 0 ? cd->dom_l[s * GM_BOUND_NDOM] : -1;
    if (l >= 0) {
        char nm[96];
        lv_term_name(st, l, prefix, nm, sizeof nm);
        snprintf(buf, cap, "%s, %.0f %%", nm,
                 100 * cd->dom_frac[s * GM_BOUND_NDOM]);
    } else
        snprintf(buf, cap, "-");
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
        dominant_lv_text(st, cd, smax, "LV mode ", buf, cap);
    }
    return 0;
}

/* cells of the conservatism tables (issue 6) */
typedef struct vs_rows {
    const run_state *st;
    int j0, nworst_of; /* worst table: the vsum entry, -1 for the summary */
    int rows[VK_N * VERIFY_NWORST][2]; /* (vsum index, item) */
} vs_rows;

static int vs_cell(void *user, size_t row, size_t col, char *buf, size_t cap)
{
    const vs_rows *vr = user;
    const run_state *st = vr->st;
    if (vr->nworst_of < 0) {
        const vsum *v = &st->vs[row];
        switch (col) {
        case 0:
            snprintf(buf, cap, "%s", st->c->events[v->event].name);
            break;
        case 1:
            snprintf(buf, cap, "%s / LV %s / SC %s / %s %.4g",
                     bound_form_name(v->cs.form),
                     bound_comb_name(v->cs.lv_rule),
                     bound_comb_name(v->cs.sc_rule),
                     bound_tune_name(v->cs.tune), v->alpha);
            break;
        case 2: snprintf(buf, cap, "%s", vk_name[v->kind]); break;
        case 3: snprintf(buf, cap, "%d", v->n); break;
        case 4:
            snprintf(buf, cap, "%d", v->below);
            return v->below > 0 ? REPORT_CELL_BAD : 0;
        case 5:
            snprintf(buf, cap, "%.4g", v->min);
            return v->n > 0 && v->min < 1 ? REPORT_CELL_BAD : 0;
        case 6: snprintf(buf, cap, "%.4g", v->median); break;
        case 7: snprintf(buf, cap, "%.4g", v->max); break;
        default:
            if (v->nworst > 0)
                vitem_label(st, v->kind, &v->worst[0], buf, cap);
            else
                snprintf(buf, cap, "-");
        }
        return 0;
    }
    const vsum *v = &st->vs[vr->rows[row][0]];
    const vitem *it = &v->worst[vr->rows[row][1]];
    switch (col) {
    case 0: snprintf(buf, cap, "%s", vk_name[v->kind]); break;
    case 1: vitem_label(st, v->kind, it, buf, cap); break;
    case 2: snprintf(buf, cap, "%.5g", it->bound); break;
    case 3: snprintf(buf, cap, "%.5g", it->peak); break;
    default:
        snprintf(buf, cap, "%.4g", it->ratio);
        return it->ratio < 1 ? REPORT_CELL_BAD : 0; /* not a bound */
    }
    return 0;
}

static int report_conservatism(gm_report *r, run_state *st, gm_err *e)
{
    int s = report_section(r, "Conservatism: bound / exact coupled transient "
                           "peak", e);
    /* every ratio below 1 is not a bound: counted in the warnings at the
       top and red in the tables below (issue 19) */
    long nbelow = 0, ncmp = 0;
    int nrows = 0;
    for (int j = 0; j < st->nvs; j++) {
        nbelow += st->vs[j].below;
        ncmp += st->vs[j].n;
        nrows += st->vs[j].below > 0;
    }
    if (!s && nbelow > 0) {
        char w[320];
        snprintf(w, sizeof w, "%ld of %ld compared items have bound / exact "
                 "peak < 1: NOT bounds (in %d case-quantity rows; shown in "
                 "red in the conservatism tables)", nbelow, ncmp, nrows);
        s = report_warning(r, w, e);
    }
    char acc[320];
    if (st->phi_R_src)
        snprintf(acc, sizeof acc, "accelerations phi_R Psi Q'' + sum_s "
                 "phi_bs q_s''(t), absolute like the bounds (the rigid-body "
                 "motion phi_R from %s, so the bounds carry the truncation "
                 "correction of method section 8)", st->phi_R_src);
    else
        snprintf(acc, sizeof acc, "accelerations sum_s phi_bs q_s''(t), "
                 "relative to the interface like the bounds (no truncation "
                 "data in the run: the spacecraft file has no grid geometry "
                 "and no K/M was given)");
    char para[2400];
    snprintf(para, sizeof para,
        "For every bounded quantity, the bound over the peak of the same "
        "quantity in the exact coupled transient of the new spacecraft on the "
        "recovered LV (method section 9, no small-mass approximation, exact "
        "first-order-hold integration, same forcing): spacecraft modal "
        "coordinates q_s; member-load components sum_s (C_ab phi_bs) q_s(t) "
        "over the kept modes%s; grid displacements sum_s phi_bs q_s(t) relative "
        "to the interface; %s.  A ratio below 1 means the bound is NOT a bound "
        "for that item.  Items whose exact peak is below 1e-9 of the largest "
        "of their kind and component are left out as negligible; components "
        "without a bound (non-linear, labels) are not counted.  The median is "
        "the upper one for even counts.",
        st->ltm_i && st->c->truncation
            ? " minus (LTM_static - sum_s C_ab phi_bs m_si / omega_s^2) "
              "Psi Q''(t), the quasi-static part of the truncated modes "
              "(LTM_static from [inputs] spacecraft_ltm, so the bounds carry "
              "the member-load truncation correction of method section 8)"
            : "",
        acc);
    if (!s)
        s = report_paragraph(r, para, e);
    vs_rows *vr = calloc(1, sizeof *vr);
    if (!s && !vr)
        s = gm_err_set(e, GMSS_E_NOMEM, "out of memory");
    if (!s) {
        static const char *const head[9] = {
            "event", "case", "quantity", "items", "below 1", "min (1)",
            "median (1)", "max (1)", "worst item"};
        vr->st = st;
        vr->nworst_of = -1;
        s = table_and_csv(r, st, "conservatism",
                          "bound / exact peak per case and quantity", 9,
                          head, (size_t)st->nvs, vs_cell, vr, e);
    }
    /* one table of the 20 worst items per quantity for every case */
    for (int j = 0; !s && j < st->nvs;) {
        int j1 = j + 1;
        while (j1 < st->nvs && st->vs[j1].event == st->vs[j].event &&
               st->vs[j1].subcase == st->vs[j].subcase &&
               st->vs[j1].kind > st->vs[j1 - 1].kind)
            j1++;
        size_t n = 0;
        for (int q = j; q < j1 && q < j + VK_N; q++)
            for (int w = 0; w < st->vs[q].nworst; w++) {
                vr->rows[n][0] = q;
                vr->rows[n][1] = w;
                n++;
            }
        vr->nworst_of = j;
        char cap[256];
        const vsum *v = &st->vs[j];
        snprintf(cap, sizeof cap, "20 lowest ratios per quantity: event %s, "
                 "%s / LV %s / SC %s / tuning %s", st->c->events[v->event].name,
                 bound_form_name(v->cs.form), bound_comb_name(v->cs.lv_rule),
                 bound_comb_name(v->cs.sc_rule), bound_tune_name(v->cs.tune));
        static const char *const head2[5] = {
            "quantity", "item", "bound (units of the quantity)",
            "exact peak (same units)", "ratio (1)"};
        if (n > 0)
            s = report_table_fn(r, cap, 5, head2, n, vs_cell, vr, e);
        j = j1;
    }
    free(vr);
    return s;
}

/* ---- report: the largest response bounds and the pairs behind them ----
 * For the last event's cases: the REPORT_TOP largest member-load (force),
 * stress, displacement and acceleration bounds over every case, each with
 * the spacecraft mode whose term |T_s| Q_s carries most of it (its share
 * of sum_s |T_s| Q_s, or of the squares under the SC RSS rule) and that
 * mode's dominant LV mode (share of Q_s^2, §10).  T_s is the modal value
 * the bound combines: the member result of mode s, phi_s, omega_s^2 phi_s. */
#define REPORT_TOP 10
enum { RT_FORCE, RT_STRESS, RT_DISP, RT_ACC, RT_N };
static const char *const rt_title[RT_N] = {
    "Largest member-load bounds", "Largest stress bounds",
    "Largest displacement bounds", "Largest acceleration bounds"};

typedef struct rtop {
    double bound;
    int set;      /* index into st->res.set */
    int ccase;    /* index into st->diag.cd */
    int blk;      /* elemres block (members) */
    int64_t row;  /* item (members) or point (grids) */
    int comp;
    int qbest;    /* spacecraft mode with the largest term (-1 none) */
    double share; /* its share of the sum of terms (or of squares) */
} rtop;

typedef struct rtop_rows {
    const run_state *st;
    int kind;
    int n;
    rtop top[REPORT_TOP];
} rtop_rows;

static void rtop_offer(rtop_rows *t, const rtop *c)
{
    if (!(c->bound > 0) || !isfinite(c->bound))
        return;
    if (t->n == REPORT_TOP && c->bound <= t->top[REPORT_TOP - 1].bound)
        return;
    int k = t->n < REPORT_TOP ? t->n++ : REPORT_TOP - 1;
    while (k > 0 && t->top[k - 1].bound < c->bound) {
        t->top[k] = t->top[k - 1];
        k--;
    }
    t->top[k] = *c;
}

/* modal value T_s of a ranked quantity */
static double rtop_T(const run_state *st, int kind, const rtop *t, int q)
{
    const gm_modeset *m = st->scm;
    if (kind == RT_FORCE || kind == RT_STRESS) {
        const gm_elemres *er = &m->elemres[t->blk];
        size_t nrow = (size_t)er->nitem * (size_t)er->ncomp;
        return er->value[(size_t)q * nrow
                         + (size_t)t->row * (size_t)er->ncomp
                         + (size_t)t->comp];
    }
    double ph = gm_shape_at(m, ((size_t)q * (size_t)m->npoint
                                + (size_t)t->row) * 6 + (size_t)t->comp);
    return kind == RT_ACC ? st->omega_s[q] * st->omega_s[q] * ph : ph;
}

static int rtop_cell(void *user, size_t row, size_t col, char *buf,
                     size_t cap)
{
    const rtop_rows *rr = user;
    const run_state *st = rr->st;
    const rtop *t = &rr->top[row];
    const gm_bound_case_diag *cd = &st->diag.cd[t->ccase];
    int qbest = t->qbest;
    switch (col) {
    case 0:
        snprintf(buf, cap, "%s / LV %s / SC %s / %s %.4g",
                 bound_form_name(cd->cs.form),
                 bound_comb_name(cd->cs.lv_rule),
                 bound_comb_name(cd->cs.sc_rule),
                 bound_tune_name(cd->cs.tune), cd->alpha);
        break;
    case 1:
        if (rr->kind == RT_FORCE || rr->kind == RT_STRESS) {
            const gm_elemres *er =
                &st->res.set[t->set].elemres[t->blk];
            if (er->sub && er->sub[t->row])
                snprintf(buf, cap, "%s %d/%d %s", er->etype,
                         (int)er->eid[t->row], (int)er->sub[t->row],
                         er->comp[t->comp]);
            else
                snprintf(buf, cap, "%s %d %s", er->etype,
                         (int)er->eid[t->row], er->comp[t->comp]);
        } else
            snprintf(buf, cap, "grid %d %s",
                     (int)st->scm->point[t->row].id, comp_names[t->comp]);
        break;
    case 2:
        snprintf(buf, cap, "%.5g", t->bound);
        break;
    case 3:
        if (qbest >= 0)
            snprintf(buf, cap, "%d (%.4g Hz), %.0f %%", qbest + 1,
                     st->omega_s[qbest] / TWO_PI, 100 * t->share);
        else /* no mode moves it: the interface (truncation) term alone */
            snprintf(buf, cap, "none (interface term)");
        break;
    default:
        dominant_lv_text(st, cd, qbest, "", buf, cap);
    }
    return 0;
}

static int report_top_responses(gm_report *r, run_state *st, gm_err *e)
{
    const gm_bound_diag *d = &st->diag;
    const gm_modeset *m = st->scm;
    int set0 = st->res.nset - d->ncase;
    if (!m || d->ncase < 1 || set0 < 0)
        return GMSS_OK;
    rtop_rows *rr = calloc(RT_N, sizeof *rr);
    if (!rr)
        return gm_err_set(e, GMSS_E_NOMEM, "out of memory");
    for (int k = 0; k < RT_N; k++) {
        rr[k].st = st;
        rr[k].kind = k;
    }
    for (int cc = 0; cc < d->ncase; cc++) {
        const gm_resultset *rs = &st->res.set[set0 + cc];
        for (int b = 0; b < rs->nelemres && b < m->nelemres; b++) {
            const gm_elemres *er = &rs->elemres[b];
            const gm_elemres *mr = &m->elemres[b];
            if (er->nitem != mr->nitem || er->ncomp != mr->ncomp
                || strcmp(er->etype, mr->etype) != 0)
                continue; /* not the block it was bound from */
            int kind = er->kind == GM_RES_FORCE    ? RT_FORCE
                       : er->kind == GM_RES_STRESS ? RT_STRESS : -1;
            if (kind < 0)
                continue;
            for (int c = 0; c < er->ncomp; c++) {
                if (bound_comp_nonlinear(er->comp[c]))
                    continue;
                for (int64_t it = 0; it < er->nitem; it++) {
                    rtop t = {er->value[it * er->ncomp + c], set0 + cc, cc,
                              b, it, c, -1, 0};
                    rtop_offer(&rr[kind], &t);
                }
            }
        }
        for (int g = 0; g < rs->ngridres && gm_modeset_has_shapes(m); g++) {
            const gm_gridres *gr = &rs->gridres[g];
            int kind = gr->quantity == GM_QTY_DISPLACEMENT   ? RT_DISP
                       : gr->quantity == GM_QTY_ACCELERATION ? RT_ACC : -1;
            if (kind < 0)
                continue;
            for (int32_t p = 0; p < gr->npoint; p++) {
                int32_t ix = gm_modeset_point_index(m, gr->point[p].id);
                if (ix < 0)
                    continue;
                for (int c = 0; c < 6; c++) {
                    rtop t = {gr->value[(size_t)p * 6 + c], set0 + cc, cc,
                              -1, ix, c, -1, 0};
                    rtop_offer(&rr[kind], &t);
                }
            }
        }
    }
    /* the spacecraft mode behind each ranked row, once per row */
    for (int k = 0; k < RT_N; k++)
        for (int i = 0; i < rr[k].n; i++) {
            rtop *t = &rr[k].top[i];
            const gm_bound_case_diag *cd = &d->cd[t->ccase];
            int sq = cd->cs.sc_rule == GM_COMB_RSS;
            double sum = 0, best = 0;
            t->qbest = -1;
            for (int q = 0; q < st->S; q++) {
                double term = fabs(rtop_T(st, k, t, q)) * cd->Q_s[q];
                if (sq)
                    term *= term;
                sum += term;
                if (term > best) {
                    best = term;
                    t->qbest = q;
                }
            }
            t->share = sum > 0 ? best / sum : 0;
        }
    char cap[512];
    snprintf(cap, sizeof cap, "Each row: the bound, the spacecraft mode s "
             "whose term |T_s| Q_s carries the largest share of it (of the "
             "sum of the terms, or of their squares under the SC RSS rule; "
             "T_s is the mode's member result, phi_s or omega_s^2 phi_s), "
             "and the LV mode l with the largest share of that mode's "
             "Q_s^2.  Event %s, all %d cases; the full result sets are in "
             "the OP2, HDF5 and punch outputs.", st->ev ? st->ev->name : "",
             d->ncase);
    int s = report_section(r, "Largest response bounds and the pairs "
                           "behind them", e);
    if (!s)
        s = report_paragraph(r, cap, e);
    static const char *const rt_tag[RT_N] = {"top_member_loads",
                                             "top_stresses",
                                             "top_displacements",
                                             "top_accelerations"};
    for (int k = 0; k < RT_N && !s; k++) {
        if (rr[k].n == 0)
            continue;
        char bh[96];
        if (k == RT_FORCE)
            snprintf(bh, sizeof bh, "bound (%s; %s for moments)",
                     ulab(st, JOB_DIM_FORCE), ulab(st, JOB_DIM_MOMENT));
        else if (k == RT_STRESS)
            snprintf(bh, sizeof bh, "bound (%s)", ulab(st, JOB_DIM_STRESS));
        else if (k == RT_DISP)
            snprintf(bh, sizeof bh, "bound (%s; rad for R1..R3)",
                     ulab(st, JOB_DIM_LENGTH));
        else
            snprintf(bh, sizeof bh, "bound (%s; rad/s^2 for R1..R3)",
                     ulab(st, JOB_DIM_ACCELERATION));
        const char *const head[5] = {"case", "quantity", bh,
                                     "spacecraft mode s (share)",
                                     "LV mode l of that s (share)"};
        snprintf(cap, sizeof cap, "%s (top %d over the cases)", rt_title[k],
                 rr[k].n);
        s = table_and_csv(r, st, rt_tag[k], cap, 5, head, (size_t)rr[k].n,
                          rtop_cell, &rr[k], e);
    }
    free(rr);
    return s;
}

static int write_report(run_state *st, const char *path, gm_err *e)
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
                 ulab(st, JOB_DIM_MASS), ulab(st, JOB_DIM_INERTIA));
        const char *const head[3] = {"direction", mh,
                                     "effective mass, all modes %"};
        char store[6][3][48];
        const char *cells[18];
        /* eff_frac is per interface component a (ni of them), T1..R3 =
           st->icomp[a]: the components not in the interface have none */
        for (int i = 0; i < 6; i++) {
            int a = -1;
            for (int q = 0; q < d->ni; q++)
                if (st->icomp[q] == i)
                    a = q;
            snprintf(store[i][0], 48, "%s", comp_names[i]);
            snprintf(store[i][1], 48, "%.6g", st->M_ii[i + 6 * i]);
            if (a >= 0)
                snprintf(store[i][2], 48, "%.2f", 100 * d->eff_frac[a]);
            else
                snprintf(store[i][2], 48, "not in the interface");
            for (int j = 0; j < 3; j++)
                cells[i * 3 + j] = store[i][j];
        }
        s = report_table(r, "Rigid mass about the interface and the sum of "
                            "the modal effective masses",
                         3, head, 6, cells, e);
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
        modal_unit(st, JOB_DIM_ACCELERATION, mu, sizeof mu);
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
        report_series iser[6];
        char inames[6][32];
        int ni = 0;
        if (!s && isfinite(flo) && fhi > flo && st->nt > 1) {
            ia = gm_calloc_array((size_t)st->nt, sizeof(double));
            iy = gm_calloc_array((size_t)6 * NF, sizeof(double));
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
                        acc += st->rec.Psi[i + (size_t)6 * l] *
                               st->Qdd[l + (size_t)L * k];
                    ia[k] = acc;
                }
                int32_t nunder = 0;
                s = gm_srs(ia, st->nt, st->dt, npad, ifx, NF, xi,
                           GM_SRS_PSEUDO, NULL, iy + (size_t)ni * NF, NULL,
                           NULL, &nunder, e);
                if (s)
                    break;
                snprintf(inames[ni], sizeof inames[ni], "%s", comp_names[i]);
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
                         "R1..R3)", ulab(st, JOB_DIM_ACCELERATION),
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
            modal_unit(st, JOB_DIM_LENGTH, mq, sizeof mq);
            snprintf(qh, sizeof qh, "Q_s (%s)", mq);
            const char *const head[7] = {
                "form", "LV rule", "SC rule", "tuning, alpha",
                "largest Q_s: mode", qh, "dominant pair"};
            case_rows cr = {st};
            s = table_and_csv(r, st, "largest_modal_bounds",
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
                lv_term_name(st, l, "LV ", cl[T], 64);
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
        s = report_top_responses(r, st, e);
    /* issue 6: conservatism of every bounded quantity (gmss verify) */
    if (!s && st->nvs > 0)
        s = report_conservatism(r, st, e);
    if (s) {
        report_discard(r);
        return s;
    }
    return report_close(r, e);
}

/* One entry {"key":"path"} of the summary's output list (the final name:
 * the file is there when the run ends with status ok). */
static void output_listed(run_state *st, const char *key, const char *path,
                          int *n)
{
    jb_printf(&st->js, "%s{", (*n)++ ? "," : "");
    jb_str(&st->js, key, path);
    st->js.n--; /* drop the trailing comma jb_str wrote */
    jb_printf(&st->js, "}");
}

/* The result files and the report, each onto its reserved temporary; they
 * and the CSV side outputs move onto their names in outs_commit. */
static int stage_outputs(run_state *st, gm_err *e)
{
    char path[2 * GM_ERR_MSG_MAX], final[2 * GM_ERR_MSG_MAX];
    int s = GMSS_OK;
    jb_printf(&st->js, "\"outputs\":[");
    int n = 0;
    result_titles(st); /* issue 19: the job's title in every result file */
    if (st->c->op2) {
        gm_op2_write_opts o;
        op2_write_opts_default(&o);
        o.force = 1; /* onto the reserved temporary */
        o.log = *st->log;
        s = out_path(st, ".op2", final, sizeof final, e);
        if (!s)
            s = out_reserve(st, final, path, sizeof path, e);
        if (!s)
            s = op2_write_results(path, &st->res, &o, e);
        if (s)
            return gm_err_prefix(e, "OP2 output %s: ", final);
        output_listed(st, "op2", final, &n);
    }
    if (st->c->hdf5) {
        s = out_path(st, ".h5", final, sizeof final, e);
        if (!s)
            s = out_reserve(st, final, path, sizeof path, e);
        if (!s)
            s = write_h5(st, path, e);
        if (s)
            return gm_err_prefix(e, "HDF5 output %s: ", final);
        output_listed(st, "hdf5", final, &n);
    }
    if (st->c->punch) {
        s = out_path(st, ".pch", final, sizeof final, e);
        if (!s)
            s = out_reserve(st, final, path, sizeof path, e);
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
        s = out_path(st, ".html", final, sizeof final, e);
        if (!s)
            s = out_reserve(st, final, path, sizeof path, e);
        if (!s)
            s = write_report(st, path, e);
        if (s)
            return gm_err_prefix(e, "HTML report %s: ", final);
        output_listed(st, "html", final, &n);
    }
    jb_printf(&st->js, "],");
    return GMSS_OK;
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
    ltm_free(st);
    free(st->ref_qs);
    free(st->vs);
    free(st->wr_ratio);
    free(st->wr_W);
    free(st->ws_f);
    free(st->ws_W);
    recover_free(&st->rec);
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
    jb_printf(&st.js, "{");
    jb_str(&st.js, "job", job->source ? job->source : "");
    jb_str(&st.js, "title", job->title ? job->title : "");
    jb_str(&st.js, "units", job_units_name(job->units)); /* issue 17 */

    for (int q = 0; q < 6; q++)
        if (job->interface_components & (1u << q))
            st.icomp[st.ni++] = q;
    int s = GMSS_OK;
    if (st.ni < 1)
        s = gm_err_set(e, GMSS_E_ARG, "%s: interface_components: none",
                       job->source);
    if (!s)
        tidy_outputs(&st);
    if (!s)
        s = outs_check_planned(&st, stop, e);
    if (!s)
        s = stage(&st, "read", 0.0, e);
    if (!s)
        s = load_composite(&st, e);
    if (!s)
        s = load_dummy(&st, e);
    if (!s && job->m0 == JOB_M0_DUMMY)
        memcpy(st.M0, st.M_iid, sizeof st.M0);
    if (!s && job->m0 == JOB_M0_FILE)
        s = load_m0(&st, e);
    int bounds = stop != GM_RUN_TO_RECOVERY && stop != GM_RUN_TO_SRS;
    if (!s && (bounds || stop == GM_RUN_TO_SRS))
        s = load_spacecraft(&st, e);
    if (!s && bounds && st.refs->qs_peaks)
        s = load_ref_qs(&st, e);
    if (!s && bounds && job->weights_table)
        s = read_curve(job->weights_table, "[bounds] weights", "freq_ratio",
                       "weight", 0, &st.nwr, &st.wr_ratio, &st.wr_W, e);
    for (int k = 0; !s && k < st.nwr; k++)
        if (!(st.wr_W[k] >= 0))
            s = gm_err_set(e, GMSS_E_FORMAT,
                           "[bounds] weights: %s: row %d: weight %.9g must be "
                           ">= 0",
                           job->weights_table, k + 1, st.wr_W[k]);
    if (!s && bounds && job->weights_sc_table)
        s = read_curve(job->weights_sc_table, "[bounds] weights_sc",
                       "freq_hz", "weight", 0, &st.nws, &st.ws_f, &st.ws_W,
                       e);
    for (int k = 0; !s && k < st.nws; k++)
        if (!(st.ws_W[k] >= 0))
            s = gm_err_set(e, GMSS_E_FORMAT,
                           "[bounds] weights_sc: %s: row %d: weight %.9g must "
                           "be >= 0",
                           job->weights_sc_table, k + 1, st.ws_W[k]);
    if (!s && bounds)
        s = make_cases(&st, e);
    if (!s)
        s = pack_interface(&st, bounds || stop == GM_RUN_TO_SRS, e);
    if (!s)
        s = stage(&st, "recover", 0.1, e);
    if (!s)
        s = stage_recover(&st, e);
    if (!s && st.refs->lv_modes)
        s = stage_reference(&st, e);
    if (!s)
        jb_printf(&st.js, "\"events\":[");
    for (size_t ev = 0; !s && ev < job->n_events; ev++) {
        st.ev = &job->events[ev];
        double f0 = 0.2 + 0.6 * (double)ev / (double)job->n_events;
        s = stage(&st, "accelerations", f0, e);
        if (!s)
            s = load_history(&st, st.ev->qddot, "event accelerations",
                             &st.qdd_c, e);
        if (!s && st.ev->qdot)
            s = load_history(&st, st.ev->qdot, "event velocities", &st.qd_c,
                             e);
        if (!s && st.ev->q)
            s = load_history(&st, st.ev->q, "event displacements", &st.q_c,
                             e);
        if (!s && (!st.qd_c) != (!st.q_c))
            s = gm_err_set(e, GMSS_E_ARG,
                           "event %s: give both the modal displacements and "
                           "velocities, or neither (they are then integrated "
                           "exactly from the initial state)",
                           st.ev->name);
        if (!s) {
            jb_printf(&st.js, "%s{", ev ? "," : "");
            jb_str(&st.js, "event", st.ev->name);
            s = resample_event(&st, e); /* issue 17 */
            if (!s)
                s = event_initial_state(&st, e); /* issue 15 */
        }
        if (!s)
            s = stage_accel(&st, e);
        if (!s)
            s = stage_write_recovery(&st, ev == 0, e);
        /* the event's share of the run, 0.6 / n_events from f0: the
           spectra or bounds from its middle, the verification from 5/6 */
        double fe = 0.6 / (double)job->n_events;
        if (!s && stop == GM_RUN_TO_SRS)
            s = stage_span(&st, "srs", f0 + fe / 2, f0 + fe, e);
        if (!s && stop == GM_RUN_TO_SRS)
            s = stage_srs(&st, e);
        if (!s && bounds)
            s = stage_span(&st, "bounds", f0 + fe / 2,
                           f0 + fe * (st.verify ? 5.0 / 6 : 1), e);
        if (!s && bounds)
            s = stage_bound(&st, e);
        if (!s && bounds && st.verify) {
            s = stage_span(&st, "verify", f0 + fe * 5 / 6, f0 + fe, e);
            if (!s)
                s = stage_verify(&st, e);
        }
        st.span_name = NULL;
        if (!s) {
            st.js.n--; /* the event's entries ended with a comma */
            jb_printf(&st.js, "}");
        }
        /* the last event's histories stay for the report's spectra */
        if (ev + 1 < job->n_events)
            state_free_event(&st);
    }
    if (!s)
        jb_printf(&st.js, "],");
    if (!s && stop == GM_RUN_ALL)
        s = stage(&st, "write", 0.9, e);
    if (!s && stop == GM_RUN_ALL)
        s = stage_outputs(&st, e);
    /* the host's last chance to cancel comes before the outputs move into
       place: a cancelled run leaves none */
    if (!s)
        s = stage(&st, "done", 1.0, e);
    /* the names every output will have, for the summary once they are
       in place (outs_commit forgets the set) */
    jbuf written;
    memset(&written, 0, sizeof written);
    for (size_t k = 0; !s && st.have_outs && k < st.outs.n; k++) {
        jb_printf(&written, "%s", k ? "," : "");
        jb_strval(&written, st.outs.item[k].final);
    }
    /* issue #5: all of the run's outputs appear together, or none */
    if (!s)
        s = outs_commit(&st, e);
    else
        outs_discard(&st);
    if (s) {
        /* a stage failed part way: the partial text may be cut inside an
           object, so scripts get a small, valid summary instead */
        st.js.n = 0;
        jb_printf(&st.js, "{");
        jb_str(&st.js, "job", job->source ? job->source : "");
        jb_printf(&st.js, "\"status_code\":%d,", s);
        jb_str(&st.js, "error", e && e->msg[0] ? e->msg : "");
    }
    /* every output in place (issue 19) and every warning, in order
       (issue 15; the count stays "warnings") */
    if (!s && !written.fail)
        jb_printf(&st.js, "\"written\":[%s],", written.s ? written.s : "");
    free(written.s);
    jb_printf(&st.js, "\"warning_list\":[");
    for (int w = 0; w < st.nwarn; w++) {
        jb_printf(&st.js, "%s", w ? "," : "");
        jb_strval(&st.js, st.warn[w]);
    }
    jb_printf(&st.js, "],");
    jb_printf(&st.js, "\"warnings\":%d,\"status\":\"%s\"}", st.nwarn,
              s ? "failed" : "ok");
    if (summary_json && !st.js.fail)
        *summary_json = st.js.s;
    else
        free(st.js.s);
    state_free(&st);
    return s;
}
