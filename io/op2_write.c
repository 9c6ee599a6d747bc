/* op2_write.c — OP2 writer for result sets and mode sets; see op2_write.h.
 *
 * Reading order:
 *   1. atomic output (gm_outfile);
 *   2. element result layouts and the map from a gm_elemres onto one;
 *   3. the OP2 emitter: Fortran blocks, markers, records split into pieces;
 *   4. tables: file header, GEOM1, results header records, OUGV1, element
 *      tables, LAMA;
 *   5. the two entry points.
 *
 * Layout facts (word positions, table / approach / s_code values) follow
 * the MSC/NX DMAP guides as also documented by pyNastran's reader and
 * io/op2.c; no code is taken from pyNastran.
 */
#define _DEFAULT_SOURCE 1 /* fsync, link, getpid */

#include "op2_write.h"

#include <errno.h>
#include <fcntl.h>
#include <float.h>
#include <math.h>
#include <stdarg.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <time.h>
#include <unistd.h>

#include "bound.h"
#include "bytes.h"

/* ---- 1. atomic output: gm_outfile (io/outfile.c) ------------------------ */

/* ---- 2. element layouts ------------------------------------------------- */

/* Real SORT1 layouts (DMAP guide OEF / OES record 4; io/op2.c reads the
 * same) with MSC's HDF5 dataset and field names (h5dump of
 * peer-data/elements/modes_elements.h5; BUSH fields: MSC's schema says the
 * force dataset is "sameAs STRESS/BUSH"; QUAD4 centre stresses take TRIA3's
 * fields — both inferred, see doc/formats-writers.md). */
static const gm_elem_layout elem_layouts[] = {
    { 1, GM_RES_FORCE, 3, 0, 1, 2, "AF TRQ", "ROD", NULL, "AF TRQ", 0 },
    { 3, GM_RES_FORCE, 3, 0, 1, 2, "AF TRQ", "TUBE", NULL, "AF TRQ", 0 },
    { 10, GM_RES_FORCE, 3, 0, 1, 2, "AF TRQ", "CONROD", NULL, "AF TRQ", 0 },
    { 2, GM_RES_FORCE, 100, 0, 11, 9, "GRID SD BM1 BM2 TS1 TS2 AF TTRQ WTRQ",
      "BEAM", NULL, "GRID SD BM1 BM2 TS1 TS2 AF TTRQ WTRQ", 1 },
    { 34, GM_RES_FORCE, 9, 0, 1, 8, "BM1A BM2A BM1B BM2B TS1 TS2 AF TRQ",
      "BAR", NULL, "BM1A BM2A BM1B BM2B TS1 TS2 AF TRQ", 0 },
    { 11, GM_RES_FORCE, 2, 0, 1, 1, "F", "ELAS1", NULL, "F", 0 },
    { 12, GM_RES_FORCE, 2, 0, 1, 1, "F", "ELAS2", NULL, "F", 0 },
    { 13, GM_RES_FORCE, 2, 0, 1, 1, "F", "ELAS3", NULL, "F", 0 },
    { 14, GM_RES_FORCE, 2, 0, 1, 1, "F", "ELAS4", NULL, "F", 0 },
    { 102, GM_RES_FORCE, 7, 0, 1, 6, "FX FY FZ MX MY MZ", "BUSH", NULL,
      "TX TY TZ RX RY RZ", 0 },
    { 33, GM_RES_FORCE, 9, 0, 1, 8, "FX FY FXY MX MY MXY QX QY", "QUAD4",
      NULL, "MX MY MXY BMX BMY BMXY TX TY", 0 },
    { 74, GM_RES_FORCE, 9, 0, 1, 8, "FX FY FXY MX MY MXY QX QY", "TRIA3",
      NULL, "MX MY MXY BMX BMY BMXY TX TY", 0 },
    { 144, GM_RES_FORCE, 47, 1, 5, 9, "GRID FX FY FXY MX MY MXY QX QY",
      "QUAD4_CN", NULL, "GRID MX MY MXY BMX BMY BMXY TX TY", 1 },
    { 1, GM_RES_STRESS, 5, 0, 1, 4, "AX AMS TR TMS", "ROD", NULL,
      "A MSA T MST", 0 },
    { 3, GM_RES_STRESS, 5, 0, 1, 4, "AX AMS TR TMS", "TUBE", NULL,
      "AS MSA TS MST", 0 },
    { 10, GM_RES_STRESS, 5, 0, 1, 4, "AX AMS TR TMS", "CONROD", NULL,
      "A MSA T MST", 0 },
    { 2, GM_RES_STRESS, 111, 0, 11, 10,
      "GRID SD SXC SXD SXE SXF SMAX SMIN MST MSC", "BEAM", NULL,
      "GRID SD XC XD XE XF MAX MIN MST MSC", 1 },
    { 34, GM_RES_STRESS, 16, 0, 1, 15,
      "S1A S2A S3A S4A AX SMAXA SMINA MST S1B S2B S3B S4B SMAXB SMINB MSC",
      "BAR", NULL,
      "X1A X2A X3A X4A AX MAXA MINA MST X1B X2B X3B X4B MAXB MINB MSC", 0 },
    { 11, GM_RES_STRESS, 2, 0, 1, 1, "S", "ELAS1", NULL, "S", 0 },
    { 12, GM_RES_STRESS, 2, 0, 1, 1, "S", "ELAS2", NULL, "S", 0 },
    { 13, GM_RES_STRESS, 2, 0, 1, 1, "S", "ELAS3", NULL, "S", 0 },
    { 102, GM_RES_STRESS, 7, 0, 1, 6, "TX TY TZ RX RY RZ", "BUSH", NULL,
      "TX TY TZ RX RY RZ", 0 },
    { 33, GM_RES_STRESS, 17, 0, 1, 16,
      "FD1 SX1 SY1 TXY1 ANGLE1 MAJOR1 MINOR1 VONMISES1 "
      "FD2 SX2 SY2 TXY2 ANGLE2 MAJOR2 MINOR2 VONMISES2", "QUAD4", NULL,
      "FD1 X1 Y1 TXY1 - - - - FD2 X2 Y2 TXY2 - - - -", 0 },
    { 74, GM_RES_STRESS, 17, 0, 1, 16,
      "FD1 SX1 SY1 TXY1 ANGLE1 MAJOR1 MINOR1 VONMISES1 "
      "FD2 SX2 SY2 TXY2 ANGLE2 MAJOR2 MINOR2 VONMISES2", "TRIA3", NULL,
      "FD1 X1 Y1 TXY1 - - - - FD2 X2 Y2 TXY2 - - - -", 0 },
    { 144, GM_RES_STRESS, 87, 1, 5, 17,
      "GRID FD1 SX1 SY1 TXY1 ANGLE1 MAJOR1 MINOR1 VONMISES1 "
      "FD2 SX2 SY2 TXY2 ANGLE2 MAJOR2 MINOR2 VONMISES2", "QUAD_CN", NULL,
      "GRID FD1 X1 Y1 TXY1 - - - - FD2 X2 Y2 TXY2 - - - -", 1 },
};

void gm_elem_word(const char *list, int i, char *out, size_t outlen)
{
    if (outlen)
        out[0] = 0;
    const char *s = list;
    for (int k = 0; s && *s; k++) {
        while (*s == ' ')
            s++;
        const char *b = s;
        while (*s && *s != ' ')
            s++;
        if (k == i) {
            size_t n = (size_t)(s - b);
            if (n >= outlen)
                n = outlen ? outlen - 1 : 0;
            memcpy(out, b, n);
            out[n] = 0;
            return;
        }
    }
}

