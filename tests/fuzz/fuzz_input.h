/* fuzz_input.h — shared by the libFuzzer harnesses in tests/fuzz/.
 *
 * The readers take a path, so each input is written to an anonymous
 * in-memory file (memfd_create) and handed to the reader as
 * /proc/self/fd/N.  The memfd is closed after the read, so nothing
 * persists between runs and nothing touches the disk.  (HDF5 cannot open
 * /proc/self/fd paths; see fuzz_input_tmpfile.)
 */
#ifndef GM_FUZZ_INPUT_H
#define GM_FUZZ_INPUT_H

#ifndef _GNU_SOURCE
#define _GNU_SOURCE 1 /* memfd_create */
#endif
#include <stddef.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <sys/mman.h>
#include <unistd.h>

#include "error.h"

/* A failing read must say why; a status outside the enum is a bug. */
static inline void fuzz_check_read(int rc, const gm_err *e)
{
    if (rc != GMSS_OK && (e->msg[0] == '\0' || rc < GMSS_E_INTERNAL))
        abort();
}

/* Write data[0..size) into a new memfd; fills path and returns the fd
 * (close it after the read).  Aborts when the memfd cannot be made: that is
 * an environment failure, not a finding. */
static inline int fuzz_input_open(const uint8_t *data, size_t size,
                                  char *path, size_t pathlen)
{
    int fd = memfd_create("gmss-fuzz", MFD_CLOEXEC);
    if (fd < 0) {
        perror("memfd_create");
        abort();
    }
    size_t done = 0;
    while (done < size) {
        ssize_t w = write(fd, data + done, size - done);
        if (w <= 0) {
            perror("write memfd");
            abort();
        }
        done += (size_t)w;
    }
    snprintf(path, pathlen, "/proc/self/fd/%d", fd);
    return fd;
}

/* HDF5 resolves the real path of the file it opens, which fails for a
 * memfd ("can't retrieve real path for file"), so the HDF5 harness writes a
 * real file instead: /dev/shm/gmss_fuzz_<pid>.h5 (tmpfs, so still in
 * memory; /tmp when /dev/shm is absent), rewritten for every input.  The
 * caller removes it with unlink(path) after the read. */
static inline void fuzz_input_tmpfile(const uint8_t *data, size_t size,
                                      char *path, size_t pathlen)
{
    snprintf(path, pathlen, "/dev/shm/gmss_fuzz_%ld.h5", (long)getpid());
    FILE *f = fopen(path, "wb");
    if (!f) {
        snprintf(path, pathlen, "/tmp/gmss_fuzz_%ld.h5", (long)getpid());
        f = fopen(path, "wb");
    }
    if (!f || fwrite(data, 1, size, f) != size || fclose(f) != 0) {
        perror(path);
        abort();
    }
}

#endif
