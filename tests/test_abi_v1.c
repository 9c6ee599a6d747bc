/* test_abi_v1.c — a host built against the header of the FIRST release
 * (tests/abi_v1/gmss.h: plugin/include/gmss.h as of the first committed ABI
 * baseline, commit ea18d93: 39 exported functions, 38 of them in the entry
 * table beside gmss_plugin_entry itself) drives today's plugin through
 * dlopen() and the entry table.  It proves the promise of gmss.h's entry
 * table: members are only appended, numbers of statuses and parameters are
 * stable, and an old host keeps working without being rebuilt.
 *
 * The expected values come from the punch text this test writes itself,
 * not from the library. */
#include <dlfcn.h>
#include <math.h>
#include <stddef.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "check.h"
#include "abi_v1/gmss.h" /* the old header, never plugin/include/gmss.h */
#include "fixture_punch.h"

#if GMSS_VERSION_NUMBER != 100 || GMSS_ABI_VERSION != 1
#error "tests/abi_v1/gmss.h must stay the first release's header (0.1.0, ABI 1)"
#endif

static const gmss_api *api;

static int log_count;
static void host_log(void *user, int level, const char *msg)
{
    (void)user;
    (void)level;
    (void)msg;
    log_count++;
}

int main(void)
{
    const char *plugin = getenv("GMSS_PLUGIN");
    if (!plugin)
        check_skip_all("GMSS_PLUGIN not set (run through meson test)");
    void *h = dlopen(plugin, RTLD_NOW | RTLD_LOCAL);
    if (!h) {
        fprintf(stderr, "dlopen %s: %s\n", plugin, dlerror());
        return 1;
    }
    gmss_plugin_entry_fn entry;
    *(void **)&entry = dlsym(h, "gmss_plugin_entry");
    CHECK(entry != NULL, "gmss_plugin_entry found by dlsym");
    if (!entry)
        return check_done();
    api = entry();
    CHECK(api != NULL, "entry table returned");
    if (!api)
        return check_done();

    /* the table of today's library starts with the first release's table */
    CHECK(api->struct_size >= sizeof(gmss_api),
          "struct_size %zu >= first release's %zu", api->struct_size,
          sizeof(gmss_api));
    CHECK(api->abi_version == GMSS_ABI_VERSION, "abi_version %u == %d",
          api->abi_version, GMSS_ABI_VERSION);
    /* every member the old header knows is filled in */
    const void *const *slot = (const void *const *)((const char *)api
                               + offsetof(gmss_api, version));
    size_t nslot = (sizeof(gmss_api) - offsetof(gmss_api, version))
                   / sizeof(void *);
    int null_slots = 0;
    for (size_t k = 0; k < nslot; k++)
        null_slots += slot[k] == NULL;
    CHECK(nslot == 38 && null_slots == 0,
          "the first release's 38 function slots are all set (%zu, %d NULL)",
          nslot, null_slots);
    CHECK(api->version() / 10000 == GMSS_VERSION_MAJOR,
          "same major version (%u, header %d)", api->version(),
          GMSS_VERSION_MAJOR);
    CHECK(api->version() >= GMSS_VERSION_NUMBER, "library %u not older "
          "than the header's %d", api->version(), GMSS_VERSION_NUMBER);

    /* status numbers are stable: each name matches the old enum's value */
    static const struct { gmss_status s; const char *name; } st[] = {
        { GMSS_OK, "GMSS_OK" }, { GMSS_E_ARG, "GMSS_E_ARG" },
        { GMSS_E_IO, "GMSS_E_IO" }, { GMSS_E_FORMAT, "GMSS_E_FORMAT" },
        { GMSS_E_UNSUPPORTED, "GMSS_E_UNSUPPORTED" },
        { GMSS_E_NOMEM, "GMSS_E_NOMEM" }, { GMSS_E_LIMIT, "GMSS_E_LIMIT" },
        { GMSS_E_NUMERIC, "GMSS_E_NUMERIC" },
        { GMSS_E_NOTFOUND, "GMSS_E_NOTFOUND" },
        { GMSS_E_STATE, "GMSS_E_STATE" },
        { GMSS_E_CANCELLED, "GMSS_E_CANCELLED" },
        { GMSS_E_INTERNAL, "GMSS_E_INTERNAL" },
    };
    int names_ok = 1;
    for (size_t k = 0; k < sizeof st / sizeof st[0]; k++)
        if (strcmp(api->status_name(st[k].s), st[k].name) != 0) {
            names_ok = 0;
            printf("# status %d is now named %s, was %s\n", (int)st[k].s,
                   api->status_name(st[k].s), st[k].name);
        }
    CHECK(names_ok, "the 12 status codes keep their numbers");

    /* sessions and the old parameter keys */
    gmss_session *s = NULL;
    CHECK(api->session_create(&s) == GMSS_OK && s, "session created");
    if (!s)
        return check_done();
    int64_t v = -1;
    int ok = api->session_set_param(s, GMSS_PARAM_THREADS, 1) == GMSS_OK
             && api->session_get_param(s, GMSS_PARAM_THREADS, &v) == GMSS_OK;
    CHECK(ok && v == 1, "GMSS_PARAM_THREADS (1) set and read back: %lld",
          (long long)v);
    CHECK(api->session_set_param(s, GMSS_PARAM_LOG_LEVEL, GMSS_LOG_DEBUG)
          == GMSS_OK, "GMSS_PARAM_LOG_LEVEL (2) accepted");
    CHECK(api->session_set_param(s, GMSS_PARAM_READ_ELEMENTS, 0) == GMSS_OK
          && api->session_get_param(s, GMSS_PARAM_READ_ELEMENTS, &v)
          == GMSS_OK && v == 0, "GMSS_PARAM_READ_ELEMENTS (102) kept");
    CHECK(api->session_set_param(s, GMSS_PARAM_THREADS, -5) == GMSS_E_ARG,
          "out-of-range value still GMSS_E_ARG");
    CHECK(api->session_set_log(s, host_log, NULL) == GMSS_OK, "log set");

    /* read a punch file the test wrote: 2 modes, 2 grids */
    char path[] = "/tmp/gmss_abi_v1_XXXXXX";
    int fd = mkstemp(path);
    CHECK(fd >= 0, "temporary file");
    if (fd < 0)
        return check_done();
    close(fd);
    static const int mode_id[2] = { 1, 2 };
    static const double eig[2] = { 3.9478418E+03, 1.5791367E+04 };
    static const int pid[2] = { 101, 202 };
    static const char ptype[2] = { 'G', 'G' };
    static const double shape[2 * 2 * 6] = {
        1.0, 0.5, -0.25, 0.125, 2.0, -3.0,
        0.75, -1.5, 4.0, 0.0, 1.25, 6.5,
        -2.0, 1.0, 0.5, -0.125, 0.0, 3.5,
        5.0, 0.25, -0.75, 1.0, -4.5, 2.0,
    };
    fx_punch_set set = { .subcase = 7, .title = "ABI V1 HOST", .nmode = 2,
                         .mode_id = mode_id, .eigenvalue = eig, .npoint = 2,
                         .point_id = pid, .point_type = ptype,
                         .shape = shape };
    CHECK(fx_punch_write(path, &set, 1, NULL, 0) == 0, "punch written");
    gmss_file *f = NULL;
    gmss_status rc = api->file_read(s, path, &f);
    CHECK(rc == GMSS_OK && f, "file_read through the old table: %s %s",
          api->status_name(rc), rc ? api->last_error() : "");
    if (f) {
        const char *fmt = NULL, *endian = NULL;
        int wb = 0, nastran = 0;
        ok = api->file_format(f, &fmt, &endian, &wb, &nastran) == GMSS_OK;
        CHECK(ok && fmt && strstr(fmt, "punch"), "format says punch: %s",
              fmt ? fmt : "(null)");
        size_t nsub = 0;
        int32_t sid = 0;
        ok = api->file_subcase_count(f, &nsub) == GMSS_OK && nsub == 1
             && api->file_subcase_id(f, 0, &sid) == GMSS_OK;
        CHECK(ok && sid == 7, "one subcase, id 7 (%zu, %d)", nsub, (int)sid);
        size_t nm = 0;
        ok = api->modes_count(f, 7, &nm) == GMSS_OK;
        CHECK(ok && nm == 2, "2 modes (%zu)", nm);
        int32_t id[2] = { 0, 0 };
        double lam[2] = { 0 }, rad[2] = { 0 }, cyc[2] = { 0 }, gm[2];
        ok = api->modes_get(f, 7, 2, id, lam, rad, cyc, gm) == GMSS_OK;
        CHECK(ok && id[0] == 1 && id[1] == 2 && lam[0] == eig[0]
              && lam[1] == eig[1], "mode ids %d %d, eigenvalues %.9g %.9g "
              "as written", (int)id[0], (int)id[1], lam[0], lam[1]);
        CHECK(fabs(rad[1] - sqrt(eig[1])) <= 1e-12 * rad[1]
              && fabs(cyc[1] - sqrt(eig[1]) / (2 * M_PI)) <= 1e-12 * cyc[1],
              "radians %.12g and cycles %.12g from the eigenvalue", rad[1],
              cyc[1]);
        double c[6] = { 0 };
        int same = api->shape_get(f, 7, 2, 202, c) == GMSS_OK;
        for (int k = 0; same && k < 6; k++)
            same = c[k] == shape[(1 * 2 + 1) * 6 + k];
        CHECK(same, "shape of mode 2 at grid 202 as written (T1 %.6g R3 %.6g)",
              c[0], c[5]);
        CHECK(api->shape_get(f, 7, 2, 999, c) == GMSS_E_NOTFOUND,
              "absent grid: GMSS_E_NOTFOUND");
        /* members appended since the first release (issue 18's bulk
         * getters): an old host finds them by symbol, and they read the
         * values this test wrote.  Signature of gmss_shapes_copy: */
        typedef gmss_status (*shapes_copy_fn)(const gmss_file *, int32_t,
                                              size_t, size_t, size_t,
                                              double *);
        shapes_copy_fn shapes_copy;
        *(void **)&shapes_copy = dlsym(h, "gmss_shapes_copy");
        CHECK(shapes_copy != NULL, "gmss_shapes_copy exported");
        CHECK(api->struct_size >= sizeof(gmss_api) + 5 * sizeof(void *),
              "the table grew at its end (%zu bytes, first release %zu)",
              api->struct_size, sizeof(gmss_api));
        if (shapes_copy) {
            double all[2 * 2 * 6];
            same = shapes_copy(f, 7, 0, 2, 2 * 2 * 6, all) == GMSS_OK
                   && memcmp(all, shape, sizeof all) == 0;
            CHECK(same, "gmss_shapes_copy: both modes at both grids as "
                  "written");
            CHECK(shapes_copy(f, 7, 0, 2, 2 * 2 * 6 - 1, all) == GMSS_E_ARG,
                  "gmss_shapes_copy into a buffer one short: GMSS_E_ARG");
        }
        api->file_destroy(f);
    }
    /* errors still name the file */
    f = NULL;
    rc = api->file_read(s, "/nonexistent/abi_v1.op2", &f);
    const char *msg = api->last_error();
    CHECK(rc != GMSS_OK && f == NULL
          && strstr(msg, "/nonexistent/abi_v1.op2"),
          "missing file: %s, message names it: %s", api->status_name(rc), msg);
    api->session_destroy(s);
    unlink(path);
    dlclose(h);
    return check_done();
}
