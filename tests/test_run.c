/* test_run.c — the job runner's method §10 diagnostics through `gmss run`
 * (plugin/run.c), not only in the unit tests of core/bound.c: each must
 * fire in a real run, with the figure an independent reference gives.
 *
 * Mass ratio ||M_ii,new||_F / ||M_RR||_F: the run derives the LV's
 * rigid mass about the interface from the recovered LV + M0 rigid-body
 * modes, (Psi_R Psi_R^T)^-1 - M0; the reference is the sample generator's
 * ratio, computed from the physical LV stick model's mass matrix
 * (core/sample.c, stick_rigid_mass) — a different route to the same number.
 */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/wait.h>
#include <unistd.h>

#include "check.h"
#include "sample.h"

static const char *exe;
static char out_[1 << 20], err_[1 << 16];

/* Run `gmss ARGS` (shell-quoted), capture stdout / stderr, return the exit
 * status (-1: did not exit). */
static int run(const char *args)
{
    return check_run_cmd(exe, args, "run", out_, sizeof out_, err_,
                         sizeof err_);
}

/* The number after "key": in a JSON text, NAN when absent or null. */
static double json_num(const char *js, const char *key)
{
    char k[128];
    snprintf(k, sizeof k, "\"%s\":", key);
    const char *p = strstr(js, k);
    if (!p)
        return NAN;
    char *end;
    double v = strtod(p + strlen(k), &end);
    return end == p + strlen(k) ? NAN : v;
}

/* The sample's own mass ratio for a variant (the physical reference). */
static double sample_ratio(int variant)
{
    gm_sample_opts o;
    sample_opts_default(&o);
    o.variant = variant;
    gm_sample sm;
    gm_err e;
    gm_err_clear(&e);
    if (sample_build(&o, &sm, &e)) {
        CHECK(0, "sample variant %d built: %s", variant, e.msg);
        return NAN;
    }
    double r = sm.mass_ratio;
    sample_free(&sm);
    return r;
}

/* Copy dir/sample.ini into dir/NAME.ini with `spacecraft_rigid_mass`
 * pointing at RIGID and basename NAME. */
static int job_with_rigid(const char *dir, const char *name,
                          const char *rigid, char *path, size_t cap)
{
    char src[600], line[512];
    snprintf(src, sizeof src, "%s/sample.ini", dir);
    snprintf(path, cap, "%s/%s.ini", dir, name);
    FILE *in = fopen(src, "r"), *out = fopen(path, "w");
    if (!in || !out) {
        if (in)
            fclose(in);
        if (out)
            fclose(out);
        return -1;
    }
    while (fgets(line, sizeof line, in)) {
        if (!strncmp(line, "spacecraft_rigid_mass", 21))
            fprintf(out, "spacecraft_rigid_mass = %s\n", rigid);
        else if (!strncmp(line, "basename", 8))
            fprintf(out, "basename = %s\n", name);
        else
            fputs(line, out);
    }
    fclose(in);
    return fclose(out);
}

/* dir/newsc_rigid_mass.csv with every entry times f into dir/NAME. */
static int scale_rigid(const char *dir, const char *name, double f)
{
    char src[600], dst[600], line[2048];
    snprintf(src, sizeof src, "%s/newsc_rigid_mass.csv", dir);
    snprintf(dst, sizeof dst, "%s/%s", dir, name);
    FILE *in = fopen(src, "r"), *out = fopen(dst, "w");
    if (!in || !out) {
        if (in)
            fclose(in);
        if (out)
            fclose(out);
        return -1;
    }
    while (fgets(line, sizeof line, in)) {
        if (line[0] == '#' || line[0] == 'T') {
            fputs(line, out);
            continue;
        }
        char *p = line;
        for (int k = 0; k < 6; k++) {
            char *end;
            double v = strtod(p, &end);
            fprintf(out, "%s%.17g", k ? "," : "", v * f);
            p = *end == ',' ? end + 1 : end;
        }
        fputc('\n', out);
    }
    fclose(in);
    return fclose(out);
}

