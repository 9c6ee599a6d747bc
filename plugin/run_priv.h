/* run_priv.h — private to the job runner plugin/run*.c (see run.h): the
 * run's state, shared by the stage files, and their shared functions.
 * run.c drives the stages in order; each plugin/run_STAGE.c holds one
 * stage (or the inputs, the outputs, the report, the summary).  Nothing
 * here is exported: the library is built with hidden visibility and
 * gmss.map exports gmss_* only. */
#ifndef GMSS_RUN_PRIV_H
#define GMSS_RUN_PRIV_H

#include "run.h"

#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <strings.h>
#include <errno.h>
#include <dirent.h>
#include <fcntl.h>
#include <signal.h>
#include <sys/stat.h>
#include <time.h>
#include <unistd.h>

#include <jansson.h>

#include "bound.h"
#include "cgw.h"
#include "csv.h"
#include "elemsrc.h"
#include "csv_write.h"
#include "detect.h"
#include "h5run_write.h"
#include "iface.h"
#include "modeset.h"
#include "op2_write.h"
#include "outfile.h"
#include "punch_write.h"
#include "recover.h"
#include "report.h"
#include "scmodal.h"
#include "srs.h"
#include "transient.h"
#include "v0fit.h"

#define TWO_PI 6.283185307179586476925
#define RUN_STR_(x) #x
#define RUN_STR(x) RUN_STR_(x)
#define GMSS_VERSION_STRING_RUN                                               \
    "gmss " RUN_STR(GMSS_VERSION_MAJOR) "." RUN_STR(GMSS_VERSION_MINOR) "."   \
        RUN_STR(GMSS_VERSION_PATCH)
/* Modes below this frequency are rigid-body modes (method §4: an absolute
 * threshold, never one relative to the largest eigenvalue). */
#define RUN_RIGID_HZ 0.01

/* Largest interface the runner takes (issue 17: any grids, any
 * components, n_i <= the core's limit) and its square. */
#define RUN_MAX_NI GM_PAIR_MAX_NI
#define RUN_MAX_NI2 (RUN_MAX_NI * RUN_MAX_NI)

/* ---- the run's state, shared by every stage ------------------------------ */

