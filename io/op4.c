/* op4.c — see op4.h.
 *
 * One matrix = a header record, then one record per written column
 * (ICOL, IROW, NWORDS, data), then a closing record with ICOL = ncol + 1.
 *   dense:      IROW > 0 is the first row; the data are consecutive values;
 *   sparse:     IROW = 0; the data are strings, each a string header and L
 *               words of values starting at row IROW:
 *                 non-bigmat: one word  IS = IROW + (L + 1) * 65536
 *                 bigmat:     two words L + 1, IROW   (header nrow < 0)
 * In binary files a "word" is 4 or 8 bytes (i32 / i64 files) and a double
 * precision value takes 8 / word bytes words; in text files NWORDS of a
 * dense column counts the numbers written, and the sparse word counts count
 * a double as two words (as NASTRAN and pyYeti do).
 *
 * Values are appended to growable arrays as they are decoded, so nothing is
 * allocated from a count read from the file until that count has been
 * checked against the record and the matrix; only the CSC column pointer
 * array is sized from the header's column count (bounded by GM_OP4_MAX_DIM).
 */
#define _DEFAULT_SOURCE /* madvise MADV_HUGEPAGE (gm_hint_hugepages) */
#include "op4.h"

#include <ctype.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/mman.h>
#include <sys/stat.h>

#include "bytes.h"
#include "csv.h"

/* ---- matrix being assembled -------------------------------------------- */

typedef struct mat_build {
    char name[GM_NAME_MAX];
    int64_t nrow, ncol;   /* nrow as |header nrow| */
    int32_t form, type;
    int bigmat;           /* header nrow < 0 */
    int keep;             /* store values (want_matrices) */
    int ncomp;            /* numbers per value: 1 real, 2 complex */
    const gm_log *log;
    int32_t last_col;     /* 0-based column of the last value, -1 none */
    int32_t last_row;     /* 0-based row of the last value in last_col */
    int64_t n, cap;
    int32_t *row;         /* [cap] rows of the entries, CSC order */
    double *val;          /* [cap] */
    int32_t *ccol;        /* [ccap] the columns that have entries, ascending */
    int64_t *cstart;      /* [ccap] index of each one's first entry */
    int64_t nc, ccap;
    int sparse_seen, dense_seen;
    int64_t ncolval;      /* columns that received at least one value */
    double *dense;        /* gm_op4_read_dense: nrow x ncol column-major,
                             the values decoded straight into place (no
                             CSC); NULL for the CSC reader */
} mat_build;

/* Columns a matrix may have beyond those the file gives values for: the
 * CSC column pointers (8 bytes a column) of an otherwise empty column cost
 * the file nothing, so this bounds what a short file can make the reader
 * allocate (8 MB) while leaving room for genuinely empty columns. */
#define GM_OP4_MAX_NULL_COLS (1 << 20)

/* Do n values from 0-based row r0 fit a matrix of nrow rows?  Every
 * operand may come from the file (an 8-byte word holds any int64), so no
 * sum is formed that could overflow. */
static int rows_fit(int64_t r0, int64_t n, int64_t nrow)
{
    return r0 >= 0 && n >= 0 && r0 <= nrow && n <= nrow - r0;
}

static void build_free(mat_build *b)
{
    free(b->row);
    free(b->val);
    free(b->ccol);
    free(b->cstart);
    free(b->dense);
    b->dense = NULL;
    b->row = b->ccol = NULL;
    b->val = NULL;
    b->cstart = NULL;
    b->n = b->cap = b->nc = b->ccap = 0;
}

/* A kept value opens column col (0-based, after every column so far): its
 * first entry is entry n.  One pair per non-empty column, not a column
 * index per entry: the CSC column pointers are built from these. */
static int build_open_col(mat_build *b, int64_t col, const char *path,
                          gm_err *e)
{
    if (b->nc == b->ccap) {
        int64_t nc = b->ccap ? 2 * b->ccap : 64;
        int32_t *c = realloc(b->ccol, (size_t)nc * sizeof *c);
        if (c)
            b->ccol = c;
        int64_t *t = realloc(b->cstart, (size_t)nc * sizeof *t);
        if (t)
            b->cstart = t;
        if (!c || !t)
            return gm_err_set(e, GMSS_E_NOMEM, "%s: out of memory reading "
                              "matrix %s", path, b->name);
        b->ccap = nc;
    }
    b->ccol[b->nc] = (int32_t)col;
    b->cstart[b->nc] = b->n;
    b->nc++;
    return GMSS_OK;
}

static int build_reserve(mat_build *b, int64_t add, const char *path,
                         gm_err *e);

void gm_hint_hugepages(void *p, size_t bytes)
{
#ifdef MADV_HUGEPAGE
    const uintptr_t huge = (uintptr_t)1 << 21;
    if (!p || bytes < GM_HUGEPAGE_MIN_BYTES)
        return;
    uintptr_t a = ((uintptr_t)p + huge - 1) & ~(huge - 1),
              b = ((uintptr_t)p + bytes) & ~(huge - 1);
    if (b > a)
        (void)madvise((void *)a, b - a, MADV_HUGEPAGE); /* a hint only */
#else
    (void)p;
    (void)bytes;
#endif
}

/* Append value v at 0-based (row, col); where says where it came from. */
static int build_push(mat_build *b, int64_t row, int64_t col, double v,
                      const char *path, const char *where, gm_err *e)
{
    if (b->ncomp == 2)
        return GMSS_OK; /* complex matrices are walked, not kept */
    if (row < 0 || row >= b->nrow || col < 0 || col >= b->ncol)
        return gm_err_set(e, GMSS_E_FORMAT,
                          "%s: %s: matrix %s: entry (row %lld, column %lld) "
                          "outside its %lld x %lld", path, where, b->name,
                          (long long)row + 1, (long long)col + 1,
                          (long long)b->nrow, (long long)b->ncol);
    if (!isfinite(v))
        return gm_err_set(e, GMSS_E_FORMAT,
                          "%s: %s: matrix %s row %lld column %lld: value is "
                          "%s", path, where, b->name, (long long)row + 1,
                          (long long)col + 1, isnan(v) ? "NaN" : "infinite");
    if (col < b->last_col || (col == b->last_col && row <= b->last_row))
        return gm_err_set(e, GMSS_E_FORMAT,
                          "%s: %s: matrix %s: entry (row %lld, column %lld) "
                          "comes after (row %d, column %d): out of order or "
                          "repeated", path, where, b->name,
                          (long long)row + 1, (long long)col + 1,
                          b->last_row + 1, b->last_col + 1);
    const int newcol = col != b->last_col;
    if (newcol)
        b->ncolval++;
    b->last_col = (int32_t)col;
    b->last_row = (int32_t)row;
    if (!b->keep)
        return GMSS_OK;
    int st = build_reserve(b, 1, path, e);
    if (!st && newcol)
        st = build_open_col(b, col, path, e);
    if (st)
        return st;
    b->row[b->n] = (int32_t)row;
    b->val[b->n] = v;
    b->n++;
    return GMSS_OK;
}

