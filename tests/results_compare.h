/* results_compare.h — round trip of result sets through the writers and the
 * project's own readers (tests/test_op2_write.c, test_h5msc_write.c,
 * test_punch_write.c include it; header-only, static functions).
 *
 * rt_make builds a non-trivial gm_results: 3 bound cases (subcases 21-23)
 * with titles, displacement / acceleration (and one velocity) bounds at 3
 * grids and a scalar point, and element bounds of several types — CBAR and
 * CELAS2 forces, CROD / CBAR / CQUAD4 (33) stresses, a CROD strain, and
 * with sub_rows CBEAM forces (11 stations) and CQUAD4 corner (144)
 * stresses.  Values are not float32-exact (sin of a mix of ids), and every
 * component without a bound (core/bound.c bound_comp_nonlinear: von Mises,
 * principal, angle, margins) is NaN, as a real run stores it.
 *
 * rt_compare checks what a reader returned against the inputs rounded the
 * way the format stores them, computed here independently of the writer:
 *   RT_F32   32-bit OP2: (double)(float)v, GRID words as integers;
 *   RT_F64   64-bit OP2: v itself;
 *   RT_EXACT HDF5 doubles: v itself (elements in MSC's field form);
 *   RT_PUNCH punch text: strtod of printf("%.<digits>E", v).
 * NaN must come back as NaN.  Every subcase, title, subtitle, label, point
 * id and kind, element id, sub-row, component name and value is compared;
 * HDF5 element results come back in MSC's field form and are compared
 * through gm_elem_map (component by OP2 position); the fields MSC's plate
 * stress compound lacks are counted, not compared.
 */
#ifndef GM_TEST_RESULTS_COMPARE_H
#define GM_TEST_RESULTS_COMPARE_H

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "bound.h"
#include "modeset.h"
#include "op2_write.h"

enum { RT_F32 = 1, RT_EXACT = 2, RT_PUNCH = 3, RT_F64 = 4 };

static inline double rt_value(int set, int id, int sub, int c)
{
    /* spread over magnitudes, not float32-exact */
    return sin(1.0 + 7.0 * set + 0.37 * id + 0.11 * sub + 1.3 * c)
           * pow(10.0, (double)(c % 3) - 1.0);
}

static inline void rt_elem(gm_resultset *rs, const char *table, const char *etype,
                    int code, int kind, const char *comps, int nel, int nsub,
                    int eid0, int set)
{
    gm_err e;
    gm_elemres *er = gm_resultset_add_elemres(rs, &e);
    snprintf(er->table, sizeof er->table, "%s", table);
    snprintf(er->etype, sizeof er->etype, "%s", etype);
    er->etype_code = code;
    er->kind = kind;
    int nc = 0;
    char w[GM_NAME_MAX];
    for (;; nc++) {
        gm_elem_word(comps, nc, w, sizeof w);
        if (!w[0])
            break;
    }
    er->ncomp = nc;
    er->comp = calloc((size_t)nc, GM_NAME_MAX);
    for (int c = 0; c < nc; c++)
        gm_elem_word(comps, c, er->comp[c], GM_NAME_MAX);
    er->nitem = (int64_t)nel * nsub;
    er->nmode = 1;
    er->eid = calloc((size_t)er->nitem, sizeof(int32_t));
    er->sub = calloc((size_t)er->nitem, sizeof(int32_t));
    er->value = calloc((size_t)er->nitem * (size_t)nc, sizeof(double));
    for (int64_t i = 0; i < er->nitem; i++) {
        er->eid[i] = eid0 + (int32_t)(i / nsub) * 3;
        er->sub[i] = (int32_t)(i % nsub);
        for (int c = 0; c < nc; c++) {
            double v = rt_value(set, er->eid[i] + code, er->sub[i], c);
            int cls = bound_comp_nonlinear(er->comp[c]);
            if (cls == 1)
                v = NAN; /* no bound, as core/bound.c stores it */
            else if (c == 0 && strcmp(er->comp[0], "GRID") == 0)
                v = nsub == 5 && er->sub[i] == 0 ? 0 : 1000 + er->sub[i];
            else if (cls == 2) /* station / fibre distance: a label */
                v = 0.125 * (er->sub[i] + 1);
            er->value[(size_t)i * (size_t)nc + (size_t)c] = v;
        }
    }
}

