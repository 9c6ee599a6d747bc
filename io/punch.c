/* punch.c — see punch.h.
 *
 * One pass over the mapped file, line by line.  '$' lines set the context of
 * a result block (title, type, subcase, mode, element type); data lines form
 * records (a line and its -CONT- lines) that are collected per subcase into
 * growable arrays; bulk cards (a line starting with a letter, and its
 * continuation lines) are split into fields and DMIG terms collected per
 * matrix name.  At the end the records are sorted and assembled into the
 * gm_file arrays, each allocation sized by records actually read.
 */
#include "punch.h"
#include "op2.h"

#include <ctype.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <strings.h>

#include "bytes.h"
#include "csv.h"

#define TWO_PI 6.283185307179586476925286766559
#define FIELD_MAX 24      /* longest bulk-data field kept (large field: 16) */
#define CONTENT_COLS 72   /* columns 73-80 carry the sequence number */
/* Two result blocks of one mode (eigenvector, element forces) print its
 * eigenvalue to 8 significant digits; they must agree to that. */
#define EIG_MATCH_RTOL 1e-7

/* ---- growable arrays ----------------------------------------------------- */

static int grow(void **p, int64_t *cap, int64_t need, size_t sz)
{
    if (need <= *cap)
        return 0;
    int64_t c = *cap ? *cap : 64;
    while (c < need)
        c *= 2;
    if ((uint64_t)c > SIZE_MAX / sz)
        return -1;
    void *q = realloc(*p, (size_t)c * sz);
    if (!q)
        return -1;
    *p = q;
    *cap = c;
    return 0;
}

/* ---- collected records ---------------------------------------------------- */

typedef struct mode_rec {
    int32_t id;
    double eigenvalue, radians;
    int64_t line;
    int has_shapes;
} mode_rec;

typedef struct point_rec {
    int32_t mode_id, id, kind;
    int64_t line;
    double v[6];
} point_rec;

typedef struct elem_rec {
    int32_t mode_id, eid, sub, n;
    int64_t off, line;
} elem_rec;

typedef struct elem_build {
    int32_t subcase, code;
    char name[GM_NAME_MAX];
    int64_t nrec, caprec, nval, capval;
    elem_rec *rec;
    double *val;
    int64_t first_line;
} elem_build;

typedef struct set_build {
    int32_t subcase;
    char title[128];
    char source[GM_NAME_MAX];
    int64_t nmode, capmode, npt, cappt;
    mode_rec *mode;
    point_rec *pt;
    int64_t first_line;
    /* mode id -> index + 1 into mode[] (0 empty), open addressing over a
     * power-of-two table at most half full: a mode is found in O(1), so a
     * file of N modes reads in O(N) (was a scan of every mode per block
     * and per point: 320 000 one-point modes took 24 s) */
    int64_t *hslot;
    int64_t hcap;
} set_build;

static uint64_t mode_hash(int32_t id)
{
    return ((uint64_t)(uint32_t)id * 0x9E3779B97F4A7C15ull) >> 20;
}

static int64_t mode_find(const set_build *b, int32_t id)
{
    if (b->nmode > 0 && b->mode[b->nmode - 1].id == id)
        return b->nmode - 1; /* the usual case: the mode just opened */
    for (int64_t h = b->hcap ? (int64_t)(mode_hash(id) & (uint64_t)(b->hcap - 1))
                             : 0;
         b->hcap && b->hslot[h]; h = (h + 1) & (b->hcap - 1))
        if (b->mode[b->hslot[h] - 1].id == id)
            return b->hslot[h] - 1;
    return -1;
}

/* Enter mode[ix] into the table (0, or -1 out of memory). */
static int mode_index_add(set_build *b, int64_t ix)
{
    if (2 * (ix + 1) > b->hcap) {
        int64_t cap = b->hcap ? 2 * b->hcap : 64;
        int64_t *t = calloc((size_t)cap, sizeof *t);
        if (!t)
            return -1;
        free(b->hslot);
        b->hslot = t;
        b->hcap = cap;
        for (int64_t i = 0; i < ix; i++) {
            int64_t h = (int64_t)(mode_hash(b->mode[i].id) & (uint64_t)(cap - 1));
            while (t[h])
                h = (h + 1) & (cap - 1);
            t[h] = i + 1;
        }
    }
    int64_t h = (int64_t)(mode_hash(b->mode[ix].id) & (uint64_t)(b->hcap - 1));
    while (b->hslot[h])
        h = (h + 1) & (b->hcap - 1);
    b->hslot[h] = ix + 1;
    return 0;
}

typedef struct dmig_term {
    int32_t gj, cj, gi, ci;
    double a;
    int64_t line;
} dmig_term;

typedef struct dmig_build {
    char name[GM_NAME_MAX];
    int have_header;
    int32_t form, tin;
    int64_t header_line;
    int64_t b_line;     /* first column card with a B (imaginary) field */
    char b_text[FIELD_MAX];
    int64_t nterm, capterm;
    dmig_term *term;
} dmig_build;

enum { RT_NONE = 0, RT_EIGVEC, RT_DISP, RT_FORCE, RT_OTHER, RT_VELO,
       RT_ACCE, RT_STRESS, RT_STRAIN, RT_SPCF };

struct sblk;

typedef struct punch_state {
    const char *path;
    const gm_read_opts *o;
    gm_file *out;
    gm_err *e;
    /* result-block context */
    int in_result;
    int rtype;
    char rname[40];
    int cplx;               /* 0 real, 1 real-imaginary, 2 magnitude-phase */
    int32_t subcase;
    int has_eig;
    double eig_re, eig_im;
    int32_t mode_id;
    int64_t eig_line;
    int32_t etype_code;
    char etype_name[GM_NAME_MAX];
    char title[128];
    char subtitle[128], label[128];
    int block_static;       /* this block is a static result (results) */
    int last_was_label;
    int block_skipped;      /* data of this block are ignored */
    int block_noticed;
    /* pending data record */
    int have_rec;
    int32_t rec_id;
    char rec_type;
    int64_t rec_line;
    int rec_n;
    double rec_v[GM_PUNCH_MAX_RECORD];
    int32_t last_eid, last_sub;  /* element sub-location counting */
    /* collected */
    int64_t nset, capset;
    set_build *set;
    int64_t last_set, last_el; /* found last (find_set, find_elem) */
    int64_t nel, capel;
    elem_build *el;
    int64_t ndm, capdm;
    dmig_build *dm;
    int64_t nsb, capsb;
    struct sblk *sb;        /* static result blocks (want_results) */
    /* pending bulk card */
    int in_card;
    int card_is_dmig;
    int64_t card_line;
    int64_t nfield, capfield;
    char (*field)[FIELD_MAX];
    /* notices already given (skipped block types / bulk cards) */
    char seen[64][40];
    int nseen;
    int complex_noticed;
    int any_content;
    int saw_modal;          /* a modal block of any subcase was seen */
} punch_state;

static int nomem(punch_state *s)
{
    return gm_err_set(s->e, GMSS_E_NOMEM, "%s: out of memory", s->path);
}

/* Notice once per distinct key. */
static int notice_once(punch_state *s, const char *key, const char *msg,
                       int64_t line)
{
    for (int i = 0; i < s->nseen; i++)
        if (strcmp(s->seen[i], key) == 0)
            return GMSS_OK;
    if (s->nseen < 64)
        snprintf(s->seen[s->nseen++], sizeof s->seen[0], "%s", key);
    if (gm_file_notice(s->out, &s->o->log, "%s: line %lld: %s", s->path,
                       (long long)line, msg) != GMSS_OK)
        return nomem(s);
    return GMSS_OK;
}

/* ---- small text helpers ---------------------------------------------------- */

static void trim(const char **a, size_t *n)
{
    while (*n > 0 && (**a == ' ' || **a == '\t')) {
        (*a)++;
        (*n)--;
    }
    while (*n > 0 && ((*a)[*n - 1] == ' ' || (*a)[*n - 1] == '\t'))
        (*n)--;
}

/* Integer in s[0..n) (blanks around allowed); 0 ok, -1 otherwise. */
static int parse_int(const char *s, size_t n, int64_t *v)
{
    trim(&s, &n);
    if (n == 0 || n > 18)
        return -1;
    size_t i = 0;
    int neg = 0;
    if (s[0] == '+' || s[0] == '-') {
        neg = s[0] == '-';
        i = 1;
    }
    if (i == n)
        return -1;
    int64_t x = 0;
    for (; i < n; i++) {
        if (!isdigit((unsigned char)s[i]))
            return -1;
        x = 10 * x + (s[i] - '0');
    }
    *v = neg ? -x : x;
    return 0;
}

/* NASTRAN real: E or D exponent, or the exponent-without-letter shorthand
 * ("1.+7", "2.54-4"). */
static int parse_nastran_real(const char *s, size_t n, double *v)
{
    trim(&s, &n);
    if (n == 0 || n > 60)
        return -1;
    char buf[64];
    memcpy(buf, s, n);
    buf[n] = '\0';
    if (!strpbrk(buf, "EeDd")) {
        for (size_t i = 1; i < n; i++)
            if (buf[i] == '+' || buf[i] == '-') {
                memmove(buf + i + 1, buf + i, n - i + 1);
                buf[i] = 'E';
                n++;
                break;
            }
    }
    return gm_text_number(buf, n, 1, v);
}

/* Text after '=' in a header line, trimmed, into dst. */
static void header_text(char *dst, size_t dstlen, const char *s, size_t n)
{
    const char *eq = memchr(s, '=', n);
    const char *a = eq ? eq + 1 : s + n;
    size_t len = (size_t)(s + n - a);
    trim(&a, &len);
    if (len >= dstlen)
        len = dstlen - 1;
    memcpy(dst, a, len);
    dst[len] = '\0';
}

static int starts(const char *s, size_t n, const char *word)
{
    size_t k = strlen(word);
    return n >= k && strncasecmp(s, word, k) == 0;
}

/* ---- builders --------------------------------------------------------------- */

