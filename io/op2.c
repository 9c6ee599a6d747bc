/* op2.c — NASTRAN OP2 reader; see op2.h for the format outline.
 *
 * Reading order, top to bottom:
 *   1. framing: Fortran blocks, markers, logical records, a record reader
 *      that hands out entries across continuation pieces;
 *   2. the table walker (-k 1 f groups) and name / title decoding;
 *   3. table handlers: LAMA, eigenvectors, element results, OGPWG, GEOM1,
 *      BGPDT, DMAP matrices, everything else skipped into the inventory;
 *   4. finishing: mode sets per subcase, LAMA merged in, element results in
 *      mode-set order, output coordinate systems from the grids.
 *
 * Facts about layouts (word positions, element result layouts, approach
 * codes) follow the MSC/NX DMAP guides as also documented by pyNastran's
 * reader; no code is taken from it.
 */
/* posix_memalign / madvise(MADV_HUGEPAGE) for the large shape array */
#define _DEFAULT_SOURCE 1

#include "op2.h"
#include "elemsrc.h"

#include <ctype.h>
#include <math.h>
#include <pthread.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/mman.h>
#include <unistd.h>

#include "bytes.h"

/* ---- layout constants ------------------------------------------------ */
#define OP2_HDR_WORDS 146      /* results table header record ("table 3") */
#define OP2_TITLE_WORD 50      /* 0-based word of the 32-word title */
#define OP2_LAMA_WIDE 7        /* mode, order, eigen, radians, cycles, m, k */
#define OP2_OGPWG_WORDS 78     /* MO(36) S(9) mass/cg(12) IS(9) IQ(3) Q(9) */
#define OP2_GRID_WIDE 8        /* GEOM1 GRID: id cp x1 x2 x3 cd ps seid */
#define OP2_GRID_KEY 4501      /* GEOM1 record key of GRID cards */
#define OP2_GRID_KEY_DP 1120001 /* third key word: coordinates in doubles */
#define OP2_GRID_WIDE_DP 11    /* id cp x1 x2 x3 (2 words each) cd ps seid */
#define OP2_MAX_ENTRY_WORDS 512 /* widest entry decoded (CBEAM stress 111) */
#define OP2_TWO_PI 6.283185307179586476925286766559
#define OP2_DEG 0.017453292519943295769236907684886 /* pi / 180 */

/* analysis codes (approach_code / 10) */
enum { OP2_AN_MODES = 2, OP2_AN_CMODES = 9 };

typedef struct op2 {
    const char *path;
    const gm_map *map;      /* the open file (not mapped): gm_map_pread */
    int64_t size;
    /* Framing and bulk values are read through this window, filled with
     * pread, never through the map (gm_map_pread says why): wbuf holds file
     * bytes [wstart, wstart + wlen); a miss fetches max(n, wahead) bytes. */
    unsigned char *wbuf;
    int64_t wcap, wstart, wlen, wahead;
    /* a large window's small misses (markers and lengths at the far end of
     * a piece) go here, so the window still holds the piece's values */
    unsigned char side[64];
    int64_t sstart, slen;
    /* entries, headers, names and matrix strings of the tables other than
     * the eigenvector values: bytes [bstart, bstart + blen) of the file,
     * filled OP2_BULK_BYTES at a time (allocated on first use; a copy of
     * the state, a stream or a thread's job, starts without one) */
    unsigned char *bbuf;
    int64_t bstart, blen;
    /* > 0: a miss right after the window (small blocks in a row) fetches
     * this many bytes, a miss after a jump (over a large payload, a probe)
     * only OP2_WIN_SMALL, so the walk does not copy the payloads of large
     * records: the table walk's window (OP2_WIN_FRAMING), and a stream over
     * records smaller than its window (the whole window) */
    int64_t adaptive;
    int big;                /* 1 big-endian */
    int wb;                 /* word bytes, 4 or 8 */
    gm_file *f;
    gm_read_opts o;
    gm_err *e;
    char table[32];         /* current table name, "(header)" before any */
    int64_t table_off;
    /* op2_record may skip over runs of identical full pieces (predict),
     * checked later; npredicted counts the records it did that for */
    int predict, nopredict;
    int64_t npredicted;
    /* collected while reading, merged when finishing */
    struct op2_lama *lama; int32_t nlama;
    /* subcases whose mode sets came from complex eigenvectors: LAMA's real
     * eigenvalues are not theirs */
    int64_t *cplx_sub; int32_t ncplx;
    /* the subcases of modal tables (eigenvectors, modal element results)
     * left out by the subcase selection: the first one and how many
     * distinct ones (a LAMA without a subcase id belongs to them) */
    int64_t skipped_sub; int32_t nskipped_sub;
    struct op2_pend *pend; int32_t npend;
    int grids_from_geom1;
    char pvt0_what[96];     /* PVT0's inventory line (op2_h_pvt0) */
} op2;

/* One logical record: (marker n>0, block)+ pieces. */
typedef struct op2_rec {
    int64_t off;      /* offset of its first word-count marker, -1 empty */
    int64_t nbytes;   /* payload bytes over all pieces */
    int32_t npiece;
    int32_t mismatch; /* some piece's word count disagreed with its block */
    int32_t k;        /* record number -2, -3, ... */
    int32_t flag;     /* third marker of the group: 0 data, 1 matrix column */
    int32_t predicted;/* pieces skipped over by op2_gallop, not yet read */
    int64_t end;      /* offset after its last piece */
} op2_rec;

/* ---- 1. framing ------------------------------------------------------- */

static int op2_fail(op2 *r, int status, int64_t off, const char *fmt, ...)
#if defined(__GNUC__)
    __attribute__((format(printf, 4, 5)))
#endif
    ;

static int op2_fail(op2 *r, int status, int64_t off, const char *fmt, ...)
{
    char msg[GM_ERR_MSG_MAX];
    va_list ap;
    va_start(ap, fmt);
    vsnprintf(msg, sizeof msg, fmt, ap);
    va_end(ap);
    return gm_err_set(r->e, status, "%s: table %s: byte %lld: %s", r->path,
                      r->table, (long long)off, msg);
}

static inline int64_t op2_int(const op2 *r, const unsigned char *q)
{
    return r->wb == 4 ? (int64_t)gm_get_i32(q, r->big) : gm_get_i64(q, r->big);
}

static inline double op2_flt(const op2 *r, const unsigned char *q)
{
    return r->wb == 4 ? (double)gm_get_f32(q, r->big) : gm_get_f64(q, r->big);
}

/* a 4-byte real as the file holds it (32-bit files only) */
static inline float op2_flt32(const op2 *r, const unsigned char *q)
{
    return gm_get_f32(q, r->big);
}

#define OP2_WIN_SMALL ((int64_t)64)          /* framing walks */
#define OP2_WIN_LARGE ((int64_t)1 << 20)     /* value streams */
#define OP2_WIN_MIN ((int64_t)64 << 10)      /* ... of records this small */
#define OP2_WIN_FRAMING ((int64_t)16 << 10)  /* walks over small records */
#define OP2_WIN_NEAR ((int64_t)4 << 10)      /* "right after the window" */

/* Window of wcap bytes with misses fetching ahead bytes (0 on success). */
static int op2_win_init(op2 *r, int64_t wcap, int64_t ahead)
{
    r->wbuf = malloc((size_t)wcap);
    r->wcap = wcap;
    r->wstart = 0;
    r->wlen = 0;
    r->wahead = ahead;
    r->slen = 0;
    return r->wbuf ? GMSS_OK
                   : gm_err_set(r->e, GMSS_E_NOMEM, "%s: out of memory",
                                r->path);
}

static void op2_win_free(op2 *r)
{
    free(r->wbuf);
    r->wbuf = NULL;
    r->wlen = 0;
    free(r->bbuf);
    r->bbuf = NULL;
    r->blen = 0;
}

#define OP2_BULK_BYTES ((int64_t)64 << 10)

/* n (<= OP2_BULK_BYTES) bytes at off, inside the file, from the bulk
 * window; NULL with r->e set when the read fails.  Valid until the next
 * call. */
static const unsigned char *op2_bulk(op2 *r, int64_t off, int64_t n)
{
    if (r->bbuf && off >= r->bstart && off + n <= r->bstart + r->blen)
        return r->bbuf + (off - r->bstart);
    if (!r->bbuf && !(r->bbuf = malloc((size_t)OP2_BULK_BYTES))) {
        gm_err_set(r->e, GMSS_E_NOMEM, "%s: out of memory", r->path);
        return NULL;
    }
    int64_t len = OP2_BULK_BYTES;
    if (len > r->size - off)
        len = r->size - off;
    r->blen = 0;
    if (n > len) {
        gm_err_set(r->e, GMSS_E_INTERNAL, "%s: byte %lld: a %lld-byte read "
                   "past the end or beyond the window", r->path,
                   (long long)off, (long long)n);
        return NULL;
    }
    if (gm_map_pread(r->map, off, len, r->bbuf, r->e))
        return NULL;
    r->bstart = off;
    r->blen = len;
    return r->bbuf;
}

/* n (<= wcap) bytes at off, inside the file (the caller has checked), from
 * the window; NULL with r->e set when the read fails. */
static const unsigned char *op2_at(op2 *r, int64_t off, int64_t n)
{
    if (off >= r->wstart && off + n <= r->wstart + r->wlen)
        return r->wbuf + (off - r->wstart);
    if (r->adaptive) {
        /* 100 000 one-point modes: ~10 small blocks per mode, one pread
         * per 16 KB (64 KB) instead of one per block: 26 -> 2.5 us a mode */
        int64_t gap = off - (r->wstart + r->wlen);
        int64_t len = gap >= 0 && gap < OP2_WIN_NEAR && r->wlen > 0
                          ? r->adaptive : OP2_WIN_SMALL;
        if (len < n)
            len = n;
        if (len > r->wcap)
            len = r->wcap;
        if (len > r->size - off)
            len = r->size - off;
        r->wlen = 0;
        if (n > len) {
            gm_err_set(r->e, GMSS_E_INTERNAL, "%s: byte %lld: no window for "
                       "a %lld-byte read", r->path, (long long)off,
                       (long long)n);
            return NULL;
        }
        if (gm_map_pread(r->map, off, len, r->wbuf, r->e))
            return NULL;
        r->wstart = off;
        r->wlen = len;
        return r->wbuf;
    }
    if (r->wcap > (int64_t)sizeof r->side && n <= (int64_t)sizeof r->side) {
        if (off >= r->sstart && off + n <= r->sstart + r->slen)
            return r->side + (off - r->sstart);
        int64_t sl = (int64_t)sizeof r->side;
        if (sl > r->size - off)
            sl = r->size - off;
        r->slen = 0;
        if (n > sl || gm_map_pread(r->map, off, sl, r->side, r->e)) {
            if (n > sl)
                gm_err_set(r->e, GMSS_E_INTERNAL, "%s: byte %lld: a %lld-byte "
                           "read past the end", r->path, (long long)off,
                           (long long)n);
            return NULL;
        }
        r->sstart = off;
        r->slen = sl;
        return r->side;
    }
    int64_t len = n > r->wahead ? n : r->wahead;
    if (len > r->wcap)
        len = r->wcap;
    if (len > r->size - off)
        len = r->size - off;
    r->wlen = 0;
    if (!r->wbuf || n > len) {
        gm_err_set(r->e, GMSS_E_INTERNAL, "%s: byte %lld: no window for a "
                   "%lld-byte read", r->path, (long long)off, (long long)n);
        return NULL;
    }
    if (gm_map_pread(r->map, off, len, r->wbuf, r->e))
        return NULL;
    r->wstart = off;
    r->wlen = len;
    return r->wbuf;
}

/* The Fortran block at pos: payload at *data (offset), *len bytes; *next is
 * the offset after the trailing length. */
static int op2_block(op2 *r, int64_t pos, int64_t *data, int64_t *len,
                     int64_t *next)
{
    *data = *len = *next = 0; /* defined on every return */
    if (pos + 4 > r->size)
        return op2_fail(r, GMSS_E_FORMAT, pos,
                        "file ends inside a record length marker "
                        "(file is %lld bytes; truncated?)",
                        (long long)r->size);
    const unsigned char *b = op2_at(r, pos, 4);
    if (!b)
        return r->e->status;
    int32_t n = gm_get_i32(b, r->big);
    if (n < 0)
        return op2_fail(r, GMSS_E_FORMAT, pos,
                        "negative record length %d", (int)n);
    if ((int64_t)n > r->size - pos - 8)
        return op2_fail(r, GMSS_E_FORMAT, pos,
                        "record length %d runs past the end of the file "
                        "(%lld bytes left; truncated or a lying length)",
                        (int)n, (long long)(r->size - pos - 4));
    if (!(b = op2_at(r, pos + 4 + n, 4)))
        return r->e->status;
    int32_t n2 = gm_get_i32(b, r->big);
    if (n2 != n)
        return op2_fail(r, GMSS_E_FORMAT, pos,
                        "record length markers disagree: leading %d, "
                        "trailing %d at byte %lld",
                        (int)n, (int)n2, (long long)(pos + 4 + n));
    *data = pos + 4;
    *len = n;
    *next = pos + 8 + n;
    return GMSS_OK;
}

/* A one-word block (a marker) at pos. */
static int op2_marker(op2 *r, int64_t pos, int64_t *val, int64_t *next)
{
    *val = 0;
    int64_t d, n;
    int rc = op2_block(r, pos, &d, &n, next);
    if (rc)
        return rc;
    if (n != r->wb)
        return op2_fail(r, GMSS_E_FORMAT, pos,
                        "expected a %d-byte marker, found a %lld-byte block",
                        r->wb, (long long)n);
    const unsigned char *b = op2_at(r, d, r->wb);
    if (!b)
        return r->e->status;
    *val = op2_int(r, b);
    return GMSS_OK;
}

/* Peek: 1 and *val if a marker block starts at pos, 0 if pos is at EOF or
 * the block there is not one word long (or cannot be read: the read that
 * follows reports it). */
static int op2_peek_marker(op2 *r, int64_t pos, int64_t *val)
{
    if (pos + 8 + r->wb > r->size)
        return 0;
    gm_err keep = *r->e;
    const unsigned char *b = op2_at(r, pos, 8 + r->wb);
    if (!b) {
        *r->e = keep;
        return 0;
    }
    if (gm_get_i32(b, r->big) != r->wb
        || gm_get_i32(b + 4 + r->wb, r->big) != r->wb)
        return 0;
    *val = op2_int(r, b + 4);
    return 1;
}

/* Read the logical record starting at pos (a positive word-count marker):
 * every (marker, block) piece until a marker <= 0 or EOF. */
/* Runs of full pieces at least this long are skipped over (predict). */
#define OP2_PREDICT_MIN ((int64_t)16 << 10)

/* 1 when a piece of the same framing as the one whose first n bytes are
 * pat starts at pos and ends inside the file. */
static int op2_probe(op2 *r, int64_t pos, int64_t stride,
                     const unsigned char *pat, int n)
{
    if (pos > r->size - stride)
        return 0;
    gm_err keep = *r->e;
    const unsigned char *b = op2_at(r, pos, n);
    if (!b) {
        *r->e = keep;
        return 0;
    }
    return memcmp(b, pat, (size_t)n) == 0;
}

/* How many pieces from pos on look like the one before (same markers and
 * length, stride bytes apart): found with O(log count) probes, exponential
 * then binary, on the assumption that they run unbroken to a last, shorter
 * piece, as NASTRAN writes long records.  Not a check: the pieces skipped
 * are read when the record's values are, and any disagreement makes the
 * whole file read again without prediction (gm_op2_read). */
static int64_t op2_gallop(op2 *r, int64_t pos, int64_t stride,
                          const unsigned char *pat, int n)
{
    int64_t lo = 0, hi, step = 1;
    for (;;) {
        int64_t j = lo + step - 1;
        if (j > (r->size - pos) / stride || !op2_probe(r, pos + j * stride,
                                                      stride, pat, n)) {
            hi = j;
            break;
        }
        lo = j + 1;
        step *= 2;
    }
    while (lo < hi) { /* probe(lo - 1) holds, probe(hi) does not */
        int64_t mid = lo + (hi - lo) / 2;
        if (op2_probe(r, pos + mid * stride, stride, pat, n))
            lo = mid + 1;
        else
            hi = mid;
    }
    return lo;
}

static int op2_record(op2 *r, int64_t pos, op2_rec *rec, int64_t *next)
{
    rec->off = pos;
    rec->nbytes = 0;
    rec->npiece = 0;
    rec->mismatch = 0;
    rec->predicted = 0;
    /* the framing of the last piece, for predict */
    unsigned char pat[12 + 8];
    const int patn = 12 + r->wb;
    int64_t plen = -1, pstride = 0, same = 0;
    for (;;) {
        int64_t n, after, d, len, start = pos;
        int rc = op2_marker(r, pos, &n, &after);
        if (rc)
            return rc;
        if (n <= 0)
            break;
        rc = op2_block(r, after, &d, &len, &pos);
        if (rc)
            return rc;
        /* a word count the file cannot hold is a lie too (and n * wb
           must not overflow) */
        if (n > r->size / r->wb || len != n * r->wb)
            rec->mismatch = 1;
        rec->nbytes += len;
        rec->npiece++;
        if (r->predict && !r->nopredict && len >= OP2_PREDICT_MIN
            && !rec->mismatch) {
            if (len == plen && pos - start == pstride) {
                same++;
            } else {
                const unsigned char *b = op2_at(r, start, patn);
                if (!b)
                    return r->e->status;
                memcpy(pat, b, (size_t)patn);
                plen = len;
                pstride = pos - start;
                same = 1;
            }
            if (same >= 2) {
                int64_t k = op2_gallop(r, pos, pstride, pat, patn);
                if (k > 0) {
                    rec->nbytes += k * len;
                    rec->npiece += (int32_t)k;
                    pos += k * pstride;
                    if (!rec->predicted)
                        r->npredicted++;
                    rec->predicted = 1;
                }
                same = 0;
            }
        }
        int64_t v;
        if (pos >= r->size || !op2_peek_marker(r, pos, &v) || v <= 0)
            break;
    }
    rec->end = pos;
    *next = pos;
    return GMSS_OK;
}

/* Sequential reader over one record's pieces. */
typedef struct op2_rd {
    op2 *r;
    int64_t pos;      /* offset of the next piece's marker */
    int64_t q;        /* offset of the unread part of the current piece */
    int64_t qleft;    /* bytes unread in the current piece */
    int64_t left;     /* bytes unread in the record */
    int64_t end;      /* where the record ends */
    int predicted;    /* check the pieces against the prediction */
} op2_rd;

static void op2_rd_init(op2_rd *d, op2 *r, const op2_rec *rec)
{
    d->r = r;
    d->pos = rec->off;
    d->q = rec->off;
    d->qleft = 0;
    d->left = rec->nbytes;
    d->end = rec->end;
    d->predicted = rec->predicted;
}

static int op2_rd_piece(op2_rd *d)
{
    int64_t n, after, len;
    int rc = op2_marker(d->r, d->pos, &n, &after);
    if (rc)
        return rc;
    rc = op2_block(d->r, after, &d->q, &len, &d->pos);
    if (rc)
        return rc;
    d->qleft = len;
    /* a record op2_record skipped pieces of: each piece a real one, the
     * last ending where the record does (else the file is read again
     * without prediction) */
    if (d->predicted && (n <= 0 || len != n * d->r->wb || len > d->left
                         || (len == d->left && d->pos != d->end)))
        return op2_fail(d->r, GMSS_E_FORMAT, after, "pieces not as predicted "
                        "from the ones before");
    return GMSS_OK;
}

/* Next piece as a whole (matrix strings): *q offset, *len bytes. */
static int op2_rd_next_piece(op2_rd *d, int64_t *q, int64_t *len)
{
    int rc = op2_rd_piece(d);
    if (rc)
        return rc;
    *q = d->q;
    *len = d->qleft;
    d->left -= d->qleft;
    d->qleft = 0;
    return GMSS_OK;
}

/* n contiguous bytes of the record: a pointer into the bulk window when
 * they lie in one piece, else gathered into scratch (>= n bytes).  *off: file offset of
 * the first byte.  NULL on error (e set). */
static const unsigned char *op2_rd_take(op2_rd *d, int64_t n,
                                        unsigned char *scratch, int64_t *off)
{
    if (n > d->left) {
        op2_fail(d->r, GMSS_E_FORMAT, d->q,
                 "record ends %lld bytes short of an entry",
                 (long long)(n - d->left));
        return NULL;
    }
    while (d->qleft == 0)
        if (op2_rd_piece(d))
            return NULL;
    *off = d->q;
    if (n <= d->qleft && n <= OP2_BULK_BYTES) {
        const unsigned char *p = op2_bulk(d->r, d->q, n);
        if (!p)
            return NULL;
        d->q += n;
        d->qleft -= n;
        d->left -= n;
        return p;
    }
    int64_t got = 0;
    while (got < n) {
        while (d->qleft == 0)
            if (op2_rd_piece(d))
                return NULL;
        int64_t c = n - got < d->qleft ? n - got : d->qleft;
        if (c > OP2_BULK_BYTES)
            c = OP2_BULK_BYTES;
        const unsigned char *p = op2_bulk(d->r, d->q, c);
        if (!p)
            return NULL;
        memcpy(scratch + got, p, (size_t)c);
        got += c;
        d->q += c;
        d->qleft -= c;
        d->left -= c;
    }
    return scratch;
}

