/* test_cli.c — the gmss command end to end: exit statuses, output formats,
 * and the README facts of the peer files read through the command. */
#include <dirent.h>
#include <fcntl.h>
#include <math.h>
#include <signal.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/resource.h>
#include "h5msc_write.h"
#include "op2_write.h"
#include "punch_write.h"
#include "results_compare.h"
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include "check.h"
#include "detect.h"
#include <hdf5.h>
#include <pty.h>
#include "fixture_op2.h"
#include "fixture_op4.h"
#include "sample.h"

#ifndef M_PI
#define M_PI 3.14159265358979323846
#endif

static const char *exe;
static char out_[1 << 20], err_[1 << 14]; /* verify summaries are long */

/* Run `gmss ARGS` (args is a shell-quoted string), capture stdout/stderr,
 * return the exit status (or -1). */
static int run(const char *args)
{
    return check_run_cmd(exe, args, "cli", out_, sizeof out_, err_,
                         sizeof err_);
}

/* A small punch file, values chosen by hand: 2 modes, grids 10 and 20. */
static const char *const punch_text =
    "$TITLE   = CLI TEST                                                      "
    "      1\n"
    "$SUBTITLE=                                                               "
    "      2\n"
    "$LABEL   =                                                               "
    "      3\n"
    "$EIGENVECTOR                                                             "
    "      4\n"
    "$REAL OUTPUT                                                             "
    "      5\n"
    "$SUBCASE ID =           1                                                "
    "      6\n"
    "$EIGENVALUE =  3.9478418E+03  MODE =     1                               "
    "      7\n"
    "        10       G      1.000000E+00      0.000000E+00      0.000000E+00 "
    "      8\n"
    "-CONT-                  0.000000E+00      0.000000E+00      2.500000E-01 "
    "      9\n"
    "        20       G      5.000000E-01     -1.250000E-01      0.000000E+00 "
    "     10\n"
    "-CONT-                  0.000000E+00      3.000000E-03     -7.000000E-02 "
    "     11\n"
    "$TITLE   = CLI TEST                                                      "
    "     12\n"
    "$SUBTITLE=                                                               "
    "     13\n"
    "$LABEL   =                                                               "
    "     14\n"
    "$EIGENVECTOR                                                             "
    "     15\n"
    "$REAL OUTPUT                                                             "
    "     16\n"
    "$SUBCASE ID =           1                                                "
    "     17\n"
    "$EIGENVALUE =  1.5791367E+04  MODE =     2                               "
    "     18\n"
    "        10       G      0.000000E+00      1.000000E+00      0.000000E+00 "
    "     19\n"
    "-CONT-                  0.000000E+00      0.000000E+00      0.000000E+00 "
    "     20\n"
    "        20       G     -2.000000E-01      4.000000E-01      1.000000E-06 "
    "     21\n"
    "-CONT-                  6.000000E-01     -8.000000E-01      9.000000E-01 "
    "     22\n";

/* Find "key" then parse the double after it. */
static double num_after(const char *text, const char *key)
{
    const char *p = strstr(text, key);
    return p ? strtod(p + strlen(key), NULL) : NAN;
}

static void peer_checks(const char *shared)
{
    char args[2048];
    /* beam_modes_m1.op2: README facts read by pyNastran */
    snprintf(args, sizeof args, "modes '%s/peer-data/beam_modes/beam_modes_m1.op2' --csv",
             shared);
    int rc = run(args);
    CHECK(rc == 0, "gmss modes beam_modes_m1.op2 --csv exits 0 (%s)", err_);
    if (rc == 0) {
        static const double cyc[4] = {456.66034, 456.66034, 2674.5874,
                                      2674.5874};
        static const double gm[3] = {0.008719, 0.008719, 0.017141};
        const char *line = strchr(out_, '\n');
        for (int k = 0; k < 4 && line; k++) {
            int id;
            double ev, rad, c, g;
            int n = sscanf(line + 1, "%d,%lf,%lf,%lf,%lf", &id, &ev, &rad, &c,
                           &g);
            CHECK(n == 5 && id == k + 1, "row %d parses", k + 1);
            CHECK_REL(c, cyc[k], 2e-7, "beam_modes_m1 mode %d cycles", k + 1);
            if (k < 3)
                CHECK_REL(g, gm[k], 1e-3, "beam_modes_m1 mode %d genmass",
                          k + 1);
            line = strchr(line + 1, '\n');
        }
    }
    snprintf(args, sizeof args,
             "shape '%s/peer-data/beam_modes/beam_modes_m1.op2' --mode 1 --grid 7",
             shared);
    rc = run(args);
    CHECK(rc == 0, "gmss shape beam_modes_m1.op2 --mode 1 --grid 7 (%s)", err_);
    if (rc == 0) {
        static const double want[6] = {6.744972e-17, 6.822230e-02,
                                       4.572994e-01, 3.267388e-16,
                                       -1.231883e-01, 1.837788e-02};
        static const char *const names[6] = {"T1 ", "T2 ", "T3 ",
                                             "R1 ", "R2 ", "R3 "};
        for (int c = 0; c < 6; c++)
            CHECK_REL(num_after(out_, names[c]), want[c], 1e-6,
                      "beam_modes_m1 grid 7 mode 1 %s", names[c]);
    }
    snprintf(args, sizeof args, "info '%s/peer-data/elements/modes_elements.op2'",
             shared);
    rc = run(args);
    CHECK(rc == 0, "gmss info modes_elements.op2 exits 0 (%s)", err_);
    CHECK(strstr(out_, "format: op2") != NULL, "info says op2");
    CHECK(strstr(out_, "LAMA") != NULL, "info lists the LAMA table");

    CHECK(strstr(out_, "OEF1X") && strstr(out_, "CBAR"),
          "info lists OEF1X CBAR element results");
    CHECK(strstr(out_, "42 points") != NULL, "42 points in the subcase");
}

/* ======================================================================
 * Issue #5 block: gmss srs -- the standalone SRS of a time-history CSV
 * against SDOF closed forms, its bad inputs, and the JOB form on the
 * sample against an independent integrator (RK4 on the piecewise-linear
 * input) and an independent 1 + M_l from the written tables -- and the
 * bad-job-file catalogue run through the command (missing input, unknown
 * key, wrong type, contradictory options, missing / file output folder,
 * no write permission, disk full), each leaving no partial output.
 * ====================================================================== */

/* A small CSV reader for the checks: '#' comments, a header, numbers.
 * Returns the number of rows (data[row*ncol + col], malloc'd), -1 on
 * error; names (optional) receives up to 64 column names. */
static int srs_csv_load(const char *path, int *ncol, double **data,
                        char names[][32])
{
    FILE *f = fopen(path, "r");
    if (!f)
        return -1;
    static char line[1 << 16];
    int nc = 0, nr = 0, cap = 0;
    double *d = NULL;
    while (fgets(line, sizeof line, f)) {
        if (line[0] == '#' || line[0] == '\n')
            continue;
        if (nc == 0) {
            char *tok = strtok(line, ",\n");
            while (tok) {
                if (names && nc < 64)
                    snprintf(names[nc], 32, "%s", tok);
                nc++;
                tok = strtok(NULL, ",\n");
            }
            continue;
        }
        if ((nr + 1) * nc > cap) {
            cap = 2 * (nr + 1) * nc;
            double *p2 = realloc(d, (size_t)cap * sizeof *d);
            if (!p2) {
                free(d);
                fclose(f);
                return -1;
            }
            d = p2;
        }
        char *q = line;
        for (int c = 0; c < nc; c++) {
            d[(size_t)nr * nc + c] = strtod(q, &q);
            if (*q == ',')
                q++;
        }
        nr++;
    }
    fclose(f);
    *ncol = nc;
    *data = d;
    return nr;
}

/* SDOF closed forms from rest, z'' + 2 xi w z' + w^2 z = -u'':
 *   step u'' = A:   z = -(A/w^2) [1 - e^{-xi w t}(cos wd t + (xi w/wd) sin wd t)]
 *                   z' = -(A/wd) e^{-xi w t} sin wd t
 *   ramp u'' = r t: z = -(r/w^2)(t - 2 xi/w) + e^{-xi w t}(C1 cos + C2 sin),
 *                   C1 = -2 xi r/w^3, C2 = r (1 - 2 xi^2)/(w^2 wd).
 * Returns max over t_k = k dt, k < n, of |z| (kind 0), w^2 |z| (1) or
 * |2 xi w z' + w^2 z| (2: the absolute acceleration). */
static double srs_closed(int ramp, double amp, double f_hz, double xi,
                         double dt, int n, int kind)
{
    double w = 2 * M_PI * f_hz, wd = w * sqrt(1 - xi * xi), best = 0;
    double C1 = -2 * xi * amp / (w * w * w);
    double C2 = amp * (1 - 2 * xi * xi) / (w * w * wd);
    for (int k = 0; k < n; k++) {
        double t = k * dt, ex = exp(-xi * w * t);
        double c = cos(wd * t), sn = sin(wd * t), z, zd;
        if (!ramp) {
            z = -(amp / (w * w)) * (1 - ex * (c + xi * w / wd * sn));
            zd = -(amp / wd) * ex * sn;
        } else {
            z = -(amp / (w * w)) * (t - 2 * xi / w) + ex * (C1 * c + C2 * sn);
            zd = -amp / (w * w) + ex * ((-xi * w * C1 + wd * C2) * c +
                                         (-xi * w * C2 - wd * C1) * sn);
        }
        double v = kind == 0   ? fabs(z)
                   : kind == 1 ? w * w * fabs(z)
                               : fabs(2 * xi * w * zd + w * w * z);
        if (v > best)
            best = v;
    }
    return best;
}

/* Sine dwell from rest, u'' = A sin(W t): the full closed-form solution
 * (steady state X sin + Y cos, plus the free decay that starts it at
 * rest), the same maxima over t_k = k dt as srs_closed. */
static double srs_sine(double amp, double W, double f_hz, double xi,
                       double dt, int n, int kind)
{
    double w = 2 * M_PI * f_hz, wd = w * sqrt(1 - xi * xi), best = 0;
    double D = (w * w - W * W) * (w * w - W * W) +
               (2 * xi * w * W) * (2 * xi * w * W);
    double X = -amp * (w * w - W * W) / D, Y = amp * 2 * xi * w * W / D;
    double C1 = -Y, C2 = (xi * w * C1 - X * W) / wd;
    for (int k = 0; k < n; k++) {
        double t = k * dt, ex = exp(-xi * w * t);
        double c = cos(wd * t), sn = sin(wd * t);
        double z = X * sin(W * t) + Y * cos(W * t) + ex * (C1 * c + C2 * sn);
        double zd = X * W * cos(W * t) - Y * W * sin(W * t) +
                    ex * ((-xi * w * C1 + wd * C2) * c +
                          (-xi * w * C2 - wd * C1) * sn);
        double v = kind == 0   ? fabs(z)
                   : kind == 1 ? w * w * fabs(z)
                               : fabs(2 * xi * w * zd + w * w * z);
        if (v > best)
            best = v;
    }
    return best;
}

/* Independent reference for the JOB form: classical RK4 with m substeps
 * per sample on the piecewise-linear interpolant of a[0..n) followed by
 * npad zeros; pseudo-acceleration w^2 max_k |z_k| over the n + npad
 * sample instants. */
static double srs_rk4(const double *a, int n, int npad, double dt,
                      double f_hz, double xi, int m)
{
    double w = 2 * M_PI * f_hz, z = 0, v = 0, best = 0, h = dt / m;
    for (int k = 0; k + 1 < n + npad; k++) {
        double a0 = k < n ? a[k] : 0, a1 = k + 1 < n ? a[k + 1] : 0;
        for (int j = 0; j < m; j++) {
            double s0 = (double)j / m, s1 = (j + 0.5) / m, s2 = (j + 1.0) / m;
            double u0 = a0 + (a1 - a0) * s0, u1 = a0 + (a1 - a0) * s1,
                   u2 = a0 + (a1 - a0) * s2;
#define SRS_ACC(zz, vv, uu) (-(uu) - 2 * xi * w * (vv) - w * w * (zz))
            double k1z = v, k1v = SRS_ACC(z, v, u0);
            double k2z = v + 0.5 * h * k1v,
                   k2v = SRS_ACC(z + 0.5 * h * k1z, v + 0.5 * h * k1v, u1);
            double k3z = v + 0.5 * h * k2v,
                   k3v = SRS_ACC(z + 0.5 * h * k2z, v + 0.5 * h * k2v, u1);
            double k4z = v + h * k3v,
                   k4v = SRS_ACC(z + h * k3z, v + h * k3v, u2);
#undef SRS_ACC
            z += h / 6 * (k1z + 2 * k2z + 2 * k3z + k4z);
            v += h / 6 * (k1v + 2 * k2v + 2 * k3v + k4v);
        }
        if (fabs(z) > best)
            best = fabs(z);
    }
    return w * w * best;
}

static int srs_file_exists(const char *p) { return access(p, F_OK) == 0; }

/* exit status of the last run(), taken before a CHECK formats its text
 * (so the text shows this run's stderr, not the previous one's) */
static int srs_rc_;

/* The standalone form: closed forms, grids, options, bad inputs. */
static void srs_standalone_checks(void)
{
    char dir[] = "/tmp/gmss_srs_XXXXXX";
    CHECK(mkdtemp(dir) != NULL, "srs scratch dir");
    char hist[600], out[600], args[2048];
    snprintf(hist, sizeof hist, "%s/hist.csv", dir);
    snprintf(out, sizeof out, "%s/srs.csv", dir);
    /* a step of 2.5 and a ramp of 40 t, dt = 1 ms, 3 s */
    const double dt = 1e-3, A = 2.5, r = 40;
    const int n = 3001;
    FILE *f = fopen(hist, "w");
    fprintf(f, "# test history\ntime,step,ramp\n");
    for (int k = 0; k < n; k++)
        fprintf(f, "%.17g,%.17g,%.17g\n", k * dt, A, r * k * dt);
    fclose(f);
    static const char *const tname[3] = {"rel", "pseudo", "abs"};
    for (int kind = 0; kind < 3; kind++) {
        const double xi = kind == 2 ? 0.05 : 0.03;
        snprintf(args, sizeof args,
                 "srs --input '%s' --type %s --damping %.17g --fmin 3 "
                 "--fmax 70 --n 7 --output '%s' --force",
                 hist, tname[kind], xi, out);
        int rc = run(args);
        CHECK(rc == 0 && strstr(out_, "srs.csv"), "srs --type %s exits 0 "
              "and names the output (%s)", tname[kind], err_);
        int nc = 0;
        double *d = NULL;
        char names[64][32];
        int nr = srs_csv_load(out, &nc, &d, names);
        CHECK(nr == 7 && nc == 3 && strcmp(names[0], "freq_hz") == 0 &&
                  strcmp(names[1], "step") == 0 &&
                  strcmp(names[2], "ramp") == 0,
              "srs %s: 7 rows, columns freq_hz,step,ramp (%d x %d)",
              tname[kind], nr, nc);
        double worst = 0;
        for (int j = 0; nr == 7 && nc == 3 && j < 7; j++) {
            double fr = d[j * 3];
            double want_f = 3 * pow(70.0 / 3, j / 6.0);
            if (fabs(fr - want_f) > 1e-12 * want_f)
                worst = 1;
            for (int c = 0; c < 2; c++) {
                double ref = srs_closed(c, c ? r : A, fr, xi, dt, n, kind);
                double rel = fabs(d[j * 3 + 1 + c] - ref) / ref;
                if (rel > worst)
                    worst = rel;
            }
        }
        CHECK(nr == 7 && worst <= 1e-6,
              "srs %s: 7 frequencies x {step, ramp} match the SDOF closed "
              "forms at the sample instants within 1e-6 (worst %.3g)",
              tname[kind], worst);
        free(d);
    }
    /* a sine dwell: 1.5 sin(2 pi 10 t) for 1 s at 10 000 samples per
       cycle (the linear interpolation between samples moves the input by
       at most A (W dt)^2 / 8 = 7e-8 A), oscillators at and around 10 Hz */
    {
        char sp[600];
        snprintf(sp, sizeof sp, "%s/sine.csv", dir);
        const double sdt = 1e-5, W = 2 * M_PI * 10, As = 1.5;
        const int ns = 100001;
        FILE *sf = fopen(sp, "w");
        fprintf(sf, "time,dwell\n");
        for (int k = 0; k < ns; k++)
            fprintf(sf, "%.17g,%.17g\n", k * sdt, As * sin(W * k * sdt));
        fclose(sf);
        for (int kind = 0; kind < 3; kind += 2) {
            snprintf(args, sizeof args,
                     "srs --input '%s' --type %s --q 25 --fmin 5 --fmax 20 "
                     "--n 5 --output '%s' --force", sp, tname[kind], out);
            int rc = run(args);
            int nc = 0;
            double *d = NULL;
            int nr = srs_csv_load(out, &nc, &d, NULL);
            double worst = 0, at10 = 0, ref10 = 0;
            for (int j = 0; rc == 0 && nr == 5 && nc == 2 && j < 5; j++) {
                double ref = srs_sine(As, W, d[j * 2], 0.02, sdt, ns, kind);
                worst = fmax(worst, fabs(d[j * 2 + 1] - ref) / ref);
                if (j == 2)
                    at10 = d[j * 2 + 1], ref10 = ref;
            }
            CHECK(rc == 0 && nr == 5 && worst <= 1e-6,
                  "srs %s of a 10 Hz sine dwell at 5 .. 20 Hz (Q = 25) vs "
                  "the closed-form solution from rest within 1e-6 (worst "
                  "%.3g; at 10 Hz %.6g, ref %.6g)",
                  tname[kind], worst, at10, ref10);
            free(d);
        }
        unlink(sp);
    }
    /* --q Q is --damping 1/(2Q); --octave K is fmin 2^(k/K) */
    {
        char o2[600];
        snprintf(o2, sizeof o2, "%s/q.csv", dir);
        snprintf(args, sizeof args, "srs --input '%s' --q 10 --fmin 2 "
                 "--fmax 64 --octave 3 --output '%s'", hist, o2);
        srs_rc_ = run(args);
        CHECK(srs_rc_ == 0, "srs --q 10 --octave 3 (%s)", err_);
        snprintf(args, sizeof args, "srs --input '%s' --damping 0.05 --fmin 2 "
                 "--fmax 64 --octave 3 --output '%s'", hist, out);
        /* out exists from above: refused without --force, left as it was */
        srs_rc_ = run(args);
        CHECK(srs_rc_ == 1 && strstr(err_, "exists"),
              "srs refuses to replace an output without --force: %s", err_);
        snprintf(args, sizeof args, "srs --input '%s' --damping 0.05 --fmin 2 "
                 "--fmax 64 --octave 3 --force --output '%s'", hist, out);
        srs_rc_ = run(args);
        CHECK(srs_rc_ == 0, "srs --damping 0.05 --force (%s)", err_);
        int n1, n2, c1, c2;
        double *d1 = NULL, *d2 = NULL;
        n1 = srs_csv_load(o2, &c1, &d1, NULL);
        n2 = srs_csv_load(out, &c2, &d2, NULL);
        int same = n1 == 16 && n2 == 16 && c1 == 3 && c2 == 3;
        for (int j = 0; same && j < 16 * 3; j++)
            same = d1[j] == d2[j];
        CHECK(same, "--q 10 gives the spectra of --damping 0.05; 1/3 octave "
              "2..64 Hz has 16 frequencies (%d)", n1);
        double worst = 0;
        for (int j = 0; n1 == 16 && j < 16; j++) {
            double want_f = 2 * exp2(j / 3.0);
            worst = fmax(worst, fabs(d1[j * 3] - want_f) / want_f);
            double ref = srs_closed(0, A, d1[j * 3], 0.05, dt, n, 1);
            worst = fmax(worst, fabs(d1[j * 3 + 1] - ref) / ref);
        }
        CHECK(n1 == 16 && worst <= 1e-6, "octave grid fmin 2^(k/3) and its "
              "step spectrum vs the closed form (worst %.3g)", worst);
        /* --pad: ceil(1/(fmin dt)) zeros; peaks over more instants */
        char o3[600];
        snprintf(o3, sizeof o3, "%s/pad.csv", dir);
        snprintf(args, sizeof args, "srs --input '%s' --q 10 --fmin 2 "
                 "--fmax 64 --octave 3 --pad --output '%s'", hist, o3);
        srs_rc_ = run(args);
        CHECK(srs_rc_ == 0, "srs --pad (%s)", err_);
        double *d3 = NULL;
        int c3, n3 = srs_csv_load(o3, &c3, &d3, NULL);
        FILE *pf = fopen(o3, "r");
        char head[512] = "";
        if (pf) {
            while (fgets(head, sizeof head, pf) && !strstr(head, "padding"))
                ;
            fclose(pf);
        }
        CHECK(strstr(head, "+ 500 zero samples of padding") != NULL,
              "--pad appends one period of 2 Hz = 500 samples: %s", head);
        int ge = n3 == 16 && n1 == 16;
        for (int j = 0; ge && j < 16 * 3; j++)
            ge = d3[j] >= d1[j];
        CHECK(ge, "padded spectra >= unpadded (a superset of instants)");
        free(d1);
        free(d2);
        free(d3);
        unlink(o2);
        unlink(o3);
    }
    /* bad inputs: exit 1, file + line + column named, no output left */
    static const struct {
        const char *text, *want1, *want2;
    } bad[] = {
        {"time,a,b\n0,1,2\n0.001,nan,2\n", "line 3, column 2 ('a')", "NaN"},
        {"time,a\n0,1\n0.001,2\n0.003,3\n0.004,3\n", "line 4", "step"},
        {"# only time\ntime\n0\n0.001\n", "line 2", "column 2 missing"},
        {"time,a,b\n0,1,2\n0.001,2\n", "line 3", "2 cells"},
        {"t,a\n0,1\n0.001,2\n", "column 1 ('t')", "must be 'time'"},
        {"time,a\n0,1\n", "1 row", "at least 2"},
    };
    for (size_t i = 0; i < sizeof bad / sizeof bad[0]; i++) {
        char bp[600], bo[600], part[700];
        snprintf(bp, sizeof bp, "%s/bad%zu.csv", dir, i);
        snprintf(bo, sizeof bo, "%s/badout%zu.csv", dir, i);
        snprintf(part, sizeof part, "%s.part", bo);
        FILE *bf = fopen(bp, "w");
        fputs(bad[i].text, bf);
        fclose(bf);
        snprintf(args, sizeof args, "srs --input '%s' --fmin 1 --fmax 10 "
                 "--output '%s'", bp, bo);
        int rc = run(args);
        CHECK(rc == 1 && strstr(err_, bp) && strstr(err_, bad[i].want1) &&
                  strstr(err_, bad[i].want2) && !srs_file_exists(bo) &&
                  !srs_file_exists(part),
              "srs bad input %zu: exit 1, '%s' ... '%s' named, no output: %s",
              i, bad[i].want1, bad[i].want2, err_);
        unlink(bp);
    }
    snprintf(args, sizeof args, "srs --input '%s/none.csv' --fmin 1 --fmax 10 "
             "--output '%s/x.csv'", dir, dir);
    srs_rc_ = run(args);
    CHECK(srs_rc_ == 1 && strstr(err_, "none.csv"),
          "srs: a missing input is named: %s", err_);
    snprintf(args, sizeof args, "srs --input '%s' --fmin 1 --fmax 10 "
             "--output '%s/nodir/x.csv'", hist, dir);
    srs_rc_ = run(args);
    CHECK(srs_rc_ == 1 && strstr(err_, "nodir"),
          "srs: an output in a missing folder is named: %s", err_);
    /* usage errors: exit 2 */
    snprintf(args, sizeof args, "srs --input '%s' --damping 0.05 --q 10 "
             "--fmin 1 --fmax 10 --output '%s/u.csv'", hist, dir);
    srs_rc_ = run(args);
    CHECK(srs_rc_ == 2 && strstr(err_, "not both"),
          "--damping with --q: exit 2: %s", err_);
    snprintf(args, sizeof args, "srs --input '%s' --n 5 --octave 3 --fmin 1 "
             "--fmax 10 --output '%s/u.csv'", hist, dir);
    srs_rc_ = run(args);
    CHECK(srs_rc_ == 2, "--n with --octave: exit 2");
    snprintf(args, sizeof args, "srs --input '%s' --output '%s/u.csv'", hist,
             dir);
    srs_rc_ = run(args);
    CHECK(srs_rc_ == 2 && strstr(err_, "--fmin"),
          "no --fmin/--fmax: exit 2: %s", err_);
    snprintf(args, sizeof args, "srs --input '%s' --type velocity --fmin 1 "
             "--fmax 10 --output '%s/u.csv'", hist, dir);
    srs_rc_ = run(args);
    CHECK(srs_rc_ == 2 && strstr(err_, "velocity"),
          "unknown --type: exit 2, named: %s", err_);
    snprintf(args, sizeof args, "srs --input '%s' --damping 1.2 --fmin 1 "
             "--fmax 10 --output '%s/u.csv'", hist, dir);
    srs_rc_ = run(args);
    CHECK(srs_rc_ == 2, "--damping 1.2: exit 2");
    snprintf(args, sizeof args, "srs --input '%s' --fmin 10 --fmax 1 "
             "--output '%s/u.csv'", hist, dir);
    srs_rc_ = run(args);
    CHECK(srs_rc_ == 1 && strstr(err_, "fmin"),
          "fmin > fmax: exit 1, named: %s", err_);
    CHECK(!srs_file_exists(dir) || (unlink(hist), unlink(out), rmdir(dir) == 0),
          "srs scratch dir removed");
    srs_rc_ = run("help srs");
    CHECK(srs_rc_ == 0 && strstr(out_, "--octave") &&
              strstr(out_, "v0"),
          "gmss help srs explains both forms");
}

