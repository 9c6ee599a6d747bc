/* test_h5msc.c — the MSC-layout HDF5 reader.
 *
 * References:
 *  - fixture files written by tests/fixture_h5msc.c from closed-form
 *    content (fx_h5msc_*), in double, float32/int32 and reordered-member
 *    variants: the reader must give back exactly what was written;
 *  - damaged inputs (empty, not HDF5, no /NASTRAN, truncated, NaN, bad
 *    DOMAIN_ID, rows not divisible, missing EIGENVALUE): status + message;
 *  - the real MSC file peer-data/elements/modes_elements.h5 against the
 *    README facts (pyNastran on the OP2 of the same run) and values read
 *    with h5py (an independent HDF5 reader), skipped without shared/.
 */
#include <hdf5.h>
#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "check.h"
#include "fixture_h5msc.h"
#include "h5msc.h"
#include "meff.h"
#include "op2.h"

static char tmpdir[256];

static void tmp_path(char *buf, size_t n, const char *name)
{
    snprintf(buf, n, "%s/%s", tmpdir, name);
}

static const gm_elemres *find_er(const gm_modeset *m, const char *table)
{
    for (int32_t i = 0; i < m->nelemres; i++)
        if (strcmp(m->elemres[i].table, table) == 0)
            return &m->elemres[i];
    return NULL;
}

static int has_notice(const gm_file *f, const char *needle)
{
    for (int32_t i = 0; i < f->nnotice; i++)
        if (strstr(f->notice[i], needle))
            return 1;
    return 0;
}

static const gm_table_info *find_table(const gm_file *f, const char *name)
{
    for (int32_t i = 0; i < f->ntable; i++)
        if (strcmp(f->table[i].name, name) == 0)
            return &f->table[i];
    return NULL;
}

/* ---- the fixture, read back ------------------------------------------------- */

static void check_fixture_modes(const gm_file *f, const char *v, double rtol,
                                int shapes)
{
    CHECK(strcmp(f->format, "hdf5") == 0 && strcmp(f->variant, "MSC") == 0,
          "%s: format %s variant %s", v, f->format, f->variant);
    CHECK(f->nset == 2, "%s: 2 subcases (got %d)", v, f->nset);
    if (f->nset != 2)
        return;
    for (int s = 0; s < 2; s++) {
        const gm_modeset *m = &f->set[s];
        int sc = s + 1;
        CHECK(m->subcase == sc, "%s: set %d is subcase %d (got %d)", v, s, sc,
              m->subcase);
        CHECK(m->nmode == fx_h5msc_nmode(sc), "%s: subcase %d has %d modes "
              "(got %d)", v, sc, fx_h5msc_nmode(sc), m->nmode);
        if (m->nmode != fx_h5msc_nmode(sc))
            continue;
        int bad = 0;
        for (int k = 0; k < m->nmode; k++) {
            gm_mode w;
            fx_h5msc_mode(sc, k + 1, &w);
            const gm_mode *g = &m->mode[k];
            bad += g->id != w.id || g->order != w.order;
            bad += fabs(g->eigenvalue - w.eigenvalue) > rtol * w.eigenvalue;
            bad += fabs(g->radians - w.radians) > rtol * w.radians;
            bad += fabs(g->cycles - w.cycles) > rtol * w.cycles;
            bad += fabs(g->genmass - w.genmass) > rtol * w.genmass;
            bad += fabs(g->genstiff - w.genstiff) > rtol * w.genstiff;
        }
        CHECK(bad == 0, "%s: subcase %d mode table (id, order, lambda, omega, "
              "f, m, k) matches what was written (%d mismatches)", v, sc, bad);
        CHECK(m->npoint == FX_H5_NPOINT, "%s: subcase %d has %d points (got "
              "%d)", v, sc, FX_H5_NPOINT, m->npoint);
        if (m->npoint != FX_H5_NPOINT)
            continue;
        int badid = 0;
        for (int p = 0; p < m->npoint; p++)
            badid += m->point[p].id != fx_h5msc_point_id[p];
        CHECK(badid == 0, "%s: subcase %d point ids ascending 1 3 5 7 10 100",
              v, sc);
        int ip3 = gm_modeset_point_index(m, 3), ip100 = gm_modeset_point_index(
                                                    m, FX_H5_SPOINT);
        CHECK(ip3 >= 0 && m->point[ip3].kind == GM_POINT_GRID
                  && m->point[ip3].cd == 2,
              "%s: grid 3 is a grid with output system CD 2", v);
        CHECK(ip100 >= 0 && m->point[ip100].kind == GM_POINT_SCALAR
                  && m->point[ip100].cd == -1,
              "%s: point 100 is a scalar point (SPOINT), cd -1", v);
        if (!shapes) {
            CHECK(m->shape == NULL, "%s: no shapes loaded", v);
            continue;
        }
        CHECK(m->shape != NULL, "%s: subcase %d has shapes", v, sc);
        if (!m->shape)
            continue;
        double worst = 0;
        for (int k = 0; k < m->nmode; k++)
            for (int p = 0; p < m->npoint; p++)
                for (int c = 0; c < 6; c++) {
                    double w = fx_h5msc_phi(sc, k + 1, m->point[p].id, c);
                    double g = m->shape[((size_t)k * m->npoint + p) * 6 + c];
                    worst = fmax(worst, fabs(g - w));
                }
        CHECK(worst == 0, "%s: subcase %d shapes [mode][point][6] equal the "
              "written values exactly (max diff %g)", v, sc, worst);
    }
}

static void check_fixture_grids(const gm_file *f, const char *v)
{
    CHECK(f->ngrid == FX_H5_NGRID, "%s: %d grids (got %d)", v, FX_H5_NGRID,
          f->ngrid);
    if (f->ngrid != FX_H5_NGRID)
        return;
    int bad = 0;
    for (int i = 0; i < FX_H5_NGRID; i++) {
        gm_grid w;
        fx_h5msc_grid(i, &w);
        const gm_grid *g = &f->grid[i];
        bad += g->id != w.id || g->cp != w.cp || g->cd != w.cd || g->ps != w.ps;
        for (int k = 0; k < 3; k++)
            bad += g->x[k] != w.x[k];
    }
    CHECK(bad == 0, "%s: GRID ID CP X[3] CD PS as written, ascending id", v);
}

