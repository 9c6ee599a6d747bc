/* test_history.c — event histories from CSV, OP4 and .mat (io/history.h)
 * and their resampling (core/resample.h).
 *
 * Resampling is checked against closed forms: a cubic polynomial (which the
 * not-a-knot spline reproduces exactly) and sinusoids at 4, 5, 10 samples
 * per cycle (against the stated bound (5/384)(w h)^4).  The readers are
 * checked on gmss's own sample (core/sample.h): its event_qddot.csv read
 * through today's CSV route, written as binary OP4 (the test's fixture
 * writer) and as .mat v5 / v7.3 (libmatio), read back: the same values to
 * the last bit (the CSV carries 17 significant digits; OP4 and .mat carry
 * the doubles themselves).  Bad files: wrong shapes, NaN, non-monotonic
 * time, truncated .mat, ambiguous variables. */
#include <hdf5.h>
#include <math.h>
#include <matio.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "check.h"
#include "fixture_op4.h"
#include "history.h"
#include "job.h"
#include "resample.h"
#include "sample.h"
#include "sample_write.h"

static char dir[64];

static void path_in(char *buf, size_t n, const char *name)
{
    snprintf(buf, n, "%s/%s", dir, name);
}

/* ---- resampling ----------------------------------------------------------- */

static void test_resample(void)
{
    gm_err e = {0};
    int32_t r = 0;
    CHECK(gm_resample_factor(1e-3, 150, 10, &r, &e) == 0 && r == 2,
          "factor: 1 kHz, 150 Hz, 10 per cycle -> 2 (got %d)", r);
    CHECK(gm_resample_factor(1e-3, 100, 10, &r, &e) == 0 && r == 1,
          "factor: exactly 10 per cycle -> 1 (got %d)", r);
    CHECK(gm_resample_factor(1e-2, 1000, 10, &r, &e) == GMSS_E_LIMIT &&
              strstr(e.msg, "too coarse"),
          "factor above %d refused (%s)", GM_RESAMPLE_MAX_FACTOR, e.msg);

    /* a cubic polynomial: reproduced exactly (not-a-knot) */
    enum { N = 40, R = 7, C = 2 };
    double h = 0.013, x[C * N];
    for (int k = 0; k < N; k++) {
        double t = k * h;
        x[0 + C * k] = 2 - 3 * t + 0.5 * t * t - 4 * t * t * t;
        x[1 + C * k] = 1e3 * t * t * t;
    }
    int64_t n2 = gm_resample_length(N, R);
    double *y = malloc(sizeof(double) * C * (size_t)n2);
    CHECK(gm_resample_cubic(C, N, x, R, y, &e) == 0, "cubic resample");
    double err = 0, keep = 0;
    for (int64_t j = 0; j < n2; j++) {
        double t = (double)j * h / R;
        double w0 = 2 - 3 * t + 0.5 * t * t - 4 * t * t * t, w1 = 1e3 * t * t * t;
        err = fmax(err, fmax(fabs(y[C * j] - w0), fabs(y[1 + C * j] - w1)));
        if (j % R == 0)
            keep = fmax(keep, fabs(y[C * j] - x[C * (j / R)]));
    }
    CHECK(err < 1e-12, "a cubic is reproduced exactly: max error %.3g", err);
    CHECK(keep == 0, "original samples kept bit for bit");
    free(y);

    /* sinusoids: the interior error against (5/384)(w h)^4 */
    const double ppcs[] = {10, 5, 4};
    for (int q = 0; q < 3; q++) {
        int nt = 400, rr = 16;
        double f = 3.0, hh = 1 / (ppcs[q] * f), w = 2 * 3.14159265358979323846 * f, ph = 0.37;
        double *s = malloc(sizeof(double) * (size_t)nt);
        for (int k = 0; k < nt; k++)
            s[k] = sin(w * k * hh + ph);
        int64_t m = gm_resample_length(nt, rr);
        double *o = malloc(sizeof(double) * (size_t)m);
        gm_resample_cubic(1, nt, s, rr, o, &e);
        double ein = 0, eall = 0;
        for (int64_t j = 0; j < m; j++) {
            double d = fabs(o[j] - sin(w * (double)j * hh / rr + ph));
            eall = fmax(eall, d);
            if (j >= 2 * rr && j <= m - 1 - 2 * rr)
                ein = fmax(ein, d);
        }
        double b = gm_resample_err_bound(w * hh);
        CHECK(ein <= b, "sin at %g samples per cycle: interior error %.3g <= "
              "(5/384)(w h)^4 = %.3g", ppcs[q], ein, b);
        CHECK(eall <= 4 * b, "sin at %g samples per cycle: error with the end "
              "intervals %.3g <= 4 x bound (%.3g)", ppcs[q], eall, 4 * b);
        printf("# sin, %g samples/cycle: max error interior %.3g, ends %.3g, "
               "bound %.3g\n", ppcs[q], ein, eall, b);
        free(s);
        free(o);
    }

    double bad[8] = {0, 1, 2, NAN, 4, 5, 6, 7};
    double out[64];
    CHECK(gm_resample_cubic(2, 4, bad, 2, out, &e) == GMSS_E_ARG &&
              strstr(e.msg, "signal 2 sample 2"),
          "NaN named by signal and sample (%s)", e.msg);
    CHECK(gm_resample_cubic(1, 3, bad, 2, out, &e) == GMSS_E_ARG,
          "fewer than 4 samples refused (%s)", e.msg);
}

/* ---- writers of the test files -------------------------------------------- */

