/* modeset.c — see modeset.h. */
#include "modeset.h"

#include <float.h>
#include <math.h>
#include <stdarg.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

void *gm_calloc_array(size_t n, size_t size)
{
    if (n == 0 || size == 0)
        return calloc(1, 1);
    if (n > SIZE_MAX / size)
        return NULL;
    return calloc(n, size);
}

void gm_read_opts_default(gm_read_opts *o)
{
    memset(o, 0, sizeof *o);
    o->want_shapes = 1;
    o->want_elements = 1;
    o->want_matrices = 1;
}

void gm_file_init(gm_file *f)
{
    memset(f, 0, sizeof *f);
    f->big_endian = -1;
}

void gm_elemres_free(gm_elemres *r)
{
    if (!r)
        return;
    free(r->comp);
    free(r->eid);
    free(r->sub);
    free(r->value);
    free(r->value32);
    free(r->scale32);
    if (r->ext_free)
        r->ext_free(r->ext);
    memset(r, 0, sizeof *r);
}

int gm_elemres_narrow(gm_elemres *r)
{
    if (!r->value || r->nitem <= 0 || r->ncomp <= 0 || r->nmode <= 0)
        return 0;
    size_t n = (size_t)r->nmode * (size_t)r->nitem * (size_t)r->ncomp;
    for (size_t i = 0; i < n; i++) {
        double v = r->value[i];
        if (isfinite(v) && (fabs(v) > FLT_MAX || (double)(float)v != v))
            return 0; /* more than float precision: stays double */
    }
    /* float i goes to bytes [4i, 4i+4), below double i+1's bytes: reading
       double i before writing float i never clobbers an unread value */
    unsigned char *b = (unsigned char *)r->value;
    for (size_t i = 0; i < n; i++) {
        double v;
        memcpy(&v, b + i * sizeof v, sizeof v);
        float f = (float)v;
        memcpy(b + i * sizeof f, &f, sizeof f);
    }
    void *p = realloc(r->value, n * sizeof(float));
    r->value32 = p ? p : (float *)(void *)r->value; /* a failed shrink keeps
                                                       the larger block */
    r->value = NULL;
    return 1;
}

int gm_elemres_scale_mode(gm_elemres *r, int32_t k, double f, gm_err *e)
{
    size_t nrow = (size_t)r->nitem * (size_t)r->ncomp;
    if (r->value) {
        double *v = r->value + (size_t)k * nrow;
        for (size_t j = 0; j < nrow; j++)
            v[j] *= f;
        return GMSS_OK;
    }
    if (!r->value32 && !r->ext) /* no values (a file's index: scale32
                                   stands for them too) */
        return GMSS_OK;
    if (!r->scale32) {
        r->scale32 = gm_calloc_array((size_t)r->nmode, sizeof *r->scale32);
        if (!r->scale32)
            return gm_err_set(e, GMSS_E_NOMEM, "element results %s %s: out "
                              "of memory for %d mode factors", r->table,
                              r->etype, r->nmode);
        for (int32_t q = 0; q < r->nmode; q++)
            r->scale32[q] = 1.0;
    }
    r->scale32[k] *= f;
    return GMSS_OK;
}

void gm_modeset_free(gm_modeset *m)
{
    if (!m)
        return;
    free(m->mode);
    free(m->point);
    free(m->shape);
    free(m->shape32);
    for (int32_t i = 0; i < m->nelemres; i++)
        gm_elemres_free(&m->elemres[i]);
    free(m->elemres);
    memset(m, 0, sizeof *m);
}

void gm_shape_copy(const gm_modeset *m, size_t i, size_t n, double *out)
{
    if (m->shape)
        memcpy(out, m->shape + i, n * sizeof *out);
    else
        for (size_t j = 0; j < n; j++)
            out[j] = (double)m->shape32[i + j];
}

size_t gm_shape_nonfinite(const gm_modeset *m)
{
    size_t n = (size_t)m->nmode * (size_t)m->npoint * 6, i = 0;
    if (!gm_modeset_has_shapes(m))
        return n;
    while (i < n && isfinite(gm_shape_at(m, i)))
        i++;
    return i;
}

const double *gm_shape_mode(const gm_modeset *m, int32_t k, double *buf)
{
    size_t n = (size_t)m->npoint * 6, i = (size_t)k * n;
    if (m->shape)
        return m->shape + i;
    gm_shape_copy(m, i, n, buf);
    return buf;
}

int gm_modeset_widen(gm_modeset *m, gm_err *e)
{
    if (m->shape || !m->shape32)
        return GMSS_OK;
    size_t n = (size_t)m->nmode * (size_t)m->npoint * 6;
    double *d = gm_calloc_array(n, sizeof *d);
    if (!d)
        return gm_err_set(e, GMSS_E_NOMEM, "out of memory widening %d modes "
                          "x %d points of shapes to double precision",
                          (int)m->nmode, (int)m->npoint);
    gm_shape_copy(m, 0, n, d);
    free(m->shape32);
    m->shape32 = NULL;
    m->shape = d;
    return GMSS_OK;
}

