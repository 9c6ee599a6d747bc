/* job.h — the gmss job file: an INI file (parsed with libinih) naming the
 * inputs of one run and its method options, checked into a typed gm_job.
 *
 * The format, every key with its type, default and meaning, is
 * doc/job-file.md; samples/sample.ini is a complete example.  In short:
 *
 *   [job]       title, units, wtmass
 *   [inputs]    composite_modes, composite_subcase, composite_table,
 *               composite_damping, interface_grid, interface_components,
 *               dummy_modes, dummy_rigid_mass, dummy_damping,
 *               spacecraft_modes,
 *               spacecraft_subcase, spacecraft_table, spacecraft_rigid_mass,
 *               spacecraft_k, spacecraft_m, spacecraft_ltm,
 *               spacecraft_ltm_subcases, spacecraft_ltm_accel,
 *               spacecraft_cb_k, spacecraft_cb_m, spacecraft_cb_bset,
 *               spacecraft_otm_disp, spacecraft_otm_disp_rows,
 *               spacecraft_otm_force, spacecraft_otm_force_rows,
 *               spacecraft_damping, gpwg_check, composite_keep_modes,
 *               composite_keep_below_hz, history_resample
 *   [event NAME] qddot, q, qdot, initial_state, qddot_var, q_var,
 *               qdot_var, time_var, sample_rate (one per event, >= 1)
 *   [recovery]  m0, recovered_damping, lv_damping, route, rigid_threshold_hz
 *   [srs]       damping, points, pad_periods
 *   [bounds]    form, v0, tuning, alpha_min, alpha_max, alpha_step,
 *               local_tolerance, combine_lv, combine_sc, weights,
 *               weights_sc, truncation, interface_acc, base_floor,
 *               threads
 *   [outputs]   dir, basename, op2, punch, hdf5, html, force,
 *               element_forces
 *
 * Checking is complete at load time: unknown sections and keys, repeated
 * keys, wrong types, out-of-range values, contradictory options, missing
 * required keys, input files that are missing or unreadable, an output
 * directory that is missing or not writable and outputs that exist without
 * force = yes are all errors.  Messages start "FILE:LINE: [section] key: "
 * (the line of the offending key; for a missing key the line of its section
 * header, or 0 when the section is absent).  Relative paths resolve against
 * the directory of the job file.  Nothing here keeps global state: libinih
 * is driven through ini_parse_stream with a per-call context (its
 * compile-time options are used as Debian builds them: lines of at most
 * JOB_MAX_LINE characters, ';' and '#' start-of-line comments, " ;" inline
 * comments, no continuation lines).
 */
#ifndef GM_JOB_H
#define GM_JOB_H

#include <stddef.h>

#include "error.h"

/* Longest line libinih (Debian build, INI_MAX_LINE 200) accepts: 200 minus
 * room for "\r\n" and the terminating NUL.  A longer line is an error. */
#define JOB_MAX_LINE 197
/* Largest job file read (it is a short text; anything bigger is a mistake). */
#define JOB_MAX_BYTES (1 << 20)
/* Most [event NAME] sections in one job. */
#define JOB_MAX_EVENTS 64
/* Event names: 1..JOB_EVENT_NAME_MAX characters of [A-Za-z0-9_.-]. */
#define JOB_EVENT_NAME_MAX 31
/* Matrix / variable names in [event] *_var keys: 1..63 characters of
 * [A-Za-z0-9_], a letter first (MATLAB's rule; OP4 names are 8). */
#define JOB_VAR_NAME_MAX 63
/* Most tuning factors a global sweep may evaluate. */
#define JOB_MAX_ALPHA_STEPS 10000

typedef enum job_m0 {
    JOB_M0_ZERO = 0,   /* recover the unloaded LV (M0 = 0) */
    JOB_M0_DUMMY,      /* M0 = the dummy's rigid mass M_ii,d (default) */
    JOB_M0_FILE,       /* M0 read from gm_job.m0_path (n_i x n_i CSV) */
    JOB_M0_SPACECRAFT  /* issue 17, a multi-point interface: M0 = the new
                          spacecraft's M_ii and K0 = its boundary
                          stiffness K_bb (the default there) */
} job_m0;

