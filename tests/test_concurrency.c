/* test_concurrency.c — separate sessions read different files at the same
 * time through the public ABI and get exactly what serial reads give.
 *
 * The files are the fixtures of every format (OP2 in both byte orders and
 * word sizes, punch, HDF5 in two variants, OP4 text and binary, CSV), one
 * damaged file per format (to exercise the error paths and the thread-local
 * last-error message), and, when ../shared is present, the peer-data files
 * of up to 8 MB.  Each is first read serially and everything the ABI can
 * report about it is folded into a 64-bit FNV-1a digest (format, inventory,
 * notices, modes, points, every shape, element results, grids, matrices,
 * series; or the status and gmss_last_error() text).  Then NTHREAD threads,
 * each with its own session, read all files ROUNDS times in a rotated
 * order, so different files are in flight at once; every digest must equal
 * the serial one.  The plugin is dlopen()ed from GMSS_PLUGIN, as a host
 * would; under ThreadSanitizer build it with -Db_sanitize=thread.
 */
#include <dirent.h>
#include <dlfcn.h>
#include <errno.h>
#include <pthread.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

#include "check.h"
#include "fixture_h5msc.h"
#include "fixture_op2.h"
#include "fixture_op4.h"
#include "fixture_punch.h"
#include "gmss.h"

#define NTHREAD 6
#if defined(__SANITIZE_THREAD__)
#define ROUNDS 2 /* each thread still reads every file in two orders */
#else
#define ROUNDS 3
#endif
#define MAXFILES 48
#define PEER_MAX_BYTES (8L << 20)

static const gmss_api *api;
static char tmpdir[256];
static char files[MAXFILES][1024];
static int nfile;
static uint64_t serial_digest[MAXFILES];
static char serial_error[MAXFILES][256];

/* ---- digest of everything the ABI reports ------------------------------- */

typedef struct dg {
    uint64_t h;
} dg;

static void dg_bytes(dg *d, const void *p, size_t n)
{
    const unsigned char *c = p;
    for (size_t i = 0; i < n; i++) {
        d->h ^= c[i];
        d->h *= 1099511628211ull;
    }
}
static void dg_str(dg *d, const char *s)
{
    dg_bytes(d, s ? s : "(null)", strlen(s ? s : "(null)") + 1);
}
static void dg_i(dg *d, int64_t v) { dg_bytes(d, &v, sizeof v); }

