/* test_fds.c — no reader leaks a file descriptor, on success or on any
 * error path.
 *
 * For every reader (OP2, punch, HDF5, OP4, CSV, and the detecting
 * gm_read_any) the open descriptors in /proc/self/fd are counted before and
 * after reads of: a good fixture file, a missing file, a directory, an empty
 * file, garbage, the fixture truncated to half its size, and the fixture cut
 * after its first few bytes.  The count must come back to what it was after
 * every single read (HDF5 keeps a file open as long as any object id in it
 * is open, so a leaked HDF5 id shows up here as a leaked descriptor too).
 * Each read is repeated 3 times so a leak cannot hide in a cached
 * descriptor that is reused.  A FIFO given as the input is refused at
 * once by every reader and by the job file reader (check_fifo).
 */
#include <dirent.h>
#include <errno.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include "check.h"
#include "csv.h"
#include "detect.h"
#include "fixture_h5msc.h"
#include "fixture_op2.h"
#include "fixture_op4.h"
#include "fixture_punch.h"
#include "h5msc.h"
#include "job.h"
#include "op2.h"
#include "op4.h"
#include "punch.h"

typedef int (*reader_fn)(const char *, const gm_read_opts *, gm_file *,
                         gm_err *);

static char tmpdir[256];

static int count_fds(void)
{
    DIR *d = opendir("/proc/self/fd");
    if (!d)
        return -1;
    int n = 0;
    struct dirent *e;
    while ((e = readdir(d)))
        if (e->d_name[0] != '.')
            n++;
    closedir(d);
    return n - 1; /* the DIR's own descriptor */
}

static void tmp_path(char *out, size_t n, const char *name)
{
    snprintf(out, n, "%s/%s", tmpdir, name);
}

static int copy_prefix(const char *from, const char *to, long keep)
{
    FILE *a = fopen(from, "rb");
    if (!a)
        return -1;
    FILE *b = fopen(to, "wb");
    if (!b) {
        fclose(a);
        return -1;
    }
    long size = 0;
    char buf[4096];
    size_t r;
    while ((r = fread(buf, 1, sizeof buf, a)) > 0) {
        size_t w = r;
        if (keep >= 0 && size + (long)w > keep)
            w = (size_t)(keep - size);
        if (fwrite(buf, 1, w, b) != w)
            break;
        size += (long)w;
        if (keep >= 0 && size >= keep)
            break;
    }
    fclose(a);
    return fclose(b);
}

static long file_size(const char *p)
{
    FILE *f = fopen(p, "rb");
    if (!f)
        return -1;
    fseek(f, 0, SEEK_END);
    long n = ftell(f);
    fclose(f);
    return n;
}

static int write_text(const char *path, const char *s)
{
    FILE *f = fopen(path, "wb");
    if (!f)
        return -1;
    fputs(s, f);
    return fclose(f);
}

/* Read path 3 times with rd; check the descriptor count after each, and
 * that the status is success (want_ok 1), an error with a message
 * (want_ok 0) or either (want_ok -1: a text file cut at some byte may still
 * be a valid, shorter file). */
static void check_read(const char *reader, reader_fn rd, const char *what,
                       const char *path, int want_ok)
{
    int before = count_fds();
    int worst = before, st = 0;
    char msg[GM_ERR_MSG_MAX] = "";
    for (int k = 0; k < 3; k++) {
        gm_file f;
        gm_err e;
        gm_err_clear(&e);
        st = rd(path, NULL, &f, &e);
        snprintf(msg, sizeof msg, "%s", e.msg);
        gm_file_free(&f);
        int now = count_fds();
        if (now != before)
            worst = now;
    }
    CHECK(want_ok < 0 ? (st == GMSS_OK || (st < 0 && msg[0]))
                      : want_ok ? st == GMSS_OK : (st < 0 && msg[0]),
          "%s, %s: %s (%d%s%s)", reader, what, want_ok < 0 ? "read or refused" : want_ok ? "read" : "refused",
          st, msg[0] ? ": " : "", msg);
    CHECK(before >= 0 && worst == before,
          "%s, %s: %d descriptors open before, %d after", reader, what, before,
          worst);
}

