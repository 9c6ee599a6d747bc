/* modeset.h — the core data types that readers fill and numerics consume.
 *
 * A gm_file is everything one input file held: zero or more mode sets (one per
 * subcase), matrices, grid geometry, mass properties, time-history tables and
 * an inventory of what the file contained (for `gmss info`).  Readers in io/
 * fill it; they never compute physics (no renormalisation, no unit change).
 *
 * Ownership: every pointer inside a gm_file is owned by it and released by
 * gm_file_free().  All arrays are allocated with malloc/calloc.
 *
 * Layouts (row-major, C order):
 *   gm_modeset.shape   [nmode][npoint][6]   T1 T2 T3 R1 R2 R3 (scalar points
 *                                           use component 0, the rest are 0)
 *   gm_modeset.shape32 the same, in single precision (see gm_shape_at)
 *   gm_elemres.value   [nmode][nitem][ncomp]
 *   gm_elemres.value32 the same, in single precision times a per-mode
 *                      factor (see gm_elemres_at, gm_elemres_narrow)
 *   gm_table.data      [nrow][ncol]
 *   gm_matrix          compressed sparse column (dense input is stored with
 *                      every entry present)
 */
#ifndef GM_MODESET_H
#define GM_MODESET_H

#include <stddef.h>
#include <stdint.h>

#include "error.h"

/* Sanity maxima used by every reader before allocating from a file-claimed
 * count (the count is also checked against the bytes left in the file). */
#define GM_MAX_MODES   1000000
#define GM_MAX_POINTS  100000000
#define GM_MAX_COMPS   4096
#define GM_NAME_MAX    32

/* ---- one mode -------------------------------------------------------- */
typedef struct gm_mode {
    int32_t id;          /* mode number as the file gives it */
    int32_t order;       /* extraction order (LAMA), or = id */
    double eigenvalue;   /* lambda = omega^2 (rad/s)^2 */
    double radians;      /* omega, rad/s */
    double cycles;       /* f, Hz */
    double genmass;      /* generalized mass; NAN when the file has none */
    double genstiff;     /* generalized stiffness; NAN when absent */
} gm_mode;

/* point kinds (NASTRAN's 'gridtype' codes in eigenvector tables) */
enum { GM_POINT_GRID = 1, GM_POINT_SCALAR = 2, GM_POINT_EXTRA = 3,
       GM_POINT_FLUID = 7 };

typedef struct gm_point {
    int32_t id;          /* grid / scalar point id */
    int32_t kind;        /* GM_POINT_* */
    int32_t cd;          /* output coordinate system id (-1 unknown) */
} gm_point;

/* result kinds of element tables */
enum { GM_RES_FORCE = 1, GM_RES_STRESS = 2, GM_RES_STRAIN = 3 };

/* Per-mode element results of one element type from one table.  An "item"
 * is one output row: element eid at sub-location sub (end/station/node/fibre
 * index as the file orders them, 0 when an element has one row).  */
typedef struct gm_elemres {
    char table[GM_NAME_MAX];      /* "OEF1X", "OES1X1", "ELEMENT_FORCE/BAR" */
    char etype[GM_NAME_MAX];      /* "CBAR", "CQUAD4", ... */
    int32_t etype_code;           /* NASTRAN element type number, 0 unknown */
    int32_t kind;                 /* GM_RES_* */
    int32_t ncomp;
    char (*comp)[GM_NAME_MAX];    /* [ncomp] component names, file order */
    int64_t nitem;
    int32_t *eid;                 /* [nitem] */
    int32_t *sub;                 /* [nitem] */
    int32_t nmode;                /* = owning modeset's nmode, mode order */
    double *value;                /* [nmode][nitem][ncomp] */
    float *value32;               /* the same as floats, when every value
                                     was exactly a float (gm_elemres_narrow:
                                     the spacecraft's forces from a 32-bit
                                     OP2); at most one of value and value32
                                     is set.  Read through gm_elemres_at */
    double *scale32;              /* [nmode] with value32: mode k's values
                                     are (double)value32[..] * scale32[k]
                                     (unit modal mass); NULL = 1 */
} gm_elemres;

