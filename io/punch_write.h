/* punch_write.h — write a gm_modeset as a NASTRAN punch (.pch) file.
 *
 * Layout (NASTRAN's, as in shared/peer-data/fsi/fsi.pch): 80-column
 * records, columns 73-80 a right-aligned sequence number counting every
 * line of the file from 1, columns 1-72 blank-padded:
 *
 *   for every mode (mode order):
 *     $TITLE   = <title>            $SUBTITLE= <subtitle>
 *     $LABEL   = <label>            $EIGENVECTOR
 *     $REAL OUTPUT                  $SUBCASE ID =<subcase, I12>
 *     $EIGENVALUE =<lambda, E15.7>  MODE =<id, I6>
 *     per point:   <id I10>       G<T1><T2><T3>       (values 18 wide)
 *                  -CONT-            <R1><R2><R3>
 *     (scalar / extra points: "S" / "E" and one value, no -CONT-)
 *   then for every element result set (gm_elemres) and every mode:
 *     the same 3 title lines, $ELEMENT FORCES / $ELEMENT STRESSES /
 *     $ELEMENT STRAINS (by kind), $REAL OUTPUT, $SUBCASE ID,
 *     $ELEMENT TYPE =<code, I12>  <etype without a leading C>,
 *     $EIGENVALUE = ... MODE = ..., and per item:
 *                  <eid I10>        <v1><v2><v3>     (18 wide)
 *                  -CONT-            <v4><v5><v6>     ... 3 values a line
 *
 * Values are written %18.<digits>E in the C numeric locale; NASTRAN's own
 * punch has digits = 6, more keeps more of a double (up to 10 still fits
 * the 18-column field).  The file is written atomically (csv_write.h).
 */
#ifndef GM_PUNCH_WRITE_H
#define GM_PUNCH_WRITE_H

#include "modeset.h"

typedef struct gm_punch_write_opts {
    const char *title;      /* NULL: the modeset's title */
    const char *subtitle;   /* NULL: empty */
    const char *label;      /* NULL: empty */
    int digits;             /* digits after the point, 1..10; 0 = 6 */
    int shapes;             /* nonzero: write $EIGENVECTOR blocks */
    int elements;           /* nonzero: write element result blocks */
} gm_punch_write_opts;

/* Defaults: modeset title, 6 digits, shapes and elements. */
void punch_write_opts_default(gm_punch_write_opts *o);

/* Write m to path.  o may be NULL (defaults).  Text is truncated to fit
 * the 72 columns; a title containing a newline is an error.
 * Errors: GMSS_E_ARG (NULL modeset, shapes requested but m->shape NULL,
 * digits out of range, non-finite value naming mode and point or element,
 * an element result whose nmode differs from m->nmode or with items of
 * sub != 0 — one line group per element is all this layout holds),
 * GMSS_E_UNSUPPORTED (an element result of kind other than FORCE, STRESS,
 * STRAIN), GMSS_E_IO, GMSS_E_NOMEM. */
int punch_write_modeset(const gm_modeset *m, const char *path,
                        const gm_punch_write_opts *o, gm_err *e);

/* Write result sets (bounds) as punch blocks, one subcase per set:
 * $DISPLACEMENTS / $VELOCITY / $ACCELERATION blocks of every grid result
 * (grid lines T1 T2 T3, -CONT- R1 R2 R3; scalar / extra points one value
 * on an "S" / "E" line, as in mode sets) and $ELEMENT FORCES / STRESSES /
 * STRAINS blocks of every element result (nmode 1), titled with the set's
 * title, subtitle and label.  Every value is checked before the file is
 * created; written through gm_textout (io/outfile.h) and moved onto path
 * when complete (an existing
 * file is replaced: callers decide about force).  Errors: GMSS_E_ARG
 * (NULL, a newline in a title, unknown quantity, a non-finite value other
 * than NaN in an element component without a bound (gm_elem_comp_no_bound,
 * written as the field "NaN", which io/punch.c reads back), an
 * element result with nmode != 1), GMSS_E_UNSUPPORTED (sub-locations),
 * GMSS_E_IO. */
int punch_write_results(const gm_results *r, const char *path,
                        const gm_punch_write_opts *o, gm_err *e);

#endif
