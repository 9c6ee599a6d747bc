/* test_h5run_write.c — the HDF5 result file of a run (io/h5run_write.c).
 *
 * A small hand-made run (3 LV modes, 2 spacecraft modes, 2 bound cases,
 * one verification row) is written and read back with the HDF5 library
 * directly: every /GMSS array against the inputs it was built from (the
 * frequencies against Omega / 2 pi, the transposed Psi and Q_sl element by
 * element, the NaN padding of the worst items), the texts and the units
 * labels; a path that cannot be created is an error naming it, and leaves
 * nothing behind. */
#define _DEFAULT_SOURCE 1

#include <hdf5.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "check.h"
#include "h5run_write.h"

static char tmpdir[] = "/tmp/gmss_test_h5run_write_XXXXXX";

/* The doubles of dataset name (n at most), -1 when it cannot be read. */
static long read_doubles(hid_t f, const char *name, double *out, size_t n,
                         int *rank, hsize_t dims[3])
{
    hid_t d = H5Dopen2(f, name, H5P_DEFAULT);
    if (d < 0)
        return -1;
    hid_t sp = H5Dget_space(d);
    *rank = H5Sget_simple_extent_ndims(sp);
    long cnt = -1;
    if (*rank >= 0 && *rank <= 3) {
        H5Sget_simple_extent_dims(sp, dims, NULL);
        cnt = (long)H5Sget_simple_extent_npoints(sp);
        if ((size_t)cnt > n ||
            H5Dread(d, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT,
                    out) < 0)
            cnt = -1;
    }
    H5Sclose(sp);
    H5Dclose(d);
    return cnt;
}

/* A string attribute (fixed or variable length) into buf. */
static int read_attr(hid_t f, const char *obj, const char *attr, char *buf,
                     size_t cap)
{
    buf[0] = '\0';
    hid_t a = H5Aopen_by_name(f, obj, attr, H5P_DEFAULT, H5P_DEFAULT);
    if (a < 0)
        return -1;
    hid_t t = H5Aget_type(a);
    int ok = -1;
    if (H5Tis_variable_str(t) > 0) {
        char *s = NULL;
        hid_t m = H5Tcopy(t); /* the file's type: UTF-8, variable */
        if (H5Aread(a, m, &s) >= 0 && s) {
            snprintf(buf, cap, "%s", s);
            ok = 0;
        }
        H5free_memory(s);
        H5Tclose(m);
    } else {
        size_t n = H5Tget_size(t);
        char *s = calloc(n + 1, 1);
        hid_t m = H5Tcopy(t); /* the file's type: UTF-8, n bytes */
        if (s && H5Aread(a, m, s) >= 0) {
            snprintf(buf, cap, "%s", s);
            ok = 0;
        }
        free(s);
        H5Tclose(m);
    }
    H5Tclose(t);
    H5Aclose(a);
    return ok;
}

/* A variable-length string dataset into buf. */
static int read_text(hid_t f, const char *name, char *buf, size_t cap)
{
    buf[0] = '\0';
    hid_t d = H5Dopen2(f, name, H5P_DEFAULT);
    if (d < 0)
        return -1;
    char *s = NULL;
    hid_t t = H5Dget_type(d);
    hid_t m = H5Tcopy(t); /* the file's type: UTF-8, variable */
    H5Tclose(t);
    int ok = -1;
    if (H5Tis_variable_str(m) > 0 &&
        H5Dread(d, m, H5S_ALL, H5S_ALL, H5P_DEFAULT, &s) >= 0 && s) {
        snprintf(buf, cap, "%s", s);
        ok = 0;
    }
    H5free_memory(s);
    H5Tclose(m);
    H5Dclose(d);
    return ok;
}

