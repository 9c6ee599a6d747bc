/* history.c — composite modal histories from CSV, OP4 and MATLAB .mat
 * (see history.h and doc/histories.md). */
#include "history.h"

#include <hdf5.h>
#include <math.h>
#include <pthread.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <strings.h>

#include <matio.h>
#include <zlib.h>

#include "csv.h"
#include "detect.h"
#include "h5msc.h"   /* gm_h5_lock, gm_h5msc_isolated */
#include "isolate.h"
#include "op4.h"

/* A .mat checking child gets this long, plus a second per 50 MB (as the
 * HDF5 reader's): a read that takes longer is not a read of a history. */
#define HIST_MAT_CHECK_SECONDS 30u
#define HIST_MAT_CHECK_BYTES_PER_SECOND (50u << 20)

/* Most values one .mat variable may declare (2^28 doubles = 2 GiB): a
 * damaged dimension is refused before libmatio allocates it. */
#define HIST_MAT_MAX_VALUES ((uint64_t)1 << 28)

/* Bytes of a v5 variable's header kept for the check (flags, dims, name,
 * the real part's tag): MATLAB names are at most 63 characters. */
#define HIST_MAT5_HEAD 512

/* Two time definitions (time vector and sample_rate) agree when their steps
 * differ by less than this fraction of the step: printed times of 7-9
 * significant digits give ~1e-8; a wrong rate is off by percents. */
#define HIST_RATE_RTOL 1e-6

void gm_history_free(gm_history *h)
{
    if (!h)
        return;
    free(h->x);
    memset(h, 0, sizeof *h);
}

/* ---- time axis ------------------------------------------------------------ */

static int cmp_double(const void *a, const void *b)
{
    double x = *(const double *)a, y = *(const double *)b;
    return (x > y) - (x < y);
}

/* t[0..n) finite, strictly increasing, uniform within GM_CSV_DT_RTOL of its
 * median step; *t0, *dt.  src names the vector in messages. */
static int check_time(const gm_history_spec *sp, const char *src,
                      const double *t, int32_t n, double *t0, double *dt,
                      gm_err *e)
{
    for (int32_t k = 0; k < n; k++)
        if (!isfinite(t[k]))
            return gm_err_set(e, GMSS_E_FORMAT, "%s: %s: %s sample %d is %g",
                              sp->what, sp->path, src, k + 1, t[k]);
    for (int32_t k = 0; k + 1 < n; k++)
        if (!(t[k + 1] > t[k]))
            return gm_err_set(e, GMSS_E_FORMAT,
                              "%s: %s: %s is not increasing: sample %d is "
                              "%.9g after %.9g at sample %d",
                              sp->what, sp->path, src, k + 2, t[k + 1], t[k],
                              k + 1);
    double *st = malloc(sizeof(double) * (size_t)(n - 1));
    if (!st)
        return gm_err_set(e, GMSS_E_NOMEM, "out of memory");
    for (int32_t k = 0; k + 1 < n; k++)
        st[k] = t[k + 1] - t[k];
    qsort(st, (size_t)(n - 1), sizeof *st, cmp_double);
    double med = st[(n - 1) / 2];
    free(st);
    for (int32_t k = 0; k + 1 < n; k++) {
        double d = t[k + 1] - t[k];
        if (fabs(d - med) > GM_CSV_DT_RTOL * med)
            return gm_err_set(e, GMSS_E_FORMAT,
                              "%s: %s: %s is not uniformly stepped: step %.9g "
                              "from sample %d (t = %.9g) to %d, the median "
                              "step is %.9g (histories must have a uniform "
                              "step; within %g of it)",
                              sp->what, sp->path, src, d, k + 1, t[k], k + 2,
                              med, GM_CSV_DT_RTOL);
    }
    *t0 = t[0];
    *dt = (t[n - 1] - t[0]) / (n - 1);
    return GMSS_OK;
}

/* Combine the file's time (have_t: t0, dt from it) with the spec's
 * sample_rate into h. */
static int settle_time(const gm_history_spec *sp, int have_t, double t0,
                       double dt, const char *tsrc, gm_history *h, gm_err *e)
{
    if (have_t && sp->sample_rate > 0) {
        double d2 = 1 / sp->sample_rate;
        if (fabs(d2 - dt) > HIST_RATE_RTOL * dt)
            return gm_err_set(e, GMSS_E_ARG,
                              "%s: %s: sample_rate %.9g Hz (step %.9g s) "
                              "disagrees with the file's %s (step %.9g s, "
                              "%.9g Hz): give one of them",
                              sp->what, sp->path, sp->sample_rate, d2, tsrc,
                              dt, 1 / dt);
    }
    if (have_t) {
        h->t0 = t0;
        h->dt = dt;
        snprintf(h->time_src, sizeof h->time_src, "%s", tsrc);
    } else if (sp->sample_rate > 0) {
        h->t0 = 0;
        h->dt = 1 / sp->sample_rate;
        snprintf(h->time_src, sizeof h->time_src, "sample_rate %.9g Hz",
                 sp->sample_rate);
    } else
        return gm_err_set(e, GMSS_E_FORMAT,
                          "%s: %s has no time vector (%s%s%s) and the event "
                          "gives no sample_rate: name the time vector "
                          "(time_var) or give sample_rate",
                          sp->what, sp->path,
                          sp->time_var ? "no variable '" : "a matrix or "
                                                          "variable named "
                                                          "time or t",
                          sp->time_var ? sp->time_var : "",
                          sp->time_var ? "'" : "");
    return GMSS_OK;
}

