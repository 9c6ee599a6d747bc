/* fixture_h5msc.h — writes small MSC-layout HDF5 result files with known
 * content, so the h5msc reader is tested without shared/ present.
 *
 * Layout facts copied from a real MSC Nastran file (h5dump -H of
 * peer-data/elements/modes_elements.h5): dataset paths, compound member
 * names, member types (H5T_STD_I64LE / H5T_IEEE_F64LE, H5T_ARRAY{[3]} for
 * GRID X, [11] arrays for BEAM), 1-D chunked datasets with unlimited max
 * dims, deflate level 1 and an int64 "version" attribute.  QUAD4
 * (centre-only) force is not in that file: the fixture gives it TRIA3's
 * members (EID MX MY MXY BMX BMY BMXY TX TY DOMAIN_ID), an assumption.
 *
 * Content (the same for every variant, up to the deliberate damage):
 *   subcase 1: 3 modes, eigenvalue summary under SUBCASE 0 domains (as MSC
 *              writes single-subcase runs); subcase 2: 2 modes, summary
 *              under its own SUBCASE 2 domains.
 *   points 1 3 5 7 10 (GRID) and 100 (SPOINT), written out of order.
 *   element tables: fx_h5msc_etables[], one item per element.
 * Every number is a small dyadic rational, exact in float32 as well.
 */
#ifndef GM_FIXTURE_H5MSC_H
#define GM_FIXTURE_H5MSC_H

#include <stddef.h>
#include <stdint.h>

#include "modeset.h"

enum {
    FX_H5_PLAIN = 0,
    FX_H5_FLOAT32 = 1 << 0,        /* reals as float32, integers as int32 */
    FX_H5_REORDER = 1 << 1,        /* every compound's members reversed */
    FX_H5_NAN = 1 << 2,            /* EIGENVECTOR row 8 (subcase 1 mode 2,
                                      point 1) has Y = NaN */
    FX_H5_BAD_DOMAIN = 1 << 3,     /* EIGENVECTOR row 4 has DOMAIN_ID 999 */
    FX_H5_DROP_ROW = 1 << 4,       /* last EIGENVECTOR row left out */
    FX_H5_NO_EIGENVALUE = 1 << 5,  /* SUMMARY/EIGENVALUE not written */
    FX_H5_NO_NASTRAN = 1 << 6,     /* a valid HDF5 file holding only /OTHER */
    FX_H5_USERBLOCK = 1 << 7,      /* 512-byte user block before the
                                      superblock */
    FX_H5_BUCKLING_2 = 1 << 8      /* subcase 2's result domains have
                                      ANALYSIS 8 (buckling), as SOL 105 */
};

#define FX_H5_NPOINT 6
#define FX_H5_NGRID 5
#define FX_H5_SPOINT 100
/* the row (0-based) of EIGENVECTOR that FX_H5_NAN damages */
#define FX_H5_NAN_ROW 8
#define FX_H5_BAD_ROW 4

/* Point ids, ascending. */
extern const int32_t fx_h5msc_point_id[FX_H5_NPOINT];

/* Number of modes of subcase 1 or 2 (0 for any other). */
int fx_h5msc_nmode(int subcase);

/* Mode `mode` (1-based number) of a subcase: eigenvalue, omega, f, gen.
 * mass and stiffness as written. */
void fx_h5msc_mode(int subcase, int mode, gm_mode *out);

/* Eigenvector entry: subcase, mode number, point id, component 0..5. */
double fx_h5msc_phi(int subcase, int mode, int32_t id, int comp);

/* Grid i (0..FX_H5_NGRID-1, ascending id) as written in INPUT/NODE/GRID. */
void fx_h5msc_grid(int i, gm_grid *out);

/* One element result table the fixture writes. */
typedef struct fx_h5msc_etable {
    const char *group;     /* "ELEMENT_FORCE" or "STRESS" */
    const char *name;      /* dataset name: "BAR" */
    const char *etype;     /* NASTRAN name the reader should report, or NULL
                              for a type the reader does not read */
    int neid;
    int32_t eid[2];
    int ncomp;             /* numeric components (arrays expanded) */
    const char *comp0, *complast;  /* first and last component names */
} fx_h5msc_etable;

extern const fx_h5msc_etable fx_h5msc_etables[];
extern const int fx_h5msc_netable;

/* Component comp (0-based, arrays expanded, file order of the PLAIN
 * variant) of element eid in table t for a subcase / mode number. */
double fx_h5msc_elem(int t, int subcase, int mode, int32_t eid, int comp);

/* Name of component comp of table t as the reader should report it:
 * "BM1A", or "SD[3]" for element 3 of an array field.  Writes buf. */
const char *fx_h5msc_comp_name(int t, int comp, char *buf, size_t n);

/* Write the fixture with the given FX_H5_* flags to path.  Returns 0, or -1
 * with a reason in why[]. */
int fx_h5msc_write(const char *path, unsigned flags, char *why,
                   size_t whylen);

/* One value edit of a dataset as the fixture writes it (the mutations of
 * tests/test_h5msc.c and of the structured fuzz harness): row `row` of the
 * dataset whose path ends in "/<table>" ("DOMAINS", "EIGENVALUE",
 * "EIGENVECTOR", "GRID", "SPOINT", "BAR", ...), field `field`, array
 * element k (0 for a scalar).  Integer fields take ivalue, real fields
 * value; an edit naming a row, field or element the dataset does not have
 * is ignored (fx_h5msc_write_edits counts the ones applied).  The file
 * types stay those of the variant (an int64 edit into an FX_H5_FLOAT32
 * file is converted, and clamped, by HDF5). */
typedef struct fx_h5_edit {
    const char *table;
    int row;
    const char *field;
    int k;
    double value;
    int64_t ivalue;
} fx_h5_edit;

/* Dataset rows in the fixture (for edits): DOMAINS row of (subcase, mode)'s
 * result domain, EIGENVALUE row of (subcase, mode), first EIGENVECTOR row
 * of (subcase, mode), GRID row of grid id (written order 5 1 10 3 7);
 * -1 for none. */
int fx_h5msc_domain_row(int subcase, int mode);
int fx_h5msc_eigenvalue_row(int subcase, int mode);
int fx_h5msc_eigenvector_row(int subcase, int mode);
int fx_h5msc_grid_row(int32_t id);

/* fx_h5msc_write with edits ed[0..ned) applied; *napplied (may be NULL)
 * receives the number of edits that hit a value. */
int fx_h5msc_write_edits(const char *path, unsigned flags,
                         const fx_h5_edit *ed, int ned, int *napplied,
                         char *why, size_t whylen);

#endif
