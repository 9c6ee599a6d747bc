/* gmss_cli.c — the `gmss` command.  Built on the public header alone (and
 * libjansson, which reads the run summary the library returns as JSON).
 *
 * Exit status: 0 success, 1 bad input (the library reported an error),
 * 2 usage error (unknown command or option, missing argument), 3 a run
 * or verification that succeeded with warnings under --strict.
 *
 * Options are parsed with getopt_long on every command: --help / -h print
 * the command's help, --version / -V the version, `--opt=value` and
 * `--opt value` are the same, an unknown option is a usage error naming it.
 */
#include <errno.h>
#include <fcntl.h>
#include <getopt.h>
#include <limits.h>
#include <math.h>
#include <pthread.h>
#include <signal.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <time.h>
#include <unistd.h>

#include <jansson.h>

#include "gmss.h"

#define EXIT_INPUT 1
#define EXIT_USAGE 2
#define EXIT_WARNINGS 3 /* --strict: the run succeeded with warnings */

/* The progress line is redrawn at most this often (seconds), and whenever
 * the stage changes or the run ends: a tuning loop reports hundreds of
 * steps and a terminal need not see each. */
#define PROGRESS_MIN_INTERVAL 0.1
/* Columns of the progress bar. */
#define PROGRESS_BAR 24

typedef struct command {
    const char *name;
    const char *synopsis;
    const char *help;
    int (*run)(int argc, char **argv);
} command;

static const command *find_command(const char *name);
static void print_usage(FILE *out);
static int print_version(void);

/* ---- what the command prints on stderr: log, notices, progress ---------- */

/* A growing list of strings. */
typedef struct strlist {
    char **v;
    size_t n, cap;
} strlist;

static int sl_add(strlist *l, const char *s)
{
    if (l->n == l->cap) {
        size_t cap = l->cap ? 2 * l->cap : 16;
        char **p = realloc(l->v, cap * sizeof *p);
        if (!p)
            return -1;
        l->v = p;
        l->cap = cap;
    }
    size_t k = strlen(s) + 1;
    if (!(l->v[l->n] = malloc(k)))
        return -1;
    memcpy(l->v[l->n++], s, k);
    return 0;
}

static int sl_has(const strlist *l, const char *s)
{
    for (size_t i = 0; i < l->n; i++)
        if (strcmp(l->v[i], s) == 0)
            return 1;
    return 0;
}

static void sl_free(strlist *l)
{
    for (size_t i = 0; i < l->n; i++)
        free(l->v[i]);
    free(l->v);
    memset(l, 0, sizeof *l);
}

/* The state of one command's terminal output. */
typedef struct cli {
    const char *cmd;     /* "run", "modes", ... */
    int verbose;         /* every log line, as it comes */
    int quiet;           /* no notices */
    int collect;         /* warnings kept for the summary, not printed */
    int progress;        /* a progress line on stderr (a terminal) */
    int drawn;           /* the progress line is on the screen */
    char stage[64];      /* the stage it shows */
    int permille;        /* and its fraction */
    double last_draw;    /* when it was drawn (CLOCK_MONOTONIC, s) */
    int nwarn;           /* warnings the library logged */
    strlist warnings;    /* their text (collect) */
    strlist tables;      /* "skipped table X (not read by gmss)" */
    strlist etypes;      /* "skipped TABLE element type N (NAME)": "TABLE\tNAME" */
} cli;

static double now_s(void)
{
    struct timespec t;
    clock_gettime(CLOCK_MONOTONIC, &t);
    return (double)t.tv_sec + 1e-9 * (double)t.tv_nsec;
}

/* Take the progress line off the screen before anything else is printed. */
static void progress_clear(cli *c)
{
    if (c && c->drawn) {
        fputs("\r\033[K", stderr);
        fflush(stderr);
        c->drawn = 0;
    }
}

/* A library message without the name of the function that raised it
 * ("gmss_convert: X exists" -> "X exists"): the command line speaks of
 * commands and options, not of functions. */
static const char *clean_msg(const char *msg)
{
    if (strncmp(msg, "gmss_", 5) != 0)
        return msg;
    const char *p = msg + 5;
    while ((*p >= 'a' && *p <= 'z') || (*p >= '0' && *p <= '9') || *p == '_')
        p++;
    return p[0] == ':' && p[1] == ' ' ? p + 2 : msg;
}

/* printf onto stderr after the progress line is cleared. */
static void emit(cli *c, const char *fmt, ...)
#if defined(__GNUC__)
    __attribute__((format(printf, 2, 3)))
#endif
    ;
static void emit(cli *c, const char *fmt, ...)
{
    progress_clear(c);
    va_list ap;
    va_start(ap, fmt);
    vfprintf(stderr, fmt, ap);
    va_end(ap);
}

/* A reader's notice of a table or element type it does not read: kept to
 * be printed as one line (notices_flush).  1 when it was one of those. */
static int notice_grouped(cli *c, const char *msg)
{
    static const char tp[] = "skipped table ", ts[] = " (not read by gmss)";
    size_t n = strlen(msg), np = sizeof tp - 1, ns = sizeof ts - 1;
    if (n > np + ns && strncmp(msg, tp, np) == 0 &&
        strcmp(msg + n - ns, ts) == 0 && n - np - ns < 64) {
        char name[64];
        memcpy(name, msg + np, n - np - ns);
        name[n - np - ns] = '\0';
        if (!sl_has(&c->tables, name))
            sl_add(&c->tables, name);
        return 1;
    }
    char table[32], etype[32], tail[2];
    int num, got = sscanf(msg, "skipped %31s element type %d (%31[^)])%1s",
                          table, &num, etype, tail);
    if (got == 3 && msg[n - 1] == ')') {
        char key[72];
        snprintf(key, sizeof key, "%s\t%s", table, etype);
        if (!sl_has(&c->etypes, key))
            sl_add(&c->etypes, key);
        return 1;
    }
    return 0;
}

/* The grouped notices, one line each: "skipped 18 tables gmss does not
 * read: A, B, ..." and "skipped 16 element types ...: OEF1X CDAMP1, ...;
 * OES1X1 CHEXA, ...". */
static void notices_flush(cli *c)
{
    if (c->tables.n && !c->quiet) {
        emit(c, "gmss: notice: skipped %zu table%s gmss does not read:",
             c->tables.n, c->tables.n == 1 ? "" : "s");
        for (size_t i = 0; i < c->tables.n; i++)
            fprintf(stderr, "%s %s", i ? "," : "", c->tables.v[i]);
        fputc('\n', stderr);
    }
    if (c->etypes.n && !c->quiet) {
        emit(c, "gmss: notice: skipped %zu element type%s gmss does not "
             "read (their results are left out):", c->etypes.n,
             c->etypes.n == 1 ? "" : "s");
        /* by table, in the order the tables came */
        for (size_t i = 0; i < c->etypes.n; i++) {
            const char *t = c->etypes.v[i];
            size_t tl = (size_t)(strchr(t, '\t') - t);
            int first = 1;
            for (size_t j = 0; j < i && first; j++)
                first = strncmp(c->etypes.v[j], t, tl + 1) != 0;
            if (!first)
                continue;
            fprintf(stderr, "%s %.*s", i ? ";" : "", (int)tl, t);
            for (size_t j = i; j < c->etypes.n; j++)
                if (strncmp(c->etypes.v[j], t, tl + 1) == 0)
                    fprintf(stderr, "%s %s", j == i ? "" : ",",
                            c->etypes.v[j] + tl + 1);
        }
        fputc('\n', stderr);
    }
    sl_free(&c->tables);
    sl_free(&c->etypes);
}

static void cli_log(void *user, int level, const char *msg)
{
    cli *c = user;
    msg = clean_msg(msg);
    if (level <= GMSS_LOG_WARNING && level > GMSS_LOG_ERROR) {
        /* on stderr as it comes, and kept for the summary's list */
        c->nwarn++;
        if (c->collect)
            sl_add(&c->warnings, msg);
    }
    if (level == GMSS_LOG_NOTICE) {
        if (c->quiet)
            return;
        if (!c->verbose && notice_grouped(c, msg))
            return;
    }
    if (level > GMSS_LOG_NOTICE && !c->verbose)
        return;
    const char *tag = level <= GMSS_LOG_ERROR     ? "error"
                      : level <= GMSS_LOG_WARNING ? "warning"
                      : level <= GMSS_LOG_NOTICE  ? "notice"
                                                  : "info";
    emit(c, "gmss: %s: %s\n", tag, msg);
}

/* The progress line on a terminal: "gmss run: [#####.....]  52 %  bounds:
 * tuning", redrawn in place. */