static set_build *find_set(punch_state *s, int32_t subcase, int create)
{
    /* the set of the record before, first: a record does not scan every
     * subcase (a file of many subcases stays linear) */
    if (s->last_set >= 0 && s->last_set < s->nset
        && s->set[s->last_set].subcase == subcase)
        return &s->set[s->last_set];
    for (int64_t i = 0; i < s->nset; i++)
        if (s->set[i].subcase == subcase) {
            s->last_set = i;
            return &s->set[i];
        }
    if (!create)
        return NULL;
    if (grow((void **)&s->set, &s->capset, s->nset + 1, sizeof *s->set))
        return NULL;
    s->last_set = s->nset;
    set_build *b = &s->set[s->nset++];
    memset(b, 0, sizeof *b);
    b->subcase = subcase;
    snprintf(b->title, sizeof b->title, "%s", s->title);
    b->first_line = s->eig_line;
    return b;
}

/* The mode of the current block in set b, created on first sight; checks
 * that a repeated mode number carries the same eigenvalue. */
static int current_mode(punch_state *s, set_build *b, mode_rec **m)
{
    double eig, rad;
    if (s->cplx == 1) {
        if (s->eig_re != 0)
            return gm_err_set(s->e, GMSS_E_UNSUPPORTED,
                              "%s: line %lld: mode %d has a damped complex "
                              "eigenvalue (%.8g, %.8g); gmss reads real "
                              "(undamped) modes only", s->path,
                              (long long)s->eig_line, s->mode_id, s->eig_re,
                              s->eig_im);
        rad = fabs(s->eig_im);
        eig = rad * rad;
    } else {
        eig = s->eig_re;
        rad = sqrt(fabs(eig));
    }
    int64_t i = mode_find(b, s->mode_id);
    if (i >= 0) {
        if (fabs(b->mode[i].eigenvalue - eig)
            > EIG_MATCH_RTOL * fmax(fabs(eig), fabs(b->mode[i].eigenvalue)))
            return gm_err_set(s->e, GMSS_E_FORMAT,
                              "%s: line %lld: mode %d has eigenvalue "
                              "%.17g here but %.17g at line %lld",
                              s->path, (long long)s->eig_line,
                              s->mode_id, eig, b->mode[i].eigenvalue,
                              (long long)b->mode[i].line);
        *m = &b->mode[i];
        return GMSS_OK;
    }
    if (b->nmode >= GM_MAX_MODES)
        return gm_err_set(s->e, GMSS_E_LIMIT, "%s: line %lld: more than %d "
                          "modes", s->path, (long long)s->eig_line,
                          GM_MAX_MODES);
    if (grow((void **)&b->mode, &b->capmode, b->nmode + 1, sizeof *b->mode))
        return nomem(s);
    mode_rec *r = &b->mode[b->nmode++];
    memset(r, 0, sizeof *r);
    r->id = s->mode_id;
    r->eigenvalue = eig;
    r->radians = rad;
    r->line = s->eig_line;
    *m = r;
    if (mode_index_add(b, b->nmode - 1))
        return nomem(s);
    return GMSS_OK;
}

static elem_build *find_elem(punch_state *s, int32_t subcase, int32_t code,
                             const char *name)
{
    int64_t j = s->last_el; /* the block of the record before, first */
    if (j >= 0 && j < s->nel && s->el[j].subcase == subcase
        && s->el[j].code == code && strcmp(s->el[j].name, name) == 0)
        return &s->el[j];
    for (int64_t i = 0; i < s->nel; i++)
        if (s->el[i].subcase == subcase && s->el[i].code == code
            && strcmp(s->el[i].name, name) == 0) {
            s->last_el = i;
            return &s->el[i];
        }
    if (grow((void **)&s->el, &s->capel, s->nel + 1, sizeof *s->el))
        return NULL;
    s->last_el = s->nel;
    elem_build *b = &s->el[s->nel++];
    memset(b, 0, sizeof *b);
    b->subcase = subcase;
    b->code = code;
    snprintf(b->name, sizeof b->name, "%s", name);
    b->first_line = s->eig_line;
    return b;
}

/* ---- result records ------------------------------------------------------------ */

static int point_kind(char c)
{
    switch (toupper((unsigned char)c)) {
    case 'G': return GM_POINT_GRID;
    case 'S': return GM_POINT_SCALAR;
    case 'E': return GM_POINT_EXTRA;
    case 'F':
    case 'H': return GM_POINT_FLUID;
    default: return 0;
    }
}

static int flush_point(punch_state *s)
{
    int kind = point_kind(s->rec_type);
    if (!kind)
        return gm_err_set(s->e, GMSS_E_FORMAT,
                          "%s: line %lld: point %d has type '%c', not one of "
                          "G S E F H", s->path, (long long)s->rec_line,
                          s->rec_id, s->rec_type ? s->rec_type : ' ');
    double re[6] = { 0 }, im[6] = { 0 };
    const int n = s->rec_n;
    int ok;
    if (s->cplx == 0) {
        ok = n == 6 || (kind != GM_POINT_GRID && (n == 1 || n == 6));
        for (int k = 0; ok && k < n; k++)
            re[k] = s->rec_v[k];
    } else {
        ok = n == 12 || (kind != GM_POINT_GRID && (n == 2 || n == 12));
        int h = n / 2;
        for (int k = 0; ok && k < h; k++) {
            re[k] = s->rec_v[k];
            im[k] = s->rec_v[h + k];
        }
    }
    if (!ok)
        return gm_err_set(s->e, GMSS_E_FORMAT,
                          "%s: line %lld: point %d (type %c) has %d values; "
                          "%s output expects %s", s->path,
                          (long long)s->rec_line, s->rec_id, s->rec_type, n,
                          s->cplx ? "real-imaginary" : "real",
                          s->cplx ? "12 (grid) or 2 (scalar)"
                                  : "6 (grid) or 1 (scalar)");
    for (int k = 0; k < 6; k++)
        if (im[k] != 0)
            return gm_err_set(s->e, GMSS_E_UNSUPPORTED,
                              "%s: line %lld: point %d mode %d has an "
                              "imaginary shape part %.8g (component %d); "
                              "gmss reads real modes only", s->path,
                              (long long)s->rec_line, s->rec_id, s->mode_id,
                              im[k], k + 1);
    set_build *b = find_set(s, s->subcase, 1);
    if (!b)
        return nomem(s);
    if (b->source[0] == '\0')
        snprintf(b->source, sizeof b->source, "%s",
                 s->rtype == RT_EIGVEC ? "EIGENVECTOR" : "DISPLACEMENTS");
    mode_rec *m;
    int st = current_mode(s, b, &m);
    if (st)
        return st;
    m->has_shapes = 1;
    if (!s->o->want_shapes)
        return GMSS_OK;
    if (b->npt >= (int64_t)GM_MAX_POINTS * 64)
        return gm_err_set(s->e, GMSS_E_LIMIT, "%s: line %lld: too many "
                          "point records", s->path, (long long)s->rec_line);
    if (grow((void **)&b->pt, &b->cappt, b->npt + 1, sizeof *b->pt))
        return nomem(s);
    point_rec *p = &b->pt[b->npt++];
    p->mode_id = s->mode_id;
    p->id = s->rec_id;
    p->kind = kind;
    p->line = s->rec_line;
    memcpy(p->v, re, sizeof re);
    return GMSS_OK;
}

static int flush_element(punch_state *s)
{
    set_build *b = find_set(s, s->subcase, 1);
    if (!b)
        return nomem(s);
    mode_rec *m;
    int st = current_mode(s, b, &m);
    if (st)
        return st;
    elem_build *eb = find_elem(s, s->subcase, s->etype_code, s->etype_name);
    if (!eb)
        return nomem(s);
    if (grow((void **)&eb->rec, &eb->caprec, eb->nrec + 1, sizeof *eb->rec)
        || grow((void **)&eb->val, &eb->capval, eb->nval + s->rec_n,
                sizeof *eb->val))
        return nomem(s);
    elem_rec *r = &eb->rec[eb->nrec++];
    r->mode_id = s->mode_id;
    r->eid = s->rec_id;
    r->sub = s->rec_id == s->last_eid ? s->last_sub + 1 : 0;
    s->last_eid = r->eid;
    s->last_sub = r->sub;
    r->n = s->rec_n;
    r->off = eb->nval;
    r->line = s->rec_line;
    if (s->rec_n > 0) /* a record may carry no values at all */
        memcpy(eb->val + eb->nval, s->rec_v, (size_t)s->rec_n * sizeof(double));
    eb->nval += s->rec_n;
    return GMSS_OK;
}

/* Component names of r (r->ncomp allocated): the punch gives none, so the
 * element type's layout names them (BM1A ... TRQ for a CBAR's 8 forces,
 * gm_op2_comp_names) when its row has exactly ncomp values; otherwise
 * V1..Vn by position. */
static void punch_comp_names(gm_elemres *r)
{
    if (gm_op2_comp_names(r->etype_code, r->kind, r->ncomp, r->comp))
        return;
    for (int32_t c = 0; c < r->ncomp; c++)
        snprintf(r->comp[c], sizeof r->comp[c], "V%d", c + 1);
}

/* ---- static result blocks (gm_read_opts.want_results) ----------------------
 * $DISPLACEMENTS / $VELOCITY / $ACCELERATION and $ELEMENT FORCES /
 * STRESSES / STRAINS blocks without an $EIGENVALUE line: one gm_resultset
 * per subcase (titles of its first block), one gm_gridres per quantity,
 * one gm_elemres (nmode 1, components V1..Vn by position) per element
 * type and kind. */

typedef struct sblk {
    int32_t subcase;
    int kind;               /* 0 grid quantity, else GM_RES_* */
    int32_t qty;            /* GM_QTY_* (kind 0) */
    int32_t code;           /* element type code */
    char name[GM_NAME_MAX]; /* element type as punched */
    int32_t ncomp;          /* values per element record (first record) */
    int64_t n, cap;
    int32_t *id, *sub, *pkind;
    double *val;            /* [n][6] points, [n][ncomp] elements */
    int64_t first_line;
} sblk;

static int rtype_static_kind(int rtype)
{
    return rtype == RT_FORCE ? GM_RES_FORCE : rtype == RT_STRESS ? GM_RES_STRESS
           : rtype == RT_STRAIN ? GM_RES_STRAIN : 0;
}