typedef enum job_recovered_damping {
    JOB_RDAMP_TABLE = 0,  /* lv_damping evaluated at Omega_l (default) */
    JOB_RDAMP_ENERGY      /* energy-weighted map of the composite xi_c */
} job_recovered_damping;

typedef enum job_route {
    JOB_ROUTE_FORCING = 0, /* forcing route [R-24] (default) */
    JOB_ROUTE_PENCIL,      /* exact pencil transient [C-14] */
    JOB_ROUTE_APPROX1,     /* approximate solution 1 [C-18 ... C-20] */
    JOB_ROUTE_APPROX2      /* approximate solution 2 [C-21 ... C-24] */
} job_route;

typedef enum job_v0 {
    JOB_V0_SRS = 0,        /* band peak of the SRS of Qdd_l, [R-29] (default) */
    JOB_V0_RIGID,          /* SRS of Qdd_l at Omega_l itself, no band search */
    JOB_V0_INTERFACE       /* from physical interface histories */
} job_v0;

/* [job] units: a label of the model's unit system, carried into the
 * report's axes and columns and the HDF5 /GMSS unit attributes, never a
 * conversion (method.md section 0: units are the model's own). */
typedef enum job_units {
    JOB_UNITS_UNSTATED = -1, /* default: "model units, not stated" */
    JOB_UNITS_SI = 0,        /* kg, m, s: N, Pa */
    JOB_UNITS_KG_MM_S,       /* kg, mm, s: force kg mm/s^2 = mN, kPa */
    JOB_UNITS_LBF_IN_S       /* lbf s^2/in, in, s: lbf, psi */
} job_units;

/* Standard gravity in the unit system u (9.80665 m/s^2, 9806.65 mm/s^2,
 * 386.0886 in/s^2), 0 for JOB_UNITS_UNSTATED. */
double job_units_g(job_units u);

/* Physical dimensions a unit label is asked for (job_unit). */
typedef enum job_dim {
    JOB_DIM_LENGTH = 0, JOB_DIM_VELOCITY, JOB_DIM_ACCELERATION,
    JOB_DIM_FORCE, JOB_DIM_MOMENT, JOB_DIM_STRESS, JOB_DIM_MASS,
    JOB_DIM_INERTIA
} job_dim;

/* [inputs] history_resample (issue 17, core/resample.h). */
typedef enum job_resample {
    JOB_RESAMPLE_NO = 0,   /* histories as delivered; under-sampled spectra
                              are warned about (default) */
    JOB_RESAMPLE_CUBIC     /* not-a-knot cubic spline at dt / r so the
                              highest spectrum frequency gets
                              GM_SRS_MIN_PPC samples per cycle */
} job_resample;

typedef enum job_gpwg_check {
    JOB_GPWG_WARN = 0,     /* compare M_ii with the file's OGPWG, warn */
    JOB_GPWG_ERROR,        /* the same, an error above the tolerance */
    JOB_GPWG_OFF           /* no comparison */
} job_gpwg_check;

typedef enum job_iface_acc {
    JOB_IFACE_ACC_J41 = 0, /* ||Psi_il omega1 v0l||_l [J-41] */
    JOB_IFACE_ACC_PEAK,    /* max_t |sum_l Psi_il Qdd_l(t)| (LV + M0) */
    JOB_IFACE_ACC_MAX      /* the larger of the two */
} job_iface_acc;

/* [outputs] element_forces (issue 20): how gmss run holds the spacecraft's
 * modal element forces of an OP2 (doc/job-file.md). */
typedef enum job_elem_forces {
    JOB_ELEM_AUTO = 0, /* default: held up to JOB_ELEM_STREAM_AUTO values */
    JOB_ELEM_MEMORY,   /* held (floats as a 32-bit OP2 stores them) */
    JOB_ELEM_STREAM    /* left in the OP2, read a row block at a time */
} job_elem_forces;