static int cli_progress(void *user, const char *stage, double fraction)
{
    cli *c = user;
    if (!c->progress)
        return 0;
    int pm = (int)(1000 * (fraction < 0 ? 0 : fraction > 1 ? 1 : fraction));
    double t = now_s();
    int same = strncmp(stage, c->stage, sizeof c->stage - 1) == 0;
    if (same && c->drawn &&
        (pm / 10 == c->permille / 10 ||
         t - c->last_draw < PROGRESS_MIN_INTERVAL))
        return 0;
    snprintf(c->stage, sizeof c->stage, "%s", stage);
    c->permille = pm;
    c->last_draw = t;
    char bar[PROGRESS_BAR + 1];
    int full = pm * PROGRESS_BAR / 1000;
    for (int k = 0; k < PROGRESS_BAR; k++)
        bar[k] = k < full ? '#' : '.';
    bar[PROGRESS_BAR] = '\0';
    fprintf(stderr, "\r\033[Kgmss %s: [%s] %3d %%  %.40s", c->cmd, bar,
            pm / 10, stage);
    fflush(stderr);
    c->drawn = 1;
    return 0;
}

static void cli_init(cli *c, const char *cmd)
{
    memset(c, 0, sizeof *c);
    c->cmd = cmd;
    c->permille = -1;
}

static void cli_done(cli *c)
{
    progress_clear(c);
    notices_flush(c);
    sl_free(&c->warnings);
}

/* ---- signals (issue #21) ------------------------------------------------------
 * SIGINT, SIGTERM and SIGHUP (unless ignored when gmss started, as under
 * nohup) are caught by a handler that only writes the signal's number to
 * a pipe (async-signal-safe; any thread may take the signal: OpenBLAS
 * starts its threads before main).  A thread of its own reads the pipe,
 * asks the library to remove the running call's temporaries
 * (gmss_session_interrupt: a publication in progress finishes first, so
 * outputs are whole or absent), then ends the process by the same signal
 * with its default action (the shell sees "killed by SIGINT").  SIGXFSZ
 * is ignored, so a write beyond the file-size limit (ulimit -f) fails with
 * EFBIG and is reported as an error naming the file, its temporaries
 * removed, instead of killing the process mid-write.  The library installs
 * no handler: this is the host's business. */

static pthread_mutex_t cli_sig_mu = PTHREAD_MUTEX_INITIALIZER;
static gmss_session *cli_sig_session; /* the session writing files, or NULL */
static int cli_sig_pipe[2] = {-1, -1};

/* The session whose temporaries a signal removes (NULL: none; call it
 * before gmss_session_destroy). */
static void cli_signals_watch(gmss_session *s)
{
    pthread_mutex_lock(&cli_sig_mu);
    cli_sig_session = s;
    pthread_mutex_unlock(&cli_sig_mu);
}

static void cli_on_signal(int sig)
{
    int saved = errno;
    unsigned char b = (unsigned char)sig;
    if (write(cli_sig_pipe[1], &b, 1) != 1) {
        /* the pipe is full: an earlier signal is being handled */
    }
    errno = saved;
}

static void *cli_signal_thread(void *arg)
{
    (void)arg;
    unsigned char b = 0;
    while (read(cli_sig_pipe[0], &b, 1) != 1)
        if (errno != EINTR)
            return NULL;
    int sig = b;
    pthread_mutex_lock(&cli_sig_mu); /* held until the process ends */
    if (cli_sig_session)
        gmss_session_interrupt(cli_sig_session);
    signal(sig, SIG_DFL);
    raise(sig);
    _exit(128 + sig); /* not reached */
}

static void cli_signals_setup(void)
{
    signal(SIGXFSZ, SIG_IGN);
    if (pipe(cli_sig_pipe) != 0)
        return;
    for (int k = 0; k < 2; k++) {
        fcntl(cli_sig_pipe[k], F_SETFD, FD_CLOEXEC);
        fcntl(cli_sig_pipe[k], F_SETFL,
              fcntl(cli_sig_pipe[k], F_GETFL) | (k ? O_NONBLOCK : 0));
    }
    pthread_t t;
    pthread_attr_t at;
    if (pthread_attr_init(&at) != 0)
        return;
    pthread_attr_setdetachstate(&at, PTHREAD_CREATE_DETACHED);
    int ok = pthread_create(&t, &at, cli_signal_thread, NULL) == 0;
    pthread_attr_destroy(&at);
    if (!ok) /* no thread to act: the default actions, unchanged */
        return;
    static const int sigs[3] = {SIGINT, SIGTERM, SIGHUP};
    for (int k = 0; k < 3; k++) {
        struct sigaction old, sa;
        if (sigaction(sigs[k], NULL, &old) != 0 || old.sa_handler == SIG_IGN)
            continue; /* ignored by whoever started gmss: stays so */
        memset(&sa, 0, sizeof sa);
        sa.sa_handler = cli_on_signal;
        sa.sa_flags = SA_RESTART;
        sigfillset(&sa.sa_mask);
        sigaction(sigs[k], &sa, NULL);
    }
}

/* ---- small helpers ------------------------------------------------------- */

static int usage_error(const char *cmd, const char *fmt, const char *arg)
{
    fprintf(stderr, "gmss %s: ", cmd);
    fprintf(stderr, fmt, arg);
    fprintf(stderr, "\nTry 'gmss %s --help'.\n", cmd);
    return EXIT_USAGE;
}

static int input_error(cli *c, gmss_status st)
{
    (void)st;
    progress_clear(c);
    notices_flush(c);
    fprintf(stderr, "gmss %s: error: %s\n", c->cmd,
            clean_msg(gmss_last_error()));
    return EXIT_INPUT;
}

/* Parse a 32-bit integer option value strictly. */
static int parse_i32(const char *s, int32_t *out)
{
    if (!s || !*s)
        return -1;
    errno = 0;
    char *end;
    long v = strtol(s, &end, 10);
    if (errno || *end || v < INT32_MIN || v > INT32_MAX)
        return -1;
    *out = (int32_t)v;
    return 0;
}

/* Parse a finite double option value strictly. */
static int parse_f64(const char *s, double *out)
{
    if (!s || !*s)
        return -1;
    errno = 0;
    char *end;
    double v = strtod(s, &end);
    if (errno || *end || !(v == v) || v > 1e308 || v < -1e308)
        return -1;
    *out = v;
    return 0;
}

/* ---- options ------------------------------------------------------------- */

/* Option codes beyond the short letters. */
enum {
    OPT_JSON = 256, OPT_STRICT, OPT_FORCE, OPT_OUTDIR, OPT_BASENAME,
    OPT_SUBCASE, OPT_CSV, OPT_MODE, OPT_GRID, OPT_VARIANT, OPT_INPUT,
    OPT_OUTPUT, OPT_TYPE, OPT_DAMPING, OPT_Q, OPT_FMIN, OPT_FMAX, OPT_N,
    OPT_OCTAVE, OPT_PAD
};

/* Every command's common options, first in each table. */
#define COMMON_OPTS {"help", no_argument, NULL, 'h'}, \
                    {"version", no_argument, NULL, 'V'}

/* Start getopt_long over a command's argv (argv[0] is the command name). */
static void opts_begin(void)
{
    optind = 0; /* glibc: a full re-initialisation */
    opterr = 0; /* the messages are ours (opt_error) */
}

/* The result of getopt_long that is not one of the command's own options:
 * --help, --version, an unknown option or a missing value.  Returns the
 * exit status, or -1 when opt is none of those. */
static int opt_common(int opt, const char *cmd, char **argv)
{
    const command *c;
    switch (opt) {
    case 'h':
        c = find_command(cmd);
        printf("usage: %s\n\n%s", c->synopsis, c->help);
        return 0;
    case 'V':
        return print_version();
    case ':':
        return usage_error(cmd, "option '%s' needs a value", argv[optind - 1]);
    case '?':
        /* a long option (unknown, ambiguous, or given a value it does not
           take) is named as written; an unknown short one by its letter */
        if (optopt >= OPT_JSON && strchr(argv[optind - 1], '='))
            fprintf(stderr, "gmss %s: option '%.*s' takes no value\n", cmd,
                    (int)strcspn(argv[optind - 1], "="), argv[optind - 1]);
        else if (strncmp(argv[optind - 1], "--", 2) == 0 || optopt <= 0 ||
                 optopt > 127)
            fprintf(stderr, "gmss %s: unknown option '%s'\n", cmd,
                    argv[optind - 1]);
        else
            fprintf(stderr, "gmss %s: unknown option '-%c'\n", cmd, optopt);
        fprintf(stderr, "Try 'gmss %s --help'.\n", cmd);
        return EXIT_USAGE;
    }
    return -1;
}

/* ---- reading a file ------------------------------------------------------- */

/* The subcases with modes of path, as "1, 2, 5" into buf ("" when the file
 * cannot be read or holds none), read again for eigenvalues only and
 * without a subcase selection.  1 when `want` is one of them, 0 when not,
 * -1 when the file could not be read so. */