typedef struct run_state {
    const gm_job *c;
    const gm_run_refs *refs;
    int threads;
    int verify;
    const gm_job_event *ev;
    const gm_log *log;
    gm_run_progress_fn progress;
    void *progress_user;
    /* the run summary (run_summary.c): the root object, the current
       event's object in "events", and whether building it failed */
    json_t *js, *jev;
    int js_fail;

    /* interface: ni components (interface_components), icomp[a] = 0-based
       component (T1..R3) of interface DOF a.  Everything read is kept in
       6-component storage; the *_i copies hold the chosen components only
       (ni rows / columns) for the core calls (pack_interface) */
    int ni;
    int icomp[RUN_MAX_NI];
    double *phi_ic_i, *m_di_i, *m_si_i, *Psi_i, *phi_R_i;
    double M_iid_i[RUN_MAX_NI2], M0_i[RUN_MAX_NI2], M_ii_i[RUN_MAX_NI2];
    /* issue 17, a multi-point interface (ngrid > 1): the storage width n6
       is n_i (only the chosen components are read, icomp[a] = a); with
       one grid n6 = 6.  dof_grid[a], dof_comp[a] (0..5): the grid and
       component of interface DOF a, either case.  K_bbd, K_bbs (n_i x
       n_i, NULL with one grid): the boundary stiffnesses K_ii + K_io
       phi_R of the dummy and of the new spacecraft; K0 = the one the
       recovered LV modes carry (NULL = 0) */
    int ngrid, n6;
    int dof_grid[RUN_MAX_NI], dof_comp[RUN_MAX_NI];
    int dof_cd[RUN_MAX_NI]; /* output system of the DOF's grid in the
                               composite modes file (ngrid > 1) */
    double *K_bbd, *K_bbs;
    const double *K0;
    /* issue 17: the interface force of several grids is bounded as its
       resultant about the first interface grid if_ref_grid (core/iface.h):
       T_if (n_i x 6) the interface DOFs' rigid-body motions about it, from
       the spacecraft file's geometry; have_T_if 0 = none (no interface
       force bounds) */
    double T_if[RUN_MAX_NI * 6];
    int have_T_if, if_ref_grid;
    /* composite */
    int C;
    /* issue 17: C_file modes in the composite file, keep_c[k] the file
       index of kept mode k (composite_keep_*; NULL: all kept) */
    int C_file;
    int32_t *keep_c;
    double *phi_ic; /* n6 x C */
    double *omega_c, *xi_c;
    /* dummy */
    int Sd;
    double *omega_d, *xi_d, *m_di; /* m_di Sd x n6 */
    double M_iid[RUN_MAX_NI2];  /* n6 x n6 */
    double M0[RUN_MAX_NI2];
    /* event */
    int nt;
    double dt;
    double *qdd_c, *qd_c, *q_c; /* C x nt */
    /* initial state of the event (issue 15): GM_START_REST or
       GM_START_STATIC, the check behind it, and a line per event for the
       report */
    int start;
    gm_start_check start_chk;
    char start_text[2048];
    size_t start_len;
    /* products */
    gm_recovery rec;
    double *F_c, *Qdd; /* C x nt, L x nt */
    /* new spacecraft */
    gm_file scf;
    gm_modeset *scm;   /* into scf */
    /* issue 20: [outputs] element_forces = stream: scm's element forces
       left in the OP2, read through elem_src (elem_streamed 1; closed by
       run_elem_close) */
    int elem_streamed;
    int elem_hold; /* set: never stream (the stage ABI's getters) */
    gm_elemsrc_op2 elem_op2;
    gm_elem_source elem_src;     /* elem_op2_src behind a check that the
                                    file did not change since it was read */
    gm_elem_source elem_op2_src; /* io/elemsrc's own */
    int64_t elem_size, elem_mtime_s, elem_mtime_ns;
    int S;
    double *omega_s, *xi_s, *m_si; /* m_si S x n6 */
    double M_ii[RUN_MAX_NI2];
    int have_tab_mpf, have_tab_mass; /* the tables' m_si / M_ii were read */
    const char *M_ii_src, *m_si_src; /* issue 17: where M_ii and m_si came
                                        from (a path / "MEFFMASS RBMASSS"
                                        ...), for the log and the summary */
    int iface_cd_comp;     /* output system of the interface grid in the
                              composite modes file (-1 unknown) */
    /* truncation data (method §8): the rigid-body motion of every point of
       scm for unit motions of the six interface components,
       [point][k = T1..R3][i = T1..R3] row-major; NULL = none */
    double *phi_R_pt;
    const char *phi_R_src;  /* "K/M", "geometry" or NULL */
    /* LTM_static per element-result block of scm ([inputs] spacecraft_ltm,
       method §1.4): (nitem*ncomp) x ni column-major, NULL = none */
    double **ltm_i;
    int ltm_nalloc, ltm_nblk, ltm_nmiss;
    /* issue 16: DTM_static, the displacements of the same static run at
       every point of scm, [point][k = T1..R3][a < ni] (gm_bound_sc
       dtm_static); NULL = none */
    double *dtm_i;
    /* issue 16: interface force bounds per result set of res (all events):
       RUN_IFACE_COLS doubles a row (run_iface_bounds in run_bound.c) */
    double *iface;
    int niface;
    /* bounds over all events */
    gm_results res;
    gm_bound_diag diag;   /* of the last event */
    int ndiag_cases;
    gm_bound_case cases[GM_BOUND_MAX_CASES];
    int ncase;
    double *ref_qs;        /* [S] reference peaks, NULL none */
    /* issue 16, [bounds] response_floor (run_bound.c): the envelope RF-2
       of the last event, rows as run_verify_maps; NULL without it */
    double *resp_Y;
    size_t resp_p;
    /* verification: conservatism summaries (event x case x kind) */
    struct vsum *vs;
    int nvs;
    /* [bounds] weights = FILE: W(f_l / f_s) over LV modes */
    int nwr;
    double *wr_ratio, *wr_W;
    /* [bounds] weights_sc = FILE: W_s(f_s) over spacecraft modes */
    int nws;
    double *ws_f, *ws_W;
    /* warnings for the report */
    char **warn;
    int nwarn;
    const gm_log *host_log;
    /* outputs written so far, in the set's private directory */
    gm_outset outs;
    int have_outs;
    /* progress within the current stage: its name and the range of the
       whole run's fraction it spans (stage_span) */
    const char *span_name;
    double span_lo, span_hi;
    char span_text[64];
} run_state;

