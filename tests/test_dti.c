/* test_dti.c — OTM row labels from DTI TUG1 / TEF1 of an EXTSEOUT punch
 * (io/dti.c, the hook in io/cbread.c).
 *
 * Independent references: (1) a punch written here with the labels it
 * states; (2) pyYeti's real NASTRAN EXTSEOUT punches (/tmp/pyyeti_py or
 * GMSS_PYYETI, skipped when absent) read by pyYeti's own
 * nastran.rddtipch, a different reader, whose [id, dof] rows gmss's
 * labels must equal; (3) gm_cb_load of pyYeti's inboard.op4 with the
 * punch as the label file against the same load with a CSV written from
 * pyYeti's labels: the same modeset, bit for bit.
 */
#define _DEFAULT_SOURCE 1

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "cbread.h"
#include "check.h"
#include "dti.h"

static char tmpdir[] = "/tmp/gmss_dti_XXXXXX";

static void path_in(char *out, size_t n, const char *name)
{
    snprintf(out, n, "%s/%s", tmpdir, name);
}

static int write_text(const char *path, const char *text)
{
    FILE *f = fopen(path, "w");
    if (!f)
        return -1;
    fputs(text, f);
    return fclose(f);
}

/* an EXTSEOUT-style punch: comments, a DMIG, DTI TUG1 records 0..2 and
 * TEF1 records 2..3; %s: the TUG1 record-2 body (continuation lines) */
static const char *punch_fmt =
    "$ EXTSEOUT punch written by test_dti.c\n"
    "DMIGMAT KAAX       0       6       2       0                     "
    "      6\n"
    "DTI     TUG1    0       13      32      32767   0       7       0\n"
    "        PHIP            7                       REAL           1ENDREC\n"
    "DTI     TUG1    2\n"
    "%s"
    "DTI     TEF1    2\n"
    "        TYPE    ID      COMP    ROW     TYPE    ID      COMP    ROW\n"
    "        34      7       8       1       34      12      8       9\n"
    "        ENDREC\n"
    "DTI     TEF1    3\n"
    "        34      7\n"
    "        34      12\n"
    "        ENDREC\n";

static const char *tug1_good =
    "        TYPE    ID      COMP    ROW     TYPE    ID      COMP    ROW\n"
    "        1       101     6       1       2       2001    1       7\n"
    "        1       102     6       8       ENDREC\n";

static void write_punch(const char *name, const char *tug1, char *path,
                        size_t n)
{
    char text[4096];
    snprintf(text, sizeof text, punch_fmt, tug1);
    path_in(path, n, name);
    write_text(path, text);
}