static int list_subcases(const char *path, int32_t want, char *buf,
                         size_t cap)
{
    buf[0] = '\0';
    int found = -1;
    gmss_session *s;
    if (gmss_session_create(&s))
        return -1;
    gmss_file *f = NULL;
    if (!gmss_session_set_param(s, GMSS_PARAM_READ_SHAPES, 0) &&
        !gmss_session_set_param(s, GMSS_PARAM_READ_ELEMENTS, 0) &&
        !gmss_session_set_param(s, GMSS_PARAM_READ_MATRICES, 0) &&
        !gmss_file_read(s, path, &f)) {
        size_t n = 0, used = 0;
        gmss_file_subcase_count(f, &n);
        found = 0;
        for (size_t i = 0; i < n; i++) {
            int32_t id = 0;
            gmss_file_subcase_id(f, i, &id);
            found |= id == want;
            if (used + 16 < cap)
                used += (size_t)snprintf(buf + used, cap - used, "%s%d",
                                         i ? ", " : "", id);
        }
    }
    gmss_file_destroy(f);
    gmss_session_destroy(s);
    return found;
}

static int no_subcase(const cli *c, const char *path, int32_t subcase,
                      const char *have)
{
    fprintf(stderr, "gmss %s: error: %s has no subcase %d with modes; its "
            "subcases with modes: %s (--subcase N; 0 = the first)\n", c->cmd,
            path, (int)subcase, have);
    return EXIT_INPUT;
}

/* Open a session (notices grouped; inventory: gmss info, which lists what
 * a file holds, also when that is nothing gmss reads) and read path. */
static int open_file(cli *c, const char *path, int32_t subcase, int shapes,
                     int inventory, gmss_session **s, gmss_file **f)
{
    gmss_status st = gmss_session_create(s);
    if (st)
        return input_error(c, st);
    if (!inventory)
        gmss_session_set_log(*s, cli_log, c);
    if ((st = gmss_session_set_param(*s, GMSS_PARAM_READ_SUBCASE, subcase)) ||
        (st = gmss_session_set_param(*s, GMSS_PARAM_READ_SHAPES, shapes)) ||
        (inventory && (st = gmss_session_set_param(
                           *s, GMSS_PARAM_READ_INVENTORY, 1)))) {
        gmss_session_destroy(*s);
        return input_error(c, st);
    }
    st = gmss_file_read(*s, path, f);
    notices_flush(c);
    char have[256];
    if (st) {
        gmss_session_destroy(*s);
        *s = NULL;
        /* name the subcases there are, not only the one that is not */
        if (st == GMSS_E_NOTFOUND && subcase != 0 &&
            list_subcases(path, subcase, have, sizeof have) == 0 && *have)
            return no_subcase(c, path, subcase, have);
        return input_error(c, st);
    }
    /* the selected subcase has no modes, yet the file read (it holds
       matrices or result sets): name the subcases that do */
    size_t nsets = 0;
    if (subcase != 0 && !inventory && !gmss_file_subcase_count(*f, &nsets) &&
        nsets == 0 && list_subcases(path, subcase, have, sizeof have) == 0 &&
        *have) {
        gmss_file_destroy(*f);
        gmss_session_destroy(*s);
        *f = NULL;
        *s = NULL;
        return no_subcase(c, path, subcase, have);
    }
    return 0;
}

/* ---- gmss info ------------------------------------------------------------- */

static const char *kind_name(int32_t kind)
{
    switch (kind) {
    case GMSS_RESULT_FORCE: return "force";
    case GMSS_RESULT_STRESS: return "stress";
    case GMSS_RESULT_STRAIN: return "strain";
    }
    return "result";
}

/* ---- gmss info: result sets (bound cases) ----------------------------------
 * One block per result set: subcase, title, subtitle, label, grid
 * quantities with their point counts, element-result blocks with the
 * number of values that have no bound (NaN). */
static void info_resultsets(const gmss_file *f)
{
    size_t nrs = 0;
    gmss_resultset_count(f, &nrs);
    if (nrs == 0)
        return;
    static const char *const qn[5] = {"?", "displacement", "velocity",
                                      "acceleration", "SPC force"};
    printf("result sets (bound cases): %zu\n", nrs);
    for (size_t i = 0; i < nrs; i++) {
        int32_t sc = 0;
        const char *title = "", *subtitle = "", *label = "";
        size_t ngr = 0, nel = 0;
        gmss_resultset_info(f, i, &sc, &title, &subtitle, &label, &ngr, &nel);
        printf("  subcase %d%s%s%s\n", sc, *title ? " \"" : "", title,
               *title ? "\"" : "");
        if (*subtitle)
            printf("    subtitle: %s\n", subtitle);
        if (*label)
            printf("    label: %s\n", label);
        for (size_t g = 0; g < ngr; g++) {
            int32_t q = 0;
            size_t np = 0;
            gmss_resultset_grid(f, i, g, &q, &np, NULL);
            printf("    %-12s %zu points\n", q >= 1 && q <= 4 ? qn[q] : qn[0],
                   np);
        }
        if (nel)
            printf("    element results: %zu blocks\n", nel);
        for (size_t b = 0; b < nel; b++) {
            const char *table = "", *etype = "";
            int32_t kind = 0, ncomp = 0;
            int64_t nitem = 0;
            const double *v = NULL;
            gmss_resultset_elem(f, i, b, &table, &etype, &kind, &ncomp,
                                &nitem, NULL, NULL, &v);
            long nnan = 0;
            for (int64_t k = 0; v && k < nitem * ncomp; k++)
                nnan += isnan(v[k]) != 0;
            printf("      %-16s %-8s %-6s %lld rows x %d components", table,
                   etype, kind_name(kind), (long long)nitem, ncomp);
            if (nnan)
                printf(", %ld values without a bound (NaN)", nnan);
            printf("\n");
        }
    }
}

static int cmd_info(int argc, char **argv)
{
    static const struct option lo[] = {COMMON_OPTS, {0, 0, 0, 0}};
    opts_begin();
    int opt;
    while ((opt = getopt_long(argc, argv, ":hV", lo, NULL)) != -1) {
        int rc = opt_common(opt, "info", argv);
        if (rc >= 0)
            return rc;
    }
    if (argc - optind != 1)
        return usage_error("info", "%s", "expects exactly one FILE");
    const char *path = argv[optind];
    cli c;
    cli_init(&c, "info");
    gmss_session *s;
    gmss_file *f;
    int rc = open_file(&c, path, 0, 1, 1, &s, &f);
    cli_done(&c);
    if (rc)
        return rc;
    const char *format, *variant;
    int big, word;
    gmss_file_format(f, &format, &variant, &big, &word);
    printf("file: %s\n", path);
    printf("format: %s", format);
    if (variant && *variant)
        printf(" (%s)", variant);
    if (big >= 0)
        printf(", %s-endian", big ? "big" : "little");
    if (word > 0)
        printf(", %d-byte words", word);
    printf("\n");

    size_t nt = 0;
    gmss_file_table_count(f, &nt);
    printf("tables: %zu\n", nt);
    for (size_t i = 0; i < nt; i++) {
        const char *name, *what;
        int64_t off, size;
        gmss_file_table(f, i, &name, &off, &size, &what);
        printf("  %-24s", name);
        if (off >= 0)
            printf(" offset %-10lld", (long long)off);
        if (size >= 0)
            printf(" %10lld bytes", (long long)size);
        if (what && *what)
            printf("  %s", what);
        printf("\n");
    }

    size_t nsub = 0;
    gmss_file_subcase_count(f, &nsub);
    printf("subcases with modes: %zu\n", nsub);
    for (size_t i = 0; i < nsub; i++) {
        int32_t sc;
        gmss_file_subcase_id(f, i, &sc);
        const char *title = "";
        gmss_modes_title(f, sc, &title);
        size_t nm = 0, np = 0, ne = 0;
        gmss_modes_count(f, sc, &nm);
        gmss_points_count(f, sc, &np);
        gmss_elemres_count(f, sc, &ne);
        printf("  subcase %d%s%s%s: %zu modes, %zu points\n", sc,
               *title ? " \"" : "", title, *title ? "\"" : "", nm, np);
        if (nm) {
            double *cyc = malloc(nm * sizeof *cyc);
            if (cyc && !gmss_modes_get(f, sc, nm, NULL, NULL, NULL, cyc, NULL))
                printf("    frequencies: %.6g .. %.6g Hz\n", cyc[0],
                       cyc[nm - 1]);
            free(cyc);
        }
        if (ne)
            printf("    element results: %zu blocks\n", ne);
        for (size_t b = 0; b < ne; b++) {
            const char *table, *etype;
            int32_t kind, ncomp;
            int64_t nitem;
            gmss_elemres_info(f, sc, b, &table, &etype, &kind, &ncomp, &nitem);
            printf("      %-10s %-8s %-6s %lld rows x %d components\n", table,
                   etype, kind_name(kind), (long long)nitem, ncomp);
        }
    }
    /* ---- result sets (bound files gmss writes, static subcases) ---- */
    info_resultsets(f);
    /* ---- end of result sets ---- */
    size_t ng = 0, nmat = 0, nser = 0, nnot = 0;
    gmss_grid_count(f, &ng);
    printf("grids with geometry: %zu\n", ng);
    double mo[36];
    int32_t ref;
    if (gmss_gpwg_get(f, mo, &ref) == GMSS_OK)
        printf("mass properties (OGPWG): reference point %d, mass %.6g\n",
               ref, mo[0]);
    gmss_matrix_count(f, &nmat);
    printf("matrices: %zu\n", nmat);
    for (size_t i = 0; i < nmat; i++) {
        const char *name;
        int32_t nr, nc, form;
        int64_t nnz;
        gmss_matrix_info(f, i, &name, &nr, &nc, &nnz, &form);
        printf("  %-8s %d x %d, %lld stored, form %d\n", name, nr, nc,
               (long long)nnz, form);
    }
    gmss_series_count(f, &nser);
    if (nser)
        printf("tables of numbers: %zu\n", nser);
    for (size_t i = 0; i < nser; i++) {
        const char *name;
        int32_t nr, nc;
        gmss_series_get(f, i, &name, &nr, &nc, NULL);
        printf("  %s: %d rows x %d columns\n", name, nr, nc);
    }
    gmss_file_notice_count(f, &nnot);
    if (nnot)
        printf("notices: %zu\n", nnot);
    for (size_t i = 0; i < nnot; i++) {
        const char *t;
        gmss_file_notice(f, i, &t);
        printf("  %s\n", t);
    }
    gmss_file_destroy(f);
    gmss_session_destroy(s);
    return 0;
}

