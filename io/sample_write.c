/* sample_write.c — write the sample problem's files; see sample_write.h. */
#include "sample_write.h"

#include <stdio.h>
#include <string.h>
#include <sys/stat.h>

#include "csv_write.h"
#include "op2_write.h"
#include "punch_write.h"

static int path_in(char *buf, size_t len, const char *dir, const char *name,
                   gm_err *e)
{
    int n = snprintf(buf, len, "%s/%s", dir, name);
    if (n < 0 || (size_t)n >= len)
        return gm_err_set(e, GMSS_E_ARG, "sample_write: path %s/%s too long",
                          dir, name);
    return GMSS_OK;
}

static int put_csv(const char *dir, const char *name, const gm_table *t,
                   const char *comment, gm_err *e)
{
    char path[1024];
    int rc = path_in(path, sizeof path, dir, name, e);
    if (!rc)
        rc = csv_write_table(t, path, comment, e);
    return rc;
}

static int put_pch(const char *dir, const char *name, const gm_modeset *m,
                   const char *label, gm_err *e)
{
    char path[1024];
    int rc = path_in(path, sizeof path, dir, name, e);
    if (rc)
        return rc;
    gm_punch_write_opts o;
    punch_write_opts_default(&o);
    o.subtitle = "GMSS SAMPLE PROBLEM (SI UNITS: KG M S)";
    o.label = label;
    o.digits = GM_SAMPLE_PUNCH_DIGITS;
    return punch_write_modeset(m, path, &o, e);
}

