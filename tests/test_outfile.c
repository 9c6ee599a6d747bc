/* test_outfile.c — io/outfile (issue #21): planted links, interrupted
 * commits, stale temporaries, signals and file-size limits.
 *
 * Part 1 calls the module directly:
 *   - links planted at the names earlier versions used for temporaries
 *     ("out.pch.part", "X.tmp-PID-N") and at the final name itself: the
 *     victim is never written, a link at the final name is refused;
 *   - an output set killed (_exit from the commit's step hook, which is as
 *     abrupt as SIGKILL for the files) after every step of its commit, then
 *     tidied as the next gmss would: entirely old or entirely new, nothing
 *     left; the no-force commit rolled back when its name was taken;
 *   - gm_out_tidy never touches a live process's directory (a child holds
 *     it) and removes it once that process is SIGKILLed;
 *   - gm_outreg_interrupt from another thread removes a call's temporary
 *     and makes its commit fail with GMSS_E_CANCELLED.
 * Part 2 runs the gmss command (GMSS_EXE) on the demo's job:
 *   - SIGKILL at random times, at the moment the commit journal appears
 *     and at the moment the first output has been moved into place (mid-
 *     publication), 12 runs: every time the set of six outputs is entirely
 *     the old one or entirely the new one once the next run has started (a
 *     force = no run that stops at "exists"), no temporary left;
 *   - SIGINT / SIGTERM at random times: the process ends by the signal, no
 *     temporary is left, the set is whole;
 *   - a file-size limit (RLIMIT_FSIZE, SIGXFSZ at its default in the child:
 *     the command itself ignores it): exit 1 and "File too large" naming
 *     the file, not death by SIGXFSZ (exit 153), nothing left;
 *   - links at output names for convert, srs --output and run: refused
 *     before any work, victim unchanged; stale temporaries of a dead process
 *     (a private directory, an earlier version's NAME.run-PID-0) removed at
 *     the start of a run.
 * Part 2 takes about a minute (14 runs of the demo job); it is skipped when
 * GMSS_EXE is not set. */
#define _GNU_SOURCE 1

#include <dirent.h>
#include <errno.h>
#include <fcntl.h>
#include <pthread.h>
#include <signal.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/resource.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <time.h>
#include <unistd.h>

#include "check.h"
#include "csv_write.h"
#include "outfile.h"

static char tmp[256];

static void write_text(const char *path, const char *text)
{
    FILE *f = fopen(path, "wb");
    if (f) {
        fputs(text, f);
        fclose(f);
    }
}

static int file_is(const char *path, const char *want)
{
    FILE *f = fopen(path, "rb");
    if (!f)
        return 0;
    static char buf[8192];
    size_t n = fread(buf, 1, sizeof buf, f);
    fclose(f);
    return n == strlen(want) && memcmp(buf, want, n) == 0;
}

/* Entries named .gmss-* in dir (private directories left), or -1. */
static int count_priv(const char *dir)
{
    DIR *d = opendir(dir);
    if (!d)
        return -1;
    int n = 0;
    struct dirent *de;
    while ((de = readdir(d)))
        n += strncmp(de->d_name, ".gmss-", 6) == 0;
    closedir(d);
    return n;
}

static void rm_rf(const char *path)
{
    char cmd[600];
    snprintf(cmd, sizeof cmd, "rm -rf '%s'", path);
    if (system(cmd) != 0)
        fprintf(stderr, "# rm -rf %s failed\n", path);
}

/* ---- part 1: the module --------------------------------------------------- */

