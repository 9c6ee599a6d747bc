/* bytes.c — see bytes.h. */
#include "bytes.h"

#include <errno.h>
#include <fcntl.h>
#include <stdio.h>
#include <sys/mman.h>
#include <sys/stat.h>
#include <unistd.h>

static int map_open(gm_map *m, const char *path, int map, gm_err *e);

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
    int fd = open(path, O_RDONLY | O_CLOEXEC);
    if (fd < 0)
        return gm_err_set(e, GMSS_E_IO, "%s: cannot open: %s", path,
                          strerror(errno));
    struct stat st;
    if (fstat(fd, &st) != 0) {
        int err = errno;
        close(fd);
        return gm_err_set(e, GMSS_E_IO, "%s: cannot stat: %s", path,
                          strerror(err));
    }
    if (S_ISDIR(st.st_mode)) {
        close(fd);
        return gm_err_set(e, GMSS_E_IO, "%s: is a directory, not a file",
                          path);
    }
    if (!S_ISREG(st.st_mode)) {
        close(fd);
        return gm_err_set(e, GMSS_E_IO, "%s: not a regular file", path);
    }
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