/* The error paths every reader shares, then a good file and two cuts of
 * it. */
static void check_reader(const char *reader, reader_fn rd, const char *good,
                         int text)
{
    char path[512];
    tmp_path(path, sizeof path, "missing.file");
    check_read(reader, rd, "missing file", path, 0);
    check_read(reader, rd, "a directory", tmpdir, 0);
    tmp_path(path, sizeof path, "empty.file");
    write_text(path, "");
    check_read(reader, rd, "empty file", path, 0);
    tmp_path(path, sizeof path, "garbage.file");
    write_text(path, "\x01\x02\x03garbage, not any format\n\xff\xfe");
    check_read(reader, rd, "garbage", path, 0);
    if (!good)
        return;
    check_read(reader, rd, "good fixture", good, 1);
    long n = file_size(good);
    tmp_path(path, sizeof path, "half.file");
    if (n > 0 && copy_prefix(good, path, n / 2) == 0)
        check_read(reader, rd, "fixture cut in half", path, text ? -1 : 0);
    tmp_path(path, sizeof path, "head.file");
    if (n > 0 && copy_prefix(good, path, 12) == 0)
        check_read(reader, rd, "first 12 bytes of the fixture", path,
                   text ? -1 : 0);
}

/* A FIFO given as an input (issue #21): every reader refuses it at once,
 * naming it, instead of blocking in open(2) for a writer that never comes.
 * Each read runs in a child with a 10 s alarm, so a reader that blocks
 * fails the test instead of hanging it; the descriptor count is checked in
 * the child.  The job file reader too (a FIFO job file). */
static void check_fifo(void)
{
    char fifo[512];
    tmp_path(fifo, sizeof fifo, "input.fifo");
    unlink(fifo);
    if (mkfifo(fifo, 0600) != 0) {
        CHECK(0, "mkfifo %s: %s", fifo, strerror(errno));
        return;
    }
    static const struct {
        const char *name;
        reader_fn fn;
    } rd[] = {{"op2", gm_op2_read},     {"punch", gm_punch_read},
              {"h5msc", gm_h5msc_read}, {"op4", gm_op4_read},
              {"csv", gm_csv_read},     {"read_any", gm_read_any},
              {"job", NULL}};
    for (size_t k = 0; k < sizeof rd / sizeof rd[0]; k++) {
        int pfd[2];
        if (pipe(pfd) != 0)
            break;
        pid_t pid = fork();
        if (pid == 0) {
            close(pfd[0]);
            alarm(10);
            int before = count_fds();
            gm_err e;
            gm_err_clear(&e);
            int st;
            if (rd[k].fn) {
                gm_read_opts o;
                gm_read_opts_default(&o);
                gm_file f;
                st = rd[k].fn(fifo, &o, &f, &e);
                if (!st)
                    gm_file_free(&f);
            } else {
                gm_job job;
                st = job_load(fifo, &job, &e);
                if (!st)
                    job_free(&job);
            }
            char msg[1200];
            int n = snprintf(msg, sizeof msg, "%d %d %s", st,
                             count_fds() - before, e.msg);
            if (write(pfd[1], msg, (size_t)n) != n)
                _exit(3);
            _exit(0);
        }
        close(pfd[1]);
        char msg[1200] = "";
        ssize_t n = pid > 0 ? read(pfd[0], msg, sizeof msg - 1) : -1;
        msg[n > 0 ? n : 0] = '\0';
        close(pfd[0]);
        int ws = 0;
        if (pid > 0)
            waitpid(pid, &ws, 0);
        int st = 0, leak = 1, off = 0;
        sscanf(msg, "%d %d %n", &st, &leak, &off);
        char want[600];
        snprintf(want, sizeof want, "%s: is a FIFO (named pipe), not a "
                 "regular file", fifo);
        CHECK(pid > 0 && WIFEXITED(ws) && WEXITSTATUS(ws) == 0 &&
                  st == GMSS_E_IO && leak == 0 && strstr(msg + off, want),
              "%s: a FIFO input is refused at once, no descriptor left "
              "(child %s, status %d, fds %+d): %s", rd[k].name,
              WIFSIGNALED(ws) ? "killed: blocked" : "exited", st, leak,
              msg + off);
    }
    unlink(fifo);
}