/* One subcase's modes. */
typedef struct gm_modeset {
    int32_t subcase;
    char title[128];
    char source_table[GM_NAME_MAX];  /* e.g. "OUGV1", "EIGENVECTOR" */
    int32_t nmode;
    gm_mode *mode;                   /* [nmode] */
    int32_t npoint;
    gm_point *point;                 /* [npoint], ascending id */
    double *shape;                   /* [nmode][npoint][6], NULL if none */
    float *shape32;                  /* the same as the file's floats, when
                                        the file held single precision
                                        (32-bit OP2 real modes): at most one
                                        of shape and shape32 is set.  Read
                                        either through gm_shape_at/_copy */
    int32_t nelemres;
    gm_elemres *elemres;             /* [nelemres] */
    int32_t complex_part;            /* nonzero: the file held complex
                                        eigenvectors and shape holds their
                                        real parts (OP2; readers say so in a
                                        notice) */
} gm_modeset;

/* A matrix (OUTPUT2 DMAP matrix, OP4, DMIG) in CSC form. */
typedef struct gm_matrix {
    char name[GM_NAME_MAX];
    int32_t nrow, ncol;
    int32_t form;        /* NASTRAN form: 1 square, 2 rect, 6 symmetric, ... */
    int32_t precision;   /* bytes per real in the file: 4 or 8 */
    int64_t nnz;
    int64_t *colptr;     /* [ncol+1] */
    int32_t *rowind;     /* [nnz] 0-based */
    double *val;         /* [nnz] */
    /* optional DOF labels (DMIG): grid and component per row / column */
    int32_t *row_grid, *row_comp, *col_grid, *col_comp;
} gm_matrix;

/* Grid geometry (GEOM1 GRID / BGPDT / HDF5 INPUT/NODE/GRID). */
typedef struct gm_grid {
    int32_t id;
    int32_t cp;          /* coordinate system of x (0 basic) */
    int32_t cd;          /* output coordinate system */
    int32_t ps;          /* permanent SPC components as digits, 0 none */
    double x[3];
} gm_grid;

/* Grid point weight generator output (OGPWG). */
typedef struct gm_gpwg {
    int32_t present;
    int32_t ref_point;
    double mo[36];       /* rigid-body mass matrix about ref point, 6x6 */
    double s[9];         /* transformation to principal mass axes */
    double mass[3];
    double cg[9];
    double is[9];
    double iq[3];
    double q[9];
} gm_gpwg;

/* The run's PARAM entries from the OP2's PVT0 table (io/op2.c,
 * doc/formats-op2.md "PVT0") or the MSC HDF5's
 * /NASTRAN/INPUT/PARAMETER/PVT tables (io/h5msc.c): what gmss needs of them -- PARAM,GRDPNT, the
 * reference point of MEFFMASS and the grid point weight generator
 * (io/meff.h), WTMASS -- plus the first GM_PVT0_MAX entries for the
 * inventory.  present 0: the file has neither (punch, an OP2 or HDF5
 * written without it). */
#define GM_PVT0_MAX 64
enum { GM_PARAM_INT = 1, GM_PARAM_REAL = 2, GM_PARAM_CHAR = 3,
       GM_PARAM_COMPLEX = 5, GM_PARAM_LOGICAL = 7 };
typedef struct gm_param {
    char name[9];        /* blank-stripped, e.g. "GRDPNT" */
    int32_t type;        /* GM_PARAM_* */
    int64_t i;           /* INT, LOGICAL */
    double r[2];         /* REAL (r[0]), COMPLEX */
    char s[9];           /* CHAR, blank-stripped */
} gm_param;
typedef struct gm_pvt0 {
    int32_t present;     /* the file has a PVT0 table */
    int32_t complete;    /* every entry was decoded (else a notice says at
                            which byte decoding stopped) */
    int32_t has_grdpnt;  /* PARAM,GRDPNT among the decoded entries */
    int32_t grdpnt;      /* its value (-1 NASTRAN's default: none) */
    int32_t has_wtmass;
    double wtmass;
    int32_t nparam;      /* entries kept in param (all when <= GM_PVT0_MAX) */
    int32_t nall;        /* entries decoded */
    gm_param param[GM_PVT0_MAX];
} gm_pvt0;

/* A numeric table (CSV time histories, small tables). */
typedef struct gm_table {
    char name[GM_NAME_MAX];
    int32_t nrow, ncol;
    char (*colname)[GM_NAME_MAX];   /* [ncol] */
    double *data;                   /* [nrow][ncol] */
} gm_table;

/* Inventory line for `gmss info`. */
typedef struct gm_table_info {
    char name[128];          /* table / dataset name (HDF5: full path) */
    int64_t offset;          /* byte offset of its start in the file, -1 n/a */
    int64_t size;            /* bytes, -1 unknown */
    char what[96];           /* short description: "eigenvectors SORT1", ... */
} gm_table_info;

