/* isolate.c — run a read in a child process first.  See isolate.h. */
#define _GNU_SOURCE
#include "isolate.h"

#include <dlfcn.h>
#include <errno.h>
#include <execinfo.h>
#include <fcntl.h>
#include <signal.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/types.h>
#include <sys/wait.h>
#include <time.h>
#include <unistd.h>

/* Exit codes of the child: 0 for GMSS_OK, RET_BASE - status for a gmss
 * error status (-1 .. -GM_ISO_MAX_STATUS), LIB_BASE + signal for a crash
 * inside the named library.  Anything else (a sanitizer's exit code, a
 * signal) is an abnormal end.
 *
 * An exit code alone cannot say who chose it: UBSan, ASan (exitcode=N),
 * valgrind's --error-exitcode or an atexit handler may end the child with
 * any code, 66 read as "signal 2 inside libhdf5" (issue 21).  So the child
 * also writes a report (the same outcome) into a pipe just before its
 * _exit, and the parent takes the exit code as gmss's only when the report
 * came and agrees with it. */
#define RET_BASE 10
#define GM_ISO_MAX_STATUS 40
#define LIB_BASE 64

typedef struct child_report {
    uint32_t magic;  /* REPORT_MAGIC */
    int32_t code;    /* the exit code the child is about to _exit with */
} child_report;
#define REPORT_MAGIC 0x474d4953u /* "GMIS" */

static const int fatal_sigs[] = {SIGSEGV, SIGBUS, SIGFPE, SIGILL, SIGABRT};
#define NFATAL (sizeof fatal_sigs / sizeof fatal_sigs[0])

/* Child-only state (the child has one thread). */
static const char *child_lib;
static int child_report_fd = -1;
static struct sigaction child_old[NFATAL];
static char child_altstack[64 * 1024];

/* Report the exit code to the parent and end (async-signal-safe: write
 * and _exit only). */
static void child_exit(int code)
{
    child_report rep = {REPORT_MAGIC, code};
    if (child_report_fd >= 0) {
        ssize_t w = write(child_report_fd, &rep, sizeof rep);
        (void)w; /* a lost report makes the parent see an abnormal end */
    }
    _exit(code);
}

static void child_on_fatal(int sig, siginfo_t *si, void *uc)
{
    (void)uc;
    void *bt[128];
    int n = backtrace(bt, 128);
    /* Frame 0 is this handler, frame 1 the kernel's signal trampoline:
     * the faulting code starts at frame 2. */
    for (int i = 2; i < n && child_lib; i++) {
        Dl_info di;
        if (dladdr(bt[i], &di) && di.dli_fname
            && strstr(di.dli_fname, child_lib))
            child_exit(LIB_BASE + sig);
    }
    /* Not the library's: a gmss bug.  Hand the signal on — to the handler
     * the child inherited in a fuzzing build (the sanitizer reports it with
     * a stack), to the default action otherwise (the host's own crash
     * handler must not run in this child). */
    size_t k = 0;
    while (k < NFATAL && fatal_sigs[k] != sig)
        k++;
#ifdef FUZZING_BUILD_MODE_UNSAFE_FOR_PRODUCTION
    if (k < NFATAL)
        sigaction(sig, &child_old[k], NULL);
    else
        signal(sig, SIG_DFL);
#else
    (void)k;
    signal(sig, SIG_DFL);
#endif
    /* A fault re-raises itself when the instruction runs again; a signal
     * sent with kill/raise/abort does not. */
    if (si->si_code <= 0 || sig == SIGABRT)
        raise(sig);
}

static void child_run(int (*fn)(void *), void *ctx, const char *lib,
                      int report_fd)
{
    child_lib = lib;
    child_report_fd = report_fd;
    /* backtrace() loads libgcc_s on first use: do it now, not in a handler */
    void *warm[2];
    backtrace(warm, 2);
    stack_t ss;
    memset(&ss, 0, sizeof ss);
    ss.ss_sp = child_altstack;
    ss.ss_size = sizeof child_altstack;
    sigaltstack(&ss, NULL);
    for (size_t k = 0; k < NFATAL; k++) {
        struct sigaction sa;
        memset(&sa, 0, sizeof sa);
        sa.sa_sigaction = child_on_fatal;
        sa.sa_flags = SA_SIGINFO | SA_ONSTACK;
        sigemptyset(&sa.sa_mask);
        sigaction(fatal_sigs[k], &sa, &child_old[k]);
    }
    int st = fn(ctx);
    if (st > 0 || st < -GM_ISO_MAX_STATUS)
        st = -GM_ISO_MAX_STATUS; /* not a gmss status: report as such */
    child_exit(st == 0 ? 0 : RET_BASE - st);
}