static sblk *find_sblk(punch_state *s)
{
    int kind = rtype_static_kind(s->rtype);
    int32_t qty = s->rtype == RT_DISP ? GM_QTY_DISPLACEMENT
                  : s->rtype == RT_VELO ? GM_QTY_VELOCITY
                  : s->rtype == RT_ACCE ? GM_QTY_ACCELERATION
                  : s->rtype == RT_SPCF ? GM_QTY_SPCFORCE : 0;
    for (int64_t i = 0; i < s->nsb; i++) {
        sblk *b = &s->sb[i];
        if (b->subcase == s->subcase && b->kind == kind && b->qty == qty
            && (!kind || (b->code == s->etype_code
                          && strcmp(b->name, s->etype_name) == 0)))
            return b;
    }
    if (grow((void **)&s->sb, &s->capsb, s->nsb + 1, sizeof *s->sb))
        return NULL;
    sblk *b = &s->sb[s->nsb++];
    memset(b, 0, sizeof *b);
    b->subcase = s->subcase;
    b->kind = kind;
    b->qty = qty;
    b->code = s->etype_code;
    snprintf(b->name, sizeof b->name, "%s", s->etype_name);
    b->ncomp = -1;
    b->first_line = s->rec_line;
    /* the subcase's result set: titles of its first block */
    gm_results *res = gm_file_results(s->out, s->e);
    if (!res)
        return NULL;
    if (!gm_results_find_set(res, s->subcase)) {
        gm_resultset *rs = gm_results_add_set(res, s->e);
        if (!rs)
            return NULL;
        rs->subcase = s->subcase;
        snprintf(rs->title, sizeof rs->title, "%s", s->title);
        snprintf(rs->subtitle, sizeof rs->subtitle, "%s", s->subtitle);
        snprintf(rs->label, sizeof rs->label, "%s", s->label);
    }
    return b;
}

static int flush_static(punch_state *s)
{
    sblk *b = find_sblk(s);
    if (!b)
        return s->e->status ? s->e->status : nomem(s);
    int nv = b->kind ? s->rec_n : 6;
    if (b->kind) {
        if (b->ncomp < 0)
            b->ncomp = s->rec_n;
        if (s->rec_n != b->ncomp)
            return gm_err_set(s->e, GMSS_E_FORMAT,
                              "%s: line %lld: element %d (type %s) has %d "
                              "values, the first element of the block %d",
                              s->path, (long long)s->rec_line, s->rec_id,
                              b->name, s->rec_n, b->ncomp);
    } else {
        int kind = point_kind(s->rec_type);
        int ok = kind && (s->rec_n == 6
                          || (kind != GM_POINT_GRID && s->rec_n == 1));
        if (!ok || s->cplx)
            return gm_err_set(s->e, GMSS_E_FORMAT,
                              "%s: line %lld: point %d (type '%c') has %d "
                              "values; real static output expects 6 (grid) "
                              "or 1 (scalar)", s->path,
                              (long long)s->rec_line, s->rec_id,
                              s->rec_type ? s->rec_type : ' ', s->rec_n);
        if (b->n > 0 && s->rec_id <= b->id[b->n - 1])
            return gm_err_set(s->e, GMSS_E_FORMAT,
                              "%s: line %lld: point %d after point %d "
                              "(points must ascend, each once)", s->path,
                              (long long)s->rec_line, s->rec_id,
                              b->id[b->n - 1]);
    }
    if (b->n >= GM_MAX_POINTS)
        return gm_err_set(s->e, GMSS_E_LIMIT, "%s: line %lld: more than %d "
                          "records in a block", s->path,
                          (long long)s->rec_line, GM_MAX_POINTS);
    if (b->n == b->cap) {
        int64_t c = b->cap ? 2 * b->cap : 64;
        int32_t *id = realloc(b->id, (size_t)c * sizeof *id);
        if (id)
            b->id = id;
        int32_t *sub = realloc(b->sub, (size_t)c * sizeof *sub);
        if (sub)
            b->sub = sub;
        int32_t *pk = realloc(b->pkind, (size_t)c * sizeof *pk);
        if (pk)
            b->pkind = pk;
        size_t per = (size_t)(nv > 0 ? nv : 1);
        double *v = (size_t)c <= SIZE_MAX / per / sizeof *v
                    ? realloc(b->val, (size_t)c * per * sizeof *v) : NULL;
        if (v)
            b->val = v;
        if (!id || !sub || !pk || !v)
            return nomem(s);
        b->cap = c;
    }
    int64_t i = b->n++;
    b->id[i] = s->rec_id;
    b->sub[i] = b->kind && i > 0 && b->id[i - 1] == s->rec_id
                ? b->sub[i - 1] + 1 : 0;
    b->pkind[i] = b->kind ? 0 : point_kind(s->rec_type);
    double *v = b->val + (size_t)i * (size_t)(nv > 0 ? nv : 1);
    for (int k = 0; k < nv; k++)
        v[k] = k < s->rec_n ? s->rec_v[k] : 0.0;
    return GMSS_OK;
}

static int assemble_static(punch_state *s)
{
    static const char *const qn[5] = { "", "DISPLACEMENTS", "VELOCITY",
                                       "ACCELERATION", "SPCF" };
    static const char *const kn[4] = { "", "ELEMENT FORCES",
                                       "ELEMENT STRESSES", "ELEMENT STRAINS" };
    for (int64_t i = 0; i < s->nsb; i++) {
        sblk *b = &s->sb[i];
        gm_resultset *rs = gm_results_find_set(s->out->results, b->subcase);
        char what[96];
        if (!b->kind) {
            gm_gridres *g = gm_resultset_add_gridres(rs, s->e);
            if (!g)
                return s->e->status;
            g->quantity = b->qty;
            g->npoint = (int32_t)b->n;
            g->point = gm_calloc_array((size_t)(b->n ? b->n : 1),
                                       sizeof *g->point);
            g->value = b->val;
            b->val = NULL;
            if (!g->point)
                return nomem(s);
            for (int64_t k = 0; k < b->n; k++) {
                g->point[k].id = b->id[k];
                g->point[k].kind = b->pkind[k];
                g->point[k].cd = -1;
            }
            snprintf(what, sizeof what, "static subcase %d: %lld points",
                     (int)b->subcase, (long long)b->n);
            if (!gm_file_add_table(s->out, qn[b->qty], -1, -1, what, s->e))
                return s->e->status;
            continue;
        }
        gm_elemres *r = gm_resultset_add_elemres(rs, s->e);
        if (!r)
            return s->e->status;
        snprintf(r->table, sizeof r->table, "%s", kn[b->kind]);
        /* the punch names the type without its leading C (BAR, ELAS2) */
        snprintf(r->etype, sizeof r->etype, "%s%s",
                 b->name[0] == 'C' ? "" : "C", b->name);
        r->etype_code = b->code;
        r->kind = b->kind;
        r->ncomp = b->ncomp > 0 ? b->ncomp : 0;
        r->nitem = b->n;
        r->nmode = 1;
        r->comp = gm_calloc_array((size_t)(r->ncomp ? r->ncomp : 1),
                                  sizeof *r->comp);
        r->eid = b->id;
        r->sub = b->sub;
        r->value = b->val;
        b->id = b->sub = NULL;
        b->val = NULL;
        if (!r->comp)
            return nomem(s);
        punch_comp_names(r);
        snprintf(what, sizeof what, "%s, static subcase %d: %lld rows",
                 r->etype, (int)b->subcase, (long long)b->n);
        if (!gm_file_add_table(s->out, kn[b->kind], -1, -1, what, s->e))
            return s->e->status;
    }
    return GMSS_OK;
}

static int flush_record(punch_state *s)
{
    if (!s->have_rec)
        return GMSS_OK;
    s->have_rec = 0;
    if (s->block_skipped)
        return GMSS_OK;
    if (s->block_static)
        return flush_static(s);
    if (s->rtype == RT_FORCE)
        return flush_element(s);
    return flush_point(s);
}

