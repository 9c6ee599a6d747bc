/* cbread.c — a Craig–Bampton spacecraft from NASTRAN matrices (cbread.h). */
#include "cbread.h"

#include <ctype.h>
#include <errno.h>
#include <float.h>
#include <limits.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <strings.h>

#include "detect.h"
#include "dti.h"
#include "op4.h"

/* ---- row lists -------------------------------------------------------- */

static int parse_int(const char *s, const char *end, long *v)
{
    if (s == end)
        return -1;
    long a = 0;
    for (const char *p = s; p < end; p++) {
        if (!isdigit((unsigned char)*p) || a > 999999999L)
            return -1;
        a = a * 10 + (*p - '0');
    }
    *v = a;
    return 0;
}

int gm_cb_parse_rows(const char *spec, int32_t n, int32_t *rows, int32_t cap,
                     int32_t *count, gm_err *e)
{
    *count = 0;
    if (!spec || !*spec)
        return gm_err_set(e, GMSS_E_FORMAT, "empty b-set row list");
    const char *p = spec;
    while (*p) {
        while (*p == ' ' || *p == '\t')
            p++;
        const char *t = p;
        while (*p && *p != ',')
            p++;
        const char *te = p;
        while (te > t && (te[-1] == ' ' || te[-1] == '\t'))
            te--;
        const char *dash = memchr(t, '-', (size_t)(te - t));
        long a, b;
        int bad = dash ? parse_int(t, dash, &a) || parse_int(dash + 1, te, &b)
                       : parse_int(t, te, &a);
        if (!dash)
            b = a;
        if (bad)
            return gm_err_set(e, GMSS_E_FORMAT,
                              "b-set row list '%s': '%.*s' is not a row "
                              "number or a range FIRST-LAST (1-based rows "
                              "of K and M)",
                              spec, (int)(te - t), t);
        if (a < 1 || b > n || a > b)
            return gm_err_set(e, GMSS_E_ARG,
                              "b-set row list '%s': '%.*s' is outside the "
                              "matrices' rows 1..%d%s",
                              spec, (int)(te - t), t, n,
                              a > b ? " (or its range is reversed)" : "");
        for (long r = a; r <= b; r++) {
            for (int32_t k = 0; k < *count; k++)
                if (rows[k] == r - 1)
                    return gm_err_set(e, GMSS_E_ARG,
                                      "b-set row list '%s': row %ld is "
                                      "given twice",
                                      spec, r);
            if (*count >= cap)
                return gm_err_set(e, GMSS_E_LIMIT,
                                  "b-set row list '%s': more than %d rows",
                                  spec, cap);
            rows[(*count)++] = (int32_t)(r - 1);
        }
        if (*p == ',')
            p++;
    }
    return GMSS_OK;
}

/* ---- matrices ----------------------------------------------------------- */

static int read_mat_file(const char *path, const char *what, gm_file *f,
                         const gm_log *log, gm_err *e)
{
    gm_read_opts o;
    gm_read_opts_default(&o);
    o.want_shapes = 0;
    o.want_elements = 0;
    if (log)
        o.log = *log;
    if (gm_read_any(path, &o, f, e))
        return gm_err_prefix(e, "%s: ", what);
    if (strcmp(f->format, "op4") != 0 && strcmp(f->format, "punch") != 0)
        return gm_err_set(e, GMSS_E_FORMAT,
                          "%s: %s is a %s file: a CB matrix comes as OP4 or "
                          "as punch / bulk-data DMIG",
                          what, path, f->format);
    return GMSS_OK;
}

static const gm_matrix *pick(const gm_file *f, const char *const *names,
                             const char *path, const char *what, gm_err *e)
{
    const gm_matrix *a = NULL;
    /* the 1 x 1 placeholders EXTSEOUT writes for absent matrices do not
       count */
    int nreal = 0;
    for (int32_t k = 0; k < f->nmatrix; k++)
        if (f->matrix[k].nrow > 1 || f->matrix[k].ncol > 1) {
            nreal++;
            a = &f->matrix[k];
        }
    if (nreal == 1)
        return a;
    a = NULL;
    for (int i = 0; names[i] && !a; i++)
        for (int32_t k = 0; k < f->nmatrix; k++)
            if (strcasecmp(f->matrix[k].name, names[i]) == 0) {
                if (a) {
                    gm_err_set(e, GMSS_E_FORMAT,
                               "%s: %s holds two matrices named %s", what,
                               path, names[i]);
                    return NULL;
                }
                a = &f->matrix[k];
            }
    if (a)
        return a;
    char list[256] = "", want[96] = "";
    size_t n = 0;
    for (int32_t k = 0; k < f->nmatrix && n + 12 < sizeof list; k++)
        n += (size_t)snprintf(list + n, sizeof list - n, "%s%s", k ? ", " : "",
                              f->matrix[k].name);
    n = 0;
    for (int i = 0; names[i]; i++)
        n += (size_t)snprintf(want + n, sizeof want - n, "%s%s",
                              i ? ", " : "", names[i]);
    gm_err_set(e, GMSS_E_FORMAT,
               "%s: %s holds %d matrices (%s) and none is named %s: give a "
               "file with one matrix or one of these names",
               what, path, f->nmatrix, list, want);
    return NULL;
}

/* ---- label files ---------------------------------------------------------
 * CSV, '#' comment lines and blank lines skipped, a header line naming the
 * columns, then one line per OTM row (doc/formats-text.md). */

typedef struct lblfile {
    FILE *fp;
    const char *path;
    long line;
    char buf[GM_CBREAD_MAX_LINE + 2];
    char *field[4];
    int nfield;
} lblfile;

static char *trim(char *s)
{
    while (*s == ' ' || *s == '\t')
        s++;
    char *t = s + strlen(s);
    while (t > s && (t[-1] == ' ' || t[-1] == '\t' || t[-1] == '\r' ||
                     t[-1] == '\n'))
        *--t = 0;
    return s;
}

/* next data line split into fields; 1 = got one, 0 = end, <0 error */
static int lbl_next(lblfile *l, gm_err *e)
{
    for (;;) {
        if (!fgets(l->buf, sizeof l->buf, l->fp)) {
            if (ferror(l->fp))
                return gm_err_set(e, GMSS_E_IO, "%s: read error after line "
                                  "%ld", l->path, l->line);
            return 0;
        }
        l->line++;
        size_t len = strlen(l->buf);
        if (len > GM_CBREAD_MAX_LINE && l->buf[len - 1] != '\n')
            return gm_err_set(e, GMSS_E_LIMIT,
                              "%s:%ld: line longer than %d characters",
                              l->path, l->line, GM_CBREAD_MAX_LINE);
        if (memchr(l->buf, 0, len) || len != strlen(l->buf))
            return gm_err_set(e, GMSS_E_FORMAT, "%s:%ld: a NUL byte (not a "
                              "text file)", l->path, l->line);
        char *s = trim(l->buf);
        if (!*s || *s == '#')
            continue;
        l->nfield = 0;
        for (char *p = s;;) {
            char *c = strchr(p, ',');
            if (c)
                *c = 0;
            if (l->nfield >= 4)
                return gm_err_set(e, GMSS_E_FORMAT,
                                  "%s:%ld: more than 3 fields", l->path,
                                  l->line);
            l->field[l->nfield++] = trim(p);
            if (!c)
                break;
            p = c + 1;
        }
        return 1;
    }
}