static void dg_file(dg *d, const gmss_file *f)
{
    const char *fmt = NULL, *var = NULL;
    int be = 0, wb = 0;
    api->file_format(f, &fmt, &var, &be, &wb);
    dg_str(d, fmt);
    dg_str(d, var);
    dg_i(d, be);
    dg_i(d, wb);
    size_t n = 0;
    api->file_table_count(f, &n);
    for (size_t i = 0; i < n; i++) {
        const char *name = NULL, *what = NULL;
        int64_t off = 0, size = 0;
        api->file_table(f, i, &name, &off, &size, &what);
        dg_str(d, name);
        dg_str(d, what);
        dg_i(d, off);
        dg_i(d, size);
    }
    api->file_notice_count(f, &n);
    for (size_t i = 0; i < n; i++) {
        const char *t = NULL;
        api->file_notice(f, i, &t);
        dg_str(d, t);
    }
    size_t nsub = 0;
    api->file_subcase_count(f, &nsub);
    for (size_t s = 0; s < nsub; s++) {
        int32_t sc = 0;
        api->file_subcase_id(f, s, &sc);
        dg_i(d, sc);
        const char *title = NULL;
        api->modes_title(f, sc, &title);
        dg_str(d, title);
        size_t nm = 0, np = 0;
        api->modes_count(f, sc, &nm);
        api->points_count(f, sc, &np);
        int32_t *mid = calloc(nm + 1, sizeof *mid);
        double *ev = calloc(5 * (nm + 1), sizeof *ev);
        int32_t *pid = calloc(3 * (np + 1), sizeof *pid);
        if (!mid || !ev || !pid) {
            free(mid);
            free(ev);
            free(pid);
            dg_str(d, "out of memory");
            continue;
        }
        api->modes_get(f, sc, nm, mid, ev, ev + nm, ev + 2 * nm, ev + 3 * nm);
        api->points_get(f, sc, np, pid, pid + np, pid + 2 * np);
        dg_bytes(d, mid, nm * sizeof *mid);
        dg_bytes(d, ev, 4 * nm * sizeof *ev);
        dg_bytes(d, pid, 3 * np * sizeof *pid);
        for (size_t k = 0; k < nm; k++)
            for (size_t p = 0; p < np; p++) {
                double v[6] = { 0 };
                int st = api->shape_get(f, sc, mid[k], pid[p], v);
                dg_i(d, st);
                dg_bytes(d, v, sizeof v);
            }
        size_t ne = 0;
        api->elemres_count(f, sc, &ne);
        for (size_t r = 0; r < ne; r++) {
            const char *tb = NULL, *et = NULL;
            int32_t kind = 0, nc = 0;
            int64_t ni = 0;
            api->elemres_info(f, sc, r, &tb, &et, &kind, &nc, &ni);
            dg_str(d, tb);
            dg_str(d, et);
            dg_i(d, kind);
            for (int32_t c = 0; c < nc; c++) {
                const char *cn = NULL;
                api->elemres_component(f, sc, r, c, &cn);
                dg_str(d, cn);
            }
            for (size_t k = 0; k < nm; k++) {
                const int32_t *eid = NULL, *sub = NULL;
                const double *val = NULL;
                if (api->elemres_values(f, sc, r, k, &eid, &sub, &val) == 0
                    && eid && sub && val) {
                    dg_bytes(d, eid, (size_t)ni * sizeof *eid);
                    dg_bytes(d, sub, (size_t)ni * sizeof *sub);
                    dg_bytes(d, val, (size_t)ni * (size_t)nc * sizeof *val);
                }
            }
        }
        free(mid);
        free(ev);
        free(pid);
    }
    api->grid_count(f, &n);
    for (size_t i = 0; i < n; i++) {
        int32_t id = 0, cp = 0, cd = 0;
        double x[3] = { 0 };
        api->grid_get(f, i, &id, &cp, &cd, x);
        dg_i(d, id);
        dg_i(d, cp);
        dg_i(d, cd);
        dg_bytes(d, x, sizeof x);
    }
    double mo[36] = { 0 };
    int32_t ref = 0;
    dg_i(d, api->gpwg_get(f, mo, &ref));
    dg_bytes(d, mo, sizeof mo);
    api->matrix_count(f, &n);
    for (size_t i = 0; i < n; i++) {
        const char *name = NULL;
        int32_t nr = 0, nc = 0, form = 0;
        int64_t nnz = 0;
        api->matrix_info(f, i, &name, &nr, &nc, &nnz, &form);
        dg_str(d, name);
        dg_i(d, nr);
        dg_i(d, nc);
        dg_i(d, nnz);
        dg_i(d, form);
        const int64_t *cp = NULL;
        const int32_t *ri = NULL;
        const double *v = NULL;
        if (api->matrix_csc(f, i, &cp, &ri, &v) == 0 && cp && ri && v) {
            dg_bytes(d, cp, ((size_t)nc + 1) * sizeof *cp);
            dg_bytes(d, ri, (size_t)nnz * sizeof *ri);
            dg_bytes(d, v, (size_t)nnz * sizeof *v);
        }
    }
    api->series_count(f, &n);
    for (size_t i = 0; i < n; i++) {
        const char *name = NULL;
        int32_t nr = 0, nc = 0;
        const double *data = NULL;
        api->series_get(f, i, &name, &nr, &nc, &data);
        dg_str(d, name);
        for (int32_t c = 0; c < nc; c++) {
            const char *cn = NULL;
            api->series_column(f, i, c, &cn);
            dg_str(d, cn);
        }
        if (data)
            dg_bytes(d, data, (size_t)nr * (size_t)nc * sizeof *data);
    }
}