static void test_planted_links(void)
{
    char dir[400], victim[500], out[500], part[520], fin[500];
    snprintf(dir, sizeof dir, "%s/links", tmp);
    mkdir(dir, 0755);
    snprintf(victim, sizeof victim, "%s/victim", dir);
    snprintf(out, sizeof out, "%s/out.pch", dir);
    write_text(victim, "the victim's bytes\n");
    /* the names of earlier versions' temporaries, planted as links */
    snprintf(part, sizeof part, "%s.part", out);
    int ok = symlink(victim, part) == 0;
    snprintf(part, sizeof part, "%s.tmp-%ld-000000", out, (long)getpid());
    ok &= symlink(victim, part) == 0;
    gm_textout w;
    gm_err e;
    gm_err_clear(&e);
    int st = gm_textout_open(&w, out, &e);
    if (!st) {
        fputs("the output\n", w.fp);
        st = gm_textout_commit(&w, &e);
    }
    struct stat sb;
    CHECK(ok && st == GMSS_OK && file_is(victim, "the victim's bytes\n") &&
              lstat(out, &sb) == 0 && S_ISREG(sb.st_mode) &&
              file_is(out, "the output\n") && count_priv(dir) == 0,
          "links planted at out.pch.part and out.pch.tmp-PID-N: the victim "
          "is not written, out.pch is a regular file, nothing left (%s)",
          st ? e.msg : "ok");
    /* a link at the final name (to a file, dangling): refused, with force */
    for (int dangling = 0; dangling < 2; dangling++) {
        snprintf(fin, sizeof fin, "%s/final%d.pch", dir, dangling);
        ok = symlink(dangling ? "/nonexistent/target" : victim, fin) == 0;
        gm_err_clear(&e);
        st = gm_textout_open(&w, fin, &e);
        if (!st)
            gm_textout_abort(&w);
        char want[600];
        snprintf(want, sizeof want, "%s is a symbolic link (to %s): gmss "
                 "neither writes through nor replaces a link", fin,
                 dangling ? "/nonexistent/target" : victim);
        CHECK(ok && st == GMSS_E_IO && strstr(e.msg, want) &&
                  file_is(victim, "the victim's bytes\n") &&
                  lstat(fin, &sb) == 0 && S_ISLNK(sb.st_mode) &&
                  count_priv(dir) == 0,
              "a %s link at the output name: refused before writing, link "
              "and victim unchanged: %s", dangling ? "dangling" : "live",
              e.msg);
    }
    rm_rf(dir);
}

/* The step hook of a child: end the process right there. */
static void die_at(void *user, int step)
{
    if (step == *(int *)user)
        _exit(0);
}

static const char *const set_leaf[3] = {"s.op2", "s.h5", "s_modes.csv"};

/* Does dir hold the old set (s.op2, s.h5 "old ..."; no s_modes.csv), or
 * the new one ("new ..." all three)?  1 old, 2 new, 0 mixed. */
static int set_state(const char *dir)
{
    int old = 1, nw = 1;
    for (int i = 0; i < 3; i++) {
        char p[500], o[64], n[64];
        snprintf(p, sizeof p, "%s/%s", dir, set_leaf[i]);
        snprintf(o, sizeof o, "old %s\n", set_leaf[i]);
        snprintf(n, sizeof n, "new %s\n", set_leaf[i]);
        old &= i < 2 ? file_is(p, o) : access(p, F_OK) != 0;
        nw &= file_is(p, n);
    }
    return old ? 1 : nw ? 2 : 0;
}

/* In a child: reserve and write the set of three into dir, commit with
 * the hook ending the process at step kill_at (-1 never). */
static void child_commit(const char *dir, int force, int kill_at)
{
    gm_outset s;
    gm_outset_init(&s, dir, force);
    s.step_hook = die_at;
    s.step_user = &kill_at;
    gm_err e;
    for (int i = 0; i < 3; i++) {
        char fin[500], t[700], text[64];
        snprintf(fin, sizeof fin, "%s/%s", dir, set_leaf[i]);
        if (gm_outset_reserve(&s, fin, t, sizeof t, &e))
            _exit(2);
        snprintf(text, sizeof text, "new %s\n", set_leaf[i]);
        write_text(t, text);
    }
    _exit(gm_outset_commit(&s, NULL, &e) ? 3 : 0);
}

