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
 *
 * --op2 FILE (issue 20): the same forces go through a 32-bit OP2 instead
 * of memory: FILE is written as they are generated (op2_write_modesets
 * for the modes, shapes and a one-element OEF1X CBAR table, whose data
 * records are then rewritten with every element in 16386-word pieces; the
 * values are never all held), then read back with --read stream (default:
 * gm_read_opts.elem_index, the bound reads row blocks through
 * io/elemsrc) or --read float (elem_float: held as value32, what gmss run
 * does).  --comps must be 8 (the CBAR layout).  --keep 1 leaves FILE;
 * --reuse 1 reads an existing FILE (written by the same options) without
 * writing it.  The element bounds are those of the in-memory forces bit
 * for bit (compare --dump).
 */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/resource.h>
#include <time.h>

#include "bound.h"
#include "elemsrc.h"
#include "op2.h"
#include "op2_write.h"
#include "../tests/fuzz/op2_records.h"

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

/* ---- the OP2 route (--op2) -------------------------------------------- */

/* One record of nw words in pieces of at most pw words: word-count
 * marker, then the Fortran block (the framing op2_write.c writes);
 * little-endian host and file. */
typedef struct rec_w {
    FILE *f;
    int64_t left, pleft, pw, pn;
    uint32_t buf[16386 + 6]; /* one piece: count marker, block */
    int64_t nb;
} rec_w;

static void rec_word(rec_w *w, uint32_t v)
{
    if (w->pleft == 0) {
        w->pn = w->left < w->pw ? w->left : w->pw;
        w->buf[0] = 4;
        w->buf[1] = (uint32_t)w->pn;
        w->buf[2] = 4;
        w->buf[3] = (uint32_t)(w->pn * 4);
        w->nb = 4;
        w->pleft = w->pn;
    }
    w->buf[w->nb++] = v;
    w->left--;
    if (--w->pleft == 0) {
        w->buf[w->nb++] = (uint32_t)(w->pn * 4); /* trailing length */
        fwrite(w->buf, 4, (size_t)w->nb, w->f);
    }
}

/* Write FILE: the modes (om^2, unit genmass), shapes, and S x elems CBAR
 * records of generated forces (the lcg stream of the in-memory route,
 * mode-major, element-major, component-minor).  0 on success. */
static int write_op2(const char *path, gm_modeset *ms, const double *om,
                     long elems, uint64_t *seed)
{
    int S = ms->nmode;
    gm_mode *md = calloc((size_t)S, sizeof *md);
    gm_elemres t;
    memset(&t, 0, sizeof t);
    snprintf(t.table, sizeof t.table, "OEF1X");
    snprintf(t.etype, sizeof t.etype, "CBAR");
    t.etype_code = 34;
    t.kind = GM_RES_FORCE;
    t.ncomp = 8;
    static const char cn[8][GM_NAME_MAX] = {"BM1A", "BM2A", "BM1B", "BM2B",
                                           "TS1", "TS2", "AF", "TRQ"};
    t.comp = (char(*)[GM_NAME_MAX])cn;
    int32_t eid1 = 1, sub1 = 0;
    t.nitem = 1;
    t.eid = &eid1;
    t.sub = &sub1;
    t.nmode = S;
    t.value = calloc((size_t)S * 8, sizeof *t.value);
    for (int s = 0; md && s < S; s++)
        md[s] = (gm_mode){s + 1, s + 1, om[s] * om[s], om[s],
                          om[s] / (2 * M_PI), 1.0, om[s] * om[s]};
    ms->mode = md;
    ms->subcase = 1;
    ms->nelemres = 1;
    ms->elemres = &t;
    char tmpl[1100];
    snprintf(tmpl, sizeof tmpl, "%s.template", path);
    gm_op2_write_opts wo;
    op2_write_opts_default(&wo);
    wo.force = 1;
    gm_err e;
    gm_err_clear(&e);
    int rc = md && t.value ? op2_write_modesets(tmpl, ms, 1, NULL, 0, &wo, &e)
                           : -1;
    ms->nelemres = 0;
    ms->elemres = NULL;
    free(t.value);
    if (rc) {
        fprintf(stderr, "template: %s\n", e.msg);
        return 1;
    }
    FILE *ft = fopen(tmpl, "rb");
    fseek(ft, 0, SEEK_END);
    long n = ftell(ft);
    rewind(ft);
    uint8_t *b = malloc((size_t)n);
    if (!b || fread(b, 1, (size_t)n, ft) != (size_t)n)
        return 1;
    fclose(ft);
    remove(tmpl);
    op2r_file f;
    if (op2r_scan(b, n, &f) || f.wb != 4 || f.big) {
        fprintf(stderr, "template: not a little-endian 32-bit OP2\n");
        return 1;
    }
    FILE *fo = fopen(path, "wb");
    if (!fo)
        return 1;
    static char obuf[1 << 22];
    setvbuf(fo, obuf, _IOFBF, sizeof obuf);
    int64_t at = 0;
    int nrec = 0;
    for (int32_t i = 0; i < f.nrec; i++) {
        const op2r_rec *r = &f.rec[i];
        /* the data records of OEF1X: one 9-word entry in the template */
        if (strcmp(r->table, "OEF1X") || r->data < 0 || r->dlen != 36)
            continue;
        int64_t piece0 = r->data - 4 - 12; /* its word-count marker */
        fwrite(b + at, 1, (size_t)(piece0 - at), fo);
        static rec_w w;
        w = (rec_w){.f = fo, .left = elems * 9, .pw = 16386};
        for (long el = 0; el < elems; el++) {
            uint32_t words[9];
            words[0] = (uint32_t)((el + 1) * 10 + 1);
            for (int c = 0; c < 8; c++) {
                float v = (float)((double)(lcg(seed) & 0xffff) - 32768.0);
                memcpy(&words[1 + c], &v, 4);
            }
            for (int k = 0; k < 9; k++)
                rec_word(&w, words[k]);
        }
        at = r->end;
        nrec++;
    }
    fwrite(b + at, 1, (size_t)(n - at), fo);
    free(b);
    op2r_free(&f);
    ms->mode = NULL;
    free(md);
    if (fclose(fo) || nrec != S) {
        fprintf(stderr, "%s: write failed (%d of %d records)\n", path, nrec,
                S);
        return 1;
    }
    return 0;
}