/* Shapes: the data nmode x nt (a transposed matrix gets a hint). */
static int check_shape(const gm_history_spec *sp, const char *kind,
                       const char *name, int64_t nr, int64_t nc, gm_err *e)
{
    if (nr == sp->nmode && nc >= 2)
        return GMSS_OK;
    if (nc == sp->nmode && nr >= 2)
        return gm_err_set(e, GMSS_E_FORMAT,
                          "%s: %s: %s '%s' is %lld x %lld: time steps x "
                          "modes; the layout read is modes x time steps "
                          "(pyYeti's, %d composite modes as rows): write its "
                          "transpose",
                          sp->what, sp->path, kind, name, (long long)nr,
                          (long long)nc, sp->nmode);
    return gm_err_set(e, GMSS_E_FORMAT,
                      "%s: %s: %s '%s' is %lld x %lld, but the composite has "
                      "%d modes: the layout read is %d rows (composite "
                      "modes) x time steps (at least 2)",
                      sp->what, sp->path, kind, name, (long long)nr,
                      (long long)nc, sp->nmode, sp->nmode);
}

static int check_finite(const gm_history_spec *sp, const char *kind,
                        const char *name, const gm_history *h, gm_err *e)
{
    size_t C = (size_t)h->nmode;
    for (int32_t k = 0; k < h->nt; k++)
        for (size_t c = 0; c < C; c++)
            if (!isfinite(h->x[c + C * (size_t)k]))
                return gm_err_set(e, GMSS_E_FORMAT,
                                  "%s: %s: %s '%s' row %zu (composite mode "
                                  "%zu), column %d (time step %d) is %g",
                                  sp->what, sp->path, kind, name, c + 1,
                                  c + 1, k + 1, k + 1, h->x[c + C * k]);
    return GMSS_OK;
}

static int is_time_name(const char *n)
{
    return strcasecmp(n, "time") == 0 || strcasecmp(n, "t") == 0;
}

/* ---- CSV -------------------------------------------------------------------- */

static int read_csv(const gm_history_spec *sp, const gm_read_opts *o,
                    gm_history *h, gm_err *e)
{
    gm_file f;
    int s = gm_csv_read(sp->path, o, &f, e);
    if (s)
        return gm_err_prefix(e, "%s: ", sp->what);
    const gm_table *t = f.nseries == 1 ? &f.series[0] : NULL;
    if (!t || t->ncol < 1 || strcasecmp(t->colname[0], "time") != 0) {
        gm_file_free(&f);
        return gm_err_set(e, GMSS_E_FORMAT,
                          "%s: %s: the first column must be 'time'", sp->what,
                          sp->path);
    }
    if (sp->var || sp->time_var) {
        gm_file_free(&f);
        return gm_err_set(e, GMSS_E_ARG, "%s: %s is a CSV history: its "
                          "columns are time, then the modes; a variable name "
                          "(%s) applies to OP4 and .mat files only",
                          sp->what, sp->path, sp->var ? sp->var
                                                      : sp->time_var);
    }
    if (t->ncol - 1 != sp->nmode) {
        s = gm_err_set(e, GMSS_E_FORMAT,
                       "%s: %s has %d modal columns but the composite has %d "
                       "modes",
                       sp->what, sp->path, t->ncol - 1, sp->nmode);
        gm_file_free(&f);
        return s;
    }
    if (t->nrow < 2) {
        gm_file_free(&f);
        return gm_err_set(e, GMSS_E_FORMAT, "%s: %s has fewer than 2 samples",
                          sp->what, sp->path);
    }
    /* the CSV reader has checked the time step (its messages name lines) */
    double t0 = t->data[0];
    double dt = (t->data[(size_t)(t->nrow - 1) * t->ncol] - t0) /
                (t->nrow - 1);
    int C = sp->nmode, nt = t->nrow;
    h->x = gm_calloc_array((size_t)C * nt, sizeof(double));
    if (!h->x) {
        gm_file_free(&f);
        return gm_err_set(e, GMSS_E_NOMEM, "out of memory (%d x %d history)",
                          C, nt);
    }
    for (int k = 0; k < nt; k++)
        memcpy(h->x + (size_t)C * k, t->data + (size_t)k * t->ncol + 1,
               sizeof(double) * (size_t)C);
    gm_file_free(&f);
    h->nmode = C;
    h->nt = nt;
    snprintf(h->format, sizeof h->format, "csv");
    return settle_time(sp, 1, t0, dt, "column time", h, e);
}

/* ---- OP4 -------------------------------------------------------------------- */

static void op4_names(const gm_file *f, char *buf, size_t cap)
{
    size_t u = 0;
    buf[0] = 0;
    for (int32_t i = 0; i < f->nmatrix && u < cap; i++) {
        int k = snprintf(buf + u, cap - u, "%s%s %dx%d", i ? ", " : "",
                         f->matrix[i].name, f->matrix[i].nrow,
                         f->matrix[i].ncol);
        if (k < 0)
            break;
        u += (size_t)k;
    }
}

static const gm_matrix *op4_find(const gm_file *f, const char *name)
{
    for (int32_t i = 0; i < f->nmatrix; i++)
        if (strcasecmp(f->matrix[i].name, name) == 0)
            return &f->matrix[i];
    return NULL;
}

