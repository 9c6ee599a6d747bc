/* op2_records.h — an OP2 file's records, found by a walk written for the
 * tests and the fuzzer (independent of io/op2.c), and record-aware
 * mutations on them.
 *
 * The walk reads the Fortran blocks [n][n bytes][n] (n a 4-byte length in
 * the file's byte order; word size 4 or 8 from the first length) and
 * recognises the table framing of doc/formats-op2.md: a table name record
 * after a 0 marker (or at byte 0), then groups "-k 1 f" followed by the
 * record's (word count, block) pieces, and the end "-k 1 0 0".  Each group
 * is one op2r_rec.  It stops quietly at the first block that does not fit
 * (a damaged file), so whatever it found before can still be mutated.
 *
 * Mutations (op2r_mutate) change one record in a way a damaged or
 * mis-written file would: a header word (approach code, table code,
 * subcase, mode, eigenvalue, format, width), an entry word of a data record,
 * a whole record group removed (the later record numbers renumbered, so the
 * framing stays valid and only the content is inconsistent), or a
 * (header, data) pair written twice.  The framing stays valid so the
 * reader's content checks, not its framing checks, are what is exercised.
 */
#ifndef GM_OP2_RECORDS_H
#define GM_OP2_RECORDS_H

#include <stdint.h>
#include <stdlib.h>
#include <string.h>

typedef struct op2r_rec {
    char table[9];      /* the table it belongs to ("" before any) */
    int32_t tidx;       /* table ordinal in the file, 0-based */
    int64_t k;          /* record number (-2, -3, ...) */
    int64_t start;      /* offset of the -k marker block */
    int64_t data;       /* payload of the record's first piece, -1: the end group */
    int64_t dlen;       /* payload bytes of that piece */
    int64_t end;        /* offset after the group (its last piece) */
} op2r_rec;

typedef struct op2r_file {
    int big, wb;
    int64_t n;
    op2r_rec *rec;
    int32_t nrec, cap;
} op2r_file;

static inline int32_t op2r_len(const uint8_t *p, int big)
{
    uint32_t v;
    memcpy(&v, p, 4);
    if (big)
        v = __builtin_bswap32(v);
    return (int32_t)v;
}

static inline int64_t op2r_word(const op2r_file *f, const uint8_t *p)
{
    if (f->wb == 4)
        return (int64_t)op2r_len(p, f->big);
    uint64_t v;
    memcpy(&v, p, 8);
    if (f->big)
        v = __builtin_bswap64(v);
    return (int64_t)v;
}

static inline void op2r_put_word(const op2r_file *f, uint8_t *p, int64_t v)
{
    if (f->wb == 4) {
        uint32_t u = (uint32_t)(int32_t)v;
        if (f->big)
            u = __builtin_bswap32(u);
        memcpy(p, &u, 4);
    } else {
        uint64_t u = (uint64_t)v;
        if (f->big)
            u = __builtin_bswap64(u);
        memcpy(p, &u, 8);
    }
}

/* Real word (float in 32-bit files, double in 64-bit ones). */
static inline void op2r_put_real(const op2r_file *f, uint8_t *p, double v)
{
    if (f->wb == 4) {
        float x = (float)v;
        uint32_t u;
        memcpy(&u, &x, 4);
        op2r_put_word(f, p, (int64_t)(int32_t)u);
    } else {
        uint64_t u;
        memcpy(&u, &v, 8);
        op2r_put_word(f, p, (int64_t)u);
    }
}

static inline double op2r_real(const op2r_file *f, const uint8_t *p)
{
    if (f->wb == 4) {
        uint32_t u = (uint32_t)op2r_word(f, p);
        float x;
        memcpy(&x, &u, 4);
        return x;
    }
    uint64_t u = (uint64_t)op2r_word(f, p);
    double d;
    memcpy(&d, &u, 8);
    return d;
}

static inline void op2r_free(op2r_file *f)
{
    free(f->rec);
    memset(f, 0, sizeof *f);
}

/* Walk b[0..n); 0 on success (possibly with no records), -1 when b is not
 * an OP2 start or memory runs out. */