/* auto streams a spacecraft OP2 whose modal element forces exceed this many
 * values (5e7: 191 MiB as floats, ~ the rest of a large run's peak; below
 * it the held route's speed, above it the memory of one row block) */
#define JOB_ELEM_STREAM_AUTO 50000000.0

typedef enum job_tuning {
    JOB_TUNING_NONE = 0,   /* default */
    JOB_TUNING_LOCAL,
    JOB_TUNING_GLOBAL
} job_tuning;

/* Bit sets for the list-valued keys. */
enum {
    JOB_FORM_PAPER = 1u << 0,
    JOB_FORM_EXACT = 1u << 1,
    JOB_FORM_SRS_COUPLED = 1u << 2
};
enum {
    JOB_COMBINE_ABS = 1u << 0,
    JOB_COMBINE_RSS = 1u << 1,
    JOB_COMBINE_WEIGHTED = 1u << 2,
    JOB_COMBINE_QS_RSS = 1u << 3,  /* combine_lv only */
    /* combine_sc only (issue 16; the bits QS_RSS and above have in
       combine_lv are not used there) */
    JOB_COMBINE_CQC = 1u << 3,
    JOB_COMBINE_DSC = 1u << 4
};

/* [event NAME] initial_state (issue 15): the state of the composite modes
 * at t = 0 (doc/job-file.md). */
typedef enum job_initial_state {
    JOB_INIT_AUTO = 0,     /* from the histories: rest, or a quasi-static
                              start read from the first samples of q and
                              qdot; not decidable -> error (default) */
    JOB_INIT_REST,         /* the analyst declares rest (q = qd = 0 at 0);
                              a non-zero qdd(0) is a load applied suddenly */
    JOB_INIT_FIRST_SAMPLE, /* the first samples of q and qdot (both
                              required) */
    JOB_INIT_FILE          /* CSV mode, q0, qd0 (initial_state_path): the
                              initial state qdd is integrated from */
} job_initial_state;

/* One [event NAME] section: composite modal accelerations and, optionally,
 * the modal displacements and velocities (absolute paths, owned). */
typedef struct gm_job_event {
    char name[JOB_EVENT_NAME_MAX + 1];
    char *qddot;      /* required */
    char *q;          /* NULL when not given */
    char *qdot;       /* NULL when not given */
    /* issue 17 (io/history.h): the matrix / variable of each history in an
       OP4 or .mat file ("" = the file's only one), the time vector's
       ("" = one named time or t), the sample rate in Hz (0 = from the
       file's time) */
    char qddot_var[JOB_VAR_NAME_MAX + 1], q_var[JOB_VAR_NAME_MAX + 1];
    char qdot_var[JOB_VAR_NAME_MAX + 1], time_var[JOB_VAR_NAME_MAX + 1];
    double sample_rate;
    int line;         /* line of the section header */
    job_initial_state initial_state;
    char *initial_state_path; /* JOB_INIT_FILE only */
    int initial_state_line;   /* 0 when not given (auto) */
} gm_job_event;

/* Most grids in interface_grids (each has >= 1 component, and n_i is at
 * most GM_PAIR_MAX_NI = 36, core/pair.h). */
#define JOB_MAX_INTERFACE_GRIDS 36