/* sub_rows: also CBEAM and CQUAD4-144 (the punch layout has no sub-rows) */
static inline void rt_make(gm_results *r, int sub_rows)
{
    gm_err e;
    gm_err_clear(&e);
    memset(r, 0, sizeof *r);
    static const int32_t gid[4] = {1, 3, 7, 12};
    r->ngrid = 4;
    r->grid = calloc(4, sizeof(gm_grid));
    for (int i = 0; i < 4; i++) {
        r->grid[i].id = gid[i];
        r->grid[i].cd = i == 2 ? 4 : 0;
        for (int c = 0; c < 3; c++)
            r->grid[i].x[c] = 0.5 * i - 0.25 * c;
    }
    for (int s = 0; s < 3; s++) {
        gm_resultset *rs = gm_results_add_set(r, &e);
        rs->subcase = 21 + s;
        snprintf(rs->title, sizeof rs->title, "GMSS BOUND %s",
                 s == 0 ? "LIFTOFF" : s == 1 ? "TRANSONIC" : "MECO");
        snprintf(rs->subtitle, sizeof rs->subtitle,
                 "LV RSS / SC %s / TUNING GLOBAL 1.0%d", s ? "ABS" : "RSS", s);
        snprintf(rs->label, sizeof rs->label, "case %d of 3", s + 1);
        int nq = s == 1 ? 3 : 2;
        for (int q = 0; q < nq; q++) {
            gm_gridres *g = gm_resultset_add_gridres(rs, &e);
            g->quantity = q == 0 ? GM_QTY_DISPLACEMENT
                          : q == 1 ? GM_QTY_ACCELERATION : GM_QTY_VELOCITY;
            static const int32_t pid[4] = {1, 3, 7, 900};
            g->npoint = 4;
            g->point = calloc(4, sizeof(gm_point));
            g->value = calloc(24, sizeof(double));
            for (int i = 0; i < 4; i++) {
                g->point[i].id = pid[i];
                g->point[i].kind = pid[i] == 900 ? GM_POINT_SCALAR
                                                 : GM_POINT_GRID;
                g->point[i].cd = -1;
                for (int c = 0; c < 6; c++)
                    g->value[i * 6 + c] = pid[i] == 900 && c > 0
                        ? 0.0 : rt_value(s + 10 * q, pid[i], 0, c);
            }
        }
        rt_elem(rs, "OEF1X", "CBAR", 34, GM_RES_FORCE,
                "BM1A BM2A BM1B BM2B TS1 TS2 AF TRQ", 3, 1, 101, s);
        rt_elem(rs, "OES1X1", "CROD", 1, GM_RES_STRESS, "AX AMS TR TMS", 2, 1,
                401, s);
        if (s != 1)
            rt_elem(rs, "OES1X1", "CBAR", 34, GM_RES_STRESS,
                    "S1A S2A S3A S4A AX SMAXA SMINA MST S1B S2B S3B S4B SMAXB "
                    "SMINB MSC", 3, 1, 101, s);
        rt_elem(rs, "OES1X1", "CQUAD4", 33, GM_RES_STRESS,
                "FD1 SX1 SY1 TXY1 ANGLE1 MAJOR1 MINOR1 VONMISES1 "
                "FD2 SX2 SY2 TXY2 ANGLE2 MAJOR2 MINOR2 VONMISES2", 2, 1, 301,
                s);
        if (s == 0)
            rt_elem(rs, "OEF1X", "CELAS2", 12, GM_RES_FORCE, "F", 1, 1, 501,
                    s);
        if (s == 2)
            rt_elem(rs, "OSTR1X", "CROD", 1, GM_RES_STRAIN, "AX AMS TR TMS",
                    2, 1, 401, s);
        if (sub_rows && s == 0) {
            rt_elem(rs, "OEF1X", "CBEAM", 2, GM_RES_FORCE,
                    "GRID SD BM1 BM2 TS1 TS2 AF TTRQ WTRQ", 2, 11, 201, s);
            rt_elem(rs, "OES1X1", "CQUAD4", 144, GM_RES_STRESS,
                    "GRID FD1 SX1 SY1 TXY1 ANGLE1 MAJOR1 MINOR1 VONMISES1 "
                    "FD2 SX2 SY2 TXY2 ANGLE2 MAJOR2 MINOR2 VONMISES2", 1, 5,
                    311, s);
        }
    }
}

