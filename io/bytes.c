/* bytes.c — see bytes.h. */
#include "bytes.h"

#include <errno.h>
#include <fcntl.h>
#include <stdio.h>
#include <sys/mman.h>
#include <sys/stat.h>
#include <unistd.h>

static int map_open(gm_map *m, const char *path, int map, gm_err *e);

int gm_open_regular(const char *path, struct stat *st, gm_err *e)
{
    int fd = open(path, O_RDONLY | O_CLOEXEC | O_NONBLOCK | O_NOCTTY);
    if (fd < 0) {
        gm_err_set(e, GMSS_E_IO, "%s: cannot open: %s", path,
                   strerror(errno));
        return -1;
    }
    if (fstat(fd, st) != 0) {
        int err = errno;
        close(fd);
        gm_err_set(e, GMSS_E_IO, "%s: cannot stat: %s", path, strerror(err));
        return -1;
    }
    const char *what = S_ISREG(st->st_mode)    ? NULL
                       : S_ISDIR(st->st_mode)  ? "is a directory, not a file"
                       : S_ISFIFO(st->st_mode) ? "is a FIFO (named pipe), not "
                                                 "a regular file"
                       : S_ISSOCK(st->st_mode) ? "is a socket, not a regular "
                                                 "file"
                       : S_ISCHR(st->st_mode) || S_ISBLK(st->st_mode)
                           ? "is a device, not a regular file"
                           : "not a regular file";
    if (what) {
        close(fd);
        if (S_ISDIR(st->st_mode))
            gm_err_set(e, GMSS_E_IO, "%s: %s", path, what);
        else
            gm_err_set(e, GMSS_E_IO, "%s: %s: gmss reads files it can map "
                       "and read twice", path, what);
        return -1;
    }
    int fl = fcntl(fd, F_GETFL);
    if (fl != -1)
        (void)fcntl(fd, F_SETFL, fl & ~O_NONBLOCK);
    return fd;
}

int gm_map_open(gm_map *m, const char *path, gm_err *e)
{
    return map_open(m, path, 1, e);
}

int gm_map_open_pread(gm_map *m, const char *path, gm_err *e)
{
    return map_open(m, path, 0, e);
}

static int map_open(gm_map *m, const char *path, int map, gm_err *e)
{
    memset(m, 0, sizeof *m);
    m->fd = -1;
    snprintf(m->path, sizeof m->path, "%s", path);
    struct stat st;
    int fd = gm_open_regular(path, &st, e);
    if (fd < 0)
        return GMSS_E_IO;
    m->size = (int64_t)st.st_size;
    if (m->size == 0) {
        close(fd);
        return GMSS_OK;
    }
    if (!map) {
        m->fd = fd;
        return GMSS_OK;
    }
    void *p = mmap(NULL, (size_t)st.st_size, PROT_READ, MAP_PRIVATE, fd, 0);
    int err = errno;
    if (p == MAP_FAILED) {
        close(fd);
        return gm_err_set(e, GMSS_E_IO, "%s: cannot map %lld bytes: %s", path,
                          (long long)m->size, strerror(err));
    }
    m->p = p;
    m->fd = fd;
    return GMSS_OK;
}

void gm_map_sequential(const gm_map *m)
{
    if (m->p)
        (void)posix_madvise((void *)m->p, (size_t)m->size, POSIX_MADV_SEQUENTIAL);
}

void gm_map_close(gm_map *m)
{
    if (m->p)
        munmap((void *)m->p, (size_t)m->size);
    if (m->fd >= 0)
        close(m->fd);
    m->fd = -1;
    m->p = NULL;
    m->size = 0;
}

int gm_map_pread(const gm_map *m, int64_t off, int64_t n, void *buf,
                 gm_err *e)
{
    unsigned char *b = buf;
    if (off < 0 || n < 0 || off > m->size || n > m->size - off || m->fd < 0)
        return gm_err_set(e, GMSS_E_INTERNAL, "%s: byte %lld: read of %lld "
                          "bytes outside the file (%lld bytes)", m->path,
                          (long long)off, (long long)n, (long long)m->size);
    while (n > 0) {
        ssize_t got = pread(m->fd, b, (size_t)n, (off_t)off);
        if (got < 0 && errno == EINTR)
            continue;
        if (got <= 0)
            return gm_err_set(e, GMSS_E_IO, "%s: byte %lld: cannot read %lld "
                              "bytes: %s", m->path, (long long)off,
                              (long long)n,
                              got < 0 ? strerror(errno)
                                      : "the file is shorter than when it "
                                        "was opened");
        b += got;
        off += got;
        n -= got;
    }
    return GMSS_OK;
}