/* Record bytes copied into a buffer with pread (bulk values: see
 * gm_map_pread for why not through the map).  A fill takes the next n bytes
 * of the record across its pieces; seg[] remembers where each run of the
 * buffer came from, so an error can name the byte offset in the file. */
typedef struct op2_seg {
    int64_t bpos;     /* first buffer byte of the run */
    int64_t off;      /* its file offset */
} op2_seg;

typedef struct op2_stream {
    op2 rr;           /* the reader's state with a large window of its own */
    op2_rd d;
    unsigned char *buf;
    int64_t cap;      /* buffer bytes */
    op2_seg *seg;
    int64_t nseg, segcap;
} op2_stream;


static int op2_stream_init(op2_stream *s, op2 *r, const op2_rec *rec,
                           int64_t ent)
{
    memset(s, 0, sizeof *s);
    s->rr = *r;
    s->rr.wbuf = NULL;
    s->rr.bbuf = NULL;
    s->rr.blen = 0;
    /* a window no larger than the record: each fresh page of it costs a
     * fault, which on a small file's records (a 143 KB mode) is most of a
     * 1 MB window's cost */
    int64_t span = rec->end > rec->off ? rec->end - rec->off : OP2_WIN_LARGE;
    int64_t wcap = span < OP2_WIN_MIN     ? OP2_WIN_MIN
                   : span > OP2_WIN_LARGE ? OP2_WIN_LARGE
                                          : (span + 4095) & ~(int64_t)4095;
    if (op2_win_init(&s->rr, wcap, wcap))
        return r->e->status;
    /* records smaller than the window: each refill at a record's marker
     * brings the whole record (and the next ones), so small misses refill
     * the window; larger records keep the side buffer for their far ends */
    s->rr.adaptive = span < OP2_WIN_MIN ? wcap : 0;
    op2_rd_init(&s->d, &s->rr, rec);
    s->cap = ent; /* one entry gathered across pieces (op2_stream_run) */
    s->buf = malloc((size_t)s->cap);
    s->segcap = 16;
    s->seg = malloc((size_t)s->segcap * sizeof *s->seg);
    if (!s->buf || !s->seg)
        return gm_err_set(r->e, GMSS_E_NOMEM, "%s: out of memory", r->path);
    return GMSS_OK;
}

static void op2_stream_rewind(op2_stream *s, const op2_rec *rec)
{
    op2_rd_init(&s->d, s->d.r, rec);
}

static void op2_stream_free(op2_stream *s)
{
    op2_win_free(&s->rr);
    free(s->buf);
    free(s->seg);
    s->buf = NULL;
    s->seg = NULL;
}

/* The next n (<= cap) bytes of the record into s->buf. */
static int op2_stream_fill(op2_stream *s, int64_t n)
{
    op2_rd *d = &s->d;
    op2 *r = d->r;
    if (n > d->left)
        return op2_fail(r, GMSS_E_FORMAT, d->q, "record ends %lld bytes "
                        "short of an entry", (long long)(n - d->left));
    s->nseg = 0;
    int64_t got = 0;
    while (got < n) {
        while (d->qleft == 0) {
            int rc = op2_rd_piece(d);
            if (rc)
                return rc;
        }
        int64_t c = n - got < d->qleft ? n - got : d->qleft;
        if (s->nseg == s->segcap) {
            op2_seg *g = realloc(s->seg, (size_t)s->segcap * 2 * sizeof *g);
            if (!g)
                return gm_err_set(r->e, GMSS_E_NOMEM, "%s: out of memory",
                                  r->path);
            s->seg = g;
            s->segcap *= 2;
        }
        s->seg[s->nseg].bpos = got;
        s->seg[s->nseg].off = d->q;
        s->nseg++;
        while (c > 0) {
            int64_t k = c < r->wcap ? c : r->wcap;
            const unsigned char *b = op2_at(r, d->q, k);
            if (!b)
                return r->e->status;
            memcpy(s->buf + got, b, (size_t)k);
            got += k;
            c -= k;
            d->q += k;
            d->qleft -= k;
            d->left -= k;
        }
    }
    return GMSS_OK;
}

/* The next run of whole entries (at most max) of ent bytes: *q points at
 * *cnt entries lying in one piece, in the stream's window (valid until the
 * next call), or at one entry gathered across pieces into s->buf.
 * op2_stream_off names the file offset of any byte of the run.  Each byte
 * of the file is copied once, from the page cache into the window. */
static int op2_stream_run(op2_stream *s, int64_t ent, int64_t max,
                          const unsigned char **q, int64_t *cnt)
{
    op2_rd *d = &s->d;
    op2 *r = d->r;
    if (ent > d->left)
        return op2_fail(r, GMSS_E_FORMAT, d->q, "record ends %lld bytes "
                        "short of an entry", (long long)(ent - d->left));
    while (d->qleft == 0) {
        int rc = op2_rd_piece(d);
        if (rc)
            return rc;
    }
    if (d->qleft < ent) { /* the entry straddles pieces */
        *cnt = 1;
        *q = s->buf;
        return op2_stream_fill(s, ent);
    }
    int64_t c = d->qleft / ent;
    if (c > max)
        c = max;
    if (c > r->wcap / ent)
        c = r->wcap / ent;
    /* what the window holds first; the rest from a window that starts
     * where this run ends */
    int64_t held = d->q >= r->wstart && d->q < r->wstart + r->wlen
                   ? (r->wstart + r->wlen - d->q) / ent : 0;
    if (held > 0 && c > held)
        c = held;
    const unsigned char *b = op2_at(r, d->q, c * ent);
    if (!b)
        return r->e->status;
    s->nseg = 1;
    s->seg[0].bpos = 0;
    s->seg[0].off = d->q;
    d->q += c * ent;
    d->qleft -= c * ent;
    d->left -= c * ent;
    *q = b;
    *cnt = c;
    return GMSS_OK;
}

/* File offset of byte b of the last fill or run. */
static int64_t op2_stream_off(const op2_stream *s, int64_t b)
{
    int64_t lo = 0, hi = s->nseg - 1;
    while (lo < hi) {
        int64_t mid = (lo + hi + 1) / 2;
        if (s->seg[mid].bpos <= b)
            lo = mid;
        else
            hi = mid - 1;
    }
    return s->nseg ? s->seg[lo].off + (b - s->seg[lo].bpos) : -1;
}

/* ---- 2. tables: walker, names, titles -------------------------------- */

typedef struct op2_walk {
    int64_t pos;
    int32_t expect;   /* next record number */
} op2_walk;

/* Next "-k 1 f [record]" group.  Returns 1 with *rec filled, 0 at the end
 * of the table (after "-k 1 0 0"), negative on error. */
static int op2_walk_next(op2 *r, op2_walk *w, op2_rec *rec)
{
    int64_t k, one, flag, next, v;
    int64_t at = w->pos;
    int rc;
    if (at >= r->size)
        return op2_fail(r, GMSS_E_FORMAT, at,
                        "file ends inside the table (cut mid-table; "
                        "record %d expected)", (int)w->expect);
    if ((rc = op2_marker(r, at, &k, &next)))
        return rc;
    if (k != w->expect)
        return op2_fail(r, GMSS_E_FORMAT, at,
                        "record number marker %lld where %d was expected "
                        "(a record length that lies?)",
                        (long long)k, (int)w->expect);
    if ((rc = op2_marker(r, next, &one, &next)))
        return rc;
    if ((rc = op2_marker(r, next, &flag, &next)))
        return rc;
    if (one != 1)
        return op2_fail(r, GMSS_E_FORMAT, at,
                        "record %lld: second marker %lld, expected 1",
                        (long long)k, (long long)one);
    if (next >= r->size)
        return op2_fail(r, GMSS_E_FORMAT, next,
                        "file ends inside the table after record marker "
                        "%lld (table cut)", (long long)k);
    if ((rc = op2_marker(r, next, &v, &w->pos)))
        return rc;
    memset(rec, 0, sizeof *rec);
    rec->k = (int32_t)k;
    rec->flag = flag != 0;
    rec->off = -1;
    w->expect--;
    if (v == 0 && flag == 0)
        return 0;
    if (v > 0)
        return (rc = op2_record(r, next, rec, &w->pos)) ? rc : 1;
    w->pos = next; /* negative: an empty record (null matrix column) */
    if (v == 0)
        return op2_fail(r, GMSS_E_FORMAT, next,
                        "record %lld: end marker after a column flag",
                        (long long)k);
    return 1;
}

/* Copy a name of up to 8 characters from an n-byte string block. */
static void op2_name(const op2 *r, const unsigned char *b, int64_t n,
                     char *out, size_t outlen)
{
    char tmp[9];
    int m = 0;
    if (r->wb == 8 && n >= 16 && memcmp(b + 4, "    ", 4) == 0
        && memcmp(b + 12, "    ", 4) == 0) {
        /* 64-bit "interlaced" strings: 4 characters per 8-byte word */
        for (int i = 0; i < 4; i++)
            tmp[m++] = (char)b[i];
        for (int i = 8; i < 12; i++)
            tmp[m++] = (char)b[i];
    } else {
        for (int i = 0; i < 8 && i < n; i++)
            tmp[m++] = (char)b[i];
    }
    tmp[m] = 0;
    while (m > 0 && (tmp[m - 1] == ' ' || tmp[m - 1] == 0))
        tmp[--m] = 0;
    for (int i = 0; i < m; i++)
        if (tmp[i] < 32 || tmp[i] > 126)
            tmp[i] = '?';
    snprintf(out, outlen, "%s", tmp);
}

/* The 128-character text at 0-based word w0 of a results header record at
 * data offset h (title 50, subtitle 82, label 114). */
static void op2_text(op2 *r, int64_t h, int w0, char *out,
                     size_t outlen)
{
    char t[129];
    int m = 0;
    gm_err keep = *r->e;
    const unsigned char *b = op2_bulk(r, h + (int64_t)w0 * r->wb,
                                      32 * (int64_t)r->wb);
    if (!b) { /* the header was read whole before: cannot happen */
        *r->e = keep;
        out[0] = '\0';
        return;
    }
    for (int i = 0; i < 128; i++) {
        /* 64-bit files carry 4 characters in each 8-byte word */
        unsigned char c = r->wb == 4 ? b[i] : b[(i / 4) * 8 + i % 4];
        t[m++] = (c >= 32 && c <= 126) ? (char)c : ' ';
    }
    t[m] = 0;
    while (m > 0 && t[m - 1] == ' ')
        t[--m] = 0;
    int s = 0;
    while (t[s] == ' ')
        s++;
    snprintf(out, outlen, "%s", t + s);
}

static void op2_title(op2 *r, int64_t h, char *out, size_t outlen)
{
    op2_text(r, h, OP2_TITLE_WORD, out, outlen);
}

/* The record's payload as one contiguous pointer; only for one-piece
 * records (headers, trailers). */
static int op2_rec_flat(op2 *r, const op2_rec *rec, int64_t *data)
{
    int64_t n, after, len, next;
    if (rec->npiece != 1)
        return op2_fail(r, GMSS_E_FORMAT, rec->off,
                        "record %d: %d pieces where one was expected",
                        (int)rec->k, (int)rec->npiece);
    int rc = op2_marker(r, rec->off, &n, &after);
    if (!rc)
        rc = op2_block(r, after, data, &len, &next);
    return rc;
}

/* A table as the handlers see it. */
typedef struct op2_table {
    char name[20];
    int64_t off;        /* offset of the name record */
    int64_t trailer[7];
    int64_t body;       /* offset of the first "-2" group */
    int64_t end;        /* set by the handler: offset after the table */
    int64_t nrec;
    const char *what;   /* set by a handler: inventory text over the default */
} op2_table;

/* Walk to the end of the table; used by handlers that skip. */
static int op2_skip_table(op2 *r, op2_table *t)
{
    op2_walk w = { t->body, -2 };
    op2_rec rec;
    int rc;
    while ((rc = op2_walk_next(r, &w, &rec)) > 0)
        t->nrec++;
    if (rc < 0)
        return rc;
    t->end = w.pos;
    return GMSS_OK;
}

/* ---- 3a. results-table headers (pairs of header + data records) ------- */

typedef struct op2_pair {
    int64_t approach, tcode, w3, subcase, w5;
    double w6, w7;
    int64_t format, num_wide, w11;
    int64_t hdr;       /* payload offset of the header record */
    int32_t hk;        /* the header's record number (-3, -5, ...) */
    op2_rec data;
} op2_pair;

typedef struct op2_pairs {
    op2_pair *v;
    int64_t n, cap;
} op2_pairs;

/* Walk a results table: -2 (subtable name), then (header, data) pairs. */
static int op2_read_pairs(op2 *r, op2_table *t, op2_pairs *ps)
{
    op2_walk w = { t->body, -2 };
    op2_rec rec, hrec = { 0 };
    int rc, have_hdr = 0;
    memset(ps, 0, sizeof *ps);
    while ((rc = op2_walk_next(r, &w, &rec)) > 0) {
        t->nrec++;
        if (rec.k == -2)
            continue;
        if (!have_hdr) {
            hrec = rec;
            have_hdr = 1;
            continue;
        }
        have_hdr = 0;
        if (hrec.nbytes != (int64_t)OP2_HDR_WORDS * r->wb || hrec.mismatch)
            return op2_fail(r, GMSS_E_FORMAT, hrec.off,
                            "record %d: header record of %lld bytes, expected "
                            "%d words", (int)hrec.k, (long long)hrec.nbytes,
                            OP2_HDR_WORDS);
        if (rec.mismatch)
            return op2_fail(r, GMSS_E_FORMAT, rec.off,
                            "record %d: word-count marker disagrees with the "
                            "block length", (int)rec.k);
        int64_t h;
        if ((rc = op2_rec_flat(r, &hrec, &h)))
            return rc;
        if (ps->n == ps->cap) {
            int64_t nc = ps->cap ? 2 * ps->cap : 16;
            op2_pair *v = realloc(ps->v, (size_t)nc * sizeof *v);
            if (!v)
                return gm_err_set(r->e, GMSS_E_NOMEM, "%s: out of memory",
                                  r->path);
            ps->v = v;
            ps->cap = nc;
        }
        op2_pair *p = &ps->v[ps->n++];
        int wb = r->wb;
        const unsigned char *b = op2_bulk(r, h, 11 * (int64_t)wb);
        if (!b)
            return r->e->status;
        p->approach = op2_int(r, b);
        p->tcode = op2_int(r, b + wb);
        p->w3 = op2_int(r, b + 2 * wb);
        p->subcase = op2_int(r, b + 3 * wb);
        p->w5 = op2_int(r, b + 4 * wb);
        p->w6 = op2_flt(r, b + 5 * wb);
        p->w7 = op2_flt(r, b + 6 * wb);
        p->format = op2_int(r, b + 8 * wb);
        p->num_wide = op2_int(r, b + 9 * wb);
        p->w11 = op2_int(r, b + 10 * wb);
        p->hdr = h;
        p->hk = hrec.k;
        p->data = rec;
        if (p->subcase < 0 || p->subcase > INT32_MAX)
            return op2_fail(r, GMSS_E_FORMAT, h + 3 * wb, "record %d: "
                            "subcase %lld outside 0..%d", (int)hrec.k,
                            (long long)p->subcase, (int)INT32_MAX);
    }
    if (rc < 0)
        return rc;
    if (have_hdr) {
        /* a header is always followed by its data: a table that ends
         * after one has lost a record (a mode, an element type) */
        int64_t h = -1;
        int64_t w5 = 0, sub = 0;
        if (hrec.nbytes >= 5 * r->wb && !op2_rec_flat(r, &hrec, &h)) {
            const unsigned char *b = op2_bulk(r, h, 5 * r->wb);
            if (b) {
                sub = op2_int(r, b + 3 * r->wb);
                w5 = op2_int(r, b + 4 * r->wb);
            }
        }
        gm_err_clear(r->e);
        return op2_fail(r, GMSS_E_FORMAT, hrec.off, "record %d: a results "
                        "header (subcase %lld, word 5 = %lld) with no data "
                        "record after it: the table ends at record %d "
                        "(a record lost?)", (int)hrec.k, (long long)sub,
                        (long long)w5, (int)hrec.k - 1);
    }
    t->end = w.pos;
    return GMSS_OK;
}

/* SORT2 per the DMAP table-code function 1: tcode/1000 in {2, 3, 6}. */
static int op2_is_sort2(const char *table, int64_t tcode)
{
    int64_t s = tcode / 1000;
    size_t n = strlen(table);
    return s == 2 || s == 3 || s == 6 || (n > 0 && table[n - 1] == '2');
}

static int op2_wanted_subcase(const op2 *r, int64_t subcase)
{
    return r->o.subcase == 0 || r->o.subcase == subcase;
}

/* A modal table's subcase the selection leaves out: kept (its first value
 * and whether there were others) for a LAMA without a subcase id. */
static void op2_skipped_subcase(op2 *r, int64_t subcase)
{
    if (r->nskipped_sub == 0) {
        r->skipped_sub = subcase;
        r->nskipped_sub = 1;
    } else if (subcase != r->skipped_sub && r->nskipped_sub == 1) {
        r->nskipped_sub = 2;
    }
}

static int op2_notice_once(op2 *r, const char *fmt, ...)
#if defined(__GNUC__)
    __attribute__((format(printf, 2, 3)))
#endif
    ;

/* Add a notice unless an identical one is already there. */
static int op2_notice_once(op2 *r, const char *fmt, ...)
{
    char msg[GM_ERR_MSG_MAX];
    va_list ap;
    va_start(ap, fmt);
    vsnprintf(msg, sizeof msg, fmt, ap);
    va_end(ap);
    for (int32_t i = 0; i < r->f->nnotice; i++)
        if (strcmp(r->f->notice[i], msg) == 0)
            return GMSS_OK;
    if (gm_file_notice(r->f, &r->o.log, "%s", msg))
        return gm_err_set(r->e, GMSS_E_NOMEM, "%s: out of memory", r->path);
    return GMSS_OK;
}

static int op2_check_finite(op2 *r, double v, int64_t off, const char *what,
                            int64_t a, int64_t b, int c)
{
    if (isfinite(v))
        return GMSS_OK;
    return op2_fail(r, GMSS_E_NUMERIC, off, "%s %lld %lld component %d is %s",
                    what, (long long)a, (long long)b, c,
                    isnan(v) ? "NaN" : "infinite");
}

/* A word of the file that gmss keeps as an int32 (ids, coordinate
 * systems, point types): 64-bit files hold any 64-bit value there, and a
 * truncated one would be a different, plausible number. */
static int op2_to_i32(op2 *r, int64_t v, int64_t off, const char *what,
                      int32_t *out)
{
    if (v < INT32_MIN || v > INT32_MAX)
        return op2_fail(r, GMSS_E_FORMAT, off, "%s %lld is outside the "
                        "32-bit range", what, (long long)v);
    *out = (int32_t)v;
    return GMSS_OK;
}

static gm_modeset *op2_set(op2 *r, int64_t subcase, int create)
{
    gm_modeset *m = gm_file_find_set(r->f, (int32_t)subcase);
    if (m || !create)
        return m;
    m = gm_file_add_set(r->f, r->e);
    if (m)
        m->subcase = (int32_t)subcase;
    return m;
}

#define OP2_HUGE_BYTES ((size_t)2 << 20)
/* Eigenvector entries [0, cnt) of a real 32-bit record piece at q (8 words
 * each: 10 * id + device code, point type, T1 T2 T3 R1 R2 R3), written as
 * the file's floats to sf + 6 * s, s = perm[i0 + i] (i0 + i when perm is
 * NULL).  Stops at the first entry whose point id is not the expected one
 * or whose values are not all finite (exponent bits all set), leaving it
 * to the careful path that reports it.  Returns the number of entries
 * decoded. */
static int64_t op2_shape_run32_c(const unsigned char *q, int64_t cnt, int big,
                               const int32_t *perm, int64_t i0,
                               const int32_t *ids, float *sf)
{
    for (int64_t i = 0; i < cnt; i++, q += 32) {
        uint32_t w[8];
        memcpy(w, q, sizeof w);
        if (big)
            for (int c = 0; c < 8; c++)
                w[c] = __builtin_bswap32(w[c]);
        int32_t s = (int32_t)(perm ? perm[i0 + i] : i0 + i);
        if ((int32_t)w[0] / 10 != ids[i0 + i])
            return i;
        uint32_t nonfinite = 0;
        for (int c = 2; c < 8; c++)
            nonfinite |= (w[c] & 0x7f800000u) == 0x7f800000u;
        if (nonfinite)
            return i;
        memcpy(sf + (size_t)s * 6, &w[2], 6 * sizeof(float));
    }
    return cnt;
}

