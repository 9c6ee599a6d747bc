/* fixture_op2.h — writes small (or very large) OP2 files with known values.
 *
 * The project's own OP2 writer for tests and benchmarks: LAMA, OUGV1
 * eigenvectors (SORT1, real), optionally one OEF1X CBAR force table, one
 * OUTPUT2 DMAP matrix and one table gmss does not know, in either byte order
 * and with 4- or 8-byte words.  Large records are split into NASTRAN's
 * 16386-word pieces, so entries straddle continuation blocks as in real
 * files.  Layouts are those io/op2.c reads (see doc/formats-op2.md).
 */
#ifndef GM_FIXTURE_OP2_H
#define GM_FIXTURE_OP2_H

#include <stdint.h>

#include "error.h"

typedef struct fixture_modes {
    int32_t subcase;          /* written in every record header */
    const char *title;        /* up to 128 characters, NULL: "GMSS FIXTURE" */
    int32_t nmode;            /* 0: no LAMA, no eigenvectors */
    const int32_t *mode_id;   /* [nmode] */
    const double *eigenvalue; /* [nmode] (rad/s)^2 */
    const double *genmass;    /* [nmode]; genstiff = eigenvalue * genmass */
    int with_lama;            /* write a LAMA table */
    int lama_no_subcase;      /* its header's subcase word 0 (NASTRAN's) */
    int with_vectors;         /* write an OUGV1 table */
    int sort2;                /* mark the OUGV1 table code as SORT2 */
    int nx;                   /* header label "NX2019.2" instead of MSC's */
    int no_header;            /* omit the file header (PARAM,POST,-2 style) */
    int32_t npoint;
    const int32_t *point_id;  /* [npoint], file order (need not be sorted) */
    /* [nmode][npoint][6] T1..R3; NULL: fixture_op2_shape_value() */
    const double *shape;
    /* OEF1X CBAR forces: nbar elements, [nmode][nbar][8] BM1A..TRQ */
    int32_t nbar;
    const int32_t *bar_eid;
    const double *bar_force;
    /* DMAP matrix, written as column strings of its nonzeros */
    const char *mat_name;     /* NULL: none */
    int32_t mat_nrow, mat_ncol;
    int32_t mat_type;         /* 1 real single, 2 real double */
    const double *mat_dense;  /* [ncol][nrow] (column-major) */
    const char *unknown_table; /* NULL or the name of a table to add */
    /* > 0: in every record, piece number split_piece (0-based) is written
     * as split_parts pieces that together take the bytes of one full one: valid
     * framing, yet pieces at the full-piece stride after it look as if
     * every piece were full (what io/op2.c's prediction must not trust) */
    int32_t split_piece;
    int32_t split_parts;      /* into this many pieces (< 2: two) */
    /* MSC 2014 and later: "20211"-style version, written as a 6-word
     * record after the header's label and after every table name; NULL:
     * none (the older layout) */
    const char *msc_version;
    /* GEOM1 GRID cards: ngrid grids, [ngrid][3] coordinates; grid_dp: the
     * double-precision record (key 4501 45 1120001) instead of 4501 45 1 */
    int32_t ngrid;
    const int32_t *grid_id;
    const double *grid_x;
    int grid_dp;
    /* unknown_table is written with a matrix's trailer (form 2, type 1):
     * 1 with one ordinary record, 2 with no record after the -2 one */
    int unknown_matrix_like;
    /* > 0: a static OUGV1 table (subcase 1, displacements of the
     * points, values fixture_op2_shape_value(0, i, c)), followed in the
     * same table by static_dup - 1 repetitions of subcase 1 whose values
     * are -1 (what a superelement or design-cycle file repeats) */
    int32_t static_dup;
    /* OUGV1 as complex modes (analysis code 9, real/imaginary, 14 words:
     * the shape values as real parts, half of them as imaginary parts;
     * eigenvalue -0.01 + i sqrt(eigenvalue[k])); LAMA stays real */
    int complex_vectors;
} fixture_modes;

/* The closed-form shape used when m->shape is NULL: component c (0..5) of
 * the point at file index i in mode index k. */
double fixture_op2_shape_value(int32_t k, int64_t i, int c);

/* Write the fixture to path.  big_endian 0/1, word_bytes 4 or 8.  Returns
 * GMSS_OK or GMSS_E_IO / GMSS_E_ARG with e set. */
int fixture_op2_write(const char *path, int big_endian, int word_bytes,
                      const fixture_modes *m, gm_err *e);

#endif