/* CPU ticks (utime + stime) of process pid from /proc, or -1. */
static long long proc_cpu_ticks(pid_t pid)
{
    char path[64], buf[1024];
    snprintf(path, sizeof path, "/proc/%d/stat", (int)pid);
    FILE *f = fopen(path, "r");
    if (!f)
        return -1;
    size_t n = fread(buf, 1, sizeof buf - 1, f);
    fclose(f);
    buf[n] = '\0';
    /* fields after the command name, which is in parentheses */
    char *p = strrchr(buf, ')');
    if (!p)
        return -1;
    unsigned long long ut = 0, stt = 0;
    /* state ppid pgrp session tty tpgid flags minflt cminflt majflt
     * cmajflt utime stime */
    if (sscanf(p + 1, " %*c %*d %*d %*d %*d %*d %*u %*u %*u %*u %*u %llu %llu",
               &ut, &stt) != 2)
        return -1;
    return (long long)(ut + stt);
}

/* CPU ticks of pid and of the processes it started and is waiting for
 * (/proc/PID/task/PID/children): a child whose sanitizer runs its
 * symbolizer waits without CPU of its own while that process works, and
 * is not blocked (on a loaded machine the wait passed GM_ISOLATE_STALL_S
 * and the file was then read unchecked in the caller, whose HDF5 crashed).
 * One level deep; -1 when pid's own ticks cannot be read. */
static long long tree_cpu_ticks(pid_t pid)
{
    long long t = proc_cpu_ticks(pid);
    if (t < 0)
        return t;
    char path[96], buf[512];
    snprintf(path, sizeof path, "/proc/%d/task/%d/children", (int)pid,
             (int)pid);
    FILE *f = fopen(path, "r");
    if (!f)
        return t;
    size_t n = fread(buf, 1, sizeof buf - 1, f);
    fclose(f);
    buf[n] = '\0';
    char *save = NULL;
    for (char *tok = strtok_r(buf, " \n", &save); tok;
         tok = strtok_r(NULL, " \n", &save)) {
        long long c = proc_cpu_ticks((pid_t)atol(tok));
        if (c > 0)
            t += c;
    }
    return t;
}

static double mono_now(void)
{
    struct timespec t;
    clock_gettime(CLOCK_MONOTONIC, &t);
    return (double)t.tv_sec + 1e-9 * (double)t.tv_nsec;
}

static gm_isolate_result wait_child(pid_t pid, unsigned timeout_s);

gm_isolate_result gm_isolate_run(int (*fn)(void *ctx), void *ctx,
                                 const char *lib, unsigned timeout_s)
{
    gm_isolate_result r;
    memset(&r, 0, sizeof r);
    int pfd[2];
    if (pipe2(pfd, O_CLOEXEC) < 0) {
        r.end = GM_ISOLATE_UNKNOWN;
        r.sig = errno;
        return r;
    }
    pid_t pid = fork();
    if (pid < 0) {
        r.end = GM_ISOLATE_UNKNOWN;
        r.sig = errno;
        close(pfd[0]);
        close(pfd[1]);
        return r;
    }
    if (pid == 0) {
        close(pfd[0]);
        child_run(fn, ctx, lib, pfd[1]); /* does not return */
    }
    close(pfd[1]);
    /* never block on the report: a process the child started could hold
     * the write end open after the child ended */
    fcntl(pfd[0], F_SETFL, O_NONBLOCK);
    r = wait_child(pid, timeout_s);
    if (r.end == GM_ISOLATE_RETURNED || r.end == GM_ISOLATE_LIBCRASH) {
        child_report rep;
        ssize_t got = read(pfd[0], &rep, sizeof rep);
        int code = r.end == GM_ISOLATE_LIBCRASH ? LIB_BASE + r.sig
                   : r.status == 0               ? 0
                                                 : RET_BASE - r.status;
        if (got != (ssize_t)sizeof rep || rep.magic != REPORT_MAGIC
            || rep.code != code) {
            /* an exit code gmss's child did not choose */
            memset(&r, 0, sizeof r);
            r.end = GM_ISOLATE_CRASH;
            r.exit_code = code;
        }
    }
    close(pfd[0]);
    return r;
}

