/* h5msc.c — MSC-layout HDF5 result reader.  See h5msc.h and
 * doc/formats-hdf5.md.
 *
 * Reading order, top to bottom:
 *   1. the file is checked for existence, size and the HDF5 signature
 *      (clear errors before HDF5 is involved), then opened read-only;
 *   2. the inventory of every dataset is taken (a walk over hard links);
 *   3. DOMAINS, EIGENVALUE, GRID/SPOINT/EPOINT and EIGENVECTOR are read and
 *      joined through DOMAIN_ID into one gm_modeset per subcase;
 *   4. element forces and stresses are read per type and split the same way.
 *
 * Every compound dataset goes through tab_read(): the caller lists the
 * fields it wants by name; tab_read() finds each in the file's type with
 * H5Tget_member_index, checks its class (integer / floating point) and
 * array shape, and builds a memory compound of 8-byte slots (int64 or
 * double) that HDF5 converts into, whatever the file's member order or
 * precision.
 */
#include "h5msc.h"

#include <hdf5.h>
#include <math.h>
#include <pthread.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "bytes.h"
#include "h5xfer.h"
#include "isolate.h"

/* Most rows any one dataset may claim (memory is allocated per row). */
#define H5MSC_MAX_ROWS ((int64_t)GM_MAX_POINTS)
/* A dataset cannot hold more logical bytes than its stored bytes times the
 * best ratio of a filter: deflate's maximum compression ratio is 1032:1. */
#define H5MSC_MAX_INFLATE 1032
/* Deepest group nesting the inventory walk follows (guards link cycles). */
#define H5MSC_MAX_DEPTH 16
#define H5MSC_PATH_MAX 512
/* Most links the inventory walk visits: hard links may form cycles, and the
 * depth limit alone still allows n^depth visits. */
#define H5MSC_MAX_VISITS 100000
/* Time limit of the checking child: a fixed allowance plus the file's size
 * at a slow 10 MB/s. */
#define H5MSC_CHECK_SECONDS 120u
#define H5MSC_CHECK_BYTES_PER_SECOND 10000000
/* EIGENVALUE's FREQ and OMEGA against its EIGEN: MSC derives both from the
 * eigenvalue (FREQ = sqrt(|EIGEN|) / 2 pi, OMEGA = sqrt(|EIGEN|); the
 * absolute value as its buckling files show), so they agree to rounding:
 * 6.2e-16 relative in pyNastran's 9 MSC files.  A float32 file rounds each
 * of the three to 6e-8, so 1e-6 leaves a wide margin while a value edited
 * or garbled in one column cannot pass. */
#define H5MSC_FREQ_RTOL 1e-6

#define DS_DOMAINS "/NASTRAN/RESULT/DOMAINS"
#define DS_EIGENVALUE "/NASTRAN/RESULT/SUMMARY/EIGENVALUE"
#define DS_EIGENVECTOR "/NASTRAN/RESULT/NODAL/EIGENVECTOR"
#define DS_GRID "/NASTRAN/INPUT/NODE/GRID"
#define DS_SPOINT "/NASTRAN/INPUT/NODE/SPOINT"
#define DS_EPOINT "/NASTRAN/INPUT/NODE/EPOINT"
#define GR_FORCE "/NASTRAN/RESULT/ELEMENTAL/ELEMENT_FORCE"
#define GR_STRESS "/NASTRAN/RESULT/ELEMENTAL/STRESS"

static const unsigned char h5_signature[8] = {0x89, 'H', 'D', 'F',
                                              '\r', '\n', 0x1a, '\n'};

int gm_h5msc_sniff(const unsigned char *p, int64_t n)
{
    if (!p)
        return 0;
    /* the superblock sits at 0 or at a power-of-two user-block size >= 512 */
    for (int64_t off = 0; off + 8 <= n; off = off ? off * 2 : 512) {
        if (memcmp(p + off, h5_signature, 8) == 0)
            return 1;
        if (off > INT64_MAX / 2)
            break;
    }
    return 0;
}

/* ---- one reading call -------------------------------------------------- */

typedef struct rd {
    const char *path;
    int64_t file_size;
    hid_t fid;
    int64_t nvisit;            /* links visited by the inventory walk */
    const gm_read_opts *o;
    gm_file *f;
    gm_err *e;
} rd;

/* HDF5's error stack, innermost message (the most specific one). */
typedef struct h5_detail {
    char text[384];
} h5_detail;

static herr_t h5_walk_cb(unsigned n, const H5E_error2_t *err, void *data)
{
    (void)n;
    h5_detail *d = data;
    /* walking downward: the last entry seen is the innermost */
    snprintf(d->text, sizeof d->text, "%s (%s)", err->desc ? err->desc : "?",
             err->func_name ? err->func_name : "?");
    return 0;
}

/* Take HDF5's current error message into d and clear the stack. */
static void h5_take_detail(h5_detail *d)
{
    snprintf(d->text, sizeof d->text, "no HDF5 detail");
    H5Ewalk2(H5E_DEFAULT, H5E_WALK_DOWNWARD, h5_walk_cb, d);
    H5Eclear2(H5E_DEFAULT);
}

/* Error naming the file and dataset, with HDF5's message appended. */
static int h5_fail(rd *r, int status, const char *where, const char *fmt, ...)
#if defined(__GNUC__)
    __attribute__((format(printf, 4, 5)))
#endif
    ;
static int h5_fail(rd *r, int status, const char *where, const char *fmt, ...)
{
    char what[512];
    va_list ap;
    va_start(ap, fmt);
    vsnprintf(what, sizeof what, fmt, ap);
    va_end(ap);
    h5_detail d;
    h5_take_detail(&d);
    return gm_err_set(r->e, status, "%s: %s: %s: HDF5: %s", r->path, where,
                      what, d.text);
}

/* Error without HDF5 involvement (a check of ours failed). */
static int rd_fail(rd *r, int status, const char *where, const char *fmt, ...)
#if defined(__GNUC__)
    __attribute__((format(printf, 4, 5)))
#endif
    ;
static int rd_fail(rd *r, int status, const char *where, const char *fmt, ...)
{
    char what[768];
    va_list ap;
    va_start(ap, fmt);
    vsnprintf(what, sizeof what, fmt, ap);
    va_end(ap);
    return gm_err_set(r->e, status, "%s: %s: %s", r->path, where, what);
}

/* Does the object at an absolute path exist?  Checks each component so a
 * missing parent group is "no", not an HDF5 error.  1 yes, 0 no. */
static int h5_exists(rd *r, const char *path)
{
    char buf[H5MSC_PATH_MAX];
    snprintf(buf, sizeof buf, "%s", path);
    for (char *s = buf + 1;; s++) {
        if (*s == '/' || *s == '\0') {
            char c = *s;
            *s = '\0';
            htri_t ok = H5Lexists(r->fid, buf, H5P_DEFAULT);
            *s = c;
            if (ok <= 0) {
                H5Eclear2(H5E_DEFAULT);
                return 0;
            }
            if (c == '\0')
                return 1;
        }
    }
}

/* ---- compound tables read by field name --------------------------------- */

enum { COL_INT = 1, COL_REAL = 2 };

typedef struct col {
    char name[64];
    int kind;       /* COL_INT (int64 slots) or COL_REAL (double slots) */
    int required;
    int count;      /* values per row: 1 scalar, else the array size; 0 on
                     * input = take the shape from the file */
    int present;    /* filled by tab_read */
    int slot;       /* first 8-byte slot of this field in a row */
    int ndims;      /* file array rank (0 scalar) */
    hsize_t dims[4];
} col;

typedef struct tab {
    int64_t nrow;
    int nslot;
    unsigned char *buf;   /* [nrow][nslot] 8-byte slots */
} tab;

/* Release the rows; nrow and nslot stay readable. */
static void tab_free(tab *t)
{
    free(t->buf);
    t->buf = NULL;
}

static int64_t tab_i(const tab *t, int64_t row, const col *c, int k)
{
    int64_t v;
    memcpy(&v, t->buf + ((size_t)row * (size_t)t->nslot + (size_t)c->slot
                         + (size_t)k) * 8, 8);
    return v;
}

static double tab_d(const tab *t, int64_t row, const col *c, int k)
{
    double v;
    memcpy(&v, t->buf + ((size_t)row * (size_t)t->nslot + (size_t)c->slot
                         + (size_t)k) * 8, 8);
    return v;
}

/* Class of a member type, looking through one array level; fills the array
 * shape (ndims 0 for a scalar).  Returns H5T_NO_CLASS on failure. */
static H5T_class_t member_class(hid_t mt, int *ndims, hsize_t dims[4])
{
    *ndims = 0;
    H5T_class_t cls = H5Tget_class(mt);
    if (cls != H5T_ARRAY)
        return cls;
    int nd = H5Tget_array_ndims(mt);
    if (nd < 1 || nd > 4)
        return H5T_NO_CLASS;
    if (H5Tget_array_dims2(mt, dims) < 0)
        return H5T_NO_CLASS;
    *ndims = nd;
    hid_t base = H5Tget_super(mt);
    if (base < 0)
        return H5T_NO_CLASS;
    cls = H5Tget_class(base);
    H5Tclose(base);
    return cls;
}

/* Read dataset dpath (a 1-D compound) into t, one slot group per entry of
 * cols[0..ncol).  Required fields that are missing, wrong classes or wrong
 * array sizes are GMSS_E_FORMAT naming the dataset and field. */
