/* sample_mp.h — the physical 4-grid model of a multi-point interface
 * (issue 17 item 2): a free-free 3-D frame tower launch vehicle and a
 * spacecraft frame on its 4 top corners, assembled in physical DOFs, and
 * the interface sets, coupling and Craig-Bampton boundary stiffness of
 * tests/test_multipoint.c (which checks the core against it) and of the
 * multi-point job fixture written from it.  No I/O.
 *
 * Model (3-D frames of Euler-Bernoulli beams, 6 DOFs per node, lumped
 * mass as core/stick: m/2 on each translation and m L^2/24 on each
 * rotation of each end node):
 *   LV   a free-free rectangular tower, 4 columns at (+-1.0, +-0.7) m,
 *        5 levels z = 0, 2, .., 8 m, ring beams at every level and one
 *        diagonal per face and bay; one column heavier (no repeated
 *        frequencies).  20 nodes, 120 DOFs.  The 4 top corners (nodes
 *        16..19) are the interface grids G1..G4.
 *   SC   a spacecraft on the 4 grids: 4 interface nodes (the grids), 4
 *        deck nodes at z = 9.2 m reached by two legs from each grid, a
 *        deck ring, and a top node at (0.15, 0.10, 10.5) m with a point
 *        mass, on 4 struts.  9 nodes, 54 DOFs; the legs' half-element
 *        masses on the grids are the spacecraft's.
 * A spacecraft is attached by merging its interface DOFs with the LV's:
 * every component in the interface set; a component not in the set stays
 * the spacecraft's own DOF (a pin for rotations left out).
 */
#ifndef GM_SAMPLE_MP_H
#define GM_SAMPLE_MP_H

#include "error.h"
#include "stick.h"

#define GM_MP_MAXN 32   /* nodes of a frame */
#define GM_MP_NGRID 4   /* interface grids */
#define GM_MP_MAXNI (6 * GM_MP_NGRID)
/* LV node of interface grid g (0..3) */
#define GM_MP_LV_TOP(g) (16 + (g))
/* the dummy and the new spacecraft of the tests: stiffness, beam-mass and
 * top-mass factors of gm_mp_build_sc */
#define GM_MP_DUMMY_KS 3.0
#define GM_MP_DUMMY_MS 0.4
#define GM_MP_DUMMY_MT 150.0
#define GM_MP_SC_KS 1.0
#define GM_MP_SC_MS 1.0
#define GM_MP_SC_MT 420.0

typedef struct gm_mp_section {
    double EA, EI, GJ, rhoA; /* circular: EIy = EIz = EI */
} gm_mp_section;

/* Most beams of a frame (the LV tower has 52) */
#define GM_MP_MAXEL 96
/* Element id of the spacecraft's beam k (CROD forces, session 13) */
#define GM_MP_SC_EID(k) (3001 + (k))

typedef struct gm_mp_frame {
    int nn, n;            /* nodes, DOFs (6 nn) */
    double xyz[GM_MP_MAXN][3];
    double *K, *M;        /* n x n column-major */
    /* the beams in the order gm_mp_frame_beam added them (session 13:
       their axial force and torque, gm_mp_rod_forces) */
    int nel;
    int el_a[GM_MP_MAXEL], el_b[GM_MP_MAXEL];
    gm_mp_section el_s[GM_MP_MAXEL];
} gm_mp_frame;

/* Axial force AF = EA/L (u_b - u_a) . e_x (tension positive) and torque
 * TRQ = GJ/L (theta_b - theta_a) . e_x of every beam of f for the DOF
 * vector u[f->n] (global axes): out[2 k] = AF, out[2 k + 1] = TRQ of beam
 * k, exact for the Euler-Bernoulli element of gm_mp_frame_beam (axial and
 * torsion decouple from bending).  As NASTRAN's CROD force output. */
void gm_mp_rod_forces(const gm_mp_frame *f, const double *u, double *out);

/* An interface set: comps[g] bit q = component q + 1 at grid g; iset_fill
 * gives ni and the DOFs, grid-major, components ascending. */
typedef struct gm_mp_iset {
    const char *name;
    int comps[GM_MP_NGRID];
    int ni;
    int lv_dof[GM_MP_MAXNI], sc_dof[GM_MP_MAXNI];
} gm_mp_iset;

/* Frames: 0 or GMSS_E_NOMEM.  gm_mp_frame_free after either. */
int gm_mp_frame_init(gm_mp_frame *f, int nn, gm_err *e);
void gm_mp_frame_free(gm_mp_frame *f);
/* Beam a-b of section s: stiffness rotated to the global axes, lumped
 * mass. */
void gm_mp_frame_beam(gm_mp_frame *f, int a, int b, gm_mp_section s);
/* A point mass m with rotary inertia J on each axis at node. */
void gm_mp_frame_mass(gm_mp_frame *f, int node, double m, double J);
int gm_mp_build_lv(gm_mp_frame *f, gm_err *e);
/* ks scales the stiffness, ms the beam mass, mt the top mass. */
int gm_mp_build_sc(gm_mp_frame *f, double ks, double ms, double mt,
                   gm_err *e);

void gm_mp_iset_fill(gm_mp_iset *s);
/* LV + spacecraft: the spacecraft DOFs in the set merge with the LV's;
 * map[j] = composite index of spacecraft DOF j.  *Kc, *Mc malloc'd n x n;
 * returns n, or -1 (no memory; *Kc, *Mc NULL). */
int gm_mp_couple(const gm_mp_frame *lv, const gm_mp_frame *sc,
                 const gm_mp_iset *is, double **Kc, double **Mc, int *map);
/* The spacecraft cantilevered at the set's DOFs (stick_cantilever). */
int gm_mp_cantilever(const gm_mp_frame *sc, const gm_mp_iset *is,
                     gm_cantilever *ct, gm_err *e);
/* Craig-Bampton boundary stiffness K_bb = K_ii + K_io phi_R (ni x ni,
 * exactly symmetric): zero for a statically determinate interface, not for
 * 4 grids. */
void gm_mp_boundary_stiffness(const gm_mp_frame *sc, const gm_mp_iset *is,
                              const gm_cantilever *ct, double *Kbb);
/* LV base forcing at time t into f[n] (n = the LV's DOFs or more, zero
 * beyond): a thrust ramp on T3 of the 4 base nodes and a lateral Gaussian
 * gust on T1/T2 of base node 0 (N). */
void gm_mp_base_force(double t, int n, double *f);
/* The physical reference of the multi-point sample: LV + spacecraft
 * coupled in physical DOFs (gm_mp_couple), undamped, every mode, exact for
 * gm_mp_base_force sampled at nt steps of dt (piecewise linear); pr[6] =
 * the peaks over time of |T^T M_sc u''_sc|, the resultant interface force
 * (T1..T3) and moment (R1..R3) the spacecraft takes, about spacecraft node
 * ref_node (0 = grid G1).  0, GMSS_E_NOMEM or GMSS_E_NUMERIC. */
int gm_mp_physical_resultant(const gm_mp_frame *lv, const gm_mp_frame *sc,
                             const gm_mp_iset *is, int nt, double dt,
                             int ref_node, double pr[6], gm_err *e);

#endif
