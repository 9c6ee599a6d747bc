/* sample_write.h — write the sample problem (core/sample.h) into a
 * directory: the files an analyst would receive plus the reference results.
 * File names are fixed (samples/README.md lists them with their columns).
 */
#ifndef GM_SAMPLE_WRITE_H
#define GM_SAMPLE_WRITE_H

#include "sample.h"

/* Digits after the point in the sample's punch files (NASTRAN writes 6;
 * the sample keeps 9 so tests can compare file data with the physics). */
#define GM_SAMPLE_PUNCH_DIGITS 9

/* Write every file of s into the existing directory dir, each atomically
 * (gm_textout / gm_outfile, io/outfile.h).  Existing files of the same
 * names are replaced.  Errors: GMSS_E_ARG (NULL sample, dir NULL / not a
 * directory / path too long), GMSS_E_IO (naming the file), GMSS_E_NOMEM. */
int sample_write(const gm_sample *s, const char *dir, gm_err *e);

#endif
