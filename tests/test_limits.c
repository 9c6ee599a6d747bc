/* test_limits.c — hard limits of every reader against files that lie about
 * their sizes.
 *
 * Each case is a small file (at most a few hundred KB) whose header, record
 * marker or dataspace claims a huge count: a record longer than the file, a
 * matrix of 10^8 x 10^8, 2^31 columns, 5*10^7 HDF5 rows in one stored
 * chunk, a CSV whose rows x columns would need a gigabyte.  The reader must
 * answer GMSS_E_LIMIT or GMSS_E_FORMAT (as the case says) with a message,
 * quickly, and WITHOUT a big allocation.  The last point is proved, not
 * assumed: every read runs in a forked child whose address space is capped
 * (setrlimit RLIMIT_AS) at what it already uses plus HEADROOM_MB; an
 * allocation proportional to the claimed count then fails, and the reader's
 * GMSS_E_NOMEM (or a crash) fails the case.  Under AddressSanitizer (which
 * reserves terabytes of shadow memory) and under valgrind the cap cannot be
 * set; the cases then still check status, message and time, and say so.
 *
 * References: the GM_MAX_* maxima (core/modeset.h), GM_OP4_MAX_DIM,
 * GM_PUNCH_MAX_RECORD and the byte sizes the formats need per entry
 * (doc/formats-*.md) — independent of how each reader implements them.
 */
#include <dirent.h>
#include <errno.h>
#include <fcntl.h>
#include <hdf5.h>
#include <signal.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/resource.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <time.h>
#include <unistd.h>

#include "bytes.h"
#include "check.h"
#include "csv.h"
#include "fixture_h5msc.h"
#include "fixture_op2.h"
#include "h5msc.h"
#include "op2.h"
#include "op4.h"
#include "punch.h"

/* Address space a reader may add on a lying file: far above what the small
 * fixtures need (HDF5's caches, the mapping of the file itself), far below
 * any allocation sized by the claimed counts (hundreds of MB and up). */
#define HEADROOM_MB 64
/* Wall-clock bound per case; valgrind runs 20-50x slower than native. */
#define CASE_SECONDS 10.0
#define CASE_SECONDS_VALGRIND 120.0

#if defined(__SANITIZE_ADDRESS__)
#define UNDER_ASAN 1
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
#define UNDER_ASAN 1
#endif
#endif
#ifndef UNDER_ASAN
#define UNDER_ASAN 0
#endif

/* Known findings of this test, reported to the readers' owners with the
 * patch (doc/bad-inputs.md, "Open findings"); empty once fixed. */
/* Findings of this test and of the fuzzers, now fixed (a failure is a
 * failure again): io/op4.c bounds empty columns (GM_OP4_MAX_NULL_COLS),
 * io/op2.c op2_record no longer overflows n * wb on a 64-bit marker,
 * io/csv.c refuses a too-short row before allocating rows x columns. */
#define OP4_PENDING NULL
#define OP2_PENDING NULL
#define CSV_PENDING NULL

typedef int (*reader_fn)(const char *, const gm_read_opts *, gm_file *,
                         gm_err *);

static char tmpdir[256];
static int valgrind_run;

static void tmp_path(char *out, size_t n, const char *name)
{
    snprintf(out, n, "%s/%s", tmpdir, name);
}

static int under_valgrind(void)
{
    FILE *f = fopen("/proc/self/maps", "r");
    if (!f)
        return 0;
    char line[512];
    int yes = 0;
    while (!yes && fgets(line, sizeof line, f))
        yes = strstr(line, "vgpreload") != NULL;
    fclose(f);
    return yes;
}

/* Virtual size of this process in bytes (/proc/self/statm, field 1). */
static long long vm_bytes(void)
{
    FILE *f = fopen("/proc/self/statm", "r");
    long long pages = -1;
    if (f) {
        if (fscanf(f, "%lld", &pages) != 1)
            pages = -1;
        fclose(f);
    }
    return pages < 0 ? -1 : pages * (long long)sysconf(_SC_PAGESIZE);
}

