/* dti.c — OTM row labels from DTI TUG1 / TEF1 of an EXTSEOUT punch
 * (io/dti.h). */
#include "dti.h"

#include <ctype.h>
#include <errno.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "op2.h"

#define DTI_LINE_MAX 256   /* a punch line is 80 characters */
#define DTI_FIELD 8        /* small-field width */
#define DTI_NFIELD 10      /* fields of an 80-column line */

int gm_dti_is_punch(const char *path)
{
    FILE *f = fopen(path, "r");
    if (!f)
        return 0;
    char buf[DTI_LINE_MAX];
    int first = 1, dti = 0;
    while (!dti && fgets(buf, sizeof buf, f)) {
        const char *s = buf;
        while (*s == ' ' || *s == '\t')
            s++;
        if (first) {
            if (!*s || *s == '\n' || *s == '\r' || *s == '#')
                continue;
            first = 0;
            if (strchr(buf, ','))
                break; /* a CSV header */
        }
        dti = strncmp(buf, "DTI", 3) == 0 &&
              (buf[3] == ' ' || buf[3] == '*' || buf[3] == '\t');
    }
    fclose(f);
    return dti;
}

/* field k (0-based) of a small-field line, blank-stripped, into out */
static void dti_field(const char *line, size_t len, int k, char *out)
{
    size_t a = (size_t)k * DTI_FIELD, n = 0;
    for (size_t i = a; i < a + DTI_FIELD && i < len; i++)
        if (line[i] != ' ' && line[i] != '\n' && line[i] != '\r')
            out[n++] = line[i];
    out[n] = 0;
}

typedef struct dti_ent {
    long type, id, ncomp, row;
    long line;
} dti_ent;

/* the element types io/cbread.c maps by name (its etype_code) */
static const char *dti_etype_name(long code)
{
    static const struct {
        long c;
        const char *n;
    } map[] = {{1, "CROD"},    {2, "CBEAM"},   {3, "CTUBE"},  {10, "CONROD"},
               {11, "CELAS1"}, {12, "CELAS2"}, {13, "CELAS3"}, {14, "CELAS4"},
               {33, "CQUAD4"}, {34, "CBAR"},   {74, "CTRIA3"}, {102, "CBUSH"}};
    for (size_t i = 0; i < sizeof map / sizeof map[0]; i++)
        if (map[i].c == code)
            return map[i].n;
    return NULL;
}

