/* test_isolate.c — io/isolate: a function run in a child process, and how
 * its end is told apart (returned, crash inside a named library, crash
 * elsewhere, time limit, outcome unknown).
 *
 * The "library" crash is provoked inside zlib (crc32 over an unmapped
 * address), which every HDF5 installation brings along. */
#include <pthread.h>
#include <signal.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/wait.h>
#include <time.h>
#include <unistd.h>
#include <zlib.h>

#include "check.h"
#include "gmss.h"
#include "isolate.h"

static int touched = 0;

static int fn_ok(void *ctx)
{
    (void)ctx;
    touched = 1; /* only in the child's copy of memory */
    return GMSS_OK;
}

static int fn_status(void *ctx)
{
    return *(int *)ctx;
}

static int fn_libcrash(void *ctx)
{
    (void)ctx;
    /* a page that is never mapped: the fault is inside libz */
    const unsigned char *bad = (const unsigned char *)(uintptr_t)64;
    volatile unsigned long c = crc32(0L, bad, 4096);
    return c == 12345 ? 1 : GMSS_OK;
}

static int fn_owncrash(void *ctx)
{
    volatile int *p = (volatile int *)ctx; /* NULL */
    *p = 1;
    return GMSS_OK;
}

static int fn_abort(void *ctx)
{
    (void)ctx;
    abort();
}

/* ends the child with an exit code of its own, as a sanitizer, valgrind's
 * --error-exitcode or an atexit handler would */
static int fn_exit_code(void *ctx)
{
    _exit(*(int *)ctx);
}

static double now(void);

/* waits 3 s (more than GM_ISOLATE_STALL_S) for a process of its own that
 * spins, as a sanitizer waits for its symbolizer */
static int fn_wait_busy_child(void *ctx)
{
    (void)ctx;
    pid_t p = fork();
    if (p == 0) {
        double t0 = now();
        volatile double x = 0;
        while (now() - t0 < GM_ISOLATE_STALL_S + 1.0)
            x += 1.0;
        _exit(0);
    }
    int ws;
    return p > 0 && waitpid(p, &ws, 0) == p ? GMSS_OK : GMSS_E_INTERNAL;
}

/* busy for 30 s: uses CPU, so only the time limit stops it */
static int fn_spin(void *ctx)
{
    (void)ctx;
    volatile double x = 0;
    double t0 = now();
    while (now() - t0 < 30)
        x += 1;
    return x < 0 ? 1 : GMSS_OK;
}

/* a lock another thread of the parent holds at the fork: the child's copy
 * stays locked for ever (the fork copies only the calling thread) */
static pthread_mutex_t held = PTHREAD_MUTEX_INITIALIZER;
static volatile int holder_ready = 0, holder_release = 0;

static void *holder(void *arg)
{
    (void)arg;
    pthread_mutex_lock(&held);
    holder_ready = 1;
    while (!holder_release) {
        struct timespec t = {0, 1000000};
        nanosleep(&t, NULL);
    }
    pthread_mutex_unlock(&held);
    return NULL;
}

static int fn_lock(void *ctx)
{
    (void)ctx;
    pthread_mutex_lock(&held);
    pthread_mutex_unlock(&held);
    return GMSS_OK;
}

static int under_valgrind(void)
{
    const char *p = getenv("LD_PRELOAD");
    return p && strstr(p, "vgpreload") != NULL;
}

static double now(void)
{
    struct timespec t;
    clock_gettime(CLOCK_MONOTONIC, &t);
    return (double)t.tv_sec + 1e-9 * (double)t.tv_nsec;
}