/* The options of `modes` and `convert`: one flag (flag_opt: --csv or
 * --force), --subcase N (N >= 0), -q/--quiet and the common ones.  Returns
 * -1 when the command goes on (optind at its first operand), else the exit
 * code (--help, --version or a usage error). */
static int opts_flag_subcase(int argc, char **argv, const char *cmd,
                             const struct option *lo, int flag_opt, int *flag,
                             int32_t *subcase, int *quiet)
{
    int opt;
    opts_begin();
    while ((opt = getopt_long(argc, argv, ":hVq", lo, NULL)) != -1) {
        if (opt == flag_opt)
            *flag = 1;
        else if (opt == 'q')
            *quiet = 1;
        else if (opt == OPT_SUBCASE) {
            if (parse_i32(optarg, subcase) || *subcase < 0)
                return usage_error(cmd, "--subcase needs a number >= 0 "
                                   "(got '%s')", optarg);
        } else {
            int rc = opt_common(opt, cmd, argv);
            if (rc >= 0)
                return rc;
        }
    }
    return -1;
}

/* ---- gmss modes ------------------------------------------------------------ */

static int cmd_modes(int argc, char **argv)
{
    static const struct option lo[] = {
        COMMON_OPTS, {"csv", no_argument, NULL, OPT_CSV},
        {"subcase", required_argument, NULL, OPT_SUBCASE},
        {"quiet", no_argument, NULL, 'q'}, {0, 0, 0, 0}};
    int32_t subcase = 0;
    int csv = 0, quiet = 0;
    int orc = opts_flag_subcase(argc, argv, "modes", lo, OPT_CSV, &csv,
                                &subcase, &quiet);
    if (orc >= 0)
        return orc;
    if (optind >= argc)
        return usage_error("modes", "%s", "missing FILE");
    if (argc - optind > 1)
        return usage_error("modes", "unexpected argument '%s'",
                           argv[optind + 1]);
    const char *path = argv[optind];
    cli c;
    cli_init(&c, "modes");
    c.quiet = quiet;
    gmss_session *s;
    gmss_file *f;
    int rc = open_file(&c, path, subcase, 0, 0, &s, &f);
    if (rc) {
        cli_done(&c);
        return rc;
    }
    size_t n = 0;
    gmss_status st = gmss_modes_count(f, subcase, &n);
    int32_t *id = NULL;
    double *ev = NULL, *rad = NULL, *cyc = NULL, *gm = NULL;
    if (!st) {
        id = malloc((n ? n : 1) * sizeof *id);
        ev = malloc((n ? n : 1) * sizeof *ev);
        rad = malloc((n ? n : 1) * sizeof *rad);
        cyc = malloc((n ? n : 1) * sizeof *cyc);
        gm = malloc((n ? n : 1) * sizeof *gm);
        if (!id || !ev || !rad || !cyc || !gm) {
            fprintf(stderr, "gmss modes: out of memory\n");
            rc = EXIT_INPUT;
            goto done;
        }
        st = gmss_modes_get(f, subcase, n, id, ev, rad, cyc, gm);
    }
    if (st) {
        rc = input_error(&c, st);
        goto done;
    }
    if (csv) {
        printf("mode,eigenvalue,radians,cycles,generalized_mass\n");
        for (size_t k = 0; k < n; k++)
            printf("%d,%.17g,%.17g,%.17g,%.17g\n", id[k], ev[k], rad[k],
                   cyc[k], gm[k]);
    } else {
        printf("%6s %24s %24s %24s %24s\n", "mode", "eigenvalue", "radians",
               "cycles", "generalized_mass");
        for (size_t k = 0; k < n; k++)
            printf("%6d %24.16e %24.16e %24.16e %24.16e\n", id[k], ev[k],
                   rad[k], cyc[k], gm[k]);
    }
done:
    free(id);
    free(ev);
    free(rad);
    free(cyc);
    free(gm);
    gmss_file_destroy(f);
    gmss_session_destroy(s);
    cli_done(&c);
    return rc;
}

/* ---- gmss shape ------------------------------------------------------------ */

static int cmd_shape(int argc, char **argv)
{
    static const struct option lo[] = {
        COMMON_OPTS, {"subcase", required_argument, NULL, OPT_SUBCASE},
        {"mode", required_argument, NULL, OPT_MODE},
        {"grid", required_argument, NULL, OPT_GRID},
        {"quiet", no_argument, NULL, 'q'}, {0, 0, 0, 0}};
    int32_t subcase = 0, mode = 0, grid = 0;
    int have_mode = 0, have_grid = 0, quiet = 0, opt, idx = -1;
    opts_begin();
    while ((opt = getopt_long(argc, argv, ":hVq", lo, &idx)) != -1) {
        int32_t *slot = opt == OPT_SUBCASE ? &subcase
                        : opt == OPT_MODE  ? &mode
                        : opt == OPT_GRID  ? &grid
                                           : NULL;
        if (slot) {
            if (parse_i32(optarg, slot)) {
                char m[96];
                snprintf(m, sizeof m, "--%s needs an integer (got '%s')",
                         idx >= 0 ? lo[idx].name : "?", optarg);
                return usage_error("shape", "%s", m);
            }
            have_mode |= opt == OPT_MODE;
            have_grid |= opt == OPT_GRID;
        } else if (opt == 'q')
            quiet = 1;
        else {
            int rc = opt_common(opt, "shape", argv);
            if (rc >= 0)
                return rc;
        }
    }
    if (argc - optind > 1)
        return usage_error("shape", "unexpected argument '%s'",
                           argv[optind + 1]);
    if (optind >= argc || !have_mode || !have_grid)
        return usage_error("shape", "%s", "needs FILE --mode M --grid G");
    const char *path = argv[optind];
    cli c;
    cli_init(&c, "shape");
    c.quiet = quiet;
    gmss_session *s;
    gmss_file *f;
    int rc = open_file(&c, path, subcase, 1, 0, &s, &f);
    if (rc) {
        cli_done(&c);
        return rc;
    }
    double v[6];
    gmss_status st = gmss_shape_get(f, subcase, mode, grid, v);
    if (st)
        rc = input_error(&c, st);
    else {
        static const char *const names[6] = {"T1", "T2", "T3",
                                             "R1", "R2", "R3"};
        for (int k = 0; k < 6; k++)
            printf("%s %.17g\n", names[k], v[k]);
    }
    gmss_file_destroy(f);
    gmss_session_destroy(s);
    cli_done(&c);
    return rc;
}

/* ---- the run summary, for people ------------------------------------------ */

static double jnum(const json_t *o, const char *key)
{
    const json_t *v = json_object_get(o, key);
    return json_is_number(v) ? json_number_value(v) : NAN;
}

static const char *jstr(const json_t *o, const char *key)
{
    const char *s = json_string_value(json_object_get(o, key));
    return s ? s : "";
}

/* One row of the verification table: quantity, items, below 1, min,
 * median, max of one verify entry (q_s: the case itself, "modes"; the
 * others: "items"); the case column only on its first row. */
static void print_ratio(const char *casename, const char *what,
                        const json_t *o, const char *nkey)
{
    if (!json_is_object(o))
        return;
    double n = jnum(o, nkey);
    if (!(n > 0))
        return;
    double below = jnum(o, "below_1");
    printf("      %-34s %-20s %6.0f %7.0f%s %9.3g %9.3g %9.3g\n", casename,
           what, n, below, below > 0 ? "!" : " ", jnum(o, "min"),
           jnum(o, "median"), jnum(o, "max"));
}