/* dense column-major copy of a CSC matrix (nrow x ncol) */
static void csc_dense(const gm_matrix *a, double *out)
{
    size_t nr = (size_t)a->nrow;
    memset(out, 0, sizeof(double) * nr * (size_t)a->ncol);
    for (int32_t j = 0; j < a->ncol; j++)
        for (int64_t p = a->colptr[j]; p < a->colptr[j + 1]; p++)
            out[(size_t)a->rowind[p] + nr * (size_t)j] = a->val[p];
}

static int read_op4(const gm_history_spec *sp, const gm_read_opts *o,
                    gm_history *h, gm_err *e)
{
    gm_read_opts ro = *o;
    ro.want_matrices = 1;
    gm_file f;
    int s = gm_op4_read(sp->path, &ro, &f, e);
    if (s)
        return gm_err_prefix(e, "%s: ", sp->what);
    char names[512];
    op4_names(&f, names, sizeof names);
    const gm_matrix *tm = NULL, *dm = NULL;
    if (sp->time_var) {
        if (!(tm = op4_find(&f, sp->time_var))) {
            s = gm_err_set(e, GMSS_E_FORMAT, "%s: %s has no matrix '%s' "
                           "(time_var; its matrices: %s)", sp->what,
                           sp->path, sp->time_var, names);
            goto done;
        }
    } else
        for (int32_t i = 0; i < f.nmatrix && !tm; i++)
            if (is_time_name(f.matrix[i].name))
                tm = &f.matrix[i];
    if (sp->var) {
        if (!(dm = op4_find(&f, sp->var))) {
            s = gm_err_set(e, GMSS_E_FORMAT, "%s: %s has no matrix '%s' (its "
                           "matrices: %s)", sp->what, sp->path, sp->var,
                           names);
            goto done;
        }
    } else {
        int n = 0;
        for (int32_t i = 0; i < f.nmatrix; i++)
            if (&f.matrix[i] != tm) {
                dm = &f.matrix[i];
                n++;
            }
        if (n != 1) {
            s = gm_err_set(e, GMSS_E_FORMAT, "%s: %s holds %s (%s): name the "
                           "history's matrix in the event's %s", sp->what,
                           sp->path, n ? "several matrices besides the time "
                                         "vector"
                                       : "no matrix besides the time vector",
                           names, "*_var key");
            dm = NULL;
            goto done;
        }
    }
    if ((s = check_shape(sp, "matrix", dm->name, dm->nrow, dm->ncol, e)))
        goto done;
    h->nmode = dm->nrow;
    h->nt = dm->ncol;
    h->x = gm_calloc_array((size_t)h->nmode * h->nt, sizeof(double));
    if (!h->x) {
        s = gm_err_set(e, GMSS_E_NOMEM, "out of memory (%d x %d history)",
                       h->nmode, h->nt);
        goto done;
    }
    csc_dense(dm, h->x);
    snprintf(h->format, sizeof h->format, "op4");
    snprintf(h->var, sizeof h->var, "%s", dm->name);
    if ((s = check_finite(sp, "matrix", dm->name, h, e)))
        goto done;
    double t0 = 0, dt = 0;
    char tsrc[96] = "";
    if (tm) {
        snprintf(tsrc, sizeof tsrc, "matrix %s", tm->name);
        if (!((tm->nrow == 1 && tm->ncol == h->nt) ||
              (tm->ncol == 1 && tm->nrow == h->nt))) {
            s = gm_err_set(e, GMSS_E_FORMAT, "%s: %s: time matrix '%s' is %d "
                           "x %d, but the history '%s' has %d time steps "
                           "(1 x %d or %d x 1 expected)", sp->what, sp->path,
                           tm->name, tm->nrow, tm->ncol, dm->name, h->nt,
                           h->nt, h->nt);
            goto done;
        }
        double *t = malloc(sizeof(double) * (size_t)h->nt);
        if (!t) {
            s = gm_err_set(e, GMSS_E_NOMEM, "out of memory");
            goto done;
        }
        csc_dense(tm, t);
        s = check_time(sp, tsrc, t, h->nt, &t0, &dt, e);
        free(t);
        if (s)
            goto done;
    }
    s = settle_time(sp, tm != NULL, t0, dt, tsrc, h, e);
done:
    gm_file_free(&f);
    return s;
}

/* ---- MATLAB .mat (libmatio) --------------------------------------------- */

static const char *mat_class_name(enum matio_classes c)
{
    static const char *const n[] = {
        "empty", "cell", "struct", "object", "char", "sparse", "double",
        "single", "int8", "uint8", "int16", "uint16", "int32", "uint32",
        "int64", "uint64", "function", "opaque"};
    return (unsigned)c < sizeof n / sizeof n[0] ? n[c] : "unknown";
}

/* matio reports its errors through a process-wide log function: gmss's
 * keeps the last message of the calling thread, for the error it raises,
 * and prints nothing (matio's default prints on stderr). */
static _Thread_local char mat_msg[256];
static pthread_once_t mat_once = PTHREAD_ONCE_INIT;

static void mat_log(int level, char *msg)
{
    (void)level;
    snprintf(mat_msg, sizeof mat_msg, "%s", msg ? msg : "");
}

static void mat_init(void)
{
    Mat_LogInitFunc("gmss", mat_log);
}

typedef struct mat_ctx {
    const gm_history_spec *sp;
    gm_history *h;
    gm_err *e;
    int mat73;      /* the header says v7.3 (HDF5) */
} mat_ctx;

/* One variable of the open file: a real 2-D double / single matrix into a
 * new double array (column-major as MATLAB stores it). */