/* Decide, at a block's first data line, whether its data are kept. */
static int open_block(punch_state *s, int64_t line)
{
    s->block_skipped = 1;
    s->block_static = 0;
    char msg[160];
    int stat_type = s->rtype == RT_DISP || s->rtype == RT_VELO
                    || s->rtype == RT_ACCE || s->rtype == RT_SPCF
                    || s->rtype == RT_FORCE
                    || s->rtype == RT_STRESS || s->rtype == RT_STRAIN;
    if (!s->has_eig && stat_type && s->o->want_results) {
        if (s->o->subcase && s->subcase != s->o->subcase)
            return GMSS_OK;
        if (s->cplx) {
            snprintf(msg, sizeof msg, "complex static %s skipped", s->rname);
            return notice_once(s, "complex-static", msg, line);
        }
        if (rtype_static_kind(s->rtype) && s->etype_code == 0
            && s->etype_name[0] == '\0')
            return gm_err_set(s->e, GMSS_E_FORMAT,
                              "%s: line %lld: %s data without an $ELEMENT "
                              "TYPE = line", s->path, (long long)line,
                              s->rname);
        s->block_static = 1;
        s->block_skipped = 0;
        return GMSS_OK;
    }
    /* an $EIGENVALUE line says the block is modal output; one without a
     * result-type line after $LABEL has lost that line (its mode would be
     * dropped with a notice) */
    if (s->has_eig && s->rtype == RT_NONE)
        return gm_err_set(s->e, GMSS_E_FORMAT,
                          "%s: line %lld: data of mode %d (the $EIGENVALUE "
                          "line at line %lld) in a block without a result "
                          "type line ($EIGENVECTOR, $DISPLACEMENTS, $ELEMENT "
                          "FORCES, ... after $LABEL): a header line missing",
                          s->path, (long long)line, s->mode_id,
                          (long long)s->eig_line);
    /* the types read for result sets only are skipped as before */
    int other = s->rtype == RT_NONE || s->rtype == RT_OTHER
                || s->rtype == RT_VELO || s->rtype == RT_ACCE
                || s->rtype == RT_SPCF || s->rtype == RT_STRESS
                || s->rtype == RT_STRAIN;
    if (other) {
        snprintf(msg, sizeof msg, "result block '%s' skipped (gmss reads "
                 "EIGENVECTOR, modal DISPLACEMENTS and ELEMENT FORCES)",
                 s->rtype == RT_NONE ? "(untitled)" : s->rname);
        return notice_once(s, s->rname, msg, line);
    }
    if (!s->has_eig) {
        if (s->rtype == RT_EIGVEC)
            return gm_err_set(s->e, GMSS_E_FORMAT,
                              "%s: line %lld: EIGENVECTOR data without an "
                              "$EIGENVALUE = ... MODE = ... line", s->path,
                              (long long)line);
        snprintf(msg, sizeof msg, "%s block without $EIGENVALUE (not modal "
                 "output) skipped", s->rname);
        return notice_once(s, "static:" , msg, line);
    }
    s->saw_modal = 1;
    if (s->o->subcase && s->subcase != s->o->subcase)
        return GMSS_OK;
    if (s->rtype == RT_FORCE) {
        if (!s->o->want_elements)
            return GMSS_OK;
        if (s->cplx) {
            snprintf(msg, sizeof msg, "complex ELEMENT FORCES skipped");
            return notice_once(s, "complex-forces", msg, line);
        }
        if (s->etype_code == 0 && s->etype_name[0] == '\0')
            return gm_err_set(s->e, GMSS_E_FORMAT,
                              "%s: line %lld: ELEMENT FORCES data without an "
                              "$ELEMENT TYPE = line", s->path,
                              (long long)line);
    } else if (s->cplx == 1 && s->eig_re != 0) {
        return gm_err_set(s->e, GMSS_E_UNSUPPORTED,
                          "%s: line %lld: mode %d has a damped complex "
                          "eigenvalue (%.8g, %.8g); gmss reads real "
                          "(undamped) modes only", s->path,
                          (long long)s->eig_line, s->mode_id, s->eig_re,
                          s->eig_im);
    } else if (s->cplx == 2) {
        return gm_err_set(s->e, GMSS_E_UNSUPPORTED,
                          "%s: line %lld: magnitude-phase eigenvectors; gmss "
                          "reads real modes only", s->path, (long long)line);
    } else if (s->cplx == 1 && !s->complex_noticed) {
        s->complex_noticed = 1;
        if (gm_file_notice(s->out, &s->o->log,
                           "%s: line %lld: complex eigenvalue output "
                           "(REAL-IMAGINARY) read as real modes: undamped "
                           "roots, radians = imaginary part", s->path,
                           (long long)line) != GMSS_OK)
            return nomem(s);
    }
    s->block_skipped = 0;
    return GMSS_OK;
}

/* Values in the 18-column fields from column 19 on; blank fields end. */
static int add_values(punch_state *s, const char *l, size_t n, int64_t line)
{
    if (n > CONTENT_COLS)
        n = CONTENT_COLS;
    for (size_t a = 18; a < n; a += 18) {
        size_t w = n - a < 18 ? n - a : 18;
        const char *f = l + a;
        size_t fl = w;
        trim(&f, &fl);
        if (fl == 0)
            continue;
        if (s->block_skipped)
            continue;
        if (s->rec_n >= GM_PUNCH_MAX_RECORD)
            return gm_err_set(s->e, GMSS_E_LIMIT,
                              "%s: line %lld: record of id %d has more than "
                              "%d values", s->path, (long long)line,
                              s->rec_id, GM_PUNCH_MAX_RECORD);
        /* NASTRAN punches every result value as a real (E13.6 / E18.6):
         * a bare integer here is the sequence number of columns 73-80
         * that slid into the value columns because a value (or some
         * characters) went missing from the line */
        size_t dg = f[0] == '+' || f[0] == '-';
        while (dg < fl && isdigit((unsigned char)f[dg]))
            dg++;
        if (dg == fl && fl > 0 && isdigit((unsigned char)f[fl - 1])) {
            char cell[24];
            snprintf(cell, sizeof cell, "%.*s", (int)fl, f);
            return gm_err_set(s->e, GMSS_E_FORMAT,
                              "%s: line %lld, columns %zu-%zu: '%s' is an "
                              "integer where a real value is punched (the "
                              "sequence number of columns 73-80 moved into "
                              "the values? a value missing from the line, "
                              "which has %zu columns)", s->path,
                              (long long)line, a + 1, a + w, cell, n);
        }
        double v;
        int rc = parse_nastran_real(f, fl, &v);
        if (rc && s->block_static && rtype_static_kind(s->rtype) && fl == 3
            && strncasecmp(f, "NaN", 3) == 0) {
            v = NAN; /* a component without a bound (result sets) */
            rc = 0;
        }
        if (rc) {
            char cell[24];
            snprintf(cell, sizeof cell, "%.*s", (int)fl, f);
            return gm_err_set(s->e, GMSS_E_FORMAT,
                              "%s: line %lld, columns %zu-%zu: '%s' is %s",
                              s->path, (long long)line, a + 1, a + w, cell,
                              rc == -2 ? "out of range"
                              : strpbrk(cell, "nN") ? "not a finite number (NaN?)"
                                                    : "not a number");
        }
        s->rec_v[s->rec_n++] = v;
    }
    return GMSS_OK;
}

static int data_line(punch_state *s, const char *l, size_t n, int64_t line)
{
    if (starts(l, n, "-CONT-")) {
        if (s->in_result && s->block_skipped && s->block_noticed)
            return GMSS_OK;
        if (!s->have_rec)
            return gm_err_set(s->e, GMSS_E_FORMAT,
                              "%s: line %lld: -CONT- line without a point "
                              "or element line before it", s->path,
                              (long long)line);
        return add_values(s, l, n, line);
    }
    int st = flush_record(s);
    if (st)
        return st;
    if (!s->in_result)
        return gm_err_set(s->e, GMSS_E_FORMAT,
                          "%s: line %lld: data line outside a result block "
                          "(no $TITLE/$EIGENVECTOR header before it)",
                          s->path, (long long)line);
    if (s->block_noticed == 0) {
        s->block_noticed = 1;
        st = open_block(s, line);
        if (st)
            return st;
    }
    if (s->block_skipped)
        return GMSS_OK;
    int64_t id;
    if (parse_int(l, n < 10 ? n : 10, &id) || id < 0 || id > INT32_MAX) {
        char shown[24];
        snprintf(shown, sizeof shown, "%.*s", (int)(n < 10 ? n : 10), l);
        return gm_err_set(s->e, GMSS_E_FORMAT,
                          "%s: line %lld, columns 1-10: '%s' is not a point "
                          "or element id", s->path, (long long)line, shown);
    }
    char type = 0;
    for (size_t i = 10; i < 18 && i < n; i++)
        if (l[i] != ' ') {
            if (type)
                return gm_err_set(s->e, GMSS_E_FORMAT,
                                  "%s: line %lld, columns 11-18: more than "
                                  "one point-type letter", s->path,
                                  (long long)line);
            type = l[i];
        }
    s->have_rec = 1;
    s->rec_id = (int32_t)id;
    s->rec_type = type;
    s->rec_line = line;
    s->rec_n = 0;
    return add_values(s, l, n, line);
}

/* $EIGENVALUE = x MODE = n   or   $EIGENVALUE = (re, im) MODE = n */
static int eigen_line(punch_state *s, const char *l, size_t n, int64_t line)
{
    const char *eq = memchr(l, '=', n);
    const char *modep = NULL;
    for (size_t i = 0; i + 4 <= n; i++)
        if (strncasecmp(l + i, "MODE", 4) == 0)
            modep = l + i;
    int64_t mode = 0;
    double re = 0, im = 0;
    int ok = eq && modep && modep > eq;
    if (ok) {
        const char *a = eq + 1;
        size_t len = (size_t)(modep - a);
        trim(&a, &len);
        if (len > 0 && a[0] == '(') {
            const char *comma = memchr(a, ',', len);
            const char *close = memchr(a, ')', len);
            ok = comma && close && close > comma
                 && parse_nastran_real(a + 1, (size_t)(comma - a - 1), &re) == 0
                 && parse_nastran_real(comma + 1, (size_t)(close - comma - 1),
                                       &im) == 0;
        } else {
            ok = parse_nastran_real(a, len, &re) == 0;
        }
        const char *q = memchr(modep, '=', (size_t)(l + n - modep));
        if (ok && q) {
            size_t ml = (size_t)(l + n - q - 1);
            if (ml > CONTENT_COLS)
                ml = CONTENT_COLS;
            const char *ms = q + 1;
            /* mode number: digits up to the first blank after them */
            trim(&ms, &ml);
            size_t k = 0;
            while (k < ml && isdigit((unsigned char)ms[k]))
                k++;
            ok = parse_int(ms, k, &mode) == 0 && mode >= 0
                 && mode <= INT32_MAX;
            /* "MODE = 12xyz", "MODE = 1.5": not a mode number (was 12, 1) */
            size_t j = k;
            while (ok && j < ml && ms[j] == ' ')
                j++;
            if (ok && j < ml) {
                char shown[24];
                snprintf(shown, sizeof shown, "%.*s",
                         (int)(ml < 20 ? ml : 20), ms);
                return gm_err_set(s->e, GMSS_E_FORMAT,
                                  "%s: line %lld: mode number '%s' is not "
                                  "an integer (text after its digits)",
                                  s->path, (long long)line, shown);
            }
        } else {
            ok = 0;
        }
    }
    if (!ok)
        return gm_err_set(s->e, GMSS_E_FORMAT,
                          "%s: line %lld: cannot read '$EIGENVALUE = value "
                          "MODE = n'", s->path, (long long)line);
    s->has_eig = 1;
    s->eig_re = re;
    s->eig_im = im;
    s->mode_id = (int32_t)mode;
    s->eig_line = line;
    s->block_noticed = 0;
    s->last_eid = -1;
    return GMSS_OK;
}

