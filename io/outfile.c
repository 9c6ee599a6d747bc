/* outfile.c — see outfile.h.
 *
 * Reading order: 1. small helpers (random names, removing a tree without
 * following links); 2. the registry; 3. private directories; 4. one output
 * file; 5. output sets and their journal; 6. tidying a folder. */
#define _GNU_SOURCE 1 /* flock, getrandom, fdopendir, O_NOFOLLOW */

#include "outfile.h"

#include <dirent.h>
#include <errno.h>
#include <fcntl.h>
#include <signal.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/file.h>
#include <sys/random.h>
#include <sys/stat.h>
#include <time.h>
#include <unistd.h>

#define PRIV_PREFIX ".gmss-"
#define PRIV_HEX 12
#define PRIV_TRIES 32
#define TREE_DEPTH_MAX 6  /* PRIV/new/.gmss-PID-X/file is depth 3 */
#define TREE_PASSES 16    /* rounds while a live writer still adds files */
#define JOURNAL_MAGIC "gmss-outset 1"

/* ---- 1. helpers -------------------------------------------------------- */

static char *dup_str(const char *a)
{
    size_t n = strlen(a) + 1;
    char *p = malloc(n);
    if (p)
        memcpy(p, a, n);
    return p;
}

/* 12 hex digits from getrandom(); time, address and a counter if the
 * kernel has none to give (the name is then still unique: mkdir refuses
 * an existing one and the caller retries). */
static void random_hex(char out[PRIV_HEX + 1])
{
    static _Atomic unsigned long counter;
    unsigned char b[PRIV_HEX / 2];
    if (getrandom(b, sizeof b, GRND_NONBLOCK) != (ssize_t)sizeof b) {
        struct timespec t;
        clock_gettime(CLOCK_REALTIME, &t);
        unsigned long long x = (unsigned long long)t.tv_nsec ^
                               ((unsigned long long)t.tv_sec << 20) ^
                               (unsigned long long)(uintptr_t)out ^
                               (unsigned long long)(counter++ * 2654435761UL);
        for (size_t k = 0; k < sizeof b; k++)
            b[k] = (unsigned char)(x >> (8 * k));
    }
    static const char hex[] = "0123456789abcdef";
    for (size_t k = 0; k < sizeof b; k++) {
        out[2 * k] = hex[b[k] >> 4];
        out[2 * k + 1] = hex[b[k] & 15];
    }
    out[PRIV_HEX] = '\0';
}

/* Remove name (relative to directory pfd) and, when it is a directory,
 * everything under it; a symbolic link is removed, never followed. */
static void rm_tree_at(int pfd, const char *name, int depth)
{
    if (unlinkat(pfd, name, 0) == 0 || errno == ENOENT)
        return;
    if (depth > TREE_DEPTH_MAX)
        return;
    int fd = openat(pfd, name, O_RDONLY | O_DIRECTORY | O_NOFOLLOW |
                    O_CLOEXEC);
    if (fd < 0)
        return;
    for (int pass = 0; pass < TREE_PASSES; pass++) {
        int dfd = dup(fd);
        DIR *d = dfd >= 0 ? fdopendir(dfd) : NULL;
        if (!d) {
            if (dfd >= 0)
                close(dfd);
            break;
        }
        rewinddir(d);
        struct dirent *de;
        while ((de = readdir(d)) != NULL)
            if (strcmp(de->d_name, ".") && strcmp(de->d_name, ".."))
                rm_tree_at(fd, de->d_name, depth + 1);
        closedir(d);
        if (unlinkat(pfd, name, AT_REMOVEDIR) == 0 || errno != ENOTEMPTY)
            break;
    }
    close(fd);
}

static void rm_tree(const char *path)
{
    rm_tree_at(AT_FDCWD, path, 0);
}

/* Remove a private directory: its lock file last, so that a process
 * killed part way leaves a locked-looking directory only while it lives
 * (gm_out_tidy then finds the lock free), or an empty one. */
static void rm_priv(const char *path)
{
    int fd = open(path, O_RDONLY | O_DIRECTORY | O_NOFOLLOW | O_CLOEXEC);
    if (fd < 0)
        return;
    int dfd = dup(fd);
    DIR *d = dfd >= 0 ? fdopendir(dfd) : NULL;
    if (d) {
        struct dirent *de;
        while ((de = readdir(d)) != NULL)
            if (strcmp(de->d_name, ".") && strcmp(de->d_name, "..") &&
                strcmp(de->d_name, "lock"))
                rm_tree_at(fd, de->d_name, 1);
        closedir(d);
    } else if (dfd >= 0)
        close(dfd);
    unlinkat(fd, "lock", 0);
    close(fd);
    if (rmdir(path) != 0 && errno == ENOTEMPTY)
        rm_tree(path); /* a writer added a file meanwhile */
}

