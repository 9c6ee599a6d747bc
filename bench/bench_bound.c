/* bench_bound.c — throughput and peak memory of core/bound on synthetic
 * data (not a test).
 *
 *   bench_bound [--sc 300] [--lv 500] [--steps 41] [--elems 100000]
 *               [--comps 8] [--nt 3000] [--threads 0] [--form paper|exact]
 *               [--store float|double] [--genmass 1]
 *
 * Prints: pair-bound throughput (one untuned pass over every (s, l) pair,
 * no responses), then the full bound (global tuning over --steps alphas,
 * three combination cases ABS / RSS / QS+RSS over LV modes sharing one pair
 * computation, RSS over spacecraft modes, member bounds on --elems elements
 * x --comps components with truncation data, grid bounds), wall times and
 * the peak resident set (getrusage ru_maxrss).  Run with --steps 1 and
 * --steps 41 in separate processes to see that memory does not grow with
 * the number of tuning steps.
 *
 * --store float (default) keeps the modal element forces as floats, as a
 * 32-bit OP2 holds them and as gmss run keeps them (gm_elemres_narrow: the
 * generated values are integers, exact in float); --store double keeps
 * them as doubles (CSV / punch input with more than float precision).
 * --genmass g != 1 rescales each mode by 1/sqrt(g) as gmss run does for
 * unit modal mass (gm_elemres_scale_mode).  --dump FILE writes the
 * element bounds of the three cases (binary doubles) to compare the two
 * storages bit for bit.
 */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/resource.h>
#include <time.h>

#include "bound.h"

#ifndef M_PI
#define M_PI 3.14159265358979323846
#endif

static double now(void)
{
    struct timespec t;
    clock_gettime(CLOCK_MONOTONIC, &t);
    return t.tv_sec + 1e-9 * t.tv_nsec;
}

static double maxrss_mib(void)
{
    struct rusage u;
    getrusage(RUSAGE_SELF, &u);
    return u.ru_maxrss / 1024.0; /* Linux: KiB */
}

static double cpu_s(void)
{
    struct rusage u;
    getrusage(RUSAGE_SELF, &u);
    return u.ru_utime.tv_sec + 1e-6 * u.ru_utime.tv_usec + u.ru_stime.tv_sec +
           1e-6 * u.ru_stime.tv_usec;
}

static uint64_t lcg(uint64_t *s)
{
    *s = *s * 6364136223846793005ULL + 1442695040888963407ULL;
    return *s >> 11;
}

static double urand(uint64_t *s) /* [-1, 1) */
{
    return (double)lcg(s) / (double)(1ULL << 52) * 2 - 1;
}