static int dollar_line(punch_state *s, const char *l, size_t n, int64_t line)
{
    int st = flush_record(s);
    if (st)
        return st;
    if (n > CONTENT_COLS)
        n = CONTENT_COLS;
    int was_label = s->last_was_label;
    s->last_was_label = 0;
    if (starts(l, n, "$TITLE")) {
        s->in_result = 1;
        s->in_card = 0;
        s->rtype = RT_NONE;
        s->rname[0] = '\0';
        s->has_eig = 0;
        s->cplx = 0;
        s->etype_code = 0;
        s->etype_name[0] = '\0';
        s->block_noticed = 0;
        header_text(s->title, sizeof s->title, l, n);
        s->subtitle[0] = s->label[0] = '\0';
        s->any_content = 1;
    } else if (starts(l, n, "$SUBTITLE")) {
        header_text(s->subtitle, sizeof s->subtitle, l, n);
    } else if (starts(l, n, "$LABEL")) {
        header_text(s->label, sizeof s->label, l, n);
        s->last_was_label = 1;
    } else if (starts(l, n, "$REAL-IMAGINARY OUTPUT")) {
        s->cplx = 1;
    } else if (starts(l, n, "$MAGNITUDE-PHASE OUTPUT")) {
        s->cplx = 2;
    } else if (starts(l, n, "$REAL OUTPUT")) {
        s->cplx = 0;
    } else if (starts(l, n, "$SUBCASE ID")) {
        char t[40];
        header_text(t, sizeof t, l, n);
        int64_t v;
        if (parse_int(t, strlen(t), &v) || v < 0 || v > INT32_MAX)
            return gm_err_set(s->e, GMSS_E_FORMAT,
                              "%s: line %lld: bad $SUBCASE ID '%s'", s->path,
                              (long long)line, t);
        s->subcase = (int32_t)v;
        s->block_noticed = 0;
    } else if (starts(l, n, "$EIGENVALUE")) {
        return eigen_line(s, l, n, line);
    } else if (starts(l, n, "$ELEMENT TYPE")) {
        char t[64];
        header_text(t, sizeof t, l, n);
        size_t k = 0;
        while (t[k] && isdigit((unsigned char)t[k]))
            k++;
        int64_t code = 0;
        if (k == 0 || parse_int(t, k, &code) || code > INT32_MAX)
            return gm_err_set(s->e, GMSS_E_FORMAT,
                              "%s: line %lld: bad $ELEMENT TYPE '%s'",
                              s->path, (long long)line, t);
        const char *nm = t + k;
        while (*nm == ' ')
            nm++;
        s->etype_code = (int32_t)code;
        snprintf(s->etype_name, sizeof s->etype_name, "%.*s",
                 (int)strcspn(nm, " "), nm);
        s->block_noticed = 0;
        s->last_eid = -1;
    } else if (starts(l, n, "$EIGENVECTOR")) {
        s->rtype = RT_EIGVEC;
        snprintf(s->rname, sizeof s->rname, "EIGENVECTOR");
    } else if (starts(l, n, "$DISPLACEMENTS")) {
        s->rtype = RT_DISP;
        snprintf(s->rname, sizeof s->rname, "DISPLACEMENTS");
    } else if (starts(l, n, "$ELEMENT FORCES")) {
        s->rtype = RT_FORCE;
        snprintf(s->rname, sizeof s->rname, "ELEMENT FORCES");
    } else if (was_label && s->in_result
               && (starts(l, n, "$VELOCITY") || starts(l, n, "$ACCELERATION")
                   || starts(l, n, "$SPCF")
                   || starts(l, n, "$ELEMENT STRESSES")
                   || starts(l, n, "$ELEMENT STRAINS"))) {
        /* read for result sets; otherwise skipped like any other block */
        s->rtype = starts(l, n, "$VELOCITY") ? RT_VELO
                   : starts(l, n, "$ACCELERATION") ? RT_ACCE
                   : starts(l, n, "$SPCF") ? RT_SPCF
                   : starts(l, n, "$ELEMENT STRESSES") ? RT_STRESS
                                                        : RT_STRAIN;
        const char *a = l + 1;
        size_t len = n - 1;
        trim(&a, &len);
        snprintf(s->rname, sizeof s->rname, "%.*s", (int)len, a);
    } else if (was_label && s->in_result) {
        s->rtype = RT_OTHER;
        const char *a = l + 1;
        size_t len = n - 1;
        trim(&a, &len);
        snprintf(s->rname, sizeof s->rname, "%.*s", (int)len, a);
    }
    /* any other '$' line is a comment */
    return GMSS_OK;
}

/* ---- bulk data (DMIG) ------------------------------------------------------------ */

static int push_field(punch_state *s, const char *a, size_t len)
{
    trim(&a, &len);
    if (len >= FIELD_MAX)
        return gm_err_set(s->e, GMSS_E_FORMAT,
                          "%s: line %lld: bulk-data field '%.*s' too long",
                          s->path, (long long)s->card_line,
                          (int)(len > 40 ? 40 : len), a);
    if (s->nfield > 100000)
        return gm_err_set(s->e, GMSS_E_LIMIT, "%s: line %lld: bulk card with "
                          "more than 100000 fields", s->path,
                          (long long)s->card_line);
    if (grow((void **)&s->field, &s->capfield, s->nfield + 1,
             sizeof *s->field))
        return nomem(s);
    memcpy(s->field[s->nfield], a, len);
    s->field[s->nfield][len] = '\0';
    s->nfield++;
    return GMSS_OK;
}

/* Data fields of one physical card line (field 1 and field 10 excluded). */
static int card_fields(punch_state *s, const char *l, size_t n, int first)
{
    int st = GMSS_OK;
    if (memchr(l, ',', n)) { /* free field */
        size_t i = 0, k = 1, data = 0;
        while (i <= n && st == GMSS_OK) {
            size_t j = i;
            while (j < n && l[j] != ',')
                j++;
            if (k % 10 >= 2) { /* fields 2..9, 12..19, ... */
                st = push_field(s, l + i, j - i);
                data++;
            }
            k++;
            i = j + 1;
        }
        while (st == GMSS_OK && data % 8)
            st = push_field(s, "", 0), data++;
        return st;
    }
    if (n > CONTENT_COLS)
        n = CONTENT_COLS;
    int large = first ? (n >= 8 && memchr(l, '*', n < 8 ? n : 8) != NULL)
                      : (n > 0 && l[0] == '*');
    size_t w = large ? 16 : 8, nf = large ? 4 : 8;
    for (size_t f = 0; f < nf && st == GMSS_OK; f++) {
        size_t a = 8 + f * w;
        if (a >= n)
            st = push_field(s, "", 0);
        else
            st = push_field(s, l + a, n - a < w ? n - a : w);
    }
    return st;
}

static int field_int(punch_state *s, int64_t k, int64_t *v, const char *what)
{
    const char *f = k < s->nfield ? s->field[k] : "";
    if (parse_int(f, strlen(f), v))
        return gm_err_set(s->e, GMSS_E_FORMAT,
                          "%s: line %lld: DMIG %s: %s '%s' is not an integer",
                          s->path, (long long)s->card_line,
                          s->nfield ? s->field[0] : "?", what, f);
    return GMSS_OK;
}

static dmig_build *find_dmig(punch_state *s, const char *name)
{
    for (int64_t i = 0; i < s->ndm; i++)
        if (strcmp(s->dm[i].name, name) == 0)
            return &s->dm[i];
    if (grow((void **)&s->dm, &s->capdm, s->ndm + 1, sizeof *s->dm))
        return NULL;
    dmig_build *d = &s->dm[s->ndm++];
    memset(d, 0, sizeof *d);
    snprintf(d->name, sizeof d->name, "%s", name);
    return d;
}

static int dof_check(punch_state *s, int64_t g, int64_t c, int64_t line,
                     const char *what)
{
    if (g < 1 || g > INT32_MAX || c < 0 || c > 6)
        return gm_err_set(s->e, GMSS_E_FORMAT,
                          "%s: line %lld: DMIG %s: %s grid %lld component "
                          "%lld (grid >= 1, component 0..6)", s->path,
                          (long long)line, s->field[0], what, (long long)g,
                          (long long)c);
    return GMSS_OK;
}

/* A real matrix (TIN 1, 2) has no imaginary parts: text in a B field is
 * a value cut across the A and B fields ("1.556+2" read as 1.55, "6+2"
 * beside it) or a complex matrix with a wrong TIN. */
static int dmig_b_check(punch_state *s, const dmig_build *d)
{
    if (!d->b_line || !d->have_header || d->tin > 2)
        return GMSS_OK;
    return gm_err_set(s->e, GMSS_E_FORMAT,
                      "%s: line %lld: DMIG %s: '%s' in the B (imaginary "
                      "part) field of a real matrix (TIN %d, header at line "
                      "%lld): a value cut across two fields?", s->path,
                      (long long)d->b_line, d->name, d->b_text, d->tin,
                      (long long)d->header_line);
}

