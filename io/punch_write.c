/* punch_write.c — NASTRAN punch writer; see punch_write.h. */
#include "punch_write.h"

#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <string.h>

#include "csv_write.h"
#include "op2_write.h"

#define PCH_TEXT_COLS 72
#define PCH_FIELD 18

void punch_write_opts_default(gm_punch_write_opts *o)
{
    memset(o, 0, sizeof *o);
    o->digits = 6;
    o->shapes = 1;
    o->elements = 1;
}

typedef struct pch {
    FILE *fp;
    long seq;
    int digits;
} pch;

/* One record: text padded / truncated to 72 columns + sequence number. */
static void pch_line(pch *p, const char *fmt, ...)
#if defined(__GNUC__)
    __attribute__((format(printf, 2, 3)))
#endif
    ;
static void pch_line(pch *p, const char *fmt, ...)
{
    char buf[256];
    va_list ap;
    va_start(ap, fmt);
    int n = vsnprintf(buf, sizeof buf, fmt, ap);
    va_end(ap);
    if (n < 0)
        n = 0;
    if (n > PCH_TEXT_COLS)
        n = PCH_TEXT_COLS;
    fprintf(p->fp, "%-72.*s%8ld\n", n, buf, ++p->seq);
}

/* Up to three values into buf, each %18.dE. */
static void pch_values(const pch *p, char *buf, size_t len, const double *v,
                       int nv)
{
    size_t off = 0;
    buf[0] = 0;
    for (int k = 0; k < nv && off < len; k++) {
        /* NaN (a component without a bound, result sets only): "NaN" */
        int n = isnan(v[k]) ? snprintf(buf + off, len - off, "%*s", PCH_FIELD,
                                       "NaN")
                            : snprintf(buf + off, len - off, "%*.*E",
                                       PCH_FIELD, p->digits, v[k]);
        if (n < 0)
            break;
        off += (size_t)n;
    }
}

/* Columns the text of a $TITLE / $SUBTITLE / $LABEL line holds after its
 * 11-column key ("$SUBTITLE= "). */
#define PCH_HEAD_TEXT (PCH_TEXT_COLS - 11)

/* A header text longer than its line holds: the whole of it on comment
 * lines ("$ LABEL in full: ...", then "$   ..."), written before $TITLE
 * because io/punch.c (and NASTRAN's readers) take the block kind from the
 * line right after $LABEL.  The $ line itself keeps the first
 * PCH_HEAD_TEXT characters. */
static void pch_full_text(pch *p, const char *key, const char *text)
{
    size_t n = text ? strlen(text) : 0;
    if (n <= PCH_HEAD_TEXT)
        return;
    char lead[32];
    int k = snprintf(lead, sizeof lead, "$ %s in full: ", key);
    size_t off = 0;
    for (int first = 1; off < n; first = 0) {
        /* words kept whole (a reader trims the lines: a line ends at a
           space, the next one starts after it) */
        size_t room = first ? (size_t)(PCH_TEXT_COLS - k)
                            : (size_t)(PCH_TEXT_COLS - 4);
        size_t len = n - off <= room ? n - off : room;
        if (off + len < n && text[off + len] != ' ') {
            size_t b = len;
            while (b > 0 && text[off + b - 1] != ' ')
                b--;
            if (b > 0)
                len = b;
        }
        size_t show = len;
        while (show > 0 && text[off + show - 1] == ' ')
            show--;
        pch_line(p, "%s%.*s", first ? lead : "$   ", (int)show, text + off);
        off += len;
        while (off < n && text[off] == ' ')
            off++;
    }
}

static void pch_head(pch *p, const gm_punch_write_opts *o, const char *title,
                     const char *what, int subcase)
{
    pch_full_text(p, "TITLE", title);
    pch_full_text(p, "SUBTITLE", o->subtitle);
    pch_full_text(p, "LABEL", o->label);
    pch_line(p, "$TITLE   = %s", title);
    pch_line(p, "$SUBTITLE= %s", o->subtitle ? o->subtitle : "");
    pch_line(p, "$LABEL   = %s", o->label ? o->label : "");
    pch_line(p, "%s", what);
    pch_line(p, "$REAL OUTPUT");
    pch_line(p, "$SUBCASE ID =%12d", subcase);
}

/* Sub-locations (CBEAM stations, CQUAD4 corners, ...): one record per
 * item, the element id repeated on every sub-location's record (NASTRAN's
 * punch does the same; io/punch.c counts the repeats back into sub).  That
 * holds the items only when each element's sub-locations are consecutive
 * and numbered 0, 1, 2, ... in order; the index of the first item that
 * breaks it, or -1 when the block can be written. */