/* Identifiers of every key, for gm_job.line[] (where it was set). */
typedef enum job_key {
    JOB_K_TITLE = 0, JOB_K_UNITS,
    JOB_K_COMPOSITE_MODES, JOB_K_COMPOSITE_SUBCASE, JOB_K_COMPOSITE_TABLE,
    JOB_K_COMPOSITE_DAMPING, JOB_K_INTERFACE_GRID, JOB_K_INTERFACE_COMPONENTS,
    JOB_K_INTERFACE_GRIDS, JOB_K_DUMMY_BOUNDARY_STIFFNESS,
    JOB_K_SPACECRAFT_BOUNDARY_STIFFNESS, JOB_K_INTERFACE_RESULTANT_GRID,
    JOB_K_DUMMY_MODES, JOB_K_DUMMY_RIGID_MASS, JOB_K_DUMMY_DAMPING,
    JOB_K_SPACECRAFT_MODES,
    JOB_K_SPACECRAFT_SUBCASE, JOB_K_SPACECRAFT_TABLE,
    JOB_K_SPACECRAFT_RIGID_MASS, JOB_K_SPACECRAFT_K, JOB_K_SPACECRAFT_M,
    JOB_K_SPACECRAFT_LTM, JOB_K_SPACECRAFT_LTM_SUBCASES,
    JOB_K_SPACECRAFT_LTM_ACCEL,
    JOB_K_SPACECRAFT_CB_K, JOB_K_SPACECRAFT_CB_M, JOB_K_SPACECRAFT_CB_BSET,
    JOB_K_SPACECRAFT_OTM_DISP, JOB_K_SPACECRAFT_OTM_DISP_ROWS,
    JOB_K_SPACECRAFT_OTM_FORCE, JOB_K_SPACECRAFT_OTM_FORCE_ROWS,
    JOB_K_SPACECRAFT_CB_KEEP_MODES, JOB_K_SPACECRAFT_OTM_ACCEL,
    JOB_K_SPACECRAFT_OTM_ACCEL_ROWS, JOB_K_SPACECRAFT_CB_GEOMETRY,
    JOB_K_SPACECRAFT_DAMPING,
    JOB_K_GPWG_CHECK,
    /* issue 17 (histories) */
    JOB_K_COMPOSITE_KEEP_MODES, JOB_K_COMPOSITE_KEEP_BELOW_HZ,
    JOB_K_HISTORY_RESAMPLE, JOB_K_WTMASS,
    JOB_K_M0, JOB_K_RECOVERED_DAMPING, JOB_K_LV_DAMPING, JOB_K_ROUTE,
    JOB_K_RIGID_THRESHOLD_HZ,
    JOB_K_SRS_DAMPING, JOB_K_SRS_POINTS, JOB_K_SRS_PAD_PERIODS,
    JOB_K_FORM, JOB_K_V0, JOB_K_TUNING, JOB_K_ALPHA_MIN, JOB_K_ALPHA_MAX,
    JOB_K_ALPHA_STEP, JOB_K_LOCAL_TOLERANCE, JOB_K_COMBINE_LV,
    JOB_K_COMBINE_SC, JOB_K_WEIGHTS, JOB_K_WEIGHTS_SC, JOB_K_TRUNCATION,
    JOB_K_INTERFACE_ACC, JOB_K_BASE_FLOOR, JOB_K_MASSIVE_FLOOR, JOB_K_RESPONSE_FLOOR,
    JOB_K_THREADS,
    JOB_K_DIR, JOB_K_BASENAME, JOB_K_OP2, JOB_K_PUNCH, JOB_K_HDF5,
    JOB_K_HTML, JOB_K_FORCE, JOB_K_ELEMENT_FORCES,
    JOB_K_COUNT
} job_key;

/* A checked job.  Every path is absolute or resolved against the job
 * file's directory, heap-allocated and owned by the job (job_free).
 * Optional paths not given are NULL.  line[k] is the line where key k was
 * set, 0 when it holds its default. */