static int flush_card(punch_state *s)
{
    if (!s->in_card)
        return GMSS_OK;
    s->in_card = 0;
    if (!s->card_is_dmig || !s->o->want_matrices)
        return GMSS_OK;
    if (s->nfield < 4 || s->field[0][0] == '\0')
        return gm_err_set(s->e, GMSS_E_FORMAT,
                          "%s: line %lld: DMIG card without a name", s->path,
                          (long long)s->card_line);
    dmig_build *d = find_dmig(s, s->field[0]);
    if (!d)
        return nomem(s);
    int64_t gj, cj;
    int st = field_int(s, 1, &gj, "GJ");
    if (st)
        return st;
    if (gj == 0) { /* header: NAME 0 IFO TIN TOUT POLAR - NCOL */
        int64_t ifo, tin;
        if ((st = field_int(s, 2, &ifo, "IFO")) || (st = field_int(s, 3, &tin, "TIN")))
            return st;
        if (d->have_header)
            return gm_err_set(s->e, GMSS_E_FORMAT,
                              "%s: line %lld: second DMIG header for %s "
                              "(first at line %lld)", s->path,
                              (long long)s->card_line, d->name,
                              (long long)d->header_line);
        if (tin < 1 || tin > 4 || ifo < 1 || ifo > 9)
            return gm_err_set(s->e, GMSS_E_FORMAT,
                              "%s: line %lld: DMIG %s header: IFO %lld / TIN "
                              "%lld out of range", s->path,
                              (long long)s->card_line, d->name,
                              (long long)ifo, (long long)tin);
        d->have_header = 1;
        d->form = (int32_t)ifo;
        d->tin = (int32_t)tin;
        d->header_line = s->card_line;
        return dmig_b_check(s, d); /* column cards before their header */
    }
    if ((st = field_int(s, 2, &cj, "CJ")))
        return st;
    if ((st = dof_check(s, gj, cj, s->card_line, "column")))
        return st;
    for (int64_t k = 4; k + 1 < s->nfield; k += 4) {
        const char *g = s->field[k], *c = k + 1 < s->nfield ? s->field[k + 1] : "";
        const char *a = k + 2 < s->nfield ? s->field[k + 2] : "";
        if (!g[0] && !c[0] && !a[0])
            continue; /* padding at the end of a line */
        int64_t gi, ci;
        double v;
        if ((st = field_int(s, k, &gi, "row grid"))
            || (st = field_int(s, k + 1, &ci, "row component")))
            return st;
        if ((st = dof_check(s, gi, ci, s->card_line, "row")))
            return st;
        const char *bf = k + 3 < s->nfield ? s->field[k + 3] : "";
        if (bf[0] && !d->b_line) {
            d->b_line = s->card_line;
            snprintf(d->b_text, sizeof d->b_text, "%s", bf);
        }
        if ((st = dmig_b_check(s, d)))
            return st;
        int rc = parse_nastran_real(a, strlen(a), &v);
        if (rc)
            return gm_err_set(s->e, GMSS_E_FORMAT,
                              "%s: line %lld: DMIG %s column (%lld,%lld) row "
                              "(%lld,%lld): value '%s' is %s", s->path,
                              (long long)s->card_line, d->name,
                              (long long)gj, (long long)cj, (long long)gi,
                              (long long)ci, a,
                              rc == -2 ? "out of range" : "not a finite number");
        if (grow((void **)&d->term, &d->capterm, d->nterm + 1,
                 sizeof *d->term))
            return nomem(s);
        dmig_term *t = &d->term[d->nterm++];
        t->gj = (int32_t)gj;
        t->cj = (int32_t)cj;
        t->gi = (int32_t)gi;
        t->ci = (int32_t)ci;
        t->a = v;
        t->line = s->card_line;
    }
    return GMSS_OK;
}

static int card_start(punch_state *s, const char *l, size_t n, int64_t line)
{
    int st = flush_record(s);
    if (!st)
        st = flush_card(s);
    if (st)
        return st;
    s->in_result = 0;
    s->any_content = 1;
    size_t k = 0;
    while (k < n && k < 8 && l[k] != ',' && l[k] != ' ' && l[k] != '*')
        k++;
    char name[16];
    snprintf(name, sizeof name, "%.*s", (int)k, l);
    for (char *c = name; *c; c++)
        *c = (char)toupper((unsigned char)*c);
    s->in_card = 1;
    s->card_line = line;
    s->nfield = 0;
    s->card_is_dmig = strcmp(name, "DMIG") == 0;
    if (!s->card_is_dmig) {
        if (strcmp(name, "ENDDATA") && strcmp(name, "BEGIN"))
        {
            char msg[96];
            snprintf(msg, sizeof msg, "bulk data card %s skipped (gmss reads "
                     "DMIG)", name);
            char key[40];
            snprintf(key, sizeof key, "card:%s", name);
            return notice_once(s, key, msg, line);
        }
        return GMSS_OK;
    }
    return card_fields(s, l, n, 1);
}

/* ---- assembly -------------------------------------------------------------------- */

static int cmp_mode(const void *a, const void *b)
{
    const mode_rec *x = a, *y = b;
    return (x->id > y->id) - (x->id < y->id);
}

static int cmp_point(const void *a, const void *b)
{
    const point_rec *x = a, *y = b;
    if (x->mode_id != y->mode_id)
        return (x->mode_id > y->mode_id) - (x->mode_id < y->mode_id);
    return (x->id > y->id) - (x->id < y->id);
}

static int32_t mode_index(const gm_modeset *m, int32_t id)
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

static int assemble_set(punch_state *s, set_build *b)
{
    gm_modeset *m = gm_file_add_set(s->out, s->e);
    if (!m)
        return s->e->status;
    m->subcase = b->subcase;
    snprintf(m->title, sizeof m->title, "%s", b->title);
    snprintf(m->source_table, sizeof m->source_table, "%s",
             b->source[0] ? b->source : "ELEMENT FORCES");
    qsort(b->mode, (size_t)b->nmode, sizeof *b->mode, cmp_mode);
    m->mode = gm_calloc_array((size_t)b->nmode, sizeof *m->mode);
    if (!m->mode)
        return nomem(s);
    m->nmode = (int32_t)b->nmode;
    int any_shapes = 0;
    for (int64_t k = 0; k < b->nmode; k++) {
        gm_mode *x = &m->mode[k];
        x->id = b->mode[k].id;
        x->order = x->id;
        x->eigenvalue = b->mode[k].eigenvalue;
        x->radians = b->mode[k].radians;              /* sqrt(|lambda|) */
        x->cycles = b->mode[k].radians / TWO_PI;      /* f = omega / 2 pi */
        x->genmass = NAN;
        x->genstiff = NAN;
        any_shapes |= b->mode[k].has_shapes;
    }
    if (!any_shapes)
        return GMSS_OK;
    for (int64_t k = 0; k < b->nmode; k++)
        if (!b->mode[k].has_shapes)
            return gm_err_set(s->e, GMSS_E_FORMAT,
                              "%s: line %lld: subcase %d mode %d has no "
                              "eigenvector block while other modes have one",
                              s->path, (long long)b->mode[k].line,
                              b->subcase, b->mode[k].id);
    if (!s->o->want_shapes)
        return GMSS_OK;
    /* points: the ids of the first mode; every mode must list the same */
    qsort(b->pt, (size_t)b->npt, sizeof *b->pt, cmp_point);
    int64_t np = 0;
    while (np < b->npt && b->pt[np].mode_id == b->pt[0].mode_id)
        np++;
    if (np > GM_MAX_POINTS)
        return gm_err_set(s->e, GMSS_E_LIMIT, "%s: subcase %d: %lld points",
                          s->path, b->subcase, (long long)np);
    for (int64_t i = 1; i < b->npt; i++)
        if (b->pt[i].mode_id == b->pt[i - 1].mode_id
            && b->pt[i].id == b->pt[i - 1].id)
            return gm_err_set(s->e, GMSS_E_FORMAT,
                              "%s: line %lld: point %d appears twice in mode "
                              "%d (first at line %lld)", s->path,
                              (long long)b->pt[i].line, b->pt[i].id,
                              b->pt[i].mode_id, (long long)b->pt[i - 1].line);
    if (b->npt != np * b->nmode)
        goto mismatch;
    m->npoint = (int32_t)np;
    m->point = gm_calloc_array((size_t)np, sizeof *m->point);
    m->shape = gm_calloc_array((size_t)b->npt * 6, sizeof *m->shape);
    if (!m->point || !m->shape)
        return nomem(s);
    for (int64_t p = 0; p < np; p++) {
        m->point[p].id = b->pt[p].id;
        m->point[p].kind = b->pt[p].kind;
        m->point[p].cd = -1;
    }
    for (int64_t k = 0; k < b->nmode; k++)
        for (int64_t p = 0; p < np; p++) {
            const point_rec *r = &b->pt[k * np + p];
            if (r->mode_id != m->mode[k].id || r->id != m->point[p].id)
                goto mismatch;
            memcpy(m->shape + ((size_t)k * (size_t)np + (size_t)p) * 6, r->v,
                   sizeof r->v);
        }
    return GMSS_OK;
mismatch:
    for (int64_t i = 0; i < b->npt; i++) {
        /* find the first mode whose point list differs from the first's */
        int64_t k = i / (np ? np : 1), p = i % (np ? np : 1);
        if (k >= b->nmode || b->pt[i].id != b->pt[p].id
            || b->pt[i].mode_id != b->mode[k].id)
            return gm_err_set(s->e, GMSS_E_FORMAT,
                              "%s: line %lld: subcase %d mode %d lists "
                              "points other than mode %d's %lld points "
                              "(point %d here)", s->path,
                              (long long)b->pt[i].line, b->subcase,
                              b->pt[i].mode_id, b->pt[0].mode_id,
                              (long long)np, b->pt[i].id);
    }
    return gm_err_set(s->e, GMSS_E_FORMAT,
                      "%s: subcase %d: modes list different numbers of points",
                      s->path, b->subcase);
}

typedef struct item_key {
    int32_t eid, sub;
    int64_t idx;
} item_key;

static int cmp_item(const void *a, const void *b)
{
    const item_key *x = a, *y = b;
    if (x->eid != y->eid)
        return (x->eid > y->eid) - (x->eid < y->eid);
    return (x->sub > y->sub) - (x->sub < y->sub);
}

