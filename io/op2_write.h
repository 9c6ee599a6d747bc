/* op2_write.h — write result sets (bounds) and mode sets as NASTRAN OP2.
 *
 * Also home of two things the binary writers share (io/h5msc_write.c uses
 * them too): the atomic-output helper gm_outfile and the table of element
 * result layouts gm_elem_layout (OP2 words <-> MSC HDF5 compound fields).
 *
 * The file written (doc/formats-writers.md has the word-by-word layout;
 * the framing is the one io/op2.c reads, doc/formats-op2.md):
 *
 *   header      PARAM,POST,-1 style: date, "NASTRAN FORT TAPE ID CODE - ",
 *               label "XXXXXXXX" (MSC; pyNastran recognises it) or an NX
 *               label, -1, 0
 *   GEOM1       one GRID record (key 4501 45 1; id cp x1 x2 x3 cd ps seid)
 *               when grids are given.  No GEOM2: gm_results carries no
 *               element connectivity (see the doc for what a viewer needs)
 *   result sets (op2_write_results), one subcase per gm_resultset, title /
 *               subtitle / label in every 146-word header record:
 *     OUGV1     displacement bounds: table code 1, approach code 11
 *               (statics, device 1), SORT1 real, 8 words per point
 *     OUGV1     velocity bounds: table code 10; acceleration bounds: table
 *               code 11 — each quantity its own OUGV1 table, as NASTRAN
 *               writes transient DISP / VELO / ACCE (pyNastran reads table
 *               code 11 of OUGV1 as 'accelerations', 10 as 'velocities')
 *     OEF1X     member-load bounds, table code 4, the element type codes and
 *               num_wide of the spacecraft run (gm_elem_layout)
 *     OES1X1    stress bounds, table code 5, s_code 1; OSTR1X for strains
 *               (table code 5, s_code 15)
 *   OGPWG       (op2_write_modesets, opts.gpwg) grid point weight
 *               generator: approach code 1, table code 13, word 3 the
 *               reference point; one 78-word record MO(36, row-major)
 *               S(9) [mass, c.g. x y z] x 3 I(S)(9) I(Q)(3) Q(9)
 *   PVT0        (op2_write_modesets, opts.pvt0) the run's PARAM entries:
 *               trailer 101 nwords, a -3 record of name (2 words) type
 *               (1 word) value (1 word: int / logical / real; 2: char,
 *               complex), the layout io/op2.c and pyNastran read
 *   matrices    (op2_write_modesets, opts.matrix) OUTPUT2 DMAP matrices:
 *               trailer 101 ncol nrow form 2 type 2, one column record
 *               (-k 1 1) per column holding strings [row, values]
 *   mode sets (op2_write_modesets): LAMA (7 words per mode), OUGV1
 *               eigenvectors (table code 7, approach 21), OEF1X / OES1X1 /
 *               OSTR1X per mode (approach 21, word 5 mode, word 6 eigenvalue)
 *
 * Reals are float32 in 4-byte-word files (as NASTRAN writes them), so a
 * double round-trips to float precision; 8-byte-word files hold doubles.
 * Records longer than piece_words words are split into continuation pieces
 * as NASTRAN does (16386 words by default).
 */
#ifndef GM_OP2_WRITE_H
#define GM_OP2_WRITE_H

#include <stdint.h>
#include <stdio.h>

#include "modeset.h"
#include "outfile.h"

/* ---- atomic output: gm_outfile, io/outfile.h (private directory beside
 * the output, moved onto its name when complete). */

/* ---- element result layouts -------------------------------------------- *
 * One row per (element type, result kind): the OP2 words of one element
 * (eid*10+device, `lead` extra words, then nsub sub-rows of ncomp values)
 * and the MSC HDF5 dataset holding the same results.  Component names are
 * io/op2.c's; h5_fields gives the MSC field name of each OP2 component ("-"
 * where MSC's compound has no field for it: the plate stress angle,
 * principal and von Mises values).  Strains use the stress layouts. */