typedef struct gm_file {
    char path[1024];
    char format[16];        /* "op2", "punch", "hdf5", "op4", "csv" */
    char variant[32];       /* "MSC", "NX", "text", "binary", ... */
    int32_t big_endian;     /* 1 big, 0 little, -1 n/a */
    int32_t word_bytes;     /* 4 or 8, 0 n/a */

    int32_t ntable;  gm_table_info *table;
    int32_t nset;    gm_modeset *set;
    int32_t nmatrix; gm_matrix *matrix;
    int32_t ngrid;   gm_grid *grid;
    gm_gpwg gpwg;
    gm_pvt0 pvt0;           /* OP2 PVT0 / HDF5 PVT (PARAMs); present 0: none */
    int32_t nseries; gm_table *series;
    int32_t nnotice; char **notice;   /* skipped types etc., in file order */
    /* Result sets (static subcases: bounds written by gmss, SOL 101
     * output) when gm_read_opts.want_results asked for them and the file
     * has any; NULL otherwise.  Owned; geometry stays in grid above. */
    struct gm_results *results;
} gm_file;

/* ---- result sets (what the writers write back) ------------------------
 * One bound case (event x combination rule x tuning case) = one result set,
 * written as one subcase that post-processors open like any other.  Grid
 * quantities are [npoint][6] in each point's output system; element
 * quantities reuse gm_elemres with nmode = 1 (value [nitem][ncomp]), the
 * same element types and component layouts as the spacecraft run wrote. */
enum { GM_QTY_DISPLACEMENT = 1, GM_QTY_VELOCITY = 2, GM_QTY_ACCELERATION = 3,
       /* single-point constraint force (OP2 OQG1 table code 3, punch
        * $SPCF): the interface force / moment bounds at the interface grid
        * (issue 16); T1..R3 = forces and moments */
       GM_QTY_SPCFORCE = 4 };

typedef struct gm_gridres {
    int32_t quantity;        /* GM_QTY_* */
    int32_t npoint;
    gm_point *point;         /* [npoint], ascending id */
    double *value;           /* [npoint][6] T1..R3 */
} gm_gridres;

typedef struct gm_resultset {
    int32_t subcase;         /* 1, 2, ... unique within a gm_results */
    char title[128];         /* e.g. "GMSS BOUND LIFTOFF" */
    char subtitle[128];      /* e.g. "LV RSS / SC RSS / TUNING GLOBAL 1.035" */
    char label[128];         /* free text for the analyst */
    int32_t ngridres;
    gm_gridres *gridres;     /* displacement / acceleration bounds */
    int32_t nelemres;
    gm_elemres *elemres;     /* member-load / stress bounds, nmode = 1 */
} gm_resultset;

typedef struct gm_results {
    int32_t nset;
    gm_resultset *set;
    int32_t ngrid;
    gm_grid *grid;           /* geometry so a viewer can draw the model */
} gm_results;

void gm_results_free(gm_results *r);
gm_resultset *gm_results_add_set(gm_results *r, gm_err *e);
gm_gridres *gm_resultset_add_gridres(gm_resultset *s, gm_err *e);
gm_elemres *gm_resultset_add_elemres(gm_resultset *s, gm_err *e);
/* f->results, allocated (empty) on first use; NULL with e = GMSS_E_NOMEM. */
gm_results *gm_file_results(gm_file *f, gm_err *e);
/* The set of subcase in r, or NULL. */
gm_resultset *gm_results_find_set(const gm_results *r, int32_t subcase);

/* What a reader should load (memory close to what is asked for). */
typedef struct gm_read_opts {
    int32_t subcase;       /* 0: all subcases */
    int32_t want_shapes;   /* nonzero: load eigenvectors */
    int32_t want_elements; /* nonzero: load element results */
    int32_t want_matrices; /* nonzero: load matrices */
    gm_log log;            /* notices go here as well as into gm_file */
    int32_t want_results;  /* nonzero: also read result sets (static
                              subcases) into gm_file.results; 0 (default):
                              they are skipped with a notice, as always */
    int32_t threads;       /* threads a reader may use for bulk values
                              (OP2 eigenvectors): 0 (default) one per
                              online CPU for large reads, 1 serial, N up to
                              N; results and errors do not depend on it */
    int32_t inventory;     /* nonzero: an OP2 without modes, matrices or
                              result sets is read (tables and notices only)
                              instead of failing with GMSS_E_NOTFOUND */
} gm_read_opts;

/* Defaults: everything, all subcases, no log. */
void gm_read_opts_default(gm_read_opts *o);

