/* h5run_write.h — the HDF5 result file of a run: the bound result sets in
 * MSC's layout (io/h5msc_write.h) plus the /GMSS group a gmss run adds:
 *
 *   /GMSS/RECOVERY/FREQUENCY, DAMPING, PSI   the recovered LV + M0 modes
 *   /GMSS/V0/A_PEAK, F_PEAK, V0              the v0 of each LV mode
 *   /GMSS/BOUND/ONE_PLUS_ML                  1 + M_l per LV mode
 *   /GMSS/BOUND/CASEk/Q_SL, Q_S              each bound case's pair bounds
 *   /GMSS/BOUND/INTERFACE_FORCE              interface force bounds (issue 16)
 *   /GMSS/VERIFY/SUMMARY, WORST              conservatism (gmss verify)
 *   /GMSS/JOB, /GMSS/VERSION                 the effective job, the writer
 *
 * Plain arguments (gm_h5run): the run (plugin/run_outputs.c) fills them
 * from its state; this module knows HDF5 and the layout, nothing of jobs. */
#ifndef GM_H5RUN_WRITE_H
#define GM_H5RUN_WRITE_H

#include "bound.h"
#include "error.h"
#include "modeset.h"
#include "recover.h"

/* Columns of one /GMSS/VERIFY/SUMMARY row: event (1-based), subcase, kind,
 * items compared, items below 1, negligible items, min, median, max, design
 * alpha. */
#define GM_H5RUN_VS_COLS 10
/* Columns of one /GMSS/VERIFY/WORST entry: id, sub-location, component,
 * bound, exact peak, ratio. */
#define GM_H5RUN_VW_COLS 6

typedef struct gm_h5run {
    const gm_recovery *rec;    /* L, Omega, xi, Psi (npsi x L) */
    const gm_bound_diag *diag; /* A_peak, f_peak_hz, v0, one_plus_Ml, the
                                  cases' Q_sl (S x L) and Q_s (S) */
    int S;                     /* spacecraft modes */
    const char *unit_acc;      /* label of the modal accelerations */
    const char *unit_vel;      /* label of the modal velocities */
    /* verification: nvs rows of GM_H5RUN_VS_COLS (vsum) and nvs x nworst
       x GM_H5RUN_VW_COLS (vworst, NaN padded); nvs 0: none written */
    int nvs, nworst;
    const double *vsum, *vworst;
    const char *job_text;      /* /GMSS/JOB */
    const char *version;       /* /GMSS/VERSION */
    const gm_results *res;     /* the bound result sets (MSC layout) */
    /* issue 16: /GMSS/BOUND/INTERFACE_FORCE, niface rows of ncol_iface
       (subcase, event, bound T1..R3, modal part, residual part); 0: none */
    int niface, ncol_iface;
    const double *iface;
    /* issue 17: rows of rec->Psi (0 = 6, T1..R3); multipoint nonzero: the
       rows are the n_i DOFs of interface_grids, grid by grid */
    int npsi, multipoint;
    gm_log log;
} gm_h5run;

/* Write in to path, replacing it (path is the run's reserved temporary).
 * Errors: GMSS_E_NOMEM, and those of h5msc_write_results. */
int h5run_write(const char *path, const gm_h5run *in, gm_err *e);

#endif