/* Move the assembled matrix into out (CSC) and its inventory line. */
static int build_finish(mat_build *b, gm_file *out, int precision,
                        int64_t offset, int64_t size, const char *path,
                        gm_err *e)
{
    char what[96];
    static const char *tname[] = { "?", "RS", "RD", "CS", "CD" };
    snprintf(what, sizeof what, "OP4 matrix %lld x %lld form %d %s %s%s",
             (long long)b->nrow, (long long)b->ncol, b->form,
             tname[b->type >= 1 && b->type <= 4 ? b->type : 0],
             b->sparse_seen ? (b->bigmat ? "sparse (bigmat)" : "sparse")
                            : "dense",
             b->ncomp == 2 ? ", complex: skipped" : "");
    if (!gm_file_add_table(out, b->name, offset, size, what, e))
        return e->status;
    if (b->ncomp == 2) {
        if (gm_file_notice(out, b->log,
                           "%s: byte offset %lld: OP4 matrix %s is complex "
                           "(type %d): skipped, gmss reads real matrices "
                           "only", path, (long long)offset, b->name,
                           b->type) != GMSS_OK)
            return gm_err_set(e, GMSS_E_NOMEM, "out of memory");
        return GMSS_OK;
    }
    if (!b->keep)
        return GMSS_OK;
    if (b->ncol > b->ncolval + GM_OP4_MAX_NULL_COLS)
        return gm_err_set(e, GMSS_E_LIMIT,
                          "%s: byte offset %lld: matrix %s: %lld columns but "
                          "values in only %lld: more than %d empty columns",
                          path, (long long)offset, b->name, (long long)b->ncol,
                          (long long)b->ncolval, GM_OP4_MAX_NULL_COLS);
    gm_matrix *a = gm_file_add_matrix(out, e);
    if (!a)
        return e->status;
    snprintf(a->name, sizeof a->name, "%s", b->name);
    a->nrow = (int32_t)b->nrow;
    a->ncol = (int32_t)b->ncol;
    a->form = b->form;
    a->precision = precision;
    a->nnz = b->n;
    a->colptr = gm_calloc_array((size_t)b->ncol + 1, sizeof *a->colptr);
    if (b->n) { /* the build's row and value arrays become the matrix's
                   (entries arrive in CSC order): no copy */
        int32_t *r = realloc(b->row, (size_t)b->n * sizeof *r);
        double *x = realloc(b->val, (size_t)b->n * sizeof *x);
        if (r)
            b->row = r;
        if (x)
            b->val = x;
        a->rowind = b->row;
        a->val = b->val;
        b->row = NULL;
        b->val = NULL;
    } else {
        a->rowind = gm_calloc_array(1, sizeof *a->rowind);
        a->val = gm_calloc_array(1, sizeof *a->val);
    }
    if (!a->colptr || !a->rowind || !a->val)
        return gm_err_set(e, GMSS_E_NOMEM, "%s: out of memory for matrix %s",
                          path, b->name);
    for (int64_t t = 0; t < b->nc; t++)
        a->colptr[b->ccol[t] + 1] =
            (t + 1 < b->nc ? b->cstart[t + 1] : b->n) - b->cstart[t];
    for (int64_t j = 0; j < b->ncol; j++)
        a->colptr[j + 1] += a->colptr[j];
    return GMSS_OK;
}

/* Check header fields shared by text and binary; fills b. */
static int header_check(mat_build *b, int64_t ncol, int64_t nrow,
                        int64_t form, int64_t type, const char *path,
                        const char *where, gm_err *e)
{
    if (type < 1 || type > 4)
        return gm_err_set(e, GMSS_E_FORMAT,
                          "%s: %s: matrix %s: type %lld is not 1..4", path,
                          where, b->name, (long long)type);
    if (ncol < 0 || nrow == INT64_MIN)
        return gm_err_set(e, GMSS_E_FORMAT,
                          "%s: %s: matrix %s: %lld columns, %lld rows", path,
                          where, b->name, (long long)ncol, (long long)nrow);
    int64_t arow = nrow < 0 ? -nrow : nrow; /* INT64_MIN refused above */
    if (arow > GM_OP4_MAX_DIM || ncol > GM_OP4_MAX_DIM)
        return gm_err_set(e, GMSS_E_LIMIT,
                          "%s: %s: matrix %s claims %lld x %lld, above the "
                          "limit %d per dimension", path, where, b->name,
                          (long long)arow, (long long)ncol, GM_OP4_MAX_DIM);
    if (form < 0 || form > 99)
        return gm_err_set(e, GMSS_E_FORMAT, "%s: %s: matrix %s: form %lld",
                          path, where, b->name, (long long)form);
    b->ncol = ncol;
    b->nrow = arow;
    b->bigmat = nrow < 0;
    b->form = (int32_t)form;
    b->type = (int32_t)type;
    b->ncomp = type >= 3 ? 2 : 1;
    b->last_col = -1;
    b->last_row = -1;
    return GMSS_OK;
}

static void trim_name(char *dst, const unsigned char *s, size_t n)
{
    size_t k = 0;
    for (size_t i = 0; i < n && k + 1 < GM_NAME_MAX; i++)
        if (s[i] != ' ' && s[i] != '\0')
            dst[k++] = isprint(s[i]) ? (char)s[i] : '?';
    dst[k] = '\0';
}

/* ---- binary ------------------------------------------------------------- */

typedef struct binfile {
    const unsigned char *p;
    int64_t size;
    int big;
    int w;              /* word bytes, 4 or 8 */
    const char *path;
    const gm_map *map;  /* for gm_map_pread of long value runs */
    gm_op4_dense **dm;  /* gm_op4_read_dense: the dense matrices (else
                           NULL) */
    int32_t *ndm;
} binfile;

/* Value runs of at least this many bytes that need no byte swap are
 * copied with pread(2) straight into the matrix's value array instead of
 * through the mapping: the mapping's page faults were most of the cost of
 * a 1e5 x 306 OTM (as for OP2 eigenvectors, doc/formats-op2.md); a
 * shorter run (a few hundred values) is not worth the system call. */
