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
#include "op4.h"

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
    /* a scalar point written as NASTRAN does, with 6 rows: row 1 is
       (2001, 0), rows 2..6 padding; gm_dti_drop_pad removes them from a
       13 x 2 OTM when they are zero and refuses a nonzero one */
    char p6[1024];
    write_punch("spoint6.pch",
                "        1       101     6       1       2       2001    6"
                "       7\n        1       102     6       13      ENDREC\n",
                p6, sizeof p6);
    int32_t id6[18], comp6[18];
    s = gm_dti_otm_labels(p6, "TUG1", 0, 18, id6, comp6, NULL, NULL, &e);
    ok = s == 0;
    for (int r = 0; ok && r < 18; r++) {
        int wid = r < 6 ? 101 : r < 12 ? 2001 : 102;
        int wc = r < 6 ? r + 1 : r == 6 ? 0 : r < 12 ? GM_DTI_PAD : r - 11;
        ok = id6[r] == wid && comp6[r] == wc;
    }
    CHECK(ok, "TUG1 scalar point 2001 of 6 rows: row 7 (2001, 0), rows "
          "8-12 padding (%s)", e.msg);
    double v6[36];
    for (int c = 0; c < 2; c++)
        for (int r = 0; r < 18; r++)
            v6[c * 18 + r] = r >= 7 && r < 12 ? 0.0 : 100.0 * c + r;
    int32_t p6r = 18;
    s = gm_dti_drop_pad(p6, "TUG1", "m.op4", "MUG1", v6, &p6r, 2, id6,
                        comp6, &e);
    ok = s == 0 && p6r == 13;
    for (int c = 0; ok && c < 2; c++)
        for (int r = 0; ok && r < 13; r++) {
            int src = r < 7 ? r : r + 5;
            ok = v6[c * 13 + r] == 100.0 * c + src && id6[r] ==
                 (r < 6 ? 101 : r == 6 ? 2001 : 102);
        }
    CHECK(ok, "padding rows dropped: 13 of 18 rows kept, values and "
          "labels moved (%s)", e.msg);
    s = gm_dti_otm_labels(p6, "TUG1", 0, 18, id6, comp6, NULL, NULL, &e);
    for (int c = 0; c < 2; c++)
        for (int r = 0; r < 18; r++)
            v6[c * 18 + r] = r >= 7 && r < 12 ? 0.0 : 1.0;
    v6[18 + 9] = 2.5e-7;
    p6r = 18;
    gm_err_clear(&e);
    s = gm_dti_drop_pad(p6, "TUG1", "m.op4", "MUG1", v6, &p6r, 2, id6,
                        comp6, &e);
    CHECK(s == GMSS_E_FORMAT && p6r == 18 &&
              strstr(e.msg, "m.op4: matrix MUG1 row 10 column 2 is "
                            "2.5e-07") &&
              strstr(e.msg, "padding of scalar point 2001"),
          "a nonzero padding row refused: %s", e.msg);
    int32_t eid[16];
    char type[16][GM_NAME_MAX], cn[16][GM_NAME_MAX];
    gm_err_clear(&e);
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
        {"spoint7.pch",
         "        1       101     6       1       2       1995002 7       "
         "7\n        ENDREC\n",
         "DTI TUG1 entry 2: type 2 id 1995002 with 7 rows: gmss labels a "
         "grid (type 1) of 6 rows T1..R3 or a scalar point (type 2) of 1 "
         "row, or of 1 row and up to 5 rows of zero padding", 13},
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

/* scipy's eigh of outboard.op4's q-set (KXX, MXX rows and columns 25..46,
 * after the 24 b-set rows of 4 grids): eigenvalue and |φ| of q-set
 * coordinate 2 (scalar point 1995002) per mode, the reference for the
 * scalar point's shape */
#define PEER_EIG_CAP 64
static int peer_neig;
static double peer_lam[PEER_EIG_CAP], peer_phi2[PEER_EIG_CAP];