int sample_write(const gm_sample *s, const char *dir, gm_err *e)
{
    struct stat st;
    if (!s || !dir)
        return gm_err_set(e, GMSS_E_ARG, "sample_write: NULL sample or "
                          "directory");
    if (stat(dir, &st) != 0 || !S_ISDIR(st.st_mode))
        return gm_err_set(e, GMSS_E_ARG, "sample_write: %s is not an "
                          "existing directory", dir);
    char ev[512];
    if (s->opts.variant == GM_SAMPLE_CUTOFF) /* issue 15: not at rest */
        snprintf(ev, sizeof ev,
                 "gmss sample event: engine cut-off at %.6g s from a steady "
                 "thrust %.6g N (fall %.6g s), shutdown oscillation %.6g at "
                 "%.6g Hz, lateral %.6g at %.6g Hz\n"
                 "dt %.6g s, composite modal damping %.6g; NOT from rest: "
                 "t = 0 is the quasi-static equilibrium under the steady "
                 "thrust (elastic q = F/omega^2, qd = 0; rigid qdd = the "
                 "steady acceleration)",
                 GM_SAMPLE_CUTOFF_T, s->opts.thrust, s->opts.rise_time,
                 s->opts.osc_amp, s->opts.osc_hz, s->opts.lat_amp,
                 s->opts.lat_hz, s->opts.dt, s->opts.zeta);
    else
        snprintf(ev, sizeof ev,
                 "gmss sample event: thrust %.6g N, rise %.6g s, oscillation "
                 "%.6g at %.6g Hz, lateral %.6g at %.6g Hz\n"
                 "dt %.6g s, composite modal damping %.6g, from rest",
                 s->opts.thrust, s->opts.rise_time, s->opts.osc_amp,
                 s->opts.osc_hz, s->opts.lat_amp, s->opts.lat_hz, s->opts.dt,
                 s->opts.zeta);
    struct {
        const char *name;
        const gm_table *t;
        const char *comment;
    } csv[] = {
        {"composite_modes.csv", &s->comp_summary,
         "gmss sample: composite (LV + dummy) free-free modes, unit modal "
         "mass"},
        {"dummy_modes.csv", &s->dummy_modes,
         "gmss sample: dummy spacecraft cantilevered modes; m_* = "
         "participation factors phi^T M phi_R (MPFACTOR) about grid 116"},
        {"dummy_rigid_mass.csv", &s->dummy_mass,
         "gmss sample: dummy rigid-body mass M_ii about grid 116 (30,0,0), "
         "rows T1..R3"},
        {"newsc_modes.csv", &s->sc_modes_tab,
         "gmss sample: new spacecraft cantilevered modes; m_* = "
         "participation factors about grid 116"},
        {"newsc_rigid_mass.csv", &s->sc_mass,
         "gmss sample: new spacecraft rigid-body mass M_ii about grid 116, "
         "rows T1..R3"},
        {"event_force.csv", &s->event_force, ev},
        {"event_qddot.csv", &s->event_qddot, ev},
        {"event_q.csv", &s->event_q, ev},
        {"event_qdot.csv", &s->event_qdot, ev},
        {"ref_lv_m0_dummy.csv", &s->ref_lv_m0_dummy,
         "gmss sample reference: LV + dummy rigid mass at grid 116, direct "
         "free-free eigen-solution; phi_* = interface shape"},
        {"ref_lv_m0_zero.csv", &s->ref_lv_m0_zero,
         "gmss sample reference: LV alone (M0 = 0), direct free-free "
         "eigen-solution; phi_* = interface shape"},
        {"ref_coupled_qs_peaks.csv", &s->ref_qs_peaks,
         "gmss sample reference: exact coupled transient LV + new SC, peak "
         "|q_s| of the new SC cantilevered modes"},
        {"ref_coupled_member_peaks.csv", &s->ref_member_peaks,
         "gmss sample reference: exact coupled transient, peak |member "
         "force| per CBAR component"},
        {"ref_coupled_iface_accel.csv", &s->ref_iface_accel,
         "gmss sample reference: exact coupled transient, peak |interface "
         "acceleration| at grid 116 (comp 1..6 = T1..R3)"},
    };
    for (size_t k = 0; k < sizeof csv / sizeof csv[0]; k++) {
        int rc = put_csv(dir, csv[k].name, csv[k].t, csv[k].comment, e);
        if (rc)
            return rc;
    }
    int rc = put_pch(dir, "composite_modes.pch", &s->comp_modes,
                     "COMPOSITE LV + DUMMY FREE-FREE", e);
    if (!rc)
        rc = put_pch(dir, "newsc_modes.pch", &s->sc_modes,
                     "NEW SPACECRAFT CANTILEVERED AT GRID 116", e);
    /* the new spacecraft's modes also as an OP2 (32-bit words, MSC):
       GEOM1 grids 116, 301..310 (basic system) and the grid point weight
       generator about the basic origin (OGPWG, sample_gpwg) — what a SOL
       103 run with PARAM,POST,-1 and PARAM,GRDPNT,0 gives; sample.ini uses
       the punch file, a job naming this one gets the geometric truncation
       data and the OGPWG check of M_ii (doc/bounds.md) */
    if (!rc) {
        char path[1024];
        rc = path_in(path, sizeof path, dir, "newsc_modes.op2", e);
        gm_grid g[GM_SAMPLE_SC_NODES];
        memset(g, 0, sizeof g);
        for (int k = 0; k < GM_SAMPLE_SC_NODES; k++) {
            g[k].id = s->sc_modes.point[k].id;
            memcpy(g[k].x, s->sc_xyz[k], sizeof g[k].x);
        }
        gm_op2_write_opts o;
        op2_write_opts_default(&o);
        o.force = 1;
        o.gpwg = &s->sc_gpwg;
        if (!rc)
            rc = op2_write_modesets(path, &s->sc_modes, 1, g,
                                    GM_SAMPLE_SC_NODES, &o, e);
    }
    /* the LTM run (method §1.4): one static subcase per interface
       direction, the [inputs] spacecraft_ltm of sample.ini */
    if (!rc) {
        char path[1024];
        rc = path_in(path, sizeof path, dir, "newsc_ltm.pch", e);
        gm_punch_write_opts o;
        punch_write_opts_default(&o);
        o.digits = GM_SAMPLE_PUNCH_DIGITS;
        if (!rc)
            rc = punch_write_results(&s->sc_ltm, path, &o, e);
    }
    return rc;
}
