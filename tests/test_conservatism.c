/* test_conservatism.c — issue 16: the recommended analysis (what a job gets
 * when it names no form, rule or floor) bounds, on two generated problems,
 * every member load, displacement and relative acceleration of the exact
 * coupled transient, and q_s of every spacecraft mode with >= 0.5 % of the
 * mass (the massive-mode floor, core/massive.h; on the sample also over
 * the physical-model transient's peaks); the mass-ratio warning fires
 * where it does not.
 *
 * Reference: `gmss verify`'s exact coupled transient (core/transient: the
 * coupled S + L modal equations of the recovered LV and the new spacecraft,
 * no small-mass approximation) — a physical solution independent of the
 * bound's pair model, compared item by item through the verify CSV
 * (BASENAME_EVENT_verify.csv, every item at full precision).  The
 * transient itself is checked against the sample's physical-model
 * transient in test_cli / doc/verification.md.
 *
 * Since session 11 the recommended analysis is paper / ABS / RSS (session
 * 12: QS+RSS over LV modes) with the
 * response floor (doc/bounds.md "Response floor"): the items that floor
 * sets are >= 1 x verify by construction, so every member-load bound and
 * the interface grid's absolute accelerations are also checked against
 * the PHYSICAL model's peaks (ref_coupled_member_peaks.csv,
 * ref_coupled_iface_accel.csv), which share nothing with the recovery. */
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
    return check_run_cmd(exe, args, "cons", out_, sizeof out_, err_,
                         sizeof err_);
}

/* The sample's job with every [bounds] key that names a form, a rule, the
 * tuning or the floor removed (so the job defaults apply) and the outputs
 * reduced to HDF5, as DIR/rec.ini. */
static int write_default_job(const char *dir)
{
    char in[512], outp[512];
    snprintf(in, sizeof in, "%s/sample.ini", dir);
    snprintf(outp, sizeof outp, "%s/rec.ini", dir);
    static const char *const drop[] = {"form", "combine_lv", "combine_sc",
                                       "tuning", "base_floor",
                                       "massive_floor", "response_floor",
                                       "basename",
                                       "op2", "punch", "html"};
    return check_rewrite_job(in, outp, drop, sizeof drop / sizeof drop[0],
                             NULL, NULL,
                             "basename = rec\nop2 = no\npunch = no\n"
                             "html = no\n");
}

typedef struct kstat {
    int n, below;
    double min;
    double med; /* element n / 2 of the sorted ratios (as the bench) */
    char worst[128];
} kstat;

static int cmp_dbl(const void *a, const void *b)
{
    double x = *(const double *)a, y = *(const double *)b;
    return (x > y) - (x < y);
}

/* Ratios of one kind from the verify CSV (columns as plugin/run_verify.c
 * verify_csv writes them); *ncase = distinct (form, lv, sc) keys. */
static int csv_kind(const char *path, const char *kind, double min_share,
                    kstat *k, int *ncase, char *case0, size_t cap)
{
    FILE *f = fopen(path, "r");
    if (!f)
        return -1;
    char line[2048];
    static double rv[8192];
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
        /* mass_share (column 17): max_i m_si^2 / M_ii(i,i) of a mode */
        if (min_share > 0 && (nf < 17 || strtod(fld[16], NULL) < min_share))
            continue;
        double r = strtod(fld[14], NULL);
        if (k->n < (int)(sizeof rv / sizeof rv[0]))
            rv[k->n] = r;
        k->n++;
        k->below += r < 1.0;
        if (r < k->min) {
            k->min = r;
            snprintf(k->worst, sizeof k->worst, "%s", fld[8]);
        }
    }
    *ncase += case0[0] ? 1 : 0;
    fclose(f);
    int nv = k->n < (int)(sizeof rv / sizeof rv[0])
                 ? k->n
                 : (int)(sizeof rv / sizeof rv[0]);
    qsort(rv, (size_t)nv, sizeof rv[0], cmp_dbl);
    k->med = nv > 0 ? rv[nv / 2] : NAN;
    return 0;
}

/* issue 16 (tests "massive modes"): the share of the spacecraft's mass
 * above which a mode's q_s must be bounded (bench/conservatism.py
 * MASS_SHARE) */
#define MASSIVE_SHARE 0.005