/* Read one file with a session; digest of its content or of its error. */
static uint64_t read_digest(gmss_session *s, const char *path, char *err,
                            size_t errlen)
{
    dg d = { 14695981039346656037ull };
    gmss_file *f = NULL;
    int st = api->file_read(s, path, &f);
    dg_i(&d, st);
    if (err)
        snprintf(err, errlen, "%s", st ? api->last_error() : "");
    if (st) {
        dg_str(&d, api->last_error());
    } else {
        dg_file(&d, f);
    }
    api->file_destroy(f);
    return d.h;
}

/* ---- the threads --------------------------------------------------------- */

typedef struct worker {
    int index;
    int mismatches;
    int errors_wrong;
    char first_bad[1100];
} worker;

static void *work(void *arg)
{
    worker *w = arg;
    gmss_session *s = NULL;
    if (api->session_create(&s) != 0) {
        w->mismatches = -1;
        return NULL;
    }
    api->session_set_param(s, GMSS_PARAM_THREADS, 1);
    for (int r = 0; r < ROUNDS; r++)
        for (int k = 0; k < nfile; k++) {
            int i = (k + w->index * 3 + r) % nfile;
            char err[256];
            uint64_t h = read_digest(s, files[i], err, sizeof err);
            if (h != serial_digest[i]) {
                if (!w->mismatches) /* both messages, to diagnose it */
                    snprintf(w->first_bad, sizeof w->first_bad,
                             "%s (this thread: \"%s\"; serial: \"%s\")",
                             files[i], err, serial_error[i]);
                w->mismatches++;
            }
            if (strcmp(err, serial_error[i]) != 0)
                w->errors_wrong++;
        }
    api->session_destroy(s);
    return NULL;
}

/* ---- files --------------------------------------------------------------- */

static const char *add_file(const char *name)
{
    if (nfile >= MAXFILES)
        return NULL;
    snprintf(files[nfile], sizeof files[nfile], "%s/%s", tmpdir, name);
    return files[nfile++];
}

static int write_text(const char *path, const char *s)
{
    FILE *f = fopen(path, "wb");
    if (!f)
        return -1;
    fputs(s, f);
    return fclose(f);
}