static int mat_get(const gm_history_spec *sp, mat_t *mat, const char *name,
                   const char *kind, double **out, int64_t *nr, int64_t *nc,
                   gm_err *e)
{
    mat_msg[0] = 0;
    matvar_t *v = Mat_VarRead(mat, name);
    if (!v)
        return gm_err_set(e, GMSS_E_FORMAT, "%s: %s: %s '%s' cannot be read "
                          "(truncated or damaged file?%s%s)", sp->what,
                          sp->path, kind, name, mat_msg[0] ? " libmatio: " : "",
                          mat_msg);
    int s = GMSS_OK;
    if (v->rank != 2)
        s = gm_err_set(e, GMSS_E_FORMAT, "%s: %s: %s '%s' has %d dimensions "
                       "(a 2-D matrix is read)", sp->what, sp->path, kind,
                       name, v->rank);
    else if (v->isComplex)
        s = gm_err_set(e, GMSS_E_FORMAT, "%s: %s: %s '%s' is complex (modal "
                       "histories are real)", sp->what, sp->path, kind, name);
    else if (v->class_type != MAT_C_DOUBLE && v->class_type != MAT_C_SINGLE)
        s = gm_err_set(e, GMSS_E_FORMAT, "%s: %s: %s '%s' is of class %s "
                       "(double or single is read)", sp->what, sp->path, kind,
                       name, mat_class_name(v->class_type));
    else if (!v->data && v->dims[0] * v->dims[1] > 0)
        s = gm_err_set(e, GMSS_E_FORMAT, "%s: %s: %s '%s': no data "
                       "(truncated file?%s%s)", sp->what, sp->path, kind,
                       name, mat_msg[0] ? " libmatio: " : "", mat_msg);
    else if (v->dims[0] > (size_t)INT32_MAX || v->dims[1] > (size_t)INT32_MAX)
        s = gm_err_set(e, GMSS_E_LIMIT, "%s: %s: %s '%s' is %zu x %zu",
                       sp->what, sp->path, kind, name, v->dims[0], v->dims[1]);
    if (!s) {
        size_t n = v->dims[0] * v->dims[1];
        /* n < 2^62 (both dims <= INT32_MAX), but 8 n may wrap: the
           overflow-checked allocation (session 11 audit) */
        double *d = gm_calloc_array(n ? n : 1, sizeof(double));
        if (!d)
            s = gm_err_set(e, GMSS_E_NOMEM, "out of memory (%zu values)", n);
        else if (v->class_type == MAT_C_DOUBLE)
            memcpy(d, v->data, sizeof(double) * n);
        else
            for (size_t i = 0; i < n; i++)
                d[i] = ((const float *)v->data)[i];
        *out = d;
        *nr = (int64_t)v->dims[0];
        *nc = (int64_t)v->dims[1];
    }
    Mat_VarFree(v);
    return s;
}

static uint32_t rd32(const unsigned char *p, int big)
{
    return big ? (uint32_t)p[0] << 24 | (uint32_t)p[1] << 16 |
                     (uint32_t)p[2] << 8 | p[3]
               : (uint32_t)p[3] << 24 | (uint32_t)p[2] << 16 |
                     (uint32_t)p[1] << 8 | p[0];
}

/* The header of a miMATRIX body h[0..n) (n >= what is kept): for a real
 * double / single / integer array, the real part's data element must hold
 * exactly prod(dims) values of its stored type.  libmatio 1.5.23 does not
 * check this: a file whose dims say 3 x 67108876 and whose data hold 36
 * values is read without an error, 1.6 GB allocated and mostly left as it
 * was (found by fuzz_history). */