static void test_written(void)
{
    char p[1024], csv[1024];
    write_punch("good.pch", tug1_good, p, sizeof p);
    path_in(csv, sizeof csv, "labels.csv");
    write_text(csv, "# a CSV label file\ngrid,component\n101,1\n");
    CHECK(gm_dti_is_punch(p) == 1 && gm_dti_is_punch(csv) == 0,
          "a punch with DTI is told from a CSV label file");
    int32_t id[13], comp[13];
    gm_err e;
    gm_err_clear(&e);
    int s = gm_dti_otm_labels(p, "TUG1", 0, 13, id, comp, NULL, NULL, &e);
    /* the labels the punch states: grid 101 T1..R3, scalar point 2001,
       grid 102 T1..R3 */
    int ok = s == 0;
    for (int r = 0; ok && r < 13; r++) {
        int wid = r < 6 ? 101 : r == 6 ? 2001 : 102;
        int wc = r < 6 ? r + 1 : r == 6 ? 0 : r - 6;
        ok = id[r] == wid && comp[r] == wc;
    }
    CHECK(ok, "TUG1: 101 T1..R3, scalar point 2001 (component 0), 102 "
          "T1..R3 (%s)", e.msg);
    int32_t eid[16];
    char type[16][GM_NAME_MAX], cn[16][GM_NAME_MAX];
    s = gm_dti_otm_labels(p, "TEF1", 1, 16, eid, NULL, type, cn, &e);
    static const char *const bar[8] = {"BM1A", "BM2A", "BM1B", "BM2B",
                                       "TS1",  "TS2",  "AF",   "TRQ"};
    ok = s == 0;
    for (int r = 0; ok && r < 16; r++)
        ok = eid[r] == (r < 8 ? 7 : 12) && strcmp(type[r], "CBAR") == 0 &&
             strcmp(cn[r], bar[r % 8]) == 0;
    CHECK(ok, "TEF1: CBAR 7 and 12, BM1A .. TRQ each (%s)", e.msg);
    /* bad inputs: each refused, naming the file, line and entry */
    struct {
        const char *name, *tug1, *want;
        int32_t p;
    } bad[] = {
        {"rows.pch", tug1_good, "DTI TUG1 entry 3 (id 102) reaches row 13; "
                                "the OTM has 12 rows", 12},
        {"fewer.pch", tug1_good, "DTI TUG1 names 13 rows; the OTM has 14",
         14},
        {"gap.pch",
         "        1       101     6       1       1       102     6       "
         "8\n        ENDREC\n",
         "bad/gap.pch:6: DTI TUG1 entry 2 (type 1, id 102, comp 6, row 8): "
         "row 7 expected", 12},
        {"spoint6.pch",
         "        1       101     6       1       2       1995002 6       "
         "7\n        ENDREC\n",
         "DTI TUG1 entry 2: type 2 id 1995002 with 6 rows: gmss labels a "
         "grid (type 1) of 6 rows T1..R3 or a scalar point (type 2) of 1 "
         "row", 12},
        {"text.pch", "        1       101     6       1       1       1O2"
                     "     6       7\n        ENDREC\n",
         "DTI TUG1 record 2 field 7 '1O2' is not an integer", 12},
        {"noend.pch", "        1       101     6       1\n",
         "DTI TUG1 record 2 ends without ENDREC (a new entry 'DTI' starts)",
         6},
        {"partial.pch", "        1       101     6       1       1\n"
                        "        ENDREC\n",
         "1 numbers after the last whole (type, id, comp, row) entry", 6},
    };
    char sub[1024];
    path_in(sub, sizeof sub, "bad");
    {
        char cmd[1200];
        snprintf(cmd, sizeof cmd, "mkdir -p '%s'", sub);
        if (system(cmd) != 0)
            printf("# mkdir %s failed\n", sub);
    }
    for (size_t k = 0; k < sizeof bad / sizeof bad[0]; k++) {
        char nm[64], q[1024];
        snprintf(nm, sizeof nm, "bad/%s", bad[k].name);
        write_punch(nm, bad[k].tug1, q, sizeof q);
        int32_t bid[16], bc[16];
        gm_err_clear(&e);
        s = gm_dti_otm_labels(q, "TUG1", 0, bad[k].p, bid, bc, NULL, NULL,
                              &e);
        CHECK(s == GMSS_E_FORMAT && strstr(e.msg, bad[k].want) &&
                  strstr(e.msg, bad[k].name),
              "%s refused: %s", bad[k].name, e.msg);
    }
    /* no such DTI; a large-field DTI; a TEF1 element type gmss cannot name */
    s = gm_dti_otm_labels(p, "TES1", 1, 4, eid, NULL, type, cn, &e);
    CHECK(s == GMSS_E_FORMAT && strstr(e.msg, "no DTI TES1 record 2"),
          "absent DTI TES1: %s", e.msg);
    char q[1024];
    path_in(q, sizeof q, "large.pch");
    write_text(q, "DTI*    TUG1            2\n*       1               101\n");
    s = gm_dti_otm_labels(q, "TUG1", 0, 6, id, comp, NULL, NULL, &e);
    CHECK(s == GMSS_E_FORMAT && strstr(e.msg, "large-field or free-field "
                                              "DTI entry"),
          "large-field DTI refused: %s", e.msg);
    path_in(q, sizeof q, "quad.pch");
    write_text(q, "DTI     TEF1    2\n"
                  "        144     5       9       1       ENDREC\n");
    s = gm_dti_otm_labels(q, "TEF1", 1, 9, eid, NULL, type, cn, &e);
    CHECK(s == GMSS_E_FORMAT && strstr(e.msg, "element 5 of type 144 with "
                                              "9 rows: no element force "
                                              "layout gmss knows names them"),
          "TEF1 of an element type without a layout refused: %s", e.msg);
}