#define OP4_PREAD_MIN_BYTES 16384

static int64_t bin_int(const binfile *f, int64_t off)
{
    return f->w == 4 ? (int64_t)gm_get_i32(f->p + off, f->big)
                     : gm_get_i64(f->p + off, f->big);
}

/* Read one Fortran record at *off: body offset and length; checks both
 * length markers against the file. */
static int bin_record(const binfile *f, int64_t off, int64_t *body,
                      int64_t *len, const char *what, gm_err *e)
{
    if (f->size - off < 4)
        return gm_err_set(e, GMSS_E_FORMAT,
                          "%s: byte offset %lld: truncated: %s record "
                          "expected, %lld bytes left", f->path,
                          (long long)off, what, (long long)(f->size - off));
    int64_t n = gm_get_u32(f->p + off, f->big);
    if (n > f->size - off - 8)
        return gm_err_set(e, GMSS_E_FORMAT,
                          "%s: byte offset %lld: %s record claims %lld bytes "
                          "but only %lld remain (truncated file or bad "
                          "length)", f->path, (long long)off, what,
                          (long long)n, (long long)(f->size - off - 8));
    int64_t m = gm_get_u32(f->p + off + 4 + n, f->big);
    if (m != n)
        return gm_err_set(e, GMSS_E_FORMAT,
                          "%s: byte offset %lld: %s record length markers "
                          "disagree (%lld at the start, %lld at the end)",
                          f->path, (long long)off, what, (long long)n,
                          (long long)m);
    *body = off + 4;
    *len = n;
    return GMSS_OK;
}

/* Make room for add more entries (the arrays grow by doubling, at
 * least to n + add). */
static int build_reserve(mat_build *b, int64_t add, const char *path,
                         gm_err *e)
{
    if (b->cap - b->n >= add)
        return GMSS_OK;
    int64_t nc = b->cap ? 2 * b->cap : 256;
    if (nc < b->n + add)
        nc = b->n + add;
    int32_t *r = realloc(b->row, (size_t)nc * sizeof *r);
    if (r)
        b->row = r;
    double *x = realloc(b->val, (size_t)nc * sizeof *x);
    if (x)
        b->val = x;
    if (!r || !x)
        return gm_err_set(e, GMSS_E_NOMEM, "%s: out of memory reading "
                          "matrix %s", path, b->name);
    b->cap = nc; /* no gm_hint_hugepages here: measured slower (1.9 s
                    against 1.45 s CPU for a 1e5 x 306 OTM: the arrays
                    grow by realloc) */
    return GMSS_OK;
}

/* Decode nv values from data (value bytes vb) into column col from row r0.
 * The run of values is checked as a whole (rows, column order) and
 * decoded straight into the build arrays; only a run that fails a check
 * goes value by value through build_push, which names the offending
 * value's byte offset (formatting that offset per value cost most of a
 * 1e5 x 306 read: doc/craig-bampton.md "Cost"). */
static int bin_values(const binfile *f, mat_build *b, int64_t data,
                      int64_t nv, int vb, int64_t r0, int64_t col,
                      gm_err *e)
{
    if (b->ncomp == 2 || nv <= 0)
        return GMSS_OK;
    int fast = col >= 0 && col < b->ncol && rows_fit(r0, nv, b->nrow) &&
               (col > b->last_col || (col == b->last_col && r0 > b->last_row));
    if (fast && b->keep) {
        int st = b->dense ? GMSS_OK : build_reserve(b, nv, f->path, e);
        if (st)
            return st;
        double *v = b->dense ? b->dense + col * b->nrow + r0 : b->val + b->n;
        const unsigned char *p = f->p + data;
        if (vb == 8 && !f->big && f->map && f->map->fd >= 0 &&
            nv * 8 >= OP4_PREAD_MIN_BYTES) {
            int st2 = gm_map_pread(f->map, data, nv * 8, v, e);
            if (st2)
                return st2;
        } else if (vb == 8 && !f->big)
            memcpy(v, p, (size_t)nv * 8);
        else
            for (int64_t k = 0; k < nv; k++)
                v[k] = vb == 4 ? (double)gm_get_f32(p + k * 4, f->big)
                               : gm_get_f64(p + k * 8, f->big);
        int finite = 1;
        for (int64_t k = 0; k < nv; k++)
            finite &= isfinite(v[k]);
        if (finite && !b->dense && col != b->last_col &&
            (st = build_open_col(b, col, f->path, e)))
            return st;
        if (finite && !b->dense) {
            int32_t *rr = b->row + b->n;
            for (int64_t k = 0; k < nv; k++)
                rr[k] = (int32_t)(r0 + k);
        }
        fast = finite;
    } else if (fast) {
        const unsigned char *p = f->p + data;
        for (int64_t k = 0; fast && k < nv; k++)
            fast = isfinite(vb == 4 ? (double)gm_get_f32(p + k * 4, f->big)
                                    : gm_get_f64(p + k * 8, f->big));
    }
    if (fast) {
        if (col != b->last_col)
            b->ncolval++;
        b->last_col = (int32_t)col;
        b->last_row = (int32_t)(r0 + nv - 1);
        if (b->keep && !b->dense)
            b->n += nv;
        return GMSS_OK;
    }
    /* value by value: the failing value named (dense: checked by
       build_push without a CSC entry, then put in place) */
    const int keep = b->keep;
    if (b->dense)
        b->keep = 0;
    for (int64_t k = 0; k < nv; k++) {
        int64_t at = data + k * vb;
        double v = vb == 4 ? (double)gm_get_f32(f->p + at, f->big)
                           : gm_get_f64(f->p + at, f->big);
        char where[48];
        snprintf(where, sizeof where, "byte offset %lld", (long long)at);
        int st = build_push(b, r0 + k, col, v, f->path, where, e);
        if (st) {
            b->keep = keep;
            return st;
        }
        if (b->dense)
            b->dense[col * b->nrow + r0 + k] = v;
    }
    b->keep = keep;
    return GMSS_OK;
}

