/* bench_transient.c — time the exact coupled transient (core/transient.c,
 * method.md §9) for S + L = 200, 500, 1000 coupled modes and run the
 * NumPy/SciPy peer (bench/transient_peer.py) on the same system in the
 * same run.
 *
 * usage: bench_transient [--sizes 200,500,1000] [--steps 100000]
 *                        [--reps 3] [--dense-steps 2000] [--lsim-max 200]
 *                        [--dir /tmp]
 *                        [--peer bench/transient_peer.py | --no-peer]
 *                        [--dump FILE] [--compare64]
 *
 * The system is synthetic and deterministic: S = L = (S+L)/2, 6 interface
 * DOF, 6 rigid-body LV modes, LV modes 2..200 Hz (xi 1 %), spacecraft modes
 * 5..150 Hz (xi 2 %), M0 = M_res / 2, dt = 1 ms, forcing on every LV mode
 * (a thrust ramp plus decaying sines).  Per size:
 *   - gm_tr_coupled_run_ex (GM_TR_AUTO: the modal path here) on all
 *     --steps samples, peaks of Q, q, Q'' and R_i'', --reps runs, each
 *     followed by one run of the peer's "schur" method (interleaved: the
 *     machine is shared); wall and process CPU time, medians, ratios;
 *     RSS high-water of this process before and after the runs;
 *   - the system, the forcing and gmss's peaks are written to
 *     <dir>/transient_<N>.bin (float64, native order); the peer compares
 *     its peaks with gmss's; its peak RSS comes from /usr/bin/time;
 *   - scipy.signal.lsim once for N <= --lsim-max;
 *   - the dense Van Loan path (GM_TR_DENSE) and the modal path on the first
 *     --dense-steps samples, peaks compared;
 *   - --dump FILE appends gmss's peaks (Q, q, Q'', R_i'' of the last
 *     full-length run, "%.17g" one a line, after a "# N nt" line) so that
 *     two builds can be compared number by number;
 *   - --compare64: after each gmss run, the same run with
 *     GM_TR_MODAL64 (every output row of every block formed in double:
 *     no row skip, no single-precision screening, core/peakscreen.h),
 *     timed, peaks compared;
 *   - the 1-minute load average (/proc/loadavg) before and after each
 *     size: the machine is shared, wall times mean little without it.
 */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include <sys/resource.h>

#include "transient.h"