static inline double rt_expect(double v, int mode, int digits)
{
    if (isnan(v) || mode == RT_EXACT || mode == RT_F64)
        return v;
    if (mode == RT_F32)
        return (double)(float)v;
    char b[64];
    snprintf(b, sizeof b, "%.*E", digits, v);
    return strtod(b, NULL);
}

static inline int rt_same(double got, double want)
{
    return (isnan(got) && isnan(want)) || got == want;
}

static inline const gm_elemres *rt_find(const gm_resultset *s, int code, int kind)
{
    for (int32_t j = 0; j < s->nelemres; j++)
        if (s->elemres[j].etype_code == code && s->elemres[j].kind == kind)
            return &s->elemres[j];
    return NULL;
}

typedef struct rt_stats {
    long values, nan, ids, names, dropped;
} rt_stats;

/* 0 when got matches want (stored as mode); else 1 with why[] filled. */
static inline int rt_compare(const gm_results *want, const gm_results *got, int mode,
                      int digits, rt_stats *st, char *why, size_t wl)
{
    memset(st, 0, sizeof *st);
    why[0] = 0;
    if (!got) {
        snprintf(why, wl, "no result sets read");
        return 1;
    }
    if (got->nset != want->nset) {
        snprintf(why, wl, "%d sets read, %d written", got->nset, want->nset);
        return 1;
    }
    for (int32_t s = 0; s < want->nset; s++) {
        const gm_resultset *a = &want->set[s], *b = &got->set[s];
        if (a->subcase != b->subcase || strcmp(a->title, b->title)
            || strcmp(a->subtitle, b->subtitle) || strcmp(a->label, b->label)) {
            snprintf(why, wl, "set %d: subcase %d '%s' '%s' '%s' read as %d "
                     "'%s' '%s' '%s'", s, a->subcase, a->title, a->subtitle,
                     a->label, b->subcase, b->title, b->subtitle, b->label);
            return 1;
        }
        if (a->ngridres != b->ngridres) {
            snprintf(why, wl, "subcase %d: %d grid quantities read, %d "
                     "written", a->subcase, b->ngridres, a->ngridres);
            return 1;
        }
        for (int32_t g = 0; g < a->ngridres; g++) {
            const gm_gridres *x = &a->gridres[g], *y = NULL;
            for (int32_t h = 0; h < b->ngridres; h++)
                if (b->gridres[h].quantity == x->quantity)
                    y = &b->gridres[h];
            if (!y || y->npoint != x->npoint) {
                snprintf(why, wl, "subcase %d quantity %d: missing or %d "
                         "points", a->subcase, x->quantity,
                         y ? y->npoint : -1);
                return 1;
            }
            for (int32_t i = 0; i < x->npoint; i++) {
                st->ids++;
                if (x->point[i].id != y->point[i].id
                    || x->point[i].kind != y->point[i].kind) {
                    snprintf(why, wl, "subcase %d quantity %d point %d: "
                             "id %d kind %d read", a->subcase, x->quantity,
                             x->point[i].id, y->point[i].id,
                             y->point[i].kind);
                    return 1;
                }
                for (int c = 0; c < 6; c++) {
                    double w = rt_expect(x->value[i * 6 + c], mode, digits);
                    st->values++;
                    if (!rt_same(y->value[i * 6 + c], w)) {
                        snprintf(why, wl, "subcase %d quantity %d point %d "
                                 "component %d: %.17g read, %.17g expected",
                                 a->subcase, x->quantity, x->point[i].id,
                                 c + 1, y->value[i * 6 + c], w);
                        return 1;
                    }
                }
            }
        }
        if (a->nelemres != b->nelemres) {
            snprintf(why, wl, "subcase %d: %d element results read, %d "
                     "written", a->subcase, b->nelemres, a->nelemres);
            return 1;
        }
        for (int32_t j = 0; j < a->nelemres; j++) {
            const gm_elemres *x = &a->elemres[j];
            const gm_elemres *y = rt_find(b, x->etype_code, x->kind);
            if (!y || y->nmode != 1 || strcmp(x->etype, y->etype)
                || ((mode == RT_F32 || mode == RT_F64)
                    && strcmp(x->table, y->table))) {
                snprintf(why, wl, "subcase %d %s (%d) kind %d: %s", a->subcase,
                         x->etype, x->etype_code, x->kind,
                         y ? "etype / table / nmode differ" : "not read");
                if (y)
                    snprintf(why + strlen(why), wl - strlen(why),
                             " ('%s' '%s' %d)", y->etype, y->table, y->nmode);
                return 1;
            }
            gm_elem_map mx, my;
            gm_err e;
            if (gm_elem_map_make(x, &mx, &e) || gm_elem_map_make(y, &my, &e)
                || mx.nel != my.nel) {
                snprintf(why, wl, "subcase %d %s: layout map: %s", a->subcase,
                         x->etype, e.msg);
                return 1;
            }
            if (mode != RT_EXACT) {
                /* same item form: ids, sub-rows and names item by item */
                if (y->nitem != x->nitem || y->ncomp != x->ncomp) {
                    snprintf(why, wl, "subcase %d %s: %lld x %d read",
                             a->subcase, x->etype, (long long)y->nitem,
                             y->ncomp);
                    return 1;
                }
                /* punch files name no components: the reader names the
                 * rows of the layouts it knows (all of rt_make's punch
                 * types) as the DMAP guide does, like the OP2 reader */
                for (int32_t c = 0; c < x->ncomp; c++) {
                    st->names++;
                    if (strcmp(y->comp[c], x->comp[c])) {
                        snprintf(why, wl, "subcase %d %s component %d named "
                                 "'%s'", a->subcase, x->etype, c,
                                 y->comp[c]);
                        return 1;
                    }
                }
                for (int64_t i = 0; i < x->nitem; i++) {
                    st->ids++;
                    if (x->eid[i] != y->eid[i] || x->sub[i] != y->sub[i]) {
                        snprintf(why, wl, "subcase %d %s item %lld: element "
                                 "%d/%d read as %d/%d", a->subcase, x->etype,
                                 (long long)i, x->eid[i], x->sub[i],
                                 y->eid[i], y->sub[i]);
                        return 1;
                    }
                }
            } else {
                /* MSC field form: names are the layout's fields */
                for (int64_t el = 0; el < mx.nel; el++) {
                    st->ids++;
                    if (gm_elem_map_eid(&mx, x, el)
                        != gm_elem_map_eid(&my, y, el)) {
                        snprintf(why, wl, "subcase %d %s element %lld: id "
                                 "%d read as %d", a->subcase, x->etype,
                                 (long long)el, gm_elem_map_eid(&mx, x, el),
                                 gm_elem_map_eid(&my, y, el));
                        return 1;
                    }
                }
                for (int32_t c = 0; c < mx.L->ncomp; c++) {
                    char f[GM_NAME_MAX], nm[GM_NAME_MAX + 4];
                    gm_elem_word(mx.L->h5_fields, c, f, sizeof f);
                    if (strcmp(f, "-") == 0)
                        continue;
                    snprintf(nm, sizeof nm, mx.L->nsub > 1 ? "%s[0]" : "%s",
                             f);
                    st->names++;
                    if (my.src[c] < 0 || strcmp(y->comp[my.src[c]], nm)) {
                        snprintf(why, wl, "subcase %d %s: field %s missing",
                                 a->subcase, x->etype, nm);
                        return 1;
                    }
                }
            }
            for (int64_t el = 0; el < mx.nel; el++)
                for (int32_t sr = 0; sr < mx.L->nsub; sr++)
                    for (int32_t c = 0; c < mx.L->ncomp; c++) {
                        if (mode == RT_EXACT && my.src[c] < 0) {
                            st->dropped++;
                            continue;
                        }
                        double xv = gm_elem_map_value(&mx, x, 0, el, sr, c);
                        double yv = gm_elem_map_value(&my, y, 0, el, sr, c);
                        int gridw = c == 0 && mx.L->grid_first;
                        double w = gridw ? xv : rt_expect(xv, mode, digits);
                        st->values++;
                        st->nan += isnan(w);
                        if (!rt_same(yv, w)) {
                            snprintf(why, wl, "subcase %d %s element %d "
                                     "sub-row %d component %d: %.17g read, "
                                     "%.17g expected", a->subcase, x->etype,
                                     gm_elem_map_eid(&mx, x, el), sr, c, yv,
                                     w);
                            return 1;
                        }
                    }
        }
    }
    return 0;
}

#endif