/* The JOB form on the demo's files (ddir holds a finished demo). */
static void srs_job_checks(const char *ddir)
{
    char args[2048], pv[700], pc[700], pq[700], pr[700];
    snprintf(args, sizeof args, "srs '%s/sample.ini'", ddir);
    int rc = run(args);
    snprintf(pv, sizeof pv, "%s/./gmss_sample_thrust_v0.csv", ddir);
    snprintf(pc, sizeof pc, "%s/./gmss_sample_thrust_srs.csv", ddir);
    CHECK(rc == 0 && strstr(out_, "v0 per LV mode: ") && strstr(out_, pv) &&
              strstr(out_, pc) && !strstr(out_, "\"cases\"") &&
              !strstr(out_, "\"outputs\""),
          "gmss srs JOB: exit 0, names both files, no bounds or result "
          "files (%s)", err_);
    snprintf(args, sizeof args, "srs '%s/sample.ini' --json", ddir);
    rc = run(args);
    CHECK(rc == 0 && out_[0] == '{' && strstr(out_, "\"srs\":{") &&
              strstr(out_, "\"elastic\":90"),
          "gmss srs JOB --json: the srs summary, 90 elastic LV modes");
    snprintf(pq, sizeof pq, "%s/gmss_sample_thrust_qddot.csv", ddir);
    snprintf(pr, sizeof pr, "%s/gmss_sample_recovered_modes.csv", ddir);
    int cv, cc, cq, cr, cs, cm, cd;
    double *v = NULL, *c = NULL, *q = NULL, *rm = NULL, *sc = NULL,
           *sm = NULL, *dm = NULL;
    char vn[64][32], rn[64][32], sn[64][32];
    int nv = srs_csv_load(pv, &cv, &v, vn);
    int nc = srs_csv_load(pc, &cc, &c, NULL);
    int nq = srs_csv_load(pq, &cq, &q, NULL);
    int nr = srs_csv_load(pr, &cr, &rm, rn);
    char p2[700];
    snprintf(p2, sizeof p2, "%s/newsc_modes.csv", ddir);
    int ns = srs_csv_load(p2, &cs, &sc, sn);
    snprintf(p2, sizeof p2, "%s/newsc_rigid_mass.csv", ddir);
    int nm = srs_csv_load(p2, &cm, &sm, NULL);
    snprintf(p2, sizeof p2, "%s/dummy_rigid_mass.csv", ddir);
    int nd = srs_csv_load(p2, &cd, &dm, NULL);
    static const char *const vhead[11] = {
        "mode", "freq_hz", "rigid", "one_plus_M_l", "omega1_hz", "xi1",
        "srs_damping", "A_peak", "f_peak_hz", "omega1_v0", "v0"};
    int head_ok = nv == 96 && cv == 11;
    for (int j = 0; head_ok && j < 11; j++)
        head_ok = strcmp(vn[j], vhead[j]) == 0;
    CHECK(head_ok, "v0 CSV: 96 LV modes, the documented 11 columns");
    CHECK(nc == 90 * 50 && cc == 3, "SRS curves: 90 elastic modes x 50 "
          "points, 3 columns (%d x %d)", nc, cc);
    int ok_in = nq == 5001 && cq == 97 && nr == 96 && cr == 9 && ns == 60 &&
                cs >= 10 && nm == 6 && cm == 6 && nd == 6 && cd == 6;
    CHECK(ok_in, "the job's written tables read back (qddot %d x %d, "
          "recovered %d, spacecraft %d, masses %d %d)", nq, cq, nr, ns, nm,
          nd);
    if (head_ok && nc == 4500 && ok_in) {
        int nrig = 0;
        for (int l = 0; l < 96; l++)
            nrig += v[l * 11 + 2] == 1;
        CHECK(nrig == 6, "6 rigid-body LV modes (%d)", nrig);
        /* 1 + M_l = 1 + Psi^T (M_ii - sum_s m_s m_s^T - M0) Psi from the
           written tables (M0 = the dummy's rigid mass: m0 = dummy) */
        int jm = -1;
        for (int j = 0; j < cs; j++)
            if (strcmp(sn[j], "m_T1") == 0)
                jm = j;
        double dM[36];
        for (int a = 0; a < 6; a++)
            for (int b = 0; b < 6; b++) {
                double x = sm[a * 6 + b] - dm[a * 6 + b];
                for (int s2 = 0; jm >= 0 && s2 < 60; s2++)
                    x -= sc[s2 * cs + jm + a] * sc[s2 * cs + jm + b];
                dM[a * 6 + b] = x;
            }
        double worst_m = 0;
        for (int l = 0; l < 96; l++) {
            const double *P = rm + l * 9 + 3;
            double Ml = 0;
            for (int a = 0; a < 6; a++)
                for (int b = 0; b < 6; b++)
                    Ml += P[a] * dM[a * 6 + b] * P[b];
            worst_m = fmax(worst_m,
                           fabs(v[l * 11 + 3] - (1 + Ml)) / (1 + Ml));
        }
        CHECK(jm >= 0 && worst_m < 1e-6, "1 + M_l of all 96 LV modes vs "
              "Psi^T (M_res - M0) Psi from the written tables (worst %.3g)",
              worst_m);
        /* three elastic modes: the first, the one of the largest A_peak,
           the last; curve points and the peak vs RK4 (20 substeps) */
        int lmax = 6;
        for (int l = 6; l < 96; l++)
            if (v[l * 11 + 7] > v[lmax * 11 + 7])
                lmax = l;
        int pick[3] = {6, lmax, 95};
        double *h = malloc(5001 * sizeof *h);
        double dtq = q[97] - q[0];
        double worst = 0, worst_v0 = 0;
        int above = 1;
        for (int i = 0; h && i < 3; i++) {
            int l = pick[i];
            for (int k = 0; k < 5001; k++)
                h[k] = q[k * 97 + 1 + l];
            double xi = v[l * 11 + 6];
            const double *cur = NULL;
            for (int j = 0; j < 4500 && !cur; j++)
                if ((int)c[j * 3] == l + 1)
                    cur = c + j * 3;
            if (!cur) {
                worst = 1;
                continue;
            }
            double flo = cur[1];
            int npad = (int)ceil(1 / (flo * dtq) - 1e-9);
            double cmax = 0;
            for (int j = 0; j < 50; j++)
                cmax = fmax(cmax, cur[j * 3 + 2]);
            above = above && v[l * 11 + 7] >= cmax;
            static const int pts[3] = {0, 24, 49};
            for (int k = 0; k < 3; k++) {
                double ref = srs_rk4(h, 5001, npad, dtq, cur[pts[k] * 3 + 1],
                                     xi, 20);
                worst = fmax(worst, fabs(cur[pts[k] * 3 + 2] - ref) / ref);
            }
            /* the refined peak: bound_v0_peak pads from its last bracket's
               lower end, within 1e-3 of f_peak; one period of f_peak/1.001
               rounds to the same or one more sample: take the larger */
            double fp = v[l * 11 + 8];
            int np2 = (int)ceil(1 / (fp / 1.01 * dtq));
            double Aref = srs_rk4(h, 5001, np2, dtq, fp, xi, 20);
            worst = fmax(worst, fabs(v[l * 11 + 7] - Aref) / Aref);
            /* v0 [R-29] from the independent A, 1 + M_l and the recovered
               frequency and damping */
            double opm = v[l * 11 + 3];
            double Om = 2 * M_PI * rm[l * 9 + 1], xil = rm[l * 9 + 2];
            double w1 = Om / sqrt(opm), xi1 = xil / sqrt(opm);
            double v0 = 2.71828182845904523536 * (xi1 + xi) * Aref / w1;
            worst_v0 = fmax(worst_v0, fabs(v[l * 11 + 10] - v0) / v0);
        }
        free(h);
        CHECK(worst <= 1e-6, "SRS curve points and A_peak of LV modes %d, "
              "%d, 96 vs an RK4 integration of the written Qdd_l (worst "
              "%.3g)", pick[0] + 1, pick[1] + 1, worst);
        CHECK(above, "A_peak (refined) >= every coarse curve point");
        CHECK(worst_v0 <= 1e-6, "v0 = e (xi1 + xi) A_peak / omega1 [R-29] "
              "with omega1, xi1 from 1 + M_l (worst %.3g)", worst_v0);
    }
    free(v);
    free(c);
    free(q);
    free(rm);
    free(sc);
    free(sm);
    free(dm);
}
/* ---- bad job files: clear errors, no partial outputs (issue #5) -------- */

/* `gmss ARGS` in a child with a file-size limit (bytes, 0 = none; SIGXFSZ
 * ignored, so write() fails with EFBIG as on a full disk) and optionally
 * as the unprivileged user 65534 (then the child exits 99 when setuid is
 * not permitted).  stdout / stderr land in out_ / err_; returns the exit
 * status, or -1. */
static int run_limited(const char *args, long fsize, int as_nobody)
{
    char cmd[4096], op[64], ep[64];
    snprintf(op, sizeof op, "/tmp/gmss_cli_lout_%d", (int)getpid());
    snprintf(ep, sizeof ep, "/tmp/gmss_cli_lerr_%d", (int)getpid());
    snprintf(cmd, sizeof cmd, "'%s' %s </dev/null", exe, args);
    fflush(stdout);
    pid_t pid = fork();
    if (pid == 0) {
        int fo = open(op, O_WRONLY | O_CREAT | O_TRUNC, 0644);
        int fe = open(ep, O_WRONLY | O_CREAT | O_TRUNC, 0644);
        if (fo < 0 || fe < 0)
            _exit(98);
        dup2(fo, 1);
        dup2(fe, 2);
        signal(SIGXFSZ, SIG_IGN);
        if (fsize > 0) {
            struct rlimit rl = {(rlim_t)fsize, (rlim_t)fsize};
            if (setrlimit(RLIMIT_FSIZE, &rl) != 0)
                _exit(97);
        }
        if (as_nobody && (setgid(65534) != 0 || setuid(65534) != 0))
            _exit(99);
        execl("/bin/sh", "sh", "-c", cmd, (char *)NULL);
        _exit(127);
    }
    int stt = 0;
    if (pid < 0 || waitpid(pid, &stt, 0) != pid)
        return -1;
    out_[0] = err_[0] = '\0';
    FILE *f = fopen(op, "r");
    if (f) {
        size_t n = fread(out_, 1, sizeof out_ - 1, f);
        out_[n] = '\0';
        fclose(f);
    }
    f = fopen(ep, "r");
    if (f) {
        size_t n = fread(err_, 1, sizeof err_ - 1, f);
        err_[n] = '\0';
        fclose(f);
    }
    unlink(op);
    unlink(ep);
    return WIFEXITED(stt) ? WEXITSTATUS(stt) : -1;
}

/* Entries of a directory (without . and ..), names into list (may be
 * NULL, cap bytes); -1 when it cannot be read. */
static int dir_entries(const char *dir, char *list, size_t cap)
{
    DIR *d = opendir(dir);
    if (!d)
        return -1;
    int n = 0;
    if (list && cap)
        list[0] = '\0';
    struct dirent *de;
    while ((de = readdir(d)))
        if (strcmp(de->d_name, ".") && strcmp(de->d_name, "..")) {
            n++;
            if (list && strlen(list) + strlen(de->d_name) + 2 < cap) {
                strcat(list, de->d_name);
                strcat(list, " ");
            }
        }
    closedir(d);
    return n;
}

/* Empty directory dir of everything in it (files only). */
static void dir_clear(const char *dir)
{
    DIR *d = opendir(dir);
    if (!d)
        return;
    struct dirent *de;
    char p[1200];
    while ((de = readdir(d)))
        if (strcmp(de->d_name, ".") && strcmp(de->d_name, "..")) {
            snprintf(p, sizeof p, "%s/%s", dir, de->d_name);
            unlink(p);
        }
    closedir(d);
}

/* The demo's sample.ini with `from` replaced by `to` (first occurrence),
 * outputs into the subdirectory `bad` (force = no), written as
 * ddir/name. */
static int write_bad_job(const char *ddir, const char *name,
                         const char *from, const char *to)
{
    char p[700];
    /* the seed's job (samples/sample_seed.ini: it names the form, the
       rules and the tuning these variants replace) */
    snprintf(p, sizeof p, "%s/sample_seed.ini", ddir);
    FILE *f = fopen(p, "r");
    if (!f)
        return -1;
    static char text[1 << 15], work[1 << 15];
    size_t n = fread(text, 1, sizeof text - 1, f);
    text[n] = '\0';
    fclose(f);
    static const char *const sub[3][2] = {{"\ndir = .\n", "\ndir = bad\n"},
                                          {"\nforce = yes\n",
                                           "\nforce = no\n"},
                                          {NULL, NULL}};
    for (int k = 0; k < 3; k++) {
        const char *a = k < 2 ? sub[k][0] : from;
        const char *b = k < 2 ? sub[k][1] : to;
        if (!a)
            continue;
        char *q = strstr(text, a);
        if (!q)
            return -1;
        snprintf(work, sizeof work, "%.*s%s%s", (int)(q - text), text, b,
                 q + strlen(a));
        memcpy(text, work, strlen(work) + 1);
    }
    snprintf(p, sizeof p, "%s/%s", ddir, name);
    f = fopen(p, "w");
    if (!f)
        return -1;
    fputs(text, f);
    fclose(f);
    return 0;
}

/* 1 when the file path holds exactly the bytes want. */
static int file_is(const char *path, const char *want)
{
    FILE *f = fopen(path, "rb");
    if (!f)
        return 0;
    static char buf[4096];
    size_t n = fread(buf, 1, sizeof buf, f);
    fclose(f);
    return n == strlen(want) && memcmp(buf, want, n) == 0;
}

/* Issue #5: a run's outputs appear together or not at all.  The sample job
 * with force = yes into bad/, where gmss_sample.op2 and
 * gmss_sample_recovered_modes.csv exist with other contents and
 * gmss_sample.html is a directory: every output is written, and the last
 * one cannot go onto its name.  Afterwards the two old files hold their
 * bytes, no other output of the run (h5, pch, qddot CSV) and no temporary
 * exists.  Then, the directory gone, the same job writes all six. */
static void all_or_nothing_checks(const char *ddir, const char *bad)
{
    static const char old_op2[] = "not an OP2: the file before the run\n";
    static const char old_csv[] = "# the recovered modes before the run\n";
    char args[2048], list[1024], p_op2[800], p_csv[800], p_html[800];
    snprintf(p_op2, sizeof p_op2, "%s/gmss_sample.op2", bad);
    snprintf(p_csv, sizeof p_csv, "%s/gmss_sample_recovered_modes.csv", bad);
    snprintf(p_html, sizeof p_html, "%s/gmss_sample.html", bad);
    dir_clear(bad);
    FILE *f = fopen(p_op2, "wb");
    if (f) {
        fputs(old_op2, f);
        fclose(f);
    }
    f = fopen(p_csv, "wb");
    if (f) {
        fputs(old_csv, f);
        fclose(f);
    }
    CHECK(mkdir(p_html, 0755) == 0, "the HTML output's name is a directory");
    int w = write_bad_job(ddir, "latejob.ini", "\nforce = no\n",
                          "\nforce = yes\n");
    snprintf(args, sizeof args, "run '%s/latejob.ini'", ddir);
    int rc = w == 0 ? run(args) : -2;
    int ne = dir_entries(bad, list, sizeof list);
    struct stat sb;
    /* issue #21: a directory (or link) at an output name is refused
       before the run's work, not found after it */
    CHECK(rc == 1 && strstr(err_, "gmss_sample.html is a directory: cannot "
                            "replace it with the output") &&
              !strstr(err_, "none of this run's outputs"),
          "the HTML name is a directory: refused before any work, exit %d, "
          "named: %s", rc, err_);
    CHECK(ne == 3 && file_is(p_op2, old_op2) && file_is(p_csv, old_csv) &&
              stat(p_html, &sb) == 0 && S_ISDIR(sb.st_mode),
          "the HTML name is a directory: the pre-existing OP2 and CSV "
          "unchanged byte for byte, no other output or temporary (%d "
          "entries: %s)", ne, list);
    rmdir(p_html);
    /* force = no: an existing CSV side output is refused before any work
       (no recovery, no bounds: their log lines are absent) */
    {
        char p_q[800], a2[2048];
        snprintf(p_q, sizeof p_q, "%s/gmss_sample_thrust_qddot.csv", bad);
        f = fopen(p_q, "wb");
        if (f) {
            fputs(old_csv, f);
            fclose(f);
        }
        unlink(p_op2);
        unlink(p_csv);
        int w2 = write_bad_job(ddir, "nfjob.ini", "\nbasename = gmss_sample\n",
                               "\nbasename = gmss_sample\n");
        snprintf(a2, sizeof a2, "run '%s/nfjob.ini' --verbose", ddir);
        int rc2 = w2 == 0 ? run(a2) : -2;
        int ne2 = dir_entries(bad, list, sizeof list);
        CHECK(rc2 == 1 && strstr(err_, "gmss_sample_thrust_qddot.csv exists") &&
                  strstr(err_, "force = yes") && !strstr(err_, "read (0 %)") &&
                  ne2 == 1 && file_is(p_q, old_csv),
              "force = no and an existing CSV side output: refused before "
              "any work, the file unchanged, nothing else written (exit %d, "
              "%d entries: %s)", rc2, ne2, list);
        if (rc2 != 1 || !strstr(err_, "exists"))
            printf("# stderr: %.400s\n", err_);
        unlink(p_q);
        snprintf(a2, sizeof a2, "%s/nfjob.ini", ddir);
        unlink(a2);
        f = fopen(p_op2, "wb");
        if (f) {
            fputs(old_op2, f);
            fclose(f);
        }
        f = fopen(p_csv, "wb");
        if (f) {
            fputs(old_csv, f);
            fclose(f);
        }
    }
    rc = run(args);
    ne = dir_entries(bad, list, sizeof list);
    /* six result files and the report's four CSV tables (issue 19) */
    CHECK(rc == 0 && ne == 10 && !file_is(p_op2, old_op2) &&
              !file_is(p_csv, old_csv) && access(p_html, R_OK) == 0 &&
              !strstr(list, ".run-") && !strstr(list, ".old-") &&
              !strstr(list, ".gmss-"),
          "the same job without the obstacle writes all ten outputs and "
          "replaces the old ones, no temporary left (exit %d, %d entries: "
          "%s)", rc, ne, list);
    dir_clear(bad);
    snprintf(args, sizeof args, "%s/latejob.ini", ddir);
    unlink(args);
}

static void bad_job_checks(const char *ddir)
{
    char bad[700], args[2048], list[1024];
    snprintf(bad, sizeof bad, "%s/bad", ddir);
    mkdir(bad, 0755);
    /* job errors: exit 1, job file and line named, nothing written */
    static const struct {
        const char *what, *from, *to, *want;
    } jc[] = {
        {"missing input", "composite_modes = composite_modes.pch",
         "composite_modes = nothere.pch", "[inputs] composite_modes: input "
         "file"},
        {"unknown key", "points = 50", "pionts = 50",
         "[srs] pionts: unknown key"},
        {"wrong type", "points = 50", "points = fifty",
         "[srs] points: 'fifty' is not an integer"},
        {"contradictory options", "interface_grid = 116",
         "interface_grid = 116\ncomposite_damping = 0.02",
         "contradicts composite_table"},
        {"contradictory options (tuning)", "tuning = none",
         "tuning = none\nalpha_min = 0.95", "applies only to tuning = global"},
        {"output in a missing folder", "\ndir = bad\n", "\ndir = nofolder\n",
         "does not create it"},
        {"output folder that is a file", "\ndir = bad\n",
         "\ndir = sample.ini\n", "not a directory"},
    };
    for (size_t i = 0; i < sizeof jc / sizeof jc[0]; i++) {
        int w = write_bad_job(ddir, "badjob.ini", jc[i].from, jc[i].to);
        snprintf(args, sizeof args, "run '%s/badjob.ini'", ddir);
        int rc = w == 0 ? run(args) : -2;
        int ne = dir_entries(bad, list, sizeof list);
        CHECK(rc == 1 && strstr(err_, "badjob.ini:") &&
                  strstr(err_, jc[i].want) && ne == 0,
              "bad job (%s): exit %d, 'badjob.ini:LINE: ... %s', %d files "
              "left", jc[i].what, rc, jc[i].want, ne);
        if (rc != 1 || !strstr(err_, jc[i].want))
            printf("# stderr: %s\n", err_);
    }
    /* no write permission: root writes anywhere, so the child drops to
       user 65534 (nobody); the demo directory is made traversable */
    {
        char ro[760];
        snprintf(ro, sizeof ro, "%s/ro", ddir);
        mkdir(ro, 0555);
        chmod(ro, 0555);
        chmod(ddir, 0755);
        int w = write_bad_job(ddir, "rojob.ini", "\ndir = bad\n",
                              "\ndir = ro\n");
        snprintf(args, sizeof args, "run '%s/rojob.ini'", ddir);
        int rc = w == 0 ? run_limited(args, 0, geteuid() == 0) : -2;
        if (rc == 99)
            printf("ok %d - no write permission # SKIP running as root and "
                   "setuid(65534) is not permitted here\n", ++check_n_);
        else
            CHECK(rc == 1 && strstr(err_, "rojob.ini:") &&
                      strstr(err_, "not writable") &&
                      dir_entries(ro, NULL, 0) == 0,
                  "no write permission (%s): exit %d, '%s'",
                  geteuid() == 0 ? "as user 65534" : "as this user", rc,
                  err_);
        rmdir(ro);
    }
    /* disk full: RLIMIT_FSIZE with SIGXFSZ ignored makes write() fail with
       EFBIG.  The run writes BASENAME_recovered_modes.csv (16 kB), then
       BASENAME_EVENT_qddot.csv (10 MB), then the result sets. */
    int w = write_bad_job(ddir, "fulljob.ini", "\nbasename = gmss_sample\n",
                          "\nbasename = full\n");
    snprintf(args, sizeof args, "run '%s/fulljob.ini'", ddir);
    int rc = w == 0 ? run_limited(args, 8 * 1024, 0) : -2;
    int ne = dir_entries(bad, list, sizeof list);
    CHECK(rc == 1 && strstr(err_, "File too large") &&
              strstr(err_, "full_recovered_modes.csv") && ne == 0,
          "disk full at the first output (8 kB limit): exit %d, the file "
          "and 'File too large' named, %d files left (%s)", rc, ne, list);
    rc = w == 0 ? run_limited(args, 100 * 1024, 0) : -2;
    ne = dir_entries(bad, list, sizeof list);
    CHECK(rc == 1 && strstr(err_, "File too large") &&
              strstr(err_, "full_thrust_qddot.csv") && ne == 0,
          "disk full at the second output (100 kB limit): exit %d, named, "
          "the complete first output not kept either, %d files left (%s)",
          rc, ne, list);
    dir_clear(bad);
    all_or_nothing_checks(ddir, bad);
    /* the result-set writers and the standalone SRS under the same limit */
    static const char *const conv[4] = {"x.op2", "x.h5", "x.pch", NULL};
    for (int k = 0; k < 4; k++) {
        if (conv[k])
            snprintf(args, sizeof args, "convert '%s/newsc_modes.pch' "
                     "'%s/%s'", ddir, bad, conv[k]);
        else
            snprintf(args, sizeof args, "srs --input '%s/event_qddot.csv' "
                     "--fmin 1 --fmax 100 --n 2000 --output '%s/s.csv'",
                     ddir, bad);
        rc = run_limited(args, 16 * 1024, 0);
        ne = dir_entries(bad, list, sizeof list);
        CHECK(rc == 1 && strstr(err_, "File too large") && ne == 0,
              "disk full writing %s (16 kB limit): exit %d, 'File too "
              "large', %d files left (%s)", conv[k] ? conv[k] : "an SRS CSV",
              rc, ne, list);
        dir_clear(bad);
    }
    rmdir(bad);
    char p[760];
    snprintf(p, sizeof p, "%s/badjob.ini", ddir);
    unlink(p);
    snprintf(p, sizeof p, "%s/rojob.ini", ddir);
    unlink(p);
    snprintf(p, sizeof p, "%s/fulljob.ini", ddir);
    unlink(p);
}
/* ==================== end of the issue #5 block ======================== */


/* ---- issue 6: conservatism of member loads (a test that can fail) --------
 * The demo's first case is paper / LV RSS / SC RSS.  For each of the 20
 * worst member-load items it reports, recompute the ratio here from
 * independent pieces: the bound sqrt(sum_s (F_as Q_s)^2) from the modal
 * member forces F_as of newsc_modes.pch (read by the project's punch
 * reader) and the written modal bounds /GMSS/BOUND/CASE1/Q_S, over the peak
 * of the same component in the sample's own physical-model transient
 * (ref_coupled_member_peaks.csv: all 156 modes of the assembled LV + new
 * spacecraft, no recovery, no coupled modal equations).  The two
 * transients differ by the recovered modes' damping and truncation (1-2 %
 * on the interface acceleration), hence the 4 % tolerance. */
static void verify_member_ratios(const char *ddir, const char *json)
{
    char path[700];
    snprintf(path, sizeof path, "%s/gmss_sample.h5", ddir);
    double Q[256];
    int S = 0;
    hid_t f = H5Fopen(path, H5F_ACC_RDONLY, H5P_DEFAULT);
    hid_t d = f >= 0 ? H5Dopen2(f, "/GMSS/BOUND/CASE1/Q_S", H5P_DEFAULT) : -1;
    if (d >= 0) {
        hid_t sp = H5Dget_space(d);
        hssize_t n = H5Sget_simple_extent_npoints(sp);
        if (n > 0 && n <= 256 &&
            H5Dread(d, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, Q) >= 0)
            S = (int)n;
        H5Sclose(sp);
        H5Dclose(d);
    }
    if (f >= 0)
        H5Fclose(f);
    CHECK(S == 60, "verify/members: Q_s of case 1 read from %s (%d)", path, S);
    /* the same summary in /GMSS: row 2 = event 1, case 1, member loads */
    double vs[4][10];
    int nvs = 0;
    f = H5Fopen(path, H5F_ACC_RDONLY, H5P_DEFAULT);
    d = f >= 0 ? H5Dopen2(f, "/GMSS/VERIFY/SUMMARY", H5P_DEFAULT) : -1;
    if (d >= 0) {
        hid_t sp = H5Dget_space(d);
        hsize_t dims[2] = {0, 0};
        H5Sget_simple_extent_dims(sp, dims, NULL);
        double *all = dims[1] == 10 ? malloc(dims[0] * 10 * sizeof *all) : NULL;
        if (all && H5Dread(d, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT,
                           all) >= 0)
            for (; nvs < 4 && (hsize_t)nvs < dims[0]; nvs++)
                memcpy(vs[nvs], all + 10 * nvs, sizeof vs[nvs]);
        free(all);
        H5Sclose(sp);
        H5Dclose(d);
    }
    if (f >= 0)
        H5Fclose(f);
    const char *jm = strstr(json, "\"members\":{");
    CHECK(nvs == 4 && vs[1][2] == 1 && jm &&
              fabs(vs[1][6] - num_after(jm, "\"min\":")) <=
                  1e-3 * vs[1][6],
          "verify/members: /GMSS/VERIFY/SUMMARY holds the member summary "
          "of case 1 (min %.4g)", nvs == 4 ? vs[1][6] : NAN);
    {
        char hp[700];
        snprintf(hp, sizeof hp, "%s/gmss_sample.html", ddir);
        FILE *hf = fopen(hp, "r");
        static char html[1 << 23]; /* the report is ~2 MB (issue 19) */
        size_t hn = hf ? fread(html, 1, sizeof html - 1, hf) : 0;
        html[hn] = '\0';
        if (hf)
            fclose(hf);
        CHECK(strstr(html, "Conservatism: bound / exact coupled transient") &&
                  strstr(html, "20 lowest ratios per quantity"),
              "verify/members: the HTML report has the conservatism section");
    }
    gm_file pf;
    gm_read_opts ro;
    gm_read_opts_default(&ro);
    gm_err e = {0};
    snprintf(path, sizeof path, "%s/newsc_modes.pch", ddir);
    int rc = gm_read_any(path, &ro, &pf, &e);
    CHECK(rc == 0 && pf.nset == 1 && pf.set[0].nelemres == 1 &&
              pf.set[0].nmode == S,
          "verify/members: modal member forces read (%s)", e.msg);
    if (rc)
        return;
    const gm_elemres *er = &pf.set[0].elemres[0];
    /* the physical-model reference peaks: eid, 8 components */
    double ref[64][9];
    int nref = 0;
    snprintf(path, sizeof path, "%s/ref_coupled_member_peaks.csv", ddir);
    FILE *rf = fopen(path, "r");
    char line[1024];
    while (rf && fgets(line, sizeof line, rf) && nref < 64) {
        if (line[0] < '0' || line[0] > '9')
            continue;
        char *p = line;
        for (int j = 0; j < 9; j++) {
            ref[nref][j] = strtod(p, &p);
            if (*p == ',')
                p++;
        }
        nref++;
    }
    if (rf)
        fclose(rf);
    CHECK(nref == 10, "verify/members: %d reference elements", nref);
    const char *c0 = strstr(json, "\"members\":{");
    const char *w = c0 ? strstr(c0, "\"worst\":[") : NULL;
    int checked = 0, bad = 0;
    double worst_dev = 0;
    for (int a = 0; w && a < 20; a++) {
        const char *q = strstr(w, "{\"item\":\"");
        if (!q)
            break;
        q += 9;
        char et[16], cn[GM_NAME_MAX];
        int eid, comp = 0;
        if (sscanf(q, "%15s %d %31[A-Za-z0-9]", et, &eid, cn) != 3)
            break;
        for (int c = 0; c < er->ncomp; c++) /* the component by name */
            if (strcmp(er->comp[c], cn) == 0)
                comp = c + 1;
        double ratio = num_after(q, "\"ratio\":");
        int item = -1, rr = -1;
        for (int64_t i = 0; i < er->nitem; i++)
            if (er->eid[i] == eid)
                item = (int)i;
        for (int r = 0; r < nref; r++)
            if ((int)ref[r][0] == eid)
                rr = r;
        int c = comp - 1; /* 0 = first force component after the id */
        if (item < 0 || rr < 0 || c < 0 || c >= er->ncomp || c >= 8) {
            bad++;
            w = q;
            continue;
        }
        double b2 = 0;
        for (int sm = 0; sm < S; sm++) {
            double F = er->value[((size_t)sm * er->nitem + item) * er->ncomp + c];
            b2 += F * Q[sm] * F * Q[sm];
        }
        double want = sqrt(b2) / ref[rr][1 + c];
        double dev = fabs(ratio / want - 1);
        worst_dev = fmax(worst_dev, dev);
        bad += !(dev <= 0.04);
        checked++;
        w = q;
    }
    CHECK(checked == 20 && bad == 0,
          "verify/members: 20 worst member ratios = sqrt(sum (F_as Q_s)^2) "
          "/ physical-model peak within 4 %% (%d checked, %d off, largest "
          "deviation %.3g)", checked, bad, worst_dev);
    gm_file_free(&pf);
}