static int write_mat(const char *path, enum mat_ft ver, const char *name,
                     const double *a, size_t nr, size_t nc, const char *tname,
                     const double *t, int trow)
{
    mat_t *m = Mat_CreateVer(path, NULL, ver);
    if (!m)
        return -1;
    size_t d[2] = {nr, nc};
    matvar_t *v = Mat_VarCreate(name, MAT_C_DOUBLE, MAT_T_DOUBLE, 2, d,
                                (void *)a, MAT_F_DONT_COPY_DATA);
    int rc = v ? Mat_VarWrite(m, v, MAT_COMPRESSION_NONE) : -1;
    Mat_VarFree(v);
    if (!rc && tname) {
        size_t dt[2] = {trow ? 1 : nc, trow ? nc : 1};
        v = Mat_VarCreate(tname, MAT_C_DOUBLE, MAT_T_DOUBLE, 2, dt,
                          (void *)t, MAT_F_DONT_COPY_DATA);
        rc = v ? Mat_VarWrite(m, v, MAT_COMPRESSION_ZLIB) : -1;
        Mat_VarFree(v);
    }
    Mat_Close(m);
    return rc;
}

static int write_op4(const char *path, const char *name, const double *a,
                     int nr, int nc, const char *tname, const double *t)
{
    fx_op4_matrix mx[2] = {{name, nr, nc, 2, a},
                           {tname, 1, nc, 2, t}};
    fx_op4_opts o = {1, 0, 0, 2, FX_OP4_DENSE};
    return fx_op4_write(path, mx, tname ? 2 : 1, &o);
}

static int same(const gm_history *a, const gm_history *b)
{
    if (a->nmode != b->nmode || a->nt != b->nt || a->dt != b->dt ||
        a->t0 != b->t0)
        return 0;
    /* == (not memcmp): OP4's dense columns leave out the leading and
       trailing zeros, so a -0 of the CSV comes back as +0 */
    for (size_t i = 0; i < (size_t)a->nmode * a->nt; i++)
        if (!(a->x[i] == b->x[i]))
            return 0;
    return 1;
}

/* ---- the sample through every route ------------------------------------------ */

