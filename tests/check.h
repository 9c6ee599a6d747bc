/* check.h — the project's minimal test harness (TAP output).
 *
 * Each CHECK* prints one TAP line "ok N - what" / "not ok N - what"; a test
 * program ends with `return check_done();`, which prints the plan and returns
 * 0 when nothing failed, 1 otherwise.  check_skip_all() prints the TAP
 * "1..0 # SKIP reason" plan and exits 0 (meson's TAP parser then reports
 * the test as skipped), for tests whose external data is absent.
 */
#ifndef GM_CHECK_H
#define GM_CHECK_H

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/wait.h>
#include <unistd.h>

static int check_n_ = 0, check_failed_ = 0;

/* TAP lines leave the process as they are printed.  Without this a child
 * the library forks (io/isolate.c: the HDF5 reader's checking child) holds
 * a copy of the unflushed lines; it ends with _exit, which writes nothing,
 * but under valgrind the child's exit runs __libc_freeres, which flushes
 * them: the no-shared/ valgrind run of test_h5msc printed "ok 455" twice
 * and meson failed it on the count (session 13). */
__attribute__((constructor)) static void check_line_buffered_(void)
{
    setvbuf(stdout, NULL, _IOLBF, 0);
}

static inline void check_report_(int ok, const char *file, int line,
                                 const char *what)
{
    check_n_++;
    /* one TAP line per check: fold any newline in the description */
    char desc[512];
    snprintf(desc, sizeof desc, "%s", what);
    for (char *c = desc; *c; c++)
        if (*c == '\n' || *c == '\r')
            *c = ' ';
    what = desc;
    if (!ok)
        check_failed_++;
    printf("%sok %d - %s%s", ok ? "" : "not ", check_n_, what, ok ? "\n" : "");
    if (!ok)
        printf("  # at %s:%d\n", file, line);
    fflush(stdout);
}

#define CHECK(cond, ...)                                                      \
    do {                                                                      \
        char check_what_[512];                                                \
        snprintf(check_what_, sizeof check_what_, __VA_ARGS__);               \
        check_report_((cond) ? 1 : 0, __FILE__, __LINE__, check_what_);       \
    } while (0)

/* |got - want| <= rtol * max(|want|, floor_) */
#define CHECK_REL(got, want, rtol, ...)                                       \
    do {                                                                      \
        double g_ = (double)(got), w_ = (double)(want);                       \
        double s_ = fabs(w_) > 0 ? fabs(w_) : 1.0;                            \
        int ok_ = fabs(g_ - w_) <= (rtol) * s_;                               \
        char check_what_[512];                                                \
        int n_ = snprintf(check_what_, sizeof check_what_, __VA_ARGS__);      \
        if (n_ > 0 && (size_t)n_ < sizeof check_what_)                        \
            snprintf(check_what_ + n_, sizeof check_what_ - (size_t)n_,       \
                     " (got %.10g want %.10g)", g_, w_);                      \
        check_report_(ok_, __FILE__, __LINE__, check_what_);                  \
    } while (0)

/* |got - want| <= atol */
#define CHECK_ABS(got, want, atol, ...)                                       \
    do {                                                                      \
        double g_ = (double)(got), w_ = (double)(want);                       \
        int ok_ = fabs(g_ - w_) <= (atol);                                    \
        char check_what_[512];                                                \
        int n_ = snprintf(check_what_, sizeof check_what_, __VA_ARGS__);      \
        if (n_ > 0 && (size_t)n_ < sizeof check_what_)                        \
            snprintf(check_what_ + n_, sizeof check_what_ - (size_t)n_,       \
                     " (got %.10g want %.10g)", g_, w_);                      \
        check_report_(ok_, __FILE__, __LINE__, check_what_);                  \
    } while (0)

static inline int check_done(void)
{
    printf("1..%d\n", check_n_);
    if (check_failed_)
        printf("# %d of %d checks failed\n", check_failed_, check_n_);
    return check_failed_ ? 1 : 0;
}