void gm_matrix_free(gm_matrix *a)
{
    if (!a)
        return;
    free(a->colptr);
    free(a->rowind);
    free(a->val);
    free(a->row_grid);
    free(a->row_comp);
    free(a->col_grid);
    free(a->col_comp);
    memset(a, 0, sizeof *a);
}

void gm_table_free(gm_table *t)
{
    if (!t)
        return;
    free(t->colname);
    free(t->data);
    memset(t, 0, sizeof *t);
}

void gm_file_free(gm_file *f)
{
    if (!f)
        return;
    free(f->table);
    for (int32_t i = 0; i < f->nset; i++)
        gm_modeset_free(&f->set[i]);
    free(f->set);
    for (int32_t i = 0; i < f->nmatrix; i++)
        gm_matrix_free(&f->matrix[i]);
    free(f->matrix);
    free(f->grid);
    for (int32_t i = 0; i < f->nseries; i++)
        gm_table_free(&f->series[i]);
    free(f->series);
    for (int32_t i = 0; i < f->nnotice; i++)
        free(f->notice[i]);
    free(f->notice);
    if (f->results) {
        gm_results_free(f->results);
        free(f->results);
    }
    gm_file_init(f);
}

/* Grow *arr (n elements of size sz) by one zeroed element. */
static void *grow_one(void **arr, int32_t *n, size_t sz, gm_err *e)
{
    if (*n >= INT32_MAX - 1) {
        gm_err_set(e, GMSS_E_LIMIT, "too many entries (%d)", *n);
        return NULL;
    }
    void *p = realloc(*arr, (size_t)(*n + 1) * sz);
    if (!p) {
        gm_err_set(e, GMSS_E_NOMEM, "out of memory");
        return NULL;
    }
    *arr = p;
    char *elem = (char *)p + (size_t)(*n) * sz;
    memset(elem, 0, sz);
    (*n)++;
    return elem;
}

gm_modeset *gm_file_add_set(gm_file *f, gm_err *e)
{
    return grow_one((void **)&f->set, &f->nset, sizeof(gm_modeset), e);
}

gm_matrix *gm_file_add_matrix(gm_file *f, gm_err *e)
{
    return grow_one((void **)&f->matrix, &f->nmatrix, sizeof(gm_matrix), e);
}

gm_table *gm_file_add_series(gm_file *f, gm_err *e)
{
    return grow_one((void **)&f->series, &f->nseries, sizeof(gm_table), e);
}

gm_table_info *gm_file_add_table(gm_file *f, const char *name, int64_t offset,
                                 int64_t size, const char *what, gm_err *e)
{
    gm_table_info *t = grow_one((void **)&f->table, &f->ntable,
                                sizeof(gm_table_info), e);
    if (!t)
        return NULL;
    snprintf(t->name, sizeof t->name, "%s", name ? name : "");
    t->offset = offset;
    t->size = size;
    snprintf(t->what, sizeof t->what, "%s", what ? what : "");
    return t;
}

gm_elemres *gm_modeset_add_elemres(gm_modeset *m, gm_err *e)
{
    return grow_one((void **)&m->elemres, &m->nelemres, sizeof(gm_elemres), e);
}

int gm_file_notice(gm_file *f, const gm_log *log, const char *fmt, ...)
{
    char buf[GM_ERR_MSG_MAX];
    va_list ap;
    va_start(ap, fmt);
    vsnprintf(buf, sizeof buf, fmt, ap);
    va_end(ap);
    gm_logf(log, GMSS_LOG_NOTICE, "%s", buf);
    char **p = realloc(f->notice, (size_t)(f->nnotice + 1) * sizeof *p);
    if (!p)
        return GMSS_E_NOMEM;
    f->notice = p;
    size_t n = strlen(buf) + 1;
    f->notice[f->nnotice] = malloc(n);
    if (!f->notice[f->nnotice])
        return GMSS_E_NOMEM;
    memcpy(f->notice[f->nnotice], buf, n);
    f->nnotice++;
    return GMSS_OK;
}

gm_modeset *gm_file_find_set(const gm_file *f, int32_t subcase)
{
    for (int32_t i = 0; i < f->nset; i++)
        if (f->set[i].subcase == subcase)
            return &f->set[i];
    return NULL;
}

int32_t gm_modeset_point_index(const gm_modeset *m, int32_t id)
{
    /* points are sorted ascending by id: binary search */
    int32_t lo = 0, hi = m->npoint - 1;
    while (lo <= hi) {
        int32_t mid = lo + (hi - lo) / 2;
        if (m->point[mid].id == id)
            return mid;
        if (m->point[mid].id < id)
            lo = mid + 1;
        else
            hi = mid - 1;
    }
    return -1;
}