static int lbl_int(const lblfile *l, int k, const char *what, long lo,
                   long hi, int32_t *out, gm_err *e)
{
    const char *s = l->field[k];
    char *end;
    errno = 0;
    long v = strtol(s, &end, 10);
    if (!*s || *end || errno || v < lo || v > hi)
        return gm_err_set(e, GMSS_E_FORMAT,
                          "%s:%ld: %s '%s' is not an integer in %ld..%ld",
                          l->path, l->line, what, s, lo, hi);
    *out = (int32_t)v;
    return GMSS_OK;
}

/* Read the label file of an OTM of p rows; elem: element,type,component
 * (text component), else grid,component (1..6, 0 scalar).  dti: the DTI
 * table whose record 2 labels this OTM when path is an EXTSEOUT punch
 * (io/dti.h: TUG1 for MUG1, TEF1 for MEF1), NULL: CSV only. */
static int read_labels(const char *path, const char *dti, int elem,
                       int32_t p, int32_t *id, int32_t *comp,
                       char (*type)[GM_NAME_MAX], char (*cname)[GM_NAME_MAX],
                       gm_err *e)
{
    if (dti && gm_dti_is_punch(path))
        return gm_dti_otm_labels(path, dti, elem, p, id, comp, type, cname,
                                 e);
    lblfile l;
    memset(&l, 0, sizeof l);
    l.path = path;
    l.fp = fopen(path, "r");
    if (!l.fp)
        return gm_err_set(e, GMSS_E_IO, "%s: %s", path, strerror(errno));
    int s = lbl_next(&l, e);
    const char *hdr = elem ? "element,type,component" : "grid,component";
    if (s == 0)
        s = gm_err_set(e, GMSS_E_FORMAT, "%s: empty (a header '%s' and one "
                       "line per OTM row are needed)", path, hdr);
    if (s > 0) {
        int ok = l.nfield == (elem ? 3 : 2) &&
                 strcasecmp(l.field[0], elem ? "element" : "grid") == 0 &&
                 strcasecmp(l.field[1], elem ? "type" : "component") == 0 &&
                 (!elem || strcasecmp(l.field[2], "component") == 0);
        s = ok ? GMSS_OK
               : gm_err_set(e, GMSS_E_FORMAT,
                            "%s:%ld: the header must be '%s' (CB row labels, "
                            "doc/formats-text.md)",
                            path, l.line, hdr);
    }
    int32_t r = 0;
    while (!s) {
        int g = lbl_next(&l, e);
        if (g < 0) {
            s = g;
            break;
        }
        if (g == 0)
            break;
        if (r >= p) {
            s = gm_err_set(e, GMSS_E_FORMAT,
                           "%s:%ld: more label lines than the OTM's %d rows",
                           path, l.line, p);
            break;
        }
        if (l.nfield != (elem ? 3 : 2)) {
            s = gm_err_set(e, GMSS_E_FORMAT, "%s:%ld: %d fields, %d expected "
                           "(%s)", path, l.line, l.nfield, elem ? 3 : 2, hdr);
            break;
        }
        if (elem) {
            s = lbl_int(&l, 0, "element id", 1, 999999999, &id[r], e);
            if (!s && (!*l.field[1] || strlen(l.field[1]) >= GM_NAME_MAX ||
                       !*l.field[2] || strlen(l.field[2]) >= GM_NAME_MAX))
                s = gm_err_set(e, GMSS_E_FORMAT,
                               "%s:%ld: element type and component must be "
                               "1..%d characters",
                               path, l.line, GM_NAME_MAX - 1);
            if (!s) {
                snprintf(type[r], GM_NAME_MAX, "%s", l.field[1]);
                for (char *c = type[r]; *c; c++)
                    *c = (char)toupper((unsigned char)*c);
                snprintf(cname[r], GM_NAME_MAX, "%s", l.field[2]);
            }
        } else {
            s = lbl_int(&l, 0, "grid id", 1, 999999999, &id[r], e);
            if (!s)
                s = lbl_int(&l, 1, "component", 0, 6, &comp[r], e);
        }
        r++;
    }
    if (!s && r != p)
        s = gm_err_set(e, GMSS_E_FORMAT,
                       "%s: %d label lines for an OTM of %d rows", path, r, p);
    fclose(l.fp);
    return s;
}

/* ---- the modeset ---------------------------------------------------------- */

static int32_t etype_code(const char *t)
{
    static const struct {
        const char *n;
        int32_t c;
    } map[] = {{"CROD", 1},   {"CBEAM", 2},   {"CTUBE", 3},   {"CONROD", 10},
               {"CELAS1", 11}, {"CELAS2", 12}, {"CELAS3", 13}, {"CELAS4", 14},
               {"CQUAD4", 33}, {"CBAR", 34},   {"CTRIA3", 74}, {"CBUSH", 102}};
    for (size_t i = 0; i < sizeof map / sizeof map[0]; i++)
        if (strcmp(map[i].n, t) == 0 || strcmp(map[i].n + 1, t) == 0)
            return map[i].c;
    return 0;
}

typedef struct lrow {
    int32_t id, comp, row;
} lrow;

static int lrow_cmp(const void *a, const void *b)
{
    const lrow *x = a, *y = b;
    if (x->id != y->id)
        return x->id < y->id ? -1 : 1;
    if (x->comp != y->comp)
        return x->comp < y->comp ? -1 : 1;
    return (x->row > y->row) - (x->row < y->row);
}

static const char *cname6[] = {"", "T1", "T2", "T3", "R1", "R2", "R3"};