static int mat5_check_matrix(const gm_history_spec *sp, const unsigned char *h,
                             size_t n, uint64_t body_len, int big, int el,
                             gm_err *e)
{
#define M5FAIL(...) gm_err_set(e, GMSS_E_FORMAT, __VA_ARGS__)
    size_t at = 0;
    uint32_t ty[4], nb[4], cls = 0;
    size_t dat[4];
    for (int k = 0; k < 4; k++) {
        if (at + 8 > n || at + 8 > body_len)
            return M5FAIL("%s: %s: damaged .mat file: variable %d (element "
                          "%d) ends inside its header", sp->what, sp->path,
                          el, el);
        uint32_t w0 = rd32(h + at, big), w1 = rd32(h + at + 4, big);
        if (w0 >> 16) { /* small data element: count, type in one word */
            ty[k] = w0 & 0xffff;
            nb[k] = w0 >> 16;
            dat[k] = at + 4;
            at += 8;
        } else {
            ty[k] = w0;
            nb[k] = w1;
            dat[k] = at + 8;
            if ((uint64_t)at + 8 + nb[k] > body_len)
                return M5FAIL("%s: %s: truncated or damaged .mat file: "
                              "variable %d: a part declares %u bytes beyond "
                              "the variable's %llu", sp->what, sp->path, el,
                              nb[k], (unsigned long long)body_len);
            at += 8 + ((size_t)nb[k] + 7) / 8 * 8;
        }
        if (k == 0) { /* array flags: the class decides what follows */
            if (ty[0] != 6 || nb[0] != 8 || dat[0] + 8 > n)
                return M5FAIL("%s: %s: damaged .mat file: variable %d: array "
                              "flags element of type %u, %u bytes", sp->what,
                              sp->path, el, ty[0], nb[0]);
            cls = rd32(h + dat[0], big) & 0xff;
            /* cells, structs, objects, sparse, function handles: libmatio
               reads their nested elements (and allocates by their dims)
               before gmss could look; a history file holds matrices */
            if (cls != MAT_C_CHAR && (cls < MAT_C_DOUBLE || cls > MAT_C_UINT64))
                return M5FAIL("%s: %s: variable %d is of class %s: gmss reads "
                              ".mat files holding numeric matrices (and "
                              "text) only", sp->what, sp->path, el,
                              mat_class_name((enum matio_classes)cls));
        }
        if (k == 1 && cls == MAT_C_CHAR)
            break; /* text: its dims and size checked above */
    }
    if (cls == MAT_C_CHAR)
        return GMSS_OK;
    /* ty/nb: 0 flags, 1 dims, 2 name, 3 real part */
    if (ty[1] != 5 || nb[1] < 8 || nb[1] % 4 || dat[1] + nb[1] > n)
        return M5FAIL("%s: %s: damaged .mat file: variable %d: dimensions "
                      "element of type %u, %u bytes", sp->what, sp->path, el,
                      ty[1], nb[1]);
    uint64_t prod = 1;
    char dims[96] = "";
    size_t du = 0;
    for (uint32_t d = 0; d < nb[1] / 4; d++) {
        int32_t v = (int32_t)rd32(h + dat[1] + 4 * d, big);
        if (v < 0)
            return M5FAIL("%s: %s: damaged .mat file: variable %d: dimension "
                          "%u is %d", sp->what, sp->path, el, d + 1, v);
        if (du < sizeof dims)
            du += (size_t)snprintf(dims + du, sizeof dims - du, "%s%d",
                                   d ? " x " : "", v);
        prod = v == 0 ? 0 : prod > HIST_MAT_MAX_VALUES ? prod : prod * (uint64_t)v;
    }
    if (prod > HIST_MAT_MAX_VALUES)
        return gm_err_set(e, GMSS_E_LIMIT, "%s: %s: variable %d is %s: more "
                          "than %llu values", sp->what, sp->path, el, dims,
                          (unsigned long long)HIST_MAT_MAX_VALUES);
    static const int size[] = {0, 1, 1, 2, 2, 4, 4, 4, 0, 8, 0, 0, 8, 8};
    uint32_t t = ty[3];
    int vs = t < sizeof size / sizeof size[0] ? size[t] : 0;
    if (!vs)
        return M5FAIL("%s: %s: damaged .mat file: variable %d (%s): its data "
                      "element has type %u", sp->what, sp->path, el, dims, t);
    if ((uint64_t)nb[3] != prod * (uint64_t)vs)
        return M5FAIL("%s: %s: truncated or damaged .mat file: variable %d "
                      "is %s (%llu values) but its data element holds %u "
                      "bytes (%llu values of %d bytes)", sp->what, sp->path,
                      el, dims, (unsigned long long)prod, nb[3],
                      (unsigned long long)(nb[3] / (uint32_t)vs), vs);
#undef M5FAIL
    return GMSS_OK;
}

/* A compressed v5 element (miCOMPRESSED) at byte off, nb bytes: inflated
 * (the output counted, its first HIST_MAT5_HEAD bytes kept), it must be
 * one whole miMATRIX element, checked as an uncompressed one. */
static int mat5_check_compressed(const gm_history_spec *sp, FILE *f,
                                 int64_t off, uint32_t nb, int big, int el,
                                 gm_err *e)
{
    unsigned char in[1 << 16], out[1 << 16], head[HIST_MAT5_HEAD + 8];
    size_t nhead = 0;
    uint64_t total = 0;
    z_stream z;
    memset(&z, 0, sizeof z);
    if (inflateInit(&z) != Z_OK)
        return gm_err_set(e, GMSS_E_NOMEM, "zlib: inflateInit");
    int zr = Z_OK, s = GMSS_OK;
    uint32_t left = nb;
    if (fseek(f, (long)(off + 8), SEEK_SET))
        left = 0;
    while (zr != Z_STREAM_END && left > 0) {
        size_t want = left < sizeof in ? left : sizeof in;
        size_t got = fread(in, 1, want, f);
        if (got == 0)
            break;
        left -= (uint32_t)got;
        z.next_in = in;
        z.avail_in = (uInt)got;
        while (z.avail_in > 0 && zr != Z_STREAM_END) {
            z.next_out = out;
            z.avail_out = sizeof out;
            zr = inflate(&z, Z_NO_FLUSH);
            if (zr != Z_OK && zr != Z_STREAM_END && zr != Z_BUF_ERROR)
                break;
            size_t produced = sizeof out - z.avail_out;
            if (nhead < sizeof head) {
                size_t c = sizeof head - nhead < produced ? sizeof head - nhead
                                                          : produced;
                memcpy(head + nhead, out, c);
                nhead += c;
            }
            total += produced;
            if (total > 8 * HIST_MAT_MAX_VALUES + (1u << 20))
                break;
            if (zr == Z_BUF_ERROR && produced == 0)
                break;
        }
        if (zr != Z_OK && zr != Z_STREAM_END && zr != Z_BUF_ERROR)
            break;
    }
    inflateEnd(&z);
    if (zr != Z_STREAM_END)
        s = gm_err_set(e, GMSS_E_FORMAT, "%s: %s: truncated or damaged .mat "
                       "file: the compressed variable %d at byte %lld does "
                       "not inflate to its end (zlib: %s; %llu bytes out)",
                       sp->what, sp->path, el, (long long)off,
                       z.msg ? z.msg : zr == Z_BUF_ERROR ? "input ends early"
                                                         : "error",
                       (unsigned long long)total);
    else if (nhead < 8 || rd32(head, big) != 14 ||
             (uint64_t)rd32(head + 4, big) + 8 > total)
        s = gm_err_set(e, GMSS_E_FORMAT, "%s: %s: truncated or damaged .mat "
                       "file: compressed variable %d inflates to %llu bytes, "
                       "not one whole variable (type %u, %u bytes)", sp->what,
                       sp->path, el, (unsigned long long)total,
                       nhead >= 4 ? rd32(head, big) : 0,
                       nhead >= 8 ? rd32(head + 4, big) : 0);
    else
        s = mat5_check_matrix(sp, head + 8, nhead - 8, rd32(head + 4, big),
                              big, el, e);
    return s;
}

