/* punch.h — NASTRAN punch (.pch) files: modal result blocks and DMIG
 * bulk-data matrices.
 *
 * What is read (doc/formats-text.md, "Punch"):
 *   - result blocks, each opened by `$TITLE`, `$SUBTITLE`, `$LABEL`, a
 *     result-type line, `$REAL OUTPUT` (or `$REAL-IMAGINARY OUTPUT`),
 *     `$SUBCASE ID =`, and per mode `$EIGENVALUE = ... MODE = ...`;
 *   - `$EIGENVECTOR` blocks, and `$DISPLACEMENTS` blocks that carry an
 *     `$EIGENVALUE` line: one record per point, `id  G  T1 T2 T3` followed by
 *     a `-CONT-` line with R1 R2 R3 (scalar/extra points: one value, no
 *     `-CONT-`); into one gm_modeset per subcase (modes ascending by mode
 *     number, points ascending by id, shapes [mode][point][6]);
 *   - `$ELEMENT FORCES` blocks (with `$ELEMENT TYPE = code NAME`): one
 *     gm_elemres per subcase and element type; each record (an element line
 *     and its `-CONT-` lines) is one item, values in punch order, component
 *     names "V1".."Vn" (the punch names none); a repeated element id in a
 *     block gives sub = 1, 2, ...;
 *   - DMIG cards (header card + column cards; small-field, large-field
 *     `DMIG*` and free-field comma forms) into gm_file.matrix with DOF labels
 *     row_grid/row_comp/col_grid/col_comp.  Rows and columns are the sorted
 *     (grid, component) pairs the cards use; square (form 1) and symmetric
 *     (form 6) matrices use the union of row and column DOFs for both.  A
 *     form 6 matrix stores the UPPER triangle (row index <= column index):
 *     terms given below the diagonal are moved to their mirror position.
 * Modes: eigenvalue from the `$EIGENVALUE` line, radians = sqrt(|eigenvalue|),
 * cycles = radians / 2 pi, generalized mass and stiffness NAN (the punch
 * carries none), order = mode number.  Complex-eigenvalue output
 * (`$REAL-IMAGINARY OUTPUT`, SOL 107) is accepted only when it is undamped
 * (real part of every eigenvalue 0 and every imaginary shape part 0): the mode
 * is then real with radians = |imaginary part|, eigenvalue = radians^2 (a
 * notice says so); otherwise GMSS_E_UNSUPPORTED.  Other result blocks
 * (`$SPCF`, stresses, static displacements, ...) and other bulk cards are
 * skipped with one notice each.
 */
#ifndef GM_PUNCH_H
#define GM_PUNCH_H

#include <stdint.h>

#include "modeset.h"

/* Longest punch record (a point or element line with its -CONT- lines), in
 * values; a longer one is a GMSS_E_LIMIT error. */
#define GM_PUNCH_MAX_RECORD 1024

/* 1 when the first n bytes look like a punch file (a `$TITLE`, `$SUBTITLE`,
 * `$LABEL` or `$EIGENVECTOR` line, or a DMIG card, among the first lines,
 * and no NUL bytes) or a NASTRAN bulk data file (its first line after `$`
 * comments a common bulk data card or BEGIN BULK: its DMIG cards may come
 * later), else 0.  Never reads past p[n-1]. */
int gm_punch_sniff(const unsigned char *p, int64_t n);

/* Read the punch file at path into out (initialised here; on failure out is
 * left freed and empty).  o may be NULL (defaults).  o->subcase selects one
 * subcase (0 all), o->want_shapes / want_elements / want_matrices skip
 * eigenvector values / element forces / DMIG matrices.
 * Errors name the file and line: GMSS_E_IO (missing, a directory),
 * GMSS_E_FORMAT (empty, garbage, a data line outside a result block, a
 * point record with the wrong number of values, a mode missing points or
 * elements, a repeated point, a malformed DMIG card or duplicate term,
 * non-numeric or non-finite values), GMSS_E_UNSUPPORTED (damped complex
 * modes, magnitude-phase eigenvectors), GMSS_E_LIMIT (record longer than
 * GM_PUNCH_MAX_RECORD, counts above GM_MAX_*), GMSS_E_NOTFOUND (o->subcase
 * absent), GMSS_E_NOMEM. */
int gm_punch_read(const char *path, const gm_read_opts *o, gm_file *out,
                  gm_err *e);

#endif
