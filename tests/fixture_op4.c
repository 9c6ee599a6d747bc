/* fixture_op4.c — see fixture_op4.h. */
#include "fixture_op4.h"

#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

/* ---- binary -------------------------------------------------------------- */

typedef struct wbuf {
    unsigned char *p;
    size_t n, cap;
} wbuf;

static int wb_put(wbuf *b, const void *src, size_t n)
{
    if (b->n + n > b->cap) {
        size_t c = b->cap ? b->cap : 256;
        while (c < b->n + n)
            c *= 2;
        unsigned char *q = realloc(b->p, c);
        if (!q)
            return -1;
        b->p = q;
        b->cap = c;
    }
    memcpy(b->p + b->n, src, n);
    b->n += n;
    return 0;
}

static void bswap(unsigned char *p, size_t n)
{
    for (size_t i = 0; i < n / 2; i++) {
        unsigned char t = p[i];
        p[i] = p[n - 1 - i];
        p[n - 1 - i] = t;
    }
}

static int host_big(void)
{
    const uint16_t one = 1;
    unsigned char c;
    memcpy(&c, &one, 1);
    return c == 0;
}

static int wb_u32(wbuf *b, uint32_t v, int big)
{
    unsigned char t[4];
    memcpy(t, &v, 4);
    if (big != host_big())
        bswap(t, 4);
    return wb_put(b, t, 4);
}

static int wb_int(wbuf *b, int64_t v, int w, int big)
{
    unsigned char t[8];
    if (w == 4) {
        int32_t x = (int32_t)v;
        memcpy(t, &x, 4);
    } else {
        memcpy(t, &v, 8);
    }
    if (big != host_big())
        bswap(t, (size_t)w);
    return wb_put(b, t, (size_t)w);
}

static int wb_real(wbuf *b, double v, int vb, int big)
{
    unsigned char t[8];
    if (vb == 4) {
        float f = (float)v;
        memcpy(t, &f, 4);
    } else {
        memcpy(t, &v, 8);
    }
    if (big != host_big())
        bswap(t, (size_t)vb);
    return wb_put(b, t, (size_t)vb);
}

/* First and last nonzero row of column j, -1 when the column is zero. */
static int col_range(const fx_op4_matrix *m, int j, int *first, int *last)
{
    *first = *last = -1;
    for (int i = 0; i < m->nrow; i++)
        if (m->a[(size_t)j * m->nrow + i] != 0) {
            if (*first < 0)
                *first = i;
            *last = i;
        }
    return *first;
}

static int write_binary(FILE *f, const fx_op4_matrix *mm, int nmat,
                        const fx_op4_opts *o)
{
    const int w = o->word8 ? 8 : 4, big = o->big_endian;
    const int vb = o->type == 1 ? w : 8, wper = vb / w;
    const int hw = o->sparse == FX_OP4_BIGMAT ? 2 : 1;
    wbuf b = { 0 };
    int rc = 0;
    for (int k = 0; k < nmat && !rc; k++) {
        const fx_op4_matrix *m = &mm[k];
        char name[16];
        memset(name, ' ', sizeof name);
        memcpy(name, m->name, strlen(m->name) < 8 ? strlen(m->name) : 8);
        rc |= wb_u32(&b, (uint32_t)(6 * w), big);
        rc |= wb_int(&b, m->ncol, w, big);
        rc |= wb_int(&b, o->sparse == FX_OP4_BIGMAT ? -m->nrow : m->nrow, w,
                     big);
        rc |= wb_int(&b, m->form, w, big);
        rc |= wb_int(&b, o->type, w, big);
        rc |= wb_put(&b, name, (size_t)(2 * w));
        rc |= wb_u32(&b, (uint32_t)(6 * w), big);
        for (int j = 0; j < m->ncol && !rc; j++) {
            int first, last;
            if (col_range(m, j, &first, &last) < 0)
                continue;
            const double *c = m->a + (size_t)j * m->nrow;
            int64_t nwords = 0;
            if (o->sparse == FX_OP4_DENSE) {
                nwords = (int64_t)(last - first + 1) * wper;
            } else {
                for (int i = first; i <= last; i++)
                    if (c[i] != 0 && (i == first || c[i - 1] == 0))
                        nwords += hw;
                for (int i = first; i <= last; i++)
                    nwords += c[i] != 0 ? wper : 0;
            }
            uint32_t reclen = (uint32_t)((3 + nwords) * w);
            rc |= wb_u32(&b, reclen, big);
            rc |= wb_int(&b, j + 1, w, big);
            rc |= wb_int(&b, o->sparse == FX_OP4_DENSE ? first + 1 : 0, w,
                         big);
            rc |= wb_int(&b, nwords, w, big);
            if (o->sparse == FX_OP4_DENSE) {
                for (int i = first; i <= last; i++)
                    rc |= wb_real(&b, c[i], vb, big);
            } else {
                int i = first;
                while (i <= last) {
                    if (c[i] == 0) {
                        i++;
                        continue;
                    }
                    int e = i;
                    while (e + 1 <= last && c[e + 1] != 0)
                        e++;
                    int64_t L = (int64_t)(e - i + 1) * wper;
                    if (hw == 2) {
                        rc |= wb_int(&b, L + 1, w, big);
                        rc |= wb_int(&b, i + 1, w, big);
                    } else {
                        rc |= wb_int(&b, (i + 1) + ((L + 1) << 16), w, big);
                    }
                    for (int q = i; q <= e; q++)
                        rc |= wb_real(&b, c[q], vb, big);
                    i = e + 1;
                }
            }
            rc |= wb_u32(&b, reclen, big);
        }
        /* closing record: column ncol+1, row 1, one value */
        uint32_t reclen = (uint32_t)((3 + wper) * w);
        rc |= wb_u32(&b, reclen, big);
        rc |= wb_int(&b, m->ncol + 1, w, big);
        rc |= wb_int(&b, 1, w, big);
        rc |= wb_int(&b, 1, w, big); /* NASTRAN writes 1 even for RD */
        rc |= wb_real(&b, 1.0, vb, big);
        rc |= wb_u32(&b, reclen, big);
    }
    if (!rc && fwrite(b.p, 1, b.n, f) != b.n)
        rc = -1;
    free(b.p);
    return rc ? -1 : 0;
}