/* ---- gmss info on result files written by gmss (issue #5, readback) ------
 * The three writers write the same bound cases (tests/results_compare.h);
 * gmss info lists each file's result sets: subcases, titles, grid
 * quantities, element types, the values without a bound. */
static void info_result_files(void)
{
    char dir[] = "/tmp/gmss_cli_rs_XXXXXX";
    if (!mkdtemp(dir)) {
        CHECK(0, "scratch dir for result files");
        return;
    }
    gm_results r;
    rt_make(&r, 0);
    gm_err e;
    gm_err_clear(&e);
    static const char *const ext[3] = {"op2", "h5", "pch"};
    for (int k = 0; k < 3; k++) {
        char p[512], args[1024];
        snprintf(p, sizeof p, "%s/bounds.%s", dir, ext[k]);
        int rc = k == 0 ? op2_write_results(p, &r, NULL, &e)
                 : k == 1 ? h5msc_write_results(p, &r, NULL, &e)
                          : punch_write_results(&r, p, NULL, &e);
        CHECK(rc == GMSS_OK, "bounds.%s written (%s)", ext[k], e.msg);
        snprintf(args, sizeof args, "info '%s'", p);
        rc = run(args);
        const char *bar = k == 1 ? "STRESS/BAR" : k == 0 ? "OES1X1" : "CBAR";
        CHECK(rc == 0 && strstr(out_, "result sets (bound cases): 3")
                  && strstr(out_, "subcase 21 \"GMSS BOUND LIFTOFF\"")
                  && strstr(out_, "subcase 23 \"GMSS BOUND MECO\"")
                  && strstr(out_, "subtitle: LV RSS / SC ABS / TUNING "
                                  "GLOBAL 1.01")
                  && strstr(out_, "velocity     4 points")
                  && strstr(out_, "acceleration 4 points")
                  && strstr(out_, bar) && strstr(out_, "CELAS2")
                  && strstr(out_, "values without a bound (NaN)"),
              "gmss info bounds.%s lists the 3 result sets, titles, grid "
              "quantities, element types and the NaN (no bound) values "
              "(rc %d: %s)", ext[k], rc, err_);
        if (rc != 0 || !strstr(out_, "result sets (bound cases): 3"))
            printf("# %s\n", out_);
        unlink(p);
    }
    gm_results_free(&r);
    rmdir(dir);
}
/* ---- end of gmss info on result files ---------------------------------- */

/* ---- gmss convert on result files (issue #5) ----------------------------
 * rt_make's three bound cases (results_compare.h: grid and scalar points,
 * CBAR / CELAS2 forces, CROD / CBAR / CQUAD4 stresses, a CROD strain, NaN
 * where there is no bound) written by the project's writers as OP2, HDF5
 * and punch; `gmss convert` takes each to the two other formats and the
 * project's readers read the result back.  Expected: the inputs rounded by
 * the source format, then by the target format (rt_expect, computed here,
 * not by the converter): RT_F32 into OP2, exact into HDF5, 6 digits into
 * punch.  rt_compare checks every subcase, title, subtitle, label, point
 * id and kind, element type, table, component name, id and value. */

/* r's values as a file of format mode would store them. */
static void rt_round(gm_results *r, int mode)
{
    for (int32_t s = 0; s < r->nset; s++) {
        gm_resultset *rs = &r->set[s];
        for (int32_t g = 0; g < rs->ngridres; g++)
            for (int64_t k = 0; k < (int64_t)rs->gridres[g].npoint * 6; k++)
                rs->gridres[g].value[k] =
                    rt_expect(rs->gridres[g].value[k], mode, 6);
        for (int32_t j = 0; j < rs->nelemres; j++) {
            gm_elemres *er = &rs->elemres[j];
            for (int64_t k = 0; k < er->nitem * er->ncomp; k++)
                er->value[k] = rt_expect(er->value[k], mode, 6);
        }
    }
}

static void convert_result_files(int sub_rows)
{
    char dir[] = "/tmp/gmss_cli_cv_XXXXXX";
    if (!mkdtemp(dir)) {
        CHECK(0, "scratch dir for result conversions");
        return;
    }
    static const char *const ext[3] = {"op2", "h5", "pch"};
    static const int mode[3] = {RT_F32, RT_EXACT, RT_PUNCH};
    char src[3][600];
    gm_results r;
    rt_make(&r, sub_rows);
    int nf = sub_rows ? 2 : 3; /* punch holds no sub-rows */
    gm_err e;
    gm_err_clear(&e);
    for (int k = 0; k < nf; k++) {
        snprintf(src[k], sizeof src[k], "%s/bounds.%s", dir, ext[k]);
        int rc = k == 0 ? op2_write_results(src[k], &r, NULL, &e)
                 : k == 1 ? h5msc_write_results(src[k], &r, NULL, &e)
                          : punch_write_results(&r, src[k], NULL, &e);
        CHECK(rc == GMSS_OK, "convert source bounds.%s written (%s)", ext[k],
              e.msg);
        gm_err_clear(&e);
    }
    gm_results_free(&r);
    for (int a = 0; a < nf; a++)
        for (int b = 0; b < nf; b++) {
            if (a == b)
                continue;
            char out[640], args[1400];
            snprintf(out, sizeof out, "%s/from_%s.%s", dir, ext[a], ext[b]);
            snprintf(args, sizeof args, "convert '%s' '%s'", src[a], out);
            int rc = run(args);
            CHECK(rc == 0, "convert result sets %s -> %s%s: exit %d (%s)",
                  ext[a], ext[b], sub_rows ? " (CBEAM stations, CQUAD4 "
                  "corners)" : "", rc, err_);
            gm_results want;
            rt_make(&want, sub_rows);
            rt_round(&want, mode[a]);
            gm_read_opts ro;
            gm_read_opts_default(&ro);
            ro.want_results = 1;
            gm_file f;
            rc = gm_read_any(out, &ro, &f, &e);
            rt_stats stt = {0, 0, 0, 0, 0};
            char why[512] = "";
            int bad = rc ? 1
                         : rt_compare(&want, f.results, mode[b], 6, &stt, why,
                                      sizeof why);
            CHECK(rc == 0 && !bad && f.nset == 0,
                  "%s -> %s%s read back by the project's reader: %d sets, "
                  "%ld values (%ld NaN), %ld ids, %ld names as expected "
                  "(%s%s)", ext[a], ext[b], sub_rows ? " (sub-rows)" : "",
                  rc ? -1 : f.results ? (int)f.results->nset : 0, stt.values,
                  stt.nan, stt.ids, stt.names, rc ? e.msg : "", why);
            if (!rc)
                gm_file_free(&f);
            gm_results_free(&want);
            if (b == 1 && a == 0 && !sub_rows && access("/usr/bin/python3", X_OK) == 0) {
                /* h5py on the converted HDF5: CBAR TRQ of element 104 in
                   subcase 21 and DISPLACEMENT Y of grid 3 in subcase 23,
                   found by domain id and field name */
                char cmd[2400];
                snprintf(cmd, sizeof cmd,
                         "/usr/bin/python3 -I -c \"import h5py\n"
                         "f=h5py.File('%s','r')\n"
                         "dom=f['/NASTRAN/RESULT/DOMAINS'][:]\n"
                         "sc={int(d['ID']):int(d['SUBCASE']) for d in dom}\n"
                         "b=f['/NASTRAN/RESULT/ELEMENTAL/ELEMENT_FORCE/BAR']"
                         "[:]\n"
                         "t=[r['TRQ'] for r in b if r['EID']==104 and "
                         "sc[int(r['DOMAIN_ID'])]==21]\n"
                         "d=f['/NASTRAN/RESULT/NODAL/DISPLACEMENT'][:]\n"
                         "y=[r['Y'] for r in d if r['ID']==3 and "
                         "sc[int(r['DOMAIN_ID'])]==23]\n"
                         "print('%%.17g %%.17g %%d %%d' %% (t[0], y[0], "
                         "len(t), len(y)))\" 2>&1",
                         out);
                FILE *p = popen(cmd, "r");
                char line[512] = "";
                int got = p && fgets(line, sizeof line, p) != NULL;
                int pst = p ? pclose(p) : -1;
                double trq = NAN, y = NAN;
                int nt = 0, ny = 0;
                if (got && pst == 0 &&
                    sscanf(line, "%lf %lf %d %d", &trq, &y, &nt, &ny) == 4) {
                    /* rt_elem: CBAR eid 101 + 3 i, value rt_value(set, eid +
                       code, 0, c); rt_make: grid values rt_value(s + 10 q,
                       id, 0, c) */
                    double w_trq = (double)(float)rt_value(0, 104 + 34, 0, 7);
                    double w_y = (double)(float)rt_value(2, 3, 0, 1);
                    CHECK(nt == 1 && ny == 1 && trq == w_trq && y == w_y,
                          "h5py on the OP2 -> HDF5 conversion: BAR TRQ %.9g "
                          "(want %.9g), DISPLACEMENT Y %.9g (want %.9g)", trq,
                          w_trq, y, w_y);
                } else if (strstr(line, "No module") || !got)
                    printf("ok %d - h5py on the converted file # SKIP h5py "
                           "unavailable\n", ++check_n_);
                else
                    CHECK(0, "h5py on the converted file: %s", line);
            }
            unlink(out);
        }
    for (int k = 0; k < nf; k++)
        unlink(src[k]);
    rmdir(dir);
}
/* ==== issue 4: job options the run carries out (routes block) ==========
 * Helpers: a variant of the demo's sample.ini with some keys replaced,
 * removed or added, and small readers of the CSVs the run writes. */

/* edits: "section|key|value" — replace the line "key = ..." (value NULL
 * text "-": remove it); a key not in the file is added after "[section]".
 * basename is set to base. */
static int rt_is_key(const char *line, const char *key)
{
    size_t kl = strlen(key);
    return strncmp(line, key, kl) == 0 && (line[kl] == ' ' || line[kl] == '=');
}

static int rt_variant(const char *dir, const char *base,
                      const char *const *edits, int nedit, char *path,
                      size_t cap)
{
    char src[700], line[512], sec[16][64], key[16][64];
    const char *val[16];
    int there[16] = {0};
    /* the seed's job: the rules and floors these checks were computed
       with (sample.ini runs the recommended analysis since session 11) */
    snprintf(src, sizeof src, "%s/sample_seed.ini", dir);
    snprintf(path, cap, "%s/%s.ini", dir, base);
    for (int k = 0; k < nedit && k < 16; k++) {
        sscanf(edits[k], "%63[^|]|%63[^|]", sec[k], key[k]);
        val[k] = strchr(strchr(edits[k], '|') + 1, '|') + 1;
    }
    FILE *in = fopen(src, "r");
    while (in && fgets(line, sizeof line, in))
        for (int k = 0; k < nedit; k++)
            there[k] |= rt_is_key(line, key[k]);
    if (in)
        rewind(in);
    FILE *out = fopen(path, "w");
    if (!in || !out) {
        if (in)
            fclose(in);
        if (out)
            fclose(out);
        return -1;
    }
    while (fgets(line, sizeof line, in)) {
        int done = 0;
        if (rt_is_key(line, "basename")) {
            fprintf(out, "basename = %s\n", base);
            continue;
        }
        for (int k = 0; k < nedit && !done; k++)
            if (rt_is_key(line, key[k])) {
                if (strcmp(val[k], "-") != 0)
                    fprintf(out, "%s = %s\n", key[k], val[k]);
                done = 1;
            }
        if (!done)
            fputs(line, out);
        if (line[0] == '[') /* keys the file lacks go first in their section */
            for (int k = 0; k < nedit; k++)
                if (!there[k] && strncmp(line, sec[k], strlen(sec[k])) == 0 &&
                    strcmp(val[k], "-") != 0)
                    fprintf(out, "%s = %s\n", key[k], val[k]);
    }
    fclose(in);
    fclose(out);
    return 0;
}

/* Column `col` (by header name) of a CSV with '#' comment lines into v
 * (at most nmax rows).  Returns the row count, -1 on error. */
static int rt_csv_col(const char *path, const char *col, double *v, int nmax)
{
    FILE *f = fopen(path, "r");
    if (!f)
        return -1;
    char line[8192];
    int jc = -1, n = 0;
    while (fgets(line, sizeof line, f)) {
        if (line[0] == '#')
            continue;
        if (jc < 0) {
            int j = 0;
            for (char *t = strtok(line, ",\n"); t; t = strtok(NULL, ",\n"), j++)
                if (strcmp(t, col) == 0)
                    jc = j;
            if (jc < 0)
                break;
            continue;
        }
        char *t = strtok(line, ",\n");
        for (int j = 0; t && j < jc; j++)
            t = strtok(NULL, ",\n");
        if (t && n < nmax)
            v[n++] = strtod(t, NULL);
    }
    fclose(f);
    return jc < 0 ? -1 : n;
}

/* Largest relative difference of the elastic frequencies (> 0.01 Hz) in
 * two mode tables (freq_hz columns), mode by mode in order. */
static double rt_freq_diff(const char *a, const char *b, int *n_out)
{
    double fa[256], fb[256];
    int na = rt_csv_col(a, "freq_hz", fa, 256);
    int nb = rt_csv_col(b, "freq_hz", fb, 256);
    *n_out = 0;
    if (na <= 0 || nb <= 0)
        return INFINITY;
    double worst = 0;
    int i = 0, j = 0;
    while (1) {
        while (i < na && fa[i] < 0.01)
            i++;
        while (j < nb && fb[j] < 0.01)
            j++;
        if (i >= na || j >= nb)
            break;
        worst = fmax(worst, fabs(fa[i] - fb[j]) / fb[j]);
        (*n_out)++;
        i++;
        j++;
    }
    return worst;
}

static void routes_checks(void)
{
    char dir[] = "/tmp/gmss_routes_XXXXXX";
    char args[2048], job[800], p1[800], p2[800];
    CHECK(mkdtemp(dir) != NULL, "routes: scratch dir");
    snprintf(args, sizeof args, "demo '%s'", dir);
    CHECK(run(args) == 0, "routes: demo writes the sample (%s)", err_);

    /* m0 = FILE: the dummy's rigid mass as a file recovers LV + dummy rigid
       mass, a zero matrix the LV alone; both against the sample's direct
       eigen-solutions of those models (independent of Appendix C) */
    {
        snprintf(p1, sizeof p1, "%s/m0_zero.csv", dir);
        FILE *f = fopen(p1, "w");
        if (f) {
            fputs("T1,T2,T3,R1,R2,R3\n", f);
            for (int i = 0; i < 6; i++)
                fputs("0,0,0,0,0,0\n", f);
            fclose(f);
        }
        static const char *const ez[] = {"[recovery]|m0|m0_zero.csv"};
        rt_variant(dir, "rt_m0zero", ez, 1, job, sizeof job);
        snprintf(args, sizeof args, "recover '%s'", job);
        int rc = run(args);
        CHECK(rc == 0, "m0 = FILE (zeros) runs (%s)", err_);
        snprintf(p1, sizeof p1, "%s/rt_m0zero_recovered_modes.csv", dir);
        snprintf(p2, sizeof p2, "%s/ref_lv_m0_zero.csv", dir);
        int n = 0;
        double w = rt_freq_diff(p1, p2, &n);
        CHECK(n >= 80 && w < 1e-7, "m0 = zero-matrix file: %d recovered "
              "elastic frequencies = LV alone's direct solution (%.2e)", n, w);
        static const char *const ed[] = {
            "[recovery]|m0|dummy_rigid_mass.csv"};
        rt_variant(dir, "rt_m0file", ed, 1, job, sizeof job);
        snprintf(args, sizeof args, "recover '%s'", job);
        rc = run(args);
        CHECK(rc == 0, "m0 = FILE (dummy mass) runs (%s)", err_);
        snprintf(p1, sizeof p1, "%s/rt_m0file_recovered_modes.csv", dir);
        snprintf(p2, sizeof p2, "%s/ref_lv_m0_dummy.csv", dir);
        w = rt_freq_diff(p1, p2, &n);
        CHECK(n >= 80 && w < 1e-8, "m0 = the dummy mass as a file: %d "
              "frequencies = LV + rigid dummy direct solution (%.2e)", n, w);
        /* an asymmetric M0 file: a clear error naming file and entries */
        snprintf(p1, sizeof p1, "%s/m0_bad.csv", dir);
        f = fopen(p1, "w");
        if (f) {
            fputs("T1,T2,T3,R1,R2,R3\n", f);
            for (int i = 0; i < 6; i++)
                fprintf(f, "%d,%d,0,0,0,0\n", i == 0 ? 10 : 0,
                        i == 1 ? 10 : (i == 0 ? 3 : 0));
            fclose(f);
        }
        static const char *const eb[] = {"[recovery]|m0|m0_bad.csv"};
        rt_variant(dir, "rt_m0bad", eb, 1, job, sizeof job);
        snprintf(args, sizeof args, "recover '%s'", job);
        rc = run(args);
        CHECK(rc == 1 && strstr(err_, "m0_bad.csv") &&
                  strstr(err_, "not symmetric"),
              "asymmetric m0 file: clear error (%s)", err_);
    }

    /* lv_damping = FILE: the recovered modes' damping is the table
       interpolated linearly in frequency at each mode, constant beyond
       its ends (interpolated here by hand) */
    {
        snprintf(p1, sizeof p1, "%s/lvdamp.csv", dir);
        FILE *f = fopen(p1, "w");
        if (f) {
            fputs("freq_hz,zeta\n5,0.01\n50,0.04\n", f);
            fclose(f);
        }
        static const char *const el[] = {"[recovery]|lv_damping|lvdamp.csv"};
        rt_variant(dir, "rt_lvdamp", el, 1, job, sizeof job);
        snprintf(args, sizeof args, "recover '%s'", job);
        int rc = run(args);
        CHECK(rc == 0, "lv_damping = FILE runs (%s)", err_);
        snprintf(p1, sizeof p1, "%s/rt_lvdamp_recovered_modes.csv", dir);
        double fr[256], z[256];
        int n = rt_csv_col(p1, "freq_hz", fr, 256);
        int nz = rt_csv_col(p1, "zeta", z, 256);
        double worst = n > 0 && n == nz ? 0 : INFINITY;
        int nin = 0;
        for (int k = 0; k < n && n == nz; k++) {
            double want = fr[k] <= 5 ? 0.01 : fr[k] >= 50 ? 0.04
                          : 0.01 + 0.03 * (fr[k] - 5) / 45;
            nin += fr[k] > 5 && fr[k] < 50;
            worst = fmax(worst, fabs(z[k] - want));
        }
        CHECK(n == 96 && nin > 10 && worst < 1e-12,
              "recovered damping = the table at Omega_l, %d of %d modes "
              "inside it (%.2e)", nin, n, worst);
        snprintf(p1, sizeof p1, "%s/lvdamp_bad.csv", dir);
        f = fopen(p1, "w");
        if (f) {
            fputs("freq_hz,zeta\n5,0.01\n4,0.04\n", f);
            fclose(f);
        }
        static const char *const eb[] = {
            "[recovery]|lv_damping|lvdamp_bad.csv"};
        rt_variant(dir, "rt_lvdampbad", eb, 1, job, sizeof job);
        snprintf(args, sizeof args, "recover '%s'", job);
        rc = run(args);
        CHECK(rc == 1 && strstr(err_, "lvdamp_bad.csv") &&
                  strstr(err_, "row 2"),
              "decreasing damping table: clear error (%s)", err_);
    }

    /* weights = FILE, W(f_l / f_s) over LV modes: a table at 0.5 everywhere
       gives exactly half the RSS bound (linearity); a table that does not
       reach ratio 0 (the rigid LV modes) is an error naming the table and
       the frequencies */
    {
        snprintf(p1, sizeof p1, "%s/wtab.csv", dir);
        FILE *f = fopen(p1, "w");
        if (f) {
            fputs("freq_ratio,weight\n0,0.5\n1000,0.5\n", f);
            fclose(f);
        }
        /* base_floor and massive_floor off: the floors (maxima, job
           defaults since issue 16) are not linear in W */
        static const char *const ew[] = {"[bounds]|combine_lv|rss,weighted",
                                         "[bounds]|form|paper",
                                         "[bounds]|weights|wtab.csv",
                                         "[bounds]|base_floor|off",
                                         "[bounds]|massive_floor|off"};
        rt_variant(dir, "rt_wtab", ew, 5, job, sizeof job);
        snprintf(args, sizeof args, "bound '%s' --json", job);
        int rc = run(args);
        CHECK(rc == 0, "weights = FILE runs (%s)", err_);
        const char *a = strstr(out_, "\"lv\":\"RSS\"");
        const char *b = strstr(out_, "\"lv\":\"WEIGHTED\"");
        double qr = a ? num_after(a, "\"max_Q_s\":") : NAN;
        double qw = b ? num_after(b, "\"max_Q_s\":") : NAN;
        CHECK(fabs(qw - 0.5 * qr) <= 1e-5 * qr,
              "weighted with W = 0.5 table = half the RSS bound (%.6g, %.6g)",
              qw, qr);
        f = fopen(p1, "w");
        if (f) {
            fputs("freq_ratio,weight\n0.5,1\n2,1\n", f);
            fclose(f);
        }
        rc = run(args);
        CHECK(rc == 1 && strstr(err_, "wtab.csv") &&
                  strstr(err_, "f_l/f_s") && strstr(err_, "Hz"),
              "a weighting table that does not cover the frequencies: "
              "clear error naming the table and the frequency (%s)", err_);
        static const char *const es[] = {"[bounds]|combine_sc|weighted",
                                         "[bounds]|weights|wtab.csv"};
        rt_variant(dir, "rt_wtabsc", es, 2, job, sizeof job);
        snprintf(args, sizeof args, "bound '%s'", job);
        rc = run(args);
        CHECK(rc == 1 && strstr(err_, "rt_wtabsc.ini:") &&
                  strstr(err_, "combine_sc") && strstr(err_, "weights_sc"),
              "a ratio table for combine_sc: job-file error naming the file, "
              "line and key (%s)", err_);
    }

    /* v0 = rigid: the SRS at Omega_l instead of the band peak; the band
       peak is the larger (it includes Omega_l), so every paper bound is
       at most the v0 = srs one (numbers: test_bound) */
    {
        static const char *const e0[] = {"[bounds]|form|paper",
                                         "[bounds]|combine_lv|rss"};
        rt_variant(dir, "rt_v0srs", e0, 2, job, sizeof job);
        snprintf(args, sizeof args, "bound '%s' --json", job);
        int rc = run(args);
        double qs = rc == 0 ? num_after(out_, "\"max_Q_s\":") : NAN;
        static const char *const e1[] = {"[bounds]|form|paper",
                                         "[bounds]|combine_lv|rss",
                                         "[bounds]|v0|rigid"};
        rt_variant(dir, "rt_v0rigid", e1, 3, job, sizeof job);
        snprintf(args, sizeof args, "bound '%s' --json", job);
        rc = run(args);
        double qr = rc == 0 ? num_after(out_, "\"max_Q_s\":") : NAN;
        CHECK(rc == 0 && qr > 0 && qr <= qs * (1 + 1e-6),
              "v0 = rigid runs, bound %.6g <= v0 = srs bound %.6g (%s)", qr,
              qs, err_);
    }
    /* v0 = interface [R-30, R-31]: v0n of the composite modes fitted to
       the spectra of the composite's physical interface accelerations
       phi_ic qdd_c(t); the summary reports the envelope (numbers against
       known v0n: test_v0fit) */
    {
        static const char *const ei[] = {"[bounds]|form|paper",
                                         "[bounds]|combine_lv|rss",
                                         "[bounds]|v0|interface"};
        rt_variant(dir, "rt_v0if", ei, 3, job, sizeof job);
        snprintf(args, sizeof args, "bound '%s' --json", job);
        int rc = run(args);
        CHECK(rc == 0 && strstr(out_, "\"v0_interface\""),
              "v0 = interface runs (%s)", err_);
        double fitted = num_after(out_, "\"modes_fitted\":");
        double rmin = num_after(out_, "\"min_ratio\":");
        double q = num_after(out_, "\"max_Q_s\":");
        CHECK(fitted == 96 && rmin >= 1 - 1e-9 && q > 0 && isfinite(q),
              "v0 = interface: %g composite modes fitted, synthesised / "
              "given interface spectrum >= %.9f, bound %.6g", fitted, rmin,
              q);
    }
    /* spacecraft_k / spacecraft_m: the sample's new-spacecraft K and M
       (its own assembled matrices, sample.h) written as OP4; the run takes
       M_ii and m_si from them (method §1, CHOLMOD) instead of the tables.
       Independent reference: the modal tables come from the sample's dense
       dsygvd solution.  Bounds must agree with the table run */
    {
        gm_sample sm;
        gm_err e;
        gm_err_clear(&e);
        int rs = sample_build(NULL, &sm, &e);
        CHECK(rs == 0, "sample built for its K and M (%s)", e.msg);
        if (!rs) {
            int n = sm.newsc.ndof;
            fx_op4_matrix mk[1] = {{"KAA", n, n, 6, sm.newsc.K}};
            fx_op4_matrix mm[1] = {{"MAA", n, n, 6, sm.newsc.M}};
            fx_op4_opts oo = {1, 0, 0, 2, FX_OP4_NONBIGMAT};
            snprintf(p1, sizeof p1, "%s/newsc_k.op4", dir);
            snprintf(p2, sizeof p2, "%s/newsc_m.op4", dir);
            CHECK(fx_op4_write(p1, mk, 1, &oo) == 0 &&
                      fx_op4_write(p2, mm, 1, &oo) == 0,
                  "K and M (%d DOFs) written as OP4", n);
            sample_free(&sm);
        }
        static const char *const e0[] = {"[bounds]|form|paper,exact",
                                         "[bounds]|combine_lv|rss,abs"};
        rt_variant(dir, "rt_tab", e0, 2, job, sizeof job);
        snprintf(args, sizeof args, "bound '%s' --json", job);
        int rc = run(args);
        double qt[4];
        const char *q = out_;
        for (int k = 0; k < 4; k++) {
            q = q ? strstr(q, "\"max_Q_s\":") : NULL;
            qt[k] = q ? strtod(q + 10, NULL) : NAN;
            if (q)
                q++;
        }
        CHECK(rc == 0, "table run (%s)", err_);
        static const char *const ek[] = {
            "[bounds]|form|paper,exact", "[bounds]|combine_lv|rss,abs",
            "[inputs]|spacecraft_rigid_mass|-",
            "[inputs]|spacecraft_k|newsc_k.op4",
            "[inputs]|spacecraft_m|newsc_m.op4"};
        rt_variant(dir, "rt_km", ek, 5, job, sizeof job);
        snprintf(args, sizeof args, "bound '%s' --json", job);
        rc = run(args);
        CHECK(rc == 0 && strstr(out_, "\"spacecraft_km\""),
              "K/M run (%s)", err_);
        double mass = num_after(out_, "\"spacecraft_km\":{\"dofs\":66,\"mass\":");
        double dmsi = num_after(out_, "\"m_si_vs_table\":");
        double gdev = num_after(out_, "\"genmass_maxdev\":");
        CHECK_REL(mass, 1642.18823, 1e-8, "spacecraft mass from K and M");
        CHECK(dmsi >= 0 && dmsi < 1e-5 && gdev < 1e-5,
              "m_si from K/M vs the table %.3g, modal mass of the punch "
              "shapes on M %.3g", dmsi, gdev);
        q = out_;
        double worst = 0;
        for (int k = 0; k < 4; k++) {
            q = q ? strstr(q, "\"max_Q_s\":") : NULL;
            double v = q ? strtod(q + 10, NULL) : NAN;
            if (q)
                q++;
            worst = fmax(worst, fabs(v - qt[k]) / qt[k]);
            if (!(v == v))
                worst = INFINITY;
        }
        CHECK(worst < 2e-5, "bounds from K and M = bounds from the modal "
              "tables, 4 cases (largest relative difference %.2e)", worst);
        /* the decks do not match: the mass file in other units (t, not kg)
           against the rigid-mass table */
        static const char *const eu[] = {"[inputs]|spacecraft_k|newsc_k.op4",
                                         "[inputs]|spacecraft_m|newsc_mt.op4"};
        gm_sample sm2;
        if (sample_build(NULL, &sm2, &e) == 0) {
            int n = sm2.newsc.ndof;
            for (size_t k = 0; k < (size_t)n * n; k++)
                sm2.newsc.M[k] *= 1e-3;
            fx_op4_matrix mm[1] = {{"MAA", n, n, 6, sm2.newsc.M}};
            fx_op4_opts oo = {0, 0, 0, 2, FX_OP4_DENSE};
            snprintf(p2, sizeof p2, "%s/newsc_mt.op4", dir);
            fx_op4_write(p2, mm, 1, &oo);
            sample_free(&sm2);
        }
        rt_variant(dir, "rt_kmunits", eu, 2, job, sizeof job);
        snprintf(args, sizeof args, "bound '%s'", job);
        rc = run(args);
        CHECK(rc == 1 && strstr(err_, "newsc_mt.op4"),
              "K/M and the shapes / tables in different mass units: clear "
              "error (%s)", err_);
    }
    snprintf(args, sizeof args, "rm -rf '%s'", dir);
    CHECK(system(args) == 0, "routes: scratch dir removed");
}
/* ==== end of the routes block =========================================== */