static const char *st_name(int st)
{
    switch (st) {
    case GMSS_OK: return "GMSS_OK";
    case GMSS_E_ARG: return "GMSS_E_ARG";
    case GMSS_E_IO: return "GMSS_E_IO";
    case GMSS_E_FORMAT: return "GMSS_E_FORMAT";
    case GMSS_E_UNSUPPORTED: return "GMSS_E_UNSUPPORTED";
    case GMSS_E_NOMEM: return "GMSS_E_NOMEM";
    case GMSS_E_LIMIT: return "GMSS_E_LIMIT";
    case GMSS_E_NUMERIC: return "GMSS_E_NUMERIC";
    case GMSS_E_NOTFOUND: return "GMSS_E_NOTFOUND";
    default: return "other";
    }
}

typedef struct outcome {
    int status;
    int capped;        /* RLIMIT_AS was in force */
    int crashed;       /* child died on a signal or exited abnormally */
    int sig;
    double seconds;
    char msg[GM_ERR_MSG_MAX];
} outcome;

static double now(void)
{
    struct timespec t;
    clock_gettime(CLOCK_MONOTONIC, &t);
    return (double)t.tv_sec + 1e-9 * (double)t.tv_nsec;
}

/* Run rd(path) in a forked child under the address-space cap. */
static outcome run_capped(reader_fn rd, const char *path)
{
    outcome out;
    memset(&out, 0, sizeof out);
    int fd[2];
    if (pipe(fd) != 0) {
        out.crashed = 1;
        snprintf(out.msg, sizeof out.msg, "pipe: %s", strerror(errno));
        return out;
    }
    fflush(stdout);
    pid_t pid = fork();
    if (pid == 0) {
        close(fd[0]);
        outcome c;
        memset(&c, 0, sizeof c);
        if (!UNDER_ASAN && !valgrind_run) {
            long long vm = vm_bytes();
            struct rlimit rl;
            rl.rlim_cur = rl.rlim_max =
                (rlim_t)(vm + (long long)HEADROOM_MB * 1024 * 1024);
            c.capped = vm > 0 && setrlimit(RLIMIT_AS, &rl) == 0;
        }
        alarm(valgrind_run ? 600 : 60);
        double t0 = now();
        gm_file f;
        gm_err e;
        gm_err_clear(&e);
        c.status = rd(path, NULL, &f, &e);
        gm_file_free(&f);
        c.seconds = now() - t0;
        snprintf(c.msg, sizeof c.msg, "%s", e.msg);
        ssize_t w = write(fd[1], &c, sizeof c);
        _exit(w == (ssize_t)sizeof c ? 0 : 3);
    }
    close(fd[1]);
    if (pid < 0) {
        close(fd[0]);
        out.crashed = 1;
        snprintf(out.msg, sizeof out.msg, "fork: %s", strerror(errno));
        return out;
    }
    size_t got = 0;
    while (got < sizeof out) {
        ssize_t r = read(fd[0], (char *)&out + got, sizeof out - got);
        if (r <= 0)
            break;
        got += (size_t)r;
    }
    close(fd[0]);
    int ws = 0;
    waitpid(pid, &ws, 0);
    if (got != sizeof out || !WIFEXITED(ws) || WEXITSTATUS(ws) != 0) {
        memset(&out, 0, sizeof out);
        out.crashed = 1;
        out.sig = WIFSIGNALED(ws) ? WTERMSIG(ws) : 0;
        snprintf(out.msg, sizeof out.msg, "child %s %d",
                 WIFSIGNALED(ws) ? "killed by signal" : "exit status",
                 WIFSIGNALED(ws) ? WTERMSIG(ws) : WEXITSTATUS(ws));
    }
    return out;
}

/* A check whose failure is a known reader bug waiting for its fix (named in
 * `pending`, see doc/bad-inputs.md "Open findings"): it prints the TAP
 * "# TODO" directive instead of failing the suite.  Once the reader is
 * fixed the check passes as an ordinary "ok". */