/* ---- text ---------------------------------------------------------------- */

#define PERLINE 3

static void text_values(FILE *f, const double *v, int n)
{
    for (int i = 0; i < n; i++) {
        fprintf(f, "%23.16E", v[i]);
        if ((i + 1) % PERLINE == 0 || i + 1 == n)
            fputc('\n', f);
    }
}

static int write_text(FILE *f, const fx_op4_matrix *mm, int nmat,
                      const fx_op4_opts *o)
{
    const int wper = o->type == 1 ? 1 : 2;
    const int hw = o->sparse == FX_OP4_BIGMAT ? 2 : 1;
    for (int k = 0; k < nmat; k++) {
        const fx_op4_matrix *m = &mm[k];
        fprintf(f, "%8d%8d%8d%8d%-8.8s1P,3E23.16\n", m->ncol,
                o->sparse == FX_OP4_BIGMAT ? -m->nrow : m->nrow, m->form,
                o->type, m->name);
        for (int j = 0; j < m->ncol; j++) {
            int first, last;
            if (col_range(m, j, &first, &last) < 0)
                continue;
            const double *c = m->a + (size_t)j * m->nrow;
            if (o->sparse == FX_OP4_DENSE) {
                fprintf(f, "%8d%8d%8d\n", j + 1, first + 1, last - first + 1);
                text_values(f, c + first, last - first + 1);
                continue;
            }
            long nwords = 0;
            for (int i = first; i <= last; i++) {
                if (c[i] != 0 && (i == first || c[i - 1] == 0))
                    nwords += hw;
                nwords += c[i] != 0 ? wper : 0;
            }
            fprintf(f, "%8d%8d%8ld\n", j + 1, 0, nwords);
            int i = first;
            while (i <= last) {
                if (c[i] == 0) {
                    i++;
                    continue;
                }
                int e = i;
                while (e + 1 <= last && c[e + 1] != 0)
                    e++;
                long L = (long)(e - i + 1) * wper;
                if (hw == 2)
                    fprintf(f, "%8ld%8d\n", L + 1, i + 1);
                else
                    fprintf(f, "%11ld\n", (long)(i + 1) + ((L + 1) << 16));
                text_values(f, c + i, e - i + 1);
                i = e + 1;
            }
        }
        const double one = 1.0;
        fprintf(f, "%8d%8d%8d\n", m->ncol + 1, 1, 1);
        text_values(f, &one, 1);
    }
    return ferror(f) ? -1 : 0;
}

int fx_op4_write(const char *path, const fx_op4_matrix *m, int nmat,
                 const fx_op4_opts *o)
{
    if (!path || !m || nmat < 1 || !o || (o->type != 1 && o->type != 2)
        || o->sparse < 0 || o->sparse > 2)
        return -1;
    FILE *f = fopen(path, o->binary ? "wb" : "w");
    if (!f)
        return -1;
    int rc = o->binary ? write_binary(f, m, nmat, o) : write_text(f, m, nmat, o);
    if (fclose(f) != 0)
        rc = -1;
    return rc;
}

/* ---- structured mutation ----------------------------------------------- */

const int64_t fx_op4_extreme[FX_OP4_NEXTREME] = {
    INT64_MIN, INT64_MIN + 1, -1, 0, 1, INT32_MAX, (int64_t)INT32_MAX + 1,
    INT64_MAX - 1, INT64_MAX, ((int64_t)1 << 48) + 1};

static uint32_t get_u32(const unsigned char *p, int big)
{
    return big ? (uint32_t)p[0] << 24 | (uint32_t)p[1] << 16
                     | (uint32_t)p[2] << 8 | p[3]
               : (uint32_t)p[3] << 24 | (uint32_t)p[2] << 16
                     | (uint32_t)p[1] << 8 | p[0];
}

int fx_op4_records(const unsigned char *p, size_t n, int big, size_t *body,
                   size_t *len, int max)
{
    size_t off = 0;
    int k = 0;
    while (k < max && n - off >= 8) {
        size_t L = get_u32(p + off, big);
        if (L > n - off - 8 || get_u32(p + off + 4 + L, big) != L)
            break;
        body[k] = off + 4;
        len[k] = L;
        k++;
        off += L + 8;
    }
    return k;
}

void fx_op4_put_word(unsigned char *p, int w, int big, int64_t v)
{
    uint64_t u = (uint64_t)v;
    for (int i = 0; i < w; i++) {
        int shift = 8 * (big ? w - 1 - i : i);
        p[i] = (unsigned char)(u >> shift);
    }
}