static int tab_read(rd *r, const char *dpath, col *cols, int ncol, tab *t)
{
    memset(t, 0, sizeof *t);
    int st = GMSS_OK;
    hid_t d = -1, ft = -1, sp = -1, mt = -1;

    d = H5Dopen2(r->fid, dpath, H5P_DEFAULT);
    if (d < 0)
        return h5_fail(r, GMSS_E_FORMAT, dpath, "cannot open dataset");
    ft = H5Dget_type(d);
    sp = H5Dget_space(d);
    if (ft < 0 || sp < 0) {
        st = h5_fail(r, GMSS_E_FORMAT, dpath, "cannot read type / dataspace");
        goto done;
    }
    if (H5Tget_class(ft) != H5T_COMPOUND) {
        st = rd_fail(r, GMSS_E_FORMAT, dpath, "not a compound dataset");
        goto done;
    }
    int rank = H5Sget_simple_extent_ndims(sp);
    hsize_t dims[H5S_MAX_RANK];
    if (rank != 1 || H5Sget_simple_extent_dims(sp, dims, NULL) != 1) {
        st = rd_fail(r, GMSS_E_FORMAT, dpath,
                     "rank %d dataspace, a 1-D table expected", rank);
        goto done;
    }
    if (dims[0] > (hsize_t)H5MSC_MAX_ROWS) {
        st = rd_fail(r, GMSS_E_LIMIT, dpath, "%llu rows exceed the limit %lld",
                     (unsigned long long)dims[0], (long long)H5MSC_MAX_ROWS);
        goto done;
    }
    t->nrow = (int64_t)dims[0];

    /* HDF5 1.10 converts a compound without checking that its members lie
     * inside it (a damaged type makes H5Dread read out of bounds): check */
    {
        size_t tsize = H5Tget_size(ft);
        int nm = H5Tget_nmembers(ft);
        if (tsize == 0 || nm < 1) {
            st = rd_fail(r, GMSS_E_FORMAT, dpath,
                         "compound type of %zu bytes with %d members", tsize,
                         nm);
            goto done;
        }
        for (int i = 0; i < nm; i++) {
            hid_t m = H5Tget_member_type(ft, (unsigned)i);
            size_t msz = m >= 0 ? H5Tget_size(m) : 0;
            size_t off = H5Tget_member_offset(ft, (unsigned)i);
            if (m >= 0)
                H5Tclose(m);
            if (msz == 0 || off > tsize || msz > tsize - off) {
                st = rd_fail(r, GMSS_E_FORMAT, dpath,
                             "compound member %d (%zu bytes at offset %zu) "
                             "outside the %zu-byte type (damaged file)", i,
                             msz, off, tsize);
                goto done;
            }
        }
        H5Eclear2(H5E_DEFAULT);
    }

    /* fields by name */
    int nslot = 0;
    for (int i = 0; i < ncol; i++) {
        col *c = &cols[i];
        c->present = 0;
        int idx = H5Tget_member_index(ft, c->name);
        if (idx < 0) {
            H5Eclear2(H5E_DEFAULT);
            if (c->required) {
                st = rd_fail(r, GMSS_E_FORMAT, dpath,
                             "required field %s missing", c->name);
                goto done;
            }
            continue;
        }
        hid_t m = H5Tget_member_type(ft, (unsigned)idx);
        if (m < 0) {
            st = h5_fail(r, GMSS_E_FORMAT, dpath, "field %s: no type", c->name);
            goto done;
        }
        int nd;
        hsize_t ad[4];
        H5T_class_t cls = member_class(m, &nd, ad);
        H5Tclose(m);
        int ok = cls == H5T_INTEGER || (c->kind == COL_REAL && cls == H5T_FLOAT);
        if (!ok) {
            st = rd_fail(r, GMSS_E_FORMAT, dpath,
                         "field %s is not %s", c->name,
                         c->kind == COL_INT ? "an integer" : "numeric");
            goto done;
        }
        hsize_t n = 1;
        for (int k = 0; k < nd; k++)
            n *= ad[k];
        if (n < 1 || n > GM_MAX_COMPS) {
            st = rd_fail(r, GMSS_E_FORMAT, dpath, "field %s: %llu values",
                         c->name, (unsigned long long)n);
            goto done;
        }
        if (c->count != 0 && (hsize_t)c->count != n) {
            st = rd_fail(r, GMSS_E_FORMAT, dpath,
                         "field %s has %llu values per row, %d expected",
                         c->name, (unsigned long long)n, c->count);
            goto done;
        }
        c->count = (int)n;
        c->ndims = nd;
        memcpy(c->dims, ad, sizeof ad);
        c->present = 1;
        c->slot = nslot;
        if (nslot > INT32_MAX / 2 - c->count) {
            st = rd_fail(r, GMSS_E_LIMIT, dpath, "too many fields");
            goto done;
        }
        nslot += c->count;
    }
    t->nslot = nslot;

    /* the stored bytes must be able to hold the rows claimed */
    size_t tsz = H5Tget_size(ft);
    hsize_t stored = H5Dget_storage_size(d);
    if (t->nrow > 0) {
        if (stored == 0) {
            st = rd_fail(r, GMSS_E_FORMAT, dpath,
                         "claims %lld rows but stores no data",
                         (long long)t->nrow);
            goto done;
        }
        if ((int64_t)stored > r->file_size) {
            st = rd_fail(r, GMSS_E_FORMAT, dpath,
                         "stores %llu bytes, more than the %lld-byte file "
                         "(truncated?)", (unsigned long long)stored,
                         (long long)r->file_size);
            goto done;
        }
        if ((double)t->nrow * (double)tsz
            > (double)stored * H5MSC_MAX_INFLATE) {
            st = rd_fail(r, GMSS_E_LIMIT, dpath,
                         "%lld rows of %zu bytes cannot fit in %llu stored "
                         "bytes", (long long)t->nrow, tsz,
                         (unsigned long long)stored);
            goto done;
        }
    }
    if (nslot == 0 || t->nrow == 0) {
        t->buf = calloc(1, 8);
        if (!t->buf)
            st = gm_err_set(r->e, GMSS_E_NOMEM, "out of memory");
        goto done;
    }
    t->buf = gm_calloc_array((size_t)t->nrow, (size_t)nslot * 8);
    if (!t->buf) {
        st = rd_fail(r, GMSS_E_NOMEM, dpath, "out of memory for %lld rows",
                     (long long)t->nrow);
        goto done;
    }

    /* memory type: every field in native int64 / double slots */
    mt = H5Tcreate(H5T_COMPOUND, (size_t)nslot * 8);
    if (mt < 0) {
        st = h5_fail(r, GMSS_E_INTERNAL, dpath, "cannot build memory type");
        goto done;
    }
    for (int i = 0; i < ncol; i++) {
        col *c = &cols[i];
        if (!c->present)
            continue;
        hid_t base = c->kind == COL_INT ? H5T_NATIVE_INT64 : H5T_NATIVE_DOUBLE;
        hid_t m = c->ndims ? H5Tarray_create2(base, (unsigned)c->ndims, c->dims)
                           : H5Tcopy(base);
        herr_t rc = m < 0 ? -1
                          : H5Tinsert(mt, c->name, (size_t)c->slot * 8, m);
        if (m >= 0)
            H5Tclose(m);
        if (rc < 0) {
            st = h5_fail(r, GMSS_E_INTERNAL, dpath,
                         "cannot build memory type for field %s", c->name);
            goto done;
        }
    }
    hid_t xf = gm_h5_xfer((size_t)t->nrow,
                          tsz > (size_t)nslot * 8 ? tsz : (size_t)nslot * 8);
    herr_t rrc = H5Dread(d, mt, H5S_ALL, H5S_ALL, xf, t->buf);
    gm_h5_xfer_close(xf);
    if (rrc < 0) {
        st = h5_fail(r, GMSS_E_FORMAT, dpath, "reading %lld rows failed",
                     (long long)t->nrow);
        goto done;
    }

done:
    if (mt >= 0)
        H5Tclose(mt);
    if (sp >= 0)
        H5Sclose(sp);
    if (ft >= 0)
        H5Tclose(ft);
    if (d >= 0)
        H5Dclose(d);
    if (st != GMSS_OK)
        tab_free(t);
    return st;
}

/* ---- inventory ----------------------------------------------------------- */

/* Inventory name: the last two path components ("NODAL/EIGENVECTOR"), with
 * "INDEX/" in front for MSC's /INDEX mirror of the result tree. */
static void inventory_name(const char *path, char *name, size_t n)
{
    const char *last = strrchr(path, '/');
    const char *two = path;
    if (last && last > path) {
        const char *s = last - 1;
        while (s > path && *s != '/')
            s--;
        two = *s == '/' ? s + 1 : s;
    } else if (last) {
        two = last + 1;
    }
    snprintf(name, n, "%s%s", strncmp(path, "/INDEX/", 7) == 0 ? "INDEX/" : "",
             two);
}

static int inventory_walk(rd *r, const char *group, int depth)
{
    if (depth > H5MSC_MAX_DEPTH)
        return GMSS_OK;
    hid_t g = H5Gopen2(r->fid, group, H5P_DEFAULT);
    if (g < 0)
        return h5_fail(r, GMSS_E_FORMAT, group, "cannot open group");
    H5G_info_t gi;
    int st = GMSS_OK;
    if (H5Gget_info(g, &gi) < 0) {
        st = h5_fail(r, GMSS_E_FORMAT, group, "cannot list group");
        goto done;
    }
    for (hsize_t i = 0; i < gi.nlinks && st == GMSS_OK; i++) {
        char name[256], path[H5MSC_PATH_MAX];
        ssize_t len = H5Lget_name_by_idx(g, ".", H5_INDEX_NAME, H5_ITER_INC, i,
                                         name, sizeof name, H5P_DEFAULT);
        if (len < 0 || (size_t)len >= sizeof name) {
            H5Eclear2(H5E_DEFAULT);
            continue;
        }
        int pl = snprintf(path, sizeof path, "%s/%s",
                          strcmp(group, "/") == 0 ? "" : group, name);
        if (pl < 0 || (size_t)pl >= sizeof path)
            continue;
        H5L_info_t li;
        if (H5Lget_info(g, name, &li, H5P_DEFAULT) < 0) {
            H5Eclear2(H5E_DEFAULT);
            continue;
        }
        if (li.type != H5L_TYPE_HARD)   /* never follow soft/external links */
            continue;
        if (++r->nvisit > H5MSC_MAX_VISITS) {
            st = rd_fail(r, GMSS_E_LIMIT, path,
                         "more than %d objects in the file (a hard-link "
                         "cycle?)", H5MSC_MAX_VISITS);
            break;
        }
        hid_t obj = H5Oopen(g, name, H5P_DEFAULT);
        if (obj < 0) {
            st = h5_fail(r, GMSS_E_FORMAT, path, "cannot open object");
            break;
        }
        H5I_type_t ty = H5Iget_type(obj);
        if (ty == H5I_GROUP) {
            H5Oclose(obj);
            st = inventory_walk(r, path, depth + 1);
            continue;
        }
        if (ty == H5I_DATASET) {
            hsize_t stored = H5Dget_storage_size(obj);
            haddr_t off = H5Dget_offset(obj);
            H5Eclear2(H5E_DEFAULT);  /* H5Dget_offset fails for chunked data */
            long long rows = -1;
            hid_t sp = H5Dget_space(obj);
            if (sp >= 0) {
                hsize_t dm[H5S_MAX_RANK];
                int nd = H5Sget_simple_extent_dims(sp, dm, NULL);
                if (nd >= 1)
                    rows = (long long)dm[0];
                else if (nd == 0)
                    rows = 1;
                H5Sclose(sp);
            }
            char iname[GM_NAME_MAX], what[96];
            inventory_name(path, iname, sizeof iname);
            snprintf(what, sizeof what, "%s, %lld rows", path, rows);
            if (!gm_file_add_table(r->f, iname,
                                   off == HADDR_UNDEF ? -1 : (int64_t)off,
                                   (int64_t)stored, what, r->e))
                st = r->e->status;
        }
        H5Oclose(obj);
    }
done:
    H5Gclose(g);
    return st;
}

/* ---- domains ------------------------------------------------------------- */

typedef struct dom {
    int64_t id, subcase, mode;
    int64_t analysis; /* NASTRAN analysis code (2 real modes), 0 absent */
} dom;

static int dom_cmp(const void *a, const void *b)
{
    int64_t x = ((const dom *)a)->id, y = ((const dom *)b)->id;
    return (x > y) - (x < y);
}

static const dom *dom_find(const dom *d, int64_t n, int64_t id)
{
    int64_t lo = 0, hi = n - 1;
    while (lo <= hi) {
        int64_t mid = lo + (hi - lo) / 2;
        if (d[mid].id == id)
            return &d[mid];
        if (d[mid].id < id)
            lo = mid + 1;
        else
            hi = mid - 1;
    }
    return NULL;
}

static int read_domains(rd *r, dom **out, int64_t *nout)
{
    col c[] = {{"ID", COL_INT, 1, 1, 0, 0, 0, {0}},
               {"SUBCASE", COL_INT, 1, 1, 0, 0, 0, {0}},
               {"MODE", COL_INT, 1, 1, 0, 0, 0, {0}},
               {"ANALYSIS", COL_INT, 0, 1, 0, 0, 0, {0}}};
    tab t;
    int st = tab_read(r, DS_DOMAINS, c, 4, &t);
    if (st)
        return st;
    dom *d = gm_calloc_array((size_t)t.nrow, sizeof *d);
    if (!d) {
        tab_free(&t);
        return gm_err_set(r->e, GMSS_E_NOMEM, "out of memory");
    }
    for (int64_t i = 0; i < t.nrow; i++) {
        d[i].id = tab_i(&t, i, &c[0], 0);
        d[i].subcase = tab_i(&t, i, &c[1], 0);
        d[i].mode = tab_i(&t, i, &c[2], 0);
        d[i].analysis = c[3].present ? tab_i(&t, i, &c[3], 0) : 0;
    }
    tab_free(&t);
    qsort(d, (size_t)t.nrow, sizeof *d, dom_cmp);
    for (int64_t i = 1; i < t.nrow; i++)
        if (d[i].id == d[i - 1].id) {
            int st2 = rd_fail(r, GMSS_E_FORMAT, DS_DOMAINS,
                              "domain ID %lld appears twice",
                              (long long)d[i].id);
            free(d);
            return st2;
        }
    *out = d;
    *nout = t.nrow;
    return GMSS_OK;
}

/* ---- eigenvalue summary ---------------------------------------------------- */

typedef struct eig {
    int64_t subcase, mode, order;
    int64_t row; /* in the EIGENVALUE dataset */
    double eigen, omega, freq, mass, stiff;
} eig;

static int eig_cmp(const void *a, const void *b)
{
    const eig *x = a, *y = b;
    if (x->subcase != y->subcase)
        return (x->subcase > y->subcase) - (x->subcase < y->subcase);
    return (x->mode > y->mode) - (x->mode < y->mode);
}

static const eig *eig_find(const eig *v, int64_t n, int64_t subcase,
                           int64_t mode)
{
    eig key = {subcase, mode, 0, 0, 0, 0, 0, 0, 0};
    return bsearch(&key, v, (size_t)n, sizeof *v, eig_cmp);
}