#if defined(__x86_64__) && defined(__GNUC__)
#include <immintrin.h>
/* The same for little-endian files with AVX2.  Sorted points (no perm):
 * four entries at a time, their 24 value floats laid out with three
 * blends of unaligned loads and written as three 32-byte stores (streamed
 * with nt, once dst is 32-byte aligned); a block with a value not finite
 * or an unexpected id, and everything else, one entry at a time (the
 * exponent test on all six values at once; with nt the 24 bytes as three
 * 8-byte streaming stores: entries are only 8-byte aligned).  The id test
 * w0 / 10 == id is 0 <= w0 - 10 id <= 9 (ids are positive). */
/* Lanes of w whose exponent bits are all set (Inf or NaN floats). */
__attribute__((target("avx2"))) static inline __m256i
op2_nonfinite_lanes(__m256i w, __m256i expo)
{
    return _mm256_cmpeq_epi32(_mm256_and_si256(w, expo), expo);
}

__attribute__((target("avx2"))) static int64_t
op2_shape_run32_avx2(const unsigned char *q, int64_t cnt, const int32_t *perm,
                     int64_t i0, const int32_t *ids, float *sf, int nt)
{
    const __m256i expo = _mm256_set1_epi32(0x7f800000);
    int64_t i = 0;
    while (i < cnt) {
        float *dst = sf + (size_t)(i0 + i) * 6;
        if (!perm && cnt - i >= 4 && (!nt || ((uintptr_t)dst & 31) == 0)) {
            const unsigned char *p = q + i * 32;
            const int32_t *id = ids + i0 + i;
            __m256i bad = _mm256_setzero_si256();
            int ids_ok = 1;
            for (int b = 0; b < 4; b++) {
                __m256i w = _mm256_loadu_si256(
                    (const __m256i *)(const void *)(p + 32 * b));
                bad = _mm256_or_si256(bad, op2_nonfinite_lanes(w, expo));
                int64_t d = (int64_t)_mm256_cvtsi256_si32(w)
                            - 10 * (int64_t)id[b];
                ids_ok &= (uint64_t)d < 10;
            }
            if (ids_ok
                && !(_mm256_movemask_ps(_mm256_castsi256_ps(bad)) & 0xfc)) {
#define OP2_LD(o) _mm256_loadu_si256((const __m256i *)(const void *)(p + (o)))
                __m256i o0 = _mm256_blend_epi32(OP2_LD(8), OP2_LD(16), 0xC0);
                __m256i o1 = _mm256_blend_epi32(OP2_LD(48), OP2_LD(56), 0xF0);
                __m256i o2 = _mm256_blend_epi32(OP2_LD(88), OP2_LD(96), 0xFC);
#undef OP2_LD
                __m256i *o = (__m256i *)(void *)dst;
                if (nt) {
                    _mm256_stream_si256(o, o0);
                    _mm256_stream_si256(o + 1, o1);
                    _mm256_stream_si256(o + 2, o2);
                } else {
                    _mm256_storeu_si256(o, o0);
                    _mm256_storeu_si256(o + 1, o1);
                    _mm256_storeu_si256(o + 2, o2);
                }
                i += 4;
                continue;
            }
        }
        const unsigned char *e = q + i * 32;
        __m256i w = _mm256_loadu_si256((const __m256i *)(const void *)e);
        int32_t s = (int32_t)(perm ? perm[i0 + i] : i0 + i);
        int32_t w0 = _mm256_extract_epi32(w, 0);
        int bad = _mm256_movemask_ps(
            _mm256_castsi256_ps(op2_nonfinite_lanes(w, expo)));
        if (w0 / 10 != ids[i0 + i] || (bad & 0xfc)) {
            if (nt)
                _mm_sfence();
            return i;
        }
        dst = sf + (size_t)s * 6;
        /* e is wherever the entry lies in the window: unaligned loads */
        __m128i v4 = _mm_loadu_si128((const __m128i *)(const void *)(e + 8));
        __m128i v2 = _mm_loadl_epi64((const __m128i *)(const void *)(e + 24));
        if (nt) {
            long long *d8 = (long long *)(void *)dst;
            _mm_stream_si64(d8, _mm_cvtsi128_si64(v4));
            _mm_stream_si64(d8 + 1, _mm_extract_epi64(v4, 1));
            _mm_stream_si64(d8 + 2, _mm_cvtsi128_si64(v2));
        } else {
            _mm_storeu_si128((__m128i *)(void *)dst, v4);
            _mm_storel_epi64((__m128i *)(void *)(dst + 4), v2);
        }
        i++;
    }
    if (nt)
        _mm_sfence(); /* the streamed stores before anything after */
    return cnt;
}
#endif

/* The same for real 64-bit entries (8 words of 8 bytes: 10 * id + device
 * code, point type, six doubles), either byte order. */
static int64_t op2_shape_run64(const unsigned char *q, int64_t cnt, int big,
                               const int32_t *perm, int64_t i0,
                               const int32_t *ids, double *sk, int nt)
{
    (void)nt; /* values are copied as they are */
    for (int64_t i = 0; i < cnt; i++, q += 64) {
        uint64_t w[8];
        memcpy(w, q, sizeof w);
        if (big)
            for (int c = 0; c < 8; c++)
                w[c] = __builtin_bswap64(w[c]);
        int32_t s = (int32_t)(perm ? perm[i0 + i] : i0 + i);
        if ((int64_t)w[0] / 10 != ids[i0 + i])
            return i;
        uint64_t nonfinite = 0;
        for (int c = 2; c < 8; c++)
            nonfinite |= (w[c] & 0x7ff0000000000000u) == 0x7ff0000000000000u;
        if (nonfinite)
            return i;
        memcpy(sk + (size_t)s * 6, &w[2], 6 * sizeof(double));
    }
    return cnt;
}

static int64_t op2_shape_run32(const unsigned char *q, int64_t cnt, int big,
                               const int32_t *perm, int64_t i0,
                               const int32_t *ids, float *sf, int nt)
{
#if defined(__x86_64__) && defined(__GNUC__)
    /* GMSS_OP2_SCALAR=1 forces the portable loop (tests compare both) */
    static int have_avx2 = -1;
    if (have_avx2 < 0)
        have_avx2 = __builtin_cpu_supports("avx2") && !getenv("GMSS_OP2_SCALAR");
    if (!big && have_avx2)
        return op2_shape_run32_avx2(q, cnt, perm, i0, ids, sf, nt);
#endif
    (void)nt;
    return op2_shape_run32_c(q, cnt, big, perm, i0, ids, sf);
}

/* Allocate n items of size bytes that the caller fills completely (not
 * zeroed).  Large arrays are 2 MB aligned and advised as transparent huge
 * pages: on the virtual machines measured a 4 KB page fault costs about
 * 10 us, which otherwise dominates the read (a fault per 85 shape entries).
 * The result is released with free(). */
static void *op2_alloc_big(size_t n, size_t size)
{
    if (size && n > SIZE_MAX / size)
        return NULL;
    size_t bytes = n * size;
    if (bytes < 4 * OP2_HUGE_BYTES)
        return malloc(bytes ? bytes : 1);
    void *p = NULL;
    if (posix_memalign(&p, OP2_HUGE_BYTES, bytes) != 0)
        return NULL;
#ifdef MADV_HUGEPAGE
    (void)madvise(p, bytes, MADV_HUGEPAGE); /* best effort */
#endif
    return p;
}

/* ---- 3b. LAMA -------------------------------------------------------- */

/* (key, index) pairs sorted by key then index: groups of equal keys in
 * O(n log n) (op2_pairs_check, op2_modes_unique) */
typedef struct op2_kix {
    int64_t key, ix;
} op2_kix;

static int op2_kix_cmp(const void *a, const void *b)
{
    const op2_kix *x = a, *y = b;
    if (x->key != y->key)
        return (x->key > y->key) - (x->key < y->key);
    return (x->ix > y->ix) - (x->ix < y->ix);
}


typedef struct op2_lama {
    int64_t subcase;
    char title[128];
    int32_t nmode;
    gm_mode *mode;
    int32_t *byid;      /* [nmode] indices into mode[], ascending by id */
    int32_t k;          /* its data record number */
} op2_lama;

/* LAMA, the eigenvector and the element record headers print one
 * eigenvalue each as a 4- or 8-byte real, and LAMA prints radians and
 * cycles derived from it: agreement to a few float32 ulps (6e-8 each) is
 * what an undamaged file shows; 1e-5 leaves room for a writer that rounds
 * differently, and still catches a wrong word (issue 21: a ~0 Hz rigid
 * mode shown at 67.1 Hz, 12 345 Hz cycles beside 12.6 Hz radians). */
#define OP2_EIG_RTOL 1e-5

static int op2_close(double a, double b)
{
    return fabs(a - b) <= OP2_EIG_RTOL * fmax(fabs(a), fabs(b));
}


static int op2_h_lama(op2 *r, op2_table *t)
{
    op2_pairs ps;
    int rc = op2_read_pairs(r, t, &ps);
    for (int64_t i = 0; !rc && i < ps.n; i++) {
        op2_pair *p = &ps.v[i];
        int64_t ent = (int64_t)OP2_LAMA_WIDE * r->wb;
        if (p->data.nbytes % ent) {
            rc = op2_fail(r, GMSS_E_FORMAT, p->data.off,
                          "record %d: %lld bytes is not a whole number of "
                          "%d-word eigenvalue entries", (int)p->data.k,
                          (long long)p->data.nbytes, OP2_LAMA_WIDE);
            break;
        }
        int64_t n = p->data.nbytes / ent;
        if (n > GM_MAX_MODES) {
            rc = op2_fail(r, GMSS_E_LIMIT, p->data.off, "%lld modes", (long long)n);
            break;
        }
        op2_lama *l = realloc(r->lama, (size_t)(r->nlama + 1) * sizeof *l);
        if (!l) {
            rc = gm_err_set(r->e, GMSS_E_NOMEM, "%s: out of memory", r->path);
            break;
        }
        r->lama = l;
        l = &r->lama[r->nlama];
        memset(l, 0, sizeof *l);
        l->mode = gm_calloc_array((size_t)n, sizeof(gm_mode));
        if (!l->mode) {
            rc = gm_err_set(r->e, GMSS_E_NOMEM, "%s: out of memory", r->path);
            break;
        }
        r->nlama++;
        l->subcase = p->subcase;
        l->nmode = (int32_t)n;
        op2_title(r, p->hdr, l->title, sizeof l->title);
        op2_rd d;
        op2_rd_init(&d, r, &p->data);
        unsigned char scratch[OP2_LAMA_WIDE * 8];
        for (int64_t j = 0; j < n && !rc; j++) {
            int64_t off;
            const unsigned char *q = op2_rd_take(&d, ent, scratch, &off);
            if (!q) {
                rc = r->e->status;
                break;
            }
            gm_mode *m = &l->mode[j];
            m->id = (int32_t)op2_int(r, q); /* range checked below */
            rc = op2_to_i32(r, op2_int(r, q + r->wb), off + r->wb,
                            "LAMA order", &m->order);
            double *dst[5] = { &m->eigenvalue, &m->radians, &m->cycles,
                               &m->genmass, &m->genstiff };
            for (int c = 0; c < 5 && !rc; c++) {
                *dst[c] = op2_flt(r, q + (2 + c) * r->wb);
                /* NaN generalized mass / stiffness: unknown (what gmss's
                 * writer puts there for a source without them) */
                if (c >= 3 && isnan(*dst[c]))
                    continue;
                rc = op2_check_finite(r, *dst[c], off + (2 + c) * r->wb,
                                      "LAMA entry (mode, word)", m->id, 3 + c,
                                      c + 3);
            }
            int64_t id = op2_int(r, q);
            if (!rc && (id < 1 || id > INT32_MAX))
                rc = op2_fail(r, GMSS_E_FORMAT, off, "record %d: entry %lld: "
                              "mode number %lld (mode numbers are 1..%d)",
                              (int)p->data.k, (long long)(j + 1),
                              (long long)id, (int)INT32_MAX);
            /* radians = sqrt(|eigenvalue|), cycles = radians / 2 pi; a
             * negative eigenvalue (a rigid mode a little below zero) may
             * carry radians 0 (as gmss's own writer and NASTRAN write it) */
            double om = sqrt(fabs(m->eigenvalue));
            if (!rc && !op2_close(m->radians, om)
                && !(m->eigenvalue <= 0 && m->radians == 0))
                rc = op2_fail(r, GMSS_E_FORMAT, off + 3 * r->wb, "record "
                              "%d: mode %d: radians %.9g but sqrt(|eigenvalue "
                              "%.9g|) = %.9g", (int)p->data.k, (int)m->id,
                              m->radians, m->eigenvalue, om);
            if (!rc && !op2_close(m->cycles, m->radians / OP2_TWO_PI))
                rc = op2_fail(r, GMSS_E_FORMAT, off + 4 * r->wb, "record "
                              "%d: mode %d: cycles %.9g but radians %.9g / "
                              "2 pi = %.9g", (int)p->data.k, (int)m->id,
                              m->cycles, m->radians, m->radians / OP2_TWO_PI);
        }
        /* each mode once; byid for op2_finish's look-ups */
        op2_kix *x = rc ? NULL : gm_calloc_array((size_t)(n ? n : 1), sizeof *x);
        l->byid = rc ? NULL : gm_calloc_array((size_t)(n ? n : 1),
                                              sizeof *l->byid);
        l->k = p->data.k;
        if (!rc && (!x || !l->byid))
            rc = gm_err_set(r->e, GMSS_E_NOMEM, "%s: out of memory", r->path);
        int ascending = 1; /* the usual order: no sort needed */
        for (int64_t j = 0; !rc && j < n; j++) {
            x[j].key = l->mode[j].id;
            x[j].ix = j;
            ascending &= j == 0 || x[j].key > x[j - 1].key;
        }
        if (!rc && !ascending)
            qsort(x, (size_t)n, sizeof *x, op2_kix_cmp);
        for (int64_t j = 0; !rc && j < n; j++) {
            l->byid[j] = (int32_t)x[j].ix;
            if (j > 0 && x[j].key == x[j - 1].key)
                rc = op2_fail(r, GMSS_E_FORMAT, p->data.off, "record %d: "
                              "mode %lld given twice (entries %lld and %lld, "
                              "eigenvalues %.9g and %.9g)", (int)p->data.k,
                              (long long)x[j].key, (long long)x[j - 1].ix + 1,
                              (long long)x[j].ix + 1,
                              l->mode[x[j - 1].ix].eigenvalue,
                              l->mode[x[j].ix].eigenvalue);
        }
        free(x);
    }
    free(ps.v);
    return rc;
}

/* The entry of LAMA l for mode id, or NULL. */
static const gm_mode *op2_lama_mode(const op2_lama *l, int32_t id)
{
    int32_t lo = 0, hi = l->nmode - 1;
    while (l->byid && lo <= hi) {
        int32_t mid = lo + (hi - lo) / 2;
        const gm_mode *md = &l->mode[l->byid[mid]];
        if (md->id == id)
            return md;
        if (md->id < id)
            lo = mid + 1;
        else
            hi = mid - 1;
    }
    return NULL;
}

/* ---- 3c. eigenvectors ------------------------------------------------ */

typedef struct op2_pidx {
    int32_t id, at;
} op2_pidx;

static int op2_pidx_cmp(const void *a, const void *b)
{
    const op2_pidx *x = a, *y = b;
    return (x->id > y->id) - (x->id < y->id);
}

static const char *const op2_comp_name[6] = { "T1", "T2", "T3",
                                              "R1", "R2", "R3" };

/* ---- 3c'. result sets (static subcases, gm_read_opts.want_results) ---- */

#define OP2_AN_STATICS 1
#define OP2_SUBTITLE_WORD 82
#define OP2_LABEL_WORD 114

/* The result set of pair p's subcase, created (titles from p's header) on
 * first sight. */
static gm_resultset *op2_res_set(op2 *r, const op2_pair *p)
{
    gm_results *res = gm_file_results(r->f, r->e);
    if (!res)
        return NULL;
    gm_resultset *rs = gm_results_find_set(res, (int32_t)p->subcase);
    if (rs)
        return rs;
    rs = gm_results_add_set(res, r->e);
    if (!rs)
        return NULL;
    rs->subcase = (int32_t)p->subcase;
    op2_text(r, p->hdr, OP2_TITLE_WORD, rs->title, sizeof rs->title);
    op2_text(r, p->hdr, OP2_SUBTITLE_WORD, rs->subtitle, sizeof rs->subtitle);
    op2_text(r, p->hdr, OP2_LABEL_WORD, rs->label, sizeof rs->label);
    return rs;
}

/* One static OUGV1 pair: displacement (table code 1), velocity (10) or
 * acceleration (11) of every point, 8 words each: id*10+device, kind,
 * T1..R3.  Points must ascend (NASTRAN and gmss write them so). */
static int op2_static_grid(op2 *r, op2_table *t, const op2_pair *p)
{
    int32_t qty = p->tcode == 1 ? GM_QTY_DISPLACEMENT
                  : p->tcode == 10 ? GM_QTY_VELOCITY
                  : p->tcode == 11 ? GM_QTY_ACCELERATION
                  : p->tcode == 3 && strcmp(t->name, "OQG1") == 0
                      ? GM_QTY_SPCFORCE : 0;
    if (!qty || p->format != 1 || op2_is_sort2(t->name, p->tcode))
        return op2_notice_once(r, "skipped %s subcase %lld (static, table "
                               "code %lld, format %lld: gmss reads real SORT1 "
                               "displacement / velocity / acceleration / SPC "
                               "force)",
                               t->name, (long long)p->subcase,
                               (long long)p->tcode, (long long)p->format);
    if (p->num_wide != 8)
        return op2_fail(r, GMSS_E_FORMAT, p->hdr + 9 * r->wb,
                        "subcase %lld: static point entries of %lld words, "
                        "expected 8", (long long)p->subcase,
                        (long long)p->num_wide);
    int64_t ent = 8 * (int64_t)r->wb;
    if (p->data.nbytes % ent)
        return op2_fail(r, GMSS_E_FORMAT, p->data.off,
                        "subcase %lld: %lld bytes is not a whole number of "
                        "8-word point entries", (long long)p->subcase,
                        (long long)p->data.nbytes);
    int64_t np = p->data.nbytes / ent;
    if (np > GM_MAX_POINTS)
        return op2_fail(r, GMSS_E_LIMIT, p->data.off, "%lld points",
                        (long long)np);
    gm_resultset *rs = op2_res_set(r, p);
    if (!rs)
        return r->e->status;
    for (int32_t g = 0; g < rs->ngridres; g++)
        if (rs->gridres[g].quantity == qty)
            return op2_notice_once(r, "skipped %s subcase %lld table code "
                                   "%lld at byte %lld (the subcase has it "
                                   "already: another superelement or design "
                                   "cycle; gmss keeps the first)", t->name,
                                   (long long)p->subcase, (long long)p->tcode,
                                   (long long)p->hdr);
    gm_gridres *gr = gm_resultset_add_gridres(rs, r->e);
    if (!gr)
        return r->e->status;
    gr->quantity = qty;
    gr->point = gm_calloc_array((size_t)(np ? np : 1), sizeof *gr->point);
    gr->value = gm_calloc_array((size_t)(np ? np : 1) * 6, sizeof(double));
    if (!gr->point || !gr->value)
        return gm_err_set(r->e, GMSS_E_NOMEM, "%s: out of memory", r->path);
    gr->npoint = (int32_t)np;
    unsigned char scratch[8 * 8];
    op2_rd d;
    op2_rd_init(&d, r, &p->data);
    for (int64_t i = 0; i < np; i++) {
        int64_t off;
        const unsigned char *q = op2_rd_take(&d, ent, scratch, &off);
        if (!q)
            return r->e->status;
        int64_t id = op2_int(r, q) / 10;
        if (id <= 0 || id > INT32_MAX || (i > 0 && id <= gr->point[i - 1].id))
            return op2_fail(r, GMSS_E_FORMAT, off,
                            "subcase %lld: point id %lld is not positive and "
                            "ascending", (long long)p->subcase, (long long)id);
        gr->point[i].id = (int32_t)id;
        int rc = op2_to_i32(r, op2_int(r, q + r->wb), off + r->wb,
                            "point type", &gr->point[i].kind);
        if (rc)
            return rc;
        gr->point[i].cd = -1;
        for (int c = 0; c < 6; c++) {
            double x = op2_flt(r, q + (2 + c) * r->wb);
            if (!isfinite(x))
                return op2_fail(r, GMSS_E_NUMERIC, off + (2 + c) * r->wb,
                                "subcase %lld point %lld %s is %s",
                                (long long)p->subcase, (long long)id,
                                op2_comp_name[c],
                                isnan(x) ? "NaN" : "infinite");
            gr->value[(size_t)i * 6 + c] = x;
        }
    }
    t->what = "static results";
    return GMSS_OK;
}