/* points and shapes from the displacement OTM */
static int build_points(gm_cb_model *out, gm_modeset *m, const char *lpath,
                        int32_t p, const int32_t *grid, const int32_t *comp,
                        double **modalp, const double *bnd,
                        const double *stat, gm_err *e)
{
    int32_t S = out->cb.S, nb = out->cb.nb;
    const double *modal = *modalp;
    lrow *lr = gm_calloc_array((size_t)p, sizeof *lr);
    int32_t *rowpt = gm_calloc_array((size_t)p, sizeof *rowpt);
    if (!lr || !rowpt) {
        free(lr);
        free(rowpt);
        return gm_err_set(e, GMSS_E_NOMEM, "out of memory");
    }
    for (int32_t r = 0; r < p; r++)
        lr[r] = (lrow){grid[r], comp[r], r};
    qsort(lr, (size_t)p, sizeof *lr, lrow_cmp);
    int s = GMSS_OK;
    int32_t np = 0;
    for (int32_t k = 0; k < p && !s; k++) {
        if (k > 0 && lr[k].id == lr[k - 1].id && lr[k].comp == lr[k - 1].comp)
            s = gm_err_set(e, GMSS_E_FORMAT,
                           "%s: OTM rows %d and %d are both grid %d "
                           "component %d",
                           lpath, lr[k - 1].row + 1, lr[k].row + 1, lr[k].id,
                           lr[k].comp);
        if (k == 0 || lr[k].id != lr[k - 1].id)
            np++;
    }
    if (!s) {
        m->npoint = np;
        m->point = gm_calloc_array((size_t)np, sizeof *m->point);
        out->phi_R_pt = gm_calloc_array((size_t)np * 6 * nb, sizeof(double));
        out->dtm_static = gm_calloc_array((size_t)np * 6 * nb, sizeof(double));
        if (!m->point || !out->phi_R_pt || !out->dtm_static)
            s = gm_err_set(e, GMSS_E_NOMEM, "out of memory");
    }
    for (int32_t k = 0, pt = -1; k < p && !s;) {
        int32_t id = lr[k].id, k0 = k;
        pt++;
        unsigned have = 0;
        while (k < p && lr[k].id == id) {
            have |= 1u << lr[k].comp;
            rowpt[lr[k].row] = pt;
            k++;
        }
        m->point[pt].id = id;
        m->point[pt].cd = -1;
        if (have == 1u) {
            m->point[pt].kind = GM_POINT_SCALAR;
        } else if (have == 0x7Eu) {
            m->point[pt].kind = GM_POINT_GRID;
        } else {
            char miss[32] = "";
            size_t n = 0;
            for (int c = 1; c <= 6; c++)
                if (!(have & (1u << c)))
                    n += (size_t)snprintf(miss + n, sizeof miss - n, " %s",
                                          cname6[c]);
            s = gm_err_set(e, GMSS_E_FORMAT,
                           "%s: grid %d (OTM row %d) %s%s: gmss bounds "
                           "displacements and accelerations per grid, T1..R3 "
                           "(a scalar point has component 0 only)",
                           lpath, id, lr[k0].row + 1,
                           have & 1u ? "mixes component 0 with grid components"
                                     : "lacks components",
                           have & 1u ? "" : miss);
        }
    }
    /* rows already in the shapes' order (grids ascending, T1..R3 each,
       no scalar point: what OUTPUT4 of MUG1 with sorted labels gives):
       the modal array is the shapes, [mode][point][6], no copy */
    int ident = !s && (int64_t)p == (int64_t)np * 6;
    for (int32_t r = 0; ident && r < p; r++)
        ident = comp[r] > 0 && rowpt[r] * 6 + comp[r] - 1 == r;
    if (ident) {
        m->shape = *modalp;
        *modalp = NULL;
    } else if (!s) {
        m->shape = gm_calloc_array((size_t)S * np * 6, sizeof *m->shape);
        gm_hint_hugepages(m->shape, (size_t)S * np * 6 * sizeof *m->shape);
        if (!m->shape)
            s = gm_err_set(e, GMSS_E_NOMEM, "out of memory");
    }
    /* mode (column) outer: modal is read in order and shape written
       nearly in order (row outer strode npoint * 6 values a write: most
       of the assembly's time at 1e5 rows) */
    for (int32_t k = 0; k < S && !s && !ident; k++) {
        double *sh = m->shape + (size_t)k * m->npoint * 6;
        const double *mo = modal + (size_t)p * k;
        for (int32_t r = 0; r < p; r++)
            sh[(size_t)rowpt[r] * 6 + (comp[r] > 0 ? comp[r] - 1 : 0)] = mo[r];
    }
    for (int32_t i = 0; i < nb && !s; i++)
        for (int32_t r = 0; r < p; r++) {
            size_t at = ((size_t)rowpt[r] * 6 +
                         (size_t)(comp[r] > 0 ? comp[r] - 1 : 0)) * nb + i;
            out->phi_R_pt[at] = bnd[r + (size_t)p * i];
            out->dtm_static[at] = stat[r + (size_t)p * i];
        }
    free(lr);
    free(rowpt);
    return s;
}

/* element results from the element force OTM */
static int build_elems(gm_cb_model *out, gm_modeset *m, const char *lpath,
                       int32_t p, const int32_t *eid,
                       char (*type)[GM_NAME_MAX], char (*cname)[GM_NAME_MAX],
                       double **modalp, const double *stat, gm_err *e)
{
    const double *modal = *modalp;
    int32_t S = out->cb.S, nb = out->cb.nb;
    unsigned char *done = gm_calloc_array((size_t)p, 1);
    lrow *lr = gm_calloc_array((size_t)p, sizeof *lr);
    if (!done || !lr) {
        free(done);
        free(lr);
        return gm_err_set(e, GMSS_E_NOMEM, "out of memory");
    }
    int s = GMSS_OK;
    for (int32_t r0 = 0; r0 < p && !s; r0++) {
        if (done[r0])
            continue;
        const char *ty = type[r0];
        /* components of this type: first-appearance order */
        char(*comps)[GM_NAME_MAX] = NULL;
        int32_t nc = 0, nr = 0;
        for (int32_t r = r0; r < p; r++)
            if (strcmp(type[r], ty) == 0) {
                int32_t c = 0;
                while (c < nc && strcmp(comps[c], cname[r]) != 0)
                    c++;
                if (c == nc) {
                    void *g = realloc(comps, (size_t)(nc + 1) * sizeof *comps);
                    if (!g) {
                        s = gm_err_set(e, GMSS_E_NOMEM, "out of memory");
                        break;
                    }
                    comps = g;
                    snprintf(comps[nc++], GM_NAME_MAX, "%s", cname[r]);
                }
                lr[nr++] = (lrow){eid[r], c, r};
                done[r] = 1;
            }
        if (s) {
            free(comps);
            break;
        }
        qsort(lr, (size_t)nr, sizeof *lr, lrow_cmp);
        int32_t ni = 0;
        for (int32_t k = 0; k < nr && !s; k++) {
            if (k > 0 && lr[k].id == lr[k - 1].id &&
                lr[k].comp == lr[k - 1].comp)
                s = gm_err_set(e, GMSS_E_FORMAT,
                               "%s: OTM rows %d and %d are both %s element "
                               "%d component %s",
                               lpath, lr[k - 1].row + 1, lr[k].row + 1, ty,
                               lr[k].id, comps[lr[k].comp]);
            if (k == 0 || lr[k].id != lr[k - 1].id)
                ni++;
        }
        if (!s && (int64_t)ni * nc != nr) {
            /* find an element lacking a component */
            for (int32_t k = 0; k < nr;) {
                int32_t k0 = k;
                while (k < nr && lr[k].id == lr[k0].id)
                    k++;
                if (k - k0 != nc) {
                    int32_t c = 0;
                    for (int32_t q = k0; q < k && lr[q].comp == c; q++)
                        c++;
                    s = gm_err_set(e, GMSS_E_FORMAT,
                                   "%s: %s element %d (OTM row %d) has no "
                                   "component %s, which other %s elements "
                                   "have (every element of a type needs the "
                                   "same components)",
                                   lpath, ty, lr[k0].id, lr[k0].row + 1,
                                   comps[c], ty);
                    break;
                }
            }
        }
        gm_elemres *er = s ? NULL : gm_modeset_add_elemres(m, e);
        if (!s && !er)
            s = e->status;
        if (!s) {
            snprintf(er->table, sizeof er->table, "%s", out->lname);
            snprintf(er->etype, sizeof er->etype, "%s", ty);
            er->etype_code = etype_code(ty);
            er->kind = GM_RES_FORCE;
            er->ncomp = nc;
            er->comp = comps;
            comps = NULL;
            er->nitem = ni;
            er->nmode = S;
            er->eid = gm_calloc_array((size_t)ni, sizeof *er->eid);
            er->sub = gm_calloc_array((size_t)ni, sizeof *er->sub);
            /* one block of every row, rows already in its order
               (elements ascending, components in label order): the
               modal array is the block's values, no copy */
            int ident = nr == p && *modalp;
            for (int32_t k = 0, it = -1; ident && k < nr; k++) {
                if (k == 0 || lr[k].id != lr[k - 1].id)
                    it++;
                ident = (int64_t)it * nc + lr[k].comp == lr[k].row;
            }
            if (ident) {
                er->value = *modalp;
                *modalp = NULL;
            } else {
                er->value =
                    gm_calloc_array((size_t)S * ni * nc, sizeof *er->value);
                gm_hint_hugepages(er->value,
                                  (size_t)S * ni * nc * sizeof *er->value);
            }
            if (!er->eid || !er->sub || !er->value)
                s = gm_err_set(e, GMSS_E_NOMEM, "out of memory");
            for (int32_t k = 0, it = -1; k < nr && !s; k++)
                if (k == 0 || lr[k].id != lr[k - 1].id)
                    er->eid[++it] = lr[k].id;
            /* the block's static response (cb_otm_static), rows
               item*ncomp + comp, one column per b-set row */
            size_t nrow = (size_t)ni * nc;
            double **g = s ? NULL
                           : realloc(out->ltm_static,
                                     ((size_t)out->nltm + 1) * sizeof *g);
            if (!s && !g)
                s = gm_err_set(e, GMSS_E_NOMEM, "out of memory");
            if (!s) {
                out->ltm_static = g;
                g[out->nltm] = gm_calloc_array(nrow * nb + 1, sizeof **g);
                if (!g[out->nltm])
                    s = gm_err_set(e, GMSS_E_NOMEM, "out of memory");
                else
                    out->nltm++;
            }
            for (int32_t i = 0; i < nb && !s; i++) {
                double *v = out->ltm_static[out->nltm - 1] + nrow * i;
                for (int32_t k = 0, it = -1; k < nr; k++) {
                    if (k == 0 || lr[k].id != lr[k - 1].id)
                        it++;
                    v[(size_t)it * nc + lr[k].comp] =
                        stat[lr[k].row + (size_t)p * i];
                }
            }
            /* mode outer (as build_points) */
            for (int32_t md = 0; md < S && !s && !ident; md++) {
                double *v = er->value + (size_t)md * ni * nc;
                const double *mo = modal + (size_t)p * md;
                for (int32_t k = 0, it = -1; k < nr; k++) {
                    if (k == 0 || lr[k].id != lr[k - 1].id)
                        it++;
                    v[(size_t)it * nc + lr[k].comp] = mo[lr[k].row];
                }
            }
        }
        free(comps);
    }
    free(done);
    free(lr);
    return s;
}