void gm_file_init(gm_file *f);
void gm_file_free(gm_file *f);
void gm_modeset_free(gm_modeset *m);
void gm_elemres_free(gm_elemres *r);
void gm_matrix_free(gm_matrix *a);
void gm_table_free(gm_table *t);

/* Append helpers: grow the array by one zeroed element, return a pointer to
 * it, or NULL (with e set to GMSS_E_NOMEM). */
gm_modeset *gm_file_add_set(gm_file *f, gm_err *e);
gm_matrix *gm_file_add_matrix(gm_file *f, gm_err *e);
gm_table *gm_file_add_series(gm_file *f, gm_err *e);
gm_table_info *gm_file_add_table(gm_file *f, const char *name, int64_t offset,
                                 int64_t size, const char *what, gm_err *e);
gm_elemres *gm_modeset_add_elemres(gm_modeset *m, gm_err *e);
/* Record a notice in f (and forward it to log); printf-style. */
int gm_file_notice(gm_file *f, const gm_log *log, const char *fmt, ...)
#if defined(__GNUC__)
    __attribute__((format(printf, 3, 4)))
#endif
    ;

/* Lookups; NULL / -1 when absent. */
gm_modeset *gm_file_find_set(const gm_file *f, int32_t subcase);
int32_t gm_modeset_point_index(const gm_modeset *m, int32_t id);

/* Compare two mode sets: same modes, points and shapes within rtol (relative
 * to each mode's max |shape|); returns 0 when equal, else fills why[]. */
int gm_modeset_compare(const gm_modeset *a, const gm_modeset *b, double rtol,
                       char *why, size_t whylen);

/* Shapes: a reader keeps single-precision values as floats (shape32), so a
 * large 32-bit OP2 takes half the memory; widening a float to a double is
 * exact, so every value read through these is the file's value.  The flat
 * index of mode k, point p, component c is ((k * npoint) + p) * 6 + c. */
static inline int gm_modeset_has_shapes(const gm_modeset *m)
{
    return m->shape != NULL || m->shape32 != NULL;
}

static inline double gm_shape_at(const gm_modeset *m, size_t i)
{
    return m->shape ? m->shape[i] : (double)m->shape32[i];
}

/* out[0 .. n) = the shape values at flat indices [i, i + n). */
void gm_shape_copy(const gm_modeset *m, size_t i, size_t n, double *out);

/* The flat index of the first shape value that is not finite, or
 * nmode * npoint * 6 when all are (or there are no shapes). */
size_t gm_shape_nonfinite(const gm_modeset *m);

/* Mode k's npoint * 6 values as doubles: a pointer into m->shape, or buf
 * (npoint * 6 doubles, the caller's) filled from m->shape32. */
const double *gm_shape_mode(const gm_modeset *m, int32_t k, double *buf);

/* Make m->shape the double array (for code that changes shapes in place):
 * converts shape32 and frees it; nothing to do when the shapes are double
 * already or absent.  GMSS_E_NOMEM (m unchanged) when out of memory. */
int gm_modeset_widen(gm_modeset *m, gm_err *e);

/* Element results: value32 keeps forces that are exact floats (as a 32-bit
 * OP2 holds them) in half the memory; a per-mode factor scale32 stands for
 * an in-place rescaling (gm_elemres_scale_mode).  A value read through
 * gm_elemres_at is (double)value32[i] * scale32[k], the same double, bit
 * for bit, as value[i] would hold after value[i] *= scale (widening is
 * exact, the one product is the same product).  Flat index i = (k * nitem
 * + item) * ncomp + comp for mode k. */
static inline double gm_elemres_at(const gm_elemres *r, size_t i)
{
    if (r->value)
        return r->value[i];
    double v = (double)r->value32[i];
    if (r->scale32)
        v *= r->scale32[i / ((size_t)r->nitem * (size_t)r->ncomp)];
    return v;
}

/* Keep r's values as floats when every one of them is exactly a float
 * (finite within float range, or NaN / infinite): converted in place and
 * the array shrunk, so the peak is the double array the reader made.
 * Returns 1 when narrowed, 0 when r stays double (a value with more than
 * float precision, e.g. a CSV or punch input, or already narrowed, or no
 * values). */
int gm_elemres_narrow(gm_elemres *r);

/* Multiply mode k's values by f: in place for double values, into
 * scale32[k] for float values.  GMSS_E_NOMEM (r unchanged) when the
 * scale array cannot be made. */
int gm_elemres_scale_mode(gm_elemres *r, int32_t k, double f, gm_err *e);

/* Overflow-checked allocation of n*size bytes (NULL on overflow / failure). */
void *gm_calloc_array(size_t n, size_t size);

#endif
