/* cbread.h — read a Craig–Bampton spacecraft as NASTRAN delivers it:
 * the CB stiffness and mass (OP4 KAA/MAA or KXX/MXX, or punch / bulk DMIG
 * with the q-set as SPOINTs, component 0) and its output transformation
 * matrices (OP4 MUG1 / MEF1, pyYeti-style DTM / LTM), with the row labels
 * the matrices lack (doc/craig-bampton.md, doc/formats-text.md "CB row
 * labels").
 *
 * b-set rows of K and M:
 *   DMIG      every row labelled with a grid component 1..6 is b-set (in
 *             the reader's order: grid, component ascending), every row of
 *             component 0 (a scalar point) is q-set;
 *   OP4       the rows named by a row list ("1-6", "1-3,7-9": 1-based,
 *             inclusive ranges, T1..R3 of the interface grid for n_b = 6);
 *             a DMIG file with a row list: the list must name exactly the
 *             labelled b-set rows.
 * Matrices are picked by name: the file's only matrix, else the only one
 * named (any case) as listed per role: K: KAA, KXX, KGG; M: MAA, MXX,
 * MGG; displacement OTM: MUG1, DTM; element force OTM: MEF1, LTM;
 * acceleration OTM: ATM.
 *
 * What comes out (gm_cb_model): core/cb.h's gm_cb (ω_s, X, m_si, M_bb),
 * and a gm_file holding one gm_modeset built from the OTMs, as a modes
 * file would give it: modes 1..S ascending (eigenvalue λ_s, unit
 * generalised mass), points = the displacement OTM's grids (ascending;
 * every grid with all of T1..R3, scalar points component 0), shapes
 * DTM_q X, and one gm_elemres per element type of the force OTM (items
 * ascending element id, components in their row-label order, every
 * element of a type with the same components) valued MEF1_q X.  The
 * displacement OTM's b-set columns, φ_R at the output points, go into
 * phi_R_pt.  An acceleration OTM (pyYeti ATM, optional) adds its rows to
 * the displacement OTM's (rows both have must agree).  The truncation
 * data of the CB model itself: dtm_static and ltm_static, the OTMs'
 * static responses to unit b-set accelerations over every q-set mode
 * (core/cb.h cb_otm_static); keep_modes keeps the lowest modes as modes.
 * OTMs are read dense (OP4: gm_op4_read_dense) and turned into the modal
 * arrays, shapes and element values in place where their layout allows
 * (doc/craig-bampton.md, "Cost").
 */
#ifndef GM_CBREAD_H
#define GM_CBREAD_H

#include <stdint.h>

#include "cb.h"
#include "modeset.h"

/* Largest row list / label file entry count, and longest label line. */
#define GM_CBREAD_MAX_LINE 256

typedef struct gm_cb_spec {
    const char *k_path, *m_path;   /* required */
    const char *bset;              /* row list or NULL (DMIG labels) */
    const char *dtm_path;          /* displacement OTM (required) */
    const char *dtm_rows;          /* its row labels: CSV grid,component */
    const char *ltm_path;          /* element force OTM or NULL */
    const char *ltm_rows;          /* CSV element,type,component */
    const char *atm_path;          /* acceleration OTM (pyYeti ATM: the
                                      CB transformation's rows of the
                                      acceleration output DOFs, columns
                                      [b-set; q-set]) or NULL */
    const char *atm_rows;          /* its row labels: CSV grid,component */
    int32_t keep_modes;            /* keep the N lowest CB modes (0 = all);
                                      every mode is in the static parts */
    gm_log log;
} gm_cb_spec;