static void test_set_killed(void)
{
    char dir[400];
    snprintf(dir, sizeof dir, "%s/set", tmp);
    mkdir(dir, 0755);
    /* steps: 0 backups made, 1 journal written, 2..4 files moved */
    for (int force = 1; force >= 0; force--)
        for (int k = 0; k <= 4; k++) {
            char p[500], t[64];
            for (int i = 0; i < 3; i++) {
                snprintf(p, sizeof p, "%s/%s", dir, set_leaf[i]);
                unlink(p);
                snprintf(t, sizeof t, "old %s\n", set_leaf[i]);
                if (i < 2 && force)
                    write_text(p, t);
            }
            pid_t pid = fork();
            if (pid == 0)
                child_commit(dir, force, k);
            int ws = 0;
            waitpid(pid, &ws, 0);
            int before = set_state(dir);
            /* no force: a file appears at a name the set still needs */
            char taken[500];
            snprintf(taken, sizeof taken, "%s/%s", dir, set_leaf[2]);
            int take = !force && k >= 1 && k < 4 &&
                       access(taken, F_OK) != 0;
            if (take)
                write_text(taken, "someone else's\n");
            int removed = gm_out_tidy(dir, NULL);
            int after = set_state(dir);
            int want = force ? (k >= 1 ? 2 : 1) : 0;
            int ok;
            if (force)
                ok = after == want;
            else if (take) {
                /* rolled back: none of the set's files, the other one kept */
                ok = file_is(taken, "someone else's\n");
                for (int i = 0; i < 2; i++) {
                    snprintf(p, sizeof p, "%s/%s", dir, set_leaf[i]);
                    ok &= access(p, F_OK) != 0;
                }
            } else {
                ok = k >= 1 ? after == 2 : 1;
                for (int i = 0; k == 0 && i < 3; i++) {
                    snprintf(p, sizeof p, "%s/%s", dir, set_leaf[i]);
                    ok &= access(p, F_OK) != 0;
                }
            }
            CHECK(WIFEXITED(ws) && removed == 1 && ok && count_priv(dir) == 0,
                  "force %d, process ended after commit step %d (state "
                  "before tidy: %s): after tidy %s, nothing left", force, k,
                  before == 1 ? "old" : before == 2 ? "new" : "MIXED",
                  take ? "rolled back (a name was taken)"
                  : after == 1 ? "entirely old" : after == 2 ? "entirely new"
                               : "mixed or empty");
        }
    rm_rf(dir);
}

static void test_tidy_live(void)
{
    char dir[400];
    snprintf(dir, sizeof dir, "%s/live", tmp);
    mkdir(dir, 0755);
    int pfd[2];
    if (pipe(pfd) != 0)
        return;
    pid_t pid = fork();
    if (pid == 0) {
        gm_privdir d;
        gm_err e;
        char c = gm_privdir_make(&d, dir, &e) ? 'x' : 'k';
        if (write(pfd[1], &c, 1) != 1)
            _exit(1);
        pause();
        _exit(0);
    }
    char c = 0;
    if (read(pfd[0], &c, 1) != 1)
        c = 0;
    int n0 = count_priv(dir), r1 = gm_out_tidy(dir, NULL);
    int n1 = count_priv(dir);
    kill(pid, SIGKILL);
    waitpid(pid, NULL, 0);
    int r2 = gm_out_tidy(dir, NULL), n2 = count_priv(dir);
    CHECK(c == 'k' && n0 == 1 && r1 == 0 && n1 == 1 && r2 == 1 && n2 == 0,
          "a live process's private directory is kept (%d removed, %d "
          "left), removed once it is SIGKILLed (%d removed, %d left)", r1,
          n1, r2, n2);
    close(pfd[0]);
    close(pfd[1]);
    rm_rf(dir);
}

static void *interrupt_thread(void *arg)
{
    gm_outreg_interrupt(arg);
    return NULL;
}

static void test_interrupt(void)
{
    char dir[400], out[500];
    snprintf(dir, sizeof dir, "%s/intr", tmp);
    mkdir(dir, 0755);
    snprintf(out, sizeof out, "%s/x.csv", dir);
    gm_outreg reg;
    gm_outreg_init(&reg);
    gm_outreg *prev = gm_outreg_enter(&reg);
    gm_textout w;
    gm_err e;
    int st = gm_textout_open(&w, out, &e);
    int during = count_priv(dir);
    pthread_t t;
    int th = pthread_create(&t, NULL, interrupt_thread, &reg) == 0;
    if (th)
        pthread_join(t, NULL);
    int gone = count_priv(dir);
    if (!st) {
        fputs("x\n", w.fp);
        st = gm_textout_commit(&w, &e);
    }
    gm_outreg_leave(prev);
    CHECK(th && during == 1 && gone == 0 && st == GMSS_E_CANCELLED &&
              access(out, F_OK) != 0 && count_priv(dir) == 0,
          "an interrupt from another thread removes the temporary at once "
          "(%d -> %d private directories) and the commit is cancelled: %s",
          during, gone, e.msg);
    gm_outreg_destroy(&reg);
    rm_rf(dir);
}

/* ---- part 2: the command ---------------------------------------------------- */