static void check_known(int ok, const char *pending, const char *what)
{
    if (ok || !pending) {
        check_report_(ok, __FILE__, __LINE__, what);
        return;
    }
    check_n_++;
    printf("not ok %d - %s # TODO %s\n", check_n_, what, pending);
    fflush(stdout);
}

/* One case: the read must fail with want (or want2 when nonzero), name the
 * problem (needle, when given, in the message), fit the cap and the time. */
static void expect_limit_known(const char *what, reader_fn rd,
                               const char *path, int want, int want2,
                               const char *needle, const char *pending)
{
    outcome o = run_capped(rd, path);
    double tmax = valgrind_run ? CASE_SECONDS_VALGRIND : CASE_SECONDS;
    const char *cap = o.capped ? "address space capped" : "no cap (sanitizer/valgrind)";
    char d[512];
    snprintf(d, sizeof d, "%s: reader returned (%s)", what,
             o.crashed ? o.msg : "ok");
    check_known(!o.crashed, pending, d);
    if (o.crashed)
        return;
    snprintf(d, sizeof d, "%s: %s%s%s (got %s: %s)", what, st_name(want),
             want2 ? " or " : "", want2 ? st_name(want2) : "",
             st_name(o.status), o.msg);
    check_known(o.status == want || (want2 && o.status == want2), pending, d);
    snprintf(d, sizeof d, "%s: no allocation sized by the claimed count "
             "[%s, +%d MB]", what, cap, HEADROOM_MB);
    check_known(o.status != GMSS_E_NOMEM, pending, d);
    if (needle) {
        snprintf(d, sizeof d, "%s: message names '%s'", what, needle);
        check_known(strstr(o.msg, needle) != NULL, pending, d);
    }
    else
        CHECK(o.msg[0] != '\0', "%s: message given", what);
    snprintf(d, sizeof d, "%s: answered in %.3f s", what, o.seconds);
    check_known(o.seconds < tmax, pending, d);
}

static void expect_limit(const char *what, reader_fn rd, const char *path,
                         int want, int want2, const char *needle)
{
    expect_limit_known(what, rd, path, want, want2, needle, NULL);
}

/* ---- small byte helpers ------------------------------------------------- */

static unsigned char *slurp(const char *path, size_t *n)
{
    *n = 0;
    FILE *f = fopen(path, "rb");
    if (!f)
        return NULL;
    unsigned char *p = NULL;
    size_t cap = 0;
    for (;;) {
        if (*n + 65536 > cap) {
            cap = cap ? 2 * cap : 65536;
            unsigned char *q = realloc(p, cap);
            if (!q) {
                free(p);
                fclose(f);
                return NULL;
            }
            p = q;
        }
        size_t r = fread(p + *n, 1, cap - *n, f);
        *n += r;
        if (r == 0)
            break;
    }
    fclose(f);
    return p;
}

static int spit(const char *path, const void *p, size_t n)
{
    FILE *f = fopen(path, "wb");
    if (!f)
        return -1;
    size_t w = fwrite(p, 1, n, f);
    return fclose(f) == 0 && w == n ? 0 : -1;
}

/* Offset of the first run of k little-endian 32-bit words w[] in p, -1. */
static long find_words(const unsigned char *p, size_t n, const uint32_t *w,
                       int k)
{
    for (size_t off = 0; off + 4 * (size_t)k <= n; off++) {
        int i = 0;
        while (i < k && gm_get_u32(p + off + 4 * i, 0) == w[i])
            i++;
        if (i == k)
            return (long)off;
    }
    return -1;
}

/* ---- OP2 ---------------------------------------------------------------- */

enum { NM = 2, NP = 3, MR = 3, MC = 2 };
static const int32_t mode_id[NM] = { 1, 2 };
static const double eig[NM] = { 39.478417604357432, 1579.1367041742973 };
static const double gmass[NM] = { 1.5, 0.25 };
static const int32_t pid[NP] = { 30, 10, 20 };
static const double mat[MC * MR] = { 1.5, 0, -2.25, 0, 3.75, 4.5 };

