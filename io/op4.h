/* op4.h — NASTRAN OUTPUT4 (.op4) matrix files, text and binary.
 *
 * What is read (doc/formats-text.md, "OP4"):
 *   - binary files of either endianness, with 4-byte ("i32") or 8-byte
 *     ("i64") words; text (formatted) files with 8- or 16-character ("|I16")
 *     integer fields and any "1P,nEw.d" / "nDw.d" number format;
 *   - real single (type 1) and real double (type 2) precision; complex
 *     matrices (types 3, 4) are walked (checked) and skipped with a notice
 *     and an inventory line; a file holding only complex matrices is
 *     GMSS_E_UNSUPPORTED;
 *   - the dense form (each written column holds rows first..last) and both
 *     sparse forms: "non-bigmat" (one packed word IROW + (L+1)*65536 per
 *     string) and "bigmat" (two words L+1, IROW per string; the header's
 *     row count is negative);
 *   - several matrices per file, each ended by its column ncol+1 record.
 * Every matrix goes into gm_file.matrix in CSC form, entries exactly as the
 * file writes them: a dense-form column keeps every row from its first to its
 * last written row (zeros included); columns the file omits are empty.
 * Symmetric (form 6) matrices are stored as written (OUTPUT4 writes both
 * triangles).  gm_matrix.precision is the bytes one value occupies in a
 * binary file (4 or 8; i64 files store single precision in 8 bytes), and
 * 4 / 8 by type for text files.  gm_file.format = "op4", variant "text" or
 * "binary", big_endian 1/0 (-1 for text), word_bytes 4/8 (0 for text).
 */
#ifndef GM_OP4_H
#define GM_OP4_H

#include <stddef.h>
#include <stdint.h>

#include "modeset.h"

/* Largest row or column count accepted from an OP4 header: 10 million DOF
 * is beyond any delivered K, M or modal matrix.  (An empty column costs a
 * file nothing but the CSC column pointers 8 bytes: see
 * GM_OP4_MAX_NULL_COLS in op4.c for the bound on those.) */
#define GM_OP4_MAX_DIM 10000000

/* 1 when the first n bytes of a file look like OP4 (binary: a 24- or 48-byte
 * first record of either endianness with a real/complex type code; text: a
 * header line of four integer fields), else 0.  Never reads past p[n-1]. */
int gm_op4_sniff(const unsigned char *p, int64_t n);

/* Read every matrix of the OP4 file at path into out (initialised here; on
 * failure out is left freed and empty).  o may be NULL (defaults); with
 * o->want_matrices == 0 the file is still checked and inventoried
 * (gm_file.table) but no matrix values are kept.
 * Errors, each naming the file and the byte offset (binary) or line (text)
 * and the matrix: GMSS_E_IO (missing, a directory), GMSS_E_FORMAT (empty,
 * truncated, record-length markers that disagree, a word count or row
 * range that does not fit the record or the matrix, columns out of order,
 * garbage or non-finite numbers), GMSS_E_LIMIT (a dimension above
 * GM_OP4_MAX_DIM), GMSS_E_UNSUPPORTED (every matrix complex),
 * GMSS_E_NOMEM. */
int gm_op4_read(const char *path, const gm_read_opts *o, gm_file *out,
                gm_err *e);

/* A matrix read dense (gm_op4_read_dense): nrow x ncol column-major. */
typedef struct gm_op4_dense {
    char name[GM_NAME_MAX];
    int32_t nrow, ncol;
    int32_t precision;      /* bytes of one value in the file (4 or 8) */
    double *val;            /* [nrow * ncol]; rows the file does not write
                               are 0 */
} gm_op4_dense;

/* Largest matrix gm_op4_read_dense takes: 1.5e9 values, 12 GB. */
#define GM_OP4_DENSE_MAX_VALUES 1500000000LL

/* A dense read allocates the header's nrow x ncol values before it reads
 * one, so the header's claim is first held against the file: at most
 * GM_OP4_DENSE_PER_BYTE values for each byte from the matrix's header to
 * the end of the file (a value the file writes takes 4 to 8 bytes binary,
 * about 16 text; 64 a byte leaves room for a matrix with 1 value in 512
 * written, the rest zero rows or empty columns), and never less than
 * GM_OP4_DENSE_FLOOR values (32 MB), so a small matrix is never refused.
 * A 100-byte file can thus ask for 32 MB, not the 12 GB of the cap. */
#define GM_OP4_DENSE_PER_BYTE 64
#define GM_OP4_DENSE_FLOOR (1LL << 22)

/* The most values a dense read allocates for a matrix whose header has
 * bytes bytes of file from its start to the end of the file. */
static inline int64_t gm_op4_dense_cap(int64_t bytes)
{
    int64_t cap = bytes > GM_OP4_DENSE_MAX_VALUES / GM_OP4_DENSE_PER_BYTE
                      ? GM_OP4_DENSE_MAX_VALUES
                      : bytes * GM_OP4_DENSE_PER_BYTE;
    return cap < GM_OP4_DENSE_FLOOR ? GM_OP4_DENSE_FLOOR : cap;
}

/* Read every real matrix of the OP4 file at path dense, for the output
 * transformation matrices of a Craig-Bampton model (io/cbread.c): a
 * binary file's value runs are decoded (long little-endian double runs
 * pread(2)) straight into the dense array, no CSC and no row indices; a
 * text file goes through the CSC reader and is made dense.  The checks,
 * errors and messages are gm_op4_read's (each bad value with its byte
 * offset), plus GMSS_E_LIMIT above GM_OP4_DENSE_MAX_VALUES and
 * GMSS_E_FORMAT above gm_op4_dense_cap of the bytes the file has left.  out receives
 * the inventory (tables) and notices but no matrices; *dm (*ndm entries,
 * file order) the matrices; free with gm_op4_dense_free.  On failure out
 * and *dm are freed and empty. */
int gm_op4_read_dense(const char *path, const gm_log *log, gm_file *out,
                      gm_op4_dense **dm, int32_t *ndm, gm_err *e);
void gm_op4_dense_free(gm_op4_dense *dm, int32_t n);

/* Arrays at least this large get the hint below. */
#define GM_HUGEPAGE_MIN_BYTES ((size_t)8 << 20)

/* Ask the kernel (madvise MADV_HUGEPAGE, Linux; nothing elsewhere) to back
 * the 2 MiB-aligned part of p[0..bytes) with transparent huge pages, for
 * large arrays written once (OP4 values, modal OTMs): on the measured
 * virtual machine first-touch page faults of 4 KiB pages were a quarter
 * to a third of reading a 1e5 x 306 OTM (doc/craig-bampton.md, "Cost").
 * A hint only: values and results do not depend on it. */
void gm_hint_hugepages(void *p, size_t bytes);

#endif