static inline int op2r_scan(const uint8_t *b, int64_t n, op2r_file *f)
{
    memset(f, 0, sizeof *f);
    f->n = n;
    if (n < 4)
        return -1;
    int32_t l0 = op2r_len(b, 0), l1 = op2r_len(b, 1);
    if (l0 == 4 || l0 == 8) {
        f->big = 0;
        f->wb = l0;
    } else if (l1 == 4 || l1 == 8) {
        f->big = 1;
        f->wb = l1;
    } else {
        return -1;
    }
    int64_t mv[4] = { 0 }, ms[4] = { 0 }; /* the markers since the last block */
    int nm = 0;
    int expect_name = 0, first = 1;
    int32_t cur = -1, tidx = -1;
    char table[9] = "";
    int64_t pos = 0;
    while (pos + 8 <= n) {
        int32_t len = op2r_len(b + pos, f->big);
        if (len < 0 || len > n - pos - 8
            || op2r_len(b + pos + 4 + len, f->big) != len)
            break;
        const uint8_t *d = b + pos + 4;
        if (len == f->wb) {
            int64_t v = op2r_word(f, d);
            if (first && v == 2)
                expect_name = 1;
            first = 0;
            if (cur >= 0 && v <= 0) {
                f->rec[cur].end = pos;
                cur = -1;
            }
            memmove(mv, mv + 1, 3 * sizeof *mv);
            memmove(ms, ms + 1, 3 * sizeof *ms);
            mv[3] = v;
            ms[3] = pos;
            nm++;
            if (v == 0 && nm >= 4 && mv[0] <= -2 && mv[1] == 1 && mv[2] == 0) {
                /* end of table: -k 1 0 0 */
                if (f->nrec == f->cap) {
                    int32_t c = f->cap ? 2 * f->cap : 64;
                    op2r_rec *r = realloc(f->rec, (size_t)c * sizeof *r);
                    if (!r)
                        return -1;
                    f->rec = r;
                    f->cap = c;
                }
                op2r_rec *r = &f->rec[f->nrec++];
                memcpy(r->table, table, sizeof r->table);
                r->tidx = tidx;
                r->k = mv[0];
                r->start = ms[0];
                r->data = -1;
                r->dlen = 0;
                r->end = pos + 8 + len;
                expect_name = 1;
                nm = 0;
            } else if (v == 0) {
                expect_name = 1; /* end of the file header: -1 0 */
            }
        } else {
            if (nm >= 4 && mv[3] > 0 && mv[0] <= -2 && mv[1] == 1) {
                if (f->nrec == f->cap) {
                    int32_t c = f->cap ? 2 * f->cap : 64;
                    op2r_rec *r = realloc(f->rec, (size_t)c * sizeof *r);
                    if (!r)
                        return -1;
                    f->rec = r;
                    f->cap = c;
                }
                cur = f->nrec++;
                op2r_rec *r = &f->rec[cur];
                memcpy(r->table, table, sizeof r->table);
                r->tidx = tidx;
                r->k = mv[0];
                r->start = ms[0];
                r->data = pos + 4;
                r->dlen = len;
                r->end = pos + 8 + len;
            } else if (cur >= 0) {
                f->rec[cur].end = pos + 8 + len;
            } else if (expect_name && nm >= 1 && mv[3] > 0) {
                size_t k = 0;
                /* 64-bit "interlaced" names: 4 characters per 8-byte word */
                int inter = f->wb == 8 && len >= 16
                            && memcmp(d + 4, "    ", 4) == 0;
                for (int i = 0; i < 8 && i < len; i++) {
                    int j = inter ? (i < 4 ? i : i + 4) : i;
                    if (j < len && d[j] > ' ' && d[j] < 127)
                        table[k++] = (char)d[j];
                }
                table[k] = '\0';
                tidx++;
                expect_name = 0;
            }
            nm = 0;
        }
        pos += 8 + len;
    }
    return 0;
}

/* The index of record k of the occ-th (0-based) table named t, -1 none. */
static inline int32_t op2r_find(const op2r_file *f, const char *t, int occ,
                                int64_t k)
{
    int32_t seen = -1, last = -2;
    for (int32_t i = 0; i < f->nrec; i++) {
        if (strcmp(f->rec[i].table, t) != 0)
            continue;
        if (f->rec[i].tidx != last) {
            seen++;
            last = f->rec[i].tidx;
        }
        if (seen == occ && f->rec[i].k == k)
            return i;
    }
    return -1;
}

/* Word w (0-based) of record i's first piece: its offset, -1 when outside. */
static inline int64_t op2r_word_at(const op2r_file *f, int32_t i, int64_t w)
{
    if (i < 0 || i >= f->nrec || f->rec[i].data < 0 || w < 0
        || (w + 1) * f->wb > f->rec[i].dlen)
        return -1;
    return f->rec[i].data + w * f->wb;
}

/* Renumber the groups of record i's table from index `from` on by delta
 * (after a group was removed or added): each -k marker's word. */
static inline void op2r_renumber(const op2r_file *f, uint8_t *b, int32_t from,
                                 int32_t tidx, int64_t delta, int64_t shift)
{
    for (int32_t j = from; j < f->nrec && f->rec[j].tidx == tidx; j++) {
        uint8_t *p = b + f->rec[j].start + shift + 4;
        op2r_put_word(f, p, op2r_word(f, p) + delta);
    }
}

/* Remove record group i from b (size *n, capacity >= *n); the table's later
 * groups are renumbered so the framing stays valid. */
static inline void op2r_remove(const op2r_file *f, uint8_t *b, int64_t *n,
                               int32_t i)
{
    const op2r_rec *r = &f->rec[i];
    int64_t len = r->end - r->start;
    op2r_renumber(f, b, i + 1, r->tidx, +1, 0);
    memmove(b + r->start, b + r->end, (size_t)(*n - r->end));
    *n -= len;
}

/* Write groups i and i+1 (a header and its data) again after i+1, the later
 * groups renumbered; needs capacity for the copy.  0, or -1 when they are
 * not a pair of one table or do not fit cap. */
static inline int op2r_duplicate_pair(const op2r_file *f, uint8_t *b,
                                      int64_t *n, int64_t cap, int32_t i)
{
    if (i < 0 || i + 1 >= f->nrec || f->rec[i].tidx != f->rec[i + 1].tidx
        || f->rec[i + 1].data < 0 || f->rec[i].end != f->rec[i + 1].start)
        return -1;
    int64_t s = f->rec[i].start, e = f->rec[i + 1].end, len = e - s;
    if (*n + len > cap)
        return -1;
    op2r_renumber(f, b, i + 2, f->rec[i].tidx, -2, 0);
    memmove(b + e + len, b + e, (size_t)(*n - e));
    memcpy(b + e, b + s, (size_t)len);
    /* the copy's record numbers follow the original's */
    op2r_put_word(f, b + e + 4, f->rec[i].k - 2);
    op2r_put_word(f, b + e + (f->rec[i + 1].start - s) + 4,
                  f->rec[i + 1].k - 2);
    *n += len;
    return 0;
}

#endif