static double now(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

static double cpu_now(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts);
    return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

static int cmp_d(const void *a, const void *b)
{
    double x = *(const double *)a, y = *(const double *)b;
    return (x > y) - (x < y);
}

static double median(double *v, int n)
{
    qsort(v, (size_t)n, sizeof *v, cmp_d);
    return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

/* deterministic uniform in [-1, 1) */
static double urand(unsigned long long *s)
{
    *s = *s * 6364136223846793005ULL + 1442695040888963407ULL;
    return (double)(*s >> 11) / 4503599627370496.0 - 1.0;
}

typedef struct sysdata {
    size_t S, L, ni, nt;
    double dt;
    double *omega_s, *xi_s, *m_si, *M_ii, *Omega_l, *xi_l, *Psi, *M0, *F;
} sysdata;

static void sys_free(sysdata *d)
{
    free(d->omega_s);
    free(d->xi_s);
    free(d->m_si);
    free(d->M_ii);
    free(d->Omega_l);
    free(d->xi_l);
    free(d->Psi);
    free(d->M0);
    free(d->F);
}

static int sys_make(sysdata *d, size_t N, size_t nt)
{
    const double PI = 3.14159265358979323846;
    memset(d, 0, sizeof *d);
    size_t S = N / 2, L = N - S, ni = 6;
    d->S = S, d->L = L, d->ni = ni, d->nt = nt, d->dt = 1e-3;
    d->omega_s = malloc(S * sizeof(double));
    d->xi_s = malloc(S * sizeof(double));
    d->m_si = malloc(S * ni * sizeof(double));
    d->M_ii = calloc(ni * ni, sizeof(double));
    d->Omega_l = malloc(L * sizeof(double));
    d->xi_l = malloc(L * sizeof(double));
    d->Psi = malloc(ni * L * sizeof(double));
    d->M0 = malloc(ni * ni * sizeof(double));
    d->F = malloc(L * nt * sizeof(double));
    if (!d->omega_s || !d->xi_s || !d->m_si || !d->M_ii || !d->Omega_l ||
        !d->xi_l || !d->Psi || !d->M0 || !d->F)
        return -1;
    unsigned long long seed = 12345 + N;
    for (size_t s = 0; s < S; s++) {
        d->omega_s[s] = 2 * PI * (5.0 + 145.0 * (double)s / (double)(S - 1));
        d->xi_s[s] = 0.02;
        for (size_t i = 0; i < ni; i++)
            d->m_si[s + S * i] = urand(&seed) * sqrt(500.0 / (double)S);
    }
    /* M_ii = m_is m_si + a positive residual mass */
    for (size_t a = 0; a < ni; a++)
        for (size_t b = 0; b < ni; b++) {
            double v = 0;
            for (size_t s = 0; s < S; s++)
                v += d->m_si[s + S * a] * d->m_si[s + S * b];
            d->M_ii[a + ni * b] = v + (a == b ? (a < 3 ? 100.0 : 10.0) : 0);
        }
    /* M0 = half the residual mass: M_ii - M0 - m_is m_si stays positive
     * semi-definite, as for a real spacecraft (M0 <= M_res) */
    for (size_t k = 0; k < ni * ni; k++)
        d->M0[k] = 0.0;
    for (size_t a = 0; a < ni; a++)
        d->M0[a + ni * a] = 0.5 * (a < 3 ? 100.0 : 10.0);
    for (size_t l = 0; l < L; l++) {
        if (l < 6) {
            d->Omega_l[l] = 0.0;
            d->xi_l[l] = 0.0;
        } else {
            d->Omega_l[l] =
                2 * PI * (2.0 + 198.0 * (double)(l - 6) / (double)(L - 7));
            d->xi_l[l] = 0.01;
        }
        for (size_t i = 0; i < ni; i++)
            d->Psi[i + ni * l] = 0.01 * urand(&seed);
    }
    double *amp = malloc(2 * L * sizeof *amp);
    if (!amp)
        return -1;
    for (size_t l = 0; l < 2 * L; l++)
        amp[l] = urand(&seed);
    for (size_t k = 0; k < nt; k++) {
        double t = d->dt * (double)k;
        double thrust = t < 0.05 ? t / 0.05 : 1.0;
        for (size_t l = 0; l < L; l++)
            d->F[l + L * k] =
                100.0 * amp[l] * thrust +
                50.0 * amp[L + l] * exp(-0.5 * t) *
                    sin(2 * PI * (3.0 + (double)(l % 40)) * t);
    }
    free(amp);
    return 0;
}

static int run_once(const sysdata *d, size_t nt, gm_tr_method method,
                    double *pQ, double *pq, double *pQdd, double *pRi,
                    double *sec, double *cpu, gm_tr_info *info)
{
    gm_tr_coupled cp = {.S = d->S, .L = d->L, .ni = d->ni,
                        .omega_s = d->omega_s, .xi_s = d->xi_s,
                        .m_si = d->m_si, .ldmsi = d->S, .M_ii = d->M_ii,
                        .Omega_l = d->Omega_l, .xi_l = d->xi_l,
                        .Psi = d->Psi, .ldpsi = d->ni, .M0 = d->M0};
    gm_err e;
    gm_err_clear(&e);
    double t0 = now(), c0 = cpu_now();
    int st = gm_tr_coupled_run_ex(&cp, d->dt, nt, d->F, d->L, pQ, pq, pQdd,
                                  NULL, pRi, NULL, method, info, &e);
    *sec = now() - t0;
    if (cpu)
        *cpu = cpu_now() - c0;
    if (st)
        fprintf(stderr, "bench_transient: %s\n", e.msg);
    return st;
}

/* header (6 doubles: N S L ni nt dt), M C K (N x N), Psi (ni x L),
 * F (L x nt), gmss peaks Q (L), q (S), Q'' (L), R_i'' (ni) */
static int write_bin(const char *path, const sysdata *d, size_t nt,
                     const double *pQ, const double *pq, const double *pQdd,
                     const double *pRi)
{
    size_t N = d->S + d->L;
    double *M = malloc(N * N * sizeof *M), *C = malloc(N * N * sizeof *C),
           *K = malloc(N * N * sizeof *K);
    FILE *f = fopen(path, "wb");
    int rc = -1;
    gm_err e;
    gm_tr_coupled cp = {.S = d->S, .L = d->L, .ni = d->ni,
                        .omega_s = d->omega_s, .xi_s = d->xi_s,
                        .m_si = d->m_si, .ldmsi = d->S, .M_ii = d->M_ii,
                        .Omega_l = d->Omega_l, .xi_l = d->xi_l,
                        .Psi = d->Psi, .ldpsi = d->ni, .M0 = d->M0};
    if (M && C && K && f &&
        gm_tr_coupled_build(&cp, M, C, K, N, NULL, 0, &e) == GMSS_OK) {
        double hdr[6] = {(double)N, (double)d->S, (double)d->L,
                         (double)d->ni, (double)nt, d->dt};
        if (fwrite(hdr, sizeof(double), 6, f) == 6 &&
            fwrite(M, sizeof(double), N * N, f) == N * N &&
            fwrite(C, sizeof(double), N * N, f) == N * N &&
            fwrite(K, sizeof(double), N * N, f) == N * N &&
            fwrite(d->Psi, sizeof(double), d->ni * d->L, f) ==
                d->ni * d->L &&
            fwrite(d->F, sizeof(double), d->L * nt, f) == d->L * nt &&
            fwrite(pQ, sizeof(double), d->L, f) == d->L &&
            fwrite(pq, sizeof(double), d->S, f) == d->S &&
            fwrite(pQdd, sizeof(double), d->L, f) == d->L &&
            fwrite(pRi, sizeof(double), d->ni, f) == d->ni)
            rc = 0;
    }
    if (f && fclose(f) != 0)
        rc = -1;
    free(M);
    free(C);
    free(K);
    return rc;
}

/* 1-minute load average, NAN if unknown */
static double loadavg1(void)
{
    FILE *f = fopen("/proc/loadavg", "r");
    double v = NAN;
    if (f) {
        if (fscanf(f, "%lf", &v) != 1)
            v = NAN;
        fclose(f);
    }
    return v;
}

static int dump_peaks(const char *path, size_t N, size_t nt,
                      const sysdata *d, const double *pQ, const double *pq,
                      const double *pQdd, const double *pRi)
{
    FILE *f = fopen(path, "a");
    if (!f)
        return -1;
    fprintf(f, "# N %zu nt %zu: Q (%zu), q (%zu), Qdd (%zu), Ri (%zu)\n", N,
            nt, d->L, d->S, d->L, d->ni);
    const double *v[4] = {pQ, pq, pQdd, pRi};
    size_t c[4] = {d->L, d->S, d->L, d->ni};
    for (int k = 0; k < 4; k++)
        for (size_t i = 0; i < c[k]; i++)
            fprintf(f, "%.17g\n", v[k][i]);
    return fclose(f) == 0 ? 0 : -1;
}

static double maxrss_mb(void)
{
    struct rusage ru;
    getrusage(RUSAGE_SELF, &ru);
    return (double)ru.ru_maxrss / 1024.0;
}

/* Run the peer; echo its output; return its time (s) and peak RSS (MB) by
 * parsing "time_s=" and "peer_maxrss_kb=" (from /usr/bin/time). */
static int run_peer(const char *peer, const char *path, const char *method,
                    size_t steps, double *sec, double *cpu, double *rss,
                    double *setup)
{
    char cmd[8192];
    snprintf(cmd, sizeof cmd,
             "/usr/bin/time -f 'peer_maxrss_kb=%%M peer_cpu_s=%%U %%S' "
             "/usr/bin/python3 -I %s "
             "%s %s %zu 2>&1",
             peer, path, method, steps);
    FILE *p = popen(cmd, "r");
    if (!p)
        return -1;
    char line[4096];
    *sec = NAN;
    *rss = NAN;
    *cpu = NAN;
    while (fgets(line, sizeof line, p)) {
        char *q;
        if ((q = strstr(line, "peer_maxrss_kb="))) {
            *rss = atof(q + 15) / 1024.0;
            char *c = strstr(line, "peer_cpu_s=");
            if (c) {
                char *e2;
                double u = strtod(c + 11, &e2);
                *cpu = u + strtod(e2, NULL);
            }
            continue;
        }
        if ((q = strstr(line, "time_s=")))
            *sec = atof(q + 7);
        if ((q = strstr(line, "(setup ")) && setup)
            *setup = atof(q + 7);
        fputs(line, stdout);
    }
    int rc = pclose(p);
    fflush(stdout);
    return rc == 0 && isfinite(*sec) ? 0 : -1;
}

static double rel_peak_diff(const double *a, const double *b, size_t n)
{
    double d = 0, s = 0;
    for (size_t i = 0; i < n; i++) {
        d = fmax(d, fabs(a[i] - b[i]));
        s = fmax(s, fabs(b[i]));
    }
    return s > 0 ? d / s : d;
}

int main(int argc, char **argv)
{
    size_t sizes[8] = {200, 500, 1000}, nsz = 3, steps = 100000;
    int reps = 3, cmp64 = 0;
    size_t lsim_max = 200, dense_steps = 2000, peer_steps = 0;
    const char *dir = "/tmp", *peer = "bench/transient_peer.py",
               *dump = NULL;
    for (int a = 1; a < argc; a++) {
        if (!strcmp(argv[a], "--sizes") && a + 1 < argc) {
            nsz = 0;
            char *p = argv[++a];
            while (*p && nsz < 8) {
                sizes[nsz++] = strtoul(p, &p, 10);
                if (*p == ',')
                    p++;
            }
        } else if (!strcmp(argv[a], "--steps") && a + 1 < argc)
            steps = strtoul(argv[++a], NULL, 10);
        else if (!strcmp(argv[a], "--reps") && a + 1 < argc)
            reps = atoi(argv[++a]);
        else if (!strcmp(argv[a], "--dense-steps") && a + 1 < argc)
            dense_steps = strtoul(argv[++a], NULL, 10);
        else if (!strcmp(argv[a], "--peer-steps") && a + 1 < argc)
            peer_steps = strtoul(argv[++a], NULL, 10);
        else if (!strcmp(argv[a], "--lsim-max") && a + 1 < argc)
            lsim_max = strtoul(argv[++a], NULL, 10);
        else if (!strcmp(argv[a], "--dir") && a + 1 < argc)
            dir = argv[++a];
        else if (!strcmp(argv[a], "--peer") && a + 1 < argc)
            peer = argv[++a];
        else if (!strcmp(argv[a], "--compare64"))
            cmp64 = 1;
        else if (!strcmp(argv[a], "--no-peer"))
            peer = NULL;
        else if (!strcmp(argv[a], "--dump") && a + 1 < argc)
            dump = argv[++a];
        else {
            fprintf(stderr, "usage: %s [--sizes 200,500,1000] [--steps N] "
                            "[--reps R] [--dense-steps N] [--peer-steps N] "
                            "[--lsim-max N] "
                            "[--dir DIR] [--peer PY | --no-peer] "
                            "[--dump FILE] [--compare64]\n",
                    argv[0]);
            return 2;
        }
    }
    if (reps < 1 || reps > 99)
        reps = 3;
    if (steps < 2) {
        fprintf(stderr, "bench_transient: --steps must be >= 2\n");
        return 2;
    }
    printf("# bench_transient: exact coupled transient (FOH), S = L = N/2, "
           "ni = 6, dt = 1 ms, %zu steps; gmss (GM_TR_AUTO) and the peer "
           "interleaved, %d runs each, medians\n",
           steps, reps);
    for (size_t z = 0; z < nsz; z++) {
        size_t N = sizes[z], nt = steps;
        if (N < 20 || N > GM_TR_MAX_N) {
            fprintf(stderr, "bench_transient: size %zu out of range\n", N);
            return 2;
        }
        sysdata d;
        if (sys_make(&d, N, nt)) {
            fprintf(stderr, "bench_transient: out of memory for N = %zu\n",
                    N);
            sys_free(&d);
            return 1;
        }
        size_t L = d.L, S = d.S;
        double *pQ = malloc(L * sizeof *pQ), *pq = malloc(S * sizeof *pq),
               *pQdd = malloc(L * sizeof *pQdd), pRi[6];
        double *dQ = malloc(L * sizeof *dQ), *dq = malloc(S * sizeof *dq),
               *dQdd = malloc(L * sizeof *dQdd), dRi[6];
        double rss0 = maxrss_mb(), load0 = loadavg1();
        gm_tr_info info;
        /* setup alone: 2 samples */
        double t_setup;
        if (run_once(&d, 2, GM_TR_AUTO, pQ, pq, pQdd, pRi, &t_setup, NULL,
                     &info))
            return 1;
        char path[4096];
        snprintf(path, sizeof path, "%s/transient_%zu.bin", dir, N);
        double t64[99], c64[99];
        double tg[99], tp[99], cg[99], cp[99], tk[99], ck[99], sp[99],
               prss = NAN;
        size_t pks = peer_steps >= 2 && peer_steps < nt ? peer_steps : nt;
        double *kQ = malloc(L * sizeof *kQ), *kq = malloc(S * sizeof *kq),
               *kQdd = malloc(L * sizeof *kQdd), kRi[6];
        int npeer = 0;
        for (int r = 0; r < reps; r++) {
            if (run_once(&d, nt, GM_TR_AUTO, pQ, pq, pQdd, pRi, &tg[r],
                         &cg[r], &info))
                return 1;
            printf("gmss  N=%zu steps=%zu run %d: %.3f s wall, %.3f s CPU "
                   "(%s path, %zu rigid coordinates, eigenvector rcond "
                   "%.3g; screened outputs: %zu values recomputed in "
                   "double, %zu rows x blocks by dgemm, %zu skipped)\n",
                   N, nt, r + 1, tg[r], cg[r],
                   info.method == GM_TR_MODAL ? "modal" : "dense",
                   info.nrigid, info.rcond, info.n_recomputed,
                   info.n_fallback, info.n_skipped);
            fflush(stdout);
            if (cmp64) { /* the modal path with double outputs, same run */
                gm_tr_info i64;
                if (run_once(&d, nt, GM_TR_MODAL64, dQ, dq, dQdd, dRi,
                             &t64[r], &c64[r], &i64))
                    return 1;
                double d64 = fmax(fmax(rel_peak_diff(pQ, dQ, L),
                                       rel_peak_diff(pq, dq, S)),
                                  fmax(rel_peak_diff(pQdd, dQdd, L),
                                       rel_peak_diff(pRi, dRi, 6)));
                printf("gmss  N=%zu steps=%zu run %d, GM_TR_MODAL64 (every "
                       "output in double): %.3f s wall, %.3f s CPU; max "
                       "rel. peak diff vs screened (Q %.2e, q %.2e, Q'' "
                       "%.2e, R_i'' %.2e) %.2e\n",
                       N, nt, r + 1, t64[r], c64[r], rel_peak_diff(pQ, dQ, L),
                       rel_peak_diff(pq, dq, S), rel_peak_diff(pQdd, dQdd, L),
                       rel_peak_diff(pRi, dRi, 6), d64);
                fflush(stdout);
            }
            if (peer) {
                if (pks < nt) { /* gmss on the peer's shorter run too */
                    if (run_once(&d, pks, GM_TR_AUTO, kQ, kq, kQdd, kRi,
                                 &tk[r], &ck[r], &info))
                        return 1;
                    printf("gmss  N=%zu steps=%zu (the peer's run) run %d: "
                           "%.3f s wall, %.3f s CPU\n",
                           N, pks, r + 1, tk[r], ck[r]);
                }
                if (r == 0 &&
                    (pks < nt ? write_bin(path, &d, pks, kQ, kq, kQdd, kRi)
                              : write_bin(path, &d, nt, pQ, pq, pQdd, pRi))) {
                    fprintf(stderr, "bench_transient: cannot write %s\n",
                            path);
                    return 1;
                }
                double rs;
                if (run_peer(peer, path, "schur", 0, &tp[npeer], &cp[npeer],
                             &rs, &sp[npeer])) {
                    fprintf(stderr, "bench_transient: peer failed\n");
                    return 1;
                }
                prss = isfinite(prss) ? fmax(prss, rs) : rs;
                printf("peer  N=%zu run %d: %.3f s wall, %.3f s CPU "
                       "(process, reading the file included)\n",
                       N, r + 1, tp[npeer], cp[npeer]);
                npeer++;
            }
        }
        double rss1 = maxrss_mb(), load1 = loadavg1();
        if (dump && dump_peaks(dump, N, nt, &d, pQ, pq, pQdd, pRi)) {
            fprintf(stderr, "bench_transient: cannot write %s\n", dump);
            return 1;
        }
        double med = median(tg, reps), cmed = median(cg, reps);
        printf("load  N=%zu: 1-minute load average %.2f before the runs, "
               "%.2f after (2 cores)\n",
               N, load0, load1);
        printf("gmss  N=%zu (S=%zu L=%zu) steps=%zu: median %.3f s wall, "
               "%.3f s CPU (setup %.3f s, %.1f us/step); RSS high-water "
               "%.0f MB before the runs (forcing %.0f MB), %.0f MB after\n",
               N, S, L, nt, med, cmed, t_setup,
               1e6 * fmax(med - t_setup, 0.0) / (double)nt, rss0,
               (double)(L * nt) * 8.0 / 1048576.0, rss1);
        if (cmp64)
            printf("gmss  N=%zu steps=%zu GM_TR_MODAL64 (double outputs): "
                   "median %.3f s wall, %.3f s CPU; screened / double CPU "
                   "%.3f\n",
                   N, nt, median(t64, reps), median(c64, reps),
                   cmed / median(c64, reps));
        if (npeer) {
            double ps = median(sp, npeer), pt = median(tp, npeer),
                   pc = median(cp, npeer);
            if (pks < nt) {
                double gk = median(tk, npeer), gc = median(ck, npeer);
                double est = ps + (pt - ps) / (double)pks * (double)nt;
                printf("peer  N=%zu steps=%zu (NOT %zu) schur: median %.3f s "
                       "wall (setup %.3f s), %.3f s CPU of %d, peak RSS %.0f "
                       "MB; gmss on the same %zu steps %.3f s wall, %.3f s "
                       "CPU: ratio peer/gmss %.2f wall, %.2f CPU; peer "
                       "scaled to %zu steps (setup + per-step x steps): "
                       "%.1f s wall, ratio to gmss's %zu-step median %.2f\n",
                       N, pks, nt, pt, ps, pc, npeer, prss, pks, gk, gc,
                       pt / gk, pc / gc, nt, est, nt, est / med);
            } else {
                printf("peer  N=%zu steps=%zu schur: median %.3f s wall, "
                       "%.3f s CPU of %d, peak RSS %.0f MB; ratio peer/gmss "
                       "%.2f wall, %.2f CPU\n",
                       N, nt, pt, pc, npeer, prss, pt / med, pc / cmed);
            }
            if (N <= lsim_max) {
                double tl, cl, rl;
                double gw = pks < nt ? median(tk, npeer) : med,
                       gcpu = pks < nt ? median(ck, npeer) : cmed;
                if (run_peer(peer, path, "lsim", 0, &tl, &cl, &rl, NULL) == 0)
                    printf("peer  N=%zu steps=%zu scipy.signal.lsim (1 run): "
                           "%.3f s wall, %.3f s CPU, peak RSS %.0f MB; ratio "
                           "lsim/gmss (same steps) %.2f wall, %.2f CPU\n",
                           N, pks, tl, cl, rl, tl / gw, cl / gcpu);
            }
        }
        fflush(stdout);
        /* the dense Van Loan path on the first dense_steps samples, and the
         * modal path on the same samples (peaks compared) */
        if (dense_steps >= 2) {
            size_t ns = dense_steps < nt ? dense_steps : nt;
            double td, tm;
            gm_tr_info id;
            if (run_once(&d, ns, GM_TR_DENSE, dQ, dq, dQdd, dRi, &td, NULL,
                         &id) ||
                run_once(&d, ns, GM_TR_MODAL, pQ, pq, pQdd, pRi, &tm, NULL,
                         &info))
                return 1;
            double dd = fmax(fmax(rel_peak_diff(pQ, dQ, L),
                                  rel_peak_diff(pq, dq, S)),
                             fmax(rel_peak_diff(pQdd, dQdd, L),
                                  rel_peak_diff(pRi, dRi, 6)));
            printf("gmss  N=%zu dense Van Loan path, %zu steps: %.3f s "
                   "(modal path on the same steps %.3f s); max rel. peak "
                   "diff modal vs dense (Q, q, Q'', R_i'') %.2e; RSS "
                   "high-water after %.0f MB\n",
                   N, ns, td, tm, dd, maxrss_mb());
            fflush(stdout);
        }
        if (peer)
            remove(path);
        free(kQ);
        free(kq);
        free(kQdd);
        free(pQ);
        free(pq);
        free(pQdd);
        free(dQ);
        free(dq);
        free(dQdd);
        sys_free(&d);
    }
    return 0;
}