/* Two labelled (DMIG) matrices on their union of DOFs: a DMIG matrix
 * has the rows its terms name, so a stiffness without K_bb terms (zero
 * for a determinate b-set) has fewer rows than the mass.  ka / ma receive
 * copies on the union ((grid, component) ascending, as the DMIG reader
 * sorts); the original row and column labels must be the same pairs. */
static int lab_key_cmp(int32_t g1, int32_t c1, int32_t g2, int32_t c2)
{
    if (g1 != g2)
        return g1 < g2 ? -1 : 1;
    return (c1 > c2) - (c1 < c2);
}

static int remap_union(const gm_matrix *K, const gm_matrix *M, gm_matrix *ka,
                       gm_matrix *ma, gm_err *e)
{
    int32_t nk = K->nrow, nm = M->nrow, nu = 0;
    int32_t *ug = gm_calloc_array((size_t)nk + nm, sizeof *ug);
    int32_t *uc = gm_calloc_array((size_t)nk + nm, sizeof *uc);
    if (!ug || !uc) {
        free(ug);
        free(uc);
        return gm_err_set(e, GMSS_E_NOMEM, "out of memory");
    }
    for (int32_t i = 0, j = 0; i < nk || j < nm;) {
        int c = i >= nk   ? 1
                : j >= nm ? -1
                          : lab_key_cmp(K->row_grid[i], K->row_comp[i],
                                        M->row_grid[j], M->row_comp[j]);
        const gm_matrix *A = c <= 0 ? K : M;
        int32_t r = c <= 0 ? i : j;
        ug[nu] = A->row_grid[r];
        uc[nu++] = A->row_comp[r];
        if (c <= 0)
            i++;
        if (c >= 0)
            j++;
    }
    int s = GMSS_OK;
    const gm_matrix *src[2] = {K, M};
    gm_matrix *dst[2] = {ka, ma};
    for (int w = 0; w < 2 && !s; w++) {
        const gm_matrix *A = src[w];
        gm_matrix *B = dst[w];
        memset(B, 0, sizeof *B);
        snprintf(B->name, sizeof B->name, "%s", A->name);
        B->nrow = B->ncol = nu;
        B->form = A->form;
        B->precision = A->precision;
        B->nnz = A->nnz;
        int32_t *map = gm_calloc_array((size_t)A->nrow + 1, sizeof *map);
        B->colptr = gm_calloc_array((size_t)nu + 1, sizeof *B->colptr);
        B->rowind = gm_calloc_array((size_t)A->nnz + 1, sizeof *B->rowind);
        B->val = gm_calloc_array((size_t)A->nnz + 1, sizeof *B->val);
        B->row_grid = gm_calloc_array((size_t)nu, sizeof *B->row_grid);
        B->row_comp = gm_calloc_array((size_t)nu, sizeof *B->row_comp);
        if (!map || !B->colptr || !B->rowind || !B->val || !B->row_grid ||
            !B->row_comp) {
            free(map);
            s = gm_err_set(e, GMSS_E_NOMEM, "out of memory");
            break;
        }
        memcpy(B->row_grid, ug, (size_t)nu * sizeof *ug);
        memcpy(B->row_comp, uc, (size_t)nu * sizeof *uc);
        for (int32_t r = 0, u = 0; r < A->nrow; r++) {
            while (lab_key_cmp(ug[u], uc[u], A->row_grid[r], A->row_comp[r]))
                u++;
            map[r] = u;
        }
        /* columns: A's column c is union column map[c] (a square DMIG's
           columns are its rows) */
        int64_t nz = 0;
        for (int32_t u = 0, c = 0; u < nu; u++) {
            B->colptr[u] = nz;
            if (c < A->ncol && map[c] == u) {
                for (int64_t q = A->colptr[c]; q < A->colptr[c + 1]; q++) {
                    B->rowind[nz] = map[A->rowind[q]];
                    B->val[nz++] = A->val[q];
                }
                c++;
            }
        }
        B->colptr[nu] = nz;
        free(map);
    }
    free(ug);
    free(uc);
    return s;
}

/* An OTM as a dense p × n column-major array (*val, owned by the caller):
 * an OP4 file through gm_op4_read_dense (the values decoded straight into
 * place, no CSC: doc/craig-bampton.md "Cost"), a punch / DMIG file through
 * the CSC reader, made dense here.  The matrix is picked as pick() does;
 * name receives its name. */
