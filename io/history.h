/* history.h — the composite modal histories of an event (q̈_c(t), and the
 * optional q_c(t), q̇_c(t)) from CSV, NASTRAN OUTPUT4 or a MATLAB .mat file
 * (v5 and v7.3, through Debian's libmatio); issue 17, doc/histories.md.
 *
 * Layouts:
 *   CSV   first column `time`, then one column per composite mode (rows =
 *         samples; doc/formats-text.md), as before;
 *   OP4   pyYeti's layout (pyyeti.ode: "ndof x time"): one real matrix of
 *         C rows (composite modes, in the order of the composite modes
 *         file) by nt columns (time steps), plus optionally a time vector
 *         1 x nt or nt x 1 (pyYeti's op4.write of a 1-d array writes 1 x nt);
 *   .mat  the same shapes as MATLAB variables (double or single, real,
 *         full), v5 (compressed or not) or v7.3 (HDF5).
 * The data matrix is the variable `var` (any case), or when var is NULL the
 * file's only matrix other than the time vector.  The time vector is the
 * variable `time_var`, or when time_var is NULL a variable named `time` or
 * `t` (any case) if there is one.  Without a time vector the sample rate
 * must be given (t_k = k / sample_rate); with both they must agree.
 * Every time vector must be finite, strictly increasing and uniform within
 * GM_CSV_DT_RTOL of its median step (as CSV histories); every value finite.
 * MSC HDF5 (.h5) modal transient output is not read (no sample of it to
 * test against): an HDF5 file that is not a .mat v7.3 is refused so.
 *
 * A .mat file is read by a third-party library: as HDF5 in io/h5msc, the
 * read runs first in a checking child process (io/isolate.h), so a damaged
 * file that crashes libmatio does not take the host down, and under
 * gm_h5_lock (matio's v7.3 files are HDF5).
 */
#ifndef GM_HISTORY_H
#define GM_HISTORY_H

#include <stdint.h>

#include "modeset.h"

/* What to read (borrowed strings). */
typedef struct gm_history_spec {
    const char *path;
    const char *what;       /* "event liftoff: accelerations": messages */
    const char *var;        /* matrix / variable name; NULL: the only one */
    const char *time_var;   /* NULL: a variable `time` or `t` if present */
    double sample_rate;     /* Hz, > 0; 0: from the file's time */
    int32_t nmode;          /* composite modes the file must hold, >= 1 */
} gm_history_spec;

typedef struct gm_history {
    int32_t nmode, nt;
    double t0, dt;          /* first time and uniform step */
    double *x;              /* nmode x nt, x[c + nmode * k]; owned */
    char format[16];        /* "csv", "op4", "mat5", "mat73" */
    char var[64];           /* the data variable used ("" for CSV) */
    char time_src[96];      /* "column time", "matrix TIME", "sample_rate
                               1000 Hz", ... */
} gm_history;

/* Read one history (h initialised here; on failure left freed and zero).
 * o may be NULL (defaults; o->log gets notices).  Errors name the file,
 * the matrix / variable and the offending value or sample:
 * GMSS_E_IO (missing, unreadable), GMSS_E_FORMAT (not CSV / OP4 / .mat, no
 * such variable, more than one candidate, wrong shape, complex or sparse
 * or integer data, NaN / Inf, time not increasing or not uniform, a
 * truncated or damaged file), GMSS_E_ARG (bad spec, sample_rate and time
 * disagree), GMSS_E_LIMIT, GMSS_E_NOMEM. */
int gm_history_read(const gm_history_spec *spec, const gm_read_opts *o,
                    gm_history *h, gm_err *e);

/* Keep the rows keep[0..nkeep) (ascending, distinct, < h->nmode) of h, in
 * that order, in place: the composite modes a job keeps
 * ([inputs] composite_keep_modes / composite_keep_below_hz). */
int gm_history_keep(gm_history *h, const int32_t *keep, int32_t nkeep,
                    gm_err *e);

void gm_history_free(gm_history *h);

#endif
