/* elemsrc.c — row blocks of modal element forces read from their OP2 with
 * pread (see elemsrc.h). */
#include "elemsrc.h"

#include <errno.h>
#include <fcntl.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "bytes.h"

void gm_elemidx_free(void *p)
{
    gm_elemidx *x = p;
    if (!x)
        return;
    free(x->order);
    free(x->pfirst);
    free(x->poff);
    free(x->plog);
    free(x->plen);
    free(x);
}

int gm_elemidx_begin(gm_elemidx *x, gm_err *e)
{
    int64_t *p = realloc(x->pfirst, (size_t)(x->nrec + 2) * sizeof *p);
    if (!p)
        return gm_err_set(e, GMSS_E_NOMEM, "element index: out of memory");
    x->pfirst = p;
    x->pfirst[x->nrec] = x->npiece;
    x->nrec++;
    x->pfirst[x->nrec] = x->npiece;
    return GMSS_OK;
}

int gm_elemidx_piece(gm_elemidx *x, int64_t off, int64_t logical,
                     int64_t len, gm_err *e)
{
    if (x->npiece == x->cap) {
        int64_t cap = x->cap ? 2 * x->cap : 64;
        int64_t *a = realloc(x->poff, (size_t)cap * sizeof *a);
        if (a)
            x->poff = a;
        int64_t *b = a ? realloc(x->plog, (size_t)cap * sizeof *b) : NULL;
        if (b)
            x->plog = b;
        int64_t *c = b ? realloc(x->plen, (size_t)cap * sizeof *c) : NULL;
        if (!c)
            return gm_err_set(e, GMSS_E_NOMEM, "element index: out of memory");
        x->plen = c;
        x->cap = cap;
    }
    x->poff[x->npiece] = off;
    x->plog[x->npiece] = logical;
    x->plen[x->npiece] = len;
    x->npiece++;
    x->pfirst[x->nrec] = x->npiece;
    return GMSS_OK;
}

/* Bytes [lo, lo + n) of file record j into buf, across its pieces. */
static int idx_read(const gm_elemsrc_op2 *s, const gm_elemidx *x, int32_t j,
                    int64_t lo, int64_t n, unsigned char *buf, gm_err *e)
{
    int64_t a = x->pfirst[j], b = x->pfirst[j + 1] - 1;
    while (a < b) { /* last piece starting at or before lo */
        int64_t mid = a + (b - a + 1) / 2;
        if (x->plog[mid] <= lo)
            a = mid;
        else
            b = mid - 1;
    }
    int64_t got = 0;
    for (int64_t p = a; got < n && p < x->pfirst[j + 1]; p++) {
        int64_t in = lo + got - x->plog[p];
        int64_t c = x->plen[p] - in;
        if (in < 0 || c <= 0)
            continue;
        if (c > n - got)
            c = n - got;
        int64_t off = x->poff[p] + in;
        while (c > 0) {
            ssize_t r = pread(s->fd, buf + got, (size_t)c, (off_t)off);
            if (r <= 0)
                return gm_err_set(e, GMSS_E_IO, "%s: element forces: pread "
                                  "of %lld bytes at byte %lld: %s", s->path,
                                  (long long)c, (long long)off,
                                  r < 0 ? strerror(errno)
                                        : "end of file (file changed?)");
            got += r;
            off += r;
            c -= r;
        }
    }
    if (got != n)
        return gm_err_set(e, GMSS_E_FORMAT, "%s: element forces: record %d "
                          "holds no bytes %lld..%lld (index and file "
                          "disagree)", s->path, (int)j, (long long)lo,
                          (long long)(lo + n - 1));
    return GMSS_OK;
}

static int op2_rows(void *ctx, int32_t b, size_t r0, size_t n, float *dst,
                    gm_err *e)
{
    const gm_elemsrc_op2 *s = ctx;
    if (b < 0 || b >= s->m->nelemres)
        return gm_err_set(e, GMSS_E_ARG, "element source: no block %d", b);
    const gm_elemres *r = &s->m->elemres[b];
    const gm_elemidx *x = r->ext;
    size_t nrow = (size_t)r->nitem * (size_t)r->ncomp;
    if (!x || r->value || r->value32 || n == 0 || r0 + n > nrow ||
        x->sw != r->ncomp)
        return gm_err_set(e, GMSS_E_ARG, "element source: %s %s rows "
                          "%zu..%zu: not an indexed block of %zu rows",
                          r->table, r->etype, r0, r0 + n - 1, nrow);
    size_t sw = (size_t)x->sw, nsub = (size_t)x->nsub;
    size_t e0 = r0 / sw / nsub, e1 = (r0 + n - 1) / sw / nsub;
    int64_t lo = (int64_t)e0 * x->ent, len = (int64_t)(e1 - e0 + 1) * x->ent;
    unsigned char *buf = malloc((size_t)len);
    if (!buf)
        return gm_err_set(e, GMSS_E_NOMEM, "element source: out of memory");
    int rc = GMSS_OK;
    for (int32_t k = 0; k < x->nmode && !rc; k++) {
        rc = idx_read(s, x, x->order[k], lo, len, buf, e);
        float *d = dst + (size_t)k * n;
        /* row r0 + i = (entry en, sub-row sub, component c), stepped
           without a division per value */
        size_t item = r0 / sw, c = r0 % sw, en = item / nsub,
               sub = item % nsub;
        const unsigned char *q = buf + (en - e0) * (size_t)x->ent +
                                 4 * ((size_t)(1 + x->lead) + sub * sw);
        for (size_t i = 0; !rc && i < n; i++) {
            d[i] = gm_get_f32(q + 4 * c, x->big);
            if (++c == sw) {
                c = 0;
                if (++sub == nsub) {
                    sub = 0;
                    en++;
                }
                q = buf + (en - e0) * (size_t)x->ent +
                    4 * ((size_t)(1 + x->lead) + sub * sw);
            }
        }
    }
    free(buf);
    return rc;
}

int gm_elemsrc_op2_open(const char *path, const gm_modeset *m,
                        gm_elemsrc_op2 *s, gm_elem_source *src, gm_err *e)
{
    memset(s, 0, sizeof *s);
    s->fd = -1;
    for (int32_t b = 0; b < m->nelemres; b++) {
        const gm_elemres *r = &m->elemres[b];
        const gm_elemidx *x = r->ext;
        if (!r->value && !r->value32 &&
            (!x || x->nmode != r->nmode || x->sw != r->ncomp))
            return gm_err_set(e, GMSS_E_ARG, "%s: element results %s %s "
                              "hold no values and no index", path, r->table,
                              r->etype);
    }
    snprintf(s->path, sizeof s->path, "%s", path);
    s->fd = open(path, O_RDONLY | O_CLOEXEC);
    if (s->fd < 0)
        return gm_err_set(e, GMSS_E_IO, "%s: cannot open: %s", path,
                          strerror(errno));
    s->m = m;
    src->rows = op2_rows;
    src->ctx = s;
    return GMSS_OK;
}

void gm_elemsrc_op2_close(gm_elemsrc_op2 *s)
{
    if (s && s->fd >= 0)
        close(s->fd);
    if (s)
        s->fd = -1;
}