static const char *exe;
static char ddir[400];
static char err_[8192];
static const char *const outs[6] = {
    "gmss_sample.op2", "gmss_sample.h5", "gmss_sample.pch",
    "gmss_sample.html", "gmss_sample_recovered_modes.csv",
    "gmss_sample_thrust_qddot.csv"};
static long ref_size[6];

static double now_s(void)
{
    struct timespec t;
    clock_gettime(CLOCK_MONOTONIC, &t);
    return (double)t.tv_sec + 1e-9 * (double)t.tv_nsec;
}

/* Start `gmss ARGS...` (stdout to /dev/null, stderr to DIR/err.txt); the
 * file-size limit fsize (0 none) and SIGXFSZ at its default. */
static pid_t start(const char *const *args, long fsize)
{
    pid_t pid = fork();
    if (pid != 0)
        return pid;
    char ep[600];
    snprintf(ep, sizeof ep, "%s/err.txt", tmp);
    int fd = open(ep, O_WRONLY | O_CREAT | O_TRUNC, 0644);
    int nul = open("/dev/null", O_WRONLY);
    if (fd >= 0)
        dup2(fd, 2);
    if (nul >= 0)
        dup2(nul, 1);
    signal(SIGXFSZ, SIG_DFL);
    signal(SIGINT, SIG_DFL);
    if (fsize > 0) {
        struct rlimit rl = {(rlim_t)fsize, (rlim_t)fsize};
        setrlimit(RLIMIT_FSIZE, &rl);
    }
    char *argv[16];
    int n = 0;
    argv[n++] = (char *)exe;
    for (; args[n - 1] && n < 15; n++)
        argv[n] = (char *)args[n - 1];
    argv[n] = NULL;
    execv(exe, argv);
    _exit(127);
}

static void read_err(void)
{
    char ep[600];
    snprintf(ep, sizeof ep, "%s/err.txt", tmp);
    err_[0] = '\0';
    FILE *f = fopen(ep, "rb");
    if (f) {
        size_t n = fread(err_, 1, sizeof err_ - 1, f);
        err_[n] = '\0';
        fclose(f);
    }
}

/* Run to the end: the exit status (or 128 + signal), stderr in err_. */
static int run_wait(const char *const *args, long fsize)
{
    pid_t pid = start(args, fsize);
    int ws = 0;
    waitpid(pid, &ws, 0);
    read_err();
    return WIFEXITED(ws) ? WEXITSTATUS(ws) : 128 + WTERMSIG(ws);
}

static void plant_old_set(void)
{
    for (int i = 0; i < 6; i++) {
        char p[600], t[80];
        snprintf(p, sizeof p, "%s/%s", ddir, outs[i]);
        snprintf(t, sizeof t, "old %s\n", outs[i]);
        unlink(p);
        write_text(p, t);
    }
}

static long file_size(const char *p)
{
    struct stat sb;
    return lstat(p, &sb) == 0 && S_ISREG(sb.st_mode) ? (long)sb.st_size : -1;
}

/* 1 entirely old, 2 entirely new (each file the reference size, none old),
 * 0 mixed. */
static int demo_state(char *why, size_t cap)
{
    int nold = 0, nnew = 0;
    why[0] = '\0';
    for (int i = 0; i < 6; i++) {
        char p[600], t[80];
        snprintf(p, sizeof p, "%s/%s", ddir, outs[i]);
        snprintf(t, sizeof t, "old %s\n", outs[i]);
        if (file_is(p, t))
            nold++;
        else if (file_size(p) == ref_size[i])
            nnew++;
        else
            snprintf(why + strlen(why), cap - strlen(why), "%s(%ld) ",
                     outs[i], file_size(p));
    }
    return nold == 6 ? 1 : nnew == 6 ? 2 : 0;
}

/* Does the output folder hold a private directory with a journal? */
static int journal_seen(void)
{
    DIR *d = opendir(ddir);
    int seen = 0;
    struct dirent *de;
    while (d && !seen && (de = readdir(d))) {
        if (strncmp(de->d_name, ".gmss-", 6) != 0)
            continue;
        char p[800];
        snprintf(p, sizeof p, "%s/%s/journal", ddir, de->d_name);
        seen = access(p, F_OK) == 0;
    }
    if (d)
        closedir(d);
    return seen;
}