static int read_eigenvalues(rd *r, const dom *dm, int64_t ndom, eig **out,
                            int64_t *nout)
{
    col c[] = {{"MODE", COL_INT, 1, 1, 0, 0, 0, {0}},
               {"ORDER", COL_INT, 0, 1, 0, 0, 0, {0}},
               {"EIGEN", COL_REAL, 1, 1, 0, 0, 0, {0}},
               {"OMEGA", COL_REAL, 1, 1, 0, 0, 0, {0}},
               {"FREQ", COL_REAL, 1, 1, 0, 0, 0, {0}},
               {"MASS", COL_REAL, 0, 1, 0, 0, 0, {0}},
               {"STIFF", COL_REAL, 0, 1, 0, 0, 0, {0}},
               {"DOMAIN_ID", COL_INT, 1, 1, 0, 0, 0, {0}}};
    tab t;
    int st = tab_read(r, DS_EIGENVALUE, c, 8, &t);
    if (st)
        return st;
    eig *v = gm_calloc_array((size_t)t.nrow, sizeof *v);
    if (!v) {
        tab_free(&t);
        return gm_err_set(r->e, GMSS_E_NOMEM, "out of memory");
    }
    for (int64_t i = 0; i < t.nrow && st == GMSS_OK; i++) {
        int64_t did = tab_i(&t, i, &c[7], 0);
        const dom *d = dom_find(dm, ndom, did);
        if (!d) {
            st = rd_fail(r, GMSS_E_FORMAT, DS_EIGENVALUE,
                         "row %lld: DOMAIN_ID %lld not in " DS_DOMAINS,
                         (long long)i, (long long)did);
            break;
        }
        eig *x = &v[i];
        x->row = i;
        x->subcase = d->subcase;
        x->mode = tab_i(&t, i, &c[0], 0);
        x->order = c[1].present ? tab_i(&t, i, &c[1], 0) : x->mode;
        x->eigen = tab_d(&t, i, &c[2], 0);
        x->omega = tab_d(&t, i, &c[3], 0);
        x->freq = tab_d(&t, i, &c[4], 0);
        x->mass = c[5].present ? tab_d(&t, i, &c[5], 0) : NAN;
        x->stiff = c[6].present ? tab_d(&t, i, &c[6], 0) : NAN;
        if (!isfinite(x->eigen) || !isfinite(x->omega) || !isfinite(x->freq)
            || (c[5].present && isinf(x->mass)) /* NaN: unknown */
            || (c[6].present && isinf(x->stiff)))
            st = rd_fail(r, GMSS_E_NUMERIC, DS_EIGENVALUE,
                         "row %lld (mode %lld): non-finite value (EIGEN %g "
                         "OMEGA %g FREQ %g MASS %g STIFF %g)", (long long)i,
                         (long long)x->mode, x->eigen, x->omega, x->freq,
                         x->mass, x->stiff);
    }
    tab_free(&t);
    if (st) {
        free(v);
        return st;
    }
    qsort(v, (size_t)t.nrow, sizeof *v, eig_cmp);
    for (int64_t i = 1; i < t.nrow; i++)
        if (eig_cmp(&v[i], &v[i - 1]) == 0) {
            int st2 = rd_fail(r, GMSS_E_UNSUPPORTED, DS_EIGENVALUE,
                              "two rows for subcase %lld mode %lld",
                              (long long)v[i].subcase, (long long)v[i].mode);
            free(v);
            return st2;
        }
    *out = v;
    *nout = t.nrow;
    return GMSS_OK;
}

/* ---- grids and point kinds ------------------------------------------------- */

static int grid_cmp(const void *a, const void *b)
{
    int32_t x = ((const gm_grid *)a)->id, y = ((const gm_grid *)b)->id;
    return (x > y) - (x < y);
}

static int i32_cmp(const void *a, const void *b)
{
    int32_t x = *(const int32_t *)a, y = *(const int32_t *)b;
    return (x > y) - (x < y);
}

static int i64_cmp(const void *a, const void *b)
{
    int64_t x = *(const int64_t *)a, y = *(const int64_t *)b;
    return (x > y) - (x < y);
}

/* A file id must fit the int32 ids gmss uses. */
static int id32(rd *r, const char *dpath, int64_t row, const char *field,
                int64_t v, int32_t *out)
{
    if (v < INT32_MIN || v > INT32_MAX)
        return rd_fail(r, GMSS_E_FORMAT, dpath, "row %lld: %s %lld out of range",
                       (long long)row, field, (long long)v);
    *out = (int32_t)v;
    return GMSS_OK;
}

static int read_grids(rd *r)
{
    if (!h5_exists(r, DS_GRID))
        return GMSS_OK;
    col c[] = {{"ID", COL_INT, 1, 1, 0, 0, 0, {0}},
               {"CP", COL_INT, 0, 1, 0, 0, 0, {0}},
               {"X", COL_REAL, 1, 3, 0, 0, 0, {0}},
               {"CD", COL_INT, 0, 1, 0, 0, 0, {0}},
               {"PS", COL_INT, 0, 1, 0, 0, 0, {0}}};
    tab t;
    int st = tab_read(r, DS_GRID, c, 5, &t);
    if (st)
        return st;
    if (t.nrow > INT32_MAX - 1) {
        tab_free(&t);
        return rd_fail(r, GMSS_E_LIMIT, DS_GRID, "too many grids");
    }
    gm_grid *g = gm_calloc_array((size_t)t.nrow, sizeof *g);
    if (!g) {
        tab_free(&t);
        return gm_err_set(r->e, GMSS_E_NOMEM, "out of memory");
    }
    /* (id, row) keys, to name both rows of a repeated id */
    int64_t *key = gm_calloc_array((size_t)(t.nrow ? t.nrow : 1), sizeof *key);
    if (!key) {
        free(g);
        tab_free(&t);
        return gm_err_set(r->e, GMSS_E_NOMEM, "out of memory");
    }
    for (int64_t i = 0; i < t.nrow && st == GMSS_OK; i++) {
        st = id32(r, DS_GRID, i, "ID", tab_i(&t, i, &c[0], 0), &g[i].id);
        g[i].cp = c[1].present ? (int32_t)tab_i(&t, i, &c[1], 0) : 0;
        g[i].cd = c[3].present ? (int32_t)tab_i(&t, i, &c[3], 0) : 0;
        g[i].ps = c[4].present ? (int32_t)tab_i(&t, i, &c[4], 0) : 0;
        for (int k = 0; k < 3 && st == GMSS_OK; k++) {
            g[i].x[k] = tab_d(&t, i, &c[2], k);
            if (!isfinite(g[i].x[k]))
                st = rd_fail(r, GMSS_E_NUMERIC, DS_GRID,
                             "row %lld: grid ID %d coordinate X[%d] is %g",
                             (long long)i, g[i].id, k, g[i].x[k]);
        }
        /* |id| < 2^31 and row < 2^31: no overflow */
        key[i] = (int64_t)g[i].id * ((int64_t)1 << 32) + i;
    }
    tab_free(&t);
    if (st == GMSS_OK) {
        qsort(key, (size_t)t.nrow, sizeof *key, i64_cmp);
        for (int64_t i = 1; i < t.nrow && st == GMSS_OK; i++) {
            int64_t id0 = key[i - 1] >> 32, id1 = key[i] >> 32;
            if (id0 == id1)
                st = rd_fail(r, GMSS_E_FORMAT, DS_GRID,
                             "grid ID %lld appears twice (rows %lld and "
                             "%lld)", (long long)id1,
                             (long long)(key[i - 1] & 0xffffffff),
                             (long long)(key[i] & 0xffffffff));
        }
    }
    free(key);
    if (st) {
        free(g);
        return st;
    }
    qsort(g, (size_t)t.nrow, sizeof *g, grid_cmp);
    r->f->grid = g;
    r->f->ngrid = (int32_t)t.nrow;
    return GMSS_OK;
}

/* Sorted ids of an optional ID-only dataset (SPOINT, EPOINT). */
static int read_ids(rd *r, const char *dpath, int32_t **out, int64_t *nout)
{
    *out = NULL;
    *nout = 0;
    if (!h5_exists(r, dpath))
        return GMSS_OK;
    col c[] = {{"ID", COL_INT, 1, 1, 0, 0, 0, {0}}};
    tab t;
    int st = tab_read(r, dpath, c, 1, &t);
    if (st)
        return st;
    int32_t *v = gm_calloc_array((size_t)t.nrow, sizeof *v);
    if (!v) {
        tab_free(&t);
        return gm_err_set(r->e, GMSS_E_NOMEM, "out of memory");
    }
    for (int64_t i = 0; i < t.nrow && st == GMSS_OK; i++)
        st = id32(r, dpath, i, "ID", tab_i(&t, i, &c[0], 0), &v[i]);
    tab_free(&t);
    if (st) {
        free(v);
        return st;
    }
    qsort(v, (size_t)t.nrow, sizeof *v, i32_cmp);
    *out = v;
    *nout = t.nrow;
    return GMSS_OK;
}

static int in_ids(const int32_t *v, int64_t n, int32_t id)
{
    return n > 0 && bsearch(&id, v, (size_t)n, sizeof id, i32_cmp) != NULL;
}

/* Point kind and output system from the input node tables. */
static void classify_points(const gm_file *f, const int32_t *sp, int64_t nsp,
                            const int32_t *ep, int64_t nep, gm_modeset *m)
{
    for (int32_t i = 0; i < m->npoint; i++) {
        gm_point *p = &m->point[i];
        gm_grid key = {p->id, 0, 0, 0, {0, 0, 0}};
        const gm_grid *g = f->ngrid ? bsearch(&key, f->grid, (size_t)f->ngrid,
                                              sizeof key, grid_cmp)
                                    : NULL;
        p->cd = -1;
        if (g) {
            p->kind = GM_POINT_GRID;
            p->cd = g->cd;
        } else if (in_ids(sp, nsp, p->id)) {
            p->kind = GM_POINT_SCALAR;
        } else if (in_ids(ep, nep, p->id)) {
            p->kind = GM_POINT_EXTRA;
        } else {
            p->kind = GM_POINT_GRID;  /* not in the input tables: assume grid */
        }
    }
}

/* ---- eigenvectors -> mode sets --------------------------------------------- */

static int point_cmp(const void *a, const void *b)
{
    int32_t x = ((const gm_point *)a)->id, y = ((const gm_point *)b)->id;
    return (x > y) - (x < y);
}

/* MASS and STIFF both exactly 0: not given.  gmss's own HDF5 writer
 * (io/h5msc_write.c) writes 0 for a generalized mass / stiffness it does
 * not know (from a punch file, or an OP2 without LAMA), and no real mode
 * has both zero (a rigid-body mode has STIFF 0, MASS > 0). */
static int mass_not_given(const eig *x)
{
    return x->mass == 0 && x->stiff == 0;
}

/* The eigenvalue summary row of a mode that is read: FREQ and OMEGA must be
 * what EIGEN gives (H5MSC_FREQ_RTOL), the generalized mass positive (a
 * mode of mass <= 0 cannot be mass-normalised; the method divides by it)
 * unless MASS and STIFF are both 0 (mass_not_given). */
static int check_mode_row(rd *r, int64_t subcase, const eig *x)
{
    const double two_pi = 6.283185307179586477;
    double root = sqrt(fabs(x->eigen));
    struct {
        const char *name;
        double got, want;
        const char *how;
    } q[2] = {{"FREQ", x->freq, root / two_pi, "sqrt(|EIGEN|)/2pi"},
              {"OMEGA", x->omega, root, "sqrt(|EIGEN|)"}};
    for (int k = 0; k < 2; k++) {
        double scale = fmax(fabs(q[k].got), fabs(q[k].want));
        if (fabs(q[k].got - q[k].want) > H5MSC_FREQ_RTOL * scale)
            return rd_fail(r, GMSS_E_FORMAT, DS_EIGENVALUE,
                           "row %lld (subcase %lld mode %lld): %s %.9g but "
                           "EIGEN %.9g gives %s = %.9g: they disagree by "
                           "more than %g relative", (long long)x->row,
                           (long long)subcase, (long long)x->mode,
                           q[k].name, q[k].got, x->eigen, q[k].how,
                           q[k].want, H5MSC_FREQ_RTOL);
    }
    if (!isnan(x->mass) && !(x->mass > 0) && !mass_not_given(x))
        return rd_fail(r, GMSS_E_NUMERIC, DS_EIGENVALUE,
                       "row %lld (subcase %lld mode %lld): generalized mass "
                       "MASS %g is not positive", (long long)x->row,
                       (long long)subcase, (long long)x->mode, x->mass);
    return GMSS_OK;
}

/* Build the mode set of one subcase from the EIGENVECTOR rows whose domain
 * belongs to it.  rowdom[i] is the index into dm of row i's domain. */