typedef struct gm_cb_model {
    gm_cb cb;
    int32_t labelled;        /* 1: the b-set came from DMIG labels */
    int32_t *b_grid, *b_comp;/* [nb] the b-set rows' grid and component
                                (from DMIG labels; from a row list: grid
                                0, component 1..6 by position when
                                nb = 6, else 0) */
    char kname[GM_NAME_MAX], mname[GM_NAME_MAX];
    char dname[GM_NAME_MAX], lname[GM_NAME_MAX], aname[GM_NAME_MAX];
    int32_t atm_rows, atm_new_rows; /* the acceleration OTM's rows, and
                                       those not in the displacement OTM
                                       (added to the points) */
    double atm_dev;          /* max |ATM row − DTM row| over the rows both
                                have, relative to the largest |DTM_q X| */
    gm_file modes;           /* set[0]: the modeset described above */
    double *phi_R_pt;        /* [npoint][6][nb]: DTM_b at each point and
                                component (0 where the OTM has no row) */
    int32_t S_all;           /* the q-set's modes (cb.S = the kept ones) */
    double *dtm_static;      /* [npoint][6][nb]: the displacement OTM's
                                static response to unit b-set
                                accelerations, DTM_q K_qq⁻¹ M_qb over all
                                S_all modes (cb_otm_static; 0 where the OTM
                                has no row) */
    double **ltm_static;     /* [modes.set[0].nelemres] (nitem*ncomp) × nb
                                column-major, rows item*ncomp + comp: the
                                element force OTM's MEF1_q K_qq⁻¹ M_qb over
                                all S_all modes (NULL without a force OTM) */
    int32_t nltm;            /* blocks allocated in ltm_static */
    double ltm_b_rel;        /* max |MEF1_b| / max |MEF1_q X| (0 when no
                                force OTM): element forces of a unit
                                boundary motion, 0 for a determinate
                                b-set (rigid motion loads nothing) */
} gm_cb_model;

/* Parse a row list ("1-6", "1,2,3", "7-12,1-6") of 1-based rows within
 * 1..n into rows[] (0-based, in the list's order), at most cap of them.
 * Errors: GMSS_E_FORMAT (syntax, naming the token), GMSS_E_ARG (a row
 * outside 1..n, or repeated), GMSS_E_LIMIT (more than cap). */
int gm_cb_parse_rows(const char *spec, int32_t n, int32_t *rows, int32_t cap,
                     int32_t *count, gm_err *e);

/* Read and assemble; out is initialised here and freed on failure.
 * Errors name the file, the matrix and the row / line / value:
 * GMSS_E_IO, GMSS_E_FORMAT (a missing or ambiguous matrix, sizes that
 * disagree, an OP4 without a row list, a DMIG row that is neither a grid
 * component 1..6 nor a scalar point, a label file with the wrong row
 * count, a bad or repeated label, a grid without all six components, an
 * element missing a component of its type), plus cb_compute's. */
int gm_cb_load(const gm_cb_spec *spec, gm_cb_model *out, gm_err *e);

/* An output transformation matrix in memory, for gm_cb_assemble: val
 * p × ncol column-major (ncol = the a-set), owned by the holder; prec 4
 * or 8 (bytes per value in its source: 4 keeps exact-float modal values
 * as floats); path names the source in messages (a file, or "the
 * caller's arrays"), rows_name its row labels' source; per row id (grid
 * or element id) and comp (grid component 0..6; displacement and
 * acceleration OTMs), or type and cname (element type, upper case, and
 * component name; element force OTM).  cb_otm_free frees every array. */
typedef struct gm_cb_otm {
    const char *path, *rows_name;
    char name[GM_NAME_MAX];
    double *val;
    int32_t p, ncol, prec;
    int32_t *id, *comp;
    char (*type)[GM_NAME_MAX], (*cname)[GM_NAME_MAX];
} gm_cb_otm;

void cb_otm_free(gm_cb_otm *o);

/* The model from matrices and OTMs in memory, the second half of
 * gm_cb_load (which reads the files and calls it; issue 18: the stages
 * build a Craig-Bampton spacecraft from a host's arrays through it, so
 * both give the same numbers): cb_compute(in), the OTMs' modal parts and
 * static responses, the acceleration OTM's rows merged, keep_modes, the
 * mode set, points, shapes and element blocks.  out must be zeroed with
 * out->modes initialised (gm_file_init); kname, mname, labelled, b_grid
 * and b_comp are the caller's to fill.  The OTMs' val arrays are consumed
 * (moved into the model or replaced; the holder still frees what is left
 * with cb_otm_free); atm and ltm may be NULL.  On failure out holds what
 * was built: free it with gm_cb_model_free.  Errors: gm_cb_load's. */
int gm_cb_assemble(const gm_cb_input *in, gm_cb_otm *dtm, gm_cb_otm *atm,
                   gm_cb_otm *ltm, int32_t keep_modes, gm_cb_model *out,
                   gm_err *e);

void gm_cb_model_free(gm_cb_model *m);

#endif