static void test_cli_kill(const char *job, const char *nfjob, double t_run)
{
    const char *const run_args[] = {"run", job, NULL};
    const char *const nf_args[] = {"run", nfjob, NULL};
    unsigned seed = (unsigned)time(NULL);
    printf("# SIGKILL seed %u, full run %.2f s\n", seed, t_run);
    srand(seed);
    int n_mixed_before = 0, n_new = 0, n_old = 0;
    for (int k = 0; k < 12; k++) {
        plant_old_set();
        /* 0: at a random time; 1: when the journal appears; 2: when the
           first output (the OP2) has been moved onto its name, i.e. in
           the middle of the publication */
        int mode = k % 3;
        char first[600];
        snprintf(first, sizeof first, "%s/%s", ddir, outs[0]);
        struct stat sb0;
        ino_t ino0 = lstat(first, &sb0) == 0 ? sb0.st_ino : 0;
        double delay = t_run * 1.1 * (double)rand() / RAND_MAX;
        pid_t pid = start(run_args, 0);
        double t0 = now_s();
        int ws = 0, ended = 0;
        for (;;) {
            if (waitpid(pid, &ws, WNOHANG) == pid) {
                ended = 1;
                break;
            }
            struct stat sb;
            if (mode == 0 ? now_s() - t0 >= delay
                : mode == 1 ? journal_seen()
                            : lstat(first, &sb) == 0 && sb.st_ino != ino0)
                break;
            if (now_s() - t0 > 10 * t_run + 30)
                break;
            struct timespec nap = {0, mode ? 100000 : 1000000};
            nanosleep(&nap, NULL);
        }
        if (!ended) {
            kill(pid, SIGKILL);
            waitpid(pid, &ws, 0);
        }
        char why[600];
        int before = demo_state(why, sizeof why);
        n_mixed_before += before == 0;
        /* the next run (force = no) tidies the folder, then stops: every
           output exists */
        int rc = run_wait(nf_args, 0);
        int after = demo_state(why, sizeof why);
        n_new += after == 2;
        n_old += after == 1;
        CHECK(rc == 1 && strstr(err_, "exists") && after != 0 &&
                  count_priv(ddir) == 0,
              "SIGKILL %s (%.3f s%s): after the next run's start the six "
              "outputs are entirely %s (before it: %s), no temporary left "
              "(next run exit %d) %s",
              mode == 1 ? "when the commit journal appeared"
              : mode == 2 ? "when the first output was moved into place"
                          : "at random",
              now_s() - t0, ended ? ", the run had ended" : "",
              after == 1 ? "old" : after == 2 ? "new" : "MIXED", before == 1
                  ? "old" : before == 2 ? "new" : "mixed", rc, why);
    }
    printf("# %d of 12 folders were mixed right after the kill; after the "
           "next start: %d old, %d new\n", n_mixed_before, n_old, n_new);
}

static void test_cli_signals(const char *job, double t_run)
{
    const char *const run_args[] = {"run", job, NULL};
    static const int sigs[2] = {SIGINT, SIGTERM};
    for (int k = 0; k < 6; k++) {
        plant_old_set();
        int sig = sigs[k % 2];
        double delay = t_run * (0.1 + 0.8 * (double)rand() / RAND_MAX);
        pid_t pid = start(run_args, 0);
        struct timespec nap = {(time_t)delay,
                               (long)((delay - (double)(time_t)delay) * 1e9)};
        nanosleep(&nap, NULL);
        kill(pid, sig);
        int ws = 0;
        waitpid(pid, &ws, 0);
        char why[600];
        int state = demo_state(why, sizeof why);
        CHECK(((WIFSIGNALED(ws) && WTERMSIG(ws) == sig) ||
               (WIFEXITED(ws) && WEXITSTATUS(ws) == 0)) &&
                  state != 0 && count_priv(ddir) == 0,
              "%s after %.2f s: %s, outputs entirely %s, no temporary left "
              "%s", sig == SIGINT ? "SIGINT" : "SIGTERM", delay,
              WIFSIGNALED(ws) ? "ended by the signal" : "had finished",
              state == 1 ? "old" : state == 2 ? "new" : "MIXED", why);
    }
}

