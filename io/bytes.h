/* bytes.h — read-only mapped files and endian-aware scalar access.
 *
 * Binary readers (OP2, OP4) map the whole input read-only (no copy: the page
 * cache is the buffer) and decode scalars in place with explicit bounds
 * checks against gm_map.size.  Inputs are never modified.
 */
#ifndef GM_BYTES_H
#define GM_BYTES_H

#include <stdint.h>
#include <string.h>

#include <sys/stat.h>

#include "error.h"

typedef struct gm_map {
    const unsigned char *p;  /* NULL for an empty file */
    int64_t size;            /* bytes */
    int fd;                  /* the open file (-1 none), for gm_map_pread */
    char path[1024];
} gm_map;

/* Open path for reading, refusing anything but a regular file before a
 * read can block: the open is non-blocking (a FIFO with no writer would
 * otherwise wait forever in open(2)), then fstat decides; the descriptor
 * returned is blocking again.  Errors (GMSS_E_IO): "PATH: cannot open:
 * strerror", "PATH: is a directory, not a file", "PATH: is a FIFO (named
 * pipe), not a regular file: gmss reads files it can map and read
 * twice", likewise a socket or a device.  Returns the descriptor, or -1. */
int gm_open_regular(const char *path, struct stat *st, gm_err *e);

/* Map path read-only.  Errors (GMSS_E_IO) name the path: missing file,
 * a directory, unreadable.  An empty file maps with p == NULL, size == 0. */
int gm_map_open(gm_map *m, const char *path, gm_err *e);
/* The same, but nothing is mapped (m->p stays NULL): the file is read with
 * gm_map_pread only, so a file larger than the address space the process
 * may map (ulimit -v) reads too (the OP2 reader, issue 21). */
int gm_map_open_pread(gm_map *m, const char *path, gm_err *e);
void gm_map_close(gm_map *m);

/* Hint the kernel that m will be read sequentially (best effort). */
void gm_map_sequential(const gm_map *m);


/* Copy n bytes at offset off of m's file into buf with pread(2).  Bulk data
 * read once (eigenvector values) goes this way: on the machines measured,
 * copying page-cache pages into a small buffer ran about 6 times faster than
 * loading the same bytes through the mapping (doc/formats-op2.md).  The
 * range must lie inside the file (callers have checked it against
 * m->size); a short read (the file shrank) or an I/O error is GMSS_E_IO
 * naming the path and offset. */
int gm_map_pread(const gm_map *m, int64_t off, int64_t n, void *buf,
                 gm_err *e);

static inline uint32_t gm_get_u32(const unsigned char *p, int big)
{
    uint32_t v;
    memcpy(&v, p, 4);
    if (big)
        v = __builtin_bswap32(v);
    return v;
}

static inline uint64_t gm_get_u64(const unsigned char *p, int big)
{
    uint64_t v;
    memcpy(&v, p, 8);
    if (big)
        v = __builtin_bswap64(v);
    return v;
}

static inline int32_t gm_get_i32(const unsigned char *p, int big)
{
    return (int32_t)gm_get_u32(p, big);
}

static inline int64_t gm_get_i64(const unsigned char *p, int big)
{
    return (int64_t)gm_get_u64(p, big);
}

static inline float gm_get_f32(const unsigned char *p, int big)
{
    uint32_t u = gm_get_u32(p, big);
    float f;
    memcpy(&f, &u, 4);
    return f;
}

static inline double gm_get_f64(const unsigned char *p, int big)
{
    uint64_t u = gm_get_u64(p, big);
    double d;
    memcpy(&d, &u, 8);
    return d;
}

/* Writers' counterparts (fixtures, and later the OP2/OP4 writers). */
static inline void gm_put_u32(unsigned char *p, uint32_t v, int big)
{
    if (big)
        v = __builtin_bswap32(v);
    memcpy(p, &v, 4);
}

static inline void gm_put_u64(unsigned char *p, uint64_t v, int big)
{
    if (big)
        v = __builtin_bswap64(v);
    memcpy(p, &v, 8);
}

#endif
