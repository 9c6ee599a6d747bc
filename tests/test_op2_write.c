/* test_op2_write.c — the OP2 writer (io/op2_write.c).
 *
 * References, none of them the writer's own output:
 *   - a small OP2 decoder written here from the DMAP framing facts (blocks,
 *     markers, -k 1 0 groups, 146-word headers): every header word and
 *     every data word of the result tables against the values put in;
 *   - the project's reader io/op2.c: framing walked without error, GEOM1
 *     grids, the inventory, and for mode sets every value read back;
 *   - cross-format: the MSC HDF5 and punch fixtures read by their readers,
 *     converted to OP2, read back;
 *   - pyNastran (optional, env GMSS_PYNASTRAN = pyNastran:cpylog paths):
 *     tests/peer_check_op2.py reads the files and compares with an
 *     expectation list this test writes from its inputs.
 * Atomic output: existing file without force, missing directory, a file
 * size limit (RLIMIT_FSIZE in a child) — no partial output, no temporary.
 */
#define _DEFAULT_SOURCE 1

#include <dirent.h>
#include <float.h>
#include <math.h>
#include <signal.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/resource.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include "check.h"
#include "fixture_h5msc.h"
#include "fixture_punch.h"
#include "h5msc.h"
#include "h5msc_write.h"
#include "op2.h"
#include "op2_write.h"
#include "punch.h"
#include "punch_write.h"
#include "results_compare.h"

static char tmpdir[] = "/tmp/gmss_test_op2_write_XXXXXX";

static void path_in(char *out, size_t n, const char *name)
{
    snprintf(out, n, "%s/%s", tmpdir, name);
}

/* ---- a small independent OP2 decoder (32-bit little-endian) ------------ */

typedef struct drec {
    int32_t *w;
    long n;
} drec;

typedef struct dtab {
    char name[9];
    int32_t trailer[7];
    int nrec;
    drec rec[256];
} dtab;

typedef struct dfile {
    int ntab;
    dtab tab[32];
    int32_t header_date[3];
    char label[9];
    int bad;
    char why[200];
} dfile;

static unsigned char *slurp(const char *path, long *n)
{
    FILE *f = fopen(path, "rb");
    if (!f)
        return NULL;
    fseek(f, 0, SEEK_END);
    *n = ftell(f);
    fseek(f, 0, SEEK_SET);
    unsigned char *p = malloc((size_t)*n + 1);
    if (p && fread(p, 1, (size_t)*n, f) != (size_t)*n) {
        free(p);
        p = NULL;
    }
    fclose(f);
    return p;
}

static int32_t le32(const unsigned char *p)
{
    return (int32_t)((uint32_t)p[0] | (uint32_t)p[1] << 8
                     | (uint32_t)p[2] << 16 | (uint32_t)p[3] << 24);
}

static float wf(int32_t w)
{
    float f;
    memcpy(&f, &w, 4);
    return f;
}

/* block at *pos: returns payload pointer and length, advances */
static const unsigned char *dblock(dfile *d, const unsigned char *p, long n,
                                   long *pos, long *len)
{
    if (*pos + 4 > n) {
        d->bad = 1;
        snprintf(d->why, sizeof d->why, "EOF at %ld", *pos);
        return NULL;
    }
    long l = le32(p + *pos);
    if (l < 0 || *pos + 8 + l > n || le32(p + *pos + 4 + l) != l) {
        d->bad = 1;
        snprintf(d->why, sizeof d->why, "bad block at %ld", *pos);
        return NULL;
    }
    const unsigned char *b = p + *pos + 4;
    *len = l;
    *pos += 8 + l;
    return b;
}

static int32_t dmarker(dfile *d, const unsigned char *p, long n, long *pos)
{
    long len;
    const unsigned char *b = dblock(d, p, n, pos, &len);
    if (!b || len != 4) {
        d->bad = 1;
        snprintf(d->why, sizeof d->why, "expected marker at %ld", *pos);
        return 0;
    }
    return le32(b);
}

static int32_t dpeek(const unsigned char *p, long n, long pos)
{
    if (pos + 12 > n || le32(p + pos) != 4 || le32(p + pos + 8) != 4)
        return 0;
    return le32(p + pos + 4);
}

static void dfile_free(dfile *d)
{
    for (int t = 0; t < d->ntab; t++)
        for (int r = 0; r < d->tab[t].nrec; r++)
            free(d->tab[t].rec[r].w);
}

/* record: (marker w > 0, block of w words)+ */
static void drecord(dfile *d, const unsigned char *p, long n, long *pos,
                    drec *out)
{
    out->w = NULL;
    out->n = 0;
    while (!d->bad) {
        int32_t w = dpeek(p, n, *pos);
        if (w <= 0)
            break;
        dmarker(d, p, n, pos);
        long len;
        const unsigned char *b = dblock(d, p, n, pos, &len);
        if (!b || len != 4L * w) {
            d->bad = 1;
            snprintf(d->why, sizeof d->why, "piece size at %ld", *pos);
            return;
        }
        int32_t *nw = realloc(out->w, (size_t)(out->n + w) * 4);
        if (!nw) {
            d->bad = 1;
            return;
        }
        out->w = nw;
        for (long i = 0; i < w; i++)
            out->w[out->n + i] = le32(b + 4 * i);
        out->n += w;
    }
}

static void ddecode(dfile *d, const char *path)
{
    memset(d, 0, sizeof *d);
    long n = 0;
    unsigned char *p = slurp(path, &n);
    if (!p) {
        d->bad = 1;
        snprintf(d->why, sizeof d->why, "cannot read %s", path);
        return;
    }
    long pos = 0;
    if (dmarker(d, p, n, &pos) != 3)
        d->bad = 1;
    long len;
    const unsigned char *b = dblock(d, p, n, &pos, &len);
    for (int i = 0; b && i < 3 && len == 12; i++)
        d->header_date[i] = le32(b + 4 * i);
    dmarker(d, p, n, &pos);
    b = dblock(d, p, n, &pos, &len);
    if (!b || len != 28 || memcmp(b, "NASTRAN FORT TAPE ID CODE - ", 28))
        d->bad = 1;
    dmarker(d, p, n, &pos);
    b = dblock(d, p, n, &pos, &len);
    if (b && len == 8)
        memcpy(d->label, b, 8);
    if (dmarker(d, p, n, &pos) != -1 || dmarker(d, p, n, &pos) != 0)
        d->bad = 1;
    while (!d->bad && pos < n) {
        if (dpeek(p, n, pos) == 0) { /* end of file */
            dmarker(d, p, n, &pos);
            if (pos != n) {
                d->bad = 1;
                snprintf(d->why, sizeof d->why, "bytes after EOF mark");
            }
            break;
        }
        if (d->ntab == 32) {
            d->bad = 1;
            break;
        }
        dtab *t = &d->tab[d->ntab++];
        drec nm;
        drecord(d, p, n, &pos, &nm);
        if (nm.n == 2)
            memcpy(t->name, nm.w, 8);
        free(nm.w);
        for (int i = 7; i >= 0 && (t->name[i] == ' ' || !t->name[i]); i--)
            t->name[i] = 0;
        if (dmarker(d, p, n, &pos) != -1)
            d->bad = 1;
        drec tr;
        drecord(d, p, n, &pos, &tr);
        for (int i = 0; i < 7 && i < tr.n; i++)
            t->trailer[i] = tr.w[i];
        if (tr.n != 7)
            d->bad = 1;
        free(tr.w);
        for (int32_t k = -2; !d->bad; k--) {
            if (dmarker(d, p, n, &pos) != k || dmarker(d, p, n, &pos) != 1
                || dmarker(d, p, n, &pos) != 0) {
                d->bad = 1;
                snprintf(d->why, sizeof d->why, "table %s group %d", t->name,
                         (int)k);
                break;
            }
            if (dpeek(p, n, pos) == 0) {
                dmarker(d, p, n, &pos);
                break;
            }
            if (t->nrec == 256) {
                d->bad = 1;
                break;
            }
            drecord(d, p, n, &pos, &t->rec[t->nrec++]);
        }
    }
    free(p);
}

