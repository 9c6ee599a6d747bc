/* test_h5msc_write.c — the MSC-layout HDF5 writer and the /GMSS group
 * (io/h5msc_write.c).
 *
 * References, none of them the writer's own output:
 *   - the project's reader io/h5msc.c: mode sets written here read back
 *     to identical doubles, element results component for component;
 *   - the HDF5 library read directly here with memory types built from
 *     MSC's field names (result sets, DOMAINS, INDEX, GRID, /GMSS);
 *   - cross-format: the HDF5 and OP2 fixtures read by their readers,
 *     written as HDF5, read back;
 *   - h5py (optional: /usr/bin/python3 with h5py; skipped when absent)
 *     reading the files by field name.
 * Atomic output as for the OP2 writer.
 */
#define _DEFAULT_SOURCE 1

#include <dirent.h>
#include <hdf5.h>
#include <math.h>
#include <signal.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include "check.h"
#include "fixture_h5msc.h"
#include "fixture_op2.h"
#include "h5msc.h"
#include "h5msc_write.h"
#include "op2.h"
#include "op2_write.h"
#include "results_compare.h"

static char tmpdir[] = "/tmp/gmss_test_h5msc_write_XXXXXX";

static void path_in(char *out, size_t n, const char *name)
{
    snprintf(out, n, "%s/%s", tmpdir, name);
}

static double rv(int set, int a, int b, int c)
{
    return ((set * 131 + a * 17 + b * 5 + c * 3) % 97 - 40) / 64.0
           + 1e-9 * (a + c); /* not float-exact: HDF5 keeps doubles */
}

static void fill_elem(gm_elemres *er, const char *etype, int code, int kind,
                      const char *comps, int ncomp, int nel, int nsub,
                      const int32_t *eid, int nmode, int set)
{
    snprintf(er->table, sizeof er->table, "T");
    snprintf(er->etype, sizeof er->etype, "%s", etype);
    er->etype_code = code;
    er->kind = kind;
    er->ncomp = ncomp;
    er->comp = calloc((size_t)ncomp, GM_NAME_MAX);
    for (int c = 0; c < ncomp; c++)
        gm_elem_word(comps, c, er->comp[c], GM_NAME_MAX);
    er->nitem = (int64_t)nel * nsub;
    er->eid = calloc((size_t)er->nitem, sizeof(int32_t));
    er->sub = calloc((size_t)er->nitem, sizeof(int32_t));
    er->nmode = nmode;
    er->value = calloc((size_t)nmode * (size_t)er->nitem * (size_t)ncomp,
                       sizeof(double));
    for (int i = 0; i < er->nitem; i++) {
        er->eid[i] = eid[i / nsub];
        er->sub[i] = i % nsub;
    }
    for (int k = 0; k < nmode; k++)
        for (int i = 0; i < er->nitem; i++)
            for (int c = 0; c < ncomp; c++)
                er->value[((size_t)k * (size_t)er->nitem + (size_t)i)
                          * (size_t)ncomp + (size_t)c] =
                    c == 0 && strcmp(er->comp[0], "GRID") == 0
                        ? 100 + er->sub[i]
                        : rv(set + 7 * k, er->eid[i] + code, er->sub[i], c);
}

static const int32_t bars[2] = { 101, 102 }, beam[1] = { 201 },
                     rods[2] = { 401, 402 }, elas[1] = { 501 },
                     tria[1] = { 601 };

static void add_elements(gm_elemres *(*add)(void *, gm_err *), void *owner,
                         int nmode, int set)
{
    fill_elem(add(owner, NULL), "CBAR", 34, GM_RES_FORCE,
              "BM1A BM2A BM1B BM2B TS1 TS2 AF TRQ", 8, 2, 1, bars, nmode, set);
    fill_elem(add(owner, NULL), "CBEAM", 2, GM_RES_FORCE,
              "GRID SD BM1 BM2 TS1 TS2 AF TTRQ WTRQ", 9, 1, 11, beam, nmode,
              set);
    fill_elem(add(owner, NULL), "CELAS1", 11, GM_RES_FORCE, "F", 1, 1, 1,
              elas, nmode, set);
    fill_elem(add(owner, NULL), "CROD", 1, GM_RES_STRESS, "AX AMS TR TMS", 4,
              2, 1, rods, nmode, set);
    fill_elem(add(owner, NULL), "CBAR", 34, GM_RES_STRESS,
              "S1A S2A S3A S4A AX SMAXA SMINA MST S1B S2B S3B S4B SMAXB SMINB "
              "MSC", 15, 2, 1, bars, nmode, set);
    fill_elem(add(owner, NULL), "CTRIA3", 74, GM_RES_STRESS,
              "FD1 SX1 SY1 TXY1 ANGLE1 MAJOR1 MINOR1 VONMISES1 "
              "FD2 SX2 SY2 TXY2 ANGLE2 MAJOR2 MINOR2 VONMISES2", 16, 1, 1,
              tria, nmode, set);
}

static gm_elemres *add_ms(void *m, gm_err *e)
{
    return gm_modeset_add_elemres(m, e);
}