static int comp_index(const gm_elemres *r, const char *name)
{
    for (int32_t i = 0; i < r->ncomp; i++)
        if (strcmp(r->comp[i], name) == 0)
            return i;
    return -1;
}

int gm_elem_map_make(const gm_elemres *r, gm_elem_map *m, gm_err *e)
{
    memset(m, 0, sizeof *m);
    int kind = r->kind == GM_RES_STRAIN ? GM_RES_STRESS : r->kind;
    for (size_t i = 0; i < sizeof elem_layouts / sizeof elem_layouts[0]; i++)
        if (elem_layouts[i].etype == r->etype_code
            && elem_layouts[i].kind == kind)
            m->L = &elem_layouts[i];
    const char *kn = r->kind == GM_RES_FORCE ? "forces"
                     : r->kind == GM_RES_STRESS ? "stresses" : "strains";
    if (!m->L)
        return gm_err_set(e, GMSS_E_UNSUPPORTED, "element type %d (%s) %s: "
                          "no OP2/HDF5 layout known to the writer",
                          (int)r->etype_code, r->etype, kn);
    const gm_elem_layout *L = m->L;
    /* h5 form: every MSC field present by name with nsub values */
    int nh5 = 0, all = r->comp != NULL;
    for (int c = 0; c < L->ncomp; c++) {
        char f[GM_NAME_MAX], nm[GM_NAME_MAX + 4];
        gm_elem_word(L->h5_fields, c, f, sizeof f);
        m->src[c] = -1;
        if (strcmp(f, "-") == 0)
            continue;
        nh5++;
        if (!all)
            continue;
        if (L->nsub > 1)
            snprintf(nm, sizeof nm, "%s[0]", f);
        else
            snprintf(nm, sizeof nm, "%s", f);
        m->src[c] = comp_index(r, nm);
        if (m->src[c] < 0 || m->src[c] + L->nsub > r->ncomp)
            all = 0;
    }
    if (all && r->ncomp == nh5 * L->nsub) {
        m->h5_form = 1;
        m->nel = r->nitem;
        return GMSS_OK;
    }
    if (r->ncomp != L->ncomp)
        return gm_err_set(e, GMSS_E_UNSUPPORTED, "element type %d (%s) %s: "
                          "%d components per item fit neither the OP2 layout "
                          "(%d per sub-row) nor MSC's HDF5 fields",
                          (int)r->etype_code, r->etype, kn, (int)r->ncomp,
                          (int)L->ncomp);
    for (int c = 0; c < L->ncomp; c++)
        m->src[c] = c;
    if (r->nitem % L->nsub)
        return gm_err_set(e, GMSS_E_ARG, "element type %d (%s) %s: %lld items "
                          "are not whole elements of %d sub-rows",
                          (int)r->etype_code, r->etype, kn,
                          (long long)r->nitem, (int)L->nsub);
    m->nel = r->nitem / L->nsub;
    for (int64_t i = 0; i < r->nitem && L->nsub > 1; i++)
        if (r->eid[i] != r->eid[i - i % L->nsub]
            || (r->sub && r->sub[i] != (int32_t)(i % L->nsub)))
            return gm_err_set(e, GMSS_E_ARG, "element type %d (%s) %s: item "
                              "%lld (element %d) is not sub-row %d of element "
                              "%d", (int)r->etype_code, r->etype, kn,
                              (long long)i, (int)r->eid[i],
                              (int)(i % L->nsub),
                              (int)r->eid[i - i % L->nsub]);
    return GMSS_OK;
}

double gm_elem_map_value(const gm_elem_map *m, const gm_elemres *r, int32_t k,
                         int64_t el, int32_t s, int32_t c)
{
    const gm_elem_layout *L = m->L;
    size_t per = (size_t)r->nitem * (size_t)r->ncomp;
    size_t v = (size_t)k * per; /* mode k's first value; values read
                                   through gm_elemres_at (float storage) */
    if (m->h5_form) {
        if (m->src[c] < 0)
            return NAN;
        return gm_elemres_at(r, v + (size_t)el * (size_t)r->ncomp
                                    + (size_t)m->src[c] + (size_t)s);
    }
    return gm_elemres_at(r, v + ((size_t)el * (size_t)L->nsub + (size_t)s)
                                    * (size_t)r->ncomp + (size_t)c);
}

const double *gm_elemres_span(const gm_elemres *r, size_t i0, size_t n,
                              double *buf)
{
    if (r->value)
        return r->value + i0;
    for (size_t j = 0; j < n; j++)
        buf[j] = gm_elemres_at(r, i0 + j);
    return buf;
}

int32_t gm_elem_map_eid(const gm_elem_map *m, const gm_elemres *r, int64_t el)
{
    return r->eid[m->h5_form ? el : el * m->L->nsub];
}

/* ---- NaN policy: components that have no bound ---------------------------
 * The bound module (core/bound.c, method section 8) gives components that
 * are not linear in the modal coordinates (von Mises, principal stresses,
 * margins, ...) no bound and stores NaN for them.  The writers write those
 * NaN as they are; every other NaN or infinity stays an error.  One rule,
 * bound_comp_nonlinear(), applied to the OP2 name of the component and to
 * the result's own name for it (HDF5 field names, V1..Vn from punch). */
int gm_elem_map_no_bound(const gm_elem_map *m, const gm_elemres *r, int32_t c)
{
    char cn[GM_NAME_MAX];
    gm_elem_word(m->L->op2_comps, c, cn, sizeof cn);
    if (bound_comp_nonlinear(cn) == 1)
        return 1;
    int32_t k = m->h5_form ? m->src[c] : c;
    return r->comp && k >= 0 && k < r->ncomp
           && bound_comp_nonlinear(r->comp[k]) == 1;
}

int gm_elem_comp_no_bound(const gm_elemres *r, int32_t k)
{
    if (!r || k < 0 || k >= r->ncomp)
        return 0;
    if (r->comp && bound_comp_nonlinear(r->comp[k]) == 1)
        return 1;
    gm_elem_map m;
    gm_err e;
    gm_err_clear(&e);
    if (gm_elem_map_make(r, &m, &e))
        return 0;
    if (!m.h5_form)
        return gm_elem_map_no_bound(&m, r, k);
    for (int32_t c = 0; c < m.L->ncomp; c++)
        if (m.src[c] >= 0 && k >= m.src[c] && k < m.src[c] + m.L->nsub)
            return gm_elem_map_no_bound(&m, r, c);
    return 0;
}

/* ---- 3. the emitter ------------------------------------------------------- */

#define OW_PIECE_WORDS 16386   /* NASTRAN's Fortran record piece */
#define OW_HDR_WORDS 146
#define OW_DEVICE 1            /* device code: approach = 10 * an + 1 */
#define OW_AN_STATICS 1
#define OW_AN_MODES 2
#define OW_TC_DISP 1
#define OW_TC_SPCF 3 /* OQG1: SPC forces */
#define OW_TC_OEF 4
#define OW_TC_OES 5
#define OW_TC_LAMA 6
#define OW_TC_EIGVEC 7
#define OW_TC_VELO 10
#define OW_TC_ACCE 11
#define OW_TC_OGPWG 13
#define OW_SCODE_STRESS 1      /* von Mises, stress, fibre distance */
#define OW_SCODE_STRAIN 15     /* strain, fibre distance */
#define OW_GRID_KEY0 4501      /* GEOM1 GRID record key 4501 45 1 */
#define OW_GRID_KEY1 45
#define OW_GRID_KEY2 1
#define OW_LAMA_WIDE 7