/* Wait for the child (poll; time limit, stall watch) and classify its end
 * by its exit code; gm_isolate_run checks the report. */
static gm_isolate_result wait_child(pid_t pid, unsigned timeout_s)
{
    gm_isolate_result r;
    memset(&r, 0, sizeof r);

    /* Poll, so that a time limit can be kept without touching the host's
     * signal dispositions (no SIGALRM, no SIGCHLD handler). */
    double t0 = mono_now(), t_moved = t0;
    long long ticks = -1;
    long nap_ns = 100000; /* 0.1 ms, doubling to 20 ms */
    int ws = 0;
    for (;;) {
        pid_t w = waitpid(pid, &ws, WNOHANG);
        int werr = errno;
        if (w == pid)
            break;
        if (w < 0 && werr != EINTR) {
            r.end = GM_ISOLATE_UNKNOWN; /* e.g. ECHILD: SIGCHLD ignored */
            r.sig = werr;
            return r;
        }
        double tn = mono_now();
        long long tk = tree_cpu_ticks(pid);
        if (tk != ticks) {
            ticks = tk;
            t_moved = tn;
        } else if (tk >= 0 && tn - t_moved > GM_ISOLATE_STALL_S) {
            kill(pid, SIGKILL);
            while (waitpid(pid, &ws, 0) < 0 && errno == EINTR)
                ;
            r.end = GM_ISOLATE_STALLED;
            return r;
        }
        if (timeout_s && mono_now() - t0 > (double)timeout_s) {
            kill(pid, SIGKILL);
            while (waitpid(pid, &ws, 0) < 0 && errno == EINTR)
                ;
            r.end = GM_ISOLATE_TIMEOUT;
            return r;
        }
        struct timespec nap = {0, nap_ns};
        nanosleep(&nap, NULL);
        if (nap_ns < 20000000)
            nap_ns *= 2;
    }
    if (WIFSIGNALED(ws)) {
        r.end = GM_ISOLATE_CRASH;
        r.sig = WTERMSIG(ws);
        return r;
    }
    int code = WIFEXITED(ws) ? WEXITSTATUS(ws) : -1;
    if (code == 0) {
        r.end = GM_ISOLATE_RETURNED;
        r.status = 0;
    } else if (code > RET_BASE && code <= RET_BASE + GM_ISO_MAX_STATUS) {
        r.end = GM_ISOLATE_RETURNED;
        r.status = RET_BASE - code;
    } else if (code > LIB_BASE && code < LIB_BASE + 64) {
        r.end = GM_ISOLATE_LIBCRASH;
        r.sig = code - LIB_BASE;
    } else {
        r.end = GM_ISOLATE_CRASH;
        r.exit_code = code;
    }
    return r;
}

const char *gm_isolate_describe(const gm_isolate_result *r, const char *lib,
                                char *buf, unsigned n)
{
    switch (r->end) {
    case GM_ISOLATE_RETURNED:
        snprintf(buf, n, "returned status %d", r->status);
        break;
    case GM_ISOLATE_LIBCRASH:
        snprintf(buf, n, "crashed with signal %d (%s) inside %s", r->sig,
                 strsignal(r->sig), lib ? lib : "a library");
        break;
    case GM_ISOLATE_CRASH:
        if (r->sig)
            snprintf(buf, n, "crashed with signal %d (%s)", r->sig,
                     strsignal(r->sig));
        else
            snprintf(buf, n, "ended abnormally (exit status %d, not one "
                     "gmss's checking code reported: a sanitizer's, "
                     "valgrind's or an exit handler's)", r->exit_code);
        break;
    case GM_ISOLATE_TIMEOUT:
        snprintf(buf, n, "did not finish within its time limit and was "
                 "stopped");
        break;
    case GM_ISOLATE_STALLED:
        snprintf(buf, n, "used no CPU time for %.0f s (blocked) and was "
                 "stopped", GM_ISOLATE_STALL_S);
        break;
    case GM_ISOLATE_UNKNOWN:
    default:
        snprintf(buf, n, "could not be run or waited for (%s)",
                 strerror(r->sig));
        break;
    }
    return buf;
}