/* Decode the eigenvectors of one subcase: pairs sel[0..n) of ps. */
/* Points read in file order that are not ascending: sort them by id
 * (an id twice is an error) and give *perm, the sorted position of each
 * file entry. */
static int op2_sort_points(op2 *r, gm_modeset *m, int64_t off,
                           int64_t subcase, int32_t **perm_out)
{
    int64_t np = m->npoint;
    op2_pidx *ix = gm_calloc_array((size_t)np, sizeof *ix);
    int32_t *perm = gm_calloc_array((size_t)np, sizeof *perm);
    int32_t *kind = gm_calloc_array((size_t)np, sizeof *kind);
    if (!ix || !perm || !kind) {
        free(ix), free(perm), free(kind);
        return gm_err_set(r->e, GMSS_E_NOMEM, "%s: out of memory", r->path);
    }
    for (int64_t i = 0; i < np; i++) {
        ix[i].id = m->point[i].id;
        ix[i].at = (int32_t)i;
        kind[i] = m->point[i].kind;
    }
    qsort(ix, (size_t)np, sizeof *ix, op2_pidx_cmp);
    for (int64_t s = 0; s < np; s++) {
        if (s > 0 && ix[s].id == ix[s - 1].id) {
            int32_t dup = ix[s].id;
            free(ix), free(perm), free(kind);
            return op2_fail(r, GMSS_E_FORMAT, off,
                            "subcase %lld: point %d appears twice",
                            (long long)subcase, (int)dup);
        }
        perm[ix[s].at] = (int32_t)s;
        m->point[s].id = ix[s].id;
        m->point[s].kind = kind[ix[s].at];
        m->point[s].cd = -1;
    }
    free(ix);
    free(kind);
    *perm_out = perm;
    return GMSS_OK;
}

/* How a job treats the first mode of its range.  The points come from the
 * first mode of the subcase (FIRST: ids, kinds, each id positive and above
 * the one before).  A job starting at a later mode records that mode's ids
 * (OWN) and checks its further modes against them; after the join they are
 * compared with the first mode's. */
enum { OP2_REC_NONE = 0, OP2_REC_FIRST = 1, OP2_REC_OWN = 2 };
/* a job's stop that is not an error: the first mode's points are not in
 * ascending order (sorted and read again) */
#define OP2_EV_UNSORTED 1

/* One eigenvector entry the fast path did not take, decoded with every
 * check: q is the entry, i its index in the file, off its file offset;
 * ids[i] the id every mode must have there; values go to sk + 6 s. */
static int op2_ev_entry(op2 *r, const unsigned char *q, int64_t off,
                        int magph, int64_t subcase, int64_t mode,
                        int64_t mode0, int64_t i, int32_t s,
                        const int32_t *ids, double *sk, float *sf)
{
    int64_t id = op2_int(r, q) / 10; /* all 64 bits compared */
    if (id != ids[i])
        return op2_fail(r, GMSS_E_FORMAT, off, "subcase %lld mode %lld: point "
                        "%lld where mode %lld has point %d", (long long)subcase,
                        (long long)mode, (long long)id, (long long)mode0,
                        (int)ids[i]);
    const unsigned char *v = q + 2 * r->wb;
    for (int c = 0; c < 6; c++) {
        double x = op2_flt(r, v + c * r->wb);
        if (magph) /* magnitude / phase (degrees): real part */
            x *= cos(op2_flt(r, v + (6 + c) * r->wb) * OP2_DEG);
        if (!isfinite(x))
            return op2_fail(r, GMSS_E_NUMERIC, off + (2 + c) * r->wb,
                            "subcase %lld mode %lld point %lld %s is %s",
                            (long long)subcase, (long long)mode, (long long)id,
                            op2_comp_name[c], isnan(x) ? "NaN" : "infinite");
        if (sf) /* the file's float: exact */
            sf[(size_t)s * 6 + (size_t)c] = (float)x;
        else
            sk[(size_t)s * 6 + (size_t)c] = x;
    }
    return GMSS_OK;
}

/* The ids of entries [0, cnt) at q (entries i0 ...) into ids[]; with
 * FIRST also the points, stopping at the first id that is not positive,
 * beyond int32 or not above *prev (left to op2_ev_rec_entry).  Returns the
 * number recorded. */
static int64_t op2_ev_rec_run(const op2 *r, const unsigned char *q,
                              int64_t cnt, int64_t ent, int64_t i0, int rec,
                              int64_t *prev, int32_t *ids, gm_point *pt)
{
    if (rec == OP2_REC_OWN) {
        for (int64_t i = 0; i < cnt; i++, q += ent) {
            /* an id beyond int32 (never a first mode's: 0 matches none) */
            int64_t id = op2_int(r, q) / 10;
            ids[i0 + i] = id > 0 && id <= INT32_MAX ? (int32_t)id : 0;
        }
        return cnt;
    }
    int64_t last = *prev, i = 0;
    for (; i < cnt; i++, q += ent) {
        int64_t id = op2_int(r, q) / 10;
        if (id <= last || id > INT32_MAX)
            break;
        ids[i0 + i] = (int32_t)id;
        pt[i0 + i].id = (int32_t)id;
        pt[i0 + i].kind = (int32_t)op2_int(r, q + r->wb);
        pt[i0 + i].cd = -1;
        last = id;
    }
    *prev = last;
    return i;
}

/* The same for one entry, with the errors: a FIRST id not positive is an
 * error; one not above the previous stops the pass (OP2_EV_UNSORTED). */
static int op2_ev_rec_entry(op2 *r, const unsigned char *q, int64_t off,
                            int64_t i, int rec, int64_t subcase,
                            int64_t *prev, int32_t *ids, gm_point *pt)
{
    int64_t id = op2_int(r, q) / 10;
    if (rec == OP2_REC_FIRST) {
        if (id <= 0)
            return op2_fail(r, GMSS_E_FORMAT, off, "subcase %lld: point id "
                            "%lld is not positive", (long long)subcase,
                            (long long)id);
        if (id > INT32_MAX)
            return op2_fail(r, GMSS_E_FORMAT, off, "subcase %lld: point id "
                            "%lld is beyond 2^31 - 1", (long long)subcase,
                            (long long)id);
        if (id <= *prev)
            return OP2_EV_UNSORTED;
    }
    if (op2_ev_rec_run(r, q, 1, 0, i, rec, prev, ids, pt) != 1)
        return gm_err_set(r->e, GMSS_E_INTERNAL, "%s: byte %lld: point not "
                          "recorded", r->path, (long long)off);
    return GMSS_OK;
}

/* Modes [k0, k1) of one subcase's eigenvector values, decoded into
 * m->shape or m->shape32.  A job has its own copy of the reader state and its own error,
 * so jobs can run side by side; each stops at its first error, and says
 * where: (ek, ei), mode index and file entry. */
typedef struct op2_evjob {
    op2 r;
    gm_err err;
    const op2_pairs *ps;
    const int64_t *sel;
    int32_t k0, k1;
    int64_t np, ent;
    int32_t cplx;
    const int32_t *perm;
    int32_t *ids;        /* [np] file order: the first mode's ids */
    int32_t *own;        /* [np] OWN: the ids of mode k0 */
    int rec0;            /* OP2_REC_* for mode k0 */
    gm_modeset *m;
    int64_t subcase, mode0;
    int rc;
    int32_t ek;
    int64_t ei;
    int64_t rec_n;       /* entries of mode k0 whose ids are recorded */
    int stream;          /* write shapes with non-temporal stores */
} op2_evjob;

static int op2_ev_modes(op2_evjob *j)
{
    op2 *r = &j->r;
    const int64_t np = j->np, ent = j->ent;
    op2_stream st;
    int rc = op2_stream_init(&st, r, &j->ps->v[j->sel[j->k0]].data, ent);
    const int32_t *cmp = j->rec0 == OP2_REC_OWN ? j->own : j->ids;
    int32_t *recids = j->rec0 == OP2_REC_OWN ? j->own : j->ids;
    int64_t prev = 0;
    j->ek = j->k0;
    j->ei = 0;
    for (int32_t k = j->k0; !rc && k < j->k1; k++) {
        const op2_pair *p = &j->ps->v[j->sel[k]];
        double *sk = j->m->shape ? j->m->shape + (size_t)k * (size_t)np * 6
                                 : NULL;
        float *sf = j->m->shape32 ? j->m->shape32 + (size_t)k * (size_t)np * 6
                                  : NULL;
        int rec = k == j->k0 ? j->rec0 : OP2_REC_NONE;
        op2_stream_rewind(&st, &p->data);
        int magph = j->cplx && p->format == 3;
        int fast = !magph && ((sf && r->wb == 4 && ent == 32)
                              || (sk && r->wb == 8 && ent == 64));
        j->ek = k;
        for (int64_t i = 0; !rc && i < np;) {
            const unsigned char *q;
            int64_t cnt = 0;
            j->ei = i;
            if ((rc = op2_stream_run(&st, ent, np - i, &q, &cnt)))
                break;
            for (int64_t e = 0; e < cnt;) {
                int64_t ok = cnt - e;
                if (rec) {
                    ok = op2_ev_rec_run(r, q + e * ent, ok, ent, i + e, rec,
                                        &prev, recids, j->m->point);
                    j->rec_n = i + e + ok;
                }
                if (fast && ok > 0)
                    e += sf ? op2_shape_run32(q + e * ent, ok, r->big,
                                              j->perm, i + e, cmp, sf,
                                              j->stream)
                            : op2_shape_run64(q + e * ent, ok, r->big,
                                              j->perm, i + e, cmp, sk,
                                              j->stream);
                if (e >= cnt)
                    break;
                /* an entry the fast path left for the careful one (point
                 * not recorded, wrong point id, value not finite), or no
                 * fast path */
                int64_t off = op2_stream_off(&st, e * ent);
                j->ei = i + e;
                if (rec && (rc = op2_ev_rec_entry(r, q + e * ent, off, i + e,
                                                  rec, j->subcase, &prev,
                                                  recids, j->m->point)))
                    break;
                if (rec)
                    j->rec_n = i + e + 1;
                if ((rc = op2_ev_entry(r, q + e * ent, off, magph, j->subcase,
                                       p->w5, j->mode0, i + e,
                                       (int32_t)(j->perm ? j->perm[i + e]
                                                         : i + e),
                                       cmp, sk, sf)))
                    break;
                e++;
            }
            i += cnt;
        }
    }
    op2_stream_free(&st);
    return rc;
}

static void *op2_ev_thread(void *arg)
{
    op2_evjob *j = arg;
    j->rc = op2_ev_modes(j);
    return NULL;
}

/* Below this many bytes of values one thread reads them all. */
#define OP2_PARALLEL_BYTES ((int64_t)32 << 20)
#define OP2_MAX_THREADS 16
/* From this many bytes of shapes on they are written with streaming stores */
#define OP2_STREAM_NT_BYTES ((int64_t)64 << 20)

/* Every mode's values, split over up to r->o.threads threads in contiguous
 * ranges of modes (0: one per online CPU, and only for reads of at least
 * OP2_PARALLEL_BYTES; an explicit count is used as given).
 *
 * fused: the points are read from the first mode in the same pass (ids
 * and m->point in file order, perm NULL); OP2_EV_UNSORTED when they are
 * not ascending.  Otherwise ids[] holds them already (perm: the sorted
 * position of each file entry, NULL for the identity).
 *
 * What is reported is what a serial read meets first, in (mode, point)
 * order: each job stops at its first event; a job's own first-mode ids are
 * compared with the first mode's after the join. */
static int op2_ev_values(op2 *r, const op2_pairs *ps, const int64_t *sel,
                         int32_t n, int64_t np, int64_t ent, int32_t cplx,
                         const int32_t *perm, int32_t *ids, int fused,
                         gm_modeset *m, int64_t subcase, int64_t mode0)
{
    int64_t nt = r->o.threads;
    int chosen = nt <= 0; /* ours to choose: small reads stay serial */
    if (chosen)
        nt = sysconf(_SC_NPROCESSORS_ONLN);
    if (nt > OP2_MAX_THREADS)
        nt = OP2_MAX_THREADS;
    if (nt > n)
        nt = n;
    if (nt < 1 || (chosen && (int64_t)n * np * ent < OP2_PARALLEL_BYTES))
        nt = 1;
    /* GMSS_OP2_STREAM=1: streaming stores at any size (the tests run the
     * small fixtures through that path too) */
    const char *sv = getenv("GMSS_OP2_STREAM");
    int stream_all = sv && strcmp(sv, "1") == 0;
    op2_evjob job[OP2_MAX_THREADS];
    pthread_t tid[OP2_MAX_THREADS];
    int started[OP2_MAX_THREADS] = { 0 };
    int rc = GMSS_OK;
    for (int64_t t = 0; t < nt; t++) {
        op2_evjob *j = &job[t];
        memset(j, 0, sizeof *j);
        j->r = *r;
        j->r.bbuf = NULL; /* its own windows (the stream's) only */
        j->r.blen = 0;
        j->r.wbuf = NULL; /* the job's streams have windows of their own */
        j->r.wlen = 0;
        gm_err_clear(&j->err);
        j->r.e = &j->err;
        j->ps = ps;
        j->sel = sel;
        j->k0 = (int32_t)(n * t / nt);
        j->k1 = (int32_t)(n * (t + 1) / nt);
        j->np = np;
        j->ent = ent;
        j->cplx = cplx;
        j->perm = perm;
        j->ids = ids;
        j->m = m;
        j->subcase = subcase;
        j->mode0 = mode0;
        /* shapes far beyond the caches are written around them: no read
         * of each line before its write */
        j->stream = stream_all || (int64_t)n * np * (m->shape32 ? 24 : 48)
                                      >= OP2_STREAM_NT_BYTES;
        j->rec0 = !fused ? OP2_REC_NONE
                         : t == 0 ? OP2_REC_FIRST : OP2_REC_OWN;
        if (j->rec0 == OP2_REC_OWN
            && !(j->own = op2_alloc_big((size_t)np, sizeof *j->own)))
            rc = gm_err_set(r->e, GMSS_E_NOMEM, "%s: out of memory",
                            r->path);
    }
    if (rc) {
        for (int64_t t = 0; t < nt; t++)
            free(job[t].own);
        return rc;
    }
    for (int64_t t = 1; t < nt; t++)
        started[t] = pthread_create(&tid[t], NULL, op2_ev_thread, &job[t]) == 0;
    job[0].rc = op2_ev_modes(&job[0]);
    for (int64_t t = 1; t < nt; t++) {
        if (started[t])
            pthread_join(tid[t], NULL);
        else /* no thread: this range here */
            job[t].rc = op2_ev_modes(&job[t]);
    }
    /* the first event in (mode, point) order */
    int64_t best = -1, bk = INT64_MAX, bi = INT64_MAX;
    int mismatch = 0;
    for (int64_t t = 0; t < nt; t++) {
        op2_evjob *j = &job[t];
        int64_t lim = j->rc && j->ek == j->k0 ? j->rec_n : np;
        if (j->rec0 == OP2_REC_OWN && !(job[0].rc && job[0].ek == 0)
            && memcmp(j->own, ids, (size_t)lim * sizeof *ids) != 0)
            for (int64_t i = 0; i < lim; i++)
                if (j->own[i] != ids[i]) { /* first-mode ids all recorded */
                    if (j->k0 < bk || (j->k0 == bk && i < bi))
                        best = t, bk = j->k0, bi = i, mismatch = 1;
                    break;
                }
        if (j->rc && (j->ek < bk || (j->ek == bk && j->ei < bi)))
            best = t, bk = j->ek, bi = j->ei, mismatch = 0;
    }
    if (best >= 0 && mismatch) {
        /* decode that mode again against the first mode's ids: it stops at
         * the entry a serial read stops at, with its message */
        op2_evjob *j = &job[best];
        gm_err_clear(&j->err);
        j->k1 = j->k0 + 1;
        j->rec0 = OP2_REC_NONE;
        j->rc = op2_ev_modes(j);
        if (!j->rc)
            j->rc = gm_err_set(&j->err, GMSS_E_INTERNAL, "%s: subcase %lld: "
                               "point ids of a mode differ, yet decode",
                               r->path, (long long)subcase);
    }
    if (best >= 0) {
        rc = job[best].rc;
        if (rc != OP2_EV_UNSORTED)
            *r->e = job[best].err;
    }
    for (int64_t t = 0; t < nt; t++)
        free(job[t].own);
    return rc;
}

/* The points of a subcase from its first mode, in file order (when they
 * are not ascending, or no shapes are wanted), sorted when they need to be
 * (*perm), then the values when shapes are wanted. */
static int op2_ev_points(op2 *r, const op2_pairs *ps, const int64_t *sel,
                         int32_t n, int64_t np, int64_t ent, int32_t cplx,
                         int32_t *ids, gm_modeset *m, int64_t subcase,
                         const op2_pair *p0, int32_t **perm_out)
{
    op2_stream st;
    int rc0 = op2_stream_init(&st, r, &p0->data, ent);
    int unsorted = 0;
    for (int64_t i = 0; i < np && !rc0;) {
        const unsigned char *q;
        int64_t cnt = 0;
        rc0 = op2_stream_run(&st, ent, np - i, &q, &cnt);
        for (int64_t j = 0; !rc0 && j < cnt; j++, i++, q += ent) {
            int64_t w0 = op2_int(r, q);
            gm_point *pt = &m->point[i];
            pt->id = (int32_t)(w0 / 10);
            pt->kind = (int32_t)op2_int(r, q + r->wb);
            pt->cd = -1;
            ids[i] = pt->id;
            if (pt->id <= 0)
                rc0 = op2_fail(r, GMSS_E_FORMAT, op2_stream_off(&st, j * ent),
                               "subcase %lld: point id %lld is not positive",
                               (long long)subcase, (long long)(w0 / 10));
            unsorted |= i > 0 && pt->id <= pt[-1].id;
        }
    }
    op2_stream_free(&st);
    /* sorted by id, with perm[i] the sorted position of file entry i (NULL:
     * the identity) */
    if (!rc0 && unsorted)
        rc0 = op2_sort_points(r, m, p0->data.off, subcase, perm_out);
    if (!rc0 && gm_modeset_has_shapes(m))
        rc0 = op2_ev_values(r, ps, sel, n, np, ent, cplx, *perm_out, ids, 0, m,
                            subcase, p0->w5);
    return rc0;
}

/* One subcase's modes, points and shapes.  *streamed: every record of
 * sel[] was read to its end (which checks a predicted one). */
