/* test_abi_host.c — a host program that dlopen()s the built plugin and
 * drives it only through the entry table, the way an in-house FEM tool
 * would.  It never links against gmss: only gmss.h's types are used. */
#include <dlfcn.h>
#include <pthread.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

#include "check.h"
#include "fixture_op2.h"
#include "fixture_punch.h"
#include "gmss.h"

static const gmss_api *api;

typedef struct log_capture {
    int count;
    char last[512];
} log_capture;

static void host_log(void *user, int level, const char *msg)
{
    log_capture *c = user;
    (void)level;
    c->count++;
    snprintf(c->last, sizeof c->last, "%s", msg);
}

static int progress_calls;
static int host_progress(void *user, const char *stage, double fraction)
{
    (void)user;
    (void)stage;
    (void)fraction;
    progress_calls++;
    return 0;
}

static int host_cancel(void *user, const char *stage, double fraction)
{
    (void)user;
    (void)stage;
    (void)fraction;
    return 1;
}

/* thread-local error: another thread must not see this thread's error */
static void *other_thread(void *arg)
{
    const char **seen = arg;
    *seen = api->last_error();
    return NULL;
}

static void write_file(const char *path, const char *text)
{
    FILE *f = fopen(path, "w");
    if (!f) {
        perror(path);
        exit(1);
    }
    fputs(text, f);
    fclose(f);
}

/* The bulk getters (issue 18) against the values the test wrote itself:
 * a punch file of 3 modes x 3 points (one scalar) with BAR forces, and an
 * OP2 static subcase (a result set of displacements). */