static void test_routes(void)
{
    gm_err e;
    gm_sample_opts so;
    sample_opts_default(&so);
    gm_sample s;
    if (sample_build(&so, &s, &e) || sample_write(&s, dir, &e)) {
        CHECK(0, "sample: %s", e.msg);
        return;
    }
    sample_free(&s);
    char csv[256], op4[256], m5[256], m73[256], p[256];
    path_in(csv, sizeof csv, "event_qddot.csv");
    gm_history hc, h;
    gm_history_spec sp = {csv, "event thrust: accelerations", NULL, NULL, 0,
                          0};
    /* the CSV's column count is the composite's */
    FILE *f = fopen(csv, "r");
    char line[1 << 14];
    int C = -1;
    while (f && fgets(line, sizeof line, f))
        if (line[0] != '#') {
            C = 0;
            for (char *c = line; *c; c++)
                C += *c == ',';
            break;
        }
    if (f)
        fclose(f);
    sp.nmode = C;
    int rc = gm_history_read(&sp, NULL, &hc, &e);
    CHECK(rc == 0 && hc.nmode == C && hc.nt > 1000,
          "CSV route: %d modes x %d samples, dt %g (%s)", hc.nmode, hc.nt,
          hc.dt, rc ? e.msg : "");
    if (rc)
        return;
    int nt = hc.nt;
    double *t = malloc(sizeof(double) * (size_t)nt);
    for (int k = 0; k < nt; k++)
        t[k] = hc.t0 + k * hc.dt;
    /* the CSV's own times, for a bit-exact time comparison, come from the
       route's t0 and dt: all routes carry t0, dt */
    path_in(op4, sizeof op4, "qdd.op4");
    path_in(m5, sizeof m5, "qdd5.mat");
    path_in(m73, sizeof m73, "qdd73.mat");
    CHECK(write_op4(op4, "QDD", hc.x, C, nt, "TIME", t) == 0, "OP4 written");
    CHECK(write_mat(m5, MAT_FT_MAT5, "qdd", hc.x, (size_t)C, (size_t)nt,
                    "t", t, 1) == 0, ".mat v5 written");
    int have73 = write_mat(m73, MAT_FT_MAT73, "qdd", hc.x, (size_t)C,
                           (size_t)nt, "time", t, 0) == 0;
    CHECK(have73, ".mat v7.3 written (libmatio built with HDF5)");

    const char *files[3] = {op4, m5, m73};
    const char *fmt[3] = {"op4", "mat5", "mat73"};
    for (int i = 0; i < 3; i++) {
        sp.path = files[i];
        rc = gm_history_read(&sp, NULL, &h, &e);
        CHECK(rc == 0 && strcmp(h.format, fmt[i]) == 0,
              "%s route read (%s, time from %s) %s", fmt[i], h.format,
              h.time_src, rc ? e.msg : "");
        if (!rc) {
            CHECK_REL(h.dt, hc.dt, 1e-12, "%s: dt", fmt[i]);
            h.dt = hc.dt; /* dt from the end points of the written times */
            CHECK(same(&h, &hc), "%s: every value equals the CSV route's "
                  "bit for bit (%d x %d)", fmt[i], h.nmode, h.nt);
        }
        gm_history_free(&h);
    }
    /* sample_rate instead of a time vector; and both, disagreeing */
    path_in(p, sizeof p, "qdd_norate.op4");
    write_op4(p, "QDD", hc.x, C, nt, NULL, NULL);
    sp.path = p;
    rc = gm_history_read(&sp, NULL, &h, &e);
    CHECK(rc == GMSS_E_FORMAT && strstr(e.msg, "no time vector") &&
              strstr(e.msg, "sample_rate"),
          "no time, no sample_rate: error (%s)", e.msg);
    sp.sample_rate = 1 / hc.dt;
    rc = gm_history_read(&sp, NULL, &h, &e);
    CHECK(rc == 0 && fabs(h.dt - hc.dt) < 1e-15 && same(&(gm_history){
              h.nmode, h.nt, hc.t0, hc.dt, h.x, "", "", ""}, &hc),
          "sample_rate %g Hz: the same history (%s)", sp.sample_rate,
          rc ? e.msg : h.time_src);
    gm_history_free(&h);
    sp.path = op4;
    sp.sample_rate = 1.01 / hc.dt;
    rc = gm_history_read(&sp, NULL, &h, &e);
    CHECK(rc == GMSS_E_ARG && strstr(e.msg, "disagrees"),
          "sample_rate against the time vector: error (%s)", e.msg);
    sp.sample_rate = 0;

    /* keep the lowest composite modes */
    gm_history hk;
    sp.path = m5;
    gm_history_read(&sp, NULL, &hk, &e);
    int32_t keep[3] = {0, 2, 5};
    rc = gm_history_keep(&hk, keep, 3, &e);
    int ok = rc == 0 && hk.nmode == 3;
    for (int k = 0; ok && k < nt; k++)
        for (int i = 0; i < 3; i++)
            ok = ok && hk.x[i + 3 * k] == hc.x[keep[i] + C * k];
    CHECK(ok, "keep modes 1, 3, 6: the rows kept in order");
    gm_history_free(&hk);

    /* ---- bad files ---- */
    /* transposed */
    double *tr = malloc(sizeof(double) * (size_t)C * nt);
    for (int k = 0; k < nt; k++)
        for (int c = 0; c < C; c++)
            tr[k + (size_t)nt * c] = hc.x[c + (size_t)C * k];
    path_in(p, sizeof p, "qdd_tr.mat");
    write_mat(p, MAT_FT_MAT5, "qdd", tr, (size_t)nt, (size_t)C, "t", t, 1);
    sp.path = p;
    rc = gm_history_read(&sp, NULL, &h, &e);
    CHECK(rc == GMSS_E_FORMAT && strstr(e.msg, "'qdd'") &&
              strstr(e.msg, "transpose") && strstr(e.msg, p),
          "transposed .mat: error naming file, variable, transpose (%s)",
          e.msg);
    /* wrong mode count */
    path_in(p, sizeof p, "qdd_short.op4");
    write_op4(p, "QDD", hc.x, C - 1, nt, "TIME", t);
    sp.path = p;
    rc = gm_history_read(&sp, NULL, &h, &e);
    CHECK(rc == GMSS_E_FORMAT && strstr(e.msg, "'QDD'") &&
              strstr(e.msg, "modes"),
          "OP4 with C-1 rows: error (%s)", e.msg);
    /* NaN */
    memcpy(tr, hc.x, sizeof(double) * (size_t)C * nt);
    tr[3 + (size_t)C * 100] = NAN;
    path_in(p, sizeof p, "qdd_nan.mat");
    write_mat(p, MAT_FT_MAT5, "qdd", tr, (size_t)C, (size_t)nt, "t", t, 1);
    sp.path = p;
    rc = gm_history_read(&sp, NULL, &h, &e);
    CHECK(rc == GMSS_E_FORMAT && strstr(e.msg, "composite mode 4") &&
              strstr(e.msg, "time step 101") && strstr(e.msg, "nan"),
          "NaN in .mat: file, variable, mode and step named (%s)", e.msg);
    /* time not increasing */
    double *tb = malloc(sizeof(double) * (size_t)nt);
    memcpy(tb, t, sizeof(double) * (size_t)nt);
    tb[50] = tb[48];
    path_in(p, sizeof p, "qdd_tback.op4");
    write_op4(p, "QDD", hc.x, C, nt, "TIME", tb);
    sp.path = p;
    rc = gm_history_read(&sp, NULL, &h, &e);
    CHECK(rc == GMSS_E_FORMAT && strstr(e.msg, "not increasing") &&
              strstr(e.msg, "sample 51") && strstr(e.msg, "TIME"),
          "time going back in OP4: sample and matrix named (%s)", e.msg);
    /* time with a gap */
    memcpy(tb, t, sizeof(double) * (size_t)nt);
    for (int k = 200; k < nt; k++)
        tb[k] += hc.dt;
    path_in(p, sizeof p, "qdd_tgap.mat");
    write_mat(p, MAT_FT_MAT5, "qdd", hc.x, (size_t)C, (size_t)nt, "t", tb, 0);
    sp.path = p;
    rc = gm_history_read(&sp, NULL, &h, &e);
    CHECK(rc == GMSS_E_FORMAT && strstr(e.msg, "uniformly") &&
              strstr(e.msg, "sample 200"),
          "a missing sample in the time vector named (%s)", e.msg);
    /* two candidates */
    path_in(p, sizeof p, "qdd_two.op4");
    {
        fx_op4_matrix mx[2] = {{"QDD", C, nt, 2, hc.x}, {"QD", C, nt, 2, hc.x}};
        fx_op4_opts o = {1, 0, 0, 2, FX_OP4_DENSE};
        fx_op4_write(p, mx, 2, &o);
    }
    sp.path = p;
    sp.sample_rate = 1 / hc.dt;
    rc = gm_history_read(&sp, NULL, &h, &e);
    CHECK(rc == GMSS_E_FORMAT && strstr(e.msg, "several") &&
              strstr(e.msg, "QD "),
          "two matrices, none named: error listing them (%s)", e.msg);
    sp.var = "qd";
    rc = gm_history_read(&sp, NULL, &h, &e);
    CHECK(rc == 0 && strcmp(h.var, "QD") == 0,
          "var = qd picks QD (OP4 names in any case) %s", rc ? e.msg : "");
    gm_history_free(&h);
    sp.var = "nosuch";
    rc = gm_history_read(&sp, NULL, &h, &e);
    CHECK(rc == GMSS_E_FORMAT && strstr(e.msg, "no matrix 'nosuch'"),
          "a missing matrix named (%s)", e.msg);
    sp.var = NULL;
    sp.sample_rate = 0;
    /* truncated .mat, v5 and v7.3 */
    const char *mats[2] = {m5, m73};
    for (int i = 0; i < 2; i++) {
        if (i == 1 && !have73)
            break;
        FILE *in = fopen(mats[i], "rb");
        fseek(in, 0, SEEK_END);
        long len = ftell(in);
        fseek(in, 0, SEEK_SET);
        unsigned char *buf = malloc((size_t)len);
        size_t got = fread(buf, 1, (size_t)len, in);
        fclose(in);
        const double cut[3] = {0.5, 0.9, 0.999};
        for (int c = 0; c < 3; c++) {
            path_in(p, sizeof p, "qdd_cut.mat");
            FILE *o = fopen(p, "wb");
            fwrite(buf, 1, (size_t)(got * cut[c]), o);
            fclose(o);
            sp.path = p;
            rc = gm_history_read(&sp, NULL, &h, &e);
            CHECK(rc == GMSS_E_FORMAT && strstr(e.msg, p) &&
                      strstr(e.msg, "truncated"),
                  "%s cut to %.1f %%: error naming the file (%s)",
                  i ? "v7.3" : "v5", 100 * cut[c], e.msg);
            gm_history_free(&h);
        }
        free(buf);
    }
    /* dims that claim more than the data hold (found by fuzz_history:
       libmatio allocates the claimed 1.6 GB and reads without an error) */
    {
        FILE *in = fopen(m5, "rb");
        fseek(in, 0, SEEK_END);
        long len = ftell(in);
        fseek(in, 0, SEEK_SET);
        unsigned char *buf = malloc((size_t)len);
        size_t got = fread(buf, 1, (size_t)len, in);
        fclose(in);
        /* element 1 at 128: tag 8, flags 16, dims tag 8, rows, cols */
        unsigned char *cols = buf + 128 + 8 + 16 + 8 + 4;
        for (int v = 0; v < 2; v++) {
            /* 10000 columns: beyond the data; 67108876: beyond the limit */
            cols[0] = v ? 0x0c : 0x10;
            cols[1] = v ? 0 : 0x27;
            cols[2] = 0;
            cols[3] = v ? 0x04 : 0;
            path_in(p, sizeof p, "qdd_dims.mat");
            FILE *o = fopen(p, "wb");
            fwrite(buf, 1, got, o);
            fclose(o);
            sp.path = p;
            rc = gm_history_read(&sp, NULL, &h, &e);
            CHECK(v ? rc == GMSS_E_LIMIT && strstr(e.msg, "102 x 67108876")
                    : rc == GMSS_E_FORMAT && strstr(e.msg, "102 x 10000") &&
                          strstr(e.msg, "holds 4080816 bytes"),
                  "dims %s the data refused before libmatio reads (%s)",
                  v ? "beyond the value limit" : "beyond", e.msg);
            gm_history_free(&h);
        }
        free(buf);
    }
    /* an integer class variable */
    path_in(p, sizeof p, "qdd_int.mat");
    {
        mat_t *m = Mat_CreateVer(p, NULL, MAT_FT_MAT5);
        size_t d[2] = {(size_t)C, 4};
        int32_t *iv = calloc((size_t)C * 4, sizeof *iv);
        matvar_t *v = Mat_VarCreate("qdd", MAT_C_INT32, MAT_T_INT32, 2, d, iv,
                                    0);
        Mat_VarWrite(m, v, MAT_COMPRESSION_NONE);
        Mat_VarFree(v);
        Mat_Close(m);
        free(iv);
    }
    sp.path = p;
    sp.sample_rate = 100;
    rc = gm_history_read(&sp, NULL, &h, &e);
    CHECK(rc == GMSS_E_FORMAT && strstr(e.msg, "class int32"),
          "an int32 variable refused by class (%s)", e.msg);
    sp.sample_rate = 0;
    /* a cell array beside the history (libmatio would read its nested
       elements, and allocate by their dims, before gmss could look) */
    path_in(p, sizeof p, "qdd_cell.mat");
    {
        mat_t *m = Mat_CreateVer(p, NULL, MAT_FT_MAT5);
        size_t d1[2] = {1, 1}, d2[2] = {(size_t)C, 4};
        double *z = calloc((size_t)C * 4, sizeof *z);
        matvar_t *in = Mat_VarCreate("x", MAT_C_DOUBLE, MAT_T_DOUBLE, 2, d1,
                                     z, 0);
        matvar_t *cells[2] = {in, NULL};
        matvar_t *cv = Mat_VarCreate("notes", MAT_C_CELL, MAT_T_CELL, 2, d1,
                                     cells, 0);
        matvar_t *qv = Mat_VarCreate("qdd", MAT_C_DOUBLE, MAT_T_DOUBLE, 2, d2,
                                     z, 0);
        Mat_VarWrite(m, qv, MAT_COMPRESSION_NONE);
        Mat_VarWrite(m, cv, MAT_COMPRESSION_NONE);
        Mat_VarFree(qv);
        Mat_VarFree(cv);
        Mat_Close(m);
        free(z);
    }
    sp.path = p;
    sp.sample_rate = 100;
    sp.var = "qdd";
    rc = gm_history_read(&sp, NULL, &h, &e);
    CHECK(rc == GMSS_E_FORMAT && strstr(e.msg, "variable 2 is of class cell"),
          "a cell variable in the file refused by class (%s)", e.msg);
    sp.var = NULL;
    sp.sample_rate = 0;
    /* an HDF5 file that is not a .mat */
    path_in(p, sizeof p, "plain.h5");
    hid_t fid = H5Fcreate(p, H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT);
    if (fid >= 0) {
        H5Fclose(fid);
        sp.path = p;
        rc = gm_history_read(&sp, NULL, &h, &e);
        CHECK(rc == GMSS_E_FORMAT && strstr(e.msg, "MSC HDF5"),
              "an MSC HDF5 file refused so (%s)", e.msg);
    }
    free(tb);
    free(tr);
    free(t);
    gm_history_free(&hc);
}

