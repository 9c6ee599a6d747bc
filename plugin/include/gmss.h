/*
 * gmss.h — the public C ABI of libgmss.so.1
 *
 * gmss computes generalized-modal-shock-spectra bounds on a spacecraft's
 * loads (Trubert & Salama, JPL 1979) from NASTRAN results.  This header is
 * the whole public interface; the `gmss` command is built on it alone.
 *
 * CONVENTIONS (read once, they hold for every function)
 *
 *  Status.  Every function that can fail returns a gmss_status: GMSS_OK (0)
 *    on success, a negative value naming the class of error otherwise.  On
 *    failure the message of the error (what went wrong and where: file,
 *    table, record, byte offset, offending value) is available on the same
 *    thread from gmss_last_error() until the next failing call on that
 *    thread.  Output arguments are left untouched on failure unless stated.
 *
 *  Handles.  All objects are opaque and come in create/destroy pairs:
 *    gmss_session (settings, callbacks) and gmss_file (what one input file
 *    held).  A destroy function accepts NULL.  Objects are independent:
 *    separate sessions and files may be used concurrently from different
 *    threads; one object must not be used by two threads at once.
 *
 *  Ownership.  Strings and arrays returned through `const` pointers are
 *    BORROWED: they belong to the object they came from and stay valid until
 *    that object is destroyed.  Arrays the caller passes in are written up
 *    to the capacity the caller states and never kept.
 *
 *  Options.  Settings are made one at a time by key on a session
 *    (gmss_session_set_param), zstd-style.  Keys below 1000 are stable;
 *    keys from GMSS_PARAM_EXPERIMENTAL_BASE (1000) up may change or vanish
 *    in any release.
 *
 *  Side effects.  The library never prints, never exits and never aborts on
 *    bad input; it never modifies input files and keeps no global mutable
 *    state.  Notices and progress reach the host only through the callbacks
 *    set on a session.
 *
 *  Plugin use.  A host that dlopen()s the library needs one symbol:
 *    gmss_plugin_entry(), which returns a versioned, size-prefixed table of
 *    pointers to every function below.  The same functions are exported
 *    directly for ordinary linking.
 */
#ifndef GMSS_H
#define GMSS_H

#include <stddef.h>
#include <stdint.h>