int main(int argc, char **argv)
{
    int S = 300, L = 500, steps = 41, comps = 8, threads = 0;
    long elems = 100000, nt = 3000;
    gm_bound_form form = GM_BFORM_PAPER;
    int store32 = 1;
    double genmass = 1;
    const char *dump = NULL, *op2 = NULL;
    int stream = 1, keep = 0, reuse = 0;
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
        else if (!strcmp(argv[a], "--op2"))
            op2 = argv[a + 1];
        else if (!strcmp(argv[a], "--read"))
            stream = strcmp(argv[a + 1], "float") != 0;
        else if (!strcmp(argv[a], "--keep"))
            keep = atoi(argv[a + 1]);
        else if (!strcmp(argv[a], "--reuse"))
            reuse = atoi(argv[a + 1]);
        else if (!strcmp(argv[a], "--form"))
            form = !strcmp(argv[a + 1], "exact") ? GM_BFORM_EXACT
                                                 : GM_BFORM_PAPER;
        else {
            fprintf(stderr, "unknown option %s\n", argv[a]);
            return 2;
        }
    }
    if (S < 1 || L < 7 || steps < 1 || comps < 1 || elems < 0 || nt < 2 ||
        !(genmass > 0) || (op2 && (comps != 8 || elems < 1))) {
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
    gm_file of;
    gm_file_init(&of);
    gm_elemsrc_op2 so;
    gm_elem_source src;
    double twrite = 0, tread = 0;
    if (op2) {
        /* forces through the file: written as generated, read back */
        if (!reuse && write_op2(op2, &ms, om, elems, &seed))
            return 1;
        if (reuse) /* the same lcg stream as the writer's */
            for (size_t k = 0; k < nval; k++)
                (void)lcg(&seed);
        twrite = now() - t0;
        double t1 = now();
        gm_read_opts ro;
        gm_read_opts_default(&ro);
        ro.want_shapes = 0;
        ro.want_matrices = 0;
        ro.elem_index = stream;
        ro.elem_float = !stream;
        gm_err e1;
        gm_err_clear(&e1);
        if (gm_op2_read(op2, &ro, &of, &e1) || of.nset != 1 ||
            of.set[0].nelemres != 1 || of.set[0].nmode != S) {
            fprintf(stderr, "read %s: %s\n", op2, e1.msg);
            return 1;
        }
        gm_elemres_free(&er);
        er = of.set[0].elemres[0]; /* moved: of no longer owns it */
        memset(&of.set[0].elemres[0], 0, sizeof er);
        if (stream && gm_elemsrc_op2_open(op2, &ms, &so, &src, &e1)) {
            fprintf(stderr, "%s\n", e1.msg);
            return 1;
        }
        tread = now() - t1;
    }
    if (op2) {
        /* nothing to generate */
    } else if (store32)
        er.value32 = malloc((nval ? nval : 1) * sizeof *er.value32);
    else
        er.value = malloc((nval ? nval : 1) * sizeof *er.value);
    if (!op2 && !er.value && !er.value32) {
        fprintf(stderr, "cannot allocate %zu element values\n", S * nrow);
        return 1;
    }
    for (size_t k = 0; !op2 && k < (size_t)S * nrow; k++) {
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
    double fbytes = op2 && stream ? 0 : (double)nval * (store32 ? 4 : 8);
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
    if (op2 && stream)
        sc.elem_src = &src;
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
    if (op2)
        printf("op2 %s: written in %.2f s%s, read (%s) in %.2f s, peak RSS "
               "so far %.1f MiB\n", op2, twrite, reuse ? " (reused)" : "",
               stream ? "index, forces left in the file" : "floats held",
               tread, maxrss_mib());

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
    if (op2) {
        if (stream)
            gm_elemsrc_op2_close(&so);
        gm_file_free(&of);
        if (!keep)
            remove(op2);
    }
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