static void make_fixtures(void)
{
    enum { NM = 3, NP = 40, NB = 4 };
    static int32_t mid[NM] = { 1, 2, 3 }, pid[NP], beid[NB] = { 11, 12, 13, 14 };
    static double eig[NM] = { 39.5, 1580.0, 35531.0 }, gm[NM] = { 1, 2, 3 };
    static double bf[NM * NB * 8], mat[4 * 3] = { 1, 0, 2, 0, 0, 3, 4, 0, 0, 0, 5, 6 };
    for (int i = 0; i < NP; i++)
        pid[i] = 1000 - 7 * i;
    for (int i = 0; i < NM * NB * 8; i++)
        bf[i] = 0.25 * i - 3;
    fixture_modes m;
    memset(&m, 0, sizeof m);
    m.subcase = 3;
    m.title = "CONCURRENT";
    m.nmode = NM;
    m.mode_id = mid;
    m.eigenvalue = eig;
    m.genmass = gm;
    m.with_lama = 1;
    m.with_vectors = 1;
    m.npoint = NP;
    m.point_id = pid;
    m.nbar = NB;
    m.bar_eid = beid;
    m.bar_force = bf;
    m.mat_name = "KAAX";
    m.mat_nrow = 4;
    m.mat_ncol = 3;
    m.mat_type = 2;
    m.mat_dense = mat;
    m.unknown_table = "XYZTAB";
    gm_err e;
    const char *p;
    int ok = 1;
    for (int big = 0; big <= 1; big++)
        for (int wb = 4; wb <= 8; wb += 4) {
            char name[32];
            snprintf(name, sizeof name, "f_%d_%d.op2", big, wb);
            gm_err_clear(&e);
            if ((p = add_file(name)))
                ok &= fixture_op2_write(p, big, wb, &m, &e) == 0;
        }
    static const int kmid[2] = { 1, 2 }, kpid[3] = { 3, 1, 2 };
    static const double keig[2] = { 4.0, 100.0 };
    static double ksh[2 * 3 * 6];
    static const int keid[2] = { 5, 6 };
    static double kf[2 * 2 * 8];
    for (int i = 0; i < 36; i++)
        ksh[i] = 0.125 * i;
    for (int i = 0; i < 32; i++)
        kf[i] = 2.0 * i;
    fx_punch_set s = { 1, "CONCURRENT", 2, kmid, keig, 3, kpid, "GGG", ksh, 34,
                       "BAR", 2, keid, 8, kf };
    static const int gj[2] = { 1, 2 }, cj[2] = { 1, 1 }, gi[2] = { 1, 1 },
                     ci[2] = { 1, 1 };
    static const double da[2] = { 2.5, -1.0 };
    fx_dmig dm = { "KDM", 6, 2, FX_DMIG_SMALL, 2, gj, cj, gi, ci, da };
    if ((p = add_file("f.pch")))
        ok &= fx_punch_write(p, &s, 1, &dm, 1) == 0;
    char why[256];
    if ((p = add_file("f_plain.h5")))
        ok &= fx_h5msc_write(p, FX_H5_PLAIN, why, sizeof why) == 0;
    if ((p = add_file("f_f32.h5")))
        ok &= fx_h5msc_write(p, FX_H5_FLOAT32 | FX_H5_REORDER, why, sizeof why) == 0;
    fx_op4_matrix om = { "AMAT", 4, 3, 2, mat };
    fx_op4_opts t = { 0, 0, 0, 2, FX_OP4_DENSE }, b = { 1, 1, 1, 1, FX_OP4_BIGMAT };
    if ((p = add_file("f_text.op4")))
        ok &= fx_op4_write(p, &om, 1, &t) == 0;
    if ((p = add_file("f_bin.op4")))
        ok &= fx_op4_write(p, &om, 1, &b) == 0;
    if ((p = add_file("f.csv")))
        ok &= write_text(p, "time,ax,ay\n0,1,2\n0.01,3,4\n0.02,5,6\n0.03,7,8\n") == 0;
    /* damaged files: each error path and its message, from every thread */
    if ((p = add_file("bad_nan.h5")))
        ok &= fx_h5msc_write(p, FX_H5_NAN, why, sizeof why) == 0;
    if ((p = add_file("bad.csv")))
        ok &= write_text(p, "time,a\n0,1\n0.01,nan\n") == 0;
    if ((p = add_file("bad.pch")))
        ok &= write_text(p, "$TITLE   = X\n$EIGENVECTOR\n$REAL OUTPUT\n"
                            "$SUBCASE ID =           1\n"
                            "$EIGENVALUE =  1.0E+00  MODE =     1\n"
                            "        1      G      1.0 garbage\n") == 0;
    if ((p = add_file("missing.op2")))
        (void)p;
    CHECK(ok, "fixture files written (%d files)", nfile);
}

/* peer-data files of up to PEER_MAX_BYTES, found by extension */
static void add_peer(void)
{
    const char *sh = check_shared_dir();
    if (!sh) {
        printf("# no shared/: peer-data files not included\n");
        return;
    }
    char dir[1024];
    snprintf(dir, sizeof dir, "%s/peer-data", sh);
    DIR *d = opendir(dir);
    if (!d)
        return;
    struct dirent *e;
    while ((e = readdir(d)) && nfile < MAXFILES) {
        if (e->d_name[0] == '.')
            continue;
        char sub[1100];
        snprintf(sub, sizeof sub, "%s/%s", dir, e->d_name);
        DIR *s = opendir(sub);
        if (!s)
            continue;
        struct dirent *g;
        while ((g = readdir(s)) && nfile < MAXFILES) {
            const char *x = strrchr(g->d_name, '.');
            if (!x || (strcmp(x, ".op2") && strcmp(x, ".pch") && strcmp(x, ".h5")))
                continue;
            char path[1024];
            snprintf(path, sizeof path, "%s/%s", sub, g->d_name);
            struct stat st;
            if (stat(path, &st) != 0 || st.st_size > PEER_MAX_BYTES)
                continue;
            snprintf(files[nfile++], sizeof files[0], "%s", path);
        }
        closedir(s);
    }
    closedir(d);
}