/* The folder of path ("." for a bare name) into buf. */
static int dir_of(const char *path, char *buf, size_t cap)
{
    const char *slash = strrchr(path, '/');
    int n = !slash ? snprintf(buf, cap, ".")
            : slash == path ? snprintf(buf, cap, "/")
                            : snprintf(buf, cap, "%.*s", (int)(slash - path),
                                       path);
    return n < 0 || (size_t)n >= cap ? -1 : 0;
}

static const char *leaf_of(const char *path)
{
    const char *slash = strrchr(path, '/');
    return slash ? slash + 1 : path;
}

static void fsync_dir(const char *dir)
{
    int fd = open(dir, O_RDONLY | O_DIRECTORY | O_CLOEXEC);
    if (fd >= 0) {
        (void)fsync(fd);
        close(fd);
    }
}

/* ---- 2. the registry ---------------------------------------------------- */

static _Thread_local gm_outreg *current_reg;

void gm_outreg_init(gm_outreg *r)
{
    memset(r, 0, sizeof *r);
    pthread_mutex_init(&r->mu, NULL);
}

void gm_outreg_destroy(gm_outreg *r)
{
    for (size_t k = 0; k < r->n; k++)
        free(r->dirs[k]);
    free(r->dirs);
    pthread_mutex_destroy(&r->mu);
}

void gm_outreg_interrupt(gm_outreg *r)
{
    pthread_mutex_lock(&r->mu);
    r->interrupted = 1;
    for (size_t k = 0; k < r->n; k++) {
        rm_priv(r->dirs[k]);
        free(r->dirs[k]);
    }
    r->n = 0;
    pthread_mutex_unlock(&r->mu);
}

void gm_outreg_reset(gm_outreg *r)
{
    pthread_mutex_lock(&r->mu);
    r->interrupted = 0;
    pthread_mutex_unlock(&r->mu);
}

gm_outreg *gm_outreg_enter(gm_outreg *r)
{
    gm_outreg *p = current_reg;
    current_reg = r;
    return p;
}

void gm_outreg_leave(gm_outreg *previous)
{
    current_reg = previous;
}

static void reg_forget(gm_outreg *r, const char *path)
{
    for (size_t k = 0; k < r->n; k++)
        if (strcmp(r->dirs[k], path) == 0) {
            free(r->dirs[k]);
            r->dirs[k] = r->dirs[--r->n];
            return;
        }
}

/* ---- 3. private directories ---------------------------------------------- */

int gm_privdir_make(gm_privdir *d, const char *dir, gm_err *e)
{
    memset(d, 0, sizeof *d);
    d->lock_fd = -1;
    d->reg = current_reg;
    gm_outreg *r = d->reg;
    if (r)
        pthread_mutex_lock(&r->mu);
    int s = GMSS_OK;
    if (r && r->interrupted)
        s = gm_err_set(e, GMSS_E_CANCELLED, "%s: the call was interrupted "
                       "(its temporaries are removed)", dir);
    int made = 0, err = 0;
    for (int t = 0; !s && t < PRIV_TRIES && !made; t++) {
        char hex[PRIV_HEX + 1];
        random_hex(hex);
        int n = snprintf(d->path, sizeof d->path, "%s/" PRIV_PREFIX "%ld-%s",
                         dir, (long)getpid(), hex);
        if (n < 0 || (size_t)n >= sizeof d->path)
            s = gm_err_set(e, GMSS_E_LIMIT, "%s: output path too long", dir);
        else if (mkdir(d->path, 0700) == 0)
            made = 1;
        else if ((err = errno) != EEXIST)
            break;
    }
    if (!s && !made)
        s = gm_err_set(e, GMSS_E_IO, "%s: cannot create a private directory "
                       "for the output: %s", dir, strerror(err ? err : EEXIST));
    if (!s && r) {
        char **p = r->n < r->cap ? r->dirs
                   : realloc(r->dirs, (r->cap * 2 + 4) * sizeof *p);
        char *c = p ? dup_str(d->path) : NULL;
        if (p && p != r->dirs) {
            r->dirs = p;
            r->cap = r->cap * 2 + 4;
        }
        if (c)
            r->dirs[r->n++] = c;
        else {
            rmdir(d->path);
            s = gm_err_set(e, GMSS_E_NOMEM, "out of memory");
        }
    }
    if (r)
        pthread_mutex_unlock(&r->mu);
    if (s) {
        d->path[0] = '\0';
        return s;
    }
    /* the lock: held while the directory is in use, it tells gm_out_tidy
       that the owner lives (the kernel releases it however the process
       ends).  Made as lock.new, locked, then renamed: "lock" is never seen
       unlocked while its owner lives. */
    char lp[sizeof d->path + 16], np[sizeof d->path + 16], host[256] = "";
    snprintf(lp, sizeof lp, "%s/lock", d->path);
    snprintf(np, sizeof np, "%s/lock.new", d->path);
    int fd = open(np, O_RDWR | O_CREAT | O_EXCL | O_NOFOLLOW | O_CLOEXEC,
                  0600);
    if (fd >= 0 && flock(fd, LOCK_EX | LOCK_NB) == 0) {
        gethostname(host, sizeof host - 1);
        char txt[320];
        int n = snprintf(txt, sizeof txt, "%ld %s\n", (long)getpid(), host);
        if (write(fd, txt, (size_t)n) == n && rename(np, lp) == 0)
            d->lock_fd = fd;
    }
    if (d->lock_fd < 0) {
        /* no flock here: no lock file, gm_out_tidy goes by PID and age */
        if (fd >= 0)
            close(fd);
        unlink(np);
    }
    return GMSS_OK;
}