static int write_op2(const char *path, int wb)
{
    fixture_modes m;
    memset(&m, 0, sizeof m);
    m.subcase = 1;
    m.nmode = NM;
    m.mode_id = mode_id;
    m.eigenvalue = eig;
    m.genmass = gmass;
    m.with_lama = 1;
    m.with_vectors = 1;
    m.npoint = NP;
    m.point_id = pid;
    m.mat_name = "KAAX";
    m.mat_nrow = MR;
    m.mat_ncol = MC;
    m.mat_type = 2;
    m.mat_dense = mat;
    gm_err e;
    gm_err_clear(&e);
    return fixture_op2_write(path, 0, wb, &m, &e);
}

static void test_op2(void)
{
    char good[512], path[512];
    tmp_path(good, sizeof good, "good.op2");
    tmp_path(path, sizeof path, "lie.op2");
    size_t n = 0;
    unsigned char *p = NULL;
    if (write_op2(good, 4) != 0 || !(p = slurp(good, &n))) {
        CHECK(0, "op2: fixture written");
        free(p);
        return;
    }
    /* the eigenvector data block of mode 1: [96][point 30 as 301] ... */
    const uint32_t blk[2] = { 8 * NP * 4, (uint32_t)pid[0] * 10 + 1 };
    long off = find_words(p, n, blk, 2);
    const uint32_t trl[6] = { 28, 101, MC, MR, 2, 2 };
    long toff = find_words(p, n, trl, 6);
    CHECK(off > 12 && toff > 0, "op2: eigenvector block and matrix trailer "
          "found in the fixture (%ld, %ld)", off, toff);
    if (off > 12 && toff > 0) {
        unsigned char *q = malloc(n);
        if (!q)
            goto out;
        /* Fortran block length 2^31 - 16 in a file of a few KB */
        memcpy(q, p, n);
        gm_put_u32(q + off, 0x7ffffff0u, 0);
        spit(path, q, n);
        expect_limit("op2: block length 2^31-16 bytes", gm_op2_read, path,
                     GMSS_E_FORMAT, GMSS_E_LIMIT, NULL);
        /* the word-count marker before it claims 2^31-1 words */
        memcpy(q, p, n);
        gm_put_u32(q + off - 8, 0x7fffffffu, 0);
        spit(path, q, n);
        expect_limit("op2: record marker 2^31-1 words", gm_op2_read, path,
                     GMSS_E_FORMAT, GMSS_E_LIMIT, NULL);
        /* the DMAP matrix trailer claims 2^31-2 columns and rows */
        memcpy(q, p, n);
        gm_put_u32(q + toff + 8, 0x7ffffffeu, 0);
        gm_put_u32(q + toff + 12, 0x7ffffffeu, 0);
        spit(path, q, n);
        expect_limit("op2: matrix trailer 2^31-2 x 2^31-2", gm_op2_read, path,
                     GMSS_E_FORMAT, GMSS_E_LIMIT, "KAAX");
        /* the same with 2^31-2 rows only: 3 columns read, rows out of range */
        memcpy(q, p, n);
        gm_put_u32(q + toff + 12, 0x7ffffffeu, 0);
        spit(path, q, n);
        outcome o = run_capped(gm_op2_read, path);
        CHECK(!o.crashed && o.status != GMSS_E_NOMEM,
              "op2: matrix trailer 2^31-2 rows: no allocation by row count "
              "(%s: %s)", st_name(o.status), o.msg);
        free(q);
    }
    free(p);
    p = NULL;
    /* 64-bit words: a word-count marker of 2^62 words */
    if (write_op2(good, 8) != 0 || !(p = slurp(good, &n))) {
        CHECK(0, "op2 64-bit: fixture written");
        goto out;
    }
    {
        /* first data block of the eigenvectors: [8*NP*8][301 as 8 bytes] */
        const uint32_t b64[3] = { 8 * NP * 8, (uint32_t)pid[0] * 10 + 1, 0 };
        long o8 = find_words(p, n, b64, 3);
        CHECK(o8 > 16, "op2 64-bit: eigenvector block found (%ld)", o8);
        if (o8 > 16) {
            /* marker block [8][word][8] just before: word at o8 - 12 */
            gm_put_u64(p + o8 - 12, (uint64_t)1 << 62, 0);
            spit(path, p, n);
            expect_limit_known("op2 64-bit: record marker 2^62 words",
                               gm_op2_read, path, GMSS_E_FORMAT, GMSS_E_LIMIT,
                               NULL, OP2_PENDING);
        }
    }
out:
    free(p);
    unlink(good);
    unlink(path);
}