/* The top-level element tags of a v5 file, before libmatio reads it: a
 * variable whose declared size runs past the end of the file is a
 * truncated file.  (libmatio 1.5.23 reads such a variable without an error
 * and hands back zeros or garbage for the missing part: measured in
 * tests/test_history.c, a file cut at 50 % read "successfully".) */
static int mat5_check_tags(const gm_history_spec *sp, gm_err *e)
{
    FILE *f = fopen(sp->path, "rb");
    if (!f)
        return gm_err_set(e, GMSS_E_IO, "%s: %s: cannot open", sp->what,
                          sp->path);
    unsigned char hd[128];
    int s = GMSS_OK;
    int64_t size = -1;
    if (fread(hd, 1, sizeof hd, f) != sizeof hd || fseek(f, 0, SEEK_END) ||
        (size = (int64_t)ftell(f)) < 128) {
        fclose(f);
        return gm_err_set(e, GMSS_E_FORMAT, "%s: %s: a .mat v5 file shorter "
                          "than its 128-byte header", sp->what, sp->path);
    }
    int big = hd[126] == 'M' && hd[127] == 'I';
    if (!big && !(hd[126] == 'I' && hd[127] == 'M')) {
        fclose(f);
        return gm_err_set(e, GMSS_E_FORMAT, "%s: %s: .mat v5 header: endian "
                          "indicator at byte 126 is 0x%02x%02x, not 'IM' or "
                          "'MI'", sp->what, sp->path, hd[126], hd[127]);
    }
    int64_t off = 128;
    for (int n = 1; !s && off < size; n++) {
        unsigned char tg[8];
        if (fseek(f, (long)off, SEEK_SET) || size - off < 8 ||
            fread(tg, 1, 8, f) != 8) {
            s = gm_err_set(e, GMSS_E_FORMAT, "%s: %s: truncated .mat file: "
                           "element %d at byte %lld has no complete tag "
                           "(the file ends at byte %lld)", sp->what, sp->path,
                           n, (long long)off, (long long)size);
            break;
        }
        uint32_t ty, nb;
        if (big) {
            ty = (uint32_t)tg[0] << 24 | (uint32_t)tg[1] << 16 |
                 (uint32_t)tg[2] << 8 | tg[3];
            nb = (uint32_t)tg[4] << 24 | (uint32_t)tg[5] << 16 |
                 (uint32_t)tg[6] << 8 | tg[7];
        } else {
            ty = (uint32_t)tg[3] << 24 | (uint32_t)tg[2] << 16 |
                 (uint32_t)tg[1] << 8 | tg[0];
            nb = (uint32_t)tg[7] << 24 | (uint32_t)tg[6] << 16 |
                 (uint32_t)tg[5] << 8 | tg[4];
        }
        if (ty != 14 && ty != 15) { /* miMATRIX, miCOMPRESSED */
            s = gm_err_set(e, GMSS_E_FORMAT, "%s: %s: .mat element %d at "
                           "byte %lld has data type %u (a variable is "
                           "miMATRIX 14 or miCOMPRESSED 15): damaged file",
                           sp->what, sp->path, n, (long long)off, ty);
            break;
        }
        if ((int64_t)nb > size - off - 8) {
            s = gm_err_set(e, GMSS_E_FORMAT, "%s: %s: truncated .mat file: "
                           "element %d (variable) at byte %lld declares %u "
                           "bytes, but the file ends %lld bytes after its "
                           "tag", sp->what, sp->path, n, (long long)off, nb,
                           (long long)(size - off - 8));
            break;
        }
        if (ty == 15)
            s = mat5_check_compressed(sp, f, off, nb, big, n, e);
        else {
            unsigned char head[HIST_MAT5_HEAD];
            size_t want = nb < sizeof head ? nb : sizeof head;
            if (fseek(f, (long)(off + 8), SEEK_SET) ||
                fread(head, 1, want, f) != want)
                s = gm_err_set(e, GMSS_E_IO, "%s: %s: cannot read byte %lld",
                               sp->what, sp->path, (long long)off + 8);
            else
                s = mat5_check_matrix(sp, head, want, nb, big, n, e);
        }
        off += 8 + (int64_t)nb;
        if (ty == 14)
            off = (off + 7) / 8 * 8;
    }
    fclose(f);
    return s;
}