typedef struct ow {
    FILE *fp;
    const char *path;
    gm_err *e;
    int big, wb, nx;
    int failed;              /* a write failed (errno in err) */
    int err;
    int status;              /* first error status, GMSS_OK */
    int64_t rec_left, piece_left, piece, piece_words;
    int32_t date[3];
    int skip;                /* skip_unsupported */
    int allow_no_bound;      /* result sets: NaN allowed where no bound */
    gm_log log;
    int fit_noted;           /* the "title shortened" notice given */
} ow;

static void ow_raw(ow *w, const void *p, size_t n)
{
    if (!w->failed && fwrite(p, 1, n, w->fp) != n) {
        w->failed = 1;
        w->err = errno;
    }
}

static void ow_len(ow *w, int32_t n)
{
    unsigned char b[4];
    gm_put_u32(b, (uint32_t)n, w->big);
    ow_raw(w, b, 4);
}

static void ow_word_int(ow *w, int64_t v)
{
    unsigned char b[8];
    if (w->wb == 4)
        gm_put_u32(b, (uint32_t)(int32_t)v, w->big);
    else
        gm_put_u64(b, (uint64_t)v, w->big);
    ow_raw(w, b, (size_t)w->wb);
}

static void ow_marker(ow *w, int64_t v)
{
    ow_len(w, w->wb);
    ow_word_int(w, v);
    ow_len(w, w->wb);
}

/* One word of the open record; opens and closes pieces of at most
 * piece_words words (word-count marker, then a Fortran block). */
static void ow_word(ow *w, const unsigned char *b)
{
    if (w->piece_left == 0) {
        w->piece = w->rec_left < w->piece_words ? w->rec_left : w->piece_words;
        ow_marker(w, w->piece);
        ow_len(w, (int32_t)(w->piece * w->wb));
        w->piece_left = w->piece;
    }
    ow_raw(w, b, (size_t)w->wb);
    w->piece_left--;
    w->rec_left--;
    if (w->piece_left == 0)
        ow_len(w, (int32_t)(w->piece * w->wb));
}

/* Open a record of nwords words (> 0). */
static void ow_begin(ow *w, int64_t nwords)
{
    w->rec_left = nwords;
    w->piece_left = 0;
    w->piece = 0;
}

static void ow_i(ow *w, int64_t v)
{
    unsigned char b[8];
    if (w->wb == 4)
        gm_put_u32(b, (uint32_t)(int32_t)v, w->big);
    else
        gm_put_u64(b, (uint64_t)v, w->big);
    ow_word(w, b);
}

/* A real word.  The value is checked by the caller (ow_check). */
static void ow_f(ow *w, double v)
{
    unsigned char b[8];
    if (w->wb == 4) {
        float f = (float)v;
        uint32_t u;
        memcpy(&u, &f, 4);
        gm_put_u32(b, u, w->big);
    } else {
        uint64_t u;
        memcpy(&u, &v, 8);
        gm_put_u64(b, u, w->big);
    }
    ow_word(w, b);
}

/* nwords words of text, 4 characters per word (8-byte words: 4 characters
 * and 4 blanks, the "interlaced" layout io/op2.c and pyNastran read). */
static void ow_text(ow *w, const char *s, int nwords)
{
    size_t n = s ? strlen(s) : 0;
    for (int i = 0; i < nwords; i++) {
        unsigned char b[8];
        memset(b, ' ', sizeof b);
        for (int c = 0; c < 4; c++)
            if ((size_t)(4 * i + c) < n) {
                unsigned char ch = (unsigned char)s[4 * i + c];
                b[c] = ch >= 32 && ch <= 126 ? ch : ' ';
            }
        ow_word(w, b);
    }
}

/* A table name: 2 words (MSC 64-bit files: 8 characters straight). */
static void ow_name(ow *w, const char *name)
{
    if (w->wb == 8 && !w->nx) {
        unsigned char b[16];
        memset(b, ' ', sizeof b);
        memcpy(b, name, strlen(name) < 8 ? strlen(name) : 8);
        ow_word(w, b);
        ow_word(w, b + 8);
        return;
    }
    char pad[9];
    snprintf(pad, sizeof pad, "%-8s", name);
    ow_text(w, pad, 2);
}

static int ow_fail(ow *w, int status, const char *fmt, ...)
#if defined(__GNUC__)
    __attribute__((format(printf, 3, 4)))
#endif
    ;

static int ow_fail(ow *w, int status, const char *fmt, ...)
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

/* A value must be finite and, in 4-byte-word files, within float range. */
static int ow_check(ow *w, double v, const char *what, long long a,
                    long long b, const char *comp)
{
    if (!isfinite(v))
        return ow_fail(w, GMSS_E_ARG, "%s %lld %lld %s is %s", what, a, b,
                       comp, isnan(v) ? "NaN" : "infinite");
    if (w->wb == 4 && fabs(v) > FLT_MAX)
        return ow_fail(w, GMSS_E_ARG, "%s %lld %lld %s = %g is beyond the "
                       "float32 range of a 32-bit OP2", what, a, b, comp, v);
    return GMSS_OK;
}

/* ---- 4. tables ---------------------------------------------------------- */

/* PARAM,POST,-1 header: markers 3, 7, 2 announce the date, the tape id and
 * the label blocks; then -1 and 0. */
static void ow_header(ow *w)
{
    ow_begin(w, 3);
    for (int i = 0; i < 3; i++)
        ow_i(w, w->date[i]);
    ow_begin(w, 7);
    ow_text(w, "NASTRAN FORT TAPE ID CODE - ", 7);
    ow_begin(w, 2);
    ow_text(w, w->nx ? "NX2019.2" : "XXXXXXXX", 2);
    ow_marker(w, -1);
    ow_marker(w, 0);
}

static void ow_group(ow *w, int64_t k, int flag)
{
    ow_marker(w, k);
    ow_marker(w, 1);
    ow_marker(w, flag);
}

/* name, -1, 7-word trailer, and the -2 record (name, month, day, year, 0,
 * 1: the 7-word form pyNastran reads as a subtable name and date). */
static void ow_table_begin(ow *w, const char *name, const int64_t tr[7])
{
    ow_begin(w, 2);
    ow_name(w, name);
    ow_marker(w, -1);
    ow_begin(w, 7);
    for (int i = 0; i < 7; i++)
        ow_i(w, tr[i]);
    ow_group(w, -2, 0);
    ow_begin(w, 7);
    ow_name(w, name);
    ow_i(w, w->date[0]);
    ow_i(w, w->date[1]);
    ow_i(w, w->date[2]);
    ow_i(w, 0);
    ow_i(w, 1);
}

/* "-k 1 0 0": end of the table. */
static void ow_table_end(ow *w, int64_t k)
{
    ow_group(w, k, 0);
    ow_marker(w, 0);
}

typedef struct ow_hdr {
    int64_t approach, tcode, etype, subcase, w5;
    double w6, w7;
    int64_t num_wide, s_code;
    const char *title, *subtitle, *label;
} ow_hdr;

/* TITLE, SUBTITLE and LABEL are 128 characters each in the header, but
 * MSC Nastran writes the case control's text only in the first columns and
 * uses the rest: SUBTITLE columns 68-99 hold "ADAPTIVITY INDEX=" and
 * 100-128 "SUPERELEMENT n", LABEL columns 66-128 the subcase text
 * ("SUBCASE n").  pyNastran (op2_common.py _read_title_helper /
 * read_title_helper) reads them that way and refuses a file whose
 * SUBTITLE has other text in columns 68+ or whose LABEL has more than 55
 * characters from column 66.  The writer keeps each text within MSC's
 * columns; a longer text is cut, its last three kept characters replaced
 * by "...", and a notice says so (the HDF5, punch and report keep the
 * whole text; doc/formats-writers.md). */