static int read_otm(const char *path, const char *what,
                    const char *const *names, const gm_log *log,
                    double **val, int32_t *nrow, int32_t *ncol,
                    char name[GM_NAME_MAX], int32_t *prec, gm_err *e)
{
    *val = NULL;
    unsigned char head[64];
    size_t nh = 0;
    FILE *fp = fopen(path, "rb");
    if (fp) {
        nh = fread(head, 1, sizeof head, fp);
        fclose(fp);
    }
    gm_file f;
    gm_file_init(&f);
    int s;
    if (nh > 0 && gm_op4_sniff(head, (int64_t)nh)) {
        gm_op4_dense *dm = NULL;
        int32_t ndm = 0;
        if ((s = gm_op4_read_dense(path, log, &f, &dm, &ndm, e)))
            return gm_err_prefix(e, "%s: ", what);
        /* pick() on the matrices' names and sizes */
        gm_file t;
        gm_file_init(&t);
        t.matrix = gm_calloc_array((size_t)ndm + 1, sizeof *t.matrix);
        t.nmatrix = ndm;
        const gm_matrix *a = NULL;
        if (!t.matrix) {
            s = gm_err_set(e, GMSS_E_NOMEM, "out of memory");
        } else {
            for (int32_t k = 0; k < ndm; k++) {
                snprintf(t.matrix[k].name, sizeof t.matrix[k].name, "%s",
                         dm[k].name);
                t.matrix[k].nrow = dm[k].nrow;
                t.matrix[k].ncol = dm[k].ncol;
            }
            a = pick(&t, names, path, what, e);
            s = a ? GMSS_OK : e->status;
        }
        if (a) {
            gm_op4_dense *d = &dm[a - t.matrix];
            *val = d->val;
            d->val = NULL;
            *nrow = d->nrow;
            *ncol = d->ncol;
            *prec = d->precision;
            snprintf(name, GM_NAME_MAX, "%s", d->name);
        }
        free(t.matrix);
        gm_op4_dense_free(dm, ndm);
        gm_file_free(&f);
        return s;
    }
    if ((s = read_mat_file(path, what, &f, log, e)))
        return s;
    const gm_matrix *a = pick(&f, names, path, what, e);
    s = a ? GMSS_OK : e->status;
    double *v = a ? gm_calloc_array((size_t)a->nrow * a->ncol + 1, sizeof *v)
                  : NULL;
    if (a && !v)
        s = gm_err_set(e, GMSS_E_NOMEM, "out of memory");
    for (int32_t c = 0; v && !s && c < a->ncol; c++)
        for (int64_t q = a->colptr[c]; q < a->colptr[c + 1] && !s; q++) {
            int32_t r = a->rowind[q];
            if (r < 0 || r >= a->nrow || !isfinite(a->val[q]))
                s = gm_err_set(e, GMSS_E_FORMAT,
                               "%s: matrix %s row %d column %d: %s %g", path,
                               a->name, r + 1, c + 1,
                               r < 0 || r >= a->nrow ? "row outside the matrix"
                                                     : "non-finite value",
                               a->val[q]);
            else
                v[(size_t)c * a->nrow + r] += a->val[q];
        }
    if (!s) {
        *val = v;
        *nrow = a->nrow;
        *ncol = a->ncol;
        *prec = a->precision;
        snprintf(name, GM_NAME_MAX, "%s", a->name);
    } else {
        free(v);
    }
    gm_file_free(&f);
    return s;
}

/* Agreement of an acceleration OTM's row with the displacement OTM's row
 * of the same grid component: both are that DOF's row of the CB
 * transformation u = Φ_b u_b + Φ_q q (ü = Φ_b ü_b + Φ_q q̈); 16-digit
 * OP4 of the same matrix agree exactly, 8-digit text to ~1e-8. */
#define GM_CB_ATM_RTOL 1e-7

/* The acceleration OTM's rows merged into the displacement OTM's arrays
 * (modal p × S, bnd and stat p × nb, labels): rows both have must agree
 * (GM_CB_ATM_RTOL of the largest |modal|), the others are appended. */
static int merge_atm(gm_cb_model *out, const char *apath, int32_t *pd,
                     double **dmod, double **dbnd, double **dstat,
                     int32_t **dgrid, int32_t **dcomp, int32_t pa,
                     const double *amod, const double *abnd,
                     const double *astat, const int32_t *agrid,
                     const int32_t *acomp, gm_err *e)
{
    int32_t S = out->cb.S, nb = out->cb.nb, p = *pd;
    lrow *lr = gm_calloc_array((size_t)p + 1, sizeof *lr);
    int32_t *match = gm_calloc_array((size_t)pa + 1, sizeof *match);
    if (!lr || !match) {
        free(lr);
        free(match);
        return gm_err_set(e, GMSS_E_NOMEM, "out of memory");
    }
    for (int32_t r = 0; r < p; r++)
        lr[r] = (lrow){(*dgrid)[r], (*dcomp)[r], r};
    qsort(lr, (size_t)p, sizeof *lr, lrow_cmp);
    double big = 0;
    for (size_t k = 0; k < (size_t)p * S; k++)
        big = fmax(big, fabs((*dmod)[k]));
    for (size_t k = 0; k < (size_t)pa * S; k++)
        big = fmax(big, fabs(amod[k]));
    int s = GMSS_OK;
    int32_t nnew = 0;
    double dev = 0;
    for (int32_t r = 0; r < pa && !s; r++) {
        int32_t lo = 0, hi = p - 1, d = -1;
        while (lo <= hi && d < 0) {
            int32_t mid = lo + (hi - lo) / 2;
            int c = lab_key_cmp(lr[mid].id, lr[mid].comp, agrid[r], acomp[r]);
            if (c == 0)
                d = lr[mid].row;
            else if (c < 0)
                lo = mid + 1;
            else
                hi = mid - 1;
        }
        match[r] = d;
        if (d < 0) {
            nnew++;
            continue;
        }
        double dr = 0;
        for (int32_t k = 0; k < S; k++)
            dr = fmax(dr, fabs(amod[r + (size_t)pa * k] -
                               (*dmod)[d + (size_t)p * k]));
        for (int32_t i = 0; i < nb; i++)
            dr = fmax(dr, fabs(abnd[r + (size_t)pa * i] -
                               (*dbnd)[d + (size_t)p * i]));
        dev = fmax(dev, big > 0 ? dr / big : dr);
        if (dr > GM_CB_ATM_RTOL * big)
            s = gm_err_set(e, GMSS_E_FORMAT,
                           "%s: acceleration OTM %s row %d (grid %d "
                           "component %d) differs from the displacement "
                           "OTM's row %d of that DOF by %.6g (largest modal "
                           "value %.6g, tolerance %g of it): an acceleration "
                           "OTM is the CB transformation's rows, columns "
                           "[b-set; q-set] as K and M (pyYeti ATM), the "
                           "same numbers as the displacement OTM's",
                           apath, out->aname, r + 1, agrid[r], acomp[r],
                           d + 1, dr, big, GM_CB_ATM_RTOL);
    }
    int32_t p2 = p + nnew;
    double *m2 = NULL, *b2 = NULL, *s2 = NULL;
    int32_t *g2 = NULL, *c2 = NULL;
    if (!s) {
        m2 = gm_calloc_array((size_t)p2 * S + 1, sizeof *m2);
        b2 = gm_calloc_array((size_t)p2 * nb + 1, sizeof *b2);
        s2 = gm_calloc_array((size_t)p2 * nb + 1, sizeof *s2);
        g2 = gm_calloc_array((size_t)p2 + 1, sizeof *g2);
        c2 = gm_calloc_array((size_t)p2 + 1, sizeof *c2);
        if (!m2 || !b2 || !s2 || !g2 || !c2)
            s = gm_err_set(e, GMSS_E_NOMEM, "out of memory");
    }
    if (!s) {
        for (int32_t k = 0; k < S; k++) {
            double *to = m2 + (size_t)p2 * k;
            memcpy(to, *dmod + (size_t)p * k, (size_t)p * sizeof *to);
            for (int32_t r = 0, q = p; r < pa; r++)
                if (match[r] < 0)
                    to[q++] = amod[r + (size_t)pa * k];
        }
        for (int32_t i = 0; i < nb; i++) {
            memcpy(b2 + (size_t)p2 * i, *dbnd + (size_t)p * i,
                   (size_t)p * sizeof *b2);
            memcpy(s2 + (size_t)p2 * i, *dstat + (size_t)p * i,
                   (size_t)p * sizeof *s2);
            for (int32_t r = 0, q = p; r < pa; r++)
                if (match[r] < 0) {
                    b2[q + (size_t)p2 * i] = abnd[r + (size_t)pa * i];
                    s2[q + (size_t)p2 * i] = astat[r + (size_t)pa * i];
                    q++;
                }
        }
        memcpy(g2, *dgrid, (size_t)p * sizeof *g2);
        memcpy(c2, *dcomp, (size_t)p * sizeof *c2);
        for (int32_t r = 0, q = p; r < pa; r++)
            if (match[r] < 0) {
                g2[q] = agrid[r];
                c2[q++] = acomp[r];
            }
        free(*dmod);
        free(*dbnd);
        free(*dstat);
        free(*dgrid);
        free(*dcomp);
        *dmod = m2;
        *dbnd = b2;
        *dstat = s2;
        *dgrid = g2;
        *dcomp = c2;
        *pd = p2;
        out->atm_rows = pa;
        out->atm_new_rows = nnew;
        out->atm_dev = dev;
    } else {
        free(m2);
        free(b2);
        free(s2);
        free(g2);
        free(c2);
    }
    free(lr);
    free(match);
    return s;
}