typedef struct gm_job {
    char *source;              /* the job file's path as given (or name) */
    char *base_dir;            /* directory relative paths resolve against */

    /* [job] */
    char *title;               /* default: the job file's base name */
    job_units units;           /* default JOB_UNITS_UNSTATED */
    double wtmass;             /* [job] wtmass (issue 17): NASTRAN's
                                  PARAM,WTMASS of the decks, 1 default; the
                                  OGPWG (weight units) is multiplied by it
                                  before the comparison with M_ii */
    int wtmass_given;          /* 1 when the job states wtmass */

    /* [inputs] */
    char *composite_modes;     /* OP2 / HDF5 / punch: required */
    int composite_subcase;     /* 0 = the file's only subcase */
    char *composite_table;     /* CSV mode,freq_hz,eigenvalue,genmass,zeta */
    double composite_damping;  /* < 0 when not given */
    int interface_grid;        /* required, 1..999999999 */
    unsigned interface_components; /* bit c-1 set for component c (1..6) */
    int n_interface;           /* n_i: number of interface DOFs (the
                                  components set; with interface_grids
                                  the sum over the grids) */
    /* interface_grids = G1[:comps], G2[:comps], ... (issue 17, a
     * multi-point interface): the grids in the order given, each with its
     * component set (bit c-1 for component c; interface_components where
     * a grid has no ':comps').  n_interface_grids = 0 when the key is not
     * given (then interface_grid / interface_components hold the one
     * grid); interface_grid = the first grid when it is. */
    int n_interface_grids;
    int interface_grid_ids[JOB_MAX_INTERFACE_GRIDS];
    unsigned interface_grid_comps[JOB_MAX_INTERFACE_GRIDS];
    /* the grid the resultant interface force of several grids is taken
     * about (session 12): 0 until job_check sets the default, the first
     * grid of interface_grids; only with several grids */
    int interface_resultant_grid;
    char *dummy_modes;         /* CSV: required */
    char *dummy_rigid_mass;    /* CSV 6x6, or NULL: then from the dummy's
                                  NASTRAN modes file (RBMASSS / OGPWG) */
    double dummy_damping;      /* xi_d for a NASTRAN dummy_modes file (its
                                  CSV has a zeta column); < 0 not given */
    char *spacecraft_modes;    /* OP2 / HDF5 / punch: required */
    int spacecraft_subcase;    /* 0 = the file's only subcase */
    char *spacecraft_table;    /* CSV, or NULL with spacecraft_damping */
    /* issue 17, a multi-point interface: the Craig-Bampton boundary
     * stiffnesses K_bb = K_ii + K_io phi_R (n_i x n_i CSV, the layout of
     * the rigid masses) of the dummy and of the new spacecraft; required
     * with more than one interface grid, refused with one (statically
     * determinate: K_bb = 0) */
    char *dummy_boundary_stiffness;
    char *spacecraft_boundary_stiffness;
    char *spacecraft_rigid_mass; /* CSV 6x6 or NULL: then M_ii from K / M,
                                    MEFFMASS RBMASSS or the OGPWG */
    char *spacecraft_k;        /* matrix file (OP4/OP2/punch DMIG) or NULL */
    char *spacecraft_m;        /* given together with spacecraft_k */
    /* LTM_static (method §1.4, §8): static element results of the
       cantilevered spacecraft under unit interface accelerations, one
       static subcase per interface component (NULL = none) */
    char *spacecraft_ltm;
    int ltm_subcases[JOB_MAX_INTERFACE_GRIDS];
                               /* subcase of the a-th interface DOF: one
                                  grid, components ascending (T1 .. R3),
                                  default the component number itself;
                                  several grids (session 13), the DOFs of
                                  interface_grids in order, default 1..n_i */
    int n_ltm_subcases;        /* entries given (0: the default) */
    double ltm_accel;          /* interface acceleration each subcase
                                  stands for, signed, model units (1): the
                                  file holds the response to the inertial
                                  loads -M phi_R ltm_accel, so LTM_static =
                                  -(file) / ltm_accel */
    /* a Craig-Bampton spacecraft (doc/craig-bampton.md) instead of
       spacecraft_modes: CB stiffness and mass (OP4 or DMIG), the b-set row
       list (OP4), the displacement OTM with its row labels (required) and
       the element force OTM with its labels (optional); NULL = not given */
    char *spacecraft_cb_k, *spacecraft_cb_m;
    char *spacecraft_cb_bset;  /* row list text, e.g. "1-6" */
    char *spacecraft_otm_disp, *spacecraft_otm_disp_rows;
    char *spacecraft_otm_force, *spacecraft_otm_force_rows;
    char *spacecraft_otm_accel, *spacecraft_otm_accel_rows; /* ATM + labels */
    char *spacecraft_cb_geometry; /* grid geometry of a CB spacecraft (OP2 /
                                     HDF5), session 13 */
    int spacecraft_cb_keep_modes; /* the N lowest CB modes kept, the rest
                                     in LTM_static / DTM_static; 0 = all */
    double spacecraft_damping; /* xi_s of every mode (CB, or a modes file
                                  without spacecraft_table); < 0: the
                                  table's, or spacecraft_damping_table */
    char *spacecraft_damping_table; /* CSV freq_hz,zeta at f_s, or NULL */
    job_gpwg_check gpwg_check; /* M_ii vs the modes file's OGPWG */
    /* issue 17: the composite modes kept (the lowest N by frequency, or
       those below a frequency; 0 = all) and the resampling of histories */
    int composite_keep_modes;
    double composite_keep_below_hz;
    job_resample history_resample;

    size_t n_events;           /* >= 1 */
    gm_job_event *events;

    /* [recovery] */
    job_m0 m0;
    char *m0_path;             /* JOB_M0_FILE only */
    job_recovered_damping recovered_damping;
    double lv_damping;         /* constant xi; < 0 when a table is given */
    char *lv_damping_table;    /* CSV freq_hz,zeta or NULL */
    job_route route;
    double rigid_threshold_hz;

    /* [srs] */
    int srs_damping_spacecraft;/* 1: use each spacecraft mode's xi_s */
    double srs_damping;        /* the constant when srs_damping_spacecraft 0 */
    int srs_points;
    double srs_pad_periods;

    /* [bounds] */
    unsigned forms;            /* JOB_FORM_* bits, >= 1 set */
    job_v0 v0;
    job_tuning tuning;
    double alpha_min, alpha_max, alpha_step;   /* global tuning */
    double local_tolerance;                    /* local tuning */
    unsigned combine_lv;       /* JOB_COMBINE_* bits */
    unsigned combine_sc;       /* JOB_COMBINE_* bits (no QS_RSS) */
    double weight;             /* constant W when weights is a number, else < 0 */
    char *weights_table;       /* CSV freq_ratio,weight or NULL: W_l(f_l/f_s)
                                  over LV modes */
    double weight_sc;          /* weights_sc a number: constant W_s, else < 0 */
    char *weights_sc_table;    /* CSV freq_hz,weight or NULL: W_s(f_s) over
                                  spacecraft modes */
    int truncation;            /* 1 on, 0 off */
    job_iface_acc interface_acc; /* Rdd_i of the truncation corrections */
    int base_floor;            /* 1: Q_s >= the base-drive floor (bound.h) */
    int massive_floor;         /* 1: Q_s >= the massive-mode floor
                                  (core/massive.h) */
    int response_floor;        /* 1: every member load, displacement,
                                  acceleration and interface force bound >=
                                  the massive-mode floor's transients'
                                  peaks (core/massive.h RF-2); needs
                                  massive_floor */
    int threads;               /* 0 = all cores */

    /* [outputs] */
    char *out_dir;
    char *basename;
    int op2, punch, hdf5, html, force;
    job_elem_forces element_forces; /* [outputs] element_forces (issue 20) */

    int line[JOB_K_COUNT];
    /* notices of the folder tidying job_load did (io/outfile.h
       gm_out_tidy: a killed gmss's commit finished, its temporaries
       removed), one per line, for the run to log; NULL none */
    char *tidy_notes;
} gm_job;