int main(void)
{
    char how[200];
    gm_isolate_result r = gm_isolate_run(fn_ok, NULL, "libz", 60);
    CHECK(r.end == GM_ISOLATE_RETURNED && r.status == GMSS_OK,
          "returning child: end %d status %d", (int)r.end, r.status);
    CHECK(touched == 0, "the child's writes do not reach the parent");

    int codes[] = {GMSS_E_ARG, GMSS_E_FORMAT, GMSS_E_INTERNAL};
    for (size_t i = 0; i < sizeof codes / sizeof codes[0]; i++) {
        r = gm_isolate_run(fn_status, &codes[i], "libz", 60);
        CHECK(r.end == GM_ISOLATE_RETURNED && r.status == codes[i],
              "child returning status %d: end %d status %d", codes[i],
              (int)r.end, r.status);
    }
    int odd = 7;
    r = gm_isolate_run(fn_status, &odd, "libz", 60);
    CHECK(r.end == GM_ISOLATE_RETURNED && r.status < GMSS_E_INTERNAL,
          "a non-status return (7) is not mistaken for success: status %d",
          r.status);

    /* Issue 21: exit codes 65..127 (LIB_BASE + signal) and 11..50 (a gmss
     * status) once read as "crashed inside the library" / "returned" with
     * no check that gmss's own code chose them: a sanitizer's exit code
     * (UBSan, or ASan's exitcode=66) blamed the file for a gmss bug. */
    int foreign[] = {66, 64 + SIGSEGV, 100, 127, 13, 1, 0};
    for (size_t i = 0; i < sizeof foreign / sizeof foreign[0]; i++) {
        r = gm_isolate_run(fn_exit_code, &foreign[i], "libz", 60);
        gm_isolate_describe(&r, "libz", how, sizeof how);
        CHECK(r.end == GM_ISOLATE_CRASH && r.exit_code == foreign[i]
                  && r.sig == 0 && strstr(how, "exit status")
                  && !strstr(how, "libz"),
              "child ending with exit code %d of its own (not gmss's report):"
              " CRASH naming the exit status, not the library (end %d, sig "
              "%d: %s)", foreign[i], (int)r.end, r.sig, how);
    }

    /* a child waiting for a busy process of its own is not stalled (its
     * sanitizer's symbolizer: the fuzz run of issue 21 read files unchecked
     * in the caller after such waits) */
    r = gm_isolate_run(fn_wait_busy_child, NULL, "libz", 60);
    gm_isolate_describe(&r, "libz", how, sizeof how);
    CHECK(r.end == GM_ISOLATE_RETURNED && r.status == GMSS_OK,
          "child waiting %.0f s for a busy process of its own: RETURNED, "
          "not STALLED (%s)", GM_ISOLATE_STALL_S + 1.0, how);

    if (under_valgrind()) {
        /* memcheck reports the children's deliberate invalid accesses, and
         * its --error-exitcode then replaces the child's exit code */
        printf("ok %d - # SKIP crash cases under valgrind\n", ++check_n_);
    } else {
        r = gm_isolate_run(fn_libcrash, NULL, "libz", 60);
        gm_isolate_describe(&r, "libz", how, sizeof how);
        CHECK(r.end == GM_ISOLATE_LIBCRASH && r.sig == SIGSEGV,
              "fault inside libz: LIBCRASH, signal %d (%s)", r.sig, how);
        CHECK(strstr(how, "signal 11") && strstr(how, "libz"),
              "description names signal and library: '%s'", how);

        r = gm_isolate_run(fn_libcrash, NULL, "libnotloaded", 60);
        CHECK(r.end == GM_ISOLATE_CRASH && r.sig == SIGSEGV,
              "same fault, other library named: CRASH (end %d, sig %d)",
              (int)r.end, r.sig);
        r = gm_isolate_run(fn_owncrash, NULL, "libz", 60);
        gm_isolate_describe(&r, "libz", how, sizeof how);
        /* a signal, or UBSan's abnormal exit in a sanitizer build */
        CHECK(r.end == GM_ISOLATE_CRASH
                  && (r.sig == SIGSEGV || (r.sig == 0 && r.exit_code != 0)),
              "NULL write in gmss's own code: CRASH (%s)", how);
        r = gm_isolate_run(fn_abort, NULL, "libz", 60);
        CHECK(r.end == GM_ISOLATE_CRASH && r.sig == SIGABRT,
              "abort(): CRASH, signal %d", r.sig);
    }

    double t0 = now();
    r = gm_isolate_run(fn_spin, NULL, "libz", 1);
    double dt = now() - t0;
    gm_isolate_describe(&r, "libz", how, sizeof how);
    CHECK(r.end == GM_ISOLATE_TIMEOUT && dt < 10,
          "30 s busy child, 1 s limit: TIMEOUT after %.2f s (%s)", dt, how);

    pthread_t th;
    pthread_create(&th, NULL, holder, NULL);
    while (!holder_ready) {
        struct timespec t = {0, 1000000};
        nanosleep(&t, NULL);
    }
    t0 = now();
    r = gm_isolate_run(fn_lock, NULL, "libz", 60);
    dt = now() - t0;
    holder_release = 1;
    pthread_join(th, NULL);
    gm_isolate_describe(&r, "libz", how, sizeof how);
    CHECK(r.end == GM_ISOLATE_STALLED && dt < 10,
          "child blocked on a lock another thread held at the fork: STALLED "
          "after %.2f s, not the 60 s limit (%s)", dt, how);

    /* A host that ignores SIGCHLD has its children reaped by the kernel:
     * the outcome cannot be known, and is not guessed. */
    struct sigaction ign, old;
    memset(&ign, 0, sizeof ign);
    ign.sa_handler = SIG_IGN;
    sigaction(SIGCHLD, &ign, &old);
    r = gm_isolate_run(fn_ok, NULL, "libz", 60);
    sigaction(SIGCHLD, &old, NULL);
    gm_isolate_describe(&r, "libz", how, sizeof how);
    CHECK(r.end == GM_ISOLATE_UNKNOWN, "SIGCHLD ignored: UNKNOWN (%s)", how);

    r = gm_isolate_run(fn_ok, NULL, NULL, 0);
    CHECK(r.end == GM_ISOLATE_RETURNED && r.status == 0,
          "no library, no limit: returns");
    return check_done();
}
