/* test_conservatism.c — issue 16: the recommended analysis (what a job gets
 * when it names no form, rule or floor) bounds, on two generated problems,
 * every member load, displacement and relative acceleration of the exact
 * coupled transient; the mass-ratio warning fires where it does not.
 *
 * Reference: `gmss verify`'s exact coupled transient (core/transient: the
 * coupled S + L modal equations of the recovered LV and the new spacecraft,
 * no small-mass approximation) — a physical solution independent of the
 * bound's pair model, compared item by item through the verify CSV
 * (BASENAME_EVENT_verify.csv, every item at full precision).  The
 * transient itself is checked against the sample's physical-model
 * transient in test_cli / doc/verification.md. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/wait.h>
#include <unistd.h>

#include "check.h"

static const char *exe;
static char out_[1 << 20], err_[1 << 16];

static int run(const char *args)
{
    char cmd[4096], op[64], ep[64];
    snprintf(op, sizeof op, "/tmp/gmss_cons_out_%d", (int)getpid());
    snprintf(ep, sizeof ep, "/tmp/gmss_cons_err_%d", (int)getpid());
    snprintf(cmd, sizeof cmd, "'%s' %s >%s 2>%s </dev/null", exe, args, op,
             ep);
    int rc = system(cmd);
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
    if (rc == -1 || !WIFEXITED(rc))
        return -1;
    return WEXITSTATUS(rc);
}

/* The sample's job with every [bounds] key that names a form, a rule, the
 * tuning or the floor removed (so the job defaults apply) and the outputs
 * reduced to HDF5, as DIR/rec.ini. */
static int write_default_job(const char *dir)
{
    char in[512], outp[512], line[1024];
    snprintf(in, sizeof in, "%s/sample.ini", dir);
    snprintf(outp, sizeof outp, "%s/rec.ini", dir);
    FILE *f = fopen(in, "r"), *g = fopen(outp, "w");
    if (!f || !g) {
        if (f)
            fclose(f);
        if (g)
            fclose(g);
        return -1;
    }
    static const char *const drop[] = {"form", "combine_lv", "combine_sc",
                                       "tuning", "base_floor", "basename",
                                       "op2", "punch", "html"};
    while (fgets(line, sizeof line, f)) {
        int skip = 0;
        for (size_t k = 0; k < sizeof drop / sizeof drop[0]; k++) {
            size_t n = strlen(drop[k]);
            if (strncmp(line, drop[k], n) == 0 &&
                (line[n] == ' ' || line[n] == '='))
                skip = 1;
        }
        if (!skip)
            fputs(line, g);
        if (strncmp(line, "[outputs]", 9) == 0)
            fputs("basename = rec\nop2 = no\npunch = no\nhtml = no\n", g);
    }
    fclose(f);
    return fclose(g);
}

typedef struct kstat {
    int n, below;
    double min;
    char worst[128];
} kstat;

/* Ratios of one kind from the verify CSV (columns as plugin/run_verify.c
 * verify_csv writes them); *ncase = distinct (form, lv, sc) keys. */
static int csv_kind(const char *path, const char *kind, kstat *k,
                    int *ncase, char *case0, size_t cap)
{
    FILE *f = fopen(path, "r");
    if (!f)
        return -1;
    char line[2048];
    memset(k, 0, sizeof *k);
    k->min = INFINITY;
    *ncase = 0;
    case0[0] = '\0';
    if (!fgets(line, sizeof line, f)) { /* header */
        fclose(f);
        return -1;
    }
    while (fgets(line, sizeof line, f)) {
        /* event,subcase,form,lv,sc,tuning,alpha,kind,"item",id,sub,comp,
           bound,exact_peak,ratio,... */
        char *fld[20];
        int nf = 0, inq = 0;
        fld[nf++] = line;
        for (char *p = line; *p && nf < 20; p++) {
            if (*p == '"')
                inq = !inq;
            else if (*p == ',' && !inq) {
                *p = '\0';
                fld[nf++] = p + 1;
            }
        }
        if (nf < 15)
            continue;
        char key[128];
        snprintf(key, sizeof key, "%s/%s/%s", fld[2], fld[3], fld[4]);
        if (!case0[0])
            snprintf(case0, cap, "%s", key);
        if (strcmp(key, case0) != 0)
            (*ncase)++;
        if (strcmp(fld[7], kind) != 0)
            continue;
        double r = strtod(fld[14], NULL);
        k->n++;
        k->below += r < 1.0;
        if (r < k->min) {
            k->min = r;
            snprintf(k->worst, sizeof k->worst, "%s", fld[8]);
        }
    }
    *ncase += case0[0] ? 1 : 0;
    fclose(f);
    return 0;
}