static int build_set(rd *r, int64_t subcase, const tab *t, const col *c,
                     const int64_t *rowdom, const dom *dm, int64_t ndom,
                     const int64_t *domrows, const eig *ev, int64_t nev,
                     gm_modeset *m)
{
    const char *DS = DS_EIGENVECTOR;
    int st = GMSS_OK;
    /* modes of this subcase: its domains with rows, ascending mode number */
    int64_t nmode = 0, total = 0, first_row = -1;
    for (int64_t k = 0; k < ndom; k++)
        if (dm[k].subcase == subcase && domrows[k] > 0) {
            nmode++;
            total += domrows[k];
        }
    if (nmode > GM_MAX_MODES)
        return rd_fail(r, GMSS_E_LIMIT, DS, "subcase %lld: %lld modes",
                       (long long)subcase, (long long)nmode);
    int64_t *modedom = gm_calloc_array((size_t)nmode, sizeof *modedom);
    int64_t *modeof = gm_calloc_array((size_t)ndom, sizeof *modeof);
    unsigned char *seen = NULL;
    if (!modedom || !modeof) {
        st = gm_err_set(r->e, GMSS_E_NOMEM, "out of memory");
        goto done;
    }
    /* this subcase's domains, ascending mode number */
    {
        dom *tmp = gm_calloc_array((size_t)nmode, sizeof *tmp);
        if (!tmp) {
            st = gm_err_set(r->e, GMSS_E_NOMEM, "out of memory");
            goto done;
        }
        int64_t n = 0;
        for (int64_t k = 0; k < ndom; k++)
            if (dm[k].subcase == subcase && domrows[k] > 0)
                tmp[n++] = (dom){dm[k].mode, 0, k, 0}; /* id := mode, mode := k */
        qsort(tmp, (size_t)nmode, sizeof *tmp, dom_cmp);
        for (int64_t j = 0; j < nmode; j++)
            modedom[j] = tmp[j].mode;
        free(tmp);
    }
    for (int64_t k = 0; k < ndom; k++)
        modeof[k] = -1;
    for (int64_t j = 0; j < nmode; j++) {
        if (j > 0 && dm[modedom[j]].mode == dm[modedom[j - 1]].mode) {
            st = rd_fail(r, GMSS_E_UNSUPPORTED, DS,
                         "domains %lld and %lld both hold subcase %lld mode "
                         "%lld (superelements / steps are not supported)",
                         (long long)dm[modedom[j - 1]].id,
                         (long long)dm[modedom[j]].id, (long long)subcase,
                         (long long)dm[modedom[j]].mode);
            goto done;
        }
        modeof[modedom[j]] = j;
    }
    for (int64_t i = 0; i < t->nrow; i++)
        if (dm[rowdom[i]].subcase == subcase) {
            first_row = i;
            break;
        }
    if (total % nmode != 0) {
        st = rd_fail(r, GMSS_E_FORMAT, DS,
                     "subcase %lld has %lld rows (from row %lld), not "
                     "divisible by its %lld modes", (long long)subcase,
                     (long long)total, (long long)first_row, (long long)nmode);
        goto done;
    }
    int64_t npoint = total / nmode;
    if (npoint > GM_MAX_POINTS) {
        st = rd_fail(r, GMSS_E_LIMIT, DS, "subcase %lld: %lld points",
                     (long long)subcase, (long long)npoint);
        goto done;
    }
    for (int64_t j = 0; j < nmode; j++)
        if (domrows[modedom[j]] != npoint) {
            int64_t row = -1;
            for (int64_t i = 0; i < t->nrow && row < 0; i++)
                if (rowdom[i] == modedom[j])
                    row = i;
            st = rd_fail(r, GMSS_E_FORMAT, DS,
                         "subcase %lld mode %lld (domain %lld, from row "
                         "%lld) has %lld rows, the subcase's modes average "
                         "%lld", (long long)subcase,
                         (long long)dm[modedom[j]].mode,
                         (long long)dm[modedom[j]].id, (long long)row,
                         (long long)domrows[modedom[j]], (long long)npoint);
            goto done;
        }

    m->subcase = (int32_t)subcase;
    snprintf(m->source_table, sizeof m->source_table, "EIGENVECTOR");
    m->nmode = (int32_t)nmode;
    m->npoint = (int32_t)npoint;
    m->mode = gm_calloc_array((size_t)nmode, sizeof *m->mode);
    m->point = gm_calloc_array((size_t)npoint, sizeof *m->point);
    seen = gm_calloc_array((size_t)total, 1);
    if (!m->mode || !m->point || !seen) {
        st = gm_err_set(r->e, GMSS_E_NOMEM, "out of memory");
        goto done;
    }
    /* modes, joined to the eigenvalue summary by (subcase, mode); MSC writes
     * the summary under SUBCASE 0 in single-subcase runs */
    int64_t nunset = 0; /* modes whose MASS and STIFF are not given */
    for (int64_t j = 0; j < nmode; j++) {
        int64_t mode = dm[modedom[j]].mode;
        const eig *x = eig_find(ev, nev, subcase, mode);
        if (!x)
            x = eig_find(ev, nev, 0, mode);
        if (!x) {
            st = rd_fail(r, GMSS_E_FORMAT, DS_EIGENVALUE,
                         "no row for subcase %lld mode %lld (which "
                         DS_EIGENVECTOR " holds)", (long long)subcase,
                         (long long)mode);
            goto done;
        }
        gm_mode *g = &m->mode[j];
        if (x->mode < INT32_MIN || x->mode > INT32_MAX || x->order < INT32_MIN
            || x->order > INT32_MAX) {
            st = rd_fail(r, GMSS_E_FORMAT, DS_EIGENVALUE,
                         "subcase %lld: MODE %lld / ORDER %lld out of range",
                         (long long)subcase, (long long)x->mode,
                         (long long)x->order);
            goto done;
        }
        if ((st = check_mode_row(r, subcase, x)))
            goto done;
        g->id = (int32_t)x->mode;
        g->order = (int32_t)x->order;
        g->eigenvalue = x->eigen;
        g->radians = x->omega;
        g->cycles = x->freq;
        if (mass_not_given(x)) {
            g->genmass = g->genstiff = NAN;
            nunset++;
        } else {
            g->genmass = x->mass;
            g->genstiff = x->stiff;
        }
    }
    if (nunset
        && (st = gm_file_notice(r->f, &r->o->log,
                                "%s: %s: subcase %lld: MASS and STIFF are 0 "
                                "for %lld of %lld modes: taken as not given "
                                "(generalized mass unknown), as gmss's HDF5 "
                                "writer writes an unknown one", r->path,
                                DS_EIGENVALUE, (long long)subcase,
                                (long long)nunset, (long long)nmode))) {
        gm_err_set(r->e, st, "out of memory");
        goto done;
    }
    /* points: the ids of the first mode, ascending */
    {
        int64_t n = 0;
        for (int64_t i = 0; i < t->nrow; i++)
            if (rowdom[i] == modedom[0]) {
                if ((st = id32(r, DS, i, "ID", tab_i(t, i, &c[0], 0),
                               &m->point[n].id)))
                    goto done;
                n++;
            }
        qsort(m->point, (size_t)npoint, sizeof *m->point, point_cmp);
        for (int64_t p = 1; p < npoint; p++)
            if (m->point[p].id == m->point[p - 1].id) {
                st = rd_fail(r, GMSS_E_FORMAT, DS,
                             "subcase %lld mode %lld: point ID %d appears "
                             "twice", (long long)subcase,
                             (long long)dm[modedom[0]].mode, m->point[p].id);
                goto done;
            }
    }
    int want = r->o->want_shapes;
    if (want) {
        m->shape = gm_calloc_array((size_t)total, 6 * sizeof(double));
        if (!m->shape) {
            st = gm_err_set(r->e, GMSS_E_NOMEM, "out of memory for shapes");
            goto done;
        }
    }
    for (int64_t i = 0; i < t->nrow; i++) {
        if (dm[rowdom[i]].subcase != subcase)
            continue;
        int64_t j = modeof[rowdom[i]];
        if (j < 0) { /* read_modesets refuses such subcases: never here */
            st = rd_fail(r, GMSS_E_INTERNAL, DS,
                         "row %lld: domain %lld is not one of subcase "
                         "%lld's modes", (long long)i,
                         (long long)dm[rowdom[i]].id, (long long)subcase);
            goto done;
        }
        int64_t id = tab_i(t, i, &c[0], 0);
        int32_t p = (id < INT32_MIN || id > INT32_MAX)
                        ? -1 : gm_modeset_point_index(m, (int32_t)id);
        if (p < 0) {
            st = rd_fail(r, GMSS_E_FORMAT, DS,
                         "row %lld: point ID %lld of subcase %lld mode %lld "
                         "is not among mode %lld's points", (long long)i,
                         (long long)id, (long long)subcase,
                         (long long)dm[rowdom[i]].mode,
                         (long long)dm[modedom[0]].mode);
            goto done;
        }
        size_t at = (size_t)j * (size_t)npoint + (size_t)p;
        if (seen[at]) {
            st = rd_fail(r, GMSS_E_FORMAT, DS,
                         "row %lld: point ID %lld appears twice in subcase "
                         "%lld mode %lld", (long long)i, (long long)id,
                         (long long)subcase, (long long)dm[rowdom[i]].mode);
            goto done;
        }
        seen[at] = 1;
        if (!want)
            continue;
        for (int k = 0; k < 6; k++) {
            double v = tab_d(t, i, &c[1 + k], 0);
            if (!isfinite(v)) {
                st = rd_fail(r, GMSS_E_NUMERIC, DS,
                             "row %lld: point %lld mode %lld field %s is %g",
                             (long long)i, (long long)id,
                             (long long)dm[rowdom[i]].mode, c[1 + k].name, v);
                goto done;
            }
            m->shape[at * 6 + (size_t)k] = v;
        }
    }

done:
    free(modedom);
    free(modeof);
    free(seen);
    return st;
}

/* Real vibration modes: DOMAINS ANALYSIS 2, or 0 (the field absent). */
static int dom_is_modes(const dom *d)
{
    return d->analysis == 0 || d->analysis == 2;
}

static int sub_k_cmp(const void *a, const void *b)
{
    const int64_t *x = a, *y = b;
    if (x[0] != y[0])
        return (x[0] > y[0]) - (x[0] < y[0]);
    return (x[1] > y[1]) - (x[1] < y[1]);
}

/* Every domain holding EIGENVECTOR rows of one subcase must be of one kind:
 * all real modes (ANALYSIS 2) or all of one other analysis (skipped as a
 * whole).  MSC writes one analysis per subcase; a subcase that mixes them
 * is damaged or not MSC's (issue 21: a lone ANALYSIS 8 domain among
 * ANALYSIS 2 ones once left its rows without a mode). */
static int check_subcase_analyses(rd *r, const dom *dm, int64_t ndom,
                                  const int64_t *domrows)
{
    int64_t n = 0;
    for (int64_t k = 0; k < ndom; k++)
        n += domrows[k] > 0;
    if (n == 0)
        return GMSS_OK;
    int64_t *sk = gm_calloc_array((size_t)n, 2 * sizeof *sk);
    if (!sk)
        return gm_err_set(r->e, GMSS_E_NOMEM, "out of memory");
    n = 0;
    for (int64_t k = 0; k < ndom; k++)
        if (domrows[k] > 0) {
            sk[2 * n] = dm[k].subcase;
            sk[2 * n + 1] = k;
            n++;
        }
    qsort(sk, (size_t)n, 2 * sizeof *sk, sub_k_cmp);
    int st = GMSS_OK;
    for (int64_t a = 0; a < n && st == GMSS_OK;) {
        int64_t b = a;
        while (b < n && sk[2 * b] == sk[2 * a])
            b++;
        /* [a, b): one subcase's domains, ascending domain index */
        const dom *first = &dm[sk[2 * a + 1]];
        for (int64_t i = a + 1; i < b; i++) {
            const dom *d = &dm[sk[2 * i + 1]];
            if (dom_is_modes(d) == dom_is_modes(first)
                && (dom_is_modes(d) || d->analysis == first->analysis))
                continue;
            const dom *odd = dom_is_modes(d) ? first : d;
            const dom *ref = odd == d ? first : d;
            st = rd_fail(r, GMSS_E_FORMAT, DS_DOMAINS,
                         "subcase %lld: domain %lld (mode %lld) has ANALYSIS "
                         "%lld but domain %lld (mode %lld) ANALYSIS %lld: "
                         "the subcase's " DS_EIGENVECTOR " rows mix "
                         "analyses (MSC writes one per subcase)",
                         (long long)first->subcase, (long long)odd->id,
                         (long long)odd->mode, (long long)odd->analysis,
                         (long long)ref->id, (long long)ref->mode,
                         (long long)ref->analysis);
            break;
        }
        a = b;
    }
    free(sk);
    return st;
}

