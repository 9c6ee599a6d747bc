/* isolate.c — run a read in a child process first.  See isolate.h. */
#define _GNU_SOURCE
#include "isolate.h"

#include <dlfcn.h>
#include <errno.h>
#include <execinfo.h>
#include <signal.h>
#include <stdio.h>
#include <string.h>
#include <sys/types.h>
#include <sys/wait.h>
#include <time.h>
#include <unistd.h>

/* Exit codes of the child: 0 for GMSS_OK, RET_BASE - status for a gmss
 * error status (-1 .. -GM_ISO_MAX_STATUS), LIB_BASE + signal for a crash
 * inside the named library.  Anything else (a sanitizer's exit code, a
 * signal) is an abnormal end. */
#define RET_BASE 10
#define GM_ISO_MAX_STATUS 40
#define LIB_BASE 64

static const int fatal_sigs[] = {SIGSEGV, SIGBUS, SIGFPE, SIGILL, SIGABRT};
#define NFATAL (sizeof fatal_sigs / sizeof fatal_sigs[0])

/* Child-only state (the child has one thread). */
static const char *child_lib;
static struct sigaction child_old[NFATAL];
static char child_altstack[64 * 1024];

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
            _exit(LIB_BASE + sig);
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

static void child_run(int (*fn)(void *), void *ctx, const char *lib)
{
    child_lib = lib;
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
    _exit(st == 0 ? 0 : RET_BASE - st);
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

static double mono_now(void)
{
    struct timespec t;
    clock_gettime(CLOCK_MONOTONIC, &t);
    return (double)t.tv_sec + 1e-9 * (double)t.tv_nsec;
}

gm_isolate_result gm_isolate_run(int (*fn)(void *ctx), void *ctx,
                                 const char *lib, unsigned timeout_s)
{
    gm_isolate_result r;
    memset(&r, 0, sizeof r);
    pid_t pid = fork();
    if (pid < 0) {
        r.end = GM_ISOLATE_UNKNOWN;
        r.sig = errno;
        return r;
    }
    if (pid == 0)
        child_run(fn, ctx, lib); /* does not return */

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
        long long tk = proc_cpu_ticks(pid);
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
            snprintf(buf, n, "ended abnormally (exit status %d)",
                     r->exit_code);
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