static int assemble_elem(punch_state *s, elem_build *eb)
{
    gm_modeset *m = gm_file_find_set(s->out, eb->subcase);
    if (!m || eb->nrec == 0)
        return GMSS_OK;
    /* items: the records of the first mode seen, in file order */
    const int32_t m0 = eb->rec[0].mode_id;
    int64_t ni = 0;
    int32_t ncomp = 0;
    while (ni < eb->nrec && eb->rec[ni].mode_id == m0)
        ni++;
    for (int64_t i = 0; i < eb->nrec; i++)
        if (eb->rec[i].n > ncomp)
            ncomp = eb->rec[i].n;
    if (eb->nrec != ni * m->nmode)
        return gm_err_set(s->e, GMSS_E_FORMAT,
                          "%s: line %lld: element type %s (%d) subcase %d: "
                          "%lld records for %d modes of %lld elements each "
                          "(every mode must list the same elements)", s->path,
                          (long long)eb->first_line, eb->name, eb->code,
                          eb->subcase, (long long)eb->nrec, m->nmode,
                          (long long)ni);
    item_key *key = gm_calloc_array((size_t)ni, sizeof *key);
    unsigned char *seen = gm_calloc_array((size_t)eb->nrec, 1);
    gm_elemres *r = gm_modeset_add_elemres(m, s->e);
    if (!key || !seen || !r) {
        free(key);
        free(seen);
        return r ? nomem(s) : s->e->status;
    }
    snprintf(r->table, sizeof r->table, "ELEMENT FORCES");
    snprintf(r->etype, sizeof r->etype, "%s", eb->name);
    r->etype_code = eb->code;
    r->kind = GM_RES_FORCE;
    r->ncomp = ncomp;
    r->nitem = ni;
    r->nmode = m->nmode;
    r->comp = gm_calloc_array((size_t)ncomp, sizeof *r->comp);
    r->eid = gm_calloc_array((size_t)ni, sizeof *r->eid);
    r->sub = gm_calloc_array((size_t)ni, sizeof *r->sub);
    r->value = gm_calloc_array((size_t)eb->nrec * (size_t)ncomp,
                               sizeof *r->value);
    int st = GMSS_OK;
    if (!r->comp || !r->eid || !r->sub || !r->value) {
        st = nomem(s);
        goto done;
    }
    punch_comp_names(r);
    for (int64_t i = 0; i < ni; i++) {
        r->eid[i] = eb->rec[i].eid;
        r->sub[i] = eb->rec[i].sub;
        key[i].eid = r->eid[i];
        key[i].sub = r->sub[i];
        key[i].idx = i;
    }
    qsort(key, (size_t)ni, sizeof *key, cmp_item);
    /* every record of one position in an element (sub 0, 1, ...) has as
     * many values as the first such record: a shorter one lost a -CONT-
     * line (or values), which used to be filled with NaN */
    int32_t maxsub = 0;
    for (int64_t i = 0; i < eb->nrec; i++)
        if (eb->rec[i].sub > maxsub)
            maxsub = eb->rec[i].sub;
    int64_t *first = gm_calloc_array((size_t)maxsub + 1, sizeof *first);
    if (!first) {
        st = nomem(s);
        goto done;
    }
    for (int32_t q = 0; q <= maxsub; q++)
        first[q] = -1;
    for (int64_t i = 0; i < eb->nrec; i++) {
        const elem_rec *x = &eb->rec[i];
        int64_t j = first[x->sub];
        if (j < 0)
            first[x->sub] = j = i;
        if (eb->rec[j].n != x->n) {
            free(first);
            st = gm_err_set(s->e, GMSS_E_FORMAT,
                            "%s: line %lld: element %d (type %s) mode %d has "
                            "%d values, element %d mode %d at line %lld has "
                            "%d (a -CONT- line or values missing?)", s->path,
                            (long long)x->line, x->eid, eb->name, x->mode_id,
                            x->n, eb->rec[j].eid, eb->rec[j].mode_id,
                            (long long)eb->rec[j].line, eb->rec[j].n);
            goto done;
        }
    }
    free(first);
    /* positions whose records are shorter than the longest (a layout that
     * punches fewer values there) keep NAN in the components they lack */
    for (size_t q = 0; q < eb->nrec * (size_t)ncomp; q++)
        r->value[q] = NAN;
    for (int64_t i = 0; i < eb->nrec; i++) {
        const elem_rec *x = &eb->rec[i];
        int32_t k = mode_index(m, x->mode_id);
        item_key probe = { x->eid, x->sub, 0 };
        item_key *hit = bsearch(&probe, key, (size_t)ni, sizeof *key,
                                cmp_item);
        if (k < 0 || !hit) {
            st = gm_err_set(s->e, GMSS_E_FORMAT,
                            "%s: line %lld: element %d (type %s) in mode %d "
                            "is not among mode %d's elements", s->path,
                            (long long)x->line, x->eid, eb->name, x->mode_id,
                            m0);
            goto done;
        }
        size_t slot = (size_t)k * (size_t)ni + (size_t)hit->idx;
        if (seen[slot]) {
            st = gm_err_set(s->e, GMSS_E_FORMAT,
                            "%s: line %lld: element %d (type %s) appears "
                            "twice for mode %d", s->path, (long long)x->line,
                            x->eid, eb->name, x->mode_id);
            goto done;
        }
        seen[slot] = 1;
        if (x->n > 0)
            memcpy(r->value + slot * (size_t)ncomp, eb->val + x->off,
                   (size_t)x->n * sizeof(double));
    }
done:
    free(key);
    free(seen);
    return st;
}

typedef struct dof {
    int32_t g, c;
} dof;

static int cmp_dof(const void *a, const void *b)
{
    const dof *x = a, *y = b;
    if (x->g != y->g)
        return (x->g > y->g) - (x->g < y->g);
    return (x->c > y->c) - (x->c < y->c);
}

/* Sort and deduplicate n dofs in place; returns the unique count. */
static int64_t unique_dofs(dof *d, int64_t n)
{
    qsort(d, (size_t)n, sizeof *d, cmp_dof);
    int64_t u = 0;
    for (int64_t i = 0; i < n; i++)
        if (u == 0 || cmp_dof(&d[u - 1], &d[i]) != 0)
            d[u++] = d[i];
    return u;
}

static int64_t dof_index(const dof *d, int64_t n, int32_t g, int32_t c)
{
    dof key = { g, c };
    const dof *hit = bsearch(&key, d, (size_t)n, sizeof *d, cmp_dof);
    return hit ? hit - d : -1;
}

typedef struct csc_entry {
    int64_t col, row;
    double v;
    int64_t line;
} csc_entry;

static int cmp_entry(const void *a, const void *b)
{
    const csc_entry *x = a, *y = b;
    if (x->col != y->col)
        return (x->col > y->col) - (x->col < y->col);
    return (x->row > y->row) - (x->row < y->row);
}

static int assemble_dmig(punch_state *s, dmig_build *d)
{
    if (!d->have_header)
        return gm_err_set(s->e, GMSS_E_FORMAT,
                          "%s: line %lld: DMIG %s has column cards but no "
                          "header card (NAME 0 IFO TIN ...)", s->path,
                          (long long)(d->nterm ? d->term[0].line : 0),
                          d->name);
    char what[96];
    if (d->tin > 2) {
        snprintf(what, sizeof what, "DMIG form %d complex: skipped", d->form);
        if (!gm_file_add_table(s->out, d->name, -1, -1, what, s->e))
            return s->e->status;
        if (gm_file_notice(s->out, &s->o->log, "%s: line %lld: DMIG %s is "
                           "complex (TIN %d): skipped, gmss reads real "
                           "matrices only", s->path,
                           (long long)d->header_line, d->name, d->tin))
            return nomem(s);
        return GMSS_OK;
    }
    const int square = d->form != 2 && d->form != 9;
    const int sym = d->form == 6;
    int64_t nt = d->nterm;
    dof *rows = gm_calloc_array((size_t)(2 * nt + 1), sizeof *rows);
    dof *cols = gm_calloc_array((size_t)(2 * nt + 1), sizeof *cols);
    csc_entry *ent = gm_calloc_array((size_t)(nt + 1), sizeof *ent);
    int st = GMSS_OK;
    if (!rows || !cols || !ent) {
        st = nomem(s);
        goto done;
    }
    int64_t nr = 0, nc = 0;
    for (int64_t k = 0; k < nt; k++) {
        const dmig_term *t = &d->term[k];
        rows[nr++] = (dof){ t->gi, t->ci };
        cols[nc++] = (dof){ t->gj, t->cj };
        if (square) {
            rows[nr++] = (dof){ t->gj, t->cj };
            cols[nc++] = (dof){ t->gi, t->ci };
        }
    }
    nr = unique_dofs(rows, nr);
    nc = unique_dofs(cols, nc);
    if (nr > INT32_MAX || nc > INT32_MAX) {
        st = gm_err_set(s->e, GMSS_E_LIMIT, "%s: DMIG %s too large", s->path,
                        d->name);
        goto done;
    }
    for (int64_t k = 0; k < nt; k++) {
        const dmig_term *t = &d->term[k];
        int64_t i = dof_index(rows, nr, t->gi, t->ci);
        int64_t j = dof_index(cols, nc, t->gj, t->cj);
        if (sym && i > j) { /* keep the upper triangle */
            int64_t tmp = i;
            i = j;
            j = tmp;
        }
        ent[k] = (csc_entry){ j, i, t->a, t->line };
    }
    qsort(ent, (size_t)nt, sizeof *ent, cmp_entry);
    for (int64_t k = 1; k < nt; k++)
        if (ent[k].col == ent[k - 1].col && ent[k].row == ent[k - 1].row) {
            st = gm_err_set(s->e, GMSS_E_FORMAT,
                            "%s: line %lld: DMIG %s: term (row %d/%d, column "
                            "%d/%d) given twice (also line %lld)%s", s->path,
                            (long long)ent[k].line, d->name,
                            rows[ent[k].row].g, rows[ent[k].row].c,
                            cols[ent[k].col].g, cols[ent[k].col].c,
                            (long long)ent[k - 1].line,
                            sym ? " -- form 6 takes one triangle only" : "");
            goto done;
        }
    gm_matrix *a = gm_file_add_matrix(s->out, s->e);
    if (!a) {
        st = s->e->status;
        goto done;
    }
    snprintf(a->name, sizeof a->name, "%s", d->name);
    a->nrow = (int32_t)nr;
    a->ncol = (int32_t)nc;
    a->form = d->form;
    a->precision = d->tin == 1 ? 4 : 8;
    a->nnz = nt;
    a->colptr = gm_calloc_array((size_t)nc + 1, sizeof *a->colptr);
    a->rowind = gm_calloc_array((size_t)(nt ? nt : 1), sizeof *a->rowind);
    a->val = gm_calloc_array((size_t)(nt ? nt : 1), sizeof *a->val);
    a->row_grid = gm_calloc_array((size_t)(nr ? nr : 1), sizeof(int32_t));
    a->row_comp = gm_calloc_array((size_t)(nr ? nr : 1), sizeof(int32_t));
    a->col_grid = gm_calloc_array((size_t)(nc ? nc : 1), sizeof(int32_t));
    a->col_comp = gm_calloc_array((size_t)(nc ? nc : 1), sizeof(int32_t));
    if (!a->colptr || !a->rowind || !a->val || !a->row_grid || !a->row_comp
        || !a->col_grid || !a->col_comp) {
        st = nomem(s);
        goto done;
    }
    for (int64_t k = 0; k < nt; k++) {
        a->colptr[ent[k].col + 1]++;
        a->rowind[k] = (int32_t)ent[k].row;
        a->val[k] = ent[k].v;
    }
    for (int64_t j = 0; j < nc; j++)
        a->colptr[j + 1] += a->colptr[j];
    for (int64_t i = 0; i < nr; i++) {
        a->row_grid[i] = rows[i].g;
        a->row_comp[i] = rows[i].c;
    }
    for (int64_t j = 0; j < nc; j++) {
        a->col_grid[j] = cols[j].g;
        a->col_comp[j] = cols[j].c;
    }
    snprintf(what, sizeof what, "DMIG %lld x %lld form %d%s, %lld terms",
             (long long)nr, (long long)nc, d->form,
             sym ? " (upper triangle stored)" : "", (long long)nt);
    if (!gm_file_add_table(s->out, d->name, -1, -1, what, s->e))
        st = s->e->status;
done:
    free(rows);
    free(cols);
    free(ent);
    return st;
}