/* The shapes as floats when every value is exactly one (as
 * gm_elemres_narrow does for element values): in place, then shrunk. */
static void shapes_narrow(gm_modeset *m)
{
    size_t n = (size_t)m->nmode * (size_t)m->npoint * 6;
    if (!m->shape || n == 0)
        return;
    for (size_t i = 0; i < n; i++) {
        double v = m->shape[i];
        if (!isfinite(v) || fabs(v) > FLT_MAX || (double)(float)v != v)
            return;
    }
    /* float i goes to bytes [4i, 4i+4), below double i+1's: reading
       double i before writing float i clobbers nothing unread */
    unsigned char *b = (unsigned char *)m->shape;
    for (size_t i = 0; i < n; i++) {
        double v;
        memcpy(&v, b + i * sizeof v, sizeof v);
        float f = (float)v;
        memcpy(b + i * sizeof f, &f, sizeof f);
    }
    void *p = realloc(m->shape, n * sizeof(float));
    m->shape32 = p ? p : (float *)(void *)m->shape;
    m->shape = NULL;
}

/* ---- load ------------------------------------------------------------------ */

void gm_cb_model_free(gm_cb_model *m)
{
    if (!m)
        return;
    cb_free(&m->cb);
    free(m->b_grid);
    free(m->b_comp);
    free(m->phi_R_pt);
    free(m->dtm_static);
    for (int32_t b = 0; m->ltm_static && b < m->nltm; b++)
        free(m->ltm_static[b]);
    free(m->ltm_static);
    gm_file_free(&m->modes);
    memset(m, 0, sizeof *m);
    gm_file_init(&m->modes);
}

static const char *const names_k[] = {"KAA", "KXX", "KGG", NULL};
static const char *const names_m[] = {"MAA", "MXX", "MGG", NULL};
static const char *const names_d[] = {"MUG1", "DTM", NULL};
static const char *const names_l[] = {"MEF1", "LTM", NULL};
static const char *const names_a[] = {"ATM", NULL};

void cb_otm_free(gm_cb_otm *o)
{
    if (!o)
        return;
    free(o->val);
    free(o->id);
    free(o->comp);
    free(o->type);
    free(o->cname);
    memset(o, 0, sizeof *o);
}