/* the occ-th table named name */
static dtab *dfind(dfile *d, const char *name, int occ)
{
    for (int t = 0; t < d->ntab; t++)
        if (strcmp(d->tab[t].name, name) == 0 && occ-- == 0)
            return &d->tab[t];
    return NULL;
}

static void htext(const drec *h, int word0, char *out)
{
    memcpy(out, h->w + word0, 128);
    out[128] = 0;
    for (int i = 127; i >= 0 && out[i] == ' '; i--)
        out[i] = 0;
}

/* ---- the result sets written --------------------------------------------- */

#define NGRID 4
static const int32_t grid_id[NGRID] = { 1, 2, 3, 7 };

/* float32-exact values: multiples of 1/64 */
static double rv(int set, int a, int b, int c)
{
    return ((set * 131 + a * 17 + b * 5 + c * 3) % 97 - 40) / 64.0;
}

static void fill_elem(gm_elemres *er, const char *table, const char *etype,
                      int code, int kind, const char *comps, int ncomp,
                      int nel, int nsub, const int32_t *eid, int nmode,
                      int set)
{
    snprintf(er->table, sizeof er->table, "%s", table);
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
            for (int c = 0; c < ncomp; c++) {
                double v = rv(set + 7 * k, er->eid[i] + code, er->sub[i], c);
                if (c == 0 && strcmp(er->comp[0], "GRID") == 0)
                    v = er->sub[i] == 0 && nsub == 5 ? 4 : 100 + er->sub[i];
                er->value[((size_t)k * (size_t)er->nitem + (size_t)i)
                          * (size_t)ncomp + (size_t)c] = v;
            }
}

static void make_results(gm_results *r)
{
    gm_err e;
    gm_err_clear(&e);
    memset(r, 0, sizeof *r);
    r->ngrid = NGRID;
    r->grid = calloc(NGRID, sizeof(gm_grid));
    for (int i = 0; i < NGRID; i++) {
        r->grid[i].id = grid_id[i];
        r->grid[i].cp = i == 2 ? 5 : 0;
        r->grid[i].cd = i == 1 ? 3 : 0;
        r->grid[i].ps = i == 0 ? 123456 : 0;
        for (int c = 0; c < 3; c++)
            r->grid[i].x[c] = (i + 1) * 0.5 + c * 0.25;
    }
    for (int s = 0; s < 2; s++) {
        gm_resultset *rs = gm_results_add_set(r, &e);
        rs->subcase = 10 + s;
        snprintf(rs->title, sizeof rs->title, "GMSS BOUND EVENT %d", s + 1);
        snprintf(rs->subtitle, sizeof rs->subtitle,
                 "LV RSS / SC RSS / TUNING GLOBAL 1.035");
        snprintf(rs->label, sizeof rs->label, "label of set %d", s + 1);
        for (int q = 0; q < (s == 0 ? 2 : 1); q++) {
            gm_gridres *g = gm_resultset_add_gridres(rs, &e);
            g->quantity = q == 0 ? GM_QTY_DISPLACEMENT : GM_QTY_ACCELERATION;
            g->npoint = 3;
            g->point = calloc(3, sizeof(gm_point));
            g->value = calloc(18, sizeof(double));
            const int32_t ids[3] = { 1, 3, 100 };
            for (int i = 0; i < 3; i++) {
                g->point[i].id = ids[i];
                g->point[i].kind = ids[i] == 100 ? GM_POINT_SCALAR
                                                 : GM_POINT_GRID;
                for (int c = 0; c < 6; c++)
                    g->value[i * 6 + c] =
                        ids[i] == 100 && c > 0 ? 0.0 : rv(s + 3 * q, ids[i], 0, c);
            }
        }
        static const int32_t bars[2] = { 101, 102 }, beam[1] = { 201 },
                             quad[1] = { 301 }, rods[2] = { 401, 402 },
                             elas[1] = { 501 };
        if (s == 0) {
            fill_elem(gm_resultset_add_elemres(rs, &e), "OEF1X", "CBAR", 34,
                      GM_RES_FORCE, "BM1A BM2A BM1B BM2B TS1 TS2 AF TRQ", 8, 2,
                      1, bars, 1, s);
            fill_elem(gm_resultset_add_elemres(rs, &e), "OEF1X", "CBEAM", 2,
                      GM_RES_FORCE, "GRID SD BM1 BM2 TS1 TS2 AF TTRQ WTRQ", 9,
                      1, 11, beam, 1, s);
            fill_elem(gm_resultset_add_elemres(rs, &e), "OES1X1", "CQUAD4",
                      144, GM_RES_STRESS,
                      "GRID FD1 SX1 SY1 TXY1 ANGLE1 MAJOR1 MINOR1 VONMISES1 "
                      "FD2 SX2 SY2 TXY2 ANGLE2 MAJOR2 MINOR2 VONMISES2",
                      17, 1, 5, quad, 1, s);
            fill_elem(gm_resultset_add_elemres(rs, &e), "OES1X1", "CROD", 1,
                      GM_RES_STRESS, "AX AMS TR TMS", 4, 2, 1, rods, 1, s);
        } else {
            fill_elem(gm_resultset_add_elemres(rs, &e), "OEF1X", "CELAS2", 12,
                      GM_RES_FORCE, "F", 1, 1, 1, elas, 1, s);
        }
    }
}

/* expected data words of one element entry */
static int check_elem_record(const drec *d, const gm_elemres *er, int nsub,
                             int lead, int nw)
{
    int bad = 0;
    long nel = er->nitem / nsub;
    if (d->n != nel * nw)
        return -1;
    for (long el = 0; el < nel; el++) {
        const int32_t *w = d->w + el * nw;
        if (w[0] != er->eid[el * nsub] * 10 + 1)
            bad++;
        for (int l = 0; l < lead; l++)
            bad += memcmp(&w[1 + l], "CEN/", 4) != 0;
        for (int s = 0; s < nsub; s++)
            for (int c = 0; c < er->ncomp; c++) {
                int32_t x = w[1 + lead + s * er->ncomp + c];
                double v = er->value[(el * nsub + s) * er->ncomp + c];
                if (c == 0 && strcmp(er->comp[0], "GRID") == 0)
                    bad += x != (int32_t)v;
                else
                    bad += wf(x) != (float)v;
            }
    }
    return bad;
}


/* ---- round trip of result sets through io/op2.c (issue #5) -------------- */