static gm_elemres *add_rs(void *s, gm_err *e)
{
    return gm_resultset_add_elemres(s, e);
}

static void make_modeset(gm_modeset *m, int subcase, int nmode)
{
    memset(m, 0, sizeof *m);
    m->subcase = subcase;
    snprintf(m->title, sizeof m->title, "MODES %d", subcase);
    m->nmode = nmode;
    m->mode = calloc((size_t)nmode, sizeof(gm_mode));
    for (int k = 0; k < nmode; k++) {
        gm_mode *md = &m->mode[k];
        md->id = k + 1;
        md->order = k + 1;
        md->cycles = 3.3 * (k + 1) + subcase;
        md->radians = 2 * M_PI * md->cycles;
        md->eigenvalue = md->radians * md->radians;
        md->genmass = 1.0 + 0.3 * k;
        md->genstiff = md->eigenvalue * md->genmass;
    }
    const int32_t ids[5] = { 1, 2, 3, 7, 100 };
    m->npoint = 5;
    m->point = calloc(5, sizeof(gm_point));
    m->shape = calloc((size_t)nmode * 30, sizeof(double));
    for (int i = 0; i < 5; i++) {
        m->point[i].id = ids[i];
        m->point[i].kind = ids[i] == 100 ? GM_POINT_SCALAR : GM_POINT_GRID;
        m->point[i].cd = ids[i] == 100 ? -1 : 0;
    }
    for (int k = 0; k < nmode; k++)
        for (int i = 0; i < 5; i++)
            for (int c = 0; c < 6; c++)
                m->shape[(k * 5 + i) * 6 + c] =
                    ids[i] == 100 && c > 0 ? 0.0
                    : sin(0.3 * (k + 1) + 0.7 * i + 0.11 * c) / 3.0;
    add_elements(add_ms, m, nmode, subcase);
}

/* every component of x and y through their maps (forms may differ); the
 * components MSC lacks are skipped when y is in h5 form */
static int cmp_mapped(const gm_elemres *x, const gm_elemres *y)
{
    gm_elem_map mx, my;
    gm_err e;
    gm_err_clear(&e);
    if (gm_elem_map_make(x, &mx, &e) || gm_elem_map_make(y, &my, &e)
        || mx.L != my.L || mx.nel != my.nel || x->nmode != y->nmode)
        return -1;
    int bad = 0;
    for (int k = 0; k < x->nmode; k++)
        for (int64_t el = 0; el < mx.nel; el++) {
            bad += gm_elem_map_eid(&mx, x, el) != gm_elem_map_eid(&my, y, el);
            for (int s = 0; s < mx.L->nsub; s++)
                for (int c = 0; c < mx.L->ncomp; c++) {
                    if (my.src[c] < 0 || mx.src[c] < 0)
                        continue;
                    bad += gm_elem_map_value(&mx, x, k, el, s, c)
                           != gm_elem_map_value(&my, y, k, el, s, c);
                }
        }
    return bad;
}

typedef struct logcap {
    int n;
    char last[512];
} logcap;

static void log_cb(void *u, int level, const char *msg)
{
    logcap *c = u;
    (void)level;
    c->n++;
    snprintf(c->last, sizeof c->last, "%s", msg);
}

