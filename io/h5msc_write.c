/* h5msc_write.c — MSC-layout HDF5 writer and the /GMSS group; see
 * h5msc_write.h.
 *
 * Reading order:
 *   1. a generic compound-table writer (fields by name, 8-byte slots in
 *      memory, MSC's file types, chunked + deflate, "version" attribute)
 *      and the /INDEX twin of a result table;
 *   2. the /GMSS group: arrays and texts;
 *   3. MSC tables: DOMAINS, GRID / SPOINT / EPOINT, nodal tables, element
 *      tables through gm_elem_map;
 *   4. entry points (atomic output through gm_outfile).
 */
#define _DEFAULT_SOURCE 1 /* write, ssize_t */

#include "h5msc_write.h"

#include <errno.h>
#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "h5msc.h"
#include "h5xfer.h"
#include "op2_write.h"

#define H5W_SCHEMA 20200          /* file attribute SCHEMA, DOMAINS version */
#define H5W_VERSION_NODAL 1       /* EIGENVECTOR / nodal tables */
#define H5W_CHUNK_BYTES (1 << 20) /* chunk target size */
#define H5W_MAX_FIELDS 64
/* files estimated below this are built in memory (see hw_image_out) */
#define H5W_CORE_MAX ((int64_t)512 << 20)

enum { F_INT = 1, F_REAL = 2, F_STR4 = 3 };

typedef struct h5fld {
    char name[GM_NAME_MAX];
    int kind;
    int count;                    /* 1 scalar, else array length */
} h5fld;

typedef struct hw {
    hid_t fid;
    const char *path;
    gm_err *e;
    int deflate;
    gm_log log;
    int status;
    int allow_no_bound;      /* result sets: NaN allowed where no bound */
    char *nobound;           /* "DATASET FIELD\n" lines of such fields */
    size_t nobound_len;
} hw;

/* Note field of dataset dpath as one that has no bound. */
static void hw_note_no_bound(hw *w, const char *dpath, const char *field)
{
    size_t add = strlen(dpath) + strlen(field) + 3;
    char *p = realloc(w->nobound, w->nobound_len + add);
    if (!p) {
        w->status = gm_err_set(w->e, GMSS_E_NOMEM, "out of memory");
        return;
    }
    w->nobound = p;
    w->nobound_len += (size_t)snprintf(p + w->nobound_len, add, "%s %s\n",
                                       dpath, field);
}

static int hw_fail(hw *w, int status, const char *fmt, ...)
#if defined(__GNUC__)
    __attribute__((format(printf, 3, 4)))
#endif
    ;

static int hw_fail(hw *w, int status, const char *fmt, ...)
{
    if (w->status)
        return w->status;
    char msg[GM_ERR_MSG_MAX];
    va_list ap;
    va_start(ap, fmt);
    vsnprintf(msg, sizeof msg, fmt, ap);
    va_end(ap);
    w->status = gm_err_set(w->e, status, "write %s: %s", w->path, msg);
    return w->status;
}

/* ---- 1. compound tables -------------------------------------------------- */

static int nslot(const h5fld *f, int nf)
{
    int n = 0;
    for (int i = 0; i < nf; i++)
        n += f[i].count;
    return n;
}

/* memory (8-byte slots) or file (MSC types, packed) compound type */
static hid_t make_type(const h5fld *f, int nf, int memory)
{
    hid_t mt[H5W_MAX_FIELDS];
    size_t sz[H5W_MAX_FIELDS], total = 0;
    for (int i = 0; i < nf; i++) {
        hid_t base;
        if (f[i].kind == F_STR4) {
            base = H5Tcopy(H5T_C_S1);
            H5Tset_size(base, 4);
            H5Tset_strpad(base, H5T_STR_NULLPAD);
        } else if (f[i].kind == F_INT) {
            base = H5Tcopy(memory ? H5T_NATIVE_INT64 : H5T_STD_I64LE);
        } else {
            base = H5Tcopy(memory ? H5T_NATIVE_DOUBLE : H5T_IEEE_F64LE);
        }
        if (f[i].count > 1) {
            hsize_t d = (hsize_t)f[i].count;
            mt[i] = H5Tarray_create2(base, 1, &d);
            H5Tclose(base);
        } else {
            mt[i] = base;
        }
        /* memory: every scalar in an 8-byte slot (strings too) */
        sz[i] = memory ? (size_t)f[i].count * 8 : H5Tget_size(mt[i]);
        total += sz[i];
    }
    hid_t ct = H5Tcreate(H5T_COMPOUND, total);
    size_t off = 0;
    for (int i = 0; i < nf; i++) {
        H5Tinsert(ct, f[i].name, off, mt[i]);
        off += sz[i];
        H5Tclose(mt[i]);
    }
    return ct;
}

static int attr_i64(hid_t obj, const char *name, int64_t v)
{
    hsize_t one = 1;
    hid_t sp = H5Screate_simple(1, &one, NULL);
    hid_t a = H5Acreate2(obj, name, H5T_STD_I64LE, sp, H5P_DEFAULT,
                         H5P_DEFAULT);
    int rc = a < 0 || H5Awrite(a, H5T_NATIVE_INT64, &v) < 0;
    if (a >= 0)
        H5Aclose(a);
    H5Sclose(sp);
    return rc ? -1 : 0;
}

static int attr_str(hid_t obj, const char *name, const char *v)
{
    hid_t t = H5Tcopy(H5T_C_S1);
    size_t n = strlen(v);
    H5Tset_size(t, n ? n : 1);
    H5Tset_strpad(t, H5T_STR_NULLTERM);
    H5Tset_cset(t, H5T_CSET_UTF8);
    hid_t sp = H5Screate(H5S_SCALAR);
    hid_t a = H5Acreate2(obj, name, t, sp, H5P_DEFAULT, H5P_DEFAULT);
    int rc = a < 0 || H5Awrite(a, t, n ? v : "") < 0;
    if (a >= 0)
        H5Aclose(a);
    H5Sclose(sp);
    H5Tclose(t);
    return rc ? -1 : 0;
}

static hid_t lcpl_create(void)
{
    hid_t l = H5Pcreate(H5P_LINK_CREATE);
    H5Pset_create_intermediate_group(l, 1);
    return l;
}