/* ---- issue #5: [srs] pad_periods reaches the v0 spectra ------------------
 * `gmss srs` on the sample with pad_periods = 0 and = 1.  The padded
 * record starts with the same samples, so every point of the coarse v0
 * band spectra (BASENAME_EVENT_srs.csv, the same frequencies) can only
 * grow with padding; it grows where the residual (after-record) peak
 * dominates.  The closed-form value of the padding is test_bound.c
 * test_v0_padding. */
static void pad_periods_checks(const char *ddir)
{
    static const char *const ed[2][1] = {{"[srs]|pad_periods|0"},
                                         {"[srs]|pad_periods|1"}};
    static const char *const base[2] = {"pad0", "pad1"};
    static double fq[2][4500], pa[2][4500];
    char job[800], args[2048], p[800];
    int n[2] = {-1, -1};
    for (int k = 0; k < 2; k++) {
        rt_variant(ddir, base[k], ed[k], 1, job, sizeof job);
        snprintf(args, sizeof args, "srs '%s'", job);
        int rc = run(args);
        CHECK(rc == 0, "gmss srs with [srs] pad_periods = %d (%s)", k, err_);
        snprintf(p, sizeof p, "%s/%s_thrust_srs.csv", ddir, base[k]);
        n[k] = rt_csv_col(p, "pseudo_acc", pa[k], 4500);
        rt_csv_col(p, "freq_hz", fq[k], 4500);
    }
    int same_f = n[0] == 4500 && n[1] == 4500, up = 0, down = 0;
    double most = 0;
    for (int j = 0; same_f && j < 4500; j++) {
        same_f = fq[0][j] == fq[1][j];
        if (pa[0][j] > pa[1][j])
            down++;
        if (pa[0][j] < pa[1][j] * (1 - 1e-9)) {
            up++;
            most = fmax(most, pa[1][j] / pa[0][j] - 1);
        }
    }
    CHECK(same_f && down == 0 && up > 0,
          "pad_periods 0 -> 1: %d of %d v0 spectrum points rise (largest "
          "+%.2f %%), none falls, same frequencies", up, n[0], 100 * most);
    snprintf(p, sizeof p, "%s/pad0_thrust_srs.csv", ddir);
    FILE *f = fopen(p, "r");
    char line[512];
    int said = 0;
    while (f && fgets(line, sizeof line, f) && line[0] == '#')
        said |= strstr(line, "zero padding of 0 periods") != NULL;
    if (f)
        fclose(f);
    CHECK(said, "the spectra CSV states the padding used (0 periods)");
    static const char *const outs[] = {"_recovered_modes.csv",
                                       "_thrust_qddot.csv", "_thrust_srs.csv",
                                       "_thrust_v0.csv", ".ini"};
    for (int k = 0; k < 2; k++)
        for (size_t i = 0; i < sizeof outs / sizeof outs[0]; i++) {
            snprintf(p, sizeof p, "%s/%s%s", ddir, base[k], outs[i]);
            unlink(p);
        }
}

/* ==== issue 4: interface_components other than 123456 ====================
 * A problem whose planes are exactly decoupled: the sample's LV, dummy and
 * composite (a straight stick along x, masses on the axis, diagonal
 * inertias) with the sample's DUMMY (beam + tip mass on the axis) as the
 * new spacecraft: its 6 cantilevered modes (core/stick dense solution)
 * are axial or x-y bending (components 1 2 6), or x-z bending or torsion
 * (3 4 5).  The bound with components 126 (or 345) must give the same Q_s
 * as the full 123456 run for the spacecraft modes of that set (the other
 * set's LV modes add exactly nothing to them), and zero for the others. */
static int pl_write_sc(const gm_sample *sm, const char *dir)
{
    const gm_cantilever *ca = &sm->dummy_cant;
    int S = ca->nmode;
    gm_mode md[6];
    gm_point pt[2] = {{116, GM_POINT_GRID, 0}, {201, GM_POINT_GRID, 0}};
    double sh[6 * 2 * 6];
    memset(sh, 0, sizeof sh);
    for (int k = 0; k < S; k++) {
        double w = sqrt(ca->lambda[k]);
        md[k] = (gm_mode){k + 1, k + 1, ca->lambda[k], w, w / (2 * M_PI), 1.0,
                          ca->lambda[k]};
        for (int c = 0; c < 6; c++) /* o-set = the tip's T1..R3 */
            sh[(k * 2 + 1) * 6 + c] = ca->phi[c + (size_t)ca->no * k];
    }
    gm_modeset ms;
    memset(&ms, 0, sizeof ms);
    ms.subcase = 1;
    ms.nmode = S;
    ms.mode = md;
    ms.npoint = 2;
    ms.point = pt;
    ms.shape = sh;
    gm_grid g[2];
    memset(g, 0, sizeof g);
    g[0].id = 116;
    g[1].id = 201;
    g[0].x[0] = sm->dummy.x[0];
    g[1].x[0] = sm->dummy.x[sm->dummy.nnode - 1];
    gm_op2_write_opts o;
    op2_write_opts_default(&o);
    o.word_bytes = 8;
    o.force = 1;
    gm_err e;
    gm_err_clear(&e);
    char path[800];
    snprintf(path, sizeof path, "%s/pl_modes.op2", dir);
    if (op2_write_modesets(path, &ms, 1, g, 2, &o, &e)) {
        fprintf(stderr, "pl_write_sc: %s\n", e.msg);
        return -1;
    }
    snprintf(path, sizeof path, "%s/pl_modes.csv", dir);
    FILE *f = fopen(path, "w");
    if (!f)
        return -1;
    fprintf(f, "mode,freq_hz,eigenvalue,zeta,m_T1,m_T2,m_T3,m_R1,m_R2,m_R3,"
               "genmass\n");
    for (int k = 0; k < S; k++) {
        fprintf(f, "%d,%.17g,%.17g,0.01", k + 1, md[k].cycles, ca->lambda[k]);
        for (int i = 0; i < 6; i++)
            fprintf(f, ",%.17g", ca->m_di[k + (size_t)S * i]);
        fprintf(f, ",1\n");
    }
    fclose(f);
    snprintf(path, sizeof path, "%s/pl_rigid.csv", dir);
    f = fopen(path, "w");
    if (!f)
        return -1;
    fprintf(f, "T1,T2,T3,R1,R2,R3\n");
    for (int r = 0; r < 6; r++)
        for (int c = 0; c < 6; c++)
            fprintf(f, "%.17g%s", ca->M_ii[r + 6 * c], c < 5 ? "," : "\n");
    fclose(f);
    return 0;
}

/* Q_s array of case k of a run summary into q (at most nmax). */
static int pl_case_qs(const char *json, int k, double *q, int nmax)
{
    const char *p = strstr(json, "\"cases\":[");
    for (int j = 0; p && j <= k; j++)
        p = strstr(p + 1, "{\"form\":");
    p = p ? strstr(p, "\"Q_s\":[") : NULL;
    if (!p)
        return -1;
    p += 7;
    int n = 0;
    while (n < nmax && *p && *p != ']') {
        char *end;
        q[n++] = strtod(p, &end);
        p = *end == ',' ? end + 1 : end;
    }
    return n;
}

/* Whole file into a malloc'd NUL-terminated buffer (NULL on failure). */
static char *slurp(const char *path)
{
    FILE *f = fopen(path, "rb");
    if (!f)
        return NULL;
    fseek(f, 0, SEEK_END);
    long n = ftell(f);
    rewind(f);
    char *b = n >= 0 ? malloc((size_t)n + 1) : NULL;
    if (b && fread(b, 1, (size_t)n, f) != (size_t)n) {
        free(b);
        b = NULL;
    }
    if (b)
        b[n] = 0;
    fclose(f);
    return b;
}

/* Two text files compared token by token (whitespace separated): the
 * largest |a - b| / max(|a|, |b|, 1e-9 of the largest |number| of the
 * files) over numeric tokens; a differing non-numeric token, a different
 * token count or an unreadable file gives INFINITY. */
/* Separators of text_compare's tokens. */
static int tc_sep(char c)
{
    return c == ' ' || c == ',' || c == '\t' || c == '\r' || c == '\n';
}

static double text_compare(const char *p1, const char *p2)
{
    /* tokens are scanned by hand and copied before strtod: libc string
       calls on the multi-MB text (strspn, strtod) are checked over the
       whole rest of the string by ASan's strict_string_checks, which made
       this loop quadratic (over 15 CPU-minutes in the CI's ASan stage) */
    char *t[2] = {slurp(p1), slurp(p2)};
    double worst = t[0] && t[1] ? 0 : INFINITY, vmax = 0;
    for (int pass = 0; pass < 2 && worst < INFINITY; pass++) {
        const char *a = t[0], *b = t[1];
        for (;;) {
            while (*a && tc_sep(*a))
                a++;
            while (*b && tc_sep(*b))
                b++;
            size_t na = 0, nb = 0;
            while (a[na] && !tc_sep(a[na]))
                na++;
            while (b[nb] && !tc_sep(b[nb]))
                nb++;
            if (!na || !nb) {
                if (na || nb)
                    worst = INFINITY;
                break;
            }
            char ta[64], tb[64];
            int num = na < sizeof ta && nb < sizeof tb;
            double x = 0, y = 0;
            if (num) {
                memcpy(ta, a, na);
                ta[na] = '\0';
                memcpy(tb, b, nb);
                tb[nb] = '\0';
                char *ea, *eb;
                x = strtod(ta, &ea);
                y = strtod(tb, &eb);
                num = ea == ta + na && eb == tb + nb;
            }
            if (!num) { /* not a number */
                if (na != nb || memcmp(a, b, na))
                    worst = INFINITY;
            } else if (pass == 0) {
                vmax = fmax(vmax, fmax(fabs(x), fabs(y)));
            } else {
                double sc = fmax(fmax(fabs(x), fabs(y)), 1e-9 * vmax);
                if (sc > 0)
                    worst = fmax(worst, fabs(x - y) / sc);
            }
            a += na;
            b += nb;
        }
    }
    free(t[0]);
    free(t[1]);
    return worst;
}

static void components_checks(const char *demo_dir);

/* Issue 15: the composite's rigid-body modes come out of the sample's
 * eigensolver in a basis that depends on OPENBLAS_NUM_THREADS (an equally
 * valid delivery each time).  The bounds must not depend on it: every
 * case's Q_s (the JSON summary, 9 digits) and every value of the punch
 * result file (7 digits) agree between a 1-thread and a 2-thread demo.
 * On the code before issue 15 the Q_s differed by up to 21 %. */
static void demo_threads_checks(void)
{
    char dir[2][32] = {"/tmp/gmss_thr1_XXXXXX", "/tmp/gmss_thr2_XXXXXX"};
    char args[256], *js[2] = {NULL, NULL};
    const char *old = getenv("OPENBLAS_NUM_THREADS");
    char *keep = old ? strdup(old) : NULL;
    for (int t = 0; t < 2; t++) {
        CHECK(mkdtemp(dir[t]) != NULL, "threads: scratch dir");
        setenv("OPENBLAS_NUM_THREADS", t ? "2" : "1", 1);
        snprintf(args, sizeof args, "demo '%s' --json", dir[t]);
        int rc = run(args);
        CHECK(rc == 0, "demo with OPENBLAS_NUM_THREADS=%d runs (%s)", t + 1,
              err_);
        js[t] = strdup(out_);
    }
    if (keep)
        setenv("OPENBLAS_NUM_THREADS", keep, 1);
    else
        unsetenv("OPENBLAS_NUM_THREADS");
    free(keep);
    /* the premise: the two deliveries differ (only noted: another BLAS
       may happen to give the same basis) */
    char c1[128], c2[128];
    snprintf(c1, sizeof c1, "%s/event_qddot.csv", dir[0]);
    snprintf(c2, sizeof c2, "%s/event_qddot.csv", dir[1]);
    double dq = text_compare(c1, c2);
    printf("# composite modal accelerations of the two runs differ by %.3g "
           "(relative; the rigid-body basis)\n", dq);
    double worst = 0;
    int ncase = 0, nq = 0;
    for (int k = 0; js[0] && js[1] && k < 16; k++) {
        double q1[128], q2[128];
        int n1 = pl_case_qs(js[0], k, q1, 128);
        int n2 = pl_case_qs(js[1], k, q2, 128);
        if (n1 < 0 && n2 < 0)
            break;
        ncase++;
        if (n1 != n2 || n1 <= 0) {
            worst = INFINITY;
            break;
        }
        double qmax = 0;
        for (int s = 0; s < n1; s++)
            qmax = fmax(qmax, q1[s]);
        for (int s = 0; s < n1; s++) {
            double sc = fmax(fmax(q1[s], q2[s]), 1e-9 * qmax);
            worst = fmax(worst, fabs(q1[s] - q2[s]) / sc);
            nq++;
        }
    }
    CHECK(ncase >= 1 && worst < 1e-7,
          "demo, OPENBLAS_NUM_THREADS=1 and =2: Q_s of %d cases (%d values) "
          "agree to %.2e (relative; 9 printed digits)", ncase, nq, worst);
    snprintf(c1, sizeof c1, "%s/gmss_sample.pch", dir[0]);
    snprintf(c2, sizeof c2, "%s/gmss_sample.pch", dir[1]);
    double wp = text_compare(c1, c2);
    CHECK(wp < 2e-6, "demo, OPENBLAS_NUM_THREADS=1 and =2: every bound in "
          "gmss_sample.pch agrees to %.2e (relative; 7 printed digits)", wp);
    free(js[0]);
    free(js[1]);
    snprintf(args, sizeof args, "rm -rf '%s'", dir[0]);
    CHECK(system(args) == 0, "threads: scratch dir removed");
    /* the second demo serves the interface-components checks (one demo
       run fewer for this long test) */
    components_checks(dir[1]);
}

/* demo_dir: a directory the demo has written (removed at the end), or
 * NULL: write one here. */
static void components_checks(const char *demo_dir)
{
    char dir[64] = "/tmp/gmss_comps_XXXXXX";
    char args[2048], job[800];
    if (demo_dir) {
        snprintf(dir, sizeof dir, "%s", demo_dir);
    } else {
        CHECK(mkdtemp(dir) != NULL, "components: scratch dir");
        snprintf(args, sizeof args, "demo '%s'", dir);
        CHECK(run(args) == 0, "components: demo writes the sample (%s)",
              err_);
    }
    gm_sample sm;
    gm_err e;
    gm_err_clear(&e);
    if (sample_build(NULL, &sm, &e)) {
        CHECK(0, "components: sample built (%s)", e.msg);
        return;
    }
    CHECK(pl_write_sc(&sm, dir) == 0, "the dummy as the new spacecraft "
          "(OP2 with geometry, table, rigid mass) written");
    /* which set each spacecraft mode belongs to, from its participation */
    const gm_cantilever *ca = &sm.dummy_cant;
    int S = ca->nmode, inplane[6];
    for (int k = 0; k < S; k++) {
        double a = 0, b = 0;
        for (int i = 0; i < 6; i++) {
            double v = ca->m_di[k + (size_t)S * i] * ca->m_di[k + (size_t)S * i] /
                       ca->M_ii[i + 6 * i];
            if (i == 0 || i == 1 || i == 5)
                a += v;
            else
                b += v;
        }
        inplane[k] = a > b;
        CHECK(fmin(a, b) < 1e-20 * fmax(a, b), "spacecraft mode %d (%.4g Hz) "
              "is %s (other plane's effective-mass fraction %.1e)", k + 1,
              sqrt(ca->lambda[k]) / (2 * M_PI),
              a > b ? "in the x-y plane" : "out of it", fmin(a, b));
    }
    static const char *const sets[3] = {"123456", "126", "345"};
    double q[3][2][8];
    int nq[3][2];
    for (int c = 0; c < 3; c++) {
        char ed[200], base[32];
        snprintf(ed, sizeof ed, "[inputs]|interface_components|%s", sets[c]);
        const char *const edits[7] = {
            ed, "[inputs]|spacecraft_modes|pl_modes.op2",
            "[inputs]|spacecraft_table|pl_modes.csv",
            "[inputs]|spacecraft_rigid_mass|pl_rigid.csv",
            "[bounds]|form|paper,srs-coupled", "[bounds]|combine_lv|rss",
            "[bounds]|combine_sc|rss"};
        snprintf(base, sizeof base, "pl_%s", sets[c]);
        rt_variant(dir, base, edits, 7, job, sizeof job);
        snprintf(args, sizeof args, "bound '%s' --json", job);
        int rc = run(args);
        CHECK(rc == 0, "interface_components = %s runs (%s)", sets[c], err_);
        for (int k = 0; k < 2; k++)
            nq[c][k] = rc == 0 ? pl_case_qs(out_, k, q[c][k], 8) : -1;
        if (c == 1)
            CHECK(strstr(out_, "\"dummy_modes_uncoupled\":3") != NULL,
                  "126: the dummy's 3 out-of-plane modes left out of the "
                  "recovery");
    }
    for (int c = 1; c < 3; c++)
        for (int k = 0; k < 2; k++) {
            double worst = nq[c][k] == S && nq[0][k] == S ? 0 : INFINITY;
            double qmax = 0, other = 0;
            int nset = 0, nneg = 0;
            for (int s = 0; s < S && worst < INFINITY; s++)
                qmax = fmax(qmax, q[0][k][s]);
            for (int s = 0; s < S && worst < INFINITY; s++) {
                int mine = (c == 1) == (inplane[s] != 0);
                if (mine) {
                    nset++;
                    /* a mode the in-plane event does not excite (its bound
                       below 1e-8 of the largest in both runs: the
                       out-of-plane rigid-body interface acceleration is
                       round-off, issue 15) is compared absolutely */
                    if (fmax(q[c][k][s], q[0][k][s]) < 1e-8 * qmax)
                        nneg++;
                    else
                        worst = fmax(worst, fabs(q[c][k][s] - q[0][k][s]) /
                                                q[0][k][s]);
                } else {
                    other = fmax(other, q[c][k][s] / qmax);
                }
            }
            CHECK(nset == 3 && nneg < 3 && worst < 1e-6 && other < 1e-9,
                  "components %s, %s form: Q_s of its %d spacecraft modes = "
                  "the 123456 run's (largest relative difference %.2e, %d "
                  "not excited: below 1e-8 of the largest in both); the "
                  "other plane's modes %.1e of the largest", sets[c],
                  k ? "srs-coupled" : "paper", nset, worst, nneg, other);
        }
    /* a single component is an interface too (ni = 1: axial only) */
    {
        const char *const edits[6] = {
            "[inputs]|interface_components|1",
            "[inputs]|spacecraft_modes|pl_modes.op2",
            "[inputs]|spacecraft_table|pl_modes.csv",
            "[inputs]|spacecraft_rigid_mass|pl_rigid.csv",
            "[bounds]|form|paper", "[bounds]|combine_lv|rss"};
        rt_variant(dir, "pl_1", edits, 6, job, sizeof job);
        snprintf(args, sizeof args, "bound '%s' --json", job);
        int rc = run(args);
        double q1[8];
        int n1 = rc == 0 ? pl_case_qs(out_, 0, q1, 8) : -1;
        /* the axial mode: the largest T1 effective mass */
        int ax = 0;
        for (int k = 1; k < S; k++)
            if (fabs(ca->m_di[k]) > fabs(ca->m_di[ax]))
                ax = k;
        CHECK(rc == 0 && n1 == S &&
                  fabs(q1[ax] - q[0][0][ax]) <= 1e-6 * q[0][0][ax],
              "interface_components = 1: Q_s of the axial mode %d = the "
              "123456 run's (%.9g, %.9g) (%s)", ax + 1, n1 == S ? q1[ax] : NAN,
              q[0][0][ax], err_);
    }
    /* the whole chain with a subset: gmss run (outputs, report) and the
       verification transient with n_i = 3 */
    {
        double ipk[2][6];
        for (int c = 0; c < 2; c++) {
            snprintf(args, sizeof args, "verify '%s/pl_%s.ini' --json", dir,
                     sets[c]);
            int rc = run(args);
            CHECK(rc == 0 && strstr(out_, "\"verify\""),
                  "verify with components %s runs (%s)", sets[c], err_);
            const char *v = strstr(out_, "\"interface_accel_peak\":[");
            char *end = v ? (char *)v + 24 : NULL;
            for (int i = 0; i < 6; i++) {
                ipk[c][i] = end ? strtod(end, &end) : NAN;
                if (end && *end == ',')
                    end++;
            }
        }
        CHECK(ipk[1][2] == 0 && ipk[1][3] == 0 && ipk[1][4] == 0,
              "126: the exact transient's interface accelerations T3 R1 R2 "
              "are zero (not in the interface)");
        double dv = 0;
        for (int i = 0; i < 6; i++)
            if (i == 0 || i == 1 || i == 5)
                dv = fmax(dv, fabs(ipk[1][i] - ipk[0][i]) / ipk[0][i]);
        CHECK(dv < 1e-5, "126: the exact coupled transient's interface "
              "acceleration peaks T1 T2 R3 (%.6g %.6g %.6g) = the 123456 "
              "run's (%.6g %.6g %.6g), largest difference %.1e",
              ipk[1][0], ipk[1][1], ipk[1][5], ipk[0][0], ipk[0][1],
              ipk[0][5], dv);
        int rc;
        snprintf(args, sizeof args, "run '%s/pl_126.ini'", dir);
        rc = run(args);
        CHECK(rc == 0, "gmss run with components 126 writes its outputs (%s)",
              err_);
    }
    sample_free(&sm);
    snprintf(args, sizeof args, "rm -rf '%s'", dir);
    CHECK(system(args) == 0, "components: scratch dir removed");
}

/* ==== issue 4: truncation data in the run (method §8) ====================
 * The sample's new-spacecraft modes (shapes at 116, 301..310 and CBAR
 * forces, from sample_build) with the lowest `nkeep` modes only, and the
 * frame's grid geometry (basic system), written as an OP2 with GEOM1
 * (8-byte words: doubles).  Returns 0 on success. */
static int tr_write_modes_g(const gm_sample *sm, int nkeep, const char *path,
                            double mo_scale);
static int tr_write_modes(const gm_sample *sm, int nkeep, const char *path)
{
    return tr_write_modes_g(sm, nkeep, path, 1.0);
}

/* The same with the sample's OGPWG (about the basic origin, from its own
 * mass summation, core/sample sample_gpwg) whose MO is scaled by mo_scale
 * (1: as computed; 0: no OGPWG table). */