static void check_fixture_elements(const gm_file *f, const char *v,
                                   int reordered)
{
    if (f->nset != 2)
        return;
    for (int s = 0; s < 2; s++) {
        const gm_modeset *m = &f->set[s];
        int sc = m->subcase;
        for (int t = 0; t < fx_h5msc_netable; t++) {
            const fx_h5msc_etable *et = &fx_h5msc_etables[t];
            char table[64];
            snprintf(table, sizeof table, "%s/%s", et->group, et->name);
            const gm_elemres *r = find_er(m, table);
            if (!et->etype) {
                CHECK(r == NULL, "%s: subcase %d: unsupported %s not read", v,
                      sc, table);
                continue;
            }
            CHECK(r != NULL, "%s: subcase %d has %s", v, sc, table);
            if (!r)
                continue;
            int kind = strcmp(et->group, "STRESS") ? GM_RES_FORCE
                                                   : GM_RES_STRESS;
            CHECK(strcmp(r->etype, et->etype) == 0 && r->kind == kind
                      && r->etype_code > 0,
                  "%s: %s etype %s (got %s, code %d) kind %d", v, table,
                  et->etype, r->etype, r->etype_code, r->kind);
            CHECK(r->ncomp == et->ncomp && r->nitem == et->neid
                      && r->nmode == m->nmode,
                  "%s: subcase %d %s: %d components x %d items x %d modes "
                  "(got %d x %lld x %d)", v, sc, table, et->ncomp, et->neid,
                  m->nmode, r->ncomp, (long long)r->nitem, r->nmode);
            if (r->ncomp != et->ncomp || r->nitem != et->neid)
                continue;
            /* components are in the file's member order: match by name */
            int order_ok = 1, unmatched = 0;
            int map[128];
            for (int c = 0; c < r->ncomp && c < 128; c++) {
                char nm[GM_NAME_MAX];
                fx_h5msc_comp_name(t, c, nm, sizeof nm);
                map[c] = -1;
                for (int j = 0; j < r->ncomp; j++)
                    if (strcmp(r->comp[j], nm) == 0)
                        map[c] = j;
                unmatched += map[c] < 0;
                order_ok &= map[c] == c;
            }
            /* reversed members: order_ok must fail when there are 2+ */
            CHECK(unmatched == 0
                      && (reordered ? (r->ncomp == 1 || !order_ok) : order_ok)
                      && (reordered || (strcmp(r->comp[0], et->comp0) == 0
                                        && strcmp(r->comp[r->ncomp - 1],
                                                  et->complast) == 0)),
                  "%s: %s components %s .. %s by name, in file order (got "
                  "%s .. %s)", v, table, et->comp0, et->complast, r->comp[0],
                  r->comp[r->ncomp - 1]);
            if (unmatched)
                continue;
            int bad = 0;
            for (int e = 0; e < et->neid; e++)
                bad += r->eid[e] != et->eid[e] || r->sub[e] != 0;
            double worst = 0;
            for (int k = 0; k < m->nmode; k++)
                for (int e = 0; e < et->neid; e++)
                    for (int c = 0; c < r->ncomp; c++) {
                        double w = fx_h5msc_elem(t, sc, m->mode[k].id,
                                                 et->eid[e], c);
                        double g = r->value[((size_t)k * r->nitem + e)
                                                * r->ncomp + map[c]];
                        worst = isnan(g) ? INFINITY : fmax(worst, fabs(g - w));
                    }
            CHECK(bad == 0 && worst == 0, "%s: subcase %d %s eids and values "
                  "[mode][item][comp] as written (max diff %g)", v, sc, table,
                  worst);
        }
    }
    CHECK(has_notice(f, "ELEMENT_FORCE/QUAD4_CN"),
          "%s: notice names the skipped ELEMENT_FORCE/QUAD4_CN", v);
}

static void read_fixture(unsigned flags, const char *v, double rtol)
{
    char path[512];
    tmp_path(path, sizeof path, "fixture.h5");
    char why[256] = "";
    int w = fx_h5msc_write(path, flags, why, sizeof why);
    CHECK(w == 0, "%s: fixture written (%s)", v, why);
    gm_file f;
    gm_err e;
    int st = gm_h5msc_read(path, NULL, &f, &e);
    CHECK(st == GMSS_OK, "%s: read ok (%s)", v, st ? e.msg : "");
    if (st == GMSS_OK) {
        check_fixture_modes(&f, v, rtol, 1);
        check_fixture_grids(&f, v);
        check_fixture_elements(&f, v, (flags & FX_H5_REORDER) != 0);
        const gm_table_info *ti = find_table(&f, "NODAL/EIGENVECTOR");
        CHECK(ti && ti->size > 0
                  && strstr(ti->what, "/NASTRAN/RESULT/NODAL/EIGENVECTOR"),
              "%s: inventory lists NODAL/EIGENVECTOR with its path and size",
              v);
    }
    gm_file_free(&f);
    unlink(path);
}

/* ---- options ------------------------------------------------------------------ */

static void test_options(void)
{
    char path[512], why[256] = "";
    tmp_path(path, sizeof path, "opts.h5");
    if (fx_h5msc_write(path, FX_H5_PLAIN, why, sizeof why)) {
        CHECK(0, "options fixture written (%s)", why);
        return;
    }
    gm_read_opts o;
    gm_file f;
    gm_err e;

    gm_read_opts_default(&o);
    o.subcase = 2;
    int st = gm_h5msc_read(path, &o, &f, &e);
    CHECK(st == GMSS_OK && f.nset == 1 && f.set[0].subcase == 2
              && f.set[0].nmode == 2,
          "subcase filter 2: one set of 2 modes (st %d, nset %d)", st, f.nset);
    gm_file_free(&f);

    o.subcase = 7;
    st = gm_h5msc_read(path, &o, &f, &e);
    CHECK(st == GMSS_E_NOTFOUND && strstr(e.msg, "subcase 7")
              && strstr(e.msg, "1, 2") && f.nset == 0,
          "absent subcase 7 -> GMSS_E_NOTFOUND listing 1, 2 (%s)", e.msg);
    gm_file_free(&f);

    gm_read_opts_default(&o);
    o.want_shapes = 0;
    st = gm_h5msc_read(path, &o, &f, &e);
    CHECK(st == GMSS_OK, "want_shapes 0 reads (%s)", st ? e.msg : "");
    if (st == GMSS_OK)
        check_fixture_modes(&f, "no shapes", 0, 0);
    gm_file_free(&f);

    gm_read_opts_default(&o);
    o.want_elements = 0;
    st = gm_h5msc_read(path, &o, &f, &e);
    CHECK(st == GMSS_OK && f.nset == 2 && f.set[0].nelemres == 0
              && f.set[1].nelemres == 0 && f.set[0].shape,
          "want_elements 0: shapes but no element results");
    gm_file_free(&f);

    unlink(path);
}

static int log_count;
static void count_log(void *user, int level, const char *msg)
{
    (void)user;
    (void)msg;
    if (level == GMSS_LOG_NOTICE)
        log_count++;
}

static void test_log(void)
{
    char path[512], why[256] = "";
    tmp_path(path, sizeof path, "log.h5");
    if (fx_h5msc_write(path, FX_H5_PLAIN, why, sizeof why)) {
        CHECK(0, "log fixture written (%s)", why);
        return;
    }
    gm_read_opts o;
    gm_read_opts_default(&o);
    o.log.fn = count_log;
    gm_file f;
    gm_err e;
    log_count = 0;
    int st = gm_h5msc_read(path, &o, &f, &e);
    CHECK(st == GMSS_OK && log_count == f.nnotice && log_count >= 1,
          "every notice also goes to the log (%d logged, %d recorded)",
          log_count, f.nnotice);
    gm_file_free(&f);
    unlink(path);
}

/* ---- damaged input --------------------------------------------------------------- */

static void expect_error(const char *path, int status, const char *label,
                         const char *need1, const char *need2)
{
    gm_file f;
    gm_err e;
    int st = gm_h5msc_read(path, NULL, &f, &e);
    int ok = st == status && strstr(e.msg, path) != NULL
             && (!need1 || strstr(e.msg, need1)) && (!need2 || strstr(e.msg, need2))
             && f.nset == 0 && f.ntable == 0;
    CHECK(ok, "%s -> status %d naming the file%s%s%s%s (got %d: %s)", label,
          status, need1 ? ", " : "", need1 ? need1 : "",
          need2 ? ", " : "", need2 ? need2 : "", st, e.msg);
    gm_file_free(&f);
}