/* ---- the whole run through each route (the gmss command) ----------------- */

static char *slurp(const char *path, size_t *n)
{
    FILE *f = fopen(path, "rb");
    if (!f)
        return NULL;
    fseek(f, 0, SEEK_END);
    long len = ftell(f);
    fseek(f, 0, SEEK_SET);
    char *p = malloc((size_t)len + 1);
    size_t got = fread(p, 1, (size_t)len, f);
    p[got] = 0;
    fclose(f);
    if (n)
        *n = got;
    return p;
}

static int same_file(const char *a, const char *b)
{
    size_t na, nb;
    char *x = slurp(a, &na), *y = slurp(b, &nb);
    int ok = x && y && na == nb && memcmp(x, y, na) == 0;
    free(x);
    free(y);
    return ok;
}

/* samples/sample.ini with basename NAME, the [event thrust] lines replaced
 * by ev and extra [inputs] lines inp, into DIR/NAME.ini. */
static int make_job(const char *src, const char *name, const char *ev,
                    const char *inp)
{
    char *t = slurp(src, NULL);
    if (!t)
        return -1;
    char out[512];
    snprintf(out, sizeof out, "%s/%s.ini", dir, name);
    FILE *f = fopen(out, "w");
    for (char *l = strtok(t, "\n"); l; l = strtok(NULL, "\n")) {
        if (!strncmp(l, "qddot =", 7) || !strncmp(l, "q =", 3) ||
            !strncmp(l, "qdot =", 6))
            continue;
        /* a key inp sets again */
        const char *eq = strstr(l, " =");
        if (eq && eq > l) {
            char key[80];
            snprintf(key, sizeof key, "%.*s =", (int)(eq - l), l);
            const char *hit = strstr(inp, key);
            if (hit && (hit == inp || hit[-1] == '\n'))
                continue;
        }
        if (!strncmp(l, "basename =", 10)) {
            fprintf(f, "basename = %s\n", name);
            continue;
        }
        fprintf(f, "%s\n", l);
        if (!strcmp(l, "[event thrust]"))
            fprintf(f, "%s\n", ev);
        if (!strcmp(l, "[inputs]"))
            fprintf(f, "%s\n", inp);
    }
    fclose(f);
    free(t);
    return 0;
}