static void bulk_getters(gmss_session *s, const char *dir)
{
    enum { NM = 3, NP = 3, NE = 2, NC = 8 };
    const int mode_id[NM] = { 3, 1, 2 }; /* written out of order */
    const double eig[NM] = { 400.0, 0.0, 100.0 };
    const int pid[NP] = { 30, 10, 20 };  /* 20 is a scalar point */
    const char ptype[NP] = { 'G', 'G', 'S' };
    const int eid[NE] = { 7, 3 };
    double shape[NM * NP * 6], force[NM * NE * NC];
    for (int k = 0; k < NM; k++)
        for (int p = 0; p < NP; p++)
            for (int c = 0; c < 6; c++)
                shape[(k * NP + p) * 6 + c] =
                    ptype[p] == 'S' && c > 0 ? 0
                                             : 0.5 * (k + 1) + p + 0.125 * c;
    for (int k = 0; k < NM; k++)
        for (int el = 0; el < NE; el++)
            for (int c = 0; c < NC; c++)
                force[(k * NE + el) * NC + c] = 100.0 * (k + 1) + 10 * el - c;
    fx_punch_set set = { 4, "BULK", NM, mode_id, eig, NP, pid, ptype, shape,
                         34, "BAR", NE, eid, NC, force };
    char path[512];
    snprintf(path, sizeof path, "%s/bulk.pch", dir);
    CHECK(fx_punch_write(path, &set, 1, NULL, 0) == 0, "bulk punch written");
    gmss_file *f = NULL;
    gmss_status st = api->file_read(s, path, &f);
    CHECK(st == GMSS_OK, "bulk punch read (%s)", st ? api->last_error() : "");
    if (st)
        return;
    /* file position of mode position k (ascending id) and point position p
     * (ascending id): mode ids 1 2 3 are file 1 2 0, points 10 20 30 are
     * file 1 2 0 */
    static const int fk_of[NM] = { 1, 2, 0 }, fp_of[NP] = { 1, 2, 0 };
    double all[NM * NP * 6];
    memset(all, 0, sizeof all);
    st = api->shapes_copy(f, 4, 0, NM, NM * NP * 6, all);
    int ok = st == GMSS_OK;
    for (int k = 0; ok && k < NM; k++)
        for (int p = 0; ok && p < NP; p++)
            for (int c = 0; c < 6; c++)
                ok = ok && all[(k * NP + p) * 6 + c] ==
                               shape[(fk_of[k] * NP + fp_of[p]) * 6 + c];
    CHECK(ok, "shapes_copy: all 3 modes x 3 points x 6 as written (%s)",
          st ? api->last_error() : "");
    double one[NP * 6];
    st = api->shapes_copy(f, 0, 2, 1, NP * 6, one);
    CHECK(st == GMSS_OK && memcmp(one, all + 2 * NP * 6, sizeof one) == 0,
          "shapes_copy of mode position 2 alone: the same values");
    double c6[6];
    ok = 1;
    for (int k = 0; k < NM && ok; k++)
        for (int p = 0; p < NP && ok; p++) {
            int32_t mid = k + 1, ptid = (p + 1) * 10;
            ok = api->shape_get(f, 4, mid, ptid, c6) == GMSS_OK &&
                 memcmp(c6, all + (k * NP + p) * 6, sizeof c6) == 0;
        }
    CHECK(ok, "shapes_copy agrees with shape_get at every (mode, point)");
    st = api->shapes_copy(f, 4, 0, NM, NM * NP * 6 - 1, all);
    CHECK(st == GMSS_E_ARG && strstr(api->last_error(), "needs 54"),
          "a buffer one short: GMSS_E_ARG naming the size (%s)",
          api->last_error());
    st = api->shapes_copy(f, 4, 2, 2, 1000, all);
    CHECK(st == GMSS_E_ARG,
          "mode range beyond the modes: GMSS_E_ARG (%s)", api->last_error());
    CHECK(api->shapes_copy(f, 4, 1, 0, 0, NULL) == GMSS_OK,
          "zero modes: nothing to copy");
    CHECK(api->shapes_copy(f, 9, 0, 1, 1000, all) == GMSS_E_NOTFOUND,
          "absent subcase: GMSS_E_NOTFOUND");
    double rows[NM * 6];
    st = api->shape_point_copy(f, 4, 30, NM * 6, rows);
    ok = st == GMSS_OK;
    for (int k = 0; ok && k < NM; k++)
        for (int c = 0; c < 6; c++)
            ok = ok && rows[k * 6 + c] == shape[(fk_of[k] * NP + 0) * 6 + c];
    CHECK(ok, "shape_point_copy: grid 30's row of each mode as written");
    CHECK(api->shape_point_copy(f, 4, 31, NM * 6, rows) == GMSS_E_NOTFOUND,
          "shape_point_copy of an absent point: GMSS_E_NOTFOUND");
    CHECK(api->shape_point_copy(f, 4, 30, NM * 6 - 1, rows) == GMSS_E_ARG,
          "shape_point_copy into a short buffer: GMSS_E_ARG");
    int32_t e[NE] = { 0, 0 }, sb[NE] = { -1, -1 };
    double val[NM * NE * NC];
    st = api->elemres_copy(f, 4, 0, NE, e, sb, NM * NE * NC, val);
    ok = st == GMSS_OK && e[0] == 7 && e[1] == 3 && sb[0] == 0 && sb[1] == 0;
    for (int k = 0; ok && k < NM; k++)
        for (int i = 0; i < NE * NC; i++)
            ok = ok && val[k * NE * NC + i] == force[fk_of[k] * NE * NC + i];
    CHECK(ok, "elemres_copy: eids 7 3 and the BAR forces of every mode as "
          "written (%s)", st ? api->last_error() : "");
    st = api->elemres_copy(f, 4, 0, NE - 1, e, NULL, 0, NULL);
    CHECK(st == GMSS_E_ARG,
          "elemres_copy: eid buffer too small: GMSS_E_ARG (%s)",
          api->last_error());
    CHECK(api->elemres_copy(f, 4, 1, NE, e, sb, NM * NE * NC, val) ==
              GMSS_E_ARG,
          "elemres_copy: block index out of range: GMSS_E_ARG");
    api->file_destroy(f);
    unlink(path);

    /* a result set: the OP2 fixture's static subcase of displacements */
    enum { NS = 4 };
    const int32_t sid[NS] = { 2, 5, 9, 14 };
    fixture_modes fm;
    memset(&fm, 0, sizeof fm);
    fm.npoint = NS;
    fm.point_id = sid;
    fm.static_dup = 1;
    gm_err err;
    gm_err_clear(&err);
    snprintf(path, sizeof path, "%s/static.op2", dir);
    CHECK(fixture_op2_write(path, 0, 8, &fm, &err) == 0, "static OP2 written");
    st = api->file_read(s, path, &f);
    CHECK(st == GMSS_OK, "static OP2 read (%s)", st ? api->last_error() : "");
    if (st)
        return;
    int32_t ids[NS], kinds[NS];
    double disp[NS * 6];
    st = api->resultset_grid_copy(f, 0, 0, NS, ids, kinds, NS * 6, disp);
    ok = st == GMSS_OK;
    for (int i = 0; ok && i < NS; i++) {
        ok = ids[i] == sid[i] && kinds[i] == 1;
        for (int c = 0; ok && c < 6; c++)
            ok = disp[i * 6 + c] == fixture_op2_shape_value(0, i, c);
    }
    CHECK(ok, "resultset_grid_copy: ids 2 5 9 14 and the displacements as "
          "written (%s)", st ? api->last_error() : "");
    CHECK(api->resultset_grid_copy(f, 0, 0, NS, ids, NULL, NS * 6 - 1, disp)
              == GMSS_E_ARG,
          "resultset_grid_copy: values buffer too small: GMSS_E_ARG");
    CHECK(api->resultset_grid_copy(f, 1, 0, NS, ids, NULL, 0, NULL) ==
              GMSS_E_ARG,
          "resultset_grid_copy: result set 1 of 1: GMSS_E_ARG");
    st = api->resultset_elem_copy(f, 0, 0, 0, NULL, NULL, 0, NULL);
    CHECK(st == GMSS_E_ARG && strstr(api->last_error(), "element-result"),
          "resultset_elem_copy: no element block: GMSS_E_ARG (%s)",
          api->last_error());
    api->file_destroy(f);
    unlink(path);
}