static int tr_write_modes_g(const gm_sample *sm, int nkeep, const char *path,
                            double mo_scale)
{
    gm_modeset ms = sm->sc_modes;
    gm_elemres er[4];
    if (ms.nelemres > 4 || nkeep > ms.nmode)
        return -1;
    for (int32_t b = 0; b < ms.nelemres; b++) {
        er[b] = ms.elemres[b];
        er[b].nmode = nkeep;
    }
    ms.elemres = er;
    ms.nmode = nkeep;
    gm_grid g[GM_SAMPLE_SC_NODES];
    memset(g, 0, sizeof g);
    for (int k = 0; k < GM_SAMPLE_SC_NODES; k++) {
        g[k].id = k == 0 ? 116 : GM_SAMPLE_SC_GRID0 + k - 1;
        memcpy(g[k].x, sm->sc_xyz[k], sizeof g[k].x);
    }
    gm_op2_write_opts o;
    op2_write_opts_default(&o);
    o.word_bytes = 8;
    o.force = 1;
    gm_gpwg gw = sm->sc_gpwg;
    for (int k = 0; k < 36; k++)
        gw.mo[k] *= mo_scale;
    if (mo_scale != 0)
        o.gpwg = &gw;
    gm_err e;
    gm_err_clear(&e);
    int rc = op2_write_modesets(path, &ms, 1, g, GM_SAMPLE_SC_NODES, &o, &e);
    if (rc)
        fprintf(stderr, "tr_write_modes: %s\n", e.msg);
    return rc;
}

/* The number after key in case k (0-based) of a run summary. */
static double tr_case_num(const char *json, int k, const char *key)
{
    const char *q = strstr(json, "\"cases\":[");
    for (int j = 0; q && j <= k; j++) {
        q = strstr(q + 1, "{\"form\":");
    }
    return q ? num_after(q, key) : NAN;
}

static void truncation_checks(void)
{
    char dir[] = "/tmp/gmss_trunc_XXXXXX";
    char args[2048], job[800], path[800], ed[3][200];
    CHECK(mkdtemp(dir) != NULL, "truncation: scratch dir");
    snprintf(args, sizeof args, "demo '%s'", dir);
    CHECK(run(args) == 0, "truncation: demo writes the sample (%s)", err_);
    gm_sample sm;
    gm_err e;
    gm_err_clear(&e);
    if (sample_build(NULL, &sm, &e)) {
        CHECK(0, "truncation: sample built (%s)", e.msg);
        return;
    }
    /* the punch spacecraft of the sample carries no geometry: no data */
    snprintf(args, sizeof args, "bound '%s/sample.ini' --json", dir);
    int rc = run(args);
    CHECK(rc == 0 && strstr(out_, "\"truncation_data\":{\"phi_R\":\"none\""),
          "punch spacecraft (no geometry): no truncation data, said in the "
          "summary (%s)", err_);
    /* kept modes 10, 20, 40, all 60: the acceleration correction
       ||(phi_R - sum_s phi_s m_si) Rdd_i|| (method §8, [J-40]) */
    static const int keep[4] = {10, 20, 40, 60};
    double tacc[4][2], tload[4];
    for (int t = 0; t < 4; t++) {
        snprintf(path, sizeof path, "%s/newsc_%d.op2", dir, keep[t]);
        CHECK(tr_write_modes(&sm, keep[t], path) == 0,
              "spacecraft modes 1..%d with geometry written as OP2", keep[t]);
        snprintf(ed[0], sizeof ed[0], "[inputs]|spacecraft_modes|newsc_%d.op2",
                 keep[t]);
        const char *const edits[4] = {ed[0], "[bounds]|form|paper",
                                      "[bounds]|combine_lv|rss",
                                      "[inputs]|spacecraft_ltm|-"};
        char base[32];
        snprintf(base, sizeof base, "tr_keep%d", keep[t]);
        rt_variant(dir, base, edits, 4, job, sizeof job);
        snprintf(args, sizeof args, "bound '%s' --json", job);
        rc = run(args);
        CHECK(rc == 0 &&
                  strstr(out_, "\"truncation_data\":{\"phi_R\":\"geometry\""),
              "%d modes: the run takes phi_R from the OP2 geometry (%s)",
              keep[t], err_);
        tacc[t][0] = tr_case_num(out_, 0, "\"trunc_acc_max\":");
        tacc[t][1] = tr_case_num(out_, 0, "\"trunc_acc_rel\":");
        tload[t] = tr_case_num(out_, 0, "\"trunc_load_max\":");
        printf("# %d modes kept: acceleration correction %.6g (%.3g of the "
               "largest acceleration bound)\n",
               keep[t], tacc[t][0], tacc[t][1]);
    }
    CHECK(tacc[3][1] < 1e-9,
          "all 60 modes kept: the acceleration truncation correction "
          "vanishes to rounding (%.2e of the largest bound, %.3g m/s^2)",
          tacc[3][1], tacc[3][0]);
    /* the largest correction over the DOFs is not monotone in the number
       of modes (the residual at one DOF is not; its mass-weighted sum, the
       residual mass, is): 10 modes 53.0, 20 modes 67.0 m/s^2 */
    CHECK(tacc[0][1] > 1e-2 && tacc[1][1] > 1e-2 && tacc[2][1] > 1e-3 &&
              tacc[2][0] < 0.1 * fmin(tacc[0][0], tacc[1][0]) &&
              tacc[3][0] < 1e-9 * tacc[2][0],
          "truncated: correction nonzero (%.4g, %.4g, %.4g m/s^2 with 10, "
          "20, 40 modes) and shrinking to %.3g with all 60",
          tacc[0][0], tacc[1][0], tacc[2][0], tacc[3][0]);
    CHECK(tload[0] == 0 && tload[3] == 0,
          "no LTM_static in the run: no member-load correction");
    /* a different route to phi_R: -K_oo^-1 K_oi from the sample's K and M
       (OP4, CHOLMOD) with the same 20-mode shapes: the same correction */
    {
        int n = sm.newsc.ndof;
        fx_op4_matrix mk[1] = {{"KAA", n, n, 6, sm.newsc.K}};
        fx_op4_matrix mm[1] = {{"MAA", n, n, 6, sm.newsc.M}};
        fx_op4_opts oo = {1, 0, 0, 2, FX_OP4_NONBIGMAT};
        snprintf(path, sizeof path, "%s/k.op4", dir);
        int w = fx_op4_write(path, mk, 1, &oo);
        snprintf(path, sizeof path, "%s/m.op4", dir);
        w |= fx_op4_write(path, mm, 1, &oo);
        CHECK(w == 0, "K and M written as OP4");
        const char *const edits[6] = {
            "[inputs]|spacecraft_modes|newsc_20.op2", "[bounds]|form|paper",
            "[bounds]|combine_lv|rss", "[inputs]|spacecraft_rigid_mass|-",
            "[inputs]|spacecraft_k|k.op4", "[inputs]|spacecraft_m|m.op4"};
        rt_variant(dir, "tr_km20", edits, 6, job, sizeof job);
        snprintf(args, sizeof args, "bound '%s' --json", job);
        rc = run(args);
        double t = tr_case_num(out_, 0, "\"trunc_acc_max\":");
        CHECK(rc == 0 && strstr(out_, "\"truncation_data\":{\"phi_R\":\"K/M\""),
              "K/M route: phi_R from the matrices (%s)", err_);
        CHECK(fabs(t - tacc[1][0]) <= 1e-6 * tacc[1][0],
              "20 modes: correction with phi_R from K and M %.9g = with the "
              "geometric phi_R %.9g", t, tacc[1][0]);
    }
    /* the interface acceleration of the corrections ([bounds]
       interface_acc, default max): the summary's peak of the M0-loaded
       interface acceleration max_t|sum_l Psi_il Qdd_l(t)| against CGW's
       rigid-payload interface acceleration peaks (core/cgw forms Psi V1''
       itself), the [J-41] values below it warned about, and the bound at
       the interface grid = the rule's value */
    {
        static const char *const rule[3] = {"j41", "peak", "max"};
        double pk[6] = {0}, cg[6] = {0}, jr[6] = {0};
        for (int q = 0; q < 3; q++) {
            char ra[64];
            snprintf(ra, sizeof ra, "[bounds]|interface_acc|%s", rule[q]);
            const char *const edits[4] = {
                "[inputs]|spacecraft_modes|newsc_60.op2",
                "[bounds]|form|paper", "[bounds]|combine_lv|rss",
                q == 2 ? "[bounds]|truncation|on" : ra};
            char base[32];
            snprintf(base, sizeof base, "tr_iacc_%s", rule[q]);
            rt_variant(dir, base, edits, 4, job, sizeof job);
            snprintf(args, sizeof args, "verify '%s' --json", job);
            rc = run(args);
            const char *ia = strstr(out_, "\"interface_acc\":{");
            const char *pm = ia ? strstr(ia, "\"peak_m0\":[") : NULL;
            const char *jj = ia ? strstr(ia, "\"j41_rss\":[") : NULL;
            const char *cw = strstr(out_, "\"rigid_payload_interface_accel_"
                                          "peak\":[");
            char want[64];
            snprintf(want, sizeof want, "\"rule\":\"%s\"", rule[q]);
            CHECK(rc == 0 && ia && pm && jj && cw && strstr(ia, want),
                  "verify, interface_acc %s%s: summary has the interface "
                  "acceleration block (%s)", rule[q],
                  q == 2 ? " (the default)" : "", err_);
            if (!(rc == 0 && ia && pm && jj && cw))
                continue;
            pm = strchr(pm, '[');
            jj = strchr(jj, '[');
            cw = strchr(cw, '[');
            double wcg = 0;
            for (int i = 0; i < 6; i++) {
                pk[i] = strtod(pm + 1, (char **)&pm);
                jr[i] = strtod(jj + 1, (char **)&jj);
                cg[i] = strtod(cw + 1, (char **)&cw);
                wcg = fmax(wcg, fabs(pk[i] - cg[i]) / fmax(cg[0], 1e-300));
            }
            CHECK(wcg < 1e-5,
                  "peak of sum_l Psi_il Qdd_l(t) T1..R3 %.6g %.6g %.6g %.6g "
                  "%.6g %.6g = CGW's rigid-payload interface peaks %.6g "
                  "%.6g %.6g %.6g %.6g %.6g (%.1e of T1)", pk[0], pk[1],
                  pk[2], pk[3], pk[4], pk[5], cg[0], cg[1], cg[2], cg[3],
                  cg[4], cg[5], wcg);
            CHECK(strstr(ia, "\"j41_below_peak\":[\"T3\",\"R2\"]") &&
                      jr[2] < pk[2] && jr[4] < pk[4] &&
                      strstr(err_, "component 3 T3: the [J-41] bound") &&
                      strstr(err_, "component 5 R2: the [J-41] bound"),
                  "[J-41] RSS T3 %.4g < %.4g and R2 %.4g < %.4g: listed in "
                  "the summary and warned about with both numbers", jr[2],
                  pk[2], jr[4], pk[4]);
        }
    }
    /* method §1.2: M_ii against the file's grid point weight generator.
       The sample's OGPWG (about the basic origin, the sample's own mass
       summation over its nodes) moved to grid 116 equals the table's M_ii
       (the sample's stick_cantilever, phi_R from K) and the K/M route's;
       MO x 1.1 gives the warning naming the file and both numbers, and an
       error with gpwg_check = error */
    {
        double dg[3] = {NAN, NAN, NAN};
        const char *what[3] = {"table M_ii", "K/M M_ii", "no OGPWG"};
        for (int q = 0; q < 3; q++) {
            if (q == 2) {
                snprintf(path, sizeof path, "%s/newsc_nogpwg.op2", dir);
                CHECK(tr_write_modes_g(&sm, 60, path, 0) == 0,
                      "spacecraft OP2 without OGPWG written");
            }
            const char *const e0[2] = {"[inputs]|spacecraft_modes|"
                                       "newsc_60.op2",
                                       "[bounds]|form|paper"};
            const char *const e1[5] = {
                "[inputs]|spacecraft_modes|newsc_20.op2",
                "[bounds]|form|paper", "[inputs]|spacecraft_rigid_mass|-",
                "[inputs]|spacecraft_k|k.op4", "[inputs]|spacecraft_m|m.op4"};
            const char *const e2[2] = {"[inputs]|spacecraft_modes|"
                                       "newsc_nogpwg.op2",
                                       "[bounds]|form|paper"};
            rt_variant(dir, "tr_gpwg", q == 0 ? e0 : q == 1 ? e1 : e2,
                       q == 1 ? 5 : 2, job, sizeof job);
            snprintf(args, sizeof args, "bound '%s' --json", job);
            rc = run(args);
            const char *gp = strstr(out_, "\"gpwg\":{");
            if (q < 2) {
                dg[q] = gp ? num_after(gp, "\"max_rel_diff\":") : NAN;
                CHECK(rc == 0 && gp && strstr(gp, "\"checked\":1") &&
                          strstr(gp, q ? "\"M_ii_from\":\"K/M\""
                                       : "\"M_ii_from\":\"table\"") &&
                          dg[q] < 1e-9 && !strstr(err_, "grid point weight"),
                      "%s = the sample's OGPWG moved from the origin to grid "
                      "116: largest difference %.2e of the diagonal, no "
                      "warning (%s)", what[q], dg[q], err_);
            } else {
                CHECK(rc == 0 && gp && strstr(gp, "\"present\":0"),
                      "no OGPWG in the file: said in the summary (%s)", err_);
            }
        }
        snprintf(path, sizeof path, "%s/newsc_gpwg11.op2", dir);
        CHECK(tr_write_modes_g(&sm, 60, path, 1.1) == 0,
              "spacecraft OP2 with its OGPWG's MO x 1.1 written");
        const char *const et[2] = {"[inputs]|spacecraft_modes|"
                                   "newsc_gpwg11.op2",
                                   "[bounds]|form|paper"};
        rt_variant(dir, "tr_gpwg11", et, 2, job, sizeof job);
        snprintf(args, sizeof args, "bound '%s' --json", job);
        rc = run(args);
        const char *gp = strstr(out_, "\"gpwg\":{");
        double d11 = gp ? num_after(gp, "\"max_rel_diff\":") : NAN;
        char m11[32];
        snprintf(m11, sizeof m11, "%.9g", 1.1 * sm.sc_cant.M_ii[0]);
        CHECK(rc == 0 && fabs(d11 - 0.1 / 1.1) < 1e-6 &&
                  strstr(err_, "warning") &&
                  strstr(err_, "newsc_gpwg11.op2") &&
                  strstr(err_, "grid point weight generator") &&
                  strstr(err_, m11),
              "MO x 1.1: largest difference %.6f (= 0.1/1.1) and a warning "
              "naming the file and the OGPWG mass %s (%s)", d11, m11, err_);
        const char *const es[3] = {"[inputs]|spacecraft_modes|"
                                   "newsc_gpwg11.op2",
                                   "[bounds]|form|paper",
                                   "[inputs]|gpwg_check|error"};
        rt_variant(dir, "tr_gpwg11s", es, 3, job, sizeof job);
        snprintf(args, sizeof args, "bound '%s'", job);
        rc = run(args);
        CHECK(rc == 1 && strstr(err_, "gpwg_check = error") &&
                  strstr(err_, "newsc_gpwg11.op2") && strstr(err_, m11),
              "gpwg_check = error: exit 1 naming the file and the numbers "
              "(%s)", err_);
        /* the demo's own spacecraft OP2 (32-bit words: float32 MO, the
           30 m transfer cancels digits): checked, within the tolerance */
        const char *const ed2[2] = {"[inputs]|spacecraft_modes|"
                                    "newsc_modes.op2",
                                    "[bounds]|form|paper"};
        rt_variant(dir, "tr_gpwg_demo", ed2, 2, job, sizeof job);
        snprintf(args, sizeof args, "bound '%s' --json", job);
        rc = run(args);
        gp = strstr(out_, "\"gpwg\":{");
        double dd = gp ? num_after(gp, "\"max_rel_diff\":") : NAN;
        CHECK(rc == 0 && gp && strstr(gp, "\"checked\":1") && dd < 1e-4 &&
                  strstr(out_, "\"truncation_data\":{\"phi_R\":"
                               "\"geometry\"") &&
                  !strstr(err_, "grid point weight generator"),
              "the demo's newsc_modes.op2 (32-bit): geometry truncation data "
              "and the OGPWG check, largest difference %.2e, no warning "
              "(%s)", dd, err_);
    }
    /* truncation = off: no correction even with the data */
    {
        const char *const edits[4] = {"[inputs]|spacecraft_modes|newsc_10.op2",
                                      "[bounds]|form|paper",
                                      "[bounds]|combine_lv|rss",
                                      "[bounds]|truncation|off"};
        rt_variant(dir, "tr_off", edits, 4, job, sizeof job);
        snprintf(args, sizeof args, "bound '%s' --json", job);
        rc = run(args);
        CHECK(rc == 0 && tr_case_num(out_, 0, "\"trunc_acc_max\":") == 0,
              "truncation = off: correction 0 (%s)", err_);
    }
    /* complex eigenvectors as the spacecraft modes: refused, not run on
       their real parts (the reader keeps those, with a notice) */
    {
        snprintf(path, sizeof path, "%s/cplx_sc.op2", dir);
        static const int32_t cm_id[2] = {1, 2}, cm_pt[2] = {1, 2};
        static const double cm_eig[2] = {3.5e3, 4.1e3}, cm_gm[2] = {1, 1};
        fixture_modes fm;
        memset(&fm, 0, sizeof fm);
        fm.subcase = 1;
        fm.nmode = 2;
        fm.mode_id = cm_id;
        fm.eigenvalue = cm_eig;
        fm.genmass = cm_gm;
        fm.with_lama = 1;
        fm.with_vectors = 1;
        fm.npoint = 2;
        fm.point_id = cm_pt;
        fm.complex_vectors = 1;
        gm_err fe;
        gm_err_clear(&fe);
        CHECK(fixture_op2_write(path, 0, 4, &fm, &fe) == 0,
              "complex spacecraft modes written (%s)", fe.msg);
        static const char *const key[2] = {"spacecraft_modes",
                                           "composite_modes"};
        static const char *const what[2] = {"spacecraft modes: ",
                                            "composite modes: "};
        for (int w = 0; w < 2; w++) {
            char ed[96], base[32];
            snprintf(ed, sizeof ed, "[inputs]|%s|cplx_sc.op2", key[w]);
            snprintf(base, sizeof base, "tr_cplx_%d", w);
            const char *const edits[3] = {ed, "[bounds]|form|paper",
                                          "[bounds]|combine_lv|rss"};
            rt_variant(dir, base, edits, 3, job, sizeof job);
            snprintf(args, sizeof args, "bound '%s' --json", job);
            rc = run(args);
            CHECK(rc == 1 && strstr(err_, what[w])
                      && strstr(err_, "cplx_sc.op2")
                      && strstr(err_, "complex eigenvectors")
                      && strstr(err_, "real normal modes"),
                  "complex %s: exit 1, refused and named (rc %d: %s)",
                  key[w], rc, err_);
        }
        /* issue 19: convert and modes refuse them too (they wrote / listed
           the real parts as real modes, a conjugate pair twice) */
        static const char *const cmd[2] = {"convert '%s' '%s/cplx_out.op2'",
                                           "modes '%s'"};
        static const char *const cmdname[2] = {"convert", "modes"};
        for (int w = 0; w < 2; w++) {
            snprintf(args, sizeof args, cmd[w], path, dir);
            rc = run(args);
            char out_path[600];
            snprintf(out_path, sizeof out_path, "%s/cplx_out.op2", dir);
            CHECK(rc == 1 && strstr(err_, "cplx_sc.op2")
                      && strstr(err_, "complex eigenvectors")
                      && strstr(err_, "real normal modes")
                      && access(out_path, F_OK) != 0,
                  "complex modes, %s: exit 1, refused and named, nothing "
                  "written (rc %d: %s)", cmdname[w], rc, err_);
        }
    }
    /* combine_sc = weighted with weights_sc = FILE: W_s(f_s) [R-40] over
       the spacecraft modes, here on 2 modes (9.32 and 10.06 Hz) and the
       table 5 Hz 0.4, 20 Hz 1.6 (linear).  Hand computation: every grid
       displacement bound D_b = sqrt(sum_s (W_s phi_bs Q_s)^2) with W_s
       interpolated here, phi_bs the sample's shapes, Q_s the summary's */
    {
        snprintf(path, sizeof path, "%s/newsc_2.op2", dir);
        CHECK(tr_write_modes(&sm, 2, path) == 0, "2-mode spacecraft written");
        snprintf(path, sizeof path, "%s/wsc.csv", dir);
        FILE *f = fopen(path, "w");
        if (f) {
            fputs("freq_hz,weight\n5,0.4\n20,1.6\n", f);
            fclose(f);
        }
        /* no LTM run: the hand sum has no displacement truncation
           correction (DTM_static, issue 16) */
        const char *const edits[10] = {
            "[inputs]|spacecraft_modes|newsc_2.op2", "[bounds]|form|paper",
            "[bounds]|combine_lv|rss", "[bounds]|combine_sc|weighted",
            "[bounds]|weights_sc|wsc.csv", "[outputs]|op2|no",
            "[outputs]|punch|no", "[outputs]|html|no", "[outputs]|hdf5|yes",
            "[inputs]|spacecraft_ltm|-"};
        rt_variant(dir, "tr_wsc", edits, 10, job, sizeof job);
        snprintf(args, sizeof args, "run '%s' --json", job);
        rc = run(args);
        CHECK(rc == 0, "combine_sc = weighted, weights_sc = FILE runs (%s)",
              err_);
        double q[2];
        int nq = rc == 0 ? pl_case_qs(out_, 0, q, 2) : -1;
        const gm_modeset *ms = &sm.sc_modes;
        double W[2];
        for (int k = 0; k < 2; k++)
            W[k] = 0.4 + 1.2 * (ms->mode[k].cycles - 5) / 15;
        gm_read_opts ro;
        gm_read_opts_default(&ro);
        ro.want_results = 1;
        gm_file rf;
        gm_file_init(&rf);
        snprintf(path, sizeof path, "%s/tr_wsc.h5", dir);
        int rr = gm_read_any(path, &ro, &rf, &e);
        const gm_resultset *set =
            rr == 0 && rf.results ? gm_results_find_set(rf.results, 1) : NULL;
        const gm_gridres *gd = NULL;
        for (int32_t g = 0; set && g < set->ngridres; g++)
            if (set->gridres[g].quantity == GM_QTY_DISPLACEMENT)
                gd = &set->gridres[g];
        double worst = gd && nq == 2 ? 0 : INFINITY, dmax = 0;
        int nval = 0;
        for (int32_t j = 0; gd && j < gd->npoint; j++) {
            int p = gm_modeset_point_index(ms, gd->point[j].id);
            for (int c = 0; p >= 0 && c < 6; c++) {
                double v = 0;
                for (int k = 0; k < 2; k++) {
                    double t = W[k] * ms->shape[((size_t)k * ms->npoint + p) *
                                                6 + c] * q[k];
                    v += t * t;
                }
                v = sqrt(v);
                dmax = fmax(dmax, v);
                worst = fmax(worst, fabs(gd->value[(size_t)j * 6 + c] - v));
                nval++;
            }
        }
        CHECK(nval == 66 && worst <= 1e-8 * dmax,
              "weights_sc table: %d displacement bounds = the hand "
              "sqrt(sum (W_s phi Q_s)^2), W_s = %.6f, %.6f (largest "
              "difference %.2e of %.4g) (%s)", nval, W[0], W[1], worst, dmax,
              rr ? e.msg : "");
        gm_file_free(&rf);
        /* a table that does not cover a spacecraft frequency */
        snprintf(path, sizeof path, "%s/wsc.csv", dir);
        f = fopen(path, "w");
        if (f) {
            fputs("freq_hz,weight\n10,1\n20,1\n", f);
            fclose(f);
        }
        snprintf(args, sizeof args, "bound '%s'", job);
        rc = run(args);
        CHECK(rc == 1 && strstr(err_, "weights_sc") &&
                  strstr(err_, "wsc.csv") && strstr(err_, "mode 1"),
              "a weights_sc table that misses mode 1's 9.32 Hz: error naming "
              "the table and the mode (%s)", err_);
    }
    /* output coordinate systems of the interface grid: the composite
       modes as an OP2 with GEOM1 (LV grids 101..116 on the x axis) whose
       grid 116 has cd = cdi, the spacecraft OP2 with cd 0 */
    for (int cdi = 0; cdi < 2; cdi++) {
        gm_grid g[GM_SAMPLE_LV_NODES];
        memset(g, 0, sizeof g);
        for (int k = 0; k < GM_SAMPLE_LV_NODES; k++) {
            g[k].id = GM_SAMPLE_LV_GRID0 + k;
            g[k].x[0] = sm.lv.x[k];
        }
        g[GM_SAMPLE_LV_NODES - 1].cd = cdi;
        gm_op2_write_opts o;
        op2_write_opts_default(&o);
        o.word_bytes = 8;
        o.force = 1;
        snprintf(path, sizeof path, "%s/comp_cd%d.op2", dir, cdi);
        int w = op2_write_modesets(path, &sm.comp_modes, 1, g,
                                   GM_SAMPLE_LV_NODES, &o, &e);
        CHECK(w == 0, "composite modes with grid 116 in cd %d written (%s)",
              cdi, e.msg);
        /* its summary table from the same in-process solution (the demo's
           rigid-mode eigenvalues are rounding noise that differs between
           builds, e.g. under valgrind) */
        snprintf(path, sizeof path, "%s/comp_cd.csv", dir);
        FILE *f = fopen(path, "w");
        if (f) {
            fputs("mode,eigenvalue,genmass,zeta\n", f);
            for (int32_t k = 0; k < sm.comp_modes.nmode; k++)
                fprintf(f, "%d,%.17g,1,%.17g\n", sm.comp_modes.mode[k].id,
                        sm.comp_modes.mode[k].eigenvalue, sm.comp_zeta[k]);
            fclose(f);
        }
        char ec[80], base[32];
        snprintf(ec, sizeof ec, "[inputs]|composite_modes|comp_cd%d.op2", cdi);
        const char *const edits[5] = {ec, "[inputs]|spacecraft_modes|"
                                      "newsc_60.op2", "[bounds]|form|paper",
                                      "[bounds]|combine_lv|rss",
                                      "[inputs]|composite_table|comp_cd.csv"};
        snprintf(base, sizeof base, "tr_cd%d", cdi);
        rt_variant(dir, base, edits, 5, job, sizeof job);
        snprintf(args, sizeof args, "bound '%s' --json", job);
        rc = run(args);
        if (cdi == 0)
            CHECK(rc == 0, "composite and spacecraft both in cd 0: runs (%s)",
                  err_);
        else
            CHECK(rc == 1 && strstr(err_, "interface grid 116") &&
                      strstr(err_, "output coordinate system 0") &&
                      strstr(err_, "but 1 in") &&
                      strstr(err_, "comp_cd1.op2") &&
                      strstr(err_, "newsc_60.op2"),
                  "interface grid in cd 1 (composite) and cd 0 (spacecraft): "
                  "clear error naming both files (%s)", err_);
    }
    sample_free(&sm);
    snprintf(args, sizeof args, "rm -rf '%s'", dir);
    CHECK(system(args) == 0, "truncation: scratch dir removed");
}