static void test_cli_fsize(const char *job)
{
    plant_old_set();
    const char *const run_args[] = {"run", job, NULL};
    int rc = run_wait(run_args, 1 << 20);
    char why[600];
    int state = demo_state(why, sizeof why);
    CHECK(rc == 1 && strstr(err_, "File too large") &&
              strstr(err_, "gmss_sample_thrust_qddot.csv") && state == 1 &&
              count_priv(ddir) == 0,
          "run under a 1 MB file-size limit (SIGXFSZ default in the "
          "parent): exit %d (not 153), the message names the file, the old "
          "outputs kept, nothing left: %.300s", rc, err_);
    char in[600], out[600];
    snprintf(in, sizeof in, "%s/newsc_modes.op2", ddir);
    snprintf(out, sizeof out, "%s/conv.h5", ddir);
    const char *const cv[] = {"convert", in, out, NULL};
    rc = run_wait(cv, 16384);
    CHECK(rc == 1 && strstr(err_, "conv.h5") &&
              strstr(err_, "File too large") && access(out, F_OK) != 0 &&
              count_priv(ddir) == 0,
          "convert under a 16 kB limit: exit %d, named, nothing left: "
          "%.300s", rc, err_);
}

static void test_cli_links(const char *job)
{
    char victim[600], in[600], out[600], part[620];
    snprintf(victim, sizeof victim, "%s/victim.txt", ddir);
    write_text(victim, "precious\n");
    snprintf(in, sizeof in, "%s/newsc_modes.op2", ddir);
    snprintf(out, sizeof out, "%s/out.pch", ddir);
    snprintf(part, sizeof part, "%s.part", out);
    unlink(out);
    int ok = symlink(victim, part) == 0;
    const char *const cv[] = {"convert", in, out, NULL};
    int rc = run_wait(cv, 0);
    struct stat sb;
    CHECK(ok && rc == 0 && file_is(victim, "precious\n") &&
              lstat(out, &sb) == 0 && S_ISREG(sb.st_mode),
          "ln -s victim out.pch.part; gmss convert X.op2 out.pch: exit %d, "
          "the victim unchanged, out.pch a regular file", rc);
    unlink(part);
    unlink(out);
    ok = symlink(victim, out) == 0;
    const char *const cvf[] = {"convert", in, out, "--force", NULL};
    rc = run_wait(cvf, 0);
    CHECK(ok && rc == 1 && strstr(err_, "is a symbolic link") &&
              file_is(victim, "precious\n") && lstat(out, &sb) == 0 &&
              S_ISLNK(sb.st_mode),
          "convert --force onto a link: refused, link and victim unchanged: "
          "%.300s", err_);
    unlink(out);
    /* srs --output with a planted .part link */
    char hist[600], sout[600];
    snprintf(hist, sizeof hist, "%s/hist.csv", ddir);
    write_text(hist, "time,a\n0,0\n0.001,1\n0.002,0\n0.003,-1\n0.004,0\n");
    snprintf(sout, sizeof sout, "%s/s.csv", ddir);
    snprintf(part, sizeof part, "%s.part", sout);
    ok = symlink(victim, part) == 0;
    const char *const sr[] = {"srs", "--input", hist, "--output", sout,
                              "--fmin", "10", "--fmax", "100", NULL};
    rc = run_wait(sr, 0);
    CHECK(ok && rc == 0 && file_is(victim, "precious\n") &&
              lstat(sout, &sb) == 0 && S_ISREG(sb.st_mode),
          "srs --output with a link planted at s.csv.part: exit %d, the "
          "victim unchanged: %.200s", rc, err_);
    unlink(part);
    unlink(sout);
    unlink(hist);
    /* run: a dangling link at an output name, found before any work */
    plant_old_set();
    char p[600];
    snprintf(p, sizeof p, "%s/%s", ddir, outs[3]);
    unlink(p);
    ok = symlink("/nonexistent/report.html", p) == 0;
    const char *const ra[] = {"run", job, NULL};
    double t0 = now_s();
    rc = run_wait(ra, 0);
    double dt = now_s() - t0;
    CHECK(ok && rc == 1 && strstr(err_, "gmss_sample.html is a symbolic "
                                  "link (to /nonexistent/report.html)") &&
              lstat(p, &sb) == 0 && S_ISLNK(sb.st_mode) &&
              count_priv(ddir) == 0,
          "run with a dangling link at gmss_sample.html: refused before "
          "any work (%.2f s), the link kept: %.300s", dt, err_);
    unlink(p);
    unlink(victim);
}