void gm_privdir_remove(gm_privdir *d)
{
    if (!d->path[0])
        return;
    if (d->reg)
        pthread_mutex_lock(&d->reg->mu);
    rm_priv(d->path);
    if (d->reg) {
        reg_forget(d->reg, d->path);
        pthread_mutex_unlock(&d->reg->mu);
    }
    if (d->lock_fd >= 0)
        close(d->lock_fd);
    d->lock_fd = -1;
    d->path[0] = '\0';
}

/* The registry's lock around a commit (none without a registry). */
static int commit_lock(gm_outreg *r, const char *what, gm_err *e)
{
    if (!r)
        return GMSS_OK;
    pthread_mutex_lock(&r->mu);
    if (!r->interrupted)
        return GMSS_OK;
    pthread_mutex_unlock(&r->mu);
    return gm_err_set(e, GMSS_E_CANCELLED, "%s: not written: the call was "
                      "interrupted", what);
}

static void commit_unlock(gm_outreg *r)
{
    if (r)
        pthread_mutex_unlock(&r->mu);
}

/* ---- 4. one output file ---------------------------------------------------- */

int gm_out_check_target(const char *path, int force, const char *exists_hint,
                        gm_err *e)
{
    struct stat sb;
    if (lstat(path, &sb) != 0) {
        if (errno == ENOENT)
            return GMSS_OK;
        return gm_err_set(e, GMSS_E_IO, "%s: cannot check the output name: "
                          "%s", path, strerror(errno));
    }
    if (S_ISLNK(sb.st_mode)) {
        char to[512];
        ssize_t n = readlink(path, to, sizeof to - 1);
        to[n > 0 ? n : 0] = '\0';
        return gm_err_set(e, GMSS_E_IO, "%s is a symbolic link (to %s): gmss "
                          "neither writes through nor replaces a link; remove "
                          "it or choose another output name", path,
                          n > 0 ? to : "?");
    }
    if (S_ISDIR(sb.st_mode))
        return gm_err_set(e, GMSS_E_IO, "%s is a directory: cannot replace "
                          "it with the output", path);
    if (!S_ISREG(sb.st_mode))
        return gm_err_set(e, GMSS_E_IO, "%s is not a regular file (a FIFO, "
                          "socket or device): cannot replace it with the "
                          "output", path);
    if (!force)
        return gm_err_set(e, GMSS_E_IO, "%s exists%s", path,
                          exists_hint ? exists_hint : "");
    return GMSS_OK;
}

int gm_outfile_begin(gm_outfile *o, const char *path, int force, gm_err *e)
{
    memset(o, 0, sizeof *o);
    o->fd = -1;
    o->d.lock_fd = -1;
    if (!path || !*path)
        return gm_err_set(e, GMSS_E_ARG, "write: empty output path");
    if (strlen(path) >= sizeof o->path)
        return gm_err_set(e, GMSS_E_ARG, "write: output path too long (%zu "
                          "characters)", strlen(path));
    snprintf(o->path, sizeof o->path, "%s", path);
    o->force = force != 0;
    int s = gm_out_check_target(path, o->force, ": pass force to replace it",
                                e);
    if (s)
        return gm_err_prefix(e, "write: ");
    char dir[GM_OUT_PATH_MAX];
    if (dir_of(path, dir, sizeof dir))
        return gm_err_set(e, GMSS_E_ARG, "write: output path too long");
    gm_out_tidy(dir, NULL);
    s = gm_privdir_make(&o->d, dir, e);
    if (s)
        return gm_err_prefix(e, "write %s: ", path);
    o->active = 1;
    int n = snprintf(o->tmp, sizeof o->tmp, "%s/%s", o->d.path,
                     leaf_of(path));
    if (n < 0 || (size_t)n >= sizeof o->tmp) {
        gm_outfile_abort(o);
        return gm_err_set(e, GMSS_E_ARG, "write: output path too long");
    }
    o->fd = open(o->tmp, O_WRONLY | O_CREAT | O_EXCL | O_NOFOLLOW |
                 O_CLOEXEC, 0666);
    if (o->fd < 0) {
        int err = errno;
        gm_outfile_abort(o);
        return gm_err_set(e, GMSS_E_IO, "write %s: cannot create the "
                          "temporary %s: %s", path, o->tmp, strerror(err));
    }
    return GMSS_OK;
}