static void test_modesets(void)
{
    gm_modeset m[2];
    make_modeset(&m[0], 1, 3);
    make_modeset(&m[1], 4, 2);
    gm_grid grid[4];
    memset(grid, 0, sizeof grid);
    for (int i = 0; i < 4; i++) {
        grid[i].id = (int32_t[]){ 1, 2, 3, 7 }[i];
        grid[i].cd = i == 2 ? 4 : 0;
        grid[i].cp = i == 1 ? 2 : 0;
        grid[i].x[0] = i * 0.1;
        grid[i].x[2] = -1.0 / (i + 1);
    }
    char path[512];
    path_in(path, sizeof path, "modes.h5");
    gm_h5_write_opts o;
    h5msc_write_opts_default(&o);
    logcap cap = { 0, "" };
    o.log.fn = log_cb;
    o.log.user = &cap;
    gm_err e;
    gm_err_clear(&e);
    int rc = h5msc_write_modesets(path, m, 2, grid, 4, &o, &e);
    CHECK(rc == GMSS_OK, "mode sets written as MSC HDF5 (%s)", e.msg);
    CHECK(cap.n == 1 && strstr(cap.last, "STRESS/TRIA3"),
          "notice: plate stress angle / principal / von Mises not in MSC's "
          "layout (%s)", cap.last);
    gm_file f;
    rc = gm_h5msc_read(path, NULL, &f, &e);
    CHECK(rc == GMSS_OK && f.nset == 2, "io/h5msc.c reads it back (%s)",
          e.msg);
    for (int s = 0; rc == GMSS_OK && s < 2; s++) {
        const gm_modeset *a = gm_file_find_set(&f, m[s].subcase);
        char why[256] = "";
        CHECK(a && gm_modeset_compare(a, &m[s], 0.0, why, sizeof why) == 0,
              "subcase %d: modes, points, shapes identical doubles %s",
              m[s].subcase, why);
        if (!a)
            continue;
        int mb = 0;
        for (int k = 0; k < a->nmode; k++)
            mb += a->mode[k].genmass != m[s].mode[k].genmass
                  || a->mode[k].genstiff != m[s].mode[k].genstiff
                  || a->mode[k].cycles != m[s].mode[k].cycles
                  || a->mode[k].eigenvalue != m[s].mode[k].eigenvalue;
        CHECK(mb == 0, "subcase %d: EIGENVALUE rows exact", m[s].subcase);
        CHECK(a->point[4].kind == GM_POINT_SCALAR && a->point[2].cd == 4,
              "subcase %d: SPOINT kind and GRID output system", m[s].subcase);
        CHECK(a->nelemres == m[s].nelemres, "subcase %d: %d element results "
              "(%d)", m[s].subcase, m[s].nelemres, a->nelemres);
        for (int j = 0; j < a->nelemres && j < m[s].nelemres; j++) {
            const gm_elemres *y = NULL;
            for (int t = 0; t < a->nelemres; t++)
                if (a->elemres[t].etype_code == m[s].elemres[j].etype_code
                    && a->elemres[t].kind == m[s].elemres[j].kind)
                    y = &a->elemres[t];
            int bad = y ? cmp_mapped(&m[s].elemres[j], y) : -1;
            CHECK(bad == 0, "subcase %d %s kind %d: every MSC field per mode "
                  "exact (%d)", m[s].subcase, m[s].elemres[j].etype,
                  m[s].elemres[j].kind, bad);
        }
    }
    CHECK(f.ngrid == 4 && f.grid[1].cp == 2 && f.grid[3].x[2] == -0.25,
          "INPUT/NODE/GRID read back");
    gm_file_free(&f);
    /* HDF5's own disk path (not built in memory): the same content */
    char pd[512];
    path_in(pd, sizeof pd, "modes_direct.h5");
    o.core_max_bytes = -1;
    rc = h5msc_write_modesets(pd, m, 2, grid, 4, &o, &e);
    int rd = gm_h5msc_read(pd, NULL, &f, &e);
    char why2[256] = "";
    CHECK(rc == GMSS_OK && rd == GMSS_OK && f.nset == 2
              && gm_modeset_compare(&f.set[1], &m[1], 0.0, why2,
                                    sizeof why2) == 0
              && f.set[1].nelemres == m[1].nelemres,
          "direct-to-disk HDF5 path: same mode sets read back %s", why2);
    if (rd == GMSS_OK)
        gm_file_free(&f);
    gm_modeset_free(&m[0]);
    gm_modeset_free(&m[1]);
}

/* fixtures through their readers, written as HDF5, read again */
static void test_convert(void)
{
    char h5[512], out[512], why[256] = "";
    path_in(h5, sizeof h5, "fx.h5");
    path_in(out, sizeof out, "fx_again.h5");
    gm_err e;
    gm_err_clear(&e);
    gm_file a, b;
    if (fx_h5msc_write(h5, FX_H5_PLAIN, why, sizeof why) == 0
        && gm_h5msc_read(h5, NULL, &a, &e) == GMSS_OK) {
        int rc = h5msc_write_modesets(out, a.set, a.nset, a.grid, a.ngrid,
                                      NULL, &e);
        CHECK(rc == GMSS_OK, "HDF5 fixture re-written (%s)", e.msg);
        rc = gm_h5msc_read(out, NULL, &b, &e);
        CHECK(rc == GMSS_OK && b.nset == a.nset && b.ngrid == a.ngrid,
              "and read (%s)", e.msg);
        for (int s = 0; rc == GMSS_OK && s < a.nset; s++) {
            const gm_modeset *x = &a.set[s], *y = gm_file_find_set(&b,
                                                                   x->subcase);
            CHECK(y && gm_modeset_compare(y, x, 0.0, why, sizeof why) == 0,
                  "subcase %d: identical modes and shapes %s", x->subcase,
                  why);
            int bad = !y || y->nelemres != x->nelemres;
            for (int j = 0; !bad && j < x->nelemres; j++) {
                const gm_elemres *p = &x->elemres[j], *q = &y->elemres[j];
                bad += p->ncomp != q->ncomp || p->nitem != q->nitem
                       || strcmp(p->etype, q->etype) != 0;
                for (int c = 0; !bad && c < p->ncomp; c++)
                    bad += strcmp(p->comp[c], q->comp[c]) != 0;
                size_t n = (size_t)p->nmode * p->nitem * p->ncomp;
                for (size_t i = 0; !bad && i < n; i++)
                    bad += p->value[i] != q->value[i];
            }
            CHECK(bad == 0, "subcase %d: element results, same MSC field "
                  "names and values", x->subcase);
        }
        gm_file_free(&b);
        gm_file_free(&a);
    } else {
        CHECK(0, "HDF5 fixture read (%s %s)", why, e.msg);
    }

    /* OP2 fixture (LAMA, OUGV1, CBAR forces) -> HDF5 */
    char op[512], oh[512];
    path_in(op, sizeof op, "fx.op2");
    path_in(oh, sizeof oh, "fx_from_op2.h5");
    int32_t mid[3] = { 1, 2, 3 }, pid[4] = { 7, 3, 5, 11 };
    double eig[3] = { 100.0, 400.0, 2500.0 }, gmass[3] = { 1, 2, 4 };
    int32_t beid[2] = { 21, 22 };
    double bf[3 * 2 * 8];
    for (int i = 0; i < 48; i++)
        bf[i] = (i % 11 - 5) * 0.5;
    fixture_modes fm;
    memset(&fm, 0, sizeof fm);
    fm.subcase = 2;
    fm.nmode = 3;
    fm.mode_id = mid;
    fm.eigenvalue = eig;
    fm.genmass = gmass;
    fm.with_lama = 1;
    fm.with_vectors = 1;
    fm.npoint = 4;
    fm.point_id = pid;
    fm.nbar = 2;
    fm.bar_eid = beid;
    fm.bar_force = bf;
    if (fixture_op2_write(op, 0, 4, &fm, &e) || gm_op2_read(op, NULL, &a, &e)) {
        CHECK(0, "OP2 fixture read (%s)", e.msg);
        return;
    }
    int rc = h5msc_write_modesets(oh, a.set, a.nset, a.grid, a.ngrid, NULL,
                                  &e);
    CHECK(rc == GMSS_OK, "OP2 fixture mode set written as HDF5 (%s)", e.msg);
    rc = gm_h5msc_read(oh, NULL, &b, &e);
    CHECK(rc == GMSS_OK && b.nset == 1
              && gm_modeset_compare(&b.set[0], &a.set[0], 0.0, why,
                                    sizeof why) == 0,
          "OP2 -> HDF5: identical modes and shapes (%s %s)", e.msg, why);
    CHECK(rc == GMSS_OK && b.set[0].nelemres == 1
              && cmp_mapped(&a.set[0].elemres[0], &b.set[0].elemres[0]) == 0,
          "OP2 -> HDF5: CBAR forces per mode");
    CHECK(rc == GMSS_OK && b.set[0].mode[2].genmass == 4.0,
          "OP2 -> HDF5: LAMA generalized mass kept");
    gm_file_free(&a);
    gm_file_free(&b);
}