#define OW_TITLE_CHARS    128
#define OW_SUBTITLE_CHARS 67
#define OW_LABEL_CHARS    65

/* src (NULL = empty) into t[129], blank-padded to 128 characters, its text
 * at most width characters (cut with "..." when longer): 1 when cut. */
static int ow_fit(char t[129], const char *src, int width)
{
    const char *s = src ? src : "";
    size_t n = strlen(s);
    int cut = n > (size_t)width;
    snprintf(t, 129, "%-128.128s", "");
    if (!cut) {
        memcpy(t, s, n);
        return 0;
    }
    size_t k = (size_t)width - 3;
    while (k > 0 && ((unsigned char)s[k] & 0xC0) == 0x80)
        k--; /* not inside a UTF-8 character */
    while (k > 0 && s[k - 1] == ' ')
        k--; /* no blank before the dots */
    memcpy(t, s, k);
    memcpy(t + k, "...", 3);
    return 1;
}

/* The 146-word results header record (words 1-based): 1 approach code,
 * 2 table code, 3 element type, 4 subcase, 5 mode / load set, 6 eigenvalue,
 * 7 mode cycle, 9 format code (1 real), 10 num_wide, 11 s_code, 51-82
 * title, 83-114 subtitle, 115-146 label. */
static void ow_results_header(ow *w, const ow_hdr *h)
{
    ow_begin(w, OW_HDR_WORDS);
    ow_i(w, h->approach);
    ow_i(w, h->tcode);
    ow_i(w, h->etype);
    ow_i(w, h->subcase);
    ow_i(w, h->w5);
    ow_f(w, h->w6);
    ow_f(w, h->w7);
    ow_i(w, 0);            /* 8: random code / load set */
    ow_i(w, 1);            /* 9: format code, real */
    ow_i(w, h->num_wide);
    ow_i(w, h->s_code);    /* 11 */
    for (int i = 11; i < 50; i++)
        ow_i(w, 0);        /* 13 acoustic flag, 23 thermal: 0 */
    char t[129];
    int cut = ow_fit(t, h->title, OW_TITLE_CHARS);
    ow_text(w, t, 32);
    cut |= ow_fit(t, h->subtitle, OW_SUBTITLE_CHARS) << 1;
    ow_text(w, t, 32);
    cut |= ow_fit(t, h->label, OW_LABEL_CHARS) << 2;
    ow_text(w, t, 32);
    if (cut && !w->fit_noted) { /* one notice a file */
        w->fit_noted = 1;
        gm_logf(&w->log, GMSS_LOG_NOTICE, "write %s: subcase %lld (the "
                "first):%s%s%s shortened to the columns MSC's OP2 uses "
                "(TITLE %d, SUBTITLE %d, LABEL %d characters; '...' marks "
                "the cut)", w->path, (long long)h->subcase,
                cut & 1 ? " TITLE" : "", cut & 2 ? " SUBTITLE" : "",
                cut & 4 ? " LABEL" : "", OW_TITLE_CHARS, OW_SUBTITLE_CHARS,
                OW_LABEL_CHARS);
    }
}

/* GEOM1 with one GRID record: key 4501 45 1, then id cp x1 x2 x3 cd ps
 * seid per grid. */
static int ow_geom1(ow *w, const gm_grid *g, int32_t ng)
{
    for (int32_t i = 0; i < ng; i++)
        for (int c = 0; c < 3; c++)
            if (ow_check(w, g[i].x[c], "GRID (id, coordinate)", g[i].id, c + 1,
                         "X"))
                return w->status;
    int64_t tr[7] = { 101, 0, 0, 0, 0, 0, 0 };
    ow_begin(w, 2);
    ow_name(w, "GEOM1");
    ow_marker(w, -1);
    ow_begin(w, 7);
    for (int i = 0; i < 7; i++)
        ow_i(w, tr[i]);
    ow_group(w, -2, 0);
    ow_begin(w, 2);
    ow_name(w, "GEOM1");
    ow_group(w, -3, 0);
    ow_begin(w, 3 + (int64_t)8 * ng);
    ow_i(w, OW_GRID_KEY0);
    ow_i(w, OW_GRID_KEY1);
    ow_i(w, OW_GRID_KEY2);
    for (int32_t i = 0; i < ng; i++) {
        ow_i(w, g[i].id);
        ow_i(w, g[i].cp);
        for (int c = 0; c < 3; c++)
            ow_f(w, g[i].x[c]);
        ow_i(w, g[i].cd < 0 ? 0 : g[i].cd);
        ow_i(w, g[i].ps);
        ow_i(w, 0);
    }
    ow_table_end(w, -4);
    return w->status;
}

static const char *const ow_comp6[6] = { "T1", "T2", "T3", "R1", "R2", "R3" };

/* One OUGV1 (header, data) pair: 8 words per point, id*10+device, point
 * kind, T1..R3 (scalar points: value in T1, the rest 0). */
static void ow_points(ow *w, const gm_point *pt, int32_t np, const double *v)
{
    ow_begin(w, (int64_t)8 * np);
    for (int32_t i = 0; i < np; i++) {
        int32_t kind = pt[i].kind > 0 ? pt[i].kind : GM_POINT_GRID;
        ow_i(w, (int64_t)pt[i].id * 10 + OW_DEVICE);
        ow_i(w, kind);
        for (int c = 0; c < 6; c++)
            ow_f(w, kind == GM_POINT_GRID || c == 0 ? v[(size_t)i * 6 + c]
                                                    : 0.0);
    }
}

static int ow_check_points(ow *w, const char *what, int32_t subcase,
                           const gm_point *pt, int32_t np, const double *v)
{
    if (np > 0 && (!pt || !v))
        return ow_fail(w, GMSS_E_ARG, "%s subcase %d: points or values are "
                       "NULL", what, (int)subcase);
    for (int32_t i = 0; i < np; i++) {
        if (pt[i].id <= 0 || (i > 0 && pt[i].id <= pt[i - 1].id))
            return ow_fail(w, GMSS_E_ARG, "%s subcase %d: point %d (index %d) "
                           "is not positive and ascending", what, (int)subcase,
                           (int)pt[i].id, (int)i);
        if ((int64_t)pt[i].id * 10 + OW_DEVICE > INT32_MAX && w->wb == 4)
            return ow_fail(w, GMSS_E_ARG, "%s subcase %d: point id %d too "
                           "large for a 32-bit OP2", what, (int)subcase,
                           (int)pt[i].id);
        for (int c = 0; c < 6; c++)
            if (ow_check(w, v[(size_t)i * 6 + c], what, subcase, pt[i].id,
                         ow_comp6[c]))
                return w->status;
    }
    return GMSS_OK;
}