static int gmss(const char *exe, const char *cmd, const char *name,
                const char *redir)
{
    char c[1024];
    snprintf(c, sizeof c, "cd '%s' && '%s' %s --json %s.ini > %s.json 2> "
             "%s.err%s", dir, exe, cmd, name, name, name, redir ? redir : "");
    return system(c);
}

/* The Q_s values of every case in a summary, in order, into q (at most
 * cap); returns how many. */
static int summary_qs(const char *name, double *q, int cap)
{
    char p[512];
    snprintf(p, sizeof p, "%s/%s.json", dir, name);
    char *t = slurp(p, NULL);
    int n = 0;
    for (char *s = t; s && (s = strstr(s, "\"Q_s\":[")) != NULL;) {
        s += 7;
        while (*s && *s != ']' && n < cap) {
            char *end;
            q[n++] = strtod(s, &end);
            s = *end == ',' ? end + 1 : end;
        }
    }
    free(t);
    return n;
}

static int file_has(const char *name, const char *ext, const char *what)
{
    char p[512];
    snprintf(p, sizeof p, "%s/%s.%s", dir, name, ext);
    size_t n = 0, w = strlen(what);
    char *t = slurp(p, &n);
    int r = 0; /* binary files (HDF5) hold NULs: no strstr */
    for (size_t i = 0; t && !r && i + w <= n; i++)
        r = memcmp(t + i, what, w) == 0;
    free(t);
    return r;
}