/* Copy dir/sample.ini into dir/NAME.ini with the spacecraft modes from
 * newsc_modes.op2 (the demo writes it beside the punch: the same modes and
 * CBAR forces, 32-bit floats), basename NAME and [outputs] element_forces
 * = MODE (issue 20). */
static int job_elem_forces(const char *dir, const char *name,
                           const char *mode, char *path, size_t cap)
{
    char src[600], after[256];
    snprintf(src, sizeof src, "%s/sample.ini", dir);
    snprintf(path, cap, "%s/%s.ini", dir, name);
    snprintf(after, sizeof after, "basename = %s\nelement_forces = %s\n",
             name, mode);
    static const char *const drop[] = {"spacecraft_modes", "basename"};
    return check_rewrite_job(src, path, drop, 2, "spacecraft_modes",
                             "spacecraft_modes = newsc_modes.op2\n", after);
}

/* Whether files a and b hold the same bytes (both non-empty). */
static int same_bytes(const char *a, const char *b)
{
    FILE *f = fopen(a, "rb"), *g = fopen(b, "rb");
    int same = f && g;
    long n = 0;
    while (same) {
        int x = fgetc(f), y = fgetc(g);
        if (x != y)
            same = 0;
        if (x == EOF || y == EOF)
            break;
        n++;
    }
    if (f)
        fclose(f);
    if (g)
        fclose(g);
    return same && n > 0;
}

static int file_has(const char *path, const char *needle)
{
    FILE *f = fopen(path, "r");
    if (!f)
        return 0;
    static char buf[1 << 22];
    size_t n = fread(buf, 1, sizeof buf - 1, f);
    buf[n] = '\0';
    fclose(f);
    return strstr(buf, needle) != NULL;
}