/* ---- OP4 ---------------------------------------------------------------- */

static void put_i32(unsigned char **w, int32_t v)
{
    gm_put_u32(*w, (uint32_t)v, 0);
    *w += 4;
}

/* Binary LE i32 OP4: header ncol x nrow (RD, form 2), then the given
 * column records (col, irow, nwords, nval doubles), each framed. */
static size_t op4_bin(unsigned char *buf, int32_t ncol, int32_t nrow,
                      const int32_t (*col)[3], const int *nval, int ncolrec)
{
    unsigned char *w = buf;
    put_i32(&w, 24);
    put_i32(&w, ncol);
    put_i32(&w, nrow);
    put_i32(&w, 2);
    put_i32(&w, 2);
    memcpy(w, "HUGE    ", 8);
    w += 8;
    put_i32(&w, 24);
    for (int k = 0; k < ncolrec; k++) {
        int32_t len = 12 + 8 * nval[k];
        put_i32(&w, len);
        for (int i = 0; i < 3; i++)
            put_i32(&w, col[k][i]);
        for (int i = 0; i < nval[k]; i++) {
            double one = 1.0;
            uint64_t u;
            memcpy(&u, &one, 8);
            gm_put_u64(w, u, 0);
            w += 8;
        }
        put_i32(&w, len);
    }
    return (size_t)(w - buf);
}

static void test_op4(void)
{
    char path[512];
    tmp_path(path, sizeof path, "lie.op4");
    unsigned char buf[512];
    const int32_t big = GM_OP4_MAX_DIM - 1; /* just inside the dimension limit */

    /* an empty 10^8 x 10^8 matrix: header plus the closing column record */
    const int32_t closing[1][3] = { { big + 1, 1, 1 } }; /* as NASTRAN */
    const int one[1] = { 1 };
    size_t n = op4_bin(buf, big, big, closing, one, 1);
    spit(path, buf, n);
    expect_limit_known("op4 binary: empty 10^8 x 10^8 matrix in 60 bytes",
                       gm_op4_read, path, GMSS_E_LIMIT, GMSS_E_FORMAT, "HUGE",
                       OP4_PENDING);

    /* a dimension above the limit */
    n = op4_bin(buf, 2000000000, 3, closing, one, 0);
    spit(path, buf, n);
    expect_limit("op4 binary: 2*10^9 columns", gm_op4_read, path, GMSS_E_LIMIT,
                 0, "HUGE");

    /* a column record claiming 2^31-1 words in a 20-byte record */
    const int32_t lying[1][3] = { { 1, 1, 0x7fffffff } };
    n = op4_bin(buf, 3, 3, lying, one, 1);
    spit(path, buf, n);
    expect_limit("op4 binary: column of 2^31-1 words", gm_op4_read, path,
                 GMSS_E_FORMAT, GMSS_E_LIMIT, NULL);

    /* a record-length marker of 2^31-16 bytes */
    n = op4_bin(buf, 3, 3, lying, one, 1);
    gm_put_u32(buf + 32, 0x7ffffff0u, 0);
    spit(path, buf, n);
    expect_limit("op4 binary: record length 2^31-16 bytes", gm_op4_read, path,
                 GMSS_E_FORMAT, GMSS_E_LIMIT, NULL);

    /* text: the same empty 10^8 x 10^8 matrix (8-digit fields) */
    char txt[512];
    int tn = snprintf(txt, sizeof txt,
                      "%8d%8d%8d%8d%-8.8s1P,3E23.16\n%8d%8d%8d\n%23.16E\n",
                      big - 1, big - 1, 2, 2, "HUGE", big, 1, 1, 1.0);
    spit(path, txt, (size_t)tn);
    expect_limit_known("op4 text: empty 10^8 x 10^8 matrix in 120 bytes",
                       gm_op4_read, path, GMSS_E_LIMIT, GMSS_E_FORMAT, "HUGE",
                       OP4_PENDING);

    /* text: a column claiming 99999998 words, one value line follows */
    tn = snprintf(txt, sizeof txt,
                  "%8d%8d%8d%8d%-8.8s1P,3E23.16\n%8d%8d%8d\n%23.16E\n",
                  3, 3, 2, 2, "HUGE", 1, 1, 99999998, 1.0);
    spit(path, txt, (size_t)tn);
    expect_limit("op4 text: column of 99999998 words in one line",
                 gm_op4_read, path, GMSS_E_FORMAT, GMSS_E_LIMIT, NULL);
    unlink(path);
}