/* Read and check the job file at path into *job (initialised here; on
 * failure *job is left freed and zeroed).  Errors: GMSS_E_ARG (NULL
 * argument), GMSS_E_IO (the job file or an input file is missing or
 * unreadable, the output directory is missing or not writable, an output
 * exists without force), GMSS_E_FORMAT (syntax, unknown section or key,
 * repeated key, a value of the wrong type, a missing required key),
 * GMSS_E_ARG is also used for out-of-range and contradictory values,
 * GMSS_E_LIMIT (file larger than JOB_MAX_BYTES, a line longer than
 * JOB_MAX_LINE, too many events), GMSS_E_NOMEM.  Messages name the file,
 * the line and the key. */
int job_load(const char *path, gm_job *job, gm_err *e);

/* Overrides of a job's [outputs] (the command line's --outdir, --basename,
 * --force; gmss_session_set_outputs), applied after the file is read and
 * before the output directory and the existing outputs are checked. */
typedef struct gm_job_overrides {
    const char *out_dir;  /* NULL: the job's dir; a relative path is
                             relative to the working directory */
    const char *basename; /* NULL: the job's; a plain file name */
    int force;            /* -1: the job's force; 0 no; 1 yes */
} gm_job_overrides;

/* job_load with overrides of [outputs] (ov NULL: none). */
int job_load_overrides(const char *path, const gm_job_overrides *ov,
                       gm_job *job, gm_err *e);