/* pyYeti's rddtipch of every (file, name) pair, run once (one Python
 * start): its output lines "k id dof" (k the pair) or "k ERR why" */
#define PEER_CAP 4096
#define PEER_MAXPAIR 16
typedef struct peer_rows {
    int n;            /* -1: pyYeti failed */
    int32_t *id, *dof;
} peer_rows;

static int pyyeti_dti_all(const char *py, const char *const *file,
                          const char *const *name, int npair, peer_rows *out)
{
    char cmd[16384];
    size_t at = (size_t)snprintf(
        cmd, sizeof cmd,
        "PYTHONPATH='%s' /usr/bin/python3 -c \"import sys\n"
        "from pyyeti.nastran import bulk\n"
        "a = sys.argv[1:]\n"
        "for k in range(len(a) // 2):\n"
        "    for i, d in bulk.rddtipch(a[2 * k], a[2 * k + 1]).tolist():\n"
        "        print(k, i, d)\"",
        py);
    for (int k = 0; k < npair && at < sizeof cmd; k++)
        at += (size_t)snprintf(cmd + at, sizeof cmd - at, " '%s' '%s'",
                               file[k], name[k]);
    if (at >= sizeof cmd - 8)
        return -1;
    snprintf(cmd + at, sizeof cmd - at, " 2>&1");
    for (int k = 0; k < npair; k++) {
        out[k].n = 0;
        out[k].id = calloc(PEER_CAP, sizeof *out[k].id);
        out[k].dof = calloc(PEER_CAP, sizeof *out[k].dof);
    }
    FILE *p = popen(cmd, "r");
    if (!p)
        return -1;
    char line[512];
    int bad = 0;
    while (fgets(line, sizeof line, p)) {
        long k, a, b;
        if (sscanf(line, "%ld %ld %ld", &k, &a, &b) == 3 && k >= 0 &&
            k < npair && out[k].n < PEER_CAP && out[k].id && out[k].dof) {
            out[k].id[out[k].n] = (int32_t)a;
            out[k].dof[out[k].n++] = (int32_t)b;
        } else {
            bad = 1;
            printf("# pyYeti: %s", line);
        }
    }
    int st = pclose(p);
    return bad || st != 0 ? -1 : 0;
}