/* ---- punch -------------------------------------------------------------- */

static void test_punch(void)
{
    char path[512];
    tmp_path(path, sizeof path, "lie.pch");
    FILE *f = fopen(path, "w");
    if (!f) {
        CHECK(0, "punch: file written");
        return;
    }
    fprintf(f, "$TITLE   = LIMITS%56s1\n", "");
    fprintf(f, "$EIGENVECTOR%60s2\n", "");
    fprintf(f, "$REAL OUTPUT%60s3\n", "");
    fprintf(f, "$SUBCASE ID =           1%47s4\n", "");
    fprintf(f, "$EIGENVALUE =  1.0000000E+00  MODE =     1%30s5\n", "");
    fprintf(f, "%10d G     %18.6E%18.6E%18.6E%8d\n", 1, 1.0, 2.0, 3.0, 6);
    /* one record with 3 + 3 * 400 values: far beyond GM_PUNCH_MAX_RECORD */
    for (int k = 0; k < 400; k++)
        fprintf(f, "-CONT-%12s%18.6E%18.6E%18.6E%8d\n", "", 1.0, 2.0, 3.0,
                7 + k);
    fclose(f);
    expect_limit("punch: point record of 1203 values", gm_punch_read, path,
                 GMSS_E_LIMIT, 0, "1024");

    /* a DMIG header claiming 2*10^9 columns, holding one term */
    f = fopen(path, "w");
    if (!f)
        return;
    fprintf(f, "DMIG    HUGE           0       2       2       0"
               "        2000000000\n");
    fprintf(f, "DMIG    HUGE          10       1              10"
               "       1     1.5\n");
    fclose(f);
    outcome o = run_capped(gm_punch_read, path);
    CHECK(!o.crashed && o.status != GMSS_E_NOMEM,
          "punch: DMIG header claiming 2*10^9 columns: no allocation by it "
          "(%s%s%s)", st_name(o.status), o.msg[0] ? ": " : "", o.msg);
    unlink(path);
}

/* ---- CSV ---------------------------------------------------------------- */