typedef struct gm_elem_layout {
    int32_t etype;          /* NASTRAN element type code */
    int32_t kind;           /* GM_RES_FORCE or GM_RES_STRESS */
    int32_t num_wide;       /* OP2 words per element */
    int32_t lead;           /* words between eid and the first sub-row */
    int32_t nsub;           /* sub-rows (beam stations, plate corners) */
    int32_t ncomp;          /* values per sub-row */
    const char *op2_comps;  /* ncomp names, space separated */
    const char *h5_force;   /* dataset under ELEMENT_FORCE/ or STRESS/ */
    const char *h5_strain;  /* dataset under STRAIN/ (NULL: as h5_force) */
    const char *h5_fields;  /* ncomp MSC field names, "-" = none */
    int32_t grid_first;     /* component 0 is an integer GRID word */
} gm_elem_layout;

/* How a gm_elemres maps onto a layout.  Results read from OP2 (and those
 * the bound modules make) hold one item per sub-row with the OP2
 * components ("op2 form"); results read from MSC HDF5 hold one item per
 * element with MSC's fields, array fields expanded NAME[0..nsub) member by
 * member ("h5 form"). */
typedef struct gm_elem_map {
    const gm_elem_layout *L;
    int h5_form;            /* 1 h5 form, 0 op2 form */
    int64_t nel;            /* elements */
    int32_t src[64];        /* op2 comp c -> field index in h5 form, -1 none */
} gm_elem_map;

/* Match r to its layout (by etype_code and kind; strain as stress) and
 * shape.  Errors: GMSS_E_UNSUPPORTED (element type / kind without a layout,
 * or a component count fitting neither form — the message names the type
 * code, name, kind and count), GMSS_E_ARG (op2 form whose items are not
 * nsub consecutive sub-rows of one element). */
int gm_elem_map_make(const gm_elemres *r, gm_elem_map *m, gm_err *e);

/* Value of OP2 component c of sub-row s of element el in mode k, through
 * the map; NAN when the form lacks that component (h5 form plate stresses
 * have no angle / principal / von Mises). */
double gm_elem_map_value(const gm_elem_map *m, const gm_elemres *r, int32_t k,
                         int64_t el, int32_t s, int32_t c);

/* Whether r holds its values, as doubles (value) or as floats (value32,
 * gm_elemres_narrow): the writers read them through gm_elemres_at. */
static inline int gm_elemres_has_values(const gm_elemres *r)
{
    return r->value != NULL || r->value32 != NULL;
}

/* Values i0 .. i0+n-1 of r (flat index, core/modeset.h) as doubles: a
 * pointer into r->value, or buf (n doubles, the caller's) filled through
 * gm_elemres_at when r is float-stored. */
const double *gm_elemres_span(const gm_elemres *r, size_t i0, size_t n,
                              double *buf);

/* Element id of element el. */
int32_t gm_elem_map_eid(const gm_elem_map *m, const gm_elemres *r, int64_t el);

/* NaN policy of the result-set writers (doc/formats-writers.md): a
 * component that has no bound (not linear in the modal coordinates: von
 * Mises, principal stresses, margins — core/bound.h bound_comp_nonlinear,
 * method section 8) holds NaN and is written as NaN; any other NaN or
 * infinity is an error.
 * gm_elem_map_no_bound: 1 when OP2 component c of the mapped layout, or r's
 * own name for it, is such a component.
 * gm_elem_comp_no_bound: the same for component k in r's own order (its
 * name, or through the layout: V1..Vn by position, HDF5 NAME[j]). */
int gm_elem_map_no_bound(const gm_elem_map *m, const gm_elemres *r, int32_t c);
int gm_elem_comp_no_bound(const gm_elemres *r, int32_t k);

/* The i-th whitespace-separated word of list into out (empty when absent). */
void gm_elem_word(const char *list, int i, char *out, size_t outlen);