static int read_modesets(rd *r, const dom *dm, int64_t ndom, const eig *ev,
                         int64_t nev)
{
    const char *DS = DS_EIGENVECTOR;
    col c[] = {{"ID", COL_INT, 1, 1, 0, 0, 0, {0}},
               {"X", COL_REAL, 1, 1, 0, 0, 0, {0}},
               {"Y", COL_REAL, 1, 1, 0, 0, 0, {0}},
               {"Z", COL_REAL, 1, 1, 0, 0, 0, {0}},
               {"RX", COL_REAL, 1, 1, 0, 0, 0, {0}},
               {"RY", COL_REAL, 1, 1, 0, 0, 0, {0}},
               {"RZ", COL_REAL, 1, 1, 0, 0, 0, {0}},
               {"DOMAIN_ID", COL_INT, 1, 1, 0, 0, 0, {0}}};
    /* without shapes only ID and DOMAIN_ID are read */
    col cshort[] = {c[0], c[7]};
    col *cc = r->o->want_shapes ? c : cshort;
    int ncc = r->o->want_shapes ? 8 : 2;
    const col *cdom = &cc[ncc - 1];
    tab t;
    int st = tab_read(r, DS, cc, ncc, &t);
    if (st)
        return st;
    int64_t *rowdom = gm_calloc_array((size_t)t.nrow, sizeof *rowdom);
    int64_t *domrows = gm_calloc_array((size_t)ndom, sizeof *domrows);
    int64_t *subs = gm_calloc_array((size_t)ndom, sizeof *subs);
    int32_t *sp = NULL, *ep = NULL;
    int64_t nsp = 0, nep = 0, nsub = 0;
    if (!rowdom || !domrows || !subs) {
        st = gm_err_set(r->e, GMSS_E_NOMEM, "out of memory");
        goto done;
    }
    for (int64_t i = 0; i < t.nrow; i++) {
        int64_t did = tab_i(&t, i, cdom, 0);
        const dom *d = dom_find(dm, ndom, did);
        if (!d) {
            st = rd_fail(r, GMSS_E_FORMAT, DS,
                         "row %lld: DOMAIN_ID %lld not in " DS_DOMAINS,
                         (long long)i, (long long)did);
            goto done;
        }
        rowdom[i] = d - dm;
        domrows[rowdom[i]]++;
    }
    if ((st = check_subcase_analyses(r, dm, ndom, domrows)))
        goto done;
    /* eigenvectors of other analyses (8: buckling, as in SOL 105 files)
     * are not vibration modes: their domains are left out, with a notice */
    for (int64_t k = 0; k < ndom; k++) {
        if (domrows[k] == 0 || dm[k].analysis == 0 || dm[k].analysis == 2)
            continue;
        int said = 0; /* one notice per subcase and analysis */
        for (int64_t j = 0; j < k && !said; j++)
            said = dm[j].subcase == dm[k].subcase
                   && dm[j].analysis == dm[k].analysis && domrows[j] < 0;
        if (!said
            && (st = gm_file_notice(r->f, &r->o->log,
                                    "%s: %s: skipped subcase %lld (DOMAINS "
                                    "ANALYSIS %lld%s, not real vibration "
                                    "modes)", r->path, DS,
                                    (long long)dm[k].subcase,
                                    (long long)dm[k].analysis,
                                    dm[k].analysis == 8 ? ": buckling" : ""))) {
            gm_err_set(r->e, st, "out of memory");
            goto done;
        }
        domrows[k] = -1; /* skipped: counted as no rows below */
    }
    for (int64_t k = 0; k < ndom; k++)
        if (domrows[k] < 0)
            domrows[k] = 0;
    /* the subcases present, ascending */
    for (int64_t k = 0; k < ndom; k++)
        if (domrows[k] > 0)
            subs[nsub++] = dm[k].subcase;
    qsort(subs, (size_t)nsub, sizeof *subs, i64_cmp);
    {
        int64_t n = 0;
        for (int64_t k = 0; k < nsub; k++)
            if (n == 0 || subs[k] != subs[n - 1])
                subs[n++] = subs[k];
        nsub = n;
    }
    if (r->o->subcase != 0) {
        int found = 0;
        char list[256] = "";
        size_t len = 0;
        for (int64_t k = 0; k < nsub; k++) {
            found |= subs[k] == r->o->subcase;
            int w = snprintf(list + len, sizeof list - len, "%s%lld",
                             k ? ", " : "", (long long)subs[k]);
            if (w > 0 && (size_t)w < sizeof list - len)
                len += (size_t)w;
        }
        if (!found) {
            st = rd_fail(r, GMSS_E_NOTFOUND, DS,
                         "subcase %d not in the file (subcases: %s)",
                         r->o->subcase, nsub ? list : "none");
            goto done;
        }
    }
    if ((st = read_ids(r, DS_SPOINT, &sp, &nsp))
        || (st = read_ids(r, DS_EPOINT, &ep, &nep)))
        goto done;
    for (int64_t k = 0; k < nsub; k++) {
        if (r->o->subcase != 0 && subs[k] != r->o->subcase)
            continue;
        if (subs[k] < INT32_MIN || subs[k] > INT32_MAX) {
            st = rd_fail(r, GMSS_E_FORMAT, DS_DOMAINS, "subcase %lld",
                         (long long)subs[k]);
            goto done;
        }
        gm_modeset *m = gm_file_add_set(r->f, r->e);
        if (!m) {
            st = r->e->status;
            goto done;
        }
        st = build_set(r, subs[k], &t, cc, rowdom, dm, ndom, domrows, ev, nev,
                       m);
        if (st)
            goto done;
        classify_points(r->f, sp, nsp, ep, nep, m);
    }

done:
    free(rowdom);
    free(domrows);
    free(subs);
    free(sp);
    free(ep);
    tab_free(&t);
    return st;
}

/* ---- element forces and stresses ------------------------------------------- */

/* MSC dataset name -> NASTRAN element name and type number. */
typedef struct etype_map {
    const char *h5name;
    const char *etype;
    int32_t code;
} etype_map;

static const etype_map h5_etypes[] = {
    {"ROD", "CROD", 1},       {"BEAM", "CBEAM", 2},     {"TUBE", "CTUBE", 3},
    {"SHEAR", "CSHEAR", 4},   {"CONROD", "CONROD", 10}, {"ELAS1", "CELAS1", 11},
    {"ELAS2", "CELAS2", 12},  {"ELAS3", "CELAS3", 13},  {"ELAS4", "CELAS4", 14},
    {"QUAD4", "CQUAD4", 33},  {"BAR", "CBAR", 34},      {"TRIA3", "CTRIA3", 74},
    {"BUSH", "CBUSH", 102},
};

static const etype_map *etype_lookup(const char *h5name)
{
    for (size_t i = 0; i < sizeof h5_etypes / sizeof h5_etypes[0]; i++)
        if (strcmp(h5_etypes[i].h5name, h5name) == 0)
            return &h5_etypes[i];
    return NULL;
}

/* Numeric fields of dataset d other than EID / DOMAIN_ID become components;
 * string fields are skipped.  cols[0] = EID, cols[1] = DOMAIN_ID. */
static int element_columns(rd *r, const char *dpath, col **out, int *nout)
{
    *out = NULL;
    *nout = 0;
    hid_t d = H5Dopen2(r->fid, dpath, H5P_DEFAULT);
    if (d < 0)
        return h5_fail(r, GMSS_E_FORMAT, dpath, "cannot open dataset");
    hid_t ft = H5Dget_type(d);
    int st = GMSS_OK;
    int nm = ft >= 0 && H5Tget_class(ft) == H5T_COMPOUND ? H5Tget_nmembers(ft)
                                                        : -1;
    if (nm < 0) {
        st = rd_fail(r, GMSS_E_FORMAT, dpath, "not a compound dataset");
        goto done;
    }
    col *c = gm_calloc_array((size_t)nm + 2, sizeof *c);
    if (!c) {
        st = gm_err_set(r->e, GMSS_E_NOMEM, "out of memory");
        goto done;
    }
    snprintf(c[0].name, sizeof c[0].name, "EID");
    c[0].kind = COL_INT;
    c[0].required = 1;
    c[0].count = 1;
    snprintf(c[1].name, sizeof c[1].name, "DOMAIN_ID");
    c[1].kind = COL_INT;
    c[1].required = 1;
    c[1].count = 1;
    int n = 2;
    for (int i = 0; i < nm; i++) {
        char *name = H5Tget_member_name(ft, (unsigned)i);
        if (!name) {
            H5Eclear2(H5E_DEFAULT);
            continue;
        }
        hid_t mt = H5Tget_member_type(ft, (unsigned)i);
        int nd = 0;
        hsize_t ad[4];
        H5T_class_t cls = mt >= 0 ? member_class(mt, &nd, ad) : H5T_NO_CLASS;
        if (mt >= 0)
            H5Tclose(mt);
        if ((cls == H5T_INTEGER || cls == H5T_FLOAT) && strcmp(name, "EID")
            && strcmp(name, "DOMAIN_ID") && strlen(name) < sizeof c[n].name) {
            snprintf(c[n].name, sizeof c[n].name, "%s", name);
            c[n].kind = COL_REAL;
            c[n].required = 1;
            c[n].count = 0;   /* shape from the file */
            n++;
        }
        H5free_memory(name);
    }
    *out = c;
    *nout = n;
done:
    if (ft >= 0)
        H5Tclose(ft);
    H5Dclose(d);
    H5Eclear2(H5E_DEFAULT);
    return st;
}

/* Index of mode number id in m (modes ascend by id), -1 when absent. */
static int32_t mode_index(const gm_modeset *m, int64_t id)
{
    int32_t lo = 0, hi = m->nmode - 1;
    while (lo <= hi) {
        int32_t mid = lo + (hi - lo) / 2;
        if (m->mode[mid].id == id)
            return mid;
        if (m->mode[mid].id < id)
            lo = mid + 1;
        else
            hi = mid - 1;
    }
    return -1;
}

/* One element dataset into the mode sets it has rows for. */
static int read_element_table(rd *r, const char *group, const char *h5name,
                              int kind, const dom *dm, int64_t ndom)
{
    char dpath[H5MSC_PATH_MAX], table[GM_NAME_MAX];
    snprintf(dpath, sizeof dpath, "%s/%s", group, h5name);
    const char *gname = strrchr(group, '/') + 1;
    snprintf(table, sizeof table, "%s/%s", gname, h5name);
    const etype_map *em = etype_lookup(h5name);
    if (!em) {
        if (gm_file_notice(r->f, &r->o->log,
                           "%s: %s: element type not read (unsupported)",
                           r->path, dpath))
            return gm_err_set(r->e, GMSS_E_NOMEM, "out of memory");
        return GMSS_OK;
    }
    col *c = NULL;
    int nc = 0;
    int st = element_columns(r, dpath, &c, &nc);
    if (st)
        return st;
    tab t;
    memset(&t, 0, sizeof t);
    if ((st = tab_read(r, dpath, c, nc, &t)))
        goto done;
    int ncomp = 0;
    for (int i = 2; i < nc; i++)
        ncomp += c[i].count;
    if (ncomp > GM_MAX_COMPS) {
        st = rd_fail(r, GMSS_E_LIMIT, dpath, "%d components", ncomp);
        goto done;
    }
    for (int32_t s = 0; s < r->f->nset && st == GMSS_OK; s++) {
        gm_modeset *m = &r->f->set[s];
        /* items: the rows of the first domain of this subcase met in the
         * file; every other mode must list the same elements in the same
         * order (MSC writes them so) */
        int64_t dom0 = -1, nitem = 0, skipped = 0;
        for (int64_t i = 0; i < t.nrow; i++) {
            int64_t did = tab_i(&t, i, &c[1], 0);
            const dom *d = dom_find(dm, ndom, did);
            if (!d) {
                st = rd_fail(r, GMSS_E_FORMAT, dpath,
                             "row %lld: DOMAIN_ID %lld not in " DS_DOMAINS,
                             (long long)i, (long long)did);
                goto done;
            }
            if (d->subcase != m->subcase)
                continue;
            if (dom0 < 0)
                dom0 = did;
            if (did == dom0)
                nitem++;
        }
        if (dom0 < 0)
            continue;
        gm_elemres *er = gm_modeset_add_elemres(m, r->e);
        if (!er) {
            st = r->e->status;
            goto done;
        }
        snprintf(er->table, sizeof er->table, "%s", table);
        snprintf(er->etype, sizeof er->etype, "%s", em->etype);
        er->etype_code = em->code;
        er->kind = kind;
        er->ncomp = ncomp;
        er->nitem = nitem;
        er->nmode = m->nmode;
        er->comp = gm_calloc_array((size_t)ncomp, sizeof *er->comp);
        er->eid = gm_calloc_array((size_t)nitem, sizeof *er->eid);
        er->sub = gm_calloc_array((size_t)nitem, sizeof *er->sub);
        er->value = gm_calloc_array((size_t)m->nmode * (size_t)nitem,
                                    (size_t)ncomp * sizeof(double));
        int64_t *pos = gm_calloc_array((size_t)m->nmode, sizeof *pos);
        if (!er->comp || !er->eid || !er->sub || !er->value || !pos) {
            free(pos);
            st = gm_err_set(r->e, GMSS_E_NOMEM, "out of memory");
            goto done;
        }
        for (int i = 2, k = 0; i < nc; i++)
            for (int j = 0; j < c[i].count; j++, k++) {
                if (c[i].ndims == 0)
                    snprintf(er->comp[k], GM_NAME_MAX, "%s", c[i].name);
                else
                    snprintf(er->comp[k], GM_NAME_MAX, "%s[%d]", c[i].name, j);
            }
        for (size_t v = 0; v < (size_t)m->nmode * (size_t)nitem * (size_t)ncomp;
             v++)
            er->value[v] = NAN;
        for (int64_t i = 0, n = 0; i < t.nrow; i++) {
            const dom *d = dom_find(dm, ndom, tab_i(&t, i, &c[1], 0));
            if (d->subcase != m->subcase || d->id != dom0)
                continue;
            int64_t eid = tab_i(&t, i, &c[0], 0);
            if ((st = id32(r, dpath, i, "EID", eid, &er->eid[n])))
                break;
            er->sub[n] = (n > 0 && er->eid[n - 1] == er->eid[n])
                             ? er->sub[n - 1] + 1 : 0;
            n++;
        }
        for (int64_t i = 0; i < t.nrow && st == GMSS_OK; i++) {
            const dom *d = dom_find(dm, ndom, tab_i(&t, i, &c[1], 0));
            if (d->subcase != m->subcase)
                continue;
            int32_t j = mode_index(m, d->mode);
            if (j < 0) {
                skipped++;
                continue;
            }
            int64_t at = pos[j]++;
            int64_t eid = tab_i(&t, i, &c[0], 0);
            if (at >= nitem || er->eid[at] != eid) {
                st = rd_fail(r, GMSS_E_FORMAT, dpath,
                             "row %lld: EID %lld of mode %lld does not follow "
                             "the element order of mode %lld (position %lld)",
                             (long long)i, (long long)eid, (long long)d->mode,
                             (long long)dom_find(dm, ndom, dom0)->mode,
                             (long long)at);
                break;
            }
            double *v = er->value + ((size_t)j * (size_t)nitem + (size_t)at)
                                        * (size_t)ncomp;
            for (int q = 2, k = 0; q < nc; q++)
                for (int w = 0; w < c[q].count; w++, k++)
                    v[k] = tab_d(&t, i, &c[q], w);
        }
        for (int32_t j = 0; j < m->nmode && st == GMSS_OK; j++)
            if (pos[j] != 0 && pos[j] != nitem)
                st = rd_fail(r, GMSS_E_FORMAT, dpath,
                             "subcase %d mode %d has %lld rows, %lld expected",
                             m->subcase, m->mode[j].id, (long long)pos[j],
                             (long long)nitem);
        int missing = 0;
        for (int32_t j = 0; j < m->nmode; j++)
            missing += pos[j] == 0;
        free(pos);
        if (st)
            goto done;
        if (missing)
            st = gm_file_notice(r->f, &r->o->log,
                                "%s: %s: subcase %d: %d of %d modes have no "
                                "rows (values NaN)", r->path, dpath,
                                m->subcase, missing, m->nmode);
        if (st == GMSS_OK && skipped)
            st = gm_file_notice(r->f, &r->o->log,
                                "%s: %s: subcase %d: %lld rows of modes "
                                "without eigenvectors skipped", r->path, dpath,
                                m->subcase, (long long)skipped);
        if (st)
            gm_err_set(r->e, st, "out of memory");
    }
done:
    tab_free(&t);
    free(c);
    return st;
}