static int write_bytes(const char *path, const void *p, size_t n)
{
    FILE *fp = fopen(path, "wb");
    if (!fp)
        return -1;
    size_t w = n ? fwrite(p, 1, n, fp) : 0;
    return fclose(fp) == 0 && w == n ? 0 : -1;
}

static unsigned char *slurp(const char *path, size_t *n)
{
    FILE *fp = fopen(path, "rb");
    if (!fp)
        return NULL;
    fseek(fp, 0, SEEK_END);
    long len = ftell(fp);
    fseek(fp, 0, SEEK_SET);
    unsigned char *b = malloc(len > 0 ? (size_t)len : 1);
    if (b && fread(b, 1, (size_t)len, fp) != (size_t)len) {
        free(b);
        b = NULL;
    }
    fclose(fp);
    *n = (size_t)len;
    return b;
}

static void test_bad_input(void)
{
    char path[512], why[256] = "";

    tmp_path(path, sizeof path, "missing.h5");
    expect_error(path, GMSS_E_IO, "missing file", NULL, NULL);

    tmp_path(path, sizeof path, "empty.h5");
    write_bytes(path, "", 0);
    expect_error(path, GMSS_E_FORMAT, "empty file", "empty", NULL);
    unlink(path);

    tmp_path(path, sizeof path, "text.h5");
    const char *txt = "SOL 103\nCEND\nBEGIN BULK\nENDDATA\n";
    write_bytes(path, txt, strlen(txt));
    expect_error(path, GMSS_E_FORMAT, "text file", "not an HDF5 file", NULL);
    unlink(path);

    tmp_path(path, sizeof path, "nonastran.h5");
    fx_h5msc_write(path, FX_H5_NO_NASTRAN, why, sizeof why);
    expect_error(path, GMSS_E_FORMAT, "HDF5 without /NASTRAN", "/NASTRAN",
                 "not an MSC");
    unlink(path);

    tmp_path(path, sizeof path, "noeig.h5");
    fx_h5msc_write(path, FX_H5_NO_EIGENVALUE, why, sizeof why);
    expect_error(path, GMSS_E_FORMAT, "missing EIGENVALUE",
                 "/NASTRAN/RESULT/SUMMARY/EIGENVALUE", "missing");
    unlink(path);

    /* buckling eigenvectors (DOMAINS ANALYSIS 8, SOL 105 as in pyNastran's
     * buckling_solid_shell_bar.h5) are not vibration modes: subcase 2
     * skipped with a notice, subcase 1 read */
    tmp_path(path, sizeof path, "buckling.h5");
    fx_h5msc_write(path, FX_H5_BUCKLING_2, why, sizeof why);
    {
        gm_file f;
        gm_err e;
        gm_err_clear(&e);
        int st = gm_h5msc_read(path, NULL, &f, &e);
        int noticed = 0;
        for (int i = 0; st == 0 && i < f.nnotice; i++)
            noticed |= strstr(f.notice[i], "skipped subcase 2") != NULL
                       && strstr(f.notice[i], "ANALYSIS 8") != NULL;
        CHECK(st == 0 && f.nset == 1 && f.set[0].subcase == 1
                  && f.set[0].nmode == fx_h5msc_nmode(1) && noticed,
              "buckling subcase 2 (ANALYSIS 8): skipped with a notice, "
              "subcase 1's %d modes read (%s)", fx_h5msc_nmode(1), e.msg);
        gm_file_free(&f);
    }
    unlink(path);

    tmp_path(path, sizeof path, "nan.h5");
    fx_h5msc_write(path, FX_H5_NAN, why, sizeof why);
    char row[64];
    snprintf(row, sizeof row, "row %d", FX_H5_NAN_ROW);
    expect_error(path, GMSS_E_NUMERIC, "NaN in EIGENVECTOR",
                 "/NASTRAN/RESULT/NODAL/EIGENVECTOR", row);
    unlink(path);

    tmp_path(path, sizeof path, "baddom.h5");
    fx_h5msc_write(path, FX_H5_BAD_DOMAIN, why, sizeof why);
    snprintf(row, sizeof row, "row %d: DOMAIN_ID 999", FX_H5_BAD_ROW);
    expect_error(path, GMSS_E_FORMAT, "DOMAIN_ID not in DOMAINS",
                 "/NASTRAN/RESULT/NODAL/EIGENVECTOR", row);
    unlink(path);

    tmp_path(path, sizeof path, "droprow.h5");
    fx_h5msc_write(path, FX_H5_DROP_ROW, why, sizeof why);
    expect_error(path, GMSS_E_FORMAT, "EIGENVECTOR rows not divisible",
                 "/NASTRAN/RESULT/NODAL/EIGENVECTOR", "not divisible");
    unlink(path);

    /* truncated: the fixture cut at several lengths */
    char full[512];
    tmp_path(full, sizeof full, "full.h5");
    fx_h5msc_write(full, FX_H5_PLAIN, why, sizeof why);
    size_t n = 0;
    unsigned char *b = slurp(full, &n);
    CHECK(b && n > 4096, "fixture bytes read (%zu)", n);
    if (b) {
        const size_t cuts[] = {n / 2, n - 100, 1000, 12};
        for (size_t i = 0; i < sizeof cuts / sizeof cuts[0]; i++) {
            tmp_path(path, sizeof path, "cut.h5");
            write_bytes(path, b, cuts[i]);
            gm_file f;
            gm_err e;
            int st = gm_h5msc_read(path, NULL, &f, &e);
            CHECK(st == GMSS_E_FORMAT && strstr(e.msg, path) && f.nset == 0,
                  "truncated at %zu of %zu bytes -> GMSS_E_FORMAT (%s)",
                  cuts[i], n, e.msg);
            gm_file_free(&f);
            unlink(path);
        }
        free(b);
    }
    unlink(full);
}

/* ---- mutated fixtures: one dataset value edited ------------------------------ */

#define DS_DOM "/NASTRAN/RESULT/DOMAINS"
#define DS_EIG "/NASTRAN/RESULT/SUMMARY/EIGENVALUE"
#define DS_VEC "/NASTRAN/RESULT/NODAL/EIGENVECTOR"
#define DS_GRD "/NASTRAN/INPUT/NODE/GRID"

/* Write the fixture with edits, read it, expect status and up to three
 * substrings in the message (which must name the file). */
static void expect_edit(const char *label, const fx_h5_edit *ed, int ned,
                        int status, const char *n1, const char *n2,
                        const char *n3)
{
    char path[512], why[256] = "";
    tmp_path(path, sizeof path, "edit.h5");
    int napplied = 0;
    int wrc = fx_h5msc_write_edits(path, FX_H5_PLAIN, ed, ned, &napplied, why,
                                   sizeof why);
    gm_file f;
    gm_err e;
    gm_err_clear(&e);
    int st = gm_h5msc_read(path, NULL, &f, &e);
    int ok = wrc == 0 && napplied == ned && st == status
             && (status == GMSS_OK || strstr(e.msg, path) != NULL)
             && (!n1 || strstr(e.msg, n1)) && (!n2 || strstr(e.msg, n2))
             && (!n3 || strstr(e.msg, n3));
    CHECK(ok, "%s -> status %d with '%s' '%s' '%s' (wrote %d, %d of %d "
          "edits applied; got %d: %s)", label, status, n1 ? n1 : "",
          n2 ? n2 : "", n3 ? n3 : "", wrc, napplied, ned, st, e.msg);
    gm_file_free(&f);
    unlink(path);
}