int main(void)
{
    if (!mkdtemp(tmpdir)) {
        CHECK(0, "temporary directory");
        return check_done();
    }
    enum { L = 3, S = 2, NC = 2, NW = 2 };
    double Omega[L] = {0.0, 2 * M_PI * 1.5, 2 * M_PI * 7.25};
    double xi[L] = {0.01, 0.02, 0.03};
    double Psi[6 * L];
    for (int l = 0; l < L; l++)
        for (int i = 0; i < 6; i++)
            Psi[i + 6 * l] = 10.0 * l + i + 0.5;
    gm_recovery rec;
    memset(&rec, 0, sizeof rec);
    rec.L = L;
    rec.Omega = Omega;
    rec.xi = xi;
    rec.Psi = Psi;
    double A_peak[L] = {0, 3.5, 4.5}, f_peak[L] = {0, 1.6, 7.0},
           v0[L] = {0, 0.25, 0.125}, opm[L] = {1, 1.5, 1.25};
    double Q_sl[NC][S * L], Q_s[NC][S];
    gm_bound_case_diag cd[NC];
    memset(cd, 0, sizeof cd);
    for (int k = 0; k < NC; k++) {
        for (int l = 0; l < L; l++)
            for (int q = 0; q < S; q++)
                Q_sl[k][q + S * l] = 100.0 * k + 10.0 * l + q;
        Q_s[k][0] = 1.0 + k;
        Q_s[k][1] = 2.0 + k;
        cd[k].Q_sl = Q_sl[k];
        cd[k].Q_s = Q_s[k];
    }
    gm_bound_diag diag;
    memset(&diag, 0, sizeof diag);
    diag.A_peak = A_peak;
    diag.f_peak_hz = f_peak;
    diag.v0 = v0;
    diag.one_plus_Ml = opm;
    diag.ncase = NC;
    diag.cd = cd;
    double vsum[GM_H5RUN_VS_COLS] = {1, 101, 1, 12, 3, 1, 0.5, 1.5, 9.0, 1.1};
    double vworst[NW * GM_H5RUN_VW_COLS] = {3001, 0, 2, 4.0, 8.0, 0.5,
                                            NAN, NAN, NAN, NAN, NAN, NAN};
    gm_results res;
    memset(&res, 0, sizeof res);
    gm_h5run in;
    memset(&in, 0, sizeof in);
    in.rec = &rec;
    in.diag = &diag;
    in.S = S;
    in.unit_acc = "in/s^2";
    in.unit_vel = "in/s";
    in.nvs = 1;
    in.nworst = NW;
    in.vsum = vsum;
    in.vworst = vworst;
    in.job_text = "[job]\ntitle = t\n";
    in.version = "gmss 9.8.7";
    in.res = &res;

    char path[512];
    snprintf(path, sizeof path, "%s/run.h5", tmpdir);
    gm_err e;
    gm_err_clear(&e);
    int s = h5run_write(path, &in, &e);
    CHECK(s == GMSS_OK, "a small run written (%s)", e.msg);

    hid_t f = H5Fopen(path, H5F_ACC_RDONLY, H5P_DEFAULT);
    CHECK(f >= 0, "the file opens with the HDF5 library");
    if (f >= 0) {
        double v[64];
        int rank;
        hsize_t dims[3];
        long n = read_doubles(f, "/GMSS/RECOVERY/FREQUENCY", v, 64, &rank,
                              dims);
        int ok = n == L && rank == 1;
        for (int l = 0; ok && l < L; l++)
            ok = fabs(v[l] - Omega[l] / (2 * M_PI)) <= 1e-15 * (1 + v[l]);
        CHECK(ok, "FREQUENCY = Omega / 2 pi: 0, 1.5, 7.25 Hz");
        n = read_doubles(f, "/GMSS/RECOVERY/DAMPING", v, 64, &rank, dims);
        CHECK(n == L && v[0] == 0.01 && v[2] == 0.03, "DAMPING = xi");
        n = read_doubles(f, "/GMSS/RECOVERY/PSI", v, 64, &rank, dims);
        ok = n == 6 * L && rank == 2 && dims[0] == L && dims[1] == 6;
        for (int l = 0; ok && l < L; l++)
            for (int i = 0; ok && i < 6; i++)
                ok = v[(size_t)l * 6 + i] == 10.0 * l + i + 0.5;
        CHECK(ok, "PSI: L x 6, row = LV mode, column = T1..R3");
        n = read_doubles(f, "/GMSS/V0/V0", v, 64, &rank, dims);
        CHECK(n == L && v[1] == 0.25 && v[2] == 0.125, "V0");
        n = read_doubles(f, "/GMSS/V0/A_PEAK", v, 64, &rank, dims);
        CHECK(n == L && v[1] == 3.5, "A_PEAK");
        n = read_doubles(f, "/GMSS/V0/F_PEAK", v, 64, &rank, dims);
        CHECK(n == L && v[2] == 7.0, "F_PEAK");
        n = read_doubles(f, "/GMSS/BOUND/ONE_PLUS_ML", v, 64, &rank, dims);
        CHECK(n == L && v[1] == 1.5, "ONE_PLUS_ML");
        for (int k = 0; k < NC; k++) {
            char nm[64];
            snprintf(nm, sizeof nm, "/GMSS/BOUND/CASE%d/Q_SL", k + 1);
            n = read_doubles(f, nm, v, 64, &rank, dims);
            ok = n == L * S && rank == 2 && dims[0] == L && dims[1] == S;
            for (int l = 0; ok && l < L; l++)
                for (int q = 0; ok && q < S; q++)
                    ok = v[(size_t)l * S + q] == 100.0 * k + 10.0 * l + q;
            CHECK(ok, "%s: L x S, row = LV mode l, column = mode s", nm);
            snprintf(nm, sizeof nm, "/GMSS/BOUND/CASE%d/Q_S", k + 1);
            n = read_doubles(f, nm, v, 64, &rank, dims);
            CHECK(n == S && v[0] == 1.0 + k && v[1] == 2.0 + k, "%s", nm);
        }
        n = read_doubles(f, "/GMSS/VERIFY/SUMMARY", v, 64, &rank, dims);
        ok = n == GM_H5RUN_VS_COLS && rank == 2 && dims[0] == 1;
        for (int c = 0; ok && c < GM_H5RUN_VS_COLS; c++)
            ok = v[c] == vsum[c];
        CHECK(ok, "VERIFY/SUMMARY: one row of 10 columns as given");
        n = read_doubles(f, "/GMSS/VERIFY/WORST", v, 64, &rank, dims);
        ok = n == NW * GM_H5RUN_VW_COLS && rank == 3 && dims[1] == NW &&
             dims[2] == GM_H5RUN_VW_COLS && v[0] == 3001 && v[5] == 0.5;
        for (int c = GM_H5RUN_VW_COLS; ok && c < 2 * GM_H5RUN_VW_COLS; c++)
            ok = isnan(v[c]);
        CHECK(ok, "VERIFY/WORST: 1 x 2 x 6, the unused entry NaN");
        char buf[256];
        int r = read_attr(f, "/GMSS/V0/V0", "units", buf, sizeof buf);
        CHECK(r == 0 && strcmp(buf, "in/s") == 0,
              "V0 units: the velocity label (%s)", buf);
        r = read_attr(f, "/GMSS/V0/A_PEAK", "units", buf, sizeof buf);
        CHECK(r == 0 && strcmp(buf, "in/s^2") == 0,
              "A_PEAK units: the acceleration label (%s)", buf);
        r = read_text(f, "/GMSS/JOB", buf, sizeof buf);
        CHECK(r == 0 && strcmp(buf, in.job_text) == 0,
              "/GMSS/JOB: the job text");
        r = read_text(f, "/GMSS/VERSION", buf, sizeof buf);
        CHECK(r == 0 && strcmp(buf, "gmss 9.8.7") == 0, "/GMSS/VERSION (%s)",
              buf);
        CHECK(H5Lexists(f, "/GMSS/BOUND/CASE3", H5P_DEFAULT) <= 0,
              "no third case");
        H5Fclose(f);
    }
    unlink(path);

    /* no verification rows: no /GMSS/VERIFY */
    in.nvs = 0;
    in.vsum = in.vworst = NULL;
    gm_err_clear(&e);
    s = h5run_write(path, &in, &e);
    f = s ? -1 : H5Fopen(path, H5F_ACC_RDONLY, H5P_DEFAULT);
    int has_verify = f >= 0 && H5Lexists(f, "/GMSS/VERIFY", H5P_DEFAULT) > 0;
    CHECK(f >= 0 && !has_verify,
          "without verification rows: no /GMSS/VERIFY (%s)", e.msg);
    if (f >= 0)
        H5Fclose(f);
    unlink(path);

    /* a directory that does not exist: an error naming the path */
    char bad[600];
    snprintf(bad, sizeof bad, "%s/no/such/dir/run.h5", tmpdir);
    gm_err_clear(&e);
    s = h5run_write(bad, &in, &e);
    CHECK(s != GMSS_OK && strstr(e.msg, "no/such/dir") != NULL,
          "an uncreatable path: error naming it (%s)", e.msg);
    CHECK(access(bad, F_OK) != 0, "and nothing written there");
    rmdir(tmpdir);
    return check_done();
}