static void test_results_roundtrip(void)
{
    gm_results r;
    rt_make(&r, 1);
    gm_err e;
    gm_err_clear(&e);
    char path[512], why[512];
    path_in(path, sizeof path, "rt.op2");
    int rc = op2_write_results(path, &r, NULL, &e);
    CHECK(rc == GMSS_OK, "round trip: 3 bound cases with NaN (no bound) "
          "components written to OP2 (%s)", e.msg);
    gm_read_opts ro;
    gm_read_opts_default(&ro);
    ro.want_results = 1;
    gm_file f;
    rc = gm_op2_read(path, &ro, &f, &e);
    CHECK(rc == GMSS_OK && f.nset == 0 && f.ngrid == 4,
          "io/op2.c reads the result file (want_results): no mode sets, "
          "4 grids (rc %d: %s)", rc, e.msg);
    rt_stats st;
    int bad = rt_compare(&r, f.results, RT_F32, 0, &st, why, sizeof why);
    CHECK(bad == 0 && st.values > 500 && st.nan > 50,
          "io/op2.c reads back every subcase, title, subtitle, label, point, "
          "element id, sub-row, component name and value as the float32 of "
          "the input, NaN where no bound (%ld values, %ld NaN, %ld ids): %s",
          st.values, st.nan, st.ids, why);
    int nstat = 0;
    for (int i = 0; i < f.ntable; i++)
        nstat += strcmp(f.table[i].what, "static results") == 0;
    CHECK(nstat >= 6, "the inventory names OUGV1 x3, OEF1X, OES1X1, OSTR1X "
          "as static results (%d)", nstat);
    gm_file_free(&f);

    /* one subcase selected */
    ro.subcase = 22;
    rc = gm_op2_read(path, &ro, &f, &e);
    CHECK(rc == GMSS_OK && f.results && f.results->nset == 1
              && f.results->set[0].subcase == 22
              && f.results->set[0].ngridres == 3,
          "subcase 22 alone: one set with its 3 grid quantities (rc %d)", rc);
    gm_file_free(&f);
    ro.subcase = 0;

    /* 64-bit big-endian: doubles back exactly */
    gm_op2_write_opts o;
    op2_write_opts_default(&o);
    o.word_bytes = 8;
    o.big_endian = 1;
    path_in(path, sizeof path, "rt64.op2");
    rc = op2_write_results(path, &r, &o, &e);
    if (!rc)
        rc = gm_op2_read(path, &ro, &f, &e);
    bad = rc ? 1 : rt_compare(&r, f.results, RT_F64, 0, &st, why, sizeof why);
    CHECK(rc == GMSS_OK && bad == 0, "64-bit big-endian OP2: every value back "
          "exactly (%ld values): %s %s", st.values, e.msg, why);
    gm_file_free(&f);

    /* mode-set reading unchanged: without want_results it holds no modes */
    path_in(path, sizeof path, "rt.op2");
    rc = gm_op2_read(path, NULL, &f, &e);
    CHECK(rc == GMSS_E_NOTFOUND && !f.results,
          "default read of the result file: GMSS_E_NOTFOUND, no results "
          "(rc %d)", rc);
    gm_file_free(&f);

    /* NaN outside the no-bound components stays an error */
    char pbad[512];
    path_in(pbad, sizeof pbad, "rt_bad.op2");
    gm_elemres *bar = &r.set[0].elemres[0]; /* CBAR forces: linear */
    bar->value[6] = NAN;
    rc = op2_write_results(pbad, &r, NULL, &e);
    CHECK(rc == GMSS_E_ARG && strstr(e.msg, "NaN") && strstr(e.msg, "AF")
              && access(pbad, F_OK) != 0,
          "NaN in CBAR AF (a bounded component) refused, no file (%s)", e.msg);
    bar->value[6] = 1.0;
    gm_elemres *rod = &r.set[0].elemres[1]; /* CROD stress, AMS: no bound */
    rod->value[1] = INFINITY;
    rc = op2_write_results(pbad, &r, NULL, &e);
    CHECK(rc == GMSS_E_ARG && strstr(e.msg, "infinite")
              && access(pbad, F_OK) != 0,
          "infinite margin (no-bound component) refused too (%s)", e.msg);
    rod->value[1] = NAN;
    gm_results_free(&r);

    /* for the by-hand pyNastran check (tests/peer_check_rt_op2.py): the
       same cases without CBEAM / CQUAD4-144 (pyNastran refuses a subcase
       holding CQUAD4 centre (33) and corner (144) stresses together) */
    rt_make(&r, 0);
    gm_err_clear(&e);
    path_in(path, sizeof path, "rt_pn.op2");
    rc = op2_write_results(path, &r, NULL, &e);
    CHECK(rc == GMSS_OK, "rt_pn.op2 written for the pyNastran check (%s)",
          e.msg);
    gm_results_free(&r);
}

/* Expectations for tests/peer_check_op2.py, from the inputs. */
static void write_expect_results(const gm_results *r, const char *path)
{
    FILE *f = fopen(path, "w");
    if (!f)
        return;
    for (int i = 0; i < r->ngrid; i++)
        fprintf(f, "grid %d %.9g %.9g %.9g %d %d\n", r->grid[i].id,
                r->grid[i].x[0], r->grid[i].x[1], r->grid[i].x[2],
                r->grid[i].cp, r->grid[i].cd);
    for (int s = 0; s < r->nset; s++) {
        const gm_resultset *rs = &r->set[s];
        fprintf(f, "title %d %s\n", rs->subcase, rs->title);
        for (int g = 0; g < rs->ngridres; g++) {
            const gm_gridres *gr = &rs->gridres[g];
            for (int i = 0; i < gr->npoint; i++) {
                fprintf(f, "%s %d %d", gr->quantity == GM_QTY_DISPLACEMENT
                                           ? "displacements" : "accelerations",
                        rs->subcase, gr->point[i].id);
                for (int c = 0; c < 6; c++)
                    fprintf(f, " %.9g", gr->value[i * 6 + c]);
                fprintf(f, "\n");
            }
        }
        for (int j = 0; j < rs->nelemres; j++) {
            const gm_elemres *er = &rs->elemres[j];
            const char *nm = er->etype_code == 34 ? "cbar_force"
                             : er->etype_code == 2 ? "cbeam_force"
                             : er->etype_code == 144 ? "cquad4_stress"
                             : er->etype_code == 1 ? "crod_stress"
                             : "celas2_force";
            for (int i = 0; i < er->nitem; i++) {
                /* pyNastran rows: CBEAM drops GRID (element_node), CQUAD4
                 * corner stresses are two rows (fibres) per node */
                const double *v = er->value + (size_t)i * (size_t)er->ncomp;
                if (er->etype_code == 144) {
                    for (int fib = 0; fib < 2; fib++) {
                        fprintf(f, "%s %d %d %d", nm, rs->subcase, er->eid[i],
                                (int)v[0]);
                        for (int c = 0; c < 8; c++)
                            fprintf(f, " %.9g", v[1 + 8 * fib + c]);
                        fprintf(f, "\n");
                    }
                    continue;
                }
                fprintf(f, "%s %d %d", nm, rs->subcase, er->eid[i]);
                if (er->etype_code == 2)
                    fprintf(f, " %d", (int)v[0]);
                for (int c = er->etype_code == 2 ? 1 : 0; c < er->ncomp; c++)
                    fprintf(f, " %.9g", v[c]);
                fprintf(f, "\n");
            }
        }
    }
    fclose(f);
}