/* ---- result sets, read with the HDF5 library directly ------------------ */

static void make_results(gm_results *r)
{
    memset(r, 0, sizeof *r);
    r->ngrid = 2;
    r->grid = calloc(2, sizeof(gm_grid));
    r->grid[0].id = 1;
    r->grid[1].id = 3;
    r->grid[1].x[1] = 2.5;
    for (int s = 0; s < 2; s++) {
        gm_resultset *rs = gm_results_add_set(r, NULL);
        rs->subcase = 5 + s;
        snprintf(rs->title, sizeof rs->title, "GMSS BOUND %d", s);
        snprintf(rs->subtitle, sizeof rs->subtitle, "SUB %d", s);
        snprintf(rs->label, sizeof rs->label, "LAB %d", s);
        for (int q = 0; q < 2; q++) {
            gm_gridres *g = gm_resultset_add_gridres(rs, NULL);
            g->quantity = q ? GM_QTY_ACCELERATION : GM_QTY_DISPLACEMENT;
            g->npoint = 3;
            g->point = calloc(3, sizeof(gm_point));
            g->value = calloc(18, sizeof(double));
            for (int i = 0; i < 3; i++) {
                g->point[i].id = (int32_t[]){ 1, 3, 100 }[i];
                g->point[i].kind = i == 2 ? GM_POINT_SCALAR : GM_POINT_GRID;
                for (int c = 0; c < 6; c++)
                    g->value[i * 6 + c] = i == 2 && c ? 0 : rv(s, q, i, c);
            }
        }
        add_elements(add_rs, rs, 1, 10 + s);
    }
}

/* read dataset dpath's named fields into [nrow][nf] doubles */
static double *read_fields(hid_t f, const char *dpath, const char *const *fn,
                           const int *cnt, int nf, long *nrow)
{
    hid_t d = H5Dopen2(f, dpath, H5P_DEFAULT);
    if (d < 0)
        return NULL;
    hid_t sp = H5Dget_space(d);
    hsize_t n = 0;
    H5Sget_simple_extent_dims(sp, &n, NULL);
    H5Sclose(sp);
    int ns = 0;
    for (int i = 0; i < nf; i++)
        ns += cnt[i];
    hid_t mt = H5Tcreate(H5T_COMPOUND, (size_t)ns * 8);
    size_t off = 0;
    for (int i = 0; i < nf; i++) {
        hid_t t = H5T_NATIVE_DOUBLE;
        if (cnt[i] > 1) {
            hsize_t c = (hsize_t)cnt[i];
            t = H5Tarray_create2(H5T_NATIVE_DOUBLE, 1, &c);
        }
        H5Tinsert(mt, fn[i], off, t);
        off += 8 * (size_t)cnt[i];
        if (cnt[i] > 1)
            H5Tclose(t);
    }
    double *v = calloc(n ? n : 1, (size_t)ns * 8);
    if (H5Dread(d, mt, H5S_ALL, H5S_ALL, H5P_DEFAULT, v) < 0) {
        free(v);
        v = NULL;
    }
    H5Tclose(mt);
    H5Dclose(d);
    *nrow = (long)n;
    return v;
}

