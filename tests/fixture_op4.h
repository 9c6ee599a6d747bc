/* fixture_op4.h — write small NASTRAN OUTPUT4 files with known values for
 * the tests (text and binary; both endiannesses; 4- or 8-byte words; real
 * single / double precision; dense, non-bigmat and bigmat sparse forms).
 *
 * The layout written is the one NASTRAN's OUTPUT4 module writes (see
 * doc/formats-text.md, "OP4"): a header record NCOL NROW FORM TYPE NAME,
 * one record per column that has a nonzero (dense: rows first..last
 * nonzero; sparse: one string per run of consecutive nonzeros), and a
 * closing record for column NCOL+1 holding one value (1.0) with NWORDS = 1
 * (as NASTRAN writes it, even when the value takes two words).
 */
#ifndef GM_FIXTURE_OP4_H
#define GM_FIXTURE_OP4_H

enum { FX_OP4_DENSE = 0, FX_OP4_NONBIGMAT = 1, FX_OP4_BIGMAT = 2 };

typedef struct fx_op4_opts {
    int binary;      /* 0 text ("1P,3E23.16"), 1 binary */
    int big_endian;  /* binary only */
    int word8;       /* binary only: 8-byte words (the "i64" variant) */
    int type;        /* 1 real single, 2 real double */
    int sparse;      /* FX_OP4_DENSE, FX_OP4_NONBIGMAT, FX_OP4_BIGMAT */
} fx_op4_opts;

typedef struct fx_op4_matrix {
    const char *name;   /* up to 8 characters */
    int nrow, ncol, form;
    const double *a;    /* [ncol][nrow]: column-major, a[j*nrow + i] */
} fx_op4_matrix;

/* Write nmat matrices to path.  Returns 0, or -1 when the file cannot be
 * written or an argument is out of range. */
int fx_op4_write(const char *path, const fx_op4_matrix *m, int nmat,
                 const fx_op4_opts *o);

/* ---- structured mutation of a binary file (tests, fuzz_op4) ----------- */

#include <stddef.h>
#include <stdint.h>

/* Offsets of the bodies of the Fortran records of a binary OP4 image
 * p[0..n) (4-byte length markers of byte order big), at most max of them,
 * into body[] and their lengths into len[]; returns the number found
 * (stops at the first marker that does not fit). */
int fx_op4_records(const unsigned char *p, size_t n, int big, size_t *body,
                   size_t *len, int max);

/* Store the w-byte (4 or 8) integer v at p in byte order big. */
void fx_op4_put_word(unsigned char *p, int w, int big, int64_t v);

/* Extreme values for 8-byte (and 4-byte) row / count / column fields:
 * INT64_MIN, INT64_MIN + 1, -1, 0, 1, INT32_MAX, INT32_MAX + 1,
 * INT64_MAX - 1, INT64_MAX, and 2^48 + 1 (a non-bigmat string header
 * whose L part overflows 32 bits). */
#define FX_OP4_NEXTREME 10
extern const int64_t fx_op4_extreme[FX_OP4_NEXTREME];

#endif