static void test_results(void)
{
    gm_results r;
    make_results(&r);
    char path[512], expect[512];
    path_in(path, sizeof path, "bounds.op2");
    path_in(expect, sizeof expect, "bounds.expect");
    gm_err e;
    gm_err_clear(&e);
    int rc = op2_write_results(path, &r, NULL, &e);
    CHECK(rc == GMSS_OK, "op2_write_results ok (%s)", e.msg);
    write_expect_results(&r, expect);

    dfile d;
    ddecode(&d, path);
    CHECK(!d.bad, "independent decoder walks the file (%s)", d.why);
    CHECK(memcmp(d.label, "XXXXXXXX", 8) == 0, "MSC label XXXXXXXX");
    CHECK(d.ntab == 5, "5 tables: GEOM1, OUGV1 x2, OEF1X, OES1X1 (got %d)",
          d.ntab);
    dtab *g1 = dfind(&d, "GEOM1", 0);
    CHECK(g1 && g1->nrec == 2 && g1->rec[1].n == 3 + 8 * NGRID
              && g1->rec[1].w[0] == 4501 && g1->rec[1].w[1] == 45
              && g1->rec[1].w[2] == 1,
          "GEOM1: GRID record key 4501 45 1, 8 words per grid");
    if (g1 && g1->nrec == 2 && g1->rec[1].n == 3 + 8 * NGRID) {
        int bad = 0;
        for (int i = 0; i < NGRID; i++) {
            const int32_t *w = g1->rec[1].w + 3 + 8 * i;
            bad += w[0] != r.grid[i].id || w[1] != r.grid[i].cp
                   || w[5] != r.grid[i].cd || w[6] != r.grid[i].ps
                   || w[7] != 0;
            for (int c = 0; c < 3; c++)
                bad += wf(w[2 + c]) != (float)r.grid[i].x[c];
        }
        CHECK(bad == 0, "GEOM1 GRID words = grids put in (%d bad)", bad);
    }
    /* displacement: OUGV1 #0, two subcases; acceleration OUGV1 #1 */
    for (int q = 0; q < 2; q++) {
        dtab *t = dfind(&d, "OUGV1", q);
        int npair = q == 0 ? 2 : 1;
        CHECK(t && t->nrec == 1 + 2 * npair, "OUGV1 #%d: %d header/data "
              "pairs", q, npair);
        if (!t || t->nrec != 1 + 2 * npair)
            continue;
        CHECK(t->rec[0].n == 7 && memcmp(t->rec[0].w, "OUGV1   ", 8) == 0
                  && t->rec[0].w[6] == 1,
              "OUGV1 -2 record: name, date, 0, 1");
        for (int p = 0; p < npair; p++) {
            const drec *h = &t->rec[1 + 2 * p], *v = &t->rec[2 + 2 * p];
            const gm_resultset *rs = &r.set[p];
            const gm_gridres *gr = &rs->gridres[q];
            char title[129], sub[129], lab[129];
            htext(h, 50, title);
            htext(h, 82, sub);
            htext(h, 114, lab);
            CHECK(h->n == 146 && h->w[0] == 11 && h->w[1] == (q ? 11 : 1)
                      && h->w[2] == 0 && h->w[3] == rs->subcase
                      && h->w[8] == 1 && h->w[9] == 8,
                  "OUGV1 #%d subcase %d header: approach 11, table code %d, "
                  "format 1, num_wide 8", q, rs->subcase, q ? 11 : 1);
            CHECK(strcmp(title, rs->title) == 0 && strcmp(sub, rs->subtitle) == 0
                      && strcmp(lab, rs->label) == 0,
                  "OUGV1 #%d subcase %d title/subtitle/label '%s' '%s' '%s'",
                  q, rs->subcase, title, sub, lab);
            int bad = v->n != 8 * gr->npoint;
            for (int i = 0; !bad && i < gr->npoint; i++) {
                const int32_t *w = v->w + 8 * i;
                bad += w[0] != gr->point[i].id * 10 + 1;
                bad += w[1] != gr->point[i].kind;
                for (int c = 0; c < 6; c++)
                    bad += wf(w[2 + c]) != (float)gr->value[i * 6 + c];
            }
            CHECK(bad == 0, "OUGV1 #%d subcase %d: ids, kinds and the 6 "
                  "components of every point", q, rs->subcase);
        }
    }
    /* OEF1X: CBAR, CBEAM (subcase 10), CELAS2 (11); OES1X1: CQUAD4 144,
     * CROD */
    struct {
        const char *table;
        int set, j, etype, nw, nsub, lead, scode;
    } el[] = {
        { "OEF1X", 0, 0, 34, 9, 1, 0, 0 },
        { "OEF1X", 0, 1, 2, 100, 11, 0, 0 },
        { "OEF1X", 1, 0, 12, 2, 1, 0, 0 },
        { "OES1X1", 0, 2, 144, 87, 5, 1, 1 },
        { "OES1X1", 0, 3, 1, 5, 1, 0, 1 },
    };
    int pair[2] = { 0, 0 };
    for (size_t i = 0; i < sizeof el / sizeof el[0]; i++) {
        int ti = strcmp(el[i].table, "OEF1X") == 0 ? 0 : 1;
        dtab *t = dfind(&d, el[i].table, 0);
        int p = pair[ti]++;
        if (!t || t->nrec < 3 + 2 * p) {
            CHECK(0, "%s pair %d present", el[i].table, p);
            continue;
        }
        const drec *h = &t->rec[1 + 2 * p], *v = &t->rec[2 + 2 * p];
        const gm_resultset *rs = &r.set[el[i].set];
        CHECK(h->w[0] == 11 && h->w[1] == (ti ? 5 : 4)
                  && h->w[2] == el[i].etype && h->w[3] == rs->subcase
                  && h->w[8] == 1 && h->w[9] == el[i].nw
                  && h->w[10] == el[i].scode,
              "%s element type %d header: approach 11, table code %d, "
              "subcase %d, num_wide %d, s_code %d", el[i].table, el[i].etype,
              ti ? 5 : 4, rs->subcase, el[i].nw, el[i].scode);
        int bad = check_elem_record(v, &rs->elemres[el[i].j], el[i].nsub,
                                    el[i].lead, el[i].nw);
        CHECK(bad == 0, "%s element type %d: every word of the data record "
              "(%d bad)", el[i].table, el[i].etype, bad);
    }
    dfile_free(&d);

    /* the project's reader: walks it, reads the grids, lists the tables,
     * and says it holds no modes */
    gm_file f;
    gm_err_clear(&e);
    rc = gm_op2_read(path, NULL, &f, &e);
    CHECK(rc == GMSS_E_NOTFOUND, "io/op2.c reads the bounds file to the end: "
          "no modes (rc %d: %s)", rc, e.msg);
    int gbad = f.ngrid != NGRID;
    for (int i = 0; !gbad && i < NGRID; i++)
        gbad += f.grid[i].id != r.grid[i].id || f.grid[i].cd != r.grid[i].cd
                || f.grid[i].cp != r.grid[i].cp || f.grid[i].ps != r.grid[i].ps
                || f.grid[i].x[1] != (float)r.grid[i].x[1];
    CHECK(gbad == 0, "io/op2.c: GEOM1 grids as written (%d)", f.ngrid);
    int nsk = 0;
    for (int i = 0; i < f.nnotice; i++)
        nsk += strstr(f.notice[i], "analysis code 1") != NULL;
    CHECK(nsk >= 3, "io/op2.c notices the static (analysis code 1) OUGV1, "
          "OEF1X, OES1X1 tables (%d)", nsk);
    gm_file_free(&f);

    /* 64-bit big-endian variant is read by io/op2.c too (grids) */
    gm_op2_write_opts o;
    op2_write_opts_default(&o);
    o.word_bytes = 8;
    o.big_endian = 1;
    char p8[512];
    path_in(p8, sizeof p8, "bounds64.op2");
    rc = op2_write_results(p8, &r, &o, &e);
    CHECK(rc == GMSS_OK, "64-bit big-endian results written (%s)", e.msg);
    rc = gm_op2_read(p8, NULL, &f, &e);
    CHECK(rc == GMSS_E_NOTFOUND && f.ngrid == NGRID && f.big_endian == 1
              && f.word_bytes == 8 && f.grid[3].x[2] == r.grid[3].x[2],
          "io/op2.c walks the 64-bit big-endian file, grids exact");
    gm_file_free(&f);

    /* refusals: NaN, float overflow, unknown element type; no output */
    char pbad[512];
    path_in(pbad, sizeof pbad, "bad.op2");
    r.set[0].gridres[0].value[4] = NAN;
    rc = op2_write_results(pbad, &r, NULL, &e);
    CHECK(rc == GMSS_E_ARG && strstr(e.msg, "NaN") && access(pbad, F_OK) != 0,
          "NaN displacement refused, no file (%s)", e.msg);
    r.set[0].gridres[0].value[4] = 1e39;
    rc = op2_write_results(pbad, &r, NULL, &e);
    CHECK(rc == GMSS_E_ARG && strstr(e.msg, "float32")
              && access(pbad, F_OK) != 0,
          "1e39 beyond float32 refused in a 32-bit OP2 (%s)", e.msg);
    r.set[0].gridres[0].value[4] = 0.5;
    r.set[0].elemres[0].etype_code = 39;
    rc = op2_write_results(pbad, &r, NULL, &e);
    CHECK(rc == GMSS_E_UNSUPPORTED && access(pbad, F_OK) != 0,
          "element type 39 without a layout: unsupported (%s)", e.msg);
    r.set[0].elemres[0].etype_code = 34;
    gm_results_free(&r);
}

/* ---- mode sets ----------------------------------------------------------- */