static int assemble(punch_state *s)
{
    int st;
    for (int64_t i = 0; i < s->nset; i++) {
        if ((st = assemble_set(s, &s->set[i])))
            return st;
        set_build *b = &s->set[i];
        char what[96];
        snprintf(what, sizeof what, "subcase %d: %lld modes%s", b->subcase,
                 (long long)b->nmode, b->npt ? ", eigenvectors" : "");
        if (!gm_file_add_table(s->out, b->source[0] ? b->source
                                                    : "ELEMENT FORCES",
                               -1, -1, what, s->e))
            return s->e->status;
    }
    for (int64_t i = 0; i < s->nel; i++)
        if ((st = assemble_elem(s, &s->el[i])))
            return st;
    for (int64_t i = 0; i < s->ndm; i++)
        if ((st = assemble_dmig(s, &s->dm[i])))
            return st;
    return assemble_static(s);
}

static void state_free(punch_state *s)
{
    for (int64_t i = 0; i < s->nset; i++) {
        free(s->set[i].mode);
        free(s->set[i].pt);
        free(s->set[i].hslot);
    }
    free(s->set);
    for (int64_t i = 0; i < s->nel; i++) {
        free(s->el[i].rec);
        free(s->el[i].val);
    }
    free(s->el);
    for (int64_t i = 0; i < s->ndm; i++)
        free(s->dm[i].term);
    free(s->dm);
    for (int64_t i = 0; i < s->nsb; i++) {
        free(s->sb[i].id);
        free(s->sb[i].sub);
        free(s->sb[i].pkind);
        free(s->sb[i].val);
    }
    free(s->sb);
    free(s->field);
}

/* ---- driver ---------------------------------------------------------------------- */

static int read_lines(punch_state *s, const gm_map *m)
{
    const char *p = (const char *)m->p, *end = p + m->size;
    int64_t line = 0;
    int st = GMSS_OK;
    while (p < end && st == GMSS_OK) {
        const char *nl = memchr(p, '\n', (size_t)(end - p));
        const char *b = nl ? nl : end;
        const char *l = p;
        p = nl ? nl + 1 : end;
        line++;
        if (b > l && b[-1] == '\r')
            b--;
        size_t n = (size_t)(b - l);
        const char *cr = memchr(l, '\r', n);
        if (cr) {
            st = gm_err_set(s->e, GMSS_E_FORMAT,
                            "%s: line %lld, column %lld: a carriage return "
                            "inside a line (CR-only line ends?); gmss reads "
                            "LF or CR LF line ends", s->path,
                            (long long)line, (long long)(cr - l + 1));
            break;
        }
        size_t k = 0;
        while (k < n && (l[k] == ' ' || l[k] == '\t'))
            k++;
        if (k == n)
            continue; /* blank */
        const char c = l[0];
        if (c == '$') {
            if (s->in_card && starts(l, n, "$TITLE"))
                st = flush_card(s);
            if (st == GMSS_OK && !s->in_card)
                st = dollar_line(s, l, n, line);
            continue; /* else a comment inside a bulk card */
        }
        if (s->in_card && (c == '+' || c == '*' || c == ',' || c == ' ')) {
            if (s->card_is_dmig)
                st = card_fields(s, l, n, 0);
            continue;
        }
        if (isalpha((unsigned char)c)) {
            st = card_start(s, l, n, line);
            continue;
        }
        if (c == ' ' || c == '-' || isdigit((unsigned char)c)) {
            if (s->in_card) {
                st = flush_card(s);
                if (st)
                    break;
            }
            st = data_line(s, l, n, line);
            continue;
        }
        char shown[24];
        snprintf(shown, sizeof shown, "%.*s", (int)(n < 20 ? n : 20), l);
        for (char *q = shown; *q; q++)
            if (!isprint((unsigned char)*q))
                *q = '?';
        st = gm_err_set(s->e, GMSS_E_FORMAT,
                        "%s: line %lld: not punch output: '%s'", s->path,
                        (long long)line, shown);
    }
    if (st == GMSS_OK)
        st = flush_record(s);
    if (st == GMSS_OK)
        st = flush_card(s);
    return st;
}

/* Bulk data cards a NASTRAN model file commonly starts with (after '$'
 * comments): such a file is read like a punch file's bulk data, DMIG
 * cards anywhere in it, the other cards skipped with a notice. */
static const char *const bulk_first[] = {
    "BEGIN BULK", "BEGIN SUPER", "GRID", "SPOINT", "EPOINT", "CORD1",
    "CORD2", "CBAR", "CBEAM", "CBUSH", "CELAS", "CMASS", "CONM1", "CONM2",
    "CONROD", "CQUAD", "CTRIA", "CROD", "CTUBE", "CHEXA", "CPENTA", "CTETRA",
    "CSHEAR", "CDAMP", "CVISC", "MAT1", "MAT2", "MAT8", "MAT9", "PBAR",
    "PBEAM", "PBUSH", "PELAS", "PROD", "PSHELL", "PSOLID", "PCOMP", "RBE2",
    "RBE3", "RBAR", "SPC", "SPC1", "ASET", "ASET1", "QSET1", "SUPORT",
    "EIGRL", "EIGR", "PARAM", "INCLUDE", "MPC", "ENDDATA"};

static int bulk_card_line(const char *s, size_t len)
{
    for (size_t i = 0; i < sizeof bulk_first / sizeof bulk_first[0]; i++) {
        size_t k = strlen(bulk_first[i]);
        if (len < k || strncmp(s, bulk_first[i], k) != 0)
            continue;
        /* the name ends (or continues into its digits: CQUAD4, CORD2R) */
        size_t j = k;
        while (j < len && (isdigit((unsigned char)s[j])
                           || (j < 8 && isupper((unsigned char)s[j]))))
            j++;
        if (strcmp(bulk_first[i], "BEGIN BULK") == 0 || j == len
            || s[j] == ' ' || s[j] == '*' || s[j] == '\t' || s[j] == '\r')
            return 1;
        /* free field: a number or an empty field next, not a CSV header's
         * column name ("GRID,T1,T2") */
        if (s[j] == ',' && (j + 1 == len || strchr("0123456789+-., \r",
                                                   s[j + 1])))
            return 1;
    }
    return 0;
}

int gm_punch_sniff(const unsigned char *p, int64_t n)
{
    if (!p || n <= 0 || memchr(p, '\0', (size_t)n))
        return 0;
    const char *s = (const char *)p, *end = s + n;
    int first = 1; /* no line but comments and blanks yet */
    for (int lines = 0; s < end && lines < 40; lines++) {
        const char *nl = memchr(s, '\n', (size_t)(end - s));
        size_t len = (size_t)((nl ? nl : end) - s);
        if (starts(s, len, "$TITLE") || starts(s, len, "$SUBTITLE")
            || starts(s, len, "$LABEL") || starts(s, len, "$EIGENVECTOR")
            || starts(s, len, "DMIG ") || starts(s, len, "DMIG*")
            || starts(s, len, "DMIG,"))
            return 1;
        size_t k = 0;
        while (k < len && (s[k] == ' ' || s[k] == '\t' || s[k] == '\r'))
            k++;
        if (first && k < len && s[0] != '$') {
            if (bulk_card_line(s, len))
                return 1;
            first = 0;
        }
        if (!nl)
            break;
        s = nl + 1;
    }
    return 0;
}

int gm_punch_read(const char *path, const gm_read_opts *o, gm_file *out,
                  gm_err *e)
{
    if (!path || !out)
        return gm_err_set(e, GMSS_E_ARG, "gm_punch_read: NULL argument");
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
    snprintf(out->format, sizeof out->format, "punch");
    snprintf(out->variant, sizeof out->variant, "text");
    punch_state *s = calloc(1, sizeof *s);
    if (!s) {
        gm_map_close(&m);
        return gm_err_set(e, GMSS_E_NOMEM, "%s: out of memory", path);
    }
    s->path = path;
    s->o = o;
    s->out = out;
    s->e = e;
    s->last_eid = -1;
    s->last_set = s->last_el = -1;
    gm_map_sequential(&m);
    gm_numloc loc;
    st = gm_numloc_begin(&loc, e);
    if (st == GMSS_OK) {
        if (memchr(m.p, '\0', (size_t)m.size))
            st = gm_err_set(e, GMSS_E_FORMAT, "%s: contains NUL bytes: not "
                            "a text punch file", path);
        else
            st = read_lines(s, &m);
        gm_numloc_end(&loc);
    }
    if (st == GMSS_OK && !s->any_content)
        st = gm_err_set(e, GMSS_E_FORMAT, "%s: no punch result block "
                        "($TITLE ...) or DMIG card", path);
    if (st == GMSS_OK)
        st = assemble(s);
    if (st == GMSS_OK && o->subcase && s->saw_modal
        && !gm_file_find_set(out, o->subcase))
        st = gm_err_set(e, GMSS_E_NOTFOUND, "%s: subcase %d not found",
                        path, o->subcase);
    state_free(s);
    free(s);
    gm_map_close(&m);
    if (st)
        gm_file_free(out);
    return st;
}