static void test_runs(void)
{
    const char *exe = getenv("GMSS_EXE"), *root = getenv("GMSS_SOURCE_ROOT");
    if (!exe || !root) {
        printf("# GMSS_EXE / GMSS_SOURCE_ROOT not set: the runs skipped\n");
        return;
    }
    char src[512], a[512], b[512];
    snprintf(src, sizeof src, "%s/samples/sample.ini", root);
    gm_err e;
    /* the three CSV histories, as the CSV route reads them */
    const char *csvs[3] = {"event_qddot.csv", "event_qdot.csv",
                           "event_q.csv"};
    gm_history h[3];
    int C = 0;
    for (int i = 0; i < 3; i++) {
        char p[512];
        path_in(p, sizeof p, csvs[i]);
        gm_history_spec sp = {p, "run", NULL, NULL, 0, 102};
        if (gm_history_read(&sp, NULL, &h[i], &e)) {
            CHECK(0, "runs: %s", e.msg);
            return;
        }
        C = h[i].nmode;
    }
    int nt = h[0].nt;
    double *t = malloc(sizeof(double) * (size_t)nt);
    for (int k = 0; k < nt; k++)
        t[k] = h[0].t0 + k * h[0].dt;
    char op4[512], m5[512], m73[512];
    path_in(op4, sizeof op4, "all.op4");
    path_in(m5, sizeof m5, "all5.mat");
    path_in(m73, sizeof m73, "all73.mat");
    fx_op4_matrix mx[4] = {{"QDD", C, nt, 2, h[0].x}, {"QD", C, nt, 2, h[1].x},
                           {"Q", C, nt, 2, h[2].x}, {"TIME", 1, nt, 2, t}};
    fx_op4_opts oo = {1, 1, 0, 2, FX_OP4_DENSE}; /* big-endian binary */
    CHECK(fx_op4_write(op4, mx, 4, &oo) == 0, "runs: OP4 with QDD, QD, Q, "
          "TIME written");
    for (int v = 0; v < 2; v++) {
        mat_t *m = Mat_CreateVer(v ? m73 : m5, NULL,
                                 v ? MAT_FT_MAT73 : MAT_FT_MAT5);
        const char *nm[4] = {"qdd", "qd", "q", "t"};
        for (int i = 0; i < 4 && m; i++) {
            size_t d[2] = {i < 3 ? (size_t)C : 1, (size_t)nt};
            matvar_t *mv = Mat_VarCreate(nm[i], MAT_C_DOUBLE, MAT_T_DOUBLE, 2,
                                         d, i < 3 ? h[i].x : t,
                                         MAT_F_DONT_COPY_DATA);
            Mat_VarWrite(m, mv, MAT_COMPRESSION_ZLIB);
            Mat_VarFree(mv);
        }
        if (m)
            Mat_Close(m);
    }
    const char *cm = "composite_modes = composite_modes.pch";
    make_job(src, "r_csv", "qddot = event_qddot.csv\nq = event_q.csv\n"
             "qdot = event_qdot.csv", cm);
    make_job(src, "r_op4", "qddot = all.op4\nq = all.op4\nqdot = all.op4\n"
             "qddot_var = QDD\nq_var = Q\nqdot_var = QD", cm);
    make_job(src, "r_mat5", "qddot = all5.mat\nq = all5.mat\n"
             "qdot = all5.mat\nqddot_var = qdd\nq_var = q\nqdot_var = qd", cm);
    make_job(src, "r_mat73", "qddot = all73.mat\nq = all73.mat\n"
             "qdot = all73.mat\nqddot_var = qdd\nq_var = q\nqdot_var = qd\n"
             "time_var = t", cm);
    const char *routes[4] = {"r_csv", "r_op4", "r_mat5", "r_mat73"};
    for (int i = 0; i < 4; i++) {
        int rc = gmss(exe, "recover", routes[i], NULL);
        CHECK(rc == 0, "runs: gmss recover %s.ini: rc %d", routes[i], rc);
        if (i == 0)
            continue;
        snprintf(a, sizeof a, "%s/r_csv_thrust_qddot.csv", dir);
        snprintf(b, sizeof b, "%s/%s_thrust_qddot.csv", dir, routes[i]);
        CHECK(same_file(a, b), "runs: %s: the recovered Qdd_l(t) file "
              "equals the CSV route's byte for byte", routes[i]);
    }

    /* composite_keep_modes = 99 against the files rewritten by hand with
       the first 99 modes (the sample's modes are in ascending order; a
       mode is 39 punch lines).  Fewer than 99 of the sample's 102: the
       recovery refuses roots below f_trust (1/3 of the top composite
       frequency; 96 modes: 2 roots below 138 Hz), as it should */
    int N = 99;
    {
        char p[512], q[512];
        path_in(p, sizeof p, "composite_modes.pch");
        path_in(q, sizeof q, "cut_modes.pch");
        char *txt = slurp(p, NULL);
        FILE *f = fopen(q, "w");
        int line = 0;
        for (char *c = txt; *c && line < 39 * N; c++) {
            fputc(*c, f);
            line += *c == '\n';
        }
        fclose(f);
        free(txt);
        for (int i = 0; i < 3; i++) {
            path_in(p, sizeof p, csvs[i]);
            snprintf(q, sizeof q, "%s/cut_%s", dir, csvs[i]);
            txt = slurp(p, NULL);
            f = fopen(q, "w");
            for (char *l = strtok(txt, "\n"); l; l = strtok(NULL, "\n")) {
                if (l[0] == '#')
                    continue;
                int col = 0;
                for (char *c = l; *c; c++) {
                    if (*c == ',' && ++col > N)
                        break;
                    fputc(*c, f);
                }
                fputc('\n', f);
            }
            fclose(f);
            free(txt);
        }
    }
    make_job(src, "k_cut", "qddot = cut_event_qddot.csv\n"
             "q = cut_event_q.csv\nqdot = cut_event_qdot.csv",
             "composite_modes = cut_modes.pch");
    make_job(src, "k_key", "qddot = event_qddot.csv\nq = event_q.csv\n"
             "qdot = event_qdot.csv",
             "composite_modes = composite_modes.pch\n"
             "composite_keep_modes = 99");
    /* between mode N and N + 1 of the sample (read from its table) */
    double f40 = 0, f41 = 0;
    {
        char p[512];
        path_in(p, sizeof p, "composite_modes.csv");
        char *txt = slurp(p, NULL);
        for (char *l = strtok(txt, "\n"); l; l = strtok(NULL, "\n")) {
            int m = atoi(l);
            const char *c = strchr(l, ',');
            if (c && m == N)
                f40 = atof(c + 1);
            if (c && m == N + 1)
                f41 = atof(c + 1);
        }
        free(txt);
    }
    char inp[256];
    snprintf(inp, sizeof inp, "composite_modes = composite_modes.pch\n"
             "composite_keep_below_hz = %.9g", (f40 + f41) / 2);
    make_job(src, "k_hz", "qddot = all.op4\nq = all.op4\nqdot = all.op4\n"
             "qddot_var = QDD\nq_var = Q\nqdot_var = QD", inp);
    const char *ks[3] = {"k_cut", "k_key", "k_hz"};
    for (int i = 0; i < 3; i++) {
        int rc = gmss(exe, "recover", ks[i], NULL);
        CHECK(rc == 0, "keep: gmss recover %s.ini: rc %d", ks[i], rc);
    }
    for (int i = 1; i < 3; i++)
        for (int w = 0; w < 2; w++) {
            const char *suf = w ? "thrust_qddot.csv" : "recovered_modes.csv";
            snprintf(a, sizeof a, "%s/k_cut_%s", dir, suf);
            snprintf(b, sizeof b, "%s/%s_%s", dir, ks[i], suf);
            CHECK(same_file(a, b), "keep: %s (%s) equals the run on files "
                  "cut by hand to %d modes, byte for byte: %s", ks[i],
                  i == 1 ? "composite_keep_modes = 99"
                         : "composite_keep_below_hz between modes 99, 100",
                  N, suf);
        }
    CHECK(file_has("k_key", "json", "\"composite_modes_kept\":99"),
          "keep: the summary says 99 kept");
    /* an initial_state file numbers the file's modes (1..102): with 99
       kept, its rows of modes 100..102 are read and ignored; the sample
       starts at rest, so zeros equal initial_state = rest */
    {
        char p[512];
        path_in(p, sizeof p, "init0.csv");
        FILE *f = fopen(p, "w");
        fprintf(f, "mode,q0,qd0\n");
        for (int m = 1; m <= 102; m++)
            fprintf(f, "%d,0,0\n", m);
        fclose(f);
    }
    make_job(src, "k_init", "qddot = event_qddot.csv\ninitial_state = "
             "init0.csv", "composite_modes = composite_modes.pch\n"
             "composite_keep_modes = 99");
    make_job(src, "k_rest", "qddot = event_qddot.csv\ninitial_state = rest",
             "composite_modes = composite_modes.pch\n"
             "composite_keep_modes = 99");
    int ri = gmss(exe, "recover", "k_init", NULL),
        rr = gmss(exe, "recover", "k_rest", NULL);
    snprintf(a, sizeof a, "%s/k_init_thrust_qddot.csv", dir);
    snprintf(b, sizeof b, "%s/k_rest_thrust_qddot.csv", dir);
    CHECK(ri == 0 && rr == 0 && same_file(a, b), "keep: an initial_state "
          "file of the 102 file modes (zeros) with 99 kept equals "
          "initial_state = rest (rc %d %d)", ri, rr);

    /* resampling on request: the sample at dt 2e-4 s leaves spectrum
       points under 10 samples per cycle (the bound warns); with
       history_resample = cubic the warning is gone and no Q_s drops */
    make_job(src, "s_no", "qddot = event_qddot.csv\nq = event_q.csv\n"
             "qdot = event_qdot.csv", cm);
    make_job(src, "s_cubic", "qddot = event_qddot.csv\nq = event_q.csv\n"
             "qdot = event_qdot.csv", "composite_modes = "
             "composite_modes.pch\nhistory_resample = cubic");
    CHECK(gmss(exe, "bound", "s_no", NULL) == 0 &&
              gmss(exe, "bound", "s_cubic", NULL) == 0,
          "resample: gmss bound without and with history_resample");
    CHECK(file_has("s_no", "err", "fewer than 10 samples per cycle") &&
              !file_has("s_cubic", "err", "fewer than 10 samples per cycle"),
          "resample: the under-sampling warning without, none with");
    CHECK(file_has("s_cubic", "json", "\"resampled\":{\"factor\":4"),
          "resample: dt 2e-4 s upsampled by 4 (the summary's resampled)");
    double q0[256], q1[256];
    int n0 = summary_qs("s_no", q0, 256), n1 = summary_qs("s_cubic", q1, 256);
    double lo = 1e9, hi = 0;
    for (int i = 0; i < n0 && n0 == n1; i++)
        if (q0[i] > 0) {
            lo = fmin(lo, q1[i] / q0[i]);
            hi = fmax(hi, q1[i] / q0[i]);
        }
    /* not one-sided: the spline between samples is another input than the
       straight lines the spectra's ramp-invariant recursion assumes */
    CHECK(n0 > 0 && n0 == n1 && lo > 0.99 && hi < 1.01,
          "resample: %d Q_s, resampled / delivered in [%.7f, %.7f]: all "
          "within 1 %%", n0, lo, hi);
    printf("# resample: Q_s resampled / delivered in [%.9f, %.9f]\n", lo, hi);

    /* units: in the summary and in every result set's SUBTITLE; wtmass
       scales the OGPWG before the M_ii comparison (the spacecraft from
       its OP2, which carries an OGPWG) */
    const char *sco = "composite_modes = composite_modes.pch\n"
                      "spacecraft_modes = newsc_modes.op2";
    make_job(src, "u_si", "qddot = event_qddot.csv\nq = event_q.csv\n"
             "qdot = event_qdot.csv", sco);
    make_job(src, "u_w", "qddot = event_qddot.csv\nq = event_q.csv\n"
             "qdot = event_qdot.csv", sco);
    for (int i = 0; i < 2; i++) { /* [job] lines after the title */
        char p[512];
        snprintf(p, sizeof p, "%s/%s.ini", dir, i ? "u_w" : "u_si");
        char *txt = slurp(p, NULL);
        FILE *f = fopen(p, "w");
        char *l = strstr(txt, "\n[inputs]");
        fwrite(txt, 1, (size_t)(l - txt), f);
        fprintf(f, "\nunits = SI\n%s%s", i ? "wtmass = 0.5\n" : "", l);
        fclose(f);
        free(txt);
    }
    int r1 = gmss(exe, "run", "u_si", NULL), r2 = gmss(exe, "bound", "u_w",
                                                    NULL);
    CHECK(r1 == 0 && r2 == 0, "units: gmss run / bound with units = SI "
          "(wtmass 0.5): rc %d %d", r1, r2);
    if (r1 || r2) {
        char c[600];
        snprintf(c, sizeof c, "tail -n 3 '%s'/u_si.err '%s'/u_w.err | sed "
                 "'s/^/# /'", dir, dir);
        if (system(c) != 0)
            printf("# (no error files)\n");
    }
    CHECK(file_has("u_si", "json", "\"units\":\"SI\"") &&
              file_has("u_si", "pch", "/ UNITS SI") &&
              file_has("u_si", "h5", "/ UNITS SI") &&
              file_has("r_csv", "json", "\"units\":\"model units, not "
                       "stated\""),
          "units: the summary and the punch / HDF5 subtitles state SI; "
          "unstated says so");
    double g1 = 0, g2 = 0;
    for (int i = 0; i < 2; i++) {
        char p[512];
        snprintf(p, sizeof p, "%s/%s.json", dir, i ? "u_w" : "u_si");
        char *txt = slurp(p, NULL), *q = txt ? strstr(txt, "\"ogpwg_entry\":")
                                             : NULL;
        if (q)
            *(i ? &g2 : &g1) = strtod(q + 14, NULL);
        free(txt);
    }
    CHECK(g1 > 0 && fabs(g2 - 0.5 * g1) <= 1e-8 * g1 &&
              file_has("u_w", "err", "differs from the grid point weight"),
          "units: wtmass 0.5 halves the OGPWG compared (%.9g -> %.9g) and "
          "the mismatch is warned", g1, g2);
    free(t);
    for (int i = 0; i < 3; i++)
        gm_history_free(&h[i]);
}