/* the quadruples of DTI name record 2 */
static int dti_read(const char *path, const char *name, dti_ent **out,
                    int32_t *nout, gm_err *e)
{
    *out = NULL;
    *nout = 0;
    FILE *f = fopen(path, "r");
    if (!f)
        return gm_err_set(e, GMSS_E_IO, "%s: %s", path, strerror(errno));
    char buf[DTI_LINE_MAX + 2], fld[DTI_FIELD + 1];
    long line = 0, val[4] = {0}, vline = 0;
    int in = 0, done = 0, nv = 0, s = GMSS_OK;
    int32_t n = 0, cap = 0;
    dti_ent *v = NULL;
    while (!s && !done && fgets(buf, sizeof buf, f)) {
        line++;
        size_t len = strlen(buf);
        if (len > DTI_LINE_MAX) {
            s = gm_err_set(e, GMSS_E_LIMIT, "%s:%ld: line longer than %d "
                           "characters", path, line, DTI_LINE_MAX);
            break;
        }
        if (buf[0] == '$')
            continue;
        char f0[DTI_FIELD + 1];
        dti_field(buf, len, 0, f0);
        int k0 = 1;
        if (!in) {
            if (strcmp(f0, "DTI*") == 0 || strncmp(buf, "DTI,", 4) == 0) {
                char nm[DTI_LINE_MAX];
                snprintf(nm, sizeof nm, "%s", buf);
                if (strstr(nm, name))
                    s = gm_err_set(e, GMSS_E_FORMAT, "%s:%ld: a large-field "
                                   "or free-field DTI entry (only small-field "
                                   "DTI %s is read)", path, line, name);
                continue;
            }
            char f1[DTI_FIELD + 1], f2[DTI_FIELD + 1];
            dti_field(buf, len, 1, f1);
            dti_field(buf, len, 2, f2);
            if (strcmp(f0, "DTI") != 0 || strcmp(f1, name) != 0 ||
                strcmp(f2, "2") != 0)
                continue;
            in = 1;
            k0 = 3;
        } else if (f0[0]) {
            s = gm_err_set(e, GMSS_E_FORMAT, "%s:%ld: DTI %s record 2 ends "
                           "without ENDREC (a new entry '%s' starts)", path,
                           line, name, f0);
            break;
        }
        for (int k = k0; k < DTI_NFIELD - 1 && !s && !done; k++) {
            dti_field(buf, len, k, fld);
            if (!fld[0])
                continue;
            if (strcmp(fld, "ENDREC") == 0) {
                done = 1;
                break;
            }
            if (nv == 0 && (strcmp(fld, "TYPE") == 0 || strcmp(fld, "ID") == 0
                            || strcmp(fld, "COMP") == 0 ||
                            strcmp(fld, "ROW") == 0))
                continue; /* the column header words */
            char *end;
            errno = 0;
            long x = strtol(fld, &end, 10);
            if (*end || errno || x < 0 || x > 999999999) {
                s = gm_err_set(e, GMSS_E_FORMAT, "%s:%ld: DTI %s record 2 "
                               "field %d '%s' is not an integer in "
                               "0..999999999", path, line, name, k + 1, fld);
                break;
            }
            if (nv == 0)
                vline = line;
            val[nv++] = x;
            if (nv == 4) {
                if (n == cap) {
                    int32_t nc = cap ? 2 * cap : 64;
                    dti_ent *w = realloc(v, (size_t)nc * sizeof *w);
                    if (!w) {
                        s = gm_err_set(e, GMSS_E_NOMEM, "out of memory");
                        break;
                    }
                    v = w;
                    cap = nc;
                }
                v[n++] = (dti_ent){val[0], val[1], val[2], val[3], vline};
                nv = 0;
            }
        }
    }
    if (!s && ferror(f))
        s = gm_err_set(e, GMSS_E_IO, "%s: read error after line %ld", path,
                       line);
    fclose(f);
    if (!s && !in)
        s = gm_err_set(e, GMSS_E_FORMAT, "%s: no DTI %s record 2 (the OTM "
                       "row labels of an EXTSEOUT punch)", path, name);
    if (!s && !done)
        s = gm_err_set(e, GMSS_E_FORMAT, "%s: DTI %s record 2 has no ENDREC "
                       "(file cut?)", path, name);
    if (!s && nv)
        s = gm_err_set(e, GMSS_E_FORMAT, "%s:%ld: DTI %s record 2: %d "
                       "numbers after the last whole (type, id, comp, row) "
                       "entry", path, vline, name, nv);
    if (!s && n == 0)
        s = gm_err_set(e, GMSS_E_FORMAT, "%s: DTI %s record 2 names no rows",
                       path, name);
    if (s) {
        free(v);
        return s;
    }
    *out = v;
    *nout = n;
    return GMSS_OK;
}

