/* dti.h — OTM row labels from the DTI tables of a NASTRAN EXTSEOUT punch
 * (issue 17 item 1: MUG1 / MEF1 rows named by DTI TUG1 / TEF1).
 *
 * SOL 103 with EXTSEOUT(... DMIGPCH) writes, beside the DMIGs, DTI bulk
 * entries whose record 2 names the rows of the output transformation
 * matrices it puts in the OP4 (facts read on pyYeti's real EXTSEOUT
 * punches nas2cam_extseout/inboard.pch, outboard.pch,
 * reduced_bset_notall6.pch, cla_test_data_2020/outboard.pch; pyYeti's
 * nastran.rddtipch is the independent reader):
 *
 *   DTI     TUG1    2
 *           TYPE    ID      COMP    ROW     TYPE    ID      COMP    ROW
 *           1       3       6       1       1       4       6       7
 *           ...                                     ENDREC
 *
 * one quadruple per output point / element: TYPE (TUG1: 1 grid, 2 scalar
 * point; TEF1 / TES1: the NASTRAN element type code, 34 CBAR), ID, COMP
 * (the rows it takes), ROW (its first row, 1-based, consecutive).
 * Small-field punch only (8-character fields, continuation lines with
 * blank first field).
 *
 * gmss takes: TUG1 type 1 with 6 rows (T1..R3 = components 1..6); type 2
 * (a scalar point) with 1 row, component 0, or with several rows: NASTRAN
 * writes a scalar point with 6 rows (outboard.pch: "2 1995002 6 37",
 * reduced_bset_notall6.pch: "2 7590001 6 3049" .. "2 7590010 6 3103").
 * Measured in the matching OP4s (pyYeti's op4 reader): row 1 is the
 * scalar point's value (1995002, 7590001.. are q-set points: row 1 is 1.0
 * in that modal coordinate's column and zero elsewhere), rows 2..6 are
 * zero in every column (MUG1, and MUG1B of reduced_bset_notall6) --
 * padding of the scalar-point record.  So row 1 is labelled (id, 0) and
 * rows 2.. GM_DTI_PAD; gm_dti_drop_pad removes them from the OTM after
 * checking they are exactly zero (a nonzero value there is an error:
 * gmss would not know what it is).  pyYeti's rddtipch labels the same
 * rows (id, 1..6) -- it does not look at TYPE.  TEF1: the element types
 * io/cbread.c knows, with component names from the OP2 layouts
 * (gm_op2_comp_names: CBAR 8
 * rows BM1A .. TRQ); any other type or row count is refused.
 */
#ifndef GM_DTI_H
#define GM_DTI_H

#include <stdint.h>

#include "error.h"
#include "modeset.h"

/* the component of a scalar point's padding rows (rows 2.. of a TUG1
 * type-2 entry) */
#define GM_DTI_PAD (-1)
/* the rows a TUG1 scalar-point entry may take: NASTRAN writes 6 */
#define GM_DTI_SPOINT_ROWS_MAX 6

/* 1 when the label file at path is a punch with DTI entries (its first
 * line that is not blank or a '#' comment has no comma, and some line
 * starts with "DTI"); 0 otherwise (a CSV, or unreadable: the CSV reader
 * reports that). */
int gm_dti_is_punch(const char *path);

/* The p row labels of an OTM from DTI `name` ("TUG1" for the displacement
 * OTM, "TEF1" the element force OTM) record 2 of the punch at path:
 * elem 0: id[r] grid / scalar point, comp[r] 1..6 / 0, or GM_DTI_PAD
 * for a scalar point's padding rows (remove them with gm_dti_drop_pad
 * before using the labels); elem 1: id[r]
 * element, type[r] its type name ("CBAR"), cname[r] the component name.
 * Errors (GMSS_E_FORMAT, naming path:line and the entry): no such DTI
 * record, large-field entries, a field that is not an integer, a row that
 * does not follow the previous entry's, a total row count other than p,
 * an entry gmss cannot label (see the header). */
int gm_dti_otm_labels(const char *path, const char *name, int elem,
                      int32_t p, int32_t *id, int32_t *comp,
                      char (*type)[GM_NAME_MAX], char (*cname)[GM_NAME_MAX],
                      gm_err *e);

/* Remove the GM_DTI_PAD rows from an OTM val (column-major *p x ncol,
 * as read from mpath, matrix mname) and from its labels id / comp, in
 * place; *p becomes the rows kept.  Every padding row must be exactly
 * zero in every column: else GMSS_E_FORMAT naming the matrix, row,
 * column, value and the scalar point (path, name: the punch and DTI that
 * labelled it).  No padding rows: nothing changes. */
int gm_dti_drop_pad(const char *path, const char *name, const char *mpath,
                    const char *mname, double *val, int32_t *p, int32_t ncol,
                    int32_t *id, int32_t *comp, gm_err *e);

#endif