static void test_mutations(void)
{
    char want[160];
    /* issue 21: one domain of an eigenvector subcase with ANALYSIS 8 (the
     * others 2): its rows had mode index -1 and build_set wrote before
     * its buffers.  Now: the subcase mixes analyses, an error naming both
     * domains and both codes. */
    for (int mode = 1; mode <= 2; mode++) {
        fx_h5_edit ed = {"DOMAINS", fx_h5msc_domain_row(1, mode), "ANALYSIS",
                         0, 0, 8};
        char label[96];
        snprintf(label, sizeof label, "subcase 1 mode %d's domain ANALYSIS 8 "
                 "among ANALYSIS 2", mode);
        snprintf(want, sizeof want, "domain %d", 10 + mode);
        expect_edit(label, &ed, 1, GMSS_E_FORMAT, DS_DOM, want,
                    "ANALYSIS 8");
    }
    /* NaN grid coordinate (the OP2 reader refuses them too) */
    {
        fx_h5_edit ed = {"GRID", fx_h5msc_grid_row(3), "X", 1, NAN, 0};
        snprintf(want, sizeof want, "row %d", fx_h5msc_grid_row(3));
        expect_edit("GRID 3 X[1] = NaN", &ed, 1, GMSS_E_NUMERIC, DS_GRD, want,
                    "ID 3");
        ed.value = -INFINITY;
        ed.k = 2;
        expect_edit("GRID 3 X[2] = -inf", &ed, 1, GMSS_E_NUMERIC, DS_GRD,
                    want, "ID 3");
    }
    /* duplicate grid id: rows 0 (5) and 1 (1 -> 5) */
    {
        fx_h5_edit ed = {"GRID", fx_h5msc_grid_row(1), "ID", 0, 0, 5};
        expect_edit("GRID id 1 -> 5 (twice)", &ed, 1, GMSS_E_FORMAT, DS_GRD,
                    "ID 5", "rows 0 and 1");
    }
    /* FREQ / OMEGA against EIGEN of the same row */
    {
        int row = fx_h5msc_eigenvalue_row(1, 2);
        fx_h5_edit ed = {"EIGENVALUE", row, "FREQ", 0, 16.6, 0};
        snprintf(want, sizeof want, "row %d", row);
        expect_edit("EIGENVALUE FREQ 16.6 for an eigenvalue of 16.5 Hz", &ed,
                    1, GMSS_E_FORMAT, DS_EIG, want, "FREQ 16.6");
        fx_h5_edit eo = {"EIGENVALUE", row, "OMEGA", 0, 2.0, 0};
        expect_edit("EIGENVALUE OMEGA 2 against EIGEN", &eo, 1, GMSS_E_FORMAT,
                    DS_EIG, want, "OMEGA 2");
        /* EIGEN changed alone: FREQ and OMEGA both disagree with it */
        fx_h5_edit ee = {"EIGENVALUE", row, "EIGEN", 0, 1.0e4, 0};
        expect_edit("EIGENVALUE EIGEN 1e4 against FREQ / OMEGA", &ee, 1,
                    GMSS_E_FORMAT, DS_EIG, want, "EIGEN 10000");
        /* a consistent edit of all three is read back */
        double fq = 20.0, om = 6.283185307179586477 * fq;
        fx_h5_edit all[3] = {{"EIGENVALUE", row, "FREQ", 0, fq, 0},
                             {"EIGENVALUE", row, "OMEGA", 0, om, 0},
                             {"EIGENVALUE", row, "EIGEN", 0, om * om, 0}};
        expect_edit("EIGEN, OMEGA, FREQ edited consistently (20 Hz)", all, 3,
                    GMSS_OK, NULL, NULL, NULL);
    }
    /* generalized mass <= 0 */
    {
        int row = fx_h5msc_eigenvalue_row(2, 1);
        snprintf(want, sizeof want, "row %d", row);
        fx_h5_edit ed = {"EIGENVALUE", row, "MASS", 0, 0.0, 0};
        expect_edit("EIGENVALUE MASS 0", &ed, 1, GMSS_E_NUMERIC, DS_EIG, want,
                    "MASS 0");
        ed.value = -1.5;
        expect_edit("EIGENVALUE MASS -1.5", &ed, 1, GMSS_E_NUMERIC, DS_EIG,
                    want, "MASS -1.5");
        /* MASS and STIFF both 0: not given (what gmss's own writer writes
         * for an unknown generalized mass): NaN, with a notice */
        fx_h5_edit two[2] = {{"EIGENVALUE", row, "MASS", 0, 0.0, 0},
                             {"EIGENVALUE", row, "STIFF", 0, 0.0, 0}};
        char path[512], why[256];
        tmp_path(path, sizeof path, "edit.h5");
        fx_h5msc_write_edits(path, FX_H5_PLAIN, two, 2, NULL, why, sizeof why);
        gm_file f;
        gm_err e;
        gm_err_clear(&e);
        int st = gm_h5msc_read(path, NULL, &f, &e);
        const gm_modeset *m2 = st == 0 && f.nset == 2 ? &f.set[1] : NULL;
        CHECK(m2 && m2->subcase == 2 && isnan(m2->mode[0].genmass)
                  && isnan(m2->mode[0].genstiff) && m2->mode[1].genmass == 2.0
                  && has_notice(&f, "MASS and STIFF are 0 for 1 of 2 modes"),
              "MASS = STIFF = 0: generalized mass not given (NaN), noticed "
              "(%d: %s)", st, st ? e.msg : f.nnotice ? f.notice[0] : "");
        gm_file_free(&f);
        unlink(path);
    }
    /* extreme integers in every integer field the reader uses, first row
     * of each table (the 64-bit ids, counts and codes): an error or a good
     * read, never a crash (run under ASan+UBSan in CI) */
    {
        static const struct {
            const char *table, *field;
        } ints[] = {
            {"DOMAINS", "ID"},        {"DOMAINS", "SUBCASE"},
            {"DOMAINS", "MODE"},      {"DOMAINS", "ANALYSIS"},
            {"EIGENVALUE", "MODE"},   {"EIGENVALUE", "ORDER"},
            {"EIGENVALUE", "DOMAIN_ID"}, {"EIGENVECTOR", "ID"},
            {"EIGENVECTOR", "DOMAIN_ID"}, {"GRID", "ID"},
            {"GRID", "CP"},           {"GRID", "CD"},
            {"SPOINT", "ID"},         {"BAR", "EID"},
            {"BAR", "DOMAIN_ID"},
        };
        const int64_t vals[] = {INT64_MIN, INT64_MAX, INT64_MIN + 1, -1, 0,
                                (int64_t)INT32_MAX + 1};
        int nok = 0, nbad = 0, nall = 0;
        char first_bad[300] = "";
        /* under valgrind (check.h) the first three values on the first row
         * only: each edit is a new file (~0.1 s plain); the plain and ASan
         * runs take all 6 values on both rows */
        const int vg = check_under_valgrind();
        const size_t nval = vg ? 3 : sizeof vals / sizeof vals[0];
        const int row_step = vg ? 10 : 9;
        for (size_t i = 0; i < sizeof ints / sizeof ints[0]; i++)
            for (size_t v = 0; v < nval; v++)
                for (int row = 0; row < 10; row += row_step) {
                    char path[512], why[256];
                    tmp_path(path, sizeof path, "edit.h5");
                    fx_h5_edit ed = {ints[i].table, row, ints[i].field, 0, 0,
                                     vals[v]};
                    int nap = 0;
                    fx_h5msc_write_edits(path, FX_H5_PLAIN, &ed, 1, &nap, why,
                                         sizeof why);
                    if (nap < 1) /* BAR: force and stress tables */
                        continue;
                    nall++;
                    gm_file f;
                    gm_err e;
                    gm_err_clear(&e);
                    int st = gm_h5msc_read(path, NULL, &f, &e);
                    if (st == GMSS_OK)
                        nok++;
                    else if (st < GMSS_OK && strstr(e.msg, path)
                             && st != GMSS_E_INTERNAL)
                        nbad++;
                    else if (!first_bad[0])
                        snprintf(first_bad, sizeof first_bad,
                                 "%s.%s row %d = %lld: %d %s", ints[i].table,
                                 ints[i].field, row, (long long)vals[v], st,
                                 e.msg);
                    gm_file_free(&f);
                    unlink(path);
                }
        CHECK(nall > (vg ? 30 : 130) && nok + nbad == nall,
              "%d extreme-integer edits: %d read, %d clean errors naming the "
              "file, none else (%s)", nall, nok, nbad, first_bad);
    }
}