/* ---- conservatism per bounded quantity (issue 6) --------------------------
 * Every bounded item of a case (spacecraft modal coordinate, member-load
 * component, grid displacement and acceleration component) against the
 * peak of the same quantity in the exact coupled transient:
 *   q_s                      max_t |q_s(t)|
 *   member load (C_ab phi_bs) sum_s (C_ab phi_bs) q_s(t)   (kept modes;
 *                            with LTM_static and truncation on, minus
 *                            (LTM_static - sum_s C phi_s m_si/omega_s^2)
 *                            Psi Q''(t): the truncated modes' quasi-static
 *                            part, the quantity the corrected bound bounds)
 *   displacement             sum_s phi_bs q_s(t)           (relative to i)
 *   acceleration             sum_s phi_bs q_s''(t)         (relative to i:
 *                            the bound's own quantity when the run has no
 *                            truncation data, method §8); with them
 *                            (truncation on) the absolute acceleration
 *                            phi_bR Psi_il Q_l''(t) + sum_s phi_bs q_s''(t),
 *                            the quantity the corrected bound bounds
 *   interface force (issue 16) M_ii Psi Q''(t) + sum_s m_is q_s''(t), the
 *                            spacecraft's Newton law (transient.h
 *                            gm_tr_interface_force_map), every interface
 *                            component
 *   displacement, with DTM_static (truncation on): minus (DTM_static -
 *                            sum_s phi_s m_si/omega_s^2) Psi Q''(t), as
 *                            the member loads
 * Items with no bound (NaN: non-linear components; label columns) are not
 * counted; an item whose exact peak is below VERIFY_NEGLIGIBLE x the largest
 * peak of its kind and component is counted as negligible, not as a ratio. */
enum { VK_QS = 0, VK_MEMBER = 1, VK_DISP = 2, VK_ACCEL = 3, VK_IFACE = 4,
       VK_N = 5 };
/* issue 16: the interface force rows of run_state.iface: subcase, event
   (0-based), then per component T1..R3 (NaN outside the interface) the
   bound, its modal part, its residual-mass part */
#define RUN_IFACE_COLS 20
enum { RUN_IFACE_BOUND = 2, RUN_IFACE_MODAL = 8, RUN_IFACE_RES = 14 };
/* issue 17: the interface force items (rows of the run_verify_maps
   output and components of an iface row): the n_i components with one
   grid, the 6 resultant components about if_ref_grid with several */
static inline int run_iface_n(const run_state *st)
{
    return st->ngrid > 1 ? 6 : st->ni;
}
static inline int run_iface_comp(const run_state *st, int a)
{
    return st->ngrid > 1 ? a : st->icomp[a];
}
#define VERIFY_NWORST 20

typedef struct vitem {
    double bound, peak, ratio;
    int32_t id, sub;   /* mode id / eid (sub) / grid id */
    int blk, comp;     /* element block, component index */
} vitem;

typedef struct vsum {
    int event, subcase, kind;
    gm_bound_case cs;
    double alpha;
    int n, below, negligible;
    double min, median, max;
    int nworst;
    vitem worst[VERIFY_NWORST];
    vitem *all;        /* [n] every item, ascending ratio (the CSV) */
} vsum;

/* ---- functions shared between the run files, by the file that defines
 * them (each was a static function of run.c: same name, run_ prefix) ---- */

/* ---- run.c ---- */
int run_span_progress(run_state *st, const char *what, double g, gm_err *e);
int run_bound_progress_bridge(void *user, const char *what, double f);

/* ---- run_summary.c ---- */
/* The number x as the printf format fmt ("%.9g") shows it (an integer
 * when that text is one), null when x is not finite. */
json_t *run_js_num(const char *fmt, double x);
/* An array of n such numbers. */
json_t *run_js_nums(const char *fmt, const double *x, int n);
/* A string ("" for NULL; bytes of a string that is not UTF-8 above 0x7f
 * as '?'). */
json_t *run_js_str(const char *s);
/* o[key] = v, the array a gets v (v's reference taken in either case);
 * a failure (no memory, NULL o, a or v) marks the summary failed. */
void run_js_set(run_state *st, json_t *o, const char *key, json_t *v);
void run_js_add(run_state *st, json_t *a, json_t *v);
/* A new object / array as o[key], a new object appended to arr: borrowed
 * (o / arr own it), NULL after a failure. */
json_t *run_js_obj(run_state *st, json_t *o, const char *key);
json_t *run_js_arr(run_state *st, json_t *o, const char *key);
json_t *run_js_add_obj(run_state *st, json_t *arr);
/* The summary's text (compact, malloc'd), NULL when building it failed. */
char *run_js_dump(run_state *st);

/* ---- run_inputs.c ---- */
int run_need_real_modes(const gm_modeset *m, const char *what,
                        const char *path, gm_err *e);
int run_read_table(const char *path, const char *what, gm_file *f,
                   gm_err *e);