/* One binary matrix starting at *off; *off is moved past it. */
static int bin_matrix(const binfile *f, int64_t *off, gm_file *out, int keep,
                      const gm_log *log, gm_err *e)
{
    const int64_t start = *off;
    const int w = f->w;
    int64_t body, len;
    int st = bin_record(f, *off, &body, &len, "matrix header", e);
    if (st)
        return st;
    if (len != 6 * w)
        return gm_err_set(e, GMSS_E_FORMAT,
                          "%s: byte offset %lld: matrix header record is %lld "
                          "bytes, expected %d", f->path, (long long)start,
                          (long long)len, 6 * w);
    mat_build b;
    memset(&b, 0, sizeof b);
    b.keep = keep;
    b.log = log;
    trim_name(b.name, f->p + body + 4 * w, (size_t)(2 * w));
    char where[48];
    snprintf(where, sizeof where, "byte offset %lld", (long long)start);
    st = header_check(&b, bin_int(f, body), bin_int(f, body + w),
                      bin_int(f, body + 2 * w), bin_int(f, body + 3 * w),
                      f->path, where, e);
    if (st)
        return st;
    const int vb = b.type % 2 ? w : 8;  /* bytes per real number */
    const int wper = vb / w;            /* words per real number */
    const int nc = b.ncomp;             /* real numbers per value */
    *off = body + len + 4;
    if (f->dm && keep && nc == 1) {
        if (b.nrow * b.ncol > GM_OP4_DENSE_MAX_VALUES)
            return gm_err_set(e, GMSS_E_LIMIT,
                              "%s: byte offset %lld: matrix %s is %lld x "
                              "%lld: above %lld values for a dense read",
                              f->path, (long long)start, b.name,
                              (long long)b.nrow, (long long)b.ncol,
                              (long long)GM_OP4_DENSE_MAX_VALUES);
        const int64_t cap = gm_op4_dense_cap(f->size - start);
        if (b.nrow * b.ncol > cap)
            return gm_err_set(e, GMSS_E_FORMAT,
                              "%s: byte offset %lld: matrix %s claims %lld x "
                              "%lld = %lld values, more than the %lld bytes "
                              "left in the file can hold for a dense read "
                              "(at most %lld: %d values a byte, "
                              "GM_OP4_DENSE_PER_BYTE)", f->path,
                              (long long)start, b.name, (long long)b.nrow,
                              (long long)b.ncol, (long long)(b.nrow * b.ncol),
                              (long long)(f->size - start), (long long)cap,
                              GM_OP4_DENSE_PER_BYTE);
        size_t bytes = (size_t)(b.nrow * b.ncol) * sizeof(double);
        b.dense = gm_calloc_array((size_t)(b.nrow * b.ncol) + 1,
                                  sizeof(double));
        if (!b.dense)
            return gm_err_set(e, GMSS_E_NOMEM, "%s: out of memory for the "
                              "%lld x %lld matrix %s", f->path,
                              (long long)b.nrow, (long long)b.ncol, b.name);
        gm_hint_hugepages(b.dense, bytes);
    }

    for (;;) {
        const int64_t roff = *off;
        st = bin_record(f, roff, &body, &len, "column", e);
        if (st)
            goto fail;
        if (len < 3 * w || len % w) {
            st = gm_err_set(e, GMSS_E_FORMAT,
                            "%s: byte offset %lld: matrix %s: column record "
                            "of %lld bytes (not 3 + n words of %d bytes)",
                            f->path, (long long)roff, b.name, (long long)len,
                            w);
            goto fail;
        }
        int64_t icol = bin_int(f, body), irow = bin_int(f, body + w);
        int64_t nwords = bin_int(f, body + 2 * w);
        const int64_t data = body + 3 * w, dend = body + len;
        *off = body + len + 4;
        if (icol == b.ncol + 1)
            break; /* closing record; NASTRAN writes NWORDS = 1 for its one
                      value even when that value takes two words */
        if (nwords != (len - 3 * w) / w) {
            st = gm_err_set(e, GMSS_E_FORMAT,
                            "%s: byte offset %lld: matrix %s column %lld: "
                            "NWORDS = %lld but the record holds %lld words",
                            f->path, (long long)roff, b.name,
                            (long long)icol, (long long)nwords,
                            (long long)((len - 3 * w) / w));
            goto fail;
        }
        if (icol < 1 || icol > b.ncol) {
            st = gm_err_set(e, GMSS_E_FORMAT,
                            "%s: byte offset %lld: matrix %s: column %lld "
                            "outside 1..%lld", f->path, (long long)roff,
                            b.name, (long long)icol, (long long)b.ncol);
            goto fail;
        }
        const int64_t col = icol - 1;
        if (irow > 0) { /* dense */
            b.dense_seen = 1;
            int64_t nv = nwords / wper;
            if (nwords % (wper * nc) || !rows_fit(irow - 1, nv / nc, b.nrow)) {
                st = gm_err_set(e, GMSS_E_FORMAT,
                                "%s: byte offset %lld: matrix %s column "
                                "%lld: %lld words from row %lld do not fit "
                                "%lld rows of %d-word values", f->path,
                                (long long)roff, b.name, (long long)icol,
                                (long long)nwords, (long long)irow,
                                (long long)b.nrow, wper);
                goto fail;
            }
            st = bin_values(f, &b, data, nv, vb, irow - 1, col, e);
            if (st)
                goto fail;
            continue;
        }
        if (irow < 0) {
            st = gm_err_set(e, GMSS_E_FORMAT,
                            "%s: byte offset %lld: matrix %s column %lld: "
                            "first row %lld", f->path, (long long)roff,
                            b.name, (long long)icol, (long long)irow);
            goto fail;
        }
        b.sparse_seen = 1;
        int64_t at = data;
        while (at < dend) {
            const int hw = b.bigmat ? 2 : 1; /* string header words */
            if (dend - at < hw * w) {
                st = gm_err_set(e, GMSS_E_FORMAT,
                                "%s: byte offset %lld: matrix %s column "
                                "%lld: string header runs past the record",
                                f->path, (long long)at, b.name,
                                (long long)icol);
                goto fail;
            }
            int64_t L, r;
            const int64_t hdr0 = bin_int(f, at); /* as the file says */
            if (b.bigmat) {
                int64_t l1 = hdr0; /* L + 1, any int64 */
                L = l1 >= 1 ? l1 - 1 : -1;
                r = bin_int(f, at + w);
            } else {
                int64_t is = hdr0;
                L = is > 0 ? (is >> 16) - 1 : -1;
                r = is > 0 ? is & 0xffff : -1; /* is - (L + 1) * 65536 */
            }
            /* L first bounded by the record, then the rows by rows_fit */
            int64_t nv = L > 0 ? L / wper : 0;
            if (L <= 0 || L > (dend - at - hw * w) / w || L % (wper * nc)
                || r < 1 || !rows_fit(r - 1, nv / nc, b.nrow)) {
                st = gm_err_set(e, GMSS_E_FORMAT,
                                "%s: byte offset %lld: matrix %s column "
                                "%lld: string of %lld words at row %lld "
                                "(string header word %lld) does not fit the "
                                "record (%lld bytes left) or the %lld rows",
                                f->path, (long long)at, b.name,
                                (long long)icol, (long long)L, (long long)r,
                                (long long)hdr0,
                                (long long)(dend - at - hw * w),
                                (long long)b.nrow);
                goto fail;
            }
            st = bin_values(f, &b, at + hw * w, nv, vb, r - 1, col, e);
            if (st)
                goto fail;
            at += (hw + L) * w;
        }
    }
    if (b.dense) { /* inventory only in out, the values to f->dm */
        b.keep = 0;
        st = build_finish(&b, out, vb, start, *off - start, f->path, e);
        gm_op4_dense *g = st ? NULL
                             : realloc(*f->dm, ((size_t)*f->ndm + 1) * sizeof *g);
        if (!st && !g)
            st = gm_err_set(e, GMSS_E_NOMEM, "out of memory");
        if (!st) {
            *f->dm = g;
            gm_op4_dense *d = &g[(*f->ndm)++];
            memset(d, 0, sizeof *d);
            snprintf(d->name, sizeof d->name, "%s", b.name);
            d->nrow = (int32_t)b.nrow;
            d->ncol = (int32_t)b.ncol;
            d->precision = vb;
            d->val = b.dense;
            b.dense = NULL;
        }
    } else {
        st = build_finish(&b, out, vb, start, *off - start, f->path, e);
    }
fail:
    build_free(&b);
    return st;
}