/* The reader must leave the thread's HDF5 error handler as it found it. */
static int handler_calls;
static herr_t my_handler(hid_t stack, void *data)
{
    (void)stack;
    (void)data;
    handler_calls++;
    return 0;
}

static void test_error_handler_restored(void)
{
    H5E_auto2_t fn0;
    void *d0;
    H5Eget_auto2(H5E_DEFAULT, &fn0, &d0);
    int tag = 42;
    H5Eset_auto2(H5E_DEFAULT, my_handler, &tag);
    char path[512];
    tmp_path(path, sizeof path, "cut2.h5");
    unsigned char sig[600] = {0x89, 'H', 'D', 'F', '\r', '\n', 0x1a, '\n'};
    write_bytes(path, sig, sizeof sig);   /* signature, then garbage */
    gm_file f;
    gm_err e;
    handler_calls = 0;
    int st = gm_h5msc_read(path, NULL, &f, &e);
    H5E_auto2_t fn1;
    void *d1;
    H5Eget_auto2(H5E_DEFAULT, &fn1, &d1);
    CHECK(st == GMSS_E_FORMAT && strstr(e.msg, "HDF5:"),
          "signature + garbage -> GMSS_E_FORMAT with HDF5's detail (%s)",
          e.msg);
    CHECK(fn1 == my_handler && d1 == &tag && handler_calls == 0,
          "caller's HDF5 error handler restored and never called (%d calls)",
          handler_calls);
    H5Eset_auto2(H5E_DEFAULT, fn0, d0);
    gm_file_free(&f);
    unlink(path);
}

/* ---- sniff and user block ---------------------------------------------------------- */

static void test_sniff(void)
{
    static unsigned char buf[2048];
    static const unsigned char sig[8] = {0x89, 'H', 'D', 'F', '\r', '\n', 0x1a,
                                         '\n'};
    memset(buf, 0, sizeof buf);
    CHECK(!gm_h5msc_sniff(buf, sizeof buf), "sniff: zeros are not HDF5");
    memcpy(buf, sig, 8);
    CHECK(gm_h5msc_sniff(buf, sizeof buf), "sniff: signature at 0");
    CHECK(!gm_h5msc_sniff(buf, 7), "sniff: 7 bytes are too few");
    memset(buf, 0, 8);
    memcpy(buf + 512, sig, 8);
    CHECK(gm_h5msc_sniff(buf, sizeof buf), "sniff: signature at 512");
    CHECK(!gm_h5msc_sniff(buf, 519), "sniff: signature cut by n");
    memset(buf + 512, 0, 8);
    memcpy(buf + 100, sig, 8);
    CHECK(!gm_h5msc_sniff(buf, sizeof buf),
          "sniff: signature at 100 is not a superblock position");
    memcpy(buf + 1024, sig, 8);
    CHECK(gm_h5msc_sniff(buf, sizeof buf), "sniff: signature at 1024");
    CHECK(!gm_h5msc_sniff(NULL, 100), "sniff: NULL");

    char path[512], why[256] = "";
    tmp_path(path, sizeof path, "ublock.h5");
    fx_h5msc_write(path, FX_H5_USERBLOCK, why, sizeof why);
    size_t n = 0;
    unsigned char *b = slurp(path, &n);
    CHECK(b && gm_h5msc_sniff(b, (int64_t)n) && memcmp(b, sig, 8) != 0,
          "user-block file: signature found past byte 0");
    free(b);
    gm_file f;
    gm_err e;
    int st = gm_h5msc_read(path, NULL, &f, &e);
    CHECK(st == GMSS_OK && f.nset == 2, "user-block file reads (%s)",
          st ? e.msg : "");
    gm_file_free(&f);
    unlink(path);
}

/* ---- the real MSC file ----------------------------------------------------------------- */