int main(void)
{
    exe = getenv("GMSS_EXE");
    if (!exe)
        check_skip_all("GMSS_EXE not set (run through meson test)");
    char dir[] = "/tmp/gmss_run_XXXXXX", hdir[] = "/tmp/gmss_runh_XXXXXX";
    char args[2048], job[700], path[700];
    CHECK(mkdtemp(dir) && mkdtemp(hdir), "scratch dirs");

    /* 1. the sample: the run's mass ratio is the physical model's */
    double r0 = sample_ratio(GM_SAMPLE_DEFAULT);
    snprintf(args, sizeof args, "demo '%s' --json", dir);
    int rc = run(args);
    double got = json_num(out_, "mass_ratio");
    CHECK(rc == 0 && fabs(got - r0) <= 1e-5 * r0,
          "demo: mass ratio %.9g through gmss run, %.9g from the LV stick "
          "model's mass matrix (rc %d)", got, r0, rc);
    CHECK(!strstr(err_, "mass ratio"), "demo: no mass-ratio warning at %.3g",
          got);
    CHECK(strstr(err_, "warning: bound:") &&
              strstr(err_, "fewer than 10 samples per cycle"),
          "demo: the SRS sampling warning of §10 fires through gmss run");
    snprintf(path, sizeof path, "%s/gmss_sample.html", dir);
    CHECK(file_has(path, "Mass ratio ||M_ii||_F / ||M_RR||_F = 0.0004925"),
          "demo: the report states the mass ratio");

    /* 2. the heavy variant: the generator sets the ratio to 0.1 */
    double rh = sample_ratio(GM_SAMPLE_HEAVY);
    snprintf(args, sizeof args, "demo '%s' --variant heavy --json", hdir);
    rc = run(args);
    got = json_num(out_, "mass_ratio");
    CHECK(rc == 0 && fabs(got - rh) <= 1e-5 * rh &&
              fabs(rh - GM_SAMPLE_HEAVY_MASS_RATIO) < 1e-9,
          "heavy: mass ratio %.9g through gmss run, %.9g from the model "
          "(rc %d)", got, rh, rc);

    /* 3. a spacecraft 400x heavier on paper (its M_ii scaled): the ratio
     * scales linearly, 400 x 4.9e-4 = 0.197 > 0.1 -> the warning, in the
     * report (its warnings and the paragraph); the effective-mass warning fires
     * too (the modes now carry 0.25 % of M_ii) */
    CHECK(scale_rigid(dir, "heavy_rigid.csv", 400) == 0 &&
              job_with_rigid(dir, "heavy_paper", "heavy_rigid.csv", job,
                             sizeof job) == 0,
          "job with a 400x rigid mass written");
    snprintf(args, sizeof args, "run '%s' --json", job);
    rc = run(args);
    got = json_num(out_, "mass_ratio");
    CHECK(rc == 0 && fabs(got - 400 * r0) <= 1e-5 * 400 * r0,
          "400x: mass ratio %.6g (expected %.6g; rc %d: %.300s)", got,
          400 * r0, rc, err_);
    CHECK(strstr(err_, "warning: bound: mass ratio ||M_ii||/||M_RR|| = 0.197"),
          "400x: the mass-ratio warning fires through gmss run: %.400s",
          err_);
    CHECK(strstr(err_, "warning: bound: effective mass of the kept "
                       "spacecraft modes in interface direction 1 is 0.3 %"),
          "400x: the effective-mass warning (§10, < 90 %%) fires");
    snprintf(path, sizeof path, "%s/heavy_paper.html", dir);
    CHECK(file_has(path, "ABOVE the limit") &&
              file_has(path, "mass ratio ||M_ii||/||M_RR|| = 0.197 above"),
          "400x: the report says the ratio is above the limit, and lists "
          "the warning");


    /* 4. issue 20: [outputs] element_forces = stream leaves the spacecraft
     * OP2's CBAR forces in the file (io/elemsrc.c) and reads them a row
     * block at a time in the member bound, the response floor's output
     * maps and the report's dominant-mode column; the held route
     * (element_forces = memory, floats as the file holds them) is an
     * independent reader path (io/op2.c's value32): every output the same
     * bytes */
    static const char *const outs[] = {".op2", ".pch",
                                       "_top_member_loads.csv"};
    char jm[700], js[700], pa[800], pb[800];
    CHECK(job_elem_forces(dir, "ef_mem", "memory", jm, sizeof jm) == 0 &&
              job_elem_forces(dir, "ef_str", "stream", js, sizeof js) == 0,
          "stream: jobs written");
    snprintf(args, sizeof args, "run '%s' --verbose", jm);
    rc = run(args);
    CHECK(rc == 0 && !strstr(err_, "read a row block at a time"),
          "stream: element_forces = memory runs, forces held (rc %d: "
          "%.300s)", rc, err_);
    snprintf(args, sizeof args, "run '%s' --verbose", js);
    rc = run(args);
    CHECK(rc == 0 && strstr(err_, "element forces of 1 of 1 blocks (4800 "
                                  "values, 0.0 MiB as floats) left in"),
          "stream: element_forces = stream runs, CBAR forces left in the "
          "OP2 (rc %d: %.400s)", rc, err_);
    CHECK(strstr(err_, "the response floor") && strstr(err_, "raised"),
          "stream: the response floor ran on the streamed forces");
    /* a value outside auto | memory | stream: the job is refused, the
       key and its line named, before any work */
    CHECK(job_elem_forces(dir, "ef_bad", "sometimes", jm, sizeof jm) == 0,
          "stream: bad job written");
    snprintf(args, sizeof args, "run '%s'", jm);
    rc = run(args);
    CHECK(rc != 0 && strstr(err_, "element_forces") &&
              strstr(err_, "sometimes"),
          "stream: element_forces = sometimes refused naming the key (rc "
          "%d: %.300s)", rc, err_);
    for (size_t k = 0; k < sizeof outs / sizeof outs[0]; k++) {
        snprintf(pa, sizeof pa, "%s/ef_mem%s", dir, outs[k]);
        snprintf(pb, sizeof pb, "%s/ef_str%s", dir, outs[k]);
        CHECK(same_bytes(pa, pb), "stream: ef_str%s = ef_mem%s byte for "
              "byte", outs[k], outs[k]);
    }

    snprintf(args, sizeof args, "rm -rf '%s' '%s'", dir, hdir);
    CHECK(system(args) == 0, "scratch removed");
    return check_done();
}