/* ---- full sessions: the whole chain on different jobs at once ----------
 * Each thread owns a session (THREADS = 1) and runs gmss_run_job on a job
 * of its own (the sample with different bound options and output names, all
 * reading the same delivered files); the JSON summary of every concurrent
 * run must equal the serial run of the same job byte for byte. */
#define NJOB 3
static char job_path[NJOB][1200];
static char *job_serial[NJOB];
static gmss_status job_serial_rc[NJOB];

typedef struct job_worker {
    int index;
    int mismatches;
    char first_bad[200];
} job_worker;

static char *run_summary(const char *job, gmss_status *rc)
{
    gmss_session *s = NULL;
    *rc = api->session_create(&s);
    if (*rc)
        return NULL;
    api->session_set_param(s, GMSS_PARAM_THREADS, 1);
    const char *js = NULL;
    *rc = api->run_job(s, job, &js);
    char *copy = js ? strdup(js) : NULL;
    api->session_destroy(s);
    return copy;
}

/* whole runs per session thread: 2, 1 under ThreadSanitizer (each run
 * is ~10x slower there; the three threads still overlap every stage of
 * the three different jobs, which is what TSan watches; CI time) */
#if defined(__SANITIZE_THREAD__)
#define JOB_ROUNDS 1
#else
#define JOB_ROUNDS 2
#endif
static void *job_work(void *arg)
{
    job_worker *w = arg;
    for (int r = 0; r < JOB_ROUNDS; r++) {
        int j = (w->index + r) % NJOB;
        gmss_status rc;
        char *got = run_summary(job_path[j], &rc);
        if (rc != job_serial_rc[j] || !got || !job_serial[j]
            || strcmp(got, job_serial[j]) != 0) {
            if (!w->mismatches++)
                snprintf(w->first_bad, sizeof w->first_bad, "job %d: %s", j,
                         rc ? api->last_error() : "summary differs");
        }
        free(got);
    }
    return NULL;
}

/* Job j: samples/sample.ini with its own basename, no HTML/punch, and
 * different pair forms / combination rules / tuning per job. */
static int write_job(const char *src, const char *dir, int j)
{
    static const char *variant[NJOB][3] = {
        { "form = paper", "combine_lv = rss", "tuning = none" },
        { "form = exact", "combine_lv = abs,qs+rss", "tuning = local" },
        { "form = paper,srs-coupled", "combine_lv = rss", "tuning = global" },
    };
    FILE *in = fopen(src, "r");
    snprintf(job_path[j], sizeof job_path[j], "%s/conc%d.ini", dir, j);
    FILE *out = fopen(job_path[j], "w");
    if (!in || !out) {
        if (in)
            fclose(in);
        if (out)
            fclose(out);
        return -1;
    }
    char line[1024];
    while (fgets(line, sizeof line, in)) {
        if (!strncmp(line, "basename", 8))
            fprintf(out, "basename = conc%d\n", j);
        else if (!strncmp(line, "html", 4) || !strncmp(line, "punch", 5))
            fprintf(out, "%.*s = no\n", (int)strcspn(line, " ="), line);
        else if (!strncmp(line, "form", 4))
            fprintf(out, "%s\n", variant[j][0]);
        else if (!strncmp(line, "combine_lv", 10))
            fprintf(out, "%s\n", variant[j][1]);
        else if (!strncmp(line, "tuning", 6))
            fprintf(out, "%s\n", variant[j][2]);
        else
            fputs(line, out);
    }
    fclose(in);
    return fclose(out);
}

