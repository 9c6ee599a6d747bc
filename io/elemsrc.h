/* elemsrc.h — modal element forces left in their OP2, read a row block at
 * a time (issue 20: a spacecraft whose forces do not fit in memory).
 *
 * With gm_read_opts.elem_index the OP2 reader (io/op2.c) reads every
 * modal element record once — element ids checked against the first
 * mode's, every value finite, as for held values — but keeps no values:
 * the block's gm_elemres has value = value32 = NULL and ext = a
 * gm_elemidx, the file offsets of each mode's record pieces.  (32-bit
 * files, modal results without a GRID word; the others are held as
 * always.)  gm_elemsrc_op2_open then makes a gm_elem_source
 * (core/bound.h) that fills [S][n] float blocks with pread: the same
 * floats value32 would hold, so the bound is the held route's bit for bit.
 *
 * Memory: the index is ~24 bytes per record piece (a 1e6-element CBAR
 * table of 300 modes: ~42 000 pieces, 1 MiB); a block read needs one
 * entry range of one mode at a time. */
#ifndef GM_ELEMSRC_H
#define GM_ELEMSRC_H

#include <stdint.h>

#include "bound.h"
#include "error.h"
#include "modeset.h"

typedef struct gm_elemidx {
    int big;              /* file byte order */
    int32_t nmode;        /* modes, in the mode set's order */
    int64_t ent;          /* bytes per entry (num_wide 4-byte words) */
    int32_t lead;         /* words after the element id before the values */
    int32_t nsub;         /* items (sub-rows) per entry */
    int32_t sw;           /* values per item (= gm_elemres.ncomp) */
    int64_t nent;         /* entries per mode record */
    int32_t *order;       /* [nmode] mode k of the set = file record order[k] */
    int64_t *pfirst;      /* [nrec + 1] first piece of file record j */
    int64_t *poff;        /* [npiece] file offset of the piece's payload */
    int64_t *plog;        /* [npiece] offset of its first byte in the record */
    int64_t *plen;        /* [npiece] payload bytes */
    int64_t npiece, cap;
    int32_t nrec;
} gm_elemidx;

/* Free an index (the gm_elemres ext_free of indexed blocks). */
void gm_elemidx_free(void *idx);

/* Append one piece of the record being indexed (nrec counts records
 * begun with gm_elemidx_begin).  GMSS_E_NOMEM. */
int gm_elemidx_begin(gm_elemidx *x, gm_err *e);
int gm_elemidx_piece(gm_elemidx *x, int64_t off, int64_t logical,
                     int64_t len, gm_err *e);

/* A row-block source over the indexed blocks of m (every block with
 * value and value32 NULL must carry a gm_elemidx) in the OP2 at path,
 * opened read-only.  *src is filled; close with gm_elemsrc_op2_close
 * after the bound.  GMSS_E_IO (cannot open), GMSS_E_NOMEM. */
typedef struct gm_elemsrc_op2 {
    int fd;
    char path[1024];
    const gm_modeset *m;
} gm_elemsrc_op2;

int gm_elemsrc_op2_open(const char *path, const gm_modeset *m,
                        gm_elemsrc_op2 *s, gm_elem_source *src, gm_err *e);
void gm_elemsrc_op2_close(gm_elemsrc_op2 *s);

#endif