static int op2_ev_subcase(op2 *r, op2_table *t, op2_pairs *ps,
                          const int64_t *sel, int32_t n, int32_t cplx,
                          int *streamed)
{
    *streamed = 0;
    op2_pair *p0 = &ps->v[sel[0]];
    int64_t subcase = p0->subcase;
    gm_modeset *m = op2_set(r, subcase, 1);
    if (!m)
        return r->e->status;
    if (m->source_table[0])
        return op2_notice_once(r, "skipped eigenvectors of subcase %lld in %s "
                               "(already read from %s)", (long long)subcase,
                               t->name, m->source_table);
    int64_t nw = p0->num_wide;
    int64_t want_nw = cplx ? 14 : 8;
    if (nw != want_nw)
        return op2_fail(r, GMSS_E_FORMAT, p0->hdr + 9 * r->wb,
                        "subcase %lld: eigenvector entries of %lld words, "
                        "expected %lld", (long long)subcase, (long long)nw,
                        (long long)want_nw);
    int64_t ent = nw * r->wb;
    if (p0->data.nbytes % ent)
        return op2_fail(r, GMSS_E_FORMAT, p0->data.off,
                        "subcase %lld mode %lld: %lld bytes is not a whole "
                        "number of %lld-word point entries", (long long)subcase,
                        (long long)p0->w5, (long long)p0->data.nbytes,
                        (long long)nw);
    int64_t np = p0->data.nbytes / ent;
    if (np > GM_MAX_POINTS || n > GM_MAX_MODES)
        return op2_fail(r, GMSS_E_LIMIT, p0->data.off,
                        "%lld points x %d modes beyond the limits",
                        (long long)np, (int)n);
    for (int32_t k = 1; k < n; k++)
        if (ps->v[sel[k]].data.nbytes != p0->data.nbytes)
            return op2_fail(r, GMSS_E_FORMAT, ps->v[sel[k]].data.off,
                            "subcase %lld mode %lld has %lld bytes of points, "
                            "mode %lld has %lld", (long long)subcase,
                            (long long)ps->v[sel[k]].w5,
                            (long long)ps->v[sel[k]].data.nbytes,
                            (long long)p0->w5, (long long)p0->data.nbytes);
    snprintf(m->source_table, sizeof m->source_table, "%s", t->name);
    if (!m->title[0])
        op2_title(r, p0->hdr, m->title, sizeof m->title);

    /* modes from the record headers (LAMA, when present, overrides) */
    free(m->mode);
    m->mode = gm_calloc_array((size_t)n, sizeof(gm_mode));
    free(m->point);
    m->point = op2_alloc_big((size_t)np, sizeof(gm_point)); /* all set below */
    if (!m->mode || !m->point)
        return gm_err_set(r->e, GMSS_E_NOMEM, "%s: out of memory", r->path);
    m->nmode = n;
    m->npoint = (int32_t)np;
    for (int32_t k = 0; k < n; k++) {
        op2_pair *p = &ps->v[sel[k]];
        gm_mode *md = &m->mode[k];
        md->id = (int32_t)p->w5;
        md->order = k + 1;
        if (cplx) {
            /* complex modes: p = eigr + i eigi; keep omega = |eigi| */
            md->radians = fabs(p->w7);
            md->eigenvalue = md->radians * md->radians;
        } else {
            md->eigenvalue = p->w6;
            md->radians = sqrt(fabs(p->w6));
        }
        md->cycles = md->radians / OP2_TWO_PI;
        md->genmass = NAN;
        md->genstiff = NAN;
        int rc = op2_check_finite(r, cplx ? p->w7 : p->w6,
                                  p->hdr + (cplx ? 6 : 5) * r->wb,
                                  "eigenvalue of (subcase, mode)", subcase,
                                  p->w5, 0);
        if (rc)
            return rc;
    }

    int32_t *ids = op2_alloc_big((size_t)(np ? np : 1), sizeof *ids);
    if (!ids)
        return gm_err_set(r->e, GMSS_E_NOMEM, "%s: out of memory", r->path);
    int rc = GMSS_OK;
    if (r->o.want_shapes) {
        /* every entry is written below: each mode holds every point */
        size_t nv = (size_t)n * (size_t)np;
        /* real modes of a 32-bit file are kept as the file's floats (half
         * the memory); complex ones as the double real part */
        int f32 = r->wb == 4 && !cplx;
        void *sv = nv <= SIZE_MAX / 6
                       ? op2_alloc_big(nv * 6, f32 ? sizeof(float)
                                                   : sizeof(double))
                       : NULL;
        if (f32)
            m->shape32 = sv;
        else
            m->shape = sv;
        if (!sv)
            rc = gm_err_set(r->e, GMSS_E_NOMEM,
                            "%s: out of memory for %d modes x %lld points",
                            r->path, (int)n, (long long)np);
        /* NASTRAN writes points in ascending id order: then the points are
         * read with the first mode's values, in one pass */
        if (!rc)
            rc = op2_ev_values(r, ps, sel, n, np, ent, cplx, NULL, ids, 1, m,
                               subcase, p0->w5);
    }
    int32_t *perm = NULL;
    if (!r->o.want_shapes || rc == OP2_EV_UNSORTED)
        rc = op2_ev_points(r, ps, sel, n, np, ent, cplx, ids, m, subcase,
                           p0, &perm);
    free(ids);
    free(perm);
    *streamed = !rc && gm_modeset_has_shapes(m);
    if (!rc && cplx) {
        int64_t *cs = realloc(r->cplx_sub, (size_t)(r->ncplx + 1) * sizeof *cs);
        if (!cs)
            return gm_err_set(r->e, GMSS_E_NOMEM, "%s: out of memory", r->path);
        r->cplx_sub = cs;
        cs[r->ncplx++] = subcase;
        m->complex_part = 1;
        rc = op2_notice_once(r, "%s subcase %lld: complex eigenvectors, real "
                             "part kept", t->name, (long long)subcase);
    }
    return rc;
}

/* A record op2_record predicted, walked piece by piece now. */
static int op2_rec_verify(op2 *r, const op2_rec *rec)
{
    int keep = r->nopredict;
    r->nopredict = 1;
    op2_rec real;
    int64_t next;
    int rc = op2_record(r, rec->off, &real, &next);
    r->nopredict = keep;
    if (!rc && (real.nbytes != rec->nbytes || real.end != rec->end
                || real.mismatch))
        rc = op2_fail(r, GMSS_E_FORMAT, rec->off, "record pieces not as "
                      "predicted");
    return rc;
}

/* The records of one results table, before anything is read from them:
 * every record of a subcase carries that subcase's analysis code (one
 * damaged code would otherwise split a mode off into another analysis
 * and drop it), and a modal record's mode number is 1..INT32_MAX. */
static int op2_pairs_check(op2 *r, const op2_pairs *ps)
{
    if (ps->n == 0)
        return GMSS_OK;
    /* the usual table (one subcase, or subcases one after the other):
     * checked in file order, no sort */
    int64_t runs = 1;
    for (int64_t i = 1; i < ps->n; i++)
        runs += ps->v[i].subcase != ps->v[i - 1].subcase;
    op2_kix *x = gm_calloc_array((size_t)ps->n, sizeof *x);
    if (!x)
        return gm_err_set(r->e, GMSS_E_NOMEM, "%s: out of memory", r->path);
    for (int64_t i = 0; i < ps->n; i++) {
        x[i].key = ps->v[i].subcase;
        x[i].ix = i;
    }
    int sorted = 1; /* subcases ascending in file order: already grouped */
    for (int64_t i = 1; sorted && i < ps->n; i++)
        sorted = ps->v[i].subcase >= ps->v[i - 1].subcase;
    if (!sorted && runs > 1)
        qsort(x, (size_t)ps->n, sizeof *x, op2_kix_cmp);
    int rc = GMSS_OK;
    for (int64_t i = 0, g = 0; !rc && i < ps->n; i++) {
        if (x[i].key != x[g].key)
            g = i;
        const op2_pair *p = &ps->v[x[i].ix], *p0 = &ps->v[x[g].ix];
        /* the analysis code (approach / 10); the device code (approach %
         * 10: print, plot, punch) may differ between records (real files:
         * 61 and 64, 11 and 13 under one subcase) */
        int64_t an = p->approach / 10;
        if (an != p0->approach / 10)
            rc = op2_fail(r, GMSS_E_FORMAT, p->hdr, "record %d: subcase "
                          "%lld has approach code %lld here but approach "
                          "code %lld in record %d: analysis codes %lld and "
                          "%lld (a damaged header, or two analyses under one "
                          "subcase id)", (int)p->hk, (long long)p->subcase,
                          (long long)p->approach, (long long)p0->approach,
                          (int)p0->hk, (long long)an,
                          (long long)(p0->approach / 10));
        else if ((an == OP2_AN_MODES || an == OP2_AN_CMODES)
                 && (p->w5 < 1 || p->w5 > INT32_MAX))
            rc = op2_fail(r, GMSS_E_FORMAT, p->hdr + 4 * r->wb, "record %d: "
                          "subcase %lld: mode number %lld (mode numbers are "
                          "1..%d)", (int)p->hk, (long long)p->subcase,
                          (long long)p->w5, (int)INT32_MAX);
    }
    free(x);
    return rc;
}

/* Groups of records with equal keys (a subcase's eigenvectors; one
 * (subcase, element type, approach, width) of an element table), in O(n log
 * n): next[i] is the next record of i's group in file order, -1 after the
 * last (a scan of the rest of the table per group was quadratic in the
 * number of subcases). */
typedef struct op2_gkey {
    int64_t k[4], ix;
} op2_gkey;

static int op2_gkey_cmp(const void *a, const void *b)
{
    const op2_gkey *x = a, *y = b;
    for (int c = 0; c < 4; c++)
        if (x->k[c] != y->k[c])
            return (x->k[c] > y->k[c]) - (x->k[c] < y->k[c]);
    return (x->ix > y->ix) - (x->ix < y->ix);
}

static int64_t *op2_group_next(op2 *r, const op2_pairs *ps, int elem)
{
    op2_gkey *x = gm_calloc_array((size_t)ps->n + 1, sizeof *x);
    int64_t *next = gm_calloc_array((size_t)ps->n + 1, sizeof *next);
    if (!x || !next) {
        free(x);
        free(next);
        gm_err_set(r->e, GMSS_E_NOMEM, "%s: out of memory", r->path);
        return NULL;
    }
    int sorted = 1;
    for (int64_t i = 0; i < ps->n; i++) {
        const op2_pair *p = &ps->v[i];
        x[i].k[0] = p->subcase;
        x[i].k[1] = elem ? p->w3 : 0;
        x[i].k[2] = elem ? p->approach : 0;
        x[i].k[3] = elem ? p->num_wide : 0;
        x[i].ix = i;
        sorted &= i == 0 || op2_gkey_cmp(&x[i - 1], &x[i]) < 0;
    }
    if (!sorted)
        qsort(x, (size_t)ps->n, sizeof *x, op2_gkey_cmp);
    for (int64_t j = 0; j < ps->n; j++)
        next[x[j].ix] = j + 1 < ps->n
                                && memcmp(x[j].k, x[j + 1].k, sizeof x[j].k) == 0
                            ? x[j + 1].ix : -1;
    free(x);
    return next;
}

/* The n records sel[] of one subcase name each mode once. */
static int op2_modes_unique(op2 *r, const char *table, const op2_pairs *ps,
                            const int64_t *sel, int32_t n)
{
    op2_kix *x = gm_calloc_array((size_t)(n ? n : 1), sizeof *x);
    if (!x)
        return gm_err_set(r->e, GMSS_E_NOMEM, "%s: out of memory", r->path);
    int ascending = 1; /* the usual order: no sort needed */
    for (int32_t k = 0; k < n; k++) {
        x[k].key = ps->v[sel[k]].w5;
        x[k].ix = sel[k];
        ascending &= k == 0 || x[k].key > x[k - 1].key;
    }
    if (!ascending)
        qsort(x, (size_t)n, sizeof *x, op2_kix_cmp);
    int rc = GMSS_OK;
    for (int32_t k = 1; !rc && k < n; k++)
        if (x[k].key == x[k - 1].key) {
            const op2_pair *a = &ps->v[x[k - 1].ix], *b = &ps->v[x[k].ix];
            rc = op2_fail(r, GMSS_E_FORMAT, b->hdr + 4 * r->wb, "%s subcase "
                          "%lld: mode %lld given twice (records %d and %d, "
                          "eigenvalues %.9g and %.9g)", table,
                          (long long)a->subcase, (long long)a->w5,
                          (int)a->hk, (int)b->hk, a->w6, b->w6);
        }
    free(x);
    return rc;
}

static int op2_h_eigvec(op2 *r, op2_table *t)
{
    int32_t nset0 = r->f->nset;
    op2_pairs ps;
    /* eigenvector records are long and are read to their ends (which
     * checks what op2_record predicted); others are checked below */
    r->predict = r->o.want_shapes;
    int rc = op2_read_pairs(r, t, &ps);
    r->predict = 0;
    if (!rc)
        rc = op2_pairs_check(r, &ps);
    int64_t *sel = NULL, *next = NULL;
    if (!rc && ps.n && !(next = op2_group_next(r, &ps, 0)))
        rc = r->e->status;
    if (!rc && ps.n)
        sel = gm_calloc_array((size_t)ps.n, sizeof *sel);
    if (!rc && ps.n && !sel)
        rc = gm_err_set(r->e, GMSS_E_NOMEM, "%s: out of memory", r->path);
    /* mark handled pairs by setting their subcase in a copy */
    char *done = ps.n ? calloc((size_t)ps.n, 1) : NULL;
    if (!rc && ps.n && !done)
        rc = gm_err_set(r->e, GMSS_E_NOMEM, "%s: out of memory", r->path);
    for (int64_t i = 0; !rc && i < ps.n; i++) {
        op2_pair *p = &ps.v[i];
        int64_t an = p->approach / 10;
        if (done[i])
            continue;
        if (an == OP2_AN_STATICS && r->o.want_results) {
            done[i] = 1;
            if (op2_wanted_subcase(r, p->subcase))
                rc = op2_static_grid(r, t, p);
            continue;
        }
        if (an != OP2_AN_MODES && an != OP2_AN_CMODES) {
            done[i] = 1;
            rc = op2_notice_once(r, "skipped %s subcase %lld (analysis code "
                                 "%lld, not modes)", t->name,
                                 (long long)p->subcase, (long long)an);
            continue;
        }
        if (op2_is_sort2(t->name, p->tcode)) {
            rc = op2_fail(r, GMSS_E_UNSUPPORTED, p->hdr + r->wb,
                          "SORT2 eigenvectors (table code %lld) are not "
                          "supported; write them SORT1", (long long)p->tcode);
            break;
        }
        int32_t n = 0;
        int32_t cplx = an == OP2_AN_CMODES || p->format == 2 || p->format == 3;
        /* the subcase's records (one analysis code: op2_pairs_check) */
        for (int64_t j = i; j >= 0; j = next[j])
            if (!done[j]) {
                done[j] = 1;
                sel[n++] = j;
            }
        if (!op2_wanted_subcase(r, p->subcase)) {
            op2_skipped_subcase(r, p->subcase);
            continue;
        }
        if ((rc = op2_modes_unique(r, t->name, &ps, sel, n)))
            break;
        int streamed = 0;
        rc = op2_ev_subcase(r, t, &ps, sel, n, cplx, &streamed);
        for (int32_t k = 0; streamed && k < n; k++)
            done[sel[k]] = 2;
    }
    for (int64_t i = 0; !rc && i < ps.n; i++)
        if (ps.v[i].data.predicted && done[i] != 2)
            rc = op2_rec_verify(r, &ps.v[i].data);
    if (!rc && !t->what && r->f->nset == nset0)
        t->what = "skipped"; /* nothing read (transient, frequency, ...) */
    free(done);
    free(next);
    free(sel);
    free(ps.v);
    return rc;
}

/* OQG1 (issue 16): static SPC forces (table code 3) as a result set's
 * GM_QTY_SPCFORCE, read only for result sets (gm_read_opts.want_results).
 * A table with none (modal, transient, ... SPC forces) is a skipped table,
 * noticed as any table gmss does not read. */
static int op2_h_spcf(op2 *r, op2_table *t)
{
    op2_pairs ps;
    int nread = 0;
    int rc = op2_read_pairs(r, t, &ps);
    if (!rc)
        rc = op2_pairs_check(r, &ps);
    for (int64_t i = 0; !rc && i < ps.n; i++) {
        const op2_pair *p = &ps.v[i];
        if (p->approach / 10 == OP2_AN_STATICS && p->tcode == 3 &&
            op2_wanted_subcase(r, p->subcase)) {
            rc = op2_static_grid(r, t, p);
            nread++;
        }
    }
    free(ps.v);
    if (!rc && nread == 0) {
        t->what = "skipped";
        rc = op2_notice_once(r, "skipped table %s (not read by gmss)",
                             t->name);
    }
    return rc;
}

/* ---- 3d. element results --------------------------------------------- */

typedef struct op2_elayout {
    int etype;
    int kind;          /* GM_RES_FORCE / GM_RES_STRESS */
    int num_wide;
    int lead;          /* words after the eid before the first sub-row */
    int nsub;          /* sub-rows per element (beam stations, corners) */
    const char *comps; /* names of one sub-row's words, space separated */
} op2_elayout;

/* Real SORT1 layouts (DMAP guide OEF / OES record 4). */
static const op2_elayout op2_layouts[] = {
    { 1, GM_RES_FORCE, 3, 0, 1, "AF TRQ" },                      /* CROD */
    { 3, GM_RES_FORCE, 3, 0, 1, "AF TRQ" },                      /* CTUBE */
    { 10, GM_RES_FORCE, 3, 0, 1, "AF TRQ" },                     /* CONROD */
    { 2, GM_RES_FORCE, 100, 0, 11,
      "GRID SD BM1 BM2 TS1 TS2 AF TTRQ WTRQ" },                   /* CBEAM */
    { 34, GM_RES_FORCE, 9, 0, 1, "BM1A BM2A BM1B BM2B TS1 TS2 AF TRQ" },
    { 11, GM_RES_FORCE, 2, 0, 1, "F" },                          /* CELAS1 */
    { 12, GM_RES_FORCE, 2, 0, 1, "F" },
    { 13, GM_RES_FORCE, 2, 0, 1, "F" },
    { 14, GM_RES_FORCE, 2, 0, 1, "F" },
    { 102, GM_RES_FORCE, 7, 0, 1, "FX FY FZ MX MY MZ" },         /* CBUSH */
    { 33, GM_RES_FORCE, 9, 0, 1, "FX FY FXY MX MY MXY QX QY" },
    { 74, GM_RES_FORCE, 9, 0, 1, "FX FY FXY MX MY MXY QX QY" },
    { 144, GM_RES_FORCE, 47, 1, 5,
      "GRID FX FY FXY MX MY MXY QX QY" },                      /* CQUAD4 */
    { 1, GM_RES_STRESS, 5, 0, 1, "AX AMS TR TMS" },
    { 3, GM_RES_STRESS, 5, 0, 1, "AX AMS TR TMS" },
    { 10, GM_RES_STRESS, 5, 0, 1, "AX AMS TR TMS" },
    { 2, GM_RES_STRESS, 111, 0, 11,
      "GRID SD SXC SXD SXE SXF SMAX SMIN MST MSC" },
    { 34, GM_RES_STRESS, 16, 0, 1,
      "S1A S2A S3A S4A AX SMAXA SMINA MST S1B S2B S3B S4B SMAXB SMINB MSC" },
    { 11, GM_RES_STRESS, 2, 0, 1, "S" },
    { 12, GM_RES_STRESS, 2, 0, 1, "S" },
    { 13, GM_RES_STRESS, 2, 0, 1, "S" },
    { 102, GM_RES_STRESS, 7, 0, 1, "TX TY TZ RX RY RZ" },
    { 33, GM_RES_STRESS, 17, 0, 1,
      "FD1 SX1 SY1 TXY1 ANGLE1 MAJOR1 MINOR1 VONMISES1 "
      "FD2 SX2 SY2 TXY2 ANGLE2 MAJOR2 MINOR2 VONMISES2" },
    { 74, GM_RES_STRESS, 17, 0, 1,
      "FD1 SX1 SY1 TXY1 ANGLE1 MAJOR1 MINOR1 VONMISES1 "
      "FD2 SX2 SY2 TXY2 ANGLE2 MAJOR2 MINOR2 VONMISES2" },
    { 144, GM_RES_STRESS, 87, 1, 5,
      "GRID FD1 SX1 SY1 TXY1 ANGLE1 MAJOR1 MINOR1 VONMISES1 "
      "FD2 SX2 SY2 TXY2 ANGLE2 MAJOR2 MINOR2 VONMISES2" },
};

static const char *op2_etype_name(int64_t t)
{
    static const struct { int t; const char *n; } names[] = {
        { 1, "CROD" }, { 2, "CBEAM" }, { 3, "CTUBE" }, { 4, "CSHEAR" },
        { 10, "CONROD" }, { 11, "CELAS1" }, { 12, "CELAS2" },
        { 13, "CELAS3" }, { 14, "CELAS4" }, { 20, "CDAMP1" },
        { 21, "CDAMP2" }, { 22, "CDAMP3" }, { 23, "CDAMP4" },
        { 24, "CVISC" }, { 33, "CQUAD4" }, { 34, "CBAR" },
        { 35, "CCONEAX" }, { 38, "CGAP" }, { 39, "CTETRA" },
        { 40, "CBUSH1D" }, { 64, "CQUAD8" }, { 67, "CHEXA" },
        { 68, "CPENTA" }, { 69, "CBEND" }, { 70, "CTRIAR" },
        { 74, "CTRIA3" }, { 75, "CTRIA6" }, { 82, "CQUADR" },
        { 95, "CQUAD4" }, { 96, "CQUAD8" }, { 97, "CTRIA3" },
        { 98, "CTRIA6" }, { 100, "CBAR" }, { 102, "CBUSH" },
        { 144, "CQUAD4" }, { 189, "VUQUAD" }, { 190, "VUTRIA" },
        { 227, "CTRIAR" }, { 228, "CQUADR" }, { 232, "CQUADR" },
        { 233, "CTRIAR" }, { 255, "CPYRAM" },
    };
    for (size_t i = 0; i < sizeof names / sizeof names[0]; i++)
        if (names[i].t == t)
            return names[i].n;
    return "?";
}

/* The pieces of rec (payload offsets) appended to x as its next record
 * (gm_read_opts.elem_index). */
static int op2_index_pieces(op2 *r, const op2_rec *rec, gm_elemidx *x)
{
    int rc = gm_elemidx_begin(x, r->e);
    int64_t pos = rec->off, logical = 0;
    for (int32_t i = 0; !rc && i < rec->npiece; i++) {
        int64_t n, after, q, len;
        rc = op2_marker(r, pos, &n, &after);
        if (!rc)
            rc = op2_block(r, after, &q, &len, &pos);
        if (!rc && len > 0)
            rc = gm_elemidx_piece(x, q, logical, len, r->e);
        logical += len;
    }
    if (!rc && logical != rec->nbytes)
        rc = op2_fail(r, GMSS_E_FORMAT, rec->off, "element record: pieces "
                      "hold %lld bytes, the record %lld", (long long)logical,
                      (long long)rec->nbytes);
    return rc;
}