static int64_t sub_break(const gm_elemres *er)
{
    for (int64_t i = 0; er->sub && i < er->nitem; i++) {
        int32_t want = i > 0 && er->eid[i] == er->eid[i - 1]
                           ? er->sub[i - 1] + 1 : 0;
        if (er->sub[i] != want)
            return i;
    }
    return -1;
}

/* Whether block er is written; a block whose sub-locations the layout
 * cannot hold is left out with a notice naming it (the rest of the file
 * is written, as the OP2 writer does with what it cannot hold). */
static int block_writable(const gm_elemres *er, const gm_log *log,
                          const char *path, int32_t subcase)
{
    int64_t i = sub_break(er);
    if (i < 0)
        return 1;
    gm_logf(log, GMSS_LOG_WARNING, "punch write %s: subcase %d: %s %s left out: "
            "element %d sub-location %d is not the next of its element "
            "(item %lld; the punch layout holds consecutive sub-locations "
            "0, 1, 2, ... only)", path, (int)subcase, er->etype,
            er->kind == GM_RES_FORCE ? "forces" : er->kind == GM_RES_STRESS
                                                      ? "stresses" : "strains",
            (int)er->eid[i], (int)er->sub[i], (long long)i);
    return 0;
}

static int has_newline(const char *s) { return s && strpbrk(s, "\n\r"); }

int punch_write_modeset(const gm_modeset *m, const char *path,
                        const gm_punch_write_opts *o, gm_err *e)
{
    gm_punch_write_opts d;
    if (!o) {
        punch_write_opts_default(&d);
        o = &d;
    }
    if (!m || m->nmode < 0 || !path)
        return gm_err_set(e, GMSS_E_ARG, "punch write: NULL modeset or "
                          "path");
    int digits = o->digits ? o->digits : 6;
    if (digits < 1 || digits > 10)
        return gm_err_set(e, GMSS_E_ARG, "punch write %s: digits %d outside "
                          "1..10", path, digits);
    const char *title = o->title ? o->title : m->title;
    if (has_newline(title) || has_newline(o->subtitle) ||
        has_newline(o->label))
        return gm_err_set(e, GMSS_E_ARG, "punch write %s: title, subtitle "
                          "or label contains a newline", path);
    if (o->shapes && m->nmode > 0 && m->npoint > 0 && !gm_modeset_has_shapes(m))
        return gm_err_set(e, GMSS_E_ARG, "punch write %s: shapes requested "
                          "but the modeset has none", path);
    size_t np = m->npoint > 0 ? (size_t)m->npoint : 0;
    size_t k = o->shapes ? gm_shape_nonfinite(m) : 0;
    if (o->shapes && k < (size_t)m->nmode * np * 6)
        return gm_err_set(e, GMSS_E_ARG, "punch write %s: mode %d point %d "
                          "component %d is not finite", path,
                          (int)m->mode[k / (np * 6)].id,
                          (int)m->point[(k / 6) % np].id, (int)(k % 6) + 1);
    for (int32_t r = 0; o->elements && r < m->nelemres; r++) {
        const gm_elemres *er = &m->elemres[r];
        if (er->kind != GM_RES_FORCE && er->kind != GM_RES_STRESS &&
            er->kind != GM_RES_STRAIN)
            return gm_err_set(e, GMSS_E_UNSUPPORTED, "punch write %s: "
                              "element result %s kind %d", path, er->etype,
                              (int)er->kind);
        if (er->nmode != m->nmode || er->ncomp < 1 || er->nitem < 0 ||
            (er->nitem > 0 && (!er->eid || !gm_elemres_has_values(er))))
            return gm_err_set(e, GMSS_E_ARG, "punch write %s: element result "
                              "%s has %d modes / %d components (modeset %d "
                              "modes)", path, er->etype, (int)er->nmode,
                              (int)er->ncomp, (int)m->nmode);
        size_t nv = (size_t)er->nmode * (size_t)er->nitem * er->ncomp;
        for (size_t k = 0; k < nv; k++)
            if (!isfinite(gm_elemres_at(er, k)))
                return gm_err_set(e, GMSS_E_ARG, "punch write %s: %s element "
                                  "%d mode %d is not finite", path, er->etype,
                                  (int)er->eid[(k / er->ncomp) % er->nitem],
                                  (int)m->mode[k / ((size_t)er->nitem *
                                                    er->ncomp)].id);
    }

    gm_textout w;
    int rc = gm_textout_open(&w, path, e);
    if (rc)
        return rc;
    pch p = {w.fp, 0, digits};
    char vals[4 * PCH_FIELD + 8];
    for (int32_t k = 0; o->shapes && gm_modeset_has_shapes(m) && k < m->nmode;
         k++) {
        pch_head(&p, o, title, "$EIGENVECTOR", (int)m->subcase);
        pch_line(&p, "$EIGENVALUE =%15.7E  MODE =%6d",
                 m->mode[k].eigenvalue, (int)m->mode[k].id);
        for (size_t q = 0; q < np; q++) {
            double v[6];
            gm_shape_copy(m, ((size_t)k * np + q) * 6, 6, v);
            int kind = m->point[q].kind;
            if (kind == GM_POINT_SCALAR || kind == GM_POINT_EXTRA) {
                pch_values(&p, vals, sizeof vals, v, 1);
                pch_line(&p, "%10d       %c%s", (int)m->point[q].id,
                         kind == GM_POINT_SCALAR ? 'S' : 'E', vals);
                continue;
            }
            pch_values(&p, vals, sizeof vals, v, 3);
            pch_line(&p, "%10d       G%s", (int)m->point[q].id, vals);
            pch_values(&p, vals, sizeof vals, v + 3, 3);
            pch_line(&p, "-CONT-            %s", vals);
        }
    }
    for (int32_t r = 0; o->elements && r < m->nelemres; r++) {
        const gm_elemres *er = &m->elemres[r];
        if (!block_writable(er, &o->log, path, m->subcase))
            continue;
        const char *name = er->etype;
        if (name[0] == 'C' && name[1])
            name++;
        for (int32_t k = 0; k < er->nmode; k++) {
            pch_head(&p, o, title,
                     er->kind == GM_RES_FORCE    ? "$ELEMENT FORCES"
                     : er->kind == GM_RES_STRESS ? "$ELEMENT STRESSES"
                                                 : "$ELEMENT STRAINS",
                     (int)m->subcase);
            pch_line(&p, "$ELEMENT TYPE =%12d  %s", (int)er->etype_code,
                     name);
            pch_line(&p, "$EIGENVALUE =%15.7E  MODE =%6d",
                     m->mode[k].eigenvalue, (int)m->mode[k].id);
            for (int64_t i = 0; i < er->nitem; i++) {
                size_t v = ((size_t)k * er->nitem + i) * er->ncomp;
                for (int32_t c = 0; c < er->ncomp; c += 3) {
                    int nv = er->ncomp - c < 3 ? er->ncomp - c : 3;
                    double b3[3]; /* float storage: widened here */
                    pch_values(&p, vals, sizeof vals,
                               gm_elemres_span(er, v + c, (size_t)nv, b3), nv);
                    if (c == 0)
                        pch_line(&p, "%10d        %s", (int)er->eid[i], vals);
                    else
                        pch_line(&p, "-CONT-            %s", vals);
                }
            }
        }
    }
    return gm_textout_commit(&w, e);
}