/* One element table (header, data) pair for mode index k of r. */
static int ow_elem_pair(ow *w, const gm_elem_map *m, const gm_elemres *r,
                        int32_t k, int64_t *krec, const ow_hdr *h0)
{
    const gm_elem_layout *L = m->L;
    /* check every value first so a refusal leaves no half record */
    for (int64_t el = 0; el < m->nel; el++) {
        int32_t eid = gm_elem_map_eid(m, r, el);
        if (eid <= 0 || ((int64_t)eid * 10 + OW_DEVICE > INT32_MAX && w->wb == 4))
            return ow_fail(w, GMSS_E_ARG, "%s subcase %lld: element id %d out "
                           "of range", r->etype, (long long)h0->subcase,
                           (int)eid);
        for (int s = 0; s < L->nsub; s++)
            for (int c = 0; c < L->ncomp; c++) {
                if (m->src[c] < 0) {
                    char cn[GM_NAME_MAX];
                    gm_elem_word(L->op2_comps, c, cn, sizeof cn);
                    return ow_fail(w, GMSS_E_UNSUPPORTED, "%s element %d: the "
                                   "results (read from MSC HDF5) have no %s, "
                                   "which the OP2 layout of type %d needs",
                                   r->etype, (int)eid, cn, (int)L->etype);
                }
                double x = gm_elem_map_value(m, r, k, el, s, c);
                char cn[GM_NAME_MAX];
                gm_elem_word(L->op2_comps, c, cn, sizeof cn);
                if (isnan(x) && w->allow_no_bound
                    && gm_elem_map_no_bound(m, r, c))
                    continue; /* no bound: written as a float NaN */
                if (ow_check(w, x, r->etype, h0->subcase, eid, cn))
                    return w->status;
                if (c == 0 && L->grid_first && (x != floor(x) || fabs(x) > 1e9))
                    return ow_fail(w, GMSS_E_ARG, "%s element %d: GRID %g is "
                                   "not an integer", r->etype, (int)eid, x);
            }
    }
    ow_group(w, (*krec)--, 0);
    ow_results_header(w, h0);
    ow_group(w, (*krec)--, 0);
    ow_begin(w, m->nel * L->num_wide);
    for (int64_t el = 0; el < m->nel; el++) {
        ow_i(w, (int64_t)gm_elem_map_eid(m, r, el) * 10 + OW_DEVICE);
        for (int l = 0; l < L->lead; l++)
            ow_text(w, "CEN/", 1);
        for (int s = 0; s < L->nsub; s++)
            for (int c = 0; c < L->ncomp; c++) {
                double x = gm_elem_map_value(m, r, k, el, s, c);
                if (c == 0 && L->grid_first)
                    ow_i(w, (int64_t)x);
                else
                    ow_f(w, x);
            }
    }
    return w->status;
}

/* Map er onto its layout.  Returns 1 when it can be written, 0 when it
 * is skipped (skip_unsupported: notice logged), a negative status on
 * error. */
static int ow_usable(ow *w, const gm_elemres *er, int32_t subcase,
                     gm_elem_map *m, int quiet, gm_err *e)
{
    int rc = gm_elem_map_make(er, m, e);
    if (!rc)
        for (int c = 0; c < m->L->ncomp; c++)
            if (m->src[c] < 0) {
                char cn[GM_NAME_MAX];
                gm_elem_word(m->L->op2_comps, c, cn, sizeof cn);
                rc = gm_err_set(e, GMSS_E_UNSUPPORTED, "%s (type %d): the "
                                "results (MSC HDF5 form) have no %s, which "
                                "the OP2 record needs", er->etype,
                                (int)er->etype_code, cn);
                break;
            }
    if (!rc)
        return 1;
    if (rc == GMSS_E_UNSUPPORTED && w->skip) {
        if (!quiet)
            gm_logf(&w->log, GMSS_LOG_NOTICE, "write %s: subcase %d: skipped %s",
                w->path, (int)subcase, e->msg);
        gm_err_clear(e);
        return 0;
    }
    return w->status = gm_err_prefix(e, "write %s: subcase %d: ", w->path,
                                     (int)subcase);
}

static const char *ow_elem_table(int kind)
{
    return kind == GM_RES_FORCE ? "OEF1X"
           : kind == GM_RES_STRESS ? "OES1X1" : "OSTR1X";
}

static int64_t ow_elem_tcode(int kind)
{
    return kind == GM_RES_FORCE ? OW_TC_OEF : OW_TC_OES;
}

static int64_t ow_elem_scode(int kind)
{
    return kind == GM_RES_FORCE ? 0
           : kind == GM_RES_STRESS ? OW_SCODE_STRESS : OW_SCODE_STRAIN;
}

/* ---- 5. entry points ------------------------------------------------------ */

void op2_write_opts_default(gm_op2_write_opts *o)
{
    memset(o, 0, sizeof *o);
    o->word_bytes = 4;
    o->geometry = 1;
    o->date[0] = 1;
    o->date[1] = 1;
    o->date[2] = 0;
}

/* Open path's temporary as a buffered stream.  The 1 MB buffer is
 * released by ow_close. */
static int ow_open(ow *w, gm_outfile *of, const char *path,
                   const gm_op2_write_opts *o, gm_err *e)
{
    memset(w, 0, sizeof *w);
    w->path = path;
    w->e = e;
    w->big = o->big_endian ? 1 : 0;
    w->wb = o->word_bytes == 8 ? 8 : 4;
    w->nx = o->nx;
    w->piece_words = o->piece_words > 0 ? o->piece_words : OW_PIECE_WORDS;
    memcpy(w->date, o->date, sizeof w->date);
    w->skip = o->skip_unsupported;
    w->log = o->log;
    w->fit_noted = 0;
    if (o->word_bytes != 4 && o->word_bytes != 8)
        return gm_err_set(e, GMSS_E_ARG, "write %s: word_bytes %d (4 or 8)",
                          path, o->word_bytes);
    if (o->piece_words != 0 && o->piece_words < OW_HDR_WORDS)
        return gm_err_set(e, GMSS_E_ARG, "write %s: piece_words %d below %d "
                          "(header records are never split)", path,
                          (int)o->piece_words, OW_HDR_WORDS);
    int rc = gm_outfile_begin(of, path, o->force, e);
    if (rc)
        return rc;
    w->fp = fdopen(of->fd, "wb");
    if (!w->fp) {
        int err = errno;
        gm_outfile_abort(of);
        return gm_err_set(e, GMSS_E_NOMEM, "write %s: fdopen: %s", path,
                          strerror(err));
    }
    of->fd = -1; /* owned by the stream now */
    setvbuf(w->fp, NULL, _IOFBF, (size_t)1 << 20);
    if (!o->no_header)
        ow_header(w);
    return GMSS_OK;
}

/* Finish: end-of-file marker, flush, close; commit or abort. */
static int ow_close(ow *w, gm_outfile *of, int rc)
{
    if (!rc) {
        ow_marker(w, 0);
        if (!w->failed && fflush(w->fp) != 0) {
            w->failed = 1;
            w->err = errno;
        }
        if (!w->failed && fsync(fileno(w->fp)) != 0) {
            w->failed = 1;
            w->err = errno;
        }
    }
    if (fclose(w->fp) != 0 && !w->failed) {
        w->failed = 1;
        w->err = errno;
    }
    w->fp = NULL;
    if (!rc && w->failed)
        rc = gm_err_set(w->e, GMSS_E_IO, "write %s: writing %s failed: %s",
                        w->path, of->tmp, strerror(w->err));
    if (rc) {
        gm_outfile_abort(of);
        return rc;
    }
    return gm_outfile_commit(of, w->e);
}

/* OUGV1 (OQG1 for SPC forces) of one grid quantity over every set that
 * has it. */
