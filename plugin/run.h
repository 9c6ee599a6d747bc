/* run.h — the whole analysis chain behind `gmss run` and `gmss demo`:
 * read the deliveries named by a job file, recover the rigid-mass-loaded
 * LV modes and their modal accelerations (method §2), bound the new
 * spacecraft's responses (§4-8), and write the result sets (OP2, HDF5)
 * and the HTML report.  Glue only: the numerics are core/, the formats
 * io/. */
#ifndef GM_RUN_H
#define GM_RUN_H

#include "error.h"
#include "job.h"

/* Optional reference results a run compares itself with (the sample's
 * direct solutions; a test's independent references).  NULL fields: none. */
typedef struct gm_run_refs {
    const char *lv_modes;  /* CSV with freq_hz: direct eigen-solution of
                              LV + M0 (recovered frequencies compared) */
    const char *qs_peaks;  /* CSV mode, ..., peak_abs_q: exact coupled
                              transient peaks of q_s (bound / peak ratios) */
} gm_run_refs;

/* Progress: stage name and fraction; nonzero return cancels. */
typedef int (*gm_run_progress_fn)(void *user, const char *stage, double f);

/* Run the job.  Log lines go to log; *summary_json (malloc'd, caller
 * frees) receives a JSON object describing what was done and found, also
 * when the run fails part way.  Outputs are written under temporary names
 * and renamed when complete.  threads caps the numerics' threads (0 =
 * the job's setting).  verify nonzero: after the bounds of each event,
 * integrate the exact coupled transient of the new spacecraft on the
 * recovered LV (method §9, core/transient) under the same LV modal forcing
 * and report bound / transient peak of every spacecraft modal coordinate
 * per bound case (min, median, max, the 20 worst).  stop: GM_RUN_ALL, or
 * GM_RUN_TO_RECOVERY (recovered modes and modal accelerations only, as
 * CSV), or GM_RUN_TO_BOUNDS (also the bounds, in the summary; no result
 * files or report), or GM_RUN_TO_SRS (the recovery and the v0 spectra, as
 * CSV).  Errors: those of the readers, the recovery and the
 * bounds, with the stage named; GMSS_E_UNSUPPORTED for job options this
 * version does not implement (named). */
/* How far a run goes (gmss recover / gmss bound run a prefix). */
enum {
    GM_RUN_ALL = 0,
    GM_RUN_TO_RECOVERY = 1,
    GM_RUN_TO_BOUNDS = 2,
    /* the recovery, then the v0 spectra of the recovered Qdd_l (method
       §3, §4) written as BASENAME_EVENT_srs.csv and BASENAME_EVENT_v0.csv
       (gmss srs JOB.ini); no bounds, result files or report */
    GM_RUN_TO_SRS = 3
};

int run_execute(const gm_job *job, const gm_run_refs *refs, int threads,
                int verify, int stop, const gm_log *log,
                gm_run_progress_fn progress,
                void *progress_user, char **summary_json, gm_err *e);

#endif