/* ---- result sets ------------------------------------------------------- */

static const char *qty_block(int32_t q)
{
    switch (q) {
    case GM_QTY_DISPLACEMENT: return "$DISPLACEMENTS";
    case GM_QTY_VELOCITY: return "$VELOCITY";
    case GM_QTY_ACCELERATION: return "$ACCELERATION";
    case GM_QTY_SPCFORCE: return "$SPCF"; /* issue 16: interface forces */
    }
    return NULL;
}

int punch_write_results(const gm_results *r, const char *path,
                        const gm_punch_write_opts *o, gm_err *e)
{
    gm_punch_write_opts d;
    if (!o) {
        punch_write_opts_default(&d);
        o = &d;
    }
    if (!r || !path)
        return gm_err_set(e, GMSS_E_ARG, "punch write: NULL results or path");
    int digits = o->digits ? o->digits : 6;
    if (digits < 1 || digits > 10)
        return gm_err_set(e, GMSS_E_ARG, "punch write %s: digits %d outside "
                          "1..10", path, digits);
    /* check everything before the file is created */
    for (int32_t s = 0; s < r->nset; s++) {
        const gm_resultset *rs = &r->set[s];
        if (has_newline(rs->title) || has_newline(rs->subtitle) ||
            has_newline(rs->label))
            return gm_err_set(e, GMSS_E_ARG, "punch write %s: subcase %d: "
                              "title, subtitle or label contains a newline",
                              path, (int)rs->subcase);
        for (int32_t g = 0; g < rs->ngridres; g++) {
            const gm_gridres *gr = &rs->gridres[g];
            if (!qty_block(gr->quantity))
                return gm_err_set(e, GMSS_E_ARG, "punch write %s: subcase %d: "
                                  "unknown grid quantity %d", path,
                                  (int)rs->subcase, (int)gr->quantity);
            for (size_t k = 0; k < (size_t)gr->npoint * 6; k++)
                if (!isfinite(gr->value[k]))
                    return gm_err_set(e, GMSS_E_ARG, "punch write %s: subcase "
                                      "%d point %d component %d is not "
                                      "finite", path, (int)rs->subcase,
                                      (int)gr->point[k / 6].id,
                                      (int)(k % 6) + 1);
        }
        for (int32_t b = 0; b < rs->nelemres; b++) {
            const gm_elemres *er = &rs->elemres[b];
            if (er->nmode != 1)
                return gm_err_set(e, GMSS_E_ARG, "punch write %s: subcase %d: "
                                  "%s result with %d modes (a result set "
                                  "holds one value per item)", path,
                                  (int)rs->subcase, er->etype,
                                  (int)er->nmode);
            if (er->nitem > 0 && (!er->eid || !gm_elemres_has_values(er)))
                return gm_err_set(e, GMSS_E_ARG, "punch write %s: subcase %d: "
                                  "%s result with NULL arrays", path,
                                  (int)rs->subcase, er->etype);
            for (size_t k = 0; k < (size_t)er->nitem * er->ncomp; k++)
                if (!isfinite(gm_elemres_at(er, k))
                    && !(isnan(gm_elemres_at(er, k))
                         && gm_elem_comp_no_bound(er,
                                                  (int32_t)(k % er->ncomp))))
                    return gm_err_set(e, GMSS_E_ARG, "punch write %s: subcase "
                                      "%d %s element %d component %d (%s) is "
                                      "%s (only components without a bound "
                                      "may be NaN)", path,
                                      (int)rs->subcase, er->etype,
                                      (int)er->eid[k / er->ncomp],
                                      (int)(k % er->ncomp) + 1,
                                      er->comp ? er->comp[k % er->ncomp] : "?",
                                      isnan(gm_elemres_at(er, k)) ? "NaN"
                                                          : "infinite");
        }
    }
    gm_textout w;
    int rc = gm_textout_open(&w, path, e);
    if (rc)
        return rc;
    pch p = {w.fp, 0, digits};
    char vals[4 * PCH_FIELD + 8];
    for (int32_t s = 0; s < r->nset; s++) {
        const gm_resultset *rs = &r->set[s];
        gm_punch_write_opts so = *o;
        so.subtitle = rs->subtitle;
        so.label = rs->label;
        for (int32_t g = 0; g < rs->ngridres; g++) {
            const gm_gridres *gr = &rs->gridres[g];
            pch_head(&p, &so, rs->title, qty_block(gr->quantity),
                     (int)rs->subcase);
            for (int32_t q = 0; q < gr->npoint; q++) {
                const double *v = gr->value + (size_t)q * 6;
                int kind = gr->point[q].kind;
                if (kind == GM_POINT_SCALAR || kind == GM_POINT_EXTRA) {
                    pch_values(&p, vals, sizeof vals, v, 1);
                    pch_line(&p, "%10d       %c%s", (int)gr->point[q].id,
                             kind == GM_POINT_SCALAR ? 'S' : 'E', vals);
                    continue;
                }
                pch_values(&p, vals, sizeof vals, v, 3);
                pch_line(&p, "%10d       G%s", (int)gr->point[q].id, vals);
                pch_values(&p, vals, sizeof vals, v + 3, 3);
                pch_line(&p, "-CONT-            %s", vals);
            }
        }
        for (int32_t b = 0; b < rs->nelemres; b++) {
            const gm_elemres *er = &rs->elemres[b];
            if (!block_writable(er, &o->log, path, rs->subcase))
                continue;
            const char *name = er->etype;
            if (name[0] == 'C' && name[1])
                name++;
            pch_head(&p, &so, rs->title,
                     er->kind == GM_RES_FORCE    ? "$ELEMENT FORCES"
                     : er->kind == GM_RES_STRESS ? "$ELEMENT STRESSES"
                                                 : "$ELEMENT STRAINS",
                     (int)rs->subcase);
            pch_line(&p, "$ELEMENT TYPE =%12d  %s", (int)er->etype_code, name);
            for (int64_t i = 0; i < er->nitem; i++) {
                size_t v = (size_t)i * er->ncomp;
                for (int32_t c = 0; c < er->ncomp; c += 3) {
                    int nv = er->ncomp - c < 3 ? er->ncomp - c : 3;
                    double b3[3]; /* float storage: widened here */
                    pch_values(&p, vals, sizeof vals,
                               gm_elemres_span(er, v + c, (size_t)nv, b3), nv);
                    if (c == 0)
                        pch_line(&p, "%10d        %s", (int)er->eid[i], vals);
                    else
                        pch_line(&p, "-CONT-            %s", vals);
                }
            }
        }
    }
    return gm_textout_commit(&w, e);
}