int main(int argc, char **argv)
{
    int S = 300, L = 500, steps = 41, comps = 8, threads = 0;
    long elems = 100000, nt = 3000;
    gm_bound_form form = GM_BFORM_PAPER;
    int store32 = 1;
    double genmass = 1;
    const char *dump = NULL;
    for (int a = 1; a + 1 < argc; a += 2) {
        if (!strcmp(argv[a], "--sc"))
            S = atoi(argv[a + 1]);
        else if (!strcmp(argv[a], "--lv"))
            L = atoi(argv[a + 1]);
        else if (!strcmp(argv[a], "--steps"))
            steps = atoi(argv[a + 1]);
        else if (!strcmp(argv[a], "--elems"))
            elems = atol(argv[a + 1]);
        else if (!strcmp(argv[a], "--comps"))
            comps = atoi(argv[a + 1]);
        else if (!strcmp(argv[a], "--nt"))
            nt = atol(argv[a + 1]);
        else if (!strcmp(argv[a], "--threads"))
            threads = atoi(argv[a + 1]);
        else if (!strcmp(argv[a], "--store"))
            store32 = strcmp(argv[a + 1], "double") != 0;
        else if (!strcmp(argv[a], "--genmass"))
            genmass = atof(argv[a + 1]);
        else if (!strcmp(argv[a], "--dump"))
            dump = argv[a + 1];
        else if (!strcmp(argv[a], "--form"))
            form = !strcmp(argv[a + 1], "exact") ? GM_BFORM_EXACT
                                                 : GM_BFORM_PAPER;
        else {
            fprintf(stderr, "unknown option %s\n", argv[a]);
            return 2;
        }
    }
    if (S < 1 || L < 7 || steps < 1 || comps < 1 || elems < 0 || nt < 2 ||
        !(genmass > 0)) {
        fprintf(stderr, "bad sizes\n");
        return 2;
    }
    const int ni = 6;
    double dt = 1e-3;
    uint64_t seed = 12345;

    /* ---- LV: 6 rigid + elastic modes 1 .. 60 Hz --------------------- */
    double *Om = malloc(L * sizeof *Om), *xil = malloc(L * sizeof *xil);
    double *Psi = malloc((size_t)ni * L * sizeof *Psi);
    double *Qdd = malloc((size_t)L * nt * sizeof *Qdd);
    for (int l = 0; l < L; l++) {
        Om[l] = l < 6 ? 0 : 2 * M_PI * pow(60.0, (double)(l - 6) / (L - 7));
        xil[l] = 0.01;
        for (int i = 0; i < ni; i++)
            Psi[i + ni * l] = 0.01 * urand(&seed);
        double *q = Qdd + (size_t)l * nt, amp = 1 + urand(&seed);
        for (long k = 0; k < nt; k++) {
            double t = k * dt;
            q[k] = l < 6 ? amp * (t < 0.05 ? t / 0.05 : 1.0)
                         : amp * exp(-0.01 * Om[l] * t) * sin(Om[l] * t);
        }
    }
    /* ---- SC: modes 5 .. 500 Hz, 90 % effective mass ----------------- */
    double *om = malloc(S * sizeof *om), *xs = malloc(S * sizeof *xs);
    double *msi = malloc((size_t)S * ni * sizeof *msi), Mii[36] = {0};
    for (int i = 0; i < 6; i++)
        Mii[i + 6 * i] = i < 3 ? 1000 : 500;
    for (int s = 0; s < S; s++) {
        om[s] = 2 * M_PI * 5 * pow(100.0, (double)s / (S > 1 ? S - 1 : 1));
        xs[s] = 0.02;
        for (int i = 0; i < ni; i++)
            msi[s + (size_t)S * i] = sqrt(0.9 * Mii[i + 6 * i] / S) *
                                     (lcg(&seed) & 1 ? 1 : -1);
    }
    /* ---- spacecraft modeset: 100 grids, elements ---------------------- */
    gm_modeset ms;
    memset(&ms, 0, sizeof ms);
    int np = 100;
    ms.nmode = S;
    ms.npoint = np;
    ms.point = calloc(np, sizeof *ms.point);
    ms.shape = malloc((size_t)S * np * 6 * sizeof *ms.shape);
    for (int p = 0; p < np; p++)
        ms.point[p] = (gm_point){1000 + p, GM_POINT_GRID, 0};
    for (size_t k = 0; k < (size_t)S * np * 6; k++)
        ms.shape[k] = 0.01 * urand(&seed);
    gm_elemres er;
    memset(&er, 0, sizeof er);
    snprintf(er.table, sizeof er.table, "OEF1X");
    snprintf(er.etype, sizeof er.etype, "CBAR");
    er.kind = GM_RES_FORCE;
    er.ncomp = comps;
    er.comp = calloc(comps, sizeof *er.comp);
    for (int c = 0; c < comps; c++)
        snprintf(er.comp[c], GM_NAME_MAX, "F%d", c + 1);
    er.nitem = elems;
    er.eid = calloc(elems ? elems : 1, sizeof *er.eid);
    er.sub = calloc(elems ? elems : 1, sizeof *er.sub);
    for (long j = 0; j < elems; j++)
        er.eid[j] = (int32_t)(j + 1);
    er.nmode = S;
    size_t nrow = (size_t)elems * comps;
    double t0 = now();
    size_t nval = (size_t)S * nrow;
    if (store32)
        er.value32 = malloc((nval ? nval : 1) * sizeof *er.value32);
    else
        er.value = malloc((nval ? nval : 1) * sizeof *er.value);
    if (!er.value && !er.value32) {
        fprintf(stderr, "cannot allocate %zu element values\n", S * nrow);
        return 1;
    }
    for (size_t k = 0; k < (size_t)S * nrow; k++) {
        double v = (double)(lcg(&seed) & 0xffff) - 32768.0;
        if (store32)
            er.value32[k] = (float)v; /* exact: |v| <= 2^15 */
        else
            er.value[k] = v;
    }
    if (genmass != 1) {
        gm_err e0;
        gm_err_clear(&e0);
        for (int s = 0; s < S; s++)
            if (gm_elemres_scale_mode(&er, s, 1.0 / sqrt(genmass), &e0)) {
                fprintf(stderr, "%s\n", e0.msg);
                return 1;
            }
    }
    double fbytes = (double)nval * (store32 ? 4 : 8);
    double *ltm = malloc((nrow ? nrow : 1) * ni * sizeof *ltm);
    for (size_t k = 0; k < nrow * ni; k++)
        ltm[k] = urand(&seed);
    const double *ltms[1] = {ltm};
    double *phiR = malloc((size_t)np * 6 * ni * sizeof *phiR);
    for (size_t k = 0; k < (size_t)np * 6 * ni; k++)
        phiR[k] = urand(&seed);
    ms.nelemres = 1;
    ms.elemres = &er;
    double tgen = now() - t0;

    gm_bound_lv lv = {0};
    lv.L = L;
    lv.ni = ni;
    lv.Omega = Om;
    lv.xi = xil;
    lv.Psi = Psi;
    lv.nt = nt;
    lv.dt = dt;
    lv.Qdd = Qdd;
    lv.ld_mode = nt;
    lv.ld_time = 1;
    gm_bound_sc sc = {0};
    sc.S = S;
    sc.ni = ni;
    sc.omega = om;
    sc.xi = xs;
    sc.m_si = msi;
    sc.M_ii = Mii;
    sc.modes = &ms;
    sc.phi_R_pt = phiR;
    sc.ltm_static = ltms;
    gm_bound_opts o;
    bound_opts_default(&o);
    o.max_threads = threads;
    gm_err e;
    gm_err_clear(&e);
    printf("bench_bound: S %d x L %d pairs, %s form, %d tuning steps, %ld "
           "elements x %d components (%.0f MiB of modal element forces as "
           "%s, generated in %.2f s), %ld samples per LV history\n", S, L,
           bound_form_name(form), steps, elems, comps, fbytes / 1048576.0,
           store32 ? "float" : "double", tgen, nt);

    /* pair throughput: one untuned pass, no responses */
    {
        gm_bound_opts op = o;
        op.want_members = op.want_grids = 0;
        gm_bound_case c1 = {form, GM_TUNE_NONE, GM_COMB_RSS, GM_COMB_RSS};
        gm_results r = {0};
        double a = now();
        int st = bound_run(&lv, &sc, 1, &c1, &op, &r, NULL, &e);
        double b = now() - a;
        if (st) {
            fprintf(stderr, "bound: %s\n", e.msg);
            return 1;
        }
        printf("untuned pass (spectra + %d pairs): %.3f s\n", S * L, b);
        gm_results_free(&r);
    }
    /* full bound */
    o.tune_lo = steps == 1 ? 1.0 : 0.9;
    o.tune_step = steps == 1 ? 1.0 : 0.2 / (steps - 1);
    o.tune_hi = steps == 1 ? 1.0 : 0.9 + (steps - 1) * o.tune_step;
    gm_bound_case cs[3] = {
        {form, GM_TUNE_GLOBAL, GM_COMB_ABS, GM_COMB_RSS},
        {form, GM_TUNE_GLOBAL, GM_COMB_RSS, GM_COMB_RSS},
        {form, GM_TUNE_GLOBAL, GM_COMB_QSRSS, GM_COMB_RSS},
    };
    gm_results r = {0};
    gm_bound_diag d;
    double rss0 = maxrss_mib(), a = now(), c0 = cpu_s();
    int st = bound_run(&lv, &sc, 3, cs, &o, &r, &d, &e);
    double b = now() - a, cb = cpu_s() - c0;
    if (st) {
        fprintf(stderr, "bound: %s\n", e.msg);
        return 1;
    }
    printf("full bound: %.3f s wall, %.3f s CPU (%d tuning steps x %d pairs = %.3g pair "
           "bounds, %.3g pairs/s overall; design alpha %.4f; 3 cases x %zu "
           "element bounds)\n", b, cb, d.cd[0].ncurve, S * L,
           (double)d.cd[0].ncurve * S * L,
           (double)d.cd[0].ncurve * S * L / b, d.cd[0].alpha, nrow);
    printf("peak RSS: %.1f MiB (%.1f MiB before the full bound; input "
           "element forces %.1f MiB)\n", maxrss_mib(), rss0,
           fbytes / 1048576.0);
    if (dump) {
        FILE *f = fopen(dump, "wb");
        for (int k = 0; f && k < r.nset; k++)
            for (int b = 0; b < r.set[k].nelemres; b++)
                fwrite(r.set[k].elemres[b].value, sizeof(double),
                       (size_t)r.set[k].elemres[b].nitem *
                           (size_t)r.set[k].elemres[b].ncomp, f);
        if (!f || fclose(f)) {
            fprintf(stderr, "cannot write %s\n", dump);
            return 1;
        }
    }
    bound_diag_free(&d);
    gm_results_free(&r);
    ms.elemres = NULL;
    ms.nelemres = 0;
    gm_elemres_free(&er);
    gm_modeset_free(&ms);
    free(Om);
    free(xil);
    free(Psi);
    free(Qdd);
    free(om);
    free(xs);
    free(msi);
    free(ltm);
    free(phiR);
    return 0;
}