/* ==== LTM_static in the run (method §1.4, §8) ==============================
 * [inputs] spacecraft_ltm: the sample's LTM run (core/sample.c: K_oo solve
 * under the inertial loads of unit interface accelerations, not the modes)
 * written as an OP2 of static subcases; the spacecraft modes truncated to
 * 10 / 20 / 40 / all 60 (tr_write_modes).  References: the completeness
 * identity (all modes: the correction vanishes) and the sample's own exact
 * coupled transient of the PHYSICAL LV + new-SC model
 * (ref_coupled_member_peaks.csv: every DOF, no modal truncation). */

/* Write the sample's LTM result sets to path as OP2 (8-byte words);
 * nset < 6 keeps the first nset subcases, drop_last drops the last element
 * of every CBAR block, move_iface gives grid 116 a T1 displacement. */
static int ltm_write(const gm_sample *sm, const char *path, int nset,
                     int drop_last, int move_iface, int renumber)
{
    gm_results r = sm->sc_ltm;
    /* the frame's geometry too (basic system); move_iface 2: grid 305
       1 mm off (a different model) */
    gm_grid geo[GM_SAMPLE_SC_NODES];
    memset(geo, 0, sizeof geo);
    for (int k = 0; k < GM_SAMPLE_SC_NODES; k++) {
        geo[k].id = k == 0 ? 116 : GM_SAMPLE_SC_GRID0 + k - 1;
        memcpy(geo[k].x, sm->sc_xyz[k], sizeof geo[k].x);
    }
    if (move_iface == 2)
        geo[5].x[1] += 1e-3;
    r.grid = geo;
    r.ngrid = GM_SAMPLE_SC_NODES;
    gm_resultset sets[6];
    gm_elemres er[6];
    gm_gridres gr[6];
    double *gv[6] = {0};
    r.nset = nset;
    r.set = sets;
    for (int k = 0; k < nset; k++) {
        sets[k] = sm->sc_ltm.set[k];
        /* renumber: subcases 16, 15, ..., 11 for T1 .. R3, written in
           ascending subcase order */
        if (renumber)
            sets[k] = sm->sc_ltm.set[5 - k];
        if (renumber)
            sets[k].subcase = 11 + k;
        er[k] = sets[k].elemres[0];
        gr[k] = sets[k].gridres[0];
        if (drop_last)
            er[k].nitem--;
        if (move_iface == 1) {
            gv[k] = malloc((size_t)gr[k].npoint * 6 * sizeof(double));
            memcpy(gv[k], gr[k].value, (size_t)gr[k].npoint * 6 *
                   sizeof(double));
            gv[k][0] = 1e-6; /* point 0 is grid 116 */
            gr[k].value = gv[k];
        }
        sets[k].elemres = &er[k];
        sets[k].gridres = &gr[k];
        if (move_iface == 3 && k == 1)
            sets[k].nelemres = 0;
        if (move_iface == 5) /* issue 16: element results only */
            sets[k].ngridres = 0;
    }
    int32_t eid2[GM_SAMPLE_SC_ELEMS];
    if (move_iface == 4 && nset > 0) {
        memcpy(eid2, er[0].eid, sizeof eid2);
        eid2[1] = eid2[0];
        er[0].eid = eid2;
    }
    gm_op2_write_opts o;
    op2_write_opts_default(&o);
    o.word_bytes = 8;
    o.force = 1;
    gm_err e;
    gm_err_clear(&e);
    int rc = op2_write_results(path, &r, &o, &e);
    if (rc)
        fprintf(stderr, "ltm_write: %s\n", e.msg);
    for (int k = 0; k < nset; k++)
        free(gv[k]);
    return rc;
}

/* Member-load bounds of result set 1 of an HDF5 output against the peaks
 * of ref_coupled_member_peaks (eid, 8 CBAR components): the number of
 * items below 1 of those not negligible (*n), and the smallest ratio. */
static int ltm_below_physical(const gm_sample *sm, const char *h5, int *n,
                              double *rmin)
{
    gm_read_opts ro;
    gm_read_opts_default(&ro);
    ro.want_results = 1;
    gm_file rf;
    gm_file_init(&rf);
    gm_err e;
    gm_err_clear(&e);
    *n = 0;
    *rmin = INFINITY;
    if (gm_read_any(h5, &ro, &rf, &e) != 0 || !rf.results) {
        gm_file_free(&rf);
        return -1;
    }
    const gm_resultset *set = gm_results_find_set(rf.results, 1);
    const gm_elemres *b = set && set->nelemres == 1 ? &set->elemres[0] : NULL;
    const gm_table *t = &sm->ref_member_peaks;
    double cmax[8] = {0};
    for (int32_t i = 0; i < t->nrow; i++)
        for (int c = 0; c < 8; c++)
            cmax[c] = fmax(cmax[c], t->data[(size_t)i * t->ncol + 1 + c]);
    int below = 0;
    for (int64_t j = 0; b && b->ncomp == 8 && j < b->nitem; j++) {
        const double *row = NULL;
        for (int32_t i = 0; i < t->nrow && !row; i++)
            if ((int32_t)t->data[(size_t)i * t->ncol] == b->eid[j])
                row = t->data + (size_t)i * t->ncol + 1;
        for (int c = 0; row && c < 8; c++) {
            if (!(row[c] > 1e-9 * cmax[c]))
                continue;
            double ratio = b->value[(size_t)j * 8 + c] / row[c];
            below += ratio < 1;
            *rmin = fmin(*rmin, ratio);
            (*n)++;
        }
    }
    gm_file_free(&rf);
    return b ? below : -1;
}

/* below_1 of the members of verify case k in a summary (-1 if absent). */
static int ltm_verify_below(const char *json, int k)
{
    const char *q = strstr(json, "\"verify\":");
    q = q ? strstr(q, "\"cases\":[") : NULL;
    for (int j = 0; q && j <= k; j++)
        q = strstr(q + 1, "{\"form\":");
    q = q ? strstr(q, "\"members\":{") : NULL;
    return q ? (int)num_after(q, "\"below_1\":") : -1;
}

/* Issue 16: the number after `key` in verify's entry `kind` (e.g.
 * "\"displacements\":{") of case k (NAN when absent). */
static double ltm_verify_num(const char *json, int k, const char *kind,
                             const char *key)
{
    const char *q = strstr(json, "\"verify\":");
    q = q ? strstr(q, "\"cases\":[") : NULL;
    for (int j = 0; q && j <= k; j++)
        q = strstr(q + 1, "{\"form\":");
    const char *nx = q ? strstr(q + 1, "{\"form\":") : NULL;
    q = q ? strstr(q, kind) : NULL;
    if (!q || (nx && q > nx))
        return NAN;
    return num_after(q, key);
}

/* The 6 numbers of the array after key (e.g. "\"j41_rss\":[") in json. */
static int ltm_array6(const char *json, const char *key, double *v)
{
    const char *q = strstr(json, key);
    if (!q)
        return -1;
    q += strlen(key);
    for (int i = 0; i < 6; i++) {
        char *end;
        v[i] = strtod(q, &end);
        if (end == q)
            return -1;
        q = end + 1;
    }
    return 0;
}

static void ltm_checks(void)
{
    char dir[] = "/tmp/gmss_ltm_XXXXXX";
    char args[2048], job[800], path[800], ed[2][200], base[32];
    CHECK(mkdtemp(dir) != NULL, "ltm: scratch dir");
    snprintf(args, sizeof args, "demo '%s' --json", dir);
    CHECK(run(args) == 0, "ltm: demo writes the sample (%s)", err_);
    CHECK(strstr(out_, "\"ltm_static\":\"") &&
              strstr(out_, "newsc_ltm.pch\",\"ltm_subcases\":[1,2,3,4,5,6],"
                           "\"ltm_accel\":1,\"ltm_blocks\":1,"
                           "\"ltm_blocks_missing\":0"),
          "the demo takes LTM_static from the sample's newsc_ltm.pch, said "
          "in truncation_data");
    gm_sample sm;
    gm_err e;
    gm_err_clear(&e);
    if (sample_build(NULL, &sm, &e)) {
        CHECK(0, "ltm: sample built (%s)", e.msg);
        return;
    }
    snprintf(path, sizeof path, "%s/ltm.op2", dir);
    CHECK(ltm_write(&sm, path, 6, 0, 0, 0) == 0, "LTM run written as an OP2 "
          "of 6 static subcases");
    static const int keep[4] = {10, 20, 40, 60};
    double tl[4][2], tlr[4];
    int below_v[4][2], below_p[4][2], nitem[4][2];
    double rmin[4][2], rdd20[6] = {NAN, NAN, NAN, NAN, NAN, NAN};
    /* issue 16: displacement correction (DTM_static from the same LTM
       run's displacements) and interface force per run */
    double tdr[4][2], dmin[4][2], ifmin[4][2], ifres20[6];
    int below_d[4][2];
    for (int i = 0; i < 6; i++)
        ifres20[i] = NAN;
    for (int t = 0; t < 4; t++) {
        snprintf(path, sizeof path, "%s/newsc_%d.op2", dir, keep[t]);
        CHECK(tr_write_modes(&sm, keep[t], path) == 0,
              "spacecraft modes 1..%d written as OP2", keep[t]);
        for (int w = 0; w < 2; w++) {
            snprintf(ed[0], sizeof ed[0],
                     "[inputs]|spacecraft_modes|newsc_%d.op2", keep[t]);
            snprintf(ed[1], sizeof ed[1], "[inputs]|spacecraft_ltm|%s",
                     w ? "ltm.op2" : "-");
            const char *const edits[8] = {
                ed[0], ed[1], "[bounds]|form|paper", "[bounds]|combine_lv|rss",
                "[outputs]|op2|no", "[outputs]|punch|no", "[outputs]|html|no",
                "[outputs]|hdf5|yes"};
            snprintf(base, sizeof base, "ltm_%d_%d", keep[t], w);
            rt_variant(dir, base, edits, 8, job, sizeof job);
            snprintf(args, sizeof args, "verify '%s' --json", job);
            int rc = run(args);
            CHECK(rc == 0 && (w ? strstr(out_, "ltm.op2\",\"ltm_subcases\"")
                                : strstr(out_, "\"ltm_static\":\"none\"")),
                  "%d modes, %s LTM: verify runs (%s)", keep[t],
                  w ? "with" : "without", err_);
            tl[t][w] = tr_case_num(out_, 0, "\"trunc_load_max\":");
            if (w)
                tlr[t] = tr_case_num(out_, 0, "\"trunc_load_rel\":");
            below_v[t][w] = ltm_verify_below(out_, 0);
            tdr[t][w] = tr_case_num(out_, 0, "\"trunc_disp_rel\":");
            below_d[t][w] = (int)ltm_verify_num(out_, 0,
                                                "\"displacements\":{",
                                                "\"below_1\":");
            dmin[t][w] = ltm_verify_num(out_, 0, "\"displacements\":{",
                                        "\"min\":");
            ifmin[t][w] = ltm_verify_num(out_, 0, "\"interface_force\":{",
                                         "\"min\":");
            if (keep[t] == 20 && w == 1) {
                const char *q = strstr(out_, "\"cases\":[");
                q = q ? strstr(q, "\"interface_force_residual\":[") : NULL;
                if (q)
                    ltm_array6(q, "\"interface_force_residual\":[", ifres20);
            }
            if (keep[t] == 20 && w == 1) {
                double j41[6], pk[6], dyn[6];
                const char *ia = strstr(out_, "\"interface_acc\":{");
                int okp = ia && !ltm_array6(ia, "\"j41_rss\":[", j41) &&
                          !ltm_array6(ia, "\"peak_m0\":[", pk) &&
                          !ltm_array6(ia, "\"dyn\":[", dyn);
                /* interface_acc = max, raised to the dynamic residual's
                   (doc/bounds.md "Truncated spacecraft: dynamic residual")
                   and, for a truncated spacecraft, the coupled one's
                   (session 13, core/trunc.h) when the summary lists it */
                double cdyn[6] = {0, 0, 0, 0, 0, 0};
                if (okp && strstr(ia, "\"dyn_coupled\":["))
                    okp = !ltm_array6(ia, "\"dyn_coupled\":[", cdyn);
                for (int i = 0; i < 6; i++)
                    rdd20[i] = okp ? fmax(fmax(fmax(j41[i], pk[i]), dyn[i]),
                                          cdyn[i])
                                   : NAN;
            }
            snprintf(path, sizeof path, "%s/%s.h5", dir, base);
            below_p[t][w] = ltm_below_physical(&sm, path, &nitem[t][w],
                                               &rmin[t][w]);
        }
        printf("# %d modes: member-load LTM correction %.6g N (%.3g of the "
               "largest bound); items below 1 vs the physical coupled "
               "transient: %d of %d without, %d of %d with (min ratio %.3f "
               "-> %.3f); vs the run's own verify: %d without, %d with\n",
               keep[t], tl[t][1], tlr[t], below_p[t][0], nitem[t][0],
               below_p[t][1], nitem[t][1], rmin[t][0], rmin[t][1],
               below_v[t][0], below_v[t][1]);
    }
    CHECK(tl[0][0] == 0 && tl[3][0] == 0, "without spacecraft_ltm: no "
          "member-load correction");
    /* issue 16: the displacement correction from the LTM run's
       displacements; verify's reference is then the mode-acceleration
       displacement of the kept-mode transient */
    for (int t = 0; t < 4; t++)
        printf("# %d modes: displacement correction %.3g of the largest "
               "bound; verify displacements below 1: %d without, %d with "
               "(min %.3g -> %.3g); interface force min ratio %.4g / %.4g\n",
               keep[t], tdr[t][1], below_d[t][0], below_d[t][1], dmin[t][0],
               dmin[t][1], ifmin[t][0], ifmin[t][1]);
    /* an LTM run without displacements: the member-load correction as
       before, no displacement correction, said in the summary */
    {
        snprintf(path, sizeof path, "%s/ltm_nodisp.op2", dir);
        CHECK(ltm_write(&sm, path, 6, 0, 5, 0) == 0, "LTM run without "
              "displacements written");
        const char *const edits[4] = {
            "[inputs]|spacecraft_modes|newsc_20.op2",
            "[inputs]|spacecraft_ltm|ltm_nodisp.op2", "[bounds]|form|paper",
            "[bounds]|combine_lv|rss"};
        rt_variant(dir, "ltm_nodisp", edits, 4, job, sizeof job);
        snprintf(args, sizeof args, "bound '%s' --json", job);
        int rc = run(args);
        double dr = tr_case_num(out_, 0, "\"trunc_disp_max\":");
        double lr = tr_case_num(out_, 0, "\"trunc_load_rel\":");
        CHECK(rc == 0 && strstr(out_, "\"dtm_static\":false") && dr == 0 &&
                  lr > 1e-3,
              "LTM run without displacements: dtm_static false, no "
              "displacement correction (%g), the member-load one kept "
              "(%.3g of the bound) (%s)", dr, lr, err_);
    }
    CHECK(tdr[0][0] == 0 && tdr[3][0] == 0 && tdr[3][1] < 1e-9 &&
              tdr[1][1] > 1e-3 && tdr[0][1] > 1e-3,
          "displacement correction: none without spacecraft_ltm, %.2g of "
          "the bound with all 60 modes (DTM_static = sum_s phi_s m_si / "
          "omega_s^2), %.3g / %.3g with 10 / 20 modes", tdr[3][1],
          tdr[0][1], tdr[1][1]);
    /* by hand, 20 modes: the displacement bounds with the LTM run minus
       without = ||(DTM_static - sum_s phi_s m_si / omega_s^2) Rdd_i||
       (RSS), DTM_static = -(the sample LTM run's displacements); the
       interface force's residual part = ||M_res Rdd_i||, M_res = M_ii -
       sum_{s<=20} m_is m_si */
    {
        gm_read_opts ro;
        gm_read_opts_default(&ro);
        ro.want_results = 1;
        gm_file f0, f1;
        gm_file_init(&f0);
        gm_file_init(&f1);
        snprintf(path, sizeof path, "%s/ltm_20_0.h5", dir);
        int r0 = gm_read_any(path, &ro, &f0, &e);
        snprintf(path, sizeof path, "%s/ltm_20_1.h5", dir);
        int r1 = gm_read_any(path, &ro, &f1, &e);
        const gm_resultset *s0 =
            r0 == 0 && f0.results ? gm_results_find_set(f0.results, 1) : NULL;
        const gm_resultset *s1 =
            r1 == 0 && f1.results ? gm_results_find_set(f1.results, 1) : NULL;
        const gm_gridres *g0 = NULL, *g1 = NULL;
        for (int32_t j = 0; s0 && j < s0->ngridres; j++)
            if (s0->gridres[j].quantity == GM_QTY_DISPLACEMENT)
                g0 = &s0->gridres[j];
        for (int32_t j = 0; s1 && j < s1->ngridres; j++)
            if (s1->gridres[j].quantity == GM_QTY_DISPLACEMENT)
                g1 = &s1->gridres[j];
        const gm_cantilever *cc = &sm.sc_cant;
        const gm_gridres *lt[6];
        for (int a = 0; a < 6; a++)
            lt[a] = &sm.sc_ltm.set[a].gridres[0];
        int S = 20, Sall = cc->nmode, np = sm.sc_modes.npoint, n = 0;
        size_t ND = (size_t)np * 6;
        double worst = g0 && g1 && g0->npoint == np && g1->npoint == np &&
                               !isnan(rdd20[0])
                           ? 0 : INFINITY, tmax = 0;
        for (size_t k = 0; worst < INFINITY && k < ND; k++) {
            double t2 = 0;
            for (int a = 0; a < 6; a++) {
                double h = -lt[a]->value[k];
                for (int q = 0; q < S; q++)
                    h -= gm_shape_at(&sm.sc_modes, (size_t)q * ND + k) *
                         cc->m_di[q + (size_t)Sall * a] / cc->lambda[q];
                t2 += h * rdd20[a] * h * rdd20[a];
            }
            double t = sqrt(t2), d = g1->value[k] - g0->value[k];
            tmax = fmax(tmax, t);
            worst = fmax(worst, fabs(d - t));
            n++;
        }
        CHECK(n == 66 && worst <= 1e-6 * tmax,
              "20 modes: all %d displacement bounds with LTM - without = the "
              "hand ||(DTM_static - sum_s phi_s m_si/omega_s^2) Rdd_i|| "
              "(largest difference %.3g of %.6g)", n, worst, tmax);
        double wr = 0, rmax = 0;
        for (int a = 0; a < 6; a++) {
            double v2 = 0;
            for (int b = 0; b < 6; b++) {
                double M = cc->M_ii[a + 6 * b];
                for (int q = 0; q < S; q++)
                    M -= cc->m_di[q + (size_t)Sall * a] *
                         cc->m_di[q + (size_t)Sall * b];
                v2 += M * rdd20[b] * M * rdd20[b];
            }
            wr = fmax(wr, fabs(ifres20[a] - sqrt(v2)) / sqrt(v2));
            rmax = fmax(rmax, sqrt(v2));
        }
        CHECK(wr < 1e-5, "20 modes: interface force residual part = the hand "
              "||M_res Rdd_i|| per component (largest relative difference "
              "%.2g; largest %.6g)", wr, rmax);
        gm_file_free(&f0);
        gm_file_free(&f1);
    }
    /* by hand, 20 modes: every member bound with the LTM run minus the one
       without = sqrt(sum_i ((LTM_static - sum_s C phi_s m_si /
       omega_s^2) Rdd_i)^2), LTM_static = -(the sample's LTM run), m_si and
       omega_s the sample's dsygvd modes, Rdd_i the summary's interface
       acceleration (the larger of [J-41] RSS, the M0-loaded peak and the
       dynamic residual's, doc/bounds.md) */
    {
        gm_read_opts ro;
        gm_read_opts_default(&ro);
        ro.want_results = 1;
        gm_file f0, f1;
        gm_file_init(&f0);
        gm_file_init(&f1);
        snprintf(path, sizeof path, "%s/ltm_20_0.h5", dir);
        int r0 = gm_read_any(path, &ro, &f0, &e);
        snprintf(path, sizeof path, "%s/ltm_20_1.h5", dir);
        int r1 = gm_read_any(path, &ro, &f1, &e);
        const gm_resultset *s0 =
            r0 == 0 && f0.results ? gm_results_find_set(f0.results, 1) : NULL;
        const gm_resultset *s1 =
            r1 == 0 && f1.results ? gm_results_find_set(f1.results, 1) : NULL;
        const gm_elemres *b0 = s0 && s0->nelemres == 1 ? s0->elemres : NULL;
        const gm_elemres *b1 = s1 && s1->nelemres == 1 ? s1->elemres : NULL;
        const gm_elemres *F = &sm.sc_modes.elemres[0];
        const gm_cantilever *cc = &sm.sc_cant;
        size_t nrow = (size_t)F->nitem * 8;
        int S = 20, Sall = cc->nmode, n = 0;
        double worst = b0 && b1 && !isnan(rdd20[0]) ? 0 : INFINITY, tmax = 0;
        for (size_t k = 0; worst < INFINITY && k < nrow; k++) {
            double t2 = 0;
            for (int a = 0; a < 6; a++) {
                double rl = -sm.sc_ltm.set[a].elemres[0].value[k];
                for (int q = 0; q < S; q++)
                    rl -= F->value[(size_t)q * nrow + k] *
                          cc->m_di[q + (size_t)Sall * a] / cc->lambda[q];
                t2 += rl * rdd20[a] * rl * rdd20[a];
            }
            double t = sqrt(t2), d = b1->value[k] - b0->value[k];
            tmax = fmax(tmax, t);
            worst = fmax(worst, fabs(d - t));
            n++;
        }
        CHECK(n == 80 && worst <= 1e-6 * tmax,
              "20 modes: all %d member bounds with LTM - without = the hand "
              "||(LTM_static - sum_s C phi_s m_si/omega_s^2) Rdd_i|| (largest "
              "difference %.3g N of %.6g N)", n, worst, tmax);
        gm_file_free(&f0);
        gm_file_free(&f1);
    }
    CHECK(tlr[3] < 1e-9, "all 60 modes kept: the member-load LTM correction "
          "vanishes to rounding (%.2e of the largest bound, %.3g N): "
          "LTM_static = sum_s C phi_s m_si / omega_s^2, so the sign "
          "convention of the file (inertial loads -M phi_R) is the bound's",
          tlr[3], tl[3][1]);
    CHECK(tlr[0] > 1e-3 && tlr[1] > 1e-3 && tlr[2] > 1e-4,
          "truncated: correction nonzero (%.3g, %.3g, %.3g of the largest "
          "bound with 10, 20, 40 modes)", tlr[0], tlr[1], tlr[2]);
    int ok = 1;
    for (int t = 0; t < 3; t++)
        ok &= below_p[t][1] >= 0 && below_p[t][1] <= below_p[t][0] &&
              rmin[t][1] >= rmin[t][0];
    CHECK(ok, "10 / 20 / 40 modes: the correction never adds an "
          "unconservative item nor lowers the smallest bound / physical "
          "peak ratio (below 1: %d -> %d, %d -> %d, %d -> %d)",
          below_p[0][0], below_p[0][1], below_p[1][0], below_p[1][1],
          below_p[2][0], below_p[2][1]);
    /* issue 16, session 13: with the coupled dynamic residual (core/trunc.h)
       the 20 lowest modes (84 Hz, above the 48.4 Hz thrust oscillation)
       and the LTM run bound every member load of the full spacecraft's
       physical model (before: 2 of 80 below 1, smallest 0.810) */
    CHECK(below_p[1][1] == 0 && nitem[1][1] == 80 && rmin[1][1] >= 1.0,
          "20 modes with the LTM run: every member load >= the physical "
          "model's peak (%d of %d below 1, smallest %.4g)", below_p[1][1],
          nitem[1][1], rmin[1][1]);
    /* the subcase map: the LTM run renumbered (subcase 16 = T1, 15 = T2,
       14 = T3, ..., 11 = R3), interface_components = 126 with
       spacecraft_ltm_subcases = 16,15,11: all modes kept, the correction
       vanishes only if every column is its component's.  (The in-plane
       set 126: with 123, a set that leaves the dummy's rotations free, the
       Appendix C recovery of the 3-D sample is refused since issue 15's
       classification — its roots 9 and 10 came out at 9.797 / 10.015 Hz
       against the direct LV + M0 10.691 / 10.922 Hz, 8 % off) */
    {
        snprintf(path, sizeof path, "%s/ltm_ren.op2", dir);
        CHECK(ltm_write(&sm, path, 6, 0, 0, 1) == 0, "renumbered LTM run "
              "written");
        const char *const edits[6] = {
            "[inputs]|spacecraft_modes|newsc_60.op2",
            "[inputs]|spacecraft_ltm|ltm_ren.op2",
            "[inputs]|interface_components|126",
            "[inputs]|spacecraft_ltm_subcases|16,15,11",
            "[bounds]|form|paper", "[bounds]|combine_lv|rss"};
        rt_variant(dir, "ltm_ren", edits, 6, job, sizeof job);
        snprintf(args, sizeof args, "bound '%s' --json", job);
        int rc = run(args);
        double r = tr_case_num(out_, 0, "\"trunc_load_rel\":");
        CHECK(rc == 0 && strstr(out_, "\"ltm_subcases\":[16,15,11]") &&
                  r < 1e-9,
              "interface 126, subcases 16,15,11 of a renumbered LTM run: "
              "mapped per component (correction %.2e of the bound with all "
              "modes) (%s)", r, err_);
        const char *const edits2[6] = {
            "[inputs]|spacecraft_modes|newsc_60.op2",
            "[inputs]|spacecraft_ltm|ltm_ren.op2",
            "[inputs]|interface_components|126",
            "[inputs]|spacecraft_ltm_subcases|11,15,16",
            "[bounds]|form|paper", "[bounds]|combine_lv|rss"};
        rt_variant(dir, "ltm_ren2", edits2, 6, job, sizeof job);
        snprintf(args, sizeof args, "bound '%s' --json", job);
        rc = run(args);
        r = tr_case_num(out_, 0, "\"trunc_load_rel\":");
        CHECK(rc == 0 && r > 1e-3, "the same with T1 and R3 swapped "
              "(11,15,16): the correction no longer vanishes (%.3g) (%s)", r,
              err_);
    }
    /* the opposite sign (the file read as the response to +M phi_R): the
       static part is then added twice instead of cancelling */
    {
        const char *const edits[9] = {
            "[inputs]|spacecraft_modes|newsc_60.op2",
            "[inputs]|spacecraft_ltm|ltm.op2",
            "[inputs]|spacecraft_ltm_accel|-1", "[bounds]|form|paper",
            "[bounds]|combine_lv|rss", "[outputs]|op2|no",
            "[outputs]|punch|no", "[outputs]|html|no", "[outputs]|hdf5|yes"};
        rt_variant(dir, "ltm_sign", edits, 9, job, sizeof job);
        snprintf(args, sizeof args, "bound '%s' --json", job);
        int rc = run(args);
        double r = tr_case_num(out_, 0, "\"trunc_load_rel\":");
        CHECK(rc == 0 && r > 0.05, "spacecraft_ltm_accel = -1 with all 60 "
              "modes: the correction no longer vanishes (%.3g of the largest "
              "bound): the sign is checked by the identity (%s)", r, err_);
    }
    /* the same 20-mode problem with modes and LTM run in MSC HDF5 (their
       own element layout and component names): the same correction; OP2
       modes with the HDF5 LTM run (different component names): the
       correction too, or a clear component error */
    {
        gm_modeset ms = sm.sc_modes;
        gm_elemres er = ms.elemres[0];
        ms.nmode = 20;
        er.nmode = 20;
        ms.elemres = &er;
        gm_grid g[GM_SAMPLE_SC_NODES];
        memset(g, 0, sizeof g);
        for (int k = 0; k < GM_SAMPLE_SC_NODES; k++) {
            g[k].id = k == 0 ? 116 : GM_SAMPLE_SC_GRID0 + k - 1;
            memcpy(g[k].x, sm.sc_xyz[k], sizeof g[k].x);
        }
        gm_h5_write_opts ho;
        h5msc_write_opts_default(&ho);
        ho.force = 1;
        snprintf(path, sizeof path, "%s/newsc_20.h5", dir);
        int w = h5msc_write_modesets(path, &ms, 1, g, GM_SAMPLE_SC_NODES, &ho,
                                     &e);
        snprintf(path, sizeof path, "%s/ltm.h5", dir);
        w |= h5msc_write_results(path, &sm.sc_ltm, &ho, &e);
        CHECK(w == 0, "20 modes and the LTM run written as MSC HDF5 (%s)",
              e.msg);
        static const char *const mf[2] = {"newsc_20.h5", "newsc_20.op2"};
        for (int k = 0; k < 2; k++) {
            char e1[200];
            snprintf(e1, sizeof e1, "[inputs]|spacecraft_modes|%s", mf[k]);
            const char *const edits[4] = {e1,
                                          "[inputs]|spacecraft_ltm|ltm.h5",
                                          "[bounds]|form|paper",
                                          "[bounds]|combine_lv|rss"};
            rt_variant(dir, "ltm_h5", edits, 4, job, sizeof job);
            snprintf(args, sizeof args, "bound '%s' --json", job);
            int rc = run(args);
            double t = tr_case_num(out_, 0, "\"trunc_load_max\":");
            if (k == 0 || rc == 0)
                CHECK(rc == 0 && fabs(t - tl[1][1]) <= 1e-6 * tl[1][1],
                      "20 modes from %s, LTM from ltm.h5: correction %.9g N "
                      "= the OP2 route's %.9g (%s)", mf[k], t, tl[1][1],
                      err_);
            else
                CHECK(rc == 1 && strstr(err_, "ltm.h5") &&
                          strstr(err_, "has no component"),
                      "OP2 modes with an HDF5 LTM run: clear component "
                      "error (%s)", err_);
        }
    }
    /* bad input: a missing subcase, a subcase map to a subcase the file
       lacks, an element missing, a moving interface, a missing file */
    {
        snprintf(path, sizeof path, "%s/ltm5.op2", dir);
        CHECK(ltm_write(&sm, path, 5, 0, 0, 0) == 0, "5-subcase LTM written");
        snprintf(path, sizeof path, "%s/ltm_drop.op2", dir);
        CHECK(ltm_write(&sm, path, 6, 1, 0, 0) == 0, "LTM without element 3010 "
              "written");
        snprintf(path, sizeof path, "%s/ltm_move.op2", dir);
        CHECK(ltm_write(&sm, path, 6, 0, 1, 0) == 0, "LTM with grid 116 moving "
              "written");
        snprintf(path, sizeof path, "%s/ltm_geo.op2", dir);
        CHECK(ltm_write(&sm, path, 6, 0, 2, 0) == 0, "LTM with grid 305 1 mm "
              "off written");
        snprintf(path, sizeof path, "%s/ltm_nob.op2", dir);
        CHECK(ltm_write(&sm, path, 6, 0, 3, 0) == 0, "LTM without the CBAR "
              "block in subcase 2 written");
        snprintf(path, sizeof path, "%s/ltm_dup.op2", dir);
        CHECK(ltm_write(&sm, path, 6, 0, 4, 0) == 0, "LTM with element 3001 "
              "twice in subcase 1 written");
        static const struct {
            const char *file, *sub, *want1, *want2;
        } bad[9] = {
            {"newsc_20.op2", NULL, "holds no static subcases", "SOL 101"},
            {"ltm_nob.op2", NULL, "is in static subcase 1 but not in "
             "subcase 2", "CBAR"},
            {"ltm_dup.op2", NULL, "subcase 1: CBAR element 3001 "
             "(sub-location 0) appears twice", "ltm_dup.op2"},
            {"ltm_geo.op2", NULL, "grid 305 is at (", "not the same model"},
            {"ltm5.op2", NULL, "no static subcase 6", "interface component R3"},
            {"ltm.op2", "1,2,3,4,5,7", "no static subcase 7",
             "the file's subcases: 1, 2, 3, 4, 5, 6"},
            {"ltm_drop.op2", NULL, "subcase 1: CBAR element 3010",
             "is not in the static results"},
            {"ltm_move.op2", NULL, "the interface grid 116 moves",
             "cantilevered"},
            {"nofile.op2", NULL, "spacecraft_ltm: input file", "nofile.op2"},
        };
        for (int k = 0; k < 9; k++) {
            char e1[200], e2[200];
            snprintf(e1, sizeof e1, "[inputs]|spacecraft_ltm|%s", bad[k].file);
            snprintf(e2, sizeof e2, "[inputs]|spacecraft_ltm_subcases|%s",
                     bad[k].sub ? bad[k].sub : "-");
            const char *const edits[3] = {
                "[inputs]|spacecraft_modes|newsc_20.op2", e1, e2};
            rt_variant(dir, "ltm_bad", edits, 3, job, sizeof job);
            snprintf(args, sizeof args, "bound '%s'", job);
            int rc = run(args);
            CHECK(rc == 1 && strstr(err_, bad[k].file) &&
                      strstr(err_, bad[k].want1) && strstr(err_, bad[k].want2),
                  "bad LTM input %d (%s): exit 1, clear error (%s)", k,
                  bad[k].file, err_);
        }
    }
    /* punch modes (V1..V8) with a punch LTM of 7 components: V8 missing */
    {
        gm_results r = sm.sc_ltm;
        gm_resultset sets[6];
        gm_elemres er[6];
        double *v[6];
        r.set = sets;
        for (int k = 0; k < 6; k++) {
            sets[k] = sm.sc_ltm.set[k];
            er[k] = sets[k].elemres[0];
            v[k] = malloc((size_t)er[k].nitem * 7 * sizeof(double));
            for (int64_t j = 0; j < er[k].nitem; j++)
                memcpy(v[k] + j * 7, er[k].value + j * 8, 7 * sizeof(double));
            er[k].ncomp = 7;
            er[k].value = v[k];
            sets[k].elemres = &er[k];
        }
        snprintf(path, sizeof path, "%s/ltm7.pch", dir);
        gm_punch_write_opts po;
        punch_write_opts_default(&po);
        int w = punch_write_results(&r, path, &po, &e);
        for (int k = 0; k < 6; k++)
            free(v[k]);
        const char *const edits[1] = {"[inputs]|spacecraft_ltm|ltm7.pch"};
        rt_variant(dir, "ltm_bad7", edits, 1, job, sizeof job);
        snprintf(args, sizeof args, "bound '%s'", job);
        int rc = w ? -1 : run(args);
        CHECK(rc == 1 && strstr(err_, "ltm7.pch") &&
                  strstr(err_, "subcase 1: ") &&
                  strstr(err_, "has no component '") &&
                  strstr(err_, "the static ones have 7 components"),
              "punch LTM with 7 of the 8 CBAR components: error naming the "
              "file, subcase and component (%s)", err_);
    }
    sample_free(&sm);
    snprintf(args, sizeof args, "rm -rf '%s'", dir);
    CHECK(system(args) == 0, "ltm: scratch dir removed");
}