static void test_pyyeti(void)
{
    const char *py = getenv("GMSS_PYYETI");
    if (!py)
        py = "/tmp/pyyeti_py";
    char dir[1024], probe[1200];
    snprintf(dir, sizeof dir, "%s/pyyeti/tests", py);
    snprintf(probe, sizeof probe, "%s/nas2cam_extseout/inboard.pch", dir);
    if (access(probe, R_OK) != 0 || access("/usr/bin/python3", X_OK) != 0) {
        printf("ok %d - pyYeti EXTSEOUT punches # SKIP %s absent\n",
               ++check_n_, probe);
        return;
    }
    static const struct {
        const char *file, *name;
        const char *refuse; /* gmss refuses with this, pyYeti reads it */
    } F[] = {
        {"nas2cam_extseout/inboard.pch", "TUG1", NULL},
        {"nas2cam_extseout/inboard.pch", "TEF1", NULL},
        {"nas2cam_extseout/outboard.pch", "TEF1", NULL},
        {"nas2cam_extseout/reduced_bset_notall6.pch", "TUG1",
         "reduced_bset_notall6.pch:302: DTI TUG1 entry 509: type 2 id "
         "7590001 with 6 rows"},
        {"cla_test_data_2020/outboard.pch", "TUG1", NULL},
        {"cla_test_data_2020/outboard.pch", "TEF1", NULL},
        {"nas2cam_extseout/outboard.pch", "TUG1",
         "DTI TUG1 entry 7: type 2 id 1995002 with 6 rows"},
    };
    static int32_t gid[PEER_CAP], gcomp[PEER_CAP];
    static char gtype[PEER_CAP][GM_NAME_MAX], gcn[PEER_CAP][GM_NAME_MAX];
    static const char *const bar[8] = {"BM1A", "BM2A", "BM1B", "BM2B",
                                       "TS1",  "TS2",  "AF",   "TRQ"};
    enum { NF = sizeof F / sizeof F[0] };
    static char paths[NF][1200];
    const char *pf[NF], *pn[NF];
    for (size_t k = 0; k < NF; k++) {
        snprintf(paths[k], sizeof paths[k], "%s/%s", dir, F[k].file);
        pf[k] = paths[k];
        pn[k] = F[k].name;
    }
    peer_rows pr[NF];
    int prc = pyyeti_dti_all(py, pf, pn, (int)NF, pr);
    CHECK(prc == 0, "pyYeti rddtipch read the %d (punch, DTI) pairs",
          (int)NF);
    for (size_t k = 0; k < NF; k++) {
        const char *path = paths[k];
        int n = prc == 0 ? pr[k].n : -1;
        const int32_t *pid = pr[k].id, *pdof = pr[k].dof;
        CHECK(n > 0, "pyYeti rddtipch %s %s: %d rows", F[k].file, F[k].name,
              n);
        if (n <= 0)
            continue;
        int elem = strcmp(F[k].name, "TEF1") == 0;
        gm_err e;
        gm_err_clear(&e);
        int s = gm_dti_otm_labels(path, F[k].name, elem, n, gid, gcomp,
                                  gtype, gcn, &e);
        if (F[k].refuse) {
            CHECK(s == GMSS_E_FORMAT && strstr(e.msg, F[k].refuse),
                  "%s %s refused where pyYeti labels the scalar point's 6 "
                  "rows dof 1..6: %s", F[k].file, F[k].name, e.msg);
            continue;
        }
        int ok = s == 0, bad = -1;
        for (int r = 0; ok && r < n; r++) {
            ok = gid[r] == pid[r] &&
                 (elem ? strcmp(gtype[r], "CBAR") == 0 && pdof[r] >= 1 &&
                             pdof[r] <= 8 &&
                             strcmp(gcn[r], bar[pdof[r] - 1]) == 0
                       : gcomp[r] == pdof[r]);
            if (!ok)
                bad = r;
        }
        CHECK(ok, "%s %s: %d row labels = pyYeti's [id, dof] (%s%s row %d)",
              F[k].file, F[k].name, n, e.msg, elem ? "; CBAR dof k = the "
              "k-th OEF component" : "", bad + 1);
    }

    /* gm_cb_load of inboard.op4: the punch as label file = a CSV of
       pyYeti's labels */
    char op4[1200], pch[1200], dcsv[1024], lcsv[1024];
    snprintf(op4, sizeof op4, "%s/nas2cam_extseout/inboard.op4", dir);
    snprintf(pch, sizeof pch, "%s/nas2cam_extseout/inboard.pch", dir);
    path_in(dcsv, sizeof dcsv, "inboard_mug1.csv");
    path_in(lcsv, sizeof lcsv, "inboard_mef1.csv");
    /* pairs 0 and 1: inboard.pch TUG1, TEF1 */
    int nd = prc == 0 ? pr[0].n : -1, nl = prc == 0 ? pr[1].n : -1;
    FILE *f = fopen(dcsv, "w");
    if (f) {
        fprintf(f, "grid,component\n");
        for (int r = 0; r < nd; r++)
            fprintf(f, "%d,%d\n", pr[0].id[r], pr[0].dof[r]);
        fclose(f);
    }
    f = fopen(lcsv, "w");
    if (f) {
        fprintf(f, "element,type,component\n");
        for (int r = 0; r < nl; r++)
            fprintf(f, "%d,CBAR,%s\n", pr[1].id[r],
                    pr[1].dof[r] >= 1 && pr[1].dof[r] <= 8
                        ? bar[pr[1].dof[r] - 1]
                        : "?");
        fclose(f);
    }
    gm_cb_spec sp;
    memset(&sp, 0, sizeof sp);
    sp.k_path = op4;
    sp.m_path = op4;
    sp.bset = "1-24";
    sp.dtm_path = op4;
    sp.ltm_path = op4;
    gm_cb_model a, b;
    gm_err e;
    gm_err_clear(&e);
    sp.dtm_rows = pch;
    sp.ltm_rows = pch;
    int sa = gm_cb_load(&sp, &a, &e);
    CHECK(sa == 0, "inboard.op4 with inboard.pch's DTI TUG1 / TEF1 as row "
          "labels loaded (%s)", e.msg);
    sp.dtm_rows = dcsv;
    sp.ltm_rows = lcsv;
    int sb = gm_cb_load(&sp, &b, &e);
    CHECK(nd == 36 && nl == 16 && sb == 0, "... and with CSV labels from "
          "pyYeti's rddtipch (%d + %d rows; %s)", nd, nl, e.msg);
    if (sa == 0 && sb == 0) {
        const gm_modeset *ma = &a.modes.set[0], *mb = &b.modes.set[0];
        int same = ma->npoint == mb->npoint && ma->nmode == mb->nmode &&
                   ma->nelemres == mb->nelemres;
        for (int32_t i = 0; same && i < ma->npoint; i++)
            same = ma->point[i].id == mb->point[i].id;
        size_t nsh = (size_t)ma->nmode * ma->npoint * 6;
        for (size_t i = 0; same && i < nsh; i++)
            same = gm_shape_at(ma, i) == gm_shape_at(mb, i);
        for (int32_t r = 0; same && r < ma->nelemres; r++) {
            const gm_elemres *x = &ma->elemres[r], *y = &mb->elemres[r];
            same = x->nitem == y->nitem && x->ncomp == y->ncomp &&
                   strcmp(x->etype, y->etype) == 0;
            for (int64_t i = 0; same && i < x->nitem; i++)
                same = x->eid[i] == y->eid[i];
            for (int32_t c = 0; same && c < x->ncomp; c++)
                same = strcmp(x->comp[c], y->comp[c]) == 0;
            size_t nv = (size_t)x->nmode * x->nitem * x->ncomp;
            for (size_t i = 0; same && i < nv; i++)
                same = gm_elemres_at(x, i) == gm_elemres_at(y, i);
        }
        CHECK(same && ma->npoint == 6 && ma->nelemres == 1,
              "the same modeset both ways: %d points, %d modes, %d element "
              "types, shapes and forces bit-equal", ma->npoint, ma->nmode,
              ma->nelemres);
    }
    if (sa == 0)
        gm_cb_model_free(&a);
    if (sb == 0)
        gm_cb_model_free(&b);
    for (size_t k = 0; k < NF; k++) {
        free(pr[k].id);
        free(pr[k].dof);
    }
}

int main(void)
{
    if (!mkdtemp(tmpdir)) {
        printf("Bail out! mkdtemp\n");
        return 1;
    }
    test_written();
    test_pyyeti();
    char cmd[256];
    snprintf(cmd, sizeof cmd, "rm -rf '%s'", tmpdir);
    if (system(cmd) != 0)
        printf("# could not remove %s\n", tmpdir);
    return check_done();
}
