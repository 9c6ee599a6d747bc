/* bench_recover.c — time the Appendix C recovery (recover_modes: pencil
 * build, the standard form M~^-1 K~ with dgeev on all C + S_d roots (M~^-1
 * from the Schur complement of its -I dummy block since session 13; QZ,
 * dggev3, as fallback), classification, normalisation,
 * orthogonality check) for pencils of N = C + S_d = 300, 600, 1200.
 *
 * The pencils come from planar stick models made with core/stick: an LV
 * beam (EA 5e9, EI 2e9, rhoA 800, 0..30 m) carrying a dummy beam (EA 2e8,
 * EI 4e6, rhoA 150, 3 m, tip 400 / 50) with S_d = 3 (nodes - 1) dummy modes,
 * all composite modes kept.  Each pencil is also written, for the peer
 * (bench/recover_peer.py, scipy.linalg.eig), as raw little-endian float64:
 *   DIR/pencil_N.bin = Mt (N x N, column-major), Kt (N x N), then the
 *                      recovered LV lambda = Omega^2 (L values)
 *   DIR/pencil_N.txt = "N C Sd L"
 *
 * usage: bench_recover [DIR [REPS [SIZES]]]   (DIR default /tmp, REPS
 *        default 3, SIZES a comma list, default 300,600,1200)
 * prints one line per size: N C Sd L, the median and min wall time and the
 * median process CPU time (all threads) of recover_modes.  On a shared,
 * loaded machine the CPU time with OPENBLAS_NUM_THREADS=1 is the steadier
 * figure; run recover_peer.py the same way, interleaved (doc/recovery.md).
 */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "recover.h"
#include "stick.h"

static double now(void)
{
    struct timespec t;
    clock_gettime(CLOCK_MONOTONIC, &t);
    return t.tv_sec + 1e-9 * t.tv_nsec;
}

static double cpu_now(void)
{
    struct timespec t;
    clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
    return t.tv_sec + 1e-9 * t.tv_nsec;
}

static int cmp_d(const void *a, const void *b)
{
    double x = *(const double *)a, y = *(const double *)b;
    return (x > y) - (x < y);
}

static int beam(gm_stick *s, int nn, double x0, double x1, double EA,
                double EI, double rhoA)
{
    double *x = malloc(sizeof(double) * nn);
    gm_beam_section *sec = malloc(sizeof *sec * nn);
    for (int i = 0; i < nn; i++) {
        x[i] = x0 + (x1 - x0) * i / (nn - 1);
        sec[i] = (gm_beam_section){.EA = EA, .EIz = EI, .rhoA = rhoA};
    }
    gm_err e = {0};
    int rc = stick_beam_build(2, nn, x, sec, s, &e);
    if (rc)
        fprintf(stderr, "%s\n", e.msg);
    free(x);
    free(sec);
    return rc;
}