static void problem(const char *variant, int want_items)
{
    char dir[] = "/tmp/gmss_cons_XXXXXX", args[1024], path[600];
    CHECK(mkdtemp(dir) != NULL, "%s: scratch dir", variant);
    snprintf(args, sizeof args, "demo '%s' --variant %s --quiet", dir,
             variant);
    int rc = run(args);
    CHECK(rc == 0, "%s: gmss demo (%d: %.300s)", variant, rc, err_);
    CHECK(write_default_job(dir) == 0, "%s: the default job written",
          variant);
    snprintf(args, sizeof args, "verify '%s/rec.ini' --quiet", dir);
    rc = run(args);
    CHECK(rc == 0, "%s: gmss verify of the default job (%d: %.300s)",
          variant, rc, err_);
    CHECK(!strstr(err_, "mass ratio ||M_ii||") &&
              !strstr(err_, "centre of gravity") &&
              !strstr(err_, "starts in a quasi-static state"),
          "%s: where the bounds hold, neither the mass-ratio, the "
          "centre-of-gravity nor the loaded-start warning", variant);
    snprintf(path, sizeof path, "%s/rec_thrust_verify.csv", dir);
    static const char *const kinds[] = {"members", "displacements",
                                        "accelerations"};
    for (int q = 0; q < 3; q++) {
        kstat k;
        int ncase = 0;
        char c0[128];
        int st = csv_kind(path, kinds[q], &k, &ncase, c0, sizeof c0);
        /* the recommended analysis: one case, paper / ABS / ABS */
        CHECK(st == 0 && ncase == 1 && strcmp(c0, "paper/ABS/ABS") == 0,
              "%s: the job defaults give one case, paper / ABS / ABS (%d "
              "cases, first %s)", variant, ncase, c0);
        CHECK(k.n >= want_items && k.below == 0 && k.min >= 1.0,
              "%s: every %s bounded: %d items, %d below 1, smallest "
              "bound / exact peak %.4g (%s)", variant, kinds[q], k.n,
              k.below, k.min, k.worst);
    }
    snprintf(args, sizeof args, "rm -rf '%s'", dir);
    if (system(args) != 0)
        fprintf(stderr, "could not remove %s\n", dir);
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
    /* 80 CBAR components; 60 grid DOFs (10 grids x 6) */
    problem("default", 60);
    problem("inertia", 60);

    /* where the method is measured not to bound (mass ratio 0.1: member
       loads 0.949, displacements 0.358 of the exact peaks with paper ABS /
       ABS, doc/conservatism.md) the run says so with the figure */
    char dir[] = "/tmp/gmss_cons_XXXXXX", args[512];
    CHECK(mkdtemp(dir) != NULL, "heavy: scratch dir");
    snprintf(args, sizeof args, "demo '%s' --variant heavy --json", dir);
    int rc = run(args);
    CHECK(rc == 0 && strstr(err_, "mass ratio ||M_ii||/||M_RR|| = 0.1 above "
                                  "0.05") &&
              strstr(err_, "not guaranteed bounds") &&
              strstr(out_, "not guaranteed bounds"),
          "heavy: the mass-ratio warning on stderr and in the summary (%d: "
          "%.400s)", rc, err_);
    snprintf(args, sizeof args, "rm -rf '%s'", dir);
    if (system(args) != 0)
        fprintf(stderr, "could not remove %s\n", dir);

    /* the offset spacecraft (CG 0.69 m off the axis at 2.28 m: relative
       accelerations measured down to 0.63) gets the CG warning */
    char od[] = "/tmp/gmss_cons_XXXXXX";
    CHECK(mkdtemp(od) != NULL, "offset: scratch dir");
    snprintf(args, sizeof args, "demo '%s' --variant offset --json", od);
    rc = run(args);
    CHECK(rc == 0 && strstr(err_, "centre of gravity is 0.689 off its axis "
                                  "at a height of 2.28") &&
              strstr(out_, "acceleration bounds of this run are not "
                           "guaranteed"),
          "offset: the centre-of-gravity warning with its figures, on "
          "stderr and in the summary (%d: %.600s)", rc, err_);
    snprintf(args, sizeof args, "rm -rf '%s'", od);
    if (system(args) != 0)
        fprintf(stderr, "could not remove %s\n", od);

    /* the engine cut-off (starts from the steady-thrust state; relative
       accelerations measured down to 0.57 of the exact coupled peak at
       grid 306 T3, doc/conservatism.md) gets the loaded-start warning with
       the steady interface acceleration it starts from (T1 13.87: the
       sample's exact coupled transient, ref_coupled_iface_accel.csv, peaks
       at 13.874 in T1, its steady-thrust state before the cut-off) */
    char cd[] = "/tmp/gmss_cons_XXXXXX";
    CHECK(mkdtemp(cd) != NULL, "cutoff: scratch dir");
    snprintf(args, sizeof args, "demo '%s' --variant cutoff --json", cd);
    rc = run(args);
    CHECK(rc == 0 && strstr(err_, "event thrust starts in a quasi-static "
                                  "state (steady interface acceleration "
                                  "T1 13.87 at t = 0)") &&
              strstr(out_, "relative-acceleration bounds of this event are "
                           "not guaranteed"),
          "cutoff: the loaded-start warning with its figure, on stderr and "
          "in the summary (%d: %.600s)", rc, err_);
    snprintf(args, sizeof args, "rm -rf '%s'", cd);
    if (system(args) != 0)
        fprintf(stderr, "could not remove %s\n", cd);
    return check_done();
}