/* Endianness and word size from the first record length (24 or 48). */
static int bin_detect(const unsigned char *p, int64_t n, int *big, int *w)
{
    if (n < 4)
        return 0;
    uint32_t le = gm_get_u32(p, 0), be = gm_get_u32(p, 1);
    if (le == 24 || le == 48) {
        *big = 0;
        *w = le == 24 ? 4 : 8;
        return 1;
    }
    if (be == 24 || be == 48) {
        *big = 1;
        *w = be == 24 ? 4 : 8;
        return 1;
    }
    return 0;
}

static int read_binary(const gm_map *m, int big, int w, gm_file *out,
                       int keep, const gm_log *log, int *nreal,
                       gm_op4_dense **dm, int32_t *ndm, gm_err *e)
{
    binfile f = { m->p, m->size, big, w, m->path, m, dm, ndm };
    snprintf(out->variant, sizeof out->variant, "binary");
    out->big_endian = big;
    out->word_bytes = w;
    int64_t off = 0;
    while (off < m->size) {
        int32_t before = out->nnotice;
        int st = bin_matrix(&f, &off, out, keep, log, e);
        if (st)
            return st;
        *nreal += out->nnotice == before;
    }
    return GMSS_OK;
}

/* ---- text --------------------------------------------------------------- */

typedef struct txtfile {
    const char *p, *end, *cur;
    int64_t lineno;       /* of the last line returned */
    const char *path;
    const char *ls;       /* last line */
    size_t ln;
} txtfile;

static int txt_line(txtfile *t)
{
    if (t->cur >= t->end)
        return 0;
    const char *a = t->cur;
    const char *nl = memchr(a, '\n', (size_t)(t->end - a));
    const char *b = nl ? nl : t->end;
    t->cur = nl ? nl + 1 : t->end;
    t->lineno++;
    if (b > a && b[-1] == '\r')
        b--;
    t->ls = a;
    t->ln = (size_t)(b - a);
    return 1;
}

/* Integer in the fixed field s[a, a+w) of a line of length n. */
static int int_field(const char *s, size_t n, size_t a, size_t w,
                     int64_t *v)
{
    if (a >= n)
        return -1;
    if (a + w > n)
        w = n - a;
    size_t i = a, e = a + w;
    while (i < e && s[i] == ' ')
        i++;
    while (e > i && s[e - 1] == ' ')
        e--;
    if (i == e)
        return -1;
    int neg = 0;
    if (s[i] == '-' || s[i] == '+') {
        neg = s[i] == '-';
        i++;
    }
    if (i == e || e - i > 18)
        return -1;
    int64_t x = 0;
    for (; i < e; i++) {
        if (!isdigit((unsigned char)s[i]))
            return -1;
        x = 10 * x + (s[i] - '0');
    }
    *v = neg ? -x : x;
    return 0;
}

/* Does the text s[0..n) (blanks trimmed) end in an exponent of at least
 * two digits ("E+02", "D-05", "e12")?  Fortran's Ew.d / Dw.d output always
 * does, as do C's and Python's %E. */
static int ends_in_exponent(const char *s, size_t n)
{
    size_t k = n, digits = 0;
    while (k > 0 && isdigit((unsigned char)s[k - 1])) {
        k--;
        digits++;
    }
    if (digits < 2 || k == 0)
        return 0;
    if (s[k - 1] == '+' || s[k - 1] == '-')
        k--;
    return k > 0 && strchr("EeDd", s[k - 1]) != NULL;
}

/* A value's field must hold all of its number (issue 21).  Fortran writes
 * a number right-justified into its field, so when the characters stop
 * before the field's end (blanks inside it, or the line ends inside it) or
 * run on past it (a digit, point or exponent letter right after it), the
 * field holds only part of a number, unless that part ends in a complete
 * exponent: a value written narrower than the format says (pyNastran's
 * mat_t_s1.op4 writes E22.15 values under 1P,3E23.16) is whole.  Without
 * this, "-4.062000000E+02" cut to "-4.06" read as -4.06.  Returns 0, or
 * the 1-based column where the number is broken (*why says how). */
static size_t field_broken(const txtfile *t, size_t a, size_t w, int numlen,
                           const char **why)
{
    size_t i = a, z = a + w;
    while (i < z && t->ls[i] == ' ')
        i++;
    while (z > i && t->ls[z - 1] == ' ')
        z--;
    if (ends_in_exponent(t->ls + i, z - i))
        return 0;
    size_t fend = a + (size_t)numlen;
    if (z < fend) {
        *why = z < t->ln ? "blanks inside the field where characters of the "
                           "number should be"
                         : "the line ends inside the field";
        return z + 1;
    }
    if (fend < t->ln && strchr("0123456789.EeDd", t->ls[fend])) {
        *why = "the number runs on past the field (written wider than the "
               "format says)";
        return fend + 1;
    }
    return 0;
}