/* The same for job text held in memory.  name is used in messages and for
 * the default title and basename (e.g. "sample.ini"); base_dir is the
 * directory relative paths resolve against (NULL = "."). */
int job_parse_string(const char *text, const char *name, const char *base_dir,
                     gm_job *job, gm_err *e);

/* Only the option sections [recovery], [srs] and [bounds] (the stage
 * options of plugin/stages.c, issue 18): the same keys, values and
 * defaults as in a job file and, when checks is nonzero, the same
 * cross-key checks of those sections (a key set alone is checked with
 * checks 0: a rule between two keys holds once both are set; checks 2:
 * all but the recovered damping's, for the stages after the recovery,
 * whose damping is the recovery's); any other
 * section, an event, is GMSS_E_ARG.  The job's inputs, events and outputs
 * stay empty (n_events 0, no paths but the options' own tables). */
int job_parse_options(const char *text, const char *name,
                      const char *base_dir, int checks, gm_job *job,
                      gm_err *e);

/* Free everything a job owns and zero it (NULL and a zeroed job are fine). */
void job_free(gm_job *job);

/* Write the effective settings, every key of every section (inputs, then
 * events, then options), into buf as INI text: "key = value", followed by
 * " ; (default)" when the key holds its default; keys that do not apply to
 * the chosen options (e.g. alpha_min with tuning = local) are written as
 * comment lines saying why.  The text is itself a valid job file for the
 * same run.  Behaves like snprintf: writes at most cap bytes including the
 * NUL (buf may be NULL when cap is 0) and returns the length the full text
 * needs, so a caller can size a buffer with a first call. */
size_t job_print_effective(const gm_job *job, char *buf, size_t cap);

/* The path of output file "<out_dir>/<basename>.<ext>" (ext e.g. "op2",
 * "h5", "pch", "html") into buf.  Returns GMSS_OK, GMSS_E_ARG for NULL
 * arguments, GMSS_E_LIMIT when it does not fit cap. */
int job_output_path(const gm_job *job, const char *ext, char *buf, size_t cap,
                    gm_err *e);

/* Names of the enum values as written in the job file (static strings). */
const char *job_m0_name(job_m0 v);
/* The job file's name of a unit system ("SI", "kg-mm-s", "lbf-in-s"), or
 * "model units, not stated" for JOB_UNITS_UNSTATED. */
const char *job_units_name(job_units u);
/* The unit of dimension d in system u ("m/s^2", "N", "psi", ...), or
 * NULL when u is JOB_UNITS_UNSTATED (callers then say "model units"). */
const char *job_unit(job_units u, job_dim d);
const char *job_route_name(job_route v);
const char *job_v0_name(job_v0 v);
const char *job_tuning_name(job_tuning v);
/* "auto", "rest", "first-sample", "file" */
const char *job_initial_state_name(job_initial_state v);

#endif