/* Short summary of a run from its JSON summary: what was read, the
 * recovery, per event and bound case the governing (largest) spacecraft
 * modal bound, the verification ratios, the warnings, the files written. */
static void print_summary(const cli *c, const char *summary)
{
    json_error_t je;
    json_t *r = json_loads(summary, 0, &je);
    if (!r) {
        fprintf(stderr, "gmss %s: the run summary is not valid JSON (%s, "
                "column %d): a bug in gmss; --json prints it as it is\n",
                c->cmd, je.text, je.column);
        return;
    }
    printf("gmss %s: %s", c->cmd, jstr(r, "job"));
    if (*jstr(r, "title"))
        printf(": %s", jstr(r, "title"));
    printf("\n");
    printf("  read      composite %.0f modes, dummy %.0f modes (rigid mass "
           "%.6g)", jnum(r, "composite_modes"), jnum(r, "dummy_modes"),
           jnum(r, "dummy_mass"));
    const json_t *sc = json_object_get(r, "spacecraft");
    if (json_is_object(sc))
        printf(",\n            new spacecraft %.0f modes, %.0f points, %.0f "
               "element-result block(s) (mass %.6g)", jnum(sc, "modes"),
               jnum(sc, "points"), jnum(sc, "element_blocks"),
               jnum(sc, "mass"));
    printf("\n");
    const json_t *rec = json_object_get(r, "recovery");
    if (json_is_object(rec))
        printf("  recovery  %.0f LV modes (M0 = %s); %.0f roots, spurious "
               "%.0f complex, %.0f null-mass, %.0f paired; |V'MV - I| "
               "%.2g\n", jnum(rec, "lv_modes"), jstr(rec, "m0"),
               jnum(rec, "roots"), jnum(rec, "spurious_complex"),
               jnum(rec, "spurious_null_mass"), jnum(rec, "spurious_paired"),
               jnum(rec, "ortho_mass"));
    const json_t *ref = json_object_get(r, "reference");
    if (json_is_object(ref))
        printf("  reference %.0f elastic LV + M0 frequencies vs the direct "
               "eigen-solution: largest relative error %.3g\n",
               jnum(ref, "elastic_modes"), jnum(ref, "max_rel_freq_error"));
    const json_t *evs = json_object_get(r, "events");
    for (size_t i = 0; i < json_array_size(evs); i++) {
        const json_t *ev = json_array_get(evs, i);
        const json_t *acc = json_object_get(ev, "accelerations");
        printf("  event %s: %.0f samples, dt %.6g s (%s route), largest "
               "|Qdd| %.4g\n", jstr(ev, "event"), jnum(acc, "samples"),
               jnum(acc, "dt"), jstr(acc, "route"), jnum(acc, "max_abs"));
        const json_t *srs = json_object_get(ev, "srs");
        if (json_is_object(srs)) {
            printf("    v0 spectra: %.0f elastic + %.0f rigid LV modes, "
                   "damping %.4g, %.0f points; largest A_peak %.6g\n",
                   jnum(srs, "elastic"), jnum(srs, "rigid"),
                   jnum(srs, "damping"), jnum(srs, "points"),
                   jnum(srs, "max_A_peak"));
            printf("  SRS curves (mode,freq_hz,pseudo_acc): %s\n",
                   jstr(srs, "srs_curves"));
            printf("  v0 per LV mode: %s\n", jstr(srs, "srs_v0"));
        }
        const json_t *cases = json_object_get(ev, "cases");
        if (json_array_size(cases))
            printf("    bound cases (form, LV / SC combination, tuning): "
                   "largest spacecraft modal bound Q_s\n");
        for (size_t k = 0; k < json_array_size(cases); k++) {
            const json_t *cs = json_array_get(cases, k);
            const json_t *qs = json_object_get(cs, "Q_s");
            size_t arg = 0;
            for (size_t q = 1; q < json_array_size(qs); q++)
                if (json_number_value(json_array_get(qs, q)) >
                    json_number_value(json_array_get(qs, arg)))
                    arg = q;
            printf("      %-12s LV %-7s SC %-4s %-7s max Q_s %-11.6g "
                   "(spacecraft mode %zu of %zu)", jstr(cs, "form"),
                   jstr(cs, "lv"), jstr(cs, "sc"), jstr(cs, "tuning"),
                   jnum(cs, "max_Q_s"), arg + 1, json_array_size(qs));
            if (strcmp(jstr(cs, "tuning"), "none") != 0)
                printf(" alpha %.4g", jnum(cs, "alpha"));
            printf("\n");
        }
        const json_t *vf = json_object_get(ev, "verify");
        const json_t *vc = json_object_get(vf, "cases");
        size_t ngrid = json_array_size(json_object_get(
            json_object_get(json_object_get(r, "recovery"), "interface"),
            "grids"));
        if (json_array_size(vc))
            printf("    verification: bound / exact coupled transient peak "
                   "(! = items below 1: not bounds; every item in "
                   "BASENAME_%s_verify.csv)\n"
                   "      %-34s %-20s %6s %8s %9s %9s %9s\n", jstr(ev, "event"),
                   "case (form / LV / SC / tuning)", "quantity", "items",
                   "below 1", "min", "median", "max");
        for (size_t k = 0; k < json_array_size(vc); k++) {
            const json_t *cs = json_array_get(vc, k);
            char nm[96];
            snprintf(nm, sizeof nm, "%s / %s / %s / %s", jstr(cs, "form"),
                     jstr(cs, "lv"), jstr(cs, "sc"), jstr(cs, "tuning"));
            print_ratio(nm, "modal q_s", cs, "modes");
            print_ratio("", "q_s (>= 0.5 % mass)",
                        json_object_get(cs, "q_s_massive"), "modes");
            print_ratio("", "member loads", json_object_get(cs, "members"),
                        "items");
            print_ratio("", "displacements",
                        json_object_get(cs, "displacements"), "items");
            print_ratio("", "accelerations",
                        json_object_get(cs, "accelerations"), "items");
            /* issue 16/17: the interface force (one grid) or its resultant
               about interface_resultant_grid (several grids), with the
               worst component's bound and exact coupled peak */
            const json_t *vi = json_object_get(cs, "interface_force");
            print_ratio("", ngrid > 1 ? "interface resultant"
                                      : "interface force", vi, "items");
            const json_t *w0 = json_array_get(json_object_get(vi, "worst"), 0);
            if (jnum(vi, "items") > 0 && json_is_object(w0))
                printf("      %-34s   worst: %s: bound %.6g, exact %.6g\n",
                       "", jstr(w0, "item"), jnum(w0, "bound"),
                       jnum(w0, "peak"));
        }
    }
    if (c->warnings.n && isatty(STDOUT_FILENO) && isatty(STDERR_FILENO))
        /* both on the terminal: they are on the screen already */
        printf("  warnings  %zu (above)\n", c->warnings.n);
    else if (c->warnings.n) {
        printf("  warnings  %zu\n", c->warnings.n);
        for (size_t i = 0; i < c->warnings.n; i++)
            printf("    - %s\n", c->warnings.v[i]);
    } else
        printf("  warnings  none\n");
    const json_t *wr = json_object_get(r, "written");
    if (json_array_size(wr)) {
        printf("  written   %zu files\n", json_array_size(wr));
        for (size_t i = 0; i < json_array_size(wr); i++)
            printf("    %s\n", json_string_value(json_array_get(wr, i)));
    }
    json_decref(r);
}

/* ---- gmss run / verify / recover / bound / srs JOB ------------------------- */

/* Session for a run: log through c (every line with --verbose), progress
 * on a terminal. */
static gmss_session *run_session(cli *c)
{
    gmss_session *s;
    if (gmss_session_create(&s))
        return NULL;
    gmss_session_set_log(s, cli_log, c);
    gmss_session_set_param(s, GMSS_PARAM_LOG_LEVEL, GMSS_LOG_INFO);
    /* the line is redrawn in place: only on a terminal, and not among the
       lines of --verbose (the callback is installed in any case: it is
       also where a run can be stopped) */
    c->progress = isatty(STDERR_FILENO) && !c->verbose;
    gmss_session_set_progress(s, cli_progress, c);
    cli_signals_watch(s);
    return s;
}

/* The end of a run: the summary (JSON or for people), the warnings, and
 * the exit status (--strict: EXIT_WARNINGS when there were warnings). */
static int run_finish(cli *c, gmss_status st, const char *summary, int json,
                      int strict)
{
    progress_clear(c);
    notices_flush(c);
    int rc = 0;
    if (st) {
        rc = input_error(c, st);
        if (strstr(gmss_last_error(), "force = yes"))
            fprintf(stderr, "gmss %s: --force replaces existing outputs "
                    "without editing the job\n", c->cmd);
    }
    if (json && summary)
        printf("%s\n", summary);
    else if (!st && summary)
        print_summary(c, summary);
    if (!st && strict && c->nwarn > 0) {
        fprintf(stderr, "gmss %s: %d warning%s and --strict: exit status "
                "%d\n", c->cmd, c->nwarn, c->nwarn == 1 ? "" : "s",
                EXIT_WARNINGS);
        rc = EXIT_WARNINGS;
    }
    return rc;
}