static void test_cli_stale(const char *job)
{
    /* a dead PID: a child that has ended */
    pid_t dead = fork();
    if (dead == 0)
        _exit(0);
    waitpid(dead, NULL, 0);
    char priv[600], big[700], legacy[700];
    snprintf(priv, sizeof priv, "%s/.gmss-%ld-0123456789ab", ddir,
             (long)dead);
    mkdir(priv, 0700);
    snprintf(big, sizeof big, "%s/lock", priv);
    write_text(big, "");
    snprintf(big, sizeof big, "%s/big.part", priv);
    FILE *f = fopen(big, "wb");
    if (f) {
        static char zero[65536];
        for (int k = 0; k < 16; k++)
            fwrite(zero, 1, sizeof zero, f);
        fclose(f);
    }
    snprintf(legacy, sizeof legacy, "%s/gmss_sample.op2.run-%ld-0", ddir,
             (long)dead);
    write_text(legacy, "an earlier version's reservation\n");
    plant_old_set();
    const char *const ra[] = {"run", job, "--verbose", NULL};
    int rc = run_wait(ra, 0);
    char note_dir[700], note_legacy[800];
    snprintf(note_dir, sizeof note_dir, ".gmss-%ld-0123456789ab: removed "
             "the temporary files of gmss process %ld, which is no longer "
             "running", (long)dead, (long)dead);
    snprintf(note_legacy, sizeof note_legacy, "gmss_sample.op2.run-%ld-0, a "
             "temporary file of gmss process %ld, which is no longer "
             "running", (long)dead, (long)dead);
    CHECK(rc == 0 && access(priv, F_OK) != 0 && access(legacy, F_OK) != 0 &&
              strstr(err_, note_dir) && strstr(err_, note_legacy) &&
              count_priv(ddir) == 0,
          "a dead process's private directory (1 MB) and an earlier "
          "version's gmss_sample.op2.run-PID-0 are removed when the next "
          "run starts (exit %d)", rc);
}

static int make_job(const char *src, const char *dst, const char *from,
                    const char *to)
{
    FILE *f = fopen(src, "rb");
    if (!f)
        return -1;
    static char text[65536];
    size_t n = fread(text, 1, sizeof text - 1, f);
    fclose(f);
    text[n] = '\0';
    char *p = strstr(text, from);
    if (!p)
        return -1;
    FILE *g = fopen(dst, "wb");
    if (!g)
        return -1;
    fwrite(text, 1, (size_t)(p - text), g);
    fputs(to, g);
    fputs(p + strlen(from), g);
    fclose(g);
    return 0;
}

static void part2(void)
{
    exe = getenv("GMSS_EXE");
    if (!exe) {
        printf("# part 2 skipped: GMSS_EXE not set (run through meson "
               "test)\n");
        return;
    }
    snprintf(ddir, sizeof ddir, "%s/demo", tmp);
    const char *const demo[] = {"demo", ddir, NULL};
    int rc = run_wait(demo, 0);
    CHECK(rc == 0, "gmss demo for the sample job: exit %d %.200s", rc, err_);
    if (rc)
        return;
    char job[600], sj[600], nfjob[600];
    snprintf(sj, sizeof sj, "%s/sample.ini", ddir);
    snprintf(job, sizeof job, "%s/sample.ini", ddir);
    snprintf(nfjob, sizeof nfjob, "%s/nf.ini", ddir);
    int okj = make_job(sj, nfjob, "force = yes", "force = no") == 0;
    CHECK(okj, "force = no copy of the sample job");
    if (!okj)
        return;
    const char *const ra[] = {"run", job, NULL};
    double t0 = now_s();
    rc = run_wait(ra, 0);
    double t_run = now_s() - t0;
    int nref = 0;
    for (int i = 0; i < 6; i++) {
        char p[600];
        snprintf(p, sizeof p, "%s/%s", ddir, outs[i]);
        ref_size[i] = file_size(p);
        nref += ref_size[i] > 100;
    }
    CHECK(rc == 0 && nref == 6, "the sample job writes its six outputs "
          "(%.2f s): their sizes are the reference of 'new'", t_run);
    test_cli_links(job);
    test_cli_stale(job);
    test_cli_fsize(job);
    test_cli_signals(job, t_run);
    test_cli_kill(job, nfjob, t_run);
}

int main(void)
{
    snprintf(tmp, sizeof tmp, "/tmp/gmss_test_outfile_XXXXXX");
    if (!mkdtemp(tmp)) {
        perror("mkdtemp");
        return 1;
    }
    test_planted_links();
    test_set_killed();
    test_tidy_live();
    test_interrupt();
    part2();
    rm_rf(tmp);
    return check_done();
}