/* Write nrow rows (buf: nrow x nslot 8-byte slots) to dpath. */
static int hw_table(hw *w, const char *dpath, const h5fld *f, int nf,
                    int64_t nrow, const unsigned char *buf, int64_t version)
{
    if (w->status || nrow <= 0)
        return w->status;
    hid_t ft = make_type(f, nf, 0), mt = make_type(f, nf, 1);
    size_t rowbytes = H5Tget_size(ft);
    hsize_t dims = (hsize_t)nrow, maxd = H5S_UNLIMITED;
    hsize_t chunk = (hsize_t)(H5W_CHUNK_BYTES / (rowbytes ? rowbytes : 1));
    if (chunk < 1)
        chunk = 1;
    if (chunk > dims)
        chunk = dims;
    hid_t sp = H5Screate_simple(1, &dims, &maxd);
    hid_t lcpl = lcpl_create();
    hid_t dcpl = H5Pcreate(H5P_DATASET_CREATE);
    H5Pset_chunk(dcpl, 1, &chunk);
    if (w->deflate > 0)
        H5Pset_deflate(dcpl, (unsigned)w->deflate);
    hid_t d = H5Dcreate2(w->fid, dpath, ft, sp, lcpl, dcpl, H5P_DEFAULT);
    if (d < 0)
        hw_fail(w, GMSS_E_IO, "%s: cannot create the dataset", dpath);
    else if (gm_h5_write_rows(d, mt, ft, (size_t)nrow, buf) < 0)
        hw_fail(w, GMSS_E_IO, "%s: writing %lld rows failed", dpath,
                (long long)nrow);
    else if (attr_i64(d, "version", version))
        hw_fail(w, GMSS_E_IO, "%s: cannot write attribute version", dpath);
    if (d >= 0)
        H5Dclose(d);
    H5Pclose(dcpl);
    H5Pclose(lcpl);
    H5Sclose(sp);
    H5Tclose(mt);
    H5Tclose(ft);
    return w->status;
}

/* /INDEX twin: runs of equal DOMAIN_ID (slot dom_slot of each row). */
static int hw_index(hw *w, const char *dpath, int64_t nrow, int ns,
                    const unsigned char *buf, int dom_slot)
{
    if (w->status || nrow <= 0)
        return w->status;
    int64_t nrun = 0;
    int64_t *run = malloc((size_t)nrow * 3 * sizeof(int64_t));
    if (!run)
        return hw_fail(w, GMSS_E_NOMEM, "%s: out of memory", dpath);
    for (int64_t r = 0; r < nrow; r++) {
        int64_t dom;
        memcpy(&dom, buf + ((size_t)r * (size_t)ns + (size_t)dom_slot) * 8, 8);
        if (nrun > 0 && run[3 * (nrun - 1)] == dom) {
            run[3 * (nrun - 1) + 2]++;
            continue;
        }
        run[3 * nrun] = dom;
        run[3 * nrun + 1] = r;
        run[3 * nrun + 2] = 1;
        nrun++;
    }
    static const h5fld fi[3] = { { "DOMAIN_ID", F_INT, 1 },
                                 { "POSITION", F_INT, 1 },
                                 { "LENGTH", F_INT, 1 } };
    hid_t ft = make_type(fi, 3, 0), mt = make_type(fi, 3, 1);
    hsize_t dims = (hsize_t)nrun;
    hid_t sp = H5Screate_simple(1, &dims, NULL);
    hid_t lcpl = lcpl_create();
    char ipath[300];
    snprintf(ipath, sizeof ipath, "/INDEX%s", dpath);
    hid_t d = H5Dcreate2(w->fid, ipath, ft, sp, lcpl, H5P_DEFAULT,
                         H5P_DEFAULT);
    if (d < 0 || gm_h5_write_rows(d, mt, ft, (size_t)nrun, run) < 0)
        hw_fail(w, GMSS_E_IO, "%s: cannot write the index", ipath);
    if (d >= 0)
        H5Dclose(d);
    H5Pclose(lcpl);
    H5Sclose(sp);
    H5Tclose(mt);
    H5Tclose(ft);
    free(run);
    return w->status;
}

static void slot_i(unsigned char *p, int64_t v)
{
    memcpy(p, &v, 8);
}

static void slot_d(unsigned char *p, double v)
{
    memcpy(p, &v, 8);
}

/* ---- 2. /GMSS ------------------------------------------------------------ */

static int gmss_path_ok(const char *p)
{
    return p && strncmp(p, "/GMSS/", 6) == 0 && p[6] && !strstr(p, "//");
}