int gm_cb_assemble(const gm_cb_input *in, gm_cb_otm *dtm, gm_cb_otm *atm,
                   gm_cb_otm *ltm, int32_t keep_modes, gm_cb_model *out,
                   gm_err *e)
{
    if (!in || !dtm || !dtm->val || !dtm->id || !dtm->comp || !out ||
        (atm && (!atm->val || !atm->id || !atm->comp)) ||
        (ltm && (!ltm->val || !ltm->id || !ltm->type || !ltm->cname)))
        return gm_err_set(e, GMSS_E_ARG, "gm_cb_assemble: NULL argument");
    int32_t *dgrid = NULL, *dcomp = NULL;
    double *dbnd = NULL, *lbnd = NULL, *dstat = NULL, *lstat = NULL;
    int32_t nb = in->nb, pd = dtm->p, pl = ltm ? ltm->p : 0;
    int s;
    if ((s = cb_compute(in, &out->cb, e)))
        goto done;
    int32_t S = out->cb.S;
    snprintf(out->dname, sizeof out->dname, "%s", dtm->name);
    /* displacement OTM: its modal part in place; the labels are copied
       (an acceleration OTM's rows join them) */
    dgrid = gm_calloc_array((size_t)pd + 1, sizeof *dgrid);
    dcomp = gm_calloc_array((size_t)pd + 1, sizeof *dcomp);
    dbnd = gm_calloc_array((size_t)pd * nb + 1, sizeof *dbnd);
    dstat = gm_calloc_array((size_t)pd * nb + 1, sizeof *dstat);
    if (!dgrid || !dcomp || !dbnd || !dstat) {
        s = gm_err_set(e, GMSS_E_NOMEM, "out of memory");
        goto done;
    }
    memcpy(dgrid, dtm->id, (size_t)pd * sizeof *dgrid);
    memcpy(dcomp, dtm->comp, (size_t)pd * sizeof *dcomp);
    if ((s = cb_otm_modal_dense(&out->cb, &dtm->val, pd, dtm->ncol,
                                dtm->path, out->dname, dbnd, e)) ||
        (s = cb_otm_static(&out->cb, dtm->val, pd, dstat, e)))
        goto done;
    /* acceleration OTM: its rows join the displacement OTM's */
    if (atm) {
        double *abnd = NULL, *astat = NULL;
        int32_t pa = atm->p;
        snprintf(out->aname, sizeof out->aname, "%s", atm->name);
        abnd = gm_calloc_array((size_t)pa * nb + 1, sizeof *abnd);
        astat = gm_calloc_array((size_t)pa * nb + 1, sizeof *astat);
        if (!abnd || !astat)
            s = gm_err_set(e, GMSS_E_NOMEM, "out of memory");
        if (!s)
            s = cb_otm_modal_dense(&out->cb, &atm->val, pa, atm->ncol,
                                   atm->path, out->aname, abnd, e);
        if (!s)
            s = cb_otm_static(&out->cb, atm->val, pa, astat, e);
        if (!s)
            s = merge_atm(out, atm->path, &pd, &dtm->val, &dbnd, &dstat,
                          &dgrid, &dcomp, pa, atm->val, abnd, astat, atm->id,
                          atm->comp, e);
        free(abnd);
        free(astat);
        if (s)
            goto done;
    }
    /* element force OTM */
    if (ltm) {
        snprintf(out->lname, sizeof out->lname, "%s", ltm->name);
        lbnd = gm_calloc_array((size_t)pl * nb + 1, sizeof *lbnd);
        lstat = gm_calloc_array((size_t)pl * nb + 1, sizeof *lstat);
        if (!lbnd || !lstat) {
            s = gm_err_set(e, GMSS_E_NOMEM, "out of memory");
            goto done;
        }
        if ((s = cb_otm_modal_dense(&out->cb, &ltm->val, pl, ltm->ncol,
                                    ltm->path, out->lname, lbnd, e)) ||
            (s = cb_otm_static(&out->cb, ltm->val, pl, lstat, e)))
            goto done;
    }
    /* the modes kept (spacecraft_cb_keep_modes): every mode is in the
       static parts above, the lowest keep_modes go on as modes; the
       modal arrays' first S columns are theirs */
    out->S_all = S;
    if (keep_modes > 0 && keep_modes < S) {
        if ((s = cb_keep_modes(&out->cb, keep_modes, e)))
            goto done;
        S = out->cb.S;
    }
    gm_modeset *m = gm_file_add_set(&out->modes, e);
    if (!m) {
        s = e->status;
        goto done;
    }
    m->subcase = 1;
    snprintf(m->title, sizeof m->title, "Craig-Bampton %s/%s",
             in->K->name, in->M->name);
    snprintf(m->source_table, sizeof m->source_table, "%s", out->dname);
    m->nmode = S;
    m->mode = gm_calloc_array((size_t)S, sizeof *m->mode);
    if (!m->mode) {
        s = gm_err_set(e, GMSS_E_NOMEM, "out of memory");
        goto done;
    }
    for (int32_t k = 0; k < S; k++) {
        gm_mode *md = &m->mode[k];
        md->id = k + 1;
        md->order = k + 1;
        md->eigenvalue = out->cb.lambda[k];
        md->radians = out->cb.omega[k];
        md->cycles = out->cb.omega[k] / 6.283185307179586476925286766559;
        md->genmass = 1.0;
        md->genstiff = out->cb.lambda[k];
    }
    if ((s = build_points(out, m, dtm->rows_name, pd, dgrid, dcomp, &dtm->val,
                          dbnd, dstat, e)))
        goto done;
    /* single-precision OTMs: values that are still exactly floats (a modal
       q-set: columns moved and signed, no product) are kept as floats,
       as a 32-bit OP2's are (gm_modeset.shape32, gm_elemres.value32) */
    if (dtm->prec == 4 && (!atm || atm->prec == 4))
        shapes_narrow(m);
    snprintf(out->modes.path, sizeof out->modes.path, "%s", dtm->path);
    if (ltm) {
        double bmax = 0, qmax = 0;
        for (size_t k = 0; k < (size_t)pl * nb; k++)
            bmax = fmax(bmax, fabs(lbnd[k]));
        for (size_t k = 0; k < (size_t)pl * S; k++)
            qmax = fmax(qmax, fabs(ltm->val[k]));
        out->ltm_b_rel = qmax > 0 ? bmax / qmax : (bmax > 0 ? INFINITY : 0);
        if ((s = build_elems(out, m, ltm->rows_name, pl, ltm->id, ltm->type,
                             ltm->cname, &ltm->val, lstat, e)))
            goto done;
        for (int32_t b = 0; ltm->prec == 4 && b < m->nelemres; b++)
            gm_elemres_narrow(&m->elemres[b]);
    }
done:
    free(dgrid);
    free(dcomp);
    free(dbnd);
    free(lbnd);
    free(dstat);
    free(lstat);
    return s;
}

