/* iface.h — the resultant interface force and moment of a multi-point
 * interface (issue 17; doc/recovery.md "The resultant interface force").
 *
 * With several interface grids the force the launch vehicle exerts on the
 * spacecraft at its n_i boundary DOFs is (Craig-Bampton spacecraft,
 * u = [phi_R; I] u_b + [phi_s; 0] q)
 *     F_b = M_ii u_b'' + m_is q'' + K_bb u_b
 * and the K_bb u_b term needs the coupled interface displacement, which
 * the method does not bound.  Its resultant about one point,
 *     R = T^T F_b        (6 components: force T1..T3, moment R1..R3)
 * with T (n_i x 6) the motion of the interface DOFs under the six unit
 * rigid-body motions of that point, has no K_bb term (T^T K_bb = 0: a
 * rigid motion does not strain the spacecraft), so with the spacecraft's
 * modal equation it is
 *     R = T^T M_res Rdd_b - sum_s (T^T m_is)(omega_s^2 q_s + 2 xi_s
 *         omega_s qd_s)                                   ([R-3], [R-7])
 * the one-grid interface force of core/bound.h bound_interface_force with
 * m_is -> T^T m_is (6 per mode) and M_res -> T^T M_res (6 x n_i).  Every
 * function here is that substitution; nothing else changes. */
#ifndef GMSS_IFACE_H
#define GMSS_IFACE_H

#include <stddef.h>
#include <stdint.h>

#include "bound.h"
#include "error.h"
#include "transient.h"

/* T (n_i x 6, column-major, T[a + ni * j]) for interface DOFs a at xyz
 * (3 doubles per DOF, basic frame) with component comp[a] (0..5 = T1..R3,
 * basic frame), about the point ref: DOF a's motion under a unit rigid
 * motion j of ref, translation t + theta x (xyz - ref), rotation theta
 * (core/scmodal scm_rigid_point).  Errors: GMSS_E_ARG (NULL, ni outside
 * 1..GM_PAIR_MAX_NI, a component outside 0..5, non-finite coordinates). */
int iface_rigid_transform(int32_t ni, const double *xyz, const int *comp,
                          const double ref[3], double *T, gm_err *e);

/* The bound of the six resultant components, per component j
 *     R_j <= C_s( |(T^T m_is)_j| omega_s^2 sqrt(1 + 4 xi_s^2) W_s Q_s )
 *            + || (T^T M_res)_jb Rdd_b ||_b
 * with the rules of bound_interface_force (sc->ni = n_i, sc->m_si S x n_i;
 * M_res n_i x n_i, Rdd n_i).  F, F_modal, F_res [6] (the last two may be
 * NULL).  Errors: those of bound_interface_force, GMSS_E_ARG (NULL T,
 * non-finite T or M_res), GMSS_E_NOMEM. */
int iface_resultant_bound(const gm_bound_sc *sc, const gm_bound_opts *o,
                          gm_bound_comb sc_rule, const double *Q_s,
                          const double *M_res, const double *T,
                          const double *Rdd, double *F, double *F_modal,
                          double *F_res, gm_err *e);

/* The resultant as an output of the coupled run (transient.h
 * gm_tr_interface_force_map with T^T on the left): rows r0 .. r0 + 5 of
 * Ca (p x (L + S), ldc >= r0 + 6) are set to
 *     Ca(r0 + j, l)     = (T^T M_ii Psi)_{j l}
 *     Ca(r0 + j, L + s) = (T^T m_is)_j
 * (cp->ni = n_i, any size up to GM_PAIR_MAX_NI).  Errors: GMSS_E_ARG. */
int iface_resultant_map(const gm_tr_coupled *cp, const double *T, double *Ca,
                        size_t ldc, size_t r0, gm_err *e);

/* The static part of an event that starts loaded: F[j] += |(T^T M_ii
 * Rdd0)_j| (bound_interface_add_static's rule, exact: q_s'' = 0 and
 * T^T K_bb = 0). */
void iface_resultant_add_static(int32_t ni, const double *M_ii,
                                const double *T, const double *Rdd0,
                                double *F);

#endif