static void test_csv(void)
{
    char path[512];
    tmp_path(path, sizeof path, "lie.csv");
    FILE *f = fopen(path, "w");
    if (!f)
        return;
    for (int j = 0; j <= GM_MAX_COMPS; j++)
        fprintf(f, "%sc%d", j ? "," : "", j);
    fprintf(f, "\n");
    fclose(f);
    expect_limit("csv: 4097 columns", gm_csv_read, path, GMSS_E_LIMIT, 0,
                 "4096");

    f = fopen(path, "w");
    if (!f)
        return;
    fprintf(f, "time,%s\n0,1\n", "an_acceleration_column_name_of_40_chars_");
    fclose(f);
    expect_limit("csv: 41-character column name", gm_csv_read, path,
                 GMSS_E_LIMIT, 0, "longer than");

    /* 4096 columns x 40000 one-cell rows: rows x columns x 8 bytes = 1.3 GB
     * claimed by a 100 KB file whose first data row is already ragged */
    f = fopen(path, "w");
    if (!f)
        return;
    for (int j = 0; j < GM_MAX_COMPS; j++)
        fprintf(f, "%sc%d", j ? "," : "", j);
    fprintf(f, "\n");
    for (int i = 0; i < 40000; i++)
        fprintf(f, "1\n");
    fclose(f);
    expect_limit_known("csv: 4096 columns x 40000 one-cell rows", gm_csv_read,
                       path, GMSS_E_FORMAT, GMSS_E_LIMIT, "line 2:",
                       CSV_PENDING);
    unlink(path);
}

/* ---- HDF5 ----------------------------------------------------------------
 * The fixture file with /NASTRAN/RESULT/NODAL/EIGENVECTOR replaced by a
 * dataset of the same compound type claiming `rows` rows, of which the
 * first `written` (0 or 1) are stored, in chunks of 1024 rows. */
static int h5_lie(const char *path, hsize_t rows, int written)
{
    char why[256];
    if (fx_h5msc_write(path, FX_H5_PLAIN, why, sizeof why) != 0)
        return -1;
    int rc = -1;
    hid_t f = H5Fopen(path, H5F_ACC_RDWR, H5P_DEFAULT);
    if (f < 0)
        return -1;
    const char *ds = "/NASTRAN/RESULT/NODAL/EIGENVECTOR";
    hid_t d = H5Dopen2(f, ds, H5P_DEFAULT);
    hid_t t = d >= 0 ? H5Dget_type(d) : -1;
    if (d >= 0)
        H5Dclose(d);
    if (t >= 0 && H5Ldelete(f, ds, H5P_DEFAULT) >= 0) {
        hsize_t maxd = H5S_UNLIMITED, chunk = 1024;
        hid_t sp = H5Screate_simple(1, &rows, &maxd);
        hid_t pl = H5Pcreate(H5P_DATASET_CREATE);
        H5Pset_chunk(pl, 1, &chunk);
        hid_t nd = H5Dcreate2(f, ds, t, sp, H5P_DEFAULT, pl, H5P_DEFAULT);
        if (nd >= 0) {
            rc = 0;
            if (written) {
                size_t sz = H5Tget_size(t);
                unsigned char *row = calloc(1, sz);
                hsize_t start = 0, cnt = 1;
                hid_t ms = H5Screate_simple(1, &cnt, NULL);
                H5Sselect_hyperslab(sp, H5S_SELECT_SET, &start, NULL, &cnt, NULL);
                if (!row || H5Dwrite(nd, t, ms, sp, H5P_DEFAULT, row) < 0)
                    rc = -1;
                free(row);
                H5Sclose(ms);
            }
            H5Dclose(nd);
        }
        H5Pclose(pl);
        H5Sclose(sp);
    }
    if (t >= 0)
        H5Tclose(t);
    H5Fclose(f);
    return rc;
}

static void test_h5msc(void)
{
    char path[512];
    tmp_path(path, sizeof path, "lie.h5");
    if (h5_lie(path, (hsize_t)GM_MAX_POINTS * 2, 0) == 0)
        expect_limit("h5: EIGENVECTOR claiming 2*10^8 rows", gm_h5msc_read,
                     path, GMSS_E_LIMIT, 0, "EIGENVECTOR");
    else
        CHECK(0, "h5: lying file written");
    if (h5_lie(path, 50000000, 1) == 0)
        expect_limit("h5: EIGENVECTOR claiming 5*10^7 rows, one chunk stored",
                     gm_h5msc_read, path, GMSS_E_LIMIT, 0, "cannot fit");
    else
        CHECK(0, "h5: lying file written");
    if (h5_lie(path, 1000, 0) == 0)
        expect_limit("h5: EIGENVECTOR claiming 1000 rows, nothing stored",
                     gm_h5msc_read, path, GMSS_E_FORMAT, 0, "no data");
    else
        CHECK(0, "h5: lying file written");
    unlink(path);
}