/* Under valgrind (check_under_valgrind, check.h) the full-session part
 * would take minutes; ASan, TSan and the plain run cover it. */

static void full_sessions(void)
{
    const char *root = getenv("GMSS_SOURCE_ROOT");
    if (check_under_valgrind() || !root) {
        printf("# full sessions skipped (%s)\n",
               root ? "under valgrind" : "GMSS_SOURCE_ROOT not set");
        return;
    }
    char dir[512], src[1024];
    snprintf(dir, sizeof dir, "%s/sample", tmpdir);
    snprintf(src, sizeof src, "%s/samples/sample.ini", root);
    gmss_session *s = NULL;
    int ok = mkdir(dir, 0755) == 0 && api->session_create(&s) == 0;
    ok = ok && api->sample_write(s, dir) == 0;
    if (s)
        api->session_destroy(s);
    CHECK(ok, "sample problem written for the full sessions");
    if (!ok)
        return;
    int nj = 0;
    for (int j = 0; j < NJOB; j++)
        nj += write_job(src, dir, j) == 0;
    CHECK(nj == NJOB, "%d job variants written", nj);
    if (nj != NJOB)
        return;
    for (int j = 0; j < NJOB; j++) {
        job_serial[j] = run_summary(job_path[j], &job_serial_rc[j]);
        CHECK(job_serial_rc[j] == 0 && job_serial[j]
              && strstr(job_serial[j], "\"status\":\"ok\""),
              "serial run of job %d: %s", j,
              job_serial_rc[j] ? api->last_error() : "ok");
    }
    CHECK(job_serial[0] && job_serial[1] && job_serial[2]
          && strcmp(job_serial[0], job_serial[1]) != 0
          && strcmp(job_serial[1], job_serial[2]) != 0,
          "the three jobs give three different summaries");
    pthread_t th[NJOB];
    job_worker w[NJOB];
    int started = 0;
    for (int t = 0; t < NJOB; t++) {
        memset(&w[t], 0, sizeof w[t]);
        w[t].index = t;
        if (pthread_create(&th[t], NULL, job_work, &w[t]) == 0)
            started++;
        else
            w[t].mismatches = -2;
    }
    for (int t = 0; t < NJOB; t++)
        if (w[t].mismatches != -2)
            pthread_join(th[t], NULL);
    CHECK(started == NJOB, "%d session threads started", started);
    for (int t = 0; t < NJOB; t++)
        CHECK(w[t].mismatches == 0, "session thread %d: %d whole runs, "
              "summaries identical to the serial runs (%d differ%s%s)", t,
              JOB_ROUNDS, w[t].mismatches, w[t].mismatches ? ": " : "", w[t].first_bad);
    for (int j = 0; j < NJOB; j++)
        free(job_serial[j]);
    char cmd[700];
    snprintf(cmd, sizeof cmd, "rm -rf '%s'", dir);
    if (system(cmd) != 0)
        printf("# could not remove %s\n", dir);
}