static void test_peer(void)
{
    const char *sh = check_shared_dir();
    if (!sh) {
        printf("ok %d - peer modes_elements.h5 # SKIP no shared/\n",
               ++check_n_);
        return;
    }
    char path[1024];
    snprintf(path, sizeof path, "%s/peer-data/elements/modes_elements.h5", sh);
    gm_file f;
    gm_err e;
    int st = gm_h5msc_read(path, NULL, &f, &e);
    CHECK(st == GMSS_OK, "peer: modes_elements.h5 reads (%s)", st ? e.msg : "");
    if (st != GMSS_OK) {
        gm_file_free(&f);
        return;
    }
    /* 206 datasets: h5py visititems over the file */
    CHECK(f.ntable == 206, "peer: inventory of 206 datasets (got %d)",
          f.ntable);
    CHECK(f.nset == 1 && f.set[0].subcase == 1,
          "peer: one subcase, 1 (nset %d)", f.nset);
    if (f.nset != 1) {
        gm_file_free(&f);
        return;
    }
    const gm_modeset *m = &f.set[0];
    /* README (pyNastran, OP2 LAMA): 3 modes */
    CHECK(m->nmode == 3, "peer: 3 modes (got %d)", m->nmode);
    if (m->nmode == 3) {
        /* README cycles [1.482246e-10 3.353940e-09 1.482246e-10] (OP2); the
         * HDF5 summary of the same run stores FREQ = 0.0 exactly (h5py), so
         * the two agree to the rigid-body scale only: 1e-8 Hz absolute */
        const double cyc[3] = {1.482246e-10, 3.353940e-09, 1.482246e-10};
        for (int k = 0; k < 3; k++) {
            CHECK(m->mode[k].id == k + 1, "peer: mode %d id", k + 1);
            CHECK_ABS(m->mode[k].cycles, cyc[k], 1e-8, "peer: mode %d cycles",
                      k + 1);
            CHECK_REL(m->mode[k].genmass, 1.0, 1e-12,
                      "peer: mode %d generalized mass (README)", k + 1);
        }
    }
    /* h5py: 43 distinct point ids per mode = the 40 GRID cards + SPOINT
     * 100..102 of geom.inc (below); the README's 42 points are pyNastran's
     * count for the OP2 */
    CHECK(m->npoint == 43, "peer: 43 points in EIGENVECTOR (got %d)",
          m->npoint);
    int i22 = gm_modeset_point_index(m, 22);
    CHECK(i22 >= 0 && m->shape, "peer: point 22 present");
    if (i22 >= 0 && m->shape) {
        double s = 0;
        for (int c = 0; c < 6; c++)
            s += fabs(m->shape[(size_t)i22 * 6 + c]);
        CHECK(s == 0, "peer: point 22 mode 1 T1..R3 all zero (README)");
        double mx = 0;
        for (size_t j = 0; j < (size_t)m->npoint * 6; j++)
            mx = fmax(mx, fabs(m->shape[j]));
        /* h5py: max|phi| of mode 1 (domain 4) = 1.321914289711819 at grid 28
         * T2.  The README's 4.30615 is the OP2's mode 1: the three modes
         * are (near-)rigid-body with equal zero eigenvalues, so each file
         * holds its own basis of that space. */
        CHECK_REL(mx, 1.321914289711819, 1e-14, "peer: max|phi| mode 1");
        int i28 = gm_modeset_point_index(m, 28), i32 = gm_modeset_point_index(
                                                     m, 32);
        if (i28 >= 0 && i32 >= 0) {
            CHECK_REL(m->shape[(size_t)i28 * 6 + 0], -0.3409786121368712,
                      1e-14, "peer: grid 28 mode 1 T1 (h5py)");
            CHECK_REL(m->shape[((size_t)2 * m->npoint + i32) * 6 + 2],
                      -0.2668191891111868, 1e-14,
                      "peer: grid 32 mode 3 T3 (h5py)");
        }
    }
    int i101 = gm_modeset_point_index(m, 101);
    CHECK(i101 >= 0 && m->point[i101].kind == GM_POINT_SCALAR,
          "peer: 101 is a scalar point (INPUT/NODE/SPOINT)");
    /* grids.  modes_elements.bdf takes its GRID cards from INCLUDE
     * 'geom.inc', which shared/ does not ship; the cards below are from
     * that file in the public pyNastran repository
     * (models/elements/geom.inc, commit 0596353): 40 GRID cards (ids 1-33,
     * 60-65, 70), SPOINT,100,THRU,102 (line 1), all CP / CD blank (0).
     *   line 3: "GRID     13             .5      .5      3."
     *   "GRID\t70\t\t1.5\t0.\t-2.6"       (after "$ bend")
     *   "GRID\t62\t\t-1.\t1.\t-0.5"       (after "$ cquad8/ctria6") */
    CHECK(f.ngrid == 40, "peer: 40 grids (got %d)", f.ngrid);
    const double want[3][4] = {{13, 0.5, 0.5, 3.0},
                               {70, 1.5, 0.0, -2.6},
                               {62, -1.0, 1.0, -0.5}};
    for (int q = 0; q < 3; q++) {
        const gm_grid *g = NULL;
        for (int32_t i = 0; i < f.ngrid; i++)
            if (f.grid[i].id == (int32_t)want[q][0])
                g = &f.grid[i];
        CHECK(g && g->x[0] == want[q][1] && g->x[1] == want[q][2]
                  && g->x[2] == want[q][3] && g->cp == 0 && g->cd == 0,
              "peer: grid %d coordinates", (int)want[q][0]);
    }
    /* element results: README lists cbar/cbeam/celas1-4/conrod/crod/ctube/
     * cshear forces and cbar/cbeam/celas1-3/conrod/crod/ctube/cshear
     * stresses among others */
    const char *forces[] = {"BAR", "BEAM", "CONROD", "ELAS1", "ELAS2",
                            "ELAS3", "ELAS4", "ROD", "SHEAR", "TUBE"};
    const char *stresses[] = {"BAR", "BEAM", "CONROD", "ELAS1", "ELAS2",
                              "ELAS3", "ROD", "SHEAR", "TUBE"};
    int missing = 0;
    for (size_t i = 0; i < sizeof forces / sizeof forces[0]; i++) {
        char t[64];
        snprintf(t, sizeof t, "ELEMENT_FORCE/%s", forces[i]);
        missing += find_er(m, t) == NULL;
    }
    for (size_t i = 0; i < sizeof stresses / sizeof stresses[0]; i++) {
        char t[64];
        snprintf(t, sizeof t, "STRESS/%s", stresses[i]);
        missing += find_er(m, t) == NULL;
    }
    CHECK(missing == 0, "peer: 10 force and 9 stress types read (%d missing)",
          missing);
    const gm_elemres *el = find_er(m, "ELEMENT_FORCE/ELAS1");
    /* h5py: ELAS1 EIDs 30..33, row 0 (EID 30, domain 4 = mode 1) F */
    CHECK(el && el->nitem == 4 && el->ncomp == 1 && el->eid[0] == 30
              && strcmp(el->etype, "CELAS1") == 0,
          "peer: CELAS1 forces 4 elements x 1 component");
    if (el && el->nitem == 4 && el->ncomp == 1)
        CHECK_REL(el->value[0], 1.8671107907337516e-10, 1e-14,
                  "peer: CELAS1 30 mode 1 F (h5py)");
    el = find_er(m, "ELEMENT_FORCE/BAR");
    if (el && el->nitem == 1 && el->ncomp == 8) /* BAR rows are element-major */
        CHECK_REL(el->value[(size_t)1 * 8 + 0], 7.574222146850669e-07, 1e-14,
                  "peer: CBAR 13 mode 2 BM1A (h5py)");
    else
        CHECK(0, "peer: CBAR force 1 element x 8 components");
    el = find_er(m, "STRESS/ROD");
    if (el && el->nitem == 2 && el->ncomp == 4)
        CHECK_REL(el->value[((size_t)1 * 2 + 1) * 4 + 0],
                  1.2005738439034583e-07, 1e-14,
                  "peer: CROD 15 mode 2 stress A (h5py)");
    else
        CHECK(0, "peer: CROD stress 2 elements x 4 components");
    el = find_er(m, "ELEMENT_FORCE/BEAM");
    if (el && el->nitem == 1 && el->ncomp == 99)
        CHECK(el->value[10] == 26 && strcmp(el->comp[10], "GRID[10]") == 0
                  && el->value[11 + 10] == 1.0,
              "peer: CBEAM 12 GRID[10] = 26, SD[10] = 1 (h5py)");
    else
        CHECK(0, "peer: CBEAM force 1 element x 99 components");
    CHECK(has_notice(&f, "ELEMENT_FORCE/QUAD4_CN")
              && has_notice(&f, "STRESS/HEXA"),
          "peer: notices for unsupported QUAD4_CN forces and HEXA stresses");
    gm_file_free(&f);
}

/* ---- PVT: the run's PARAM entries -------------------------------------------- */

/* one row of a PVT table written by the test: MSC's layout (peer-data
 * modes_elements.h5, h5dump: NAME string 8 NULLTERM, VALUE int64 / string
 * 8, DOMAIN_ID int64) */