int main(void)
{
    snprintf(tmpdir, sizeof tmpdir, "/tmp/gmss_test_fds_XXXXXX");
    if (!mkdtemp(tmpdir)) {
        printf("Bail out! mkdtemp: %s\n", strerror(errno));
        return 1;
    }
    char op2[512], pch[512], h5[512], op4t[512], op4b[512], csv[512];
    tmp_path(op2, sizeof op2, "good.op2");
    tmp_path(pch, sizeof pch, "good.pch");
    tmp_path(h5, sizeof h5, "good.h5");
    tmp_path(op4t, sizeof op4t, "good_text.op4");
    tmp_path(op4b, sizeof op4b, "good_bin.op4");
    tmp_path(csv, sizeof csv, "good.csv");

    static const int32_t mid[2] = { 1, 2 }, pid[2] = { 5, 7 };
    static const double eig[2] = { 4.0, 16.0 };
    fixture_modes m;
    memset(&m, 0, sizeof m);
    m.subcase = 1;
    m.nmode = 2;
    m.mode_id = mid;
    m.eigenvalue = eig;
    m.with_lama = 1;
    m.with_vectors = 1;
    m.npoint = 2;
    m.point_id = pid;
    gm_err e;
    gm_err_clear(&e);
    int ok_op2 = fixture_op2_write(op2, 0, 4, &m, &e) == 0;

    static const int pmid[1] = { 1 }, ppid[1] = { 10 };
    static const double peig[1] = { 100.0 }, pshape[6] = { 1, 2, 3, 4, 5, 6 };
    fx_punch_set s = { 1, "FDS", 1, pmid, peig, 1, ppid, "G", pshape, 0, NULL,
                       0, NULL, 0, NULL };
    int ok_pch = fx_punch_write(pch, &s, 1, NULL, 0) == 0;

    char why[256];
    int ok_h5 = fx_h5msc_write(h5, FX_H5_PLAIN, why, sizeof why) == 0;

    static const double a[4] = { 1, 2, 0, 3 };
    fx_op4_matrix mat = { "A", 2, 2, 1, a };
    fx_op4_opts ot = { 0, 0, 0, 2, FX_OP4_DENSE };
    fx_op4_opts ob = { 1, 1, 0, 2, FX_OP4_BIGMAT };
    int ok_op4t = fx_op4_write(op4t, &mat, 1, &ot) == 0;
    int ok_op4b = fx_op4_write(op4b, &mat, 1, &ob) == 0;
    int ok_csv = write_text(csv, "time,a\n0,1\n0.5,2\n1,3\n") == 0;
    CHECK(ok_op2 && ok_pch && ok_h5 && ok_op4t && ok_op4b && ok_csv,
          "fixtures written");

    check_reader("op2", gm_op2_read, ok_op2 ? op2 : NULL, 0);
    check_reader("punch", gm_punch_read, ok_pch ? pch : NULL, 1);
    check_reader("h5msc", gm_h5msc_read, ok_h5 ? h5 : NULL, 0);
    check_reader("op4 text", gm_op4_read, ok_op4t ? op4t : NULL, 1);
    check_reader("op4 binary", gm_op4_read, ok_op4b ? op4b : NULL, 0);
    check_reader("csv", gm_csv_read, ok_csv ? csv : NULL, 1);
    const char *goods[] = { op2, pch, h5, op4t, op4b, csv };
    for (size_t i = 0; i < sizeof goods / sizeof goods[0]; i++) {
        char what[64];
        snprintf(what, sizeof what, "good %s", strrchr(goods[i], '/') + 1);
        check_read("read_any", gm_read_any, what, goods[i], 1);
    }
    check_reader("read_any", gm_read_any, NULL, 0);
    check_fifo();

    const char *names[] = { "good.op2", "good.pch", "good.h5",
                            "good_text.op4", "good_bin.op4", "good.csv",
                            "empty.file", "garbage.file", "half.file",
                            "head.file" };
    for (size_t i = 0; i < sizeof names / sizeof names[0]; i++) {
        char p[512];
        tmp_path(p, sizeof p, names[i]);
        unlink(p);
    }
    rmdir(tmpdir);
    return check_done();
}