static int ow_grid_table(ow *w, const gm_results *r, int32_t qty,
                         int64_t tcode)
{
    int any = 0;
    for (int32_t s = 0; s < r->nset && !any; s++)
        for (int32_t g = 0; g < r->set[s].ngridres; g++)
            any |= r->set[s].gridres[g].quantity == qty
                   && r->set[s].gridres[g].npoint > 0;
    if (!any)
        return GMSS_OK;
    static const char *const qn[] = { "", "displacement", "velocity",
                                      "acceleration", "SPC force" };
    int64_t np_max = 0;
    for (int32_t s = 0; s < r->nset; s++)
        for (int32_t g = 0; g < r->set[s].ngridres; g++) {
            const gm_gridres *gr = &r->set[s].gridres[g];
            if (gr->quantity != qty)
                continue;
            if (ow_check_points(w, qn[qty], r->set[s].subcase, gr->point,
                                gr->npoint, gr->value))
                return w->status;
            if (gr->npoint > np_max)
                np_max = gr->npoint;
        }
    int64_t tr[7] = { 101, 0, np_max * 8, 0, 0, 0, 1 };
    ow_table_begin(w, qty == GM_QTY_SPCFORCE ? "OQG1" : "OUGV1", tr);
    int64_t k = -3;
    for (int32_t s = 0; s < r->nset; s++) {
        const gm_resultset *rs = &r->set[s];
        for (int32_t g = 0; g < rs->ngridres; g++) {
            const gm_gridres *gr = &rs->gridres[g];
            if (gr->quantity != qty || gr->npoint == 0)
                continue;
            ow_hdr h = { 10 * OW_AN_STATICS + OW_DEVICE, tcode, 0, rs->subcase,
                         rs->subcase, 0.0, 0.0, 8, 0, rs->title, rs->subtitle,
                         rs->label };
            ow_group(w, k--, 0);
            ow_results_header(w, &h);
            ow_group(w, k--, 0);
            ow_points(w, gr->point, gr->npoint, gr->value);
        }
    }
    ow_table_end(w, k);
    return w->status;
}

/* One element table (OEF1X / OES1X1 / OSTR1X) over every set. */
static int ow_result_elems(ow *w, const gm_results *r, int kind, gm_err *e)
{
    int any = 0;
    for (int32_t s = 0; s < r->nset; s++)
        for (int32_t j = 0; j < r->set[s].nelemres; j++)
            any |= r->set[s].elemres[j].kind == kind;
    if (!any)
        return GMSS_OK;
    /* maps first: every result must fit before the table starts */
    int nuse = 0;
    for (int32_t s = 0; s < r->nset; s++)
        for (int32_t j = 0; j < r->set[s].nelemres; j++) {
            const gm_elemres *er = &r->set[s].elemres[j];
            if (er->kind != kind)
                continue;
            gm_elem_map m;
            if (er->nmode != 1)
                return ow_fail(w, GMSS_E_ARG, "subcase %d %s %s: nmode %d, "
                               "a result set holds one value per component",
                               (int)r->set[s].subcase, er->table, er->etype,
                               (int)er->nmode);
            if ((!er->eid || !gm_elemres_has_values(er)) && er->nitem > 0)
                return ow_fail(w, GMSS_E_ARG, "subcase %d %s: NULL arrays",
                               (int)r->set[s].subcase, er->etype);
            int u = ow_usable(w, er, r->set[s].subcase, &m, 0, e);
            if (u < 0)
                return u;
            nuse += u && er->nitem > 0;
        }
    if (nuse == 0)
        return GMSS_OK;
    int64_t tr[7] = { 101, 63, 4, 10, 13, 0, 4 };
    ow_table_begin(w, ow_elem_table(kind), tr);
    int64_t k = -3;
    for (int32_t s = 0; s < r->nset && !w->status; s++) {
        const gm_resultset *rs = &r->set[s];
        for (int32_t j = 0; j < rs->nelemres && !w->status; j++) {
            const gm_elemres *er = &rs->elemres[j];
            gm_elem_map m;
            if (er->kind != kind || er->nitem == 0
                || ow_usable(w, er, rs->subcase, &m, 1, e) != 1)
                continue;
            ow_hdr h = { 10 * OW_AN_STATICS + OW_DEVICE, ow_elem_tcode(kind),
                         er->etype_code, rs->subcase, rs->subcase, 0.0, 0.0,
                         m.L->num_wide, ow_elem_scode(kind), rs->title,
                         rs->subtitle, rs->label };
            ow_elem_pair(w, &m, er, 0, &k, &h);
        }
    }
    if (w->status)
        return w->status;
    ow_table_end(w, k);
    return w->status;
}

int op2_write_results(const char *path, const gm_results *r,
                      const gm_op2_write_opts *o, gm_err *e)
{
    gm_op2_write_opts def;
    if (!o) {
        op2_write_opts_default(&def);
        o = &def;
    }
    if (!r)
        return gm_err_set(e, GMSS_E_ARG, "op2_write_results: results NULL");
    for (int32_t s = 0; s < r->nset; s++) {
        for (int32_t t = 0; t < s; t++)
            if (r->set[t].subcase == r->set[s].subcase)
                return gm_err_set(e, GMSS_E_ARG, "write %s: subcase %d "
                                  "appears twice", path ? path : "(null)",
                                  (int)r->set[s].subcase);
        for (int32_t g = 0; g < r->set[s].ngridres; g++) {
            int32_t q = r->set[s].gridres[g].quantity;
            if (q < GM_QTY_DISPLACEMENT || q > GM_QTY_SPCFORCE)
                return gm_err_set(e, GMSS_E_ARG, "write %s: subcase %d: grid "
                                  "quantity %d unknown", path ? path : "(null)",
                                  (int)r->set[s].subcase, (int)q);
        }
    }
    if (r->ngrid > 0 && !r->grid)
        return gm_err_set(e, GMSS_E_ARG, "op2_write_results: grid NULL");
    ow w;
    gm_outfile of;
    int rc = ow_open(&w, &of, path, o, e);
    if (rc)
        return rc;
    w.allow_no_bound = 1; /* result sets: NaN = no bound (see above) */
    if (o->geometry && r->ngrid > 0)
        rc = ow_geom1(&w, r->grid, r->ngrid);
    if (!rc)
        rc = ow_grid_table(&w, r, GM_QTY_DISPLACEMENT, OW_TC_DISP);
    if (!rc)
        rc = ow_grid_table(&w, r, GM_QTY_VELOCITY, OW_TC_VELO);
    if (!rc)
        rc = ow_grid_table(&w, r, GM_QTY_ACCELERATION, OW_TC_ACCE);
    if (!rc) /* issue 16: the interface force bounds */
        rc = ow_grid_table(&w, r, GM_QTY_SPCFORCE, OW_TC_SPCF);
    if (!rc)
        rc = ow_result_elems(&w, r, GM_RES_FORCE, e);
    if (!rc)
        rc = ow_result_elems(&w, r, GM_RES_STRESS, e);
    if (!rc)
        rc = ow_result_elems(&w, r, GM_RES_STRAIN, e);
    return ow_close(&w, &of, rc);
}

/* OGPWG: one (header, data) pair; header word 3 = reference point,
 * data MO(36) S(9) [mass cg_x cg_y cg_z] x 3 I(S)(9) I(Q)(3) Q(9). */