int gm_cb_load(const gm_cb_spec *sp, gm_cb_model *out, gm_err *e)
{
    memset(out, 0, sizeof *out);
    gm_file_init(&out->modes);
    if (!sp || !sp->k_path || !sp->m_path || !sp->dtm_path || !sp->dtm_rows)
        return gm_err_set(e, GMSS_E_ARG, "gm_cb_load: the CB stiffness, "
                          "mass, displacement OTM and its row labels are "
                          "needed");
    gm_file fk, fm, fd, fl;
    gm_file_init(&fk);
    gm_file_init(&fm);
    gm_file_init(&fd);
    gm_file_init(&fl);
    int32_t *rows = NULL;
    gm_cb_otm dtm, atm, ltm;
    memset(&dtm, 0, sizeof dtm);
    memset(&atm, 0, sizeof atm);
    memset(&ltm, 0, sizeof ltm);
    const gm_matrix *K = NULL, *M = NULL;
    gm_matrix ku, mu;
    memset(&ku, 0, sizeof ku);
    memset(&mu, 0, sizeof mu);
    int s = read_mat_file(sp->k_path, "CB stiffness", &fk, &sp->log, e);
    if (!s)
        s = read_mat_file(sp->m_path, "CB mass", &fm, &sp->log, e);
    if (s)
        goto done;
    if (!(K = pick(&fk, names_k, sp->k_path, "CB stiffness", e)) ||
        !(M = pick(&fm, names_m, sp->m_path, "CB mass", e))) {
        s = e->status;
        goto done;
    }
    snprintf(out->kname, sizeof out->kname, "%s", K->name);
    snprintf(out->mname, sizeof out->mname, "%s", M->name);
    /* DMIG K and M naming different DOF sets: both on the union */
    int same_rows = K->nrow == M->nrow;
    for (int32_t r = 0; same_rows && K->row_grid && M->row_grid && r < K->nrow;
         r++)
        same_rows = K->row_grid[r] == M->row_grid[r] &&
                    K->row_comp[r] == M->row_comp[r];
    if (K->row_grid && M->row_grid && K->nrow == K->ncol &&
        M->nrow == M->ncol && !same_rows) {
        if ((s = remap_union(K, M, &ku, &mu, e)))
            goto done;
        K = &ku;
        M = &mu;
    }
    int32_t n = K->nrow;
    if (K->ncol != n || M->nrow != n || M->ncol != n) {
        s = gm_err_set(e, GMSS_E_FORMAT,
                       "CB stiffness %s (%s) is %d x %d and mass %s (%s) "
                       "%d x %d: both square, of the same a-set",
                       K->name, sp->k_path, K->nrow, K->ncol, M->name,
                       sp->m_path, M->nrow, M->ncol);
        goto done;
    }
    /* DOF labels: DMIG's; both matrices' must agree */
    const gm_matrix *lab = K->row_grid ? K : (M->row_grid ? M : NULL);
    if (K->row_grid && M->row_grid)
        for (int32_t r = 0; r < n; r++)
            if (K->row_grid[r] != M->row_grid[r] ||
                K->row_comp[r] != M->row_comp[r]) {
                s = gm_err_set(e, GMSS_E_FORMAT,
                               "CB matrices' rows differ: row %d is grid %d "
                               "component %d in %s (%s) but grid %d "
                               "component %d in %s (%s)",
                               r + 1, K->row_grid[r], K->row_comp[r],
                               K->name, sp->k_path, M->row_grid[r],
                               M->row_comp[r], M->name, sp->m_path);
                goto done;
            }
    rows = gm_calloc_array((size_t)n, sizeof *rows);
    out->b_grid = gm_calloc_array((size_t)n, sizeof *out->b_grid);
    out->b_comp = gm_calloc_array((size_t)n, sizeof *out->b_comp);
    if (!rows || !out->b_grid || !out->b_comp) {
        s = gm_err_set(e, GMSS_E_NOMEM, "out of memory");
        goto done;
    }
    int32_t nb = 0;
    if (lab) {
        out->labelled = 1;
        for (int32_t r = 0; r < n; r++) {
            int32_t c = lab->row_comp[r];
            if (c >= 1 && c <= 6) {
                out->b_grid[nb] = lab->row_grid[r];
                out->b_comp[nb] = c;
                rows[nb++] = r;
            } else if (c != 0) {
                s = gm_err_set(e, GMSS_E_FORMAT,
                               "%s: matrix %s row %d: grid %d component %d is "
                               "neither a b-set grid component 1..6 nor a "
                               "q-set scalar point (component 0)",
                               lab == K ? sp->k_path : sp->m_path, lab->name,
                               r + 1, lab->row_grid[r], c);
                goto done;
            }
        }
        if (sp->bset) {
            int32_t *r2 = gm_calloc_array((size_t)n, sizeof *r2), n2 = 0;
            if (!r2) {
                s = gm_err_set(e, GMSS_E_NOMEM, "out of memory");
                goto done;
            }
            s = gm_cb_parse_rows(sp->bset, n, r2, n, &n2, e);
            int same = !s && n2 == nb;
            for (int32_t k = 0; same && k < nb; k++) {
                int hit = 0;
                for (int32_t q = 0; q < nb; q++)
                    hit |= r2[q] == rows[k];
                same = hit;
            }
            free(r2);
            if (s)
                goto done;
            if (!same) {
                s = gm_err_set(e, GMSS_E_FORMAT,
                               "b-set row list '%s' is not the %d rows the "
                               "DMIG labels of %s give as grid components "
                               "(first: row %d, grid %d component %d)",
                               sp->bset, nb, sp->k_path,
                               nb ? rows[0] + 1 : 0, out->b_grid[0],
                               out->b_comp[0]);
                goto done;
            }
        }
        if (nb == 0) {
            s = gm_err_set(e, GMSS_E_FORMAT,
                           "%s: matrix %s has no grid rows (components "
                           "1..6): no b-set",
                           sp->k_path, lab->name);
            goto done;
        }
    } else {
        if (!sp->bset) {
            s = gm_err_set(e, GMSS_E_FORMAT,
                           "%s: matrix %s (%d x %d) carries no DOF labels "
                           "(OP4): name its b-set rows (spacecraft_cb_bset, "
                           "e.g. '1-6')",
                           sp->k_path, K->name, n, n);
            goto done;
        }
        if ((s = gm_cb_parse_rows(sp->bset, n, rows, n, &nb, e))) {
            gm_err_prefix(e, "%s: ", sp->k_path);
            goto done;
        }
        for (int32_t i = 0; i < nb; i++)
            out->b_comp[i] = nb == 6 ? i + 1 : 0;
    }
    /* the OTMs and their labels, then the model from them */
    dtm.path = sp->dtm_path;
    dtm.rows_name = sp->dtm_rows;
    if ((s = read_otm(sp->dtm_path, "displacement OTM", names_d, &sp->log,
                      &dtm.val, &dtm.p, &dtm.ncol, dtm.name, &dtm.prec, e)))
        goto done;
    dtm.id = gm_calloc_array((size_t)dtm.p + 1, sizeof *dtm.id);
    dtm.comp = gm_calloc_array((size_t)dtm.p + 1, sizeof *dtm.comp);
    if (!dtm.id || !dtm.comp) {
        s = gm_err_set(e, GMSS_E_NOMEM, "out of memory");
        goto done;
    }
    if ((s = read_labels(sp->dtm_rows, "TUG1", 0, dtm.p, dtm.id, dtm.comp, NULL,
                         NULL, e)) ||
        (s = gm_dti_drop_pad(sp->dtm_rows, "TUG1", sp->dtm_path, dtm.name,
                             dtm.val, &dtm.p, dtm.ncol, dtm.id, dtm.comp, e)))
        goto done;
    if (sp->atm_path) {
        atm.path = sp->atm_path;
        atm.rows_name = sp->atm_rows;
        if (!sp->atm_rows)
            s = gm_err_set(e, GMSS_E_ARG, "acceleration OTM %s: its row "
                           "labels (grid,component) are needed", sp->atm_path);
        if (!s)
            s = read_otm(sp->atm_path, "acceleration OTM", names_a, &sp->log,
                         &atm.val, &atm.p, &atm.ncol, atm.name, &atm.prec, e);
        if (!s) {
            atm.id = gm_calloc_array((size_t)atm.p + 1, sizeof *atm.id);
            atm.comp = gm_calloc_array((size_t)atm.p + 1, sizeof *atm.comp);
            if (!atm.id || !atm.comp)
                s = gm_err_set(e, GMSS_E_NOMEM, "out of memory");
        }
        if (!s)
            s = read_labels(sp->atm_rows, NULL, 0, atm.p, atm.id, atm.comp, NULL,
                            NULL, e);
        if (s)
            goto done;
    }
    if (sp->ltm_path) {
        ltm.path = sp->ltm_path;
        ltm.rows_name = sp->ltm_rows;
        if (!sp->ltm_rows) {
            s = gm_err_set(e, GMSS_E_ARG, "element force OTM %s: its row "
                           "labels (element,type,component) are needed",
                           sp->ltm_path);
            goto done;
        }
        if ((s = read_otm(sp->ltm_path, "element force OTM", names_l,
                          &sp->log, &ltm.val, &ltm.p, &ltm.ncol, ltm.name,
                          &ltm.prec, e)))
            goto done;
        ltm.id = gm_calloc_array((size_t)ltm.p + 1, sizeof *ltm.id);
        ltm.type = gm_calloc_array((size_t)ltm.p + 1, sizeof *ltm.type);
        ltm.cname = gm_calloc_array((size_t)ltm.p + 1, sizeof *ltm.cname);
        if (!ltm.id || !ltm.type || !ltm.cname) {
            s = gm_err_set(e, GMSS_E_NOMEM, "out of memory");
            goto done;
        }
        if ((s = read_labels(sp->ltm_rows, "TEF1", 1, ltm.p, ltm.id, NULL, ltm.type,
                             ltm.cname, e)))
            goto done;
    }
    char kn[1200], mn[1200];
    snprintf(kn, sizeof kn, "%s", sp->k_path);
    snprintf(mn, sizeof mn, "%s", sp->m_path);
    gm_cb_input in = {K, M, nb, rows, kn, mn};
    s = gm_cb_assemble(&in, &dtm, sp->atm_path ? &atm : NULL,
                       sp->ltm_path ? &ltm : NULL, sp->keep_modes, out, e);
    if (!s) {
        snprintf(out->modes.format, sizeof out->modes.format, "%s", "op4");
        snprintf(out->modes.variant, sizeof out->modes.variant, "%s", "CB");
    }
done:
    free(rows);
    cb_otm_free(&dtm);
    cb_otm_free(&atm);
    cb_otm_free(&ltm);
    gm_matrix_free(&ku);
    gm_matrix_free(&mu);
    gm_file_free(&fk);
    gm_file_free(&fm);
    gm_file_free(&fd);
    gm_file_free(&fl);
    if (s)
        gm_cb_model_free(out);
    return s;
}