static int rel_differs(double a, double b, double scale, double rtol)
{
    if (isnan(a) && isnan(b))
        return 0;
    double s = fmax(scale, fmax(fabs(a), fabs(b)));
    return fabs(a - b) > rtol * (s > 0 ? s : 1.0);
}

int gm_modeset_compare(const gm_modeset *a, const gm_modeset *b, double rtol,
                       char *why, size_t whylen)
{
    if (a->nmode != b->nmode) {
        snprintf(why, whylen, "mode count %d vs %d", a->nmode, b->nmode);
        return 1;
    }
    for (int32_t k = 0; k < a->nmode; k++) {
        const gm_mode *x = &a->mode[k], *y = &b->mode[k];
        if (x->id != y->id || rel_differs(x->eigenvalue, y->eigenvalue, 0, rtol)
            || rel_differs(x->cycles, y->cycles, 0, rtol)
            || rel_differs(x->genmass, y->genmass, 0, rtol)) {
            snprintf(why, whylen,
                     "mode %d: id %d/%d eigenvalue %.17g/%.17g cycles "
                     "%.17g/%.17g genmass %.17g/%.17g",
                     k, x->id, y->id, x->eigenvalue, y->eigenvalue, x->cycles,
                     y->cycles, x->genmass, y->genmass);
            return 1;
        }
    }
    if (a->npoint != b->npoint) {
        snprintf(why, whylen, "point count %d vs %d", a->npoint, b->npoint);
        return 1;
    }
    for (int32_t p = 0; p < a->npoint; p++) {
        if (a->point[p].id != b->point[p].id) {
            snprintf(why, whylen, "point %d: id %d vs %d", p, a->point[p].id,
                     b->point[p].id);
            return 1;
        }
    }
    if (gm_modeset_has_shapes(a) != gm_modeset_has_shapes(b)) {
        snprintf(why, whylen, "one set has shapes, the other not");
        return 1;
    }
    if (!gm_modeset_has_shapes(a))
        return 0;
    /* either precision on either side: compared as the values they hold */
    for (int32_t k = 0; k < a->nmode; k++) {
        size_t k0 = (size_t)k * a->npoint * 6;
        double scale = 0;
        for (size_t j = 0; j < (size_t)a->npoint * 6; j++)
            scale = fmax(scale, fabs(gm_shape_at(a, k0 + j)));
        for (size_t j = 0; j < (size_t)a->npoint * 6; j++) {
            double sa = gm_shape_at(a, k0 + j), sb = gm_shape_at(b, k0 + j);
            if (rel_differs(sa, sb, scale, rtol)) {
                snprintf(why, whylen,
                         "mode %d point %d comp %d: %.17g vs %.17g", k,
                         a->point[j / 6].id, (int)(j % 6) + 1, sa, sb);
                return 1;
            }
        }
    }
    return 0;
}

/* ---- result sets ------------------------------------------------------- */

void gm_results_free(gm_results *r)
{
    if (!r)
        return;
    for (int32_t i = 0; i < r->nset; i++) {
        gm_resultset *s = &r->set[i];
        for (int32_t g = 0; g < s->ngridres; g++) {
            free(s->gridres[g].point);
            free(s->gridres[g].value);
        }
        free(s->gridres);
        for (int32_t k = 0; k < s->nelemres; k++)
            gm_elemres_free(&s->elemres[k]);
        free(s->elemres);
    }
    free(r->set);
    free(r->grid);
    memset(r, 0, sizeof *r);
}

gm_resultset *gm_results_add_set(gm_results *r, gm_err *e)
{
    return grow_one((void **)&r->set, &r->nset, sizeof(gm_resultset), e);
}

gm_gridres *gm_resultset_add_gridres(gm_resultset *s, gm_err *e)
{
    return grow_one((void **)&s->gridres, &s->ngridres, sizeof(gm_gridres), e);
}

gm_elemres *gm_resultset_add_elemres(gm_resultset *s, gm_err *e)
{
    return grow_one((void **)&s->elemres, &s->nelemres, sizeof(gm_elemres), e);
}

gm_results *gm_file_results(gm_file *f, gm_err *e)
{
    if (!f->results) {
        f->results = calloc(1, sizeof *f->results);
        if (!f->results)
            gm_err_set(e, GMSS_E_NOMEM, "out of memory");
    }
    return f->results;
}

gm_resultset *gm_results_find_set(const gm_results *r, int32_t subcase)
{
    for (int32_t i = 0; r && i < r->nset; i++)
        if (r->set[i].subcase == subcase)
            return &r->set[i];
    return NULL;
}