static int ow_ogpwg(ow *w, const gm_gpwg *g)
{
    double v[78];
    memcpy(v, g->mo, 36 * sizeof *v);
    memcpy(v + 36, g->s, 9 * sizeof *v);
    for (int a = 0; a < 3; a++) {
        v[45 + 4 * a] = g->mass[a];
        for (int b = 0; b < 3; b++)
            v[45 + 4 * a + 1 + b] = g->cg[3 * a + b];
    }
    memcpy(v + 57, g->is, 9 * sizeof *v);
    memcpy(v + 66, g->iq, 3 * sizeof *v);
    memcpy(v + 69, g->q, 9 * sizeof *v);
    for (int k = 0; k < 78; k++)
        if (ow_check(w, v[k], "OGPWG (reference point, word)", g->ref_point,
                     k + 1, "value"))
            return w->status;
    int64_t tr[7] = { 101, 0, 0, 0, 0, 0, 0 };
    ow_table_begin(w, "OGPWG", tr);
    ow_hdr h = { OW_DEVICE, OW_TC_OGPWG, g->ref_point, 0, 0, 0.0, 0.0, 78, 0,
                 "GRID POINT WEIGHT GENERATOR", NULL, NULL };
    ow_group(w, -3, 0);
    ow_results_header(w, &h);
    ow_group(w, -4, 0);
    ow_begin(w, 78);
    for (int k = 0; k < 78; k++)
        ow_f(w, v[k]);
    ow_table_end(w, -5);
    return w->status;
}

/* PVT0: name, -1, trailer 101 nwords, the -2 subtable name record, one
 * -3 record of the entries (io/op2_write.h). */
static int ow_pvt0(ow *w, const gm_pvt0 *pv)
{
    int64_t nw = 0;
    for (int32_t k = 0; k < pv->nparam; k++) {
        const gm_param *p = &pv->param[k];
        int nval = p->type == GM_PARAM_CHAR || p->type == GM_PARAM_COMPLEX
                       ? 2
                   : p->type == GM_PARAM_INT || p->type == GM_PARAM_REAL ||
                           p->type == GM_PARAM_LOGICAL
                       ? 1
                       : 0;
        if (!nval || !p->name[0] || strlen(p->name) > 8)
            return ow_fail(w, GMSS_E_ARG, "PVT0 entry %d (%s): type %d or "
                           "name not writable", (int)k + 1, p->name,
                           (int)p->type);
        for (int c = 0; c < 2; c++)
            if (ow_check(w, p->r[c], "PVT0 (entry, word)", k + 1, c + 1,
                         p->name))
                return w->status;
        nw += 3 + nval;
    }
    int64_t tr[7] = { 101, nw, 0, 0, 0, 0, 0 };
    ow_table_begin(w, "PVT0", tr);
    if (nw > 0) {
        ow_group(w, -3, 0);
        ow_begin(w, nw);
        for (int32_t k = 0; k < pv->nparam; k++) {
            const gm_param *p = &pv->param[k];
            ow_name(w, p->name);
            ow_i(w, p->type);
            if (p->type == GM_PARAM_CHAR)
                ow_name(w, p->s);
            else if (p->type == GM_PARAM_REAL)
                ow_f(w, p->r[0]);
            else if (p->type == GM_PARAM_COMPLEX) {
                ow_f(w, p->r[0]);
                ow_f(w, p->r[1]);
            } else
                ow_i(w, p->i);
        }
    }
    ow_table_end(w, nw > 0 ? -4 : -3);
    return w->status;
}

/* An OUTPUT2 DMAP matrix: trailer 101 ncol nrow form type, then one
 * column record (-k 1 1) per column, each a sequence of strings: a block
 * [row (1-based), values] whose word-count marker counts the values in
 * words of the value precision (io/op2.c op2_h_matrix reads them).  Type 2
 * (real double) in any word size: the digits of a double are kept. */
static int ow_matrix(ow *w, const gm_matrix *a)
{
    if (a->nrow <= 0 || a->ncol < 0 || !a->colptr || (a->nnz > 0 && (!a->rowind || !a->val)))
        return ow_fail(w, GMSS_E_ARG, "matrix %s: bad dimensions %d x %d",
                       a->name, (int)a->nrow, (int)a->ncol);
    for (int32_t j = 0; j < a->ncol; j++)
        for (int64_t p = a->colptr[j]; p < a->colptr[j + 1]; p++) {
            if (a->rowind[p] < 0 || a->rowind[p] >= a->nrow
                || (p > a->colptr[j] && a->rowind[p] <= a->rowind[p - 1]))
                return ow_fail(w, GMSS_E_ARG, "matrix %s column %d: row "
                               "index %d out of range or order", a->name,
                               (int)j + 1, (int)a->rowind[p] + 1);
            if (!isfinite(a->val[p]))
                return ow_fail(w, GMSS_E_ARG, "matrix %s row %d column %d: "
                               "value not finite", a->name,
                               (int)a->rowind[p] + 1, (int)j + 1);
        }
    int64_t tr[7] = { 101, a->ncol, a->nrow, 2, 2, 0, 0 };
    /* name, -1, trailer, and the -2 record of a matrix: name, 170, 170
       (doc/formats-op2.md, "DMAP matrices"; pyNastran reads that form) */
    ow_begin(w, 2);
    ow_name(w, a->name);
    ow_marker(w, -1);
    ow_begin(w, 7);
    for (int i = 0; i < 7; i++)
        ow_i(w, tr[i]);
    ow_group(w, -2, 0);
    ow_begin(w, 4);
    ow_name(w, a->name);
    ow_i(w, 170);
    ow_i(w, 170);
    int64_t k = -3;
    for (int32_t j = 0; j < a->ncol; j++) {
        ow_group(w, k--, 1);
        for (int64_t p = a->colptr[j]; p < a->colptr[j + 1];) {
            int64_t q = p + 1;
            while (q < a->colptr[j + 1] && a->rowind[q] == a->rowind[q - 1] + 1)
                q++;
            int64_t n = q - p;
            ow_marker(w, w->wb == 8 ? n : 2 * n);
            ow_len(w, (int32_t)(w->wb + n * 8));
            ow_word_int(w, a->rowind[p] + 1);
            for (int64_t i = p; i < q; i++) {
                unsigned char b[8];
                uint64_t u;
                memcpy(&u, &a->val[i], 8);
                gm_put_u64(b, u, w->big);
                ow_raw(w, b, 8);
            }
            ow_len(w, (int32_t)(w->wb + n * 8));
            p = q;
        }
    }
    ow_table_end(w, k);
    return w->status;
}

/* LAMA: one (header, data) pair per set; 7 words per mode. */
static int ow_lama(ow *w, const gm_modeset *sets, int32_t nset)
{
    for (int32_t s = 0; s < nset; s++)
        for (int32_t k = 0; k < sets[s].nmode; k++) {
            const gm_mode *md = &sets[s].mode[k];
            double v[3] = { md->eigenvalue, md->radians, md->cycles };
            for (int c = 0; c < 3; c++)
                if (ow_check(w, v[c], "LAMA (subcase, mode)", sets[s].subcase,
                             md->id, "value"))
                    return w->status;
        }
    int32_t first = 0;
    while (first < nset && sets[first].nmode <= 0)
        first++;
    if (first == nset)
        return GMSS_OK;
    int64_t tr[7] = { 101, sets[first].nmode, 0, 0, 0, 0, 0 };
    ow_table_begin(w, "LAMA", tr);
    int64_t k = -3;
    for (int32_t s = 0; s < nset; s++) {
        const gm_modeset *m = &sets[s];
        if (m->nmode <= 0)
            continue;
        ow_hdr h = { 10 * OW_AN_MODES + OW_DEVICE, OW_TC_LAMA, 0, m->subcase,
                     0, 0.0, 0.0, OW_LAMA_WIDE, 0, m->title, NULL, NULL };
        ow_group(w, k--, 0);
        ow_results_header(w, &h);
        ow_group(w, k--, 0);
        ow_begin(w, (int64_t)OW_LAMA_WIDE * m->nmode);
        for (int32_t j = 0; j < m->nmode; j++) {
            const gm_mode *md = &m->mode[j];
            ow_i(w, md->id);
            ow_i(w, md->order);
            ow_f(w, md->eigenvalue);
            ow_f(w, md->radians);
            ow_f(w, md->cycles);
            /* an unknown generalized mass (a punch source has none) is
             * written as NaN, never as 0.0: gmss reads it back as
             * unknown (doc/formats-writers.md) */
            ow_f(w, isfinite(md->genmass) ? md->genmass : NAN);
            ow_f(w, isfinite(md->genstiff) ? md->genstiff : NAN);
        }
    }
    ow_table_end(w, k);
    return w->status;
}