/* Calls fn(r, group, name, ctx) for every dataset directly in `group`, in
 * name order, until one returns nonzero; a missing group is no datasets.
 * Links that cannot be named or opened are skipped (HDF5's error stack is
 * cleared).  The one walk of the element groups, for mode sets and result
 * sets alike. */
typedef int (*dataset_fn)(rd *r, const char *group, const char *name,
                          void *ctx);

static int each_dataset(rd *r, const char *group, dataset_fn fn, void *ctx)
{
    if (!h5_exists(r, group))
        return GMSS_OK;
    hid_t g = H5Gopen2(r->fid, group, H5P_DEFAULT);
    if (g < 0)
        return h5_fail(r, GMSS_E_FORMAT, group, "cannot open group");
    H5G_info_t gi;
    int st = GMSS_OK;
    if (H5Gget_info(g, &gi) < 0)
        st = h5_fail(r, GMSS_E_FORMAT, group, "cannot list group");
    for (hsize_t i = 0; st == GMSS_OK && i < gi.nlinks; i++) {
        char name[128];
        ssize_t len = H5Lget_name_by_idx(g, ".", H5_INDEX_NAME, H5_ITER_INC, i,
                                         name, sizeof name, H5P_DEFAULT);
        if (len < 0 || (size_t)len >= sizeof name) {
            H5Eclear2(H5E_DEFAULT);
            continue;
        }
        hid_t obj = H5Oopen(g, name, H5P_DEFAULT);
        int is_ds = obj >= 0 && H5Iget_type(obj) == H5I_DATASET;
        if (obj >= 0)
            H5Oclose(obj);
        H5Eclear2(H5E_DEFAULT);
        if (is_ds)
            st = fn(r, group, name, ctx);
    }
    H5Gclose(g);
    return st;
}

/* ---- PVT: the run's PARAM entries (as the OP2's PVT0) -------------------- */

/* /NASTRAN/INPUT/PARAMETER/PVT holds one compound table per value type:
 * INT (NAME S8, VALUE int64, DOMAIN_ID) and CHAR (NAME S8, VALUE S8,
 * DOMAIN_ID) -- seen in every MSC file at hand (peer-data
 * modes_elements.h5: POST -1; AUTOSPC NO, PRTMAXIM YES: the bulk data's
 * PARAM entries); DOUBLE (NAME S8, VALUE float64) for real PARAMs as
 * pyNastran's HDF5 reader reads them (no file at hand has one).  PARAM,
 * GRDPNT is an integer PARAM: PVT/INT.  Another table in the group is
 * not decoded: a notice, and pvt0.complete 0 (so gm_meff_ref_point does
 * not take "no GRDPNT" as NASTRAN's default). */
#define GR_PVT "/NASTRAN/INPUT/PARAMETER/PVT"
#define H5MSC_PVT_NAME 8   /* NAME and CHAR VALUE: 8-character strings */

/* member `field` of every row of dpath (nrow rows) as a blank-stripped
 * string of at most 8 characters into out[nrow][9] */
static int pvt_strings(rd *r, const char *dpath, const char *field,
                       int64_t nrow, char (*out)[H5MSC_PVT_NAME + 1])
{
    int st = GMSS_OK;
    hid_t d = H5Dopen2(r->fid, dpath, H5P_DEFAULT);
    hid_t ft = d >= 0 ? H5Dget_type(d) : -1;
    hid_t mt = -1, s9 = -1;
    if (ft < 0) {
        st = h5_fail(r, GMSS_E_FORMAT, dpath, "cannot open dataset");
        goto done;
    }
    int idx = H5Tget_member_index(ft, field);
    hid_t m = idx >= 0 ? H5Tget_member_type(ft, (unsigned)idx) : -1;
    int isstr = m >= 0 && H5Tget_class(m) == H5T_STRING &&
                H5Tis_variable_str(m) == 0 && H5Tget_size(m) >= 1 &&
                H5Tget_size(m) <= H5MSC_PVT_NAME;
    if (m >= 0)
        H5Tclose(m);
    H5Eclear2(H5E_DEFAULT);
    if (!isstr) {
        st = rd_fail(r, GMSS_E_FORMAT, dpath, "field %s is not a string of "
                     "1..%d characters", field, H5MSC_PVT_NAME);
        goto done;
    }
    s9 = H5Tcopy(H5T_C_S1);
    mt = H5Tcreate(H5T_COMPOUND, H5MSC_PVT_NAME + 1);
    if (s9 < 0 || H5Tset_size(s9, H5MSC_PVT_NAME + 1) < 0 ||
        H5Tset_strpad(s9, H5T_STR_NULLTERM) < 0 || mt < 0 ||
        H5Tinsert(mt, field, 0, s9) < 0) {
        st = h5_fail(r, GMSS_E_INTERNAL, dpath, "cannot build memory type");
        goto done;
    }
    if (nrow > 0 && H5Dread(d, mt, H5S_ALL, H5S_ALL, H5P_DEFAULT, out) < 0) {
        st = h5_fail(r, GMSS_E_FORMAT, dpath, "reading field %s failed",
                     field);
        goto done;
    }
    for (int64_t i = 0; i < nrow; i++) {
        out[i][H5MSC_PVT_NAME] = 0;
        size_t n = strlen(out[i]);
        while (n > 0 && (out[i][n - 1] == ' ' || out[i][n - 1] == 0))
            out[i][--n] = 0;
    }
done:
    if (s9 >= 0)
        H5Tclose(s9);
    if (mt >= 0)
        H5Tclose(mt);
    if (ft >= 0)
        H5Tclose(ft);
    if (d >= 0)
        H5Dclose(d);
    return st;
}

/* one PVT table: its rows into r->f->pvt0 (GRDPNT and WTMASS picked out,
 * the first GM_PVT0_MAX entries kept) */
static int pvt_table_fn(rd *r, const char *group, const char *name,
                        void *ctx)
{
    (void)ctx;
    gm_pvt0 *pv = &r->f->pvt0;
    char dpath[256];
    snprintf(dpath, sizeof dpath, "%s/%s", group, name);
    int type = strcmp(name, "INT") == 0      ? GM_PARAM_INT
               : strcmp(name, "DOUBLE") == 0 ? GM_PARAM_REAL
               : strcmp(name, "CHAR") == 0   ? GM_PARAM_CHAR
                                             : 0;
    if (!type) {
        pv->complete = 0;
        int st = gm_file_notice(r->f, &r->o->log,
                                "%s: %s: PARAM table not decoded (INT, "
                                "DOUBLE, CHAR are): its entries are not read",
                                r->path, dpath);
        return st ? gm_err_set(r->e, st, "out of memory") : GMSS_OK;
    }
    /* the numeric value through tab_read (its checks of a damaged
       compound); a CHAR table's DOMAIN_ID only for the checks and rows */
    col c[1];
    memset(c, 0, sizeof c);
    snprintf(c[0].name, sizeof c[0].name, "%s",
             type == GM_PARAM_CHAR ? "DOMAIN_ID" : "VALUE");
    c[0].kind = type == GM_PARAM_REAL ? COL_REAL : COL_INT;
    c[0].required = type != GM_PARAM_CHAR;
    c[0].count = 1;
    tab t;
    int st = tab_read(r, dpath, c, 1, &t);
    if (st)
        return st;
    char(*nm)[H5MSC_PVT_NAME + 1] =
        gm_calloc_array((size_t)t.nrow + 1, sizeof *nm);
    char(*sv)[H5MSC_PVT_NAME + 1] =
        type == GM_PARAM_CHAR ? gm_calloc_array((size_t)t.nrow + 1,
                                                sizeof *sv)
                              : NULL;
    if (!nm || (type == GM_PARAM_CHAR && !sv))
        st = gm_err_set(r->e, GMSS_E_NOMEM, "out of memory");
    if (!st)
        st = pvt_strings(r, dpath, "NAME", t.nrow, nm);
    if (!st && sv)
        st = pvt_strings(r, dpath, "VALUE", t.nrow, sv);
    for (int64_t i = 0; i < t.nrow && !st; i++) {
        gm_param p;
        memset(&p, 0, sizeof p);
        snprintf(p.name, sizeof p.name, "%s", nm[i]);
        p.type = type;
        if (type == GM_PARAM_INT)
            p.i = tab_i(&t, i, &c[0], 0);
        else if (type == GM_PARAM_REAL)
            p.r[0] = tab_d(&t, i, &c[0], 0);
        else
            snprintf(p.s, sizeof p.s, "%s", sv[i]);
        if (strcmp(p.name, "GRDPNT") == 0) {
            if (type != GM_PARAM_INT || p.i < INT32_MIN || p.i > INT32_MAX) {
                st = rd_fail(r, GMSS_E_FORMAT, dpath,
                             "row %lld: PARAM,GRDPNT is not a 32-bit "
                             "integer (a grid id, or -1 / 0)",
                             (long long)i + 1);
                break;
            }
            pv->has_grdpnt = 1;
            pv->grdpnt = (int32_t)p.i;
        } else if (strcmp(p.name, "WTMASS") == 0 && type == GM_PARAM_REAL) {
            if (!isfinite(p.r[0])) {
                st = rd_fail(r, GMSS_E_FORMAT, dpath, "row %lld: PARAM,"
                             "WTMASS %g is not finite", (long long)i + 1,
                             p.r[0]);
                break;
            }
            pv->has_wtmass = 1;
            pv->wtmass = p.r[0];
        }
        if (pv->nparam < GM_PVT0_MAX)
            pv->param[pv->nparam++] = p;
        pv->nall++;
    }
    free(nm);
    free(sv);
    tab_free(&t);
    return st;
}

/* The PVT group, when the file has it: gm_file.pvt0 as the OP2 route
 * fills it from PVT0 (present, complete, GRDPNT: the MEFFMASS / OGPWG
 * reference point of io/meff.c gm_meff_ref_point) */
static int read_pvt(rd *r)
{
    if (!h5_exists(r, GR_PVT))
        return GMSS_OK;
    gm_pvt0 *pv = &r->f->pvt0;
    memset(pv, 0, sizeof *pv);
    pv->present = 1;
    pv->complete = 1;
    pv->grdpnt = -1;
    return each_dataset(r, GR_PVT, pvt_table_fn, NULL);
}

typedef struct elem_group_ctx {
    int kind;
    const dom *dm;
    int64_t ndom;
} elem_group_ctx;

static int elem_table_fn(rd *r, const char *group, const char *name,
                         void *ctx)
{
    const elem_group_ctx *c = ctx;
    return read_element_table(r, group, name, c->kind, c->dm, c->ndom);
}

static int read_element_group(rd *r, const char *group, int kind,
                              const dom *dm, int64_t ndom)
{
    elem_group_ctx c = {kind, dm, ndom};
    return each_dataset(r, group, elem_table_fn, &c);
}

/* ---- result sets (static domains, gm_read_opts.want_results) -----------------
 * Domains with ANALYSIS 1 (statics) are result sets: one gm_resultset per
 * domain (SUBCASE), titles from /GMSS/RESULT_SETS when the file has it
 * (gmss writes it; MSC keeps titles in its case-control tables), nodal
 * DISPLACEMENT / VELOCITY / ACCELERATION rows of the domain, and element
 * FORCE / STRESS / STRAIN rows (one gm_elemres per dataset, nmode 1, MSC's
 * field names as the mode sets have them).  NaN element values (components
 * without a bound) are kept; infinities and NaN nodal values are errors. */