static void make_modeset(gm_modeset *m, int subcase, int nmode)
{
    memset(m, 0, sizeof *m);
    m->subcase = subcase;
    snprintf(m->title, sizeof m->title, "MODES SUBCASE %d", subcase);
    m->nmode = nmode;
    m->mode = calloc((size_t)nmode, sizeof(gm_mode));
    for (int k = 0; k < nmode; k++) {
        gm_mode *md = &m->mode[k];
        md->id = k + 1;
        md->order = k + 1;
        md->cycles = 4.0 * (k + 1) + subcase;
        md->radians = 2 * M_PI * md->cycles;
        md->eigenvalue = md->radians * md->radians;
        md->genmass = 1.0 + 0.25 * k;
        md->genstiff = md->eigenvalue * md->genmass;
    }
    /* 40 points (320 words per eigenvector record: split into pieces when
     * piece_words is small), the last a scalar point */
    enum { NP = 40 };
    int32_t ids[NP];
    for (int i = 0; i < NP; i++)
        ids[i] = i < 4 ? grid_id[i] : i < NP - 1 ? 10 + i : 100;
    m->npoint = NP;
    m->point = calloc(NP, sizeof(gm_point));
    m->shape = calloc((size_t)nmode * NP * 6, sizeof(double));
    for (int i = 0; i < NP; i++) {
        m->point[i].id = ids[i];
        m->point[i].kind = ids[i] == 100 ? GM_POINT_SCALAR : GM_POINT_GRID;
        m->point[i].cd = ids[i] == 100 ? -1 : 0;
    }
    for (int k = 0; k < nmode; k++)
        for (int i = 0; i < NP; i++)
            for (int c = 0; c < 6; c++)
                m->shape[(k * NP + i) * 6 + c] =
                    ids[i] == 100 && c > 0 ? 0.0
                    : sin(0.3 * (k + 1) + 0.7 * i + 0.11 * c) / 3.0;
    static const int32_t bars[2] = { 101, 102 }, beam[1] = { 201 },
                         quad[1] = { 301 }, rods[2] = { 401, 402 };
    fill_elem(gm_modeset_add_elemres(m, NULL), "OEF1X", "CBAR", 34,
              GM_RES_FORCE, "BM1A BM2A BM1B BM2B TS1 TS2 AF TRQ", 8, 2, 1,
              bars, nmode, subcase);
    fill_elem(gm_modeset_add_elemres(m, NULL), "OEF1X", "CBEAM", 2,
              GM_RES_FORCE, "GRID SD BM1 BM2 TS1 TS2 AF TTRQ WTRQ", 9, 1, 11,
              beam, nmode, subcase);
    fill_elem(gm_modeset_add_elemres(m, NULL), "OES1X1", "CQUAD4", 144,
              GM_RES_STRESS,
              "GRID FD1 SX1 SY1 TXY1 ANGLE1 MAJOR1 MINOR1 VONMISES1 "
              "FD2 SX2 SY2 TXY2 ANGLE2 MAJOR2 MINOR2 VONMISES2", 17, 1, 5,
              quad, nmode, subcase);
    fill_elem(gm_modeset_add_elemres(m, NULL), "OES1X1", "CROD", 1,
              GM_RES_STRESS, "AX AMS TR TMS", 4, 2, 1, rods, nmode, subcase);
}

/* a's values against b's at relative tolerance tol (float: 2^-23) */
static int cmp_elem(const gm_elemres *a, const gm_elemres *b, double tol)
{
    if (a->etype_code != b->etype_code || a->kind != b->kind
        || a->nitem != b->nitem || a->ncomp != b->ncomp
        || a->nmode != b->nmode)
        return -1;
    int bad = 0;
    for (int64_t i = 0; i < a->nitem; i++)
        bad += a->eid[i] != b->eid[i] || a->sub[i] != b->sub[i];
    for (int c = 0; c < a->ncomp; c++)
        bad += strcmp(a->comp[c], b->comp[c]) != 0;
    size_t n = (size_t)a->nmode * (size_t)a->nitem * (size_t)a->ncomp;
    for (size_t i = 0; i < n; i++)
        bad += fabs(a->value[i] - b->value[i])
               > tol * (fabs(b->value[i]) > 1e-30 ? fabs(b->value[i]) : 1e-30);
    return bad;
}

static void write_expect_modes(const gm_modeset *m, int n, const char *path)
{
    FILE *f = fopen(path, "w");
    if (!f)
        return;
    for (int s = 0; s < n; s++)
        for (int k = 0; k < m[s].nmode; k++) {
            fprintf(f, "eigval %d %d %.9g %.9g %.9g\n", m[s].subcase,
                    m[s].mode[k].id, m[s].mode[k].eigenvalue,
                    m[s].mode[k].cycles, m[s].mode[k].genmass);
            for (int i = 0; i < m[s].npoint; i++) {
                fprintf(f, "eigenvectors %d %d %d", m[s].subcase,
                        m[s].mode[k].id, m[s].point[i].id);
                for (int c = 0; c < 6; c++)
                    fprintf(f, " %.9g",
                            m[s].shape[((size_t)k * m[s].npoint + i) * 6 + c]);
                fprintf(f, "\n");
            }
            const gm_elemres *er = &m[s].elemres[0]; /* CBAR forces */
            for (int i = 0; i < er->nitem; i++) {
                fprintf(f, "modal_cbar_force %d %d %d", m[s].subcase,
                        m[s].mode[k].id, er->eid[i]);
                for (int c = 0; c < 8; c++)
                    fprintf(f, " %.9g",
                            er->value[((size_t)k * er->nitem + i) * 8 + c]);
                fprintf(f, "\n");
            }
        }
    fclose(f);
}