/* The whole .mat read (in the checking child, then in the caller). */
static int mat_read_here(void *p)
{
    mat_ctx *c = p;
    const gm_history_spec *sp = c->sp;
    gm_history *h = c->h;
    gm_err *e = c->e;
    pthread_once(&mat_once, mat_init);
    /* matio's v7.3 files are HDF5: HDF5 would print its error stack */
    H5E_auto2_t old_fn = NULL;
    void *old_data = NULL;
    H5Eget_auto2(H5E_DEFAULT, &old_fn, &old_data);
    H5Eset_auto2(H5E_DEFAULT, NULL, NULL);
    mat_msg[0] = 0;
    int s = GMSS_OK;
    char names[512] = "";
    mat_t *mat = NULL;
    double *t = NULL;
    char dname[64] = "", tname[64] = "";
    if (c->mat73) {
        /* HDF5 refuses a truncated file (its end-of-file address) at open;
           libmatio would then show no variables at all */
        hid_t fid = H5Fopen(sp->path, H5F_ACC_RDONLY, H5P_DEFAULT);
        if (fid < 0) {
            s = gm_err_set(e, GMSS_E_FORMAT, "%s: %s: a .mat v7.3 file that "
                           "HDF5 cannot open (truncated or damaged)",
                           sp->what, sp->path);
            goto out;
        }
        H5Fclose(fid);
    } else if ((s = mat5_check_tags(sp, e)))
        goto out;
    mat = Mat_Open(sp->path, MAT_ACC_RDONLY);
    if (!mat) {
        s = gm_err_set(e, GMSS_E_FORMAT, "%s: %s: not a readable MATLAB .mat "
                       "file (damaged or truncated?%s%s)", sp->what, sp->path,
                       mat_msg[0] ? " libmatio: " : "", mat_msg);
        goto out;
    }
    int ver = Mat_GetVersion(mat);
    snprintf(h->format, sizeof h->format, "%s",
             ver == MAT_FT_MAT73 ? "mat73" : ver == MAT_FT_MAT5 ? "mat5"
                                                                : "mat4");
    /* inventory: names, and the defaults */
    int ncand = 0, nvar = 0;
    size_t u = 0;
    matvar_t *v;
    while ((v = Mat_VarReadNextInfo(mat)) != NULL) {
        const char *n = v->name ? v->name : "";
        nvar++;
        if (u < sizeof names) {
            int k = snprintf(names + u, sizeof names - u, "%s%s", u ? ", "
                                                                   : "", n);
            if (k > 0)
                u += (size_t)k;
        }
        if (!sp->time_var && !tname[0] && is_time_name(n))
            snprintf(tname, sizeof tname, "%s", n);
        else if (!sp->var && !is_time_name(n)) {
            ncand++;
            snprintf(dname, sizeof dname, "%s", n);
        }
        Mat_VarFree(v);
    }
    if (nvar == 0) {
        s = gm_err_set(e, GMSS_E_FORMAT, "%s: %s: no variable libmatio can "
                       "read (empty, truncated or damaged file%s%s)",
                       sp->what, sp->path, mat_msg[0] ? "; libmatio: " : "",
                       mat_msg);
        goto out;
    }
    if (sp->time_var)
        snprintf(tname, sizeof tname, "%s", sp->time_var);
    if (sp->var)
        snprintf(dname, sizeof dname, "%s", sp->var);
    else if (ncand != 1) {
        s = gm_err_set(e, GMSS_E_FORMAT, "%s: %s holds %s (variables: %s): "
                       "name the history's variable in the event's *_var key",
                       sp->what, sp->path, ncand ? "several variables besides "
                                                   "the time vector"
                                                 : "no variable besides the "
                                                   "time vector",
                       nvar ? names : "none");
        goto out;
    }
    /* names are matched exactly in a .mat (MATLAB's are case-sensitive) */
    int64_t nr = 0, nc = 0;
    if ((s = mat_get(sp, mat, dname, "variable", &h->x, &nr, &nc, e)))
        goto out;
    snprintf(h->var, sizeof h->var, "%s", dname);
    if ((s = check_shape(sp, "variable", dname, nr, nc, e)))
        goto out;
    h->nmode = (int32_t)nr;
    h->nt = (int32_t)nc;
    if ((s = check_finite(sp, "variable", dname, h, e)))
        goto out;
    double t0 = 0, dt = 0;
    char tsrc[96] = "";
    int have_t = 0;
    if (tname[0]) {
        int64_t tr = 0, tc = 0;
        snprintf(tsrc, sizeof tsrc, "variable %s", tname);
        if ((s = mat_get(sp, mat, tname, "time variable", &t, &tr, &tc, e))) {
            if (!sp->time_var)
                gm_err_prefix(e, "(found as the time vector) ");
            goto out;
        }
        if (!((tr == 1 && tc == h->nt) || (tc == 1 && tr == h->nt))) {
            s = gm_err_set(e, GMSS_E_FORMAT, "%s: %s: time variable '%s' is "
                           "%lld x %lld, but the history '%s' has %d time "
                           "steps (1 x %d or %d x 1 expected)", sp->what,
                           sp->path, tname, (long long)tr, (long long)tc,
                           dname, h->nt, h->nt, h->nt);
            goto out;
        }
        if ((s = check_time(sp, tsrc, t, h->nt, &t0, &dt, e)))
            goto out;
        have_t = 1;
    } else if (sp->time_var) {
        s = gm_err_set(e, GMSS_E_FORMAT, "%s: %s has no variable '%s' "
                       "(time_var; variables: %s)", sp->what, sp->path,
                       sp->time_var, names);
        goto out;
    }
    s = settle_time(sp, have_t, t0, dt, tsrc, h, e);
out:
    free(t);
    if (mat)
        Mat_Close(mat);
    H5Eclear2(H5E_DEFAULT);
    H5Eset_auto2(H5E_DEFAULT, old_fn, old_data);
    return s;
}

static int mat_check_child(void *p)
{
    mat_ctx c = *(mat_ctx *)p;
    gm_history h;
    gm_err e;
    memset(&h, 0, sizeof h);
    gm_err_clear(&e);
    c.h = &h;
    c.e = &e;
    int s = mat_read_here(&c);
    gm_history_free(&h);
    return s;
}