void gm_outfile_release_fd(gm_outfile *o)
{
    if (o->fd >= 0) {
        close(o->fd);
        o->fd = -1;
    }
}

void gm_outfile_abort(gm_outfile *o)
{
    gm_outfile_release_fd(o);
    if (o->active) {
        gm_privdir_remove(&o->d);
        o->active = 0;
    }
}

/* Move the finished file tmp onto final: rename (force) or link (the
 * no-replace move; rename after a check where there are no hard links). */
static int place(const char *tmp, const char *final, int force, int *err)
{
    if (force) {
        if (rename(tmp, final) == 0)
            return 0;
        *err = errno;
        return -1;
    }
    if (link(tmp, final) == 0) {
        unlink(tmp);
        return 0;
    }
    *err = errno;
    if (*err == EEXIST)
        return -1;
    struct stat sb;
    if (lstat(final, &sb) == 0) {
        *err = EEXIST;
        return -1;
    }
    if (rename(tmp, final) == 0)
        return 0;
    *err = errno;
    return -1;
}

int gm_outfile_commit(gm_outfile *o, gm_err *e)
{
    if (!o->active)
        return gm_err_set(e, GMSS_E_ARG, "write %s: nothing to commit",
                          o->path);
    if (o->d.reg) {
        pthread_mutex_lock(&o->d.reg->mu);
        int intr = o->d.reg->interrupted;
        pthread_mutex_unlock(&o->d.reg->mu);
        if (intr) {
            gm_outfile_abort(o);
            return gm_err_set(e, GMSS_E_CANCELLED, "write %s: not written: "
                              "the call was interrupted", o->path);
        }
    }
    int fd = o->fd >= 0 ? o->fd
                        : open(o->tmp, O_RDONLY | O_NOFOLLOW | O_CLOEXEC);
    if (fd < 0 || fsync(fd) != 0) {
        int err = errno;
        if (fd >= 0 && fd != o->fd)
            close(fd);
        gm_outfile_abort(o);
        return gm_err_set(e, GMSS_E_IO, "write %s: cannot flush %s: %s",
                          o->path, o->tmp, strerror(err));
    }
    if (fd != o->fd)
        close(fd);
    if (o->fd >= 0) {
        int rc = close(o->fd);
        o->fd = -1;
        if (rc != 0) {
            int err = errno;
            gm_outfile_abort(o);
            return gm_err_set(e, GMSS_E_IO, "write %s: closing %s failed: %s",
                              o->path, o->tmp, strerror(err));
        }
    }
    int s = commit_lock(o->d.reg, o->path, e);
    if (!s)
        s = gm_out_check_target(o->path, o->force, " (it appeared while the "
                                "file was written; pass force to replace it)",
                                e);
    int err = 0;
    if (!s && place(o->tmp, o->path, o->force, &err) != 0)
        s = err == EEXIST
                ? gm_err_set(e, GMSS_E_IO, "write %s: file exists (pass "
                             "force to replace it)", o->path)
                : gm_err_set(e, GMSS_E_IO, "write %s: cannot move %s onto "
                             "it: %s", o->path, o->tmp, strerror(err));
    else if (s)
        gm_err_prefix(e, "write: ");
    if (o->d.reg) {
        /* unregister under the lock the commit holds */
        rm_priv(o->d.path);
        reg_forget(o->d.reg, o->d.path);
    }
    commit_unlock(o->d.reg);
    o->d.reg = NULL;
    gm_privdir_remove(&o->d);
    o->active = 0;
    return s;
}

/* ---- 5. output sets ------------------------------------------------------------ */

void gm_outset_init(gm_outset *s, const char *dir, int force)
{
    memset(s, 0, sizeof *s);
    snprintf(s->dir, sizeof s->dir, "%s", dir);
    s->force = force != 0;
    s->d.lock_fd = -1;
}