static void test_modesets(void)
{
    gm_modeset m[2];
    make_modeset(&m[0], 1, 3);
    make_modeset(&m[1], 2, 2);
    gm_grid grid[4];
    memset(grid, 0, sizeof grid);
    for (int i = 0; i < 4; i++) {
        grid[i].id = grid_id[i];
        grid[i].cd = i == 2 ? 4 : 0;
        grid[i].x[0] = i;
    }
    struct {
        int wb, big, piece;
        double tol;
        const char *name;
    } var[] = {
        { 4, 0, 0, 6e-8, "modes.op2" },
        { 4, 1, 150, 6e-8, "modes_be_pieces.op2" },
        { 8, 0, 0, 0.0, "modes64.op2" },
        { 8, 1, 200, 0.0, "modes64_be.op2" },
    };
    /* an OGPWG table: every one of the 78 words distinct */
    gm_gpwg gw;
    memset(&gw, 0, sizeof gw);
    gw.present = 1;
    gw.ref_point = grid_id[1];
    {
        double *w78[6] = {gw.mo, gw.s, NULL, gw.is, gw.iq, gw.q};
        int nw[6] = {36, 9, 12, 9, 3, 9}, k = 0;
        for (int b = 0; b < 6; b++)
            for (int j = 0; j < nw[b]; j++, k++) {
                double v = (1 + 0.37 * k) * (k % 2 ? -1 : 1) * 1e3;
                if (b == 2) {
                    if (j % 4 == 0)
                        gw.mass[j / 4] = v;
                    else
                        gw.cg[3 * (j / 4) + j % 4 - 1] = v;
                } else {
                    w78[b][j] = v;
                }
            }
    }
    for (size_t v = 0; v < sizeof var / sizeof var[0]; v++) {
        char path[512];
        path_in(path, sizeof path, var[v].name);
        gm_op2_write_opts o;
        op2_write_opts_default(&o);
        o.word_bytes = var[v].wb;
        o.big_endian = var[v].big;
        o.piece_words = var[v].piece;
        o.gpwg = &gw;
        gm_err e;
        gm_err_clear(&e);
        int rc = op2_write_modesets(path, m, 2, grid, 4, &o, &e);
        CHECK(rc == GMSS_OK, "%s written (%s)", var[v].name, e.msg);
        if (v == 0) {
            char ex[512];
            path_in(ex, sizeof ex, "modes.expect");
            write_expect_modes(m, 2, ex);
            FILE *fx = fopen(ex, "a");
            if (fx) { /* for the pyNastran check */
                fprintf(fx, "gpwg %d", (int)gw.ref_point);
                for (int k = 0; k < 36; k++)
                    fprintf(fx, " %.9g", gw.mo[k]);
                fprintf(fx, "\n");
                fclose(fx);
            }
        }
        gm_file f;
        rc = gm_op2_read(path, NULL, &f, &e);
        CHECK(rc == GMSS_OK && f.nset == 2, "%s: io/op2.c reads 2 sets (%s)",
              var[v].name, e.msg);
        {
            const gm_gpwg *g = &f.gpwg;
            double a[78], b[78];
            int k = 0;
            for (int pass = 0; pass < 2; pass++) {
                const gm_gpwg *x = pass ? &gw : g;
                double *y = pass ? b : a;
                k = 0;
                for (int j = 0; j < 36; j++) y[k++] = x->mo[j];
                for (int j = 0; j < 9; j++) y[k++] = x->s[j];
                for (int j = 0; j < 3; j++) y[k++] = x->mass[j];
                for (int j = 0; j < 9; j++) y[k++] = x->cg[j];
                for (int j = 0; j < 9; j++) y[k++] = x->is[j];
                for (int j = 0; j < 3; j++) y[k++] = x->iq[j];
                for (int j = 0; j < 9; j++) y[k++] = x->q[j];
            }
            double worst = 0;
            for (int j = 0; j < 78; j++)
                worst = fmax(worst, fabs(a[j] - b[j]) / fabs(b[j]));
            CHECK(rc == GMSS_OK && g->present &&
                      g->ref_point == gw.ref_point &&
                      worst <= (var[v].tol > 0 ? 6e-8 : 0),
                  "%s: OGPWG read back by io/op2.c: reference point %d, "
                  "all 78 words (largest relative difference %.1e)",
                  var[v].name, (int)g->ref_point, worst);
        }
        for (int s = 0; rc == GMSS_OK && s < 2 && s < f.nset; s++) {
            const gm_modeset *a = gm_file_find_set(&f, m[s].subcase);
            char why[256] = "";
            int same = a && gm_modeset_compare(a, &m[s], var[v].tol > 0 ? 1e-6
                                                                  : 1e-15,
                                               why, sizeof why) == 0;
            CHECK(same, "%s subcase %d: modes, points, shapes as written %s",
                  var[v].name, m[s].subcase, why);
            if (!a)
                continue;
            int mb = a->nmode != m[s].nmode;
            for (int k = 0; !mb && k < a->nmode; k++) {
                const gm_mode *x = &a->mode[k], *y = &m[s].mode[k];
                double t = var[v].tol;
                mb += x->id != y->id || x->order != y->order;
                mb += fabs(x->eigenvalue - y->eigenvalue) > t * y->eigenvalue;
                mb += fabs(x->cycles - y->cycles) > t * y->cycles;
                mb += fabs(x->genmass - y->genmass) > t * y->genmass;
                mb += fabs(x->genstiff - y->genstiff) > t * y->genstiff;
            }
            CHECK(mb == 0, "%s subcase %d: LAMA id, order, eigenvalue, "
                  "cycles, generalized mass and stiffness", var[v].name,
                  m[s].subcase);
            int eb = a->nelemres != 4;
            for (int j = 0; !eb && j < 4; j++) {
                int bad = cmp_elem(&a->elemres[j], &m[s].elemres[j],
                                   var[v].tol);
                CHECK(bad == 0, "%s subcase %d %s %s: every value per mode "
                      "(%d bad)", var[v].name, m[s].subcase,
                      m[s].elemres[j].table, m[s].elemres[j].etype, bad);
            }
            CHECK(eb == 0, "%s subcase %d: 4 element results read (%d)",
                  var[v].name, m[s].subcase, a->nelemres);
            CHECK(a->point[2].cd == 4, "%s: output system from GEOM1",
                  var[v].name);
        }
        gm_file_free(&f);
    }
    gm_modeset_free(&m[0]);
    gm_modeset_free(&m[1]);
}

/* HDF5 fixture -> h5msc reader -> OP2 -> op2 reader: same modes and the
 * element results of the types OP2 has a layout for */