/* The sample's own reference, an exact transient of the PHYSICAL assembled
 * LV + spacecraft (ref_coupled_qs_peaks.csv: mode,freq_hz,peak_abs_q,...;
 * shares nothing with the recovered modes): the q_s bounds of the massive
 * modes (verify CSV column 13) over its peaks.  Measured 1.0073 at the
 * smallest (mode 44, 469.8 Hz); without the +-10 % envelope 0.977 (modes
 * 35, 36: component damping in verify against the physical model's
 * system-mode damping, doc/verification.md "Two damping conventions"; the
 * floors take both since session 12). */
static void check_physical_qs(const char *dir, const char *vcsv)
{
    char rp[600], line[2048];
    snprintf(rp, sizeof rp, "%s/ref_coupled_qs_peaks.csv", dir);
    FILE *f = fopen(rp, "r");
    CHECK(f != NULL, "default: the physical-model reference %s", rp);
    if (!f)
        return;
    double ref[256] = {0};
    while (fgets(line, sizeof line, f)) {
        int m;
        double hz, pk;
        if (sscanf(line, "%d,%lf,%lf", &m, &hz, &pk) == 3 && m >= 1 &&
            m < 256)
            ref[m] = pk;
    }
    fclose(f);
    f = fopen(vcsv, "r");
    CHECK(f != NULL, "default: %s", vcsv);
    if (!f)
        return;
    int n = 0, below = 0, worst = 0;
    double rmin = INFINITY;
    while (fgets(line, sizeof line, f)) {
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
        if (nf < 17 || strcmp(fld[7], "q_s") != 0 ||
            strtod(fld[16], NULL) < MASSIVE_SHARE)
            continue;
        int m = atoi(fld[9]);
        if (m < 1 || m >= 256 || !(ref[m] > 0))
            continue;
        double r = strtod(fld[12], NULL) / ref[m];
        n++;
        below += r < 1.0;
        if (r < rmin) {
            rmin = r;
            worst = m;
        }
    }
    fclose(f);
    CHECK(n >= 30 && below == 0,
          "default: q_s bounds of the %d massive modes over the physical-"
          "model transient's peaks: %d below 1, smallest %.4f (mode %d)", n,
          below, rmin, worst);
}

/* Issue 16, the response floor (doc/bounds.md "Response floor"): its
 * items are >= 1 x gmss verify by construction (the envelope of the same
 * coupled transient), so the check that can fail is against the sample's
 * PHYSICAL assembled-model transient (the generator's
 * ref_coupled_member_peaks.csv: eid,peak_BM1A..peak_TRQ; and
 * ref_coupled_iface_accel.csv: comp,peak_abs_accel,... the interface
 * grid's absolute acceleration), which shares nothing with the recovered
 * LV modes.  Every member-load bound of every case over its physical peak
 * (and, with grid = the interface grid, that grid's acceleration bounds)
 * >= 1; *n_out the items compared, *rmin_out the smallest ratio. */