/* ==== issue 19 (and issue 15's --strict): what the terminal says ==========
 * getopt_long on every command, the summary for people, --json, --strict,
 * the progress line on a terminal only, notices grouped / --quiet, the
 * [outputs] overrides, and messages in the command's terms. */

/* Run `gmss ARGS` on a pseudo-terminal (stdout to /dev/null): everything
 * it writes to the terminal (stderr) into buf; returns the exit status. */
static int run_pty_out(const char *args, char *buf, size_t cap, int out);

static int run_pty(const char *args, char *buf, size_t cap)
{
    return run_pty_out(args, buf, cap, 0);
}

/* The same; out: stdout on the terminal too. */
static int run_pty_out(const char *args, char *buf, size_t cap, int out)
{
    char cmd[4096];
    snprintf(cmd, sizeof cmd, "exec '%s' %s %s </dev/null", exe, args,
             out ? "" : ">/dev/null");
    int master = -1;
    pid_t pid = forkpty(&master, NULL, NULL, NULL);
    if (pid < 0)
        return -1;
    if (pid == 0) {
        execl("/bin/sh", "sh", "-c", cmd, (char *)NULL);
        _exit(127);
    }
    size_t n = 0;
    for (;;) {
        ssize_t k = read(master, buf + n, cap - 1 - n);
        if (k <= 0)
            break; /* EIO once the child closed the terminal */
        n += (size_t)k;
        if (n + 1 >= cap)
            n = 0; /* keep the tail only */
    }
    buf[n] = '\0';
    close(master);
    int st;
    if (waitpid(pid, &st, 0) != pid || !WIFEXITED(st))
        return -1;
    return WEXITSTATUS(st);
}

/* Number of occurrences of s in text. */
static int count_of(const char *text, const char *s)
{
    int n = 0;
    for (const char *p = strstr(text, s); p; p = strstr(p + 1, s))
        n++;
    return n;
}

/* The options every command takes, and the parser's errors. */
static void cli19_options(const char *pch)
{
    static const char *const cmds[] = {"info", "modes", "shape", "convert",
                                       "run", "recover", "bound", "srs",
                                       "verify", "demo", "help"};
    char args[1024], want[64];
    int bad = 0;
    for (size_t i = 0; i < sizeof cmds / sizeof cmds[0]; i++) {
        static const char *const h[2] = {"--help", "-h"};
        snprintf(want, sizeof want, "usage: gmss %s", cmds[i]);
        for (int k = 0; k < 2; k++) {
            snprintf(args, sizeof args, "%s %s", cmds[i], h[k]);
            int rc = run(args);
            if (rc != 0 || strncmp(out_, want, strlen(want)) != 0 || *err_) {
                printf("# %s: rc %d, out '%.60s', err '%.80s'\n", args, rc,
                       out_, err_);
                bad++;
            }
        }
        snprintf(args, sizeof args, "%s --version", cmds[i]);
        if (run(args) != 0 || strncmp(out_, "gmss 0.", 7) != 0) {
            printf("# %s: '%.60s'\n", args, out_);
            bad++;
        }
        snprintf(args, sizeof args, "%s x --frobnicate", cmds[i]);
        if (run(args) != 2 || !strstr(err_, "unknown option '--frobnicate'")) {
            printf("# %s: '%.100s'\n", args, err_);
            bad++;
        }
    }
    CHECK(bad == 0, "--help and -h print the command's usage (exit 0), "
          "--version the version, an unknown option is exit 2 naming it, "
          "on every one of the 11 commands (%d failures)", bad);
    /* before the change: 'gmss run --help' was exit 1 'cannot open', 'gmss
       info --version' exit 2 'expects exactly one FILE' */
    CHECK(run("run --help") == 0 && strstr(out_, "--strict") &&
              strstr(out_, "--outdir") && strstr(out_, "--basename"),
          "run --help documents --strict, --force, --outdir, --basename");
    /* --opt=value and --opt value are the same */
    snprintf(args, sizeof args, "modes '%s' --subcase=1 --csv", pch);
    int r1 = run(args);
    static char first[4096];
    snprintf(first, sizeof first, "%s", out_);
    snprintf(args, sizeof args, "modes --csv --subcase 1 '%s'", pch);
    int r2 = run(args);
    CHECK(r1 == 0 && r2 == 0 && strcmp(first, out_) == 0 &&
              strstr(out_, "\n2,"),
          "modes --subcase=1 FILE and --subcase 1 before FILE: the same "
          "rows (%d %d)", r1, r2);
    snprintf(args, sizeof args, "modes '%s' --subcase", pch);
    CHECK(run(args) == 2 && strstr(err_, "'--subcase' needs a value"),
          "an option without its value: exit 2, named (%s)", err_);
    snprintf(args, sizeof args, "modes '%s' --csv=3", pch);
    CHECK(run(args) == 2 && strstr(err_, "option '--csv' takes no value"),
          "--csv=3: exit 2, 'takes no value' (%s)", err_);
    snprintf(args, sizeof args, "modes '%s' -z", pch);
    CHECK(run(args) == 2 && strstr(err_, "unknown option '-z'"),
          "-z: exit 2, named (%s)", err_);
    snprintf(args, sizeof args, "info --bogus=3 '%s'", pch);
    CHECK(run(args) == 2 && strstr(err_, "--bogus=3"),
          "--bogus=3: exit 2, named (%s)", err_);
    snprintf(args, sizeof args, "shape '%s' --mode=x --grid 20", pch);
    CHECK(run(args) == 2 && strstr(err_, "--mode needs an integer"),
          "--mode=x: exit 2, '--mode needs an integer' (%s)", err_);
    CHECK(run("help") == 0 && strstr(out_, "3 a run with warnings"),
          "help documents exit status 3");
}

/* Messages: no function names, --force named, the subcases listed. */
static void cli19_messages(const char *dir, const char *pch)
{
    char args[1024], op2[600];
    snprintf(args, sizeof args, "shape '%s' --mode 9 --grid 20", pch);
    CHECK(run(args) == 1 && strstr(err_, "mode 9") &&
              !strstr(err_, "gmss_shape_get"),
          "absent mode: named, no function name (%s)", err_);
    snprintf(op2, sizeof op2, "%s/m19.op2", dir);
    snprintf(args, sizeof args, "convert '%s' '%s'", pch, op2);
    int rc = run(args);
    CHECK(rc == 0, "convert punch -> OP2 (%s)", err_);
    rc = run(args);
    CHECK(rc == 1 && strstr(err_, "exists") && strstr(err_, "--force") &&
              !strstr(err_, "pass force") && !strstr(err_, "use force") &&
              !strstr(err_, "gmss_convert"),
          "convert onto an existing file: exit 1, '--force' named, no "
          "function name (%s)", err_);
    snprintf(args, sizeof args, "modes '%s' --subcase 4", pch);
    CHECK(run(args) == 1 && strstr(err_, "no subcase 4") &&
              strstr(err_, "its subcases with modes: 1"),
          "--subcase 4 of a one-subcase punch: the subcases there are "
          "listed (%s)", err_);
    /* an OP2 with eigenvalues only, its LAMA without a subcase id: it was
       read as subcase 7 when asked for --subcase 7 (modes shown, exit 0) */
    {
        static const int32_t id[2] = {1, 2};
        static const double ev[2] = {3.9478418e3, 1.5791367e4};
        static const double gm[2] = {1, 1};
        fixture_modes fm;
        memset(&fm, 0, sizeof fm);
        fm.subcase = 0;
        fm.nmode = 2;
        fm.mode_id = id;
        fm.eigenvalue = ev;
        fm.genmass = gm;
        fm.with_lama = 1;
        fm.unknown_table = "XYZTAB";
        char lp[600];
        snprintf(lp, sizeof lp, "%s/lama.op2", dir);
        gm_err fe;
        gm_err_clear(&fe);
        CHECK(fixture_op2_write(lp, 0, 4, &fm, &fe) == 0, "write %s", fe.msg);
        snprintf(args, sizeof args, "modes '%s' --subcase 7", lp);
        rc = run(args);
        CHECK(rc == 1 && strstr(err_, "no subcase 7") &&
                  strstr(err_, "subcases with modes: 1") && !*out_,
              "eigenvalue-only OP2, --subcase 7: exit 1 listing subcase 1, "
              "no rows (rc %d: %s%s)", rc, out_, err_);
        snprintf(args, sizeof args, "modes '%s' --csv", lp);
        rc = run(args);
        CHECK(rc == 0 && strstr(out_, "\n2,15791.367") &&
                  count_of(err_, "\n") == 1 &&
                  strstr(err_, "gmss: notice: skipped 1 table gmss does not "
                         "read: XYZTAB\n") &&
                  !strstr(err_, "skipped table"),
              "its unknown table: one grouped notice line (%s)", err_);
        snprintf(args, sizeof args, "modes '%s' --quiet", lp);
        CHECK(run(args) == 0 && !*err_, "--quiet: no notice (%s)", err_);
        unlink(lp);
    }
    unlink(op2);
}

/* The peer files: notices grouped into one line per kind, as many names as
 * the file object's own notice list holds (gmss info lists them one by
 * one); --subcase 99 of real OP2 files. */
static void cli19_peer(const char *shared)
{
    char path[600], args[1024];
    snprintf(path, sizeof path, "%s/peer-data/elements/modes_elements.op2",
             shared);
    if (access(path, R_OK) != 0) {
        printf("ok %d - # SKIP %s absent\n", ++check_n_, path);
        return;
    }
    snprintf(args, sizeof args, "info '%s'", path);
    CHECK(run(args) == 0, "info %s", path);
    /* the file's notices, after the inventory (whose lines also say
       "skipped element type") */
    const char *nl = strstr(out_, "\nnotices: ");
    nl = nl ? nl : "";
    int ntab = count_of(nl, "  skipped table ");
    int ntype = 0;
    for (const char *p = strstr(nl, "  skipped "); p;
         p = strstr(p + 1, "  skipped "))
        ntype += strncmp(p, "  skipped table ", 16) != 0 &&
                 strstr(p, " element type ") &&
                 strstr(p, " element type ") < strchr(p, '\n');
    snprintf(args, sizeof args, "modes '%s'", path);
    CHECK(run(args) == 0, "modes %s", path);
    char want[128], want2[128];
    /* PVT0 is read since session 12 (the run's PARAM entries) */
    snprintf(want, sizeof want, "gmss: notice: skipped %d tables gmss does "
             "not read: CASECC, ", ntab);
    snprintf(want2, sizeof want2, "gmss: notice: skipped %d element types "
             "gmss does not read", ntype);
    CHECK(ntab >= 10 && ntype >= 10 && strstr(err_, want) &&
              strstr(err_, want2) && !strstr(err_, "skipped table ") &&
              !strstr(err_, " element type ") && count_of(err_, "\n") <= 3,
          "modes_elements.op2: %d skipped tables and %d element types (as "
          "gmss info lists them) in two lines, at most 3 lines in all (%s)",
          ntab, ntype, err_);
    snprintf(args, sizeof args, "modes '%s' -q", path);
    CHECK(run(args) == 0 && !*err_, "-q: no notices (%s)", err_);
    snprintf(path, sizeof path, "%s/peer-data/beam_modes/beam_modes_m1.op2",
             shared);
    snprintf(args, sizeof args, "modes '%s' --subcase 99", path);
    int rc = run(args);
    CHECK(rc == 1 && strstr(err_, "no subcase 99") &&
              strstr(err_, "its subcases with modes: 1") && !*out_,
          "beam_modes_m1.op2 --subcase 99: exit 1 listing subcase 1 (it "
          "printed subcase 1's 10 modes, exit 0) (rc %d: %.200s)", rc, err_);
    snprintf(path, sizeof path, "%s/peer-data/fsi/fsi.pch", shared);
    snprintf(args, sizeof args, "run '%s'", path);
    rc = run(args);
    CHECK(rc == 1 && strstr(err_, "not a job file") &&
              !strstr(err_, "key outside"),
          "gmss run on a punch file: 'not a job file' (%s)", err_);
    snprintf(path, sizeof path, "%s/peer-data/fsi/fsi.op2", shared);
    snprintf(args, sizeof args, "run '%s'", path);
    rc = run(args);
    CHECK(rc == 1 && strstr(err_, "not a job file"),
          "gmss run on an OP2: 'not a job file' (%s)", err_);
}

/* A run: the summary for people, --json, --strict, the overrides, the
 * progress line.  ddir holds the demo (sample.ini, force = yes); the
 * checks pin the seed job's 4 cases (sample_seed.ini). */
static void cli19_runs(const char *ddir)
{
    char args[2048], job[700], p[800];
    /* the summary for people: short, every case's largest Q_s as the JSON
       summary's Q_s array has it, every warning, every file written */
    snprintf(args, sizeof args, "run --json --strict '%s/sample_seed.ini'", ddir);
    int rc = run(args);
    int rc_json = rc;
    static char js[1 << 17];
    snprintf(js, sizeof js, "%s", out_);
    size_t jl = strlen(js);
    int nw = (int)num_after(js, "\"warnings\":");
    const char *wl = strstr(js, "\"warning_list\":[");
    CHECK(js[0] == '{' && jl > 2 && js[jl - 2] == '}' &&
              js[jl - 1] == '\n' && nw >= 1 && wl &&
              count_of(wl, "\",\"") + 1 == nw && strstr(err_, "gmss: warning: "),
          "run --json: one JSON object as before, with 'warning_list' of "
          "the %d warnings; they go to stderr too", nw);
    CHECK(rc_json == 3 && strstr(js, "\"status\":\"ok\""),
          "run --json --strict with %d warnings: exit status 3 (%d)", nw,
          rc_json);
    snprintf(args, sizeof args, "run '%s/sample_seed.ini' --strict", ddir);
    rc = run(args);
    CHECK(rc == 3 && strstr(err_, "--strict"),
          "run --strict: exit status 3, said on stderr (%d)", rc);
    CHECK(out_[0] != '{' && strlen(out_) < 4000 &&
              strstr(out_, "recovery  96 LV modes") &&
              count_of(out_, "max Q_s ") == 4 && !strstr(out_, "\"Q_s\""),
          "run: a summary for people (%zu bytes, not the %zu-byte JSON): "
          "96 LV modes, 4 bound cases", strlen(out_), jl);
    /* each case's largest Q_s, recomputed from the JSON's Q_s array */
    {
        const char *c = js, *h = out_;
        int ok = 0;
        for (int k = 0; k < 4; k++) {
            c = c ? strstr(c, "\"Q_s\":[") : NULL;
            h = h ? strstr(h, "max Q_s ") : NULL;
            if (!c || !h)
                break;
            c += 7;
            double qmax = 0;
            int arg = 0, n = 0;
            while (*c && *c != ']') {
                char *e;
                double v = strtod(c, &e);
                if (v > qmax)
                    qmax = v, arg = n;
                n++;
                c = *e == ',' ? e + 1 : e;
            }
            h += 8;
            double shown = strtod(h, NULL);
            char at[64];
            snprintf(at, sizeof at, "(spacecraft mode %d of %d)", arg + 1, n);
            const char *eol = strchr(h, '\n');
            const char *pat = strstr(h, at);
            ok += fabs(shown - qmax) <= 1e-5 * qmax && pat && pat < eol;
        }
        CHECK(ok == 4, "each case's 'max Q_s' (6 digits) and its mode are "
              "the largest entry of the case's Q_s array (%d of 4)", ok);
    }
    {
        char wn[32];
        snprintf(wn, sizeof wn, "  warnings  %d\n", nw);
        int listed = count_of(out_, "\n    - ");
        CHECK(strstr(out_, wn) && listed == nw &&
                  strstr(out_, "spectrum points have fewer than 10 samples") &&
                  count_of(err_, "gmss: warning: ") == nw,
              "every warning (%d) listed in the summary, and on stderr as "
              "it came", nw);
        int nwr = 0, there = 0;
        for (const char *q = strstr(out_, "\n    /"); q;
             q = strstr(q + 1, "\n    /")) {
            char f[700];
            if (sscanf(q + 5, "%699s", f) == 1) {
                nwr++;
                there += access(f, R_OK) == 0;
            }
        }
        /* six result files and the report's four CSV tables (issue 19) */
        CHECK(strstr(out_, "  written   10 files\n") && nwr == 10 &&
                  there == 10,
              "the 10 files written are listed and exist (%d of %d)", there,
              nwr);
    }
    /* --strict: a stage without warnings stays 0 */
    snprintf(args, sizeof args, "recover '%s/sample_seed.ini' --strict", ddir);
    rc = run(args);
    CHECK(rc == 0 && strstr(out_, "warnings  none"),
          "recover --strict without warnings: exit 0 (%d: %s)", rc, err_);
    /* verify: the bound / exact-transient ratios of each case, as the JSON
       summary's verify entries have them */
    snprintf(args, sizeof args, "verify '%s/sample_seed.ini' -q", ddir);
    rc = run(args);
    {
        static char vt[1 << 13];
        snprintf(vt, sizeof vt, "%s", out_);
        snprintf(args, sizeof args, "verify '%s/sample_seed.ini' -q --json", ddir);
        int rj = run(args);
        const char *vc = strstr(out_, "\"verify\":{");
        vc = vc ? strstr(vc, "\"cases\":[") : NULL;
        char want[160];
        double vb = vc ? num_after(vc, "\"below_1\":") : NAN;
        /* the table row of gmss_cli.c print_ratio */
        snprintf(want, sizeof want, "%-20s %6.0f %7.0f%s %9.3g %9.3g %9.3g",
                 "modal q_s", 60.0, vb, vb > 0 ? "!" : " ",
                 vc ? num_after(vc, "\"min\":") : NAN,
                 vc ? num_after(vc, "\"median\":") : NAN,
                 vc ? num_after(vc, "\"max\":") : NAN);
        CHECK(rc == 0 && rj == 0 && count_of(vt, "modal q_s ") == 4 &&
                  count_of(vt, "member loads ") == 4 &&
                  count_of(vt, "q_s (>= 0.5 % mass)") == 4 &&
                  count_of(vt, "accelerations       ") == 4 &&
                  strstr(vt, want) && strlen(vt) < 8000,
              "verify: per case the q_s / member / displacement / "
              "acceleration ratios, the first as its JSON entry ('%s')",
              want);
    }
    /* a failing run still exits 1, not 3 */
    snprintf(args, sizeof args, "run '%s/none.ini' --strict", ddir);
    CHECK(run(args) == 1, "a failing run under --strict: exit 1");

    /* overrides of [outputs]: the sample's job with force = no, its
       outputs there from the runs above */
    {
        const char *const ed[1] = {"[outputs]|force|no"};
        CHECK(rt_variant(ddir, "gmss_sample", ed, 1, job, sizeof job) == 0,
              "job with force = no written");
    }
    snprintf(args, sizeof args, "run '%s'", job);
    rc = run(args);
    CHECK(rc == 1 && strstr(err_, "exists") && strstr(err_, "--force"),
          "force = no and the outputs there: exit 1, '--force' named (%s)",
          err_);
    snprintf(args, sizeof args, "run '%s' --force -q", job);
    rc = run(args);
    CHECK(rc == 0, "--force replaces them (%s)", err_);
    char od[700];
    snprintf(od, sizeof od, "%s/out19", ddir);
    mkdir(od, 0777);
    snprintf(args, sizeof args, "run '%s' --outdir '%s' --basename=other -q",
             job, od);
    rc = run(args);
    int there = 0;
    static const char *const ext[] = {"_recovered_modes.csv",
                                      "_thrust_qddot.csv", ".op2", ".h5",
                                      ".pch", ".html"};
    for (int k = 0; k < 6; k++) {
        snprintf(p, sizeof p, "%s/other%s", od, ext[k]);
        there += access(p, R_OK) == 0;
    }
    snprintf(p, sizeof p, "%s/other.op2", ddir);
    CHECK(rc == 0 && there == 6 && access(p, F_OK) != 0,
          "--outdir DIR --basename=other: the 6 outputs as DIR/other.*, "
          "none in the job's dir (%d of 6; %s)", there, err_);
    /* the same numbers under the other name: the recovered modes CSV is
       the one the job's own run wrote, byte for byte */
    {
        char a[800], b[800];
        snprintf(a, sizeof a, "%s/other_recovered_modes.csv", od);
        snprintf(b, sizeof b, "%s/gmss_sample_recovered_modes.csv", ddir);
        snprintf(args, sizeof args, "cmp -s '%s' '%s'", a, b);
        CHECK(system(args) == 0, "the overridden run's recovered modes = "
              "the job's own run's");
    }
    snprintf(args, sizeof args, "run '%s' --outdir '%s' --basename other",
             job, od);
    CHECK(run(args) == 1 && strstr(err_, "other.op2") &&
              strstr(err_, "--force"),
          "again without --force (force = no): refused naming the file and "
          "--force (%s)", err_);
    snprintf(args, sizeof args, "run '%s' --outdir '%s/none'", job, ddir);
    CHECK(run(args) == 1 && strstr(err_, "--outdir") &&
              strstr(err_, "No such file"),
          "--outdir of a missing directory: exit 1 naming --outdir (%s)",
          err_);
    snprintf(args, sizeof args, "run '%s' --basename a/b", job);
    CHECK(run(args) == 2 && strstr(err_, "plain file name"),
          "--basename a/b: a usage error (%s)", err_);
    snprintf(args, sizeof args, "rm -rf '%s'", od);
    CHECK(system(args) == 0, "out19 removed");

    /* lv_damping = 1%: what is expected, not 'No such file' */
    {
        const char *const ed[1] = {"[recovery]|lv_damping|1%"};
        rt_variant(ddir, "pct19", ed, 1, job, sizeof job);
        snprintf(args, sizeof args, "run '%s'", job);
        rc = run(args);
        CHECK(rc == 1 && strstr(err_, "lv_damping") &&
                  strstr(err_, "0.01 for 1%") &&
                  !strstr(err_, "No such file"),
              "lv_damping = 1%%: 'write ... 0.01 for 1%%' (%s)", err_);
        unlink(job);
    }

    /* the progress line: on a terminal only, in place (\r), and within the
       bounds stage (each tuning case) */
    {
        const char *const ed[6] = {"[bounds]|tuning|global",
                                   "[bounds]|alpha_min|0.98",
                                   "[bounds]|alpha_max|1.02",
                                   "[bounds]|alpha_step|0.01",
                                   "[bounds]|form|paper",
                                   "[outputs]|html|no"};
        rt_variant(ddir, "tune19", ed, 6, job, sizeof job);
        static char tty[1 << 16];
        snprintf(args, sizeof args, "run '%s' -q", job);
        rc = run_pty(args, tty, sizeof tty);
        CHECK(rc == 0 && count_of(tty, "\r\033[Kgmss run: [") >= 6 &&
                  strstr(tty, "%  read") && strstr(tty, "%  recover") &&
                  strstr(tty, "%  bounds: tuning, case 1 of 2") &&
                  strstr(tty, "%  bounds: pairs") &&
                  strstr(tty, "%  bounds: responses") &&
                  strstr(tty, "100 %"),
              "on a terminal: a progress line redrawn in place (%d draws), "
              "within the bounds stage its steps and the tuning of case 1 "
              "(case 2 reuses its pairs) (rc %d)",
              count_of(tty, "\r\033[Kgmss run: ["), rc);
        /* stdout on the terminal too: the warnings, printed as they came,
           are counted in the summary, not repeated */
        snprintf(args, sizeof args, "bound '%s' -q", job);
        rc = run_pty_out(args, tty, sizeof tty, 1);
        const char *wa = strstr(tty, "  warnings  ");
        int na = wa ? atoi(wa + 12) : -1;
        CHECK(rc == 0 && na >= 1 && wa && strncmp(strchr(wa + 12, ' '),
                                                  " (above)", 8) == 0 &&
                  count_of(tty, "gmss: warning: ") == na &&
                  !strstr(tty, "\n    - "),
              "stdout and stderr on the terminal: the %d warnings once, the "
              "summary says '(above)'", na);
        snprintf(args, sizeof args, "recover '%s' -q", job);
        rc = run(args);
        CHECK(rc == 0 && !strchr(err_, '\r') && !strstr(err_, " %"),
              "stderr not a terminal: no progress line (%s)", err_);
        snprintf(args, sizeof args, "recover '%s' -q --verbose", job);
        rc = run_pty(args, tty, sizeof tty);
        CHECK(rc == 0 && !strstr(tty, "\033[K") &&
                  strstr(tty, "recover (10 %)"),
              "--verbose on a terminal: the log's stage lines, no progress "
              "line");
        unlink(job);
    }
}
/* ==== end of the issue 19 block =========================================== */