static void test_convert_h5(void)
{
    char h5[512], op[512], why[256] = "";
    path_in(h5, sizeof h5, "fx.h5");
    path_in(op, sizeof op, "fx_from_h5.op2");
    if (fx_h5msc_write(h5, FX_H5_PLAIN, why, sizeof why)) {
        CHECK(0, "HDF5 fixture written (%s)", why);
        return;
    }
    gm_file in, out;
    gm_err e;
    gm_err_clear(&e);
    int rc = gm_h5msc_read(h5, NULL, &in, &e);
    CHECK(rc == GMSS_OK && in.nset == 2, "HDF5 fixture read (%s)", e.msg);
    if (rc)
        return;
    /* QUAD4_CN is skipped by the reader; every read type has a layout */
    rc = op2_write_modesets(op, in.set, in.nset, in.grid, in.ngrid, NULL, &e);
    CHECK(rc == GMSS_OK, "HDF5 mode sets converted to OP2 (%s)", e.msg);
    rc = gm_op2_read(op, NULL, &out, &e);
    CHECK(rc == GMSS_OK && out.nset == in.nset, "converted OP2 read (%s)",
          e.msg);
    for (int s = 0; rc == GMSS_OK && s < in.nset; s++) {
        const gm_modeset *a = &in.set[s];
        const gm_modeset *b = gm_file_find_set(&out, a->subcase);
        CHECK(b && gm_modeset_compare(b, a, 1e-7, why, sizeof why) == 0,
              "subcase %d: HDF5 modes and shapes = OP2 modes and shapes %s",
              a->subcase, why);
        if (!b)
            continue;
        int mb = 0;
        for (int k = 0; k < a->nmode && k < b->nmode; k++)
            mb += fabs(b->mode[k].genmass - a->mode[k].genmass)
                      > 1e-7 * a->mode[k].genmass
                  || fabs(b->mode[k].cycles - a->mode[k].cycles)
                         > 1e-6 * a->mode[k].cycles;
        CHECK(mb == 0, "subcase %d: generalized masses and cycles",
              a->subcase);
        /* element results: same values, component for component, mapped
         * from MSC's field names to the OP2 names */
        int checked = 0, bad = 0;
        for (int j = 0; j < a->nelemres; j++) {
            const gm_elemres *x = &a->elemres[j];
            const gm_elemres *y = NULL;
            for (int t = 0; t < b->nelemres; t++)
                if (b->elemres[t].etype_code == x->etype_code
                    && b->elemres[t].kind == x->kind)
                    y = &b->elemres[t];
            gm_elem_map mx, my;
            if (!y || gm_elem_map_make(x, &mx, &e)
                || gm_elem_map_make(y, &my, &e)) {
                bad++;
                continue;
            }
            checked++;
            for (int k = 0; k < x->nmode; k++)
                for (int64_t el = 0; el < mx.nel; el++)
                    for (int sr = 0; sr < mx.L->nsub; sr++)
                        for (int c = 0; c < mx.L->ncomp; c++) {
                            double u = gm_elem_map_value(&mx, x, k, el, sr, c);
                            double w = gm_elem_map_value(&my, y, k, el, sr, c);
                            bad += !(fabs(u - w) <= 1e-6 * fabs(u));
                        }
        }
        CHECK(checked >= 5 && bad == 0, "subcase %d: %d element result types "
              "HDF5 -> OP2, every value (%d bad)", a->subcase, checked, bad);
    }
    gm_file_free(&in);
    gm_file_free(&out);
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

/* plate stresses in MSC HDF5 form lack 8 of the 16 OP2 words: refused,
 * or left out with a notice when asked */
static void test_h5_plate_stress(void)
{
    gm_modeset m;
    make_modeset(&m, 1, 2);
    static const int32_t tri[1] = { 77 };
    fill_elem(gm_modeset_add_elemres(&m, NULL), "STRESS/TRIA3", "CTRIA3", 74,
              GM_RES_STRESS, "FD1 X1 Y1 TXY1 FD2 X2 Y2 TXY2", 8, 1, 1, tri, 2,
              1);
    char path[512];
    path_in(path, sizeof path, "plate.op2");
    gm_err e;
    gm_err_clear(&e);
    int rc = op2_write_modesets(path, &m, 1, NULL, 0, NULL, &e);
    CHECK(rc == GMSS_E_UNSUPPORTED && strstr(e.msg, "ANGLE1")
              && access(path, F_OK) != 0,
          "HDF5-form plate stresses to OP2: unsupported, no file (%s)", e.msg);
    gm_op2_write_opts o;
    op2_write_opts_default(&o);
    logcap cap = { 0, "" };
    o.skip_unsupported = 1;
    o.log.fn = log_cb;
    o.log.user = &cap;
    rc = op2_write_modesets(path, &m, 1, NULL, 0, &o, &e);
    gm_file f;
    int rr = gm_op2_read(path, NULL, &f, &e);
    CHECK(rc == GMSS_OK && rr == GMSS_OK && f.nset == 1
              && f.set[0].nelemres == 4 && cap.n == 1
              && strstr(cap.last, "skipped CTRIA3"),
          "skip_unsupported: written without them, one notice (%s)",
          cap.last);
    if (rr == GMSS_OK)
        gm_file_free(&f);
    gm_modeset_free(&m);
}

/* punch fixture -> punch reader -> OP2 -> op2 reader */
static void test_convert_punch(void)
{
    static const int mode_id[2] = { 1, 2 };
    static const double eig[2] = { 1.5e3, 6.25e4 };
    static const int pid[3] = { 5, 2, 9 };
    static const char ptype[3] = { 'G', 'G', 'S' };
    double shape[2 * 3 * 6];
    for (int i = 0; i < 36; i++)
        shape[i] = (i % 7 - 3) * 0.125;
    for (int k = 0; k < 2; k++)
        for (int c = 1; c < 6; c++)
            shape[(k * 3 + 2) * 6 + c] = 0;
    static const int eid[2] = { 11, 12 };
    double force[2 * 2 * 8];
    for (int i = 0; i < 32; i++)
        force[i] = (i % 9 - 4) * 2.5;
    fx_punch_set ps = { 3, "PUNCH MODES", 2, mode_id, eig, 3, pid, ptype,
                        shape, 34, "BAR", 2, eid, 8, force };
    char pch[512], op[512];
    path_in(pch, sizeof pch, "fx.pch");
    path_in(op, sizeof op, "fx_from_pch.op2");
    if (fx_punch_write(pch, &ps, 1, NULL, 0)) {
        CHECK(0, "punch fixture written");
        return;
    }
    gm_file in, out;
    gm_err e;
    gm_err_clear(&e);
    int rc = gm_punch_read(pch, NULL, &in, &e);
    CHECK(rc == GMSS_OK && in.nset == 1, "punch fixture read (%s)", e.msg);
    if (rc)
        return;
    rc = op2_write_modesets(op, in.set, in.nset, NULL, 0, NULL, &e);
    CHECK(rc == GMSS_OK, "punch mode set converted to OP2 (%s)", e.msg);
    rc = gm_op2_read(op, NULL, &out, &e);
    char why[256] = "";
    CHECK(rc == GMSS_OK && out.nset == 1
              && gm_modeset_compare(&out.set[0], &in.set[0], 1e-7, why,
                                    sizeof why) == 0,
          "punch -> OP2: modes and shapes (%s %s)", e.msg, why);
    int bad = rc ? 1 : out.set[0].nelemres != 1;
    if (!bad) {
        const gm_elemres *y = &out.set[0].elemres[0];
        bad = y->nitem != 2 || y->ncomp != 8;
        for (int k = 0; !bad && k < 2; k++)
            for (int i = 0; i < 2; i++)
                for (int c = 0; c < 8; c++)
                    bad += y->value[(k * 2 + i) * 8 + c]
                           != force[(k * 2 + i) * 8 + c];
    }
    CHECK(bad == 0, "punch -> OP2: CBAR forces per mode exact");
    /* the punch has no generalized masses: unknown (NaN) in, unknown out
     * (the writer used to put 0.0 in LAMA, read back as a zero mass) */
    int unknown = rc == GMSS_OK;
    for (int k = 0; unknown && k < out.set[0].nmode; k++)
        unknown = isnan(in.set[0].mode[k].genmass)
                  && isnan(out.set[0].mode[k].genmass)
                  && isnan(out.set[0].mode[k].genstiff);
    CHECK(unknown, "punch -> OP2: unknown generalized mass stays unknown "
          "(mode 1: %g)", rc ? 0.0 : out.set[0].mode[0].genmass);
    /* and through the MSC HDF5 writer */
    char h5[512];
    path_in(h5, sizeof h5, "fx_from_pch.h5");
    gm_file hf;
    int rh = h5msc_write_modesets(h5, in.set, in.nset, NULL, 0, NULL, &e);
    if (rh == GMSS_OK)
        rh = gm_h5msc_read(h5, NULL, &hf, &e);
    else
        gm_file_init(&hf);
    unknown = rh == GMSS_OK && hf.nset == 1;
    for (int k = 0; unknown && k < hf.set[0].nmode; k++)
        unknown = isnan(hf.set[0].mode[k].genmass)
                  && isnan(hf.set[0].mode[k].genstiff);
    CHECK(unknown, "punch -> HDF5: unknown generalized mass stays unknown "
          "(%s)", rh ? e.msg : "read");
    gm_file_free(&hf);
    unlink(h5);
    gm_file_free(&in);
    gm_file_free(&out);
}

/* ---- atomic output ----------------------------------------------------- */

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
    path_in(path, sizeof path, "exists.op2");
    FILE *f = fopen(path, "w");
    fputs("precious", f);
    fclose(f);
    gm_err e;
    gm_err_clear(&e);
    int rc = op2_write_modesets(path, &m, 1, NULL, 0, NULL, &e);
    long n = 0;
    unsigned char *p = slurp(path, &n);
    CHECK(rc == GMSS_E_IO && strstr(e.msg, "exists") && p && n == 8
              && memcmp(p, "precious", 8) == 0,
          "existing file without force: GMSS_E_IO exists, file untouched "
          "(%s)", e.msg);
    free(p);
    gm_op2_write_opts o;
    op2_write_opts_default(&o);
    o.force = 1;
    rc = op2_write_modesets(path, &m, 1, NULL, 0, &o, &e);
    gm_file rf;
    int rr = gm_op2_read(path, NULL, &rf, &e);
    CHECK(rc == GMSS_OK && rr == GMSS_OK && rf.nset == 1,
          "with force the file is replaced by a readable OP2");
    gm_file_free(&rf);
    char nodir[512];
    path_in(nodir, sizeof nodir, "no/such/dir/x.op2");
    rc = op2_write_modesets(nodir, &m, 1, NULL, 0, NULL, &e);
    CHECK(rc == GMSS_E_IO && strstr(e.msg, "x.op2"),
          "missing directory: GMSS_E_IO naming the file (%s)", e.msg);
    rc = op2_write_modesets(tmpdir, &m, 1, NULL, 0, &o, &e);
    CHECK(rc == GMSS_E_IO && strstr(e.msg, "directory"),
          "a directory as output: GMSS_E_IO (%s)", e.msg);

    /* file size limit mid-write (child process, SIGXFSZ ignored) */
    gm_modeset big;
    make_modeset(&big, 1, 200); /* ~ 200 x (146 + 40) words + elements */
    char lim[512];
    path_in(lim, sizeof lim, "limited.op2");
    fflush(stdout);
    pid_t pid = fork();
    if (pid == 0) {
        signal(SIGXFSZ, SIG_IGN);
        struct rlimit rl = { 65536, 65536 };
        setrlimit(RLIMIT_FSIZE, &rl);
        gm_err ce;
        int crc = op2_write_modesets(lim, &big, 1, NULL, 0, NULL, &ce);
        exit(crc == GMSS_E_IO && strstr(ce.msg, "failed") ? 0 : 1);
    }
    int st = 0;
    waitpid(pid, &st, 0);
    CHECK(WIFEXITED(st) && WEXITSTATUS(st) == 0,
          "file size limit: the writer returns GMSS_E_IO");
    CHECK(access(lim, F_OK) != 0, "file size limit: no output left");
    CHECK(count_tmp() == 0, "no temporary left in the directory");
    rc = op2_write_modesets(lim, &big, 1, NULL, 0, NULL, &e);
    CHECK(rc == GMSS_OK, "without the limit the same write succeeds (%s)",
          e.msg);
    gm_modeset_free(&big);
    gm_modeset_free(&m);
}