static void check_physical_members(const char *tag, const char *dir,
                                   const char *vcsv, int grid, int *n_out,
                                   double *rmin_out)
{
    static const char *const cbar[8] = {"BM1A", "BM2A", "BM1B", "BM2B",
                                        "TS1",  "TS2",  "AF",   "TRQ"};
    static const char *const dof[6] = {"T1", "T2", "T3", "R1", "R2", "R3"};
    char rp[600], line[2048];
    enum { NE = 64 };
    int eid[NE];
    double pk[NE][8], acc[6] = {0, 0, 0, 0, 0, 0};
    int ne = 0;
    snprintf(rp, sizeof rp, "%s/ref_coupled_member_peaks.csv", dir);
    FILE *f = fopen(rp, "r");
    CHECK(f != NULL, "%s: the physical-model reference %s", tag, rp);
    while (f && fgets(line, sizeof line, f))
        if (ne < NE && sscanf(line, "%d,%lf,%lf,%lf,%lf,%lf,%lf,%lf,%lf",
                              &eid[ne], &pk[ne][0], &pk[ne][1], &pk[ne][2],
                              &pk[ne][3], &pk[ne][4], &pk[ne][5], &pk[ne][6],
                              &pk[ne][7]) == 9)
            ne++;
    if (f)
        fclose(f);
    snprintf(rp, sizeof rp, "%s/ref_coupled_iface_accel.csv", dir);
    f = fopen(rp, "r");
    CHECK(f != NULL, "%s: the physical-model reference %s", tag, rp);
    while (f && fgets(line, sizeof line, f)) {
        int c;
        double a;
        if (sscanf(line, "%d,%lf", &c, &a) == 2 && c >= 1 && c <= 6)
            acc[c - 1] = a;
    }
    if (f)
        fclose(f);
    f = fopen(vcsv, "r");
    CHECK(f != NULL, "%s: %s", tag, vcsv);
    int n = 0, na = 0, below = 0;
    double rmin = INFINITY, amin = INFINITY;
    char worst[160] = "";
    while (f && fgets(line, sizeof line, f)) {
        char *fld[20];
        int nf = 0, inq = 0;
        fld[nf++] = line;
        for (char *q = line; *q && nf < 20; q++) {
            if (*q == '"')
                inq = !inq;
            else if (*q == ',' && !inq) {
                *q = '\0';
                fld[nf++] = q + 1;
            }
        }
        if (nf < 15)
            continue;
        int id = atoi(fld[9]);
        double b = strtod(fld[12], NULL), ref = 0;
        if (strcmp(fld[7], "members") == 0) {
            for (int e = 0; e < ne; e++)
                if (eid[e] == id)
                    for (int c = 0; c < 8; c++)
                        if (strcmp(fld[11], cbar[c]) == 0)
                            ref = pk[e][c];
        } else if (grid > 0 && strcmp(fld[7], "accelerations") == 0 &&
                   id == grid) {
            for (int c = 0; c < 6; c++)
                if (strcmp(fld[11], dof[c]) == 0)
                    ref = acc[c];
            if (ref > 0) {
                na++;
                amin = fmin(amin, b / ref);
            }
        }
        if (!(ref > 0))
            continue;
        double r = b / ref;
        n++;
        below += r < 1.0;
        if (r < rmin) {
            rmin = r;
            snprintf(worst, sizeof worst, "%s %s/%s/%s", fld[8], fld[2],
                     fld[3], fld[4]);
        }
    }
    if (f)
        fclose(f);
    CHECK(n >= 80 && below == 0 && (grid <= 0 || na >= 6),
          "%s: member-load%s bounds over the physical-model transient's "
          "peaks: %d items (%d interface grid accelerations, smallest "
          "%.4g), %d below 1, smallest %.4f (%s)", tag,
          grid > 0 ? " and interface grid acceleration" : "", n, na, amin,
          below, rmin, worst);
    *n_out = n;
    *rmin_out = rmin;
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
              !strstr(err_, "starts in a quasi-static state") &&
              !strstr(err_, "truncated spacecraft") &&
              !strstr(err_, "expected to be conservative"),
          "%s: where the bounds hold, neither the mass-ratio, the "
          "centre-of-gravity, the loaded-start, the truncation nor the "
          "expected-conservatism warning", variant);
    snprintf(path, sizeof path, "%s/rec_thrust_verify.csv", dir);
    static const char *const kinds[] = {"members", "displacements",
                                        "accelerations"};
    for (int q = 0; q < 3; q++) {
        kstat k;
        int ncase = 0;
        char c0[128];
        int st = csv_kind(path, kinds[q], 0, &k, &ncase, c0, sizeof c0);
        /* the recommended analysis (session 12): one case, paper / QS+RSS
           over LV modes / RSS over spacecraft modes, with the response
           floor */
        CHECK(st == 0 && ncase == 1 && strcmp(c0, "paper/QS+RSS/RSS") == 0,
              "%s: the job defaults give one case, paper / QS+RSS / RSS (%d "
              "cases, first %s)", variant, ncase, c0);
        CHECK(k.n >= want_items && k.below == 0 && k.min >= 1.0,
              "%s: every %s bounded: %d items, %d below 1, smallest "
              "bound / exact peak %.4g (%s)", variant, kinds[q], k.n,
              k.below, k.min, k.worst);
    }
    /* issue 16's named classes include the 6 interface force and moment
       components (verify's exact coupled peaks of M_ii Psi Q'' + sum m_is
       q_s'') */
    {
        kstat k;
        int ncase = 0;
        char c0[128];
        int st = csv_kind(path, "interface_force", 0, &k, &ncase, c0,
                          sizeof c0);
        CHECK(st == 0 && k.n == 6 && k.below == 0 && k.min >= 1.0,
              "%s: every interface force component bounded: %d items, %d "
              "below 1, smallest bound / exact peak %.4g (%s)", variant,
              k.n, k.below, k.min, k.worst);
    }
    /* issue 16: q_s of every mode with >= 0.5 % of the spacecraft's mass in
       some direction (the massive-mode floor, doc/bounds.md; before it the
       sample's mode 50, 746 Hz, was at 0.075 and inertia's mode 31 at
       0.027) */
    {
        kstat k;
        int ncase = 0;
        char c0[128];
        int st = csv_kind(path, "q_s", MASSIVE_SHARE, &k, &ncase, c0,
                          sizeof c0);
        CHECK(st == 0 && k.n >= 30 && k.below == 0 && k.min >= 1.0,
              "%s: q_s of every mode with >= 0.5 %% of the mass bounded: %d "
              "modes, %d below 1, smallest bound / exact peak %.4g (%s)",
              variant, k.n, k.below, k.min, k.worst);
    }
    CHECK(!strstr(err_, "massive_floor = off"),
          "%s: no massive-mode warning with the floor on", variant);
    /* the response floor's items are >= 1 x verify by construction: the
       independent check is the physical model (measured: members >= 1.08
       on default, 1.02 on inertia, doc/conservatism.md) */
    {
        int n = 0;
        double rmin = 0;
        check_physical_members(variant, dir, path, -1, &n, &rmin);
    }
    if (!strcmp(variant, "default")) {
        check_physical_qs(dir, path);
        /* without the floor the run says which q_s are not bounds */
        char jp[600], jo[600], line[1024];
        snprintf(jp, sizeof jp, "%s/rec.ini", dir);
        snprintf(jo, sizeof jo, "%s/rec_off.ini", dir);
        FILE *f = fopen(jp, "r"), *g = fopen(jo, "w");
        CHECK(f && g, "default: %s written", jo);
        while (f && g && fgets(line, sizeof line, f)) {
            fputs(line, g);
            if (strncmp(line, "[bounds]", 8) == 0)
                fputs("massive_floor = off\n", g);
        }
        if (f)
            fclose(f);
        if (g)
            fclose(g);
        snprintf(jp, sizeof jp, "%s", jo);
        snprintf(args, sizeof args, "bound '%s' --quiet --force", jp);
        rc = run(args);
        CHECK(rc == 0 && strstr(err_, "massive_floor = off: the q_s bounds "
                                      "of the 36 spacecraft modes with >= "
                                      "0.5 % of the spacecraft's mass"),
              "default: massive_floor = off warns with the count (%d: "
              "%.400s)", rc, err_);
    }
    snprintf(args, sizeof args, "rm -rf '%s'", dir);
    if (system(args) != 0)
        fprintf(stderr, "could not remove %s\n", dir);
}