static void test_results(void)
{
    gm_results r;
    make_results(&r);
    char path[512];
    path_in(path, sizeof path, "bounds.h5");
    const double srs[6] = { 1, 2, 3, 4, 5, 6.5 };
    const int64_t dims[2] = { 2, 3 };
    const double v0 = 0.125;
    const char *an[1] = { "event" }, *av[1] = { "LIFTOFF" };
    gm_h5_array arr[2] = {
        { "/GMSS/SRS/LIFTOFF", 2, dims, srs, "g", "SRS of the LV interface",
          1, an, av },
        { "/GMSS/V0", 0, NULL, &v0, "1/s", "zero-crossing rate", 0, NULL,
          NULL } };
    gm_h5_text txt[1] = { { "/GMSS/JOB", "[job]\nname = demo\n",
                            "job file text" } };
    gm_h5_write_opts o;
    h5msc_write_opts_default(&o);
    o.gmss = arr;
    o.ngmss = 2;
    o.text = txt;
    o.ntext = 1;
    gm_err e;
    gm_err_clear(&e);
    int rc = h5msc_write_results(path, &r, &o, &e);
    CHECK(rc == GMSS_OK, "result sets written (%s)", e.msg);
    hid_t f = H5Fopen(path, H5F_ACC_RDONLY, H5P_DEFAULT);
    CHECK(f >= 0, "HDF5 opens the file");
    if (f < 0)
        return;
    long n = 0;
    const char *fd[4] = { "ID", "SUBCASE", "ANALYSIS", "MODE" };
    const int c1[16] = { 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1 };
    double *d = read_fields(f, "/NASTRAN/RESULT/DOMAINS", fd, c1, 4, &n);
    CHECK(d && n == 2 && d[0] == 1 && d[1] == 5 && d[2] == 1 && d[4] == 2
              && d[5] == 6 && d[6] == 1,
          "DOMAINS: one statics domain (ANALYSIS 1) per result set, its "
          "subcase");
    free(d);
    static const char *const qp[2] = { "/NASTRAN/RESULT/NODAL/DISPLACEMENT",
                                       "/NASTRAN/RESULT/NODAL/ACCELERATION" };
    const char *fn[8] = { "ID", "X", "Y", "Z", "RX", "RY", "RZ", "DOMAIN_ID" };
    for (int q = 0; q < 2; q++) {
        d = read_fields(f, qp[q], fn, c1, 8, &n);
        int bad = !d || n != 6;
        for (int s = 0; !bad && s < 2; s++)
            for (int i = 0; i < 3; i++) {
                const double *row = d + (s * 3 + i) * 8;
                const gm_gridres *g = &r.set[s].gridres[q];
                bad += row[0] != g->point[i].id || row[7] != s + 1;
                for (int c = 0; c < 6; c++)
                    bad += row[1 + c] != g->value[i * 6 + c];
            }
        CHECK(bad == 0, "%s: ID X..RZ DOMAIN_ID, every value exact", qp[q]);
        free(d);
        char ip[300];
        snprintf(ip, sizeof ip, "/INDEX%s", qp[q]);
        const char *ix[3] = { "DOMAIN_ID", "POSITION", "LENGTH" };
        d = read_fields(f, ip, ix, c1, 3, &n);
        CHECK(d && n == 2 && d[0] == 1 && d[1] == 0 && d[2] == 3 && d[3] == 2
                  && d[4] == 3 && d[5] == 3,
              "%s: (domain, position, length) per domain", ip);
        free(d);
    }
    /* BEAM force: arrays of 11 stations */
    const char *fb[4] = { "EID", "GRID", "SD", "WTRQ" };
    const int cb[4] = { 1, 11, 11, 11 };
    d = read_fields(f, "/NASTRAN/RESULT/ELEMENTAL/ELEMENT_FORCE/BEAM", fb, cb,
                    4, &n);
    int bad = !d || n != 2;
    for (int s = 0; !bad && s < 2; s++) {
        const gm_elemres *er = &r.set[s].elemres[1];
        const double *row = d + s * 34;
        bad += row[0] != 201;
        for (int st = 0; st < 11; st++)
            bad += row[1 + st] != er->value[st * 9]
                   || row[12 + st] != er->value[st * 9 + 1]
                   || row[23 + st] != er->value[st * 9 + 8];
    }
    CHECK(bad == 0, "ELEMENT_FORCE/BEAM: EID, GRID[11], SD[11], WTRQ[11]");
    free(d);
    const char *fr[5] = { "EID", "A", "MSA", "T", "MST" };
    d = read_fields(f, "/NASTRAN/RESULT/ELEMENTAL/STRESS/ROD", fr, c1, 5, &n);
    bad = !d || n != 4;
    for (int i = 0; !bad && i < 4; i++) {
        const gm_elemres *er = &r.set[i / 2].elemres[3];
        bad += d[i * 5] != er->eid[i % 2];
        for (int c = 0; c < 4; c++)
            bad += d[i * 5 + 1 + c] != er->value[(i % 2) * 4 + c];
    }
    CHECK(bad == 0, "STRESS/ROD: A MSA T MST = AX AMS TR TMS put in");
    free(d);
    const char *ft[4] = { "FD1", "X1", "TXY2", "DOMAIN_ID" };
    d = read_fields(f, "/NASTRAN/RESULT/ELEMENTAL/STRESS/TRIA3", ft, c1, 4,
                    &n);
    CHECK(d && n == 2 && d[0] == r.set[0].elemres[5].value[0]
              && d[1] == r.set[0].elemres[5].value[1]
              && d[2] == r.set[0].elemres[5].value[11] && d[7] == 2,
          "STRESS/TRIA3: FD1 X1 ... TXY2 mapped from FD1 SX1 ... TXY2");
    free(d);
    const char *fs[1] = { "ID" };
    d = read_fields(f, "/NASTRAN/INPUT/NODE/SPOINT", fs, c1, 1, &n);
    CHECK(d && n == 1 && d[0] == 100, "SPOINT 100 from the scalar point");
    free(d);
    /* titles */
    hid_t ds = H5Dopen2(f, "/GMSS/RESULT_SETS", H5P_DEFAULT);
    char tb[2][128];
    memset(tb, 0, sizeof tb);
    if (ds >= 0) {
        hid_t st = H5Tcopy(H5T_C_S1);
        H5Tset_size(st, 128);
        hid_t mt = H5Tcreate(H5T_COMPOUND, 128);
        H5Tinsert(mt, "SUBTITLE", 0, st);
        H5Dread(ds, mt, H5S_ALL, H5S_ALL, H5P_DEFAULT, tb);
        H5Tclose(mt);
        H5Tclose(st);
        H5Dclose(ds);
    }
    CHECK(strcmp(tb[1], "SUB 1") == 0, "/GMSS/RESULT_SETS subtitles");
    /* /GMSS arrays and attributes */
    double back[6] = { 0 };
    ds = H5Dopen2(f, "/GMSS/SRS/LIFTOFF", H5P_DEFAULT);
    int ok = ds >= 0
             && H5Dread(ds, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT,
                        back) >= 0
             && memcmp(back, srs, sizeof srs) == 0;
    char units[16] = "";
    if (ds >= 0) {
        hid_t a = H5Aopen(ds, "units", H5P_DEFAULT);
        hid_t t = H5Aget_type(a);
        if (H5Tget_size(t) < sizeof units)
            H5Aread(a, t, units);
        H5Tclose(t);
        H5Aclose(a);
        hid_t sp = H5Dget_space(ds);
        hsize_t dd[2] = { 0, 0 };
        ok = ok && H5Sget_simple_extent_ndims(sp) == 2
             && H5Sget_simple_extent_dims(sp, dd, NULL) == 2 && dd[0] == 2
             && dd[1] == 3;
        H5Sclose(sp);
        H5Dclose(ds);
    }
    CHECK(ok && strcmp(units, "g") == 0, "/GMSS/SRS/LIFTOFF: 2x3 doubles, "
          "units 'g'");
    H5Fclose(f);

    /* h5py (optional): reads by field name */
    if (access("/usr/bin/python3", X_OK) == 0) {
        char cmd[2048];
        snprintf(cmd, sizeof cmd,
                 "/usr/bin/python3 -c \"import h5py,sys\n"
                 "f=h5py.File('%s','r')\n"
                 "d=f['/NASTRAN/RESULT/NODAL/DISPLACEMENT'][:]\n"
                 "b=f['/NASTRAN/RESULT/ELEMENTAL/ELEMENT_FORCE/BAR'][:]\n"
                 "g=f['/GMSS/SRS/LIFTOFF']\n"
                 "j=f['/GMSS/JOB'][()]\n"
                 "j=j.decode() if isinstance(j,bytes) else j\n"
                 "print('%%.17g %%.17g %%.17g %%d %%s %%s %%d' %% (d['Y'][1], "
                 "b['TRQ'][3], g[1,2], int(f.attrs['SCHEMA'][0]), "
                 "g.attrs['event'].decode() if isinstance(g.attrs['event'],"
                 "bytes) else g.attrs['event'], j.split()[0], "
                 "int(f['/GMSS/V0'][()]*8)))\" 2>/dev/null",
                 path);
        FILE *p = popen(cmd, "r");
        char line[512] = "";
        int got = p && fgets(line, sizeof line, p) != NULL;
        int st = p ? pclose(p) : -1;
        if (!got || st != 0) {
            printf("ok %d - h5py reads the results file # SKIP h5py "
                   "unavailable\n", ++check_n_);
        } else {
            double y, trq, s12;
            int schema, v8;
            char ev[64], job[64];
            int nread = sscanf(line, "%lf %lf %lf %d %63s %63s %d", &y, &trq,
                               &s12, &schema, ev, job, &v8);
            CHECK(nread == 7 && y == r.set[0].gridres[0].value[1 * 6 + 1]
                      && trq == r.set[1].elemres[0].value[1 * 8 + 7]
                      && s12 == srs[5] && schema == 20200
                      && strcmp(ev, "LIFTOFF") == 0
                      && strcmp(job, "[job]") == 0 && v8 == 1,
                  "h5py: DISPLACEMENT Y, BAR TRQ, /GMSS array, attributes, "
                  "job text (%s)", line);
        }
    }

    /* /GMSS API refusals */
    gm_h5_array badp = { "/OTHER/X", 0, NULL, &v0, NULL, NULL, 0, NULL, NULL };
    char p2[512];
    path_in(p2, sizeof p2, "bad_gmss.h5");
    o.gmss = &badp;
    o.ngmss = 1;
    o.ntext = 0;
    rc = h5msc_write_results(p2, &r, &o, &e);
    CHECK(rc == GMSS_E_ARG && access(p2, F_OK) != 0,
          "a /GMSS array outside /GMSS/: GMSS_E_ARG, no file (%s)", e.msg);
    r.set[1].gridres[1].value[3] = INFINITY;
    rc = h5msc_write_results(p2, &r, NULL, &e);
    CHECK(rc == GMSS_E_ARG && strstr(e.msg, "infinite")
              && access(p2, F_OK) != 0,
          "infinite acceleration refused, no file (%s)", e.msg);
    gm_results_free(&r);
}