static int sub_path(char *buf, size_t cap, const char *priv, const char *sub,
                    const char *leaf)
{
    int n = snprintf(buf, cap, "%s/%s%s%s", priv, sub, leaf ? "/" : "",
                     leaf ? leaf : "");
    return n < 0 || (size_t)n >= cap ? -1 : 0;
}

int gm_outset_reserve(gm_outset *s, const char *final, char *tmp, size_t cap,
                      gm_err *e)
{
    size_t dl = strlen(s->dir);
    if (strncmp(final, s->dir, dl) != 0 || final[dl] != '/' ||
        strchr(final + dl + 1, '/'))
        return gm_err_set(e, GMSS_E_ARG, "output %s is not in the output "
                          "folder %s", final, s->dir);
    int st = gm_out_check_target(final, s->force, ": set [outputs] force = "
                                 "yes to replace it", e);
    if (st)
        return st;
    for (size_t i = 0; i < s->n; i++)
        if (strcmp(s->item[i].final, final) == 0)
            return gm_err_set(e, GMSS_E_ARG, "output %s would be written "
                              "twice by this run", final);
    char p[GM_OUT_PATH_MAX + 64];
    if (!s->have_dir) {
        st = gm_privdir_make(&s->d, s->dir, e);
        if (st)
            return gm_err_prefix(e, "%s: ", final);
        s->have_dir = 1;
        if (sub_path(p, sizeof p, s->d.path, "new", NULL) ||
            mkdir(p, 0700) != 0 ||
            sub_path(p, sizeof p, s->d.path, "old", NULL) ||
            mkdir(p, 0700) != 0)
            return gm_err_set(e, GMSS_E_IO, "%s: cannot create %s: %s", final,
                              p, strerror(errno));
    }
    const char *leaf = final + dl + 1;
    if (sub_path(p, sizeof p, s->d.path, "new", leaf) || strlen(p) >= cap)
        return gm_err_set(e, GMSS_E_LIMIT, "output path too long: %s", final);
    gm_outset_item *q = realloc(s->item, (s->n + 1) * sizeof *q);
    if (!q)
        return gm_err_set(e, GMSS_E_NOMEM, "out of memory");
    s->item = q;
    gm_outset_item it;
    memset(&it, 0, sizeof it);
    it.final = dup_str(final);
    if (!it.final)
        return gm_err_set(e, GMSS_E_NOMEM, "out of memory");
    it.leaf = it.final + dl + 1;
    s->item[s->n++] = it;
    snprintf(tmp, cap, "%s", p);
    return GMSS_OK;
}

void gm_outset_discard(gm_outset *s)
{
    if (s->have_dir)
        gm_privdir_remove(&s->d);
    s->have_dir = 0;
    for (size_t i = 0; i < s->n; i++)
        free(s->item[i].final);
    free(s->item);
    s->item = NULL;
    s->n = 0;
}

static void hook(gm_outset *s, int step)
{
    if (s->step_hook)
        s->step_hook(s->step_user, step);
}

/* Is the file at final the new file of item it (same device and inode)? */
static int is_placed(const gm_outset_item *it)
{
    struct stat sb;
    return lstat(it->final, &sb) == 0 &&
           (unsigned long long)sb.st_dev == it->dev &&
           (unsigned long long)sb.st_ino == it->ino;
}

/* Put the folder back as it was: every placed new file off its name (the
 * old file back where there was one), every backup back or dropped. */
static void set_roll_back(const char *priv, gm_outset_item *item, size_t n)
{
    char old[GM_OUT_PATH_MAX + 64];
    for (size_t i = 0; i < n; i++) {
        gm_outset_item *it = &item[i];
        int have_old = !sub_path(old, sizeof old, priv, "old", it->leaf) &&
                       access(old, F_OK) == 0;
        if (it->placed || is_placed(it)) {
            if (have_old)
                rename(old, it->final);
            else
                unlink(it->final);
        } else if (have_old) {
            struct stat sb;
            if (lstat(it->final, &sb) != 0)
                rename(old, it->final); /* moved there: back */
            else
                unlink(old);            /* a second link: drop it */
        }
        it->placed = 0;
    }
}