/* Element results of one (table, element type, subcase), in file mode
 * order, awaiting the owning mode set. */
typedef struct op2_pend {
    int64_t subcase;
    int32_t *mode_id;       /* [res.nmode] */
    double *eig;            /* [res.nmode] header eigenvalues */
    int32_t *hk;            /* [res.nmode] their header record numbers */
    gm_elemres res;
} op2_pend;

static int op2_split_comps(const char *s, char (**out)[GM_NAME_MAX],
                           int nsubword)
{
    *out = gm_calloc_array((size_t)nsubword, GM_NAME_MAX);
    if (!*out)
        return -1;
    int c = 0;
    while (*s && c < nsubword) {
        while (*s == ' ')
            s++;
        int m = 0;
        while (*s && *s != ' ' && m < GM_NAME_MAX - 1)
            (*out)[c][m++] = *s++;
        c++;
    }
    return c;
}

/* The layout of element type etype, result kind (strains use the stress
 * layouts) and num_wide words per entry; NULL when none (the table holds
 * one entry per such triple). */
static const op2_elayout *op2_find_layout(int64_t etype, int kind,
                                          int64_t num_wide)
{
    int lkind = kind == GM_RES_STRAIN ? GM_RES_STRESS : kind;
    for (size_t l = 0; l < sizeof op2_layouts / sizeof op2_layouts[0]; l++)
        if (op2_layouts[l].etype == etype && op2_layouts[l].kind == lkind
            && op2_layouts[l].num_wide == num_wide)
            return &op2_layouts[l];
    return NULL;
}

int gm_op2_comp_names(int32_t etype, int32_t kind, int32_t nvalue,
                      char (*names)[GM_NAME_MAX])
{
    /* one row per element: nvalue words after the element id */
    const op2_elayout *L = nvalue >= 1 ? op2_find_layout(etype, kind,
                                                         nvalue + 1)
                                       : NULL;
    if (!L || L->lead != 0 || L->nsub != 1)
        return 0;
    char(*c)[GM_NAME_MAX] = NULL;
    int got = op2_split_comps(L->comps, &c, nvalue);
    if (got == nvalue)
        memcpy(names, c, (size_t)nvalue * GM_NAME_MAX);
    free(c);
    return got == nvalue;
}

/* Element results of one (table, element type, subcase): modes (statics
 * 0, every pair one mode, awaiting the mode set in r->pend) or one static
 * result (statics 1: one pair, moved into the subcase's result set; NaN
 * values — components without a bound — are kept, infinities refused). */
static int op2_elem_group(op2 *r, op2_table *t, op2_pairs *ps,
                          const int64_t *sel, int32_t n,
                          const op2_elayout *L, int kind, int statics)
{
    op2_pair *p0 = &ps->v[sel[0]];
    int64_t ent = (int64_t)L->num_wide * r->wb;
    int sw = (L->num_wide - 1 - L->lead) / L->nsub; /* words per sub-row */
    if (p0->data.nbytes % ent)
        return op2_fail(r, GMSS_E_FORMAT, p0->data.off,
                        "%s record %d: %lld bytes is not a whole number of "
                        "%d-word entries", op2_etype_name(L->etype),
                        (int)p0->data.k, (long long)p0->data.nbytes,
                        L->num_wide);
    int64_t nel = p0->data.nbytes / ent;
    int64_t nitem = nel * L->nsub;
    for (int32_t k = 1; k < n; k++)
        if (ps->v[sel[k]].data.nbytes != p0->data.nbytes)
            return op2_fail(r, GMSS_E_FORMAT, ps->v[sel[k]].data.off,
                            "%s mode %lld has %lld bytes, mode %lld has %lld",
                            op2_etype_name(L->etype),
                            (long long)ps->v[sel[k]].w5,
                            (long long)ps->v[sel[k]].data.nbytes,
                            (long long)p0->w5, (long long)p0->data.nbytes);
    op2_pend *pv = realloc(r->pend, (size_t)(r->npend + 1) * sizeof *pv);
    if (!pv)
        return gm_err_set(r->e, GMSS_E_NOMEM, "%s: out of memory", r->path);
    r->pend = pv;
    op2_pend *pd = &r->pend[r->npend++];
    memset(pd, 0, sizeof *pd);
    pd->subcase = p0->subcase;
    gm_elemres *res = &pd->res;
    snprintf(res->table, sizeof res->table, "%s", t->name);
    snprintf(res->etype, sizeof res->etype, "%s", op2_etype_name(L->etype));
    res->etype_code = L->etype;
    res->kind = kind;
    res->ncomp = sw;
    res->nitem = nitem;
    res->nmode = n;
    pd->mode_id = gm_calloc_array((size_t)n, sizeof(int32_t));
    pd->eig = gm_calloc_array((size_t)n, sizeof(double));
    pd->hk = gm_calloc_array((size_t)n, sizeof(int32_t));
    res->eid = gm_calloc_array((size_t)nitem, sizeof(int32_t));
    res->sub = gm_calloc_array((size_t)nitem, sizeof(int32_t));
    if (op2_split_comps(L->comps, &res->comp, sw) != sw)
        return gm_err_set(r->e, GMSS_E_NOMEM, "%s: out of memory", r->path);
    /* floats straight from a 32-bit file when asked (gmss run): the same
       values gm_elemres_narrow would leave, without the double array; a
       GRID word (an integer id, not always exact in float) keeps double */
    int f32 = (r->o.elem_float || r->o.elem_index) && r->wb == 4 &&
              !statics && strcmp(res->comp[0], "GRID") != 0;
    /* values left in the file, their record pieces indexed (elemsrc.h) */
    gm_elemidx *ix = NULL;
    if (f32 && r->o.elem_index) {
        ix = calloc(1, sizeof *ix);
        if (!ix)
            return gm_err_set(r->e, GMSS_E_NOMEM, "%s: out of memory",
                              r->path);
        res->ext = ix;
        res->ext_free = gm_elemidx_free;
        ix->big = r->big;
        ix->nmode = n;
        ix->ent = ent;
        ix->lead = L->lead;
        ix->nsub = L->nsub;
        ix->sw = sw;
        ix->nent = nel;
        ix->order = gm_calloc_array((size_t)n, sizeof *ix->order);
        if (!ix->order)
            return gm_err_set(r->e, GMSS_E_NOMEM, "%s: out of memory",
                              r->path);
        for (int32_t k = 0; k < n; k++)
            ix->order[k] = k;
    }
    size_t nval = (size_t)n * (size_t)nitem * (size_t)sw;
    if (f32 && !ix)
        res->value32 = gm_calloc_array(nval, sizeof(float));
    else if (!f32)
        res->value = gm_calloc_array(nval, sizeof(double));
    if (!pd->mode_id || !pd->eig || !pd->hk || !res->eid || !res->sub ||
        (!res->value && !res->value32 && !ix))
        return gm_err_set(r->e, GMSS_E_NOMEM, "%s: out of memory", r->path);
    unsigned char scratch[OP2_MAX_ENTRY_WORDS * 8];
    for (int32_t k = 0; k < n; k++) {
        op2_pair *p = &ps->v[sel[k]];
        pd->mode_id[k] = (int32_t)p->w5;
        pd->eig[k] = p->w6;
        pd->hk[k] = p->hk;
        op2_rd d;
        op2_rd_init(&d, r, &p->data);
        size_t k0 = (size_t)k * (size_t)nitem * (size_t)sw;
        double *vk = f32 ? NULL : res->value + k0;
        float *vk32 = f32 && !ix ? res->value32 + k0 : NULL;
        if (ix) {
            int rc = op2_index_pieces(r, &p->data, ix);
            if (rc)
                return rc;
        }
        for (int64_t e = 0; e < nel; e++) {
            int64_t off;
            const unsigned char *q = op2_rd_take(&d, ent, scratch, &off);
            if (!q)
                return r->e->status;
            int32_t eid = 0;
            int rc = op2_to_i32(r, op2_int(r, q) / 10, off, "element id",
                                &eid);
            if (rc)
                return rc;
            for (int s = 0; s < L->nsub; s++) {
                int64_t it = e * L->nsub + s;
                if (k == 0) {
                    res->eid[it] = eid;
                    res->sub[it] = s;
                } else if (res->eid[it] != eid) {
                    return op2_fail(r, GMSS_E_FORMAT, off,
                                    "%s mode %lld: element %d where mode "
                                    "%lld has element %d",
                                    res->etype, (long long)p->w5, (int)eid,
                                    (long long)p0->w5, (int)res->eid[it]);
                }
                const unsigned char *w = q + (1 + L->lead + s * sw) * r->wb;
                if (f32) {
                    float *d32 = vk32 ? vk32 + (size_t)it * (size_t)sw : NULL;
                    for (int c = 0; c < sw; c++) {
                        float x = op2_flt32(r, w + c * 4);
                        if (!isfinite(x))
                            return op2_fail(r, GMSS_E_NUMERIC, off,
                                            "%s element %d mode %lld %s is "
                                            "%s", res->etype, (int)eid,
                                            (long long)p->w5, res->comp[c],
                                            isnan(x) ? "NaN" : "infinite");
                        if (d32)
                            d32[c] = x;
                    }
                    continue;
                }
                double *dst = vk + (size_t)it * (size_t)sw;
                for (int c = 0; c < sw; c++) {
                    /* GRID words are integers; all others are reals */
                    if (c == 0 && strcmp(res->comp[0], "GRID") == 0) {
                        dst[c] = (double)op2_int(r, w);
                        continue;
                    }
                    double x = op2_flt(r, w + c * r->wb);
                    if (!isfinite(x) && !(statics && isnan(x)))
                        return op2_fail(r, GMSS_E_NUMERIC, off,
                                        "%s element %d mode %lld %s is %s",
                                        res->etype, (int)eid, (long long)p->w5,
                                        res->comp[c],
                                        isnan(x) ? "NaN" : "infinite");
                    dst[c] = x;
                }
            }
        }
    }
    char what[96];
    const char *kn = kind == GM_RES_FORCE ? "forces"
                     : kind == GM_RES_STRESS ? "stresses" : "strains";
    if (statics)
        snprintf(what, sizeof what, "%s %s, static subcase %lld, %lld "
                 "elements", res->etype, kn, (long long)pd->subcase,
                 (long long)nel);
    else
        snprintf(what, sizeof what, "%s %s, %d modes x %lld elements",
                 res->etype, kn, (int)n, (long long)nel);
    if (!gm_file_add_table(r->f, t->name, t->off, -1, what, r->e))
        return r->e->status;
    if (!statics)
        return GMSS_OK;
    /* a result set holds one value per component: into the subcase's set */
    gm_resultset *rs = op2_res_set(r, p0);
    gm_elemres *dst = rs ? gm_resultset_add_elemres(rs, r->e) : NULL;
    if (!dst)
        return r->e->status;
    pd = &r->pend[r->npend - 1];
    *dst = pd->res;
    free(pd->mode_id);
    free(pd->eig);
    free(pd->hk);
    r->npend--;
    return GMSS_OK;
}

/* Whether subcase's result set has element results of etype and kind. */
static int op2_res_has_elem(const op2 *r, int64_t subcase, int64_t etype,
                            int kind)
{
    const gm_results *res = r->f->results;
    for (int32_t s = 0; res && s < res->nset; s++) {
        if (res->set[s].subcase != subcase)
            continue;
        for (int32_t k = 0; k < res->set[s].nelemres; k++)
            if (res->set[s].elemres[k].etype_code == etype
                && res->set[s].elemres[k].kind == kind)
                return 1;
    }
    return 0;
}

static int op2_h_elem(op2 *r, op2_table *t, int kind)
{
    int32_t npend0 = r->npend;
    op2_pairs ps;
    int rc = op2_read_pairs(r, t, &ps);
    if (!rc)
        rc = op2_pairs_check(r, &ps);
    int64_t *sel = ps.n ? gm_calloc_array((size_t)ps.n, sizeof *sel) : NULL;
    char *done = ps.n ? calloc((size_t)ps.n, 1) : NULL;
    int64_t *next = !rc && ps.n ? op2_group_next(r, &ps, 1) : NULL;
    if (!rc && ps.n && (!sel || !done || !next))
        rc = next ? gm_err_set(r->e, GMSS_E_NOMEM, "%s: out of memory",
                               r->path)
                  : r->e->status;
    for (int64_t i = 0; !rc && i < ps.n; i++) {
        op2_pair *p = &ps.v[i];
        if (done[i])
            continue;
        int32_t n = 0;
        for (int64_t j = i; j >= 0; j = next[j])
            if (!done[j]) {
                done[j] = 1;
                sel[n++] = j;
            }
        int64_t an = p->approach / 10;
        const char *en = op2_etype_name(p->w3);
        int statics = an == OP2_AN_STATICS && r->o.want_results;
        /* superelements, design cycles: the first one is kept */
        int seen = statics && op2_res_has_elem(r, p->subcase, p->w3, kind);
        if (statics && (n > 1 || seen)) {
            rc = op2_notice_once(r, "skipped %s static subcase %lld element "
                                 "type %lld (%s) at byte %lld (the subcase "
                                 "has it already: another superelement or "
                                 "design cycle; gmss keeps the first)",
                                 t->name, (long long)p->subcase,
                                 (long long)p->w3, en,
                                 (long long)ps.v[sel[n > 1 ? 1 : 0]].hdr);
            if (rc || seen)
                continue;
            n = 1;
        }
        if (kind == GM_RES_STRAIN && !statics) {
            rc = op2_notice_once(r, "skipped %s subcase %lld (strains are "
                                 "read for result sets only)", t->name,
                                 (long long)p->subcase);
            continue;
        }
        if (an != OP2_AN_MODES && !statics) {
            rc = op2_notice_once(r, "skipped %s subcase %lld (analysis code "
                                 "%lld, not real modes)", t->name,
                                 (long long)p->subcase, (long long)an);
            continue;
        }
        if (!op2_wanted_subcase(r, p->subcase)) {
            op2_skipped_subcase(r, p->subcase);
            continue;
        }
        const op2_elayout *L = op2_find_layout(p->w3, kind, p->num_wide);
        if (!L || p->format != 1 || op2_is_sort2(t->name, p->tcode)) {
            char what[96];
            snprintf(what, sizeof what, "skipped element type %lld (%s)",
                     (long long)p->w3, en);
            if (!gm_file_add_table(r->f, t->name, t->off, -1, what, r->e))
                rc = r->e->status;
            else
                rc = op2_notice_once(r, "skipped %s element type %lld (%s)",
                                     t->name, (long long)p->w3, en);
            continue;
        }
        if (statics)
            t->what = "static results";
        if (r->o.want_elements && !statics)
            rc = op2_modes_unique(r, t->name, &ps, sel, n);
        if (!rc && r->o.want_elements)
            rc = op2_elem_group(r, t, &ps, sel, n, L, kind, statics);
    }
    if (!rc && !t->what && r->o.want_elements && r->npend == npend0)
        t->what = "skipped"; /* nothing read (transient, frequency, ...) */
    free(done);
    free(next);
    free(sel);
    free(ps.v);
    return rc;
}

/* ---- 3e. OGPWG, GEOM1, BGPDT ----------------------------------------- */

static int op2_h_ogpwg(op2 *r, op2_table *t)
{
    op2_pairs ps;
    int rc = op2_read_pairs(r, t, &ps);
    for (int64_t i = 0; !rc && i < ps.n && !r->f->gpwg.present; i++) {
        op2_pair *p = &ps.v[i];
        if (p->data.nbytes != (int64_t)OP2_OGPWG_WORDS * r->wb) {
            rc = op2_fail(r, GMSS_E_FORMAT, p->data.off,
                          "OGPWG record of %lld bytes, expected %d words",
                          (long long)p->data.nbytes, OP2_OGPWG_WORDS);
            break;
        }
        unsigned char scratch[OP2_OGPWG_WORDS * 8];
        op2_rd d;
        int64_t off;
        op2_rd_init(&d, r, &p->data);
        const unsigned char *q = op2_rd_take(&d, p->data.nbytes, scratch, &off);
        if (!q) {
            rc = r->e->status;
            break;
        }
        double v[OP2_OGPWG_WORDS];
        for (int j = 0; j < OP2_OGPWG_WORDS && !rc; j++) {
            v[j] = op2_flt(r, q + j * r->wb);
            rc = op2_check_finite(r, v[j], off + j * r->wb,
                                  "OGPWG (record, word)", p->data.k, j + 1, 0);
        }
        if (rc)
            break;
        gm_gpwg *g = &r->f->gpwg;
        g->present = 1;
        g->ref_point = (int32_t)p->w3;
        memcpy(g->mo, v, sizeof g->mo);
        memcpy(g->s, v + 36, sizeof g->s);
        for (int a = 0; a < 3; a++) { /* rows of [mass, cg x, cg y, cg z] */
            g->mass[a] = v[45 + 4 * a];
            for (int b = 0; b < 3; b++)
                g->cg[3 * a + b] = v[45 + 4 * a + 1 + b];
        }
        memcpy(g->is, v + 57, sizeof g->is);
        memcpy(g->iq, v + 66, sizeof g->iq);
        memcpy(g->q, v + 69, sizeof g->q);
    }
    free(ps.v);
    return rc;
}

static int op2_add_grids(op2 *r, int64_t n)
{
    if (n > GM_MAX_POINTS || (int64_t)r->f->ngrid + n > GM_MAX_POINTS)
        return gm_err_set(r->e, GMSS_E_LIMIT, "%s: %lld grids", r->path,
                          (long long)n);
    gm_grid *g = realloc(r->f->grid, (size_t)(r->f->ngrid + n) * sizeof *g);
    if (!g)
        return gm_err_set(r->e, GMSS_E_NOMEM, "%s: out of memory", r->path);
    r->f->grid = g;
    return GMSS_OK;
}

static int op2_h_geom1(op2 *r, op2_table *t)
{
    op2_walk w = { t->body, -2 };
    op2_rec rec;
    int rc;
    while ((rc = op2_walk_next(r, &w, &rec)) > 0) {
        t->nrec++;
        if (rec.k == -2 || rec.nbytes < 3 * r->wb)
            continue;
        op2_rd d;
        int64_t off;
        unsigned char scratch[OP2_GRID_WIDE_DP * 8];
        op2_rd_init(&d, r, &rec);
        const unsigned char *q = op2_rd_take(&d, 3 * r->wb, scratch, &off);
        if (!q)
            return r->e->status;
        if (op2_int(r, q) != OP2_GRID_KEY)
            continue;
        /* key (4501, 45, 1): x1 x2 x3 in words; (4501, 45, 1120001): in
         * double precision (NX, MSC 2014 and later), 11 words in 32-bit
         * files; in 64-bit files both forms are 8 words of 8 bytes */
        int64_t k3 = op2_int(r, q + 2 * r->wb);
        if (k3 != 1 && k3 != OP2_GRID_KEY_DP) {
            if ((rc = op2_notice_once(r, "skipped %s GRID record at byte "
                                      "%lld (key 4501 45 %lld not known)",
                                      t->name, (long long)rec.off,
                                      (long long)k3)))
                return rc;
            continue;
        }
        int dp = k3 == OP2_GRID_KEY_DP && r->wb == 4;
        int wide = dp ? OP2_GRID_WIDE_DP : OP2_GRID_WIDE;
        int64_t ent = (int64_t)wide * r->wb;
        int64_t body = rec.nbytes - 3 * r->wb;
        if (body % ent)
            return op2_fail(r, GMSS_E_FORMAT, rec.off,
                            "GRID record of %lld bytes is not a whole number "
                            "of %d-word cards", (long long)body, wide);
        int64_t n = body / ent;
        if ((rc = op2_add_grids(r, n)))
            return rc;
        int32_t ngrid0 = r->f->ngrid;
        for (int64_t i = 0; i < n; i++) {
            q = op2_rd_take(&d, ent, scratch, &off);
            if (!q)
                return r->e->status;
            gm_grid *g = &r->f->grid[r->f->ngrid];
            int64_t wide[4] = { op2_int(r, q), op2_int(r, q + r->wb), 0, 0 };
            int after = dp ? 8 : 5; /* cd ps seid after the coordinates */
            wide[2] = op2_int(r, q + after * r->wb);
            wide[3] = op2_int(r, q + (after + 1) * r->wb);
            int c4 = 0;
            while (c4 < 4 && wide[c4] >= INT32_MIN && wide[c4] <= INT32_MAX)
                c4++;
            if (c4 < 4) {
                /* ids gmss cannot keep (64-bit MSC files number
                 * superelement grids 80000000001 ...): the record is
                 * skipped, never truncated into other ids; the grids give
                 * only output coordinate systems */
                static const char *const nm[4] = { "id", "cp", "cd", "ps" };
                r->f->ngrid = ngrid0;
                rc = op2_notice_once(r, "skipped %s GRID record at byte %lld "
                                     "(GRID %s %lld at byte %lld is beyond "
                                     "the 32-bit range gmss keeps)", t->name,
                                     (long long)rec.off, nm[c4],
                                     (long long)wide[c4], (long long)off);
                if (rc)
                    return rc;
                break;
            }
            g->id = (int32_t)wide[0];
            g->cp = (int32_t)wide[1];
            for (int c = 0; c < 3; c++) {
                int64_t at = dp ? 8 + 8 * c : (2 + c) * r->wb;
                g->x[c] = dp ? gm_get_f64(q + at, r->big) : op2_flt(r, q + at);
                if ((rc = op2_check_finite(r, g->x[c], off + at,
                                           "GRID (id, coordinate)", g->id,
                                           c + 1, c + 1)))
                    return rc;
            }
            g->cd = (int32_t)wide[2];
            g->ps = (int32_t)wide[3];
            r->f->ngrid++;
        }
        if (r->f->ngrid > ngrid0)
            r->grids_from_geom1 = 1;
    }
    if (rc < 0)
        return rc;
    t->end = w.pos;
    return GMSS_OK;
}