int main(void)
{
    const char *plugin = getenv("GMSS_PLUGIN");
    if (!plugin)
        check_skip_all("GMSS_PLUGIN not set (run through meson test)");
    void *h = dlopen(plugin, RTLD_NOW | RTLD_LOCAL);
    CHECK(h != NULL, "dlopen %s (%s)", plugin, h ? "ok" : dlerror());
    if (!h)
        return check_done();

    gmss_plugin_entry_fn entry =
        (gmss_plugin_entry_fn)(uintptr_t)dlsym(h, "gmss_plugin_entry");
    CHECK(entry != NULL, "gmss_plugin_entry is exported");
    if (!entry)
        return check_done();
    api = entry();
    CHECK(api != NULL, "entry table returned");
    CHECK(api->struct_size >= sizeof(gmss_api),
          "entry table size %zu covers this header's %zu", api->struct_size,
          sizeof(gmss_api));
    CHECK(api->abi_version == GMSS_ABI_VERSION, "ABI version %u",
          api->abi_version);
    CHECK(api->version() == GMSS_VERSION_NUMBER, "runtime version %u",
          api->version());
    CHECK(strlen(api->version_string()) >= 5, "version string '%s'",
          api->version_string());

    /* only gmss_* symbols are exported */
    CHECK(dlsym(h, "gm_err_set") == NULL, "internal gm_err_set is hidden");
    CHECK(dlsym(h, "gm_read_any") == NULL, "internal gm_read_any is hidden");
    CHECK(dlsym(h, "gmss_file_read") != NULL,
          "gmss_file_read exported for direct linking too");

    CHECK(strcmp(api->status_name(GMSS_E_FORMAT), "GMSS_E_FORMAT") == 0,
          "status names");
    CHECK(strcmp(api->last_error(), "") == 0, "no error yet on this thread");

    gmss_session *s = NULL;
    CHECK(api->session_create(&s) == GMSS_OK && s, "session created");
    log_capture cap = {0, ""};
    CHECK(api->session_set_log(s, host_log, &cap) == GMSS_OK, "log set");
    CHECK(api->session_set_progress(s, host_progress, NULL) == GMSS_OK,
          "progress set");

    /* parameters: defaults, range checks */
    int64_t v = -1;
    CHECK(api->session_get_param(s, GMSS_PARAM_THREADS, &v) == GMSS_OK &&
              v == 0,
          "threads default 0 (all cores)");
    CHECK(api->session_set_param(s, GMSS_PARAM_THREADS, 2) == GMSS_OK,
          "thread cap 2");
    CHECK(api->session_get_param(s, GMSS_PARAM_THREADS, &v) == GMSS_OK &&
              v == 2,
          "thread cap reads back");
    CHECK(api->session_set_param(s, GMSS_PARAM_THREADS, -3) == GMSS_E_ARG,
          "negative thread count refused");
    CHECK(strstr(api->last_error(), "GMSS_PARAM_THREADS") != NULL,
          "message names the key: %s", api->last_error());
    CHECK(api->session_set_param(s, (gmss_param)777, 1) == GMSS_E_ARG,
          "unknown key refused");

    const char *seen = NULL;
    pthread_t th;
    pthread_create(&th, NULL, other_thread, &seen);
    pthread_join(th, NULL);
    CHECK(seen && strcmp(seen, "") == 0,
          "last error is thread-local (other thread sees '%s')",
          seen ? seen : "(null)");

    /* bad inputs give status and a message naming the file */
    char dir[] = "/tmp/gmss_abi_XXXXXX";
    CHECK(mkdtemp(dir) != NULL, "scratch dir");
    char path[512];
    gmss_file *f = (gmss_file *)1;
    snprintf(path, sizeof path, "%s/missing.op2", dir);
    CHECK(api->file_read(s, path, &f) == GMSS_E_IO && f == NULL,
          "missing file: GMSS_E_IO, out set to NULL");
    CHECK(strstr(api->last_error(), "missing.op2") != NULL,
          "message names the file: %s", api->last_error());
    CHECK(api->file_read(s, dir, &f) == GMSS_E_IO, "a directory: GMSS_E_IO");
    CHECK(strstr(api->last_error(), "directory") != NULL, "says directory: %s",
          api->last_error());
    snprintf(path, sizeof path, "%s/empty.op2", dir);
    write_file(path, "");
    CHECK(api->file_read(s, path, &f) == GMSS_E_FORMAT,
          "empty file: GMSS_E_FORMAT");
    CHECK(strstr(api->last_error(), "empty") != NULL, "says empty: %s",
          api->last_error());
    unlink(path);

    /* a real read through the table: a CSV time history */
    snprintf(path, sizeof path, "%s/th.csv", dir);
    write_file(path, "# event: test\ntime,q1,q2\n0,0,1\n0.5,2.5,-1\n1,5,0.25\n");
    progress_calls = 0;
    gmss_status st = api->file_read(s, path, &f);
    CHECK(st == GMSS_OK, "CSV read (%s)", st ? api->last_error() : "ok");
    if (st == GMSS_OK) {
        const char *fmt = NULL;
        api->file_format(f, &fmt, NULL, NULL, NULL);
        CHECK(fmt && strcmp(fmt, "csv") == 0, "format csv");
        size_t n = 0;
        api->series_count(f, &n);
        CHECK(n == 1, "one table");
        const char *name;
        int32_t nr = 0, nc = 0;
        const double *d = NULL;
        CHECK(api->series_get(f, 0, &name, &nr, &nc, &d) == GMSS_OK,
              "series_get");
        CHECK(nr == 3 && nc == 3, "3 x 3 (%d x %d)", nr, nc);
        if (d && nr == 3 && nc == 3)
            CHECK(d[1 * 3 + 1] == 2.5 && d[2 * 3 + 2] == 0.25,
                  "values as written");
        const char *col = NULL;
        api->series_column(f, 0, 2, &col);
        CHECK(col && strcmp(col, "q2") == 0, "column name q2");
        CHECK(api->series_column(f, 0, 3, &col) == GMSS_E_ARG,
              "column index out of range refused");
        size_t nsub = 9;
        api->file_subcase_count(f, &nsub);
        CHECK(nsub == 0, "a CSV has no modes");
        size_t nm;
        CHECK(api->modes_count(f, 0, &nm) == GMSS_E_NOTFOUND,
              "asking for modes of a file without modes: GMSS_E_NOTFOUND");
        api->file_destroy(f);
        CHECK(progress_calls >= 2, "progress reported (%d calls)",
              progress_calls);
    }
    api->session_set_progress(s, host_cancel, NULL);
    CHECK(api->file_read(s, path, &f) == GMSS_E_CANCELLED && f == NULL,
          "host can cancel through the progress callback");
    unlink(path);
    api->session_set_progress(s, NULL, NULL);
    bulk_getters(s, dir);
    rmdir(dir);

    api->session_destroy(s);
    api->session_destroy(NULL);
    api->file_destroy(NULL);
    dlclose(h);
    return check_done();
}