typedef struct pvt_row {
    const char *name;
    int64_t i;
    double r;
    const char *s;
} pvt_row;

/* add /NASTRAN/INPUT/PARAMETER/PVT/<table> to the file at path; kind 'i'
 * int64 VALUE, 'd' float64, 'c' string 8 */
static int add_pvt(const char *path, const char *table, int kind,
                   const pvt_row *row, int n)
{
    hid_t f = H5Fopen(path, H5F_ACC_RDWR, H5P_DEFAULT);
    if (f < 0)
        return -1;
    hid_t lc = H5Pcreate(H5P_LINK_CREATE);
    H5Pset_create_intermediate_group(lc, 1);
    htri_t ex = H5Lexists(f, "/NASTRAN/INPUT", H5P_DEFAULT) > 0 &&
                H5Lexists(f, "/NASTRAN/INPUT/PARAMETER", H5P_DEFAULT) > 0 &&
                H5Lexists(f, "/NASTRAN/INPUT/PARAMETER/PVT", H5P_DEFAULT) > 0;
    if (!ex) {
        hid_t g = H5Gcreate2(f, "/NASTRAN/INPUT/PARAMETER/PVT", lc,
                             H5P_DEFAULT, H5P_DEFAULT);
        if (g >= 0)
            H5Gclose(g);
    }
    enum { RS = 24 };
    hid_t s8 = H5Tcopy(H5T_C_S1);
    H5Tset_size(s8, 8);
    H5Tset_strpad(s8, H5T_STR_NULLTERM);
    hid_t t = H5Tcreate(H5T_COMPOUND, RS);
    H5Tinsert(t, "NAME", 0, s8);
    H5Tinsert(t, "VALUE", 8,
              kind == 'i' ? H5T_STD_I64LE : kind == 'd' ? H5T_IEEE_F64LE : s8);
    H5Tinsert(t, "DOMAIN_ID", 16, H5T_STD_I64LE);
    unsigned char buf[16 * RS];
    memset(buf, 0, sizeof buf);
    for (int k = 0; k < n && k < 16; k++) {
        unsigned char *b = buf + (size_t)k * RS;
        /* MSC pads names with blanks to 8 characters */
        char nm[9];
        snprintf(nm, sizeof nm, "%-8s", row[k].name);
        memcpy(b, nm, 8);
        if (kind == 'i') {
            memcpy(b + 8, &row[k].i, 8);
        } else if (kind == 'd') {
            memcpy(b + 8, &row[k].r, 8);
        } else {
            snprintf(nm, sizeof nm, "%-8s", row[k].s);
            memcpy(b + 8, nm, 8);
        }
        int64_t dom = 0;
        memcpy(b + 16, &dom, 8);
    }
    char dpath[128];
    snprintf(dpath, sizeof dpath, "/NASTRAN/INPUT/PARAMETER/PVT/%s", table);
    hsize_t dim = (hsize_t)n;
    hid_t sp = H5Screate_simple(1, &dim, NULL);
    hid_t d = H5Dcreate2(f, dpath, t, sp, lc, H5P_DEFAULT, H5P_DEFAULT);
    int rc = d < 0 || H5Dwrite(d, t, H5S_ALL, H5S_ALL, H5P_DEFAULT, buf) < 0;
    if (d >= 0)
        H5Dclose(d);
    H5Sclose(sp);
    H5Tclose(t);
    H5Tclose(s8);
    H5Pclose(lc);
    H5Fclose(f);
    return rc ? -1 : 0;
}

static const gm_param *pvt_find(const gm_pvt0 *pv, const char *name)
{
    for (int32_t i = 0; i < pv->nparam; i++)
        if (strcmp(pv->param[i].name, name) == 0)
            return &pv->param[i];
    return NULL;
}

/* PARAM,GRDPNT from PVT/INT is the MEFFMASS / OGPWG reference point
 * (gm_meff_ref_point), as the OP2 route takes it from PVT0 */