/* The interface grid's own absolute accelerations (the OP2 spacecraft
 * with geometry: accelerations absolute) are the M0-loaded interface
 * acceleration, not bounds: the run says so, and the verify CSV shows the
 * warning is true (the grid's smallest ratio below 1) while it stays
 * silent with relative accelerations (the punch spacecraft, above). */
static void interface_grid_warning(void)
{
    char dir[] = "/tmp/gmss_cons_XXXXXX", args[1024], path[600];
    CHECK(mkdtemp(dir) != NULL, "interface grid: scratch dir");
    snprintf(args, sizeof args, "demo '%s' --quiet", dir);
    int rc = run(args);
    CHECK(rc == 0 && write_default_job(dir) == 0,
          "interface grid: demo and job (%d)", rc);
    snprintf(args, sizeof args, "sed -i 's/^spacecraft_modes = .*/"
             "spacecraft_modes = newsc_modes.op2/' '%s/rec.ini'", dir);
    CHECK(system(args) == 0, "interface grid: the OP2 spacecraft named");
    const char *w = "absolute-acceleration bounds of the interface grid 116 "
                    "are the M0-loaded LV's interface acceleration";
    /* the defaults (the response floor on): the interface grid's absolute
       accelerations are the coupled envelope, no warning; >= 1 x verify
       by construction, and over the physical model's interface
       acceleration (ref_coupled_iface_accel.csv, measured 1.01 at the
       smallest, T3) and its member loads (1.08) >= 1 */
    snprintf(args, sizeof args, "verify '%s/rec.ini' --json --quiet", dir);
    rc = run(args);
    CHECK(rc == 0 && !strstr(err_, w) &&
              strstr(out_, "\"set_by_response_floor\""),
          "interface grid: with the response floor no warning, the verify "
          "summary counts the items it set (%d: %.300s)", rc, err_);
    snprintf(path, sizeof path, "%s/rec_thrust_verify.csv", dir);
    {
        int n = 0;
        double rmin = 0;
        check_physical_members("interface grid", dir, path, 116, &n, &rmin);
    }
    /* response_floor = off: the warning, and it is true */
    snprintf(args, sizeof args, "sed -i 's/^\\[bounds\\]/[bounds]\\n"
             "response_floor = off/' '%s/rec.ini'", dir);
    CHECK(system(args) == 0, "interface grid: response_floor = off");
    snprintf(args, sizeof args, "verify '%s/rec.ini' --json --quiet", dir);
    rc = run(args);
    CHECK(rc == 0 && strstr(err_, w) && strstr(out_, w),
          "interface grid: the warning on stderr and in the summary (%d: "
          "%.300s)", rc, err_);
    FILE *f = fopen(path, "r");
    char line[2048];
    double gmin = INFINITY, omin = INFINITY;
    while (f && fgets(line, sizeof line, f)) {
        /* kind column 8, "item" column 9, ratio column 15 */
        char *fld[20];
        int nf = 0, inq = 0;
        fld[nf++] = line;
        for (char *q = line; *q && nf < 20; q++) {
            if (*q == '"')
                inq = !inq;
            else if (*q == ',' && !inq) {
                *q = '\0';
                fld[nf++] = q + 1;
            }
        }
        if (nf < 15 || strcmp(fld[7], "accelerations") != 0)
            continue;
        double r = strtod(fld[14], NULL);
        if (strstr(fld[8], "116 "))
            gmin = fmin(gmin, r);
        else
            omin = fmin(omin, r);
    }
    if (f)
        fclose(f);
    CHECK(gmin < 1 && omin >= 1,
          "interface grid: its absolute accelerations below 1 (smallest "
          "%.3g), every other grid's bounded (smallest %.3g)", gmin, omin);
    snprintf(args, sizeof args, "rm -rf '%s'", dir);
    if (system(args) != 0)
        fprintf(stderr, "could not remove %s\n", dir);
}