/* Peak of component comp (1..6) in a written ref_coupled_iface_accel.csv. */
static double ref_iface_peak(const char *dir, int comp)
{
    char refp[600], line[256];
    snprintf(refp, sizeof refp, "%s/ref_coupled_iface_accel.csv", dir);
    FILE *rf = fopen(refp, "r");
    double want = NAN;
    while (rf && fgets(line, sizeof line, rf))
        if (line[0] == '0' + comp && line[1] == ',')
            want = strtod(line + 2, NULL);
    if (rf)
        fclose(rf);
    return want;
}

/* Issue 15: an event that does not start at rest.  gmss demo --variant
 * cutoff writes the sample with an engine cut-off from a steady 8e5 N
 * thrust (every history starts in the quasi-static equilibrium) and runs
 * it; the verification transient through the recovered modes must match
 * the sample's physical LV + new SC transient, itself started from the
 * physical model's static equilibrium (all 156 modes).  Before issue 15
 * gmss ran the same files from rest and exited 0 with a T1 peak of 128.9
 * for 13.87 (9.3x).  A qddot-only job of the same event is an error naming
 * the file and the column; initial_state = rest is a warning with the
 * figures. */
static void test_nonrest_event(void)
{
    char ddir[] = "/tmp/gmss_cutoff_XXXXXX", args[900];
    CHECK(mkdtemp(ddir) != NULL, "cut-off scratch dir");
    snprintf(args, sizeof args, "demo '%s' --variant cutoff --json", ddir);
    int rc = run(args);
    CHECK(rc == 0, "gmss demo --variant cutoff exits 0 (%s)", err_);
    CHECK(strstr(out_, "\"initial_state\":{\"rule\":\"auto\",\"state\":"
                       "\"static\"") != NULL,
          "cut-off: the summary states the initial state (static, from the "
          "first samples)");
    CHECK(strstr(out_, "\"verify\":{\"start\":\"static\"") != NULL,
          "cut-off: the verification starts in the static equilibrium");
    CHECK(strstr(out_, "\"static_part\":{") != NULL,
          "cut-off: the bounds carry the static part");
    const char *v = strstr(out_, "\"interface_accel_peak\":[");
    double got[6] = {NAN, NAN, NAN, NAN, NAN, NAN};
    if (v) {
        v += strlen("\"interface_accel_peak\":[");
        for (int i = 0; i < 6 && v; i++) {
            got[i] = strtod(v, NULL);
            v = strchr(v, ',');
            v = v ? v + 1 : NULL;
        }
    }
    CHECK_REL(got[0], ref_iface_peak(ddir, 1), 0.03,
              "cut-off: interface T1 peak through the recovered modes vs the "
              "physical static-start transient");
    CHECK_REL(got[2], ref_iface_peak(ddir, 3), 0.03,
              "cut-off: interface T3 peak vs the physical transient");
    /* the same event from qddot alone: not decidable, an error */
    char job[700], cmd[2000];
    snprintf(job, sizeof job, "%s/qdd_only.ini", ddir);
    snprintf(cmd, sizeof cmd, "sed -e '/^q = /d' -e '/^qdot = /d' "
             "'%s/sample.ini' > '%s'", ddir, job);
    CHECK(system(cmd) == 0, "qddot-only job written");
    snprintf(args, sizeof args, "run '%s'", job);
    rc = run(args);
    CHECK(rc == 1 && strstr(err_, "event_qddot.csv does not start at rest") &&
              strstr(err_, "column 4 (composite mode 3)") &&
              strstr(err_, "initial_state"),
          "cut-off from qddot alone: exit 1 naming the file, the column and "
          "the way out (%d: %s)", rc, err_);
    /* declared rest: a warning with the figures, the run goes on */
    snprintf(cmd, sizeof cmd, "sed -e '/^q = /d' -e '/^qdot = /d' -e "
             "'s/^qddot = event_qddot.csv/qddot = event_qddot.csv\\n"
             "initial_state = rest/' '%s/sample.ini' > '%s'", ddir, job);
    CHECK(system(cmd) == 0, "rest job written");
    snprintf(args, sizeof args, "run '%s'", job);
    rc = run(args);
    CHECK(rc == 0 && strstr(err_, "warning: event thrust: initial_state = "
                                  "rest with qdd(0) = 3332.03"),
          "cut-off declared rest: exit 0 with a warning giving qdd(0) (%d: "
          "%.300s)", rc, err_);
    snprintf(cmd, sizeof cmd, "rm -rf '%s'", ddir);
    if (system(cmd) != 0)
        fprintf(stderr, "# could not remove %s\n", ddir);
}

int main(void)
{
    exe = getenv("GMSS_EXE");
    if (!exe)
        check_skip_all("GMSS_EXE not set (run through meson test)");
    /* every check here is on a gmss child process (popen/system), which
       valgrind does not follow (no --trace-children): under valgrind this
       would re-run the commands natively for nothing.  The ASan + UBSan
       stage runs them with an instrumented gmss (GMSS_EXE). */
    if (check_under_valgrind())
        check_skip_all("the checks run gmss as a child process, which "
                       "valgrind does not trace; the ASan stage covers them");

    /* usage and help */
    CHECK(run("--version") == 0 && strstr(out_, "gmss ") == out_,
          "--version exits 0: %s", out_);
    CHECK(run("") == 2, "no command: exit 2");
    CHECK(run("frobnicate") == 2 && strstr(err_, "frobnicate"),
          "unknown command: exit 2, named");
    CHECK(run("help") == 0 && strstr(out_, "gmss modes"), "help lists modes");
    CHECK(run("help modes") == 0 && strstr(out_, "--csv"),
          "help modes explains --csv");
    CHECK(run("help nothing") == 2, "help of an unknown command: exit 2");
    CHECK(run("modes") == 2, "modes without FILE: exit 2");
    CHECK(run("modes x.op2 --bogus") == 2 && strstr(err_, "--bogus"),
          "unknown option: exit 2, named");
    CHECK(run("shape x.op2 --mode 1") == 2, "shape without --grid: exit 2");
    CHECK(run("shape x.op2 --mode one --grid 2") == 2,
          "non-numeric --mode: exit 2");

    /* bad input: exit 1 with the file named */
    CHECK(run("modes /nonexistent/file.op2") == 1 &&
              strstr(err_, "/nonexistent/file.op2"),
          "missing file: exit 1, named: %s", err_);
    CHECK(run("info /tmp") == 1 && strstr(err_, "directory"),
          "a directory: exit 1: %s", err_);

    /* an OP2 holding nothing gmss reads (like a transient run's): info
     * lists its tables and exits 0, modes exits 1 */
    {
        char nd[] = "/tmp/gmss_cli_empty_XXXXXX", np[128], args[256];
        CHECK(mkdtemp(nd) != NULL, "empty-op2 scratch dir");
        snprintf(np, sizeof np, "%s/nothing.op2", nd);
        fixture_modes fm;
        memset(&fm, 0, sizeof fm);
        fm.unknown_table = "XYZTAB";
        gm_err fe;
        gm_err_clear(&fe);
        CHECK(fixture_op2_write(np, 0, 4, &fm, &fe) == 0, "write %s", fe.msg);
        snprintf(args, sizeof args, "info '%s'", np);
        int rc = run(args);
        CHECK(rc == 0 && strstr(out_, "XYZTAB")
                  && strstr(out_, "subcases with modes: 0")
                  && strstr(out_, "no modes, matrices or static result sets"),
              "info of an OP2 without modes: exit 0, its tables listed "
              "(rc %d: %s%s)", rc, out_, err_);
        snprintf(args, sizeof args, "modes '%s'", np);
        rc = run(args);
        CHECK(rc == 1 && strstr(err_, "no modes"),
              "modes of it: exit 1, 'no modes' (rc %d: %s)", rc, err_);
        unlink(np);
        rmdir(nd);
    }

    /* a punch file written here with hand-chosen values */
    char dir[] = "/tmp/gmss_cli_XXXXXX";
    CHECK(mkdtemp(dir) != NULL, "scratch dir");
    char path[512], args[1024];
    snprintf(path, sizeof path, "%s/two.pch", dir);
    FILE *f = fopen(path, "w");
    fputs(punch_text, f);
    fclose(f);

    snprintf(args, sizeof args, "modes '%s' --csv", path);
    int rc = run(args);
    CHECK(rc == 0, "modes --csv on a punch file exits 0 (%s)", err_);
    CHECK(strncmp(out_, "mode,eigenvalue,radians,cycles,generalized_mass\n",
                  48) == 0,
          "CSV header as documented");
    {
        int id;
        double ev, rad, cyc;
        const char *l2 = strchr(out_, '\n');
        const char *l3 = l2 ? strchr(l2 + 1, '\n') : NULL;
        int n = l3 ? sscanf(l3 + 1, "%d,%lf,%lf,%lf", &id, &ev, &rad, &cyc)
                   : 0;
        CHECK(n == 4 && id == 2, "second mode row");
        CHECK_REL(ev, 1.5791367e4, 1e-12, "eigenvalue as punched");
        CHECK_REL(rad, sqrt(1.5791367e4), 1e-12, "radians = sqrt(eigenvalue)");
        CHECK_REL(cyc, sqrt(1.5791367e4) / (2 * M_PI), 1e-12,
                  "cycles = radians / 2 pi");
    }
    snprintf(args, sizeof args, "shape '%s' --mode 2 --grid 20", path);
    rc = run(args);
    CHECK(rc == 0, "shape exits 0 (%s)", err_);
    CHECK_REL(num_after(out_, "T1 "), -0.2, 1e-15, "T1");
    CHECK_REL(num_after(out_, "T3 "), 1e-6, 1e-15, "T3");
    CHECK_REL(num_after(out_, "R2 "), -0.8, 1e-15, "R2");
    CHECK_REL(num_after(out_, "R3 "), 0.9, 1e-15, "R3");
    snprintf(args, sizeof args, "shape '%s' --mode 9 --grid 20", path);
    CHECK(run(args) == 1 && strstr(err_, "mode 9"),
          "absent mode: exit 1, named: %s", err_);
    snprintf(args, sizeof args, "shape '%s' --mode 1 --grid 30", path);
    CHECK(run(args) == 1 && strstr(err_, "point 30"),
          "absent grid: exit 1, named: %s", err_);
    snprintf(args, sizeof args, "modes '%s' --subcase 4", path);
    CHECK(run(args) == 1 && strstr(err_, "subcase 4"),
          "absent subcase: exit 1, named: %s", err_);
    /* conversion: punch -> OP2 -> HDF5 -> punch, the values survive
       (OP2 holds float32: the hand-chosen values are exact in float) */
    {
        char p2[600], p3[600], p4[600];
        snprintf(p2, sizeof p2, "%s/two.op2", dir);
        snprintf(p3, sizeof p3, "%s/two.h5", dir);
        snprintf(p4, sizeof p4, "%s/back.pch", dir);
        snprintf(args, sizeof args, "convert '%s' '%s'", path, p2);
        CHECK(run(args) == 0, "convert punch -> OP2 (%s)", err_);
        CHECK(run(args) == 1 && strstr(err_, "exists"),
              "convert refuses to replace without --force: %s", err_);
        snprintf(args, sizeof args, "convert '%s' '%s' --force", path, p2);
        CHECK(run(args) == 0, "convert --force replaces (%s)", err_);
        snprintf(args, sizeof args, "convert '%s' '%s'", p2, p3);
        CHECK(run(args) == 0, "convert OP2 -> HDF5 (%s)", err_);
        snprintf(args, sizeof args, "convert '%s' '%s'", p3, p4);
        CHECK(run(args) == 0, "convert HDF5 -> punch (%s)", err_);
        snprintf(args, sizeof args, "shape '%s' --mode 2 --grid 20", p4);
        CHECK(run(args) == 0, "shape of the round-tripped file (%s)", err_);
        CHECK_REL(num_after(out_, "R2 "), -0.8, 1e-6, "R2 after 3 formats");
        CHECK_REL(num_after(out_, "T3 "), 1e-6, 1e-6, "T3 after 3 formats");
        /* a 32-bit OP2's shapes are held as its floats: written out again
         * as OP2 and as punch they are the same values */
        char p5[600], p6[600];
        snprintf(p5, sizeof p5, "%s/again.op2", dir);
        snprintf(p6, sizeof p6, "%s/again.pch", dir);
        for (int w = 0; w < 2; w++) {
            const char *dst = w ? p6 : p5;
            snprintf(args, sizeof args, "convert '%s' '%s'", p2, dst);
            int rw = run(args);
            snprintf(args, sizeof args, "shape '%s' --mode 2 --grid 20", dst);
            int rs = rw == 0 ? run(args) : -1;
            CHECK(rw == 0 && rs == 0, "convert OP2 -> %s, shape read back "
                  "(%s)", w ? "punch" : "OP2", err_);
            CHECK_REL(num_after(out_, "R2 "), -0.8, 1e-6, "R2 via %s",
                      w ? "punch" : "OP2");
            unlink(dst);
        }
        snprintf(args, sizeof args, "convert '%s' '%s/x.txt'", path, dir);
        CHECK(run(args) == 1 && strstr(err_, "extension"),
              "unknown output extension: exit 1: %s", err_);
        unlink(p2);
        unlink(p3);
        unlink(p4);
    }
    cli19_options(path); /* issue 19 */
    cli19_messages(dir, path);
    snprintf(args, sizeof args, "info '%s'", path);
    CHECK(run(args) == 0 && strstr(out_, "format: punch") &&
              strstr(out_, "2 modes, 2 points"),
          "info on the punch file");
    unlink(path);
    rmdir(dir);

    /* the demo: the sample problem through the whole chain, checked
       against the sample's own direct eigen-solution (an independent
       reference computed from the assembled LV + rigid-mass model) */
    {
        char ddir[] = "/tmp/gmss_demo_XXXXXX";
        CHECK(mkdtemp(ddir) != NULL, "demo scratch dir");
        snprintf(args, sizeof args, "demo '%s' --json", ddir);
        rc = run(args);
        CHECK(rc == 0, "gmss demo exits 0 (%s)", err_);
        CHECK(strstr(out_, "\"status\":\"ok\"") != NULL, "demo summary ok");
        double ferr = num_after(out_, "\"max_rel_freq_error\":");
        CHECK(ferr <= 1e-8,
              "recovered LV+M0 frequencies vs direct eigen-solution within "
              "1e-8 through the written files (%.3g)",
              ferr);
        CHECK(num_after(out_, "\"lv_modes\":") == 96,
              "L = C - S_d = 102 - 6 LV modes recovered");
        /* verification: the exact coupled transient through the recovered
           LV modes against the sample's physical-model transient (an
           independent reference: all 156 modes of the assembled LV + new
           spacecraft).  T1 interface acceleration peak, 31.8113 m/s^2 in
           ref_coupled_iface_accel.csv; the recovered route truncates to the
           96 LV + 60 spacecraft modes and carries the recovered damping */
        {
            double a1 = num_after(out_, "\"interface_accel_peak\":[");
            char refp[600];
            snprintf(refp, sizeof refp, "%s/ref_coupled_iface_accel.csv",
                     ddir);
            FILE *rf = fopen(refp, "r");
            double want = NAN;
            char line[256];
            while (rf && fgets(line, sizeof line, rf))
                if (line[0] == '1' && line[1] == ',')
                    want = strtod(line + 2, NULL);
            if (rf)
                fclose(rf);
            CHECK_REL(a1, want, 0.03,
                      "verify: interface T1 acceleration peak through the "
                      "recovered modes vs the physical coupled transient");
        }
        verify_member_ratios(ddir, out_); /* issue 6 */
        {
            /* issue 6: the sample variants are named; a wrong one is a
               usage error naming it (the variants themselves: test_sample,
               bench/conservatism.py) */
            char a2[700];
            snprintf(a2, sizeof a2, "demo '%s' --variant heaviest", ddir);
            CHECK(run(a2) == 2 && strstr(err_, "heaviest") &&
                      strstr(err_, "tuned"),
                  "demo --variant heaviest: exit 2, named");
            CHECK(run("help demo") == 0 && strstr(out_, "--variant"),
                  "help demo documents --variant");
        }
        static const char *const outs[] = {
            "gmss_sample_recovered_modes.csv", "gmss_sample_thrust_qddot.csv",
            "gmss_sample.op2", "gmss_sample.h5", "gmss_sample.html",
            "gmss_sample.pch", "sample.ini"};
        for (size_t i = 0; i < sizeof outs / sizeof outs[0]; i++) {
            char p2[600];
            snprintf(p2, sizeof p2, "%s/%s", ddir, outs[i]);
            CHECK(access(p2, R_OK) == 0, "demo wrote %s", outs[i]);
        }
        /* the OP2 written is a valid OP2 the project's reader walks (it
           holds result sets, not modes: the reader says so) */
        snprintf(args, sizeof args, "info '%s/gmss_sample.op2'", ddir);
        rc = run(args);
        CHECK(rc == 0 && strstr(out_, "OUGV1") != NULL &&
                  strstr(out_, "result sets (bound cases)"),
              "gmss info on the written OP2 lists its tables and result "
              "sets (%s)", err_);
        snprintf(args, sizeof args, "info '%s/gmss_sample.h5'", ddir);
        rc = run(args);
        CHECK(rc == 0 && strstr(out_, "result sets (bound cases)") &&
                  strstr(out_, "acceleration"),
              "gmss info on the written HDF5 lists its result sets (%s)",
              err_);
        /* the punch result sets: displacement / acceleration blocks the
           project's punch reader reads back as result sets */
        snprintf(args, sizeof args, "info '%s/gmss_sample.pch'", ddir);
        rc = run(args);
        CHECK(rc == 0 && strstr(out_, "result sets (bound cases)") &&
                  strstr(out_, "DISPLACEMENTS") &&
                  strstr(out_, "ACCELERATION"),
              "punch result sets hold displacement and acceleration blocks");
        /* the job file written by the demo runs again with gmss run */
        snprintf(args, sizeof args, "run '%s/sample.ini' --json", ddir);
        rc = run(args);
        CHECK(rc == 0 && strstr(out_, "\"status\":\"ok\""),
              "gmss run on the demo's job file (%s)", err_);
        /* the stages on their own */
        snprintf(args, sizeof args, "recover '%s/sample.ini' --json", ddir);
        rc = run(args);
        CHECK(rc == 0 && strstr(out_, "\"lv_modes\":96") &&
                  !strstr(out_, "\"cases\""),
              "gmss recover stops after the recovery (%s)", err_);
        snprintf(args, sizeof args, "bound '%s/sample.ini' --json", ddir);
        rc = run(args);
        CHECK(rc == 0 && strstr(out_, "\"cases\"") &&
                  !strstr(out_, "\"outputs\""),
              "gmss bound stops after the bounds (%s)", err_);
        cli19_runs(ddir); /* issue 19: the summary, --strict, overrides */
        srs_job_checks(ddir); /* gmss srs JOB (the issue #5 block above) */
        pad_periods_checks(ddir); /* [srs] pad_periods (issue #5) */
        bad_job_checks(ddir); /* bad job files (the issue #5 block) */
        /* a run that fails part way (a damaged dummy table) still prints a
           small valid summary naming the error */
        {
            char dp[600];
            snprintf(dp, sizeof dp, "%s/dummy_modes.csv", ddir);
            FILE *df = fopen(dp, "w");
            if (df) {
                fputs("mode,freq_hz\n1,abc\n", df);
                fclose(df);
            }
            snprintf(args, sizeof args, "run '%s/sample.ini' --json", ddir);
            rc = run(args);
            size_t ol = strlen(out_);
            CHECK(rc == 1 && strstr(out_, "\"status\":\"failed\"") &&
                      strstr(out_, "dummy_modes.csv") && out_[0] == '{' &&
                      ol >= 2 && out_[ol - 2] == '}',
                  "failing run: exit 1 and a complete JSON summary naming "
                  "the file (%s)",
                  out_);
        }
        snprintf(args, sizeof args, "rm -rf '%s'", ddir);
        CHECK(system(args) == 0, "demo dir removed");
        /* a failing run still prints a valid summary for scripts */
        {
            char jd[] = "/tmp/gmss_badjob_XXXXXX";
            CHECK(mkdtemp(jd) != NULL, "bad-job scratch dir");
            char jp[600];
            snprintf(jp, sizeof jp, "%s/bad.ini", jd);
            FILE *jf = fopen(jp, "w");
            if (jf) {
                fputs("[inputs]\ncomposite_modes = nothere.pch\n", jf);
                fclose(jf);
            }
            snprintf(args, sizeof args, "run '%s' --json", jp);
            rc = run(args);
            CHECK(rc == 1 && strstr(err_, "bad.ini"),
                  "a bad job file: exit 1, the job file named: %s", err_);
            unlink(jp);
            rmdir(jd);
        }
        CHECK(run("demo /nonexistent/dir/x") == 1 && strstr(err_, "/nonexistent"),
              "demo into an impossible directory: exit 1, named: %s", err_);
    }

    srs_standalone_checks(); /* gmss srs --input (the issue #5 block) */
    info_result_files(); /* readback: gmss info on result files */
    convert_result_files(0); /* issue #5: gmss convert on result sets */
    convert_result_files(1); /* the same with sub-rows (OP2, HDF5) */
    routes_checks();
    truncation_checks();
    ltm_checks();
    demo_threads_checks(); /* and components_checks on its demo */

    const char *shared = check_shared_dir();
    if (shared) {
        peer_checks(shared);
        cli19_peer(shared);
    }
    else
        printf("# peer-data checks skipped: no ../shared\n");
    test_nonrest_event(); /* issue 15 */
    return check_done();
}