/* Write priv/journal: the set's leaves with their new files' inodes. */
static int journal_write(const char *priv, const gm_outset_item *item,
                         size_t n, int force, int *err)
{
    char tp[GM_OUT_PATH_MAX + 64], jp[GM_OUT_PATH_MAX + 64];
    if (sub_path(tp, sizeof tp, priv, "journal.part", NULL) ||
        sub_path(jp, sizeof jp, priv, "journal", NULL)) {
        *err = ENAMETOOLONG;
        return -1;
    }
    int fd = open(tp, O_WRONLY | O_CREAT | O_EXCL | O_NOFOLLOW | O_CLOEXEC,
                  0600);
    FILE *fp = fd >= 0 ? fdopen(fd, "w") : NULL;
    if (!fp) {
        *err = errno;
        if (fd >= 0)
            close(fd);
        return -1;
    }
    fprintf(fp, "%s\nforce %d\n", JOURNAL_MAGIC, force);
    for (size_t i = 0; i < n; i++)
        fprintf(fp, "%llu %llu %s\n", item[i].dev, item[i].ino, item[i].leaf);
    int bad = fflush(fp) != 0 || fsync(fileno(fp)) != 0;
    if (bad)
        *err = errno;
    if (fclose(fp) != 0 && !bad) {
        bad = 1;
        *err = errno;
    }
    if (!bad && rename(tp, jp) != 0) {
        bad = 1;
        *err = errno;
    }
    if (bad) {
        unlink(tp);
        return -1;
    }
    fsync_dir(priv);
    return 0;
}

int gm_outset_commit(gm_outset *s, const gm_log *log, gm_err *e)
{
    if (s->n == 0) {
        gm_outset_discard(s);
        return GMSS_OK;
    }
    gm_outreg *reg = s->d.reg;
    int st = commit_lock(reg, "outputs", e);
    if (st) {
        gm_outset_discard(s);
        return st;
    }
    const char *priv = s->d.path;
    char nw[GM_OUT_PATH_MAX + 64], old[GM_OUT_PATH_MAX + 64];
    /* 1: the new files, flushed; their inodes for the journal */
    for (size_t i = 0; i < s->n && !st; i++) {
        gm_outset_item *it = &s->item[i];
        struct stat sb;
        int fd = sub_path(nw, sizeof nw, priv, "new", it->leaf)
                     ? -1
                     : open(nw, O_RDONLY | O_NOFOLLOW | O_CLOEXEC);
        if (fd < 0 || fstat(fd, &sb) != 0 || !S_ISREG(sb.st_mode) ||
            fsync(fd) != 0)
            st = gm_err_set(e, GMSS_E_IO, "%s: its written file %s is "
                            "missing or unreadable: %s", it->final, nw,
                            strerror(fd < 0 ? errno : errno ? errno : EIO));
        else {
            it->dev = (unsigned long long)sb.st_dev;
            it->ino = (unsigned long long)sb.st_ino;
        }
        if (fd >= 0)
            close(fd);
    }
    /* 2: every file replaced is kept in old/ (a second hard link; moved
       there where the file system has none) */
    for (size_t i = 0; i < s->n && !st; i++) {
        gm_outset_item *it = &s->item[i];
        st = gm_out_check_target(it->final, s->force, " (it appeared while "
                                 "the run worked): set [outputs] force = yes "
                                 "to replace it", e);
        struct stat sb;
        if (st || lstat(it->final, &sb) != 0)
            continue;
        if (sub_path(old, sizeof old, priv, "old", it->leaf))
            st = gm_err_set(e, GMSS_E_LIMIT, "output path too long: %s",
                            it->final);
        else if (link(it->final, old) == 0)
            it->backup = 1;
        else if ((errno == EPERM || errno == ENOTSUP || errno == ENOSYS ||
                  errno == EMLINK || errno == EOPNOTSUPP) &&
                 rename(it->final, old) == 0)
            it->backup = it->moved = 1;
        else
            st = gm_err_set(e, GMSS_E_IO, "%s: cannot keep the file it "
                            "replaces until every output is written: %s",
                            it->final, strerror(errno));
    }
    if (!st)
        hook(s, 0);
    /* 3: the journal — from here on the set is complete and an interrupted
       commit is finished by the next gm_out_tidy */
    int err = 0;
    if (!st && journal_write(priv, s->item, s->n, s->force, &err) != 0)
        st = gm_err_set(e, GMSS_E_IO, "%s: cannot write the commit journal "
                        "in %s: %s", s->dir, priv, strerror(err));
    if (!st)
        hook(s, 1);
    /* 4: the new files onto their names */
    for (size_t i = 0; i < s->n && !st; i++) {
        gm_outset_item *it = &s->item[i];
        sub_path(nw, sizeof nw, priv, "new", it->leaf);
        if (place(nw, it->final, s->force, &err) == 0) {
            it->placed = 1;
            hook(s, 2 + (int)i);
            continue;
        }
        st = err == EEXIST
                 ? gm_err_set(e, GMSS_E_IO, "%s exists (it appeared while "
                              "the run worked): set [outputs] force = yes "
                              "to replace it", it->final)
                 : gm_err_set(e, GMSS_E_IO, "%s: cannot move %s onto it: %s",
                              it->final, nw, strerror(err));
    }
    if (st)
        set_roll_back(priv, s->item, s->n);
    fsync_dir(s->dir);
    /* 5: the private directory (journal, backups) goes */
    if (reg) {
        rm_priv(priv);
        reg_forget(reg, priv);
    }
    commit_unlock(reg);
    s->d.reg = NULL;
    for (size_t i = 0; i < s->n && !st; i++)
        gm_logf(log, GMSS_LOG_INFO, "wrote %s", s->item[i].final);
    gm_outset_discard(s);
    if (st)
        return gm_err_prefix(e, "outputs not written (none of this run's "
                             "outputs was kept): ");
    return GMSS_OK;
}

