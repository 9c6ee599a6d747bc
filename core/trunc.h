/* core/trunc — the truncated spacecraft: the coupled dynamic residual
 * (issue 16, session 13; doc/bounds.md "Truncated spacecraft: the coupled
 * dynamic residual").
 *
 * The truncation corrections of method §8 multiply the residual of the
 * modes left out by an interface acceleration R''_i.  Session 11 raised it
 * to the dynamic residual (bound.c rdd_dyn_compute):
 *
 *   A_i = max_{f >= f_S} PSA(f, xi; R''_i,M0(t)),  R''_i,M0 = sum_l Psi_il Q''_l
 *
 * the pseudo-acceleration spectrum of the M0-LOADED LV's interface
 * acceleration above the highest kept spacecraft frequency f_S.  A mode
 * left out is driven by the COUPLED interface acceleration, which on a
 * spacecraft with a centre-of-mass offset carries lateral and rocking
 * motion that the M0-loaded LV has not (the sample: R1 1e-9 M0-loaded,
 * 0.63 rad/s^2 coupled).  This module takes the same spectrum of the
 * coupled interface acceleration of the run's own coupled model — the
 * recovered LV + M0 modes, the kept spacecraft modes and the rest of the
 * spacecraft's mass (M_ii - sum kept m_is m_si) rigid at the interface,
 * the system the massive-mode floor integrates (massive.h MF-3) —
 *
 *   R''_i,c(t; alpha) = (Psi Q''(t; alpha))_i                       (TC-1)
 *   A_i,c = max_{alpha in {1, 1-delta, 1+delta}} max_{f >= f_S}
 *             PSA(f, xi; R''_i,c(t; alpha))                        (TC-2)
 *
 * (alpha scales the kept spacecraft frequencies, as MF-3; component-mode
 * damping, gmss verify's convention).  The runner's truncation corrections
 * then use max(rule, A_i, A_i,c) (bound.c bound_case_rdd).
 */
#ifndef GMSS_CORE_TRUNC_H
#define GMSS_CORE_TRUNC_H

#include <stddef.h>
#include <stdint.h>

#include "error.h"
#include "transient.h"

/* A_i,c of TC-2 for the ni interface components of cp (cp->ni <=
 * GM_PAIR_MAX_NI).  F: the LV + M0 modal forcing, L x nt (ld L), as
 * gmss verify and the massive-mode floor take it; dt the step.  f0_hz: the
 * lowest oscillator (f_S), xi its damping, nfreq_max the scan's size cap,
 * step the log step df / f.  Out: A[ni], A_hz[ni] (the oscillator of the
 * maximum), A_alpha[ni] (the alpha of it).  Nothing above f0_hz below
 * Nyquist: A = 0.  Errors: as gm_tr_coupled_run and gm_srs_batch, NOMEM. */
int gm_trunc_coupled_dyn(const gm_tr_coupled *cp, double dt, int64_t nt,
                         const double *F, double detune, double f0_hz,
                         double xi, double step, int32_t nfreq_max,
                         int max_threads, double *A, double *A_hz,
                         double *A_alpha, gm_err *e);

#endif