static int run_or_verify(int argc, char **argv, int verify, int stop,
                         const char *cmd)
{
    static const struct option lo[] = {
        COMMON_OPTS, {"json", no_argument, NULL, OPT_JSON},
        {"verbose", no_argument, NULL, 'v'}, {"quiet", no_argument, NULL, 'q'},
        {"strict", no_argument, NULL, OPT_STRICT},
        {"force", no_argument, NULL, OPT_FORCE},
        {"outdir", required_argument, NULL, OPT_OUTDIR},
        {"basename", required_argument, NULL, OPT_BASENAME}, {0, 0, 0, 0}};
    int json = 0, verbose = 0, quiet = 0, strict = 0, force = -1, opt;
    const char *outdir = NULL, *basename = NULL;
    opts_begin();
    while ((opt = getopt_long(argc, argv, ":hVvq", lo, NULL)) != -1) {
        switch (opt) {
        case OPT_JSON: json = 1; break;
        case 'v': verbose = 1; break;
        case 'q': quiet = 1; break;
        case OPT_STRICT: strict = 1; break;
        case OPT_FORCE: force = 1; break;
        case OPT_OUTDIR:
            if (!*optarg)
                return usage_error(cmd, "%s", "--outdir needs a directory");
            outdir = optarg;
            break;
        case OPT_BASENAME:
            if (!*optarg || strchr(optarg, '/'))
                return usage_error(cmd, "--basename '%s' must be a plain "
                                   "file name (no '/')", optarg);
            basename = optarg;
            break;
        default: {
            int rc = opt_common(opt, cmd, argv);
            if (rc >= 0)
                return rc;
        }
        }
    }
    if (optind >= argc)
        return usage_error(cmd, "%s", "missing JOB file");
    if (argc - optind > 1)
        return usage_error(cmd, "unexpected argument '%s'", argv[optind + 1]);
    const char *job = argv[optind];
    cli c;
    cli_init(&c, cmd);
    c.verbose = verbose;
    c.quiet = quiet;
    c.collect = !json; /* listed in the summary too */
    gmss_session *s = run_session(&c);
    if (!s)
        return input_error(&c, GMSS_E_NOMEM);
    gmss_status st = GMSS_OK;
    if (outdir || basename || force >= 0)
        st = gmss_session_set_outputs(s, outdir, basename, force);
    if (!st)
        st = gmss_session_set_param(s, GMSS_PARAM_VERIFY, verify);
    if (!st)
        st = gmss_session_set_param(s, GMSS_PARAM_RUN_STOP, stop);
    const char *summary = NULL;
    if (!st)
        st = gmss_run_job(s, job, &summary);
    cli_signals_watch(NULL);
    int rc = run_finish(&c, st, summary, json, strict);
    gmss_session_destroy(s);
    cli_done(&c);
    return rc;
}

static int cmd_run(int argc, char **argv)
{
    return run_or_verify(argc, argv, 0, GMSS_RUN_ALL, "run");
}

static int cmd_verify(int argc, char **argv)
{
    return run_or_verify(argc, argv, 1, GMSS_RUN_ALL, "verify");
}

static int cmd_recover(int argc, char **argv)
{
    return run_or_verify(argc, argv, 0, GMSS_RUN_RECOVERY, "recover");
}

static int cmd_bound(int argc, char **argv)
{
    return run_or_verify(argc, argv, 0, GMSS_RUN_BOUNDS, "bound");
}

/* ---- gmss srs ---------------------------------------------------------------- */

/* gmss srs --input HIST.csv ... --output OUT.csv: the standalone form. */
static int srs_standalone(int argc, char **argv)
{
    static const struct option lo[] = {
        COMMON_OPTS, {"input", required_argument, NULL, OPT_INPUT},
        {"output", required_argument, NULL, OPT_OUTPUT},
        {"type", required_argument, NULL, OPT_TYPE},
        {"damping", required_argument, NULL, OPT_DAMPING},
        {"q", required_argument, NULL, OPT_Q},
        {"fmin", required_argument, NULL, OPT_FMIN},
        {"fmax", required_argument, NULL, OPT_FMAX},
        {"n", required_argument, NULL, OPT_N},
        {"octave", required_argument, NULL, OPT_OCTAVE},
        {"pad", no_argument, NULL, OPT_PAD},
        {"force", no_argument, NULL, OPT_FORCE},
        {"verbose", no_argument, NULL, 'v'}, {"quiet", no_argument, NULL, 'q'},
        {0, 0, 0, 0}};
    const char *in = NULL, *out = NULL;
    gmss_srs_spec sp;
    memset(&sp, 0, sizeof sp);
    sp.struct_size = sizeof sp;
    sp.type = GMSS_SRS_PSEUDO;
    sp.damping = 0.05;
    int have_z = 0, have_q = 0, have_n = 0, have_oct = 0, have_lo = 0,
        have_hi = 0, verbose = 0, quiet = 0, opt;
    opts_begin();
    while ((opt = getopt_long(argc, argv, ":hVvq", lo, NULL)) != -1) {
        const char *v = optarg;
        double x;
        int32_t n;
        switch (opt) {
        case OPT_PAD: sp.pad = 1; break;
        case OPT_FORCE: sp.force = 1; break;
        case 'v': verbose = 1; break;
        case 'q': quiet = 1; break;
        case OPT_INPUT:
        case OPT_OUTPUT:
            if (!*v)
                return usage_error("srs", "%s needs a file name",
                                   opt == OPT_INPUT ? "--input" : "--output");
            if (opt == OPT_INPUT)
                in = v;
            else
                out = v;
            break;
        case OPT_TYPE:
            if (strcmp(v, "pseudo") == 0)
                sp.type = GMSS_SRS_PSEUDO;
            else if (strcmp(v, "abs") == 0)
                sp.type = GMSS_SRS_ABSACC;
            else if (strcmp(v, "rel") == 0)
                sp.type = GMSS_SRS_RELDISP;
            else
                return usage_error("srs", "--type needs pseudo, abs or rel "
                                   "(got '%s')", v);
            break;
        case OPT_DAMPING:
            if (parse_f64(v, &x))
                return usage_error("srs", "--damping needs a number (got "
                                   "'%s')", v);
            if (!(x >= 0 && x < 1))
                return usage_error("srs", "--damping %s is outside [0, 1)",
                                   v);
            sp.damping = x, have_z = 1;
            break;
        case OPT_Q:
            if (parse_f64(v, &x))
                return usage_error("srs", "--q needs a number (got '%s')", v);
            if (!(x > 0.5))
                return usage_error("srs", "--q %s must be above 0.5 (damping "
                                   "below critical)", v);
            sp.damping = 0.5 / x, have_q = 1;
            break;
        case OPT_FMIN:
        case OPT_FMAX:
            if (parse_f64(v, &x))
                return usage_error("srs", "%s needs a number",
                                   opt == OPT_FMIN ? "--fmin" : "--fmax");
            if (opt == OPT_FMIN)
                sp.fmin_hz = x, have_lo = 1;
            else
                sp.fmax_hz = x, have_hi = 1;
            break;
        case OPT_N:
        case OPT_OCTAVE:
            if (parse_i32(v, &n) || n < 1)
                return usage_error("srs", "%s needs an integer >= 1",
                                   opt == OPT_N ? "--n" : "--octave");
            if (opt == OPT_N)
                sp.npoints = n, have_n = 1;
            else
                sp.octave = n, have_oct = 1;
            break;
        default: {
            int rc = opt_common(opt, "srs", argv);
            if (rc >= 0)
                return rc;
        }
        }
    }
    if (optind < argc)
        return usage_error("srs", "unexpected argument '%s' (the standalone "
                           "form takes --input and --output)", argv[optind]);
    if (!in || !out)
        return usage_error("srs", "%s", "the standalone form needs --input "
                           "HIST.csv and --output OUT.csv");
    if (have_z && have_q)
        return usage_error("srs", "%s", "give --damping or --q, not both");
    if (have_n && have_oct)
        return usage_error("srs", "%s", "give --n or --octave, not both");
    if (!have_lo || !have_hi)
        return usage_error("srs", "%s", "needs --fmin F and --fmax F (Hz)");
    if (!have_n && !have_oct)
        sp.octave = 6;
    cli c;
    cli_init(&c, "srs");
    c.verbose = verbose;
    c.quiet = quiet;
    gmss_session *s;
    gmss_status st = gmss_session_create(&s);
    if (st)
        return input_error(&c, st);
    gmss_session_set_log(s, cli_log, &c);
    gmss_session_set_param(s, GMSS_PARAM_LOG_LEVEL, GMSS_LOG_INFO);
    cli_signals_watch(s);
    st = gmss_srs_csv(s, in, out, &sp);
    cli_signals_watch(NULL);
    gmss_session_destroy(s);
    int rc = st ? input_error(&c, st) : 0;
    cli_done(&c);
    if (!st)
        printf("gmss srs: %s -> %s\n", in, out);
    return rc;
}