/* ---- the job keys (io/job.c) ------------------------------------------------ */

static int parse_job(const char *extra_inputs, const char *ev, gm_job *j,
                     gm_err *e)
{
    char text[4096];
    snprintf(text, sizeof text,
             "[inputs]\ncomposite_modes = composite_modes.pch\n"
             "composite_damping = 0.01\ninterface_grid = 116\n"
             "dummy_modes = dummy_modes.csv\n"
             "dummy_rigid_mass = dummy_rigid_mass.csv\n"
             "spacecraft_modes = newsc_modes.pch\n"
             "spacecraft_table = newsc_modes.csv\n"
             "spacecraft_rigid_mass = newsc_rigid_mass.csv\n%s\n"
             "[event thrust]\nqddot = event_qddot.csv\n%s\n"
             "[recovery]\nlv_damping = 0.01\n[outputs]\nforce = yes\n",
             extra_inputs, ev);
    return job_parse_string(text, "h.ini", dir, j, e);
}

static void test_job_keys(void)
{
    gm_job j;
    gm_err e;
    int rc = parse_job("composite_keep_modes = 50\nhistory_resample = cubic",
                       "qddot_var = QDD\ntime_var = TIME\nsample_rate = 1000",
                       &j, &e);
    CHECK(rc == 0 && j.composite_keep_modes == 50 &&
              j.history_resample == JOB_RESAMPLE_CUBIC &&
              strcmp(j.events[0].qddot_var, "QDD") == 0 &&
              strcmp(j.events[0].time_var, "TIME") == 0 &&
              j.events[0].sample_rate == 1000,
          "job: the history keys read (%s)", rc ? e.msg : "ok");
    if (!rc) {
        size_t n = job_print_effective(&j, NULL, 0);
        char *eff = malloc(n + 1);
        job_print_effective(&j, eff, n + 1);
        gm_job k;
        int r2 = job_parse_string(eff, "eff.ini", "/", &k, &e);
        CHECK(r2 == 0 && k.composite_keep_modes == 50 &&
                  k.history_resample == JOB_RESAMPLE_CUBIC &&
                  strcmp(k.events[0].qddot_var, "QDD") == 0 &&
                  k.events[0].sample_rate == 1000 && !k.events[0].q_var[0],
              "job: the effective settings read back the same (%s)",
              r2 ? e.msg : "ok");
        if (!r2)
            job_free(&k);
        free(eff);
        job_free(&j);
    }
    rc = parse_job("composite_keep_modes = 50\ncomposite_keep_below_hz = 100",
                   "", &j, &e);
    CHECK(rc == GMSS_E_ARG && strstr(e.msg, "not both"),
          "job: both keep keys refused (%s)", e.msg);
    rc = parse_job("", "q_var = Q", &j, &e);
    CHECK(rc == GMSS_E_ARG && strstr(e.msg, "no q"),
          "job: q_var without q refused (%s)", e.msg);
    rc = parse_job("", "qddot_var = 1x", &j, &e);
    CHECK(rc == GMSS_E_FORMAT && strstr(e.msg, "qddot_var"),
          "job: a bad variable name refused (%s)", e.msg);
    rc = parse_job("", "sample_rate = 0", &j, &e);
    CHECK(rc == GMSS_E_ARG && strstr(e.msg, "sample_rate"),
          "job: sample_rate 0 refused (%s)", e.msg);
    /* units (issue 17 item 5) */
    char text[2048];
    snprintf(text, sizeof text, "[job]\nunits = SI\nwtmass = 0.00259\n");
    {
        char t2[4096];
        snprintf(t2, sizeof t2, "[job]\nunits = SI\nwtmass = 0.00259\n"
                 "[inputs]\ncomposite_modes = composite_modes.pch\n"
                 "composite_damping = 0.01\ninterface_grid = 116\n"
                 "dummy_modes = dummy_modes.csv\n"
                 "dummy_rigid_mass = dummy_rigid_mass.csv\n"
                 "spacecraft_modes = newsc_modes.pch\n"
                 "spacecraft_table = newsc_modes.csv\n"
                 "spacecraft_rigid_mass = newsc_rigid_mass.csv\n"
                 "spacecraft_ltm = newsc_ltm.pch\n"
                 "spacecraft_ltm_accel = %s\n"
                 "[event thrust]\nqddot = event_qddot.csv\n"
                 "[recovery]\nlv_damping = 0.01\n", "386.0886");
        rc = job_parse_string(t2, "u.ini", dir, &j, &e);
        CHECK(rc == GMSS_E_ARG && strstr(e.msg, "1 g in lbf-in-s") &&
                  strstr(e.msg, "units = SI"),
              "job: units = SI with spacecraft_ltm_accel = 386.0886 (1 g in "
              "lbf-in-s) refused (%s)", e.msg);
        char *w = strstr(t2, "386.0886");
        memcpy(w, "9.806650", 8);
        rc = job_parse_string(t2, "u.ini", dir, &j, &e);
        CHECK(rc == 0 && j.wtmass == 0.00259 && j.units == JOB_UNITS_SI,
              "job: units = SI, wtmass, ltm_accel 9.80665 read (%s)",
              rc ? e.msg : "ok");
        if (!rc)
            job_free(&j);
    }
    (void)text;
    rc = parse_job("history_resample = fft", "", &j, &e);
    CHECK(rc != 0 && strstr(e.msg, "history_resample"),
          "job: history_resample = fft refused (%s)", e.msg);
}

int main(void)
{
    snprintf(dir, sizeof dir, "/tmp/gmss_test_history_XXXXXX");
    if (!mkdtemp(dir)) {
        perror("mkdtemp");
        return 1;
    }
    test_resample();
    test_routes();
    test_job_keys();
    test_runs();
    char cmd[128];
    snprintf(cmd, sizeof cmd, "rm -rf '%s'", dir);
    if (system(cmd) != 0)
        fprintf(stderr, "could not remove %s\n", dir);
    return check_done();
}