static int read_mat(const gm_history_spec *sp, int64_t size, int mat73,
                    gm_history *h, gm_err *e)
{
    mat_ctx c = {sp, h, e, mat73};
    gm_h5_lock();
    if (gm_h5msc_isolated()) {
        unsigned limit = HIST_MAT_CHECK_SECONDS +
                         (unsigned)(size / HIST_MAT_CHECK_BYTES_PER_SECOND);
        gm_isolate_result ir = gm_isolate_run(mat_check_child, &c,
                                              "libmatio", limit);
        char how[160];
        gm_isolate_describe(&ir, "libmatio", how, sizeof how);
        int s = GMSS_OK;
        switch (ir.end) {
        case GM_ISOLATE_RETURNED:
            break;
        case GM_ISOLATE_LIBCRASH:
            s = gm_err_set(e, GMSS_E_FORMAT, "%s: %s: libmatio %s while "
                           "reading this file in gmss's checking process (the "
                           "calling process is unaffected): the file is "
                           "damaged; nothing was read", sp->what, sp->path,
                           how);
            break;
        case GM_ISOLATE_CRASH:
            s = gm_err_set(e, GMSS_E_INTERNAL, "%s: %s: gmss's .mat reader %s "
                           "in its checking process (the calling process is "
                           "unaffected); this is a gmss bug: please report "
                           "it with the file", sp->what, sp->path, how);
            break;
        case GM_ISOLATE_TIMEOUT:
            s = gm_err_set(e, GMSS_E_LIMIT, "%s: %s: gmss's checking read %s "
                           "(%u s)", sp->what, sp->path, how, limit);
            break;
        default:
            break; /* unknown / stalled: read here, unchecked */
        }
        if (s) {
            gm_h5_unlock();
            return s;
        }
    }
    int s = mat_read_here(&c);
    gm_h5_unlock();
    return s;
}

/* ---- entry ------------------------------------------------------------------ */

int gm_history_read(const gm_history_spec *sp, const gm_read_opts *o,
                    gm_history *h, gm_err *e)
{
    if (!h)
        return gm_err_set(e, GMSS_E_ARG, "gm_history_read: h is NULL");
    memset(h, 0, sizeof *h);
    if (!sp || !sp->path || !sp->what || sp->nmode < 1 ||
        !(sp->sample_rate >= 0) || !isfinite(sp->sample_rate))
        return gm_err_set(e, GMSS_E_ARG, "gm_history_read: bad arguments");
    gm_read_opts d;
    if (!o) {
        gm_read_opts_default(&d);
        o = &d;
    }
    FILE *f = fopen(sp->path, "rb");
    if (!f)
        return gm_err_set(e, GMSS_E_IO, "%s: %s: cannot open", sp->what,
                          sp->path);
    unsigned char head[128];
    size_t n = fread(head, 1, sizeof head, f);
    int64_t size = 0;
    if (fseek(f, 0, SEEK_END) == 0)
        size = (int64_t)ftell(f);
    fclose(f);
    int s;
    if (n >= 10 && memcmp(head, "MATLAB 5.0", 10) == 0)
        s = read_mat(sp, size, 0, h, e);
    else if (n >= 10 && memcmp(head, "MATLAB 7.3", 10) == 0)
        s = read_mat(sp, size, 1, h, e);
    else {
        const char *fmt = NULL;
        s = gm_detect_format(sp->path, &fmt, e);
        if (s)
            s = gm_err_prefix(e, "%s: ", sp->what);
        else if (strcmp(fmt, GM_FMT_CSV) == 0)
            s = read_csv(sp, o, h, e);
        else if (strcmp(fmt, GM_FMT_OP4) == 0)
            s = read_op4(sp, o, h, e);
        else
            s = gm_err_set(e, GMSS_E_FORMAT,
                           "%s: %s is %s: histories are read from CSV, OP4 "
                           "and MATLAB .mat (v5, v7.3) files%s",
                           sp->what, sp->path, fmt,
                           strcmp(fmt, GM_FMT_HDF5) == 0
                               ? " (MSC HDF5 transient output is not read; "
                                 "a .mat v7.3 file starts with its 'MATLAB "
                                 "7.3' header)"
                               : "");
    }
    if (!s && h->nt < 2)
        s = gm_err_set(e, GMSS_E_FORMAT, "%s: %s has fewer than 2 samples",
                       sp->what, sp->path);
    if (s)
        gm_history_free(h);
    return s;
}

int gm_history_keep(gm_history *h, const int32_t *keep, int32_t nkeep,
                    gm_err *e)
{
    if (!h || !h->x || !keep || nkeep < 1 || nkeep > h->nmode)
        return gm_err_set(e, GMSS_E_ARG, "gm_history_keep: bad arguments");
    for (int32_t i = 0; i < nkeep; i++)
        if (keep[i] < 0 || keep[i] >= h->nmode || (i && keep[i] <= keep[i - 1]))
            return gm_err_set(e, GMSS_E_ARG, "gm_history_keep: row %d", i);
    size_t C = (size_t)h->nmode;
    /* in place: destination index <= source index throughout */
    for (int32_t k = 0; k < h->nt; k++)
        for (int32_t i = 0; i < nkeep; i++)
            h->x[(size_t)i + (size_t)nkeep * k] = h->x[(size_t)keep[i] + C * k];
    h->nmode = nkeep;
    return GMSS_OK;
}