int run_col_index(const gm_table *t, const char *name);
int run_need_col(const gm_table *t, const char *path, const char *name,
                 int *out, gm_err *e);
extern const char *const run_comp_names[6];
/* The WTMASS that scales FILE's OGPWG (weight units) to mass: [job] wtmass
 * when the job states it, else the file's PARAM,WTMASS (OP2 PVT0 / HDF5 PVT)
 * when it has one, else 1.  A stated wtmass that differs from the file's
 * PARAM,WTMASS is an error naming both (an OGPWG scaled by the wrong one
 * gives M_ii off by that ratio, e.g. 386 x for lbf-in-s). */
int run_wtmass(run_state *st, const gm_file *f, const char *path,
               double *w, gm_err *e);
int run_read_rigid_mass(const char *path, const char *what, double M[36],
                        gm_err *e);
int run_need_mpf_cols(const gm_table *t, const char *path, int jm[6],
                      gm_err *e);
int run_read_curve(const char *path, const char *what, const char *xname,
                   const char *yname, double x_min, int *n, double **x,
                   double **y, gm_err *e);
int run_load_composite(run_state *st, gm_err *e);
int run_load_dummy(run_state *st, gm_err *e);
/* [inputs] composite_keep_modes / _below_hz (issue 17) */
int run_keep_composite(run_state *st, gm_err *e);
int run_load_m0(run_state *st, gm_err *e);
int run_pack_interface(run_state *st, int with_sc, gm_err *e);
/* issue 17: ni, n6, icomp, dof_grid, dof_comp from the job's interface */
void run_interface_dofs(run_state *st);
/* The mass of an n6 x n6 interface mass M: M[0] with one grid, the mass
 * a unit T1 translation of every grid moves with several (NaN when a grid
 * has no T1) */
double run_iface_mass(const run_state *st, const double *M);
/* "T1" (one grid) or "117_T1" (several): the name of interface DOF a */
const char *run_dof_name(const run_state *st, int a, char *buf, size_t cap);
/* the participation columns m_T1 .. m_R3 (one grid) or m_117_T1 ... */
int run_need_iface_mpf_cols(const run_state *st, const gm_table *t,
                            const char *path, int *jm, gm_err *e);
/* an n6 x n6 interface matrix: the 6 x 6 rigid mass (one grid) or the
 * n_i x n_i table of a multi-point interface, columns GRID_COMP, checked
 * symmetric and positive semi-definite */
int run_read_iface_matrix(const run_state *st, const char *path,
                          const char *what, double *M, gm_err *e);
/* n x n rigid mass M (column-major) from src: finite, non-negative
 * diagonal, symmetric and positive semi-definite (to RUN_RIGID_MASS_RTOL,
 * 1e-6), else GMSS_E_FORMAT naming what, src and the entry */
int run_check_rigid_mass(const char *what, const char *src, int n,
                         const double *M, gm_err *e);
int run_load_ref_qs(run_state *st, gm_err *e);

/* ---- run_event.c ---- */
int run_load_history(run_state *st, const char *path, const char *what,
                     double **out, gm_err *e);
int run_event_initial_state(run_state *st, gm_err *e);
/* [inputs] history_resample (issue 17): the event's histories at dt / r */
int run_resample_event(run_state *st, gm_err *e);

/* ---- run_recover.c ---- */
int run_stage_recover(run_state *st, gm_err *e);
int run_stage_reference(run_state *st, gm_err *e);
int run_stage_accel(run_state *st, gm_err *e);
int run_stage_write_recovery(run_state *st, int first_event, gm_err *e);

/* ---- run_srs.c ---- */
/* The v0 table (one row per LV mode: mode, freq_hz, rigid, one_plus_M_l,
 * omega1_hz, xi1, srs_damping, A_peak, f_peak_hz, omega1_v0, v0) and the
 * coarse spectra (mode, freq_hz, pseudo_acc) of the event's Qdd, the
 * damping used, the largest A_peak and the count of under-sampled
 * spectrum points; the tables are the caller's
 * (gm_table_free).  run_stage_srs and plugin/stages.c gmss_srs. */
int run_srs_v0(run_state *st, gm_table *tv, gm_table *tc, int *nrig,
               double *xv, double *Amax, int32_t *nunder, gm_err *e);
int run_stage_srs(run_state *st, gm_err *e);

/* ---- run_spacecraft.c ---- */
int run_load_spacecraft(run_state *st, gm_err *e);
/* issue 20: rows r0 .. r0 + n - 1 of the spacecraft's element block b for
 * every mode, dst[s * n + k] = gm_elemres_at's value (held or streamed,
 * the same double); and the stream's close (run.c's state free). */