/* BGPDT, 12-word form (32-bit) / 9-word form (64-bit): cd sil id 61 ps 0
 * then x y z in double precision.  Used when GEOM1 has no GRID cards. */
static int op2_h_bgpdt(op2 *r, op2_table *t)
{
    op2_walk w = { t->body, -2 };
    op2_rec rec;
    int rc;
    int64_t nnode = t->trailer[1];
    int64_t nw = r->wb == 4 ? 12 : 9;
    while ((rc = op2_walk_next(r, &w, &rec)) > 0) {
        t->nrec++;
        if (rec.k != -3 || r->grids_from_geom1 || nnode <= 0)
            continue;
        /* nnode is the trailer's word: compared by division, as
         * nnode * nw * wb can overflow (issue 21) */
        if (rec.nbytes % (nw * r->wb) || rec.nbytes / (nw * r->wb) != nnode) {
            rc = op2_notice_once(r, "skipped BGPDT (%lld bytes for %lld grids: "
                                 "not the %lld-word form)",
                                 (long long)rec.nbytes, (long long)nnode,
                                 (long long)nw);
            if (rc)
                return rc;
            continue;
        }
        if ((rc = op2_add_grids(r, nnode)))
            return rc;
        op2_rd d;
        op2_rd_init(&d, r, &rec);
        unsigned char scratch[12 * 8];
        for (int64_t i = 0; i < nnode; i++) {
            int64_t off;
            const unsigned char *q = op2_rd_take(&d, nw * r->wb, scratch, &off);
            if (!q)
                return r->e->status;
            gm_grid *g = &r->f->grid[r->f->ngrid];
            memset(g, 0, sizeof *g);
            int64_t wide[3] = { op2_int(r, q), op2_int(r, q + 2 * r->wb),
                                op2_int(r, q + 4 * r->wb) };
            int c3 = 0;
            while (c3 < 3 && wide[c3] >= INT32_MIN && wide[c3] <= INT32_MAX)
                c3++;
            if (c3 < 3) { /* as GEOM1: skipped, never truncated */
                static const char *const nm[3] = { "cd", "id", "ps" };
                r->f->ngrid -= (int32_t)i;
                rc = op2_notice_once(r, "skipped %s (BGPDT %s %lld at byte "
                                     "%lld is beyond the 32-bit range gmss "
                                     "keeps)", t->name, nm[c3],
                                     (long long)wide[c3], (long long)off);
                if (rc)
                    return rc;
                break;
            }
            g->cd = (int32_t)wide[0];
            g->id = (int32_t)wide[1];
            g->ps = (int32_t)wide[2];
            g->cp = 0; /* BGPDT is in the basic system */
            for (int c = 0; c < 3; c++) {
                g->x[c] = gm_get_f64(q + 6 * r->wb + 8 * c, r->big);
                if ((rc = op2_check_finite(r, g->x[c], off + 6 * r->wb + 8 * c,
                                           "BGPDT (id, coordinate)", g->id,
                                           c + 1, c + 1)))
                    return rc;
            }
            r->f->ngrid++;
        }
    }
    if (rc < 0)
        return rc;
    t->end = w.pos;
    return GMSS_OK;
}

/* ---- 3e'. PVT0 (the run's PARAM entries) ------------------------------ */

/* PVT0 data record (doc/formats-op2.md "PVT0"; facts read with pyNastran
 * on the peer files): entries of name (2 words, 8 characters), type code
 * (1 word), value: 1 integer and 7 logical (1 word), 2 real (1 word: a
 * float in 32-bit files, a double in 64-bit ones), 3 characters (2
 * words), 5 complex (2 words).  The other type codes (4 double, 6 complex
 * double) appear in no file gmss has seen: decoding stops there with a
 * notice and gm_pvt0.complete 0, never a guess at their width. */
#define OP2_PVT0_MAX_WORDS 5   /* widest entry decoded: name, type, 2 words */

/* A PARAM name: 1..8 of A-Z 0-9 _ , starting with a letter. */
static int op2_param_name_ok(const char *s)
{
    if (!((s[0] >= 'A' && s[0] <= 'Z') || (s[0] >= 'a' && s[0] <= 'z')))
        return 0;
    for (const char *p = s; *p; p++)
        if (!((*p >= 'A' && *p <= 'Z') || (*p >= 'a' && *p <= 'z') ||
              (*p >= '0' && *p <= '9') || *p == '_'))
            return 0;
    return 1;
}

static int op2_pvt0_stop(op2 *r, op2_table *t, int64_t off, const char *why,
                         const char *name, long long v)
{
    r->f->pvt0.complete = 0;
    return op2_notice_once(r, "%s: PVT0 entry %d at byte %lld: %s (%s %lld); "
                           "the parameters after it are not read",
                           t->name, (int)r->f->pvt0.nall + 1, (long long)off,
                           why, name, v);
}

static int op2_pvt0_record(op2 *r, op2_table *t, const op2_rec *rec)
{
    gm_pvt0 *pv = &r->f->pvt0;
    unsigned char scratch[OP2_PVT0_MAX_WORDS * 8];
    op2_rd d;
    op2_rd_init(&d, r, rec);
    const int wb = r->wb;
    while (d.left > 0) {
        int64_t off;
        if (d.left < 3 * wb)
            return op2_pvt0_stop(r, t, rec->off, "the record ends inside an "
                                 "entry's name and type", "bytes left",
                                 (long long)d.left);
        const unsigned char *q = op2_rd_take(&d, 3 * (int64_t)wb, scratch,
                                             &off);
        if (!q)
            return r->e->status;
        gm_param p;
        memset(&p, 0, sizeof p);
        op2_name(r, q, 2 * wb, p.name, sizeof p.name);
        int64_t type = op2_int(r, q + 2 * wb);
        if (!op2_param_name_ok(p.name))
            return op2_pvt0_stop(r, t, off, "not a PARAM name", "type",
                                 (long long)type);
        int nval = type == GM_PARAM_INT || type == GM_PARAM_LOGICAL ||
                           type == GM_PARAM_REAL ? 1
                   : type == GM_PARAM_CHAR || type == GM_PARAM_COMPLEX ? 2
                   : 0;
        if (!nval)
            return op2_pvt0_stop(r, t, off, "type code not decoded", p.name,
                                 (long long)type);
        if (d.left < nval * wb)
            return op2_pvt0_stop(r, t, off, "the record ends inside the "
                                 "value", p.name, (long long)type);
        int64_t voff;
        q = op2_rd_take(&d, nval * (int64_t)wb, scratch, &voff);
        if (!q)
            return r->e->status;
        p.type = (int32_t)type;
        if (type == GM_PARAM_INT || type == GM_PARAM_LOGICAL) {
            p.i = op2_int(r, q);
        } else if (type == GM_PARAM_CHAR) {
            op2_name(r, q, 2 * wb, p.s, sizeof p.s);
        } else {
            for (int c = 0; c < nval; c++) {
                p.r[c] = op2_flt(r, q + c * wb);
                if (!isfinite(p.r[c]))
                    return op2_pvt0_stop(r, t, voff, "value not finite",
                                         p.name, (long long)type);
            }
        }
        if (strcmp(p.name, "GRDPNT") == 0) {
            if (type != GM_PARAM_INT)
                return op2_pvt0_stop(r, t, off, "GRDPNT is not an integer",
                                     "type", (long long)type);
            int32_t g = -1;
            if (op2_to_i32(r, p.i, voff, "PVT0 PARAM,GRDPNT", &g))
                return r->e->status;
            pv->has_grdpnt = 1;
            pv->grdpnt = g;
        } else if (strcmp(p.name, "WTMASS") == 0 && type == GM_PARAM_REAL) {
            pv->has_wtmass = 1;
            pv->wtmass = p.r[0];
        }
        if (pv->nparam < GM_PVT0_MAX)
            pv->param[pv->nparam++] = p;
        pv->nall++;
    }
    return GMSS_OK;
}

/* PVT0: the -2 record names the subtable ("PVT"), the records after it
 * hold the entries.  A second PVT0 table (none seen) is read like the
 * first: its GRDPNT, if any, replaces the first's. */
static int op2_h_pvt0(op2 *r, op2_table *t)
{
    op2_walk w = { t->body, -2 };
    op2_rec rec;
    int rc;
    gm_pvt0 *pv = &r->f->pvt0;
    if (!pv->present) {
        pv->present = 1;
        pv->complete = 1;
        pv->grdpnt = -1;
    }
    while ((rc = op2_walk_next(r, &w, &rec)) > 0) {
        t->nrec++;
        if (rec.k == -2 || rec.nbytes == 0 || !pv->complete)
            continue;
        if (rec.mismatch)
            return op2_fail(r, GMSS_E_FORMAT, rec.off, "PVT0 record %d: "
                            "word-count marker disagrees with the block "
                            "length", (int)rec.k);
        if ((rc = op2_pvt0_record(r, t, &rec)))
            return rc;
    }
    if (rc < 0)
        return rc;
    t->end = w.pos;
    char gp[32] = "no GRDPNT";
    if (pv->has_grdpnt)
        snprintf(gp, sizeof gp, "GRDPNT %d", (int)pv->grdpnt);
    snprintf(r->pvt0_what, sizeof r->pvt0_what, "run parameters: %d PARAM "
             "entries%s, %s", (int)pv->nall, pv->complete ? "" : " (part)",
             gp);
    t->what = r->pvt0_what;
    return GMSS_OK;
}

/* ---- 3f. DMAP matrices (OUTPUT2) ------------------------------------- */

/* Trailer words: 101 ncol nrow form type ...  A matrix has a NASTRAN form
 * and a precision type 1..4. */
static int op2_trailer_is_matrix(const int64_t *tr)
{
    int64_t form = tr[3], type = tr[4];
    static const int forms[] = { 1, 2, 3, 4, 5, 6, 8, 9, 10, 11, 13, 15 };
    int ok = 0;
    for (size_t i = 0; i < sizeof forms / sizeof forms[0]; i++)
        ok |= form == forms[i];
    return ok && type >= 1 && type <= 4 && tr[1] >= 0 && tr[2] > 0;
}

/* A table whose trailer reads like a matrix's (CSTM, CLAMA, OUGPSD1, TOL,
 * ...) but whose first record is not a column, or which has no columns:
 * skipped like any table gmss does not read.  A matrix whose columns
 * start well and go wrong later is an error (op2_h_matrix). */
static int op2_not_matrix(op2 *r, op2_table *t, const op2_rec *first)
{
    int rc = op2_skip_table(r, t);
    if (rc)
        return rc;
    if (!gm_file_add_table(r->f, t->name, t->off, t->end - t->off,
                           "skipped", r->e))
        return r->e->status;
    if (first)
        return op2_notice_once(r, "skipped table %s (not read by gmss; not a "
                               "matrix: record %d at byte %lld is not a "
                               "column)", t->name, (int)first->k,
                               (long long)first->off);
    return op2_notice_once(r, "skipped table %s (not read by gmss; not a "
                           "matrix: no column records for the %lld columns "
                           "of its trailer)", t->name,
                           (long long)t->trailer[1]);
}

static int op2_h_matrix(op2 *r, op2_table *t)
{
    int64_t ncol = t->trailer[1], nrow = t->trailer[2];
    int64_t form = t->trailer[3], type = t->trailer[4];
    int64_t vb = r->wb == 8 ? 8 : (type == 2 || type == 4 ? 8 : 4);
    op2_walk w;
    op2_rec rec;
    int rc;
    int complex_ = type >= 3;
    /* pass 1: structure, column count, nonzeros */
    int64_t nnz = 0, cols = 0;
    w.pos = t->body;
    w.expect = -2;
    while ((rc = op2_walk_next(r, &w, &rec)) > 0) {
        t->nrec++;
        if (rec.k == -2)
            continue;
        if (!rec.flag && cols == 0)
            return op2_not_matrix(r, t, &rec);
        if (!rec.flag)
            return op2_fail(r, GMSS_E_FORMAT, rec.off,
                            "matrix %s record %d is not a column", t->name,
                            (int)rec.k);
        cols++;
        op2_rd d;
        op2_rd_init(&d, r, &rec);
        for (int32_t s = 0; s < rec.npiece; s++) {
            int64_t q, len;
            if ((rc = op2_rd_next_piece(&d, &q, &len)))
                return rc;
            if (len < r->wb || (len - r->wb) % (vb * (complex_ ? 2 : 1)))
                return op2_fail(r, GMSS_E_FORMAT, q,
                                "matrix %s column %lld: string of %lld bytes",
                                t->name, (long long)cols, (long long)len);
            int64_t nv = (len - r->wb) / (vb * (complex_ ? 2 : 1));
            const unsigned char *rb = op2_bulk(r, q, r->wb);
            if (!rb)
                return r->e->status;
            int64_t row = op2_int(r, rb);
            /* rows row .. row + nv - 1 within 1..nrow, in arithmetic that
             * cannot overflow (row and nrow are 64-bit words of the file) */
            if (row < 1 || row > nrow || nv > nrow - row + 1)
                return op2_fail(r, GMSS_E_FORMAT, q,
                                "matrix %s column %lld: a string of %lld "
                                "values from row %lld, outside rows 1..%lld",
                                t->name, (long long)cols, (long long)nv,
                                (long long)row, (long long)nrow);
            nnz += nv;
        }
    }
    if (rc < 0)
        return rc;
    t->end = w.pos;
    if (cols == 0 && ncol > 0)
        return op2_not_matrix(r, t, NULL);
    if (cols != ncol)
        return op2_fail(r, GMSS_E_FORMAT, t->off,
                        "matrix %s: trailer says %lld columns, found %lld",
                        t->name, (long long)ncol, (long long)cols);
    char what[96];
    snprintf(what, sizeof what, "matrix %lldx%lld form %lld type %lld",
             (long long)nrow, (long long)ncol, (long long)form, (long long)type);
    if (!gm_file_add_table(r->f, t->name, t->off, t->end - t->off, what, r->e))
        return r->e->status;
    if (complex_)
        return op2_notice_once(r, "skipped complex matrix %s", t->name);
    if (!r->o.want_matrices)
        return GMSS_OK;
    if (nrow > INT32_MAX || ncol > INT32_MAX - 1)
        return op2_fail(r, GMSS_E_LIMIT, t->off, "matrix %s too large", t->name);
    gm_matrix *a = gm_file_add_matrix(r->f, r->e);
    if (!a)
        return r->e->status;
    snprintf(a->name, sizeof a->name, "%s", t->name);
    a->nrow = (int32_t)nrow;
    a->ncol = (int32_t)ncol;
    a->form = (int32_t)form;
    a->precision = (int32_t)vb;
    a->nnz = nnz;
    a->colptr = gm_calloc_array((size_t)ncol + 1, sizeof(int64_t));
    a->rowind = gm_calloc_array((size_t)nnz, sizeof(int32_t));
    a->val = gm_calloc_array((size_t)nnz, sizeof(double));
    if (!a->colptr || !a->rowind || !a->val)
        return gm_err_set(r->e, GMSS_E_NOMEM, "%s: out of memory", r->path);
    /* pass 2: values */
    int64_t at = 0, j = 0;
    w.pos = t->body;
    w.expect = -2;
    while ((rc = op2_walk_next(r, &w, &rec)) > 0) {
        if (rec.k == -2)
            continue;
        op2_rd d;
        op2_rd_init(&d, r, &rec);
        int64_t last = 0;
        for (int32_t s = 0; s < rec.npiece; s++) {
            int64_t q, len;
            if ((rc = op2_rd_next_piece(&d, &q, &len)))
                return rc;
            int64_t nv = (len - r->wb) / vb;
            const unsigned char *rb = op2_bulk(r, q, r->wb);
            if (!rb)
                return r->e->status;
            int64_t row = op2_int(r, rb);
            if (row <= last)
                return op2_fail(r, GMSS_E_FORMAT, q,
                                "matrix %s column %lld: strings out of row "
                                "order", t->name, (long long)(j + 1));
            for (int64_t i = 0; i < nv; i++) {
                const unsigned char *v = op2_bulk(r, q + r->wb + i * vb, vb);
                if (!v)
                    return r->e->status;
                double x = vb == 8 ? gm_get_f64(v, r->big)
                                   : (double)gm_get_f32(v, r->big);
                if (!isfinite(x))
                    return op2_fail(r, GMSS_E_NUMERIC, q + r->wb + i * vb,
                                    "matrix %s row %lld column %lld is %s",
                                    t->name, (long long)(row + i),
                                    (long long)(j + 1),
                                    isnan(x) ? "NaN" : "infinite");
                a->rowind[at] = (int32_t)(row - 1 + i);
                a->val[at++] = x;
            }
            last = row + nv - 1;
        }
        a->colptr[++j] = at;
    }
    return rc < 0 ? rc : GMSS_OK;
}

/* ---- 3g. dispatch ---------------------------------------------------- */

static int op2_is_one_of(const char *name, const char *const *list)
{
    for (; *list; list++)
        if (strcmp(name, *list) == 0)
            return 1;
    return 0;
}

static const char *const op2_ev_tables[] = {
    "OUGV1", "BOUGV1", "OUG1", "OPHIG", "BOPHIG", "OUGV2", "OUG2", "BOUGV2",
    NULL };
static const char *const op2_force_tables[] = { "OEF1X", "OEF1", NULL };
static const char *const op2_stress_tables[] = { "OES1X", "OES1X1", "OES1",
                                                 NULL };
/* strains: read for result sets only (want_results) */
static const char *const op2_strain_tables[] = { "OSTR1X", "OSTR1", NULL };

/* Open the table at pos: name record, -1, trailer. */
static int op2_open_table(op2 *r, int64_t pos, op2_table *t)
{
    int64_t n, next, d, len, v;
    int rc;
    memset(t, 0, sizeof *t);
    t->off = pos;
    snprintf(r->table, sizeof r->table, "(at byte %lld)", (long long)pos);
    if ((rc = op2_marker(r, pos, &n, &next)))
        return rc;
    if (n <= 0)
        return op2_fail(r, GMSS_E_FORMAT, pos,
                        "expected a table name record, found marker %lld",
                        (long long)n);
    if ((rc = op2_block(r, next, &d, &len, &next)))
        return rc;
    if (len < 8)
        return op2_fail(r, GMSS_E_FORMAT, d, "table name of %lld bytes",
                        (long long)len);
    const unsigned char *nb = op2_bulk(r, d, len < 16 ? len : 16);
    if (!nb)
        return r->e->status;
    op2_name(r, nb, len < 16 ? len : 16, t->name, sizeof t->name);
    snprintf(r->table, sizeof r->table, "%s", t->name);
    r->table_off = pos;
    if ((rc = op2_marker(r, next, &v, &next)))
        return rc;
    if (v > 0 && v <= 16) {
        /* MSC 2014 and later: version and name again ("20141   0   ...") */
        if ((rc = op2_block(r, next, &d, &len, &next)))
            return rc;
        if ((rc = op2_marker(r, next, &v, &next)))
            return rc;
    }
    if (v != -1)
        return op2_fail(r, GMSS_E_FORMAT, next,
                        "marker %lld after the table name, expected -1",
                        (long long)v);
    op2_rec tr;
    if ((rc = op2_record(r, next, &tr, &t->body)))
        return rc;
    if (tr.nbytes < 7 * r->wb || tr.npiece != 1)
        return op2_fail(r, GMSS_E_FORMAT, next, "trailer record of %lld bytes",
                        (long long)tr.nbytes);
    int64_t h;
    if ((rc = op2_rec_flat(r, &tr, &h)))
        return rc;
    const unsigned char *tb = op2_bulk(r, h, 7 * (int64_t)r->wb);
    if (!tb)
        return r->e->status;
    for (int i = 0; i < 7; i++)
        t->trailer[i] = op2_int(r, tb + i * r->wb);
    return GMSS_OK;
}