/* ---- atomic output -------------------------------------------------------- */


/* ---- round trip of result sets through io/h5msc.c (issue #5) ------------ */

static char *read_vlen_text(hid_t f, const char *dpath)
{
    hid_t d = H5Dopen2(f, dpath, H5P_DEFAULT);
    if (d < 0)
        return NULL;
    hid_t t = H5Tcopy(H5T_C_S1);
    H5Tset_size(t, H5T_VARIABLE);
    H5Tset_cset(t, H5T_CSET_UTF8);
    char *v = NULL, *out = NULL;
    if (H5Dread(d, t, H5S_ALL, H5S_ALL, H5P_DEFAULT, &v) >= 0 && v) {
        out = strdup(v);
        H5free_memory(v);
    }
    H5Tclose(t);
    H5Dclose(d);
    return out;
}

static void test_results_roundtrip(void)
{
    gm_results r;
    rt_make(&r, 1);
    gm_err e;
    gm_err_clear(&e);
    char path[512], why[512];
    path_in(path, sizeof path, "rt.h5");
    int rc = h5msc_write_results(path, &r, NULL, &e);
    CHECK(rc == GMSS_OK, "round trip: 3 bound cases with NaN (no bound) "
          "components written to HDF5 (%s)", e.msg);
    gm_read_opts ro;
    gm_read_opts_default(&ro);
    ro.want_results = 1;
    gm_file f;
    rc = gm_h5msc_read(path, &ro, &f, &e);
    CHECK(rc == GMSS_OK && f.nset == 0 && f.ngrid == 4,
          "io/h5msc.c reads the result file (want_results): no mode sets, "
          "4 grids (rc %d: %s)", rc, e.msg);
    rt_stats st;
    int bad = rc ? 1 : rt_compare(&r, f.results, RT_EXACT, 0, &st, why,
                                  sizeof why);
    CHECK(bad == 0 && st.values > 400 && st.nan > 20,
          "io/h5msc.c reads back every subcase, title, subtitle, label, "
          "point (kind from SPOINT), element id, MSC field and value as the "
          "identical double, NaN where no bound (%ld values, %ld NaN, %ld "
          "ids, %ld fields)", st.values, st.nan, st.ids, st.names);
    if (bad)
        printf("# %s\n", why);
    CHECK(st.dropped > 0, "plate stress angle / principal / von Mises have "
          "no MSC field: %ld values not in the file (documented)",
          st.dropped);
    gm_file_free(&f);

    /* the NaN are in the file (HDF5 library), and named in /GMSS */
    hid_t h = H5Fopen(path, H5F_ACC_RDONLY, H5P_DEFAULT);
    const char *fn[2] = {"MSA", "A"};
    const int cnt[2] = {1, 1};
    long nrow = 0;
    double *v = h >= 0 ? read_fields(h, "/NASTRAN/RESULT/ELEMENTAL/STRESS/ROD",
                                     fn, cnt, 2, &nrow) : NULL;
    int nnan = 0, nfin = 0;
    for (long i = 0; v && i < nrow; i++) {
        nnan += isnan(v[2 * i]) != 0;
        nfin += isfinite(v[2 * i + 1]) != 0;
    }
    CHECK(v && nrow > 0 && nnan == nrow && nfin == nrow,
          "STRESS/ROD: MSA (margin, no bound) is NaN in all %ld rows, A "
          "finite", nrow);
    free(v);
    char *nb = h >= 0 ? read_vlen_text(h, "/GMSS/NO_BOUND") : NULL;
    CHECK(nb && strstr(nb, "/NASTRAN/RESULT/ELEMENTAL/STRESS/ROD MSA\n")
              && strstr(nb, "/NASTRAN/RESULT/ELEMENTAL/STRESS/BAR MAXA\n")
              && strstr(nb, "STRAIN/ROD MST\n")
              && !strstr(nb, "ELEMENT_FORCE"),
          "/GMSS/NO_BOUND names the no-bound fields (ROD MSA, BAR MAXA, "
          "strain ROD MST; no force field)");
    free(nb);
    if (h >= 0)
        H5Fclose(h);

    /* without want_results: the mode-set reader's error as before */
    rc = gm_h5msc_read(path, NULL, &f, &e);
    CHECK(rc == GMSS_E_FORMAT && strstr(e.msg, "EIGENVALUE"),
          "default read of the result file: EIGENVALUE missing, as before "
          "(%s)", e.msg);
    gm_file_free(&f);

    /* NaN in a bounded component stays an error */
    char pbad[512];
    path_in(pbad, sizeof pbad, "rt_bad.h5");
    r.set[1].elemres[0].value[0] = NAN; /* CBAR BM1A */
    rc = h5msc_write_results(pbad, &r, NULL, &e);
    CHECK(rc == GMSS_E_ARG && strstr(e.msg, "NaN")
              && access(pbad, F_OK) != 0,
          "NaN in CBAR BM1A refused, no file (%s)", e.msg);
    gm_results_free(&r);
}