static inline void check_skip_all(const char *why)
{
    printf("1..0 # SKIP %s\n", why);
    exit(0);
}

/* 1 when the test runs under valgrind (its preload library is in
 * LD_PRELOAD).  The long campaigns then run a subset of their cases: the
 * same code paths with fewer parameter values (valgrind looks for memory
 * errors; the plain and ASan runs check every case), which keeps CI under
 * its 20 minutes. */
/* Run `EXE ARGS` (args a shell-quoted string, stdin from /dev/null),
 * capture stdout into out[outcap] and stderr into err[errcap] (cut to the
 * buffers, NUL-terminated) through /tmp/gmss_TAG_{out,err}_PID; returns the
 * exit status, -1 when the command did not exit.  The end-to-end tests'
 * run(). */
static inline int check_run_cmd(const char *exe, const char *args,
                                const char *tag, char *out, size_t outcap,
                                char *err, size_t errcap)
{
    char cmd[8192], op[96], ep[96];
    snprintf(op, sizeof op, "/tmp/gmss_%s_out_%d", tag, (int)getpid());
    snprintf(ep, sizeof ep, "/tmp/gmss_%s_err_%d", tag, (int)getpid());
    snprintf(cmd, sizeof cmd, "'%s' %s >%s 2>%s </dev/null", exe, args, op,
             ep);
    int rc = system(cmd);
    const char *paths[2] = {op, ep};
    char *bufs[2] = {out, err};
    size_t caps[2] = {outcap, errcap};
    for (int k = 0; k < 2; k++) {
        bufs[k][0] = '\0';
        FILE *f = fopen(paths[k], "r");
        if (f) {
            size_t n = fread(bufs[k], 1, caps[k] - 1, f);
            bufs[k][n] = '\0';
            fclose(f);
        }
        unlink(paths[k]);
    }
    if (rc == -1 || !WIFEXITED(rc))
        return -1;
    return WEXITSTATUS(rc);
}

/* Copy the job IN to OUT without the lines whose key is one of
 * drop[0..ndrop) ("key =" or "key=" at the line's start); where a dropped
 * line's key is `replace_key`, `replace_line` is written in its place; after
 * the "[outputs]" line, `after_outputs` is written.  The end-to-end tests'
 * way to get "the sample's job with the job defaults".  0 on success. */
static inline int check_rewrite_job(const char *in, const char *out,
                                    const char *const *drop, size_t ndrop,
                                    const char *replace_key,
                                    const char *replace_line,
                                    const char *after_outputs)
{
    char line[1024];
    FILE *f = fopen(in, "r"), *g = fopen(out, "w");
    if (!f || !g) {
        if (f)
            fclose(f);
        if (g)
            fclose(g);
        return -1;
    }
    while (fgets(line, sizeof line, f)) {
        int skip = 0;
        for (size_t k = 0; k < ndrop; k++) {
            size_t n = strlen(drop[k]);
            if (strncmp(line, drop[k], n) == 0 &&
                (line[n] == ' ' || line[n] == '=')) {
                skip = 1;
                if (replace_key && !strcmp(drop[k], replace_key))
                    fputs(replace_line, g);
            }
        }
        if (!skip)
            fputs(line, g);
        if (after_outputs && strncmp(line, "[outputs]", 9) == 0)
            fputs(after_outputs, g);
    }
    fclose(f);
    return fclose(g);
}

static inline int check_under_valgrind(void)
{
    const char *p = getenv("LD_PRELOAD");
    return p && strstr(p, "vgpreload") != NULL;
}

/* Path of ../shared beside the source root (env GMSS_SHARED), or NULL when
 * that folder is absent. */
static inline const char *check_shared_dir(void)
{
    const char *d = getenv("GMSS_SHARED");
    if (!d || !*d)
        return NULL;
    char probe[4096];
    snprintf(probe, sizeof probe, "%s/peer-data/README.md", d);
    FILE *f = fopen(probe, "r");
    if (!f)
        return NULL;
    fclose(f);
    return d;
}

#endif