/* ---- 6. tidying a folder ----------------------------------------------------------- */

/* PID of a private directory's name ".gmss-PID-HEX12", or -1. */
static long priv_name_pid(const char *name)
{
    size_t pl = strlen(PRIV_PREFIX);
    if (strncmp(name, PRIV_PREFIX, pl) != 0)
        return -1;
    const char *p = name + pl;
    long pid = 0;
    int nd = 0;
    while (*p >= '0' && *p <= '9' && nd < 10) {
        pid = pid * 10 + (*p++ - '0');
        nd++;
    }
    if (nd == 0 || *p++ != '-')
        return -1;
    for (int k = 0; k < PRIV_HEX; k++, p++)
        if (!((*p >= '0' && *p <= '9') || (*p >= 'a' && *p <= 'f')))
            return -1;
    return *p ? -1 : pid;
}

static int dir_empty(const char *path)
{
    DIR *d = opendir(path);
    if (!d)
        return 0;
    int n = 0;
    struct dirent *de;
    while ((de = readdir(d)) != NULL)
        n += strcmp(de->d_name, ".") && strcmp(de->d_name, "..");
    closedir(d);
    return n == 0;
}

static int pid_running(long pid)
{
    return pid > 0 && (kill((pid_t)pid, 0) == 0 || errno == EPERM);
}

/* Is the private directory priv (named for pid) abandoned?  1 yes (the
 * lock, when there is one, is then held in *lock_fd), 0 no. */
static int priv_abandoned(const char *priv, long pid, int *lock_fd)
{
    *lock_fd = -1;
    char lp[GM_OUT_PATH_MAX + 64];
    if (sub_path(lp, sizeof lp, priv, "lock", NULL))
        return 0;
    int fd = open(lp, O_RDONLY | O_NOFOLLOW | O_CLOEXEC);
    if (fd < 0) {
        /* no lock file (not yet, or no more): a process gone, and the
           directory empty (its owner was removing it) or old */
        struct stat sb;
        return errno == ENOENT && !pid_running(pid) &&
               lstat(priv, &sb) == 0 &&
               (dir_empty(priv) ||
                time(NULL) - sb.st_mtime > GM_OUT_LOCK_GRACE_S);
    }
    char txt[320] = "", host[256] = "";
    ssize_t n = read(fd, txt, sizeof txt - 1);
    txt[n > 0 ? n : 0] = '\0';
    gethostname(host, sizeof host - 1);
    const char *h = strchr(txt, ' ');
    if (h) {
        size_t hl = strcspn(h + 1, "\n");
        if (hl != strlen(host) || strncmp(h + 1, host, hl) != 0) {
            close(fd); /* another machine's: not ours to judge */
            return 0;
        }
    }
    if (flock(fd, LOCK_EX | LOCK_NB) == 0) {
        *lock_fd = fd;
        return 1;
    }
    int busy = errno == EWOULDBLOCK;
    close(fd);
    if (busy)
        return 0;
    /* no flock on this file system: the PID decides */
    struct stat sb;
    return !pid_running(pid) && lstat(priv, &sb) == 0 &&
           time(NULL) - sb.st_mtime > GM_OUT_LOCK_GRACE_S;
}

/* Roll an interrupted set commit of a dead process forward (or back, when
 * a name it needs was taken since without force).  1 forward, 0 back. */