int run_elem_rows(const run_state *st, int32_t b, size_t r0, size_t n,
                  double *dst, gm_err *e);
void run_elem_close(run_state *st);
/* issue 20: read every streamed block into held floats (value32, the
 * floats the source gives) and close the stream: element_forces = auto
 * when a consumer needs the forces held (a quasi-static start). */
int run_elem_hold(run_state *st, gm_err *e);

/* ---- run_spacecraft.c: a Craig-Bampton spacecraft (also plugin/stages.c) */
#define RUN_CB_KBB_RATIO 1e-3 /* b-set free-free frequency over the lowest
                                 CB mode: above, K_bb is not rigid */
struct gm_cb_model; /* io/cbread.h */
int run_spacecraft_cb_static(run_state *st, struct gm_cb_model *cm,
                             gm_err *e);

/* ---- run_ltm.c ---- */
void run_ltm_free(run_state *st);
int run_spacecraft_ltm(run_state *st, const gm_modeset *m, gm_err *e);

/* ---- run_bound.c ---- */
int run_make_cases(run_state *st, gm_err *e);
int run_load_weights(run_state *st, gm_err *e);
void run_coupled_desc(const run_state *st, double *Om, gm_tr_coupled *cp);
int run_stage_bound(run_state *st, gm_err *e);

/* ---- run_verify.c: the verify stage's computing half ---- */
/* The computing half of run_stage_verify (also plugin/stages.c
 * gmss_verify): the exact coupled transient of the event (method §9).
 * peak_q[S] max_t |q_s(t)|; peak_ni[ni] the interface accelerations, DOF
 * order; vp output rows (members: the vnm first, the linear components of
 * every element-result block in order; then displacement and acceleration
 * of every point x 6; then the ni interface force rows; only the last with
 * no modeset) and vpeak[vp] their peaks (NULL when vp = 0); cp the coupled
 * system integrated, Om0 its Omega_l with a static start.  Free with
 * run_vpeaks_free. */
typedef struct run_vpeaks {
    double *peak_q;
    double peak_ni[RUN_MAX_NI];
    size_t vp, vnm;
    double *vpeak;
    gm_tr_coupled cp;
    double *Om0;
} run_vpeaks;
int run_verify_transient(run_state *st, run_vpeaks *v, gm_err *e);
void run_vpeaks_free(run_vpeaks *v);

/* ---- run_verify.c ---- */
extern const char *const run_vk_name[VK_N];
void run_vitem_label(const run_state *st, int kind, const vitem *it,
                     char *buf, size_t cap);
int run_stage_verify(run_state *st, gm_err *e);
int run_verify_maps(const run_state *st, size_t *p_out, size_t *nmem,
                    double **Cx, double **Ca, gm_err *e);

/* ---- run_outputs.c ---- */
int run_out_path(const run_state *st, const char *suffix, char *buf,
                 size_t cap, gm_err *e);
void run_tidy_outputs(run_state *st);
int run_out_reserve(run_state *st, const char *final, char *tmp,
                    size_t cap, gm_err *e);
void run_outs_discard(run_state *st);
int run_outs_commit(run_state *st, gm_err *e);
int run_outs_check_planned(run_state *st, int stop, gm_err *e);
int run_stage_outputs(run_state *st, gm_err *e);

/* ---- run_report.c ---- */
const char *run_ulab(const run_state *st, job_dim d);
void run_modal_unit(const run_state *st, job_dim d, char *buf, size_t cap);
void run_result_titles(run_state *st);
int run_table_and_csv(gm_report *r, run_state *st, const char *tag,
                      const char *caption, size_t ncol,
                      const char *const head[], size_t nrow,
                      report_cell_fn fn, void *user, gm_err *e);
int run_write_report(run_state *st, const char *path, gm_err *e);

/* ---- run_report_tables.c ---- */
void run_lv_term_name(const run_state *st, int l, const char *prefix,
                      char *buf, size_t cap);
void run_dominant_lv_text(const run_state *st,
                          const gm_bound_case_diag *cd, int s,
                          const char *prefix, char *buf, size_t cap);
int run_report_conservatism(gm_report *r, run_state *st, gm_err *e);
int run_report_top_responses(gm_report *r, run_state *st, gm_err *e);
/* issue 16: the interface force and moment bounds section */
int run_report_interface(gm_report *r, run_state *st, gm_err *e);

#endif