/* the number after "key": in JSON text s (NAN if absent or null) */
static double json_num_after(const char *s, const char *key)
{
    const char *p = strstr(s, key);
    if (!p || !(p = strchr(p + strlen(key), ':')))
        return NAN;
    char *end;
    double v = strtod(p + 1, &end);
    return end == p + 1 ? NAN : v;
}

/* Issue 16, session 13: without the response floor nothing raised the
 * member-load, displacement, acceleration and interface-force bounds and
 * the run said nothing about them (the expected-conservatism estimate
 * needs the floor).  Now (plugin/run_bound.c noresp_report) a case whose
 * SC rule is not ABS, or any case without the massive floor, warns with
 * the measured figures; massive floor + ABS over spacecraft modes gets an
 * info line (measured >= NORESP_ABS_MIN = 1.06 on 7 problems).  On the
 * sample: the default job does not warn; with response_floor = off it
 * warns on stderr and in the summary, and the warning is true (verify's
 * relative accelerations measured 0.459, displacements 0.985); with ABS
 * over spacecraft modes it does not, and verify's members, displacements
 * and interface forces are >= 1.06 there (measured 1.111, 1.141, 2.29). */
#define CONS_NORESP_WARN "no response floor (response_floor = off)"
#define CONS_NORESP_ABS_MIN 1.06 /* the info line's claim (run_bound.c) */
static void noresp_warning(void)
{
    char dir[] = "/tmp/gmss_cons_XXXXXX", args[1024], path[600];
    CHECK(mkdtemp(dir) != NULL, "no response floor: scratch dir");
    snprintf(args, sizeof args, "demo '%s' --quiet", dir);
    int rc = run(args);
    CHECK(rc == 0 && write_default_job(dir) == 0,
          "no response floor: demo and default job (%d)", rc);
    snprintf(args, sizeof args, "bound '%s/rec.ini' --json --quiet", dir);
    rc = run(args);
    CHECK(rc == 0 && !strstr(err_, "no response floor") &&
              !strstr(out_, "\"no_response_floor\""),
          "no response floor: the default job (the floors on) does not "
          "warn (%d)", rc);
    /* response_floor = off: the warning, and it is true */
    snprintf(args, sizeof args, "sed -i 's/^\\[bounds\\]/[bounds]\\n"
             "response_floor = off/' '%s/rec.ini'", dir);
    CHECK(system(args) == 0, "no response floor: response_floor = off");
    snprintf(args, sizeof args, "verify '%s/rec.ini' --json --quiet", dir);
    rc = run(args);
    const char *wl = strstr(out_, "\"warning_list\"");
    CHECK(rc == 0 && strstr(err_, CONS_NORESP_WARN) &&
              strstr(err_, "bounds of 1 of 1 cases (paper / LV QS+RSS / "
                           "SC RSS)") &&
              strstr(err_, "relative accelerations 0.165") && wl &&
              strstr(wl, CONS_NORESP_WARN) &&
              strstr(out_, "\"no_response_floor\""),
          "no response floor: the warning names the case and the figures, "
          "on stderr and in the summary (%d: %.600s)", rc, err_);
    snprintf(path, sizeof path, "%s/rec_thrust_verify.csv", dir);
    kstat ka, kd;
    int ncase = 0;
    char c0[128];
    int st = csv_kind(path, "accelerations", 0, &ka, &ncase, c0, sizeof c0);
    st |= csv_kind(path, "displacements", 0, &kd, &ncase, c0, sizeof c0);
    printf("# no response floor, paper / QS+RSS / RSS: accelerations min "
           "%.4g (%d of %d below 1), displacements min %.4g (%d below 1)\n",
           ka.min, ka.below, ka.n, kd.min, kd.below);
    CHECK(st == 0 && ka.n >= 60 && ka.below > 0 && kd.below > 0,
          "no response floor: the warning is true: accelerations (min "
          "%.4g, %d below 1) and displacements (min %.4g, %d below 1) "
          "below verify's exact peaks", ka.min, ka.below, kd.min, kd.below);
    /* ABS over spacecraft modes with the massive floor: an info line, and
       its claim holds on the sample */
    snprintf(args, sizeof args, "sed -i 's/^\\[bounds\\]/[bounds]\\n"
             "combine_sc = abs/' '%s/rec.ini'", dir);
    CHECK(system(args) == 0, "no response floor: combine_sc = abs");
    snprintf(args, sizeof args, "verify '%s/rec.ini' --json --quiet", dir);
    rc = run(args);
    CHECK(rc == 0 && !strstr(err_, "no response floor") &&
              strstr(out_, "\"cases_warned\":0"),
          "no response floor: SC ABS with the massive floor: no warning, "
          "the summary counts 0 cases warned (%d)", rc);
    static const char *const kinds[] = {"members", "displacements",
                                        "interface_force"};
    for (int q = 0; q < 3; q++) {
        kstat k;
        st = csv_kind(path, kinds[q], 0, &k, &ncase, c0, sizeof c0);
        CHECK(st == 0 && k.n >= 6 && k.min >= CONS_NORESP_ABS_MIN,
              "no response floor, SC ABS: every %s bound >= %.3g x "
              "verify's exact peak (min %.4g, %s; %d items)", kinds[q],
              CONS_NORESP_ABS_MIN, k.min, k.worst, k.n);
    }
    /* without the massive floor every case warns, ABS too */
    snprintf(args, sizeof args, "sed -i 's/^\\[bounds\\]/[bounds]\\n"
             "massive_floor = off/' '%s/rec.ini'", dir);
    CHECK(system(args) == 0, "no response floor: massive_floor = off");
    snprintf(args, sizeof args, "bound '%s/rec.ini' --quiet --force", dir);
    rc = run(args);
    CHECK(rc == 0 && strstr(err_, "no response floor (massive_floor = "
                                  "off)") &&
              strstr(err_, "members 0.521"),
          "no response floor: massive_floor = off warns for SC ABS too "
          "(%d: %.400s)", rc, err_);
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
    interface_grid_warning();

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
    /* the demo's job runs the recommended analysis: with the response
       floor the relative accelerations are the coupled envelope, no
       warning; the seed's job (response floor off) warns */
    CHECK(rc == 0 && !strstr(err_, "relative-acceleration bounds of this "
                                   "event are not guaranteed"),
          "cutoff: no loaded-start acceleration warning with the response "
          "floor (%d)", rc);
    snprintf(args, sizeof args, "run '%s/sample_seed.ini' --json", cd);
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

    /* issue 16, session 12: a spacecraft mode near an LV mode (tuned:
       mode 23 at 50.70 Hz, the thrust-driven LV + M0 mode 21 at f_s / f_l
       = 0.94) makes the member-load bounds conservative by a median of
       5.4 x the exact coupled peaks; the run says so before verify, with
       the mode and the LV term that carry it (doc/conservatism.md
       "Expected conservatism"): stderr, summary, HTML report.  Its figure
       (bound / the response floor's envelope) is a LOWER estimate of
       verify's median, which the exact transient checks here; default and
       inertia (problem() above) do not warn. */
    {
        char ud[] = "/tmp/gmss_cons_XXXXXX", up[600];
        CHECK(mkdtemp(ud) != NULL, "tuned: scratch dir");
        snprintf(args, sizeof args, "demo '%s' --variant tuned --json", ud);
        rc = run(args);
        static const char cw[] = "member-load bounds are expected to be "
                                 "conservative by ~";
        const char *pe = strstr(err_, cw);
        CHECK(rc == 0 && pe && strstr(out_, cw) &&
                  strstr(err_, "spacecraft mode 23 (50.7 Hz") &&
                  strstr(err_, "LV + M0 mode 21 (53.88 Hz"),
              "tuned: the expected-conservatism warning with the mode and "
              "the LV term, on stderr and in the summary (%d: %.600s)", rc,
              err_);
        /* session 13 (PT-1, doc/conservatism.md "Per-term measurement"):
           the warning says where the term's excess is, and the summary
           has the parts: the paper and exact (impulse) forms of that
           term within 5 % of each other, the pair alone under its own
           forcing (test_bound checks it against an RK4) well below both
           (measured 5.07 x on this problem with tuning = none) */
        static const char cp[] = "that term's pair alone, driven by its "
                                 "own LV + M0 forcing, peaks ";
        const char *pp = strstr(err_, cp);
        double fac = pp ? strtod(pp + sizeof cp - 1, NULL) : NAN;
        double qp = json_num_after(out_, "\"lv_term_Q_paper\"");
        double qe = json_num_after(out_, "\"lv_term_Q_exact\"");
        double qf = json_num_after(out_, "\"lv_term_Q_forced\"");
        double qc = json_num_after(out_, "\"lv_term_Q\"");
        CHECK(isfinite(fac) && fac > 3 && isfinite(qp) && qc == qp &&
                  fabs(qe / qp - 1) < 0.05 && qf > 0 &&
                  fabs(qc / qf / fac - 1) < 2e-3,
              "tuned: the warning's per-term clause (x %.4g) = lv_term_Q "
              "%.6g / lv_term_Q_forced %.6g; paper %.6g, exact %.6g",
              fac, qc, qf, qp, qe);
        const char *pj = strstr(out_, "\"member_median_over_floor\"");
        double est = pj && strchr(pj, ':') ? strtod(strchr(pj, ':') + 1,
                                                    NULL)
                                           : NAN;
        snprintf(up, sizeof up, "%s/gmss_sample.html", ud);
        FILE *uf = fopen(up, "rb");
        int in_rep = 0;
        if (uf) {
            static char html[1 << 22];
            size_t n = fread(html, 1, sizeof html - 1, uf);
            html[n] = '\0';
            in_rep = strstr(html, cw) != NULL;
            fclose(uf);
        }
        CHECK(in_rep, "tuned: the warning in the HTML report (%s)", up);
        CHECK(write_default_job(ud) == 0, "tuned: the default job written");
        snprintf(args, sizeof args, "verify '%s/rec.ini' --quiet", ud);
        rc = run(args);
        kstat k;
        int ncase = 0;
        char c0[128];
        snprintf(up, sizeof up, "%s/rec_thrust_verify.csv", ud);
        int st = rc == 0 ? csv_kind(up, "members", 0, &k, &ncase, c0,
                                    sizeof c0)
                         : -1;
        /* the warning is true: verify's median is above the threshold
           (measured 5.39) and at least the run's estimate (3.06) */
        CHECK(st == 0 && k.n == 80 && k.med > 2.5 && isfinite(est) &&
                  est > 2.5 && est <= k.med * (1 + 1e-9),
              "tuned: verify's member-load median %.4g > 2.5 and >= the "
              "run's estimate %.4g (%d items, rc %d)", k.med, est, k.n, rc);
        snprintf(args, sizeof args, "rm -rf '%s'", ud);
        if (system(args) != 0)
            fprintf(stderr, "could not remove %s\n", ud);
    }

    /* the truncated spacecraft (12 of 60 modes: member loads measured down
       to 0.18, accelerations 0.16 of the all-mode exact peaks with the
       recommended analysis and both dynamic residuals, session 13,
       doc/bounds.md "Truncated spacecraft: the coupled dynamic residual")
       gets a warning naming the item classes that are not guaranteed,
       with the figures: stderr, summary, HTML report */
    char td[] = "/tmp/gmss_cons_XXXXXX", path[600];
    CHECK(mkdtemp(td) != NULL, "truncated: scratch dir");
    snprintf(args, sizeof args, "demo '%s' --variant truncated --json", td);
    rc = run(args);
    static const char tw[] = "MEMBER LOADS, DISPLACEMENTS, ACCELERATIONS, "
                             "INTERFACE FORCES and q_s here are not "
                             "guaranteed bounds";
    CHECK(rc == 0 && strstr(err_, "truncated spacecraft (the kept modes "
                                  "carry 15.8 % of M_ii in direction 1") &&
              strstr(err_, tw) && strstr(err_, "members to 0.18 (2 of 80") &&
              strstr(err_, "accelerations 0.16 (6 of 66)") &&
              strstr(err_, "against the full model") && strstr(out_, tw),
          "truncated: the truncation warning names member loads, "
          "displacements, accelerations, interface forces and q_s with the "
          "figures, whole, on stderr and in the summary (%d: %.900s)", rc,
          err_);
    /* the coupled dynamic residual (core/trunc.h TC-2) is computed for it:
       the coupled rocking interface acceleration R1 that the M0-loaded LV
       has not (its PSA 3.4e-9 there, measured 16.1 coupled) */
    {
        const char *q = strstr(out_, "\"dyn_coupled\":[");
        const char *m = strstr(out_, "\"dyn\":[");
        double c[6] = {0}, d0[6] = {0};
        int ok = q && m;
        if (q)
            q += strlen("\"dyn_coupled\":[");
        if (m)
            m += strlen("\"dyn\":[");
        for (int i = 0; ok && i < 6; i++) {
            char *e1, *e2;
            c[i] = strtod(q, &e1);
            d0[i] = strtod(m, &e2);
            ok = e1 != q && e2 != m;
            q = e1 + 1;
            m = e2 + 1;
        }
        CHECK(ok && c[3] > 1.0 && d0[3] < 1e-6,
              "truncated: the summary's coupled dynamic residual in R1 %.4g "
              "(M0-loaded %.3g)", c[3], d0[3]);
    }
    snprintf(path, sizeof path, "%s/gmss_sample.html", td);
    FILE *hf = fopen(path, "rb");
    int in_report = 0;
    if (hf) {
        static char html[1 << 22];
        size_t n = fread(html, 1, sizeof html - 1, hf);
        html[n] = '\0';
        in_report = strstr(html, tw) != NULL;
        fclose(hf);
    }
    CHECK(in_report, "truncated: the truncation warning in the HTML report "
          "(%s)", path);
    snprintf(args, sizeof args, "rm -rf '%s'", td);
    if (system(args) != 0)
        fprintf(stderr, "could not remove %s\n", td);
    noresp_warning(); /* issue 16, session 13 */
    return check_done();
}