static int run(int N, const char *dir, int reps)
{
    int Sd = 3 * (int)(N / 18.0 + 0.5);
    int C = N - Sd;
    int nD = Sd / 3 + 1;            /* dummy nodes incl. the interface */
    int nLV = C / 3 - (nD - 1);     /* composite nodes = C / 3 */
    gm_stick lv, d, comp;
    gm_cantilever cant;
    gm_err e = {0};
    if (beam(&lv, nLV, 0, 30, 5e9, 2e9, 800) ||
        beam(&d, nD, 30, 33, 2e8, 4e6, 150))
        return 1;
    stick_add_point_mass(&d, nD - 1, 400, 0, 0, 50, &e);
    stick_clear_node_mass(&d, 0, &e);
    const int idof[3] = {0, 1, 2};
    if (stick_cantilever(&d, 3, idof, Sd, &cant, &e) ||
        stick_attach(&lv, nLV - 1, &d, 0, &comp, NULL, &e)) {
        fprintf(stderr, "%s\n", e.msg);
        return 1;
    }
    int n = comp.ndof; /* = C */
    double *lam = malloc(sizeof(double) * n), *phi = malloc(sizeof(double) * n * n);
    double *om = malloc(sizeof(double) * n), *pic = malloc(sizeof(double) * 3 * n);
    double *omd = malloc(sizeof(double) * Sd);
    if (stick_eigen(n, comp.K, comp.M, lam, phi, &e)) {
        fprintf(stderr, "%s\n", e.msg);
        return 1;
    }
    int top = 3 * (nLV - 1);
    for (int c = 0; c < n; c++) {
        double w = lam[c] > 0 ? sqrt(lam[c]) : 0;
        om[c] = w < GM_RECOVER_RIGID_OMEGA ? 0 : w;
        for (int a = 0; a < 3; a++)
            pic[a + 3 * c] = phi[top + a + (size_t)n * c];
    }
    for (int k = 0; k < Sd; k++)
        omd[k] = sqrt(cant.lambda[k]);
    gm_recover_input in = {.ni = 3, .C = C, .Sd = Sd, .phi_ic = pic,
                           .omega_c = om, .omega_d = omd, .m_di = cant.m_di,
                           .M_iid = cant.M_ii, .M0 = NULL};
    double *t = malloc(sizeof(double) * reps);
    double *tc = malloc(sizeof(double) * reps);
    gm_recovery r;
    int rc = 0, hard = 0;
    for (int k = 0; k < reps; k++) {
        double t0 = now(), c0 = cpu_now();
        rc = recover_modes(&in, &r, &e);
        t[k] = now() - t0;
        tc[k] = cpu_now() - c0;
        if (rc && (rc != GMSS_E_NUMERIC || !r.root)) {
            fprintf(stderr, "N %d: %s\n", N, e.msg);
            recover_free(&r);
            hard = 1;
            break;
        }
        if (k + 1 < reps)
            recover_free(&r);
    }
    /* A refusal after the eigen-solution (step 5: a root below f_trust
     * not recovered with confidence) is timed like a success: the work is
     * the same; the pencil comes from recover_pencil_build and the LV roots
     * from the root table the refusal keeps. */
    int refused = rc != 0 && !hard;
    double *Mt = r.Mt, *Kt = r.Kt;
    size_t NN = (size_t)N * N;
    if (refused) {
        fprintf(stderr, "N %d (timed, refused): %.300s\n", N, e.msg);
        Mt = malloc(sizeof(double) * NN);
        Kt = malloc(sizeof(double) * NN);
        rc = !Mt || !Kt || recover_pencil_build(&in, Mt, Kt, &e);
        r.L = 0;
        for (int k = 0; k < r.nroot; k++)
            r.L += r.root[k].cls == GM_ROOT_LV;
    }
    if (!rc) {
        char path[4096];
        snprintf(path, sizeof path, "%s/pencil_%d.bin", dir, N);
        FILE *f = fopen(path, "wb");
        double *l2 = malloc(sizeof(double) * (r.L + 1));
        if (refused)
            for (int k = 0, l = 0; k < r.nroot; k++) {
                if (r.root[k].cls == GM_ROOT_LV)
                    l2[l++] = fmax(r.root[k].lambda_re, 0);
            }
        else
            for (int l = 0; l < r.L; l++)
                l2[l] = r.Omega[l] * r.Omega[l];
        if (!f || fwrite(Mt, sizeof(double), NN, f) != NN ||
            fwrite(Kt, sizeof(double), NN, f) != NN ||
            fwrite(l2, sizeof(double), (size_t)r.L, f) != (size_t)r.L) {
            fprintf(stderr, "cannot write %s\n", path);
            rc = 1;
        }
        if (f)
            fclose(f);
        free(l2);
        snprintf(path, sizeof path, "%s/pencil_%d.txt", dir, N);
        f = fopen(path, "w");
        if (f) {
            fprintf(f, "%d %d %d %d\n", N, C, Sd, r.L);
            fclose(f);
        }
        qsort(t, (size_t)reps, sizeof *t, cmp_d);
        qsort(tc, (size_t)reps, sizeof *tc, cmp_d);
        printf("N %5d  C %5d  S_d %4d  L %5d  recover_modes median %.3f s "
               "(min %.3f, %d runs)  cpu %.3f s  ortho M %.1e K %.1e%s\n", N,
               C, Sd, r.L, t[reps / 2], t[0], reps, tc[reps / 2],
               r.ortho_mass, r.ortho_stiff,
               refused ? "  (refused after the solve: see stderr)" : "");
        fflush(stdout);
    }
    if (refused) {
        free(Mt);
        free(Kt);
    }
    if (!hard)
        recover_free(&r);
    free(t);
    free(tc);
    free(lam);
    free(phi);
    free(om);
    free(pic);
    free(omd);
    cantilever_free(&cant);
    stick_free(&lv);
    stick_free(&d);
    stick_free(&comp);
    return rc;
}

int main(int argc, char **argv)
{
    const char *dir = argc > 1 ? argv[1] : "/tmp";
    int reps = argc > 2 ? atoi(argv[2]) : 3;
    if (reps < 1)
        reps = 1;
    int sizes[16] = {300, 600, 1200}, ns = 3;
    if (argc > 3) {
        ns = 0;
        for (char *p = argv[3], *q; *p && ns < 16; p = *q ? q + 1 : q) {
            long v = strtol(p, &q, 10);
            if (q == p || v < 18 || v > GM_RECOVER_MAX_N ||
                (*q && *q != ',')) {
                fprintf(stderr, "bench_recover: bad size list '%s' (comma "
                        "list of N, 18..%d)\n", argv[3], GM_RECOVER_MAX_N);
                return 2;
            }
            sizes[ns++] = (int)v;
        }
    }
    int bad = 0;
    for (int k = 0; k < ns; k++)
        bad |= run(sizes[k], dir, reps);
    return bad;
}