static int pyyeti_dti_all(const char *py, const char *const *file,
                          const char *const *name, int npair,
                          const char *eig_op4, peer_rows *out)
{
    char cmd[16384];
    size_t at = (size_t)snprintf(
        cmd, sizeof cmd,
        "PYTHONPATH='%s' /usr/bin/python3 -c \"import sys\n"
        "from pyyeti.nastran import bulk\n"
        "a = sys.argv[1:]\n"
        "for k in range(len(a) // 2):\n"
        "    for i, d in bulk.rddtipch(a[2 * k], a[2 * k + 1]).tolist():\n"
        "        print(k, i, d)\n"
        "if len(a) %% 2:\n"
        "    import numpy, scipy.linalg\n"
        "    from pyyeti.nastran import op4\n"
        "    d = op4.read(a[-1])\n"
        "    k, m = d['kxx'][24:, 24:], d['mxx'][24:, 24:]\n"
        "    lam, phi = scipy.linalg.eigh(k, m)\n"
        "    for j in range(len(lam)):\n"
        "        print('E', j, repr(lam[j]), repr(abs(phi[1, j])))\"",
        py);
    for (int k = 0; k < npair && at < sizeof cmd; k++)
        at += (size_t)snprintf(cmd + at, sizeof cmd - at, " '%s' '%s'",
                               file[k], name[k]);
    if (eig_op4 && at < sizeof cmd)
        at += (size_t)snprintf(cmd + at, sizeof cmd - at, " '%s'", eig_op4);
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
        double lam, phi;
        if (sscanf(line, "E %ld %lf %lf", &k, &lam, &phi) == 3) {
            if (k == peer_neig && k < PEER_EIG_CAP) {
                peer_lam[k] = lam;
                peer_phi2[peer_neig++] = phi;
            } else {
                bad = 1;
            }
        } else if (sscanf(line, "%ld %ld %ld", &k, &a, &b) == 3 && k >= 0 &&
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
        int nspoint;        /* TYPE 2 entries: the SPOINT cards of the
                               model (outboard.dat 1995001 THRU 1995022,
                               of which SET 1 outputs 1995002;
                               reduced_bset_notall6.asm 7590001 THRU
                               7590010) */
    } F[] = {
        {"nas2cam_extseout/inboard.pch", "TUG1", 0},
        {"nas2cam_extseout/inboard.pch", "TEF1", 0},
        {"nas2cam_extseout/outboard.pch", "TEF1", 0},
        {"nas2cam_extseout/reduced_bset_notall6.pch", "TUG1", 10},
        {"cla_test_data_2020/outboard.pch", "TUG1", 0},
        {"cla_test_data_2020/outboard.pch", "TEF1", 0},
        {"nas2cam_extseout/outboard.pch", "TUG1", 1},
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
    char ob_op4[1200];
    snprintf(ob_op4, sizeof ob_op4, "%s/nas2cam_extseout/outboard.op4", dir);
    int prc = pyyeti_dti_all(py, pf, pn, (int)NF, ob_op4, pr);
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
        int ok = s == 0, bad = -1, nsp = 0;
        for (int r = 0; ok && r < n; r++) {
            /* a scalar point: pyYeti's dof 1 is gmss's component 0, its
               dof 2..6 gmss's padding (pyYeti does not read TYPE) */
            int sp = !elem && (gcomp[r] == 0 || gcomp[r] == GM_DTI_PAD);
            nsp += sp && gcomp[r] == 0;
            ok = gid[r] == pid[r] &&
                 (elem ? strcmp(gtype[r], "CBAR") == 0 && pdof[r] >= 1 &&
                             pdof[r] <= 8 &&
                             strcmp(gcn[r], bar[pdof[r] - 1]) == 0
                  : sp ? (gcomp[r] == 0) == (pdof[r] == 1)
                       : gcomp[r] == pdof[r]);
            if (!ok)
                bad = r;
        }
        CHECK(ok && nsp == F[k].nspoint,
              "%s %s: %d row labels = pyYeti's [id, dof], %d scalar points "
              "(%s%s row %d)", F[k].file, F[k].name, n, nsp, e.msg,
              elem ? "; CBAR dof k = the k-th OEF component"
                   : "; a scalar point's dof 1 = component 0, dof 2..6 = "
                     "padding", bad + 1);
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

    /* reduced_bset_notall6: its 10 scalar points' padding rows are zero
       in MUG1 and MUG1B as gmss's OP4 reader reads them, and drop: 3108
       rows -> 3058; every kept row's values are the file's row */
    char rb_op4[1200], rb_pch[1200];
    snprintf(rb_op4, sizeof rb_op4,
             "%s/nas2cam_extseout/reduced_bset_notall6.op4", dir);
    snprintf(rb_pch, sizeof rb_pch,
             "%s/nas2cam_extseout/reduced_bset_notall6.pch", dir);
    {
        gm_file of;
        gm_file_init(&of);
        gm_op4_dense *dm = NULL;
        int32_t ndm = 0, nchk = 0, okall = 1;
        gm_err_clear(&e);
        int so = gm_op4_read_dense(rb_op4, NULL, &of, &dm, &ndm, &e);
        for (int32_t k = 0; so == 0 && k < ndm; k++) {
            gm_op4_dense *d = &dm[k];
            if (strcmp(d->name, "MUG1") != 0 && strcmp(d->name, "MUG1B") != 0)
                continue;
            int32_t p0 = d->nrow, pk = p0;
            int32_t *rid = calloc((size_t)p0, sizeof *rid),
                    *rc = calloc((size_t)p0, sizeof *rc);
            double *keep = malloc((size_t)p0 * d->ncol * sizeof *keep);
            int ok = rid && rc && keep && p0 == 3108 &&
                     gm_dti_otm_labels(rb_pch, "TUG1", 0, p0, rid, rc, NULL,
                                       NULL, &e) == 0;
            if (ok)
                memcpy(keep, d->val, (size_t)p0 * d->ncol * sizeof *keep);
            ok = ok && gm_dti_drop_pad(rb_pch, "TUG1", rb_op4, d->name,
                                       d->val, &pk, d->ncol, rid, rc,
                                       &e) == 0 &&
                 pk == 3058;
            /* the kept labels: 508 grids T1..R3 (rows 1-3048), then the
               10 scalar points (TUG1 "2 7590001 6 3049" .. "2 7590010 6
               3103") */
            int nsp = 0;
            for (int32_t r = 0; ok && r < pk; r++)
                nsp += rc[r] == 0;
            ok = ok && nsp == 10;
            /* values: row r kept from file row r (grids) or 3048 + 6 j
               (scalar point j) */
            for (int32_t c = 0; ok && c < d->ncol; c++)
                for (int32_t r = 0; ok && r < pk; r++) {
                    int32_t src = r < 3048 ? r : 3048 + 6 * (r - 3048);
                    ok = d->val[(size_t)c * pk + r] ==
                         keep[(size_t)c * p0 + src];
                }
            okall &= ok;
            nchk++;
            free(rid);
            free(rc);
            free(keep);
        }
        CHECK(so == 0 && nchk == 2 && okall,
              "reduced_bset_notall6.op4 MUG1 and MUG1B: the 10 scalar "
              "points' 50 padding rows are zero and drop (3108 -> 3058 rows, "
              "kept rows = the file's) (%s)", e.msg);
        gm_op4_dense_free(dm, ndm);
        gm_file_free(&of);
    }

    /* gm_cb_load of outboard.op4 with outboard.pch's TUG1, whose scalar
       point 1995002 has 6 rows (37-42 of MUG1): the padding dropped, the
       scalar point's shape = its q-set coordinate's eigenvector entry, as
       scipy's eigh of the q-set gives it (sign free).  outboard's q-set
       is already modal (KXX_qq diagonal, MXX_qq = I), so that entry is 1
       in mode 2 and 0 in the others, and both sides are exact */
    char ob_pch[1200];
    snprintf(ob_pch, sizeof ob_pch, "%s/nas2cam_extseout/outboard.pch", dir);
    memset(&sp, 0, sizeof sp);
    sp.k_path = ob_op4;
    sp.m_path = ob_op4;
    sp.bset = "1-24";
    sp.dtm_path = ob_op4;
    sp.dtm_rows = ob_pch;
    gm_err_clear(&e);
    int so = gm_cb_load(&sp, &a, &e);
    CHECK(so == 0, "outboard.op4 with outboard.pch's DTI TUG1 (a scalar "
          "point of 6 rows) loaded (%s)", e.msg);
    if (so == 0) {
        const gm_modeset *m = &a.modes.set[0];
        int32_t ps = -1, ngrid = 0;
        for (int32_t i = 0; i < m->npoint; i++) {
            if (m->point[i].id == 1995002 &&
                m->point[i].kind == GM_POINT_SCALAR)
                ps = i;
            ngrid += m->point[i].kind == GM_POINT_GRID;
        }
        double dl = 0, dp = 0;
        int same_n = peer_neig == m->nmode && m->nmode > 0;
        for (int32_t k = 0; same_n && k < m->nmode && ps >= 0; k++) {
            double g = fabs(gm_shape_at(m, ((size_t)k * m->npoint + ps) * 6));
            dl = fmax(dl, fabs(m->mode[k].eigenvalue - peer_lam[k]) /
                              fmax(1.0, fabs(peer_lam[k])));
            dp = fmax(dp, fabs(g - peer_phi2[k]));
        }
        /* eigenvalues of a 22 x 22 problem by two LAPACK drivers: ~1e-12
           relative; the shapes of well-separated modes to ~1e-10 */
        CHECK(ps >= 0 && ngrid == 6 && m->npoint == 7 && same_n &&
                  dl < 1e-9 && dp < 1e-7,
              "outboard: 6 grids + scalar point 1995002 (component 0); %d "
              "modes, eigenvalues = scipy eigh of the q-set to %.2g "
              "(relative), |shape of 1995002| = |phi[q 2]| to %.2g", m->nmode,
              dl, dp);
        gm_cb_model_free(&a);
    }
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