/* ---- OP2 writer --------------------------------------------------------- */

typedef struct gm_op2_write_opts {
    int force;              /* replace an existing file */
    int big_endian;         /* 0: little-endian (default) */
    int word_bytes;         /* 4 (default, MSC 32-bit) or 8 */
    int nx;                 /* header label "NX2019.2" instead of MSC's */
    int no_header;          /* omit the file header (PARAM,POST,-2 style) */
    int geometry;           /* write GEOM1 GRID cards (default 1) */
    int32_t piece_words;    /* continuation piece size, >= 146 (headers
                               stay whole, as NASTRAN's); 0 = 16386 */
    int32_t date[3];        /* month, day, 2-digit year in the header and
                               table records; default 1 1 0 (deterministic
                               output: the same input gives the same bytes) */
    int skip_unsupported;   /* nonzero: element results the OP2 layouts
                               cannot hold (unknown type, HDF5 plate stresses
                               lacking OP2 words) are left out with a notice
                               to log instead of failing the write */
    gm_log log;             /* notices */
    const gm_gpwg *gpwg;    /* op2_write_modesets: when non-NULL (and
                               present), an OGPWG table (grid point weight
                               generator: reference point in header word 3,
                               78 words MO S mass/c.g. I(S) I(Q) Q, the
                               layout io/op2.c reads) after GEOM1 */
    const gm_matrix *matrix; /* op2_write_modesets: nmatrix OUTPUT2 DMAP */
    int32_t nmatrix;        /* matrices after OGPWG (the MEFFMASS ones:
                               MPFACS, MEFMASS, RBMASSS, io/meff.h), form 2,
                               real double precision (type 2) as column
                               strings of consecutive nonzeros */
    const gm_pvt0 *pvt0;    /* op2_write_modesets: when non-NULL (and
                               present), a PVT0 table of its param[0 ..
                               nparam) (PARAM,GRDPNT: the MEFFMASS reference
                               point, io/meff.h) before GEOM1 */
} gm_op2_write_opts;

/* Defaults: little-endian, 4-byte words, MSC label, header, geometry,
 * no force. */
void op2_write_opts_default(gm_op2_write_opts *o);

/* Write the result sets of r to path (atomically, see gm_outfile).  o may
 * be NULL (defaults).  Sets are written in r's order; each grid quantity
 * must have GM_QTY_DISPLACEMENT, _VELOCITY or _ACCELERATION; element
 * results must have nmode 1.
 * Errors: GMSS_E_ARG (NULL r, duplicate subcases, a gridres whose points
 * are NULL or not ascending, unknown quantity, non-finite value or one
 * beyond float32 range in a 4-byte-word file — naming subcase, point or
 * element and component; NaN is written only for element components that
 * have no bound, see gm_elem_map_no_bound; element results with nmode !=
 * 1), GMSS_E_
 * UNSUPPORTED (element type without layout), GMSS_E_IO (exists, cannot
 * create, write failed — e.g. disk full or file size limit), GMSS_E_NOMEM. */
int op2_write_results(const char *path, const gm_results *r,
                      const gm_op2_write_opts *o, gm_err *e);

/* Write nset mode sets (one subcase each) and ngrid grids (may be 0) to
 * path, as LAMA + OUGV1 eigenvectors + element tables per mode.  A set
 * without shapes (shape NULL) gets LAMA only.  Genmass / genstiff NAN
 * (unknown: a punch source has none) are written as NaN, which io/op2.c
 * reads back as unknown (NASTRAN itself never writes NaN there).
 * Errors: as op2_write_results; GMSS_E_ARG also for an element result whose
 * nmode differs from its set's. */
int op2_write_modesets(const char *path, const gm_modeset *sets, int32_t nset,
                       const gm_grid *grid, int32_t ngrid,
                       const gm_op2_write_opts *o, gm_err *e);

#endif