/* /GMSS with creator / layout attributes, once. */
static int gmss_root(hid_t file, gm_err *e)
{
    htri_t ex = H5Lexists(file, "/GMSS", H5P_DEFAULT);
    if (ex > 0)
        return GMSS_OK;
    hid_t g = H5Gcreate2(file, "/GMSS", H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
    if (g < 0)
        return gm_err_set(e, GMSS_E_IO, "/GMSS: cannot create the group");
    int bad = attr_str(g, "creator", "gmss") || attr_str(g, "layout", "1");
    H5Gclose(g);
    if (bad)
        return gm_err_set(e, GMSS_E_IO, "/GMSS: cannot write attributes");
    return GMSS_OK;
}

int h5_gmss_group_write(hid_t file, const gm_h5_array *a, int32_t n,
                        gm_err *e)
{
    if (n > 0 && !a)
        return gm_err_set(e, GMSS_E_ARG, "h5_gmss_group_write: arrays NULL");
    H5E_auto2_t old_fn = NULL;
    void *old_data = NULL;
    H5Eget_auto2(H5E_DEFAULT, &old_fn, &old_data);
    H5Eset_auto2(H5E_DEFAULT, NULL, NULL);
    int rc = n > 0 ? gmss_root(file, e) : GMSS_OK;
    for (int32_t i = 0; !rc && i < n; i++) {
        const gm_h5_array *x = &a[i];
        if (!gmss_path_ok(x->path)) {
            rc = gm_err_set(e, GMSS_E_ARG, "gmss array %d: path '%s' is not "
                            "under /GMSS/", (int)i, x->path ? x->path : "");
            break;
        }
        if (x->rank < 0 || x->rank > GM_H5_MAX_RANK
            || (x->rank > 0 && !x->dims)) {
            rc = gm_err_set(e, GMSS_E_ARG, "%s: rank %d", x->path,
                            (int)x->rank);
            break;
        }
        hsize_t d[GM_H5_MAX_RANK];
        double count = 1;
        for (int k = 0; k < x->rank; k++) {
            if (x->dims[k] < 0) {
                rc = gm_err_set(e, GMSS_E_ARG, "%s: dimension %d is %lld",
                                x->path, k, (long long)x->dims[k]);
                break;
            }
            d[k] = (hsize_t)x->dims[k];
            count *= (double)x->dims[k];
        }
        if (rc)
            break;
        if (count > 0 && !x->data) {
            rc = gm_err_set(e, GMSS_E_ARG, "%s: data NULL", x->path);
            break;
        }
        for (int32_t k = 0; k < x->nattr; k++)
            if (!x->attr_name || !x->attr_name[k] || !x->attr_value
                || !x->attr_value[k]) {
                rc = gm_err_set(e, GMSS_E_ARG, "%s: attribute %d NULL",
                                x->path, (int)k);
                break;
            }
        if (rc)
            break;
        hid_t sp = x->rank ? H5Screate_simple(x->rank, d, NULL)
                           : H5Screate(H5S_SCALAR);
        hid_t lcpl = lcpl_create();
        hid_t ds = H5Dcreate2(file, x->path, H5T_IEEE_F64LE, sp, lcpl,
                              H5P_DEFAULT, H5P_DEFAULT);
        int bad = ds < 0;
        if (!bad && count > 0)
            bad = H5Dwrite(ds, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL,
                           H5P_DEFAULT, x->data) < 0;
        if (!bad && x->units)
            bad = attr_str(ds, "units", x->units);
        if (!bad && x->description)
            bad = attr_str(ds, "description", x->description);
        for (int32_t k = 0; !bad && k < x->nattr; k++)
            bad = attr_str(ds, x->attr_name[k], x->attr_value[k]);
        if (ds >= 0)
            H5Dclose(ds);
        H5Pclose(lcpl);
        H5Sclose(sp);
        if (bad)
            rc = gm_err_set(e, GMSS_E_IO, "%s: HDF5 could not write the array "
                            "or its attributes (does the path exist "
                            "already?)", x->path);
    }
    H5Eclear2(H5E_DEFAULT);
    H5Eset_auto2(H5E_DEFAULT, old_fn, old_data);
    return rc;
}

int h5_gmss_text_write(hid_t file, const gm_h5_text *t, gm_err *e)
{
    if (!t || !gmss_path_ok(t->path) || !t->text)
        return gm_err_set(e, GMSS_E_ARG, "gmss text: path '%s' not under "
                          "/GMSS/ or text NULL",
                          t && t->path ? t->path : "");
    H5E_auto2_t old_fn = NULL;
    void *old_data = NULL;
    H5Eget_auto2(H5E_DEFAULT, &old_fn, &old_data);
    H5Eset_auto2(H5E_DEFAULT, NULL, NULL);
    int rc = gmss_root(file, e);
    if (!rc) {
        hid_t ty = H5Tcopy(H5T_C_S1);
        H5Tset_size(ty, H5T_VARIABLE);
        H5Tset_cset(ty, H5T_CSET_UTF8);
        hid_t sp = H5Screate(H5S_SCALAR);
        hid_t lcpl = lcpl_create();
        hid_t ds = H5Dcreate2(file, t->path, ty, sp, lcpl, H5P_DEFAULT,
                              H5P_DEFAULT);
        const char *txt = t->text;
        int bad = ds < 0
                  || H5Dwrite(ds, ty, H5S_ALL, H5S_ALL, H5P_DEFAULT, &txt) < 0;
        if (!bad && t->description)
            bad = attr_str(ds, "description", t->description);
        if (ds >= 0)
            H5Dclose(ds);
        H5Pclose(lcpl);
        H5Sclose(sp);
        H5Tclose(ty);
        if (bad)
            rc = gm_err_set(e, GMSS_E_IO, "%s: HDF5 could not write the text",
                            t->path);
    }
    H5Eclear2(H5E_DEFAULT);
    H5Eset_auto2(H5E_DEFAULT, old_fn, old_data);
    return rc;
}

/* ---- 3. MSC tables -------------------------------------------------------- */

static const h5fld f_domains[] = {
    { "ID", F_INT, 1 }, { "SUBCASE", F_INT, 1 }, { "STEP", F_INT, 1 },
    { "ANALYSIS", F_INT, 1 }, { "TIME_FREQ_EIGR", F_REAL, 1 },
    { "EIGI", F_REAL, 1 }, { "MODE", F_INT, 1 }, { "DESIGN_CYCLE", F_INT, 1 },
    { "RANDOM", F_INT, 1 }, { "SE", F_INT, 1 }, { "AFPM", F_INT, 1 },
    { "TRMC", F_INT, 1 }, { "INSTANCE", F_INT, 1 }, { "MODULE", F_INT, 1 },
    { "SUBSTEP", F_INT, 1 }, { "IMPFID", F_INT, 1 } };
static const h5fld f_nodal[] = {
    { "ID", F_INT, 1 }, { "X", F_REAL, 1 }, { "Y", F_REAL, 1 },
    { "Z", F_REAL, 1 }, { "RX", F_REAL, 1 }, { "RY", F_REAL, 1 },
    { "RZ", F_REAL, 1 }, { "DOMAIN_ID", F_INT, 1 } };
static const h5fld f_grid[] = {
    { "ID", F_INT, 1 }, { "CP", F_INT, 1 }, { "X", F_REAL, 3 },
    { "CD", F_INT, 1 }, { "PS", F_INT, 1 }, { "SEID", F_INT, 1 },
    { "DOMAIN_ID", F_INT, 1 } };
static const h5fld f_point[] = { { "ID", F_INT, 1 }, { "DOMAIN_ID", F_INT, 1 } };
static const h5fld f_eigenvalue[] = {
    { "MODE", F_INT, 1 }, { "ORDER", F_INT, 1 }, { "EIGEN", F_REAL, 1 },
    { "OMEGA", F_REAL, 1 }, { "FREQ", F_REAL, 1 }, { "MASS", F_REAL, 1 },
    { "STIFF", F_REAL, 1 }, { "RESFLG", F_INT, 1 }, { "FLDFLG", F_INT, 1 },
    { "DOMAIN_ID", F_INT, 1 } };

#define NF(a) ((int)(sizeof a / sizeof a[0]))
#define NDOMF 16

typedef struct dom {
    int64_t id, subcase, analysis, mode;
    double eigr;
} dom;

static int hw_domains(hw *w, const dom *d, int64_t n)
{
    unsigned char *b = calloc((size_t)(n > 0 ? n : 1), NDOMF * 8);
    if (!b)
        return hw_fail(w, GMSS_E_NOMEM, "DOMAINS: out of memory");
    for (int64_t i = 0; i < n; i++) {
        unsigned char *p = b + (size_t)i * NDOMF * 8;
        slot_i(p, d[i].id);
        slot_i(p + 8, d[i].subcase);
        slot_i(p + 24, d[i].analysis);
        slot_d(p + 32, d[i].eigr);
        slot_d(p + 40, 0.0);
        slot_i(p + 48, d[i].mode);
    }
    hw_table(w, "/NASTRAN/RESULT/DOMAINS", f_domains, NF(f_domains), n, b,
             H5W_SCHEMA);
    free(b);
    return w->status;
}

static int hw_check(hw *w, double v, const char *what, long long a,
                    long long b, const char *field)
{
    if (isfinite(v))
        return GMSS_OK;
    return hw_fail(w, GMSS_E_ARG, "%s %lld %lld %s is %s", what, a, b, field,
                   isnan(v) ? "NaN" : "infinite");
}

static int hw_grids(hw *w, const gm_grid *g, int32_t ng)
{
    if (ng <= 0)
        return w->status;
    unsigned char *b = calloc((size_t)ng, 9 * 8);
    if (!b)
        return hw_fail(w, GMSS_E_NOMEM, "GRID: out of memory");
    for (int32_t i = 0; i < ng && !w->status; i++) {
        unsigned char *p = b + (size_t)i * 72;
        slot_i(p, g[i].id);
        slot_i(p + 8, g[i].cp);
        for (int c = 0; c < 3; c++) {
            hw_check(w, g[i].x[c], "GRID", g[i].id, c + 1, "X");
            slot_d(p + 16 + 8 * c, g[i].x[c]);
        }
        slot_i(p + 40, g[i].cd < 0 ? 0 : g[i].cd);
        slot_i(p + 48, g[i].ps);
        slot_i(p + 56, 0);
        slot_i(p + 64, 1);
    }
    hw_table(w, "/NASTRAN/INPUT/NODE/GRID", f_grid, NF(f_grid), ng, b, 0);
    free(b);
    return w->status;
}

/* SPOINT / EPOINT datasets from the scalar / extra points of point lists
 * (duplicates across lists written once). */
typedef struct plist {
    const gm_point *p;
    int32_t n;
} plist;

static int i64_cmp(const void *a, const void *b)
{
    int64_t x = *(const int64_t *)a, y = *(const int64_t *)b;
    return (x > y) - (x < y);
}

static int hw_points(hw *w, const plist *pl, int32_t npl, int kind,
                     const char *dpath)
{
    int64_t n = 0;
    for (int32_t l = 0; l < npl; l++)
        for (int32_t i = 0; i < pl[l].n; i++)
            n += pl[l].p[i].kind == kind;
    if (n == 0 || w->status)
        return w->status;
    int64_t *id = malloc((size_t)n * sizeof *id);
    unsigned char *b = calloc((size_t)n, 16);
    if (!id || !b) {
        free(id);
        free(b);
        return hw_fail(w, GMSS_E_NOMEM, "%s: out of memory", dpath);
    }
    int64_t k = 0;
    for (int32_t l = 0; l < npl; l++)
        for (int32_t i = 0; i < pl[l].n; i++)
            if (pl[l].p[i].kind == kind)
                id[k++] = pl[l].p[i].id;
    qsort(id, (size_t)n, sizeof *id, i64_cmp);
    int64_t m = 0;
    for (int64_t i = 0; i < n; i++)
        if (m == 0 || id[i] != id[m - 1])
            id[m++] = id[i];
    for (int64_t i = 0; i < m; i++) {
        slot_i(b + 16 * i, id[i]);
        slot_i(b + 16 * i + 8, 1);
    }
    hw_table(w, dpath, f_point, NF(f_point), m, b, 0);
    free(id);
    free(b);
    return w->status;
}

/* A nodal table: n blocks (points, values [np][6], domain). */
typedef struct nblock {
    const gm_point *pt;
    int32_t np;
    const double *v;
    const float *v32;   /* instead of v: single-precision shapes */
    int64_t domain;
    int32_t subcase, mode;
} nblock;

static int hw_nodal(hw *w, const char *dpath, const nblock *bl, int64_t nbl,
                    const char *what)
{
    int64_t nrow = 0;
    for (int64_t i = 0; i < nbl; i++)
        nrow += bl[i].np;
    if (nrow == 0 || w->status)
        return w->status;
    static const char *const fn[6] = { "X", "Y", "Z", "RX", "RY", "RZ" };
    unsigned char *b = calloc((size_t)nrow, 64);
    if (!b)
        return hw_fail(w, GMSS_E_NOMEM, "%s: out of memory", dpath);
    int64_t r = 0;
    for (int64_t i = 0; i < nbl && !w->status; i++)
        for (int32_t p = 0; p < bl[i].np && !w->status; p++, r++) {
            unsigned char *q = b + (size_t)r * 64;
            if (p > 0 && bl[i].pt[p].id <= bl[i].pt[p - 1].id)
                hw_fail(w, GMSS_E_ARG, "%s subcase %d: point %d not ascending",
                        what, (int)bl[i].subcase, (int)bl[i].pt[p].id);
            slot_i(q, bl[i].pt[p].id);
            for (int c = 0; c < 6; c++) {
                size_t at = (size_t)p * 6 + (size_t)c;
                double x = bl[i].v ? bl[i].v[at] : (double)bl[i].v32[at];
                hw_check(w, x, what, bl[i].subcase, bl[i].pt[p].id, fn[c]);
                slot_d(q + 8 + 8 * c, x);
            }
            slot_i(q + 56, bl[i].domain);
        }
    hw_table(w, dpath, f_nodal, NF(f_nodal), nrow, b, H5W_VERSION_NODAL);
    hw_index(w, dpath, nrow, 8, b, 7);
    free(b);
    return w->status;
}

/* Fields of the MSC element dataset for layout L. */
static int elem_fields(const gm_elem_layout *L, h5fld *f, int *opc)
{
    int nf = 0;
    snprintf(f[nf].name, GM_NAME_MAX, "EID");
    f[nf].kind = F_INT;
    f[nf++].count = 1;
    if (L->lead) {
        snprintf(f[nf].name, GM_NAME_MAX, "TERM");
        f[nf].kind = F_STR4;
        f[nf++].count = 1;
    }
    for (int c = 0; c < L->ncomp; c++) {
        char nm[GM_NAME_MAX];
        gm_elem_word(L->h5_fields, c, nm, sizeof nm);
        if (strcmp(nm, "-") == 0)
            continue;
        snprintf(f[nf].name, GM_NAME_MAX, "%s", nm);
        f[nf].kind = c == 0 && L->grid_first ? F_INT : F_REAL;
        f[nf].count = L->nsub;
        opc[nf] = c;
        nf++;
    }
    snprintf(f[nf].name, GM_NAME_MAX, "DOMAIN_ID");
    f[nf].kind = F_INT;
    f[nf++].count = 1;
    return nf;
}

/* One element result (all its modes) as rows of one dataset block. */
typedef struct eblock {
    const gm_elemres *r;
    gm_elem_map m;
    int32_t subcase;
    const int64_t *domain;   /* [r->nmode] */
} eblock;

static int hw_elem_dataset(hw *w, const char *group, const char *name,
                           const eblock *bl, int64_t nbl)
{
    const gm_elem_layout *L = bl[0].m.L;
    h5fld f[H5W_MAX_FIELDS];
    int opc[H5W_MAX_FIELDS];
    int nf = elem_fields(L, f, opc);
    int ns = nslot(f, nf);
    int64_t nrow = 0;
    for (int64_t i = 0; i < nbl; i++)
        nrow += bl[i].m.nel * bl[i].r->nmode;
    if (nrow == 0 || w->status)
        return w->status;
    unsigned char *b = calloc((size_t)nrow, (size_t)ns * 8);
    if (!b)
        return hw_fail(w, GMSS_E_NOMEM, "%s/%s: out of memory", group, name);
    int64_t r = 0;
    int dropped = 0;
    for (int64_t i = 0; i < nbl && !w->status; i++) {
        const eblock *x = &bl[i];
        dropped |= !x->m.h5_form && nf - 2 - (L->lead != 0) < L->ncomp;
        for (int32_t k = 0; k < x->r->nmode; k++)
            for (int64_t el = 0; el < x->m.nel && !w->status; el++, r++) {
                unsigned char *q = b + (size_t)r * (size_t)ns * 8;
                int32_t eid = gm_elem_map_eid(&x->m, x->r, el);
                int s = 0;
                for (int j = 0; j < nf; j++) {
                    if (strcmp(f[j].name, "EID") == 0)
                        slot_i(q + 8 * s++, eid);
                    else if (strcmp(f[j].name, "DOMAIN_ID") == 0)
                        slot_i(q + 8 * s++, x->domain[k]);
                    else if (f[j].kind == F_STR4)
                        memcpy(q + 8 * s++, "CEN/", 4);
                    else
                        for (int st = 0; st < f[j].count; st++, s++) {
                            double v = gm_elem_map_value(&x->m, x->r, k, el,
                                                         st, opc[j]);
                            if (!(isnan(v) && w->allow_no_bound
                                  && gm_elem_map_no_bound(&x->m, x->r,
                                                          opc[j]))
                                && hw_check(w, v, x->r->etype, x->subcase, eid,
                                            f[j].name))
                                break;
                            if (f[j].kind == F_INT)
                                slot_i(q + 8 * s, (int64_t)v);
                            else
                                slot_d(q + 8 * s, v);
                        }
                }
            }
    }
    char dpath[256];
    snprintf(dpath, sizeof dpath, "/NASTRAN/RESULT/ELEMENTAL/%s/%s", group,
             name);
    for (int j = 0; w->allow_no_bound && j < nf && !w->status; j++)
        if (strcmp(f[j].name, "EID") && strcmp(f[j].name, "DOMAIN_ID")
            && f[j].kind != F_STR4
            && gm_elem_map_no_bound(&bl[0].m, bl[0].r, opc[j]))
            hw_note_no_bound(w, dpath, f[j].name);
    if (dropped)
        gm_logf(&w->log, GMSS_LOG_WARNING, "write %s: %s: MSC's layout has no "
                "field for the angle, principal and von Mises components; "
                "they are not written", w->path, dpath);
    hw_table(w, dpath, f, nf, nrow, b, 0);
    hw_index(w, dpath, nrow, ns, b, ns - 1);
    free(b);
    return w->status;
}

/* Every element dataset of the blocks: grouped by (kind, layout). */
static int hw_elements(hw *w, eblock *bl, int64_t nbl)
{
    char *done = calloc((size_t)(nbl > 0 ? nbl : 1), 1);
    eblock *sel = calloc((size_t)(nbl > 0 ? nbl : 1), sizeof *sel);
    if (!done || !sel) {
        free(done);
        free(sel);
        return hw_fail(w, GMSS_E_NOMEM, "elements: out of memory");
    }
    for (int64_t i = 0; i < nbl && !w->status; i++) {
        if (done[i])
            continue;
        int64_t n = 0;
        for (int64_t j = i; j < nbl; j++)
            if (!done[j] && bl[j].m.L == bl[i].m.L
                && bl[j].r->kind == bl[i].r->kind) {
                done[j] = 1;
                sel[n++] = bl[j];
            }
        int kind = bl[i].r->kind;
        const gm_elem_layout *L = bl[i].m.L;
        const char *group = kind == GM_RES_FORCE ? "ELEMENT_FORCE"
                            : kind == GM_RES_STRESS ? "STRESS" : "STRAIN";
        const char *name = kind == GM_RES_STRAIN && L->h5_strain
                           ? L->h5_strain : L->h5_force;
        hw_elem_dataset(w, group, name, sel, n);
    }
    free(done);
    free(sel);
    return w->status;
}

/* ---- 4. entry points ------------------------------------------------------- */

void h5msc_write_opts_default(gm_h5_write_opts *o)
{
    memset(o, 0, sizeof *o);
    o->deflate = 1;
}

typedef struct hout {
    gm_outfile of;
    H5E_auto2_t old_fn;
    void *old_data;
    int core;                 /* built in memory, written by hw_image_out */
} hout;

/* In-memory file: take its image and write it to the temporary with
 * write(2), so every disk error is ours to report (HDF5 never sees one). */
static int hw_image_out(hw *w, hout *h)
{
    if (H5Fflush(w->fid, H5F_SCOPE_GLOBAL) < 0)
        return hw_fail(w, GMSS_E_IO, "cannot flush the in-memory file");
    ssize_t n = H5Fget_file_image(w->fid, NULL, 0);
    if (n <= 0)
        return hw_fail(w, GMSS_E_IO, "cannot size the in-memory file");
    unsigned char *buf = malloc((size_t)n);
    if (!buf)
        return hw_fail(w, GMSS_E_NOMEM, "out of memory for the %lld-byte "
                       "file image", (long long)n);
    if (H5Fget_file_image(w->fid, buf, (size_t)n) != n) {
        free(buf);
        return hw_fail(w, GMSS_E_IO, "cannot take the file image");
    }
    size_t done = 0;
    while (done < (size_t)n) {
        ssize_t k = write(h->of.fd, buf + done, (size_t)n - done);
        if (k < 0 && errno == EINTR)
            continue;
        if (k <= 0) {
            int err = k < 0 ? errno : EIO;
            free(buf);
            return hw_fail(w, GMSS_E_IO, "writing %s failed after %zu of %lld "
                           "bytes: %s", h->of.tmp, done, (long long)n,
                           strerror(err));
        }
        done += (size_t)k;
    }
    free(buf);
    return GMSS_OK;
}

static int hw_open(hw *w, hout *h, const char *path,
                   const gm_h5_write_opts *o, int64_t est_bytes, gm_err *e)
{
    memset(w, 0, sizeof *w);
    w->fid = -1;
    w->path = path;
    w->e = e;
    w->deflate = o->deflate < 0 ? 0 : o->deflate > 9 ? 9 : o->deflate;
    w->log = o->log;
    int rc = gm_outfile_begin(&h->of, path, o->force, e);
    if (rc)
        return rc;
    int64_t cmax = o->core_max_bytes == 0 ? H5W_CORE_MAX : o->core_max_bytes;
    h->core = cmax > 0 && est_bytes <= cmax;
    if (!h->core)
        gm_outfile_release_fd(&h->of);
    H5Eget_auto2(H5E_DEFAULT, &h->old_fn, &h->old_data);
    H5Eset_auto2(H5E_DEFAULT, NULL, NULL);
    hid_t fapl = H5Pcreate(H5P_FILE_ACCESS);
    H5Pset_fclose_degree(fapl, H5F_CLOSE_STRONG);
    if (h->core) {
        size_t inc = est_bytes / 4 > ((int64_t)1 << 20)
                     ? (size_t)(est_bytes / 4) : (size_t)1 << 20;
        H5Pset_fapl_core(fapl, inc, 0);
    }
    w->fid = H5Fcreate(h->of.tmp, H5F_ACC_TRUNC, H5P_DEFAULT, fapl);
    H5Pclose(fapl);
    if (w->fid < 0) {
        H5Eclear2(H5E_DEFAULT);
        H5Eset_auto2(H5E_DEFAULT, h->old_fn, h->old_data);
        gm_outfile_abort(&h->of);
        return gm_err_set(e, GMSS_E_IO, "write %s: HDF5 cannot create %s",
                          path, h->of.tmp);
    }
    hid_t root = H5Gopen2(w->fid, "/", H5P_DEFAULT);
    if (root < 0 || attr_i64(root, "SCHEMA", H5W_SCHEMA))
        hw_fail(w, GMSS_E_IO, "/: cannot write attribute SCHEMA");
    if (root >= 0)
        H5Gclose(root);
    return w->status;
}

static int hw_close(hw *w, hout *h, const gm_h5_write_opts *o, int rc)
{
    if (!rc && o->ngmss > 0)
        rc = h5_gmss_group_write(w->fid, o->gmss, o->ngmss, w->e);
    for (int32_t i = 0; !rc && i < o->ntext; i++)
        rc = h5_gmss_text_write(w->fid, &o->text[i], w->e);
    if (rc && rc != w->status)
        gm_err_prefix(w->e, "write %s: ", w->path);
    if (w->fid >= 0 && h->core && !rc)
        rc = hw_image_out(w, h);
    /* HDF5 1.10.8 cannot recover from a failed H5Fclose of a disk file
     * (the id stays and a second close or library shutdown crashes): it is
     * called once; in-memory files cannot fail here */
    if (w->fid >= 0 && H5Fclose(w->fid) < 0 && !rc)
        rc = gm_err_set(w->e, GMSS_E_IO, "write %s: HDF5 could not close %s "
                        "(disk full or file size limit?)", w->path,
                        h->of.tmp);
    w->fid = -1;
    H5Eclear2(H5E_DEFAULT);
    H5Eset_auto2(H5E_DEFAULT, h->old_fn, h->old_data);
    if (rc) {
        gm_outfile_abort(&h->of);
        return rc;
    }
    return gm_outfile_commit(&h->of, w->e);
}

static int write_results(const char *path, const gm_results *r,
                        const gm_h5_write_opts *o, gm_err *e)
{
    gm_h5_write_opts def;
    if (!o) {
        h5msc_write_opts_default(&def);
        o = &def;
    }
    if (!r || (r->ngrid > 0 && !r->grid))
        return gm_err_set(e, GMSS_E_ARG, "h5msc_write_results: bad results");
    /* checks before any file exists */
    int64_t nblk = 0;
    for (int32_t s = 0; s < r->nset; s++) {
        const gm_resultset *rs = &r->set[s];
        for (int32_t t = 0; t < s; t++)
            if (r->set[t].subcase == rs->subcase)
                return gm_err_set(e, GMSS_E_ARG, "write %s: subcase %d "
                                  "appears twice", path ? path : "",
                                  (int)rs->subcase);
        for (int32_t g = 0; g < rs->ngridres; g++) {
            const gm_gridres *gr = &rs->gridres[g];
            if (gr->quantity < GM_QTY_DISPLACEMENT
                || gr->quantity > GM_QTY_ACCELERATION)
                return gm_err_set(e, GMSS_E_ARG, "write %s: subcase %d: grid "
                                  "quantity %d unknown", path ? path : "",
                                  (int)rs->subcase, (int)gr->quantity);
            if (gr->npoint > 0 && (!gr->point || !gr->value))
                return gm_err_set(e, GMSS_E_ARG, "write %s: subcase %d: NULL "
                                  "points", path ? path : "", (int)rs->subcase);
        }
        for (int32_t j = 0; j < rs->nelemres; j++) {
            const gm_elemres *er = &rs->elemres[j];
            gm_elem_map m;
            if (er->nmode != 1)
                return gm_err_set(e, GMSS_E_ARG, "write %s: subcase %d %s: "
                                  "nmode %d (result sets hold one value per "
                                  "component)", path ? path : "",
                                  (int)rs->subcase, er->etype, (int)er->nmode);
            if (er->nitem > 0 && (!er->eid || !gm_elemres_has_values(er)))
                return gm_err_set(e, GMSS_E_ARG, "write %s: subcase %d %s: "
                                  "NULL arrays", path ? path : "",
                                  (int)rs->subcase, er->etype);
            if (gm_elem_map_make(er, &m, e))
                return gm_err_prefix(e, "write %s: subcase %d: ",
                                     path ? path : "", (int)rs->subcase);
            nblk++;
        }
    }
    int64_t est = 65536 + (int64_t)r->ngrid * 72;
    for (int32_t s = 0; s < r->nset; s++) {
        for (int32_t g = 0; g < r->set[s].ngridres; g++)
            est += (int64_t)r->set[s].gridres[g].npoint * 64;
        for (int32_t j = 0; j < r->set[s].nelemres; j++)
            est += r->set[s].elemres[j].nitem
                   * (r->set[s].elemres[j].ncomp + 3) * 8;
    }
    hw w;
    hout h;
    memset(&h, 0, sizeof h);
    int rc = hw_open(&w, &h, path, o, est, e);
    if (rc && w.fid < 0)
        return rc;
    w.allow_no_bound = 1; /* NaN = no bound (op2_write.h) */
    dom *dm = calloc((size_t)(r->nset > 0 ? r->nset : 1), sizeof *dm);
    int64_t *domid = calloc((size_t)(r->nset > 0 ? r->nset : 1),
                            sizeof *domid);
    eblock *eb = calloc((size_t)(nblk > 0 ? nblk : 1), sizeof *eb);
    int64_t ngr = 0;
    for (int32_t s = 0; s < r->nset; s++)
        ngr += r->set[s].ngridres;
    nblock *nb = calloc((size_t)(ngr > 0 ? ngr : 1), sizeof *nb);
    plist *pl = calloc((size_t)(ngr > 0 ? ngr : 1), sizeof *pl);
    if (!rc && (!dm || !domid || !eb || !nb || !pl))
        rc = hw_fail(&w, GMSS_E_NOMEM, "out of memory");
    for (int32_t s = 0; !rc && s < r->nset; s++) {
        dm[s].id = s + 1;
        dm[s].subcase = r->set[s].subcase;
        dm[s].analysis = 1; /* statics */
        domid[s] = s + 1;
    }
    if (!rc)
        rc = hw_domains(&w, dm, r->nset);
    if (!rc)
        rc = hw_grids(&w, r->grid, r->ngrid);
    int64_t npl = 0;
    for (int32_t s = 0; s < r->nset && !rc; s++)
        for (int32_t g = 0; g < r->set[s].ngridres; g++)
            pl[npl++] = (plist){ r->set[s].gridres[g].point,
                                 r->set[s].gridres[g].npoint };
    if (!rc)
        rc = hw_points(&w, pl, (int32_t)npl, GM_POINT_SCALAR,
                       "/NASTRAN/INPUT/NODE/SPOINT");
    if (!rc)
        rc = hw_points(&w, pl, (int32_t)npl, GM_POINT_EXTRA,
                       "/NASTRAN/INPUT/NODE/EPOINT");
    static const char *const qpath[4] = {
        "", "/NASTRAN/RESULT/NODAL/DISPLACEMENT",
        "/NASTRAN/RESULT/NODAL/VELOCITY", "/NASTRAN/RESULT/NODAL/ACCELERATION" };
    static const char *const qname[4] = { "", "displacement", "velocity",
                                          "acceleration" };
    for (int q = GM_QTY_DISPLACEMENT; !rc && q <= GM_QTY_ACCELERATION; q++) {
        int64_t n = 0;
        for (int32_t s = 0; s < r->nset; s++)
            for (int32_t g = 0; g < r->set[s].ngridres; g++) {
                const gm_gridres *gr = &r->set[s].gridres[g];
                if (gr->quantity == q)
                    nb[n++] = (nblock){ gr->point, gr->npoint, gr->value,
                                        NULL, domid[s], r->set[s].subcase,
                                        0 };
            }
        rc = hw_nodal(&w, qpath[q], nb, n, qname[q]);
    }
    int64_t k = 0;
    for (int32_t s = 0; !rc && s < r->nset; s++)
        for (int32_t j = 0; j < r->set[s].nelemres; j++) {
            eb[k].r = &r->set[s].elemres[j];
            gm_elem_map_make(eb[k].r, &eb[k].m, e);
            eb[k].subcase = r->set[s].subcase;
            eb[k].domain = &domid[s];
            k++;
        }
    if (!rc)
        rc = hw_elements(&w, eb, k);
    /* titles: /GMSS/RESULT_SETS */
    if (!rc && r->nset > 0) {
        hid_t st = H5Tcopy(H5T_C_S1);
        H5Tset_size(st, 128);
        H5Tset_strpad(st, H5T_STR_NULLPAD);
        size_t rs = 16 + 3 * 128;
        hid_t ct = H5Tcreate(H5T_COMPOUND, rs);
        H5Tinsert(ct, "SUBCASE", 0, H5T_STD_I64LE);
        H5Tinsert(ct, "DOMAIN_ID", 8, H5T_STD_I64LE);
        H5Tinsert(ct, "TITLE", 16, st);
        H5Tinsert(ct, "SUBTITLE", 16 + 128, st);
        H5Tinsert(ct, "LABEL", 16 + 256, st);
        unsigned char *b = calloc((size_t)r->nset, rs);
        if (!b)
            rc = hw_fail(&w, GMSS_E_NOMEM, "out of memory");
        for (int32_t s = 0; b && s < r->nset; s++) {
            unsigned char *p = b + (size_t)s * rs;
            int64_t sc = r->set[s].subcase;
            memcpy(p, &sc, 8);
            memcpy(p + 8, &domid[s], 8);
            strncpy((char *)p + 16, r->set[s].title, 128);
            strncpy((char *)p + 144, r->set[s].subtitle, 128);
            strncpy((char *)p + 272, r->set[s].label, 128);
        }
        hsize_t n = (hsize_t)r->nset;
        hid_t sp = H5Screate_simple(1, &n, NULL);
        int groot = b ? gmss_root(w.fid, e) : GMSS_E_NOMEM;
        hid_t d = b && groot == GMSS_OK
                  ? H5Dcreate2(w.fid, "/GMSS/RESULT_SETS", ct, sp, H5P_DEFAULT,
                               H5P_DEFAULT, H5P_DEFAULT) : -1;
        if (!rc && (d < 0
                    || gm_h5_write_rows(d, ct, ct, (size_t)r->nset, b) < 0
                    || attr_str(d, "description", "title, subtitle and label "
                                "of every result set (subcase, domain)")))
            rc = hw_fail(&w, GMSS_E_IO, "/GMSS/RESULT_SETS: cannot write");
        if (d >= 0)
            H5Dclose(d);
        H5Sclose(sp);
        H5Tclose(ct);
        H5Tclose(st);
        free(b);
    }
    /* components without a bound, named: /GMSS/NO_BOUND */
    if (!rc && w.status)
        rc = w.status;
    if (!rc && w.nobound_len) {
        gm_h5_text t = {"/GMSS/NO_BOUND", w.nobound,
                        "element result fields that have no bound (not "
                        "linear in the modal coordinates: von Mises, "
                        "principal stresses, margins; method section 8): "
                        "their values are NaN. One line per field: dataset "
                        "path, field name"};
        rc = gmss_root(w.fid, e);
        if (!rc)
            rc = h5_gmss_text_write(w.fid, &t, e);
        if (rc)
            w.status = rc;
    }
    free(w.nobound);
    w.nobound = NULL;
    free(dm);
    free(domid);
    free(eb);
    free(nb);
    free(pl);
    return hw_close(&w, &h, o, rc);
}

static int write_modesets(const char *path, const gm_modeset *sets,
                         int32_t nset, const gm_grid *grid, int32_t ngrid,
                         const gm_h5_write_opts *o, gm_err *e)
{
    gm_h5_write_opts def;
    if (!o) {
        h5msc_write_opts_default(&def);
        o = &def;
    }
    if (nset < 0 || (nset > 0 && !sets) || ngrid < 0 || (ngrid > 0 && !grid))
        return gm_err_set(e, GMSS_E_ARG, "h5msc_write_modesets: bad arguments");
    int64_t nmode_all = 0, nblk = 0;
    for (int32_t s = 0; s < nset; s++) {
        const gm_modeset *m = &sets[s];
        for (int32_t t = 0; t < s; t++)
            if (sets[t].subcase == m->subcase)
                return gm_err_set(e, GMSS_E_ARG, "write %s: subcase %d "
                                  "appears twice", path ? path : "",
                                  (int)m->subcase);
        if (m->nmode < 0 || (m->nmode > 0 && !m->mode))
            return gm_err_set(e, GMSS_E_ARG, "write %s: subcase %d: modes",
                              path ? path : "", (int)m->subcase);
        for (int32_t k = 0; k < m->nmode; k++) {
            const gm_mode *md = &m->mode[k];
            if (!isfinite(md->eigenvalue) || !isfinite(md->radians)
                || !isfinite(md->cycles))
                return gm_err_set(e, GMSS_E_ARG, "write %s: subcase %d mode "
                                  "%d: non-finite eigenvalue", path ? path : "",
                                  (int)m->subcase, (int)md->id);
        }
        nmode_all += m->nmode;
        for (int32_t j = 0; j < m->nelemres; j++) {
            const gm_elemres *er = &m->elemres[j];
            gm_elem_map mp;
            if (er->nmode != m->nmode)
                return gm_err_set(e, GMSS_E_ARG, "write %s: subcase %d %s: "
                                  "%d modes, the set has %d", path ? path : "",
                                  (int)m->subcase, er->etype, (int)er->nmode,
                                  (int)m->nmode);
            if (er->nitem > 0 && (!er->eid || !gm_elemres_has_values(er)))
                return gm_err_set(e, GMSS_E_ARG, "write %s: subcase %d %s: "
                                  "NULL arrays", path ? path : "",
                                  (int)m->subcase, er->etype);
            if (gm_elem_map_make(er, &mp, e))
                return gm_err_prefix(e, "write %s: subcase %d: ",
                                     path ? path : "", (int)m->subcase);
            nblk++;
        }
    }
    int64_t est = 65536 + (int64_t)ngrid * 72;
    for (int32_t s = 0; s < nset; s++) {
        est += (int64_t)sets[s].nmode * (200 + (int64_t)sets[s].npoint * 64);
        for (int32_t j = 0; j < sets[s].nelemres; j++)
            est += (int64_t)sets[s].nmode * sets[s].elemres[j].nitem
                   * (sets[s].elemres[j].ncomp + 3) * 8;
    }
    hw w;
    hout h;
    memset(&h, 0, sizeof h);
    int rc = hw_open(&w, &h, path, o, est, e);
    if (rc && w.fid < 0)
        return rc;
    size_t nm = (size_t)(nmode_all > 0 ? nmode_all : 1);
    dom *dm = calloc(2 * nm, sizeof *dm);
    int64_t *resdom = calloc(nm, sizeof *resdom);
    nblock *nb = calloc(nm, sizeof *nb);
    eblock *eb = calloc((size_t)(nblk > 0 ? nblk : 1), sizeof *eb);
    plist *pl = calloc((size_t)(nset > 0 ? nset : 1), sizeof *pl);
    unsigned char *ev = calloc(nm, 10 * 8);
    if (!rc && (!dm || !resdom || !nb || !eb || !pl || !ev))
        rc = hw_fail(&w, GMSS_E_NOMEM, "out of memory");
    /* domains: summary (ANALYSIS 0) ids 1..N, results (ANALYSIS 2) N+1.. */
    int64_t at = 0, nblk_nodal = 0;
    for (int32_t s = 0; !rc && s < nset; s++) {
        const gm_modeset *m = &sets[s];
        for (int32_t k = 0; k < m->nmode; k++, at++) {
            const gm_mode *md = &m->mode[k];
            dm[at] = (dom){ at + 1, m->subcase, 0, md->id, 0.0 };
            dm[nmode_all + at] = (dom){ nmode_all + at + 1, m->subcase, 2,
                                        md->id, md->eigenvalue };
            resdom[at] = nmode_all + at + 1;
            unsigned char *p = ev + (size_t)at * 80;
            slot_i(p, md->id);
            slot_i(p + 8, md->order);
            slot_d(p + 16, md->eigenvalue);
            slot_d(p + 24, md->radians);
            slot_d(p + 32, md->cycles);
            /* unknown (a punch source has none): NaN, never 0.0 */
            slot_d(p + 40, isfinite(md->genmass) ? md->genmass : NAN);
            slot_d(p + 48, isfinite(md->genstiff) ? md->genstiff : NAN);
            slot_i(p + 72, at + 1);
            size_t k6 = (size_t)k * (size_t)m->npoint * 6;
            if (gm_modeset_has_shapes(m) && m->npoint > 0)
                nb[nblk_nodal++] = (nblock){
                    m->point, m->npoint, m->shape ? m->shape + k6 : NULL,
                    m->shape ? NULL : m->shape32 + k6, resdom[at],
                    m->subcase, md->id };
        }
        pl[s] = (plist){ m->point, m->npoint };
    }
    if (!rc)
        rc = hw_domains(&w, dm, 2 * nmode_all);
    if (!rc)
        hw_table(&w, "/NASTRAN/RESULT/SUMMARY/EIGENVALUE", f_eigenvalue,
                 NF(f_eigenvalue), nmode_all, ev, 0);
    if (!rc)
        rc = hw_index(&w, "/NASTRAN/RESULT/SUMMARY/EIGENVALUE", nmode_all, 10,
                      ev, 9);
    if (!rc)
        rc = hw_grids(&w, grid, ngrid);
    if (!rc)
        rc = hw_points(&w, pl, nset, GM_POINT_SCALAR,
                       "/NASTRAN/INPUT/NODE/SPOINT");
    if (!rc)
        rc = hw_points(&w, pl, nset, GM_POINT_EXTRA,
                       "/NASTRAN/INPUT/NODE/EPOINT");
    if (!rc)
        rc = hw_nodal(&w, "/NASTRAN/RESULT/NODAL/EIGENVECTOR", nb, nblk_nodal,
                      "eigenvector");
    int64_t k = 0, base = 0;
    for (int32_t s = 0; !rc && s < nset; s++) {
        for (int32_t j = 0; j < sets[s].nelemres; j++) {
            eb[k].r = &sets[s].elemres[j];
            gm_elem_map_make(eb[k].r, &eb[k].m, e);
            eb[k].subcase = sets[s].subcase;
            eb[k].domain = &resdom[base];
            k++;
        }
        base += sets[s].nmode;
    }
    if (!rc)
        rc = hw_elements(&w, eb, k);
    free(dm);
    free(resdom);
    free(nb);
    free(eb);
    free(pl);
    free(ev);
    return hw_close(&w, &h, o, rc);
}

/* The public writers hold gmss's HDF5 lock (gm_h5_lock, io/h5msc.h) for
 * the whole write, so the reader's checking child is never forked while a
 * gmss thread is inside HDF5. */
int h5msc_write_results(const char *path, const gm_results *r,
                        const gm_h5_write_opts *o, gm_err *e)
{
    gm_h5_lock();
    int rc = write_results(path, r, o, e);
    gm_h5_unlock();
    return rc;
}

int h5msc_write_modesets(const char *path, const gm_modeset *sets,
                         int32_t nset, const gm_grid *grid, int32_t ngrid,
                         const gm_h5_write_opts *o, gm_err *e)
{
    gm_h5_lock();
    int rc = write_modesets(path, sets, nset, grid, ngrid, o, e);
    gm_h5_unlock();
    return rc;
}