int main(void)
{
    const char *plugin = getenv("GMSS_PLUGIN");
    if (!plugin)
        check_skip_all("GMSS_PLUGIN not set (run through meson test)");
    void *h = dlopen(plugin, RTLD_NOW | RTLD_LOCAL);
    if (!h) {
        printf("Bail out! dlopen %s: %s\n", plugin, dlerror());
        return 1;
    }
    gmss_plugin_entry_fn entry =
        (gmss_plugin_entry_fn)(uintptr_t)dlsym(h, "gmss_plugin_entry");
    api = entry ? entry() : NULL;
    if (!api || api->struct_size < sizeof(gmss_api)) {
        printf("Bail out! no usable gmss_plugin_entry in %s\n", plugin);
        return 1;
    }
    snprintf(tmpdir, sizeof tmpdir, "/tmp/gmss_test_conc_XXXXXX");
    if (!mkdtemp(tmpdir)) {
        printf("Bail out! mkdtemp: %s\n", strerror(errno));
        return 1;
    }
    /* memcheck follows fork(): the HDF5 reader's checking child, forked
     * while the other threads hold heap blocks, exits with their blocks
     * "definitely lost" and with valgrind's error exit code, which gmss
     * reads as its reader crashing.  Under valgrind the HDF5 files are read
     * in this process (GMSS_HDF5_ISOLATE=0), so memcheck checks the reader
     * itself; the checking child is tested in the plain, ASan and TSan
     * runs. */
    if (check_under_valgrind()) {
        setenv("GMSS_HDF5_ISOLATE", "0", 1);
        printf("# under valgrind: HDF5 read without the checking child\n");
    }
    /* Under AddressSanitizer the same for another reason: a child forked
     * while another thread holds ASan's own stack-depot spin lock spins on
     * it until the check's 120 s limit (seen in session 6: gdb in the child,
     * sched_yield in StaticSpinMutex::LockSlow on traceAllocator, one read in
     * about three runs).  That lock exists only in the sanitizer runtime;
     * the checking child under threads is tested in the plain and TSan
     * runs, and under ASan single-threaded by test_isolate. */
#if defined(__SANITIZE_ADDRESS__)
    setenv("GMSS_HDF5_ISOLATE", "0", 1);
    printf("# under ASan: HDF5 read without the checking child\n");
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
    setenv("GMSS_HDF5_ISOLATE", "0", 1);
    printf("# under ASan: HDF5 read without the checking child\n");
#endif
#endif
    make_fixtures();
    int nfixture = nfile;
    add_peer();
    printf("# %d files (%d fixtures, %d peer-data), %d threads x %d rounds\n",
           nfile, nfixture, nfile - nfixture, NTHREAD, ROUNDS);

    gmss_session *s = NULL;
    CHECK(api->session_create(&s) == 0, "serial session");
    int nok = 0, nerr = 0;
    for (int i = 0; i < nfile; i++) {
        serial_digest[i] = read_digest(s, files[i], serial_error[i],
                                       sizeof serial_error[i]);
        /* a second serial read gives the same digest (no hidden state) */
        uint64_t again = read_digest(s, files[i], NULL, 0);
        CHECK(again == serial_digest[i], "serial reads agree: %s%s%s",
              strrchr(files[i], '/') + 1, serial_error[i][0] ? " -> " : "",
              serial_error[i]);
        if (serial_error[i][0])
            nerr++;
        else
            nok++;
    }
    api->session_destroy(s);
    CHECK(nok >= 10 && nerr >= 4, "%d files read, %d refused (fixtures: 10 "
          "good + 4 damaged)", nok, nerr);

    pthread_t th[NTHREAD];
    worker w[NTHREAD];
    int started = 0;
    for (int t = 0; t < NTHREAD; t++) {
        memset(&w[t], 0, sizeof w[t]);
        w[t].index = t;
        if (pthread_create(&th[t], NULL, work, &w[t]) == 0)
            started++;
        else
            w[t].mismatches = -2;
    }
    for (int t = 0; t < NTHREAD; t++)
        if (w[t].mismatches != -2)
            pthread_join(th[t], NULL);
    CHECK(started == NTHREAD, "%d threads started", started);
    for (int t = 0; t < NTHREAD; t++) {
        CHECK(w[t].mismatches == 0, "thread %d: %d reads identical to serial, "
              "%d differ%s%s", t, ROUNDS * nfile - w[t].mismatches,
              w[t].mismatches, w[t].mismatches ? ", first: " : "",
              w[t].first_bad);
        CHECK(w[t].errors_wrong == 0, "thread %d: gmss_last_error() gives "
              "this thread's message for every refused file (%d wrong)", t,
              w[t].errors_wrong);
    }
    full_sessions();
    for (int i = 0; i < nfixture; i++)
        unlink(files[i]);
    rmdir(tmpdir);
    dlclose(h);
    return check_done();
}
