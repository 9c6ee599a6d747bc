/* gmss_cli.c — the `gmss` command.  Built on the public header alone.
 *
 * Exit status: 0 success, 1 bad input (the library reported an error),
 * 2 usage error (unknown command or option, missing argument).
 */
#include <errno.h>
#include <fcntl.h>
#include <limits.h>
#include <math.h>
#include <pthread.h>
#include <signal.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

#include "gmss.h"

#define EXIT_INPUT 1
#define EXIT_USAGE 2

typedef struct command {
    const char *name;
    const char *synopsis;
    const char *help;
    int (*run)(int argc, char **argv);
} command;

static const command *find_command(const char *name);
static void print_usage(FILE *out);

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
    fprintf(stderr, "\nTry 'gmss help %s'.\n", cmd);
    return EXIT_USAGE;
}

static int input_error(gmss_status st)
{
    fprintf(stderr, "gmss: error (%s): %s\n", gmss_status_name(st),
            gmss_last_error());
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

static void cli_log(void *user, int level, const char *msg)
{
    (void)user;
    const char *tag = level <= GMSS_LOG_ERROR     ? "error"
                      : level <= GMSS_LOG_WARNING ? "warning"
                      : level <= GMSS_LOG_NOTICE  ? "notice"
                                                  : "info";
    fprintf(stderr, "gmss: %s: %s\n", tag, msg);
}

/* Open a session (quiet unless verbose) and read path. */
static int open_file(const char *path, int32_t subcase, int shapes, int quiet,
                     gmss_session **s, gmss_file **f)
{
    gmss_status st = gmss_session_create(s);
    if (st)
        return input_error(st);
    if (!quiet)
        gmss_session_set_log(*s, cli_log, NULL);
    /* quiet is gmss info's: it lists what a file holds, also when that is
     * nothing gmss reads */
    if ((st = gmss_session_set_param(*s, GMSS_PARAM_READ_SUBCASE, subcase)) ||
        (st = gmss_session_set_param(*s, GMSS_PARAM_READ_SHAPES, shapes)) ||
        (quiet && (st = gmss_session_set_param(*s, GMSS_PARAM_READ_INVENTORY,
                                               1)))) {
        gmss_session_destroy(*s);
        return input_error(st);
    }
    st = gmss_file_read(*s, path, f);
    if (st) {
        gmss_session_destroy(*s);
        *s = NULL;
        return input_error(st);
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
    static const char *const qn[4] = {"?", "displacement", "velocity",
                                      "acceleration"};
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
            printf("    %-12s %zu points\n", q >= 1 && q <= 3 ? qn[q] : qn[0],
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
    if (argc != 2)
        return usage_error("info", "%s", "expects exactly one FILE");
    const char *path = argv[1];
    gmss_session *s;
    gmss_file *f;
    int rc = open_file(path, 0, 1, 1, &s, &f);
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

/* ---- gmss modes ------------------------------------------------------------ */

static int cmd_modes(int argc, char **argv)
{
    const char *path = NULL;
    int32_t subcase = 0;
    int csv = 0;
    for (int i = 1; i < argc; i++) {
        if (strcmp(argv[i], "--csv") == 0)
            csv = 1;
        else if (strcmp(argv[i], "--subcase") == 0) {
            if (i + 1 >= argc || parse_i32(argv[i + 1], &subcase) ||
                subcase < 0)
                return usage_error("modes", "--subcase needs a number >= 0%s",
                                   "");
            i++;
        } else if (argv[i][0] == '-' && argv[i][1])
            return usage_error("modes", "unknown option '%s'", argv[i]);
        else if (!path)
            path = argv[i];
        else
            return usage_error("modes", "unexpected argument '%s'", argv[i]);
    }
    if (!path)
        return usage_error("modes", "%s", "missing FILE");
    gmss_session *s;
    gmss_file *f;
    int rc = open_file(path, subcase, 0, 0, &s, &f);
    if (rc)
        return rc;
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
        rc = input_error(st);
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
    return rc;
}

/* ---- gmss shape ------------------------------------------------------------ */

static int cmd_shape(int argc, char **argv)
{
    const char *path = NULL;
    int32_t subcase = 0, mode = 0, grid = 0;
    int have_mode = 0, have_grid = 0;
    for (int i = 1; i < argc; i++) {
        int32_t *slot = NULL;
        if (strcmp(argv[i], "--subcase") == 0)
            slot = &subcase;
        else if (strcmp(argv[i], "--mode") == 0)
            slot = &mode, have_mode = 1;
        else if (strcmp(argv[i], "--grid") == 0)
            slot = &grid, have_grid = 1;
        if (slot) {
            if (i + 1 >= argc || parse_i32(argv[i + 1], slot))
                return usage_error("shape", "%s needs an integer", argv[i]);
            i++;
        } else if (argv[i][0] == '-' && argv[i][1])
            return usage_error("shape", "unknown option '%s'", argv[i]);
        else if (!path)
            path = argv[i];
        else
            return usage_error("shape", "unexpected argument '%s'", argv[i]);
    }
    if (!path || !have_mode || !have_grid)
        return usage_error("shape", "%s", "needs FILE --mode M --grid G");
    gmss_session *s;
    gmss_file *f;
    int rc = open_file(path, subcase, 1, 0, &s, &f);
    if (rc)
        return rc;
    double v[6];
    gmss_status st = gmss_shape_get(f, subcase, mode, grid, v);
    if (st)
        rc = input_error(st);
    else {
        static const char *const names[6] = {"T1", "T2", "T3",
                                             "R1", "R2", "R3"};
        for (int c = 0; c < 6; c++)
            printf("%s %.17g\n", names[c], v[c]);
    }
    gmss_file_destroy(f);
    gmss_session_destroy(s);
    return rc;
}

/* ---- gmss demo --------------------------------------------------------------- */

static int cli_progress(void *user, const char *stage, double fraction)
{
    (void)user;
    fprintf(stderr, "\rgmss: %-14s %3.0f %%", stage, 100 * fraction);
    if (fraction >= 1.0)
        fputc('\n', stderr);
    fflush(stderr);
    return 0;
}

static void cli_log_verbose(void *user, int level, const char *msg)
{
    int verbose = *(int *)user;
    if (level <= GMSS_LOG_NOTICE || verbose)
        cli_log(NULL, level, msg);
}

/* Session for a run: log to stderr (every line with --verbose), progress
 * on a terminal. */
static gmss_session *run_session(int *verbose)
{
    gmss_session *s;
    if (gmss_session_create(&s))
        return NULL;
    gmss_session_set_log(s, cli_log_verbose, verbose);
    gmss_session_set_param(s, GMSS_PARAM_LOG_LEVEL, GMSS_LOG_INFO);
    if (isatty(STDERR_FILENO) && !*verbose)
        gmss_session_set_progress(s, cli_progress, NULL);
    cli_signals_watch(s);
    return s;
}

/* gmss srs JOB.ini: name the files the srs stage wrote (the "srs_curves"
 * and "srs_v0" entries of the summary, JSON-escaped as they stand). */
static void print_srs_outputs(const char *summary)
{
    static const char *const keys[2] = {"\"srs_curves\":\"",
                                        "\"srs_v0\":\""};
    static const char *const what[2] = {"SRS curves (mode,freq_hz,"
                                        "pseudo_acc)",
                                        "v0 per LV mode"};
    for (int k = 0; k < 2; k++)
        for (const char *p = strstr(summary, keys[k]); p;
             p = strstr(p + 1, keys[k])) {
            const char *v = p + strlen(keys[k]);
            const char *q = v;
            while (*q && !(*q == '"' && q[-1] != '\\'))
                q++;
            if (q > v)
                printf("  %s: %.*s\n", what[k], (int)(q - v), v);
        }
}

static int run_or_verify(int argc, char **argv, int verify, int stop,
                         const char *cmd)
{
    const char *job = NULL;
    int json = 0, verbose = 0;
    for (int i = 1; i < argc; i++) {
        if (strcmp(argv[i], "--json") == 0)
            json = 1;
        else if (strcmp(argv[i], "--verbose") == 0 || strcmp(argv[i], "-v") == 0)
            verbose = 1;
        else if (argv[i][0] == '-' && argv[i][1])
            return usage_error(cmd, "unknown option '%s'", argv[i]);
        else if (!job)
            job = argv[i];
        else
            return usage_error(cmd, "unexpected argument '%s'", argv[i]);
    }
    if (!job)
        return usage_error(cmd, "%s", "missing JOB file");
    gmss_session *s = run_session(&verbose);
    if (!s)
        return input_error(GMSS_E_NOMEM);
    gmss_session_set_param(s, GMSS_PARAM_VERIFY, verify);
    gmss_session_set_param(s, GMSS_PARAM_RUN_STOP, stop);
    const char *summary = NULL;
    gmss_status st = gmss_run_job(s, job, &summary);
    int rc = st ? input_error(st) : 0;
    if (json && summary)
        printf("%s\n", summary);
    else if (!st) {
        printf("gmss %s: %s done\n  summary: %s\n", cmd, job,
               summary ? summary : "{}");
        if (stop == GMSS_RUN_SRS && summary)
            print_srs_outputs(summary);
    }
    cli_signals_watch(NULL);
    gmss_session_destroy(s);
    return rc;
}

static int cmd_run(int argc, char **argv)
{
    return run_or_verify(argc, argv, 0, 0, "run");
}

static int cmd_verify(int argc, char **argv)
{
    return run_or_verify(argc, argv, 1, 0, "verify");
}

static int cmd_recover(int argc, char **argv)
{
    return run_or_verify(argc, argv, 0, 1, "recover");
}

static int cmd_bound(int argc, char **argv)
{
    return run_or_verify(argc, argv, 0, 2, "bound");
}

/* ---- gmss srs ---------------------------------------------------------------- */

/* gmss srs --input HIST.csv ... --output OUT.csv: the standalone form. */
static int srs_standalone(int argc, char **argv)
{
    const char *in = NULL, *out = NULL;
    gmss_srs_spec sp;
    memset(&sp, 0, sizeof sp);
    sp.struct_size = sizeof sp;
    sp.type = GMSS_SRS_PSEUDO;
    sp.damping = 0.05;
    int have_z = 0, have_q = 0, have_n = 0, have_oct = 0, have_lo = 0,
        have_hi = 0, verbose = 0;
    for (int i = 1; i < argc; i++) {
        const char *a = argv[i];
        const char *v = i + 1 < argc ? argv[i + 1] : NULL;
        double x;
        int32_t n;
        if (strcmp(a, "--pad") == 0)
            sp.pad = 1;
        else if (strcmp(a, "--force") == 0)
            sp.force = 1;
        else if (strcmp(a, "--verbose") == 0 || strcmp(a, "-v") == 0)
            verbose = 1;
        else if (strcmp(a, "--input") == 0 || strcmp(a, "--output") == 0) {
            if (!v || !*v)
                return usage_error("srs", "%s needs a file name", a);
            if (a[2] == 'i')
                in = v;
            else
                out = v;
            i++;
        } else if (strcmp(a, "--type") == 0) {
            if (v && strcmp(v, "pseudo") == 0)
                sp.type = GMSS_SRS_PSEUDO;
            else if (v && strcmp(v, "abs") == 0)
                sp.type = GMSS_SRS_ABSACC;
            else if (v && strcmp(v, "rel") == 0)
                sp.type = GMSS_SRS_RELDISP;
            else
                return usage_error("srs", "--type needs pseudo, abs or rel "
                                   "(got '%s')", v ? v : "");
            i++;
        } else if (strcmp(a, "--damping") == 0 || strcmp(a, "--q") == 0 ||
                   strcmp(a, "--fmin") == 0 || strcmp(a, "--fmax") == 0) {
            if (parse_f64(v, &x))
                return usage_error("srs", "%s needs a number", a);
            if (a[2] == 'd') {
                if (!(x >= 0 && x < 1))
                    return usage_error("srs", "--damping %s is outside "
                                       "[0, 1)", v);
                sp.damping = x, have_z = 1;
            } else if (a[2] == 'q') {
                if (!(x > 0.5))
                    return usage_error("srs", "--q %s must be above 0.5 "
                                       "(damping below critical)", v);
                sp.damping = 0.5 / x, have_q = 1;
            } else if (a[3] == 'm' && a[4] == 'i')
                sp.fmin_hz = x, have_lo = 1;
            else
                sp.fmax_hz = x, have_hi = 1;
            i++;
        } else if (strcmp(a, "--n") == 0 || strcmp(a, "--octave") == 0) {
            if (parse_i32(v, &n) || n < 1)
                return usage_error("srs", "%s needs an integer >= 1", a);
            if (a[2] == 'n')
                sp.npoints = n, have_n = 1;
            else
                sp.octave = n, have_oct = 1;
            i++;
        } else if (a[0] == '-' && a[1])
            return usage_error("srs", "unknown option '%s'", a);
        else
            return usage_error("srs", "unexpected argument '%s' (the "
                               "standalone form takes --input and "
                               "--output)", a);
    }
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
    gmss_session *s;
    gmss_status st = gmss_session_create(&s);
    if (st)
        return input_error(st);
    gmss_session_set_log(s, cli_log_verbose, &verbose);
    gmss_session_set_param(s, GMSS_PARAM_LOG_LEVEL, GMSS_LOG_INFO);
    cli_signals_watch(s);
    st = gmss_srs_csv(s, in, out, &sp);
    cli_signals_watch(NULL);
    gmss_session_destroy(s);
    if (st)
        return input_error(st);
    printf("gmss srs: %s -> %s\n", in, out);
    return 0;
}

static int cmd_srs(int argc, char **argv)
{
    for (int i = 1; i < argc; i++)
        if (strcmp(argv[i], "--input") == 0)
            return srs_standalone(argc, argv);
    return run_or_verify(argc, argv, 0, GMSS_RUN_SRS, "srs");
}

static int cmd_convert(int argc, char **argv)
{
    const char *in = NULL, *out = NULL;
    int force = 0;
    int32_t subcase = 0;
    for (int i = 1; i < argc; i++) {
        if (strcmp(argv[i], "--force") == 0)
            force = 1;
        else if (strcmp(argv[i], "--subcase") == 0) {
            if (i + 1 >= argc || parse_i32(argv[i + 1], &subcase) ||
                subcase < 0)
                return usage_error("convert", "--subcase needs a number >= "
                                   "0%s", "");
            i++;
        } else if (argv[i][0] == '-' && argv[i][1])
            return usage_error("convert", "unknown option '%s'", argv[i]);
        else if (!in)
            in = argv[i];
        else if (!out)
            out = argv[i];
        else
            return usage_error("convert", "unexpected argument '%s'", argv[i]);
    }
    if (!in || !out)
        return usage_error("convert", "%s", "needs IN and OUT");
    gmss_session *s;
    gmss_status st = gmss_session_create(&s);
    if (st)
        return input_error(st);
    gmss_session_set_log(s, cli_log, NULL);
    gmss_session_set_param(s, GMSS_PARAM_READ_SUBCASE, subcase);
    cli_signals_watch(s);
    st = gmss_convert(s, in, out, force);
    cli_signals_watch(NULL);
    gmss_session_destroy(s);
    if (st)
        return input_error(st);
    printf("gmss convert: %s -> %s\n", in, out);
    return 0;
}

static int cmd_demo(int argc, char **argv)
{
    const char *dir = "gmss-demo";
    int json = 0, verbose = 0, have_dir = 0, variant = 0;
    for (int i = 1; i < argc; i++) {
        if (strcmp(argv[i], "--json") == 0)
            json = 1;
        else if (strcmp(argv[i], "--variant") == 0) {
            static const char *const vn[] = {"default", "heavy", "tuned",
                                             "cutoff", "offset", "inertia",
                                             "resonant"};
            const char *v = i + 1 < argc ? argv[++i] : "";
            variant = -1;
            for (int k = 0; k < (int)(sizeof vn / sizeof vn[0]); k++)
                if (strcmp(v, vn[k]) == 0)
                    variant = k;
            if (variant < 0)
                return usage_error("demo", "--variant '%s': use default, "
                                   "heavy, tuned, cutoff, offset, inertia "
                                   "or resonant", v);
        }
        else if (strcmp(argv[i], "--verbose") == 0 || strcmp(argv[i], "-v") == 0)
            verbose = 1;
        else if (argv[i][0] == '-' && argv[i][1])
            return usage_error("demo", "unknown option '%s'", argv[i]);
        else if (!have_dir)
            dir = argv[i], have_dir = 1;
        else
            return usage_error("demo", "unexpected argument '%s'", argv[i]);
    }
    struct stat sb;
    if (stat(dir, &sb) != 0) {
        if (mkdir(dir, 0777) != 0) {
            fprintf(stderr, "gmss demo: cannot create directory %s: %s\n", dir,
                    strerror(errno));
            return EXIT_INPUT;
        }
    } else if (!S_ISDIR(sb.st_mode)) {
        fprintf(stderr, "gmss demo: %s exists and is not a directory\n", dir);
        return EXIT_INPUT;
    }
    gmss_session *s = run_session(&verbose);
    if (!s)
        return input_error(GMSS_E_NOMEM);
    const char *summary = NULL;
    gmss_status st = gmss_session_set_param(s, GMSS_PARAM_SAMPLE_VARIANT,
                                            variant);
    if (!st)
        st = gmss_demo(s, dir, &summary);
    int rc = 0;
    if (st)
        rc = input_error(st);
    if (json && summary)
        printf("%s\n", summary);
    else if (!st) {
        printf("gmss demo: sample problem and results in %s/\n", dir);
        printf("  job:     %s/sample.ini (gmss run %s/sample.ini runs it "
               "again)\n", dir, dir);
        printf("  inputs:  composite_modes.pch, dummy_modes.csv, "
               "event_qddot.csv, newsc_modes.pch, ... (samples/README.md)\n");
        printf("  outputs: gmss_sample.op2, gmss_sample.h5, gmss_sample.pch, "
               "gmss_sample.html (report),\n"
               "           gmss_sample_recovered_modes.csv, "
               "gmss_sample_thrust_qddot.csv\n");
        printf("  (--json prints the run summary)\n");
    }
    cli_signals_watch(NULL);
    gmss_session_destroy(s);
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
    {"modes", "gmss modes FILE [--subcase N] [--csv]",
     "List the modes of a subcase (default: the first), one row per mode:\n"
     "mode, eigenvalue (rad/s)^2, radians (rad/s), cycles (Hz), generalized\n"
     "mass (nan when the file carries none).  --csv prints\n"
     "'mode,eigenvalue,radians,cycles,generalized_mass' rows, full precision.\n",
     cmd_modes},
    {"shape", "gmss shape FILE --mode M --grid G [--subcase N]",
     "Print the six components T1 T2 T3 R1 R2 R3 of grid G in mode M, full\n"
     "precision, in the grid's output coordinate system, as the file\n"
     "stores them (no renormalisation).\n",
     cmd_shape},
    {"convert", "gmss convert IN OUT [--subcase N] [--force]",
     "Convert the mode sets of IN (OP2, HDF5, punch ...) to OUT, whose\n"
     "extension names the format: .op2, .h5 or .pch.  A file of result\n"
     "sets (the bounds gmss run writes) converts its result sets: one\n"
     "subcase per bound case, titles kept; from HDF5 into OP2 or punch the\n"
     "plate-stress angle / principal / von Mises components (no bound) are\n"
     "NaN, and the /GMSS arrays of a run's HDF5 are not carried.  A file\n"
     "with both converts its mode sets.  OUT is replaced only with --force;\n"
     "IN is never modified.\n",
     cmd_convert},
    {"run", "gmss run JOB.ini [--json] [--verbose]",
     "Run the analysis a job file describes (doc/job-file.md): Appendix C\n"
     "recovery, modal accelerations, bounds, and the OP2 / HDF5 result sets\n"
     "and HTML report it asks for.  The effective job, with every default\n"
     "marked, is logged with --verbose.  --json prints the run summary as\n"
     "JSON on stdout.  Exit 1 with the file and line named on bad input.\n",
     cmd_run},
    {"recover", "gmss recover JOB.ini [--json] [--verbose]",
     "Only the first stage of the job: the Appendix C recovery of the LV\n"
     "modes loaded by the retained mass and their modal accelerations,\n"
     "written as BASENAME_recovered_modes.csv and BASENAME_EVENT_qddot.csv.\n"
     "--verbose prints the root table (every root, its g, class and reason).\n",
     cmd_recover},
    {"bound", "gmss bound JOB.ini [--json] [--verbose]",
     "The job through the bounds (v0, pair bounds, tuning, combinations,\n"
     "member/grid bounds), reported in the summary (--json), without writing\n"
     "the result files or the report.\n",
     cmd_bound},
    {"srs", "gmss srs JOB.ini [--json] [--verbose]\n"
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
     "omega1_v0 = max|Qdd_l|).  The files are named on stdout.\n"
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
    {"verify", "gmss verify JOB.ini [--json] [--verbose]",
     "Run the job as 'gmss run' does, then integrate the exact coupled\n"
     "transient of the new spacecraft on the recovered LV under the same\n"
     "forcing (method section 9) and report, for every bound case, bound /\n"
     "transient peak of each spacecraft modal coordinate, member-load\n"
     "component, grid displacement and (relative) acceleration: min, median,\n"
     "max, how many fall below 1, and the 20 worst items of each.\n",
     cmd_verify},
    {"demo", "gmss demo [DIR] [--variant default|heavy|tuned|cutoff|offset|"
             "inertia|resonant] [--json] [--verbose]",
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
     "starts from the steady-thrust equilibrium, not at rest.\n",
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
    fprintf(out, "\nExit status: 0 success, 1 bad input, 2 usage error.\n"
                 "'gmss help COMMAND' tells more.\n");
}

static int cmd_help(int argc, char **argv)
{
    if (argc < 2) {
        print_usage(stdout);
        return 0;
    }
    const command *c = find_command(argv[1]);
    if (!c) {
        fprintf(stderr, "gmss help: no command '%s'\n", argv[1]);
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
    if (strcmp(argv[1], "--version") == 0 || strcmp(argv[1], "-V") == 0) {
        /* the command's own version (header it was built with) and the
           library actually loaded */
        printf("gmss %d.%d.%d (libgmss %s, ABI %u)\n", GMSS_VERSION_MAJOR,
               GMSS_VERSION_MINOR, GMSS_VERSION_PATCH, gmss_version_string(),
               gmss_plugin_entry()->abi_version);
        return 0;
    }
    if (strcmp(argv[1], "--help") == 0 || strcmp(argv[1], "-h") == 0) {
        print_usage(stdout);
        return 0;
    }
    const command *c = find_command(argv[1]);
    if (!c) {
        fprintf(stderr, "gmss: unknown command '%s'\n", argv[1]);
        print_usage(stderr);
        return EXIT_USAGE;
    }
    return c->run(argc - 1, argv + 1);
}