static int count_tmp(void)
{
    DIR *d = opendir(tmpdir);
    int n = 0;
    struct dirent *de;
    while (d && (de = readdir(d)))
        n += strstr(de->d_name, ".tmp-") != NULL ||
             strncmp(de->d_name, ".gmss-", 6) == 0; /* io/outfile.h */
    if (d)
        closedir(d);
    return n;
}

static void test_atomic(void)
{
    gm_modeset m;
    make_modeset(&m, 1, 2);
    char path[512];
    path_in(path, sizeof path, "exists.h5");
    FILE *f = fopen(path, "w");
    fputs("keep", f);
    fclose(f);
    gm_err e;
    gm_err_clear(&e);
    int rc = h5msc_write_modesets(path, &m, 1, NULL, 0, NULL, &e);
    char buf[8] = "";
    f = fopen(path, "r");
    size_t got = f ? fread(buf, 1, 7, f) : 0;
    if (f)
        fclose(f);
    CHECK(rc == GMSS_E_IO && strstr(e.msg, "exists") && got == 4
              && memcmp(buf, "keep", 4) == 0,
          "existing file without force: GMSS_E_IO, untouched (%s)", e.msg);
    gm_h5_write_opts o;
    h5msc_write_opts_default(&o);
    o.force = 1;
    rc = h5msc_write_modesets(path, &m, 1, NULL, 0, &o, &e);
    gm_file rf;
    int rr = gm_h5msc_read(path, NULL, &rf, &e);
    CHECK(rc == GMSS_OK && rr == GMSS_OK, "force replaces it with a readable "
          "file");
    if (rr == GMSS_OK)
        gm_file_free(&rf);
    char nodir[512];
    path_in(nodir, sizeof nodir, "none/x.h5");
    rc = h5msc_write_modesets(nodir, &m, 1, NULL, 0, NULL, &e);
    CHECK(rc == GMSS_E_IO, "missing directory: GMSS_E_IO (%s)", e.msg);

    gm_modeset big;
    make_modeset(&big, 1, 3000); /* ~ 3000 x 5 x 64 B eigenvectors + elements */
    char lim[512];
    path_in(lim, sizeof lim, "limited.h5");
    fflush(stdout);
    pid_t pid = fork();
    if (pid == 0) {
        signal(SIGXFSZ, SIG_IGN);
        struct rlimit rl = { 100000, 100000 };
        setrlimit(RLIMIT_FSIZE, &rl);
        gm_h5_write_opts oz;
        h5msc_write_opts_default(&oz);
        oz.deflate = 0;
        gm_err ce;
        int crc = h5msc_write_modesets(lim, &big, 1, NULL, 0, &oz, &ce);
        /* exit(), not _exit(): HDF5 shuts down cleanly after the failure */
        exit(crc == GMSS_E_IO && strstr(ce.msg, "failed") ? 0 : 1);
    }
    int st = 0;
    waitpid(pid, &st, 0);
    CHECK(WIFEXITED(st) && WEXITSTATUS(st) == 0,
          "file size limit: GMSS_E_IO");
    CHECK(access(lim, F_OK) != 0 && count_tmp() == 0,
          "file size limit: no output, no temporary");
    gm_modeset_free(&big);
    gm_modeset_free(&m);
}

static void rm_tree(void)
{
    DIR *d = opendir(tmpdir);
    struct dirent *de;
    char p[1024];
    while (d && (de = readdir(d))) {
        if (de->d_name[0] == '.' && (!de->d_name[1] || de->d_name[1] == '.'))
            continue;
        snprintf(p, sizeof p, "%s/%s", tmpdir, de->d_name);
        unlink(p);
    }
    if (d)
        closedir(d);
    rmdir(tmpdir);
}

int main(void)
{
    if (!mkdtemp(tmpdir)) {
        printf("Bail out! mkdtemp\n");
        return 1;
    }
    test_modesets();
    test_convert();
    test_results();
    test_results_roundtrip();
    test_atomic();
    if (!getenv("GMSS_KEEP_TMP"))
        rm_tree();
    else
        printf("# kept %s\n", tmpdir);
    return check_done();
}