static int cmd_srs(int argc, char **argv)
{
    /* --input (also --input=FILE, or an abbreviation getopt_long would
       take) selects the standalone form */
    for (int i = 1; i < argc && strcmp(argv[i], "--") != 0; i++)
        if (strncmp(argv[i], "--in", 4) == 0 &&
            strncmp("--input", argv[i], strcspn(argv[i], "=")) == 0)
            return srs_standalone(argc, argv);
    return run_or_verify(argc, argv, 0, GMSS_RUN_SRS, "srs");
}

/* ---- gmss convert ------------------------------------------------------------ */

static int cmd_convert(int argc, char **argv)
{
    static const struct option lo[] = {
        COMMON_OPTS, {"force", no_argument, NULL, OPT_FORCE},
        {"subcase", required_argument, NULL, OPT_SUBCASE},
        {"quiet", no_argument, NULL, 'q'}, {0, 0, 0, 0}};
    int force = 0, quiet = 0;
    int32_t subcase = 0;
    int orc = opts_flag_subcase(argc, argv, "convert", lo, OPT_FORCE, &force,
                                &subcase, &quiet);
    if (orc >= 0)
        return orc;
    if (argc - optind < 2)
        return usage_error("convert", "%s", "needs IN and OUT");
    if (argc - optind > 2)
        return usage_error("convert", "unexpected argument '%s'",
                           argv[optind + 2]);
    const char *in = argv[optind], *out = argv[optind + 1];
    cli c;
    cli_init(&c, "convert");
    c.quiet = quiet;
    /* said here in the command's terms (the library checks it again,
       atomically, when it puts the file in place) */
    struct stat sb;
    if (!force && strcmp(in, out) != 0 && stat(out, &sb) == 0) {
        fprintf(stderr, "gmss convert: error: %s exists (--force replaces "
                "it)\n", out);
        return EXIT_INPUT;
    }
    gmss_session *s;
    gmss_status st = gmss_session_create(&s);
    if (st)
        return input_error(&c, st);
    gmss_session_set_log(s, cli_log, &c);
    gmss_session_set_param(s, GMSS_PARAM_READ_SUBCASE, subcase);
    cli_signals_watch(s);
    st = gmss_convert(s, in, out, force);
    cli_signals_watch(NULL);
    gmss_session_destroy(s);
    int rc = 0;
    if (st) {
        rc = input_error(&c, st);
        if (strstr(gmss_last_error(), "force"))
            fprintf(stderr, "gmss convert: --force replaces an existing "
                    "OUT\n");
    }
    cli_done(&c);
    if (!st)
        printf("gmss convert: %s -> %s\n", in, out);
    return rc;
}

/* ---- gmss demo --------------------------------------------------------------- */

static int cmd_demo(int argc, char **argv)
{
    static const struct option lo[] = {
        COMMON_OPTS, {"json", no_argument, NULL, OPT_JSON},
        {"verbose", no_argument, NULL, 'v'}, {"quiet", no_argument, NULL, 'q'},
        {"strict", no_argument, NULL, OPT_STRICT},
        {"variant", required_argument, NULL, OPT_VARIANT}, {0, 0, 0, 0}};
    const char *dir = "gmss-demo";
    int json = 0, verbose = 0, quiet = 0, strict = 0, variant = 0, opt;
    opts_begin();
    while ((opt = getopt_long(argc, argv, ":hVvq", lo, NULL)) != -1) {
        switch (opt) {
        case OPT_JSON: json = 1; break;
        case 'v': verbose = 1; break;
        case 'q': quiet = 1; break;
        case OPT_STRICT: strict = 1; break;
        case OPT_VARIANT: {
            static const char *const vn[] = {"default", "heavy", "tuned",
                                             "cutoff", "offset", "inertia",
                                             "resonant", "truncated",
                                             "multipoint"};
            variant = -1;
            for (int k = 0; k < (int)(sizeof vn / sizeof vn[0]); k++)
                if (strcmp(optarg, vn[k]) == 0)
                    variant = k;
            if (variant < 0)
                return usage_error("demo", "--variant '%s': use default, "
                                   "heavy, tuned, cutoff, offset, inertia, "
                                   "resonant, truncated or multipoint",
                                   optarg);
            break;
        }
        default: {
            int rc = opt_common(opt, "demo", argv);
            if (rc >= 0)
                return rc;
        }
        }
    }
    if (argc - optind > 1)
        return usage_error("demo", "unexpected argument '%s'",
                           argv[optind + 1]);
    if (optind < argc)
        dir = argv[optind];
    struct stat sb;
    if (stat(dir, &sb) != 0) {
        if (mkdir(dir, 0777) != 0) {
            fprintf(stderr, "gmss demo: error: cannot create directory %s: "
                    "%s\n", dir, strerror(errno));
            return EXIT_INPUT;
        }
    } else if (!S_ISDIR(sb.st_mode)) {
        fprintf(stderr, "gmss demo: error: %s exists and is not a "
                "directory\n", dir);
        return EXIT_INPUT;
    }
    cli c;
    cli_init(&c, "demo");
    c.verbose = verbose;
    c.quiet = quiet;
    c.collect = !json;
    gmss_session *s = run_session(&c);
    if (!s)
        return input_error(&c, GMSS_E_NOMEM);
    const char *summary = NULL;
    gmss_status st = gmss_session_set_param(s, GMSS_PARAM_SAMPLE_VARIANT,
                                            variant);
    if (!st)
        st = gmss_demo(s, dir, &summary);
    int rc = run_finish(&c, st, summary, json, strict);
    if (!st && !json) {
        printf("  sample    the problem and its job in %s/ (samples/"
               "README.md); 'gmss run %s/sample.ini' runs the job again\n",
               dir, dir);
        printf("  (--json prints the run summary as JSON)\n");
    }
    cli_signals_watch(NULL);
    gmss_session_destroy(s);
    cli_done(&c);
    return rc;
}

/* ---- gmss help / --version -------------------------------------------------- */

static int cmd_help(int argc, char **argv);