/* Read nv numbers of width numlen, perline per line, into column col from
 * 0-based row r0 (b may be NULL to discard: the closing record's value,
 * whose field is not checked by field_broken: it is not used, and
 * pyNastran's mat_t_s1.op4 writes it in another width than its matrix's). */
static int txt_values(txtfile *t, mat_build *b, int64_t nv, int perline,
                      int numlen, int64_t r0, int64_t col, gm_err *e)
{
    int64_t k = 0;
    while (k < nv) {
        if (!txt_line(t))
            return gm_err_set(e, GMSS_E_FORMAT,
                              "%s: line %lld: truncated: %lld more values "
                              "of matrix %s expected", t->path,
                              (long long)t->lineno + 1, (long long)(nv - k),
                              b ? b->name : "(closing record)");
        for (int j = 0; j < perline && k < nv; j++, k++) {
            size_t a = (size_t)j * (size_t)numlen;
            double v = 0;
            /* a line shorter than its last field (trailing blanks dropped
             * by an editor or a writer, as in pyNastran's mat_t_s1.op4) is
             * what Fortran pads with blanks: the field is what remains; a
             * field that starts past the line's end is missing */
            size_t w = a + (size_t)numlen <= t->ln ? (size_t)numlen
                       : a < t->ln ? t->ln - a : 0;
            int rc = w > 0 ? gm_text_number(t->ls + a, w, 1, &v) : -3;
            if (rc == -1 && w > 0) {
                /* name NaN / Inf explicitly */
                char cell[128];
                size_t q = 0;
                for (size_t i = 0; i < w && q + 1 < sizeof cell; i++)
                    cell[q++] = (char)tolower((unsigned char)t->ls[a + i]);
                cell[q] = '\0';
                if (strstr(cell, "nan") || strstr(cell, "inf"))
                    return gm_err_set(e, GMSS_E_FORMAT,
                                      "%s: line %lld, column %zu: value is "
                                      "%s", t->path, (long long)t->lineno,
                                      a + 1, strstr(cell, "nan") ? "NaN"
                                                                 : "infinite");
            }
            if (rc != 0)
                return gm_err_set(e, GMSS_E_FORMAT,
                                  "%s: line %lld, column %zu: %s (value %d "
                                  "of %d on the line, width %d)", t->path,
                                  (long long)t->lineno, a + 1,
                                  rc == -3 ? "line too short for the next "
                                             "value"
                                  : rc == -2 ? "number overflows a double"
                                             : "not a number",
                                  j + 1, perline, numlen);
            const char *why = NULL;
            size_t bad = b ? field_broken(t, a, w, numlen, &why) : 0;
            if (bad) {
                char cell[64];
                size_t q = 0;
                for (size_t i = 0; i < w && q + 1 < sizeof cell; i++)
                    cell[q++] = t->ls[a + i];
                cell[q] = '\0';
                return gm_err_set(e, GMSS_E_FORMAT,
                                  "%s: line %lld, column %zu: matrix %s: "
                                  "value field '%s' (width %d) holds part "
                                  "of a number and no exponent: %s (at "
                                  "column %zu); refusing to read it as %.9g",
                                  t->path, (long long)t->lineno, a + 1,
                                  b->name, cell, numlen, why, bad, v);
            }
            if (b) {
                char where[48];
                snprintf(where, sizeof where, "line %lld", (long long)t->lineno);
                int st = build_push(b, r0 + k, col, v, t->path, where, e);
                if (st)
                    return st;
            }
        }
    }
    return GMSS_OK;
}

/* Parse "[1P,]nEw.d" (or D); defaults 5 per line, width 16. */
static void txt_format(const char *s, size_t n, int *perline, int *numlen)
{
    *perline = 5;
    *numlen = 16;
    size_t i = 0;
    while (i < n && s[i] == ' ')
        i++;
    if (n - i >= 3 && (s[i] == '1') && (s[i + 1] == 'P' || s[i + 1] == 'p')
        && s[i + 2] == ',')
        i += 3;
    int a = 0, b = 0;
    size_t j = i;
    while (j < n && isdigit((unsigned char)s[j]) && a < 1000)
        a = 10 * a + (s[j++] - '0');
    if (j == i || j >= n || !strchr("EeDd", s[j]))
        return;
    size_t k = ++j;
    while (k < n && isdigit((unsigned char)s[k]) && b < 1000)
        b = 10 * b + (s[k++] - '0');
    if (k == j || a < 1 || b < 2 || a > 100 || b > 100)
        return;
    *perline = a;
    *numlen = b;
}

