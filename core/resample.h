/* resample.h — upsampling of uniformly sampled modal histories so that the
 * highest frequency of the spectra gets enough samples per cycle
 * (issue 17: the job's [inputs] history_resample; doc/histories.md).
 *
 * Method: the not-a-knot cubic spline through every sample (one spline per
 * signal), evaluated at dt / r for an integer factor r, so every original
 * sample is kept exactly and only points between samples are added.  Why a
 * spline and not band-limited (FFT) interpolation: delivered histories are
 * not periodic, and an FFT interpolant rings at the two ends (Gibbs) by an
 * amount that depends on the jump between the first and last samples; the
 * spline's error is local and bounded by the signal's own smoothness:
 *     |y(t) - S(t)| <= (5/384) h^4 max|y''''|           (interior; Hall 1968)
 * which for a sinusoid of circular frequency w sampled at h is
 *     |error| / amplitude <= (5/384) (w h)^4
 * = 2.0e-3 at 10 samples per cycle, 3.2e-2 at 5, 1.3e-1 at 4 (the two end
 * intervals of the not-a-knot spline reach a few times that).  Measured in
 * tests/test_history.c against sin(w t + p): GM_RESAMPLE_ERR_BOUND.
 *
 * Layout: C signals stored C x nt column-major, x[c + C*k] (the run's
 * layout of q_c, qdot_c, qddot_c: all modes of one time step together).
 * Nothing here does I/O.
 */
#ifndef GM_RESAMPLE_H
#define GM_RESAMPLE_H

#include <stdint.h>

#include "error.h"

/* Most values (C x nt after upsampling) one call may produce: 2^27 doubles
 * = 1 GiB; 500 modes x 20 s at 1 kHz upsampled 10x is 1e8. */
#define GM_RESAMPLE_MAX_VALUES ((int64_t)1 << 27)

/* Largest upsampling factor: beyond it the history is so coarse that the
 * spline only invents the signal between samples. */
#define GM_RESAMPLE_MAX_FACTOR 64

/* Above this relative error bound at the highest spectrum frequency the
 * run warns that the delivered step is too coarse for content there (5 %:
 * the SRS peak error of 10 samples per cycle without resampling). */
#define GM_RESAMPLE_WARN_ERR 0.05

/* Relative interpolation error bound of the interior of the spline for a
 * sinusoid of circular frequency w sampled at h: (5/384) (w h)^4. */
double gm_resample_err_bound(double w_h);

/* The smallest integer r >= 1 with dt / r <= 1 / (ppc * f_max_hz), into
 * *r.  Errors: GMSS_E_ARG (dt, f_max_hz or ppc not positive and finite),
 * GMSS_E_LIMIT (r above GM_RESAMPLE_MAX_FACTOR, the message gives r, dt
 * and f_max). */
int gm_resample_factor(double dt, double f_max_hz, double ppc, int32_t *r,
                       gm_err *e);

/* Number of samples after upsampling nt samples by r: (nt - 1) r + 1. */
int64_t gm_resample_length(int32_t nt, int32_t r);

/* Upsample the C signals x (C x nt, x[c + C*k], step h) by the integer
 * factor r into out (C x gm_resample_length(nt, r), caller-allocated;
 * out[c + C*(k r)] = x[c + C*k] exactly).  r = 1 copies.  Needs nt >= 4
 * (the not-a-knot spline through 4 points is their cubic).
 * Errors: GMSS_E_ARG (NULL pointers, C < 1, nt < 4, r < 1, a non-finite
 * sample: the message names signal c + 1 and sample k + 1),
 * GMSS_E_LIMIT (more than GM_RESAMPLE_MAX_VALUES values), GMSS_E_NOMEM. */
int gm_resample_cubic(int32_t C, int32_t nt, const double *x, int32_t r,
                      double *out, gm_err *e);

#endif