#define DS_RESULT_SETS "/GMSS/RESULT_SETS"
#define GR_STRAIN "/NASTRAN/RESULT/ELEMENTAL/STRAIN"
#define H5_AN_STATICS 1

typedef struct sdom {
    int64_t id, subcase;
} sdom;

static int dom_cmp_sdom(const void *a, const void *b)
{
    int64_t x = ((const sdom *)a)->id, y = ((const sdom *)b)->id;
    return (x > y) - (x < y);
}

/* element datasets of result sets: the mode sets' types and the corner
 * forms gmss writes (CQUAD4 type 144) */
static const etype_map h5_result_etypes[] = {
    {"QUAD4_CN", "CQUAD4", 144}, {"QUAD_CN", "CQUAD4", 144},
};

static const etype_map *etype_lookup_results(const char *h5name)
{
    const etype_map *em = etype_lookup(h5name);
    for (size_t i = 0; !em && i < sizeof h5_result_etypes
                                      / sizeof h5_result_etypes[0]; i++)
        if (strcmp(h5_result_etypes[i].h5name, h5name) == 0)
            em = &h5_result_etypes[i];
    return em;
}

/* The static domains, ascending by id; their result sets are created in
 * that order.  Returns the count in *n (0: none, no error). */
static int static_domains(rd *r, sdom **out, int64_t *n)
{
    *out = NULL;
    *n = 0;
    col c[] = {{"ID", COL_INT, 1, 1, 0, 0, 0, {0}},
               {"SUBCASE", COL_INT, 1, 1, 0, 0, 0, {0}},
               {"ANALYSIS", COL_INT, 0, 1, 0, 0, 0, {0}}};
    tab t;
    int st = tab_read(r, DS_DOMAINS, c, 3, &t);
    if (st)
        return st;
    if (!c[2].present) {
        tab_free(&t);
        return GMSS_OK;
    }
    sdom *d = gm_calloc_array((size_t)(t.nrow ? t.nrow : 1), sizeof *d);
    if (!d) {
        tab_free(&t);
        return gm_err_set(r->e, GMSS_E_NOMEM, "out of memory");
    }
    int64_t k = 0;
    for (int64_t i = 0; i < t.nrow; i++)
        if (tab_i(&t, i, &c[2], 0) == H5_AN_STATICS) {
            d[k].id = tab_i(&t, i, &c[0], 0);
            d[k].subcase = tab_i(&t, i, &c[1], 0);
            k++;
        }
    tab_free(&t);
    qsort(d, (size_t)k, sizeof *d, dom_cmp_sdom);
    for (int64_t i = 0; i < k; i++) {
        if (d[i].subcase < 0 || d[i].subcase > INT32_MAX) {
            st = rd_fail(r, GMSS_E_FORMAT, DS_DOMAINS, "domain %lld: SUBCASE "
                         "%lld out of range", (long long)d[i].id,
                         (long long)d[i].subcase);
            break;
        }
        for (int64_t j = 0; j < i && !st; j++)
            if (d[j].subcase == d[i].subcase || d[j].id == d[i].id)
                st = rd_fail(r, GMSS_E_UNSUPPORTED, DS_DOMAINS,
                             "static domains %lld and %lld: the same subcase "
                             "%lld or domain id", (long long)d[j].id,
                             (long long)d[i].id, (long long)d[i].subcase);
        if (st)
            break;
    }
    if (st || k == 0) { /* none static: nothing to hand out */
        free(d);
        return st;
    }
    *out = d;
    *n = k;
    return GMSS_OK;
}

static int64_t sdom_index(const sdom *d, int64_t n, int64_t id)
{
    int64_t lo = 0, hi = n - 1;
    while (lo <= hi) {
        int64_t mid = lo + (hi - lo) / 2;
        if (d[mid].id == id)
            return mid;
        if (d[mid].id < id)
            lo = mid + 1;
        else
            hi = mid - 1;
    }
    return -1;
}

/* Titles from /GMSS/RESULT_SETS (optional; unreadable: a notice). */
static int result_titles(rd *r, const sdom *d, int64_t nd)
{
    if (!h5_exists(r, DS_RESULT_SETS))
        return GMSS_OK;
    enum { TL = 128 };
    typedef struct {
        long long subcase, domain;
        char t[3][TL];
    } row;
    hid_t st = H5Tcopy(H5T_C_S1);
    H5Tset_size(st, TL);
    H5Tset_strpad(st, H5T_STR_NULLPAD);
    hid_t mt = H5Tcreate(H5T_COMPOUND, sizeof(row));
    H5Tinsert(mt, "SUBCASE", offsetof(row, subcase), H5T_NATIVE_LLONG);
    H5Tinsert(mt, "DOMAIN_ID", offsetof(row, domain), H5T_NATIVE_LLONG);
    H5Tinsert(mt, "TITLE", offsetof(row, t[0]), st);
    H5Tinsert(mt, "SUBTITLE", offsetof(row, t[1]), st);
    H5Tinsert(mt, "LABEL", offsetof(row, t[2]), st);
    hid_t ds = H5Dopen2(r->fid, DS_RESULT_SETS, H5P_DEFAULT);
    hid_t sp = ds >= 0 ? H5Dget_space(ds) : -1;
    hssize_t n = sp >= 0 ? H5Sget_simple_extent_npoints(sp) : -1;
    row *v = n > 0 && n <= (hssize_t)GM_MAX_POINTS
             ? calloc((size_t)n, sizeof *v) : NULL;
    hid_t ft = ds >= 0 ? H5Dget_type(ds) : -1;
    size_t fsz = ft >= 0 ? H5Tget_size(ft) : 0;
    if (ft >= 0)
        H5Tclose(ft);
    hid_t xf = gm_h5_xfer(n > 0 ? (size_t)n : 1,
                          fsz > sizeof(row) ? fsz : sizeof(row));
    int ok = v && H5Dread(ds, mt, H5S_ALL, H5S_ALL, xf, v) >= 0;
    gm_h5_xfer_close(xf);
    int rc = GMSS_OK;
    for (hssize_t i = 0; ok && i < n; i++) {
        int64_t k = sdom_index(d, nd, v[i].domain);
        gm_resultset *rs = k >= 0 ? gm_results_find_set(r->f->results,
                                                        (int32_t)d[k].subcase)
                                  : NULL;
        if (!rs)
            continue;
        char *dst[3] = {rs->title, rs->subtitle, rs->label};
        for (int j = 0; j < 3; j++) {
            size_t len = strnlen(v[i].t[j], TL);
            memcpy(dst[j], v[i].t[j], len);
            dst[j][len] = 0;
        }
    }
    if (!ok && gm_file_notice(r->f, &r->o->log, "%s: %s: titles not read "
                              "(unexpected layout)", r->path, DS_RESULT_SETS))
        rc = gm_err_set(r->e, GMSS_E_NOMEM, "out of memory");
    free(v);
    if (sp >= 0)
        H5Sclose(sp);
    if (ds >= 0)
        H5Dclose(ds);
    H5Tclose(mt);
    H5Tclose(st);
    H5Eclear2(H5E_DEFAULT);
    return rc;
}

/* One nodal dataset into the result sets. */
static int result_nodal(rd *r, const char *dpath, int32_t qty, const sdom *d,
                        int64_t nd, const int32_t *sp, int64_t nsp,
                        const int32_t *ep, int64_t nep)
{
    if (!h5_exists(r, dpath))
        return GMSS_OK;
    static const char *const fn[6] = {"X", "Y", "Z", "RX", "RY", "RZ"};
    col c[8] = {{"ID", COL_INT, 1, 1, 0, 0, 0, {0}}};
    for (int k = 0; k < 6; k++)
        c[1 + k] = (col){"", COL_REAL, 1, 1, 0, 0, 0, {0}};
    for (int k = 0; k < 6; k++)
        snprintf(c[1 + k].name, sizeof c[1 + k].name, "%s", fn[k]);
    c[7] = (col){"DOMAIN_ID", COL_INT, 1, 1, 0, 0, 0, {0}};
    tab t;
    int st = tab_read(r, dpath, c, 8, &t);
    if (st)
        return st;
    for (int64_t k = 0; k < nd && !st; k++) {
        int64_t n = 0;
        for (int64_t i = 0; i < t.nrow; i++)
            n += tab_i(&t, i, &c[7], 0) == d[k].id;
        if (n == 0)
            continue;
        gm_resultset *rs = gm_results_find_set(r->f->results,
                                               (int32_t)d[k].subcase);
        gm_gridres *g = gm_resultset_add_gridres(rs, r->e);
        if (!g) {
            st = r->e->status;
            break;
        }
        g->quantity = qty;
        g->point = gm_calloc_array((size_t)n, sizeof *g->point);
        g->value = gm_calloc_array((size_t)n * 6, sizeof(double));
        if (!g->point || !g->value) {
            st = gm_err_set(r->e, GMSS_E_NOMEM, "out of memory");
            break;
        }
        g->npoint = (int32_t)n;
        int64_t at = 0;
        for (int64_t i = 0; i < t.nrow && !st; i++) {
            if (tab_i(&t, i, &c[7], 0) != d[k].id)
                continue;
            gm_point *p = &g->point[at];
            st = id32(r, dpath, i, "ID", tab_i(&t, i, &c[0], 0), &p->id);
            if (!st && (p->id <= 0 || (at > 0 && p->id <= p[-1].id)))
                st = rd_fail(r, GMSS_E_FORMAT, dpath, "row %lld: ID %d not "
                             "positive and ascending within domain %lld",
                             (long long)i, (int)p->id, (long long)d[k].id);
            p->kind = in_ids(sp, nsp, p->id)   ? GM_POINT_SCALAR
                      : in_ids(ep, nep, p->id) ? GM_POINT_EXTRA
                                               : GM_POINT_GRID;
            p->cd = -1;
            for (int q = 0; q < 6 && !st; q++) {
                double x = tab_d(&t, i, &c[1 + q], 0);
                if (!isfinite(x))
                    st = rd_fail(r, GMSS_E_NUMERIC, dpath, "row %lld (ID %d) "
                                 "%s is %s", (long long)i, (int)p->id, fn[q],
                                 isnan(x) ? "NaN" : "infinite");
                g->value[(size_t)at * 6 + (size_t)q] = x;
            }
            at++;
        }
    }
    tab_free(&t);
    return st;
}

/* One element dataset into the result sets. */
static int result_element_table(rd *r, const char *group, const char *h5name,
                                int kind, const sdom *d, int64_t nd)
{
    char dpath[H5MSC_PATH_MAX], table[GM_NAME_MAX];
    snprintf(dpath, sizeof dpath, "%s/%s", group, h5name);
    snprintf(table, sizeof table, "%s/%s", strrchr(group, '/') + 1, h5name);
    const etype_map *em = etype_lookup_results(h5name);
    if (!em) {
        if (gm_file_notice(r->f, &r->o->log, "%s: %s: element type not read "
                           "(unsupported)", r->path, dpath))
            return gm_err_set(r->e, GMSS_E_NOMEM, "out of memory");
        return GMSS_OK;
    }
    col *c = NULL;
    int nc = 0;
    int st = element_columns(r, dpath, &c, &nc);
    if (st)
        return st;
    tab t;
    memset(&t, 0, sizeof t);
    if ((st = tab_read(r, dpath, c, nc, &t)))
        goto done;
    int ncomp = 0;
    for (int i = 2; i < nc; i++)
        ncomp += c[i].count;
    if (ncomp > GM_MAX_COMPS) {
        st = rd_fail(r, GMSS_E_LIMIT, dpath, "%d components", ncomp);
        goto done;
    }
    for (int64_t k = 0; k < nd && !st; k++) {
        int64_t n = 0;
        for (int64_t i = 0; i < t.nrow; i++)
            n += tab_i(&t, i, &c[1], 0) == d[k].id;
        if (n == 0)
            continue;
        gm_resultset *rs = gm_results_find_set(r->f->results,
                                               (int32_t)d[k].subcase);
        gm_elemres *er = gm_resultset_add_elemres(rs, r->e);
        if (!er) {
            st = r->e->status;
            break;
        }
        snprintf(er->table, sizeof er->table, "%s", table);
        snprintf(er->etype, sizeof er->etype, "%s", em->etype);
        er->etype_code = em->code;
        er->kind = kind;
        er->ncomp = ncomp;
        er->nitem = n;
        er->nmode = 1;
        er->comp = gm_calloc_array((size_t)(ncomp ? ncomp : 1),
                                   sizeof *er->comp);
        er->eid = gm_calloc_array((size_t)n, sizeof *er->eid);
        er->sub = gm_calloc_array((size_t)n, sizeof *er->sub);
        er->value = gm_calloc_array((size_t)n, (size_t)(ncomp ? ncomp : 1)
                                                   * sizeof(double));
        if (!er->comp || !er->eid || !er->sub || !er->value) {
            st = gm_err_set(r->e, GMSS_E_NOMEM, "out of memory");
            break;
        }
        for (int i = 2, q = 0; i < nc; i++)
            for (int j = 0; j < c[i].count; j++, q++) {
                if (c[i].ndims == 0)
                    snprintf(er->comp[q], GM_NAME_MAX, "%s", c[i].name);
                else
                    snprintf(er->comp[q], GM_NAME_MAX, "%s[%d]", c[i].name, j);
            }
        int64_t at = 0;
        for (int64_t i = 0; i < t.nrow && !st; i++) {
            if (tab_i(&t, i, &c[1], 0) != d[k].id)
                continue;
            st = id32(r, dpath, i, "EID", tab_i(&t, i, &c[0], 0),
                      &er->eid[at]);
            er->sub[at] = at > 0 && er->eid[at - 1] == er->eid[at]
                          ? er->sub[at - 1] + 1 : 0;
            double *v = er->value + (size_t)at * (size_t)ncomp;
            for (int q = 2, m = 0; q < nc && !st; q++)
                for (int w = 0; w < c[q].count && !st; w++, m++) {
                    v[m] = tab_d(&t, i, &c[q], w);
                    if (isinf(v[m]))
                        st = rd_fail(r, GMSS_E_NUMERIC, dpath, "row %lld "
                                     "(EID %d) %s is infinite", (long long)i,
                                     (int)er->eid[at], er->comp[m]);
                }
            at++;
        }
    }
done:
    tab_free(&t);
    free(c);
    return st;
}