static void test_pvt(void)
{
    char path[512], why[256] = "";
    tmp_path(path, sizeof path, "pvt.h5");
    gm_file f;
    gm_err e;
    int32_t ref = -7;
    int known = -1;
    /* no PVT group: pvt0 absent, the reference point unknown */
    int w = fx_h5msc_write(path, FX_H5_PLAIN, why, sizeof why);
    int st = w ? -1 : gm_h5msc_read(path, NULL, &f, &e);
    CHECK(st == 0 && !f.pvt0.present && gm_meff_ref_point(&f, path, &ref,
                                                          &known, &e) == 0 &&
              !known,
          "PVT: a file without the group has no pvt0, reference point "
          "unknown (%s)", st ? e.msg : why);
    if (st == 0)
        gm_file_free(&f);
    /* INT with GRDPNT 305 and POST -1, CHAR, DOUBLE with WTMASS */
    const pvt_row ints[] = {{"POST", -1, 0, NULL}, {"GRDPNT", 305, 0, NULL}};
    const pvt_row chars[] = {{"AUTOSPC", 0, 0, "NO"},
                             {"PRTMAXIM", 0, 0, "YES"}};
    const pvt_row reals[] = {{"WTMASS", 0, 0.00259, NULL}};
    w = fx_h5msc_write(path, FX_H5_PLAIN, why, sizeof why) ||
        add_pvt(path, "INT", 'i', ints, 2) ||
        add_pvt(path, "CHAR", 'c', chars, 2) ||
        add_pvt(path, "DOUBLE", 'd', reals, 1);
    st = w ? -1 : gm_h5msc_read(path, NULL, &f, &e);
    if (st == 0) {
        const gm_pvt0 *pv = &f.pvt0;
        const gm_param *a = pvt_find(pv, "AUTOSPC"),
                       *b = pvt_find(pv, "PRTMAXIM"),
                       *c = pvt_find(pv, "POST");
        int ok = pv->present && pv->complete && pv->nall == 5 &&
                 pv->has_grdpnt && pv->grdpnt == 305 && pv->has_wtmass &&
                 pv->wtmass == 0.00259 && a && a->type == GM_PARAM_CHAR &&
                 strcmp(a->s, "NO") == 0 && b && strcmp(b->s, "YES") == 0 &&
                 c && c->type == GM_PARAM_INT && c->i == -1;
        ref = -7;
        known = -1;
        int rs = gm_meff_ref_point(&f, path, &ref, &known, &e);
        CHECK(ok && rs == 0 && known && ref == 305,
              "PVT: INT (POST -1, GRDPNT 305), CHAR (AUTOSPC NO, PRTMAXIM "
              "YES), DOUBLE (WTMASS 0.00259) read; the MEFFMASS reference "
              "point is grid 305 (%d entries, ref %d known %d)",
              (int)pv->nall, (int)ref, known);
        gm_file_free(&f);
    } else {
        CHECK(0, "PVT fixture read (%s)", w ? "write failed" : e.msg);
    }
    /* INT without GRDPNT: NASTRAN's default -1, the basic origin */
    w = fx_h5msc_write(path, FX_H5_PLAIN, why, sizeof why) ||
        add_pvt(path, "INT", 'i', ints, 1);
    st = w ? -1 : gm_h5msc_read(path, NULL, &f, &e);
    if (st == 0) {
        ref = -7;
        known = -1;
        int rs = gm_meff_ref_point(&f, path, &ref, &known, &e);
        CHECK(f.pvt0.present && !f.pvt0.has_grdpnt && rs == 0 && known &&
                  ref == 0,
              "PVT without GRDPNT: MEFFMASS about the basic origin (known "
              "%d, ref %d)", known, (int)ref);
        gm_file_free(&f);
    }
    /* a table the reader does not decode: a notice, not complete, so no
       GRDPNT is not taken as the default */
    w = fx_h5msc_write(path, FX_H5_PLAIN, why, sizeof why) ||
        add_pvt(path, "INT", 'i', ints, 1) ||
        add_pvt(path, "CPLX", 'd', reals, 1);
    st = w ? -1 : gm_h5msc_read(path, NULL, &f, &e);
    if (st == 0) {
        known = -1;
        int rs = gm_meff_ref_point(&f, path, &ref, &known, &e);
        CHECK(f.pvt0.present && !f.pvt0.complete && rs == 0 && !known &&
                  has_notice(&f, "PVT/CPLX: PARAM table not decoded"),
              "PVT with an unknown table: notice, reference point unknown "
              "(known %d)", known);
        gm_file_free(&f);
    }
    /* GRDPNT as a string: refused naming the dataset */
    const pvt_row badc[] = {{"GRDPNT", 0, 0, "305"}};
    w = fx_h5msc_write(path, FX_H5_PLAIN, why, sizeof why) ||
        add_pvt(path, "CHAR", 'c', badc, 1);
    gm_err_clear(&e);
    st = w ? -1 : gm_h5msc_read(path, NULL, &f, &e);
    CHECK(st == GMSS_E_FORMAT && strstr(e.msg, "PVT/CHAR") &&
              strstr(e.msg, "GRDPNT is not a 32-bit integer"),
          "PVT: GRDPNT in the CHAR table refused: %s", e.msg);
    if (st == 0)
        gm_file_free(&f);
    unlink(path);

    /* the real MSC file: its PVT = the same run's OP2 PVT0 read by the
       OP2 reader (a different file and reader) = the bulk data's PARAM
       cards (POST -1, AUTOSPC NO, PRTMAXIM YES) */
    const char *sh = check_shared_dir();
    if (!sh) {
        printf("ok %d - PVT of modes_elements.h5 # SKIP no shared/\n",
               ++check_n_);
        return;
    }
    char hp[1024], op[1024];
    snprintf(hp, sizeof hp, "%s/peer-data/elements/modes_elements.h5", sh);
    snprintf(op, sizeof op, "%s/peer-data/elements/modes_elements.op2", sh);
    gm_file g;
    gm_err e2;
    st = gm_h5msc_read(hp, NULL, &f, &e);
    int so = gm_op2_read(op, NULL, &g, &e2);
    if (st == 0 && so == 0) {
        const gm_pvt0 *h = &f.pvt0, *o = &g.pvt0;
        int same = h->present && o->present && h->complete && o->complete &&
                   h->nall == 3 && o->nall == h->nall && !h->has_grdpnt &&
                   !o->has_grdpnt;
        for (int32_t i = 0; same && i < h->nparam; i++) {
            const gm_param *x = &h->param[i], *y = pvt_find(o, x->name);
            same = y && x->type == y->type &&
                   (x->type == GM_PARAM_CHAR ? strcmp(x->s, y->s) == 0
                                             : x->i == y->i);
        }
        const gm_param *po = pvt_find(h, "POST"), *pa = pvt_find(h, "AUTOSPC"),
                       *pp = pvt_find(h, "PRTMAXIM");
        same = same && po && po->i == -1 && pa && strcmp(pa->s, "NO") == 0 &&
               pp && strcmp(pp->s, "YES") == 0;
        CHECK(same, "peer: modes_elements.h5 PVT (%d entries) = the OP2's "
              "PVT0 = the bulk PARAMs POST -1, AUTOSPC NO, PRTMAXIM YES; no "
              "GRDPNT", (int)h->nall);
    } else {
        CHECK(0, "peer PVT: h5 %s; op2 %s", st ? e.msg : "ok",
              so ? e2.msg : "ok");
    }
    if (st == 0)
        gm_file_free(&f);
    if (so == 0)
        gm_file_free(&g);
}

/* HDF5 1.10.8 itself crashes on this damaged file (doc/bad-inputs.md,
 * finding 7): the read runs first in a checking child (io/isolate.h), so
 * this process survives and gets GMSS_E_FORMAT naming the file and the
 * library.  Without the check (GMSS_HDF5_ISOLATE=0) good files read the
 * same. */
static void test_isolation(void)
{
    const char *src = getenv("GMSS_SOURCE_ROOT");
    if (!src) {
        printf("# GMSS_SOURCE_ROOT not set: isolation case not run\n");
        return;
    }
    char path[1024];
    snprintf(path, sizeof path, "%s/tests/fuzz/regressions/h5msc/"
             "hdf5-symtab-btree-null-read.h5", src);
    CHECK(gm_h5msc_isolated(), "checking child on by default");
    const char *pre = getenv("LD_PRELOAD");
    if (pre && strstr(pre, "vgpreload")) {
        /* memcheck reports HDF5's own invalid read in the child, and its
         * --error-exitcode replaces the child's exit code */
        printf("ok %d - # SKIP the HDF5-crashing file under valgrind\n",
               ++check_n_);
    } else {
        gm_file f;
        gm_err e;
        int st = gm_h5msc_read(path, NULL, &f, &e);
        CHECK(st == GMSS_E_FORMAT && strstr(e.msg, path)
                  && strstr(e.msg, "inside libhdf5")
                  && strstr(e.msg, "damaged"),
              "file that crashes HDF5: GMSS_E_FORMAT naming file and "
              "library (%d: %s)", st, e.msg);
        CHECK(f.nset == 0 && f.set == NULL, "nothing returned from it");
    }
    /* the same process can go on reading good files */
    setenv("GMSS_HDF5_ISOLATE", "0", 1);
    CHECK(!gm_h5msc_isolated(), "GMSS_HDF5_ISOLATE=0 turns the check off");
    read_fixture(FX_H5_PLAIN, "double, no checking child", 0);
    unsetenv("GMSS_HDF5_ISOLATE");
    read_fixture(FX_H5_PLAIN, "double, after the crash case", 0);
}

int main(void)
{
    snprintf(tmpdir, sizeof tmpdir, "/tmp/gmss_h5msc_XXXXXX");
    if (!mkdtemp(tmpdir)) {
        printf("Bail out! mkdtemp failed\n");
        return 1;
    }
    test_sniff();
    read_fixture(FX_H5_PLAIN, "double", 0);
    /* float32 fields: exactly representable content, but omega and lambda
     * are rounded to float: 1 ulp of float */
    read_fixture(FX_H5_FLOAT32, "float32/int32", 1.2e-7);
    read_fixture(FX_H5_REORDER, "reordered fields", 0);
    read_fixture(FX_H5_FLOAT32 | FX_H5_REORDER, "float32 + reordered", 1.2e-7);
    test_options();
    test_log();
    test_bad_input();
    test_mutations();
    test_error_handler_restored();
    test_peer();
    test_pvt();
    test_isolation();
    rmdir(tmpdir);
    return check_done();
}