static int op2_table_dispatch(op2 *r, op2_table *t)
{
    const char *nm = t->name;
    const char *what = "skipped";
    int rc;
    int32_t before = r->f->ntable;
    if (strcmp(nm, "LAMA") == 0) {
        what = "real eigenvalues";
        rc = op2_h_lama(r, t);
    } else if (op2_is_one_of(nm, op2_ev_tables)) {
        what = "eigenvectors";
        rc = op2_h_eigvec(r, t);
    } else if (op2_is_one_of(nm, op2_force_tables)) {
        what = "element forces";
        rc = op2_h_elem(r, t, GM_RES_FORCE);
    } else if (op2_is_one_of(nm, op2_stress_tables)) {
        what = "element stresses";
        rc = op2_h_elem(r, t, GM_RES_STRESS);
    } else if (r->o.want_results && op2_is_one_of(nm, op2_strain_tables)) {
        what = "element strains";
        rc = op2_h_elem(r, t, GM_RES_STRAIN);
    } else if (r->o.want_results && strcmp(nm, "OQG1") == 0) {
        what = "SPC forces";
        rc = op2_h_spcf(r, t);
    } else if (strcmp(nm, "OGPWG") == 0) {
        what = "grid point weight generator";
        rc = op2_h_ogpwg(r, t);
    } else if (strcmp(nm, "PVT0") == 0) {
        what = "run parameters (PARAM entries)";
        rc = op2_h_pvt0(r, t);
    } else if (strcmp(nm, "GEOM1") == 0 || strcmp(nm, "GEOM1S") == 0) {
        what = "grid geometry";
        rc = op2_h_geom1(r, t);
    } else if (strcmp(nm, "BGPDT") == 0 || strcmp(nm, "BGPDTS") == 0) {
        what = "basic grid point definitions";
        rc = op2_h_bgpdt(r, t);
    } else if (op2_trailer_is_matrix(t->trailer)) {
        return op2_h_matrix(r, t); /* adds its own inventory line */
    } else {
        rc = op2_skip_table(r, t);
        if (!rc)
            rc = op2_notice_once(r, "skipped table %s (not read by gmss)", nm);
    }
    if (rc)
        return rc;
    if (t->what)
        what = t->what;
    /* the table's own line goes before the per-element-type lines */
    gm_table_info *ti = gm_file_add_table(r->f, nm, t->off, t->end - t->off,
                                          what, r->e);
    if (!ti)
        return r->e->status;
    if (before < r->f->ntable - 1) {
        gm_table_info me = *ti;
        memmove(&r->f->table[before + 1], &r->f->table[before],
                (size_t)(r->f->ntable - 1 - before) * sizeof me);
        r->f->table[before] = me;
    }
    return GMSS_OK;
}

/* ---- header ---------------------------------------------------------- */

static int op2_detect(const unsigned char *p, int64_t n, int *big, int *wb)
{
    if (n < 4)
        return 0;
    for (int b = 0; b < 2; b++) {
        int32_t len = gm_get_i32(p, b);
        if (len == 4 || len == 8) {
            *big = b;
            *wb = len;
            return 1;
        }
    }
    return 0;
}

int gm_op2_sniff(const unsigned char *p, int64_t n)
{
    int big, wb;
    if (!p || !op2_detect(p, n, &big, &wb) || n < 8 + wb)
        return 0;
    int64_t v = wb == 4 ? gm_get_i32(p + 4, big) : gm_get_i64(p + 4, big);
    if (v != 2 && v != 3)
        return 0;
    return gm_get_i32(p + 4 + wb, big) == wb;
}

/* File header (PARAM,POST,-1): 3 [date] 7 [tape id] 2 [label] -1 0;
 * MSC 2014 and later add 6 [version] before the -1. */
static int op2_header(op2 *r, int64_t *pos)
{
    int64_t v, next, d, len;
    int rc;
    snprintf(r->f->variant, sizeof r->f->variant, "MSC");
    if ((rc = op2_marker(r, 0, &v, &next)))
        return rc;
    if (v == 2) { /* no header: a table starts at byte 0 */
        *pos = 0;
        return GMSS_OK;
    }
    if (v != 3)
        return op2_fail(r, GMSS_E_FORMAT, 0,
                        "first marker %lld, expected 3 (header) or 2 (table)",
                        (long long)v);
    if ((rc = op2_block(r, next, &d, &len, &next)))  /* date */
        return rc;
    if ((rc = op2_marker(r, next, &v, &next)))
        return rc;
    if ((rc = op2_block(r, next, &d, &len, &next)))  /* tape id */
        return rc;
    const unsigned char *hb = len >= 8 ? op2_bulk(r, d, 8) : NULL;
    if (len >= 8 && !hb)
        return r->e->status;
    if (len < 8 || (memcmp(hb, "NASTRAN ", 8) != 0
                    && memcmp(hb, "NAST    ", 8) != 0))
        rc = op2_notice_once(r, "OP2 header: unusual tape id record");
    if (rc)
        return rc;
    if ((rc = op2_marker(r, next, &v, &next)))
        return rc;
    if ((rc = op2_block(r, next, &d, &len, &next)))  /* label */
        return rc;
    char label[20];
    if (!(hb = op2_bulk(r, d, len < 16 ? len : 16)))
        return r->e->status;
    op2_name(r, hb, len < 16 ? len : 16, label, sizeof label);
    if (strncmp(label, "NX", 2) == 0)
        snprintf(r->f->variant, sizeof r->f->variant, "NX");
    if ((rc = op2_marker(r, next, &v, &next)))
        return rc;
    if (v > 0 && v <= 16) {
        /* MSC 2014 and later: a version record ("20141   0   ...") */
        if ((rc = op2_block(r, next, &d, &len, &next)))
            return rc;
        const unsigned char *q = len >= 5 ? op2_bulk(r, d, 5) : NULL;
        if (len >= 5 && !q)
            return r->e->status;
        if (len >= 5 && isdigit(q[0]) && isdigit(q[1]) && isdigit(q[2])
            && isdigit(q[3]) && isdigit(q[4]))
        {
            char v[sizeof r->f->variant + 16];
            snprintf(v, sizeof v, "%s %.4s.%c", r->f->variant,
                     (const char *)q, q[4]);
            size_t vl = strlen(v);
            if (vl >= sizeof r->f->variant) /* never with "MSC", "NX" */
                vl = sizeof r->f->variant - 1;
            memcpy(r->f->variant, v, vl);
            r->f->variant[vl] = '\0';
        }
        if ((rc = op2_marker(r, next, &v, &next)))
            return rc;
    }
    if (v != -1)
        return op2_fail(r, GMSS_E_FORMAT, next - 8 - r->wb,
                        "header ends with marker %lld, expected -1",
                        (long long)v);
    if ((rc = op2_marker(r, next, &v, &next)))
        return rc;
    *pos = next;
    return GMSS_OK;
}

/* ---- 4. finishing ---------------------------------------------------- */

static op2_lama *op2_lama_for(op2 *r, const gm_modeset *m)
{
    for (int32_t i = 0; i < r->nlama; i++)
        if (r->lama[i].subcase != 0 && r->lama[i].subcase == m->subcase)
            return &r->lama[i];
    for (int32_t i = 0; i < r->nlama; i++)
        if (r->lama[i].subcase == 0 && m->title[0]
            && strcmp(r->lama[i].title, m->title) == 0)
            return &r->lama[i];
    return r->nlama == 1 ? &r->lama[0] : NULL;
}

static int op2_finish(op2 *r)
{
    gm_file *f = r->f;
    /* mode sets for element results without eigenvectors */
    for (int32_t i = 0; i < r->npend; i++) {
        op2_pend *pd = &r->pend[i];
        gm_modeset *m = op2_set(r, pd->subcase, 1);
        if (!m)
            return r->e->status;
        if (m->nmode == 0) {
            m->mode = gm_calloc_array((size_t)pd->res.nmode, sizeof(gm_mode));
            if (!m->mode)
                return gm_err_set(r->e, GMSS_E_NOMEM, "out of memory");
            m->nmode = pd->res.nmode;
            for (int32_t k = 0; k < m->nmode; k++) {
                gm_mode *md = &m->mode[k];
                md->id = pd->mode_id[k];
                md->order = k + 1;
                md->eigenvalue = pd->eig[k];
                md->radians = sqrt(fabs(pd->eig[k]));
                md->cycles = md->radians / OP2_TWO_PI;
                md->genmass = md->genstiff = NAN;
            }
        }
    }
    /* only eigenvalues in the file: one mode set per LAMA */
    /* A LAMA without a subcase id (NASTRAN writes 0 there) is not given
     * the selected subcase's number: that answered --subcase 99 with
     * subcase 1's eigenvalues.  It is the subcase of the modal tables the
     * selection left out when they name one subcase; none left out (a file
     * of eigenvalues only): subcase 1; several: it cannot be placed, and
     * no set is made of it (the read then says the subcase is not there). */
    if (f->nset == 0)
        for (int32_t i = 0; i < r->nlama; i++) {
            int64_t sc = r->lama[i].subcase;
            if (sc == 0 && r->nskipped_sub > 1)
                continue;
            if (sc == 0)
                sc = r->nskipped_sub == 1 ? r->skipped_sub : 1;
            if (!op2_wanted_subcase(r, sc) || gm_file_find_set(f, (int32_t)sc))
                continue;
            gm_modeset *m = op2_set(r, sc, 1);
            if (!m)
                return r->e->status;
            m->mode = gm_calloc_array((size_t)r->lama[i].nmode, sizeof(gm_mode));
            if (!m->mode)
                return gm_err_set(r->e, GMSS_E_NOMEM, "out of memory");
            memcpy(m->mode, r->lama[i].mode,
                   (size_t)r->lama[i].nmode * sizeof(gm_mode));
            m->nmode = r->lama[i].nmode;
            snprintf(m->title, sizeof m->title, "%s", r->lama[i].title);
            snprintf(m->source_table, sizeof m->source_table, "LAMA");
        }
    /* LAMA eigenvalue data over the record-header values */
    for (int32_t s = 0; s < f->nset; s++) {
        gm_modeset *m = &f->set[s];
        op2_lama *l = op2_lama_for(r, m);
        int cplx = 0;
        for (int32_t i = 0; i < r->ncplx; i++)
            cplx |= r->cplx_sub[i] == m->subcase;
        if (!l || cplx)
            continue;
        if (!m->title[0])
            snprintf(m->title, sizeof m->title, "%s", l->title);
        for (int32_t k = 0; k < m->nmode; k++) {
            const gm_mode *lm = op2_lama_mode(l, m->mode[k].id);
            if (!lm)
                continue;
            /* the record header printed the same eigenvalue */
            if (!op2_close(lm->eigenvalue, m->mode[k].eigenvalue))
                return gm_err_set(r->e, GMSS_E_FORMAT, "%s: table LAMA: "
                                  "record %d: subcase %d mode %d: eigenvalue "
                                  "%.9g, but the %s record header of that "
                                  "mode says %.9g", r->path, (int)l->k,
                                  (int)m->subcase, (int)m->mode[k].id,
                                  lm->eigenvalue, m->source_table[0]
                                      ? m->source_table : "element",
                                  m->mode[k].eigenvalue);
            m->mode[k] = *lm;
        }
    }
    /* element results in their mode set's mode order */
    for (int32_t i = 0; i < r->npend; i++) {
        op2_pend *pd = &r->pend[i];
        gm_modeset *m = gm_file_find_set(f, (int32_t)pd->subcase);
        gm_elemres *dst = gm_modeset_add_elemres(m, r->e);
        if (!dst)
            return r->e->status;
        *dst = pd->res;
        memset(&pd->res, 0, sizeof pd->res);
        int same = dst->nmode == m->nmode;
        for (int32_t k = 0; same && k < m->nmode; k++)
            same = pd->mode_id[k] == m->mode[k].id;
        if (same)
            continue;
        /* the same modes in another order: put into the set's order; a
         * mode missing or extra is an error (never a NaN filled in) */
        op2_kix *x = gm_calloc_array((size_t)m->nmode + 1, sizeof *x);
        int32_t *at = gm_calloc_array((size_t)m->nmode + 1, sizeof *at);
        if (!x || !at) {
            free(x);
            free(at);
            return gm_err_set(r->e, GMSS_E_NOMEM, "out of memory");
        }
        for (int32_t k = 0; k < m->nmode; k++) {
            x[k].key = m->mode[k].id;
            x[k].ix = k;
            at[k] = -1;
        }
        qsort(x, (size_t)m->nmode, sizeof *x, op2_kix_cmp);
        int rc = GMSS_OK;
        for (int32_t j = 0; !rc && j < dst->nmode; j++) {
            int32_t lo = 0, hi = m->nmode - 1, hit = -1;
            while (lo <= hi) {
                int32_t mid = lo + (hi - lo) / 2;
                if (x[mid].key == pd->mode_id[j]) {
                    hit = (int32_t)x[mid].ix;
                    break;
                }
                if (x[mid].key < pd->mode_id[j])
                    lo = mid + 1;
                else
                    hi = mid - 1;
            }
            if (hit < 0)
                rc = gm_err_set(r->e, GMSS_E_FORMAT, "%s: table %s: record "
                                "%d: subcase %lld element type %s: mode %d "
                                "is not among the %d modes of the subcase's "
                                "%s (modes %d .. %d)", r->path, dst->table,
                                (int)pd->hk[j], (long long)pd->subcase,
                                dst->etype, (int)pd->mode_id[j],
                                (int)m->nmode, m->source_table,
                                (int)x[0].key,
                                (int)x[m->nmode ? m->nmode - 1 : 0].key);
            else
                at[hit] = j;
        }
        for (int32_t k = 0; !rc && k < m->nmode; k++)
            if (at[k] < 0)
                rc = gm_err_set(r->e, GMSS_E_FORMAT, "%s: table %s: subcase "
                                "%lld element type %s: no results for mode "
                                "%d of the subcase's %s (%d modes there, %d "
                                "here)", r->path, dst->table,
                                (long long)pd->subcase, dst->etype,
                                (int)m->mode[k].id, m->source_table,
                                (int)m->nmode, (int)dst->nmode);
        gm_elemidx *ix = dst->ext_free == gm_elemidx_free ? dst->ext : NULL;
        if (ix && !rc) { /* the index: mode k of the set is record at[k] */
            for (int32_t k = 0; k < m->nmode; k++)
                ix->order[k] = at[k];
            ix->nmode = m->nmode;
            free(x);
            free(at);
            dst->nmode = m->nmode;
            continue;
        }
        size_t per = (size_t)dst->nitem * (size_t)dst->ncomp;
        size_t vsz = dst->value32 ? sizeof(float) : sizeof(double);
        unsigned char *src = dst->value32 ? (unsigned char *)dst->value32
                                          : (unsigned char *)dst->value;
        unsigned char *v = rc ? NULL
                              : gm_calloc_array((size_t)m->nmode * per, vsz);
        if (!rc && !v)
            rc = gm_err_set(r->e, GMSS_E_NOMEM, "out of memory");
        for (int32_t k = 0; !rc && k < m->nmode; k++)
            memcpy(v + (size_t)k * per * vsz, src + (size_t)at[k] * per * vsz,
                   per * vsz);
        free(x);
        free(at);
        if (rc)
            return rc;
        free(src);
        if (dst->value32)
            dst->value32 = (float *)(void *)v;
        else
            dst->value = (double *)(void *)v;
        dst->nmode = m->nmode;
    }
    /* output coordinate systems from the grids */
    for (int32_t s = 0; f->results && s < f->results->nset; s++)
        for (int32_t g = 0; g < f->results->set[s].ngridres; g++) {
            gm_gridres *gr = &f->results->set[s].gridres[g];
            for (int32_t i = 0, j = 0; i < gr->npoint && j < f->ngrid;) {
                /* NASTRAN's grids ascend too; else a lookup per point */
                if (f->grid[j].id == gr->point[i].id)
                    gr->point[i++].cd = f->grid[j].cd;
                else if (f->grid[j].id < gr->point[i].id)
                    j++;
                else
                    i++;
            }
        }
    if (f->ngrid > 0) {
        for (int32_t s = 0; s < f->nset; s++) {
            gm_modeset *m = &f->set[s];
            for (int32_t g = 0; g < f->ngrid; g++) {
                int32_t at = gm_modeset_point_index(m, f->grid[g].id);
                if (at >= 0)
                    m->point[at].cd = f->grid[g].cd;
            }
        }
    }
    if (f->nset == 0 && f->nmatrix == 0 && !(f->results && f->results->nset)
        && r->o.inventory)
        return op2_notice_once(r, "no modes, matrices or static result sets "
                               "in the file (no LAMA, eigenvector, modal "
                               "element or DMAP matrix table%s)",
                               r->o.subcase ? " for the selected subcase"
                                            : "");
    if (f->nset == 0 && f->nmatrix == 0 && !(f->results && f->results->nset))
        return gm_err_set(r->e, GMSS_E_NOTFOUND,
                          "%s: no modes in the file (no LAMA, eigenvector or "
                          "modal element table%s)", r->path,
                          r->o.subcase ? " for the selected subcase" : "");
    return GMSS_OK;
}

static void op2_cleanup(op2 *r)
{
    free(r->cplx_sub);
    for (int32_t i = 0; i < r->nlama; i++) {
        free(r->lama[i].mode);
        free(r->lama[i].byid);
    }
    free(r->lama);
    for (int32_t i = 0; i < r->npend; i++) {
        free(r->pend[i].mode_id);
        free(r->pend[i].eig);
        free(r->pend[i].hk);
        gm_elemres_free(&r->pend[i].res);
    }
    free(r->pend);
    op2_win_free(r);
}

static int op2_read_file(const char *path, const gm_read_opts *opts,
                         gm_file *out, gm_err *e, int nopredict,
                         int64_t *npredicted)
{
    gm_file_init(out);
    if (!path)
        return gm_err_set(e, GMSS_E_ARG, "gm_op2_read: path is NULL");
    op2 r;
    memset(&r, 0, sizeof r);
    r.path = path;
    r.f = out;
    r.e = e;
    r.nopredict = nopredict;
    if (opts)
        r.o = *opts;
    else
        gm_read_opts_default(&r.o);
    snprintf(r.table, sizeof r.table, "(header)");
    snprintf(out->path, sizeof out->path, "%s", path);
    snprintf(out->format, sizeof out->format, "op2");

    /* read with pread through windows, never mapped: a 60 GB file under
     * ulimit -v 16G reads (issue 21) */
    gm_map map;
    int rc = gm_map_open_pread(&map, path, e);
    if (rc)
        return rc;
    r.map = &map;
    r.size = map.size;
    if (r.size == 0) {
        gm_map_close(&map);
        return gm_err_set(e, GMSS_E_FORMAT, "%s: empty file (0 bytes), not "
                          "an OP2", path);
    }
    unsigned char first[4];
    if ((rc = gm_map_pread(&map, 0, r.size < 4 ? r.size : 4, first, e))) {
        gm_map_close(&map);
        return rc;
    }
    if (!op2_detect(first, r.size, &r.big, &r.wb)) {
        gm_map_close(&map);
        return gm_err_set(e, GMSS_E_FORMAT, "%s: byte 0: not an OP2 file "
                          "(first record length is not 4 or 8 in either "
                          "byte order)", path);
    }
    rc = op2_win_init(&r, OP2_WIN_FRAMING, OP2_WIN_SMALL);
    r.adaptive = OP2_WIN_FRAMING;
    if (rc) {
        gm_map_close(&map);
        return rc;
    }
    out->big_endian = r.big;
    out->word_bytes = r.wb;
    int64_t pos = 0;
    rc = op2_header(&r, &pos);
    while (!rc && pos < r.size) {
        int64_t v, next;
        if (op2_peek_marker(&r, pos, &v) && v == 0) { /* end-of-file mark */
            rc = op2_marker(&r, pos, &v, &next);
            pos = next;
            continue;
        }
        op2_table t;
        rc = op2_open_table(&r, pos, &t);
        if (!rc)
            rc = op2_table_dispatch(&r, &t);
        pos = t.end;
    }
    snprintf(r.table, sizeof r.table, "(end)");
    if (!rc)
        rc = op2_finish(&r);
    op2_cleanup(&r);
    gm_map_close(&map);
    *npredicted = r.npredicted;
    return rc;
}

int gm_op2_read(const char *path, const gm_read_opts *opts, gm_file *out,
                gm_err *e)
{
    gm_err no_err; /* e may be NULL: the reader still needs somewhere */
    if (!e) {
        gm_err_clear(&no_err);
        e = &no_err;
    }
    /* GMSS_OP2_PREDICT=0: every piece of every record walked in turn */
    const char *pv = getenv("GMSS_OP2_PREDICT");
    int nopredict = pv && strcmp(pv, "0") == 0;
    int64_t npredicted = 0;
    int rc = op2_read_file(path, opts, out, e, nopredict, &npredicted);
    if (rc && npredicted) {
        /* something failed after op2_record skipped pieces: read it all
         * again piece by piece, which is what the file really says */
        gm_file_free(out);
        gm_err_clear(e);
        rc = op2_read_file(path, opts, out, e, 1, &npredicted);
    }
    return rc;
}