typedef struct result_group_ctx {
    int kind;
    const sdom *d;
    int64_t nd;
} result_group_ctx;

static int result_table_fn(rd *r, const char *group, const char *name,
                           void *ctx)
{
    const result_group_ctx *c = ctx;
    return result_element_table(r, group, name, c->kind, c->d, c->nd);
}

static int result_element_group(rd *r, const char *group, int kind,
                                const sdom *d, int64_t nd)
{
    result_group_ctx c = {kind, d, nd};
    return each_dataset(r, group, result_table_fn, &c);
}

/* All result sets of the file into r->f->results (none: nothing). */
static int read_results(rd *r)
{
    sdom *d = NULL;
    int64_t nd = 0;
    int32_t *sp = NULL, *ep = NULL;
    int64_t nsp = 0, nep = 0;
    int st = static_domains(r, &d, &nd);
    if (st || nd == 0)
        return st;
    gm_results *res = gm_file_results(r->f, r->e);
    if (!res)
        st = r->e->status;
    for (int64_t k = 0; k < nd && !st; k++) {
        if (r->o->subcase && d[k].subcase != r->o->subcase)
            continue;
        gm_resultset *rs = gm_results_add_set(res, r->e);
        if (!rs)
            st = r->e->status;
        else
            rs->subcase = (int32_t)d[k].subcase;
    }
    /* only the selected subcase's domains are read further */
    int64_t keep = 0;
    for (int64_t k = 0; k < nd; k++)
        if (!r->o->subcase || d[k].subcase == r->o->subcase)
            d[keep++] = d[k];
    nd = keep;
    if (!st)
        st = result_titles(r, d, nd);
    if (!st)
        st = read_ids(r, DS_SPOINT, &sp, &nsp);
    if (!st)
        st = read_ids(r, DS_EPOINT, &ep, &nep);
    static const char *const qpath[3] = {"/NASTRAN/RESULT/NODAL/DISPLACEMENT",
                                         "/NASTRAN/RESULT/NODAL/VELOCITY",
                                         "/NASTRAN/RESULT/NODAL/ACCELERATION"};
    for (int q = 0; q < 3 && !st; q++)
        st = result_nodal(r, qpath[q], GM_QTY_DISPLACEMENT + q, d, nd, sp, nsp,
                          ep, nep);
    if (!st && r->o->want_elements)
        st = result_element_group(r, GR_FORCE, GM_RES_FORCE, d, nd);
    if (!st && r->o->want_elements)
        st = result_element_group(r, GR_STRESS, GM_RES_STRESS, d, nd);
    if (!st && r->o->want_elements)
        st = result_element_group(r, GR_STRAIN, GM_RES_STRAIN, d, nd);
    /* output systems of the points from the grids */
    for (int32_t s = 0; !st && s < res->nset; s++)
        for (int32_t g = 0; g < res->set[s].ngridres; g++) {
            gm_gridres *gr = &res->set[s].gridres[g];
            for (int32_t i = 0; i < gr->npoint; i++) {
                gm_grid key = {gr->point[i].id, 0, 0, 0, {0, 0, 0}};
                const gm_grid *gg = r->f->ngrid
                    ? bsearch(&key, r->f->grid, (size_t)r->f->ngrid,
                              sizeof key, grid_cmp) : NULL;
                if (gg)
                    gr->point[i].cd = gg->cd;
            }
        }
    free(sp);
    free(ep);
    free(d);
    return st;
}

/* ---- entry point -------------------------------------------------------------- */

/* Everything after the file is open; r->fid valid. */
static int read_open_file(rd *r)
{
    int st;
    if ((st = inventory_walk(r, "/", 0)))
        return st;
    if (!h5_exists(r, "/NASTRAN"))
        return rd_fail(r, GMSS_E_FORMAT, "/NASTRAN",
                       "group missing: not an MSC Nastran HDF5 result file");
    if ((st = read_pvt(r)))
        return st;
    const char *required[] = {DS_DOMAINS, DS_EIGENVALUE, DS_EIGENVECTOR};
    /* a file of result sets only (no modes): read when asked for */
    if (r->o->want_results && h5_exists(r, DS_DOMAINS)
        && (!h5_exists(r, DS_EIGENVALUE) || !h5_exists(r, DS_EIGENVECTOR))) {
        if ((st = read_grids(r)) || (st = read_results(r)))
            return st;
        if (r->f->results && r->f->results->nset > 0)
            return GMSS_OK;
    }
    for (size_t i = 0; i < 3; i++)
        if (!h5_exists(r, required[i]))
            return rd_fail(r, GMSS_E_FORMAT, required[i],
                           "dataset missing (an MSC SOL 103 result file "
                           "written with MDLPRM,HDF5 has it)");
    dom *dm = NULL;
    eig *ev = NULL;
    int64_t ndom = 0, nev = 0;
    if ((st = read_domains(r, &dm, &ndom)))
        return st;
    if ((st = read_eigenvalues(r, dm, ndom, &ev, &nev)))
        goto done;
    if ((st = read_grids(r)))
        goto done;
    if ((st = read_modesets(r, dm, ndom, ev, nev)))
        goto done;
    if (r->o->want_elements) {
        if ((st = read_element_group(r, GR_FORCE, GM_RES_FORCE, dm, ndom)))
            goto done;
        if ((st = read_element_group(r, GR_STRESS, GM_RES_STRESS, dm, ndom)))
            goto done;
    }
    if (r->o->want_results)
        st = read_results(r);
done:
    free(dm);
    free(ev);
    return st;
}

/* Serialises gmss's use of HDF5 (reader and writer): no gmss thread is
 * inside HDF5 when the reader forks its checking child, so the child never
 * inherits HDF5's lock held by a thread that does not exist there. */
static pthread_mutex_t h5_lock = PTHREAD_MUTEX_INITIALIZER;

void gm_h5_lock(void)
{
    pthread_mutex_lock(&h5_lock);
}

void gm_h5_unlock(void)
{
    pthread_mutex_unlock(&h5_lock);
}

/* The read itself, in whichever process runs it. */
static int read_here(const char *path, int64_t size, const gm_read_opts *o,
                     gm_file *out, gm_err *e)
{
    snprintf(out->path, sizeof out->path, "%s", path);
    snprintf(out->format, sizeof out->format, "hdf5");
    snprintf(out->variant, sizeof out->variant, "MSC");
    out->big_endian = -1;
    out->word_bytes = 0;

    /* HDF5 would print its error stack on stderr: switch that off for this
     * thread for the duration of the call, restore it afterwards.  The
     * messages are taken from the stack with H5Ewalk2 instead. */
    H5E_auto2_t old_fn = NULL;
    void *old_data = NULL;
    H5Eget_auto2(H5E_DEFAULT, &old_fn, &old_data);
    H5Eset_auto2(H5E_DEFAULT, NULL, NULL);

    int st;
    rd r = {path, size, -1, 0, o, out, e};
    r.fid = H5Fopen(path, H5F_ACC_RDONLY, H5P_DEFAULT);
    if (r.fid < 0)
        st = h5_fail(&r, GMSS_E_FORMAT, "superblock",
                     "cannot open as HDF5 (damaged or truncated?)");
    else
        st = read_open_file(&r);
    if (r.fid >= 0 && H5Fclose(r.fid) < 0 && st == GMSS_OK)
        st = h5_fail(&r, GMSS_E_FORMAT, "close", "cannot close the file");
    H5Eclear2(H5E_DEFAULT);
    H5Eset_auto2(H5E_DEFAULT, old_fn, old_data);
    return st;
}

typedef struct check_ctx {
    const char *path;
    int64_t size;
    const gm_read_opts *o;
} check_ctx;

/* Runs in the checking child: the same read, with the host's log callback
 * left out (notices are reported by the parent's read). */
static int check_read(void *p)
{
    const check_ctx *c = p;
    gm_read_opts o = *c->o;
    o.log.fn = NULL;
    o.log.user = NULL;
    gm_file f;
    gm_file_init(&f);
    gm_err e;
    gm_err_clear(&e);
    int st = read_here(c->path, c->size, &o, &f, &e);
    gm_file_free(&f);
    return st;
}

int gm_h5msc_isolated(void)
{
    const char *v = getenv("GMSS_HDF5_ISOLATE");
    return !(v && strcmp(v, "0") == 0);
}

int gm_h5msc_read(const char *path, const gm_read_opts *o, gm_file *out,
                  gm_err *e)
{
    if (!out)
        return gm_err_set(e, GMSS_E_ARG, "gm_h5msc_read: out is NULL");
    gm_file_init(out);
    if (!path)
        return gm_err_set(e, GMSS_E_ARG, "gm_h5msc_read: path is NULL");
    gm_err local;
    if (!e)
        e = &local;
    gm_err_clear(e);
    gm_read_opts defaults;
    if (!o) {
        gm_read_opts_default(&defaults);
        o = &defaults;
    }

    /* existence, emptiness and signature, before HDF5 sees the file */
    gm_map map;
    int st = gm_map_open(&map, path, e);
    if (st)
        return st;
    int64_t size = map.size;
    int sig = gm_h5msc_sniff(map.p, map.size);
    gm_map_close(&map);
    if (size == 0)
        return gm_err_set(e, GMSS_E_FORMAT, "%s: empty file, not HDF5", path);
    if (!sig)
        return gm_err_set(e, GMSS_E_FORMAT,
                          "%s: not an HDF5 file (no HDF5 signature at byte "
                          "0, 512, 1024, ...)", path);

    gm_h5_lock();
    if (gm_h5msc_isolated()) {
        /* The same read in a child first: HDF5 itself can crash on a
         * damaged file (doc/bad-inputs.md, finding 7). */
        check_ctx c = {path, size, o};
        unsigned limit = H5MSC_CHECK_SECONDS
                         + (unsigned)(size / H5MSC_CHECK_BYTES_PER_SECOND);
        gm_isolate_result ir = gm_isolate_run(check_read, &c, "libhdf5",
                                              limit);
        char how[160];
        gm_isolate_describe(&ir, "libhdf5", how, sizeof how);
        switch (ir.end) {
        case GM_ISOLATE_RETURNED:
            break; /* the parent's read gives the same status and message */
        case GM_ISOLATE_LIBCRASH:
            gm_h5_unlock();
            return gm_err_set(e, GMSS_E_FORMAT,
                              "%s: the HDF5 library %s while reading this "
                              "file in gmss's checking process (the calling "
                              "process is unaffected): the file's internal "
                              "structure is damaged; nothing was read", path,
                              how);
        case GM_ISOLATE_CRASH:
            gm_h5_unlock();
            return gm_err_set(e, GMSS_E_INTERNAL,
                              "%s: gmss's HDF5 reader %s in its checking "
                              "process (the calling process is unaffected); "
                              "this is a gmss bug: please report it with the "
                              "file", path, how);
        case GM_ISOLATE_TIMEOUT:
            gm_h5_unlock();
            return gm_err_set(e, GMSS_E_LIMIT,
                              "%s: gmss's checking read %s (%u s); another "
                              "thread of the calling program using HDF5 at "
                              "the same time can cause this: set "
                              "GMSS_HDF5_ISOLATE=0 to read without the check",
                              path, how, limit);
        case GM_ISOLATE_UNKNOWN:
        case GM_ISOLATE_STALLED:
        default:
            /* cannot tell (SIGCHLD ignored), or the child blocked on a lock
             * another thread held at the fork: read here, unchecked.  Said
             * in the log only: it is an event of this process, not a fact
             * of the file (the file's notices stay the same). */
            gm_logf(&o->log, GMSS_LOG_WARNING,
                    "%s: HDF5 checking process %s; read in this process "
                    "without the check", path, how);
            break;
        }
    }
    st = read_here(path, size, o, out, e);
    gm_h5_unlock();
    if (st != GMSS_OK)
        gm_file_free(out);
    return st;
}