static const command commands_[] = {
    {"info", "gmss info FILE",
     "Show what a result file holds: format, endianness, word size, every\n"
     "table or dataset with its byte offset, subcases, modes, points,\n"
     "element result types, grids, mass properties, matrices and any\n"
     "notices (element types the reader skipped).  An OP2 holding nothing\n"
     "gmss reads (a transient or frequency-response run) is listed too,\n"
     "with exit status 0; the other commands refuse it.\n",
     cmd_info},
    {"modes", "gmss modes FILE [--subcase N] [--csv] [--quiet]",
     "List the modes of a subcase (default: the first), one row per mode:\n"
     "mode, eigenvalue (rad/s)^2, radians (rad/s), cycles (Hz), generalized\n"
     "mass (nan when the file carries none).  --csv prints\n"
     "'mode,eigenvalue,radians,cycles,generalized_mass' rows, full precision.\n"
     "A --subcase the file does not hold is an error listing the subcases it\n"
     "holds.  The reader's notices (tables and element types it does not\n"
     "read) come as one line each on stderr; --quiet drops them.\n",
     cmd_modes},
    {"shape", "gmss shape FILE --mode M --grid G [--subcase N] [--quiet]",
     "Print the six components T1 T2 T3 R1 R2 R3 of grid G in mode M, full\n"
     "precision, in the grid's output coordinate system, as the file\n"
     "stores them (no renormalisation).\n",
     cmd_shape},
    {"convert", "gmss convert IN OUT [--subcase N] [--force] [--quiet]",
     "Convert the mode sets of IN (OP2, HDF5, punch ...) to OUT, whose\n"
     "extension names the format: .op2, .h5 or .pch.  A file of result\n"
     "sets (the bounds gmss run writes) converts its result sets: one\n"
     "subcase per bound case, titles kept; from HDF5 into OP2 or punch the\n"
     "plate-stress angle / principal / von Mises components (no bound) are\n"
     "NaN, and the /GMSS arrays of a run's HDF5 are not carried.  A file\n"
     "with both converts its mode sets.  OUT is replaced only with --force;\n"
     "IN is never modified.\n",
     cmd_convert},
    {"run", "gmss run JOB.ini [--json] [--verbose] [--quiet] [--strict]\n"
            "           [--force] [--outdir DIR] [--basename NAME]",
     "Run the analysis a job file describes (doc/job-file.md): Appendix C\n"
     "recovery, modal accelerations, bounds, and the OP2 / HDF5 result sets\n"
     "and HTML report it asks for.  On stdout a short summary: what was\n"
     "read, the recovery, per event and bound case the largest spacecraft\n"
     "modal bound Q_s, every warning, the files written.  Warnings also go\n"
     "to stderr as they come (the summary then says 'above' when both are\n"
     "the terminal).  On a terminal a progress line on stderr (not when\n"
     "stderr is a file or a pipe).\n"
     "  --json      the run summary as JSON on stdout instead (also when the\n"
     "              run fails part way)\n"
     "  --verbose   every log line (the effective job with every default\n"
     "              marked, the root table), no progress line\n"
     "  --quiet     no notices (skipped tables and element types)\n"
     "  --strict    exit status 3 when the run succeeded with warnings\n"
     "  --force     replace existing outputs ([outputs] force = yes)\n"
     "  --outdir DIR     write into DIR ([outputs] dir; relative to the\n"
     "                   working directory, which must exist)\n"
     "  --basename NAME  name the outputs NAME.* ([outputs] basename)\n"
     "Exit 1 with the file and line named on bad input, 3 with --strict\n"
     "and warnings.\n",
     cmd_run},
    {"recover", "gmss recover JOB.ini [--json] [--verbose] [options of run]",
     "Only the first stage of the job: the Appendix C recovery of the LV\n"
     "modes loaded by the retained mass and their modal accelerations,\n"
     "written as BASENAME_recovered_modes.csv and BASENAME_EVENT_qddot.csv.\n"
     "--verbose prints the root table (every root, its g, class and reason).\n"
     "Takes the options of 'gmss run'.\n",
     cmd_recover},
    {"bound", "gmss bound JOB.ini [--json] [--verbose] [options of run]",
     "The job through the bounds (v0, pair bounds, tuning, combinations,\n"
     "member/grid bounds), reported in the summary (--json), without writing\n"
     "the result files or the report.  Takes the options of 'gmss run'.\n",
     cmd_bound},
    {"srs", "gmss srs JOB.ini [--json] [--verbose] [options of run]\n"
     "  gmss srs --input HIST.csv [--type pseudo|abs|rel] [--damping Z | --q Q]\n"
     "           [--fmin F --fmax F (--n N | --octave K)] [--pad] [--force]\n"
     "           --output OUT.csv",
     "JOB form: the recovery and modal accelerations (as 'gmss recover'),\n"
     "then the shock spectra of the recovered modal accelerations Qdd_l that\n"
     "give v0 (method sections 3 and 4), and stop.  Per event it writes\n"
     "BASENAME_EVENT_srs.csv: columns mode, freq_hz, pseudo_acc, the SRS of\n"
     "every elastic LV mode over [Omega_l/2, 2 Omega_l] ([srs] points log\n"
     "points, [srs] damping), and BASENAME_EVENT_v0.csv: one row per LV mode,\n"
     "columns mode, freq_hz, rigid, one_plus_M_l, omega1_hz, xi1,\n"
     "srs_damping, A_peak, f_peak_hz (the refined peak), omega1_v0, v0\n"
     "(omega1 v0 = e (xi1 + xi) A_peak [R-29]; rigid modes: no v0,\n"
     "omega1_v0 = max|Qdd_l|).  The files are named on stdout.  Takes the\n"
     "options of 'gmss run'.\n"
     "\n"
     "Standalone form (--input): the SRS of every column of a time-history\n"
     "CSV (first column 'time', uniform step; doc/formats-text.md), written\n"
     "to OUT.csv: header freq_hz,NAME2,..., one row per frequency.\n"
     "  --type     pseudo (w^2 max|z|, default), abs (max|z''+u''|) or rel\n"
     "             (max|z|)\n"
     "  --damping  critical damping ratio (default 0.05); --q Q = 1/(2 Z)\n"
     "  --fmin, --fmax  frequency range, Hz (required)\n"
     "  --n N      N log-spaced frequencies, fmin and fmax included; or\n"
     "  --octave K fmin 2^(k/K) up to fmax (default: --octave 6)\n"
     "  --pad      append zeros for one period of fmin (residual peak)\n"
     "  --force    replace an existing OUT.csv (written atomically)\n"
     "Exit 1 naming the file, line and column of a NaN, a ragged row, a\n"
     "missing column or a non-uniform time step.\n",
     cmd_srs},
    {"verify", "gmss verify JOB.ini [--json] [--verbose] [--strict] [options "
               "of run]",
     "Run the job as 'gmss run' does, then integrate the exact coupled\n"
     "transient of the new spacecraft on the recovered LV under the same\n"
     "forcing (method section 9) and report, for every bound case, bound /\n"
     "transient peak of each spacecraft modal coordinate, member-load\n"
     "component, grid displacement and (relative) acceleration: min, median,\n"
     "max, how many fall below 1, and the 20 worst items of each (the 20 in\n"
     "--json).  Takes the options of 'gmss run'; --strict: exit status 3\n"
     "when it succeeded with warnings.\n",
     cmd_verify},
    {"demo", "gmss demo [DIR] [--variant default|heavy|tuned|cutoff|offset|"
             "inertia|resonant|truncated|multipoint] [--json] [--verbose] [--quiet] [--strict]",
     "Write the built-in sample problem (a launch vehicle stick model with a\n"
     "dummy and a new spacecraft, generated from physics) and its job file\n"
     "into DIR (default ./gmss-demo, created if absent), then run the job:\n"
     "recovery, modal accelerations, bounds, OP2/HDF5 result sets and the\n"
     "HTML report, compared with the sample's direct eigen-solution and its\n"
     "exact coupled transient.  --json prints the run summary as JSON;\n"
     "--verbose prints every log line (root table, effective job ...).\n"
     "--variant heavy: the new spacecraft's mass (and stiffness) scaled to\n"
     "a mass ratio ||M_ii||/||M_RR|| of 0.1; --variant tuned: its main axial\n"
     "mode 1 % above the LV + M0 mode the thrust drives\n"
     "(doc/conservatism.md); --variant cutoff: an engine cut-off event that\n"
     "starts from the steady-thrust equilibrium, not at rest; --variant\n"
     "truncated: only the lowest 20 % of the new spacecraft's modes are\n"
     "delivered (its rigid mass and LTM run complete: truncation\n"
     "corrections, doc/bounds.md); --variant multipoint: a 3-D frame LV and\n"
     "spacecraft joined at 4 interface grids (interface_grids, n_i 24),\n"
     "with the physical model's resultant interface force peaks in\n"
     "ref_physical_resultant.csv (doc/sample.md).\n",
     cmd_demo},
    {"help", "gmss help [COMMAND]", "Show the commands, or one command's help.\n",
     cmd_help},
};

static const command *find_command(const char *name)
{
    for (size_t i = 0; i < sizeof commands_ / sizeof commands_[0]; i++)
        if (strcmp(commands_[i].name, name) == 0)
            return &commands_[i];
    return NULL;
}

static void print_usage(FILE *out)
{
    fprintf(out, "usage: gmss COMMAND [ARGS]\n       gmss --version\n\n"
                 "commands:\n");
    for (size_t i = 0; i < sizeof commands_ / sizeof commands_[0]; i++)
        fprintf(out, "  %s\n", commands_[i].synopsis);
    fprintf(out, "\nEvery command takes --help (-h) and --version (-V).\n"
                 "Exit status: 0 success, 1 bad input, 2 usage error, 3 a "
                 "run with warnings\nunder --strict.  'gmss help COMMAND' "
                 "tells more.\n");
}

static int print_version(void)
{
    /* the command's own version (header it was built with) and the
       library actually loaded */
    printf("gmss %d.%d.%d (libgmss %s, ABI %u)\n", GMSS_VERSION_MAJOR,
           GMSS_VERSION_MINOR, GMSS_VERSION_PATCH, gmss_version_string(),
           gmss_plugin_entry()->abi_version);
    return 0;
}

static int cmd_help(int argc, char **argv)
{
    static const struct option lo[] = {COMMON_OPTS, {0, 0, 0, 0}};
    opts_begin();
    int opt;
    while ((opt = getopt_long(argc, argv, ":hV", lo, NULL)) != -1) {
        int rc = opt_common(opt, "help", argv);
        if (rc >= 0)
            return rc;
    }
    if (optind >= argc) {
        print_usage(stdout);
        return 0;
    }
    const command *c = find_command(argv[optind]);
    if (!c) {
        fprintf(stderr, "gmss help: no command '%s'\n", argv[optind]);
        print_usage(stderr);
        return EXIT_USAGE;
    }
    printf("usage: %s\n\n%s", c->synopsis, c->help);
    return 0;
}

int main(int argc, char **argv)
{
    cli_signals_setup();
    if (argc < 2) {
        print_usage(stderr);
        return EXIT_USAGE;
    }
    if (strcmp(argv[1], "--version") == 0 || strcmp(argv[1], "-V") == 0)
        return print_version();
    if (strcmp(argv[1], "--help") == 0 || strcmp(argv[1], "-h") == 0) {
        print_usage(stdout);
        return 0;
    }
    const command *c = find_command(argv[1]);
    if (!c) {
        fprintf(stderr, "gmss: unknown %s '%s'\n",
                argv[1][0] == '-' ? "option" : "command", argv[1]);
        print_usage(stderr);
        return EXIT_USAGE;
    }
    return c->run(argc - 1, argv + 1);
}
