/* h5msc_write.h — write result sets (bounds) and mode sets in MSC Nastran's
 * HDF5 layout, and gmss's own self-describing /GMSS group.
 *
 * MSC layout (facts from h5dump of peer-data/elements/modes_elements.h5;
 * doc/formats-hdf5.md, doc/formats-writers.md): every table a 1-D chunked
 * dataset of a compound type, unlimited maximum size, deflate level 1,
 * integers H5T_STD_I64LE, reals H5T_IEEE_F64LE, an int64 attribute
 * "version"; the file attribute SCHEMA = 20200; every result dataset has
 * its /INDEX/... twin (DOMAIN_ID, POSITION, LENGTH) over its rows, which
 * are grouped by domain.
 *
 *   /NASTRAN/RESULT/DOMAINS                 ID SUBCASE STEP ANALYSIS
 *                                           TIME_FREQ_EIGR EIGI MODE ...
 *   /NASTRAN/INPUT/NODE/GRID                ID CP X[3] CD PS SEID DOMAIN_ID
 *   /NASTRAN/INPUT/NODE/SPOINT, EPOINT      ID DOMAIN_ID (scalar / extra
 *                                           points of the results)
 *   result sets (h5msc_write_results): one domain per gm_resultset
 *   (ANALYSIS 1 = statics, SUBCASE = its subcase):
 *   /NASTRAN/RESULT/NODAL/DISPLACEMENT, VELOCITY, ACCELERATION
 *                                           ID X Y Z RX RY RZ DOMAIN_ID
 *   /NASTRAN/RESULT/ELEMENTAL/ELEMENT_FORCE/<TYPE>, STRESS/<TYPE>,
 *                            STRAIN/<TYPE>  MSC's fields (gm_elem_layout)
 *   /GMSS/RESULT_SETS                       SUBCASE DOMAIN_ID TITLE SUBTITLE
 *                                           LABEL (MSC keeps titles in the
 *                                           case-control tables)
 *   mode sets (h5msc_write_modesets): per (subcase, mode) a summary domain
 *   (ANALYSIS 0) and a result domain (ANALYSIS 2, MODE, TIME_FREQ_EIGR =
 *   eigenvalue):
 *   /NASTRAN/RESULT/SUMMARY/EIGENVALUE      MODE ORDER EIGEN OMEGA FREQ MASS
 *                                           STIFF RESFLG FLDFLG DOMAIN_ID
 *   /NASTRAN/RESULT/NODAL/EIGENVECTOR       ID X Y Z RX RY RZ DOMAIN_ID
 *   element datasets per mode as above.
 *
 * Element results of either form (gm_elem_map: read from OP2 / made by the
 * bound modules, or read from MSC HDF5) are written with MSC's field names;
 * OP2 components MSC's compound has no field for (plate stress angle,
 * principal stresses, von Mises) are left out with a notice to o->log.
 *
 * gmss's own group: named double arrays with string attributes, written by
 * h5_gmss_group_write (generic: path + dims + data + attribute strings,
 * nothing of the numerics modules), and texts (job file, versions) by
 * h5_gmss_text_write.
 *
 * HDF5's automatic error printing is switched off for the calling thread
 * during each call and restored (as io/h5msc.c does).
 *
 * Disk errors: HDF5 1.10.8 does not recover from a failed H5Fclose of a
 * disk file (the file id stays registered and library shutdown at process
 * exit crashes in H5F__close_cb).  Files up to core_max_bytes are therefore
 * built in memory (core driver, no backing store) and their image written
 * by this module; only larger files take HDF5's own disk path, where a
 * full disk still returns GMSS_E_IO and removes the temporary but leaves
 * HDF5 in that state.
 */
#ifndef GM_H5MSC_WRITE_H
#define GM_H5MSC_WRITE_H

#include <hdf5.h>
#include <stdint.h>

#include "modeset.h"

#define GM_H5_MAX_RANK 8

/* One named double array for the /GMSS group. */
typedef struct gm_h5_array {
    const char *path;        /* absolute, under /GMSS/: "/GMSS/SRS/CURVES" */
    int32_t rank;            /* 0 (scalar) .. GM_H5_MAX_RANK */
    const int64_t *dims;     /* [rank], C order (last index fastest) */
    const double *data;      /* prod(dims) values (NaN allowed) */
    const char *units;       /* attribute "units", NULL: none */
    const char *description; /* attribute "description", NULL: none */
    int32_t nattr;           /* further string attributes */
    const char *const *attr_name;
    const char *const *attr_value;
} gm_h5_array;

/* One text (job file, versions, ...) stored as a variable-length UTF-8
 * string dataset. */
typedef struct gm_h5_text {
    const char *path;        /* absolute, under /GMSS/ */
    const char *text;
    const char *description; /* NULL: none */
} gm_h5_text;

typedef struct gm_h5_write_opts {
    int force;               /* replace an existing file */
    int deflate;             /* 0..9; default 1 (MSC's) */
    const gm_h5_array *gmss; /* also write these /GMSS arrays (may be NULL) */
    int32_t ngmss;
    const gm_h5_text *text;  /* and these texts */
    int32_t ntext;
    gm_log log;              /* notices (fields MSC's layout lacks) */
    int64_t core_max_bytes;  /* files estimated up to this size are built in
                                memory and written with write(2), so a disk
                                error (full, file size limit) is reported
                                cleanly; larger ones are written by HDF5
                                directly.  0 = 512 MB, < 0 = never */
} gm_h5_write_opts;

/* Defaults: no force, deflate 1, nothing extra, no log. */
void h5msc_write_opts_default(gm_h5_write_opts *o);

/* Write r to path in MSC's layout (atomically: op2_write.h, gm_outfile).
 * o may be NULL.  Errors: GMSS_E_ARG (NULL r, duplicate subcases, unknown
 * quantity, points not ascending, non-finite values — naming subcase,
 * point/element and field; element results with nmode != 1; a bad /GMSS
 * array), GMSS_E_UNSUPPORTED (element type without a layout), GMSS_E_IO
 * (exists without force, cannot create, HDF5 write / close failed — the
 * message names the dataset), GMSS_E_NOMEM. */
int h5msc_write_results(const char *path, const gm_results *r,
                        const gm_h5_write_opts *o, gm_err *e);

/* Write nset mode sets and ngrid grids (may be 0) to path: what
 * io/h5msc.c reads back.  Genmass / genstiff NAN (unknown) are written as
 * NaN, which io/h5msc.c reads back as unknown.
 * Errors: as h5msc_write_results; GMSS_E_ARG also for element results
 * whose nmode differs from their set's. */
int h5msc_write_modesets(const char *path, const gm_modeset *sets,
                         int32_t nset, const gm_grid *grid, int32_t ngrid,
                         const gm_h5_write_opts *o, gm_err *e);

/* Write n arrays into the open file (intermediate groups are created; the
 * group /GMSS gets attributes creator = "gmss" and layout = "1" when this
 * function creates it).  Errors: GMSS_E_ARG (path not under /GMSS/, rank
 * out of range, a negative dimension, NULL data for a non-empty array, an
 * attribute name NULL), GMSS_E_IO (HDF5 refused: existing path, ... — the
 * message names the path). */
int h5_gmss_group_write(hid_t file, const gm_h5_array *a, int32_t n,
                        gm_err *e);

/* Write one text dataset (see gm_h5_text).  Errors as above. */
int h5_gmss_text_write(hid_t file, const gm_h5_text *t, gm_err *e);

#endif