#ifdef __cplusplus
extern "C" {
#endif

#if defined(__GNUC__)
#define GMSS_API __attribute__((visibility("default")))
#else
#define GMSS_API
#endif

/* ---- versions --------------------------------------------------------- */

/** Library version this header describes: major*10000 + minor*100 + patch. */
#define GMSS_VERSION_MAJOR 0
#define GMSS_VERSION_MINOR 1
#define GMSS_VERSION_PATCH 0
#define GMSS_VERSION_NUMBER \
    (GMSS_VERSION_MAJOR * 10000 + GMSS_VERSION_MINOR * 100 + GMSS_VERSION_PATCH)

/** ABI generation of the plugin entry table (GMSS_1 symbol version). */
#define GMSS_ABI_VERSION 1

/** Version of the library actually loaded, encoded as GMSS_VERSION_NUMBER. */
GMSS_API unsigned gmss_version(void);

/** The same as a string, e.g. "0.1.0".  Static storage; never NULL. */
GMSS_API const char *gmss_version_string(void);

/* ---- status and errors ------------------------------------------------ */

/** Result of every fallible call.  Numbers are stable. */
typedef enum gmss_status {
    GMSS_OK = 0,             /**< success */
    GMSS_E_ARG = -1,         /**< invalid argument from the caller (NULL
                                  handle, index out of range, bad key or
                                  value); nothing was done */
    GMSS_E_IO = -2,          /**< a file could not be opened, read or
                                  written (missing, directory, permission,
                                  disk full) */
    GMSS_E_FORMAT = -3,      /**< input file malformed: truncated, record
                                  length that lies, NaN where a number is
                                  required, inconsistent counts */
    GMSS_E_UNSUPPORTED = -4, /**< input valid but uses a feature gmss does
                                  not implement (e.g. complex OP4) */
    GMSS_E_NOMEM = -5,       /**< memory allocation failed */
    GMSS_E_LIMIT = -6,       /**< input exceeds a hard limit (a count
                                  larger than the file could hold, or than
                                  the documented maxima) */
    GMSS_E_NUMERIC = -7,     /**< numerical failure: singular matrix, root
                                  count mismatch, non-convergence */
    GMSS_E_NOTFOUND = -8,    /**< the requested item (subcase, mode, grid,
                                  matrix) is not in the object */
    GMSS_E_STATE = -9,       /**< call made in a state that does not allow
                                  it */
    GMSS_E_CANCELLED = -10,  /**< the host's progress callback asked to stop */
    GMSS_E_INTERNAL = -11    /**< a bug in gmss; please report it */
} gmss_status;

/** Short constant name of a status ("GMSS_E_FORMAT"); "unknown" otherwise. */
GMSS_API const char *gmss_status_name(gmss_status status);

/**
 * Message of the last failing call on this thread (thread-local storage,
 * valid until the next failing call on the same thread).  Empty string when
 * no call has failed on this thread.  Never NULL.
 */
GMSS_API const char *gmss_last_error(void);

/* ---- sessions ---------------------------------------------------------- */

typedef struct gmss_session gmss_session;

/** Levels of log messages, most severe first. */
typedef enum gmss_log_level {
    GMSS_LOG_ERROR = 1,
    GMSS_LOG_WARNING = 2,
    GMSS_LOG_NOTICE = 3,  /**< something the user should know (a skipped
                               element type, a default taken) */
    GMSS_LOG_INFO = 4,    /**< progress narration */
    GMSS_LOG_DEBUG = 5
} gmss_log_level;

/**
 * Log callback.  `msg` is borrowed for the duration of the call.  Called on
 * the thread that made the library call; must not call back into the same
 * session.
 */
typedef void (*gmss_log_fn)(void *user, int level, const char *msg);

/**
 * Progress callback: `stage` names the work ("read", ...), `fraction` is in
 * [0, 1].  Return 0 to continue, nonzero to cancel (the running call then
 * returns GMSS_E_CANCELLED, leaving no partial output).  Same threading
 * rules as the log callback.
 */
typedef int (*gmss_progress_fn)(void *user, const char *stage,
                                double fraction);

/** Session parameters (gmss_session_set_param keys). */
typedef enum gmss_param {
    /** Threads numerics may use; 0 = as many as the machine has (default),
        1 = serial.  Range 0..1024. */
    GMSS_PARAM_THREADS = 1,
    /** Most verbose level passed to the log callback (default
        GMSS_LOG_NOTICE). Range GMSS_LOG_ERROR..GMSS_LOG_DEBUG. */
    GMSS_PARAM_LOG_LEVEL = 2,
    /** Runs (gmss_run_job, gmss_demo): 1 = also integrate the exact coupled
        transient of the new spacecraft on the recovered LV and report bound
        / transient peak per bound case for every spacecraft mode, member-load
        component, grid displacement and acceleration (method §9; summary,
        HTML report and /GMSS/VERIFY);
        0 = not (default for gmss_run_job; gmss_demo always verifies). */
    GMSS_PARAM_VERIFY = 3,
    /** Runs: how far gmss_run_job goes.  0 = the whole chain (default);
        1 = the recovery and the modal accelerations only (recovered modes
        and accelerations written as CSV); 2 = also the bounds, reported in
        the summary, without result files or report; 3 = the recovery and
        the modal accelerations, then the shock spectra of the recovered
        modal accelerations that give v0 (method §3, §4), written as
        BASENAME_EVENT_srs.csv and BASENAME_EVENT_v0.csv, without the
        bounds (gmss srs JOB.ini).  The values are gmss_run_stop. */
    GMSS_PARAM_RUN_STOP = 4,
    /** The sample problem gmss_sample_write and gmss_demo write (issue 6):
        0 = the documented sample (default); 1 = "heavy": the new
        spacecraft's masses and stiffnesses scaled together so that the
        method §10 mass ratio ||M_ii||_F / ||M_RR||_F is 0.1 (frequencies
        unchanged); 2 = "tuned": its stiffnesses scaled so that its mode
        with the largest axial effective mass lies 1 % above the LV + M0
        mode the thrust oscillation drives (doc/conservatism.md); 3 =
        "cutoff": the default models with an engine cut-off event that
        starts in the quasi-static equilibrium under a steady thrust, not
        at rest (issue 15, doc/sample.md); 4 = "offset": an asymmetric
        spacecraft (a 20x heavier, 20x stiffer +y antenna, centre of
        gravity off the axis); 5 = "inertia": its roll inertia 10x the
        launch vehicle's about the interface; 6 = "resonant": the event's
        thrust and lateral oscillations exactly on LV + M0 modes (those
        nearest the default event's oscillations), sustained; 7 =
        "truncated": the default problem with only the lowest 20 % of the
        new spacecraft's modes written (modes files and table; its LTM run
        and the references stay those of the full spacecraft); 8 =
        "multipoint": a separate 4-grid multi-point problem (issue 17,
        doc/sample.md "Multi-point demo"): its files, its sample.ini and
        ref_physical_resultant.csv. */
    GMSS_PARAM_SAMPLE_VARIANT = 5,

    /** Reading: only this subcase (0 = all, the default). */
    GMSS_PARAM_READ_SUBCASE = 100,
    /** Reading: load mode shapes (1, default) or only eigenvalues (0). */
    GMSS_PARAM_READ_SHAPES = 101,
    /** Reading: load per-mode element results (1, default) or not (0). */
    GMSS_PARAM_READ_ELEMENTS = 102,
    /** Reading: load matrices (1, default) or not (0). */
    GMSS_PARAM_READ_MATRICES = 103,
    /** Reading: a file that holds nothing gmss reads (an OP2 of transient,
        frequency-response or thermal results: no modes, matrices or static
        result sets) opens anyway (1), so that its tables and notices can be
        listed, or fails with GMSS_E_NOTFOUND (0, default).  OP2 only; the
        other formats fail as before.  (`gmss info` sets it.) */
    GMSS_PARAM_READ_INVENTORY = 104,

    /** First experimental key: no stability guaranteed from here up. */
    GMSS_PARAM_EXPERIMENTAL_BASE = 1000
} gmss_param;

/** Values of GMSS_PARAM_RUN_STOP (how far gmss_run_job goes). */
typedef enum gmss_run_stop {
    GMSS_RUN_ALL = 0,       /**< the whole chain (default) */
    GMSS_RUN_RECOVERY = 1,  /**< recovery and modal accelerations (CSV) */
    GMSS_RUN_BOUNDS = 2,    /**< also the bounds, in the summary only */
    GMSS_RUN_SRS = 3        /**< recovery, modal accelerations and the v0
                                 spectra (CSV), no bounds */
} gmss_run_stop;

/** Create a session with default parameters.  *out receives the handle. */
GMSS_API gmss_status gmss_session_create(gmss_session **out);

/** Destroy a session (NULL is allowed).  Files read through it stay valid. */
GMSS_API void gmss_session_destroy(gmss_session *s);

/** Set one parameter.  GMSS_E_ARG for an unknown key or out-of-range value
    (the message names both). */
GMSS_API gmss_status gmss_session_set_param(gmss_session *s, gmss_param key,
                                            int64_t value);

/** Read one parameter's current value into *value. */
GMSS_API gmss_status gmss_session_get_param(const gmss_session *s,
                                            gmss_param key, int64_t *value);

/** Install (or, with fn == NULL, remove) the log callback. */
GMSS_API gmss_status gmss_session_set_log(gmss_session *s, gmss_log_fn fn,
                                          void *user);

/** Install (or, with fn == NULL, remove) the progress callback. */
GMSS_API gmss_status gmss_session_set_progress(gmss_session *s,
                                               gmss_progress_fn fn,
                                               void *user);

/**
 * Interrupt the call running on session s, from another thread: a host's
 * signal-handling thread (the gmss command's, on SIGINT, SIGTERM and
 * SIGHUP, doc/job-file.md "Signals"), a cancel button.  Before it returns,
 * every temporary file of the call's outputs not yet published is removed
 * (they live in private directories OUTDIR/.gmss-PID-XXXXXXXXXXXX); the
 * call's further writes fail and the call returns GMSS_E_CANCELLED.  An
 * output set being published when it is called is completed first (it
 * waits for that, milliseconds), so outputs are whole or absent.  Outputs
 * the call already published stay.  The mark is cleared when the next
 * writing call (gmss_run_job, gmss_demo, gmss_convert, gmss_srs_csv,
 * gmss_sample_write) starts on s.
 *
 * This is the one function that may be called on a session while another
 * thread uses it.  It is not async-signal-safe (it takes a lock, reads
 * directories): call it from an ordinary thread, never from inside a
 * signal handler.  The gmss command's handler only writes the signal's
 * number to a pipe that such a thread reads (blocking the signals and
 * sigwait() is not enough: OpenBLAS starts threads before main, and any
 * thread may take a process signal).  The library installs no signal
 * handler of its own.  GMSS_E_ARG for NULL.  (An addition to ABI 1,
 * issue #21; entry table member session_interrupt.)
 */
GMSS_API gmss_status gmss_session_interrupt(gmss_session *s);

/* ---- reading result files ---------------------------------------------- */

typedef struct gmss_file gmss_file;

/**
 * Read a NASTRAN result or matrix file: OP2 (either endianness, 32/64-bit
 * words, MSC/NX), punch (.pch), MSC-layout HDF5 (.h5), OP4 (text/binary),
 * or CSV tables.  The format is detected from the content, not the name.
 * What is loaded follows the session's GMSS_PARAM_READ_* settings.  Notices
 * (e.g. skipped element types) go to the log callback and are kept in the
 * file object (gmss_file_notice).  Result sets (static subcases: the bound
 * files gmss writes as OP2 / HDF5 / punch, SOL 101 output) are read too and
 * listed by gmss_resultset_count; a file holding only result sets reads
 * successfully with no mode subcases.  On success *out owns everything
 * read; free it with gmss_file_destroy.  On failure *out is set to NULL.
 */
GMSS_API gmss_status gmss_file_read(gmss_session *s, const char *path,
                                    gmss_file **out);

/** Destroy a file object (NULL is allowed). */
GMSS_API void gmss_file_destroy(gmss_file *f);

/**
 * What kind of file it was.  Any output pointer may be NULL.
 *   format      "op2", "punch", "hdf5", "op4" or "csv" (borrowed)
 *   variant     e.g. "MSC", "NX", "text", "binary" (borrowed, may be "")
 *   big_endian  1 big-endian, 0 little-endian, -1 not applicable
 *   word_bytes  4 or 8 for binary formats, 0 not applicable
 */
GMSS_API gmss_status gmss_file_format(const gmss_file *f, const char **format,
                                      const char **variant, int *big_endian,
                                      int *word_bytes);

/** Number of tables / datasets / blocks found in the file (inventory). */
GMSS_API gmss_status gmss_file_table_count(const gmss_file *f, size_t *n);

/**
 * Inventory entry idx (0-based): its name, byte offset in the file (-1 when
 * not meaningful), size in bytes (-1 unknown) and a short description.
 * Borrowed strings.  Any output pointer may be NULL.
 */
GMSS_API gmss_status gmss_file_table(const gmss_file *f, size_t idx,
                                     const char **name, int64_t *offset,
                                     int64_t *size, const char **what);

/** Number of notices the reader recorded (skipped types, defaults). */
GMSS_API gmss_status gmss_file_notice_count(const gmss_file *f, size_t *n);

/** Notice idx (borrowed string). */
GMSS_API gmss_status gmss_file_notice(const gmss_file *f, size_t idx,
                                      const char **text);

/* ---- modes ---------------------------------------------------------------
 * Modes are grouped by subcase.  Every function taking `subcase` accepts a
 * subcase id as the file numbers it, or 0 for the first subcase in the file.
 * GMSS_E_NOTFOUND when the subcase is absent.
 */

/** Number of subcases holding modes. */
GMSS_API gmss_status gmss_file_subcase_count(const gmss_file *f, size_t *n);

/** Subcase id of the idx-th subcase (file order). */
GMSS_API gmss_status gmss_file_subcase_id(const gmss_file *f, size_t idx,
                                          int32_t *subcase);

/** Title the file gives the subcase (borrowed, may be ""). */
GMSS_API gmss_status gmss_modes_title(const gmss_file *f, int32_t subcase,
                                      const char **title);

/** Number of modes in a subcase. */
GMSS_API gmss_status gmss_modes_count(const gmss_file *f, int32_t subcase,
                                      size_t *n);

/**
 * Mode table of a subcase, in file order: mode id, eigenvalue (rad/s)^2,
 * circular frequency (rad/s), frequency (Hz), generalized mass (NaN when the
 * file carries none).  Each array, when not NULL, must hold `cap` entries;
 * min(cap, count) entries are written.  Values are as the file gives them.
 */
GMSS_API gmss_status gmss_modes_get(const gmss_file *f, int32_t subcase,
                                    size_t cap, int32_t *id,
                                    double *eigenvalue, double *radians,
                                    double *cycles, double *genmass);

/** Number of points (grids, scalar points) carrying shapes in a subcase. */
GMSS_API gmss_status gmss_points_count(const gmss_file *f, int32_t subcase,
                                       size_t *n);

/**
 * Points of a subcase in ascending id order: id, kind (1 grid, 2 scalar,
 * 3 extra, 7 fluid) and output coordinate system id (-1 unknown).  Arrays
 * as in gmss_modes_get.
 */
GMSS_API gmss_status gmss_points_get(const gmss_file *f, int32_t subcase,
                                     size_t cap, int32_t *id, int32_t *kind,
                                     int32_t *cd);

/**
 * Shape of mode `mode_id` at point `point_id`: out[0..5] = T1 T2 T3 R1 R2 R3
 * in the point's output coordinate system, exactly as stored in the file
 * (no renormalisation; a single-precision file's floats widened to double,
 * which is exact).  Scalar points fill out[0], the rest 0.
 * GMSS_E_NOTFOUND when the mode or point is absent or the file has no shapes.
 */
GMSS_API gmss_status gmss_shape_get(const gmss_file *f, int32_t subcase,
                                    int32_t mode_id, int32_t point_id,
                                    double out[6]);

/* ---- per-mode element results ------------------------------------------- */

/** Result kinds. */
#define GMSS_RESULT_FORCE 1
#define GMSS_RESULT_STRESS 2
#define GMSS_RESULT_STRAIN 3

/** Number of element-result blocks (one per table and element type). */
GMSS_API gmss_status gmss_elemres_count(const gmss_file *f, int32_t subcase,
                                        size_t *n);

/**
 * Block idx: source table ("OEF1X", "ELEMENT_FORCE/BAR"...), element type
 * ("CBAR"), kind (GMSS_RESULT_*), number of components per row and number of
 * rows ("items": an element at one end/station/node/fibre).  Borrowed
 * strings; any output may be NULL.
 */
GMSS_API gmss_status gmss_elemres_info(const gmss_file *f, int32_t subcase,
                                       size_t idx, const char **table,
                                       const char **etype, int32_t *kind,
                                       int32_t *ncomp, int64_t *nitem);

/** Name of component `comp` of block idx, as the file names it. */
GMSS_API gmss_status gmss_elemres_component(const gmss_file *f,
                                            int32_t subcase, size_t idx,
                                            int32_t comp, const char **name);

/**
 * Values of block idx for the mode at position `mode_index` (0-based, the
 * order of gmss_modes_get).  Borrowed pointers: eid[nitem], sub[nitem]
 * (sub-location index, 0 when an element has one row), and
 * values[nitem * ncomp] row-major.  Any output may be NULL.
 */
GMSS_API gmss_status gmss_elemres_values(const gmss_file *f, int32_t subcase,
                                         size_t idx, size_t mode_index,
                                         const int32_t **eid,
                                         const int32_t **sub,
                                         const double **values);

/* ---- result sets ---------------------------------------------------------
 * One result set per static subcase: the bound files gmss writes hold one
 * per bound case (event x combination rule x tuning case).  Indexes are
 * 0-based in file order; strings and arrays are borrowed from the file. */

/** Grid quantities of a result set. */
#define GMSS_QUANTITY_DISPLACEMENT 1
#define GMSS_QUANTITY_VELOCITY 2
#define GMSS_QUANTITY_ACCELERATION 3
/** Single-point constraint force (OP2 OQG1, punch $SPCF): in the bound
 * files gmss writes, the interface force and moment bounds T1..R3 at the
 * interface grid (one point). */
#define GMSS_QUANTITY_SPCFORCE 4

/** Number of result sets (0 for a file of mode sets only). */
GMSS_API gmss_status gmss_resultset_count(const gmss_file *f, size_t *n);

/**
 * Result set idx: subcase, title, subtitle, label (borrowed), number of
 * grid quantities and of element-result blocks.  Any output may be NULL.
 */
GMSS_API gmss_status gmss_resultset_info(const gmss_file *f, size_t idx,
                                         int32_t *subcase, const char **title,
                                         const char **subtitle,
                                         const char **label, size_t *ngrid,
                                         size_t *nelem);

/**
 * Grid quantity g of result set idx: GMSS_QUANTITY_*, number of points and
 * the values (borrowed, [npoint * 6] row-major, T1 T2 T3 R1 R2 R3 in each
 * point's output system; scalar points use the first).  Any output may be
 * NULL.
 */
GMSS_API gmss_status gmss_resultset_grid(const gmss_file *f, size_t idx,
                                         size_t g, int32_t *quantity,
                                         size_t *npoint,
                                         const double **values);

/**
 * Points of grid quantity g of result set idx, ascending: id and kind (1
 * grid, 2 scalar, 3 extra) copied into arrays of cap entries (either may be
 * NULL); GMSS_E_ARG when cap is smaller than the number of points.
 */
GMSS_API gmss_status gmss_resultset_grid_points(const gmss_file *f,
                                                size_t idx, size_t g,
                                                size_t cap, int32_t *id,
                                                int32_t *kind);

/**
 * Element-result block b of result set idx: source table, element type,
 * kind (GMSS_RESULT_*), components per row, rows, and the borrowed arrays
 * eid[nitem], sub[nitem], values[nitem * ncomp] (one value per component:
 * a bound).  A component without a bound (not linear in the modal
 * coordinates: von Mises, principal stresses, margins) holds NaN.  Any
 * output may be NULL.
 */
GMSS_API gmss_status gmss_resultset_elem(const gmss_file *f, size_t idx,
                                         size_t b, const char **table,
                                         const char **etype, int32_t *kind,
                                         int32_t *ncomp, int64_t *nitem,
                                         const int32_t **eid,
                                         const int32_t **sub,
                                         const double **values);

/** Name of component comp of element block b of result set idx. */
GMSS_API gmss_status gmss_resultset_elem_component(const gmss_file *f,
                                                   size_t idx, size_t b,
                                                   int32_t comp,
                                                   const char **name);

/* ---- bulk getters (caller buffers) ----------------------------------------
 * One call copies a whole block into an array the caller owns, in place of
 * one gmss_shape_get / gmss_elemres_values call per (mode, point) or per
 * mode (issue 18: 50 000 grids x 300 modes by gmss_shape_get took ~75 s).
 * The conventions are LAPACK's: every array comes with its capacity in
 * elements (not bytes), stated explicitly; a capacity smaller than what the
 * block needs is GMSS_E_ARG with a message naming the needed and the given
 * size, and nothing is written.  An array argument may be NULL (that part
 * is not copied; its capacity is then ignored).  Values are the file's, as
 * gmss_shape_get / gmss_elemres_values / gmss_resultset_* return them (a
 * single-precision file's floats widened to double, which is exact).
 * Errors set gmss_last_error() as every other call does.
 */

/**
 * Shapes of modes mode_first .. mode_first + mode_count - 1 (positions, 0-
 * based, the order of gmss_modes_get) at every point of the subcase, into
 * out[mode_count][npoint][6]: the value of mode position mode_first + k,
 * point position p (the order of gmss_points_get), component c (T1 T2 T3 R1
 * R2 R3; scalar points fill c = 0, the rest 0) is
 * out[((k * npoint) + p) * 6 + c].  cap (doubles) must be at least
 * mode_count * npoint * 6.  mode_count 0 copies nothing and succeeds.
 * Errors: GMSS_E_ARG (NULL file or out with mode_count > 0, the mode range
 * beyond the subcase's modes, cap too small), GMSS_E_NOTFOUND (no such
 * subcase, no shapes in the file or not loaded).
 */
GMSS_API gmss_status gmss_shapes_copy(const gmss_file *f, int32_t subcase,
                                      size_t mode_first, size_t mode_count,
                                      size_t cap, double *out);

/**
 * Every mode's row at point `point_id` (e.g. an interface grid: the rows of
 * the interface partition), into out[nmode][6]: out[k * 6 + c] is mode
 * position k, component c.  cap (doubles) at least nmode * 6.
 * Errors: GMSS_E_ARG (NULL, cap too small), GMSS_E_NOTFOUND (no such
 * subcase or point, no shapes).
 */
GMSS_API gmss_status gmss_shape_point_copy(const gmss_file *f,
                                           int32_t subcase, int32_t point_id,
                                           size_t cap, double *out);

/**
 * Element-result block idx of a subcase for every mode: eid[nitem] and
 * sub[nitem] (as gmss_elemres_values; capacity item_cap each, at least
 * nitem), values[nmode][nitem][ncomp] (values[(k * nitem + i) * ncomp + c]
 * for mode position k, row i, component c; capacity value_cap, at least
 * nmode * nitem * ncomp).  Sizes from gmss_elemres_info and
 * gmss_modes_count.  Errors: GMSS_E_ARG (NULL file, idx out of range, a
 * capacity too small), GMSS_E_NOTFOUND (no such subcase).
 */
GMSS_API gmss_status gmss_elemres_copy(const gmss_file *f, int32_t subcase,
                                       size_t idx, size_t item_cap,
                                       int32_t *eid, int32_t *sub,
                                       size_t value_cap, double *values);

/**
 * Grid quantity g of result set idx: the point ids and kinds (capacity
 * point_cap each, at least npoint, ascending ids as
 * gmss_resultset_grid_points) and the values[npoint][6] (capacity
 * value_cap, at least npoint * 6).  Errors: GMSS_E_ARG (NULL file, idx or g
 * out of range, a capacity too small).
 */
GMSS_API gmss_status gmss_resultset_grid_copy(const gmss_file *f, size_t idx,
                                              size_t g, size_t point_cap,
                                              int32_t *id, int32_t *kind,
                                              size_t value_cap,
                                              double *values);

/**
 * Element block b of result set idx: eid[nitem], sub[nitem] (capacity
 * item_cap each) and values[nitem][ncomp] (capacity value_cap; NaN where a
 * component has no bound, as gmss_resultset_elem).  Errors: GMSS_E_ARG
 * (NULL file, idx or b out of range, a capacity too small).
 */
GMSS_API gmss_status gmss_resultset_elem_copy(const gmss_file *f, size_t idx,
                                              size_t b, size_t item_cap,
                                              int32_t *eid, int32_t *sub,
                                              size_t value_cap,
                                              double *values);

/* ---- geometry, mass properties, matrices, tables ------------------------ */

/** Number of grids with geometry (GEOM1/BGPDT, HDF5 INPUT/NODE/GRID). */
GMSS_API gmss_status gmss_grid_count(const gmss_file *f, size_t *n);

/** Grid idx: id, coordinate system of x (cp), output system (cd), x[3]. */
GMSS_API gmss_status gmss_grid_get(const gmss_file *f, size_t idx,
                                   int32_t *id, int32_t *cp, int32_t *cd,
                                   double x[3]);

/**
 * Grid point weight generator output (OGPWG): the 6x6 rigid-body mass
 * matrix about the reference point, row-major, and that point's id.
 * GMSS_E_NOTFOUND when the file has none.
 */
GMSS_API gmss_status gmss_gpwg_get(const gmss_file *f, double mo[36],
                                   int32_t *ref_point);

/** Number of matrices (OUTPUT2 DMAP, OP4, DMIG). */
GMSS_API gmss_status gmss_matrix_count(const gmss_file *f, size_t *n);

/** Matrix idx: name (borrowed), rows, columns, stored nonzeros, NASTRAN
    form (1 square, 2 rectangular, 6 symmetric, ...). */
GMSS_API gmss_status gmss_matrix_info(const gmss_file *f, size_t idx,
                                      const char **name, int32_t *nrow,
                                      int32_t *ncol, int64_t *nnz,
                                      int32_t *form);

/** Matrix idx in compressed sparse column form, borrowed: colptr[ncol+1],
    rowind[nnz] (0-based), val[nnz]. */
GMSS_API gmss_status gmss_matrix_csc(const gmss_file *f, size_t idx,
                                     const int64_t **colptr,
                                     const int32_t **rowind,
                                     const double **val);

/** Number of numeric tables (CSV time histories). */
GMSS_API gmss_status gmss_series_count(const gmss_file *f, size_t *n);

/** Table idx: name, rows, columns and its data row-major [nrow][ncol]
    (borrowed). */
GMSS_API gmss_status gmss_series_get(const gmss_file *f, size_t idx,
                                     const char **name, int32_t *nrow,
                                     int32_t *ncol, const double **data);

/** Name of column `col` of table idx (borrowed). */
GMSS_API gmss_status gmss_series_column(const gmss_file *f, size_t idx,
                                        int32_t col, const char **name);

/* ---- the analysis chain --------------------------------------------------- */

/**
 * Write the built-in sample problem (a launch vehicle stick model with a
 * dummy and a new spacecraft, generated from physics; samples/README.md)
 * into the existing directory `dir`: composite modes, dummy tables, event
 * histories, the new spacecraft's modes and member forces, and reference
 * results.  Each file is written under a temporary name and renamed when
 * complete; files of the same names are replaced.  Progress goes to the
 * session's callback.
 */
GMSS_API gmss_status gmss_sample_write(gmss_session *s, const char *dir);

/**
 * Run the analysis described by the INI job file at `job_path`
 * (doc/job-file.md): read the deliveries, recover the LV modes loaded by
 * the retained mass (Appendix C) and their modal accelerations, bound the
 * new spacecraft's modal responses, member loads, displacements and
 * accelerations, and write the result sets (OP2, MSC-layout HDF5 with the
 * /GMSS group) and the HTML report the job asks for.  The effective job
 * (every default marked) goes to the log at GMSS_LOG_INFO.  On return
 * *summary_json (when not NULL) points to a JSON summary borrowed from the
 * session (valid until the session is destroyed or runs again); it is
 * also set when the run fails part way.  Its "warning_list" holds every
 * warning of the run in order ("warnings" is their count) and, when the
 * run succeeded, "written" the final name of every output it put in
 * place (CSV side outputs included).  Errors name the job file and line
 * for job errors, the input file and record for input errors, the stage
 * for numerical failures; outputs are written under temporary names and
 * renamed only when complete.
 */
GMSS_API gmss_status gmss_run_job(gmss_session *s, const char *job_path,
                                  const char **summary_json);

/**
 * The demo: write the sample problem and its job file (sample.ini) into
 * `dir` (which must exist), then run that job as gmss_run_job does, also
 * comparing the recovered frequencies with the sample's direct
 * eigen-solution and the bounds with its exact coupled transient (the
 * summary's "reference" and "ratio_to_transient" entries).  Outputs go
 * into `dir`.
 * On return *summary_json (when summary_json is not NULL) points to a JSON
 * object describing what was done and found; it is borrowed from the
 * session and valid until the session is destroyed or runs again.  The
 * summary is also set when the chain fails part way.
 */
GMSS_API gmss_status gmss_demo(gmss_session *s, const char *dir,
                               const char **summary_json);

/**
 * Convert the mode sets of result file `in` (any format gmss reads; what
 * is read follows the session's GMSS_PARAM_READ_* settings) into `out`,
 * whose extension names the format: .op2 (MSC OP2, little-endian 32-bit:
 * LAMA, OUGV1 eigenvectors, element tables per mode), .h5 / .hdf5 (MSC
 * layout) or .pch / .punch (one subcase).  Element results a format cannot
 * hold are left out with a notice to the log.  A file holding result sets
 * and no modes (the bounds gmss_run_job writes) converts its result sets
 * instead, one subcase per set with its titles, in any of the three
 * formats (doc/formats-writers.md, "Result-set conversion").  An existing
 * `out` is replaced only when force is nonzero; the file is written under
 * a temporary name and renamed when complete; `in` is never modified.
 */
GMSS_API gmss_status gmss_convert(gmss_session *s, const char *in,
                                  const char *out, int force);

/* ---- shock response spectra of time histories ----------------------------
 * The SRS of every column of a time-history CSV (doc/formats-text.md:
 * first column `time`, uniform step; one signal per further column), with
 * the library's exact ramp-invariant recursion (method §3, doc/srs.md):
 * the oscillator z'' + 2 xi w z' + w^2 z = -u''(t) starts at rest at the
 * first sample, u'' is the piecewise-linear interpolant of the samples,
 * and a spectrum value is the peak of |response| over the sample instants
 * (and the padded ones).
 */

/** Spectrum kinds (gmss_srs_spec.type). */
typedef enum gmss_srs_type {
    GMSS_SRS_PSEUDO = 0,   /**< pseudo-acceleration w^2 max|z| (input units) */
    GMSS_SRS_ABSACC = 1,   /**< absolute acceleration max|z'' + u''| */
    GMSS_SRS_RELDISP = 2   /**< relative displacement max|z| (input x s^2) */
} gmss_srs_type;

/** Most frequencies gmss_srs_csv computes. */
#define GMSS_SRS_MAX_FREQ 100000
/** Finest octave spacing accepted (1/96 octave). */
#define GMSS_SRS_MAX_OCTAVE 96

/**
 * What gmss_srs_csv computes.  Set struct_size = sizeof(gmss_srs_spec)
 * (members may be appended in later versions; the library checks it).
 *   type      a gmss_srs_type
 *   damping   critical damping ratio xi in [0, 1) (Q = 1 / (2 xi))
 *   fmin_hz, fmax_hz
 *             0 < fmin <= fmax, finite
 *   npoints   > 0: npoints log-spaced frequencies from fmin to fmax, both
 *             included (1 needs fmin == fmax);
 *             0: the octave grid fmin 2^(k/octave), k = 0, 1, ... up to
 *             fmax (fmax included when it falls on the grid)
 *   octave    1 .. GMSS_SRS_MAX_OCTAVE points per octave (npoints = 0)
 *   pad       nonzero: append zeros for one period of fmin after the record
 *             (the residual, free-decay peak is caught); 0: none
 *   force     nonzero: replace an existing output file
 */
typedef struct gmss_srs_spec {
    size_t struct_size;
    int32_t type;
    double damping;
    double fmin_hz, fmax_hz;
    int32_t npoints;
    int32_t octave;
    int32_t pad;
    int32_t force;
} gmss_srs_spec;

/**
 * Shock response spectra of every column of the time-history CSV `in`,
 * written to the CSV `out`: comment lines stating the kind, damping, step,
 * padding and grid, a header `freq_hz,NAME2,NAME3,...` (the input's column
 * names), and one row per frequency, ascending, values in full precision
 * (%.17g).  `out` is written under a temporary name and renamed when
 * complete; an existing `out` is replaced only with spec->force; `in` is
 * never modified.  Frequencies with fewer than 10 samples per cycle are
 * computed and reported with a warning to the log.  Threads follow
 * GMSS_PARAM_THREADS.
 * Errors: GMSS_E_ARG (NULL, a bad spec member, named, in == out),
 * GMSS_E_IO (missing or unreadable input, output exists or cannot be
 * written), GMSS_E_FORMAT (the CSV reader's errors with file, line and
 * column: NaN / Inf / garbage cells, ragged rows, a non-uniform or
 * non-increasing time step naming the row; a first column that is not
 * `time`, no signal column, fewer than 2 samples), GMSS_E_LIMIT (more
 * than GMSS_SRS_MAX_FREQ frequencies), GMSS_E_NOMEM.
 */
GMSS_API gmss_status gmss_srs_csv(gmss_session *s, const char *in,
                                  const char *out,
                                  const gmss_srs_spec *spec);

/* ---- overrides of a job's [outputs] --------------------------------------- */

/**
 * Overrides of the [outputs] section of the jobs this session runs
 * (gmss_run_job; gmss_demo writes into its own directory and ignores
 * them): the `gmss run` options --outdir, --basename and --force.  They
 * replace the job file's dir, basename and force before the job is
 * checked, so the checks of the output directory and of existing outputs
 * apply to the overridden values, and they show in the effective job.
 *   dir       the output directory, NULL for the job's [outputs] dir.  A
 *             relative dir is relative to the current working directory
 *             (the job's own dir is relative to the job file's directory).
 *             It must exist and be writable when the job runs
 *             (GMSS_E_IO from gmss_run_job, naming it).
 *   basename  a plain file name (no '/'), NULL for the job's basename.
 *   force     -1 the job's [outputs] force, 0 no, 1 yes (replace
 *             existing outputs).
 * A call replaces every override (NULL, NULL, -1 removes them).  Strings
 * are copied.  Errors: GMSS_E_ARG (NULL session, an empty dir or basename,
 * a basename with '/', force outside -1..1; nothing is changed),
 * GMSS_E_NOMEM.
 */
GMSS_API gmss_status gmss_session_set_outputs(gmss_session *s,
                                              const char *dir,
                                              const char *basename,
                                              int force);

/* ---- the analysis as stages (issue 18) -----------------------------------
 * The chain gmss_run_job runs, one stage at a time, on objects a host
 * builds from its own arrays or from a job file's deliveries:
 *
 *   gmss_lvmodes    the LV side: composite (LV + dummy) modes omega_c, xi_c
 *                   and interface rows phi_ic, the dummy's modes omega_d,
 *                   xi_d, m_di and rigid mass M_iid, the retained mass M0
 *   gmss_history    one event: composite modal accelerations qdd_c(t)
 *                   (optionally q_c, qd_c) at a uniform step dt
 *   gmss_spacecraft the new spacecraft: omega_s, xi_s, m_si, M_ii (from a
 *                   job also its shapes, element results and LTM, for the
 *                   member and grid bounds the job would write)
 *   gmss_options    the job file's [recovery], [srs] and [bounds] keys,
 *                   same names, values, defaults and checks
 *
 *   gmss_recover        lvmodes            -> gmss_recovery (Appendix C)
 *   gmss_accelerations  recovery + history -> gmss_accels (Qdd_l(t))
 *   gmss_srs            accels + spacecraft -> gmss_spectra (v0, method §3-4)
 *   gmss_bound          accels + spacecraft -> gmss_bounds (Q_s per case)
 *
 * These stages ARE the runner's: gmss_run_job calls the same internal
 * functions (plugin/run_*.c) on the same numbers, so a host calling the
 * stages on the arrays of a job's deliveries gets the job's numbers bit
 * for bit (tests/test_stages.c; doc/stages.md).
 *
 * Arrays are C row-major and COPIED at creation (the caller's buffers are
 * never kept).  Frequencies are circular, rad/s (omega), as the method
 * writes them; 6 x 6 matrices are row-major [6][6]; interface rows have the
 * six components T1 T2 T3 R1 R2 R3 of the interface grid.  A result object
 * keeps a reference to the objects it was computed from: any object may be
 * destroyed in any order (destroy = release, the counts are atomic).
 * Every destroy accepts NULL.  Objects do not change after creation and a
 * stage only reads its inputs (it works on its own copies of what the
 * runner's functions modify); concurrent stages on shared inputs are not
 * yet covered by a test.  Log lines go to the session's log callback (the
 * stages report no progress); a NULL session is allowed (no log; threads
 * from the options' [bounds] threads).
 */

typedef struct gmss_lvmodes gmss_lvmodes;
typedef struct gmss_history gmss_history;
typedef struct gmss_spacecraft gmss_spacecraft;
typedef struct gmss_options gmss_options;
typedef struct gmss_recovery gmss_recovery;
typedef struct gmss_accels gmss_accels;
typedef struct gmss_spectra gmss_spectra;
typedef struct gmss_bounds gmss_bounds;
typedef struct gmss_verification gmss_verification;

/**
 * Stage options, defaults those of a job file (doc/job-file.md).  Note the
 * job file's rule that recovered_damping = table (the default) needs
 * [recovery] lv_damping: set it (e.g. "0.01") before gmss_recover.
 */
GMSS_API gmss_status gmss_options_create(gmss_options **out);
GMSS_API void gmss_options_destroy(gmss_options *o);
/**
 * Set one key of [section] ("recovery", "srs" or "bounds") to the text
 * value, exactly as in a job file ("form", "paper,srs-coupled").  The key
 * and its value are checked here as the job parser checks them (names,
 * ranges, tables that must exist); on an error nothing changes and the
 * message names the key.  The rules between keys (alpha_min only with
 * tuning = global, lv_damping with recovered_damping = table, ...) are
 * checked when a stage runs, since keys are set one at a time.  A key set
 * again takes its new value.  A table value (lv_damping, weights) is a
 * path, relative to the working directory.
 * Errors: GMSS_E_ARG (NULL, unknown section), GMSS_E_FORMAT / GMSS_E_ARG
 * (the job parser's: unknown key, bad value), GMSS_E_IO (a table missing).
 */
GMSS_API gmss_status gmss_options_set(gmss_options *o, const char *section,
                                      const char *key, const char *value);

/**
 * An LV mode set from arrays (copied):
 *   C composite modes: omega_c[C] (rad/s, >= 0), xi_c[C] in [0, 1),
 *     phi_ic[C][6] the interface rows of the mass-normalised shapes;
 *   Sd dummy modes: omega_d[Sd] (rad/s, > 0), xi_d[Sd], m_di[Sd][6] the
 *     modal participation phi_d^T M phi_R; M_iid[6][6] its rigid mass;
 *   M0[6][6] the retained mass, or NULL: the [recovery] m0 option decides
 *     (dummy, the default: M0 = M_iid; zero); an explicit M0 and an
 *     explicit m0 option together are GMSS_E_ARG at gmss_recover;
 *   components: the interface components used, as the job's
 *     interface_components ("123456", "3"); NULL = all six.
 * Errors: GMSS_E_ARG (NULL array, C or Sd 0, a NaN / Inf / negative
 * frequency, damping outside [0, 1), a bad component string), NOMEM.
 */
GMSS_API gmss_status gmss_lvmodes_create(
    size_t C, const double *omega_c, const double *xi_c,
    const double *phi_ic, size_t Sd, const double *omega_d,
    const double *xi_d, const double *m_di, const double *M_iid,
    const double *M0, const char *components, gmss_lvmodes **out);
/** The LV mode set a job file's [inputs] and [recovery] m0 deliver, read
    by the runner's own readers (composite modes and table, dummy tables,
    M0). */
GMSS_API gmss_status gmss_lvmodes_from_job(gmss_session *s,
                                           const char *job_path,
                                           gmss_lvmodes **out);
GMSS_API void gmss_lvmodes_destroy(gmss_lvmodes *lv);
/** Sizes: composite modes C, dummy modes Sd, has_m0 1 when an explicit
    M0 is held; components the bit set (bit c-1 for component c). */
GMSS_API gmss_status gmss_lvmodes_info(const gmss_lvmodes *lv, size_t *C,
                                       size_t *Sd, int *has_m0,
                                       unsigned *components);
/** Bulk copy in the layout of gmss_lvmodes_create; any array may be NULL;
    cap_c >= C (omega_c, xi_c) and 6 C (phi_ic), cap_d likewise for Sd;
    M_iid, M0 take 36 (M0 zero when none is held). */
GMSS_API gmss_status gmss_lvmodes_copy(const gmss_lvmodes *lv, size_t cap_c,
                                       double *omega_c, double *xi_c,
                                       double *phi_ic, size_t cap_d,
                                       double *omega_d, double *xi_d,
                                       double *m_di, double *M_iid,
                                       double *M0);

/**
 * An event history from arrays (copied): nt >= 2 samples at step dt > 0 of
 * nmode composite modal accelerations qdd[nt][nmode] (row k = time k dt);
 * qd, q the same shape or both NULL (then the initial state is decided
 * from qdd alone, as in a job file; gmss_history_set_initial_state).
 * name labels messages (NULL: "event").  Errors: GMSS_E_ARG (NULL, sizes,
 * a NaN / Inf sample, only one of q and qd).
 */
GMSS_API gmss_status gmss_history_create(const char *name, size_t nt,
                                         size_t nmode, double dt,
                                         const double *qdd, const double *qd,
                                         const double *q,
                                         gmss_history **out);
/** Event `event` (0-based, the job's order) of a job file: its histories
    read by the runner's readers (OP4, .mat, CSV; composite_keep_* as the
    job says), its initial_state setting kept. */
GMSS_API gmss_status gmss_history_from_job(gmss_session *s,
                                           const char *job_path,
                                           size_t event, gmss_history **out);
GMSS_API void gmss_history_destroy(gmss_history *h);
/** [event] initial_state: "auto" (default), "rest" or "first-sample". */
GMSS_API gmss_status gmss_history_set_initial_state(gmss_history *h,
                                                    const char *value);
/** nt, nmode, dt and the name (borrowed). */
GMSS_API gmss_status gmss_history_info(const gmss_history *h, size_t *nt,
                                       size_t *nmode, double *dt,
                                       const char **name);
/** qdd, qd, q into [nt][nmode] buffers of cap doubles each (NULL: not
    copied); GMSS_E_NOTFOUND when qd or q is asked for and not held. */
GMSS_API gmss_status gmss_history_copy(const gmss_history *h, size_t cap,
                                       double *qdd, double *qd, double *q);

/**
 * A modal spacecraft from arrays (copied): S modes omega_s[S] (rad/s, > 0),
 * xi_s[S] in [0, 1), m_si[S][6] = phi_s^T M phi_R (unit modal masses) and
 * M_ii[6][6] its rigid mass about the interface.  Without shapes: gmss_bound
 * gives the modal bounds Q_s and the interface force, no member or grid
 * bounds.  Errors: GMSS_E_ARG (NULL, S 0, NaN, range), NOMEM.
 */
GMSS_API gmss_status gmss_spacecraft_create(size_t S, const double *omega_s,
                                            const double *xi_s,
                                            const double *m_si,
                                            const double *M_ii,
                                            gmss_spacecraft **out);
/** The new spacecraft a job file delivers (modes or Craig-Bampton, its
    tables, LTM), read by the runner's readers. */
/**
 * Recovery rows of a spacecraft from arrays (gmss_spacecraft_create), so
 * that gmss_bound gives member-load and grid bounds and gmss_verify their
 * exact peaks: per mode, at unit modal mass (the normalisation of m_si),
 * the shapes at grids and the modal element forces.  Copied.  Only before
 * a stage has used the spacecraft (a result holding it: GMSS_E_ARG) and
 * not on one read from a job or a Craig-Bampton one (they have their
 * own).  With truncation on (the default) the bounds of a spacecraft from
 * arrays carry no truncation terms unless it is given LTM_static /
 * DTM_static and its rigid-body geometry phi_R
 * (gmss_spacecraft_set_truncation, gmss_spacecraft_set_ltm_static;
 * doc/stages.md).
 *
 * set_shapes: npoint grid ids (> 0, strictly ascending) and
 * shapes[S][npoint][6] T1..R3, once.  add_elements: one block of element
 * type etype ("CBAR"), ncomp component names comp[] ("BM1A", ...; a
 * component that is not linear in the modal coordinates, e.g. von Mises,
 * gets no bound, NaN), nitem rows eid[] / sub[] (sub NULL: all 0) and the
 * modal forces values[S][nitem][ncomp]; blocks in the order added.
 */
GMSS_API gmss_status gmss_spacecraft_set_shapes(gmss_spacecraft *sc,
                                                size_t npoint,
                                                const int32_t *grid,
                                                const double *shapes);
GMSS_API gmss_status gmss_spacecraft_add_elements(
    gmss_spacecraft *sc, const char *etype, size_t ncomp,
    const char *const *comp, size_t nitem, const int32_t *eid,
    const int32_t *sub, const double *values);
/** Points with shapes (0: none) and element blocks of a spacecraft (from
    arrays or from a job: its modes file's, at unit modal mass). */
GMSS_API gmss_status gmss_spacecraft_rows_info(const gmss_spacecraft *sc,
                                               size_t *npoint, size_t *nelem);
/** grid[npoint] (capacity point_cap) and shapes[S][npoint][6] (capacity
    value_cap); GMSS_E_NOTFOUND without shapes. */
GMSS_API gmss_status gmss_spacecraft_shapes_copy(const gmss_spacecraft *sc,
                                                 size_t point_cap,
                                                 int32_t *grid,
                                                 size_t value_cap,
                                                 double *shapes);
/** Element block blk: type, components per row, rows. */
GMSS_API gmss_status gmss_spacecraft_elem_info(const gmss_spacecraft *sc,
                                               size_t blk, const char **etype,
                                               int32_t *ncomp,
                                               int64_t *nitem);
/** Name of component comp of element block blk (borrowed). */
GMSS_API gmss_status gmss_spacecraft_elem_component(
    const gmss_spacecraft *sc, size_t blk, int32_t comp, const char **name);
/** Element block blk: eid[nitem], sub[nitem] (capacity item_cap) and the
    modal forces values[S][nitem][ncomp] (capacity value_cap). */
GMSS_API gmss_status gmss_spacecraft_elem_copy(const gmss_spacecraft *sc,
                                               size_t blk, size_t item_cap,
                                               int32_t *eid, int32_t *sub,
                                               size_t value_cap,
                                               double *values);

GMSS_API gmss_status gmss_spacecraft_from_job(gmss_session *s,
                                              const char *job_path,
                                              gmss_spacecraft **out);
/* ---- session 12 (stages3): a Craig-Bampton spacecraft and truncation
 * data from arrays (issue 18; doc/stages.md) ---- */

/**
 * A Craig-Bampton spacecraft from arrays: what a job's
 * spacecraft_cb_k / _m / _bset / spacecraft_otm_disp / _force / _accel
 * (and their row labels) give it, as the caller's arrays (copied).  Set
 * struct_size = sizeof(gmss_cb_spec); members a host does not know are
 * zero.  All arrays row-major (C order):
 *
 *   n            a-set rows of K and M (b-set + q-set)
 *   K, M         [n][n] the CB stiffness and mass (KAA / MAA), symmetric
 *   nb, bset     the b-set: nb = 6 rows (0-based) of K and M, the
 *                interface grid's T1..R3 in that order; every other row
 *                is q-set
 *   components   the interface components the truncation data are kept
 *                in ("123456"; NULL: all six): the LV mode set must have
 *                the same (as a job's spacecraft has its job's)
 *   keep_modes   keep the N lowest CB modes as modes (0: all); every
 *                q-set mode is in LTM_static / DTM_static
 *                (spacecraft_cb_keep_modes)
 *   xi_s, zeta   damping of the kept modes: xi_s[S] (S = keep_modes or
 *                n - nb), or NULL: zeta for every mode
 *   ndisp, disp_otm[ndisp][n], disp_grid[ndisp], disp_comp[ndisp]
 *                the displacement OTM (MUG1, required), per row a grid id
 *                and component 1..6 (0: a scalar point)
 *   naccel, accel_otm[naccel][n], accel_grid, accel_comp
 *                an acceleration OTM (pyYeti ATM; naccel 0: none)
 *   nforce, force_otm[nforce][n], force_eid[nforce], force_type[nforce],
 *   force_comp[nforce]
 *                the element force OTM (MEF1; nforce 0: none), per row an
 *                element id, its type ("CBAR") and component ("BM1A")
 */
typedef struct gmss_cb_spec {
    size_t struct_size;
    size_t n;
    const double *K, *M;
    size_t nb;
    const int32_t *bset;
    const char *components;
    size_t keep_modes;
    const double *xi_s;
    double zeta;
    size_t ndisp;
    const double *disp_otm;
    const int32_t *disp_grid, *disp_comp;
    size_t naccel;
    const double *accel_otm;
    const int32_t *accel_grid, *accel_comp;
    size_t nforce;
    const double *force_otm;
    const int32_t *force_eid;
    const char *const *force_type, *const *force_comp;
} gmss_cb_spec;

/**
 * The spacecraft of a gmss_cb_spec, computed by the job's Craig-Bampton
 * route (io/cbread gm_cb_assemble, core/cb; doc/craig-bampton.md): the
 * q-set eigen-solution, omega_s, m_si = X^T M_qb, M_ii = M_bb, shapes and
 * modal element forces from the OTMs, phi_R from the displacement OTM's
 * b-set columns, LTM_static / DTM_static from the matrices, with the
 * job's checks (CB form, symmetry, a statically determinate b-set, ...).
 * Equal arrays give the job's numbers bitwise.  Errors: GMSS_E_ARG (NULL,
 * struct_size, sizes, nb not 6, a label out of range), GMSS_E_FORMAT (the
 * model: naming the matrix, row and column), GMSS_E_NOMEM.
 */
GMSS_API gmss_status gmss_spacecraft_create_cb(const gmss_cb_spec *spec,
                                               gmss_spacecraft **out);

/**
 * Truncation data of a spacecraft from arrays (method §1.4, §8): with
 * them and [bounds] truncation = on (the default) its member-load and
 * grid bounds carry the truncation corrections a job's spacecraft with
 * an LTM run and geometry gets.  After gmss_spacecraft_set_shapes (the
 * points) and before a stage uses the spacecraft; once; not on a
 * spacecraft from a job or a Craig-Bampton one (they have their own).
 * components: the interface components of the arrays ("123456"; NULL:
 * all); ni = their number.
 *   phi_R[npoint][6][6]      rigid-body motion of each point (T1..R3) for
 *                            unit motions of the six interface components
 *                            (NULL: none)
 *   dtm_static[npoint][6][ni] static displacements of each point under
 *                            the inertial loads of unit interface
 *                            accelerations (NULL: none)
 */
GMSS_API gmss_status gmss_spacecraft_set_truncation(gmss_spacecraft *sc,
                                                    const char *components,
                                                    const double *phi_R,
                                                    const double *dtm_static);
/** LTM_static of element block blk (in the order added):
    ltm_static[ni][nitem][ncomp], the element forces of the same static
    responses.  After gmss_spacecraft_set_truncation (its components) and
    gmss_spacecraft_add_elements; a block without it gets no member-load
    correction (as a job's block its LTM run lacks). */
GMSS_API gmss_status gmss_spacecraft_set_ltm_static(gmss_spacecraft *sc,
                                                    size_t blk,
                                                    const double *ltm_static);
/** What truncation data a spacecraft holds (from arrays, a job or a CB
    model): phi_R (1/0), DTM_static (1/0), element blocks with
    LTM_static, and ni, the interface components they are in (0: none
    set). */
GMSS_API gmss_status gmss_spacecraft_truncation_info(
    const gmss_spacecraft *sc, int *has_phi_R, int *has_dtm, size_t *nltm,
    size_t *ni);
/** phi_R[npoint][6][6] (capacity phi_cap) and dtm_static[npoint][6][ni]
    (capacity dtm_cap), layouts of gmss_spacecraft_set_truncation; NULL:
    not copied; GMSS_E_NOTFOUND when one asked for is not held. */
GMSS_API gmss_status gmss_spacecraft_truncation_copy(
    const gmss_spacecraft *sc, size_t phi_cap, double *phi_R, size_t dtm_cap,
    double *dtm_static);
/** LTM_static of element block blk into ltm_static[ni][nitem][ncomp]
    (capacity cap); GMSS_E_NOTFOUND when the block has none. */
GMSS_API gmss_status gmss_spacecraft_ltm_static_copy(
    const gmss_spacecraft *sc, size_t blk, size_t cap, double *ltm_static);

GMSS_API void gmss_spacecraft_destroy(gmss_spacecraft *sc);
/** S; has_shapes 1 when shapes / element results are held (from a job). */
GMSS_API gmss_status gmss_spacecraft_info(const gmss_spacecraft *sc,
                                          size_t *S, int *has_shapes);
/** Bulk copy in the layout of gmss_spacecraft_create (cap >= S, 6 S). */
GMSS_API gmss_status gmss_spacecraft_copy(const gmss_spacecraft *sc,
                                          size_t cap, double *omega_s,
                                          double *xi_s, double *m_si,
                                          double *M_ii);

/**
 * Appendix C: the LV modes loaded by M0 recovered from the composite and
 * dummy modes (core/recover.c through the runner's stage), their damping
 * by [recovery] recovered_damping / lv_damping.  opts NULL: defaults
 * (which need lv_damping: GMSS_E_FORMAT naming it).
 * Errors: GMSS_E_ARG (NULL, M0 given twice), the recovery's
 * (GMSS_E_NUMERIC with the root table's reason).
 */
GMSS_API gmss_status gmss_recover(gmss_session *s, const gmss_lvmodes *lv,
                                  const gmss_options *opts,
                                  gmss_recovery **out);
GMSS_API void gmss_recovery_destroy(gmss_recovery *r);
/** L recovered modes, the Appendix C root count and the orthogonality
    residuals max|V'M~V - I|, max off-diagonal |V'K~V| (method §10). */
GMSS_API gmss_status gmss_recovery_info(const gmss_recovery *r, size_t *L,
                                        size_t *nroot, double *ortho_mass,
                                        double *ortho_stiff);
/** Omega[L] (rad/s), xi[L], Psi[L][6] the interface shapes [C-11] (zero
    in components outside the interface); cap >= L (6 L for Psi). */
GMSS_API gmss_status gmss_recovery_copy(const gmss_recovery *r, size_t cap,
                                        double *Omega, double *xi,
                                        double *Psi);

/**
 * The modal accelerations Qdd_l(t) of the recovered modes for one event
 * ([recovery] route; the initial state as the history says, issue 15).
 * The history's nmode must be the LV mode set's C.
 */
GMSS_API gmss_status gmss_accelerations(gmss_session *s,
                                        const gmss_recovery *r,
                                        const gmss_history *h,
                                        const gmss_options *opts,
                                        gmss_accels **out);
GMSS_API void gmss_accels_destroy(gmss_accels *a);
/** nt, L, dt; start 0 = from rest, 1 = a quasi-static initial state. */
GMSS_API gmss_status gmss_accels_info(const gmss_accels *a, size_t *nt,
                                      size_t *L, double *dt, int *start);
/** Qdd[nt][L] (cap >= nt L). */
GMSS_API gmss_status gmss_accels_copy(const gmss_accels *a, size_t cap,
                                      double *Qdd);

/**
 * The v0 of every LV mode from the shock spectra of its Qdd_l (method §3,
 * §4; [srs] damping, points, pad_periods): the table gmss srs writes as
 * BASENAME_EVENT_v0.csv, one row per LV mode, columns named by
 * gmss_spectra_column.
 */
GMSS_API gmss_status gmss_srs(gmss_session *s, const gmss_accels *a,
                              const gmss_spacecraft *sc,
                              const gmss_options *opts, gmss_spectra **out);
GMSS_API void gmss_spectra_destroy(gmss_spectra *sp);
/** Rows (L) and columns of the v0 table. */
GMSS_API gmss_status gmss_spectra_info(const gmss_spectra *sp, size_t *nrow,
                                       size_t *ncol);
/** Name of column j (borrowed): mode, freq_hz, rigid, one_plus_M_l,
    omega1_hz, xi1, srs_damping, A_peak, f_peak_hz, omega1_v0, v0. */
GMSS_API gmss_status gmss_spectra_column(const gmss_spectra *sp, size_t j,
                                         const char **name);
/** The table [nrow][ncol] row-major (cap >= nrow ncol). */
GMSS_API gmss_status gmss_spectra_copy(const gmss_spectra *sp, size_t cap,
                                       double *table);

/**
 * The bounds of the new spacecraft on the recovered LV for one event: one
 * case per form x combination rule of [bounds] (the job's cases, in the
 * job's order), the default analysis when opts is NULL.  The LV mode set
 * of the recovery and the spacecraft must use the same interface
 * components.
 */
GMSS_API gmss_status gmss_bound(gmss_session *s, const gmss_accels *a,
                                const gmss_spacecraft *sc,
                                const gmss_options *opts, gmss_bounds **out);
GMSS_API void gmss_bounds_destroy(gmss_bounds *b);
/** Cases, spacecraft modes S, LV modes L. */
GMSS_API gmss_status gmss_bounds_info(const gmss_bounds *b, size_t *ncase,
                                      size_t *S, size_t *L);
/** Case k: its form, LV and spacecraft combination rules and tuning as the
    job file names them (borrowed, static) and the tuning factor alpha. */
GMSS_API gmss_status gmss_bounds_case(const gmss_bounds *b, size_t k,
                                      const char **form, const char **lv,
                                      const char **sc, const char **tuning,
                                      double *alpha);
/** Q_s[S], the bound on every spacecraft modal coordinate of case k
    (cap >= S). */
GMSS_API gmss_status gmss_bounds_qs_copy(const gmss_bounds *b, size_t k,
                                         size_t cap, double *Q_s);
/** The interface force and moment bound of case k, T1..R3 (NaN outside
    the interface): total, modal part, residual-mass part (each 6). */
GMSS_API gmss_status gmss_bounds_iface_copy(const gmss_bounds *b, size_t k,
                                            double F[6], double F_modal[6],
                                            double F_res[6]);

/* The member-load and grid bounds of case k: the result set the job writes
 * for the case (OP2 / punch / HDF5 subcase), present when the spacecraft
 * has shapes or element results (one read from a job); a spacecraft from
 * arrays has none (ngrid = nelem = 0).  Strings are borrowed from b. */

/** Case k's result set: its subcase, grid quantities and element blocks. */
GMSS_API gmss_status gmss_bounds_resultset(const gmss_bounds *b, size_t k,
                                           int32_t *subcase, size_t *ngrid,
                                           size_t *nelem);
/** Grid quantity g of case k: GMSS_QUANTITY_* and its number of points. */
GMSS_API gmss_status gmss_bounds_grid_info(const gmss_bounds *b, size_t k,
                                           size_t g, int32_t *quantity,
                                           size_t *npoint);
/** Grid quantity g of case k: the grid ids id[npoint] (ascending; capacity
    point_cap) and the bounds values[npoint][6] T1..R3 (capacity value_cap,
    at least 6 npoint).  Either array may be NULL. */
GMSS_API gmss_status gmss_bounds_grid_copy(const gmss_bounds *b, size_t k,
                                           size_t g, size_t point_cap,
                                           int32_t *id, size_t value_cap,
                                           double *values);
/** Element block blk of case k: element type ("CBAR"), components per row,
    rows. */
GMSS_API gmss_status gmss_bounds_elem_info(const gmss_bounds *b, size_t k,
                                           size_t blk, const char **etype,
                                           int32_t *ncomp, int64_t *nitem);
/** Name of component comp of element block blk of case k ("BM1A"). */
GMSS_API gmss_status gmss_bounds_elem_component(const gmss_bounds *b,
                                                size_t k, size_t blk,
                                                int32_t comp,
                                                const char **name);
/** Element block blk of case k: eid[nitem], sub[nitem] (capacity item_cap
    each; sub 0 when an element has one row) and the member-load bounds
    values[nitem][ncomp] (capacity value_cap; NaN where a component has no
    bound: not linear in the modal coordinates).  Any array may be NULL. */
GMSS_API gmss_status gmss_bounds_elem_copy(const gmss_bounds *b, size_t k,
                                           size_t blk, size_t item_cap,
                                           int32_t *eid, int32_t *sub,
                                           size_t value_cap, double *values);

/**
 * The exact coupled transient of a bound's own inputs (method §9, `gmss
 * verify`): the spacecraft's modes coupled to the recovered LV modes,
 * driven by the event's LV forcing, integrated exactly (core/transient);
 * its peaks against the bounds of every case.  The accelerations, the
 * spacecraft and the options are those gmss_bound ran with (b holds
 * them).  The peaks are those `gmss verify` compares on the same job, bit
 * for bit (the same runner function, run_verify_transient).  Output rows:
 * the linear member-load components of every element block, then the
 * displacement and the acceleration of every grid of the spacecraft's
 * shapes (x 6 components), then the interface force components (every
 * spacecraft; the first two only for a spacecraft with element results /
 * shapes, one read from a job).
 */
GMSS_API gmss_status gmss_verify(gmss_session *s, const gmss_bounds *b,
                                 gmss_verification **out);
GMSS_API void gmss_verification_destroy(gmss_verification *v);

/** Kinds of the output rows of a verification. */
#define GMSS_ITEM_MEMBER 1
#define GMSS_ITEM_DISPLACEMENT 2
#define GMSS_ITEM_ACCELERATION 3
#define GMSS_ITEM_INTERFACE_FORCE 4

/** Spacecraft modes S, output rows, cases (those of the bound). */
GMSS_API gmss_status gmss_verification_info(const gmss_verification *v,
                                            size_t *S, size_t *nrow,
                                            size_t *ncase);
/** The exact peaks max_t |q_s(t)| of every spacecraft modal coordinate
    (peak_q[S], cap >= S) and of the interface accelerations T1..R3 (0
    outside the interface components).  Either may be NULL. */
GMSS_API gmss_status gmss_verification_peaks_copy(const gmss_verification *v,
                                                  size_t cap, double *peak_q,
                                                  double iface_accel[6]);
/** Q_s / exact peak of every mode for case k (cap >= S); NaN for a mode
    the transient leaves at rest (peak 0: `gmss verify` does not compare
    it). */
GMSS_API gmss_status gmss_verification_qs_ratio_copy(
    const gmss_verification *v, size_t k, size_t cap, double *ratio);
/** The output rows (cap >= nrow each, any array NULL): kind
    (GMSS_ITEM_*), id (element id / grid id / 0 for the interface), sub
    (an element's sub-location, else 0) and the exact peak. */
GMSS_API gmss_status gmss_verification_rows_copy(const gmss_verification *v,
                                                 size_t cap, int32_t *kind,
                                                 int32_t *id, int32_t *sub,
                                                 double *peak);
/** Row j's element type ("" for a grid / interface row) and component
    name ("BM1A", "T1" .. "R3"), borrowed from v. */
GMSS_API gmss_status gmss_verification_row_label(const gmss_verification *v,
                                                 size_t j, const char **etype,
                                                 const char **component);
/** Case k: the bound of every row (NaN where the case has none) and bound /
    exact peak (NaN where the bound is not finite or the peak is 0); cap >=
    nrow each, either NULL.  `gmss verify` counts a row whose peak is below
    1e-9 of the largest of its kind and component as negligible, not as a
    ratio: its ratio here is the plain quotient. */
GMSS_API gmss_status gmss_verification_rows_case_copy(
    const gmss_verification *v, size_t k, size_t cap, double *bound,
    double *ratio);
/** Case k: which bounds are a floor made of this same coupled transient,
    so that their ratio is >= 1 by construction and no independent check
    (session 12).  by_response_floor[j] (row_cap >= nrow) is 1 when row j's
    bound is the response floor (`response_floor = on`: the member load,
    displacement, acceleration or interface force bound is at or below the
    envelope of the massive-mode floor's coupled transients, doc/bounds.md
    "Response floor"), else 0 (always 0 without a response floor);
    by_massive_floor[s] (mode_cap >= S) is 1 when Q_s of mode s is the
    massive-mode floor (doc/bounds.md "Massive-mode floor").  Either array
    may be NULL.  Summed over the rows and modes `gmss verify` compares
    (not negligible; modes of at least 0.5 % mass share), these are the
    run summary's "set_by_response_floor" and "set_by_massive_floor". */
GMSS_API gmss_status gmss_verification_floors_copy(
    const gmss_verification *v, size_t k, size_t row_cap,
    int32_t *by_response_floor, size_t mode_cap, int32_t *by_massive_floor);

/* ---- plugin entry table ------------------------------------------------- */

/**
 * Table of every public function, for hosts that dlopen() the plugin.
 * `struct_size` is sizeof the table the library was built with: members are
 * only ever appended, so a host compiled against an older header reads the
 * members it knows and checks `struct_size` before touching newer ones.
 * `abi_version` is GMSS_ABI_VERSION of the library.
 */
typedef struct gmss_api {
    size_t struct_size;
    unsigned abi_version;
    unsigned (*version)(void);
    const char *(*version_string)(void);
    const char *(*status_name)(gmss_status);
    const char *(*last_error)(void);
    gmss_status (*session_create)(gmss_session **);
    void (*session_destroy)(gmss_session *);
    gmss_status (*session_set_param)(gmss_session *, gmss_param, int64_t);
    gmss_status (*session_get_param)(const gmss_session *, gmss_param,
                                     int64_t *);
    gmss_status (*session_set_log)(gmss_session *, gmss_log_fn, void *);
    gmss_status (*session_set_progress)(gmss_session *, gmss_progress_fn,
                                        void *);
    gmss_status (*file_read)(gmss_session *, const char *, gmss_file **);
    void (*file_destroy)(gmss_file *);
    gmss_status (*file_format)(const gmss_file *, const char **,
                               const char **, int *, int *);
    gmss_status (*file_table_count)(const gmss_file *, size_t *);
    gmss_status (*file_table)(const gmss_file *, size_t, const char **,
                              int64_t *, int64_t *, const char **);
    gmss_status (*file_notice_count)(const gmss_file *, size_t *);
    gmss_status (*file_notice)(const gmss_file *, size_t, const char **);
    gmss_status (*file_subcase_count)(const gmss_file *, size_t *);
    gmss_status (*file_subcase_id)(const gmss_file *, size_t, int32_t *);
    gmss_status (*modes_title)(const gmss_file *, int32_t, const char **);
    gmss_status (*modes_count)(const gmss_file *, int32_t, size_t *);
    gmss_status (*modes_get)(const gmss_file *, int32_t, size_t, int32_t *,
                             double *, double *, double *, double *);
    gmss_status (*points_count)(const gmss_file *, int32_t, size_t *);
    gmss_status (*points_get)(const gmss_file *, int32_t, size_t, int32_t *,
                              int32_t *, int32_t *);
    gmss_status (*shape_get)(const gmss_file *, int32_t, int32_t, int32_t,
                             double[6]);
    gmss_status (*elemres_count)(const gmss_file *, int32_t, size_t *);
    gmss_status (*elemres_info)(const gmss_file *, int32_t, size_t,
                                const char **, const char **, int32_t *,
                                int32_t *, int64_t *);
    gmss_status (*elemres_component)(const gmss_file *, int32_t, size_t,
                                     int32_t, const char **);
    gmss_status (*elemres_values)(const gmss_file *, int32_t, size_t, size_t,
                                  const int32_t **, const int32_t **,
                                  const double **);
    gmss_status (*grid_count)(const gmss_file *, size_t *);
    gmss_status (*grid_get)(const gmss_file *, size_t, int32_t *, int32_t *,
                            int32_t *, double[3]);
    gmss_status (*gpwg_get)(const gmss_file *, double[36], int32_t *);
    gmss_status (*matrix_count)(const gmss_file *, size_t *);
    gmss_status (*matrix_info)(const gmss_file *, size_t, const char **,
                               int32_t *, int32_t *, int64_t *, int32_t *);
    gmss_status (*matrix_csc)(const gmss_file *, size_t, const int64_t **,
                              const int32_t **, const double **);
    gmss_status (*series_count)(const gmss_file *, size_t *);
    gmss_status (*series_get)(const gmss_file *, size_t, const char **,
                              int32_t *, int32_t *, const double **);
    gmss_status (*series_column)(const gmss_file *, size_t, int32_t,
                                 const char **);
    gmss_status (*sample_write)(gmss_session *, const char *);
    gmss_status (*demo)(gmss_session *, const char *, const char **);
    gmss_status (*run_job)(gmss_session *, const char *, const char **);
    gmss_status (*convert)(gmss_session *, const char *, const char *, int);
    gmss_status (*srs_csv)(gmss_session *, const char *, const char *,
                           const gmss_srs_spec *);
    gmss_status (*resultset_count)(const gmss_file *, size_t *);
    gmss_status (*resultset_info)(const gmss_file *, size_t, int32_t *,
                                  const char **, const char **, const char **,
                                  size_t *, size_t *);
    gmss_status (*resultset_grid)(const gmss_file *, size_t, size_t,
                                  int32_t *, size_t *, const double **);
    gmss_status (*resultset_grid_points)(const gmss_file *, size_t, size_t,
                                         size_t, int32_t *, int32_t *);
    gmss_status (*resultset_elem)(const gmss_file *, size_t, size_t,
                                  const char **, const char **, int32_t *,
                                  int32_t *, int64_t *, const int32_t **,
                                  const int32_t **, const double **);
    gmss_status (*resultset_elem_component)(const gmss_file *, size_t, size_t,
                                            int32_t, const char **);
    /* appended after the first release (check struct_size first) */
    gmss_status (*session_interrupt)(gmss_session *);
    gmss_status (*session_set_outputs)(gmss_session *, const char *,
                                       const char *, int);
    /* bulk getters (issue 18) */
    gmss_status (*shapes_copy)(const gmss_file *, int32_t, size_t, size_t,
                               size_t, double *);
    gmss_status (*shape_point_copy)(const gmss_file *, int32_t, int32_t,
                                    size_t, double *);
    gmss_status (*elemres_copy)(const gmss_file *, int32_t, size_t, size_t,
                                int32_t *, int32_t *, size_t, double *);
    gmss_status (*resultset_grid_copy)(const gmss_file *, size_t, size_t,
                                       size_t, int32_t *, int32_t *, size_t,
                                       double *);
    gmss_status (*resultset_elem_copy)(const gmss_file *, size_t, size_t,
                                       size_t, int32_t *, int32_t *, size_t,
                                       double *);
    /* the analysis as stages (issue 18) */
    gmss_status (*options_create)(gmss_options **);
    void (*options_destroy)(gmss_options *);
    gmss_status (*options_set)(gmss_options *, const char *, const char *,
                               const char *);
    gmss_status (*lvmodes_create)(size_t, const double *, const double *,
                                  const double *, size_t, const double *,
                                  const double *, const double *,
                                  const double *, const double *,
                                  const char *, gmss_lvmodes **);
    gmss_status (*lvmodes_from_job)(gmss_session *, const char *,
                                    gmss_lvmodes **);
    void (*lvmodes_destroy)(gmss_lvmodes *);
    gmss_status (*lvmodes_info)(const gmss_lvmodes *, size_t *, size_t *,
                                int *, unsigned *);
    gmss_status (*lvmodes_copy)(const gmss_lvmodes *, size_t, double *,
                                double *, double *, size_t, double *,
                                double *, double *, double *, double *);
    gmss_status (*history_create)(const char *, size_t, size_t, double,
                                  const double *, const double *,
                                  const double *, gmss_history **);
    gmss_status (*history_from_job)(gmss_session *, const char *, size_t,
                                    gmss_history **);
    void (*history_destroy)(gmss_history *);
    gmss_status (*history_set_initial_state)(gmss_history *, const char *);
    gmss_status (*history_info)(const gmss_history *, size_t *, size_t *,
                                double *, const char **);
    gmss_status (*history_copy)(const gmss_history *, size_t, double *,
                                double *, double *);
    gmss_status (*spacecraft_create)(size_t, const double *, const double *,
                                     const double *, const double *,
                                     gmss_spacecraft **);
    gmss_status (*spacecraft_from_job)(gmss_session *, const char *,
                                       gmss_spacecraft **);
    void (*spacecraft_destroy)(gmss_spacecraft *);
    gmss_status (*spacecraft_info)(const gmss_spacecraft *, size_t *, int *);
    gmss_status (*spacecraft_copy)(const gmss_spacecraft *, size_t, double *,
                                   double *, double *, double *);
    gmss_status (*recover)(gmss_session *, const gmss_lvmodes *,
                           const gmss_options *, gmss_recovery **);
    void (*recovery_destroy)(gmss_recovery *);
    gmss_status (*recovery_info)(const gmss_recovery *, size_t *, size_t *,
                                 double *, double *);
    gmss_status (*recovery_copy)(const gmss_recovery *, size_t, double *,
                                 double *, double *);
    gmss_status (*accelerations)(gmss_session *, const gmss_recovery *,
                                 const gmss_history *, const gmss_options *,
                                 gmss_accels **);
    void (*accels_destroy)(gmss_accels *);
    gmss_status (*accels_info)(const gmss_accels *, size_t *, size_t *,
                               double *, int *);
    gmss_status (*accels_copy)(const gmss_accels *, size_t, double *);
    gmss_status (*srs)(gmss_session *, const gmss_accels *,
                       const gmss_spacecraft *, const gmss_options *,
                       gmss_spectra **);
    void (*spectra_destroy)(gmss_spectra *);
    gmss_status (*spectra_info)(const gmss_spectra *, size_t *, size_t *);
    gmss_status (*spectra_column)(const gmss_spectra *, size_t,
                                  const char **);
    gmss_status (*spectra_copy)(const gmss_spectra *, size_t, double *);
    gmss_status (*bound)(gmss_session *, const gmss_accels *,
                         const gmss_spacecraft *, const gmss_options *,
                         gmss_bounds **);
    void (*bounds_destroy)(gmss_bounds *);
    gmss_status (*bounds_info)(const gmss_bounds *, size_t *, size_t *,
                               size_t *);
    gmss_status (*bounds_case)(const gmss_bounds *, size_t, const char **,
                               const char **, const char **, const char **,
                               double *);
    gmss_status (*bounds_qs_copy)(const gmss_bounds *, size_t, size_t,
                                  double *);
    gmss_status (*bounds_iface_copy)(const gmss_bounds *, size_t, double[6],
                                     double[6], double[6]);
    /* session 11: member / grid bounds, the verify stage */
    gmss_status (*bounds_resultset)(const gmss_bounds *, size_t, int32_t *,
                                    size_t *, size_t *);
    gmss_status (*bounds_grid_info)(const gmss_bounds *, size_t, size_t,
                                    int32_t *, size_t *);
    gmss_status (*bounds_grid_copy)(const gmss_bounds *, size_t, size_t,
                                    size_t, int32_t *, size_t, double *);
    gmss_status (*bounds_elem_info)(const gmss_bounds *, size_t, size_t,
                                    const char **, int32_t *, int64_t *);
    gmss_status (*bounds_elem_component)(const gmss_bounds *, size_t, size_t,
                                         int32_t, const char **);
    gmss_status (*bounds_elem_copy)(const gmss_bounds *, size_t, size_t,
                                    size_t, int32_t *, int32_t *, size_t,
                                    double *);
    gmss_status (*verify)(gmss_session *, const gmss_bounds *,
                          gmss_verification **);
    void (*verification_destroy)(gmss_verification *);
    gmss_status (*verification_info)(const gmss_verification *, size_t *,
                                     size_t *, size_t *);
    gmss_status (*verification_peaks_copy)(const gmss_verification *, size_t,
                                           double *, double[6]);
    gmss_status (*verification_qs_ratio_copy)(const gmss_verification *,
                                              size_t, size_t, double *);
    gmss_status (*verification_rows_copy)(const gmss_verification *, size_t,
                                          int32_t *, int32_t *, int32_t *,
                                          double *);
    gmss_status (*verification_row_label)(const gmss_verification *, size_t,
                                          const char **, const char **);
    gmss_status (*verification_rows_case_copy)(const gmss_verification *,
                                               size_t, size_t, double *,
                                               double *);
    gmss_status (*spacecraft_set_shapes)(gmss_spacecraft *, size_t,
                                         const int32_t *, const double *);
    gmss_status (*spacecraft_add_elements)(gmss_spacecraft *, const char *,
                                           size_t, const char *const *,
                                           size_t, const int32_t *,
                                           const int32_t *, const double *);
    gmss_status (*spacecraft_rows_info)(const gmss_spacecraft *, size_t *,
                                        size_t *);
    gmss_status (*spacecraft_shapes_copy)(const gmss_spacecraft *, size_t,
                                          int32_t *, size_t, double *);
    gmss_status (*spacecraft_elem_info)(const gmss_spacecraft *, size_t,
                                        const char **, int32_t *, int64_t *);
    gmss_status (*spacecraft_elem_component)(const gmss_spacecraft *, size_t,
                                             int32_t, const char **);
    gmss_status (*spacecraft_elem_copy)(const gmss_spacecraft *, size_t,
                                        size_t, int32_t *, int32_t *, size_t,
                                        double *);
    /* session 12 (stages3): a Craig-Bampton spacecraft and truncation
       data from arrays (a separate block: check struct_size first) */
    gmss_status (*spacecraft_create_cb)(const gmss_cb_spec *,
                                        gmss_spacecraft **);
    gmss_status (*spacecraft_set_truncation)(gmss_spacecraft *, const char *,
                                             const double *, const double *);
    gmss_status (*spacecraft_set_ltm_static)(gmss_spacecraft *, size_t,
                                             const double *);
    gmss_status (*spacecraft_truncation_info)(const gmss_spacecraft *, int *,
                                              int *, size_t *, size_t *);
    gmss_status (*spacecraft_truncation_copy)(const gmss_spacecraft *,
                                              size_t, double *, size_t,
                                              double *);
    gmss_status (*spacecraft_ltm_static_copy)(const gmss_spacecraft *,
                                              size_t, size_t, double *);
    /* session 12 */
    gmss_status (*verification_floors_copy)(const gmss_verification *,
                                            size_t, size_t, int32_t *,
                                            size_t, int32_t *);
} gmss_api;

/** The entry table (static storage, never NULL). */
GMSS_API const gmss_api *gmss_plugin_entry(void);

/** Signature of gmss_plugin_entry, for dlsym(). */
typedef const gmss_api *(*gmss_plugin_entry_fn)(void);

#ifdef __cplusplus
}
#endif
#endif /* GMSS_H */