static int set_recover(const char *dir, const char *priv, const gm_log *log)
{
    char jp[GM_OUT_PATH_MAX + 64];
    if (sub_path(jp, sizeof jp, priv, "journal", NULL))
        return -1;
    FILE *fp = fopen(jp, "re");
    gm_outset_item *item = NULL;
    size_t n = 0;
    int force = 1, ok = fp != NULL;
    char line[GM_OUT_PATH_MAX + 64];
    if (ok && (!fgets(line, sizeof line, fp) ||
               strncmp(line, JOURNAL_MAGIC, strlen(JOURNAL_MAGIC)) != 0 ||
               !fgets(line, sizeof line, fp) ||
               sscanf(line, "force %d", &force) != 1))
        ok = 0;
    while (ok && fgets(line, sizeof line, fp)) {
        unsigned long long dev, ino;
        int off = 0;
        line[strcspn(line, "\n")] = '\0';
        if (sscanf(line, "%llu %llu %n", &dev, &ino, &off) != 2 || !off ||
            !line[off] || strchr(line + off, '/')) {
            ok = 0;
            break;
        }
        gm_outset_item *q = realloc(item, (n + 1) * sizeof *q);
        char *f = q ? malloc(strlen(dir) + strlen(line + off) + 2) : NULL;
        if (!f) {
            item = q ? q : item;
            ok = 0;
            break;
        }
        item = q;
        sprintf(f, "%s/%s", dir, line + off);
        memset(&item[n], 0, sizeof item[n]);
        item[n].final = f;
        item[n].leaf = f + strlen(dir) + 1;
        item[n].dev = dev;
        item[n].ino = ino;
        n++;
    }
    if (fp)
        fclose(fp);
    int forward = ok;
    char nw[GM_OUT_PATH_MAX + 64];
    for (size_t i = 0; forward && i < n; i++) {
        gm_outset_item *it = &item[i];
        if (is_placed(it)) {
            it->placed = 1;
            continue;
        }
        int err = 0;
        if (sub_path(nw, sizeof nw, priv, "new", it->leaf) ||
            place(nw, it->final, force, &err) != 0)
            forward = 0;
        else
            it->placed = 1;
    }
    if (!forward && ok)
        set_roll_back(priv, item, n);
    if (ok)
        gm_logf(log, GMSS_LOG_NOTICE, "%s: a gmss process was stopped while "
                "it moved its %zu outputs into place; %s", dir, n,
                forward ? "the move is completed (every output was written "
                          "in full before it began)"
                        : "the folder is put back as it was (a name it "
                          "needed is taken)");
    for (size_t i = 0; i < n; i++)
        free(item[i].final);
    free(item);
    return ok ? forward : -1;
}

/* A private directory without a journal: its backups go back (a file moved
 * there, where the file system has no hard links) or are dropped. */
static void set_abandon(const char *dir, const char *priv)
{
    char od[GM_OUT_PATH_MAX + 64];
    if (sub_path(od, sizeof od, priv, "old", NULL))
        return;
    DIR *d = opendir(od);
    if (!d)
        return;
    struct dirent *de;
    while ((de = readdir(d)) != NULL) {
        if (!strcmp(de->d_name, ".") || !strcmp(de->d_name, ".."))
            continue;
        char f[GM_OUT_PATH_MAX + 64], o[2 * GM_OUT_PATH_MAX];
        struct stat sb;
        if (snprintf(f, sizeof f, "%s/%s", dir, de->d_name) >= (int)sizeof f)
            continue;
        snprintf(o, sizeof o, "%s/%s", od, de->d_name);
        if (lstat(f, &sb) != 0)
            rename(o, f);
    }
    closedir(d);
}

int gm_out_tidy(const char *dir, const gm_log *log)
{
    DIR *d = opendir(dir);
    if (!d)
        return 0;
    int removed = 0;
    struct dirent *de;
    while ((de = readdir(d)) != NULL) {
        long pid = priv_name_pid(de->d_name);
        if (pid < 0)
            continue;
        char priv[GM_OUT_PATH_MAX + 64];
        struct stat sb;
        if (snprintf(priv, sizeof priv, "%s/%s", dir, de->d_name) >=
                (int)sizeof priv ||
            lstat(priv, &sb) != 0 || !S_ISDIR(sb.st_mode) ||
            sb.st_uid != geteuid())
            continue;
        int lock_fd;
        if (!priv_abandoned(priv, pid, &lock_fd))
            continue;
        char jp[GM_OUT_PATH_MAX + 64];
        int rec = -1;
        if (!sub_path(jp, sizeof jp, priv, "journal", NULL) &&
            access(jp, F_OK) == 0)
            rec = set_recover(dir, priv, log);
        if (rec < 0)
            set_abandon(dir, priv);
        rm_priv(priv);
        if (lock_fd >= 0)
            close(lock_fd);
        gm_logf(log, GMSS_LOG_NOTICE, "%s: removed the temporary files of "
                "gmss process %ld, which is no longer running", priv, pid);
        removed++;
    }
    closedir(d);
    return removed;
}