/* A set with eigenvectors to write: shapes, modes and points. */
static int ow_has_vectors(const gm_modeset *m)
{
    return gm_modeset_has_shapes(m) && m->nmode > 0 && m->npoint > 0;
}

static int ow_eigvec(ow *w, const gm_modeset *sets, int32_t nset)
{
    int any = 0;
    int64_t np_max = 0;
    for (int32_t s = 0; s < nset; s++) {
        const gm_modeset *m = &sets[s];
        if (!ow_has_vectors(m))
            continue;
        any = 1;
        if (m->npoint > np_max)
            np_max = m->npoint;
    }
    if (!any)
        return GMSS_OK;
    /* a mode of single-precision shapes, as doubles */
    double *buf = gm_calloc_array((size_t)np_max * 6, sizeof *buf);
    if (!buf)
        return ow_fail(w, GMSS_E_NOMEM, "eigenvector: out of memory");
    for (int32_t s = 0; s < nset; s++) {
        const gm_modeset *m = &sets[s];
        if (!ow_has_vectors(m))
            continue;
        for (int32_t k = 0; k < m->nmode; k++)
            if (ow_check_points(w, "eigenvector", m->subcase, m->point,
                                m->npoint, gm_shape_mode(m, k, buf))) {
                free(buf);
                return w->status;
            }
    }
    int64_t tr[7] = { 101, 0, np_max * 8, 0, 0, 0, 1 };
    ow_table_begin(w, "OUGV1", tr);
    int64_t kr = -3;
    for (int32_t s = 0; s < nset; s++) {
        const gm_modeset *m = &sets[s];
        if (!ow_has_vectors(m))
            continue;
        for (int32_t k = 0; k < m->nmode; k++) {
            ow_hdr h = { 10 * OW_AN_MODES + OW_DEVICE, OW_TC_EIGVEC, 0,
                         m->subcase, m->mode[k].id, m->mode[k].eigenvalue, 0.0,
                         8, 0, m->title, NULL, NULL };
            ow_group(w, kr--, 0);
            ow_results_header(w, &h);
            ow_group(w, kr--, 0);
            ow_points(w, m->point, m->npoint, gm_shape_mode(m, k, buf));
        }
    }
    free(buf);
    ow_table_end(w, kr);
    return w->status;
}

static int ow_mode_elems(ow *w, const gm_modeset *sets, int32_t nset,
                         int kind, gm_err *e)
{
    int nuse = 0;
    for (int32_t s = 0; s < nset; s++)
        for (int32_t j = 0; j < sets[s].nelemres; j++) {
            const gm_elemres *er = &sets[s].elemres[j];
            if (er->kind != kind)
                continue;
            if (er->nmode != sets[s].nmode)
                return ow_fail(w, GMSS_E_ARG, "subcase %d %s %s: %d modes of "
                               "element results, the set has %d",
                               (int)sets[s].subcase, er->table, er->etype,
                               (int)er->nmode, (int)sets[s].nmode);
            if ((!er->eid || !gm_elemres_has_values(er)) && er->nitem > 0)
                return ow_fail(w, GMSS_E_ARG, "subcase %d %s: NULL arrays",
                               (int)sets[s].subcase, er->etype);
            gm_elem_map m;
            int u = ow_usable(w, er, sets[s].subcase, &m, 0, e);
            if (u < 0)
                return u;
            nuse += u && er->nitem > 0;
        }
    if (nuse == 0)
        return GMSS_OK;
    int64_t tr[7] = { 101, 63, 4, 10, 13, 0, 4 };
    ow_table_begin(w, ow_elem_table(kind), tr);
    int64_t kr = -3;
    for (int32_t s = 0; s < nset && !w->status; s++) {
        const gm_modeset *ms = &sets[s];
        for (int32_t j = 0; j < ms->nelemres && !w->status; j++) {
            const gm_elemres *er = &ms->elemres[j];
            gm_elem_map m;
            if (er->kind != kind || er->nitem == 0
                || ow_usable(w, er, ms->subcase, &m, 1, e) != 1)
                continue;
            for (int32_t k = 0; k < ms->nmode && !w->status; k++) {
                ow_hdr h = { 10 * OW_AN_MODES + OW_DEVICE, ow_elem_tcode(kind),
                             er->etype_code, ms->subcase, ms->mode[k].id,
                             ms->mode[k].eigenvalue, 0.0, m.L->num_wide,
                             ow_elem_scode(kind), ms->title, NULL, NULL };
                ow_elem_pair(w, &m, er, k, &kr, &h);
            }
        }
    }
    if (w->status)
        return w->status;
    ow_table_end(w, kr);
    return w->status;
}

int op2_write_modesets(const char *path, const gm_modeset *sets, int32_t nset,
                       const gm_grid *grid, int32_t ngrid,
                       const gm_op2_write_opts *o, gm_err *e)
{
    gm_op2_write_opts def;
    if (!o) {
        op2_write_opts_default(&def);
        o = &def;
    }
    if ((nset > 0 && !sets) || nset < 0 || ngrid < 0 || (ngrid > 0 && !grid))
        return gm_err_set(e, GMSS_E_ARG, "op2_write_modesets: bad arguments");
    for (int32_t s = 0; s < nset; s++) {
        if (sets[s].nmode > 0 && !sets[s].mode)
            return gm_err_set(e, GMSS_E_ARG, "write %s: subcase %d: modes "
                              "NULL", path ? path : "(null)",
                              (int)sets[s].subcase);
        for (int32_t t = 0; t < s; t++)
            if (sets[t].subcase == sets[s].subcase)
                return gm_err_set(e, GMSS_E_ARG, "write %s: subcase %d "
                                  "appears twice", path ? path : "(null)",
                                  (int)sets[s].subcase);
    }
    ow w;
    gm_outfile of;
    int rc = ow_open(&w, &of, path, o, e);
    if (rc)
        return rc;
    if (o->pvt0 && o->pvt0->present)
        rc = ow_pvt0(&w, o->pvt0);
    if (!rc && o->geometry && ngrid > 0)
        rc = ow_geom1(&w, grid, ngrid);
    if (!rc && o->gpwg && o->gpwg->present)
        rc = ow_ogpwg(&w, o->gpwg);
    for (int32_t k = 0; !rc && o->matrix && k < o->nmatrix; k++)
        rc = ow_matrix(&w, &o->matrix[k]);
    if (!rc && nset > 0)
        rc = ow_lama(&w, sets, nset);
    if (!rc)
        rc = ow_eigvec(&w, sets, nset);
    if (!rc)
        rc = ow_mode_elems(&w, sets, nset, GM_RES_FORCE, e);
    if (!rc)
        rc = ow_mode_elems(&w, sets, nset, GM_RES_STRESS, e);
    if (!rc)
        rc = ow_mode_elems(&w, sets, nset, GM_RES_STRAIN, e);
    return ow_close(&w, &of, rc);
}