static int txt_matrix(txtfile *t, gm_file *out, int keep, const gm_log *log,
                      gm_err *e)
{
    const int64_t start = t->ls - t->p;
    const int64_t hline = t->lineno;
    const char *s = t->ls;
    size_t n = t->ln;
    while (n > 0 && s[n - 1] == ' ')
        n--;
    size_t iw = 8;
    if (n >= 4 && memcmp(s + n - 4, "|I16", 4) == 0) {
        iw = 16;
        n -= 4;
    }
    mat_build b;
    memset(&b, 0, sizeof b);
    b.keep = keep;
    b.log = log;
    int64_t ncol, nrow, form, type;
    if (int_field(s, n, 0, iw, &ncol) || int_field(s, n, iw, iw, &nrow)
        || int_field(s, n, 2 * iw, 8, &form)
        || int_field(s, n, 2 * iw + 8, 8, &type))
        return gm_err_set(e, GMSS_E_FORMAT,
                          "%s: line %lld: not an OP4 matrix header (expected "
                          "four integer fields NCOL NROW FORM TYPE of width "
                          "%zu,%zu,8,8)", t->path, (long long)hline, iw, iw);
    size_t na = 2 * iw + 16;
    if (na < n)
        trim_name(b.name, (const unsigned char *)s + na,
                  n - na < 8 ? n - na : 8);
    char where[48];
    snprintf(where, sizeof where, "line %lld", (long long)hline);
    int st = header_check(&b, ncol, nrow, form, type, t->path, where, e);
    if (st)
        return st;
    int perline, numlen;
    if (na + 8 < n)
        txt_format(s + na + 8, n - na - 8, &perline, &numlen);
    else
        txt_format("", 0, &perline, &numlen);
    const int wper = b.type % 2 ? 1 : 2; /* words per real number */
    const int nc = b.ncomp;              /* real numbers per value */

    for (;;) {
        if (!txt_line(t)) {
            st = gm_err_set(e, GMSS_E_FORMAT,
                            "%s: line %lld: truncated: matrix %s (header at "
                            "line %lld) has no closing column %lld record",
                            t->path, (long long)t->lineno + 1, b.name,
                            (long long)hline, (long long)b.ncol + 1);
            goto fail;
        }
        const int64_t cline = t->lineno;
        int64_t icol, irow, nwords;
        if (int_field(t->ls, t->ln, 0, 8, &icol)
            || int_field(t->ls, t->ln, 8, 8, &irow)
            || int_field(t->ls, t->ln, 16, 8, &nwords) || nwords < 0) {
            st = gm_err_set(e, GMSS_E_FORMAT,
                            "%s: line %lld: matrix %s: expected a column "
                            "header ICOL IROW NWORDS (3 integer fields of "
                            "width 8)", t->path, (long long)cline, b.name);
            goto fail;
        }
        if (icol == b.ncol + 1) {
            /* closing record: one line holding one value (NASTRAN writes
             * NWORDS = 2 for it in complex matrices but one number) */
            if (nwords > 0)
                st = txt_values(t, NULL, 1, perline, numlen, 0, 0, e);
            if (st)
                goto fail;
            break;
        }
        if (icol < 1 || icol > b.ncol) {
            st = gm_err_set(e, GMSS_E_FORMAT,
                            "%s: line %lld: matrix %s: column %lld outside "
                            "1..%lld", t->path, (long long)cline, b.name,
                            (long long)icol, (long long)b.ncol);
            goto fail;
        }
        const int64_t col = icol - 1;
        if (irow > 0) { /* dense: NWORDS counts the numbers written */
            b.dense_seen = 1;
            if (nwords % nc || !rows_fit(irow - 1, nwords / nc, b.nrow)) {
                st = gm_err_set(e, GMSS_E_FORMAT,
                                "%s: line %lld: matrix %s column %lld: %lld "
                                "values from row %lld do not fit %lld rows",
                                t->path, (long long)cline, b.name,
                                (long long)icol, (long long)nwords,
                                (long long)irow, (long long)b.nrow);
                goto fail;
            }
            st = txt_values(t, &b, nwords, perline, numlen, irow - 1, col, e);
            if (st)
                goto fail;
            continue;
        }
        if (irow < 0) {
            st = gm_err_set(e, GMSS_E_FORMAT,
                            "%s: line %lld: matrix %s column %lld: first row "
                            "%lld", t->path, (long long)cline, b.name,
                            (long long)icol, (long long)irow);
            goto fail;
        }
        b.sparse_seen = 1;
        int64_t left = nwords;
        while (left > 0) {
            if (!txt_line(t)) {
                st = gm_err_set(e, GMSS_E_FORMAT,
                                "%s: line %lld: truncated inside matrix %s "
                                "column %lld", t->path,
                                (long long)t->lineno + 1, b.name,
                                (long long)icol);
                goto fail;
            }
            int64_t L, r, hw;
            if (b.bigmat) {
                hw = 2;
                if (int_field(t->ls, t->ln, 0, 8, &L)
                    || int_field(t->ls, t->ln, 8, 8, &r))
                    L = r = -1;
                L -= 1;
            } else {
                hw = 1;
                int64_t is;
                if (int_field(t->ls, t->ln, 0, t->ln, &is) || is <= 0)
                    is = -1;
                L = is > 0 ? (is >> 16) - 1 : -1;
                r = is - ((L + 1) << 16);
            }
            int64_t nv = L > 0 ? L / wper : 0;
            if (L <= 0 || L > left - hw || L % (wper * nc) || r < 1
                || !rows_fit(r - 1, nv / nc, b.nrow)) {
                st = gm_err_set(e, GMSS_E_FORMAT,
                                "%s: line %lld: matrix %s column %lld: bad "
                                "string header (%lld words at row %lld; "
                                "%lld words left in the column, %lld rows)",
                                t->path, (long long)t->lineno, b.name,
                                (long long)icol, (long long)L, (long long)r,
                                (long long)left, (long long)b.nrow);
                goto fail;
            }
            st = txt_values(t, &b, nv, perline, numlen, r - 1, col, e);
            if (st)
                goto fail;
            left -= hw + L;
        }
    }
    st = build_finish(&b, out, b.type == 1 ? 4 : 8, start,
                      (t->cur - t->p) - start, t->path, e);
fail:
    build_free(&b);
    return st;
}

static int read_text(const gm_map *m, gm_file *out, int keep,
                     const gm_log *log, int *nreal, gm_err *e)
{
    txtfile t;
    memset(&t, 0, sizeof t);
    t.p = t.cur = (const char *)m->p;
    t.end = t.p + m->size;
    t.path = m->path;
    snprintf(out->variant, sizeof out->variant, "text");
    int nmat = 0;
    while (txt_line(&t)) {
        size_t k = 0;
        while (k < t.ln && (t.ls[k] == ' ' || t.ls[k] == '\t'))
            k++;
        if (k == t.ln)
            continue; /* blank lines between matrices */
        int32_t before = out->nnotice;
        int st = txt_matrix(&t, out, keep, log, e);
        if (st)
            return st;
        *nreal += out->nnotice == before;
        nmat++;
    }
    if (nmat == 0)
        return gm_err_set(e, GMSS_E_FORMAT, "%s: no matrix in the file",
                          m->path);
    return GMSS_OK;
}

/* ---- entry points -------------------------------------------------------- */

static int text_header_like(const unsigned char *p, int64_t n)
{
    const char *s = (const char *)p;
    size_t len = 0;
    while ((int64_t)len < n && s[len] != '\n' && s[len] != '\r')
        len++;
    for (size_t i = 0; i < len; i++)
        if (!isprint((unsigned char)s[i]) && s[i] != '\0')
            return 0; /* NUL allowed: some writers pad the name with it */
    size_t iw = 8;
    for (size_t i = 0; i + 4 <= len; i++)
        if (memcmp(s + i, "|I16", 4) == 0)
            iw = 16;
    int64_t ncol, nrow, form, type;
    if (int_field(s, len, 0, iw, &ncol) || int_field(s, len, iw, iw, &nrow)
        || int_field(s, len, 2 * iw, 8, &form)
        || int_field(s, len, 2 * iw + 8, 8, &type))
        return 0;
    return ncol >= 0 && type >= 1 && type <= 4 && form >= 0 && form <= 99
           && len >= 2 * iw + 16;
}