/* ---- fuzz regressions ----------------------------------------------------
 * Every file under tests/fuzz/regressions/<reader>/ is an input a fuzz
 * harness once crashed on (tests/fuzz/README.md lists them).  Each is read
 * by its reader in a capped child: it must return (no signal, no sanitizer
 * abort) with a status and a message.  A file whose fix is still pending
 * is listed in regress_pending[] and reported as TODO. */
static const struct { const char *file, *pending; } regress_pending[] = {
    { "marker-word-count-overflow.op2",
      OP2_PENDING },
};

static void test_regressions(void)
{
    const char *src = getenv("GMSS_SOURCE_ROOT");
    if (!src) {
        printf("# GMSS_SOURCE_ROOT not set: fuzz regressions not run\n");
        return;
    }
    static const struct { const char *dir; reader_fn rd; } rdr[] = {
        { "op2", gm_op2_read }, { "punch", gm_punch_read },
        { "h5msc", gm_h5msc_read }, { "op4", gm_op4_read },
        { "csv", gm_csv_read },
    };
    int nrun = 0;
    for (size_t k = 0; k < sizeof rdr / sizeof rdr[0]; k++) {
        char dir[1024];
        snprintf(dir, sizeof dir, "%s/tests/fuzz/regressions/%s", src,
                 rdr[k].dir);
        DIR *d = opendir(dir);
        if (!d)
            continue;
        struct dirent *ent;
        while ((ent = readdir(d))) {
            if (ent->d_name[0] == '.')
                continue;
            char path[1400];
            snprintf(path, sizeof path, "%s/%s", dir, ent->d_name);
            if (valgrind_run && strcmp(rdr[k].dir, "h5msc") == 0) {
                /* HDF5 crashes on these in the checking child; memcheck
                 * reports HDF5's invalid read there (test_h5msc.c) */
                printf("# %s/%s skipped under valgrind\n", rdr[k].dir,
                       ent->d_name);
                continue;
            }
            const char *pending = NULL;
            for (size_t i = 0; i < sizeof regress_pending / sizeof regress_pending[0]; i++)
                if (strcmp(regress_pending[i].file, ent->d_name) == 0)
                    pending = regress_pending[i].pending;
            outcome o = run_capped(rdr[k].rd, path);
            char what[512];
            snprintf(what, sizeof what, "fuzz regression %s/%s: reader "
                     "returns %s%s%s", rdr[k].dir, ent->d_name,
                     o.crashed ? "nothing: " : st_name(o.status),
                     o.crashed || o.msg[0] ? ": " : "", o.msg);
            check_known(!o.crashed && o.status != GMSS_E_NOMEM
                            && (o.status == GMSS_OK || o.msg[0]),
                        pending, what);
            nrun++;
        }
        closedir(d);
    }
    CHECK(nrun >= 1, "%d fuzz regression inputs run", nrun);
}

int main(void)
{
    valgrind_run = under_valgrind();
    snprintf(tmpdir, sizeof tmpdir, "/tmp/gmss_test_limits_XXXXXX");
    if (!mkdtemp(tmpdir)) {
        printf("Bail out! mkdtemp: %s\n", strerror(errno));
        return 1;
    }
    if (UNDER_ASAN || valgrind_run)
        printf("# address-space cap not available here (%s): checking "
               "status, message and time only\n",
               UNDER_ASAN ? "AddressSanitizer" : "valgrind");
    test_op2();
    test_op4();
    test_punch();
    test_csv();
    test_h5msc();
    test_regressions();
    rmdir(tmpdir);
    return check_done();
}
