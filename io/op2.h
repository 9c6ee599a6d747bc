/* op2.h — NASTRAN OP2 reader (MSC and NX, both endiannesses, 32/64-bit words).
 *
 * An OP2 file is a sequence of Fortran unformatted blocks [n][n bytes][n]
 * (n a 4-byte length in the file's byte order).  Blocks whose payload is one
 * word are "markers"; data records are a positive word-count marker followed
 * by a block of that many words, possibly continued by further (marker,
 * block) pairs.  Tables are framed as
 *
 *   name record, -1, trailer record, then for k = 2, 3, ...:
 *   -k 1 f  record           (f = 0: ordinary record, f = 1: matrix column)
 *   ... -k 1 0 0             (end of table)
 *
 * and an optional file header (marker 3: date, tape id, label) precedes them
 * (PARAM,POST,-1 files have it; -2-style files start with a table).  The word
 * size (4 or 8 bytes) and byte order are detected from the first block.
 *
 * What is read (into a gm_file, see core/modeset.h):
 *   - the inventory of every table (name, byte offset, size, description);
 *   - LAMA real eigenvalue summaries; per subcase one gm_modeset;
 *   - eigenvectors OUGV1 / BOUGV1 / OUG1 / OPHIG (SORT1, real; complex
 *     eigenvectors keep the real part with a notice and are marked
 *     gm_modeset.complex_part, which modes / convert / run refuse); SORT2
 *     tables give
 *     GMSS_E_UNSUPPORTED.  Without LAMA each mode's eigenvalue comes from the
 *     eigenvector record header and genmass/genstiff are NAN;
 *   - element forces (OEF1X, OEF1) and stresses (OES1X, OES1X1, OES1) per
 *     mode for CROD, CBEAM, CTUBE, CONROD, CELAS1-4, CQUAD4 (33 and 144),
 *     CBAR, CTRIA3, CBUSH; other element types are recorded as notices
 *     "skipped OEF1X element type N (NAME)" and in the inventory;
 *   - OGPWG mass properties, GEOM1 GRID cards, BGPDT (12-word form) grids;
 *   - OUTPUT2 DMAP matrices, real single or double precision, in CSC form.
 *
 * Content that contradicts itself is GMSS_E_FORMAT naming table, record and
 * both values (doc/formats-op2.md, "Consistency checks"): a mode given
 * twice, a mode number outside 1..2^31-1, one record's analysis code unlike
 * its subcase's, a header without its data record, LAMA radians / cycles
 * unlike its eigenvalue or its eigenvalue unlike the record header's,
 * element results whose modes are not the eigenvectors', ids beyond int32.
 *
 * Memory: the file is never mapped (a file larger than the address space
 * the process may map reads too): it is read with pread through windows;
 * shapes, element results and matrices are allocated only when
 * gm_read_opts asks for them, and only for the selected subcase.  Time is
 * linear in the number of records.
 */
#ifndef GM_OP2_H
#define GM_OP2_H

#include <stdint.h>

#include "modeset.h"

/* Read the OP2 file at path into out (which the function initialises with
 * gm_file_init; the caller releases it with gm_file_free, also on error).
 * opts may be NULL (= gm_read_opts_default).
 *
 * Returns GMSS_OK or a negative status with e naming the file, table, record
 * and byte offset:
 *   GMSS_E_IO          missing file, directory, unreadable
 *   GMSS_E_FORMAT      not an OP2, truncated, framing markers that disagree,
 *                      record sizes that do not fit their table's layout
 *   GMSS_E_UNSUPPORTED SORT2 eigenvectors
 *   GMSS_E_NUMERIC     a NaN / infinite eigenvalue, shape or element value
 *   GMSS_E_NOTFOUND    the file holds no modes (and no matrices were read)
 *   GMSS_E_LIMIT       counts beyond GM_MAX_*
 *   GMSS_E_NOMEM       allocation failure */
int gm_op2_read(const char *path, const gm_read_opts *opts, gm_file *out,
                gm_err *e);

/* 1 if the n bytes at p look like the start of an OP2 file (a first
 * Fortran block of one 4- or 8-byte word holding 2 or 3, either byte order),
 * else 0.  Used by format detection; reads at most 24 bytes. */
int gm_op2_sniff(const unsigned char *p, int64_t n);

/* The component names of a real SORT1 element result row of NASTRAN element
 * type etype (34 CBAR, 33 CQUAD4, ...) and kind (GM_RES_FORCE, GM_RES_STRESS;
 * GM_RES_STRAIN uses the stress layout), from the layouts the OP2 reader
 * decodes: when that type has one row per element of exactly nvalue words
 * after the element id, the names go into names[0 .. nvalue-1] and 1 is
 * returned; otherwise names is untouched and 0 is returned.  Readers of
 * formats without names (punch) use it, so that derived columns (von
 * Mises, principal stresses) are recognised by name and left unbounded. */
int gm_op2_comp_names(int32_t etype, int32_t kind, int32_t nvalue,
                      char (*names)[GM_NAME_MAX]);

#endif