int gm_op4_sniff(const unsigned char *p, int64_t n)
{
    if (!p || n <= 0)
        return 0;
    int big, w;
    if (bin_detect(p, n, &big, &w)) {
        if (n < 4 + 6 * w + 4)
            return n >= 4 + 4 * w; /* short sniff buffer: trust the length */
        int64_t type = w == 4 ? gm_get_i32(p + 4 + 3 * w, big)
                              : gm_get_i64(p + 4 + 3 * w, big);
        return gm_get_u32(p + 4 + 6 * w, big) == (uint32_t)(6 * w)
               && type >= 1 && type <= 4;
    }
    return text_header_like(p, n);
}

static int op4_read(const char *path, const gm_read_opts *o, gm_file *out,
                    gm_op4_dense **dm, int32_t *ndm, gm_err *e)
{
    if (!path || !out)
        return gm_err_set(e, GMSS_E_ARG, "gm_op4_read: NULL argument");
    gm_read_opts def;
    if (!o) {
        gm_read_opts_default(&def);
        o = &def;
    }
    gm_file_init(out);
    gm_map m;
    int st = gm_map_open(&m, path, e);
    if (st)
        return st;
    if (m.size == 0) {
        gm_map_close(&m);
        return gm_err_set(e, GMSS_E_FORMAT, "%s: empty file (0 bytes)", path);
    }
    snprintf(out->path, sizeof out->path, "%s", path);
    snprintf(out->format, sizeof out->format, "op4");
    int big, w, nreal = 0;
    const int keep = o->want_matrices != 0;
    if (bin_detect(m.p, m.size, &big, &w)) {
        st = read_binary(&m, big, w, out, keep, &o->log, &nreal, dm, ndm, e);
    } else if (text_header_like(m.p, m.size)) {
        gm_numloc loc;
        st = gm_numloc_begin(&loc, e);
        if (st == GMSS_OK) {
            st = read_text(&m, out, keep, &o->log, &nreal, e);
            gm_numloc_end(&loc);
        }
    } else {
        char shown[33];
        int k = 0;
        for (int64_t i = 0; i < m.size && k < 32; i++)
            shown[k++] = isprint(m.p[i]) ? (char)m.p[i] : '.';
        shown[k] = '\0';
        st = gm_err_set(e, GMSS_E_FORMAT,
                        "%s: byte offset 0: not an OP4 file (neither a 24/48 "
                        "byte binary header record nor a text header line); "
                        "first bytes \"%s\"", path, shown);
    }
    gm_map_close(&m);
    if (st == GMSS_OK && keep && nreal == 0)
        st = gm_err_set(e, GMSS_E_UNSUPPORTED,
                        "%s: every matrix in the file is complex (%d); gmss "
                        "reads real OP4 matrices only", path, out->ntable);
    if (st)
        gm_file_free(out);
    return st;
}

int gm_op4_read(const char *path, const gm_read_opts *o, gm_file *out,
                gm_err *e)
{
    return op4_read(path, o, out, NULL, NULL, e);
}

void gm_op4_dense_free(gm_op4_dense *dm, int32_t n)
{
    for (int32_t k = 0; dm && k < n; k++)
        free(dm[k].val);
    free(dm);
}

int gm_op4_read_dense(const char *path, const gm_log *log, gm_file *out,
                      gm_op4_dense **dm, int32_t *ndm, gm_err *e)
{
    if (!dm || !ndm)
        return gm_err_set(e, GMSS_E_ARG, "gm_op4_read_dense: NULL argument");
    *dm = NULL;
    *ndm = 0;
    gm_read_opts o;
    gm_read_opts_default(&o);
    o.want_matrices = 1;
    if (log)
        o.log = *log;
    int st = op4_read(path, &o, out, dm, ndm, e);
    /* a text file went through the CSC reader: its matrices made dense,
       the allocation held against the file's size as the binary route's
       (gm_op4_dense_cap; the whole file, the CSC reader having checked
       every record) */
    struct stat sb;
    int64_t fbytes = !st && out->nmatrix && stat(path, &sb) == 0
                         ? (int64_t)sb.st_size : 0;
    for (int32_t k = 0; !st && k < out->nmatrix; k++) {
        const gm_matrix *a = &out->matrix[k];
        if ((int64_t)a->nrow * a->ncol > GM_OP4_DENSE_MAX_VALUES) {
            st = gm_err_set(e, GMSS_E_LIMIT, "%s: matrix %s is %d x %d: "
                            "above %lld values for a dense read", path,
                            a->name, a->nrow, a->ncol,
                            (long long)GM_OP4_DENSE_MAX_VALUES);
            break;
        }
        if ((int64_t)a->nrow * a->ncol > gm_op4_dense_cap(fbytes)) {
            st = gm_err_set(e, GMSS_E_FORMAT, "%s: matrix %s is %d x %d = "
                            "%lld values with %lld stored, more than the "
                            "file's %lld bytes can hold for a dense read (at "
                            "most %lld: %d values a byte, "
                            "GM_OP4_DENSE_PER_BYTE)", path, a->name, a->nrow,
                            a->ncol, (long long)a->nrow * a->ncol,
                            (long long)a->nnz, (long long)fbytes,
                            (long long)gm_op4_dense_cap(fbytes),
                            GM_OP4_DENSE_PER_BYTE);
            break;
        }
        gm_op4_dense *g = realloc(*dm, ((size_t)*ndm + 1) * sizeof *g);
        if (!g) {
            st = gm_err_set(e, GMSS_E_NOMEM, "out of memory");
            break;
        }
        *dm = g;
        gm_op4_dense *d = &g[*ndm];
        memset(d, 0, sizeof *d);
        snprintf(d->name, sizeof d->name, "%s", a->name);
        d->nrow = a->nrow;
        d->ncol = a->ncol;
        d->precision = a->precision;
        d->val = gm_calloc_array((size_t)a->nrow * a->ncol + 1, sizeof(double));
        if (!d->val) {
            st = gm_err_set(e, GMSS_E_NOMEM, "out of memory");
            break;
        }
        (*ndm)++;
        for (int32_t c = 0; c < a->ncol; c++)
            for (int64_t q = a->colptr[c]; q < a->colptr[c + 1]; q++)
                d->val[(size_t)c * a->nrow + a->rowind[q]] += a->val[q];
    }
    for (int32_t k = 0; !st && k < out->nmatrix; k++)
        gm_matrix_free(&out->matrix[k]);
    if (!st)
        out->nmatrix = 0;
    if (st) {
        gm_op4_dense_free(*dm, *ndm);
        *dm = NULL;
        *ndm = 0;
        gm_file_free(out);
    }
    return st;
}