/* ---- pyNastran peer check (optional) ---------------------------------- */

static void test_pynastran(void)
{
    const char *pn = getenv("GMSS_PYNASTRAN");
    const char *src = getenv("GMSS_SOURCE_ROOT");
    if (!pn || !*pn || !src) {
        printf("ok %d - pyNastran reads the written OP2s # SKIP "
               "GMSS_PYNASTRAN not set\n", ++check_n_);
        return;
    }
    char cmd[4096];
    snprintf(cmd, sizeof cmd,
             "PYTHONPATH='%s' /usr/bin/python3 '%s/tests/peer_check_op2.py' "
             "'%s/bounds.op2' '%s/bounds.expect' '%s/modes.op2' "
             "'%s/modes.expect' 2>&1",
             pn, src, tmpdir, tmpdir, tmpdir, tmpdir);
    FILE *p = popen(cmd, "r");
    char line[1024];
    int last_ok = 0;
    while (p && fgets(line, sizeof line, p)) {
        printf("# peer: %s", line);
        if (strncmp(line, "PEER OK", 7) == 0)
            last_ok = 1;
    }
    int st = p ? pclose(p) : -1;
    CHECK(st == 0 && last_ok, "pyNastran reads bounds.op2 and modes.op2 and "
          "finds the values put in (exit %d)", st);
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

/* ---- float-stored element blocks (gm_elemres.value32) ------------------
 * gmss run keeps a 32-bit OP2's element forces as floats
 * (gm_elemres_narrow) with a per-mode factor (gm_elemres_scale_mode); the
 * writers must read such a block through gm_elemres_at, as they read a
 * double one.  The reference is a second copy of the same sets kept
 * double, with every value rounded to a float and scaled in double here:
 * the OP2 (32-bit and 64-bit), punch and HDF5 writers must write the
 * float-stored sets to files that read back as that reference.  (Before
 * session 12 every writer refused them: "NULL arrays".) */
static void fs_round(gm_results *r, int narrow)
{
    gm_err e;
    gm_err_clear(&e);
    for (int32_t s = 0; s < r->nset; s++)
        for (int32_t b = 0; b < r->set[s].nelemres; b++) {
            gm_elemres *er = &r->set[s].elemres[b];
            size_t n = (size_t)er->nmode * (size_t)er->nitem
                       * (size_t)er->ncomp;
            for (size_t i = 0; i < n; i++)
                er->value[i] = (double)(float)er->value[i];
            /* a factor on every other block (GRID words stay integers) */
            double f = b % 2 == 0 ? 1.0
                       : er->ncomp > 0 && strcmp(er->comp[0], "GRID") == 0
                           ? 2.0 : 0.375;
            if (narrow) {
                gm_elemres_narrow(er);
                if (f != 1.0)
                    gm_elemres_scale_mode(er, 0, f, &e);
            } else if (f != 1.0) {
                for (size_t i = 0; i < n; i++)
                    er->value[i] *= f;
            }
        }
}

static void test_float_stored(void)
{
    gm_results fl, ref;
    rt_make(&fl, 1);
    rt_make(&ref, 1);
    fs_round(&fl, 1);
    fs_round(&ref, 0);
    int nfl = 0, nsc = 0;
    for (int32_t s = 0; s < fl.nset; s++)
        for (int32_t b = 0; b < fl.set[s].nelemres; b++) {
            nfl += !fl.set[s].elemres[b].value
                   && fl.set[s].elemres[b].value32;
            nsc += fl.set[s].elemres[b].scale32 != NULL;
        }
    CHECK(nfl > 5 && nsc > 2, "float storage: %d blocks narrowed, %d with a "
          "mode factor", nfl, nsc);
    gm_err e;
    gm_err_clear(&e);
    char path[512], why[512];
    gm_read_opts ro;
    gm_read_opts_default(&ro);
    ro.want_results = 1;
    rt_stats st;
    for (int wb = 4; wb <= 8; wb += 4) {
        gm_op2_write_opts o;
        op2_write_opts_default(&o);
        o.word_bytes = wb;
        path_in(path, sizeof path, wb == 4 ? "fs32.op2" : "fs64.op2");
        int rc = op2_write_results(path, &fl, &o, &e);
        gm_file f;
        memset(&f, 0, sizeof f);
        if (!rc)
            rc = gm_op2_read(path, &ro, &f, &e);
        int bad = rc ? 1 : rt_compare(&ref, f.results,
                                      wb == 4 ? RT_F32 : RT_F64, 0, &st, why,
                                      sizeof why);
        CHECK(rc == GMSS_OK && bad == 0 && st.values > 500,
              "float-stored blocks: %d-bit OP2 written and read back as the "
              "double reference (%ld values; rc %d %s %s)", wb * 8, st.values,
              rc, e.msg, bad ? why : "");
        gm_file_free(&f);
    }
    /* punch (no sub-rows: see test_punch_write.c) and HDF5 */
    gm_results fl0, ref0;
    rt_make(&fl0, 0);
    rt_make(&ref0, 0);
    fs_round(&fl0, 1);
    fs_round(&ref0, 0);
    gm_punch_write_opts po;
    punch_write_opts_default(&po);
    po.digits = 6;
    path_in(path, sizeof path, "fs.pch");
    int rc = punch_write_results(&fl0, path, &po, &e);
    gm_file f;
    memset(&f, 0, sizeof f);
    if (!rc)
        rc = gm_punch_read(path, &ro, &f, &e);
    int bad = rc ? 1 : rt_compare(&ref0, f.results, RT_PUNCH, po.digits, &st,
                                  why, sizeof why);
    CHECK(rc == GMSS_OK && bad == 0 && st.values > 400,
          "float-stored blocks: punch written and read back as the double "
          "reference (%ld values; rc %d %s %s)", st.values, rc, e.msg,
          bad ? why : "");
    gm_file_free(&f);
    path_in(path, sizeof path, "fs.h5");
    rc = h5msc_write_results(path, &fl, NULL, &e);
    memset(&f, 0, sizeof f);
    if (!rc)
        rc = gm_h5msc_read(path, &ro, &f, &e);
    bad = rc ? 1 : rt_compare(&ref, f.results, RT_EXACT, 0, &st, why,
                              sizeof why);
    CHECK(rc == GMSS_OK && bad == 0 && st.values > 400,
          "float-stored blocks: HDF5 written and read back as the double "
          "reference, exactly (%ld values; rc %d %s %s)", st.values, rc,
          e.msg, bad ? why : "");
    gm_file_free(&f);
    gm_results_free(&fl);
    gm_results_free(&ref);
    gm_results_free(&fl0);
    gm_results_free(&ref0);
}

int main(void)
{
    if (!mkdtemp(tmpdir)) {
        printf("Bail out! mkdtemp\n");
        return 1;
    }
    test_results();
    test_results_roundtrip();
    test_float_stored();
    test_modesets();
    test_convert_h5();
    test_convert_punch();
    test_h5_plate_stress();
    test_atomic();
    test_pynastran();
    if (!getenv("GMSS_KEEP_TMP"))
        rm_tree();
    else
        printf("# kept %s\n", tmpdir);
    return check_done();
}
