/* sample_mp_write.h — write the 4-grid multi-point problem of
 * core/sample_mp (issue 17 item 2) into a directory as a gmss job's input
 * files: the composite (LV + dummy) modes at the 4 interface grids (MSC
 * HDF5) and their table, the dummy's and the new spacecraft's cantilevered
 * modal tables (effective-mass columns m_GRID_COMP), their rigid masses
 * M_ii and Craig-Bampton boundary stiffnesses K_bb, the new spacecraft's
 * modes at its 9 nodes with their geometry (HDF5), and the base event's
 * exact modal histories (ev_qdd / ev_qd / ev_q.csv).  Used by
 * tests/test_multipoint.c (the job fixture) and `gmss demo --variant
 * multipoint` (doc/sample.md).  File names are fixed (samples/README.md).
 *
 * Grid ids: interface grids G1..G4 = 101..104, the spacecraft's other
 * nodes 201..205.
 */
#ifndef GM_SAMPLE_MP_WRITE_H
#define GM_SAMPLE_MP_WRITE_H

#include <stddef.h>

#include "error.h"
#include "modeset.h"
#include "sample_mp.h"
#include "stick.h"

/* The event of the fixture: time steps and step (0.12 s holds the thrust
 * ramp and the gust of gm_mp_base_force). */
#define GM_MP_JOB_NT 1200
#define GM_MP_JOB_DT 1e-4
/* Modal damping of the damped spacecraft table sc_b.csv (and of the
 * multi-point demo's LV). */
#define GM_MP_JOB_ZETA 0.02

/* What the writer built, for a caller that checks the files against the
 * physics: the set, the three frames, the cantilevered dummy (cd) and new
 * spacecraft (cs), their K_bb (ni x ni), the composite's C modes
 * (eigenvalues lam_c, shapes phi_c C x C over the composite DOFs, omega_c
 * with rigid modes 0, interface shapes phi_ic ni x C) and the modal base
 * forces F_c (C x nt). */
typedef struct gm_mp_fixture {
    gm_mp_iset is;
    gm_mp_frame lv, dum, sc;
    gm_cantilever cd, cs;
    double Kbbd[GM_MP_MAXNI * GM_MP_MAXNI], Kbbs[GM_MP_MAXNI * GM_MP_MAXNI];
    int C, nt;
    double dt;
    double *lam_c, *phi_c, *omega_c, *phi_ic, *F_c;
} gm_mp_fixture;

/* The new spacecraft's LTM run ([inputs] spacecraft_ltm, session 13): the
 * cantilevered spacecraft's static displacements at its 9 nodes, subcase
 * a + 1 under the inertial loads -(M [phi_R; I] e_a)_o of interface DOF a
 * (grid-major, components ascending: the job's DOF order) accelerating by
 * +1, from a dense LU of K_oo (MSC HDF5, with the geometry). */
#define GM_MP_LTM_FILE "sc_ltm.h5"

/* A CSV table dir/name: ncol named columns, nrow rows (row-major data).
 * 0, GMSS_E_NOMEM or the writer's error naming the file. */
int gm_mp_write_table(const char *dir, const char *name, int ncol, int nrow,
                      char (*names)[GM_NAME_MAX], const double *data,
                      gm_err *e);
/* A mode set dir/name as MSC HDF5: nmode modes of eigenvalues lam (unit
 * modal mass), npoint grids ids[], shapes sh[(k npoint + p) 6 + q]; the
 * grid geometry from geo (node p = point p) when not NULL. */
int gm_mp_write_modes(const char *dir, const char *name, int nmode,
                      const double *lam, int npoint, const int *ids,
                      const double *sh, const gm_mp_frame *geo, gm_err *e);

/* interface_grids value of comps (bit q = component q + 1 at grid g),
 * e.g. "101:123456, 102:123, 103:123, 104:123". */
void gm_mp_grids_string(const int comps[GM_MP_NGRID], char *buf, size_t cap);

/* Build the model for comps and write its files into the existing
 * directory dir: sc_a.csv has zero spacecraft damping, sc_b.csv
 * GM_MP_JOB_ZETA.  *fx is filled (gm_mp_fixture_free after success or
 * failure).  0, GMSS_E_NOMEM, GMSS_E_NUMERIC (an eigen-solution) or
 * GMSS_E_IO naming the file. */
int gm_mp_fixture_write(const char *dir, const int comps[GM_MP_NGRID],
                        gm_mp_fixture *fx, gm_err *e);
void gm_mp_fixture_free(gm_mp_fixture *fx);

/* A job file dir/name over the fixture's files: lv_damping zeta_lv, the
 * spacecraft table sc_table, the [bounds] lines bounds (each ending in a
 * newline; "" for the defaults), basename = name without ".ini".
 * 0 or GMSS_E_IO. */
int gm_mp_job_write(const char *dir, const char *name, const char *grids,
                    double zeta_lv, const char *sc_table, const char *bounds,
                    gm_err *e);

/* The multi-point demo (gmss demo --variant multipoint): the fixture for
 * all 6 components at the 4 grids (n_i = 24), its job sample.ini (2 %
 * damping: lv_damping and sc_b.csv; ABS over LV and spacecraft modes), and
 * GM_MP_DEMO_REF: the physical model's undamped resultant interface force
 * and moment peaks about G1 (gm_mp_physical_resultant), columns
 * about_grid, component (1..6 = T1..R3), peak.  0 or the first error. */
#define GM_MP_DEMO_REF "ref_physical_resultant.csv"
int gm_mp_demo_write(const char *dir, gm_err *e);

#endif