int gm_dti_otm_labels(const char *path, const char *name, int elem,
                      int32_t p, int32_t *id, int32_t *comp,
                      char (*type)[GM_NAME_MAX], char (*cname)[GM_NAME_MAX],
                      gm_err *e)
{
    dti_ent *v;
    int32_t n;
    int s = dti_read(path, name, &v, &n, e);
    if (s)
        return s;
    long r = 0;
    for (int32_t k = 0; k < n && !s; k++) {
        const dti_ent *d = &v[k];
        if (d->row != r + 1 || d->ncomp < 1) {
            s = gm_err_set(e, GMSS_E_FORMAT, "%s:%ld: DTI %s entry %d (type "
                           "%ld, id %ld, comp %ld, row %ld): row %ld expected "
                           "after the entries before it, at least one row",
                           path, d->line, name, (int)k + 1, d->type, d->id,
                           d->ncomp, d->row, r + 1);
            break;
        }
        if (r + d->ncomp > p) {
            s = gm_err_set(e, GMSS_E_FORMAT, "%s:%ld: DTI %s entry %d (id "
                           "%ld) reaches row %ld; the OTM has %d rows", path,
                           d->line, name, (int)k + 1, d->id, r + d->ncomp,
                           (int)p);
            break;
        }
        if (d->id < 1) {
            s = gm_err_set(e, GMSS_E_FORMAT, "%s:%ld: DTI %s entry %d: id %ld",
                           path, d->line, name, (int)k + 1, d->id);
            break;
        }
        if (!elem) {
            int grid = d->type == 1 && d->ncomp == 6;
            int spoint = d->type == 2 && d->ncomp >= 1 &&
                         d->ncomp <= GM_DTI_SPOINT_ROWS_MAX;
            if (!grid && !spoint) {
                s = gm_err_set(e, GMSS_E_FORMAT,
                               "%s:%ld: DTI %s entry %d: type %ld id %ld with "
                               "%ld rows: gmss labels a grid (type 1) of 6 "
                               "rows T1..R3 or a scalar point (type 2) of 1 "
                               "row, or of 1 row and up to %d rows of zero "
                               "padding: give the labels as a CSV "
                               "(grid,component)",
                               path, d->line, name, (int)k + 1, d->type,
                               d->id, d->ncomp, GM_DTI_SPOINT_ROWS_MAX - 1);
                break;
            }
            /* a scalar point's first row is its value (component 0); its
               rows 2.. are the zero padding of the record (io/dti.h) */
            for (long c = 0; c < d->ncomp; c++) {
                id[r + c] = (int32_t)d->id;
                comp[r + c] = grid ? (int32_t)c + 1
                                   : c == 0 ? 0 : GM_DTI_PAD;
            }
        } else {
            const char *tn = dti_etype_name(d->type);
            char nm[64][GM_NAME_MAX];
            int ok = tn && d->ncomp <= 64 &&
                     gm_op2_comp_names((int32_t)d->type, GM_RES_FORCE,
                                       (int32_t)d->ncomp, nm);
            if (!ok) {
                s = gm_err_set(e, GMSS_E_FORMAT,
                               "%s:%ld: DTI %s entry %d: element %ld of type "
                               "%ld with %ld rows: no element force layout "
                               "gmss knows names them: give the labels as a "
                               "CSV (element,type,component)",
                               path, d->line, name, (int)k + 1, d->id,
                               d->type, d->ncomp);
                break;
            }
            for (long c = 0; c < d->ncomp; c++) {
                id[r + c] = (int32_t)d->id;
                snprintf(type[r + c], GM_NAME_MAX, "%s", tn);
                snprintf(cname[r + c], GM_NAME_MAX, "%s", nm[c]);
            }
        }
        r += d->ncomp;
    }
    if (!s && r != p)
        s = gm_err_set(e, GMSS_E_FORMAT, "%s: DTI %s names %ld rows; the OTM "
                       "has %d", path, name, r, (int)p);
    free(v);
    return s;
}

int gm_dti_drop_pad(const char *path, const char *name, const char *mpath,
                    const char *mname, double *val, int32_t *p, int32_t ncol,
                    int32_t *id, int32_t *comp, gm_err *e)
{
    int32_t n = *p, q = 0;
    for (int32_t r = 0; r < n; r++) {
        if (comp[r] != GM_DTI_PAD)
            continue;
        /* exactly zero: the padding carries nothing; a value there would
           be a response gmss cannot name, so it is an error, not dropped */
        for (int32_t c = 0; c < ncol; c++) {
            double v = val[(size_t)c * n + r];
            if (v != 0.0)
                return gm_err_set(e, GMSS_E_FORMAT,
                                  "%s: matrix %s row %d column %d is %.9g: "
                                  "DTI %s of %s names that row padding of "
                                  "scalar point %d (rows after its first), "
                                  "zero in the EXTSEOUT files seen; gmss "
                                  "cannot label a nonzero there: give the "
                                  "labels as a CSV (grid,component)",
                                  mpath, mname, (int)r + 1, (int)c + 1, v,
                                  name, path, (int)id[r]);
        }
    }
    int32_t *keep = malloc(((size_t)n + 1) * sizeof *keep);
    if (!keep)
        return gm_err_set(e, GMSS_E_NOMEM, "out of memory");
    for (int32_t r = 0; r < n; r++)
        if (comp[r] != GM_DTI_PAD)
            keep[q++] = r;
    if (q == n) {
        free(keep);
        return GMSS_OK;
    }
    /* column-major p x ncol -> q x ncol in place: every destination index
       c * q + k is at most its source c * n + keep[k], so a forward copy
       never overwrites a value not yet moved */
    for (int32_t c = 0; c < ncol; c++)
        for (int32_t k = 0; k < q; k++)
            val[(size_t)c * q + k] = val[(size_t)c * n + keep[k]];
    for (int32_t k = 0; k < q; k++) {
        id[k] = id[keep[k]];
        comp[k] = comp[keep[k]];
    }
    free(keep);
    *p = q;
    return GMSS_OK;
}
